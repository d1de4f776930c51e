format: thorax-ocp-result/1
name: sweep_case_a
status: {success: true, message: 'branch traced from 5 to 15: 366 points (354 unverified, 12 verified),
    9 folds', code: complete}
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
    solve_time_s: 1.479757934997906
    start: harmonic balance + CVODES cycles
    mesh: adapted
    attempts: ['adapted: Solve_Succeeded (1 it)']
    total_time_s: 2.206875055002456
  continuation: {corrector: Newton (condensed collocation), time_s: 16.88590655200096, jacobian_evaluations: 2224,
    rejected_steps: 107, folds_stepped_over: 5, points: 366, continuation_time_s: 16.88597776100505, start_time_s: 2.4427410359930946,
    start: harmonic balance + CVODES cycles, verification_time_s: 30.563078339997446, total_time_s: 49.89179713699559}
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 1.844604664001963
  wall_time_s: 51.743276135995984
  date: '2026-12-16T15:45:35Z'
sweep:
  parameter: frequency_hz
  key_path: model.excitation.frequency_hz
  points: 366
  special_points:
  - kind: fold
    parameter: 6.837154302573437
    frequency_hz: 6.83715430257
    between_points: [12, 13]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 41.62892261340639
    mean_lift_gf: 0.7339433342362229
    aero_power_W: 0.013424035041215397
    collocation_multipliers:
    - [1.00000000002243, 0.0]
    - [0.3419583119181246, 0.0]
    - [0.0004014805171105759, 0.0]
    - [2.6441330254224087e-05, 0.0]
    floquet_multipliers:
    - [0.997042390586331, 0.0]
    - [0.34211407192336707, 0.0]
    - [2.6532651632303644e-05, 0.0]
    - [0.00039942107538669755, 0.0]
    periodicity_residual: 5.691198300634851e-07
  - kind: fold
    parameter: 6.835247605866704
    frequency_hz: 6.83524760587
    between_points: [15, 16]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 41.72071387123249
    mean_lift_gf: 0.7370955608983425
    aero_power_W: 0.013571187118090671
    collocation_multipliers:
    - [0.999999999995576, 0.0]
    - [0.29046256502728424, 0.0]
    - [0.0009873932345240493, 0.0]
    - [1.1662338334723601e-05, 0.0]
    floquet_multipliers:
    - [0.9971909857654362, 0.0]
    - [0.2907874962291538, 0.0]
    - [0.0009815929223615598, 0.0]
    - [1.1703507794262996e-05, 0.0]
    periodicity_residual: 3.249447244980124e-06
  - kind: branch_point
    parameter: 9.296908379175884
    frequency_hz: 9.29690837918
    between_points: [152, 153]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 63.22897699402483
    mean_lift_gf: 2.495956566269922
    aero_power_W: 0.07350425734916163
    collocation_multipliers:
    - [0.09526605022005719, 0.1677245572457186]
    - [0.09526605022005719, -0.1677245572457186]
    - [0.0016974637207425346, 0.0]
    - [9.290871483004852e-07, 0.0]
    floquet_multipliers:
    - [0.030231177500705777, 0.17644285881941107]
    - [0.030231177500705777, -0.17644285881941107]
    - [0.00044813641037526125, 0.0]
    - [4.023350625276093e-06, 0.0]
    periodicity_residual: 0.0001688576691191069
  - kind: branch_point
    parameter: 9.377734615762952
    frequency_hz: 9.37773461576
    between_points: [153, 154]
    located: false
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 63.57431657476105
    mean_lift_gf: 2.5854242946361516
    aero_power_W: 0.07677758500583631
    collocation_multipliers:
    - [-0.04217265516264465, 0.11464094032003082]
    - [-0.04217265516264465, -0.11464094032003082]
    - [0.003011340781341618, 0.0]
    - [1.0601298291747343e-06, 0.0]
    floquet_multipliers:
    - [-0.031039852795429517, 0.14129532614317705]
    - [-0.031039852795429517, -0.14129532614317705]
    - [0.0045474993673474285, 0.0]
    - [4.971892878099372e-07, 0.0]
    periodicity_residual: 0.0006239691223073756
  - kind: fold
    parameter: 12.106116681931526
    frequency_hz: 12.1061166819
    between_points: [298, 299]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 70.89208108114185
    mean_lift_gf: 5.067400105242335
    aero_power_W: 0.213551308454386
    collocation_multipliers:
    - [0.9968861107764926, 0.0]
    - [0.13667523008184143, 0.0]
    - [0.10229152021380887, 0.0]
    - [1.5695985222995812e-09, 0.0]
    floquet_multipliers:
    - [0.44847952158650084, 0.0]
    - [0.12147803186247055, 0.016599224214633623]
    - [0.12147803186247055, -0.016599224214633623]
    - [3.159262317726155e-09, 0.0]
    periodicity_residual: 0.0015260385447962714
  - kind: fold
    parameter: 12.824844020140748
    frequency_hz: 12.8248440201
    between_points: [312, 313]
    located: false
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 67.02496376013323
    mean_lift_gf: 5.0108938674172325
    aero_power_W: 0.21858549553312992
    collocation_multipliers:
    - [5.611879484184182, 0.0]
    - [0.18058429775131696, 0.0]
    - [0.06913379538791932, 0.0]
    - [1.22959381166153e-09, 0.0]
    floquet_multipliers:
    - [0.9146732416758202, 0.0]
    - [0.18854460005875395, 0.0]
    - [0.0797557503909274, 0.0]
    - [6.09017414836252e-09, 0.0]
    periodicity_residual: 0.004524178058520764
  - kind: fold
    parameter: 12.823264136480887
    frequency_hz: 12.8232641365
    between_points: [314, 315]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 67.0196974405522
    mean_lift_gf: 5.007528340596119
    aero_power_W: 0.21855788927031783
    collocation_multipliers:
    - [0.9999999999828562, 0.0]
    - [0.19801747560344224, 0.0]
    - [0.031019877190911614, 0.0]
    - [1.4062923735598472e-08, 0.0]
    floquet_multipliers:
    - [0.3467228601450951, 0.0]
    - [0.2173540654377982, 0.0]
    - [0.038459918168150316, 0.0]
    - [2.9078492189563176e-08, 0.0]
    periodicity_residual: 0.0008732981080427377
  - kind: fold
    parameter: 12.823264136480887
    frequency_hz: 12.8232641365
    between_points: [314, 315]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 67.0196974405522
    mean_lift_gf: 5.007528340596119
    aero_power_W: 0.21855788927031783
    collocation_multipliers:
    - [0.9999999999828562, 0.0]
    - [0.19801747560344224, 0.0]
    - [0.031019877190911614, 0.0]
    - [1.4062923735598472e-08, 0.0]
    floquet_multipliers:
    - [0.3467228601450951, 0.0]
    - [0.2173540654377982, 0.0]
    - [0.038459918168150316, 0.0]
    - [2.9078492189563176e-08, 0.0]
    periodicity_residual: 0.0008732981080427377
  - kind: fold
    parameter: 13.420023717264383
    frequency_hz: 13.4200237173
    between_points: [336, 337]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 62.20699944748197
    mean_lift_gf: 4.765927779312979
    aero_power_W: 0.20647533234411897
    collocation_multipliers:
    - [0.9999999999566604, 0.0]
    - [0.09029582156478838, 0.07305221474799309]
    - [0.09029582156478838, -0.07305221474799309]
    - [2.203241534981195e-08, 0.0]
    floquet_multipliers:
    - [0.39293887693409746, 0.0]
    - [0.09146913878925056, 0.10398641762790484]
    - [0.09146913878925056, -0.10398641762790484]
    - [3.9061313489319855e-08, 0.0]
    periodicity_residual: 0.02677647319676656
  - kind: fold
    parameter: 13.962310326207213
    frequency_hz: 13.9623103262
    between_points: [347, 348]
    located: false
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 56.961656726158715
    mean_lift_gf: 4.354227745527766
    aero_power_W: 0.18618931797048727
    collocation_multipliers:
    - [1.1996441663686714, 0.0]
    - [0.07236609642134484, 0.056624392681179164]
    - [0.07236609642134484, -0.056624392681179164]
    - [1.2225249493848497e-07, 0.0]
    floquet_multipliers:
    - [0.38728921521135184, 0.0]
    - [0.06799968080767477, 0.0712230269660371]
    - [0.06799968080767477, -0.0712230269660371]
    - [3.2531911482262243e-07, 0.0]
    periodicity_residual: 0.001024107921617636
  - kind: fold
    parameter: 14.596474959165892
    frequency_hz: 14.5964749592
    between_points: [358, 359]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 50.47622959580648
    mean_lift_gf: 3.7676647638184844
    aero_power_W: 0.15782608012446314
    collocation_multipliers:
    - [0.9999999999726794, 0.0]
    - [0.06429176825092908, 0.07442269695960589]
    - [0.06429176825092908, -0.07442269695960589]
    - [7.693992463264954e-07, 0.0]
    floquet_multipliers:
    - [0.36602926105980577, 0.0]
    - [0.06479399463195805, 0.09600436958451956]
    - [0.06479399463195805, -0.09600436958451956]
    - [1.4797902706143133e-06, 0.0]
    periodicity_residual: 0.0007736772263341889
  peaks:
    stroke_amplitude: {value_deg: 72.32616780020614, parameter: 11.312091937486185, frequency_hz: 11.312091937498503,
      stable: true}
    mean_lift: {value_gf: 5.102681612273365, parameter: 12.553233335252813, frequency_hz: 12.553233335289118,
      stable: true}
  jumps: []
  hysteresis_band: null
orbits:
- parameter: 5.0
  frequency_hz: 5.0
  initial_state: [0.5899598035020104, 0.10220760959875855, 1.4582748666739993, 36.31082087273579]
  metrics:
    stroke_amplitude_deg: 33.95149914000206
    mean_lift_N: 0.002889872117771587
    mean_lift_gf: 0.2946849451924548
    mean_drag_N: 0.0041346267574482705
    lift_to_drag: 0.698943891988718
    lift_coefficient: 1.9025377221511153
    aero_power_W: 0.006255181302084352
    damping_power_W: 8.496801161238102e-05
    input_power_W: 0.00634014931370622
    rotation_amplitude_deg: 46.67614864793724
    alpha_midstroke_deg: 44.59666682163029
    flip_phase_deg: 11.532302923598234
    flip_duration: 0.39325
    floquet_multipliers:
    - [0.054613522657346814, 0.0]
    - [0.017337023871580846, 0.0]
    - [-0.00044097532620535887, 0.001246516193877629]
    - [-0.00044097532620535887, -0.001246516193877629]
    stable: true
    periodicity_residual: 1.0428329179852089e-08
  verification: {status: verified, energy_balance_error: 1.4963176669919355e-12}
  stable: true
  collocation_multipliers:
  - [0.05461335448469875, 0.0]
  - [0.017340406223242257, 0.0]
  - [-0.0004409917017933101, 0.0012463296910166525]
  - [-0.0004409917017933101, -0.0012463296910166525]
  arclength: 0.0
  newton_iterations: 1
- parameter: 5.03685377067155
  frequency_hz: 5.03685377067
  initial_state: [0.5930065388029068, 0.09285817169942341, 1.3404357524119572, 38.12923531247325]
  metrics:
    stroke_amplitude_deg: 34.09589461717763
    mean_lift_N: 0.0029584138448696556
    mean_lift_gf: 0.3016742562311957
    mean_drag_N: 0.0041927164030868425
    lift_to_drag: 0.7056079067717423
    lift_coefficient: 1.9030431336932792
    aero_power_W: 0.006380865321319901
    damping_power_W: 9.001160388804885e-05
    input_power_W: 0.006470876925218252
    rotation_amplitude_deg: 46.96488430980935
    alpha_midstroke_deg: 44.41678788172155
    flip_phase_deg: 10.095052530991719
    flip_duration: 0.39325
    floquet_multipliers:
    - [0.030126609174193505, 0.009725677643675186]
    - [0.030126609174193505, -0.009725677643675186]
    - [-0.0002545525474819694, 0.0012478436065325883]
    - [-0.0002545525474819694, -0.0012478436065325883]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5921642500304227e-12}
  stable: true
  collocation_multipliers:
  - [0.030126609174193505, 0.009725677643675186]
  - [0.030126609174193505, -0.009725677643675186]
  - [-0.0002545525474819694, 0.0012478436065325883]
  - [-0.0002545525474819694, -0.0012478436065325883]
  arclength: 0.05
  newton_iterations: 2
- parameter: 5.08466176699888
  frequency_hz: 5.084661767
  initial_state: [0.5971643014013798, 0.07777722355730293, 1.2261125046012407, 40.37611091422707]
  metrics:
    stroke_amplitude_deg: 34.30708918165965
    mean_lift_N: 0.0030494339611015046
    mean_lift_gf: 0.31095572505407093
    mean_drag_N: 0.00426942130186847
    lift_to_drag: 0.7142499522750191
    lift_coefficient: 1.901253047463089
    aero_power_W: 0.006548847092467539
    damping_power_W: 9.656606008403769e-05
    input_power_W: 0.006645413152564382
    rotation_amplitude_deg: 47.2755057533662
    alpha_midstroke_deg: 44.19665908088466
    flip_phase_deg: 8.391314721077627
    flip_duration: 0.39325
    floquet_multipliers:
    - [0.019415692938315354, 0.02858502558201236]
    - [0.019415692938315354, -0.02858502558201236]
    - [-3.508516490265476e-05, 0.0011523129065512648]
    - [-3.508516490265476e-05, -0.0011523129065512648]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9270128385253177e-12}
  stable: true
  collocation_multipliers:
  - [0.019415692938315354, 0.02858502558201236]
  - [0.019415692938315354, -0.02858502558201236]
  - [-3.508516490265476e-05, 0.0011523129065512648]
  - [-3.508516490265476e-05, -0.0011523129065512648]
  arclength: 0.115
  newton_iterations: 2
- parameter: 5.147057174368992
  frequency_hz: 5.14705717437
  initial_state: [0.6027310979088646, 0.05411167532149984, 1.1465720492925635, 43.02828604785269]
  metrics:
    stroke_amplitude_deg: 34.60652925784625
    mean_lift_N: 0.0031716305589612275
    mean_lift_gf: 0.32341631025490125
    mean_drag_N: 0.004369826699823234
    lift_to_drag: 0.7258023662790848
    lift_coefficient: 1.896535991820864
    aero_power_W: 0.006775030860917946
    damping_power_W: 0.00010500975381548684
    input_power_W: 0.006880040614755036
    rotation_amplitude_deg: 47.59172279048512
    alpha_midstroke_deg: 44.02004991229753
    flip_phase_deg: 6.491581309736278
    flip_duration: 0.39275000000000004
    floquet_multipliers:
    - [0.0011818594093045889, 0.04100375715719533]
    - [0.0011818594093045889, -0.04100375715719533]
    - [0.00013415574809581672, 0.0009492021696339896]
    - [0.00013415574809581672, -0.0009492021696339896]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.140048819597941e-12}
  stable: true
  collocation_multipliers:
  - [0.0011818594093045889, 0.04100375715719533]
  - [0.0011818594093045889, -0.04100375715719533]
  - [0.00013415574809581672, 0.0009492021696339896]
  - [0.00013415574809581672, -0.0009492021696339896]
  arclength: 0.1995
  newton_iterations: 2
- parameter: 5.229377667279022
  frequency_hz: 5.22937766728
  initial_state: [0.6099409342776051, 0.018563760157843903, 1.1558843691522844, 45.94141627977081]
  metrics:
    stroke_amplitude_deg: 35.011922313662154
    mean_lift_N: 0.003338012233701673
    mean_lift_gf: 0.34038251938242653
    mean_drag_N: 0.004499160909349313
    lift_to_drag: 0.7419188379693736
    lift_coefficient: 1.8891592416794685
    aero_power_W: 0.007081880473991623
    damping_power_W: 0.0001158079600323269
    input_power_W: 0.007197688434150065
    rotation_amplitude_deg: 47.902288858715636
    alpha_midstroke_deg: 43.82565371935816
    flip_phase_deg: 4.5091513619812575
    flip_duration: 0.391
    floquet_multipliers:
    - [-0.027290375088195085, 0.04502230630005434]
    - [-0.027290375088195085, -0.04502230630005434]
    - [0.00020013610849335152, 0.0007124373068724798]
    - [0.00020013610849335152, -0.0007124373068724798]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7521523141761527e-11}
  stable: true
  collocation_multipliers:
  - [-0.027290375088195085, 0.04502230630005434]
  - [-0.027290375088195085, -0.04502230630005434]
  - [0.00020013610849335152, 0.0007124373068724798]
  - [0.00020013610849335152, -0.0007124373068724798]
  arclength: 0.30935
  newton_iterations: 2
- parameter: 5.339651933699789
  frequency_hz: 5.3396519337
  initial_state: [0.6188601534978321, -0.03158791019873047, 1.3285362714048228, 48.819524240823036]
  metrics:
    stroke_amplitude_deg: 35.5320578913488
    mean_lift_N: 0.0035682107318115294
    mean_lift_gf: 0.36385623345500545
    mean_drag_N: 0.004661807003027079
    lift_to_drag: 0.765413653867387
    lift_coefficient: 1.8806000678430739
    aero_power_W: 0.007500813727329693
    damping_power_W: 0.00012966542588568287
    input_power_W: 0.007630479154193955
    rotation_amplitude_deg: 48.229987846428415
    alpha_midstroke_deg: 43.605925629762254
    flip_phase_deg: 2.554067980831482
    flip_duration: 0.38775000000000004
    floquet_multipliers:
    - [-0.06529789241158769, 0.029031526664693014]
    - [-0.06529789241158769, -0.029031526664693014]
    - [0.00019338017742352324, 0.0005125660982449874]
    - [0.00019338017742352324, -0.0005125660982449874]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2824608989187072e-10}
  stable: true
  collocation_multipliers:
  - [-0.06529789241158769, 0.029031526664693014]
  - [-0.06529789241158769, -0.029031526664693014]
  - [0.00019338017742352324, 0.0005125660982449874]
  - [0.00019338017742352324, -0.0005125660982449874]
  arclength: 0.45215500000000003
  newton_iterations: 2
- parameter: 5.489591110977941
  frequency_hz: 5.48959111098
  initial_state: [0.6294111137502681, -0.09692434813376964, 1.7367274711151806, 51.29791996229793]
  metrics:
    stroke_amplitude_deg: 36.170593251423846
    mean_lift_N: 0.003891322674203915
    mean_lift_gf: 0.39680448208143604
    mean_drag_N: 0.0048602645443591025
    lift_to_drag: 0.800640096580801
    lift_coefficient: 1.872485904043835
    aero_power_W: 0.008074623164209866
    damping_power_W: 0.00014794439809733275
    input_power_W: 0.008222567562320714
    rotation_amplitude_deg: 48.68226742312296
    alpha_midstroke_deg: 43.22597510603918
    flip_phase_deg: 0.6801041797669733
    flip_duration: 0.21975
    floquet_multipliers:
    - [-0.09768443536698479, 0.025692398237363464]
    - [-0.09768443536698479, -0.025692398237363464]
    - [0.0001600548615986666, 0.0003671783017034317]
    - [0.0001600548615986666, -0.0003671783017034317]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.643757637167826e-12}
  stable: true
  collocation_multipliers:
  - [-0.09768443536698479, 0.025692398237363464]
  - [-0.09768443536698479, -0.025692398237363464]
  - [0.0001600548615986666, 0.0003671783017034317]
  - [0.0001600548615986666, -0.0003671783017034317]
  arclength: 0.6378015
  newton_iterations: 3
- parameter: 5.694735061413468
  frequency_hz: 5.69473506141
  initial_state: [0.6417849401987562, -0.17530530481288978, 2.4124008220864672, 53.18632281672053]
  metrics:
    stroke_amplitude_deg: 36.94887461681184
    mean_lift_N: 0.004348432496759935
    mean_lift_gf: 0.44341671179861974
    mean_drag_N: 0.005094602442710465
    lift_to_drag: 0.8535371593090298
    lift_coefficient: 1.8633559533309032
    aero_power_W: 0.00885925668693301
    damping_power_W: 0.00017344784768096852
    input_power_W: 0.009032704534629421
    rotation_amplitude_deg: 49.49547873681792
    alpha_midstroke_deg: 42.41682054397362
    flip_phase_deg: -1.1474309085014334
    flip_duration: 0.20550000000000002
    floquet_multipliers:
    - [-0.07526044338075757, 0.1262611632804745]
    - [-0.07526044338075757, -0.1262611632804745]
    - [0.00012712655926619176, 0.000266882548117712]
    - [0.00012712655926619176, -0.000266882548117712]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7096757914440877e-12}
  stable: true
  collocation_multipliers:
  - [-0.07526044338075757, 0.1262611632804745]
  - [-0.07526044338075757, -0.1262611632804745]
  - [0.00012712655926619176, 0.000266882548117712]
  - [0.00012712655926619176, -0.000266882548117712]
  arclength: 0.8791419500000001
  newton_iterations: 3
- parameter: 5.973609133697075
  frequency_hz: 5.9736091337
  initial_state: [0.6572900042843531, -0.2641772951068594, 3.338487903585767, 54.67448150479842]
  metrics:
    stroke_amplitude_deg: 37.947391199399405
    mean_lift_N: 0.004994892922312999
    mean_lift_gf: 0.5093373294971268
    mean_drag_N: 0.005361836314220379
    lift_to_drag: 0.9315638579017804
    lift_coefficient: 1.8441714741647226
    aero_power_W: 0.00992619581521786
    damping_power_W: 0.00021154886603868514
    input_power_W: 0.010137744681275079
    rotation_amplitude_deg: 53.128675536681
    alpha_midstroke_deg: 40.76674372924949
    flip_phase_deg: -3.04730773365654
    flip_duration: 0.218
    floquet_multipliers:
    - [0.07803164205009597, 0.20258094432179352]
    - [0.07803164205009597, -0.20258094432179352]
    - [0.00010662562557217206, 0.00019664445444614372]
    - [0.00010662562557217206, -0.00019664445444614372]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8280945326531327e-12}
  stable: true
  collocation_multipliers:
  - [0.07803164205009597, 0.20258094432179352]
  - [0.07803164205009597, -0.20258094432179352]
  - [0.00010662562557217206, 0.00019664445444614372]
  - [0.00010662562557217206, -0.00019664445444614372]
  arclength: 1.1928845350000001
  newton_iterations: 3
- parameter: 6.347784283529098
  frequency_hz: 6.34778428353
  initial_state: [0.6793506194454634, -0.3641426664056573, 4.500643128563288, 56.230453957766315]
  metrics:
    stroke_amplitude_deg: 39.359366937151634
    mean_lift_N: 0.005905610620454163
    mean_lift_gf: 0.6022046897211752
    mean_drag_N: 0.0056528271246711346
    lift_to_drag: 1.0447180658824295
    lift_coefficient: 1.794885923061379
    aero_power_W: 0.011369788633231489
    damping_power_W: 0.0002720391470548186
    input_power_W: 0.011641827780310211
    rotation_amplitude_deg: 58.48722147957996
    alpha_midstroke_deg: 37.952946265196054
    flip_phase_deg: -5.179597668659479
    flip_duration: 0.247
    floquet_multipliers:
    - [0.38877163293235695, 0.0]
    - [0.26038882533470503, 0.0]
    - [0.00010622462760008044, 0.00013871482492534544]
    - [0.00010622462760008044, -0.00013871482492534544]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.053271997210387e-12}
  stable: true
  collocation_multipliers:
  - [0.38877163293235695, 0.0]
  - [0.26038882533470503, 0.0]
  - [0.00010622462760008044, 0.00013871482492534544]
  - [0.00010622462760008044, -0.00013871482492534544]
  arclength: 1.6007498955000004
  newton_iterations: 3
- parameter: 6.580592852524388
  frequency_hz: 6.58059285252
  initial_state: [0.6949897585077252, -0.4201879389030076, 5.189893318825273, 57.1994782873918]
  metrics:
    stroke_amplitude_deg: 40.34255264655968
    mean_lift_N: 0.006496776936101052
    mean_lift_gf: 0.6624868773843312
    mean_drag_N: 0.005802781466115464
    lift_to_drag: 1.1195970370481947
    lift_coefficient: 1.748854726866207
    aero_power_W: 0.012281114740269206
    damping_power_W: 0.0003163427698116268
    input_power_W: 0.012597457510120664
    rotation_amplitude_deg: 61.594000013819205
    alpha_midstroke_deg: 35.99067228155256
    flip_phase_deg: -6.390273254856811
    flip_duration: 0.394
    floquet_multipliers:
    - [0.3764629685614861, 0.05052473139904722]
    - [0.3764629685614861, -0.05052473139904722]
    - [0.00011762442550547794, 0.00010214598932677705]
    - [0.00011762442550547794, -0.00010214598932677705]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.1618101398214165e-12}
  stable: true
  collocation_multipliers:
  - [0.3764629685614861, 0.05052473139904722]
  - [0.3764629685614861, -0.05052473139904722]
  - [0.00011762442550547794, 0.00010214598932677705]
  - [0.00011762442550547794, -0.00010214598932677705]
  arclength: 1.8507498955000004
  newton_iterations: 2
- parameter: 6.732855177910008
  frequency_hz: 6.73285517791
  initial_state: [0.7063281379513678, -0.4555635791665854, 5.639400770579948, 57.85242190279073]
  metrics:
    stroke_amplitude_deg: 41.04776533197417
    mean_lift_N: 0.00689453185824287
    mean_lift_gf: 0.7030465916743097
    mean_drag_N: 0.0058917696678233026
    lift_to_drag: 1.1701971134234843
    lift_coefficient: 1.712536238547918
    aero_power_W: 0.012889368751743523
    damping_power_W: 0.00034863897305952664
    input_power_W: 0.013238007724857375
    rotation_amplitude_deg: 63.5604199185048
    alpha_midstroke_deg: 34.67747369054234
    flip_phase_deg: -7.151953399681097
    flip_duration: 0.39525
    floquet_multipliers:
    - [0.33669049805622153, 0.23117575020427114]
    - [0.33669049805622153, -0.23117575020427114]
    - [0.0001346676649843634, 6.42015537358412e-05]
    - [0.0001346676649843634, -6.42015537358412e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.103720846352097e-12}
  stable: true
  collocation_multipliers:
  - [0.33669049805622153, 0.23117575020427114]
  - [0.33669049805622153, -0.23117575020427114]
  - [0.0001346676649843634, 6.42015537358412e-05]
  - [0.0001346676649843634, -6.42015537358412e-05]
  arclength: 2.0132498955000004
  newton_iterations: 2
- parameter: 6.831889297899856
  frequency_hz: 6.8318892979
  initial_state: [0.7145569867840299, -0.480645473893498, 5.982345674188119, 58.25401243212682]
  metrics:
    stroke_amplitude_deg: 41.563647305031225
    mean_lift_N: 0.007168748152664885
    mean_lift_gf: 0.7310088718027955
    mean_drag_N: 0.00596623216656882
    lift_to_drag: 1.2015536694723752
    lift_coefficient: 1.6867353686419508
    aero_power_W: 0.013338481046967617
    damping_power_W: 0.00037271885144011234
    input_power_W: 0.013711199898448122
    rotation_amplitude_deg: 64.84953841582286
    alpha_midstroke_deg: 33.93718275511875
    flip_phase_deg: -7.655167857324067
    flip_duration: 0.4
    floquet_multipliers:
    - [0.23197992364705383, 0.0]
    - [0.05592974378325893, 0.0]
    - [0.001125466106127438, 0.0]
    - [0.00025619587739293285, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9459765598170497e-12}
  stable: true
  collocation_multipliers:
  - [0.23197992364705383, 0.0]
  - [0.05592974378325893, 0.0]
  - [0.001125466106127438, 0.0]
  - [0.00025619587739293285, 0.0]
  arclength: 2.1188748955000003
  newton_iterations: 3
- parameter: 6.8368881555374905
  frequency_hz: 6.83688815554
  initial_state: [0.7156607501524718, -0.48640501541759545, 6.0891641295472505, 58.23117862235824]
  metrics:
    stroke_amplitude_deg: 41.64491254127871
    mean_lift_N: 0.007203196202527714
    mean_lift_gf: 0.7345215952978554
    mean_drag_N: 0.00600812129418785
    lift_to_drag: 1.198909917064417
    lift_coefficient: 1.6857647025872846
    aero_power_W: 0.013450636531514204
    damping_power_W: 0.0003770665195345857
    input_power_W: 0.013827703053808493
    rotation_amplitude_deg: 64.9991263933487
    alpha_midstroke_deg: 34.073256992331935
    flip_phase_deg: -7.716133167944819
    flip_duration: 0.40725000000000006
    floquet_multipliers:
    - [1.515091874893593, 0.0]
    - [0.33864328472393546, 0.0]
    - [1.4753609735898615e-05, 0.0]
    - [0.00047084218503266195, 0.0]
    stable: false
    periodicity_residual: 5.808388293047012e-06
  verification: {status: verified, energy_balance_error: 1.9957779708706028e-10}
  stable: false
  collocation_multipliers:
  - [1.5183494916841052, 0.0]
  - [0.33860741368736663, 0.0]
  - [0.00047182310690347307, 0.0]
  - [1.4743857322440705e-05, 0.0]
  arclength: 2.1360389580000003
  newton_iterations: 5
- parameter: 6.836055247270398
  frequency_hz: 6.83605524727
  initial_state: [0.7159675841380211, -0.488454540865439, 6.1309142396448895, 58.21182091298922]
  metrics:
    stroke_amplitude_deg: 41.669943516311356
    mean_lift_N: 0.007211483625292155
    mean_lift_gf: 0.7353666772335258
    mean_drag_N: 0.006027327645651553
    lift_to_drag: 1.1964645111826495
    lift_coefficient: 1.686088015524598
    aero_power_W: 0.013492664419603562
    damping_power_W: 0.0003785133809022566
    input_power_W: 0.013871177812193405
    rotation_amplitude_deg: 65.02689000500636
    alpha_midstroke_deg: 34.149996389828715
    flip_phase_deg: -7.7303533120484555
    flip_duration: 0.41050000000000003
    floquet_multipliers:
    - [1.5849004119608843, 0.0]
    - [0.3239183995251629, 0.0]
    - [0.0006069184953084836, 0.0]
    - [1.1092102947651658e-05, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.425806808743694e-10}
  stable: false
  collocation_multipliers:
  - [1.5849004119608843, 0.0]
  - [0.3239183995251629, 0.0]
  - [0.0006069184953084836, 0.0]
  - [1.1092102947651658e-05, 0.0]
  arclength: 2.147195598625
  newton_iterations: 4
- parameter: 6.835328222546687
  frequency_hz: 6.83532822255
  initial_state: [0.7164078426425847, -0.4910546120847291, 6.183291293815532, 58.19411603670801]
  metrics:
    stroke_amplitude_deg: 41.704374838966075
    mean_lift_N: 0.0072228944414302505
    mean_lift_gf: 0.7365302566554583
    mean_drag_N: 0.006051882616381258
    lift_to_drag: 1.1934954623672465
    lift_coefficient: 1.6863272622418088
    aero_power_W: 0.013546970427286878
    damping_power_W: 0.00038046724239836305
    input_power_W: 0.013927437699351689
    rotation_amplitude_deg: 65.05557354381173
    alpha_midstroke_deg: 34.220721026506304
    flip_phase_deg: -7.7496359000447965
    flip_duration: 0.41400000000000003
    floquet_multipliers:
    - [1.1811547029450429, 0.0]
    - [0.3003055236698601, 0.0]
    - [0.0008573115906706694, 0.0]
    - [1.1160741722060568e-05, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.130072175630453e-09}
  stable: false
  collocation_multipliers:
  - [1.1811547029450429, 0.0]
  - [0.3003055236698601, 0.0]
  - [0.0008573115906706694, 0.0]
  - [1.1160741722060568e-05, 0.0]
  arclength: 2.1616992314375003
  newton_iterations: 4
- parameter: 6.835566770977663
  frequency_hz: 6.83556677098
  initial_state: [0.7170927747157986, -0.4944739008657292, 6.250431050731626, 58.18438276378714]
  metrics:
    stroke_amplitude_deg: 41.75516441135204
    mean_lift_N: 0.007240423421719948
    mean_lift_gf: 0.7383177151952959
    mean_drag_N: 0.006083489754034073
    lift_to_drag: 1.1901759868862591
    lift_coefficient: 1.6861922146376616
    aero_power_W: 0.013619728152826421
    damping_power_W: 0.0003832593813417219
    input_power_W: 0.014002987612689515
    rotation_amplitude_deg: 65.08739140952738
    alpha_midstroke_deg: 34.266440965223715
    flip_phase_deg: -7.778859219322035
    flip_duration: 0.41875
    floquet_multipliers:
    - [0.7095575724422003, 0.0]
    - [0.27217033838802457, 0.0]
    - [1.2927849314086746e-05, 0.0]
    - [0.0013004047475679837, 0.0]
    stable: true
    periodicity_residual: 1.7001037326790294e-07
  verification: {status: verified, energy_balance_error: 5.6074728058274456e-09}
  stable: true
  collocation_multipliers:
  - [0.7069033177185333, 0.0]
  - [0.2722142491305702, 0.0]
  - [0.0012956960835577894, 0.0]
  - [1.2930493726977716e-05, 0.0]
  arclength: 2.1805539540937504
  newton_iterations: 4
- parameter: 6.8379230731570315
  frequency_hz: 6.83792307316
  initial_state: [0.718165567000058, -0.49901356338905145, 6.336934012298123, 58.19102995789435]
  metrics:
    stroke_amplitude_deg: 41.83104111322641
    mean_lift_N: 0.007267912643183348
    mean_lift_gf: 0.7411208356761328
    mean_drag_N: 0.006124053779388309
    lift_to_drag: 1.1867813224705697
    lift_coefficient: 1.6852972074507253
    aero_power_W: 0.013718451652719562
    damping_power_W: 0.0003873026397265713
    input_power_W: 0.014105755138316894
    rotation_amplitude_deg: 65.12452297302299
    alpha_midstroke_deg: 34.258742305050845
    flip_phase_deg: -7.823870534080963
    flip_duration: 0.42375
    floquet_multipliers:
    - [0.35598836550222934, 0.0]
    - [0.23875597925815784, 0.0]
    - [0.0023231541627749754, 0.0]
    - [1.5664374212041408e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.996635785400793e-08}
  stable: true
  collocation_multipliers:
  - [0.35598836550222934, 0.0]
  - [0.23875597925815784, 0.0]
  - [0.0023231541627749754, 0.0]
  - [1.5664374212041408e-05, 0.0]
  arclength: 2.2050650935468754
  newton_iterations: 5
- parameter: 6.844008805984894
  frequency_hz: 6.84400880598
  initial_state: [0.7198204160986071, -0.5050465378937236, 6.448652486072702, 58.224758062998774]
  metrics:
    stroke_amplitude_deg: 41.94380903312116
    mean_lift_N: 0.007310673696908234
    mean_lift_gf: 0.7454812496528616
    mean_drag_N: 0.006175970543119524
    lift_to_drag: 1.1837287185659995
    lift_coefficient: 1.6831123906012835
    aero_power_W: 0.013853173160250011
    damping_power_W: 0.0003931471039209628
    input_power_W: 0.014246319833083693
    rotation_amplitude_deg: 65.16831159501699
    alpha_midstroke_deg: 34.139638180268925
    flip_phase_deg: -7.8921395602564655
    flip_duration: 0.42925
    floquet_multipliers:
    - [0.19815625294528533, 0.0]
    - [0.11699821787152083, 0.0]
    - [0.006375204188806868, 0.0]
    - [1.9595946206426526e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.0259553784105395e-08}
  stable: true
  collocation_multipliers:
  - [0.19815625294528533, 0.0]
  - [0.11699821787152083, 0.0]
  - [0.006375204188806868, 0.0]
  - [1.9595946206426526e-05, 0.0]
  arclength: 2.236929574835938
  newton_iterations: 5
- parameter: 6.856129524400833
  frequency_hz: 6.8561295244
  initial_state: [0.7223271264378662, -0.5130603959938553, 6.5937172482304405, 58.297743218473904]
  metrics:
    stroke_amplitude_deg: 42.10987289385678
    mean_lift_N: 0.007376272119642199
    mean_lift_gf: 0.7521704271736218
    mean_drag_N: 0.006242338598559542
    lift_to_drag: 1.1816520368415002
    lift_coefficient: 1.678895298470795
    aero_power_W: 0.01403801984713416
    damping_power_W: 0.00040154662300557727
    input_power_W: 0.014439564999294876
    rotation_amplitude_deg: 65.22068826165793
    alpha_midstroke_deg: 33.86697318768114
    flip_phase_deg: -7.993580566026314
    flip_duration: 0.26125
    floquet_multipliers:
    - [0.14695874049222446, 0.0]
    - [-0.004645647365102186, 0.026859550565318864]
    - [-0.004645647365102186, -0.026859550565318864]
    - [2.4783502390828615e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0186213098129963e-07}
  stable: true
  collocation_multipliers:
  - [0.14695874049222446, 0.0]
  - [-0.004645647365102186, 0.026859550565318864]
  - [-0.004645647365102186, -0.026859550565318864]
  - [2.4783502390828615e-05, 0.0]
  arclength: 2.278353400511719
  newton_iterations: 6
- parameter: 6.8712662646855645
  frequency_hz: 6.87126626469
  initial_state: [0.7250122272021339, -0.5208190101809442, 6.73245927906471, 58.38618807289609]
  metrics:
    stroke_amplitude_deg: 42.28448921335479
    mean_lift_N: 0.007447486006961328
    mean_lift_gf: 0.7594322227224718
    mean_drag_N: 0.006304517246228592
    lift_to_drag: 1.1812936210804195
    lift_coefficient: 1.673734366570965
    aero_power_W: 0.01422302294655272
    damping_power_W: 0.0004102102513150425
    input_power_W: 0.014633242698567925
    rotation_amplitude_deg: 65.2669862124338
    alpha_midstroke_deg: 33.531823040650835
    flip_phase_deg: -8.100028915765025
    flip_duration: 0.25275000000000003
    floquet_multipliers:
    - [0.112678644826859, 0.0]
    - [-0.022922327547009833, 0.01483795303199165]
    - [-0.022922327547009833, -0.01483795303199165]
    - [3.0102954825489275e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.492546018941729e-07}
  stable: true
  collocation_multipliers:
  - [0.112678644826859, 0.0]
  - [-0.022922327547009833, 0.01483795303199165]
  - [-0.022922327547009833, -0.01483795303199165]
  - [3.0102954825489275e-05, 0.0]
  arclength: 2.3197772261875
  newton_iterations: 4
- parameter: 6.89534647782993
  frequency_hz: 6.89534647783
  initial_state: [0.7288839241252074, -0.5311281624850652, 6.91643582886973, 58.51585340661721]
  metrics:
    stroke_amplitude_deg: 42.533147180644605
    mean_lift_N: 0.007551592007047968
    mean_lift_gf: 0.7700480803381347
    mean_drag_N: 0.006384872738555059
    lift_to_drag: 1.1827317968998308
    lift_coefficient: 1.6656504420637126
    aero_power_W: 0.01447752479739148
    damping_power_W: 0.00042234773592873267
    input_power_W: 0.014899916320101327
    rotation_amplitude_deg: 65.32468326448148
    alpha_midstroke_deg: 32.94311000481964
    flip_phase_deg: -8.249997284909492
    flip_duration: 0.24500000000000002
    floquet_multipliers:
    - [0.0404808767709753, 0.0]
    - [-0.030591883658994144, 0.02380417147017337]
    - [-0.030591883658994144, -0.02380417147017337]
    - [3.828164160530059e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9387266460872827e-06}
  stable: true
  collocation_multipliers:
  - [0.0404808767709753, 0.0]
  - [-0.030591883658994144, 0.02380417147017337]
  - [-0.030591883658994144, -0.02380417147017337]
  - [3.828164160530059e-05, 0.0]
  arclength: 2.373628199566016
  newton_iterations: 4
- parameter: 6.932651152363702
  frequency_hz: 6.93265115236
  initial_state: [0.7344479229699333, -0.5448273148695003, 7.163190378348268, 58.68970086307672]
  metrics:
    stroke_amplitude_deg: 42.88715674211464
    mean_lift_N: 0.007703466461044268
    mean_lift_gf: 0.7855349646458544
    mean_drag_N: 0.006488864520732501
    lift_to_drag: 1.1871825088088994
    lift_coefficient: 1.653276766107245
    aero_power_W: 0.01483031516183495
    damping_power_W: 0.0004393414874375547
    input_power_W: 0.015269724708486023
    rotation_amplitude_deg: 65.39619536520347
    alpha_midstroke_deg: 32.08833591132793
    flip_phase_deg: -8.459121413785896
    flip_duration: 0.23700000000000004
    floquet_multipliers:
    - [-0.04559697030230203, 0.08712090295813811]
    - [-0.04559697030230203, -0.08712090295813811]
    - [0.00426147749579936, 0.0]
    - [5.119424207648449e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.457134284863701e-06}
  stable: true
  collocation_multipliers:
  - [-0.04559697030230203, 0.08712090295813811]
  - [-0.04559697030230203, -0.08712090295813811]
  - [0.00426147749579936, 0.0]
  - [5.119424207648449e-05, 0.0]
  arclength: 2.443634464958086
  newton_iterations: 4
- parameter: 6.989020539390619
  frequency_hz: 6.98902053939
  initial_state: [0.742409759977594, -0.5630013302064797, 7.498821435565875, 58.8943820837504]
  metrics:
    stroke_amplitude_deg: 43.39064897215281
    mean_lift_N: 0.007924328807122148
    mean_lift_gf: 0.8080566561590501
    mean_drag_N: 0.006623785895001594
    lift_to_drag: 1.1963443463808157
    lift_coefficient: 1.6347454368562344
    aero_power_W: 0.015323428755111277
    damping_power_W: 0.0004630786698155671
    input_power_W: 0.01578655803132189
    rotation_amplitude_deg: 65.48343741002485
    alpha_midstroke_deg: 30.81586282603154
    flip_phase_deg: -8.74681280436825
    flip_duration: 0.229
    floquet_multipliers:
    - [-0.057721432750327845, 0.11248289956217725]
    - [-0.057721432750327845, -0.11248289956217725]
    - [0.0014100622710016331, 0.0]
    - [8.337970159336492e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.2056636376194756e-06}
  stable: true
  collocation_multipliers:
  - [-0.057721432750327845, 0.11248289956217725]
  - [-0.057721432750327845, -0.11248289956217725]
  - [0.0014100622710016331, 0.0]
  - [8.337970159336492e-05, 0.0]
  arclength: 2.5346426099677775
  newton_iterations: 4
- parameter: 7.072017888707734
  frequency_hz: 7.07201788871
  initial_state: [0.7537057013910492, -0.5868964643069153, 7.963100732398837, 59.06465804369253]
  metrics:
    stroke_amplitude_deg: 44.10356387508256
    mean_lift_N: 0.008244053659309176
    mean_lift_gf: 0.8406595177057584
    mean_drag_N: 0.006800419979666963
    lift_to_drag: 1.2122859593905422
    lift_coefficient: 1.6077529314386159
    aero_power_W: 0.016021586286373797
    damping_power_W: 0.0004960117927189059
    input_power_W: 0.01651720996246323
    rotation_amplitude_deg: 65.59208415913601
    alpha_midstroke_deg: 29.01742263239947
    flip_phase_deg: -9.133968523808548
    flip_duration: 0.221
    floquet_multipliers:
    - [-0.07920567297643008, 0.13936827282229794]
    - [-0.07920567297643008, -0.13936827282229794]
    - [0.00029183197581476075, 0.0]
    - [0.00021629916511702054, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.3497711196768295e-05}
  stable: true
  collocation_multipliers:
  - [-0.07920567297643008, 0.13936827282229794]
  - [-0.07920567297643008, -0.13936827282229794]
  - [0.00029183197581476075, 0.0]
  - [0.00021629916511702054, 0.0]
  arclength: 2.6529531984803763
  newton_iterations: 4
- parameter: 7.128071876464923
  frequency_hz: 7.12807187646
  initial_state: [0.7609431469088288, -0.6011907168584526, 8.265997725217481, 59.03253939495364]
  metrics:
    stroke_amplitude_deg: 44.56235367590513
    mean_lift_N: 0.00845860465631383
    mean_lift_gf: 0.8625376307213808
    mean_drag_N: 0.0069110660210314825
    lift_to_drag: 1.2239218422415499
    lift_coefficient: 1.590489899206571
    aero_power_W: 0.016488839137016598
    damping_power_W: 0.000516557057672781
    input_power_W: 0.01700578381981052
    rotation_amplitude_deg: 65.65409179357265
    alpha_midstroke_deg: 27.885176191214597
    flip_phase_deg: -9.370539860186073
    flip_duration: 0.2175
    floquet_multipliers:
    - [-0.10408902196051288, 0.17008394210724173]
    - [-0.10408902196051288, -0.17008394210724173]
    - [0.0005301051642679417, 0.0]
    - [7.00504904992968e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.279372272693239e-05}
  stable: true
  collocation_multipliers:
  - [-0.10408902196051288, 0.17008394210724173]
  - [-0.10408902196051288, -0.17008394210724173]
  - [0.0005301051642679417, 0.0]
  - [7.00504904992968e-05, 0.0]
  arclength: 2.7298550810135653
  newton_iterations: 3
- parameter: 7.178457109423317
  frequency_hz: 7.17845710942
  initial_state: [0.7650789477680814, -0.60916473200691, 8.552930559594326, 58.18725042628679]
  metrics:
    stroke_amplitude_deg: 44.85183451571211
    mean_lift_N: 0.008651731316082439
    mean_lift_gf: 0.8822310693338131
    mean_drag_N: 0.007025826816040149
    lift_to_drag: 1.2314182433774636
    lift_coefficient: 1.5834084305986549
    aero_power_W: 0.01698103503391791
    damping_power_W: 0.0005280244080057712
    input_power_W: 0.01750920911147087
    rotation_amplitude_deg: 65.69508458776353
    alpha_midstroke_deg: 26.953729474901483
    flip_phase_deg: -9.51439699218029
    flip_duration: 0.21975
    floquet_multipliers:
    - [0.45290036565929803, 0.0]
    - [-0.013865678979780735, 0.026240182946186807]
    - [-0.013865678979780735, -0.026240182946186807]
    - [3.546739389977189e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.548047272486427e-06}
  stable: true
  collocation_multipliers:
  - [0.45290036565929803, 0.0]
  - [-0.013865678979780735, 0.026240182946186807]
  - [-0.013865678979780735, -0.026240182946186807]
  - [3.546739389977189e-06, 0.0]
  arclength: 2.7798413046601382
  newton_iterations: 5
- parameter: 7.18479596329292
  frequency_hz: 7.18479596329
  initial_state: [0.7648375287207847, -0.6094127529366233, 8.60211062060155, 57.81604547293668]
  metrics:
    stroke_amplitude_deg: 44.850640474919274
    mean_lift_N: 0.008676359019609954
    mean_lift_gf: 0.8847423961913553
    mean_drag_N: 0.007047512512350033
    lift_to_drag: 1.2311236062944957
    lift_coefficient: 1.585199433167901
    aero_power_W: 0.01707060068954212
    damping_power_W: 0.0005275489846035376
    input_power_W: 0.017597714493487557
    rotation_amplitude_deg: 65.69795640547163
    alpha_midstroke_deg: 26.83039702488466
    flip_phase_deg: -9.522718676547367
    flip_duration: 0.22175000000000003
    floquet_multipliers:
    - [0.5353828325911778, 0.0]
    - [0.025347411209548067, 0.0]
    - [0.0003197232289800301, 0.0]
    - [0.0003148223906774981, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.472938507221591e-05}
  stable: true
  collocation_multipliers:
  - [0.5353828325911778, 0.0]
  - [0.025347411209548067, 0.0]
  - [0.0003197232289800301, 0.0]
  - [0.0003148223906774981, 0.0]
  arclength: 2.7960868273452744
  newton_iterations: 5
- parameter: 7.1888281456008825
  frequency_hz: 7.1888281456
  initial_state: [0.7646818714916458, -0.609773003999653, 8.634800326515176, 57.58175028313335]
  metrics:
    stroke_amplitude_deg: 44.850117520232544
    mean_lift_N: 0.00869194543293973
    mean_lift_gf: 0.8863317680288101
    mean_drag_N: 0.007060985902189345
    lift_to_drag: 1.230981842102912
    lift_coefficient: 1.5863031566552463
    aero_power_W: 0.017126796211155516
    damping_power_W: 0.0005272848609187778
    input_power_W: 0.01765364970964841
    rotation_amplitude_deg: 65.69906904768574
    alpha_midstroke_deg: 26.759839880988828
    flip_phase_deg: -9.531421748803409
    flip_duration: 0.22325
    floquet_multipliers:
    - [0.46808764989618223, 0.0]
    - [-0.005663088108948802, 0.03270120304176647]
    - [-0.005663088108948802, -0.03270120304176647]
    - [2.681691037200363e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.443474482494877e-05}
  stable: true
  collocation_multipliers:
  - [0.46808764989618223, 0.0]
  - [-0.005663088108948802, 0.03270120304176647]
  - [-0.005663088108948802, -0.03270120304176647]
  - [2.681691037200363e-06, 0.0]
  arclength: 2.806646417090613
  newton_iterations: 4
- parameter: 7.194451507031195
  frequency_hz: 7.19445150703
  initial_state: [0.7645444258675336, -0.6105550559451726, 8.679602709911572, 57.28983106840164]
  metrics:
    stroke_amplitude_deg: 44.853498575138566
    mean_lift_N: 0.008713312514779324
    mean_lift_gf: 0.888510604006396
    mean_drag_N: 0.0070781226977033014
    lift_to_drag: 1.231020270050787
    lift_coefficient: 1.587478438628181
    aero_power_W: 0.017199759953995617
    damping_power_W: 0.0005271280347983812
    input_power_W: 0.01772718352212223
    rotation_amplitude_deg: 65.70073784530935
    alpha_midstroke_deg: 26.67112825141762
    flip_phase_deg: -9.548207403828286
    flip_duration: 0.22475
    floquet_multipliers:
    - [0.39113014649811406, 0.0]
    - [-0.0012024606645548949, 0.002949726316354496]
    - [-0.0012024606645548949, -0.002949726316354496]
    - [0.00034696759541011797, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6671194714282604e-05}
  stable: true
  collocation_multipliers:
  - [0.39113014649811406, 0.0]
  - [-0.0012024606645548949, 0.002949726316354496]
  - [-0.0012024606645548949, -0.002949726316354496]
  - [0.00034696759541011797, 0.0]
  arclength: 2.820373883759553
  newton_iterations: 4
- parameter: 7.201858136741761
  frequency_hz: 7.20185813674
  initial_state: [0.7644366055053236, -0.6120830060923472, 8.744835575155733, 56.913999100604045]
  metrics:
    stroke_amplitude_deg: 44.86340688085882
    mean_lift_N: 0.008742618653286004
    mean_lift_gf: 0.8914989984638999
    mean_drag_N: 0.007102538818339324
    lift_to_drag: 1.230914589401731
    lift_coefficient: 1.5888411562166378
    aero_power_W: 0.01730117589390654
    damping_power_W: 0.0005273647931900731
    input_power_W: 0.017829044224614538
    rotation_amplitude_deg: 65.70468228346121
    alpha_midstroke_deg: 26.55677566820786
    flip_phase_deg: -9.57684748475997
    flip_duration: 0.22675
    floquet_multipliers:
    - [0.27538918704555615, 0.0]
    - [-0.005571831197272409, 0.01645257634467177]
    - [-0.005571831197272409, -0.01645257634467177]
    - [1.6602368312527335e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8242541303937568e-05}
  stable: true
  collocation_multipliers:
  - [0.27538918704555615, 0.0]
  - [-0.005571831197272409, 0.01645257634467177]
  - [-0.005571831197272409, -0.01645257634467177]
  - [1.6602368312527335e-05, 0.0]
  arclength: 2.8382195904291754
  newton_iterations: 5
- parameter: 7.206548783644882
  frequency_hz: 7.20654878364
  initial_state: [0.7644076331374854, -0.6133369486312253, 8.790430461220723, 56.67736259909031]
  metrics:
    stroke_amplitude_deg: 44.87285933939906
    mean_lift_N: 0.00876199525420697
    mean_lift_gf: 0.8934748618750511
    mean_drag_N: 0.007119503003568298
    lift_to_drag: 1.2307032176003654
    lift_coefficient: 1.58962042700571
    aero_power_W: 0.017369911972905428
    damping_power_W: 0.0005277942845328947
    input_power_W: 0.017897623927877224
    rotation_amplitude_deg: 65.7072654333514
    alpha_midstroke_deg: 26.469580938325755
    flip_phase_deg: -9.59849326018835
    flip_duration: 0.22825
    floquet_multipliers:
    - [0.21506658722460012, 0.0]
    - [0.013521259591981145, 0.0]
    - [0.01053115667246894, 0.0]
    - [4.484890607301025e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.600027435497581e-06}
  stable: true
  collocation_multipliers:
  - [0.21506658722460012, 0.0]
  - [0.013521259591981145, 0.0]
  - [0.01053115667246894, 0.0]
  - [4.484890607301025e-05, 0.0]
  arclength: 2.84981929976443
  newton_iterations: 4
- parameter: 7.213053409172798
  frequency_hz: 7.21305340917
  initial_state: [0.7644482686551168, -0.6152787255918541, 8.852960770878015, 56.38105460026114]
  metrics:
    stroke_amplitude_deg: 44.89016400096766
    mean_lift_N: 0.00878883624056813
    mean_lift_gf: 0.8962118807715305
    mean_drag_N: 0.007141922495581982
    lift_to_drag: 1.2305980982018405
    lift_coefficient: 1.5903886353211976
    aero_power_W: 0.017461471839421296
    damping_power_W: 0.0005286204648593125
    input_power_W: 0.01798958200309433
    rotation_amplitude_deg: 65.71369610621808
    alpha_midstroke_deg: 26.32872784526264
    flip_phase_deg: -9.631631080127011
    flip_duration: 0.22975
    floquet_multipliers:
    - [0.15568942532293567, 0.0]
    - [0.01280725721716063, 0.023137695136810573]
    - [0.01280725721716063, -0.023137695136810573]
    - [1.2653818054074912e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.83664837898701e-05}
  stable: true
  collocation_multipliers:
  - [0.15568942532293567, 0.0]
  - [0.01280725721716063, 0.023137695136810573]
  - [0.01280725721716063, -0.023137695136810573]
  - [1.2653818054074912e-05, 0.0]
  arclength: 2.8648989219002607
  newton_iterations: 4
- parameter: 7.222296512874511
  frequency_hz: 7.22229651287
  initial_state: [0.7646399928665267, -0.6182413970087318, 8.937465195269622, 56.02316064915004]
  metrics:
    stroke_amplitude_deg: 44.920968487839716
    mean_lift_N: 0.008826242858488985
    mean_lift_gf: 0.9000262942481871
    mean_drag_N: 0.007170443569446293
    lift_to_drag: 1.2309200641503066
    lift_coefficient: 1.5908879533559896
    aero_power_W: 0.017580841387548535
    damping_power_W: 0.0005300418206590411
    input_power_W: 0.018111141865083974
    rotation_amplitude_deg: 65.72025780681874
    alpha_midstroke_deg: 26.180206658259582
    flip_phase_deg: -9.682329070550688
    flip_duration: 0.23175
    floquet_multipliers:
    - [0.04874239384276293, 0.052335597200224064]
    - [0.04874239384276293, -0.052335597200224064]
    - [0.0006412522571871907, 0.0]
    - [0.0004149798577178744, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4281643770717228e-05}
  stable: true
  collocation_multipliers:
  - [0.04874239384276293, 0.052335597200224064]
  - [0.04874239384276293, -0.052335597200224064]
  - [0.0006412522571871907, 0.0]
  - [0.0004149798577178744, 0.0]
  arclength: 2.8845024306768408
  newton_iterations: 5
- parameter: 7.2346092691370005
  frequency_hz: 7.23460926914
  initial_state: [0.7650225134825098, -0.6227566922636412, 9.05643297151685, 55.57419402878378]
  metrics:
    stroke_amplitude_deg: 44.97053215990018
    mean_lift_N: 0.008877627484713232
    mean_lift_gf: 0.9052660678940547
    mean_drag_N: 0.007210206789266926
    lift_to_drag: 1.2312583736056528
    lift_coefficient: 1.5911945189540495
    aero_power_W: 0.01774494866282733
    damping_power_W: 0.0005325698771494115
    input_power_W: 0.018277927385190823
    rotation_amplitude_deg: 65.73002355247664
    alpha_midstroke_deg: 25.955008490899843
    flip_phase_deg: -9.756743979953376
    flip_duration: 0.23425
    floquet_multipliers:
    - [0.033725532240962086, 0.08050611816806436]
    - [0.033725532240962086, -0.08050611816806436]
    - [0.0002503113483967516, 0.00034070420233971166]
    - [0.0002503113483967516, -0.00034070420233971166]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.2368248076729325e-05}
  stable: true
  collocation_multipliers:
  - [0.033725532240962086, 0.08050611816806436]
  - [0.033725532240962086, -0.08050611816806436]
  - [0.0002503113483967516, 0.00034070420233971166]
  - [0.0002503113483967516, -0.00034070420233971166]
  arclength: 2.9099869920863948
  newton_iterations: 9
- parameter: 7.2417461433548205
  frequency_hz: 7.24174614335
  initial_state: [0.7653029723251433, -0.6256024506859104, 9.127692484928193, 55.3290664633466]
  metrics:
    stroke_amplitude_deg: 45.003060130893175
    mean_lift_N: 0.008908033920473226
    mean_lift_gf: 0.9083666614463886
    mean_drag_N: 0.0072337729627721375
    lift_to_drag: 1.2314505813656993
    lift_coefficient: 1.5911962539777793
    aero_power_W: 0.017841595666339184
    damping_power_W: 0.0005343040555067138
    input_power_W: 0.018376127539035503
    rotation_amplitude_deg: 65.73721684044352
    alpha_midstroke_deg: 25.82583027146296
    flip_phase_deg: -9.802550687966415
    flip_duration: 0.23550000000000001
    floquet_multipliers:
    - [-0.0010906444707849804, 0.09461353419015002]
    - [-0.0010906444707849804, -0.09461353419015002]
    - [0.0020355933002717133, 0.0]
    - [7.408174238525414e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.23974536594577e-05}
  stable: true
  collocation_multipliers:
  - [-0.0010906444707849804, 0.09461353419015002]
  - [-0.0010906444707849804, -0.09461353419015002]
  - [0.0020355933002717133, 0.0]
  - [7.408174238525414e-05, 0.0]
  arclength: 2.925277728932127
  newton_iterations: 4
- parameter: 7.251048398556933
  frequency_hz: 7.25104839856
  initial_state: [0.7657209379806441, -0.6295608922688171, 9.224137506906423, 55.01866283579086]
  metrics:
    stroke_amplitude_deg: 45.049265973759404
    mean_lift_N: 0.008948586599340112
    mean_lift_gf: 0.9125018838584136
    mean_drag_N: 0.007265679550123628
    lift_to_drag: 1.2316241774229981
    lift_coefficient: 1.5910725038669344
    aero_power_W: 0.01797131646670077
    damping_power_W: 0.000536876799977679
    input_power_W: 0.018507505800695944
    rotation_amplitude_deg: 65.74713346938758
    alpha_midstroke_deg: 25.633991448694907
    flip_phase_deg: -9.86492921406499
    flip_duration: 0.23700000000000004
    floquet_multipliers:
    - [-0.0002335307468981241, 0.10128281533623004]
    - [-0.0002335307468981241, -0.10128281533623004]
    - [-0.0003426923484864536, 0.00011141052714692375]
    - [-0.0003426923484864536, -0.00011141052714692375]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.714525284538573e-05}
  stable: true
  collocation_multipliers:
  - [-0.0002335307468981241, 0.10128281533623004]
  - [-0.0002335307468981241, -0.10128281533623004]
  - [-0.0003426923484864536, 0.00011141052714692375]
  - [-0.0003426923484864536, -0.00011141052714692375]
  arclength: 2.945155686831579
  newton_iterations: 4
- parameter: 7.26414676787398
  frequency_hz: 7.26414676787
  initial_state: [0.7664221300621192, -0.63505433648291, 9.350893678612, 54.65189797462246]
  metrics:
    stroke_amplitude_deg: 45.11829377349582
    mean_lift_N: 0.00900427270164143
    mean_lift_gf: 0.9181802859938337
    mean_drag_N: 0.007305395242788336
    lift_to_drag: 1.232551067039141
    lift_coefficient: 1.5903278144960757
    aero_power_W: 0.018137818207815865
    damping_power_W: 0.0005405024116899707
    input_power_W: 0.01867868944382134
    rotation_amplitude_deg: 65.75857386694496
    alpha_midstroke_deg: 25.4473844915836
    flip_phase_deg: -9.952568665542206
    flip_duration: 0.23900000000000002
    floquet_multipliers:
    - [-0.016841329357746383, 0.10721521911543977]
    - [-0.016841329357746383, -0.10721521911543977]
    - [-0.0002671802798022826, 0.00020131487641464706]
    - [-0.0002671802798022826, -0.00020131487641464706]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.974572769746261e-05}
  stable: true
  collocation_multipliers:
  - [-0.016841329357746383, 0.10721521911543977]
  - [-0.016841329357746383, -0.10721521911543977]
  - [-0.0002671802798022826, 0.00020131487641464706]
  - [-0.0002671802798022826, -0.00020131487641464706]
  arclength: 2.9709970321008665
  newton_iterations: 5
- parameter: 7.272165759616518
  frequency_hz: 7.27216575962
  initial_state: [0.7668893017468927, -0.6386643219353917, 9.43339567791636, 54.42716486742876]
  metrics:
    stroke_amplitude_deg: 45.163923054895974
    mean_lift_N: 0.009039555558758279
    mean_lift_gf: 0.9217781361380571
    mean_drag_N: 0.007331661563865081
    lift_to_drag: 1.2329477404290925
    lift_coefficient: 1.5898230629680554
    aero_power_W: 0.018245928968021706
    damping_power_W: 0.0005430260213206005
    input_power_W: 0.01878906870424414
    rotation_amplitude_deg: 65.76777732368929
    alpha_midstroke_deg: 25.32927348959584
    flip_phase_deg: -10.008457481173402
    flip_duration: 0.23975
    floquet_multipliers:
    - [-0.0397787193711735, 0.10923432503086142]
    - [-0.0397787193711735, -0.10923432503086142]
    - [0.00023086101932815698, 0.00020607279236879657]
    - [0.00023086101932815698, -0.00020607279236879657]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.052184045132002e-06}
  stable: true
  collocation_multipliers:
  - [-0.0397787193711735, 0.10923432503086142]
  - [-0.0397787193711735, -0.10923432503086142]
  - [0.00023086101932815698, 0.00020607279236879657]
  - [0.00023086101932815698, -0.00020607279236879657]
  arclength: 2.9877939065259036
  newton_iterations: 3
- parameter: 7.282806623793197
  frequency_hz: 7.28280662379
  initial_state: [0.7675570120395536, -0.6435394468909522, 9.542898460420222, 54.14723583033124]
  metrics:
    stroke_amplitude_deg: 45.22716673910363
    mean_lift_N: 0.009086682660987892
    mean_lift_gf: 0.9265837631594777
    mean_drag_N: 0.0073661341972477735
    lift_to_drag: 1.233575498038438
    lift_coefficient: 1.5889916351179654
    aero_power_W: 0.018388417807312575
    damping_power_W: 0.0005465340021540145
    input_power_W: 0.01893481820987267
    rotation_amplitude_deg: 65.77768625322993
    alpha_midstroke_deg: 25.20074806210008
    flip_phase_deg: -10.083319517912534
    flip_duration: 0.24125000000000002
    floquet_multipliers:
    - [-0.03628103029954337, 0.11089744647510057]
    - [-0.03628103029954337, -0.11089744647510057]
    - [-0.00017442757680402588, 0.00025339978235310403]
    - [-0.00017442757680402588, -0.00025339978235310403]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.055763220873506e-06}
  stable: true
  collocation_multipliers:
  - [-0.03628103029954337, 0.11089744647510057]
  - [-0.03628103029954337, -0.11089744647510057]
  - [-0.00017442757680402588, 0.00025339978235310403]
  - [-0.00017442757680402588, -0.00025339978235310403]
  arclength: 3.009629843278452
  newton_iterations: 4
- parameter: 7.297154946106601
  frequency_hz: 7.29715494611
  initial_state: [0.768533266909469, -0.6501562778555846, 9.68841824712124, 53.80540366032436]
  metrics:
    stroke_amplitude_deg: 45.31621440323721
    mean_lift_N: 0.009150256490612137
    mean_lift_gf: 0.9330664896383716
    mean_drag_N: 0.007410975976601555
    lift_to_drag: 1.2346898059718394
    lift_coefficient: 1.587564785973111
    aero_power_W: 0.018575880559753923
    damping_power_W: 0.0005514156228607111
    input_power_W: 0.01912756224477496
    rotation_amplitude_deg: 65.79336051719116
    alpha_midstroke_deg: 25.106999636852343
    flip_phase_deg: -10.184278304768368
    flip_duration: 0.24300000000000002
    floquet_multipliers:
    - [-0.046895564518512844, 0.11146336624081551]
    - [-0.046895564518512844, -0.11146336624081551]
    - [-0.00016020655628008165, 0.00024565513406435077]
    - [-0.00016020655628008165, -0.00024565513406435077]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.390988338829031e-05}
  stable: true
  collocation_multipliers:
  - [-0.046895564518512844, 0.11146336624081551]
  - [-0.046895564518512844, -0.11146336624081551]
  - [-0.00016020655628008165, 0.00024565513406435077]
  - [-0.00016020655628008165, -0.00024565513406435077]
  arclength: 3.0380165610567644
  newton_iterations: 4
- parameter: 7.316309338451367
  frequency_hz: 7.31630933845
  initial_state: [0.7699468531404174, -0.6592861302861863, 9.887299552955758, 53.377798044717295]
  metrics:
    stroke_amplitude_deg: 45.44257059245927
    mean_lift_N: 0.009236969601159377
    mean_lift_gf: 0.9419087661086484
    mean_drag_N: 0.007472125851758677
    lift_to_drag: 1.2361903137626244
    lift_coefficient: 1.5853756573484394
    aero_power_W: 0.018831124248262568
    damping_power_W: 0.000558464222667453
    input_power_W: 0.019389644488570622
    rotation_amplitude_deg: 65.81409644506378
    alpha_midstroke_deg: 25.068761486537
    flip_phase_deg: -10.320569024278782
    flip_duration: 0.24475
    floquet_multipliers:
    - [-0.07322719949592155, 0.11006409289435008]
    - [-0.07322719949592155, -0.11006409289435008]
    - [5.088650407689264e-05, 0.0002615634330688245]
    - [5.088650407689264e-05, -0.0002615634330688245]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.889049391007609e-06}
  stable: true
  collocation_multipliers:
  - [-0.07322719949592155, 0.11006409289435008]
  - [-0.07322719949592155, -0.11006409289435008]
  - [5.088650407689264e-05, 0.0002615634330688245]
  - [5.088650407689264e-05, -0.0002615634330688245]
  arclength: 3.074919294168571
  newton_iterations: 5
- parameter: 7.328175850674129
  frequency_hz: 7.32817585067
  initial_state: [0.7708788879880234, -0.6650033693867573, 10.010758162432642, 53.13379291809528]
  metrics:
    stroke_amplitude_deg: 45.524172127920295
    mean_lift_N: 0.009291254896357704
    mean_lift_gf: 0.9474443256726511
    mean_drag_N: 0.007509677114115676
    lift_to_drag: 1.2372376009207184
    lift_coefficient: 1.5838391274779793
    aero_power_W: 0.018988958708252672
    damping_power_W: 0.0005630274156303032
    input_power_W: 0.019551917960844795
    rotation_amplitude_deg: 65.82700502727177
    alpha_midstroke_deg: 25.054882142519126
    flip_phase_deg: -10.404708729121378
    flip_duration: 0.24575000000000002
    floquet_multipliers:
    - [-0.08254226811004378, 0.10838248778077635]
    - [-0.08254226811004378, -0.10838248778077635]
    - [5.468001052038519e-05, 0.00025096468481637305]
    - [5.468001052038519e-05, -0.00025096468481637305]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.48625839762135e-06}
  stable: true
  collocation_multipliers:
  - [-0.08254226811004378, 0.10838248778077635]
  - [-0.08254226811004378, -0.10838248778077635]
  - [5.468001052038519e-05, 0.00025096468481637305]
  - [5.468001052038519e-05, -0.00025096468481637305]
  arclength: 3.098906070691245
  newton_iterations: 4
- parameter: 7.343934740519576
  frequency_hz: 7.34393474052
  initial_state: [0.7721764138819479, -0.6726750817335237, 10.175936964513298, 52.82884646396193]
  metrics:
    stroke_amplitude_deg: 45.63631630009955
    mean_lift_N: 0.009364189976477023
    mean_lift_gf: 0.9548816340419024
    mean_drag_N: 0.007559649011136152
    lift_to_drag: 1.2387069773586834
    lift_coefficient: 1.581626766205654
    aero_power_W: 0.019199706657698882
    damping_power_W: 0.0005693076653731845
    input_power_W: 0.01976876356642869
    rotation_amplitude_deg: 65.84548761939564
    alpha_midstroke_deg: 25.02422323177594
    flip_phase_deg: -10.516016286969265
    flip_duration: 0.2465
    floquet_multipliers:
    - [-0.08441225368013724, 0.10750450597337473]
    - [-0.08441225368013724, -0.10750450597337473]
    - [-2.464283471012899e-05, 0.0002525877702011833]
    - [-2.464283471012899e-05, -0.0002525877702011833]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2684487956639862e-05}
  stable: true
  collocation_multipliers:
  - [-0.08441225368013724, 0.10750450597337473]
  - [-0.08441225368013724, -0.10750450597337473]
  - [-2.464283471012899e-05, 0.0002525877702011833]
  - [-2.464283471012899e-05, -0.0002525877702011833]
  arclength: 3.130088880170721
  newton_iterations: 4
- parameter: 7.365224515887212
  frequency_hz: 7.36522451589
  initial_state: [0.7740244962664524, -0.6830292522391376, 10.397974913599494, 52.45607156149575]
  metrics:
    stroke_amplitude_deg: 45.79310747007875
    mean_lift_N: 0.009463578337652196
    mean_lift_gf: 0.9650164263690655
    mean_drag_N: 0.007625774460721789
    lift_to_drag: 1.2409989813357865
    lift_coefficient: 1.5783224789856949
    aero_power_W: 0.019482103838566592
    damping_power_W: 0.000578025335105181
    input_power_W: 0.020060229586351643
    rotation_amplitude_deg: 65.8668154612522
    alpha_midstroke_deg: 24.99497000722213
    flip_phase_deg: -10.664070609552017
    flip_duration: 0.24725000000000003
    floquet_multipliers:
    - [-0.08586975139454084, 0.10643940060450453]
    - [-0.08586975139454084, -0.10643940060450453]
    - [-0.00012592392975690757, 0.00021354218407027519]
    - [-0.00012592392975690757, -0.00021354218407027519]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.005559853546511e-06}
  stable: true
  collocation_multipliers:
  - [-0.08586975139454084, 0.10643940060450453]
  - [-0.08586975139454084, -0.10643940060450453]
  - [-0.00012592392975690757, 0.00021354218407027519]
  - [-0.00012592392975690757, -0.00021354218407027519]
  arclength: 3.1706265324940404
  newton_iterations: 5
- parameter: 7.3784032141615805
  frequency_hz: 7.37840321416
  initial_state: [0.7752164416727788, -0.6894653416195226, 10.536309577347492, 52.24086881959913]
  metrics:
    stroke_amplitude_deg: 45.89323561738687
    mean_lift_N: 0.009525910592264958
    mean_lift_gf: 0.9713725474310756
    mean_drag_N: 0.007666606142920409
    lift_to_drag: 1.2425198862030353
    lift_coefficient: 1.576147824008181
    aero_power_W: 0.01965815660763845
    damping_power_W: 0.0005836056570478968
    input_power_W: 0.020241950773175327
    rotation_amplitude_deg: 65.88227299867063
    alpha_midstroke_deg: 24.98714772147256
    flip_phase_deg: -10.754548521606972
    flip_duration: 0.24750000000000003
    floquet_multipliers:
    - [-0.11256988190943562, 0.09926001982841583]
    - [-0.11256988190943562, -0.09926001982841583]
    - [4.634996346499168e-05, 0.00022017561551278755]
    - [4.634996346499168e-05, -0.00022017561551278755]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.312762939375842e-06}
  stable: true
  collocation_multipliers:
  - [-0.11256988190943562, 0.09926001982841583]
  - [-0.11256988190943562, -0.09926001982841583]
  - [4.634996346499168e-05, 0.00022017561551278755]
  - [4.634996346499168e-05, -0.00022017561551278755]
  arclength: 3.196976006504198
  newton_iterations: 3
- parameter: 7.3957986757860805
  frequency_hz: 7.39579867579
  initial_state: [0.7768471429868777, -0.698079463977294, 10.722936274697503, 51.965982115799406]
  metrics:
    stroke_amplitude_deg: 46.02985655747372
    mean_lift_N: 0.009609848887657632
    mean_lift_gf: 0.9799318715012397
    mean_drag_N: 0.007721796964219727
    lift_to_drag: 1.244509397512848
    lift_coefficient: 1.5731847420483354
    aero_power_W: 0.01989657779974087
    damping_power_W: 0.0005912995411520273
    input_power_W: 0.0204873977385657
    rotation_amplitude_deg: 65.90045483379099
    alpha_midstroke_deg: 25.001927688420878
    flip_phase_deg: -10.873229265149988
    flip_duration: 0.24775
    floquet_multipliers:
    - [-0.1448143229468758, 0.08329792197436335]
    - [-0.1448143229468758, -0.08329792197436335]
    - [0.00035043437211830465, 0.0]
    - [0.00011531198190322597, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.3409626411201195e-05}
  stable: true
  collocation_multipliers:
  - [-0.1448143229468758, 0.08329792197436335]
  - [-0.1448143229468758, -0.08329792197436335]
  - [0.00035043437211830465, 0.0]
  - [0.00011531198190322597, 0.0]
  arclength: 3.2312303227174026
  newton_iterations: 4
- parameter: 7.419341433397213
  frequency_hz: 7.4193414334
  initial_state: [0.7791422063521003, -0.7095363980234598, 10.971324723804518, 51.63788519933742]
  metrics:
    stroke_amplitude_deg: 46.218861003700475
    mean_lift_N: 0.009723835204367188
    mean_lift_gf: 0.9915552410218768
    mean_drag_N: 0.007793574476725138
    lift_to_drag: 1.2476733536590447
    lift_coefficient: 1.5688483623194704
    aero_power_W: 0.020213250651681197
    damping_power_W: 0.0006017699960832394
    input_power_W: 0.020814991192540103
    rotation_amplitude_deg: 65.92654236278659
    alpha_midstroke_deg: 24.983307161581052
    flip_phase_deg: -11.029029327345693
    flip_duration: 0.24625000000000002
    floquet_multipliers:
    - [-0.05646268439933254, 0.1022084789878332]
    - [-0.05646268439933254, -0.1022084789878332]
    - [-0.0002822865529211254, 7.009176236977834e-06]
    - [-0.0002822865529211254, -7.009176236977834e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.4150966512896402e-06}
  stable: true
  collocation_multipliers:
  - [-0.05646268439933254, 0.1022084789878332]
  - [-0.05646268439933254, -0.1022084789878332]
  - [-0.0002822865529211254, 7.009176236977834e-06]
  - [-0.0002822865529211254, -7.009176236977834e-06]
  arclength: 3.275760933794569
  newton_iterations: 5
- parameter: 7.434057936398546
  frequency_hz: 7.4340579364
  initial_state: [0.7806301422756012, -0.7165501518745884, 11.123427804523043, 51.459755168425886]
  metrics:
    stroke_amplitude_deg: 46.33925913114061
    mean_lift_N: 0.009795193162359763
    mean_lift_gf: 0.9988317276908795
    mean_drag_N: 0.007836401350625154
    lift_to_drag: 1.2499606291321903
    lift_coefficient: 1.5659414541129042
    aero_power_W: 0.020406723361452557
    damping_power_W: 0.0006083211478368886
    input_power_W: 0.02101622128059781
    rotation_amplitude_deg: 65.9405105139329
    alpha_midstroke_deg: 24.980483408403018
    flip_phase_deg: -11.123339133198238
    flip_duration: 0.24450000000000002
    floquet_multipliers:
    - [-0.0727394359868137, 0.10353365849263474]
    - [-0.0727394359868137, -0.10353365849263474]
    - [-0.00025218302922459237, 5.9333961458353304e-05]
    - [-0.00025218302922459237, -5.9333961458353304e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.5993477259935156e-05}
  stable: true
  collocation_multipliers:
  - [-0.0727394359868137, 0.10353365849263474]
  - [-0.0727394359868137, -0.10353365849263474]
  - [-0.00025218302922459237, 5.9333961458353304e-05]
  - [-0.00025218302922459237, -5.9333961458353304e-05]
  arclength: 3.3047058309947266
  newton_iterations: 3
- parameter: 7.453481193135588
  frequency_hz: 7.45348119314
  initial_state: [0.7826441022495678, -0.7259091749543772, 11.329497499478666, 51.22773345629135]
  metrics:
    stroke_amplitude_deg: 46.50265803193661
    mean_lift_N: 0.00989140395885923
    mean_lift_gf: 1.008642498596282
    mean_drag_N: 0.007894872889470817
    lift_to_drag: 1.252889577494165
    lift_coefficient: 1.5620561286468757
    aero_power_W: 0.020670780552043546
    damping_power_W: 0.0006173253468966895
    input_power_W: 0.02128965048443547
    rotation_amplitude_deg: 65.96397301941232
    alpha_midstroke_deg: 24.9608305591035
    flip_phase_deg: -11.246345340471306
    flip_duration: 0.2415
    floquet_multipliers:
    - [-0.18803126590093713, 0.047328003777798465]
    - [-0.18803126590093713, -0.047328003777798465]
    - [0.0006600780924217926, 0.0]
    - [4.2564647697767044e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.255100295633666e-05}
  stable: true
  collocation_multipliers:
  - [-0.18803126590093713, 0.047328003777798465]
  - [-0.18803126590093713, -0.047328003777798465]
  - [0.0006600780924217926, 0.0]
  - [4.2564647697767044e-05, 0.0]
  arclength: 3.342334197354932
  newton_iterations: 4
- parameter: 7.479248638424121
  frequency_hz: 7.47924863842
  initial_state: [0.7854100579231988, -0.7386470852180825, 11.617315194152715, 50.91250963265513]
  metrics:
    stroke_amplitude_deg: 46.72918043185719
    mean_lift_N: 0.010023755363927795
    mean_lift_gf: 1.0221385859521646
    mean_drag_N: 0.007977954193474097
    lift_to_drag: 1.2564318020435798
    lift_coefficient: 1.5568642985313976
    aero_power_W: 0.0210446179623029
    damping_power_W: 0.0006301289334522639
    input_power_W: 0.0216732191092268
    rotation_amplitude_deg: 65.99345013579415
    alpha_midstroke_deg: 24.954040335026
    flip_phase_deg: -11.407856321993744
    flip_duration: 0.23550000000000001
    floquet_multipliers:
    - [-0.1821605056201014, 0.0520193246709526]
    - [-0.1821605056201014, -0.0520193246709526]
    - [0.00016265813840571832, 4.1847047060491654e-05]
    - [0.00016265813840571832, -4.1847047060491654e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.049190619359567e-05}
  stable: true
  collocation_multipliers:
  - [-0.1821605056201014, 0.0520193246709526]
  - [-0.1821605056201014, -0.0520193246709526]
  - [0.00016265813840571832, 4.1847047060491654e-05]
  - [0.00016265813840571832, -4.1847047060491654e-05]
  arclength: 3.391251073623199
  newton_iterations: 5
- parameter: 7.514913019386965
  frequency_hz: 7.51491301939
  initial_state: [0.7894049352142702, -0.7553259541507967, 11.995524167826085, 50.584246920015424]
  metrics:
    stroke_amplitude_deg: 47.046836015275495
    mean_lift_N: 0.010205467449010085
    mean_lift_gf: 1.0406680618774082
    mean_drag_N: 0.008081850332708237
    lift_to_drag: 1.262763727225597
    lift_coefficient: 1.5489475539842446
    aero_power_W: 0.02153348555187208
    damping_power_W: 0.0006473017950017442
    input_power_W: 0.022181124754680134
    rotation_amplitude_deg: 66.03078028127457
    alpha_midstroke_deg: 24.96759152461022
    flip_phase_deg: -11.61664203627506
    flip_duration: 0.22575000000000003
    floquet_multipliers:
    - [-0.11825982269527824, 0.08917493801012517]
    - [-0.11825982269527824, -0.08917493801012517]
    - [-0.00013914304437735435, 0.00015687137827987552]
    - [-0.00013914304437735435, -0.00015687137827987552]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5211483188567327e-05}
  stable: true
  collocation_multipliers:
  - [-0.11825982269527824, 0.08917493801012517]
  - [-0.11825982269527824, -0.08917493801012517]
  - [-0.00013914304437735435, 0.00015687137827987552]
  - [-0.00013914304437735435, -0.00015687137827987552]
  arclength: 3.4548430127719465
  newton_iterations: 6
- parameter: 7.550087472168168
  frequency_hz: 7.55008747217
  initial_state: [0.7935203458605593, -0.7718178019115366, 12.382590366405989, 50.27798381283374]
  metrics:
    stroke_amplitude_deg: 47.374699579492194
    mean_lift_N: 0.010391066971100954
    mean_lift_gf: 1.0595939460571095
    mean_drag_N: 0.008188646530695676
    lift_to_drag: 1.2689602527291124
    lift_coefficient: 1.5409048094998121
    aero_power_W: 0.02204131180272439
    damping_power_W: 0.0006652059816018061
    input_power_W: 0.02270547549651905
    rotation_amplitude_deg: 66.06955150723742
    alpha_midstroke_deg: 24.973730012000885
    flip_phase_deg: -11.814259486036807
    flip_duration: 0.217
    floquet_multipliers:
    - [-0.20522993175510562, 0.02079959681046755]
    - [-0.20522993175510562, -0.02079959681046755]
    - [0.00036575985917857194, 0.0]
    - [5.812448517847316e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.5904689699470576e-05}
  stable: true
  collocation_multipliers:
  - [-0.20522993175510562, 0.02079959681046755]
  - [-0.20522993175510562, -0.02079959681046755]
  - [0.00036575985917857194, 0.0]
  - [5.812448517847316e-05, 0.0]
  arclength: 3.5184349519206934
  newton_iterations: 6
- parameter: 7.585201846328568
  frequency_hz: 7.58520184633
  initial_state: [0.7978069540827295, -0.7876678057561054, 12.763221472279382, 50.0383399684265]
  metrics:
    stroke_amplitude_deg: 47.710765269169926
    mean_lift_N: 0.01057850560231259
    mean_lift_gf: 1.0787073671755993
    mean_drag_N: 0.008290549192360152
    lift_to_drag: 1.2759716343111287
    lift_coefficient: 1.5323918805513719
    aero_power_W: 0.022543333604274365
    damping_power_W: 0.0006831262473775123
    input_power_W: 0.023226355798077948
    rotation_amplitude_deg: 66.10668082880919
    alpha_midstroke_deg: 24.950389372840306
    flip_phase_deg: -11.998771095487596
    flip_duration: 0.20925000000000002
    floquet_multipliers:
    - [-0.07059524151359867, 0.09328800062284077]
    - [-0.07059524151359867, -0.09328800062284077]
    - [-0.00025406036856903246, 1.7019886742107738e-05]
    - [-0.00025406036856903246, -1.7019886742107738e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.479978470759617e-06}
  stable: true
  collocation_multipliers:
  - [-0.07059524151359867, 0.09328800062284077]
  - [-0.07059524151359867, -0.09328800062284077]
  - [-0.00025406036856903246, 1.7019886742107738e-05]
  - [-0.00025406036856903246, -1.7019886742107738e-05]
  arclength: 3.5820268910694404
  newton_iterations: 5
- parameter: 7.606705928682336
  frequency_hz: 7.60670592868
  initial_state: [0.8005247162434718, -0.7970180083494371, 12.992154436499927, 49.92623935221805]
  metrics:
    stroke_amplitude_deg: 47.92062907017683
    mean_lift_N: 0.010694060801167837
    mean_lift_gf: 1.0904907181522576
    mean_drag_N: 0.008349986673145337
    lift_to_drag: 1.2807278885320086
    lift_coefficient: 1.5269223254687176
    aero_power_W: 0.022846196481801626
    damping_power_W: 0.0006940354321465991
    input_power_W: 0.02354242575075552
    rotation_amplitude_deg: 66.12894684633757
    alpha_midstroke_deg: 24.915043115257877
    flip_phase_deg: -12.105229039141953
    flip_duration: 0.20525000000000002
    floquet_multipliers:
    - [-0.1295574613234134, 0.07687954757276151]
    - [-0.1295574613234134, -0.07687954757276151]
    - [-0.0001017373004080904, 0.0001661567578954371]
    - [-0.0001017373004080904, -0.0001661567578954371]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.31865233651211e-05}
  stable: true
  collocation_multipliers:
  - [-0.1295574613234134, 0.07687954757276151]
  - [-0.1295574613234134, -0.07687954757276151]
  - [-0.0001017373004080904, 0.0001661567578954371]
  - [-0.0001017373004080904, -0.0001661567578954371]
  arclength: 3.623361651516126
  newton_iterations: 4
- parameter: 7.635409600438967
  frequency_hz: 7.63540960044
  initial_state: [0.8042270262789651, -0.8096161921177355, 13.311622170233989, 49.7628724606791]
  metrics:
    stroke_amplitude_deg: 48.20951010876082
    mean_lift_N: 0.010853169827170103
    mean_lift_gf: 1.1067153234968212
    mean_drag_N: 0.008434745536332017
    lift_to_drag: 1.2867216658073333
    lift_coefficient: 1.519634182294567
    aero_power_W: 0.023275508657611226
    damping_power_W: 0.0007092986564533306
    input_power_W: 0.02398658177044352
    rotation_amplitude_deg: 66.15700924902083
    alpha_midstroke_deg: 24.904914447279516
    flip_phase_deg: -12.243441816451995
    flip_duration: 0.20075
    floquet_multipliers:
    - [-0.23018358757605561, 0.02648118225973341]
    - [-0.23018358757605561, -0.02648118225973341]
    - [0.00048039066100696653, 0.0]
    - [3.188602247220407e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.397704249594363e-05}
  stable: true
  collocation_multipliers:
  - [-0.23018358757605561, 0.02648118225973341]
  - [-0.23018358757605561, -0.02648118225973341]
  - [0.00048039066100696653, 0.0]
  - [3.188602247220407e-05, 0.0]
  arclength: 3.677096840096817
  newton_iterations: 4
- parameter: 7.674250876337956
  frequency_hz: 7.67425087634
  initial_state: [0.8094232197006019, -0.826252714779214, 13.750139062225738, 49.57121163162157]
  metrics:
    stroke_amplitude_deg: 48.61304925958869
    mean_lift_N: 0.01107353538179039
    mean_lift_gf: 1.1291863563796394
    mean_drag_N: 0.008550474002948106
    lift_to_drag: 1.2950785392683917
    lift_coefficient: 1.5094584315755706
    aero_power_W: 0.02387322741761735
    damping_power_W: 0.0007304932668377429
    input_power_W: 0.024603282663841305
    rotation_amplitude_deg: 66.20107026082077
    alpha_midstroke_deg: 24.94798295865251
    flip_phase_deg: -12.4189142279217
    flip_duration: 0.19500000000000003
    floquet_multipliers:
    - [-0.2413674206044157, 0.0569158902209839]
    - [-0.2413674206044157, -0.0569158902209839]
    - [0.0005720475411396397, 0.0]
    - [2.1893800305790793e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.780334030108674e-05}
  stable: true
  collocation_multipliers:
  - [-0.2413674206044157, 0.0569158902209839]
  - [-0.2413674206044157, -0.0569158902209839]
  - [0.0005720475411396397, 0.0]
  - [2.1893800305790793e-05, 0.0]
  arclength: 3.746952585251716
  newton_iterations: 5
- parameter: 7.698224822223955
  frequency_hz: 7.69822482222
  initial_state: [0.8127298379420089, -0.8361600072910202, 14.021489921505347, 49.47352312662285]
  metrics:
    stroke_amplitude_deg: 48.86806202276258
    mean_lift_N: 0.011211809248968602
    mean_lift_gf: 1.1432863667989173
    mean_drag_N: 0.008621429380188478
    lift_to_drag: 1.300458283023539
    lift_coefficient: 1.5029926546901102
    aero_power_W: 0.02424760243171691
    damping_power_W: 0.0007436967254329104
    input_power_W: 0.024989522190416093
    rotation_amplitude_deg: 66.22690583434547
    alpha_midstroke_deg: 24.915732187218335
    flip_phase_deg: -12.519805815447647
    flip_duration: 0.19175000000000003
    floquet_multipliers:
    - [-0.2438035298856566, 0.06926674947003715]
    - [-0.2438035298856566, -0.06926674947003715]
    - [0.0005901676977845185, 0.0]
    - [1.9512431720922814e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.110847179014807e-05}
  stable: true
  collocation_multipliers:
  - [-0.2438035298856566, 0.06926674947003715]
  - [-0.2438035298856566, -0.06926674947003715]
  - [0.0005901676977845185, 0.0]
  - [1.9512431720922814e-05, 0.0]
  arclength: 3.7923588196024
  newton_iterations: 4
- parameter: 7.7301155091745155
  frequency_hz: 7.73011550917
  initial_state: [0.8172065818530736, -0.8487580076986213, 14.380488120098544, 49.36555649632697]
  metrics:
    stroke_amplitude_deg: 49.21131632515438
    mean_lift_N: 0.011397475567957092
    mean_lift_gf: 1.1622190623665667
    mean_drag_N: 0.008714351985073263
    lift_to_drag: 1.307897086034593
    lift_coefficient: 1.494236394933985
    aero_power_W: 0.024748336799236034
    damping_power_W: 0.0007611218221295244
    input_power_W: 0.025506979152380732
    rotation_amplitude_deg: 66.25973304666391
    alpha_midstroke_deg: 24.905093435915415
    flip_phase_deg: -12.644212184010854
    flip_duration: 0.1885
    floquet_multipliers:
    - [-0.18273055270061478, 0.029195783221983906]
    - [-0.18273055270061478, -0.029195783221983906]
    - [9.846388268918468e-05, 0.00010164041880797388]
    - [9.846388268918468e-05, -0.00010164041880797388]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.720747290433786e-05}
  stable: true
  collocation_multipliers:
  - [-0.18273055270061478, 0.029195783221983906]
  - [-0.18273055270061478, -0.029195783221983906]
  - [9.846388268918468e-05, 0.00010164041880797388]
  - [9.846388268918468e-05, -0.00010164041880797388]
  arclength: 3.851386924258289
  newton_iterations: 4
- parameter: 7.773632207189097
  frequency_hz: 7.77363220719
  initial_state: [0.8234513860044386, -0.8641535295612174, 14.855751877050283, 49.2714158158001]
  metrics:
    stroke_amplitude_deg: 49.68280990907204
    mean_lift_N: 0.011652794421804419
    mean_lift_gf: 1.1882543398412728
    mean_drag_N: 0.008835982438766588
    lift_to_drag: 1.3187887710912007
    lift_coefficient: 1.4821166196927973
    aero_power_W: 0.025426731867258492
    damping_power_W: 0.0007840968868966597
    input_power_W: 0.026210767616286636
    rotation_amplitude_deg: 66.30026238654172
    alpha_midstroke_deg: 24.937166840739405
    flip_phase_deg: -12.788377245408407
    flip_duration: 0.18425000000000002
    floquet_multipliers:
    - [-0.12883037604217754, 0.06435391576841697]
    - [-0.12883037604217754, -0.06435391576841697]
    - [3.5302328789832954e-05, 0.0001725360652208739]
    - [3.5302328789832954e-05, -0.0001725360652208739]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.332547806717144e-06}
  stable: true
  collocation_multipliers:
  - [-0.12883037604217754, 0.06435391576841697]
  - [-0.12883037604217754, -0.06435391576841697]
  - [3.5302328789832954e-05, 0.0001725360652208739]
  - [3.5302328789832954e-05, -0.0001725360652208739]
  arclength: 3.9281234603109456
  newton_iterations: 5
- parameter: 7.801016536770265
  frequency_hz: 7.80101653677
  initial_state: [0.8272489880672017, -0.8715027640823384, 15.138401221135666, 49.20796569460601]
  metrics:
    stroke_amplitude_deg: 49.96744936490109
    mean_lift_N: 0.011814775745006816
    mean_lift_gf: 1.204771837988183
    mean_drag_N: 0.008912849779672067
    lift_to_drag: 1.3255890132865586
    lift_coefficient: 1.4752352964913893
    aero_power_W: 0.025857031508343897
    damping_power_W: 0.0007971549006229517
    input_power_W: 0.02665639569370753
    rotation_amplitude_deg: 66.32604199326055
    alpha_midstroke_deg: 24.89409730877944
    flip_phase_deg: -12.847656454339447
    flip_duration: 0.18250000000000002
    floquet_multipliers:
    - [-0.16841384413560642, 0.03414268574038265]
    - [-0.16841384413560642, -0.03414268574038265]
    - [0.0009243605181451262, 0.0]
    - [2.242289655993679e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.288009999794851e-05}
  stable: true
  collocation_multipliers:
  - [-0.16841384413560642, 0.03414268574038265]
  - [-0.16841384413560642, -0.03414268574038265]
  - [0.0009243605181451262, 0.0]
  - [2.242289655993679e-05, 0.0]
  arclength: 3.9780022087451723
  newton_iterations: 4
- parameter: 7.820903651285279
  frequency_hz: 7.82090365129
  initial_state: [0.8292800817348686, -0.8717003734699615, 15.307431786009682, 49.047033229120395]
  metrics:
    stroke_amplitude_deg: 50.12426407767065
    mean_lift_N: 0.011931922650168143
    mean_lift_gf: 1.2167174978375024
    mean_drag_N: 0.008976469920772138
    lift_to_drag: 1.3292444307708193
    lift_coefficient: 1.4730351505012187
    aero_power_W: 0.026183310686631295
    damping_power_W: 0.0008029357190302328
    input_power_W: 0.026987953640615257
    rotation_amplitude_deg: 66.33787693040347
    alpha_midstroke_deg: 24.878246167056183
    flip_phase_deg: -12.8258343545637
    flip_duration: 0.18250000000000002
    floquet_multipliers:
    - [-0.22582706739950736, 0.08048637133621234]
    - [-0.22582706739950736, -0.08048637133621234]
    - [0.003123884372195183, 0.0]
    - [3.291533188719866e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.325914800596293e-05}
  stable: true
  collocation_multipliers:
  - [-0.22582706739950736, 0.08048637133621234]
  - [-0.22582706739950736, -0.08048637133621234]
  - [0.003123884372195183, 0.0]
  - [3.291533188719866e-06, 0.0]
  arclength: 4.01042339522742
  newton_iterations: 3
- parameter: 7.833537078033847
  frequency_hz: 7.83353707803
  initial_state: [0.8291916342845556, -0.8640880937454228, 15.354008568710018, 48.64444624556978]
  metrics:
    stroke_amplitude_deg: 50.132581337923284
    mean_lift_N: 0.01200142299438739
    mean_lift_gf: 1.2238045606182937
    mean_drag_N: 0.009026878097055959
    lift_to_drag: 1.32952088920992
    lift_coefficient: 1.47635015180018
    aero_power_W: 0.026402334692797923
    damping_power_W: 0.000800237152413035
    input_power_W: 0.027202680158191897
    rotation_amplitude_deg: 66.33624454682798
    alpha_midstroke_deg: 24.905989495959396
    flip_phase_deg: -12.725715324601202
    flip_duration: 0.18525
    floquet_multipliers:
    - [0.30727860931952167, 0.0]
    - [0.015080560773818828, 0.0]
    - [0.013480301325776323, 0.0]
    - [9.248608780761394e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.981702549507444e-06}
  stable: true
  collocation_multipliers:
  - [0.30727860931952167, 0.0]
  - [0.015080560773818828, 0.0]
  - [0.013480301325776323, 0.0]
  - [9.248608780761394e-06, 0.0]
  arclength: 4.0314971664408805
  newton_iterations: 5
- parameter: 7.839454350663699
  frequency_hz: 7.83945435066
  initial_state: [0.8288956027103846, -0.8596707324056402, 15.361063131156413, 48.371685964185566]
  metrics:
    stroke_amplitude_deg: 50.11897779937061
    mean_lift_N: 0.012030118002874072
    mean_lift_gf: 1.2267306371568345
    mean_drag_N: 0.00904706298615554
    lift_to_drag: 1.3297263455867847
    lift_coefficient: 1.4784491021058639
    aero_power_W: 0.026490738306944858
    damping_power_W: 0.000797673738769378
    input_power_W: 0.027291350061862063
    rotation_amplitude_deg: 66.33116438993149
    alpha_midstroke_deg: 24.896821295040088
    flip_phase_deg: -12.6773735853641
    flip_duration: 0.187
    floquet_multipliers:
    - [0.0452049408323066, 0.049255663927892816]
    - [0.0452049408323066, -0.049255663927892816]
    - [0.007880206025243917, 0.0]
    - [1.6330496142930716e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010765374894122759}
  stable: true
  collocation_multipliers:
  - [0.0452049408323066, 0.049255663927892816]
  - [0.0452049408323066, -0.049255663927892816]
  - [0.007880206025243917, 0.0]
  - [1.6330496142930716e-05, 0.0]
  arclength: 4.04519511772963
  newton_iterations: 4
- parameter: 7.846268425131136
  frequency_hz: 7.84626842513
  initial_state: [0.8286377196478761, -0.8565893291392899, 15.410133891048085, 47.98342062778801]
  metrics:
    stroke_amplitude_deg: 50.121441294959105
    mean_lift_N: 0.012070698388013402
    mean_lift_gf: 1.2308686848223809
    mean_drag_N: 0.009083408487657312
    lift_to_drag: 1.3288732312782443
    lift_coefficient: 1.4807152329981237
    aero_power_W: 0.026646813728909122
    damping_power_W: 0.0007969874953164867
    input_power_W: 0.0274396292350306
    rotation_amplitude_deg: 66.33477389496522
    alpha_midstroke_deg: 24.917077711271308
    flip_phase_deg: -12.643400396717098
    flip_duration: 0.18875000000000003
    floquet_multipliers:
    - [-0.06483608308087568, 0.05347352528597777]
    - [-0.06483608308087568, -0.05347352528597777]
    - [0.0022338641672408587, 0.0]
    - [3.5861196016497746e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015204247693273123}
  stable: true
  collocation_multipliers:
  - [-0.06483608308087568, 0.05347352528597777]
  - [-0.06483608308087568, -0.05347352528597777]
  - [0.0022338641672408587, 0.0]
  - [3.5861196016497746e-05, 0.0]
  arclength: 4.063002454405004
  newton_iterations: 4
- parameter: 7.856507480267597
  frequency_hz: 7.85650748027
  initial_state: [0.828451390568477, -0.8525773963524629, 15.449779363950444, 47.5007032974308]
  metrics:
    stroke_amplitude_deg: 50.12480126137053
    mean_lift_N: 0.012120408186831468
    mean_lift_gf: 1.2359376736022463
    mean_drag_N: 0.009113569129978561
    lift_to_drag: 1.3299299115383987
    lift_coefficient: 1.4827414661800056
    aero_power_W: 0.026796581033942474
    damping_power_W: 0.000794768799368024
    input_power_W: 0.02759422623243082
    rotation_amplitude_deg: 66.3318864959462
    alpha_midstroke_deg: 24.880646501747577
    flip_phase_deg: -12.613517292417939
    flip_duration: 0.191
    floquet_multipliers:
    - [-0.029819296434556233, 0.06625362815477989]
    - [-0.029819296434556233, -0.06625362815477989]
    - [-0.00021350577826580581, 0.00024788901350868614]
    - [-0.00021350577826580581, -0.00024788901350868614]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001042391656897539}
  stable: true
  collocation_multipliers:
  - [-0.029819296434556233, 0.06625362815477989]
  - [-0.029819296434556233, -0.06625362815477989]
  - [-0.00021350577826580581, 0.00024788901350868614]
  - [-0.00021350577826580581, -0.00024788901350868614]
  arclength: 4.086151992082991
  newton_iterations: 5
- parameter: 7.868587640034047
  frequency_hz: 7.86858764003
  initial_state: [0.8284537422017544, -0.8506521920027071, 15.543136325471483, 46.89815394243718]
  metrics:
    stroke_amplitude_deg: 50.15604840007108
    mean_lift_N: 0.012187112895857792
    mean_lift_gf: 1.242739660929858
    mean_drag_N: 0.009160841191098083
    lift_to_drag: 1.3303486701309095
    lift_coefficient: 1.4844760906944028
    aero_power_W: 0.027024603144147463
    damping_power_W: 0.0007949862484995487
    input_power_W: 0.027821666150334712
    rotation_amplitude_deg: 66.33693760474758
    alpha_midstroke_deg: 24.85748444722846
    flip_phase_deg: -12.609335129189216
    flip_duration: 0.1935
    floquet_multipliers:
    - [-0.015499166197324735, 0.07533742215320716]
    - [-0.015499166197324735, -0.07533742215320716]
    - [-0.00028543310776129856, 0.00011492848551979823]
    - [-0.00028543310776129856, -0.00011492848551979823]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.464533850988024e-05}
  stable: true
  collocation_multipliers:
  - [-0.015499166197324735, 0.07533742215320716]
  - [-0.015499166197324735, -0.07533742215320716]
  - [-0.00028543310776129856, 0.00011492848551979823]
  - [-0.00028543310776129856, -0.00011492848551979823]
  arclength: 4.116246391064373
  newton_iterations: 5
- parameter: 7.884603851384286
  frequency_hz: 7.88460385138
  initial_state: [0.8287213252601688, -0.8501693081186715, 15.682203535832942, 46.13564295838431]
  metrics:
    stroke_amplitude_deg: 50.21672302426487
    mean_lift_N: 0.012276487097867845
    mean_lift_gf: 1.2518532932110196
    mean_drag_N: 0.009220375948653195
    lift_to_drag: 1.3314519024206437
    lift_coefficient: 1.485696806586508
    aero_power_W: 0.027324476303404344
    damping_power_W: 0.0007967280195830275
    input_power_W: 0.028123496297054604
    rotation_amplitude_deg: 66.34503983253276
    alpha_midstroke_deg: 24.880560004289034
    flip_phase_deg: -12.632427631567152
    flip_duration: 0.196
    floquet_multipliers:
    - [-0.043974312241322186, 0.08265869996284382]
    - [-0.043974312241322186, -0.08265869996284382]
    - [-6.264210207036823e-05, 0.0002428984553752262]
    - [-6.264210207036823e-05, -0.0002428984553752262]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.149676850361412e-05}
  stable: true
  collocation_multipliers:
  - [-0.043974312241322186, 0.08265869996284382]
  - [-0.043974312241322186, -0.08265869996284382]
  - [-6.264210207036823e-05, 0.0002428984553752262]
  - [-6.264210207036823e-05, -0.0002428984553752262]
  arclength: 4.15536910974017
  newton_iterations: 5
- parameter: 7.894738135906916
  frequency_hz: 7.89473813591
  initial_state: [0.8289910831738487, -0.8509970357411695, 15.788555670441056, 45.65288416259263]
  metrics:
    stroke_amplitude_deg: 50.26668579826091
    mean_lift_N: 0.012336373066099767
    mean_lift_gf: 1.2579599624846167
    mean_drag_N: 0.00926224000399595
    lift_to_drag: 1.3318995254687378
    lift_coefficient: 1.4861549859847194
    aero_power_W: 0.027533821490719073
    damping_power_W: 0.0007989780548641678
    input_power_W: 0.028332030909252695
    rotation_amplitude_deg: 66.35187537901861
    alpha_midstroke_deg: 24.856561682641683
    flip_phase_deg: -12.659170732473958
    flip_duration: 0.197
    floquet_multipliers:
    - [-0.07158663937406454, 0.071478996164302]
    - [-0.07158663937406454, -0.071478996164302]
    - [4.377786808262613e-05, 0.0002265129409111712]
    - [4.377786808262613e-05, -0.0002265129409111712]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.7129588168516784e-05}
  stable: true
  collocation_multipliers:
  - [-0.07158663937406454, 0.071478996164302]
  - [-0.07158663937406454, -0.071478996164302]
  - [4.377786808262613e-05, 0.0002265129409111712]
  - [4.377786808262613e-05, -0.0002265129409111712]
  arclength: 4.180798876879439
  newton_iterations: 4
- parameter: 7.907864266431215
  frequency_hz: 7.90786426643
  initial_state: [0.829431257444187, -0.8527413913191605, 15.930084872568756, 45.05307706420481]
  metrics:
    stroke_amplitude_deg: 50.337626611476075
    mean_lift_N: 0.012414123863020796
    mean_lift_gf: 1.2658883373038496
    mean_drag_N: 0.009314473309170252
    lift_to_drag: 1.3327778663339866
    lift_coefficient: 1.4863625789322714
    aero_power_W: 0.02780141341996395
    damping_power_W: 0.0008023261683922424
    input_power_W: 0.028600185444783936
    rotation_amplitude_deg: 66.36064148668994
    alpha_midstroke_deg: 24.88786968576848
    flip_phase_deg: -12.702783994084463
    flip_duration: 0.1985
    floquet_multipliers:
    - [-0.11577540111408342, 0.027630342780355595]
    - [-0.11577540111408342, -0.027630342780355595]
    - [0.0005487206371006237, 0.0]
    - [6.879653242601312e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012426994849799546}
  stable: true
  collocation_multipliers:
  - [-0.11577540111408342, 0.027630342780355595]
  - [-0.11577540111408342, -0.027630342780355595]
  - [0.0005487206371006237, 0.0]
  - [6.879653242601312e-05, 0.0]
  arclength: 4.213857574160487
  newton_iterations: 4
- parameter: 7.925174810265704
  frequency_hz: 7.92517481027
  initial_state: [0.8301714751049382, -0.8557109629444027, 16.10902435165922, 44.32293057555211]
  metrics:
    stroke_amplitude_deg: 50.437345098583336
    mean_lift_N: 0.012513865627456034
    mean_lift_gf: 1.2760591667344132
    mean_drag_N: 0.009374536505655208
    lift_to_drag: 1.3348783291746764
    lift_coefficient: 1.4858737860218458
    aero_power_W: 0.028126171776206646
    damping_power_W: 0.0008067449091776587
    input_power_W: 0.028932389918461983
    rotation_amplitude_deg: 66.37115141846196
    alpha_midstroke_deg: 24.87840524966739
    flip_phase_deg: -12.772436830098814
    flip_duration: 0.2
    floquet_multipliers:
    - [-0.10127561151474966, 0.05567783237274584]
    - [-0.10127561151474966, -0.05567783237274584]
    - [0.00027244184380751746, 0.0]
    - [0.00014532286015965287, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.8206823695047474e-05}
  stable: true
  collocation_multipliers:
  - [-0.10127561151474966, 0.05567783237274584]
  - [-0.10127561151474966, -0.05567783237274584]
  - [0.00027244184380751746, 0.0]
  - [0.00014532286015965287, 0.0]
  arclength: 4.256833880625851
  newton_iterations: 5
- parameter: 7.947867530750569
  frequency_hz: 7.94786753075
  initial_state: [0.8313186547306377, -0.8611027168643163, 16.365741046514348, 43.393098447661835]
  metrics:
    stroke_amplitude_deg: 50.58545155198125
    mean_lift_N: 0.012649343416527138
    mean_lift_gf: 1.2898740565358342
    mean_drag_N: 0.009456822005018906
    lift_to_drag: 1.337589246135108
    lift_coefficient: 1.484663570809563
    aero_power_W: 0.02857368415802567
    damping_power_W: 0.0008140794551457955
    input_power_W: 0.02938857802931203
    rotation_amplitude_deg: 66.38758394531494
    alpha_midstroke_deg: 24.846129121328193
    flip_phase_deg: -12.879165920819199
    flip_duration: 0.2015
    floquet_multipliers:
    - [-0.14597488918990698, 0.019741734782157787]
    - [-0.14597488918990698, -0.019741734782157787]
    - [0.00133298347181931, 0.0]
    - [1.7246751209191817e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7711995447748217e-05}
  stable: true
  collocation_multipliers:
  - [-0.14597488918990698, 0.019741734782157787]
  - [-0.14597488918990698, -0.019741734782157787]
  - [0.00133298347181931, 0.0]
  - [1.7246751209191817e-05, 0.0]
  arclength: 4.312703079030824
  newton_iterations: 5
- parameter: 7.962169259730805
  frequency_hz: 7.96216925973
  initial_state: [0.8321229493034421, -0.8651166380560176, 16.535941479187063, 42.82602034550529]
  metrics:
    stroke_amplitude_deg: 50.68631306622587
    mean_lift_N: 0.012736489230775869
    mean_lift_gf: 1.2987604565040936
    mean_drag_N: 0.009509731763014766
    lift_to_drag: 1.3393110918554614
    lift_coefficient: 1.4836043203222686
    aero_power_W: 0.028863430334820958
    damping_power_W: 0.0008193350011444452
    input_power_W: 0.029683580335422732
    rotation_amplitude_deg: 66.39860070693219
    alpha_midstroke_deg: 24.852312596708558
    flip_phase_deg: -12.9525409347395
    flip_duration: 0.20225
    floquet_multipliers:
    - [-0.14624165337537753, 0.011081247002727704]
    - [-0.14624165337537753, -0.011081247002727704]
    - [0.0011676183533127838, 0.0]
    - [1.879899167384653e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7456238368806626e-05}
  stable: true
  collocation_multipliers:
  - [-0.14624165337537753, 0.011081247002727704]
  - [-0.14624165337537753, -0.011081247002727704]
  - [0.0011676183533127838, 0.0]
  - [1.879899167384653e-05, 0.0]
  arclength: 4.349018057994056
  newton_iterations: 4
- parameter: 7.980831379655502
  frequency_hz: 7.98083137966
  initial_state: [0.8332627871397862, -0.8709116552982624, 16.765217512890914, 42.10742522528473]
  metrics:
    stroke_amplitude_deg: 50.82560735644362
    mean_lift_N: 0.012852132355223728
    mean_lift_gf: 1.310552773395984
    mean_drag_N: 0.00957924883896051
    lift_to_drag: 1.3416638998824018
    lift_coefficient: 1.481925381025337
    aero_power_W: 0.029248106017575045
    damping_power_W: 0.0008268217683828101
    input_power_W: 0.03007511806586946
    rotation_amplitude_deg: 66.41546050690093
    alpha_midstroke_deg: 24.91235585425564
    flip_phase_deg: -13.053771767005026
    flip_duration: 0.20275
    floquet_multipliers:
    - [-0.14098488061946313, 0.0045876278694897505]
    - [-0.14098488061946313, -0.0045876278694897505]
    - [0.0009300201252478734, 0.0]
    - [2.5368910820469802e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.326821766375641e-06}
  stable: true
  collocation_multipliers:
  - [-0.14098488061946313, 0.0045876278694897505]
  - [-0.14098488061946313, -0.0045876278694897505]
  - [0.0009300201252478734, 0.0]
  - [2.5368910820469802e-05, 0.0]
  arclength: 4.396227530646257
  newton_iterations: 4
- parameter: 8.005289945639522
  frequency_hz: 8.00528994564
  initial_state: [0.83488818312679, -0.8793202643970665, 17.07906035827897, 41.19433845954858]
  metrics:
    stroke_amplitude_deg: 51.020583313138076
    mean_lift_N: 0.013007804368058054
    mean_lift_gf: 1.3264269009353913
    mean_drag_N: 0.009671792821582644
    lift_to_drag: 1.344921733541592
    lift_coefficient: 1.4793522480927925
    aero_power_W: 0.029767382197539185
    damping_power_W: 0.0008376320457049348
    input_power_W: 0.0306034473656953
    rotation_amplitude_deg: 66.43916304674435
    alpha_midstroke_deg: 24.870396237342742
    flip_phase_deg: -13.193280478943558
    flip_duration: 0.203
    floquet_multipliers:
    - [-0.1512054436684724, 0.016892413765839047]
    - [-0.1512054436684724, -0.016892413765839047]
    - [0.0009895667119428847, 0.0]
    - [2.033297242922653e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.119938058274804e-05}
  stable: true
  collocation_multipliers:
  - [-0.1512054436684724, 0.016892413765839047]
  - [-0.1512054436684724, -0.016892413765839047]
  - [0.0009895667119428847, 0.0]
  - [2.033297242922653e-05, 0.0]
  arclength: 4.457599845094119
  newton_iterations: 5
- parameter: 8.020885999139358
  frequency_hz: 8.02088599914
  initial_state: [0.8359940961029709, -0.8850126267272772, 17.282830205296026, 40.636040674535195]
  metrics:
    stroke_amplitude_deg: 51.15036562669281
    mean_lift_N: 0.013108319390118391
    mean_lift_gf: 1.3366765806996672
    mean_drag_N: 0.009730282129332307
    lift_to_drag: 1.3471674526890502
    lift_coefficient: 1.4774657206536197
    aero_power_W: 0.03010052945808879
    damping_power_W: 0.000844846623550725
    input_power_W: 0.030943649844185184
    rotation_amplitude_deg: 66.45063572559675
    alpha_midstroke_deg: 24.867531247952165
    flip_phase_deg: -13.284815050699907
    flip_duration: 0.20275
    floquet_multipliers:
    - [-0.15507574011687073, 0.020849384842684393]
    - [-0.15507574011687073, -0.020849384842684393]
    - [0.0009068960463791502, 0.0]
    - [2.0499786750424555e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.578648488538316e-05}
  stable: true
  collocation_multipliers:
  - [-0.15507574011687073, 0.020849384842684393]
  - [-0.15507574011687073, -0.020849384842684393]
  - [0.0009068960463791502, 0.0]
  - [2.0499786750424555e-05, 0.0]
  arclength: 4.49749184948523
  newton_iterations: 4
- parameter: 8.041349179883255
  frequency_hz: 8.04134917988
  initial_state: [0.8375369260702815, -0.8927832158127593, 17.55101822579222, 39.93853298316796]
  metrics:
    stroke_amplitude_deg: 51.3263484129212
    mean_lift_N: 0.013241063961841597
    mean_lift_gf: 1.3502127598967635
    mean_drag_N: 0.00980480612530444
    lift_to_drag: 1.3504666785474517
    lift_coefficient: 1.4746769002339735
    aero_power_W: 0.03053463775022608
    damping_power_W: 0.000854594220127215
    input_power_W: 0.03138901043828474
    rotation_amplitude_deg: 66.47078046242751
    alpha_midstroke_deg: 24.83012300573515
    flip_phase_deg: -13.407324371255546
    flip_duration: 0.20225
    floquet_multipliers:
    - [-0.14739151769809944, 0.015599205919132835]
    - [-0.14739151769809944, -0.015599205919132835]
    - [0.00048546832139438194, 0.0]
    - [4.2804886429270405e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.0576314915331284e-06}
  stable: true
  collocation_multipliers:
  - [-0.14739151769809944, 0.015599205919132835]
  - [-0.14739151769809944, -0.015599205919132835]
  - [0.00048546832139438194, 0.0]
  - [4.2804886429270405e-05, 0.0]
  arclength: 4.549351455193674
  newton_iterations: 4
- parameter: 8.054720361013958
  frequency_hz: 8.05472036101
  initial_state: [0.8385717001287362, -0.8981090613978929, 17.73500265886985, 39.481942255483844]
  metrics:
    stroke_amplitude_deg: 51.446273383220436
    mean_lift_N: 0.013330533493806442
    mean_lift_gf: 1.3593361131279735
    mean_drag_N: 0.00985633037356878
    lift_to_drag: 1.3524844428464224
    lift_coefficient: 1.472825599923137
    aero_power_W: 0.03083322994655125
    damping_power_W: 0.0008614701026757695
    input_power_W: 0.03169333689341802
    rotation_amplitude_deg: 66.48326745250786
    alpha_midstroke_deg: 24.84146962053548
    flip_phase_deg: -13.488000469188613
    flip_duration: 0.20125000000000004
    floquet_multipliers:
    - [-0.1286721513418631, 0.04414404620581079]
    - [-0.1286721513418631, -0.04414404620581079]
    - [0.00017804453621535392, 0.0]
    - [0.00013199910282980462, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.301080108988896e-05}
  stable: true
  collocation_multipliers:
  - [-0.1286721513418631, 0.04414404620581079]
  - [-0.1286721513418631, -0.04414404620581079]
  - [0.00017804453621535392, 0.0]
  - [0.00013199910282980462, 0.0]
  arclength: 4.583060198904162
  newton_iterations: 4
- parameter: 8.072391794828148
  frequency_hz: 8.07239179483
  initial_state: [0.8400068900567849, -0.9052902878057782, 17.97675832989139, 38.90845328140498]
  metrics:
    stroke_amplitude_deg: 51.60825789490116
    mean_lift_N: 0.0134489385359216
    mean_lift_gf: 1.3714100672422895
    mean_drag_N: 0.009922122310872559
    lift_to_drag: 1.3554497832771515
    lift_coefficient: 1.4701366925270891
    aero_power_W: 0.031222695341199154
    damping_power_W: 0.0008706627382982653
    input_power_W: 0.03209221219254213
    rotation_amplitude_deg: 66.5018168997251
    alpha_midstroke_deg: 24.821721204931187
    flip_phase_deg: -13.5954496531381
    flip_duration: 0.2005
    floquet_multipliers:
    - [-0.14291176821441837, 0.028170636751696978]
    - [-0.14291176821441837, -0.028170636751696978]
    - [0.0002686929249208682, 0.0]
    - [7.608418260648092e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.570607561779716e-05}
  stable: true
  collocation_multipliers:
  - [-0.14291176821441837, 0.028170636751696978]
  - [-0.14291176821441837, -0.028170636751696978]
  - [0.0002686929249208682, 0.0]
  - [7.608418260648092e-05, 0.0]
  arclength: 4.626881565727797
  newton_iterations: 4
- parameter: 8.095242226378703
  frequency_hz: 8.09524222638
  initial_state: [0.8419988757185284, -0.9147653942594054, 18.283064879842037, 38.23002396549012]
  metrics:
    stroke_amplitude_deg: 51.823128319479046
    mean_lift_N: 0.013601509631882773
    mean_lift_gf: 1.3869679892606317
    mean_drag_N: 0.010000990530403032
    lift_to_drag: 1.360016249443908
    lift_coefficient: 1.4661983839382258
    aero_power_W: 0.03170840226224805
    damping_power_W: 0.0008824550564072379
    input_power_W: 0.03259591252121258
    rotation_amplitude_deg: 66.52032106862708
    alpha_midstroke_deg: 24.82824862858661
    flip_phase_deg: -13.735330613337737
    flip_duration: 0.19825
    floquet_multipliers:
    - [-0.14408743971088184, 0.1325043849212107]
    - [-0.14408743971088184, -0.1325043849212107]
    - [0.0006937662837967056, 0.0]
    - [1.6022275237220846e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00015508700834795795}
  stable: true
  collocation_multipliers:
  - [-0.14408743971088184, 0.1325043849212107]
  - [-0.14408743971088184, -0.1325043849212107]
  - [0.0006937662837967056, 0.0]
  - [1.6022275237220846e-05, 0.0]
  arclength: 4.683849342598522
  newton_iterations: 4
- parameter: 8.126057033540649
  frequency_hz: 8.12605703354
  initial_state: [0.8447685229607464, -0.9281357675093734, 18.723272497125105, 37.31669352923099]
  metrics:
    stroke_amplitude_deg: 52.128707367930645
    mean_lift_N: 0.013816303595557968
    mean_lift_gf: 1.4088708779815704
    mean_drag_N: 0.010116645451407402
    lift_to_drag: 1.365700089216419
    lift_coefficient: 1.4608001165102777
    aero_power_W: 0.03241369745152267
    damping_power_W: 0.0008999494402523128
    input_power_W: 0.03331956650570083
    rotation_amplitude_deg: 66.55309842170004
    alpha_midstroke_deg: 24.810932042593116
    flip_phase_deg: -13.922296169250616
    flip_duration: 0.19475
    floquet_multipliers:
    - [-0.16384182154169313, 0.07257987819334522]
    - [-0.16384182154169313, -0.07257987819334522]
    - [0.0003097674718696504, 0.0]
    - [4.2048068811646723e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001776617929537874}
  stable: true
  collocation_multipliers:
  - [-0.16384182154169313, 0.07257987819334522]
  - [-0.16384182154169313, -0.07257987819334522]
  - [0.0003097674718696504, 0.0]
  - [4.2048068811646723e-05, 0.0]
  arclength: 4.757907452530465
  newton_iterations: 4
- parameter: 8.16517201036135
  frequency_hz: 8.16517201036
  initial_state: [0.8483929004843388, -0.9456955730919477, 19.315336831128494, 36.17624091374169]
  metrics:
    stroke_amplitude_deg: 52.53745994051257
    mean_lift_N: 0.014101211122498198
    mean_lift_gf: 1.4379233604236104
    mean_drag_N: 0.010273600290663095
    lift_to_drag: 1.3725676222106609
    lift_coefficient: 1.453784941150962
    aero_power_W: 0.03337350383106327
    damping_power_W: 0.0009240826908876174
    input_power_W: 0.0342963821841944
    rotation_amplitude_deg: 66.59702266535662
    alpha_midstroke_deg: 24.86390337125118
    flip_phase_deg: -14.154102654111371
    flip_duration: 0.19000000000000003
    floquet_multipliers:
    - [-0.12495314146448375, 0.17280713564810057]
    - [-0.12495314146448375, -0.17280713564810057]
    - [3.0665721945553475e-05, 8.780686763546795e-05]
    - [3.0665721945553475e-05, -8.780686763546795e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.5115591785128766e-05}
  stable: true
  collocation_multipliers:
  - [-0.12495314146448375, 0.17280713564810057]
  - [-0.12495314146448375, -0.17280713564810057]
  - [3.0665721945553475e-05, 8.780686763546795e-05]
  - [3.0665721945553475e-05, -8.780686763546795e-05]
  arclength: 4.854182995441991
  newton_iterations: 4
- parameter: 8.192443470080793
  frequency_hz: 8.19244347008
  initial_state: [0.8511870362844115, -0.9580607650067764, 19.71563521771546, 35.51060309559402]
  metrics:
    stroke_amplitude_deg: 52.83269802961856
    mean_lift_N: 0.014299184828833626
    mean_lift_gf: 1.458111060232967
    mean_drag_N: 0.010372110995553217
    lift_to_drag: 1.3786185700253346
    lift_coefficient: 1.4480760316590744
    aero_power_W: 0.0340110792445925
    damping_power_W: 0.000940657385916736
    input_power_W: 0.0349560432130803
    rotation_amplitude_deg: 66.6222582655392
    alpha_midstroke_deg: 24.842706949178247
    flip_phase_deg: -14.312290411599637
    flip_duration: 0.18625
    floquet_multipliers:
    - [-0.15573170127762387, 0.11773150484150437]
    - [-0.15573170127762387, -0.11773150484150437]
    - [4.567486597224598e-06, 9.790987357851455e-05]
    - [4.567486597224598e-06, -9.790987357851455e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001231999441360236}
  stable: true
  collocation_multipliers:
  - [-0.15573170127762387, 0.11773150484150437]
  - [-0.15573170127762387, -0.11773150484150437]
  - [4.567486597224598e-06, 9.790987357851455e-05]
  - [4.567486597224598e-06, -9.790987357851455e-05]
  arclength: 4.916762098334482
  newton_iterations: 4
- parameter: 8.224951442180883
  frequency_hz: 8.22495144218
  initial_state: [0.8546252720493179, -0.9731883159612339, 20.220779291819916, 34.73048153258837]
  metrics:
    stroke_amplitude_deg: 53.20261434951467
    mean_lift_N: 0.01454554830223451
    mean_lift_gf: 1.4832331430442107
    mean_drag_N: 0.010498691747717743
    lift_to_drag: 1.3854629368841591
    lift_coefficient: 1.44115281705204
    aero_power_W: 0.0348272687595963
    damping_power_W: 0.0009620188742573321
    input_power_W: 0.035792242456511886
    rotation_amplitude_deg: 66.66050459007656
    alpha_midstroke_deg: 24.81759397433928
    flip_phase_deg: -14.494853848642094
    flip_duration: 0.18200000000000002
    floquet_multipliers:
    - [-0.15675832935832335, 0.11400566719152556]
    - [-0.15675832935832335, -0.11400566719152556]
    - [-5.553189860214692e-05, 7.918301914263373e-05]
    - [-5.553189860214692e-05, -7.918301914263373e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.255483466415006e-05}
  stable: true
  collocation_multipliers:
  - [-0.15675832935832335, 0.11400566719152556]
  - [-0.15675832935832335, -0.11400566719152556]
  - [-5.553189860214692e-05, 7.918301914263373e-05]
  - [-5.553189860214692e-05, -7.918301914263373e-05]
  arclength: 4.998114932094722
  newton_iterations: 4
- parameter: 8.268376734093977
  frequency_hz: 8.26837673409
  initial_state: [0.8594419353509968, -0.9933797366781613, 20.9094227493375, 33.806320592725505]
  metrics:
    stroke_amplitude_deg: 53.71615838838375
    mean_lift_N: 0.014883524270783257
    mean_lift_gf: 1.5176971005168185
    mean_drag_N: 0.01066756549395559
    lift_to_drag: 1.3952128326951914
    lift_coefficient: 1.4314228550670995
    aero_power_W: 0.03594535109043903
    damping_power_W: 0.00099130368375214
    input_power_W: 0.03693986569072711
    rotation_amplitude_deg: 66.70629106953398
    alpha_midstroke_deg: 24.801451371774053
    flip_phase_deg: -14.723442334389942
    flip_duration: 0.17625000000000002
    floquet_multipliers:
    - [-0.13407509614784585, 0.15686998764609478]
    - [-0.13407509614784585, -0.15686998764609478]
    - [-8.008283506928993e-05, 3.7763334222574764e-05]
    - [-8.008283506928993e-05, -3.7763334222574764e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.692279941732753e-05}
  stable: true
  collocation_multipliers:
  - [-0.13407509614784585, 0.15686998764609478]
  - [-0.13407509614784585, -0.15686998764609478]
  - [-8.008283506928993e-05, 3.7763334222574764e-05]
  - [-8.008283506928993e-05, -3.7763334222574764e-05]
  arclength: 5.103873615983033
  newton_iterations: 6
- parameter: 8.289898860054738
  frequency_hz: 8.28989886005
  initial_state: [0.8618823833582452, -1.003253013521268, 21.25797023821356, 33.39078343720081]
  metrics:
    stroke_amplitude_deg: 53.977275269304045
    mean_lift_N: 0.01505521894358072
    mean_lift_gf: 1.5352050846701697
    mean_drag_N: 0.010753093814088097
    lift_to_drag: 1.4000825440447864
    lift_coefficient: 1.4265246053500469
    aero_power_W: 0.036517834399541135
    damping_power_W: 0.0010061808340050334
    input_power_W: 0.03752588551730498
    rotation_amplitude_deg: 66.73132147129446
    alpha_midstroke_deg: 24.841980721667756
    flip_phase_deg: -14.828542976073663
    flip_duration: 0.17400000000000002
    floquet_multipliers:
    - [-0.1557215999061165, 0.08748876001084833]
    - [-0.1557215999061165, -0.08748876001084833]
    - [-7.259017816153627e-05, 6.928222200488933e-05]
    - [-7.259017816153627e-05, -6.928222200488933e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.9839830107335594e-05}
  stable: true
  collocation_multipliers:
  - [-0.1557215999061165, 0.08748876001084833]
  - [-0.1557215999061165, -0.08748876001084833]
  - [-7.259017816153627e-05, 6.928222200488933e-05]
  - [-7.259017816153627e-05, -6.928222200488933e-05]
  arclength: 5.156752957927188
  newton_iterations: 4
- parameter: 8.319553999416083
  frequency_hz: 8.31955399942
  initial_state: [0.8653517005104265, -1.0168118240652564, 21.757381555687793, 32.86885630231101]
  metrics:
    stroke_amplitude_deg: 54.35094739472851
    mean_lift_N: 0.015300080169592887
    mean_lift_gf: 1.5601739808795958
    mean_drag_N: 0.010877839153084896
    lift_to_drag: 1.4065367169226684
    lift_coefficient: 1.4196848580772636
    aero_power_W: 0.037349264820129915
    damping_power_W: 0.0010276242225017134
    input_power_W: 0.038371367060756875
    rotation_amplitude_deg: 66.76433620397344
    alpha_midstroke_deg: 24.8533336888752
    flip_phase_deg: -14.96204379792935
    flip_duration: 0.17049999999999998
    floquet_multipliers:
    - [-0.1480974105674277, 0.08718288301129733]
    - [-0.1480974105674277, -0.08718288301129733]
    - [-9.302783238365408e-05, 3.867121082083072e-05]
    - [-9.302783238365408e-05, -3.867121082083072e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001439089169278286}
  stable: true
  collocation_multipliers:
  - [-0.1480974105674277, 0.08718288301129733]
  - [-0.1480974105674277, -0.08718288301129733]
  - [-9.302783238365408e-05, 3.867121082083072e-05]
  - [-9.302783238365408e-05, -3.867121082083072e-05]
  arclength: 5.22549610245459
  newton_iterations: 6
- parameter: 8.349125021614187
  frequency_hz: 8.34912502161
  initial_state: [0.8690030835128995, -1.0287738311074504, 22.221065566773884, 32.61202713846666]
  metrics:
    stroke_amplitude_deg: 54.718061453345456
    mean_lift_N: 0.015540554273357644
    mean_lift_gf: 1.5846955151206217
    mean_drag_N: 0.010987314126746799
    lift_to_drag: 1.4144088440619655
    lift_coefficient: 1.4126537973465312
    aero_power_W: 0.038117892475646814
    damping_power_W: 0.0010467429249001728
    input_power_W: 0.039168316648993916
    rotation_amplitude_deg: 66.79253906112096
    alpha_midstroke_deg: 24.777360865631024
    flip_phase_deg: -15.063408634617469
    flip_duration: 0.16775000000000004
    floquet_multipliers:
    - [-0.1343040584433598, 0.1066095370785463]
    - [-0.1343040584433598, -0.1066095370785463]
    - [0.00020709294607630652, 0.0]
    - [4.66154138423711e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.398536270829388e-05}
  stable: true
  collocation_multipliers:
  - [-0.1343040584433598, 0.1066095370785463]
  - [-0.1343040584433598, -0.1066095370785463]
  - [0.00020709294607630652, 0.0]
  - [4.66154138423711e-05, 0.0]
  arclength: 5.294239246981992
  newton_iterations: 7
- parameter: 8.358907558499142
  frequency_hz: 8.3589075585
  initial_state: [0.8701629179284457, -1.0320209704437788, 22.381696013118837, 32.578872023561864]
  metrics:
    stroke_amplitude_deg: 54.83909314354406
    mean_lift_N: 0.015624505230227438
    mean_lift_gf: 1.5932561303021355
    mean_drag_N: 0.011031321194626706
    lift_to_drag: 1.4163766020916921
    lift_coefficient: 1.410714958406954
    aero_power_W: 0.03840003605172525
    damping_power_W: 0.001053131520750216
    input_power_W: 0.03945339443318725
    rotation_amplitude_deg: 66.80401762940882
    alpha_midstroke_deg: 27.329697293938725
    flip_phase_deg: -15.079981445362288
    flip_duration: 0.167
    floquet_multipliers:
    - [0.20490948023872885, 0.23692030521418547]
    - [0.20490948023872885, -0.23692030521418547]
    - [0.013184742666851998, 0.0]
    - [2.1271781927710137e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.750093624345031e-06}
  stable: true
  collocation_multipliers:
  - [0.20490948023872885, 0.23692030521418547]
  - [0.20490948023872885, -0.23692030521418547]
  - [0.013184742666851998, 0.0]
  - [2.1271781927710137e-07, 0.0]
  arclength: 5.314862190340213
  newton_iterations: 6
- parameter: 8.364364673255928
  frequency_hz: 8.36436467326
  initial_state: [0.8706406651757922, -1.0335202063782851, 22.478395950916386, 32.522629152519976]
  metrics:
    stroke_amplitude_deg: 54.90124537970458
    mean_lift_N: 0.01567355725951995
    mean_lift_gf: 1.5982580452570396
    mean_drag_N: 0.011061736060581036
    lift_to_drag: 1.4169165828656256
    lift_coefficient: 1.4100997498578032
    aero_power_W: 0.03858144777121493
    damping_power_W: 0.0010567973489545458
    input_power_W: 0.03963091281443063
    rotation_amplitude_deg: 66.81222095174364
    alpha_midstroke_deg: 27.27221335227286
    flip_phase_deg: -15.085099697586708
    flip_duration: 0.167
    floquet_multipliers:
    - [-0.1308924663934657, 0.11235136380765975]
    - [-0.1308924663934657, -0.11235136380765975]
    - [0.004055955002684088, 0.0]
    - [2.2168453893284136e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018501480834361711}
  stable: true
  collocation_multipliers:
  - [-0.1308924663934657, 0.11235136380765975]
  - [-0.1308924663934657, -0.11235136380765975]
  - [0.004055955002684088, 0.0]
  - [2.2168453893284136e-06, 0.0]
  arclength: 5.325173662019323
  newton_iterations: 4
- parameter: 8.371121140434541
  frequency_hz: 8.37112114043
  initial_state: [0.8712672431227266, -1.034039297706032, 22.56605374038826, 32.60636589941587]
  metrics:
    stroke_amplitude_deg: 54.964789018852926
    mean_lift_N: 0.01572816004104985
    mean_lift_gf: 1.6038259794170129
    mean_drag_N: 0.011089206627344136
    lift_to_drag: 1.418330505472486
    lift_coefficient: 1.4094643861681113
    aero_power_W: 0.03874990778652647
    damping_power_W: 0.0010592324950881083
    input_power_W: 0.03980403701443972
    rotation_amplitude_deg: 66.81584425737225
    alpha_midstroke_deg: 27.130283543774834
    flip_phase_deg: -15.070677999844625
    flip_duration: 0.16675
    floquet_multipliers:
    - [0.14378872675398513, 0.0]
    - [-0.019900280153060737, 0.025685442005547524]
    - [-0.019900280153060737, -0.025685442005547524]
    - [1.7404333900455794e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012820978869568857}
  stable: true
  collocation_multipliers:
  - [0.14378872675398513, 0.0]
  - [-0.019900280153060737, 0.025685442005547524]
  - [-0.019900280153060737, -0.025685442005547524]
  - [1.7404333900455794e-06, 0.0]
  arclength: 5.338578575202167
  newton_iterations: 3
- parameter: 8.382592900449266
  frequency_hz: 8.38259290045
  initial_state: [0.871622297570997, -1.0285020177338255, 22.666514807467845, 32.99861644489408]
  metrics:
    stroke_amplitude_deg: 55.01045763931559
    mean_lift_N: 0.015819313342097775
    mean_lift_gf: 1.6131210293115157
    mean_drag_N: 0.011148333760317063
    lift_to_drag: 1.418984548023423
    lift_coefficient: 1.4114091654621537
    aero_power_W: 0.03903042997784764
    damping_power_W: 0.0010581925881469755
    input_power_W: 0.040081253192479425
    rotation_amplitude_deg: 66.81594548651938
    alpha_midstroke_deg: 26.914326754327178
    flip_phase_deg: -14.94869534561914
    flip_duration: 0.16824999999999998
    floquet_multipliers:
    - [0.32828829347059024, 0.0]
    - [0.08495752478314053, 0.0]
    - [0.007508611441822407, 0.0]
    - [1.2334657058227548e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018386085584205978}
  stable: true
  collocation_multipliers:
  - [0.32828829347059024, 0.0]
  - [0.08495752478314053, 0.0]
  - [0.007508611441822407, 0.0]
  - [1.2334657058227548e-06, 0.0]
  arclength: 5.356004962339863
  newton_iterations: 5
- parameter: 8.387793812732218
  frequency_hz: 8.38779381273
  initial_state: [0.8713656904124254, -1.0227435558753069, 22.680558970174136, 33.186328602055326]
  metrics:
    stroke_amplitude_deg: 54.99514199272365
    mean_lift_N: 0.015856398810676346
    mean_lift_gf: 1.616902694669061
    mean_drag_N: 0.01117749687678739
    lift_to_drag: 1.4186001557831573
    lift_coefficient: 1.4137511910437166
    aero_power_W: 0.03914081345128194
    damping_power_W: 0.00105479371586385
    input_power_W: 0.04018762097356528
    rotation_amplitude_deg: 66.81133476154031
    alpha_midstroke_deg: 26.793688810125524
    flip_phase_deg: -14.855998050150815
    flip_duration: 0.16975
    floquet_multipliers:
    - [-0.22556080537368717, 0.15013703696703048]
    - [-0.22556080537368717, -0.15013703696703048]
    - [0.09662638545055768, 0.0]
    - [3.5840389626595545e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00019872272573101058}
  stable: true
  collocation_multipliers:
  - [-0.22556080537368717, 0.15013703696703048]
  - [-0.22556080537368717, -0.15013703696703048]
  - [0.09662638545055768, 0.0]
  - [3.5840389626595545e-08, 0.0]
  arclength: 5.367332113979366
  newton_iterations: 5
- parameter: 8.391518598987812
  frequency_hz: 8.39151859899
  initial_state: [0.8711670138714551, -1.0188672294279064, 22.691124269436777, 33.24376323652031]
  metrics:
    stroke_amplitude_deg: 54.984602965923415
    mean_lift_N: 0.01588193085707277
    mean_lift_gf: 1.6195062388351547
    mean_drag_N: 0.011197125072173263
    lift_to_drag: 1.4183936282485614
    lift_coefficient: 1.4153132166854328
    aero_power_W: 0.039218580248125134
    damping_power_W: 0.001052504544147515
    input_power_W: 0.0402634198526718
    rotation_amplitude_deg: 66.80858930330574
    alpha_midstroke_deg: 26.72918881698058
    flip_phase_deg: -14.799478223406554
    flip_duration: 0.17075
    floquet_multipliers:
    - [-0.2103500655694016, 0.18373034058394214]
    - [-0.2103500655694016, -0.18373034058394214]
    - [0.07561201716276701, 0.0]
    - [4.2654949352952204e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001903698103363623}
  stable: true
  collocation_multipliers:
  - [-0.2103500655694016, 0.18373034058394214]
  - [-0.2103500655694016, -0.18373034058394214]
  - [0.07561201716276701, 0.0]
  - [4.2654949352952204e-08, 0.0]
  arclength: 5.374694762545042
  newton_iterations: 5
- parameter: 8.396591150741427
  frequency_hz: 8.39659115074
  initial_state: [0.8709584661675124, -1.0147135306095945, 22.716239348672712, 33.2261563269688]
  metrics:
    stroke_amplitude_deg: 54.979470947975656
    mean_lift_N: 0.015917158389990065
    mean_lift_gf: 1.6230984474810526
    mean_drag_N: 0.011223059114270791
    lift_to_drag: 1.418254882908925
    lift_coefficient: 1.4170036939340065
    aero_power_W: 0.03933263097967385
    damping_power_W: 0.0010503831993997257
    input_power_W: 0.04037532120169141
    rotation_amplitude_deg: 66.80754260454297
    alpha_midstroke_deg: 26.662726062781246
    flip_phase_deg: -14.743422601517207
    flip_duration: 0.17200000000000001
    floquet_multipliers:
    - [-0.04932186218503966, 0.09348510316910878]
    - [-0.04932186218503966, -0.09348510316910878]
    - [0.04757583300386111, 0.0]
    - [4.691709760571957e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.000190536623689831}
  stable: true
  collocation_multipliers:
  - [-0.04932186218503966, 0.09348510316910878]
  - [-0.04932186218503966, -0.09348510316910878]
  - [0.04757583300386111, 0.0]
  - [4.691709760571957e-07, 0.0]
  arclength: 5.384266205680422
  newton_iterations: 4
- parameter: 8.402668297787738
  frequency_hz: 8.40266829779
  initial_state: [0.8707930111037531, -1.0103812213779677, 22.744264082418802, 33.14415924411551]
  metrics:
    stroke_amplitude_deg: 54.977835852383144
    mean_lift_N: 0.015957186252979465
    mean_lift_gf: 1.6271801535671677
    mean_drag_N: 0.011249088979709235
    lift_to_drag: 1.418531427901633
    lift_coefficient: 1.4185974187484445
    aero_power_W: 0.03945469549786451
    damping_power_W: 0.0010480519918815963
    input_power_W: 0.040499367159901836
    rotation_amplitude_deg: 66.80493277752853
    alpha_midstroke_deg: 26.53063212099607
    flip_phase_deg: -14.691762833767344
    flip_duration: 0.17375000000000002
    floquet_multipliers:
    - [0.6815853441206859, 0.0]
    - [0.024268898136139267, 0.0]
    - [0.003399313435441662, 0.0]
    - [4.411998384214007e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.346623864331408e-05}
  stable: true
  collocation_multipliers:
  - [0.6815853441206859, 0.0]
  - [0.024268898136139267, 0.0]
  - [0.003399313435441662, 0.0]
  - [4.411998384214007e-06, 0.0]
  arclength: 5.396709081756416
  newton_iterations: 4
- parameter: 8.409984203805108
  frequency_hz: 8.40998420381
  initial_state: [0.8707050806498018, -1.0062931987936325, 22.782458676327085, 32.97609016175502]
  metrics:
    stroke_amplitude_deg: 54.984875220099944
    mean_lift_N: 0.016004215957314334
    mean_lift_gf: 1.6319758487673501
    mean_drag_N: 0.011276287379005353
    lift_to_drag: 1.4192806035709618
    lift_coefficient: 1.419940434347643
    aero_power_W: 0.03959483514570719
    damping_power_W: 0.0010459596540474785
    input_power_W: 0.04064557383726562
    rotation_amplitude_deg: 66.80028147123933
    alpha_midstroke_deg: 26.380857827062563
    flip_phase_deg: -14.650794486040981
    flip_duration: 0.175
    floquet_multipliers:
    - [-0.06010736705872058, 0.04788707345624064]
    - [-0.06010736705872058, -0.04788707345624064]
    - [0.013829094985948462, 0.0]
    - [3.0227518082282527e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001175783009015103}
  stable: true
  collocation_multipliers:
  - [-0.06010736705872058, 0.04788707345624064]
  - [-0.06010736705872058, -0.04788707345624064]
  - [0.013829094985948462, 0.0]
  - [3.0227518082282527e-06, 0.0]
  arclength: 5.412884820655208
  newton_iterations: 4
- parameter: 8.41849702477047
  frequency_hz: 8.41849702477
  initial_state: [0.8706437464978928, -1.0043606413805592, 22.885975894659925, 32.652067328816216]
  metrics:
    stroke_amplitude_deg: 55.02214892331915
    mean_lift_N: 0.016070732766435974
    mean_lift_gf: 1.6387586756370396
    mean_drag_N: 0.011323885687697901
    lift_to_drag: 1.4191888906027175
    lift_coefficient: 1.421032560281077
    aero_power_W: 0.039850175170270834
    damping_power_W: 0.001047324517448899
    input_power_W: 0.040894499862479096
    rotation_amplitude_deg: 66.80453463465643
    alpha_midstroke_deg: 26.285151682263525
    flip_phase_deg: -14.635442143529398
    flip_duration: 0.17625000000000002
    floquet_multipliers:
    - [-0.12822519761756657, 0.002084575720458951]
    - [-0.12822519761756657, -0.002084575720458951]
    - [0.008852574177112514, 0.0]
    - [1.6506381241775338e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.335522504797982e-05}
  stable: true
  collocation_multipliers:
  - [-0.12822519761756657, 0.002084575720458951]
  - [-0.12822519761756657, -0.002084575720458951]
  - [0.008852574177112514, 0.0]
  - [1.6506381241775338e-06, 0.0]
  arclength: 5.433913281223637
  newton_iterations: 4
- parameter: 8.429097793521738
  frequency_hz: 8.42909779352
  initial_state: [0.8706993715883999, -1.0017750063856747, 22.98800888391457, 32.24600642928669]
  metrics:
    stroke_amplitude_deg: 55.06444365408869
    mean_lift_N: 0.016145999549411556
    mean_lift_gf: 1.6464337515269287
    mean_drag_N: 0.01136906234851368
    lift_to_drag: 1.4201698481777068
    lift_coefficient: 1.421912299396967
    aero_power_W: 0.040108599028718994
    damping_power_W: 0.0010477741215882755
    input_power_W: 0.0411576222601954
    rotation_amplitude_deg: 66.8063030600664
    alpha_midstroke_deg: 26.139165142344183
    flip_phase_deg: -14.624167635245248
    flip_duration: 0.17750000000000002
    floquet_multipliers:
    - [-0.10448201794092217, 0.20471104764344017]
    - [-0.10448201794092217, -0.20471104764344017]
    - [0.0031847408183129757, 0.0]
    - [1.4106230699715915e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.034941815227745e-05}
  stable: true
  collocation_multipliers:
  - [-0.10448201794092217, 0.20471104764344017]
  - [-0.10448201794092217, -0.20471104764344017]
  - [0.0031847408183129757, 0.0]
  - [1.4106230699715915e-06, 0.0]
  arclength: 5.461250279962595
  newton_iterations: 4
- parameter: 8.443657975924618
  frequency_hz: 8.44365797592
  initial_state: [0.8708774471903977, -1.0001507394703755, 23.156344869736532, 31.61813264847227]
  metrics:
    stroke_amplitude_deg: 55.141368406077696
    mean_lift_N: 0.016254415521709444
    mean_lift_gf: 1.657489103996721
    mean_drag_N: 0.011435365822278205
    lift_to_drag: 1.421416312720214
    lift_coefficient: 1.4225501425014466
    aero_power_W: 0.04049961075894282
    damping_power_W: 0.0010505354772197108
    input_power_W: 0.041551429352851874
    rotation_amplitude_deg: 66.8152466311147
    alpha_midstroke_deg: 25.887928219062275
    flip_phase_deg: -14.634511846131378
    flip_duration: 0.179
    floquet_multipliers:
    - [-0.10963179101858081, 0.14111514965149466]
    - [-0.10963179101858081, -0.14111514965149466]
    - [2.4791540796104452e-05, 8.149103333728142e-05]
    - [2.4791540796104452e-05, -8.149103333728142e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.08802057914761e-05}
  stable: true
  collocation_multipliers:
  - [-0.10963179101858081, 0.14111514965149466]
  - [-0.10963179101858081, -0.14111514965149466]
  - [2.4791540796104452e-05, 8.149103333728142e-05]
  - [2.4791540796104452e-05, -8.149103333728142e-05]
  arclength: 5.496788378323241
  newton_iterations: 4
- parameter: 8.459357150208092
  frequency_hz: 8.45935715021
  initial_state: [0.871154994636807, -0.9999598198329334, 23.36409761356801, 30.882212799194452]
  metrics:
    stroke_amplitude_deg: 55.24134656663756
    mean_lift_N: 0.01637659509018643
    mean_lift_gf: 1.6699479526837837
    mean_drag_N: 0.011511534495434874
    lift_to_drag: 1.4226248548080962
    lift_coefficient: 1.4227642610666493
    aero_power_W: 0.04095793437811349
    damping_power_W: 0.0010553649074084082
    input_power_W: 0.04200947702900906
    rotation_amplitude_deg: 66.82583166275492
    alpha_midstroke_deg: 25.69246497862365
    flip_phase_deg: -14.666385617042184
    flip_duration: 0.18025000000000002
    floquet_multipliers:
    - [-0.1080476927489491, 0.12887428001830264]
    - [-0.1080476927489491, -0.12887428001830264]
    - [5.514958745265243e-06, 8.90931607345454e-05]
    - [5.514958745265243e-06, -8.90931607345454e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.098557714012178e-05}
  stable: true
  collocation_multipliers:
  - [-0.1080476927489491, 0.12887428001830264]
  - [-0.1080476927489491, -0.12887428001830264]
  - [5.514958745265243e-06, 8.90931607345454e-05]
  - [5.514958745265243e-06, -8.90931607345454e-05]
  arclength: 5.54298790619208
  newton_iterations: 4
- parameter: 8.480554280397557
  frequency_hz: 8.4805542804
  initial_state: [0.8717514439942804, -1.000851182819054, 23.632678594276726, 29.89325744031134]
  metrics:
    stroke_amplitude_deg: 55.38429965870071
    mean_lift_N: 0.016536655377699466
    mean_lift_gf: 1.686269559706879
    mean_drag_N: 0.011600422888183018
    lift_to_drag: 1.4255217708093066
    lift_coefficient: 1.4221271700348521
    aero_power_W: 0.04153029949521065
    damping_power_W: 0.001061797113429682
    input_power_W: 0.042595345305972365
    rotation_amplitude_deg: 66.83836553646391
    alpha_midstroke_deg: 25.438387586731125
    flip_phase_deg: -14.731807568660068
    flip_duration: 0.18150000000000002
    floquet_multipliers:
    - [-0.10332133390980819, 0.13894087893908494]
    - [-0.10332133390980819, -0.13894087893908494]
    - [0.002332514681730136, 0.0]
    - [3.182073754692705e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.626883427513202e-05}
  stable: true
  collocation_multipliers:
  - [-0.10332133390980819, 0.13894087893908494]
  - [-0.10332133390980819, -0.13894087893908494]
  - [0.002332514681730136, 0.0]
  - [3.182073754692705e-06, 0.0]
  arclength: 5.603047292421571
  newton_iterations: 4
- parameter: 8.505758899557998
  frequency_hz: 8.50575889956
  initial_state: [0.8725040734299003, -1.0040189172381728, 23.996122038259248, 28.690186261852027]
  metrics:
    stroke_amplitude_deg: 55.57778689468751
    mean_lift_N: 0.016737436051072273
    mean_lift_gf: 1.7067434904959669
    mean_drag_N: 0.011716730583909624
    lift_to_drag: 1.4285073750912642
    lift_coefficient: 1.420930600119752
    aero_power_W: 0.042281515702922566
    damping_power_W: 0.0010723415530528354
    input_power_W: 0.043354243201835146
    rotation_amplitude_deg: 66.85724587294831
    alpha_midstroke_deg: 25.20368582700821
    flip_phase_deg: -14.830288747258066
    flip_duration: 0.18225
    floquet_multipliers:
    - [-0.09961483924447, 0.14018786794217306]
    - [-0.09961483924447, -0.14018786794217306]
    - [0.004868562688190987, 0.0]
    - [1.4712175896046407e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.902147315736633e-06}
  stable: true
  collocation_multipliers:
  - [-0.09961483924447, 0.14018786794217306]
  - [-0.09961483924447, -0.14018786794217306]
  - [0.004868562688190987, 0.0]
  - [1.4712175896046407e-06, 0.0]
  arclength: 5.681124494519909
  newton_iterations: 4
- parameter: 8.537854628881181
  frequency_hz: 8.53785462888
  initial_state: [0.8736875781352971, -1.009837950789354, 24.47698635401679, 27.142999082739873]
  metrics:
    stroke_amplitude_deg: 55.846760512787675
    mean_lift_N: 0.01699790177332083
    mean_lift_gf: 1.7333036024861528
    mean_drag_N: 0.01186199390904408
    lift_to_drag: 1.4329717165308034
    lift_coefficient: 1.4184512100622657
    aero_power_W: 0.04325525844235077
    damping_power_W: 0.001087555595377644
    input_power_W: 0.04434217093838575
    rotation_amplitude_deg: 66.88674576077429
    alpha_midstroke_deg: 25.093465058833623
    flip_phase_deg: -14.980742604482984
    flip_duration: 0.18250000000000002
    floquet_multipliers:
    - [-0.11433684297142621, 0.09749282983683041]
    - [-0.11433684297142621, -0.09749282983683041]
    - [0.0021969062072513265, 0.0]
    - [4.089570986527178e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.4503109095812184e-05}
  stable: true
  collocation_multipliers:
  - [-0.11433684297142621, 0.09749282983683041]
  - [-0.11433684297142621, -0.09749282983683041]
  - [0.0021969062072513265, 0.0]
  - [4.089570986527178e-06, 0.0]
  arclength: 5.782624857247749
  newton_iterations: 4
- parameter: 8.578491310745385
  frequency_hz: 8.57849131075
  initial_state: [0.87549311310418, -1.0194655100770287, 25.110955167161464, 25.20015009457016]
  metrics:
    stroke_amplitude_deg: 56.21883471383947
    mean_lift_N: 0.017335700319979528
    mean_lift_gf: 1.7677494679609782
    mean_drag_N: 0.012042379829355594
    lift_to_drag: 1.4395576759437914
    lift_coefficient: 1.4140619999652029
    aero_power_W: 0.044515426949179177
    damping_power_W: 0.001109134469566423
    input_power_W: 0.045627910833970955
    rotation_amplitude_deg: 66.92423070741339
    alpha_midstroke_deg: 25.044418021094174
    flip_phase_deg: -15.198500979006173
    flip_duration: 0.18150000000000002
    floquet_multipliers:
    - [-0.08149213044076195, 0.15647111287894144]
    - [-0.08149213044076195, -0.15647111287894144]
    - [0.0069995967932278275, 0.0]
    - [9.026786611171503e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.340715724512793e-05}
  stable: true
  collocation_multipliers:
  - [-0.08149213044076195, 0.15647111287894144]
  - [-0.08149213044076195, -0.15647111287894144]
  - [0.0069995967932278275, 0.0]
  - [9.026786611171503e-07, 0.0]
  arclength: 5.9145753287939415
  newton_iterations: 5
- parameter: 8.633217610973537
  frequency_hz: 8.63321761097
  initial_state: [0.878085051114005, -1.035046774565496, 26.02647330522808, 22.64355577902732]
  metrics:
    stroke_amplitude_deg: 56.76388628845354
    mean_lift_N: 0.017811526891322572
    mean_lift_gf: 1.8162702748973985
    mean_drag_N: 0.01229497056122215
    lift_to_drag: 1.4486839803829563
    lift_coefficient: 1.4070972145969483
    aero_power_W: 0.046325799610409814
    damping_power_W: 0.001142399269098643
    input_power_W: 0.04746974819449315
    rotation_amplitude_deg: 66.97702757648705
    alpha_midstroke_deg: 25.04429634507775
    flip_phase_deg: -15.508658274982642
    flip_duration: 0.17800000000000002
    floquet_multipliers:
    - [-0.01524805277687855, 0.1993340678471264]
    - [-0.01524805277687855, -0.1993340678471264]
    - [0.014550102516565725, 0.0]
    - [3.035892905599103e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.263794403006305e-05}
  stable: true
  collocation_multipliers:
  - [-0.01524805277687855, 0.1993340678471264]
  - [-0.01524805277687855, -0.1993340678471264]
  - [0.014550102516565725, 0.0]
  - [3.035892905599103e-07, 0.0]
  arclength: 6.086110941803991
  newton_iterations: 6
- parameter: 8.658885828598752
  frequency_hz: 8.6588858286
  initial_state: [0.8793435912497471, -1.0431687130409286, 26.48274027129995, 21.4543238198482]
  metrics:
    stroke_amplitude_deg: 57.03740690138709
    mean_lift_N: 0.018044207693355276
    mean_lift_gf: 1.839997113525544
    mean_drag_N: 0.012419486562529454
    lift_to_drag: 1.452894819967521
    lift_coefficient: 1.403481899635534
    aero_power_W: 0.04723108875943503
    damping_power_W: 0.001159782418713885
    input_power_W: 0.048385850008515106
    rotation_amplitude_deg: 67.00459540650412
    alpha_midstroke_deg: 25.038495018591128
    flip_phase_deg: -15.6578872998545
    flip_duration: 0.17600000000000002
    floquet_multipliers:
    - [-0.1326050975012187, 0.0911165370039228]
    - [-0.1326050975012187, -0.0911165370039228]
    - [5.766876830738553e-05, 5.373572657086391e-05]
    - [5.766876830738553e-05, -5.373572657086391e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010377351297803278}
  stable: true
  collocation_multipliers:
  - [-0.1326050975012187, 0.0911165370039228]
  - [-0.1326050975012187, -0.0911165370039228]
  - [5.766876830738553e-05, 5.373572657086391e-05]
  - [5.766876830738553e-05, -5.373572657086391e-05]
  arclength: 6.171878748309016
  newton_iterations: 5
- parameter: 8.674963995821257
  frequency_hz: 8.67496399582
  initial_state: [0.8803538376556435, -1.0486348970974673, 26.75424322816004, 20.754812930802476]
  metrics:
    stroke_amplitude_deg: 57.2142129037652
    mean_lift_N: 0.018187225427999297
    mean_lift_gf: 1.8545808638015324
    mean_drag_N: 0.012486746570011663
    lift_to_drag: 1.4565223475967695
    lift_coefficient: 1.400669924803982
    aero_power_W: 0.047757825215324616
    damping_power_W: 0.001170219182705894
    input_power_W: 0.0489315893387338
    rotation_amplitude_deg: 67.02217940635605
    alpha_midstroke_deg: 25.010061544137866
    flip_phase_deg: -15.756593061341935
    flip_duration: 0.17425000000000002
    floquet_multipliers:
    - [-0.12079938491213846, 0.11380637591738316]
    - [-0.12079938491213846, -0.11380637591738316]
    - [0.0006464860801167792, 0.0]
    - [9.36655157878227e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.244687432391081e-05}
  stable: true
  collocation_multipliers:
  - [-0.12079938491213846, 0.11380637591738316]
  - [-0.12079938491213846, -0.11380637591738316]
  - [0.0006464860801167792, 0.0]
  - [9.36655157878227e-06, 0.0]
  arclength: 6.227627822537282
  newton_iterations: 3
- parameter: 8.695430449269471
  frequency_hz: 8.69543044927
  initial_state: [0.8814442953988344, -1.055518919769403, 27.124162758905417, 19.85004793315017]
  metrics:
    stroke_amplitude_deg: 57.441978345570824
    mean_lift_N: 0.018376564366205286
    mean_lift_gf: 1.8738880623051997
    mean_drag_N: 0.012584180443459565
    lift_to_drag: 1.4602909143563834
    lift_coefficient: 1.397448918664462
    aero_power_W: 0.04849103828683857
    damping_power_W: 0.0011846175737996929
    input_power_W: 0.049677037581343425
    rotation_amplitude_deg: 67.04476853138374
    alpha_midstroke_deg: 25.012088039170013
    flip_phase_deg: -15.875604611649916
    flip_duration: 0.17225
    floquet_multipliers:
    - [-0.12464328421598844, 0.1200753538188968]
    - [-0.12464328421598844, -0.1200753538188968]
    - [0.00048251458164026814, 0.0]
    - [1.1133514007022644e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.781407210328739e-05}
  stable: true
  collocation_multipliers:
  - [-0.12464328421598844, 0.1200753538188968]
  - [-0.12464328421598844, -0.1200753538188968]
  - [0.00048251458164026814, 0.0]
  - [1.1133514007022644e-05, 0.0]
  arclength: 6.300101619034028
  newton_iterations: 4
- parameter: 8.724434844270007
  frequency_hz: 8.72443484427
  initial_state: [0.8830538822590687, -1.0657599844421306, 27.66545796713526, 18.584386171943272]
  metrics:
    stroke_amplitude_deg: 57.778366733349586
    mean_lift_N: 0.018651642428607725
    mean_lift_gf: 1.9019382183118319
    mean_drag_N: 0.01272539606728354
    lift_to_drag: 1.4657023113457597
    lift_coefficient: 1.3925940095711231
    aero_power_W: 0.049567005490828084
    damping_power_W: 0.0012061468567174135
    input_power_W: 0.05076884577647911
    rotation_amplitude_deg: 67.07550912621407
    alpha_midstroke_deg: 24.992126247856955
    flip_phase_deg: -16.044601047488168
    flip_duration: 0.1695
    floquet_multipliers:
    - [-0.1116236138920724, 0.13780721929037942]
    - [-0.1116236138920724, -0.13780721929037942]
    - [0.0006881613452617506, 0.0]
    - [7.1638989763028785e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.482704305210846e-05}
  stable: true
  collocation_multipliers:
  - [-0.1116236138920724, 0.13780721929037942]
  - [-0.1116236138920724, -0.13780721929037942]
  - [0.0006881613452617506, 0.0]
  - [7.1638989763028785e-06, 0.0]
  arclength: 6.394317554479798
  newton_iterations: 5
- parameter: 8.74269448669442
  frequency_hz: 8.74269448669
  initial_state: [0.8841094066737071, -1.0722234850287615, 28.002716454910168, 17.82996508354165]
  metrics:
    stroke_amplitude_deg: 57.99174324415159
    mean_lift_N: 0.018825434682019408
    mean_lift_gf: 1.919660096161218
    mean_drag_N: 0.012810597231691041
    lift_to_drag: 1.4695204557246382
    lift_coefficient: 1.3894235374174508
    aero_power_W: 0.05023640385447724
    damping_power_W: 0.0012194738931994697
    input_power_W: 0.0514535257763724
    rotation_amplitude_deg: 67.09584806852727
    alpha_midstroke_deg: 24.993084475843272
    flip_phase_deg: -16.148059191821872
    flip_duration: 0.1675
    floquet_multipliers:
    - [0.06456612361328565, 0.21098753620671995]
    - [0.06456612361328565, -0.21098753620671995]
    - [0.006730771914018276, 0.0]
    - [4.3523269336789477e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.5710595509680584e-05}
  stable: true
  collocation_multipliers:
  - [0.06456612361328565, 0.21098753620671995]
  - [0.06456612361328565, -0.21098753620671995]
  - [0.006730771914018276, 0.0]
  - [4.3523269336789477e-07, 0.0]
  arclength: 6.455557912519549
  newton_iterations: 4
- parameter: 8.77008524042236
  frequency_hz: 8.77008524042
  initial_state: [0.8858157368888284, -1.0823632011241804, 28.518716151541238, 16.74532090200221]
  metrics:
    stroke_amplitude_deg: 58.32439530090019
    mean_lift_N: 0.019090795662286098
    mean_lift_gf: 1.946719385548184
    mean_drag_N: 0.012939251320850685
    lift_to_drag: 1.4754173320308446
    lift_coefficient: 1.384294463116409
    aero_power_W: 0.051261792449522746
    damping_power_W: 0.0012402796076118508
    input_power_W: 0.05250157812690662
    rotation_amplitude_deg: 67.1268269886773
    alpha_midstroke_deg: 24.950606095252272
    flip_phase_deg: -16.301487796381025
    flip_duration: 0.16475
    floquet_multipliers:
    - [-0.1493609501375578, 0.048530423520527]
    - [-0.1493609501375578, -0.048530423520527]
    - [-4.586057637140206e-05, 5.745218350303329e-05]
    - [-4.586057637140206e-05, -5.745218350303329e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.407912020957147e-06}
  stable: true
  collocation_multipliers:
  - [-0.1493609501375578, 0.048530423520527]
  - [-0.1493609501375578, -0.048530423520527]
  - [-4.586057637140206e-05, 5.745218350303329e-05]
  - [-4.586057637140206e-05, -5.745218350303329e-05]
  arclength: 6.535170377971224
  newton_iterations: 6
- parameter: 8.78341093225476
  frequency_hz: 8.78341093225
  initial_state: [0.8867297630480805, -1.0876068386564597, 28.777385663761176, 16.245602693497226]
  metrics:
    stroke_amplitude_deg: 58.494618942877636
    mean_lift_N: 0.019223296092996035
    mean_lift_gf: 1.9602306692903322
    mean_drag_N: 0.013002562870568094
    lift_to_drag: 1.478423621892947
    lift_coefficient: 1.3815995744243637
    aero_power_W: 0.051773883822165856
    damping_power_W: 0.0012508844164832058
    input_power_W: 0.05302554192880665
    rotation_amplitude_deg: 67.14270804182999
    alpha_midstroke_deg: 24.95637327845177
    flip_phase_deg: -16.375182338084546
    flip_duration: 0.16325000000000003
    floquet_multipliers:
    - [-0.11559387829580259, 0.1305915530140678]
    - [-0.11559387829580259, -0.1305915530140678]
    - [0.00017114836566091353, 0.0]
    - [2.6115672342556402e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4590895810721931e-05}
  stable: true
  collocation_multipliers:
  - [-0.11559387829580259, 0.1305915530140678]
  - [-0.11559387829580259, -0.1305915530140678]
  - [0.00017114836566091353, 0.0]
  - [2.6115672342556402e-05, 0.0]
  arclength: 6.574976610697062
  newton_iterations: 5
- parameter: 8.798297979002403
  frequency_hz: 8.798297979
  initial_state: [0.887745475166226, -1.0932900159256085, 29.06209284449666, 15.729055835465061]
  metrics:
    stroke_amplitude_deg: 58.6826093174876
    mean_lift_N: 0.019370990594637684
    mean_lift_gf: 1.9752913170795006
    mean_drag_N: 0.013071320097357808
    lift_to_drag: 1.4819460047155657
    lift_coefficient: 1.3786316210889937
    aero_power_W: 0.052338585444757814
    damping_power_W: 0.0012623127752930396
    input_power_W: 0.05360639980508698
    rotation_amplitude_deg: 67.15599497373672
    alpha_midstroke_deg: 24.948787409284552
    flip_phase_deg: -16.452356982333484
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [0.023050583792115626, 0.22060728772917626]
    - [0.023050583792115626, -0.22060728772917626]
    - [0.0007465398540774476, 0.0]
    - [3.5984647780128684e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010262925800151595}
  stable: true
  collocation_multipliers:
  - [0.023050583792115626, 0.22060728772917626]
  - [0.023050583792115626, -0.22060728772917626]
  - [0.0007465398540774476, 0.0]
  - [3.5984647780128684e-06, 0.0]
  arclength: 6.626724713240652
  newton_iterations: 4
- parameter: 8.820341522864021
  frequency_hz: 8.82034152286
  initial_state: [0.8892075054675646, -1.101562540999409, 29.49240261464048, 15.056647739293414]
  metrics:
    stroke_amplitude_deg: 58.96318842006039
    mean_lift_N: 0.019594141049557916
    mean_lift_gf: 1.9980463307610565
    mean_drag_N: 0.013177958502541089
    lift_to_drag: 1.4868874451061296
    lift_coefficient: 1.374377633465985
    aero_power_W: 0.05320077404816923
    damping_power_W: 0.0012794836681799867
    input_power_W: 0.054487814110502714
    rotation_amplitude_deg: 67.18009952866012
    alpha_midstroke_deg: 24.985656172973393
    flip_phase_deg: -16.553956032473064
    flip_duration: 0.1595
    floquet_multipliers:
    - [0.04211239548193015, 0.21001081363903196]
    - [0.04211239548193015, -0.21001081363903196]
    - [-5.146847884212806e-05, 1.5770726359233282e-05]
    - [-5.146847884212806e-05, -1.5770726359233282e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013868044216584972}
  stable: true
  collocation_multipliers:
  - [0.04211239548193015, 0.21001081363903196]
  - [0.04211239548193015, -0.21001081363903196]
  - [-5.146847884212806e-05, 1.5770726359233282e-05]
  - [-5.146847884212806e-05, -1.5770726359233282e-05]
  arclength: 6.693997246547317
  newton_iterations: 5
- parameter: 8.85399622230312
  frequency_hz: 8.8539962223
  initial_state: [0.8910781205563041, -1.1111482323027646, 30.135205756107663, 14.98204490879421]
  metrics:
    stroke_amplitude_deg: 59.35539186872448
    mean_lift_N: 0.019943296352586966
    mean_lift_gf: 2.033650263095651
    mean_drag_N: 0.01335644160040829
    lift_to_drag: 1.4931594019755474
    lift_coefficient: 1.3699682309041206
    aero_power_W: 0.0545277241524338
    damping_power_W: 0.0013015521658088975
    input_power_W: 0.05583295441882967
    rotation_amplitude_deg: 67.21319110148474
    alpha_midstroke_deg: 24.968916140265936
    flip_phase_deg: -16.595658397468632
    flip_duration: 0.1575
    floquet_multipliers:
    - [0.039731625506616644, 0.22208903775545405]
    - [0.039731625506616644, -0.22208903775545405]
    - [0.058887104783732484, 0.0]
    - [4.061657780158266e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.587687549864253e-05}
  stable: true
  collocation_multipliers:
  - [0.039731625506616644, 0.22208903775545405]
  - [0.039731625506616644, -0.22208903775545405]
  - [0.058887104783732484, 0.0]
  - [4.061657780158266e-08, 0.0]
  arclength: 6.781451539845983
  newton_iterations: 5
- parameter: 8.866788693169283
  frequency_hz: 8.86678869317
  initial_state: [0.8907801853939084, -1.1042866562638047, 30.26932108503683, 17.02540668997689]
  metrics:
    stroke_amplitude_deg: 59.365711440330706
    mean_lift_N: 0.02006881686733622
    mean_lift_gf: 2.046449793490766
    mean_drag_N: 0.01344547921551781
    lift_to_drag: 1.492607035097286
    lift_coefficient: 1.3741377479376182
    aero_power_W: 0.05489943317954288
    damping_power_W: 0.0012954460702951096
    input_power_W: 0.05619443886350566
    rotation_amplitude_deg: 67.20814773724186
    alpha_midstroke_deg: 24.931180806566225
    flip_phase_deg: -16.348451113514756
    flip_duration: 0.16025
    floquet_multipliers:
    - [0.11868199119071224, 0.0]
    - [-0.02944792662172195, 0.07154374877607246]
    - [-0.02944792662172195, -0.07154374877607246]
    - [1.5838720992994164e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.836831210205294e-06}
  stable: true
  collocation_multipliers:
  - [0.11868199119071224, 0.0]
  - [-0.02944792662172195, 0.07154374877607246]
  - [-0.02944792662172195, -0.07154374877607246]
  - [1.5838720992994164e-07, 0.0]
  arclength: 6.795662862507016
  newton_iterations: 5
- parameter: 8.87820794213045
  frequency_hz: 8.87820794213
  initial_state: [0.8901561491395599, -1.09645478462087, 30.375135047165134, 18.0446734114908]
  metrics:
    stroke_amplitude_deg: 59.35822542631664
    mean_lift_N: 0.02016988064844328
    mean_lift_gf: 2.056755431104738
    mean_drag_N: 0.013518770628026115
    lift_to_drag: 1.4919907440864908
    lift_coefficient: 1.3778548096251637
    aero_power_W: 0.055224018592120894
    damping_power_W: 0.0012898682467519984
    input_power_W: 0.056512029414998534
    rotation_amplitude_deg: 67.20122859743564
    alpha_midstroke_deg: 24.957728614322683
    flip_phase_deg: -16.182047234548556
    flip_duration: 0.163
    floquet_multipliers:
    - [-0.11247536910882841, 0.00336882985173661]
    - [-0.11247536910882841, -0.00336882985173661]
    - [0.060526747105473074, 0.0]
    - [1.3936646114522402e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.286776096321264e-05}
  stable: true
  collocation_multipliers:
  - [-0.11247536910882841, 0.00336882985173661]
  - [-0.11247536910882841, -0.00336882985173661]
  - [0.060526747105473074, 0.0]
  - [1.3936646114522402e-07, 0.0]
  arclength: 6.814137581966359
  newton_iterations: 10
- parameter: 8.884260211181545
  frequency_hz: 8.88426021118
  initial_state: [0.8899404425192458, -1.0933481054122143, 30.437725365562542, 18.26555378765879]
  metrics:
    stroke_amplitude_deg: 59.36804532618906
    mean_lift_N: 0.0202220450686623
    mean_lift_gf: 2.0620747216085307
    mean_drag_N: 0.013552389421597803
    lift_to_drag: 1.4921387247355349
    lift_coefficient: 1.3790804584722598
    aero_power_W: 0.05539973668582507
    damping_power_W: 0.0012883760685035656
    input_power_W: 0.05668841220008839
    rotation_amplitude_deg: 67.20155359949008
    alpha_midstroke_deg: 24.936301821844214
    flip_phase_deg: -16.131212755385985
    flip_duration: 0.164
    floquet_multipliers:
    - [-0.06330816629758385, 0.019708534206762267]
    - [-0.06330816629758385, -0.019708534206762267]
    - [0.03717463549135388, 0.0]
    - [6.509422335113977e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.282309878426551e-06}
  stable: true
  collocation_multipliers:
  - [-0.06330816629758385, 0.019708534206762267]
  - [-0.06330816629758385, -0.019708534206762267]
  - [0.03717463549135388, 0.0]
  - [6.509422335113977e-07, 0.0]
  arclength: 6.825222413641965
  newton_iterations: 4
- parameter: 8.89104904310087
  frequency_hz: 8.8910490431
  initial_state: [0.8897497177024751, -1.0905777154382426, 30.515292284509457, 18.36010476732105]
  metrics:
    stroke_amplitude_deg: 59.38788405356717
    mean_lift_N: 0.020280960973987343
    mean_lift_gf: 2.0680824719947526
    mean_drag_N: 0.013588514610565683
    lift_to_drag: 1.4925075738755127
    lift_coefficient: 1.3800645014785582
    aero_power_W: 0.055606227332593815
    damping_power_W: 0.0012876631218311603
    input_power_W: 0.05689721379108699
    rotation_amplitude_deg: 67.19941624532811
    alpha_midstroke_deg: 24.917715112432493
    flip_phase_deg: -16.093735739913125
    flip_duration: 0.165
    floquet_multipliers:
    - [-0.11340586742669248, 0.09226564134240423]
    - [-0.11340586742669248, -0.09226564134240423]
    - [0.026602709032172704, 0.0]
    - [1.8856383981624387e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.840947984231929e-05}
  stable: true
  collocation_multipliers:
  - [-0.11340586742669248, 0.09226564134240423]
  - [-0.11340586742669248, -0.09226564134240423]
  - [0.026602709032172704, 0.0]
  - [1.8856383981624387e-07, 0.0]
  arclength: 6.839632694820253
  newton_iterations: 4
- parameter: 8.898008392657141
  frequency_hz: 8.89800839266
  initial_state: [0.8895549296693558, -1.0885245617698145, 30.609187638463343, 18.330282837803423]
  metrics:
    stroke_amplitude_deg: 59.417926530004614
    mean_lift_N: 0.020343722186064134
    mean_lift_gf: 2.0744823345448378
    mean_drag_N: 0.013627367120581744
    lift_to_drag: 1.4928578650632018
    lift_coefficient: 1.3807733006077632
    aero_power_W: 0.055843719149355917
    damping_power_W: 0.0012881493089296084
    input_power_W: 0.05713553519679596
    rotation_amplitude_deg: 67.2011539262623
    alpha_midstroke_deg: 24.917182006214453
    flip_phase_deg: -16.07202195602234
    flip_duration: 0.16575
    floquet_multipliers:
    - [-0.09908223439931435, 0.11955863099959936]
    - [-0.09908223439931435, -0.11955863099959936]
    - [0.015767688421058787, 0.0]
    - [2.657539960795686e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.417614708268917e-05}
  stable: true
  collocation_multipliers:
  - [-0.09908223439931435, 0.11955863099959936]
  - [-0.09908223439931435, -0.11955863099959936]
  - [0.015767688421058787, 0.0]
  - [2.657539960795686e-07, 0.0]
  arclength: 6.858366060352027
  newton_iterations: 3
- parameter: 8.905275703804875
  frequency_hz: 8.9052757038
  initial_state: [0.8893118635010473, -1.0871422764740477, 30.725331706004546, 18.204190681190138]
  metrics:
    stroke_amplitude_deg: 59.45860422583121
    mean_lift_N: 0.020413082060998844
    mean_lift_gf: 2.0815550734449424
    mean_drag_N: 0.013673222896718962
    lift_to_drag: 1.4929239591272359
    lift_coefficient: 1.3813285665472748
    aero_power_W: 0.056131319483152704
    damping_power_W: 0.0012902448026069807
    input_power_W: 0.05741609063714671
    rotation_amplitude_deg: 67.20941735926259
    alpha_midstroke_deg: 24.943458798581833
    flip_phase_deg: -16.062375941721996
    flip_duration: 0.1665
    floquet_multipliers:
    - [-0.09462819364955503, 0.132877186174035]
    - [-0.09462819364955503, -0.132877186174035]
    - [0.011394730590775507, 0.0]
    - [3.5118342847002e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.533300773756234e-05}
  stable: true
  collocation_multipliers:
  - [-0.09462819364955503, 0.132877186174035]
  - [-0.09462819364955503, -0.132877186174035]
  - [0.011394730590775507, 0.0]
  - [3.5118342847002e-07, 0.0]
  arclength: 6.882719435543333
  newton_iterations: 4
- parameter: 8.916307322138938
  frequency_hz: 8.91630732214
  initial_state: [0.8891628057122914, -1.0847665874754098, 30.871372952271308, 17.98375747910171]
  metrics:
    stroke_amplitude_deg: 59.51606220337861
    mean_lift_N: 0.020510182519814228
    mean_lift_gf: 2.0914565646591066
    mean_drag_N: 0.013726843081171851
    lift_to_drag: 1.4941660218981163
    lift_coefficient: 1.3817951377552147
    aero_power_W: 0.05649109130594206
    damping_power_W: 0.0012917234008067036
    input_power_W: 0.05778467138264099
    rotation_amplitude_deg: 67.21053535898197
    alpha_midstroke_deg: 24.923093405118895
    flip_phase_deg: -16.054172474556317
    flip_duration: 0.1675
    floquet_multipliers:
    - [-0.08279518720960682, 0.043510699666743466]
    - [-0.08279518720960682, -0.043510699666743466]
    - [0.00243188590962616, 0.0]
    - [4.85845538368059e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.213094143836503e-05}
  stable: true
  collocation_multipliers:
  - [-0.08279518720960682, 0.043510699666743466]
  - [-0.08279518720960682, -0.043510699666743466]
  - [0.00243188590962616, 0.0]
  - [4.85845538368059e-06, 0.0]
  arclength: 6.91437882329203
  newton_iterations: 4
- parameter: 8.928807389481515
  frequency_hz: 8.92880738948
  initial_state: [0.8889466884651667, -1.0831429327452216, 31.063302725012488, 17.602702077222055]
  metrics:
    stroke_amplitude_deg: 59.595229154189624
    mean_lift_N: 0.02062610718987465
    mean_lift_gf: 2.1032775912135793
    mean_drag_N: 0.013794775311260403
    lift_to_drag: 1.4952115365763126
    lift_coefficient: 1.3820378724484847
    aero_power_W: 0.05695402641609792
    damping_power_W: 0.0012954729744935382
    input_power_W: 0.05824974414603656
    rotation_amplitude_deg: 67.2194565042501
    alpha_midstroke_deg: 24.934182244320628
    flip_phase_deg: -16.063484772841257
    flip_duration: 0.16824999999999998
    floquet_multipliers:
    - [-0.035237955880897565, 0.18136167769075098]
    - [-0.035237955880897565, -0.18136167769075098]
    - [0.0005305412736717536, 0.0]
    - [5.3784158756724e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.201828672196815e-06}
  stable: true
  collocation_multipliers:
  - [-0.035237955880897565, 0.18136167769075098]
  - [-0.035237955880897565, -0.18136167769075098]
  - [0.0005305412736717536, 0.0]
  - [5.3784158756724e-06, 0.0]
  arclength: 6.955536027365338
  newton_iterations: 4
- parameter: 8.944303925381368
  frequency_hz: 8.94430392538
  initial_state: [0.8887309820251396, -1.0820447947195395, 31.306911609638597, 17.05508262374093]
  metrics:
    stroke_amplitude_deg: 59.70159248562265
    mean_lift_N: 0.020770269818532035
    mean_lift_gf: 2.1179780881883246
    mean_drag_N: 0.013875867347581304
    lift_to_drag: 1.4968628121219745
    lift_coefficient: 1.3819418916249036
    aero_power_W: 0.05753177207957621
    damping_power_W: 0.0013009518407666645
    input_power_W: 0.05883359287965445
    rotation_amplitude_deg: 67.22740074658807
    alpha_midstroke_deg: 24.952940317305416
    flip_phase_deg: -16.09129764629017
    flip_duration: 0.169
    floquet_multipliers:
    - [-0.0753743113895679, 0.11195119129974812]
    - [-0.0753743113895679, -0.11195119129974812]
    - [-7.383464878191952e-05, 1.001927580624639e-05]
    - [-7.383464878191952e-05, -1.001927580624639e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4769781498045248e-05}
  stable: true
  collocation_multipliers:
  - [-0.0753743113895679, 0.11195119129974812]
  - [-0.0753743113895679, -0.11195119129974812]
  - [-7.383464878191952e-05, 1.001927580624639e-05]
  - [-7.383464878191952e-05, -1.001927580624639e-05]
  arclength: 7.009040392660637
  newton_iterations: 4
- parameter: 8.962821769686665
  frequency_hz: 8.96282176969
  initial_state: [0.8885733274482158, -1.0813850221149834, 31.602642635733943, 16.29626276948202]
  metrics:
    stroke_amplitude_deg: 59.838565848105205
    mean_lift_N: 0.02094348947171658
    mean_lift_gf: 2.1356415770641943
    mean_drag_N: 0.013969988364507736
    lift_to_drag: 1.4991773024611659
    lift_coefficient: 1.3813691120093088
    aero_power_W: 0.058227383609763685
    damping_power_W: 0.0013083311982124263
    input_power_W: 0.059539772162769955
    rotation_amplitude_deg: 67.24223285136564
    alpha_midstroke_deg: 24.963353267129037
    flip_phase_deg: -16.141752723086327
    flip_duration: 0.16975
    floquet_multipliers:
    - [-0.041956793604798516, 0.16546912112388396]
    - [-0.041956793604798516, -0.16546912112388396]
    - [0.0028032742669352197, 0.0]
    - [1.1720050220840593e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.814528585618462e-05}
  stable: true
  collocation_multipliers:
  - [-0.041956793604798516, 0.16546912112388396]
  - [-0.041956793604798516, -0.16546912112388396]
  - [0.0028032742669352197, 0.0]
  - [1.1720050220840593e-06, 0.0]
  arclength: 7.0785960675445265
  newton_iterations: 3
- parameter: 8.985398944930266
  frequency_hz: 8.98539894493
  initial_state: [0.8882819245847748, -1.0818181260424222, 31.993375274635284, 15.304509692791399]
  metrics:
    stroke_amplitude_deg: 60.02010128471595
    mean_lift_N: 0.02116209591127577
    mean_lift_gf: 2.1579332301321825
    mean_drag_N: 0.014092354328586021
    lift_to_drag: 1.5016721420599635
    lift_coefficient: 1.3803940325229969
    aero_power_W: 0.05913970664036268
    damping_power_W: 0.0013195000885194421
    input_power_W: 0.060457692870011515
    rotation_amplitude_deg: 67.25990618046396
    alpha_midstroke_deg: 24.950086250541386
    flip_phase_deg: -16.218675048535008
    flip_duration: 0.16999999999999998
    floquet_multipliers:
    - [-0.053039403778860454, 0.14239190889909845]
    - [-0.053039403778860454, -0.14239190889909845]
    - [0.0028446845159580364, 0.0]
    - [1.4249959876628089e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.5039970907626532e-05}
  stable: true
  collocation_multipliers:
  - [-0.053039403778860454, 0.14239190889909845]
  - [-0.053039403778860454, -0.14239190889909845]
  - [0.0028446845159580364, 0.0]
  - [1.4249959876628089e-06, 0.0]
  arclength: 7.169018444893583
  newton_iterations: 4
- parameter: 9.013511115122462
  frequency_hz: 9.01351111512
  initial_state: [0.8879972383888922, -1.0833267117451593, 32.49353441872898, 13.97000053364023]
  metrics:
    stroke_amplitude_deg: 60.26160829345783
    mean_lift_N: 0.021438568782434716
    mean_lift_gf: 2.1861256170491163
    mean_drag_N: 0.014243757007607103
    lift_to_drag: 1.5051203675396252
    lift_coefficient: 1.3786020707171722
    aero_power_W: 0.060303369719995586
    damping_power_W: 0.001334922152742224
    input_power_W: 0.061630437835749105
    rotation_amplitude_deg: 67.28492601612345
    alpha_midstroke_deg: 24.94224858769985
    flip_phase_deg: -16.33439914671375
    flip_duration: 0.16999999999999998
    floquet_multipliers:
    - [0.07109101950513658, 0.197050143030727]
    - [0.07109101950513658, -0.197050143030727]
    - [0.026841507124815957, 0.0]
    - [7.368190007507325e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012743763089331108}
  stable: true
  collocation_multipliers:
  - [0.07109101950513658, 0.197050143030727]
  - [0.07109101950513658, -0.197050143030727]
  - [0.026841507124815957, 0.0]
  - [7.368190007507325e-08, 0.0]
  arclength: 7.286567535447356
  newton_iterations: 4
- parameter: 9.035911771892497
  frequency_hz: 9.03591177189
  initial_state: [0.8878411041802117, -1.0851559637554433, 32.89252115285323, 12.881879480939084]
  metrics:
    stroke_amplitude_deg: 60.46092961295735
    mean_lift_N: 0.021659402625207998
    mean_lift_gf: 2.2086444020341296
    mean_drag_N: 0.014358884090778148
    lift_to_drag: 1.5084321656387307
    lift_coefficient: 1.3767828305315961
    aero_power_W: 0.06122543699550723
    damping_power_W: 0.0013475483748162953
    input_power_W: 0.062567909772645
    rotation_amplitude_deg: 67.30149941360884
    alpha_midstroke_deg: 24.917387096916045
    flip_phase_deg: -16.43711112886644
    flip_duration: 0.1695
    floquet_multipliers:
    - [-0.10789810663541508, 0.0978244701235126]
    - [-0.10789810663541508, -0.0978244701235126]
    - [-6.293891173442153e-05, 1.4724154239140057e-05]
    - [-6.293891173442153e-05, -1.4724154239140057e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.112141986167372e-05}
  stable: true
  collocation_multipliers:
  - [-0.10789810663541508, 0.0978244701235126]
  - [-0.10789810663541508, -0.0978244701235126]
  - [-6.293891173442153e-05, 1.4724154239140057e-05]
  - [-6.293891173442153e-05, -1.4724154239140057e-05]
  arclength: 7.362974444307308
  newton_iterations: 5
- parameter: 9.062095891578709
  frequency_hz: 9.06209589158
  initial_state: [0.8876756692966178, -1.0879147067750705, 33.37157311484333, 11.569955011025353]
  metrics:
    stroke_amplitude_deg: 60.7048630954822
    mean_lift_N: 0.02192215785228921
    mean_lift_gf: 2.2354379785440703
    mean_drag_N: 0.01449471320480925
    lift_to_drag: 1.5124243951936616
    lift_coefficient: 1.374331804414379
    aero_power_W: 0.06233385955421016
    damping_power_W: 0.0013635313232372589
    input_power_W: 0.06369358432424806
    rotation_amplitude_deg: 67.32908858384735
    alpha_midstroke_deg: 24.900095902766324
    flip_phase_deg: -16.56683231747871
    flip_duration: 0.1685
    floquet_multipliers:
    - [-0.05952404914762523, 0.14119762903336006]
    - [-0.05952404914762523, -0.14119762903336006]
    - [0.0024549042995582956, 0.0]
    - [1.3973414690232474e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.9763526260140165e-05}
  stable: true
  collocation_multipliers:
  - [-0.05952404914762523, 0.14119762903336006]
  - [-0.05952404914762523, -0.14119762903336006]
  - [0.0024549042995582956, 0.0]
  - [1.3973414690232474e-06, 0.0]
  arclength: 7.462303425825246
  newton_iterations: 5
- parameter: 9.0914629598408
  frequency_hz: 9.09146295984
  initial_state: [0.8874771980042226, -1.0916838814230525, 33.92632486489805, 10.06097523816646]
  metrics:
    stroke_amplitude_deg: 60.9914236236573
    mean_lift_N: 0.02222302100259923
    mean_lift_gf: 2.2661174817699448
    mean_drag_N: 0.014649201199220002
    lift_to_drag: 1.5170124773617346
    lift_coefficient: 1.3712308627399592
    aero_power_W: 0.06361922439028832
    damping_power_W: 0.0013828384154423489
    input_power_W: 0.06499813384457445
    rotation_amplitude_deg: 67.35531582730502
    alpha_midstroke_deg: 24.897812350313803
    flip_phase_deg: -16.72151938483983
    flip_duration: 0.167
    floquet_multipliers:
    - [-0.11789408001372316, 0.13085522278799389]
    - [-0.11789408001372316, -0.13085522278799389]
    - [-8.938842059648167e-06, 4.9665164635473894e-05]
    - [-8.938842059648167e-06, -4.9665164635473894e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.044729169624827e-05}
  stable: true
  collocation_multipliers:
  - [-0.11789408001372316, 0.13085522278799389]
  - [-0.11789408001372316, -0.13085522278799389]
  - [-8.938842059648167e-06, 4.9665164635473894e-05]
  - [-8.938842059648167e-06, -4.9665164635473894e-05]
  arclength: 7.591431101798565
  newton_iterations: 5
- parameter: 9.114730236438747
  frequency_hz: 9.11473023644
  initial_state: [0.8873994455652341, -1.0950477373138332, 34.36480303235003, 8.861187709631489]
  metrics:
    stroke_amplitude_deg: 61.224598987116
    mean_lift_N: 0.022462496399209327
    mean_lift_gf: 2.2905371762232085
    mean_drag_N: 0.01476730282782382
    lift_to_drag: 1.5210967541673626
    lift_coefficient: 1.3684566802192784
    aero_power_W: 0.06463524696907122
    damping_power_W: 0.001398417177942245
    input_power_W: 0.06603549021187802
    rotation_amplitude_deg: 67.38016983266672
    alpha_midstroke_deg: 24.93839094731382
    flip_phase_deg: -16.84902888139434
    flip_duration: 0.16575
    floquet_multipliers:
    - [0.0658414118996968, 0.18579597579899132]
    - [0.0658414118996968, -0.18579597579899132]
    - [0.01782247639268644, 0.0]
    - [1.1254055117707948e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.765277972032705e-05}
  stable: true
  collocation_multipliers:
  - [0.0658414118996968, 0.18579597579899132]
  - [0.0658414118996968, -0.18579597579899132]
  - [0.01782247639268644, 0.0]
  - [1.1254055117707948e-07, 0.0]
  arclength: 7.675364091181223
  newton_iterations: 6
- parameter: 9.13378059703884
  frequency_hz: 9.13378059704
  initial_state: [0.8871237674916151, -1.0979150814678746, 34.74533315840462, 7.895749867487977]
  metrics:
    stroke_amplitude_deg: 61.41887448347657
    mean_lift_N: 0.022664939800841104
    mean_lift_gf: 2.311180658108641
    mean_drag_N: 0.014873153661886029
    lift_to_drag: 1.523882581736671
    lift_coefficient: 1.3663510139819057
    aero_power_W: 0.06552618269548371
    damping_power_W: 0.0014123146941631656
    input_power_W: 0.06693350901649198
    rotation_amplitude_deg: 67.40078915991486
    alpha_midstroke_deg: 24.869551287139064
    flip_phase_deg: -16.950489878523502
    flip_duration: 0.1645
    floquet_multipliers:
    - [0.028414397482625562, 0.1777646776158005]
    - [0.028414397482625562, -0.1777646776158005]
    - [0.01912829468328182, 0.0]
    - [1.2481170023939164e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.452729175866755e-05}
  stable: true
  collocation_multipliers:
  - [0.028414397482625562, 0.1777646776158005]
  - [0.028414397482625562, -0.1777646776158005]
  - [0.01912829468328182, 0.0]
  - [1.2481170023939164e-07, 0.0]
  arclength: 7.75929708056388
  newton_iterations: 5
- parameter: 9.158571955792066
  frequency_hz: 9.15857195579
  initial_state: [0.8870690011560665, -1.10225089776946, 35.23244833435457, 6.570062803511033]
  metrics:
    stroke_amplitude_deg: 61.685010217156844
    mean_lift_N: 0.022928315110613808
    mean_lift_gf: 2.338037465455972
    mean_drag_N: 0.015000280300137503
    lift_to_drag: 1.5285257776418772
    lift_coefficient: 1.3629185644474962
    aero_power_W: 0.06665774417032139
    damping_power_W: 0.001430488926287435
    input_power_W: 0.06809050009284365
    rotation_amplitude_deg: 67.42669914519546
    alpha_midstroke_deg: 24.913790934308256
    flip_phase_deg: -17.09506873247993
    flip_duration: 0.1625
    floquet_multipliers:
    - [0.15354367870806074, 0.14769337282760076]
    - [0.15354367870806074, -0.14769337282760076]
    - [0.046527354083738, 0.0]
    - [3.428444467621347e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.329386965486737e-05}
  stable: true
  collocation_multipliers:
  - [0.15354367870806074, 0.14769337282760076]
  - [0.15354367870806074, -0.14769337282760076]
  - [0.046527354083738, 0.0]
  - [3.428444467621347e-08, 0.0]
  arclength: 7.868409966761335
  newton_iterations: 4
- parameter: 9.16074475945185
  frequency_hz: 9.16074475945
  initial_state: [0.8867386147092698, -1.1022396115942306, 35.29079516613202, 6.516416658854269]
  metrics:
    stroke_amplitude_deg: 61.70096547596205
    mean_lift_N: 0.02295473749061174
    mean_lift_gf: 2.3407317983829077
    mean_drag_N: 0.01502301676075923
    lift_to_drag: 1.5279712361481557
    lift_coefficient: 1.3631367187626158
    aero_power_W: 0.06680824579924981
    damping_power_W: 0.0014326348303203887
    input_power_W: 0.06822655465099889
    rotation_amplitude_deg: 67.42976560003065
    alpha_midstroke_deg: 24.901422645683084
    flip_phase_deg: -17.097191447280583
    flip_duration: 0.1625
    floquet_multipliers:
    - [-0.02610931006562732, 0.16832464326839555]
    - [-0.02610931006562732, -0.16832464326839555]
    - [0.007506132912254285, 0.0]
    - [3.359910072699941e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00020997657942116148}
  stable: true
  collocation_multipliers:
  - [-0.02610931006562732, 0.16832464326839555]
  - [-0.02610931006562732, -0.16832464326839555]
  - [0.007506132912254285, 0.0]
  - [3.359910072699941e-07, 0.0]
  arclength: 7.886140810768421
  newton_iterations: 4
- parameter: 9.16646991496979
  frequency_hz: 9.16646991497
  initial_state: [0.887138068337534, -1.103748275821638, 35.38177113295438, 6.147771696411022]
  metrics:
    stroke_amplitude_deg: 61.77123487991168
    mean_lift_N: 0.023011168073896617
    mean_lift_gf: 2.3464861164512465
    mean_drag_N: 0.015036443602042687
    lift_to_drag: 1.530359750145345
    lift_coefficient: 1.3616780411032052
    aero_power_W: 0.06700209683319532
    damping_power_W: 0.001436072409853742
    input_power_W: 0.06844803370354638
    rotation_amplitude_deg: 67.43366609233435
    alpha_midstroke_deg: 24.911649096691008
    flip_phase_deg: -17.142662026878632
    flip_duration: 0.16175
    floquet_multipliers:
    - [0.003516032562734136, 0.17454082387511277]
    - [0.003516032562734136, -0.17454082387511277]
    - [0.012648466240108503, 0.0]
    - [1.9294875741667346e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001441160536480229}
  stable: true
  collocation_multipliers:
  - [0.003516032562734136, 0.17454082387511277]
  - [0.003516032562734136, -0.17454082387511277]
  - [0.012648466240108503, 0.0]
  - [1.9294875741667346e-07, 0.0]
  arclength: 7.909190907977634
  newton_iterations: 3
- parameter: 9.17221600316182
  frequency_hz: 9.17221600316
  initial_state: [0.8868850951623176, -1.1044441088606156, 35.50417811775549, 5.897854350967431]
  metrics:
    stroke_amplitude_deg: 61.82672108548996
    mean_lift_N: 0.023074365234792667
    mean_lift_gf: 2.3529304334092345
    mean_drag_N: 0.015073170788374411
    lift_to_drag: 1.5308235777829435
    lift_coefficient: 1.3612608579038277
    aero_power_W: 0.06729681920535226
    damping_power_W: 0.0014404779457266328
    input_power_W: 0.06873922184359066
    rotation_amplitude_deg: 67.43753487413731
    alpha_midstroke_deg: 24.8887383344253
    flip_phase_deg: -17.16747797134233
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [-0.08606268434698036, 0.14840507371352507]
    - [-0.08606268434698036, -0.14840507371352507]
    - [-3.919780703428255e-05, 2.699430883305994e-05]
    - [-3.919780703428255e-05, -2.699430883305994e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7999917080072104e-05}
  stable: true
  collocation_multipliers:
  - [-0.08606268434698036, 0.14840507371352507]
  - [-0.08606268434698036, -0.14840507371352507]
  - [-3.919780703428255e-05, 2.699430883305994e-05]
  - [-3.919780703428255e-05, -2.699430883305994e-05]
  arclength: 7.93915603434961
  newton_iterations: 3
- parameter: 9.181253104138799
  frequency_hz: 9.18125310414
  initial_state: [0.8867936469916153, -1.1061351920329108, 35.6924013980959, 5.412035435730121]
  metrics:
    stroke_amplitude_deg: 61.92752853857976
    mean_lift_N: 0.023173997719010846
    mean_lift_gf: 2.3630901193588887
    mean_drag_N: 0.015123265923152648
    lift_to_drag: 1.5323408208760714
    lift_coefficient: 1.3600100411832383
    aero_power_W: 0.06773974365641713
    damping_power_W: 0.0014478077773257085
    input_power_W: 0.06918654675465764
    rotation_amplitude_deg: 67.4508823594465
    alpha_midstroke_deg: 24.918255511117476
    flip_phase_deg: -17.219815370425074
    flip_duration: 0.16075
    floquet_multipliers:
    - [-0.13464085048774063, 0.12058204060395154]
    - [-0.13464085048774063, -0.12058204060395154]
    - [0.0020978241120236155, 0.0]
    - [1.0307745568605086e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.4521306992843107e-05}
  stable: true
  collocation_multipliers:
  - [-0.13464085048774063, 0.12058204060395154]
  - [-0.13464085048774063, -0.12058204060395154]
  - [0.0020978241120236155, 0.0]
  - [1.0307745568605086e-06, 0.0]
  arclength: 7.978110698633179
  newton_iterations: 4
- parameter: 9.196422759474315
  frequency_hz: 9.19642275947
  initial_state: [0.88635659593134, -1.1084637328715117, 36.012461932056794, 4.683466788991186]
  metrics:
    stroke_amplitude_deg: 62.08552720320539
    mean_lift_N: 0.023341524061881502
    mean_lift_gf: 2.3801730521514997
    mean_drag_N: 0.015214026012903052
    lift_to_drag: 1.5342108684503037
    lift_coefficient: 1.3583859434849155
    aero_power_W: 0.06850597455351148
    damping_power_W: 0.0014598788574599446
    input_power_W: 0.06995107688155444
    rotation_amplitude_deg: 67.4696453692868
    alpha_midstroke_deg: 24.86385090736556
    flip_phase_deg: -17.295661486152603
    flip_duration: 0.15975
    floquet_multipliers:
    - [-0.04505442447664962, 0.16868535195283854]
    - [-0.04505442447664962, -0.16868535195283854]
    - [0.0021777559539184962, 0.0]
    - [1.0138035846014207e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00021124091401777216}
  stable: true
  collocation_multipliers:
  - [-0.04505442447664962, 0.16868535195283854]
  - [-0.04505442447664962, -0.16868535195283854]
  - [0.0021777559539184962, 0.0]
  - [1.0138035846014207e-06, 0.0]
  arclength: 8.028751762201818
  newton_iterations: 5
- parameter: 9.21142971858965
  frequency_hz: 9.21142971859
  initial_state: [0.8865530712625601, -1.1117720790834058, 36.306323734203644, 3.8560168625577207]
  metrics:
    stroke_amplitude_deg: 62.26098043122416
    mean_lift_N: 0.02350396109590867
    mean_lift_gf: 2.3967370198700544
    mean_drag_N: 0.015282722508778532
    lift_to_drag: 1.5379433266819957
    lift_coefficient: 1.3557126063586242
    aero_power_W: 0.0691828775531854
    damping_power_W: 0.0014712143357286862
    input_power_W: 0.07065789195029373
    rotation_amplitude_deg: 67.48319819560743
    alpha_midstroke_deg: 24.925226303795583
    flip_phase_deg: -17.389104265224898
    flip_duration: 0.1585
    floquet_multipliers:
    - [0.12845902291802586, 0.173061189636685]
    - [0.12845902291802586, -0.173061189636685]
    - [0.016497487093847404, 0.0]
    - [8.888756953951588e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.3781131516294714e-05}
  stable: true
  collocation_multipliers:
  - [0.12845902291802586, 0.173061189636685]
  - [0.12845902291802586, -0.173061189636685]
  - [0.016497487093847404, 0.0]
  - [8.888756953951588e-08, 0.0]
  arclength: 8.09458514484105
  newton_iterations: 4
- parameter: 9.230152721098712
  frequency_hz: 9.2301527211
  initial_state: [0.8860490940766327, -1.1149213779471208, 36.70699923833821, 2.945098993927109]
  metrics:
    stroke_amplitude_deg: 62.463588972451255
    mean_lift_N: 0.023714231073145887
    mean_lift_gf: 2.4181785903591835
    mean_drag_N: 0.015393382709497538
    lift_to_drag: 1.5405470987552647
    lift_coefficient: 1.3534741855113024
    aero_power_W: 0.07014472442285843
    damping_power_W: 0.0014865965092274434
    input_power_W: 0.07162084884573464
    rotation_amplitude_deg: 67.5038266838516
    alpha_midstroke_deg: 24.881451134527545
    flip_phase_deg: -17.483737509745843
    flip_duration: 0.15675
    floquet_multipliers:
    - [0.17667321856911464, 0.09257176415777901]
    - [0.17667321856911464, -0.09257176415777901]
    - [0.057437039384977365, 0.0]
    - [2.6948665893801184e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001462156134702869}
  stable: true
  collocation_multipliers:
  - [0.17667321856911464, 0.09257176415777901]
  - [0.17667321856911464, -0.09257176415777901]
  - [0.057437039384977365, 0.0]
  - [2.6948665893801184e-08, 0.0]
  arclength: 8.180168542272051
  newton_iterations: 6
- parameter: 9.230670584958826
  frequency_hz: 9.23067058496
  initial_state: [0.8859175796030481, -1.1147895219019197, 36.72068146890397, 2.9435475303514393]
  metrics:
    stroke_amplitude_deg: 62.46491171597974
    mean_lift_N: 0.023720237941444164
    mean_lift_gf: 2.418791120458481
    mean_drag_N: 0.015399654111651324
    lift_to_drag: 1.5403097867956344
    lift_coefficient: 1.3536077935181776
    aero_power_W: 0.07018329659982997
    damping_power_W: 0.0014870394071729502
    input_power_W: 0.0716542594656095
    rotation_amplitude_deg: 67.50638750321424
    alpha_midstroke_deg: 24.90375686140187
    flip_phase_deg: -17.48273109154054
    flip_duration: 0.15725
    floquet_multipliers:
    - [0.12777315948055848, 0.1528444174513293]
    - [0.12777315948055848, -0.1528444174513293]
    - [0.03134250063118719, 0.0]
    - [5.275105065969164e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00022436267590124793}
  stable: true
  collocation_multipliers:
  - [0.12777315948055848, 0.1528444174513293]
  - [0.12777315948055848, -0.1528444174513293]
  - [0.03134250063118719, 0.0]
  - [5.275105065969164e-08, 0.0]
  arclength: 8.18551750461149
  newton_iterations: 3
- parameter: 9.233320522859973
  frequency_hz: 9.23332052286
  initial_state: [0.8860162522166295, -1.1154843040591456, 36.770044749327475, 2.7944144048589163]
  metrics:
    stroke_amplitude_deg: 62.4977569319356
    mean_lift_N: 0.023748754539276308
    mean_lift_gf: 2.421699004173322
    mean_drag_N: 0.015409161844058224
    lift_to_drag: 1.5412100138615803
    lift_coefficient: 1.3530340469563173
    aero_power_W: 0.07029388423084959
    damping_power_W: 0.0014889255897137868
    input_power_W: 0.0717740705699241
    rotation_amplitude_deg: 67.50865739079525
    alpha_midstroke_deg: 24.88966272912902
    flip_phase_deg: -17.50001684585131
    flip_duration: 0.15675
    floquet_multipliers:
    - [-0.10577715860890914, 0.14545900267783393]
    - [-0.10577715860890914, -0.14545900267783393]
    - [0.0005968546298129362, 0.0]
    - [3.424177850477616e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012176055461087288}
  stable: true
  collocation_multipliers:
  - [-0.10577715860890914, 0.14545900267783393]
  - [-0.10577715860890914, -0.14545900267783393]
  - [0.0005968546298129362, 0.0]
  - [3.424177850477616e-06, 0.0]
  arclength: 8.192471155652758
  newton_iterations: 5
- parameter: 9.23524912266119
  frequency_hz: 9.23524912266
  initial_state: [0.886219047697887, -1.1162008891691542, 36.80142005905331, 2.667694579324461]
  metrics:
    stroke_amplitude_deg: 62.525393420711666
    mean_lift_N: 0.023768677754207636
    mean_lift_gf: 2.423730606701334
    mean_drag_N: 0.015412239914139382
    lift_to_drag: 1.5421948974724922
    lift_coefficient: 1.3524072725108156
    aero_power_W: 0.07035829405279356
    damping_power_W: 0.0014901977161193448
    input_power_W: 0.0718504811161868
    rotation_amplitude_deg: 67.507892894668
    alpha_midstroke_deg: 24.85699298854439
    flip_phase_deg: -17.51584593784264
    flip_duration: 0.15625000000000003
    floquet_multipliers:
    - [-0.09367686952332539, 0.15484214117481107]
    - [-0.09367686952332539, -0.15484214117481107]
    - [0.00014774975233711624, 0.0]
    - [1.3424201414668591e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7687320154187335e-05}
  stable: true
  collocation_multipliers:
  - [-0.09367686952332539, 0.15484214117481107]
  - [-0.09367686952332539, -0.15484214117481107]
  - [0.00014774975233711624, 0.0]
  - [1.3424201414668591e-05, 0.0]
  arclength: 8.201510902006406
  newton_iterations: 2
- parameter: 9.238987083955493
  frequency_hz: 9.23898708396
  initial_state: [0.886113728521201, -1.1168349479384214, 36.88174960575036, 2.488848955607625]
  metrics:
    stroke_amplitude_deg: 62.56602489922996
    mean_lift_N: 0.023811052708581634
    mean_lift_gf: 2.4280516495012705
    mean_drag_N: 0.015434549316132203
    lift_to_drag: 1.5427112396274703
    lift_coefficient: 1.3519646035035744
    aero_power_W: 0.07055140536738243
    damping_power_W: 0.0014932766251011399
    input_power_W: 0.07204426968992711
    rotation_amplitude_deg: 67.51452878017442
    alpha_midstroke_deg: 24.8789929379763
    flip_phase_deg: -17.534173556394304
    flip_duration: 0.15625000000000003
    floquet_multipliers:
    - [0.10138021057965943, 0.1828470929672649]
    - [0.10138021057965943, -0.1828470929672649]
    - [0.010397956667067245, 0.0]
    - [1.429266632082717e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.722905627782315e-06}
  stable: true
  collocation_multipliers:
  - [0.10138021057965943, 0.1828470929672649]
  - [0.10138021057965943, -0.1828470929672649]
  - [0.010397956667067245, 0.0]
  - [1.429266632082717e-07, 0.0]
  arclength: 8.213262572266151
  newton_iterations: 6
- parameter: 9.241111172640304
  frequency_hz: 9.24111117264
  initial_state: [0.8860479952191505, -1.1172964974164756, 36.93288524417294, 2.369925752719865]
  metrics:
    stroke_amplitude_deg: 62.592185107146754
    mean_lift_N: 0.02383655853296532
    mean_lift_gf: 2.4306525197662117
    mean_drag_N: 0.015449009839193097
    lift_to_drag: 1.5429182051844887
    lift_coefficient: 1.3516601443449572
    aero_power_W: 0.07067471657624126
    damping_power_W: 0.0014954089117973322
    input_power_W: 0.07216550069710764
    rotation_amplitude_deg: 67.5153272843803
    alpha_midstroke_deg: 24.8941577703655
    flip_phase_deg: -17.546014719421283
    flip_duration: 0.15600000000000003
    floquet_multipliers:
    - [-0.07085674991945377, 0.14850958280164886]
    - [-0.07085674991945377, -0.14850958280164886]
    - [-3.418917051593017e-05, 3.514782398221772e-05]
    - [-3.418917051593017e-05, -3.514782398221772e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.408589819617574e-05}
  stable: true
  collocation_multipliers:
  - [-0.07085674991945377, 0.14850958280164886]
  - [-0.07085674991945377, -0.14850958280164886]
  - [-3.418917051593017e-05, 3.514782398221772e-05]
  - [-3.418917051593017e-05, -3.514782398221772e-05]
  arclength: 8.225014242525896
  newton_iterations: 3
- parameter: 9.24476111477489
  frequency_hz: 9.24476111477
  initial_state: [0.8862371310019582, -1.1183294058515496, 36.99829635744214, 2.1679720386522523]
  metrics:
    stroke_amplitude_deg: 62.63842424948548
    mean_lift_N: 0.023875433755074865
    mean_lift_gf: 2.434616689193034
    mean_drag_N: 0.015460481772923116
    lift_to_drag: 1.5442878239984323
    lift_coefficient: 1.3507992371986546
    aero_power_W: 0.07081858882176266
    damping_power_W: 0.001497861092952451
    input_power_W: 0.07232497528305883
    rotation_amplitude_deg: 67.51844492375785
    alpha_midstroke_deg: 24.864494162366963
    flip_phase_deg: -17.569699080621714
    flip_duration: 0.1555
    floquet_multipliers:
    - [-0.06350897163313338, 0.15638831557664337]
    - [-0.06350897163313338, -0.15638831557664337]
    - [-2.2378672574935995e-06, 4.536535574877384e-05]
    - [-2.2378672574935995e-06, -4.536535574877384e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001178758556134952}
  stable: true
  collocation_multipliers:
  - [-0.06350897163313338, 0.15638831557664337]
  - [-0.06350897163313338, -0.15638831557664337]
  - [-2.2378672574935995e-06, 4.536535574877384e-05]
  - [-2.2378672574935995e-06, -4.536535574877384e-05]
  arclength: 8.240291413863563
  newton_iterations: 3
- parameter: 9.248448758883196
  frequency_hz: 9.24844875888
  initial_state: [0.8857555872883222, -1.1184330729186147, 37.09488704387209, 2.0281872854599987]
  metrics:
    stroke_amplitude_deg: 62.67052024865102
    mean_lift_N: 0.02392052245686331
    mean_lift_gf: 2.439214457216614
    mean_drag_N: 0.01549547273364321
    lift_to_drag: 1.5437104029054847
    lift_coefficient: 1.3508864418352415
    aero_power_W: 0.07106943617851828
    damping_power_W: 0.00150164778605593
    input_power_W: 0.07255650922760029
    rotation_amplitude_deg: 67.5275044767382
    alpha_midstroke_deg: 24.87322690378684
    flip_phase_deg: -17.579884383586165
    flip_duration: 0.1555
    floquet_multipliers:
    - [0.130534388466793, 0.15574028465367065]
    - [0.130534388466793, -0.15574028465367065]
    - [0.019990582276309347, 0.0]
    - [7.837260916062958e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00020087428583703246}
  stable: true
  collocation_multipliers:
  - [0.130534388466793, 0.15574028465367065]
  - [0.130534388466793, -0.15574028465367065]
  - [0.019990582276309347, 0.0]
  - [7.837260916062958e-08, 0.0]
  arclength: 8.26015173660253
  newton_iterations: 4
- parameter: 9.256978776004933
  frequency_hz: 9.256978776
  initial_state: [0.8859747638064946, -1.1206675802067678, 37.26310646219992, 1.5698171511726913]
  metrics:
    stroke_amplitude_deg: 62.7768956471942
    mean_lift_N: 0.024015282605706276
    mean_lift_gf: 2.4488773032285516
    mean_drag_N: 0.015531673740269375
    lift_to_drag: 1.5462134350299432
    lift_coefficient: 1.349155677370901
    aero_power_W: 0.07145347129144447
    damping_power_W: 0.0015081781978770123
    input_power_W: 0.0729634874713944
    rotation_amplitude_deg: 67.53232681158994
    alpha_midstroke_deg: 24.84442311624083
    flip_phase_deg: -17.630416648845635
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.11488047467695447, 0.1779378249304803]
    - [0.11488047467695447, -0.1779378249304803]
    - [0.008430124087298357, 0.0]
    - [1.678984859622625e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5190436156730606e-05}
  stable: true
  collocation_multipliers:
  - [0.11488047467695447, 0.1779378249304803]
  - [0.11488047467695447, -0.1779378249304803]
  - [0.008430124087298357, 0.0]
  - [1.678984859622625e-07, 0.0]
  arclength: 8.285970156163188
  newton_iterations: 6
- parameter: 9.26423751520093
  frequency_hz: 9.2642375152
  initial_state: [0.8860835084713699, -1.1225243526068718, 37.41208474117406, 1.193978573414763]
  metrics:
    stroke_amplitude_deg: 62.866919726595135
    mean_lift_N: 0.024097462940772148
    mean_lift_gf: 2.4572573652340144
    mean_drag_N: 0.015565944435552818
    lift_to_drag: 1.5480887163989376
    lift_coefficient: 1.3477835973632153
    aero_power_W: 0.07179705521266377
    damping_power_W: 0.001513924187555557
    input_power_W: 0.07332259740464792
    rotation_amplitude_deg: 67.5395897503712
    alpha_midstroke_deg: 24.909953708987338
    flip_phase_deg: -17.670042440168814
    flip_duration: 0.15400000000000003
    floquet_multipliers:
    - [0.035495647853267184, 0.1835490311751434]
    - [0.035495647853267184, -0.1835490311751434]
    - [0.003509474595077509, 0.0]
    - [4.993017146616797e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00015845053012058353}
  stable: true
  collocation_multipliers:
  - [0.035495647853267184, 0.1835490311751434]
  - [0.035495647853267184, -0.1835490311751434]
  - [0.003509474595077509, 0.0]
  - [4.993017146616797e-07, 0.0]
  arclength: 8.311788575723845
  newton_iterations: 5
- parameter: 9.26978215556959
  frequency_hz: 9.26978215557
  initial_state: [0.8855502019668083, -1.1227599589351411, 37.53930177871838, 0.9927680775243081]
  metrics:
    stroke_amplitude_deg: 62.91416792410894
    mean_lift_N: 0.024161270969902428
    mean_lift_gf: 2.463763973416246
    mean_drag_N: 0.015607774080183916
    lift_to_drag: 1.5480279792477443
    lift_coefficient: 1.3477097694007227
    aero_power_W: 0.0721222664138001
    damping_power_W: 0.0015185403281143292
    input_power_W: 0.07363386675623458
    rotation_amplitude_deg: 67.54848600382665
    alpha_midstroke_deg: 24.8450116398259
    flip_phase_deg: -17.68657930222833
    flip_duration: 0.15375000000000003
    floquet_multipliers:
    - [-0.10635186296235957, 0.097863776199576]
    - [-0.10635186296235957, -0.097863776199576]
    - [0.0006329226232774246, 0.0]
    - [4.664767329112589e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.424991495854323e-05}
  stable: true
  collocation_multipliers:
  - [-0.10635186296235957, 0.097863776199576]
  - [-0.10635186296235957, -0.097863776199576]
  - [0.0006329226232774246, 0.0]
  - [4.664767329112589e-06, 0.0]
  arclength: 8.345352521152702
  newton_iterations: 4
- parameter: 9.281528706205403
  frequency_hz: 9.28152870621
  initial_state: [0.8857724015478589, -1.1259678067190901, 37.78237592140122, 0.4109352902334729]
  metrics:
    stroke_amplitude_deg: 63.062232545776965
    mean_lift_N: 0.024296076229228268
    mean_lift_gf: 2.4775102842691714
    mean_drag_N: 0.01566370193711214
    lift_to_drag: 1.551106904790072
    lift_coefficient: 1.3454606629367556
    aero_power_W: 0.07268073213270053
    damping_power_W: 0.001527797288336461
    input_power_W: 0.07421781203748622
    rotation_amplitude_deg: 67.55848027785417
    alpha_midstroke_deg: 24.889639025341044
    flip_phase_deg: -17.743884528913323
    flip_duration: 0.15275
    floquet_multipliers:
    - [-0.04371561421326092, 0.1486885740343994]
    - [-0.04371561421326092, -0.1486885740343994]
    - [0.00012518013538521277, 0.0]
    - [1.9984313744495943e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.000125072623328454}
  stable: true
  collocation_multipliers:
  - [-0.04371561421326092, 0.1486885740343994]
  - [-0.04371561421326092, -0.1486885740343994]
  - [0.00012518013538521277, 0.0]
  - [1.9984313744495943e-05, 0.0]
  arclength: 8.388985650210214
  newton_iterations: 6
- parameter: 9.292258282853156
  frequency_hz: 9.29225828285
  initial_state: [0.8855478801930419, -1.1280748128512181, 38.010888668551836, -0.020998294879456193]
  metrics:
    stroke_amplitude_deg: 63.17965769327057
    mean_lift_N: 0.024419927651454332
    mean_lift_gf: 2.4901396145936006
    mean_drag_N: 0.015725226643664023
    lift_to_drag: 1.552914193532057
    lift_coefficient: 1.3441875280153037
    aero_power_W: 0.07322557736304502
    damping_power_W: 0.0015359520239602816
    input_power_W: 0.07476940322275458
    rotation_amplitude_deg: 67.56944579690698
    alpha_midstroke_deg: 24.845680122918385
    flip_phase_deg: -17.77900829749271
    flip_duration: 0.15225
    floquet_multipliers:
    - [-0.05047022321988959, 0.10752606390254753]
    - [-0.05047022321988959, -0.10752606390254753]
    - [0.0004897724198914038, 0.0]
    - [8.607531061887793e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010530825992836551}
  stable: true
  collocation_multipliers:
  - [-0.05047022321988959, 0.10752606390254753]
  - [-0.05047022321988959, -0.10752606390254753]
  - [0.0004897724198914038, 0.0]
  - [8.607531061887793e-06, 0.0]
  arclength: 8.432618779267727
  newton_iterations: 4
- parameter: 9.321211597613425
  frequency_hz: 9.32121159761
  initial_state: [0.8844019932839505, -1.13393349059032, 38.6117631864152, 0.6929078048415634]
  metrics:
    stroke_amplitude_deg: 63.41265383805586
    mean_lift_N: 0.024765860999901836
    mean_lift_gf: 2.5254149989957666
    mean_drag_N: 0.015926443352815844
    lift_to_drag: 1.555015168877812
    lift_coefficient: 1.344836261522896
    aero_power_W: 0.07461931859715834
    damping_power_W: 0.0015473724529861143
    input_power_W: 0.07615726326092313
    rotation_amplitude_deg: 67.58685440072716
    alpha_midstroke_deg: 24.86042529098071
    flip_phase_deg: -17.633609416215812
    flip_duration: 0.1525
    floquet_multipliers:
    - [-0.0404682527067842, 0.2145722601217676]
    - [-0.0404682527067842, -0.2145722601217676]
    - [0.2084050676019671, 0.0]
    - [5.39703104467162e-09, 0.0]
    stable: true
    periodicity_residual: 0.018834981693970524
  verification: {status: verified, energy_balance_error: -0.0001237936976414334}
  stable: true
  collocation_multipliers:
  - [13.930125297657828, 0.0]
  - [0.07930879748374839, 0.06783318496072172]
  - [0.07930879748374839, -0.06783318496072172]
  - [3.538045430987578e-10, 0.0]
  arclength: 8.489341847042494
  newton_iterations: 5
- parameter: 9.377734615762952
  frequency_hz: 9.37773461576
  initial_state: [0.8804726855216458, -1.1248611193048006, 39.421913083576975, 9.066543882201767]
  metrics:
    stroke_amplitude_deg: 63.57431657476105
    mean_lift_N: 0.025354351158993618
    mean_lift_gf: 2.5854242946361516
    mean_drag_N: 0.016289610821880608
    lift_to_drag: 1.5564737203504595
    lift_coefficient: 1.3533365003884334
    aero_power_W: 0.07677758500583631
    damping_power_W: 0.0015402823627106437
    input_power_W: 0.07832850119041299
    rotation_amplitude_deg: 67.5818284736772
    alpha_midstroke_deg: 24.825902341332103
    flip_phase_deg: -17.182082951522997
    flip_duration: 0.16025
    floquet_multipliers:
    - [-0.031039852795429517, 0.14129532614317705]
    - [-0.031039852795429517, -0.14129532614317705]
    - [0.0045474993673474285, 0.0]
    - [4.971892878099372e-07, 0.0]
    stable: true
    periodicity_residual: 0.0006239691223073756
  verification: {status: verified, energy_balance_error: 0.00013575929201273498}
  stable: true
  collocation_multipliers:
  - [-0.04217265516264465, 0.11464094032003082]
  - [-0.04217265516264465, -0.11464094032003082]
  - [0.003011340781341618, 0.0]
  - [1.0601298291747343e-06, 0.0]
  arclength: 8.56308183514969
  newton_iterations: 8
- parameter: 9.388491801148222
  frequency_hz: 9.38849180115
  initial_state: [0.8797405798864544, -1.123644718302727, 39.61482128527995, 9.108361253767395]
  metrics:
    stroke_amplitude_deg: 63.64256090214376
    mean_lift_N: 0.02546796811938374
    mean_lift_gf: 2.5970100002940595
    mean_drag_N: 0.016352640536538645
    lift_to_drag: 1.5574223662825362
    lift_coefficient: 1.3533804926429758
    aero_power_W: 0.07727216320131071
    damping_power_W: 0.0015442472126752018
    input_power_W: 0.07882637748218743
    rotation_amplitude_deg: 67.58846811982977
    alpha_midstroke_deg: 24.878726773188166
    flip_phase_deg: -17.18998793718028
    flip_duration: 0.16075
    floquet_multipliers:
    - [-0.05098612464465975, 0.04148946665695292]
    - [-0.05098612464465975, -0.04148946665695292]
    - [0.0002637676252907898, 0.0]
    - [4.1813984226206694e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012644331148889044}
  stable: true
  collocation_multipliers:
  - [-0.05098612464465975, 0.04148946665695292]
  - [-0.05098612464465975, -0.04148946665695292]
  - [0.0002637676252907898, 0.0]
  - [4.1813984226206694e-05, 0.0]
  arclength: 8.607325828014007
  newton_iterations: 4
- parameter: 9.403827467562584
  frequency_hz: 9.40382746756
  initial_state: [0.8782994619682534, -1.1229515088949547, 39.928063620713544, 9.053736799754866]
  metrics:
    stroke_amplitude_deg: 63.74998110536924
    mean_lift_N: 0.02563840737526545
    mean_lift_gf: 2.6143899675491067
    mean_drag_N: 0.01645755078404884
    lift_to_drag: 1.5578507222420346
    lift_coefficient: 1.3534249840637254
    aero_power_W: 0.07808648507541666
    damping_power_W: 0.0015529399382346754
    input_power_W: 0.07962340022970431
    rotation_amplitude_deg: 67.60491258262455
    alpha_midstroke_deg: 24.88342619251114
    flip_phase_deg: -17.21379873912001
    flip_duration: 0.16075
    floquet_multipliers:
    - [-0.05296903426403876, 0.06513173832790807]
    - [-0.05296903426403876, -0.06513173832790807]
    - [0.00014848241772980243, 0.0]
    - [4.3700553270447955e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00020125721710946613}
  stable: true
  collocation_multipliers:
  - [-0.05296903426403876, 0.06513173832790807]
  - [-0.05296903426403876, -0.06513173832790807]
  - [0.00014848241772980243, 0.0]
  - [4.3700553270447955e-05, 0.0]
  arclength: 8.66484301873762
  newton_iterations: 5
- parameter: 9.422413527312141
  frequency_hz: 9.42241352731
  initial_state: [0.8770152651883728, -1.1214606954043511, 40.27243007723152, 8.852604524129752]
  metrics:
    stroke_amplitude_deg: 63.8805409902038
    mean_lift_N: 0.025836732242885522
    mean_lift_gf: 2.6346134758439956
    mean_drag_N: 0.016564398814320057
    lift_to_drag: 1.5597748238559348
    lift_coefficient: 1.3529715480539726
    aero_power_W: 0.07897036729479787
    damping_power_W: 0.0015613873976914544
    input_power_W: 0.08051688985846125
    rotation_amplitude_deg: 67.61627916560138
    alpha_midstroke_deg: 24.83052652760807
    flip_phase_deg: -17.25393554382295
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [0.09131182044478892, 0.17536247470720556]
    - [0.09131182044478892, -0.17536247470720556]
    - [0.001995927385437245, 0.0]
    - [5.600529844836551e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018461758836185325}
  stable: true
  collocation_multipliers:
  - [0.09131182044478892, 0.17536247470720556]
  - [0.09131182044478892, -0.17536247470720556]
  - [0.001995927385437245, 0.0]
  - [5.600529844836551e-07, 0.0]
  arclength: 8.739615366678317
  newton_iterations: 4
- parameter: 9.448172636321388
  frequency_hz: 9.44817263632
  initial_state: [0.8756310055109544, -1.119408240547398, 40.73051999168773, 8.26532660775177]
  metrics:
    stroke_amplitude_deg: 64.07285600948515
    mean_lift_N: 0.026107656356623564
    mean_lift_gf: 2.6622400469705316
    mean_drag_N: 0.016694608333794814
    lift_to_drag: 1.5638376076049632
    lift_coefficient: 1.351564116675487
    aero_power_W: 0.08013737237691138
    damping_power_W: 0.0015727992990642707
    input_power_W: 0.08172310101670616
    rotation_amplitude_deg: 67.63365259142832
    alpha_midstroke_deg: 24.83498218675955
    flip_phase_deg: -17.336605377292525
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [-0.02312786336676366, 0.13571931938074977]
    - [-0.02312786336676366, -0.13571931938074977]
    - [0.0027541412072076502, 0.0]
    - [8.449972825828641e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00015820913021726167}
  stable: true
  collocation_multipliers:
  - [-0.02312786336676366, 0.13571931938074977]
  - [-0.02312786336676366, -0.13571931938074977]
  - [0.0027541412072076502, 0.0]
  - [8.449972825828641e-07, 0.0]
  arclength: 8.836819419001223
  newton_iterations: 6
- parameter: 9.467855241135291
  frequency_hz: 9.46785524114
  initial_state: [0.8741057095839047, -1.1188352178621255, 41.11763115592303, 7.847314520262588]
  metrics:
    stroke_amplitude_deg: 64.22593690430803
    mean_lift_N: 0.026323532759336916
    mean_lift_gf: 2.684253313755147
    mean_drag_N: 0.016810618323793484
    lift_to_drag: 1.5658872417607033
    lift_coefficient: 1.3506182996524905
    aero_power_W: 0.0811410891104168
    damping_power_W: 0.001584255022831677
    input_power_W: 0.08273275975505906
    rotation_amplitude_deg: 67.64842216140315
    alpha_midstroke_deg: 24.825585216746628
    flip_phase_deg: -17.403142769661365
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [0.09596813241326421, 0.15739674680187535]
    - [0.09596813241326421, -0.15739674680187535]
    - [0.016062979343291203, 0.0]
    - [7.515269177193142e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.963343943242683e-05}
  stable: true
  collocation_multipliers:
  - [0.09596813241326421, 0.15739674680187535]
  - [0.09596813241326421, -0.15739674680187535]
  - [0.016062979343291203, 0.0]
  - [7.515269177193142e-08, 0.0]
  arclength: 8.93402347132413
  newton_iterations: 4
- parameter: 9.494598434419553
  frequency_hz: 9.49459843442
  initial_state: [0.8720793064709307, -1.118174301649703, 41.64743417989091, 7.1338773093744585]
  metrics:
    stroke_amplitude_deg: 64.44288113571983
    mean_lift_N: 0.026618435796813222
    mean_lift_gf: 2.71432505461225
    mean_drag_N: 0.016964840053152137
    lift_to_drag: 1.569035470621334
    lift_coefficient: 1.3489380399961044
    aero_power_W: 0.08251781912725131
    damping_power_W: 0.001600590777680877
    input_power_W: 0.08412310721494198
    rotation_amplitude_deg: 67.67283202059922
    alpha_midstroke_deg: 24.863911718762406
    flip_phase_deg: -17.508415368601923
    flip_duration: 0.16100000000000003
    floquet_multipliers:
    - [0.16663436404613724, 0.12234496283236466]
    - [0.16663436404613724, -0.12234496283236466]
    - [0.02952690907601299, 0.0]
    - [3.087427210864959e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.583852243821097e-05}
  stable: true
  collocation_multipliers:
  - [0.16663436404613724, 0.12234496283236466]
  - [0.16663436404613724, -0.12234496283236466]
  - [0.02952690907601299, 0.0]
  - [3.087427210864959e-08, 0.0]
  arclength: 9.060388739343907
  newton_iterations: 6
- parameter: 9.508909830509653
  frequency_hz: 9.50890983051
  initial_state: [0.8710366461400149, -1.1179157741833428, 41.929712922337615, 6.696620966288333]
  metrics:
    stroke_amplitude_deg: 64.5622261938583
    mean_lift_N: 0.026776503896227637
    mean_lift_gf: 2.730443514984999
    mean_drag_N: 0.01704380451012206
    lift_to_drag: 1.5710403085370686
    lift_coefficient: 1.3478699497572677
    aero_power_W: 0.08325154795825111
    damping_power_W: 0.0016094895693973463
    input_power_W: 0.08486924502458543
    rotation_amplitude_deg: 67.68298357517257
    alpha_midstroke_deg: 24.80330732999501
    flip_phase_deg: -17.570625009790668
    flip_duration: 0.16050000000000003
    floquet_multipliers:
    - [-0.05146406790893866, 0.12642023605386932]
    - [-0.05146406790893866, -0.12642023605386932]
    - [3.9659804872583344e-05, 2.4771306510893303e-05]
    - [3.9659804872583344e-05, -2.4771306510893303e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.670755212433453e-05}
  stable: true
  collocation_multipliers:
  - [-0.05146406790893866, 0.12642023605386932]
  - [-0.05146406790893866, -0.12642023605386932]
  - [3.9659804872583344e-05, 2.4771306510893303e-05]
  - [3.9659804872583344e-05, -2.4771306510893303e-05]
  arclength: 9.123571373353796
  newton_iterations: 5
- parameter: 9.526200733056053
  frequency_hz: 9.52620073306
  initial_state: [0.8696055544318745, -1.1178540832365453, 42.277024590285954, 6.274184462473883]
  metrics:
    stroke_amplitude_deg: 64.70366542658637
    mean_lift_N: 0.026969112048921946
    mean_lift_gf: 2.75008408059041
    mean_drag_N: 0.017143936520429972
    lift_to_drag: 1.5730991547235125
    lift_coefficient: 1.3467345248566973
    aero_power_W: 0.08416287619460722
    damping_power_W: 0.0016206074340705267
    input_power_W: 0.08578846820128738
    rotation_amplitude_deg: 67.7009783333656
    alpha_midstroke_deg: 24.865776372000497
    flip_phase_deg: -17.640154504307322
    flip_duration: 0.16025
    floquet_multipliers:
    - [-0.057670531620594656, 0.12545419489715529]
    - [-0.057670531620594656, -0.12545419489715529]
    - [1.7161450453899992e-06, 4.4308806300572956e-05]
    - [1.7161450453899992e-06, -4.4308806300572956e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.810306110074499e-05}
  stable: true
  collocation_multipliers:
  - [-0.057670531620594656, 0.12545419489715529]
  - [-0.057670531620594656, -0.12545419489715529]
  - [1.7161450453899992e-06, 4.4308806300572956e-05]
  - [1.7161450453899992e-06, -4.4308806300572956e-05]
  arclength: 9.205708797566652
  newton_iterations: 4
- parameter: 9.5481073192663
  frequency_hz: 9.54810731927
  initial_state: [0.8674929642756245, -1.1179315013886182, 42.74100082250863, 5.740593408605315]
  metrics:
    stroke_amplitude_deg: 64.88729531191471
    mean_lift_N: 0.02721914597350774
    mean_lift_gf: 2.7755804452598736
    mean_drag_N: 0.017281655767611117
    lift_to_drag: 1.5750311393495777
    lift_coefficient: 1.3453433566271016
    aero_power_W: 0.0853942998486114
    damping_power_W: 0.0016364653631717827
    input_power_W: 0.08701287025630061
    rotation_amplitude_deg: 67.7244063165638
    alpha_midstroke_deg: 24.85135432817158
    flip_phase_deg: -17.73119622156058
    flip_duration: 0.1595
    floquet_multipliers:
    - [0.10523718235161825, 0.14559464272050404]
    - [0.10523718235161825, -0.14559464272050404]
    - [0.03139427821702198, 0.0]
    - [3.747103122947463e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00020565871956478176}
  stable: true
  collocation_multipliers:
  - [0.10523718235161825, 0.14559464272050404]
  - [0.10523718235161825, -0.14559464272050404]
  - [0.03139427821702198, 0.0]
  - [3.747103122947463e-08, 0.0]
  arclength: 9.312487449043365
  newton_iterations: 4
- parameter: 9.563628073227552
  frequency_hz: 9.56362807323
  initial_state: [0.8666677391345075, -1.1177797450477358, 43.03646385506558, 5.052104591679944]
  metrics:
    stroke_amplitude_deg: 65.02948195425564
    mean_lift_N: 0.027389958482113827
    mean_lift_gf: 2.7929984737003797
    mean_drag_N: 0.017354925370796262
    lift_to_drag: 1.5782239276121501
    lift_coefficient: 1.3435010189632313
    aero_power_W: 0.08615988646168854
    damping_power_W: 0.0016461669901464923
    input_power_W: 0.08781366174502143
    rotation_amplitude_deg: 67.73570257509468
    alpha_midstroke_deg: 24.82342463503349
    flip_phase_deg: -17.81732366710768
    flip_duration: 0.1585
    floquet_multipliers:
    - [0.13352909026212129, 0.13861059277521104]
    - [0.13352909026212129, -0.13861059277521104]
    - [0.021470614708721584, 0.0]
    - [4.654337210425081e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.664133843426836e-05}
  stable: true
  collocation_multipliers:
  - [0.13352909026212129, 0.13861059277521104]
  - [0.13352909026212129, -0.13861059277521104]
  - [0.021470614708721584, 0.0]
  - [4.654337210425081e-08, 0.0]
  arclength: 9.381893572503229
  newton_iterations: 5
- parameter: 9.58091097652686
  frequency_hz: 9.58091097653
  initial_state: [0.865090558620976, -1.1179427115101763, 43.39281095584219, 4.6188732814944204]
  metrics:
    stroke_amplitude_deg: 65.17544562435273
    mean_lift_N: 0.027585893049169502
    mean_lift_gf: 2.812978239171328
    mean_drag_N: 0.017455969891596
    lift_to_drag: 1.5803128225175531
    lift_coefficient: 1.3422023383803325
    aero_power_W: 0.08710740332065198
    damping_power_W: 0.0016582287526768062
    input_power_W: 0.08876819291279388
    rotation_amplitude_deg: 67.75423002469765
    alpha_midstroke_deg: 24.82086949741231
    flip_phase_deg: -17.892266759170003
    flip_duration: 0.158
    floquet_multipliers:
    - [0.16440933972898608, 0.09306562576886812]
    - [0.16440933972898608, -0.09306562576886812]
    - [0.12415163745637917, 0.0]
    - [8.172413123992153e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8848615490127315e-05}
  stable: true
  collocation_multipliers:
  - [0.16440933972898608, 0.09306562576886812]
  - [0.16440933972898608, -0.09306562576886812]
  - [0.12415163745637917, 0.0]
  - [8.172413123992153e-09, 0.0]
  arclength: 9.47212153300105
  newton_iterations: 6
- parameter: 9.598841157288454
  frequency_hz: 9.59884115729
  initial_state: [0.863236991393339, -1.1181781902468646, 43.77919788551505, 4.173383475526728]
  metrics:
    stroke_amplitude_deg: 65.32992057056008
    mean_lift_N: 0.027793382037936343
    mean_lift_gf: 2.8341362277573223
    mean_drag_N: 0.017567994976707718
    lift_to_drag: 1.58204633339125
    lift_coefficient: 1.3408867459235343
    aero_power_W: 0.08814469357864634
    damping_power_W: 0.0016719607327711334
    input_power_W: 0.08980110720015799
    rotation_amplitude_deg: 67.7754487260827
    alpha_midstroke_deg: 24.85731798815209
    flip_phase_deg: -17.971672425485963
    flip_duration: 0.15725
    floquet_multipliers:
    - [0.16012472604558683, 0.09392578495392372]
    - [0.16012472604558683, -0.09392578495392372]
    - [0.13273933538811722, 0.0]
    - [7.93767917847113e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00017312828030976632}
  stable: true
  collocation_multipliers:
  - [0.16012472604558683, 0.09392578495392372]
  - [0.16012472604558683, -0.09392578495392372]
  - [0.13273933538811722, 0.0]
  - [7.93767917847113e-09, 0.0]
  arclength: 9.562349493498873
  newton_iterations: 7
- parameter: 9.613310069383823
  frequency_hz: 9.61331006938
  initial_state: [0.8623935814587812, -1.1182986233131131, 44.06160237504049, 3.519540808503292]
  metrics:
    stroke_amplitude_deg: 65.46741158032513
    mean_lift_N: 0.027955931749604326
    mean_lift_gf: 2.850711685397595
    mean_drag_N: 0.017636263520925836
    lift_to_drag: 1.5851391490285889
    lift_coefficient: 1.3390299819985247
    aero_power_W: 0.0888837960576016
    damping_power_W: 0.0016816655224221682
    input_power_W: 0.09057535679351039
    rotation_amplitude_deg: 67.78447124199248
    alpha_midstroke_deg: 24.829960076764344
    flip_phase_deg: -18.054762632312805
    flip_duration: 0.15625000000000003
    floquet_multipliers:
    - [0.07780630544445488, 0.1458097656157774]
    - [0.07780630544445488, -0.1458097656157774]
    - [0.07318881622063428, 0.0]
    - [1.7654512546422478e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010924840747994458}
  stable: true
  collocation_multipliers:
  - [0.07780630544445488, 0.1458097656157774]
  - [0.07780630544445488, -0.1458097656157774]
  - [0.07318881622063428, 0.0]
  - [1.7654512546422478e-08, 0.0]
  arclength: 9.616486269797566
  newton_iterations: 6
- parameter: 9.623240854065564
  frequency_hz: 9.62324085407
  initial_state: [0.8615214479912262, -1.1184467827008837, 44.26657255012389, 3.217001809031034]
  metrics:
    stroke_amplitude_deg: 65.55566558372797
    mean_lift_N: 0.02806960261937974
    mean_lift_gf: 2.8623028882829242
    mean_drag_N: 0.017691829853095933
    lift_to_drag: 1.5865856077328133
    lift_coefficient: 1.3380910382842723
    aero_power_W: 0.08943361821929176
    damping_power_W: 0.0016889460414364866
    input_power_W: 0.09113244245129926
    rotation_amplitude_deg: 67.79663922405554
    alpha_midstroke_deg: 24.83002750096881
    flip_phase_deg: -18.102679367469573
    flip_duration: 0.15575
    floquet_multipliers:
    - [0.06536755674535967, 0.15304354712082233]
    - [0.06536755674535967, -0.15304354712082233]
    - [0.026175032215817295, 0.0]
    - [4.723798032239666e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010839378716630316}
  stable: true
  collocation_multipliers:
  - [0.06536755674535967, 0.15304354712082233]
  - [0.06536755674535967, -0.15304354712082233]
  - [0.026175032215817295, 0.0]
  - [4.723798032239666e-08, 0.0]
  arclength: 9.670623046096258
  newton_iterations: 4
- parameter: 9.633911300232631
  frequency_hz: 9.63391130023
  initial_state: [0.8600505019657742, -1.118653341193637, 44.510178600664304, 3.116420007679688]
  metrics:
    stroke_amplitude_deg: 65.64147033492787
    mean_lift_N: 0.028195763010436088
    mean_lift_gf: 2.8751676679025038
    mean_drag_N: 0.017767484611096264
    lift_to_drag: 1.5869304872129784
    lift_coefficient: 1.3376254863562342
    aero_power_W: 0.09010190031969738
    damping_power_W: 0.001697746743181441
    input_power_W: 0.09178355115967866
    rotation_amplitude_deg: 67.80708683432425
    alpha_midstroke_deg: 24.833725930202228
    flip_phase_deg: -18.14103265182055
    flip_duration: 0.1555
    floquet_multipliers:
    - [0.026966980034247526, 0.15928660346908174]
    - [0.026966980034247526, -0.15928660346908174]
    - [0.015205607186927188, 0.0]
    - [8.7104258156583e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001753680588382639}
  stable: true
  collocation_multipliers:
  - [0.026966980034247526, 0.15928660346908174]
  - [0.026966980034247526, -0.15928660346908174]
  - [0.015205607186927188, 0.0]
  - [8.7104258156583e-08, 0.0]
  arclength: 9.74100085528456
  newton_iterations: 3
- parameter: 9.650051118116265
  frequency_hz: 9.65005111812
  initial_state: [0.858655757704122, -1.1189360326053286, 44.85014973291827, 2.514109726443544]
  metrics:
    stroke_amplitude_deg: 65.79331725156369
    mean_lift_N: 0.028383162417755504
    mean_lift_gf: 2.89427708929711
    mean_drag_N: 0.017857246366384368
    lift_to_drag: 1.589447882131805
    lift_coefficient: 1.335828048793383
    aero_power_W: 0.09101456674459928
    damping_power_W: 0.00171024235194103
    input_power_W: 0.09271208153194112
    rotation_amplitude_deg: 67.82572372354339
    alpha_midstroke_deg: 24.794395647701347
    flip_phase_deg: -18.22707646738788
    flip_duration: 0.1545
    floquet_multipliers:
    - [0.05260079485685633, 0.15338612754687686]
    - [0.05260079485685633, -0.15338612754687686]
    - [0.021441093961885822, 0.0]
    - [6.043647870706488e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013728053980541243}
  stable: true
  collocation_multipliers:
  - [0.05260079485685633, 0.15338612754687686]
  - [0.05260079485685633, -0.15338612754687686]
  - [0.021441093961885822, 0.0]
  - [6.043647870706488e-08, 0.0]
  arclength: 9.83249200722935
  newton_iterations: 4
- parameter: 9.671555074895178
  frequency_hz: 9.6715550749
  initial_state: [0.8567956068432463, -1.119361428051427, 45.29497018571348, 1.7851362190772626]
  metrics:
    stroke_amplitude_deg: 65.99136815257002
    mean_lift_N: 0.028631351306508727
    mean_lift_gf: 2.919585312671374
    mean_drag_N: 0.017972977148329322
    lift_to_drag: 1.593022183816116
    lift_coefficient: 1.3334831542872632
    aero_power_W: 0.0922101453006745
    damping_power_W: 0.001726140596019716
    input_power_W: 0.09393665948439293
    rotation_amplitude_deg: 67.84287590129246
    alpha_midstroke_deg: 24.78999508769245
    flip_phase_deg: -18.336248029397996
    flip_duration: 0.15325
    floquet_multipliers:
    - [-0.045850463037669015, 0.13919456520940526]
    - [-0.045850463037669015, -0.13919456520940526]
    - [-3.0164295841169533e-05, 2.094764135134754e-05]
    - [-3.0164295841169533e-05, -2.094764135134754e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.977017074723003e-06}
  stable: true
  collocation_multipliers:
  - [-0.045850463037669015, 0.13919456520940526]
  - [-0.045850463037669015, -0.13919456520940526]
  - [-3.0164295841169533e-05, 2.094764135134754e-05]
  - [-3.0164295841169533e-05, -2.094764135134754e-05]
  arclength: 9.951430504757578
  newton_iterations: 4
- parameter: 9.687176821089729
  frequency_hz: 9.68717682109
  initial_state: [0.8551377458176668, -1.1196797779892587, 45.63018770087369, 1.3749786571292855]
  metrics:
    stroke_amplitude_deg: 66.1304410378382
    mean_lift_N: 0.028813845120488353
    mean_lift_gf: 2.938194502759694
    mean_drag_N: 0.018065013499187037
    lift_to_drag: 1.5950082252518127
    lift_coefficient: 1.3320376376328646
    aero_power_W: 0.09312345043184528
    damping_power_W: 0.0017383089626066574
    input_power_W: 0.09485718317652661
    rotation_amplitude_deg: 67.85745017760283
    alpha_midstroke_deg: 24.78716859712307
    flip_phase_deg: -18.408591047644787
    flip_duration: 0.15225
    floquet_multipliers:
    - [0.02809511606374982, 0.15922765327653574]
    - [0.02809511606374982, -0.15922765327653574]
    - [0.005926126721090139, 0.0]
    - [2.038374645120159e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.824324075498828e-05}
  stable: true
  collocation_multipliers:
  - [0.02809511606374982, 0.15922765327653574]
  - [0.02809511606374982, -0.15922765327653574]
  - [0.005926126721090139, 0.0]
  - [2.038374645120159e-07, 0.0]
  arclength: 10.028740528150927
  newton_iterations: 4
- parameter: 9.704838590181003
  frequency_hz: 9.70483859018
  initial_state: [0.8533327638895011, -1.1200656527282327, 46.00745191836673, 0.8594450010951954]
  metrics:
    stroke_amplitude_deg: 66.29115327212455
    mean_lift_N: 0.029021123816349425
    mean_lift_gf: 2.9593310474371397
    mean_drag_N: 0.018166483310920592
    lift_to_drag: 1.597509177734123
    lift_coefficient: 1.3302676041117687
    aero_power_W: 0.09415243074027864
    damping_power_W: 0.0017521350704267434
    input_power_W: 0.09589919641888126
    rotation_amplitude_deg: 67.87502806090033
    alpha_midstroke_deg: 24.786861005177578
    flip_phase_deg: -18.492499226732498
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [-0.0010731775811371816, 0.14667286749077654]
    - [-0.0010731775811371816, -0.14667286749077654]
    - [0.002266810116778976, 0.0]
    - [6.088981335851857e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.5989956377468805e-05}
  stable: true
  collocation_multipliers:
  - [-0.0010731775811371816, 0.14667286749077654]
  - [-0.0010731775811371816, -0.14667286749077654]
  - [0.002266810116778976, 0.0]
  - [6.088981335851857e-07, 0.0]
  arclength: 10.12924355856228
  newton_iterations: 4
- parameter: 9.729323192486337
  frequency_hz: 9.72932319249
  initial_state: [0.8510146367478177, -1.120669943234995, 46.52421004241157, 0.034934725498285545]
  metrics:
    stroke_amplitude_deg: 66.51995201369061
    mean_lift_N: 0.029309224050372003
    mean_lift_gf: 2.9887090953966955
    mean_drag_N: 0.018300115224731288
    lift_to_drag: 1.601586858358285
    lift_coefficient: 1.327540493467926
    aero_power_W: 0.09555795334303857
    damping_power_W: 0.0017709533420279086
    input_power_W: 0.09733718523390841
    rotation_amplitude_deg: 67.8971399153729
    alpha_midstroke_deg: 24.8122826127747
    flip_phase_deg: -18.61052934698524
    flip_duration: 0.14975000000000002
    floquet_multipliers:
    - [0.09890558906410185, 0.1471213299609856]
    - [0.09890558906410185, -0.1471213299609856]
    - [0.016231482930576354, 0.0]
    - [5.840358003692371e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.505021818783605e-05}
  stable: true
  collocation_multipliers:
  - [0.09890558906410185, 0.1471213299609856]
  - [0.09890558906410185, -0.1471213299609856]
  - [0.016231482930576354, 0.0]
  - [5.840358003692371e-08, 0.0]
  arclength: 10.25989749809704
  newton_iterations: 4
- parameter: 9.76005083743739
  frequency_hz: 9.76005083744
  initial_state: [0.8476408555293379, -1.1214791771628458, 47.19593257602364, -0.9315489591794004]
  metrics:
    stroke_amplitude_deg: 66.80349019787185
    mean_lift_N: 0.02967757994219932
    mean_lift_gf: 3.0262709429009216
    mean_drag_N: 0.018481988552442555
    lift_to_drag: 1.6057568620383749
    lift_coefficient: 1.3244592136851865
    aero_power_W: 0.09740483472508968
    damping_power_W: 0.0017957729222105466
    input_power_W: 0.0992009406399362
    rotation_amplitude_deg: 67.93519394185769
    alpha_midstroke_deg: 24.76845301200918
    flip_phase_deg: -18.74069169174978
    flip_duration: 0.14825
    floquet_multipliers:
    - [-0.0650234457874113, 0.10112177361940179]
    - [-0.0650234457874113, -0.10112177361940179]
    - [0.0019268291101586959, 0.0]
    - [1.0256419881646546e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.3567487750565284e-06}
  stable: true
  collocation_multipliers:
  - [-0.0650234457874113, 0.10112177361940179]
  - [-0.0650234457874113, -0.10112177361940179]
  - [0.0019268291101586959, 0.0]
  - [1.0256419881646546e-06, 0.0]
  arclength: 10.429747619492227
  newton_iterations: 5
- parameter: 9.775836737139487
  frequency_hz: 9.77583673714
  initial_state: [0.8456192639831902, -1.1217924708768883, 47.544072923388654, -1.2660578651561731]
  metrics:
    stroke_amplitude_deg: 66.93723636903353
    mean_lift_N: 0.029867107042541672
    mean_lift_gf: 3.0455973286027005
    mean_drag_N: 0.018581687603617388
    lift_to_drag: 1.607340930472176
    lift_coefficient: 1.32331213251157
    aero_power_W: 0.0983676533507093
    damping_power_W: 0.0018079174527994104
    input_power_W: 0.10016465092200437
    rotation_amplitude_deg: 67.94790110508991
    alpha_midstroke_deg: 24.777689711221853
    flip_phase_deg: -18.789379504011166
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [0.09653784776129354, 0.14159833963362442]
    - [0.09653784776129354, -0.14159833963362442]
    - [0.0010581114774045653, 0.0]
    - [9.234769067920599e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010901931373811832}
  stable: true
  collocation_multipliers:
  - [0.09653784776129354, 0.14159833963362442]
  - [0.09653784776129354, -0.14159833963362442]
  - [0.0010581114774045653, 0.0]
  - [9.234769067920599e-07, 0.0]
  arclength: 10.484948908945663
  newton_iterations: 6
- parameter: 9.786346937129608
  frequency_hz: 9.78634693713
  initial_state: [0.8443712367197479, -1.1220553568559717, 47.772097736021344, -1.5677271111210225]
  metrics:
    stroke_amplitude_deg: 67.02615911750895
    mean_lift_N: 0.029994332255232264
    mean_lift_gf: 3.0585706898107166
    mean_drag_N: 0.01864662376645804
    lift_to_drag: 1.6085663887950983
    lift_coefficient: 1.322579804585284
    aero_power_W: 0.09899150975845958
    damping_power_W: 0.0018154583484100277
    input_power_W: 0.10079262805605366
    rotation_amplitude_deg: 67.95941268126221
    alpha_midstroke_deg: 24.78861405204633
    flip_phase_deg: -18.81231739190973
    flip_duration: 0.14725000000000002
    floquet_multipliers:
    - [0.35861167882523803, 0.0]
    - [0.16042063787057625, 0.0]
    - [0.0031501890140574335, 0.0]
    - [1.5569604280179463e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014227281392022075}
  stable: true
  collocation_multipliers:
  - [0.35861167882523803, 0.0]
  - [0.16042063787057625, 0.0]
  - [0.0031501890140574335, 0.0]
  - [1.5569604280179463e-07, 0.0]
  arclength: 10.540150198399099
  newton_iterations: 3
- parameter: 9.798746948159195
  frequency_hz: 9.79874694816
  initial_state: [0.8430360704568557, -1.1226146869683804, 48.046137861751156, -2.2366065433440174]
  metrics:
    stroke_amplitude_deg: 67.12741020598763
    mean_lift_N: 0.03015222661509261
    mean_lift_gf: 3.074671433679453
    mean_drag_N: 0.018728952723836206
    lift_to_drag: 1.609925929105373
    lift_coefficient: 1.3221815439374127
    aero_power_W: 0.09969650669225956
    damping_power_W: 0.001822076120328569
    input_power_W: 0.1015085564319467
    rotation_amplitude_deg: 67.96508245724908
    alpha_midstroke_deg: 24.75193906483774
    flip_phase_deg: -18.78719299356501
    flip_duration: 0.14700000000000002
    floquet_multipliers:
    - [0.18222632600697655, 0.12879951883500657]
    - [0.18222632600697655, -0.12879951883500657]
    - [0.07427315335275951, 0.0]
    - [7.304286599511941e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.877374867556097e-05}
  stable: true
  collocation_multipliers:
  - [0.18222632600697655, 0.12879951883500657]
  - [0.18222632600697655, -0.12879951883500657]
  - [0.07427315335275951, 0.0]
  - [7.304286599511941e-09, 0.0]
  arclength: 10.576031036543831
  newton_iterations: 6
- parameter: 9.801022177059242
  frequency_hz: 9.80102217706
  initial_state: [0.8427585097388253, -1.1227233949705286, 48.0958659265683, -2.3631960158155727]
  metrics:
    stroke_amplitude_deg: 67.14069279672947
    mean_lift_N: 0.030181863095684762
    mean_lift_gf: 3.0776935136549954
    mean_drag_N: 0.01874649733830248
    lift_to_drag: 1.610000127011341
    lift_coefficient: 1.3223433506441318
    aero_power_W: 0.09981792210535535
    damping_power_W: 0.0018226326596795038
    input_power_W: 0.10162949377078839
    rotation_amplitude_deg: 67.96647130438869
    alpha_midstroke_deg: 24.755936341369836
    flip_phase_deg: -18.768316955040177
    flip_duration: 0.14700000000000002
    floquet_multipliers:
    - [0.3313757423094507, 0.0]
    - [0.0815206931198291, 0.10906208906133293]
    - [0.0815206931198291, -0.10906208906133293]
    - [4.442183776597489e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010883645914256351}
  stable: true
  collocation_multipliers:
  - [0.3313757423094507, 0.0]
  - [0.0815206931198291, 0.10906208906133293]
  - [0.0815206931198291, -0.10906208906133293]
  - [4.442183776597489e-09, 0.0]
  arclength: 10.580516141311923
  newton_iterations: 4
- parameter: 9.80215157871793
  frequency_hz: 9.80215157872
  initial_state: [0.8426291765823624, -1.122797814597183, 48.12042354672203, -2.449703376409687]
  metrics:
    stroke_amplitude_deg: 67.14586833564988
    mean_lift_N: 0.030197080911035692
    mean_lift_gf: 3.0792452989589405
    mean_drag_N: 0.018755883074598523
    lift_to_drag: 1.6100058200902425
    lift_coefficient: 1.3225013273111041
    aero_power_W: 0.09987282420783467
    damping_power_W: 0.0018225788565556743
    input_power_W: 0.1016845161866618
    rotation_amplitude_deg: 67.9662414904207
    alpha_midstroke_deg: 24.752192539129123
    flip_phase_deg: -18.752586376131404
    flip_duration: 0.14725000000000002
    floquet_multipliers:
    - [0.4367147007756631, 0.0]
    - [0.08091383783306469, 0.1133649267744492]
    - [0.08091383783306469, -0.1133649267744492]
    - [3.1715363943197785e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001070652458881222}
  stable: true
  collocation_multipliers:
  - [0.4367147007756631, 0.0]
  - [0.08091383783306469, 0.1133649267744492]
  - [0.08091383783306469, -0.1133649267744492]
  - [3.1715363943197785e-09, 0.0]
  arclength: 10.581973800361553
  newton_iterations: 3
- parameter: 9.802768600582692
  frequency_hz: 9.80276860058
  initial_state: [0.8425614254413036, -1.1228494732497232, 48.13384769651083, -2.5092920648061754]
  metrics:
    stroke_amplitude_deg: 67.1478830310395
    mean_lift_N: 0.030205701765240362
    mean_lift_gf: 3.0801243814391626
    mean_drag_N: 0.018761431571482398
    lift_to_drag: 1.6099891764737928
    lift_coefficient: 1.3226329832662496
    aero_power_W: 0.09990010209673361
    damping_power_W: 0.0018223734166986244
    input_power_W: 0.10171200941527189
    rotation_amplitude_deg: 67.96564739396806
    alpha_midstroke_deg: 24.834891384944044
    flip_phase_deg: -18.74054129585865
    flip_duration: 0.14725000000000002
    floquet_multipliers:
    - [0.5393843451565761, 0.0]
    - [0.09173017237787345, 0.10528223090851332]
    - [0.09173017237787345, -0.10528223090851332]
    - [2.5687898132140264e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010289933529493626}
  stable: true
  collocation_multipliers:
  - [0.5393843451565761, 0.0]
  - [0.09173017237787345, 0.10528223090851332]
  - [0.09173017237787345, -0.10528223090851332]
  - [2.5687898132140264e-09, 0.0]
  arclength: 10.583868757126071
  newton_iterations: 3
- parameter: 9.803173458105993
  frequency_hz: 9.80317345811
  initial_state: [0.8425245111671786, -1.122894426685197, 48.14242194686575, -2.5609602652178247]
  metrics:
    stroke_amplitude_deg: 67.14851778880976
    mean_lift_N: 0.030211526379524484
    mean_lift_gf: 3.0807183268011484
    mean_drag_N: 0.018765263975248435
    lift_to_drag: 1.6099707640336838
    lift_coefficient: 1.3227537556308828
    aero_power_W: 0.09991481769417651
    damping_power_W: 0.00182206768655773
    input_power_W: 0.10172716601500933
    rotation_amplitude_deg: 67.96470911469656
    alpha_midstroke_deg: 24.82836354161425
    flip_phase_deg: -18.729571255144567
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [0.5834163981735591, 0.0]
    - [0.10920269719772926, 0.09030472652760789]
    - [0.10920269719772926, -0.09030472652760789]
    - [2.3000440424502633e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.554346302611135e-05}
  stable: true
  collocation_multipliers:
  - [0.5834163981735591, 0.0]
  - [0.10920269719772926, 0.09030472652760789]
  - [0.10920269719772926, -0.09030472652760789]
  - [2.3000440424502633e-09, 0.0]
  arclength: 10.586332200919946
  newton_iterations: 3
- parameter: 9.803522102535096
  frequency_hz: 9.80352210254
  initial_state: [0.8425029496128085, -1.1229405577053135, 48.14921514782949, -2.6140672775137324]
  metrics:
    stroke_amplitude_deg: 67.14845077566493
    mean_lift_N: 0.030216586498276514
    mean_lift_gf: 3.0812343153142523
    mean_drag_N: 0.018768504086588395
    lift_to_drag: 1.6099624327475675
    lift_coefficient: 1.3228838469138782
    aero_power_W: 0.09992381565824796
    damping_power_W: 0.0018216480122292872
    input_power_W: 0.10173710073085176
    rotation_amplitude_deg: 67.96328838829544
    alpha_midstroke_deg: 24.819668503897155
    flip_phase_deg: -18.717859266553166
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [0.5338490309069847, 0.0]
    - [0.1740904763568217, 0.0]
    - [0.13210204614988819, 0.0]
    - [2.1738781051530856e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.220147385172582e-05}
  stable: true
  collocation_multipliers:
  - [0.5338490309069847, 0.0]
  - [0.1740904763568217, 0.0]
  - [0.13210204614988819, 0.0]
  - [2.1738781051530856e-09, 0.0]
  arclength: 10.589534677851983
  newton_iterations: 3
- parameter: 9.804029119456295
  frequency_hz: 9.80402911946
  initial_state: [0.8424743507678989, -1.1229960188770527, 48.15819052681061, -2.6784983158698292]
  metrics:
    stroke_amplitude_deg: 67.1483178458085
    mean_lift_N: 0.030223540282226742
    mean_lift_gf: 3.081943403937812
    mean_drag_N: 0.01877265621022803
    lift_to_drag: 1.6099767632115827
    lift_coefficient: 1.3230566680697105
    aero_power_W: 0.09993579888114817
    damping_power_W: 0.0018210669800961515
    input_power_W: 0.10175085914067979
    rotation_amplitude_deg: 67.96111132202667
    alpha_midstroke_deg: 24.807917926678705
    flip_phase_deg: -18.70268106873729
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [0.2456287224049328, 0.29012060308547594]
    - [0.2456287224049328, -0.29012060308547594]
    - [0.06660340126988812, 0.0]
    - [2.795961950731778e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.903361028367204e-05}
  stable: true
  collocation_multipliers:
  - [0.2456287224049328, 0.29012060308547594]
  - [0.2456287224049328, -0.29012060308547594]
  - [0.06660340126988812, 0.0]
  - [2.795961950731778e-09, 0.0]
  arclength: 10.593697897863631
  newton_iterations: 2
- parameter: 9.805030249698405
  frequency_hz: 9.8050302497
  initial_state: [0.8423884824008279, -1.1230734148480712, 48.17637926666536, -2.768848735111414]
  metrics:
    stroke_amplitude_deg: 67.14867622287147
    mean_lift_N: 0.030236831472922374
    mean_lift_gf: 3.0832987282020237
    mean_drag_N: 0.01878055220394022
    lift_to_drag: 1.6100075836203893
    lift_coefficient: 1.3233540904088799
    aero_power_W: 0.09996615226125716
    damping_power_W: 0.0018202445832945367
    input_power_W: 0.101783642465684
    rotation_amplitude_deg: 67.95920045634378
    alpha_midstroke_deg: 24.79279217259796
    flip_phase_deg: -18.678615565506824
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [0.07404071062984113, 0.34214842968026504]
    - [0.07404071062984113, -0.34214842968026504]
    - [0.0500590625331981, 0.0]
    - [4.371834387374429e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.706111513570434e-05}
  stable: true
  collocation_multipliers:
  - [0.07404071062984113, 0.34214842968026504]
  - [0.07404071062984113, -0.34214842968026504]
  - [0.0500590625331981, 0.0]
  - [4.371834387374429e-09, 0.0]
  arclength: 10.599110083878774
  newton_iterations: 2
- parameter: 9.806536173291384
  frequency_hz: 9.80653617329
  initial_state: [0.8422519712120191, -1.1231697784388828, 48.202838637421706, -2.8821640138479365]
  metrics:
    stroke_amplitude_deg: 67.14885111810938
    mean_lift_N: 0.030255904033446364
    mean_lift_gf: 3.0852435881209552
    mean_drag_N: 0.018792294306446744
    lift_to_drag: 1.6100165067693197
    lift_coefficient: 1.3237752676515626
    aero_power_W: 0.10001305835071109
    damping_power_W: 0.0018191090731535505
    input_power_W: 0.1018326535900177
    rotation_amplitude_deg: 67.95963045215045
    alpha_midstroke_deg: 24.772805437600045
    flip_phase_deg: -18.645172218613318
    flip_duration: 0.148
    floquet_multipliers:
    - [0.02092576094630484, 0.3194398309311954]
    - [0.02092576094630484, -0.3194398309311954]
    - [0.049652380302050506, 0.0]
    - [5.194864517146021e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.774167577095293e-06}
  stable: true
  collocation_multipliers:
  - [0.02092576094630484, 0.3194398309311954]
  - [0.02092576094630484, -0.3194398309311954]
  - [0.049652380302050506, 0.0]
  - [5.194864517146021e-09, 0.0]
  arclength: 10.606145925698458
  newton_iterations: 3
- parameter: 9.808484761978235
  frequency_hz: 9.80848476198
  initial_state: [0.8420232280094763, -1.1233010428291148, 48.2396368054644, -3.030902520602085]
  metrics:
    stroke_amplitude_deg: 67.14686295798569
    mean_lift_N: 0.0302810404541439
    mean_lift_gf: 3.0878067896931065
    mean_drag_N: 0.01881021561432525
    lift_to_drag: 1.6098188917666019
    lift_coefficient: 1.3244271223100315
    aero_power_W: 0.10007908307785424
    damping_power_W: 0.0018175708223455772
    input_power_W: 0.10189752270499422
    rotation_amplitude_deg: 67.95986194973672
    alpha_midstroke_deg: 24.750654104903514
    flip_phase_deg: -18.597216832402097
    flip_duration: 0.1485
    floquet_multipliers:
    - [0.1759858251284809, 0.0]
    - [-0.07691317276607484, 0.056514130407715586]
    - [-0.07691317276607484, -0.056514130407715586]
    - [1.6212559976779382e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.526260220496068e-06}
  stable: true
  collocation_multipliers:
  - [0.1759858251284809, 0.0]
  - [-0.07691317276607484, 0.056514130407715586]
  - [-0.07691317276607484, -0.056514130407715586]
  - [1.6212559976779382e-08, 0.0]
  arclength: 10.615292520064047
  newton_iterations: 3
- parameter: 9.815240579928155
  frequency_hz: 9.81524057993
  initial_state: [0.8408771941305798, -1.1236534474751068, 48.38554328680981, -3.39537669565805]
  metrics:
    stroke_amplitude_deg: 67.14553347096341
    mean_lift_N: 0.030366895139547802
    mean_lift_gf: 3.096561531159754
    mean_drag_N: 0.018875755664304796
    lift_to_drag: 1.6087777188689432
    lift_coefficient: 1.3264070015404084
    aero_power_W: 0.10038543278997554
    damping_power_W: 0.0018148161794041104
    input_power_W: 0.102186836563288
    rotation_amplitude_deg: 67.95730302067645
    alpha_midstroke_deg: 24.756981009994913
    flip_phase_deg: -18.46896290222913
    flip_duration: 0.14950000000000002
    floquet_multipliers:
    - [0.6368045879125623, 0.0]
    - [0.14038595913269716, 0.0]
    - [0.024033663620436, 0.0]
    - [1.1661351871925282e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001312537557940832}
  stable: true
  collocation_multipliers:
  - [0.6368045879125623, 0.0]
  - [0.14038595913269716, 0.0]
  - [0.024033663620436, 0.0]
  - [1.1661351871925282e-08, 0.0]
  arclength: 10.627183092739314
  newton_iterations: 5
- parameter: 9.820115254741948
  frequency_hz: 9.82011525474
  initial_state: [0.8401481007471766, -1.1239318483495795, 48.4863130363996, -3.6746224769615834]
  metrics:
    stroke_amplitude_deg: 67.14729544524802
    mean_lift_N: 0.030425642404527383
    mean_lift_gf: 3.102552085016533
    mean_drag_N: 0.01891721181421896
    lift_to_drag: 1.608357653513094
    lift_coefficient: 1.3275843010981212
    aero_power_W: 0.10059366231055478
    damping_power_W: 0.0018129560551319302
    input_power_W: 0.1023898491403222
    rotation_amplitude_deg: 67.95468595137919
    alpha_midstroke_deg: 24.75699100517948
    flip_phase_deg: -18.39336919626262
    flip_duration: 0.15025
    floquet_multipliers:
    - [0.09529719180956038, 0.0]
    - [0.09132929092496035, 0.0]
    - [0.019060577365228037, 0.0]
    - [1.538436080186431e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00016377820169968064}
  stable: true
  collocation_multipliers:
  - [0.09529719180956038, 0.0]
  - [0.09132929092496035, 0.0]
  - [0.019060577365228037, 0.0]
  - [1.538436080186431e-07, 0.0]
  arclength: 10.634911964978237
  newton_iterations: 4
- parameter: 9.82688512414811
  frequency_hz: 9.82688512415
  initial_state: [0.8392603139244116, -1.1243616455196495, 48.622359626977584, -4.089215813739557]
  metrics:
    stroke_amplitude_deg: 67.15573822285494
    mean_lift_N: 0.030504388732084782
    mean_lift_gf: 3.110581975708808
    mean_drag_N: 0.018967734699710664
    lift_to_drag: 1.6082251895135427
    lift_coefficient: 1.3288528262616675
    aero_power_W: 0.10087437252342066
    damping_power_W: 0.0018108762169383613
    input_power_W: 0.10267180248918883
    rotation_amplitude_deg: 67.95325717411949
    alpha_midstroke_deg: 24.752488525681866
    flip_phase_deg: -18.31190324491939
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.27962940390324964, 0.0]
    - [0.05573611048001753, 0.004047405911967104]
    - [0.05573611048001753, -0.004047405911967104]
    - [2.862014523896547e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013096342758373413}
  stable: true
  collocation_multipliers:
  - [0.27962940390324964, 0.0]
  - [0.05573611048001753, 0.004047405911967104]
  - [0.05573611048001753, -0.004047405911967104]
  - [2.862014523896547e-08, 0.0]
  arclength: 10.644959498888838
  newton_iterations: 4
- parameter: 9.834166950561297
  frequency_hz: 9.83416695056
  initial_state: [0.8384577073936831, -1.1248984484966749, 48.764277953112234, -4.577302383037364]
  metrics:
    stroke_amplitude_deg: 67.17166621853693
    mean_lift_N: 0.03058603339602134
    mean_lift_gf: 3.118907414460732
    mean_drag_N: 0.019014398868039222
    lift_to_drag: 1.6085721987999608
    lift_coefficient: 1.3298061383036894
    aero_power_W: 0.10116482281211933
    damping_power_W: 0.0018090907165645477
    input_power_W: 0.10297356849120645
    rotation_amplitude_deg: 67.95160272091861
    alpha_midstroke_deg: 24.739906727881642
    flip_phase_deg: -18.24813545060725
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.053786616024856994, 0.0]
    - [0.03485334098245467, 0.02899220771205287]
    - [0.03485334098245467, -0.02899220771205287]
    - [2.1987751749247488e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.350738276655713e-06}
  stable: true
  collocation_multipliers:
  - [0.053786616024856994, 0.0]
  - [0.03485334098245467, 0.02899220771205287]
  - [0.03485334098245467, -0.02899220771205287]
  - [2.1987751749247488e-07, 0.0]
  arclength: 10.658021292972618
  newton_iterations: 4
- parameter: 9.839431073381414
  frequency_hz: 9.83943107338
  initial_state: [0.8376072392436695, -1.1250601339917996, 48.87912674324187, -4.727569585338852]
  metrics:
    stroke_amplitude_deg: 67.19332892460126
    mean_lift_N: 0.030646606103517555
    mean_lift_gf: 3.1250841116505184
    mean_drag_N: 0.019052871005538055
    lift_to_drag: 1.608503311370217
    lift_coefficient: 1.330156272496926
    aero_power_W: 0.10145056914422276
    damping_power_W: 0.0018105434875463524
    input_power_W: 0.10325513422451288
    rotation_amplitude_deg: 67.94940014052632
    alpha_midstroke_deg: 24.796171710537223
    flip_phase_deg: -18.230733454756646
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.30896349425683645, 0.037273314351565195]
    - [0.30896349425683645, -0.037273314351565195]
    - [0.05257051835124, 0.0]
    - [4.820989907636172e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.7899370342567264e-05}
  stable: true
  collocation_multipliers:
  - [0.30896349425683645, 0.037273314351565195]
  - [0.30896349425683645, -0.037273314351565195]
  - [0.05257051835124, 0.0]
  - [4.820989907636172e-09, 0.0]
  arclength: 10.675001625281533
  newton_iterations: 5
- parameter: 9.850887303252353
  frequency_hz: 9.85088730325
  initial_state: [0.8364309676293527, -1.1258014354258914, 49.09993375043343, -5.369405232414692]
  metrics:
    stroke_amplitude_deg: 67.23825851876343
    mean_lift_N: 0.03077266443820032
    mean_lift_gf: 3.1379384844162197
    mean_drag_N: 0.019116023436967538
    lift_to_drag: 1.609783778497079
    lift_coefficient: 1.3307425934620487
    aero_power_W: 0.10194277670285884
    damping_power_W: 0.001810781516336603
    input_power_W: 0.10377184109319339
    rotation_amplitude_deg: 67.95321043671312
    alpha_midstroke_deg: 24.805581548986567
    flip_phase_deg: -18.190596005285588
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.007506498637501217, 0.033386337437837595]
    - [0.007506498637501217, -0.033386337437837595]
    - [0.0013780951644951384, 0.0]
    - [1.4953303984957002e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00017618338274952189}
  stable: true
  collocation_multipliers:
  - [0.007506498637501217, 0.033386337437837595]
  - [0.007506498637501217, -0.033386337437837595]
  - [0.0013780951644951384, 0.0]
  - [1.4953303984957002e-05, 0.0]
  arclength: 10.697076057283123
  newton_iterations: 6
- parameter: 9.854747954235895
  frequency_hz: 9.85474795424
  initial_state: [0.8354520504006346, -1.125518622004638, 49.19362973567164, -5.159218360464459]
  metrics:
    stroke_amplitude_deg: 67.26233000369909
    mean_lift_N: 0.030819372420001608
    mean_lift_gf: 3.1427013730480446
    mean_drag_N: 0.019151095963126148
    lift_to_drag: 1.609274606494676
    lift_coefficient: 1.3307654124831487
    aero_power_W: 0.10223661238118463
    damping_power_W: 0.0018147886156423712
    input_power_W: 0.10404509215953898
    rotation_amplitude_deg: 67.95824223534976
    alpha_midstroke_deg: 24.745749731609862
    flip_phase_deg: -18.201288136913686
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.7308554080846237, 0.0]
    - [0.15921703221729208, 0.0]
    - [0.030743727551447175, 0.0]
    - [6.3451428842710944e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.063560670735462e-05}
  stable: true
  collocation_multipliers:
  - [0.7308554080846237, 0.0]
  - [0.15921703221729208, 0.0]
  - [0.030743727551447175, 0.0]
  - [6.3451428842710944e-09, 0.0]
  arclength: 10.719150489284713
  newton_iterations: 5
- parameter: 9.864257695263394
  frequency_hz: 9.86425769526
  initial_state: [0.8342353160354543, -1.1259749691392171, 49.38982701106358, -5.563236297270649]
  metrics:
    stroke_amplitude_deg: 67.30777168062464
    mean_lift_N: 0.03092589917399394
    mean_lift_gf: 3.153564078864234
    mean_drag_N: 0.0192081295191183
    lift_to_drag: 1.6100422033916768
    lift_coefficient: 1.3309926660928975
    aero_power_W: 0.10271121858281154
    damping_power_W: 0.0018171539100048741
    input_power_W: 0.10452907748859146
    rotation_amplitude_deg: 67.9613774754747
    alpha_midstroke_deg: 24.79953407692184
    flip_phase_deg: -18.188618987199156
    flip_duration: 0.15400000000000003
    floquet_multipliers:
    - [0.15954595723536202, 0.16912952729175063]
    - [0.15954595723536202, -0.16912952729175063]
    - [0.014846657887412762, 0.0]
    - [2.8697308721014616e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.744494373995951e-06}
  stable: true
  collocation_multipliers:
  - [0.15954595723536202, 0.16912952729175063]
  - [0.15954595723536202, -0.16912952729175063]
  - [0.014846657887412762, 0.0]
  - [2.8697308721014616e-08, 0.0]
  arclength: 10.74784725088678
  newton_iterations: 6
- parameter: 9.87042575838844
  frequency_hz: 9.87042575839
  initial_state: [0.8333213998755445, -1.126081041480212, 49.51740654176739, -5.6724595945949785]
  metrics:
    stroke_amplitude_deg: 67.33999014985788
    mean_lift_N: 0.030995744635968693
    mean_lift_gf: 3.1606863338620927
    mean_drag_N: 0.019246917313477538
    lift_to_drag: 1.6104264454996182
    lift_coefficient: 1.3310573742134788
    aero_power_W: 0.10304699615973566
    damping_power_W: 0.001819842403202186
    input_power_W: 0.10486456001173597
    rotation_amplitude_deg: 67.96751876152328
    alpha_midstroke_deg: 24.77779749765881
    flip_phase_deg: -18.189864944898634
    flip_duration: 0.15425
    floquet_multipliers:
    - [0.10293592248885636, 0.0]
    - [0.016375690112733113, 0.024742010907655283]
    - [0.016375690112733113, -0.024742010907655283]
    - [2.5924324037611427e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.1728515349887113e-05}
  stable: true
  collocation_multipliers:
  - [0.10293592248885636, 0.0]
  - [0.016375690112733113, 0.024742010907655283]
  - [0.016375690112733113, -0.024742010907655283]
  - [2.5924324037611427e-07, 0.0]
  arclength: 10.776544012488847
  newton_iterations: 5
- parameter: 9.876652824762374
  frequency_hz: 9.87665282476
  initial_state: [0.8327285596262862, -1.1265373884859098, 49.63954300284348, -6.052726799306324]
  metrics:
    stroke_amplitude_deg: 67.37179726350696
    mean_lift_N: 0.03106336885411422
    mean_lift_gf: 3.167582085025388
    mean_drag_N: 0.01927776691253498
    lift_to_drag: 1.6113572176202573
    lift_coefficient: 1.33102214880564
    aero_power_W: 0.10332346080445236
    damping_power_W: 0.0018207020642513937
    input_power_W: 0.10516066958373485
    rotation_amplitude_deg: 67.96607095230647
    alpha_midstroke_deg: 24.785886369950443
    flip_phase_deg: -18.187598481479714
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.1049863288092566, 0.15143684393488127]
    - [0.1049863288092566, -0.15143684393488127]
    - [0.0027247788467062964, 0.0]
    - [2.310822689193986e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.000156966621612801}
  stable: true
  collocation_multipliers:
  - [0.1049863288092566, 0.15143684393488127]
  - [0.1049863288092566, -0.15143684393488127]
  - [0.0027247788467062964, 0.0]
  - [2.310822689193986e-07, 0.0]
  arclength: 10.79519690753019
  newton_iterations: 5
- parameter: 9.878059377566501
  frequency_hz: 9.87805937757
  initial_state: [0.8320267517976435, -1.126062071485061, 49.680442981350176, -5.691703980809463]
  metrics:
    stroke_amplitude_deg: 67.38156024976391
    mean_lift_N: 0.03108296148221394
    mean_lift_gf: 3.169579977078201
    mean_drag_N: 0.019298879781624777
    lift_to_drag: 1.6106096226273845
    lift_coefficient: 1.3310965889467936
    aero_power_W: 0.10349461949159391
    damping_power_W: 0.001824004380471714
    input_power_W: 0.10530553904924816
    rotation_amplitude_deg: 67.97139472502968
    alpha_midstroke_deg: 24.798718402124326
    flip_phase_deg: -18.195783909196738
    flip_duration: 0.15425
    floquet_multipliers:
    - [0.28987866278667784, 0.0]
    - [0.24494749683111736, 0.0]
    - [0.008229375481177454, 0.0]
    - [3.8670212557451967e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012425578877996464}
  stable: true
  collocation_multipliers:
  - [0.28987866278667784, 0.0]
  - [0.24494749683111736, 0.0]
  - [0.008229375481177454, 0.0]
  - [3.8670212557451967e-08, 0.0]
  arclength: 10.819445671083937
  newton_iterations: 3
- parameter: 9.887067995964125
  frequency_hz: 9.88706799596
  initial_state: [0.830900375885284, -1.1265374081488813, 49.86750992284625, -6.101521363278857]
  metrics:
    stroke_amplitude_deg: 67.42994275690029
    mean_lift_N: 0.03118317821159114
    mean_lift_gf: 3.1797992394539563
    mean_drag_N: 0.019350326665388166
    lift_to_drag: 1.6115065523606036
    lift_coefficient: 1.3310437301614169
    aero_power_W: 0.1039519943641743
    damping_power_W: 0.001826870920796238
    input_power_W: 0.1057753635539899
    rotation_amplitude_deg: 67.97527366940056
    alpha_midstroke_deg: 24.766929487754606
    flip_phase_deg: -18.1987114684194
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.18531813596453045, 0.12891716887998528]
    - [0.18531813596453045, -0.12891716887998528]
    - [0.0020835202804470503, 0.0]
    - [2.1462971643636383e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.310535518828813e-05}
  stable: true
  collocation_multipliers:
  - [0.18531813596453045, 0.12891716887998528]
  - [0.18531813596453045, -0.12891716887998528]
  - [0.0020835202804470503, 0.0]
  - [2.1462971643636383e-07, 0.0]
  arclength: 10.850969063703806
  newton_iterations: 5
- parameter: 9.890228043676997
  frequency_hz: 9.89022804368
  initial_state: [0.8302773826629527, -1.1263918488648126, 49.93485639403961, -6.006651522271785]
  metrics:
    stroke_amplitude_deg: 67.44766125544044
    mean_lift_N: 0.031220117959185868
    mean_lift_gf: 3.183566045406522
    mean_drag_N: 0.019373239655086746
    lift_to_drag: 1.611507342861396
    lift_coefficient: 1.3310694309471987
    aero_power_W: 0.1041533244043858
    damping_power_W: 0.001829168372292855
    input_power_W: 0.10596937810694707
    rotation_amplitude_deg: 67.97934636944889
    alpha_midstroke_deg: 24.738243415818683
    flip_phase_deg: -18.203524751367308
    flip_duration: 0.15475
    floquet_multipliers:
    - [-0.015565425148667586, 0.08368484750351413]
    - [-0.015565425148667586, -0.08368484750351413]
    - [0.0005811734299600602, 0.0]
    - [5.406099901129052e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012375905158514905}
  stable: true
  collocation_multipliers:
  - [-0.015565425148667586, 0.08368484750351413]
  - [-0.015565425148667586, -0.08368484750351413]
  - [0.0005811734299600602, 0.0]
  - [5.406099901129052e-06, 0.0]
  arclength: 10.87145926890672
  newton_iterations: 4
- parameter: 9.897573725302621
  frequency_hz: 9.8975737253
  initial_state: [0.8297280274668474, -1.1270068738717978, 50.073518105516676, -6.512362393134121]
  metrics:
    stroke_amplitude_deg: 67.48890863545506
    mean_lift_N: 0.03129859163243644
    mean_lift_gf: 3.1915681330970758
    mean_drag_N: 0.019403733799919064
    lift_to_drag: 1.6130190176370585
    lift_coefficient: 1.330806966317245
    aero_power_W: 0.10446132267827354
    damping_power_W: 0.0018301443273098976
    input_power_W: 0.10630925068348068
    rotation_amplitude_deg: 67.97807435565333
    alpha_midstroke_deg: 24.73058911403136
    flip_phase_deg: -18.210756804691467
    flip_duration: 0.155
    floquet_multipliers:
    - [0.06868555726977343, 0.13745431530699698]
    - [0.06868555726977343, -0.13745431530699698]
    - [-1.2217065895224075e-05, 2.6586957516597446e-05]
    - [-1.2217065895224075e-05, -2.6586957516597446e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00016728250630031693}
  stable: true
  collocation_multipliers:
  - [0.06868555726977343, 0.13745431530699698]
  - [0.06868555726977343, -0.13745431530699698]
  - [-1.2217065895224075e-05, 2.6586957516597446e-05]
  - [-1.2217065895224075e-05, -2.6586957516597446e-05]
  arclength: 10.89809653567051
  newton_iterations: 3
- parameter: 9.900726498105726
  frequency_hz: 9.90072649811
  initial_state: [0.8286423991818708, -1.1265184933299142, 50.15527884889458, -6.152821273616158]
  metrics:
    stroke_amplitude_deg: 67.50621110714118
    mean_lift_N: 0.03133894918508254
    mean_lift_gf: 3.1956834581720095
    mean_drag_N: 0.019439390821734504
    lift_to_drag: 1.6121363818686927
    lift_coefficient: 1.3309918857900471
    aero_power_W: 0.10474641138105756
    damping_power_W: 0.001834510806504438
    input_power_W: 0.10656081811656248
    rotation_amplitude_deg: 67.98836349951706
    alpha_midstroke_deg: 24.776037500375182
    flip_phase_deg: -18.21614261058921
    flip_duration: 0.15475
    floquet_multipliers:
    - [-0.015483093288258072, 0.08735631630398366]
    - [-0.015483093288258072, -0.08735631630398366]
    - [0.0001572470273018762, 0.0]
    - [1.7914257348306244e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001886628814872802}
  stable: true
  collocation_multipliers:
  - [-0.015483093288258072, 0.08735631630398366]
  - [-0.015483093288258072, -0.08735631630398366]
  - [0.0001572470273018762, 0.0]
  - [1.7914257348306244e-05, 0.0]
  arclength: 10.932724982463435
  newton_iterations: 4
- parameter: 9.910326856648021
  frequency_hz: 9.91032685665
  initial_state: [0.8272843183713973, -1.126811437782424, 50.35651411133925, -6.426738369552403]
  metrics:
    stroke_amplitude_deg: 67.56150935763668
    mean_lift_N: 0.031446898479004545
    mean_lift_gf: 3.206691222691189
    mean_drag_N: 0.019495876924503597
    lift_to_drag: 1.6130025133406634
    lift_coefficient: 1.3308090522929528
    aero_power_W: 0.10526750902202284
    damping_power_W: 0.0018388112540687225
    input_power_W: 0.10709073526799479
    rotation_amplitude_deg: 67.99180116796944
    alpha_midstroke_deg: 24.778072409515737
    flip_phase_deg: -18.230398550762782
    flip_duration: 0.155
    floquet_multipliers:
    - [0.015396191685456268, 0.12658492399636506]
    - [0.015396191685456268, -0.12658492399636506]
    - [-3.396170050563627e-05, 1.3979429620149007e-05]
    - [-3.396170050563627e-05, -1.3979429620149007e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001455308720943286}
  stable: true
  collocation_multipliers:
  - [0.015396191685456268, 0.12658492399636506]
  - [0.015396191685456268, -0.12658492399636506]
  - [-3.396170050563627e-05, 1.3979429620149007e-05]
  - [-3.396170050563627e-05, -1.3979429620149007e-05]
  arclength: 10.97774196329424
  newton_iterations: 4
- parameter: 9.921444950486888
  frequency_hz: 9.92144495049
  initial_state: [0.8256210342710062, -1.1269888192798942, 50.58741853817158, -6.616281063532747]
  metrics:
    stroke_amplitude_deg: 67.62593259110584
    mean_lift_N: 0.031572132644497375
    mean_lift_gf: 3.2194615535883684
    mean_drag_N: 0.01956236608039251
    lift_to_drag: 1.6139219823793367
    lift_coefficient: 1.3305772734237338
    aero_power_W: 0.10588754711292574
    damping_power_W: 0.001844489336454948
    input_power_W: 0.10771483999556528
    rotation_amplitude_deg: 68.00051887886127
    alpha_midstroke_deg: 24.812626597070757
    flip_phase_deg: -18.250347859790946
    flip_duration: 0.15525
    floquet_multipliers:
    - [-0.03719001837194946, 0.06760431138128074]
    - [-0.03719001837194946, -0.06760431138128074]
    - [0.0008356198607526147, 0.0]
    - [4.4353903287469725e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015964795395060694}
  stable: true
  collocation_multipliers:
  - [-0.03719001837194946, 0.06760431138128074]
  - [-0.03719001837194946, -0.06760431138128074]
  - [0.0008356198607526147, 0.0]
  - [4.4353903287469725e-06, 0.0]
  arclength: 11.036264038374286
  newton_iterations: 3
- parameter: 9.939620480943798
  frequency_hz: 9.93962048094
  initial_state: [0.8227932069676399, -1.12722217806041, 50.970058099431604, -6.889295348629312]
  metrics:
    stroke_amplitude_deg: 67.73365735924995
    mean_lift_N: 0.03177781202123943
    mean_lift_gf: 3.2404350131022754
    mean_drag_N: 0.01967296147187979
    lift_to_drag: 1.6153039320827276
    lift_coefficient: 1.3301110619011005
    aero_power_W: 0.10692455934421774
    damping_power_W: 0.0018543822776172013
    input_power_W: 0.10875664868870083
    rotation_amplitude_deg: 68.01682427486742
    alpha_midstroke_deg: 24.759426451579703
    flip_phase_deg: -18.288348703724097
    flip_duration: 0.1555
    floquet_multipliers:
    - [0.08611735063626616, 0.13957260132828317]
    - [0.08611735063626616, -0.13957260132828317]
    - [0.0058469875993406775, 0.0]
    - [1.3643590640563473e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0002049799566546175}
  stable: true
  collocation_multipliers:
  - [0.08611735063626616, 0.13957260132828317]
  - [0.08611735063626616, -0.13957260132828317]
  - [0.0058469875993406775, 0.0]
  - [1.3643590640563473e-07, 0.0]
  arclength: 11.112342735978347
  newton_iterations: 5
- parameter: 9.958287545272198
  frequency_hz: 9.95828754527
  initial_state: [0.8199913715833964, -1.1275865498157183, 51.36122792201674, -7.261372301056509]
  metrics:
    stroke_amplitude_deg: 67.84789745745181
    mean_lift_N: 0.03198832949152859
    mean_lift_gf: 3.2619018208591712
    mean_drag_N: 0.019781366501513926
    lift_to_drag: 1.6170940207331193
    lift_coefficient: 1.3294194228692482
    aero_power_W: 0.10797780363543465
    damping_power_W: 0.0018645220386453547
    input_power_W: 0.10982393368085272
    rotation_amplitude_deg: 68.02871433618907
    alpha_midstroke_deg: 24.787061401487325
    flip_phase_deg: -18.336480862805065
    flip_duration: 0.1555
    floquet_multipliers:
    - [0.1873488701956178, 0.06461110185153496]
    - [0.1873488701956178, -0.06461110185153496]
    - [0.019239754065340366, 0.0]
    - [2.723979045443042e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001674679881775877}
  stable: true
  collocation_multipliers:
  - [0.1873488701956178, 0.06461110185153496]
  - [0.1873488701956178, -0.06461110185153496]
  - [0.019239754065340366, 0.0]
  - [2.723979045443042e-08, 0.0]
  arclength: 11.211245042863624
  newton_iterations: 4
- parameter: 9.985385249195252
  frequency_hz: 9.9853852492
  initial_state: [0.815876053071463, -1.1279721565410754, 51.92469787524271, -7.701281052480797]
  metrics:
    stroke_amplitude_deg: 68.01643603457993
    mean_lift_N: 0.03229389921005439
    mean_lift_gf: 3.2930612604767573
    mean_drag_N: 0.019935539112475142
    lift_to_drag: 1.619916021726531
    lift_coefficient: 1.3282372714919086
    aero_power_W: 0.10951450542035143
    damping_power_W: 0.0018797449375066973
    input_power_W: 0.11138551074472851
    rotation_amplitude_deg: 68.04709820617214
    alpha_midstroke_deg: 24.732552021077232
    flip_phase_deg: -18.414785073158217
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.1606486744532315, 0.08780367964607617]
    - [0.1606486744532315, -0.08780367964607617]
    - [0.018343185928884093, 0.0]
    - [3.263079730086742e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.846274682575927e-05}
  stable: true
  collocation_multipliers:
  - [0.1606486744532315, 0.08780367964607617]
  - [0.1606486744532315, -0.08780367964607617]
  - [0.018343185928884093, 0.0]
  - [3.263079730086742e-08, 0.0]
  arclength: 11.339818041814485
  newton_iterations: 5
- parameter: 10.017516979477726
  frequency_hz: 10.0175169795
  initial_state: [0.8107796029790941, -1.12825091590663, 52.59483829193035, -8.081721707715412]
  metrics:
    stroke_amplitude_deg: 68.21886331346273
    mean_lift_N: 0.03265732135065278
    mean_lift_gf: 3.3301200053690896
    mean_drag_N: 0.02011941721817763
    lift_to_drag: 1.623174319440392
    lift_coefficient: 1.3266733308786043
    aero_power_W: 0.11137495933874259
    damping_power_W: 0.0018990302070582428
    input_power_W: 0.11327094971617738
    rotation_amplitude_deg: 68.07181212520189
    alpha_midstroke_deg: 24.756771427808857
    flip_phase_deg: -18.516784156595104
    flip_duration: 0.155
    floquet_multipliers:
    - [-0.05186895098637795, 0.11410133290489041]
    - [-0.05186895098637795, -0.11410133290489041]
    - [0.0028487417289905174, 0.0]
    - [4.4399760295426376e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.683679823527401e-05}
  stable: true
  collocation_multipliers:
  - [-0.05186895098637795, 0.11410133290489041]
  - [-0.05186895098637795, -0.11410133290489041]
  - [0.0028487417289905174, 0.0]
  - [4.4399760295426376e-07, 0.0]
  arclength: 11.506962940450604
  newton_iterations: 5
- parameter: 10.041722967011935
  frequency_hz: 10.041722967
  initial_state: [0.806458756604541, -1.1281221823415954, 53.10681392398057, -8.07249278398829]
  metrics:
    stroke_amplitude_deg: 68.36707471744404
    mean_lift_N: 0.032932736457725265
    mean_lift_gf: 3.3582045303671757
    mean_drag_N: 0.020266973706003017
    lift_to_drag: 1.624945931023273
    lift_coefficient: 1.325653194782459
    aero_power_W: 0.11284159139102795
    damping_power_W: 0.0019149791791235014
    input_power_W: 0.11473703360535982
    rotation_amplitude_deg: 68.0934155866931
    alpha_midstroke_deg: 24.746232401822613
    flip_phase_deg: -18.591219769553945
    flip_duration: 0.1545
    floquet_multipliers:
    - [0.1169374010980686, 0.11222542728560483]
    - [0.1169374010980686, -0.11222542728560483]
    - [0.03165537663259235, 0.0]
    - [2.2642271317055575e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00017027601444560885}
  stable: true
  collocation_multipliers:
  - [0.1169374010980686, 0.11222542728560483]
  - [0.1169374010980686, -0.11222542728560483]
  - [0.03165537663259235, 0.0]
  - [2.2642271317055575e-08, 0.0]
  arclength: 11.615607124564082
  newton_iterations: 5
- parameter: 10.067785972576782
  frequency_hz: 10.0677859726
  initial_state: [0.8024523865128761, -1.1284814110224248, 53.64582640700057, -8.488785595491228]
  metrics:
    stroke_amplitude_deg: 68.5399105649827
    mean_lift_N: 0.033227363494736095
    mean_lift_gf: 3.388248127009335
    mean_drag_N: 0.020405142335967658
    lift_to_drag: 1.6283818533413028
    lift_coefficient: 1.323894682888636
    aero_power_W: 0.11434095789932763
    damping_power_W: 0.0019309926544905077
    input_power_W: 0.1162765931554266
    rotation_amplitude_deg: 68.1120897942465
    alpha_midstroke_deg: 24.7589724958432
    flip_phase_deg: -18.6928252001714
    flip_duration: 0.15400000000000003
    floquet_multipliers:
    - [0.383418097005628, 0.0]
    - [0.1555022709675229, 0.0]
    - [0.09997929580976705, 0.0]
    - [3.173695047837715e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.9927224237237996e-05}
  stable: true
  collocation_multipliers:
  - [0.383418097005628, 0.0]
  - [0.1555022709675229, 0.0]
  - [0.09997929580976705, 0.0]
  - [3.173695047837715e-09, 0.0]
  arclength: 11.756844563911603
  newton_iterations: 4
- parameter: 10.070049837622243
  frequency_hz: 10.0700498376
  initial_state: [0.8015963710339645, -1.128139753270037, 53.7000772690756, -8.187880092349872]
  metrics:
    stroke_amplitude_deg: 68.54586238061208
    mean_lift_N: 0.03325432372838836
    mean_lift_gf: 3.3909973057454237
    mean_drag_N: 0.02043041520645858
    lift_to_drag: 1.62768712198643
    lift_coefficient: 1.3241432232711075
    aero_power_W: 0.11453270861836798
    damping_power_W: 0.0019334182994281248
    input_power_W: 0.11644450770091538
    rotation_amplitude_deg: 68.11910765179206
    alpha_midstroke_deg: 24.758508704522878
    flip_phase_deg: -18.689267780301748
    flip_duration: 0.15400000000000003
    floquet_multipliers:
    - [-0.03410386213793773, 0.12271356699291844]
    - [-0.03410386213793773, -0.12271356699291844]
    - [0.001948818425955662, 0.0]
    - [6.015568347023016e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018566111281304907}
  stable: true
  collocation_multipliers:
  - [-0.03410386213793773, 0.12271356699291844]
  - [-0.03410386213793773, -0.12271356699291844]
  - [0.001948818425955662, 0.0]
  - [6.015568347023016e-07, 0.0]
  arclength: 11.779795647805575
  newton_iterations: 5
- parameter: 10.075932925129509
  frequency_hz: 10.0759329251
  initial_state: [0.8010442708427276, -1.1285105578615127, 53.818282345721485, -8.544384879510847]
  metrics:
    stroke_amplitude_deg: 68.59275771933918
    mean_lift_N: 0.033319971820726796
    mean_lift_gf: 3.3976915481562813
    mean_drag_N: 0.02045153933506949
    lift_to_drag: 1.6292158392004765
    lift_coefficient: 1.3233969631140514
    aero_power_W: 0.11483220099194648
    damping_power_W: 0.0019364499296434356
    input_power_W: 0.11677357432929442
    rotation_amplitude_deg: 68.11965238180466
    alpha_midstroke_deg: 24.777090514042015
    flip_phase_deg: -18.723507225361885
    flip_duration: 0.15375000000000003
    floquet_multipliers:
    - [0.24541660362587517, 0.0]
    - [0.1391910445359239, 0.0]
    - [0.062260344021749, 0.0]
    - [8.880055869376356e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.216200225761839e-05}
  stable: true
  collocation_multipliers:
  - [0.24541660362587517, 0.0]
  - [0.1391910445359239, 0.0]
  - [0.062260344021749, 0.0]
  - [8.880055869376356e-09, 0.0]
  arclength: 11.809632056867738
  newton_iterations: 3
- parameter: 10.084696420747761
  frequency_hz: 10.0846964207
  initial_state: [0.7999112622741473, -1.128735340661583, 53.992907369474665, -8.782021151068033]
  metrics:
    stroke_amplitude_deg: 68.65441655117743
    mean_lift_N: 0.033418293302567216
    mean_lift_gf: 3.4077175490679505
    mean_drag_N: 0.020490866023372335
    lift_to_drag: 1.6308873067858416
    lift_coefficient: 1.3226173569191568
    aero_power_W: 0.1153064159046106
    damping_power_W: 0.0019413340574628744
    input_power_W: 0.11727562217325525
    rotation_amplitude_deg: 68.12489432714852
    alpha_midstroke_deg: 24.752566446193548
    flip_phase_deg: -18.76297849900772
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.14857499585274286, 0.07368675961964136]
    - [0.14857499585274286, -0.07368675961964136]
    - [0.10055380466994346, 0.0]
    - [6.8530558422289705e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00023766415104239122}
  stable: true
  collocation_multipliers:
  - [0.14857499585274286, 0.07368675961964136]
  - [0.14857499585274286, -0.07368675961964136]
  - [0.10055380466994346, 0.0]
  - [6.8530558422289705e-09, 0.0]
  arclength: 11.848419388648551
  newton_iterations: 5
- parameter: 10.092381925100057
  frequency_hz: 10.0923819251
  initial_state: [0.7982846585253472, -1.1285233515452282, 54.158211267713725, -8.618144091237408]
  metrics:
    stroke_amplitude_deg: 68.69841153210614
    mean_lift_N: 0.0335063479951536
    mean_lift_gf: 3.4166966288338623
    mean_drag_N: 0.020541672402172806
    lift_to_drag: 1.6311402177560501
    lift_coefficient: 1.3223880655572957
    aero_power_W: 0.11580238182653627
    damping_power_W: 0.0019469900786300905
    input_power_W: 0.11776269122259476
    rotation_amplitude_deg: 68.13108988098713
    alpha_midstroke_deg: 24.708796670570287
    flip_phase_deg: -18.784301289769623
    flip_duration: 0.15325
    floquet_multipliers:
    - [0.03431723525322648, 0.13535669894213856]
    - [0.03431723525322648, -0.13535669894213856]
    - [0.003808347454704176, 0.0]
    - [2.501545442597033e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001131030319545959}
  stable: true
  collocation_multipliers:
  - [0.03431723525322648, 0.13535669894213856]
  - [0.03431723525322648, -0.13535669894213856]
  - [0.003808347454704176, 0.0]
  - [2.501545442597033e-07, 0.0]
  arclength: 11.898842919963608
  newton_iterations: 4
- parameter: 10.103256513932022
  frequency_hz: 10.1032565139
  initial_state: [0.796376963983909, -1.1285246136694245, 54.38624861004001, -8.653432425124468]
  metrics:
    stroke_amplitude_deg: 68.76851449169604
    mean_lift_N: 0.0336298965903744
    mean_lift_gf: 3.4292950793975927
    mean_drag_N: 0.020603611192120806
    lift_to_drag: 1.6322331205335054
    lift_coefficient: 1.3217096412706022
    aero_power_W: 0.11645934284194509
    damping_power_W: 0.001954365719343309
    input_power_W: 0.11842761808815881
    rotation_amplitude_deg: 68.14209725176651
    alpha_midstroke_deg: 24.764596910725185
    flip_phase_deg: -18.825761660586124
    flip_duration: 0.153
    floquet_multipliers:
    - [0.3099757047831896, 0.0]
    - [0.2477859811992449, 0.0]
    - [0.10398386102741389, 0.0]
    - [2.3237122279037864e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011745171519077779}
  stable: true
  collocation_multipliers:
  - [0.3099757047831896, 0.0]
  - [0.2477859811992449, 0.0]
  - [0.10398386102741389, 0.0]
  - [2.3237122279037864e-09, 0.0]
  arclength: 11.964393510673181
  newton_iterations: 4
- parameter: 10.120804992716216
  frequency_hz: 10.1208049927
  initial_state: [0.793320372637742, -1.128498050980008, 54.750864550408224, -8.688745998381533]
  metrics:
    stroke_amplitude_deg: 68.88143385357516
    mean_lift_N: 0.03382886504188621
    mean_lift_gf: 3.449584214985363
    mean_drag_N: 0.020700804920922918
    lift_to_drag: 1.6341811427677564
    lift_coefficient: 1.3205824665686299
    aero_power_W: 0.11751130697823421
    damping_power_W: 0.0019660404102786076
    input_power_W: 0.11949728529724188
    rotation_amplitude_deg: 68.15562045656293
    alpha_midstroke_deg: 24.72034411314902
    flip_phase_deg: -18.892558043383094
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.3521409641883484, 0.0]
    - [0.10682703985577742, 0.0]
    - [0.0768035150858419, 0.0]
    - [6.3591927486777744e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00016684821483153354}
  stable: true
  collocation_multipliers:
  - [0.3521409641883484, 0.0]
  - [0.10682703985577742, 0.0]
  - [0.0768035150858419, 0.0]
  - [6.3591927486777744e-09, 0.0]
  arclength: 12.049609278595627
  newton_iterations: 5
- parameter: 10.13948010818414
  frequency_hz: 10.1394801082
  initial_state: [0.7894985069975948, -1.128083136944527, 55.14246398800808, -8.314224223642587]
  metrics:
    stroke_amplitude_deg: 68.98933713034005
    mean_lift_N: 0.03404077709916921
    mean_lift_gf: 3.471193231039061
    mean_drag_N: 0.0208171608469251
    lift_to_drag: 1.6352266934708999
    lift_coefficient: 1.3198261156915485
    aero_power_W: 0.11868818685198115
    damping_power_W: 0.001979327013669016
    input_power_W: 0.12066531458611376
    rotation_amplitude_deg: 68.17354913977834
    alpha_midstroke_deg: 24.758401423952698
    flip_phase_deg: -18.949455539293822
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.30489767590118955, 0.0]
    - [0.2884616156422361, 0.0]
    - [0.1024859674796158, 0.0]
    - [1.9523158805419133e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.8226277733154035e-05}
  stable: true
  collocation_multipliers:
  - [0.30489767590118955, 0.0]
  - [0.2884616156422361, 0.0]
  - [0.1024859674796158, 0.0]
  - [1.9523158805419133e-09, 0.0]
  arclength: 12.160389776894807
  newton_iterations: 6
- parameter: 10.146242411397436
  frequency_hz: 10.1462424114
  initial_state: [0.7885205294545532, -1.128238625475694, 55.28258003410613, -8.49220748166547]
  metrics:
    stroke_amplitude_deg: 69.03912351600431
    mean_lift_N: 0.03411791727143176
    mean_lift_gf: 3.4790593394718643
    mean_drag_N: 0.020847931345357184
    lift_to_drag: 1.6365133166571841
    lift_coefficient: 1.319149679544534
    aero_power_W: 0.11907697442447751
    damping_power_W: 0.0019837107457933347
    input_power_W: 0.12107378318541563
    rotation_amplitude_deg: 68.17558447483505
    alpha_midstroke_deg: 24.72332732287214
    flip_phase_deg: -18.983493512269664
    flip_duration: 0.15175000000000002
    floquet_multipliers:
    - [0.14536953953949588, 0.08113826026576267]
    - [0.14536953953949588, -0.08113826026576267]
    - [0.05813956314986964, 0.0]
    - [1.0606204539373698e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010818209194576334}
  stable: true
  collocation_multipliers:
  - [0.14536953953949588, 0.08113826026576267]
  - [0.14536953953949588, -0.08113826026576267]
  - [0.05813956314986964, 0.0]
  - [1.0606204539373698e-08, 0.0]
  arclength: 12.188084901469601
  newton_iterations: 5
- parameter: 10.150381765409618
  frequency_hz: 10.1503817654
  initial_state: [0.7871700074892356, -1.1277843661157918, 55.370452977352315, -8.004804497700949]
  metrics:
    stroke_amplitude_deg: 69.04982415896333
    mean_lift_N: 0.03416418636369365
    mean_lift_gf: 3.4837774738257865
    mean_drag_N: 0.020886742845751847
    lift_to_drag: 1.6356876041417967
    lift_coefficient: 1.3194524563131997
    aero_power_W: 0.11938347995707022
    damping_power_W: 0.0019871873372892673
    input_power_W: 0.12135082121420292
    rotation_amplitude_deg: 68.18180299236104
    alpha_midstroke_deg: 24.76326129209487
    flip_phase_deg: -18.97999657209351
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.004153134245269391, 0.1414455741200013]
    - [0.004153134245269391, -0.1414455741200013]
    - [-2.816663280164085e-05, 8.989586967659056e-06]
    - [-2.816663280164085e-05, -8.989586967659056e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00016354302309610634}
  stable: true
  collocation_multipliers:
  - [0.004153134245269391, 0.1414455741200013]
  - [0.004153134245269391, -0.1414455741200013]
  - [-2.816663280164085e-05, 8.989586967659056e-06]
  - [-2.816663280164085e-05, -8.989586967659056e-06]
  arclength: 12.224088563416835
  newton_iterations: 3
- parameter: 10.158367204432732
  frequency_hz: 10.1583672044
  initial_state: [0.7856569731519929, -1.1277556051917577, 55.53900982828973, -7.974957278664628]
  metrics:
    stroke_amplitude_deg: 69.10075502168168
    mean_lift_N: 0.034255069935002616
    mean_lift_gf: 3.4930450189414954
    mean_drag_N: 0.02093266457448035
    lift_to_drag: 1.6364409706714558
    lift_coefficient: 1.3189369313608832
    aero_power_W: 0.11988001953262512
    damping_power_W: 0.0019929724988865085
    input_power_W: 0.12185058273463285
    rotation_amplitude_deg: 68.19259776547872
    alpha_midstroke_deg: 24.69823284505115
    flip_phase_deg: -19.01152268037413
    flip_duration: 0.15175000000000002
    floquet_multipliers:
    - [0.13557358401003614, 0.08923088816372014]
    - [0.13557358401003614, -0.08923088816372014]
    - [0.052442305052349945, 0.0]
    - [1.237451932756115e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018390799925489988}
  stable: true
  collocation_multipliers:
  - [0.13557358401003614, 0.08923088816372014]
  - [0.13557358401003614, -0.08923088816372014]
  - [0.052442305052349945, 0.0]
  - [1.237451932756115e-08, 0.0]
  arclength: 12.270893323948238
  newton_iterations: 5
- parameter: 10.168878072613024
  frequency_hz: 10.1688780726
  initial_state: [0.783892100072924, -1.1278018917487431, 55.75442083083512, -8.035425088590749]
  metrics:
    stroke_amplitude_deg: 69.17094031996683
    mean_lift_N: 0.0343742049808882
    mean_lift_gf: 3.5051934127238358
    mean_drag_N: 0.02098563442520656
    lift_to_drag: 1.6379874100732534
    lift_coefficient: 1.3181104231678884
    aero_power_W: 0.12049924788575425
    damping_power_W: 0.0019998630552139933
    input_power_W: 0.12249107670315572
    rotation_amplitude_deg: 68.1965466126923
    alpha_midstroke_deg: 24.728254721907373
    flip_phase_deg: -19.056617044799136
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [-0.11684026635431112, 0.14832812341184923]
    - [-0.11684026635431112, -0.14832812341184923]
    - [0.017851144264490443, 0.0]
    - [2.6227895116249632e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.559039261281371e-05}
  stable: true
  collocation_multipliers:
  - [-0.11684026635431112, 0.14832812341184923]
  - [-0.11684026635431112, -0.14832812341184923]
  - [0.017851144264490443, 0.0]
  - [2.6227895116249632e-08, 0.0]
  arclength: 12.331739512639063
  newton_iterations: 5
- parameter: 10.173198311210168
  frequency_hz: 10.1731983112
  initial_state: [0.783627528387088, -1.1281113729677261, 55.839383357357114, -8.396428430956778]
  metrics:
    stroke_amplitude_deg: 69.21100611997099
    mean_lift_N: 0.034422941323936154
    mean_lift_gf: 3.5101631366405606
    mean_drag_N: 0.020995854628739142
    lift_to_drag: 1.6395113193829227
    lift_coefficient: 1.3173318782528627
    aero_power_W: 0.12070896700916307
    damping_power_W: 0.0020020675363110847
    input_power_W: 0.12273480001846095
    rotation_amplitude_deg: 68.19722798342241
    alpha_midstroke_deg: 24.72175905303375
    flip_phase_deg: -19.088497344949875
    flip_duration: 0.151
    floquet_multipliers:
    - [0.1421529838189548, 0.07836444953099017]
    - [0.1421529838189548, -0.07836444953099017]
    - [0.06797168368135661, 0.0]
    - [9.098699093555635e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00019363271853796443}
  stable: true
  collocation_multipliers:
  - [0.1421529838189548, 0.07836444953099017]
  - [0.1421529838189548, -0.07836444953099017]
  - [0.06797168368135661, 0.0]
  - [9.098699093555635e-09, 0.0]
  arclength: 12.35151452396358
  newton_iterations: 5
- parameter: 10.175456179207892
  frequency_hz: 10.1754561792
  initial_state: [0.7825750722024002, -1.1276712072928103, 55.88862253544996, -7.889152666191005]
  metrics:
    stroke_amplitude_deg: 69.20860308871546
    mean_lift_N: 0.03444781351599677
    mean_lift_gf: 3.5126993943902116
    mean_drag_N: 0.021024717568321426
    lift_to_drag: 1.6384435797558738
    lift_coefficient: 1.3177902467637264
    aero_power_W: 0.12090459373193867
    damping_power_W: 0.0020043199408864495
    input_power_W: 0.12289716791304846
    rotation_amplitude_deg: 68.20471982413763
    alpha_midstroke_deg: 24.73957689829863
    flip_phase_deg: -19.07720763227802
    flip_duration: 0.151
    floquet_multipliers:
    - [0.256219192887481, 0.0]
    - [0.13603797612834184, 0.0]
    - [0.03238803596947272, 0.0]
    - [1.5057847239707686e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.557388486746136e-05}
  stable: true
  collocation_multipliers:
  - [0.256219192887481, 0.0]
  - [0.13603797612834184, 0.0]
  - [0.03238803596947272, 0.0]
  - [1.5057847239707686e-08, 0.0]
  arclength: 12.377222038685453
  newton_iterations: 3
- parameter: 10.181628808378772
  frequency_hz: 10.1816288084
  initial_state: [0.7816829026819654, -1.1278669646649213, 56.020021218058346, -8.117928058659677]
  metrics:
    stroke_amplitude_deg: 69.25728497645305
    mean_lift_N: 0.03451881301536777
    mean_lift_gf: 3.5199393284524043
    mean_drag_N: 0.02105144057190805
    lift_to_drag: 1.639736382764758
    lift_coefficient: 1.317052175499346
    aero_power_W: 0.12126699176562365
    damping_power_W: 0.0020086273955226153
    input_power_W: 0.12328046706347165
    rotation_amplitude_deg: 68.20664369372243
    alpha_midstroke_deg: 24.702066641994165
    flip_phase_deg: -19.113121760000368
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.22540215842226236, 0.0]
    - [0.1389547406527073, 0.0700591254869259]
    - [0.1389547406527073, -0.0700591254869259]
    - [2.947748372387158e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.9324172278530077e-05}
  stable: true
  collocation_multipliers:
  - [0.22540215842226236, 0.0]
  - [0.1389547406527073, 0.0700591254869259]
  - [0.1389547406527073, -0.0700591254869259]
  - [2.947748372387158e-09, 0.0]
  arclength: 12.410641807823888
  newton_iterations: 5
- parameter: 10.184227943656099
  frequency_hz: 10.1842279437
  initial_state: [0.7807979550923565, -1.1275046395420087, 56.06878986408859, -7.690714409130698]
  metrics:
    stroke_amplitude_deg: 69.25917610911256
    mean_lift_N: 0.03454661820527528
    mean_lift_gf: 3.5227746687477657
    mean_drag_N: 0.02107620725413436
    lift_to_drag: 1.6391287952673994
    lift_coefficient: 1.3173684168842024
    aero_power_W: 0.12144854059045959
    damping_power_W: 0.002010368424628502
    input_power_W: 0.12344264038837502
    rotation_amplitude_deg: 68.21077406176133
    alpha_midstroke_deg: 24.691600980642978
    flip_phase_deg: -19.105205926200032
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.10142441919713138, 0.12121880065614868]
    - [0.10142441919713138, -0.12121880065614868]
    - [0.013567528629350803, 0.0]
    - [4.7140092181604824e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013179098131642502}
  stable: true
  collocation_multipliers:
  - [0.10142441919713138, 0.12121880065614868]
  - [0.10142441919713138, -0.12121880065614868]
  - [0.013567528629350803, 0.0]
  - [4.7140092181604824e-08, 0.0]
  arclength: 12.432364657763872
  newton_iterations: 3
- parameter: 10.190179286737777
  frequency_hz: 10.1901792867
  initial_state: [0.7803911955629742, -1.1279262662699858, 56.189154354720806, -8.203135791973146]
  metrics:
    stroke_amplitude_deg: 69.31569378749737
    mean_lift_N: 0.034615119554927284
    mean_lift_gf: 3.529759862432868
    mean_drag_N: 0.02109099888738518
    lift_to_drag: 1.6412271291537108
    lift_coefficient: 1.3162900788669114
    aero_power_W: 0.12174927248286102
    damping_power_W: 0.0020137988028026917
    input_power_W: 0.12378847061169884
    rotation_amplitude_deg: 68.21301039323579
    alpha_midstroke_deg: 24.778996020909716
    flip_phase_deg: -19.15082654169882
    flip_duration: 0.1505
    floquet_multipliers:
    - [0.1497450247762908, 0.07676116457398445]
    - [0.1497450247762908, -0.07676116457398445]
    - [0.05004680904259082, 0.0]
    - [1.2323496949427187e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0002051832929966679}
  stable: true
  collocation_multipliers:
  - [0.1497450247762908, 0.07676116457398445]
  - [0.1497450247762908, -0.07676116457398445]
  - [0.05004680904259082, 0.0]
  - [1.2323496949427187e-08, 0.0]
  arclength: 12.46060436268585
  newton_iterations: 4
- parameter: 10.193800406010531
  frequency_hz: 10.193800406
  initial_state: [0.7789899683149053, -1.1275078415526243, 56.27159254950765, -7.681923877095546]
  metrics:
    stroke_amplitude_deg: 69.3223000223312
    mean_lift_N: 0.03465590800066802
    mean_lift_gf: 3.5339191263752676
    mean_drag_N: 0.021129658733353776
    lift_to_drag: 1.6401546488757375
    lift_coefficient: 1.316654034541241
    aero_power_W: 0.12204740758756397
    damping_power_W: 0.0020175166501406132
    input_power_W: 0.12404785916636499
    rotation_amplitude_deg: 68.22286958209297
    alpha_midstroke_deg: 24.73413518188894
    flip_phase_deg: -19.14636573281885
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.10742435867000058, 0.1187634694474231]
    - [0.10742435867000058, -0.1187634694474231]
    - [0.008295133358076901, 0.0]
    - [7.83077825662747e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013756844700322759}
  stable: true
  collocation_multipliers:
  - [0.10742435867000058, 0.1187634694474231]
  - [0.10742435867000058, -0.1187634694474231]
  - [0.008295133358076901, 0.0]
  - [7.83077825662747e-08, 0.0]
  arclength: 12.497315979084421
  newton_iterations: 3
- parameter: 10.201511760139196
  frequency_hz: 10.2015117601
  initial_state: [0.7774923113010043, -1.1273793034309274, 56.42584353026055, -7.511608606891175]
  metrics:
    stroke_amplitude_deg: 69.36681644278276
    mean_lift_N: 0.03474194295508983
    mean_lift_gf: 3.5426922501659415
    mean_drag_N: 0.021172038884965178
    lift_to_drag: 1.6409351571596158
    lift_coefficient: 1.316236950423916
    aero_power_W: 0.12251042183288648
    damping_power_W: 0.0020224568310943524
    input_power_W: 0.12451911954134681
    rotation_amplitude_deg: 68.22436129755845
    alpha_midstroke_deg: 24.754357781888608
    flip_phase_deg: -19.171508540382575
    flip_duration: 0.15025
    floquet_multipliers:
    - [0.08889360416613054, 0.1226658247820778]
    - [0.08889360416613054, -0.1226658247820778]
    - [0.02514670867254892, 0.0]
    - [2.964968453709555e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011049807198040636}
  stable: true
  collocation_multipliers:
  - [0.08889360416613054, 0.1226658247820778]
  - [0.08889360416613054, -0.1226658247820778]
  - [0.02514670867254892, 0.0]
  - [2.964968453709555e-08, 0.0]
  arclength: 12.545041080402564
  newton_iterations: 3
- parameter: 10.21114355509688
  frequency_hz: 10.2111435551
  initial_state: [0.7757099727027774, -1.1273829317063284, 56.62726423681389, -7.503051644683064]
  metrics:
    stroke_amplitude_deg: 69.4304721333518
    mean_lift_N: 0.03485162820386436
    mean_lift_gf: 3.5538770328159317
    mean_drag_N: 0.02122412042985529
    lift_to_drag: 1.6420764440650124
    lift_coefficient: 1.3154872489462544
    aero_power_W: 0.12310469959125679
    damping_power_W: 0.002029448587986716
    input_power_W: 0.12512402120800575
    rotation_amplitude_deg: 68.23599647428718
    alpha_midstroke_deg: 24.69783469394622
    flip_phase_deg: -19.213081364496688
    flip_duration: 0.15000000000000002
    floquet_multipliers:
    - [0.14727988839169343, 0.0874775712114087]
    - [0.14727988839169343, -0.0874775712114087]
    - [0.022529042543613095, 0.0]
    - [2.5502807235117147e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.0935468185752e-05}
  stable: true
  collocation_multipliers:
  - [0.14727988839169343, 0.0874775712114087]
  - [0.14727988839169343, -0.0874775712114087]
  - [0.022529042543613095, 0.0]
  - [2.5502807235117147e-08, 0.0]
  arclength: 12.60708371211615
  newton_iterations: 3
- parameter: 10.22505109679327
  frequency_hz: 10.2250510968
  initial_state: [0.773360213774727, -1.12742964605841, 56.90944645157806, -7.560163687363072]
  metrics:
    stroke_amplitude_deg: 69.52425828302763
    mean_lift_N: 0.035008757177020594
    mean_lift_gf: 3.5698997289615306
    mean_drag_N: 0.02129129291814008
    lift_to_drag: 1.6442757756243773
    lift_coefficient: 1.3142729276717822
    aero_power_W: 0.12392234870063878
    damping_power_W: 0.002038531308603323
    input_power_W: 0.12597657925401218
    rotation_amplitude_deg: 68.24250132443377
    alpha_midstroke_deg: 24.761810445025557
    flip_phase_deg: -19.274611446295697
    flip_duration: 0.14950000000000002
    floquet_multipliers:
    - [0.12901822626374299, 0.08674390727209426]
    - [0.12901822626374299, -0.08674390727209426]
    - [0.14197720283877194, 0.0]
    - [4.882376188756691e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001246203450120254}
  stable: true
  collocation_multipliers:
  - [0.12901822626374299, 0.08674390727209426]
  - [0.12901822626374299, -0.08674390727209426]
  - [0.14197720283877194, 0.0]
  - [4.882376188756691e-09, 0.0]
  arclength: 12.687739133343811
  newton_iterations: 5
- parameter: 10.24174383978017
  frequency_hz: 10.2417438398
  initial_state: [0.7699519858710944, -1.1272557493253572, 57.25571234450992, -7.262655630273198]
  metrics:
    stroke_amplitude_deg: 69.62572330072089
    mean_lift_N: 0.03519720319446472
    mean_lift_gf: 3.58911587488742
    mean_drag_N: 0.02138602717303816
    lift_to_drag: 1.6458037254735474
    lift_coefficient: 1.3132078440779305
    aero_power_W: 0.1249710834057749
    damping_power_W: 0.002050716429472609
    input_power_W: 0.127033500092957
    rotation_amplitude_deg: 68.2564623960471
    alpha_midstroke_deg: 24.744741554336287
    flip_phase_deg: -19.337653685153207
    flip_duration: 0.14875
    floquet_multipliers:
    - [0.11069489730854279, 0.10650089126197915]
    - [0.11069489730854279, -0.10650089126197915]
    - [0.08992187404158768, 0.0]
    - [7.772631561099466e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.210371831784178e-05}
  stable: true
  collocation_multipliers:
  - [0.11069489730854279, 0.10650089126197915]
  - [0.11069489730854279, -0.10650089126197915]
  - [0.08992187404158768, 0.0]
  - [7.772631561099466e-09, 0.0]
  arclength: 12.792591180939771
  newton_iterations: 5
- parameter: 10.263076509572901
  frequency_hz: 10.2630765096
  initial_state: [0.7655970502560162, -1.1269936977717876, 57.69208216744605, -6.799761536127734]
  metrics:
    stroke_amplitude_deg: 69.75262154138731
    mean_lift_N: 0.035437448103814675
    mean_lift_gf: 3.6136140378023764
    mean_drag_N: 0.021505736486705902
    lift_to_drag: 1.6478137414973382
    lift_coefficient: 1.3118941918908298
    aero_power_W: 0.12630004790246557
    damping_power_W: 0.00206592891628797
    input_power_W: 0.1283753405872789
    rotation_amplitude_deg: 68.27522102063365
    alpha_midstroke_deg: 24.693373461626745
    flip_phase_deg: -19.41456086076728
    flip_duration: 0.14825
    floquet_multipliers:
    - [0.12394420786808709, 0.10436185088953714]
    - [0.12394420786808709, -0.10436185088953714]
    - [0.02643405297076766, 0.0]
    - [2.3530478078015466e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.294055449058386e-05}
  stable: true
  collocation_multipliers:
  - [0.12394420786808709, 0.10436185088953714]
  - [0.12394420786808709, -0.10436185088953714]
  - [0.02643405297076766, 0.0]
  - [2.3530478078015466e-08, 0.0]
  arclength: 12.928898842814519
  newton_iterations: 4
- parameter: 10.2907137921615
  frequency_hz: 10.2907137922
  initial_state: [0.7596220304446389, -1.126547826038855, 58.25288994442274, -5.876541576078603]
  metrics:
    stroke_amplitude_deg: 69.90672206606862
    mean_lift_N: 0.03574654254149956
    mean_lift_gf: 3.645132898747234
    mean_drag_N: 0.021664765180591412
    lift_to_drag: 1.6499852291740251
    lift_coefficient: 1.310441799405401
    aero_power_W: 0.12803655659242635
    damping_power_W: 0.00208561857337707
    input_power_W: 0.1301181532373928
    rotation_amplitude_deg: 68.30055153171294
    alpha_midstroke_deg: 24.767731354944264
    flip_phase_deg: -19.50459858027309
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [0.2727971148001993, 0.0]
    - [0.15113042825364706, 0.0]
    - [0.11058142460656069, 0.0]
    - [3.380144904111921e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.0909817812273656e-05}
  stable: true
  collocation_multipliers:
  - [0.2727971148001993, 0.0]
  - [0.15113042825364706, 0.0]
  - [0.11058142460656069, 0.0]
  - [3.380144904111921e-09, 0.0]
  arclength: 13.10609880325169
  newton_iterations: 6
- parameter: 10.295807399026135
  frequency_hz: 10.295807399
  initial_state: [0.7589122391634571, -1.1266474711450718, 58.35564606682822, -6.038248641289113]
  metrics:
    stroke_amplitude_deg: 69.94662899646946
    mean_lift_N: 0.03580476833068335
    mean_lift_gf: 3.651070276871648
    mean_drag_N: 0.021683870310480073
    lift_to_drag: 1.6512166794033294
    lift_coefficient: 1.3097820725048201
    aero_power_W: 0.12832326946641698
    damping_power_W: 0.002088808995311918
    input_power_W: 0.1304309949804327
    rotation_amplitude_deg: 68.30107813262913
    alpha_midstroke_deg: 24.711093605978117
    flip_phase_deg: -19.532790402910333
    flip_duration: 0.14700000000000002
    floquet_multipliers:
    - [-0.014786158619704655, 0.12615746494443644]
    - [-0.014786158619704655, -0.12615746494443644]
    - [0.0008170782539862968, 0.0]
    - [1.0945419212336487e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001450308548719065}
  stable: true
  collocation_multipliers:
  - [-0.014786158619704655, 0.12615746494443644]
  - [-0.014786158619704655, -0.12615746494443644]
  - [0.0008170782539862968, 0.0]
  - [1.0945419212336487e-06, 0.0]
  arclength: 13.128248798306338
  newton_iterations: 6
- parameter: 10.29933523719188
  frequency_hz: 10.2993352372
  initial_state: [0.757375379545259, -1.1263031494741715, 58.429224217666786, -5.29018350329433]
  metrics:
    stroke_amplitude_deg: 69.94511386368738
    mean_lift_N: 0.03584161067288103
    mean_lift_gf: 3.654827150237954
    mean_drag_N: 0.021722535170822097
    lift_to_drag: 1.649973651373059
    lift_coefficient: 1.3102885241914772
    aero_power_W: 0.1286102949964489
    damping_power_W: 0.002092213097932682
    input_power_W: 0.13067428935175684
    rotation_amplitude_deg: 68.30962450966388
    alpha_midstroke_deg: 24.765793703389456
    flip_phase_deg: -19.5239591389621
    flip_duration: 0.14725000000000002
    floquet_multipliers:
    - [0.3046834214410571, 0.0]
    - [0.24922075445524552, 0.0]
    - [0.09832404359726522, 0.0]
    - [2.0528044339314226e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00021594716730224963}
  stable: true
  collocation_multipliers:
  - [0.3046834214410571, 0.0]
  - [0.24922075445524552, 0.0]
  - [0.09832404359726522, 0.0]
  - [2.0528044339314226e-09, 0.0]
  arclength: 13.150398793360985
  newton_iterations: 5
- parameter: 10.300061196006839
  frequency_hz: 10.300061196
  initial_state: [0.7570699421723799, -1.1262287849649364, 58.44289762555121, -5.122409119732721]
  metrics:
    stroke_amplitude_deg: 69.94412284185213
    mean_lift_N: 0.03584895167181787
    mean_lift_gf: 3.6555757238014888
    mean_drag_N: 0.021730028884858876
    lift_to_drag: 1.64974247672523
    lift_coefficient: 1.3104092952862385
    aero_power_W: 0.1286655207426663
    damping_power_W: 0.0020928041786633456
    input_power_W: 0.13072083313814264
    rotation_amplitude_deg: 68.31255995182734
    alpha_midstroke_deg: 24.701770803782317
    flip_phase_deg: -19.52129010261956
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [0.11732027465987116, 0.10342317210719186]
    - [0.11732027465987116, -0.10342317210719186]
    - [0.04546263658643472, 0.0]
    - [1.426011079303426e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00028680801894351055}
  stable: true
  collocation_multipliers:
  - [0.11732027465987116, 0.10342317210719186]
  - [0.11732027465987116, -0.10342317210719186]
  - [0.04546263658643472, 0.0]
  - [1.426011079303426e-08, 0.0]
  arclength: 13.157597541753745
  newton_iterations: 3
- parameter: 10.302767480403224
  frequency_hz: 10.3027674804
  initial_state: [0.7570262227059938, -1.1264025960437833, 58.4966809293369, -5.483990501096182]
  metrics:
    stroke_amplitude_deg: 69.97473037044769
    mean_lift_N: 0.03588107961923748
    mean_lift_gf: 3.658851862688836
    mean_drag_N: 0.021731985205779014
    lift_to_drag: 1.651072337822865
    lift_coefficient: 1.309748195420229
    aero_power_W: 0.12879124536428843
    damping_power_W: 0.0020941907913120433
    input_power_W: 0.13087896480263814
    rotation_amplitude_deg: 68.31023448741627
    alpha_midstroke_deg: 24.68036287268329
    flip_phase_deg: -19.545456950933346
    flip_duration: 0.14700000000000002
    floquet_multipliers:
    - [-0.07031249505465195, 0.16752858179634295]
    - [-0.07031249505465195, -0.16752858179634295]
    - [0.011636154464739753, 0.0]
    - [4.094274273456332e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.944532509174752e-05}
  stable: true
  collocation_multipliers:
  - [-0.07031249505465195, 0.16752858179634295]
  - [-0.07031249505465195, -0.16752858179634295]
  - [0.011636154464739753, 0.0]
  - [4.094274273456332e-08, 0.0]
  arclength: 13.166955914664333
  newton_iterations: 4
- parameter: 10.30509787603102
  frequency_hz: 10.305097876
  initial_state: [0.7570233692886809, -1.126565427211635, 58.542610658638836, -5.816317351715283]
  metrics:
    stroke_amplitude_deg: 70.00173833924885
    mean_lift_N: 0.035908969109542825
    mean_lift_gf: 3.661695799232442
    mean_drag_N: 0.021733881650646745
    lift_to_drag: 1.652211495707407
    lift_coefficient: 1.3091626809049624
    aero_power_W: 0.12889794146058747
    damping_power_W: 0.002095399641876261
    input_power_W: 0.1310134300276809
    rotation_amplitude_deg: 68.3112342251349
    alpha_midstroke_deg: 24.750698418549558
    flip_phase_deg: -19.566358583678504
    flip_duration: 0.14700000000000002
    floquet_multipliers:
    - [0.06761059992877338, 0.1324455745897218]
    - [0.06761059992877338, -0.1324455745897218]
    - [0.00922558485533773, 0.0]
    - [7.778931880365659e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001533348543956231}
  stable: true
  collocation_multipliers:
  - [0.06761059992877338, 0.1324455745897218]
  - [0.06761059992877338, -0.1324455745897218]
  - [0.00922558485533773, 0.0]
  - [7.778931880365659e-08, 0.0]
  arclength: 13.179121799448097
  newton_iterations: 3
- parameter: 10.306891557682595
  frequency_hz: 10.3068915577
  initial_state: [0.7563377333676742, -1.1264552560811447, 58.582675007813364, -5.5606343383947765]
  metrics:
    stroke_amplitude_deg: 70.00556862775838
    mean_lift_N: 0.03592848105356019
    mean_lift_gf: 3.663685463798564
    mean_drag_N: 0.021751335319254175
    lift_to_drag: 1.6517827768374511
    lift_coefficient: 1.3092748922657453
    aero_power_W: 0.12904038221632713
    damping_power_W: 0.002097162727264534
    input_power_W: 0.1311410012668247
    rotation_amplitude_deg: 68.31417781558834
    alpha_midstroke_deg: 24.72157767304302
    flip_phase_deg: -19.566865607935675
    flip_duration: 0.14700000000000002
    floquet_multipliers:
    - [0.24620670224113342, 0.0]
    - [0.1356760588915499, 0.0]
    - [0.11795809262836593, 0.0]
    - [3.838331997187879e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6355778891836893e-05}
  stable: true
  collocation_multipliers:
  - [0.24620670224113342, 0.0]
  - [0.1356760588915499, 0.0]
  - [0.11795809262836593, 0.0]
  - [3.838331997187879e-09, 0.0]
  arclength: 13.194937449666991
  newton_iterations: 4
- parameter: 10.309138517155274
  frequency_hz: 10.3091385172
  initial_state: [0.7555018507402637, -1.1262746733281253, 58.62616445612909, -5.1540946952866165]
  metrics:
    stroke_amplitude_deg: 70.00659751660534
    mean_lift_N: 0.035951909188245576
    mean_lift_gf: 3.666074468676416
    mean_drag_N: 0.02177167336325731
    lift_to_drag: 1.6513158446019753
    lift_coefficient: 1.3095191034623574
    aero_power_W: 0.12920265728906952
    damping_power_W: 0.0020988795928241055
    input_power_W: 0.1312856257589053
    rotation_amplitude_deg: 68.31751214294779
    alpha_midstroke_deg: 24.704766966355567
    flip_phase_deg: -19.562997012941903
    flip_duration: 0.14700000000000002
    floquet_multipliers:
    - [0.07331473903210545, 0.13057030389585697]
    - [0.07331473903210545, -0.13057030389585697]
    - [0.006907379422391574, 0.0]
    - [9.977162487064919e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001211947073136008}
  stable: true
  collocation_multipliers:
  - [0.07331473903210545, 0.13057030389585697]
  - [0.07331473903210545, -0.13057030389585697]
  - [0.006907379422391574, 0.0]
  - [9.977162487064919e-08, 0.0]
  arclength: 13.215497794951553
  newton_iterations: 4
- parameter: 10.314065092835808
  frequency_hz: 10.3140650928
  initial_state: [0.7550651223381634, -1.1264869102737676, 58.72882738915073, -5.577181245934892]
  metrics:
    stroke_amplitude_deg: 70.0548762759604
    mean_lift_N: 0.036010019276705774
    mean_lift_gf: 3.6720000486104607
    mean_drag_N: 0.021785070786240354
    lift_to_drag: 1.6529677424527822
    lift_coefficient: 1.30857749899615
    aero_power_W: 0.12946978290799366
    damping_power_W: 0.002102036079528801
    input_power_W: 0.13159134566217967
    rotation_amplitude_deg: 68.31739178856765
    alpha_midstroke_deg: 24.707248740614688
    flip_phase_deg: -19.599103504058675
    flip_duration: 0.14675000000000002
    floquet_multipliers:
    - [0.1844143012146614, 0.013322533428559874]
    - [0.1844143012146614, -0.013322533428559874]
    - [0.019869757199695675, 0.0]
    - [2.2466326305328973e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00014838874516368667}
  stable: true
  collocation_multipliers:
  - [0.1844143012146614, 0.013322533428559874]
  - [0.1844143012146614, -0.013322533428559874]
  - [0.019869757199695675, 0.0]
  - [2.2466326305328973e-08, 0.0]
  arclength: 13.242226243821483
  newton_iterations: 3
- parameter: 10.31705623414018
  frequency_hz: 10.3170562341
  initial_state: [0.7535147920668963, -1.1260979750649323, 58.78611931997407, -4.654583229797919]
  metrics:
    stroke_amplitude_deg: 70.04314605091152
    mean_lift_N: 0.03603899442316168
    mean_lift_gf: 3.67495469127191
    mean_drag_N: 0.021822497423753584
    lift_to_drag: 1.6514605878213358
    lift_coefficient: 1.309309596946217
    aero_power_W: 0.12972015639538303
    damping_power_W: 0.0021047828776913787
    input_power_W: 0.1317912803765733
    rotation_amplitude_deg: 68.32433780001584
    alpha_midstroke_deg: 24.67533709460831
    flip_phase_deg: -19.582229677346053
    flip_duration: 0.14675000000000002
    floquet_multipliers:
    - [0.15541314926198108, 0.058789019652863386]
    - [0.15541314926198108, -0.058789019652863386]
    - [0.07129526318877064, 0.0]
    - [7.919251520594377e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00025539547385022447}
  stable: true
  collocation_multipliers:
  - [0.15541314926198108, 0.058789019652863386]
  - [0.15541314926198108, -0.058789019652863386]
  - [0.07129526318877064, 0.0]
  - [7.919251520594377e-09, 0.0]
  arclength: 13.276973227352393
  newton_iterations: 4
- parameter: 10.325242902044456
  frequency_hz: 10.325242902
  initial_state: [0.7521344399682702, -1.1261643470809608, 58.95206013489144, -4.731656196872804]
  metrics:
    stroke_amplitude_deg: 70.10134548800417
    mean_lift_N: 0.03613219239916608
    mean_lift_gf: 3.684458239986752
    mean_drag_N: 0.02185882356421448
    lift_to_drag: 1.6529797357584615
    lift_coefficient: 1.3084394308316942
    aero_power_W: 0.13020320930345758
    damping_power_W: 0.0021102717353669517
    input_power_W: 0.13230295542015533
    rotation_amplitude_deg: 68.32903430622335
    alpha_midstroke_deg: 24.757330241355692
    flip_phase_deg: -19.62137398889675
    flip_duration: 0.14650000000000002
    floquet_multipliers:
    - [0.14187315642788706, 0.07974419427692218]
    - [0.14187315642788706, -0.07974419427692218]
    - [0.060249900288286994, 0.0]
    - [9.182166852479873e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.955694289501857e-05}
  stable: true
  collocation_multipliers:
  - [0.14187315642788706, 0.07974419427692218]
  - [0.14187315642788706, -0.07974419427692218]
  - [0.060249900288286994, 0.0]
  - [9.182166852479873e-09, 0.0]
  arclength: 13.322144305942576
  newton_iterations: 4
- parameter: 10.333685656249111
  frequency_hz: 10.3336856562
  initial_state: [0.7501442170663222, -1.1260591746350688, 59.1244044723909, -4.344704811145918]
  metrics:
    stroke_amplitude_deg: 70.14576950039748
    mean_lift_N: 0.036226035983963525
    mean_lift_gf: 3.6940276224769444
    mean_drag_N: 0.02190939509209982
    lift_to_drag: 1.6534475658356291
    lift_coefficient: 1.3080366864633033
    aero_power_W: 0.13074879598566785
    damping_power_W: 0.0021165999706134558
    input_power_W: 0.13284481997431527
    rotation_amplitude_deg: 68.33770557366704
    alpha_midstroke_deg: 24.722564712745104
    flip_phase_deg: -19.647362067888814
    flip_duration: 0.14625
    floquet_multipliers:
    - [0.20064927231958787, 0.0]
    - [0.1385232461638714, 0.0]
    - [0.12844019022031294, 0.0]
    - [3.767131995235928e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001548873487879892}
  stable: true
  collocation_multipliers:
  - [0.20064927231958787, 0.0]
  - [0.1385232461638714, 0.0]
  - [0.12844019022031294, 0.0]
  - [3.767131995235928e-09, 0.0]
  arclength: 13.380866708109814
  newton_iterations: 4
- parameter: 10.348071771294727
  frequency_hz: 10.3480717713
  initial_state: [0.7475175277518321, -1.1261276760114525, 59.418041275003546, -4.354491201582901]
  metrics:
    stroke_amplitude_deg: 70.24392825210225
    mean_lift_N: 0.03638985890222372
    mean_lift_gf: 3.7107329110576726
    mean_drag_N: 0.02197758250675878
    lift_to_drag: 1.6557716887666205
    lift_coefficient: 1.306641649032606
    aero_power_W: 0.131616943451719
    damping_power_W: 0.0021264876900952464
    input_power_W: 0.13375407129486047
    rotation_amplitude_deg: 68.34340553621487
    alpha_midstroke_deg: 24.694437786223695
    flip_phase_deg: -19.70986492211779
    flip_duration: 0.14550000000000002
    floquet_multipliers:
    - [0.14620629112450895, 0.0769980286164221]
    - [0.14620629112450895, -0.0769980286164221]
    - [0.04274457172928139, 0.0]
    - [1.3104484775106271e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.955012466692995e-05}
  stable: true
  collocation_multipliers:
  - [0.14620629112450895, 0.0769980286164221]
  - [0.14620629112450895, -0.0769980286164221]
  - [0.04274457172928139, 0.0]
  - [1.3104484775106271e-08, 0.0]
  arclength: 13.457205830927222
  newton_iterations: 4
- parameter: 10.36323888495804
  frequency_hz: 10.363238885
  initial_state: [0.7440938816489409, -1.1259795077486472, 59.7208092770491, -3.7017885090003753]
  metrics:
    stroke_amplitude_deg: 70.32437883444138
    mean_lift_N: 0.03655865403349815
    mean_lift_gf: 3.7279452242608997
    mean_drag_N: 0.022062795156218194
    lift_to_drag: 1.6570273065874173
    lift_coefficient: 1.3058699887590843
    aero_power_W: 0.13256986034097912
    damping_power_W: 0.002137217087878123
    input_power_W: 0.1347119035703904
    rotation_amplitude_deg: 68.35942134384281
    alpha_midstroke_deg: 24.751294285827687
    flip_phase_deg: -19.75466972432938
    flip_duration: 0.14525000000000002
    floquet_multipliers:
    - [0.09372241882216056, 0.12307209724396728]
    - [0.09372241882216056, -0.12307209724396728]
    - [0.005777685859901876, 0.0]
    - [1.0832092429333645e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.5825650185642884e-05}
  stable: true
  collocation_multipliers:
  - [0.09372241882216056, 0.12307209724396728]
  - [0.09372241882216056, -0.12307209724396728]
  - [0.005777685859901876, 0.0]
  - [1.0832092429333645e-07, 0.0]
  arclength: 13.556446690589855
  newton_iterations: 4
- parameter: 10.383117175855393
  frequency_hz: 10.3831171759
  initial_state: [0.7397250554123858, -1.1258769051569841, 60.11773435025282, -2.980623670579061]
  metrics:
    stroke_amplitude_deg: 70.43367507198295
    mean_lift_N: 0.03678046640374705
    mean_lift_gf: 3.750563791279086
    mean_drag_N: 0.022172538542794138
    lift_to_drag: 1.6588297426006886
    lift_coefficient: 1.3047088070195905
    aero_power_W: 0.1338043516980591
    damping_power_W: 0.00215084069249916
    input_power_W: 0.1359655554079588
    rotation_amplitude_deg: 68.3734339276003
    alpha_midstroke_deg: 24.67561316090458
    flip_phase_deg: -19.81379300927409
    flip_duration: 0.14475000000000002
    floquet_multipliers:
    - [0.07613321662663197, 0.12338858018573534]
    - [0.07613321662663197, -0.12338858018573534]
    - [0.0039182884846847175, 0.0]
    - [1.8228865112710159e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.621796100814968e-05}
  stable: true
  collocation_multipliers:
  - [0.07613321662663197, 0.12338858018573534]
  - [0.07613321662663197, -0.12338858018573534]
  - [0.0039182884846847175, 0.0]
  - [1.8228865112710159e-07, 0.0]
  arclength: 13.685459808151277
  newton_iterations: 4
- parameter: 10.410524165259751
  frequency_hz: 10.4105241653
  initial_state: [0.7335751606047148, -1.1258066303236876, 60.663947924046624, -1.9483577675888777]
  metrics:
    stroke_amplitude_deg: 70.57923568313616
    mean_lift_N: 0.03708794832381307
    mean_lift_gf: 3.7819182211879765
    mean_drag_N: 0.022325943141344035
    lift_to_drag: 1.6612041018384656
    lift_coefficient: 1.3033056715181568
    aero_power_W: 0.13550897234013554
    damping_power_W: 0.002169399109845143
    input_power_W: 0.13768953900513553
    rotation_amplitude_deg: 68.39649005703727
    alpha_midstroke_deg: 24.713303870489543
    flip_phase_deg: -19.879891169142102
    flip_duration: 0.144
    floquet_multipliers:
    - [0.0867010888457382, 0.11693913097222028]
    - [0.0867010888457382, -0.11693913097222028]
    - [0.00011565845474933205, 0.0]
    - [5.887405442133082e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.110678004691902e-05}
  stable: true
  collocation_multipliers:
  - [0.0867010888457382, 0.11693913097222028]
  - [0.0867010888457382, -0.11693913097222028]
  - [0.00011565845474933205, 0.0]
  - [5.887405442133082e-06, 0.0]
  arclength: 13.853176860981126
  newton_iterations: 5
- parameter: 10.42875409303115
  frequency_hz: 10.428754093
  initial_state: [0.7294123378281042, -1.1257870569462043, 61.02444715700401, -1.2288159227288942]
  metrics:
    stroke_amplitude_deg: 70.66895039230796
    mean_lift_N: 0.03729422384799363
    mean_lift_gf: 3.8029524708227203
    mean_drag_N: 0.022432036634577556
    lift_to_drag: 1.6625429271324814
    lift_coefficient: 1.3026627911124973
    aero_power_W: 0.13662760049691078
    damping_power_W: 0.0021806674218709256
    input_power_W: 0.1388201719681636
    rotation_amplitude_deg: 68.4063025667432
    alpha_midstroke_deg: 24.69045046388104
    flip_phase_deg: -19.902010487020558
    flip_duration: 0.14375
    floquet_multipliers:
    - [0.07279434785313613, 0.10117946557628515]
    - [0.07279434785313613, -0.10117946557628515]
    - [0.00203394736268627, 0.0]
    - [4.4885168369657757e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.575158215927876e-05}
  stable: true
  collocation_multipliers:
  - [0.07279434785313613, 0.10117946557628515]
  - [0.07279434785313613, -0.10117946557628515]
  - [0.00203394736268627, 0.0]
  - [4.4885168369657757e-07, 0.0]
  arclength: 13.962192945320528
  newton_iterations: 5
- parameter: 10.486461736888613
  frequency_hz: 10.4864617369
  initial_state: [0.716049247011866, -1.1261027874066207, 62.14264231498501, -1.4998015867043362]
  metrics:
    stroke_amplitude_deg: 70.77387896866958
    mean_lift_N: 0.03799872690943086
    mean_lift_gf: 3.874791790206733
    mean_drag_N: 0.022878978000546838
    lift_to_drag: 1.6608577056423866
    lift_coefficient: 1.308813200280835
    aero_power_W: 0.13963736479898792
    damping_power_W: 0.0021832903234209784
    input_power_W: 0.1418150287863012
    rotation_amplitude_deg: 68.40817054444763
    alpha_midstroke_deg: 24.71227104588758
    flip_phase_deg: -19.386949898596516
    flip_duration: 0.148
    floquet_multipliers:
    - [0.8910457822351646, 0.0]
    - [0.16646755331860574, 0.0]
    - [0.055934111226273495, 0.0]
    - [1.461059609118692e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.9673764874198386e-05}
  stable: true
  collocation_multipliers:
  - [0.8910457822351646, 0.0]
  - [0.16646755331860574, 0.0]
  - [0.055934111226273495, 0.0]
  - [1.461059609118692e-09, 0.0]
  arclength: 14.10391385496175
  newton_iterations: 8
- parameter: 10.506195644113868
  frequency_hz: 10.5061956441
  initial_state: [0.7114768809145908, -1.126130929800041, 62.506336563380685, -0.9237403210573715]
  metrics:
    stroke_amplitude_deg: 70.82395092559524
    mean_lift_N: 0.03821575620297524
    mean_lift_gf: 3.896922619138568
    mean_drag_N: 0.023001783560714462
    lift_to_drag: 1.661425780401014
    lift_coefficient: 1.3094947467837452
    aero_power_W: 0.14069893598360894
    damping_power_W: 0.002188617755397348
    input_power_W: 0.1428860627736807
    rotation_amplitude_deg: 68.41571877839043
    alpha_midstroke_deg: 24.650377277108724
    flip_phase_deg: -19.33662292462075
    flip_duration: 0.14900000000000002
    floquet_multipliers:
    - [0.030590340103938546, 0.11687357649561286]
    - [0.030590340103938546, -0.11687357649561286]
    - [0.047257886721406794, 0.0]
    - [1.736695095658067e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0434644895632496e-05}
  stable: true
  collocation_multipliers:
  - [0.030590340103938546, 0.11687357649561286]
  - [0.030590340103938546, -0.11687357649561286]
  - [0.047257886721406794, 0.0]
  - [1.736695095658067e-08, 0.0]
  arclength: 14.188946400746483
  newton_iterations: 6
- parameter: 10.522365683360386
  frequency_hz: 10.5223656834
  initial_state: [0.7076326689183361, -1.1261587930238435, 62.80368547598594, -0.2478957455900501]
  metrics:
    stroke_amplitude_deg: 70.8700822335615
    mean_lift_N: 0.038390808762005006
    mean_lift_gf: 3.914773012395161
    mean_drag_N: 0.023097055362577324
    lift_to_drag: 1.6621516535050251
    lift_coefficient: 1.3097462919691554
    aero_power_W: 0.14158919305785012
    damping_power_W: 0.002194265581375499
    input_power_W: 0.14378974893484797
    rotation_amplitude_deg: 68.41976939835969
    alpha_midstroke_deg: 24.66878576703666
    flip_phase_deg: -19.31991193732361
    flip_duration: 0.14925000000000002
    floquet_multipliers:
    - [0.20816523703864453, 0.09422218184363358]
    - [0.20816523703864453, -0.09422218184363358]
    - [0.029202964804756076, 0.0]
    - [8.10832725843242e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.3746481713431714e-05}
  stable: true
  collocation_multipliers:
  - [0.20816523703864453, 0.09422218184363358]
  - [0.20816523703864453, -0.09422218184363358]
  - [0.029202964804756076, 0.0]
  - [8.10832725843242e-09, 0.0]
  arclength: 14.273978946531216
  newton_iterations: 4
- parameter: 10.54254829563623
  frequency_hz: 10.5425482956
  initial_state: [0.7027299968048477, -1.1262273137146686, 63.1728607974977, 0.8123864018645289]
  metrics:
    stroke_amplitude_deg: 70.93072258494156
    mean_lift_N: 0.03860642023805608
    mean_lift_gf: 3.936759264178499
    mean_drag_N: 0.023214003931716277
    lift_to_drag: 1.6630659817072666
    lift_coefficient: 1.3098215706175218
    aero_power_W: 0.142724453782401
    damping_power_W: 0.002202628216100749
    input_power_W: 0.14493714374839461
    rotation_amplitude_deg: 68.43096763422659
    alpha_midstroke_deg: 24.668222293175628
    flip_phase_deg: -19.316580442914027
    flip_duration: 0.14975000000000002
    floquet_multipliers:
    - [0.16755402018970866, 0.10811680663481757]
    - [0.16755402018970866, -0.10811680663481757]
    - [0.01904037766000991, 0.0]
    - [1.6171655205076887e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.942147218194121e-05}
  stable: true
  collocation_multipliers:
  - [0.16755402018970866, 0.10811680663481757]
  - [0.16755402018970866, -0.10811680663481757]
  - [0.01904037766000991, 0.0]
  - [1.6171655205076887e-08, 0.0]
  arclength: 14.384521256051368
  newton_iterations: 5
- parameter: 10.564388868091156
  frequency_hz: 10.5643888681
  initial_state: [0.6967193111222864, -1.126427335441204, 63.57432790163067, 2.7839086567614637]
  metrics:
    stroke_amplitude_deg: 70.99371200912971
    mean_lift_N: 0.03883426280486818
    mean_lift_gf: 3.95999274011698
    mean_drag_N: 0.023349211195843607
    lift_to_drag: 1.6631937789736155
    lift_coefficient: 1.3097822772355976
    aero_power_W: 0.1440525272580122
    damping_power_W: 0.0022152283537512914
    input_power_W: 0.1462414952015112
    rotation_amplitude_deg: 68.44619813261534
    alpha_midstroke_deg: 24.70047180836481
    flip_phase_deg: -19.333164974117373
    flip_duration: 0.15000000000000002
    floquet_multipliers:
    - [0.00924465848326415, 0.08030161716943132]
    - [0.00924465848326415, -0.08030161716943132]
    - [0.022359701091191515, 0.0]
    - [8.044081562576399e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00017956880306864317}
  stable: true
  collocation_multipliers:
  - [0.00924465848326415, 0.08030161716943132]
  - [0.00924465848326415, -0.08030161716943132]
  - [0.022359701091191515, 0.0]
  - [8.044081562576399e-08, 0.0]
  arclength: 14.528226258427567
  newton_iterations: 5
- parameter: 10.598674964386879
  frequency_hz: 10.5986749644
  initial_state: [0.6886384049156615, -1.1267991452605832, 64.19335712718093, 4.466514812235941]
  metrics:
    stroke_amplitude_deg: 71.10427956021806
    mean_lift_N: 0.03919665700283375
    mean_lift_gf: 3.9969466640324423
    mean_drag_N: 0.0235312016899098
    lift_to_drag: 1.6657312074139123
    lift_coefficient: 1.309383824777294
    aero_power_W: 0.14593998628624277
    damping_power_W: 0.0022292220136134406
    input_power_W: 0.14818280557681332
    rotation_amplitude_deg: 68.46098011195997
    alpha_midstroke_deg: 24.6716437749051
    flip_phase_deg: -19.355120543689647
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.3822341226678898, 0.0]
    - [0.12243945906628415, 0.0]
    - [0.0014903458509897384, 0.0]
    - [1.6431288493281915e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.176015330643671e-05}
  stable: true
  collocation_multipliers:
  - [0.3822341226678898, 0.0]
  - [0.12243945906628415, 0.0]
  - [0.0014903458509897384, 0.0]
  - [1.6431288493281915e-07, 0.0]
  arclength: 14.715042761516626
  newton_iterations: 5
- parameter: 10.641007045323308
  frequency_hz: 10.6410070453
  initial_state: [0.677570558010554, -1.1278049040440892, 64.95058157377946, 8.00940400810473]
  metrics:
    stroke_amplitude_deg: 71.23266711707217
    mean_lift_N: 0.039633249817161015
    mean_lift_gf: 4.04146674115636
    mean_drag_N: 0.023766184079062655
    lift_to_drag: 1.667632030674912
    lift_coefficient: 1.3087249533318612
    aero_power_W: 0.14840069041740145
    damping_power_W: 0.002251529266427328
    input_power_W: 0.15065719857840956
    rotation_amplitude_deg: 68.48527504597727
    alpha_midstroke_deg: 24.708061227764883
    flip_phase_deg: -19.409515639629895
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.08790174213124366, 0.09652252259856789]
    - [0.08790174213124366, -0.09652252259856789]
    - [-9.429924827465041e-06, 2.4450376692290663e-05]
    - [-9.429924827465041e-06, -2.4450376692290663e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.3047837260790325e-05}
  stable: true
  collocation_multipliers:
  - [0.08790174213124366, 0.09652252259856789]
  - [0.08790174213124366, -0.09652252259856789]
  - [-9.429924827465041e-06, 2.4450376692290663e-05]
  - [-9.429924827465041e-06, -2.4450376692290663e-05]
  arclength: 14.957904215532402
  newton_iterations: 6
- parameter: 10.68002684649449
  frequency_hz: 10.6800268465
  initial_state: [0.6671146978749082, -1.1293181432083002, 65.63909071658027, 11.78253167827979]
  metrics:
    stroke_amplitude_deg: 71.3470168718925
    mean_lift_N: 0.04003018255607839
    mean_lift_gf: 4.081942616089938
    mean_drag_N: 0.023979778674142894
    lift_to_drag: 1.6693307765697791
    lift_coefficient: 1.3079881651651064
    aero_power_W: 0.15067452776288542
    damping_power_W: 0.0022728577658441967
    input_power_W: 0.1529421970787074
    rotation_amplitude_deg: 68.5118372428514
    alpha_midstroke_deg: 24.707865758622706
    flip_phase_deg: -19.468445936230562
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.3413291737323663, 0.0]
    - [0.1083100536359393, 0.0]
    - [0.004893884371818511, 0.0]
    - [5.9485462364097795e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.3924254530926076e-05}
  stable: true
  collocation_multipliers:
  - [0.3413291737323663, 0.0]
  - [0.1083100536359393, 0.0]
  - [0.004893884371818511, 0.0]
  - [5.9485462364097795e-08, 0.0]
  arclength: 15.200765669548177
  newton_iterations: 5
- parameter: 10.705053304660796
  frequency_hz: 10.7050533047
  initial_state: [0.6602105389390885, -1.130714597149371, 66.07385343381071, 14.595708437746701]
  metrics:
    stroke_amplitude_deg: 71.41587737932467
    mean_lift_N: 0.04028152467015356
    mean_lift_gf: 4.1075723789625975
    mean_drag_N: 0.02411608129508678
    lift_to_drag: 1.6703179997307522
    lift_coefficient: 1.3075287624412686
    aero_power_W: 0.15213751136900505
    damping_power_W: 0.0022869748884480827
    input_power_W: 0.15440784560096513
    rotation_amplitude_deg: 68.529820293425
    alpha_midstroke_deg: 24.678051478793737
    flip_phase_deg: -19.507626528837083
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.3873989242635084, 0.0]
    - [0.0976844661189973, 0.0]
    - [0.0063538457629092335, 0.0]
    - [4.739580038195503e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010777079638175889}
  stable: true
  collocation_multipliers:
  - [0.3873989242635084, 0.0]
  - [0.0976844661189973, 0.0]
  - [0.0063538457629092335, 0.0]
  - [4.739580038195503e-08, 0.0]
  arclength: 15.358625614658433
  newton_iterations: 6
- parameter: 10.730395709703448
  frequency_hz: 10.7303957097
  initial_state: [0.6533033238415181, -1.1322235836064332, 66.51696831674163, 17.203234371698187]
  metrics:
    stroke_amplitude_deg: 71.487811874214
    mean_lift_N: 0.04053534224841754
    mean_lift_gf: 4.133454568932055
    mean_drag_N: 0.024250011248649138
    lift_to_drag: 1.6715597297166445
    lift_coefficient: 1.3069257988056693
    aero_power_W: 0.15360247507985741
    damping_power_W: 0.002300894079949458
    input_power_W: 0.1558878466172159
    rotation_amplitude_deg: 68.54250603137397
    alpha_midstroke_deg: 24.634069521071293
    flip_phase_deg: -19.552342407319138
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.09613525706400704, 0.09488612258410836]
    - [0.09613525706400704, -0.09488612258410836]
    - [0.003509953666532554, 0.0]
    - [1.7568304994364118e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.957506584252508e-05}
  stable: true
  collocation_multipliers:
  - [0.09613525706400704, 0.09488612258410836]
  - [0.09613525706400704, -0.09488612258410836]
  - [0.003509953666532554, 0.0]
  - [1.7568304994364118e-07, 0.0]
  arclength: 15.516485559768688
  newton_iterations: 5
- parameter: 10.761879575065162
  frequency_hz: 10.7618795751
  initial_state: [0.6446796959636989, -1.1345988227807475, 67.05905626934067, 20.613635584806364]
  metrics:
    stroke_amplitude_deg: 71.57294267567974
    mean_lift_N: 0.040847541112348854
    mean_lift_gf: 4.1652899932544605
    mean_drag_N: 0.024412465064615148
    lift_to_drag: 1.6732247646533518
    lift_coefficient: 1.306184383364569
    aero_power_W: 0.1554031436627999
    damping_power_W: 0.002318051704002435
    input_power_W: 0.15771097031772685
    rotation_amplitude_deg: 68.56150475615917
    alpha_midstroke_deg: 24.697338996861863
    flip_phase_deg: -19.607550846354133
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.09270755600434818, 0.09523052276533857]
    - [0.09270755600434818, -0.09523052276533857]
    - [0.0020524433857625783, 0.0]
    - [3.033317929433177e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.483410161561227e-05}
  stable: true
  collocation_multipliers:
  - [0.09270755600434818, 0.09523052276533857]
  - [0.09270755600434818, -0.09523052276533857]
  - [0.0020524433857625783, 0.0]
  - [3.033317929433177e-07, 0.0]
  arclength: 15.721703488412018
  newton_iterations: 4
- parameter: 10.80367538890828
  frequency_hz: 10.8036753889
  initial_state: [0.6330602614190558, -1.1381341634582225, 67.84890641430184, 21.48915201401447]
  metrics:
    stroke_amplitude_deg: 71.68238756105978
    mean_lift_N: 0.04125690907908351
    mean_lift_gf: 4.207033908529774
    mean_drag_N: 0.024625398166392188
    lift_to_drag: 1.6753803857429352
    lift_coefficient: 1.3050924622898912
    aero_power_W: 0.15779327650804675
    damping_power_W: 0.0023413431975076258
    input_power_W: 0.16012612370833457
    rotation_amplitude_deg: 68.58922796916286
    alpha_midstroke_deg: 24.658563401844305
    flip_phase_deg: -19.686107743686378
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.282313407293105, 0.0]
    - [0.10430886781701387, 0.0]
    - [0.012855730695263102, 0.0]
    - [2.9301200570655788e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.305815830081474e-05}
  stable: true
  collocation_multipliers:
  - [0.282313407293105, 0.0]
  - [0.10430886781701387, 0.0]
  - [0.012855730695263102, 0.0]
  - [2.9301200570655788e-08, 0.0]
  arclength: 15.988486795648347
  newton_iterations: 5
- parameter: 10.830235975780228
  frequency_hz: 10.8302359758
  initial_state: [0.6255901262314328, -1.1402772312442488, 68.41686164420902, 18.309574218412873]
  metrics:
    stroke_amplitude_deg: 71.74866934797319
    mean_lift_N: 0.04151393665966253
    mean_lift_gf: 4.233243427639666
    mean_drag_N: 0.02475767573576659
    lift_to_drag: 1.676810743574314
    lift_coefficient: 1.3043764482795652
    aero_power_W: 0.15929407689796088
    damping_power_W: 0.002355823391281231
    input_power_W: 0.1616516113396873
    rotation_amplitude_deg: 68.59950665979804
    alpha_midstroke_deg: 24.642653736127574
    flip_phase_deg: -19.736531317763156
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.04413288714395125, 0.10518348064685494]
    - [0.04413288714395125, -0.10518348064685494]
    - [0.0015198098620495864, 0.0]
    - [5.442057660915945e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0584802904322854e-05}
  stable: true
  collocation_multipliers:
  - [0.04413288714395125, 0.10518348064685494]
  - [0.04413288714395125, -0.10518348064685494]
  - [0.0015198098620495864, 0.0]
  - [5.442057660915945e-07, 0.0]
  arclength: 16.16189594535196
  newton_iterations: 5
- parameter: 10.865990036413109
  frequency_hz: 10.8659900364
  initial_state: [0.6151639001833181, -1.1424927881203082, 69.26643719350075, 8.917388625779083]
  metrics:
    stroke_amplitude_deg: 71.82731892068648
    mean_lift_N: 0.041853984729602015
    mean_lift_gf: 4.26791868065058
    mean_drag_N: 0.024939076967585336
    lift_to_drag: 1.6782491502793746
    lift_coefficient: 1.3035613215084674
    aero_power_W: 0.16132187834335668
    damping_power_W: 0.002375983079630697
    input_power_W: 0.16369331652608998
    rotation_amplitude_deg: 68.62231274547541
    alpha_midstroke_deg: 24.628597929578294
    flip_phase_deg: -19.798931127772907
    flip_duration: 0.151
    floquet_multipliers:
    - [0.3709592587710595, 0.0]
    - [0.09006467920193711, 0.0]
    - [0.029546740710994928, 0.0]
    - [1.0273935570995978e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.7764706549080975e-05}
  stable: true
  collocation_multipliers:
  - [0.3709592587710595, 0.0]
  - [0.09006467920193711, 0.0]
  - [0.029546740710994928, 0.0]
  - [1.0273935570995978e-08, 0.0]
  arclength: 16.38732783996666
  newton_iterations: 5
- parameter: 10.888640141252118
  frequency_hz: 10.8886401413
  initial_state: [0.6086380327328765, -1.1430101526280927, 69.81172469342859, 1.9926374726112517]
  metrics:
    stroke_amplitude_deg: 71.87988645914983
    mean_lift_N: 0.042068674372187115
    mean_lift_gf: 4.289810931580827
    mean_drag_N: 0.02504890205503211
    lift_to_drag: 1.679461809534118
    lift_coefficient: 1.3028947778115874
    aero_power_W: 0.1625906551668037
    damping_power_W: 0.00238855721391709
    input_power_W: 0.16498272714112427
    rotation_amplitude_deg: 68.63645310004044
    alpha_midstroke_deg: 24.645024254956
    flip_phase_deg: -19.84507114398502
    flip_duration: 0.151
    floquet_multipliers:
    - [0.23885781105858847, 0.0]
    - [0.11022833173837379, 0.0]
    - [0.03657925549973339, 0.0]
    - [1.109962023673459e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.1303808370604022e-05}
  stable: true
  collocation_multipliers:
  - [0.23885781105858847, 0.0]
  - [0.11022833173837379, 0.0]
  - [0.03657925549973339, 0.0]
  - [1.109962023673459e-08, 0.0]
  arclength: 16.53385857146621
  newton_iterations: 5
- parameter: 10.917244123470335
  frequency_hz: 10.9172441235
  initial_state: [0.6001804899123435, -1.1427075540541491, 70.50823422842444, -7.854014357520663]
  metrics:
    stroke_amplitude_deg: 71.93966014510694
    mean_lift_N: 0.042335909540496715
    mean_lift_gf: 4.317061334961145
    mean_drag_N: 0.025188687153862833
    lift_to_drag: 1.680750937192225
    lift_coefficient: 1.302142933682338
    aero_power_W: 0.16419164222140847
    damping_power_W: 0.002404650261059695
    input_power_W: 0.16660060547911623
    rotation_amplitude_deg: 68.65352578694956
    alpha_midstroke_deg: 24.68610224699054
    flip_phase_deg: -19.899192647155026
    flip_duration: 0.151
    floquet_multipliers:
    - [0.12374323972391493, 0.07105880151324838]
    - [0.12374323972391493, -0.07105880151324838]
    - [0.03599313054367136, 0.0]
    - [1.476399879991017e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.588824113609583e-05}
  stable: true
  collocation_multipliers:
  - [0.12374323972391493, 0.07105880151324838]
  - [0.12374323972391493, -0.07105880151324838]
  - [0.03599313054367136, 0.0]
  - [1.476399879991017e-08, 0.0]
  arclength: 16.72434852241563
  newton_iterations: 5
- parameter: 10.953294899415127
  frequency_hz: 10.9532948994
  initial_state: [0.5891304897831475, -1.140514086823146, 71.34363936262197, -19.196086296733565]
  metrics:
    stroke_amplitude_deg: 72.0030735394077
    mean_lift_N: 0.042666169057572985
    mean_lift_gf: 4.3507384333664385
    mean_drag_N: 0.025366186978696834
    lift_to_drag: 1.6820095623124245
    lift_coefficient: 1.3013813829272427
    aero_power_W: 0.16620118372800935
    damping_power_W: 0.0024250772473112516
    input_power_W: 0.16862039133971046
    rotation_amplitude_deg: 68.67619698606318
    alpha_midstroke_deg: 24.603037524271446
    flip_phase_deg: -19.95962823591086
    flip_duration: 0.151
    floquet_multipliers:
    - [0.2176632044935262, 0.0]
    - [0.11088985675474719, 0.0]
    - [0.05421341693353508, 0.0]
    - [8.083872108383835e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.4809761521152125e-05}
  stable: true
  collocation_multipliers:
  - [0.2176632044935262, 0.0]
  - [0.11088985675474719, 0.0]
  - [0.05421341693353508, 0.0]
  - [8.083872108383835e-09, 0.0]
  arclength: 16.97198545864988
  newton_iterations: 4
- parameter: 10.976296717790486
  frequency_hz: 10.9762967178
  initial_state: [0.5819344066735808, -1.1382621339267927, 71.8107019097026, -23.538331019414915]
  metrics:
    stroke_amplitude_deg: 72.0392041316744
    mean_lift_N: 0.04287339173705272
    mean_lift_gf: 4.37186926596266
    mean_drag_N: 0.025480004109510897
    lift_to_drag: 1.6826289176715403
    lift_coefficient: 1.3009209979261631
    aero_power_W: 0.1674790363972013
    damping_power_W: 0.0024382841410440694
    input_power_W: 0.16989931221854115
    rotation_amplitude_deg: 68.6911500609469
    alpha_midstroke_deg: 24.66751377773735
    flip_phase_deg: -19.99732428234081
    flip_duration: 0.151
    floquet_multipliers:
    - [0.2707208969961087, 0.0]
    - [0.09901271141451602, 0.0]
    - [0.04413042340542435, 0.0]
    - [8.97959221740447e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010599407065903012}
  stable: true
  collocation_multipliers:
  - [0.2707208969961087, 0.0]
  - [0.09901271141451602, 0.0]
  - [0.04413042340542435, 0.0]
  - [8.97959221740447e-09, 0.0]
  arclength: 17.13294946720214
  newton_iterations: 5
- parameter: 11.00741429236033
  frequency_hz: 11.0074142924
  initial_state: [0.572249474130667, -1.1348829839218308, 72.3338558647197, -24.307801394711095]
  metrics:
    stroke_amplitude_deg: 72.08626349759733
    mean_lift_N: 0.04315130983566631
    mean_lift_gf: 4.400209025066288
    mean_drag_N: 0.02562972518558127
    lift_to_drag: 1.6836430950083814
    lift_coefficient: 1.3002620854362312
    aero_power_W: 0.16917876764503476
    damping_power_W: 0.002455549213099856
    input_power_W: 0.17161096351955124
    rotation_amplitude_deg: 68.70842657965996
    alpha_midstroke_deg: 24.682931005782418
    flip_phase_deg: -20.047612689522524
    flip_duration: 0.151
    floquet_multipliers:
    - [0.08905785807684385, 0.09631674669392637]
    - [0.08905785807684385, -0.09631674669392637]
    - [0.010390786765517818, 0.0]
    - [6.025426142664949e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013608302234554038}
  stable: true
  collocation_multipliers:
  - [0.08905785807684385, 0.09631674669392637]
  - [0.08905785807684385, -0.09631674669392637]
  - [0.010390786765517818, 0.0]
  - [6.025426142664949e-08, 0.0]
  arclength: 17.342202678320078
  newton_iterations: 6
- parameter: 11.037729910645638
  frequency_hz: 11.0377299106
  initial_state: [0.5628822794466676, -1.1319907543032468, 72.77391280019253, -21.539788713139224]
  metrics:
    stroke_amplitude_deg: 72.13384280846435
    mean_lift_N: 0.043419942084729365
    mean_lift_gf: 4.42760189103612
    mean_drag_N: 0.025769611450108497
    lift_to_drag: 1.6849280855007442
    lift_coefficient: 1.2994636849331893
    aero_power_W: 0.1708168735382553
    damping_power_W: 0.002472326207318838
    input_power_W: 0.17327141043144478
    rotation_amplitude_deg: 68.72321903666767
    alpha_midstroke_deg: 24.673002900429754
    flip_phase_deg: -20.104519046879776
    flip_duration: 0.151
    floquet_multipliers:
    - [0.08276237369602399, 0.10116584972405555]
    - [0.08276237369602399, -0.10116584972405555]
    - [0.008835023712624837, 0.0]
    - [6.776234225421262e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010266733608890556}
  stable: true
  collocation_multipliers:
  - [0.08276237369602399, 0.10116584972405555]
  - [0.08276237369602399, -0.10116584972405555]
  - [0.008835023712624837, 0.0]
  - [6.776234225421262e-08, 0.0]
  arclength: 17.551455889438017
  newton_iterations: 4
- parameter: 11.079434456758992
  frequency_hz: 11.0794344568
  initial_state: [0.5500627728253482, -1.1286817878725193, 73.3579527369537, -16.934134745440538]
  metrics:
    stroke_amplitude_deg: 72.19475891188043
    mean_lift_N: 0.04378512836948143
    mean_lift_gf: 4.464840528568005
    mean_drag_N: 0.025955585210095413
    lift_to_drag: 1.6869251074505238
    lift_coefficient: 1.2983526606956126
    aero_power_W: 0.17301930576193048
    damping_power_W: 0.002494338688085352
    input_power_W: 0.17552223844846004
    rotation_amplitude_deg: 68.74119874178704
    alpha_midstroke_deg: 24.6655016217645
    flip_phase_deg: -20.179768990856445
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.1380134008942892, 0.048198205175306465]
    - [0.1380134008942892, -0.048198205175306465]
    - [0.028017441727016215, 0.0]
    - [1.807224147583579e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.896244783671689e-05}
  stable: true
  collocation_multipliers:
  - [0.1380134008942892, 0.048198205175306465]
  - [0.1380134008942892, -0.048198205175306465]
  - [0.028017441727016215, 0.0]
  - [1.807224147583579e-08, 0.0]
  arclength: 17.823485063891336
  newton_iterations: 5
- parameter: 11.104421887873158
  frequency_hz: 11.1044218879
  initial_state: [0.5421781817776624, -1.127028644999806, 73.69858305795272, -13.759149960527761]
  metrics:
    stroke_amplitude_deg: 72.22446449274491
    mean_lift_N: 0.043999111393878285
    mean_lift_gf: 4.486660724495958
    mean_drag_N: 0.026068905216773384
    lift_to_drag: 1.6878005051615348
    lift_coefficient: 1.297764556382691
    aero_power_W: 0.17434130721998214
    damping_power_W: 0.0025080933187559577
    input_power_W: 0.1768567447760414
    rotation_amplitude_deg: 68.75973952876505
    alpha_midstroke_deg: 24.656648683948028
    flip_phase_deg: -20.22211625551944
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.12673550265312283, 0.06743892296804553]
    - [0.12673550265312283, -0.06743892296804553]
    - [0.01243498108257361, 0.0]
    - [3.8528871154901834e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.152647563770306e-05}
  stable: true
  collocation_multipliers:
  - [0.12673550265312283, 0.06743892296804553]
  - [0.12673550265312283, -0.06743892296804553]
  - [0.01243498108257361, 0.0]
  - [3.8528871154901834e-08, 0.0]
  arclength: 18.000304027285996
  newton_iterations: 4
- parameter: 11.137298791983957
  frequency_hz: 11.137298792
  initial_state: [0.5315539515618123, -1.1253220569331572, 74.13398343481386, -9.035484690191884]
  metrics:
    stroke_amplitude_deg: 72.2540707443522
    mean_lift_N: 0.044274638307960384
    mean_lift_gf: 4.514756650636087
    mean_drag_N: 0.026217770713800145
    lift_to_drag: 1.688726276206837
    lift_coefficient: 1.2971291255922355
    aero_power_W: 0.17605785156559306
    damping_power_W: 0.0025258775492639505
    input_power_W: 0.17859047987351453
    rotation_amplitude_deg: 68.77507695112654
    alpha_midstroke_deg: 24.626170509225826
    flip_phase_deg: -20.271992432359134
    flip_duration: 0.1505
    floquet_multipliers:
    - [0.08821905618673731, 0.09579322064269703]
    - [0.08821905618673731, -0.09579322064269703]
    - [0.007293320623466505, 0.0]
    - [8.488122430017569e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.7800215679502135e-05}
  stable: true
  collocation_multipliers:
  - [0.08821905618673731, 0.09579322064269703]
  - [0.08821905618673731, -0.09579322064269703]
  - [0.007293320623466505, 0.0]
  - [8.488122430017569e-08, 0.0]
  arclength: 18.23016867969905
  newton_iterations: 5
- parameter: 11.182873979936355
  frequency_hz: 11.1828739799
  initial_state: [0.5169866197882313, -1.1242259542633275, 74.72865608503385, -2.1343236582164917]
  metrics:
    stroke_amplitude_deg: 72.29343490985963
    mean_lift_N: 0.0446514009868869
    mean_lift_gf: 4.553175751850723
    mean_drag_N: 0.02641614139068528
    lift_to_drag: 1.690307464913541
    lift_coefficient: 1.2961136345757418
    aero_power_W: 0.17839071421684485
    damping_power_W: 0.0025500011422786993
    input_power_W: 0.1809583134813324
    rotation_amplitude_deg: 68.79776108676543
    alpha_midstroke_deg: 24.627427881258587
    flip_phase_deg: -20.344526631014862
    flip_duration: 0.1505
    floquet_multipliers:
    - [0.09969160263178942, 0.08893312813447499]
    - [0.09969160263178942, -0.08893312813447499]
    - [0.011809322219243915, 0.0]
    - [5.101752334305099e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.724959229719393e-05}
  stable: true
  collocation_multipliers:
  - [0.09969160263178942, 0.08893312813447499]
  - [0.09969160263178942, -0.08893312813447499]
  - [0.011809322219243915, 0.0]
  - [5.101752334305099e-08, 0.0]
  arclength: 18.528992727836023
  newton_iterations: 5
- parameter: 11.210147642149872
  frequency_hz: 11.2101476421
  initial_state: [0.5078049436540372, -1.124286107793818, 75.06448241408853, 2.8807635059118115]
  metrics:
    stroke_amplitude_deg: 72.30036877175931
    mean_lift_N: 0.044867089621095896
    mean_lift_gf: 4.575169871576522
    mean_drag_N: 0.02654048771478402
    lift_to_drag: 1.6905148881685128
    lift_coefficient: 1.2957964343377357
    aero_power_W: 0.17978008243242602
    damping_power_W: 0.002564916110426502
    input_power_W: 0.1823416767192662
    rotation_amplitude_deg: 68.81347133035258
    alpha_midstroke_deg: 24.61887317491892
    flip_phase_deg: -20.37635094157814
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.052969961972876706, 0.11081210048514241]
    - [0.052969961972876706, -0.11081210048514241]
    - [1.9367480388479873e-05, 1.874726187458392e-05]
    - [1.9367480388479873e-05, -1.874726187458392e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.8217577276233772e-05}
  stable: true
  collocation_multipliers:
  - [0.052969961972876706, 0.11081210048514241]
  - [0.052969961972876706, -0.11081210048514241]
  - [1.9367480388479873e-05, 1.874726187458392e-05]
  - [1.9367480388479873e-05, -1.874726187458392e-05]
  arclength: 18.723228359125056
  newton_iterations: 5
- parameter: 11.250612609667414
  frequency_hz: 11.2506126097
  initial_state: [0.49462030337201995, -1.1255012834121, 75.57383926510751, 10.017446991322874]
  metrics:
    stroke_amplitude_deg: 72.3218781238306
    mean_lift_N: 0.045187668479429635
    mean_lift_gf: 4.607859817514608
    mean_drag_N: 0.026711840832417167
    lift_to_drag: 1.6916718231036487
    lift_coefficient: 1.2949135386216182
    aero_power_W: 0.18179597888623206
    damping_power_W: 0.0025861501194983077
    input_power_W: 0.184386941218454
    rotation_amplitude_deg: 68.83060579359639
    alpha_midstroke_deg: 24.630358252592604
    flip_phase_deg: -20.438665703607665
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.1713027057070593, 0.0]
    - [0.1297770186967147, 0.0]
    - [0.03369985389896479, 0.0]
    - [1.4592850613708865e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.609844651600144e-05}
  stable: true
  collocation_multipliers:
  - [0.1713027057070593, 0.0]
  - [0.1297770186967147, 0.0]
  - [0.03369985389896479, 0.0]
  - [1.4592850613708865e-08, 0.0]
  arclength: 18.975734679800798
  newton_iterations: 6
- parameter: 11.287075095332462
  frequency_hz: 11.2870750953
  initial_state: [0.48250070554687696, -1.127950373644727, 76.00595549152865, 17.490431325692917]
  metrics:
    stroke_amplitude_deg: 72.32438914477879
    mean_lift_N: 0.045467197426637365
    mean_lift_gf: 4.636363837461046
    mean_drag_N: 0.02686701622182769
    lift_to_drag: 1.6923054294990245
    lift_coefficient: 1.294429431550971
    aero_power_W: 0.18356476483693962
    damping_power_W: 0.0026046869091077883
    input_power_W: 0.18617154236604694
    rotation_amplitude_deg: 68.84777382617999
    alpha_midstroke_deg: 24.590034131489123
    flip_phase_deg: -20.479661396819417
    flip_duration: 0.151
    floquet_multipliers:
    - [0.11535174156922844, 0.07479071440075061]
    - [0.11535174156922844, -0.07479071440075061]
    - [0.004067075179526428, 0.0]
    - [1.4711763967531234e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1229535797792385e-05}
  stable: true
  collocation_multipliers:
  - [0.11535174156922844, 0.07479071440075061]
  - [0.11535174156922844, -0.07479071440075061]
  - [0.004067075179526428, 0.0]
  - [1.4711763967531234e-07, 0.0]
  arclength: 19.22824100047654
  newton_iterations: 5
- parameter: 11.336971385665693
  frequency_hz: 11.3369713857
  initial_state: [0.46583320789485444, -1.1333446980051913, 76.5972952398971, 28.064968301857363]
  metrics:
    stroke_amplitude_deg: 72.32438985156539
    mean_lift_N: 0.045840568687390316
    mean_lift_gf: 4.674437110266025
    mean_drag_N: 0.02707222430043474
    lift_to_drag: 1.6932693885317058
    lift_coefficient: 1.2935967325112547
    aero_power_W: 0.1859527185822557
    damping_power_W: 0.0026304538378082096
    input_power_W: 0.188583042674008
    rotation_amplitude_deg: 68.87417207583582
    alpha_midstroke_deg: 24.62778967802807
    flip_phase_deg: -20.544475586066607
    flip_duration: 0.151
    floquet_multipliers:
    - [0.10535850836628, 0.08335660653159303]
    - [0.10535850836628, -0.08335660653159303]
    - [0.016768340481376293, 0.0]
    - [3.822677909949734e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.880048920634163e-07}
  stable: true
  collocation_multipliers:
  - [0.10535850836628, 0.08335660653159303]
  - [0.10535850836628, -0.08335660653159303]
  - [0.016768340481376293, 0.0]
  - [3.822677909949734e-08, 0.0]
  arclength: 19.556499217355004
  newton_iterations: 6
- parameter: 11.386337931390017
  frequency_hz: 11.3863379314
  initial_state: [0.4491342404438422, -1.1407871800025937, 77.32399385820094, 31.122667020141673]
  metrics:
    stroke_amplitude_deg: 72.31016414221982
    mean_lift_N: 0.046196872389674806
    mean_lift_gf: 4.71076997646238
    mean_drag_N: 0.02727165002272551
    lift_to_drag: 1.6939522306563364
    lift_coefficient: 1.2928802837008762
    aero_power_W: 0.18825238476608855
    damping_power_W: 0.002655551179079476
    input_power_W: 0.19090203077157886
    rotation_amplitude_deg: 68.8965493948011
    alpha_midstroke_deg: 24.66267849051557
    flip_phase_deg: -20.60201393736446
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.04614873485060479, 0.10610368951716735]
    - [0.04614873485060479, -0.10610368951716735]
    - [0.0015378528573365632, 0.0]
    - [5.664824652515563e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.093300561183444e-05}
  stable: true
  collocation_multipliers:
  - [0.04614873485060479, 0.10610368951716735]
  - [0.04614873485060479, -0.10610368951716735]
  - [0.0015378528573365632, 0.0]
  - [5.664824652515563e-07, 0.0]
  arclength: 19.884757434233467
  newton_iterations: 5
- parameter: 11.420974651150207
  frequency_hz: 11.4209746512
  initial_state: [0.4373637716551531, -1.145308437662804, 78.06083585379733, 19.92256480354851]
  metrics:
    stroke_amplitude_deg: 72.29054807060903
    mean_lift_N: 0.046439592986890016
    mean_lift_gf: 4.7355205892827845
    mean_drag_N: 0.027409098591864668
    lift_to_drag: 1.6943130337264654
    lift_coefficient: 1.2925031373985088
    aero_power_W: 0.18981171304270028
    damping_power_W: 0.0026723967230366
    input_power_W: 0.19247585402597484
    rotation_amplitude_deg: 68.91246230713492
    alpha_midstroke_deg: 24.589913528598554
    flip_phase_deg: -20.6339515217695
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.3331229377453342, 0.0]
    - [0.16662575274714905, 0.0]
    - [0.08366418317104243, 0.0]
    - [2.3755583067223834e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.289233994478766e-05}
  stable: true
  collocation_multipliers:
  - [0.3331229377453342, 0.0]
  - [0.16662575274714905, 0.0]
  - [0.08366418317104243, 0.0]
  - [2.3755583067223834e-09, 0.0]
  arclength: 20.09812527520447
  newton_iterations: 6
- parameter: 11.45490699424427
  frequency_hz: 11.4549069942
  initial_state: [0.42585571616558193, -1.1471537791182136, 78.87521836417689, 2.100566805591384]
  metrics:
    stroke_amplitude_deg: 72.27283887627866
    mean_lift_N: 0.04667410695992817
    mean_lift_gf: 4.759434359330472
    mean_drag_N: 0.027537328601761245
    lift_to_drag: 1.6949395358903103
    lift_coefficient: 1.29197831762815
    aero_power_W: 0.19131099197970539
    damping_power_W: 0.002688707527190054
    input_power_W: 0.19400262231632076
    rotation_amplitude_deg: 68.924234232504
    alpha_midstroke_deg: 24.58904064531608
    flip_phase_deg: -20.672038081338492
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.21523254111310963, 0.0]
    - [0.10767513263609463, 0.0]
    - [0.021681305037038256, 0.0]
    - [2.4144876684762328e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.506582431940135e-05}
  stable: true
  collocation_multipliers:
  - [0.21523254111310963, 0.0]
  - [0.10767513263609463, 0.0]
  - [0.021681305037038256, 0.0]
  - [2.4144876684762328e-08, 0.0]
  arclength: 20.311493116175473
  newton_iterations: 5
- parameter: 11.494470823319181
  frequency_hz: 11.4944708233
  initial_state: [0.4119037307244609, -1.145306075284788, 79.81370875448133, -20.989151723451826]
  metrics:
    stroke_amplitude_deg: 72.23731139246023
    mean_lift_N: 0.046934202634444894
    mean_lift_gf: 4.785956736953485
    mean_drag_N: 0.02768828258492121
    lift_to_drag: 1.6950925898164892
    lift_coefficient: 1.2915193092506707
    aero_power_W: 0.19303954505737492
    damping_power_W: 0.0027085754283515903
    input_power_W: 0.19573739964178516
    rotation_amplitude_deg: 68.94546226753819
    alpha_midstroke_deg: 24.649264993530917
    flip_phase_deg: -20.71262393777534
    flip_duration: 0.15175000000000002
    floquet_multipliers:
    - [0.2380611786781342, 0.0]
    - [0.10142062473115866, 0.0]
    - [0.0412121638668673, 0.0]
    - [1.2085374746264947e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.477156619515894e-05}
  stable: true
  collocation_multipliers:
  - [0.2380611786781342, 0.0]
  - [0.10142062473115866, 0.0]
  - [0.0412121638668673, 0.0]
  - [1.2085374746264947e-08, 0.0]
  arclength: 20.588871309437774
  newton_iterations: 5
- parameter: 11.520605841935605
  frequency_hz: 11.5206058419
  initial_state: [0.4029763856969459, -1.1420876851473025, 80.3231263356615, -31.633466794174304]
  metrics:
    stroke_amplitude_deg: 72.2167774555775
    mean_lift_N: 0.04710709269257059
    mean_lift_gf: 4.8035866164868315
    mean_drag_N: 0.02778180437646689
    lift_to_drag: 1.6956095455223044
    lift_coefficient: 1.2911361074267282
    aero_power_W: 0.19413035382373334
    damping_power_W: 0.002720285578172724
    input_power_W: 0.19686087019048193
    rotation_amplitude_deg: 68.94958263886055
    alpha_midstroke_deg: 24.58140319312146
    flip_phase_deg: -20.73862461336965
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.2109098530510031, 0.0]
    - [0.10806600903924772, 0.0]
    - [0.03146859267178463, 0.0]
    - [1.7522700095570226e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.1969640111663216e-05}
  stable: true
  collocation_multipliers:
  - [0.2109098530510031, 0.0]
  - [0.10806600903924772, 0.0]
  - [0.03146859267178463, 0.0]
  - [1.7522700095570226e-08, 0.0]
  arclength: 20.76916713505827
  newton_iterations: 4
- parameter: 11.553502966347988
  frequency_hz: 11.5535029663
  initial_state: [0.39116519322144055, -1.1363331402201124, 80.7799714551124, -36.66813109071094]
  metrics:
    stroke_amplitude_deg: 72.17454291278693
    mean_lift_N: 0.04731125820606788
    mean_lift_gf: 4.824405704911247
    mean_drag_N: 0.02790473548449151
    lift_to_drag: 1.6954562508704605
    lift_coefficient: 1.2908673741921308
    aero_power_W: 0.19550850134663178
    damping_power_W: 0.002736550650084287
    input_power_W: 0.19823444314368177
    rotation_amplitude_deg: 68.96665912935252
    alpha_midstroke_deg: 24.603694374257266
    flip_phase_deg: -20.76502158443966
    flip_duration: 0.15225
    floquet_multipliers:
    - [0.19350765261716027, 0.0]
    - [0.11423120560927776, 0.0]
    - [0.04004443780527182, 0.0]
    - [1.3307431313837946e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.351669904612218e-05}
  stable: true
  collocation_multipliers:
  - [0.19350765261716027, 0.0]
  - [0.11423120560927776, 0.0]
  - [0.04004443780527182, 0.0]
  - [1.3307431313837946e-08, 0.0]
  arclength: 21.003551708364917
  newton_iterations: 4
- parameter: 11.598103828583017
  frequency_hz: 11.5981038286
  initial_state: [0.3752611649584628, -1.1289219580777572, 81.12990704123024, -30.15544006537333]
  metrics:
    stroke_amplitude_deg: 72.11332467021562
    mean_lift_N: 0.04758094653005594
    mean_lift_gf: 4.8519062605533945
    mean_drag_N: 0.028063514314881126
    lift_to_drag: 1.695473560302652
    lift_coefficient: 1.2904483503749173
    aero_power_W: 0.19730489838306225
    damping_power_W: 0.0027575409850826324
    input_power_W: 0.200049205526513
    rotation_amplitude_deg: 68.9849778614174
    alpha_midstroke_deg: 24.57647244635199
    flip_phase_deg: -20.801870605474313
    flip_duration: 0.15225
    floquet_multipliers:
    - [0.12008865487520558, 0.0609466701734748]
    - [0.12008865487520558, -0.0609466701734748]
    - [0.008956093078066272, 0.0]
    - [8.083979023485547e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.615293270997674e-05}
  stable: true
  collocation_multipliers:
  - [0.12008865487520558, 0.0609466701734748]
  - [0.12008865487520558, -0.0609466701734748]
  - [0.008956093078066272, 0.0]
  - [8.083979023485547e-08, 0.0]
  arclength: 21.308251653663554
  newton_iterations: 5
- parameter: 11.626008469987758
  frequency_hz: 11.62600847
  initial_state: [0.36532652941357846, -1.125088749466476, 81.32644407373382, -25.011559883423914]
  metrics:
    stroke_amplitude_deg: 72.06979251342085
    mean_lift_N: 0.04774438206017359
    mean_lift_gf: 4.868572046537155
    mean_drag_N: 0.028161155324784696
    lift_to_drag: 1.6953985555469613
    lift_coefficient: 1.2902296989610704
    aero_power_W: 0.19839803464786632
    damping_power_W: 0.0027704898217548223
    input_power_W: 0.2011491592148497
    rotation_amplitude_deg: 68.99631435232551
    alpha_midstroke_deg: 24.582420454583296
    flip_phase_deg: -20.821176683416645
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.2539976418752232, 0.0]
    - [0.09402569587322476, 0.0]
    - [0.05675691916311434, 0.0]
    - [9.575567806565306e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.627310821004943e-05}
  stable: true
  collocation_multipliers:
  - [0.2539976418752232, 0.0]
  - [0.09402569587322476, 0.0]
  - [0.05675691916311434, 0.0]
  - [9.575567806565306e-09, 0.0]
  arclength: 21.50630661810767
  newton_iterations: 5
- parameter: 11.664217731913162
  frequency_hz: 11.6642177319
  initial_state: [0.3519256852098454, -1.121231006109158, 81.60131583895676, -17.729800680255263]
  metrics:
    stroke_amplitude_deg: 72.01389527112208
    mean_lift_N: 0.04796621732483487
    mean_lift_gf: 4.891192948135691
    mean_drag_N: 0.028286221556575154
    lift_to_drag: 1.695744948787092
    lift_coefficient: 1.2897460327537953
    aero_power_W: 0.1998511290956792
    damping_power_W: 0.0027875714886954218
    input_power_W: 0.20263968203709753
    rotation_amplitude_deg: 69.00698896902402
    alpha_midstroke_deg: 24.592512980011993
    flip_phase_deg: -20.856100765144205
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.1162967426154629, 0.0677896154222398]
    - [0.1162967426154629, -0.0677896154222398]
    - [0.018986944257977256, 0.0]
    - [3.969547305340097e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.843339236637889e-06}
  stable: true
  collocation_multipliers:
  - [0.1162967426154629, 0.0677896154222398]
  - [0.1162967426154629, -0.0677896154222398]
  - [0.018986944257977256, 0.0]
  - [3.969547305340097e-08, 0.0]
  arclength: 21.763778071885017
  newton_iterations: 5
- parameter: 11.714133779656104
  frequency_hz: 11.7141337797
  initial_state: [0.3338659325532458, -1.1181275582887173, 81.91524919772672, -6.446440929269227]
  metrics:
    stroke_amplitude_deg: 71.91410727183448
    mean_lift_N: 0.048231954731817614
    mean_lift_gf: 4.918290622365192
    mean_drag_N: 0.028452448157542543
    lift_to_drag: 1.6951776685350595
    lift_coefficient: 1.289433319043309
    aero_power_W: 0.20169202049201346
    damping_power_W: 0.0028108944392591594
    input_power_W: 0.2044832958816674
    rotation_amplitude_deg: 69.02644321817085
    alpha_midstroke_deg: 24.616165181105092
    flip_phase_deg: -20.88872342472496
    flip_duration: 0.15325
    floquet_multipliers:
    - [0.04186096470481508, 0.07819787052912774]
    - [0.04186096470481508, -0.07819787052912774]
    - [0.0026277112575757103, 0.0]
    - [5.609077146020998e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.594450989572669e-05}
  stable: true
  collocation_multipliers:
  - [0.04186096470481508, 0.07819787052912774]
  - [0.04186096470481508, -0.07819787052912774]
  - [0.0026277112575757103, 0.0]
  - [5.609077146020998e-07, 0.0]
  arclength: 22.098490961795573
  newton_iterations: 6
- parameter: 11.741210219762669
  frequency_hz: 11.7412102198
  initial_state: [0.3241861402644772, -1.117684212024703, 82.08047538390673, 0.10178304461112445]
  metrics:
    stroke_amplitude_deg: 71.8583385235104
    mean_lift_N: 0.04837217072970941
    mean_lift_gf: 4.932588675002107
    mean_drag_N: 0.028537687258210452
    lift_to_drag: 1.6950277116724821
    lift_coefficient: 1.289223097100907
    aero_power_W: 0.20265228505867627
    damping_power_W: 0.0028231345685383476
    input_power_W: 0.20545419207667842
    rotation_amplitude_deg: 69.03374979071162
    alpha_midstroke_deg: 24.6192308797692
    flip_phase_deg: -20.907480801761736
    flip_duration: 0.15325
    floquet_multipliers:
    - [0.35047063173418763, 0.0]
    - [0.08614481182486756, 0.0]
    - [0.03804275943571526, 0.0]
    - [1.244766112120686e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010332011394675025}
  stable: true
  collocation_multipliers:
  - [0.35047063173418763, 0.0]
  - [0.08614481182486756, 0.0]
  - [0.03804275943571526, 0.0]
  - [1.244766112120686e-08, 0.0]
  arclength: 22.26584740675085
  newton_iterations: 5
- parameter: 11.774376782543719
  frequency_hz: 11.7743767825
  initial_state: [0.3127716175940011, -1.118322512663445, 82.309231742618, 7.661288752140666]
  metrics:
    stroke_amplitude_deg: 71.8042488872174
    mean_lift_N: 0.04855008906495577
    mean_lift_gf: 4.950731296105782
    mean_drag_N: 0.028631783287985595
    lift_to_drag: 1.6956711559537492
    lift_coefficient: 1.2886247147493264
    aero_power_W: 0.20380514047519313
    damping_power_W: 0.0028373229759368814
    input_power_W: 0.20665842249133004
    rotation_amplitude_deg: 69.04415761895174
    alpha_midstroke_deg: 24.60123484302345
    flip_phase_deg: -20.94467041447349
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.08919814917496954, 0.07351224967837364]
    - [0.08919814917496954, -0.07351224967837364]
    - [0.00025220210607247175, 0.0]
    - [4.401256916056026e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.722424282367693e-05}
  stable: true
  collocation_multipliers:
  - [0.08919814917496954, 0.07351224967837364]
  - [0.08919814917496954, -0.07351224967837364]
  - [0.00025220210607247175, 0.0]
  - [4.401256916056026e-06, 0.0]
  arclength: 22.48341078519271
  newton_iterations: 6
- parameter: 11.806062065735796
  frequency_hz: 11.8060620657
  initial_state: [0.3011586006730957, -1.1203340043405936, 82.47954787836996, 16.630270515411734]
  metrics:
    stroke_amplitude_deg: 71.72406835869415
    mean_lift_N: 0.048695616646195206
    mean_lift_gf: 4.965570979508314
    mean_drag_N: 0.02872968463602628
    lift_to_drag: 1.6949582727104553
    lift_coefficient: 1.2884349154770665
    aero_power_W: 0.20487451178548466
    damping_power_W: 0.002852311199225254
    input_power_W: 0.20772071097004913
    rotation_amplitude_deg: 69.0545477257784
    alpha_midstroke_deg: 24.64193776784252
    flip_phase_deg: -20.965547487243605
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.2848023287372172, 0.0]
    - [0.09478920310144542, 0.0]
    - [0.024684479198064744, 0.0]
    - [2.2272867807206412e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.942419478656052e-05}
  stable: true
  collocation_multipliers:
  - [0.2848023287372172, 0.0]
  - [0.09478920310144542, 0.0]
  - [0.024684479198064744, 0.0]
  - [2.2272867807206412e-08, 0.0]
  arclength: 22.70097416363457
  newton_iterations: 5
- parameter: 11.84806292838128
  frequency_hz: 11.8480629284
  initial_state: [0.28613283195051403, -1.1250939105868396, 82.71482360270309, 28.70463170322678]
  metrics:
    stroke_amplitude_deg: 71.62379515487972
    mean_lift_N: 0.048888963757498016
    mean_lift_gf: 4.985286897921106
    mean_drag_N: 0.028847603527302302
    lift_to_drag: 1.6947322404520682
    lift_coefficient: 1.2879945938015323
    aero_power_W: 0.2062355493194628
    damping_power_W: 0.0028712556751422378
    input_power_W: 0.20910637280833538
    rotation_amplitude_deg: 69.06876740945906
    alpha_midstroke_deg: 24.589269683588853
    flip_phase_deg: -21.00145460670932
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.2631660408458515, 0.0]
    - [0.09617006684567268, 0.0]
    - [0.0035636304632175857, 0.0]
    - [1.69840508244394e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.066824955440365e-06}
  stable: true
  collocation_multipliers:
  - [0.2631660408458515, 0.0]
  - [0.09617006684567268, 0.0]
  - [0.0035636304632175857, 0.0]
  - [1.69840508244394e-07, 0.0]
  arclength: 22.98380655560899
  newton_iterations: 5
- parameter: 11.873946366796751
  frequency_hz: 11.8739463668
  initial_state: [0.2770186591294629, -1.1292705801070955, 82.85755572187446, 36.477976879374786]
  metrics:
    stroke_amplitude_deg: 71.56189604693928
    mean_lift_N: 0.0490052107079907
    mean_lift_gf: 4.99714078793377
    mean_drag_N: 0.028916473318254258
    lift_to_drag: 1.6947160246216788
    lift_coefficient: 1.2876593586340555
    aero_power_W: 0.2070454329717142
    damping_power_W: 0.0028826579280808486
    input_power_W: 0.20993801880787766
    rotation_amplitude_deg: 69.07886031841953
    alpha_midstroke_deg: 24.661878171476108
    flip_phase_deg: -21.025456343342583
    flip_duration: 0.15375000000000003
    floquet_multipliers:
    - [0.1404446721309299, 0.01639200276839143]
    - [0.1404446721309299, -0.01639200276839143]
    - [0.007523159811736934, 0.0]
    - [1.0437256587713744e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.728971026293223e-05}
  stable: true
  collocation_multipliers:
  - [0.1404446721309299, 0.01639200276839143]
  - [0.1404446721309299, -0.01639200276839143]
  - [0.007523159811736934, 0.0]
  - [1.0437256587713744e-07, 0.0]
  arclength: 23.16764761039236
  newton_iterations: 5
- parameter: 11.906666340657042
  frequency_hz: 11.9066663407
  initial_state: [0.2650844746288067, -1.136445425216741, 83.03581567623031, 46.54817714797872]
  metrics:
    stroke_amplitude_deg: 71.47027588973086
    mean_lift_N: 0.049135159204942644
    mean_lift_gf: 5.01039184685317
    mean_drag_N: 0.02900416607163576
    lift_to_drag: 1.6940724681959989
    lift_coefficient: 1.2872818749046493
    aero_power_W: 0.2080476309033906
    damping_power_W: 0.002898363930119601
    input_power_W: 0.21094102416760588
    rotation_amplitude_deg: 69.08906510266175
    alpha_midstroke_deg: 24.635702597965434
    flip_phase_deg: -21.057992981015133
    flip_duration: 0.15375000000000003
    floquet_multipliers:
    - [0.12552584187219287, 0.03790694646823574]
    - [0.12552584187219287, -0.03790694646823574]
    - [0.0009324900535913716, 0.0]
    - [1.0378588437738168e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.3564244669489706e-05}
  stable: true
  collocation_multipliers:
  - [0.12552584187219287, 0.03790694646823574]
  - [0.12552584187219287, -0.03790694646823574]
  - [0.0009324900535913716, 0.0]
  - [1.0378588437738168e-06, 0.0]
  arclength: 23.406640981610746
  newton_iterations: 4
- parameter: 11.951654890199448
  frequency_hz: 11.9516548902
  initial_state: [0.2489893372718761, -1.1468503695726162, 83.67381666829904, 39.547563106734486]
  metrics:
    stroke_amplitude_deg: 71.34909330291563
    mean_lift_N: 0.04931149709436282
    mean_lift_gf: 5.028373307333577
    mean_drag_N: 0.02911121222011632
    lift_to_drag: 1.6939005054653058
    lift_coefficient: 1.2865532127277175
    aero_power_W: 0.20936029065053677
    damping_power_W: 0.0029190415571049228
    input_power_W: 0.21229058670726694
    rotation_amplitude_deg: 69.10153050196638
    alpha_midstroke_deg: 24.57656986140473
    flip_phase_deg: -21.112987722184954
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.34743738133774493, 0.0]
    - [0.09585324426226985, 0.0]
    - [-7.556258231793577e-06, 2.162909138733069e-05]
    - [-7.556258231793577e-06, -2.162909138733069e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.301459570023874e-05}
  stable: true
  collocation_multipliers:
  - [0.34743738133774493, 0.0]
  - [0.09585324426226985, 0.0]
  - [-7.556258231793577e-06, 2.162909138733069e-05]
  - [-7.556258231793577e-06, -2.162909138733069e-05]
  arclength: 23.717332364194643
  newton_iterations: 5
- parameter: 11.979388930483582
  frequency_hz: 11.9793889305
  initial_state: [0.2388530058028571, -1.1513457549272108, 84.30694439199418, 19.947148305388673]
  metrics:
    stroke_amplitude_deg: 71.26720525604891
    mean_lift_N: 0.049407554243291615
    mean_lift_gf: 5.038168410547089
    mean_drag_N: 0.02917324409221725
    lift_to_drag: 1.6935913636177478
    lift_coefficient: 1.2860478873009868
    aero_power_W: 0.21014171286714395
    damping_power_W: 0.002932724131306153
    input_power_W: 0.21308339183582672
    rotation_amplitude_deg: 69.11093750175583
    alpha_midstroke_deg: 24.643391563056895
    flip_phase_deg: -21.15372729246031
    flip_duration: 0.15325
    floquet_multipliers:
    - [0.33252227613889584, 0.0]
    - [0.09618344561577753, 0.0]
    - [0.0014371515278746559, 0.0]
    - [3.689642721151031e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.2025036768339714e-05}
  stable: true
  collocation_multipliers:
  - [0.33252227613889584, 0.0]
  - [0.09618344561577753, 0.0]
  - [0.0014371515278746559, 0.0]
  - [3.689642721151031e-07, 0.0]
  arclength: 23.919281762874178
  newton_iterations: 5
- parameter: 12.014269978879781
  frequency_hz: 12.0142699789
  initial_state: [0.22589600170829094, -1.1519158849733022, 85.21248881709657, -15.003781349341043]
  metrics:
    stroke_amplitude_deg: 71.15965206886031
    mean_lift_N: 0.049512152222281364
    mean_lift_gf: 5.048834436049146
    mean_drag_N: 0.029242852736780983
    lift_to_drag: 1.6931368723820206
    lift_coefficient: 1.2851741163265318
    aero_power_W: 0.21110145033385153
    damping_power_W: 0.002951631773965264
    input_power_W: 0.21404813583032697
    rotation_amplitude_deg: 69.12694341801075
    alpha_midstroke_deg: 24.622193648316532
    flip_phase_deg: -21.224829948109893
    flip_duration: 0.153
    floquet_multipliers:
    - [0.33865292333921304, 0.0]
    - [0.10126157427694678, 0.0]
    - [0.021292956246697126, 0.0]
    - [2.5679463711839574e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.3108248388279776e-05}
  stable: true
  collocation_multipliers:
  - [0.33865292333921304, 0.0]
  - [0.10126157427694678, 0.0]
  - [0.021292956246697126, 0.0]
  - [2.5679463711839574e-08, 0.0]
  arclength: 24.181815981157573
  newton_iterations: 4
- parameter: 12.061506139627749
  frequency_hz: 12.0615061396
  initial_state: [0.20822389987571174, -1.1427135534101651, 86.12836875476162, -50.73518557174813]
  metrics:
    stroke_amplitude_deg: 71.01794597658777
    mean_lift_N: 0.04963880944728754
    mean_lift_gf: 5.061749878632106
    mean_drag_N: 0.029317478122688687
    lift_to_drag: 1.6931473177726106
    lift_coefficient: 1.2834963233080643
    aero_power_W: 0.2123547574912913
    damping_power_W: 0.002978423124398002
    input_power_W: 0.21533108462734796
    rotation_amplitude_deg: 69.14617197094222
    alpha_midstroke_deg: 24.62802536945127
    flip_phase_deg: -21.357702000434557
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.2527428827520545, 0.0]
    - [0.0923764152327094, 0.0]
    - [0.05736522919663684, 0.0]
    - [1.4544839641676469e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.733793636726632e-06}
  stable: true
  collocation_multipliers:
  - [0.2527428827520545, 0.0]
  - [0.0923764152327094, 0.0]
  - [0.05736522919663684, 0.0]
  - [1.4544839641676469e-08, 0.0]
  arclength: 24.523110464925985
  newton_iterations: 7
- parameter: 12.084880584403384
  frequency_hz: 12.0848805844
  initial_state: [0.19928709451648907, -1.1352394520007858, 86.28249715803548, -54.06249669730012]
  metrics:
    stroke_amplitude_deg: 70.94874915355771
    mean_lift_N: 0.049682306099376725
    mean_lift_gf: 5.066185302766666
    mean_drag_N: 0.029338298464805287
    lift_to_drag: 1.6934283410803952
    lift_coefficient: 1.282153742891537
    aero_power_W: 0.212969320942082
    damping_power_W: 0.0029942321499766803
    input_power_W: 0.21596302145364193
    rotation_amplitude_deg: 69.158832501315
    alpha_midstroke_deg: 24.672863281727746
    flip_phase_deg: -21.465460508904297
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.4582236561864295, 0.0]
    - [0.10197210764847742, 0.0]
    - [0.08311853530863532, 0.0]
    - [5.155341826640432e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.461710403848205e-06}
  stable: true
  collocation_multipliers:
  - [0.4582236561864295, 0.0]
  - [0.10197210764847742, 0.0]
  - [0.08311853530863532, 0.0]
  - [5.155341826640432e-09, 0.0]
  arclength: 24.727887155187034
  newton_iterations: 4
- parameter: 12.351090281742747
  frequency_hz: 12.3510902817
  initial_state: [0.1028930536953927, -1.1064246375338527, 85.77700898250426, 24.823626826289196]
  metrics:
    stroke_amplitude_deg: 69.7565442780767
    mean_lift_N: 0.04989013468858913
    mean_lift_gf: 5.087377920960688
    mean_drag_N: 0.029526971552720507
    lift_to_drag: 1.6896461799175757
    lift_coefficient: 1.2751073227036454
    aero_power_W: 0.2174492477565511
    damping_power_W: 0.0031190684890822773
    input_power_W: 0.22057671599250248
    rotation_amplitude_deg: 69.24649716658637
    alpha_midstroke_deg: 24.663354361834415
    flip_phase_deg: -22.350421479640108
    flip_duration: 0.153
    floquet_multipliers:
    - [0.1989780090461757, 0.0]
    - [0.12561693472271646, 0.0]
    - [0.0855782296198598, 0.0]
    - [1.5202171594304724e-08, 0.0]
    stable: true
    periodicity_residual: 0.000994429329595081
  verification: {status: verified, energy_balance_error: 3.8080841086473216e-05}
  stable: true
  collocation_multipliers:
  - [0.1677069531369877, 0.0]
  - [0.145100664602088, 0.0]
  - [0.05005920218839585, 0.0]
  - [2.7365592059339132e-08, 0.0]
  arclength: 24.994096852526397
  newton_iterations: 3
- parameter: 12.409987897956393
  frequency_hz: 12.409987898
  initial_state: [0.08289809698614199, -1.1157848685600706, 85.69681625516868, 44.11852238200243]
  metrics:
    stroke_amplitude_deg: 69.44844244767383
    mean_lift_N: 0.0499678623018893
    mean_lift_gf: 5.095303931708514
    mean_drag_N: 0.029624270630474
    lift_to_drag: 1.6867204234384823
    lift_coefficient: 1.2762495593958934
    aero_power_W: 0.21798868079027642
    damping_power_W: 0.003132113947859538
    input_power_W: 0.2211440104493665
    rotation_amplitude_deg: 69.24749667146557
    alpha_midstroke_deg: 24.684071807656274
    flip_phase_deg: -22.29314203949742
    flip_duration: 0.155
    floquet_multipliers:
    - [0.18081595812719486, 0.0]
    - [0.13029988094507486, 0.0]
    - [0.032198073530936885, 0.0]
    - [4.4080100566386104e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010498005884654103}
  stable: true
  collocation_multipliers:
  - [0.18081595812719486, 0.0]
  - [0.13029988094507486, 0.0]
  - [0.032198073530936885, 0.0]
  - [4.4080100566386104e-08, 0.0]
  arclength: 25.340169459067567
  newton_iterations: 5
- parameter: 12.445358475225737
  frequency_hz: 12.4453584752
  initial_state: [0.07059558250829462, -1.1247260217643362, 85.5988902295893, 57.38350404333743]
  metrics:
    stroke_amplitude_deg: 69.23352721930235
    mean_lift_N: 0.049985665008414254
    mean_lift_gf: 5.097119302556353
    mean_drag_N: 0.029686975943056297
    lift_to_drag: 1.6837573858749924
    lift_coefficient: 1.2773511648578222
    aero_power_W: 0.21820627833635792
    damping_power_W: 0.0031400739313763824
    input_power_W: 0.22133155111748182
    rotation_amplitude_deg: 69.25189926190785
    alpha_midstroke_deg: 24.647267713123846
    flip_phase_deg: -22.239102951886355
    flip_duration: 0.15625000000000003
    floquet_multipliers:
    - [0.29263966592934715, 0.0]
    - [0.2531458179837246, 0.0]
    - [0.10937552191212083, 0.0]
    - [4.701492585252061e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.68732052784738e-05}
  stable: true
  collocation_multipliers:
  - [0.29263966592934715, 0.0]
  - [0.2531458179837246, 0.0]
  - [0.10937552191212083, 0.0]
  - [4.701492585252061e-09, 0.0]
  arclength: 25.56511665331933
  newton_iterations: 5
- parameter: 12.496986466808652
  frequency_hz: 12.4969864668
  initial_state: [0.05322520828710638, -1.1409164287533748, 85.57323760140837, 72.75563481980645]
  metrics:
    stroke_amplitude_deg: 68.94039031063302
    mean_lift_N: 0.050019195884245776
    mean_lift_gf: 5.100538500328428
    mean_drag_N: 0.02976109375920174
    lift_to_drag: 1.6806907800147801
    lift_coefficient: 1.2784719444813373
    aero_power_W: 0.21848793671737837
    damping_power_W: 0.003151239643389435
    input_power_W: 0.2216265768555195
    rotation_amplitude_deg: 69.25167176267388
    alpha_midstroke_deg: 24.64473634061409
    flip_phase_deg: -22.179393704270286
    flip_duration: 0.158
    floquet_multipliers:
    - [0.14098531895741767, 0.04412467227395193]
    - [0.14098531895741767, -0.04412467227395193]
    - [0.01100646052952911, 0.0]
    - [1.6743202605569827e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.685015500877131e-05}
  stable: true
  collocation_multipliers:
  - [0.14098531895741767, 0.04412467227395193]
  - [0.14098531895741767, -0.04412467227395193]
  - [0.01100646052952911, 0.0]
  - [1.6743202605569827e-07, 0.0]
  arclength: 25.857548005846617
  newton_iterations: 7
- parameter: 12.52577512337041
  frequency_hz: 12.5257751234
  initial_state: [0.04365570531507065, -1.1501179013740341, 85.88624466734996, 64.06094763907828]
  metrics:
    stroke_amplitude_deg: 68.78548494806252
    mean_lift_N: 0.050036069755788115
    mean_lift_gf: 5.102259156367171
    mean_drag_N: 0.02979484804770531
    lift_to_drag: 1.6793530772727572
    lift_coefficient: 1.2787714527342378
    aero_power_W: 0.2186346806658254
    damping_power_W: 0.003157925507053911
    input_power_W: 0.2217977530147508
    rotation_amplitude_deg: 69.25219381066282
    alpha_midstroke_deg: 24.693609692302495
    flip_phase_deg: -22.160942233304123
    flip_duration: 0.159
    floquet_multipliers:
    - [0.30052719256732574, 0.0]
    - [0.27876348172637244, 0.0]
    - [0.1081762480540761, 0.0]
    - [4.631882457419877e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.32051127729515e-05}
  stable: true
  collocation_multipliers:
  - [0.30052719256732574, 0.0]
  - [0.27876348172637244, 0.0]
  - [0.1081762480540761, 0.0]
  - [4.631882457419877e-09, 0.0]
  arclength: 26.033006817362992
  newton_iterations: 5
- parameter: 12.565219614961357
  frequency_hz: 12.565219615
  initial_state: [0.03032792818899507, -1.1590685552957665, 86.67436901140769, 26.51633039143428]
  metrics:
    stroke_amplitude_deg: 68.55277289531715
    mean_lift_N: 0.05003941763244067
    mean_lift_gf: 5.102600544777337
    mean_drag_N: 0.029840996090460828
    lift_to_drag: 1.6768682077752963
    lift_coefficient: 1.2794832300700898
    aero_power_W: 0.21874780345395656
    damping_power_W: 0.0031670548867292615
    input_power_W: 0.22191885553768825
    rotation_amplitude_deg: 69.25080745019214
    alpha_midstroke_deg: 24.732023378113066
    flip_phase_deg: -22.122154439154876
    flip_duration: 0.16
    floquet_multipliers:
    - [0.26614193258784336, 0.0]
    - [0.18334677075176478, 0.0]
    - [0.11027353138396002, 0.0]
    - [8.318949221504807e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.801197556083932e-05}
  stable: true
  collocation_multipliers:
  - [0.26614193258784336, 0.0]
  - [0.18334677075176478, 0.0]
  - [0.11027353138396002, 0.0]
  - [8.318949221504807e-09, 0.0]
  arclength: 26.261103272334278
  newton_iterations: 5
- parameter: 12.616084814455517
  frequency_hz: 12.6160848145
  initial_state: [0.012830352770271837, -1.1571317597454753, 87.83089780297259, -41.78179054580207]
  metrics:
    stroke_amplitude_deg: 68.23492851298853
    mean_lift_N: 0.05001815296417872
    mean_lift_gf: 5.100432152078306
    mean_drag_N: 0.029895061805202756
    lift_to_drag: 1.6731242534335173
    lift_coefficient: 1.280493976263382
    aero_power_W: 0.2187892812446322
    damping_power_W: 0.0031795401902879844
    input_power_W: 0.22194792874262353
    rotation_amplitude_deg: 69.25316635889119
    alpha_midstroke_deg: 24.68809574430458
    flip_phase_deg: -22.068804187369686
    flip_duration: 0.16125
    floquet_multipliers:
    - [0.20828442375780282, 0.0]
    - [0.11856648368788514, 0.0]
    - [0.02662135781604673, 0.0]
    - [7.157841509318586e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.413330601919162e-05}
  stable: true
  collocation_multipliers:
  - [0.20828442375780282, 0.0]
  - [0.11856648368788514, 0.0]
  - [0.02662135781604673, 0.0]
  - [7.157841509318586e-08, 0.0]
  arclength: 26.55762866379695
  newton_iterations: 6
- parameter: 12.663529397804037
  frequency_hz: 12.6635293978
  initial_state: [-0.003471654622978271, -1.1420991409354417, 88.37521647485083, -81.20962994015012]
  metrics:
    stroke_amplitude_deg: 67.94868009456636
    mean_lift_N: 0.04998878825942919
    mean_lift_gf: 5.097437785526066
    mean_drag_N: 0.02992771814486353
    lift_to_drag: 1.670317396650861
    lift_coefficient: 1.2808952198124801
    aero_power_W: 0.21878403837767063
    damping_power_W: 0.0031923274362297893
    input_power_W: 0.2219592272863872
    rotation_amplitude_deg: 69.25507478054455
    alpha_midstroke_deg: 24.65507755353924
    flip_phase_deg: -22.04813051560347
    flip_duration: 0.16175
    floquet_multipliers:
    - [0.12742904112786546, 0.03348469263081663]
    - [0.12742904112786546, -0.03348469263081663]
    - [0.0009909375551476543, 0.0]
    - [3.050572702260713e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.721475571324771e-05}
  stable: true
  collocation_multipliers:
  - [0.12742904112786546, 0.03348469263081663]
  - [0.12742904112786546, -0.03348469263081663]
  - [0.0009909375551476543, 0.0]
  - [3.050572702260713e-06, 0.0]
  arclength: 26.854154055259624
  newton_iterations: 5
- parameter: 12.693558606601309
  frequency_hz: 12.6935586066
  initial_state: [-0.013826350167272702, -1.1297246367362075, 88.22127717568092, -81.14662544915254]
  metrics:
    stroke_amplitude_deg: 67.76333043436797
    mean_lift_N: 0.04995710799214129
    mean_lift_gf: 5.094207297307571
    mean_drag_N: 0.02994143716337364
    lift_to_drag: 1.6684939911051484
    lift_coefficient: 1.2810131567073464
    aero_power_W: 0.218737740974297
    damping_power_W: 0.0032012348989717446
    input_power_W: 0.22192133251632368
    rotation_amplitude_deg: 69.25657222522133
    alpha_midstroke_deg: 24.712053043430082
    flip_phase_deg: -22.04484371526595
    flip_duration: 0.16175
    floquet_multipliers:
    - [0.202930143698249, 0.0]
    - [0.11380685770100919, 0.0]
    - [0.006093725863985167, 0.0]
    - [3.8580967629557535e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.950275327298626e-05}
  stable: true
  collocation_multipliers:
  - [0.202930143698249, 0.0]
  - [0.11380685770100919, 0.0]
  - [0.006093725863985167, 0.0]
  - [3.8580967629557535e-07, 0.0]
  arclength: 27.04689555971036
  newton_iterations: 5
- parameter: 12.730841126406514
  frequency_hz: 12.7308411264
  initial_state: [-0.026640797892174887, -1.11495349482522, 87.90063407804796, -74.40530783744887]
  metrics:
    stroke_amplitude_deg: 67.532058950784
    mean_lift_N: 0.049903624869487115
    mean_lift_gf: 5.088753536578456
    mean_drag_N: 0.029948068857909797
    lift_to_drag: 1.666338657970152
    lift_coefficient: 1.2808860189087328
    aero_power_W: 0.21864782601970167
    damping_power_W: 0.003213763164626784
    input_power_W: 0.22183921080898142
    rotation_amplitude_deg: 69.26175174910382
    alpha_midstroke_deg: 24.683200255210036
    flip_phase_deg: -22.059829551293035
    flip_duration: 0.16175
    floquet_multipliers:
    - [0.24858944006882455, 0.0]
    - [0.1090257000828188, 0.0]
    - [0.006100987450170094, 0.0]
    - [3.553414632691402e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010087655498517431}
  stable: true
  collocation_multipliers:
  - [0.24858944006882455, 0.0]
  - [0.1090257000828188, 0.0]
  - [0.006100987450170094, 0.0]
  - [3.553414632691402e-07, 0.0]
  arclength: 27.297459515496318
  newton_iterations: 5
- parameter: 12.779584244192696
  frequency_hz: 12.7795842442
  initial_state: [-0.043283311031469984, -1.0971566466852174, 87.46245347299478, -64.03754254034504]
  metrics:
    stroke_amplitude_deg: 67.2327112495886
    mean_lift_N: 0.0498068111312754
    mean_lift_gf: 5.078881282729107
    mean_drag_N: 0.029931209608937956
    lift_to_drag: 1.6640427093331456
    lift_coefficient: 1.279990090709173
    aero_power_W: 0.21847062055898508
    damping_power_W: 0.003232894364222139
    input_power_W: 0.22169437323990693
    rotation_amplitude_deg: 69.26766085445784
    alpha_midstroke_deg: 24.701961942867708
    flip_phase_deg: -22.130890592706802
    flip_duration: 0.16125
    floquet_multipliers:
    - [0.14072205607536448, 0.0]
    - [0.09512446010394413, 0.0]
    - [0.0017897122529094967, 0.0]
    - [2.6589023751772276e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.123552242980596e-05}
  stable: true
  collocation_multipliers:
  - [0.14072205607536448, 0.0]
  - [0.09512446010394413, 0.0]
  - [0.0017897122529094967, 0.0]
  - [2.6589023751772276e-06, 0.0]
  arclength: 27.623192658018063
  newton_iterations: 6
- parameter: 12.82275766762523
  frequency_hz: 12.8227576676
  initial_state: [-0.0582272128598175, -1.0823717987339445, 87.02410254200029, -52.422168363270266]
  metrics:
    stroke_amplitude_deg: 66.96921738508344
    mean_lift_N: 0.04966430115185815
    mean_lift_gf: 5.064349309076816
    mean_drag_N: 0.029869363829278475
    lift_to_drag: 1.6627170714354595
    lift_coefficient: 1.2777432132295055
    aero_power_W: 0.21827614068824647
    damping_power_W: 0.0032572995635976767
    input_power_W: 0.22152957158606956
    rotation_amplitude_deg: 69.27825540062041
    alpha_midstroke_deg: 24.71462599405193
    flip_phase_deg: -22.30716687097093
    flip_duration: 0.15925000000000003
    floquet_multipliers:
    - [0.13353361262450777, 0.0]
    - [0.02624372363660194, 0.07457623020058088]
    - [0.02624372363660194, -0.07457623020058088]
    - [8.316834058910037e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.746342823164995e-05}
  stable: true
  collocation_multipliers:
  - [0.13353361262450777, 0.0]
  - [0.02624372363660194, 0.07457623020058088]
  - [0.02624372363660194, -0.07457623020058088]
  - [8.316834058910037e-08, 0.0]
  arclength: 27.948925800539808
  newton_iterations: 7
- parameter: 12.84032730444688
  frequency_hz: 12.8403273044
  initial_state: [-0.06468250255449812, -1.0756227931669093, 86.79444300803853, -45.697138505710484]
  metrics:
    stroke_amplitude_deg: 66.86693546803224
    mean_lift_N: 0.049547693210004656
    mean_lift_gf: 5.0524586081898155
    mean_drag_N: 0.02979112861730275
    lift_to_drag: 1.6631693900051592
    lift_coefficient: 1.2751491420265217
    aero_power_W: 0.21820632562398812
    damping_power_W: 0.0032757436955498627
    input_power_W: 0.2214792740689942
    rotation_amplitude_deg: 69.29250751258584
    alpha_midstroke_deg: 24.72281604458157
    flip_phase_deg: -22.516193195361865
    flip_duration: 0.1575
    floquet_multipliers:
    - [0.15811678161183465, 0.0]
    - [0.026772455825376927, 0.09550520301326117]
    - [0.026772455825376927, -0.09550520301326117]
    - [4.7089397585328575e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2620822221526165e-05}
  stable: true
  collocation_multipliers:
  - [0.15811678161183465, 0.0]
  - [0.026772455825376927, 0.09550520301326117]
  - [0.026772455825376927, -0.09550520301326117]
  - [4.7089397585328575e-08, 0.0]
  arclength: 28.144365686052854
  newton_iterations: 5
- parameter: 12.831540358523124
  frequency_hz: 12.8315403585
  initial_state: [-0.06405763157611391, -1.0692652175648365, 86.59466816300198, -37.81958731366046]
  metrics:
    stroke_amplitude_deg: 66.96732498070908
    mean_lift_N: 0.04922802782789102
    mean_lift_gf: 5.01986181090291
    mean_drag_N: 0.029473181214721825
    lift_to_drag: 1.6702651630731218
    lift_coefficient: 1.2648572587249025
    aero_power_W: 0.21848642938929386
    damping_power_W: 0.003321607057711163
    input_power_W: 0.22180037816022213
    rotation_amplitude_deg: 69.33825730915261
    alpha_midstroke_deg: 24.792037360896686
    flip_phase_deg: -23.374817524473553
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.15897789707357945, 0.0]
    - [-0.03369295869873818, 0.019171615417169816]
    - [-0.03369295869873818, -0.019171615417169816]
    - [3.466007023823387e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.4527834652086e-05}
  stable: true
  collocation_multipliers:
  - [0.15897789707357945, 0.0]
  - [-0.03369295869873818, 0.019171615417169816]
  - [-0.03369295869873818, -0.019171615417169816]
  - [3.466007023823387e-07, 0.0]
  arclength: 28.398437537219817
  newton_iterations: 8
- parameter: 12.824844020140748
  frequency_hz: 12.8248440201
  initial_state: [-0.062119220509579055, -1.0685136493467202, 86.58514337012419, -36.68502249520396]
  metrics:
    stroke_amplitude_deg: 67.02496376013323
    mean_lift_N: 0.0491400823449072
    mean_lift_gf: 5.0108938674172325
    mean_drag_N: 0.029365757663948916
    lift_to_drag: 1.673380367271585
    lift_coefficient: 1.2617435456601054
    aero_power_W: 0.21858549553312992
    damping_power_W: 0.00333157255706619
    input_power_W: 0.22193908944796614
    rotation_amplitude_deg: 69.34867192723502
    alpha_midstroke_deg: 24.79520953762194
    flip_phase_deg: -23.65430553319753
    flip_duration: 0.15000000000000002
    floquet_multipliers:
    - [0.9146732416758202, 0.0]
    - [0.18854460005875395, 0.0]
    - [0.0797557503909274, 0.0]
    - [6.09017414836252e-09, 0.0]
    stable: true
    periodicity_residual: 0.004524178058520764
  verification: {status: verified, energy_balance_error: 9.922252913989442e-05}
  stable: true
  collocation_multipliers:
  - [5.611879484184182, 0.0]
  - [0.18058429775131696, 0.0]
  - [0.06913379538791932, 0.0]
  - [1.22959381166153e-09, 0.0]
  arclength: 28.41749292605734
  newton_iterations: 9
- parameter: 12.82328156404194
  frequency_hz: 12.823281564
  initial_state: [-0.06169696300234093, -1.0680991516618532, 86.5547646151152, -36.26691591914239]
  metrics:
    stroke_amplitude_deg: 67.02133278065757
    mean_lift_N: 0.049109889392881995
    mean_lift_gf: 5.007815043147455
    mean_drag_N: 0.029347487805033032
    lift_to_drag: 1.673393297550319
    lift_coefficient: 1.2614122687967892
    aero_power_W: 0.2185623067885289
    damping_power_W: 0.0033328886213046293
    input_power_W: 0.22190000020275233
    rotation_amplitude_deg: 69.35243808332058
    alpha_midstroke_deg: 24.74681736301375
    flip_phase_deg: -23.703174370683985
    flip_duration: 0.15025
    floquet_multipliers:
    - [1.2545983338180235, 0.0]
    - [0.19659648698417467, 0.0]
    - [0.03540413560114124, 0.0]
    - [9.876069315855875e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.1652964913999815e-05}
  stable: false
  collocation_multipliers:
  - [1.2545983338180235, 0.0]
  - [0.19659648698417467, 0.0]
  - [0.03540413560114124, 0.0]
  - [9.876069315855875e-09, 0.0]
  arclength: 28.42892615935985
  newton_iterations: 3
- parameter: 12.838144767335207
  frequency_hz: 12.8381447673
  initial_state: [-0.06625869010837546, -1.065239700787638, 86.37794681080221, -31.65252441255429]
  metrics:
    stroke_amplitude_deg: 66.89518631272729
    mean_lift_N: 0.04904825871519862
    mean_lift_gf: 5.0015304630224
    mean_drag_N: 0.0293327663690736
    lift_to_drag: 1.672132048442306
    lift_coefficient: 1.2616587165834907
    aero_power_W: 0.2183598351588983
    damping_power_W: 0.0033350947052268715
    input_power_W: 0.22168768040009013
    rotation_amplitude_deg: 69.35305053927713
    alpha_midstroke_deg: 24.782795904984386
    flip_phase_deg: -23.737967523534582
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.17962533365964184, 0.05588413890564787]
    - [0.17962533365964184, -0.05588413890564787]
    - [0.01435391162735631, 0.0]
    - [1.7225115034457908e-07, 0.0]
    stable: true
    periodicity_residual: 0.0005916824049887598
  verification: {status: verified, energy_balance_error: -3.270124899126374e-05}
  stable: true
  collocation_multipliers:
  - [0.19118083072391234, 0.08020289284345965]
  - [0.19118083072391234, -0.08020289284345965]
  - [0.030357895789227526, 0.0]
  - [6.835226348201085e-08, 0.0]
  arclength: 28.443789362653117
  newton_iterations: 4
- parameter: 12.840931447563124
  frequency_hz: 12.8409314476
  initial_state: [-0.06717209856747189, -1.0648449606386179, 86.35064138688874, -30.824313613577957]
  metrics:
    stroke_amplitude_deg: 66.87551516675792
    mean_lift_N: 0.04904100072561046
    mean_lift_gf: 5.000790354056733
    mean_drag_N: 0.029332209430840486
    lift_to_drag: 1.6719163567013042
    lift_coefficient: 1.2616664625617335
    aero_power_W: 0.21833764265156236
    damping_power_W: 0.0033358769239110256
    input_power_W: 0.22166181893260856
    rotation_amplitude_deg: 69.35613223036441
    alpha_midstroke_deg: 24.75842616886071
    flip_phase_deg: -23.739817217745113
    flip_duration: 0.151
    floquet_multipliers:
    - [0.20563386525209468, 0.0]
    - [0.09896119840653143, 0.0]
    - [0.00030460407046225413, 0.0]
    - [1.4417095224767671e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.278600943171261e-05}
  stable: true
  collocation_multipliers:
  - [0.20563386525209468, 0.0]
  - [0.09896119840653143, 0.0]
  - [0.00030460407046225413, 0.0]
  - [1.4417095224767671e-05, 0.0]
  arclength: 28.463111526934366
  newton_iterations: 3
- parameter: 12.845318620341711
  frequency_hz: 12.8453186203
  initial_state: [-0.06849094198382322, -1.0642841678394774, 86.31113151787198, -29.673952572225655]
  metrics:
    stroke_amplitude_deg: 66.84228232491202
    mean_lift_N: 0.049031418529140475
    mean_lift_gf: 4.999813241947095
    mean_drag_N: 0.029332641349586613
    lift_to_drag: 1.6715650644885234
    lift_coefficient: 1.261812211324806
    aero_power_W: 0.21828242875404785
    damping_power_W: 0.003335939384422626
    input_power_W: 0.22161234216655673
    rotation_amplitude_deg: 69.352395754841
    alpha_midstroke_deg: 24.761904260179776
    flip_phase_deg: -23.736993063561226
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.17274173152482633, 0.08021904907893114]
    - [0.17274173152482633, -0.08021904907893114]
    - [0.07022386321942091, 0.0]
    - [3.5397542045629986e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.7191499601674353e-05}
  stable: true
  collocation_multipliers:
  - [0.17274173152482633, 0.08021904907893114]
  - [0.17274173152482633, -0.08021904907893114]
  - [0.07022386321942091, 0.0]
  - [3.5397542045629986e-08, 0.0]
  arclength: 28.48823034049999
  newton_iterations: 4
- parameter: 12.85116179375329
  frequency_hz: 12.8511617938
  initial_state: [-0.07015138359467421, -1.0637676187950285, 86.2930005180899, -28.450743580422174]
  metrics:
    stroke_amplitude_deg: 66.81724295484476
    mean_lift_N: 0.04903383968624567
    mean_lift_gf: 5.0000601312625275
    mean_drag_N: 0.029328234665891295
    lift_to_drag: 1.6718987775719065
    lift_coefficient: 1.261672357840007
    aero_power_W: 0.21826255649355664
    damping_power_W: 0.003336677018235924
    input_power_W: 0.221625942917223
    rotation_amplitude_deg: 69.35264820940591
    alpha_midstroke_deg: 24.767416911448066
    flip_phase_deg: -23.743267483731774
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.17463307734236588, 0.07246262386829914]
    - [0.17463307734236588, -0.07246262386829914]
    - [0.060895931409340846, 0.0]
    - [4.2349242040360255e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012051569901465681}
  stable: true
  collocation_multipliers:
  - [0.17463307734236588, 0.07246262386829914]
  - [0.17463307734236588, -0.07246262386829914]
  - [0.060895931409340846, 0.0]
  - [4.2349242040360255e-08, 0.0]
  arclength: 28.520884798135295
  newton_iterations: 4
- parameter: 12.857521000147978
  frequency_hz: 12.8575210001
  initial_state: [-0.0721634642616094, -1.0625673475551582, 86.18160694274741, -26.36500061288747]
  metrics:
    stroke_amplitude_deg: 66.73870885279231
    mean_lift_N: 0.04900036317492294
    mean_lift_gf: 4.996646477127555
    mean_drag_N: 0.029339369369902897
    lift_to_drag: 1.6701232585179153
    lift_coefficient: 1.2625302268969534
    aero_power_W: 0.21811051594274267
    damping_power_W: 0.0033359854196293682
    input_power_W: 0.221424966971137
    rotation_amplitude_deg: 69.35377636313335
    alpha_midstroke_deg: 24.77136768534199
    flip_phase_deg: -23.714279992936678
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.1729742532444933, 0.04172747712013838]
    - [0.1729742532444933, -0.04172747712013838]
    - [0.046396719347727586, 0.0]
    - [6.295104908213534e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.72536725627548e-05}
  stable: true
  collocation_multipliers:
  - [0.1729742532444933, 0.04172747712013838]
  - [0.1729742532444933, -0.04172747712013838]
  - [0.046396719347727586, 0.0]
  - [6.295104908213534e-08, 0.0]
  arclength: 28.563335593061197
  newton_iterations: 3
- parameter: 12.866617925198907
  frequency_hz: 12.8666179252
  initial_state: [-0.07484037413441627, -1.0617768020214329, 86.12820114221763, -24.178108972948653]
  metrics:
    stroke_amplitude_deg: 66.68656075363111
    mean_lift_N: 0.048993259647754674
    mean_lift_gf: 4.995922118945274
    mean_drag_N: 0.029337567071406844
    lift_to_drag: 1.6699837286611534
    lift_coefficient: 1.2625350881887165
    aero_power_W: 0.21804372532620953
    damping_power_W: 0.0033368883513949328
    input_power_W: 0.2213874450383902
    rotation_amplitude_deg: 69.35086999967864
    alpha_midstroke_deg: 24.76046846820619
    flip_phase_deg: -23.71468011112042
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.25175780509580936, 0.0]
    - [0.09267575114058255, 0.0]
    - [-3.1553460906704676e-05, 5.5296577314637726e-05]
    - [-3.1553460906704676e-05, -5.5296577314637726e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.085703791627913e-05}
  stable: true
  collocation_multipliers:
  - [0.25175780509580936, 0.0]
  - [0.09267575114058255, 0.0]
  - [-3.1553460906704676e-05, 5.5296577314637726e-05]
  - [-3.1553460906704676e-05, -5.5296577314637726e-05]
  arclength: 28.61852162646487
  newton_iterations: 3
- parameter: 12.881338340636031
  frequency_hz: 12.8813383406
  initial_state: [-0.07929546401742928, -1.060205085642101, 85.97212497181451, -20.103880348342827]
  metrics:
    stroke_amplitude_deg: 66.56159268468075
    mean_lift_N: 0.04895646719190779
    mean_lift_gf: 4.99217033257104
    mean_drag_N: 0.029347842448919154
    lift_to_drag: 1.6681453594797664
    lift_coefficient: 1.2634360258671122
    aero_power_W: 0.21782084481854752
    damping_power_W: 0.0033366529290806196
    input_power_W: 0.22115157404426333
    rotation_amplitude_deg: 69.34652725389941
    alpha_midstroke_deg: 24.730284442175996
    flip_phase_deg: -23.67884527223835
    flip_duration: 0.153
    floquet_multipliers:
    - [0.16992194516816422, 0.05502924900883923]
    - [0.16992194516816422, -0.05502924900883923]
    - [0.10151020658271273, 0.0]
    - [2.9790272650867665e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.6785716495159578e-05}
  stable: true
  collocation_multipliers:
  - [0.16992194516816422, 0.05502924900883923]
  - [0.16992194516816422, -0.05502924900883923]
  - [0.10151020658271273, 0.0]
  - [2.9790272650867665e-08, 0.0]
  arclength: 28.69026346988964
  newton_iterations: 4
- parameter: 12.897395101100773
  frequency_hz: 12.8973951011
  initial_state: [-0.08402998448747534, -1.058925147019522, 85.82770256517678, -15.874481792323182]
  metrics:
    stroke_amplitude_deg: 66.43821878954239
    mean_lift_N: 0.0489273303208485
    mean_lift_gf: 4.98919919858958
    mean_drag_N: 0.029355429066328126
    lift_to_drag: 1.6667216892077432
    lift_coefficient: 1.2642242630763625
    aero_power_W: 0.21760537794845258
    damping_power_W: 0.003336567595053207
    input_power_W: 0.22094295963799535
    rotation_amplitude_deg: 69.34399661644301
    alpha_midstroke_deg: 24.795685518326696
    flip_phase_deg: -23.64476607757617
    flip_duration: 0.15400000000000003
    floquet_multipliers:
    - [0.16871346235233667, 0.036010566100606205]
    - [0.16871346235233667, -0.036010566100606205]
    - [0.06185771794435058, 0.0]
    - [5.1136283101660844e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.5898474937456786e-06}
  stable: true
  collocation_multipliers:
  - [0.16871346235233667, 0.036010566100606205]
  - [0.16871346235233667, -0.036010566100606205]
  - [0.06185771794435058, 0.0]
  - [5.1136283101660844e-08, 0.0]
  arclength: 28.783527866341842
  newton_iterations: 4
- parameter: 12.918498147896083
  frequency_hz: 12.9184981479
  initial_state: [-0.0902690230032644, -1.0577294055029307, 85.62671048611996, -10.091343808908299]
  metrics:
    stroke_amplitude_deg: 66.2701328299166
    mean_lift_N: 0.0488827591420842
    mean_lift_gf: 4.98465420322783
    mean_drag_N: 0.02936919720879619
    lift_to_drag: 1.664422721348462
    lift_coefficient: 1.2653438124315977
    aero_power_W: 0.21730171159422101
    damping_power_W: 0.003336375664364787
    input_power_W: 0.22063383749460747
    rotation_amplitude_deg: 69.33900410244756
    alpha_midstroke_deg: 24.79055719059045
    flip_phase_deg: -23.59271049882213
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.17242343986052966, 0.046281150695397705]
    - [0.17242343986052966, -0.046281150695397705]
    - [0.08615805854006336, 0.0]
    - [3.789405944622142e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.9261614748643278e-05}
  stable: true
  collocation_multipliers:
  - [0.17242343986052966, 0.046281150695397705]
  - [0.17242343986052966, -0.046281150695397705]
  - [0.08615805854006336, 0.0]
  - [3.789405944622142e-08, 0.0]
  arclength: 28.904771581729708
  newton_iterations: 4
- parameter: 12.946765767843367
  frequency_hz: 12.9467657678
  initial_state: [-0.09845879434110993, -1.0568553117171562, 85.36861629141227, -2.351909852800197]
  metrics:
    stroke_amplitude_deg: 66.0497803608855
    mean_lift_N: 0.048827488548051495
    mean_lift_gf: 4.979018171144223
    mean_drag_N: 0.029384253933642725
    lift_to_drag: 1.6616888983574891
    lift_coefficient: 1.2668104019766426
    aero_power_W: 0.2168845044257826
    damping_power_W: 0.0033358024601361875
    input_power_W: 0.22022471436575825
    rotation_amplitude_deg: 69.33049656732267
    alpha_midstroke_deg: 24.745668348415844
    flip_phase_deg: -23.52130250674846
    flip_duration: 0.157
    floquet_multipliers:
    - [0.17354481765308077, 0.04924525484624239]
    - [0.17354481765308077, -0.04924525484624239]
    - [0.10637454973980695, 0.0]
    - [3.149435460762284e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0013556844161045e-05}
  stable: true
  collocation_multipliers:
  - [0.17354481765308077, 0.04924525484624239]
  - [0.17354481765308077, -0.04924525484624239]
  - [0.10637454973980695, 0.0]
  - [3.149435460762284e-08, 0.0]
  arclength: 29.06238841173393
  newton_iterations: 4
- parameter: 12.984055997274758
  frequency_hz: 12.9840559973
  initial_state: [-0.10924394057702298, -1.0572518472028587, 85.01610853661988, 8.412699328646637]
  metrics:
    stroke_amplitude_deg: 65.75498833003775
    mean_lift_N: 0.04874437425924714
    mean_lift_gf: 4.97054287236183
    mean_drag_N: 0.029401765861688096
    lift_to_drag: 1.6578723362586663
    lift_coefficient: 1.2686998866854662
    aero_power_W: 0.2162950292449053
    damping_power_W: 0.0033354940908018682
    input_power_W: 0.21963823744264896
    rotation_amplitude_deg: 69.32401613355005
    alpha_midstroke_deg: 24.808505752606973
    flip_phase_deg: -23.425851097317032
    flip_duration: 0.159
    floquet_multipliers:
    - [0.1660601868241906, 0.058571748286366465]
    - [0.1660601868241906, -0.058571748286366465]
    - [0.1674650399781303, 0.0]
    - [2.1574370860375252e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.5121876006744904e-05}
  stable: true
  collocation_multipliers:
  - [0.1660601868241906, 0.058571748286366465]
  - [0.1660601868241906, -0.058571748286366465]
  - [0.1674650399781303, 0.0]
  - [2.1574370860375252e-08, 0.0]
  arclength: 29.26729029073942
  newton_iterations: 4
- parameter: 13.034259534977474
  frequency_hz: 13.034259535
  initial_state: [-0.12359759429639984, -1.0606164791918173, 84.53179632387021, 23.69385286079448]
  metrics:
    stroke_amplitude_deg: 65.35436287389693
    mean_lift_N: 0.04861909602791116
    mean_lift_gf: 4.95776804799918
    mean_drag_N: 0.02942016570080834
    lift_to_drag: 1.6525772329887087
    lift_coefficient: 1.2711521957230862
    aero_power_W: 0.2154421021576486
    damping_power_W: 0.0033356803055076007
    input_power_W: 0.2187818717447802
    rotation_amplitude_deg: 69.31353340119419
    alpha_midstroke_deg: 24.7894951150352
    flip_phase_deg: -23.297017297701178
    flip_duration: 0.16225
    floquet_multipliers:
    - [0.17281215756978713, 0.02052797008981896]
    - [0.17281215756978713, -0.02052797008981896]
    - [0.07364774387952097, 0.0]
    - [5.5511523682119806e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8691135565177998e-05}
  stable: true
  collocation_multipliers:
  - [0.17281215756978713, 0.02052797008981896]
  - [0.17281215756978713, -0.02052797008981896]
  - [0.07364774387952097, 0.0]
  - [5.5511523682119806e-08, 0.0]
  arclength: 29.53366273344656
  newton_iterations: 5
- parameter: 13.103931288676334
  frequency_hz: 13.1039312887
  initial_state: [-0.14315369335401115, -1.0707407539310756, 83.82288079997328, 46.53675413077157]
  metrics:
    stroke_amplitude_deg: 64.77830097126264
    mean_lift_N: 0.0484122433759605
    mean_lift_gf: 4.936674947710023
    mean_drag_N: 0.029435254485308298
    lift_to_drag: 1.6447027288357225
    lift_coefficient: 1.2746925827577205
    aero_power_W: 0.21409008048414863
    damping_power_W: 0.0033360583396975048
    input_power_W: 0.21741175680152863
    rotation_amplitude_deg: 69.29721771817673
    alpha_midstroke_deg: 24.776453334450153
    flip_phase_deg: -23.106256841724324
    flip_duration: 0.16625
    floquet_multipliers:
    - [0.16969396954729432, 0.03306087617335419]
    - [0.16969396954729432, -0.03306087617335419]
    - [0.04969476980812502, 0.0]
    - [9.597806879455226e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.615107908183206e-05}
  stable: true
  collocation_multipliers:
  - [0.16969396954729432, 0.03306087617335419]
  - [0.16969396954729432, -0.03306087617335419]
  - [0.04969476980812502, 0.0]
  - [9.597806879455226e-08, 0.0]
  arclength: 29.879946908965838
  newton_iterations: 5
- parameter: 13.144964729594683
  frequency_hz: 13.1449647296
  initial_state: [-0.15441032660766, -1.0799813290489675, 83.43471118165283, 60.54485562524286]
  metrics:
    stroke_amplitude_deg: 64.45690324801292
    mean_lift_N: 0.048287652061413375
    mean_lift_gf: 4.923970169366029
    mean_drag_N: 0.029429231538038385
    lift_to_drag: 1.6408057410197672
    lift_coefficient: 1.2761182997310796
    aero_power_W: 0.21328703793384252
    damping_power_W: 0.0033375955887960038
    input_power_W: 0.21663108121572822
    rotation_amplitude_deg: 69.28928893751326
    alpha_midstroke_deg: 24.753651944662128
    flip_phase_deg: -23.021771345745275
    flip_duration: 0.1685
    floquet_multipliers:
    - [0.17133419007966982, 0.028260474221253724]
    - [0.17133419007966982, -0.028260474221253724]
    - [0.08298704553019202, 0.0]
    - [6.212444639587675e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9763471859680323e-05}
  stable: true
  collocation_multipliers:
  - [0.17133419007966982, 0.028260474221253724]
  - [0.17133419007966982, -0.028260474221253724]
  - [0.08298704553019202, 0.0]
  - [6.212444639587675e-08, 0.0]
  arclength: 30.10503162305337
  newton_iterations: 4
- parameter: 13.200340067630055
  frequency_hz: 13.2003400676
  initial_state: [-0.16941292957218745, -1.0965018010945837, 82.87531852975654, 80.78142730997298]
  metrics:
    stroke_amplitude_deg: 64.00098246340377
    mean_lift_N: 0.04808930330757687
    mean_lift_gf: 4.903744225354924
    mean_drag_N: 0.02941407938927401
    lift_to_drag: 1.6349076464760228
    lift_coefficient: 1.2782551041463106
    aero_power_W: 0.21207476208102483
    damping_power_W: 0.0033404158023361587
    input_power_W: 0.21542094062474862
    rotation_amplitude_deg: 69.27708593690403
    alpha_midstroke_deg: 24.81963059288442
    flip_phase_deg: -22.899117733654446
    flip_duration: 0.17049999999999998
    floquet_multipliers:
    - [0.1691203446713422, 0.0]
    - [0.15701938085025618, 0.0]
    - [0.02616992011810706, 0.0]
    - [2.3839002584032023e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6751073367900305e-05}
  stable: true
  collocation_multipliers:
  - [0.1691203446713422, 0.0]
  - [0.15701938085025618, 0.0]
  - [0.02616992011810706, 0.0]
  - [2.3839002584032023e-07, 0.0]
  arclength: 30.39764175136716
  newton_iterations: 6
- parameter: 13.254712612759985
  frequency_hz: 13.2547126128
  initial_state: [-0.1839546648370746, -1.118088259886674, 82.32574613829833, 102.18453566885994]
  metrics:
    stroke_amplitude_deg: 63.55311623290428
    mean_lift_N: 0.04786789739517618
    mean_lift_gf: 4.881167105502509
    mean_drag_N: 0.029378942999674924
    lift_to_drag: 1.62932673907655
    lift_coefficient: 1.2798014271106113
    aero_power_W: 0.21081064091494825
    damping_power_W: 0.003345845651259768
    input_power_W: 0.2141620857278195
    rotation_amplitude_deg: 69.26858028529684
    alpha_midstroke_deg: 24.817063830525953
    flip_phase_deg: -22.809852513497518
    flip_duration: 0.17175
    floquet_multipliers:
    - [0.18836647557511207, 0.036955184468135026]
    - [0.18836647557511207, -0.036955184468135026]
    - [0.09129732843817316, 0.0]
    - [5.629068456601107e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.614450448806127e-05}
  stable: true
  collocation_multipliers:
  - [0.18836647557511207, 0.036955184468135026]
  - [0.18836647557511207, -0.036955184468135026]
  - [0.09129732843817316, 0.0]
  - [5.629068456601107e-08, 0.0]
  arclength: 30.69025187968095
  newton_iterations: 5
- parameter: 13.287708497517
  frequency_hz: 13.2877084975
  initial_state: [-0.19271366365653037, -1.1342630955364972, 81.99363516067294, 116.03009957111884]
  metrics:
    stroke_amplitude_deg: 63.280659173827736
    mean_lift_N: 0.04771663710040444
    mean_lift_gf: 4.8657428480066525
    mean_drag_N: 0.029345537579370806
    lift_to_drag: 1.6260270227234845
    lift_coefficient: 1.2803839652408515
    aero_power_W: 0.2100023556744371
    damping_power_W: 0.0033507853343975225
    input_power_W: 0.2133603447656609
    rotation_amplitude_deg: 69.26253029107677
    alpha_midstroke_deg: 24.80064830033772
    flip_phase_deg: -22.777298397695677
    flip_duration: 0.17200000000000001
    floquet_multipliers:
    - [0.20477297748574066, 0.0]
    - [0.16905532624670797, 0.0]
    - [0.027035873083448684, 0.0]
    - [2.0927344787447473e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.376333514178344e-05}
  stable: true
  collocation_multipliers:
  - [0.20477297748574066, 0.0]
  - [0.16905532624670797, 0.0]
  - [0.027035873083448684, 0.0]
  - [2.0927344787447473e-07, 0.0]
  arclength: 30.880448463084914
  newton_iterations: 4
- parameter: 13.327602011852159
  frequency_hz: 13.3276020119
  initial_state: [-0.20342665908945462, -1.1566327382070383, 82.08368880031945, 105.94935321564695]
  metrics:
    stroke_amplitude_deg: 62.939331660234785
    mean_lift_N: 0.04749679484042928
    mean_lift_gf: 4.843325176327214
    mean_drag_N: 0.02928706010009218
    lift_to_drag: 1.6217672473134228
    lift_coefficient: 1.2806445047822934
    aero_power_W: 0.2089505990401741
    damping_power_W: 0.0033600938473609815
    input_power_W: 0.2122975538641085
    rotation_amplitude_deg: 69.26041875679464
    alpha_midstroke_deg: 24.848352194490044
    flip_phase_deg: -22.772696246437043
    flip_duration: 0.1715
    floquet_multipliers:
    - [0.4285968101820668, 0.0]
    - [0.13558540019361792, 0.0]
    - [0.00611845061415696, 0.0]
    - [5.774418281744049e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.188965999573291e-05}
  stable: true
  collocation_multipliers:
  - [0.4285968101820668, 0.0]
  - [0.13558540019361792, 0.0]
  - [0.00611845061415696, 0.0]
  - [5.774418281744049e-07, 0.0]
  arclength: 31.127704021510066
  newton_iterations: 5
- parameter: 13.353095595009057
  frequency_hz: 13.353095595
  initial_state: [-0.2102031186111048, -1.1676320499299044, 82.5959478678119, 71.59434968660054]
  metrics:
    stroke_amplitude_deg: 62.74133059361125
    mean_lift_N: 0.04736151161379901
    mean_lift_gf: 4.829530126373329
    mean_drag_N: 0.029235343055606093
    lift_to_drag: 1.6200087518629984
    lift_coefficient: 1.2801673907594155
    aero_power_W: 0.20830921312578732
    damping_power_W: 0.0033670166484101286
    input_power_W: 0.21168986854425376
    rotation_amplitude_deg: 69.25451175135528
    alpha_midstroke_deg: 24.86590574817158
    flip_phase_deg: -22.80501851198171
    flip_duration: 0.17075
    floquet_multipliers:
    - [0.15152629803037046, 0.0]
    - [0.12973862503555555, 0.0]
    - [-6.903123684393292e-05, 8.361241385478818e-05]
    - [-6.903123684393292e-05, -8.361241385478818e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.442807183027095e-05}
  stable: true
  collocation_multipliers:
  - [0.15152629803037046, 0.0]
  - [0.12973862503555555, 0.0]
  - [-6.903123684393292e-05, 8.361241385478818e-05]
  - [-6.903123684393292e-05, -8.361241385478818e-05]
  arclength: 31.288420134486415
  newton_iterations: 5
- parameter: 13.381287030208812
  frequency_hz: 13.3812870302
  initial_state: [-0.2180409356691167, -1.1738856538780398, 83.45897053669887, 7.424063356225591]
  metrics:
    stroke_amplitude_deg: 62.5063194789418
    mean_lift_N: 0.0471643756495335
    mean_lift_gf: 4.809427852481071
    mean_drag_N: 0.029154004409847896
    lift_to_drag: 1.6177666363253311
    lift_coefficient: 1.2790367799723898
    aero_power_W: 0.20753531387856872
    damping_power_W: 0.0033797595675120577
    input_power_W: 0.21092051052598793
    rotation_amplitude_deg: 69.25908977138974
    alpha_midstroke_deg: 24.80832081972924
    flip_phase_deg: -22.89575101106359
    flip_duration: 0.16925
    floquet_multipliers:
    - [0.4549761706637309, 0.0]
    - [0.09963328456609331, 0.0]
    - [0.015214844537121155, 0.0]
    - [3.4685223424560463e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.57778624449182e-05}
  stable: true
  collocation_multipliers:
  - [0.4549761706637309, 0.0]
  - [0.09963328456609331, 0.0]
  - [0.015214844537121155, 0.0]
  - [3.4685223424560463e-07, 0.0]
  arclength: 31.49735108135567
  newton_iterations: 4
- parameter: 13.396808784577011
  frequency_hz: 13.3968087846
  initial_state: [-0.22256148314846666, -1.172442839551166, 84.02133343427502, -36.760641015380365]
  metrics:
    stroke_amplitude_deg: 62.379745624232235
    mean_lift_N: 0.04703349044600087
    mean_lift_gf: 4.796081276072957
    mean_drag_N: 0.029088472968957384
    lift_to_drag: 1.6169116369977221
    lift_coefficient: 1.2777028537230843
    aero_power_W: 0.2071011541126364
    damping_power_W: 0.0033898691768963606
    input_power_W: 0.21049665268138976
    rotation_amplitude_deg: 69.26234813237589
    alpha_midstroke_deg: 24.87348334757431
    flip_phase_deg: -22.998255040850882
    flip_duration: 0.16775000000000004
    floquet_multipliers:
    - [0.16919459098576045, 0.0]
    - [0.04611372745439003, 0.05355875216401886]
    - [0.04611372745439003, -0.05355875216401886]
    - [3.0905806488157337e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.67433794565221e-05}
  stable: true
  collocation_multipliers:
  - [0.16919459098576045, 0.0]
  - [0.04611372745439003, 0.05355875216401886]
  - [0.04611372745439003, -0.05355875216401886]
  - [3.0905806488157337e-07, 0.0]
  arclength: 31.633156196820686
  newton_iterations: 4
- parameter: 13.41191029193236
  frequency_hz: 13.4119102919
  initial_state: [-0.22743239039974691, -1.164578237346108, 84.65249870127813, -88.1670045624121]
  metrics:
    stroke_amplitude_deg: 62.25576847147568
    mean_lift_N: 0.04684585986489927
    mean_lift_gf: 4.77694828151298
    mean_drag_N: 0.028975571457278713
    lift_to_drag: 1.6167363578650493
    lift_coefficient: 1.2748036833005292
    aero_power_W: 0.20665984331047912
    damping_power_W: 0.0034075655495706294
    input_power_W: 0.2100636714242842
    rotation_amplitude_deg: 69.27231021270498
    alpha_midstroke_deg: 24.36085338946579
    flip_phase_deg: -23.223655659992545
    flip_duration: 0.16550000000000004
    floquet_multipliers:
    - [0.17865804128755108, 0.0]
    - [0.028433099712474513, 0.08033127762538672]
    - [0.028433099712474513, -0.08033127762538672]
    - [1.9137258111759752e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.7791918708335365e-05}
  stable: true
  collocation_multipliers:
  - [0.17865804128755108, 0.0]
  - [0.028433099712474513, 0.08033127762538672]
  - [0.028433099712474513, -0.08033127762538672]
  - [1.9137258111759752e-07, 0.0]
  arclength: 31.809702846925205
  newton_iterations: 5
- parameter: 13.641420937068236
  frequency_hz: 13.6414209371
  initial_state: [-0.28036578854661354, -1.0179504386331517, 81.35964835989631, -112.78833791390133]
  metrics:
    stroke_amplitude_deg: 60.028835643472476
    mean_lift_N: 0.04502983023263351
    mean_lift_gf: 4.591764795586006
    mean_drag_N: 0.02823245900815595
    lift_to_drag: 1.5949666382097656
    lift_coefficient: 1.27401288704866
    aero_power_W: 0.198774310798498
    damping_power_W: 0.00343432246842151
    input_power_W: 0.20222491975238427
    rotation_amplitude_deg: 69.2494788765977
    alpha_midstroke_deg: 24.422788712143127
    flip_phase_deg: -24.026772165088108
    flip_duration: 0.17775000000000002
    floquet_multipliers:
    - [0.164248112843396, 0.10527066056407325]
    - [0.164248112843396, -0.10527066056407325]
    - [0.11935029908677787, 0.0]
    - [1.2404708622339935e-07, 0.0]
    stable: true
    periodicity_residual: 0.0002852621180363998
  verification: {status: verified, energy_balance_error: 8.053649117379572e-05}
  stable: true
  collocation_multipliers:
  - [0.21065763737340837, 0.0]
  - [0.15582185488230027, 0.11778036955634101]
  - [0.15582185488230027, -0.11778036955634101]
  - [7.187912215872514e-08, 0.0]
  arclength: 32.03921349206108
  newton_iterations: 3
- parameter: 13.673362963613757
  frequency_hz: 13.6733629636
  initial_state: [-0.28693185149915773, -1.0048707569692887, 80.8017289400514, -108.66973949370052]
  metrics:
    stroke_amplitude_deg: 59.70523219305166
    mean_lift_N: 0.04484395700500296
    mean_lift_gf: 4.572811001208666
    mean_drag_N: 0.028212087208436494
    lift_to_drag: 1.589529929979548
    lift_coefficient: 1.2765594076350457
    aero_power_W: 0.19757665083719358
    damping_power_W: 0.0034290111893717345
    input_power_W: 0.20099154973222033
    rotation_amplitude_deg: 69.23986995057918
    alpha_midstroke_deg: 24.51764208102205
    flip_phase_deg: -23.892912533117112
    flip_duration: 0.18075
    floquet_multipliers:
    - [0.16304216542604155, 0.10887767678728323]
    - [0.16304216542604155, -0.10887767678728323]
    - [0.12850458554281524, 0.0]
    - [1.2499618671533569e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.021337147650976e-05}
  stable: true
  collocation_multipliers:
  - [0.16304216542604155, 0.10887767678728323]
  - [0.16304216542604155, -0.10887767678728323]
  - [0.12850458554281524, 0.0]
  - [1.2499618671533569e-07, 0.0]
  arclength: 32.1883954113994
  newton_iterations: 4
- parameter: 13.715091285923888
  frequency_hz: 13.7150912859
  initial_state: [-0.29542031514395833, -0.9888806682513173, 80.11037975882475, -102.89361462372041]
  metrics:
    stroke_amplitude_deg: 59.309488375650595
    mean_lift_N: 0.04460910025891143
    mean_lift_gf: 4.548862278036989
    mean_drag_N: 0.02816726990377375
    lift_to_drag: 1.5837211206945856
    lift_coefficient: 1.279058106481585
    aero_power_W: 0.1960481186819361
    damping_power_W: 0.003423605614420351
    input_power_W: 0.1994703568987771
    rotation_amplitude_deg: 69.22029795433569
    alpha_midstroke_deg: 24.4747618655597
    flip_phase_deg: -23.75411293047239
    flip_duration: 0.1835
    floquet_multipliers:
    - [0.15334253040327128, 0.13173510518724157]
    - [0.15334253040327128, -0.13173510518724157]
    - [0.2009305288387401, 0.0]
    - [7.842894511370809e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.855141789620787e-06}
  stable: true
  collocation_multipliers:
  - [0.15334253040327128, 0.13173510518724157]
  - [0.15334253040327128, -0.13173510518724157]
  - [0.2009305288387401, 0.0]
  - [7.842894511370809e-08, 0.0]
  arclength: 32.382331906539214
  newton_iterations: 4
- parameter: 13.74171394083049
  frequency_hz: 13.7417139408
  initial_state: [-0.3007356705363744, -0.9789831993887634, 79.65467382272591, -98.9764695587127]
  metrics:
    stroke_amplitude_deg: 59.051170619487756
    mean_lift_N: 0.044449453605121925
    mean_lift_gf: 4.532582849915305
    mean_drag_N: 0.028135278393206103
    lift_to_drag: 1.5798476554564767
    lift_coefficient: 1.2806786449234449
    aero_power_W: 0.19504296280975392
    damping_power_W: 0.0034208313522499528
    input_power_W: 0.19845861209529028
    rotation_amplitude_deg: 69.21161936602986
    alpha_midstroke_deg: 24.429435021150816
    flip_phase_deg: -23.66557871648429
    flip_duration: 0.18500000000000003
    floquet_multipliers:
    - [0.17318635506214833, 0.06721748224640453]
    - [0.17318635506214833, -0.06721748224640453]
    - [0.017676082292967143, 0.0]
    - [1.1674659266061456e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.611157388876348e-05}
  stable: true
  collocation_multipliers:
  - [0.17318635506214833, 0.06721748224640453]
  - [0.17318635506214833, -0.06721748224640453]
  - [0.017676082292967143, 0.0]
  - [1.1674659266061456e-06, 0.0]
  arclength: 32.50839062838009
  newton_iterations: 4
- parameter: 13.7758758643095
  frequency_hz: 13.7758758643
  initial_state: [-0.30752445670522083, -0.966781049855017, 79.0826157962334, -93.62842269997348]
  metrics:
    stroke_amplitude_deg: 58.733704176167436
    mean_lift_N: 0.044243737199074706
    mean_lift_gf: 4.511605614463115
    mean_drag_N: 0.02808413395713568
    lift_to_drag: 1.5753997351886708
    lift_coefficient: 1.2821863551946182
    aero_power_W: 0.19376705467070565
    damping_power_W: 0.003418401307608438
    input_power_W: 0.19720054107029944
    rotation_amplitude_deg: 69.19587147444204
    alpha_midstroke_deg: 24.481137659754285
    flip_phase_deg: -23.577050137756157
    flip_duration: 0.18575
    floquet_multipliers:
    - [0.1660801024705502, 0.12311089452693283]
    - [0.1660801024705502, -0.12311089452693283]
    - [0.10261783501868073, 0.0]
    - [1.7367300203544608e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.649619977448459e-05}
  stable: true
  collocation_multipliers:
  - [0.1660801024705502, 0.12311089452693283]
  - [0.1660801024705502, -0.12311089452693283]
  - [0.10261783501868073, 0.0]
  - [1.7367300203544608e-07, 0.0]
  arclength: 32.672266966773236
  newton_iterations: 4
- parameter: 13.796999109930328
  frequency_hz: 13.7969991099
  initial_state: [-0.31166943275874726, -0.9592672373288903, 78.71000240960454, -90.11993843808209]
  metrics:
    stroke_amplitude_deg: 58.52964563132844
    mean_lift_N: 0.044105102333809695
    mean_lift_gf: 4.497468792483641
    mean_drag_N: 0.028050085195871367
    lift_to_drag: 1.5723696390163346
    lift_coefficient: 1.2831586126880095
    aero_power_W: 0.19294611127503797
    damping_power_W: 0.0034175799462245076
    input_power_W: 0.19637690567370952
    rotation_amplitude_deg: 69.18993102892425
    alpha_midstroke_deg: 24.448151632782928
    flip_phase_deg: -23.52288080299403
    flip_duration: 0.18625
    floquet_multipliers:
    - [0.1730566749808306, 0.12065862277960061]
    - [0.1730566749808306, -0.12065862277960061]
    - [0.06912244254368916, 0.0]
    - [2.5460443461191614e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.729127542626569e-05}
  stable: true
  collocation_multipliers:
  - [0.1730566749808306, 0.12065862277960061]
  - [0.1730566749808306, -0.12065862277960061]
  - [0.06912244254368916, 0.0]
  - [2.5460443461191614e-07, 0.0]
  arclength: 32.77878658672878
  newton_iterations: 4
- parameter: 13.823922972537199
  frequency_hz: 13.8239229725
  initial_state: [-0.3169106830502263, -0.94984108377388, 78.224202882564, -85.39628525422563]
  metrics:
    stroke_amplitude_deg: 58.267002062943014
    mean_lift_N: 0.043918832171103046
    mean_lift_gf: 4.47847452199304
    mean_drag_N: 0.028001040681040597
    lift_to_drag: 1.568471424736736
    lift_coefficient: 1.284267218662845
    aero_power_W: 0.19188239975274268
    damping_power_W: 0.0034176850415699265
    input_power_W: 0.1953022888323204
    rotation_amplitude_deg: 69.18174609507656
    alpha_midstroke_deg: 24.48096413377764
    flip_phase_deg: -23.463084296652088
    flip_duration: 0.18625
    floquet_multipliers:
    - [0.1653373883387204, 0.06048965375582592]
    - [0.1653373883387204, -0.06048965375582592]
    - [0.008462226987117395, 0.0]
    - [3.2508830844384714e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1285264606809804e-05}
  stable: true
  collocation_multipliers:
  - [0.1653373883387204, 0.06048965375582592]
  - [0.1653373883387204, -0.06048965375582592]
  - [0.008462226987117395, 0.0]
  - [3.2508830844384714e-06, 0.0]
  arclength: 32.91726209267098
  newton_iterations: 4
- parameter: 13.858035465875314
  frequency_hz: 13.8580354659
  initial_state: [-0.32352135863769704, -0.9379608991574576, 77.58729811754367, -78.87966077049511]
  metrics:
    stroke_amplitude_deg: 57.93083453066649
    mean_lift_N: 0.043661915918844586
    mean_lift_gf: 4.452276355212492
    mean_drag_N: 0.027927084496221017
    lift_to_drag: 1.5634254955884401
    lift_coefficient: 1.2852643265447432
    aero_power_W: 0.19049724045731486
    damping_power_W: 0.003419936473762029
    input_power_W: 0.19390031714017475
    rotation_amplitude_deg: 69.1739309890524
    alpha_midstroke_deg: 24.531294456033542
    flip_phase_deg: -23.412356326117866
    flip_duration: 0.18550000000000003
    floquet_multipliers:
    - [0.19875728770187395, 0.10713690453049243]
    - [0.19875728770187395, -0.10713690453049243]
    - [0.022126527075616454, 0.0]
    - [7.235190507631541e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.695081653711768e-05}
  stable: true
  collocation_multipliers:
  - [0.19875728770187395, 0.10713690453049243]
  - [0.19875728770187395, -0.10713690453049243]
  - [0.022126527075616454, 0.0]
  - [7.235190507631541e-07, 0.0]
  arclength: 33.09728025039585
  newton_iterations: 5
- parameter: 13.879514115789902
  frequency_hz: 13.8795141158
  initial_state: [-0.3276709848383223, -0.9313264458786307, 77.22069979172899, -74.57874753589577]
  metrics:
    stroke_amplitude_deg: 57.74057104423095
    mean_lift_N: 0.043511430665406095
    mean_lift_gf: 4.43693112993796
    mean_drag_N: 0.027869542875448936
    lift_to_drag: 1.561253833974311
    lift_coefficient: 1.2853022246506889
    aero_power_W: 0.18966911171452322
    damping_power_W: 0.003422105394820833
    input_power_W: 0.19310103107416227
    rotation_amplitude_deg: 69.1674346172277
    alpha_midstroke_deg: 24.42243686993044
    flip_phase_deg: -23.40930042876223
    flip_duration: 0.18475
    floquet_multipliers:
    - [0.17374183321691794, 0.07903588084124342]
    - [0.17374183321691794, -0.07903588084124342]
    - [0.009064910962628077, 0.0]
    - [2.9155411873891925e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.082295399263836e-05}
  stable: true
  collocation_multipliers:
  - [0.17374183321691794, 0.07903588084124342]
  - [0.17374183321691794, -0.07903588084124342]
  - [0.009064910962628077, 0.0]
  - [2.9155411873891925e-06, 0.0]
  arclength: 33.21429205291701
  newton_iterations: 5
- parameter: 13.905567956868216
  frequency_hz: 13.9055679569
  initial_state: [-0.33269129531360153, -0.9232169435478809, 76.75414432310073, -68.89945932971536]
  metrics:
    stroke_amplitude_deg: 57.5030770619789
    mean_lift_N: 0.04330820461923258
    mean_lift_gf: 4.416207840519706
    mean_drag_N: 0.02779011996964319
    lift_to_drag: 1.5584029384018752
    lift_coefficient: 1.285059148130591
    aero_power_W: 0.18863172677936346
    damping_power_W: 0.0034267780196622867
    input_power_W: 0.19208532134832276
    rotation_amplitude_deg: 69.15959680676279
    alpha_midstroke_deg: 24.516311617403264
    flip_phase_deg: -23.427550871706885
    flip_duration: 0.18375000000000002
    floquet_multipliers:
    - [0.23909331491443656, 0.060714119906804496]
    - [0.23909331491443656, -0.060714119906804496]
    - [0.002750371214621495, 0.0]
    - [6.203646440143104e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013960748853050295}
  stable: true
  collocation_multipliers:
  - [0.23909331491443656, 0.060714119906804496]
  - [0.23909331491443656, -0.060714119906804496]
  - [0.002750371214621495, 0.0]
  - [6.203646440143104e-06, 0.0]
  arclength: 33.366407396194525
  newton_iterations: 4
- parameter: 13.935632425355184
  frequency_hz: 13.9356324254
  initial_state: [-0.33862395758805275, -0.9123714777778871, 76.1236116619628, -60.844467151056044]
  metrics:
    stroke_amplitude_deg: 57.199527400589595
    mean_lift_N: 0.0429998097968778
    mean_lift_gf: 4.384760320484345
    mean_drag_N: 0.027665602348792055
    lift_to_drag: 1.55426978436113
    lift_coefficient: 1.2839285597443248
    aero_power_W: 0.18731171336340519
    damping_power_W: 0.0034390981472074795
    input_power_W: 0.1907401495543176
    rotation_amplitude_deg: 69.16154842728923
    alpha_midstroke_deg: 24.44678697173872
    flip_phase_deg: -23.523197454906665
    flip_duration: 0.18100000000000002
    floquet_multipliers:
    - [0.8083349364268777, 0.0]
    - [0.12955053517814, 0.0]
    - [0.015452041660010924, 0.0]
    - [6.995137402524771e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.589780819606289e-05}
  stable: true
  collocation_multipliers:
  - [0.8083349364268777, 0.0]
  - [0.12955053517814, 0.0]
  - [0.015452041660010924, 0.0]
  - [6.995137402524771e-07, 0.0]
  arclength: 33.564157342455296
  newton_iterations: 6
- parameter: 14.133382371615953
  frequency_hz: 14.1333823716
  initial_state: [-0.3660725141696141, -0.8799870822718908, 72.17727946930042, 9.389091206600124]
  metrics:
    stroke_amplitude_deg: 55.11152867967196
    mean_lift_N: 0.04064640046660625
    mean_lift_gf: 4.144779355499202
    mean_drag_N: 0.02645993228858074
    lift_to_drag: 1.5361490733726457
    lift_coefficient: 1.2710350597943836
    aero_power_W: 0.17856846919207342
    damping_power_W: 0.0034921219489869124
    input_power_W: 0.18205383005528525
    rotation_amplitude_deg: 69.16373156045944
    alpha_midstroke_deg: 24.612253995903448
    flip_phase_deg: -25.369719506787938
    flip_duration: 0.18725000000000003
    floquet_multipliers:
    - [0.14548184988873797, 0.16574962959669076]
    - [0.14548184988873797, -0.16574962959669076]
    - [0.1576269004193987, 0.0]
    - [3.17836650812204e-07, 0.0]
    stable: true
    periodicity_residual: 0.00019665213746556425
  verification: {status: verified, energy_balance_error: -3.713783869875741e-05}
  stable: true
  collocation_multipliers:
  - [0.2852930389479236, 0.0]
  - [0.15371123227285544, 0.0]
  - [0.0163014697351064, 0.0]
  - [3.395326912655132e-06, 0.0]
  arclength: 33.76190728871607
  newton_iterations: 3
- parameter: 14.217159798711638
  frequency_hz: 14.2171597987
  initial_state: [-0.3755547808863561, -0.8830541628570917, 70.77747022745025, 24.95022452761151]
  metrics:
    stroke_amplitude_deg: 54.25658181726144
    mean_lift_N: 0.040120590772777756
    mean_lift_gf: 4.091161688525414
    mean_drag_N: 0.026367021959311024
    lift_to_drag: 1.5216201069157875
    lift_coefficient: 1.2792320791581668
    aero_power_W: 0.17497661646766172
    damping_power_W: 0.003463877059315126
    input_power_W: 0.17845095695490296
    rotation_amplitude_deg: 69.11703502929757
    alpha_midstroke_deg: 24.58464339642941
    flip_phase_deg: -24.969789676061545
    flip_duration: 0.20125000000000004
    floquet_multipliers:
    - [0.2083480925564845, 0.06508144191376782]
    - [0.2083480925564845, -0.06508144191376782]
    - [0.04206621707318817, 0.0]
    - [1.4163562181559274e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.8634753798255736e-05}
  stable: true
  collocation_multipliers:
  - [0.2083480925564845, 0.06508144191376782]
  - [0.2083480925564845, -0.06508144191376782]
  - [0.04206621707318817, 0.0]
  - [1.4163562181559274e-06, 0.0]
  arclength: 34.018982218855065
  newton_iterations: 6
- parameter: 14.296438303219762
  frequency_hz: 14.2964383032
  initial_state: [-0.3839599562095702, -0.8889071509752934, 69.43405435429153, 40.24863190131026]
  metrics:
    stroke_amplitude_deg: 53.44568698849497
    mean_lift_N: 0.03958631337872441
    mean_lift_gf: 4.036680556431035
    mean_drag_N: 0.026259225816605565
    lift_to_drag: 1.5075202009074915
    lift_coefficient: 1.2864016636078446
    aero_power_W: 0.1715209339001308
    damping_power_W: 0.003441151886741858
    input_power_W: 0.17496782392969007
    rotation_amplitude_deg: 69.07531714977564
    alpha_midstroke_deg: 24.652178310316202
    flip_phase_deg: -24.607242405184227
    flip_duration: 0.21000000000000002
    floquet_multipliers:
    - [0.13225082338583627, 0.1826487830926608]
    - [0.13225082338583627, -0.1826487830926608]
    - [0.13449371827332113, 0.0]
    - [5.058794344051419e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.279541740044569e-05}
  stable: true
  collocation_multipliers:
  - [0.13225082338583627, 0.1826487830926608]
  - [0.13225082338583627, -0.1826487830926608]
  - [0.13449371827332113, 0.0]
  - [5.058794344051419e-07, 0.0]
  arclength: 34.27605714899406
  newton_iterations: 6
- parameter: 14.330755850135986
  frequency_hz: 14.3307558501
  initial_state: [-0.38736796124840284, -0.8922276204669145, 68.8324943355117, 47.107413398829934]
  metrics:
    stroke_amplitude_deg: 53.085149743843
    mean_lift_N: 0.039335454379963955
    mean_lift_gf: 4.011100057610291
    mean_drag_N: 0.02620778404642102
    lift_to_drag: 1.50090729953705
    lift_coefficient: 1.2894735989780557
    aero_power_W: 0.16998747411633797
    damping_power_W: 0.003432895533216537
    input_power_W: 0.17340090419253915
    rotation_amplitude_deg: 69.05932436815517
    alpha_midstroke_deg: 24.659911946788952
    flip_phase_deg: -24.451997836993602
    flip_duration: 0.21100000000000002
    floquet_multipliers:
    - [0.13811935761526278, 0.17829496993390698]
    - [0.13811935761526278, -0.17829496993390698]
    - [0.11260124196229618, 0.0]
    - [6.466227648219898e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011225695221141264}
  stable: true
  collocation_multipliers:
  - [0.13811935761526278, 0.17829496993390698]
  - [0.13811935761526278, -0.17829496993390698]
  - [0.11260124196229618, 0.0]
  - [6.466227648219898e-07, 0.0]
  arclength: 34.40459461406356
  newton_iterations: 5
- parameter: 14.375556557592304
  frequency_hz: 14.3755565576
  initial_state: [-0.391989076798259, -0.8984975355381143, 68.10157698578625, 56.58344780925414]
  metrics:
    stroke_amplitude_deg: 52.6502161086595
    mean_lift_N: 0.03902018339486834
    mean_lift_gf: 3.9789513641119383
    mean_drag_N: 0.026118025634678653
    lift_to_drag: 1.4939943754040361
    lift_coefficient: 1.2922669159801536
    aero_power_W: 0.16803675188583633
    damping_power_W: 0.0034242923496360066
    input_power_W: 0.17147388112113174
    rotation_amplitude_deg: 69.03406974106184
    alpha_midstroke_deg: 24.565654434280177
    flip_phase_deg: -24.30075370440708
    flip_duration: 0.21050000000000002
    floquet_multipliers:
    - [0.13880476869642622, 0.1766179054919197]
    - [0.13880476869642622, -0.1766179054919197]
    - [0.10501053786530035, 0.0]
    - [7.560742239752717e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.486204648468022e-05}
  stable: true
  collocation_multipliers:
  - [0.13880476869642622, 0.1766179054919197]
  - [0.13880476869642622, -0.1766179054919197]
  - [0.10501053786530035, 0.0]
  - [7.560742239752717e-07, 0.0]
  arclength: 34.571693318653914
  newton_iterations: 6
- parameter: 14.418553576856812
  frequency_hz: 14.4185535769
  initial_state: [-0.3961067449106983, -0.9052611915560707, 67.35546012885027, 66.15143369723796]
  metrics:
    stroke_amplitude_deg: 52.20821973807212
    mean_lift_N: 0.038681719919411196
    mean_lift_gf: 3.9444376947694875
    mean_drag_N: 0.026026746299172978
    lift_to_drag: 1.486229568412873
    lift_coefficient: 1.2950817619215376
    aero_power_W: 0.16608901492935377
    damping_power_W: 0.003418367949815787
    input_power_W: 0.1695009135042431
    rotation_amplitude_deg: 69.01420683716093
    alpha_midstroke_deg: 24.631388232344467
    flip_phase_deg: -24.156453633183062
    flip_duration: 0.20925000000000002
    floquet_multipliers:
    - [0.14949836119052756, 0.16830259493203653]
    - [0.14949836119052756, -0.16830259493203653]
    - [0.05162740313413446, 0.0]
    - [1.6942634266403498e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.816719799741958e-05}
  stable: true
  collocation_multipliers:
  - [0.14949836119052756, 0.16830259493203653]
  - [0.14949836119052756, -0.16830259493203653]
  - [0.05162740313413446, 0.0]
  - [1.6942634266403498e-06, 0.0]
  arclength: 34.738792023244265
  newton_iterations: 5
- parameter: 14.444562906952509
  frequency_hz: 14.444562907
  initial_state: [-0.3986144445842203, -0.9103266912989741, 66.91623657577371, 72.316072015962]
  metrics:
    stroke_amplitude_deg: 51.9488182785437
    mean_lift_N: 0.03847308405508865
    mean_lift_gf: 3.923162757423651
    mean_drag_N: 0.02596185032105333
    lift_to_drag: 1.4819083994136404
    lift_coefficient: 1.2963116311571703
    aero_power_W: 0.16491691889594595
    damping_power_W: 0.0034163708190727187
    input_power_W: 0.16832512204632688
    rotation_amplitude_deg: 69.00376630604376
    alpha_midstroke_deg: 24.625982769156757
    flip_phase_deg: -24.0925656680431
    flip_duration: 0.20775000000000002
    floquet_multipliers:
    - [0.14850220099696965, 0.17351372802889542]
    - [0.14850220099696965, -0.17351372802889542]
    - [0.05139953837840143, 0.0]
    - [1.7702518914621442e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.852317106618391e-05}
  stable: true
  collocation_multipliers:
  - [0.14850220099696965, 0.17351372802889542]
  - [0.14850220099696965, -0.17351372802889542]
  - [0.05139953837840143, 0.0]
  - [1.7702518914621442e-06, 0.0]
  arclength: 34.847406181227996
  newton_iterations: 4
- parameter: 14.478326773830617
  frequency_hz: 14.4783267738
  initial_state: [-0.40192653073741286, -0.9182809929974889, 66.37480945942508, 80.7170236975625]
  metrics:
    stroke_amplitude_deg: 51.62788141965735
    mean_lift_N: 0.038204533574909175
    mean_lift_gf: 3.895778229559449
    mean_drag_N: 0.025865693167809557
    lift_to_drag: 1.4770349793855742
    lift_coefficient: 1.2972453318685322
    aero_power_W: 0.16341929084968787
    damping_power_W: 0.003415374192786996
    input_power_W: 0.1668490119466008
    rotation_amplitude_deg: 68.99096306086251
    alpha_midstroke_deg: 24.601385923782466
    flip_phase_deg: -24.041661053237977
    flip_duration: 0.20625
    floquet_multipliers:
    - [0.15829186949283924, 0.19091168482287202]
    - [0.15829186949283924, -0.19091168482287202]
    - [0.031192323282247428, 0.0]
    - [2.6138530204488905e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.598734843281166e-05}
  stable: true
  collocation_multipliers:
  - [0.15829186949283924, 0.19091168482287202]
  - [0.15829186949283924, -0.19091168482287202]
  - [0.031192323282247428, 0.0]
  - [2.6138530204488905e-06, 0.0]
  arclength: 34.98860458660684
  newton_iterations: 4
- parameter: 14.520220088571618
  frequency_hz: 14.5202200886
  initial_state: [-0.40597285121915444, -0.9302809297914345, 65.68939491123538, 92.49296785261578]
  metrics:
    stroke_amplitude_deg: 51.222729969644035
    mean_lift_N: 0.03783452140918163
    mean_lift_gf: 3.858047489120304
    mean_drag_N: 0.025724505285679697
    lift_to_drag: 1.470757979172619
    lift_coefficient: 1.297564561040869
    aero_power_W: 0.1615088639306781
    damping_power_W: 0.003418541819024958
    input_power_W: 0.16495068432890878
    rotation_amplitude_deg: 68.97621499999137
    alpha_midstroke_deg: 24.685223317388907
    flip_phase_deg: -24.031405396648516
    flip_duration: 0.203
    floquet_multipliers:
    - [0.1826388900517395, 0.1918076213684335]
    - [0.1826388900517395, -0.1918076213684335]
    - [0.010371598778061115, 0.0]
    - [7.846831068194669e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001411244779033945}
  stable: true
  collocation_multipliers:
  - [0.1826388900517395, 0.1918076213684335]
  - [0.1826388900517395, -0.1918076213684335]
  - [0.010371598778061115, 0.0]
  - [7.846831068194669e-06, 0.0]
  arclength: 35.17216251359934
  newton_iterations: 6
- parameter: 14.557310532456373
  frequency_hz: 14.5573105325
  initial_state: [-0.4095117805087516, -0.9442548743741355, 65.07675566190716, 105.02535638237842]
  metrics:
    stroke_amplitude_deg: 50.8557981845594
    mean_lift_N: 0.03745523192246668
    mean_lift_gf: 3.8193707252187727
    mean_drag_N: 0.025564846847474385
    lift_to_drag: 1.46510683775784
    lift_coefficient: 1.2965277575046972
    aero_power_W: 0.15975350207372868
    damping_power_W: 0.0034279978365412194
    input_power_W: 0.16319311253702865
    rotation_amplitude_deg: 68.96850304032763
    alpha_midstroke_deg: 24.674841717500605
    flip_phase_deg: -24.111789946599153
    flip_duration: 0.19900000000000004
    floquet_multipliers:
    - [0.26939536122786767, 0.09513508459730854]
    - [0.26939536122786767, -0.09513508459730854]
    - [0.0024184095105534925, 0.0]
    - [3.1741655785445085e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.11588043037613e-05}
  stable: true
  collocation_multipliers:
  - [0.26939536122786767, 0.09513508459730854]
  - [0.26939536122786767, -0.09513508459730854]
  - [0.0024184095105534925, 0.0]
  - [3.1741655785445085e-05, 0.0]
  arclength: 35.35572044059184
  newton_iterations: 4
- parameter: 14.57675947044275
  frequency_hz: 14.5767594704
  initial_state: [-0.41145931348252335, -0.9540395160066475, 64.77007660199767, 113.11562843779731]
  metrics:
    stroke_amplitude_deg: 50.66770644537929
    mean_lift_N: 0.03722972569772558
    mean_lift_gf: 3.7963754898691784
    mean_drag_N: 0.025456820060012156
    lift_to_drag: 1.4624656814935981
    lift_coefficient: 1.2948454677240189
    aero_power_W: 0.15882205821456563
    damping_power_W: 0.0034372872362793934
    input_power_W: 0.16226244514237664
    rotation_amplitude_deg: 68.9698429896398
    alpha_midstroke_deg: 24.627334411858396
    flip_phase_deg: -24.224764082015135
    flip_duration: 0.1965
    floquet_multipliers:
    - [0.09782415716436724, 0.07662067889341086]
    - [0.09782415716436724, -0.07662067889341086]
    - [0.043277303528185145, 0.0]
    - [9.61385349030829e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9102950956390084e-05}
  stable: true
  collocation_multipliers:
  - [0.09782415716436724, 0.07662067889341086]
  - [0.09782415716436724, -0.07662067889341086]
  - [0.043277303528185145, 0.0]
  - [9.61385349030829e-06, 0.0]
  arclength: 35.475033093136965
  newton_iterations: 5
- parameter: 14.731865918751412
  frequency_hz: 14.7318659188
  initial_state: [-0.4176961896528817, -1.1238622936483482, 63.44212947013446, 218.22634884560838]
  metrics:
    stroke_amplitude_deg: 49.041837880169
    mean_lift_N: 0.03487796646661476
    mean_lift_gf: 3.556562788170757
    mean_drag_N: 0.02403016156599245
    lift_to_drag: 1.4514245512179225
    lift_coefficient: 1.267694882924124
    aero_power_W: 0.15190499396494397
    damping_power_W: 0.0035088450319033368
    input_power_W: 0.15540439725832075
    rotation_amplitude_deg: 69.00333049885971
    alpha_midstroke_deg: 24.7615393537695
    flip_phase_deg: -27.212993281794997
    flip_duration: 0.2015
    floquet_multipliers:
    - [0.10473720077223134, 0.23392574107745084]
    - [0.10473720077223134, -0.23392574107745084]
    - [0.17528480002280208, 0.0]
    - [1.2876955557834653e-06, 0.0]
    stable: true
    periodicity_residual: 0.0007979875230943927
  verification: {status: verified, energy_balance_error: -6.075592900285112e-05}
  stable: true
  collocation_multipliers:
  - [0.42073075428035245, 0.0]
  - [0.031463314674040135, 0.24102188494389123]
  - [0.031463314674040135, -0.24102188494389123]
  - [6.120247450532202e-07, 0.0]
  arclength: 35.63013954144563
  newton_iterations: 3
- parameter: 14.771322740255128
  frequency_hz: 14.7713227403
  initial_state: [-0.4189712197666934, -1.136643897693727, 62.911860226939076, 223.3008018991513]
  metrics:
    stroke_amplitude_deg: 48.649906841988255
    mean_lift_N: 0.03464667393968457
    mean_lift_gf: 3.532977514205623
    mean_drag_N: 0.023993899058361436
    lift_to_drag: 1.4439784820054427
    lift_coefficient: 1.272832687111831
    aero_power_W: 0.15028979819402735
    damping_power_W: 0.0034894927379827863
    input_power_W: 0.15378644060330587
    rotation_amplitude_deg: 68.97686222679086
    alpha_midstroke_deg: 24.83460325054891
    flip_phase_deg: -27.000874238008535
    flip_duration: 0.27325
    floquet_multipliers:
    - [0.2721688855346375, 0.0]
    - [0.054090500925318336, 0.24572181783206992]
    - [0.054090500925318336, -0.24572181783206992]
    - [9.239067087420249e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.64909082210855e-05}
  stable: true
  collocation_multipliers:
  - [0.2721688855346375, 0.0]
  - [0.054090500925318336, 0.24572181783206992]
  - [0.054090500925318336, -0.24572181783206992]
  - [9.239067087420249e-07, 0.0]
  arclength: 35.73095873284626
  newton_iterations: 5
- parameter: 14.823072999487911
  frequency_hz: 14.8230729995
  initial_state: [-0.4202324194203104, -1.152255563688053, 62.35840029356235, 220.29000304608815]
  metrics:
    stroke_amplitude_deg: 48.12005904625792
    mean_lift_N: 0.0343279689729874
    mean_lift_gf: 3.500478652035853
    mean_drag_N: 0.023952454760242
    lift_to_drag: 1.4331712267741101
    lift_coefficient: 1.280064584735267
    aero_power_W: 0.14815567238507726
    damping_power_W: 0.0034641771715632286
    input_power_W: 0.15161218289888678
    rotation_amplitude_deg: 68.94355243581201
    alpha_midstroke_deg: 24.82616990141094
    flip_phase_deg: -26.699036012203788
    flip_duration: 0.27025
    floquet_multipliers:
    - [0.3040843022204143, 0.0]
    - [0.057674368145565647, 0.24115495931337097]
    - [0.057674368145565647, -0.24115495931337097]
    - [9.23556819003434e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.056755735007771e-05}
  stable: true
  collocation_multipliers:
  - [0.3040843022204143, 0.0]
  - [0.057674368145565647, 0.24115495931337097]
  - [0.057674368145565647, -0.24115495931337097]
  - [9.23556819003434e-07, 0.0]
  arclength: 35.86202368166708
  newton_iterations: 4
- parameter: 14.892617952686374
  frequency_hz: 14.8926179527
  initial_state: [-0.4221034356510412, -1.1729093063309497, 62.05333084775676, 191.4055699820511]
  metrics:
    stroke_amplitude_deg: 47.43803563525251
    mean_lift_N: 0.03390164306147656
    mean_lift_gf: 3.4570055076378337
    mean_drag_N: 0.023877561197893124
    lift_to_drag: 1.4198117965442774
    lift_coefficient: 1.2886584540122252
    aero_power_W: 0.1453394931894162
    damping_power_W: 0.003433483069085871
    input_power_W: 0.14877347333386484
    rotation_amplitude_deg: 68.90228114265231
    alpha_midstroke_deg: 24.835029288542078
    flip_phase_deg: -26.323862394749515
    flip_duration: 0.2665
    floquet_multipliers:
    - [0.2619569364721024, 0.0]
    - [0.06595583405881215, 0.24065760485567625]
    - [0.06595583405881215, -0.24065760485567625]
    - [1.1988387193656328e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.3411558636144427e-06}
  stable: true
  collocation_multipliers:
  - [0.2619569364721024, 0.0]
  - [0.06595583405881215, 0.24065760485567625]
  - [0.06595583405881215, -0.24065760485567625]
  - [1.1988387193656328e-06, 0.0]
  arclength: 36.032408115134146
  newton_iterations: 7
- parameter: 14.93239289742802
  frequency_hz: 14.9323928974
  initial_state: [-0.4231133054396799, -1.1829058597317978, 62.03090769029193, 162.7023201916527]
  metrics:
    stroke_amplitude_deg: 47.05323036695227
    mean_lift_N: 0.03365568516968287
    mean_lift_gf: 3.431924782640644
    mean_drag_N: 0.023828960776852877
    lift_to_drag: 1.4123857722899749
    lift_coefficient: 1.2934013249153211
    aero_power_W: 0.14373745802248078
    damping_power_W: 0.0034168655757840847
    input_power_W: 0.1471650777669006
    rotation_amplitude_deg: 68.87779452175629
    alpha_midstroke_deg: 24.830294570918777
    flip_phase_deg: -26.11323721388167
    flip_duration: 0.26425000000000004
    floquet_multipliers:
    - [0.09970127241835039, 0.2366426234449535]
    - [0.09970127241835039, -0.2366426234449535]
    - [0.16384499793024063, 0.0]
    - [1.9922295360062623e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.307554753426845e-05}
  stable: true
  collocation_multipliers:
  - [0.09970127241835039, 0.2366426234449535]
  - [0.09970127241835039, -0.2366426234449535]
  - [0.16384499793024063, 0.0]
  - [1.9922295360062623e-06, 0.0]
  arclength: 36.134638775214384
  newton_iterations: 4
- parameter: 14.98421181600895
  frequency_hz: 14.984211816
  initial_state: [-0.42423125922245447, -1.1929554547219479, 62.079230017944944, 115.0810530154792]
  metrics:
    stroke_amplitude_deg: 46.544746477443894
    mean_lift_N: 0.03331972812721182
    mean_lift_gf: 3.397666698333459
    mean_drag_N: 0.023765464784240443
    lift_to_drag: 1.4020229955404482
    lift_coefficient: 1.299585553308454
    aero_power_W: 0.14164731001010508
    damping_power_W: 0.0033967667289276178
    input_power_W: 0.14503762135038234
    rotation_amplitude_deg: 68.84941341081456
    alpha_midstroke_deg: 24.771617296243598
    flip_phase_deg: -25.83533021130041
    flip_duration: 0.261
    floquet_multipliers:
    - [0.48595249876161717, 0.0]
    - [-0.0002674728563491157, 0.24899659756151432]
    - [-0.0002674728563491157, -0.24899659756151432]
    - [7.744089269217095e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.45083736912993e-05}
  stable: true
  collocation_multipliers:
  - [0.48595249876161717, 0.0]
  - [-0.0002674728563491157, 0.24899659756151432]
  - [-0.0002674728563491157, -0.24899659756151432]
  - [7.744089269217095e-07, 0.0]
  arclength: 36.26753863331869
  newton_iterations: 5
- parameter: 15.0
  frequency_hz: 15.0
  initial_state: [-0.42477001319481006, -1.1955927267273068, 62.16650767448713, 96.05906986631051]
  metrics:
    stroke_amplitude_deg: 46.40431932520699
    mean_lift_N: 0.03322416542958737
    mean_lift_gf: 3.3879220151211036
    mean_drag_N: 0.023738303064496515
    lift_to_drag: 1.3996015359361598
    lift_coefficient: 1.300970114670813
    aero_power_W: 0.1410284202406354
    damping_power_W: 0.0033914020155616635
    input_power_W: 0.1444320238911339
    rotation_amplitude_deg: 68.84043170226273
    alpha_midstroke_deg: 24.85690353010998
    flip_phase_deg: -25.76832550229545
    flip_duration: 0.26
    floquet_multipliers:
    - [0.09562950130131506, 0.23710448959677155]
    - [0.09562950130131506, -0.23710448959677155]
    - [0.14583254512336513, 0.0]
    - [2.536141474817995e-06, 0.0]
    stable: true
    periodicity_residual: 0.009434151050576406
  verification: {status: verified, energy_balance_error: 8.448012156954031e-05}
  stable: true
  collocation_multipliers:
  - [0.05432449479294939, 0.24931469592021988]
  - [0.05432449479294939, -0.24931469592021988]
  - [0.23049264072203912, 0.0]
  - [1.635101984947876e-06, 0.0]
  arclength: 36.30975080092372
  newton_iterations: 4
