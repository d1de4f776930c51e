format: thorax-ocp-result/1
name: sweep_case_a
status: {success: true, message: 'branch traced from 5 to 15: 259 points (244 unverified, 15 verified),
    14 folds', code: complete}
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
    solve_time_s: 0.07403135400090832
    start: harmonic balance + CVODES cycles
    mesh: adapted
    attempts: ['adapted (Newton): Newton_Converged (2 it)']
    total_time_s: 0.14050602799397893
  continuation: {corrector: Newton (condensed collocation), time_s: 9.066276365003432, jacobian_evaluations: 1478,
    rejected_steps: 64, event_mesh_renewals: 48, folds_stepped_over: 2, points: 259, continuation_time_s: 9.066327171996818,
    start_time_s: 0.2316941110038897, start: harmonic balance + CVODES cycles, verification_time_s: 7.524955118002254,
    total_time_s: 16.82297640100296}
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 0.43548674799967557
  wall_time_s: 17.26692064999952
  date: '2026-12-16T22:07:06Z'
sweep:
  parameter: frequency_hz
  key_path: model.excitation.frequency_hz
  points: 259
  special_points:
  - kind: fold
    parameter: 6.837155995432763
    frequency_hz: 6.83715599543
    between_points: [12, 13]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 41.62904312861541
    mean_lift_gf: 0.733947754137589
    aero_power_W: 0.013424221492906983
    collocation_multipliers:
    - [1.0000030183402533, 0.0]
    - [0.34211233518569095, 0.0]
    - [0.00039966074919462244, 0.0]
    - [2.638488674133782e-05, 0.0]
    floquet_multipliers:
    - [1.0020679014155323, 0.0]
    - [0.3421211867106109, 0.0]
    - [2.6363704946093946e-05, 0.0]
    - [0.00039991693613300054, 0.0]
    periodicity_residual: 1.982628113791087e-06
  - kind: fold
    parameter: 6.835257146395563
    frequency_hz: 6.8352571464
    between_points: [15, 16]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 41.72050901053881
    mean_lift_gf: 0.737088574066723
    aero_power_W: 0.013570857647890658
    collocation_multipliers:
    - [1.0000000567754352, 0.0]
    - [0.2908542852640241, 0.0]
    - [0.0009837458922380114, 0.0]
    - [1.1647032690130192e-05, 0.0]
    floquet_multipliers:
    - [0.9988198995060444, 0.0]
    - [0.29088211604411135, 0.0]
    - [0.0009802735716797132, 0.0]
    - [1.1698123055537294e-05, 0.0]
    periodicity_residual: 1.007769385062697e-05
  - kind: fold
    parameter: 12.114357535188049
    frequency_hz: 12.1143575352
    between_points: [130, 131]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 70.88876442235176
    mean_lift_gf: 5.060962495277076
    aero_power_W: 0.21388726787625778
    collocation_multipliers:
    - [1.0000000010322159, 0.0]
    - [0.16448741517472712, 0.0]
    - [0.10628664144721887, 0.0]
    - [3.7162192744089785e-10, 0.0]
    floquet_multipliers:
    - [1.2454363833350732, 0.0]
    - [0.16581984111247436, 0.0]
    - [0.10418821941469168, 0.0]
    - [1.039879603728577e-09, 0.0]
    periodicity_residual: 0.005478723709957769
  - kind: fold
    parameter: 12.10060779557032
    frequency_hz: 12.1006077956
    between_points: [133, 134]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 70.96790022844749
    mean_lift_gf: 5.041372192750778
    aero_power_W: 0.2137759828937262
    collocation_multipliers:
    - [1.0006417811465678, 0.0]
    - [0.17060759045152674, 0.0]
    - [0.07786401075857594, 0.0]
    - [2.3160407832726884e-09, 0.0]
    floquet_multipliers:
    - [0.6870689034157759, 0.0]
    - [0.17320873169157983, 0.0]
    - [0.07503528635324645, 0.0]
    - [2.6072935998073702e-09, 0.0]
    periodicity_residual: 0.00034818281716259697
  - kind: fold
    parameter: 12.847270640963885
    frequency_hz: 12.847270641
    between_points: [159, 160]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 66.83756909804355
    mean_lift_gf: 5.039784741493051
    aero_power_W: 0.21822477910691995
    collocation_multipliers:
    - [0.9999999985444745, 0.0]
    - [0.1273477470133269, 0.047872639613426464]
    - [0.1273477470133269, -0.047872639613426464]
    - [1.699016627951493e-09, 0.0]
    floquet_multipliers:
    - [1.06266768836575, 0.0]
    - [0.12770448306040602, 0.04691179324488559]
    - [0.12770448306040602, -0.04691179324488559]
    - [3.965232530652311e-09, 0.0]
    periodicity_residual: 0.0018535017931709038
  - kind: fold
    parameter: 12.822680863252899
    frequency_hz: 12.8226808633
    between_points: [164, 165]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 67.02819264167263
    mean_lift_gf: 5.01020567945919
    aero_power_W: 0.2185750964511405
    collocation_multipliers:
    - [1.0000004158407678, 0.0]
    - [0.18613635184541807, 0.0]
    - [0.0828622049202472, 0.0]
    - [1.7213237140883156e-09, 0.0]
    floquet_multipliers:
    - [0.7767545572393232, 0.0]
    - [0.1915707981566704, 0.0]
    - [0.07383566102037965, 0.0]
    - [7.615617920032449e-09, 0.0]
    periodicity_residual: 0.001645043690703907
  - kind: fold
    parameter: 13.419272433714072
    frequency_hz: 13.4192724337
    between_points: [185, 186]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 62.21259089885988
    mean_lift_gf: 4.756574204622663
    aero_power_W: 0.20647793462111902
    collocation_multipliers:
    - [1.0000012455519562, 0.0]
    - [0.11730638923491962, 0.08621432726671759]
    - [0.11730638923491962, -0.08621432726671759]
    - [7.557937682979034e-08, 0.0]
    floquet_multipliers:
    - [0.8967632931532927, 0.0]
    - [0.12086684192075609, 0.09013380357472227]
    - [0.12086684192075609, -0.09013380357472227]
    - [1.4837761010606436e-08, 0.0]
    periodicity_residual: 0.010222107082823928
  - kind: fold
    parameter: 13.377878074868358
    frequency_hz: 13.3778780749
    between_points: [189, 190]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 62.56336980628059
    mean_lift_gf: 4.723610982940868
    aero_power_W: 0.20762705540699383
    collocation_multipliers:
    - [1.0000071270553783, 0.0]
    - [0.238551728819833, 0.0]
    - [0.05687701752219435, 0.0]
    - [2.0292573686100126e-08, 0.0]
    floquet_multipliers:
    - [3.242257678569449, 0.0]
    - [0.176337422605499, 0.0]
    - [0.10723497330428367, 0.0]
    - [5.285771035729812e-09, 0.0]
    periodicity_residual: 0.016420510509434785
  - kind: fold
    parameter: 13.377878074868358
    frequency_hz: 13.3778780749
    between_points: [189, 190]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 62.56336980628059
    mean_lift_gf: 4.723610982940868
    aero_power_W: 0.20762705540699383
    collocation_multipliers:
    - [1.0000071270553783, 0.0]
    - [0.238551728819833, 0.0]
    - [0.05687701752219435, 0.0]
    - [2.0292573686100126e-08, 0.0]
    floquet_multipliers:
    - [3.242257678569449, 0.0]
    - [0.176337422605499, 0.0]
    - [0.10723497330428367, 0.0]
    - [5.285771035729812e-09, 0.0]
    periodicity_residual: 0.016420510509434785
  - kind: fold
    parameter: 13.42190580960339
    frequency_hz: 13.4219058096
    between_points: [201, 202]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 62.14105071956506
    mean_lift_gf: 4.698948357772829
    aero_power_W: 0.20623908922415554
    collocation_multipliers:
    - [0.9999999991110577, 0.0]
    - [0.12001675609176399, 0.08753770420024938]
    - [0.12001675609176399, -0.08753770420024938]
    - [6.981029643347742e-09, 0.0]
    floquet_multipliers:
    - [0.16603741680292566, 0.10853336381381803]
    - [0.16603741680292566, -0.10853336381381803]
    - [0.10221992818486858, 0.0]
    - [9.046012933446674e-08, 0.0]
    periodicity_residual: 0.0002316174873838465
  - kind: fold
    parameter: 13.975795440102102
    frequency_hz: 13.9757954401
    between_points: [213, 214]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 56.84042806366211
    mean_lift_gf: 4.318425134127282
    aero_power_W: 0.18552097808380213
    collocation_multipliers:
    - [0.9998950826505797, 0.0]
    - [0.1016329179730994, 0.11773854510119619]
    - [0.1016329179730994, -0.11773854510119619]
    - [7.180826233601891e-08, 0.0]
    floquet_multipliers:
    - [1.010933095949158, 0.0]
    - [0.10260217198716565, 0.11811176168253273]
    - [0.10260217198716565, -0.11811176168253273]
    - [5.515111907638428e-08, 0.0]
    periodicity_residual: 0.0009578857133973309
  - kind: fold
    parameter: 13.921616657918133
    frequency_hz: 13.9216166579
    between_points: [217, 218]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 57.368309494791674
    mean_lift_gf: 4.278350921409153
    aero_power_W: 0.18760253051619732
    collocation_multipliers:
    - [1.0000002572405686, 0.0]
    - [0.23318472977099025, 0.0]
    - [0.09859033184901535, 0.0]
    - [3.938072523677888e-08, 0.0]
    floquet_multipliers:
    - [0.863747920926642, 0.0]
    - [0.25444665568556485, 0.0]
    - [0.08819452735914854, 0.0]
    - [7.920603435256638e-08, 0.0]
    periodicity_residual: 0.0014259989995450057
  - kind: fold
    parameter: 14.611748798472581
    frequency_hz: 14.6117487985
    between_points: [236, 237]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 50.3418183871611
    mean_lift_gf: 3.724218853533831
    aero_power_W: 0.15694386453445494
    collocation_multipliers:
    - [0.9999839244714013, 0.0]
    - [0.08045505725523297, 0.1581193945758355]
    - [0.08045505725523297, -0.1581193945758355]
    - [3.276618933181491e-07, 0.0]
    floquet_multipliers:
    - [0.9897821750118841, 0.0]
    - [0.0793940160539708, 0.1569913258766979]
    - [0.0793940160539708, -0.1569913258766979]
    - [2.7047794708467295e-07, 0.0]
    periodicity_residual: 0.005191739910055139
  - kind: fold
    parameter: 14.532984086300676
    frequency_hz: 14.5329840863
    between_points: [241, 242]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 51.13599250911657
    mean_lift_gf: 3.6800121433449373
    aero_power_W: 0.16020871662966502
    collocation_multipliers:
    - [1.0000072850675588, 0.0]
    - [0.2718083557958868, 0.0]
    - [0.1250475298415288, 0.0]
    - [2.0194565460274826e-07, 0.0]
    floquet_multipliers:
    - [1.1747971665170875, 0.0]
    - [0.224852647460955, 0.0]
    - [0.14751894280110647, 0.0]
    - [2.497227398271814e-07, 0.0]
    periodicity_residual: 0.003058565919429534
  peaks:
    stroke_amplitude: {value_deg: 72.33114258713361, parameter: 11.30609338212776, frequency_hz: 11.306093382164377,
      stable: true}
    mean_lift: {value_gf: 5.10245659264486, parameter: 12.562245645511936, frequency_hz: 12.562245645531888,
      stable: true}
  jumps: []
  hysteresis_band: null
orbits:
- parameter: 5.0
  frequency_hz: 5.0
  initial_state: [0.5899598028059387, 0.10220760768082093, 1.4582748878254963, 36.31082007757667]
  metrics:
    stroke_amplitude_deg: 33.9514991068651
    mean_lift_N: 0.002889872074923254
    mean_lift_gf: 0.29468494082314084
    mean_drag_N: 0.00413462778317369
    lift_to_drag: 0.6989437082302542
    lift_coefficient: 1.9025376976558446
    aero_power_W: 0.006255181265021095
    damping_power_W: 8.496801027595617e-05
    input_power_W: 0.006340149275307144
    rotation_amplitude_deg: 46.67614872500849
    alpha_midstroke_deg: 44.59666656893682
    flip_phase_deg: 11.532303156486451
    flip_duration: 0.39325
    floquet_multipliers:
    - [0.05461337256320013, 0.0]
    - [0.017337009762392653, 0.0]
    - [-0.0004409729670109362, 0.0012465164971147216]
    - [-0.0004409729670109362, -0.0012465164971147216]
    stable: true
    periodicity_residual: 1.7580620152735087e-08
  verification: {status: verified, energy_balance_error: 1.5919376955440666e-12}
  stable: true
  collocation_multipliers:
  - [0.0546158510693142, 0.0]
  - [0.01732901372509735, 0.0]
  - [-0.0004409895550118139, 0.0012469229737498847]
  - [-0.0004409895550118139, -0.0012469229737498847]
  arclength: 0.0
  newton_iterations: 1
- parameter: 5.036853758376269
  frequency_hz: 5.03685375838
  initial_state: [0.5930065367106075, 0.09285823527366834, 1.340434975403854, 38.129236404362906]
  metrics:
    stroke_amplitude_deg: 34.09589437204638
    mean_lift_N: 0.002958414131021775
    mean_lift_gf: 0.30167428541059127
    mean_drag_N: 0.00419271698038138
    lift_to_drag: 0.705607877866507
    lift_coefficient: 1.9030433544154677
    aero_power_W: 0.006380865531208214
    damping_power_W: 9.001161685117885e-05
    input_power_W: 0.006470877148070582
    rotation_amplitude_deg: 46.96488696950133
    alpha_midstroke_deg: 44.416785746775545
    flip_phase_deg: 10.09505260493641
    flip_duration: 0.39325
    floquet_multipliers:
    - [0.03013137116342593, 0.009731277348683579]
    - [0.03013137116342593, -0.009731277348683579]
    - [-0.00025475835265673, 0.0012475291440800624]
    - [-0.00025475835265673, -0.0012475291440800624]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7291078460115989e-12}
  stable: true
  collocation_multipliers:
  - [0.03013137116342593, 0.009731277348683579]
  - [0.03013137116342593, -0.009731277348683579]
  - [-0.00025475835265673, 0.0012475291440800624]
  - [-0.00025475835265673, -0.0012475291440800624]
  arclength: 0.05
  newton_iterations: 2
- parameter: 5.084661814664016
  frequency_hz: 5.08466181466
  initial_state: [0.5971643046604234, 0.07777717962111078, 1.226112874408034, 40.376111184072535]
  metrics:
    stroke_amplitude_deg: 34.307089415298314
    mean_lift_N: 0.0030494338980510544
    mean_lift_gf: 0.3109557186247143
    mean_drag_N: 0.0042694188374954615
    lift_to_drag: 0.7142503497829512
    lift_coefficient: 1.9012529466146928
    aero_power_W: 0.0065488471240155955
    damping_power_W: 9.656605579315758e-05
    input_power_W: 0.006645413179821963
    rotation_amplitude_deg: 47.27550463931768
    alpha_midstroke_deg: 44.19665989731732
    flip_phase_deg: 8.391313746299396
    flip_duration: 0.39325
    floquet_multipliers:
    - [0.019411522834796826, 0.028571069672053667]
    - [0.019411522834796826, -0.028571069672053667]
    - [-3.4715905501940325e-05, 0.0011530288738121886]
    - [-3.4715905501940325e-05, -0.0011530288738121886]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.987829201460067e-12}
  stable: true
  collocation_multipliers:
  - [0.019411522834796826, 0.028571069672053667]
  - [0.019411522834796826, -0.028571069672053667]
  - [-3.4715905501940325e-05, 0.0011530288738121886]
  - [-3.4715905501940325e-05, -0.0011530288738121886]
  arclength: 0.115
  newton_iterations: 2
- parameter: 5.147057348277089
  frequency_hz: 5.14705734828
  initial_state: [0.6027311089650159, 0.05411157340425432, 1.1465728213935482, 43.02828890077148]
  metrics:
    stroke_amplitude_deg: 34.606529970287696
    mean_lift_N: 0.0031716305342137366
    mean_lift_gf: 0.3234163077313595
    mean_drag_N: 0.004369827134120775
    lift_to_drag: 0.725802288481574
    lift_coefficient: 1.8965357707738038
    aero_power_W: 0.006775031196487687
    damping_power_W: 0.00010500975656456173
    input_power_W: 0.006880040953082518
    rotation_amplitude_deg: 47.59172176599576
    alpha_midstroke_deg: 44.02005070809277
    flip_phase_deg: 6.491578759535042
    flip_duration: 0.39275000000000004
    floquet_multipliers:
    - [0.0011742202321417625, 0.04103115269359949]
    - [0.0011742202321417625, -0.04103115269359949]
    - [0.00013340932754878732, 0.0009482324063543834]
    - [0.00013340932754878732, -0.0009482324063543834]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.399535824107314e-12}
  stable: true
  collocation_multipliers:
  - [0.0011742202321417625, 0.04103115269359949]
  - [0.0011742202321417625, -0.04103115269359949]
  - [0.00013340932754878732, 0.0009482324063543834]
  - [0.00013340932754878732, -0.0009482324063543834]
  arclength: 0.1995
  newton_iterations: 2
- parameter: 5.229377870565196
  frequency_hz: 5.22937787057
  initial_state: [0.6099409550641182, 0.018563726090269596, 1.1558833846982688, 45.94142665886115]
  metrics:
    stroke_amplitude_deg: 35.011923374956574
    mean_lift_N: 0.003338013001402893
    mean_lift_gf: 0.3403825976661646
    mean_drag_N: 0.004499161013482234
    lift_to_drag: 0.7419189914297727
    lift_coefficient: 1.8891594147520758
    aero_power_W: 0.007081881571869721
    damping_power_W: 0.00011580801253746228
    input_power_W: 0.0071976895845291605
    rotation_amplitude_deg: 47.90229299799318
    alpha_midstroke_deg: 43.82565197374351
    flip_phase_deg: 4.509145691295497
    flip_duration: 0.391
    floquet_multipliers:
    - [-0.027293126160038567, 0.045004462526558674]
    - [-0.027293126160038567, -0.045004462526558674]
    - [0.000200658704676118, 0.0007127343702289315]
    - [0.000200658704676118, -0.0007127343702289315]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6946746396047488e-11}
  stable: true
  collocation_multipliers:
  - [-0.027293126160038567, 0.045004462526558674]
  - [-0.027293126160038567, -0.045004462526558674]
  - [0.000200658704676118, 0.0007127343702289315]
  - [0.000200658704676118, -0.0007127343702289315]
  arclength: 0.30935
  newton_iterations: 2
- parameter: 5.339652408938675
  frequency_hz: 5.33965240894
  initial_state: [0.6188601901612443, -0.03158818843461031, 1.3285382135119181, 48.81953254309987]
  metrics:
    stroke_amplitude_deg: 35.532060160632
    mean_lift_N: 0.0035682116541348083
    mean_lift_gf: 0.3638563275058056
    mean_drag_N: 0.004661808406383844
    lift_to_drag: 0.7654136212995213
    lift_coefficient: 1.880599978980365
    aero_power_W: 0.007500815390587955
    damping_power_W: 0.00012966547181342364
    input_power_W: 0.00763048086338693
    rotation_amplitude_deg: 48.22998581406498
    alpha_midstroke_deg: 43.60592987873929
    flip_phase_deg: 2.5540606842746403
    flip_duration: 0.38775000000000004
    floquet_multipliers:
    - [-0.06529373111725162, 0.02903069876721676]
    - [-0.06529373111725162, -0.02903069876721676]
    - [0.00019338331519068246, 0.0005125752658345482]
    - [0.00019338331519068246, -0.0005125752658345482]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2915974586944962e-10}
  stable: true
  collocation_multipliers:
  - [-0.06529373111725162, 0.02903069876721676]
  - [-0.06529373111725162, -0.02903069876721676]
  - [0.00019338331519068246, 0.0005125752658345482]
  - [0.00019338331519068246, -0.0005125752658345482]
  arclength: 0.45215500000000003
  newton_iterations: 2
- parameter: 5.489592044620093
  frequency_hz: 5.48959204462
  initial_state: [0.6294111520679916, -0.09692475479118665, 1.7367322437777548, 51.297920188656505]
  metrics:
    stroke_amplitude_deg: 36.170595962864645
    mean_lift_N: 0.0038913234840373487
    mean_lift_gf: 0.3968045646614643
    mean_drag_N: 0.004860265794059786
    lift_to_drag: 0.8006400573386999
    lift_coefficient: 1.8724853760746152
    aero_power_W: 0.00807462554328193
    damping_power_W: 0.00014794442895288716
    input_power_W: 0.008222569972250392
    rotation_amplitude_deg: 48.682266177897326
    alpha_midstroke_deg: 43.2259740050479
    flip_phase_deg: 0.6800983588646707
    flip_duration: 0.21975
    floquet_multipliers:
    - [-0.09766470160415577, 0.025680972581130834]
    - [-0.09766470160415577, -0.025680972581130834]
    - [0.00016026707870352998, 0.0003672799075865329]
    - [0.00016026707870352998, -0.0003672799075865329]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8941566092911945e-12}
  stable: true
  collocation_multipliers:
  - [-0.09766470160415577, 0.025680972581130834]
  - [-0.09766470160415577, -0.025680972581130834]
  - [0.00016026707870352998, 0.0003672799075865329]
  - [0.00016026707870352998, -0.0003672799075865329]
  arclength: 0.6378015
  newton_iterations: 3
- parameter: 5.694736966737736
  frequency_hz: 5.69473696674
  initial_state: [0.6417850124981442, -0.17530593681859263, 2.412408975674294, 53.18632182126997]
  metrics:
    stroke_amplitude_deg: 36.94887977258963
    mean_lift_N: 0.004348434554257937
    mean_lift_gf: 0.44341692160502694
    mean_drag_N: 0.0050946054729768915
    lift_to_drag: 0.853537055484112
    lift_coefficient: 1.8633550681016344
    aero_power_W: 0.008859261931437858
    damping_power_W: 0.00017344795422885996
    input_power_W: 0.009032709885684567
    rotation_amplitude_deg: 49.495484339354974
    alpha_midstroke_deg: 42.41680896946101
    flip_phase_deg: -1.1474405029238317
    flip_duration: 0.20550000000000002
    floquet_multipliers:
    - [-0.07521990648579308, 0.12631837833048654]
    - [-0.07521990648579308, -0.12631837833048654]
    - [0.00012730788977560303, 0.00026696550651044847]
    - [0.00012730788977560303, -0.00026696550651044847]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9761128467976997e-12}
  stable: true
  collocation_multipliers:
  - [-0.07521990648579308, 0.12631837833048654]
  - [-0.07521990648579308, -0.12631837833048654]
  - [0.00012730788977560303, 0.00026696550651044847]
  - [0.00012730788977560303, -0.00026696550651044847]
  arclength: 0.8791419500000001
  newton_iterations: 3
- parameter: 5.9736112801655015
  frequency_hz: 5.97361128017
  initial_state: [0.6572901084055879, -0.2641778985452462, 3.338495317512912, 54.67448622907829]
  metrics:
    stroke_amplitude_deg: 37.9473981455133
    mean_lift_N: 0.004994897239652923
    mean_lift_gf: 0.5093377697432786
    mean_drag_N: 0.005361845518010625
    lift_to_drag: 0.9315630640373525
    lift_coefficient: 1.844171067723926
    aero_power_W: 0.009926203177615903
    damping_power_W: 0.00021154911926385745
    input_power_W: 0.010137752296900521
    rotation_amplitude_deg: 53.128697511936195
    alpha_midstroke_deg: 40.76672780092926
    flip_phase_deg: -3.0473193447963487
    flip_duration: 0.218
    floquet_multipliers:
    - [0.07814028674622914, 0.2025219389631358]
    - [0.07814028674622914, -0.2025219389631358]
    - [0.00010718653903564895, 0.00019686461120778232]
    - [0.00010718653903564895, -0.00019686461120778232]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0479200396432525e-12}
  stable: true
  collocation_multipliers:
  - [0.07814028674622914, 0.2025219389631358]
  - [0.07814028674622914, -0.2025219389631358]
  - [0.00010718653903564895, 0.00019686461120778232]
  - [0.00010718653903564895, -0.00019686461120778232]
  arclength: 1.1928845350000001
  newton_iterations: 3
- parameter: 6.3477898935449515
  frequency_hz: 6.34778989354
  initial_state: [0.679351002587176, -0.3641442497030336, 4.500661716012719, 56.23047772733737]
  metrics:
    stroke_amplitude_deg: 39.35939127116298
    mean_lift_N: 0.005905629368328028
    mean_lift_gf: 0.6022066014722691
    mean_drag_N: 0.0056528317521128656
    lift_to_drag: 1.0447205272155276
    lift_coefficient: 1.7948862291428365
    aero_power_W: 0.01136981349164774
    damping_power_W: 0.00027204042120950573
    input_power_W: 0.01164185391288282
    rotation_amplitude_deg: 58.48736704356968
    alpha_midstroke_deg: 37.952913166818924
    flip_phase_deg: -5.1796315609658405
    flip_duration: 0.247
    floquet_multipliers:
    - [0.38884451814728194, 0.0]
    - [0.26063623558912974, 0.0]
    - [0.0001048240682278189, 0.00013861550978153922]
    - [0.0001048240682278189, -0.00013861550978153922]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.196836108590842e-12}
  stable: true
  collocation_multipliers:
  - [0.38884451814728194, 0.0]
  - [0.26063623558912974, 0.0]
  - [0.0001048240682278189, 0.00013861550978153922]
  - [0.0001048240682278189, -0.00013861550978153922]
  arclength: 1.6007498955000004
  newton_iterations: 3
- parameter: 6.58059676904144
  frequency_hz: 6.58059676904
  initial_state: [0.694989977206521, -0.42018876837375957, 5.189905441050222, 57.19948246957865]
  metrics:
    stroke_amplitude_deg: 40.3425668968954
    mean_lift_N: 0.0064967850338596405
    mean_lift_gf: 0.6624877031259034
    mean_drag_N: 0.005802783607520651
    lift_to_drag: 1.119598019378068
    lift_coefficient: 1.7488535894738364
    aero_power_W: 0.012281126704991275
    damping_power_W: 0.0003163433465069054
    input_power_W: 0.012597470051526472
    rotation_amplitude_deg: 61.59403289631293
    alpha_midstroke_deg: 35.99063613344562
    flip_phase_deg: -6.390289732309861
    flip_duration: 0.394
    floquet_multipliers:
    - [0.37642449225585417, 0.05076759124916082]
    - [0.37642449225585417, -0.05076759124916082]
    - [0.00011781615394281509, 0.00010215410136578985]
    - [0.00011781615394281509, -0.00010215410136578985]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.2457820001253846e-12}
  stable: true
  collocation_multipliers:
  - [0.37642449225585417, 0.05076759124916082]
  - [0.37642449225585417, -0.05076759124916082]
  - [0.00011781615394281509, 0.00010215410136578985]
  - [0.00011781615394281509, -0.00010215410136578985]
  arclength: 1.8507498955000004
  newton_iterations: 2
- parameter: 6.7328587587957065
  frequency_hz: 6.7328587588
  initial_state: [0.706328445332443, -0.4555645672901847, 5.639412956435751, 57.852437941095815]
  metrics:
    stroke_amplitude_deg: 41.047784465623494
    mean_lift_N: 0.006894547029055289
    mean_lift_gf: 0.7030481386666486
    mean_drag_N: 0.005891775551970539
    lift_to_drag: 1.1701985196549736
    lift_coefficient: 1.7125365886613522
    aero_power_W: 0.012889386598813385
    damping_power_W: 0.0003486400890381957
    input_power_W: 0.01323802668791199
    rotation_amplitude_deg: 63.56052950619117
    alpha_midstroke_deg: 34.67745445882694
    flip_phase_deg: -7.151974553753661
    flip_duration: 0.39525
    floquet_multipliers:
    - [0.3371360124609413, 0.23062961087419886]
    - [0.3371360124609413, -0.23062961087419886]
    - [0.000133820110458788, 6.371879934331699e-05]
    - [0.000133820110458788, -6.371879934331699e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.563259168350537e-12}
  stable: true
  collocation_multipliers:
  - [0.3371360124609413, 0.23062961087419886]
  - [0.3371360124609413, -0.23062961087419886]
  - [0.000133820110458788, 6.371879934331699e-05]
  - [0.000133820110458788, -6.371879934331699e-05]
  arclength: 2.0132498955000004
  newton_iterations: 2
- parameter: 6.831896818767236
  frequency_hz: 6.83189681877
  initial_state: [0.7145577254720583, -0.4806478855094148, 5.9823822830144575, 58.25404212891253]
  metrics:
    stroke_amplitude_deg: 41.563694769944796
    mean_lift_N: 0.007168769377852621
    mean_lift_gf: 0.7310110361696013
    mean_drag_N: 0.005966238746035386
    lift_to_drag: 1.2015559019686106
    lift_coefficient: 1.686732796598367
    aero_power_W: 0.013338526498132925
    damping_power_W: 0.00037272099125306465
    input_power_W: 0.013711247489634051
    rotation_amplitude_deg: 64.84960515250103
    alpha_midstroke_deg: 33.93714596406938
    flip_phase_deg: -7.6552094178420065
    flip_duration: 0.4
    floquet_multipliers:
    - [0.23197839924639535, 0.0]
    - [0.055766846067572796, 0.0]
    - [0.0011135809170186126, 0.0]
    - [0.00025861536870689213, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8091813839985516e-11}
  stable: true
  collocation_multipliers:
  - [0.23197839924639535, 0.0]
  - [0.055766846067572796, 0.0]
  - [0.0011135809170186126, 0.0]
  - [0.00025861536870689213, 0.0]
  arclength: 2.1188748955000003
  newton_iterations: 3
- parameter: 6.836890276780127
  frequency_hz: 6.83689027678
  initial_state: [0.7156612537276479, -0.4864075171896577, 6.08921147014182, 58.23117095150431]
  metrics:
    stroke_amplitude_deg: 41.6449494037578
    mean_lift_N: 0.007203208236926084
    mean_lift_gf: 0.7345228224649686
    mean_drag_N: 0.006008155809390009
    lift_to_drag: 1.1989050326671546
    lift_coefficient: 1.6857634885856971
    aero_power_W: 0.013450685913374155
    damping_power_W: 0.0003770683692553862
    input_power_W: 0.013827754357142827
    rotation_amplitude_deg: 64.9991600349309
    alpha_midstroke_deg: 34.07331660508782
    flip_phase_deg: -7.716159415396923
    flip_duration: 0.40725000000000006
    floquet_multipliers:
    - [1.5161009147914113, 0.0]
    - [0.33862216706140175, 0.0]
    - [1.4736431975671619e-05, 0.0]
    - [0.0004710913265473216, 0.0]
    stable: false
    periodicity_residual: 5.451637919655548e-07
  verification: {status: verified, energy_balance_error: 5.388675864621883e-09}
  stable: false
  collocation_multipliers:
  - [1.52033718502457, 0.0]
  - [0.3382853923254972, 0.0]
  - [0.0004745538405768153, 0.0]
  - [1.4631884415113713e-05, 0.0]
  arclength: 2.1360389580000003
  newton_iterations: 5
- parameter: 6.8360530375935795
  frequency_hz: 6.83605303759
  initial_state: [0.7159676978835695, -0.48845606322539725, 6.130948954214677, 58.21178619125736]
  metrics:
    stroke_amplitude_deg: 41.669956633944295
    mean_lift_N: 0.007211489152587833
    mean_lift_gf: 0.7353672408608274
    mean_drag_N: 0.006027357120262452
    lift_to_drag: 1.1964595773402291
    lift_coefficient: 1.6860893363030038
    aero_power_W: 0.013492693917861762
    damping_power_W: 0.0003785142892224362
    input_power_W: 0.013871208767787073
    rotation_amplitude_deg: 65.0268923513619
    alpha_midstroke_deg: 34.15009575415833
    flip_phase_deg: -7.730358378402746
    flip_duration: 0.41050000000000003
    floquet_multipliers:
    - [1.5867357698482394, 0.0]
    - [0.3235388788221715, 0.0]
    - [0.0006113685528772137, 0.0]
    - [1.1028849107870182e-05, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.0422062980691526e-08}
  stable: false
  collocation_multipliers:
  - [1.5867357698482394, 0.0]
  - [0.3235388788221715, 0.0]
  - [0.0006113685528772137, 0.0]
  - [1.1028849107870182e-05, 0.0]
  arclength: 2.147195598625
  newton_iterations: 4
- parameter: 6.835335142443056
  frequency_hz: 6.83533514244
  initial_state: [0.7164087146437494, -0.4910577458587253, 6.18334629414566, 58.19413387704458]
  metrics:
    stroke_amplitude_deg: 41.704433378844406
    mean_lift_N: 0.007222916170838531
    mean_lift_gf: 0.7365324724384505
    mean_drag_N: 0.006051904224301287
    lift_to_drag: 1.1934947915789995
    lift_coefficient: 1.6863241868722083
    aero_power_W: 0.01354703102351326
    damping_power_W: 0.00038046979764157934
    input_power_W: 0.013927502206407916
    rotation_amplitude_deg: 65.05555332013597
    alpha_midstroke_deg: 34.220692394077936
    flip_phase_deg: -7.74967899174364
    flip_duration: 0.41400000000000003
    floquet_multipliers:
    - [1.1746175423176595, 0.0]
    - [0.3006526438694774, 0.0]
    - [0.0008522707130454199, 0.0]
    - [1.1190160559672255e-05, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.946170220835926e-08}
  stable: false
  collocation_multipliers:
  - [1.1746175423176595, 0.0]
  - [0.3006526438694774, 0.0]
  - [0.0008522707130454199, 0.0]
  - [1.1190160559672255e-05, 0.0]
  arclength: 2.1616992314375003
  newton_iterations: 4
- parameter: 6.835575994896876
  frequency_hz: 6.8355759949
  initial_state: [0.7170936854380793, -0.49447589398677333, 6.25045835419278, 58.18444149678737]
  metrics:
    stroke_amplitude_deg: 41.75521948995866
    mean_lift_N: 0.0072404492998166805
    mean_lift_gf: 0.7383203540267758
    mean_drag_N: 0.006083483549050353
    lift_to_drag: 1.1901814546612743
    lift_coefficient: 1.6861892421182902
    aero_power_W: 0.013619764446758283
    damping_power_W: 0.0003832612989159266
    input_power_W: 0.014003031600544058
    rotation_amplitude_deg: 65.08732960795625
    alpha_midstroke_deg: 34.26629701528237
    flip_phase_deg: -7.778901885841709
    flip_duration: 0.41875
    floquet_multipliers:
    - [0.708957998045791, 0.0]
    - [0.27212654099332684, 0.0]
    - [1.2931011127898284e-05, 0.0]
    - [0.0013013358865875185, 0.0]
    stable: true
    periodicity_residual: 1.0560979873772616e-05
  verification: {status: verified, energy_balance_error: 4.181144494874389e-07}
  stable: true
  collocation_multipliers:
  - [0.7214985600072534, 0.0]
  - [0.2727803578647357, 0.0]
  - [0.0012913043495855427, 0.0]
  - [1.2866374806016175e-05, 0.0]
  arclength: 2.1805539540937504
  newton_iterations: 4
- parameter: 6.8379146272609015
  frequency_hz: 6.83791462726
  initial_state: [0.7181650593306639, -0.4990134588545077, 6.336943796406032, 58.19096867393033]
  metrics:
    stroke_amplitude_deg: 41.83101545547185
    mean_lift_N: 0.007267893884680516
    mean_lift_gf: 0.7411189228411859
    mean_drag_N: 0.006124068628192854
    lift_to_drag: 1.1867753818469522
    lift_coefficient: 1.6852990883109575
    aero_power_W: 0.01371845577315721
    damping_power_W: 0.00038730219736879504
    input_power_W: 0.014105752332495851
    rotation_amplitude_deg: 65.12442515146995
    alpha_midstroke_deg: 34.25892056814983
    flip_phase_deg: -7.823845184473683
    flip_duration: 0.42375
    floquet_multipliers:
    - [0.3642794277338653, 0.0]
    - [0.23879373121923986, 0.0]
    - [0.002240605891579261, 0.0]
    - [1.4666324307155781e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.9969723133169273e-07}
  stable: true
  collocation_multipliers:
  - [0.3642794277338653, 0.0]
  - [0.23879373121923986, 0.0]
  - [0.002240605891579261, 0.0]
  - [1.4666324307155781e-05, 0.0]
  arclength: 2.2050650935468754
  newton_iterations: 7
- parameter: 6.839993452719884
  frequency_hz: 6.83999345272
  initial_state: [0.718802227834357, -0.50143838287355, 6.382207638322574, 58.201687161649474]
  metrics:
    stroke_amplitude_deg: 41.87486653922588
    mean_lift_N: 0.00728430089932539
    mean_lift_gf: 0.7427919727251804
    mean_drag_N: 0.006145192333082276
    lift_to_drag: 1.185365811922727
    lift_coefficient: 1.6845434006618136
    aero_power_W: 0.013772145759225118
    damping_power_W: 0.00038959398207003487
    input_power_W: 0.014161732722248412
    rotation_amplitude_deg: 65.14247998171948
    alpha_midstroke_deg: 34.220820358713574
    flip_phase_deg: -7.850255122519188
    flip_duration: 0.426
    floquet_multipliers:
    - [0.23485272536267524, 0.0]
    - [0.2218083210334837, 0.0]
    - [0.0035070981477172635, 0.0]
    - [1.909455873754928e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.956347417850118e-07}
  stable: true
  collocation_multipliers:
  - [0.23485272536267524, 0.0]
  - [0.2218083210334837, 0.0]
  - [0.0035070981477172635, 0.0]
  - [1.909455873754928e-05, 0.0]
  arclength: 2.2197717772187504
  newton_iterations: 2
- parameter: 6.843624072319299
  frequency_hz: 6.84362407232
  initial_state: [0.7197329761711284, -0.5047496970092066, 6.443240122780172, 58.22248304934366]
  metrics:
    stroke_amplitude_deg: 41.93794158133349
    mean_lift_N: 0.007308393044929397
    mean_lift_gf: 0.7452486878729634
    mean_drag_N: 0.006173482118232786
    lift_to_drag: 1.1838364321724948
    lift_coefficient: 1.6832474122963337
    aero_power_W: 0.013846460666120313
    damping_power_W: 0.00039284820109655884
    input_power_W: 0.014239299192218235
    rotation_amplitude_deg: 65.16569355873305
    alpha_midstroke_deg: 34.141994407484844
    flip_phase_deg: -7.8885416742974135
    flip_duration: 0.42900000000000005
    floquet_multipliers:
    - [0.20152676954014986, 0.0]
    - [0.13569728981448276, 0.0]
    - [0.005498735034359467, 0.0]
    - [1.8259343714942273e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.794575004391833e-07}
  stable: true
  collocation_multipliers:
  - [0.20152676954014986, 0.0]
  - [0.13569728981448276, 0.0]
  - [0.005498735034359467, 0.0]
  - [1.8259343714942273e-05, 0.0]
  arclength: 2.238890465992188
  newton_iterations: 2
- parameter: 6.8499060671479794
  frequency_hz: 6.84990606715
  initial_state: [0.721109261701407, -0.5092916469667768, 6.525851711956358, 58.26027182474115]
  metrics:
    stroke_amplitude_deg: 42.0296956615148
    mean_lift_N: 0.007344274695430539
    mean_lift_gf: 0.7489075979494056
    mean_drag_N: 0.006211479334901542
    lift_to_drag: 1.1823712676888352
    lift_coefficient: 1.681046631632511
    aero_power_W: 0.01395031098796182
    damping_power_W: 0.0003975181022838034
    input_power_W: 0.01434781428541118
    rotation_amplitude_deg: 65.1960560327648
    alpha_midstroke_deg: 34.01690472885071
    flip_phase_deg: -7.944544612229899
    flip_duration: 0.268
    floquet_multipliers:
    - [0.1736272212220694, 0.0]
    - [0.021985310013144525, 0.015728604987223165]
    - [0.021985310013144525, -0.015728604987223165]
    - [2.263688849319336e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0318529463739534e-06}
  stable: true
  collocation_multipliers:
  - [0.1736272212220694, 0.0]
  - [0.021985310013144525, 0.015728604987223165]
  - [0.021985310013144525, -0.015728604987223165]
  - [2.263688849319336e-05, 0.0]
  arclength: 2.263744761397657
  newton_iterations: 2
- parameter: 6.860603167697858
  frequency_hz: 6.8606031677
  initial_state: [0.7231578089372881, -0.5155321614830102, 6.638035424594822, 58.32461115414897]
  metrics:
    stroke_amplitude_deg: 42.16418747424342
    mean_lift_N: 0.007398188509148401
    mean_lift_gf: 0.7544052769445633
    mean_drag_N: 0.006262422194691626
    lift_to_drag: 1.1813621437755368
    lift_coefficient: 1.6773585005306046
    aero_power_W: 0.014096465024130249
    damping_power_W: 0.00040426082802945423
    input_power_W: 0.014500701635666583
    rotation_amplitude_deg: 65.2356133623892
    alpha_midstroke_deg: 33.768283942601705
    flip_phase_deg: -8.026701634742565
    flip_duration: 0.25825000000000004
    floquet_multipliers:
    - [0.13718603378833272, 0.0]
    - [-0.011570061741165162, 0.02458328822665173]
    - [-0.011570061741165162, -0.02458328822665173]
    - [2.6616451211885313e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.6700221636458594e-06}
  stable: true
  collocation_multipliers:
  - [0.13718603378833272, 0.0]
  - [-0.011570061741165162, 0.02458328822665173]
  - [-0.011570061741165162, -0.02458328822665173]
  - [2.6616451211885313e-05, 0.0]
  arclength: 2.296055345424766
  newton_iterations: 2
- parameter: 6.8784134359165865
  frequency_hz: 6.87841343592
  initial_state: [0.726205835918552, -0.5240927147693825, 6.790895510091011, 58.426319737734666]
  metrics:
    stroke_amplitude_deg: 42.36148044726492
    mean_lift_N: 0.007479373027011127
    mean_lift_gf: 0.762683793855305
    mean_drag_N: 0.006330402914052939
    lift_to_drag: 1.1815003134172668
    lift_coefficient: 1.6713174744066885
    aero_power_W: 0.014302934091964033
    damping_power_W: 0.0004139985027902196
    input_power_W: 0.014716892474955
    rotation_amplitude_deg: 65.28561512784329
    alpha_midstroke_deg: 33.3555968854816
    flip_phase_deg: -8.146608006247092
    flip_duration: 0.25
    floquet_multipliers:
    - [0.08629087158125384, 0.0]
    - [-0.02945385036363367, 0.002722136582134394]
    - [-0.02945385036363367, -0.002722136582134394]
    - [3.152256101021917e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.726105346073158e-06}
  stable: true
  collocation_multipliers:
  - [0.08629087158125384, 0.0]
  - [-0.02945385036363367, 0.002722136582134394]
  - [-0.02945385036363367, -0.002722136582134394]
  - [3.152256101021917e-05, 0.0]
  arclength: 2.338059104660008
  newton_iterations: 2
- parameter: 6.9071429335024845
  frequency_hz: 6.9071429335
  initial_state: [0.7306958262830484, -0.5357138075163143, 6.998698662693377, 58.57458263546447]
  metrics:
    stroke_amplitude_deg: 42.64878733662831
    mean_lift_N: 0.007600699810970331
    mean_lift_gf: 0.775055682722472
    mean_drag_N: 0.00642018979601199
    lift_to_drag: 1.183874628705157
    lift_coefficient: 1.6617125162439579
    aero_power_W: 0.014594064549914498
    damping_power_W: 0.0004279461886125663
    input_power_W: 0.015021946273347615
    rotation_amplitude_deg: 65.34883366211815
    alpha_midstroke_deg: 32.67385638752798
    flip_phase_deg: -8.318755526200462
    flip_duration: 0.242
    floquet_multipliers:
    - [-0.03167170095262546, 0.046156757751924654]
    - [-0.03167170095262546, -0.046156757751924654]
    - [0.017029668608598742, 0.0]
    - [4.063875718703274e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.291399947533841e-06}
  stable: true
  collocation_multipliers:
  - [-0.03167170095262546, 0.046156757751924654]
  - [-0.03167170095262546, -0.046156757751924654]
  - [0.017029668608598742, 0.0]
  - [4.063875718703274e-05, 0.0]
  arclength: 2.392663991665823
  newton_iterations: 2
- parameter: 6.951696816827183
  frequency_hz: 6.95169681683
  initial_state: [0.7371927021891514, -0.5512512761744857, 7.280602028413769, 58.76695883837625]
  metrics:
    stroke_amplitude_deg: 43.06104145151972
    mean_lift_N: 0.007779079328416001
    mean_lift_gf: 0.793245331322725
    mean_drag_N: 0.0065371631761397455
    lift_to_drag: 1.189977841888539
    lift_coefficient: 1.646986604472247
    aero_power_W: 0.015001826404423832
    damping_power_W: 0.0004476105671020985
    input_power_W: 0.015449338817104542
    rotation_amplitude_deg: 65.42689286095607
    alpha_midstroke_deg: 31.653428004923597
    flip_phase_deg: -8.559590918129699
    flip_duration: 0.234
    floquet_multipliers:
    - [-0.05803694255426371, 0.10804757131191035]
    - [-0.05803694255426371, -0.10804757131191035]
    - [0.002302343714903049, 0.0]
    - [5.714634363120053e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.353308873009566e-06}
  stable: true
  collocation_multipliers:
  - [-0.05803694255426371, 0.10804757131191035]
  - [-0.05803694255426371, -0.10804757131191035]
  - [0.002302343714903049, 0.0]
  - [5.714634363120053e-05, 0.0]
  arclength: 2.463650344773382
  newton_iterations: 3
- parameter: 7.017937961672893
  frequency_hz: 7.01793796167
  initial_state: [0.7463972054565103, -0.5716457739880645, 7.6630497017080454, 58.973653011923]
  metrics:
    stroke_amplitude_deg: 43.642264229487346
    mean_lift_N: 0.008036154231824274
    mean_lift_gf: 0.81945967601824
    mean_drag_N: 0.0066876734977242445
    lift_to_drag: 1.2016367477507544
    lift_coefficient: 1.6252764260220942
    aero_power_W: 0.01556910464185728
    damping_power_W: 0.0004747994917003701
    input_power_W: 0.016043763442073353
    rotation_amplitude_deg: 65.52306401480531
    alpha_midstroke_deg: 30.173266096834194
    flip_phase_deg: -8.886043153019878
    flip_duration: 0.22575000000000003
    floquet_multipliers:
    - [-0.0931099605601329, 0.1546225588924016]
    - [-0.0931099605601329, -0.1546225588924016]
    - [0.0005911980593809259, 0.0]
    - [9.193335520519885e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.769232032422129e-06}
  stable: true
  collocation_multipliers:
  - [-0.0931099605601329, 0.1546225588924016]
  - [-0.0931099605601329, -0.1546225588924016]
  - [0.0005911980593809259, 0.0]
  - [9.193335520519885e-05, 0.0]
  arclength: 2.5559326038132095
  newton_iterations: 3
- parameter: 7.11312416927961
  frequency_hz: 7.11312416928
  initial_state: [0.7590883850900608, -0.5976022079519047, 8.186071368160352, 59.0640425348371]
  metrics:
    stroke_amplitude_deg: 44.444242952257135
    mean_lift_N: 0.008401693199898863
    mean_lift_gf: 0.856734277240328
    mean_drag_N: 0.0068823752390096676
    lift_to_drag: 1.2207548859407753
    lift_coefficient: 1.5948784278450674
    aero_power_W: 0.016364826265888508
    damping_power_W: 0.0005113712351018395
    input_power_W: 0.016876007236451267
    rotation_amplitude_deg: 65.63781467971083
    alpha_midstroke_deg: 28.18494021770176
    flip_phase_deg: -9.310537423316413
    flip_duration: 0.218
    floquet_multipliers:
    - [-0.1273844606836288, 0.18301882585404483]
    - [-0.1273844606836288, -0.18301882585404483]
    - [0.0003744477768281304, 0.0]
    - [8.241508876397473e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.1274262710077338e-05}
  stable: true
  collocation_multipliers:
  - [-0.1273844606836288, 0.18301882585404483]
  - [-0.1273844606836288, -0.18301882585404483]
  - [0.0003744477768281304, 0.0]
  - [8.241508876397473e-05, 0.0]
  arclength: 2.6758995405649846
  newton_iterations: 3
- parameter: 7.182899249990536
  frequency_hz: 7.18289924999
  initial_state: [0.7649243541176428, -0.6092993635241493, 8.586329655950093, 57.932963353495964]
  metrics:
    stroke_amplitude_deg: 44.851418477908716
    mean_lift_N: 0.00866894700206414
    mean_lift_gf: 0.8839865807451209
    mean_drag_N: 0.007040858678224915
    lift_to_drag: 1.2312343420376228
    lift_coefficient: 1.5846268264900092
    aero_power_W: 0.017043178550550948
    damping_power_W: 0.0005276970131255708
    input_power_W: 0.017570660705821566
    rotation_amplitude_deg: 65.69499388065287
    alpha_midstroke_deg: 26.878553943839382
    flip_phase_deg: -9.519689140724772
    flip_duration: 0.22125000000000003
    floquet_multipliers:
    - [0.5350447019211068, 0.0]
    - [-0.017537964026760645, 0.006231104083619808]
    - [-0.017537964026760645, -0.006231104083619808]
    - [6.771528213622218e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2228217171198514e-05}
  stable: true
  collocation_multipliers:
  - [0.5350447019211068, 0.0]
  - [-0.017537964026760645, 0.006231104083619808]
  - [-0.017537964026760645, -0.006231104083619808]
  - [6.771528213622218e-06, 0.0]
  arclength: 2.7538780494536383
  newton_iterations: 7
- parameter: 7.196039871213958
  frequency_hz: 7.19603987121
  initial_state: [0.7644900605449853, -0.6108691903538952, 8.695696403992242, 57.19019143531851]
  metrics:
    stroke_amplitude_deg: 44.85438547110859
    mean_lift_N: 0.008720065334386186
    mean_lift_gf: 0.8891991999700394
    mean_drag_N: 0.007084874734138444
    lift_to_drag: 1.230800213357137
    lift_coefficient: 1.5879446706884055
    aero_power_W: 0.017226260957359428
    damping_power_W: 0.0005271568046290761
    input_power_W: 0.017753201276073095
    rotation_amplitude_deg: 65.70126859598149
    alpha_midstroke_deg: 26.65207591590851
    flip_phase_deg: -9.553816012027704
    flip_duration: 0.22525000000000003
    floquet_multipliers:
    - [0.35678382739590486, 0.0]
    - [-0.009858593214305048, 0.0065134441906877]
    - [-0.009858593214305048, -0.0065134441906877]
    - [2.5910651381661115e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2194190334634525e-05}
  stable: true
  collocation_multipliers:
  - [0.35678382739590486, 0.0]
  - [-0.009858593214305048, 0.0065134441906877]
  - [-0.009858593214305048, -0.0065134441906877]
  - [2.5910651381661115e-05, 0.0]
  arclength: 2.7772716021202344
  newton_iterations: 7
- parameter: 7.203499073440025
  frequency_hz: 7.20349907344
  initial_state: [0.7644061524080578, -0.6125388858109184, 8.76276282013894, 56.816700183349624]
  metrics:
    stroke_amplitude_deg: 44.86608229073317
    mean_lift_N: 0.008749836287386934
    mean_lift_gf: 0.892234992315106
    mean_drag_N: 0.007109805312144556
    lift_to_drag: 1.230671713674209
    lift_coefficient: 1.5892389191420446
    aero_power_W: 0.017329377238235327
    damping_power_W: 0.000527528615154183
    input_power_W: 0.01785668810640079
    rotation_amplitude_deg: 65.70561494022715
    alpha_midstroke_deg: 26.506434319268838
    flip_phase_deg: -9.584402323110112
    flip_duration: 0.2275
    floquet_multipliers:
    - [0.2517614089284629, 0.0]
    - [-0.00403329878913688, 0.007776223000000292]
    - [-0.00403329878913688, -0.007776223000000292]
    - [6.589177537084062e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2194141904860391e-05}
  stable: true
  collocation_multipliers:
  - [0.2517614089284629, 0.0]
  - [-0.00403329878913688, 0.007776223000000292]
  - [-0.00403329878913688, -0.007776223000000292]
  - [6.589177537084062e-05, 0.0]
  arclength: 2.791307733720192
  newton_iterations: 4
- parameter: 7.2133559093705815
  frequency_hz: 7.21335590937
  initial_state: [0.7644622339127515, -0.6153441129603049, 8.854406983918432, 56.37524645324015]
  metrics:
    stroke_amplitude_deg: 44.89115678222222
    mean_lift_N: 0.00878984281419281
    mean_lift_gf: 0.8963145227159947
    mean_drag_N: 0.007142371268617969
    lift_to_drag: 1.230661706541842
    lift_coefficient: 1.5903670332317055
    aero_power_W: 0.017463861742792408
    damping_power_W: 0.0005286353933479075
    input_power_W: 0.017992280608380918
    rotation_amplitude_deg: 65.71199898113538
    alpha_midstroke_deg: 26.32520169382308
    flip_phase_deg: -9.633080445798607
    flip_duration: 0.22975
    floquet_multipliers:
    - [0.13808130129949817, 0.0]
    - [0.01725037103765492, 0.0]
    - [0.00039339360874406754, 0.0006072493046302388]
    - [0.00039339360874406754, -0.0006072493046302388]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2034481014973651e-05}
  stable: true
  collocation_multipliers:
  - [0.13808130129949817, 0.0]
  - [0.01725037103765492, 0.0]
  - [0.00039339360874406754, 0.0006072493046302388]
  - [0.00039339360874406754, -0.0006072493046302388]
  arclength: 2.809554704800137
  newton_iterations: 5
- parameter: 7.226465450758633
  frequency_hz: 7.22646545076
  initial_state: [0.7647460874274907, -0.6197823208063139, 8.979736191582044, 55.855388552875446]
  metrics:
    stroke_amplitude_deg: 44.9368982171859
    mean_lift_N: 0.008844028315490058
    mean_lift_gf: 0.9018399061341088
    mean_drag_N: 0.007185264794489106
    lift_to_drag: 1.2308562827459297
    lift_coefficient: 1.5911262860900715
    aero_power_W: 0.017640589659090343
    damping_power_W: 0.0005308975733841963
    input_power_W: 0.018171266493352815
    rotation_amplitude_deg: 65.72260247598166
    alpha_midstroke_deg: 26.093703551409018
    flip_phase_deg: -9.707439714508945
    flip_duration: 0.23275
    floquet_multipliers:
    - [0.03744898182067727, 0.0717878846011667]
    - [0.03744898182067727, -0.0717878846011667]
    - [-0.0004031008859803389, 0.00015466780860178749]
    - [-0.0004031008859803389, -0.00015466780860178749]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2147701526728309e-05}
  stable: true
  collocation_multipliers:
  - [0.03744898182067727, 0.0717878846011667]
  - [0.03744898182067727, -0.0717878846011667]
  - [-0.0004031008859803389, 0.00015466780860178749]
  - [-0.0004031008859803389, -0.00015466780860178749]
  arclength: 2.833275767204065
  newton_iterations: 5
- parameter: 7.244090462109496
  frequency_hz: 7.24409046211
  initial_state: [0.7654148970063409, -0.6264277553789921, 9.146777628897597, 55.26912248067215]
  metrics:
    stroke_amplitude_deg: 45.01376308046754
    mean_lift_N: 0.008917197980176109
    mean_lift_gf: 0.9093011354719612
    mean_drag_N: 0.007239325376816365
    lift_to_drag: 1.2317719560904197
    lift_coefficient: 1.5910455326879258
    aero_power_W: 0.01786656242476286
    damping_power_W: 0.000534775487779139
    input_power_W: 0.01840244697273568
    rotation_amplitude_deg: 65.73869435984862
    alpha_midstroke_deg: 25.766916981614738
    flip_phase_deg: -9.816754446869881
    flip_duration: 0.23575000000000002
    floquet_multipliers:
    - [0.008453055325767202, 0.09575169929541993]
    - [0.008453055325767202, -0.09575169929541993]
    - [-0.0003535985943421632, 0.00014087570535494014]
    - [-0.0003535985943421632, -0.00014087570535494014]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.02669957600936e-05}
  stable: true
  collocation_multipliers:
  - [0.008453055325767202, 0.09575169929541993]
  - [0.008453055325767202, -0.09575169929541993]
  - [-0.0003535985943421632, 0.00014087570535494014]
  - [-0.0003535985943421632, -0.00014087570535494014]
  arclength: 2.864113148329172
  newton_iterations: 8
- parameter: 7.255336364498047
  frequency_hz: 7.2553363645
  initial_state: [0.7659530919932623, -0.6311277077866732, 9.258953216907866, 54.919590321252656]
  metrics:
    stroke_amplitude_deg: 45.07030960055081
    mean_lift_N: 0.008965445403545012
    mean_lift_gf: 0.9142210034563294
    mean_drag_N: 0.007275551589319128
    lift_to_drag: 1.2322701988268123
    lift_coefficient: 1.590699906311387
    aero_power_W: 0.018016043097769007
    damping_power_W: 0.0005378109474479691
    input_power_W: 0.018554984460626225
    rotation_amplitude_deg: 65.74956234472262
    alpha_midstroke_deg: 25.57743913039973
    flip_phase_deg: -9.891562030433812
    flip_duration: 0.23775000000000002
    floquet_multipliers:
    - [-0.00805306590160243, 0.10391925990856025]
    - [-0.00805306590160243, -0.10391925990856025]
    - [-0.0002710741889849376, 0.0002136788318128366]
    - [-0.0002710741889849376, -0.0002136788318128366]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.0922465963105934e-05}
  stable: true
  collocation_multipliers:
  - [-0.00805306590160243, 0.10391925990856025]
  - [-0.00805306590160243, -0.10391925990856025]
  - [-0.0002710741889849376, 0.0002136788318128366]
  - [-0.0002710741889849376, -0.0002136788318128366]
  arclength: 2.8826155770042363
  newton_iterations: 2
- parameter: 7.270391247571966
  frequency_hz: 7.27039124757
  initial_state: [0.7667902884353492, -0.6377186330008872, 9.410726279500812, 54.49154940493281]
  metrics:
    stroke_amplitude_deg: 45.1529438779483
    mean_lift_N: 0.00903086531232084
    mean_lift_gf: 0.9208919776193543
    mean_drag_N: 0.007323787685209366
    lift_to_drag: 1.2330867169400574
    lift_coefficient: 1.5898429667080796
    aero_power_W: 0.0182155275236817
    damping_power_W: 0.0005423074998960389
    input_power_W: 0.018758995341466106
    rotation_amplitude_deg: 65.76448268876466
    alpha_midstroke_deg: 25.35826437719743
    flip_phase_deg: -9.994822874690396
    flip_duration: 0.23950000000000002
    floquet_multipliers:
    - [-0.026036813909948137, 0.10901106304132588]
    - [-0.026036813909948137, -0.10901106304132588]
    - [-0.00018063008988659576, 0.00026363571851273793]
    - [-0.00018063008988659576, -0.00026363571851273793]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.185394618662424e-05}
  stable: true
  collocation_multipliers:
  - [-0.026036813909948137, 0.10901106304132588]
  - [-0.026036813909948137, -0.10901106304132588]
  - [-0.00018063008988659576, 0.00026363571851273793]
  - [-0.00018063008988659576, -0.00026363571851273793]
  arclength: 2.90666873428182
  newton_iterations: 2
- parameter: 7.29058224889856
  frequency_hz: 7.2905822489
  initial_state: [0.7680824790380464, -0.6469446667157934, 9.61667201141742, 53.97535259029605]
  metrics:
    stroke_amplitude_deg: 45.273879385997894
    mean_lift_N: 0.009120046719242013
    mean_lift_gf: 0.9299859502727245
    mean_drag_N: 0.007388144523965323
    lift_to_drag: 1.2344163936775772
    lift_coefficient: 1.5881436686791903
    aero_power_W: 0.018482721622459924
    damping_power_W: 0.0005489661049130965
    input_power_W: 0.0190328895909316
    rotation_amplitude_deg: 65.78549035532313
    alpha_midstroke_deg: 25.11877107037923
    flip_phase_deg: -10.136548278085534
    flip_duration: 0.242
    floquet_multipliers:
    - [-0.0461886973830907, 0.11195615998878157]
    - [-0.0461886973830907, -0.11195615998878157]
    - [-0.0001077014609609714, 0.00026858790031849525]
    - [-0.0001077014609609714, -0.00026858790031849525]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.314666792115893e-05}
  stable: true
  collocation_multipliers:
  - [-0.0461886973830907, 0.11195615998878157]
  - [-0.0461886973830907, -0.11195615998878157]
  - [-0.0001077014609609714, 0.00026858790031849525]
  - [-0.0001077014609609714, -0.00026858790031849525]
  arclength: 2.9379378387426787
  newton_iterations: 2
- parameter: 7.317708110151709
  frequency_hz: 7.31770811015
  initial_state: [0.7700592957512455, -0.6597854381430334, 9.896622214258791, 53.36484022713599]
  metrics:
    stroke_amplitude_deg: 45.45092274274195
    mean_lift_N: 0.009242312989361137
    mean_lift_gf: 0.9424536400668054
    mean_drag_N: 0.007474132244916476
    lift_to_drag: 1.2365733822340765
    lift_coefficient: 1.5851036607498517
    aero_power_W: 0.01884208869727716
    damping_power_W: 0.0005587983410457044
    input_power_W: 0.01940214594716509
    rotation_amplitude_deg: 65.81458438635912
    alpha_midstroke_deg: 25.0506859329701
    flip_phase_deg: -10.329038052824668
    flip_duration: 0.24475
    floquet_multipliers:
    - [-0.06778145370542812, 0.11074356482530485]
    - [-0.06778145370542812, -0.11074356482530485]
    - [-4.550298047600012e-05, 0.0002638501338257292]
    - [-4.550298047600012e-05, -0.0002638501338257292]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.488503105031983e-05}
  stable: true
  collocation_multipliers:
  - [-0.06778145370542812, 0.11074356482530485]
  - [-0.06778145370542812, -0.11074356482530485]
  - [-4.550298047600012e-05, 0.0002638501338257292]
  - [-4.550298047600012e-05, -0.0002638501338257292]
  arclength: 2.978587674541795
  newton_iterations: 2
- parameter: 7.354231462138845
  frequency_hz: 7.35423146214
  initial_state: [0.7730603582690496, -0.6774841277016099, 10.277366868769526, 52.66144943133886]
  metrics:
    stroke_amplitude_deg: 45.70991559567988
    mean_lift_N: 0.009410884282774213
    mean_lift_gf: 0.9596431281604028
    mean_drag_N: 0.0075890195681086875
    lift_to_drag: 1.2400658870773693
    lift_coefficient: 1.5799654019416571
    aero_power_W: 0.01932765106900798
    damping_power_W: 0.000573244006655537
    input_power_W: 0.019902231043015393
    rotation_amplitude_deg: 65.85373750056652
    alpha_midstroke_deg: 25.01431173611028
    flip_phase_deg: -10.58633915143279
    flip_duration: 0.247
    floquet_multipliers:
    - [-0.09301724917396435, 0.10706873722658906]
    - [-0.09301724917396435, -0.10706873722658906]
    - [-2.155495407253818e-05, 0.00023547204567975596]
    - [-2.155495407253818e-05, -0.00023547204567975596]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.712651204717274e-05}
  stable: true
  collocation_multipliers:
  - [-0.09301724917396435, 0.10706873722658906]
  - [-0.09301724917396435, -0.10706873722658906]
  - [-2.155495407253818e-05, 0.00023547204567975596]
  - [-2.155495407253818e-05, -0.00023547204567975596]
  arclength: 3.031432461080646
  newton_iterations: 2
- parameter: 7.403437564308755
  frequency_hz: 7.40343756431
  initial_state: [0.7775847000624438, -0.7015719138890224, 10.796323250609019, 51.876396678498324]
  metrics:
    stroke_amplitude_deg: 46.08866979044809
    mean_lift_N: 0.009645169581580406
    mean_lift_gf: 0.983533579925908
    mean_drag_N: 0.007741990482143129
    lift_to_drag: 1.245825554013138
    lift_coefficient: 1.5716913217833373
    aero_power_W: 0.01998862668544824
    damping_power_W: 0.0005943682325709927
    input_power_W: 0.020584433517400653
    rotation_amplitude_deg: 65.90770152181406
    alpha_midstroke_deg: 24.971116170318673
    flip_phase_deg: -10.922434358514122
    flip_duration: 0.24725000000000003
    floquet_multipliers:
    - [-0.11910137501864093, 0.09503016735440142]
    - [-0.11910137501864093, -0.09503016735440142]
    - [7.581700461166708e-06, 0.0002189068840970874]
    - [7.581700461166708e-06, -0.0002189068840970874]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.988773240736646e-05}
  stable: true
  collocation_multipliers:
  - [-0.11910137501864093, 0.09503016735440142]
  - [-0.11910137501864093, -0.09503016735440142]
  - [7.581700461166708e-06, 0.0002189068840970874]
  - [7.581700461166708e-06, -0.0002189068840970874]
  arclength: 3.100130683581152
  newton_iterations: 2
- parameter: 7.4698173575972024
  frequency_hz: 7.4698173576
  initial_state: [0.784388522325024, -0.733780058924483, 11.504798223287995, 51.043465381495686]
  metrics:
    stroke_amplitude_deg: 46.64353545161438
    mean_lift_N: 0.009973570442136995
    mean_lift_gf: 1.0170211481124538
    mean_drag_N: 0.007944353605525561
    lift_to_drag: 1.2554288161594476
    lift_coefficient: 1.5586921264738887
    aero_power_W: 0.020896723652069026
    damping_power_W: 0.0006250914140658443
    input_power_W: 0.0215233878197678
    rotation_amplitude_deg: 65.98018552539922
    alpha_midstroke_deg: 24.949767308399565
    flip_phase_deg: -11.347797287986527
    flip_duration: 0.23775000000000002
    floquet_multipliers:
    - [-0.14992259847148934, 0.07684498374751152]
    - [-0.14992259847148934, -0.07684498374751152]
    - [2.946415542046882e-05, 0.00018481080060160093]
    - [2.946415542046882e-05, -0.00018481080060160093]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.307184380542911e-05}
  stable: true
  collocation_multipliers:
  - [-0.14992259847148934, 0.07684498374751152]
  - [-0.14992259847148934, -0.07684498374751152]
  - [2.946415542046882e-05, 0.00018481080060160093]
  - [2.946415542046882e-05, -0.00018481080060160093]
  arclength: 3.1894383728318103
  newton_iterations: 2
- parameter: 7.559405895892614
  frequency_hz: 7.55940589589
  initial_state: [0.7946473029938034, -0.7757876521262155, 12.474326776642153, 50.234402629216376]
  metrics:
    stroke_amplitude_deg: 47.46026527761285
    mean_lift_N: 0.010438419810267578
    mean_lift_gf: 1.064422591839984
    mean_drag_N: 0.00821176262250099
    lift_to_drag: 1.27115459739001
    lift_coefficient: 1.5385502232453134
    aero_power_W: 0.022159799741473342
    damping_power_W: 0.0006695177521279159
    input_power_W: 0.022831061889428475
    rotation_amplitude_deg: 66.07730683672723
    alpha_midstroke_deg: 24.940674799714568
    flip_phase_deg: -11.86242552330812
    flip_duration: 0.21475
    floquet_multipliers:
    - [-0.18197421307202954, 0.04546373899680651]
    - [-0.18197421307202954, -0.04546373899680651]
    - [8.408669750203571e-05, 0.0001361452277424156]
    - [8.408669750203571e-05, -0.0001361452277424156]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.640449820798226e-05}
  stable: true
  collocation_multipliers:
  - [-0.18197421307202954, 0.04546373899680651]
  - [-0.18197421307202954, -0.04546373899680651]
  - [8.408669750203571e-05, 0.0001361452277424156]
  - [8.408669750203571e-05, -0.0001361452277424156]
  arclength: 3.305538368857666
  newton_iterations: 2
- parameter: 7.680206079442445
  frequency_hz: 7.68020607944
  initial_state: [0.8102466322164255, -0.8285022686459788, 13.809115297901004, 49.56687307779415]
  metrics:
    stroke_amplitude_deg: 48.67356598847759
    mean_lift_N: 0.011105874028237992
    mean_lift_gf: 1.1324839805884774
    mean_drag_N: 0.008564542107841458
    lift_to_drag: 1.2967271207727218
    lift_coefficient: 1.5077635386804868
    aero_power_W: 0.023952385741558637
    damping_power_W: 0.000733365549577444
    input_power_W: 0.024687711554602858
    rotation_amplitude_deg: 66.20466220738888
    alpha_midstroke_deg: 24.917374108708266
    flip_phase_deg: -12.443091768327482
    flip_duration: 0.19425
    floquet_multipliers:
    - [-0.21301254409171594, 0.003114225105362144]
    - [-0.21301254409171594, -0.003114225105362144]
    - [0.00032315068668025077, 0.0]
    - [5.059363036726841e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.940239671227034e-05}
  stable: true
  collocation_multipliers:
  - [-0.21301254409171594, 0.003114225105362144]
  - [-0.21301254409171594, -0.003114225105362144]
  - [0.00032315068668025077, 0.0]
  - [5.059363036726841e-05, 0.0]
  arclength: 3.4564683636912785
  newton_iterations: 2
- parameter: 7.761208827478494
  frequency_hz: 7.76120882748
  initial_state: [0.8216795576421754, -0.8597734798881216, 14.712504766851934, 49.31807038473839]
  metrics:
    stroke_amplitude_deg: 49.54597151361857
    mean_lift_N: 0.011577521257713472
    mean_lift_gf: 1.1805786132587044
    mean_drag_N: 0.00879744071719795
    lift_to_drag: 1.3160101477104353
    lift_coefficient: 1.4854318206993704
    aero_power_W: 0.02521747323746044
    damping_power_W: 0.0007772359380872928
    input_power_W: 0.025996801394730703
    rotation_amplitude_deg: 66.28635577886645
    alpha_midstroke_deg: 24.905550459540294
    flip_phase_deg: -12.749632687079915
    flip_duration: 0.18550000000000003
    floquet_multipliers:
    - [-0.22454580028791266, 0.03419869109013437]
    - [-0.22454580028791266, -0.03419869109013437]
    - [0.0005487538399333477, 0.0]
    - [2.242535253457067e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.047986947322496e-05}
  stable: true
  collocation_multipliers:
  - [-0.22454580028791266, 0.03419869109013437]
  - [-0.22454580028791266, -0.03419869109013437]
  - [0.0005487538399333477, 0.0]
  - [2.242535253457067e-05, 0.0]
  arclength: 3.5545728603331264
  newton_iterations: 2
- parameter: 7.81721908741043
  frequency_hz: 7.81721908741
  initial_state: [0.829035968921102, -0.8725397568078717, 15.282866029131569, 49.099910775029684]
  metrics:
    stroke_amplitude_deg: 50.104233959189315
    mean_lift_N: 0.011910586468023565
    mean_lift_gf: 1.2145418127519148
    mean_drag_N: 0.008963708675722111
    lift_to_drag: 1.328756533585587
    lift_coefficient: 1.4729645566218847
    aero_power_W: 0.026122150093890146
    damping_power_W: 0.0008025252718493069
    input_power_W: 0.026926836240653965
    rotation_amplitude_deg: 66.33527112501424
    alpha_midstroke_deg: 24.909573467475223
    flip_phase_deg: -12.840832009625679
    flip_duration: 0.18225
    floquet_multipliers:
    - [-0.1790884354494065, 0.020112333089073144]
    - [-0.1790884354494065, -0.020112333089073144]
    - [0.0026558517818688837, 0.0]
    - [6.5651290713590684e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.024986282084724e-05}
  stable: true
  collocation_multipliers:
  - [-0.1790884354494065, 0.020112333089073144]
  - [-0.1790884354494065, -0.020112333089073144]
  - [0.0026558517818688837, 0.0]
  - [6.5651290713590684e-06, 0.0]
  arclength: 3.6183407831503276
  newton_iterations: 3
- parameter: 7.825900931274932
  frequency_hz: 7.82590093127
  initial_state: [0.8294213834453932, -0.8694151532098211, 15.329170347983604, 48.94213119325003]
  metrics:
    stroke_amplitude_deg: 50.137906102154645
    mean_lift_N: 0.011959577992355315
    mean_lift_gf: 1.2195375579178735
    mean_drag_N: 0.008994198845332972
    lift_to_drag: 1.3296990869354703
    lift_coefficient: 1.4737619836647111
    aero_power_W: 0.026264384107524918
    damping_power_W: 0.0008024910028378814
    input_power_W: 0.027069034208814714
    rotation_amplitude_deg: 66.33480801711501
    alpha_midstroke_deg: 24.91409802421939
    flip_phase_deg: -12.794404287181534
    flip_duration: 0.183375
    floquet_multipliers:
    - [-0.08668702373581544, 0.08826709686296534]
    - [-0.08668702373581544, -0.08826709686296534]
    - [0.00851614136530613, 0.0]
    - [4.317233420119233e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.976267033612882e-05}
  stable: true
  collocation_multipliers:
  - [-0.08668702373581544, 0.08826709686296534]
  - [-0.08668702373581544, -0.08826709686296534]
  - [0.00851614136530613, 0.0]
  - [4.317233420119233e-06, 0.0]
  arclength: 3.6287030706081227
  newton_iterations: 4
- parameter: 7.830358602010918
  frequency_hz: 7.83035860201
  initial_state: [0.829336695040244, -0.8663188043622899, 15.340426740926809, 48.793556694254434]
  metrics:
    stroke_amplitude_deg: 50.136681645819394
    mean_lift_N: 0.011983427080675629
    mean_lift_gf: 1.2219694881203702
    mean_drag_N: 0.00901146902322473
    lift_to_drag: 1.3297972894088017
    lift_coefficient: 1.475092085568447
    aero_power_W: 0.026338547971211466
    damping_power_W: 0.0008011943378851073
    input_power_W: 0.027141896959191718
    rotation_amplitude_deg: 66.33538097256192
    alpha_midstroke_deg: 24.9004139581346
    flip_phase_deg: -12.755139277386617
    flip_duration: 0.1845
    floquet_multipliers:
    - [-0.011146286536252574, 0.09676515042749026]
    - [-0.011146286536252574, -0.09676515042749026]
    - [0.013061525050374386, 0.0]
    - [4.561207951389311e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.93846538576224e-05}
  stable: true
  collocation_multipliers:
  - [-0.011146286536252574, 0.09676515042749026]
  - [-0.011146286536252574, -0.09676515042749026]
  - [0.013061525050374386, 0.0]
  - [4.561207951389311e-06, 0.0]
  arclength: 3.63543855745569
  newton_iterations: 3
- parameter: 7.835602684767959
  frequency_hz: 7.83560268477
  initial_state: [0.8290873167294952, -0.8622969101930054, 15.350974820201646, 48.56069217290316]
  metrics:
    stroke_amplitude_deg: 50.126684707036496
    mean_lift_N: 0.012010697929877964
    mean_lift_gf: 1.2247503408276998
    mean_drag_N: 0.009032598268601451
    lift_to_drag: 1.329705758267673
    lift_coefficient: 1.4770596653104309
    aero_power_W: 0.02642782763967162
    damping_power_W: 0.0007991721588675606
    input_power_W: 0.027229148366448273
    rotation_amplitude_deg: 66.33358538773636
    alpha_midstroke_deg: 24.897075539830954
    flip_phase_deg: -12.707518282311879
    flip_duration: 0.18600000000000003
    floquet_multipliers:
    - [0.03230250300901716, 0.07296989372338403]
    - [0.03230250300901716, -0.07296989372338403]
    - [0.011806144782552416, 0.0]
    - [7.529870553306237e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.890690814776999e-05}
  stable: true
  collocation_multipliers:
  - [0.03230250300901716, 0.07296989372338403]
  - [0.03230250300901716, -0.07296989372338403]
  - [0.011806144782552416, 0.0]
  - [7.529870553306237e-06, 0.0]
  arclength: 3.644194690357527
  newton_iterations: 4
- parameter: 7.842482679883341
  frequency_hz: 7.84248267988
  initial_state: [0.8287692871746665, -0.8579106666582735, 15.373319392470295, 48.21389731014274]
  metrics:
    stroke_amplitude_deg: 50.11685858183253
    mean_lift_N: 0.01204642649679754
    mean_lift_gf: 1.2283936407231357
    mean_drag_N: 0.009060247910151507
    lift_to_drag: 1.3295912668460412
    lift_coefficient: 1.4794353382232552
    aero_power_W: 0.026548228485492556
    damping_power_W: 0.0007969496753693839
    input_power_W: 0.027347321132597174
    rotation_amplitude_deg: 66.33229351757971
    alpha_midstroke_deg: 24.896723709489155
    flip_phase_deg: -12.659740522919783
    flip_duration: 0.188
    floquet_multipliers:
    - [0.014542595821717762, 0.0699559009387466]
    - [0.014542595821717762, -0.0699559009387466]
    - [0.004891080581692413, 0.0]
    - [2.2690022817871342e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.836130364810684e-05}
  stable: true
  collocation_multipliers:
  - [0.014542595821717762, 0.0699559009387466]
  - [0.014542595821717762, -0.0699559009387466]
  - [0.004891080581692413, 0.0]
  - [2.2690022817871342e-05, 0.0]
  arclength: 3.655577663129915
  newton_iterations: 4
- parameter: 7.852000218287564
  frequency_hz: 7.85200021829
  initial_state: [0.8285107607252096, -0.853880541291237, 15.422516030970895, 47.72476882954592]
  metrics:
    stroke_amplitude_deg: 50.1192169739421
    mean_lift_N: 0.012096779654929146
    mean_lift_gf: 1.2335282338952798
    mean_drag_N: 0.009097562371199523
    lift_to_drag: 1.3296726267273915
    lift_coefficient: 1.4818804909988896
    aero_power_W: 0.02671904647892987
    damping_power_W: 0.0007952482088493183
    input_power_W: 0.027516436235722013
    rotation_amplitude_deg: 66.3323522361695
    alpha_midstroke_deg: 24.889096190665732
    flip_phase_deg: -12.622754771007488
    flip_duration: 0.19025
    floquet_multipliers:
    - [-0.025134295195569867, 0.06999564933083026]
    - [-0.025134295195569867, -0.06999564933083026]
    - [9.925458675294e-05, 0.00030285180166561587]
    - [9.925458675294e-05, -0.00030285180166561587]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.782795433528641e-05}
  stable: true
  collocation_multipliers:
  - [-0.025134295195569867, 0.06999564933083026]
  - [-0.025134295195569867, -0.06999564933083026]
  - [9.925458675294e-05, 0.00030285180166561587]
  - [9.925458675294e-05, -0.00030285180166561587]
  arclength: 3.6703755277340195
  newton_iterations: 5
- parameter: 7.865125908132222
  frequency_hz: 7.86512590813
  initial_state: [0.8284384134817774, -0.851005606645512, 15.514513854200029, 47.06715701987953]
  metrics:
    stroke_amplitude_deg: 50.14576361206855
    mean_lift_N: 0.012167967076363993
    mean_lift_gf: 1.2407873306750004
    mean_drag_N: 0.009147749266259057
    lift_to_drag: 1.3301596624696346
    lift_coefficient: 1.484057541517496
    aero_power_W: 0.026960021036406084
    damping_power_W: 0.0007948205201282972
    input_power_W: 0.027756983900544926
    rotation_amplitude_deg: 66.33344922604793
    alpha_midstroke_deg: 24.864919066592307
    flip_phase_deg: -12.608288421414072
    flip_duration: 0.19275000000000003
    floquet_multipliers:
    - [-0.0629183413342213, 0.06113091293982186]
    - [-0.0629183413342213, -0.06113091293982186]
    - [-0.00025923697301106146, 7.250159075397651e-05]
    - [-0.00025923697301106146, -7.250159075397651e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.718216136958692e-05}
  stable: true
  collocation_multipliers:
  - [-0.0629183413342213, 0.06113091293982186]
  - [-0.0629183413342213, -0.06113091293982186]
  - [-0.00025923697301106146, 7.250159075397651e-05]
  - [-0.00025923697301106146, -7.250159075397651e-05]
  arclength: 3.689612751719355
  newton_iterations: 5
- parameter: 7.882976610220275
  frequency_hz: 7.88297661022
  initial_state: [0.8286832557981196, -0.8501307146111093, 15.66750101522191, 46.211238782393735]
  metrics:
    stroke_amplitude_deg: 50.20973122325714
    mean_lift_N: 0.012267414787733449
    mean_lift_gf: 1.2509281750376988
    mean_drag_N: 0.009214782837617239
    lift_to_drag: 1.3312755171673216
    lift_coefficient: 1.4856255233440188
    aero_power_W: 0.027295106557579208
    damping_power_W: 0.000796496741102004
    input_power_W: 0.028093749775523324
    rotation_amplitude_deg: 66.34188760727922
    alpha_midstroke_deg: 24.88556701040069
    flip_phase_deg: -12.628804225684878
    flip_duration: 0.1955
    floquet_multipliers:
    - [-0.09103160430631832, 0.0480719307886648]
    - [-0.09103160430631832, -0.0480719307886648]
    - [1.4849636952303758e-05, 0.00022612866380203062]
    - [1.4849636952303758e-05, -0.00022612866380203062]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.640407063004039e-05}
  stable: true
  collocation_multipliers:
  - [-0.09103160430631832, 0.0480719307886648]
  - [-0.09103160430631832, -0.0480719307886648]
  - [1.4849636952303758e-05, 0.00022612866380203062]
  - [1.4849636952303758e-05, -0.00022612866380203062]
  arclength: 3.7146211429002918
  newton_iterations: 5
- parameter: 7.907103656239671
  frequency_hz: 7.90710365624
  initial_state: [0.8293993898990046, -0.8524214683659694, 15.912162769489965, 45.10924719407835]
  metrics:
    stroke_amplitude_deg: 50.32991514595022
    mean_lift_N: 0.012407098786472181
    mean_lift_gf: 1.2651719788584461
    mean_drag_N: 0.009306573953267228
    lift_to_drag: 1.3331542680232464
    lift_coefficient: 1.486262604251515
    aero_power_W: 0.02776796919617547
    damping_power_W: 0.0008016003131501223
    input_power_W: 0.028570023296275126
    rotation_amplitude_deg: 66.35589688927759
    alpha_midstroke_deg: 24.876774801692747
    flip_phase_deg: -12.699136854123983
    flip_duration: 0.1985
    floquet_multipliers:
    - [-0.11496724069979974, 0.03141663902804823]
    - [-0.11496724069979974, -0.03141663902804823]
    - [0.0005454729338277811, 0.0]
    - [7.0134609000409e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5883324449057993e-05}
  stable: true
  collocation_multipliers:
  - [-0.11496724069979974, 0.03141663902804823]
  - [-0.11496724069979974, -0.03141663902804823]
  - [0.0005454729338277811, 0.0]
  - [7.0134609000409e-05, 0.0]
  arclength: 3.7471320514355093
  newton_iterations: 7
- parameter: 7.920801505448926
  frequency_hz: 7.92080150545
  initial_state: [0.8299590423724564, -0.8547706909839452, 16.0589744747054, 44.51526322512256]
  metrics:
    stroke_amplitude_deg: 50.40915804595277
    mean_lift_N: 0.012487427156778879
    mean_lift_gf: 1.2733631930148295
    mean_drag_N: 0.00935727834268917
    lift_to_drag: 1.3345148770246094
    lift_coefficient: 1.4860327866198308
    aero_power_W: 0.02803621894953525
    damping_power_W: 0.0008052939085353999
    input_power_W: 0.02884197186708617
    rotation_amplitude_deg: 66.3671882413986
    alpha_midstroke_deg: 24.893474502851024
    flip_phase_deg: -12.75281636548054
    flip_duration: 0.19949999999999998
    floquet_multipliers:
    - [-0.12405496888129362, 0.02303837917657939]
    - [-0.12405496888129362, -0.02303837917657939]
    - [0.0007739310091708715, 0.0]
    - [4.343017027753203e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5914619764414143e-05}
  stable: true
  collocation_multipliers:
  - [-0.12405496888129362, 0.02303837917657939]
  - [-0.12405496888129362, -0.02303837917657939]
  - [0.0007739310091708715, 0.0]
  - [4.343017027753203e-05, 0.0]
  arclength: 3.7666385965566396
  newton_iterations: 2
- parameter: 7.9390058395808625
  frequency_hz: 7.93900583958
  initial_state: [0.8308273449052276, -0.8588075821136795, 16.26380796436468, 43.75294343761282]
  metrics:
    stroke_amplitude_deg: 50.524682893630576
    mean_lift_N: 0.012596016140077894
    mean_lift_gf: 1.284436187696909
    mean_drag_N: 0.009424612435492773
    lift_to_drag: 1.336502293997971
    lift_coefficient: 1.4852731970633044
    aero_power_W: 0.0283979356044753
    damping_power_W: 0.0008110036524408959
    input_power_W: 0.029209404158171155
    rotation_amplitude_deg: 66.38027760862902
    alpha_midstroke_deg: 24.887309342802663
    flip_phase_deg: -12.834742943713284
    flip_duration: 0.201
    floquet_multipliers:
    - [-0.13322278407787988, 0.012628444390407024]
    - [-0.13322278407787988, -0.012628444390407024]
    - [0.0009469426496164139, 0.0]
    - [3.08534702849665e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5916149896188697e-05}
  stable: true
  collocation_multipliers:
  - [-0.13322278407787988, 0.012628444390407024]
  - [-0.13322278407787988, -0.012628444390407024]
  - [0.0009469426496164139, 0.0]
  - [3.08534702849665e-05, 0.0]
  arclength: 3.7919971052141093
  newton_iterations: 2
- parameter: 7.963196217240393
  frequency_hz: 7.96319621724
  initial_state: [0.8321610775182772, -0.86538161805012, 16.54881336880682, 42.78541838882241]
  metrics:
    stroke_amplitude_deg: 50.692744684361514
    mean_lift_N: 0.012742841253386572
    mean_lift_gf: 1.299408182548227
    mean_drag_N: 0.009513885387286055
    lift_to_drag: 1.339394026168904
    lift_coefficient: 1.4835848767233595
    aero_power_W: 0.028885824973088354
    damping_power_W: 0.0008197014982822085
    input_power_W: 0.029705997455071832
    rotation_amplitude_deg: 66.40008008097956
    alpha_midstroke_deg: 24.847682529275076
    flip_phase_deg: -12.956884143586894
    flip_duration: 0.20225
    floquet_multipliers:
    - [-0.1441354207340547, 0.0010677695747848695]
    - [-0.1441354207340547, -0.0010677695747848695]
    - [0.0010464557792757112, 0.0]
    - [2.085255170969921e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5854835441301423e-05}
  stable: true
  collocation_multipliers:
  - [-0.1441354207340547, 0.0010677695747848695]
  - [-0.1441354207340547, -0.0010677695747848695]
  - [0.0010464557792757112, 0.0]
  - [2.085255170969921e-05, 0.0]
  arclength: 3.82496316646882
  newton_iterations: 2
- parameter: 7.995291631049178
  frequency_hz: 7.99529163105
  initial_state: [0.8341867489404664, -0.8756833598354553, 16.946337485915848, 41.569403302393965]
  metrics:
    stroke_amplitude_deg: 50.937237531280644
    mean_lift_N: 0.012942808026808408
    mean_lift_gf: 1.3197991186397402
    mean_drag_N: 0.00963261810895051
    lift_to_drag: 1.3436438443232903
    lift_coefficient: 1.480477070244592
    aero_power_W: 0.029548313467528682
    damping_power_W: 0.0008328663019844359
    input_power_W: 0.03038165673340792
    rotation_amplitude_deg: 66.42653216008941
    alpha_midstroke_deg: 24.837956374822163
    flip_phase_deg: -13.134285054291974
    flip_duration: 0.203
    floquet_multipliers:
    - [-0.15175092171193189, 0.016178757955505364]
    - [-0.15175092171193189, -0.016178757955505364]
    - [0.0010405892356659954, 0.0]
    - [1.8920755177664768e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5699074576097993e-05}
  stable: true
  collocation_multipliers:
  - [-0.15175092171193189, 0.016178757955505364]
  - [-0.15175092171193189, -0.016178757955505364]
  - [0.0010405892356659954, 0.0]
  - [1.8920755177664768e-05, 0.0]
  arclength: 3.8678190460999438
  newton_iterations: 2
- parameter: 8.037770110404376
  frequency_hz: 8.0377701104
  initial_state: [0.8372346358667254, -0.8912837179139987, 17.501113971236325, 40.06199715528278]
  metrics:
    stroke_amplitude_deg: 51.29267617480193
    mean_lift_N: 0.01321692756189149
    mean_lift_gf: 1.3477515320615592
    mean_drag_N: 0.009790843697300438
    lift_to_drag: 1.3499273372667262
    lift_coefficient: 1.4752349810985266
    aero_power_W: 0.030454104707793538
    damping_power_W: 0.0008526364675459996
    input_power_W: 0.031307223125917105
    rotation_amplitude_deg: 66.46534179980578
    alpha_midstroke_deg: 24.84676564213137
    flip_phase_deg: -13.384426821738657
    flip_duration: 0.20225
    floquet_multipliers:
    - [-0.15816760403897728, 0.037285166018259916]
    - [-0.15816760403897728, -0.037285166018259916]
    - [0.0008896622534079275, 0.0]
    - [1.9171328521493168e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.539422949231189e-05}
  stable: true
  collocation_multipliers:
  - [-0.15816760403897728, 0.037285166018259916]
  - [-0.15816760403897728, -0.037285166018259916]
  - [0.0008896622534079275, 0.0]
  - [1.9171328521493168e-05, 0.0]
  arclength: 3.9235316896204044
  newton_iterations: 2
- parameter: 8.093888890306678
  frequency_hz: 8.09388889031
  initial_state: [0.841797567542993, -0.9141671497900208, 18.273788124518436, 38.236373328815006]
  metrics:
    stroke_amplitude_deg: 51.80931676417867
    mean_lift_N: 0.013594643606977447
    mean_lift_gf: 1.3862678495691645
    mean_drag_N: 0.010001640341583202
    lift_to_drag: 1.3592413986789584
    lift_coefficient: 1.4667300548441293
    aero_power_W: 0.03170003852273779
    damping_power_W: 0.0008820285916554486
    input_power_W: 0.03258255192930223
    rotation_amplitude_deg: 66.51986161322681
    alpha_midstroke_deg: 24.85670794659222
    flip_phase_deg: -13.72512726056649
    flip_duration: 0.1985
    floquet_multipliers:
    - [-0.1617334784834742, 0.06395263293349718]
    - [-0.1617334784834742, -0.06395263293349718]
    - [0.0005570452551693857, 0.0]
    - [2.51957873422058e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4879586781284468e-05}
  stable: true
  collocation_multipliers:
  - [-0.1617334784834742, 0.06395263293349718]
  - [-0.1617334784834742, -0.06395263293349718]
  - [0.0005570452551693857, 0.0]
  - [2.51957873422058e-05, 0.0]
  arclength: 3.9959581261970034
  newton_iterations: 2
- parameter: 8.16789742522362
  frequency_hz: 8.16789742522
  initial_state: [0.8486287166662693, -0.9467865273485279, 19.351951440237542, 36.10672784720523]
  metrics:
    stroke_amplitude_deg: 52.56324982334031
    mean_lift_N: 0.014119857944934991
    mean_lift_gf: 1.439824807139542
    mean_drag_N: 0.010282867438731573
    lift_to_drag: 1.3731440212630732
    lift_coefficient: 1.4533088942211125
    aero_power_W: 0.03343202451720615
    damping_power_W: 0.0009254415170702511
    input_power_W: 0.03435794984346095
    rotation_amplitude_deg: 66.59826318642223
    alpha_midstroke_deg: 24.841316823623853
    flip_phase_deg: -14.168985371911932
    flip_duration: 0.18950000000000003
    floquet_multipliers:
    - [-0.15983881886626505, 0.09779000961367768]
    - [-0.15983881886626505, -0.09779000961367768]
    - [6.529263752226508e-05, 8.169016672729131e-05]
    - [6.529263752226508e-05, -8.169016672729131e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4081433460237399e-05}
  stable: true
  collocation_multipliers:
  - [-0.15983881886626505, 0.09779000961367768]
  - [-0.15983881886626505, -0.09779000961367768]
  - [6.529263752226508e-05, 8.169016672729131e-05]
  - [6.529263752226508e-05, -8.169016672729131e-05]
  arclength: 4.090112493746582
  newton_iterations: 2
- parameter: 8.265444015762117
  frequency_hz: 8.26544401576
  initial_state: [0.8589705114778239, -0.9918344697033464, 20.865401210646738, 33.82417078865154]
  metrics:
    stroke_amplitude_deg: 53.675021511880935
    mean_lift_N: 0.014860694486329871
    mean_lift_gf: 1.5153691103822275
    mean_drag_N: 0.01065967829906935
    lift_to_drag: 1.3941034681719517
    lift_coefficient: 1.4324347407920208
    aero_power_W: 0.03588031265891584
    damping_power_W: 0.0009892213870207355
    input_power_W: 0.03687000965987629
    rotation_amplitude_deg: 66.70285700534362
    alpha_midstroke_deg: 24.836893791181943
    flip_phase_deg: -14.707652581326636
    flip_duration: 0.17675
    floquet_multipliers:
    - [-0.1474509366496785, 0.14000928628493267]
    - [-0.1474509366496785, -0.14000928628493267]
    - [-8.831532768534076e-05, 4.3967066208647136e-06]
    - [-8.831532768534076e-05, -4.3967066208647136e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2899750884165555e-05}
  stable: true
  collocation_multipliers:
  - [-0.1474509366496785, 0.14000928628493267]
  - [-0.1474509366496785, -0.14000928628493267]
  - [-8.831532768534076e-05, 4.3967066208647136e-06]
  - [-8.831532768534076e-05, -4.3967066208647136e-06]
  arclength: 4.212513171561034
  newton_iterations: 2
- parameter: 8.41723235237006
  frequency_hz: 8.41723235237
  initial_state: [0.8706635269454025, -1.0046837342050394, 22.86741526663759, 32.71352769417137]
  metrics:
    stroke_amplitude_deg: 55.01598957232726
    mean_lift_N: 0.016059864905145802
    mean_lift_gf: 1.637650462201241
    mean_drag_N: 0.011315405959920961
    lift_to_drag: 1.4192919778600663
    lift_coefficient: 1.4208164258678992
    aero_power_W: 0.03980443446099749
    damping_power_W: 0.0010469703879479825
    input_power_W: 0.04085178888341779
    rotation_amplitude_deg: 66.80350588378161
    alpha_midstroke_deg: 26.283616282462866
    flip_phase_deg: -14.638519734046705
    flip_duration: 0.17600000000000002
    floquet_multipliers:
    - [-0.13238135253047037, 0.021952770024741525]
    - [-0.13238135253047037, -0.021952770024741525]
    - [0.00938818530552487, 0.0]
    - [1.4331233010921358e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.400677003739998e-06}
  stable: true
  collocation_multipliers:
  - [-0.13238135253047037, 0.021952770024741525]
  - [-0.13238135253047037, -0.021952770024741525]
  - [0.00938818530552487, 0.0]
  - [1.4331233010921358e-06, 0.0]
  arclength: 4.3716340527198225
  newton_iterations: 10
- parameter: 8.435672972438086
  frequency_hz: 8.43567297244
  initial_state: [0.8707570667710317, -1.0010864167031037, 23.066234666133088, 31.975405848346846]
  metrics:
    stroke_amplitude_deg: 55.09877450168985
    mean_lift_N: 0.016195510739722443
    mean_lift_gf: 1.6514824878753134
    mean_drag_N: 0.01140055172328584
    lift_to_drag: 1.42059008483272
    lift_coefficient: 1.4222759640170997
    aero_power_W: 0.040289617170774984
    damping_power_W: 0.0010490933405151801
    input_power_W: 0.04133907420551318
    rotation_amplitude_deg: 66.81042474378023
    alpha_midstroke_deg: 26.024778025604164
    flip_phase_deg: -14.627206437383851
    flip_duration: 0.17825000000000002
    floquet_multipliers:
    - [-0.1251124307036452, 0.044560474559121016]
    - [-0.1251124307036452, -0.044560474559121016]
    - [0.001320112825714991, 0.0]
    - [9.926902452570805e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.797831833555598e-06}
  stable: true
  collocation_multipliers:
  - [-0.1251124307036452, 0.044560474559121016]
  - [-0.1251124307036452, -0.044560474559121016]
  - [0.001320112825714991, 0.0]
  - [9.926902452570805e-06, 0.0]
  arclength: 4.39550218489364
  newton_iterations: 4
- parameter: 8.4603600003921
  frequency_hz: 8.46036000039
  initial_state: [0.8711873523273445, -0.9999624126514698, 23.369627378464404, 30.86504356452697]
  metrics:
    stroke_amplitude_deg: 55.24532856401034
    mean_lift_N: 0.016382057496381483
    mean_lift_gf: 1.6705049630996807
    mean_drag_N: 0.011512611169335578
    lift_to_drag: 1.4229662806658425
    lift_coefficient: 1.4226963221121212
    aero_power_W: 0.04096862295244529
    damping_power_W: 0.00105526262646841
    input_power_W: 0.04202427732336606
    rotation_amplitude_deg: 66.82369182995349
    alpha_midstroke_deg: 25.68634307670569
    flip_phase_deg: -14.668590959829382
    flip_duration: 0.18025000000000002
    floquet_multipliers:
    - [-0.1205898143483368, 0.06956137521847647]
    - [-0.1205898143483368, -0.06956137521847647]
    - [-5.0343667971393654e-05, 0.00010065108040104691]
    - [-5.0343667971393654e-05, -0.00010065108040104691]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.321860536588249e-06}
  stable: true
  collocation_multipliers:
  - [-0.1205898143483368, 0.06956137521847647]
  - [-0.1205898143483368, -0.06956137521847647]
  - [-5.0343667971393654e-05, 0.00010065108040104691]
  - [-5.0343667971393654e-05, -0.00010065108040104691]
  arclength: 4.426530756719604
  newton_iterations: 4
- parameter: 8.492865852718326
  frequency_hz: 8.49286585272
  initial_state: [0.8721271448905877, -1.0021687244630229, 23.804569194151117, 29.303231401821705]
  metrics:
    stroke_amplitude_deg: 55.47650355740553
    mean_lift_N: 0.01663349586670483
    mean_lift_gf: 1.6961445413780272
    mean_drag_N: 0.011654890947560925
    lift_to_drag: 1.4271687261205823
    lift_coefficient: 1.4215738106666052
    aero_power_W: 0.0418875054351835
    damping_power_W: 0.001066611213998245
    input_power_W: 0.042957757664435554
    rotation_amplitude_deg: 66.84744758896518
    alpha_midstroke_deg: 25.341660795210856
    flip_phase_deg: -14.778442579874156
    flip_duration: 0.18200000000000002
    floquet_multipliers:
    - [-0.11685417358671374, 0.08900021533090745]
    - [-0.11685417358671374, -0.08900021533090745]
    - [0.0013600657255281473, 0.0]
    - [7.729700457275812e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.475803793699715e-05}
  stable: true
  collocation_multipliers:
  - [-0.11685417358671374, 0.08900021533090745]
  - [-0.11685417358671374, -0.08900021533090745]
  - [0.0013600657255281473, 0.0]
  - [7.729700457275812e-06, 0.0]
  arclength: 4.466867900093357
  newton_iterations: 6
- parameter: 8.523390775510448
  frequency_hz: 8.52339077551
  initial_state: [0.8731917516358585, -1.0069633907793594, 24.25072947905347, 27.83356794271278]
  metrics:
    stroke_amplitude_deg: 55.72286772067199
    mean_lift_N: 0.016878113566693245
    mean_lift_gf: 1.7210886048439828
    mean_drag_N: 0.011792343707300647
    lift_to_drag: 1.4312772749528997
    lift_coefficient: 1.4195305969403929
    aero_power_W: 0.04279763802394015
    damping_power_W: 0.001080171138009203
    input_power_W: 0.04388149748927461
    rotation_amplitude_deg: 66.87230886069884
    alpha_midstroke_deg: 25.124627529563654
    flip_phase_deg: -14.912808218958427
    flip_duration: 0.18250000000000002
    floquet_multipliers:
    - [-0.11301778490372545, 0.10400807134843193]
    - [-0.11301778490372545, -0.10400807134843193]
    - [0.0027026527274178975, 0.0]
    - [3.392511293635574e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.405199312451433e-05}
  stable: true
  collocation_multipliers:
  - [-0.11301778490372545, 0.10400807134843193]
  - [-0.11301778490372545, -0.10400807134843193]
  - [0.0027026527274178975, 0.0]
  - [3.392511293635574e-06, 0.0]
  arclength: 4.50720504346711
  newton_iterations: 2
- parameter: 8.563831129945111
  frequency_hz: 8.56383112995
  initial_state: [0.8748400357989425, -1.0157559151969622, 24.876445873757337, 25.893537349205626]
  metrics:
    stroke_amplitude_deg: 56.08132008981309
    mean_lift_N: 0.01721203807053238
    mean_lift_gf: 1.7551394278915207
    mean_drag_N: 0.011975161346254004
    lift_to_drag: 1.4373115795985951
    lift_coefficient: 1.41570323251805
    aero_power_W: 0.04404985256120327
    damping_power_W: 0.0011009287519577195
    input_power_W: 0.04515453340056833
    rotation_amplitude_deg: 66.90870016210836
    alpha_midstroke_deg: 25.095764249619407
    flip_phase_deg: -15.118728650420643
    flip_duration: 0.18200000000000002
    floquet_multipliers:
    - [-0.10672290606996232, 0.12061802394036346]
    - [-0.10672290606996232, -0.12061802394036346]
    - [0.0037674061869693307, 0.0]
    - [1.9523275566542672e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.309436782472803e-05}
  stable: true
  collocation_multipliers:
  - [-0.10672290606996232, 0.12061802394036346]
  - [-0.10672290606996232, -0.12061802394036346]
  - [0.0037674061869693307, 0.0]
  - [1.9523275566542672e-06, 0.0]
  arclength: 4.559643329852989
  newton_iterations: 2
- parameter: 8.617202613713614
  frequency_hz: 8.61720261371
  initial_state: [0.8773271517572511, -1.0302884003293782, 25.752464917537182, 23.379391670102915]
  metrics:
    stroke_amplitude_deg: 56.6006017248555
    mean_lift_N: 0.017670155305659182
    mean_lift_gf: 1.8018543851018627
    mean_drag_N: 0.012218908309809541
    lift_to_drag: 1.4461320813311358
    lift_coefficient: 1.4092181638577448
    aero_power_W: 0.045782925231964804
    damping_power_W: 0.0011322300881974493
    input_power_W: 0.04691899351749175
    rotation_amplitude_deg: 66.96060954167908
    alpha_midstroke_deg: 25.02849757365229
    flip_phase_deg: -15.417675190068026
    flip_duration: 0.17925000000000002
    floquet_multipliers:
    - [-0.09681654375817345, 0.1397571099689356]
    - [-0.09681654375817345, -0.1397571099689356]
    - [0.004032227421541543, 0.0]
    - [1.5562972685339351e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.180476693444343e-05}
  stable: true
  collocation_multipliers:
  - [-0.09681654375817345, 0.1397571099689356]
  - [-0.09681654375817345, -0.1397571099689356]
  - [0.004032227421541543, 0.0]
  - [1.5562972685339351e-06, 0.0]
  arclength: 4.627813102154631
  newton_iterations: 2
- parameter: 8.687414892676575
  frequency_hz: 8.68741489268
  initial_state: [0.8810305945514649, -1.0528083189136312, 26.976950404233826, 20.20287968039052]
  metrics:
    stroke_amplitude_deg: 57.35206796912464
    mean_lift_N: 0.018301742296610208
    mean_lift_gf: 1.8662583345597332
    mean_drag_N: 0.012544065621274832
    lift_to_drag: 1.458996058309063
    lift_coefficient: 1.3987036778869721
    aero_power_W: 0.04819778081767621
    damping_power_W: 0.001178818713964449
    input_power_W: 0.04938055329376096
    rotation_amplitude_deg: 67.03364911909136
    alpha_midstroke_deg: 24.968275535697146
    flip_phase_deg: -15.829517016351963
    flip_duration: 0.17300000000000001
    floquet_multipliers:
    - [-0.08079025500157705, 0.16096180951963077]
    - [-0.08079025500157705, -0.16096180951963077]
    - [0.003270223061637408, 0.0]
    - [1.495234333273679e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.006718954289286e-05}
  stable: true
  collocation_multipliers:
  - [-0.08079025500157705, 0.16096180951963077]
  - [-0.08079025500157705, -0.16096180951963077]
  - [0.003270223061637408, 0.0]
  - [1.495234333273679e-06, 0.0]
  arclength: 4.716433806146766
  newton_iterations: 2
- parameter: 8.779661460880655
  frequency_hz: 8.77966146088
  initial_state: [0.8865240964948963, -1.0861748010258092, 28.699796863743572, 16.392999963639703]
  metrics:
    stroke_amplitude_deg: 58.4465950536826
    mean_lift_N: 0.019184570265189466
    mean_lift_gf: 1.9562817338427971
    mean_drag_N: 0.012981393292348388
    lift_to_drag: 1.4778514010893893
    lift_coefficient: 1.3822629765069288
    aero_power_W: 0.05161676658005109
    damping_power_W: 0.0012476373148424568
    input_power_W: 0.052868511213559705
    rotation_amplitude_deg: 67.13553831691067
    alpha_midstroke_deg: 24.958467004139624
    flip_phase_deg: -16.355541690675057
    flip_duration: 0.1635
    floquet_multipliers:
    - [-0.05418488483018664, 0.18450684287387584]
    - [-0.05418488483018664, -0.18450684287387584]
    - [0.001078783487887306, 0.0]
    - [3.486615115106076e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.768931963233452e-05}
  stable: true
  collocation_multipliers:
  - [-0.05418488483018664, 0.18450684287387584]
  - [-0.05418488483018664, -0.18450684287387584]
  - [0.001078783487887306, 0.0]
  - [3.486615115106076e-06, 0.0]
  arclength: 4.831640721336541
  newton_iterations: 2
- parameter: 8.841103445531083
  frequency_hz: 8.84110344553
  initial_state: [0.8904244936274122, -1.108516800188849, 29.90080969448936, 14.660001117463977]
  metrics:
    stroke_amplitude_deg: 59.21879276871831
    mean_lift_N: 0.019808677270611027
    mean_lift_gf: 2.019922937048944
    mean_drag_N: 0.013284992900529724
    lift_to_drag: 1.4910566696517524
    lift_coefficient: 1.3709954204780042
    aero_power_W: 0.054035802450325944
    damping_power_W: 0.001294879593164607
    input_power_W: 0.055334881715993434
    rotation_amplitude_deg: 67.20344290237207
    alpha_midstroke_deg: 24.974201941434156
    flip_phase_deg: -16.618373206263414
    flip_duration: 0.158
    floquet_multipliers:
    - [-0.03638330384697261, 0.1867956915547857]
    - [-0.03638330384697261, -0.1867956915547857]
    - [0.0020130683311400544, 0.0]
    - [1.6837438210368871e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.589557206316116e-05}
  stable: true
  collocation_multipliers:
  - [-0.03638330384697261, 0.1867956915547857]
  - [-0.03638330384697261, -0.1867956915547857]
  - [0.0020130683311400544, 0.0]
  - [1.6837438210368871e-06, 0.0]
  arclength: 4.906525216209895
  newton_iterations: 3
- parameter: 8.865865476371757
  frequency_hz: 8.86586547637
  initial_state: [0.8908796735305502, -1.10490562541859, 30.254960698900756, 16.920834837963053]
  metrics:
    stroke_amplitude_deg: 59.366261781883644
    mean_lift_N: 0.020058827789769185
    mean_lift_gf: 2.045431191055986
    mean_drag_N: 0.013435692300727657
    lift_to_drag: 1.4929508164371128
    lift_coefficient: 1.3737143679392714
    aero_power_W: 0.05485900174811128
    damping_power_W: 0.0012956667845491314
    input_power_W: 0.05615883985170363
    rotation_amplitude_deg: 67.2056810093215
    alpha_midstroke_deg: 24.92120610398007
    flip_phase_deg: -16.366054450042476
    flip_duration: 0.16
    floquet_multipliers:
    - [-0.16722877009055379, 0.14428127141054034]
    - [-0.16722877009055379, -0.14428127141054034]
    - [0.1495111054758569, 0.0]
    - [9.876246465823434e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.427715839996266e-05}
  stable: true
  collocation_multipliers:
  - [-0.16722877009055379, 0.14428127141054034]
  - [-0.16722877009055379, -0.14428127141054034]
  - [0.1495111054758569, 0.0]
  - [9.876246465823434e-09, 0.0]
  arclength: 4.930862677043734
  newton_iterations: 6
- parameter: 8.883757301163559
  frequency_hz: 8.88375730116
  initial_state: [0.8899905576431326, -1.0933669585912125, 30.424981619560878, 18.28042945644248]
  metrics:
    stroke_amplitude_deg: 59.3644378985084
    mean_lift_N: 0.020216003889915332
    mean_lift_gf: 2.061458692817153
    mean_drag_N: 0.013546660213429103
    lift_to_drag: 1.4923238326945532
    lift_coefficient: 1.3789921468285373
    aero_power_W: 0.055368978704212236
    damping_power_W: 0.0012879495935298232
    input_power_W: 0.056661061668798654
    rotation_amplitude_deg: 67.19819938701391
    alpha_midstroke_deg: 24.92336807024527
    flip_phase_deg: -16.132130783806215
    flip_duration: 0.164
    floquet_multipliers:
    - [-0.13346104314377016, 0.10340874789270542]
    - [-0.13346104314377016, -0.10340874789270542]
    - [0.04608345720470019, 0.0]
    - [8.279823612013428e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.294905769248134e-05}
  stable: true
  collocation_multipliers:
  - [-0.13346104314377016, 0.10340874789270542]
  - [-0.13346104314377016, -0.10340874789270542]
  - [0.04608345720470019, 0.0]
  - [8.279823612013428e-08, 0.0]
  arclength: 4.955200137877574
  newton_iterations: 8
- parameter: 8.895107476341172
  frequency_hz: 8.89510747634
  initial_state: [0.8896435604046385, -1.0893178571806361, 30.56842808303022, 18.355833836634293]
  metrics:
    stroke_amplitude_deg: 59.4047447215138
    mean_lift_N: 0.020317158233400048
    mean_lift_gf: 2.071773565223603
    mean_drag_N: 0.013610357974352198
    lift_to_drag: 1.4927717751205636
    lift_coefficient: 1.3804823757962372
    aero_power_W: 0.055742059943087535
    damping_power_W: 0.0012878273395288743
    input_power_W: 0.05703401330083822
    rotation_amplitude_deg: 67.19992461878628
    alpha_midstroke_deg: 24.912921090619715
    flip_phase_deg: -16.079843185196836
    flip_duration: 0.16550000000000004
    floquet_multipliers:
    - [-0.11227067291088316, 0.10336778181480041]
    - [-0.11227067291088316, -0.10336778181480041]
    - [0.022291417281751654, 0.0]
    - [1.9773156750145116e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.234311567807555e-05}
  stable: true
  collocation_multipliers:
  - [-0.11227067291088316, 0.10336778181480041]
  - [-0.11227067291088316, -0.10336778181480041]
  - [0.022291417281751654, 0.0]
  - [1.9773156750145116e-07, 0.0]
  arclength: 4.969802614377878
  newton_iterations: 3
- parameter: 8.910445354328786
  frequency_hz: 8.91044535433
  initial_state: [0.88929400304745, -1.0857128705173151, 30.7824133545667, 18.132718201559562]
  metrics:
    stroke_amplitude_deg: 59.48148139261347
    mean_lift_N: 0.020455852624774562
    mean_lift_gf: 2.085916457176973
    mean_drag_N: 0.01369370208435218
    lift_to_drag: 1.4938146382014186
    lift_coefficient: 1.3815537397345479
    aero_power_W: 0.05627437714991851
    damping_power_W: 0.0012901280461703499
    input_power_W: 0.0575686323178984
    rotation_amplitude_deg: 67.2039272841357
    alpha_midstroke_deg: 24.912159399477734
    flip_phase_deg: -16.054553477791952
    flip_duration: 0.167
    floquet_multipliers:
    - [-0.09293681515223595, 0.11032988321658292]
    - [-0.09293681515223595, -0.11032988321658292]
    - [0.006557713828399345, 0.0]
    - [7.691168821632644e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.169046133922211e-05}
  stable: true
  collocation_multipliers:
  - [-0.09293681515223595, 0.11032988321658292]
  - [-0.09293681515223595, -0.11032988321658292]
  - [0.006557713828399345, 0.0]
  - [7.691168821632644e-07, 0.0]
  arclength: 4.988785833828273
  newton_iterations: 3
- parameter: 8.930783628111303
  frequency_hz: 8.93078362811
  initial_state: [0.8889536817850568, -1.0829511870050483, 31.088517829810655, 17.54718862850384]
  metrics:
    stroke_amplitude_deg: 59.6071458368081
    mean_lift_N: 0.020642922366827944
    mean_lift_gf: 2.104992262069916
    mean_drag_N: 0.013801899011828817
    lift_to_drag: 1.4956581227797767
    lift_coefficient: 1.3819997396912724
    aero_power_W: 0.05701329725092419
    damping_power_W: 0.0012957891617077187
    input_power_W: 0.05831323767052694
    rotation_amplitude_deg: 67.21641884979194
    alpha_midstroke_deg: 24.924358023148645
    flip_phase_deg: -16.066004798647555
    flip_duration: 0.1685
    floquet_multipliers:
    - [-0.07709396879901828, 0.12145415766498295]
    - [-0.07709396879901828, -0.12145415766498295]
    - [8.704606916402105e-05, 0.0]
    - [6.241144027939791e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.118894544135718e-05}
  stable: true
  collocation_multipliers:
  - [-0.07709396879901828, 0.12145415766498295]
  - [-0.07709396879901828, -0.12145415766498295]
  - [8.704606916402105e-05, 0.0]
  - [6.241144027939791e-05, 0.0]
  arclength: 5.013464019113787
  newton_iterations: 3
- parameter: 8.957467014902633
  frequency_hz: 8.9574670149
  initial_state: [0.8886303350981716, -1.0815332247881813, 31.515828953343224, 16.523660835109023]
  metrics:
    stroke_amplitude_deg: 59.798414981435215
    mean_lift_N: 0.02089299859026036
    mean_lift_gf: 2.130492940021349
    mean_drag_N: 0.01394192821729034
    lift_to_drag: 1.4985731001217983
    lift_coefficient: 1.3815403240164201
    aero_power_W: 0.058023224668908156
    damping_power_W: 0.0013060479575966492
    input_power_W: 0.05933349602514582
    rotation_amplitude_deg: 67.23469833932133
    alpha_midstroke_deg: 24.954007068025785
    flip_phase_deg: -16.1258690097524
    flip_duration: 0.1695
    floquet_multipliers:
    - [-0.06579944013269978, 0.13142275130038708]
    - [-0.06579944013269978, -0.13142275130038708]
    - [0.0005878442471296651, 0.0]
    - [8.341772197134554e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.118068079499364e-05}
  stable: true
  collocation_multipliers:
  - [-0.06579944013269978, 0.13142275130038708]
  - [-0.06579944013269978, -0.13142275130038708]
  - [0.0005878442471296651, 0.0]
  - [8.341772197134554e-06, 0.0]
  arclength: 5.045545659984954
  newton_iterations: 3
- parameter: 8.992371922559094
  frequency_hz: 8.99237192256
  initial_state: [0.8883438191310894, -1.081944301064959, 32.10724408637364, 14.918085956244214]
  metrics:
    stroke_amplitude_deg: 60.08081436909904
    mean_lift_N: 0.021228292875341052
    mean_lift_gf: 2.1646834418829113
    mean_drag_N: 0.014124040448726661
    lift_to_drag: 1.5029900935503813
    lift_coefficient: 1.3797725437626907
    aero_power_W: 0.059402214269940704
    damping_power_W: 0.0013227779086279303
    input_power_W: 0.060729456518155554
    rotation_amplitude_deg: 67.26405307332604
    alpha_midstroke_deg: 24.9357527102038
    flip_phase_deg: -16.251647507772265
    flip_duration: 0.16999999999999998
    floquet_multipliers:
    - [-0.05407202158901461, 0.14222976443099303]
    - [-0.05407202158901461, -0.14222976443099303]
    - [0.0036710942167486414, 0.0]
    - [1.1436106602410978e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.351193050090632e-05}
  stable: true
  collocation_multipliers:
  - [-0.05407202158901461, 0.14222976443099303]
  - [-0.05407202158901461, -0.14222976443099303]
  - [0.0036710942167486414, 0.0]
  - [1.1436106602410978e-06, 0.0]
  arclength: 5.087251793117472
  newton_iterations: 5
- parameter: 9.035105159593206
  frequency_hz: 9.03510515959
  initial_state: [0.8879793120861021, -1.0851118860955022, 32.8689784707967, 12.880884755697407]
  metrics:
    stroke_amplitude_deg: 60.455558079435754
    mean_lift_N: 0.021648914379673485
    mean_lift_gf: 2.207574898632406
    mean_drag_N: 0.01434899314778234
    lift_to_drag: 1.5087410075890488
    lift_coefficient: 1.376606454277395
    aero_power_W: 0.06116645903976213
    damping_power_W: 0.0013467104289721318
    input_power_W: 0.06251548457877583
    rotation_amplitude_deg: 67.30045622803657
    alpha_midstroke_deg: 24.89210458233341
    flip_phase_deg: -16.438796051609287
    flip_duration: 0.1695
    floquet_multipliers:
    - [-0.041401258302079046, 0.1512699039287397]
    - [-0.041401258302079046, -0.1512699039287397]
    - [0.006931232142564993, 0.0]
    - [4.398943983258783e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.703258572121324e-05}
  stable: true
  collocation_multipliers:
  - [-0.041401258302079046, 0.1512699039287397]
  - [-0.041401258302079046, -0.1512699039287397]
  - [0.006931232142564993, 0.0]
  - [4.398943983258783e-07, 0.0]
  arclength: 5.141469766189746
  newton_iterations: 4
- parameter: 9.091417715177082
  frequency_hz: 9.09141771518
  initial_state: [0.8875944999166689, -1.091798851904714, 33.91904527324121, 10.032386593974842]
  metrics:
    stroke_amplitude_deg: 60.99345412673039
    mean_lift_N: 0.022220741307850053
    mean_lift_gf: 2.2658850176003074
    mean_drag_N: 0.014644344182059073
    lift_to_drag: 1.5173599467207892
    lift_coefficient: 1.371012557240321
    aero_power_W: 0.06359727272733823
    damping_power_W: 0.0013825740613802337
    input_power_W: 0.06498221669957116
    rotation_amplitude_deg: 67.35369047225018
    alpha_midstroke_deg: 24.880281654583822
    flip_phase_deg: -16.726034972134116
    flip_duration: 0.167
    floquet_multipliers:
    - [-0.027411750782402523, 0.1620129960049486]
    - [-0.027411750782402523, -0.1620129960049486]
    - [0.00901042319287142, 0.0]
    - [3.506877369218829e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.647014480370248e-05}
  stable: true
  collocation_multipliers:
  - [-0.027411750782402523, 0.1620129960049486]
  - [-0.027411750782402523, -0.1620129960049486]
  - [0.00901042319287142, 0.0]
  - [3.506877369218829e-07, 0.0]
  arclength: 5.211953131183702
  newton_iterations: 2
- parameter: 9.165596358783537
  frequency_hz: 9.16559635878
  initial_state: [0.8870025881390362, -1.1034959193012777, 35.374080939494924, 6.206093034006203]
  metrics:
    stroke_amplitude_deg: 61.76036335218287
    mean_lift_N: 0.023003802196306797
    mean_lift_gf: 2.3457350059711315
    mean_drag_N: 0.015037523039469041
    lift_to_drag: 1.5297600632716328
    lift_coefficient: 1.3619810210493477
    aero_power_W: 0.06698863448403547
    damping_power_W: 0.001435780901100521
    input_power_W: 0.06842685811493787
    rotation_amplitude_deg: 67.43206076520401
    alpha_midstroke_deg: 24.86567925359671
    flip_phase_deg: -17.134543822486634
    flip_duration: 0.162
    floquet_multipliers:
    - [-0.0071377936898056465, 0.17138616011925764]
    - [-0.0071377936898056465, -0.17138616011925764]
    - [0.009001268510312506, 0.0]
    - [2.6311051552891304e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.5698406578569006e-05}
  stable: true
  collocation_multipliers:
  - [-0.0071377936898056465, 0.17138616011925764]
  - [-0.0071377936898056465, -0.17138616011925764]
  - [0.009001268510312506, 0.0]
  - [2.6311051552891304e-07, 0.0]
  arclength: 5.3035815056758455
  newton_iterations: 2
- parameter: 9.263440567582192
  frequency_hz: 9.26344056758
  initial_state: [0.8858853343783039, -1.1220192076166033, 37.401629386297074, 1.2559383712457401]
  metrics:
    stroke_amplitude_deg: 62.851619752110025
    mean_lift_N: 0.02408900473123364
    mean_lift_gf: 2.4563948678940966
    mean_drag_N: 0.01556726974527266
    lift_to_drag: 1.5474135879574382
    lift_coefficient: 1.3481985020875293
    aero_power_W: 0.07178135345552096
    damping_power_W: 0.0015134436582826389
    input_power_W: 0.07329733335224878
    rotation_amplitude_deg: 67.53831958964776
    alpha_midstroke_deg: 24.868333928923693
    flip_phase_deg: -17.662187514000337
    flip_duration: 0.15425
    floquet_multipliers:
    - [0.02059867162738907, 0.17930593456252875]
    - [0.02059867162738907, -0.17930593456252875]
    - [0.003356211086639594, 0.0]
    - [5.58702833709806e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.460205616199226e-05}
  stable: true
  collocation_multipliers:
  - [0.02059867162738907, 0.17930593456252875]
  - [0.02059867162738907, -0.17930593456252875]
  - [0.003356211086639594, 0.0]
  - [5.58702833709806e-07, 0.0]
  arclength: 5.422698392515631
  newton_iterations: 3
- parameter: 9.343621937289416
  frequency_hz: 9.34362193729
  initial_state: [0.8827518003912489, -1.1300868144208431, 38.85404198037145, 7.784051748659318]
  metrics:
    stroke_amplitude_deg: 63.39976555782358
    mean_lift_N: 0.025000198917208283
    mean_lift_gf: 2.549310816355053
    mean_drag_N: 0.016087839523582177
    lift_to_drag: 1.5539811222359612
    lift_coefficient: 1.3516063273535952
    aero_power_W: 0.07532295237934325
    damping_power_W: 0.0015336869118099277
    input_power_W: 0.07685914914544292
    rotation_amplitude_deg: 67.56784803034219
    alpha_midstroke_deg: 24.88502312162803
    flip_phase_deg: -17.246646016048967
    flip_duration: 0.1575
    floquet_multipliers:
    - [-0.06812346513337741, 0.15571619208647192]
    - [-0.06812346513337741, -0.15571619208647192]
    - [0.048395845345771134, 0.0]
    - [3.437344083418978e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.265524427021918e-05}
  stable: true
  collocation_multipliers:
  - [-0.06812346513337741, 0.15571619208647192]
  - [-0.06812346513337741, -0.15571619208647192]
  - [0.048395845345771134, 0.0]
  - [3.437344083418978e-08, 0.0]
  arclength: 5.500124368961492
  newton_iterations: 8
- parameter: 9.386214929942156
  frequency_hz: 9.38621492994
  initial_state: [0.8797670460851784, -1.1240839520639787, 39.58544684883277, 9.09892794964611]
  metrics:
    stroke_amplitude_deg: 63.62975613375916
    mean_lift_N: 0.02544644543132824
    mean_lift_gf: 2.5948152968983536
    mean_drag_N: 0.016344591869835036
    lift_to_drag: 1.556872489321146
    lift_coefficient: 1.3534374500051836
    aero_power_W: 0.07719915494388564
    damping_power_W: 0.001544114773173529
    input_power_W: 0.07874576490433112
    rotation_amplitude_deg: 67.58785241154644
    alpha_midstroke_deg: 24.81831559541999
    flip_phase_deg: -17.18875795558045
    flip_duration: 0.16025
    floquet_multipliers:
    - [-0.024661579291366153, 0.14177144240768486]
    - [-0.024661579291366153, -0.14177144240768486]
    - [0.0015474779356288684, 0.0]
    - [1.4450088372844594e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.1686621813629607e-05}
  stable: true
  collocation_multipliers:
  - [-0.024661579291366153, 0.14177144240768486]
  - [-0.024661579291366153, -0.14177144240768486]
  - [0.0015474779356288684, 0.0]
  - [1.4450088372844594e-06, 0.0]
  arclength: 5.546579954829008
  newton_iterations: 4
- parameter: 9.439860811741408
  frequency_hz: 9.43986081174
  initial_state: [0.8760316442216891, -1.1200783306741928, 40.585075988567546, 8.475945574135523]
  metrics:
    stroke_amplitude_deg: 64.0095532886379
    mean_lift_N: 0.02602049784549788
    mean_lift_gf: 2.6533523522811437
    mean_drag_N: 0.01665419788638177
    lift_to_drag: 1.562398743128601
    lift_coefficient: 1.3520955968073103
    aero_power_W: 0.0797656428739008
    damping_power_W: 0.0015690752363704188
    input_power_W: 0.08133726697722975
    rotation_amplitude_deg: 67.62494263298497
    alpha_midstroke_deg: 24.81868063720733
    flip_phase_deg: -17.307219576350565
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [-0.00197208604374436, 0.14698584707179688]
    - [-0.00197208604374436, -0.14698584707179688]
    - [0.002709745882047073, 0.0]
    - [7.881039102490442e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.133701258053084e-05}
  stable: true
  collocation_multipliers:
  - [-0.00197208604374436, 0.14698584707179688]
  - [-0.00197208604374436, -0.14698584707179688]
  - [0.002709745882047073, 0.0]
  - [7.881039102490442e-07, 0.0]
  arclength: 5.6069722164567795
  newton_iterations: 4
- parameter: 9.509030064022436
  frequency_hz: 9.50903006402
  initial_state: [0.87087042764818, -1.1180914719992772, 41.93841201892031, 6.782367936987054]
  metrics:
    stroke_amplitude_deg: 64.5599323905273
    mean_lift_N: 0.02677911154655701
    mean_lift_gf: 2.7307094213168623
    mean_drag_N: 0.017048983981739502
    lift_to_drag: 1.5707159778693596
    lift_coefficient: 1.348062912470151
    aero_power_W: 0.08327899344618092
    damping_power_W: 0.0016098574749697108
    input_power_W: 0.08488895654111178
    rotation_amplitude_deg: 67.68580922621591
    alpha_midstroke_deg: 24.82715520566711
    flip_phase_deg: -17.565223489033517
    flip_duration: 0.16075
    floquet_multipliers:
    - [0.01738901014357484, 0.15160368114538922]
    - [0.01738901014357484, -0.15160368114538922]
    - [0.011237604803050858, 0.0]
    - [1.4409417199097376e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2442132104519786e-06}
  stable: true
  collocation_multipliers:
  - [0.01738901014357484, 0.15160368114538922]
  - [0.01738901014357484, -0.15160368114538922]
  - [0.011237604803050858, 0.0]
  - [1.4409417199097376e-07, 0.0]
  arclength: 5.685482156572882
  newton_iterations: 6
- parameter: 9.574902013704982
  frequency_hz: 9.5749020137
  initial_state: [0.8655062737306612, -1.1179288226028101, 43.275319065363156, 4.836678382487301]
  metrics:
    stroke_amplitude_deg: 65.12228590933194
    mean_lift_N: 0.02751889081463226
    mean_lift_gf: 2.8061459126849906
    mean_drag_N: 0.01742543992217469
    lift_to_drag: 1.5792365034992992
    lift_coefficient: 1.3428130289772573
    aero_power_W: 0.08679868267746088
    damping_power_W: 0.0016542886179412902
    input_power_W: 0.0884496359365895
    rotation_amplitude_deg: 67.74850499367213
    alpha_midstroke_deg: 24.86423677984136
    flip_phase_deg: -17.86174155127689
    flip_duration: 0.15825000000000003
    floquet_multipliers:
    - [0.03256815044642532, 0.15405690607246136]
    - [0.03256815044642532, -0.15405690607246136]
    - [0.01622864981416337, 0.0]
    - [9.913149577921272e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.7709129917316604e-05}
  stable: true
  collocation_multipliers:
  - [0.03256815044642532, 0.15405690607246136]
  - [0.03256815044642532, -0.15405690607246136]
  - [0.01622864981416337, 0.0]
  - [9.913149577921272e-08, 0.0]
  arclength: 5.763992096688985
  newton_iterations: 5
- parameter: 9.661711844817557
  frequency_hz: 9.66171184482
  initial_state: [0.8576524926495404, -1.1191473518093065, 45.08694756008964, 2.1690505978443846]
  metrics:
    stroke_amplitude_deg: 65.8972549451855
    mean_lift_N: 0.02851638796792543
    mean_lift_gf: 2.907862314646228
    mean_drag_N: 0.017919184882229187
    lift_to_drag: 1.5913886795266956
    lift_coefficient: 1.3346404304582142
    aero_power_W: 0.09164990149277705
    damping_power_W: 0.0017184104192727442
    input_power_W: 0.09336478059252007
    rotation_amplitude_deg: 67.83366713445396
    alpha_midstroke_deg: 24.794236273826183
    flip_phase_deg: -18.28299917713791
    flip_duration: 0.15400000000000003
    floquet_multipliers:
    - [0.05120827941902224, 0.1544197188219575]
    - [0.05120827941902224, -0.1544197188219575]
    - [0.01730661929927443, 0.0]
    - [7.571638856785526e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.782282256019388e-05}
  stable: true
  collocation_multipliers:
  - [0.05120827941902224, 0.1544197188219575]
  - [0.05120827941902224, -0.1544197188219575]
  - [0.01730661929927443, 0.0]
  - [7.571638856785526e-08, 0.0]
  arclength: 5.866055018839918
  newton_iterations: 3
- parameter: 9.777067178777937
  frequency_hz: 9.77706717878
  initial_state: [0.8455982198416198, -1.1218409954514432, 47.56475218940551, -1.3280410914488079]
  metrics:
    stroke_amplitude_deg: 66.94875943140492
    mean_lift_N: 0.029881122855150145
    mean_lift_gf: 3.0470265437381925
    mean_drag_N: 0.01858551031246013
    lift_to_drag: 1.6077644548246377
    lift_coefficient: 1.3231443235736586
    aero_power_W: 0.09841970372761163
    damping_power_W: 0.0018083887174981119
    input_power_W: 0.10022429518718443
    rotation_amplitude_deg: 67.94677671136218
    alpha_midstroke_deg: 24.76502167700594
    flip_phase_deg: -18.792856380705153
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [0.07628324207047885, 0.15062593302311705]
    - [0.07628324207047885, -0.15062593302311705]
    - [0.0003694603236645144, 0.0]
    - [2.5604712994954152e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.788759919168453e-05}
  stable: true
  collocation_multipliers:
  - [0.07628324207047885, 0.15062593302311705]
  - [0.07628324207047885, -0.15062593302311705]
  - [0.0003694603236645144, 0.0]
  - [2.5604712994954152e-06, 0.0]
  arclength: 5.998736817636132
  newton_iterations: 3
- parameter: 9.796725363175142
  frequency_hz: 9.79672536318
  initial_state: [0.8433520021424281, -1.1224743592093114, 47.993532722999035, -2.074530454973824]
  metrics:
    stroke_amplitude_deg: 67.11270774853377
    mean_lift_N: 0.030123661594127646
    mean_lift_gf: 3.0717586121792504
    mean_drag_N: 0.018710007878021413
    lift_to_drag: 1.6100293378023542
    lift_coefficient: 1.3220532307375266
    aero_power_W: 0.09956560643714114
    damping_power_W: 0.0018210377231156485
    input_power_W: 0.10138280297994456
    rotation_amplitude_deg: 67.96290993992395
    alpha_midstroke_deg: 24.82058953884064
    flip_phase_deg: -18.80416483101308
    flip_duration: 0.14700000000000002
    floquet_multipliers:
    - [0.08075257043882783, 0.14431976440582706]
    - [0.08075257043882783, -0.14431976440582706]
    - [0.03726683808637796, 0.0]
    - [2.3294608223892942e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.788788827418773e-05}
  stable: true
  collocation_multipliers:
  - [0.08075257043882783, 0.14431976440582706]
  - [0.08075257043882783, -0.14431976440582706]
  - [0.03726683808637796, 0.0]
  - [2.3294608223892942e-08, 0.0]
  arclength: 6.020297609940517
  newton_iterations: 3
- parameter: 9.822280109739284
  frequency_hz: 9.82228010974
  initial_state: [0.8400228621820107, -1.1242701267556778, 48.52406992014882, -3.9878293548684023]
  metrics:
    stroke_amplitude_deg: 67.13986694617728
    mean_lift_N: 0.030450516605858673
    mean_lift_gf: 3.105088547654772
    mean_drag_N: 0.018932634890779013
    lift_to_drag: 1.6083612651659676
    lift_coefficient: 1.328377936050318
    aero_power_W: 0.10062646838991302
    damping_power_W: 0.0018097427662018255
    input_power_W: 0.1024323333206149
    rotation_amplitude_deg: 67.94971236937634
    alpha_midstroke_deg: 24.789442280824893
    flip_phase_deg: -18.336064110479658
    flip_duration: 0.151
    floquet_multipliers:
    - [0.011183558657660415, 0.2028175733294829]
    - [0.011183558657660415, -0.2028175733294829]
    - [0.09709486671882468, 0.0]
    - [5.316802820469265e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.785753359544134e-05}
  stable: true
  collocation_multipliers:
  - [0.011183558657660415, 0.2028175733294829]
  - [0.011183558657660415, -0.2028175733294829]
  - [0.09709486671882468, 0.0]
  - [5.316802820469265e-09, 0.0]
  arclength: 6.048326639936217
  newton_iterations: 7
- parameter: 9.836574741369667
  frequency_hz: 9.83657474137
  initial_state: [0.8380399008477868, -1.1248955616904008, 48.81662447134806, -4.575099775841873]
  metrics:
    stroke_amplitude_deg: 67.18397403313358
    mean_lift_N: 0.030613822176426303
    mean_lift_gf: 3.1217410814525146
    mean_drag_N: 0.019032027814801813
    lift_to_drag: 1.6085423200473132
    lift_coefficient: 1.3298754078743515
    aero_power_W: 0.10130575844021697
    damping_power_W: 0.001810231962012139
    input_power_W: 0.10311208766996235
    rotation_amplitude_deg: 67.95028394822579
    alpha_midstroke_deg: 24.769997595178904
    flip_phase_deg: -18.246161967463728
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.0024308772586466923, 0.169270841825167]
    - [0.0024308772586466923, -0.169270841825167]
    - [0.05152905582581421, 0.0]
    - [1.9395321171018992e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.784941566934404e-05}
  stable: true
  collocation_multipliers:
  - [0.0024308772586466923, 0.169270841825167]
  - [0.0024308772586466923, -0.169270841825167]
  - [0.05152905582581421, 0.0]
  - [1.9395321171018992e-08, 0.0]
  arclength: 6.0651440579336375
  newton_iterations: 4
- parameter: 9.856034563150288
  frequency_hz: 9.85603456315
  initial_state: [0.8353173911040371, -1.1255633594970258, 49.21843141235954, -5.197696687240441]
  metrics:
    stroke_amplitude_deg: 67.2690958780458
    mean_lift_N: 0.03083364215542463
    mean_lift_gf: 3.1441564811046208
    mean_drag_N: 0.019157947516313847
    lift_to_drag: 1.6094439202930484
    lift_coefficient: 1.3307662623729897
    aero_power_W: 0.10229724549465248
    damping_power_W: 0.001815058062898456
    input_power_W: 0.10410836373339001
    rotation_amplitude_deg: 67.95883332712376
    alpha_midstroke_deg: 24.741456239241355
    flip_phase_deg: -18.199911915380994
    flip_duration: 0.15375000000000003
    floquet_multipliers:
    - [0.013375086340429033, 0.14796733361805214]
    - [0.013375086340429033, -0.14796733361805214]
    - [0.019989063537832683, 0.0]
    - [5.534546985452504e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.7843493256846e-05}
  stable: true
  collocation_multipliers:
  - [0.013375086340429033, 0.14796733361805214]
  - [0.013375086340429033, -0.14796733361805214]
  - [0.019989063537832683, 0.0]
  - [5.534546985452504e-08, 0.0]
  arclength: 6.087006701330283
  newton_iterations: 3
- parameter: 9.881753375451222
  frequency_hz: 9.88175337545
  initial_state: [0.8316520022718897, -1.1262714650463053, 49.75266454370155, -5.870558744811367]
  metrics:
    stroke_amplitude_deg: 67.40136010532856
    mean_lift_N: 0.031123274514479583
    mean_lift_gf: 3.173690762337759
    mean_drag_N: 0.019317583840620847
    lift_to_drag: 1.611137022686752
    lift_coefficient: 1.331044307174563
    aero_power_W: 0.10366556882219083
    damping_power_W: 0.0018247705434033315
    input_power_W: 0.10548634720941619
    rotation_amplitude_deg: 67.97265237537991
    alpha_midstroke_deg: 24.801803223140364
    flip_phase_deg: -18.196044782090144
    flip_duration: 0.1545
    floquet_multipliers:
    - [0.027975965755518743, 0.13891949887882005]
    - [0.027975965755518743, -0.13891949887882005]
    - [0.0031638500518772835, 0.0]
    - [3.074877267980581e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.7845240484516104e-05}
  stable: true
  collocation_multipliers:
  - [0.027975965755518743, 0.13891949887882005]
  - [0.027975965755518743, -0.13891949887882005]
  - [0.0031638500518772835, 0.0]
  - [3.074877267980581e-07, 0.0]
  arclength: 6.115428137745924
  newton_iterations: 3
- parameter: 9.915428376246373
  frequency_hz: 9.91542837625
  initial_state: [0.8267178094431386, -1.126994883022027, 50.45541097245612, -6.593080077926185]
  metrics:
    stroke_amplitude_deg: 67.5917297656614
    mean_lift_N: 0.03150281338814886
    mean_lift_gf: 3.212392956631353
    mean_drag_N: 0.01952102416837836
    lift_to_drag: 1.6137889649857362
    lift_coefficient: 1.33061319759261
    aero_power_W: 0.10551736854770569
    damping_power_W: 0.0018405693335874238
    input_power_W: 0.10735387385157147
    rotation_amplitude_deg: 67.99401863995539
    alpha_midstroke_deg: 24.79816400239668
    flip_phase_deg: -18.23955243441331
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.04065835704158696, 0.1354628269305306]
    - [0.04065835704158696, -0.1354628269305306]
    - [0.00013528118358329194, 0.0]
    - [7.396858923324527e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.7856386321566776e-05}
  stable: true
  collocation_multipliers:
  - [0.04065835704158696, 0.1354628269305306]
  - [0.04065835704158696, -0.1354628269305306]
  - [0.00013528118358329194, 0.0]
  - [7.396858923324527e-06, 0.0]
  arclength: 6.152376005086255
  newton_iterations: 3
- parameter: 9.959382775248011
  frequency_hz: 9.95938277525
  initial_state: [0.8200362944121766, -1.1276683671725722, 51.375024372799324, -7.335118436152252]
  metrics:
    stroke_amplitude_deg: 67.85547098370483
    mean_lift_N: 0.03199913136593806
    mean_lift_gf: 3.2630033055057597
    mean_drag_N: 0.019781379671098717
    lift_to_drag: 1.6176390068833217
    lift_coefficient: 1.329279090946315
    aero_power_W: 0.1080022151179779
    damping_power_W: 0.001864259713394322
    input_power_W: 0.10986231543243254
    rotation_amplitude_deg: 68.02585255245656
    alpha_midstroke_deg: 24.763211257265702
    flip_phase_deg: -18.340064667491145
    flip_duration: 0.1555
    floquet_multipliers:
    - [0.05162464092736614, 0.13368993014558875]
    - [0.05162464092736614, -0.13368993014558875]
    - [0.004996909546232699, 0.0]
    - [2.177770256230247e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.786010629138489e-05}
  stable: true
  collocation_multipliers:
  - [0.05162464092736614, 0.13368993014558875]
  - [0.05162464092736614, -0.13368993014558875]
  - [0.004996909546232699, 0.0]
  - [2.177770256230247e-07, 0.0]
  arclength: 6.2004082326286865
  newton_iterations: 3
- parameter: 10.01671459102665
  frequency_hz: 10.016714591
  initial_state: [0.8108610438774048, -1.1281432568233507, 52.576255538576895, -7.989762263712506]
  metrics:
    stroke_amplitude_deg: 68.2120882431108
    mean_lift_N: 0.03264842641458962
    mean_lift_gf: 3.3292129743173886
    mean_drag_N: 0.020115770845656227
    lift_to_drag: 1.6230263639953761
    lift_coefficient: 1.3267880026758812
    aero_power_W: 0.11133005428022631
    damping_power_W: 0.0018984830524201588
    input_power_W: 0.11322425365736358
    rotation_amplitude_deg: 68.0688173114047
    alpha_midstroke_deg: 24.747758201635605
    flip_phase_deg: -18.510937450933366
    flip_duration: 0.155
    floquet_multipliers:
    - [0.06284501013716759, 0.13147598433059549]
    - [0.06284501013716759, -0.13147598433059549]
    - [0.013515932636270505, 0.0]
    - [7.938811844634164e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.7833548418494165e-05}
  stable: true
  collocation_multipliers:
  - [0.06284501013716759, 0.13147598433059549]
  - [0.06284501013716759, -0.13147598433059549]
  - [0.013515932636270505, 0.0]
  - [7.938811844634164e-08, 0.0]
  arclength: 6.262850128433847
  newton_iterations: 3
- parameter: 10.091527852226871
  frequency_hz: 10.0915278522
  initial_state: [0.7981015382226382, -1.128195977885063, 54.140481703265834, -8.318890063945302]
  metrics:
    stroke_amplitude_deg: 68.68426443958725
    mean_lift_N: 0.033496866716201515
    mean_lift_gf: 3.415729807447142
    mean_drag_N: 0.020545918134139238
    lift_to_drag: 1.630341681374798
    lift_coefficient: 1.322782396642388
    aero_power_W: 0.11578168226532722
    damping_power_W: 0.0019467143945546676
    input_power_W: 0.11772395073176128
    rotation_amplitude_deg: 68.12949782153308
    alpha_midstroke_deg: 24.733148617538973
    flip_phase_deg: -18.768502186712333
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.07460818557079221, 0.12784000713224064]
    - [0.07460818557079221, -0.12784000713224064]
    - [0.022138309702731014, 0.0]
    - [3.673518283233295e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.7765706068843084e-05}
  stable: true
  collocation_multipliers:
  - [0.07460818557079221, 0.12784000713224064]
  - [0.07460818557079221, -0.12784000713224064]
  - [0.022138309702731014, 0.0]
  - [3.673518283233295e-08, 0.0]
  arclength: 6.344024592980556
  newton_iterations: 3
- parameter: 10.18927201547937
  frequency_hz: 10.1892720155
  initial_state: [0.7800360298993931, -1.1275437142849922, 56.17015368526914, -7.750772861552847]
  metrics:
    stroke_amplitude_deg: 69.29450204701735
    mean_lift_N: 0.034603816482067666
    mean_lift_gf: 3.5286072697677255
    mean_drag_N: 0.02109964782629147
    lift_to_drag: 1.6400186755225918
    lift_coefficient: 1.3168997095657287
    aero_power_W: 0.1217370934428058
    damping_power_W: 0.002013516918176965
    input_power_W: 0.12374595126516763
    rotation_amplitude_deg: 68.21449750864866
    alpha_midstroke_deg: 24.732827645952458
    flip_phase_deg: -19.128143075008502
    flip_duration: 0.150625
    floquet_multipliers:
    - [0.08786519729309179, 0.12193008597568729]
    - [0.08786519729309179, -0.12193008597568729]
    - [0.028969759042587147, 0.0]
    - [2.877828081790237e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.765049092512975e-05}
  stable: true
  collocation_multipliers:
  - [0.08786519729309179, 0.12193008597568729]
  - [0.08786519729309179, -0.12193008597568729]
  - [0.028969759042587147, 0.0]
  - [2.877828081790237e-08, 0.0]
  arclength: 6.4495513968912785
  newton_iterations: 3
- parameter: 10.317203917672892
  frequency_hz: 10.3172039177
  initial_state: [0.7540915281947246, -1.1263483698133314, 58.79115255130229, -5.195699361451763]
  metrics:
    stroke_amplitude_deg: 70.06386115069874
    mean_lift_N: 0.03604365160627683
    mean_lift_gf: 3.6754295917848427
    mean_drag_N: 0.02180917573179653
    lift_to_drag: 1.6526828913450062
    lift_coefficient: 1.3086671207278031
    aero_power_W: 0.12968846429975972
    damping_power_W: 0.002104546125286647
    input_power_W: 0.13179501091911033
    rotation_amplitude_deg: 68.32075225573587
    alpha_midstroke_deg: 24.699739180031266
    flip_phase_deg: -19.601805316536755
    flip_duration: 0.14650000000000002
    floquet_multipliers:
    - [0.10285804280791289, 0.11549038125583802]
    - [0.10285804280791289, -0.11549038125583802]
    - [0.02472544514174577, 0.0]
    - [2.9172529529788617e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5178829987684664e-05}
  stable: true
  collocation_multipliers:
  - [0.10285804280791289, 0.11549038125583802]
  - [0.10285804280791289, -0.11549038125583802]
  - [0.02472544514174577, 0.0]
  - [2.9172529529788617e-08, 0.0]
  arclength: 6.586736241975217
  newton_iterations: 5
- parameter: 10.401782192809296
  frequency_hz: 10.4017821928
  initial_state: [0.7354255158960771, -1.1258446810789284, 60.496881373713855, -2.3202904258402124]
  metrics:
    stroke_amplitude_deg: 70.53459359068464
    mean_lift_N: 0.03699005765049568
    mean_lift_gf: 3.7719361505198696
    mean_drag_N: 0.02227805743035549
    lift_to_drag: 1.6603807475643726
    lift_coefficient: 1.3037001974908602
    aero_power_W: 0.1349894613106207
    damping_power_W: 0.0021641763423545035
    input_power_W: 0.13715748580677264
    rotation_amplitude_deg: 68.38959238320093
    alpha_midstroke_deg: 24.698981218406637
    flip_phase_deg: -19.862540150645298
    flip_duration: 0.144
    floquet_multipliers:
    - [0.11453515541473083, 0.11056365452726635]
    - [0.11453515541473083, -0.11056365452726635]
    - [0.0017363994828720347, 0.0]
    - [3.0452139545458533e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.805646206479178e-05}
  stable: true
  collocation_multipliers:
  - [0.11453515541473083, 0.11056365452726635]
  - [0.11453515541473083, -0.11056365452726635]
  - [0.0017363994828720347, 0.0]
  - [3.0452139545458533e-07, 0.0]
  arclength: 6.675906391279777
  newton_iterations: 5
- parameter: 10.459446266209449
  frequency_hz: 10.4594462662
  initial_state: [0.7225128223775443, -1.1260986777832365, 61.639403661292675, -2.2451319491015616]
  metrics:
    stroke_amplitude_deg: 70.72156443676019
    mean_lift_N: 0.037692323119956406
    mean_lift_gf: 3.8435472990222355
    mean_drag_N: 0.022691129734247313
    lift_to_drag: 1.6611038569431853
    lift_coefficient: 1.3069060607759515
    aero_power_W: 0.1381955062827218
    damping_power_W: 0.0021783658783654843
    input_power_W: 0.14037767109539123
    rotation_amplitude_deg: 68.40039631196926
    alpha_midstroke_deg: 24.711319124539582
    flip_phase_deg: -19.522977416353562
    flip_duration: 0.14625
    floquet_multipliers:
    - [0.17439045334843495, 0.14522918500000978]
    - [0.17439045334843495, -0.14522918500000978]
    - [0.16013352512392925, 0.0]
    - [5.965875271649537e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7062240556620453e-05}
  stable: true
  collocation_multipliers:
  - [0.17439045334843495, 0.14522918500000978]
  - [0.17439045334843495, -0.14522918500000978]
  - [0.16013352512392925, 0.0]
  - [5.965875271649537e-10, 0.0]
  arclength: 6.733866988327741
  newton_iterations: 7
- parameter: 10.492988925725323
  frequency_hz: 10.4929889257
  initial_state: [0.7146810042668098, -1.1261656726604667, 62.264614426535395, -1.675836792293613]
  metrics:
    stroke_amplitude_deg: 70.78503506148338
    mean_lift_N: 0.03807267299925253
    mean_lift_gf: 3.882332192874481
    mean_drag_N: 0.022920353156313456
    lift_to_drag: 1.661085793033051
    lift_coefficient: 1.309316400436968
    aero_power_W: 0.13994891998277584
    damping_power_W: 0.0021831253244269373
    input_power_W: 0.14213580575873058
    rotation_amplitude_deg: 68.40657859389202
    alpha_midstroke_deg: 24.661202711602407
    flip_phase_deg: -19.347181685045072
    flip_duration: 0.1485
    floquet_multipliers:
    - [0.07721754029419733, 0.15126477880835057]
    - [0.07721754029419733, -0.15126477880835057]
    - [0.060209161904484575, 0.0]
    - [4.6714298921037825e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6456750343332375e-05}
  stable: true
  collocation_multipliers:
  - [0.07721754029419733, 0.15126477880835057]
  - [0.07721754029419733, -0.15126477880835057]
  - [0.060209161904484575, 0.0]
  - [4.6714298921037825e-09, 0.0]
  arclength: 6.7686433465565194
  newton_iterations: 4
- parameter: 10.53661530146871
  frequency_hz: 10.5366153015
  initial_state: [0.7040877097434582, -1.126216578061492, 63.0695989108331, 0.3742123195322283]
  metrics:
    stroke_amplitude_deg: 70.91037516146083
    mean_lift_N: 0.038542782601586466
    mean_lift_gf: 3.930270031212133
    mean_drag_N: 0.023181828067601096
    lift_to_drag: 1.6626291286947221
    lift_coefficient: 1.3098869712305945
    aero_power_W: 0.1423964290994235
    damping_power_W: 0.002200027049028915
    input_power_W: 0.14460016860114447
    rotation_amplitude_deg: 68.42763304681652
    alpha_midstroke_deg: 24.693862856494693
    flip_phase_deg: -19.312324189450553
    flip_duration: 0.14975000000000002
    floquet_multipliers:
    - [0.07740789039883036, 0.12108585620178625]
    - [0.07740789039883036, -0.12108585620178625]
    - [0.018269372928645167, 0.0]
    - [2.9377936216029817e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5673916759431823e-05}
  stable: true
  collocation_multipliers:
  - [0.07740789039883036, 0.12108585620178625]
  - [0.07740789039883036, -0.12108585620178625]
  - [0.018269372928645167, 0.0]
  - [2.9377936216029817e-08, 0.0]
  arclength: 6.813852612253932
  newton_iterations: 4
- parameter: 10.59373594885568
  frequency_hz: 10.5937359489
  initial_state: [0.6897495465014637, -1.1267291179186834, 64.10878810305958, 4.086168106675107]
  metrics:
    stroke_amplitude_deg: 71.0869445343005
    mean_lift_N: 0.03914399651623194
    mean_lift_gf: 3.991576788835325
    mean_drag_N: 0.023506260558066427
    lift_to_drag: 1.6652583433905337
    lift_coefficient: 1.3094826604169427
    aero_power_W: 0.14567296676079372
    damping_power_W: 0.0022271470013049332
    input_power_W: 0.1479037654338355
    rotation_amplitude_deg: 68.4588683255565
    alpha_midstroke_deg: 24.714174390764647
    flip_phase_deg: -19.349522799064985
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.08763874786819459, 0.10776674123506566]
    - [0.08763874786819459, -0.10776674123506566]
    - [0.0013271879518973802, 0.0]
    - [5.249244756907339e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.4689511630233714e-05}
  stable: true
  collocation_multipliers:
  - [0.08763874786819459, 0.10776674123506566]
  - [0.08763874786819459, -0.10776674123506566]
  - [0.0013271879518973802, 0.0]
  - [5.249244756907339e-07, 0.0]
  arclength: 6.872624657660567
  newton_iterations: 3
- parameter: 10.66828559164742
  frequency_hz: 10.6682855916
  initial_state: [0.6703624560434939, -1.128743337664513, 65.43482823213542, 10.438934223892824]
  metrics:
    stroke_amplitude_deg: 71.31466678122682
    mean_lift_N: 0.03991187303658929
    mean_lift_gf: 4.069878402572671
    mean_drag_N: 0.02391419415315885
    lift_to_drag: 1.6689616543619676
    lift_coefficient: 1.308180584920112
    aero_power_W: 0.14998100038405468
    damping_power_W: 0.002266070245318313
    input_power_W: 0.1522522708265878
    rotation_amplitude_deg: 68.50307907394152
    alpha_midstroke_deg: 24.687789994018882
    flip_phase_deg: -19.451450639641294
    flip_duration: 0.151
    floquet_multipliers:
    - [0.0967386993358938, 0.09894291825571772]
    - [0.0967386993358938, -0.09894291825571772]
    - [0.0012448831504906221, 0.0]
    - [4.4096360471660305e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.415513730315966e-05}
  stable: true
  collocation_multipliers:
  - [0.0967386993358938, 0.09894291825571772]
  - [0.0967386993358938, -0.09894291825571772]
  - [0.0012448831504906221, 0.0]
  - [4.4096360471660305e-07, 0.0]
  arclength: 6.949028316689193
  newton_iterations: 5
- parameter: 10.716862482549605
  frequency_hz: 10.7168624825
  initial_state: [0.6571878684720764, -1.1312454834233108, 66.28229321400559, 15.547098956531833]
  metrics:
    stroke_amplitude_deg: 71.45329125184462
    mean_lift_N: 0.04040187564524785
    mean_lift_gf: 4.119844763017733
    mean_drag_N: 0.02417547530774123
    lift_to_drag: 1.6711926086644826
    lift_coefficient: 1.3071767271067853
    aero_power_W: 0.15280097024465877
    damping_power_W: 0.0022928521708211144
    input_power_W: 0.155092199855792
    rotation_amplitude_deg: 68.53230966890206
    alpha_midstroke_deg: 24.660896393595422
    flip_phase_deg: -19.53036664911208
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.10143167133109207, 0.09522109174325863]
    - [0.10143167133109207, -0.09522109174325863]
    - [0.0043198598648059175, 0.0]
    - [1.7391527025731887e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0461903882915898e-05}
  stable: true
  collocation_multipliers:
  - [0.10143167133109207, 0.09522109174325863]
  - [0.10143167133109207, -0.09522109174325863]
  - [0.0043198598648059175, 0.0]
  - [1.7391527025731887e-07, 0.0]
  arclength: 6.9986906950578005
  newton_iterations: 6
- parameter: 10.765023175758468
  frequency_hz: 10.7650231758
  initial_state: [0.644001064350497, -1.134670235974021, 67.11436472434262, 20.682381963784714]
  metrics:
    stroke_amplitude_deg: 71.5852644513073
    mean_lift_N: 0.04087953848577019
    mean_lift_gf: 4.1685528172995046
    mean_drag_N: 0.02442430066699443
    lift_to_drag: 1.6737240113086391
    lift_coefficient: 1.3059945050527175
    aero_power_W: 0.15556594448974131
    damping_power_W: 0.0023193296769067864
    input_power_W: 0.15788781407540337
    rotation_amplitude_deg: 68.5605657345508
    alpha_midstroke_deg: 24.634817825889133
    flip_phase_deg: -19.617450049583645
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.10552643226712928, 0.09089383282665295]
    - [0.10552643226712928, -0.09089383282665295]
    - [0.008461393245732128, 0.0]
    - [6.922136898793548e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6086794095783543e-05}
  stable: true
  collocation_multipliers:
  - [0.10552643226712928, 0.09089383282665295]
  - [0.10552643226712928, -0.09089383282665295]
  - [0.008461393245732128, 0.0]
  - [6.922136898793548e-08, 0.0]
  arclength: 7.048353073426408
  newton_iterations: 6
- parameter: 10.81229681430794
  frequency_hz: 10.8122968143
  initial_state: [0.630709509245127, -1.1388336524591505, 68.02501654987732, 20.82519793468778]
  metrics:
    stroke_amplitude_deg: 71.70512885108063
    mean_lift_N: 0.041340838240223485
    mean_lift_gf: 4.215592301165381
    mean_drag_N: 0.024666720293941034
    lift_to_drag: 1.675976284953382
    lift_coefficient: 1.3048346768222356
    aero_power_W: 0.1582708484721843
    damping_power_W: 0.0023457445771761366
    input_power_W: 0.16061899592794468
    rotation_amplitude_deg: 68.58999229625448
    alpha_midstroke_deg: 24.61086578628452
    flip_phase_deg: -19.703536862962657
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.10911051807425529, 0.08767998354854685]
    - [0.10911051807425529, -0.08767998354854685]
    - [0.012264212945882725, 0.0]
    - [6.39637091854726e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4960114588875312e-05}
  stable: true
  collocation_multipliers:
  - [0.10911051807425529, 0.08767998354854685]
  - [0.10911051807425529, -0.08767998354854685]
  - [0.012264212945882725, 0.0]
  - [6.39637091854726e-08, 0.0]
  arclength: 7.098015451795015
  newton_iterations: 4
- parameter: 10.873426152278073
  frequency_hz: 10.8734261523
  initial_state: [0.6130763672916519, -1.1427112006203362, 69.44079289725644, 6.917813403051727]
  metrics:
    stroke_amplitude_deg: 71.84627553318606
    mean_lift_N: 0.04192505695532219
    mean_lift_gf: 4.27516603073651
    mean_drag_N: 0.024973828590862068
    lift_to_drag: 1.6787596984894253
    lift_coefficient: 1.3033014993777077
    aero_power_W: 0.1617355130789128
    damping_power_W: 0.0023800446808176995
    input_power_W: 0.16411789132865112
    rotation_amplitude_deg: 68.62721407496232
    alpha_midstroke_deg: 24.65976437181038
    flip_phase_deg: -19.81639670005834
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.11321179319188565, 0.0830929126872633]
    - [0.11321179319188565, -0.0830929126872633]
    - [0.017517516713569183, 0.0]
    - [4.5337345672606415e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4218857564767948e-05}
  stable: true
  collocation_multipliers:
  - [0.11321179319188565, 0.0830929126872633]
  - [0.11321179319188565, -0.0830929126872633]
  - [0.017517516713569183, 0.0]
  - [4.5337345672606415e-08, 0.0]
  arclength: 7.162576543674204
  newton_iterations: 4
- parameter: 10.953544415073626
  frequency_hz: 10.9535444151
  initial_state: [0.5891436155901874, -1.1405398627984638, 71.3455417025273, -19.12252924533967]
  metrics:
    stroke_amplitude_deg: 72.0050006492884
    mean_lift_N: 0.04266898590378709
    mean_lift_gf: 4.351025671741838
    mean_drag_N: 0.025365970916547104
    lift_to_drag: 1.6821349375573333
    lift_coefficient: 1.301338348491356
    aero_power_W: 0.16620447379809056
    damping_power_W: 0.0024248745588415547
    input_power_W: 0.16863149639498698
    rotation_amplitude_deg: 68.67380465430834
    alpha_midstroke_deg: 24.600220585915626
    flip_phase_deg: -19.96107457576737
    flip_duration: 0.150875
    floquet_multipliers:
    - [0.1178168866335732, 0.07758949003885801]
    - [0.1178168866335732, -0.07758949003885801]
    - [0.020172506149430454, 0.0]
    - [3.8449104913300294e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2738059619871029e-05}
  stable: true
  collocation_multipliers:
  - [0.1178168866335732, 0.07758949003885801]
  - [0.1178168866335732, -0.07758949003885801]
  - [0.020172506149430454, 0.0]
  - [3.8449104913300294e-08, 0.0]
  arclength: 7.24650596311715
  newton_iterations: 4
- parameter: 11.060264513596945
  frequency_hz: 11.0602645136
  initial_state: [0.5560147928725683, -1.1301862877811928, 73.09549168749882, -19.211271121970903]
  metrics:
    stroke_amplitude_deg: 72.17079862370018
    mean_lift_N: 0.043619031572481565
    mean_lift_gf: 4.447903368885559
    mean_drag_N: 0.025869511608122252
    lift_to_drag: 1.686117319616753
    lift_coefficient: 1.2987768561735917
    aero_power_W: 0.172013012900628
    damping_power_W: 0.0024843856060676175
    input_power_W: 0.17449901052193506
    rotation_amplitude_deg: 68.73391518128712
    alpha_midstroke_deg: 24.596551274519435
    flip_phase_deg: -20.150770359799445
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.12329423009745531, 0.06987710414436608]
    - [0.12329423009745531, -0.06987710414436608]
    - [0.025858194470908057, 0.0]
    - [2.9471765175862812e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.23796206415168e-06}
  stable: true
  collocation_multipliers:
  - [0.12329423009745531, 0.06987710414436608]
  - [0.12329423009745531, -0.06987710414436608]
  - [0.025858194470908057, 0.0]
  - [2.9471765175862812e-08, 0.0]
  arclength: 7.355614208392979
  newton_iterations: 8
- parameter: 11.12412797721059
  frequency_hz: 11.1241279772
  initial_state: [0.5357178694050166, -1.1258374228783063, 73.95510338115614, -10.78806086035152]
  metrics:
    stroke_amplitude_deg: 72.23901185452958
    mean_lift_N: 0.04416348963585436
    mean_lift_gf: 4.503422640336339
    mean_drag_N: 0.026160330552803673
    lift_to_drag: 1.6881854587697953
    lift_coefficient: 1.2974792081030109
    aero_power_W: 0.17537483446964927
    damping_power_W: 0.0025187913033563286
    input_power_W: 0.1778931050976605
    rotation_amplitude_deg: 68.7687070372876
    alpha_midstroke_deg: 24.664177551586267
    flip_phase_deg: -20.247221905593218
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.1248355364859437, 0.06205484021798498]
    - [0.1248355364859437, -0.06205484021798498]
    - [0.030324464212431398, 0.0]
    - [6.537209458648247e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.926900088832959e-06}
  stable: true
  collocation_multipliers:
  - [0.1248355364859437, 0.06205484021798498]
  - [0.1248355364859437, -0.06205484021798498]
  - [0.030324464212431398, 0.0]
  - [6.537209458648247e-09, 0.0]
  arclength: 7.421079155558477
  newton_iterations: 6
- parameter: 11.18856664722824
  frequency_hz: 11.1885666472
  initial_state: [0.5148949750265427, -1.1241421301173162, 74.79140332931598, -0.8080041608437187]
  metrics:
    stroke_amplitude_deg: 72.28902890460319
    mean_lift_N: 0.044694209004630635
    mean_lift_gf: 4.557540954824597
    mean_drag_N: 0.02644591683933356
    lift_to_drag: 1.690023048781429
    lift_coefficient: 1.296194394487706
    aero_power_W: 0.17868764444065435
    damping_power_W: 0.002553290621588942
    input_power_W: 0.1812403330468576
    rotation_amplitude_deg: 68.8021971625272
    alpha_midstroke_deg: 24.666605124979593
    flip_phase_deg: -20.344285824821696
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.12872574143907634, 0.06046699650210131]
    - [0.12872574143907634, -0.06046699650210131]
    - [0.031075612908475807, 0.0]
    - [2.6227866685443177e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.321641356367559e-06}
  stable: true
  collocation_multipliers:
  - [0.12872574143907634, 0.06046699650210131]
  - [0.12872574143907634, -0.06046699650210131]
  - [0.031075612908475807, 0.0]
  - [2.6227866685443177e-08, 0.0]
  arclength: 7.4865441027239745
  newton_iterations: 2
- parameter: 11.272088442019504
  frequency_hz: 11.272088442
  initial_state: [0.4874126534656926, -1.1268368157265172, 75.8281617587323, 14.481955572093222]
  metrics:
    stroke_amplitude_deg: 72.32453063535691
    mean_lift_N: 0.045352019478447
    mean_lift_gf: 4.624618955346321
    mean_drag_N: 0.02680159088503246
    lift_to_drag: 1.692139085063572
    lift_coefficient: 1.2945808504951437
    aero_power_W: 0.18285181671212497
    damping_power_W: 0.002597554588138088
    input_power_W: 0.18544865966929266
    rotation_amplitude_deg: 68.84381905548756
    alpha_midstroke_deg: 24.59747333031604
    flip_phase_deg: -20.467438122646396
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.13191823682440454, 0.05418327116395644]
    - [0.13191823682440454, -0.05418327116395644]
    - [0.033317364992210295, 0.0]
    - [2.6245107799444987e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.837347606947506e-06}
  stable: true
  collocation_multipliers:
  - [0.13191823682440454, 0.05418327116395644]
  - [0.13191823682440454, -0.05418327116395644]
  - [0.033317364992210295, 0.0]
  - [2.6245107799444987e-08, 0.0]
  arclength: 7.571648534039122
  newton_iterations: 6
- parameter: 11.313788654862416
  frequency_hz: 11.3137886549
  initial_state: [0.47366506326391833, -1.1304340093435579, 76.33023133249824, 22.890113734576968]
  metrics:
    stroke_amplitude_deg: 72.33079327554678
    mean_lift_N: 0.04567045631905587
    mean_lift_gf: 4.6570904762641545
    mean_drag_N: 0.0269747510840541
    lift_to_drag: 1.693081659094663
    lift_coefficient: 1.2938542069728458
    aero_power_W: 0.1848558838696337
    damping_power_W: 0.00261867513499802
    input_power_W: 0.18748270017132163
    rotation_amplitude_deg: 68.86376788845313
    alpha_midstroke_deg: 24.63778158572067
    flip_phase_deg: -20.52121421437515
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.13234492436929363, 0.049363071445259685]
    - [0.13234492436929363, -0.049363071445259685]
    - [0.03379715286524503, 0.0]
    - [-4.100860435570324e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.342356218717325e-05}
  stable: true
  collocation_multipliers:
  - [0.13234492436929363, 0.049363071445259685]
  - [0.13234492436929363, -0.049363071445259685]
  - [0.03379715286524503, 0.0]
  - [-4.100860435570324e-09, 0.0]
  arclength: 7.614200749696695
  newton_iterations: 6
- parameter: 11.354197088232922
  frequency_hz: 11.3541970882
  initial_state: [0.4600429908788325, -1.1359552997749158, 76.80225858859858, 31.518034188746096]
  metrics:
    stroke_amplitude_deg: 72.31705440045344
    mean_lift_N: 0.045966461049695956
    mean_lift_gf: 4.6872745585593405
    mean_drag_N: 0.027144996429752776
    lift_to_drag: 1.693367732379348
    lift_coefficient: 1.2934788337259844
    aero_power_W: 0.1867475551064271
    damping_power_W: 0.00263865577389566
    input_power_W: 0.18938345527108266
    rotation_amplitude_deg: 68.88056242376895
    alpha_midstroke_deg: 24.675017461628222
    flip_phase_deg: -20.555597790289788
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.13425109905865873, 0.04744191563818705]
    - [0.13425109905865873, -0.04744191563818705]
    - [0.03397811929150398, 0.0]
    - [1.8963938146339553e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.455042224333724e-05}
  stable: true
  collocation_multipliers:
  - [0.13425109905865873, 0.04744191563818705]
  - [0.13425109905865873, -0.04744191563818705]
  - [0.03397811929150398, 0.0]
  - [1.8963938146339553e-08, 0.0]
  arclength: 7.6567529653542685
  newton_iterations: 7
- parameter: 11.37694227168271
  frequency_hz: 11.3769422717
  initial_state: [0.45238240408514435, -1.1394781031373562, 77.15196394326298, 32.15436883051671]
  metrics:
    stroke_amplitude_deg: 72.31109306259745
    mean_lift_N: 0.04613037801775157
    mean_lift_gf: 4.70398943755019
    mean_drag_N: 0.027235742084635407
    lift_to_drag: 1.6937441202960746
    lift_coefficient: 1.2931193871619249
    aero_power_W: 0.18780320256505403
    damping_power_W: 0.0026501705634800893
    input_power_W: 0.19045089106768912
    rotation_amplitude_deg: 68.88973072174736
    alpha_midstroke_deg: 24.654210597822274
    flip_phase_deg: -20.583708479345745
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.1351073398151818, 0.04607722137362319]
    - [0.1351073398151818, -0.04607722137362319]
    - [0.029457657890452144, 0.0]
    - [2.3103564499029143e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.3032550444332242e-05}
  stable: true
  collocation_multipliers:
  - [0.1351073398151818, 0.04607722137362319]
  - [0.1351073398151818, -0.04607722137362319]
  - [0.029457657890452144, 0.0]
  - [2.3103564499029143e-08, 0.0]
  arclength: 7.682284294748813
  newton_iterations: 3
- parameter: 11.40622448249101
  frequency_hz: 11.4062244825
  initial_state: [0.4424581927549098, -1.1436695971831001, 77.72627799878596, 25.869305907384444]
  metrics:
    stroke_amplitude_deg: 72.2991222213919
    mean_lift_N: 0.04633761914117178
    mean_lift_gf: 4.725122150904925
    mean_drag_N: 0.027351306824674897
    lift_to_drag: 1.694164722665772
    lift_coefficient: 1.2926960106722334
    aero_power_W: 0.18914013419662337
    damping_power_W: 0.002664792007169636
    input_power_W: 0.19180244797314605
    rotation_amplitude_deg: 68.90445130141066
    alpha_midstroke_deg: 24.669892674605887
    flip_phase_deg: -20.61720466827609
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.13613292489159518, 0.044054599702489705]
    - [0.13613292489159518, -0.044054599702489705]
    - [0.02484040933517985, 0.0]
    - [2.9572280597994794e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2920745658595579e-05}
  stable: true
  collocation_multipliers:
  - [0.13613292489159518, 0.044054599702489705]
  - [0.13613292489159518, -0.044054599702489705]
  - [0.02484040933517985, 0.0]
  - [2.9572280597994794e-08, 0.0]
  arclength: 7.71547502296172
  newton_iterations: 3
- parameter: 11.444065402791418
  frequency_hz: 11.4440654028
  initial_state: [0.4295081698939111, -1.146917533178998, 78.61628728737233, 7.8130630048831575]
  metrics:
    stroke_amplitude_deg: 72.27517115760789
    mean_lift_N: 0.04659953919988013
    mean_lift_gf: 4.751830563941828
    mean_drag_N: 0.027499683362416764
    lift_to_drag: 1.6945482093647206
    lift_coefficient: 1.2922759842881748
    aero_power_W: 0.19082506978812214
    damping_power_W: 0.002683090546447833
    input_power_W: 0.19350477645073402
    rotation_amplitude_deg: 68.92107304402923
    alpha_midstroke_deg: 24.65529539907019
    flip_phase_deg: -20.651545771193522
    flip_duration: 0.15150000000000002
    floquet_multipliers:
    - [0.13702410946422894, 0.040162398497008485]
    - [0.13702410946422894, -0.040162398497008485]
    - [0.0288796173979043, 0.0]
    - [2.1167864172512164e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.7487340095755727e-05}
  stable: true
  collocation_multipliers:
  - [0.13702410946422894, 0.040162398497008485]
  - [0.13702410946422894, -0.040162398497008485]
  - [0.0288796173979043, 0.0]
  - [2.1167864172512164e-08, 0.0]
  arclength: 7.7586229696385
  newton_iterations: 4
- parameter: 11.493777493899536
  frequency_hz: 11.4937774939
  initial_state: [0.4122453297687427, -1.1453198379597944, 79.79988211558046, -20.985526583232854]
  metrics:
    stroke_amplitude_deg: 72.23655518001603
    mean_lift_N: 0.046930895930271097
    mean_lift_gf: 4.78561954696773
    mean_drag_N: 0.02768686610181098
    lift_to_drag: 1.6950598799335175
    lift_coefficient: 1.2916111668529837
    aero_power_W: 0.1929901750313242
    damping_power_W: 0.002707417690112156
    input_power_W: 0.19569475156000196
    rotation_amplitude_deg: 68.93996392583648
    alpha_midstroke_deg: 24.618314447845286
    flip_phase_deg: -20.70471908889199
    flip_duration: 0.15175000000000002
    floquet_multipliers:
    - [0.13773507726312129, 0.03417919703943699]
    - [0.13773507726312129, -0.03417919703943699]
    - [0.034288777642478126, 0.0]
    - [5.224270693847785e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.4518332309644304e-05}
  stable: true
  collocation_multipliers:
  - [0.13773507726312129, 0.03417919703943699]
  - [0.13773507726312129, -0.03417919703943699]
  - [0.034288777642478126, 0.0]
  - [5.224270693847785e-09, 0.0]
  arclength: 7.814715300318314
  newton_iterations: 4
- parameter: 11.562153844888607
  frequency_hz: 11.5621538449
  initial_state: [0.38814966915991, -1.134679249128951, 80.85378772236855, -35.94904373208281]
  metrics:
    stroke_amplitude_deg: 72.1624030827236
    mean_lift_N: 0.04736527960065953
    mean_lift_gf: 4.829914354102526
    mean_drag_N: 0.0279363788541283
    lift_to_drag: 1.6954695470010825
    lift_coefficient: 1.2908423773110673
    aero_power_W: 0.19584535467570424
    damping_power_W: 0.0027399970816290803
    input_power_W: 0.19858242535448767
    rotation_amplitude_deg: 68.96837964731675
    alpha_midstroke_deg: 24.582841531804323
    flip_phase_deg: -20.767588313149943
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.14041161783922573, 0.02847127850074696]
    - [0.14041161783922573, -0.02847127850074696]
    - [0.027413801869281548, 0.0]
    - [2.7276720120779014e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.4736464419899994e-05}
  stable: true
  collocation_multipliers:
  - [0.14041161783922573, 0.02847127850074696]
  - [0.14041161783922573, -0.02847127850074696]
  - [0.027413801869281548, 0.0]
  - [2.7276720120779014e-08, 0.0]
  arclength: 7.887635330202071
  newton_iterations: 4
- parameter: 11.65098474360889
  frequency_hz: 11.6509847436
  initial_state: [0.35661300928715733, -1.1224794906229973, 81.51178487484495, -20.405011342265915]
  metrics:
    stroke_amplitude_deg: 72.03745005171211
    mean_lift_N: 0.04789163338617432
    mean_lift_gf: 4.883587502987699
    mean_drag_N: 0.028240858136005947
    lift_to_drag: 1.6958278376503875
    lift_coefficient: 1.2898235150108504
    aero_power_W: 0.19935517130711566
    damping_power_W: 0.0027816385113123023
    input_power_W: 0.20213813360093358
    rotation_amplitude_deg: 69.00217199449942
    alpha_midstroke_deg: 24.600878549502163
    flip_phase_deg: -20.848571228314004
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.1429122711432078, 0.01578048336977128]
    - [0.1429122711432078, -0.01578048336977128]
    - [0.023903335391562055, 0.0]
    - [3.683582765279209e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.548900408002803e-06}
  stable: true
  collocation_multipliers:
  - [0.1429122711432078, 0.01578048336977128]
  - [0.1429122711432078, -0.01578048336977128]
  - [0.023903335391562055, 0.0]
  - [3.683582765279209e-08, 0.0]
  arclength: 7.982431369050956
  newton_iterations: 7
- parameter: 11.705968595465523
  frequency_hz: 11.7059685955
  initial_state: [0.3370012771723657, -1.1185189219160199, 81.87667289896348, -8.666731338804857]
  metrics:
    stroke_amplitude_deg: 71.93911847891536
    mean_lift_N: 0.048193943801488816
    mean_lift_gf: 4.914414586172527
    mean_drag_N: 0.028421218483233167
    lift_to_drag: 1.6957029421493799
    lift_coefficient: 1.2893181760337584
    aero_power_W: 0.20139853706670238
    damping_power_W: 0.0028067903296096455
    input_power_W: 0.20420666028206466
    rotation_amplitude_deg: 69.0227431594181
    alpha_midstroke_deg: 24.606278507711473
    flip_phase_deg: -20.890842477226855
    flip_duration: 0.153
    floquet_multipliers:
    - [0.15405247973980835, 0.0]
    - [0.13468949654039683, 0.0]
    - [0.019736711515617768, 0.0]
    - [4.980014996449249e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.527141430121063e-06}
  stable: true
  collocation_multipliers:
  - [0.15405247973980835, 0.0]
  - [0.13468949654039683, 0.0]
  - [0.019736711515617768, 0.0]
  - [4.980014996449249e-08, 0.0]
  arclength: 8.039308992360287
  newton_iterations: 2
- parameter: 11.776946566543156
  frequency_hz: 11.7769465665
  initial_state: [0.31161655160857127, -1.118465762814063, 82.31032513116969, 8.75273135400593]
  metrics:
    stroke_amplitude_deg: 71.7901917817144
    mean_lift_N: 0.048556832731994036
    mean_lift_gf: 4.951418958767166
    mean_drag_N: 0.02864223312583468
    lift_to_drag: 1.6952879518390909
    lift_coefficient: 1.2887458675801147
    aero_power_W: 0.20388861337656608
    damping_power_W: 0.0028388727875443055
    input_power_W: 0.2067275888240012
    rotation_amplitude_deg: 69.04596625345685
    alpha_midstroke_deg: 24.59003557541077
    flip_phase_deg: -20.941242828061096
    flip_duration: 0.15325
    floquet_multipliers:
    - [0.16946486013378886, 0.0]
    - [0.12266228101270453, 0.0]
    - [0.013064146900827944, 0.0]
    - [6.277080992412722e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.965950185403079e-07}
  stable: true
  collocation_multipliers:
  - [0.16946486013378886, 0.0]
  - [0.12266228101270453, 0.0]
  - [0.013064146900827944, 0.0]
  - [6.277080992412722e-08, 0.0]
  arclength: 8.113249902662417
  newton_iterations: 6
- parameter: 11.84746675041546
  frequency_hz: 11.8474667504
  initial_state: [0.2863838232227984, -1.1249562231146413, 82.71315895067498, 28.47882056250439]
  metrics:
    stroke_amplitude_deg: 71.62658260669096
    mean_lift_N: 0.04888712682863728
    mean_lift_gf: 4.985099583306968
    mean_drag_N: 0.028844962281386513
    lift_to_drag: 1.6948237391242442
    lift_coefficient: 1.287975571741439
    aero_power_W: 0.20621452131831322
    damping_power_W: 0.002870806399407241
    input_power_W: 0.20909027511545392
    rotation_amplitude_deg: 69.06696144657295
    alpha_midstroke_deg: 24.573816517025953
    flip_phase_deg: -21.001778087863407
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.18097846601836237, 0.0]
    - [0.11623182969877441, 0.0]
    - [0.008052226682377307, 0.0]
    - [1.2640022609221745e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.366153916399411e-05}
  stable: true
  collocation_multipliers:
  - [0.18097846601836237, 0.0]
  - [0.11623182969877441, 0.0]
  - [0.008052226682377307, 0.0]
  - [1.2640022609221745e-07, 0.0]
  arclength: 8.187190812964548
  newton_iterations: 6
- parameter: 11.914262927103117
  frequency_hz: 11.9142629271
  initial_state: [0.2624073294778362, -1.138237255535662, 83.10459394342656, 47.556992945468274]
  metrics:
    stroke_amplitude_deg: 71.4511897078744
    mean_lift_N: 0.04916672095281305
    mean_lift_gf: 5.013610249454508
    mean_drag_N: 0.029022364372131723
    lift_to_drag: 1.6940977076293837
    lift_coefficient: 1.287154049464354
    aero_power_W: 0.20827098863109067
    damping_power_W: 0.0029016521353277076
    input_power_W: 0.21117523683177916
    rotation_amplitude_deg: 69.0921650831889
    alpha_midstroke_deg: 24.60833363580243
    flip_phase_deg: -21.067415802661237
    flip_duration: 0.15375000000000003
    floquet_multipliers:
    - [0.1867476440037725, 0.0]
    - [0.11167090515108886, 0.0]
    - [0.0005607740530212694, 0.0]
    - [1.755399154490818e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2293417541433502e-05}
  stable: true
  collocation_multipliers:
  - [0.1867476440037725, 0.0]
  - [0.11167090515108886, 0.0]
  - [0.0005607740530212694, 0.0]
  - [1.755399154490818e-06, 0.0]
  arclength: 8.26113172326668
  newton_iterations: 8
- parameter: 11.948825874454228
  frequency_hz: 11.9488258745
  initial_state: [0.24993892646906474, -1.1464390561391065, 83.62231738410867, 40.60859667172733]
  metrics:
    stroke_amplitude_deg: 71.35428503263621
    mean_lift_N: 0.04929794958688815
    mean_lift_gf: 5.026991846031841
    mean_drag_N: 0.029105907674546586
    lift_to_drag: 1.6937437628856258
    lift_coefficient: 1.2866216203907435
    aero_power_W: 0.2092805515503999
    damping_power_W: 0.0029180677863031644
    input_power_W: 0.2122007236205205
    rotation_amplitude_deg: 69.10295390123476
    alpha_midstroke_deg: 24.62039520292321
    flip_phase_deg: -21.10944408508747
    flip_duration: 0.15375000000000003
    floquet_multipliers:
    - [0.18717328794127414, 0.0]
    - [0.10833004567472351, 0.0]
    - [-1.023747006159046e-05, 2.324816154119205e-05]
    - [-1.023747006159046e-05, -2.324816154119205e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.916478047460083e-06}
  stable: true
  collocation_multipliers:
  - [0.18717328794127414, 0.0]
  - [0.10833004567472351, 0.0]
  - [-1.023747006159046e-05, 2.324816154119205e-05]
  - [-1.023747006159046e-05, -2.324816154119205e-05]
  arclength: 8.305496269447957
  newton_iterations: 4
- parameter: 11.993939581358793
  frequency_hz: 11.9939395814
  initial_state: [0.23349264436389874, -1.1524175994916883, 84.68361753144352, 5.986566883427438]
  metrics:
    stroke_amplitude_deg: 71.22278686158994
    mean_lift_N: 0.04945405427874107
    mean_lift_gf: 5.042910094552275
    mean_drag_N: 0.029204974867365455
    lift_to_drag: 1.6933434972410322
    lift_coefficient: 1.2857390448080375
    aero_power_W: 0.21054498190651413
    damping_power_W: 0.002940187111879297
    input_power_W: 0.21348842605446253
    rotation_amplitude_deg: 69.11920760091253
    alpha_midstroke_deg: 24.602847762750464
    flip_phase_deg: -21.178818249123548
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.20603763046508178, 0.0]
    - [0.10507797629459792, 0.0]
    - [0.0034852286215412767, 0.0]
    - [2.1336682780658084e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5256265312786395e-05}
  stable: true
  collocation_multipliers:
  - [0.20603763046508178, 0.0]
  - [0.10507797629459792, 0.0]
  - [0.0034852286215412767, 0.0]
  - [2.1336682780658084e-07, 0.0]
  arclength: 8.36317017948362
  newton_iterations: 4
- parameter: 12.052988201194882
  frequency_hz: 12.0529882012
  initial_state: [0.21146685905401644, -1.1451475489165541, 86.01008682743692, -46.3953576006224]
  metrics:
    stroke_amplitude_deg: 71.04373671493295
    mean_lift_N: 0.04962019634602625
    mean_lift_gf: 5.059851870519112
    mean_drag_N: 0.029307565373488997
    lift_to_drag: 1.6930848985126423
    lift_coefficient: 1.2838964395378758
    aero_power_W: 0.21212645274120964
    damping_power_W: 0.002972840538564217
    input_power_W: 0.2151013108801149
    rotation_amplitude_deg: 69.14196935613113
    alpha_midstroke_deg: 24.599018711472215
    flip_phase_deg: -21.32511622473196
    flip_duration: 0.152375
    floquet_multipliers:
    - [0.22603242437424861, 0.0]
    - [0.09567424786190026, 0.0]
    - [0.03909728513509193, 0.0]
    - [2.1074726230395983e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.379767760470215e-06}
  stable: true
  collocation_multipliers:
  - [0.22603242437424861, 0.0]
  - [0.09567424786190026, 0.0]
  - [0.03909728513509193, 0.0]
  - [2.1074726230395983e-08, 0.0]
  arclength: 8.43814626252998
  newton_iterations: 4
- parameter: 12.090342528833922
  frequency_hz: 12.0903425288
  initial_state: [0.19716364304712836, -1.1332799044447572, 86.27870667427155, -52.924024914485194]
  metrics:
    stroke_amplitude_deg: 70.93408474240928
    mean_lift_N: 0.049686315847235284
    mean_lift_gf: 5.0665941832567984
    mean_drag_N: 0.02933765484171592
    lift_to_drag: 1.693602168111444
    lift_coefficient: 1.2816286823379914
    aero_power_W: 0.2131187563199741
    damping_power_W: 0.002998891751313703
    input_power_W: 0.2161184707627571
    rotation_amplitude_deg: 69.16069553161678
    alpha_midstroke_deg: 24.642850938327157
    flip_phase_deg: -21.50745256991625
    flip_duration: 0.151
    floquet_multipliers:
    - [0.28578527940903203, 0.0]
    - [0.09998336767004755, 0.027250908460658328]
    - [0.09998336767004755, -0.027250908460658328]
    - [7.801849690526229e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.8066689366469374e-06}
  stable: true
  collocation_multipliers:
  - [0.28578527940903203, 0.0]
  - [0.09998336767004755, 0.027250908460658328]
  - [0.09998336767004755, -0.027250908460658328]
  - [7.801849690526229e-09, 0.0]
  arclength: 8.486880716510113
  newton_iterations: 7
- parameter: 12.110439665725206
  frequency_hz: 12.1104396657
  initial_state: [0.18880086777143587, -1.1246022759610725, 86.20269222182516, -46.22987230327669]
  metrics:
    stroke_amplitude_deg: 70.89450884896758
    mean_lift_N: 0.049647217231108993
    mean_lift_gf: 5.062607233979901
    mean_drag_N: 0.029279540396257853
    lift_to_drag: 1.6956282974118775
    lift_coefficient: 1.2777987683355203
    aero_power_W: 0.21375490788720147
    damping_power_W: 0.003025869557278908
    input_power_W: 0.21678122072553604
    rotation_amplitude_deg: 69.18696205551555
    alpha_midstroke_deg: 24.649080894655242
    flip_phase_deg: -21.826736420647745
    flip_duration: 0.14875
    floquet_multipliers:
    - [0.8515819144457595, 0.0]
    - [0.15522674744665924, 0.0]
    - [0.10482388670340645, 0.0]
    - [1.4662135520062056e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.044831439642683e-06}
  stable: true
  collocation_multipliers:
  - [0.8515819144457595, 0.0]
  - [0.15522674744665924, 0.0]
  - [0.10482388670340645, 0.0]
  - [1.4662135520062056e-08, 0.0]
  arclength: 8.516121388898194
  newton_iterations: 5
- parameter: 12.112322930709837
  frequency_hz: 12.1123229307
  initial_state: [0.18756999138851804, -1.122017829394935, 86.14623435234105, -43.87668139900874]
  metrics:
    stroke_amplitude_deg: 70.90567000806615
    mean_lift_N: 0.0495919476797894
    mean_lift_gf: 5.05697130822344
    mean_drag_N: 0.02922100260213272
    lift_to_drag: 1.697133680011715
    lift_coefficient: 1.2755777160631399
    aero_power_W: 0.21389734563928622
    damping_power_W: 0.003037181450414232
    input_power_W: 0.21693705043270195
    rotation_amplitude_deg: 69.19870990751923
    alpha_midstroke_deg: 24.61352098137841
    flip_phase_deg: -22.01674250616942
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [1.601960191138735, 0.0]
    - [0.1707735182366206, 0.0]
    - [0.1011976250916424, 0.0]
    - [8.181589088185601e-10, 0.0]
    stable: false
    periodicity_residual: 0.006948468949310315
  verification: {status: verified, energy_balance_error: 1.1631682999567284e-05}
  stable: false
  collocation_multipliers:
  - [1.765534397793429, 0.0]
  - [0.16808394562975423, 0.0]
  - [0.10264724178461164, 0.0]
  - [1.188276897314369e-10, 0.0]
  arclength: 8.52562460742432
  newton_iterations: 3
- parameter: 12.10344602660173
  frequency_hz: 12.1034460266
  initial_state: [0.19024804276807541, -1.121639439546319, 86.07547593781396, -43.505255726689505]
  metrics:
    stroke_amplitude_deg: 70.95473163733308
    mean_lift_N: 0.0494905204962416
    mean_lift_gf: 5.046628613873402
    mean_drag_N: 0.029126388358295844
    lift_to_drag: 1.699164341539297
    lift_coefficient: 1.2730744236595564
    aero_power_W: 0.21380639638399118
    damping_power_W: 0.0030455492747521336
    input_power_W: 0.216854126366361
    rotation_amplitude_deg: 69.209731769437
    alpha_midstroke_deg: 24.636254123065257
    flip_phase_deg: -22.240551895122035
    flip_duration: 0.14625
    floquet_multipliers:
    - [2.1652599692853904, 0.0]
    - [0.1717173369375781, 0.0]
    - [0.09396667079410176, 0.0]
    - [2.2424705290583355e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0056103862213826e-05}
  stable: false
  collocation_multipliers:
  - [2.1652599692853904, 0.0]
  - [0.1717173369375781, 0.0]
  - [0.09396667079410176, 0.0]
  - [2.2424705290583355e-10, 0.0]
  arclength: 8.537978791508284
  newton_iterations: 5
- parameter: 12.100951547356239
  frequency_hz: 12.1009515474
  initial_state: [0.19098503040550996, -1.1213501336217608, 86.04698853999459, -43.22258546576988]
  metrics:
    stroke_amplitude_deg: 70.96677955171506
    mean_lift_N: 0.04945335388018941
    mean_lift_gf: 5.042838673776408
    mean_drag_N: 0.029092582800288876
    lift_to_drag: 1.6998612402230016
    lift_coefficient: 1.2722108128216447
    aero_power_W: 0.21377755703631296
    damping_power_W: 0.0030484857441066817
    input_power_W: 0.21682779989555562
    rotation_amplitude_deg: 69.21308669239149
    alpha_midstroke_deg: 24.671725550498795
    flip_phase_deg: -22.323452446189773
    flip_duration: 0.14575000000000002
    floquet_multipliers:
    - [1.409439352833221, 0.0]
    - [0.17196746432618024, 0.0]
    - [0.08610507411494966, 0.0]
    - [4.633681882943503e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.103735484206656e-06}
  stable: false
  collocation_multipliers:
  - [1.409439352833221, 0.0]
  - [0.17196746432618024, 0.0]
  - [0.08610507411494966, 0.0]
  - [4.633681882943503e-10, 0.0]
  arclength: 8.541993901335571
  newton_iterations: 4
- parameter: 12.100990465570698
  frequency_hz: 12.1009904656
  initial_state: [0.19081166003314315, -1.1203769507702335, 86.0071185954, -42.296372841548816]
  metrics:
    stroke_amplitude_deg: 70.9611611042358
    mean_lift_N: 0.04941897069263193
    mean_lift_gf: 5.039332564395785
    mean_drag_N: 0.029065094266664412
    lift_to_drag: 1.7002859250765259
    lift_coefficient: 1.2715194363662692
    aero_power_W: 0.21377650523214808
    damping_power_W: 0.0030515957403818702
    input_power_W: 0.2168258406197622
    rotation_amplitude_deg: 69.21666928870613
    alpha_midstroke_deg: 24.673764423018103
    flip_phase_deg: -22.402803105355794
    flip_duration: 0.14550000000000002
    floquet_multipliers:
    - [0.3863349266187687, 0.0]
    - [0.16962675691846474, 0.0]
    - [0.0515811882807316, 0.0]
    - [6.937706638596706e-09, 0.0]
    stable: true
    periodicity_residual: 0.002486206627761617
  verification: {status: verified, energy_balance_error: -1.0424738865477333e-05}
  stable: true
  collocation_multipliers:
  - [0.3420302044452518, 0.0]
  - [0.16863212265089625, 0.0]
  - [0.04475352533001209, 0.0]
  - [1.569637125307421e-08, 0.0]
  arclength: 8.54460372272331
  newton_iterations: 7
- parameter: 12.102382883014789
  frequency_hz: 12.102382883
  initial_state: [0.19029674448980524, -1.119995463187651, 86.00358445333941, -41.91471157032949]
  metrics:
    stroke_amplitude_deg: 70.95511768952689
    mean_lift_N: 0.049419223941070275
    mean_lift_gf: 5.039358388549634
    mean_drag_N: 0.029064998309282806
    lift_to_drag: 1.7003002517047014
    lift_coefficient: 1.2714499400763368
    aero_power_W: 0.21380502750749592
    damping_power_W: 0.003052376217448171
    input_power_W: 0.21685515409118086
    rotation_amplitude_deg: 69.21679849231278
    alpha_midstroke_deg: 24.61714671598285
    flip_phase_deg: -22.41170123684961
    flip_duration: 0.14550000000000002
    floquet_multipliers:
    - [0.30353324093567646, 0.0]
    - [0.1669767975006383, 0.0]
    - [0.03632679953477041, 0.0]
    - [2.0056691051900144e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0373900369816271e-05}
  stable: true
  collocation_multipliers:
  - [0.30353324093567646, 0.0]
  - [0.1669767975006383, 0.0]
  - [0.03632679953477041, 0.0]
  - [2.0056691051900144e-08, 0.0]
  arclength: 8.546169615555952
  newton_iterations: 2
- parameter: 12.104217615836353
  frequency_hz: 12.1042176158
  initial_state: [0.1896227293134864, -1.1195209239546127, 85.99975260931676, -41.43286798405102]
  metrics:
    stroke_amplitude_deg: 70.9471425749636
    mean_lift_N: 0.049420390882320996
    mean_lift_gf: 5.03947738344093
    mean_drag_N: 0.02906565221340731
    lift_to_drag: 1.700302147684975
    lift_coefficient: 1.2713803170610871
    aero_power_W: 0.2138420233087541
    damping_power_W: 0.0030533065245809134
    input_power_W: 0.21689309411826402
    rotation_amplitude_deg: 69.21862328486087
    alpha_midstroke_deg: 24.66803577965355
    flip_phase_deg: -22.42114284647116
    flip_duration: 0.14550000000000002
    floquet_multipliers:
    - [0.2707436075592986, 0.0]
    - [0.16466222231664943, 0.0]
    - [0.02660933839058996, 0.0]
    - [2.9428689233606593e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0307912661220949e-05}
  stable: true
  collocation_multipliers:
  - [0.2707436075592986, 0.0]
  - [0.16466222231664943, 0.0]
  - [0.02660933839058996, 0.0]
  - [2.9428689233606593e-08, 0.0]
  arclength: 8.548205276238386
  newton_iterations: 2
- parameter: 12.106627106154752
  frequency_hz: 12.1066271062
  initial_state: [0.18874272250438148, -1.1189315399909643, 85.9956415334416, -40.82295513744939]
  metrics:
    stroke_amplitude_deg: 70.93658136772294
    mean_lift_N: 0.0494228547861065
    mean_lift_gf: 5.0397286317046595
    mean_drag_N: 0.02906738749559334
    lift_to_drag: 1.7002854072661013
    lift_coefficient: 1.2713161303635658
    aero_power_W: 0.21388987715255883
    damping_power_W: 0.0030544175331448254
    input_power_W: 0.21694207719756906
    rotation_amplitude_deg: 69.21916228099532
    alpha_midstroke_deg: 24.635063819100832
    flip_phase_deg: -22.43097564916517
    flip_duration: 0.14575000000000002
    floquet_multipliers:
    - [0.24474194485648426, 0.0]
    - [0.16153515519330808, 0.0]
    - [0.016499529591614763, 0.0]
    - [5.073872701091194e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0221567725578916e-05}
  stable: true
  collocation_multipliers:
  - [0.24474194485648426, 0.0]
  - [0.16153515519330808, 0.0]
  - [0.016499529591614763, 0.0]
  - [5.073872701091194e-08, 0.0]
  arclength: 8.550851635125552
  newton_iterations: 2
- parameter: 12.109783593589771
  frequency_hz: 12.1097835936
  initial_state: [0.18759579006541244, -1.1182008474421752, 85.99128114434653, -40.048225309674784]
  metrics:
    stroke_amplitude_deg: 70.92275249828995
    mean_lift_N: 0.049427114880050804
    mean_lift_gf: 5.040163040391041
    mean_drag_N: 0.029070638368845186
    lift_to_drag: 1.7002418128189962
    lift_coefficient: 1.2712585984052402
    aero_power_W: 0.213951680574243
    damping_power_W: 0.003055749255281003
    input_power_W: 0.21700523643448108
    rotation_amplitude_deg: 69.21840874616323
    alpha_midstroke_deg: 24.618986280045632
    flip_phase_deg: -22.440926968038664
    flip_duration: 0.14550000000000002
    floquet_multipliers:
    - [0.22597266699964208, 0.0]
    - [0.15753269089847327, 0.0]
    - [0.007563399610723016, 0.0]
    - [1.1426924577947846e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0107567351613547e-05}
  stable: true
  collocation_multipliers:
  - [0.22597266699964208, 0.0]
  - [0.15753269089847327, 0.0]
  - [0.007563399610723016, 0.0]
  - [1.1426924577947846e-07, 0.0]
  arclength: 8.554291901678868
  newton_iterations: 2
- parameter: 12.113909487508414
  frequency_hz: 12.1139094875
  initial_state: [0.18610327571952875, -1.117297100714375, 85.98666659214666, -39.059430993620516]
  metrics:
    stroke_amplitude_deg: 70.90457630696245
    mean_lift_N: 0.04943378574162513
    mean_lift_gf: 5.040843278961228
    mean_drag_N: 0.02907594886853966
    lift_to_drag: 1.7001607055071128
    lift_coefficient: 1.2712157377932987
    aero_power_W: 0.21403129001500507
    damping_power_W: 0.0030573535222878593
    input_power_W: 0.21708648229691987
    rotation_amplitude_deg: 69.21919797424366
    alpha_midstroke_deg: 24.624342847509546
    flip_phase_deg: -22.45074733615181
    flip_duration: 0.14550000000000002
    floquet_multipliers:
    - [0.21341117615654404, 0.0]
    - [0.15290259052386002, 0.0]
    - [0.0015849367038851048, 0.0]
    - [5.620364876480586e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.955665365170359e-06}
  stable: true
  collocation_multipliers:
  - [0.21341117615654404, 0.0]
  - [0.15290259052386002, 0.0]
  - [0.0015849367038851048, 0.0]
  - [5.620364876480586e-07, 0.0]
  arclength: 8.558764248198178
  newton_iterations: 2
- parameter: 12.11929324518658
  frequency_hz: 12.1192932452
  initial_state: [0.18416303100614817, -1.1161840054996552, 85.9817738888233, -37.79097933307295]
  metrics:
    stroke_amplitude_deg: 70.8807345465287
    mean_lift_N: 0.049443649521952314
    mean_lift_gf: 5.041849104633316
    mean_drag_N: 0.029084022205843028
    lift_to_drag: 1.7000279112707803
    lift_coefficient: 1.271194728638764
    aero_power_W: 0.2141335487068197
    damping_power_W: 0.003059296782363216
    input_power_W: 0.21719072753227067
    rotation_amplitude_deg: 69.2223614495668
    alpha_midstroke_deg: 24.65745676821755
    flip_phase_deg: -22.460068222838633
    flip_duration: 0.146
    floquet_multipliers:
    - [0.20565843808944112, 0.0]
    - [0.147544503926865, 0.0]
    - [1.6072278872282347e-05, 2.634967667611437e-05]
    - [1.6072278872282347e-05, -2.634967667611437e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.7515991419205e-06}
  stable: true
  collocation_multipliers:
  - [0.20565843808944112, 0.0]
  - [0.147544503926865, 0.0]
  - [1.6072278872282347e-05, 2.634967667611437e-05]
  - [1.6072278872282347e-05, -2.634967667611437e-05]
  arclength: 8.56457829867328
  newton_iterations: 2
- parameter: 12.126310600075682
  frequency_hz: 12.1263106001
  initial_state: [0.18164196607413569, -1.1148220164523115, 85.97655965637864, -36.15383163209066]
  metrics:
    stroke_amplitude_deg: 70.84950161477245
    mean_lift_N: 0.049457673746533794
    mean_lift_gf: 5.043279177551335
    mean_drag_N: 0.029095747589715358
    lift_to_drag: 1.6998248144005719
    lift_coefficient: 1.271204089859627
    aero_power_W: 0.2142647556519956
    damping_power_W: 0.0030616693942322215
    input_power_W: 0.2173243658327059
    rotation_amplitude_deg: 69.22386165036772
    alpha_midstroke_deg: 24.629212748195357
    flip_phase_deg: -22.468394348026358
    flip_duration: 0.146
    floquet_multipliers:
    - [0.20007893268552338, 0.0]
    - [0.14366599243877612, 0.0]
    - [0.003499712431094663, 0.0]
    - [2.652704790129782e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.475299808344529e-06}
  stable: true
  collocation_multipliers:
  - [0.20007893268552338, 0.0]
  - [0.14366599243877612, 0.0]
  - [0.003499712431094663, 0.0]
  - [2.652704790129782e-07, 0.0]
  arclength: 8.572136564290915
  newton_iterations: 2
- parameter: 12.135443755472629
  frequency_hz: 12.1354437555
  initial_state: [0.17837267707267287, -1.1131736932091694, 85.97066614667786, -34.02682878834776]
  metrics:
    stroke_amplitude_deg: 70.80855232796961
    mean_lift_N: 0.04947699032448589
    mean_lift_gf: 5.045248920323035
    mean_drag_N: 0.029112198936264804
    lift_to_drag: 1.6995277626676577
    lift_coefficient: 1.2712562192415873
    aero_power_W: 0.21443180001972637
    damping_power_W: 0.0030645754606492817
    input_power_W: 0.21749439646340946
    rotation_amplitude_deg: 69.2258087018583
    alpha_midstroke_deg: 24.647084495406773
    flip_phase_deg: -22.475098925436015
    flip_duration: 0.14625
    floquet_multipliers:
    - [0.19901673499869366, 0.0]
    - [0.13996843816129337, 0.0]
    - [0.011667272578485564, 0.0]
    - [7.793897234995668e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.099163005441346e-06}
  stable: true
  collocation_multipliers:
  - [0.19901673499869366, 0.0]
  - [0.13996843816129337, 0.0]
  - [0.011667272578485564, 0.0]
  - [7.793897234995668e-08, 0.0]
  arclength: 8.58196230959384
  newton_iterations: 2
- parameter: 12.147319847449793
  frequency_hz: 12.1473198474
  initial_state: [0.17413403577363323, -1.1112139500901577, 85.96368464078925, -31.24343762899681]
  metrics:
    stroke_amplitude_deg: 70.75473024314584
    mean_lift_N: 0.049502963113327816
    mean_lift_gf: 5.047897407710871
    mean_drag_N: 0.029134750159593437
    lift_to_drag: 1.699103745258223
    lift_coefficient: 1.2713697491991376
    aero_power_W: 0.21464349857310216
    damping_power_W: 0.0030681586001335684
    input_power_W: 0.21770978804515687
    rotation_amplitude_deg: 69.22761139454606
    alpha_midstroke_deg: 24.627774915379245
    flip_phase_deg: -22.4793085093433
    flip_duration: 0.146625
    floquet_multipliers:
    - [0.19721071272257465, 0.0]
    - [0.13700756021921529, 0.0]
    - [0.02326921713918385, 0.0]
    - [4.328634139739646e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.585411320505088e-06}
  stable: true
  collocation_multipliers:
  - [0.19721071272257465, 0.0]
  - [0.13700756021921529, 0.0]
  - [0.02326921713918385, 0.0]
  - [4.328634139739646e-08, 0.0]
  arclength: 8.59473577848764
  newton_iterations: 2
- parameter: 12.162749403233958
  frequency_hz: 12.1627494032
  initial_state: [0.16858621476772703, -1.1089835305037996, 85.96078766304316, -27.565875478402276]
  metrics:
    stroke_amplitude_deg: 70.68861171229169
    mean_lift_N: 0.04953853745076369
    mean_lift_gf: 5.0515249805758025
    mean_drag_N: 0.029161228833549466
    lift_to_drag: 1.6987808618603377
    lift_coefficient: 1.2714325607046226
    aero_power_W: 0.21492434891647166
    damping_power_W: 0.0030732357202744357
    input_power_W: 0.21800080574161507
    rotation_amplitude_deg: 69.23110969327128
    alpha_midstroke_deg: 24.68447516444804
    flip_phase_deg: -22.486542922205818
    flip_duration: 0.14700000000000002
    floquet_multipliers:
    - [0.1944352505620066, 0.0]
    - [0.13503662789244722, 0.0]
    - [0.03355814555623396, 0.0]
    - [2.4491059780348243e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4775655796361365e-05}
  stable: true
  collocation_multipliers:
  - [0.1944352505620066, 0.0]
  - [0.13503662789244722, 0.0]
  - [0.03355814555623396, 0.0]
  - [2.4491059780348243e-08, 0.0]
  arclength: 8.611341288049582
  newton_iterations: 5
- parameter: 12.182800775488694
  frequency_hz: 12.1828007755
  initial_state: [0.16148060360938152, -1.10649290902956, 85.94808029044331, -22.6600477745608]
  metrics:
    stroke_amplitude_deg: 70.59517478402323
    mean_lift_N: 0.04958235381486315
    mean_lift_gf: 5.055993006262399
    mean_drag_N: 0.02920127942513758
    lift_to_drag: 1.6979514182580904
    lift_coefficient: 1.2717313900357488
    aero_power_W: 0.21525611803315672
    damping_power_W: 0.0030787388730288898
    input_power_W: 0.2183381503074382
    rotation_amplitude_deg: 69.23368076726939
    alpha_midstroke_deg: 24.648279895901272
    flip_phase_deg: -22.482823627306225
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [0.195816841379829, 0.0]
    - [0.13274100381420634, 0.0]
    - [0.048766486615542004, 0.0]
    - [2.3840765647057292e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5083947756925786e-05}
  stable: true
  collocation_multipliers:
  - [0.195816841379829, 0.0]
  - [0.13274100381420634, 0.0]
  - [0.048766486615542004, 0.0]
  - [2.3840765647057292e-08, 0.0]
  arclength: 8.632928450480106
  newton_iterations: 2
- parameter: 12.208799309873674
  frequency_hz: 12.2087993099
  initial_state: [0.1523063137273364, -1.1040251692793404, 85.9295050581754, -16.07697845108064]
  metrics:
    stroke_amplitude_deg: 70.47175377199207
    mean_lift_N: 0.049637690586038646
    mean_lift_gf: 5.061635786536549
    mean_drag_N: 0.029253598377752748
    lift_to_drag: 1.6968063191770597
    lift_coefficient: 1.2721785537774384
    aero_power_W: 0.21566313581762656
    damping_power_W: 0.003085559819646422
    input_power_W: 0.2187520966983594
    rotation_amplitude_deg: 69.23591084043642
    alpha_midstroke_deg: 24.64415379828811
    flip_phase_deg: -22.471660486470228
    flip_duration: 0.14825
    floquet_multipliers:
    - [0.1948523810013721, 0.0]
    - [0.13051660598917242, 0.0]
    - [0.06332415058624924, 0.0]
    - [1.509719851288282e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.554755880176754e-05}
  stable: true
  collocation_multipliers:
  - [0.1948523810013721, 0.0]
  - [0.13051660598917242, 0.0]
  - [0.06332415058624924, 0.0]
  - [1.509719851288282e-08, 0.0]
  arclength: 8.660991761639789
  newton_iterations: 2
- parameter: 12.242462471557676
  frequency_hz: 12.2424624716
  initial_state: [0.14048862262921086, -1.102114896900891, 85.90076829765086, -7.145070919525185]
  metrics:
    stroke_amplitude_deg: 70.30834860437774
    mean_lift_N: 0.04970552686171752
    mean_lift_gf: 5.068553161550327
    mean_drag_N: 0.0293207718516784
    lift_to_drag: 1.695232550942285
    lift_coefficient: 1.2728167887640887
    aero_power_W: 0.2161524724486232
    damping_power_W: 0.003094016569433173
    input_power_W: 0.21925004805970613
    rotation_amplitude_deg: 69.23994255412964
    alpha_midstroke_deg: 24.70968591140782
    flip_phase_deg: -22.45046108541043
    flip_duration: 0.149375
    floquet_multipliers:
    - [0.19736923379136373, 0.0]
    - [0.12870451204338249, 0.0]
    - [0.07509722274260297, 0.0]
    - [2.1638198082749483e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6232797580884573e-05}
  stable: true
  collocation_multipliers:
  - [0.19736923379136373, 0.0]
  - [0.12870451204338249, 0.0]
  - [0.07509722274260297, 0.0]
  - [2.1638198082749483e-08, 0.0]
  arclength: 8.697474066147375
  newton_iterations: 2
- parameter: 12.285992668010945
  frequency_hz: 12.285992668
  initial_state: [0.1253223038874414, -1.1018647581282301, 85.85638585225641, 5.093318622179704]
  metrics:
    stroke_amplitude_deg: 70.09172588217011
    mean_lift_N: 0.04978558599403704
    mean_lift_gf: 5.076716921072643
    mean_drag_N: 0.029405388550670448
    lift_to_drag: 1.693076964728695
    lift_coefficient: 1.2736854368565336
    aero_power_W: 0.21672513423756065
    damping_power_W: 0.003104515086084349
    input_power_W: 0.21983343727364965
    rotation_amplitude_deg: 69.24119045390414
    alpha_midstroke_deg: 24.700980357400084
    flip_phase_deg: -22.41617510392724
    flip_duration: 0.150625
    floquet_multipliers:
    - [0.19129795207768585, 0.0]
    - [0.1260295304109253, 0.0]
    - [0.08557407826705046, 0.0]
    - [2.0081544760408576e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7231000213746062e-05}
  stable: true
  collocation_multipliers:
  - [0.19129795207768585, 0.0]
  - [0.1260295304109253, 0.0]
  - [0.08557407826705046, 0.0]
  - [2.0081544760408576e-10, 0.0]
  arclength: 8.744901062007237
  newton_iterations: 2
- parameter: 12.342123440365057
  frequency_hz: 12.3421234404
  initial_state: [0.10595869844737925, -1.1054786723021428, 85.78795997872577, 22.02120082356211]
  metrics:
    stroke_amplitude_deg: 69.80269457941952
    mean_lift_N: 0.04987620168969883
    mean_lift_gf: 5.085957150474304
    mean_drag_N: 0.02951246365697519
    lift_to_drag: 1.6900046796977835
    lift_coefficient: 1.2749166600665316
    aero_power_W: 0.21735887217835323
    damping_power_W: 0.003117100614159089
    input_power_W: 0.22048014242094569
    rotation_amplitude_deg: 69.24582371207768
    alpha_midstroke_deg: 24.66452101537056
    flip_phase_deg: -22.359163853962006
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.19882100152218712, 0.0]
    - [0.12600453075472273, 0.0]
    - [0.08563462674031176, 0.0]
    - [1.6494148888917482e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8911582637704585e-05}
  stable: true
  collocation_multipliers:
  - [0.19882100152218712, 0.0]
  - [0.12600453075472273, 0.0]
  - [0.08563462674031176, 0.0]
  - [1.6494148888917482e-08, 0.0]
  arclength: 8.806556156625058
  newton_iterations: 4
- parameter: 12.414615446458093
  frequency_hz: 12.4146154465
  initial_state: [0.08113392764134497, -1.1170671339877596, 85.6591624000233, 46.30001841032867]
  metrics:
    stroke_amplitude_deg: 69.40561073787663
    mean_lift_N: 0.04996181064302135
    mean_lift_gf: 5.094686834242208
    mean_drag_N: 0.02963841781059444
    lift_to_drag: 1.6857111254151422
    lift_coefficient: 1.276718163414808
    aero_power_W: 0.21798384595346543
    damping_power_W: 0.0031326838287809404
    input_power_W: 0.22111332829214347
    rotation_amplitude_deg: 69.24819798742568
    alpha_midstroke_deg: 24.72293538339941
    flip_phase_deg: -22.27059757296798
    flip_duration: 0.1555
    floquet_multipliers:
    - [0.20212158263416624, 0.0]
    - [0.12403696481116423, 0.0]
    - [0.08074625560251672, 0.0]
    - [2.083561483718986e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.44789557808277e-05}
  stable: true
  collocation_multipliers:
  - [0.20212158263416624, 0.0]
  - [0.12403696481116423, 0.0]
  - [0.08074625560251672, 0.0]
  - [2.083561483718986e-08, 0.0]
  arclength: 8.886707779628225
  newton_iterations: 4
- parameter: 12.461232562292315
  frequency_hz: 12.4612325623
  initial_state: [0.0653341559876475, -1.1290395173853154, 85.5761014353334, 63.06131888435097]
  metrics:
    stroke_amplitude_deg: 69.1483863340346
    mean_lift_N: 0.05000239254696415
    mean_lift_gf: 5.098825036782606
    mean_drag_N: 0.029710607383230652
    lift_to_drag: 1.682981162316683
    lift_coefficient: 1.277665754136148
    aero_power_W: 0.21830382563448028
    damping_power_W: 0.0031430189528455434
    input_power_W: 0.22144744998938728
    rotation_amplitude_deg: 69.24890242948392
    alpha_midstroke_deg: 24.69639566376546
    flip_phase_deg: -22.22108970770667
    flip_duration: 0.15687500000000001
    floquet_multipliers:
    - [0.20621712259463607, 0.0]
    - [0.12283560265575615, 0.0]
    - [0.04890365254744907, 0.0]
    - [5.869680389365406e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.733840744112598e-06}
  stable: true
  collocation_multipliers:
  - [0.20621712259463607, 0.0]
  - [0.12283560265575615, 0.0]
  - [0.04890365254744907, 0.0]
  - [5.869680389365406e-08, 0.0]
  arclength: 8.938806334580283
  newton_iterations: 5
- parameter: 12.516680252037252
  frequency_hz: 12.516680252
  initial_state: [0.04667301956111266, -1.147396708092288, 85.75557918574977, 68.6300680200452]
  metrics:
    stroke_amplitude_deg: 68.83036697774845
    mean_lift_N: 0.05003126758667452
    mean_lift_gf: 5.101769471396911
    mean_drag_N: 0.029785797485341044
    lift_to_drag: 1.679702133585552
    lift_coefficient: 1.2788381728339173
    aero_power_W: 0.21857574845593541
    damping_power_W: 0.0031553239798879497
    input_power_W: 0.22172888942584337
    rotation_amplitude_deg: 69.25138405187444
    alpha_midstroke_deg: 24.689933372642646
    flip_phase_deg: -22.158167494141814
    flip_duration: 0.15862500000000002
    floquet_multipliers:
    - [0.19374505077690268, 0.0]
    - [0.1491088316618632, 0.0]
    - [0.11588277125327542, 0.0]
    - [1.0173542063117603e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.845401677897039e-06}
  stable: true
  collocation_multipliers:
  - [0.19374505077690268, 0.0]
  - [0.1491088316618632, 0.0]
  - [0.11588277125327542, 0.0]
  - [1.0173542063117603e-08, 0.0]
  arclength: 9.00653445601796
  newton_iterations: 7
- parameter: 12.546244126590922
  frequency_hz: 12.5462441266
  initial_state: [0.03669641688443196, -1.155618157850675, 86.25346929943876, 47.561283439831854]
  metrics:
    stroke_amplitude_deg: 68.66446244143525
    mean_lift_N: 0.05003707142794444
    mean_lift_gf: 5.10236129850096
    mean_drag_N: 0.02981698432710272
    lift_to_drag: 1.6781399110996709
    lift_coefficient: 1.27912485526867
    aero_power_W: 0.218697568665907
    damping_power_W: 0.0031629105064510353
    input_power_W: 0.22186529304777036
    rotation_amplitude_deg: 69.25352034771342
    alpha_midstroke_deg: 24.70541500847627
    flip_phase_deg: -22.14382524898212
    flip_duration: 0.15937500000000002
    floquet_multipliers:
    - [0.2108497653657908, 0.0]
    - [0.12014352431354389, 0.0]
    - [0.04001585787703742, 0.0]
    - [7.074063937009013e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.169728913519318e-05}
  stable: true
  collocation_multipliers:
  - [0.2108497653657908, 0.0]
  - [0.12014352431354389, 0.0]
  - [0.04001585787703742, 0.0]
  - [7.074063937009013e-08, 0.0]
  arclength: 9.047171328880566
  newton_iterations: 4
- parameter: 12.579803072783408
  frequency_hz: 12.5798030728
  initial_state: [0.02533178794169424, -1.160238264065065, 87.01302953504725, 7.763338158608195]
  metrics:
    stroke_amplitude_deg: 68.46345390266868
    mean_lift_N: 0.05003668076058425
    mean_lift_gf: 5.102321461516853
    mean_drag_N: 0.02985540409078471
    lift_to_drag: 1.675967292501955
    lift_coefficient: 1.279781324886344
    aero_power_W: 0.21876826153994355
    damping_power_W: 0.0031705270574482448
    input_power_W: 0.22194123204235303
    rotation_amplitude_deg: 69.25108834331934
    alpha_midstroke_deg: 24.693435732593418
    flip_phase_deg: -22.10731481082004
    flip_duration: 0.16025
    floquet_multipliers:
    - [0.2140562533744666, 0.0]
    - [0.1182066857006826, 0.0]
    - [0.018621112492047995, 0.0]
    - [1.3724331661892972e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1009423254716725e-05}
  stable: true
  collocation_multipliers:
  - [0.2140562533744666, 0.0]
  - [0.1182066857006826, 0.0]
  - [0.018621112492047995, 0.0]
  - [1.3724331661892972e-07, 0.0]
  arclength: 9.099999263601953
  newton_iterations: 3
- parameter: 12.625616551742965
  frequency_hz: 12.6256165517
  initial_state: [0.009684997749912464, -1.1552263542116519, 87.99777482240425, -51.58360901952398]
  metrics:
    stroke_amplitude_deg: 68.18713428919436
    mean_lift_N: 0.050021826808848265
    mean_lift_gf: 5.100806779975656
    mean_drag_N: 0.029898313768697667
    lift_to_drag: 1.6730651499556843
    lift_coefficient: 1.2804483100306945
    aero_power_W: 0.21881178444463167
    damping_power_W: 0.0031818362324862732
    input_power_W: 0.2219937334269088
    rotation_amplitude_deg: 69.25238760783861
    alpha_midstroke_deg: 24.692121001345406
    flip_phase_deg: -22.07037367619173
    flip_duration: 0.16125
    floquet_multipliers:
    - [0.21730875561293816, 0.0]
    - [0.11585281316440627, 0.0]
    - [0.007358966928867144, 0.0]
    - [2.904606876070227e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.078962776325287e-07}
  stable: true
  collocation_multipliers:
  - [0.21730875561293816, 0.0]
  - [0.11585281316440627, 0.0]
  - [0.007358966928867144, 0.0]
  - [2.904606876070227e-07, 0.0]
  arclength: 9.168675578739757
  newton_iterations: 4
- parameter: 12.693245245364194
  frequency_hz: 12.6932452454
  initial_state: [-0.013596398896600472, -1.1302339081504431, 88.24192656821845, -81.33443240000769]
  metrics:
    stroke_amplitude_deg: 67.77368625417141
    mean_lift_N: 0.049964985399314564
    mean_lift_gf: 5.095010569288652
    mean_drag_N: 0.02993838640614138
    lift_to_drag: 1.6689271332627684
    lift_coefficient: 1.2808868825573472
    aero_power_W: 0.21875585209978549
    damping_power_W: 0.0032008143324056063
    input_power_W: 0.2219561249437859
    rotation_amplitude_deg: 69.25595948902499
    alpha_midstroke_deg: 24.686913162811333
    flip_phase_deg: -22.049835536099042
    flip_duration: 0.16175
    floquet_multipliers:
    - [0.22621140307649368, 0.0]
    - [0.11234533247910135, 0.0]
    - [0.01320442859489579, 0.0]
    - [1.714914446198806e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.439619115453764e-06}
  stable: true
  collocation_multipliers:
  - [0.22621140307649368, 0.0]
  - [0.11234533247910135, 0.0]
  - [0.01320442859489579, 0.0]
  - [1.714914446198806e-07, 0.0]
  arclength: 9.257954788418902
  newton_iterations: 8
- parameter: 12.735640575140652
  frequency_hz: 12.7356405751
  initial_state: [-0.02816533191794963, -1.1135364872541231, 87.87718335429985, -73.6236387712305]
  metrics:
    stroke_amplitude_deg: 67.50911126857955
    mean_lift_N: 0.04990319892076226
    mean_lift_gf: 5.0887101018963925
    mean_drag_N: 0.029945455070757666
    lift_to_drag: 1.6664698800818603
    lift_coefficient: 1.2807801490659032
    aero_power_W: 0.2186398778541644
    damping_power_W: 0.0032148099462148104
    input_power_W: 0.22185414743193776
    rotation_amplitude_deg: 69.2594058645791
    alpha_midstroke_deg: 24.682439338418263
    flip_phase_deg: -22.065215643714854
    flip_duration: 0.16175
    floquet_multipliers:
    - [0.2331203973945773, 0.0]
    - [0.10704227004805734, 0.0]
    - [0.0028925563506200787, 0.0]
    - [-3.7563259169804856e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.435692312669763e-06}
  stable: true
  collocation_multipliers:
  - [0.2331203973945773, 0.0]
  - [0.10704227004805734, 0.0]
  - [0.0028925563506200787, 0.0]
  - [-3.7563259169804856e-09, 0.0]
  arclength: 9.311522314226389
  newton_iterations: 6
- parameter: 12.782392146935658
  frequency_hz: 12.7823921469
  initial_state: [-0.0442093762217875, -1.0963327263882563, 87.44233317898039, -63.428441017572936]
  metrics:
    stroke_amplitude_deg: 67.21744173439184
    mean_lift_N: 0.04980256517974362
    mean_lift_gf: 5.07844831616746
    mean_drag_N: 0.029927587141509858
    lift_to_drag: 1.664102252689358
    lift_coefficient: 1.2799000348931073
    aero_power_W: 0.2184583556588439
    damping_power_W: 0.003233841673964247
    input_power_W: 0.22169252066945805
    rotation_amplitude_deg: 69.26527493423916
    alpha_midstroke_deg: 24.678510075680578
    flip_phase_deg: -22.13725386626165
    flip_duration: 0.16100000000000003
    floquet_multipliers:
    - [0.2585687188112559, 0.0]
    - [0.09817979844629442, 0.0]
    - [0.0036593401630156475, 0.0]
    - [7.566662412449711e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4584914679844187e-06}
  stable: true
  collocation_multipliers:
  - [0.2585687188112559, 0.0]
  - [0.09817979844629442, 0.0]
  - [0.0036593401630156475, 0.0]
  - [7.566662412449711e-07, 0.0]
  arclength: 9.365089840033876
  newton_iterations: 3
- parameter: 12.839398604109656
  frequency_hz: 12.8393986041
  initial_state: [-0.0643110452675251, -1.0760586665238736, 86.80836423634904, -46.20216203417447]
  metrics:
    stroke_amplitude_deg: 66.87056120732457
    mean_lift_N: 0.04955849507695246
    mean_lift_gf: 5.053560092075526
    mean_drag_N: 0.02980187428747829
    lift_to_drag: 1.662932156511217
    lift_coefficient: 1.2754733276342232
    aero_power_W: 0.21819944966359764
    damping_power_W: 0.003273652434864744
    input_power_W: 0.221473382071769
    rotation_amplitude_deg: 69.28674191372748
    alpha_midstroke_deg: 24.7688502703949
    flip_phase_deg: -22.48965105446992
    flip_duration: 0.1575
    floquet_multipliers:
    - [0.442877667787918, 0.0]
    - [0.09497589149011083, 0.056060007486585184]
    - [0.09497589149011083, -0.056060007486585184]
    - [1.271649023373926e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.264139753508022e-06}
  stable: true
  collocation_multipliers:
  - [0.442877667787918, 0.0]
  - [0.09497589149011083, 0.056060007486585184]
  - [0.09497589149011083, -0.056060007486585184]
  - [1.271649023373926e-08, 0.0]
  arclength: 9.43472762358361
  newton_iterations: 8
- parameter: 12.846339502468712
  frequency_hz: 12.8463395025
  initial_state: [-0.0677989419851114, -1.070350343446712, 86.60916185324352, -39.316252432711465]
  metrics:
    stroke_amplitude_deg: 66.85074916114421
    mean_lift_N: 0.04937702544792186
    mean_lift_gf: 5.035055339786966
    mean_drag_N: 0.029642101198155094
    lift_to_drag: 1.665773459102658
    lift_coefficient: 1.2701825650664436
    aero_power_W: 0.21826533026139627
    damping_power_W: 0.0033012286063319103
    input_power_W: 0.22156704101018512
    rotation_amplitude_deg: 69.31266854261034
    alpha_midstroke_deg: 24.754566410271924
    flip_phase_deg: -22.92192638575685
    flip_duration: 0.15425
    floquet_multipliers:
    - [1.513898639134122, 0.0]
    - [0.13352728149487414, 0.03968241103491599]
    - [0.13352728149487414, -0.03968241103491599]
    - [2.6970452538705924e-09, 0.0]
    stable: false
    periodicity_residual: 0.0032751752909054134
  verification: {status: verified, energy_balance_error: 2.176056757996377e-06}
  stable: false
  collocation_multipliers:
  - [1.4095077156359954, 0.0]
  - [0.13314275288703464, 0.04106146087557241]
  - [0.13314275288703464, -0.04106146087557241]
  - [6.467963779740904e-10, 0.0]
  arclength: 9.45561895864853
  newton_iterations: 6
- parameter: 12.831331480671489
  frequency_hz: 12.8313314807
  initial_state: [-0.06399772703666644, -1.0691405443791315, 86.59272574772807, -37.70278020177409]
  metrics:
    stroke_amplitude_deg: 66.96999991575215
    mean_lift_N: 0.049223032177485804
    mean_lift_gf: 5.019352396331652
    mean_drag_N: 0.029467942981344048
    lift_to_drag: 1.6703925417749235
    lift_coefficient: 1.264669044358823
    aero_power_W: 0.21848654362934875
    damping_power_W: 0.003322012924693633
    input_power_W: 0.22180911026175126
    rotation_amplitude_deg: 69.33723350274919
    alpha_midstroke_deg: 24.70965520784295
    flip_phase_deg: -23.390262080588755
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [3.506723768274206, 0.0]
    - [0.15486024138202412, 0.0]
    - [0.12928523614613985, 0.0]
    - [5.1000450323684737e-11, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.4963253683851262e-06}
  stable: false
  collocation_multipliers:
  - [3.506723768274206, 0.0]
  - [0.15486024138202412, 0.0]
  - [0.12928523614613985, 0.0]
  - [5.1000450323684737e-11, 0.0]
  arclength: 9.476510293713451
  newton_iterations: 5
- parameter: 12.82620128851183
  frequency_hz: 12.8262012885
  initial_state: [-0.0625582823461021, -1.0690635618523656, 86.59598556071782, -37.613436156622505]
  metrics:
    stroke_amplitude_deg: 67.00639056819661
    mean_lift_N: 0.0491836799659343
    mean_lift_gf: 5.015339587518092
    mean_drag_N: 0.02942183717064826
    lift_to_drag: 1.671672631476623
    lift_coefficient: 1.2632957634227449
    aero_power_W: 0.21854339186264876
    damping_power_W: 0.0033264968339891273
    input_power_W: 0.22187045267823574
    rotation_amplitude_deg: 69.34458600344009
    alpha_midstroke_deg: 24.716628966306203
    flip_phase_deg: -23.51243781918413
    flip_duration: 0.15075
    floquet_multipliers:
    - [2.9722518895696624, 0.0]
    - [0.16768581441991554, 0.0]
    - [0.11373096181793713, 0.0]
    - [1.8392676242416847e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5419409887365733e-06}
  stable: false
  collocation_multipliers:
  - [2.9722518895696624, 0.0]
  - [0.16768581441991554, 0.0]
  - [0.11373096181793713, 0.0]
  - [1.8392676242416847e-09, 0.0]
  arclength: 9.48329997760955
  newton_iterations: 3
- parameter: 12.823192028038093
  frequency_hz: 12.823192028
  initial_state: [-0.06171248113098332, -1.068846726177755, 86.5888702133021, -37.312592480598155]
  metrics:
    stroke_amplitude_deg: 67.02608651880462
    mean_lift_N: 0.049150888744973156
    mean_lift_gf: 5.011995813552351
    mean_drag_N: 0.029386525387528745
    lift_to_drag: 1.6725655073815615
    lift_coefficient: 1.26230391425208
    aero_power_W: 0.21857240086128263
    damping_power_W: 0.0033297708626328047
    input_power_W: 0.22190274915377606
    rotation_amplitude_deg: 69.34807370561633
    alpha_midstroke_deg: 24.742900612287354
    flip_phase_deg: -23.605263618712453
    flip_duration: 0.15025
    floquet_multipliers:
    - [1.6557987945453239, 0.0]
    - [0.18032824324537497, 0.0]
    - [0.09756865090071466, 0.0]
    - [9.035804006332829e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6021753350349133e-06}
  stable: false
  collocation_multipliers:
  - [1.6557987945453239, 0.0]
  - [0.18032824324537497, 0.0]
  - [0.09756865090071466, 0.0]
  - [9.035804006332829e-10, 0.0]
  arclength: 9.487713272142013
  newton_iterations: 4
- parameter: 12.822690018715686
  frequency_hz: 12.8226900187
  initial_state: [-0.06158275289213754, -1.0686298377146346, 86.5787615352888, -37.000611380717004]
  metrics:
    stroke_amplitude_deg: 67.02836737538928
    mean_lift_N: 0.04913560861243992
    mean_lift_gf: 5.010437673664291
    mean_drag_N: 0.029372068613699856
    lift_to_drag: 1.6728685084686838
    lift_coefficient: 1.261924409844143
    aero_power_W: 0.21857545675721438
    damping_power_W: 0.0033311127832260385
    input_power_W: 0.22190715704342073
    rotation_amplitude_deg: 69.3509492897699
    alpha_midstroke_deg: 24.770569754515527
    flip_phase_deg: -23.64314610382509
    flip_duration: 0.15025
    floquet_multipliers:
    - [1.073686909475341, 0.0]
    - [0.18567561046844958, 0.0]
    - [0.08520334201171335, 0.0]
    - [1.6235343916100293e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6475170433719095e-06}
  stable: false
  collocation_multipliers:
  - [1.073686909475341, 0.0]
  - [0.18567561046844958, 0.0]
  - [0.08520334201171335, 0.0]
  - [1.6235343916100293e-09, 0.0]
  arclength: 9.489147592865065
  newton_iterations: 3
- parameter: 12.823436908466878
  frequency_hz: 12.8234369085
  initial_state: [-0.061837150386459955, -1.068135910354858, 86.55316244580189, -36.27281448540754]
  metrics:
    stroke_amplitude_deg: 67.02028831292
    mean_lift_N: 0.04911392231594308
    mean_lift_gf: 5.008226286850563
    mean_drag_N: 0.02935479407480622
    lift_to_drag: 1.673114183352257
    lift_coefficient: 1.2615246115323486
    aero_power_W: 0.2185621527817166
    damping_power_W: 0.0033327590938015484
    input_power_W: 0.22189552010831312
    rotation_amplitude_deg: 69.35205654792095
    alpha_midstroke_deg: 24.743029665671273
    flip_phase_deg: -23.68785161493557
    flip_duration: 0.15025
    floquet_multipliers:
    - [0.409484943235087, 0.0]
    - [0.20867373400011432, 0.0]
    - [0.046531204374473945, 0.0]
    - [2.1181666445359167e-08, 0.0]
    stable: true
    periodicity_residual: 0.00036854539952709713
  verification: {status: verified, energy_balance_error: 2.7410773984354476e-06}
  stable: true
  collocation_multipliers:
  - [0.5011151037639295, 0.0]
  - [0.20195431752902415, 0.0]
  - [0.05648211409882524, 0.0]
  - [1.0654389169864947e-08, 0.0]
  arclength: 9.491012209805032
  newton_iterations: 3
- parameter: 12.825232099469012
  frequency_hz: 12.8252320995
  initial_state: [-0.062395420683215984, -1.0676333231383033, 86.52563489857313, -35.50990412010423]
  metrics:
    stroke_amplitude_deg: 67.0049387554307
    mean_lift_N: 0.0490987183995398
    mean_lift_gf: 5.006675918844845
    mean_drag_N: 0.029345454907180313
    lift_to_drag: 1.673128549372946
    lift_coefficient: 1.2613587709910763
    aero_power_W: 0.21853817287251723
    damping_power_W: 0.0033337173963901446
    input_power_W: 0.2218725187356456
    rotation_amplitude_deg: 69.35245213505821
    alpha_midstroke_deg: 24.718544552749165
    flip_phase_deg: -23.711687069604142
    flip_duration: 0.15000000000000002
    floquet_multipliers:
    - [0.26283524188770757, 0.0]
    - [0.245432842847648, 0.0]
    - [0.028274341910783228, 0.0]
    - [3.5397968268461554e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8325578210391134e-06}
  stable: true
  collocation_multipliers:
  - [0.26283524188770757, 0.0]
  - [0.245432842847648, 0.0]
  - [0.028274341910783228, 0.0]
  - [3.5397968268461554e-08, 0.0]
  arclength: 9.493436211826987
  newton_iterations: 2
- parameter: 12.827802169848546
  frequency_hz: 12.8278021698
  initial_state: [-0.06318313318733547, -1.0670736941135115, 86.4937737048869, -34.63463755350083]
  metrics:
    stroke_amplitude_deg: 66.983928485605
    mean_lift_N: 0.04908517127599494
    mean_lift_gf: 5.005294496693054
    mean_drag_N: 0.029339242486704276
    lift_to_drag: 1.673021084243704
    lift_coefficient: 1.2612963692813923
    aero_power_W: 0.21850552994081937
    damping_power_W: 0.003334429125665978
    input_power_W: 0.22184060998475577
    rotation_amplitude_deg: 69.35413694220928
    alpha_midstroke_deg: 24.79585525740989
    flip_phase_deg: -23.727131868561983
    flip_duration: 0.15025
    floquet_multipliers:
    - [0.21293037612820953, 0.05925048684923982]
    - [0.21293037612820953, -0.05925048684923982]
    - [0.007607499509975095, 0.0]
    - [2.1350137869208105e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9341709368142585e-06}
  stable: true
  collocation_multipliers:
  - [0.21293037612820953, 0.05925048684923982]
  - [0.21293037612820953, -0.05925048684923982]
  - [0.007607499509975095, 0.0]
  - [2.1350137869208105e-07, 0.0]
  arclength: 9.49658741445553
  newton_iterations: 2
- parameter: 12.83126336273495
  frequency_hz: 12.8312633627
  initial_state: [-0.06423727007040189, -1.066421701613245, 86.45524289211689, -33.578795222284036]
  metrics:
    stroke_amplitude_deg: 66.95614564082123
    mean_lift_N: 0.04907166884248989
    mean_lift_gf: 5.003917631657078
    mean_drag_N: 0.02933501988215731
    lift_to_drag: 1.6728016220755033
    lift_coefficient: 1.2613153187231088
    aero_power_W: 0.21846239972927847
    damping_power_W: 0.003335009278070512
    input_power_W: 0.22179808645538318
    rotation_amplitude_deg: 69.3541699720164
    alpha_midstroke_deg: 24.796477182543953
    flip_phase_deg: -23.737118215112368
    flip_duration: 0.1505
    floquet_multipliers:
    - [0.1938770227257064, 0.06033001628606298]
    - [0.1938770227257064, -0.06033001628606298]
    - [-4.300025541032556e-05, 1.1392595478930458e-05]
    - [-4.300025541032556e-05, -1.1392595478930458e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.054345711557644e-06}
  stable: true
  collocation_multipliers:
  - [0.1938770227257064, 0.06033001628606298]
  - [0.1938770227257064, -0.06033001628606298]
  - [-4.300025541032556e-05, 1.1392595478930458e-05]
  - [-4.300025541032556e-05, -1.1392595478930458e-05]
  arclength: 9.500683977872635
  newton_iterations: 2
- parameter: 12.835839106898973
  frequency_hz: 12.8358391069
  initial_state: [-0.06562445723708943, -1.0656487778294395, 86.40763451314977, -32.271731289972394]
  metrics:
    stroke_amplitude_deg: 66.91987721258302
    mean_lift_N: 0.04905735231019906
    mean_lift_gf: 5.00245775164802
    mean_drag_N: 0.02933254303953419
    lift_to_drag: 1.6724547968473076
    lift_coefficient: 1.261414665590039
    aero_power_W: 0.21840581214201674
    damping_power_W: 0.0033354956835250056
    input_power_W: 0.22174201763222895
    rotation_amplitude_deg: 69.35394452874438
    alpha_midstroke_deg: 24.7264015265602
    flip_phase_deg: -23.74215180897232
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.1835502577730451, 0.05808336554973888]
    - [0.1835502577730451, -0.05808336554973888]
    - [0.005214003542151005, 0.0]
    - [4.450595554001502e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.201047301664388e-06}
  stable: true
  collocation_multipliers:
  - [0.1835502577730451, 0.05808336554973888]
  - [0.1835502577730451, -0.05808336554973888]
  - [0.005214003542151005, 0.0]
  - [4.450595554001502e-07, 0.0]
  arclength: 9.506009510314872
  newton_iterations: 2
- parameter: 12.841839243096652
  frequency_hz: 12.8418392431
  initial_state: [-0.06743886914760716, -1.0647265175303937, 86.34773812367958, -30.62452498804296]
  metrics:
    stroke_amplitude_deg: 66.87257432520667
    mean_lift_N: 0.04904138249820552
    mean_lift_gf: 5.000829284027218
    mean_drag_N: 0.029331803983501752
    lift_to_drag: 1.6719524829018293
    lift_coefficient: 1.2616088694045648
    aero_power_W: 0.21833122203388158
    damping_power_W: 0.0033359020777940125
    input_power_W: 0.2216678742841699
    rotation_amplitude_deg: 69.35347439190441
    alpha_midstroke_deg: 24.776932392296462
    flip_phase_deg: -23.741869204895618
    flip_duration: 0.151
    floquet_multipliers:
    - [0.17849272957079754, 0.05467201272367376]
    - [0.17849272957079754, -0.05467201272367376]
    - [0.019605965354299548, 0.0]
    - [1.3308726624239104e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.3842183795165135e-06}
  stable: true
  collocation_multipliers:
  - [0.17849272957079754, 0.05467201272367376]
  - [0.17849272957079754, -0.05467201272367376]
  - [0.019605965354299548, 0.0]
  - [1.3308726624239104e-07, 0.0]
  arclength: 9.512932702489781
  newton_iterations: 2
- parameter: 12.849677980175805
  frequency_hz: 12.8496779802
  initial_state: [-0.0698017254084304, -1.0636323154751932, 86.27176153678745, -28.52398079488933]
  metrics:
    stroke_amplitude_deg: 66.81109240263078
    mean_lift_N: 0.049022963485431045
    mean_lift_gf: 4.9989510674319
    mean_drag_N: 0.02933306123127273
    lift_to_drag: 1.6712528944359344
    lift_coefficient: 1.2619161500220688
    aero_power_W: 0.21823301830019326
    damping_power_W: 0.0033362275921745487
    input_power_W: 0.22157004710203468
    rotation_amplitude_deg: 69.35084562024095
    alpha_midstroke_deg: 24.772763148562152
    flip_phase_deg: -23.735351910985056
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.17321993081061404, 0.05364249046755134]
    - [0.17321993081061404, -0.05364249046755134]
    - [0.03925144093141526, 0.0]
    - [5.5764692214806984e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.616055858402048e-06}
  stable: true
  collocation_multipliers:
  - [0.17321993081061404, 0.05364249046755134]
  - [0.17321993081061404, -0.05364249046755134]
  - [0.03925144093141526, 0.0]
  - [5.5764692214806984e-08, 0.0]
  arclength: 9.521932852317162
  newton_iterations: 2
- parameter: 12.859899763811644
  frequency_hz: 12.8598997638
  initial_state: [-0.0728694144294503, -1.0623565320514043, 86.17507199407771, -25.821663053566606]
  metrics:
    stroke_amplitude_deg: 66.73133238214486
    mean_lift_N: 0.04900110517808231
    mean_lift_gf: 4.996722140392724
    mean_drag_N: 0.029336713716750763
    lift_to_drag: 1.6702997360642857
    lift_coefficient: 1.2623613436540788
    aero_power_W: 0.21810405220514914
    damping_power_W: 0.0033364705136745836
    input_power_W: 0.22144138903392802
    rotation_amplitude_deg: 69.3486003484339
    alpha_midstroke_deg: 24.72529615390189
    flip_phase_deg: -23.7213166494083
    flip_duration: 0.15175000000000002
    floquet_multipliers:
    - [0.1693864202880071, 0.05327861117205256]
    - [0.1693864202880071, -0.05327861117205256]
    - [0.059949430787642484, 0.0]
    - [1.9271357400544178e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.912164334188042e-06}
  stable: true
  collocation_multipliers:
  - [0.1693864202880071, 0.05327861117205256]
  - [0.1693864202880071, -0.05327861117205256]
  - [0.059949430787642484, 0.0]
  - [1.9271357400544178e-08, 0.0]
  arclength: 9.533633047092758
  newton_iterations: 2
- parameter: 12.8731914492972
  frequency_hz: 12.8731914493
  initial_state: [-0.07684142641800834, -1.0609126568853398, 86.05048982620114, -22.31301895949427]
  metrics:
    stroke_amplitude_deg: 66.62739205126115
    mean_lift_N: 0.04897404155054837
    mean_lift_gf: 4.993962418414888
    mean_drag_N: 0.029343014741277297
    lift_to_drag: 1.6690187420195712
    lift_coefficient: 1.262991511459343
    aero_power_W: 0.2179310516459856
    damping_power_W: 0.0033366059452132643
    input_power_W: 0.22126860787740166
    rotation_amplitude_deg: 69.34850912698502
    alpha_midstroke_deg: 24.741921283684423
    flip_phase_deg: -23.697494214675675
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.1711140906642423, 0.049391491849357046]
    - [0.1711140906642423, -0.049391491849357046]
    - [0.07773586655128892, 0.0]
    - [4.5381698230277744e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.294717682260407e-06}
  stable: true
  collocation_multipliers:
  - [0.1711140906642423, 0.049391491849357046]
  - [0.1711140906642423, -0.049391491849357046]
  - [0.07773586655128892, 0.0]
  - [4.5381698230277744e-08, 0.0]
  arclength: 9.548843300301032
  newton_iterations: 2
- parameter: 12.890450476730232
  frequency_hz: 12.8904504767
  initial_state: [-0.08197720498089307, -1.0593664831500826, 85.88882501372056, -17.717080803021087]
  metrics:
    stroke_amplitude_deg: 66.49196042992736
    mean_lift_N: 0.048939476381138346
    mean_lift_gf: 4.990437752049716
    mean_drag_N: 0.029352301309674863
    lift_to_drag: 1.6673130963331764
    lift_coefficient: 1.2638555054984553
    aero_power_W: 0.21769782862894463
    damping_power_W: 0.0033366214631534888
    input_power_W: 0.22103550964539556
    rotation_amplitude_deg: 69.34536743354549
    alpha_midstroke_deg: 24.749739060327602
    flip_phase_deg: -23.66125065543429
    flip_duration: 0.153625
    floquet_multipliers:
    - [0.1700182956604135, 0.04858094724315281]
    - [0.1700182956604135, -0.04858094724315281]
    - [0.09345210003909492, 0.0]
    - [3.9823456452335696e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.793588591914559e-06}
  stable: true
  collocation_multipliers:
  - [0.1700182956604135, 0.04858094724315281]
  - [0.1700182956604135, -0.04858094724315281]
  - [0.09345210003909492, 0.0]
  - [3.9823456452335696e-08, 0.0]
  arclength: 9.568616629471789
  newton_iterations: 2
- parameter: 12.912844118926202
  frequency_hz: 12.9128441189
  initial_state: [-0.08859642212408965, -1.0578977902066944, 85.67914867371444, -11.656807583911512]
  metrics:
    stroke_amplitude_deg: 66.31592214684122
    mean_lift_N: 0.04889431573930069
    mean_lift_gf: 4.985832648182681
    mean_drag_N: 0.02936496104551556
    lift_to_drag: 1.6650563800685694
    lift_coefficient: 1.265002841681339
    aero_power_W: 0.21738314773872341
    damping_power_W: 0.0033365114584948704
    input_power_W: 0.22072086145178896
    rotation_amplitude_deg: 69.3406990989254
    alpha_midstroke_deg: 24.773240620001527
    flip_phase_deg: -23.609406745197003
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.1667904397402955, 0.04952799745367768]
    - [0.1667904397402955, -0.04952799745367768]
    - [0.1082812918924524, 0.0]
    - [8.066125435454608e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.446945806413343e-06}
  stable: true
  collocation_multipliers:
  - [0.1667904397402955, 0.04952799745367768]
  - [0.1667904397402955, -0.04952799745367768]
  - [0.1082812918924524, 0.0]
  - [8.066125435454608e-09, 0.0]
  arclength: 9.594321957393772
  newton_iterations: 2
- parameter: 12.941877644668681
  frequency_hz: 12.9418776447
  initial_state: [-0.09709207218490105, -1.056890721011905, 85.4076522905008, -3.6181201090355213]
  metrics:
    stroke_amplitude_deg: 66.08761044879705
    mean_lift_N: 0.048833974598823375
    mean_lift_gf: 4.979679564257252
    mean_drag_N: 0.029381156487858114
    lift_to_drag: 1.6620848338289278
    lift_coefficient: 1.2664847551168603
    aero_power_W: 0.2169572323627845
    damping_power_W: 0.0033362927050284777
    input_power_W: 0.22029491398329779
    rotation_amplitude_deg: 69.3346971158553
    alpha_midstroke_deg: 24.75370096274866
    flip_phase_deg: -23.538215764672927
    flip_duration: 0.1565
    floquet_multipliers:
    - [0.1687588508973366, 0.04756863462026311]
    - [0.1687588508973366, -0.04756863462026311]
    - [0.11279522797598929, 0.0]
    - [3.659929281090275e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.304800504455876e-06}
  stable: true
  collocation_multipliers:
  - [0.1687588508973366, 0.04756863462026311]
  - [0.1687588508973366, -0.04756863462026311]
  - [0.11279522797598929, 0.0]
  - [3.659929281090275e-08, 0.0]
  arclength: 9.62773888369235
  newton_iterations: 2
- parameter: 12.979374325897073
  frequency_hz: 12.9793743259
  initial_state: [-0.10792704605116463, -1.057115174990405, 85.05357827434327, 7.118742237671363]
  metrics:
    stroke_amplitude_deg: 65.78861503662716
    mean_lift_N: 0.04875257657810471
    mean_lift_gf: 4.9713792761141375
    mean_drag_N: 0.029401364071224723
    lift_to_drag: 1.6581739697519382
    lift_coefficient: 1.2685311646552626
    aero_power_W: 0.21636501429985194
    damping_power_W: 0.0033355650470912913
    input_power_W: 0.219698900805361
    rotation_amplitude_deg: 69.32664612204564
    alpha_midstroke_deg: 24.804477138314617
    flip_phase_deg: -23.43504091915123
    flip_duration: 0.15875
    floquet_multipliers:
    - [0.1687436696623973, 0.046972134826476816]
    - [0.1687436696623973, -0.046972134826476816]
    - [0.11556940355717568, 0.0]
    - [3.9224870571397276e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.640191080059222e-06}
  stable: true
  collocation_multipliers:
  - [0.1687436696623973, 0.046972134826476816]
  - [0.1687436696623973, -0.046972134826476816]
  - [0.11556940355717568, 0.0]
  - [3.9224870571397276e-08, 0.0]
  arclength: 9.671180887880503
  newton_iterations: 4
- parameter: 13.027962684493355
  frequency_hz: 13.0279626845
  initial_state: [-0.1218088533352031, -1.0599569698383198, 84.58532797146775, 21.767538230702456]
  metrics:
    stroke_amplitude_deg: 65.39983653487509
    mean_lift_N: 0.04863320204001877
    mean_lift_gf: 4.9592064609238395
    mean_drag_N: 0.029420309794593487
    lift_to_drag: 1.6530486041637809
    lift_coefficient: 1.2709811171411225
    aero_power_W: 0.21553855742777187
    damping_power_W: 0.0033353284458101937
    input_power_W: 0.21887211445141866
    rotation_amplitude_deg: 69.31386473920143
    alpha_midstroke_deg: 24.752227148865124
    flip_phase_deg: -23.306931693878603
    flip_duration: 0.162
    floquet_multipliers:
    - [0.16558591814849777, 0.049269368426826304]
    - [0.16558591814849777, -0.049269368426826304]
    - [0.11296978052495439, 0.0]
    - [-3.843703323672912e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.093411843897322e-06}
  stable: true
  collocation_multipliers:
  - [0.16558591814849777, 0.049269368426826304]
  - [0.16558591814849777, -0.049269368426826304]
  - [0.11296978052495439, 0.0]
  - [-3.843703323672912e-09, 0.0]
  arclength: 9.7276554933251
  newton_iterations: 2
- parameter: 13.090339918215234
  frequency_hz: 13.0903399182
  initial_state: [-0.1393263645989648, -1.068157765203869, 83.97231430913845, 41.80674395981108]
  metrics:
    stroke_amplitude_deg: 64.89628038250649
    mean_lift_N: 0.04845939231516148
    mean_lift_gf: 4.941482801482818
    mean_drag_N: 0.029433364590266672
    lift_to_drag: 1.646410221520734
    lift_coefficient: 1.2739402992014428
    aero_power_W: 0.21437897147565957
    damping_power_W: 0.0033357644134911746
    input_power_W: 0.21771283603757036
    rotation_amplitude_deg: 69.3013217181732
    alpha_midstroke_deg: 24.825310989275632
    flip_phase_deg: -23.145640534390154
    flip_duration: 0.16562500000000002
    floquet_multipliers:
    - [0.1698806414019654, 0.04392096374547691]
    - [0.1698806414019654, -0.04392096374547691]
    - [0.09748131921828206, 0.0]
    - [6.25589419411671e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.726410509204733e-06}
  stable: true
  collocation_multipliers:
  - [0.1698806414019654, 0.04392096374547691]
  - [0.1698806414019654, -0.04392096374547691]
  - [0.09748131921828206, 0.0]
  - [6.25589419411671e-08, 0.0]
  arclength: 9.801072480403077
  newton_iterations: 2
- parameter: 13.169809678423583
  frequency_hz: 13.1698096784
  initial_state: [-0.1611646712254381, -1.086724577141417, 83.17541169042856, 69.5070553729154]
  metrics:
    stroke_amplitude_deg: 64.24665503639845
    mean_lift_N: 0.048198329613479036
    mean_lift_gf: 4.914861814531878
    mean_drag_N: 0.029427263041958255
    lift_to_drag: 1.637880136686733
    lift_coefficient: 1.2772753127121659
    aero_power_W: 0.21273736682096486
    damping_power_W: 0.003338381409769892
    input_power_W: 0.2160725198658875
    rotation_amplitude_deg: 69.28372526368409
    alpha_midstroke_deg: 24.772510552711832
    flip_phase_deg: -22.956735696299777
    flip_duration: 0.16975
    floquet_multipliers:
    - [0.17156290663075216, 0.03919755059084332]
    - [0.17156290663075216, -0.03919755059084332]
    - [0.07058161740773933, 0.0]
    - [1.0033790069493254e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.4941117219660268e-05}
  stable: true
  collocation_multipliers:
  - [0.17156290663075216, 0.03919755059084332]
  - [0.17156290663075216, -0.03919755059084332]
  - [0.07058161740773933, 0.0]
  - [1.0033790069493254e-07, 0.0]
  arclength: 9.896514563604446
  newton_iterations: 4
- parameter: 13.269602274518828
  frequency_hz: 13.2696022745
  initial_state: [-0.18793437960056833, -1.1252316682003864, 82.15986769426245, 108.71165142435562]
  metrics:
    stroke_amplitude_deg: 63.42097174821266
    mean_lift_N: 0.047794531391780457
    mean_lift_gf: 4.873685855188108
    mean_drag_N: 0.02936562871128306
    lift_to_drag: 1.6275671078486569
    lift_coefficient: 1.2802924448239508
    aero_power_W: 0.2104159396625711
    damping_power_W: 0.003347589584202215
    input_power_W: 0.21376307877280792
    rotation_amplitude_deg: 69.2638853355242
    alpha_midstroke_deg: 24.816040170218514
    flip_phase_deg: -22.7840654657654
    flip_duration: 0.17200000000000001
    floquet_multipliers:
    - [0.17468957422116915, 0.009692298135733069]
    - [0.17468957422116915, -0.009692298135733069]
    - [0.020462307685931356, 0.0]
    - [4.1390543875768786e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.1073515968356134e-06}
  stable: true
  collocation_multipliers:
  - [0.17468957422116915, 0.009692298135733069]
  - [0.17468957422116915, -0.009692298135733069]
  - [0.020462307685931356, 0.0]
  - [4.1390543875768786e-07, 0.0]
  arclength: 10.020589271766228
  newton_iterations: 5
- parameter: 13.321011944925349
  frequency_hz: 13.3210119449
  initial_state: [-0.20161943034001029, -1.1527538914990492, 82.00734066037383, 111.76543237039817]
  metrics:
    stroke_amplitude_deg: 63.00892243062572
    mean_lift_N: 0.04754699037732852
    mean_lift_gf: 4.8484436966067435
    mean_drag_N: 0.029298771686995198
    lift_to_drag: 1.6228322089841443
    lift_coefficient: 1.2804336031286618
    aero_power_W: 0.20916285238860388
    damping_power_W: 0.003357711291838152
    input_power_W: 0.21253456253886094
    rotation_amplitude_deg: 69.25822726813233
    alpha_midstroke_deg: 24.79496934268864
    flip_phase_deg: -22.776487378614345
    flip_duration: 0.17175
    floquet_multipliers:
    - [0.22067243052035546, 0.0]
    - [0.1498699444407941, 0.0]
    - [0.009424713099807504, 0.0]
    - [6.11442486827917e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.586626782806311e-05}
  stable: true
  collocation_multipliers:
  - [0.22067243052035546, 0.0]
  - [0.1498699444407941, 0.0]
  - [0.009424713099807504, 0.0]
  - [6.11442486827917e-07, 0.0]
  arclength: 10.101237832071385
  newton_iterations: 6
- parameter: 13.356925286631846
  frequency_hz: 13.3569252866
  initial_state: [-0.21129495671315168, -1.1692119160094927, 82.70770621573803, 63.08097458721399]
  metrics:
    stroke_amplitude_deg: 62.69773430614483
    mean_lift_N: 0.04732162694590428
    mean_lift_gf: 4.825463022123179
    mean_drag_N: 0.029225748441955537
    lift_to_drag: 1.6191758797858837
    lift_coefficient: 1.280134349486739
    aero_power_W: 0.2081725488582246
    damping_power_W: 0.003369351560655194
    input_power_W: 0.21153397447175132
    rotation_amplitude_deg: 69.25511232197452
    alpha_midstroke_deg: 24.827590699546153
    flip_phase_deg: -22.81455207405516
    flip_duration: 0.170375
    floquet_multipliers:
    - [0.3118421276080821, 0.0]
    - [0.12581941685836448, 0.0]
    - [0.0007158977286463875, 0.0]
    - [1.0804769345331188e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.7468908473243784e-05}
  stable: true
  collocation_multipliers:
  - [0.3118421276080821, 0.0]
  - [0.12581941685836448, 0.0]
  - [0.0007158977286463875, 0.0]
  - [1.0804769345331188e-05, 0.0]
  arclength: 10.181886392376542
  newton_iterations: 4
- parameter: 13.404140024585642
  frequency_hz: 13.4041400246
  initial_state: [-0.22477172824402955, -1.1699795554156862, 84.29207743035003, -58.81014315263098]
  metrics:
    stroke_amplitude_deg: 62.32206495519241
    mean_lift_N: 0.04696607050871264
    mean_lift_gf: 4.789206355759881
    mean_drag_N: 0.02905344234965541
    lift_to_drag: 1.616540647523982
    lift_coefficient: 1.276836284211597
    aero_power_W: 0.20690041747039892
    damping_power_W: 0.003395350362099193
    input_power_W: 0.21030193584888013
    rotation_amplitude_deg: 69.26551670903449
    alpha_midstroke_deg: 24.354067883385564
    flip_phase_deg: -23.06165906577616
    flip_duration: 0.16725
    floquet_multipliers:
    - [0.41328382859427304, 0.0]
    - [0.0723678184511856, 0.05314062880730312]
    - [0.0723678184511856, -0.05314062880730312]
    - [7.967666444580642e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9329337160500138e-05}
  stable: true
  collocation_multipliers:
  - [0.41328382859427304, 0.0]
  - [0.0723678184511856, 0.05314062880730312]
  - [0.0723678184511856, -0.05314062880730312]
  - [7.967666444580642e-08, 0.0]
  arclength: 10.286729520773248
  newton_iterations: 8
- parameter: 13.415643136584224
  frequency_hz: 13.4156431366
  initial_state: [-0.22941490548389712, -1.1557177291692142, 85.01549831900563, -115.81257766108938]
  metrics:
    stroke_amplitude_deg: 62.233293374669636
    mean_lift_N: 0.046679540604904035
    mean_lift_gf: 4.759988436918217
    mean_drag_N: 0.028840331014716964
    lift_to_drag: 1.6185507919823763
    lift_coefficient: 1.2704880401526675
    aero_power_W: 0.20656005615449952
    damping_power_W: 0.0034285397064181453
    input_power_W: 0.20997665188586445
    rotation_amplitude_deg: 69.29063476506204
    alpha_midstroke_deg: 24.45298534478784
    flip_phase_deg: -23.561892477068888
    flip_duration: 0.1625
    floquet_multipliers:
    - [0.9205189110304581, 0.0]
    - [0.11428080861552488, 0.08504422005288961]
    - [0.11428080861552488, -0.08504422005288961]
    - [5.178441877806481e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.688239595182367e-05}
  stable: true
  collocation_multipliers:
  - [0.9205189110304581, 0.0]
  - [0.11428080861552488, 0.08504422005288961]
  - [0.11428080861552488, -0.08504422005288961]
  - [5.178441877806481e-08, 0.0]
  arclength: 10.349635397811271
  newton_iterations: 5
- parameter: 13.397578587489598
  frequency_hz: 13.3975785875
  initial_state: [-0.2267067695223552, -1.142648633496743, 85.38639708699674, -134.1901792261557]
  metrics:
    stroke_amplitude_deg: 62.412979991463864
    mean_lift_N: 0.04642918617780612
    mean_lift_gf: 4.734459390087963
    mean_drag_N: 0.028539049999485474
    lift_to_drag: 1.6268651611964373
    lift_coefficient: 1.2597987641040334
    aero_power_W: 0.2071215536867104
    damping_power_W: 0.0034697024741060564
    input_power_W: 0.2105915452179163
    rotation_amplitude_deg: 69.33440659256985
    alpha_midstroke_deg: 24.38862131710235
    flip_phase_deg: -24.41879277554728
    flip_duration: 0.15725
    floquet_multipliers:
    - [-3.081930188558238, 0.0]
    - [0.1359784662836636, 0.0]
    - [0.10291958594546084, 0.0]
    - [-7.486202848474592e-09, 0.0]
    stable: false
    periodicity_residual: 0.019892156387911364
  verification: {status: verified, energy_balance_error: 1.3725959393809935e-06}
  stable: false
  collocation_multipliers:
  - [9.877534779933312, 0.0]
  - [0.13389201596058434, 0.05991731015934619]
  - [0.13389201596058434, -0.05991731015934619]
  - [1.0231249548265052e-08, 0.0]
  arclength: 10.390524217885986
  newton_iterations: 5
- parameter: 13.387259902267065
  frequency_hz: 13.3872599023
  initial_state: [-0.2242852539729562, -1.1436331100363206, 85.46121011629596, -133.3556502816383]
  metrics:
    stroke_amplitude_deg: 62.497388395263634
    mean_lift_N: 0.04639554857380876
    mean_lift_gf: 4.731029309071778
    mean_drag_N: 0.02847789322211715
    lift_to_drag: 1.6291776997666383
    lift_coefficient: 1.2574240311290883
    aero_power_W: 0.20739977444301957
    damping_power_W: 0.003477207500412499
    input_power_W: 0.2108749492221072
    rotation_amplitude_deg: 69.34557990316588
    alpha_midstroke_deg: 24.36932266485473
    flip_phase_deg: -24.619725227243663
    flip_duration: 0.156125
    floquet_multipliers:
    - [10.464733835600027, 0.0]
    - [0.14063819778684553, 0.05113877950276174]
    - [0.14063819778684553, -0.05113877950276174]
    - [5.705978879648882e-12, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.639463257121503e-06}
  stable: false
  collocation_multipliers:
  - [10.464733835600027, 0.0]
  - [0.14063819778684553, 0.05113877950276174]
  - [0.14063819778684553, -0.05113877950276174]
  - [5.705978879648882e-12, 0.0]
  arclength: 10.403813084410269
  newton_iterations: 3
- parameter: 13.3806551383607
  frequency_hz: 13.3806551384
  initial_state: [-0.22272660507802722, -1.1432400988274765, 85.5167358635471, -133.7605479047282]
  metrics:
    stroke_amplitude_deg: 62.550818909905445
    mean_lift_N: 0.046360573909949555
    mean_lift_gf: 4.72746288589371
    mean_drag_N: 0.02842484363425849
    lift_to_drag: 1.6309878255257797
    lift_coefficient: 1.2555691019376025
    aero_power_W: 0.20757919360076643
    damping_power_W: 0.0034829739863734004
    input_power_W: 0.21105856186690486
    rotation_amplitude_deg: 69.35243112747246
    alpha_midstroke_deg: 24.397723142837503
    flip_phase_deg: -24.782905642449624
    flip_duration: 0.155375
    floquet_multipliers:
    - [5.551023696065046, 0.0]
    - [0.14078954675933977, 0.027438772934917456]
    - [0.14078954675933977, -0.027438772934917456]
    - [2.260918509111613e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.7083979929925137e-05}
  stable: false
  collocation_multipliers:
  - [5.551023696065046, 0.0]
  - [0.14078954675933977, 0.027438772934917456]
  - [0.14078954675933977, -0.027438772934917456]
  - [2.260918509111613e-09, 0.0]
  arclength: 10.412450847651051
  newton_iterations: 4
- parameter: 13.37877185786322
  frequency_hz: 13.3787718579
  initial_state: [-0.22226117730356104, -1.1428460409961136, 85.53167511688156, -134.11596054633037]
  metrics:
    stroke_amplitude_deg: 62.56318838330346
    mean_lift_N: 0.04634430474462718
    mean_lift_gf: 4.725803892728626
    mean_drag_N: 0.02840527123733293
    lift_to_drag: 1.631538891405376
    lift_coefficient: 1.2549854758732617
    aero_power_W: 0.20762200055330207
    damping_power_W: 0.0034847562808843916
    input_power_W: 0.21110136766027782
    rotation_amplitude_deg: 69.35619245218193
    alpha_midstroke_deg: 24.423938567589722
    flip_phase_deg: -24.84025597296269
    flip_duration: 0.15525
    floquet_multipliers:
    - [2.997449420786704, 0.0]
    - [0.1769013877684915, 0.0]
    - [0.1050646720361825, 0.0]
    - [4.393525858157438e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.552884412060981e-05}
  stable: false
  collocation_multipliers:
  - [2.997449420786704, 0.0]
  - [0.1769013877684915, 0.0]
  - [0.1050646720361825, 0.0]
  - [4.393525858157438e-09, 0.0]
  arclength: 10.415258120704307
  newton_iterations: 3
- parameter: 13.382421312832452
  frequency_hz: 13.3824213128
  initial_state: [-0.21838151226775743, -1.1740400648215694, 83.5053580433864, 3.872524219544911]
  metrics:
    stroke_amplitude_deg: 62.49281967987698
    mean_lift_N: 0.04714730067934157
    mean_lift_gf: 4.807686690086989
    mean_drag_N: 0.029147228317182323
    lift_to_drag: 1.6175569136893948
    lift_coefficient: 1.2789093615568288
    aero_power_W: 0.2074923843581296
    damping_power_W: 0.003381177826948221
    input_power_W: 0.21087056111405358
    rotation_amplitude_deg: 69.25947000324808
    alpha_midstroke_deg: 24.858439420645524
    flip_phase_deg: -22.908382373094128
    flip_duration: 0.16887500000000003
    floquet_multipliers:
    - [0.2837261640274189, 0.0]
    - [0.0896681801681182, 0.0]
    - [0.02490730543200462, 0.0]
    - [3.9850935761991883e-07, 0.0]
    stable: true
    periodicity_residual: 0.01280112282209415
  verification: {status: verified, energy_balance_error: -1.4231815993626521e-05}
  stable: true
  collocation_multipliers:
  - [0.26438917339720075, 0.0]
  - [0.09107604605783268, 0.0]
  - [0.019354645294224575, 0.0]
  - [6.169010464808836e-07, 0.0]
  arclength: 10.418907575673538
  newton_iterations: 8
- parameter: 13.383356723131831
  frequency_hz: 13.3833567231
  initial_state: [-0.21863876128723436, -1.1740559581587726, 83.53452994023407, 1.6506015498979993]
  metrics:
    stroke_amplitude_deg: 62.48699228105495
    mean_lift_N: 0.04714348933784299
    mean_lift_gf: 4.807298041415059
    mean_drag_N: 0.029145156460348567
    lift_to_drag: 1.6175411307872312
    lift_coefficient: 1.2788657164690842
    aero_power_W: 0.20747281169223658
    damping_power_W: 0.003381407438838257
    input_power_W: 0.21085354129018494
    rotation_amplitude_deg: 69.25879115426994
    alpha_midstroke_deg: 24.879257872063036
    flip_phase_deg: -22.910380043925052
    flip_duration: 0.16887500000000003
    floquet_multipliers:
    - [0.18630602458889, 0.0]
    - [0.08323671993059041, 0.0]
    - [-0.004623674387449681, 0.0]
    - [-3.738427883198294e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.2147474771007864e-06}
  stable: true
  collocation_multipliers:
  - [0.18630602458889, 0.0]
  - [0.08323671993059041, 0.0]
  - [-0.004623674387449681, 0.0]
  - [-3.738427883198294e-06, 0.0]
  arclength: 10.421097248655077
  newton_iterations: 3
- parameter: 13.384585934135066
  frequency_hz: 13.3845859341
  initial_state: [-0.2189700469594562, -1.1740248698179812, 83.57005354060696, -1.0688221215658547]
  metrics:
    stroke_amplitude_deg: 62.4807446744402
    mean_lift_N: 0.04714124477331296
    mean_lift_gf: 4.807069159530824
    mean_drag_N: 0.029143543854430912
    lift_to_drag: 1.6175536169787301
    lift_coefficient: 1.2788256611174835
    aero_power_W: 0.20745044308771768
    damping_power_W: 0.003381418343864394
    input_power_W: 0.21083751529369646
    rotation_amplitude_deg: 69.25789659309454
    alpha_midstroke_deg: 24.814287422341824
    flip_phase_deg: -22.910673872085425
    flip_duration: 0.169
    floquet_multipliers:
    - [0.18027967289077762, 0.0]
    - [0.08146396191916246, 0.0]
    - [-0.00819470651683614, 0.0]
    - [-2.0413129492456075e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6816205391675956e-05}
  stable: true
  collocation_multipliers:
  - [0.18027967289077762, 0.0]
  - [0.08146396191916246, 0.0]
  - [-0.00819470651683614, 0.0]
  - [-2.0413129492456075e-06, 0.0]
  arclength: 10.423943823531078
  newton_iterations: 2
- parameter: 13.386148405434572
  frequency_hz: 13.3861484054
  initial_state: [-0.21940267799550583, -1.17393998095127, 83.6187691879681, -4.8614690307015636]
  metrics:
    stroke_amplitude_deg: 62.47092996999968
    mean_lift_N: 0.047134619395923685
    mean_lift_gf: 4.806393559056731
    mean_drag_N: 0.029139951687055497
    lift_to_drag: 1.617525653512382
    lift_coefficient: 1.2787491632971446
    aero_power_W: 0.20741516094880935
    damping_power_W: 0.0033817440816790332
    input_power_W: 0.21080854837768392
    rotation_amplitude_deg: 69.25986807605814
    alpha_midstroke_deg: 24.840067199791548
    flip_phase_deg: -22.914314745288827
    flip_duration: 0.169
    floquet_multipliers:
    - [0.2656505258770578, 0.0]
    - [0.09077610169211425, 0.0]
    - [0.020272057464960802, 0.0]
    - [4.633314003570753e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.523185508909746e-05}
  stable: true
  collocation_multipliers:
  - [0.2656505258770578, 0.0]
  - [0.09077610169211425, 0.0]
  - [0.020272057464960802, 0.0]
  - [4.633314003570753e-07, 0.0]
  arclength: 10.427644370869878
  newton_iterations: 3
- parameter: 13.387908821520858
  frequency_hz: 13.3879088215
  initial_state: [-0.2199103577096036, -1.1738060264034957, 83.68051442044336, -9.737593734972497]
  metrics:
    stroke_amplitude_deg: 62.456460082895006
    mean_lift_N: 0.04712036804700873
    mean_lift_gf: 4.8049403259021926
    mean_drag_N: 0.02913312142752161
    lift_to_drag: 1.617415702063935
    lift_coefficient: 1.278618612688757
    aero_power_W: 0.2073643546620642
    damping_power_W: 0.0033827316544343144
    input_power_W: 0.21076028184196516
    rotation_amplitude_deg: 69.25861999886408
    alpha_midstroke_deg: 24.80956789561626
    flip_phase_deg: -22.924314491570918
    flip_duration: 0.16875
    floquet_multipliers:
    - [0.3241881952835165, 0.0]
    - [0.08991326003532694, 0.0]
    - [0.030020475099272456, 0.0]
    - [2.61533948978132e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.260916597430018e-05}
  stable: true
  collocation_multipliers:
  - [0.3241881952835165, 0.0]
  - [0.08991326003532694, 0.0]
  - [0.030020475099272456, 0.0]
  - [2.61533948978132e-07, 0.0]
  arclength: 10.432455082410318
  newton_iterations: 3
- parameter: 13.38997881823589
  frequency_hz: 13.3899788182
  initial_state: [-0.2205220815202944, -1.1736158952444529, 83.75838094263159, -15.908310631062733]
  metrics:
    stroke_amplitude_deg: 62.43755913881055
    mean_lift_N: 0.047099263811038704
    mean_lift_gf: 4.8027882927440775
    mean_drag_N: 0.02912303983152834
    lift_to_drag: 1.6172509491969127
    lift_coefficient: 1.2784244743066204
    aero_power_W: 0.20729926848379077
    damping_power_W: 0.0033843787632115555
    input_power_W: 0.21069447582286557
    rotation_amplitude_deg: 69.26063859114814
    alpha_midstroke_deg: 24.890150953937454
    flip_phase_deg: -22.940688578162433
    flip_duration: 0.1685
    floquet_multipliers:
    - [0.35712315820038576, 0.0]
    - [0.08225936561778621, 0.0]
    - [0.044277813916636787, 0.0]
    - [1.9549162771900036e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.139468332504093e-05}
  stable: true
  collocation_multipliers:
  - [0.35712315820038576, 0.0]
  - [0.08225936561778621, 0.0]
  - [0.044277813916636787, 0.0]
  - [1.9549162771900036e-07, 0.0]
  arclength: 10.438709007412891
  newton_iterations: 2
- parameter: 13.392580368890517
  frequency_hz: 13.3925803689
  initial_state: [-0.22129942886097792, -1.1733069200970085, 83.86036742407026, -23.939394774400093]
  metrics:
    stroke_amplitude_deg: 62.413887538434075
    mean_lift_N: 0.04707124260833041
    mean_lift_gf: 4.799930925273198
    mean_drag_N: 0.02910903714248886
    lift_to_drag: 1.617066286937506
    lift_coefficient: 1.2781365188337468
    aero_power_W: 0.20721952785013684
    damping_power_W: 0.003386738650133901
    input_power_W: 0.2106119137767439
    rotation_amplitude_deg: 69.26172907137337
    alpha_midstroke_deg: 24.817749889200662
    flip_phase_deg: -22.964706648669665
    flip_duration: 0.16824999999999998
    floquet_multipliers:
    - [0.3375788566581115, 0.0]
    - [0.06251720403620051, 0.018798571688343573]
    - [0.06251720403620051, -0.018798571688343573]
    - [1.8449354224453377e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6813661069297213e-05}
  stable: true
  collocation_multipliers:
  - [0.3375788566581115, 0.0]
  - [0.06251720403620051, 0.018798571688343573]
  - [0.06251720403620051, -0.018798571688343573]
  - [1.8449354224453377e-07, 0.0]
  arclength: 10.446839109916235
  newton_iterations: 2
- parameter: 13.396452646041691
  frequency_hz: 13.396452646
  initial_state: [-0.22242248365520292, -1.1726223109082599, 83.99692326368773, -34.76671555172814]
  metrics:
    stroke_amplitude_deg: 62.38468742167194
    mean_lift_N: 0.04704197572600754
    mean_lift_gf: 4.796946533832403
    mean_drag_N: 0.029093472063064868
    lift_to_drag: 1.6169254609431403
    lift_coefficient: 1.2777988451832012
    aero_power_W: 0.20711937304771746
    damping_power_W: 0.003389042928076269
    input_power_W: 0.21051643124163666
    rotation_amplitude_deg: 69.26245112561533
    alpha_midstroke_deg: 24.846952643941897
    flip_phase_deg: -22.98896366359611
    flip_duration: 0.168
    floquet_multipliers:
    - [0.1952895508793979, 0.0]
    - [0.0681227878710881, 0.0]
    - [-0.0009266013288961415, 0.0]
    - [-1.986316211232862e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.8074300403303546e-05}
  stable: true
  collocation_multipliers:
  - [0.1952895508793979, 0.0]
  - [0.0681227878710881, 0.0]
  - [-0.0009266013288961415, 0.0]
  - [-1.986316211232862e-05, 0.0]
  arclength: 10.457408243170583
  newton_iterations: 3
- parameter: 13.401433520935516
  frequency_hz: 13.4014335209
  initial_state: [-0.2239125128275088, -1.171110942493517, 84.17990588046084, -49.55196277555912]
  metrics:
    stroke_amplitude_deg: 62.345251053668036
    mean_lift_N: 0.046996116155001155
    mean_lift_gf: 4.792270159024861
    mean_drag_N: 0.02906826709940212
    lift_to_drag: 1.6167498390699657
    lift_coefficient: 1.27721870671474
    aero_power_W: 0.20697882025138042
    damping_power_W: 0.0033927773337679963
    input_power_W: 0.2103836435251175
    rotation_amplitude_deg: 69.26401069762494
    alpha_midstroke_deg: 24.344867241261657
    flip_phase_deg: -23.032715536299726
    flip_duration: 0.1675
    floquet_multipliers:
    - [0.48711330466737046, 0.0]
    - [0.07454926452882207, 0.045949089743423356]
    - [0.07454926452882207, -0.045949089743423356]
    - [6.681757134942899e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.7257017547695255e-05}
  stable: true
  collocation_multipliers:
  - [0.48711330466737046, 0.0]
  - [0.07454926452882207, 0.045949089743423356]
  - [0.07454926452882207, -0.045949089743423356]
  - [6.681757134942899e-08, 0.0]
  arclength: 10.471148116401235
  newton_iterations: 4
- parameter: 13.40623989532869
  frequency_hz: 13.4062398953
  initial_state: [-0.22547306510254392, -1.1689334775450704, 84.39665751493543, -66.80753718851201]
  metrics:
    stroke_amplitude_deg: 62.30285794773613
    mean_lift_N: 0.046928424329609884
    mean_lift_gf: 4.7853675138411065
    mean_drag_N: 0.02902779749235849
    lift_to_drag: 1.6166718932762192
    lift_coefficient: 1.2761996837397263
    aero_power_W: 0.2068330458786464
    damping_power_W: 0.0033995135686360474
    input_power_W: 0.2102324424028241
    rotation_amplitude_deg: 69.26838572494077
    alpha_midstroke_deg: 24.36667812637853
    flip_phase_deg: -23.114832769301533
    flip_duration: 0.16662500000000002
    floquet_multipliers:
    - [-0.2449123924678947, 0.0]
    - [0.1115214089122882, 0.01237474158036143]
    - [0.1115214089122882, -0.01237474158036143]
    - [-1.065280025502921e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.567383273933116e-07}
  stable: true
  collocation_multipliers:
  - [-0.2449123924678947, 0.0]
  - [0.1115214089122882, 0.01237474158036143]
  - [0.1115214089122882, -0.01237474158036143]
  - [-1.065280025502921e-07, 0.0]
  arclength: 10.489009951601082
  newton_iterations: 3
- parameter: 13.41464598258737
  frequency_hz: 13.4146459826
  initial_state: [-0.22822853381401528, -1.1630043488343758, 84.7297278786129, -94.32462817407932]
  metrics:
    stroke_amplitude_deg: 62.24019377259159
    mean_lift_N: 0.04682265614188906
    mean_lift_gf: 4.774582160257484
    mean_drag_N: 0.028957521255661426
    lift_to_drag: 1.6169428221600584
    lift_coefficient: 1.2742901134638973
    aero_power_W: 0.20660138801159833
    damping_power_W: 0.0034100114759969833
    input_power_W: 0.2100181641488744
    rotation_amplitude_deg: 69.27412380445526
    alpha_midstroke_deg: 24.35877355344918
    flip_phase_deg: -23.260411690519618
    flip_duration: 0.16525
    floquet_multipliers:
    - [0.17498960752860027, 0.0]
    - [-0.09066009750448656, 0.0]
    - [0.04926821321066238, 0.0]
    - [-5.408124729574548e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.220988673286084e-05}
  stable: true
  collocation_multipliers:
  - [0.17498960752860027, 0.0]
  - [-0.09066009750448656, 0.0]
  - [0.04926821321066238, 0.0]
  - [-5.408124729574548e-07, 0.0]
  arclength: 10.512230337360883
  newton_iterations: 5
- parameter: 13.419356604133096
  frequency_hz: 13.4193566041
  initial_state: [-0.23046080538138383, -1.1531358059534296, 85.05360591127744, -120.55507727672966]
  metrics:
    stroke_amplitude_deg: 62.21197632659564
    mean_lift_N: 0.046665095635942816
    mean_lift_gf: 4.758515460013645
    mean_drag_N: 0.02882892572680958
    lift_to_drag: 1.6186900642137496
    lift_coefficient: 1.2702621201070727
    aero_power_W: 0.20647647252262682
    damping_power_W: 0.003429346819083308
    input_power_W: 0.2099144006671911
    rotation_amplitude_deg: 69.29048769122274
    alpha_midstroke_deg: 24.33790442749676
    flip_phase_deg: -23.57444293364454
    flip_duration: 0.1625
    floquet_multipliers:
    - [0.28086084690295005, 0.0]
    - [0.07082588695490297, 0.13694576239155906]
    - [0.07082588695490297, -0.13694576239155906]
    - [3.77854619248893e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.088011805622298e-05}
  stable: true
  collocation_multipliers:
  - [0.28086084690295005, 0.0]
  - [0.07082588695490297, 0.13694576239155906]
  - [0.07082588695490297, -0.13694576239155906]
  - [3.77854619248893e-08, 0.0]
  arclength: 10.542416838848625
  newton_iterations: 5
- parameter: 13.438977830100129
  frequency_hz: 13.4389778301
  initial_state: [-0.23622876828526404, -1.107793099757293, 84.58778654433655, -133.1661383497435]
  metrics:
    stroke_amplitude_deg: 61.97563323254345
    mean_lift_N: 0.046005163671495646
    mean_lift_gf: 4.69122112765273
    mean_drag_N: 0.028322231287892168
    lift_to_drag: 1.6243481385297132
    lift_coefficient: 1.2581856586658906
    aero_power_W: 0.2056853847936343
    damping_power_W: 0.0034763007522861694
    input_power_W: 0.20916528897979852
    rotation_amplitude_deg: 69.33930053834898
    alpha_midstroke_deg: 24.40400445540654
    flip_phase_deg: -24.810254293169354
    flip_duration: 0.1595
    floquet_multipliers:
    - [0.16492083096312626, 0.10725632678187158]
    - [0.16492083096312626, -0.10725632678187158]
    - [0.12121353346079654, 0.0]
    - [8.036471998011056e-08, 0.0]
    stable: true
    periodicity_residual: 0.00021155804741147956
  verification: {status: verified, energy_balance_error: 1.722768579641051e-05}
  stable: true
  collocation_multipliers:
  - [0.1619362098583562, 0.12174179097504155]
  - [0.1619362098583562, -0.12174179097504155]
  - [0.17793420034693844, 0.0]
  - [5.59811033795152e-08, 0.0]
  arclength: 10.562038064815658
  newton_iterations: 8
- parameter: 13.446779164799034
  frequency_hz: 13.4467791648
  initial_state: [-0.23794877213243712, -1.1037446101419959, 84.46078977453483, -132.52931887177456]
  metrics:
    stroke_amplitude_deg: 61.88578301317315
    mean_lift_N: 0.0459678021037741
    mean_lift_gf: 4.687411308017937
    mean_drag_N: 0.028328319193369943
    lift_to_drag: 1.6226801805640685
    lift_coefficient: 1.2593544598850095
    aero_power_W: 0.20539577342831833
    damping_power_W: 0.0034730315056960715
    input_power_W: 0.20885489507329397
    rotation_amplitude_deg: 69.3349063308777
    alpha_midstroke_deg: 24.464094561723318
    flip_phase_deg: -24.760021580276227
    flip_duration: 0.16037500000000002
    floquet_multipliers:
    - [0.1646927105515834, 0.10402724220908866]
    - [0.1646927105515834, -0.10402724220908866]
    - [0.09113342617019494, 0.0]
    - [-6.308705256127374e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.660059710619753e-05}
  stable: true
  collocation_multipliers:
  - [0.1646927105515834, 0.10402724220908866]
  - [0.1646927105515834, -0.10402724220908866]
  - [0.09113342617019494, 0.0]
  - [-6.308705256127374e-09, 0.0]
  arclength: 10.573810800395878
  newton_iterations: 2
- parameter: 13.45877525679829
  frequency_hz: 13.4587752568
  initial_state: [-0.24071162471997606, -1.0981342332267687, 84.2742016187848, -131.6014113726711]
  metrics:
    stroke_amplitude_deg: 61.778931559236725
    mean_lift_N: 0.045914486630244014
    mean_lift_gf: 4.681974642741815
    mean_drag_N: 0.028320996163996016
    lift_to_drag: 1.6212172186448122
    lift_coefficient: 1.2599996825336055
    aero_power_W: 0.20502419279734446
    damping_power_W: 0.003471212550538101
    input_power_W: 0.2084940265649714
    rotation_amplitude_deg: 69.32799986725045
    alpha_midstroke_deg: 24.372057212846563
    flip_phase_deg: -24.72953290450807
    flip_duration: 0.16125
    floquet_multipliers:
    - [0.16495784294892032, 0.10620157068506096]
    - [0.16495784294892032, -0.10620157068506096]
    - [0.13160574517412468, 0.0]
    - [8.90320536575021e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.6130571406649795e-06}
  stable: true
  collocation_multipliers:
  - [0.16495784294892032, 0.10620157068506096]
  - [0.16495784294892032, -0.10620157068506096]
  - [0.13160574517412468, 0.0]
  - [8.90320536575021e-08, 0.0]
  arclength: 10.589115356650163
  newton_iterations: 4
- parameter: 13.475980477684384
  frequency_hz: 13.4759804777
  initial_state: [-0.2445925153098896, -1.0899984171075419, 84.00312313087252, -130.1753524057734]
  metrics:
    stroke_amplitude_deg: 61.61316863724277
    mean_lift_N: 0.04583649930529744
    mean_lift_gf: 4.674022148776334
    mean_drag_N: 0.028316638536494732
    lift_to_drag: 1.6187125899927337
    lift_coefficient: 1.2614097339748132
    aero_power_W: 0.20445847640462209
    damping_power_W: 0.0034673265922208936
    input_power_W: 0.2079248841829324
    rotation_amplitude_deg: 69.3205973502992
    alpha_midstroke_deg: 24.430047261987482
    flip_phase_deg: -24.664117873374348
    flip_duration: 0.162625
    floquet_multipliers:
    - [0.16302784075974214, 0.10640365839043758]
    - [0.16302784075974214, -0.10640365839043758]
    - [0.13786163826932474, 0.0]
    - [6.171105228265462e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.418970409407314e-06}
  stable: true
  collocation_multipliers:
  - [0.16302784075974214, 0.10640365839043758]
  - [0.16302784075974214, -0.10640365839043758]
  - [0.13786163826932474, 0.0]
  - [6.171105228265462e-08, 0.0]
  arclength: 10.609011279780734
  newton_iterations: 2
- parameter: 13.498281882251206
  frequency_hz: 13.4982818823
  initial_state: [-0.24957626042809222, -1.0796485736640673, 83.64988169513879, -128.2232998304435]
  metrics:
    stroke_amplitude_deg: 61.397813699698396
    mean_lift_N: 0.045733791196289855
    mean_lift_gf: 4.663548836380401
    mean_drag_N: 0.02831032909250475
    lift_to_drag: 1.615445410290127
    lift_coefficient: 1.263243219758401
    aero_power_W: 0.2037146976394096
    damping_power_W: 0.003462329888925639
    input_power_W: 0.207176734631715
    rotation_amplitude_deg: 69.3098298280939
    alpha_midstroke_deg: 24.490003031296624
    flip_phase_deg: -24.577058270332497
    flip_duration: 0.16475
    floquet_multipliers:
    - [0.16456516771053756, 0.10566907091446458]
    - [0.16456516771053756, -0.10566907091446458]
    - [0.14011976553773348, 0.0]
    - [9.607041836018536e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.41375246975085e-06}
  stable: true
  collocation_multipliers:
  - [0.16456516771053756, 0.10566907091446458]
  - [0.16456516771053756, -0.10566907091446458]
  - [0.14011976553773348, 0.0]
  - [9.607041836018536e-08, 0.0]
  arclength: 10.634875979850476
  newton_iterations: 2
- parameter: 13.527189702595303
  frequency_hz: 13.5271897026
  initial_state: [-0.255956360268237, -1.0665467667619137, 83.19049713037737, -125.51058781826927]
  metrics:
    stroke_amplitude_deg: 61.11926052370086
    mean_lift_N: 0.04559798029031476
    mean_lift_gf: 4.649699978108198
    mean_drag_N: 0.02830049097987247
    lift_to_drag: 1.6112080996313598
    lift_coefficient: 1.2655719319259
    aero_power_W: 0.202739786467544
    damping_power_W: 0.003456048846950772
    input_power_W: 0.20619638603187812
    rotation_amplitude_deg: 69.2990519911695
    alpha_midstroke_deg: 24.454745052515374
    flip_phase_deg: -24.46327587574164
    flip_duration: 0.16737500000000002
    floquet_multipliers:
    - [0.16394845816338913, 0.10550005712973842]
    - [0.16394845816338913, -0.10550005712973842]
    - [0.14089970138115493, 0.0]
    - [9.213519298610629e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6708391642463605e-06}
  stable: true
  collocation_multipliers:
  - [0.16394845816338913, 0.10550005712973842]
  - [0.16394845816338913, -0.10550005712973842]
  - [0.14089970138115493, 0.0]
  - [9.213519298610629e-08, 0.0]
  arclength: 10.66850008994114
  newton_iterations: 2
- parameter: 13.564577402269162
  frequency_hz: 13.5645774023
  initial_state: [-0.26411165405053866, -1.0500301242463235, 82.60185044835, -121.67411798628594]
  metrics:
    stroke_amplitude_deg: 60.76501043174574
    mean_lift_N: 0.045421257448650575
    mean_lift_gf: 4.631679263423348
    mean_drag_N: 0.028278934814291782
    lift_to_drag: 1.606186999154413
    lift_coefficient: 1.2683877369771945
    aero_power_W: 0.20147347518020495
    damping_power_W: 0.00344849047771496
    input_power_W: 0.20493276746375422
    rotation_amplitude_deg: 69.28324219029135
    alpha_midstroke_deg: 24.502943359795616
    flip_phase_deg: -24.321346916400515
    flip_duration: 0.17075
    floquet_multipliers:
    - [0.1641553930781942, 0.10557229135768884]
    - [0.1641553930781942, -0.10557229135768884]
    - [0.13734905835468084, 0.0]
    - [1.1048488163949915e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.2709022417416664e-05}
  stable: true
  collocation_multipliers:
  - [0.1641553930781942, 0.10557229135768884]
  - [0.1641553930781942, -0.10557229135768884]
  - [0.13734905835468084, 0.0]
  - [1.1048488163949915e-07, 0.0]
  arclength: 10.712211433059004
  newton_iterations: 4
- parameter: 13.612932045402252
  frequency_hz: 13.6129320454
  initial_state: [-0.2744105888253147, -1.0294989568418988, 81.8178239665115, -116.244167971988]
  metrics:
    stroke_amplitude_deg: 60.299083096835425
    mean_lift_N: 0.04517652328129654
    mean_lift_gf: 4.606723323591291
    mean_drag_N: 0.028251786575509225
    lift_to_drag: 1.5990678380835197
    lift_coefficient: 1.2720395266756988
    aero_power_W: 0.19977832026943235
    damping_power_W: 0.0034391858831472042
    input_power_W: 0.20322868507469405
    rotation_amplitude_deg: 69.26225170452147
    alpha_midstroke_deg: 24.463104777084634
    flip_phase_deg: -24.132298669324186
    flip_duration: 0.17525000000000002
    floquet_multipliers:
    - [0.16496162158980482, 0.10499065938414637]
    - [0.16496162158980482, -0.10499065938414637]
    - [0.12701099814297767, 0.0]
    - [1.4979853536114394e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.500661538202189e-05}
  stable: true
  collocation_multipliers:
  - [0.16496162158980482, 0.10499065938414637]
  - [0.16496162158980482, -0.10499065938414637]
  - [0.12701099814297767, 0.0]
  - [1.4979853536114394e-07, 0.0]
  arclength: 10.769036179112227
  newton_iterations: 2
- parameter: 13.675034295561574
  frequency_hz: 13.6750342956
  initial_state: [-0.2873109489506228, -1.004390103260106, 80.79164827770956, -108.43887829930686]
  metrics:
    stroke_amplitude_deg: 59.70076803917914
    mean_lift_N: 0.04484197812942565
    mean_lift_gf: 4.5726092120577
    mean_drag_N: 0.028202986926994345
    lift_to_drag: 1.5899726594740706
    lift_coefficient: 1.2763819347136929
    aero_power_W: 0.19753888176743173
    damping_power_W: 0.0034289862903322398
    input_power_W: 0.20097957633397417
    rotation_amplitude_deg: 69.23590620051345
    alpha_midstroke_deg: 24.424433790932163
    flip_phase_deg: -23.900256154129334
    flip_duration: 0.18075
    floquet_multipliers:
    - [0.16572018230858387, 0.10435468996382724]
    - [0.16572018230858387, -0.10435468996382724]
    - [0.10637723776863767, 0.0]
    - [1.8542763699388402e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.825604981249536e-05}
  stable: true
  collocation_multipliers:
  - [0.16572018230858387, 0.10435468996382724]
  - [0.16572018230858387, -0.10435468996382724]
  - [0.10637723776863767, 0.0]
  - [1.8542763699388402e-07, 0.0]
  arclength: 10.842908348981418
  newton_iterations: 2
- parameter: 13.754075677663858
  frequency_hz: 13.7540756777
  initial_state: [-0.3032070112760458, -0.97442378129768, 79.44373938492704, -97.07102931209437]
  metrics:
    stroke_amplitude_deg: 58.93415277480498
    mean_lift_N: 0.04437410697272601
    mean_lift_gf: 4.524899631650564
    mean_drag_N: 0.028118833648724965
    lift_to_drag: 1.5780920192875116
    lift_coefficient: 1.2812836632674371
    aero_power_W: 0.19457673035471967
    damping_power_W: 0.0034197964053254404
    input_power_W: 0.197995895863889
    rotation_amplitude_deg: 69.20618109014727
    alpha_midstroke_deg: 24.522871627411284
    flip_phase_deg: -23.63069907598018
    flip_duration: 0.18550000000000003
    floquet_multipliers:
    - [0.1645524321510901, 0.10263719610367286]
    - [0.1645524321510901, -0.10263719610367286]
    - [0.0726769108046233, 0.0]
    - [1.092314031762918e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.186410270617591e-06}
  stable: true
  collocation_multipliers:
  - [0.1645524321510901, 0.10263719610367286]
  - [0.1645524321510901, -0.10263719610367286]
  - [0.0726769108046233, 0.0]
  - [1.092314031762918e-07, 0.0]
  arclength: 10.938942169811364
  newton_iterations: 4
- parameter: 13.852684436832474
  frequency_hz: 13.8526844368
  initial_state: [-0.32248628999473505, -0.9400182529410783, 77.70098881021242, -79.9858710979937]
  metrics:
    stroke_amplitude_deg: 57.98999505116371
    mean_lift_N: 0.04371011874280106
    mean_lift_gf: 4.457191675322466
    mean_drag_N: 0.027939668431308372
    lift_to_drag: 1.5644465806838561
    lift_coefficient: 1.2850514967958675
    aero_power_W: 0.19073288749746728
    damping_power_W: 0.0034191473633444474
    input_power_W: 0.19415160919736424
    rotation_amplitude_deg: 69.17396998073949
    alpha_midstroke_deg: 24.471296511025702
    flip_phase_deg: -23.421137361474262
    flip_duration: 0.18575
    floquet_multipliers:
    - [0.175116765210316, 0.08842780249650947]
    - [0.175116765210316, -0.08842780249650947]
    - [0.01992203805532857, 0.0]
    - [1.4575544459384857e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.192428119693259e-06}
  stable: true
  collocation_multipliers:
  - [0.175116765210316, 0.08842780249650947]
  - [0.175116765210316, -0.08842780249650947]
  - [0.01992203805532857, 0.0]
  - [1.4575544459384857e-06, 0.0]
  arclength: 11.063786136890295
  newton_iterations: 3
- parameter: 13.95986087195819
  frequency_hz: 13.959860872
  initial_state: [-0.3435799918646293, -0.903870259741523, 75.63039356326642, -52.893660142096806]
  metrics:
    stroke_amplitude_deg: 56.97857424952929
    mean_lift_N: 0.04272305192797149
    mean_lift_gf: 4.356538871885046
    mean_drag_N: 0.02751880965711546
    lift_to_drag: 1.5525036315269802
    lift_coefficient: 1.2811190951549178
    aero_power_W: 0.1862752652574867
    damping_power_W: 0.0034551798624695164
    input_power_W: 0.18973031220108633
    rotation_amplitude_deg: 69.16441168209666
    alpha_midstroke_deg: 24.53212173210746
    flip_phase_deg: -23.724849661591797
    flip_duration: 0.17800000000000002
    floquet_multipliers:
    - [0.371370513320478, 0.0]
    - [0.06735060930387807, 0.06538578360798639]
    - [0.06735060930387807, -0.06538578360798639]
    - [4.385560194804759e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.005673913786446e-07}
  stable: true
  collocation_multipliers:
  - [0.371370513320478, 0.0]
  - [0.06735060930387807, 0.06538578360798639]
  - [0.06735060930387807, -0.06538578360798639]
  - [4.385560194804759e-07, 0.0]
  arclength: 11.226083294092906
  newton_iterations: 3
- parameter: 13.953859072379963
  frequency_hz: 13.9538590724
  initial_state: [-0.34547580452036897, -0.8894916848935569, 75.38455261345263, -33.509467610820636]
  metrics:
    stroke_amplitude_deg: 57.06657598427095
    mean_lift_N: 0.04207827014847989
    mean_lift_gf: 4.290789428447012
    mean_drag_N: 0.02690625808136719
    lift_to_drag: 1.563884135104593
    lift_coefficient: 1.2589780336367904
    aero_power_W: 0.18633474794864072
    damping_power_W: 0.0035429387593473136
    input_power_W: 0.18987996749738523
    rotation_amplitude_deg: 69.23868022598032
    alpha_midstroke_deg: 24.551772197502505
    flip_phase_deg: -25.37826292950344
    flip_duration: 0.16550000000000004
    floquet_multipliers:
    - [6.121539978257815, 0.0]
    - [0.13342784479068392, 0.11164442714385982]
    - [0.13342784479068392, -0.11164442714385982]
    - [8.024852553582302e-09, 0.0]
    stable: false
    periodicity_residual: 0.004583785446053061
  verification: {status: verified, energy_balance_error: 1.2011743140983142e-05}
  stable: false
  collocation_multipliers:
  - [5.912171711023821, 0.0]
  - [0.13322657968767831, 0.11240961667371115]
  - [0.13322657968767831, -0.11240961667371115]
  - [6.126537398654272e-10, 0.0]
  arclength: 11.331576446274601
  newton_iterations: 7
- parameter: 13.929636462036978
  frequency_hz: 13.929636462
  initial_state: [-0.34176007184577906, -0.8887577939018998, 75.69815999345533, -31.492407650390806]
  metrics:
    stroke_amplitude_deg: 57.2990731613045
    mean_lift_N: 0.04200495421369663
    mean_lift_gf: 4.283313283710199
    mean_drag_N: 0.026730847876967237
    lift_to_drag: 1.5714037357524449
    lift_coefficient: 1.2509453238572776
    aero_power_W: 0.18729477087079388
    damping_power_W: 0.0035681036626986976
    input_power_W: 0.1908651987662898
    rotation_amplitude_deg: 69.26933313605669
    alpha_midstroke_deg: 24.557167396605493
    flip_phase_deg: -26.009257523562237
    flip_duration: 0.16225
    floquet_multipliers:
    - [9.43308972625111, 0.0]
    - [0.1410949450718607, 0.09892090108519885]
    - [0.1410949450718607, -0.09892090108519885]
    - [7.210322995783112e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.217735245733806e-05}
  stable: false
  collocation_multipliers:
  - [9.43308972625111, 0.0]
  - [0.1410949450718607, 0.09892090108519885]
  - [0.1410949450718607, -0.09892090108519885]
  - [7.210322995783112e-10, 0.0]
  arclength: 11.36322439192911
  newton_iterations: 6
- parameter: 13.92366224785238
  frequency_hz: 13.9236622479
  initial_state: [-0.34073902960486724, -0.8885715692257704, 75.7732208386132, -30.938148229730995]
  metrics:
    stroke_amplitude_deg: 57.353512171405015
    mean_lift_N: 0.04198307174283928
    mean_lift_gf: 4.281081892678874
    mean_drag_N: 0.026684522476915384
    lift_to_drag: 1.5733117120292701
    lift_coefficient: 1.2489923731275578
    aero_power_W: 0.18752858655479815
    damping_power_W: 0.0035737266931363766
    input_power_W: 0.19110464861714796
    rotation_amplitude_deg: 69.2780455085138
    alpha_midstroke_deg: 24.59731996609671
    flip_phase_deg: -26.17242262164847
    flip_duration: 0.16175
    floquet_multipliers:
    - [4.426352768355644, 0.0]
    - [0.14499860312168814, 0.08239283208342761]
    - [0.14499860312168814, -0.08239283208342761]
    - [4.423830450606244e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2220368422919608e-05}
  stable: false
  collocation_multipliers:
  - [4.426352768355644, 0.0]
  - [0.14499860312168814, 0.08239283208342761]
  - [0.14499860312168814, -0.08239283208342761]
  - [4.423830450606244e-09, 0.0]
  arclength: 11.371136378342737
  newton_iterations: 4
- parameter: 13.922023333142425
  frequency_hz: 13.9220233331
  initial_state: [-0.34041594940761005, -0.8884221747000289, 75.79015998001672, -30.56388131614834]
  metrics:
    stroke_amplitude_deg: 57.36685282436473
    mean_lift_N: 0.041969194520174447
    mean_lift_gf: 4.27966680978463
    mean_drag_N: 0.02666487740449016
    lift_to_drag: 1.573950402378642
    lift_coefficient: 1.2482927293404864
    aero_power_W: 0.18759029066478763
    damping_power_W: 0.003575599699457718
    input_power_W: 0.19116823034410974
    rotation_amplitude_deg: 69.28117362755503
    alpha_midstroke_deg: 24.50151377689584
    flip_phase_deg: -26.23616441448778
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [2.118081774786058, 0.0]
    - [0.15113344571535206, 0.05253990257540344]
    - [0.15113344571535206, -0.05253990257540344]
    - [1.5266138702380836e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2240422271895286e-05}
  stable: false
  collocation_multipliers:
  - [2.118081774786058, 0.0]
  - [0.15113344571535206, 0.05253990257540344]
  - [0.15113344571535206, -0.05253990257540344]
  - [1.5266138702380836e-08, 0.0]
  arclength: 11.373707773927165
  newton_iterations: 3
- parameter: 13.921671339763218
  frequency_hz: 13.9216713398
  initial_state: [-0.3402722012323771, -0.8881974890233327, 75.78660693944795, -30.050113160301553]
  metrics:
    stroke_amplitude_deg: 57.366721474922606
    mean_lift_N: 0.04195100968459228
    mean_lift_gf: 4.277812472617283
    mean_drag_N: 0.026647262752072673
    lift_to_drag: 1.574308403640042
    lift_coefficient: 1.2478206673120527
    aero_power_W: 0.18759843723606714
    damping_power_W: 0.003576708538922206
    input_power_W: 0.19117748979434432
    rotation_amplitude_deg: 69.28269566451343
    alpha_midstroke_deg: 24.558986347882772
    flip_phase_deg: -26.286555408755763
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [0.5861316287659023, 0.0]
    - [0.32413371600688823, 0.0]
    - [0.07048744220676519, 0.0]
    - [1.1485271046323702e-07, 0.0]
    stable: true
    periodicity_residual: 0.0011905996948129718
  verification: {status: verified, energy_balance_error: 1.226095895227673e-05}
  stable: true
  collocation_multipliers:
  - [0.7094069640140672, 0.0]
  - [0.2832880028101132, 0.0]
  - [0.07878829961251388, 0.0]
  - [5.4852687056236606e-08, 0.0]
  arclength: 11.375379181057044
  newton_iterations: 4
- parameter: 13.923058603815981
  frequency_hz: 13.9230586038
  initial_state: [-0.3403697003145189, -0.8878622508811929, 75.75507110473391, -29.3202445288674]
  metrics:
    stroke_amplitude_deg: 57.34836179946677
    mean_lift_N: 0.04192618463715039
    mean_lift_gf: 4.275281022280839
    mean_drag_N: 0.02663161938825052
    lift_to_drag: 1.5743009850781966
    lift_coefficient: 1.2476322105065807
    aero_power_W: 0.18753422418894006
    damping_power_W: 0.0035768644587404886
    input_power_W: 0.19111343612736942
    rotation_amplitude_deg: 69.28355770353998
    alpha_midstroke_deg: 24.51614221282109
    flip_phase_deg: -26.321068853266134
    flip_duration: 0.16175
    floquet_multipliers:
    - [0.2438890126522645, 0.22115950325041162]
    - [0.2438890126522645, -0.22115950325041162]
    - [0.018841294088818444, 0.0]
    - [6.272860381355663e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.228317451896818e-05}
  stable: true
  collocation_multipliers:
  - [0.2438890126522645, 0.22115950325041162]
  - [0.2438890126522645, -0.22115950325041162]
  - [0.018841294088818444, 0.0]
  - [6.272860381355663e-07, 0.0]
  arclength: 11.377552010325886
  newton_iterations: 2
- parameter: 13.925257801526827
  frequency_hz: 13.9252578015
  initial_state: [-0.3406099000019416, -0.887552509341084, 75.71319712665318, -28.65537239113611]
  metrics:
    stroke_amplitude_deg: 57.322660609381614
    mean_lift_N: 0.041904064649275215
    mean_lift_gf: 4.27302541125412
    mean_drag_N: 0.026622032117980424
    lift_to_drag: 1.574037040582389
    lift_coefficient: 1.2476982168953734
    aero_power_W: 0.1874380275592435
    damping_power_W: 0.0035763157625438775
    input_power_W: 0.1910166928254428
    rotation_amplitude_deg: 69.2817210117924
    alpha_midstroke_deg: 24.601265068392305
    flip_phase_deg: -26.334013954565634
    flip_duration: 0.16175
    floquet_multipliers:
    - [0.18756450164654992, 0.20894962553218807]
    - [0.18756450164654992, -0.20894962553218807]
    - [9.688502641780144e-05, 9.649865401013667e-05]
    - [9.688502641780144e-05, -9.649865401013667e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.22999912766305e-05}
  stable: true
  collocation_multipliers:
  - [0.18756450164654992, 0.20894962553218807]
  - [0.18756450164654992, -0.20894962553218807]
  - [9.688502641780144e-05, 9.649865401013667e-05]
  - [9.688502641780144e-05, -9.649865401013667e-05]
  arclength: 11.38037668837538
  newton_iterations: 2
- parameter: 13.928268199736852
  frequency_hz: 13.9282681997
  initial_state: [-0.3409668987095759, -0.887207720137114, 75.658727578229, -27.911467367834497]
  metrics:
    stroke_amplitude_deg: 57.28872958783418
    mean_lift_N: 0.04187966371594838
    mean_lift_gf: 4.270537208521604
    mean_drag_N: 0.02661406514601241
    lift_to_drag: 1.573591388094397
    lift_coefficient: 1.247909617903936
    aero_power_W: 0.18730848587635143
    damping_power_W: 0.003575302585255371
    input_power_W: 0.19088613956564296
    rotation_amplitude_deg: 69.2817886023756
    alpha_midstroke_deg: 24.566304608356933
    flip_phase_deg: -26.33760527454324
    flip_duration: 0.162
    floquet_multipliers:
    - [0.1678353724118009, 0.1944946740143376]
    - [0.1678353724118009, -0.1944946740143376]
    - [0.006009508693355219, 0.0]
    - [3.962354859461813e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2316787596552084e-05}
  stable: true
  collocation_multipliers:
  - [0.1678353724118009, 0.1944946740143376]
  - [0.1678353724118009, -0.1944946740143376]
  - [0.006009508693355219, 0.0]
  - [3.962354859461813e-06, 0.0]
  arclength: 11.384048769839724
  newton_iterations: 2
- parameter: 13.932265695666791
  frequency_hz: 13.9322656957
  initial_state: [-0.3414591378357528, -0.8868053349663231, 75.58818653806208, -27.030130336712606]
  metrics:
    stroke_amplitude_deg: 57.24442377366222
    mean_lift_N: 0.041850992672098915
    mean_lift_gf: 4.267613575695973
    mean_drag_N: 0.026606777449334068
    lift_to_drag: 1.5729448164774418
    lift_coefficient: 1.2482697966193677
    aero_power_W: 0.1871376793127322
    damping_power_W: 0.0035737941165072387
    input_power_W: 0.19071382591004657
    rotation_amplitude_deg: 69.27833522404445
    alpha_midstroke_deg: 24.55111326245484
    flip_phase_deg: -26.333316377848774
    flip_duration: 0.16225
    floquet_multipliers:
    - [0.15914701173392376, 0.18474232582847344]
    - [0.15914701173392376, -0.18474232582847344]
    - [0.02611270313373421, 0.0]
    - [1.0633133189857967e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.233513509522802e-05}
  stable: true
  collocation_multipliers:
  - [0.15914701173392376, 0.18474232582847344]
  - [0.15914701173392376, -0.18474232582847344]
  - [0.02611270313373421, 0.0]
  - [1.0633133189857967e-06, 0.0]
  arclength: 11.388822475743371
  newton_iterations: 2
- parameter: 13.937518832996945
  frequency_hz: 13.937518833
  initial_state: [-0.3421192264620377, -0.8863262163846439, 75.4968739833077, -25.953943297956997]
  metrics:
    stroke_amplitude_deg: 57.18688933165139
    mean_lift_N: 0.041816168746673384
    mean_lift_gf: 4.264062523560378
    mean_drag_N: 0.026599723974008775
    lift_to_drag: 1.5720527321085347
    lift_coefficient: 1.2488001110919307
    aero_power_W: 0.18691411059627447
    damping_power_W: 0.0035716914957425257
    input_power_W: 0.19048815580705733
    rotation_amplitude_deg: 69.27626287543191
    alpha_midstroke_deg: 24.563169504375438
    flip_phase_deg: -26.320528929343823
    flip_duration: 0.163
    floquet_multipliers:
    - [0.15463588836841213, 0.17827279312032238]
    - [0.15463588836841213, -0.17827279312032238]
    - [0.052083514837050246, 0.0]
    - [5.933079549610734e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2356227768406012e-05}
  stable: true
  collocation_multipliers:
  - [0.15463588836841213, 0.17827279312032238]
  - [0.15463588836841213, -0.17827279312032238]
  - [0.052083514837050246, 0.0]
  - [5.933079549610734e-07, 0.0]
  arclength: 11.395028293418111
  newton_iterations: 2
- parameter: 13.944393869822314
  frequency_hz: 13.9443938698
  initial_state: [-0.3429934531929847, -0.88575382267661, 75.37899093257451, -24.61439308914388]
  metrics:
    stroke_amplitude_deg: 57.11240725188529
    mean_lift_N: 0.04177311093246024
    mean_lift_gf: 4.259671848435525
    mean_drag_N: 0.026592670611426002
    lift_to_drag: 1.57085053783623
    lift_coefficient: 1.249537160716531
    aero_power_W: 0.18662327992963976
    damping_power_W: 0.0035688556132366495
    input_power_W: 0.1901944903620783
    rotation_amplitude_deg: 69.2729201875287
    alpha_midstroke_deg: 24.61152598587685
    flip_phase_deg: -26.29794232616238
    flip_duration: 0.1635
    floquet_multipliers:
    - [0.1498127909490904, 0.17415671620732412]
    - [0.1498127909490904, -0.17415671620732412]
    - [0.07868044049074376, 0.0]
    - [3.58174551540844e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2381111552790394e-05}
  stable: true
  collocation_multipliers:
  - [0.1498127909490904, 0.17415671620732412]
  - [0.1498127909490904, -0.17415671620732412]
  - [0.07868044049074376, 0.0]
  - [3.58174551540844e-07, 0.0]
  arclength: 11.403095856395273
  newton_iterations: 2
- parameter: 13.953359399704416
  frequency_hz: 13.9533593997
  initial_state: [-0.34413820712963517, -0.8850673035774166, 75.22580553609093, -22.92680081835296]
  metrics:
    stroke_amplitude_deg: 57.01555112677224
    mean_lift_N: 0.041718748119305864
    mean_lift_gf: 4.2541283842398645
    mean_drag_N: 0.026585152111045045
    lift_to_drag: 1.5692499311287909
    lift_coefficient: 1.2505458646588523
    aero_power_W: 0.1862431990798157
    damping_power_W: 0.0035650749540994692
    input_power_W: 0.18981062991716033
    rotation_amplitude_deg: 69.26718861926592
    alpha_midstroke_deg: 24.575931754520482
    flip_phase_deg: -26.262979837974754
    flip_duration: 0.1645
    floquet_multipliers:
    - [0.1503292020804448, 0.17096882958582324]
    - [0.1503292020804448, -0.17096882958582324]
    - [0.10266332726244705, 0.0]
    - [3.494791196185496e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.241175610754558e-05}
  stable: true
  collocation_multipliers:
  - [0.1503292020804448, 0.17096882958582324]
  - [0.1503292020804448, -0.17096882958582324]
  - [0.10266332726244705, 0.0]
  - [3.494791196185496e-07, 0.0]
  arclength: 11.413583688265586
  newton_iterations: 2
- parameter: 13.965039026633502
  frequency_hz: 13.9650390266
  initial_state: [-0.34562963551529463, -0.8842540402195928, 75.02704850109288, -20.780107588373394]
  metrics:
    stroke_amplitude_deg: 56.88996292380783
    mean_lift_N: 0.04164950322143777
    mean_lift_gf: 4.247067369737654
    mean_drag_N: 0.02657677005347342
    lift_to_drag: 1.5671393904389987
    lift_coefficient: 1.2518917803322853
    aero_power_W: 0.18574816726487475
    damping_power_W: 0.0035601031678922875
    input_power_W: 0.18931062735488433
    rotation_amplitude_deg: 69.26137151592945
    alpha_midstroke_deg: 24.60331972201308
    flip_phase_deg: -26.21252856190349
    flip_duration: 0.16550000000000004
    floquet_multipliers:
    - [0.14925687776900526, 0.16871644686803558]
    - [0.14925687776900526, -0.16871644686803558]
    - [0.12391827466744788, 0.0]
    - [3.193946283820057e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2450025390633709e-05}
  stable: true
  collocation_multipliers:
  - [0.14925687776900526, 0.16871644686803558]
  - [0.14925687776900526, -0.16871644686803558]
  - [0.12391827466744788, 0.0]
  - [3.193946283820057e-07, 0.0]
  arclength: 11.42721786969699
  newton_iterations: 2
- parameter: 13.980249272842787
  frequency_hz: 13.9802492728
  initial_state: [-0.34756627382446725, -0.883320173014968, 74.77004558540627, -18.028497804073808]
  metrics:
    stroke_amplitude_deg: 56.72769806604623
    mean_lift_N: 0.04156080740612761
    mean_lift_gf: 4.238022913648148
    mean_drag_N: 0.026567084836182076
    lift_to_drag: 1.5643721417837073
    lift_coefficient: 1.2536502607429565
    aero_power_W: 0.18510568516795073
    damping_power_W: 0.0035536446246087067
    input_power_W: 0.18866168770092567
    rotation_amplitude_deg: 69.25163288973258
    alpha_midstroke_deg: 24.581125770260606
    flip_phase_deg: -26.14273888314457
    flip_duration: 0.167125
    floquet_multipliers:
    - [0.14834362958634706, 0.1675394237747034]
    - [0.14834362958634706, -0.1675394237747034]
    - [0.13921744953769946, 0.0]
    - [2.8862414783325644e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2498077351961844e-05}
  stable: true
  collocation_multipliers:
  - [0.14834362958634706, 0.1675394237747034]
  - [0.14834362958634706, -0.1675394237747034]
  - [0.13921744953769946, 0.0]
  - [2.8862414783325644e-07, 0.0]
  arclength: 11.444942305557818
  newton_iterations: 2
- parameter: 14.000020448308659
  frequency_hz: 14.0000204483
  initial_state: [-0.3500609134073725, -0.8822801872087319, 74.43580675259423, -14.486430013133074]
  metrics:
    stroke_amplitude_deg: 56.517272417514285
    mean_lift_N: 0.041445844228193716
    mean_lift_gf: 4.226299932004682
    mean_drag_N: 0.026555001341920355
    lift_to_drag: 1.5607547404927569
    lift_coefficient: 1.255954288516143
    aero_power_W: 0.18426788684914072
    damping_power_W: 0.003545276887877628
    input_power_W: 0.18781552276931232
    rotation_amplitude_deg: 69.24134371563575
    alpha_midstroke_deg: 24.535462561502968
    flip_phase_deg: -26.047542434685756
    flip_duration: 0.16925
    floquet_multipliers:
    - [0.14638570191702904, 0.1666109565882907]
    - [0.14638570191702904, -0.1666109565882907]
    - [0.15191469789223924, 0.0]
    - [2.3160172531673912e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2560369128106414e-05}
  stable: true
  collocation_multipliers:
  - [0.14638570191702904, 0.1666109565882907]
  - [0.14638570191702904, -0.1666109565882907]
  - [0.15191469789223924, 0.0]
  - [2.3160172531673912e-07, 0.0]
  arclength: 11.467984072176893
  newton_iterations: 2
- parameter: 14.025706879518884
  frequency_hz: 14.0257068795
  initial_state: [-0.3532608096963518, -0.8812116210799993, 74.00146675940084, -9.905068891043577]
  metrics:
    stroke_amplitude_deg: 56.244763843349254
    mean_lift_N: 0.04129580656487856
    mean_lift_gf: 4.211000348220703
    mean_drag_N: 0.02653898475939117
    lift_to_drag: 1.556043192280198
    lift_coefficient: 1.258939360703593
    aero_power_W: 0.18317597574699684
    damping_power_W: 0.0035345454172103583
    input_power_W: 0.1867128815688726
    rotation_amplitude_deg: 69.22629951599998
    alpha_midstroke_deg: 24.62947556584464
    flip_phase_deg: -25.91998358604052
    flip_duration: 0.17225
    floquet_multipliers:
    - [0.1471826182637384, 0.16607611964891328]
    - [0.1471826182637384, -0.16607611964891328]
    - [0.15915044655390387, 0.0]
    - [2.86976688900145e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2641895114985612e-05}
  stable: true
  collocation_multipliers:
  - [0.1471826182637384, 0.16607611964891328]
  - [0.1471826182637384, -0.16607611964891328]
  - [0.15915044655390387, 0.0]
  - [2.86976688900145e-07, 0.0]
  arclength: 11.497938368781691
  newton_iterations: 2
- parameter: 14.05908752526554
  frequency_hz: 14.0590875253
  initial_state: [-0.3573506988214026, -0.8803029898411138, 73.43997812811999, -3.9464860367612866]
  metrics:
    stroke_amplitude_deg: 55.89402144981787
    mean_lift_N: 0.04109954876625106
    mean_lift_gf: 4.1909876223023215
    mean_drag_N: 0.02651684282009605
    lift_to_drag: 1.5499412597906779
    lift_coefficient: 1.2627129692484225
    aero_power_W: 0.18175991271692457
    damping_power_W: 0.003521007318003123
    input_power_W: 0.18528328198346058
    rotation_amplitude_deg: 69.20631206377789
    alpha_midstroke_deg: 24.64542139692571
    flip_phase_deg: -25.752621634667992
    flip_duration: 0.17625000000000002
    floquet_multipliers:
    - [0.1467228977975944, 0.16581787153517463]
    - [0.1467228977975944, -0.16581787153517463]
    - [0.16268040164074074, 0.0]
    - [3.015299476811174e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2747769294704803e-05}
  stable: true
  collocation_multipliers:
  - [0.1467228977975944, 0.16581787153517463]
  - [0.1467228977975944, -0.16581787153517463]
  - [0.16268040164074074, 0.0]
  - [3.015299476811174e-07, 0.0]
  arclength: 11.536878954367928
  newton_iterations: 2
- parameter: 14.10235368026159
  frequency_hz: 14.1023536803
  initial_state: [-0.36251588051690165, -0.8798699326982216, 72.7096319360256, 3.8195757637924457]
  metrics:
    stroke_amplitude_deg: 55.440887860194685
    mean_lift_N: 0.0408397336650698
    mean_lift_gf: 4.164493855197218
    mean_drag_N: 0.02648407245534609
    lift_to_drag: 1.5420488572491375
    lift_coefficient: 1.2675115171984606
    aero_power_W: 0.17991225849977285
    damping_power_W: 0.003504067625257886
    input_power_W: 0.1834186903754731
    rotation_amplitude_deg: 69.18117979124517
    alpha_midstroke_deg: 24.642684815831977
    flip_phase_deg: -25.533411676984148
    flip_duration: 0.182375
    floquet_multipliers:
    - [0.14647439103021737, 0.16579130863802075]
    - [0.14647439103021737, -0.16579130863802075]
    - [0.16077976658655682, 0.0]
    - [3.364992052801074e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2889910169531602e-05}
  stable: true
  collocation_multipliers:
  - [0.14647439103021737, 0.16579130863802075]
  - [0.14647439103021737, -0.16579130863802075]
  - [0.16077976658655682, 0.0]
  - [3.364992052801074e-07, 0.0]
  arclength: 11.587501715630037
  newton_iterations: 2
- parameter: 14.158351041680568
  frequency_hz: 14.1583510417
  initial_state: [-0.36898311189037636, -0.8805765580375808, 71.76251400322785, 14.004751757406193]
  metrics:
    stroke_amplitude_deg: 54.85807364863237
    mean_lift_N: 0.04049345005210163
    mean_lift_gf: 4.129182753753996
    mean_drag_N: 0.026433524761346968
    lift_to_drag: 1.531897483127718
    lift_coefficient: 1.2734763766035346
    aero_power_W: 0.1775055924366373
    damping_power_W: 0.00348345349020219
    input_power_W: 0.1809914134899307
    rotation_amplitude_deg: 69.14991533726842
    alpha_midstroke_deg: 24.571870720516305
    flip_phase_deg: -25.251765574248196
    flip_duration: 0.19137500000000002
    floquet_multipliers:
    - [0.14653540816577398, 0.16573707110965372]
    - [0.14653540816577398, -0.16573707110965372]
    - [0.15222729938888865, 0.0]
    - [4.060899922189627e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.308107962447147e-05}
  stable: true
  collocation_multipliers:
  - [0.14653540816577398, 0.16573707110965372]
  - [0.14653540816577398, -0.16573707110965372]
  - [0.15222729938888865, 0.0]
  - [4.060899922189627e-07, 0.0]
  arclength: 11.653311305270776
  newton_iterations: 2
- parameter: 14.230670724364792
  frequency_hz: 14.2306707244
  initial_state: [-0.376997222636581, -0.8837097617648987, 70.54280224281723, 27.502068587463256]
  metrics:
    stroke_amplitude_deg: 54.11497287646682
    mean_lift_N: 0.04002888740940682
    mean_lift_gf: 4.08181054788402
    mean_drag_N: 0.026352645930495373
    lift_to_drag: 1.5189703347049965
    lift_coefficient: 1.280561558240806
    aero_power_W: 0.17438593561346943
    damping_power_W: 0.003459642612760347
    input_power_W: 0.17784794964175296
    rotation_amplitude_deg: 69.10960554636927
    alpha_midstroke_deg: 24.543045823202057
    flip_phase_deg: -24.903023844991267
    flip_duration: 0.20362500000000003
    floquet_multipliers:
    - [0.14494916430211258, 0.16560871100438643]
    - [0.14494916430211258, -0.16560871100438643]
    - [0.13362880848765332, 0.0]
    - [3.8196306501663437e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.333394918500621e-05}
  stable: true
  collocation_multipliers:
  - [0.14494916430211258, 0.16560871100438643]
  - [0.14494916430211258, -0.16560871100438643]
  - [0.13362880848765332, 0.0]
  - [3.8196306501663437e-07, 0.0]
  arclength: 11.738863771803738
  newton_iterations: 2
- parameter: 14.323287240263731
  frequency_hz: 14.3232872403
  initial_state: [-0.3867148604427537, -0.891621996907437, 68.97540201413413, 45.671981664283486]
  metrics:
    stroke_amplitude_deg: 53.17209912623875
    mean_lift_N: 0.03939560574224525
    mean_lift_gf: 4.017233789545386
    mean_drag_N: 0.026216260507727962
    lift_to_drag: 1.5027164431262925
    lift_coefficient: 1.2885679926133085
    aero_power_W: 0.17033731968388968
    damping_power_W: 0.0034347697436399737
    input_power_W: 0.1737744645084197
    rotation_amplitude_deg: 69.06079498870163
    alpha_midstroke_deg: 24.590365783900374
    flip_phase_deg: -24.494997346933268
    flip_duration: 0.21050000000000002
    floquet_multipliers:
    - [0.1439403686283957, 0.16457320775819423]
    - [0.1439403686283957, -0.16457320775819423]
    - [0.098628119534696, 0.0]
    - [3.4849879223824606e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3667605863587254e-05}
  stable: true
  collocation_multipliers:
  - [0.1439403686283957, 0.16457320775819423]
  - [0.1439403686283957, -0.16457320775819423]
  - [0.098628119534696, 0.0]
  - [3.4849879223824606e-07, 0.0]
  arclength: 11.850081978296588
  newton_iterations: 2
- parameter: 14.439702166760286
  frequency_hz: 14.4397021668
  initial_state: [-0.3982156385369806, -0.9094861769080518, 67.009254486497, 71.1717808821853]
  metrics:
    stroke_amplitude_deg: 52.004744303185014
    mean_lift_N: 0.03851797634001269
    mean_lift_gf: 3.9277404965011176
    mean_drag_N: 0.025972677325554607
    lift_to_drag: 1.4830190918405903
    lift_coefficient: 1.295906389941271
    aero_power_W: 0.1651548031463018
    damping_power_W: 0.003416792946151882
    input_power_W: 0.16857396523655827
    rotation_amplitude_deg: 69.00707119350538
    alpha_midstroke_deg: 24.604353898855905
    flip_phase_deg: -24.110676846930545
    flip_duration: 0.20825000000000002
    floquet_multipliers:
    - [0.15433306294045857, 0.15790027991691086]
    - [0.15433306294045857, -0.15790027991691086]
    - [0.03980459232819698, 0.0]
    - [2.6755851876690425e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.405403320296546e-05}
  stable: true
  collocation_multipliers:
  - [0.15433306294045857, 0.15790027991691086]
  - [0.15433306294045857, -0.15790027991691086]
  - [0.03980459232819698, 0.0]
  - [2.6755851876690425e-06, 0.0]
  arclength: 11.994665646737294
  newton_iterations: 3
- parameter: 14.573459589041734
  frequency_hz: 14.573459589
  initial_state: [-0.41107179327421806, -0.9522935840972174, 64.81002104546275, 111.84082630740278]
  metrics:
    stroke_amplitude_deg: 50.692168323179686
    mean_lift_N: 0.037259302736403606
    mean_lift_gf: 3.7993915084563645
    mean_drag_N: 0.025475352246938514
    lift_to_drag: 1.4625628087588551
    lift_coefficient: 1.2952101402408316
    aero_power_W: 0.15896100633253318
    damping_power_W: 0.0034361368957664213
    input_power_W: 0.16239001103144382
    rotation_amplitude_deg: 68.96976904492752
    alpha_midstroke_deg: 24.632365499273977
    flip_phase_deg: -24.205178696790895
    flip_duration: 0.19675000000000004
    floquet_multipliers:
    - [0.17305636983874442, 0.07479786099186261]
    - [0.17305636983874442, -0.07479786099186261]
    - [0.027657221883216735, 0.0]
    - [2.820045621477628e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.392016978435473e-05}
  stable: true
  collocation_multipliers:
  - [0.17305636983874442, 0.07479786099186261]
  - [0.17305636983874442, -0.07479786099186261]
  - [0.027657221883216735, 0.0]
  - [2.820045621477628e-06, 0.0]
  arclength: 12.182624415710212
  newton_iterations: 5
- parameter: 14.609204544734393
  frequency_hz: 14.6092045447
  initial_state: [-0.4162902973038727, -1.0076973100323834, 64.45955500484085, 152.46467527956614]
  metrics:
    stroke_amplitude_deg: 50.3738030342946
    mean_lift_N: 0.036396323559410824
    mean_lift_gf: 3.7113921226321755
    mean_drag_N: 0.024864002914819973
    lift_to_drag: 1.4638159303672342
    lift_coefficient: 1.274992028590759
    aero_power_W: 0.1569866056755641
    damping_power_W: 0.003514320027909962
    input_power_W: 0.1604933348897822
    rotation_amplitude_deg: 69.0123278358981
    alpha_midstroke_deg: 24.688567993432006
    flip_phase_deg: -25.573923396313514
    flip_duration: 0.18250000000000002
    floquet_multipliers:
    - [1.6187357914442826, 0.0]
    - [0.09168560702943299, 0.16389778259207238]
    - [0.09168560702943299, -0.16389778259207238]
    - [1.51242048770471e-07, 0.0]
    stable: false
    periodicity_residual: 0.007732490664658681
  verification: {status: verified, energy_balance_error: -4.729675345754009e-05}
  stable: false
  collocation_multipliers:
  - [1.64392428676148, 0.0]
  - [0.09290665236083634, 0.16471189689160337]
  - [0.09290665236083634, -0.16471189689160337]
  - [1.7165566535629828e-07, 0.0]
  arclength: 12.304797615542608
  newton_iterations: 4
- parameter: 14.568369262008769
  frequency_hz: 14.568369262
  initial_state: [-0.41437706106887545, -1.0417945364827823, 65.43199277880211, 175.7613317276551]
  metrics:
    stroke_amplitude_deg: 50.79310236983286
    mean_lift_N: 0.03615699724782513
    mean_lift_gf: 3.686987630620562
    mean_drag_N: 0.024438941498604833
    lift_to_drag: 1.4794829493695238
    lift_coefficient: 1.2527764074491352
    aero_power_W: 0.15865175661333114
    damping_power_W: 0.003582267289975182
    input_power_W: 0.16222763413663413
    rotation_amplitude_deg: 69.08328703309341
    alpha_midstroke_deg: 24.7198192507582
    flip_phase_deg: -27.146771375579906
    flip_duration: 0.17375000000000002
    floquet_multipliers:
    - [11.174644103838407, 0.0]
    - [0.12063446173340275, 0.1601711365111477]
    - [0.12063446173340275, -0.1601711365111477]
    - [9.566405589909945e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.9387658620546245e-05}
  stable: false
  collocation_multipliers:
  - [11.174644103838407, 0.0]
  - [0.12063446173340275, 0.1601711365111477]
  - [0.12063446173340275, -0.1601711365111477]
  - [9.566405589909945e-09, 0.0]
  arclength: 12.384210195433665
  newton_iterations: 6
- parameter: 14.53840661063471
  frequency_hz: 14.5384066106
  initial_state: [-0.4121266643624943, -1.0542837727416363, 66.06869911259693, 184.4060147888004]
  metrics:
    stroke_amplitude_deg: 51.087161854708
    mean_lift_N: 0.0361176704458527
    mean_lift_gf: 3.6829774128629755
    mean_drag_N: 0.024251845899560462
    lift_to_drag: 1.4892751090137553
    lift_coefficient: 1.2421531005740762
    aero_power_W: 0.15995994365080504
    damping_power_W: 0.003610956297050567
    input_power_W: 0.16356440705739853
    rotation_amplitude_deg: 69.11883411399863
    alpha_midstroke_deg: 24.77222027649573
    flip_phase_deg: -27.933357114219135
    flip_duration: 0.17049999999999998
    floquet_multipliers:
    - [11.279232955711652, 0.0]
    - [0.13165390707012392, 0.14489217722461453]
    - [0.13165390707012392, -0.14489217722461453]
    - [9.716901357982216e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.969623082364919e-05}
  stable: false
  collocation_multipliers:
  - [11.279232955711652, 0.0]
  - [0.13165390707012392, 0.14489217722461453]
  - [0.13165390707012392, -0.14489217722461453]
  - [9.716901357982216e-09, 0.0]
  arclength: 12.423916485379195
  newton_iterations: 6
- parameter: 14.53488879399723
  frequency_hz: 14.534888794
  initial_state: [-0.41179325861521243, -1.0561997140033095, 66.1491447104156, 185.68978571376388]
  metrics:
    stroke_amplitude_deg: 51.12053286782539
    mean_lift_N: 0.03610847621075591
    mean_lift_gf: 3.6820398618035632
    mean_drag_N: 0.024225330553500214
    lift_to_drag: 1.4905256351822516
    lift_coefficient: 1.2408165047185198
    aero_power_W: 0.16011816065431572
    damping_power_W: 0.0036141909018929906
    input_power_W: 0.16372584251512357
    rotation_amplitude_deg: 69.12436865429001
    alpha_midstroke_deg: 24.80673616430106
    flip_phase_deg: -28.040063925966937
    flip_duration: 0.17025
    floquet_multipliers:
    - [5.506094902502069, 0.0]
    - [0.13935149037961686, 0.1308306130595213]
    - [0.13935149037961686, -0.1308306130595213]
    - [2.5889425647993685e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.9755734251581067e-05}
  stable: false
  collocation_multipliers:
  - [5.506094902502069, 0.0]
  - [0.13935149037961686, 0.1308306130595213]
  - [0.13935149037961686, -0.1308306130595213]
  - [2.5889425647993685e-08, 0.0]
  arclength: 12.428879771622386
  newton_iterations: 3
- parameter: 14.533112875757531
  frequency_hz: 14.5331128758
  initial_state: [-0.41155275125970553, -1.058072272460362, 66.19898499701142, 186.89466752836273]
  metrics:
    stroke_amplitude_deg: 51.1357794777614
    mean_lift_N: 0.036094743344648586
    mean_lift_gf: 3.6806394991815337
    mean_drag_N: 0.0242032108898129
    lift_to_drag: 1.4913204495458416
    lift_coefficient: 1.2399080370859732
    aero_power_W: 0.1602011316257431
    damping_power_W: 0.00361611595134463
    input_power_W: 0.16381072261334895
    rotation_amplitude_deg: 69.12724998982536
    alpha_midstroke_deg: 24.737551064401842
    flip_phase_deg: -28.121333756560652
    flip_duration: 0.16975
    floquet_multipliers:
    - [1.7375432219204494, 0.0]
    - [0.16692468400177604, 0.07679193476675876]
    - [0.16692468400177604, -0.07679193476675876]
    - [1.242389691446136e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.9832335970930324e-05}
  stable: false
  collocation_multipliers:
  - [1.7375432219204494, 0.0]
  - [0.16692468400177604, 0.07679193476675876]
  - [0.16692468400177604, -0.07679193476675876]
  - [1.242389691446136e-07, 0.0]
  arclength: 12.43210590768046
  newton_iterations: 4
- parameter: 14.5336093753943
  frequency_hz: 14.5336093754
  initial_state: [-0.4114219646190636, -1.0601747659515117, 66.21148584866316, 188.17246128946837]
  metrics:
    stroke_amplitude_deg: 51.12698573708766
    mean_lift_N: 0.036072224375646396
    mean_lift_gf: 3.6783432034024255
    mean_drag_N: 0.024184169216061393
    lift_to_drag: 1.491563512204083
    lift_coefficient: 1.2394760803676317
    aero_power_W: 0.16018588424095295
    damping_power_W: 0.0036165000731830576
    input_power_W: 0.163795841264738
    rotation_amplitude_deg: 69.12703913521008
    alpha_midstroke_deg: 24.816838567608684
    flip_phase_deg: -28.17770210599664
    flip_duration: 0.16999999999999998
    floquet_multipliers:
    - [0.3054165127037135, 0.3237371853414027]
    - [0.3054165127037135, -0.3237371853414027]
    - [0.04530465087177089, 0.0]
    - [1.0917327929748496e-06, 0.0]
    stable: true
    periodicity_residual: 0.0017272815863765847
  verification: {status: verified, energy_balance_error: -3.994637072273449e-05}
  stable: true
  collocation_multipliers:
  - [0.2856078267716844, 0.3278788634070217]
  - [0.2856078267716844, -0.3278788634070217]
  - [0.04044858188470777, 0.0]
  - [1.0530595635307558e-06, 0.0]
  arclength: 12.434202896118208
  newton_iterations: 4
- parameter: 14.535671754093748
  frequency_hz: 14.5356717541
  initial_state: [-0.41141439423094567, -1.0618452142347576, 66.19244830477639, 189.13612175812017]
  metrics:
    stroke_amplitude_deg: 51.1028188312101
    mean_lift_N: 0.036049719476308965
    mean_lift_gf: 3.6760483423298442
    mean_drag_N: 0.024173001692634144
    lift_to_drag: 1.4913215964939028
    lift_coefficient: 1.2395228395219227
    aero_power_W: 0.16010147281647014
    damping_power_W: 0.0036156412068205123
    input_power_W: 0.16371055641946597
    rotation_amplitude_deg: 69.12793711668907
    alpha_midstroke_deg: 24.77699258481196
    flip_phase_deg: -28.19899826732493
    flip_duration: 0.170375
    floquet_multipliers:
    - [0.1610748901911605, 0.3117516089560072]
    - [0.1610748901911605, -0.3117516089560072]
    - [0.0027521729061807396, 0.0]
    - [2.7907739238106603e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.00560841530417e-05}
  stable: true
  collocation_multipliers:
  - [0.1610748901911605, 0.3117516089560072]
  - [0.1610748901911605, -0.3117516089560072]
  - [0.0027521729061807396, 0.0]
  - [2.7907739238106603e-05, 0.0]
  arclength: 12.43692898108728
  newton_iterations: 2
- parameter: 14.538624784573962
  frequency_hz: 14.5386247846
  initial_state: [-0.4114651025050855, -1.063437192411441, 66.15712876856624, 190.0224293931531]
  metrics:
    stroke_amplitude_deg: 51.06966910869304
    mean_lift_N: 0.03602553773427102
    mean_lift_gf: 3.67358249088843
    mean_drag_N: 0.024164707928372768
    lift_to_drag: 1.4908327400875379
    lift_coefficient: 1.2397961932524066
    aero_power_W: 0.15997816417745542
    damping_power_W: 0.003614143546524883
    input_power_W: 0.16358573609751212
    rotation_amplitude_deg: 69.12508519874643
    alpha_midstroke_deg: 24.742932962837173
    flip_phase_deg: -28.205304127119145
    flip_duration: 0.17049999999999998
    floquet_multipliers:
    - [0.12967100163199302, 0.2833275272422759]
    - [0.12967100163199302, -0.2833275272422759]
    - [0.002706776739605807, 0.0]
    - [3.777698245517136e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.0172368477556086e-05}
  stable: true
  collocation_multipliers:
  - [0.12967100163199302, 0.2833275272422759]
  - [0.12967100163199302, -0.2833275272422759]
  - [0.002706776739605807, 0.0]
  - [3.777698245517136e-05, 0.0]
  arclength: 12.440472891547076
  newton_iterations: 2
- parameter: 14.54258515229521
  frequency_hz: 14.5425851523
  initial_state: [-0.41156413445789547, -1.0651697196570666, 66.10573641847002, 190.96095733506937]
  metrics:
    stroke_amplitude_deg: 51.02598278187505
    mean_lift_N: 0.03599717026259932
    mean_lift_gf: 3.6706898138099473
    mean_drag_N: 0.024157465543217585
    lift_to_drag: 1.4901054168203431
    lift_coefficient: 1.2402663079771608
    aero_power_W: 0.1598116492125458
    damping_power_W: 0.003612006694272273
    input_power_W: 0.16341706885704493
    rotation_amplitude_deg: 69.12421884434785
    alpha_midstroke_deg: 24.72343426432676
    flip_phase_deg: -28.201490574411803
    flip_duration: 0.171
    floquet_multipliers:
    - [0.1187753829262201, 0.2659264616611117]
    - [0.1187753829262201, -0.2659264616611117]
    - [0.02173838352127817, 0.0]
    - [5.573134181988525e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.030821149342827e-05}
  stable: true
  collocation_multipliers:
  - [0.1187753829262201, 0.2659264616611117]
  - [0.1187753829262201, -0.2659264616611117]
  - [0.02173838352127817, 0.0]
  - [5.573134181988525e-06, 0.0]
  arclength: 12.44507997514481
  newton_iterations: 2
- parameter: 14.547804570381272
  frequency_hz: 14.5478045704
  initial_state: [-0.4117162786485077, -1.0671727787177883, 66.03515475873311, 192.02130196542805]
  metrics:
    stroke_amplitude_deg: 50.96893287297022
    mean_lift_N: 0.03596256130582081
    mean_lift_gf: 3.6671606823758176
    mean_drag_N: 0.024150597799448503
    lift_to_drag: 1.4890961128358504
    lift_coefficient: 1.2409582995678443
    aero_power_W: 0.15959130265712157
    damping_power_W: 0.0036091065335396894
    input_power_W: 0.16319380411001772
    rotation_amplitude_deg: 69.11937298991305
    alpha_midstroke_deg: 24.725354689475036
    flip_phase_deg: -28.18788814479213
    flip_duration: 0.1715
    floquet_multipliers:
    - [0.11419112219345912, 0.25521337255911614]
    - [0.11419112219345912, -0.25521337255911614]
    - [0.04797100308104053, 0.0]
    - [2.8127415740753364e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.047384445485029e-05}
  stable: true
  collocation_multipliers:
  - [0.11419112219345912, 0.25521337255911614]
  - [0.11419112219345912, -0.25521337255911614]
  - [0.04797100308104053, 0.0]
  - [2.8127415740753364e-06, 0.0]
  arclength: 12.451069183821861
  newton_iterations: 2
- parameter: 14.554639164039372
  frequency_hz: 14.554639164
  initial_state: [-0.4119314512262404, -1.0695744012958723, 65.94065376571578, 193.2669422642806]
  metrics:
    stroke_amplitude_deg: 50.89483781706695
    mean_lift_N: 0.03591951378078577
    mean_lift_gf: 3.662771056455137
    mean_drag_N: 0.024143734670476966
    lift_to_drag: 1.487736436430784
    lift_coefficient: 1.241917265970783
    aero_power_W: 0.1593025367423251
    damping_power_W: 0.0036052514868441456
    input_power_W: 0.16290116125762266
    rotation_amplitude_deg: 69.11649229495312
    alpha_midstroke_deg: 24.756345055227598
    flip_phase_deg: -28.163193515829846
    flip_duration: 0.17250000000000001
    floquet_multipliers:
    - [0.11186221282756718, 0.24832235348964804]
    - [0.11186221282756718, -0.24832235348964804]
    - [0.07475625893891993, 0.0]
    - [1.9512869689426426e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.068093496347708e-05}
  stable: true
  collocation_multipliers:
  - [0.11186221282756718, 0.24832235348964804]
  - [0.11186221282756718, -0.24832235348964804]
  - [0.07475625893891993, 0.0]
  - [1.9512869689426426e-06, 0.0]
  arclength: 12.45885515510203
  newton_iterations: 2
- parameter: 14.563561929895156
  frequency_hz: 14.5635619299
  initial_state: [-0.41222530264071433, -1.072525607410675, 65.8154972491029, 194.76871788193324]
  metrics:
    stroke_amplitude_deg: 50.79864500829841
    mean_lift_N: 0.03586512017711261
    mean_lift_gf: 3.657224452500355
    mean_drag_N: 0.0241364877195113
    lift_to_drag: 1.4859295434322946
    lift_coefficient: 1.2432125665147802
    aero_power_W: 0.1589253479581664
    damping_power_W: 0.003600184547081687
    input_power_W: 0.16251887825276687
    rotation_amplitude_deg: 69.11111758480254
    alpha_midstroke_deg: 24.82613705355592
    flip_phase_deg: -28.124995100484384
    flip_duration: 0.17325000000000002
    floquet_multipliers:
    - [0.1106411452410789, 0.24365557636956972]
    - [0.1106411452410789, -0.24365557636956972]
    - [0.09912563806130088, 0.0]
    - [1.585859219982021e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.094448935877478e-05}
  stable: true
  collocation_multipliers:
  - [0.1106411452410789, 0.24365557636956972]
  - [0.1106411452410789, -0.24365557636956972]
  - [0.09912563806130088, 0.0]
  - [1.585859219982021e-06, 0.0]
  arclength: 12.46897691776625
  newton_iterations: 2
- parameter: 14.575195772157645
  frequency_hz: 14.5751957722
  initial_state: [-0.41262022353303496, -1.0762264237879373, 65.65156339203746, 196.6167110496343]
  metrics:
    stroke_amplitude_deg: 50.67422398105574
    mean_lift_N: 0.035795898699403014
    mean_lift_gf: 3.6501658261896788
    mean_drag_N: 0.024128534264184653
    lift_to_drag: 1.4835504845620435
    lift_coefficient: 1.244923985613843
    aero_power_W: 0.1584350579099413
    damping_power_W: 0.0035935833546590734
    input_power_W: 0.16202195226458702
    rotation_amplitude_deg: 69.103544293817
    alpha_midstroke_deg: 24.82891567361126
    flip_phase_deg: -28.070168999227892
    flip_duration: 0.1745
    floquet_multipliers:
    - [0.10901901209156059, 0.2403193833738386]
    - [0.10901901209156059, -0.2403193833738386]
    - [0.11982105290430974, 0.0]
    - [1.334947701945373e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.128452916331498e-05}
  stable: true
  collocation_multipliers:
  - [0.10901901209156059, 0.2403193833738386]
  - [0.10901901209156059, -0.2403193833738386]
  - [0.11982105290430974, 0.0]
  - [1.334947701945373e-06, 0.0]
  arclength: 12.482135209229735
  newton_iterations: 2
- parameter: 14.590346296991266
  frequency_hz: 14.590346297
  initial_state: [-0.4131382375072762, -1.0809127080698062, 65.43676753289081, 198.9108421346191]
  metrics:
    stroke_amplitude_deg: 50.512908403136144
    mean_lift_N: 0.03570682291202667
    mean_lift_gf: 3.6410826237325353
    mean_drag_N: 0.02411917720639324
    lift_to_drag: 1.4804328773935913
    lift_coefficient: 1.247176248748942
    aero_power_W: 0.15779675116492126
    damping_power_W: 0.003585012649360468
    input_power_W: 0.16137503011725882
    rotation_amplitude_deg: 69.09247337431617
    alpha_midstroke_deg: 24.78125034839678
    flip_phase_deg: -27.993835308580227
    flip_duration: 0.17650000000000002
    floquet_multipliers:
    - [0.10258219131964068, 0.23607666497110275]
    - [0.10258219131964068, -0.23607666497110275]
    - [0.13835222740170483, 0.0]
    - [7.328686117752639e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.172700707175661e-05}
  stable: true
  collocation_multipliers:
  - [0.10258219131964068, 0.23607666497110275]
  - [0.10258219131964068, -0.23607666497110275]
  - [0.13835222740170483, 0.0]
  - [7.328686117752639e-07, 0.0]
  arclength: 12.499240988132266
  newton_iterations: 2
- parameter: 14.610067253958633
  frequency_hz: 14.610067254
  initial_state: [-0.41390569640220837, -1.087233772386185, 65.1677213682406, 201.90053346353247]
  metrics:
    stroke_amplitude_deg: 50.31098448644703
    mean_lift_N: 0.03559474341032538
    mean_lift_gf: 3.6296536952298064
    mean_drag_N: 0.024106522108155365
    lift_to_drag: 1.4765607104429008
    lift_coefficient: 1.2498801652704787
    aero_power_W: 0.15697870721456642
    damping_power_W: 0.0035743013938429368
    input_power_W: 0.16055613012689357
    rotation_amplitude_deg: 69.08007413573272
    alpha_midstroke_deg: 24.81825207684676
    flip_phase_deg: -27.896977885057137
    flip_duration: 0.17875000000000002
    floquet_multipliers:
    - [0.10824420465166937, 0.23688825653581877]
    - [0.10824420465166937, -0.23688825653581877]
    - [0.14993722060917583, 0.0]
    - [1.2632124911244219e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.944191406302086e-05}
  stable: true
  collocation_multipliers:
  - [0.10824420465166937, 0.23688825653581877]
  - [0.10824420465166937, -0.23688825653581877]
  - [0.14993722060917583, 0.0]
  - [1.2632124911244219e-06, 0.0]
  arclength: 12.521478500705555
  newton_iterations: 4
- parameter: 14.635734054276856
  frequency_hz: 14.6357340543
  initial_state: [-0.4147475801011826, -1.0948967333374842, 64.80137042881904, 205.46806701987006]
  metrics:
    stroke_amplitude_deg: 50.04012125068968
    mean_lift_N: 0.03544524082164066
    mean_lift_gf: 3.6144086738734083
    mean_drag_N: 0.02408848306886612
    lift_to_drag: 1.471460063313531
    lift_coefficient: 1.2537321914957162
    aero_power_W: 0.15590231312181888
    damping_power_W: 0.0035600424073069284
    input_power_W: 0.15946330764775168
    rotation_amplitude_deg: 69.06406933397217
    alpha_midstroke_deg: 24.73890601161812
    flip_phase_deg: -27.7565230454316
    flip_duration: 0.18225
    floquet_multipliers:
    - [0.20674471317887885, 0.23906847138613974]
    - [0.20674471317887885, -0.23906847138613974]
    - [0.020041270063238466, 0.0]
    - [6.948561147515904e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.970769325717386e-06}
  stable: true
  collocation_multipliers:
  - [0.20674471317887885, 0.23906847138613974]
  - [0.20674471317887885, -0.23906847138613974]
  - [0.020041270063238466, 0.0]
  - [6.948561147515904e-06, 0.0]
  arclength: 12.550387267050832
  newton_iterations: 4
- parameter: 14.66736178935297
  frequency_hz: 14.6673617894
  initial_state: [-0.4157404592374516, -1.1044589963023579, 64.35205798047834, 209.96995591446583]
  metrics:
    stroke_amplitude_deg: 49.70523375116236
    mean_lift_N: 0.03525815320738115
    mean_lift_gf: 3.5953310465226296
    mean_drag_N: 0.024073079818520613
    lift_to_drag: 1.4646299299126364
    lift_coefficient: 1.2585308959515813
    aero_power_W: 0.15457610906766395
    damping_power_W: 0.0035424633839965807
    input_power_W: 0.15811138657686252
    rotation_amplitude_deg: 69.04398591369792
    alpha_midstroke_deg: 24.760040584349905
    flip_phase_deg: -27.575050602122634
    flip_duration: 0.187375
    floquet_multipliers:
    - [0.07983541619423583, 0.24692620307671678]
    - [0.07983541619423583, -0.24692620307671678]
    - [0.2078089926068111, 0.0]
    - [9.555327710265619e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.544818025811108e-05}
  stable: true
  collocation_multipliers:
  - [0.07983541619423583, 0.24692620307671678]
  - [0.07983541619423583, -0.24692620307671678]
  - [0.2078089926068111, 0.0]
  - [9.555327710265619e-07, 0.0]
  arclength: 12.58796866329969
  newton_iterations: 3
- parameter: 14.707373617861004
  frequency_hz: 14.7073736179
  initial_state: [-0.4169643462095202, -1.1165840482435156, 63.786106996103726, 215.3432574739717]
  metrics:
    stroke_amplitude_deg: 49.28871726358542
    mean_lift_N: 0.03502135490161857
    mean_lift_gf: 3.571184339363449
    mean_drag_N: 0.02404825765433473
    lift_to_drag: 1.4562948969114162
    lift_coefficient: 1.2643876153157598
    aero_power_W: 0.1529075802160825
    damping_power_W: 0.00352108500913196
    input_power_W: 0.15641789348525043
    rotation_amplitude_deg: 69.01821984544954
    alpha_midstroke_deg: 24.83783871365667
    flip_phase_deg: -27.34665614658006
    flip_duration: 0.19525
    floquet_multipliers:
    - [0.05910512394165367, 0.2599061774681045]
    - [0.05910512394165367, -0.2599061774681045]
    - [0.24473750231339383, 0.0]
    - [8.884079203376041e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.88651389174397e-05}
  stable: true
  collocation_multipliers:
  - [0.05910512394165367, 0.2599061774681045]
  - [0.05910512394165367, -0.2599061774681045]
  - [0.24473750231339383, 0.0]
  - [8.884079203376041e-07, 0.0]
  arclength: 12.636824478423208
  newton_iterations: 2
- parameter: 14.759168277716556
  frequency_hz: 14.7591682777
  initial_state: [-0.4185383772345403, -1.132631910974152, 63.06923111933781, 221.96647035697248]
  metrics:
    stroke_amplitude_deg: 48.76494416234724
    mean_lift_N: 0.03471554972340744
    mean_lift_gf: 3.5400008895400004
    mean_drag_N: 0.024007425133092435
    lift_to_drag: 1.4460338637297117
    lift_coefficient: 1.271444438675609
    aero_power_W: 0.15077942086990465
    damping_power_W: 0.0034950062516486942
    input_power_W: 0.1542687167615308
    rotation_amplitude_deg: 68.9844996250201
    alpha_midstroke_deg: 24.816678289511774
    flip_phase_deg: -27.05956968160101
    flip_duration: 0.24400000000000002
    floquet_multipliers:
    - [0.11929978204171038, 0.22726620591388325]
    - [0.11929978204171038, -0.22726620591388325]
    - [0.14491580313769448, 0.0]
    - [1.1155572648631665e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.701567072315876e-05}
  stable: true
  collocation_multipliers:
  - [0.11929978204171038, 0.22726620591388325]
  - [0.11929978204171038, -0.22726620591388325]
  - [0.14491580313769448, 0.0]
  - [1.1155572648631665e-06, 0.0]
  arclength: 12.70033703808378
  newton_iterations: 3
- parameter: 14.825057200942984
  frequency_hz: 14.8250572009
  initial_state: [-0.4204897247885346, -1.1531670024194962, 62.35520421455717, 219.79622941243824]
  metrics:
    stroke_amplitude_deg: 48.121536323673276
    mean_lift_N: 0.03432653201329196
    mean_lift_gf: 3.500332122925969
    mean_drag_N: 0.023938983809020417
    lift_to_drag: 1.433917675334131
    lift_coefficient: 1.279589820861903
    aero_power_W: 0.1481058801191725
    damping_power_W: 0.0034645400634589485
    input_power_W: 0.1515929935520013
    rotation_amplitude_deg: 68.94671933244591
    alpha_midstroke_deg: 24.80575096653361
    flip_phase_deg: -26.713805629176626
    flip_duration: 0.27037500000000003
    floquet_multipliers:
    - [0.3477897966634506, 0.0]
    - [-0.009999666787364053, 0.31705433814203926]
    - [-0.009999666787364053, -0.31705433814203926]
    - [-2.499052418721192e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001489077353835277}
  stable: true
  collocation_multipliers:
  - [0.3477897966634506, 0.0]
  - [-0.009999666787364053, 0.31705433814203926]
  - [-0.009999666787364053, -0.31705433814203926]
  - [-2.499052418721192e-06, 0.0]
  arclength: 12.782903365642525
  newton_iterations: 5
- parameter: 14.904585215464047
  frequency_hz: 14.9045852155
  initial_state: [-0.4225848885512803, -1.1759567828090807, 62.036981824448326, 183.55024726119117]
  metrics:
    stroke_amplitude_deg: 47.34501512499752
    mean_lift_N: 0.03383977599385336
    mean_lift_gf: 3.4506968224473558
    mean_drag_N: 0.023852665688018568
    lift_to_drag: 1.4186999657170989
    lift_coefficient: 1.2892933498423116
    aero_power_W: 0.1448858669344473
    damping_power_W: 0.0034294603840569525
    input_power_W: 0.148356522725394
    rotation_amplitude_deg: 68.9002820451777
    alpha_midstroke_deg: 24.757155301817384
    flip_phase_deg: -26.288401337345576
    flip_duration: 0.266
    floquet_multipliers:
    - [0.24007823190717248, 0.26975834752558103]
    - [0.24007823190717248, -0.26975834752558103]
    - [-0.06737602091313515, 0.0]
    - [-8.19854309326347e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00027767843390353366}
  stable: true
  collocation_multipliers:
  - [0.24007823190717248, 0.26975834752558103]
  - [0.24007823190717248, -0.26975834752558103]
  - [-0.06737602091313515, 0.0]
  - [-8.19854309326347e-06, 0.0]
  arclength: 12.890239591468893
  newton_iterations: 4
- parameter: 15.0
  frequency_hz: 15.0
  initial_state: [-0.42492441879612963, -1.1954233540617525, 62.14957582261722, 96.6727711788262]
  metrics:
    stroke_amplitude_deg: 46.428087932640736
    mean_lift_N: 0.033236640865732255
    mean_lift_gf: 3.3891941555711944
    mean_drag_N: 0.02372635931443423
    lift_to_drag: 1.4008318944032987
    lift_coefficient: 1.3001264113837654
    aero_power_W: 0.14105582090847077
    damping_power_W: 0.003392394626781305
    input_power_W: 0.14449969285746941
    rotation_amplitude_deg: 68.84499081528479
    alpha_midstroke_deg: 24.859130348903925
    flip_phase_deg: -25.79823318027647
    flip_duration: 0.260125
    floquet_multipliers:
    - [0.10024524013933182, 0.23474430060341797]
    - [0.10024524013933182, -0.23474430060341797]
    - [0.1392165886208954, 0.0]
    - [2.6662421681871846e-06, 0.0]
    stable: true
    periodicity_residual: 0.0033739565379565088
  verification: {status: verified, energy_balance_error: 0.00035624520162901187}
  stable: true
  collocation_multipliers:
  - [0.2361134730526276, 0.2431639398498027]
  - [0.2361134730526276, -0.2431639398498027]
  - [-0.05757451956866762, 0.0]
  - [-1.4233402717556869e-05, 0.0]
  arclength: 13.030567630528601
  newton_iterations: 4
