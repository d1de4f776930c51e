format: thorax-ocp-result/1
name: sweep_case_a
status: {success: true, message: 'branch traced from 5 to 15: 428 points (409 unverified, 19 verified),
    17 folds', code: complete}
problem:
  format: thorax-ocp/1
  name: sweep_case_a
  description: 'Frequency response 5-15 Hz of delaware_case_a (study sweep). Case A of the paper (Section
    VI.B): the University of Delaware wing with its rotational spring and no pterostigma, driven at 10
    Hz.

    '
  model:
    type: full
    air_density: 1.2
    wing:
      span: 0.13
      chord: 0.02
      elements: 10
      inertia: {Jx: 1.516e-06, Jy: 1.6e-08, Jz: 1.5e-06, Jyz: 7.2e-08}
      pterostigma: null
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
provenance:
  thorax_ocp: 0.1.0
  casadi: 3.8.2
  numpy: 2.4.6
  python: 3.11.7
  mesh: {intervals: 1200, degree: 3, scheme: radau}
  start_orbit:
    ipopt_status: Solve_Succeeded
    iterations: 1
    solve_time_s: 0.5498746180001035
    start: harmonic balance + CVODES cycles
    mesh: adapted
    attempts: ['adapted: Solve_Succeeded (1 it)']
    total_time_s: 0.7852778389988089
  continuation: {corrector: Newton (condensed collocation), time_s: 36.96233110799949, jacobian_evaluations: 3525,
    rejected_steps: 58, folds_stepped_over: 7, points: 428, continuation_time_s: 36.96300089000033, start_time_s: 0.8710599209989596,
    start: harmonic balance + CVODES cycles, verification_time_s: 23.007290617999388, total_time_s: 60.84135142899868}
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 2.788533326000106
  wall_time_s: 63.64087885400113
  date: '2026-12-14T04:03:38Z'
sweep:
  parameter: frequency_hz
  key_path: model.excitation.frequency_hz
  points: 428
  special_points:
  - kind: fold
    parameter: 6.837154302573151
    frequency_hz: 6.83715430257
    between_points: [12, 13]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 41.62892267662368
    mean_lift_gf: 0.7339433366321196
    aero_power_W: 0.013424035143305146
    collocation_multipliers:
    - [1.000000000013949, 0.0]
    - [0.3419588007646944, 0.0]
    - [0.0004014762459837447, 0.0]
    - [2.6441561823611776e-05, 0.0]
    floquet_multipliers:
    - [0.9970621537026778, 0.0]
    - [0.3421140200105987, 0.0]
    - [2.6531957224436618e-05, 0.0]
    - [0.0003994225310285864, 0.0]
    periodicity_residual: 5.841965939642194e-07
  - kind: fold
    parameter: 6.8352476058666305
    frequency_hz: 6.83524760587
    between_points: [14, 15]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 41.720714100053016
    mean_lift_gf: 0.737095568882765
    aero_power_W: 0.013571187451266275
    collocation_multipliers:
    - [1.0000000000068787, 0.0]
    - [0.29046258799376773, 0.0]
    - [0.0009873926241117672, 0.0]
    - [1.1662341945626355e-05, 0.0]
    floquet_multipliers:
    - [0.9972020328525015, 0.0]
    - [0.2907881968454184, 0.0]
    - [0.0009815881893783264, 0.0]
    - [1.1703471589822776e-05, 0.0]
    periodicity_residual: 3.2573687316285646e-06
  - kind: fold
    parameter: 9.307282958591856
    frequency_hz: 9.30728295859
    between_points: [141, 142]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 63.338236471907244
    mean_lift_gf: 2.5083361506237756
    aero_power_W: 0.07396990751925883
    collocation_multipliers:
    - [1.0000000000368117, 0.0]
    - [0.07378779267856797, 0.03143188725913506]
    - [0.07378779267856797, -0.03143188725913506]
    - [8.096981999458214e-09, 0.0]
    floquet_multipliers:
    - [0.027520163430802717, 0.16786196776530124]
    - [0.027520163430802717, -0.16786196776530124]
    - [0.02288557654287467, 0.0]
    - [8.511883802502441e-08, 0.0]
    periodicity_residual: 0.0012542964786328306
  - kind: fold
    parameter: 9.787199991045632
    frequency_hz: 9.78719999105
    between_points: [183, 184]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 67.03096231370331
    mean_lift_gf: 3.059580717807743
    aero_power_W: 0.09904935063696879
    collocation_multipliers:
    - [0.06898005929529305, 0.14430724449075755]
    - [0.06898005929529305, -0.14430724449075755]
    - [0.0006157587203626168, 0.0]
    - [1.7409132211044533e-06, 0.0]
    floquet_multipliers:
    - [0.07959995844344735, 0.14894862043070745]
    - [0.07959995844344735, -0.14894862043070745]
    - [0.0017485886323862808, 0.0]
    - [5.549893607089286e-07, 0.0]
    periodicity_residual: 0.004152947957845857
  - kind: neimark_sacker
    parameter: 10.446099326049474
    frequency_hz: 10.446099326
    between_points: [264, 265]
    located: false
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 70.74002043608081
    mean_lift_gf: 3.824656208650795
    aero_power_W: 0.13762557941312287
    collocation_multipliers:
    - [10.363847002502986, 0.0]
    - [0.12469106391266668, 0.0]
    - [0.07063035783967403, 0.0]
    - [1.5372120878638048e-10, 0.0]
    floquet_multipliers:
    - [0.29467923781752425, 0.0]
    - [0.11980661030823064, 0.0782156071760629]
    - [0.11980661030823064, -0.0782156071760629]
    - [2.2725192892499526e-09, 0.0]
    periodicity_residual: 0.007015428698066807
  - kind: branch_point
    parameter: 10.438233486253452
    frequency_hz: 10.4382334863
    between_points: [264, 265]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 70.71381679436122
    mean_lift_gf: 3.81463032803268
    aero_power_W: 0.13719991197643733
    collocation_multipliers:
    - [1.0486005348161225, 0.0]
    - [0.14774672638211894, 0.0]
    - [0.023574331235957636, 0.0]
    - [3.4895616427132243e-09, 0.0]
    floquet_multipliers:
    - [0.1375839939327267, 0.10528071842656198]
    - [0.1375839939327267, -0.10528071842656198]
    - [0.05379109858964133, 0.0]
    - [8.614021573631876e-09, 0.0]
    periodicity_residual: 0.0060288227652835775
  - kind: branch_point
    parameter: 10.474382139458084
    frequency_hz: 10.4743821395
    between_points: [272, 273]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 70.7425394566146
    mean_lift_gf: 3.8615060712892517
    aero_power_W: 0.13888101966596117
    collocation_multipliers:
    - [1.0000000008252887, 0.0]
    - [0.10951872339478441, 0.024816883130248574]
    - [0.10951872339478441, -0.024816883130248574]
    - [1.0214876477426973e-09, 0.0]
    floquet_multipliers:
    - [0.09926143782812288, 0.17246640745894926]
    - [0.09926143782812288, -0.17246640745894926]
    - [0.08934574840197684, 0.0]
    - [3.6009198372164464e-09, 0.0]
    periodicity_residual: 0.008255817270944904
  - kind: fold
    parameter: 10.474382139457916
    frequency_hz: 10.4743821395
    between_points: [272, 273]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 70.74253945661404
    mean_lift_gf: 3.861506071289064
    aero_power_W: 0.13888101966594993
    collocation_multipliers:
    - [0.9999999999909805, 0.0]
    - [0.10951872340927782, 0.024816883179250297]
    - [0.10951872340927782, -0.024816883179250297]
    - [1.0214870075560443e-09, 0.0]
    floquet_multipliers:
    - [0.09928205015184244, 0.17248440260281267]
    - [0.09928205015184244, -0.17248440260281267]
    - [0.08931236157260745, 0.0]
    - [3.6013274152683814e-09, 0.0]
    periodicity_residual: 0.008255764674697281
  - kind: fold
    parameter: 12.113993505321659
    frequency_hz: 12.1139935053
    between_points: [335, 336]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 70.89101506100562
    mean_lift_gf: 5.060973549012377
    aero_power_W: 0.21388399318848472
    collocation_multipliers:
    - [0.9999999999424288, 0.0]
    - [0.16783560320183583, 0.0]
    - [0.09387427278923116, 0.0]
    - [1.4483831170484498e-09, 0.0]
    floquet_multipliers:
    - [1.1595750390378043, 0.0]
    - [0.16392677600058017, 0.0]
    - [0.10494747907495866, 0.0]
    - [1.1165734254463291e-09, 0.0]
    periodicity_residual: 0.0030181536183682047
  - kind: fold
    parameter: 12.09643561879331
    frequency_hz: 12.0964356188
    between_points: [338, 339]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 70.97953656963261
    mean_lift_gf: 5.040017106850166
    aero_power_W: 0.21367463650499885
    collocation_multipliers:
    - [1.0000000000493716, 0.0]
    - [0.17154771298824648, 0.0]
    - [0.07650774622082844, 0.0]
    - [1.8164805503911945e-09, 0.0]
    floquet_multipliers:
    - [0.7738224421276884, 0.0]
    - [0.17326215973277398, 0.0]
    - [0.07782470241978419, 0.0]
    - [2.218359869886183e-09, 0.0]
    periodicity_residual: 0.0038786803265904593
  - kind: fold
    parameter: 12.103235581721938
    frequency_hz: 12.1032355817
    between_points: [339, 340]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 70.95925223174967
    mean_lift_gf: 5.043715137026783
    aero_power_W: 0.21383241994949967
    collocation_multipliers:
    - [1.0000000326904095, 0.0]
    - [0.17885529922001933, 0.0]
    - [0.07628802186713239, 0.0]
    - [1.7507994211813021e-09, 0.0]
    floquet_multipliers:
    - [0.9367761147098862, 0.0]
    - [0.17430354206830861, 0.0]
    - [0.08312887738592524, 0.0]
    - [1.7127539918557231e-09, 0.0]
    periodicity_residual: 0.0033416331493734417
  - kind: fold
    parameter: 12.10283526500795
    frequency_hz: 12.102835265
    between_points: [340, 341]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 70.9594752517535
    mean_lift_gf: 5.041382831406819
    aero_power_W: 0.21382769159930384
    collocation_multipliers:
    - [1.0000000001025833, 0.0]
    - [0.1700404655254768, 0.0]
    - [0.07178413765426164, 0.0]
    - [1.9670185695030846e-09, 0.0]
    floquet_multipliers:
    - [0.5300271464411561, 0.0]
    - [0.1721385182640211, 0.0]
    - [0.06653901251811085, 0.0]
    - [3.8569658401934886e-09, 0.0]
    periodicity_residual: 0.0011533691895038085
  - kind: fold
    parameter: 12.839773056527344
    frequency_hz: 12.8397730565
    between_points: [366, 367]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 66.87520745327923
    mean_lift_gf: 5.056221642624299
    aero_power_W: 0.21821010047059378
    collocation_multipliers:
    - [0.9999856130081468, 0.0]
    - [0.08634260940243749, 0.03171275434614236]
    - [0.08634260940243749, -0.03171275434614236]
    - [8.810999595646069e-09, 0.0]
    floquet_multipliers:
    - [0.40728031970223744, 0.0]
    - [0.08897448729918828, 0.05432248718647347]
    - [0.08897448729918828, -0.05432248718647347]
    - [1.653001062070684e-08, 0.0]
    periodicity_residual: 0.003922086290618439
  - kind: fold
    parameter: 13.419114372829952
    frequency_hz: 13.4191143728
    between_points: [377, 378]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 62.22209820256909
    mean_lift_gf: 4.752259631353054
    aero_power_W: 0.20649617368086465
    collocation_multipliers:
    - [0.9999999999837079, 0.0]
    - [0.1409235973247816, 0.08968261808559665]
    - [0.1409235973247816, -0.08968261808559665]
    - [1.1144196413333306e-08, 0.0]
    floquet_multipliers:
    - [0.4369479719621049, 0.0]
    - [0.12447179030359473, 0.12999422286283568]
    - [0.12447179030359473, -0.12999422286283568]
    - [2.1717384342691357e-08, 0.0]
    periodicity_residual: 0.021556295165262265
  - kind: fold
    parameter: 13.947555681472458
    frequency_hz: 13.9475556815
    between_points: [388, 389]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 57.10642208465378
    mean_lift_gf: 4.374791436792052
    aero_power_W: 0.1868612678072325
    collocation_multipliers:
    - [1.0000000000149563, 0.0]
    - [0.1067764422827554, 0.0]
    - [0.035056324713377836, 0.0]
    - [3.089038901600703e-07, 0.0]
    floquet_multipliers:
    - [0.28639511947447616, 0.0]
    - [0.09929820242625126, 0.0]
    - [0.037180270015028764, 0.0]
    - [1.0864406933985883e-06, 0.0]
    periodicity_residual: 0.0022137298376299825
  - kind: fold
    parameter: 14.61100118984682
    frequency_hz: 14.6110011898
    between_points: [410, 411]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 50.347819119480754
    mean_lift_gf: 3.7356552250305097
    aero_power_W: 0.15704546693555554
    collocation_multipliers:
    - [0.9999999999581262, 0.0]
    - [0.0661637947264631, 0.1317235969063305]
    - [0.0661637947264631, -0.1317235969063305]
    - [3.7107857985165806e-07, 0.0]
    floquet_multipliers:
    - [0.7069637587529773, 0.0]
    - [0.07038727823172039, 0.14621457722518208]
    - [0.07038727823172039, -0.14621457722518208]
    - [4.3002775185410084e-07, 0.0]
    periodicity_residual: 0.0016262931685710948
  - kind: fold
    parameter: 14.610920632441257
    frequency_hz: 14.6109206324
    between_points: [411, 412]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 50.3463010582854
    mean_lift_gf: 3.7344429011976974
    aero_power_W: 0.15703277985691616
    collocation_multipliers:
    - [1.0000001046687863, 0.0]
    - [0.06163687455411537, 0.12907079006892022]
    - [0.06163687455411537, -0.12907079006892022]
    - [4.004789642973545e-07, 0.0]
    floquet_multipliers:
    - [0.7322096422073329, 0.0]
    - [0.07129142407938859, 0.14764331354582702]
    - [0.07129142407938859, -0.14764331354582702]
    - [4.0816840235768434e-07, 0.0]
    periodicity_residual: 0.00223641406089752
  - kind: fold
    parameter: 14.614055035711045
    frequency_hz: 14.6140550357
    between_points: [412, 413]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 50.33548257734291
    mean_lift_gf: 3.718850703181568
    aero_power_W: 0.15684639773147016
    collocation_multipliers:
    - [0.9999999999779119, 0.0]
    - [0.10318182754242361, 0.17743703342791742]
    - [0.10318182754242361, -0.17743703342791742]
    - [2.0383881329191332e-07, 0.0]
    floquet_multipliers:
    - [1.1822602395462258, 0.0]
    - [0.08454935030442536, 0.16134427484966146]
    - [0.08454935030442536, -0.16134427484966146]
    - [2.1644047842346635e-07, 0.0]
    periodicity_residual: 0.007163822980012723
  - kind: fold
    parameter: 14.5743167287085
    frequency_hz: 14.5743167287
    between_points: [415, 416]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 50.72864408537206
    mean_lift_gf: 3.688719347998467
    aero_power_W: 0.15838555542720129
    collocation_multipliers:
    - [0.999999999993299, 0.0]
    - [0.4205549992455287, 0.07010964375204518]
    - [0.4205549992455287, -0.07010964375204518]
    - [5.248441659429963e-08, 0.0]
    floquet_multipliers:
    - [8.674968357932192, 0.0]
    - [0.11618496376496719, 0.16089386714307735]
    - [0.11618496376496719, -0.16089386714307735]
    - [2.727999040504146e-08, 0.0]
    periodicity_residual: 0.021817663552158997
  - kind: fold
    parameter: 14.5743167287085
    frequency_hz: 14.5743167287
    between_points: [415, 416]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 50.72864408537206
    mean_lift_gf: 3.688719347998467
    aero_power_W: 0.15838555542720129
    collocation_multipliers:
    - [0.999999999993299, 0.0]
    - [0.4205549992455287, 0.07010964375204518]
    - [0.4205549992455287, -0.07010964375204518]
    - [5.248441659429963e-08, 0.0]
    floquet_multipliers:
    - [8.674968357932192, 0.0]
    - [0.11618496376496719, 0.16089386714307735]
    - [0.11618496376496719, -0.16089386714307735]
    - [2.727999040504146e-08, 0.0]
    periodicity_residual: 0.021817663552158997
  peaks:
    stroke_amplitude: {value_deg: 72.33096610594593, parameter: 11.307204118650906, frequency_hz: 11.307204118647025,
      stable: true}
    mean_lift: {value_gf: 5.103519667845054, parameter: 12.545812485886543, frequency_hz: 12.545812485907344,
      stable: true}
  jumps: []
  hysteresis_band: null
orbits:
- parameter: 5.0
  frequency_hz: 5.0
  initial_state: [0.5899598035020115, 0.10220760959874259, 1.4582748666735856, 36.31082087274049]
  metrics:
    stroke_amplitude_deg: 33.951499140001985
    mean_lift_N: 0.0028898721177716153
    mean_lift_gf: 0.2946849451924577
    mean_drag_N: 0.004134626757448148
    lift_to_drag: 0.6989438919887454
    lift_coefficient: 1.9025377221511426
    aero_power_W: 0.006255181302084141
    damping_power_W: 8.496801161238829e-05
    input_power_W: 0.006340149313706093
    rotation_amplitude_deg: 46.67614864793842
    alpha_midstroke_deg: 44.59666682162939
    flip_phase_deg: 11.532302923595346
    flip_duration: 0.39325
    floquet_multipliers:
    - [0.05461352339363204, 0.0]
    - [0.017335437719830534, 0.0]
    - [-0.00044096417359088794, 0.0012466043732296806]
    - [-0.00044096417359088794, -0.0012466043732296806]
    stable: true
    periodicity_residual: 6.938367450979978e-09
  verification: {status: verified, energy_balance_error: 1.5084419767243948e-12}
  stable: true
  collocation_multipliers:
  - [0.05461335448867895, 0.0]
  - [0.01734040622252685, 0.0]
  - [-0.00044099170169269175, 0.001246329691030955]
  - [-0.00044099170169269175, -0.001246329691030955]
  arclength: 0.0
  newton_iterations: 1
- parameter: 5.036853770671719
  frequency_hz: 5.03685377067
  initial_state: [0.593006538802921, 0.09285817169933107, 1.3404357524128032, 38.12923531246879]
  metrics:
    stroke_amplitude_deg: 34.09589461717855
    mean_lift_N: 0.0029584138448699904
    mean_lift_gf: 0.30167425623122984
    mean_drag_N: 0.0041927164030871825
    lift_to_drag: 0.705607906771765
    lift_coefficient: 1.9030431336933913
    aero_power_W: 0.006380865321320942
    damping_power_W: 9.001160388802542e-05
    input_power_W: 0.006470876925218771
    rotation_amplitude_deg: 46.964884309805655
    alpha_midstroke_deg: 44.41678788172382
    flip_phase_deg: 10.095052530991019
    flip_duration: 0.39325
    floquet_multipliers:
    - [0.03012674966303052, 0.009725759360822829]
    - [0.03012674966303052, -0.009725759360822829]
    - [-0.00025456525633613147, 0.0012478337820508564]
    - [-0.00025456525633613147, -0.0012478337820508564]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.514958824192703e-12}
  stable: true
  collocation_multipliers:
  - [0.03012674966303052, 0.009725759360822829]
  - [0.03012674966303052, -0.009725759360822829]
  - [-0.00025456525633613147, 0.0012478337820508564]
  - [-0.00025456525633613147, -0.0012478337820508564]
  arclength: 0.05
  newton_iterations: 3
- parameter: 5.084661766236254
  frequency_hz: 5.08466176624
  initial_state: [0.5971643013337549, 0.07777722382203552, 1.226112506071683, 40.376110879542104]
  metrics:
    stroke_amplitude_deg: 34.30708917812149
    mean_lift_N: 0.0030494339596307445
    mean_lift_gf: 0.3109557249040951
    mean_drag_N: 0.004269421300638328
    lift_to_drag: 0.7142499521363278
    lift_coefficient: 1.9012530475066207
    aero_power_W: 0.006548847089749281
    damping_power_W: 9.656605997935899e-05
    input_power_W: 0.006645413149738811
    rotation_amplitude_deg: 47.27550574889458
    alpha_midstroke_deg: 44.196659078777735
    flip_phase_deg: 8.391314746687021
    flip_duration: 0.39325
    floquet_multipliers:
    - [0.01941597153856589, 0.0285852005293881]
    - [0.01941597153856589, -0.0285852005293881]
    - [-3.511892461822939e-05, 0.0011523018365966811]
    - [-3.511892461822939e-05, -0.0011523018365966811]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5305348029050439e-12}
  stable: true
  collocation_multipliers:
  - [0.01941597153856589, 0.0285852005293881]
  - [0.01941597153856589, -0.0285852005293881]
  - [-3.511892461822939e-05, 0.0011523018365966811]
  - [-3.511892461822939e-05, -0.0011523018365966811]
  arclength: 0.115
  newton_iterations: 3
- parameter: 5.1470571713414675
  frequency_hz: 5.14705717134
  initial_state: [0.6027310976375931, 0.05411167656599003, 1.1465720512813473, 43.02828592716444]
  metrics:
    stroke_amplitude_deg: 34.60652924291181
    mean_lift_N: 0.0031716305529408003
    mean_lift_gf: 0.32341630964098855
    mean_drag_N: 0.004369826694966214
    lift_to_drag: 0.7258023657080803
    lift_coefficient: 1.8965359920906637
    aero_power_W: 0.006775030849774689
    damping_power_W: 0.00010500975340804588
    input_power_W: 0.006880040603193364
    rotation_amplitude_deg: 47.591722777317884
    alpha_midstroke_deg: 44.020049902048996
    flip_phase_deg: 6.491581393790895
    flip_duration: 0.39275000000000004
    floquet_multipliers:
    - [0.0011820885386018554, 0.04100412899744163]
    - [0.0011820885386018554, -0.04100412899744163]
    - [0.00013409771979039386, 0.00094920584480205]
    - [0.00013409771979039386, -0.00094920584480205]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5449494304157099e-12}
  stable: true
  collocation_multipliers:
  - [0.0011820885386018554, 0.04100412899744163]
  - [0.0011820885386018554, -0.04100412899744163]
  - [0.00013409771979039386, 0.00094920584480205]
  - [0.00013409771979039386, -0.00094920584480205]
  arclength: 0.1995
  newton_iterations: 3
- parameter: 5.229377662015928
  frequency_hz: 5.22937766202
  initial_state: [0.6099409338251425, 0.01856376260336424, 1.1558843643906742, 45.941416114191675]
  metrics:
    stroke_amplitude_deg: 35.01192228771505
    mean_lift_N: 0.003338012222869313
    mean_lift_gf: 0.34038251827783317
    mean_drag_N: 0.004499160901198559
    lift_to_drag: 0.7419188369058061
    lift_coefficient: 1.8891592421493881
    aero_power_W: 0.007081880454035424
    damping_power_W: 0.00011580795935096493
    input_power_W: 0.0071976884133976675
    rotation_amplitude_deg: 47.90228884394981
    alpha_midstroke_deg: 43.82565370130133
    flip_phase_deg: 4.5091514746019
    flip_duration: 0.391
    floquet_multipliers:
    - [-0.027290959175446425, 0.04502271832590714]
    - [-0.027290959175446425, -0.04502271832590714]
    - [0.00020005334260995034, 0.0007124635251531865]
    - [0.00020005334260995034, -0.0007124635251531865]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5669267438642416e-12}
  stable: true
  collocation_multipliers:
  - [-0.027290959175446425, 0.04502271832590714]
  - [-0.027290959175446425, -0.04502271832590714]
  - [0.00020005334260995034, 0.0007124635251531865]
  - [0.00020005334260995034, -0.0007124635251531865]
  arclength: 0.30935
  newton_iterations: 3
- parameter: 5.33965193698971
  frequency_hz: 5.33965193699
  initial_state: [0.6188601537677111, -0.031587911463822435, 1.3285362756144397, 48.819524326590624]
  metrics:
    stroke_amplitude_deg: 35.53205790697658
    mean_lift_N: 0.0035682107386675564
    mean_lift_gf: 0.36385623415412566
    mean_drag_N: 0.004661807007776062
    lift_to_drag: 0.7654136545583402
    lift_coefficient: 1.8806000674847894
    aero_power_W: 0.007500813739605054
    damping_power_W: 0.00012966542632967225
    input_power_W: 0.007630479165946889
    rotation_amplitude_deg: 48.22998786604835
    alpha_midstroke_deg: 43.60592562404063
    flip_phase_deg: 2.5540679313940977
    flip_duration: 0.38775000000000004
    floquet_multipliers:
    - [-0.06530004692593833, 0.0290295715302127]
    - [-0.06530004692593833, -0.0290295715302127]
    - [0.00019328795075078398, 0.0005126130112616367]
    - [0.00019328795075078398, -0.0005126130112616367]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5940039134229178e-12}
  stable: true
  collocation_multipliers:
  - [-0.06530004692593833, 0.0290295715302127]
  - [-0.06530004692593833, -0.0290295715302127]
  - [0.00019328795075078398, 0.0005126130112616367]
  - [0.00019328795075078398, -0.0005126130112616367]
  arclength: 0.45215500000000003
  newton_iterations: 4
- parameter: 5.489591200705391
  frequency_hz: 5.48959120071
  initial_state: [0.6294111195910933, -0.0969243853141104, 1.7367277492654605, 51.29792108530919]
  metrics:
    stroke_amplitude_deg: 36.1705936116279
    mean_lift_N: 0.003891322870520208
    mean_lift_gf: 0.39680450210012674
    mean_drag_N: 0.004860264655687034
    lift_to_drag: 0.800640118633651
    lift_coefficient: 1.8724859000027174
    aero_power_W: 0.00807462350773133
    damping_power_W: 0.00014794440901510592
    input_power_W: 0.0082225679167599
    rotation_amplitude_deg: 48.68226772118087
    alpha_midstroke_deg: 43.22597497427874
    flip_phase_deg: 0.6801032359101334
    flip_duration: 0.21975
    floquet_multipliers:
    - [-0.0976844444763317, 0.025692438729194002]
    - [-0.0976844444763317, -0.025692438729194002]
    - [0.0001600548345111107, 0.00036717823671088246]
    - [0.0001600548345111107, -0.00036717823671088246]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6374844751227937e-12}
  stable: true
  collocation_multipliers:
  - [-0.0976844444763317, 0.025692438729194002]
  - [-0.0976844444763317, -0.025692438729194002]
  - [0.0001600548345111107, 0.00036717823671088246]
  - [0.0001600548345111107, -0.00036717823671088246]
  arclength: 0.6378015
  newton_iterations: 4
- parameter: 5.694735155479906
  frequency_hz: 5.69473515548
  initial_state: [0.6417849455497975, -0.17530533787072783, 2.4124011397325034, 53.18632345677832]
  metrics:
    stroke_amplitude_deg: 36.9488749585569
    mean_lift_N: 0.00434843271002992
    mean_lift_gf: 0.4434167335461059
    mean_drag_N: 0.005094602541848128
    lift_to_drag: 0.8535371845616976
    lift_coefficient: 1.8633559486901328
    aero_power_W: 0.008859257046449293
    damping_power_W: 0.00017344785974778937
    input_power_W: 0.009032704906212434
    rotation_amplitude_deg: 49.49547917127
    alpha_midstroke_deg: 42.416820119206825
    flip_phase_deg: -1.1474316325088556
    flip_duration: 0.20550000000000002
    floquet_multipliers:
    - [-0.07526041309529405, 0.12626120822040346]
    - [-0.07526041309529405, -0.12626120822040346]
    - [0.0001271265388003659, 0.0002668825111722963]
    - [0.0001271265388003659, -0.0002668825111722963]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6995691335650094e-12}
  stable: true
  collocation_multipliers:
  - [-0.07526041309529405, 0.12626120822040346]
  - [-0.07526041309529405, -0.12626120822040346]
  - [0.0001271265388003659, 0.0002668825111722963]
  - [0.0001271265388003659, -0.0002668825111722963]
  arclength: 0.8791419500000001
  newton_iterations: 4
- parameter: 5.973609231291923
  frequency_hz: 5.97360923129
  initial_state: [0.6572900097233741, -0.26417732352611795, 3.3384882190026026, 54.67448193881516]
  metrics:
    stroke_amplitude_deg: 37.947391550511306
    mean_lift_N: 0.004994893153413881
    mean_lift_gf: 0.5093373530628584
    mean_drag_N: 0.005361836399257754
    lift_to_drag: 0.9315638862284815
    lift_coefficient: 1.8441714651071228
    aero_power_W: 0.009926196189423642
    damping_power_W: 0.00021154888030023303
    input_power_W: 0.010137745069742361
    rotation_amplitude_deg: 53.12867701301801
    alpha_midstroke_deg: 40.76674304399202
    flip_phase_deg: -3.0473083355082458
    flip_duration: 0.218
    floquet_multipliers:
    - [0.07803171081429358, 0.20258094723342498]
    - [0.07803171081429358, -0.20258094723342498]
    - [0.00010662560316295811, 0.00019664443312986544]
    - [0.00010662560316295811, -0.00019664443312986544]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8235385172488145e-12}
  stable: true
  collocation_multipliers:
  - [0.07803171081429358, 0.20258094723342498]
  - [0.07803171081429358, -0.20258094723342498]
  - [0.00010662560316295811, 0.00019664443312986544]
  - [0.00010662560316295811, -0.00019664443312986544]
  arclength: 1.1928845350000001
  newton_iterations: 4
- parameter: 6.347784383424195
  frequency_hz: 6.34778438342
  initial_state: [0.6793506257789729, -0.36414269121904086, 4.500643428219825, 56.23045436668334]
  metrics:
    stroke_amplitude_deg: 39.35936733815426
    mean_lift_N: 0.005905610870118778
    mean_lift_gf: 0.6022047151798807
    mean_drag_N: 0.005652827193645753
    lift_to_drag: 1.0447180973013246
    lift_coefficient: 1.7948859058788595
    aero_power_W: 0.011369789021586462
    damping_power_W: 0.0002720391648854945
    input_power_W: 0.011641828186495777
    rotation_amplitude_deg: 58.48722284580889
    alpha_midstroke_deg: 37.952945412129814
    flip_phase_deg: -5.1795982025603005
    flip_duration: 0.247
    floquet_multipliers:
    - [0.3887717703879683, 0.0]
    - [0.26038877350482004, 0.0]
    - [0.00010622462932892848, 0.00013871481150229273]
    - [0.00010622462932892848, -0.00013871481150229273]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0461428325307804e-12}
  stable: true
  collocation_multipliers:
  - [0.3887717703879683, 0.0]
  - [0.26038877350482004, 0.0]
  - [0.00010622462932892848, 0.00013871481150229273]
  - [0.00010622462932892848, -0.00013871481150229273]
  arclength: 1.6007498955000004
  newton_iterations: 4
- parameter: 6.580592953314146
  frequency_hz: 6.58059295331
  initial_state: [0.6949897656933198, -0.4201879625285887, 5.189893614895657, 57.19947871437622]
  metrics:
    stroke_amplitude_deg: 40.34255309519333
    mean_lift_N: 0.006496777196204326
    mean_lift_gf: 0.6624869039074838
    mean_drag_N: 0.005802781526664784
    lift_to_drag: 1.1195970701896172
    lift_coefficient: 1.7488547044144598
    aero_power_W: 0.012281115138242295
    damping_power_W: 0.0003163427902417613
    input_power_W: 0.012597457928511925
    rotation_amplitude_deg: 61.59400133237239
    alpha_midstroke_deg: 35.99067138876455
    flip_phase_deg: -6.390273765353687
    flip_duration: 0.394
    floquet_multipliers:
    - [0.37646382052721533, 0.050528283075255705]
    - [0.37646382052721533, -0.050528283075255705]
    - [0.00011762454281467449, 0.00010214701821038864]
    - [0.00011762454281467449, -0.00010214701821038864]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.2122445703227e-12}
  stable: true
  collocation_multipliers:
  - [0.37646382052721533, 0.050528283075255705]
  - [0.37646382052721533, -0.050528283075255705]
  - [0.00011762454281467449, 0.00010214701821038864]
  - [0.00011762454281467449, -0.00010214701821038864]
  arclength: 1.8507498955000004
  newton_iterations: 3
- parameter: 6.7328552792171585
  frequency_hz: 6.73285527922
  initial_state: [0.7063281458497456, -0.45556360270053897, 5.6394010752015635, 57.852422339329166]
  metrics:
    stroke_amplitude_deg: 41.0477658221298
    mean_lift_N: 0.006894532126885174
    mean_lift_gf: 0.7030466190682011
    mean_drag_N: 0.005891769726752635
    lift_to_drag: 1.1701971473154011
    lift_coefficient: 1.712536212839533
    aero_power_W: 0.012889369164685338
    damping_power_W: 0.0003486389956261156
    input_power_W: 0.013238008160342552
    rotation_amplitude_deg: 63.56042121275993
    alpha_midstroke_deg: 34.67747281017586
    flip_phase_deg: -7.151953901184699
    flip_duration: 0.39525
    floquet_multipliers:
    - [0.33669234022414807, 0.231175754063792]
    - [0.33669234022414807, -0.231175754063792]
    - [0.0001346640671200273, 6.420687963425057e-05]
    - [0.0001346640671200273, -6.420687963425057e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.349231570087824e-12}
  stable: true
  collocation_multipliers:
  - [0.33669234022414807, 0.231175754063792]
  - [0.33669234022414807, -0.231175754063792]
  - [0.0001346640671200273, 6.420687963425057e-05]
  - [0.0001346640671200273, -6.420687963425057e-05]
  arclength: 2.0132498955000004
  newton_iterations: 3
- parameter: 6.831889424507924
  frequency_hz: 6.83188942451
  initial_state: [0.7145570005232094, -0.4806455269758776, 5.982346537315567, 58.254012705345744]
  metrics:
    stroke_amplitude_deg: 41.56364822356627
    mean_lift_N: 0.007168748600420653
    mean_lift_gf: 0.7310089174611771
    mean_drag_N: 0.005966232436211626
    lift_to_drag: 1.2015536902167003
    lift_coefficient: 1.6867353369246252
    aero_power_W: 0.013338482039886416
    damping_power_W: 0.0003727188969700664
    input_power_W: 0.013711200936897004
    rotation_amplitude_deg: 64.84954042338452
    alpha_midstroke_deg: 33.93718283862728
    flip_phase_deg: -7.655168660326278
    flip_duration: 0.4
    floquet_multipliers:
    - [0.231987925698407, 0.0]
    - [0.05592075174979742, 0.0]
    - [0.0011256100864530645, 0.0]
    - [0.0002561947768858171, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.955394073285872e-12}
  stable: true
  collocation_multipliers:
  - [0.231987925698407, 0.0]
  - [0.05592075174979742, 0.0]
  - [0.0011256100864530645, 0.0]
  - [0.0002561947768858171, 0.0]
  arclength: 2.1188748955000003
  newton_iterations: 4
- parameter: 6.836888165682961
  frequency_hz: 6.83688816568
  initial_state: [0.7156607459087047, -0.48640498634585166, 6.0891635390193635, 58.23117891282142]
  metrics:
    stroke_amplitude_deg: 41.644912192507675
    mean_lift_N: 0.007203196083864313
    mean_lift_gf: 0.7345215831975561
    mean_drag_N: 0.006008121027402131
    lift_to_drag: 1.1989099505505343
    lift_coefficient: 1.6857646980522019
    aero_power_W: 0.013450635941472232
    damping_power_W: 0.00037706649937039964
    input_power_W: 0.013827702443602223
    rotation_amplitude_deg: 64.99912596098578
    alpha_midstroke_deg: 34.07325562015486
    flip_phase_deg: -7.716132963307409
    flip_duration: 0.40725000000000006
    floquet_multipliers:
    - [1.515084439190524, 0.0]
    - [0.3386433671154779, 0.0]
    - [1.4753751076840093e-05, 0.0]
    - [0.00047084092112663974, 0.0]
    stable: false
    periodicity_residual: 5.8019037559384766e-06
  verification: {status: verified, energy_balance_error: 1.9956976123586032e-10}
  stable: false
  collocation_multipliers:
  - [1.5183453061944492, 0.0]
  - [0.33860794592173415, 0.0]
  - [0.0004718180319485886, 0.0]
  - [1.4744037022914461e-05, 0.0]
  arclength: 2.1360389580000003
  newton_iterations: 6
- parameter: 6.835666975791233
  frequency_hz: 6.83566697579
  initial_state: [0.7161453819355729, -0.48955378446506315, 6.1531853901224505, 58.2032395945103]
  metrics:
    stroke_amplitude_deg: 41.68406751393375
    mean_lift_N: 0.007216125303349091
    mean_lift_gf: 0.7358399966705339
    mean_drag_N: 0.006037737725514345
    lift_to_drag: 1.195170381922206
    lift_coefficient: 1.6862216577330476
    aero_power_W: 0.013515504438744622
    damping_power_W: 0.0003793212516933417
    input_power_W: 0.013894825708197535
    rotation_amplitude_deg: 65.03971246742394
    alpha_midstroke_deg: 34.17604763224184
    flip_phase_deg: -7.738226316648974
    flip_duration: 0.41200000000000003
    floquet_multipliers:
    - [1.4309536649409116, 0.0]
    - [0.31392550166025535, 0.0]
    - [0.000704127724463052, 0.0]
    - [1.0846470775208682e-05, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2781428111499256e-09}
  stable: false
  collocation_multipliers:
  - [1.4309536649409116, 0.0]
  - [0.31392550166025535, 0.0]
  - [0.000704127724463052, 0.0]
  - [1.0846470775208682e-05, 0.0]
  arclength: 2.1532030205000003
  newton_iterations: 6
- parameter: 6.8352598055565466
  frequency_hz: 6.83525980556
  initial_state: [0.7167115150898005, -0.4926439490874728, 6.214746105924583, 58.18775898494008]
  metrics:
    stroke_amplitude_deg: 41.72723092676068
    mean_lift_N: 0.007230675629510659
    mean_lift_gf: 0.7373237170196406
    mean_drag_N: 0.006066692824096602
    lift_to_drag: 1.1918644703405412
    lift_coefficient: 1.6863288370673004
    aero_power_W: 0.013580613191137922
    damping_power_W: 0.00038173491223409035
    input_power_W: 0.013962348153139549
    rotation_amplitude_deg: 65.07100865942587
    alpha_midstroke_deg: 34.246778416355426
    flip_phase_deg: -7.762669861868216
    flip_duration: 0.41625000000000006
    floquet_multipliers:
    - [0.9337798581894854, 0.0]
    - [0.2870536743294744, 0.0]
    - [1.1924169741850795e-05, 0.0]
    - [0.0010369551453217728, 0.0]
    stable: true
    periodicity_residual: 4.379291039110813e-06
  verification: {status: verified, energy_balance_error: 3.5644102739150643e-09}
  stable: true
  collocation_multipliers:
  - [0.9353059712402593, 0.0]
  - [0.28679218106134835, 0.0]
  - [0.001041215160690809, 0.0]
  - [1.1892959007621195e-05, 0.0]
  arclength: 2.1703670830000004
  newton_iterations: 5
- parameter: 6.836478405713626
  frequency_hz: 6.83647840571
  initial_state: [0.7176080763184061, -0.49674314028535893, 6.293991739989943, 58.18531303512299]
  metrics:
    stroke_amplitude_deg: 41.7919979487679
    mean_lift_N: 0.007253608693733997
    mean_lift_gf: 0.7396622387598208
    mean_drag_N: 0.006103953080958412
    lift_to_drag: 1.1883460763094646
    lift_coefficient: 1.6858368157342711
    aero_power_W: 0.013668778696930709
    damping_power_W: 0.0003852372954348895
    input_power_W: 0.01405401635131228
    rotation_amplitude_deg: 65.10648041679026
    alpha_midstroke_deg: 34.26473457787436
    flip_phase_deg: -7.800560638371342
    flip_duration: 0.4215
    floquet_multipliers:
    - [0.5034928946315211, 0.0]
    - [0.2549141132351655, 0.0]
    - [0.001726973029223228, 0.0]
    - [1.4262575261772129e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.55405055098571e-08}
  stable: true
  collocation_multipliers:
  - [0.5034928946315211, 0.0]
  - [0.2549141132351655, 0.0]
  - [0.001726973029223228, 0.0]
  - [1.4262575261772129e-05, 0.0]
  arclength: 2.1926803642500006
  newton_iterations: 6
- parameter: 6.8394480696096265
  frequency_hz: 6.83944806961
  initial_state: [0.7186426073973973, -0.500842950550379, 6.371130158714223, 58.198717640480844]
  metrics:
    stroke_amplitude_deg: 41.863934993113496
    mean_lift_N: 0.007280193243215739
    mean_lift_gf: 0.7423731083719455
    mean_drag_N: 0.006140010854240486
    lift_to_drag: 1.1856971292139993
    lift_coefficient: 1.6847414883159233
    aero_power_W: 0.013758885679956916
    damping_power_W: 0.00038902365773191977
    input_power_W: 0.014147910654191652
    rotation_amplitude_deg: 65.13828577934893
    alpha_midstroke_deg: 34.23596194406019
    flip_phase_deg: -7.843664590093023
    flip_duration: 0.42550000000000004
    floquet_multipliers:
    - [0.2639886479340817, 0.0]
    - [0.22585641319608965, 0.0]
    - [0.0030349242063309055, 0.0]
    - [1.679532046166173e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.305280819638586e-08}
  stable: true
  collocation_multipliers:
  - [0.2639886479340817, 0.0]
  - [0.22585641319608965, 0.0]
  - [0.0030349242063309055, 0.0]
  - [1.679532046166173e-05, 0.0]
  arclength: 2.2149936455000008
  newton_iterations: 5
- parameter: 6.845564804906962
  frequency_hz: 6.84556480491
  initial_state: [0.7201764802039442, -0.5062491230483109, 6.470605494025346, 58.23404076602659]
  metrics:
    stroke_amplitude_deg: 41.96766189763142
    mean_lift_N: 0.007319933584078042
    mean_lift_gf: 0.7464254953606014
    mean_drag_N: 0.0061860916360261305
    lift_to_drag: 1.1832889027134228
    lift_coefficient: 1.6825639920994722
    aero_power_W: 0.013880488903761565
    damping_power_W: 0.0003943657275865636
    input_power_W: 0.014274856259921462
    rotation_amplitude_deg: 65.17621838643252
    alpha_midstroke_deg: 34.11123979637483
    flip_phase_deg: -7.90669492889659
    flip_duration: 0.43025
    floquet_multipliers:
    - [0.19330657196299575, 0.0]
    - [0.09793369360167589, 0.0]
    - [0.0075474746573106506, 0.0]
    - [2.0138523723759597e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1408684634499078e-07}
  stable: true
  collocation_multipliers:
  - [0.19330657196299575, 0.0]
  - [0.09793369360167589, 0.0]
  - [0.0075474746573106506, 0.0]
  - [2.0138523723759597e-05, 0.0]
  arclength: 2.244000911125001
  newton_iterations: 6
- parameter: 6.8535917472133345
  frequency_hz: 6.85359174721
  initial_state: [0.7218398768167493, -0.5115735641375091, 6.566979832264875, 58.28249040219319]
  metrics:
    stroke_amplitude_deg: 42.07787866365055
    mean_lift_N: 0.0073634503174980145
    mean_lift_gf: 0.7508629672210199
    mean_drag_N: 0.00623019355174724
    lift_to_drag: 1.1818975215357403
    lift_coefficient: 1.67976990572689
    aero_power_W: 0.014003227542328142
    damping_power_W: 0.00039994172013608104
    input_power_W: 0.014403172702693678
    rotation_amplitude_deg: 65.21110176635933
    alpha_midstroke_deg: 33.93783245714033
    flip_phase_deg: -7.974027669603953
    flip_duration: 0.2635
    floquet_multipliers:
    - [0.16301455825995664, 0.0]
    - [0.009956804797030521, 0.02483979136396625]
    - [0.009956804797030521, -0.02483979136396625]
    - [2.3578322941591797e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.3885219774604785e-07}
  stable: true
  collocation_multipliers:
  - [0.16301455825995664, 0.0]
  - [0.009956804797030521, 0.02483979136396625]
  - [0.009956804797030521, -0.02483979136396625]
  - [2.3578322941591797e-05, 0.0]
  arclength: 2.273008176750001
  newton_iterations: 5
- parameter: 6.86658707325247
  frequency_hz: 6.86658707325
  initial_state: [0.7242154792135367, -0.51858536317287, 6.692633668942202, 58.3593766251368]
  metrics:
    stroke_amplitude_deg: 42.23293428270228
    mean_lift_N: 0.007426248521817322
    mean_lift_gf: 0.7572666019300497
    mean_drag_N: 0.006286831828201264
    lift_to_drag: 1.1812386150532768
    lift_coefficient: 1.6753196162822
    aero_power_W: 0.0141692005776984
    damping_power_W: 0.00040767017405009417
    input_power_W: 0.014576851254928141
    rotation_amplitude_deg: 65.25409828631705
    alpha_midstroke_deg: 33.62110751333959
    flip_phase_deg: -8.068624750916122
    flip_duration: 0.255
    floquet_multipliers:
    - [0.1184697150248497, 0.0]
    - [-0.021124699944327308, 0.01758711339863733]
    - [-0.021124699944327308, -0.01758711339863733]
    - [2.859092764175952e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.3375193319489058e-06}
  stable: true
  collocation_multipliers:
  - [0.1184697150248497, 0.0]
  - [-0.021124699944327308, 0.01758711339863733]
  - [-0.021124699944327308, -0.01758711339863733]
  - [2.859092764175952e-05, 0.0]
  arclength: 2.3107176220625014
  newton_iterations: 5
- parameter: 6.887277539893944
  frequency_hz: 6.88727753989
  initial_state: [0.7276228189859631, -0.5278588670905142, 6.85803402165791, 58.4739653840353]
  metrics:
    stroke_amplitude_deg: 42.452446650594126
    mean_lift_N: 0.007517513240342057
    mean_lift_gf: 0.7665730132453037
    mean_drag_N: 0.006359637658525945
    lift_to_drag: 1.1820662817580219
    lift_coefficient: 1.668346115395754
    aero_power_W: 0.014395782853401706
    damping_power_W: 0.0004184310507973335
    input_power_W: 0.014814236795132628
    rotation_amplitude_deg: 65.30671955128038
    alpha_midstroke_deg: 33.14632054940292
    flip_phase_deg: -8.20156943545158
    flip_duration: 0.24725000000000003
    floquet_multipliers:
    - [0.0702127419964159, 0.0]
    - [-0.03022858743897732, 0.006190735386606653]
    - [-0.03022858743897732, -0.006190735386606653]
    - [3.567384805708562e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5451983051616322e-06}
  stable: true
  collocation_multipliers:
  - [0.0702127419964159, 0.0]
  - [-0.03022858743897732, 0.006190735386606653]
  - [-0.03022858743897732, -0.006190735386606653]
  - [3.567384805708562e-05, 0.0]
  arclength: 2.3597399009687514
  newton_iterations: 5
- parameter: 6.91946378735078
  frequency_hz: 6.91946378735
  initial_state: [0.732520790154798, -0.5401987730590336, 7.079368796443893, 58.63186915695894]
  metrics:
    stroke_amplitude_deg: 42.76484682251267
    mean_lift_N: 0.007650597193363418
    mean_lift_gf: 0.780143799703611
    mean_drag_N: 0.006454025351375287
    lift_to_drag: 1.1853993092439827
    lift_coefficient: 1.657636056230601
    aero_power_W: 0.014709303926774952
    damping_power_W: 0.0004335033604619152
    input_power_W: 0.015142862423741143
    rotation_amplitude_deg: 65.37224143694925
    alpha_midstroke_deg: 32.39090306039046
    flip_phase_deg: -8.387482930086621
    flip_duration: 0.23950000000000002
    floquet_multipliers:
    - [-0.03673727709082681, 0.06684020132407843]
    - [-0.03673727709082681, -0.06684020132407843]
    - [0.008106668190449345, 0.0]
    - [4.648277866271542e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.6410886352186494e-06}
  stable: true
  collocation_multipliers:
  - [-0.03673727709082681, 0.06684020132407843]
  - [-0.03673727709082681, -0.06684020132407843]
  - [0.008106668190449345, 0.0]
  - [4.648277866271542e-05, 0.0]
  arclength: 2.4234688635468764
  newton_iterations: 5
- parameter: 6.968389398390391
  frequency_hz: 6.96838939839
  initial_state: [0.7395354862946373, -0.5565937319664386, 7.3791457654901205, 58.82733635229792]
  metrics:
    stroke_amplitude_deg: 43.20912947594987
    mean_lift_N: 0.007844178018045394
    mean_lift_gf: 0.7998835502485959
    mean_drag_N: 0.006576487876001269
    lift_to_drag: 1.1927609638983967
    lift_coefficient: 1.641512355706725
    aero_power_W: 0.015146271273729877
    damping_power_W: 0.00045457208449268616
    input_power_W: 0.015600909656164178
    rotation_amplitude_deg: 65.45344479165914
    alpha_midstroke_deg: 31.25549270918085
    flip_phase_deg: -8.64443625165422
    flip_duration: 0.2315
    floquet_multipliers:
    - [-0.055012627811321116, 0.10720120398807727]
    - [-0.055012627811321116, -0.10720120398807727]
    - [0.0019447013558117293, 0.0]
    - [6.915090789547462e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.249620251415865e-06}
  stable: true
  collocation_multipliers:
  - [-0.055012627811321116, 0.10720120398807727]
  - [-0.055012627811321116, -0.10720120398807727]
  - [0.0019447013558117293, 0.0]
  - [6.915090789547462e-05, 0.0]
  arclength: 2.506316514898439
  newton_iterations: 5
- parameter: 7.040836011682589
  frequency_hz: 7.04083601168
  initial_state: [0.7495106571299115, -0.578243197715373, 7.791096065787168, 59.021286360366375]
  metrics:
    stroke_amplitude_deg: 43.838735552725424
    mean_lift_N: 0.008124234891858522
    mean_lift_gf: 0.828441403726912
    mean_drag_N: 0.006736158609501606
    lift_to_drag: 1.2060634796216023
    lift_coefficient: 1.6178212874089426
    aero_power_W: 0.01576101268434007
    damping_power_W: 0.00048387592701996154
    input_power_W: 0.016244651791558044
    rotation_amplitude_deg: 65.55377603141336
    alpha_midstroke_deg: 29.664498602031433
    flip_phase_deg: -8.992867603765077
    flip_duration: 0.22375
    floquet_multipliers:
    - [-0.06569936361366013, 0.125328765125124]
    - [-0.06569936361366013, -0.125328765125124]
    - [0.0005670768701436547, 0.0]
    - [0.0001497563466427673, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.457832430175822e-05}
  stable: true
  collocation_multipliers:
  - [-0.06569936361366013, 0.125328765125124]
  - [-0.06569936361366013, -0.125328765125124]
  - [0.0005670768701436547, 0.0]
  - [0.0001497563466427673, 0.0]
  arclength: 2.6140184616554705
  newton_iterations: 5
- parameter: 7.149304234386597
  frequency_hz: 7.14930423439
  initial_state: [0.7634018797535612, -0.6058210623596618, 8.381488698516451, 58.91546413524543]
  metrics:
    stroke_amplitude_deg: 44.72131928861543
    mean_lift_N: 0.008540159690999676
    mean_lift_gf: 0.8708539298332943
    mean_drag_N: 0.006954260544803465
    lift_to_drag: 1.2280471282286463
    lift_coefficient: 1.584972720465166
    aero_power_W: 0.016674935974645484
    damping_power_W: 0.0005234435338876964
    input_power_W: 0.017198799441450224
    rotation_amplitude_deg: 65.6754980066471
    alpha_midstroke_deg: 27.46200462854111
    flip_phase_deg: -9.448678942342756
    flip_duration: 0.217
    floquet_multipliers:
    - [-0.0982651572883001, 0.1839200100259015]
    - [-0.0982651572883001, -0.1839200100259015]
    - [0.0011279120166660613, 0.0]
    - [2.9355056158191147e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.4416408742558207e-05}
  stable: true
  collocation_multipliers:
  - [-0.0982651572883001, 0.1839200100259015]
  - [-0.0982651572883001, -0.1839200100259015]
  - [0.0011279120166660613, 0.0]
  - [2.9355056158191147e-05, 0.0]
  arclength: 2.754030992439611
  newton_iterations: 5
- parameter: 7.170124807449919
  frequency_hz: 7.17012480745
  initial_state: [0.7650346811872879, -0.6088074826077062, 8.498500481388435, 58.54383812700478]
  metrics:
    stroke_amplitude_deg: 44.83650294616154
    mean_lift_N: 0.008619799486086963
    mean_lift_gf: 0.878974928858169
    mean_drag_N: 0.00700159068451054
    lift_to_drag: 1.231120166044032
    lift_coefficient: 1.5823146155464856
    aero_power_W: 0.016879010243832527
    damping_power_W: 0.0005278828082856077
    input_power_W: 0.017407358003954536
    rotation_amplitude_deg: 65.69181157837568
    alpha_midstroke_deg: 27.07902411941669
    flip_phase_deg: -9.503692931022819
    flip_duration: 0.218
    floquet_multipliers:
    - [0.04281421801312419, 0.06050941333897873]
    - [0.04281421801312419, -0.06050941333897873]
    - [0.024909819136748855, 0.0]
    - [1.0326851743713246e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6710074917489645e-05}
  stable: true
  collocation_multipliers:
  - [0.04281421801312419, 0.06050941333897873]
  - [0.04281421801312419, -0.06050941333897873]
  - [0.024909819136748855, 0.0]
  - [1.0326851743713246e-05, 0.0]
  arclength: 2.776783028692034
  newton_iterations: 5
- parameter: 7.178239580627278
  frequency_hz: 7.17823958063
  initial_state: [0.7650823039939839, -0.6091587673850708, 8.551541746090807, 58.19752195302726]
  metrics:
    stroke_amplitude_deg: 44.851683412734765
    mean_lift_N: 0.00865092946481414
    mean_lift_gf: 0.882149303259945
    mean_drag_N: 0.0070252355894939575
    lift_to_drag: 1.2314077378061687
    lift_coefficient: 1.5833683067301094
    aero_power_W: 0.016978461539261476
    damping_power_W: 0.0005280362654864831
    input_power_W: 0.01750661385535313
    rotation_amplitude_deg: 65.69496539666656
    alpha_midstroke_deg: 26.9559834889027
    flip_phase_deg: -9.514116449300875
    flip_duration: 0.21975
    floquet_multipliers:
    - [0.44678261434480726, 0.0]
    - [-0.014004544460895682, 0.025841322548326738]
    - [-0.014004544460895682, -0.025841322548326738]
    - [3.667276932160662e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.628957840109411e-06}
  stable: true
  collocation_multipliers:
  - [0.44678261434480726, 0.0]
  - [-0.014004544460895682, 0.025841322548326738]
  - [-0.014004544460895682, -0.025841322548326738]
  - [3.667276932160662e-06, 0.0]
  arclength: 2.791571852256109
  newton_iterations: 5
- parameter: 7.182400203981567
  frequency_hz: 7.18240020398
  initial_state: [0.7649758943991043, -0.609289463118577, 8.579937937493673, 57.983402008463635]
  metrics:
    stroke_amplitude_deg: 44.85276264385634
    mean_lift_N: 0.008666436489651456
    mean_lift_gf: 0.8837305797241113
    mean_drag_N: 0.007037368744253898
    lift_to_drag: 1.23148818892398
    lift_coefficient: 1.584293108767657
    aero_power_W: 0.01703051972551285
    damping_power_W: 0.0005277446192030796
    input_power_W: 0.01755880108912742
    rotation_amplitude_deg: 65.6953649416418
    alpha_midstroke_deg: 26.884582632600186
    flip_phase_deg: -9.519645345415759
    flip_duration: 0.221
    floquet_multipliers:
    - [0.5344666666850791, 0.0]
    - [-0.013995304952010321, 0.0011261674896516998]
    - [-0.013995304952010321, -0.0011261674896516998]
    - [1.3129545862907161e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.056839750999705e-05}
  stable: true
  collocation_multipliers:
  - [0.5344666666850791, 0.0]
  - [-0.013995304952010321, 0.0011261674896516998]
  - [-0.013995304952010321, -0.0011261674896516998]
  - [1.3129545862907161e-05, 0.0]
  arclength: 2.8011845875727577
  newton_iterations: 5
- parameter: 7.18659387859996
  frequency_hz: 7.1865938786
  initial_state: [0.764743371368677, -0.6095562985343468, 8.618444070603454, 57.69645987229657]
  metrics:
    stroke_amplitude_deg: 44.849486978724535
    mean_lift_N: 0.008683678002068845
    mean_lift_gf: 0.8854887246989385
    mean_drag_N: 0.007054662446361465
    lift_to_drag: 1.2309133240737218
    lift_coefficient: 1.5858244764176945
    aero_power_W: 0.017099262024085772
    damping_power_W: 0.0005274194213524387
    input_power_W: 0.0176257644361141
    rotation_amplitude_deg: 65.69849597629891
    alpha_midstroke_deg: 26.811487302658875
    flip_phase_deg: -9.525973781115857
    flip_duration: 0.22275
    floquet_multipliers:
    - [0.5078544890453184, 0.0]
    - [-0.015952435151611946, 0.005792466885765825]
    - [-0.015952435151611946, -0.005792466885765825]
    - [9.43628088113759e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.202664130887674e-05}
  stable: true
  collocation_multipliers:
  - [0.5078544890453184, 0.0]
  - [-0.015952435151611946, 0.005792466885765825]
  - [-0.015952435151611946, -0.005792466885765825]
  - [9.43628088113759e-06, 0.0]
  arclength: 2.813681143484401
  newton_iterations: 5
- parameter: 7.193432581979488
  frequency_hz: 7.19343258198
  initial_state: [0.764577932351243, -0.610375232879783, 8.669930616961494, 57.35063137283779]
  metrics:
    stroke_amplitude_deg: 44.85298273901594
    mean_lift_N: 0.008709152287514989
    mean_lift_gf: 0.8880863788872845
    mean_drag_N: 0.00707423678286177
    lift_to_drag: 1.2311083944227041
    lift_coefficient: 1.5872065326903226
    aero_power_W: 0.017184101704473487
    damping_power_W: 0.0005271273718136045
    input_power_W: 0.01771171387561552
    rotation_amplitude_deg: 65.69990926027599
    alpha_midstroke_deg: 26.682720793776884
    flip_phase_deg: -9.5448646389849
    flip_duration: 0.22450000000000003
    floquet_multipliers:
    - [0.40861713765756685, 0.0]
    - [-0.007696214562420972, 0.0006324642789766759]
    - [-0.007696214562420972, -0.0006324642789766759]
    - [5.606556051226899e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7371677966057463e-05}
  stable: true
  collocation_multipliers:
  - [0.40861713765756685, 0.0]
  - [-0.007696214562420972, 0.0006324642789766759]
  - [-0.007696214562420972, -0.0006324642789766759]
  - [5.606556051226899e-05, 0.0]
  arclength: 2.8299266661695373
  newton_iterations: 6
- parameter: 7.199863034382582
  frequency_hz: 7.19986303438
  initial_state: [0.7644441369514636, -0.6116454278487348, 8.728261499653128, 57.004155796826865]
  metrics:
    stroke_amplitude_deg: 44.85982850572176
    mean_lift_N: 0.00873492298466114
    mean_lift_gf: 0.890714258657252
    mean_drag_N: 0.007096647805228019
    lift_to_drag: 1.230851977496505
    lift_coefficient: 1.5885758786773903
    aero_power_W: 0.017276064963619626
    damping_power_W: 0.0005272708817837655
    input_power_W: 0.017803511444440416
    rotation_amplitude_deg: 65.70277218657985
    alpha_midstroke_deg: 26.579860400617356
    flip_phase_deg: -9.5685565003209
    flip_duration: 0.2265
    floquet_multipliers:
    - [0.2989233386749432, 0.0]
    - [-0.00568001592810938, 0.021122077386735962]
    - [-0.00568001592810938, -0.021122077386735962]
    - [9.664737509922246e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.863168711002629e-06}
  stable: true
  collocation_multipliers:
  - [0.2989233386749432, 0.0]
  - [-0.00568001592810938, 0.021122077386735962]
  - [-0.00568001592810938, -0.021122077386735962]
  - [9.664737509922246e-06, 0.0]
  arclength: 2.8461721888546734
  newton_iterations: 6
- parameter: 7.206646191394542
  frequency_hz: 7.20664619139
  initial_state: [0.764406929340662, -0.6133666570321836, 8.791480181644532, 56.67209137464328]
  metrics:
    stroke_amplitude_deg: 44.8730746103159
    mean_lift_N: 0.008762418345206495
    mean_lift_gf: 0.8935180051502292
    mean_drag_N: 0.007119904185824539
    lift_to_drag: 1.230693295374977
    lift_coefficient: 1.5896389593474052
    aero_power_W: 0.017371488022576834
    damping_power_W: 0.0005278067124693486
    input_power_W: 0.017899179237967727
    rotation_amplitude_deg: 65.70728692661929
    alpha_midstroke_deg: 26.46830077042346
    flip_phase_deg: -9.598979378853345
    flip_duration: 0.22825
    floquet_multipliers:
    - [0.2136939473032218, 0.0]
    - [0.01359396967066087, 0.0]
    - [0.010694533113229801, 0.0]
    - [4.42168066579662e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.452646622518726e-06}
  stable: true
  collocation_multipliers:
  - [0.2136939473032218, 0.0]
  - [0.01359396967066087, 0.0]
  - [0.010694533113229801, 0.0]
  - [4.42168066579662e-05, 0.0]
  arclength: 2.8624177115398095
  newton_iterations: 6
- parameter: 7.21377603112888
  frequency_hz: 7.21377603113
  initial_state: [0.7644618792446308, -0.6154863263664486, 8.859026743598124, 56.35421936138781]
  metrics:
    stroke_amplitude_deg: 44.89236394290883
    mean_lift_N: 0.008791653930548527
    mean_lift_gf: 0.8964992051871462
    mean_drag_N: 0.0071439158574579786
    lift_to_drag: 1.2306491434064655
    lift_coefficient: 1.5904239110376515
    aero_power_W: 0.017470083881515035
    damping_power_W: 0.0005287076618941888
    input_power_W: 0.017998444080735226
    rotation_amplitude_deg: 65.71383954834023
    alpha_midstroke_deg: 26.319761479176133
    flip_phase_deg: -9.635337006409474
    flip_duration: 0.23
    floquet_multipliers:
    - [0.15186634141565003, 0.0]
    - [0.01479864981258321, 0.024211488552439986]
    - [0.01479864981258321, -0.024211488552439986]
    - [1.1244085855272425e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.9305150625197596e-05}
  stable: true
  collocation_multipliers:
  - [0.15186634141565003, 0.0]
  - [0.01479864981258321, 0.024211488552439986]
  - [0.01479864981258321, -0.024211488552439986]
  - [1.1244085855272425e-05, 0.0]
  arclength: 2.8786632342249456
  newton_iterations: 5
- parameter: 7.223671390327939
  frequency_hz: 7.22367139033
  initial_state: [0.7646713944868689, -0.6187461050048448, 8.951548198031027, 55.966359073461206]
  metrics:
    stroke_amplitude_deg: 44.92607370684444
    mean_lift_N: 0.00883211697187558
    mean_lift_gf: 0.9006252871139053
    mean_drag_N: 0.007175365093954709
    lift_to_drag: 1.2308944362032106
    lift_coefficient: 1.590979156442299
    aero_power_W: 0.01760065806287809
    damping_power_W: 0.0005303182782295383
    input_power_W: 0.01813105279391037
    rotation_amplitude_deg: 65.72096816132559
    alpha_midstroke_deg: 26.13271637519106
    flip_phase_deg: -9.690533018616922
    flip_duration: 0.23225
    floquet_multipliers:
    - [0.04450407893765329, 0.05899209832450369]
    - [0.04450407893765329, -0.05899209832450369]
    - [0.00040463835911936437, 0.000288423663976622]
    - [0.00040463835911936437, -0.000288423663976622]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.216677520638672e-06}
  stable: true
  collocation_multipliers:
  - [0.04450407893765329, 0.05899209832450369]
  - [0.04450407893765329, -0.05899209832450369]
  - [0.00040463835911936437, 0.000288423663976622]
  - [0.00040463835911936437, -0.000288423663976622]
  arclength: 2.8997824137156227
  newton_iterations: 6
- parameter: 7.233758103228395
  frequency_hz: 7.23375810323
  initial_state: [0.7649905105125349, -0.6224394322947646, 9.048449246292128, 55.60241398565747]
  metrics:
    stroke_amplitude_deg: 44.966855926124374
    mean_lift_N: 0.008874108428057314
    mean_lift_gf: 0.904907223981412
    mean_drag_N: 0.0072076244264502685
    lift_to_drag: 1.231211270594434
    lift_coefficient: 1.591198250319977
    aero_power_W: 0.01773412104492466
    damping_power_W: 0.000532387041894239
    input_power_W: 0.018266834563015026
    rotation_amplitude_deg: 65.72965760156835
    alpha_midstroke_deg: 25.966632438088627
    flip_phase_deg: -9.751504500399285
    flip_duration: 0.234
    floquet_multipliers:
    - [0.03653987885086679, 0.07824004318127815]
    - [0.03653987885086679, -0.07824004318127815]
    - [0.0008545391542833942, 0.0]
    - [0.00021390504097117415, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7872620185020958e-05}
  stable: true
  collocation_multipliers:
  - [0.03653987885086679, 0.07824004318127815]
  - [0.03653987885086679, -0.07824004318127815]
  - [0.0008545391542833942, 0.0]
  - [0.00021390504097117415, 0.0]
  arclength: 2.9209015932063
  newton_iterations: 6
- parameter: 7.243756395948516
  frequency_hz: 7.24375639595
  initial_state: [0.7653866918033015, -0.626456277052932, 9.148904452776996, 55.25834860518842]
  metrics:
    stroke_amplitude_deg: 45.0127786291645
    mean_lift_N: 0.008916853159044662
    mean_lift_gf: 0.9092659735021299
    mean_drag_N: 0.007240894722759194
    lift_to_drag: 1.231457368247281
    lift_coefficient: 1.5912003553257852
    aero_power_W: 0.017870335623191562
    damping_power_W: 0.0005348517877480413
    input_power_W: 0.018405133572229504
    rotation_amplitude_deg: 65.73932465974113
    alpha_midstroke_deg: 25.768204141044965
    flip_phase_deg: -9.81599111380498
    flip_duration: 0.23575000000000002
    floquet_multipliers:
    - [-0.006445841007947679, 0.09630639113559161]
    - [-0.006445841007947679, -0.09630639113559161]
    - [0.0025792450234907137, 0.0]
    - [5.581965626659682e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.925200726633738e-06}
  stable: true
  collocation_multipliers:
  - [-0.006445841007947679, 0.09630639113559161]
  - [-0.006445841007947679, -0.09630639113559161]
  - [0.0025792450234907137, 0.0]
  - [5.581965626659682e-05, 0.0]
  arclength: 2.942020772696977
  newton_iterations: 5
- parameter: 7.257417866316284
  frequency_hz: 7.25741786632
  initial_state: [0.7660506602914836, -0.6321943481551769, 9.285355858693201, 54.837279910216495]
  metrics:
    stroke_amplitude_deg: 45.08209298383631
    mean_lift_N: 0.008975528613618795
    mean_lift_gf: 0.9152492047354391
    mean_drag_N: 0.007284894127150575
    lift_to_drag: 1.2320739954431565
    lift_coefficient: 1.590743682025839
    aero_power_W: 0.018051981907116436
    damping_power_W: 0.0005385914515813831
    input_power_W: 0.018590425846498334
    rotation_amplitude_deg: 65.75389708643625
    alpha_midstroke_deg: 25.543713877820345
    flip_phase_deg: -9.907169264547607
    flip_duration: 0.23800000000000002
    floquet_multipliers:
    - [0.016507658882218258, 0.0949939403211691]
    - [0.016507658882218258, -0.0949939403211691]
    - [0.00027501163542957395, 0.00025907149125812347]
    - [0.00027501163542957395, -0.00025907149125812347]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.93484779224078e-06}
  stable: true
  collocation_multipliers:
  - [0.016507658882218258, 0.0949939403211691]
  - [0.016507658882218258, -0.0949939403211691]
  - [0.00027501163542957395, 0.00025907149125812347]
  - [0.00027501163542957395, -0.00025907149125812347]
  arclength: 2.9694757060348573
  newton_iterations: 7
- parameter: 7.2654658405192025
  frequency_hz: 7.26546584052
  initial_state: [0.7664971001526313, -0.6356367936898999, 9.364241431124945, 54.61486275983833]
  metrics:
    stroke_amplitude_deg: 45.125629871792874
    mean_lift_N: 0.009010021656512466
    mean_lift_gf: 0.9187665162428011
    mean_drag_N: 0.007309626172563916
    lift_to_drag: 1.2326241375148357
    lift_coefficient: 1.5902482331529648
    aero_power_W: 0.01815531839354472
    damping_power_W: 0.0005409025950055949
    input_power_W: 0.018696594367860447
    rotation_amplitude_deg: 65.7598438739872
    alpha_midstroke_deg: 25.39996584128353
    flip_phase_deg: -9.961656929794437
    flip_duration: 0.23900000000000002
    floquet_multipliers:
    - [-0.023267491548524505, 0.10805333495066975]
    - [-0.023267491548524505, -0.10805333495066975]
    - [-0.00013855149379840865, 0.00029715359478126724]
    - [-0.00013855149379840865, -0.00029715359478126724]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.997044503318826e-05}
  stable: true
  collocation_multipliers:
  - [-0.023267491548524505, 0.10805333495066975]
  - [-0.023267491548524505, -0.10805333495066975]
  - [-0.00013855149379840865, 0.00029715359478126724]
  - [-0.00013855149379840865, -0.00029715359478126724]
  arclength: 2.9859486660375856
  newton_iterations: 5
- parameter: 7.275814784542066
  frequency_hz: 7.27581478454
  initial_state: [0.7671121545512314, -0.6403348552678483, 9.471205431138051, 54.3280489279666]
  metrics:
    stroke_amplitude_deg: 45.185336788983975
    mean_lift_N: 0.009055729066122647
    mean_lift_gf: 0.9234273749060736
    mean_drag_N: 0.0073436585511022865
    lift_to_drag: 1.2331359094525682
    lift_coefficient: 1.589562741101779
    aero_power_W: 0.018295295744171363
    damping_power_W: 0.0005442191151102656
    input_power_W: 0.01883947143473028
    rotation_amplitude_deg: 65.77158320797285
    alpha_midstroke_deg: 25.275269579630823
    flip_phase_deg: -10.034136418308783
    flip_duration: 0.24050000000000002
    floquet_multipliers:
    - [-0.04075693279424313, 0.10984935389436164]
    - [-0.04075693279424313, -0.10984935389436164]
    - [0.00010665735928660389, 0.0002882480366019682]
    - [0.00010665735928660389, -0.0002882480366019682]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.304977159232824e-06}
  stable: true
  collocation_multipliers:
  - [-0.04075693279424313, 0.10984935389436164]
  - [-0.04075693279424313, -0.10984935389436164]
  - [0.00010665735928660389, 0.0002882480366019682]
  - [0.00010665735928660389, -0.0002882480366019682]
  arclength: 3.007363514041132
  newton_iterations: 5
- parameter: 7.289794722706398
  frequency_hz: 7.28979472271
  initial_state: [0.768022726493808, -0.6467416306185704, 9.613581497658135, 53.977583887672246]
  metrics:
    stroke_amplitude_deg: 45.26992985183349
    mean_lift_N: 0.009117529172028842
    mean_lift_gf: 0.9297292319017036
    mean_drag_N: 0.007387965109003797
    lift_to_drag: 1.2341056079051058
    lift_coefficient: 1.5883254389925143
    aero_power_W: 0.01847963776447338
    damping_power_W: 0.0005488754621825707
    input_power_W: 0.019028565812455326
    rotation_amplitude_deg: 65.78618019893366
    alpha_midstroke_deg: 25.156178938400675
    flip_phase_deg: -10.132389478722244
    flip_duration: 0.242
    floquet_multipliers:
    - [-0.031676218668137864, 0.11049820334912878]
    - [-0.031676218668137864, -0.11049820334912878]
    - [-0.00028670011925913065, 0.00012028732972387201]
    - [-0.00028670011925913065, -0.00012028732972387201]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.763518800783763e-06}
  stable: true
  collocation_multipliers:
  - [-0.031676218668137864, 0.11049820334912878]
  - [-0.031676218668137864, -0.11049820334912878]
  - [-0.00028670011925913065, 0.00012028732972387201]
  - [-0.00028670011925913065, -0.00012028732972387201]
  arclength: 3.0352028164457425
  newton_iterations: 5
- parameter: 7.308609813599013
  frequency_hz: 7.3086098136
  initial_state: [0.7693641275944316, -0.6555936148694941, 9.807149095801844, 53.544747329648196]
  metrics:
    stroke_amplitude_deg: 45.3908843845509
    mean_lift_N: 0.009201938730659059
    mean_lift_gf: 0.938336611448258
    mean_drag_N: 0.007447564111450149
    lift_to_drag: 1.2355635470813433
    lift_coefficient: 1.586299056640576
    aero_power_W: 0.018728405635012213
    damping_power_W: 0.000555574017123055
    input_power_W: 0.01928415303791535
    rotation_amplitude_deg: 65.80465857050208
    alpha_midstroke_deg: 25.088844779738068
    flip_phase_deg: -10.265757285647004
    flip_duration: 0.24400000000000002
    floquet_multipliers:
    - [-0.06858061517546934, 0.11028772458247019]
    - [-0.06858061517546934, -0.11028772458247019]
    - [7.086085918300053e-05, 0.000263710269611552]
    - [7.086085918300053e-05, -0.000263710269611552]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.991101643967486e-06}
  stable: true
  collocation_multipliers:
  - [-0.06858061517546934, 0.11028772458247019]
  - [-0.06858061517546934, -0.11028772458247019]
  - [7.086085918300053e-05, 0.000263710269611552]
  - [7.086085918300053e-05, -0.000263710269611552]
  arclength: 3.071393909571736
  newton_iterations: 7
- parameter: 7.319264523137795
  frequency_hz: 7.31926452314
  initial_state: [0.7701747509956257, -0.660706218784495, 9.91803847343786, 53.31549265532193]
  metrics:
    stroke_amplitude_deg: 45.46265323044176
    mean_lift_N: 0.009250450452865155
    mean_lift_gf: 0.9432834304135618
    mean_drag_N: 0.007481507026300915
    lift_to_drag: 1.2364421259440908
    lift_coefficient: 1.5850063648240404
    aero_power_W: 0.018870466948154557
    damping_power_W: 0.0005595872433476062
    input_power_W: 0.019430072439933117
    rotation_amplitude_deg: 65.81752288797823
    alpha_midstroke_deg: 25.05694598361764
    flip_phase_deg: -10.34154532583585
    flip_duration: 0.24500000000000002
    floquet_multipliers:
    - [-0.07458597934583641, 0.11010866374823518]
    - [-0.07458597934583641, -0.11010866374823518]
    - [3.479786401367364e-05, 0.00026171644050772074]
    - [3.479786401367364e-05, -0.00026171644050772074]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.39184916074841e-07}
  stable: true
  collocation_multipliers:
  - [-0.07458597934583641, 0.11010866374823518]
  - [-0.07458597934583641, -0.11010866374823518]
  - [3.479786401367364e-05, 0.00026171644050772074]
  - [3.479786401367364e-05, -0.00026171644050772074]
  arclength: 3.0931085654473325
  newton_iterations: 4
- parameter: 7.333410979043071
  frequency_hz: 7.33341097904
  initial_state: [0.771302072155132, -0.667542346829482, 10.065477928237412, 53.03004846537047]
  metrics:
    stroke_amplitude_deg: 45.56093545075995
    mean_lift_N: 0.009315363034084029
    mean_lift_gf: 0.949902671563075
    mean_drag_N: 0.007526257431401926
    lift_to_drag: 1.2377151750373816
    lift_coefficient: 1.5831243990682677
    aero_power_W: 0.01905883353705371
    damping_power_W: 0.0005650866443385472
    input_power_W: 0.019623777355384755
    rotation_amplitude_deg: 65.833239950764
    alpha_midstroke_deg: 25.043920350063654
    flip_phase_deg: -10.44175070857762
    flip_duration: 0.246
    floquet_multipliers:
    - [-0.08680661849608612, 0.10736418875842278]
    - [-0.08680661849608612, -0.10736418875842278]
    - [7.851869177908216e-05, 0.00024032326624141018]
    - [7.851869177908216e-05, -0.00024032326624141018]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.27821177936339e-06}
  stable: true
  collocation_multipliers:
  - [-0.08680661849608612, 0.10736418875842278]
  - [-0.08680661849608612, -0.10736418875842278]
  - [7.851869177908216e-05, 0.00024032326624141018]
  - [7.851869177908216e-05, -0.00024032326624141018]
  arclength: 3.1213376180856076
  newton_iterations: 5
- parameter: 7.352360159089575
  frequency_hz: 7.35236015909
  initial_state: [0.7728948360876858, -0.6767773944473247, 10.264009000405512, 52.67594623000837]
  metrics:
    stroke_amplitude_deg: 45.697666528780566
    mean_lift_N: 0.009403414164970956
    mean_lift_gf: 0.9588813881367191
    mean_drag_N: 0.007586034321869554
    lift_to_drag: 1.2395691564250022
    lift_coefficient: 1.580361865221524
    aero_power_W: 0.01931181465957367
    damping_power_W: 0.0005727260546311954
    input_power_W: 0.019884361603308517
    rotation_amplitude_deg: 65.85372485462311
    alpha_midstroke_deg: 25.004755565185707
    flip_phase_deg: -10.574970730319983
    flip_duration: 0.24675000000000002
    floquet_multipliers:
    - [-0.07853397513465357, 0.10864271554085536]
    - [-0.07853397513465357, -0.10864271554085536]
    - [-0.0001224452728163902, 0.00022481018989856555]
    - [-0.0001224452728163902, -0.00022481018989856555]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.007626189929237e-06}
  stable: true
  collocation_multipliers:
  - [-0.07853397513465357, 0.10864271554085536]
  - [-0.07853397513465357, -0.10864271554085536]
  - [-0.0001224452728163902, 0.00022481018989856555]
  - [-0.0001224452728163902, -0.00022481018989856555]
  arclength: 3.1580353865153654
  newton_iterations: 5
- parameter: 7.378191101353067
  frequency_hz: 7.37819110135
  initial_state: [0.77519693754824, -0.689361447845045, 10.534072549361314, 52.24424781775065]
  metrics:
    stroke_amplitude_deg: 45.89160285969138
    mean_lift_N: 0.009524902336971293
    mean_lift_gf: 0.9712697340040986
    mean_drag_N: 0.007665946024362418
    lift_to_drag: 1.2424953563071148
    lift_coefficient: 1.5761837656852704
    aero_power_W: 0.019655306727771688
    damping_power_W: 0.0005835144401595237
    input_power_W: 0.02023901144619545
    rotation_amplitude_deg: 65.88203761226553
    alpha_midstroke_deg: 24.990209807438585
    flip_phase_deg: -10.753098623078985
    flip_duration: 0.24750000000000003
    floquet_multipliers:
    - [-0.11159937663587181, 0.09964993028027958]
    - [-0.11159937663587181, -0.09964993028027958]
    - [3.9518913743049354e-05, 0.00022196183210053565]
    - [3.9518913743049354e-05, -0.00022196183210053565]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.401559198901269e-06}
  stable: true
  collocation_multipliers:
  - [-0.11159937663587181, 0.09964993028027958]
  - [-0.11159937663587181, -0.09964993028027958]
  - [3.9518913743049354e-05, 0.00022196183210053565]
  - [3.9518913743049354e-05, -0.00022196183210053565]
  arclength: 3.20574248547405
  newton_iterations: 8
- parameter: 7.392517106858665
  frequency_hz: 7.39251710686
  initial_state: [0.7765350403970659, -0.6964488870552638, 10.68748689851117, 52.01688225817566]
  metrics:
    stroke_amplitude_deg: 46.00373587828165
    mean_lift_N: 0.009593898958896589
    mean_lift_gf: 0.9783054314058918
    mean_drag_N: 0.007711302378856281
    lift_to_drag: 1.2441347113040495
    lift_coefficient: 1.5737539468570665
    aero_power_W: 0.01985122227666695
    damping_power_W: 0.0005898257133419053
    input_power_W: 0.020440740204107948
    rotation_amplitude_deg: 65.89696375539789
    alpha_midstroke_deg: 25.010575606956603
    flip_phase_deg: -10.850957307135255
    flip_duration: 0.24750000000000003
    floquet_multipliers:
    - [-0.14231547545568382, 0.08412119954938699]
    - [-0.14231547545568382, -0.08412119954938699]
    - [0.00048728615699482607, 0.0]
    - [8.587039383146462e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.5057473351512318e-05}
  stable: true
  collocation_multipliers:
  - [-0.14231547545568382, 0.08412119954938699]
  - [-0.14231547545568382, -0.08412119954938699]
  - [0.00048728615699482607, 0.0]
  - [8.587039383146462e-05, 0.0]
  arclength: 3.234366744849261
  newton_iterations: 5
- parameter: 7.411658081408074
  frequency_hz: 7.41165808141
  initial_state: [0.778382196559115, -0.7058446477469279, 10.891418657284065, 51.7378366812694]
  metrics:
    stroke_amplitude_deg: 46.15683036657971
    mean_lift_N: 0.0096867136988589
    mean_lift_gf: 0.9877699009201816
    mean_drag_N: 0.007770830250606469
    lift_to_drag: 1.2465481018714708
    lift_coefficient: 1.5703133669112934
    aero_power_W: 0.020111599650506393
    damping_power_W: 0.0005983729931248155
    input_power_W: 0.020709468862200982
    rotation_amplitude_deg: 65.91876260531059
    alpha_midstroke_deg: 24.97163290610039
    flip_phase_deg: -10.978961471709024
    flip_duration: 0.247
    floquet_multipliers:
    - [-0.08566306536540941, 0.10322941730739038]
    - [-0.08566306536540941, -0.10322941730739038]
    - [-0.00019839837983843763, 0.0001485145449932124]
    - [-0.00019839837983843763, -0.0001485145449932124]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.4326139582708368e-05}
  stable: true
  collocation_multipliers:
  - [-0.08566306536540941, 0.10322941730739038]
  - [-0.08566306536540941, -0.10322941730739038]
  - [-0.00019839837983843763, 0.0001485145449932124]
  - [-0.00019839837983843763, -0.0001485145449932124]
  arclength: 3.2715782820370354
  newton_iterations: 5
- parameter: 7.437703573583275
  frequency_hz: 7.43770357358
  initial_state: [0.7809988964994297, -0.7182882323544763, 11.16143157359898, 51.41542816347365]
  metrics:
    stroke_amplitude_deg: 46.36923162628061
    mean_lift_N: 0.00981300731179591
    mean_lift_gf: 1.0006482653909246
    mean_drag_N: 0.007847111229322638
    lift_to_drag: 1.2505248141669287
    lift_coefficient: 1.5652263964853736
    aero_power_W: 0.02045521335115974
    damping_power_W: 0.0006099588131746863
    input_power_W: 0.021066589656989404
    rotation_amplitude_deg: 65.94483493361534
    alpha_midstroke_deg: 24.97081678144242
    flip_phase_deg: -11.146509562727429
    flip_duration: 0.24400000000000002
    floquet_multipliers:
    - [-0.08883509032285417, 0.10140064685847824]
    - [-0.08883509032285417, -0.10140064685847824]
    - [-0.0002071685228310148, 0.00012810987985099263]
    - [-0.0002071685228310148, -0.00012810987985099263]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.728628971549605e-05}
  stable: true
  collocation_multipliers:
  - [-0.08883509032285417, 0.10140064685847824]
  - [-0.08883509032285417, -0.10140064685847824]
  - [-0.0002071685228310148, 0.00012810987985099263]
  - [-0.0002071685228310148, -0.00012810987985099263]
  arclength: 3.319953280381142
  newton_iterations: 6
- parameter: 7.4633483898145725
  frequency_hz: 7.46334838981
  initial_state: [0.7836917573643168, -0.7308111481980379, 11.439794005058891, 51.1028070274977]
  metrics:
    stroke_amplitude_deg: 46.58871602770635
    mean_lift_N: 0.009941895990830684
    mean_lift_gf: 1.0137912529590312
    mean_drag_N: 0.007926882010261666
    lift_to_drag: 1.254200072356382
    lift_coefficient: 1.5601015680934667
    aero_power_W: 0.020813849181662514
    damping_power_W: 0.0006222044206149921
    input_power_W: 0.021436372991075044
    rotation_amplitude_deg: 65.97562264342241
    alpha_midstroke_deg: 24.95303282561676
    flip_phase_deg: -11.308934191274327
    flip_duration: 0.23950000000000002
    floquet_multipliers:
    - [-0.21891921169501305, 0.004861171768756764]
    - [-0.21891921169501305, -0.004861171768756764]
    - [0.0011727592226456484, 0.0]
    - [1.8529074274260335e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4899386088812521e-05}
  stable: true
  collocation_multipliers:
  - [-0.21891921169501305, 0.004861171768756764]
  - [-0.21891921169501305, -0.004861171768756764]
  - [0.0011727592226456484, 0.0]
  - [1.8529074274260335e-05, 0.0]
  arclength: 3.368328278725248
  newton_iterations: 5
- parameter: 7.49847727743325
  frequency_hz: 7.49847727743
  initial_state: [0.7875366543223032, -0.7477108895218275, 11.822068555425144, 50.725205488437055]
  metrics:
    stroke_amplitude_deg: 46.89911609657982
    mean_lift_N: 0.010121449127533334
    mean_lift_gf: 1.0321005774177048
    mean_drag_N: 0.008034664445567082
    lift_to_drag: 1.259722692354325
    lift_coefficient: 1.5526722559497756
    aero_power_W: 0.0213091213981599
    damping_power_W: 0.0006393709746261835
    input_power_W: 0.021947625680588986
    rotation_amplitude_deg: 66.01478602739557
    alpha_midstroke_deg: 24.96101430396435
    flip_phase_deg: -11.522064289190956
    flip_duration: 0.23025000000000004
    floquet_multipliers:
    - [-0.08640571286004112, 0.09599165374037943]
    - [-0.08640571286004112, -0.09599165374037943]
    - [-0.00022339526100333053, 9.75477561863167e-05]
    - [-0.00022339526100333053, -9.75477561863167e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.948910965184072e-05}
  stable: true
  collocation_multipliers:
  - [-0.08640571286004112, 0.09599165374037943]
  - [-0.08640571286004112, -0.09599165374037943]
  - [-0.00022339526100333053, 9.75477561863167e-05]
  - [-0.00022339526100333053, -9.75477561863167e-05]
  arclength: 3.4312157765725866
  newton_iterations: 7
- parameter: 7.517987308458638
  frequency_hz: 7.51798730846
  initial_state: [0.7897518925174031, -0.7567563079742976, 12.028533218834978, 50.55634467812372]
  metrics:
    stroke_amplitude_deg: 47.07454583211676
    mean_lift_N: 0.010221341215594424
    mean_lift_gf: 1.042286735592116
    mean_drag_N: 0.008090868245598695
    lift_to_drag: 1.2633182132405472
    lift_coefficient: 1.5482639571769372
    aero_power_W: 0.021576414066526172
    damping_power_W: 0.0006488023251908818
    input_power_W: 0.022225653759893008
    rotation_amplitude_deg: 66.03357100273449
    alpha_midstroke_deg: 24.973134936114338
    flip_phase_deg: -11.634227706365737
    flip_duration: 0.22475
    floquet_multipliers:
    - [-0.13881295710021319, 0.07938268113460593]
    - [-0.13881295710021319, -0.07938268113460593]
    - [-6.446326770977737e-05, 0.00018381796611397356]
    - [-6.446326770977737e-05, -0.00018381796611397356]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9678529175281086e-05}
  stable: true
  collocation_multipliers:
  - [-0.13881295710021319, 0.07938268113460593]
  - [-0.13881295710021319, -0.07938268113460593]
  - [-6.446326770977737e-05, 0.00018381796611397356]
  - [-6.446326770977737e-05, -0.00018381796611397356]
  arclength: 3.4689482752809897
  newton_iterations: 5
- parameter: 7.543946691043212
  frequency_hz: 7.54394669104
  initial_state: [0.7927931909466939, -0.7689378282108484, 12.313966139315491, 50.33112655594758]
  metrics:
    stroke_amplitude_deg: 47.31660897305377
    mean_lift_N: 0.010358217314581794
    mean_lift_gf: 1.0562442133227752
    mean_drag_N: 0.008169644350418916
    lift_to_drag: 1.2678908493795882
    lift_coefficient: 1.5423152136472036
    aero_power_W: 0.021950696788559588
    damping_power_W: 0.0006620176129223723
    input_power_W: 0.022612170766329633
    rotation_amplitude_deg: 66.06270424608314
    alpha_midstroke_deg: 24.95698361495885
    flip_phase_deg: -11.780351754036177
    flip_duration: 0.21825
    floquet_multipliers:
    - [-0.22489898651731915, 0.006413504424861711]
    - [-0.22489898651731915, -0.006413504424861711]
    - [0.0005143401860696759, 0.0]
    - [3.5559626942417174e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.404170559056314e-05}
  stable: true
  collocation_multipliers:
  - [-0.22489898651731915, 0.006413504424861711]
  - [-0.22489898651731915, -0.006413504424861711]
  - [0.0005143401860696759, 0.0]
  - [3.5559626942417174e-05, 0.0]
  arclength: 3.5180005236019136
  newton_iterations: 5
- parameter: 7.57911608609865
  frequency_hz: 7.5791160861
  initial_state: [0.797058268824707, -0.7849859735979731, 12.698291765820988, 50.07502970363517]
  metrics:
    stroke_amplitude_deg: 47.652450101671626
    mean_lift_N: 0.010546040564015808
    mean_lift_gf: 1.0753968545849815
    mean_drag_N: 0.008273559611988883
    lift_to_drag: 1.274667864691996
    lift_coefficient: 1.5338907202269234
    aero_power_W: 0.022457726475590453
    damping_power_W: 0.0006800666298525846
    input_power_W: 0.023137121887599914
    rotation_amplitude_deg: 66.09982559695985
    alpha_midstroke_deg: 24.92966043139725
    flip_phase_deg: -11.967779423768738
    flip_duration: 0.21050000000000002
    floquet_multipliers:
    - [-0.10899251948390049, 0.08568142888610991]
    - [-0.10899251948390049, -0.08568142888610991]
    - [-0.00015545346667998088, 0.00014960859069714473]
    - [-0.00015545346667998088, -0.00014960859069714473]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.901042949009769e-05}
  stable: true
  collocation_multipliers:
  - [-0.10899251948390049, 0.08568142888610991]
  - [-0.10899251948390049, -0.08568142888610991]
  - [-0.00015545346667998088, 0.00014960859069714473]
  - [-0.00015545346667998088, -0.00014960859069714473]
  arclength: 3.581768446419115
  newton_iterations: 6
- parameter: 7.614183338164158
  frequency_hz: 7.61418333816
  initial_state: [0.8014801926116599, -0.800285757143203, 13.073769818950211, 49.8852192785952]
  metrics:
    stroke_amplitude_deg: 47.9948638567071
    mean_lift_N: 0.010734956528470608
    mean_lift_gf: 1.0946609217694736
    mean_drag_N: 0.008371431373104976
    lift_to_drag: 1.2823322619545046
    lift_coefficient: 1.5250239828614385
    aero_power_W: 0.02295509723849736
    damping_power_W: 0.000697926946025336
    input_power_W: 0.023655553070781002
    rotation_amplitude_deg: 66.13622292989086
    alpha_midstroke_deg: 24.9200618120723
    flip_phase_deg: -12.1416631459328
    flip_duration: 0.20425000000000001
    floquet_multipliers:
    - [-0.18920632933977458, 0.032611767944630415]
    - [-0.18920632933977458, -0.032611767944630415]
    - [0.00010232334353456014, 0.00011238916404384915]
    - [0.00010232334353456014, -0.00011238916404384915]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010690455009602547}
  stable: true
  collocation_multipliers:
  - [-0.18920632933977458, 0.032611767944630415]
  - [-0.18920632933977458, -0.032611767944630415]
  - [0.00010232334353456014, 0.00011238916404384915]
  - [0.00010232334353456014, -0.00011238916404384915]
  arclength: 3.645536369236316
  newton_iterations: 6
- parameter: 7.649086847751708
  frequency_hz: 7.64908684775
  initial_state: [0.8060317831537347, -0.8155582982850005, 13.466107093090487, 49.689466286697254]
  metrics:
    stroke_amplitude_deg: 48.3501985690787
    mean_lift_N: 0.010930293114177002
    mean_lift_gf: 1.1145797101127297
    mean_drag_N: 0.008475739061510659
    lift_to_drag: 1.2895976427368754
    lift_coefficient: 1.5161028763625004
    aero_power_W: 0.02348514700653182
    damping_power_W: 0.0007167328916031555
    input_power_W: 0.024202840614519452
    rotation_amplitude_deg: 66.17308508306303
    alpha_midstroke_deg: 24.945144847473195
    flip_phase_deg: -12.306947711037628
    flip_duration: 0.1985
    floquet_multipliers:
    - [-0.23750645966467662, 0.04360887538117609]
    - [-0.23750645966467662, -0.04360887538117609]
    - [0.0005330996635894182, 0.0]
    - [2.586363421492895e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.969436479695659e-05}
  stable: true
  collocation_multipliers:
  - [-0.23750645966467662, 0.04360887538117609]
  - [-0.23750645966467662, -0.04360887538117609]
  - [0.0005330996635894182, 0.0]
  - [2.586363421492895e-05, 0.0]
  arclength: 3.7093042920535173
  newton_iterations: 6
- parameter: 7.683923172841522
  frequency_hz: 7.68392317284
  initial_state: [0.8107538771519631, -0.8302765229218977, 13.859270854544265, 49.53155442548465]
  metrics:
    stroke_amplitude_deg: 48.71560332026853
    mean_lift_N: 0.011129089665824064
    mean_lift_gf: 1.134851316792591
    mean_drag_N: 0.008579007701044947
    lift_to_drag: 1.2972467275520116
    lift_coefficient: 1.5068499701385933
    aero_power_W: 0.02402332647089033
    damping_power_W: 0.0007358114512263246
    input_power_W: 0.02475820956810877
    rotation_amplitude_deg: 66.211130198521
    alpha_midstroke_deg: 24.93272628369308
    flip_phase_deg: -12.460224156249426
    flip_duration: 0.19375
    floquet_multipliers:
    - [-0.24891792732957577, 0.08239268767548441]
    - [-0.24891792732957577, -0.08239268767548441]
    - [0.0006342548714512507, 0.0]
    - [1.736270966653728e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.7496815160661195e-05}
  stable: true
  collocation_multipliers:
  - [-0.24891792732957577, 0.08239268767548441]
  - [-0.24891792732957577, -0.08239268767548441]
  - [0.0006342548714512507, 0.0]
  - [1.736270966653728e-05, 0.0]
  arclength: 3.7730722148707185
  newton_iterations: 6
- parameter: 7.7187468403128685
  frequency_hz: 7.71874684031
  initial_state: [0.8155887116536644, -0.8443834127783436, 14.253848051314096, 49.397186847443535]
  metrics:
    stroke_amplitude_deg: 49.08818376533544
    mean_lift_N: 0.011331176535487746
    mean_lift_gf: 1.1554584425351926
    mean_drag_N: 0.008681843873054379
    lift_to_drag: 1.305157832964036
    lift_coefficient: 1.4974076760294592
    aero_power_W: 0.024571013615261362
    damping_power_W: 0.0007549533539411169
    input_power_W: 0.02532333617691033
    rotation_amplitude_deg: 66.24877648038697
    alpha_midstroke_deg: 24.940074149759333
    flip_phase_deg: -12.601532169317636
    flip_duration: 0.18950000000000003
    floquet_multipliers:
    - [-0.204060441241445, 0.0035495176350124314]
    - [-0.204060441241445, -0.0035495176350124314]
    - [0.00040105312763099546, 0.0]
    - [4.1639675720834984e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010388806094787085}
  stable: true
  collocation_multipliers:
  - [-0.204060441241445, 0.0035495176350124314]
  - [-0.204060441241445, -0.0035495176350124314]
  - [0.00040105312763099546, 0.0]
  - [4.1639675720834984e-05, 0.0]
  arclength: 3.8368401376879198
  newton_iterations: 6
- parameter: 7.753504292842667
  frequency_hz: 7.75350429284
  initial_state: [0.8205664945535313, -0.8573428719100104, 14.637839405820348, 49.31232655270633]
  metrics:
    stroke_amplitude_deg: 49.4654269664913
    mean_lift_N: 0.011534282311658229
    mean_lift_gf: 1.1761694678262433
    mean_drag_N: 0.0087799982544341
    lift_to_drag: 1.313699841094291
    lift_coefficient: 1.4876595706072488
    aero_power_W: 0.025112397546288977
    damping_power_W: 0.0007736321638938338
    input_power_W: 0.025884569258123262
    rotation_amplitude_deg: 66.28104198136106
    alpha_midstroke_deg: 24.89382024874493
    flip_phase_deg: -12.726098012633406
    flip_duration: 0.18575
    floquet_multipliers:
    - [-0.1571305233080152, 0.04789006073865592]
    - [-0.1571305233080152, -0.04789006073865592]
    - [9.139871774563918e-05, 0.00012742996883149016]
    - [9.139871774563918e-05, -0.00012742996883149016]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.642172542975479e-05}
  stable: true
  collocation_multipliers:
  - [-0.1571305233080152, 0.04789006073865592]
  - [-0.1571305233080152, -0.04789006073865592]
  - [9.139871774563918e-05, 0.00012742996883149016]
  - [9.139871774563918e-05, -0.00012742996883149016]
  arclength: 3.900608060505121
  newton_iterations: 5
- parameter: 7.801985295933539
  frequency_hz: 7.80198529593
  initial_state: [0.8273751301050983, -0.8716750257833699, 15.147709251284686, 49.20483320182218]
  metrics:
    stroke_amplitude_deg: 49.976860981719526
    mean_lift_N: 0.01182050574653522
    mean_lift_gf: 1.2053561355340732
    mean_drag_N: 0.008915642317605579
    lift_to_drag: 1.3258165060293472
    lift_coefficient: 1.4750285450303509
    aero_power_W: 0.025872314359826606
    damping_power_W: 0.0007975581823202581
    input_power_W: 0.026672162958790963
    rotation_amplitude_deg: 66.32683869227165
    alpha_midstroke_deg: 24.881294629995867
    flip_phase_deg: -12.848630459926735
    flip_duration: 0.18250000000000002
    floquet_multipliers:
    - [-0.16962629604928026, 0.03296058258765361]
    - [-0.16962629604928026, -0.03296058258765361]
    - [0.0009577025827859849, 0.0]
    - [2.1389448994780576e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.587292480316326e-05}
  stable: true
  collocation_multipliers:
  - [-0.16962629604928026, 0.03296058258765361]
  - [-0.16962629604928026, -0.03296058258765361]
  - [0.0009577025827859849, 0.0]
  - [2.1389448994780576e-05, 0.0]
  arclength: 3.9835063601674827
  newton_iterations: 6
- parameter: 7.831527885800752
  frequency_hz: 7.8315278858
  initial_state: [0.8292869546534024, -0.8657134526656336, 15.352533970661355, 48.72752664130287]
  metrics:
    stroke_amplitude_deg: 50.13732624729008
    mean_lift_N: 0.011991569831549245
    mean_lift_gf: 1.2227998176287769
    mean_drag_N: 0.009019896552795456
    lift_to_drag: 1.3294575787382843
    lift_coefficient: 1.4756157255440805
    aero_power_W: 0.026372417862654454
    damping_power_W: 0.0008011500827207514
    input_power_W: 0.027172808116914707
    rotation_amplitude_deg: 66.3376759269844
    alpha_midstroke_deg: 24.909947735250338
    flip_phase_deg: -12.74469243961665
    flip_duration: 0.18475
    floquet_multipliers:
    - [0.12408281370195573, 0.0]
    - [0.0465467417549209, 0.0]
    - [0.015107242817585674, 0.0]
    - [6.630199649536383e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.796282435105268e-05}
  stable: true
  collocation_multipliers:
  - [0.12408281370195573, 0.0]
  - [0.0465467417549209, 0.0]
  - [0.015107242817585674, 0.0]
  - [6.630199649536383e-06, 0.0]
  arclength: 4.024955509998663
  newton_iterations: 6
- parameter: 7.840660804691849
  frequency_hz: 7.84066080469
  initial_state: [0.8288419581677522, -0.858936144731993, 15.365353776565021, 48.30997407173983]
  metrics:
    stroke_amplitude_deg: 50.11752868538454
    mean_lift_N: 0.012036421420781875
    mean_lift_gf: 1.2273734069006108
    mean_drag_N: 0.009051914357859092
    lift_to_drag: 1.3297100419793035
    lift_coefficient: 1.4788540954488851
    aero_power_W: 0.02651213270673014
    damping_power_W: 0.0007973132452547256
    input_power_W: 0.027312336613331767
    rotation_amplitude_deg: 66.33189492887801
    alpha_midstroke_deg: 24.896855504048986
    flip_phase_deg: -12.669578514395866
    flip_duration: 0.1875
    floquet_multipliers:
    - [-0.006950789422748012, 0.07252114889422108]
    - [-0.006950789422748012, -0.07252114889422108]
    - [0.006478106785462389, 0.0]
    - [1.6701179650459105e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010583720418449385}
  stable: true
  collocation_multipliers:
  - [-0.006950789422748012, 0.07252114889422108]
  - [-0.006950789422748012, -0.07252114889422108]
  - [0.006478106785462389, 0.0]
  - [1.6701179650459105e-05, 0.0]
  arclength: 4.045680084914253
  newton_iterations: 7
- parameter: 7.8452369518184435
  frequency_hz: 7.84523695182
  initial_state: [0.8286698246200686, -0.8569652561302644, 15.401498820899969, 48.04319455066915]
  metrics:
    stroke_amplitude_deg: 50.12028976221729
    mean_lift_N: 0.012064379322783855
    mean_lift_gf: 1.2302243194958375
    mean_drag_N: 0.009077729280122713
    lift_to_drag: 1.329008494360031
    lift_coefficient: 1.480397278576349
    aero_power_W: 0.026622161386659248
    damping_power_W: 0.0007970132637501153
    input_power_W: 0.027416246458746064
    rotation_amplitude_deg: 66.33491084246788
    alpha_midstroke_deg: 24.91380421945595
    flip_phase_deg: -12.647407618773952
    flip_duration: 0.1885
    floquet_multipliers:
    - [-0.0898836988825846, 0.024113773011454752]
    - [-0.0898836988825846, -0.024113773011454752]
    - [0.0027860549893467287, 0.0]
    - [2.3526856468984135e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010680498031362008}
  stable: true
  collocation_multipliers:
  - [-0.0898836988825846, 0.024113773011454752]
  - [-0.0898836988825846, -0.024113773011454752]
  - [0.0027860549893467287, 0.0]
  - [2.3526856468984135e-05, 0.0]
  arclength: 4.058114829863608
  newton_iterations: 4
- parameter: 7.852328933149313
  frequency_hz: 7.85232893315
  initial_state: [0.8285013625911157, -0.8539910355125706, 15.4326394824525, 47.693295052077026]
  metrics:
    stroke_amplitude_deg: 50.121711034049916
    mean_lift_N: 0.012100301261602
    mean_lift_gf: 1.2338873378372839
    mean_drag_N: 0.009102042654028628
    lift_to_drag: 1.329405027150287
    lift_coefficient: 1.4820402884725734
    aero_power_W: 0.026737296183296046
    damping_power_W: 0.0007955573739583632
    input_power_W: 0.0275324307505165
    rotation_amplitude_deg: 66.33462380748503
    alpha_midstroke_deg: 24.89836374005167
    flip_phase_deg: -12.622420099742722
    flip_duration: 0.19025
    floquet_multipliers:
    - [0.2575246170394166, 0.0]
    - [0.008972710730957387, 0.0]
    - [7.924900117544725e-06, 0.0004950228742504815]
    - [7.924900117544725e-06, -0.0004950228742504815]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.535668033601479e-05}
  stable: true
  collocation_multipliers:
  - [0.2575246170394166, 0.0]
  - [0.008972710730957387, 0.0]
  - [7.924900117544725e-06, 0.0004950228742504815]
  - [7.924900117544725e-06, -0.0004950228742504815]
  arclength: 4.074279998297769
  newton_iterations: 5
- parameter: 7.861009215001837
  frequency_hz: 7.861009215
  initial_state: [0.828426342973214, -0.8518737651648989, 15.491822775174276, 47.25643438469912]
  metrics:
    stroke_amplitude_deg: 50.13745066487216
    mean_lift_N: 0.01214729479795804
    mean_lift_gf: 1.238679344930026
    mean_drag_N: 0.009135573459441477
    lift_to_drag: 1.329669653677186
    lift_coefficient: 1.4835802269845209
    aero_power_W: 0.02689705749371419
    damping_power_W: 0.0007951453074669933
    input_power_W: 0.02769157805829392
    rotation_amplitude_deg: 66.33647363512259
    alpha_midstroke_deg: 24.883784130453304
    flip_phase_deg: -12.610016641189675
    flip_duration: 0.192
    floquet_multipliers:
    - [-0.08718866871007269, 0.02929356433055757]
    - [-0.08718866871007269, -0.02929356433055757]
    - [-0.000251651857498973, 5.478850753260533e-05]
    - [-0.000251651857498973, -5.478850753260533e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.2560754246219234e-05}
  stable: true
  collocation_multipliers:
  - [-0.08718866871007269, 0.02929356433055757]
  - [-0.08718866871007269, -0.02929356433055757]
  - [-0.000251651857498973, 5.478850753260533e-05]
  - [-0.000251651857498973, -5.478850753260533e-05]
  arclength: 4.095294717262178
  newton_iterations: 5
- parameter: 7.87235307014002
  frequency_hz: 7.87235307014
  initial_state: [0.8284927732879106, -0.8503613183600555, 15.574590978950999, 46.715331942048365]
  metrics:
    stroke_amplitude_deg: 50.16861406200776
    mean_lift_N: 0.012208058189407829
    mean_lift_gf: 1.2448754864717135
    mean_drag_N: 0.00917508153954559
    lift_to_drag: 1.330566724316267
    lift_coefficient: 1.4848610913535742
    aero_power_W: 0.02709537888456951
    damping_power_W: 0.0007952660450812721
    input_power_W: 0.027892696589003445
    rotation_amplitude_deg: 66.33698070159028
    alpha_midstroke_deg: 24.918662987332354
    flip_phase_deg: -12.61227120933565
    flip_duration: 0.19400000000000003
    floquet_multipliers:
    - [-0.11405829316308766, 0.0024557716857869613]
    - [-0.11405829316308766, -0.0024557716857869613]
    - [-7.683151356366991e-05, 0.0001920465349738157]
    - [-7.683151356366991e-05, -0.0001920465349738157]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.3555432194042e-05}
  stable: true
  collocation_multipliers:
  - [-0.11405829316308766, 0.0024557716857869613]
  - [-0.11405829316308766, -0.0024557716857869613]
  - [-7.683151356366991e-05, 0.0001920465349738157]
  - [-7.683151356366991e-05, -0.0001920465349738157]
  arclength: 4.122613851915909
  newton_iterations: 5
- parameter: 7.887021968222838
  frequency_hz: 7.88702196822
  initial_state: [0.8287822625934529, -0.8502451922177965, 15.70399675138572, 46.02480648443637]
  metrics:
    stroke_amplitude_deg: 50.22726647712797
    mean_lift_N: 0.012289954524130436
    mean_lift_gf: 1.2532265885017244
    mean_drag_N: 0.009228890070980145
    lift_to_drag: 1.3316828383052994
    lift_coefficient: 1.4857907824591239
    aero_power_W: 0.0273688038343333
    damping_power_W: 0.0007970735750301371
    input_power_W: 0.02816855834105485
    rotation_amplitude_deg: 66.34601441920411
    alpha_midstroke_deg: 24.87161636124381
    flip_phase_deg: -12.637987719618188
    flip_duration: 0.19625
    floquet_multipliers:
    - [-0.12059758042724475, 0.010142412648642261]
    - [-0.12059758042724475, -0.010142412648642261]
    - [0.0002682483865079371, 0.0]
    - [0.00013993826922221073, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.517461486501976e-05}
  stable: true
  collocation_multipliers:
  - [-0.12059758042724475, 0.010142412648642261]
  - [-0.12059758042724475, -0.010142412648642261]
  - [0.0002682483865079371, 0.0]
  - [0.00013993826922221073, 0.0]
  arclength: 4.158128726965759
  newton_iterations: 5
- parameter: 7.905377275140164
  frequency_hz: 7.90537727514
  initial_state: [0.8293436781342948, -0.8522925911331227, 15.899607687172276, 45.17150587040313]
  metrics:
    stroke_amplitude_deg: 50.32273026343347
    mean_lift_N: 0.012398481004704056
    mean_lift_gf: 1.2642932096795598
    mean_drag_N: 0.009303090873335683
    lift_to_drag: 1.3327270660378383
    lift_coefficient: 1.4863033569809754
    aero_power_W: 0.027744684451083867
    damping_power_W: 0.0008014803162293389
    input_power_W: 0.028544431437047144
    rotation_amplitude_deg: 66.35690719094578
    alpha_midstroke_deg: 24.891938825208978
    flip_phase_deg: -12.693737136603213
    flip_duration: 0.19825
    floquet_multipliers:
    - [-0.13159440092843394, 0.02882258563506748]
    - [-0.13159440092843394, -0.02882258563506748]
    - [0.0009575446677519523, 0.0]
    - [3.097701081968871e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.072393734255388e-05}
  stable: true
  collocation_multipliers:
  - [-0.13159440092843394, 0.02882258563506748]
  - [-0.13159440092843394, -0.02882258563506748]
  - [0.0009575446677519523, 0.0]
  - [3.097701081968871e-05, 0.0]
  arclength: 4.204298064530565
  newton_iterations: 6
- parameter: 7.9245093911319175
  frequency_hz: 7.92450939113
  initial_state: [0.8301404886724695, -0.8555864677700125, 16.102362710402634, 44.34955272115447]
  metrics:
    stroke_amplitude_deg: 50.433451285570165
    mean_lift_N: 0.012510098260724446
    mean_lift_gf: 1.27567500224077
    mean_drag_N: 0.009372433148258197
    lift_to_drag: 1.3347759394847605
    lift_coefficient: 1.485905345854571
    aero_power_W: 0.028114347396844784
    damping_power_W: 0.000806579294348578
    input_power_W: 0.028920132625420276
    rotation_amplitude_deg: 66.37026908350748
    alpha_midstroke_deg: 24.882278135074777
    flip_phase_deg: -12.769574062566882
    flip_duration: 0.2
    floquet_multipliers:
    - [-0.11052806827738723, 0.044647269660932146]
    - [-0.11052806827738723, -0.044647269660932146]
    - [0.00048765080328692597, 0.0]
    - [7.631883938556942e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.745719680373694e-05}
  stable: true
  collocation_multipliers:
  - [-0.11052806827738723, 0.044647269660932146]
  - [-0.11052806827738723, -0.044647269660932146]
  - [0.00048765080328692597, 0.0]
  - [7.631883938556942e-05, 0.0]
  arclength: 4.250467402095372
  newton_iterations: 6
- parameter: 7.94296486675253
  frequency_hz: 7.94296486675
  initial_state: [0.831051696899606, -0.8598146022221224, 16.30861144683733, 43.59153956975338]
  metrics:
    stroke_amplitude_deg: 50.5518140464381
    mean_lift_N: 0.01261973354889288
    mean_lift_gf: 1.286854690326756
    mean_drag_N: 0.00943887741024099
    lift_to_drag: 1.3369951743626551
    lift_coefficient: 1.4849915545170091
    aero_power_W: 0.028475668662960363
    damping_power_W: 0.0008123883046359211
    input_power_W: 0.029288481635147176
    rotation_amplitude_deg: 66.38547234275828
    alpha_midstroke_deg: 24.868679375965186
    flip_phase_deg: -12.854730734499134
    flip_duration: 0.20125000000000004
    floquet_multipliers:
    - [-0.11424626393425172, 0.054233898176426286]
    - [-0.11424626393425172, -0.054233898176426286]
    - [0.0004846151230183193, 0.0]
    - [6.653665586504641e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4499473075535142e-05}
  stable: true
  collocation_multipliers:
  - [-0.11424626393425172, 0.054233898176426286]
  - [-0.11424626393425172, -0.054233898176426286]
  - [0.0004846151230183193, 0.0]
  - [6.653665586504641e-05, 0.0]
  arclength: 4.296636739660178
  newton_iterations: 5
- parameter: 7.967496693321253
  frequency_hz: 7.96749669332
  initial_state: [0.8324355153415839, -0.8667412199507225, 16.6024771896772, 42.61416377417735]
  metrics:
    stroke_amplitude_deg: 50.72571912330603
    mean_lift_N: 0.012769741616216914
    mean_lift_gf: 1.302151256159536
    mean_drag_N: 0.009530598973349846
    lift_to_drag: 1.3398676884763059
    lift_coefficient: 1.4831820878784903
    aero_power_W: 0.02897629029407182
    damping_power_W: 0.0008215101591443135
    input_power_W: 0.029797535669803435
    rotation_amplitude_deg: 66.40256187559395
    alpha_midstroke_deg: 24.9046020120887
    flip_phase_deg: -12.980881552192768
    flip_duration: 0.20225
    floquet_multipliers:
    - [-0.14872250146398996, 0.012475193429751957]
    - [-0.14872250146398996, -0.012475193429751957]
    - [0.0011970308475853148, 0.0]
    - [1.7138940183255943e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.886084259902794e-06}
  stable: true
  collocation_multipliers:
  - [-0.14872250146398996, 0.012475193429751957]
  - [-0.14872250146398996, -0.012475193429751957]
  - [0.0011970308475853148, 0.0]
  - [1.7138940183255943e-05, 0.0]
  arclength: 4.356656878494426
  newton_iterations: 6
- parameter: 7.991603329481864
  frequency_hz: 7.99160332948
  initial_state: [0.8339582183407579, -0.8745080773692769, 16.9018384222376, 41.700986354818255]
  metrics:
    stroke_amplitude_deg: 50.90972491965263
    mean_lift_N: 0.012920218695939947
    mean_lift_gf: 1.317495647947051
    mean_drag_N: 0.00961973622952632
    lift_to_drag: 1.3430949027774064
    lift_coefficient: 1.4808569123376318
    aero_power_W: 0.029474782551291767
    damping_power_W: 0.0008314266187507167
    input_power_W: 0.03030603858635296
    rotation_amplitude_deg: 66.42388788863492
    alpha_midstroke_deg: 24.860129045422603
    flip_phase_deg: -13.11426802591734
    flip_duration: 0.20275
    floquet_multipliers:
    - [-0.15006029074864904, 0.004251351647775753]
    - [-0.15006029074864904, -0.004251351647775753]
    - [0.0009478188624854638, 0.0]
    - [2.217417568222956e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.628702974100106e-06}
  stable: true
  collocation_multipliers:
  - [-0.15006029074864904, 0.004251351647775753]
  - [-0.15006029074864904, -0.004251351647775753]
  - [0.0009478188624854638, 0.0]
  - [2.217417568222956e-05, 0.0]
  arclength: 4.416677017328674
  newton_iterations: 5
- parameter: 8.006871384054218
  frequency_hz: 8.00687138405
  initial_state: [0.834998175150375, -0.8798720933400277, 17.098810536475227, 41.13861775636612]
  metrics:
    stroke_amplitude_deg: 51.03329076076713
    mean_lift_N: 0.013017710760625207
    mean_lift_gf: 1.3274370718466761
    mean_drag_N: 0.009677351358796639
    lift_to_drag: 1.3451728967960026
    lift_coefficient: 1.4791572166529805
    aero_power_W: 0.029799529858342715
    damping_power_W: 0.0008383040286805252
    input_power_W: 0.03063659302077535
    rotation_amplitude_deg: 66.44004160569207
    alpha_midstroke_deg: 24.861227364801223
    flip_phase_deg: -13.20242703268853
    flip_duration: 0.203
    floquet_multipliers:
    - [-0.14581885377656706, 0.005083577867405914]
    - [-0.14581885377656706, -0.005083577867405914]
    - [0.0007666423792747477, 0.0]
    - [2.8422690816047134e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.050274934448296e-05}
  stable: true
  collocation_multipliers:
  - [-0.14581885377656706, 0.005083577867405914]
  - [-0.14581885377656706, -0.005083577867405914]
  - [0.0007666423792747477, 0.0]
  - [2.8422690816047134e-05, 0.0]
  arclength: 4.455690107570934
  newton_iterations: 4
- parameter: 8.0269307530637
  frequency_hz: 8.02693075306
  initial_state: [0.8364599513579186, -0.8871880150305023, 17.35470139082712, 40.444093416748466]
  metrics:
    stroke_amplitude_deg: 51.2001665208614
    mean_lift_N: 0.01314552148836999
    mean_lift_gf: 1.3404701389740625
    mean_drag_N: 0.009748956666549775
    lift_to_drag: 1.3484029048435893
    lift_coefficient: 1.4765515398551015
    aero_power_W: 0.030214529741304584
    damping_power_W: 0.0008473516639123054
    input_power_W: 0.03106348583234527
    rotation_amplitude_deg: 66.4555471160291
    alpha_midstroke_deg: 24.90038591415813
    flip_phase_deg: -13.321054548277061
    flip_duration: 0.20275
    floquet_multipliers:
    - [-0.1346236771755393, 0.033866213495324246]
    - [-0.1346236771755393, -0.033866213495324246]
    - [0.00039808347785936187, 0.0]
    - [5.9141918098223465e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.164993835658797e-05}
  stable: true
  collocation_multipliers:
  - [-0.1346236771755393, 0.033866213495324246]
  - [-0.1346236771755393, -0.033866213495324246]
  - [0.00039808347785936187, 0.0]
  - [5.9141918098223465e-05, 0.0]
  arclength: 4.5064071248858735
  newton_iterations: 5
- parameter: 8.053822122911189
  frequency_hz: 8.05382212291
  initial_state: [0.8384954621998804, -0.8977666825377734, 17.724363250165474, 39.50751701490481]
  metrics:
    stroke_amplitude_deg: 51.43848211049811
    mean_lift_N: 0.013324968909166977
    mean_lift_gf: 1.3587686834104387
    mean_drag_N: 0.009853748052474777
    lift_to_drag: 1.3522741639228741
    lift_coefficient: 1.472985322333613
    aero_power_W: 0.030816731992813602
    damping_power_W: 0.0008610858547900986
    input_power_W: 0.031675760992336585
    rotation_amplitude_deg: 66.48321292860949
    alpha_midstroke_deg: 24.849225217230646
    flip_phase_deg: -13.482495232027068
    flip_duration: 0.2015
    floquet_multipliers:
    - [-0.14726570072558282, 0.015334418438620328]
    - [-0.14726570072558282, -0.015334418438620328]
    - [0.0004286177753417767, 0.0]
    - [4.762532937539538e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.4934675685082e-05}
  stable: true
  collocation_multipliers:
  - [-0.14726570072558282, 0.015334418438620328]
  - [-0.14726570072558282, -0.015334418438620328]
  - [0.0004286177753417767, 0.0]
  - [4.762532937539538e-05, 0.0]
  arclength: 4.572339247395295
  newton_iterations: 7
- parameter: 8.069504636113491
  frequency_hz: 8.06950463611
  initial_state: [0.8397505756324379, -0.9041544009384215, 17.942122812152345, 38.986837401561715]
  metrics:
    stroke_amplitude_deg: 51.58241583236777
    mean_lift_N: 0.013430856748906341
    mean_lift_gf: 1.3695662381043823
    mean_drag_N: 0.009913910590685089
    lift_to_drag: 1.3547486257870536
    lift_coefficient: 1.47068336761672
    aero_power_W: 0.03116933094071584
    damping_power_W: 0.0008693824624114656
    input_power_W: 0.03203522647297398
    rotation_amplitude_deg: 66.5006405211462
    alpha_midstroke_deg: 24.847447497181445
    flip_phase_deg: -13.577632054170731
    flip_duration: 0.2005
    floquet_multipliers:
    - [-0.15543081693519784, 0.005448006644980031]
    - [-0.15543081693519784, -0.005448006644980031]
    - [0.0004826246650819546, 0.0]
    - [3.73249298750635e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010884674582427188}
  stable: true
  collocation_multipliers:
  - [-0.15543081693519784, 0.005448006644980031]
  - [-0.15543081693519784, -0.005448006644980031]
  - [0.0004826246650819546, 0.0]
  - [3.73249298750635e-05, 0.0]
  arclength: 4.611898520900947
  newton_iterations: 5
- parameter: 8.089826582893895
  frequency_hz: 8.08982658289
  initial_state: [0.8415073156438839, -0.9125380051135763, 18.213764796066716, 38.37720883708694]
  metrics:
    stroke_amplitude_deg: 51.77236591864914
    mean_lift_N: 0.013566084023275903
    mean_lift_gf: 1.383355582515528
    mean_drag_N: 0.009984262017293813
    lift_to_drag: 1.3587467956848478
    lift_coefficient: 1.4672111735828428
    aero_power_W: 0.031600327179805945
    damping_power_W: 0.0008797878070439607
    input_power_W: 0.032482132321248885
    rotation_amplitude_deg: 66.51765247533147
    alpha_midstroke_deg: 24.87257039340417
    flip_phase_deg: -13.702192093756407
    flip_duration: 0.19875
    floquet_multipliers:
    - [-0.12431392193938373, 0.05711446983131433]
    - [-0.12431392193938373, -0.05711446983131433]
    - [9.381771054720769e-05, 0.00011818930539020052]
    - [9.381771054720769e-05, -0.00011818930539020052]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.210597195491797e-05}
  stable: true
  collocation_multipliers:
  - [-0.12431392193938373, 0.05711446983131433]
  - [-0.12431392193938373, -0.05711446983131433]
  - [9.381771054720769e-05, 0.00011818930539020052]
  - [9.381771054720769e-05, -0.00011818930539020052]
  arclength: 4.663325576458296
  newton_iterations: 4
- parameter: 8.118233753119025
  frequency_hz: 8.11823375312
  initial_state: [0.8439581187166297, -0.9248210296914645, 18.6288060517582, 37.485952816040026]
  metrics:
    stroke_amplitude_deg: 52.05207194807473
    mean_lift_N: 0.013765981651505449
    mean_lift_gf: 1.4037394677596782
    mean_drag_N: 0.01009691607666427
    lift_to_drag: 1.3633847748146612
    lift_coefficient: 1.4625833009932556
    aero_power_W: 0.03227236366885686
    damping_power_W: 0.0008962266532141349
    input_power_W: 0.03316587701964173
    rotation_amplitude_deg: 66.54861593563365
    alpha_midstroke_deg: 24.89505513702072
    flip_phase_deg: -13.873932710494776
    flip_duration: 0.19575
    floquet_multipliers:
    - [-0.14670962666636414, 0.014467272431206326]
    - [-0.14670962666636414, -0.014467272431206326]
    - [0.0002515318562960825, 0.0]
    - [7.542685726297074e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.181006121611245e-05}
  stable: true
  collocation_multipliers:
  - [-0.14670962666636414, 0.014467272431206326]
  - [-0.14670962666636414, -0.014467272431206326]
  - [0.0002515318562960825, 0.0]
  - [7.542685726297074e-05, 0.0]
  arclength: 4.730180748682849
  newton_iterations: 6
- parameter: 8.145459112034919
  frequency_hz: 8.14545911203
  initial_state: [0.8464916386317971, -0.9368244285903711, 19.022680715851205, 36.71409698560993]
  metrics:
    stroke_amplitude_deg: 52.32949124266405
    mean_lift_N: 0.013958517336617314
    mean_lift_gf: 1.4233726437282164
    mean_drag_N: 0.010198635644386094
    lift_to_drag: 1.3686651649626165
    lift_coefficient: 1.4575642259652817
    aero_power_W: 0.03290312689831565
    damping_power_W: 0.0009120831225498665
    input_power_W: 0.03381406523173574
    rotation_amplitude_deg: 66.57562230661792
    alpha_midstroke_deg: 24.812885158931316
    flip_phase_deg: -14.037494319395314
    flip_duration: 0.19275000000000003
    floquet_multipliers:
    - [-0.1427195317514352, 0.14209707548141456]
    - [-0.1427195317514352, -0.14209707548141456]
    - [0.00021709682009052526, 0.0]
    - [4.52717736577075e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.385541259031668e-05}
  stable: true
  collocation_multipliers:
  - [-0.1427195317514352, 0.14209707548141456]
  - [-0.1427195317514352, -0.14209707548141456]
  - [0.00021709682009052526, 0.0]
  - [4.52717736577075e-05, 0.0]
  arclength: 4.797035920907402
  newton_iterations: 5
- parameter: 8.181738626101557
  frequency_hz: 8.1817386261
  initial_state: [0.8500479134133464, -0.95329582453958, 19.56692043350687, 35.738743935188694]
  metrics:
    stroke_amplitude_deg: 52.71783689872014
    mean_lift_N: 0.014223450652259505
    mean_lift_gf: 1.4503883234600505
    mean_drag_N: 0.010338010454234894
    lift_to_drag: 1.375840227210543
    lift_coefficient: 1.4504780947561375
    aero_power_W: 0.033778749178049905
    damping_power_W: 0.0009345389506006953
    input_power_W: 0.034711327612026006
    rotation_amplitude_deg: 66.61290326208838
    alpha_midstroke_deg: 24.852649051033765
    flip_phase_deg: -14.251031469273538
    flip_duration: 0.18775000000000003
    floquet_multipliers:
    - [-0.15538016302321303, 0.11670905731858626]
    - [-0.15538016302321303, -0.11670905731858626]
    - [2.6447122766039023e-05, 9.690881209376665e-05]
    - [2.6447122766039023e-05, -9.690881209376665e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.6480600411107084e-05}
  stable: true
  collocation_multipliers:
  - [-0.15538016302321303, 0.11670905731858626]
  - [-0.15538016302321303, -0.11670905731858626]
  - [2.6447122766039023e-05, 9.690881209376665e-05]
  - [2.6447122766039023e-05, -9.690881209376665e-05]
  arclength: 4.883947644799321
  newton_iterations: 6
- parameter: 8.216703116911383
  frequency_hz: 8.21670311691
  initial_state: [0.8536373192830562, -0.9693042282158091, 20.100931036954304, 34.87930036810019]
  metrics:
    stroke_amplitude_deg: 53.106170105411024
    mean_lift_N: 0.014484729517338675
    mean_lift_gf: 1.4770313529430208
    mean_drag_N: 0.010471788640170935
    lift_to_drag: 1.383214464601936
    lift_coefficient: 1.4432375025545643
    aero_power_W: 0.03464049827399999
    damping_power_W: 0.0009568466446045689
    input_power_W: 0.03559591100836309
    rotation_amplitude_deg: 66.65202879413809
    alpha_midstroke_deg: 24.805200263339938
    flip_phase_deg: -14.448469564872116
    flip_duration: 0.183
    floquet_multipliers:
    - [-0.1615474547036029, 0.07226530752019612]
    - [-0.1615474547036029, -0.07226530752019612]
    - [-3.843256153260741e-06, 0.0001061292443231584]
    - [-3.843256153260741e-06, -0.0001061292443231584]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.028300444764989e-05}
  stable: true
  collocation_multipliers:
  - [-0.1615474547036029, 0.07226530752019612]
  - [-0.1615474547036029, -0.07226530752019612]
  - [-3.843256153260741e-06, 0.0001061292443231584]
  - [-3.843256153260741e-06, -0.0001061292443231584]
  arclength: 4.970859368691239
  newton_iterations: 6
- parameter: 8.252036485983963
  frequency_hz: 8.25203648598
  initial_state: [0.857525079196527, -0.9857522666274313, 20.653446746162807, 34.108816304418774]
  metrics:
    stroke_amplitude_deg: 53.518746575600574
    mean_lift_N: 0.014756268279152909
    mean_lift_gf: 1.5047206007304135
    mean_drag_N: 0.010607087731272238
    lift_to_drag: 1.391170569434237
    lift_coefficient: 1.4353405930694958
    aero_power_W: 0.03553360964733908
    damping_power_W: 0.0009803385721668112
    input_power_W: 0.0365139857731975
    rotation_amplitude_deg: 66.68875561998422
    alpha_midstroke_deg: 24.83534346019694
    flip_phase_deg: -14.639349167852655
    flip_duration: 0.1785
    floquet_multipliers:
    - [-0.16288488644589658, 0.08011874772700321]
    - [-0.16288488644589658, -0.08011874772700321]
    - [-3.7367435036735825e-05, 9.310267218338131e-05]
    - [-3.7367435036735825e-05, -9.310267218338131e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0284741808537435e-06}
  stable: true
  collocation_multipliers:
  - [-0.16288488644589658, 0.08011874772700321]
  - [-0.16288488644589658, -0.08011874772700321]
  - [-3.7367435036735825e-05, 9.310267218338131e-05]
  - [-3.7367435036735825e-05, -9.310267218338131e-05]
  arclength: 5.057771092583158
  newton_iterations: 5
- parameter: 8.299735402836323
  frequency_hz: 8.29973540284
  initial_state: [0.8630207046888714, -1.0077997485570918, 21.423010971467534, 33.20650666501914]
  metrics:
    stroke_amplitude_deg: 54.100281365585666
    mean_lift_N: 0.015135826293757159
    mean_lift_gf: 1.5434247468561801
    mean_drag_N: 0.010794415503213473
    lift_to_drag: 1.4021904464629196
    lift_coefficient: 1.4242661872660551
    aero_power_W: 0.03679156020892329
    damping_power_W: 0.0010132753632586555
    input_power_W: 0.03780429342323747
    rotation_amplitude_deg: 66.74248496624928
    alpha_midstroke_deg: 24.784802394919378
    flip_phase_deg: -14.874628620260383
    flip_duration: 0.17275
    floquet_multipliers:
    - [-0.1583581372158797, 0.10662295027546724]
    - [-0.1583581372158797, -0.10662295027546724]
    - [-9.110211781074897e-05, 1.5892377596866548e-05]
    - [-9.110211781074897e-05, -1.5892377596866548e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.4340935787545772e-05}
  stable: true
  collocation_multipliers:
  - [-0.1583581372158797, 0.10662295027546724]
  - [-0.1583581372158797, -0.10662295027546724]
  - [-9.110211781074897e-05, 1.5892377596866548e-05]
  - [-9.110211781074897e-05, -1.5892377596866548e-05]
  arclength: 5.170756333642652
  newton_iterations: 5
- parameter: 8.367558750361157
  frequency_hz: 8.36755875036
  initial_state: [0.8709596724005547, -1.0339481558465429, 22.521658945104246, 32.553747556589194]
  metrics:
    stroke_amplitude_deg: 54.93336779557809
    mean_lift_N: 0.015699575812444574
    mean_lift_gf: 1.6009111992825862
    mean_drag_N: 0.011074642201934434
    lift_to_drag: 1.4176147207448646
    lift_coefficient: 1.4097123312674542
    aero_power_W: 0.038662406790678776
    damping_power_W: 0.0010581290308261475
    input_power_W: 0.039714134322145725
    rotation_amplitude_deg: 66.8144221512927
    alpha_midstroke_deg: 27.201443603866938
    flip_phase_deg: -15.081014585523075
    flip_duration: 0.16675
    floquet_multipliers:
    - [-0.06654543365826612, 0.008526706931541993]
    - [-0.06654543365826612, -0.008526706931541993]
    - [0.0035117422464977285, 0.0]
    - [1.6872783503988817e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00016118944724495006}
  stable: true
  collocation_multipliers:
  - [-0.06654543365826612, 0.008526706931541993]
  - [-0.06654543365826612, -0.008526706931541993]
  - [0.0035117422464977285, 0.0]
  - [1.6872783503988817e-05, 0.0]
  arclength: 5.317637147019995
  newton_iterations: 6
- parameter: 8.39786695097376
  frequency_hz: 8.39786695097
  initial_state: [0.8709162322093609, -1.0137554971040321, 22.72244201451717, 33.213444140839144]
  metrics:
    stroke_amplitude_deg: 54.97879550864061
    mean_lift_N: 0.015925775175723224
    mean_lift_gf: 1.6239771150926385
    mean_drag_N: 0.011228998492954976
    lift_to_drag: 1.4182720912924678
    lift_coefficient: 1.4173748757744813
    aero_power_W: 0.03935974048418816
    damping_power_W: 0.0010498850624238347
    input_power_W: 0.040402422480123795
    rotation_amplitude_deg: 66.80716479900207
    alpha_midstroke_deg: 26.608801054306333
    flip_phase_deg: -14.731359110728064
    flip_duration: 0.17250000000000001
    floquet_multipliers:
    - [0.0898359678341166, 0.0]
    - [0.042064595748348386, 0.0]
    - [0.040015783667988816, 0.0]
    - [1.6471657917566522e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001782830346804604}
  stable: true
  collocation_multipliers:
  - [0.0898359678341166, 0.0]
  - [0.042064595748348386, 0.0]
  - [0.040015783667988816, 0.0]
  - [1.6471657917566522e-06, 0.0]
  arclength: 5.354357350364331
  newton_iterations: 9
- parameter: 8.408518111452882
  frequency_hz: 8.40851811145
  initial_state: [0.87071597167729, -1.0069760237171932, 22.772817656144845, 33.0170096483167]
  metrics:
    stroke_amplitude_deg: 54.98216030607575
    mean_lift_N: 0.015994478305019426
    mean_lift_gf: 1.6309828845752041
    mean_drag_N: 0.011270511351395729
    lift_to_drag: 1.419143977264056
    lift_coefficient: 1.4197115743150714
    aero_power_W: 0.03956430839560454
    damping_power_W: 0.001046232525318932
    input_power_W: 0.040614043319410896
    rotation_amplitude_deg: 66.80090077171859
    alpha_midstroke_deg: 26.438577609632734
    flip_phase_deg: -14.657049965559166
    flip_duration: 0.17475000000000002
    floquet_multipliers:
    - [0.15521531810479328, 0.0]
    - [0.012612285522033315, 0.0]
    - [0.001174929233718765, 0.0]
    - [0.00010745271191328487, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.623614398294726e-05}
  stable: true
  collocation_multipliers:
  - [0.15521531810479328, 0.0]
  - [0.012612285522033315, 0.0]
  - [0.001174929233718765, 0.0]
  - [0.00010745271191328487, 0.0]
  arclength: 5.376389472370932
  newton_iterations: 6
- parameter: 8.418424162474949
  frequency_hz: 8.41842416247
  initial_state: [0.8706437532149031, -1.0043819154192546, 22.885289640341238, 32.65469937232179]
  metrics:
    stroke_amplitude_deg: 55.02188849064265
    mean_lift_N: 0.016070211754284167
    mean_lift_gf: 1.638705547183204
    mean_drag_N: 0.011323564244685572
    lift_to_drag: 1.419183165921129
    lift_coefficient: 1.4210245402100607
    aero_power_W: 0.03984837721330832
    damping_power_W: 0.001047323415687885
    input_power_W: 0.040892683562667814
    rotation_amplitude_deg: 66.80454693041128
    alpha_midstroke_deg: 26.285437395950296
    flip_phase_deg: -14.635582143899162
    flip_duration: 0.17625000000000002
    floquet_multipliers:
    - [-0.13111516841633988, 0.006413647546264189]
    - [-0.13111516841633988, -0.006413647546264189]
    - [0.008959122351908176, 0.0]
    - [1.556064713816807e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.37801011216774e-05}
  stable: true
  collocation_multipliers:
  - [-0.13111516841633988, 0.006413647546264189]
  - [-0.13111516841633988, -0.006413647546264189]
  - [0.008959122351908176, 0.0]
  - [1.556064713816807e-06, 0.0]
  arclength: 5.398421594377534
  newton_iterations: 5
- parameter: 8.429461218348779
  frequency_hz: 8.42946121835
  initial_state: [0.8706973609218859, -1.0017926094019645, 22.994662618356056, 32.22836542561084]
  metrics:
    stroke_amplitude_deg: 55.067082674812404
    mean_lift_N: 0.016149314411655454
    mean_lift_gf: 1.646771773404318
    mean_drag_N: 0.01137173492462925
    lift_to_drag: 1.4201275811203422
    lift_coefficient: 1.4219452959257517
    aero_power_W: 0.04012311331184497
    damping_power_W: 0.001047974333286792
    input_power_W: 0.04117130960615441
    rotation_amplitude_deg: 66.80731198817782
    alpha_midstroke_deg: 26.091506307444927
    flip_phase_deg: -14.624578564665429
    flip_duration: 0.17750000000000002
    floquet_multipliers:
    - [-0.10081345044278295, 0.2073424771207218]
    - [-0.10081345044278295, -0.2073424771207218]
    - [0.0030784991072429586, 0.0]
    - [1.4470105634133707e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.3911576962330645e-06}
  stable: true
  collocation_multipliers:
  - [-0.10081345044278295, 0.2073424771207218]
  - [-0.10081345044278295, -0.2073424771207218]
  - [0.0030784991072429586, 0.0]
  - [1.4470105634133707e-06, 0.0]
  arclength: 5.427063352986115
  newton_iterations: 5
- parameter: 8.44466390090838
  frequency_hz: 8.44466390091
  initial_state: [0.8708851603030019, -1.0001661034539675, 23.17224145729342, 31.568485499282662]
  metrics:
    stroke_amplitude_deg: 55.14833928372578
    mean_lift_N: 0.016262919298978867
    mean_lift_gf: 1.6583562479520393
    mean_drag_N: 0.011441512071502909
    lift_to_drag: 1.4213959830960208
    lift_coefficient: 1.4225956028266347
    aero_power_W: 0.040534556438781635
    damping_power_W: 0.0010509720938080606
    input_power_W: 0.04158520830056993
    rotation_amplitude_deg: 66.81513556332496
    alpha_midstroke_deg: 25.889661560686207
    flip_phase_deg: -14.636246558186427
    flip_duration: 0.17925000000000002
    floquet_multipliers:
    - [-0.1125857333766586, 0.12008410390004833]
    - [-0.1125857333766586, -0.12008410390004833]
    - [5.866181866762966e-06, 9.139762983268643e-05]
    - [5.866181866762966e-06, -9.139762983268643e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.700623198826048e-06}
  stable: true
  collocation_multipliers:
  - [-0.1125857333766586, 0.12008410390004833]
  - [-0.1125857333766586, -0.12008410390004833]
  - [5.866181866762966e-06, 9.139762983268643e-05]
  - [5.866181866762966e-06, -9.139762983268643e-05]
  arclength: 5.464297639177272
  newton_iterations: 5
- parameter: 8.46090822975282
  frequency_hz: 8.46090822975
  initial_state: [0.8711838828682656, -1.0000218629058568, 23.386214196476683, 30.807837710460056]
  metrics:
    stroke_amplitude_deg: 55.252051535943494
    mean_lift_N: 0.016389037025339143
    mean_lift_gf: 1.671216676983388
    mean_drag_N: 0.011519434792363337
    lift_to_drag: 1.4227292676029597
    lift_coefficient: 1.422771712523698
    aero_power_W: 0.04100592136079887
    damping_power_W: 0.0010559703431194814
    input_power_W: 0.04205684965787541
    rotation_amplitude_deg: 66.82804354998156
    alpha_midstroke_deg: 25.690299699462805
    flip_phase_deg: -14.670390228822342
    flip_duration: 0.18025000000000002
    floquet_multipliers:
    - [-0.11838460652294114, 0.04896376785097046]
    - [-0.11838460652294114, -0.04896376785097046]
    - [-0.0001056265016300182, 5.220846400405043e-05]
    - [-0.0001056265016300182, -5.220846400405043e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011988644142300176}
  stable: true
  collocation_multipliers:
  - [-0.11838460652294114, 0.04896376785097046]
  - [-0.11838460652294114, -0.04896376785097046]
  - [-0.0001056265016300182, 5.220846400405043e-05]
  - [-0.0001056265016300182, -5.220846400405043e-05]
  arclength: 5.5127022112257755
  newton_iterations: 5
- parameter: 8.481870434045973
  frequency_hz: 8.48187043405
  initial_state: [0.8717718543278317, -1.0010402206601874, 23.655124523075248, 29.828110648300168]
  metrics:
    stroke_amplitude_deg: 55.39489074718137
    mean_lift_N: 0.016548054214063756
    mean_lift_gf: 1.687431917531854
    mean_drag_N: 0.011608298588732847
    lift_to_drag: 1.4255365751984959
    lift_coefficient: 1.4221218782640082
    aero_power_W: 0.04157711449263064
    damping_power_W: 0.0010625019242853102
    input_power_W: 0.042640982594979074
    rotation_amplitude_deg: 66.83869105035451
    alpha_midstroke_deg: 25.387740801671853
    flip_phase_deg: -14.736240380506148
    flip_duration: 0.18150000000000002
    floquet_multipliers:
    - [-0.09630353087288762, 0.15452855782713273]
    - [-0.09630353087288762, -0.15452855782713273]
    - [0.0029575361997618045, 0.0]
    - [2.2488909455459227e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.2039084936133216e-05}
  stable: true
  collocation_multipliers:
  - [-0.09630353087288762, 0.15452855782713273]
  - [-0.09630353087288762, -0.15452855782713273]
  - [0.0029575361997618045, 0.0]
  - [2.2488909455459227e-06, 0.0]
  arclength: 5.57562815488883
  newton_iterations: 5
- parameter: 8.508723524547166
  frequency_hz: 8.50872352455
  initial_state: [0.8725809823953733, -1.0045235998071904, 24.0440712998694, 28.544981429730242]
  metrics:
    stroke_amplitude_deg: 55.602360055174174
    mean_lift_N: 0.01676249541230484
    mean_lift_gf: 1.7092988341895385
    mean_drag_N: 0.011732384674438427
    lift_to_drag: 1.4287372838043413
    lift_coefficient: 1.4208098759348529
    aero_power_W: 0.04238052709190877
    damping_power_W: 0.00107391331053788
    input_power_W: 0.04345200280316114
    rotation_amplitude_deg: 66.8628994396806
    alpha_midstroke_deg: 25.202654212409243
    flip_phase_deg: -14.842544556722105
    flip_duration: 0.18225
    floquet_multipliers:
    - [-0.10658425354999182, 0.12381213811548836]
    - [-0.10658425354999182, -0.12381213811548836]
    - [0.0038221646650487442, 0.0]
    - [2.1035088263400807e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.6098663542796606e-05}
  stable: true
  collocation_multipliers:
  - [-0.10658425354999182, 0.12381213811548836]
  - [-0.10658425354999182, -0.12381213811548836]
  - [0.0038221646650487442, 0.0]
  - [2.1035088263400807e-06, 0.0]
  arclength: 5.6574318816508
  newton_iterations: 5
- parameter: 8.54236457863354
  frequency_hz: 8.54236457863
  initial_state: [0.8738741859120099, -1.0107902756935558, 24.545677902742657, 26.926066075733544]
  metrics:
    stroke_amplitude_deg: 55.88633642593883
    mean_lift_N: 0.017034814640956263
    mean_lift_gf: 1.7370676674456886
    mean_drag_N: 0.01188208404257423
    lift_to_drag: 1.4336554580761662
    lift_coefficient: 1.4180204577990574
    aero_power_W: 0.04339255714859577
    damping_power_W: 0.001089792854598534
    input_power_W: 0.044482331660215264
    rotation_amplitude_deg: 66.8909969435469
    alpha_midstroke_deg: 25.075677510761764
    flip_phase_deg: -15.003706379242718
    flip_duration: 0.18225
    floquet_multipliers:
    - [-0.11186268805100213, 0.10642799589928698]
    - [-0.11186268805100213, -0.10642799589928698]
    - [0.002471220620862023, 0.0]
    - [3.4901108742823895e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.123655023909584e-07}
  stable: true
  collocation_multipliers:
  - [-0.11186268805100213, 0.10642799589928698]
  - [-0.11186268805100213, -0.10642799589928698]
  - [0.002471220620862023, 0.0]
  - [3.4901108742823895e-06, 0.0]
  arclength: 5.763776726441362
  newton_iterations: 5
- parameter: 8.58517434860385
  frequency_hz: 8.5851743486
  initial_state: [0.8757516838815289, -1.0212233997614386, 25.225556106240244, 24.87797848520132]
  metrics:
    stroke_amplitude_deg: 56.28320020387847
    mean_lift_N: 0.01739413800976345
    mean_lift_gf: 1.7737084539331422
    mean_drag_N: 0.012076163143490895
    lift_to_drag: 1.440369577910097
    lift_coefficient: 1.4133823972651611
    aero_power_W: 0.04474459289861992
    damping_power_W: 0.001113203363141175
    input_power_W: 0.045858095078902025
    rotation_amplitude_deg: 66.92958422256135
    alpha_midstroke_deg: 25.03483110295919
    flip_phase_deg: -15.234102685570182
    flip_duration: 0.18100000000000002
    floquet_multipliers:
    - [-0.12534248292888617, 0.09045790655856274]
    - [-0.12534248292888617, -0.09045790655856274]
    - [0.0012150429637756992, 0.0]
    - [6.580698660323155e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.516126333091815e-06}
  stable: true
  collocation_multipliers:
  - [-0.12534248292888617, 0.09045790655856274]
  - [-0.12534248292888617, -0.09045790655856274]
  - [0.0012150429637756992, 0.0]
  - [6.580698660323155e-06, 0.0]
  arclength: 5.902025024669093
  newton_iterations: 8
- parameter: 8.609861305243765
  frequency_hz: 8.60986130524
  initial_state: [0.8769648299135065, -1.0281636400169412, 25.630285586853987, 23.72033069892907]
  metrics:
    stroke_amplitude_deg: 56.52693757255818
    mean_lift_N: 0.017606268437609447
    mean_lift_gf: 1.7953397375871931
    mean_drag_N: 0.012186758989227754
    lift_to_drag: 1.444704736769814
    lift_coefficient: 1.41018686139085
    aero_power_W: 0.045542108165444406
    damping_power_W: 0.0011277987106891349
    input_power_W: 0.04667270660647001
    rotation_amplitude_deg: 66.9550364361565
    alpha_midstroke_deg: 25.055980788990595
    flip_phase_deg: -15.37554029870091
    flip_duration: 0.17975000000000002
    floquet_multipliers:
    - [-0.10641724690282381, 0.1266888143474852]
    - [-0.10641724690282381, -0.1266888143474852]
    - [0.002916512884744957, 0.0]
    - [2.307803833518215e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.9986457611577244e-05}
  stable: true
  collocation_multipliers:
  - [-0.10641724690282381, 0.1266888143474852]
  - [-0.10641724690282381, -0.1266888143474852]
  - [0.002916512884744957, 0.0]
  - [2.307803833518215e-06, 0.0]
  arclength: 5.984974003605731
  newton_iterations: 5
- parameter: 8.641488273284981
  frequency_hz: 8.64148827328
  initial_state: [0.8785330102819563, -1.0376078189811402, 26.164552626292906, 22.272682068632395]
  metrics:
    stroke_amplitude_deg: 56.849741119466536
    mean_lift_N: 0.017883935344071115
    mean_lift_gf: 1.823653882219832
    mean_drag_N: 0.012330908645406915
    lift_to_drag: 1.450333941994828
    lift_coefficient: 1.4058584308539896
    aero_power_W: 0.046595826457074815
    damping_power_W: 0.0011475051072807724
    input_power_W: 0.047747669538690765
    rotation_amplitude_deg: 66.98510432997993
    alpha_midstroke_deg: 25.008881118506842
    flip_phase_deg: -15.557346579386712
    flip_duration: 0.17725
    floquet_multipliers:
    - [-0.1443745504948286, 0.08868142735596052]
    - [-0.1443745504948286, -0.08868142735596052]
    - [4.5017656112104005e-05, 6.334074885955339e-05]
    - [4.5017656112104005e-05, -6.334074885955339e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.085206413398175e-05}
  stable: true
  collocation_multipliers:
  - [-0.1443745504948286, 0.08868142735596052]
  - [-0.1443745504948286, -0.08868142735596052]
  - [4.5017656112104005e-05, 6.334074885955339e-05]
  - [4.5017656112104005e-05, -6.334074885955339e-05]
  arclength: 6.0928076762233605
  newton_iterations: 6
- parameter: 8.659144705814017
  frequency_hz: 8.65914470581
  initial_state: [0.8793621515192714, -1.0432557533300366, 26.486725266505996, 21.443579283097755]
  metrics:
    stroke_amplitude_deg: 57.040179848821495
    mean_lift_N: 0.018046407842777983
    mean_lift_gf: 1.8402214663292749
    mean_drag_N: 0.012420377638765058
    lift_to_drag: 1.4529677251079391
    lift_coefficient: 1.4034326378902513
    aero_power_W: 0.04723858662286416
    damping_power_W: 0.0011599287434062252
    input_power_W: 0.04839388846497317
    rotation_amplitude_deg: 67.0050194794751
    alpha_midstroke_deg: 25.036373050161004
    flip_phase_deg: -15.659525636235815
    flip_duration: 0.17575000000000002
    floquet_multipliers:
    - [-0.1384986228228991, 0.07761357701283637]
    - [-0.1384986228228991, -0.07761357701283637]
    - [-4.543497550116563e-05, 6.577610361706099e-05]
    - [-4.543497550116563e-05, -6.577610361706099e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.560920694705284e-05}
  stable: true
  collocation_multipliers:
  - [-0.1384986228228991, 0.07761357701283637]
  - [-0.1384986228228991, -0.07761357701283637]
  - [-4.543497550116563e-05, 6.577610361706099e-05]
  - [-4.543497550116563e-05, -6.577610361706099e-05]
  arclength: 6.146724512532176
  newton_iterations: 6
- parameter: 8.674844870568627
  frequency_hz: 8.67484487057
  initial_state: [0.8803458736794538, -1.0485941298844526, 26.7522864347601, 20.759807123201547]
  metrics:
    stroke_amplitude_deg: 57.212902217561776
    mean_lift_N: 0.01818617427185059
    mean_lift_gf: 1.8544736757048115
    mean_drag_N: 0.01248628742832935
    lift_to_drag: 1.4564917215175686
    lift_coefficient: 1.4006916123798914
    aero_power_W: 0.04775406453464581
    damping_power_W: 0.001170144634491776
    input_power_W: 0.04892764471089149
    rotation_amplitude_deg: 67.02203642793245
    alpha_midstroke_deg: 25.01085881351167
    flip_phase_deg: -15.755859728695075
    flip_duration: 0.17425000000000002
    floquet_multipliers:
    - [-0.12327791780817818, 0.10934973511141503]
    - [-0.12327791780817818, -0.10934973511141503]
    - [0.0005140242964178485, 0.0]
    - [1.1938934506151365e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.021678182553867e-05}
  stable: true
  collocation_multipliers:
  - [-0.12327791780817818, 0.10934973511141503]
  - [-0.12327791780817818, -0.10934973511141503]
  - [0.0005140242964178485, 0.0]
  - [1.1938934506151365e-05, 0.0]
  arclength: 6.200641348840991
  newton_iterations: 5
- parameter: 8.694680908779828
  frequency_hz: 8.69468090878
  initial_state: [0.8813731240860259, -1.055218321436557, 27.112668495489206, 19.87847825366651]
  metrics:
    stroke_amplitude_deg: 57.433035361374
    mean_lift_N: 0.01837011832673356
    mean_lift_gf: 1.8732307492093183
    mean_drag_N: 0.012582047754409964
    lift_to_drag: 1.4600261169963291
    lift_coefficient: 1.3976347475068729
    aero_power_W: 0.048470220306662655
    damping_power_W: 0.0011841668621774383
    input_power_W: 0.049654129354638255
    rotation_amplitude_deg: 67.04440566623309
    alpha_midstroke_deg: 25.021122390012163
    flip_phase_deg: -15.87046267072845
    flip_duration: 0.17250000000000001
    floquet_multipliers:
    - [-0.13502613916559725, 0.10664715873414153]
    - [-0.13502613916559725, -0.10664715873414153]
    - [4.9625769311713536e-05, 5.497593796847273e-05]
    - [4.9625769311713536e-05, -5.497593796847273e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.192200632447802e-06}
  stable: true
  collocation_multipliers:
  - [-0.13502613916559725, 0.10664715873414153]
  - [-0.13502613916559725, -0.10664715873414153]
  - [4.9625769311713536e-05, 5.497593796847273e-05]
  - [4.9625769311713536e-05, -5.497593796847273e-05]
  arclength: 6.27073323604245
  newton_iterations: 5
- parameter: 8.708452694489878
  frequency_hz: 8.70845269449
  initial_state: [0.8823335667649396, -1.0602625960314216, 27.350012697758473, 19.31132424249233]
  metrics:
    stroke_amplitude_deg: 57.59270638989691
    mean_lift_N: 0.018495380767023457
    mean_lift_gf: 1.886003963333397
    mean_drag_N: 0.012637923057881535
    lift_to_drag: 1.4634826214968106
    lift_coefficient: 1.394950763944004
    aero_power_W: 0.0489277669549561
    damping_power_W: 0.0011935013534488735
    input_power_W: 0.050131210628327275
    rotation_amplitude_deg: 67.05698650905485
    alpha_midstroke_deg: 24.997287136277947
    flip_phase_deg: -15.955354362161595
    flip_duration: 0.171
    floquet_multipliers:
    - [-0.05542548670246568, 0.1807579483448168]
    - [-0.05542548670246568, -0.1807579483448168]
    - [0.00408250760103461, 0.0]
    - [1.0975635146572712e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001983259489984314}
  stable: true
  collocation_multipliers:
  - [-0.05542548670246568, 0.1807579483448168]
  - [-0.05542548670246568, -0.1807579483448168]
  - [0.00408250760103461, 0.0]
  - [1.0975635146572712e-06, 0.0]
  arclength: 6.316292962723399
  newton_iterations: 6
- parameter: 8.720395377741385
  frequency_hz: 8.72039537774
  initial_state: [0.8828918018046225, -1.0643978542969754, 27.58422076855591, 18.77028294799494]
  metrics:
    stroke_amplitude_deg: 57.731609092220026
    mean_lift_N: 0.01861182638277211
    mean_lift_gf: 1.8978781115643069
    mean_drag_N: 0.012702220657423685
    lift_to_drag: 1.4652419356212818
    lift_coefficient: 1.3931628565608134
    aero_power_W: 0.0494004636597709
    damping_power_W: 0.0012028669840539884
    input_power_W: 0.050604203618074634
    rotation_amplitude_deg: 67.07174573649066
    alpha_midstroke_deg: 24.98921097819616
    flip_phase_deg: -16.022591215295652
    flip_duration: 0.16975
    floquet_multipliers:
    - [-0.005016508679677699, 0.208482983546859]
    - [-0.005016508679677699, -0.208482983546859]
    - [0.004974287405664016, 0.0]
    - [7.228676029535593e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7251022391944623e-05}
  stable: true
  collocation_multipliers:
  - [-0.005016508679677699, 0.208482983546859]
  - [-0.005016508679677699, -0.208482983546859]
  - [0.004974287405664016, 0.0]
  - [7.228676029535593e-07, 0.0]
  arclength: 6.361852689404347
  newton_iterations: 5
- parameter: 8.738511351024384
  frequency_hz: 8.73851135102
  initial_state: [0.8839499938060593, -1.070876887934666, 27.920533481383433, 18.013579982605677]
  metrics:
    stroke_amplitude_deg: 57.94445268346391
    mean_lift_N: 0.018784277980949067
    mean_lift_gf: 1.9154632806258067
    mean_drag_N: 0.012788125977129708
    lift_to_drag: 1.4688843396243423
    lift_coefficient: 1.3899796376831988
    aero_power_W: 0.05006868139321634
    damping_power_W: 0.001216291833334359
    input_power_W: 0.05128533560354847
    rotation_amplitude_deg: 67.09136902119236
    alpha_midstroke_deg: 24.989588040498102
    flip_phase_deg: -16.126398304078823
    flip_duration: 0.168
    floquet_multipliers:
    - [-0.12674223407241764, 0.11579524670196215]
    - [-0.12674223407241764, -0.11579524670196215]
    - [6.464539071452756e-05, 3.136884664451312e-05]
    - [6.464539071452756e-05, -3.136884664451312e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.065898926226031e-06}
  stable: true
  collocation_multipliers:
  - [-0.12674223407241764, 0.11579524670196215]
  - [-0.12674223407241764, -0.11579524670196215]
  - [6.464539071452756e-05, 3.136884664451312e-05]
  - [6.464539071452756e-05, -3.136884664451312e-05]
  arclength: 6.42108033408958
  newton_iterations: 5
- parameter: 8.750320238895089
  frequency_hz: 8.7503202389
  initial_state: [0.8847860752685471, -1.0753714850772327, 28.134005959401975, 17.55604462991209]
  metrics:
    stroke_amplitude_deg: 58.088005141184084
    mean_lift_N: 0.018896004370129255
    mean_lift_gf: 1.9268562016722586
    mean_drag_N: 0.012838362181459948
    lift_to_drag: 1.4718391725556106
    lift_coefficient: 1.387591825787669
    aero_power_W: 0.05048445306590832
    damping_power_W: 0.0012248493264121144
    input_power_W: 0.05171674292607479
    rotation_amplitude_deg: 67.10365143687417
    alpha_midstroke_deg: 24.984953492264605
    flip_phase_deg: -16.195622229028906
    flip_duration: 0.1665
    floquet_multipliers:
    - [-0.14009510605813888, 0.09742348295257836]
    - [-0.14009510605813888, -0.09742348295257836]
    - [-6.157160244050068e-05, 3.486661980773712e-05]
    - [-6.157160244050068e-05, -3.486661980773712e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00014387088848560233}
  stable: true
  collocation_multipliers:
  - [-0.14009510605813888, 0.09742348295257836]
  - [-0.14009510605813888, -0.09742348295257836]
  - [-6.157160244050068e-05, 3.486661980773712e-05]
  - [-6.157160244050068e-05, -3.486661980773712e-05]
  arclength: 6.459578303134982
  newton_iterations: 5
- parameter: 8.768749379517978
  frequency_hz: 8.76874937952
  initial_state: [0.8856805000779964, -1.0818139512451037, 28.497865617534362, 16.783995227459716]
  metrics:
    stroke_amplitude_deg: 58.30773795329256
    mean_lift_N: 0.01907881310729472
    mean_lift_gf: 1.9454975049884229
    mean_drag_N: 0.01293567395767496
    lift_to_drag: 1.474899040414893
    lift_coefficient: 1.3846379260285198
    aero_power_W: 0.05122394882902194
    damping_power_W: 0.0012394655918731424
    input_power_W: 0.05245946137768203
    rotation_amplitude_deg: 67.12680466034458
    alpha_midstroke_deg: 24.967153541351706
    flip_phase_deg: -16.293550274871407
    flip_duration: 0.16475
    floquet_multipliers:
    - [-0.13624360957941317, 0.08969421097765663]
    - [-0.13624360957941317, -0.08969421097765663]
    - [-4.200227169226873e-05, 5.811304930810716e-05]
    - [-4.200227169226873e-05, -5.811304930810716e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.535424705548914e-05}
  stable: true
  collocation_multipliers:
  - [-0.13624360957941317, 0.08969421097765663]
  - [-0.13624360957941317, -0.08969421097765663]
  - [-4.200227169226873e-05, 5.811304930810716e-05]
  - [-4.200227169226873e-05, -5.811304930810716e-05]
  arclength: 6.5096256628940035
  newton_iterations: 6
- parameter: 8.783576880748425
  frequency_hz: 8.78357688075
  initial_state: [0.8867431206350129, -1.087672579259542, 28.78037593183868, 16.24016354420851]
  metrics:
    stroke_amplitude_deg: 58.496719637915916
    mean_lift_N: 0.01922489522447372
    mean_lift_gf: 1.9603937353197798
    mean_drag_N: 0.013003210719738003
    lift_to_drag: 1.4784729432471333
    lift_coefficient: 1.3815630638017238
    aero_power_W: 0.05177961785327212
    damping_power_W: 0.0012510015358835952
    input_power_W: 0.05303161449181037
    rotation_amplitude_deg: 67.14261065837522
    alpha_midstroke_deg: 24.955129191397283
    flip_phase_deg: -16.376089138544355
    flip_duration: 0.16325000000000003
    floquet_multipliers:
    - [-0.11073131176375561, 0.13878164230346968]
    - [-0.11073131176375561, -0.13878164230346968]
    - [0.000243381268609573, 0.0]
    - [1.7642354098065914e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.87643288666394e-05}
  stable: true
  collocation_multipliers:
  - [-0.11073131176375561, 0.13878164230346968]
  - [-0.11073131176375561, -0.13878164230346968]
  - [0.000243381268609573, 0.0]
  - [1.7642354098065914e-05, 0.0]
  arclength: 6.559673022653025
  newton_iterations: 6
- parameter: 8.797895763250486
  frequency_hz: 8.79789576325
  initial_state: [0.8877376319255379, -1.0931579317315618, 29.052794554422032, 15.74769198966272]
  metrics:
    stroke_amplitude_deg: 58.67766861411735
    mean_lift_N: 0.01936658460557457
    mean_lift_gf: 1.9748420312313144
    mean_drag_N: 0.013068513347292764
    lift_to_drag: 1.481927139752778
    lift_coefficient: 1.3786762178085314
    aero_power_W: 0.052318806576448385
    damping_power_W: 0.0012619340011065714
    input_power_W: 0.053587220778155156
    rotation_amplitude_deg: 67.1560592103235
    alpha_midstroke_deg: 24.94647233547222
    flip_phase_deg: -16.450513387328368
    flip_duration: 0.16175
    floquet_multipliers:
    - [0.007801526625984677, 0.21971907831519988]
    - [0.007801526625984677, -0.21971907831519988]
    - [0.000695029088652076, 0.0]
    - [3.853212938563383e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012092809640245545}
  stable: true
  collocation_multipliers:
  - [0.007801526625984677, 0.21971907831519988]
  - [0.007801526625984677, -0.21971907831519988]
  - [0.000695029088652076, 0.0]
  - [3.853212938563383e-06, 0.0]
  arclength: 6.609720382412047
  newton_iterations: 4
- parameter: 8.818607086334834
  frequency_hz: 8.81860708633
  initial_state: [0.8891078550526873, -1.1009450802363594, 29.457635925499293, 15.106647864723152]
  metrics:
    stroke_amplitude_deg: 58.94141358864807
    mean_lift_N: 0.01957627928027284
    mean_lift_gf: 1.9962249371878105
    mean_drag_N: 0.013169024420355065
    lift_to_drag: 1.4865398267478513
    lift_coefficient: 1.3746800900473166
    aero_power_W: 0.05313047457243674
    damping_power_W: 0.0012781512195330271
    input_power_W: 0.05441617595847701
    rotation_amplitude_deg: 67.18138227179907
    alpha_midstroke_deg: 24.990150637115182
    flip_phase_deg: -16.54684831442796
    flip_duration: 0.15975
    floquet_multipliers:
    - [-0.059298767824774334, 0.17022432653590058]
    - [-0.059298767824774334, -0.17022432653590058]
    - [-1.3450543718834497e-05, 6.241429800109447e-05]
    - [-1.3450543718834497e-05, -6.241429800109447e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013874856831181122}
  stable: true
  collocation_multipliers:
  - [-0.059298767824774334, 0.17022432653590058]
  - [-0.059298767824774334, -0.17022432653590058]
  - [-1.3450543718834497e-05, 6.241429800109447e-05]
  - [-1.3450543718834497e-05, -6.241429800109447e-05]
  arclength: 6.674781950098776
  newton_iterations: 5
- parameter: 8.84679654254304
  frequency_hz: 8.84679654254
  initial_state: [0.890808235252245, -1.1100909379348953, 30.00468203155825, 14.736899402313814]
  metrics:
    stroke_amplitude_deg: 59.28507100452178
    mean_lift_N: 0.019867655608206927
    mean_lift_gf: 2.0259370537550465
    mean_drag_N: 0.013313867612037867
    lift_to_drag: 1.4922527538311547
    lift_coefficient: 1.3702393226172913
    aero_power_W: 0.05424706476652087
    damping_power_W: 0.0012982207077514296
    input_power_W: 0.055551800180420934
    rotation_amplitude_deg: 67.20842278040378
    alpha_midstroke_deg: 24.932836360198984
    flip_phase_deg: -16.61815338745027
    flip_duration: 0.15775
    floquet_multipliers:
    - [-0.02663203625388129, 0.1909697825658833]
    - [-0.02663203625388129, -0.1909697825658833]
    - [0.009607865702102626, 0.0]
    - [3.425730366520801e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011727263792484341}
  stable: true
  collocation_multipliers:
  - [-0.02663203625388129, 0.1909697825658833]
  - [-0.02663203625388129, -0.1909697825658833]
  - [0.009607865702102626, 0.0]
  - [3.425730366520801e-07, 0.0]
  arclength: 6.759361988091523
  newton_iterations: 6
- parameter: 8.851307845635825
  frequency_hz: 8.85130784564
  initial_state: [0.8909876008072641, -1.1109168033343406, 30.08853720832086, 14.843201499854697]
  metrics:
    stroke_amplitude_deg: 59.33136047071771
    mean_lift_N: 0.0199150754771025
    mean_lift_gf: 2.0307725346680567
    mean_drag_N: 0.013340231971306847
    lift_to_drag: 1.4928582591320234
    lift_coefficient: 1.3699698926004498
    aero_power_W: 0.05442579758468835
    damping_power_W: 0.0013005663057781749
    input_power_W: 0.05573112321705811
    rotation_amplitude_deg: 67.21193295875548
    alpha_midstroke_deg: 24.98304352923942
    flip_phase_deg: -16.609358758624367
    flip_duration: 0.1575
    floquet_multipliers:
    - [0.01403441178503107, 0.2068919341514266]
    - [0.01403441178503107, -0.2068919341514266]
    - [0.03384062962830279, 0.0]
    - [8.250481557884044e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.539800235221507e-05}
  stable: true
  collocation_multipliers:
  - [0.01403441178503107, 0.2068919341514266]
  - [0.01403441178503107, -0.2068919341514266]
  - [0.03384062962830279, 0.0]
  - [8.250481557884044e-08, 0.0]
  arclength: 6.769934492840616
  newton_iterations: 4
- parameter: 8.855590587960684
  frequency_hz: 8.85559058796
  initial_state: [0.8911269347133479, -1.1111128823852119, 30.160173262920242, 15.114886072175631]
  metrics:
    stroke_amplitude_deg: 59.367274884109754
    mean_lift_N: 0.01995984880882489
    mean_lift_gf: 2.035338143894693
    mean_drag_N: 0.013366071809274268
    lift_to_drag: 1.4933219792351724
    lift_coefficient: 1.3700629756781708
    aero_power_W: 0.054583469111178
    damping_power_W: 0.0013018242838621604
    input_power_W: 0.05588887915094276
    rotation_amplitude_deg: 67.2135711920146
    alpha_midstroke_deg: 24.9567366001978
    flip_phase_deg: -16.582033019455743
    flip_duration: 0.15775
    floquet_multipliers:
    - [0.04072106669875723, 0.2202633947857684]
    - [0.04072106669875723, -0.2202633947857684]
    - [0.08664648895229361, 0.0]
    - [2.7910851851777605e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.41586654997351e-05}
  stable: true
  collocation_multipliers:
  - [0.04072106669875723, 0.2202633947857684]
  - [0.04072106669875723, -0.2202633947857684]
  - [0.08664648895229361, 0.0]
  - [2.7910851851777605e-08, 0.0]
  arclength: 6.776806620927527
  newton_iterations: 5
- parameter: 8.858707208796973
  frequency_hz: 8.8587072088
  initial_state: [0.8911917469514973, -1.1102223994867404, 30.19724771489973, 15.590696159345358]
  metrics:
    stroke_amplitude_deg: 59.37969194062792
    mean_lift_N: 0.01999137796390993
    mean_lift_gf: 2.038553222956864
    mean_drag_N: 0.01338523984864503
    lift_to_drag: 1.4935390168547207
    lift_coefficient: 1.3706883611305627
    aero_power_W: 0.05467285615488727
    damping_power_W: 0.0013009759086757334
    input_power_W: 0.05597921013381401
    rotation_amplitude_deg: 67.21274994280526
    alpha_midstroke_deg: 24.98608305360263
    flip_phase_deg: -16.530962864764057
    flip_duration: 0.15825000000000003
    floquet_multipliers:
    - [-0.0073794288070992975, 0.20969658563939478]
    - [-0.0073794288070992975, -0.20969658563939478]
    - [0.20614903630581877, 0.0]
    - [1.2844631052494867e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.60726355043625e-05}
  stable: true
  collocation_multipliers:
  - [-0.0073794288070992975, 0.20969658563939478]
  - [-0.0073794288070992975, -0.20969658563939478]
  - [0.20614903630581877, 0.0]
  - [1.2844631052494867e-08, 0.0]
  arclength: 6.7857403874405104
  newton_iterations: 5
- parameter: 8.861063543916373
  frequency_hz: 8.86106354392
  initial_state: [0.8911431918834751, -1.1085861218908017, 30.215174619298907, 16.106200307156573]
  metrics:
    stroke_amplitude_deg: 59.37645844996881
    mean_lift_N: 0.020014053809876475
    mean_lift_gf: 2.040865515734372
    mean_drag_N: 0.013401681917529676
    lift_to_drag: 1.493398659439729
    lift_coefficient: 1.3716627725298813
    aero_power_W: 0.0547292587813992
    damping_power_W: 0.001299132548507955
    input_power_W: 0.05603373021774808
    rotation_amplitude_deg: 67.20971605558174
    alpha_midstroke_deg: 24.955189376328633
    flip_phase_deg: -16.47116262679711
    flip_duration: 0.159
    floquet_multipliers:
    - [-0.1563214004147004, 0.08366452001123216]
    - [-0.1563214004147004, -0.08366452001123216]
    - [0.1473445381575843, 0.0]
    - [2.4410409438703982e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.527989338172199e-05}
  stable: true
  collocation_multipliers:
  - [-0.1563214004147004, 0.08366452001123216]
  - [-0.1563214004147004, -0.08366452001123216]
  - [0.1473445381575843, 0.0]
  - [2.4410409438703982e-08, 0.0]
  arclength: 6.7973542839073895
  newton_iterations: 5
- parameter: 8.86653957955765
  frequency_hz: 8.86653957956
  initial_state: [0.8907971272746944, -1.1044830186039445, 30.26710198312677, 16.99065755492686]
  metrics:
    stroke_amplitude_deg: 59.36625350021934
    mean_lift_N: 0.020066520836982224
    mean_lift_gf: 2.04621566355302
    mean_drag_N: 0.013443660394653837
    lift_to_drag: 1.4926381839400014
    lift_coefficient: 1.3740326510583287
    aero_power_W: 0.05489226330812934
    damping_power_W: 0.0012956097415424265
    input_power_W: 0.056187599824104886
    rotation_amplitude_deg: 67.208393750891
    alpha_midstroke_deg: 24.932080317473346
    flip_phase_deg: -16.353410219959475
    flip_duration: 0.16025
    floquet_multipliers:
    - [0.12011384952992821, 0.0]
    - [-0.023019515331098712, 0.07142391730246492]
    - [-0.023019515331098712, -0.07142391730246492]
    - [1.6708180204533403e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.862737823536309e-06}
  stable: true
  collocation_multipliers:
  - [0.12011384952992821, 0.0]
  - [-0.023019515331098712, 0.07142391730246492]
  - [-0.023019515331098712, -0.07142391730246492]
  - [1.6708180204533403e-07, 0.0]
  arclength: 6.8124523493143325
  newton_iterations: 6
- parameter: 8.86982600814949
  frequency_hz: 8.86982600815
  initial_state: [0.8905827247934105, -1.1019400645382407, 30.296128121839942, 17.40273638235091]
  metrics:
    stroke_amplitude_deg: 59.359998203574065
    mean_lift_N: 0.02009638346536067
    mean_lift_gf: 2.0492608041849834
    mean_drag_N: 0.013466713529392618
    lift_to_drag: 1.4923005098087259
    lift_coefficient: 1.3753477474287272
    aero_power_W: 0.05498558911278751
    damping_power_W: 0.0012935542996137962
    input_power_W: 0.05627735030987095
    rotation_amplitude_deg: 67.20517462658896
    alpha_midstroke_deg: 24.987891811452617
    flip_phase_deg: -16.29254674215883
    flip_duration: 0.16125
    floquet_multipliers:
    - [-0.09653311171757298, 0.04448738174805644]
    - [-0.09653311171757298, -0.04448738174805644]
    - [0.1049052237614192, 0.0]
    - [9.488037362697948e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.186188618477699e-05}
  stable: true
  collocation_multipliers:
  - [-0.09653311171757298, 0.04448738174805644]
  - [-0.09653311171757298, -0.04448738174805644]
  - [0.1049052237614192, 0.0]
  - [9.488037362697948e-08, 0.0]
  arclength: 6.820001382017804
  newton_iterations: 5
- parameter: 8.87532603557106
  frequency_hz: 8.87532603557
  initial_state: [0.8902846853838906, -1.0981565274451832, 30.346557653215335, 17.88019593490272]
  metrics:
    stroke_amplitude_deg: 59.35637035142186
    mean_lift_N: 0.0201448063593255
    mean_lift_gf: 2.0541985651905086
    mean_drag_N: 0.013501645707909685
    lift_to_drag: 1.4920259940996707
    lift_coefficient: 1.3771218362796351
    aero_power_W: 0.055140719208898924
    damping_power_W: 0.00129086517656192
    input_power_W: 0.05642942339055624
    rotation_amplitude_deg: 67.20170790805624
    alpha_midstroke_deg: 24.96738594047063
    flip_phase_deg: -16.213527280114594
    flip_duration: 0.1625
    floquet_multipliers:
    - [-0.12185467779845335, 0.0023920090763137627]
    - [-0.12185467779845335, -0.0023920090763137627]
    - [0.07529625215908066, 0.0]
    - [9.420121715278107e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.829553404520257e-05}
  stable: true
  collocation_multipliers:
  - [-0.12185467779845335, 0.0023920090763137627]
  - [-0.12185467779845335, -0.0023920090763137627]
  - [0.07529625215908066, 0.0]
  - [9.420121715278107e-08, 0.0]
  arclength: 6.829815124532316
  newton_iterations: 6
- parameter: 8.881080294017162
  frequency_hz: 8.88108029402
  initial_state: [0.890045261745275, -1.0949120839864686, 30.404520752558014, 18.16725277098069]
  metrics:
    stroke_amplitude_deg: 59.362027991482066
    mean_lift_N: 0.02019468708918008
    mean_lift_gf: 2.059284984085297
    mean_drag_N: 0.013535124071588727
    lift_to_drag: 1.4920208327879527
    lift_coefficient: 1.3784805655835348
    aero_power_W: 0.055307482924414446
    damping_power_W: 0.0012890766377390843
    input_power_W: 0.056595422003912835
    rotation_amplitude_deg: 67.20127646032749
    alpha_midstroke_deg: 24.947909077216707
    flip_phase_deg: -16.15570628241069
    flip_duration: 0.1635
    floquet_multipliers:
    - [-0.08252788683962595, 0.015537570025057682]
    - [-0.08252788683962595, -0.015537570025057682]
    - [0.04818282658573095, 0.0]
    - [3.1334660754242773e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.0099827873300226e-05}
  stable: true
  collocation_multipliers:
  - [-0.08252788683962595, 0.015537570025057682]
  - [-0.08252788683962595, -0.015537570025057682]
  - [0.04818282658573095, 0.0]
  - [3.1334660754242773e-07, 0.0]
  arclength: 6.839628867046828
  newton_iterations: 5
- parameter: 8.887575011057091
  frequency_hz: 8.88757501106
  initial_state: [0.8898466548814579, -1.0918709240570645, 30.473447941665544, 18.332261048930977]
  metrics:
    stroke_amplitude_deg: 59.37621614920175
    mean_lift_N: 0.020250509087832207
    mean_lift_gf: 2.0649772437919376
    mean_drag_N: 0.013569783465576461
    lift_to_drag: 1.4923236718701716
    lift_coefficient: 1.3796118703602605
    aero_power_W: 0.0554968074637065
    damping_power_W: 0.0012878425157574454
    input_power_W: 0.05678678828250334
    rotation_amplitude_deg: 67.20156341601172
    alpha_midstroke_deg: 24.924355239542415
    flip_phase_deg: -16.11023269138828
    flip_duration: 0.1645
    floquet_multipliers:
    - [-0.09181931643909164, 0.012853640468065699]
    - [-0.09181931643909164, -0.012853640468065699]
    - [0.03062852774387135, 0.0]
    - [4.085261458865777e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.7654938834644055e-05}
  stable: true
  collocation_multipliers:
  - [-0.09181931643909164, 0.012853640468065699]
  - [-0.09181931643909164, -0.012853640468065699]
  - [0.03062852774387135, 0.0]
  - [4.085261458865777e-07, 0.0]
  arclength: 6.852386732315695
  newton_iterations: 4
- parameter: 8.894542253951363
  frequency_hz: 8.89454225395
  initial_state: [0.8896484700286983, -1.0894962407692919, 30.561853116373346, 18.35468784935037]
  metrics:
    stroke_amplitude_deg: 59.40234085511695
    mean_lift_N: 0.02031243985749921
    mean_lift_gf: 2.071292424783102
    mean_drag_N: 0.013608024446320364
    lift_to_drag: 1.4926810234377357
    lift_coefficient: 1.3804489141579697
    aero_power_W: 0.0557242655046917
    damping_power_W: 0.0012878174936041828
    input_power_W: 0.05701595987808997
    rotation_amplitude_deg: 67.20063299146202
    alpha_midstroke_deg: 24.917099416567392
    flip_phase_deg: -16.08153376088305
    flip_duration: 0.16550000000000004
    floquet_multipliers:
    - [-0.10572250653240245, 0.10571595881152844]
    - [-0.10572250653240245, -0.10571595881152844]
    - [0.020521393604129717, 0.0]
    - [2.3357113774763174e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.799639613843671e-05}
  stable: true
  collocation_multipliers:
  - [-0.10572250653240245, 0.10571595881152844]
  - [-0.10572250653240245, -0.10571595881152844]
  - [0.020521393604129717, 0.0]
  - [2.3357113774763174e-07, 0.0]
  arclength: 6.868971957165222
  newton_iterations: 4
- parameter: 8.901831291549378
  frequency_hz: 8.90183129155
  initial_state: [0.8894387433979684, -1.0876676355016786, 30.666836006790557, 18.276112084690315]
  metrics:
    stroke_amplitude_deg: 59.437851905045655
    mean_lift_N: 0.020379400149998478
    mean_lift_gf: 2.078120474371827
    mean_drag_N: 0.013650495257710397
    lift_to_drag: 1.492942180137186
    lift_coefficient: 1.3810806431939195
    aero_power_W: 0.055987848064133414
    damping_power_W: 0.0012890040105569146
    input_power_W: 0.05727701682970797
    rotation_amplitude_deg: 67.20376609765196
    alpha_midstroke_deg: 24.925358359674025
    flip_phase_deg: -16.065147892554304
    flip_duration: 0.16625
    floquet_multipliers:
    - [-0.06121246435988384, 0.1985666007686015]
    - [-0.06121246435988384, -0.1985666007686015]
    - [0.01440427663078081, 0.0]
    - [1.7007918609972348e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.876459472927403e-06}
  stable: true
  collocation_multipliers:
  - [-0.06121246435988384, 0.1985666007686015]
  - [-0.06121246435988384, -0.1985666007686015]
  - [0.01440427663078081, 0.0]
  - [1.7007918609972348e-07, 0.0]
  arclength: 6.890532749469607
  newton_iterations: 4
- parameter: 8.910778859562924
  frequency_hz: 8.91077885956
  initial_state: [0.8892123965329625, -1.085954700047834, 30.800769510314662, 18.103300650863474]
  metrics:
    stroke_amplitude_deg: 59.48722400863342
    mean_lift_N: 0.020462166421705723
    mean_lift_gf: 2.0865602852865885
    mean_drag_N: 0.013701302921930085
    lift_to_drag: 1.4934467574579575
    lift_coefficient: 1.3816099307978789
    aero_power_W: 0.05631665988883671
    damping_power_W: 0.0012910269054326328
    input_power_W: 0.057604912308985
    rotation_amplitude_deg: 67.2075895626969
    alpha_midstroke_deg: 24.939467411748776
    flip_phase_deg: -16.056832457162344
    flip_duration: 0.167
    floquet_multipliers:
    - [-0.0965416341883343, 0.08000024190403249]
    - [-0.0965416341883343, -0.08000024190403249]
    - [0.0062942033800575704, 0.0]
    - [1.0340394067616084e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.816403971701152e-05}
  stable: true
  collocation_multipliers:
  - [-0.0965416341883343, 0.08000024190403249]
  - [-0.0965416341883343, -0.08000024190403249]
  - [0.0062942033800575704, 0.0]
  - [1.0340394067616084e-06, 0.0]
  arclength: 6.918561779465307
  newton_iterations: 5
- parameter: 8.922467933984395
  frequency_hz: 8.92246793398
  initial_state: [0.8890602516558037, -1.08388255370706, 30.963282697971948, 17.81013927301282]
  metrics:
    stroke_amplitude_deg: 59.55363656902063
    mean_lift_N: 0.020566694583485548
    mean_lift_gf: 2.0972191914145553
    mean_drag_N: 0.01375935984086643
    lift_to_drag: 1.4947421116497566
    lift_coefficient: 1.381944194378585
    aero_power_W: 0.05671247964677958
    damping_power_W: 0.0012933151007030932
    input_power_W: 0.05800886096291852
    rotation_amplitude_deg: 67.21315230513696
    alpha_midstroke_deg: 24.925833788326024
    flip_phase_deg: -16.056997583785954
    flip_duration: 0.168
    floquet_multipliers:
    - [-0.08031493650112656, 0.09465466224206112]
    - [-0.08031493650112656, -0.09465466224206112]
    - [0.0013052962805812371, 0.0]
    - [5.035160277263943e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.2857708028563234e-05}
  stable: true
  collocation_multipliers:
  - [-0.08031493650112656, 0.09465466224206112]
  - [-0.08031493650112656, -0.09465466224206112]
  - [0.0013052962805812371, 0.0]
  - [5.035160277263943e-06, 0.0]
  arclength: 6.954999518459717
  newton_iterations: 4
- parameter: 8.93544730035359
  frequency_hz: 8.93544730035
  initial_state: [0.8888101496302729, -1.0827046303856038, 31.172973062075922, 17.37462949728447]
  metrics:
    stroke_amplitude_deg: 59.64123850396466
    mean_lift_N: 0.0206891718100405
    mean_lift_gf: 2.109708392778421
    mean_drag_N: 0.013832190285916512
    lift_to_drag: 1.4957263732198323
    lift_coefficient: 1.382069156550948
    aero_power_W: 0.05721449073231223
    damping_power_W: 0.0012980498452707634
    input_power_W: 0.05850988247789045
    rotation_amplitude_deg: 67.22223488119454
    alpha_midstroke_deg: 24.953662081780255
    flip_phase_deg: -16.07394288082907
    flip_duration: 0.16875
    floquet_multipliers:
    - [-0.09193772917742721, 0.09070042714777173]
    - [-0.09193772917742721, -0.09070042714777173]
    - [2.420267463115858e-05, 7.384459207974746e-05]
    - [2.420267463115858e-05, -7.384459207974746e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.542992704780692e-05}
  stable: true
  collocation_multipliers:
  - [-0.09193772917742721, 0.09070042714777173]
  - [-0.09193772917742721, -0.09070042714777173]
  - [2.420267463115858e-05, 7.384459207974746e-05]
  - [2.420267463115858e-05, -7.384459207974746e-05]
  arclength: 7.00236857915245
  newton_iterations: 5
- parameter: 8.952331655852015
  frequency_hz: 8.95233165585
  initial_state: [0.8885952787000811, -1.0817606515153677, 31.443614002231357, 16.730147636801043]
  metrics:
    stroke_amplitude_deg: 59.76183345513338
    mean_lift_N: 0.020847609642209636
    mean_lift_gf: 2.125864555399615
    mean_drag_N: 0.013921465083859618
    lift_to_drag: 1.4975154925597671
    lift_coefficient: 1.381811127947978
    aero_power_W: 0.057855707739649
    damping_power_W: 0.0013045923327428231
    input_power_W: 0.05915628956359131
    rotation_amplitude_deg: 67.23446824979382
    alpha_midstroke_deg: 24.903831376042756
    flip_phase_deg: -16.111048445783247
    flip_duration: 0.1695
    floquet_multipliers:
    - [0.026788676817953508, 0.2105475088499839]
    - [0.026788676817953508, -0.2105475088499839]
    - [0.0013722385713077342, 0.0]
    - [1.604225254114104e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.779513776298789e-05}
  stable: true
  collocation_multipliers:
  - [0.026788676817953508, 0.2105475088499839]
  - [0.026788676817953508, -0.2105475088499839]
  - [0.0013722385713077342, 0.0]
  - [1.604225254114104e-06, 0.0]
  arclength: 7.063948358053003
  newton_iterations: 5
- parameter: 8.975324671089224
  frequency_hz: 8.97532467109
  initial_state: [0.8883105875567607, -1.0816561171334798, 31.83229161954433, 15.747173298269074]
  metrics:
    stroke_amplitude_deg: 59.94078243132225
    mean_lift_N: 0.021068006411430147
    mean_lift_gf: 2.148338771285826
    mean_drag_N: 0.014044791770600364
    lift_to_drag: 1.5000582960248166
    lift_coefficient: 1.380991045229951
    aero_power_W: 0.058766346189285085
    damping_power_W: 0.0013151800469121972
    input_power_W: 0.06007379147935158
    rotation_amplitude_deg: 67.25322915525047
    alpha_midstroke_deg: 24.949460021444818
    flip_phase_deg: -16.182001043937962
    flip_duration: 0.16975
    floquet_multipliers:
    - [-0.07065640923667363, 0.13510493913541088]
    - [-0.07065640923667363, -0.13510493913541088]
    - [0.003367848505207417, 0.0]
    - [1.220037724713e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001287542646340181}
  stable: true
  collocation_multipliers:
  - [-0.07065640923667363, 0.13510493913541088]
  - [-0.07065640923667363, -0.13510493913541088]
  - [0.003367848505207417, 0.0]
  - [1.220037724713e-06, 0.0]
  arclength: 7.144002070623722
  newton_iterations: 6
- parameter: 8.995049421992723
  frequency_hz: 8.99504942199
  initial_state: [0.8880915869787522, -1.0823058820363323, 32.17294837888183, 14.868008916721097]
  metrics:
    stroke_amplitude_deg: 60.102090349346064
    mean_lift_N: 0.02125892831695879
    mean_lift_gf: 2.1678073875338457
    mean_drag_N: 0.014149235070349262
    lift_to_drag: 1.5024789828750813
    lift_coefficient: 1.3799637461683514
    aero_power_W: 0.059559924809239474
    damping_power_W: 0.001325105544087647
    input_power_W: 0.06087511787934498
    rotation_amplitude_deg: 67.26755564686721
    alpha_midstroke_deg: 24.921084361113703
    flip_phase_deg: -16.25433527911389
    flip_duration: 0.16999999999999998
    floquet_multipliers:
    - [-0.05805169388040407, 0.14405296006037605]
    - [-0.05805169388040407, -0.14405296006037605]
    - [0.0057940442597132135, 0.0]
    - [6.664016085237251e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00016283293285426705}
  stable: true
  collocation_multipliers:
  - [-0.05805169388040407, 0.14405296006037605]
  - [-0.05805169388040407, -0.14405296006037605]
  - [0.0057940442597132135, 0.0]
  - [6.664016085237251e-07, 0.0]
  arclength: 7.224055783194442
  newton_iterations: 5
- parameter: 9.02109364632615
  frequency_hz: 9.02109364633
  initial_state: [0.8881368950111086, -1.0837987802907068, 32.60773444336907, 13.580808916100697]
  metrics:
    stroke_amplitude_deg: 60.32718003250687
    mean_lift_N: 0.021507862142927103
    mean_lift_gf: 2.1931915733636975
    mean_drag_N: 0.014272329789127153
    lift_to_drag: 1.5069622451768228
    lift_coefficient: 1.3777340223423447
    aero_power_W: 0.06056189801841114
    damping_power_W: 0.00133813101113258
    input_power_W: 0.0619063180836997
    rotation_amplitude_deg: 67.28938234595341
    alpha_midstroke_deg: 24.912649960392347
    flip_phase_deg: -16.3729302735501
    flip_duration: 0.16975
    floquet_multipliers:
    - [-0.05667396090291795, 0.1526580360124621]
    - [-0.05667396090291795, -0.1526580360124621]
    - [0.00982208823803208, 0.0]
    - [3.439600712726212e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010158985949514924}
  stable: true
  collocation_multipliers:
  - [-0.05667396090291795, 0.1526580360124621]
  - [-0.05667396090291795, -0.1526580360124621]
  - [0.00982208823803208, 0.0]
  - [3.439600712726212e-07, 0.0]
  arclength: 7.328125609536376
  newton_iterations: 5
- parameter: 9.052963395613782
  frequency_hz: 9.05296339561
  initial_state: [0.8876635761254628, -1.0869056697818524, 33.21134857950443, 12.030257944766849]
  metrics:
    stroke_amplitude_deg: 60.619677401802605
    mean_lift_N: 0.02183212298941083
    mean_lift_gf: 2.226256977603038
    mean_drag_N: 0.014451630291624613
    lift_to_drag: 1.510703121298609
    lift_coefficient: 1.37530736884663
    aero_power_W: 0.06196592856125062
    damping_power_W: 0.0013582841776026205
    input_power_W: 0.06331419030320251
    rotation_amplitude_deg: 67.31965315479087
    alpha_midstroke_deg: 24.895793675847678
    flip_phase_deg: -16.51964081426793
    flip_duration: 0.16875
    floquet_multipliers:
    - [-0.08709740836345846, 0.1288218384412401]
    - [-0.08709740836345846, -0.1288218384412401]
    - [0.0018982215654894544, 0.0]
    - [1.7703767246794653e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015829683050090865}
  stable: true
  collocation_multipliers:
  - [-0.08709740836345846, 0.1288218384412401]
  - [-0.08709740836345846, -0.1288218384412401]
  - [0.0018982215654894544, 0.0]
  - [1.7703767246794653e-06, 0.0]
  arclength: 7.463416383780891
  newton_iterations: 6
- parameter: 9.069594883974643
  frequency_hz: 9.06959488397
  initial_state: [0.8875574232176918, -1.0888229056313539, 33.51883615282094, 11.189756812220867]
  metrics:
    stroke_amplitude_deg: 60.77735289323671
    mean_lift_N: 0.022000158484231536
    mean_lift_gf: 2.243391829445482
    mean_drag_N: 0.014537952903881872
    lift_to_drag: 1.5132913574343148
    lift_coefficient: 1.3736593342662917
    aero_power_W: 0.06267758004866801
    damping_power_W: 0.0013687171764127832
    input_power_W: 0.06403721277603959
    rotation_amplitude_deg: 67.33579818772029
    alpha_midstroke_deg: 24.93326090974898
    flip_phase_deg: -16.604356873338823
    flip_duration: 0.16824999999999998
    floquet_multipliers:
    - [0.10902003539396822, 0.17700807971848945]
    - [0.10902003539396822, -0.17700807971848945]
    - [0.04742070142932546, 0.0]
    - [4.0959409339330654e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014186203064420636}
  stable: true
  collocation_multipliers:
  - [0.10902003539396822, 0.17700807971848945]
  - [0.10902003539396822, -0.17700807971848945]
  - [0.04742070142932546, 0.0]
  - [4.0959409339330654e-08, 0.0]
  arclength: 7.531061770903149
  newton_iterations: 6
- parameter: 9.08835355837937
  frequency_hz: 9.08835355838
  initial_state: [0.8873831697969867, -1.0912058863830734, 33.8760217661302, 10.238534561618756]
  metrics:
    stroke_amplitude_deg: 60.9597541330071
    mean_lift_N: 0.02219312040417943
    mean_lift_gf: 2.2630684692713037
    mean_drag_N: 0.014638451916459204
    lift_to_drag: 1.5160838407527162
    lift_coefficient: 1.371747254126531
    aero_power_W: 0.06350762773603182
    damping_power_W: 0.001381184463108448
    input_power_W: 0.06487698792986583
    rotation_amplitude_deg: 67.35727919492153
    alpha_midstroke_deg: 24.913084972836586
    flip_phase_deg: -16.701497921853896
    flip_duration: 0.16725
    floquet_multipliers:
    - [0.06293649286579851, 0.17751350190345716]
    - [0.06293649286579851, -0.17751350190345716]
    - [0.05217712949857445, 0.0]
    - [4.420467295421151e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018225675469416252}
  stable: true
  collocation_multipliers:
  - [0.06293649286579851, 0.17751350190345716]
  - [0.06293649286579851, -0.17751350190345716]
  - [0.05217712949857445, 0.0]
  - [4.420467295421151e-08, 0.0]
  arclength: 7.598707158025406
  newton_iterations: 7
- parameter: 9.099780615701432
  frequency_hz: 9.0997806157
  initial_state: [0.8874347322770372, -1.0927995768570853, 34.0808995772081, 9.646188253723112]
  metrics:
    stroke_amplitude_deg: 61.0724791158616
    mean_lift_N: 0.02230780840534944
    mean_lift_gf: 2.274763390694013
    mean_drag_N: 0.01469121261117262
    lift_to_drag: 1.5184456855783588
    lift_coefficient: 1.3703027627164084
    aero_power_W: 0.06397751385912293
    damping_power_W: 0.001388198032007914
    input_power_W: 0.06536410457337646
    rotation_amplitude_deg: 67.36520185802834
    alpha_midstroke_deg: 24.9136884032285
    flip_phase_deg: -16.765276068379812
    flip_duration: 0.16675
    floquet_multipliers:
    - [-0.09434324122025688, 0.12439394928599232]
    - [-0.09434324122025688, -0.12439394928599232]
    - [-4.204620952155752e-05, 3.483610981460765e-05]
    - [-4.204620952155752e-05, -3.483610981460765e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.459022065499972e-05}
  stable: true
  collocation_multipliers:
  - [-0.09434324122025688, 0.12439394928599232]
  - [-0.09434324122025688, -0.12439394928599232]
  - [-4.204620952155752e-05, 3.483610981460765e-05]
  - [-4.204620952155752e-05, -3.483610981460765e-05]
  arclength: 7.639294390298761
  newton_iterations: 5
- parameter: 9.11230532471142
  frequency_hz: 9.11230532471
  initial_state: [0.8874767387639879, -1.0947044209787642, 34.31254857828159, 8.98250742347991]
  metrics:
    stroke_amplitude_deg: 61.199972030020035
    mean_lift_N: 0.022435856354239846
    mean_lift_gf: 2.287820647646224
    mean_drag_N: 0.014751292655974654
    lift_to_drag: 1.5209417152436973
    lift_coefficient: 1.3686621221799127
    aero_power_W: 0.06451097746820184
    damping_power_W: 0.0013964407905890284
    input_power_W: 0.06591362421621373
    rotation_amplitude_deg: 67.37707761891014
    alpha_midstroke_deg: 24.919569210730476
    flip_phase_deg: -16.837014168508695
    flip_duration: 0.16575
    floquet_multipliers:
    - [-0.09239071821781994, 0.13055770679559994]
    - [-0.09239071821781994, -0.13055770679559994]
    - [1.3790918035090416e-05, 5.422848403902965e-05]
    - [1.3790918035090416e-05, -5.422848403902965e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.415287805310806e-05}
  stable: true
  collocation_multipliers:
  - [-0.09239071821781994, 0.13055770679559994]
  - [-0.09239071821781994, -0.13055770679559994]
  - [1.3790918035090416e-05, 5.422848403902965e-05]
  - [1.3790918035090416e-05, -5.422848403902965e-05]
  arclength: 7.692057792254122
  newton_iterations: 5
- parameter: 9.128663996869635
  frequency_hz: 9.12866399687
  initial_state: [0.887295393475187, -1.0972619233406613, 34.63932953798188, 8.127854834563149]
  metrics:
    stroke_amplitude_deg: 61.36940017555496
    mean_lift_N: 0.022609805425869923
    mean_lift_gf: 2.3055585165035892
    mean_drag_N: 0.01484129675957675
    lift_to_drag: 1.5234386719799489
    lift_coefficient: 1.366756647663853
    aero_power_W: 0.0652733006895924
    damping_power_W: 0.0014084654121992437
    input_power_W: 0.06668352971344255
    rotation_amplitude_deg: 67.39402525602638
    alpha_midstroke_deg: 24.9051711388402
    flip_phase_deg: -16.927139636896126
    flip_duration: 0.1645
    floquet_multipliers:
    - [-0.1250890649081775, 0.11987453462115298]
    - [-0.1250890649081775, -0.11987453462115298]
    - [0.000586613484632736, 0.0]
    - [4.433070649686627e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.644748498584337e-05}
  stable: true
  collocation_multipliers:
  - [-0.1250890649081775, 0.11987453462115298]
  - [-0.1250890649081775, -0.11987453462115298]
  - [0.000586613484632736, 0.0]
  - [4.433070649686627e-06, 0.0]
  arclength: 7.760650214796091
  newton_iterations: 6
- parameter: 9.138116049950641
  frequency_hz: 9.13811604995
  initial_state: [0.8872697756236904, -1.0987675129237153, 34.819024037381794, 7.644925343990893]
  metrics:
    stroke_amplitude_deg: 61.46650316295234
    mean_lift_N: 0.022708080480749897
    mean_lift_gf: 2.3155797831828298
    mean_drag_N: 0.014888388523466061
    lift_to_drag: 1.525220842064873
    lift_coefficient: 1.3655343969203462
    aero_power_W: 0.06568992365871176
    damping_power_W: 0.001414922429274094
    input_power_W: 0.06711112246609342
    rotation_amplitude_deg: 67.40298287762671
    alpha_midstroke_deg: 24.921617869503674
    flip_phase_deg: -16.979755098228363
    flip_duration: 0.164
    floquet_multipliers:
    - [-0.059976285813429814, 0.1518043304006975]
    - [-0.059976285813429814, -0.1518043304006975]
    - [0.001971909113952542, 0.0]
    - [1.4443666216492934e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.352217452087834e-05}
  stable: true
  collocation_multipliers:
  - [-0.059976285813429814, 0.1518043304006975]
  - [-0.059976285813429814, -0.1518043304006975]
  - [0.001971909113952542, 0.0]
  - [1.4443666216492934e-06, 0.0]
  arclength: 7.794946426067076
  newton_iterations: 5
- parameter: 9.14789860116828
  frequency_hz: 9.14789860117
  initial_state: [0.8872313329486092, -1.100453530503598, 35.011903710154115, 7.1261943040080995]
  metrics:
    stroke_amplitude_deg: 61.570894293891875
    mean_lift_N: 0.022812105559242332
    mean_lift_gf: 2.3261873890923335
    mean_drag_N: 0.01493927713606001
    lift_to_drag: 1.5269885785958885
    lift_coefficient: 1.3642197618474872
    aero_power_W: 0.06613925041880672
    damping_power_W: 0.001422155148464167
    input_power_W: 0.06756864303056412
    rotation_amplitude_deg: 67.41438541252481
    alpha_midstroke_deg: 24.86783350078921
    flip_phase_deg: -17.036082253922114
    flip_duration: 0.16325000000000003
    floquet_multipliers:
    - [-0.09653793023141655, 0.13467201427292452]
    - [-0.09653793023141655, -0.13467201427292452]
    - [-4.7225296952328635e-05, 2.267898532651109e-05]
    - [-4.7225296952328635e-05, -2.267898532651109e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010711275184193788}
  stable: true
  collocation_multipliers:
  - [-0.09653793023141655, 0.13467201427292452]
  - [-0.09653793023141655, -0.13467201427292452]
  - [-4.7225296952328635e-05, 2.267898532651109e-05]
  - [-4.7225296952328635e-05, -2.267898532651109e-05]
  arclength: 7.839531500719356
  newton_iterations: 4
- parameter: 9.161920471678021
  frequency_hz: 9.16192047168
  initial_state: [0.886801670588798, -1.1025171499033817, 35.31014642318976, 6.444169000076125]
  metrics:
    stroke_amplitude_deg: 61.7148186537187
    mean_lift_N: 0.02296643308094167
    mean_lift_gf: 2.3419244166908855
    mean_drag_N: 0.015026298506515476
    lift_to_drag: 1.5284158684178486
    lift_coefficient: 1.3628691835950018
    aero_power_W: 0.06685021856393836
    damping_power_W: 0.0014333375587698945
    input_power_W: 0.06827358086342879
    rotation_amplitude_deg: 67.43019760812761
    alpha_midstroke_deg: 24.891369569486365
    flip_phase_deg: -17.105906139575346
    flip_duration: 0.1625
    floquet_multipliers:
    - [-0.1038076118261728, 0.14678003702324577]
    - [-0.1038076118261728, -0.14678003702324577]
    - [-9.233702038615661e-06, 4.6981042972289514e-05]
    - [-9.233702038615661e-06, -4.6981042972289514e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014610716404957053}
  stable: true
  collocation_multipliers:
  - [-0.1038076118261728, 0.14678003702324577]
  - [-0.1038076118261728, -0.14678003702324577]
  - [-9.233702038615661e-06, 4.6981042972289514e-05]
  - [-9.233702038615661e-06, -4.6981042972289514e-05]
  arclength: 7.89749209776732
  newton_iterations: 6
- parameter: 9.177358555747558
  frequency_hz: 9.17735855575
  initial_state: [0.8866460034285163, -1.1052143557035443, 35.622947015154075, 5.641202344713108]
  metrics:
    stroke_amplitude_deg: 61.881441309146624
    mean_lift_N: 0.023133695103631696
    mean_lift_gf: 2.3589803963261353
    mean_drag_N: 0.015109629404829732
    lift_to_drag: 1.5310564199699765
    lift_coefficient: 1.360822051032054
    aero_power_W: 0.06758496833860314
    damping_power_W: 0.001445183748197673
    input_power_W: 0.06901891419712278
    rotation_amplitude_deg: 67.44695304500368
    alpha_midstroke_deg: 24.864058402553564
    flip_phase_deg: -17.192717436788644
    flip_duration: 0.16125
    floquet_multipliers:
    - [0.10774380314413444, 0.17417230499206673]
    - [0.10774380314413444, -0.17417230499206673]
    - [0.024321192127079897, 0.0]
    - [6.850254419190195e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001628233334117724}
  stable: true
  collocation_multipliers:
  - [0.10774380314413444, 0.17417230499206673]
  - [0.10774380314413444, -0.17417230499206673]
  - [0.024321192127079897, 0.0]
  - [6.850254419190195e-08, 0.0]
  arclength: 7.955452694815285
  newton_iterations: 6
- parameter: 9.19350973649454
  frequency_hz: 9.19350973649
  initial_state: [0.886812939089217, -1.1085425497905022, 35.935358579515984, 4.76038073021453]
  metrics:
    stroke_amplitude_deg: 62.06467611475327
    mean_lift_N: 0.02330626260240168
    mean_lift_gf: 2.3765773839590154
    mean_drag_N: 0.015184189480824202
    lift_to_drag: 1.5349033039817288
    lift_coefficient: 1.3581055977761611
    aero_power_W: 0.06830483804196946
    damping_power_W: 0.0014570488501155251
    input_power_W: 0.06976861429516228
    rotation_amplitude_deg: 67.46104255587392
    alpha_midstroke_deg: 24.85604578230899
    flip_phase_deg: -17.292133709413527
    flip_duration: 0.15975
    floquet_multipliers:
    - [0.11248002343334645, 0.1703014136052642]
    - [0.11248002343334645, -0.1703014136052642]
    - [0.025454355936516126, 0.0]
    - [6.672919123299116e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.642449037081196e-05}
  stable: true
  collocation_multipliers:
  - [0.11248002343334645, 0.1703014136052642]
  - [0.11248002343334645, -0.1703014136052642]
  - [0.025454355936516126, 0.0]
  - [6.672919123299116e-08, 0.0]
  arclength: 8.013413291863248
  newton_iterations: 6
- parameter: 9.205864437823633
  frequency_hz: 9.20586443782
  initial_state: [0.886431499460796, -1.1104251417358928, 36.19713300623005, 4.176051642711961]
  metrics:
    stroke_amplitude_deg: 62.193260697037275
    mean_lift_N: 0.023443308789573458
    mean_lift_gf: 2.3905522058576025
    mean_drag_N: 0.015258116019134486
    lift_to_drag: 1.5364484553777351
    lift_coefficient: 1.3567995000328887
    aero_power_W: 0.0689333892525859
    damping_power_W: 0.0014669148340567967
    input_power_W: 0.0703955991307867
    rotation_amplitude_deg: 67.47810770821219
    alpha_midstroke_deg: 24.862267488751858
    flip_phase_deg: -17.352659600322657
    flip_duration: 0.159
    floquet_multipliers:
    - [-0.08091093996982389, 0.14467177614834026]
    - [-0.08091093996982389, -0.14467177614834026]
    - [-4.6839531397811784e-05, 1.85797280411129e-05]
    - [-4.6839531397811784e-05, -1.85797280411129e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.683593738929163e-05}
  stable: true
  collocation_multipliers:
  - [-0.08091093996982389, 0.14467177614834026]
  - [-0.08091093996982389, -0.14467177614834026]
  - [-4.6839531397811784e-05, 1.85797280411129e-05]
  - [-4.6839531397811784e-05, -1.85797280411129e-05]
  arclength: 8.071373888911213
  newton_iterations: 5
- parameter: 9.222781587673918
  frequency_hz: 9.22278158767
  initial_state: [0.8862855733021299, -1.1137827166134333, 36.55018238986934, 3.288262958601719]
  metrics:
    stroke_amplitude_deg: 62.38614760243939
    mean_lift_N: 0.02363171880678859
    mean_lift_gf: 2.4097646807817745
    mean_drag_N: 0.01534955717464298
    lift_to_drag: 1.5395700695409962
    lift_coefficient: 1.3542776053920849
    aero_power_W: 0.0697665671079365
    damping_power_W: 0.0014806855391677727
    input_power_W: 0.07124251898434651
    rotation_amplitude_deg: 67.49772623422871
    alpha_midstroke_deg: 24.90977940293991
    flip_phase_deg: -17.44846515390224
    flip_duration: 0.1575
    floquet_multipliers:
    - [-0.009885679344355303, 0.17520364078680084]
    - [-0.009885679344355303, -0.17520364078680084]
    - [0.003845287396904891, 0.0]
    - [5.712655034002835e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.644434847672498e-05}
  stable: true
  collocation_multipliers:
  - [-0.009885679344355303, 0.17520364078680084]
  - [-0.009885679344355303, -0.17520364078680084]
  - [0.003845287396904891, 0.0]
  - [5.712655034002835e-07, 0.0]
  arclength: 8.146722665073566
  newton_iterations: 5
- parameter: 9.243842148836373
  frequency_hz: 9.24384214884
  initial_state: [0.8861971970838183, -1.1180726491508153, 36.981136346285844, 2.218829994689413]
  metrics:
    stroke_amplitude_deg: 62.62675288238869
    mean_lift_N: 0.02386546140032789
    mean_lift_gf: 2.433599792011328
    mean_drag_N: 0.01545721895722216
    lift_to_drag: 1.5439686444486254
    lift_coefficient: 1.3510069264027207
    aero_power_W: 0.07078026164627044
    damping_power_W: 0.0014971992436455168
    input_power_W: 0.07228332814944428
    rotation_amplitude_deg: 67.51799782919412
    alpha_midstroke_deg: 24.870530361734257
    flip_phase_deg: -17.56385663328993
    flip_duration: 0.15575
    floquet_multipliers:
    - [-0.08764112102252136, 0.134302025184952]
    - [-0.08764112102252136, -0.134302025184952]
    - [-1.220804714820571e-05, 4.836755658265709e-05]
    - [-1.220804714820571e-05, -4.836755658265709e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.117030134804978e-05}
  stable: true
  collocation_multipliers:
  - [-0.08764112102252136, 0.134302025184952]
  - [-0.08764112102252136, -0.134302025184952]
  - [-1.220804714820571e-05, 4.836755658265709e-05]
  - [-1.220804714820571e-05, -4.836755658265709e-05]
  arclength: 8.244676074084625
  newton_iterations: 4
- parameter: 9.274643462102537
  frequency_hz: 9.2746434621
  initial_state: [0.8857415332891797, -1.1241539220361945, 37.63234553771949, 0.7479363838071664]
  metrics:
    stroke_amplitude_deg: 62.97584249809748
    mean_lift_N: 0.02421526035509957
    mean_lift_gf: 2.4692693585576695
    mean_drag_N: 0.015626788028969205
    lift_to_drag: 1.5495993361021414
    lift_coefficient: 1.346664137487966
    aero_power_W: 0.0723315904236316
    damping_power_W: 0.0015220493867586006
    input_power_W: 0.07385918949008988
    rotation_amplitude_deg: 67.55168895858026
    alpha_midstroke_deg: 24.89192741077145
    flip_phase_deg: -17.71249567329307
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.1075584000834017, 0.18851762807216374]
    - [0.1075584000834017, -0.18851762807216374]
    - [0.0029668425536180988, 0.0]
    - [4.425833881179956e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.513864879898264e-05}
  stable: true
  collocation_multipliers:
  - [0.1075584000834017, 0.18851762807216374]
  - [0.1075584000834017, -0.18851762807216374]
  - [0.0029668425536180988, 0.0]
  - [4.425833881179956e-07, 0.0]
  arclength: 8.372015505799002
  newton_iterations: 7
- parameter: 9.294413298294034
  frequency_hz: 9.29441329829
  initial_state: [0.8855421795270241, -1.1286049954386213, 38.056652016212766, -0.10100676201067992]
  metrics:
    stroke_amplitude_deg: 63.20448004236359
    mean_lift_N: 0.024445337001464656
    mean_lift_gf: 2.4927306472102764
    mean_drag_N: 0.01573721105803295
    lift_to_drag: 1.5533462003730771
    lift_coefficient: 1.3439060625100305
    aero_power_W: 0.07333175924818834
    damping_power_W: 0.001537523209328602
    input_power_W: 0.07487836436941843
    rotation_amplitude_deg: 67.57353614427012
    alpha_midstroke_deg: 24.84429246278748
    flip_phase_deg: -17.78427409769518
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.10423278162199066, 0.20342081746235974]
    - [0.10423278162199066, -0.20342081746235974]
    - [0.000419940664193942, 0.0]
    - [2.684489295636552e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012128886598910731}
  stable: true
  collocation_multipliers:
  - [0.10423278162199066, 0.20342081746235974]
  - [0.10423278162199066, -0.20342081746235974]
  - [0.000419940664193942, 0.0]
  - [2.684489295636552e-06, 0.0]
  arclength: 8.448419164827628
  newton_iterations: 5
- parameter: 9.34407567666264
  frequency_hz: 9.34407567666
  initial_state: [0.8826562592911676, -1.1300789590476223, 38.86831821102211, 7.7980154571332685]
  metrics:
    stroke_amplitude_deg: 63.40320537931802
    mean_lift_N: 0.025006796942560056
    mean_lift_gf: 2.5499836276975376
    mean_drag_N: 0.01609398282455824
    lift_to_drag: 1.5537979141124416
    lift_coefficient: 1.3516850667619622
    aero_power_W: 0.07536212403782941
    damping_power_W: 0.00153424303247462
    input_power_W: 0.07689314627915168
    rotation_amplitude_deg: 67.57183943509074
    alpha_midstroke_deg: 24.896617531252602
    flip_phase_deg: -17.245487947944273
    flip_duration: 0.1575
    floquet_multipliers:
    - [-0.06792509582443579, 0.15608842850362037]
    - [-0.06792509582443579, -0.15608842850362037]
    - [0.048171074635046, 0.0]
    - [3.5832266129811854e-08, 0.0]
    stable: true
    periodicity_residual: 0.00045656483972054995
  verification: {status: verified, energy_balance_error: -4.1886582981696546e-05}
  stable: true
  collocation_multipliers:
  - [0.04111224580661271, 0.0]
  - [-0.032310865910021316, 0.0056166476899515054]
  - [-0.032310865910021316, -0.0056166476899515054]
  - [1.088806500217289e-06, 0.0]
  arclength: 8.498081543196236
  newton_iterations: 4
- parameter: 9.368326465713682
  frequency_hz: 9.36832646571
  initial_state: [0.8810835393789054, -1.126034761565979, 39.26012249236074, 8.93925897565331]
  metrics:
    stroke_amplitude_deg: 63.51897126156628
    mean_lift_N: 0.025256531198622017
    mean_lift_gf: 2.5754494346817736
    mean_drag_N: 0.016236157602673683
    lift_to_drag: 1.5555731729570614
    lift_coefficient: 1.353179250379203
    aero_power_W: 0.0763655717820162
    damping_power_W: 0.001537590533108344
    input_power_W: 0.07790973122348102
    rotation_amplitude_deg: 67.57706577449805
    alpha_midstroke_deg: 24.86756487972185
    flip_phase_deg: -17.182646852732248
    flip_duration: 0.15975
    floquet_multipliers:
    - [0.16800049413343754, 0.2156852755951025]
    - [0.16800049413343754, -0.2156852755951025]
    - [0.012958605469023643, 0.0]
    - [5.087536339391699e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.43143501244997e-05}
  stable: true
  collocation_multipliers:
  - [0.16800049413343754, 0.2156852755951025]
  - [0.16800049413343754, -0.2156852755951025]
  - [0.012958605469023643, 0.0]
  - [5.087536339391699e-08, 0.0]
  arclength: 8.562642635075425
  newton_iterations: 6
- parameter: 9.383360647390104
  frequency_hz: 9.38336064739
  initial_state: [0.8797701303541908, -1.1248828354953835, 39.55229089032984, 9.061461273401706]
  metrics:
    stroke_amplitude_deg: 63.61540297399752
    mean_lift_N: 0.025420582550913434
    mean_lift_gf: 2.5921780170510247
    mean_drag_N: 0.01633597822578005
    lift_to_drag: 1.5561102126591255
    lift_coefficient: 1.353495098995799
    aero_power_W: 0.0771211126884015
    damping_power_W: 0.001544505470838726
    input_power_W: 0.0786535660547317
    rotation_amplitude_deg: 67.59173865139326
    alpha_midstroke_deg: 24.84279758031599
    flip_phase_deg: -17.1893385557929
    flip_duration: 0.16025
    floquet_multipliers:
    - [-0.02023218486135884, 0.018118841908150544]
    - [-0.02023218486135884, -0.018118841908150544]
    - [0.001167754602563501, 0.0]
    - [5.124793066304002e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015323023625062363}
  stable: true
  collocation_multipliers:
  - [-0.02023218486135884, 0.018118841908150544]
  - [-0.02023218486135884, -0.018118841908150544]
  - [0.001167754602563501, 0.0]
  - [5.124793066304002e-05, 0.0]
  arclength: 8.627203726954615
  newton_iterations: 6
- parameter: 9.403354030863213
  frequency_hz: 9.40335403086
  initial_state: [0.8783153119815488, -1.123025731726537, 39.920797377686675, 9.057456759427872]
  metrics:
    stroke_amplitude_deg: 63.74694492993495
    mean_lift_N: 0.025633676182065183
    mean_lift_gf: 2.613907520107803
    mean_drag_N: 0.016455542957470606
    lift_to_drag: 1.557753290080764
    lift_coefficient: 1.3534404067013444
    aero_power_W: 0.07806836812656562
    damping_power_W: 0.001552836687561539
    input_power_W: 0.07960401863001491
    rotation_amplitude_deg: 67.60511339550985
    alpha_midstroke_deg: 24.884305352721558
    flip_phase_deg: -17.21299823078795
    flip_duration: 0.16075
    floquet_multipliers:
    - [-0.039282138806865374, 0.10941875881256216]
    - [-0.039282138806865374, -0.10941875881256216]
    - [-6.613832696221425e-06, 5.811082021224297e-05]
    - [-6.613832696221425e-06, -5.811082021224297e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00021589593600948364}
  stable: true
  collocation_multipliers:
  - [-0.039282138806865374, 0.10941875881256216]
  - [-0.039282138806865374, -0.10941875881256216]
  - [-6.613832696221425e-06, 5.811082021224297e-05]
  - [-6.613832696221425e-06, -5.811082021224297e-05]
  arclength: 8.691764818833805
  newton_iterations: 6
- parameter: 9.419677906864226
  frequency_hz: 9.41967790686
  initial_state: [0.877589080502468, -1.1210900284011072, 40.19054745185304, 8.838934626784807]
  metrics:
    stroke_amplitude_deg: 63.85830971958475
    mean_lift_N: 0.025800382396617944
    mean_lift_gf: 2.6309068230861654
    mean_drag_N: 0.016532950902498674
    lift_to_drag: 1.5605430965574727
    lift_coefficient: 1.3527943174791521
    aero_power_W: 0.07874757090986895
    damping_power_W: 0.0015580168687016234
    input_power_W: 0.08031701578719311
    rotation_amplitude_deg: 67.60899200353204
    alpha_midstroke_deg: 24.818915799387835
    flip_phase_deg: -17.249658704247977
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [0.000648086213474253, 0.1516331039032432]
    - [0.000648086213474253, -0.1516331039032432]
    - [0.0009254126223930484, 0.0]
    - [2.1044958060861506e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001422862703566706}
  stable: true
  collocation_multipliers:
  - [0.000648086213474253, 0.1516331039032432]
  - [0.000648086213474253, -0.1516331039032432]
  - [0.0009254126223930484, 0.0]
  - [2.1044958060861506e-06, 0.0]
  arclength: 8.756325910712995
  newton_iterations: 5
- parameter: 9.437070693137983
  frequency_hz: 9.43707069314
  initial_state: [0.8763176085490636, -1.1200964514186262, 40.524203190771125, 8.535933157208605]
  metrics:
    stroke_amplitude_deg: 63.9875516502998
    mean_lift_N: 0.025988729000893454
    mean_lift_gf: 2.650112831690073
    mean_drag_N: 0.016634663825812253
    lift_to_drag: 1.5623236677958205
    lift_coefficient: 1.3521728410602425
    aero_power_W: 0.07960755102110453
    damping_power_W: 0.0015671411680926494
    input_power_W: 0.08118248823051373
    rotation_amplitude_deg: 67.62391590571625
    alpha_midstroke_deg: 24.86035399370546
    flip_phase_deg: -17.298615694711103
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [-0.058720329772335794, 0.08995795754033435]
    - [-0.058720329772335794, -0.08995795754033435]
    - [1.9167204860311818e-05, 5.8477326232397815e-05]
    - [1.9167204860311818e-05, -5.8477326232397815e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.603107131196747e-05}
  stable: true
  collocation_multipliers:
  - [-0.058720329772335794, 0.08995795754033435]
  - [-0.058720329772335794, -0.08995795754033435]
  - [1.9167204860311818e-05, 5.8477326232397815e-05]
  - [1.9167204860311818e-05, -5.8477326232397815e-05]
  arclength: 8.84025533015594
  newton_iterations: 4
- parameter: 9.461360590853804
  frequency_hz: 9.46136059085
  initial_state: [0.8741950406683051, -1.119457508826308, 41.017666577854136, 8.112716302668952]
  metrics:
    stroke_amplitude_deg: 64.17384523419126
    mean_lift_N: 0.026258492189330348
    mean_lift_gf: 2.677621021381445
    mean_drag_N: 0.016788170140243024
    lift_to_drag: 1.5641068663216582
    lift_coefficient: 1.3513226036303334
    aero_power_W: 0.08089376237251295
    damping_power_W: 0.0015820776360576663
    input_power_W: 0.08245916768858244
    rotation_amplitude_deg: 67.6464580859704
    alpha_midstroke_deg: 24.850890593767208
    flip_phase_deg: -17.372794841267392
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [-0.060196912035648295, 0.10004138842637515]
    - [-0.060196912035648295, -0.10004138842637515]
    - [0.0001688094289848155, 0.0]
    - [1.6209284134305805e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00020218879786824387}
  stable: true
  collocation_multipliers:
  - [-0.060196912035648295, 0.10004138842637515]
  - [-0.060196912035648295, -0.10004138842637515]
  - [0.0001688094289848155, 0.0]
  - [1.6209284134305805e-05, 0.0]
  arclength: 8.94936357543177
  newton_iterations: 6
- parameter: 9.486048686399075
  frequency_hz: 9.4860486864
  initial_state: [0.8727363066794024, -1.1183635748860827, 41.47595849772089, 7.380377648360639]
  metrics:
    stroke_amplitude_deg: 64.37204506836532
    mean_lift_N: 0.026523541274947125
    mean_lift_gf: 2.7046485063652854
    mean_drag_N: 0.0169151792473154
    lift_to_drag: 1.568031936708957
    lift_coefficient: 1.349518266586048
    aero_power_W: 0.08207205043506136
    damping_power_W: 0.0015952069446356935
    input_power_W: 0.0836726742610314
    rotation_amplitude_deg: 67.6668986039841
    alpha_midstroke_deg: 24.880056120761765
    flip_phase_deg: -17.47289701986699
    flip_duration: 0.16125
    floquet_multipliers:
    - [0.13869769416594335, 0.1382146509486128]
    - [0.13869769416594335, -0.1382146509486128]
    - [0.05741061569556927, 0.0]
    - [1.8724819714493168e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.473895309531308e-05}
  stable: true
  collocation_multipliers:
  - [0.13869769416594335, 0.1382146509486128]
  - [0.13869769416594335, -0.1382146509486128]
  - [0.05741061569556927, 0.0]
  - [1.8724819714493168e-08, 0.0]
  arclength: 9.058471820707599
  newton_iterations: 6
- parameter: 9.495840102402154
  frequency_hz: 9.4958401024
  initial_state: [0.8716350720534011, -1.1184445360759336, 41.6919694136656, 7.233966768119102]
  metrics:
    stroke_amplitude_deg: 64.4495235801548
    mean_lift_N: 0.026636501026933518
    mean_lift_gf: 2.7161671954167343
    mean_drag_N: 0.016984118828890536
    lift_to_drag: 1.5683181032403029
    lift_coefficient: 1.3492223840382545
    aero_power_W: 0.08264479266139794
    damping_power_W: 0.0016024755524587679
    input_power_W: 0.08423089744561085
    rotation_amplitude_deg: 67.67839484189855
    alpha_midstroke_deg: 24.853807041222453
    flip_phase_deg: -17.504741169077523
    flip_duration: 0.16125
    floquet_multipliers:
    - [0.14568640714735398, 0.13466346978582006]
    - [0.14568640714735398, -0.13466346978582006]
    - [0.04963784455151426, 0.0]
    - [2.028195371666665e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001943558568449414}
  stable: true
  collocation_multipliers:
  - [0.14568640714735398, 0.13466346978582006]
  - [0.14568640714735398, -0.13466346978582006]
  - [0.04963784455151426, 0.0]
  - [2.028195371666665e-08, 0.0]
  arclength: 9.113025943345514
  newton_iterations: 8
- parameter: 9.502938273134442
  frequency_hz: 9.50293827313
  initial_state: [0.8715360275142386, -1.1180106860805465, 41.80476715804095, 6.894415422406824]
  metrics:
    stroke_amplitude_deg: 64.5105444079002
    mean_lift_N: 0.026708953200564184
    mean_lift_gf: 2.7235552610284026
    mean_drag_N: 0.017007835230203758
    lift_to_drag: 1.5703911073369567
    lift_coefficient: 1.3483176132953727
    aero_power_W: 0.08292565752973197
    damping_power_W: 0.0016053528835155953
    input_power_W: 0.08454169892559635
    rotation_amplitude_deg: 67.68017914271917
    alpha_midstroke_deg: 24.829939591769904
    flip_phase_deg: -17.54329505322496
    flip_duration: 0.16075
    floquet_multipliers:
    - [0.08121618997222735, 0.15752623993238782]
    - [0.08121618997222735, -0.15752623993238782]
    - [0.020209057706696492, 0.0]
    - [6.127988250614442e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012642888047699412}
  stable: true
  collocation_multipliers:
  - [0.08121618997222735, 0.15752623993238782]
  - [0.08121618997222735, -0.15752623993238782]
  - [0.020209057706696492, 0.0]
  - [6.127988250614442e-08, 0.0]
  arclength: 9.129392180136888
  newton_iterations: 7
- parameter: 9.504024640013704
  frequency_hz: 9.50402464001
  initial_state: [0.8713248169347464, -1.118057713796078, 41.8359833669449, 6.8862109750971605]
  metrics:
    stroke_amplitude_deg: 64.51981290836731
    mean_lift_N: 0.026723085161278748
    mean_lift_gf: 2.7249963199745832
    mean_drag_N: 0.017019190314713106
    lift_to_drag: 1.5701737078629772
    lift_coefficient: 1.3483351641692192
    aero_power_W: 0.08301058541618395
    damping_power_W: 0.0016065959299425593
    input_power_W: 0.0846197116158505
    rotation_amplitude_deg: 67.68135791930922
    alpha_midstroke_deg: 24.861689472849125
    flip_phase_deg: -17.546518113595774
    flip_duration: 0.16075
    floquet_multipliers:
    - [0.12011690998440783, 0.15024267282478437]
    - [0.12011690998440783, -0.15024267282478437]
    - [0.01459945326064895, 0.0]
    - [7.556444976565877e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.99016585577243e-05}
  stable: true
  collocation_multipliers:
  - [0.12011690998440783, 0.15024267282478437]
  - [0.12011690998440783, -0.15024267282478437]
  - [0.01459945326064895, 0.0]
  - [7.556444976565877e-08, 0.0]
  arclength: 9.139211922211713
  newton_iterations: 3
- parameter: 9.505664989475928
  frequency_hz: 9.50566498948
  initial_state: [0.8710607597000468, -1.1181060939882477, 41.87860032129156, 6.869929370226503]
  metrics:
    stroke_amplitude_deg: 64.53341707112531
    mean_lift_N: 0.026743532320191
    mean_lift_gf: 2.727081349919799
    mean_drag_N: 0.01703381713106652
    lift_to_drag: 1.5700257971782356
    lift_coefficient: 1.3483325158252388
    aero_power_W: 0.08312563159268531
    damping_power_W: 0.0016082075176019482
    input_power_W: 0.08472767722638225
    rotation_amplitude_deg: 67.68608208387819
    alpha_midstroke_deg: 24.817076968817055
    flip_phase_deg: -17.55158202859274
    flip_duration: 0.16100000000000003
    floquet_multipliers:
    - [0.02719392844659107, 0.15455726092669766]
    - [0.02719392844659107, -0.15455726092669766]
    - [0.014725878065189022, 0.0]
    - [1.0438760519800843e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.272575038904801e-05}
  stable: true
  collocation_multipliers:
  - [0.02719392844659107, 0.15455726092669766]
  - [0.02719392844659107, -0.15455726092669766]
  - [0.014725878065189022, 0.0]
  - [1.0438760519800843e-07, 0.0]
  arclength: 9.151977586908984
  newton_iterations: 4
- parameter: 9.509927143708943
  frequency_hz: 9.50992714371
  initial_state: [0.8710131687117448, -1.1178706949471726, 41.946668207140746, 6.648617652430052]
  metrics:
    stroke_amplitude_deg: 64.57113673466438
    mean_lift_N: 0.026787060889712305
    mean_lift_gf: 2.7315200287266603
    mean_drag_N: 0.01704769971897089
    lift_to_drag: 1.5713006054361303
    lift_coefficient: 1.3477408516373404
    aero_power_W: 0.08329415941384294
    damping_power_W: 0.0016099561492149022
    input_power_W: 0.08491568215653322
    rotation_amplitude_deg: 67.68496835752048
    alpha_midstroke_deg: 24.801731320025908
    flip_phase_deg: -17.57620435503269
    flip_duration: 0.16050000000000003
    floquet_multipliers:
    - [-0.018755348718361514, 0.14209398411550128]
    - [-0.018755348718361514, -0.14209398411550128]
    - [0.0035830888695958683, 0.0]
    - [5.348436723331794e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001362126898310784}
  stable: true
  collocation_multipliers:
  - [-0.018755348718361514, 0.14209398411550128]
  - [-0.018755348718361514, -0.14209398411550128]
  - [0.0035830888695958683, 0.0]
  - [5.348436723331794e-07, 0.0]
  arclength: 9.168572951015438
  newton_iterations: 5
- parameter: 9.513213485959444
  frequency_hz: 9.51321348596
  initial_state: [0.8703560630084495, -1.1181130715055505, 42.03444366983172, 6.7274288375563485]
  metrics:
    stroke_amplitude_deg: 64.59366241837076
    mean_lift_N: 0.026828343929962133
    mean_lift_gf: 2.7357297272730374
    mean_drag_N: 0.017081040853161686
    lift_to_drag: 1.5706504164818638
    lift_coefficient: 1.347944874729886
    aero_power_W: 0.08353695876165057
    damping_power_W: 0.0016132389226528221
    input_power_W: 0.08513714343817555
    rotation_amplitude_deg: 67.69083142671583
    alpha_midstroke_deg: 24.80962327587388
    flip_phase_deg: -17.578821254272505
    flip_duration: 0.16050000000000003
    floquet_multipliers:
    - [0.14256009216018, 0.13395256778638434]
    - [0.14256009216018, -0.13395256778638434]
    - [0.02886368084195795, 0.0]
    - [3.5926424088315516e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015333197239959494}
  stable: true
  collocation_multipliers:
  - [0.14256009216018, 0.13395256778638434]
  - [0.14256009216018, -0.13395256778638434]
  - [0.02886368084195795, 0.0]
  - [3.5926424088315516e-08, 0.0]
  arclength: 9.190146924353828
  newton_iterations: 5
- parameter: 9.521194554383182
  frequency_hz: 9.52119455438
  initial_state: [0.8701000421868597, -1.1177945061367098, 42.17474069504155, 6.3405127476087895]
  metrics:
    stroke_amplitude_deg: 64.66528939192311
    mean_lift_N: 0.026913178402553563
    mean_lift_gf: 2.744380435985129
    mean_drag_N: 0.01711360734569549
    lift_to_drag: 1.5726186688116879
    lift_coefficient: 1.346952347055686
    aero_power_W: 0.08389351422166011
    damping_power_W: 0.0016174484416887373
    input_power_W: 0.08551848872903539
    rotation_amplitude_deg: 67.698722612843
    alpha_midstroke_deg: 24.809508933066844
    flip_phase_deg: -17.623675573802725
    flip_duration: 0.16050000000000003
    floquet_multipliers:
    - [0.14198946702597867, 0.12378633107930806]
    - [0.14198946702597867, -0.12378633107930806]
    - [0.1084969707745256, 0.0]
    - [1.0414462870051038e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.800512963215367e-05}
  stable: true
  collocation_multipliers:
  - [0.14198946702597867, 0.12378633107930806]
  - [0.14198946702597867, -0.12378633107930806]
  - [0.1084969707745256, 0.0]
  - [1.0414462870051038e-08, 0.0]
  arclength: 9.218193089693735
  newton_iterations: 9
- parameter: 9.522994741971791
  frequency_hz: 9.52299474197
  initial_state: [0.8696492334809464, -1.117999075584301, 42.22435619317682, 6.448943678788162]
  metrics:
    stroke_amplitude_deg: 64.67437497816273
    mean_lift_N: 0.026935876801018208
    mean_lift_gf: 2.746695028477432
    mean_drag_N: 0.017133461825431483
    lift_to_drag: 1.5721210970357922
    lift_coefficient: 1.3472001373656324
    aero_power_W: 0.08403214914840892
    damping_power_W: 0.0016191806775673614
    input_power_W: 0.08564292547288929
    rotation_amplitude_deg: 67.69945418648153
    alpha_midstroke_deg: 24.875895785586582
    flip_phase_deg: -17.62078634683519
    flip_duration: 0.16025
    floquet_multipliers:
    - [0.0435452955463454, 0.15375786390878607]
    - [0.0435452955463454, -0.15375786390878607]
    - [0.020864025337856335, 0.0]
    - [6.875257215550188e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.813248485602443e-05}
  stable: true
  collocation_multipliers:
  - [0.0435452955463454, 0.15375786390878607]
  - [0.0435452955463454, -0.15375786390878607]
  - [0.020864025337856335, 0.0]
  - [6.875257215550188e-08, 0.0]
  arclength: 9.235020788897678
  newton_iterations: 4
- parameter: 9.528382351557484
  frequency_hz: 9.52838235156
  initial_state: [0.8695376527523087, -1.1177791970633448, 42.315790511680014, 6.162309207404342]
  metrics:
    stroke_amplitude_deg: 64.7237517213821
    mean_lift_N: 0.026992529689406186
    mean_lift_gf: 2.752472015357557
    mean_drag_N: 0.01715308858190667
    lift_to_drag: 1.573625039042724
    lift_coefficient: 1.346450649836372
    aero_power_W: 0.08426137501965891
    damping_power_W: 0.0016218034152908028
    input_power_W: 0.08589402470242796
    rotation_amplitude_deg: 67.70109430894261
    alpha_midstroke_deg: 24.865395428951757
    flip_phase_deg: -17.65295603360314
    flip_duration: 0.16
    floquet_multipliers:
    - [0.015405036419280184, 0.152056588005754]
    - [0.015405036419280184, -0.152056588005754]
    - [0.00555185417537383, 0.0]
    - [3.0583801662774373e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012627499428304368}
  stable: true
  collocation_multipliers:
  - [0.015405036419280184, 0.152056588005754]
  - [0.015405036419280184, -0.152056588005754]
  - [0.00555185417537383, 0.0]
  - [3.0583801662774373e-07, 0.0]
  arclength: 9.256896797862806
  newton_iterations: 5
- parameter: 9.531894717990056
  frequency_hz: 9.53189471799
  initial_state: [0.8687709193898946, -1.1180086703447212, 42.41476788736171, 6.229972744970397]
  metrics:
    stroke_amplitude_deg: 64.74889364973225
    mean_lift_N: 0.02703771371094509
    mean_lift_gf: 2.7570795032906332
    mean_drag_N: 0.0171903052332187
    lift_to_drag: 1.5728466332696156
    lift_coefficient: 1.3466643351486507
    aero_power_W: 0.08453633875297299
    damping_power_W: 0.001625674642475186
    input_power_W: 0.08614309160179548
    rotation_amplitude_deg: 67.71046340473119
    alpha_midstroke_deg: 24.812770595397744
    flip_phase_deg: -17.65753102638596
    flip_duration: 0.16
    floquet_multipliers:
    - [-0.04232212330912152, 0.13200752286549808]
    - [-0.04232212330912152, -0.13200752286549808]
    - [0.0003293494365579416, 0.0]
    - [6.19772982218373e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00021965538153850242}
  stable: true
  collocation_multipliers:
  - [-0.04232212330912152, 0.13200752286549808]
  - [-0.04232212330912152, -0.13200752286549808]
  - [0.0003293494365579416, 0.0]
  - [6.19772982218373e-06, 0.0]
  arclength: 9.285335609517471
  newton_iterations: 5
- parameter: 9.539437614422729
  frequency_hz: 9.53943761442
  initial_state: [0.8685047159471269, -1.117780779738408, 42.552140531593814, 5.835794343696353]
  metrics:
    stroke_amplitude_deg: 64.81946675909175
    mean_lift_N: 0.027119250706278932
    mean_lift_gf: 2.7653939629005757
    mean_drag_N: 0.017222507596002606
    lift_to_drag: 1.5746400781134444
    lift_coefficient: 1.3456552337634835
    aero_power_W: 0.08488757208334055
    damping_power_W: 0.0016300621803158268
    input_power_W: 0.08651651451033368
    rotation_amplitude_deg: 67.71584680469326
    alpha_midstroke_deg: 24.81653412973081
    flip_phase_deg: -17.70273321838743
    flip_duration: 0.15975
    floquet_multipliers:
    - [0.10364756996281041, 0.15187641322245768]
    - [0.10364756996281041, -0.15187641322245768]
    - [0.015751508416603152, 0.0]
    - [6.989555608729822e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2942654116785902e-05}
  stable: true
  collocation_multipliers:
  - [0.10364756996281041, 0.15187641322245768]
  - [0.10364756996281041, -0.15187641322245768]
  - [0.015751508416603152, 0.0]
  - [6.989555608729822e-08, 0.0]
  arclength: 9.322306064668537
  newton_iterations: 4
- parameter: 9.547739481326765
  frequency_hz: 9.54773948133
  initial_state: [0.867581878483023, -1.117911439106229, 42.729585452832325, 5.735168972631919]
  metrics:
    stroke_amplitude_deg: 64.88434195636773
    mean_lift_N: 0.02721408163812587
    mean_lift_gf: 2.7750640267701887
    mean_drag_N: 0.01727734458798315
    lift_to_drag: 1.5751310335648445
    lift_coefficient: 1.3453191515896432
    aero_power_W: 0.08536237287460921
    damping_power_W: 0.0016359859888862595
    input_power_W: 0.08698426599563161
    rotation_amplitude_deg: 67.72322149273069
    alpha_midstroke_deg: 24.839108575090613
    flip_phase_deg: -17.730521530577857
    flip_duration: 0.1595
    floquet_multipliers:
    - [0.1574378251786719, 0.11680599309979824]
    - [0.1574378251786719, -0.11680599309979824]
    - [0.043482316022573284, 0.0]
    - [2.0709625550535696e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00016201628768779371}
  stable: true
  collocation_multipliers:
  - [0.1574378251786719, 0.11680599309979824]
  - [0.1574378251786719, -0.11680599309979824]
  - [0.043482316022573284, 0.0]
  - [2.0709625550535696e-08, 0.0]
  arclength: 9.370367656364921
  newton_iterations: 5
- parameter: 9.563008400550842
  frequency_hz: 9.56300840055
  initial_state: [0.86674748553875, -1.1177731269196562, 43.02071730789607, 5.076412016434191]
  metrics:
    stroke_amplitude_deg: 65.0233259207901
    mean_lift_N: 0.027382370041591712
    mean_lift_gf: 2.7922246681172176
    mean_drag_N: 0.017349774720110872
    lift_to_drag: 1.5782550772749588
    lift_coefficient: 1.3435572360550023
    aero_power_W: 0.08611651621173685
    damping_power_W: 0.001645492110851013
    input_power_W: 0.08777284382523479
    rotation_amplitude_deg: 67.73369166493666
    alpha_midstroke_deg: 24.813521358684852
    flip_phase_deg: -17.813944392759645
    flip_duration: 0.15875
    floquet_multipliers:
    - [0.03278632517132464, 0.1579428849015984]
    - [0.03278632517132464, -0.1579428849015984]
    - [0.004563179679567491, 0.0]
    - [3.1840921610391534e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012344937425627688}
  stable: true
  collocation_multipliers:
  - [0.03278632517132464, 0.1579428849015984]
  - [0.03278632517132464, -0.1579428849015984]
  - [0.004563179679567491, 0.0]
  - [3.1840921610391534e-07, 0.0]
  arclength: 9.432847725570221
  newton_iterations: 7
- parameter: 9.569222595976301
  frequency_hz: 9.56922259598
  initial_state: [0.8660254162793675, -1.1178740861600016, 43.1567999408955, 4.982982566682443]
  metrics:
    stroke_amplitude_deg: 65.07348794328055
    mean_lift_N: 0.027454138099684354
    mean_lift_gf: 2.7995429733583186
    mean_drag_N: 0.017391253078342977
    lift_to_drag: 1.578617594489066
    lift_coefficient: 1.3432563420908366
    aero_power_W: 0.0864830043581631
    damping_power_W: 0.0016502232906400577
    input_power_W: 0.08813256492153004
    rotation_amplitude_deg: 67.74205763288609
    alpha_midstroke_deg: 24.816694115811263
    flip_phase_deg: -17.836750259647822
    flip_duration: 0.15875
    floquet_multipliers:
    - [-0.09696699910951234, 0.13743720941563087]
    - [-0.09696699910951234, -0.13743720941563087]
    - [0.0020405979866044686, 0.0]
    - [6.399359820538577e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.5196639710091954e-06}
  stable: true
  collocation_multipliers:
  - [-0.09696699910951234, 0.13743720941563087]
  - [-0.09696699910951234, -0.13743720941563087]
  - [0.0020405979866044686, 0.0]
  - [6.399359820538577e-07, 0.0]
  arclength: 9.4703357670934
  newton_iterations: 4
- parameter: 9.571983416439167
  frequency_hz: 9.57198341644
  initial_state: [0.8660119800341791, -1.1178280389164819, 43.20231219805363, 4.808083893049734]
  metrics:
    stroke_amplitude_deg: 65.10067524857156
    mean_lift_N: 0.02748336196988161
    mean_lift_gf: 2.802522978782929
    mean_drag_N: 0.017399897358024777
    lift_to_drag: 1.5795128789772068
    lift_coefficient: 1.3427883583969318
    aero_power_W: 0.08659799330897452
    damping_power_W: 0.001651685440686406
    input_power_W: 0.08826038186122287
    rotation_amplitude_deg: 67.74499041507742
    alpha_midstroke_deg: 24.804903424271156
    flip_phase_deg: -17.85553520268362
    flip_duration: 0.15825000000000003
    floquet_multipliers:
    - [0.05790428606187828, 0.15323834001130204]
    - [0.05790428606187828, -0.15323834001130204]
    - [0.03245828493261937, 0.0]
    - [4.211509326457039e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001212674513324476}
  stable: true
  collocation_multipliers:
  - [0.05790428606187828, 0.15323834001130204]
  - [0.05790428606187828, -0.15323834001130204]
  - [0.03245828493261937, 0.0]
  - [4.211509326457039e-08, 0.0]
  arclength: 9.482519380588434
  newton_iterations: 4
- parameter: 9.573806094814652
  frequency_hz: 9.57380609481
  initial_state: [0.8656297777221635, -1.117899076708389, 43.2534376146819, 4.8251787859444235]
  metrics:
    stroke_amplitude_deg: 65.11486249569352
    mean_lift_N: 0.027506984818933856
    mean_lift_gf: 2.8049318390004596
    mean_drag_N: 0.01741837689134304
    lift_to_drag: 1.5791933422111717
    lift_coefficient: 1.3428455027556971
    aero_power_W: 0.08673975849809965
    damping_power_W: 0.0016536912572345684
    input_power_W: 0.08839084311344747
    rotation_amplitude_deg: 67.74868023447543
    alpha_midstroke_deg: 24.85640977451493
    flip_phase_deg: -17.859638180226145
    flip_duration: 0.1585
    floquet_multipliers:
    - [0.11330721988654299, 0.14013645341760825]
    - [0.11330721988654299, -0.14013645341760825]
    - [0.03979991161230392, 0.0]
    - [2.9089757691519375e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.948995387901737e-05}
  stable: true
  collocation_multipliers:
  - [0.11330721988654299, 0.14013645341760825]
  - [0.11330721988654299, -0.14013645341760825]
  - [0.03979991161230392, 0.0]
  - [2.9089757691519375e-08, 0.0]
  arclength: 9.498358078131977
  newton_iterations: 4
- parameter: 9.578797600342254
  frequency_hz: 9.57879760034
  initial_state: [0.8654164536925483, -1.117882586135108, 43.34557837048316, 4.584532726079161]
  metrics:
    stroke_amplitude_deg: 65.16168083893795
    mean_lift_N: 0.027561443638134446
    mean_lift_gf: 2.810485093088307
    mean_drag_N: 0.017439499862696002
    lift_to_drag: 1.5804033289446453
    lift_coefficient: 1.3421714073237447
    aero_power_W: 0.0869762080853439
    damping_power_W: 0.0016566209051900706
    input_power_W: 0.08864377007730888
    rotation_amplitude_deg: 67.749230913421
    alpha_midstroke_deg: 24.865283121174965
    flip_phase_deg: -17.888839887071466
    flip_duration: 0.158
    floquet_multipliers:
    - [0.029055139622411307, 0.1560329350579731]
    - [0.029055139622411307, -0.1560329350579731]
    - [0.02144523794579862, 0.0]
    - [6.935924590128176e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001234275884855493}
  stable: true
  collocation_multipliers:
  - [0.029055139622411307, 0.1560329350579731]
  - [0.029055139622411307, -0.1560329350579731]
  - [0.02144523794579862, 0.0]
  - [6.935924590128176e-08, 0.0]
  arclength: 9.518948384938584
  newton_iterations: 5
- parameter: 9.582237468434055
  frequency_hz: 9.58223746843
  initial_state: [0.864679061334955, -1.1180210023777901, 43.43891257715685, 4.661958305894713]
  metrics:
    stroke_amplitude_deg: 65.18551831421131
    mean_lift_N: 0.027605088699666908
    mean_lift_gf: 2.814935650774414
    mean_drag_N: 0.017474491876812145
    lift_to_drag: 1.5797362746952088
    lift_coefficient: 1.342349523766876
    aero_power_W: 0.08723946576738845
    damping_power_W: 0.0016602728681936979
    input_power_W: 0.08888305021962373
    rotation_amplitude_deg: 67.7575522377029
    alpha_midstroke_deg: 24.79483653711678
    flip_phase_deg: -17.893635861615575
    flip_duration: 0.15825000000000003
    floquet_multipliers:
    - [0.0771556281378729, 0.15694830320369732]
    - [0.0771556281378729, -0.15694830320369732]
    - [0.011018836670578593, 0.0]
    - [1.1029152849814533e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018775701235704107}
  stable: true
  collocation_multipliers:
  - [0.0771556281378729, 0.15694830320369732]
  - [0.0771556281378729, -0.15694830320369732]
  - [0.011018836670578593, 0.0]
  - [1.1029152849814533e-07, 0.0]
  arclength: 9.545715783787173
  newton_iterations: 5
- parameter: 9.59012733552809
  frequency_hz: 9.59012733553
  initial_state: [0.8643852463210264, -1.118005939642289, 43.582570645645355, 4.259673346516442]
  metrics:
    stroke_amplitude_deg: 65.2606916445395
    mean_lift_N: 0.0276912507695788
    mean_lift_gf: 2.8237217367377037
    mean_drag_N: 0.017506259284799628
    lift_to_drag: 1.5817914220899618
    lift_coefficient: 1.341229360775537
    aero_power_W: 0.08760942125599527
    damping_power_W: 0.0016649818382299976
    input_power_W: 0.0892798572122453
    rotation_amplitude_deg: 67.76466402822618
    alpha_midstroke_deg: 24.801714144073102
    flip_phase_deg: -17.941343222575835
    flip_duration: 0.1575
    floquet_multipliers:
    - [0.1712132395377115, 0.0878050045345194]
    - [0.1712132395377115, -0.0878050045345194]
    - [0.12017426808832558, 0.0]
    - [7.867243653259369e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.109012928927281e-05}
  stable: true
  collocation_multipliers:
  - [0.1712132395377115, 0.0878050045345194]
  - [0.1712132395377115, -0.0878050045345194]
  - [0.12017426808832558, 0.0]
  - [7.867243653259369e-09, 0.0]
  arclength: 9.580513402290338
  newton_iterations: 5
- parameter: 9.595223258997688
  frequency_hz: 9.595223259
  initial_state: [0.8639331355752018, -1.11806921240947, 43.685914761035846, 4.126493602374459]
  metrics:
    stroke_amplitude_deg: 65.30383601781847
    mean_lift_N: 0.02774852711059785
    mean_lift_gf: 2.829562298093421
    mean_drag_N: 0.017534425060364657
    lift_to_drag: 1.5825170779805866
    lift_coefficient: 1.3408029368401502
    aero_power_W: 0.08788274228613184
    damping_power_W: 0.0016683600756943362
    input_power_W: 0.08955907661480997
    rotation_amplitude_deg: 67.76577203781164
    alpha_midstroke_deg: 24.849630825192207
    flip_phase_deg: -17.96409359640968
    flip_duration: 0.15725
    floquet_multipliers:
    - [-0.011700404421644363, 0.1499109810068642]
    - [-0.011700404421644363, -0.1499109810068642]
    - [0.001280067796085638, 0.0]
    - [1.2071879085779884e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.903902636344311e-05}
  stable: true
  collocation_multipliers:
  - [-0.011700404421644363, 0.1499109810068642]
  - [-0.011700404421644363, -0.1499109810068642]
  - [0.001280067796085638, 0.0]
  - [1.2071879085779884e-06, 0.0]
  arclength: 9.603131854317395
  newton_iterations: 6
- parameter: 9.598616286305122
  frequency_hz: 9.59861628631
  initial_state: [0.8633190680468492, -1.1181638937634815, 43.77240671111334, 4.144444833097531]
  metrics:
    stroke_amplitude_deg: 65.32955582548594
    mean_lift_N: 0.02779047951645424
    mean_lift_gf: 2.8338402529359406
    mean_drag_N: 0.01756484826117004
    lift_to_drag: 1.5821645085252243
    lift_coefficient: 1.3408245074866767
    aero_power_W: 0.08812460150006467
    damping_power_W: 0.0016717284068699467
    input_power_W: 0.08978405198476438
    rotation_amplitude_deg: 67.77486348839147
    alpha_midstroke_deg: 24.845908207274164
    flip_phase_deg: -17.97289961331341
    flip_duration: 0.15725
    floquet_multipliers:
    - [0.18552864895276017, 0.04920804287943481]
    - [0.18552864895276017, -0.04920804287943481]
    - [0.16745416638665134, 0.0]
    - [5.888059965247557e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013674947720462117}
  stable: true
  collocation_multipliers:
  - [0.18552864895276017, 0.04920804287943481]
  - [0.18552864895276017, -0.04920804287943481]
  - [0.16745416638665134, 0.0]
  - [5.888059965247557e-09, 0.0]
  arclength: 9.625750306344452
  newton_iterations: 5
- parameter: 9.607329961447531
  frequency_hz: 9.60732996145
  initial_state: [0.8628556120161589, -1.1182265328443657, 43.94340584819238, 3.6991333464541105]
  metrics:
    stroke_amplitude_deg: 65.41521491397016
    mean_lift_N: 0.027888841551912867
    mean_lift_gf: 2.8438703891658075
    mean_drag_N: 0.017605317675349993
    lift_to_drag: 1.584114644574764
    lift_coefficient: 1.3396152645050687
    aero_power_W: 0.08857163460319453
    damping_power_W: 0.0016778012325650202
    input_power_W: 0.09025243066333385
    rotation_amplitude_deg: 67.78128552987245
    alpha_midstroke_deg: 24.790578799395174
    flip_phase_deg: -18.026396737355444
    flip_duration: 0.15675
    floquet_multipliers:
    - [0.13200479456996317, 0.1312199352794404]
    - [0.13200479456996317, -0.1312199352794404]
    - [0.037319253876554694, 0.0]
    - [2.7715591363261697e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.318279133637591e-05}
  stable: true
  collocation_multipliers:
  - [0.13200479456996317, 0.1312199352794404]
  - [0.13200479456996317, -0.1312199352794404]
  - [0.037319253876554694, 0.0]
  - [2.7715591363261697e-08, 0.0]
  arclength: 9.655154293979626
  newton_iterations: 7
- parameter: 9.61086566374242
  frequency_hz: 9.61086566374
  initial_state: [0.8625801982747029, -1.1182703594950874, 44.014929054885805, 3.578475608198434]
  metrics:
    stroke_amplitude_deg: 65.44716968886344
    mean_lift_N: 0.02792883772929506
    mean_lift_gf: 2.847948864219184
    mean_drag_N: 0.017623615630161887
    lift_to_drag: 1.5847393812593331
    lift_coefficient: 1.3392408264458497
    aero_power_W: 0.08875946967328939
    damping_power_W: 0.0016801588287886006
    input_power_W: 0.09044714651717964
    rotation_amplitude_deg: 67.7798538125726
    alpha_midstroke_deg: 24.814401169758295
    flip_phase_deg: -18.04418368718455
    flip_duration: 0.1565
    floquet_multipliers:
    - [0.01038552316589703, 0.16452972247383887]
    - [0.01038552316589703, -0.16452972247383887]
    - [0.010209359647513584, 0.0]
    - [1.291987416673404e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.312053382712072e-05}
  stable: true
  collocation_multipliers:
  - [0.01038552316589703, 0.16452972247383887]
  - [0.01038552316589703, -0.16452972247383887]
  - [0.010209359647513584, 0.0]
  - [1.291987416673404e-07, 0.0]
  arclength: 9.67279668656073
  newton_iterations: 4
- parameter: 9.615171903918338
  frequency_hz: 9.61517190392
  initial_state: [0.861957473327949, -1.1183486213308862, 44.10782130892082, 3.6307878956891795]
  metrics:
    stroke_amplitude_deg: 65.47575244796757
    mean_lift_N: 0.027978183837992297
    mean_lift_gf: 2.8529807669277782
    mean_drag_N: 0.017654749309621253
    lift_to_drag: 1.5847397970553518
    lift_coefficient: 1.339235609050966
    aero_power_W: 0.08901765241041482
    damping_power_W: 0.0016832729196407043
    input_power_W: 0.09069569075632204
    rotation_amplitude_deg: 67.78836478723952
    alpha_midstroke_deg: 24.801795304126173
    flip_phase_deg: -18.052979478555475
    flip_duration: 0.15625000000000003
    floquet_multipliers:
    - [0.1986533925047767, 0.04597362977167429]
    - [0.1986533925047767, -0.04597362977167429]
    - [0.06622309777713321, 0.0]
    - [1.2770324841897195e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.771579321824806e-05}
  stable: true
  collocation_multipliers:
  - [0.1986533925047767, 0.04597362977167429]
  - [0.1986533925047767, -0.04597362977167429]
  - [0.06622309777713321, 0.0]
  - [1.2770324841897195e-08, 0.0]
  arclength: 9.695731796916165
  newton_iterations: 5
- parameter: 9.622968553625453
  frequency_hz: 9.62296855363
  initial_state: [0.8615476891989001, -1.1184422238439498, 44.26085316169199, 3.224512113581319]
  metrics:
    stroke_amplitude_deg: 65.55328523644275
    mean_lift_N: 0.02806643050252475
    mean_lift_gf: 2.861979422384275
    mean_drag_N: 0.017690263207929234
    lift_to_drag: 1.5865468010642516
    lift_coefficient: 1.3381127150793164
    aero_power_W: 0.08941822931238963
    damping_power_W: 0.0016887391763803531
    input_power_W: 0.0911169300359575
    rotation_amplitude_deg: 67.79606041392726
    alpha_midstroke_deg: 24.82722548959935
    flip_phase_deg: -18.101409195553675
    flip_duration: 0.15575
    floquet_multipliers:
    - [0.03183757351810901, 0.15699496288998427]
    - [0.03183757351810901, -0.15699496288998427]
    - [0.01288271777343013, 0.0]
    - [1.0114925537131582e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010932707218719373}
  stable: true
  collocation_multipliers:
  - [0.03183757351810901, 0.15699496288998427]
  - [0.03183757351810901, -0.15699496288998427]
  - [0.01288271777343013, 0.0]
  - [1.0114925537131582e-07, 0.0]
  arclength: 9.725547440378232
  newton_iterations: 6
- parameter: 9.62778628184182
  frequency_hz: 9.62778628184
  initial_state: [0.8610092582696934, -1.1185335552144604, 44.3678107569358, 3.0971087703622007]
  metrics:
    stroke_amplitude_deg: 65.59609233020109
    mean_lift_N: 0.0281230043849464
    mean_lift_gf: 2.8677483528979213
    mean_drag_N: 0.017720639233347105
    lift_to_drag: 1.5870197465576685
    lift_coefficient: 1.3377207581767545
    aero_power_W: 0.0897058949820004
    damping_power_W: 0.0016925776066934626
    input_power_W: 0.0914044977797075
    rotation_amplitude_deg: 67.79838605546668
    alpha_midstroke_deg: 24.80364777211236
    flip_phase_deg: -18.123835071411165
    flip_duration: 0.1555
    floquet_multipliers:
    - [-0.033206353924293, 0.14744699037060388]
    - [-0.033206353924293, -0.14744699037060388]
    - [-3.291261891319485e-05, 2.14831379138858e-05]
    - [-3.291261891319485e-05, -2.14831379138858e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.591788325501137e-05}
  stable: true
  collocation_multipliers:
  - [-0.033206353924293, 0.14744699037060388]
  - [-0.033206353924293, -0.14744699037060388]
  - [-3.291261891319485e-05, 2.14831379138858e-05]
  - [-3.291261891319485e-05, -2.14831379138858e-05]
  arclength: 9.7553630838403
  newton_iterations: 4
- parameter: 9.634731601531046
  frequency_hz: 9.63473160153
  initial_state: [0.8600274489054637, -1.1186633888909439, 44.52498104778191, 3.0683217258378326]
  metrics:
    stroke_amplitude_deg: 65.64975566137893
    mean_lift_N: 0.028204626271018926
    mean_lift_gf: 2.8760714689541205
    mean_drag_N: 0.017770377731691458
    lift_to_drag: 1.5871708917430138
    lift_coefficient: 1.3374804750855291
    aero_power_W: 0.09013981089150452
    damping_power_W: 0.0016982222126292932
    input_power_W: 0.09182516847831615
    rotation_amplitude_deg: 67.80526862712044
    alpha_midstroke_deg: 24.833288768700953
    flip_phase_deg: -18.14640268068066
    flip_duration: 0.1555
    floquet_multipliers:
    - [-0.03393286409685249, 0.15489626580280572]
    - [-0.03393286409685249, -0.15489626580280572]
    - [0.0005754210659157838, 0.0]
    - [2.2818872377468894e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014009912566297723}
  stable: true
  collocation_multipliers:
  - [-0.03393286409685249, 0.15489626580280572]
  - [-0.03393286409685249, -0.15489626580280572]
  - [0.0005754210659157838, 0.0]
  - [2.2818872377468894e-06, 0.0]
  arclength: 9.794123420340986
  newton_iterations: 5
- parameter: 9.64505476480145
  frequency_hz: 9.6450547648
  initial_state: [0.859382096304358, -1.1188288805986915, 44.72870517215475, 2.6107175906314857]
  metrics:
    stroke_amplitude_deg: 65.74894745197
    mean_lift_N: 0.028321849019388626
    mean_lift_gf: 2.888024862658362
    mean_drag_N: 0.01781922297654767
    lift_to_drag: 1.5893986542883338
    lift_coefficient: 1.3361252429630386
    aero_power_W: 0.09067696249878773
    damping_power_W: 0.001705339408512109
    input_power_W: 0.09238826942224937
    rotation_amplitude_deg: 67.81314003421852
    alpha_midstroke_deg: 24.792469150906634
    flip_phase_deg: -18.20531949015929
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.023331116474033724, 0.15758206203165953]
    - [0.023331116474033724, -0.15758206203165953]
    - [0.010551852734705791, 0.0]
    - [1.2864016386133298e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.459169531851924e-05}
  stable: true
  collocation_multipliers:
  - [0.023331116474033724, 0.15758206203165953]
  - [0.023331116474033724, -0.15758206203165953]
  - [0.010551852734705791, 0.0]
  - [1.2864016386133298e-07, 0.0]
  arclength: 9.844511857791879
  newton_iterations: 5
- parameter: 9.65657829118031
  frequency_hz: 9.65657829118
  initial_state: [0.8584235415742059, -1.119073302986319, 44.97138674314539, 2.1443584108389167]
  metrics:
    stroke_amplitude_deg: 65.85972413781005
    mean_lift_N: 0.028456280697079298
    mean_lift_gf: 2.901733078786262
    mean_drag_N: 0.01788221832021528
    lift_to_drag: 1.5913171502279657
    lift_coefficient: 1.3347636194264574
    aero_power_W: 0.09132956947790993
    damping_power_W: 0.0017144581426051598
    input_power_W: 0.09305297981119187
    rotation_amplitude_deg: 67.83031314390583
    alpha_midstroke_deg: 24.7970122408729
    flip_phase_deg: -18.268773937931943
    flip_duration: 0.15375000000000003
    floquet_multipliers:
    - [0.022674575119780747, 0.16165264387832887]
    - [0.022674575119780747, -0.16165264387832887]
    - [0.009951564094605288, 0.0]
    - [1.2567712400080785e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.62053090072233e-05}
  stable: true
  collocation_multipliers:
  - [0.022674575119780747, 0.16165264387832887]
  - [0.022674575119780747, -0.16165264387832887]
  - [0.009951564094605288, 0.0]
  - [1.2567712400080785e-07, 0.0]
  arclength: 9.91001682647804
  newton_iterations: 5
- parameter: 9.671711679500328
  frequency_hz: 9.6717116795
  initial_state: [0.8567932510289212, -1.1193659861487308, 45.297820227566554, 1.774054330331973]
  metrics:
    stroke_amplitude_deg: 65.99308794242836
    mean_lift_N: 0.028633087136926628
    mean_lift_gf: 2.919762318113385
    mean_drag_N: 0.017973560209566565
    lift_to_drag: 1.5930670831528664
    lift_coefficient: 1.3334513107961046
    aero_power_W: 0.09221768458788483
    damping_power_W: 0.001726250934409059
    input_power_W: 0.09394476213238509
    rotation_amplitude_deg: 67.84291504262369
    alpha_midstroke_deg: 24.789589129520646
    flip_phase_deg: -18.337368739573023
    flip_duration: 0.15325
    floquet_multipliers:
    - [-0.007786127831255027, 0.15718688913907483]
    - [-0.007786127831255027, -0.15718688913907483]
    - [0.001191428212060849, 0.0]
    - [1.0891289956754068e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.798894929704195e-06}
  stable: true
  collocation_multipliers:
  - [-0.007786127831255027, 0.15718688913907483]
  - [-0.007786127831255027, -0.15718688913907483]
  - [0.001191428212060849, 0.0]
  - [1.0891289956754068e-06, 0.0]
  arclength: 9.99517328577005
  newton_iterations: 5
- parameter: 9.692526322138166
  frequency_hz: 9.69252632214
  initial_state: [0.8548910827026476, -1.1198591742418855, 45.737399285692376, 1.0385968333755058]
  metrics:
    stroke_amplitude_deg: 66.18860308869743
    mean_lift_N: 0.028876572839761364
    mean_lift_gf: 2.9445909499942755
    mean_drag_N: 0.018088062750727277
    lift_to_drag: 1.5964436456082234
    lift_coefficient: 1.3311218451065212
    aero_power_W: 0.09340764684150046
    damping_power_W: 0.0017424832255298816
    input_power_W: 0.09515764572931232
    rotation_amplitude_deg: 67.86590718313644
    alpha_midstroke_deg: 24.79606153449811
    flip_phase_deg: -18.443960266867375
    flip_duration: 0.15175000000000002
    floquet_multipliers:
    - [0.0635528784418476, 0.15548004186420017]
    - [0.0635528784418476, -0.15548004186420017]
    - [0.013137654445092982, 0.0]
    - [8.24015423101945e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.898117092295475e-05}
  stable: true
  collocation_multipliers:
  - [0.0635528784418476, 0.15548004186420017]
  - [0.0635528784418476, -0.15548004186420017]
  - [0.013137654445092982, 0.0]
  - [8.24015423101945e-08, 0.0]
  arclength: 10.105876682849663
  newton_iterations: 6
- parameter: 9.711676082973096
  frequency_hz: 9.71167608297
  initial_state: [0.8529313351556284, -1.12030084011187, 46.14717945036252, 0.47177243052368717]
  metrics:
    stroke_amplitude_deg: 66.36355445198231
    mean_lift_N: 0.029101549335420054
    mean_lift_gf: 2.967532168010488
    mean_drag_N: 0.018197561932209068
    lift_to_drag: 1.5992004557440904
    lift_coefficient: 1.3291715187219435
    aero_power_W: 0.09452374731649502
    damping_power_W: 0.001757375871483715
    input_power_W: 0.09629062201834085
    rotation_amplitude_deg: 67.88221377249562
    alpha_midstroke_deg: 24.808791150760403
    flip_phase_deg: -18.53414801089996
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.07685076076921701, 0.15255496278783917]
    - [0.07685076076921701, -0.15255496278783917]
    - [0.01455877903272229, 0.0]
    - [7.381831292116869e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.864751273814276e-05}
  stable: true
  collocation_multipliers:
  - [0.07685076076921701, 0.15255496278783917]
  - [0.07685076076921701, -0.15255496278783917]
  - [0.01455877903272229, 0.0]
  - [7.381831292116869e-08, 0.0]
  arclength: 10.216580079929276
  newton_iterations: 5
- parameter: 9.736484982787587
  frequency_hz: 9.73648498279
  initial_state: [0.8501396580775277, -1.1208512738519651, 46.68673985278675, -0.17318297933198368]
  metrics:
    stroke_amplitude_deg: 66.58630877877546
    mean_lift_N: 0.029395664946673034
    mean_lift_gf: 2.997523613738946
    mean_drag_N: 0.018345743983205515
    lift_to_drag: 1.602315227639887
    lift_coefficient: 1.3268492470269566
    aero_power_W: 0.09600893585235362
    damping_power_W: 0.0017772408700501617
    input_power_W: 0.0977849162677848
    rotation_amplitude_deg: 67.90950958498443
    alpha_midstroke_deg: 24.81471196729343
    flip_phase_deg: -18.642547141455022
    flip_duration: 0.14950000000000002
    floquet_multipliers:
    - [0.09163563573016972, 0.1472018681017558]
    - [0.09163563573016972, -0.1472018681017558]
    - [0.015028983866377804, 0.0]
    - [6.482510407939994e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.289007207960306e-05}
  stable: true
  collocation_multipliers:
  - [0.09163563573016972, 0.1472018681017558]
  - [0.09163563573016972, -0.1472018681017558]
  - [0.015028983866377804, 0.0]
  - [6.482510407939994e-08, 0.0]
  arclength: 10.360494496132773
  newton_iterations: 5
- parameter: 9.771773711743577
  frequency_hz: 9.77177371174
  initial_state: [0.8463543744764802, -1.121775034396064, 47.44724547223777, -1.2792929667212358]
  metrics:
    stroke_amplitude_deg: 66.90714822589571
    mean_lift_N: 0.02981774262347701
    mean_lift_gf: 3.0405635587562534
    mean_drag_N: 0.018549975989776556
    lift_to_drag: 1.6074275589310982
    lift_coefficient: 1.3234132895907353
    aero_power_W: 0.09809155337839656
    damping_power_W: 0.0018043848590400726
    input_power_W: 0.09989915906253527
    rotation_amplitude_deg: 67.94334772610712
    alpha_midstroke_deg: 24.786428436749834
    flip_phase_deg: -18.779514124281945
    flip_duration: 0.14775000000000002
    floquet_multipliers:
    - [0.03943787750001872, 0.15275628129224517]
    - [0.03943787750001872, -0.15275628129224517]
    - [0.0004304029056679241, 0.0]
    - [2.5474294464719878e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.224076287387988e-05}
  stable: true
  collocation_multipliers:
  - [0.03943787750001872, 0.15275628129224517]
  - [0.03943787750001872, -0.15275628129224517]
  - [0.0004304029056679241, 0.0]
  - [2.5474294464719878e-06, 0.0]
  arclength: 10.547583237197319
  newton_iterations: 7
- parameter: 9.884026956382305
  frequency_hz: 9.88402695638
  initial_state: [0.8314655597981516, -1.12646000152022, 49.79545659627617, -6.030958012036292]
  metrics:
    stroke_amplitude_deg: 67.41269791785244
    mean_lift_N: 0.031147576377226434
    mean_lift_gf: 3.1761688626826117
    mean_drag_N: 0.019327319673173755
    lift_to_drag: 1.6115828218259953
    lift_coefficient: 1.33102303506219
    aero_power_W: 0.10376092671150186
    damping_power_W: 0.0018250509092617303
    input_power_W: 0.10558934072653625
    rotation_amplitude_deg: 67.97236203259061
    alpha_midstroke_deg: 24.807616081132423
    flip_phase_deg: -18.196109854621135
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.029762880175594492, 0.1385364539694073]
    - [0.029762880175594492, -0.1385364539694073]
    - [0.0019992721109906406, 0.0]
    - [5.627737626755975e-07, 0.0]
    stable: true
    periodicity_residual: 0.00010713769988145372
  verification: {status: verified, energy_balance_error: 3.1850807567504095e-05}
  stable: true
  collocation_multipliers:
  - [-0.008494295622155916, 0.07363882118105496]
  - [-0.008494295622155916, -0.07363882118105496]
  - [-2.6052872869548797e-05, 5.9288436076617476e-05]
  - [-2.6052872869548797e-05, -5.9288436076617476e-05]
  arclength: 10.659836481836047
  newton_iterations: 4
- parameter: 9.916972679029637
  frequency_hz: 9.91697267903
  initial_state: [0.8270193565042838, -1.1275130167565721, 50.47482486486001, -6.994220258861962]
  metrics:
    stroke_amplitude_deg: 67.60267877944943
    mean_lift_N: 0.03151647262627094
    mean_lift_gf: 3.2137858112883544
    mean_drag_N: 0.019515532972528178
    lift_to_drag: 1.6149429621336178
    lift_coefficient: 1.3303445400196894
    aero_power_W: 0.10551394549404117
    damping_power_W: 0.001839269750610582
    input_power_W: 0.1073794179304273
    rotation_amplitude_deg: 67.99155377111687
    alpha_midstroke_deg: 24.73993484169705
    flip_phase_deg: -18.24547524252823
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.10847293836235178, 0.13933440418017817]
    - [0.10847293836235178, -0.13933440418017817]
    - [0.002089342003977674, 0.0]
    - [3.4005462824180195e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00024401962946496515}
  stable: true
  collocation_multipliers:
  - [0.10847293836235178, 0.13933440418017817]
  - [0.10847293836235178, -0.13933440418017817]
  - [0.002089342003977674, 0.0]
  - [3.4005462824180195e-07, 0.0]
  arclength: 10.805765699866392
  newton_iterations: 7
- parameter: 9.92973785095169
  frequency_hz: 9.92973785095
  initial_state: [0.8243614181664637, -1.127158206213749, 50.76325638877799, -6.789271437224112]
  metrics:
    stroke_amplitude_deg: 67.67541474638396
    mean_lift_N: 0.031665873386891266
    mean_lift_gf: 3.2290204490719323
    mean_drag_N: 0.019612367745299814
    lift_to_drag: 1.6145869686988776
    lift_coefficient: 1.3303521747140712
    aero_power_W: 0.10635618144669931
    damping_power_W: 0.0018488104639516605
    input_power_W: 0.10818804228454065
    rotation_amplitude_deg: 68.00681723040967
    alpha_midstroke_deg: 24.72694234960173
    flip_phase_deg: -18.267499950563604
    flip_duration: 0.1555
    floquet_multipliers:
    - [0.0599660061406906, 0.14025338692884776]
    - [0.0599660061406906, -0.14025338692884776]
    - [0.002276000069681421, 0.0]
    - [4.1101186539918086e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015666820244088954}
  stable: true
  collocation_multipliers:
  - [0.0599660061406906, 0.14025338692884776]
  - [0.0599660061406906, -0.14025338692884776]
  - [0.002276000069681421, 0.0]
  - [4.1101186539918086e-07, 0.0]
  arclength: 10.893323230684599
  newton_iterations: 5
- parameter: 9.952324859777182
  frequency_hz: 9.95232485978
  initial_state: [0.8212746836974543, -1.12777531621301, 51.22696804829121, -7.383074225569426]
  metrics:
    stroke_amplitude_deg: 67.81426687076826
    mean_lift_N: 0.03191891313903182
    mean_lift_gf: 3.2548233228504966
    mean_drag_N: 0.01973573610756376
    lift_to_drag: 1.617315562240358
    lift_coefficient: 1.3294421277975548
    aero_power_W: 0.10757868070149698
    damping_power_W: 0.0018598707876928589
    input_power_W: 0.10944291572059492
    rotation_amplitude_deg: 68.0191245777013
    alpha_midstroke_deg: 24.753516927210324
    flip_phase_deg: -18.325001066478716
    flip_duration: 0.1555
    floquet_multipliers:
    - [-0.09511700708831829, 0.04525927206082657]
    - [-0.09511700708831829, -0.04525927206082657]
    - [0.014003315576169156, 0.0]
    - [1.3411439171851282e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.9876783036557845e-05}
  stable: true
  collocation_multipliers:
  - [-0.09511700708831829, 0.04525927206082657]
  - [-0.09511700708831829, -0.04525927206082657]
  - [0.014003315576169156, 0.0]
  - [1.3411439171851282e-07, 0.0]
  arclength: 11.007148020748268
  newton_iterations: 6
- parameter: 9.956200588128976
  frequency_hz: 9.95620058813
  initial_state: [0.8210840434205748, -1.1281322396635705, 51.29721701028138, -7.673945217114002]
  metrics:
    stroke_amplitude_deg: 67.84123121891106
    mean_lift_N: 0.0319598131069667
    mean_lift_gf: 3.258993958891844
    mean_drag_N: 0.019747502812625974
    lift_to_drag: 1.618423018354125
    lift_coefficient: 1.329052339761787
    aero_power_W: 0.10773734505242609
    damping_power_W: 0.00186075353790398
    input_power_W: 0.10962459397541872
    rotation_amplitude_deg: 68.0209311953106
    alpha_midstroke_deg: 24.74080395326223
    flip_phase_deg: -18.340392690376913
    flip_duration: 0.1555
    floquet_multipliers:
    - [0.14918017420219246, 0.10507213489546142]
    - [0.14918017420219246, -0.10507213489546142]
    - [0.020428587428990955, 0.0]
    - [3.053323693134197e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00024169197921586767}
  stable: true
  collocation_multipliers:
  - [0.14918017420219246, 0.10507213489546142]
  - [0.14918017420219246, -0.10507213489546142]
  - [0.020428587428990955, 0.0]
  - [3.053323693134197e-08, 0.0]
  arclength: 11.021376119506227
  newton_iterations: 6
- parameter: 9.957126864596068
  frequency_hz: 9.9571268646
  initial_state: [0.8206077923664332, -1.12788741118542, 51.32514490977213, -7.493571179436182]
  metrics:
    stroke_amplitude_deg: 67.84416482765513
    mean_lift_N: 0.0319724246980975
    mean_lift_gf: 3.2602799832865967
    mean_drag_N: 0.019762222853504346
    lift_to_drag: 1.6178556903798895
    lift_coefficient: 1.3292144749865726
    aero_power_W: 0.10784143324996365
    damping_power_W: 0.001862346944090417
    input_power_W: 0.10971181451455793
    rotation_amplitude_deg: 68.02307426424365
    alpha_midstroke_deg: 24.799624542494424
    flip_phase_deg: -18.338545464581742
    flip_duration: 0.1555
    floquet_multipliers:
    - [0.35173958842457087, 0.0]
    - [0.13029901019356965, 0.0]
    - [0.016279920076583704, 0.0]
    - [2.8376290034593095e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.323113321399237e-05}
  stable: true
  collocation_multipliers:
  - [0.35173958842457087, 0.0]
  - [0.13029901019356965, 0.0]
  - [0.016279920076583704, 0.0]
  - [2.8376290034593095e-08, 0.0]
  arclength: 11.035604218264186
  newton_iterations: 4
- parameter: 9.958274413913237
  frequency_hz: 9.95827441391
  initial_state: [0.8199968333079738, -1.1275893346782098, 51.360888511754744, -7.26353771578982]
  metrics:
    stroke_amplitude_deg: 67.84785253701234
    mean_lift_N: 0.031988160747606
    mean_lift_gf: 3.2618846137678004
    mean_drag_N: 0.019781198729299395
    lift_to_drag: 1.6170992054301527
    lift_coefficient: 1.3294176763333738
    aero_power_W: 0.10797654221366586
    damping_power_W: 0.001864503381118857
    input_power_W: 0.10982285637723072
    rotation_amplitude_deg: 68.02863099892592
    alpha_midstroke_deg: 24.7863970888748
    flip_phase_deg: -18.336497028468123
    flip_duration: 0.1555
    floquet_multipliers:
    - [0.18996000670524182, 0.05950329043172083]
    - [0.18996000670524182, -0.05950329043172083]
    - [0.019384218654328312, 0.0]
    - [2.6818488528184847e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00016562324231962243}
  stable: true
  collocation_multipliers:
  - [0.18996000670524182, 0.05950329043172083]
  - [0.18996000670524182, -0.05950329043172083]
  - [0.019384218654328312, 0.0]
  - [2.6818488528184847e-08, 0.0]
  arclength: 11.054100746649533
  newton_iterations: 4
- parameter: 9.965416597856898
  frequency_hz: 9.96541659786
  initial_state: [0.8192789953740279, -1.127935663413689, 51.49849790189766, -7.572258593557422]
  metrics:
    stroke_amplitude_deg: 67.89443937242591
    mean_lift_N: 0.032066025773143894
    mean_lift_gf: 3.2698246366642936
    mean_drag_N: 0.0198115271022734
    lift_to_drag: 1.6185539664665363
    lift_coefficient: 1.3289185930112588
    aero_power_W: 0.10832145792963743
    damping_power_W: 0.0018671926867590552
    input_power_W: 0.11019423958144876
    rotation_amplitude_deg: 68.03005730197766
    alpha_midstroke_deg: 24.726246128506702
    flip_phase_deg: -18.360306760554977
    flip_duration: 0.1555
    floquet_multipliers:
    - [0.18075746618425576, 0.06793419159550376]
    - [0.18075746618425576, -0.06793419159550376]
    - [0.020331685532039036, 0.0]
    - [2.7288287578385216e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.0719212487916565e-05}
  stable: true
  collocation_multipliers:
  - [0.18075746618425576, 0.06793419159550376]
  - [0.18075746618425576, -0.06793419159550376]
  - [0.020331685532039036, 0.0]
  - [2.7288287578385216e-08, 0.0]
  arclength: 11.078146233550484
  newton_iterations: 7
- parameter: 9.966697936919974
  frequency_hz: 9.96669793692
  initial_state: [0.8188092704663198, -1.1277878885524382, 51.5344781127723, -7.462136422466451]
  metrics:
    stroke_amplitude_deg: 67.90078579937583
    mean_lift_N: 0.032082668234605455
    mean_lift_gf: 3.271521695441915
    mean_drag_N: 0.019826854141470143
    lift_to_drag: 1.618142142252455
    lift_coefficient: 1.329017986157199
    aero_power_W: 0.10843944787511328
    damping_power_W: 0.001868863516388783
    input_power_W: 0.11029860895719643
    rotation_amplitude_deg: 68.0316958741189
    alpha_midstroke_deg: 24.77796329744758
    flip_phase_deg: -18.361070984279106
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.14452701553896732, 0.10604632934912238]
    - [0.14452701553896732, -0.10604632934912238]
    - [0.016555546547982802, 0.0]
    - [3.9244412328888536e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.796515565671645e-05}
  stable: true
  collocation_multipliers:
  - [0.14452701553896732, 0.10604632934912238]
  - [0.14452701553896732, -0.10604632934912238]
  - [0.016555546547982802, 0.0]
  - [3.9244412328888536e-08, 0.0]
  arclength: 11.092573525691055
  newton_iterations: 4
- parameter: 9.971961595812553
  frequency_hz: 9.97196159581
  initial_state: [0.8183419965411569, -1.1281160765166927, 51.63595433890365, -7.745129092464555]
  metrics:
    stroke_amplitude_deg: 67.93673817979862
    mean_lift_N: 0.032140138964589345
    mean_lift_gf: 3.2773820789555397
    mean_drag_N: 0.019847659290982568
    lift_to_drag: 1.6193415300710874
    lift_coefficient: 1.328586220932822
    aero_power_W: 0.10868795982760579
    damping_power_W: 0.0018707967459749642
    input_power_W: 0.11056989193914744
    rotation_amplitude_deg: 68.03350209069367
    alpha_midstroke_deg: 24.79022850506068
    flip_phase_deg: -18.381222725078672
    flip_duration: 0.15525
    floquet_multipliers:
    - [-0.10243330188008523, 0.07639835759576893]
    - [-0.10243330188008523, -0.07639835759576893]
    - [0.012803581188459574, 0.0]
    - [1.0019036117800204e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010070884009561978}
  stable: true
  collocation_multipliers:
  - [-0.10243330188008523, 0.07639835759576893]
  - [-0.10243330188008523, -0.07639835759576893]
  - [0.012803581188459574, 0.0]
  - [1.0019036117800204e-07, 0.0]
  arclength: 11.111329005473795
  newton_iterations: 6
- parameter: 9.974195873511535
  frequency_hz: 9.97419587351
  initial_state: [0.8183174903848368, -1.1284010874509893, 51.67541155022288, -7.973530675028245]
  metrics:
    stroke_amplitude_deg: 67.95413852223894
    mean_lift_N: 0.03216364575374219
    mean_lift_gf: 3.279779104356961
    mean_drag_N: 0.019851735205822424
    lift_to_drag: 1.6201931680163022
    lift_coefficient: 1.328281835942602
    aero_power_W: 0.10876954057809528
    damping_power_W: 0.001871181931463749
    input_power_W: 0.11066972297478504
    rotation_amplitude_deg: 68.03257061574885
    alpha_midstroke_deg: 24.771407285716585
    flip_phase_deg: -18.393080287509655
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.003960675413911416, 0.12619841744781768]
    - [0.003960675413911416, -0.12619841744781768]
    - [0.0015750338977095204, 0.0]
    - [8.231738420985937e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00026204515965602535}
  stable: true
  collocation_multipliers:
  - [0.003960675413911416, 0.12619841744781768]
  - [0.003960675413911416, -0.12619841744781768]
  - [0.0015750338977095204, 0.0]
  - [8.231738420985937e-07, 0.0]
  arclength: 11.120706745365165
  newton_iterations: 4
- parameter: 9.975834478409805
  frequency_hz: 9.97583447841
  initial_state: [0.817757611716172, -1.1281522301159819, 51.71536454042785, -7.794515591727779]
  metrics:
    stroke_amplitude_deg: 67.96064671018486
    mean_lift_N: 0.03218371623284422
    mean_lift_gf: 3.281825723651218
    mean_drag_N: 0.019869747661652608
    lift_to_drag: 1.6197345220924377
    lift_coefficient: 1.3284196358133344
    aero_power_W: 0.10890667802734909
    damping_power_W: 0.0018729841219685287
    input_power_W: 0.11079181361676484
    rotation_amplitude_deg: 68.03793014053488
    alpha_midstroke_deg: 24.744209778823382
    flip_phase_deg: -18.392263563157364
    flip_duration: 0.1555
    floquet_multipliers:
    - [0.36987066384186895, 0.0]
    - [0.1198193750404146, 0.0]
    - [0.03973950654979036, 0.0]
    - [1.189800839589722e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010967838733331321}
  stable: true
  collocation_multipliers:
  - [0.36987066384186895, 0.0]
  - [0.1198193750404146, 0.0]
  - [0.03973950654979036, 0.0]
  - [1.189800839589722e-08, 0.0]
  arclength: 11.132897807223946
  newton_iterations: 5
- parameter: 9.976742185067293
  frequency_hz: 9.97674218507
  initial_state: [0.8172186275817267, -1.127876832449061, 51.74487732542947, -7.583861028822095]
  metrics:
    stroke_amplitude_deg: 67.96266915075415
    mean_lift_N: 0.032196432495371366
    mean_lift_gf: 3.2831224215579597
    mean_drag_N: 0.019886330036123365
    lift_to_drag: 1.6190233410029298
    lift_coefficient: 1.3286236261048678
    aero_power_W: 0.10902056280290112
    damping_power_W: 0.0018747898062004146
    input_power_W: 0.11088386541760151
    rotation_amplitude_deg: 68.04121146778084
    alpha_midstroke_deg: 24.72100639351247
    flip_phase_deg: -18.389102042588824
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.348050680248439, 0.0]
    - [0.12506470928357377, 0.0]
    - [0.035317368226300654, 0.0]
    - [1.2803059588759373e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010359660043205933}
  stable: true
  collocation_multipliers:
  - [0.348050680248439, 0.0]
  - [0.12506470928357377, 0.0]
  - [0.035317368226300654, 0.0]
  - [1.2803059588759373e-08, 0.0]
  arclength: 11.148746187640363
  newton_iterations: 4
- parameter: 9.983236038451142
  frequency_hz: 9.98323603845
  initial_state: [0.8165768683293919, -1.1282102199055448, 51.87069167771391, -7.879918890831161]
  metrics:
    stroke_amplitude_deg: 68.006723665864
    mean_lift_N: 0.03226760342489372
    mean_lift_gf: 3.2903798366306254
    mean_drag_N: 0.01991256342869823
    lift_to_drag: 1.6204645645165532
    lift_coefficient: 1.3281064869200134
    aero_power_W: 0.10933633112220598
    damping_power_W: 0.0018773907156676495
    input_power_W: 0.11122559647332385
    rotation_amplitude_deg: 68.04096346152191
    alpha_midstroke_deg: 24.745589592853598
    flip_phase_deg: -18.413892687287685
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.048381304239177074, 0.13404821672913234]
    - [0.048381304239177074, -0.13404821672913234]
    - [0.01007736370666841, 0.0]
    - [9.857385991226146e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010676171516931738}
  stable: true
  collocation_multipliers:
  - [0.048381304239177074, 0.13404821672913234]
  - [0.048381304239177074, -0.13404821672913234]
  - [0.01007736370666841, 0.0]
  - [9.857385991226146e-08, 0.0]
  arclength: 11.169349082181704
  newton_iterations: 6
- parameter: 9.985505678108623
  frequency_hz: 9.98550567811
  initial_state: [0.8158344002522435, -1.1279606109918927, 51.92796849238376, -7.692372211452649]
  metrics:
    stroke_amplitude_deg: 68.01703015306434
    mean_lift_N: 0.03229543322482607
    mean_lift_gf: 3.29321768645012
    mean_drag_N: 0.01993687582676685
    lift_to_drag: 1.6198843542711376
    lift_coefficient: 1.3282451212622377
    aero_power_W: 0.10952504497809343
    damping_power_W: 0.0018798893550256448
    input_power_W: 0.1113949658812445
    rotation_amplitude_deg: 68.04726018097149
    alpha_midstroke_deg: 24.737097197426987
    flip_phase_deg: -18.414889420132845
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.16011676747979597, 0.08844282167662146]
    - [0.16011676747979597, -0.08844282167662146]
    - [0.01925797865122379, 0.0]
    - [3.043687131388084e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.948745390517073e-05}
  stable: true
  collocation_multipliers:
  - [0.16011676747979597, 0.08844282167662146]
  - [0.16011676747979597, -0.08844282167662146]
  - [0.01925797865122379, 0.0]
  - [3.043687131388084e-08, 0.0]
  arclength: 11.189951976723044
  newton_iterations: 5
- parameter: 9.993631626929913
  frequency_hz: 9.99363162693
  initial_state: [0.8152199943686287, -1.128555501580481, 52.08327184173549, -8.201081564106786]
  metrics:
    stroke_amplitude_deg: 68.07599337745766
    mean_lift_N: 0.032384005668273375
    mean_lift_gf: 3.302249562110749
    mean_drag_N: 0.019965427063686755
    lift_to_drag: 1.6220041557324667
    lift_coefficient: 1.3274204051188683
    aero_power_W: 0.10989975171677252
    damping_power_W: 0.0018828858148551306
    input_power_W: 0.11181114388066624
    rotation_amplitude_deg: 68.04814877895402
    alpha_midstroke_deg: 24.742070627331184
    flip_phase_deg: -18.451927592201365
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.1376201605759827, 0.10587211833595753]
    - [0.1376201605759827, -0.10587211833595753]
    - [0.031161565952949468, 0.0]
    - [2.1041622368221765e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0002549508756391007}
  stable: true
  collocation_multipliers:
  - [0.1376201605759827, 0.10587211833595753]
  - [0.1376201605759827, -0.10587211833595753]
  - [0.031161565952949468, 0.0]
  - [2.1041622368221765e-08, 0.0]
  arclength: 11.216735739626788
  newton_iterations: 6
- parameter: 9.995305540561894
  frequency_hz: 9.99530554056
  initial_state: [0.8142602873051578, -1.128040053618166, 52.133407187706894, -7.801487599130768]
  metrics:
    stroke_amplitude_deg: 68.07815933922741
    mean_lift_N: 0.03240655495409451
    mean_lift_gf: 3.3045489493450373
    mean_drag_N: 0.019994371225831364
    lift_to_drag: 1.620783899031916
    lift_coefficient: 1.3278153268126542
    aero_power_W: 0.1100961950025797
    damping_power_W: 0.0018858464208635671
    input_power_W: 0.11197074561098247
    rotation_amplitude_deg: 68.05698479132448
    alpha_midstroke_deg: 24.767861876348945
    flip_phase_deg: -18.444618606877924
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.3550659109874246, 0.0]
    - [0.11935319694943786, 0.0]
    - [0.041279942271157916, 0.0]
    - [1.174909309000623e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010088181872108562}
  stable: true
  collocation_multipliers:
  - [0.3550659109874246, 0.0]
  - [0.11935319694943786, 0.0]
  - [0.041279942271157916, 0.0]
  - [1.174909309000623e-08, 0.0]
  arclength: 11.243519502530532
  newton_iterations: 5
- parameter: 10.000394403390718
  frequency_hz: 10.0003944034
  initial_state: [0.8137363703837986, -1.1283013781926199, 52.2335559422161, -8.035786463402522]
  metrics:
    stroke_amplitude_deg: 68.11368462118433
    mean_lift_N: 0.032462476963410085
    mean_lift_gf: 3.310251407301177
    mean_drag_N: 0.020015349796672736
    lift_to_drag: 1.6218790724709944
    lift_coefficient: 1.3273676241028343
    aero_power_W: 0.11034983872073101
    damping_power_W: 0.0018880659874402563
    input_power_W: 0.11224446708029494
    rotation_amplitude_deg: 68.05762986526744
    alpha_midstroke_deg: 24.790571056746533
    flip_phase_deg: -18.465952936543264
    flip_duration: 0.15525
    floquet_multipliers:
    - [-0.015684734791589557, 0.1219915924432151]
    - [-0.015684734791589557, -0.1219915924432151]
    - [-2.2620673889833872e-05, 2.885897448182735e-05]
    - [-2.2620673889833872e-05, -2.885897448182735e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.846499426095453e-05}
  stable: true
  collocation_multipliers:
  - [-0.015684734791589557, 0.1219915924432151]
  - [-0.015684734791589557, -0.1219915924432151]
  - [-2.2620673889833872e-05, 2.885897448182735e-05]
  - [-2.2620673889833872e-05, -2.885897448182735e-05]
  arclength: 11.260928948417964
  newton_iterations: 6
- parameter: 10.00354408131908
  frequency_hz: 10.0035440813
  initial_state: [0.8130489520751347, -1.1281653325024061, 52.30222178282086, -7.943698638287259]
  metrics:
    stroke_amplitude_deg: 68.13077216501813
    mean_lift_N: 0.032498974081613674
    mean_lift_gf: 3.313973077617094
    mean_drag_N: 0.020038448371846637
    lift_to_drag: 1.6218308662697491
    lift_coefficient: 1.3273572310281119
    aero_power_W: 0.11055722960220768
    damping_power_W: 0.001890432669888698
    input_power_W: 0.11244413768070352
    rotation_amplitude_deg: 68.06064673293722
    alpha_midstroke_deg: 24.763815609103517
    flip_phase_deg: -18.47178668050447
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.17756466736603357, 0.050294232491741316]
    - [0.17756466736603357, -0.050294232491741316]
    - [0.04885997252526395, 0.0]
    - [1.2262872002899783e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.13452658854032e-05}
  stable: true
  collocation_multipliers:
  - [0.17756466736603357, 0.050294232491741316]
  - [0.17756466736603357, -0.050294232491741316]
  - [0.04885997252526395, 0.0]
  - [1.2262872002899783e-08, 0.0]
  arclength: 11.278338394305397
  newton_iterations: 5
- parameter: 10.0078499867066
  frequency_hz: 10.0078499867
  initial_state: [0.8123582917681628, -1.1282140012208737, 52.3931773094693, -8.004005649442488]
  metrics:
    stroke_amplitude_deg: 68.1583198946816
    mean_lift_N: 0.03254796120950484
    mean_lift_gf: 3.3189683744708782
    mean_drag_N: 0.020063166062057936
    lift_to_drag: 1.6222744261214723
    lift_coefficient: 1.3271409019622766
    aero_power_W: 0.11080801174026317
    damping_power_W: 0.0018930272569524479
    input_power_W: 0.11269930850653331
    rotation_amplitude_deg: 68.0623904428755
    alpha_midstroke_deg: 24.726380273102222
    flip_phase_deg: -18.486128484029205
    flip_duration: 0.15525
    floquet_multipliers:
    - [-0.0949111562074635, 0.09604697088981021]
    - [-0.0949111562074635, -0.09604697088981021]
    - [0.011280038894549182, 0.0]
    - [9.800676532035745e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.5354936114823908e-05}
  stable: true
  collocation_multipliers:
  - [-0.0949111562074635, 0.09604697088981021]
  - [-0.0949111562074635, -0.09604697088981021]
  - [0.011280038894549182, 0.0]
  - [9.800676532035745e-08, 0.0]
  arclength: 11.30097067395906
  newton_iterations: 6
- parameter: 10.01455172067175
  frequency_hz: 10.0145517207
  initial_state: [0.810933125531652, -1.127995409701695, 52.53972741501431, -7.852946352034598]
  metrics:
    stroke_amplitude_deg: 68.19580397835769
    mean_lift_N: 0.03262534141258608
    mean_lift_gf: 3.326858959235425
    mean_drag_N: 0.02011155771353275
    lift_to_drag: 1.6222185211756621
    lift_coefficient: 1.3270561563949408
    aero_power_W: 0.11124829351669979
    damping_power_W: 0.0018981366982898187
    input_power_W: 0.11312302918788786
    rotation_amplitude_deg: 68.07411932705716
    alpha_midstroke_deg: 24.7648071840761
    flip_phase_deg: -18.500755928358597
    flip_duration: 0.155
    floquet_multipliers:
    - [0.10250257351304315, 0.12288211338700451]
    - [0.10250257351304315, -0.12288211338700451]
    - [0.019678877904699865, 0.0]
    - [3.9933173269416256e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00020686351196347216}
  stable: true
  collocation_multipliers:
  - [0.10250257351304315, 0.12288211338700451]
  - [0.10250257351304315, -0.12288211338700451]
  - [0.019678877904699865, 0.0]
  - [3.9933173269416256e-08, 0.0]
  arclength: 11.323602953612724
  newton_iterations: 8
- parameter: 10.018726740837888
  frequency_hz: 10.0187267408
  initial_state: [0.8107294729281165, -1.1283675065031018, 52.617172511626, -8.183425458791975]
  metrics:
    stroke_amplitude_deg: 68.22855103072189
    mean_lift_N: 0.03267030543101228
    mean_lift_gf: 3.331444013094408
    mean_drag_N: 0.0201221900599488
    lift_to_drag: 1.6235959074871895
    lift_coefficient: 1.3265035188354415
    aero_power_W: 0.11142556736421622
    damping_power_W: 0.0018993922977022992
    input_power_W: 0.11333058544547485
    rotation_amplitude_deg: 68.07226372205406
    alpha_midstroke_deg: 24.752017497148493
    flip_phase_deg: -18.52375562069001
    flip_duration: 0.155
    floquet_multipliers:
    - [-0.015345427218890772, 0.12563215893979582]
    - [-0.015345427218890772, -0.12563215893979582]
    - [-3.132248808620397e-05, 1.618788261209073e-05]
    - [-3.132248808620397e-05, -1.618788261209073e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.964047025981885e-05}
  stable: true
  collocation_multipliers:
  - [-0.015345427218890772, 0.12563215893979582]
  - [-0.015345427218890772, -0.12563215893979582]
  - [-3.132248808620397e-05, 1.618788261209073e-05]
  - [-3.132248808620397e-05, -1.618788261209073e-05]
  arclength: 11.337182321404923
  newton_iterations: 6
- parameter: 10.021322004355293
  frequency_hz: 10.0213220044
  initial_state: [0.8103295029229763, -1.1284057019141849, 52.67130240701271, -8.226535046701027]
  metrics:
    stroke_amplitude_deg: 68.24544998659974
    mean_lift_N: 0.03269978507305306
    mean_lift_gf: 3.3344500999885853
    mean_drag_N: 0.020136348961791936
    lift_to_drag: 1.6239182751103407
    lift_coefficient: 1.3263557723181156
    aero_power_W: 0.11157510866132409
    damping_power_W: 0.0019009792068802938
    input_power_W: 0.11348320036651555
    rotation_amplitude_deg: 68.07200279283896
    alpha_midstroke_deg: 24.78141528766249
    flip_phase_deg: -18.53309322691531
    flip_duration: 0.155
    floquet_multipliers:
    - [0.1764138443483872, 0.05185973386724533]
    - [0.1764138443483872, -0.05185973386724533]
    - [0.04565640238645611, 0.0]
    - [1.286240047718284e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.267446008040336e-05}
  stable: true
  collocation_multipliers:
  - [0.1764138443483872, 0.05185973386724533]
  - [0.1764138443483872, -0.05185973386724533]
  - [0.04565640238645611, 0.0]
  - [1.286240047718284e-08, 0.0]
  arclength: 11.350761689197121
  newton_iterations: 4
- parameter: 10.022804466006694
  frequency_hz: 10.022804466
  initial_state: [0.8097116886821235, -1.1281440743137392, 52.70980228197356, -8.011229570402175]
  metrics:
    stroke_amplitude_deg: 68.24961833000636
    mean_lift_N: 0.032718130905613346
    mean_lift_gf: 3.3363208542788154
    mean_drag_N: 0.020155133046327996
    lift_to_drag: 1.6233150548006017
    lift_coefficient: 1.3265453058187646
    aero_power_W: 0.1117127125590055
    damping_power_W: 0.0019028443590068875
    input_power_W: 0.11360168088405374
    rotation_amplitude_deg: 68.07745685626016
    alpha_midstroke_deg: 24.761521697058477
    flip_phase_deg: -18.530642871210656
    flip_duration: 0.155
    floquet_multipliers:
    - [0.1587521226777998, 0.07826162724008343]
    - [0.1587521226777998, -0.07826162724008343]
    - [0.04858184709046351, 0.0]
    - [1.320840260225318e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012214637891499872}
  stable: true
  collocation_multipliers:
  - [0.1587521226777998, 0.07826162724008343]
  - [0.1587521226777998, -0.07826162724008343]
  - [0.04858184709046351, 0.0]
  - [1.320840260225318e-08, 0.0]
  arclength: 11.368414867326978
  newton_iterations: 4
- parameter: 10.030373348451052
  frequency_hz: 10.0303733485
  initial_state: [0.8092079170014402, -1.1287373121241293, 52.85427926998483, -8.538094840597577]
  metrics:
    stroke_amplitude_deg: 68.30863058144702
    mean_lift_N: 0.03280110784409456
    mean_lift_gf: 3.344782147226072
    mean_drag_N: 0.02017843629549214
    lift_to_drag: 1.6255525137704712
    lift_coefficient: 1.3256098680018114
    aero_power_W: 0.11205990361606091
    damping_power_W: 0.0019058234597223893
    input_power_W: 0.1139941527919955
    rotation_amplitude_deg: 68.07910066148251
    alpha_midstroke_deg: 24.757047725610132
    flip_phase_deg: -18.571905581228116
    flip_duration: 0.1545
    floquet_multipliers:
    - [0.12050650665144327, 0.11156517695429442]
    - [0.12050650665144327, -0.11156517695429442]
    - [0.03565146865353914, 0.0]
    - [2.0716585484378917e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0002493611778848363}
  stable: true
  collocation_multipliers:
  - [0.12050650665144327, 0.11156517695429442]
  - [0.12050650665144327, -0.11156517695429442]
  - [0.03565146865353914, 0.0]
  - [2.0716585484378917e-08, 0.0]
  arclength: 11.391363998895793
  newton_iterations: 6
- parameter: 10.031890198385325
  frequency_hz: 10.0318901984
  initial_state: [0.808340964849275, -1.1282906699816733, 52.89785229538999, -8.17312238352979]
  metrics:
    stroke_amplitude_deg: 68.30913317170105
    mean_lift_N: 0.032820694474786624
    mean_lift_gf: 3.346779427713503
    mean_drag_N: 0.02020421239616621
    lift_to_drag: 1.6244481017737873
    lift_coefficient: 1.325980840523362
    aero_power_W: 0.11223186315119568
    damping_power_W: 0.001908305508368042
    input_power_W: 0.11413292899249405
    rotation_amplitude_deg: 68.08545417419116
    alpha_midstroke_deg: 24.76984117474267
    flip_phase_deg: -18.564150869705173
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.4081290013575498, 0.0]
    - [0.10433652419561576, 0.0]
    - [0.07850720805634209, 0.0]
    - [5.943238968099937e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.343188713001907e-05}
  stable: true
  collocation_multipliers:
  - [0.4081290013575498, 0.0]
  - [0.10433652419561576, 0.0]
  - [0.07850720805634209, 0.0]
  - [5.943238968099937e-09, 0.0]
  arclength: 11.414313130464608
  newton_iterations: 4
- parameter: 10.033546639474045
  frequency_hz: 10.0335466395
  initial_state: [0.8078096408888059, -1.1281054961340586, 52.93725258972737, -8.022134286874813]
  metrics:
    stroke_amplitude_deg: 68.3157766511394
    mean_lift_N: 0.03284044861343045
    mean_lift_gf: 3.348793789258355
    mean_drag_N: 0.02022070394906708
    lift_to_drag: 1.6241001646703601
    lift_coefficient: 1.3260829303409376
    aero_power_W: 0.11236378342608844
    damping_power_W: 0.0019099729264713194
    input_power_W: 0.11425169221389112
    rotation_amplitude_deg: 68.0889782222441
    alpha_midstroke_deg: 24.734029461201132
    flip_phase_deg: -18.56404693367335
    flip_duration: 0.15475
    floquet_multipliers:
    - [-0.004281704221767737, 0.13210187146114205]
    - [-0.004281704221767737, -0.13210187146114205]
    - [0.0003066572022140945, 0.0]
    - [3.6744113896385888e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00019311870346160918}
  stable: true
  collocation_multipliers:
  - [-0.004281704221767737, 0.13210187146114205]
  - [-0.004281704221767737, -0.13210187146114205]
  - [0.0003066572022140945, 0.0]
  - [3.6744113896385888e-06, 0.0]
  arclength: 11.429230065984337
  newton_iterations: 6
- parameter: 10.036870663320014
  frequency_hz: 10.0368706633
  initial_state: [0.8077155756717666, -1.1284686279656384, 52.99895216162605, -8.344892258506631]
  metrics:
    stroke_amplitude_deg: 68.34408668569569
    mean_lift_N: 0.032876345149877716
    mean_lift_gf: 3.3524542172788583
    mean_drag_N: 0.020226889593186997
    lift_to_drag: 1.6253781877047186
    lift_coefficient: 1.3255544083375324
    aero_power_W: 0.11249906924891442
    damping_power_W: 0.0019109428473812525
    input_power_W: 0.11441586502165806
    rotation_amplitude_deg: 68.0865391131308
    alpha_midstroke_deg: 24.716043748759837
    flip_phase_deg: -18.58589978955127
    flip_duration: 0.15475
    floquet_multipliers:
    - [-0.024213932922987465, 0.1255215669412505]
    - [-0.024213932922987465, -0.1255215669412505]
    - [3.391108580652939e-05, 2.3093585138909313e-06]
    - [3.391108580652939e-05, -2.3093585138909313e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.1154840819247024e-05}
  stable: true
  collocation_multipliers:
  - [-0.024213932922987465, 0.1255215669412505]
  - [-0.024213932922987465, -0.1255215669412505]
  - [3.391108580652939e-05, 2.3093585138909313e-06]
  - [3.391108580652939e-05, -2.3093585138909313e-06]
  arclength: 11.444147001504065
  newton_iterations: 4
- parameter: 10.040544814369674
  frequency_hz: 10.0405448144
  initial_state: [0.806884448475137, -1.1282859260255824, 53.07813935706023, -8.20886914456272]
  metrics:
    stroke_amplitude_deg: 68.36325398871398
    mean_lift_N: 0.03291864507252525
    mean_lift_gf: 3.3567676089719987
    mean_drag_N: 0.020254009551892514
    lift_to_drag: 1.6252902907044087
    lift_coefficient: 1.3255451107284824
    aero_power_W: 0.11274264477511742
    damping_power_W: 0.0019137207446704848
    input_power_W: 0.11464956179777784
    rotation_amplitude_deg: 68.08930552040336
    alpha_midstroke_deg: 24.790359936088493
    flip_phase_deg: -18.59233399789265
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.17941520859966678, 0.022775566951704622]
    - [0.17941520859966678, -0.022775566951704622]
    - [0.08306856728578654, 0.0]
    - [7.2615730178011306e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.93436372836928e-05}
  stable: true
  collocation_multipliers:
  - [0.17941520859966678, 0.022775566951704622]
  - [0.17941520859966678, -0.022775566951704622]
  - [0.08306856728578654, 0.0]
  - [7.2615730178011306e-09, 0.0]
  arclength: 11.463539017679715
  newton_iterations: 5
- parameter: 10.048248023112913
  frequency_hz: 10.0482480231
  initial_state: [0.8062168628346652, -1.1287766921535238, 53.22860747328749, -8.655615680199526]
  metrics:
    stroke_amplitude_deg: 68.42242781532948
    mean_lift_N: 0.033004019284459896
    mean_lift_gf: 3.365473355779996
    mean_drag_N: 0.020281050425108832
    lift_to_drag: 1.627332834969902
    lift_coefficient: 1.3246518506826805
    aero_power_W: 0.11311936646188403
    damping_power_W: 0.0019172713445609834
    input_power_W: 0.1150658223684716
    rotation_amplitude_deg: 68.09425075931944
    alpha_midstroke_deg: 24.717204545651967
    flip_phase_deg: -18.633531025688455
    flip_duration: 0.15425
    floquet_multipliers:
    - [0.058818271010296935, 0.13149839442266045]
    - [0.058818271010296935, -0.13149839442266045]
    - [0.010694444723907768, 0.0]
    - [8.671964321546439e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00025363362835167897}
  stable: true
  collocation_multipliers:
  - [0.058818271010296935, 0.13149839442266045]
  - [0.058818271010296935, -0.13149839442266045]
  - [0.010694444723907768, 0.0]
  - [8.671964321546439e-08, 0.0]
  arclength: 11.488748638708056
  newton_iterations: 7
- parameter: 10.049682118203588
  frequency_hz: 10.0496821182
  initial_state: [0.8055774801072848, -1.128482631481793, 53.26572870572955, -8.416825255263452]
  metrics:
    stroke_amplitude_deg: 68.42512632778289
    mean_lift_N: 0.03302169322605299
    mean_lift_gf: 3.3672755962589656
    mean_drag_N: 0.02030050120184012
    lift_to_drag: 1.626644233939395
    lift_coefficient: 1.3248784749791527
    aero_power_W: 0.1132560095592405
    damping_power_W: 0.0019191027194554538
    input_power_W: 0.11518126641481385
    rotation_amplitude_deg: 68.09579471155737
    alpha_midstroke_deg: 24.78761753681514
    flip_phase_deg: -18.629348030685602
    flip_duration: 0.1545
    floquet_multipliers:
    - [0.386855796465061, 0.0]
    - [0.14033828897922268, 0.0]
    - [0.10122702770708966, 0.0]
    - [3.35706730027778e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.343000914516076e-05}
  stable: true
  collocation_multipliers:
  - [0.386855796465061, 0.0]
  - [0.14033828897922268, 0.0]
  - [0.10122702770708966, 0.0]
  - [3.35706730027778e-09, 0.0]
  arclength: 11.503874411325063
  newton_iterations: 4
- parameter: 10.050950502890954
  frequency_hz: 10.0509505029
  initial_state: [0.8048523108085817, -1.128127861975526, 53.30167950174632, -8.110010676844377]
  metrics:
    stroke_amplitude_deg: 68.42508872320062
    mean_lift_N: 0.03303779089456718
    mean_lift_gf: 3.3689171016164727
    mean_drag_N: 0.02032154868075183
    lift_to_drag: 1.6257516301333825
    lift_coefficient: 1.3251912641892951
    aero_power_W: 0.11339809862580345
    damping_power_W: 0.0019211323325105832
    input_power_W: 0.11529554726365063
    rotation_amplitude_deg: 68.1040668870714
    alpha_midstroke_deg: 24.782790888869375
    flip_phase_deg: -18.622597306938182
    flip_duration: 0.1545
    floquet_multipliers:
    - [0.123143226522849, 0.10907891886623325]
    - [0.123143226522849, -0.10907891886623325]
    - [0.028196375051199242, 0.0]
    - [2.5177713195986622e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00020541725353235811}
  stable: true
  collocation_multipliers:
  - [0.123143226522849, 0.10907891886623325]
  - [0.123143226522849, -0.10907891886623325]
  - [0.028196375051199242, 0.0]
  - [2.5177713195986622e-08, 0.0]
  arclength: 11.52353791572717
  newton_iterations: 5
- parameter: 10.057373244416633
  frequency_hz: 10.0573732444
  initial_state: [0.8043560324746494, -1.1285954280234118, 53.42757889047174, -8.544122495843512]
  metrics:
    stroke_amplitude_deg: 68.47651794191908
    mean_lift_N: 0.03310887633911108
    mean_lift_gf: 3.3761657996472887
    mean_drag_N: 0.020341954936987705
    lift_to_drag: 1.6276152632168763
    lift_coefficient: 1.3243553827577903
    aero_power_W: 0.11370663017446092
    damping_power_W: 0.001924004729027489
    input_power_W: 0.11564203044031685
    rotation_amplitude_deg: 68.10381139213428
    alpha_midstroke_deg: 24.788370847014512
    flip_phase_deg: -18.659988466405775
    flip_duration: 0.15400000000000003
    floquet_multipliers:
    - [0.13928162393316318, 0.09477409224269533]
    - [0.13928162393316318, -0.09477409224269533]
    - [0.04321635814050517, 0.0]
    - [1.5542341047097696e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.854147998825294e-05}
  stable: true
  collocation_multipliers:
  - [0.13928162393316318, 0.09477409224269533]
  - [0.13928162393316318, -0.09477409224269533]
  - [0.04321635814050517, 0.0]
  - [1.5542341047097696e-08, 0.0]
  arclength: 11.54910047144991
  newton_iterations: 5
- parameter: 10.061243211498438
  frequency_hz: 10.0612432115
  initial_state: [0.8031837943969083, -1.128179678343678, 53.51426063053034, -8.19463649063624]
  metrics:
    stroke_amplitude_deg: 68.49108432952465
    mean_lift_N: 0.03315408687867387
    mean_lift_gf: 3.380775991666254
    mean_drag_N: 0.020377686331471967
    lift_to_drag: 1.626979939693625
    lift_coefficient: 1.3245802151611272
    aero_power_W: 0.11399532437244593
    damping_power_W: 0.0019274066803992075
    input_power_W: 0.11590692088384498
    rotation_amplitude_deg: 68.10851180494026
    alpha_midstroke_deg: 24.72342187726014
    flip_phase_deg: -18.659542521277512
    flip_duration: 0.15425
    floquet_multipliers:
    - [-0.04941995603462987, 0.1214605567205]
    - [-0.04941995603462987, -0.1214605567205]
    - [0.003617510267209231, 0.0]
    - [3.0834131311049266e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013640401176735463}
  stable: true
  collocation_multipliers:
  - [-0.04941995603462987, 0.1214605567205]
  - [-0.04941995603462987, -0.1214605567205]
  - [0.003617510267209231, 0.0]
  - [3.0834131311049266e-07, 0.0]
  arclength: 11.582331793889471
  newton_iterations: 4
- parameter: 10.070154178474786
  frequency_hz: 10.0701541785
  initial_state: [0.8015917792898515, -1.1281491549632878, 53.70204684865237, -8.196966141323855]
  metrics:
    stroke_amplitude_deg: 68.54675820543149
    mean_lift_N: 0.033255473421932844
    mean_lift_gf: 3.3911145418601505
    mean_drag_N: 0.020430640343506962
    lift_to_drag: 1.6277254585660466
    lift_coefficient: 1.3241269515701601
    aero_power_W: 0.11453720839353664
    damping_power_W: 0.0019334543776689573
    input_power_W: 0.11644990272417209
    rotation_amplitude_deg: 68.11902076271639
    alpha_midstroke_deg: 24.758114771155594
    flip_phase_deg: -18.68996266882459
    flip_duration: 0.15400000000000003
    floquet_multipliers:
    - [-0.042176186848727155, 0.1209779194936211]
    - [-0.042176186848727155, -0.1209779194936211]
    - [0.0030486165267818235, 0.0]
    - [3.802537054606624e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00017827449012709266}
  stable: true
  collocation_multipliers:
  - [-0.042176186848727155, 0.1209779194936211]
  - [-0.042176186848727155, -0.1209779194936211]
  - [0.0030486165267818235, 0.0]
  - [3.802537054606624e-07, 0.0]
  arclength: 11.625532513060902
  newton_iterations: 5
- parameter: 10.081584213909098
  frequency_hz: 10.0815842139
  initial_state: [0.8000583692287611, -1.1284345937869025, 53.932680934029264, -8.501993807180437]
  metrics:
    stroke_amplitude_deg: 68.62666809531994
    mean_lift_N: 0.033383906615010714
    mean_lift_gf: 3.404211082786753
    mean_drag_N: 0.02048322585017385
    lift_to_drag: 1.629816849123273
    lift_coefficient: 1.323141635715085
    aero_power_W: 0.11516233213303093
    damping_power_W: 0.0019398649768415386
    input_power_W: 0.11711024410744222
    rotation_amplitude_deg: 68.12091115573774
    alpha_midstroke_deg: 24.760686739615476
    flip_phase_deg: -18.74081544087743
    flip_duration: 0.15375000000000003
    floquet_multipliers:
    - [-0.09515657428707343, 0.1550586245858827]
    - [-0.09515657428707343, -0.1550586245858827]
    - [0.012134417519730614, 0.0]
    - [4.615111102038408e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.871301166768149e-05}
  stable: true
  collocation_multipliers:
  - [-0.09515657428707343, 0.1550586245858827]
  - [-0.09515657428707343, -0.1550586245858827]
  - [0.012134417519730614, 0.0]
  - [4.615111102038408e-08, 0.0]
  arclength: 11.681693447983761
  newton_iterations: 5
- parameter: 10.091433234239965
  frequency_hz: 10.0914332342
  initial_state: [0.7983620848756721, -1.1284552570212114, 54.1391633752244, -8.551966710865022]
  metrics:
    stroke_amplitude_deg: 68.69041777377882
    mean_lift_N: 0.033495601927347754
    mean_lift_gf: 3.4156008348771247
    mean_drag_N: 0.02053885576841915
    lift_to_drag: 1.6308407004274839
    lift_coefficient: 1.3225202782814405
    aero_power_W: 0.11575472345798013
    damping_power_W: 0.0019464877726961048
    input_power_W: 0.1177095679748115
    rotation_amplitude_deg: 68.12938821676126
    alpha_midstroke_deg: 24.707676295713636
    flip_phase_deg: -18.778243948737924
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [-0.010862997782112128, 0.13639624906143907]
    - [-0.010862997782112128, -0.13639624906143907]
    - [6.393334486574645e-05, 0.0]
    - [1.5572886475786954e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.099460374410742e-05}
  stable: true
  collocation_multipliers:
  - [-0.010862997782112128, 0.13639624906143907]
  - [-0.010862997782112128, -0.13639624906143907]
  - [6.393334486574645e-05, 0.0]
  - [1.5572886475786954e-05, 0.0]
  arclength: 11.718198055683619
  newton_iterations: 9
- parameter: 10.09507939540314
  frequency_hz: 10.0950793954
  initial_state: [0.7973292660412904, -1.1281861784910565, 54.221030070996974, -8.306840318929826]
  metrics:
    stroke_amplitude_deg: 68.70620675317045
    mean_lift_N: 0.03353771720871457
    mean_lift_gf: 3.4198953983995115
    mean_drag_N: 0.020569841703221053
    lift_to_drag: 1.630431468194666
    lift_coefficient: 1.3226186668456872
    aero_power_W: 0.11602004818789691
    damping_power_W: 0.001949676854678675
    input_power_W: 0.1179561939155436
    rotation_amplitude_deg: 68.1352984136925
    alpha_midstroke_deg: 24.718767969313248
    flip_phase_deg: -18.78213049185136
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.1705783071805258, 0.04007897171681263]
    - [0.1705783071805258, -0.04007897171681263]
    - [0.09272841714901567, 0.0]
    - [6.549520089805284e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011471315394993332}
  stable: true
  collocation_multipliers:
  - [0.1705783071805258, 0.04007897171681263]
  - [0.1705783071805258, -0.04007897171681263]
  - [0.09272841714901567, 0.0]
  - [6.549520089805284e-09, 0.0]
  arclength: 11.740100820303534
  newton_iterations: 5
- parameter: 10.098126211685148
  frequency_hz: 10.0981262117
  initial_state: [0.796910530511611, -1.1282673513414414, 54.28334970156357, -8.393545970332292]
  metrics:
    stroke_amplitude_deg: 68.72805369055529
    mean_lift_N: 0.03357216402068385
    mean_lift_gf: 3.4234079956645593
    mean_drag_N: 0.020583962883916316
    lift_to_drag: 1.630986424237877
    lift_coefficient: 1.3223372372951172
    aero_power_W: 0.11618962823553965
    damping_power_W: 0.0019514757551675809
    input_power_W: 0.11813525653948956
    rotation_amplitude_deg: 68.13792517471828
    alpha_midstroke_deg: 24.74438064130724
    flip_phase_deg: -18.796611059571596
    flip_duration: 0.15325
    floquet_multipliers:
    - [-0.09143167398057898, 0.14618001184326332]
    - [-0.09143167398057898, -0.14618001184326332]
    - [0.012088057668157149, 0.0]
    - [4.9336148530629706e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.9497934731402507e-05}
  stable: true
  collocation_multipliers:
  - [-0.09143167398057898, 0.14618001184326332]
  - [-0.09143167398057898, -0.14618001184326332]
  - [0.012088057668157149, 0.0]
  - [4.9336148530629706e-08, 0.0]
  arclength: 11.754337617306478
  newton_iterations: 6
- parameter: 10.101034552527977
  frequency_hz: 10.1010345525
  initial_state: [0.79695789581827, -1.1286359231567356, 54.33538939000059, -8.750475189985968]
  metrics:
    stroke_amplitude_deg: 68.75704938866626
    mean_lift_N: 0.0336040535381386
    mean_lift_gf: 3.4266598214618242
    mean_drag_N: 0.020585567349712126
    lift_to_drag: 1.6324084232057139
    lift_coefficient: 1.3217157437062188
    aero_power_W: 0.1162988472517705
    damping_power_W: 0.0019523675586097717
    input_power_W: 0.11827701541192613
    rotation_amplitude_deg: 68.13493045538611
    alpha_midstroke_deg: 24.711706970531978
    flip_phase_deg: -18.821040328019894
    flip_duration: 0.153
    floquet_multipliers:
    - [-0.06375901946615406, 0.12397930609025365]
    - [-0.06375901946615406, -0.12397930609025365]
    - [0.006960854418476044, 0.0]
    - [1.3772103655340325e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00021813706962421373}
  stable: true
  collocation_multipliers:
  - [-0.06375901946615406, 0.12397930609025365]
  - [-0.06375901946615406, -0.12397930609025365]
  - [0.006960854418476044, 0.0]
  - [1.3772103655340325e-07, 0.0]
  arclength: 11.768574414309422
  newton_iterations: 3
- parameter: 10.10530831995403
  frequency_hz: 10.10530832
  initial_state: [0.7953162535749605, -1.127998419398787, 54.43605886858024, -8.155076833851775]
  metrics:
    stroke_amplitude_deg: 68.76643062911126
    mean_lift_N: 0.03365410709024717
    mean_lift_gf: 3.431763863322049
    mean_drag_N: 0.020633755507254405
    lift_to_drag: 1.631021898966239
    lift_coefficient: 1.3222042263776326
    aero_power_W: 0.11665986467271035
    damping_power_W: 0.001956896851996119
    input_power_W: 0.11859033542040946
    rotation_amplitude_deg: 68.14739338135179
    alpha_midstroke_deg: 24.78875037803455
    flip_phase_deg: -18.813130176489473
    flip_duration: 0.15325
    floquet_multipliers:
    - [0.0786830709952519, 0.12759850050134608]
    - [0.0786830709952519, -0.12759850050134608]
    - [0.012500860024724749, 0.0]
    - [6.513632830358461e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0002228352268616372}
  stable: true
  collocation_multipliers:
  - [0.0786830709952519, 0.12759850050134608]
  - [0.0786830709952519, -0.12759850050134608]
  - [0.012500860024724749, 0.0]
  - [6.513632830358461e-08, 0.0]
  arclength: 11.787082250413249
  newton_iterations: 5
- parameter: 10.110805891186594
  frequency_hz: 10.1108058912
  initial_state: [0.7950223069996291, -1.128475777789598, 54.54370363413688, -8.638284386240642]
  metrics:
    stroke_amplitude_deg: 68.81609000627915
    mean_lift_N: 0.033715676099372066
    mean_lift_gf: 3.438042155004213
    mean_drag_N: 0.020646133189937254
    lift_to_drag: 1.6330261840897546
    lift_coefficient: 1.3212740700104084
    aero_power_W: 0.11691609579978604
    damping_power_W: 0.0019594225251247576
    input_power_W: 0.1188897063899181
    rotation_amplitude_deg: 68.14681612791792
    alpha_midstroke_deg: 24.77554958122402
    flip_phase_deg: -18.85274225888578
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.07245032478466815, 0.12374044428056827]
    - [0.07245032478466815, -0.12374044428056827]
    - [0.019389661123803636, 0.0]
    - [4.339395791949428e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011933804395786186}
  stable: true
  collocation_multipliers:
  - [0.07245032478466815, 0.12374044428056827]
  - [0.07245032478466815, -0.12374044428056827]
  - [0.019389661123803636, 0.0]
  - [4.339395791949428e-08, 0.0]
  arclength: 11.811142437348225
  newton_iterations: 5
- parameter: 10.114226307079145
  frequency_hz: 10.1142263071
  initial_state: [0.7937654362678127, -1.1280097215872606, 54.62143679584093, -8.181178613445786]
  metrics:
    stroke_amplitude_deg: 68.82382470856521
    mean_lift_N: 0.0337548533825115
    mean_lift_gf: 3.442037126083984
    mean_drag_N: 0.020682714760301653
    lift_to_drag: 1.6320320506136108
    lift_coefficient: 1.3216177291506965
    aero_power_W: 0.11719222734224978
    damping_power_W: 0.0019627497479317306
    input_power_W: 0.11913314843801685
    rotation_amplitude_deg: 68.15121601155008
    alpha_midstroke_deg: 24.724463220295068
    flip_phase_deg: -18.847685411222734
    flip_duration: 0.153
    floquet_multipliers:
    - [0.05953198428462486, 0.13266816955120547]
    - [0.05953198428462486, -0.13266816955120547]
    - [0.005124142128530626, 0.0]
    - [1.673123242622573e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018322903785267347}
  stable: true
  collocation_multipliers:
  - [0.05953198428462486, 0.13266816955120547]
  - [0.05953198428462486, -0.13266816955120547]
  - [0.005124142128530626, 0.0]
  - [1.673123242622573e-07, 0.0]
  arclength: 11.842420680363695
  newton_iterations: 5
- parameter: 10.121599412931754
  frequency_hz: 10.1215994129
  initial_state: [0.7928307380307854, -1.1282439203608594, 54.7703512476943, -8.436360275125235]
  metrics:
    stroke_amplitude_deg: 68.87860726827252
    mean_lift_N: 0.03383811821258183
    mean_lift_gf: 3.4505277758033404
    mean_drag_N: 0.02071432672043857
    lift_to_drag: 1.6335610936943548
    lift_coefficient: 1.320844737547118
    aero_power_W: 0.11759557800470122
    damping_power_W: 0.0019670983354148006
    input_power_W: 0.1195631675244283
    rotation_amplitude_deg: 68.15852102993041
    alpha_midstroke_deg: 24.774926332815873
    flip_phase_deg: -18.885558909952294
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.32408086764811184, 0.0]
    - [0.3160926245076014, 0.0]
    - [0.09970163540110201, 0.0]
    - [1.7580779817697135e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.108157407134579e-06}
  stable: true
  collocation_multipliers:
  - [0.32408086764811184, 0.0]
  - [0.3160926245076014, 0.0]
  - [0.09970163540110201, 0.0]
  - [1.7580779817697135e-09, 0.0]
  arclength: 11.883082396283806
  newton_iterations: 4
- parameter: 10.122543960000755
  frequency_hz: 10.12254396
  initial_state: [0.7922943326687674, -1.1279571850830732, 54.79192800038858, -8.146516645364985]
  metrics:
    stroke_amplitude_deg: 68.87562714857378
    mean_lift_N: 0.03384897246484213
    mean_lift_gf: 3.4516346015042982
    mean_drag_N: 0.020729197164595557
    lift_to_drag: 1.6329128521510952
    lift_coefficient: 1.3211361767676169
    aero_power_W: 0.11768933348574429
    damping_power_W: 0.001968225260654126
    input_power_W: 0.11963704297165087
    rotation_amplitude_deg: 68.16092622740715
    alpha_midstroke_deg: 24.740844830809536
    flip_phase_deg: -18.877268443550875
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.2676060395719719, 0.0]
    - [0.12375451519511818, 0.0]
    - [0.07929521380072162, 0.0]
    - [6.926634233605542e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00017148346563867123}
  stable: true
  collocation_multipliers:
  - [0.2676060395719719, 0.0]
  - [0.12375451519511818, 0.0]
  - [0.07929521380072162, 0.0]
  - [6.926634233605542e-09, 0.0]
  arclength: 11.89629745395784
  newton_iterations: 4
- parameter: 10.127713779123473
  frequency_hz: 10.1277137791
  initial_state: [0.7919369475217691, -1.1283640513612208, 54.89594498725498, -8.572777244687206]
  metrics:
    stroke_amplitude_deg: 68.92224432844482
    mean_lift_N: 0.03390751090888044
    mean_lift_gf: 3.457603861551135
    mean_drag_N: 0.020742857338951808
    lift_to_drag: 1.6346596013658876
    lift_coefficient: 1.3202823602737699
    aero_power_W: 0.11794440776040632
    damping_power_W: 0.0019709374325997146
    input_power_W: 0.11992879070218511
    rotation_amplitude_deg: 68.1607834602414
    alpha_midstroke_deg: 24.738554340269996
    flip_phase_deg: -18.914475575535025
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.012711106910440063, 0.13697961832063227]
    - [0.012711106910440063, -0.13697961832063227]
    - [-2.0323319341593098e-05, 2.3130614957864454e-05]
    - [-2.0323319341593098e-05, -2.3130614957864454e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011211243855915194}
  stable: true
  collocation_multipliers:
  - [0.012711106910440063, 0.13697961832063227]
  - [0.012711106910440063, -0.13697961832063227]
  - [-2.0323319341593098e-05, 2.3130614957864454e-05]
  - [-2.0323319341593098e-05, -2.3130614957864454e-05]
  arclength: 11.913477028934087
  newton_iterations: 6
- parameter: 10.130268086059111
  frequency_hz: 10.1302680861
  initial_state: [0.7910787483559696, -1.128047039273766, 54.95101647665579, -8.258699025889333]
  metrics:
    stroke_amplitude_deg: 68.92848206648229
    mean_lift_N: 0.03393626056769275
    mean_lift_gf: 3.460535510871985
    mean_drag_N: 0.020767711073993257
    lift_to_drag: 1.6340876684378591
    lift_coefficient: 1.3204964877773369
    aero_power_W: 0.11813736224947466
    damping_power_W: 0.0019731189569264975
    input_power_W: 0.12010205042712677
    rotation_amplitude_deg: 68.16530953823631
    alpha_midstroke_deg: 24.7321927663786
    flip_phase_deg: -18.9112098294735
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.27492677573371066, 0.0]
    - [0.16403594102249996, 0.01913015889771692]
    - [0.16403594102249996, -0.01913015889771692]
    - [2.38468626533004e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.019679717712663e-05}
  stable: true
  collocation_multipliers:
  - [0.27492677573371066, 0.0]
  - [0.16403594102249996, 0.01913015889771692]
  - [0.16403594102249996, -0.01913015889771692]
  - [2.38468626533004e-09, 0.0]
  arclength: 11.930656603910334
  newton_iterations: 5
- parameter: 10.137646075167464
  frequency_hz: 10.1376460752
  initial_state: [0.7904112859737934, -1.12844590754493, 55.09614342918374, -8.685643222876179]
  metrics:
    stroke_amplitude_deg: 68.98933035538946
    mean_lift_N: 0.03401959729230753
    mean_lift_gf: 3.4690334917946015
    mean_drag_N: 0.02079139279659954
    lift_to_drag: 1.6362346488817952
    lift_coefficient: 1.319482486893609
    aero_power_W: 0.11851108543740654
    damping_power_W: 0.0019770431968891976
    input_power_W: 0.12051910606597713
    rotation_amplitude_deg: 68.16612509323653
    alpha_midstroke_deg: 24.74847829298585
    flip_phase_deg: -18.956682545007258
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.12276625446793044, 0.10385351612804154]
    - [0.12276625446793044, -0.10385351612804154]
    - [0.03886355713328163, 0.0]
    - [1.7861105159274723e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00025703336750961133}
  stable: true
  collocation_multipliers:
  - [0.12276625446793044, 0.10385351612804154]
  - [0.12276625446793044, -0.10385351612804154]
  - [0.03886355713328163, 0.0]
  - [1.7861105159274723e-08, 0.0]
  arclength: 11.952990051379455
  newton_iterations: 8
- parameter: 10.138785302716073
  frequency_hz: 10.1387853027
  initial_state: [0.78991553371812, -1.12829210072376, 55.126006985563194, -8.528744669741585]
  metrics:
    stroke_amplitude_deg: 68.99196908661183
    mean_lift_N: 0.03403285460399584
    mean_lift_gf: 3.470385361361509
    mean_drag_N: 0.02080581472676751
    lift_to_drag: 1.6357376555992886
    lift_coefficient: 1.3195991155926245
    aero_power_W: 0.11861749425453241
    damping_power_W: 0.0019784722566907826
    input_power_W: 0.12060986734960567
    rotation_amplitude_deg: 68.17076477721854
    alpha_midstroke_deg: 24.7107365861684
    flip_phase_deg: -18.955529596054163
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.3544010277812348, 0.0]
    - [0.111894663904095, 0.0]
    - [0.10299040072164979, 0.0]
    - [4.249329006613645e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011525456986188554}
  stable: true
  collocation_multipliers:
  - [0.3544010277812348, 0.0]
  - [0.111894663904095, 0.0]
  - [0.10299040072164979, 0.0]
  - [4.249329006613645e-09, 0.0]
  arclength: 11.966390119860927
  newton_iterations: 4
- parameter: 10.140014879650453
  frequency_hz: 10.1400148797
  initial_state: [0.7892032877501718, -1.1279245446432582, 55.15383397617513, -8.14704037255829]
  metrics:
    stroke_amplitude_deg: 68.98733947840476
    mean_lift_N: 0.034046725397373544
    mean_lift_gf: 3.47179978865092
    mean_drag_N: 0.020825235383644114
    lift_to_drag: 1.634878298860114
    lift_coefficient: 1.3199939523012727
    aero_power_W: 0.11873855313729931
    damping_power_W: 0.0019798951996206336
    input_power_W: 0.1207050004946835
    rotation_amplitude_deg: 68.17522333292791
    alpha_midstroke_deg: 24.697604621428308
    flip_phase_deg: -18.944567177222833
    flip_duration: 0.15225
    floquet_multipliers:
    - [0.2787726686556871, 0.0]
    - [0.15301029357929657, 0.0]
    - [0.11317930726121339, 0.0]
    - [3.559266739480824e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011141081298481939}
  stable: true
  collocation_multipliers:
  - [0.2787726686556871, 0.0]
  - [0.15301029357929657, 0.0]
  - [0.11317930726121339, 0.0]
  - [3.559266739480824e-09, 0.0]
  arclength: 11.98381020888684
  newton_iterations: 4
- parameter: 10.146094534679182
  frequency_hz: 10.1460945347
  initial_state: [0.7885657941089009, -1.1282486765400952, 55.27909836384451, -8.502644781208186]
  metrics:
    stroke_amplitude_deg: 69.03847034485102
    mean_lift_N: 0.03411617782339681
    mean_lift_gf: 3.478881965135577
    mean_drag_N: 0.02084671298351624
    lift_to_drag: 1.6365255208517957
    lift_coefficient: 1.319145836088656
    aero_power_W: 0.11906571666543864
    damping_power_W: 0.001983571203734098
    input_power_W: 0.12106330370416926
    rotation_amplitude_deg: 68.17584266028304
    alpha_midstroke_deg: 24.719232366222442
    flip_phase_deg: -18.983280088227385
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.12866389342960605, 0.09856969597152751]
    - [0.12866389342960605, -0.09856969597152751]
    - [0.04452312212575019, 0.0]
    - [1.4595151527397366e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011577277810603917}
  stable: true
  collocation_multipliers:
  - [0.12866389342960605, 0.09856969597152751]
  - [0.12866389342960605, -0.09856969597152751]
  - [0.04452312212575019, 0.0]
  - [1.4595151527397366e-08, 0.0]
  arclength: 12.006456324620528
  newton_iterations: 6
- parameter: 10.148336459235752
  frequency_hz: 10.1483364592
  initial_state: [0.7876375527039359, -1.1278520370984575, 55.32661115467621, -8.076828001914684]
  metrics:
    stroke_amplitude_deg: 69.0387505162935
    mean_lift_N: 0.034140771607098705
    mean_lift_gf: 3.4813898331335067
    mean_drag_N: 0.020872504118907582
    lift_to_drag: 1.6356816322854104
    lift_coefficient: 1.3195028815347203
    aero_power_W: 0.1192472163402316
    damping_power_W: 0.001985574329498186
    input_power_W: 0.12121910618059048
    rotation_amplitude_deg: 68.18057135252789
    alpha_midstroke_deg: 24.72574662520512
    flip_phase_deg: -18.97470910396388
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.14673896519086294, 0.06827948244984793]
    - [0.14673896519086294, -0.06827948244984793]
    - [0.151499534099696, 0.0]
    - [4.375602394439716e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011289052997070398}
  stable: true
  collocation_multipliers:
  - [0.14673896519086294, 0.06827948244984793]
  - [0.14673896519086294, -0.06827948244984793]
  - [0.151499534099696, 0.0]
  - [4.375602394439716e-09, 0.0]
  arclength: 12.029102440354215
  newton_iterations: 4
- parameter: 10.150740013363272
  frequency_hz: 10.1507400134
  initial_state: [0.7871542180825718, -1.1278157848171986, 55.3775341083777, -8.040696282342001]
  metrics:
    stroke_amplitude_deg: 69.05329217049706
    mean_lift_N: 0.03416830879468957
    mean_lift_gf: 3.484197844798129
    mean_drag_N: 0.020887426265548032
    lift_to_drag: 1.6358314499976085
    lift_coefficient: 1.3193859894369175
    aero_power_W: 0.1194002228991948
    damping_power_W: 0.001987366518635552
    input_power_W: 0.1213707242293934
    rotation_amplitude_deg: 68.18117134032815
    alpha_midstroke_deg: 24.761920513029253
    flip_phase_deg: -18.982851042799403
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [-0.04484133204341717, 0.14877498179381163]
    - [-0.04484133204341717, -0.14877498179381163]
    - [0.005273337641964952, 0.0]
    - [1.2893597752547212e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001389559841883479}
  stable: true
  collocation_multipliers:
  - [-0.04484133204341717, 0.14877498179381163]
  - [-0.04484133204341717, -0.14877498179381163]
  - [0.005273337641964952, 0.0]
  - [1.2893597752547212e-07, 0.0]
  arclength: 12.043822415581113
  newton_iterations: 6
- parameter: 10.15355896074579
  frequency_hz: 10.1535589607
  initial_state: [0.7872993446504419, -1.1282381891050357, 55.42987312784938, -8.504473477757173]
  metrics:
    stroke_amplitude_deg: 69.08638777149851
    mean_lift_N: 0.03420038141471089
    mean_lift_gf: 3.4874683418609713
    mean_drag_N: 0.020885568539520775
    lift_to_drag: 1.6375125891351785
    lift_coefficient: 1.318626983844922
    aero_power_W: 0.11950243583365594
    damping_power_W: 0.0019883418345761116
    input_power_W: 0.12151305433770376
    rotation_amplitude_deg: 68.18299327394776
    alpha_midstroke_deg: 24.72057046257008
    flip_phase_deg: -19.012708505957736
    flip_duration: 0.15150000000000002
    floquet_multipliers:
    - [-0.10608058359909983, 0.16159000789087505]
    - [-0.10608058359909983, -0.16159000789087505]
    - [0.015861220583679787, 0.0]
    - [2.9729697958292437e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00018332737657800224}
  stable: true
  collocation_multipliers:
  - [-0.10608058359909983, 0.16159000789087505]
  - [-0.10608058359909983, -0.16159000789087505]
  - [0.015861220583679787, 0.0]
  - [2.9729697958292437e-08, 0.0]
  arclength: 12.058542390808011
  newton_iterations: 4
- parameter: 10.159817323842844
  frequency_hz: 10.1598173238
  initial_state: [0.7854822773751129, -1.1278286345098227, 55.57019316976491, -8.059310019965096]
  metrics:
    stroke_amplitude_deg: 69.1131545212358
    mean_lift_N: 0.03427205621794832
    mean_lift_gf: 3.494777137753292
    mean_drag_N: 0.020938286520064853
    lift_to_drag: 1.6368128397281179
    lift_coefficient: 1.3187409808180843
    aero_power_W: 0.119962917593219
    damping_power_W: 0.0019939902346778416
    input_power_W: 0.12193973837185562
    rotation_amplitude_deg: 68.19229020587281
    alpha_midstroke_deg: 24.705357484659718
    flip_phase_deg: -19.021060486272987
    flip_duration: 0.15150000000000002
    floquet_multipliers:
    - [-0.054857244160586544, 0.16493540882065358]
    - [-0.054857244160586544, -0.16493540882065358]
    - [0.0081328701885353, 0.0]
    - [6.569531949791394e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001408027954666067}
  stable: true
  collocation_multipliers:
  - [-0.054857244160586544, 0.16493540882065358]
  - [-0.054857244160586544, -0.16493540882065358]
  - [0.0081328701885353, 0.0]
  - [6.569531949791394e-08, 0.0]
  arclength: 12.077678358602977
  newton_iterations: 6
- parameter: 10.163541582431884
  frequency_hz: 10.1635415824
  initial_state: [0.7852882479790724, -1.128146862299783, 55.64467202676842, -8.418172879416574]
  metrics:
    stroke_amplitude_deg: 69.14923862097159
    mean_lift_N: 0.03431433281679695
    mean_lift_gf: 3.4990881510808434
    mean_drag_N: 0.020945656065608602
    lift_to_drag: 1.6382553360617262
    lift_coefficient: 1.3180236055446668
    aero_power_W: 0.12014143879653985
    damping_power_W: 0.0019958905525367127
    input_power_W: 0.12215053089145943
    rotation_amplitude_deg: 68.1918271490429
    alpha_midstroke_deg: 24.696717315564584
    flip_phase_deg: -19.05077630513958
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.13740762753915747, 0.08213640454384118]
    - [0.13740762753915747, -0.08213640454384118]
    - [0.10139392201249843, 0.0]
    - [6.745859544867816e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010807601314966116}
  stable: true
  collocation_multipliers:
  - [0.13740762753915747, 0.08213640454384118]
  - [0.13740762753915747, -0.08213640454384118]
  - [0.10139392201249843, 0.0]
  - [6.745859544867816e-09, 0.0]
  arclength: 12.096814326397944
  newton_iterations: 5
- parameter: 10.166137047956548
  frequency_hz: 10.166137048
  initial_state: [0.7842681199050135, -1.127697819786635, 55.695751291387666, -7.914677839562154]
  metrics:
    stroke_amplitude_deg: 69.14875501526133
    mean_lift_N: 0.03434214592469986
    mean_lift_gf: 3.5019242987870336
    mean_drag_N: 0.02097370792940097
    lift_to_drag: 1.6373903002892016
    lift_coefficient: 1.3184369009657224
    aero_power_W: 0.12033865137440446
    damping_power_W: 0.0019978826422590527
    input_power_W: 0.12232134510526926
    rotation_amplitude_deg: 68.1954285172761
    alpha_midstroke_deg: 24.707437030424927
    flip_phase_deg: -19.04000693972559
    flip_duration: 0.15150000000000002
    floquet_multipliers:
    - [0.13199429416797412, 0.09701484150714333]
    - [0.13199429416797412, -0.09701484150714333]
    - [0.04302920196591294, 0.0]
    - [1.5196085568561744e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012417220707615934}
  stable: true
  collocation_multipliers:
  - [0.13199429416797412, 0.09701484150714333]
  - [0.13199429416797412, -0.09701484150714333]
  - [0.04302920196591294, 0.0]
  - [1.5196085568561744e-08, 0.0]
  arclength: 12.1216910845314
  newton_iterations: 4
- parameter: 10.173246004355448
  frequency_hz: 10.1732460044
  initial_state: [0.7836094181242237, -1.1281060392746474, 55.84049156598408, -8.390261978432635]
  metrics:
    stroke_amplitude_deg: 69.21111663598334
    mean_lift_N: 0.034423454081913274
    mean_lift_gf: 3.510215423402821
    mean_drag_N: 0.02099636973313038
    lift_to_drag: 1.6394955184846152
    lift_coefficient: 1.317334942229736
    aero_power_W: 0.12071295017053627
    damping_power_W: 0.0020021166290210505
    input_power_W: 0.12273825147144696
    rotation_amplitude_deg: 68.19716301969618
    alpha_midstroke_deg: 24.723618452000185
    flip_phase_deg: -19.088465930198005
    flip_duration: 0.151
    floquet_multipliers:
    - [0.18201050120414064, 0.0]
    - [0.16574456103405147, 0.0]
    - [0.08269651240525645, 0.0]
    - [6.926512343119706e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00018889524342812904}
  stable: true
  collocation_multipliers:
  - [0.18201050120414064, 0.0]
  - [0.16574456103405147, 0.0]
  - [0.08269651240525645, 0.0]
  - [6.926512343119706e-09, 0.0]
  arclength: 12.154030870104894
  newton_iterations: 8
- parameter: 10.17497067251615
  frequency_hz: 10.1749706725
  initial_state: [0.782798727787938, -1.1277287978850667, 55.87562302726664, -7.960500312969665]
  metrics:
    stroke_amplitude_deg: 69.20761007202978
    mean_lift_N: 0.034442064958082226
    mean_lift_gf: 3.5121132046195416
    mean_drag_N: 0.021018484636960218
    lift_to_drag: 1.6386559522715136
    lift_coefficient: 1.317733892159307
    aero_power_W: 0.12085725439750636
    damping_power_W: 0.002003631045429854
    input_power_W: 0.12285763258214874
    rotation_amplitude_deg: 68.20195503784451
    alpha_midstroke_deg: 24.714940388956336
    flip_phase_deg: -19.07755915507213
    flip_duration: 0.151
    floquet_multipliers:
    - [0.2689799633422544, 0.0]
    - [0.12897448318000349, 0.0]
    - [0.11729715827490585, 0.0]
    - [4.15495630546516e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.6476668311975827e-05}
  stable: true
  collocation_multipliers:
  - [0.2689799633422544, 0.0]
  - [0.12897448318000349, 0.0]
  - [0.11729715827490585, 0.0]
  - [4.15495630546516e-09, 0.0]
  arclength: 12.17343474144899
  newton_iterations: 4
- parameter: 10.18035429911041
  frequency_hz: 10.1803542991
  initial_state: [0.7820956614330068, -1.127994962921708, 55.993251619171, -8.265499069190277]
  metrics:
    stroke_amplitude_deg: 69.25400347487083
    mean_lift_N: 0.03450468475423707
    mean_lift_gf: 3.518498646758788
    mean_drag_N: 0.021040726564166706
    lift_to_drag: 1.639899869855259
    lift_coefficient: 1.3169675705794603
    aero_power_W: 0.12117556874648902
    damping_power_W: 0.0020076563509950807
    input_power_W: 0.12319585873091245
    rotation_amplitude_deg: 68.20781697530059
    alpha_midstroke_deg: 24.754403582121675
    flip_phase_deg: -19.11387427210977
    flip_duration: 0.151
    floquet_multipliers:
    - [0.08276762606988249, 0.1281377291763167]
    - [0.08276762606988249, -0.1281377291763167]
    - [0.010183786549171422, 0.0]
    - [7.350632619369641e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010254917298754536}
  stable: true
  collocation_multipliers:
  - [0.08276762606988249, 0.1281377291763167]
  - [0.08276762606988249, -0.1281377291763167]
  - [0.010183786549171422, 0.0]
  - [7.350632619369641e-08, 0.0]
  arclength: 12.198659774196315
  newton_iterations: 7
- parameter: 10.182310044185256
  frequency_hz: 10.1823100442
  initial_state: [0.7814207505815175, -1.1277258796068559, 56.03103430260258, -7.955866298539184]
  metrics:
    stroke_amplitude_deg: 69.25585990554424
    mean_lift_N: 0.034525590934606776
    mean_lift_gf: 3.5206304838662312
    mean_drag_N: 0.021058764830868583
    lift_to_drag: 1.6394879382478362
    lift_coefficient: 1.3171887296331013
    aero_power_W: 0.12131348389463395
    damping_power_W: 0.0020089684990368803
    input_power_W: 0.12332024771188974
    rotation_amplitude_deg: 68.20565375559636
    alpha_midstroke_deg: 24.726491613285337
    flip_phase_deg: -19.108576982241722
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.2625034044847204, 0.0]
    - [0.12522665448027018, 0.08349485327158711]
    - [0.12522665448027018, -0.08349485327158711]
    - [2.6799227535723818e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.7877695041980806e-05}
  stable: true
  collocation_multipliers:
  - [0.2625034044847204, 0.0]
  - [0.12522665448027018, 0.08349485327158711]
  - [0.12522665448027018, -0.08349485327158711]
  - [2.6799227535723818e-09, 0.0]
  arclength: 12.213794793844711
  newton_iterations: 4
- parameter: 10.184893762802322
  frequency_hz: 10.1848937628
  initial_state: [0.780673391524949, -1.127521146359256, 56.084181606277234, -7.709254785603467]
  metrics:
    stroke_amplitude_deg: 69.26434601340726
    mean_lift_N: 0.034554566129719785
    mean_lift_gf: 3.5235851314893245
    mean_drag_N: 0.0210800049796676
    lift_to_drag: 1.6392105297436537
    lift_coefficient: 1.3173025509674359
    aero_power_W: 0.12149296469540105
    damping_power_W: 0.002010974651090732
    input_power_W: 0.12348722668493531
    rotation_amplitude_deg: 68.21249055988449
    alpha_midstroke_deg: 24.700888374701428
    flip_phase_deg: -19.109088027404272
    flip_duration: 0.151
    floquet_multipliers:
    - [0.0663403354899773, 0.13422586121933555]
    - [0.0663403354899773, -0.13422586121933555]
    - [0.0038305291571966086, 0.0]
    - [2.012181451267106e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001353391926042315}
  stable: true
  collocation_multipliers:
  - [0.0663403354899773, 0.13422586121933555]
  - [0.0663403354899773, -0.13422586121933555]
  - [0.0038305291571966086, 0.0]
  - [2.012181451267106e-07, 0.0]
  arclength: 12.233470319387624
  newton_iterations: 4
- parameter: 10.19019151428865
  frequency_hz: 10.1901915143
  initial_state: [0.7803870875549241, -1.127925443364762, 56.18944906697335, -8.202139658419341]
  metrics:
    stroke_amplitude_deg: 69.3157432768222
    mean_lift_N: 0.034615261003411044
    mean_lift_gf: 3.529774286164087
    mean_drag_N: 0.02109110866132994
    lift_to_drag: 1.641225293522731
    lift_coefficient: 1.3162904191216027
    aero_power_W: 0.12175023504814898
    damping_power_W: 0.002013810714717505
    input_power_W: 0.12378936211478166
    rotation_amplitude_deg: 68.21300610965349
    alpha_midstroke_deg: 24.779400776727005
    flip_phase_deg: -19.15084457056264
    flip_duration: 0.1505
    floquet_multipliers:
    - [0.15034932204243068, 0.0758763307240693]
    - [0.15034932204243068, -0.0758763307240693]
    - [0.05070685095821371, 0.0]
    - [1.2142517794920193e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0002045115305763861}
  stable: true
  collocation_multipliers:
  - [0.15034932204243068, 0.0758763307240693]
  - [0.15034932204243068, -0.0758763307240693]
  - [0.05070685095821371, 0.0]
  - [1.2142517794920193e-08, 0.0]
  arclength: 12.259048502593412
  newton_iterations: 5
- parameter: 10.193460503804667
  frequency_hz: 10.1934605038
  initial_state: [0.7790914193312563, -1.1275063092169122, 56.26222674571122, -7.68276795289344]
  metrics:
    stroke_amplitude_deg: 69.31984308048565
    mean_lift_N: 0.03465174703024801
    mean_lift_gf: 3.5334948254753673
    mean_drag_N: 0.02112660257938509
    lift_to_drag: 1.640194957993884
    lift_coefficient: 1.3166770795209548
    aero_power_W: 0.12201755025996647
    damping_power_W: 0.002017031480609623
    input_power_W: 0.12402103838298847
    rotation_amplitude_deg: 68.22106912233089
    alpha_midstroke_deg: 24.72464114424025
    flip_phase_deg: -19.144504184200173
    flip_duration: 0.1505
    floquet_multipliers:
    - [0.15540213906957862, 0.08171446097141162]
    - [0.15540213906957862, -0.08171446097141162]
    - [0.017749763980812527, 0.0]
    - [3.1326972140230266e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010920209800044595}
  stable: true
  collocation_multipliers:
  - [0.15540213906957862, 0.08171446097141162]
  - [0.15540213906957862, -0.08171446097141162]
  - [0.017749763980812527, 0.0]
  - [3.1326972140230266e-08, 0.0]
  arclength: 12.292300140760936
  newton_iterations: 4
- parameter: 10.200480612307707
  frequency_hz: 10.2004806123
  initial_state: [0.7777607467667242, -1.1274385918178826, 56.40478244766186, -7.588655073338345]
  metrics:
    stroke_amplitude_deg: 69.3625958656446
    mean_lift_N: 0.03473032540482028
    mean_lift_gf: 3.541507589729447
    mean_drag_N: 0.021164381176706992
    lift_to_drag: 1.640979961325004
    lift_coefficient: 1.3162230076039472
    aero_power_W: 0.12244135381275456
    damping_power_W: 0.002021679422887988
    input_power_W: 0.1244533907394764
    rotation_amplitude_deg: 68.22060644641509
    alpha_midstroke_deg: 24.732981751948845
    flip_phase_deg: -19.170316665648727
    flip_duration: 0.15025
    floquet_multipliers:
    - [0.13677413145139028, 0.07880511785815639]
    - [0.13677413145139028, -0.07880511785815639]
    - [0.14277267664755386, 0.0]
    - [4.700326111585291e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.747877425324551e-05}
  stable: true
  collocation_multipliers:
  - [0.13677413145139028, 0.07880511785815639]
  - [0.13677413145139028, -0.07880511785815639]
  - [0.14277267664755386, 0.0]
  - [4.700326111585291e-09, 0.0]
  arclength: 12.335527270378718
  newton_iterations: 5
- parameter: 10.210240932881774
  frequency_hz: 10.2102409329
  initial_state: [0.7759891013867919, -1.1274130067582475, 56.60479621910905, -7.547928377759316]
  metrics:
    stroke_amplitude_deg: 69.4255815869616
    mean_lift_N: 0.03484086267382
    mean_lift_gf: 3.5527792542631786
    mean_drag_N: 0.021215942004073323
    lift_to_drag: 1.642202013331804
    lift_coefficient: 1.315498742006835
    aero_power_W: 0.12303039155029699
    damping_power_W: 0.0020283548816637234
    input_power_W: 0.12505717453097168
    rotation_amplitude_deg: 68.2304838053122
    alpha_midstroke_deg: 24.765665095026204
    flip_phase_deg: -19.210278866018356
    flip_duration: 0.15000000000000002
    floquet_multipliers:
    - [0.14534097625649584, 0.07872650592362715]
    - [0.14534097625649584, -0.07872650592362715]
    - [0.05915032800662013, 0.0]
    - [1.0551913125209601e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2569458689065286e-05}
  stable: true
  collocation_multipliers:
  - [0.14534097625649584, 0.07872650592362715]
  - [0.14534097625649584, -0.07872650592362715]
  - [0.05915032800662013, 0.0]
  - [1.0551913125209601e-08, 0.0]
  arclength: 12.391722538881833
  newton_iterations: 5
- parameter: 10.222755413275797
  frequency_hz: 10.2227554133
  initial_state: [0.7738719183242344, -1.1275341270661428, 56.865284171181045, -7.693762813330179]
  metrics:
    stroke_amplitude_deg: 69.51396305583967
    mean_lift_N: 0.03498394554588847
    mean_lift_gf: 3.5673696467079448
    mean_drag_N: 0.021277329808977043
    lift_to_drag: 1.644188714465878
    lift_coefficient: 1.3143206209015528
    aero_power_W: 0.1237853211420955
    damping_power_W: 0.002037298384273547
    input_power_W: 0.12583779919675464
    rotation_amplitude_deg: 68.24288010636543
    alpha_midstroke_deg: 24.724375309784765
    flip_phase_deg: -19.270830692849
    flip_duration: 0.14950000000000002
    floquet_multipliers:
    - [0.043914510548895384, 0.14373913711042072]
    - [0.043914510548895384, -0.14373913711042072]
    - [0.003440203195027955, 0.0]
    - [2.1726068993712203e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012062886098201394}
  stable: true
  collocation_multipliers:
  - [0.043914510548895384, 0.14373913711042072]
  - [0.043914510548895384, -0.14373913711042072]
  - [0.003440203195027955, 0.0]
  - [2.1726068993712203e-07, 0.0]
  arclength: 12.464776387935883
  newton_iterations: 6
- parameter: 10.234203182995836
  frequency_hz: 10.234203183
  initial_state: [0.7711289436333476, -1.127124301178394, 57.099299399159776, -7.091054136808201]
  metrics:
    stroke_amplitude_deg: 69.5691833851478
    mean_lift_N: 0.035111093058915514
    mean_lift_gf: 3.580335084755295
    mean_drag_N: 0.021351485926620756
    lift_to_drag: 1.6444332342761896
    lift_coefficient: 1.3140595295645312
    aero_power_W: 0.12452522628997478
    damping_power_W: 0.0020454546278236875
    input_power_W: 0.1265642371653873
    rotation_amplitude_deg: 68.2517381643859
    alpha_midstroke_deg: 24.763926778204418
    flip_phase_deg: -19.29735606932066
    flip_duration: 0.14925000000000002
    floquet_multipliers:
    - [0.10450408648832762, 0.11716484848226812]
    - [0.10450408648832762, -0.11716484848226812]
    - [0.028196720891812466, 0.0]
    - [2.21591374432693e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.091290048024502e-05}
  stable: true
  collocation_multipliers:
  - [0.10450408648832762, 0.11716484848226812]
  - [0.10450408648832762, -0.11716484848226812]
  - [0.028196720891812466, 0.0]
  - [2.21591374432693e-08, 0.0]
  arclength: 12.537830236989933
  newton_iterations: 5
- parameter: 10.248410641436434
  frequency_hz: 10.2484106414
  initial_state: [0.7681253278575715, -1.1269165446547638, 57.39334939600791, -6.7344126505377275]
  metrics:
    stroke_amplitude_deg: 69.65207938028301
    mean_lift_N: 0.03527150662310011
    mean_lift_gf: 3.5966927159733557
    mean_drag_N: 0.02143552678689756
    lift_to_drag: 1.645469550328932
    lift_coefficient: 1.3132740779824295
    aero_power_W: 0.12542786322417487
    damping_power_W: 0.0020560041452300287
    input_power_W: 0.12746509131095923
    rotation_amplitude_deg: 68.26916621218172
    alpha_midstroke_deg: 24.711639687697392
    flip_phase_deg: -19.346750138028927
    flip_duration: 0.14900000000000002
    floquet_multipliers:
    - [0.11256022533642415, 0.10634035576630065]
    - [0.11256022533642415, -0.10634035576630065]
    - [0.08396360248272902, 0.0]
    - [8.097035484084197e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014730353426620769}
  stable: true
  collocation_multipliers:
  - [0.11256022533642415, 0.10634035576630065]
  - [0.11256022533642415, -0.10634035576630065]
  - [0.08396360248272902, 0.0]
  - [8.097035484084197e-09, 0.0]
  arclength: 12.632800240760197
  newton_iterations: 5
- parameter: 10.267845966825279
  frequency_hz: 10.2678459668
  initial_state: [0.7641484164590291, -1.1266676720313376, 57.7857360191418, -6.233761880356755]
  metrics:
    stroke_amplitude_deg: 69.76466406723841
    mean_lift_N: 0.03548863443582566
    mean_lift_gf: 3.6188335910658234
    mean_drag_N: 0.02154280163539726
    lift_to_drag: 1.647354649430268
    lift_coefficient: 1.3121157694071515
    aero_power_W: 0.1266238241691079
    damping_power_W: 0.0020693142862557357
    input_power_W: 0.12867778481820263
    rotation_amplitude_deg: 68.27859319356016
    alpha_midstroke_deg: 24.726720526083433
    flip_phase_deg: -19.414195589256746
    flip_duration: 0.14825
    floquet_multipliers:
    - [0.04956553270787288, 0.14539236403188627]
    - [0.04956553270787288, -0.14539236403188627]
    - [0.004445700689274021, 0.0]
    - [1.3696705455588927e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001193184758556715}
  stable: true
  collocation_multipliers:
  - [0.04956553270787288, 0.14539236403188627]
  - [0.04956553270787288, -0.14539236403188627]
  - [0.004445700689274021, 0.0]
  - [1.3696705455588927e-07, 0.0]
  arclength: 12.756261245661541
  newton_iterations: 6
- parameter: 10.288868343497093
  frequency_hz: 10.2888683435
  initial_state: [0.760416744426777, -1.1267354911645784, 58.21322673489024, -6.242635432734353]
  metrics:
    stroke_amplitude_deg: 69.9067188756131
    mean_lift_N: 0.035726944020237635
    mean_lift_gf: 3.643134405759116
    mean_drag_N: 0.02164479704711108
    lift_to_drag: 1.6506019410796966
    lift_coefficient: 1.3101933272875592
    aero_power_W: 0.1278871433298695
    damping_power_W: 0.002083898795231691
    input_power_W: 0.1299889014987632
    rotation_amplitude_deg: 68.29888961162858
    alpha_midstroke_deg: 24.692215605299868
    flip_phase_deg: -19.50870968485312
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [0.11102351851172226, 0.11131443830070137]
    - [0.11102351851172226, -0.11131443830070137]
    - [0.028089750932112467, 0.0]
    - [2.2743932946076596e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013739152693866544}
  stable: true
  collocation_multipliers:
  - [0.11102351851172226, 0.11131443830070137]
  - [0.11102351851172226, -0.11131443830070137]
  - [0.028089750932112467, 0.0]
  - [2.2743932946076596e-08, 0.0]
  arclength: 12.879722250562885
  newton_iterations: 6
- parameter: 10.306926721914214
  frequency_hz: 10.3069267219
  initial_state: [0.7563216145322665, -1.1264509908792397, 58.58334530087086, -5.551459543612361]
  metrics:
    stroke_amplitude_deg: 70.00548907021802
    mean_lift_N: 0.03592882766697657
    mean_lift_gf: 3.663720808530596
    mean_drag_N: 0.021751727404908015
    lift_to_drag: 1.6517689376187044
    lift_coefficient: 1.3092815653161847
    aero_power_W: 0.12904310923001847
    damping_power_W: 0.0020971898242937914
    input_power_W: 0.13114330421628098
    rotation_amplitude_deg: 68.31417411948324
    alpha_midstroke_deg: 24.723129290936413
    flip_phase_deg: -19.56670984555399
    flip_duration: 0.14700000000000002
    floquet_multipliers:
    - [0.22978882112029742, 0.0]
    - [0.13595647697324312, 0.0]
    - [0.12325914078888425, 0.0]
    - [3.904301470182485e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.291510029187835e-05}
  stable: true
  collocation_multipliers:
  - [0.22978882112029742, 0.0]
  - [0.13595647697324312, 0.0]
  - [0.12325914078888425, 0.0]
  - [3.904301470182485e-09, 0.0]
  arclength: 13.00318325546423
  newton_iterations: 5
- parameter: 10.33316278508049
  frequency_hz: 10.3331627851
  initial_state: [0.7503731798582001, -1.1261130976425036, 59.11572802731054, -4.49311012597655]
  metrics:
    stroke_amplitude_deg: 70.14741209415256
    mean_lift_N: 0.03622101298430426
    mean_lift_gf: 3.6935154190579107
    mean_drag_N: 0.021903982159985264
    lift_to_drag: 1.653626848293992
    lift_coefficient: 1.3079264236301995
    aero_power_W: 0.1307106082822951
    damping_power_W: 0.002116216799787262
    input_power_W: 0.1328134900191354
    rotation_amplitude_deg: 68.33660840788203
    alpha_midstroke_deg: 24.701065841380146
    flip_phase_deg: -19.649857343155038
    flip_duration: 0.14625
    floquet_multipliers:
    - [0.23298273543947273, 0.0]
    - [0.1384826513349911, 0.0]
    - [0.12291492803384944, 0.0]
    - [3.86294716876314e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010040443139516035}
  stable: true
  collocation_multipliers:
  - [0.23298273543947273, 0.0]
  - [0.1384826513349911, 0.0]
  - [0.12291492803384944, 0.0]
  - [3.86294716876314e-09, 0.0]
  arclength: 13.163682561835977
  newton_iterations: 6
- parameter: 10.362306721427647
  frequency_hz: 10.3623067214
  initial_state: [0.7442658004581663, -1.1259664518310162, 59.70040957694984, -3.678637020132162]
  metrics:
    stroke_amplitude_deg: 70.3171868072535
    mean_lift_N: 0.036547651445945926
    mean_lift_gf: 3.726823272569728
    mean_drag_N: 0.022058760213750764
    lift_to_drag: 1.656831621169862
    lift_coefficient: 1.3059789719552797
    aero_power_W: 0.13251279201395338
    damping_power_W: 0.002136579926648085
    input_power_W: 0.13464994118413806
    rotation_amplitude_deg: 68.35890026079434
    alpha_midstroke_deg: 24.741285850439745
    flip_phase_deg: -19.750104248399587
    flip_duration: 0.14550000000000002
    floquet_multipliers:
    - [0.06824733678834101, 0.130927182222416]
    - [0.06824733678834101, -0.130927182222416]
    - [0.001976052075150882, 0.0]
    - [3.5149433685917023e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.227581026665428e-06}
  stable: true
  collocation_multipliers:
  - [0.06824733678834101, 0.130927182222416]
  - [0.06824733678834101, -0.130927182222416]
  - [0.001976052075150882, 0.0]
  - [3.5149433685917023e-07, 0.0]
  arclength: 13.324181868207724
  newton_iterations: 6
- parameter: 10.387089854897846
  frequency_hz: 10.3870898549
  initial_state: [0.7384875689853113, -1.1257888916984167, 60.195023296341255, -2.4885661030439508]
  metrics:
    stroke_amplitude_deg: 70.44433593335854
    mean_lift_N: 0.03682237622313798
    mean_lift_gf: 3.7548374035106766
    mean_drag_N: 0.02220136944782369
    lift_to_drag: 1.6585632841107252
    lift_coefficient: 1.3048014963853658
    aero_power_W: 0.1340811735826735
    damping_power_W: 0.0021542266152829114
    input_power_W: 0.13622002445060455
    rotation_amplitude_deg: 68.38470178637402
    alpha_midstroke_deg: 24.689897167362062
    flip_phase_deg: -19.818759464337415
    flip_duration: 0.14475000000000002
    floquet_multipliers:
    - [0.33279746641193125, 0.0]
    - [0.11716804046591228, 0.0]
    - [0.023947625959756042, 0.0]
    - [1.5472571301018557e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011287435466162924}
  stable: true
  collocation_multipliers:
  - [0.33279746641193125, 0.0]
  - [0.11716804046591228, 0.0]
  - [0.023947625959756042, 0.0]
  - [1.5472571301018557e-08, 0.0]
  arclength: 13.484681174579471
  newton_iterations: 5
- parameter: 10.404247824543646
  frequency_hz: 10.4042478245
  initial_state: [0.7345371844627566, -1.1257282370167445, 60.535001235113164, -1.688394963367702]
  metrics:
    stroke_amplitude_deg: 70.53225379913069
    mean_lift_N: 0.03701285054441431
    mean_lift_gf: 3.774260378866821
    mean_drag_N: 0.022298440949147184
    lift_to_drag: 1.6598851295848058
    lift_coefficient: 1.3039718165949759
    aero_power_W: 0.13515198961064973
    damping_power_W: 0.0021659000438995846
    input_power_W: 0.13730019515523118
    rotation_amplitude_deg: 68.39622155288362
    alpha_midstroke_deg: 24.679575183326286
    flip_phase_deg: -19.862216333959637
    flip_duration: 0.14450000000000002
    floquet_multipliers:
    - [0.4200651558640096, 0.0]
    - [0.11153550701928089, 0.0]
    - [0.009931292244661214, 0.0]
    - [2.8739907911409306e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012887453872974927}
  stable: true
  collocation_multipliers:
  - [0.4200651558640096, 0.0]
  - [0.11153550701928089, 0.0]
  - [0.009931292244661214, 0.0]
  - [2.8739907911409306e-08, 0.0]
  arclength: 13.589005723721106
  newton_iterations: 7
- parameter: 10.416534638309336
  frequency_hz: 10.4165346383
  initial_state: [0.7320199308499272, -1.1257737247418995, 60.78465235575786, -1.5517373816980495]
  metrics:
    stroke_amplitude_deg: 70.60588796960113
    mean_lift_N: 0.0371545300832984
    mean_lift_gf: 3.7887076711515553
    mean_drag_N: 0.022363533268985165
    lift_to_drag: 1.6613890853654198
    lift_coefficient: 1.3031547182162941
    aero_power_W: 0.13589734080998114
    damping_power_W: 0.0021736268486493527
    input_power_W: 0.1380736168102821
    rotation_amplitude_deg: 68.40039203163295
    alpha_midstroke_deg: 24.729154449556166
    flip_phase_deg: -19.89016065738179
    flip_duration: 0.14375
    floquet_multipliers:
    - [0.03277843964889127, 0.06953478534474454]
    - [0.03277843964889127, -0.06953478534474454]
    - [0.0009196971584132553, 0.0]
    - [2.6872253572665903e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9186515952904765e-05}
  stable: true
  collocation_multipliers:
  - [0.03277843964889127, 0.06953478534474454]
  - [0.03277843964889127, -0.06953478534474454]
  - [0.0009196971584132553, 0.0]
  - [2.6872253572665903e-06, 0.0]
  arclength: 13.651600453206088
  newton_iterations: 6
- parameter: 10.423940315236365
  frequency_hz: 10.4239403152
  initial_state: [0.7299732479328546, -1.1257165221665162, 60.925616558564734, -0.8050349405964654]
  metrics:
    stroke_amplitude_deg: 70.63145139929627
    mean_lift_N: 0.03723278518243476
    mean_lift_gf: 3.7966874704853093
    mean_drag_N: 0.022411080018670933
    lift_to_drag: 1.6613561306021705
    lift_coefficient: 1.303100773139962
    aero_power_W: 0.13637749970280827
    damping_power_W: 0.0021789511302338655
    input_power_W: 0.13853659864521672
    rotation_amplitude_deg: 68.41063738556207
    alpha_midstroke_deg: 24.700702640289478
    flip_phase_deg: -19.902540460499473
    flip_duration: 0.144
    floquet_multipliers:
    - [0.022823367756809564, 0.07341950622070091]
    - [0.022823367756809564, -0.07341950622070091]
    - [0.0006712247214065684, 0.0]
    - [3.628862244378618e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014329922937007184}
  stable: true
  collocation_multipliers:
  - [0.022823367756809564, 0.07341950622070091]
  - [0.022823367756809564, -0.07341950622070091]
  - [0.0006712247214065684, 0.0]
  - [3.628862244378618e-06, 0.0]
  arclength: 13.682897817948579
  newton_iterations: 7
- parameter: 10.429074127326915
  frequency_hz: 10.4290741273
  initial_state: [0.7293502757728629, -1.1257900374199135, 61.03113149516254, -1.2369715700611743]
  metrics:
    stroke_amplitude_deg: 70.6708409529769
    mean_lift_N: 0.03729818756914072
    mean_lift_gf: 3.803356657894461
    mean_drag_N: 0.022433919438460976
    lift_to_drag: 1.662580079751747
    lift_coefficient: 1.302651586150196
    aero_power_W: 0.13664642786333464
    damping_power_W: 0.002180826191719674
    input_power_W: 0.13883977708365985
    rotation_amplitude_deg: 68.40698893411559
    alpha_midstroke_deg: 24.69285901851964
    flip_phase_deg: -19.901658815387798
    flip_duration: 0.14375
    floquet_multipliers:
    - [0.0966722968899303, 0.11550003860221103]
    - [0.0966722968899303, -0.11550003860221103]
    - [0.004803509629770557, 0.0]
    - [1.2921226788424855e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.019770031749508e-05}
  stable: true
  collocation_multipliers:
  - [0.0966722968899303, 0.11550003860221103]
  - [0.0966722968899303, -0.11550003860221103]
  - [0.004803509629770557, 0.0]
  - [1.2921226788424855e-07, 0.0]
  arclength: 13.701676236794073
  newton_iterations: 4
- parameter: 10.431277944144828
  frequency_hz: 10.4312779441
  initial_state: [0.7284076259490821, -1.125762076407845, 61.07750974416397, -0.7764761572145444]
  metrics:
    stroke_amplitude_deg: 70.67342629265835
    mean_lift_N: 0.03731935212590161
    mean_lift_gf: 3.8055148420614184
    mean_drag_N: 0.022453766370395752
    lift_to_drag: 1.6620531054917111
    lift_coefficient: 1.302744770652557
    aero_power_W: 0.1368269839790859
    damping_power_W: 0.0021833545232513353
    input_power_W: 0.13899808301354583
    rotation_amplitude_deg: 68.4125212981463
    alpha_midstroke_deg: 24.691018498269827
    flip_phase_deg: -19.907932054838234
    flip_duration: 0.14375
    floquet_multipliers:
    - [0.33602251814126904, 0.0]
    - [0.18212865746415008, 0.0]
    - [0.009462263987812402, 0.0]
    - [2.3335259020841997e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.817020008991135e-05}
  stable: true
  collocation_multipliers:
  - [0.33602251814126904, 0.0]
  - [0.18212865746415008, 0.0]
  - [0.009462263987812402, 0.0]
  - [2.3335259020841997e-08, 0.0]
  arclength: 13.726088181293216
  newton_iterations: 5
- parameter: 10.437645475011426
  frequency_hz: 10.437645475
  initial_state: [0.7273589638669762, -1.1258298611977227, 61.20779913554328, -1.117541246043191]
  metrics:
    stroke_amplitude_deg: 70.71083939918151
    mean_lift_N: 0.037400814994506176
    mean_lift_gf: 3.813821742848595
    mean_drag_N: 0.022490229061847507
    lift_to_drag: 1.662980616678246
    lift_coefficient: 1.3026164807670066
    aero_power_W: 0.13717059125632844
    damping_power_W: 0.002185313215199041
    input_power_W: 0.13936679210480302
    rotation_amplitude_deg: 68.41412927297823
    alpha_midstroke_deg: 24.70284084716009
    flip_phase_deg: -19.886160124203922
    flip_duration: 0.14375
    floquet_multipliers:
    - [0.4788035988511531, 0.0]
    - [0.13236237572222984, 0.0]
    - [0.02597885480324775, 0.0]
    - [8.607297250351155e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.812214883549445e-05}
  stable: true
  collocation_multipliers:
  - [0.4788035988511531, 0.0]
  - [0.13236237572222984, 0.0]
  - [0.02597885480324775, 0.0]
  - [8.607297250351155e-09, 0.0]
  arclength: 13.741955945217658
  newton_iterations: 6
- parameter: 10.446099326049474
  frequency_hz: 10.446099326
  initial_state: [0.7255865811631199, -1.1258792832040434, 61.37430662947558, -1.2225666178086565]
  metrics:
    stroke_amplitude_deg: 70.74002043608081
    mean_lift_N: 0.03750706480856532
    mean_lift_gf: 3.824656208650795
    mean_drag_N: 0.02255111290490904
    lift_to_drag: 1.6632023868055128
    lift_coefficient: 1.3031277291513867
    aero_power_W: 0.13762557941312287
    damping_power_W: 0.002186773872864803
    input_power_W: 0.1398303055788152
    rotation_amplitude_deg: 68.41272059726715
    alpha_midstroke_deg: 24.748841695290473
    flip_phase_deg: -19.82474463699581
    flip_duration: 0.144
    floquet_multipliers:
    - [0.29467923781752425, 0.0]
    - [0.11980661030823064, 0.0782156071760629]
    - [0.11980661030823064, -0.0782156071760629]
    - [2.2725192892499526e-09, 0.0]
    stable: true
    periodicity_residual: 0.007015428698066807
  verification: {status: verified, energy_balance_error: 0.00012838628045060802}
  stable: true
  collocation_multipliers:
  - [10.363847002502986, 0.0]
  - [0.12469106391266668, 0.0]
  - [0.07063035783967403, 0.0]
  - [1.5372120878638048e-10, 0.0]
  arclength: 13.7578237091421
  newton_iterations: 8
- parameter: 10.453784942079958
  frequency_hz: 10.4537849421
  initial_state: [0.7238179661786786, -1.125930385448995, 61.523668132441905, -1.3909270315182412]
  metrics:
    stroke_amplitude_deg: 70.74698258188758
    mean_lift_N: 0.03760781506685834
    mean_lift_gf: 3.834929875835106
    mean_drag_N: 0.0226197236020667
    lift_to_drag: 1.6626116096052659
    lift_coefficient: 1.3044508128476366
    aero_power_W: 0.13800519084497848
    damping_power_W: 0.002185414519554673
    input_power_W: 0.14020381905390106
    rotation_amplitude_deg: 68.41058555016753
    alpha_midstroke_deg: 24.675326517498927
    flip_phase_deg: -19.71320669401861
    flip_duration: 0.14475000000000002
    floquet_multipliers:
    - [18.253919887861322, 0.0]
    - [0.12603302151121604, 0.0]
    - [0.07554367675176368, 0.0]
    - [7.909920080750689e-11, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.424628699186078e-05}
  stable: false
  collocation_multipliers:
  - [18.253919887861322, 0.0]
  - [0.12603302151121604, 0.0]
  - [0.07554367675176368, 0.0]
  - [7.909920080750689e-11, 0.0]
  arclength: 13.767344367496765
  newton_iterations: 5
- parameter: 10.461680817150897
  frequency_hz: 10.4616808172
  initial_state: [0.7219264945042441, -1.1259707127755698, 61.67315431941625, -1.4649213955528708]
  metrics:
    stroke_amplitude_deg: 70.74802549413829
    mean_lift_N: 0.037707487225430936
    mean_lift_gf: 3.845093607443004
    mean_drag_N: 0.02268967688118471
    lift_to_drag: 1.6618785460404533
    lift_coefficient: 1.3058959802783934
    aero_power_W: 0.13838685058298045
    damping_power_W: 0.0021837178326329846
    input_power_W: 0.14057619362139634
    rotation_amplitude_deg: 68.40894294453106
    alpha_midstroke_deg: 24.709461990991116
    flip_phase_deg: -19.602047994831214
    flip_duration: 0.14575000000000002
    floquet_multipliers:
    - [6.171392284701071, 0.0]
    - [0.16326070243348187, 0.0]
    - [0.06263371382796226, 0.0]
    - [2.144721294401029e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.001535137633015e-05}
  stable: false
  collocation_multipliers:
  - [6.171392284701071, 0.0]
  - [0.16326070243348187, 0.0]
  - [0.06263371382796226, 0.0]
  - [2.144721294401029e-10, 0.0]
  arclength: 13.77972122335783
  newton_iterations: 6
- parameter: 10.465212311831033
  frequency_hz: 10.4652123118
  initial_state: [0.7210712769014022, -1.1259936540609645, 61.74060716700667, -1.5159591845748166]
  metrics:
    stroke_amplitude_deg: 70.74806291404582
    mean_lift_N: 0.03775124094360248
    mean_lift_gf: 3.849555245022763
    mean_drag_N: 0.02272058011608555
    lift_to_drag: 1.6615438844748347
    lift_coefficient: 1.3065276637221244
    aero_power_W: 0.13855782352533494
    damping_power_W: 0.0021829751344561127
    input_power_W: 0.14074245302971503
    rotation_amplitude_deg: 68.40857767624665
    alpha_midstroke_deg: 24.72720903877822
    flip_phase_deg: -19.554614998489985
    flip_duration: 0.146
    floquet_multipliers:
    - [3.1495481080827576, 0.0]
    - [0.18993978473665205, 0.0]
    - [0.05607758773585622, 0.0]
    - [3.851331471431495e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1754590660891652e-05}
  stable: false
  collocation_multipliers:
  - [3.1495481080827576, 0.0]
  - [0.18993978473665205, 0.0]
  - [0.05607758773585622, 0.0]
  - [3.851331471431495e-10, 0.0]
  arclength: 13.785909651288364
  newton_iterations: 5
- parameter: 10.468011983235016
  frequency_hz: 10.4680119832
  initial_state: [0.7204368213593717, -1.1260195739324101, 61.793577617187424, -1.6094459627370883]
  metrics:
    stroke_amplitude_deg: 70.74776852322454
    mean_lift_N: 0.03778596936820933
    mean_lift_gf: 3.853096558785041
    mean_drag_N: 0.022744506769810807
    lift_to_drag: 1.6613228746012345
    lift_coefficient: 1.3070410412047764
    aero_power_W: 0.13868551608820295
    damping_power_W: 0.0021821130929975444
    input_power_W: 0.14086856596686997
    rotation_amplitude_deg: 68.40763602898457
    alpha_midstroke_deg: 24.73459027846289
    flip_phase_deg: -19.51568278045492
    flip_duration: 0.14650000000000002
    floquet_multipliers:
    - [2.2156586145897217, 0.0]
    - [0.19967634826980876, 0.0]
    - [0.05351249521544683, 0.0]
    - [5.522032794635263e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.650068899660707e-06}
  stable: false
  collocation_multipliers:
  - [2.2156586145897217, 0.0]
  - [0.19967634826980876, 0.0]
  - [0.05351249521544683, 0.0]
  - [5.522032794635263e-10, 0.0]
  arclength: 13.78993212944321
  newton_iterations: 4
- parameter: 10.470788272217941
  frequency_hz: 10.4707882722
  initial_state: [0.7199464540138644, -1.126065884112886, 61.84398577911459, -1.8483787304011974]
  metrics:
    stroke_amplitude_deg: 70.74648599421646
    mean_lift_N: 0.0378212508262412
    mean_lift_gf: 3.8566942662623016
    mean_drag_N: 0.02276676312645748
    lift_to_drag: 1.6612484882529812
    lift_coefficient: 1.3076151895986952
    aero_power_W: 0.13878623227773368
    damping_power_W: 0.002180321362009464
    input_power_W: 0.1409753364905285
    rotation_amplitude_deg: 68.40424507216781
    alpha_midstroke_deg: 24.718482036220543
    flip_phase_deg: -19.46988719866006
    flip_duration: 0.14700000000000002
    floquet_multipliers:
    - [2.092023481281539, 0.0]
    - [0.1816648649181143, 0.0]
    - [0.054283701910115605, 0.0]
    - [6.398116773998202e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.230061941338772e-05}
  stable: false
  collocation_multipliers:
  - [2.092023481281539, 0.0]
  - [0.1816648649181143, 0.0]
  - [0.054283701910115605, 0.0]
  - [6.398116773998202e-10, 0.0]
  arclength: 13.795161351044511
  newton_iterations: 5
- parameter: 10.472442787247024
  frequency_hz: 10.4724427872
  initial_state: [0.7197252453089588, -1.1261094289049467, 61.87340866925654, -2.0796972065124044]
  metrics:
    stroke_amplitude_deg: 70.74521997491722
    mean_lift_N: 0.03784268265448695
    mean_lift_gf: 3.8588797045358967
    mean_drag_N: 0.02277933960401305
    lift_to_drag: 1.6612721576801193
    lift_coefficient: 1.3079896019091617
    aero_power_W: 0.1388338395993537
    damping_power_W: 0.0021787958865205808
    input_power_W: 0.1410296193418126
    rotation_amplitude_deg: 68.40089397858435
    alpha_midstroke_deg: 24.697202038258684
    flip_phase_deg: -19.438955808644938
    flip_duration: 0.14725000000000002
    floquet_multipliers:
    - [2.700048180107291, 0.0]
    - [0.15668299280897205, 0.0]
    - [0.056034119616353864, 0.0]
    - [5.163707564098834e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012042758122436884}
  stable: false
  collocation_multipliers:
  - [2.700048180107291, 0.0]
  - [0.15668299280897205, 0.0]
  - [0.056034119616353864, 0.0]
  - [5.163707564098834e-10, 0.0]
  arclength: 13.801959339126201
  newton_iterations: 4
- parameter: 10.474214498388324
  frequency_hz: 10.4742144984
  initial_state: [0.719512471286254, -1.1261742769369132, 61.90600087823642, -2.400875994154572]
  metrics:
    stroke_amplitude_deg: 70.74338294590552
    mean_lift_N: 0.03786583421273616
    mean_lift_gf: 3.8612405064661393
    mean_drag_N: 0.022793094247817766
    lift_to_drag: 1.6612853788537936
    lift_coefficient: 1.308415033677654
    aero_power_W: 0.13888106297966066
    damping_power_W: 0.0021769569435087506
    input_power_W: 0.141083706732446
    rotation_amplitude_deg: 68.39834482507788
    alpha_midstroke_deg: 24.669661638840463
    flip_phase_deg: -19.403528457978318
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [2.0193172322985973, 0.0]
    - [0.12271953471150172, 0.0]
    - [0.0775547453448447, 0.0]
    - [6.661369526965379e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00018206786503916143}
  stable: false
  collocation_multipliers:
  - [2.0193172322985973, 0.0]
  - [0.12271953471150172, 0.0]
  - [0.0775547453448447, 0.0]
  - [6.661369526965379e-10, 0.0]
  arclength: 13.810796723632398
  newton_iterations: 4
- parameter: 10.479958798317352
  frequency_hz: 10.4799587983
  initial_state: [0.7176703866692641, -1.1260938945209995, 62.019604063406, -1.7065435512078386]
  metrics:
    stroke_amplitude_deg: 70.76043071558763
    mean_lift_N: 0.03792609075764648
    mean_lift_gf: 3.8673849640444478
    mean_drag_N: 0.022835048979726415
    lift_to_drag: 1.6608718812610523
    lift_coefficient: 1.3084302167631363
    aero_power_W: 0.13928309214036735
    damping_power_W: 0.002181795332040824
    input_power_W: 0.1414594108630557
    rotation_amplitude_deg: 68.40948760516119
    alpha_midstroke_deg: 24.723959778224742
    flip_phase_deg: -19.41224829893789
    flip_duration: 0.14775000000000002
    floquet_multipliers:
    - [0.10161477909630033, 0.17288359593916588]
    - [0.10161477909630033, -0.17288359593916588]
    - [0.08988898627431179, 0.0]
    - [3.5055815581627245e-09, 0.0]
    stable: true
    periodicity_residual: 0.00042811659218045363
  verification: {status: verified, energy_balance_error: -3.871505839784293e-05}
  stable: true
  collocation_multipliers:
  - [0.3931230371144646, 0.0]
  - [0.12793750644348656, 0.0]
  - [0.013323032888913606, 0.0]
  - [1.8732308840670225e-08, 0.0]
  arclength: 13.816541023561426
  newton_iterations: 5
- parameter: 10.483691317836687
  frequency_hz: 10.4836913178
  initial_state: [0.7169737418535511, -1.1261343380636004, 62.087764711731765, -1.8690032235278844]
  metrics:
    stroke_amplitude_deg: 70.76595004429113
    mean_lift_N: 0.03796982627785929
    mean_lift_gf: 3.87184474594885
    mean_drag_N: 0.022859193610628468
    lift_to_drag: 1.6610308711942086
    lift_coefficient: 1.3088022956786651
    aero_power_W: 0.13944439308785542
    damping_power_W: 0.00218101338300751
    input_power_W: 0.1416311990101503
    rotation_amplitude_deg: 68.40759051432121
    alpha_midstroke_deg: 24.729328482892694
    flip_phase_deg: -19.38184522403
    flip_duration: 0.148
    floquet_multipliers:
    - [0.09502902087968884, 0.0]
    - [-0.028308051482449616, 0.07715051049859321]
    - [-0.028308051482449616, -0.07715051049859321]
    - [1.9099099072641843e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.089875202544863e-05}
  stable: true
  collocation_multipliers:
  - [0.09502902087968884, 0.0]
  - [-0.028308051482449616, 0.07715051049859321]
  - [-0.028308051482449616, -0.07715051049859321]
  - [1.9099099072641843e-08, 0.0]
  arclength: 13.824008613469163
  newton_iterations: 4
- parameter: 10.485550005668038
  frequency_hz: 10.4855500057
  initial_state: [0.7164822168097169, -1.126130893869505, 62.123373185580775, -1.7738837961098468]
  metrics:
    stroke_amplitude_deg: 70.77035012976484
    mean_lift_N: 0.037990285781768766
    mean_lift_gf: 3.873931034733448
    mean_drag_N: 0.022871610665326655
    lift_to_drag: 1.6610236304591355
    lift_coefficient: 1.308880542785643
    aero_power_W: 0.13955036750909044
    damping_power_W: 0.0021816353505559266
    input_power_W: 0.14173773990035218
    rotation_amplitude_deg: 68.40545431576419
    alpha_midstroke_deg: 24.66326081996054
    flip_phase_deg: -19.37740661040249
    flip_duration: 0.148
    floquet_multipliers:
    - [0.29576230653052704, 0.06572578118430787]
    - [0.29576230653052704, -0.06572578118430787]
    - [0.05039247349695766, 0.0]
    - [2.77860528681634e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.047645115439937e-05}
  stable: true
  collocation_multipliers:
  - [0.29576230653052704, 0.06572578118430787]
  - [0.29576230653052704, -0.06572578118430787]
  - [0.05039247349695766, 0.0]
  - [2.77860528681634e-09, 0.0]
  arclength: 13.83371648034922
  newton_iterations: 5
- parameter: 10.486420577820827
  frequency_hz: 10.4864205778
  initial_state: [0.7160861240247122, -1.126107325551677, 62.141724824184166, -1.5385524542577949]
  metrics:
    stroke_amplitude_deg: 70.77347630790149
    mean_lift_N: 0.0379985467190384
    mean_lift_gf: 3.874773415900272
    mean_drag_N: 0.022878710186865877
    lift_to_drag: 1.6608692714177768
    lift_coefficient: 1.3088321608956466
    aero_power_W: 0.1396299782125418
    damping_power_W: 0.0021830655422409063
    input_power_W: 0.14180887920049234
    rotation_amplitude_deg: 68.40747462762945
    alpha_midstroke_deg: 24.70653219233831
    flip_phase_deg: -19.384995575516594
    flip_duration: 0.148
    floquet_multipliers:
    - [0.7996113603396682, 0.0]
    - [0.17388544870067918, 0.0]
    - [0.053875059936160166, 0.0]
    - [1.617691816726624e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.9367373283305405e-05}
  stable: true
  collocation_multipliers:
  - [0.7996113603396682, 0.0]
  - [0.17388544870067918, 0.0]
  - [0.053875059936160166, 0.0]
  - [1.617691816726624e-09, 0.0]
  arclength: 13.846336707293295
  newton_iterations: 4
- parameter: 10.487753785632478
  frequency_hz: 10.4877537856
  initial_state: [0.7156403167520659, -1.1260677990049797, 62.16425527080711, -1.1904326864015031]
  metrics:
    stroke_amplitude_deg: 70.78039789411876
    mean_lift_N: 0.03801066713746598
    mean_lift_gf: 3.87600935461814
    mean_drag_N: 0.022885620604021516
    lift_to_drag: 1.6608973728589496
    lift_coefficient: 1.3086608118809449
    aero_power_W: 0.13973553896865065
    damping_power_W: 0.002185069912239588
    input_power_W: 0.14190735706366342
    rotation_amplitude_deg: 68.4121584511686
    alpha_midstroke_deg: 24.661218434299347
    flip_phase_deg: -19.40046298428591
    flip_duration: 0.14775000000000002
    floquet_multipliers:
    - [0.13344072840192542, 0.16515655370081828]
    - [0.13344072840192542, -0.16515655370081828]
    - [0.1407573741987536, 0.0]
    - [2.023291976121031e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.338358138031937e-05}
  stable: true
  collocation_multipliers:
  - [0.13344072840192542, 0.16515655370081828]
  - [0.13344072840192542, -0.16515655370081828]
  - [0.1407573741987536, 0.0]
  - [2.023291976121031e-09, 0.0]
  arclength: 13.862743002320592
  newton_iterations: 4
- parameter: 10.497690536425988
  frequency_hz: 10.4976905364
  initial_state: [0.7138512331732849, -1.126154939090894, 62.34310377373684, -1.5538929511123207]
  metrics:
    stroke_amplitude_deg: 70.80091451203752
    mean_lift_N: 0.03812445603023817
    mean_lift_gf: 3.8876125924998
    mean_drag_N: 0.022944345294467344
    lift_to_drag: 1.661605748211576
    lift_coefficient: 1.3093355519003436
    aero_power_W: 0.1401726086224042
    damping_power_W: 0.0021839115807562983
    input_power_W: 0.14237627412725656
    rotation_amplitude_deg: 68.40895401390524
    alpha_midstroke_deg: 24.681344159666644
    flip_phase_deg: -19.3407390829644
    flip_duration: 0.14875
    floquet_multipliers:
    - [0.2541754428024736, 0.10206177551125131]
    - [0.2541754428024736, -0.10206177551125131]
    - [0.04734353932559499, 0.0]
    - [3.230309062597174e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013874449389243918}
  stable: true
  collocation_multipliers:
  - [0.2541754428024736, 0.10206177551125131]
  - [0.2541754428024736, -0.10206177551125131]
  - [0.04734353932559499, 0.0]
  - [3.230309062597174e-09, 0.0]
  arclength: 13.884071185856078
  newton_iterations: 5
- parameter: 10.500599940987524
  frequency_hz: 10.500599941
  initial_state: [0.7127968947308895, -1.1261240705368052, 62.40330765677379, -1.1292046875670463]
  metrics:
    stroke_amplitude_deg: 70.80888265064597
    mean_lift_N: 0.03815515190536674
    mean_lift_gf: 3.8907427006538153
    mean_drag_N: 0.022966926436653903
    lift_to_drag: 1.66130857825509
    lift_coefficient: 1.3093689858487776
    aero_power_W: 0.14039044803246586
    damping_power_W: 0.0021867480330128933
    input_power_W: 0.14257726937379578
    rotation_amplitude_deg: 68.41274340035876
    alpha_midstroke_deg: 24.67451090266942
    flip_phase_deg: -19.34627652292343
    flip_duration: 0.14875
    floquet_multipliers:
    - [0.5492030810589771, 0.0]
    - [0.18431050998555168, 0.0]
    - [0.039639344989753265, 0.0]
    - [3.0216841841969327e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.141655282285305e-07}
  stable: true
  collocation_multipliers:
  - [0.5492030810589771, 0.0]
  - [0.18431050998555168, 0.0]
  - [0.039639344989753265, 0.0]
  - [3.0216841841969327e-09, 0.0]
  arclength: 13.91179782445221
  newton_iterations: 4
- parameter: 10.507877380113692
  frequency_hz: 10.5078773801
  initial_state: [0.7110509181193906, -1.126131370111774, 62.53792073652591, -0.8357080168380281]
  metrics:
    stroke_amplitude_deg: 70.8286234951865
    mean_lift_N: 0.03823396554126429
    mean_lift_gf: 3.8987794548866628
    mean_drag_N: 0.02301209437879271
    lift_to_drag: 1.661472654853164
    lift_coefficient: 1.3095265856811489
    aero_power_W: 0.14079314319334704
    damping_power_W: 0.0021892013469444723
    input_power_W: 0.14298253943741623
    rotation_amplitude_deg: 68.4157870754473
    alpha_midstroke_deg: 24.674720523110782
    flip_phase_deg: -19.334819081592883
    flip_duration: 0.14900000000000002
    floquet_multipliers:
    - [0.17555705347918488, 0.14358455979424223]
    - [0.17555705347918488, -0.14358455979424223]
    - [0.03890366237671317, 0.0]
    - [5.6840680350547794e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.363083391064495e-06}
  stable: true
  collocation_multipliers:
  - [0.17555705347918488, 0.14358455979424223]
  - [0.17555705347918488, -0.14358455979424223]
  - [0.03890366237671317, 0.0]
  - [5.6840680350547794e-09, 0.0]
  arclength: 13.947842454627182
  newton_iterations: 5
- parameter: 10.517987080649249
  frequency_hz: 10.5179870806
  initial_state: [0.7088263853351621, -1.1261581307028266, 62.72055210081617, -0.5690185351668732]
  metrics:
    stroke_amplitude_deg: 70.85746874666178
    mean_lift_N: 0.038343777081313556
    mean_lift_gf: 3.9099771156626937
    mean_drag_N: 0.023069639639318653
    lift_to_drag: 1.6620882545543747
    lift_coefficient: 1.3096972886841125
    aero_power_W: 0.14132455814590972
    damping_power_W: 0.0021919647381213594
    input_power_W: 0.143528229044046
    rotation_amplitude_deg: 68.41646012325103
    alpha_midstroke_deg: 24.687700485240974
    flip_phase_deg: -19.319952168154916
    flip_duration: 0.14925000000000002
    floquet_multipliers:
    - [0.057724229278831175, 0.12297917147856986]
    - [0.057724229278831175, -0.12297917147856986]
    - [0.030350334896518998, 0.0]
    - [2.2126108569577717e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.155998365538723e-05}
  stable: true
  collocation_multipliers:
  - [0.057724229278831175, 0.12297917147856986]
  - [0.057724229278831175, -0.12297917147856986]
  - [0.030350334896518998, 0.0]
  - [2.2126108569577717e-08, 0.0]
  arclength: 13.994700473854646
  newton_iterations: 5
- parameter: 10.526874745552961
  frequency_hz: 10.5268747456
  initial_state: [0.7063054326497239, -1.1261604222565467, 62.88896280171264, 0.21343567076374706]
  metrics:
    stroke_amplitude_deg: 70.88282256309405
    mean_lift_N: 0.0384378032547336
    mean_lift_gf: 3.9195651170107633
    mean_drag_N: 0.02312783966087298
    lift_to_drag: 1.661971192223439
    lift_coefficient: 1.309755448886399
    aero_power_W: 0.14187995402707357
    damping_power_W: 0.0021973111099022518
    input_power_W: 0.14406810832850397
    rotation_amplitude_deg: 68.42538881271257
    alpha_midstroke_deg: 24.672227839507975
    flip_phase_deg: -19.32352543444989
    flip_duration: 0.14925000000000002
    floquet_multipliers:
    - [0.046410406016031, 0.12317380692749527]
    - [0.046410406016031, -0.12317380692749527]
    - [0.03991495381759199, 0.0]
    - [1.78895084895474e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.355888598860682e-05}
  stable: true
  collocation_multipliers:
  - [0.046410406016031, 0.12317380692749527]
  - [0.046410406016031, -0.12317380692749527]
  - [0.03991495381759199, 0.0]
  - [1.78895084895474e-08, 0.0]
  arclength: 14.05561589885035
  newton_iterations: 5
- parameter: 10.542228311603273
  frequency_hz: 10.5422283116
  initial_state: [0.7028352737883018, -1.1262263015196332, 63.16724327372225, 0.752100467506669]
  metrics:
    stroke_amplitude_deg: 70.92983176783436
    mean_lift_N: 0.03860318189759515
    mean_lift_gf: 3.936429045351384
    mean_drag_N: 0.0232119496385281
    lift_to_drag: 1.66307365381838
    lift_coefficient: 1.309824109028172
    aero_power_W: 0.1427021772132122
    damping_power_W: 0.002202327319959137
    input_power_W: 0.144916358157988
    rotation_amplitude_deg: 68.43013562364575
    alpha_midstroke_deg: 24.658988152644373
    flip_phase_deg: -19.315694364330696
    flip_duration: 0.14975000000000002
    floquet_multipliers:
    - [0.15146151677988218, 0.11901917293857839]
    - [0.15146151677988218, -0.11901917293857839]
    - [0.021671231903656076, 0.0]
    - [1.513102861934479e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.179632007958468e-05}
  stable: true
  collocation_multipliers:
  - [0.15146151677988218, 0.11901917293857839]
  - [0.15146151677988218, -0.11901917293857839]
  - [0.021671231903656076, 0.0]
  - [1.513102861934479e-08, 0.0]
  arclength: 14.134805951344765
  newton_iterations: 4
- parameter: 10.560298194468773
  frequency_hz: 10.5602981945
  initial_state: [0.698406650335931, -1.1263324164414903, 63.4982987658988, 1.7233113021399769]
  metrics:
    stroke_amplitude_deg: 70.98552786050719
    mean_lift_N: 0.038794680252500074
    mean_lift_gf: 3.955956443076899
    mean_drag_N: 0.023315449482867373
    lift_to_drag: 1.6639044544694337
    lift_coefficient: 1.3097631039985769
    aero_power_W: 0.14372562906109304
    damping_power_W: 0.0022102371907846393
    input_power_W: 0.1459510982052132
    rotation_amplitude_deg: 68.43753442718426
    alpha_midstroke_deg: 24.636002729719216
    flip_phase_deg: -19.320866837015263
    flip_duration: 0.15000000000000002
    floquet_multipliers:
    - [0.057045071090513516, 0.11407465527843531]
    - [0.057045071090513516, -0.11407465527843531]
    - [0.011518940681401196, 0.0]
    - [6.059357950321032e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010436340337852015}
  stable: true
  collocation_multipliers:
  - [0.057045071090513516, 0.11407465527843531]
  - [0.057045071090513516, -0.11407465527843531]
  - [0.011518940681401196, 0.0]
  - [6.059357950321032e-08, 0.0]
  arclength: 14.237753019587503
  newton_iterations: 6
- parameter: 10.57647307948793
  frequency_hz: 10.5764730795
  initial_state: [0.6941569014321239, -1.1265012146059061, 63.79381947555985, 2.974287499684213]
  metrics:
    stroke_amplitude_deg: 71.03426527125893
    mean_lift_N: 0.038963951424866805
    mean_lift_gf: 3.973217298962113
    mean_drag_N: 0.02341049992530286
    lift_to_drag: 1.6643792977164598
    lift_coefficient: 1.3096584283927613
    aero_power_W: 0.144679988805676
    damping_power_W: 0.0022187750657166067
    input_power_W: 0.14690201113516888
    rotation_amplitude_deg: 68.44779904354527
    alpha_midstroke_deg: 24.720678250307564
    flip_phase_deg: -19.334061050202365
    flip_duration: 0.15025
    floquet_multipliers:
    - [0.012688190397876949, 0.05792541713177813]
    - [0.012688190397876949, -0.05792541713177813]
    - [0.0023141075546170235, 0.0]
    - [1.4705641072701523e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.2104964739202733e-05}
  stable: true
  collocation_multipliers:
  - [0.012688190397876949, 0.05792541713177813]
  - [0.012688190397876949, -0.05792541713177813]
  - [0.0023141075546170235, 0.0]
  - [1.4705641072701523e-06, 0.0]
  arclength: 14.34070008783024
  newton_iterations: 5
- parameter: 10.599649243399265
  frequency_hz: 10.5996492434
  initial_state: [0.6879633533354915, -1.1268998607698657, 64.21252710187127, 5.0131674469063485]
  metrics:
    stroke_amplitude_deg: 71.1030593830519
    mean_lift_N: 0.039204409664598455
    mean_lift_gf: 3.997737215521963
    mean_drag_N: 0.023544683159620897
    lift_to_drag: 1.6651066994111847
    lift_coefficient: 1.3094470035597694
    aero_power_W: 0.14605220783939948
    damping_power_W: 0.002231422879206568
    input_power_W: 0.14826913094359562
    rotation_amplitude_deg: 68.46449319974323
    alpha_midstroke_deg: 24.64925091157415
    flip_phase_deg: -19.35814997826338
    flip_duration: 0.1505
    floquet_multipliers:
    - [0.6106786135287703, 0.0]
    - [0.10567356924931792, 0.0]
    - [0.0024389903450679983, 0.0]
    - [7.530553431344815e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.779361973835654e-05}
  stable: true
  collocation_multipliers:
  - [0.6106786135287703, 0.0]
  - [0.10567356924931792, 0.0]
  - [0.0024389903450679983, 0.0]
  - [7.530553431344815e-08, 0.0]
  arclength: 14.474531276545802
  newton_iterations: 6
- parameter: 10.625241560938324
  frequency_hz: 10.6252415609
  initial_state: [0.6816879023096856, -1.127357349817634, 64.67242063462398, 6.583130910676782]
  metrics:
    stroke_amplitude_deg: 71.1851386944425
    mean_lift_N: 0.03947131943244816
    mean_lift_gf: 4.024954437289814
    mean_drag_N: 0.02368020466496131
    lift_to_drag: 1.6668487452244174
    lift_coefficient: 1.308994794353046
    aero_power_W: 0.14748938233169656
    damping_power_W: 0.0022432264515696025
    input_power_W: 0.14973825410658115
    rotation_amplitude_deg: 68.47690176881213
    alpha_midstroke_deg: 24.63758033728792
    flip_phase_deg: -19.387854797753064
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.15988117319932157, 0.06205260412353194]
    - [0.15988117319932157, -0.06205260412353194]
    - [-1.875993532723965e-05, 2.2082700193380346e-06]
    - [-1.875993532723965e-05, -2.2082700193380346e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.7701276461830415e-05}
  stable: true
  collocation_multipliers:
  - [0.15988117319932157, 0.06205260412353194]
  - [0.15988117319932157, -0.06205260412353194]
  - [-1.875993532723965e-05, 2.2082700193380346e-06]
  - [-1.875993532723965e-05, -2.2082700193380346e-06]
  arclength: 14.608362465261363
  newton_iterations: 6
- parameter: 10.645884698540755
  frequency_hz: 10.6458846985
  initial_state: [0.6761648672534872, -1.1280059245783003, 65.03711457961276, 8.596721479363117]
  metrics:
    stroke_amplitude_deg: 71.2457849319417
    mean_lift_N: 0.03968246273600726
    mean_lift_gf: 4.046485062279908
    mean_drag_N: 0.023795748706205565
    lift_to_drag: 1.667628248471908
    lift_coefficient: 1.3086675110746113
    aero_power_W: 0.148699923011739
    damping_power_W: 0.002254622741762165
    input_power_W: 0.15094936769155215
    rotation_amplitude_deg: 68.49108010423357
    alpha_midstroke_deg: 24.70872464661073
    flip_phase_deg: -19.416215861078296
    flip_duration: 0.151
    floquet_multipliers:
    - [0.09683392119331669, 0.10288135142079359]
    - [0.09683392119331669, -0.10288135142079359]
    - [0.00023559113958339866, 0.0]
    - [2.4732895856145596e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.4303303340801865e-05}
  stable: true
  collocation_multipliers:
  - [0.09683392119331669, 0.10288135142079359]
  - [0.09683392119331669, -0.10288135142079359]
  - [0.00023559113958339866, 0.0]
  - [2.4732895856145596e-06, 0.0]
  arclength: 14.742193653976924
  newton_iterations: 5
- parameter: 10.672476944049532
  frequency_hz: 10.672476944
  initial_state: [0.6689746221903023, -1.1291105667140775, 65.50305014685303, 11.363357469589204]
  metrics:
    stroke_amplitude_deg: 71.32199417464406
    mean_lift_N: 0.03995277682489026
    mean_lift_gf: 4.074049428182944
    mean_drag_N: 0.02394210503851813
    lift_to_drag: 1.6687244818537934
    lift_coefficient: 1.308224067833052
    aero_power_W: 0.15025439606896274
    damping_power_W: 0.0022693505913369827
    input_power_W: 0.15250732954039725
    rotation_amplitude_deg: 68.51075322519858
    alpha_midstroke_deg: 24.69485661165875
    flip_phase_deg: -19.454630414368694
    flip_duration: 0.151
    floquet_multipliers:
    - [0.08250854962440082, 0.09729033776122273]
    - [0.08250854962440082, -0.09729033776122273]
    - [-2.717080559229881e-06, 2.647058655247736e-05]
    - [-2.717080559229881e-06, -2.647058655247736e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010764807142019328}
  stable: true
  collocation_multipliers:
  - [0.08250854962440082, 0.09729033776122273]
  - [0.08250854962440082, -0.09729033776122273]
  - [-2.717080559229881e-06, 2.647058655247736e-05]
  - [-2.717080559229881e-06, -2.647058655247736e-05]
  arclength: 14.916174199307154
  newton_iterations: 6
- parameter: 10.700026872288863
  frequency_hz: 10.7000268723
  initial_state: [0.6618243173872626, -1.1302096271506312, 65.9917278059498, 13.606834019186383]
  metrics:
    stroke_amplitude_deg: 71.40705326568956
    mean_lift_N: 0.04023303241463472
    mean_lift_gf: 4.102627545046954
    mean_drag_N: 0.024084219939212087
    lift_to_drag: 1.6705142419468761
    lift_coefficient: 1.307505060588282
    aero_power_W: 0.15182185478269
    damping_power_W: 0.0022833829134226123
    input_power_W: 0.15410852204594377
    rotation_amplitude_deg: 68.52195982819286
    alpha_midstroke_deg: 24.651467471747573
    flip_phase_deg: -19.50294292765965
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.010446235414806559, 0.0852618645089378]
    - [0.010446235414806559, -0.0852618645089378]
    - [0.0006341419155717732, 0.0]
    - [2.393591251614789e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.1311928682183126e-05}
  stable: true
  collocation_multipliers:
  - [0.010446235414806559, 0.0852618645089378]
  - [0.010446235414806559, -0.0852618645089378]
  - [0.0006341419155717732, 0.0]
  - [2.393591251614789e-06, 0.0]
  arclength: 15.090154744637383
  newton_iterations: 5
- parameter: 10.740904673391288
  frequency_hz: 10.7409046734
  initial_state: [0.6506356704761119, -1.1327605595667256, 66.70003612437691, 18.051551584463834]
  metrics:
    stroke_amplitude_deg: 71.52084146242296
    mean_lift_N: 0.0406414335546597
    mean_lift_gf: 4.144272871435168
    mean_drag_N: 0.024300538012727052
    lift_to_drag: 1.672449948777856
    lift_coefficient: 1.3065758734194532
    aero_power_W: 0.15418957153124419
    damping_power_W: 0.00230621474266484
    input_power_W: 0.15649209296591365
    rotation_amplitude_deg: 68.54762762902172
    alpha_midstroke_deg: 24.694018985639417
    flip_phase_deg: -19.57407030222393
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.005210566901815865, 0.09221886713354438]
    - [0.005210566901815865, -0.09221886713354438]
    - [0.0012913784691205151, 0.0]
    - [9.820720056150754e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.3600604512173945e-05}
  stable: true
  collocation_multipliers:
  - [0.005210566901815865, 0.09221886713354438]
  - [0.005210566901815865, -0.09221886713354438]
  - [0.0012913784691205151, 0.0]
  - [9.820720056150754e-07, 0.0]
  arclength: 15.31632945356668
  newton_iterations: 7
- parameter: 10.765254857891263
  frequency_hz: 10.7652548579
  initial_state: [0.644121733470922, -1.1344804476601893, 67.11982025924368, 20.478427899935657]
  metrics:
    stroke_amplitude_deg: 71.58987737871394
    mean_lift_N: 0.040883500766808294
    mean_lift_gf: 4.168956857520998
    mean_drag_N: 0.024422706246422666
    lift_to_drag: 1.6739955168889908
    lift_coefficient: 1.3058965630005956
    aero_power_W: 0.1555683675737658
    damping_power_W: 0.002319157398975117
    input_power_W: 0.1578971353048766
    rotation_amplitude_deg: 68.56226338553974
    alpha_midstroke_deg: 24.61366260529113
    flip_phase_deg: -19.62015111323646
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [-0.02121131100193641, 0.07856907791767069]
    - [-0.02121131100193641, -0.07856907791767069]
    - [0.00937493592255235, 0.0]
    - [1.7846908691054716e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.0864512311254467e-05}
  stable: true
  collocation_multipliers:
  - [-0.02121131100193641, 0.07856907791767069]
  - [-0.02121131100193641, -0.07856907791767069]
  - [0.00937493592255235, 0.0]
  - [1.7846908691054716e-07, 0.0]
  arclength: 15.452034278924259
  newton_iterations: 6
- parameter: 10.791001128074296
  frequency_hz: 10.7910011281
  initial_state: [0.6366238653082574, -1.1370267280954032, 67.59568124088733, 21.95029182276319]
  metrics:
    stroke_amplitude_deg: 71.65028373432139
    mean_lift_N: 0.04113320659289374
    mean_lift_gf: 4.194419765454436
    mean_drag_N: 0.02456090564280682
    lift_to_drag: 1.6747430730405688
    lift_coefficient: 1.3054066869073524
    aero_power_W: 0.15706678091630033
    damping_power_W: 0.0023341097984845155
    input_power_W: 0.15939485061906872
    rotation_amplitude_deg: 68.57827803556309
    alpha_midstroke_deg: 24.626497194970163
    flip_phase_deg: -19.662381938865607
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.09962985991737042, 0.09392439621954501]
    - [0.09962985991737042, -0.09392439621954501]
    - [0.010689523099258367, 0.0]
    - [5.2907281716647226e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.789391998969446e-05}
  stable: true
  collocation_multipliers:
  - [0.09962985991737042, 0.09392439621954501]
  - [0.09962985991737042, -0.09392439621954501]
  - [0.010689523099258367, 0.0]
  - [5.2907281716647226e-08, 0.0]
  arclength: 15.587739104281837
  newton_iterations: 6
- parameter: 10.811496475554948
  frequency_hz: 10.8114964756
  initial_state: [0.631118166931683, -1.138598533683984, 68.00122115577138, 21.094067939114083]
  metrics:
    stroke_amplitude_deg: 71.70680640542825
    mean_lift_N: 0.04133462943178752
    mean_lift_gf: 4.214959178902839
    mean_drag_N: 0.024659962947491593
    lift_to_drag: 1.676183760689392
    lift_coefficient: 1.3047708208995874
    aero_power_W: 0.15821369181640094
    damping_power_W: 0.002344990849046308
    input_power_W: 0.16056832084926215
    rotation_amplitude_deg: 68.58944680968784
    alpha_midstroke_deg: 24.670317364684205
    flip_phase_deg: -19.704120850124777
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.12414087357018935, 0.07593465804131419]
    - [0.12414087357018935, -0.07593465804131419]
    - [0.012923740179035753, 0.0]
    - [3.996111360205488e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.002543816816034e-05}
  stable: true
  collocation_multipliers:
  - [0.12414087357018935, 0.07593465804131419]
  - [0.12414087357018935, -0.07593465804131419]
  - [0.012923740179035753, 0.0]
  - [3.996111360205488e-08, 0.0]
  arclength: 15.723443929639416
  newton_iterations: 5
- parameter: 10.835807045313876
  frequency_hz: 10.8358070453
  initial_state: [0.6236175077416777, -1.1409351191580106, 68.5644775886409, 16.46434965997468]
  metrics:
    stroke_amplitude_deg: 71.75446064371693
    mean_lift_N: 0.0415646861268212
    mean_lift_gf: 4.238418433085835
    mean_drag_N: 0.02479341745193303
    lift_to_drag: 1.6764403780722288
    lift_coefficient: 1.3044178765805263
    aero_power_W: 0.15964560883994428
    damping_power_W: 0.0023599987508795064
    input_power_W: 0.16198086079555563
    rotation_amplitude_deg: 68.60929210670257
    alpha_midstroke_deg: 24.69131622901149
    flip_phase_deg: -19.741744220697665
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.25826659115763906, 0.0]
    - [0.10671652872027364, 0.0]
    - [0.040554902050941866, 0.0]
    - [9.819483555212647e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015277604493897702}
  stable: true
  collocation_multipliers:
  - [0.25826659115763906, 0.0]
  - [0.10671652872027364, 0.0]
  - [0.040554902050941866, 0.0]
  - [9.819483555212647e-09, 0.0]
  arclength: 15.899860202604268
  newton_iterations: 5
- parameter: 10.873228162228669
  frequency_hz: 10.8732281622
  initial_state: [0.6132095652832563, -1.1426735684198581, 69.429234623713, 7.328778894368671]
  metrics:
    stroke_amplitude_deg: 71.84789132524914
    mean_lift_N: 0.04192398623734114
    mean_lift_gf: 4.275056847888029
    mean_drag_N: 0.02497168460891157
    lift_to_drag: 1.6788609536730996
    lift_coefficient: 1.3032570572312718
    aero_power_W: 0.16172131159395736
    damping_power_W: 0.002379848673898118
    input_power_W: 0.16410700841599507
    rotation_amplitude_deg: 68.62724323071068
    alpha_midstroke_deg: 24.646826574409193
    flip_phase_deg: -19.817684484213768
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.2761070829713359, 0.0]
    - [0.09964288072547386, 0.0]
    - [0.05382160520966294, 0.0]
    - [6.4421156945437326e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.5636187607333005e-05}
  stable: true
  collocation_multipliers:
  - [0.2761070829713359, 0.0]
  - [0.09964288072547386, 0.0]
  - [0.05382160520966294, 0.0]
  - [6.4421156945437326e-09, 0.0]
  arclength: 16.129201357458577
  newton_iterations: 9
- parameter: 10.894400304560657
  frequency_hz: 10.8944003046
  initial_state: [0.6071119589055809, -1.143042435877918, 69.94053705971285, 0.6305835971046436]
  metrics:
    stroke_amplitude_deg: 71.89627580153814
    mean_lift_N: 0.042124051015955066
    mean_lift_gf: 4.295457777727875
    mean_drag_N: 0.02507378725236572
    lift_to_drag: 1.6800035268697053
    lift_coefficient: 1.3026365327539218
    aero_power_W: 0.16290191847617747
    damping_power_W: 0.0023914426258542718
    input_power_W: 0.16530846832051305
    rotation_amplitude_deg: 68.63763643096416
    alpha_midstroke_deg: 24.634186750313567
    flip_phase_deg: -19.85975579525491
    flip_duration: 0.151
    floquet_multipliers:
    - [0.12691225793122032, 0.0703698775281536]
    - [0.12691225793122032, -0.0703698775281536]
    - [0.025778446238417567, 0.0]
    - [1.995775636378934e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.138804947377944e-05}
  stable: true
  collocation_multipliers:
  - [0.12691225793122032, 0.0703698775281536]
  - [0.12691225793122032, -0.0703698775281536]
  - [0.025778446238417567, 0.0]
  - [1.995775636378934e-08, 0.0]
  arclength: 16.266806050371162
  newton_iterations: 6
- parameter: 10.91315492258321
  frequency_hz: 10.9131549226
  initial_state: [0.6011988697574207, -1.1427631252083472, 70.42336805550792, -7.148528584183774]
  metrics:
    stroke_amplitude_deg: 71.9266689711016
    mean_lift_N: 0.04229626374021872
    mean_lift_gf: 4.313018588429149
    mean_drag_N: 0.025171853818977193
    lift_to_drag: 1.6802999113371357
    lift_coefficient: 1.3023689685806998
    aero_power_W: 0.16397493229324317
    damping_power_W: 0.002402677987249118
    input_power_W: 0.16637119473361214
    rotation_amplitude_deg: 68.64939062055987
    alpha_midstroke_deg: 24.633862669815933
    flip_phase_deg: -19.88754011590996
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.14441159856900132, 0.04562430594080713]
    - [0.14441159856900132, -0.04562430594080713]
    - [0.021153975741538253, 0.0]
    - [1.9425637000639005e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.856164458286718e-05}
  stable: true
  collocation_multipliers:
  - [0.14441159856900132, 0.04562430594080713]
  - [0.14441159856900132, -0.04562430594080713]
  - [0.021153975741538253, 0.0]
  - [1.9425637000639005e-08, 0.0]
  arclength: 16.404410743283748
  newton_iterations: 5
- parameter: 10.93925239743368
  frequency_hz: 10.9392523974
  initial_state: [0.5934139993515211, -1.1415649971470108, 71.03282585038171, -15.392515759159958]
  metrics:
    stroke_amplitude_deg: 71.97823494330345
    mean_lift_N: 0.04253763053196675
    mean_lift_gf: 4.337631151511142
    mean_drag_N: 0.02529824072066925
    lift_to_drag: 1.6814461923121997
    lift_coefficient: 1.3016918782753182
    aero_power_W: 0.16542281367558173
    damping_power_W: 0.002417158719852878
    input_power_W: 0.1678366779826022
    rotation_amplitude_deg: 68.66710833971071
    alpha_midstroke_deg: 24.62828529524119
    flip_phase_deg: -19.93555578303405
    flip_duration: 0.151
    floquet_multipliers:
    - [0.10934417186121465, 0.08444417522375683]
    - [0.10934417186121465, -0.08444417522375683]
    - [0.01360763466216623, 0.0]
    - [4.1484102341083004e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.962868231185524e-05}
  stable: true
  collocation_multipliers:
  - [0.10934417186121465, 0.08444417522375683]
  - [0.10934417186121465, -0.08444417522375683]
  - [0.01360763466216623, 0.0]
  - [4.1484102341083004e-08, 0.0]
  arclength: 16.58329684407011
  newton_iterations: 5
- parameter: 10.973743206096351
  frequency_hz: 10.9737432061
  initial_state: [0.5832645371599605, -1.1390306831909704, 71.75140265348463, -22.5166159002278]
  metrics:
    stroke_amplitude_deg: 72.04822514821504
    mean_lift_N: 0.04285526562745365
    mean_lift_gf: 4.370020917179021
    mean_drag_N: 0.025457349788475497
    lift_to_drag: 1.6834142588893586
    lift_coefficient: 1.3006504711490507
    aero_power_W: 0.16730272664090162
    damping_power_W: 0.0024357174104913584
    input_power_W: 0.16975819811927714
    rotation_amplitude_deg: 68.68212825075511
    alpha_midstroke_deg: 24.65673033505888
    flip_phase_deg: -20.004523946044515
    flip_duration: 0.151
    floquet_multipliers:
    - [0.0789989812557039, 0.10142205672531124]
    - [0.0789989812557039, -0.10142205672531124]
    - [0.006265066207692849, 0.0]
    - [1.0535462028601173e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011636591400600482}
  stable: true
  collocation_multipliers:
  - [0.0789989812557039, 0.10142205672531124]
  - [0.0789989812557039, -0.10142205672531124]
  - [0.006265066207692849, 0.0]
  - [1.0535462028601173e-07, 0.0]
  arclength: 16.815848775092377
  newton_iterations: 5
- parameter: 11.020520380709794
  frequency_hz: 11.0205203807
  initial_state: [0.5684984511959096, -1.133904375085021, 72.53619411223293, -23.542732092726215]
  metrics:
    stroke_amplitude_deg: 72.11564370712765
    mean_lift_N: 0.043270887059594226
    mean_lift_gf: 4.412402508460507
    mean_drag_N: 0.025684091973055496
    lift_to_drag: 1.6847349365120081
    lift_coefficient: 1.299706217885715
    aero_power_W: 0.16987290601639948
    damping_power_W: 0.0024622971202521732
    input_power_W: 0.1723359710117498
    rotation_amplitude_deg: 68.71204908728829
    alpha_midstroke_deg: 24.607666729744828
    flip_phase_deg: -20.08083231367782
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.3240048055631948, 0.0]
    - [0.08964854001481544, 0.0]
    - [0.05593868363525713, 0.0]
    - [6.56317411087508e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.4556867242264645e-06}
  stable: true
  collocation_multipliers:
  - [0.3240048055631948, 0.0]
  - [0.08964854001481544, 0.0]
  - [0.05593868363525713, 0.0]
  - [6.56317411087508e-09, 0.0]
  arclength: 17.118166285421324
  newton_iterations: 6
- parameter: 11.068717967704805
  frequency_hz: 11.0687179677
  initial_state: [0.5532894977677937, -1.1294071633038425, 73.20801958118979, -18.10517146542896]
  metrics:
    stroke_amplitude_deg: 72.17796940222208
    mean_lift_N: 0.043691456164672196
    mean_lift_gf: 4.455288621973069
    mean_drag_N: 0.02591020799445288
    lift_to_drag: 1.6862642003501518
    lift_coefficient: 1.2986888964641365
    aero_power_W: 0.17246504565015897
    damping_power_W: 0.0024890149180112103
    input_power_W: 0.1749467468014856
    rotation_amplitude_deg: 68.74165998412722
    alpha_midstroke_deg: 24.667243984195085
    flip_phase_deg: -20.158746317539478
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.09390663601612562, 0.09415144851174752]
    - [0.09390663601612562, -0.09415144851174752]
    - [0.013199953352266178, 0.0]
    - [4.388900966301844e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.180567411687085e-05}
  stable: true
  collocation_multipliers:
  - [0.09390663601612562, 0.09415144851174752]
  - [0.09390663601612562, -0.09415144851174752]
  - [0.013199953352266178, 0.0]
  - [4.388900966301844e-08, 0.0]
  arclength: 17.420483795750272
  newton_iterations: 7
- parameter: 11.09479514269567
  frequency_hz: 11.0947951427
  initial_state: [0.545178013172155, -1.1275930276891828, 73.56608944319949, -14.94509298122171]
  metrics:
    stroke_amplitude_deg: 72.21200397221943
    mean_lift_N: 0.04391646310178647
    mean_lift_gf: 4.478232944153862
    mean_drag_N: 0.026025631900161758
    lift_to_drag: 1.6874311936116146
    lift_coefficient: 1.2980235056622984
    aero_power_W: 0.173831851788777
    damping_power_W: 0.0025027406931112323
    input_power_W: 0.176342656043862
    rotation_amplitude_deg: 68.75133093125983
    alpha_midstroke_deg: 24.67259004970846
    flip_phase_deg: -20.204677617748242
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.1291826483431127, 0.06260765704366417]
    - [0.1291826483431127, -0.06260765704366417]
    - [0.017868423910196402, 0.0]
    - [2.974202470517233e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.57266673570805e-05}
  stable: true
  collocation_multipliers:
  - [0.1291826483431127, 0.06260765704366417]
  - [0.1291826483431127, -0.06260765704366417]
  - [0.017868423910196402, 0.0]
  - [2.974202470517233e-08, 0.0]
  arclength: 17.60187430194764
  newton_iterations: 6
- parameter: 11.120163309185017
  frequency_hz: 11.1201633092
  initial_state: [0.5370064529938015, -1.1260847152704254, 73.90598444193392, -11.444171545603735]
  metrics:
    stroke_amplitude_deg: 72.23693274530841
    mean_lift_N: 0.044130601104747376
    mean_lift_gf: 4.500068943497257
    mean_drag_N: 0.02614236599241531
    lift_to_drag: 1.6880874943588118
    lift_coefficient: 1.2975123176335643
    aero_power_W: 0.17517246630662497
    damping_power_W: 0.0025168617641994754
    input_power_W: 0.1776889089944882
    rotation_amplitude_deg: 68.7679664991851
    alpha_midstroke_deg: 24.588591251261693
    flip_phase_deg: -20.2443296227033
    flip_duration: 0.1505
    floquet_multipliers:
    - [0.2516102851281886, 0.0]
    - [0.10183828556630864, 0.0]
    - [0.034372038392792244, 0.0]
    - [1.2015676056357166e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.3584833663982943e-06}
  stable: true
  collocation_multipliers:
  - [0.2516102851281886, 0.0]
  - [0.10183828556630864, 0.0]
  - [0.034372038392792244, 0.0]
  - [1.2015676056357166e-08, 0.0]
  arclength: 17.783264808145006
  newton_iterations: 5
- parameter: 11.154970240173919
  frequency_hz: 11.1549702402
  initial_state: [0.5259814280863443, -1.1247301191938552, 74.36543579659815, -6.463970562195118]
  metrics:
    stroke_amplitude_deg: 72.27087985882703
    mean_lift_N: 0.04442214072081839
    mean_lift_gf: 4.529797710820555
    mean_drag_N: 0.026294899923821342
    lift_to_drag: 1.6893823840179378
    lift_coefficient: 1.296726955079617
    aero_power_W: 0.17696263023680167
    damping_power_W: 0.0025350837557089867
    input_power_W: 0.17951030454833594
    rotation_amplitude_deg: 68.78349745343063
    alpha_midstroke_deg: 24.669007176021715
    flip_phase_deg: -20.2996926734573
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.24191145847777165, 0.0]
    - [0.10232903602855534, 0.0]
    - [0.10048312745606507, 0.0]
    - [4.42011698141391e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.01383458568721e-05}
  stable: true
  collocation_multipliers:
  - [0.24191145847777165, 0.0]
  - [0.10232903602855534, 0.0]
  - [0.10048312745606507, 0.0]
  - [4.42011698141391e-09, 0.0]
  arclength: 18.019072466201585
  newton_iterations: 5
- parameter: 11.201682325110792
  frequency_hz: 11.2016823251
  initial_state: [0.5102688380421162, -1.1241853417430694, 74.9468308868027, 1.8747436601596577]
  metrics:
    stroke_amplitude_deg: 72.28603383596383
    mean_lift_N: 0.04479529894785128
    mean_lift_gf: 4.567849260231708
    mean_drag_N: 0.02651080960911884
    lift_to_drag: 1.6896993946364876
    lift_coefficient: 1.296193122653277
    aero_power_W: 0.17936408511219887
    damping_power_W: 0.002560785620091104
    input_power_W: 0.18189900065545828
    rotation_amplitude_deg: 68.81174933807422
    alpha_midstroke_deg: 24.6747532728394
    flip_phase_deg: -20.35363770379249
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.11964785541003164, 0.07108108661041301]
    - [0.11964785541003164, -0.07108108661041301]
    - [0.01361645713682609, 0.0]
    - [4.206826690267329e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014222220429180543}
  stable: true
  collocation_multipliers:
  - [0.11964785541003164, 0.07108108661041301]
  - [0.11964785541003164, -0.07108108661041301]
  - [0.01361645713682609, 0.0]
  - [4.206826690267329e-08, 0.0]
  arclength: 18.32562242167514
  newton_iterations: 7
- parameter: 11.228182839313051
  frequency_hz: 11.2281828393
  initial_state: [0.5020148049488222, -1.1246515046257128, 75.29524178112203, 5.8878448734118045]
  metrics:
    stroke_amplitude_deg: 72.31297887352362
    mean_lift_N: 0.04501184437849268
    mean_lift_gf: 4.58993074887884
    mean_drag_N: 0.026615985988317895
    lift_to_drag: 1.69115825347402
    lift_coefficient: 1.2953523672986809
    aero_power_W: 0.18067822990251683
    damping_power_W: 0.0025741876732056157
    input_power_W: 0.1832597390932751
    rotation_amplitude_deg: 68.8192982726916
    alpha_midstroke_deg: 24.669886421469982
    flip_phase_deg: -20.40587847996561
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.21476265736760153, 0.0]
    - [0.10501058918126062, 0.0]
    - [0.08915406607572567, 0.0]
    - [5.4258224432643424e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.9951587778425864e-05}
  stable: true
  collocation_multipliers:
  - [0.21476265736760153, 0.0]
  - [0.10501058918126062, 0.0]
  - [0.08915406607572567, 0.0]
  - [5.4258224432643424e-09, 0.0]
  arclength: 18.50955239495927
  newton_iterations: 5
- parameter: 11.263221631947253
  frequency_hz: 11.2632216319
  initial_state: [0.49043980271381193, -1.1262256322433424, 75.71828985022024, 12.696631819318089]
  metrics:
    stroke_amplitude_deg: 72.32061234805455
    mean_lift_N: 0.04528508175457535
    mean_lift_gf: 4.6177932071171455
    mean_drag_N: 0.02676609291819812
    lift_to_drag: 1.6918824085747035
    lift_coefficient: 1.2948464719796198
    aero_power_W: 0.1824036229638278
    damping_power_W: 0.002592357660679309
    input_power_W: 0.1849970779108093
    rotation_amplitude_deg: 68.83972430739072
    alpha_midstroke_deg: 24.593489600590974
    flip_phase_deg: -20.44776002311038
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.13345242590238593, 0.05298973921634464]
    - [0.13345242590238593, -0.05298973921634464]
    - [0.015552613359219473, 0.0]
    - [3.512215310295733e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.93137099553695e-06}
  stable: true
  collocation_multipliers:
  - [0.13345242590238593, 0.05298973921634464]
  - [0.13345242590238593, -0.05298973921634464]
  - [0.015552613359219473, 0.0]
  - [3.512215310295733e-08, 0.0]
  arclength: 18.748661360228642
  newton_iterations: 6
- parameter: 11.296975407702847
  frequency_hz: 11.2969754077
  initial_state: [0.4792826776077515, -1.128710643593232, 76.13271544462958, 19.257331611970777]
  metrics:
    stroke_amplitude_deg: 72.3304181572265
    mean_lift_N: 0.045544212007059645
    mean_lift_gf: 4.644217139090275
    mean_drag_N: 0.026906495774507162
    lift_to_drag: 1.6926846360353986
    lift_coefficient: 1.2941345896914964
    aero_power_W: 0.18405394577080098
    damping_power_W: 0.0026101454753660225
    input_power_W: 0.18666790039911008
    rotation_amplitude_deg: 68.8544737346579
    alpha_midstroke_deg: 24.582193724122856
    flip_phase_deg: -20.49900550386862
    flip_duration: 0.151
    floquet_multipliers:
    - [0.1535320559061487, 0.0]
    - [0.14339748859101586, 0.0]
    - [0.03212751260711135, 0.0]
    - [1.587987180469138e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0406041611514894e-05}
  stable: true
  collocation_multipliers:
  - [0.1535320559061487, 0.0]
  - [0.14339748859101586, 0.0]
  - [0.03212751260711135, 0.0]
  - [1.587987180469138e-08, 0.0]
  arclength: 18.987770325498012
  newton_iterations: 6
- parameter: 11.33146931393215
  frequency_hz: 11.3314693139
  initial_state: [0.46783401723521056, -1.1325399625346366, 76.53364358092347, 26.75102825677767]
  metrics:
    stroke_amplitude_deg: 72.3279480530611
    mean_lift_N: 0.045802269708825394
    mean_lift_gf: 4.670531701327711
    mean_drag_N: 0.02704815462191307
    lift_to_drag: 1.6933602439450222
    lift_coefficient: 1.2936441479509317
    aero_power_W: 0.18568265269452494
    damping_power_W: 0.00262718594626582
    input_power_W: 0.1883197160198031
    rotation_amplitude_deg: 68.86976058284937
    alpha_midstroke_deg: 24.593826174666763
    flip_phase_deg: -20.537666645839543
    flip_duration: 0.151
    floquet_multipliers:
    - [0.11717650076532177, 0.07565491806401507]
    - [0.11717650076532177, -0.07565491806401507]
    - [0.036406178303749696, 0.0]
    - [1.632641646806971e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.245005260788565e-05}
  stable: true
  collocation_multipliers:
  - [0.11717650076532177, 0.07565491806401507]
  - [0.11717650076532177, -0.07565491806401507]
  - [0.036406178303749696, 0.0]
  - [1.632641646806971e-08, 0.0]
  arclength: 19.226879290767382
  newton_iterations: 6
- parameter: 11.365249955317399
  frequency_hz: 11.3652499553
  initial_state: [0.4562410936499278, -1.1376463768749332, 76.96352379173355, 32.42667664735715]
  metrics:
    stroke_amplitude_deg: 72.31418681127843
    mean_lift_N: 0.04604545361522297
    mean_lift_gf: 4.695329558536602
    mean_drag_N: 0.02718889521894092
    lift_to_drag: 1.6935389703935373
    lift_coefficient: 1.2932852668439998
    aero_power_W: 0.1872742441212858
    damping_power_W: 0.0026447636972787626
    input_power_W: 0.1899097873991244
    rotation_amplitude_deg: 68.88800758684636
    alpha_midstroke_deg: 24.62215231115549
    flip_phase_deg: -20.57224696332422
    flip_duration: 0.151
    floquet_multipliers:
    - [0.08245478019642757, 0.09560479577618673]
    - [0.08245478019642757, -0.09560479577618673]
    - [0.0032686982377069787, 0.0]
    - [2.1598082131574929e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.855157581099822e-05}
  stable: true
  collocation_multipliers:
  - [0.08245478019642757, 0.09560479577618673]
  - [0.08245478019642757, -0.09560479577618673]
  - [0.0032686982377069787, 0.0]
  - [2.1598082131574929e-07, 0.0]
  arclength: 19.465988256036752
  newton_iterations: 6
- parameter: 11.400685628445773
  frequency_hz: 11.4006856284
  initial_state: [0.44420985772672156, -1.1429208478407304, 77.61085459209569, 27.689564041596448]
  metrics:
    stroke_amplitude_deg: 72.30127124137817
    mean_lift_N: 0.04629738987243503
    mean_lift_gf: 4.7210199071482135
    mean_drag_N: 0.02732952108751051
    lift_to_drag: 1.6940432188397463
    lift_coefficient: 1.2927521573937135
    aero_power_W: 0.18890435323618365
    damping_power_W: 0.002662686433109635
    input_power_W: 0.1915568842878926
    rotation_amplitude_deg: 68.9035630540531
    alpha_midstroke_deg: 24.671107487708195
    flip_phase_deg: -20.614827306712293
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.03966407198835539, 0.1053758266425013]
    - [0.03966407198835539, -0.1053758266425013]
    - [0.005241920690397783, 0.0]
    - [1.7164874173580293e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.3014964397814026e-05}
  stable: true
  collocation_multipliers:
  - [0.03966407198835539, 0.1053758266425013]
  - [0.03966407198835539, -0.1053758266425013]
  - [0.005241920690397783, 0.0]
  - [1.7164874173580293e-07, 0.0]
  arclength: 19.705097221306122
  newton_iterations: 6
- parameter: 11.440245195025307
  frequency_hz: 11.440245195
  initial_state: [0.4309555189693675, -1.146656230807687, 78.51012564440474, 10.890927722266726]
  metrics:
    stroke_amplitude_deg: 72.28545209402338
    mean_lift_N: 0.0465753934852577
    mean_lift_gf: 4.749368386274385
    mean_drag_N: 0.027479893312196482
    lift_to_drag: 1.6948898948085074
    lift_coefficient: 1.2921015140713878
    aero_power_W: 0.19066704878542542
    damping_power_W: 0.0026815984903900284
    input_power_W: 0.19335519636738102
    rotation_amplitude_deg: 68.91903386364046
    alpha_midstroke_deg: 24.575379390191717
    flip_phase_deg: -20.66027889334156
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.19247111018330737, 0.0]
    - [0.11801562633860578, 0.0]
    - [0.012736279618979288, 0.0]
    - [4.163713958596484e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.387078128029621e-05}
  stable: true
  collocation_multipliers:
  - [0.19247111018330737, 0.0]
  - [0.11801562633860578, 0.0]
  - [0.012736279618979288, 0.0]
  - [4.163713958596484e-08, 0.0]
  arclength: 19.944206186575492
  newton_iterations: 6
- parameter: 11.47423036419649
  frequency_hz: 11.4742303642
  initial_state: [0.41914003018576707, -1.1468297592633416, 79.34563248421279, -9.45967999204316]
  metrics:
    stroke_amplitude_deg: 72.25770426240338
    mean_lift_N: 0.04680358386245234
    mean_lift_gf: 4.772637329001478
    mean_drag_N: 0.027610617399981153
    lift_to_drag: 1.6951299271737506
    lift_coefficient: 1.2917433437477122
    aero_power_W: 0.19215547197366986
    damping_power_W: 0.0026981947669954777
    input_power_W: 0.1948552052098705
    rotation_amplitude_deg: 68.93233239319696
    alpha_midstroke_deg: 24.600860161003048
    flip_phase_deg: -20.691811889526207
    flip_duration: 0.15175000000000002
    floquet_multipliers:
    - [-0.014346612856763023, 0.12044737125227821]
    - [-0.014346612856763023, -0.12044737125227821]
    - [0.016525506069669425, 0.0]
    - [4.614826219863006e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.895448333122048e-06}
  stable: true
  collocation_multipliers:
  - [-0.014346612856763023, 0.12044737125227821]
  - [-0.014346612856763023, -0.12044737125227821]
  - [0.016525506069669425, 0.0]
  - [4.614826219863006e-08, 0.0]
  arclength: 20.183315151844862
  newton_iterations: 6
- parameter: 11.49939718950981
  frequency_hz: 11.4993971895
  initial_state: [0.4102127227750972, -1.1447065040292523, 79.92080330687178, -23.791192155876505]
  metrics:
    stroke_amplitude_deg: 72.23007773434922
    mean_lift_N: 0.04696629211861031
    mean_lift_gf: 4.789228953680442
    mean_drag_N: 0.027707685077516274
    lift_to_drag: 1.6950637336614476
    lift_coefficient: 1.2915538908606994
    aero_power_W: 0.19323464226177045
    damping_power_W: 0.0027103826947342865
    input_power_W: 0.19593769195521854
    rotation_amplitude_deg: 68.94345288227211
    alpha_midstroke_deg: 24.65014423349517
    flip_phase_deg: -20.71101875788514
    flip_duration: 0.15175000000000002
    floquet_multipliers:
    - [0.2006595170632311, 0.0]
    - [0.11010759693293848, 0.0]
    - [0.05076940499447605, 0.0]
    - [1.1043837312639527e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.742516926183243e-05}
  stable: true
  collocation_multipliers:
  - [0.2006595170632311, 0.0]
  - [0.11010759693293848, 0.0]
  - [0.05076940499447605, 0.0]
  - [1.1043837312639527e-08, 0.0]
  arclength: 20.30286963447955
  newton_iterations: 7
- parameter: 11.509061233881628
  frequency_hz: 11.5090612339
  initial_state: [0.40682142450570474, -1.1435925523731252, 80.11413861715843, -27.773354048593685]
  metrics:
    stroke_amplitude_deg: 72.22314755570599
    mean_lift_N: 0.047029583967183236
    mean_lift_gf: 4.795682926094358
    mean_drag_N: 0.027742618293926116
    lift_to_drag: 1.6952107212418284
    lift_coefficient: 1.2913711614744348
    aero_power_W: 0.19365613914281107
    damping_power_W: 0.002715390897734527
    input_power_W: 0.19636208236343894
    rotation_amplitude_deg: 68.95107538015479
    alpha_midstroke_deg: 24.653469010037902
    flip_phase_deg: -20.72443327376284
    flip_duration: 0.15175000000000002
    floquet_multipliers:
    - [0.2535411721400166, 0.0]
    - [0.09828502043307008, 0.0]
    - [0.03476756017755626, 0.0]
    - [1.3993434564894856e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.811355121593843e-05}
  stable: true
  collocation_multipliers:
  - [0.2535411721400166, 0.0]
  - [0.09828502043307008, 0.0]
  - [0.03476756017755626, 0.0]
  - [1.3993434564894856e-08, 0.0]
  arclength: 20.374602324060362
  newton_iterations: 5
- parameter: 11.522231575677266
  frequency_hz: 11.5222315757
  initial_state: [0.4023156370996086, -1.141776963128597, 80.3525520664572, -32.25783238642187]
  metrics:
    stroke_amplitude_deg: 72.21306570613426
    mean_lift_N: 0.04711624436582871
    mean_lift_gf: 4.8045198274465495
    mean_drag_N: 0.027788995943261872
    lift_to_drag: 1.6955000627596697
    lift_coefficient: 1.2911552699906477
    aero_power_W: 0.1942041569440912
    damping_power_W: 0.0027213406562563314
    input_power_W: 0.19692794125059887
    rotation_amplitude_deg: 68.95300570033338
    alpha_midstroke_deg: 24.62294194755553
    flip_phase_deg: -20.7391404385151
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.20824013633472938, 0.0]
    - [0.1073613450896037, 0.0]
    - [0.038793177429647295, 0.0]
    - [1.4542415001159704e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2408854913170369e-05}
  stable: true
  collocation_multipliers:
  - [0.20824013633472938, 0.0]
  - [0.1073613450896037, 0.0]
  - [0.038793177429647295, 0.0]
  - [1.4542415001159704e-08, 0.0]
  arclength: 20.467854820515416
  newton_iterations: 5
- parameter: 11.53869012043103
  frequency_hz: 11.5386901204
  initial_state: [0.39640322339658407, -1.1389457486150159, 80.60485492838082, -35.965590594086564]
  metrics:
    stroke_amplitude_deg: 72.19190843153507
    mean_lift_N: 0.04721867367272354
    mean_lift_gf: 4.814964709939025
    mean_drag_N: 0.0278511313752855
    lift_to_drag: 1.695395172155354
    lift_coefficient: 1.2910298661259951
    aero_power_W: 0.19489768267250904
    damping_power_W: 0.0027295282450707846
    input_power_W: 0.19761689003844152
    rotation_amplitude_deg: 68.96230371083158
    alpha_midstroke_deg: 24.586041387077184
    flip_phase_deg: -20.7518409141962
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.17131668582915624, 0.0]
    - [0.12439753506654455, 0.0]
    - [0.04559461303515922, 0.0]
    - [1.2367957341646026e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.222670560343742e-05}
  stable: true
  collocation_multipliers:
  - [0.17131668582915624, 0.0]
  - [0.12439753506654455, 0.0]
  - [0.04559461303515922, 0.0]
  - [1.2367957341646026e-08, 0.0]
  arclength: 20.589083065906987
  newton_iterations: 4
- parameter: 11.560971112538438
  frequency_hz: 11.5609711125
  initial_state: [0.38870894675458406, -1.1351983544269517, 80.85587372676257, -36.24350194615252]
  metrics:
    stroke_amplitude_deg: 72.17036843666037
    mean_lift_N: 0.047360874479523474
    mean_lift_gf: 4.8294651567582685
    mean_drag_N: 0.02792839501713111
    lift_to_drag: 1.6957964985267717
    lift_coefficient: 1.2907014768230054
    aero_power_W: 0.1958072421095572
    damping_power_W: 0.0027396715096455315
    input_power_W: 0.19855041068238505
    rotation_amplitude_deg: 68.97064855867092
    alpha_midstroke_deg: 24.647219173668873
    flip_phase_deg: -20.774792147921552
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.1418168593007276, 0.021131506582825206]
    - [0.1418168593007276, -0.021131506582825206]
    - [0.031117139930031637, 0.0]
    - [1.9419796115011125e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.761297380503254e-05}
  stable: true
  collocation_multipliers:
  - [0.1418168593007276, 0.021131506582825206]
  - [0.1418168593007276, -0.021131506582825206]
  - [0.031117139930031637, 0.0]
  - [1.9419796115011125e-08, 0.0]
  arclength: 20.74667978491603
  newton_iterations: 5
- parameter: 11.589710155059942
  frequency_hz: 11.5897101551
  initial_state: [0.37851093697362587, -1.1303908077318703, 81.07746310589242, -31.849979054464917]
  metrics:
    stroke_amplitude_deg: 72.13180013096107
    mean_lift_N: 0.04753599248356144
    mean_lift_gf: 4.847322223548454
    mean_drag_N: 0.02803052832476654
    lift_to_drag: 1.6958650201951682
    lift_coefficient: 1.2904359273587696
    aero_power_W: 0.19696438463063443
    damping_power_W: 0.002753073548779318
    input_power_W: 0.19972054677107526
    rotation_amplitude_deg: 68.9812994738005
    alpha_midstroke_deg: 24.664495334993227
    flip_phase_deg: -20.79761947602871
    flip_duration: 0.15225
    floquet_multipliers:
    - [0.17132785442638765, 0.0]
    - [0.11823148542378747, 0.0]
    - [0.03573146404493361, 0.0]
    - [1.6248595747629408e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.54645664226742e-05}
  stable: true
  collocation_multipliers:
  - [0.17132785442638765, 0.0]
  - [0.11823148542378747, 0.0]
  - [0.03573146404493361, 0.0]
  - [1.6248595747629408e-08, 0.0]
  arclength: 20.951555519627785
  newton_iterations: 5
- parameter: 11.627556854328335
  frequency_hz: 11.6275568543
  initial_state: [0.36477657955318415, -1.1249150973228461, 81.33864209758588, -24.741719358629354]
  metrics:
    stroke_amplitude_deg: 72.06779125600062
    mean_lift_N: 0.04775366113968613
    mean_lift_gf: 4.869518249319199
    mean_drag_N: 0.02816590809644908
    lift_to_drag: 1.695441914251879
    lift_coefficient: 1.2902084359219306
    aero_power_W: 0.1984554714713183
    damping_power_W: 0.0027711141617441644
    input_power_W: 0.20121153053672522
    rotation_amplitude_deg: 68.99438694010628
    alpha_midstroke_deg: 24.61404714059345
    flip_phase_deg: -20.822941094590437
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.09289209495774488, 0.07865790573166852]
    - [0.09289209495774488, -0.07865790573166852]
    - [0.003854884140277575, 0.0]
    - [2.2916646504576571e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.482223457621008e-05}
  stable: true
  collocation_multipliers:
  - [0.09289209495774488, 0.07865790573166852]
  - [0.09289209495774488, -0.07865790573166852]
  - [0.003854884140277575, 0.0]
  - [2.2916646504576571e-07, 0.0]
  arclength: 21.217893974753068
  newton_iterations: 5
- parameter: 11.652911474728391
  frequency_hz: 11.6529114747
  initial_state: [0.35605808813704887, -1.1223421045609892, 81.52838152507951, -20.135274225416115]
  metrics:
    stroke_amplitude_deg: 72.03605949060095
    mean_lift_N: 0.047905029698144246
    mean_lift_gf: 4.884953546638683
    mean_drag_N: 0.028246026232301404
    lift_to_drag: 1.6959918292280465
    lift_coefficient: 1.2898074893503564
    aero_power_W: 0.19942054394598932
    damping_power_W: 0.00278215074664808
    input_power_W: 0.20221268564195977
    rotation_amplitude_deg: 69.00132537120992
    alpha_midstroke_deg: 24.634715289462612
    flip_phase_deg: -20.849396621522803
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.1998971948772931, 0.0]
    - [0.11060887460150978, 0.0]
    - [0.017624971356650313, 0.0]
    - [3.405893853911223e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.940812338577078e-05}
  stable: true
  collocation_multipliers:
  - [0.1998971948772931, 0.0]
  - [0.11060887460150978, 0.0]
  - [0.017624971356650313, 0.0]
  - [3.405893853911223e-08, 0.0]
  arclength: 21.391013970584503
  newton_iterations: 5
- parameter: 11.683865514290664
  frequency_hz: 11.6838655143
  initial_state: [0.34463352370569544, -1.119603913597709, 81.71807541635069, -13.185080855786467]
  metrics:
    stroke_amplitude_deg: 71.97036983541031
    mean_lift_N: 0.04806818965330965
    mean_lift_gf: 4.901591231797775
    mean_drag_N: 0.028355187767004113
    lift_to_drag: 1.6952167641522313
    lift_coefficient: 1.2897031764639042
    aero_power_W: 0.20059069899789866
    damping_power_W: 0.0027972693432375497
    input_power_W: 0.20336422703876278
    rotation_amplitude_deg: 69.015867149997
    alpha_midstroke_deg: 24.656602918809988
    flip_phase_deg: -20.866504140524658
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.2811283878823895, 0.0]
    - [0.0938830426115604, 0.0]
    - [0.013729945192217553, 0.0]
    - [3.797949985491823e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011674276601710032}
  stable: true
  collocation_multipliers:
  - [0.2811283878823895, 0.0]
  - [0.0938830426115604, 0.0]
  - [0.013729945192217553, 0.0]
  - [3.797949985491823e-08, 0.0]
  arclength: 21.616069965165366
  newton_iterations: 5
- parameter: 11.727075864392754
  frequency_hz: 11.7270758644
  initial_state: [0.3291999013525633, -1.1177934402866532, 81.99158452799175, -3.2739654194536363]
  metrics:
    stroke_amplitude_deg: 71.88612645912886
    mean_lift_N: 0.04829827494120836
    mean_lift_gf: 4.925053401641576
    mean_drag_N: 0.028494327522809636
    lift_to_drag: 1.6950136795664232
    lift_coefficient: 1.289361078371896
    aero_power_W: 0.2021540157690637
    damping_power_W: 0.002816829610745425
    input_power_W: 0.20494589395910506
    rotation_amplitude_deg: 69.02936621492476
    alpha_midstroke_deg: 24.609725603044314
    flip_phase_deg: -20.896283727163862
    flip_duration: 0.15325
    floquet_multipliers:
    - [0.2581494793174308, 0.0]
    - [0.09438984543722935, 0.0]
    - [0.023630332644453286, 0.0]
    - [2.37284121740265e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012174638009110179}
  stable: true
  collocation_multipliers:
  - [0.2581494793174308, 0.0]
  - [0.09438984543722935, 0.0]
  - [0.023630332644453286, 0.0]
  - [2.37284121740265e-08, 0.0]
  arclength: 21.90864275812049
  newton_iterations: 6
- parameter: 11.770189505655514
  frequency_hz: 11.7701895057
  initial_state: [0.3137660976350672, -1.118258481508126, 82.25242677606114, 7.53562506846777]
  metrics:
    stroke_amplitude_deg: 71.79532484323943
    mean_lift_N: 0.048515991776261244
    mean_lift_gf: 4.947254340295743
    mean_drag_N: 0.028626957004210828
    lift_to_drag: 1.6947659427834008
    lift_coefficient: 1.288956451948727
    aero_power_W: 0.2036604222611063
    damping_power_W: 0.002836482202946296
    input_power_W: 0.20647076907351983
    rotation_amplitude_deg: 69.04576080101863
    alpha_midstroke_deg: 24.573925985341383
    flip_phase_deg: -20.93028242362372
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.31911446527910803, 0.0]
    - [0.08971764601488762, 0.0]
    - [0.024076116906441743, 0.0]
    - [2.1398995078426546e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012658155268203164}
  stable: true
  collocation_multipliers:
  - [0.31911446527910803, 0.0]
  - [0.08971764601488762, 0.0]
  - [0.024076116906441743, 0.0]
  - [2.1398995078426546e-08, 0.0]
  arclength: 22.201215551075613
  newton_iterations: 5
- parameter: 11.832560997916497
  frequency_hz: 11.8325609979
  initial_state: [0.2918511978692111, -1.1229357770540236, 82.63543350129798, 23.911545736783832]
  metrics:
    stroke_amplitude_deg: 71.66603187094263
    mean_lift_N: 0.04882321278241184
    mean_lift_gf: 4.978582164389658
    mean_drag_N: 0.028802696821325482
    lift_to_drag: 1.695091716073725
    lift_coefficient: 1.2881151999316136
    aero_power_W: 0.20573551325539688
    damping_power_W: 0.0028637639350692096
    input_power_W: 0.20860979125445112
    rotation_amplitude_deg: 69.06454651087313
    alpha_midstroke_deg: 24.619052215562817
    flip_phase_deg: -20.988673883056414
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.28985937969961056, 0.0]
    - [0.09288177425289021, 0.0]
    - [0.003608718023291806, 0.0]
    - [1.5390582518791463e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.040062559768594e-05}
  stable: true
  collocation_multipliers:
  - [0.28985937969961056, 0.0]
  - [0.09288177425289021, 0.0]
  - [0.003608718023291806, 0.0]
  - [1.5390582518791463e-07, 0.0]
  arclength: 22.581560181917272
  newton_iterations: 8
- parameter: 11.864108028479727
  frequency_hz: 11.8641080285
  initial_state: [0.28035492049811866, -1.12764597328958, 82.8001934250243, 33.62263623928419]
  metrics:
    stroke_amplitude_deg: 71.58269741560092
    mean_lift_N: 0.048958094126458095
    mean_lift_gf: 4.99233623372488
    mean_drag_N: 0.0288927112773323
    lift_to_drag: 1.6944790558602936
    lift_coefficient: 1.2878069655043716
    aero_power_W: 0.20674598335544428
    damping_power_W: 0.0028787521945191547
    input_power_W: 0.20961895698599134
    rotation_amplitude_deg: 69.07687230744163
    alpha_midstroke_deg: 24.656718420528453
    flip_phase_deg: -21.016099424470884
    flip_duration: 0.15375000000000003
    floquet_multipliers:
    - [0.13820345287946972, 0.019837145156622858]
    - [0.13820345287946972, -0.019837145156622858]
    - [0.003955124513795122, 0.0]
    - [2.0891264346867242e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.7566991340773705e-05}
  stable: true
  collocation_multipliers:
  - [0.13820345287946972, 0.019837145156622858]
  - [0.13820345287946972, -0.019837145156622858]
  - [0.003955124513795122, 0.0]
  - [2.0891264346867242e-07, 0.0]
  arclength: 22.809766960422266
  newton_iterations: 5
- parameter: 11.906680722670876
  frequency_hz: 11.9066807227
  initial_state: [0.26507994084946823, -1.136447703405729, 83.03595531908393, 46.55008600439536]
  metrics:
    stroke_amplitude_deg: 71.47025879477478
    mean_lift_N: 0.04913523955217808
    mean_lift_gf: 5.010400039991034
    mean_drag_N: 0.02900419833552725
    lift_to_drag: 1.6940733539251907
    lift_coefficient: 1.2872814859126676
    aero_power_W: 0.20804807466925762
    damping_power_W: 0.0028983690887052914
    input_power_W: 0.21094151586198703
    rotation_amplitude_deg: 69.08904519621474
    alpha_midstroke_deg: 24.635925593426812
    flip_phase_deg: -21.05801228545275
    flip_duration: 0.15375000000000003
    floquet_multipliers:
    - [0.12474603025502326, 0.038896335988264634]
    - [0.12474603025502326, -0.038896335988264634]
    - [0.0009176771331390092, 0.0]
    - [1.0625463322794302e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.3361432460280743e-05}
  stable: true
  collocation_multipliers:
  - [0.12474603025502326, 0.038896335988264634]
  - [0.12474603025502326, -0.038896335988264634]
  - [0.0009176771331390092, 0.0]
  - [1.0625463322794302e-06, 0.0]
  arclength: 23.10643577247876
  newton_iterations: 6
- parameter: 11.949077395942192
  frequency_hz: 11.9490773959
  initial_state: [0.2498505955071181, -1.1464293457924986, 83.62610544180312, 40.55482655390892]
  metrics:
    stroke_amplitude_deg: 71.35392326414201
    mean_lift_N: 0.04929917269190645
    mean_lift_gf: 5.027116568033574
    mean_drag_N: 0.029106875983872633
    lift_to_drag: 1.693729437649779
    lift_coefficient: 1.286612422263614
    aero_power_W: 0.20929153611952972
    damping_power_W: 0.002918251348200191
    input_power_W: 0.21220903162331425
    rotation_amplitude_deg: 69.10434020794976
    alpha_midstroke_deg: 24.626125791349615
    flip_phase_deg: -21.109464550482368
    flip_duration: 0.15375000000000003
    floquet_multipliers:
    - [0.0809125554696283, 0.04853644361340356]
    - [0.0809125554696283, -0.04853644361340356]
    - [0.00010944195116068313, 0.0]
    - [1.7910275628180405e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.561791926927589e-06}
  stable: true
  collocation_multipliers:
  - [0.0809125554696283, 0.04853644361340356]
  - [0.0809125554696283, -0.04853644361340356]
  - [0.00010944195116068313, 0.0]
  - [1.7910275628180405e-05, 0.0]
  arclength: 23.403104584535257
  newton_iterations: 6
- parameter: 11.992973812435968
  frequency_hz: 11.9929738124
  initial_state: [0.2338589832509036, -1.1523567792083107, 84.652380566012, 7.392594769918305]
  metrics:
    stroke_amplitude_deg: 71.22653618590837
    mean_lift_N: 0.04945192992465451
    mean_lift_gf: 5.042693470721858
    mean_drag_N: 0.02920168410168727
    lift_to_drag: 1.6934615740808314
    lift_coefficient: 1.2857555160603693
    aero_power_W: 0.21051697007472064
    damping_power_W: 0.002939625144037677
    input_power_W: 0.21346456482506437
    rotation_amplitude_deg: 69.11656995108213
    alpha_midstroke_deg: 24.673603862278313
    flip_phase_deg: -21.17701275227848
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.306898985161562, 0.0]
    - [0.09757803622429756, 0.0]
    - [0.00361429463466543, 0.0]
    - [1.6528441101141824e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.7334563291960966e-05}
  stable: true
  collocation_multipliers:
  - [0.306898985161562, 0.0]
  - [0.09757803622429756, 0.0]
  - [0.00361429463466543, 0.0]
  - [1.6528441101141824e-07, 0.0]
  arclength: 23.699773396591752
  newton_iterations: 7
- parameter: 12.01509663646769
  frequency_hz: 12.0150966365
  initial_state: [0.22554085682929173, -1.1518009477347728, 85.23976836069477, -16.358929795670175]
  metrics:
    stroke_amplitude_deg: 71.15573436371093
    mean_lift_N: 0.049512251121359596
    mean_lift_gf: 5.0488445209484984
    mean_drag_N: 0.029243914840209162
    lift_to_drag: 1.6930787615781975
    lift_coefficient: 1.2851413485399943
    aero_power_W: 0.2111248524167168
    damping_power_W: 0.0029524441260894733
    input_power_W: 0.21406762270904034
    rotation_amplitude_deg: 69.12824683233303
    alpha_midstroke_deg: 24.65376375697909
    flip_phase_deg: -21.228999778372366
    flip_duration: 0.153
    floquet_multipliers:
    - [0.25567296483036495, 0.0]
    - [0.10060197453193112, 0.0]
    - [0.013725794017466493, 0.0]
    - [5.301877903425198e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.5190550740521065e-05}
  stable: true
  collocation_multipliers:
  - [0.25567296483036495, 0.0]
  - [0.10060197453193112, 0.0]
  - [0.013725794017466493, 0.0]
  - [5.301877903425198e-08, 0.0]
  arclength: 23.87777468382565
  newton_iterations: 5
- parameter: 12.045188999795267
  frequency_hz: 12.0451889998
  initial_state: [0.21436801247244278, -1.1470408054210692, 85.8816518596433, -41.5408888227523]
  metrics:
    stroke_amplitude_deg: 71.06707384093365
    mean_lift_N: 0.04959983911612474
    mean_lift_gf: 5.057776010780923
    mean_drag_N: 0.02929422475964063
    lift_to_drag: 1.693161007778559
    lift_coefficient: 1.2841883727762178
    aero_power_W: 0.211919880329988
    damping_power_W: 0.0029684132401486436
    input_power_W: 0.21489181650687472
    rotation_amplitude_deg: 69.13652642221507
    alpha_midstroke_deg: 24.599714537535114
    flip_phase_deg: -21.30283860075767
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.16481622779294708, 0.0]
    - [0.09209893037528405, 0.0]
    - [0.010160497819123215, 0.0]
    - [1.26426139717811e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6394001388040286e-05}
  stable: true
  collocation_multipliers:
  - [0.16481622779294708, 0.0]
  - [0.09209893037528405, 0.0]
  - [0.010160497819123215, 0.0]
  - [1.26426139717811e-07, 0.0]
  arclength: 24.109176357229714
  newton_iterations: 6
- parameter: 12.073436071684798
  frequency_hz: 12.0734360717
  initial_state: [0.20367854386531561, -1.1390090105100235, 86.24015454887775, -54.089063552395594]
  metrics:
    stroke_amplitude_deg: 70.98231352022277
    mean_lift_N: 0.04966293074567265
    mean_lift_gf: 5.064209566536243
    mean_drag_N: 0.029329998186512402
    lift_to_drag: 1.6932469763503253
    lift_coefficient: 1.2828705692150786
    aero_power_W: 0.2126678583751535
    damping_power_W: 0.0029861985217555886
    input_power_W: 0.21565262635462862
    rotation_amplitude_deg: 69.15163082702377
    alpha_midstroke_deg: 24.651673941935204
    flip_phase_deg: -21.40773088579351
    flip_duration: 0.15175000000000002
    floquet_multipliers:
    - [0.4073264366197966, 0.0]
    - [0.0986177915199659, 0.0]
    - [0.0763823161406609, 0.0]
    - [6.6231831295520155e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.633549076860153e-06}
  stable: true
  collocation_multipliers:
  - [0.4073264366197966, 0.0]
  - [0.0986177915199659, 0.0]
  - [0.0763823161406609, 0.0]
  - [6.6231831295520155e-09, 0.0]
  arclength: 24.34057803063378
  newton_iterations: 6
- parameter: 12.097932386603983
  frequency_hz: 12.0979323866
  initial_state: [0.19415983497356623, -1.1304738176854197, 86.26343692810431, -50.959479098883264]
  metrics:
    stroke_amplitude_deg: 70.91309423585847
    mean_lift_N: 0.04968969460245837
    mean_lift_gf: 5.066938720404865
    mean_drag_N: 0.029334952599493383
    lift_to_drag: 1.693873355817746
    lift_coefficient: 1.2808660688124642
    aero_power_W: 0.21332842921202527
    damping_power_W: 0.0030057633130518863
    input_power_W: 0.21633301019264997
    rotation_amplitude_deg: 69.16827676822618
    alpha_midstroke_deg: 24.592501801908877
    flip_phase_deg: -21.570343994213303
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.1926217174505776, 0.0]
    - [0.1058900948169246, 0.05716336714770914]
    - [0.1058900948169246, -0.05716336714770914]
    - [7.733489635767509e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.465335253894858e-06}
  stable: true
  collocation_multipliers:
  - [0.1926217174505776, 0.0]
  - [0.1058900948169246, 0.05716336714770914]
  - [0.1058900948169246, -0.05716336714770914]
  - [7.733489635767509e-09, 0.0]
  arclength: 24.571979704037844
  newton_iterations: 6
- parameter: 12.110563483816321
  frequency_hz: 12.1105634838
  initial_state: [0.18841253565368718, -1.1232599959216354, 86.16818647517462, -45.04640633192957]
  metrics:
    stroke_amplitude_deg: 70.9042943383558
    mean_lift_N: 0.049611312360116386
    mean_lift_gf: 5.0589459560722965
    mean_drag_N: 0.029242101730792815
    lift_to_drag: 1.696571361964526
    lift_coefficient: 1.2764961438639315
    aero_power_W: 0.2138151860991539
    damping_power_W: 0.003032251623344517
    input_power_W: 0.21685044272286202
    rotation_amplitude_deg: 69.19159486435784
    alpha_midstroke_deg: 24.680338505421783
    flip_phase_deg: -21.939084073918853
    flip_duration: 0.148
    floquet_multipliers:
    - [0.45916868148967904, 0.0]
    - [0.20210648281854418, 0.0]
    - [0.10325911366796124, 0.0]
    - [2.0799569557653064e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3857478573147846e-05}
  stable: true
  collocation_multipliers:
  - [0.45916868148967904, 0.0]
  - [0.20210648281854418, 0.0]
  - [0.10325911366796124, 0.0]
  - [2.0799569557653064e-09, 0.0]
  arclength: 24.80338137744191
  newton_iterations: 8
- parameter: 12.10743734592989
  frequency_hz: 12.1074373459
  initial_state: [0.1891471748345252, -1.1224057600973831, 86.1237878941615, -44.236832568599155]
  metrics:
    stroke_amplitude_deg: 70.92776068843199
    mean_lift_N: 0.04955441616671008
    mean_lift_gf: 5.053144158984983
    mean_drag_N: 0.02918755251412288
    lift_to_drag: 1.6977927883035877
    lift_coefficient: 1.2748467379548019
    aero_power_W: 0.21382056543551733
    damping_power_W: 0.0030390320583958
    input_power_W: 0.21686117000247096
    rotation_amplitude_deg: 69.19850790661599
    alpha_midstroke_deg: 24.669634388028772
    flip_phase_deg: -22.083219205529115
    flip_duration: 0.14700000000000002
    floquet_multipliers:
    - [1.751138668938257, 0.0]
    - [0.17137553474194542, 0.0]
    - [0.10024911284106813, 0.0]
    - [7.513815440313025e-10, 0.0]
    stable: false
    periodicity_residual: 0.0005398651872944178
  verification: {status: verified, energy_balance_error: 7.2512223272027275e-06}
  stable: false
  collocation_multipliers:
  - [7.333342780287565, 0.0]
  - [0.16466175537757277, 0.0]
  - [0.08104241369238854, 0.0]
  - [2.1632893396842229e-10, 0.0]
  arclength: 24.838091628452517
  newton_iterations: 6
- parameter: 12.100332969561096
  frequency_hz: 12.1003329696
  initial_state: [0.19135170012501254, -1.1222793731633576, 86.07039296224298, -44.12068753672125]
  metrics:
    stroke_amplitude_deg: 70.9637193510064
    mean_lift_N: 0.049479957629637604
    mean_lift_gf: 5.04555150124024
    mean_drag_N: 0.029120478596305257
    lift_to_drag: 1.69914644314656
    lift_coefficient: 1.2731351496500953
    aero_power_W: 0.21373450036117464
    damping_power_W: 0.0030444183847313363
    input_power_W: 0.2167760033713475
    rotation_amplitude_deg: 69.20924972876489
    alpha_midstroke_deg: 24.67743281540518
    flip_phase_deg: -22.237766946364033
    flip_duration: 0.14625
    floquet_multipliers:
    - [1.654334727966533, 0.0]
    - [0.17777865932459402, 0.0]
    - [0.1514137652368278, 0.0]
    - [4.72630575766805e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.3448788210559639e-05}
  stable: false
  collocation_multipliers:
  - [1.654334727966533, 0.0]
  - [0.17777865932459402, 0.0]
  - [0.1514137652368278, 0.0]
  - [4.72630575766805e-10, 0.0]
  arclength: 24.85544675395782
  newton_iterations: 6
- parameter: 12.09652156808281
  frequency_hz: 12.0965215681
  initial_state: [0.1925177120835002, -1.1218979109541443, 86.02734891143949, -43.786680180639834]
  metrics:
    stroke_amplitude_deg: 70.97949848996042
    mean_lift_N: 0.04942910287773586
    mean_lift_gf: 5.040365759738123
    mean_drag_N: 0.029075623995322722
    lift_to_drag: 1.7000186439915208
    lift_coefficient: 1.2720624655097512
    aero_power_W: 0.2136770971973906
    damping_power_W: 0.003047807825356864
    input_power_W: 0.2167208863317161
    rotation_amplitude_deg: 69.21204284681991
    alpha_midstroke_deg: 24.61106895464678
    flip_phase_deg: -22.343463481122814
    flip_duration: 0.14575000000000002
    floquet_multipliers:
    - [1.6657767121117204, 0.0]
    - [0.17083301653246816, 0.0]
    - [0.07214299062019892, 0.0]
    - [1.080615601777797e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.8543164433163407e-05}
  stable: false
  collocation_multipliers:
  - [1.6657767121117204, 0.0]
  - [0.17083301653246816, 0.0]
  - [0.07214299062019892, 0.0]
  - [1.080615601777797e-09, 0.0]
  arclength: 24.872801879463125
  newton_iterations: 5
- parameter: 12.099856872311662
  frequency_hz: 12.0998568723
  initial_state: [0.19130396375417144, -1.1213420416051734, 86.03675334369758, -43.20941696583266]
  metrics:
    stroke_amplitude_deg: 70.96945212786082
    mean_lift_N: 0.049440890490721506
    mean_lift_gf: 5.0415677617455
    mean_drag_N: 0.029081546610102198
    lift_to_drag: 1.7000777556152047
    lift_coefficient: 1.2720245231841194
    aero_power_W: 0.21375191531753657
    damping_power_W: 0.0030489888763683935
    input_power_W: 0.21680429866327872
    rotation_amplitude_deg: 69.21227952497226
    alpha_midstroke_deg: 24.6776056940361
    flip_phase_deg: -22.344990683859173
    flip_duration: 0.14550000000000002
    floquet_multipliers:
    - [0.8010029986824367, 0.0]
    - [0.17364659753247522, 0.0]
    - [0.0791202036893778, 0.0]
    - [2.1099810068722646e-09, 0.0]
    stable: true
    periodicity_residual: 0.0003045677729615425
  verification: {status: verified, energy_balance_error: 1.565683611756907e-05}
  stable: true
  collocation_multipliers:
  - [0.14472433299877333, 0.05264821955156434]
  - [0.14472433299877333, -0.05264821955156434]
  - [0.06703544633551119, 0.0]
  - [1.4700933358905203e-08, 0.0]
  arclength: 24.89536354262002
  newton_iterations: 5
- parameter: 12.102853400843811
  frequency_hz: 12.1028534008
  initial_state: [0.19020602256906594, -1.1205234207952393, 86.03161200681298, -42.37221779364516]
  metrics:
    stroke_amplitude_deg: 70.95972082949197
    mean_lift_N: 0.0494411691357566
    mean_lift_gf: 5.041596175631495
    mean_drag_N: 0.02908022855068188
    lift_to_drag: 1.700164393467165
    lift_coefficient: 1.271750628908131
    aero_power_W: 0.21382898001408535
    damping_power_W: 0.003051272409337125
    input_power_W: 0.2168805455646151
    rotation_amplitude_deg: 69.21713013300224
    alpha_midstroke_deg: 24.672162880780082
    flip_phase_deg: -22.371052986771208
    flip_duration: 0.14550000000000002
    floquet_multipliers:
    - [0.5599323844969593, 0.0]
    - [0.17244985023627243, 0.0]
    - [0.0685821941034583, 0.0]
    - [3.5333968640152198e-09, 0.0]
    stable: true
    periodicity_residual: 0.0014202912314504683
  verification: {status: verified, energy_balance_error: 1.3516251163920665e-06}
  stable: true
  collocation_multipliers:
  - [1.1429634942375744, 0.0]
  - [0.17016504009338726, 0.0]
  - [0.07328555806538253, 0.0]
  - [1.6900316098201638e-09, 0.0]
  arclength: 24.924693704723985
  newton_iterations: 6
- parameter: 12.104878642017628
  frequency_hz: 12.104878642
  initial_state: [0.18941292713443617, -1.1196862887495331, 86.01619147623578, -41.57687125774973]
  metrics:
    stroke_amplitude_deg: 70.94973915871157
    mean_lift_N: 0.04943141759122774
    mean_lift_gf: 5.040601794825729
    mean_drag_N: 0.029071555923853874
    lift_to_drag: 1.7003361540297928
    lift_coefficient: 1.271432037751877
    aero_power_W: 0.2138691563624272
    damping_power_W: 0.0030532735210176774
    input_power_W: 0.21692383827044673
    rotation_amplitude_deg: 69.21895665061955
    alpha_midstroke_deg: 24.65616168651595
    flip_phase_deg: -22.408302416219684
    flip_duration: 0.14550000000000002
    floquet_multipliers:
    - [0.3396602788345876, 0.0]
    - [0.16848486899202403, 0.0]
    - [0.04416732296819079, 0.0]
    - [9.329186910970526e-09, 0.0]
    stable: true
    periodicity_residual: 0.0007885785513754408
  verification: {status: verified, energy_balance_error: 6.492541405665921e-06}
  stable: true
  collocation_multipliers:
  - [0.411208910125482, 0.0]
  - [0.1695675022764833, 0.0]
  - [0.03714797316150884, 0.0]
  - [8.496011703425407e-09, 0.0]
  arclength: 24.95402386682795
  newton_iterations: 4
- parameter: 12.10834404348239
  frequency_hz: 12.1083440435
  initial_state: [0.188085403904117, -1.118480715375184, 85.99019950310529, -40.350376681789214]
  metrics:
    stroke_amplitude_deg: 70.92772590553103
    mean_lift_N: 0.04942396814909718
    mean_lift_gf: 5.039842163133912
    mean_drag_N: 0.029067545913014487
    lift_to_drag: 1.700314443365804
    lift_coefficient: 1.271301636731359
    aero_power_W: 0.21391742728209162
    damping_power_W: 0.0030551151452846243
    input_power_W: 0.2169725363634584
    rotation_amplitude_deg: 69.21809859405091
    alpha_midstroke_deg: 24.684324490754907
    flip_phase_deg: -22.437367752691497
    flip_duration: 0.14550000000000002
    floquet_multipliers:
    - [0.20619616528630716, 0.0]
    - [0.16344538464633815, 0.0]
    - [0.00882246235610529, 0.0]
    - [8.247377357381929e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.7947858983707534e-08}
  stable: true
  collocation_multipliers:
  - [0.20619616528630716, 0.0]
  - [0.16344538464633815, 0.0]
  - [0.00882246235610529, 0.0]
  - [8.247377357381929e-08, 0.0]
  arclength: 24.992153077563103
  newton_iterations: 4
- parameter: 12.114933166490296
  frequency_hz: 12.1149331665
  initial_state: [0.18572155595542195, -1.1173139843964033, 85.99911586156308, -38.986709829841516]
  metrics:
    stroke_amplitude_deg: 70.90620109585348
    mean_lift_N: 0.0494421393007024
    mean_lift_gf: 5.041695104923944
    mean_drag_N: 0.029078654775255695
    lift_to_drag: 1.7002897720968468
    lift_coefficient: 1.27115743996738
    aero_power_W: 0.21406805730466028
    damping_power_W: 0.0030579364067986245
    input_power_W: 0.21712929124766736
    rotation_amplitude_deg: 69.22098943353431
    alpha_midstroke_deg: 24.6378009568907
    flip_phase_deg: -22.448329618150904
    flip_duration: 0.14575000000000002
    floquet_multipliers:
    - [0.2280843487711557, 0.0]
    - [0.15728346597170312, 0.0]
    - [0.006543977074093463, 0.0]
    - [1.0124833064698845e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5186970811320698e-05}
  stable: true
  collocation_multipliers:
  - [0.2280843487711557, 0.0]
  - [0.15728346597170312, 0.0]
  - [0.006543977074093463, 0.0]
  - [1.0124833064698845e-07, 0.0]
  arclength: 25.041721051518802
  newton_iterations: 4
- parameter: 12.122923382383156
  frequency_hz: 12.1229233824
  initial_state: [0.1828294606775536, -1.115493953149411, 85.98022870102317, -36.947370597499514]
  metrics:
    stroke_amplitude_deg: 70.86500471016892
    mean_lift_N: 0.049451350568354646
    mean_lift_gf: 5.042634392820652
    mean_drag_N: 0.02908848924389424
    lift_to_drag: 1.7000315882247006
    lift_coefficient: 1.2711955586032049
    aero_power_W: 0.21420082999567763
    damping_power_W: 0.0030605786906110054
    input_power_W: 0.2172625197790224
    rotation_amplitude_deg: 69.22061495213183
    alpha_midstroke_deg: 24.64731177254042
    flip_phase_deg: -22.46504723174693
    flip_duration: 0.14575000000000002
    floquet_multipliers:
    - [0.1821143054102164, 0.0]
    - [0.15252104705554498, 0.0]
    - [0.0006496231033322521, 0.0]
    - [1.3502799393860717e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.114056188251641e-06}
  stable: true
  collocation_multipliers:
  - [0.1821143054102164, 0.0]
  - [0.15252104705554498, 0.0]
  - [0.0006496231033322521, 0.0]
  - [1.3502799393860717e-06, 0.0]
  arclength: 25.106159417661214
  newton_iterations: 4
- parameter: 12.13434767124316
  frequency_hz: 12.1343476712
  initial_state: [0.17875552001583947, -1.113363463669543, 85.9718364883937, -34.28979638227005]
  metrics:
    stroke_amplitude_deg: 70.81332306285685
    mean_lift_N: 0.04947471907791384
    mean_lift_gf: 5.045017317627716
    mean_drag_N: 0.0291100334711799
    lift_to_drag: 1.699576165959953
    lift_coefficient: 1.2712562168354853
    aero_power_W: 0.21441303533252357
    damping_power_W: 0.003064303251361995
    input_power_W: 0.21747373960588728
    rotation_amplitude_deg: 69.22628727469585
    alpha_midstroke_deg: 24.619980240931614
    flip_phase_deg: -22.474428733954294
    flip_duration: 0.14625
    floquet_multipliers:
    - [0.22007957099984524, 0.0]
    - [0.13593723101912217, 0.0]
    - [0.02861469199258091, 0.0]
    - [2.976601845714848e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.6549023366219838e-05}
  stable: true
  collocation_multipliers:
  - [0.22007957099984524, 0.0]
  - [0.13593723101912217, 0.0]
  - [0.02861469199258091, 0.0]
  - [2.976601845714848e-08, 0.0]
  arclength: 25.18992929364635
  newton_iterations: 5
- parameter: 12.149875300114946
  frequency_hz: 12.1498753001
  initial_state: [0.17320633645422898, -1.1107790304916665, 85.95880001110375, -30.60024531634703]
  metrics:
    stroke_amplitude_deg: 70.74035706780411
    mean_lift_N: 0.04950751316755099
    mean_lift_gf: 5.048361384117001
    mean_drag_N: 0.0291401277563197
    lift_to_drag: 1.6989463320665834
    lift_coefficient: 1.2714683277866607
    aero_power_W: 0.2146810855809706
    damping_power_W: 0.0030687454883401863
    input_power_W: 0.21774493980528314
    rotation_amplitude_deg: 69.22735286912801
    alpha_midstroke_deg: 24.68609837617094
    flip_phase_deg: -22.47732206936123
    flip_duration: 0.14650000000000002
    floquet_multipliers:
    - [0.20520886249370834, 0.0]
    - [0.13090944158961945, 0.0]
    - [0.08661959229030414, 0.0]
    - [1.1160086275918535e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.246327300195723e-05}
  stable: true
  collocation_multipliers:
  - [0.20520886249370834, 0.0]
  - [0.13090944158961945, 0.0]
  - [0.08661959229030414, 0.0]
  - [1.1160086275918535e-08, 0.0]
  arclength: 25.298830132427028
  newton_iterations: 5
- parameter: 12.170627963085133
  frequency_hz: 12.1706279631
  initial_state: [0.16584576727124126, -1.108035216201338, 85.9618347407165, -25.773172394082174]
  metrics:
    stroke_amplitude_deg: 70.65404530759609
    mean_lift_N: 0.049557501299069724
    mean_lift_gf: 5.053458754933613
    mean_drag_N: 0.02917917225041247
    lift_to_drag: 1.6983861253421675
    lift_coefficient: 1.2715163041847326
    aero_power_W: 0.21506870259115995
    damping_power_W: 0.0030755826887276447
    input_power_W: 0.21814105290900881
    rotation_amplitude_deg: 69.2333656381133
    alpha_midstroke_deg: 24.658271277889416
    flip_phase_deg: -22.48566912204357
    flip_duration: 0.14700000000000002
    floquet_multipliers:
    - [0.22514454880141455, 0.0]
    - [0.12310907551900098, 0.0]
    - [0.04584135698578714, 0.0]
    - [2.0461873537838284e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.4817801764866111e-05}
  stable: true
  collocation_multipliers:
  - [0.22514454880141455, 0.0]
  - [0.12310907551900098, 0.0]
  - [0.04584135698578714, 0.0]
  - [2.0461873537838284e-08, 0.0]
  arclength: 25.440401222841906
  newton_iterations: 6
- parameter: 12.1914495339801
  frequency_hz: 12.191449534
  initial_state: [0.15849312322820072, -1.10562851778217, 85.9462432568763, -20.62453594460892]
  metrics:
    stroke_amplitude_deg: 70.55455419184092
    mean_lift_N: 0.04960295766491376
    mean_lift_gf: 5.058094014257036
    mean_drag_N: 0.029220740145979755
    lift_to_drag: 1.6975257100644738
    lift_coefficient: 1.2719186909772895
    aero_power_W: 0.21539131391275407
    damping_power_W: 0.0030806360880190646
    input_power_W: 0.21847686175369033
    rotation_amplitude_deg: 69.23365089935423
    alpha_midstroke_deg: 24.634762473917338
    flip_phase_deg: -22.476464750840503
    flip_duration: 0.14775000000000002
    floquet_multipliers:
    - [0.18852509206430818, 0.0]
    - [0.13567093972524613, 0.0]
    - [0.05362672142014892, 0.0]
    - [1.9800481612655013e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.2481799114873893e-05}
  stable: true
  collocation_multipliers:
  - [0.18852509206430818, 0.0]
  - [0.13567093972524613, 0.0]
  - [0.05362672142014892, 0.0]
  - [1.9800481612655013e-08, 0.0]
  arclength: 25.581972313256784
  newton_iterations: 5
- parameter: 12.218943627017048
  frequency_hz: 12.218943627
  initial_state: [0.14875562039059764, -1.10327819992404, 85.91656032736142, -13.447428583231657]
  metrics:
    stroke_amplitude_deg: 70.41742752336653
    mean_lift_N: 0.0496574828099072
    mean_lift_gf: 5.063654031693514
    mean_drag_N: 0.02927960397396293
    lift_to_drag: 1.695975220637049
    lift_coefficient: 1.2725347151326156
    aero_power_W: 0.21580733171381736
    damping_power_W: 0.00308772313972586
    input_power_W: 0.2188835210596179
    rotation_amplitude_deg: 69.23928357628351
    alpha_midstroke_deg: 24.669004680044164
    flip_phase_deg: -22.456393030936812
    flip_duration: 0.14875
    floquet_multipliers:
    - [0.21001527045789892, 0.0]
    - [0.12332160136885296, 0.0]
    - [0.10405522489665171, 0.0]
    - [1.0147545982942715e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.269375177030512e-05}
  stable: true
  collocation_multipliers:
  - [0.21001527045789892, 0.0]
  - [0.12332160136885296, 0.0]
  - [0.10405522489665171, 0.0]
  - [1.0147545982942715e-08, 0.0]
  arclength: 25.766014730796126
  newton_iterations: 5
- parameter: 12.255952604914828
  frequency_hz: 12.2559526049
  initial_state: [0.13587176260707176, -1.1018106619710388, 85.89692252640003, -3.633717021896058]
  metrics:
    stroke_amplitude_deg: 70.2447955436301
    mean_lift_N: 0.0497349516110058
    mean_lift_gf: 5.071553650941534
    mean_drag_N: 0.02934938302784158
    lift_to_drag: 1.6945825254256945
    lift_coefficient: 1.2730686387467518
    aero_power_W: 0.21634325592674591
    damping_power_W: 0.003097025265671862
    input_power_W: 0.21944669289629554
    rotation_amplitude_deg: 69.2386823883216
    alpha_midstroke_deg: 24.69686283240042
    flip_phase_deg: -22.438890209778005
    flip_duration: 0.14975000000000002
    floquet_multipliers:
    - [0.1985419377503548, 0.0]
    - [0.12723864239085117, 0.0]
    - [0.08090004467200029, 0.0]
    - [1.448907406120109e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.921759172187812e-05}
  stable: true
  collocation_multipliers:
  - [0.1985419377503548, 0.0]
  - [0.12723864239085117, 0.0]
  - [0.08090004467200029, 0.0]
  - [1.448907406120109e-08, 0.0]
  arclength: 26.00526987359727
  newton_iterations: 6
- parameter: 12.293463335277918
  frequency_hz: 12.2934633353
  initial_state: [0.12275836550590924, -1.1020586536380674, 85.84127233319717, 7.284651012172841]
  metrics:
    stroke_amplitude_deg: 70.04691677158075
    mean_lift_N: 0.049798359399220865
    mean_lift_gf: 5.0780194459087316
    mean_drag_N: 0.029425143495427464
    lift_to_drag: 1.6923743942645277
    lift_coefficient: 1.2740927898925882
    aero_power_W: 0.21679242339934202
    damping_power_W: 0.003105217959593427
    input_power_W: 0.21989676945617107
    rotation_amplitude_deg: 69.24049602481621
    alpha_midstroke_deg: 24.660478127531338
    flip_phase_deg: -22.395348466789194
    flip_duration: 0.151
    floquet_multipliers:
    - [0.1467410113783585, 0.044570993974425564]
    - [0.1467410113783585, -0.044570993974425564]
    - [0.011392530364653153, 0.0]
    - [1.1279713061055334e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.965054905234997e-06}
  stable: true
  collocation_multipliers:
  - [0.1467410113783585, 0.044570993974425564]
  - [0.1467410113783585, -0.044570993974425564]
  - [0.011392530364653153, 0.0]
  - [1.1279713061055334e-07, 0.0]
  arclength: 26.244525016398416
  newton_iterations: 6
- parameter: 12.331940391976383
  frequency_hz: 12.331940392
  initial_state: [0.10935125310653379, -1.104517678650452, 85.78823351588434, 19.081649565107202]
  metrics:
    stroke_amplitude_deg: 69.847802937889
    mean_lift_N: 0.04985613658527179
    mean_lift_gf: 5.083911079244369
    mean_drag_N: 0.029497051060688437
    lift_to_drag: 1.6902074882908038
    lift_coefficient: 1.2748610689108117
    aero_power_W: 0.2172397444583365
    damping_power_W: 0.003114844076413006
    input_power_W: 0.220341024245334
    rotation_amplitude_deg: 69.24678799642278
    alpha_midstroke_deg: 24.64890953469276
    flip_phase_deg: -22.362340774303796
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.15533137764242178, 0.011663138697792222]
    - [0.15533137764242178, -0.011663138697792222]
    - [0.04061343171227728, 0.0]
    - [3.294939534356697e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.156043552015008e-05}
  stable: true
  collocation_multipliers:
  - [0.15533137764242178, 0.011663138697792222]
  - [0.15533137764242178, -0.011663138697792222]
  - [0.04061343171227728, 0.0]
  - [3.294939534356697e-08, 0.0]
  arclength: 26.48378015919956
  newton_iterations: 5
- parameter: 12.38325895728092
  frequency_hz: 12.3832589573
  initial_state: [0.09184891512606923, -1.110992691285243, 85.7223985722955, 35.41987581775485]
  metrics:
    stroke_amplitude_deg: 69.58219629931402
    mean_lift_N: 0.049930002770265665
    mean_lift_gf: 5.091443333887277
    mean_drag_N: 0.029584135272966786
    lift_to_drag: 1.6877289908787838
    lift_coefficient: 1.275874583347878
    aero_power_W: 0.21774422344739375
    damping_power_W: 0.003126149302798805
    input_power_W: 0.22087393318462936
    rotation_amplitude_deg: 69.24748854740035
    alpha_midstroke_deg: 24.698847243648768
    flip_phase_deg: -22.313145896992225
    flip_duration: 0.15425
    floquet_multipliers:
    - [0.15406563620892547, 0.020510473540425952]
    - [0.15406563620892547, -0.020510473540425952]
    - [0.03649213281302871, 0.0]
    - [3.7154301771980617e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.611975838648618e-05}
  stable: true
  collocation_multipliers:
  - [0.15406563620892547, 0.020510473540425952]
  - [0.15406563620892547, -0.020510473540425952]
  - [0.03649213281302871, 0.0]
  - [3.7154301771980617e-08, 0.0]
  arclength: 26.79481184484105
  newton_iterations: 6
- parameter: 12.435253313219842
  frequency_hz: 12.4352533132
  initial_state: [0.0741767926808371, -1.1218584548163526, 85.63147062674444, 53.43716957266857]
  metrics:
    stroke_amplitude_deg: 69.29797684208836
    mean_lift_N: 0.049984028676406084
    mean_lift_gf: 5.096952443128498
    mean_drag_N: 0.029668726262511547
    lift_to_drag: 1.6847379369826303
    lift_coefficient: 1.2770074885663332
    aero_power_W: 0.2181510514730119
    damping_power_W: 0.003137572733021024
    input_power_W: 0.22129213638733852
    rotation_amplitude_deg: 69.24933368262926
    alpha_midstroke_deg: 24.691675247832585
    flip_phase_deg: -22.25537585916149
    flip_duration: 0.15600000000000003
    floquet_multipliers:
    - [0.24677788727039304, 0.0]
    - [0.13983340091880192, 0.0]
    - [0.1116363644904337, 0.0]
    - [9.36852431197254e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5871243158225266e-05}
  stable: true
  collocation_multipliers:
  - [0.24677788727039304, 0.0]
  - [0.13983340091880192, 0.0]
  - [0.1116363644904337, 0.0]
  - [9.36852431197254e-09, 0.0]
  arclength: 27.105843530482538
  newton_iterations: 6
- parameter: 12.487198675493229
  frequency_hz: 12.4871986755
  initial_state: [0.056435211096766524, -1.1377523028755503, 85.53274632855276, 71.99279041331073]
  metrics:
    stroke_amplitude_deg: 68.99340851118959
    mean_lift_N: 0.050010635216968954
    mean_lift_gf: 5.099665555206819
    mean_drag_N: 0.029748323360518126
    lift_to_drag: 1.6811244993841536
    lift_coefficient: 1.2782908983442691
    aero_power_W: 0.21843526268013708
    damping_power_W: 0.0031492455466626233
    input_power_W: 0.22156633135743198
    rotation_amplitude_deg: 69.25077539594109
    alpha_midstroke_deg: 24.72563978522924
    flip_phase_deg: -22.19016987591017
    flip_duration: 0.15775
    floquet_multipliers:
    - [0.1670539994677335, 0.0]
    - [0.1417006628714324, 0.0]
    - [0.035375217965091584, 0.0]
    - [4.819292875374161e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.203804818340762e-05}
  stable: true
  collocation_multipliers:
  - [0.1670539994677335, 0.0]
  - [0.1417006628714324, 0.0]
  - [0.035375217965091584, 0.0]
  - [4.819292875374161e-08, 0.0]
  arclength: 27.416875216124026
  newton_iterations: 6
- parameter: 12.53933700718136
  frequency_hz: 12.5393370072
  initial_state: [0.03923672213881473, -1.1536735988714062, 86.11781662515867, 54.963313758973435]
  metrics:
    stroke_amplitude_deg: 68.71881896107097
    mean_lift_N: 0.050047981618565954
    mean_lift_gf: 5.103473828327304
    mean_drag_N: 0.02980561909741248
    lift_to_drag: 1.6791458501498053
    lift_coefficient: 1.278788186815484
    aero_power_W: 0.21870495297507475
    damping_power_W: 0.003161041202999377
    input_power_W: 0.22189639131643632
    rotation_amplitude_deg: 69.24956258105082
    alpha_midstroke_deg: 24.68938686189563
    flip_phase_deg: -22.15905769311638
    flip_duration: 0.15925000000000003
    floquet_multipliers:
    - [0.13964723344080338, 0.03995584575117504]
    - [0.13964723344080338, -0.03995584575117504]
    - [0.003917575255248205, 0.0]
    - [5.233427904289168e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013698797975873197}
  stable: true
  collocation_multipliers:
  - [0.13964723344080338, 0.03995584575117504]
  - [0.13964723344080338, -0.03995584575117504]
  - [0.003917575255248205, 0.0]
  - [5.233427904289168e-07, 0.0]
  arclength: 27.727906901765515
  newton_iterations: 6
- parameter: 12.592834233259085
  frequency_hz: 12.5928342333
  initial_state: [0.020756061455143773, -1.1601445178641268, 87.3346958748044, -11.647674023407525]
  metrics:
    stroke_amplitude_deg: 68.37370470874876
    mean_lift_N: 0.050025324895289644
    mean_lift_gf: 5.101163485521523
    mean_drag_N: 0.02987401388561883
    lift_to_drag: 1.674543135945034
    lift_coefficient: 1.2801984350131892
    aero_power_W: 0.21876863025698784
    damping_power_W: 0.0031739048879747276
    input_power_W: 0.22191666840654095
    rotation_amplitude_deg: 69.25539409017246
    alpha_midstroke_deg: 24.727065525124626
    flip_phase_deg: -22.085779845191546
    flip_duration: 0.16075
    floquet_multipliers:
    - [0.19163855275206934, 0.0]
    - [0.1284834492781707, 0.0]
    - [0.014759923273137963, 0.0]
    - [1.0605729160702453e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011656059279976718}
  stable: true
  collocation_multipliers:
  - [0.19163855275206934, 0.0]
  - [0.1284834492781707, 0.0]
  - [0.014759923273137963, 0.0]
  - [1.0605729160702453e-07, 0.0]
  arclength: 28.038938587407003
  newton_iterations: 7
- parameter: 12.622067081525493
  frequency_hz: 12.6220670815
  initial_state: [0.010934215064431665, -1.1560914964217648, 87.93794245378682, -47.41216274633026]
  metrics:
    stroke_amplitude_deg: 68.21278582206278
    mean_lift_N: 0.05002534683423603
    mean_lift_gf: 5.101165722671456
    mean_drag_N: 0.02989517581704976
    lift_to_drag: 1.6733585090911447
    lift_coefficient: 1.2802952625798583
    aero_power_W: 0.21882351788748425
    damping_power_W: 0.0031810555370448464
    input_power_W: 0.22200864767150666
    rotation_amplitude_deg: 69.25415182911274
    alpha_midstroke_deg: 24.70269973557389
    flip_phase_deg: -22.07775886564115
    flip_duration: 0.16125
    floquet_multipliers:
    - [0.29617766354230435, 0.0]
    - [0.22715417994908021, 0.0]
    - [0.10983875989873179, 0.0]
    - [6.651133668284377e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.835174899850436e-05}
  stable: true
  collocation_multipliers:
  - [0.29617766354230435, 0.0]
  - [0.22715417994908021, 0.0]
  - [0.10983875989873179, 0.0]
  - [6.651133668284377e-09, 0.0]
  arclength: 28.225557598791895
  newton_iterations: 6
- parameter: 12.653798086614394
  frequency_hz: 12.6537980866
  initial_state: [-1.9805166523798495e-05, -1.1461738086765259, 88.34209958367335, -76.32491305444348]
  metrics:
    stroke_amplitude_deg: 68.01601033092504
    mean_lift_N: 0.05000305577127401
    mean_lift_gf: 5.098892666840767
    mean_drag_N: 0.02991954012733307
    lift_to_drag: 1.6712508132968793
    lift_coefficient: 1.2806929213425764
    aero_power_W: 0.21880906631315344
    damping_power_W: 0.0031894707688853046
    input_power_W: 0.22199625380325114
    rotation_amplitude_deg: 69.25403124688282
    alpha_midstroke_deg: 24.69135067034603
    flip_phase_deg: -22.057406854399172
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [0.3081322903345852, 0.0]
    - [0.1764724522638447, 0.0]
    - [0.10988799977045592, 0.0]
    - [8.453606655652989e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0285213144342439e-05}
  stable: true
  collocation_multipliers:
  - [0.3081322903345852, 0.0]
  - [0.1764724522638447, 0.0]
  - [0.10988799977045592, 0.0]
  - [8.453606655652989e-09, 0.0]
  arclength: 28.412176610176786
  newton_iterations: 7
- parameter: 12.671737693529478
  frequency_hz: 12.6717376935
  initial_state: [-0.006306647570945677, -1.1387418870127068, 88.37038724562389, -83.04485249683206]
  metrics:
    stroke_amplitude_deg: 67.89873054823737
    mean_lift_N: 0.04998133799507016
    mean_lift_gf: 5.096678069990278
    mean_drag_N: 0.029931866758612473
    lift_to_drag: 1.6698369800369612
    lift_coefficient: 1.2809282121299685
    aero_power_W: 0.21877868665368402
    damping_power_W: 0.0031948253635558956
    input_power_W: 0.22195409284173584
    rotation_amplitude_deg: 69.2580442453452
    alpha_midstroke_deg: 24.661374664777384
    flip_phase_deg: -22.04726159512594
    flip_duration: 0.162
    floquet_multipliers:
    - [0.10878818503960538, 0.041837536986766795]
    - [0.10878818503960538, -0.041837536986766795]
    - [-2.4154818802537582e-05, 5.719063299543941e-05]
    - [-2.4154818802537582e-05, -5.719063299543941e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.749185588538136e-05}
  stable: true
  collocation_multipliers:
  - [0.10878818503960538, 0.041837536986766795]
  - [0.10878818503960538, -0.041837536986766795]
  - [-2.4154818802537582e-05, 5.719063299543941e-05]
  - [-2.4154818802537582e-05, -5.719063299543941e-05]
  arclength: 28.52414801700772
  newton_iterations: 6
- parameter: 12.689673666770082
  frequency_hz: 12.6896736668
  initial_state: [-0.012311947817152152, -1.131901452510328, 88.282817272977, -81.96188865467828]
  metrics:
    stroke_amplitude_deg: 67.80089258851515
    mean_lift_N: 0.049973878274813116
    mean_lift_gf: 5.095917390221239
    mean_drag_N: 0.02993608916841615
    lift_to_drag: 1.6693522655436799
    lift_coefficient: 1.280807599272017
    aero_power_W: 0.21877312333084029
    damping_power_W: 0.0031996245942724293
    input_power_W: 0.2219827967814702
    rotation_amplitude_deg: 69.25663241943191
    alpha_midstroke_deg: 24.679204926809753
    flip_phase_deg: -22.053495327248193
    flip_duration: 0.162
    floquet_multipliers:
    - [0.25231950564053635, 0.0]
    - [0.11025827129508939, 0.0]
    - [0.021929211156826466, 0.0]
    - [8.810356539923693e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.526862668273217e-05}
  stable: true
  collocation_multipliers:
  - [0.25231950564053635, 0.0]
  - [0.11025827129508939, 0.0]
  - [0.021929211156826466, 0.0]
  - [8.810356539923693e-08, 0.0]
  arclength: 28.636119423838657
  newton_iterations: 5
- parameter: 12.71121006778859
  frequency_hz: 12.7112100678
  initial_state: [-0.019611319261986882, -1.1234490251955283, 88.11259848557904, -78.4134568939152]
  metrics:
    stroke_amplitude_deg: 67.67094381154466
    mean_lift_N: 0.04995140142856363
    mean_lift_gf: 5.093625389767518
    mean_drag_N: 0.02994268903243734
    lift_to_drag: 1.6682336504396973
    lift_coefficient: 1.280801976320993
    aero_power_W: 0.218732969279493
    damping_power_W: 0.003206010102968777
    input_power_W: 0.2219563346588239
    rotation_amplitude_deg: 69.25695439584658
    alpha_midstroke_deg: 24.71331579074969
    flip_phase_deg: -22.05523320039513
    flip_duration: 0.162
    floquet_multipliers:
    - [0.11009311401409594, 0.03909569774000941]
    - [0.11009311401409594, -0.03909569774000941]
    - [-5.343744528268855e-05, 3.0020315704783016e-05]
    - [-5.343744528268855e-05, -3.0020315704783016e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.819230025030929e-05}
  stable: true
  collocation_multipliers:
  - [0.11009311401409594, 0.03909569774000941]
  - [0.11009311401409594, -0.03909569774000941]
  - [-5.343744528268855e-05, 3.0020315704783016e-05]
  - [-5.343744528268855e-05, -3.0020315704783016e-05]
  arclength: 28.781682252718873
  newton_iterations: 5
- parameter: 12.740791003820414
  frequency_hz: 12.7407910038
  initial_state: [-0.02971905246423056, -1.1120821299706976, 87.85905885469036, -72.86879602817584]
  metrics:
    stroke_amplitude_deg: 67.48890716403109
    mean_lift_N: 0.04990730986352278
    mean_lift_gf: 5.089129301394745
    mean_drag_N: 0.029944694184061427
    lift_to_drag: 1.666649509150332
    lift_coefficient: 1.2806166885016912
    aero_power_W: 0.21865000261985906
    damping_power_W: 0.0032159602805103375
    input_power_W: 0.22188768931990768
    rotation_amplitude_deg: 69.26003135155968
    alpha_midstroke_deg: 24.684115188874788
    flip_phase_deg: -22.071941804702767
    flip_duration: 0.16175
    floquet_multipliers:
    - [0.16984342566552535, 0.0]
    - [0.11416246749621173, 0.0]
    - [0.00042608830399603866, 0.0]
    - [6.483533250800935e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.791629091669932e-05}
  stable: true
  collocation_multipliers:
  - [0.16984342566552535, 0.0]
  - [0.11416246749621173, 0.0]
  - [0.00042608830399603866, 0.0]
  - [6.483533250800935e-06, 0.0]
  arclength: 28.970913930263155
  newton_iterations: 6
- parameter: 12.766327473769413
  frequency_hz: 12.7663274738
  initial_state: [-0.03872512291304899, -1.1019438682092202, 87.58991316032214, -67.11402753396241]
  metrics:
    stroke_amplitude_deg: 67.31565405415209
    mean_lift_N: 0.04983960546909773
    mean_lift_gf: 5.082225374526238
    mean_drag_N: 0.029939453533567053
    lift_to_drag: 1.6646798650890315
    lift_coefficient: 1.2803333740817544
    aero_power_W: 0.21852767139941284
    damping_power_W: 0.0032270207895895046
    input_power_W: 0.22174554373205685
    rotation_amplitude_deg: 69.2649514401605
    alpha_midstroke_deg: 24.72409672177787
    flip_phase_deg: -22.10330922549066
    flip_duration: 0.16125
    floquet_multipliers:
    - [0.11311819825755631, 0.009709898441967128]
    - [0.11311819825755631, -0.009709898441967128]
    - [0.00019552694944317158, 0.0]
    - [2.4765266623753136e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.125655375763868e-05}
  stable: true
  collocation_multipliers:
  - [0.11311819825755631, 0.009709898441967128]
  - [0.11311819825755631, -0.009709898441967128]
  - [0.00019552694944317158, 0.0]
  - [2.4765266623753136e-05, 0.0]
  arclength: 29.160145607807436
  newton_iterations: 6
- parameter: 12.791718982322417
  frequency_hz: 12.7917189823
  initial_state: [-0.04748950556604481, -1.0928217061169352, 87.3398647504866, -61.00603994719246]
  metrics:
    stroke_amplitude_deg: 67.15612718622637
    mean_lift_N: 0.04977128098877451
    mean_lift_gf: 5.075258216493349
    mean_drag_N: 0.029920158562690716
    lift_to_drag: 1.6634698270228212
    lift_coefficient: 1.2795647985396592
    aero_power_W: 0.21841275682456687
    damping_power_W: 0.0032388886837546966
    input_power_W: 0.22164143485647853
    rotation_amplitude_deg: 69.26973338059314
    alpha_midstroke_deg: 24.75574502108907
    flip_phase_deg: -22.1649890187631
    flip_duration: 0.16075
    floquet_multipliers:
    - [0.23203469034593976, 0.0]
    - [0.09375572105524574, 0.0]
    - [0.01008426559933502, 0.0]
    - [3.020733888026248e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.606833487455009e-05}
  stable: true
  collocation_multipliers:
  - [0.23203469034593976, 0.0]
  - [0.09375572105524574, 0.0]
  - [0.01008426559933502, 0.0]
  - [3.020733888026248e-07, 0.0]
  arclength: 29.349377285351718
  newton_iterations: 6
- parameter: 12.814535922489672
  frequency_hz: 12.8145359225
  initial_state: [-0.055410327584490694, -1.0849871699720017, 87.10467432468764, -54.785936456401906]
  metrics:
    stroke_amplitude_deg: 67.01603528667036
    mean_lift_N: 0.04969338138146758
    mean_lift_gf: 5.067314667237801
    mean_drag_N: 0.029886098497643232
    lift_to_drag: 1.6627590712580405
    lift_coefficient: 1.278344456560815
    aero_power_W: 0.21830554270681135
    damping_power_W: 0.003251993144196216
    input_power_W: 0.22154977101588952
    rotation_amplitude_deg: 69.27527791255055
    alpha_midstroke_deg: 24.756626306183033
    flip_phase_deg: -22.260870412856207
    flip_duration: 0.15975
    floquet_multipliers:
    - [0.22431590680622804, 0.0]
    - [0.07320466478902492, 0.0]
    - [0.01453713951884923, 0.0]
    - [2.9251638812779896e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.5047813782175176e-05}
  stable: true
  collocation_multipliers:
  - [0.22431590680622804, 0.0]
  - [0.07320466478902492, 0.0]
  - [0.01453713951884923, 0.0]
  - [2.9251638812779896e-07, 0.0]
  arclength: 29.538608962896
  newton_iterations: 5
- parameter: 13.060537103297237
  frequency_hz: 13.0605371033
  initial_state: [-0.1309562111001, -1.0635278548269764, 84.27488572756576, 31.935898906359707]
  metrics:
    stroke_amplitude_deg: 65.14131018546266
    mean_lift_N: 0.048548814786328776
    mean_lift_gf: 4.950601355848202
    mean_drag_N: 0.029428027973726033
    lift_to_drag: 1.6497474730442077
    lift_coefficient: 1.2724951919468717
    aero_power_W: 0.21495481179838655
    damping_power_W: 0.0033352737808319288
    input_power_W: 0.2182974698376408
    rotation_amplitude_deg: 69.30663830259442
    alpha_midstroke_deg: 24.80868233699641
    flip_phase_deg: -23.22409328734849
    flip_duration: 0.16375
    floquet_multipliers:
    - [0.16861969118378597, 0.0461398792947324]
    - [0.16861969118378597, -0.0461398792947324]
    - [0.10508865690272058, 0.0]
    - [4.041309567233744e-08, 0.0]
    stable: true
    periodicity_residual: 0.0011724478143885976
  verification: {status: verified, energy_balance_error: 3.382658730688973e-05}
  stable: true
  collocation_multipliers:
  - [0.16965864914798207, 0.04676271706755386]
  - [0.16965864914798207, -0.04676271706755386]
  - [0.09471836571669098, 0.0]
  - [4.489718142912777e-08, 0.0]
  arclength: 29.784610143703567
  newton_iterations: 4
- parameter: 13.12270272744764
  frequency_hz: 13.1227027274
  initial_state: [-0.14832850045709406, -1.0746404691969298, 83.63434396308757, 52.92640703061561]
  metrics:
    stroke_amplitude_deg: 64.62402756148713
    mean_lift_N: 0.04835291251313601
    mean_lift_gf: 4.930624883434813
    mean_drag_N: 0.02943623703338393
    lift_to_drag: 1.6426322582705966
    lift_coefficient: 1.2755591026253121
    aero_power_W: 0.2137082541371075
    damping_power_W: 0.0033364003368466563
    input_power_W: 0.2170280645235899
    rotation_amplitude_deg: 69.294618430686
    alpha_midstroke_deg: 24.8236834103484
    flip_phase_deg: -23.057561480540112
    flip_duration: 0.1675
    floquet_multipliers:
    - [0.1694477539469315, 0.025606810083287614]
    - [0.1694477539469315, -0.025606810083287614]
    - [0.028766052625190212, 0.0]
    - [1.7596100353071427e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.644149801867103e-05}
  stable: true
  collocation_multipliers:
  - [0.1694477539469315, 0.025606810083287614]
  - [0.1694477539469315, -0.025606810083287614]
  - [0.028766052625190212, 0.0]
  - [1.7596100353071427e-07, 0.0]
  arclength: 30.104411678753404
  newton_iterations: 7
- parameter: 13.157450407849948
  frequency_hz: 13.1574504078
  initial_state: [-0.15782136828704968, -1.083232881441796, 83.29346560140891, 65.1069933042848]
  metrics:
    stroke_amplitude_deg: 64.34465010377181
    mean_lift_N: 0.04823962807742262
    mean_lift_gf: 4.919073085857312
    mean_drag_N: 0.029430944340773136
    lift_to_drag: 1.639078499108581
    lift_coefficient: 1.2768743155882163
    aero_power_W: 0.21299858560009763
    damping_power_W: 0.0033378984568333825
    input_power_W: 0.21632347244851027
    rotation_amplitude_deg: 69.28843633831572
    alpha_midstroke_deg: 24.77435968969296
    flip_phase_deg: -22.981182827226892
    flip_duration: 0.16925
    floquet_multipliers:
    - [0.24358255780115773, 0.0]
    - [0.17181449189033385, 0.06601490350260585]
    - [0.17181449189033385, -0.06601490350260585]
    - [1.905427208413141e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.0148851502162916e-05}
  stable: true
  collocation_multipliers:
  - [0.24358255780115773, 0.0]
  - [0.17181449189033385, 0.06601490350260585]
  - [0.17181449189033385, -0.06601490350260585]
  - [1.905427208413141e-08, 0.0]
  arclength: 30.296292599783307
  newton_iterations: 5
- parameter: 13.20566695464684
  frequency_hz: 13.2056669546
  initial_state: [-0.17086406468829748, -1.0984364452625732, 82.818814424923, 82.86023437798757]
  metrics:
    stroke_amplitude_deg: 63.95611268401524
    mean_lift_N: 0.04806767946110173
    mean_lift_gf: 4.90153920667116
    mean_drag_N: 0.029410737736617044
    lift_to_drag: 1.6343581684881152
    lift_coefficient: 1.278441703364743
    aero_power_W: 0.21194895071182582
    damping_power_W: 0.003340826255797716
    input_power_W: 0.2152958792691802
    rotation_amplitude_deg: 69.27513574659189
    alpha_midstroke_deg: 24.764739735508343
    flip_phase_deg: -22.88897195103407
    flip_duration: 0.17075
    floquet_multipliers:
    - [0.17461763155514365, 0.033797825642913205]
    - [0.17461763155514365, -0.033797825642913205]
    - [0.037683106183427954, 0.0]
    - [1.2984366533689897e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8343791703686475e-05}
  stable: true
  collocation_multipliers:
  - [0.17461763155514365, 0.033797825642913205]
  - [0.17461763155514365, -0.033797825642913205]
  - [0.037683106183427954, 0.0]
  - [1.2984366533689897e-07, 0.0]
  arclength: 30.54573779712218
  newton_iterations: 6
- parameter: 13.249478997721525
  frequency_hz: 13.2494789977
  initial_state: [-0.18266333761868042, -1.1162384651517592, 82.36034183012816, 100.40484917517585]
  metrics:
    stroke_amplitude_deg: 63.58838108577242
    mean_lift_N: 0.04788084914238596
    mean_lift_gf: 4.882487816164129
    mean_drag_N: 0.029383694531163414
    lift_to_drag: 1.6295040465930877
    lift_coefficient: 1.2797386197038274
    aero_power_W: 0.21091045225265806
    damping_power_W: 0.0033454271757994997
    input_power_W: 0.2142490408710781
    rotation_amplitude_deg: 69.26883869829406
    alpha_midstroke_deg: 24.803276671975723
    flip_phase_deg: -22.815043869126157
    flip_duration: 0.17175
    floquet_multipliers:
    - [0.1559201549238789, 0.007500605585069442]
    - [0.1559201549238789, -0.007500605585069442]
    - [0.004712752909016041, 0.0]
    - [1.5788852969874812e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.1918730425374056e-05}
  stable: true
  collocation_multipliers:
  - [0.1559201549238789, 0.007500605585069442]
  - [0.1559201549238789, -0.007500605585069442]
  - [0.004712752909016041, 0.0]
  - [1.5788852969874812e-06, 0.0]
  arclength: 30.79518299446105
  newton_iterations: 6
- parameter: 13.293811728513946
  frequency_hz: 13.2938117285
  initial_state: [-0.1943455185713428, -1.1376237481590237, 81.94334914325576, 118.07049244744951]
  metrics:
    stroke_amplitude_deg: 63.229559290867144
    mean_lift_N: 0.04768575480970626
    mean_lift_gf: 4.862593730754769
    mean_drag_N: 0.02933753090985381
    lift_to_drag: 1.6254181361148459
    lift_coefficient: 1.2804477910521297
    aero_power_W: 0.20984220739895604
    damping_power_W: 0.003351753496754275
    input_power_W: 0.21320545572848587
    rotation_amplitude_deg: 69.25903614640629
    alpha_midstroke_deg: 24.860407197563042
    flip_phase_deg: -22.774070078558996
    flip_duration: 0.17200000000000001
    floquet_multipliers:
    - [0.19984400741686273, 0.0]
    - [0.16567440140602058, 0.0]
    - [0.019976453540251196, 0.0]
    - [2.9329140445591364e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.391434631108394e-05}
  stable: true
  collocation_multipliers:
  - [0.19984400741686273, 0.0]
  - [0.16567440140602058, 0.0]
  - [0.019976453540251196, 0.0]
  - [2.9329140445591364e-07, 0.0]
  arclength: 31.044628191799923
  newton_iterations: 6
- parameter: 13.334280546075716
  frequency_hz: 13.3342805461
  initial_state: [-0.20509905923660546, -1.159401679332693, 82.18272721722117, 100.12464683794313]
  metrics:
    stroke_amplitude_deg: 62.894976482159215
    mean_lift_N: 0.04747253516382673
    mean_lift_gf: 4.840851377771893
    mean_drag_N: 0.029275008316590787
    lift_to_drag: 1.6216062058955252
    lift_coefficient: 1.2805127334620185
    aero_power_W: 0.20880725377431972
    damping_power_W: 0.003361294288540888
    input_power_W: 0.21217635975679983
    rotation_amplitude_deg: 69.25868561152947
    alpha_midstroke_deg: 24.81616802201511
    flip_phase_deg: -22.77881230175036
    flip_duration: 0.17125
    floquet_multipliers:
    - [0.24504606671947493, 0.0]
    - [0.1409636964293099, 0.0]
    - [0.0038188237172614432, 0.0]
    - [1.6542430752781504e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.681698539919409e-05}
  stable: true
  collocation_multipliers:
  - [0.24504606671947493, 0.0]
  - [0.1409636964293099, 0.0]
  - [0.0038188237172614432, 0.0]
  - [1.6542430752781504e-06, 0.0]
  arclength: 31.294073389138795
  newton_iterations: 7
- parameter: 13.355702391983144
  frequency_hz: 13.355702392
  initial_state: [-0.2109363096232094, -1.1686708050720018, 82.66837060712976, 66.14533225654517]
  metrics:
    stroke_amplitude_deg: 62.714662298450314
    mean_lift_N: 0.04733906233379194
    mean_lift_gf: 4.82724093689404
    mean_drag_N: 0.02922863055391589
    lift_to_drag: 1.619612737123249
    lift_coefficient: 1.2801491743241569
    aero_power_W: 0.20822704042786608
    damping_power_W: 0.00336847223771644
    input_power_W: 0.2115974720376795
    rotation_amplitude_deg: 69.25833718796412
    alpha_midstroke_deg: 24.86644224404641
    flip_phase_deg: -22.810511658424097
    flip_duration: 0.17049999999999998
    floquet_multipliers:
    - [0.4115020930530937, 0.0]
    - [0.12029097807807604, 0.0]
    - [0.00016424526915370527, 0.0]
    - [2.733702615301299e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.259903145914357e-06}
  stable: true
  collocation_multipliers:
  - [0.4115020930530937, 0.0]
  - [0.12029097807807604, 0.0]
  - [0.00016424526915370527, 0.0]
  - [2.733702615301299e-05, 0.0]
  arclength: 31.443740507542117
  newton_iterations: 5
- parameter: 13.381659463704255
  frequency_hz: 13.3816594637
  initial_state: [-0.21822743806071657, -1.173920182495874, 83.49137900559964, 4.456680003414977]
  metrics:
    stroke_amplitude_deg: 62.497132852935415
    mean_lift_N: 0.04715175536861606
    mean_lift_gf: 4.8081409419746866
    mean_drag_N: 0.029150714212168187
    lift_to_drag: 1.6175162991009606
    lift_coefficient: 1.2789992833422001
    aero_power_W: 0.20750830703085404
    damping_power_W: 0.003380749774036483
    input_power_W: 0.21088060233478279
    rotation_amplitude_deg: 69.26196128808425
    alpha_midstroke_deg: 24.84176765673052
    flip_phase_deg: -22.901940401273702
    flip_duration: 0.169
    floquet_multipliers:
    - [0.8216545519008178, 0.0]
    - [0.1010699310910634, 0.0]
    - [0.0199550669057384, 0.0]
    - [1.5015406410781372e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.009126498188085e-05}
  stable: true
  collocation_multipliers:
  - [0.8216545519008178, 0.0]
  - [0.1010699310910634, 0.0]
  - [0.0199550669057384, 0.0]
  - [1.5015406410781372e-07, 0.0]
  arclength: 31.638307761466436
  newton_iterations: 6
- parameter: 13.403138374674596
  frequency_hz: 13.4031383747
  initial_state: [-0.22467071188332058, -1.169722103452974, 84.31569525382712, -61.02847834332629]
  metrics:
    stroke_amplitude_deg: 62.3188891606481
    mean_lift_N: 0.04694570895077879
    mean_lift_gf: 4.787130054685218
    mean_drag_N: 0.029042013880621276
    lift_to_drag: 1.6164756736138064
    lift_coefficient: 1.276603596835479
    aero_power_W: 0.2068913116421489
    damping_power_W: 0.0033977220731764486
    input_power_W: 0.21027365325717626
    rotation_amplitude_deg: 69.26875840328911
    alpha_midstroke_deg: 24.407425506493873
    flip_phase_deg: -23.088491552205387
    flip_duration: 0.16675
    floquet_multipliers:
    - [0.17787294867628523, 0.0]
    - [0.044617031342276334, 0.0822551755373157]
    - [0.044617031342276334, -0.0822551755373157]
    - [1.7783065964791742e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.314496091572575e-05}
  stable: true
  collocation_multipliers:
  - [0.17787294867628523, 0.0]
  - [0.044617031342276334, 0.0822551755373157]
  - [0.044617031342276334, -0.0822551755373157]
  - [1.7783065964791742e-07, 0.0]
  arclength: 31.832875015390755
  newton_iterations: 6
- parameter: 13.41677147249207
  frequency_hz: 13.4167714725
  initial_state: [-0.22929994396879022, -1.1584326729917092, 84.90870641057525, -108.72289439301765]
  metrics:
    stroke_amplitude_deg: 62.22295593324136
    mean_lift_N: 0.04674285885824942
    mean_lift_gf: 4.766445101869591
    mean_drag_N: 0.02889665031267951
    lift_to_drag: 1.6175874488033377
    lift_coefficient: 1.2724200967020753
    aero_power_W: 0.20653135495116517
    damping_power_W: 0.003419569337765272
    input_power_W: 0.20994922974072958
    rotation_amplitude_deg: 69.28225057336422
    alpha_midstroke_deg: 24.40829639492843
    flip_phase_deg: -23.408200660594225
    flip_duration: 0.16375
    floquet_multipliers:
    - [0.144125005963168, 0.0]
    - [-0.01008271046856081, 0.12014094409639646]
    - [-0.01008271046856081, -0.12014094409639646]
    - [1.3740355860319536e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.071228472536816e-06}
  stable: true
  collocation_multipliers:
  - [0.144125005963168, 0.0]
  - [-0.01008271046856081, 0.12014094409639646]
  - [-0.01008271046856081, -0.12014094409639646]
  - [1.3740355860319536e-07, 0.0]
  arclength: 32.027442269315074
  newton_iterations: 6
- parameter: 13.61133872641639
  frequency_hz: 13.6113387264
  initial_state: [-0.274016665267297, -1.0301217638860987, 81.82759361902434, -116.46115920179103]
  metrics:
    stroke_amplitude_deg: 60.302317060498545
    mean_lift_N: 0.04517824010464439
    mean_lift_gf: 4.606898390851554
    mean_drag_N: 0.028260577814436815
    lift_to_drag: 1.598631153308028
    lift_coefficient: 1.2722492311894291
    aero_power_W: 0.19980345558018348
    damping_power_W: 0.003438815244469496
    input_power_W: 0.20323503213769764
    rotation_amplitude_deg: 69.26245110904566
    alpha_midstroke_deg: 24.417308664297558
    flip_phase_deg: -24.12321465797075
    flip_duration: 0.17525000000000002
    floquet_multipliers:
    - [0.1639143976246316, 0.10550654857468708]
    - [0.1639143976246316, -0.10550654857468708]
    - [0.12787290043089405, 0.0]
    - [1.0936758510921554e-07, 0.0]
    stable: true
    periodicity_residual: 0.00020282424993439425
  verification: {status: verified, energy_balance_error: -3.561731891983069e-05}
  stable: true
  collocation_multipliers:
  - [0.1691679221217278, 0.10438957944488098]
  - [0.1691679221217278, -0.10438957944488098]
  - [0.07376878210122184, 0.0]
  - [1.7606817749794403e-07, 0.0]
  arclength: 32.22200952323939
  newton_iterations: 4
- parameter: 13.668002537774937
  frequency_hz: 13.6680025378
  initial_state: [-0.2858462624140875, -1.0072325189694369, 80.91088991399607, -109.38417585757551]
  metrics:
    stroke_amplitude_deg: 59.76775870593724
    mean_lift_N: 0.044881442907870876
    mean_lift_gf: 4.576633499499919
    mean_drag_N: 0.028212889960914252
    lift_to_drag: 1.5908133824662771
    lift_coefficient: 1.2759549475319127
    aero_power_W: 0.19779588100507023
    damping_power_W: 0.0034298342658279505
    input_power_W: 0.20123600481179144
    rotation_amplitude_deg: 69.23725430513807
    alpha_midstroke_deg: 24.488833495681288
    flip_phase_deg: -23.922802502472692
    flip_duration: 0.18025000000000002
    floquet_multipliers:
    - [0.1577469733881296, 0.11906214797871502]
    - [0.1577469733881296, -0.11906214797871502]
    - [0.15283223521554162, 0.0]
    - [1.0207172198658719e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.113170927280114e-05}
  stable: true
  collocation_multipliers:
  - [0.1577469733881296, 0.11906214797871502]
  - [0.1577469733881296, -0.11906214797871502]
  - [0.15283223521554162, 0.0]
  - [1.0207172198658719e-07, 0.0]
  arclength: 32.47494695334101
  newton_iterations: 7
- parameter: 13.7000495096187
  frequency_hz: 13.7000495096
  initial_state: [-0.2923803615021315, -0.9945645048281234, 80.36058131455403, -105.0244465022377]
  metrics:
    stroke_amplitude_deg: 59.4519821720867
    mean_lift_N: 0.04469491818616647
    mean_lift_gf: 4.557613271215601
    mean_drag_N: 0.028183916502832387
    lift_to_drag: 1.5858306343504383
    lift_coefficient: 1.2781851475905492
    aero_power_W: 0.19659861722357982
    damping_power_W: 0.003425315200123321
    input_power_W: 0.20002143390420257
    rotation_amplitude_deg: 69.22596444606485
    alpha_midstroke_deg: 24.454286908460467
    flip_phase_deg: -23.802985725718845
    flip_duration: 0.18250000000000002
    floquet_multipliers:
    - [0.1588013425347825, 0.10986694085101455]
    - [0.1588013425347825, -0.10986694085101455]
    - [0.1727251637323594, 0.0]
    - [9.66086894962586e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2491258820641771e-05}
  stable: true
  collocation_multipliers:
  - [0.1588013425347825, 0.10986694085101455]
  - [0.1588013425347825, -0.10986694085101455]
  - [0.1727251637323594, 0.0]
  - [9.66086894962586e-08, 0.0]
  arclength: 32.62670941140198
  newton_iterations: 5
- parameter: 13.742428488522403
  frequency_hz: 13.7424284885
  initial_state: [-0.30089419449751803, -0.9786818764925183, 79.64354076130742, -98.85393603577857]
  metrics:
    stroke_amplitude_deg: 59.04593719358216
    mean_lift_N: 0.04444560907599353
    mean_lift_gf: 4.532190817046955
    mean_drag_N: 0.02813353271091336
    lift_to_drag: 1.579809031901369
    lift_coefficient: 1.2806616995027973
    aero_power_W: 0.19501831263883823
    damping_power_W: 0.00342081498548771
    input_power_W: 0.19843782880231692
    rotation_amplitude_deg: 69.21106609387733
    alpha_midstroke_deg: 24.45292079737577
    flip_phase_deg: -23.665996866962946
    flip_duration: 0.18500000000000003
    floquet_multipliers:
    - [0.17292932797868565, 0.08860432485468643]
    - [0.17292932797868565, -0.08860432485468643]
    - [0.030491306230235358, 0.0]
    - [6.125599110109355e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.545233924714537e-06}
  stable: true
  collocation_multipliers:
  - [0.17292932797868565, 0.08860432485468643]
  - [0.17292932797868565, -0.08860432485468643]
  - [0.030491306230235358, 0.0]
  - [6.125599110109355e-07, 0.0]
  arclength: 32.82400060688124
  newton_iterations: 7
- parameter: 13.766349387033312
  frequency_hz: 13.766349387
  initial_state: [-0.3056471489974632, -0.9698532007435804, 79.22689975355408, -95.11974374332806]
  metrics:
    stroke_amplitude_deg: 58.81459702452077
    mean_lift_N: 0.04429462306629794
    mean_lift_gf: 4.516794528845012
    mean_drag_N: 0.028100963539064053
    lift_to_drag: 1.5762670559222127
    lift_coefficient: 1.281904743779471
    aero_power_W: 0.1941026641538187
    damping_power_W: 0.00341897758073732
    input_power_W: 0.1975184555211807
    rotation_amplitude_deg: 69.20083199476086
    alpha_midstroke_deg: 24.488295066128114
    flip_phase_deg: -23.59560688378639
    flip_duration: 0.18575
    floquet_multipliers:
    - [0.16217841912448178, 0.12224607860148667]
    - [0.16217841912448178, -0.12224607860148667]
    - [0.11682165416707853, 0.0]
    - [1.4936421968853097e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.6131218558333407e-05}
  stable: true
  collocation_multipliers:
  - [0.16217841912448178, 0.12224607860148667]
  - [0.16217841912448178, -0.12224607860148667]
  - [0.11682165416707853, 0.0]
  - [1.4936421968853097e-07, 0.0]
  arclength: 32.9423753241688
  newton_iterations: 5
- parameter: 13.797744686518806
  frequency_hz: 13.7977446865
  initial_state: [-0.31182054152103517, -0.9589020426304791, 78.69117712501652, -89.97526844184772]
  metrics:
    stroke_amplitude_deg: 58.519919278884146
    mean_lift_N: 0.044097542741972806
    mean_lift_gf: 4.496697928647683
    mean_drag_N: 0.028048995836114886
    lift_to_drag: 1.5721611924942562
    lift_coefficient: 1.2832264868045253
    aero_power_W: 0.19290948289505488
    damping_power_W: 0.003417626577322819
    input_power_W: 0.19633581435518488
    rotation_amplitude_deg: 69.18992797502807
    alpha_midstroke_deg: 24.47742487201111
    flip_phase_deg: -23.519931090906635
    flip_duration: 0.18625
    floquet_multipliers:
    - [0.17387772093136755, 0.1202400461186999]
    - [0.17387772093136755, -0.1202400461186999]
    - [0.06876183503471038, 0.0]
    - [2.578214706416324e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.433670360022919e-05}
  stable: true
  collocation_multipliers:
  - [0.17387772093136755, 0.1202400461186999]
  - [0.17387772093136755, -0.1202400461186999]
  - [0.06876183503471038, 0.0]
  - [2.578214706416324e-07, 0.0]
  arclength: 33.09626245664263
  newton_iterations: 6
- parameter: 13.827703748591485
  frequency_hz: 13.8277037486
  initial_state: [-0.3176419089055227, -0.9483245028796912, 78.14295297708972, -84.67794474394437]
  metrics:
    stroke_amplitude_deg: 58.22387318639034
    mean_lift_N: 0.043885377482552834
    mean_lift_gf: 4.4750630931615625
    mean_drag_N: 0.027995036366110913
    lift_to_drag: 1.5676128049498732
    lift_coefficient: 1.284488120077974
    aero_power_W: 0.1917118698271465
    damping_power_W: 0.003417788267223694
    input_power_W: 0.19512167633581232
    rotation_amplitude_deg: 69.17990994990187
    alpha_midstroke_deg: 24.480075275607934
    flip_phase_deg: -23.45211551475604
    flip_duration: 0.18625
    floquet_multipliers:
    - [0.17407441114073247, 0.12229937515558527]
    - [0.17407441114073247, -0.12229937515558527]
    - [0.08121030025233532, 0.0]
    - [2.3240923621833882e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.0906570237423495e-05}
  stable: true
  collocation_multipliers:
  - [0.17407441114073247, 0.12229937515558527]
  - [0.17407441114073247, -0.12229937515558527]
  - [0.08121030025233532, 0.0]
  - [2.3240923621833882e-07, 0.0]
  arclength: 33.250149589116454
  newton_iterations: 6
- parameter: 13.857320189419202
  frequency_hz: 13.8573201894
  initial_state: [-0.3233741101386409, -0.9383394181182038, 77.60764280666879, -79.05359070605223]
  metrics:
    stroke_amplitude_deg: 57.94070150097734
    mean_lift_N: 0.043670635553661144
    mean_lift_gf: 4.4531655105118615
    mean_drag_N: 0.0279289281920951
    lift_to_drag: 1.5636344958637374
    lift_coefficient: 1.2852158759585346
    aero_power_W: 0.19053455476765574
    damping_power_W: 0.0034196988755412694
    input_power_W: 0.19394362630956666
    rotation_amplitude_deg: 69.17255961339605
    alpha_midstroke_deg: 24.497965474330353
    flip_phase_deg: -23.413708028636417
    flip_duration: 0.18550000000000003
    floquet_multipliers:
    - [0.19621254913093253, 0.10145693016490281]
    - [0.19621254913093253, -0.10145693016490281]
    - [0.019990577400797467, 0.0]
    - [9.344729456493805e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.4795993209840245e-05}
  stable: true
  collocation_multipliers:
  - [0.19621254913093253, 0.10145693016490281]
  - [0.19621254913093253, -0.10145693016490281]
  - [0.019990577400797467, 0.0]
  - [9.344729456493805e-07, 0.0]
  arclength: 33.40403672159028
  newton_iterations: 6
- parameter: 13.884467238295352
  frequency_hz: 13.8844672383
  initial_state: [-0.3286273196200368, -0.9291843926030489, 77.09794425971477, -73.3926125008365]
  metrics:
    stroke_amplitude_deg: 57.67811077815974
    mean_lift_N: 0.04345495427744504
    mean_lift_gf: 4.431172141092528
    mean_drag_N: 0.02785587913741468
    lift_to_drag: 1.5599922035516889
    lift_coefficient: 1.2854979094299477
    aero_power_W: 0.18942205478211882
    damping_power_W: 0.003423533274498154
    input_power_W: 0.19282935022473632
    rotation_amplitude_deg: 69.16675412247835
    alpha_midstroke_deg: 24.496878639171925
    flip_phase_deg: -23.40512580366399
    flip_duration: 0.18475
    floquet_multipliers:
    - [0.17806474314578674, 0.07713487587305368]
    - [0.17806474314578674, -0.07713487587305368]
    - [0.004786447879999557, 0.0]
    - [4.939508713116544e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.42083005607114e-05}
  stable: true
  collocation_multipliers:
  - [0.17806474314578674, 0.07713487587305368]
  - [0.17806474314578674, -0.07713487587305368]
  - [0.004786447879999557, 0.0]
  - [4.939508713116544e-06, 0.0]
  arclength: 33.55792385406411
  newton_iterations: 5
- parameter: 13.918258887149456
  frequency_hz: 13.9182588871
  initial_state: [-0.33516574522331083, -0.9186486727351526, 76.48666941616554, -65.67736241430137]
  metrics:
    stroke_amplitude_deg: 57.37114742187496
    mean_lift_N: 0.04318112132143432
    mean_lift_gf: 4.403248950603348
    mean_drag_N: 0.027741871295983114
    lift_to_drag: 1.5565323932451065
    lift_coefficient: 1.2848416149863042
    aero_power_W: 0.18806709671315963
    damping_power_W: 0.003431232417533261
    input_power_W: 0.1915059855180155
    rotation_amplitude_deg: 69.15887901279055
    alpha_midstroke_deg: 24.49676542453269
    flip_phase_deg: -23.453070913900728
    flip_duration: 0.18275000000000002
    floquet_multipliers:
    - [0.13824155262966722, 0.0]
    - [0.04168834676423038, 0.0]
    - [0.0027143328932126235, 0.0]
    - [6.84408788638989e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.997988523390554e-05}
  stable: true
  collocation_multipliers:
  - [0.13824155262966722, 0.0]
  - [0.04168834676423038, 0.0]
  - [0.0027143328932126235, 0.0]
  - [6.84408788638989e-05, 0.0]
  arclength: 33.757977126280075
  newton_iterations: 6
- parameter: 13.935092487006171
  frequency_hz: 13.935092487
  initial_state: [-0.338464657529143, -0.9133852955857656, 76.17483192612846, -61.34273587610084]
  metrics:
    stroke_amplitude_deg: 57.22101900028407
    mean_lift_N: 0.043030735770159874
    mean_lift_gf: 4.38791389212013
    mean_drag_N: 0.027673354497075798
    lift_to_drag: 1.554951922243719
    lift_coefficient: 1.2839864990754193
    aero_power_W: 0.18738657868373437
    damping_power_W: 0.0034371324752422473
    input_power_W: 0.1908440621227285
    rotation_amplitude_deg: 69.15840281396811
    alpha_midstroke_deg: 24.483737575655496
    flip_phase_deg: -23.510689306725965
    flip_duration: 0.18150000000000002
    floquet_multipliers:
    - [0.5718778008149901, 0.0]
    - [0.13258732544564314, 0.0]
    - [0.009269682996438745, 0.0]
    - [1.6082085220876625e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010663660962527272}
  stable: true
  collocation_multipliers:
  - [0.5718778008149901, 0.0]
  - [0.13258732544564314, 0.0]
  - [0.009269682996438745, 0.0]
  - [1.6082085220876625e-06, 0.0]
  arclength: 33.85800376238806
  newton_iterations: 6
- parameter: 14.035119123114157
  frequency_hz: 14.0351191231
  initial_state: [-0.354324145427918, -0.8807635139007978, 73.83046812361036, -8.318751773866433]
  metrics:
    stroke_amplitude_deg: 56.13612515634034
    mean_lift_N: 0.04123647985698628
    mean_lift_gf: 4.204950707630667
    mean_drag_N: 0.02653761297952375
    lift_to_drag: 1.553888056503201
    lift_coefficient: 1.2603091410058096
    aero_power_W: 0.1827579469234879
    damping_power_W: 0.0035300923872799497
    input_power_W: 0.18627511859359383
    rotation_amplitude_deg: 69.22075781635955
    alpha_midstroke_deg: 24.593153019313547
    flip_phase_deg: -25.86169438647933
    flip_duration: 0.17350000000000002
    floquet_multipliers:
    - [0.14617418737857732, 0.1658982502061514]
    - [0.14617418737857732, -0.1658982502061514]
    - [0.16185015586856538, 0.0]
    - [2.5228433562636534e-07, 0.0]
    stable: true
    periodicity_residual: 0.0006063941070762612
  verification: {status: verified, energy_balance_error: -6.936362339519407e-05}
  stable: true
  collocation_multipliers:
  - [0.27624256894248844, 0.0]
  - [0.1174491374728564, 0.18274106976400553]
  - [0.1174491374728564, -0.18274106976400553]
  - [1.5399249660663821e-07, 0.0]
  arclength: 33.95803039849604
  newton_iterations: 4
- parameter: 14.070915381903896
  frequency_hz: 14.0709153819
  initial_state: [-0.3588132004020512, -0.8802286968310904, 73.24969417213386, -1.8112934813119927]
  metrics:
    stroke_amplitude_deg: 55.774986104276145
    mean_lift_N: 0.04103260958507646
    mean_lift_gf: 4.1841617254696
    mean_drag_N: 0.026506239475426026
    lift_to_drag: 1.5480358737088242
    lift_coefficient: 1.2639155732511496
    aero_power_W: 0.18126730187512813
    damping_power_W: 0.0035164588729457453
    input_power_W: 0.18479529322248775
    rotation_amplitude_deg: 69.1993484375629
    alpha_midstroke_deg: 24.532167574282028
    flip_phase_deg: -25.697775523285806
    flip_duration: 0.17775000000000002
    floquet_multipliers:
    - [0.28784270905402554, 0.0]
    - [0.17003989848809695, 0.0]
    - [0.034484138966245394, 0.0]
    - [1.288625376862958e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.240675405077207e-05}
  stable: true
  collocation_multipliers:
  - [0.28784270905402554, 0.0]
  - [0.17003989848809695, 0.0]
  - [0.034484138966245394, 0.0]
  - [1.288625376862958e-06, 0.0]
  arclength: 34.08806502543642
  newton_iterations: 6
- parameter: 14.109670933978498
  frequency_hz: 14.109670934
  initial_state: [-0.3633918585849155, -0.8799568837190984, 72.5906262556428, 5.149856915661537]
  metrics:
    stroke_amplitude_deg: 55.36688329601125
    mean_lift_N: 0.040797364522035875
    mean_lift_gf: 4.160173404989051
    mean_drag_N: 0.0264761694428086
    lift_to_drag: 1.5409088769492358
    lift_coefficient: 1.268267184809036
    aero_power_W: 0.17960232998998693
    damping_power_W: 0.00350129332722771
    input_power_W: 0.18311243150876638
    rotation_amplitude_deg: 69.17569551293616
    alpha_midstroke_deg: 24.55536247634037
    flip_phase_deg: -25.49860395995998
    flip_duration: 0.18325000000000002
    floquet_multipliers:
    - [0.6536515484701244, 0.0]
    - [0.06388994814384491, 0.20246268623935]
    - [0.06388994814384491, -0.20246268623935]
    - [6.425061134501999e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.8102640979455854e-05}
  stable: true
  collocation_multipliers:
  - [0.6536515484701244, 0.0]
  - [0.06388994814384491, 0.20246268623935]
  - [0.06388994814384491, -0.20246268623935]
  - [6.425061134501999e-08, 0.0]
  arclength: 34.2180996523768
  newton_iterations: 6
- parameter: 14.147365944947083
  frequency_hz: 14.1473659449
  initial_state: [-0.36755326045779046, -0.8799563386458242, 71.92071198407355, 11.82804442972493]
  metrics:
    stroke_amplitude_deg: 54.95284676596053
    mean_lift_N: 0.04055218554260105
    mean_lift_gf: 4.135172106947944
    mean_drag_N: 0.02645242281524541
    lift_to_drag: 1.5330234899779949
    lift_coefficient: 1.272902884783273
    aero_power_W: 0.17793870717086696
    damping_power_W: 0.0034864361572286024
    input_power_W: 0.18139633839373193
    rotation_amplitude_deg: 69.15563249636257
    alpha_midstroke_deg: 24.568745922938188
    flip_phase_deg: -25.28397846712221
    flip_duration: 0.19000000000000003
    floquet_multipliers:
    - [0.4365463997729846, 0.0]
    - [0.08896836142203281, 0.1977119786638731]
    - [0.08896836142203281, -0.1977119786638731]
    - [1.228013318150527e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015879556676118926}
  stable: true
  collocation_multipliers:
  - [0.4365463997729846, 0.0]
  - [0.08896836142203281, 0.1977119786638731]
  - [0.08896836142203281, -0.1977119786638731]
  - [1.228013318150527e-07, 0.0]
  arclength: 34.34813427931718
  newton_iterations: 5
- parameter: 14.196694245179646
  frequency_hz: 14.1966942452
  initial_state: [-0.37322508565576706, -0.8818363247211665, 71.10963549823802, 21.040811665453308]
  metrics:
    stroke_amplitude_deg: 54.45798187161872
    mean_lift_N: 0.04024782848117789
    mean_lift_gf: 4.104136323941192
    mean_drag_N: 0.026395523172596563
    lift_to_drag: 1.5247975278990713
    lift_coefficient: 1.2774899158740025
    aero_power_W: 0.17584433943945846
    damping_power_W: 0.00347008496815318
    input_power_W: 0.17930948168635122
    rotation_amplitude_deg: 69.1269566901644
    alpha_midstroke_deg: 24.600814214514823
    flip_phase_deg: -25.057536220938562
    flip_duration: 0.19825
    floquet_multipliers:
    - [0.1861215541803914, 0.11558026140782654]
    - [0.1861215541803914, -0.11558026140782654]
    - [0.05067731168872528, 0.0]
    - [1.0850310544794992e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.7565308950394704e-05}
  stable: true
  collocation_multipliers:
  - [0.1861215541803914, 0.11558026140782654]
  - [0.1861215541803914, -0.11558026140782654]
  - [0.05067731168872528, 0.0]
  - [1.0850310544794992e-06, 0.0]
  arclength: 34.51717929433968
  newton_iterations: 8
- parameter: 14.224883812843865
  frequency_hz: 14.2248838128
  initial_state: [-0.3763257491631075, -0.8833012613316035, 70.63531689457174, 26.35199458754315]
  metrics:
    stroke_amplitude_deg: 54.16989788240811
    mean_lift_N: 0.04006530974711037
    mean_lift_gf: 4.0855245927111055
    mean_drag_N: 0.02636178988133396
    lift_to_drag: 1.5198250925852148
    lift_coefficient: 1.2801698256496663
    aero_power_W: 0.17462939564502875
    damping_power_W: 0.003461244538837042
    input_power_W: 0.17808527519348083
    rotation_amplitude_deg: 69.11407183725923
    alpha_midstroke_deg: 24.650728727631204
    flip_phase_deg: -24.924443635766064
    flip_duration: 0.203
    floquet_multipliers:
    - [0.34790248394244705, 0.0]
    - [0.10317747056534204, 0.19249468032398376]
    - [0.10317747056534204, -0.19249468032398376]
    - [1.8093438913924534e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.0125962851946808e-05}
  stable: true
  collocation_multipliers:
  - [0.34790248394244705, 0.0]
  - [0.10317747056534204, 0.19249468032398376]
  - [0.10317747056534204, -0.19249468032398376]
  - [1.8093438913924534e-07, 0.0]
  arclength: 34.618606303353175
  newton_iterations: 5
- parameter: 14.26202155284971
  frequency_hz: 14.2620215528
  initial_state: [-0.38038467226300693, -0.8860114130020529, 70.02052340504693, 33.52887725163921]
  metrics:
    stroke_amplitude_deg: 53.798734477691724
    mean_lift_N: 0.03982343759606222
    mean_lift_gf: 4.060860497321942
    mean_drag_N: 0.026308264881345175
    lift_to_drag: 1.51372345442289
    lift_coefficient: 1.2833497218562975
    aero_power_W: 0.17302687778176998
    damping_power_W: 0.003450369906723203
    input_power_W: 0.17649192103359676
    rotation_amplitude_deg: 69.09068128375604
    alpha_midstroke_deg: 24.548424439755923
    flip_phase_deg: -24.762562926423573
    flip_duration: 0.20725000000000002
    floquet_multipliers:
    - [0.17522814474573273, 0.12056154437051936]
    - [0.17522814474573273, -0.12056154437051936]
    - [0.07136980083598193, 0.0]
    - [9.782591746068683e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.313890526913353e-05}
  stable: true
  collocation_multipliers:
  - [0.17522814474573273, 0.12056154437051936]
  - [0.17522814474573273, -0.12056154437051936]
  - [0.07136980083598193, 0.0]
  - [9.782591746068683e-07, 0.0]
  arclength: 34.750461415070724
  newton_iterations: 7
- parameter: 14.28327523771929
  frequency_hz: 14.2832752377
  initial_state: [-0.38264386193822636, -0.8878237282764713, 69.66569731667045, 37.693529010166856]
  metrics:
    stroke_amplitude_deg: 53.58524872280619
    mean_lift_N: 0.039680595122427546
    mean_lift_gf: 4.046294618695227
    mean_drag_N: 0.026278020774609397
    lift_to_drag: 1.5100298254109044
    lift_coefficient: 1.2851228221915938
    aero_power_W: 0.17211360066887782
    damping_power_W: 0.00344488940150098
    input_power_W: 0.17556969214993295
    rotation_amplitude_deg: 69.08307157324315
    alpha_midstroke_deg: 24.571315030173764
    flip_phase_deg: -24.670965406706372
    flip_duration: 0.20900000000000002
    floquet_multipliers:
    - [0.23371241104964713, 0.0]
    - [0.11240563802733533, 0.19443856121598624]
    - [0.11240563802733533, -0.19443856121598624]
    - [2.843413792245946e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.380417609087242e-05}
  stable: true
  collocation_multipliers:
  - [0.23371241104964713, 0.0]
  - [0.11240563802733533, 0.19443856121598624]
  - [0.11240563802733533, -0.19443856121598624]
  - [2.843413792245946e-07, 0.0]
  arclength: 34.82957448210125
  newton_iterations: 5
- parameter: 14.311075458243849
  frequency_hz: 14.3110754582
  initial_state: [-0.38548279744934616, -0.8904159408406986, 69.18952503623603, 43.170874854721234]
  metrics:
    stroke_amplitude_deg: 53.29906989378462
    mean_lift_N: 0.03948578617229125
    mean_lift_gf: 4.026429634206508
    mean_drag_N: 0.026235619766870465
    lift_to_drag: 1.5050449169168358
    lift_coefficient: 1.287566167610322
    aero_power_W: 0.17088387663502566
    damping_power_W: 0.003437605185514614
    input_power_W: 0.17432948356503797
    rotation_amplitude_deg: 69.06778072729387
    alpha_midstroke_deg: 24.642428396467874
    flip_phase_deg: -24.546882000520807
    flip_duration: 0.21025
    floquet_multipliers:
    - [0.1936550009977459, 0.030784935224763724]
    - [0.1936550009977459, -0.030784935224763724]
    - [0.015180872796193621, 0.0]
    - [5.918909917251106e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.590012162060898e-05}
  stable: true
  collocation_multipliers:
  - [0.1936550009977459, 0.030784935224763724]
  - [0.1936550009977459, -0.030784935224763724]
  - [0.015180872796193621, 0.0]
  - [5.918909917251106e-06, 0.0]
  arclength: 34.932421469240936
  newton_iterations: 5
- parameter: 14.34926530871993
  frequency_hz: 14.3492653087
  initial_state: [-0.3893548852393897, -0.89483652096936, 68.54229728309718, 51.00460751136842]
  metrics:
    stroke_amplitude_deg: 52.912556425197245
    mean_lift_N: 0.03921217043353708
    mean_lift_gf: 3.998528593713152
    mean_drag_N: 0.02616902254960135
    lift_to_drag: 1.4984193757796438
    lift_coefficient: 1.2904959103104618
    aero_power_W: 0.16919501181144428
    damping_power_W: 0.003429044569873419
    input_power_W: 0.17263535826717796
    rotation_amplitude_deg: 69.04654527379653
    alpha_midstroke_deg: 24.62453368120173
    flip_phase_deg: -24.39438968668809
    flip_duration: 0.21075
    floquet_multipliers:
    - [0.13843582287934136, 0.17490786358549104]
    - [0.13843582287934136, -0.17490786358549104]
    - [0.12903148713560697, 0.0]
    - [5.87597022388004e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.546680803809408e-05}
  stable: true
  collocation_multipliers:
  - [0.13843582287934136, 0.17490786358549104]
  - [0.13843582287934136, -0.17490786358549104]
  - [0.12903148713560697, 0.0]
  - [5.87597022388004e-07, 0.0]
  arclength: 35.06612255252253
  newton_iterations: 6
- parameter: 14.383940097779478
  frequency_hz: 14.3839400978
  initial_state: [-0.39273182448207516, -0.8994788778230117, 67.94054746243476, 58.392458926098854]
  metrics:
    stroke_amplitude_deg: 52.55501007305484
    mean_lift_N: 0.03894856689713414
    mean_lift_gf: 3.9716485137263122
    mean_drag_N: 0.026103998825598117
    lift_to_drag: 1.4920536565049327
    lift_coefficient: 1.293064161068226
    aero_power_W: 0.16764234160964542
    damping_power_W: 0.0034230419767061764
    input_power_W: 0.17105472222561108
    rotation_amplitude_deg: 69.0324845862633
    alpha_midstroke_deg: 24.67943617793004
    flip_phase_deg: -24.26244246386981
    flip_duration: 0.21025
    floquet_multipliers:
    - [0.12934720454056914, 0.19752473596363565]
    - [0.12934720454056914, -0.19752473596363565]
    - [0.11931915562294555, 0.0]
    - [5.82423346932142e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.232719332036132e-05}
  stable: true
  collocation_multipliers:
  - [0.12934720454056914, 0.19752473596363565]
  - [0.12934720454056914, -0.19752473596363565]
  - [0.11931915562294555, 0.0]
  - [5.82423346932142e-07, 0.0]
  arclength: 35.19982363580412
  newton_iterations: 5
- parameter: 14.406097899110465
  frequency_hz: 14.4060978991
  initial_state: [-0.39495544308430497, -0.9032450927272329, 67.57938010960746, 63.30011260996065]
  metrics:
    stroke_amplitude_deg: 52.34055597846267
    mean_lift_N: 0.038785768314732585
    mean_lift_gf: 3.9550476783338433
    mean_drag_N: 0.026053363974482026
    lift_to_drag: 1.4887048118899853
    lift_coefficient: 1.2942422807799108
    aero_power_W: 0.16666574563802083
    damping_power_W: 0.0034197396585648483
    input_power_W: 0.17009304200479788
    rotation_amplitude_deg: 69.01960226673869
    alpha_midstroke_deg: 24.645844845944723
    flip_phase_deg: -24.198234642849638
    flip_duration: 0.20975000000000002
    floquet_multipliers:
    - [0.14517178042055878, 0.17786387558823294]
    - [0.14517178042055878, -0.17786387558823294]
    - [0.06613227399084422, 0.0]
    - [1.2499428238078116e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.442690966740492e-05}
  stable: true
  collocation_multipliers:
  - [0.14517178042055878, 0.17786387558823294]
  - [0.14517178042055878, -0.17786387558823294]
  - [0.06613227399084422, 0.0]
  - [1.2499428238078116e-06, 0.0]
  arclength: 35.28672933993716
  newton_iterations: 4
- parameter: 14.433661588341895
  frequency_hz: 14.4336615883
  initial_state: [-0.397602483510161, -0.9082219158979757, 67.10916804798069, 69.67919885996427]
  metrics:
    stroke_amplitude_deg: 52.0625499378874
    mean_lift_N: 0.03856609456236661
    mean_lift_gf: 3.932647189648515
    mean_drag_N: 0.02598889606757301
    lift_to_drag: 1.4839450841656363
    lift_coefficient: 1.2957294360845417
    aero_power_W: 0.16542458477314903
    damping_power_W: 0.0034170786511522415
    input_power_W: 0.1688401287689059
    rotation_amplitude_deg: 69.00921271155222
    alpha_midstroke_deg: 24.674579446638518
    flip_phase_deg: -24.12095183709704
    flip_duration: 0.2085
    floquet_multipliers:
    - [0.14006809564026218, 0.18855135837752326]
    - [0.14006809564026218, -0.18855135837752326]
    - [0.07404418419871467, 0.0]
    - [1.112631918289128e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.089399579190601e-06}
  stable: true
  collocation_multipliers:
  - [0.14006809564026218, 0.18855135837752326]
  - [0.14006809564026218, -0.18855135837752326]
  - [0.07404418419871467, 0.0]
  - [1.112631918289128e-06, 0.0]
  arclength: 35.399706755310106
  newton_iterations: 5
- parameter: 14.468873575180243
  frequency_hz: 14.4688735752
  initial_state: [-0.400937843251288, -0.9157318324714289, 66.50755650864443, 78.38944301301034]
  metrics:
    stroke_amplitude_deg: 51.70746567863818
    mean_lift_N: 0.03827084676379611
    mean_lift_gf: 3.9025402929436765
    mean_drag_N: 0.025894843935963502
    lift_to_drag: 1.4779330919482567
    lift_coefficient: 1.297193291232631
    aero_power_W: 0.16381449738545034
    damping_power_W: 0.003415705062659157
    input_power_W: 0.16722037963355507
    rotation_amplitude_deg: 68.99492574875129
    alpha_midstroke_deg: 24.59896954012339
    flip_phase_deg: -24.0480011866414
    flip_duration: 0.20650000000000002
    floquet_multipliers:
    - [0.1529441299660499, 0.16573361045086063]
    - [0.1529441299660499, -0.16573361045086063]
    - [0.03437354037099777, 0.0]
    - [2.8070731079332356e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.8741730977722924e-05}
  stable: true
  collocation_multipliers:
  - [0.1529441299660499, 0.16573361045086063]
  - [0.1529441299660499, -0.16573361045086063]
  - [0.03437354037099777, 0.0]
  - [2.8070731079332356e-06, 0.0]
  arclength: 35.54657739529493
  newton_iterations: 5
- parameter: 14.490165002776841
  frequency_hz: 14.4901650028
  initial_state: [-0.4029799524102141, -0.921158354092925, 66.15711506106105, 83.99629087915972]
  metrics:
    stroke_amplitude_deg: 51.49992766292742
    mean_lift_N: 0.03808973052411879
    mean_lift_gf: 3.884071576340421
    mean_drag_N: 0.02582987108606109
    lift_to_drag: 1.474638816322767
    lift_coefficient: 1.2976589649231112
    aero_power_W: 0.1628494704837841
    damping_power_W: 0.0034161653111944314
    input_power_W: 0.16625992217082136
    rotation_amplitude_deg: 68.98750880270367
    alpha_midstroke_deg: 24.62266225118886
    flip_phase_deg: -24.025558968761306
    flip_duration: 0.20525000000000002
    floquet_multipliers:
    - [0.1691423761235844, 0.17317333453608189]
    - [0.1691423761235844, -0.17317333453608189]
    - [0.013151424192944792, 0.0]
    - [6.5477199973067475e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.436561308678976e-05}
  stable: true
  collocation_multipliers:
  - [0.1691423761235844, 0.17317333453608189]
  - [0.1691423761235844, -0.17317333453608189]
  - [0.013151424192944792, 0.0]
  - [6.5477199973067475e-06, 0.0]
  arclength: 35.64204331128507
  newton_iterations: 4
- parameter: 14.517448294685913
  frequency_hz: 14.5174482947
  initial_state: [-0.4056988054113693, -0.9293629483028317, 65.73592262221035, 91.63187184499488]
  metrics:
    stroke_amplitude_deg: 51.24978423814145
    mean_lift_N: 0.03786050936769239
    mean_lift_gf: 3.860697523383866
    mean_drag_N: 0.02573639183160731
    lift_to_drag: 1.4710884732954383
    lift_coefficient: 1.2975806638298264
    aero_power_W: 0.16164484870977464
    damping_power_W: 0.003418292521509966
    input_power_W: 0.16507996644888379
    rotation_amplitude_deg: 68.98006595790291
    alpha_midstroke_deg: 24.594301878628926
    flip_phase_deg: -24.028953699773364
    flip_duration: 0.20325000000000001
    floquet_multipliers:
    - [0.20352618942890371, 0.0]
    - [0.02968186615873284, 0.0]
    - [0.004549157173627072, 0.0]
    - [0.0002032019505759396, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010192161993438498}
  stable: true
  collocation_multipliers:
  - [0.20352618942890371, 0.0]
  - [0.02968186615873284, 0.0]
  - [0.004549157173627072, 0.0]
  - [0.0002032019505759396, 0.0]
  arclength: 35.766149002072254
  newton_iterations: 6
- parameter: 14.546178068217582
  frequency_hz: 14.5461780682
  initial_state: [-0.408421787509524, -0.9395399670093781, 65.25500449493633, 101.00361337618394]
  metrics:
    stroke_amplitude_deg: 50.96331557150574
    mean_lift_N: 0.0375717662997788
    mean_lift_gf: 3.8312539246102184
    mean_drag_N: 0.025618757783352507
    lift_to_drag: 1.4665725253936222
    lift_coefficient: 1.297062892635223
    aero_power_W: 0.1602849462011449
    damping_power_W: 0.0034245835883617484
    input_power_W: 0.1637151994656209
    rotation_amplitude_deg: 68.97354887700902
    alpha_midstroke_deg: 24.628191335237794
    flip_phase_deg: -24.073733959831614
    flip_duration: 0.20025
    floquet_multipliers:
    - [0.1426092642105629, 0.10417351664030527]
    - [0.1426092642105629, -0.10417351664030527]
    - [-0.00010051959110628542, 0.0004326792962791637]
    - [-0.00010051959110628542, -0.0004326792962791637]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.463133620321478e-05}
  stable: true
  collocation_multipliers:
  - [0.1426092642105629, 0.10417351664030527]
  - [0.1426092642105629, -0.10417351664030527]
  - [-0.00010051959110628542, 0.0004326792962791637]
  - [-0.00010051959110628542, -0.0004326792962791637]
  arclength: 35.890254692859436
  newton_iterations: 10
- parameter: 14.558449808688763
  frequency_hz: 14.5584498087
  initial_state: [-0.4095727541685381, -0.9448281902410631, 65.04167373452168, 105.7359845920947]
  metrics:
    stroke_amplitude_deg: 50.83512716505266
    mean_lift_N: 0.037428837982913854
    mean_lift_gf: 3.8166792924101354
    mean_drag_N: 0.02555676391503961
    lift_to_drag: 1.4645374550291863
    lift_coefficient: 1.2964650682632504
    aero_power_W: 0.15967454920235846
    damping_power_W: 0.0034294057594072055
    input_power_W: 0.1630951516761038
    rotation_amplitude_deg: 68.97201194615346
    alpha_midstroke_deg: 24.637311410686742
    flip_phase_deg: -24.120994919078143
    flip_duration: 0.19875
    floquet_multipliers:
    - [0.28225246498294915, 0.08840429495569167]
    - [0.28225246498294915, -0.08840429495569167]
    - [0.003614689274421958, 0.0]
    - [2.0336235331006567e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.397637864395197e-05}
  stable: true
  collocation_multipliers:
  - [0.28225246498294915, 0.08840429495569167]
  - [0.28225246498294915, -0.08840429495569167]
  - [0.003614689274421958, 0.0]
  - [2.0336235331006567e-05, 0.0]
  arclength: 35.96471810733174
  newton_iterations: 5
- parameter: 14.573778173478951
  frequency_hz: 14.5737781735
  initial_state: [-0.41109120598736637, -0.9526523941377273, 64.79377128193205, 112.27852818740155]
  metrics:
    stroke_amplitude_deg: 50.68315859727333
    mean_lift_N: 0.0372449192868808
    mean_lift_gf: 3.7979248047886687
    mean_drag_N: 0.025469366073006445
    lift_to_drag: 1.4623418258672172
    lift_coefficient: 1.2951138683164758
    aero_power_W: 0.15892759374838222
    damping_power_W: 0.0034372524892336462
    input_power_W: 0.162344230643014
    rotation_amplitude_deg: 68.97297442198443
    alpha_midstroke_deg: 24.678718072251794
    flip_phase_deg: -24.214955268459992
    flip_duration: 0.19675000000000004
    floquet_multipliers:
    - [0.12302563142805298, 0.08095481863330901]
    - [0.12302563142805298, -0.08095481863330901]
    - [0.04035356876713611, 0.0]
    - [7.14084709657292e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012698692475985053}
  stable: true
  collocation_multipliers:
  - [0.12302563142805298, 0.08095481863330901]
  - [0.12302563142805298, -0.08095481863330901]
  - [0.04035356876713611, 0.0]
  - [7.14084709657292e-06, 0.0]
  arclength: 36.06152054614574
  newton_iterations: 7
- parameter: 14.584228359562154
  frequency_hz: 14.5842283596
  initial_state: [-0.41229157298015, -0.9581601043905048, 64.67619502762831, 116.12812227071421]
  metrics:
    stroke_amplitude_deg: 50.608498590315605
    mean_lift_N: 0.03715693124874147
    mean_lift_gf: 3.7889525218847893
    mean_drag_N: 0.025413561983404602
    lift_to_drag: 1.462090645656262
    lift_coefficient: 1.2940128583360528
    aero_power_W: 0.15849289869534416
    damping_power_W: 0.003440226152948568
    input_power_W: 0.16195929342608203
    rotation_amplitude_deg: 68.96830789181902
    alpha_midstroke_deg: 24.659123156180257
    flip_phase_deg: -24.2739145570742
    flip_duration: 0.19575
    floquet_multipliers:
    - [0.092143111102336, 0.0]
    - [0.06141047892933241, 0.05925990923862643]
    - [0.06141047892933241, -0.05925990923862643]
    - [9.453037962151024e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00016157503058783}
  stable: true
  collocation_multipliers:
  - [0.092143111102336, 0.0]
  - [0.06141047892933241, 0.05925990923862643]
  - [0.06141047892933241, -0.05925990923862643]
  - [9.453037962151024e-06, 0.0]
  arclength: 36.119602009434146
  newton_iterations: 5
- parameter: 14.591594948963289
  frequency_hz: 14.591594949
  initial_state: [-0.4129999069820277, -0.964417948653457, 64.53334771363195, 121.4422256136945]
  metrics:
    stroke_amplitude_deg: 50.51624083976435
    mean_lift_N: 0.037010004691082746
    mean_lift_gf: 3.773970182588626
    mean_drag_N: 0.025340243249202775
    lift_to_drag: 1.4605228658271507
    lift_coefficient: 1.2923023382046583
    aero_power_W: 0.15805514040484775
    damping_power_W: 0.003450104152587289
    input_power_W: 0.16148949675913354
    rotation_amplitude_deg: 68.97343974927674
    alpha_midstroke_deg: 24.676557857665795
    flip_phase_deg: -24.401875032186314
    flip_duration: 0.1935
    floquet_multipliers:
    - [0.20750442275197561, 0.0]
    - [0.056690499706116296, 0.09465157551754692]
    - [0.056690499706116296, -0.09465157551754692]
    - [2.885389886493984e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.75159290079568e-05}
  stable: true
  collocation_multipliers:
  - [0.20750442275197561, 0.0]
  - [0.056690499706116296, 0.09465157551754692]
  - [0.056690499706116296, -0.09465157551754692]
  - [2.885389886493984e-06, 0.0]
  arclength: 36.195107911709066
  newton_iterations: 5
- parameter: 14.603924436977229
  frequency_hz: 14.603924437
  initial_state: [-0.41449432748165954, -0.9741611411102185, 64.39167843231643, 128.39466166048427]
  metrics:
    stroke_amplitude_deg: 50.419613732784754
    mean_lift_N: 0.03685416540047197
    mean_lift_gf: 3.758078997463147
    mean_drag_N: 0.02523844494180924
    lift_to_drag: 1.460239150448627
    lift_coefficient: 1.2896176519713547
    aero_power_W: 0.15748809453187457
    damping_power_W: 0.003459821896773704
    input_power_W: 0.16096592396475518
    rotation_amplitude_deg: 68.97586437148689
    alpha_midstroke_deg: 24.66402763033912
    flip_phase_deg: -24.569563156100365
    flip_duration: 0.1915
    floquet_multipliers:
    - [0.09900290095153741, 0.0]
    - [-0.049214738677846315, 0.07528936586997383]
    - [-0.049214738677846315, -0.07528936586997383]
    - [9.585594132514155e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011187172827241995}
  stable: true
  collocation_multipliers:
  - [0.09900290095153741, 0.0]
  - [-0.049214738677846315, 0.07528936586997383]
  - [-0.049214738677846315, -0.07528936586997383]
  - [9.585594132514155e-06, 0.0]
  arclength: 36.293265584666464
  newton_iterations: 5
- parameter: 14.610940709312693
  frequency_hz: 14.6109407093
  initial_state: [-0.4155893028056207, -0.988342531458534, 64.31918948405125, 138.89040907616442]
  metrics:
    stroke_amplitude_deg: 50.347106905292684
    mean_lift_N: 0.03662820245979985
    mean_lift_gf: 3.735037190049594
    mean_drag_N: 0.02508048383982432
    lift_to_drag: 1.460426469191131
    lift_coefficient: 1.2841707715219783
    aero_power_W: 0.15703882439519723
    damping_power_W: 0.003481874353581941
    input_power_W: 0.16051925392485922
    rotation_amplitude_deg: 68.98699971207841
    alpha_midstroke_deg: 24.643828501826405
    flip_phase_deg: -24.94392136094372
    flip_duration: 0.1875
    floquet_multipliers:
    - [0.7197356730753757, 0.0]
    - [0.07083355873721553, 0.14691864251559514]
    - [0.07083355873721553, -0.14691864251559514]
    - [4.188295031508859e-07, 0.0]
    stable: true
    periodicity_residual: 0.002079778011282252
  verification: {status: verified, energy_balance_error: -9.000938420939743e-06}
  stable: true
  collocation_multipliers:
  - [1.0573715835912918, 0.0]
  - [0.062180193599190005, 0.12744983283548378]
  - [0.062180193599190005, -0.12744983283548378]
  - [3.826292738974268e-07, 0.0]
  arclength: 36.42087055951108
  newton_iterations: 7
- parameter: 14.612679188494587
  frequency_hz: 14.6126791885
  initial_state: [-0.41611104197245663, -0.996886555195865, 64.33794134943588, 144.900835636569]
  metrics:
    stroke_amplitude_deg: 50.3367511427657
    mean_lift_N: 0.03651750461418987
    mean_lift_gf: 3.7237491512585716
    mean_drag_N: 0.024987322851902104
    lift_to_drag: 1.4614412608596066
    lift_coefficient: 1.2805118478085122
    aero_power_W: 0.15691080870782398
    damping_power_W: 0.0034950983264743322
    input_power_W: 0.16040319034626188
    rotation_amplitude_deg: 68.99846646872649
    alpha_midstroke_deg: 24.703563254264555
    flip_phase_deg: -25.1912197751406
    flip_duration: 0.18550000000000003
    floquet_multipliers:
    - [1.006153881142283, 0.0]
    - [0.07996698972215119, 0.15772545495602447]
    - [0.07996698972215119, -0.15772545495602447]
    - [2.6460310960666546e-07, 0.0]
    stable: false
    periodicity_residual: 0.000511622458815352
  verification: {status: verified, energy_balance_error: -1.6936620964740394e-05}
  stable: false
  collocation_multipliers:
  - [0.8275667280760295, 0.0]
  - [0.08031083209714365, 0.16536557902293358]
  - [0.08031083209714365, -0.16536557902293358]
  - [3.057114913579429e-07, 0.0]
  arclength: 36.49743354441785
  newton_iterations: 5
- parameter: 14.609192476909358
  frequency_hz: 14.6091924769
  initial_state: [-0.41633965685849794, -1.0086951351370612, 64.4647413462564, 153.14325835285422]
  metrics:
    stroke_amplitude_deg: 50.37450600763067
    mean_lift_N: 0.03638537114398621
    mean_lift_gf: 3.7102752870742006
    mean_drag_N: 0.024852332506869496
    lift_to_drag: 1.464062624058681
    lift_coefficient: 1.2745748885841275
    aero_power_W: 0.1569768762669166
    damping_power_W: 0.003515677917294658
    input_power_W: 0.1604880263272756
    rotation_amplitude_deg: 69.01468056192195
    alpha_midstroke_deg: 24.732270124707675
    flip_phase_deg: -25.60304398157885
    flip_duration: 0.18250000000000002
    floquet_multipliers:
    - [1.7112903996862747, 0.0]
    - [0.09316920399219913, 0.16456568324361967]
    - [0.09316920399219913, -0.16456568324361967]
    - [1.4206207439341962e-07, 0.0]
    stable: false
    periodicity_residual: 0.0018407832348385806
  verification: {status: verified, energy_balance_error: -2.8213051398677922e-05}
  stable: false
  collocation_multipliers:
  - [1.3813806846460315, 0.0]
  - [0.10761850875102523, 0.17740367476141417]
  - [0.10761850875102523, -0.17740367476141417]
  - [1.4978284948902134e-07, 0.0]
  arclength: 36.59696542479665
  newton_iterations: 5
- parameter: 14.593710013594844
  frequency_hz: 14.5937100136
  initial_state: [-0.41580568926274514, -1.0256119679770883, 64.84835838046897, 164.80069638671304]
  metrics:
    stroke_amplitude_deg: 50.53211985885709
    mean_lift_N: 0.03624290021993211
    mean_lift_gf: 3.6957472959606092
    mean_drag_N: 0.02464944598328804
    lift_to_drag: 1.4703332579768429
    lift_coefficient: 1.2643550711694955
    aero_power_W: 0.15757299921401358
    damping_power_W: 0.0035488480905159435
    input_power_W: 0.16110327599848812
    rotation_amplitude_deg: 69.04803366736904
    alpha_midstroke_deg: 24.70722670638603
    flip_phase_deg: -26.32224043981216
    flip_duration: 0.17800000000000002
    floquet_multipliers:
    - [10.755508535678564, 0.0]
    - [0.07480292815530967, 0.13905899857026385]
    - [0.07480292815530967, -0.13905899857026385]
    - [3.2743075806421766e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011527578149048991}
  stable: false
  collocation_multipliers:
  - [10.755508535678564, 0.0]
  - [0.07480292815530967, 0.13905899857026385]
  - [0.07480292815530967, -0.13905899857026385]
  - [3.2743075806421766e-08, 0.0]
  arclength: 36.72635686928909
  newton_iterations: 7
- parameter: 14.588882378874429
  frequency_hz: 14.5888823789
  initial_state: [-0.41569810183968897, -1.0313547784784503, 64.99313220170114, 168.4815983549551]
  metrics:
    stroke_amplitude_deg: 50.592428043375534
    mean_lift_N: 0.03620823171342203
    mean_lift_gf: 3.6922120921438033
    mean_drag_N: 0.024582965540051127
    lift_to_drag: 1.47289925840846
    lift_coefficient: 1.2609701210131754
    aero_power_W: 0.15778874690942224
    damping_power_W: 0.0035583310281039233
    input_power_W: 0.16134793133372174
    rotation_amplitude_deg: 69.05623462546093
    alpha_midstroke_deg: 24.74062293255991
    flip_phase_deg: -26.55610239325192
    flip_duration: 0.17675
    floquet_multipliers:
    - [11.959272274090075, 0.0]
    - [0.09199930647875289, 0.14677924528926664]
    - [0.09199930647875289, -0.14677924528926664]
    - [2.6484052944577673e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.289167258158101e-06}
  stable: false
  collocation_multipliers:
  - [11.959272274090075, 0.0]
  - [0.09199930647875289, 0.14677924528926664]
  - [0.09199930647875289, -0.14677924528926664]
  - [2.6484052944577673e-08, 0.0]
  arclength: 36.76517430263682
  newton_iterations: 5
- parameter: 14.63934504222648
  frequency_hz: 14.6393450422
  initial_state: [-0.4149918259024934, -1.096451892579882, 64.76365932612883, 206.14106981172145]
  metrics:
    stroke_amplitude_deg: 50.01054610058374
    mean_lift_N: 0.03542787095537851
    mean_lift_gf: 3.6126374404489314
    mean_drag_N: 0.02408447177783521
    lift_to_drag: 1.470983930317399
    lift_coefficient: 1.2539815229855305
    aero_power_W: 0.15576129545724307
    damping_power_W: 0.0035585220497635693
    input_power_W: 0.15933503280749395
    rotation_amplitude_deg: 69.0610065625322
    alpha_midstroke_deg: 24.80487740116992
    flip_phase_deg: -27.745746883614007
    flip_duration: 0.18275000000000002
    floquet_multipliers:
    - [0.10660097153108106, 0.2353058630575571]
    - [0.10660097153108106, -0.2353058630575571]
    - [0.16242234593479113, 0.0]
    - [1.1406378087572103e-06, 0.0]
    stable: true
    periodicity_residual: 0.000870839861122729
  verification: {status: verified, energy_balance_error: 9.549249916489453e-05}
  stable: true
  collocation_multipliers:
  - [0.13733828254166686, 0.2202969109239013]
  - [0.13733828254166686, -0.2202969109239013]
  - [0.11431080041888682, 0.0]
  - [1.6196253043385464e-06, 0.0]
  arclength: 36.81563696598887
  newton_iterations: 5
- parameter: 14.66396949121418
  frequency_hz: 14.6639694912
  initial_state: [-0.41573649031971827, -1.1036788619277964, 64.40939443774926, 209.43253746201881]
  metrics:
    stroke_amplitude_deg: 49.75000281063528
    mean_lift_N: 0.03528231486236392
    mean_lift_gf: 3.597794849654461
    mean_drag_N: 0.024071593447064037
    lift_to_drag: 1.4657241092058753
    lift_coefficient: 1.257709456940792
    aero_power_W: 0.1547312862943077
    damping_power_W: 0.003545010964907467
    input_power_W: 0.15828228202373978
    rotation_amplitude_deg: 69.04613783440537
    alpha_midstroke_deg: 24.822052106568613
    flip_phase_deg: -27.6051172987549
    flip_duration: 0.18650000000000003
    floquet_multipliers:
    - [0.09319066143083468, 0.24068967137233607]
    - [0.09319066143083468, -0.24068967137233607]
    - [0.17961117834253762, 0.0]
    - [1.0678834016767825e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.781070406671738e-05}
  stable: true
  collocation_multipliers:
  - [0.09319066143083468, 0.24068967137233607]
  - [0.09319066143083468, -0.24068967137233607]
  - [0.17961117834253762, 0.0]
  - [1.0678834016767825e-06, 0.0]
  arclength: 36.88123842834654
  newton_iterations: 4
- parameter: 14.696091625464032
  frequency_hz: 14.6960916255
  initial_state: [-0.41670078041362074, -1.1132595571945505, 63.95125168136804, 213.6769471957159]
  metrics:
    stroke_amplitude_deg: 49.4141411919715
    mean_lift_N: 0.03509205877911158
    mean_lift_gf: 3.578394128383452
    mean_drag_N: 0.02405144483044991
    lift_to_drag: 1.4590416096202212
    lift_coefficient: 1.2624529853898352
    aero_power_W: 0.15338457755772436
    damping_power_W: 0.0035275073048056617
    input_power_W: 0.156918521555437
    rotation_amplitude_deg: 69.02358803965411
    alpha_midstroke_deg: 24.756133742100417
    flip_phase_deg: -27.4215093060775
    flip_duration: 0.1925
    floquet_multipliers:
    - [0.09882825438360747, 0.23696328623966112]
    - [0.09882825438360747, -0.23696328623966112]
    - [0.19951869448868217, 0.0]
    - [1.075600736235526e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.101933183655884e-05}
  stable: true
  collocation_multipliers:
  - [0.09882825438360747, 0.23696328623966112]
  - [0.09882825438360747, -0.23696328623966112]
  - [0.19951869448868217, 0.0]
  - [1.075600736235526e-06, 0.0]
  arclength: 36.96652032941151
  newton_iterations: 4
- parameter: 14.73852850503369
  frequency_hz: 14.738528505
  initial_state: [-0.4179899794166953, -1.126329521354429, 63.3585758325423, 219.26196999274956]
  metrics:
    stroke_amplitude_deg: 48.97945275055429
    mean_lift_N: 0.03483989875406677
    mean_lift_gf: 3.5526809618031407
    mean_drag_N: 0.02402156253130094
    lift_to_drag: 1.4503593889310553
    lift_coefficient: 1.2683915705404862
    aero_power_W: 0.15163121409059194
    damping_power_W: 0.003505694257969776
    input_power_W: 0.15514053065657196
    rotation_amplitude_deg: 68.99619962972295
    alpha_midstroke_deg: 24.777440119718538
    flip_phase_deg: -27.182875840613004
    flip_duration: 0.20325000000000001
    floquet_multipliers:
    - [0.1938747451679071, 0.17013745385342885]
    - [0.1938747451679071, -0.17013745385342885]
    - [0.07510187317489947, 0.0]
    - [3.0885358388822716e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.3348560140404577e-05}
  stable: true
  collocation_multipliers:
  - [0.1938747451679071, 0.17013745385342885]
  - [0.1938747451679071, -0.17013745385342885]
  - [0.07510187317489947, 0.0]
  - [3.0885358388822716e-06, 0.0]
  arclength: 37.07738680079596
  newton_iterations: 5
- parameter: 14.796641602233931
  frequency_hz: 14.7966416022
  initial_state: [-0.419682287666137, -1.1446344531616226, 62.61913552601551, 223.62865209100013]
  metrics:
    stroke_amplitude_deg: 48.39526902614191
    mean_lift_N: 0.03449429187729694
    mean_lift_gf: 3.517438868247255
    mean_drag_N: 0.02397131145889452
    lift_to_drag: 1.438982257455834
    lift_coefficient: 1.2762262669715152
    aero_power_W: 0.14925082967175732
    damping_power_W: 0.003477232592645226
    input_power_W: 0.15273685134452947
    rotation_amplitude_deg: 68.9605580791212
    alpha_midstroke_deg: 24.758566486139948
    flip_phase_deg: -26.859361499699606
    flip_duration: 0.27175000000000005
    floquet_multipliers:
    - [0.555094960242395, 0.0]
    - [0.0035132141347452434, 0.24016864297896762]
    - [0.0035132141347452434, -0.24016864297896762]
    - [5.255816431715852e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.75439394589697e-05}
  stable: true
  collocation_multipliers:
  - [0.555094960242395, 0.0]
  - [0.0035132141347452434, 0.24016864297896762]
  - [0.0035132141347452434, -0.24016864297896762]
  - [5.255816431715852e-07, 0.0]
  arclength: 37.221513213595756
  newton_iterations: 7
- parameter: 14.830710454058316
  frequency_hz: 14.8307104541
  initial_state: [-0.42044916822984196, -1.1546512613287145, 62.30442453422866, 218.56471139011686]
  metrics:
    stroke_amplitude_deg: 48.04516631972228
    mean_lift_N: 0.03428202283462123
    mean_lift_gf: 3.4957934498142818
    mean_drag_N: 0.023945353383580562
    lift_to_drag: 1.4316774651623463
    lift_coefficient: 1.2810193697744587
    aero_power_W: 0.14784926857937103
    damping_power_W: 0.003460768375074878
    input_power_W: 0.15130153036786495
    rotation_amplitude_deg: 68.94097473004508
    alpha_midstroke_deg: 24.748805830773332
    flip_phase_deg: -26.657810704926803
    flip_duration: 0.27
    floquet_multipliers:
    - [0.44826364003277186, 0.0]
    - [0.12396179205967034, 0.0]
    - [0.020798954385329204, 0.0]
    - [1.556341900661457e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.6222739851174985e-05}
  stable: true
  collocation_multipliers:
  - [0.44826364003277186, 0.0]
  - [0.12396179205967034, 0.0]
  - [0.020798954385329204, 0.0]
  - [1.556341900661457e-05, 0.0]
  arclength: 37.307989061275634
  newton_iterations: 7
- parameter: 14.855116767528406
  frequency_hz: 14.8551167675
  initial_state: [-0.42104155508687136, -1.161856858478727, 62.15176780427173, 210.972234683898]
  metrics:
    stroke_amplitude_deg: 47.80044307599732
    mean_lift_N: 0.03413103617216825
    mean_lift_gf: 3.480397095049609
    mean_drag_N: 0.02392254533072659
    lift_to_drag: 1.4267309644651263
    lift_coefficient: 1.2842396076012061
    aero_power_W: 0.14685645512922266
    damping_power_W: 0.0034496362743314454
    input_power_W: 0.15029063616783986
    rotation_amplitude_deg: 68.9272808204679
    alpha_midstroke_deg: 24.775316138362665
    flip_phase_deg: -26.519491350422562
    flip_duration: 0.26875
    floquet_multipliers:
    - [0.23131293089756932, 0.0776471539351379]
    - [0.23131293089756932, -0.0776471539351379]
    - [0.03776728467652017, 0.0]
    - [8.488592093724355e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010283565302754035}
  stable: true
  collocation_multipliers:
  - [0.23131293089756932, 0.0776471539351379]
  - [0.23131293089756932, -0.0776471539351379]
  - [0.03776728467652017, 0.0]
  - [8.488592093724355e-06, 0.0]
  arclength: 37.35987456988356
  newton_iterations: 6
- parameter: 14.87580923838587
  frequency_hz: 14.8758092384
  initial_state: [-0.42173755759360154, -1.1684530977427252, 62.106576958288585, 200.64141663634607]
  metrics:
    stroke_amplitude_deg: 47.606927256464374
    mean_lift_N: 0.034008370732595584
    mean_lift_gf: 3.467888701299178
    mean_drag_N: 0.023894987510182493
    lift_to_drag: 1.4232428754400237
    lift_coefficient: 1.2864617973483072
    aero_power_W: 0.14602769769214768
    damping_power_W: 0.0034409869481258197
    input_power_W: 0.1494727364472162
    rotation_amplitude_deg: 68.91442112077537
    alpha_midstroke_deg: 24.837001874326855
    flip_phase_deg: -26.419527710843614
    flip_duration: 0.26725000000000004
    floquet_multipliers:
    - [0.28717793734489533, 0.0]
    - [0.21994775453868148, 0.0]
    - [0.039451910980696746, 0.0]
    - [7.703901783527232e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7107331002334743e-05}
  stable: true
  collocation_multipliers:
  - [0.28717793734489533, 0.0]
  - [0.21994775453868148, 0.0]
  - [0.039451910980696746, 0.0]
  - [7.703901783527232e-06, 0.0]
  arclength: 37.41176007849148
  newton_iterations: 5
- parameter: 14.904515337147927
  frequency_hz: 14.9045153371
  initial_state: [-0.42231484024007393, -1.1757834091931842, 62.013950607058085, 184.4298683881964]
  metrics:
    stroke_amplitude_deg: 47.316412079457734
    mean_lift_N: 0.03382517173974322
    mean_lift_gf: 3.4492076029778995
    mean_drag_N: 0.023866580547132074
    lift_to_drag: 1.4172609131393905
    lift_coefficient: 1.2903075963929291
    aero_power_W: 0.14485286216190338
    damping_power_W: 0.003428211121111222
    input_power_W: 0.1482731405737938
    rotation_amplitude_deg: 68.89569500364352
    alpha_midstroke_deg: 24.847559745966517
    flip_phase_deg: -26.25309181291365
    flip_duration: 0.2655
    floquet_multipliers:
    - [0.09198233885634476, 0.24047468873186512]
    - [0.09198233885634476, -0.24047468873186512]
    - [0.1753611638118592, 0.0]
    - [1.6557630524285268e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.350064880337984e-05}
  stable: true
  collocation_multipliers:
  - [0.09198233885634476, 0.24047468873186512]
  - [0.09198233885634476, -0.24047468873186512]
  - [0.1753611638118592, 0.0]
  - [1.6557630524285268e-06, 0.0]
  arclength: 37.47921123968179
  newton_iterations: 5
- parameter: 14.937815174330245
  frequency_hz: 14.9378151743
  initial_state: [-0.4232398122144312, -1.1841996928374603, 62.034236524836516, 158.10111198099267]
  metrics:
    stroke_amplitude_deg: 46.999198030381955
    mean_lift_N: 0.033619032418714
    mean_lift_gf: 3.428187242199324
    mean_drag_N: 0.023822840545210142
    lift_to_drag: 1.4112100677042687
    lift_coefficient: 1.2940251676224312
    aero_power_W: 0.14351798916335784
    damping_power_W: 0.003414914675009679
    input_power_W: 0.14693717807769702
    rotation_amplitude_deg: 68.87624001009873
    alpha_midstroke_deg: 24.834940364235468
    flip_phase_deg: -26.084690625744862
    flip_duration: 0.26375000000000004
    floquet_multipliers:
    - [0.28612065893804217, 0.0]
    - [0.033494766291255695, 0.2539855458110309]
    - [0.033494766291255695, -0.2539855458110309]
    - [1.0547159334810617e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9088889452050258e-05}
  stable: true
  collocation_multipliers:
  - [0.28612065893804217, 0.0]
  - [0.033494766291255695, 0.2539855458110309]
  - [0.033494766291255695, -0.2539855458110309]
  - [1.0547159334810617e-06, 0.0]
  arclength: 37.566897749229184
  newton_iterations: 5
- parameter: 14.982487004824005
  frequency_hz: 14.9824870048
  initial_state: [-0.4242510812554824, -1.192776490037974, 62.090919492580234, 116.23828975875418]
  metrics:
    stroke_amplitude_deg: 46.565265549239164
    mean_lift_N: 0.03333308357210148
    mean_lift_gf: 3.399028574702011
    mean_drag_N: 0.02376610256620372
    lift_to_drag: 1.4025473246716673
    lift_coefficient: 1.2992600206636373
    aero_power_W: 0.14172164148181499
    damping_power_W: 0.003397528151053671
    input_power_W: 0.1451194192414332
    rotation_amplitude_deg: 68.85034564735231
    alpha_midstroke_deg: 24.841227341666176
    flip_phase_deg: -25.848695081739034
    flip_duration: 0.261
    floquet_multipliers:
    - [0.4431335242464789, 0.0]
    - [0.00398407313470194, 0.25110917948294587]
    - [0.00398407313470194, -0.25110917948294587]
    - [8.30675469144421e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7200217989715537e-06}
  stable: true
  collocation_multipliers:
  - [0.4431335242464789, 0.0]
  - [0.00398407313470194, 0.25110917948294587]
  - [0.00398407313470194, -0.25110917948294587]
  - [8.30675469144421e-07, 0.0]
  arclength: 37.6808902116408
  newton_iterations: 7
- parameter: 15.0
  frequency_hz: 15.0
  initial_state: [-0.4247700132047915, -1.1955927267357784, 62.16650767740241, 96.05906978395173]
  metrics:
    stroke_amplitude_deg: 46.404319325997186
    mean_lift_N: 0.03322416543032556
    mean_lift_gf: 3.387922015196378
    mean_drag_N: 0.02373830306457445
    lift_to_drag: 1.3996015359626617
    lift_coefficient: 1.300970114655411
    aero_power_W: 0.14102842024460968
    damping_power_W: 0.003391402015597874
    input_power_W: 0.14443202389392934
    rotation_amplitude_deg: 68.84043170216437
    alpha_midstroke_deg: 24.856903529392383
    flip_phase_deg: -25.768325502999424
    flip_duration: 0.26
    floquet_multipliers:
    - [0.09569449643487718, 0.23706036139736122]
    - [0.09569449643487718, -0.23706036139736122]
    - [0.14573318699285365, 0.0]
    - [2.5378714290485374e-06, 0.0]
    stable: true
    periodicity_residual: 0.009434695235157123
  verification: {status: verified, energy_balance_error: 8.448011315513673e-05}
  stable: true
  collocation_multipliers:
  - [0.05428665583228674, 0.24934011097757203]
  - [0.05428665583228674, -0.24934011097757203]
  - [0.2305148586698053, 0.0]
  - [1.6349010704799874e-06, 0.0]
  arclength: 37.72843798379302
  newton_iterations: 6
