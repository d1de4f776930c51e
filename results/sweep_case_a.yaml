format: thorax-ocp-result/1
name: sweep_case_a
status: {success: true, message: '208 points on 3 pieces (180 unverified, 28 verified), 11 folds, 0 jumps,
    0 hysteresis bands, 11 micro-folds', code: complete}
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
    aero: {normal_coefficient: dickinson1999, velocity_point: 0.75, pressure_center: 0.5, force_scale: 1.0}
    excitation: {amplitude_deg: 30.0, frequency_hz: 10.0}
    smoothing: {eps_angle: 0.001, eps_velocity: 0.001}
  discretization: {intervals: 600, degree: 3, scheme: radau, max_intervals: 2400}
  verification: {periodicity_tolerance: 0.05, energy_tolerance: 0.001, integrator_tolerance: 1.0e-10}
  study: {kind: sweep, parameter: frequency_hz, start: 5.0, stop: 15.0, step: 0.05, min_step: 1.0e-05,
    max_step: 0.5, scale: null, max_points: 1500, newton_tolerance: 1.0e-09, max_newton_iterations: 10,
    target_newton_iterations: 6, verify: special, samples: 0, min_jump_deg: 5.0, startup: false}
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
    solve_time_s: 0.03170619299999089
    start: harmonic balance + CVODES cycles
    mesh: adapted
    attempts: ['adapted (Newton): Newton_Converged (2 it)']
    total_time_s: 0.05968184099992868
  continuation:
    corrector: Newton (condensed collocation)
    time_s: 1.2765196430000287
    jacobian_evaluations: 1083
    rejected_steps: 61
    event_mesh_renewals: 41
    folds_stepped_over: 1
    points: 208
    pieces: 3
    continuation_time_s: 1.276583884000047
    start_time_s: 0.13584183100010705
    start: harmonic balance + CVODES cycles
    verification_time_s: 3.733608158999914
    walk_time_s: 2.2860808739999356
    total_time_s: 7.432114748000004
    retraced_folds: []
    first_piece: branch traced from 5 to 15
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 0.1876710279998406
  compile_time_s: 0.0
  kernels: {condensed: compiled, cycle_ode: compiled, fit_node: compiled, interval_newton_events: compiled,
    model_outputs: compiled, model_rhs: compiled, orbit_interval_jacobian: compiled, reduced_node: compiled,
    reduced_node_values: compiled, variational_ode: compiled}
  wall_time_s: 7.624387423999906
  date: '2026-12-23T20:13:39Z'
sweep:
  parameter: frequency_hz
  key_path: model.excitation.frequency_hz
  points: 208
  special_points:
  - kind: fold
    parameter: 12.114428183706062
    frequency_hz: 12.1144281837
    between_points: [102, 103]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 70.87788082005567
    mean_lift_gf: 5.064347695064215
    aero_power_W: 0.21382903215434793
    collocation_multipliers:
    - [0.9998415070992859, 0.0]
    - [0.1543850473019253, 0.0]
    - [0.1081455204960573, 0.0]
    - [5.729423099730927e-10, 0.0]
    floquet_multipliers:
    - [0.881892582032942, 0.0]
    - [0.15744836297487058, 0.0]
    - [0.10781811738693171, 0.0]
    - [1.4730824279402726e-09, 0.0]
    periodicity_residual: 0.004528663268559954
  - kind: fold
    parameter: 12.098623118161532
    frequency_hz: 12.0986231182
    between_points: [106, 107]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 70.97297894700968
    mean_lift_gf: 5.042318629034482
    aero_power_W: 0.21371799085246257
    collocation_multipliers:
    - [1.00000796108979, 0.0]
    - [0.17463535626022259, 0.0]
    - [0.08495210070852838, 0.0]
    - [4.927940424079192e-10, 0.0]
    floquet_multipliers:
    - [1.2267049577296831, 0.0]
    - [0.17428522231267576, 0.0]
    - [0.08815162573650911, 0.0]
    - [1.2219708547145214e-09, 0.0]
    periodicity_residual: 0.0021021213818734454
  - kind: fold
    parameter: 12.847330754005666
    frequency_hz: 12.847330754
    between_points: [130, 131]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 66.83724169942784
    mean_lift_gf: 5.039810418172944
    aero_power_W: 0.218224973254275
    collocation_multipliers:
    - [0.9999999948480454, 0.0]
    - [0.12720306272050347, 0.04791011954033146]
    - [0.12720306272050347, -0.04791011954033146]
    - [1.9558348955298008e-09, 0.0]
    floquet_multipliers:
    - [1.0624202328067809, 0.0]
    - [0.12766442665393285, 0.04692614664852112]
    - [0.12766442665393285, -0.04692614664852112]
    - [3.968841243368468e-09, 0.0]
    periodicity_residual: 0.00199253127389649
  - kind: fold
    parameter: 12.822909440167923
    frequency_hz: 12.8229094402
    between_points: [134, 135]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 67.0275531268577
    mean_lift_gf: 5.010216417183751
    aero_power_W: 0.21857752290869514
    collocation_multipliers:
    - [1.0000159292451913, 0.0]
    - [0.18570598445423642, 0.0]
    - [0.08327008026266636, 0.0]
    - [1.2288123542107256e-09, 0.0]
    floquet_multipliers:
    - [0.7695862091507241, 0.0]
    - [0.1917448727262256, 0.0]
    - [0.07359331646453372, 0.0]
    - [7.70816216194142e-09, 0.0]
    periodicity_residual: 0.0020714458333378396
  - kind: fold
    parameter: 13.420321223574792
    frequency_hz: 13.4203212236
    between_points: [150, 151]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 62.20280815755652
    mean_lift_gf: 4.770486098337047
    aero_power_W: 0.2064615192583791
    collocation_multipliers:
    - [0.21701138808561116, 0.0]
    - [0.01900248901780024, 0.07363210663230625]
    - [0.01900248901780024, -0.07363210663230625]
    - [3.933730329376756e-07, 0.0]
    floquet_multipliers:
    - [0.26002251854427666, 0.0]
    - [0.05262731545037229, 0.1019139350787008]
    - [0.05262731545037229, -0.1019139350787008]
    - [8.531363460246702e-08, 0.0]
    periodicity_residual: 0.04372760344316588
  - kind: fold
    parameter: 13.977062768665279
    frequency_hz: 13.9770627687
    between_points: [155, 156]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 56.83421947154308
    mean_lift_gf: 4.317589311988475
    aero_power_W: 0.1854817368288341
    collocation_multipliers:
    - [0.9999962294456568, 0.0]
    - [0.10296900184445598, 0.11836830790748933]
    - [0.10296900184445598, -0.11836830790748933]
    - [7.674231154407129e-08, 0.0]
    floquet_multipliers:
    - [1.0532698872834128, 0.0]
    - [0.10406076493848865, 0.11877396270045892]
    - [0.10406076493848865, -0.11877396270045892]
    - [5.227960270808598e-08, 0.0]
    periodicity_residual: 0.004801241575693641
  - kind: fold
    parameter: 13.92127402274626
    frequency_hz: 13.9212740227
    between_points: [160, 161]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 57.369321590051065
    mean_lift_gf: 4.278426808229863
    aero_power_W: 0.18760580178257844
    collocation_multipliers:
    - [1.0001573641579684, 0.0]
    - [0.2335578207230372, 0.0]
    - [0.09765046069300608, 0.0]
    - [4.048962500123542e-08, 0.0]
    floquet_multipliers:
    - [0.8981851689942844, 0.0]
    - [0.24882522362178744, 0.0]
    - [0.09040932525900512, 0.0]
    - [7.593459884671864e-08, 0.0]
    periodicity_residual: 0.0006993498371664497
  - kind: fold
    parameter: 14.612343681427914
    frequency_hz: 14.6123436814
    between_points: [174, 175]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 50.3381432480696
    mean_lift_gf: 3.7236855345330624
    aero_power_W: 0.1569185040369531
    collocation_multipliers:
    - [0.9999928709237751, 0.0]
    - [0.08053186028140916, 0.15823122014853366]
    - [0.08053186028140916, -0.15823122014853366]
    - [3.3016188436070574e-07, 0.0]
    floquet_multipliers:
    - [1.0117694784103168, 0.0]
    - [0.08012096038185464, 0.15778294390668815]
    - [0.08012096038185464, -0.15778294390668815]
    - [2.627340995825335e-07, 0.0]
    periodicity_residual: 0.00039235547509559063
  - kind: fold
    parameter: 14.532996665523077
    frequency_hz: 14.5329966655
    between_points: [178, 179]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 51.13607045690893
    mean_lift_gf: 3.6800271837632854
    aero_power_W: 0.16020921013316033
    collocation_multipliers:
    - [1.0000113057878603, 0.0]
    - [0.27477249366504275, 0.0]
    - [0.1246635615797966, 0.0]
    - [2.3267329087613165e-07, 0.0]
    floquet_multipliers:
    - [1.1899850976118367, 0.0]
    - [0.22020136360334389, 0.0]
    - [0.15042270534818358, 0.0]
    - [2.468872177732994e-07, 0.0]
    periodicity_residual: 0.0031397551967095555
  - kind: fold
    parameter: 13.380516524515299
    frequency_hz: 13.3805165245
    between_points: [200, 201]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 62.55125290971028
    mean_lift_gf: 4.723422500164888
    aero_power_W: 0.20758174973411683
    collocation_multipliers:
    - [0.9999363597133708, 0.0]
    - [0.21282718331294254, 0.0]
    - [0.07202181685254438, 0.0]
    - [1.3445041421890027e-07, 0.0]
    floquet_multipliers:
    - [0.8975843041257241, 0.0]
    - [0.21612014926561776, 0.0]
    - [0.07784621009478501, 0.0]
    - [2.169997245858845e-08, 0.0]
    periodicity_residual: 0.0005408414900440208
  - kind: fold
    parameter: 13.41893634572193
    frequency_hz: 13.4189363457
    between_points: [203, 204]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 62.215497539889505
    mean_lift_gf: 4.758320048531502
    aero_power_W: 0.20649074945661414
    collocation_multipliers:
    - [1.000004556410962, 0.0]
    - [0.11839357679348608, 0.08532510291838313]
    - [0.11839357679348608, -0.08532510291838313]
    - [7.363066723643427e-09, 0.0]
    floquet_multipliers:
    - [1.244349409416427, 0.0]
    - [0.11819042049603562, 0.08048065520278821]
    - [0.11819042049603562, -0.08048065520278821]
    - [1.1784049227069102e-08, 0.0]
    periodicity_residual: 0.005407797668909395
  peaks:
    stroke_amplitude: {value_deg: 72.32486528624268, parameter: 11.308220312385759, frequency_hz: 11.30822031241177,
      stable: true}
    mean_lift: {value_gf: 5.102446923750236, parameter: 12.55949823776422, frequency_hz: 12.559498237772683,
      stable: true}
  jumps: []
  hysteresis_band: []
  micro_folds:
  - {from: 12.098751373221448, to: 12.115375775205761, reason: micro_fold, sweep: increasing, span_deg: 0.09644873749501698}
  - {from: 12.822989548736956, to: 12.847539022783739, reason: micro_fold, sweep: increasing, span_deg: 0.19757374535443673}
  - {from: 13.398218925026201, to: 13.448218925026202, reason: micro_fold, sweep: increasing, span_deg: 0.4934622597748007}
  - {from: 13.921352898608832, to: 13.989565939480588, reason: micro_fold, sweep: increasing, span_deg: 0.7398598333576474}
  - {from: 14.5331642197784, to: 14.62615731386289, reason: micro_fold, sweep: increasing, span_deg: 1.0100845848526867}
  - {from: 14.376174971952027, to: 14.609738912991178, reason: micro_fold, sweep: decreasing, span_deg: 2.2823170394042034}
  - {from: 13.886332844206592, to: 13.975015673621852, reason: micro_fold, sweep: decreasing, span_deg: 0.8156746687040074}
  - {from: 13.497573722106544, to: 13.546836827916039, reason: micro_fold, sweep: decreasing, span_deg: 0.4834190675668037}
  - {from: 13.352705759699646, to: 13.38255330026753, reason: micro_fold, sweep: decreasing, span_deg: 0.39808041179996784}
  - {from: 12.814555434588526, to: 12.847327838713817, reason: micro_fold, sweep: decreasing, span_deg: 0.18885246849983012}
  - {from: 12.069539762135454, to: 12.114022813941904, reason: micro_fold, sweep: decreasing, span_deg: 0.11751606848763964}
  unstable_stretches: []
  gaps: []
  pieces:
  - method: continuation
    status: complete
    message: branch traced from 5 to 15
    points: [0, 192]
    from: 5.0
    to: 15.0
  - method: continuation
    status: stopped
    message: met a traced piece at 13.6659
    points: [193, 196]
    from: 13.448218925026202
    to: 13.665880142553373
  - method: continuation
    status: stopped
    message: met a traced piece at 13.3915
    points: [197, 207]
    from: 13.38255330026753
    to: 13.448218925026202
  walks:
    increasing:
    - from: 5.0
      to: 12.11356623506933
      piece: 0
      method: continuation
      points: [0, 102]
    - from: 12.110856746623801
      to: 12.845272641502394
      piece: 0
      method: continuation
      points: [109, 130]
    - from: 12.83733305942813
      to: 13.398218925026201
      piece: 0
      method: continuation
      points: [139, 150]
    - from: 13.448218925026202
      to: 13.665880142553373
      piece: 1
      method: continuation
      points: [193, 196]
    - from: 13.665880142553373
      to: 13.961465480167028
      piece: 0
      method: continuation
      points: [152, 155]
    - from: 13.962949233305112
      to: 14.609738912991178
      piece: 0
      method: continuation
      points: [167, 174]
    - from: 14.59004301699488
      to: 15.0
      piece: 0
      method: continuation
      points: [185, 192]
    decreasing:
    - from: 14.533826484315673
      to: 15.0
      piece: 0
      method: continuation
      points: [179, 192]
    - from: 13.921352898608832
      to: 14.572186652509188
      piece: 0
      method: continuation
      points: [161, 173]
    - from: 13.546836827916039
      to: 13.961465480167028
      piece: 0
      method: continuation
      points: [151, 155]
    - from: 13.448218925026202
      to: 13.497573722106544
      piece: 1
      method: continuation
      points: [193, 194]
    - from: 13.38255330026753
      to: 13.448218925026202
      piece: 2
      method: continuation
      points: [197, 200]
    - from: 12.822989548736956
      to: 13.352705759699646
      piece: 0
      method: continuation
      points: [135, 149]
    - from: 12.106385043589574
      to: 12.836673634009573
      piece: 0
      method: continuation
      points: [107, 129]
    - from: 5.0
      to: 12.11356623506933
      piece: 0
      method: continuation
      points: [0, 102]
orbits:
- parameter: 5.0
  piece: 0
  frequency_hz: 5.0
  initial_state: [0.5899598028059391, 0.10220760768081678, 1.4582748878255791, 36.31082007757572]
  metrics:
    stroke_amplitude_deg: 33.95149910686513
    mean_lift_N: 0.002889872074923247
    mean_lift_gf: 0.29468494082314006
    mean_drag_N: 0.004134627783173692
    lift_to_drag: 0.6989437082302521
    lift_coefficient: 1.9025376976558361
    aero_power_W: 0.006255181265021096
    damping_power_W: 8.496801027595424e-05
    input_power_W: 0.006340149275307134
    rotation_amplitude_deg: 46.67614872500787
    alpha_midstroke_deg: 44.59666656893719
    flip_phase_deg: 11.532303156486794
    flip_duration: 0.39325
    floquet_multipliers:
    - [0.05461362655097958, 0.0]
    - [0.017335503879001433, 0.0]
    - [-0.0004409621792074444, 0.0012466010725462793]
    - [-0.0004409621792074444, -0.0012466010725462793]
    stable: true
    periodicity_residual: 1.671868483188488e-08
  verification: {status: verified, energy_balance_error: 1.5904627706910995e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.05461585106894795, 0.0]
  - [0.017329013725534945, 0.0]
  - [-0.00044098955499612114, 0.0012469229737424505]
  - [-0.00044098955499612114, -0.0012469229737424505]
  arclength: 0.0
  newton_iterations: 1
- parameter: 5.036853758376266
  piece: 0
  frequency_hz: 5.03685375838
  initial_state: [0.5930065367106083, 0.09285823527365217, 1.3404349754040512, 38.12923640436235]
  metrics:
    stroke_amplitude_deg: 34.095894372046445
    mean_lift_N: 0.002958414131021767
    mean_lift_gf: 0.3016742854105905
    mean_drag_N: 0.004192716980381375
    lift_to_drag: 0.705607877866506
    lift_coefficient: 1.9030433544154546
    aero_power_W: 0.0063808655312082045
    damping_power_W: 9.001161685117594e-05
    input_power_W: 0.006470877148070574
    rotation_amplitude_deg: 46.96488696950104
    alpha_midstroke_deg: 44.416785746776526
    flip_phase_deg: 10.095052604936765
    flip_duration: 0.39325
    floquet_multipliers:
    - [0.030131371163733347, 0.00973127734916607]
    - [0.030131371163733347, -0.00973127734916607]
    - [-0.0002547583526572986, 0.0012475291440618174]
    - [-0.0002547583526572986, -0.0012475291440618174]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7298262210801057e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.030131371163733347, 0.00973127734916607]
  - [0.030131371163733347, -0.00973127734916607]
  - [-0.0002547583526572986, 0.0012475291440618174]
  - [-0.0002547583526572986, -0.0012475291440618174]
  arclength: 0.05
  newton_iterations: 2
- parameter: 5.095765721984053
  piece: 0
  frequency_hz: 5.09576572198
  initial_state: [0.5981498557562194, 0.07385823843845989, 1.2061588891516601, 40.873655460153074]
  metrics:
    stroke_amplitude_deg: 34.35893570337554
    mean_lift_N: 0.0030709070227686467
    mean_lift_gf: 0.3131453679664969
    mean_drag_N: 0.004287327742346547
    lift_to_drag: 0.7162753135098259
    lift_coefficient: 1.9005571224136508
    aero_power_W: 0.006588576128228094
    damping_power_W: 9.808131014784656e-05
    input_power_W: 0.006686657438387353
    rotation_amplitude_deg: 47.33847293035099
    alpha_midstroke_deg: 44.155469325990275
    flip_phase_deg: 8.026001232647802
    flip_duration: 0.39325
    floquet_multipliers:
    - [0.01648136113785372, 0.03144120880898498]
    - [0.01648136113785372, -0.03144120880898498]
    - [5.687343109873509e-06, 0.001119364218383339]
    - [5.687343109873509e-06, -0.001119364218383339]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7067857361473018e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.01648136113785372, 0.03144120880898498]
  - [0.01648136113785372, -0.03144120880898498]
  - [5.687343109873509e-06, 0.001119364218383339]
  - [5.687343109873509e-06, -0.001119364218383339]
  arclength: 0.13
  newton_iterations: 2
- parameter: 5.19104630975587
  piece: 0
  frequency_hz: 5.19104630976
  initial_state: [0.6066257846161429, 0.03553360235613382, 1.136525417615214, 44.6706568082602]
  metrics:
    stroke_amplitude_deg: 34.82357241213574
    mean_lift_N: 0.0032598738315128264
    mean_lift_gf: 0.3324146198256108
    mean_drag_N: 0.0044396063984212236
    lift_to_drag: 0.734270910293326
    lift_coefficient: 1.8925916211771499
    aero_power_W: 0.006938076904360775
    damping_power_W: 0.00011083297673981124
    input_power_W: 0.007048909881128382
    rotation_amplitude_deg: 47.76906406001858
    alpha_midstroke_deg: 43.91168297923611
    flip_phase_deg: 5.36514044955118
    flip_duration: 0.392
    floquet_multipliers:
    - [-0.013665554059063665, 0.0448662459286717]
    - [-0.013665554059063665, -0.0448662459286717]
    - [0.0001836906403708278, 0.0008127225956157535]
    - [0.0001836906403708278, -0.0008127225956157535]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.943249417227398e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.013665554059063665, 0.0448662459286717]
  - [-0.013665554059063665, -0.0448662459286717]
  - [0.0001836906403708278, 0.0008127225956157535]
  - [0.0001836906403708278, -0.0008127225956157535]
  arclength: 0.258
  newton_iterations: 2
- parameter: 5.349474751638862
  piece: 0
  frequency_hz: 5.34947475164
  initial_state: [0.6196052285042971, -0.03602980238884347, 1.3505360559708535, 49.026005902828]
  metrics:
    stroke_amplitude_deg: 35.57632104367443
    mean_lift_N: 0.003589053065730776
    mean_lift_gf: 0.365981560036381
    mean_drag_N: 0.004675609634327518
    lift_to_drag: 0.7676117867883084
    lift_coefficient: 1.8799577776681984
    aero_power_W: 0.007538341573346689
    damping_power_W: 0.00013087454042856627
    input_power_W: 0.007669216115412037
    rotation_amplitude_deg: 48.25783298629392
    alpha_midstroke_deg: 43.592370520921264
    flip_phase_deg: 2.4087566714100883
    flip_duration: 0.38725000000000004
    floquet_multipliers:
    - [-0.06830400420082344, 0.0264371805545847]
    - [-0.06830400420082344, -0.0264371805545847]
    - [0.00019212725808461775, 0.0005000051028156144]
    - [0.00019212725808461775, -0.0005000051028156144]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.1342228650398674e-10, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.06830400420082344, 0.0264371805545847]
  - [-0.06830400420082344, -0.0264371805545847]
  - [0.00019212725808461775, 0.0005000051028156144]
  - [0.00019212725808461775, -0.0005000051028156144]
  arclength: 0.4628000000000001
  newton_iterations: 2
- parameter: 5.622108037989799
  piece: 0
  frequency_hz: 5.62210803799
  initial_state: [0.6375863431327157, -0.14903291526919815, 2.1678329967122982, 52.64348865050098]
  metrics:
    stroke_amplitude_deg: 36.681806282846075
    mean_lift_N: 0.0041847566313167025
    mean_lift_gf: 0.426726418432054
    mean_drag_N: 0.005015930458428085
    lift_to_drag: 0.8342931916620193
    lift_coefficient: 1.866736319654178
    aero_power_W: 0.008581633065900743
    damping_power_W: 0.00016425258789722234
    input_power_W: 0.008745885653814867
    rotation_amplitude_deg: 49.17690586351245
    alpha_midstroke_deg: 42.73172098302007
    flip_phase_deg: -0.5626578888036526
    flip_duration: 0.20875000000000002
    floquet_multipliers:
    - [-0.09316054442796526, 0.09080980132216933]
    - [-0.09316054442796526, -0.09080980132216933]
    - [0.0001365967346212077, 0.00029490115072837144]
    - [0.0001365967346212077, -0.00029490115072837144]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9325015899475093e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.09316054442796526, 0.09080980132216933]
  - [-0.09316054442796526, -0.09080980132216933]
  - [0.0001365967346212077, 0.00029490115072837144]
  - [0.0001365967346212077, -0.00029490115072837144]
  arclength: 0.7904800000000003
  newton_iterations: 3
- parameter: 6.000436734829422
  piece: 0
  frequency_hz: 6.00043673483
  initial_state: [0.6587888717319146, -0.271932395779427, 3.4249287312378454, 54.7926532524756]
  metrics:
    stroke_amplitude_deg: 38.044089681110044
    mean_lift_N: 0.005058557586510386
    mean_lift_gf: 0.5158293185247139
    mean_drag_N: 0.005385046598987107
    lift_to_drag: 0.9393711815719233
    lift_coefficient: 1.8416163147208433
    aero_power_W: 0.010029102766214751
    damping_power_W: 0.00021549715440348643
    input_power_W: 0.010244599920638975
    rotation_amplitude_deg: 53.53323911740528
    alpha_midstroke_deg: 40.59208862401998
    flip_phase_deg: -3.211533558726015
    flip_duration: 0.22000000000000003
    floquet_multipliers:
    - [0.09708970131946906, 0.2019872709160276]
    - [0.09708970131946906, -0.2019872709160276]
    - [0.00010496702294345069, 0.00019139777682049524]
    - [0.00010496702294345069, -0.00019139777682049524]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.024211482944801e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.09708970131946906, 0.2019872709160276]
  - [0.09708970131946906, -0.2019872709160276]
  - [0.00010496702294345069, 0.00019139777682049524]
  - [0.00010496702294345069, -0.00019139777682049524]
  arclength: 1.2164640000000004
  newton_iterations: 3
- parameter: 6.4612985872095425
  piece: 0
  frequency_hz: 6.46129858721
  initial_state: [0.6867466420497469, -0.39187741754022587, 4.838611637594486, 56.6984951061128]
  metrics:
    stroke_amplitude_deg: 39.82612361665399
    mean_lift_N: 0.006191486188202649
    mean_lift_gf: 0.6313558848539154
    mean_drag_N: 0.005728557700187532
    lift_to_drag: 1.080810652915299
    lift_coefficient: 1.7739108205062455
    aero_power_W: 0.011812417645247453
    damping_power_W: 0.0002929368174006999
    input_power_W: 0.012105354462677272
    rotation_amplitude_deg: 60.0190280970737
    alpha_midstroke_deg: 37.00979050528966
    flip_phase_deg: -5.778024361875975
    flip_duration: 0.259
    floquet_multipliers:
    - [0.4700266448328703, 0.0]
    - [0.25892229030349967, 0.0]
    - [0.00011030138597497771, 0.0001220002493732566]
    - [0.00011030138597497771, -0.0001220002493732566]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.4054611483957624e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.4700266448328703, 0.0]
  - [0.25892229030349967, 0.0]
  - [0.00011030138597497771, 0.0001220002493732566]
  - [0.00011030138597497771, -0.0001220002493732566]
  arclength: 1.7164640000000004
  newton_iterations: 3
- parameter: 6.695024527475541
  piece: 0
  frequency_hz: 6.69502452748
  initial_state: [0.7034150243147729, -0.4467985443902685, 5.526614094852557, 57.68930304810653]
  metrics:
    stroke_amplitude_deg: 40.866976580724966
    mean_lift_N: 0.006794686063216634
    mean_lift_gf: 0.6928651540757174
    mean_drag_N: 0.0058699016015865664
    lift_to_drag: 1.1575468422469142
    lift_coefficient: 1.7219978471838673
    aero_power_W: 0.012736358163154925
    damping_power_W: 0.00034032724281563963
    input_power_W: 0.013076685406008919
    rotation_amplitude_deg: 63.075808365747974
    alpha_midstroke_deg: 35.003302258927135
    flip_phase_deg: -6.96430948671769
    flip_duration: 0.39475000000000005
    floquet_multipliers:
    - [0.35401062511087067, 0.19562623674008375]
    - [0.35401062511087067, -0.19562623674008375]
    - [0.00012762486692018864, 7.678640532273813e-05]
    - [0.00012762486692018864, -7.678640532273813e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9329962067057973e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.35401062511087067, 0.19562623674008375]
  - [0.35401062511087067, -0.19562623674008375]
  - [0.00012762486692018864, 7.678640532273813e-05]
  - [0.00012762486692018864, -7.678640532273813e-05]
  arclength: 1.9664640000000004
  newton_iterations: 2
- parameter: 6.788888967236798
  piece: 0
  frequency_hz: 6.78888896724
  initial_state: [0.7107938777037764, -0.46875994764250395, 5.812618525059319, 58.09180644383772]
  metrics:
    stroke_amplitude_deg: 41.32513640089713
    mean_lift_N: 0.007044680909116887
    mean_lift_gf: 0.7183575338282581
    mean_drag_N: 0.005925775620173311
    lift_to_drag: 1.1888200567592284
    lift_coefficient: 1.6980399139169255
    aero_power_W: 0.01312283704878426
    damping_power_W: 0.0003614528802484903
    input_power_W: 0.013484289929071374
    rotation_amplitude_deg: 64.27635042077674
    alpha_midstroke_deg: 34.21329428902054
    flip_phase_deg: -7.429805693041085
    flip_duration: 0.3965
    floquet_multipliers:
    - [0.29014378252301587, 0.26594830744271364]
    - [0.29014378252301587, -0.26594830744271364]
    - [0.00015217539837084364, 3.300917405549966e-05]
    - [0.00015217539837084364, -3.300917405549966e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8643460357124002e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.29014378252301587, 0.26594830744271364]
  - [0.29014378252301587, -0.26594830744271364]
  - [0.00015217539837084364, 3.300917405549966e-05]
  - [0.00015217539837084364, -3.300917405549966e-05]
  arclength: 2.0664640000000003
  newton_iterations: 2
- parameter: 6.82618882708906
  piece: 0
  frequency_hz: 6.82618882709
  initial_state: [0.7139873865563537, -0.47859339670693457, 5.950233864634091, 58.23806123349653]
  metrics:
    stroke_amplitude_deg: 41.52628369062675
    mean_lift_N: 0.0071501182547613635
    mean_lift_gf: 0.7291091509089611
    mean_drag_N: 0.005956920977572029
    lift_to_drag: 1.200304365574389
    lift_coefficient: 1.6881967792221064
    aero_power_W: 0.01330044684561616
    damping_power_W: 0.0003708975118333792
    input_power_W: 0.013671344357781954
    rotation_amplitude_deg: 64.76531105996959
    alpha_midstroke_deg: 33.95490317521504
    flip_phase_deg: -7.621666478289199
    flip_duration: 0.39875
    floquet_multipliers:
    - [0.17884742925035885, 0.16356950668459583]
    - [0.17884742925035885, -0.16356950668459583]
    - [0.00029926229706252937, 0.0]
    - [0.00021242759421146376, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.4314740727926274e-11, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.17884742925035885, 0.16356950668459583]
  - [0.17884742925035885, -0.16356950668459583]
  - [0.00029926229706252937, 0.0]
  - [0.00021242759421146376, 0.0]
  arclength: 2.1064640000000003
  newton_iterations: 2
- parameter: 6.835926911229496
  piece: 0
  frequency_hz: 6.83592691123
  initial_state: [0.7173345253431219, -0.49556480280557075, 6.271471371302468, 58.1841202658801]
  metrics:
    stroke_amplitude_deg: 41.772558749533175
    mean_lift_N: 0.007246605411894215
    mean_lift_gf: 0.7389481027562128
    mean_drag_N: 0.006093372449883093
    lift_to_drag: 1.1892602120576508
    lift_coefficient: 1.6860490578923344
    aero_power_W: 0.013643237143799747
    damping_power_W: 0.00038419845058514703
    input_power_W: 0.014027433485664032
    rotation_amplitude_deg: 65.09669701876392
    alpha_midstroke_deg: 34.260710872831496
    flip_phase_deg: -7.789065371459224
    flip_duration: 0.42000000000000004
    floquet_multipliers:
    - [0.6056052531364355, 0.0]
    - [0.26402895089757733, 0.0]
    - [0.0014840664888667128, 0.0]
    - [1.3550549475471454e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.5032834511018244e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.6056052531364355, 0.0]
  - [0.26402895089757733, 0.0]
  - [0.0014840664888667128, 0.0]
  - [1.3550549475471454e-05, 0.0]
  arclength: 2.1384640000000004
  newton_iterations: 8
- parameter: 6.837953389420652
  piece: 0
  frequency_hz: 6.83795338942
  initial_state: [0.7181782342311036, -0.499065272458197, 6.337917170915251, 58.191149933350566]
  metrics:
    stroke_amplitude_deg: 41.83192982122675
    mean_lift_N: 0.007268232511439797
    mean_lift_gf: 0.7411534531608447
    mean_drag_N: 0.006124523641688546
    lift_to_drag: 1.186742502219475
    lift_coefficient: 1.6852848257314776
    aero_power_W: 0.013719596173508585
    damping_power_W: 0.00038735027663317785
    input_power_W: 0.014106940696296864
    rotation_amplitude_deg: 65.12481648185916
    alpha_midstroke_deg: 34.24380153722152
    flip_phase_deg: -7.824394086203037
    flip_duration: 0.42375
    floquet_multipliers:
    - [0.36161534175180393, 0.0]
    - [0.23844511863448328, 0.0]
    - [0.0022548566223427493, 0.0]
    - [1.4691578485989841e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.0787333146928947e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.36161534175180393, 0.0]
  - [0.23844511863448328, 0.0]
  - [0.0022548566223427493, 0.0]
  - [1.4691578485989841e-05, 0.0]
  arclength: 2.1576640000000005
  newton_iterations: 8
- parameter: 6.839538416878828
  piece: 0
  frequency_hz: 6.83953841688
  initial_state: [0.7186726312763166, -0.5009582989261786, 6.373295527671302, 58.19916858999647]
  metrics:
    stroke_amplitude_deg: 41.865993789029574
    mean_lift_N: 0.007280957086053357
    mean_lift_gf: 0.7424509986645141
    mean_drag_N: 0.006141029265530847
    lift_to_drag: 1.1856248800051878
    lift_coefficient: 1.6847080326602586
    aero_power_W: 0.013761437509019975
    damping_power_W: 0.0003891324267344466
    input_power_W: 0.014150563048642132
    rotation_amplitude_deg: 65.13905055112046
    alpha_midstroke_deg: 34.220161416252765
    flip_phase_deg: -7.844889431897763
    flip_duration: 0.42575
    floquet_multipliers:
    - [0.2614422722112953, 0.0]
    - [0.2253437744463197, 0.0]
    - [0.0030257166320681534, 0.0]
    - [1.6384906226823493e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.867023500302606e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2614422722112953, 0.0]
  - [0.2253437744463197, 0.0]
  - [0.0030257166320681534, 0.0]
  - [1.6384906226823493e-05, 0.0]
  arclength: 2.1691840000000004
  newton_iterations: 2
- parameter: 6.842871933681227
  piece: 0
  frequency_hz: 6.84287193368
  initial_state: [0.7195513981415205, -0.5041210704598954, 6.431711444615446, 58.21807664214292]
  metrics:
    stroke_amplitude_deg: 41.92572396179977
    mean_lift_N: 0.007303685689690493
    mean_lift_gf: 0.7447686712272278
    mean_drag_N: 0.00616815965336641
    lift_to_drag: 1.1840947867982543
    lift_coefficient: 1.6835138009573838
    aero_power_W: 0.013832284375467789
    damping_power_W: 0.0003922210144495842
    input_power_W: 0.014224495944358892
    rotation_amplitude_deg: 65.1615168145413
    alpha_midstroke_deg: 34.16353230331979
    flip_phase_deg: -7.8811083663856865
    flip_duration: 0.4285
    floquet_multipliers:
    - [0.20510389977047824, 0.0]
    - [0.1488485512022419, 0.0]
    - [0.005145308189271165, 0.0]
    - [1.909271130219202e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.640346707949335e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.20510389977047824, 0.0]
  - [0.1488485512022419, 0.0]
  - [0.005145308189271165, 0.0]
  - [1.909271130219202e-05, 0.0]
  arclength: 2.1876160000000002
  newton_iterations: 2
- parameter: 6.850223639616785
  piece: 0
  frequency_hz: 6.85022363962
  initial_state: [0.7211741334091861, -0.5094978542191011, 6.529580768248259, 58.26218097834459]
  metrics:
    stroke_amplitude_deg: 42.033990403853046
    mean_lift_N: 0.00734597256721537
    mean_lift_gf: 0.7490807326880606
    mean_drag_N: 0.006213184063670254
    lift_to_drag: 1.1823201263533718
    lift_coefficient: 1.6809358185244974
    aero_power_W: 0.013955073490732592
    damping_power_W: 0.0003977350259324626
    input_power_W: 0.014352792761859159
    rotation_amplitude_deg: 65.19773151529415
    alpha_midstroke_deg: 34.01380054677452
    flip_phase_deg: -7.94717091769938
    flip_duration: 0.2675
    floquet_multipliers:
    - [0.17208105247941444, 0.0]
    - [0.01943897768896255, 0.01877249217279078]
    - [0.01943897768896255, -0.01877249217279078]
    - [2.300583397867802e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.097682253001613e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.17208105247941444, 0.0]
  - [0.01943897768896255, 0.01877249217279078]
  - [0.01943897768896255, -0.01877249217279078]
  - [2.300583397867802e-05, 0.0]
  arclength: 2.2171072
  newton_iterations: 2
- parameter: 6.86691343896604
  piece: 0
  frequency_hz: 6.86691343897
  initial_state: [0.7242742086092279, -0.5187520156669763, 6.6956114919707375, 58.36139090238318]
  metrics:
    stroke_amplitude_deg: 42.23674764048992
    mean_lift_N: 0.0074277932649409835
    mean_lift_gf: 0.7574241218908581
    mean_drag_N: 0.006288198341069376
    lift_to_drag: 1.1812275729963388
    lift_coefficient: 1.6752062914694934
    aero_power_W: 0.014173264582260743
    damping_power_W: 0.0004078601769915937
    input_power_W: 0.014581093554995135
    rotation_amplitude_deg: 65.25435436423543
    alpha_midstroke_deg: 33.61652530497943
    flip_phase_deg: -8.070923487968733
    flip_duration: 0.25475000000000003
    floquet_multipliers:
    - [0.11861418250527955, 0.0]
    - [-0.020744457622546904, 0.018049116948511426]
    - [-0.020744457622546904, -0.018049116948511426]
    - [2.7722780811178443e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.140049172855893e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.11861418250527955, 0.0]
  - [-0.020744457622546904, 0.018049116948511426]
  - [-0.020744457622546904, -0.018049116948511426]
  - [2.7722780811178443e-05, 0.0]
  arclength: 2.26429312
  newton_iterations: 2
- parameter: 6.9044004191355715
  piece: 0
  frequency_hz: 6.90440041914
  initial_state: [0.7302805960561167, -0.534673608941147, 6.98000918437299, 58.5613874351969]
  metrics:
    stroke_amplitude_deg: 42.62234501534599
    mean_lift_N: 0.00758941439047199
    mean_lift_gf: 0.7739048900972288
    mean_drag_N: 0.006412284044296918
    lift_to_drag: 1.1835742674596599
    lift_coefficient: 1.6626246559930773
    aero_power_W: 0.014567596018846687
    damping_power_W: 0.0004266721959996472
    input_power_W: 0.014994203474654261
    rotation_amplitude_deg: 65.34320694182348
    alpha_midstroke_deg: 32.744869641104025
    flip_phase_deg: -8.303058066053413
    flip_duration: 0.2425
    floquet_multipliers:
    - [-0.030384768811180334, 0.04441570716621282]
    - [-0.030384768811180334, -0.04441570716621282]
    - [0.018647745111958443, 0.0]
    - [4.167711412399107e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.317681308108401e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.030384768811180334, 0.04441570716621282]
  - [-0.030384768811180334, -0.04441570716621282]
  - [0.018647745111958443, 0.0]
  - [4.167711412399107e-05, 0.0]
  arclength: 2.339790592
  newton_iterations: 2
- parameter: 6.983463718930367
  piece: 0
  frequency_hz: 6.98346371893
  initial_state: [0.741652074083866, -0.561327728820529, 7.467466671578285, 58.87768183293249]
  metrics:
    stroke_amplitude_deg: 43.34284080008306
    mean_lift_N: 0.00790304597693453
    mean_lift_gf: 0.8058864114590131
    mean_drag_N: 0.006611769293138513
    lift_to_drag: 1.195299718811433
    lift_coefficient: 1.63655487409555
    aero_power_W: 0.015277330628864886
    damping_power_W: 0.0004608643482073895
    input_power_W: 0.015738070937447127
    rotation_amplitude_deg: 65.47467061000097
    alpha_midstroke_deg: 30.939008459189903
    flip_phase_deg: -8.719787429628756
    flip_duration: 0.2295
    floquet_multipliers:
    - [-0.07579803861921955, 0.13420747627753635]
    - [-0.07579803861921955, -0.13420747627753635]
    - [0.0011101638918106127, 0.0]
    - [7.358352776205165e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.881501210771892e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.07579803861921955, 0.13420747627753635]
  - [-0.07579803861921955, -0.13420747627753635]
  - [0.0011101638918106127, 0.0]
  - [7.358352776205165e-05, 0.0]
  arclength: 2.4605865472
  newton_iterations: 2
- parameter: 7.136593621514679
  piece: 0
  frequency_hz: 7.13659362151
  initial_state: [0.7619944402842432, -0.6031935080295366, 8.313716103732737, 58.997869370750315]
  metrics:
    stroke_amplitude_deg: 44.62995449009007
    mean_lift_N: 0.008491910673869068
    mean_lift_gf: 0.8659338993304613
    mean_drag_N: 0.006929414963305299
    lift_to_drag: 1.225487392346679
    lift_coefficient: 1.588119452863991
    aero_power_W: 0.016565872969822055
    damping_power_W: 0.0005195829351034575
    input_power_W: 0.01708524727880784
    rotation_amplitude_deg: 65.66189609402244
    alpha_midstroke_deg: 27.71641356029231
    flip_phase_deg: -9.403566095144466
    flip_duration: 0.217
    floquet_multipliers:
    - [-0.11994064789279371, 0.18560481039964108]
    - [-0.11994064789279371, -0.18560481039964108]
    - [0.0006577531314687224, 0.0]
    - [4.5569582715853594e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2210892489212827e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.11994064789279371, 0.18560481039964108]
  - [-0.11994064789279371, -0.18560481039964108]
  - [0.0006577531314687224, 0.0]
  - [4.5569582715853594e-05, 0.0]
  arclength: 2.6538600755200004
  newton_iterations: 3
- parameter: 7.163804149881628
  piece: 0
  frequency_hz: 7.16380414988
  initial_state: [0.764708734431319, -0.6082013594745774, 8.463643995438941, 58.70219317944133]
  metrics:
    stroke_amplitude_deg: 44.81077279993855
    mean_lift_N: 0.008596299642681547
    mean_lift_gf: 0.8765786117258745
    mean_drag_N: 0.0069875555718242706
    lift_to_drag: 1.230229878577878
    lift_coefficient: 1.582602474890453
    aero_power_W: 0.016816754125376185
    damping_power_W: 0.000527092848800648
    input_power_W: 0.01734362755100368
    rotation_amplitude_deg: 65.68588177739213
    alpha_midstroke_deg: 27.188917734666127
    flip_phase_deg: -9.490584370219823
    flip_duration: 0.21725000000000003
    floquet_multipliers:
    - [-0.020772732511285006, 0.15530374707075428]
    - [-0.020772732511285006, -0.15530374707075428]
    - [0.004538049816131267, 0.0]
    - [1.25194236589565e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2651515521020071e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.020772732511285006, 0.15530374707075428]
  - [-0.020772732511285006, -0.15530374707075428]
  - [0.004538049816131267, 0.0]
  - [1.25194236589565e-05, 0.0]
  arclength: 2.6852670238720004
  newton_iterations: 3
- parameter: 7.17935042597697
  piece: 0
  frequency_hz: 7.17935042598
  initial_state: [0.7650441520005007, -0.6091746855747008, 8.560234358200752, 58.13079571071196]
  metrics:
    stroke_amplitude_deg: 44.85162200241404
    mean_lift_N: 0.008655423303908776
    mean_lift_gf: 0.8826075473182764
    mean_drag_N: 0.007029519387360394
    lift_to_drag: 1.2312965975272618
    lift_coefficient: 1.5837049460926345
    aero_power_W: 0.016995580613352684
    damping_power_W: 0.000527969974302807
    input_power_W: 0.017523327374684865
    rotation_amplitude_deg: 65.6949499346198
    alpha_midstroke_deg: 26.914693374492106
    flip_phase_deg: -9.515013804965497
    flip_duration: 0.22000000000000003
    floquet_multipliers:
    - [0.4886102231240487, 0.0]
    - [-0.018119829091410362, 0.010703429959125904]
    - [-0.018119829091410362, -0.010703429959125904]
    - [5.922987293167385e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2738047167292057e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.4886102231240487, 0.0]
  - [-0.018119829091410362, 0.010703429959125904]
  - [-0.018119829091410362, -0.010703429959125904]
  - [5.922987293167385e-06, 0.0]
  arclength: 2.7056815403008003
  newton_iterations: 5
- parameter: 7.19461436854317
  piece: 0
  frequency_hz: 7.19461436854
  initial_state: [0.7645202985478189, -0.6106070719156067, 8.683216025774238, 57.26580606626903]
  metrics:
    stroke_amplitude_deg: 44.8529821379298
    mean_lift_N: 0.008714439475016333
    mean_lift_gf: 0.888625521968902
    mean_drag_N: 0.007080098967089435
    lift_to_drag: 1.230835828075827
    lift_coefficient: 1.5876484405850122
    aero_power_W: 0.017206469108519435
    damping_power_W: 0.0005271413777191137
    input_power_W: 0.017733385227261728
    rotation_amplitude_deg: 65.70010073173073
    alpha_midstroke_deg: 26.66818640241374
    flip_phase_deg: -9.548760528775
    flip_duration: 0.225
    floquet_multipliers:
    - [0.3798876362766601, 0.0]
    - [-0.010828143872999199, 0.006128833395340989]
    - [-0.010828143872999199, -0.006128833395340989]
    - [2.2030783743714463e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2702536708827573e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.3798876362766601, 0.0]
  - [-0.010828143872999199, 0.006128833395340989]
  - [-0.010828143872999199, -0.006128833395340989]
  - [2.2030783743714463e-05, 0.0]
  arclength: 2.7322204116582403
  newton_iterations: 5
- parameter: 7.21596940000212
  piece: 0
  frequency_hz: 7.2159694
  initial_state: [0.7644984597058959, -0.6161653475192809, 8.879051584573828, 56.2652318440227]
  metrics:
    stroke_amplitude_deg: 44.89920671196074
    mean_lift_N: 0.008800569097513561
    mean_lift_gf: 0.8974082992167112
    mean_drag_N: 0.007150980720198296
    lift_to_drag: 1.230680020246163
    lift_coefficient: 1.590584063478591
    aero_power_W: 0.017499355831744067
    damping_power_W: 0.0005290210010150016
    input_power_W: 0.01802814682035205
    rotation_amplitude_deg: 65.71374439205142
    alpha_midstroke_deg: 26.291027056967902
    flip_phase_deg: -9.64713235187996
    flip_duration: 0.2305
    floquet_multipliers:
    - [0.11780938869432163, 0.0]
    - [0.02675849143116586, 0.0]
    - [-3.399746364156787e-05, 0.0006362889426598297]
    - [-3.399746364156787e-05, -0.0006362889426598297]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2758516408384405e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.11780938869432163, 0.0]
  - [0.02675849143116586, 0.0]
  - [-3.399746364156787e-05, 0.0006362889426598297]
  - [-3.399746364156787e-05, -0.0006362889426598297]
  arclength: 2.766720944422912
  newton_iterations: 8
- parameter: 7.227121460308164
  piece: 0
  frequency_hz: 7.22712146031
  initial_state: [0.7647668180294349, -0.6200252077657454, 8.986142287752024, 55.83129381332839]
  metrics:
    stroke_amplitude_deg: 44.93955122797876
    mean_lift_N: 0.008846774742331852
    mean_lift_gf: 0.9021199637319424
    mean_drag_N: 0.007187408157349248
    lift_to_drag: 1.2308713445313209
    lift_coefficient: 1.591143580290403
    aero_power_W: 0.017649408791791856
    damping_power_W: 0.0005310339696361392
    input_power_W: 0.018180216256555706
    rotation_amplitude_deg: 65.72337718672009
    alpha_midstroke_deg: 26.084731496322732
    flip_phase_deg: -9.711416611286905
    flip_duration: 0.23275
    floquet_multipliers:
    - [0.037073684473630436, 0.07225638864391007]
    - [0.037073684473630436, -0.07225638864391007]
    - [-0.00041105914376237014, 0.00013833106048451974]
    - [-0.00041105914376237014, -0.00013833106048451974]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2458865675338332e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.037073684473630436, 0.07225638864391007]
  - [0.037073684473630436, -0.07225638864391007]
  - [-0.00041105914376237014, 0.00013833106048451974]
  - [-0.00041105914376237014, -0.00013833106048451974]
  arclength: 2.7874212640817153
  newton_iterations: 4
- parameter: 7.241963237872361
  piece: 0
  frequency_hz: 7.24196323787
  initial_state: [0.7653202413627385, -0.6255620964120745, 9.125739986644712, 55.33766173644901]
  metrics:
    stroke_amplitude_deg: 45.003504655228795
    mean_lift_N: 0.008908131045312318
    mean_lift_gf: 0.908376565423699
    mean_drag_N: 0.007232493738754708
    lift_to_drag: 1.2316818191737724
    lift_coefficient: 1.5910867711942627
    aero_power_W: 0.017838339365592294
    damping_power_W: 0.0005342323855620457
    input_power_W: 0.018373654753865716
    rotation_amplitude_deg: 65.73677797101564
    alpha_midstroke_deg: 25.825430153946574
    flip_phase_deg: -9.80283819917178
    flip_duration: 0.23550000000000001
    floquet_multipliers:
    - [0.01217043743265488, 0.0936249937732849]
    - [0.01217043743265488, -0.0936249937732849]
    - [-0.0003705379979480846, 0.0001126342072557561]
    - [-0.0003705379979480846, -0.0001126342072557561]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.8943238342296936e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.01217043743265488, 0.0936249937732849]
  - [0.01217043743265488, -0.0936249937732849]
  - [-0.0003705379979480846, 0.0001126342072557561]
  - [-0.0003705379979480846, -0.0001126342072557561]
  arclength: 2.8143316796381597
  newton_iterations: 6
- parameter: 7.258335477746831
  piece: 0
  frequency_hz: 7.25833547775
  initial_state: [0.7661043705281156, -0.6324082115476718, 9.289093098787443, 54.8292540620405]
  metrics:
    stroke_amplitude_deg: 45.08589139065018
    mean_lift_N: 0.008978376761895697
    mean_lift_gf: 0.9155396350329315
    mean_drag_N: 0.00728523320782626
    lift_to_drag: 1.2324075984624012
    lift_coefficient: 1.5905781107029189
    aero_power_W: 0.018056004747259623
    damping_power_W: 0.000538657459473237
    input_power_W: 0.018595761097999403
    rotation_amplitude_deg: 65.75249334274191
    alpha_midstroke_deg: 25.534208381518106
    flip_phase_deg: -9.911786511472844
    flip_duration: 0.23800000000000002
    floquet_multipliers:
    - [-0.011703331729975293, 0.10548257372956493]
    - [-0.011703331729975293, -0.10548257372956493]
    - [-0.0002549642563513503, 0.00022073454701093697]
    - [-0.0002549642563513503, -0.00022073454701093697]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.90936429410811e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.011703331729975293, 0.10548257372956493]
  - [-0.011703331729975293, -0.10548257372956493]
  - [-0.0002549642563513503, 0.00022073454701093697]
  - [-0.0002549642563513503, -0.00022073454701093697]
  arclength: 2.841242095194604
  newton_iterations: 2
- parameter: 7.285737858001869
  piece: 0
  frequency_hz: 7.285737858
  initial_state: [0.7677459303793784, -0.6446921882536807, 9.56731364346359, 54.09004349034336]
  metrics:
    stroke_amplitude_deg: 45.243433265677986
    mean_lift_N: 0.009098533760773736
    mean_lift_gf: 0.9277922390188021
    mean_drag_N: 0.007372860874858078
    lift_to_drag: 1.2340574324141003
    lift_coefficient: 1.5886410938884472
    aero_power_W: 0.01841920099765422
    damping_power_W: 0.0005472931009045595
    input_power_W: 0.01896761568932031
    rotation_amplitude_deg: 65.7797297675697
    alpha_midstroke_deg: 25.190211121571085
    flip_phase_deg: -10.10224105062335
    flip_duration: 0.24175000000000002
    floquet_multipliers:
    - [-0.04107978678649066, 0.11092757892919815]
    - [-0.04107978678649066, -0.11092757892919815]
    - [-0.000117695279838191, 0.000278488344812472]
    - [-0.000117695279838191, -0.000278488344812472]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.9131879298965826e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.04107978678649066, 0.11092757892919815]
  - [-0.04107978678649066, -0.11092757892919815]
  - [-0.000117695279838191, 0.000278488344812472]
  - [-0.000117695279838191, -0.000278488344812472]
  arclength: 2.884298760084915
  newton_iterations: 2
- parameter: 7.331982783901586
  piece: 0
  frequency_hz: 7.3319827839
  initial_state: [0.7711705089489634, -0.6666555549853084, 10.045383167126467, 53.06918753565779]
  metrics:
    stroke_amplitude_deg: 45.54867984017858
    mean_lift_N: 0.009307630510629498
    mean_lift_gf: 0.9491141736096932
    mean_drag_N: 0.0075193790383519905
    lift_to_drag: 1.237819035741738
    lift_coefficient: 1.5832782450886813
    aero_power_W: 0.019032370813119023
    damping_power_W: 0.0005642641963975367
    input_power_W: 0.01959778802061251
    rotation_amplitude_deg: 65.82876156855329
    alpha_midstroke_deg: 25.03480458442043
    flip_phase_deg: -10.430041169869313
    flip_duration: 0.24575000000000002
    floquet_multipliers:
    - [-0.07764946249238963, 0.10928138867382076]
    - [-0.07764946249238963, -0.10928138867382076]
    - [-3.062256613973879e-05, 0.00025516294389083086]
    - [-3.062256613973879e-05, -0.00025516294389083086]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.8833736477652915e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.07764946249238963, 0.10928138867382076]
  - [-0.07764946249238963, -0.10928138867382076]
  - [-3.062256613973879e-05, 0.00025516294389083086]
  - [-3.062256613973879e-05, -0.00025516294389083086]
  arclength: 2.953189423909412
  newton_iterations: 2
- parameter: 7.410483700324246
  piece: 0
  frequency_hz: 7.41048370032
  initial_state: [0.7782392760427932, -0.7050272539830613, 10.872165516762825, 51.76640042288719]
  metrics:
    stroke_amplitude_deg: 46.14395862146856
    mean_lift_N: 0.009679397310849637
    mean_lift_gf: 0.9870238369728335
    mean_drag_N: 0.007764134267268129
    lift_to_drag: 1.246680824629197
    lift_coefficient: 1.5705004915018776
    aero_power_W: 0.02008576462339619
    damping_power_W: 0.0005974849846532319
    input_power_W: 0.02068444902023293
    rotation_amplitude_deg: 65.91596593463484
    alpha_midstroke_deg: 24.990122396505054
    flip_phase_deg: -10.969400261051021
    flip_duration: 0.247
    floquet_multipliers:
    - [-0.12278859099740908, 0.09373767482955765]
    - [-0.12278859099740908, -0.09373767482955765]
    - [7.013811773460585e-06, 0.0002127534048477252]
    - [7.013811773460585e-06, -0.0002127534048477252]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.79861799719225e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.12278859099740908, 0.09373767482955765]
  - [-0.12278859099740908, -0.09373767482955765]
  - [7.013811773460585e-06, 0.0002127534048477252]
  - [7.013811773460585e-06, -0.0002127534048477252]
  arclength: 3.0634144860286074
  newton_iterations: 2
- parameter: 7.54436273418859
  piece: 0
  frequency_hz: 7.54436273419
  initial_state: [0.7927993589267666, -0.7689272031656162, 12.312204684521443, 50.33550131956022]
  metrics:
    stroke_amplitude_deg: 47.31627669249212
    mean_lift_N: 0.010358730179743472
    mean_lift_gf: 1.0562965110148188
    mean_drag_N: 0.008167975092445262
    lift_to_drag: 1.2682127531613663
    lift_coefficient: 1.5422431293557148
    aero_power_W: 0.021947057577194482
    damping_power_W: 0.0006618373444128661
    input_power_W: 0.022610173985235595
    rotation_amplitude_deg: 66.06148299640225
    alpha_midstroke_deg: 24.94895837051745
    flip_phase_deg: -11.7815611071797
    flip_duration: 0.21825
    floquet_multipliers:
    - [-0.1779039853090653, 0.051791417771168226]
    - [-0.1779039853090653, -0.051791417771168226]
    - [7.124506098319877e-05, 0.00014601553283679966]
    - [7.124506098319877e-05, -0.00014601553283679966]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.657026916653467e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.1779039853090653, 0.051791417771168226]
  - [-0.1779039853090653, -0.051791417771168226]
  - [7.124506098319877e-05, 0.00014601553283679966]
  - [7.124506098319877e-05, -0.00014601553283679966]
  arclength: 3.23977458541932
  newton_iterations: 2
- parameter: 7.7735942370849065
  piece: 0
  frequency_hz: 7.77359423708
  initial_state: [0.8234041032859465, -0.8640695350716195, 14.851719030070841, 49.27461751863322]
  metrics:
    stroke_amplitude_deg: 49.67884866656344
    mean_lift_N: 0.011651417154508802
    mean_lift_gf: 1.1881138976621783
    mean_drag_N: 0.008834178434287123
    lift_to_drag: 1.318902175361032
    lift_coefficient: 1.4821922653249002
    aero_power_W: 0.02541974610912879
    damping_power_W: 0.0007838014131383357
    input_power_W: 0.02620497749990511
    rotation_amplitude_deg: 66.29912237044908
    alpha_midstroke_deg: 24.932722060625228
    flip_phase_deg: -12.788376393626054
    flip_duration: 0.18425000000000002
    floquet_multipliers:
    - [-0.22467190727398478, 0.03711489062730045]
    - [-0.22467190727398478, -0.03711489062730045]
    - [0.0006105037608202514, 0.0]
    - [1.9737309160062105e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.456893210426597e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.22467190727398478, 0.03711489062730045]
  - [-0.22467190727398478, -0.03711489062730045]
  - [0.0006105037608202514, 0.0]
  - [1.9737309160062105e-05, 0.0]
  arclength: 3.5219507444444598
  newton_iterations: 3
- parameter: 7.813841262327198
  piece: 0
  frequency_hz: 7.81384126233
  initial_state: [0.8287011688906719, -0.8730498126745755, 15.261150789686159, 49.12324511112196]
  metrics:
    stroke_amplitude_deg: 50.080468715264466
    mean_lift_N: 0.011891360951408648
    mean_lift_gf: 1.212581355652404
    mean_drag_N: 0.008953772997497488
    lift_to_drag: 1.328083809443482
    lift_coefficient: 1.4732559192375023
    aero_power_W: 0.026071626692091527
    damping_power_W: 0.000801923296131993
    input_power_W: 0.026874996880231195
    rotation_amplitude_deg: 66.33384399867545
    alpha_midstroke_deg: 24.876490752818953
    flip_phase_deg: -12.850633139105094
    flip_duration: 0.18200000000000002
    floquet_multipliers:
    - [-0.19581637555485143, 0.0013770601562663307]
    - [-0.19581637555485143, -0.0013770601562663307]
    - [0.0019167202841233382, 0.0]
    - [7.522542031033609e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.383784839578897e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.19581637555485143, 0.0013770601562663307]
  - [-0.19581637555485143, -0.0013770601562663307]
  - [0.0019167202841233382, 0.0]
  - [7.522542031033609e-06, 0.0]
  arclength: 3.567804370286045
  newton_iterations: 3
- parameter: 7.82696085271549
  piece: 0
  frequency_hz: 7.82696085272
  initial_state: [0.8294128706537867, -0.8691305809191019, 15.337866813249487, 48.90889828764232]
  metrics:
    stroke_amplitude_deg: 50.14020214332196
    mean_lift_N: 0.011965902290082533
    mean_lift_gf: 1.220182456810688
    mean_drag_N: 0.008999063362253095
    lift_to_drag: 1.329683080160759
    lift_coefficient: 1.4740069763942998
    aero_power_W: 0.02628630262264349
    damping_power_W: 0.0008025119782747524
    input_power_W: 0.027090253779878348
    rotation_amplitude_deg: 66.3357715531587
    alpha_midstroke_deg: 24.908517168847332
    flip_phase_deg: -12.78963054470044
    flip_duration: 0.1835
    floquet_multipliers:
    - [-0.07260571277947206, 0.0933248847066502]
    - [-0.07260571277947206, -0.0933248847066502]
    - [0.009641666077407017, 0.0]
    - [4.127049707592737e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.3125340640930946e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.07260571277947206, 0.0933248847066502]
  - [-0.07260571277947206, -0.0933248847066502]
  - [0.009641666077407017, 0.0]
  - [4.127049707592737e-06, 0.0]
  arclength: 3.58270679868456
  newton_iterations: 4
- parameter: 7.8392036004722945
  piece: 0
  frequency_hz: 7.83920360047
  initial_state: [0.8289129838807818, -0.8601809038806226, 15.366399872688008, 48.384983675779615]
  metrics:
    stroke_amplitude_deg: 50.12232526164476
    mean_lift_N: 0.012030078733481024
    mean_lift_gf: 1.226726632793158
    mean_drag_N: 0.00904799501270166
    lift_to_drag: 1.3295850314454292
    lift_coefficient: 1.4783413742996139
    aero_power_W: 0.026494838471252797
    damping_power_W: 0.0007981734458096873
    input_power_W: 0.0272944343735982
    rotation_amplitude_deg: 66.3319705810588
    alpha_midstroke_deg: 24.89522724172826
    flip_phase_deg: -12.683046734549684
    flip_duration: 0.18675
    floquet_multipliers:
    - [0.0291013018055157, 0.06830738002792461]
    - [0.0291013018055157, -0.06830738002792461]
    - [0.008505641758784696, 0.0]
    - [1.2070801930895452e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.211525969895224e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.0291013018055157, 0.06830738002792461]
  - [0.0291013018055157, -0.06830738002792461]
  - [0.008505641758784696, 0.0]
  - [1.2070801930895452e-05, 0.0]
  arclength: 3.60207995560263
  newton_iterations: 5
- parameter: 7.856496893400638
  piece: 0
  frequency_hz: 7.8564968934
  initial_state: [0.8284460035939079, -0.852816173881574, 15.455446367659665, 47.50034359885567]
  metrics:
    stroke_amplitude_deg: 50.12661487357315
    mean_lift_N: 0.012121631543586054
    mean_lift_gf: 1.2360624212739368
    mean_drag_N: 0.009115814101929048
    lift_to_drag: 1.329736588312055
    lift_coefficient: 1.4827878189382806
    aero_power_W: 0.026805162499845665
    damping_power_W: 0.0007950712762893439
    input_power_W: 0.027601644196331373
    rotation_amplitude_deg: 66.33147805241947
    alpha_midstroke_deg: 24.88096803397844
    flip_phase_deg: -12.615066662857732
    flip_duration: 0.191
    floquet_multipliers:
    - [-0.03882237015777315, 0.06770393275099294]
    - [-0.03882237015777315, -0.06770393275099294]
    - [-0.00018395384027506973, 0.00024204577135335294]
    - [-0.00018395384027506973, -0.00024204577135335294]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.1099136932978255e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.03882237015777315, 0.06770393275099294]
  - [-0.03882237015777315, -0.06770393275099294]
  - [-0.00018395384027506973, 0.00024204577135335294]
  - [-0.00018395384027506973, -0.00024204577135335294]
  arclength: 3.627265059596121
  newton_iterations: 5
- parameter: 7.881533154044232
  piece: 0
  frequency_hz: 7.88153315404
  initial_state: [0.8286369663073769, -0.8502199461862736, 15.657281047054736, 46.28196233545198]
  metrics:
    stroke_amplitude_deg: 50.204035656822285
    mean_lift_N: 0.012259921974476314
    mean_lift_gf: 1.250164120721787
    mean_drag_N: 0.009210336272328023
    lift_to_drag: 1.3311047080127372
    lift_coefficient: 1.4855990229851799
    aero_power_W: 0.0272717398502314
    damping_power_W: 0.0007964197619062892
    input_power_W: 0.028069586558400278
    rotation_amplitude_deg: 66.34019767149672
    alpha_midstroke_deg: 24.8888425533238
    flip_phase_deg: -12.626044042545004
    flip_duration: 0.19525
    floquet_multipliers:
    - [-0.08756164176253714, 0.04986649314315691]
    - [-0.08756164176253714, -0.04986649314315691]
    - [-1.8285881356422254e-05, 0.00022942039814052156]
    - [-1.8285881356422254e-05, -0.00022942039814052156]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.083602708650693e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.08756164176253714, 0.04986649314315691]
  - [-0.08756164176253714, -0.04986649314315691]
  - [-1.8285881356422254e-05, 0.00022942039814052156]
  - [-1.8285881356422254e-05, -0.00022942039814052156]
  arclength: 3.660005694787659
  newton_iterations: 5
- parameter: 7.915581298705371
  piece: 0
  frequency_hz: 7.91558129871
  initial_state: [0.8297350877976896, -0.85379005859118, 16.001918530544284, 44.740072347914975]
  metrics:
    stroke_amplitude_deg: 50.377992948232816
    mean_lift_N: 0.012456565203217711
    mean_lift_gf: 1.27021614957378
    mean_drag_N: 0.009338248152411258
    lift_to_drag: 1.333929555084833
    lift_coefficient: 1.4861530143860828
    aero_power_W: 0.02793301232169758
    damping_power_W: 0.0008037994294754375
    input_power_W: 0.028737408889240475
    rotation_amplitude_deg: 66.36069119531702
    alpha_midstroke_deg: 24.914906975542863
    flip_phase_deg: -12.731401803989138
    flip_duration: 0.19925
    floquet_multipliers:
    - [-0.12081866873029831, 0.026185837651618776]
    - [-0.12081866873029831, -0.026185837651618776]
    - [0.000697737845519466, 0.0]
    - [5.041821179260563e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.077911998819853e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.12081866873029831, 0.026185837651618776]
  - [-0.12081866873029831, -0.026185837651618776]
  - [0.000697737845519466, 0.0]
  - [5.041821179260563e-05, 0.0]
  arclength: 3.702568520536658
  newton_iterations: 7
- parameter: 7.933779323398703
  piece: 0
  frequency_hz: 7.9337793234
  initial_state: [0.830564604128268, -0.8575479991021114, 16.2036709897881, 43.96941475139097]
  metrics:
    stroke_amplitude_deg: 50.49029495159048
    mean_lift_N: 0.012564521247970075
    mean_lift_gf: 1.2812246024860758
    mean_drag_N: 0.009405550220198263
    lift_to_drag: 1.3358624380089934
    lift_coefficient: 1.485533561117302
    aero_power_W: 0.028292895230989906
    damping_power_W: 0.0008092593461120241
    input_power_W: 0.02910276300784186
    rotation_amplitude_deg: 66.37482973789969
    alpha_midstroke_deg: 24.91035662456238
    flip_phase_deg: -12.810147315187919
    flip_duration: 0.20075
    floquet_multipliers:
    - [-0.13076897967451684, 0.0155394303920058]
    - [-0.13076897967451684, -0.0155394303920058]
    - [0.0009056820272383422, 0.0]
    - [3.3597632237251495e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0906287824460378e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.13076897967451684, 0.0155394303920058]
  - [-0.13076897967451684, -0.0155394303920058]
  - [0.0009056820272383422, 0.0]
  - [3.3597632237251495e-05, 0.0]
  arclength: 3.728106215986058
  newton_iterations: 2
- parameter: 7.9636754610637075
  piece: 0
  frequency_hz: 7.96367546106
  initial_state: [0.8321879925686324, -0.8655158293573453, 16.554439984105958, 42.766736341593976]
  metrics:
    stroke_amplitude_deg: 50.69610792978885
    mean_lift_N: 0.01274578813960317
    mean_lift_gf: 1.299708681313514
    mean_drag_N: 0.009515954545826428
    lift_to_drag: 1.3394124654781274
    lift_coefficient: 1.483552510270625
    aero_power_W: 0.028895287650442806
    damping_power_W: 0.0008198680822980697
    input_power_W: 0.029715779575572226
    rotation_amplitude_deg: 66.39967751145093
    alpha_midstroke_deg: 24.84516890694656
    flip_phase_deg: -12.95935238569582
    flip_duration: 0.20225
    floquet_multipliers:
    - [-0.14416870474327514, 0.0007259553902535503]
    - [-0.14416870474327514, -0.0007259553902535503]
    - [0.0010471996537950773, 0.0]
    - [2.1018028188233185e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0993655231704117e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.14416870474327514, 0.0007259553902535503]
  - [-0.14416870474327514, -0.0007259553902535503]
  - [0.0010471996537950773, 0.0]
  - [2.1018028188233185e-05, 0.0]
  arclength: 3.7689665287050973
  newton_iterations: 2
- parameter: 8.012853518010104
  piece: 0
  frequency_hz: 8.01285351801
  initial_state: [0.8353986069072689, -0.8818946850644068, 17.171944384947327, 40.932248568245456]
  metrics:
    stroke_amplitude_deg: 51.079977960889
    mean_lift_N: 0.013054891682352885
    mean_lift_gf: 1.3312284707165938
    mean_drag_N: 0.00969814868606219
    lift_to_drag: 1.3461220388500414
    lift_coefficient: 1.4784615501971747
    aero_power_W: 0.029918664907656847
    damping_power_W: 0.0008407286017420165
    input_power_W: 0.03076003685345784
    rotation_amplitude_deg: 66.44134651245298
    alpha_midstroke_deg: 24.90066801777794
    flip_phase_deg: -13.236120303573873
    flip_duration: 0.203
    floquet_multipliers:
    - [-0.1544338570462765, 0.025297234803769567]
    - [-0.1544338570462765, -0.025297234803769567]
    - [0.000994336092486314, 0.0]
    - [1.9202985766603528e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.091493134556423e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.1544338570462765, 0.025297234803769567]
  - [-0.1544338570462765, -0.025297234803769567]
  - [0.000994336092486314, 0.0]
  - [1.9202985766603528e-05, 0.0]
  arclength: 3.8343430290555602
  newton_iterations: 2
- parameter: 8.093585724160766
  piece: 0
  frequency_hz: 8.09358572416
  initial_state: [0.8417664515854542, -0.91401848149562, 18.269121114218066, 38.244894816404724]
  metrics:
    stroke_amplitude_deg: 51.80603069961399
    mean_lift_N: 0.013592478378447822
    mean_lift_gf: 1.3860470577055184
    mean_drag_N: 0.010000635114179153
    lift_to_drag: 1.3591615155697525
    lift_coefficient: 1.46679237261973
    aero_power_W: 0.031692673338422156
    damping_power_W: 0.0008818273598995607
    input_power_W: 0.03257516565453087
    rotation_amplitude_deg: 66.51916394814438
    alpha_midstroke_deg: 24.85834156127639
    flip_phase_deg: -13.723183751546944
    flip_duration: 0.1985
    floquet_multipliers:
    - [-0.1616076482069351, 0.06374545436757993]
    - [-0.1616076482069351, -0.06374545436757993]
    - [0.0005597495275964156, 0.0]
    - [2.5320127017350503e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0412980127423352e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.1616076482069351, 0.06374545436757993]
  - [-0.1616076482069351, -0.06374545436757993]
  - [0.0005597495275964156, 0.0]
  - [2.5320127017350503e-05, 0.0]
  arclength: 3.938945429616301
  newton_iterations: 2
- parameter: 8.225779226141634
  piece: 0
  frequency_hz: 8.22577922614
  initial_state: [0.8545745561457849, -0.97336559971741, 20.237168001681283, 34.67172391788272]
  metrics:
    stroke_amplitude_deg: 53.206510920816626
    mean_lift_N: 0.014552373968988242
    mean_lift_gf: 1.4839291673495274
    mean_drag_N: 0.01050545962421631
    lift_to_drag: 1.385220113115596
    lift_coefficient: 1.4413277843472083
    aero_power_W: 0.03486026431944164
    damping_power_W: 0.0009624502342273422
    input_power_W: 0.03582339963319532
    rotation_amplitude_deg: 66.65964941877603
    alpha_midstroke_deg: 24.82847899130276
    flip_phase_deg: -14.497737617397783
    flip_duration: 0.18200000000000002
    floquet_multipliers:
    - [-0.15369846112224783, 0.12326649116654857]
    - [-0.15369846112224783, -0.12326649116654857]
    - [-5.8474516823911544e-05, 7.457845137833972e-05]
    - [-5.8474516823911544e-05, -7.457845137833972e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9123799900405823e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.15369846112224783, 0.12326649116654857]
  - [-0.15369846112224783, -0.12326649116654857]
  - [-5.8474516823911544e-05, 7.457845137833972e-05]
  - [-5.8474516823911544e-05, -7.457845137833972e-05]
  arclength: 4.106309270513486
  newton_iterations: 2
- parameter: 8.333734212332072
  piece: 0
  frequency_hz: 8.33373421233
  initial_state: [0.8670309809101361, -1.0226661890727216, 21.976259535522974, 32.70398769769716]
  metrics:
    stroke_amplitude_deg: 54.52223463482124
    mean_lift_N: 0.015413136768879817
    mean_lift_gf: 1.5717025456072988
    mean_drag_N: 0.010929069112480372
    lift_to_drag: 1.4102881599750243
    lift_coefficient: 1.4163709727213993
    aero_power_W: 0.037709709478941186
    damping_power_W: 0.0010365725549372443
    input_power_W: 0.03874697120998922
    rotation_amplitude_deg: 66.77618460555392
    alpha_midstroke_deg: 24.818356425414084
    flip_phase_deg: -15.01680127129039
    flip_duration: 0.16925
    floquet_multipliers:
    - [-0.13304988154598982, 0.16315652256943383]
    - [-0.13304988154598982, -0.16315652256943383]
    - [0.0002829646125132698, 0.0]
    - [2.2771176715379244e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7786580196242178e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.13304988154598982, 0.16315652256943383]
  - [-0.13304988154598982, -0.16315652256943383]
  - [0.0002829646125132698, 0.0]
  - [2.2771176715379244e-05, 0.0]
  arclength: 4.240200343231234
  newton_iterations: 2
- parameter: 8.383735574123353
  piece: 0
  frequency_hz: 8.38373557412
  initial_state: [0.8716085487265611, -1.026861336362149, 22.652075416962855, 33.09900593230101]
  metrics:
    stroke_amplitude_deg: 55.00173948690566
    mean_lift_N: 0.015823206251462402
    mean_lift_gf: 1.613517995590992
    mean_drag_N: 0.011147720124892504
    lift_to_drag: 1.4194118684527868
    lift_coefficient: 1.4118191442573913
    aero_power_W: 0.039019478639428305
    damping_power_W: 0.0010564735646152181
    input_power_W: 0.040076603996736127
    rotation_amplitude_deg: 66.80920364515079
    alpha_midstroke_deg: 26.887294190186427
    flip_phase_deg: -14.925070572136113
    flip_duration: 0.1685
    floquet_multipliers:
    - [-0.1856311146237638, -0.0012499424171242529]
    - [-0.1856311146237638, 0.0012499424171242529]
    - [0.09417918528860755, 0.0]
    - [6.352325198297757e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6263670760531848e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.1856311146237638, -0.0012499424171242529]
  - [-0.1856311146237638, 0.0012499424171242529]
  - [0.09417918528860755, 0.0]
  - [6.352325198297757e-08, 0.0]
  arclength: 4.293756772318334
  newton_iterations: 5
- parameter: 8.394219286620176
  piece: 0
  frequency_hz: 8.39421928662
  initial_state: [0.8710818981562496, -1.0162191402887837, 22.68581080213555, 33.284634862471634]
  metrics:
    stroke_amplitude_deg: 54.97531309538999
    mean_lift_N: 0.015896102667927063
    mean_lift_gf: 1.6209513613646926
    mean_drag_N: 0.01120371348138266
    lift_to_drag: 1.4188244544401998
    lift_coefficient: 1.4161432502456213
    aero_power_W: 0.03924294651396224
    damping_power_W: 0.0010503234704502165
    input_power_W: 0.04029389693232049
    rotation_amplitude_deg: 66.80192494024122
    alpha_midstroke_deg: 26.6980887619196
    flip_phase_deg: -14.766256788792651
    flip_duration: 0.1715
    floquet_multipliers:
    - [-0.16296427052756546, 0.022395681241251405]
    - [-0.16296427052756546, -0.022395681241251405]
    - [0.05649474145361352, 0.0]
    - [1.4798164308389947e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.555937637608857e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.16296427052756546, 0.022395681241251405]
  - [-0.16296427052756546, -0.022395681241251405]
  - [0.05649474145361352, 0.0]
  - [1.4798164308389947e-07, 0.0]
  arclength: 4.311162611771641
  newton_iterations: 4
- parameter: 8.410853459683686
  piece: 0
  frequency_hz: 8.41085345968
  initial_state: [0.8707011239700231, -1.0068826896515275, 22.807510411757008, 32.93297431030233]
  metrics:
    stroke_amplitude_deg: 54.995474365594
    mean_lift_N: 0.016013698616547882
    mean_lift_gf: 1.6329428109036095
    mean_drag_N: 0.011285089107235111
    lift_to_drag: 1.4190139275268245
    lift_coefficient: 1.419940623171432
    aero_power_W: 0.0396420009518133
    damping_power_W: 0.0010470074689716054
    input_power_W: 0.04068961438644191
    rotation_amplitude_deg: 66.80153007211844
    alpha_midstroke_deg: 26.401293188687855
    flip_phase_deg: -14.656724796024177
    flip_duration: 0.175
    floquet_multipliers:
    - [-0.13745642479435416, 0.01033100132246888]
    - [-0.13745642479435416, -0.01033100132246888]
    - [0.016706516424291724, 0.0]
    - [7.427137596499103e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4892391243946954e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.13745642479435416, 0.01033100132246888]
  - [-0.13745642479435416, -0.01033100132246888]
  - [0.016706516424291724, 0.0]
  - [7.427137596499103e-07, 0.0]
  arclength: 4.33379020306094
  newton_iterations: 4
- parameter: 8.434385821436457
  piece: 0
  frequency_hz: 8.43438582144
  initial_state: [0.8707424636583213, -1.0012743584345585, 23.0513214332254, 32.03458504914258]
  metrics:
    stroke_amplitude_deg: 55.09209282830227
    mean_lift_N: 0.01618583584900282
    mean_lift_gf: 1.6504959235827543
    mean_drag_N: 0.011394381859355587
    lift_to_drag: 1.4205102171218802
    lift_coefficient: 1.4222051099587372
    aero_power_W: 0.040254403360102275
    damping_power_W: 0.0010488590339226493
    input_power_W: 0.04130384814568977
    rotation_amplitude_deg: 66.80989983625165
    alpha_midstroke_deg: 26.027912005728417
    flip_phase_deg: -14.626661507312551
    flip_duration: 0.17825000000000002
    floquet_multipliers:
    - [-0.12538096683269975, 0.04473805421925352]
    - [-0.12538096683269975, -0.04473805421925352]
    - [0.0013565346341079623, 0.0]
    - [1.0263259254181043e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4181527657642425e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.12538096683269975, 0.04473805421925352]
  - [-0.12538096683269975, -0.04473805421925352]
  - [0.0013565346341079623, 0.0]
  - [1.0263259254181043e-05, 0.0]
  arclength: 4.36320607173703
  newton_iterations: 4
- parameter: 8.465715466609398
  piece: 0
  frequency_hz: 8.46571546661
  initial_state: [0.8713269619947938, -1.0000007838662768, 23.440488385424832, 30.58840502189329]
  metrics:
    stroke_amplitude_deg: 55.281873048797735
    mean_lift_N: 0.01642373548292255
    mean_lift_gf: 1.6747549349597008
    mean_drag_N: 0.011537023267538042
    lift_to_drag: 1.4235678564621042
    lift_coefficient: 1.4226290703310953
    aero_power_W: 0.041123016349610984
    damping_power_W: 0.0010569944041738607
    input_power_W: 0.04217963269836702
    rotation_amplitude_deg: 66.8298522759268
    alpha_midstroke_deg: 25.608906756499227
    flip_phase_deg: -14.68367259597378
    flip_duration: 0.18075
    floquet_multipliers:
    - [-0.11998888323498513, 0.07219468071547994]
    - [-0.11998888323498513, -0.07219468071547994]
    - [2.3357260901034806e-05, 0.00010556610946320005]
    - [2.3357260901034806e-05, -0.00010556610946320005]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.962985062719482e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.11998888323498513, 0.07219468071547994]
  - [-0.11998888323498513, -0.07219468071547994]
  - [2.3357260901034806e-05, 0.00010556610946320005]
  - [2.3357260901034806e-05, -0.00010556610946320005]
  arclength: 4.401446701015946
  newton_iterations: 6
- parameter: 8.493964641105512
  piece: 0
  frequency_hz: 8.49396464111
  initial_state: [0.8721618528950472, -1.0023050705505943, 23.820197826459975, 29.250359077302654]
  metrics:
    stroke_amplitude_deg: 55.484933496023395
    mean_lift_N: 0.016642213403903157
    mean_lift_gf: 1.6970334827798643
    mean_drag_N: 0.011659830402858947
    lift_to_drag: 1.4273117900430652
    lift_coefficient: 1.4215188422996816
    aero_power_W: 0.041919751670019975
    damping_power_W: 0.001067060514783847
    input_power_W: 0.042990481347542756
    rotation_amplitude_deg: 66.84854001735442
    alpha_midstroke_deg: 25.3379211112371
    flip_phase_deg: -14.78283877767919
    flip_duration: 0.18200000000000002
    floquet_multipliers:
    - [-0.11672797658988504, 0.08960621787475385]
    - [-0.11672797658988504, -0.08960621787475385]
    - [0.0014149917550029482, 0.0]
    - [7.3918970089048765e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.534825905463241e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.11672797658988504, 0.08960621787475385]
  - [-0.11672797658988504, -0.08960621787475385]
  - [0.0014149917550029482, 0.0]
  - [7.3918970089048765e-06, 0.0]
  arclength: 4.439687330294862
  newton_iterations: 4
- parameter: 8.531696982036625
  piece: 0
  frequency_hz: 8.53169698204
  initial_state: [0.8735097880256121, -1.0085723068642107, 24.376351183382873, 27.43353431132726]
  metrics:
    stroke_amplitude_deg: 55.79374925334191
    mean_lift_N: 0.016945839791959568
    mean_lift_gf: 1.7279947578387693
    mean_drag_N: 0.011829910461063901
    lift_to_drag: 1.4324571473075693
    lift_coefficient: 1.4188410012623625
    aero_power_W: 0.0430506724154836
    damping_power_W: 0.0010841975361116007
    input_power_W: 0.04413859925554221
    rotation_amplitude_deg: 66.87819328361634
    alpha_midstroke_deg: 25.095337250894392
    flip_phase_deg: -14.952980699806252
    flip_duration: 0.18225
    floquet_multipliers:
    - [-0.11179788505255374, 0.10764959555147127]
    - [-0.11179788505255374, -0.10764959555147127]
    - [0.0029932230802387967, 0.0]
    - [2.901506059776121e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.449076341150357e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.11179788505255374, 0.10764959555147127]
  - [-0.11179788505255374, -0.10764959555147127]
  - [0.0029932230802387967, 0.0]
  - [2.901506059776121e-06, 0.0]
  arclength: 4.489400148357452
  newton_iterations: 2
- parameter: 8.593479742636402
  piece: 0
  frequency_hz: 8.59347974264
  initial_state: [0.8761831759032522, -1.0234893399450145, 25.35629618470444, 24.489636326900516]
  metrics:
    stroke_amplitude_deg: 56.36368582924181
    mean_lift_N: 0.01746388473647657
    mean_lift_gf: 1.7808206407362932
    mean_drag_N: 0.012110337360799294
    lift_to_drag: 1.4420642642876744
    lift_coefficient: 1.4122661226780788
    aero_power_W: 0.04500054114402675
    damping_power_W: 0.001117805362621713
    input_power_W: 0.04612217961295277
    rotation_amplitude_deg: 66.93502633630568
    alpha_midstroke_deg: 25.050970128071345
    flip_phase_deg: -15.282164896071816
    flip_duration: 0.18050000000000002
    floquet_multipliers:
    - [-0.10103385480202876, 0.1316801307076203]
    - [-0.10103385480202876, -0.1316801307076203]
    - [0.004023327406131001, 0.0]
    - [1.6741666394404876e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.310765745413213e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.10103385480202876, 0.1316801307076203]
  - [-0.10103385480202876, -0.1316801307076203]
  - [0.004023327406131001, 0.0]
  - [1.6741666394404876e-06, 0.0]
  arclength: 4.568940657257598
  newton_iterations: 2
- parameter: 8.694174811910724
  piece: 0
  frequency_hz: 8.69417481191
  initial_state: [0.8814123888158605, -1.0551434687571157, 27.099033018791904, 19.90736066096334]
  metrics:
    stroke_amplitude_deg: 57.42845866005752
    mean_lift_N: 0.01836430471133028
    mean_lift_gf: 1.872637925421044
    mean_drag_N: 0.012575868817864292
    lift_to_drag: 1.4602811922817922
    lift_coefficient: 1.3975778353637531
    aero_power_W: 0.048438549843884904
    damping_power_W: 0.0011835998859248283
    input_power_W: 0.049626162472327984
    rotation_amplitude_deg: 67.04098727255179
    alpha_midstroke_deg: 25.00670084901742
    flip_phase_deg: -15.86939761759348
    flip_duration: 0.17250000000000001
    floquet_multipliers:
    - [-0.07898866217461864, 0.16313582303514473]
    - [-0.07898866217461864, -0.16313582303514473]
    - [0.0031076432402516773, 0.0]
    - [1.5836898230630766e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.085941604872511e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.07898866217461864, 0.16313582303514473]
  - [-0.07898866217461864, -0.16313582303514473]
  - [0.0031076432402516773, 0.0]
  - [1.5836898230630766e-06, 0.0]
  arclength: 4.696205471497831
  newton_iterations: 2
- parameter: 8.869748690320913
  piece: 0
  frequency_hz: 8.86974869032
  initial_state: [0.890627628983151, -1.1014446505273565, 30.28141171397732, 17.492577504274912]
  metrics:
    stroke_amplitude_deg: 59.35344896919228
    mean_lift_N: 0.02009299316329347
    mean_lift_gf: 2.048915089586502
    mean_drag_N: 0.01346232268745649
    lift_to_drag: 1.492535398963145
    lift_coefficient: 1.3754431879931208
    aero_power_W: 0.054954902089105626
    damping_power_W: 0.0012925000543921612
    input_power_W: 0.05625164090540769
    rotation_amplitude_deg: 67.20078901628362
    alpha_midstroke_deg: 24.963671280327958
    flip_phase_deg: -16.283614638970022
    flip_duration: 0.16125
    floquet_multipliers:
    - [-0.1679950957494843, 0.12557398576189405]
    - [-0.1679950957494843, -0.12557398576189405]
    - [0.11436558011157695, 0.0]
    - [1.4971812429979917e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.535356909913055e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.1679950957494843, 0.12557398576189405]
  - [-0.1679950957494843, -0.12557398576189405]
  - [0.11436558011157695, 0.0]
  - [1.4971812429979917e-08, 0.0]
  arclength: 4.899829174282203
  newton_iterations: 8
- parameter: 8.895756423604407
  piece: 0
  frequency_hz: 8.8957564236
  initial_state: [0.8896262842959999, -1.0890923821809229, 30.576865495950056, 18.35315169997334]
  metrics:
    stroke_amplitude_deg: 59.40738632298165
    mean_lift_N: 0.0203229777527093
    mean_lift_gf: 2.0723669910427414
    mean_drag_N: 0.013614144160745635
    lift_to_drag: 1.492784086370085
    lift_coefficient: 1.3805535459813005
    aero_power_W: 0.05576374829980924
    damping_power_W: 0.001287848102661404
    input_power_W: 0.05705580914776107
    rotation_amplitude_deg: 67.2001833050927
    alpha_midstroke_deg: 24.91262589695226
    flip_phase_deg: -16.077594182426626
    flip_duration: 0.16575
    floquet_multipliers:
    - [-0.11030102082204916, 0.10429382453370759]
    - [-0.11030102082204916, -0.10429382453370759]
    - [0.020487342517283774, 0.0]
    - [2.2381271251383142e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.383551917592499e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.11030102082204916, 0.10429382453370759]
  - [-0.11030102082204916, -0.10429382453370759]
  - [0.020487342517283774, 0.0]
  - [2.2381271251383142e-07, 0.0]
  arclength: 4.930372729699859
  newton_iterations: 7
- parameter: 8.910527851265924
  piece: 0
  frequency_hz: 8.91052785127
  initial_state: [0.889293341791966, -1.0856723659435947, 30.78357480968091, 18.129670654625386]
  metrics:
    stroke_amplitude_deg: 59.48198230299914
    mean_lift_N: 0.020456666751931953
    mean_lift_gf: 2.0859994750431547
    mean_drag_N: 0.013694354652747955
    lift_to_drag: 1.4938029042374077
    lift_coefficient: 1.381559872632885
    aero_power_W: 0.05627742754354975
    damping_power_W: 0.0012901398838828027
    input_power_W: 0.0575717871506747
    rotation_amplitude_deg: 67.20402572665363
    alpha_midstroke_deg: 24.912321217827508
    flip_phase_deg: -16.05451975863837
    flip_duration: 0.167125
    floquet_multipliers:
    - [-0.09209731249148428, 0.11103844180511743]
    - [-0.09209731249148428, -0.11103844180511743]
    - [0.006106191547139183, 0.0]
    - [8.281198458950235e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.329498441837484e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.09209731249148428, 0.11103844180511743]
  - [-0.09209731249148428, -0.11103844180511743]
  - [0.006106191547139183, 0.0]
  - [8.281198458950235e-07, 0.0]
  arclength: 4.948698862950453
  newton_iterations: 3
- parameter: 8.930107736973653
  piece: 0
  frequency_hz: 8.93010773697
  initial_state: [0.8889660415335634, -1.0830043821967874, 31.078070184761742, 17.567046503055302]
  metrics:
    stroke_amplitude_deg: 59.602866868468006
    mean_lift_N: 0.02063669442389096
    mean_lift_gf: 2.104357188631282
    mean_drag_N: 0.013798501410858973
    lift_to_drag: 1.4955750490158701
    lift_coefficient: 1.3819903436414753
    aero_power_W: 0.056988378142406926
    damping_power_W: 0.0012955758300532843
    input_power_W: 0.05828820748612145
    rotation_amplitude_deg: 67.21641096096704
    alpha_midstroke_deg: 24.923919654108907
    flip_phase_deg: -16.065402706271318
    flip_duration: 0.16837500000000002
    floquet_multipliers:
    - [-0.0777218204457121, 0.12091564063773853]
    - [-0.0777218204457121, -0.12091564063773853]
    - [0.00020114124616390488, 0.0]
    - [2.7110896417968144e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.297382857849766e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.0777218204457121, 0.12091564063773853]
  - [-0.0777218204457121, -0.12091564063773853]
  - [0.00020114124616390488, 0.0]
  - [2.7110896417968144e-05, 0.0]
  arclength: 4.972522836176224
  newton_iterations: 3
- parameter: 8.955825379603555
  piece: 0
  frequency_hz: 8.9558253796
  initial_state: [0.8886492676578515, -1.0815641920274541, 31.48898007690967, 16.58811203433014]
  metrics:
    stroke_amplitude_deg: 59.786128655870364
    mean_lift_N: 0.020877496909639262
    mean_lift_gf: 2.1289122085155747
    mean_drag_N: 0.013933530659448023
    lift_to_drag: 1.4983637255990596
    lift_coefficient: 1.381589106417367
    aero_power_W: 0.05795999757550022
    damping_power_W: 0.0013053517807168878
    input_power_W: 0.059269662229882815
    rotation_amplitude_deg: 67.23415646106072
    alpha_midstroke_deg: 24.951974995897654
    flip_phase_deg: -16.12143899038701
    flip_duration: 0.1695
    floquet_multipliers:
    - [-0.06712681362470684, 0.1299994279364399]
    - [-0.06712681362470684, -0.1299994279364399]
    - [0.00034148808946451314, 0.0]
    - [1.326081040874907e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.27669688579659e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.06712681362470684, 0.1299994279364399]
  - [-0.06712681362470684, -0.1299994279364399]
  - [0.00034148808946451314, 0.0]
  - [1.326081040874907e-05, 0.0]
  arclength: 5.003494001369727
  newton_iterations: 3
- parameter: 8.989489491947236
  piece: 0
  frequency_hz: 8.98948949195
  initial_state: [0.8882834058622765, -1.0819261838158687, 32.05963099065879, 15.122199811031603]
  metrics:
    stroke_amplitude_deg: 60.054295777322
    mean_lift_N: 0.02120073361686532
    mean_lift_gf: 2.1618731796143758
    mean_drag_N: 0.014111552837946165
    lift_to_drag: 1.5023671640059517
    lift_coefficient: 1.3800831231854203
    aero_power_W: 0.059293481943139006
    damping_power_W: 0.0013213384894069184
    input_power_W: 0.06061675759791457
    rotation_amplitude_deg: 67.2594503352158
    alpha_midstroke_deg: 24.946323243536817
    flip_phase_deg: -16.235846201071368
    flip_duration: 0.16999999999999998
    floquet_multipliers:
    - [-0.055463669116884794, 0.14100277145865683]
    - [-0.055463669116884794, -0.14100277145865683]
    - [0.0032519043500995578, 0.0]
    - [1.3137306841536246e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.195758805670688e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.055463669116884794, 0.14100277145865683]
  - [-0.055463669116884794, -0.14100277145865683]
  - [0.0032519043500995578, 0.0]
  - [1.3137306841536246e-06, 0.0]
  arclength: 5.043756516121281
  newton_iterations: 5
- parameter: 9.030662663650794
  piece: 0
  frequency_hz: 9.03066266365
  initial_state: [0.8879991875050446, -1.0846674836199597, 32.789095427789725, 13.103517690400958]
  metrics:
    stroke_amplitude_deg: 60.414996389242354
    mean_lift_N: 0.0216051817682114
    mean_lift_gf: 2.203115413338031
    mean_drag_N: 0.014325444947351416
    lift_to_drag: 1.5081682871013309
    lift_coefficient: 1.377024757433708
    aero_power_W: 0.06098217222484727
    damping_power_W: 0.00134411107460156
    input_power_W: 0.06232844514132334
    rotation_amplitude_deg: 67.2951711568997
    alpha_midstroke_deg: 24.955984653686894
    flip_phase_deg: -16.41730233280448
    flip_duration: 0.1695
    floquet_multipliers:
    - [-0.043454491305564, 0.15090098728124246]
    - [-0.043454491305564, -0.15090098728124246]
    - [0.00653399613394796, 0.0]
    - [5.525062057508307e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.468467518497232e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.043454491305564, 0.15090098728124246]
  - [-0.043454491305564, -0.15090098728124246]
  - [0.00653399613394796, 0.0]
  - [5.525062057508307e-07, 0.0]
  arclength: 5.096097785298301
  newton_iterations: 4
- parameter: 9.084969100067749
  piece: 0
  frequency_hz: 9.08496910007
  initial_state: [0.8876254510086626, -1.0908696565175264, 33.796901091758194, 10.365517038214072]
  metrics:
    stroke_amplitude_deg: 60.92953372746536
    mean_lift_N: 0.0221548377979868
    mean_lift_gf: 2.259164729850336
    mean_drag_N: 0.014609992011122551
    lift_to_drag: 1.5164168317902142
    lift_coefficient: 1.3717612406837614
    aero_power_W: 0.06331490413163761
    damping_power_W: 0.001378275110943034
    input_power_W: 0.06469536900956792
    rotation_amplitude_deg: 67.34900201956805
    alpha_midstroke_deg: 24.93890592580691
    flip_phase_deg: -16.691228566535628
    flip_duration: 0.16725
    floquet_multipliers:
    - [-0.029183272756048827, 0.16089865608644277]
    - [-0.029183272756048827, -0.16089865608644277]
    - [0.008885963617604718, 0.0]
    - [3.5003005621073567e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.3847352921842144e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.029183272756048827, 0.16089865608644277]
  - [-0.029183272756048827, -0.16089865608644277]
  - [0.008885963617604718, 0.0]
  - [3.5003005621073567e-07, 0.0]
  arclength: 5.164141435228427
  newton_iterations: 2
- parameter: 9.173157527781147
  piece: 0
  frequency_hz: 9.17315752778
  initial_state: [0.8869211545297913, -1.1047473346538719, 35.52583026170679, 5.819169420477851]
  metrics:
    stroke_amplitude_deg: 61.84110812427221
    mean_lift_N: 0.023085446424376807
    mean_lift_gf: 2.3540604002770373
    mean_drag_N: 0.015077083827440229
    lift_to_drag: 1.5311612436856916
    lift_coefficient: 1.361001548132823
    aero_power_W: 0.06734596234224907
    damping_power_W: 0.0014414910067905645
    input_power_W: 0.06878968615650553
    rotation_amplitude_deg: 67.43960089426226
    alpha_midstroke_deg: 24.889339739490897
    flip_phase_deg: -17.17638309915407
    flip_duration: 0.16125
    floquet_multipliers:
    - [-0.005239767861766078, 0.1723472374958574]
    - [-0.005239767861766078, -0.1723472374958574]
    - [0.008835361875927763, 0.0]
    - [2.733357055200627e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.245846275293945e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.005239767861766078, 0.1723472374958574]
  - [-0.005239767861766078, -0.1723472374958574]
  - [0.008835361875927763, 0.0]
  - [2.733357055200627e-07, 0.0]
  arclength: 5.273011275116629
  newton_iterations: 2
- parameter: 9.328843068027235
  piece: 0
  frequency_hz: 9.32884306803
  initial_state: [0.8838810646224203, -1.1330769302703603, 38.64206484677472, 5.482568233965785]
  metrics:
    stroke_amplitude_deg: 63.366160290490065
    mean_lift_N: 0.02484656242777653
    mean_lift_gf: 2.533644254437196
    mean_drag_N: 0.015987557577485084
    lift_to_drag: 1.5541187143411688
    lift_coefficient: 1.3489893623861549
    aero_power_W: 0.07475837433729107
    damping_power_W: 0.0015362258435129101
    input_power_W: 0.07629683176435458
    rotation_amplitude_deg: 67.57082066974789
    alpha_midstroke_deg: 24.884753197569218
    flip_phase_deg: -17.38067912469474
    flip_duration: 0.15525
    floquet_multipliers:
    - [-0.07943221104892431, 0.19559511997031606]
    - [-0.07943221104892431, -0.19559511997031606]
    - [0.11437320866678205, 0.0]
    - [7.0271170789008815e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9248705339231227e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.07943221104892431, 0.19559511997031606]
  - [-0.07943221104892431, -0.19559511997031606]
  - [0.11437320866678205, 0.0]
  - [7.0271170789008815e-09, 0.0]
  arclength: 5.447203018937752
  newton_iterations: 9
- parameter: 9.351125709848832
  piece: 0
  frequency_hz: 9.35112570985
  initial_state: [0.882210093125241, -1.12886914117849, 38.975845503596474, 8.283630749199812]
  metrics:
    stroke_amplitude_deg: 63.43186017984095
    mean_lift_N: 0.025078387376175446
    mean_lift_gf: 2.5572838202827106
    mean_drag_N: 0.016133528309024113
    lift_to_drag: 1.554426712856612
    lift_coefficient: 1.3522889266256521
    aero_power_W: 0.07563753219706791
    damping_power_W: 0.0015344451437058681
    input_power_W: 0.07717418300064507
    rotation_amplitude_deg: 67.5696060747122
    alpha_midstroke_deg: 24.825331924914277
    flip_phase_deg: -17.216463982397993
    flip_duration: 0.15825000000000003
    floquet_multipliers:
    - [-0.0577824514655588, 0.1476558157365045]
    - [-0.0577824514655588, -0.1476558157365045]
    - [0.03157231545396598, 0.0]
    - [6.131217502854983e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8580281456003297e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.0577824514655588, 0.1476558157365045]
  - [-0.0577824514655588, -0.1476558157365045]
  - [0.03157231545396598, 0.0]
  - [6.131217502854983e-08, 0.0]
  arclength: 5.47333178051092
  newton_iterations: 5
- parameter: 9.38093192298763
  piece: 0
  frequency_hz: 9.38093192299
  initial_state: [0.8801325472837304, -1.1247455372271697, 39.490630330432595, 9.072236205430151]
  metrics:
    stroke_amplitude_deg: 63.59653298637259
    mean_lift_N: 0.025390685110834484
    mean_lift_gf: 2.589129326613521
    mean_drag_N: 0.016312344177911633
    lift_to_drag: 1.5565319633959007
    lift_coefficient: 1.353406136282509
    aero_power_W: 0.07695696453131559
    damping_power_W: 0.0015422274122853512
    input_power_W: 0.07850139405069213
    rotation_amplitude_deg: 67.5837916936133
    alpha_midstroke_deg: 24.870285292633675
    flip_phase_deg: -17.18514285908389
    flip_duration: 0.16025
    floquet_multipliers:
    - [-0.029238079405481586, 0.14129420621276506]
    - [-0.029238079405481586, -0.14129420621276506]
    - [0.003402186437544065, 0.0]
    - [6.771959533151488e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8051821471711522e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.029238079405481586, 0.14129420621276506]
  - [-0.029238079405481586, -0.14129420621276506]
  - [0.003402186437544065, 0.0]
  - [6.771959533151488e-07, 0.0]
  arclength: 5.507299170556039
  newton_iterations: 3
- parameter: 9.41973860779968
  piece: 0
  frequency_hz: 9.4197386078
  initial_state: [0.8774458788655191, -1.1212762529515907, 40.20246299718585, 8.870481635769373]
  metrics:
    stroke_amplitude_deg: 63.859443530475716
    mean_lift_N: 0.02580346897732049
    mean_lift_gf: 2.631221566724671
    mean_drag_N: 0.016537622084408267
    lift_to_drag: 1.560288948775054
    lift_coefficient: 1.3528906777697123
    aero_power_W: 0.07878301852302295
    damping_power_W: 0.0015587393454051263
    input_power_W: 0.0803439321495959
    rotation_amplitude_deg: 67.61063739005624
    alpha_midstroke_deg: 24.84978738067713
    flip_phase_deg: -17.248593484492982
    flip_duration: 0.16125
    floquet_multipliers:
    - [-0.008503933868380619, 0.14476673661780604]
    - [-0.008503933868380619, -0.14476673661780604]
    - [0.0007054081928216204, 0.0]
    - [2.547815254466328e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7062170218015843e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.008503933868380619, 0.14476673661780604]
  - [-0.008503933868380619, -0.14476673661780604]
  - [0.0007054081928216204, 0.0]
  - [2.547815254466328e-06, 0.0]
  arclength: 5.5514567776146935
  newton_iterations: 4
- parameter: 9.470116952203664
  piece: 0
  frequency_hz: 9.4701169522
  initial_state: [0.8738383504236028, -1.1188381070769269, 41.1678621021118, 7.842142471096224]
  metrics:
    stroke_amplitude_deg: 64.24323469561956
    mean_lift_N: 0.026349597024273152
    mean_lift_gf: 2.6869111291086307
    mean_drag_N: 0.016825752441322776
    lift_to_drag: 1.5660278561783978
    lift_coefficient: 1.350582332820202
    aero_power_W: 0.08127426418726569
    damping_power_W: 0.0015858698018365919
    input_power_W: 0.08286229568236235
    rotation_amplitude_deg: 67.65154850292575
    alpha_midstroke_deg: 24.86319152767102
    flip_phase_deg: -17.409329186477198
    flip_duration: 0.16125
    floquet_multipliers:
    - [0.00809473115808425, 0.1498895914986271]
    - [0.00809473115808425, -0.1498895914986271]
    - [0.007219483098932893, 0.0]
    - [3.0372087812889457e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.608777903470529e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.00809473115808425, 0.1498895914986271]
  - [0.00809473115808425, -0.1498895914986271]
  - [0.007219483098932893, 0.0]
  - [3.0372087812889457e-07, 0.0]
  arclength: 5.608861666790944
  newton_iterations: 4
- parameter: 9.535541390488167
  piece: 0
  frequency_hz: 9.53554139049
  initial_state: [0.8688807137859982, -1.1177412301640075, 42.4707061365704, 5.911793327965949]
  metrics:
    stroke_amplitude_deg: 64.7876497499993
    mean_lift_N: 0.027074969292708223
    mean_lift_gf: 2.7608785153654125
    mean_drag_N: 0.01719825596596119
    lift_to_drag: 1.5742857500373897
    lift_coefficient: 1.3458770306477414
    aero_power_W: 0.08466985272727516
    damping_power_W: 0.0016272671248938415
    input_power_W: 0.08630116416449268
    rotation_amplitude_deg: 67.71022877988649
    alpha_midstroke_deg: 24.85951595262028
    flip_phase_deg: -17.68786839109179
    flip_duration: 0.16
    floquet_multipliers:
    - [0.02419106701169327, 0.15299767124980393]
    - [0.02419106701169327, -0.15299767124980393]
    - [0.013831285979176981, 0.0]
    - [1.1913093928059034e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.6862778304732504e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.02419106701169327, 0.15299767124980393]
  - [0.02419106701169327, -0.15299767124980393]
  - [0.013831285979176981, 0.0]
  - [1.1913093928059034e-07, 0.0]
  arclength: 5.683488022720071
  newton_iterations: 6
- parameter: 9.598495695149651
  piece: 0
  frequency_hz: 9.59849569515
  initial_state: [0.8636137064995733, -1.1181002690444448, 43.76087769297292, 3.9769087278254998]
  metrics:
    stroke_amplitude_deg: 65.33638844906199
    mean_lift_N: 0.027787712987397264
    mean_lift_gf: 2.833558145482633
    mean_drag_N: 0.017555729707920128
    lift_to_drag: 1.5828287089007218
    lift_coefficient: 1.3404443161102684
    aero_power_W: 0.08808313484484417
    damping_power_W: 0.0016712881422615243
    input_power_W: 0.08975853727182234
    rotation_amplitude_deg: 67.77022187459498
    alpha_midstroke_deg: 24.80239014720375
    flip_phase_deg: -17.98341574585134
    flip_duration: 0.157
    floquet_multipliers:
    - [0.038123906067953114, 0.15436871041177028]
    - [0.038123906067953114, -0.15436871041177028]
    - [0.017111114876202278, 0.0]
    - [8.415359604368938e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.5837252273659775e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.038123906067953114, 0.15436871041177028]
  - [0.038123906067953114, -0.15436871041177028]
  - [0.017111114876202278, 0.0]
  - [8.415359604368938e-08, 0.0]
  arclength: 5.758114378649197
  newton_iterations: 2
- parameter: 9.70077855945331
  piece: 0
  frequency_hz: 9.70077855945
  initial_state: [0.8539507335919174, -1.120019114118376, 45.91834144438763, 0.8305525049961385]
  metrics:
    stroke_amplitude_deg: 66.26231241629246
    mean_lift_N: 0.028974096200403688
    mean_lift_gf: 2.9545355651933827
    mean_drag_N: 0.01813865686945455
    lift_to_drag: 1.5973672366665688
    lift_coefficient: 1.330381237325606
    aero_power_W: 0.09390171927839984
    damping_power_W: 0.0017490519453408058
    input_power_W: 0.09565499829773484
    rotation_amplitude_deg: 67.87006795848062
    alpha_midstroke_deg: 24.80526817898004
    flip_phase_deg: -18.481338410762042
    flip_duration: 0.15150000000000002
    floquet_multipliers:
    - [0.059622510826306666, 0.15398475690359048]
    - [0.059622510826306666, -0.15398475690359048]
    - [0.01496188881931822, 0.0]
    - [8.187290447969914e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.419083236026357e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.059622510826306666, 0.15398475690359048]
  - [0.059622510826306666, -0.15398475690359048]
  - [0.01496188881931822, 0.0]
  - [8.187290447969914e-08, 0.0]
  arclength: 5.8775165481358
  newton_iterations: 2
- parameter: 9.784743625759067
  piece: 0
  frequency_hz: 9.78474362576
  initial_state: [0.844903439607303, -1.122193189300197, 47.733864991566755, -1.7892203034655292]
  metrics:
    stroke_amplitude_deg: 67.0231775747668
    mean_lift_N: 0.029977464959935193
    mean_lift_gf: 3.0568507043623656
    mean_drag_N: 0.018630592123755205
    lift_to_drag: 1.6090452069804047
    lift_coefficient: 1.322386921258317
    aero_power_W: 0.09886397085556207
    damping_power_W: 0.0018137423423745295
    input_power_W: 0.1006820211000555
    rotation_amplitude_deg: 67.95292518771758
    alpha_midstroke_deg: 24.804913765285395
    flip_phase_deg: -18.80667072697983
    flip_duration: 0.14725000000000002
    floquet_multipliers:
    - [0.07897191801162194, 0.14881008177463045]
    - [0.07897191801162194, -0.14881008177463045]
    - [0.0027753554864707484, 0.0]
    - [3.56970620337799e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.2787203433436765e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.07897191801162194, 0.14881008177463045]
  - [0.07897191801162194, -0.14881008177463045]
  - [0.0027753554864707484, 0.0]
  - [3.56970620337799e-07, 0.0]
  arclength: 5.9730382837250815
  newton_iterations: 3
- parameter: 9.817150231561467
  piece: 0
  frequency_hz: 9.81715023156
  initial_state: [0.8408578190497152, -1.1242425172246209, 48.41706747951936, -3.972280327421233]
  metrics:
    stroke_amplitude_deg: 67.11760007500312
    mean_lift_N: 0.030391251302019782
    mean_lift_gf: 3.099045168535614
    mean_drag_N: 0.018896068916354907
    lift_to_drag: 1.6083372386367396
    lift_coefficient: 1.3280592183796958
    aero_power_W: 0.10034387541828967
    damping_power_W: 0.0018079148180997892
    input_power_W: 0.10215604180361204
    rotation_amplitude_deg: 67.94464801941363
    alpha_midstroke_deg: 24.824407525542316
    flip_phase_deg: -18.351357376436063
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.01492794879838686, 0.20802638000877563]
    - [0.01492794879838686, -0.20802638000877563]
    - [0.10801085796926817, 0.0]
    - [3.831896796261242e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.1618362923255596e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.01492794879838686, 0.20802638000877563]
  - [0.01492794879838686, -0.20802638000877563]
  - [0.10801085796926817, 0.0]
  - [3.831896796261242e-09, 0.0]
  arclength: 6.004082847791598
  newton_iterations: 7
- parameter: 9.833010890442512
  piece: 0
  frequency_hz: 9.83301089044
  initial_state: [0.8386627473936326, -1.1249693782185257, 48.741730247246586, -4.645490790855219]
  metrics:
    stroke_amplitude_deg: 67.16384674004433
    mean_lift_N: 0.030572931911814923
    mean_lift_gf: 3.1175714348747965
    mean_drag_N: 0.019007504154877918
    lift_to_drag: 1.6084664068832497
    lift_coefficient: 1.3298586915484374
    aero_power_W: 0.10109059332399206
    damping_power_W: 0.0018080034276679272
    input_power_W: 0.10290283395378386
    rotation_amplitude_deg: 67.94548676295763
    alpha_midstroke_deg: 24.806659389533987
    flip_phase_deg: -18.242700228035606
    flip_duration: 0.15225
    floquet_multipliers:
    - [0.0012045691238541656, 0.1693350739038252]
    - [0.0012045691238541656, -0.1693350739038252]
    - [0.05304013588047167, 0.0]
    - [1.3352230286246336e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.117672916346133e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.0012045691238541656, 0.1693350739038252]
  - [0.0012045691238541656, -0.1693350739038252]
  - [0.05304013588047167, 0.0]
  - [1.3352230286246336e-08, 0.0]
  arclength: 6.0227095862315085
  newton_iterations: 4
- parameter: 9.854654079967741
  piece: 0
  frequency_hz: 9.85465407997
  initial_state: [0.8356424410987389, -1.125722175742616, 49.188969780628526, -5.338316831682501]
  metrics:
    stroke_amplitude_deg: 67.25918622784248
    mean_lift_N: 0.030817404006092695
    mean_lift_gf: 3.142500650690368
    mean_drag_N: 0.019147392060755383
    lift_to_drag: 1.6094831039291373
    lift_coefficient: 1.3308301697709313
    aero_power_W: 0.10219426097197783
    damping_power_W: 0.0018134535522886478
    input_power_W: 0.10401194602397473
    rotation_amplitude_deg: 67.95328129455018
    alpha_midstroke_deg: 24.79522932303305
    flip_phase_deg: -18.192692540583035
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.014231412604398901, 0.14679745815848547]
    - [0.014231412604398901, -0.14679745815848547]
    - [0.017981615983923508, 0.0]
    - [5.776448521553142e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.0682824137172434e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.014231412604398901, 0.14679745815848547]
  - [0.014231412604398901, -0.14679745815848547]
  - [0.017981615983923508, 0.0]
  - [5.776448521553142e-08, 0.0]
  arclength: 6.046924346203391
  newton_iterations: 4
- parameter: 9.88321530233579
  piece: 0
  frequency_hz: 9.88321530234
  initial_state: [0.8315758437189303, -1.1265049484513994, 49.78285363361605, -6.0769040640700265]
  metrics:
    stroke_amplitude_deg: 67.40836384724118
    mean_lift_N: 0.031138987877363567
    mean_lift_gf: 3.175293079427079
    mean_drag_N: 0.019324021822623147
    lift_to_drag: 1.6114134088230188
    lift_coefficient: 1.331045736957413
    aero_power_W: 0.10371920131062555
    damping_power_W: 0.001824575491423491
    input_power_W: 0.10554801362099893
    rotation_amplitude_deg: 67.97072688311698
    alpha_midstroke_deg: 24.79751531732059
    flip_phase_deg: -18.194104607802252
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.029783625582741505, 0.13840362872694148]
    - [0.029783625582741505, -0.13840362872694148]
    - [0.0018457600810404186, 0.0]
    - [5.914507394517441e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.014115287002358e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.029783625582741505, 0.13840362872694148]
  - [0.029783625582741505, -0.13840362872694148]
  - [0.0018457600810404186, 0.0]
  - [5.914507394517441e-07, 0.0]
  arclength: 6.0784035341668385
  newton_iterations: 4
- parameter: 9.920578996630447
  piece: 0
  frequency_hz: 9.92057899663
  initial_state: [0.8260946277689661, -1.1272879807778236, 50.56312814661291, -6.86173995213958]
  metrics:
    stroke_amplitude_deg: 67.62279012767497
    mean_lift_N: 0.03156007500094624
    mean_lift_gf: 3.2182320161264286
    mean_drag_N: 0.01954882574672624
    lift_to_drag: 1.614423055882601
    lift_coefficient: 1.3304249679289997
    aero_power_W: 0.10578275744173368
    damping_power_W: 0.0018426027796595095
    input_power_W: 0.10762960874401828
    rotation_amplitude_deg: 67.9960751571755
    alpha_midstroke_deg: 24.74843877710114
    flip_phase_deg: -18.250280125771177
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.04277896270040915, 0.13535102826131068]
    - [0.04277896270040915, -0.13535102826131068]
    - [0.0007482561618033311, 0.0]
    - [1.5452000511665226e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.947354891154249e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.04277896270040915, 0.13535102826131068]
  - [0.04277896270040915, -0.13535102826131068]
  - [0.0007482561618033311, 0.0]
  - [1.5452000511665226e-06, 0.0]
  arclength: 6.119326478519321
  newton_iterations: 3
- parameter: 9.969330800443474
  piece: 0
  frequency_hz: 9.96933080044
  initial_state: [0.8186349845041399, -1.1279803008871716, 51.58394010440851, -7.646638000187146]
  metrics:
    stroke_amplitude_deg: 67.91899038215588
    mean_lift_N: 0.03211089170912307
    mean_lift_gf: 3.274399688897133
    mean_drag_N: 0.019836508701021573
    lift_to_drag: 1.6187773863386237
    lift_coefficient: 1.3287720375319634
    aero_power_W: 0.10855398062623552
    damping_power_W: 0.0018695591577895909
    input_power_W: 0.11042780523102291
    rotation_amplitude_deg: 68.0314668669823
    alpha_midstroke_deg: 24.775267766294423
    flip_phase_deg: -18.370924324554796
    flip_duration: 0.1555
    floquet_multipliers:
    - [0.054154694538122564, 0.13339048568143547]
    - [0.054154694538122564, -0.13339048568143547]
    - [0.006879599991266407, 0.0]
    - [1.6453847502900192e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.862656682239022e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.054154694538122564, 0.13339048568143547]
  - [0.054154694538122564, -0.13339048568143547]
  - [0.006879599991266407, 0.0]
  - [1.6453847502900192e-07, 0.0]
  arclength: 6.172526306177548
  newton_iterations: 3
- parameter: 10.03292241615199
  piece: 0
  frequency_hz: 10.0329224162
  initial_state: [0.8083404151332177, -1.1284015133870853, 52.91660674711175, -8.295732040915842]
  metrics:
    stroke_amplitude_deg: 68.31803383679328
    mean_lift_N: 0.032831566058086514
    mean_lift_gf: 3.347888020688667
    mean_drag_N: 0.02020604752571012
    lift_to_drag: 1.6248386042006344
    lift_coefficient: 1.3258016165878306
    aero_power_W: 0.11226834436458016
    damping_power_W: 0.001908392111614061
    input_power_W: 0.1141810485188926
    rotation_amplitude_deg: 68.08249191705569
    alpha_midstroke_deg: 24.758101437528268
    flip_phase_deg: -18.570289066785442
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.06586909420181168, 0.13018125843639877]
    - [0.06586909420181168, -0.13018125843639877]
    - [0.01615838275204154, 0.0]
    - [3.809260037579658e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.776495972240595e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.06586909420181168, 0.13018125843639877]
  - [0.06586909420181168, -0.13018125843639877]
  - [0.01615838275204154, 0.0]
  - [3.809260037579658e-08, 0.0]
  arclength: 6.241686082133243
  newton_iterations: 3
- parameter: 10.115926238215636
  piece: 0
  frequency_hz: 10.1159262382
  initial_state: [0.7939009943123785, -1.1282720727712787, 54.651570711123874, -8.481366132106391]
  metrics:
    stroke_amplitude_deg: 68.84323282139825
    mean_lift_N: 0.03377362961510496
    mean_lift_gf: 3.4439517689634034
    mean_drag_N: 0.020681544385488474
    lift_to_drag: 1.6330322816125256
    lift_coefficient: 1.3211632571971865
    aero_power_W: 0.11724406122536271
    damping_power_W: 0.001963008916481945
    input_power_W: 0.11921144703795615
    rotation_amplitude_deg: 68.15091083711329
    alpha_midstroke_deg: 24.779154222234755
    flip_phase_deg: -18.864301683424557
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.07825852529322773, 0.12684302287875193]
    - [0.07825852529322773, -0.12684302287875193]
    - [0.02449581406090548, 0.0]
    - [3.912995630788921e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.671540124918043e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.07825852529322773, 0.12684302287875193]
  - [0.07825852529322773, -0.12684302287875193]
  - [0.02449581406090548, 0.0]
  - [3.912995630788921e-08, 0.0]
  arclength: 6.3315937908756466
  newton_iterations: 4
- parameter: 10.224434943877348
  piece: 0
  frequency_hz: 10.2244349439
  initial_state: [0.7732790582751738, -1.1273258805904922, 56.89770699326525, -7.413734119131762]
  metrics:
    stroke_amplitude_deg: 69.5152259092197
    mean_lift_N: 0.03500138937155823
    mean_lift_gf: 3.5691484218931264
    mean_drag_N: 0.021292914090317586
    lift_to_drag: 1.6438045644242854
    lift_coefficient: 1.3144962341563429
    aero_power_W: 0.12390302986216332
    damping_power_W: 0.002038354890622865
    input_power_W: 0.1259449610946806
    rotation_amplitude_deg: 68.24316880716248
    alpha_midstroke_deg: 24.777688144170796
    flip_phase_deg: -19.26657144116254
    flip_duration: 0.14950000000000002
    floquet_multipliers:
    - [0.09209490612969401, 0.1212297285000229]
    - [0.09209490612969401, -0.1212297285000229]
    - [0.029159219020403995, 0.0]
    - [2.999184175649106e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8396069706295075e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.09209490612969401, 0.1212297285000229]
  - [0.09209490612969401, -0.1212297285000229]
  - [0.029159219020403995, 0.0]
  - [2.999184175649106e-08, 0.0]
  arclength: 6.4484738122407705
  newton_iterations: 6
- parameter: 10.333866605880255
  piece: 0
  frequency_hz: 10.3338666059
  initial_state: [0.7504894738483364, -1.126191903321635, 59.12723252566215, -4.645491970312456]
  metrics:
    stroke_amplitude_deg: 70.15804611131338
    mean_lift_N: 0.03622953091082863
    mean_lift_gf: 3.6943840058356963
    mean_drag_N: 0.02190048167371063
    lift_to_drag: 1.6542800953240502
    lift_coefficient: 1.3076593057572563
    aero_power_W: 0.1307299048470497
    damping_power_W: 0.0021163204441080495
    input_power_W: 0.13284866248471414
    rotation_amplitude_deg: 68.33418182871537
    alpha_midstroke_deg: 24.6785069466305
    flip_phase_deg: -19.657842805724755
    flip_duration: 0.146
    floquet_multipliers:
    - [0.10477578679540377, 0.11426331474187257]
    - [0.10477578679540377, -0.11426331474187257]
    - [0.0223093924445982, 0.0]
    - [3.1372566737443136e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8345638644866803e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.10477578679540377, 0.11426331474187257]
  - [0.10477578679540377, -0.11426331474187257]
  - [0.0223093924445982, 0.0]
  - [3.1372566737443136e-08, 0.0]
  arclength: 6.5653538336058945
  newton_iterations: 5
- parameter: 10.483936852656495
  piece: 0
  frequency_hz: 10.4839368527
  initial_state: [0.7167862283029788, -1.1261088117296545, 62.09059204761329, -1.586922389699302]
  metrics:
    stroke_amplitude_deg: 70.76911765313115
    mean_lift_N: 0.03797019294271871
    mean_lift_gf: 3.871882135359038
    mean_drag_N: 0.02285864888526074
    lift_to_drag: 1.6610864943641483
    lift_coefficient: 1.3086364736191047
    aero_power_W: 0.1394821364803487
    damping_power_W: 0.002182225441088922
    input_power_W: 0.1416666725624575
    rotation_amplitude_deg: 68.40530806410015
    alpha_midstroke_deg: 24.666737321309572
    flip_phase_deg: -19.396393603045397
    flip_duration: 0.14775000000000002
    floquet_multipliers:
    - [0.09365352114322292, 0.1684411786543285]
    - [0.09365352114322292, -0.1684411786543285]
    - [0.08208648490074377, 0.0]
    - [3.901354006875276e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.631040652019271e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.09365352114322292, 0.1684411786543285]
  - [0.09365352114322292, -0.1684411786543285]
  - [0.08208648490074377, 0.0]
  - [3.901354006875276e-09, 0.0]
  arclength: 6.7172978613805565
  newton_iterations: 8
- parameter: 10.573821687660194
  piece: 0
  frequency_hz: 10.5738216877
  initial_state: [0.6947808217442838, -1.1264946995587692, 63.742276281863724, 2.9638546591378945]
  metrics:
    stroke_amplitude_deg: 71.02563325023678
    mean_lift_N: 0.03893522399594654
    mean_lift_gf: 3.9702879164593963
    mean_drag_N: 0.023394304661685267
    lift_to_drag: 1.6643035370790005
    lift_coefficient: 1.3096675136751508
    aero_power_W: 0.14453134164309486
    damping_power_W: 0.002217706198628467
    input_power_W: 0.14675125988732368
    rotation_amplitude_deg: 68.44753463722797
    alpha_midstroke_deg: 24.68851027445887
    flip_phase_deg: -19.33395617990221
    flip_duration: 0.15025
    floquet_multipliers:
    - [0.08376753338229283, 0.11188627033153126]
    - [0.08376753338229283, -0.11188627033153126]
    - [0.005612203799872023, 0.0]
    - [1.1327433286750289e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5073435158584713e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.08376753338229283, 0.11188627033153126]
  - [0.08376753338229283, -0.11188627033153126]
  - [0.005612203799872023, 0.0]
  - [1.1327433286750289e-07, 0.0]
  arclength: 6.808464278045354
  newton_iterations: 4
- parameter: 10.68964152961895
  piece: 0
  frequency_hz: 10.6896415296
  initial_state: [0.6645862823469801, -1.1297000854200365, 65.81137751642572, 12.547224606187651]
  metrics:
    stroke_amplitude_deg: 71.37677679445443
    mean_lift_N: 0.04012779709459046
    mean_lift_gf: 4.0918965288442495
    mean_drag_N: 0.02403065258966884
    lift_to_drag: 1.669858816561729
    lift_coefficient: 1.3077289616101258
    aero_power_W: 0.15122665752760295
    damping_power_W: 0.002277879732800602
    input_power_W: 0.15350471635343185
    rotation_amplitude_deg: 68.51568266385522
    alpha_midstroke_deg: 24.67084281235579
    flip_phase_deg: -19.486386502690376
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.09909617569491605, 0.09734562978200163]
    - [0.09909617569491605, -0.09734562978200163]
    - [0.002717749684975884, 0.0]
    - [2.6827452621913337e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1666939789034703e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.09909617569491605, 0.09734562978200163]
  - [0.09909617569491605, -0.09734562978200163]
  - [0.002717749684975884, 0.0]
  - [2.6827452621913337e-07, 0.0]
  arclength: 6.92698061970959
  newton_iterations: 8
- parameter: 10.758685072224937
  piece: 0
  frequency_hz: 10.7586850722
  initial_state: [0.6457385690652868, -1.134105209712413, 67.00729656637853, 19.963914276215963]
  metrics:
    stroke_amplitude_deg: 71.56934130157138
    mean_lift_N: 0.040816895482490755
    mean_lift_gf: 4.162165008692138
    mean_drag_N: 0.024393145516041097
    lift_to_drag: 1.6732936494659654
    lift_coefficient: 1.306111069359563
    aero_power_W: 0.15520937994792458
    damping_power_W: 0.0023159786157227464
    input_power_W: 0.15752547568901118
    rotation_amplitude_deg: 68.5579463215834
    alpha_midstroke_deg: 24.620623677116367
    flip_phase_deg: -19.60771445385492
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.10519109794398834, 0.09163730594856964]
    - [0.10519109794398834, -0.09163730594856964]
    - [0.008146490507808489, 0.0]
    - [8.978845590267976e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.435328370870937e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.10519109794398834, 0.09163730594856964]
  - [0.10519109794398834, -0.09163730594856964]
  - [0.008146490507808489, 0.0]
  - [8.978845590267976e-08, 0.0]
  arclength: 6.998090424708131
  newton_iterations: 4
- parameter: 10.848333243058184
  piece: 0
  frequency_hz: 10.8483332431
  initial_state: [0.6204355446368034, -1.1413790791000438, 68.82444770654863, 14.959220064830449]
  metrics:
    stroke_amplitude_deg: 71.79501893649491
    mean_lift_N: 0.041687988764884755
    mean_lift_gf: 4.25099180299947
    mean_drag_N: 0.024847660746140227
    lift_to_drag: 1.6777429952379104
    lift_coefficient: 1.303793616622815
    aero_power_W: 0.16032493936142359
    damping_power_W: 0.0023662107873035202
    input_power_W: 0.16269776895279206
    rotation_amplitude_deg: 68.61079173704817
    alpha_midstroke_deg: 24.680144458749876
    flip_phase_deg: -19.777869443661388
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.11172367728847948, 0.08503803699136758]
    - [0.11172367728847948, -0.08503803699136758]
    - [0.014562033510806205, 0.0]
    - [4.95722840772308e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.0681590826701534e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.11172367728847948, 0.08503803699136758]
  - [0.11172367728847948, -0.08503803699136758]
  - [0.014562033510806205, 0.0]
  - [4.95722840772308e-08, 0.0]
  arclength: 7.090533171206236
  newton_iterations: 5
- parameter: 10.964494911380601
  piece: 0
  frequency_hz: 10.9644949114
  initial_state: [0.5858613486635581, -1.1398224664738368, 71.57114905751894, -20.948736789469855]
  metrics:
    stroke_amplitude_deg: 72.03011897237687
    mean_lift_N: 0.042769592255334804
    mean_lift_gf: 4.361284664522014
    mean_drag_N: 0.025417120029774063
    lift_to_drag: 1.6827080410854476
    lift_coefficient: 1.3008947355755598
    aero_power_W: 0.16681929488453778
    damping_power_W: 0.0024314273028513667
    input_power_W: 0.16925732938924368
    rotation_amplitude_deg: 68.68011831690035
    alpha_midstroke_deg: 24.61004402594552
    flip_phase_deg: -19.990912667285457
    flip_duration: 0.151
    floquet_multipliers:
    - [0.11739343059829767, 0.07375719807655497]
    - [0.11739343059829767, -0.07375719807655497]
    - [0.025074261663052082, 0.0]
    - [2.2114556453475127e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.9036429786342586e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.11739343059829767, 0.07375719807655497]
  - [0.11739343059829767, -0.07375719807655497]
  - [0.025074261663052082, 0.0]
  - [2.2114556453475127e-09, 0.0]
  arclength: 7.210708741653771
  newton_iterations: 4
- parameter: 11.119613652148635
  piece: 0
  frequency_hz: 11.1196136521
  initial_state: [0.5371042180722008, -1.1260503717259067, 73.89404317709224, -11.380163707681403]
  metrics:
    stroke_amplitude_deg: 72.23335493719703
    mean_lift_N: 0.04412501798833413
    mean_lift_gf: 4.499499624064704
    mean_drag_N: 0.026141955443563493
    lift_to_drag: 1.6879004358948333
    lift_coefficient: 1.2976049616689085
    aero_power_W: 0.1751404514241913
    damping_power_W: 0.0025164545972694123
    input_power_W: 0.1776551038203324
    rotation_amplitude_deg: 68.76651179765265
    alpha_midstroke_deg: 24.58906901162478
    flip_phase_deg: -20.240146676198627
    flip_duration: 0.1505
    floquet_multipliers:
    - [0.12591252762904978, 0.0654725467524382]
    - [0.12591252762904978, -0.0654725467524382]
    - [0.029407834263033096, 0.0]
    - [2.7255961157630658e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0144381385950351e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.12591252762904978, 0.0654725467524382]
  - [0.12591252762904978, -0.0654725467524382]
  - [0.029407834263033096, 0.0]
  - [2.7255961157630658e-08, 0.0]
  arclength: 7.366936983235567
  newton_iterations: 7
- parameter: 11.211855588892394
  piece: 0
  frequency_hz: 11.2118555889
  initial_state: [0.5072408374176307, -1.1242970060226145, 75.08395370732559, 3.2399308820756807]
  metrics:
    stroke_amplitude_deg: 72.30050158344329
    mean_lift_N: 0.044880584640099364
    mean_lift_gf: 4.57654598054375
    mean_drag_N: 0.026549196297743993
    lift_to_drag: 1.6904686732047354
    lift_coefficient: 1.2957865440317011
    aero_power_W: 0.17986237799098484
    damping_power_W: 0.0025656809956206396
    input_power_W: 0.18242608243654865
    rotation_amplitude_deg: 68.81410258076338
    alpha_midstroke_deg: 24.653543172539706
    flip_phase_deg: -20.37741934226458
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.12962071812303316, 0.05873365779757673]
    - [0.12962071812303316, -0.05873365779757673]
    - [0.031670723316411714, 0.0]
    - [2.567156817600593e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0834799664785053e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.12962071812303316, 0.05873365779757673]
  - [0.12962071812303316, -0.05873365779757673]
  - [0.031670723316411714, 0.0]
  - [2.567156817600593e-08, 0.0]
  arclength: 7.460673928184645
  newton_iterations: 3
- parameter: 11.331225632674627
  piece: 0
  frequency_hz: 11.3312256327
  initial_state: [0.467695851560216, -1.1327075331247918, 76.5264555725278, 26.985223036446452]
  metrics:
    stroke_amplitude_deg: 72.32346883130526
    mean_lift_N: 0.0457967892517884
    mean_lift_gf: 4.669972850238196
    mean_drag_N: 0.027047947389896746
    lift_to_drag: 1.6931705978138265
    lift_coefficient: 1.2937052232951354
    aero_power_W: 0.18568379887141517
    damping_power_W: 0.0026276906721443886
    input_power_W: 0.1883076417965499
    rotation_amplitude_deg: 68.8716190161128
    alpha_midstroke_deg: 24.617971180560485
    flip_phase_deg: -20.537500589277872
    flip_duration: 0.151
    floquet_multipliers:
    - [0.1338817842207402, 0.05006989505777262]
    - [0.1338817842207402, -0.05006989505777262]
    - [0.028715359449210866, 0.0]
    - [2.9507440558439226e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.0433302509368032e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.1338817842207402, 0.05006989505777262]
  - [0.1338817842207402, -0.05006989505777262]
  - [0.028715359449210866, 0.0]
  - [2.9507440558439226e-08, 0.0]
  arclength: 7.582531956618445
  newton_iterations: 6
- parameter: 11.449919224609026
  piece: 0
  frequency_hz: 11.4499192246
  initial_state: [0.4274310185576143, -1.1470863701504173, 78.76125025653582, 4.4395333646868105]
  metrics:
    stroke_amplitude_deg: 72.27158413260973
    mean_lift_N: 0.04663738353957613
    mean_lift_gf: 4.755689612617574
    mean_drag_N: 0.027520679634052886
    lift_to_drag: 1.6946305163869961
    lift_coefficient: 1.2921316207246691
    aero_power_W: 0.1910928780423607
    damping_power_W: 0.0026864288767137296
    input_power_W: 0.19377264878101394
    rotation_amplitude_deg: 68.92261876934289
    alpha_midstroke_deg: 24.602383526372684
    flip_phase_deg: -20.663285555920996
    flip_duration: 0.151375
    floquet_multipliers:
    - [0.13731675580935865, 0.0389751803608946]
    - [0.13731675580935865, -0.0389751803608946]
    - [0.04029853799626089, 0.0]
    - [2.243442344474007e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.4360566893042094e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.13731675580935865, 0.0389751803608946]
  - [0.13731675580935865, -0.0389751803608946]
  - [0.04029853799626089, 0.0]
  - [2.243442344474007e-08, 0.0]
  arclength: 7.704389985052246
  newton_iterations: 8
- parameter: 11.516142233095822
  piece: 0
  frequency_hz: 11.5161422331
  initial_state: [0.40434275211460635, -1.1425061587378047, 80.24620592566986, -30.640426043997397]
  metrics:
    stroke_amplitude_deg: 72.21530353796994
    mean_lift_N: 0.04707367746456269
    mean_lift_gf: 4.800179211510831
    mean_drag_N: 0.02776805073020019
    lift_to_drag: 1.6952460193169387
    lift_coefficient: 1.2912733152916527
    aero_power_W: 0.1939486399785579
    damping_power_W: 0.002718638084516508
    input_power_W: 0.19666123813438888
    rotation_amplitude_deg: 68.94960249962391
    alpha_midstroke_deg: 24.616191380027885
    flip_phase_deg: -20.73214500960669
    flip_duration: 0.151875
    floquet_multipliers:
    - [0.13946985565723719, 0.0339195526606169]
    - [0.13946985565723719, -0.0339195526606169]
    - [0.02642324362990494, 0.0]
    - [3.466702702557535e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.071234953484332e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.13946985565723719, 0.0339195526606169]
  - [0.13946985565723719, -0.0339195526606169]
  - [0.02642324362990494, 0.0]
  - [3.466702702557535e-08, 0.0]
  arclength: 7.777504802112526
  newton_iterations: 4
- parameter: 11.605862283612943
  piece: 0
  frequency_hz: 11.6058622836
  initial_state: [0.37270118434716143, -1.1279226390570243, 81.19288462837318, -28.96078172293052]
  metrics:
    stroke_amplitude_deg: 72.10697134188482
    mean_lift_N: 0.04763111492340405
    mean_lift_gf: 4.857022012961006
    mean_drag_N: 0.028086589943449886
    lift_to_drag: 1.6958667826640939
    lift_coefficient: 1.290309763828883
    aero_power_W: 0.1976023665576667
    damping_power_W: 0.0027605883500451556
    input_power_W: 0.20036594848125433
    rotation_amplitude_deg: 68.9841316077406
    alpha_midstroke_deg: 24.6198341371558
    flip_phase_deg: -20.80978766184941
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.14183561983053167, 0.023412804412796674]
    - [0.14183561983053167, -0.023412804412796674]
    - [0.023828260625183246, 0.0]
    - [4.0896527055475077e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4940530390384274e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.14183561983053167, 0.023412804412796674]
  - [0.14183561983053167, -0.023412804412796674]
  - [0.023828260625183246, 0.0]
  - [4.0896527055475077e-08, 0.0]
  arclength: 7.872554064290891
  newton_iterations: 7
- parameter: 11.659847705431735
  piece: 0
  frequency_hz: 11.6598477054
  initial_state: [0.35347781725091937, -1.1216784294727176, 81.57266914760746, -18.614792173128503]
  metrics:
    stroke_amplitude_deg: 72.02260426371951
    mean_lift_N: 0.0479411524419609
    mean_lift_gf: 4.888637041391393
    mean_drag_N: 0.028270130382573314
    lift_to_drag: 1.6958235350592328
    lift_coefficient: 1.2897265583968416
    aero_power_W: 0.19968991653863533
    damping_power_W: 0.0027857508780019225
    input_power_W: 0.20247818576417487
    rotation_amplitude_deg: 69.00577332304033
    alpha_midstroke_deg: 24.604719732810846
    flip_phase_deg: -20.85725833335756
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.14308487115138274, 0.013754792663664365]
    - [0.14308487115138274, -0.013754792663664365]
    - [0.02344342656500707, 0.0]
    - [3.520249555913961e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2437623974722778e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.14308487115138274, 0.013754792663664365]
  - [0.14308487115138274, -0.013754792663664365]
  - [0.02344342656500707, 0.0]
  - [3.520249555913961e-08, 0.0]
  arclength: 7.92958362159791
  newton_iterations: 6
- parameter: 11.714942374939058
  piece: 0
  frequency_hz: 11.7149423749
  initial_state: [0.3338210699588247, -1.1182214346053814, 81.93412632157347, -6.612300198143338]
  metrics:
    stroke_amplitude_deg: 71.92191149450758
    mean_lift_N: 0.04824115606883137
    mean_lift_gf: 4.919228897618592
    mean_drag_N: 0.028449556762826563
    lift_to_drag: 1.6956733797647554
    lift_coefficient: 1.2892214483411668
    aero_power_W: 0.20172190101333573
    damping_power_W: 0.002810899206036093
    input_power_W: 0.2045353478223784
    rotation_amplitude_deg: 69.02569571767168
    alpha_midstroke_deg: 24.614468705701018
    flip_phase_deg: -20.899416510975453
    flip_duration: 0.153
    floquet_multipliers:
    - [0.156697288189502, 0.0]
    - [0.13242082359548737, 0.0]
    - [0.019331685231448174, 0.0]
    - [4.77157488617787e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2455563469560841e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.156697288189502, 0.0]
  - [0.13242082359548737, 0.0]
  - [0.019331685231448174, 0.0]
  - [4.77157488617787e-08, 0.0]
  arclength: 7.986613178904929
  newton_iterations: 2
- parameter: 11.802380340106026
  piece: 0
  frequency_hz: 11.8023803401
  initial_state: [0.302565427824819, -1.1199824693763094, 82.45998783820467, 15.539393612939788]
  metrics:
    stroke_amplitude_deg: 71.7339030602637
    mean_lift_N: 0.04868045943662878
    mean_lift_gf: 4.964025374274475
    mean_drag_N: 0.028718531358905373
    lift_to_drag: 1.6950887504744696
    lift_coefficient: 1.288484220960173
    aero_power_W: 0.2047451314729721
    damping_power_W: 0.0028502290712736503
    input_power_W: 0.20759711343166076
    rotation_amplitude_deg: 69.0535718707846
    alpha_midstroke_deg: 24.646292686362685
    flip_phase_deg: -20.96044873813921
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.17348346756676086, 0.0]
    - [0.12024063825903249, 0.0]
    - [0.010580047819020503, 0.0]
    - [8.865709073451787e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.443698402320983e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.17348346756676086, 0.0]
  - [0.12024063825903249, 0.0]
  - [0.010580047819020503, 0.0]
  - [8.865709073451787e-08, 0.0]
  arclength: 8.077860470596159
  newton_iterations: 5
- parameter: 11.85881593115385
  piece: 0
  frequency_hz: 11.8588159312
  initial_state: [0.28233197188280135, -1.126765268759991, 82.77478139584044, 31.891087094195328]
  metrics:
    stroke_amplitude_deg: 71.59849885435143
    mean_lift_N: 0.04893669000950195
    mean_lift_gf: 4.990153621216415
    mean_drag_N: 0.02887686085757046
    lift_to_drag: 1.694667929830487
    lift_coefficient: 1.2878244678848871
    aero_power_W: 0.20657609448728384
    damping_power_W: 0.0028760270770947414
    input_power_W: 0.2094556224378831
    rotation_amplitude_deg: 69.07397812822533
    alpha_midstroke_deg: 24.629806664633442
    flip_phase_deg: -21.013106490401835
    flip_duration: 0.15375000000000003
    floquet_multipliers:
    - [0.18213110589815917, 0.0]
    - [0.11547488513879538, 0.0]
    - [0.0063582405508355, 0.0]
    - [1.535730212758743e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6714153880284013e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.18213110589815917, 0.0]
  - [0.11547488513879538, 0.0]
  - [0.0063582405508355, 0.0]
  - [1.535730212758743e-07, 0.0]
  arclength: 8.137171210195458
  newton_iterations: 6
- parameter: 11.911642119693951
  piece: 0
  frequency_hz: 11.9116421197
  initial_state: [0.26335293497641704, -1.1374969606275398, 83.08143834219055, 47.200535224124444]
  metrics:
    stroke_amplitude_deg: 71.45888348954041
    mean_lift_N: 0.04915699922386518
    mean_lift_gf: 5.012618908991876
    mean_drag_N: 0.029015780245704913
    lift_to_drag: 1.6941470747160656
    lift_coefficient: 1.2871886710440499
    aero_power_W: 0.2081932192064394
    damping_power_W: 0.002900383251938689
    input_power_W: 0.21109753479489612
    rotation_amplitude_deg: 69.08884145009584
    alpha_midstroke_deg: 24.6464818833798
    flip_phase_deg: -21.064208477232153
    flip_duration: 0.15375000000000003
    floquet_multipliers:
    - [0.1865046714658558, 0.0]
    - [0.11182800728634094, 0.0]
    - [0.0006215052172964523, 0.0]
    - [1.612522290650519e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8628055139773036e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.1865046714658558, 0.0]
  - [0.11182800728634094, 0.0]
  - [0.0006215052172964523, 0.0]
  - [1.612522290650519e-06, 0.0]
  arclength: 8.196481949794757
  newton_iterations: 7
- parameter: 11.939260809612716
  piece: 0
  frequency_hz: 11.9392608096
  initial_state: [0.2534007302681475, -1.1442152575517293, 83.44544276173212, 44.53028116828991]
  metrics:
    stroke_amplitude_deg: 71.3820559314807
    mean_lift_N: 0.04926331855809376
    mean_lift_gf: 5.023460463878466
    mean_drag_N: 0.029083298004503814
    lift_to_drag: 1.693869744430803
    lift_coefficient: 1.286776888760427
    aero_power_W: 0.2090048062984273
    damping_power_W: 0.002913415066444371
    input_power_W: 0.21192225328761377
    rotation_amplitude_deg: 69.09894404640983
    alpha_midstroke_deg: 24.595134902728724
    flip_phase_deg: -21.096813449205875
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.19873519804223705, 0.0]
    - [0.109607859334311, 0.0]
    - [0.0002004398205135162, 0.0]
    - [4.904853015200336e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9025480710747953e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.19873519804223705, 0.0]
  - [0.109607859334311, 0.0]
  - [0.0002004398205135162, 0.0]
  - [4.904853015200336e-06, 0.0]
  arclength: 8.232068393554338
  newton_iterations: 4
- parameter: 11.975250983182283
  piece: 0
  frequency_hz: 11.9752509832
  initial_state: [0.24033765543505037, -1.1508851231943056, 84.20860813251349, 23.181406989113654]
  metrics:
    stroke_amplitude_deg: 71.27848965333163
    mean_lift_N: 0.04939233605014567
    mean_lift_gf: 5.036616586718774
    mean_drag_N: 0.029165290466581423
    lift_to_drag: 1.6935314293111903
    lift_coefficient: 1.2861330900340648
    aero_power_W: 0.2100282535486475
    damping_power_W: 0.00293082838557146
    input_power_W: 0.21296369657308006
    rotation_amplitude_deg: 69.11199064349607
    alpha_midstroke_deg: 24.65023121679029
    flip_phase_deg: -21.14755213395996
    flip_duration: 0.153375
    floquet_multipliers:
    - [0.20564518872114357, 0.0]
    - [0.10701419999439839, 0.0]
    - [0.0009136165345034304, 0.0]
    - [9.908046618053384e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.166866435628969e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.20564518872114357, 0.0]
  - [0.10701419999439839, 0.0]
  - [0.0009136165345034304, 0.0]
  - [9.908046618053384e-07, 0.0]
  arclength: 8.27833077044179
  newton_iterations: 5
- parameter: 12.021339166023598
  piece: 0
  frequency_hz: 12.021339166
  initial_state: [0.22334940260719036, -1.1513300628043315, 85.36682990457578, -20.65362309926318]
  metrics:
    stroke_amplitude_deg: 71.14047240302554
    mean_lift_N: 0.04953805799000674
    mean_lift_gf: 5.051476089185067
    mean_drag_N: 0.029257480488552
    lift_to_drag: 1.693175801976189
    lift_coefficient: 1.285027311549512
    aero_power_W: 0.2112871432194098
    damping_power_W: 0.0029546087573204156
    input_power_W: 0.21424579692378082
    rotation_amplitude_deg: 69.12738125737992
    alpha_midstroke_deg: 24.583888106717293
    flip_phase_deg: -21.234893702840818
    flip_duration: 0.153
    floquet_multipliers:
    - [0.21917810980870778, 0.0]
    - [0.10236455838123835, 0.0]
    - [0.014808035317475309, 0.0]
    - [5.362619318287189e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.887993654332863e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.21917810980870778, 0.0]
  - [0.10236455838123835, 0.0]
  - [0.014808035317475309, 0.0]
  - [5.362619318287189e-08, 0.0]
  arclength: 8.338471860395481
  newton_iterations: 6
- parameter: 12.069539762135454
  piece: 0
  frequency_hz: 12.0695397621
  initial_state: [0.20522564889298103, -1.1404864562764125, 86.20979537081719, -53.13488219175262]
  metrics:
    stroke_amplitude_deg: 70.99320848221707
    mean_lift_N: 0.049660753860278344
    mean_lift_gf: 5.063987586003206
    mean_drag_N: 0.029330807380477646
    lift_to_drag: 1.693126043756032
    lift_coefficient: 1.2832487534015298
    aero_power_W: 0.21255316617578043
    damping_power_W: 0.0029823533801222857
    input_power_W: 0.2155403197623986
    rotation_amplitude_deg: 69.1485363024649
    alpha_midstroke_deg: 24.632742476448044
    flip_phase_deg: -21.376421874433856
    flip_duration: 0.152125
    floquet_multipliers:
    - [0.23729418854621037, 0.0]
    - [0.08710117895948011, 0.0]
    - [0.06201238392978687, 0.0]
    - [1.2167856640188212e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.2270573325533206e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.23729418854621037, 0.0]
  - [0.08710117895948011, 0.0]
  - [0.06201238392978687, 0.0]
  - [1.2167856640188212e-08, 0.0]
  arclength: 8.398612950349172
  newton_iterations: 6
- parameter: 12.11356623506933
  piece: 0
  frequency_hz: 12.1135662351
  initial_state: [0.18784096861509247, -1.124534116407895, 86.21868478172362, -46.1740829921447]
  metrics:
    stroke_amplitude_deg: 70.87569241372944
    mean_lift_N: 0.04967873758816835
    mean_lift_gf: 5.0658214158931285
    mean_drag_N: 0.029307784542531485
    lift_to_drag: 1.6950697012281675
    lift_coefficient: 1.2786287235060838
    aero_power_W: 0.21377972401094913
    damping_power_W: 0.0030228252891284692
    input_power_W: 0.21680610208537907
    rotation_amplitude_deg: 69.18085970564664
    alpha_midstroke_deg: 24.656321986054685
    flip_phase_deg: -21.757390853940898
    flip_duration: 0.14925000000000002
    floquet_multipliers:
    - [0.7369147232678959, 0.0]
    - [0.15128219338806398, 0.0]
    - [0.1102704932583254, 0.0]
    - [1.7800159152216676e-09, 0.0]
    stable: true
    periodicity_residual: 0.004323365754516459
  verification: {status: verified, energy_balance_error: 1.638692484800233e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.620181364836367, 0.0]
  - [0.1456960624490341, 0.0]
  - [0.11415073073069823, 0.0]
  - [8.261169516463147e-10, 0.0]
  arclength: 8.458754040302862
  newton_iterations: 10
- parameter: 12.114022813941904
  piece: 0
  frequency_hz: 12.1140228139
  initial_state: [0.1873732768621208, -1.1233484857837475, 86.19162692609733, -45.11418197678962]
  metrics:
    stroke_amplitude_deg: 70.88431731189327
    mean_lift_N: 0.0496468825362807
    mean_lift_gf: 5.06257310460562
    mean_drag_N: 0.029274833488432815
    lift_to_drag: 1.6958894934755944
    lift_coefficient: 1.277401605991743
    aero_power_W: 0.2138487915530391
    damping_power_W: 0.0030290990065806093
    input_power_W: 0.21688078569296354
    rotation_amplitude_deg: 69.18914064846935
    alpha_midstroke_deg: 24.676898143004713
    flip_phase_deg: -21.86133354407888
    flip_duration: 0.1485
    floquet_multipliers:
    - [1.0203839163177733, 0.0]
    - [0.16116120650270735, 0.0]
    - [0.10617336471009362, 0.0]
    - [1.2693430627865619e-09, 0.0]
    stable: false
    periodicity_residual: 0.0036578884054964227
  verification: {status: verified, energy_balance_error: 1.334896189435876e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.3234699275541262, 0.0]
  - [0.1588110991474217, 0.0]
  - [0.10610749956472981, 0.0]
  - [2.204625849882995e-10, 0.0]
  arclength: 8.463264622049389
  newton_iterations: 4
- parameter: 12.11107974882226
  piece: 0
  frequency_hz: 12.1110797488
  initial_state: [0.18811273514197496, -1.1227851015037311, 86.15867826503205, -44.59354721406062]
  metrics:
    stroke_amplitude_deg: 70.90627351047021
    mean_lift_N: 0.049599272146355525
    mean_lift_gf: 5.05771819595433
    mean_drag_N: 0.02922876798466225
    lift_to_drag: 1.6969333833154605
    lift_coefficient: 1.276006314873695
    aero_power_W: 0.2138499715708915
    damping_power_W: 0.0030348226517652524
    input_power_W: 0.21688685121165935
    rotation_amplitude_deg: 69.19613426542192
    alpha_midstroke_deg: 24.64722825724274
    flip_phase_deg: -21.98135046685899
    flip_duration: 0.14775000000000002
    floquet_multipliers:
    - [1.981346178637957, 0.0]
    - [0.16480523859799656, 0.0]
    - [0.10268862320237829, 0.0]
    - [2.109686311269156e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.484157251137216e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.981346178637957, 0.0]
  - [0.16480523859799656, 0.0]
  - [0.10268862320237829, 0.0]
  - [2.109686311269156e-10, 0.0]
  arclength: 8.469128378319873
  newton_iterations: 3
- parameter: 12.105795602540857
  piece: 0
  frequency_hz: 12.1057956025
  initial_state: [0.18966956070936397, -1.12252400245709, 86.11701509094328, -44.34458814121822]
  metrics:
    stroke_amplitude_deg: 70.93681621093265
    mean_lift_N: 0.04953828448320461
    mean_lift_gf: 5.051499185063667
    mean_drag_N: 0.02917139386108281
    lift_to_drag: 1.698180235031313
    lift_coefficient: 1.2744519763361084
    aero_power_W: 0.21380220338496933
    damping_power_W: 0.0030402758980183973
    input_power_W: 0.2168441728919681
    rotation_amplitude_deg: 69.20278321038732
    alpha_midstroke_deg: 24.657317472687147
    flip_phase_deg: -22.118183082026356
    flip_duration: 0.14675000000000002
    floquet_multipliers:
    - [2.4775794993574554, 0.0]
    - [0.16865043894819723, 0.0]
    - [0.09756198721585553, 0.0]
    - [2.0633394494184803e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.81025820430139e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [2.4775794993574554, 0.0]
  - [0.16865043894819723, 0.0]
  - [0.09756198721585553, 0.0]
  - [2.0633394494184803e-09, 0.0]
  arclength: 8.476751261471502
  newton_iterations: 3
- parameter: 12.098751373221448
  piece: 0
  frequency_hz: 12.0987513732
  initial_state: [0.19179058144994593, -1.122139176946674, 86.0547855021307, -43.97374578517866]
  metrics:
    stroke_amplitude_deg: 70.97214115122445
    mean_lift_N: 0.049454282028738986
    mean_lift_gf: 5.042933318588814
    mean_drag_N: 0.02909434217672097
    lift_to_drag: 1.6997903485272285
    lift_coefficient: 1.272505162209177
    aero_power_W: 0.21371670792722286
    damping_power_W: 0.0030466563128794403
    input_power_W: 0.2167647454606949
    rotation_amplitude_deg: 69.21091088054669
    alpha_midstroke_deg: 24.692806665605406
    flip_phase_deg: -22.29906464919574
    flip_duration: 0.14575000000000002
    floquet_multipliers:
    - [1.3700134941598585, 0.0]
    - [0.17429685145711565, 0.0]
    - [0.0902170732661352, 0.0]
    - [1.0666269196283155e-09, 0.0]
    stable: false
    periodicity_residual: 0.002436461433878125
  verification: {status: verified, energy_balance_error: 6.371979860802372e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.243311431455154, 0.0]
  - [0.17412127544217154, 0.0]
  - [0.08792616025149023, 0.0]
  - [3.1138243936803864e-10, 0.0]
  arclength: 8.486661009568621
  newton_iterations: 4
- parameter: 12.106385043589574
  piece: 0
  frequency_hz: 12.1063850436
  initial_state: [0.18884547225911597, -1.1195045085092377, 86.02059906324652, -41.304398891753834]
  metrics:
    stroke_amplitude_deg: 70.94507304498893
    mean_lift_N: 0.04943853942069501
    mean_lift_gf: 5.041328019323114
    mean_drag_N: 0.0290756318293652
    lift_to_drag: 1.700342737548496
    lift_coefficient: 1.2714660180903636
    aero_power_W: 0.21390207945673168
    damping_power_W: 0.0030536865262446693
    input_power_W: 0.2169604901557194
    rotation_amplitude_deg: 69.21693037846269
    alpha_midstroke_deg: 24.689818090350688
    flip_phase_deg: -22.403482300861373
    flip_duration: 0.14550000000000002
    floquet_multipliers:
    - [0.36613166575949285, 0.0]
    - [0.1694134559969924, 0.0]
    - [0.048865818369125846, 0.0]
    - [7.787599417754642e-09, 0.0]
    stable: true
    periodicity_residual: 0.0015525804778742343
  verification: {status: verified, energy_balance_error: 2.1774345825143064e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.38746313271922767, 0.0]
  - [0.16957874747448837, 0.0]
  - [0.051594599452371985, 0.0]
  - [1.6627734813204085e-08, 0.0]
  arclength: 8.489881677700184
  newton_iterations: 9
- parameter: 12.10807940226226
  piece: 0
  frequency_hz: 12.1080794023
  initial_state: [0.18821488766139094, -1.119031924403604, 86.01547499559305, -40.813901180133804]
  metrics:
    stroke_amplitude_deg: 70.93768396120261
    mean_lift_N: 0.049438058964851345
    mean_lift_gf: 5.041279026461773
    mean_drag_N: 0.029074811938756266
    lift_to_drag: 1.700374161283953
    lift_coefficient: 1.2713626583505884
    aero_power_W: 0.21393674013565697
    damping_power_W: 0.0030547170975275314
    input_power_W: 0.2169961998991373
    rotation_amplitude_deg: 69.21933272237939
    alpha_midstroke_deg: 24.64404104641581
    flip_phase_deg: -22.416206909718206
    flip_duration: 0.14550000000000002
    floquet_multipliers:
    - [0.3254240871491445, 0.0]
    - [0.1676920094141672, 0.0]
    - [0.04064847056691961, 0.0]
    - [3.00065495797159e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.185598621079163e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.3254240871491445, 0.0]
  - [0.1676920094141672, 0.0]
  - [0.04064847056691961, 0.0]
  - [3.00065495797159e-08, 0.0]
  arclength: 8.491814078579123
  newton_iterations: 2
- parameter: 12.110856746623801
  piece: 0
  frequency_hz: 12.1108567466
  initial_state: [0.18719282398458606, -1.1183262406737264, 86.00920125286056, -40.06549242444423]
  metrics:
    stroke_amplitude_deg: 70.92546831998766
    mean_lift_N: 0.04943940962111113
    mean_lift_gf: 5.041416755070399
    mean_drag_N: 0.02907547210143671
    lift_to_drag: 1.70038200750894
    lift_coefficient: 1.271252115708772
    aero_power_W: 0.21399210682743475
    damping_power_W: 0.0030561548117107335
    input_power_W: 0.2170530332244039
    rotation_amplitude_deg: 69.21930546178248
    alpha_midstroke_deg: 24.624805867820655
    flip_phase_deg: -22.43122511192829
    flip_duration: 0.14575000000000002
    floquet_multipliers:
    - [0.2690585774316052, 0.0]
    - [0.1642338233703478, 0.0]
    - [0.025539264144456016, 0.0]
    - [3.5595650442769444e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.1983499550899605e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2690585774316052, 0.0]
  - [0.1642338233703478, 0.0]
  - [0.025539264144456016, 0.0]
  - [3.5595650442769444e-08, 0.0]
  arclength: 8.494905919985424
  newton_iterations: 2
- parameter: 12.115375775205761
  piece: 0
  frequency_hz: 12.1153757752
  initial_state: [0.18554688230852867, -1.117281556787299, 86.00187720535057, -38.91983407677535]
  metrics:
    stroke_amplitude_deg: 70.90553860534445
    mean_lift_N: 0.049444498753817165
    mean_lift_gf: 5.041935702183433
    mean_drag_N: 0.029079265470745536
    lift_to_drag: 1.700335202880539
    lift_coefficient: 1.2711489739472892
    aero_power_W: 0.21408011204980965
    damping_power_W: 0.0030581525834313963
    input_power_W: 0.21714308211143518
    rotation_amplitude_deg: 69.22169462150553
    alpha_midstroke_deg: 24.646008328291725
    flip_phase_deg: -22.447733457746953
    flip_duration: 0.14575000000000002
    floquet_multipliers:
    - [0.22994736724388032, 0.0]
    - [0.15877277742687185, 0.0]
    - [0.009550775346683311, 0.0]
    - [9.462724527940425e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.2185731856139322e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.22994736724388032, 0.0]
  - [0.15877277742687185, 0.0]
  - [0.009550775346683311, 0.0]
  - [9.462724527940425e-08, 0.0]
  arclength: 8.499852866235505
  newton_iterations: 2
- parameter: 12.122679045821354
  piece: 0
  frequency_hz: 12.1226790458
  initial_state: [0.18290904151231743, -1.1157484530785677, 85.99349661064697, -37.14770742399855]
  metrics:
    stroke_amplitude_deg: 70.8731334163603
    mean_lift_N: 0.049456217528539334
    mean_lift_gf: 5.0431306846414765
    mean_drag_N: 0.029088745051719576
    lift_to_drag: 1.700183952267674
    lift_coefficient: 1.2710802967616703
    aero_power_W: 0.2142188462231233
    damping_power_W: 0.0030609526106462463
    input_power_W: 0.21728469063049752
    rotation_amplitude_deg: 69.22160811637981
    alpha_midstroke_deg: 24.632840163092855
    flip_phase_deg: -22.464432510510253
    flip_duration: 0.14575000000000002
    floquet_multipliers:
    - [0.2078904439722702, 0.0]
    - [0.15107357412865513, 0.0]
    - [0.00024928676394428504, 0.0]
    - [4.35860466303334e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.2513305994034096e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2078904439722702, 0.0]
  - [0.15107357412865513, 0.0]
  - [0.00024928676394428504, 0.0]
  - [4.35860466303334e-06, 0.0]
  arclength: 8.507767980235636
  newton_iterations: 2
- parameter: 12.134426992562918
  piece: 0
  frequency_hz: 12.1344269926
  initial_state: [0.178693189576882, -1.1135354014046173, 85.98378652413689, -34.36414387860995]
  metrics:
    stroke_amplitude_deg: 70.82055137206184
    mean_lift_N: 0.04947894335595843
    mean_lift_gf: 5.045448074108735
    mean_drag_N: 0.02910789512566552
    lift_to_drag: 1.699846146289396
    lift_coefficient: 1.2710886310594351
    aero_power_W: 0.21443571042870757
    damping_power_W: 0.00306493710991013
    input_power_W: 0.21750566233776117
    rotation_amplitude_deg: 69.22665506866157
    alpha_midstroke_deg: 24.620599640636367
    flip_phase_deg: -22.479132980494978
    flip_duration: 0.146
    floquet_multipliers:
    - [0.2007684274771015, 0.0]
    - [0.1430196384899725, 0.0]
    - [0.0048048527915369645, 0.0]
    - [1.761845511246002e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.3055947553587713e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2007684274771015, 0.0]
  - [0.1430196384899725, 0.0]
  - [0.0048048527915369645, 0.0]
  - [1.761845511246002e-07, 0.0]
  arclength: 8.520432162635846
  newton_iterations: 2
- parameter: 12.153255929540778
  piece: 0
  frequency_hz: 12.1532559295
  initial_state: [0.17197144494070846, -1.1104549997478175, 85.97127483856882, -29.903215310922032]
  metrics:
    stroke_amplitude_deg: 70.73499595579577
    mean_lift_N: 0.049518861559507354
    mean_lift_gf: 5.049518598043915
    mean_drag_N: 0.029142655784769038
    lift_to_drag: 1.699188362420546
    lift_coefficient: 1.2712450345099835
    aero_power_W: 0.21476975866305983
    damping_power_W: 0.0030707029066362503
    input_power_W: 0.21784568364197723
    rotation_amplitude_deg: 69.22998071280053
    alpha_midstroke_deg: 24.66597905461423
    flip_phase_deg: -22.488285433866615
    flip_duration: 0.14650000000000002
    floquet_multipliers:
    - [0.19789088790312725, 0.0]
    - [0.13684884182842286, 0.0]
    - [0.023113013473748376, 0.0]
    - [4.490228627733964e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.3971428737285906e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.19789088790312725, 0.0]
  - [0.13684884182842286, 0.0]
  - [0.023113013473748376, 0.0]
  - [4.490228627733964e-08, 0.0]
  arclength: 8.54069485447618
  newton_iterations: 2
- parameter: 12.183348152478471
  piece: 0
  frequency_hz: 12.1833481525
  initial_state: [0.1613432443869451, -1.1064782756621403, 85.9493480616333, -22.6103196132451]
  metrics:
    stroke_amplitude_deg: 70.59143495186602
    mean_lift_N: 0.0495843093218196
    mean_lift_gf: 5.056192412477206
    mean_drag_N: 0.02920557675225702
    lift_to_drag: 1.6977685372362215
    lift_coefficient: 1.2718020169637334
    aero_power_W: 0.21525985415253335
    damping_power_W: 0.0030784686587618363
    input_power_W: 0.2183405209029733
    rotation_amplitude_deg: 69.2337098051538
    alpha_midstroke_deg: 24.652232427999117
    flip_phase_deg: -22.47859598970767
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [0.1957199461136039, 0.0]
    - [0.13249756895532455, 0.0]
    - [0.050912896705150416, 0.0]
    - [2.232923142912041e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0067264056233378e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.1957199461136039, 0.0]
  - [0.13249756895532455, 0.0]
  - [0.050912896705150416, 0.0]
  - [2.232923142912041e-08, 0.0]
  arclength: 8.573115161420718
  newton_iterations: 5
- parameter: 12.22237035070027
  piece: 0
  frequency_hz: 12.2223703507
  initial_state: [0.14758934885840752, -1.1031068031938966, 85.92027243404083, -12.626363376015629]
  metrics:
    stroke_amplitude_deg: 70.40505959005198
    mean_lift_N: 0.049666713907776265
    mean_lift_gf: 5.064595341709581
    mean_drag_N: 0.02928439808410842
    lift_to_drag: 1.6960127971600203
    lift_coefficient: 1.272504652282027
    aero_power_W: 0.2158599266945203
    damping_power_W: 0.0030885404981078847
    input_power_W: 0.2189506894323158
    rotation_amplitude_deg: 69.23777247086599
    alpha_midstroke_deg: 24.643786375424053
    flip_phase_deg: -22.45866313562578
    flip_duration: 0.14875
    floquet_multipliers:
    - [0.1953861932735551, 0.0]
    - [0.12980670655065907, 0.0]
    - [0.06962543656138494, 0.0]
    - [1.5706047050478373e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0149498470935702e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.1953861932735551, 0.0]
  - [0.12980670655065907, 0.0]
  - [0.06962543656138494, 0.0]
  - [1.5706047050478373e-08, 0.0]
  arclength: 8.615261560448616
  newton_iterations: 2
- parameter: 12.28437659349684
  piece: 0
  frequency_hz: 12.2843765935
  initial_state: [0.12594160442619332, -1.1018238917565002, 85.85985588734468, 4.528382861127267]
  metrics:
    stroke_amplitude_deg: 70.09861603872922
    mean_lift_N: 0.04978440677385704
    mean_lift_gf: 5.076596674079021
    mean_drag_N: 0.029406451526147032
    lift_to_drag: 1.6929756631666608
    lift_coefficient: 1.273739967875762
    aero_power_W: 0.21669982338595986
    damping_power_W: 0.003103589664060125
    input_power_W: 0.21980571191502543
    rotation_amplitude_deg: 69.24299908123767
    alpha_midstroke_deg: 24.651558991350292
    flip_phase_deg: -22.411207871586388
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.1976492002842369, 0.0]
    - [0.1274831678462192, 0.0]
    - [0.08249601538741602, 0.0]
    - [1.7810685998325706e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.045862268735763e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.1976492002842369, 0.0]
  - [0.1274831678462192, 0.0]
  - [0.08249601538741602, 0.0]
  - [1.7810685998325706e-08, 0.0]
  arclength: 8.682695798893253
  newton_iterations: 2
- parameter: 12.382256226789341
  piece: 0
  frequency_hz: 12.3822562268
  initial_state: [0.09217302993232906, -1.1108482726730777, 85.7146934461004, 35.23474158990651]
  metrics:
    stroke_amplitude_deg: 69.58191146824245
    mean_lift_N: 0.04992649794590872
    mean_lift_gf: 5.091085941265235
    mean_drag_N: 0.02958485007946519
    lift_to_drag: 1.6875697464007986
    lift_coefficient: 1.2760021077974752
    aero_power_W: 0.2177196463020042
    damping_power_W: 0.0031255430712385985
    input_power_W: 0.22084212420145397
    rotation_amplitude_deg: 69.24725872471446
    alpha_midstroke_deg: 24.68330487477737
    flip_phase_deg: -22.306575728641775
    flip_duration: 0.15425
    floquet_multipliers:
    - [0.20094980785861166, 0.0]
    - [0.12482277484475754, 0.0]
    - [0.08355330003999198, 0.0]
    - [2.029811325154528e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.3879470684792849e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.20094980785861166, 0.0]
  - [0.12482277484475754, 0.0]
  - [0.08355330003999198, 0.0]
  - [2.029811325154528e-08, 0.0]
  arclength: 8.790590580404672
  newton_iterations: 5
- parameter: 12.445293296149094
  piece: 0
  frequency_hz: 12.4452932961
  initial_state: [0.07072005894109887, -1.124627782740916, 85.60575004206254, 57.27103877619697]
  metrics:
    stroke_amplitude_deg: 69.23868119822116
    mean_lift_N: 0.04998939906572143
    mean_lift_gf: 5.097500070433984
    mean_drag_N: 0.029685361487738645
    lift_to_drag: 1.6839747458143384
    lift_coefficient: 1.2772697912294766
    aero_power_W: 0.21820992520870106
    damping_power_W: 0.0031397550454190038
    input_power_W: 0.22134873540454195
    rotation_amplitude_deg: 69.24968100064248
    alpha_midstroke_deg: 24.639196827427046
    flip_phase_deg: -22.242264595534856
    flip_duration: 0.15625000000000003
    floquet_multipliers:
    - [0.200462346360966, 0.0]
    - [0.122482899936652, 0.0]
    - [0.06919130127566608, 0.0]
    - [-8.789818077106315e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.268601654244879e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.200462346360966, 0.0]
  - [0.122482899936652, 0.0]
  - [0.06919130127566608, 0.0]
  - [-8.789818077106315e-09, 0.0]
  arclength: 8.860722188387093
  newton_iterations: 6
- parameter: 12.502976203690734
  piece: 0
  frequency_hz: 12.5029762037
  initial_state: [0.051294198868375045, -1.1427515962466739, 85.61889826266516, 72.40571579669312]
  metrics:
    stroke_amplitude_deg: 68.91296846419762
    mean_lift_N: 0.05002600098516078
    mean_lift_gf: 5.1012324275018255
    mean_drag_N: 0.029766625213484627
    lift_to_drag: 1.6806070767638925
    lift_coefficient: 1.2784378900519993
    aero_power_W: 0.21853067229763737
    damping_power_W: 0.0031525978133117587
    input_power_W: 0.2216824812156533
    rotation_amplitude_deg: 69.25024960094599
    alpha_midstroke_deg: 24.667494769631798
    flip_phase_deg: -22.179653745288586
    flip_duration: 0.15825000000000003
    floquet_multipliers:
    - [0.20534664997420427, 0.0]
    - [0.12190631151707144, 0.0]
    - [0.08472139786110937, 0.0]
    - [2.6745078933080368e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.5586722573355987e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.20534664997420427, 0.0]
  - [0.12190631151707144, 0.0]
  - [0.08472139786110937, 0.0]
  - [2.6745078933080368e-08, 0.0]
  arclength: 8.930853796369515
  newton_iterations: 7
- parameter: 12.530578117046227
  piece: 0
  frequency_hz: 12.530578117
  initial_state: [0.041997509327162987, -1.15157404871168, 85.96185933942263, 60.80137217200741]
  metrics:
    stroke_amplitude_deg: 68.75741241830609
    mean_lift_N: 0.050034484393539434
    mean_lift_gf: 5.102097494408328
    mean_drag_N: 0.029798565507452537
    lift_to_drag: 1.6790903703410136
    lift_coefficient: 1.27879442632674
    aero_power_W: 0.21865371954428994
    damping_power_W: 0.003159416212624304
    input_power_W: 0.2218165981364695
    rotation_amplitude_deg: 69.25375958563923
    alpha_midstroke_deg: 24.642861705682346
    flip_phase_deg: -22.161321976887297
    flip_duration: 0.159
    floquet_multipliers:
    - [0.21106646347340613, 0.0]
    - [0.12041948197505366, 0.0]
    - [0.018152844195362623, 0.0]
    - [1.328173509388318e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5609199601596484e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.21106646347340613, 0.0]
  - [0.12041948197505366, 0.0]
  - [0.018152844195362623, 0.0]
  - [1.328173509388318e-07, 0.0]
  arclength: 8.972932761158969
  newton_iterations: 3
- parameter: 12.566456615086352
  piece: 0
  frequency_hz: 12.5664566151
  initial_state: [0.029876402462118482, -1.1592102298283258, 86.7012296344919, 24.966311896510817]
  metrics:
    stroke_amplitude_deg: 68.54500908196222
    mean_lift_N: 0.0500377227252122
    mean_lift_gf: 5.102427712339301
    mean_drag_N: 0.029840838568140692
    lift_to_drag: 1.676820261299042
    lift_coefficient: 1.2794778101496151
    aero_power_W: 0.21875103569919507
    damping_power_W: 0.0031675881322660226
    input_power_W: 0.22192075523790727
    rotation_amplitude_deg: 69.25387594799189
    alpha_midstroke_deg: 24.683476394327812
    flip_phase_deg: -22.12361508573065
    flip_duration: 0.16
    floquet_multipliers:
    - [0.21402547986613646, 0.0]
    - [0.11868699693652726, 0.0]
    - [-0.005325502326931482, 0.0]
    - [-4.686103638485562e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.604358293994108e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.21402547986613646, 0.0]
  - [0.11868699693652726, 0.0]
  - [-0.005325502326931482, 0.0]
  - [-4.686103638485562e-07, 0.0]
  arclength: 9.027635415385259
  newton_iterations: 4
- parameter: 12.615889350328565
  piece: 0
  frequency_hz: 12.6158893503
  initial_state: [0.013016672087097439, -1.1573759613106245, 87.81772988346181, -39.91653917791439]
  metrics:
    stroke_amplitude_deg: 68.25231442976623
    mean_lift_N: 0.0500263184503338
    mean_lift_gf: 5.101264799940224
    mean_drag_N: 0.029886540374281977
    lift_to_drag: 1.6738745208991317
    lift_coefficient: 1.2800902986703702
    aero_power_W: 0.21882830542352766
    damping_power_W: 0.0031799756615108455
    input_power_W: 0.22201412005739818
    rotation_amplitude_deg: 69.25621033919481
    alpha_midstroke_deg: 24.686722628483437
    flip_phase_deg: -22.090736199538494
    flip_duration: 0.16100000000000003
    floquet_multipliers:
    - [0.21388761751530724, 0.0]
    - [0.1194565349480911, 0.0]
    - [0.061948461194570724, 0.0]
    - [4.0460277382162894e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.630000451397239e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.21388761751530724, 0.0]
  - [0.1194565349480911, 0.0]
  - [0.061948461194570724, 0.0]
  - [4.0460277382162894e-08, 0.0]
  arclength: 9.098748865879434
  newton_iterations: 5
- parameter: 12.646535382453342
  piece: 0
  frequency_hz: 12.6465353825
  initial_state: [0.002491734451170645, -1.1488206078052872, 88.28325246017663, -71.42563013412418]
  metrics:
    stroke_amplitude_deg: 68.05881427897603
    mean_lift_N: 0.05000847621964786
    mean_lift_gf: 5.09944539874961
    mean_drag_N: 0.02991502131602955
    lift_to_drag: 1.671684458832443
    lift_coefficient: 1.2806908562918633
    aero_power_W: 0.21880668509393073
    damping_power_W: 0.0031872888900863726
    input_power_W: 0.22199203164075124
    rotation_amplitude_deg: 69.25519039545713
    alpha_midstroke_deg: 24.709226100084724
    flip_phase_deg: -22.05692877188705
    flip_duration: 0.16175
    floquet_multipliers:
    - [0.22150842360099945, 0.0]
    - [0.11744316704800072, 0.0]
    - [0.05252283377060264, 0.0]
    - [3.298729322349903e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.749608044512024e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.22150842360099945, 0.0]
  - [0.11744316704800072, 0.0]
  - [0.05252283377060264, 0.0]
  - [3.298729322349903e-08, 0.0]
  arclength: 9.144972608700648
  newton_iterations: 4
- parameter: 12.692659080692408
  piece: 0
  frequency_hz: 12.6926590807
  initial_state: [-0.013403050749197934, -1.1304210279912845, 88.24645689740515, -81.41028934682792]
  metrics:
    stroke_amplitude_deg: 67.77816594577148
    mean_lift_N: 0.049965268649847176
    mean_lift_gf: 5.095039452804697
    mean_drag_N: 0.029937014134176616
    lift_to_drag: 1.6690130961593113
    lift_coefficient: 1.280843126145307
    aero_power_W: 0.21875930180309375
    damping_power_W: 0.003200740784997419
    input_power_W: 0.221960858896967
    rotation_amplitude_deg: 69.25526855647753
    alpha_midstroke_deg: 24.6753836266392
    flip_phase_deg: -22.052929914388436
    flip_duration: 0.161875
    floquet_multipliers:
    - [0.22485006904950464, 0.0]
    - [0.1123160292384717, 0.0]
    - [0.012161574220723793, 0.0]
    - [1.5848377338305403e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.6777154310067052e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.22485006904950464, 0.0]
  - [0.1123160292384717, 0.0]
  - [0.012161574220723793, 0.0]
  - [1.5848377338305403e-07, 0.0]
  arclength: 9.205063474368227
  newton_iterations: 8
- parameter: 12.720939553774052
  piece: 0
  frequency_hz: 12.7209395538
  initial_state: [-0.02311780629140713, -1.1190997735948751, 88.00436315676609, -76.43172698818059]
  metrics:
    stroke_amplitude_deg: 67.60016448454707
    mean_lift_N: 0.049926387531781254
    mean_lift_gf: 5.091074682157643
    mean_drag_N: 0.02994512191202211
    lift_to_drag: 1.6672627908633506
    lift_coefficient: 1.2808811407228626
    aero_power_W: 0.21868506626583936
    damping_power_W: 0.0032097545540221194
    input_power_W: 0.22189165640504482
    rotation_amplitude_deg: 69.25717389826269
    alpha_midstroke_deg: 24.7000328175439
    flip_phase_deg: -22.055693123098273
    flip_duration: 0.16175
    floquet_multipliers:
    - [0.22881966571142265, 0.0]
    - [0.10830149274488933, 0.0]
    - [0.0019150698381826398, 0.0]
    - [1.4296390597668538e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.4261080691024964e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.22881966571142265, 0.0]
  - [0.10830149274488933, 0.0]
  - [0.0019150698381826398, 0.0]
  - [1.4296390597668538e-06, 0.0]
  arclength: 9.241117993768775
  newton_iterations: 3
- parameter: 12.75986389415127
  piece: 0
  frequency_hz: 12.7598638942
  initial_state: [-0.036479881552453734, -1.1043263737707856, 87.65261043176238, -68.57761528685474]
  metrics:
    stroke_amplitude_deg: 67.35654731757812
    mean_lift_N: 0.049854556063043426
    mean_lift_gf: 5.083749910830245
    mean_drag_N: 0.02994151839864555
    lift_to_drag: 1.665064389830633
    lift_coefficient: 1.280459086223905
    aero_power_W: 0.2185502349344748
    damping_power_W: 0.0032241838457037035
    input_power_W: 0.2217709109631077
    rotation_amplitude_deg: 69.26253874035417
    alpha_midstroke_deg: 24.741461604963344
    flip_phase_deg: -22.092520956030366
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [0.24160909025468588, 0.0]
    - [0.1030145588454914, 0.0]
    - [-1.3836300859375317e-05, 8.918691399613258e-06]
    - [-1.3836300859375317e-05, -8.918691399613258e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.5817300184186672e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.24160909025468588, 0.0]
  - [0.1030145588454914, 0.0]
  - [-1.3836300859375317e-05, 8.918691399613258e-06]
  - [-1.3836300859375317e-05, -8.918691399613258e-06]
  arclength: 9.287988868989487
  newton_iterations: 8
- parameter: 12.784105112607206
  piece: 0
  frequency_hz: 12.7841051126
  initial_state: [-0.04481173664353987, -1.0955778588154708, 87.42120506526466, -62.97657840543218]
  metrics:
    stroke_amplitude_deg: 67.20554721038808
    mean_lift_N: 0.04979539633263535
    mean_lift_gf: 5.077717297204994
    mean_drag_N: 0.029926553835602516
    lift_to_drag: 1.6639201628820892
    lift_coefficient: 1.2798257847026868
    aero_power_W: 0.21844921635386155
    damping_power_W: 0.0032349444769676043
    input_power_W: 0.22168087438005304
    rotation_amplitude_deg: 69.26722737007107
    alpha_midstroke_deg: 24.727339836644504
    flip_phase_deg: -22.143279425348055
    flip_duration: 0.16100000000000003
    floquet_multipliers:
    - [0.2609600994023148, 0.0]
    - [0.09707802032531758, 0.0]
    - [0.005091537175785225, 0.0]
    - [5.389915785392855e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.4825143510026899e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2609600994023148, 0.0]
  - [0.09707802032531758, 0.0]
  - [0.005091537175785225, 0.0]
  - [5.389915785392855e-07, 0.0]
  arclength: 9.316111394121913
  newton_iterations: 3
- parameter: 12.814555434588526
  piece: 0
  frequency_hz: 12.8145554346
  initial_state: [-0.055384462769640756, -1.0849370253542197, 87.10686054973009, -54.79239356944485]
  metrics:
    stroke_amplitude_deg: 67.01753949350234
    mean_lift_N: 0.04969364931703988
    mean_lift_gf: 5.067341989062512
    mean_drag_N: 0.029883979876949893
    lift_to_drag: 1.6628859181962432
    lift_coefficient: 1.2782900718406889
    aero_power_W: 0.2183077588704166
    damping_power_W: 0.0032521484258753387
    input_power_W: 0.22155697125030005
    rotation_amplitude_deg: 69.27544660992183
    alpha_midstroke_deg: 24.757033494307507
    flip_phase_deg: -22.264942165978926
    flip_duration: 0.15975
    floquet_multipliers:
    - [0.29926355623998446, 0.0]
    - [0.06085166670983232, 0.011864792084935738]
    - [0.06085166670983232, -0.011864792084935738]
    - [5.650267686525345e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.3251878175218663e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.29926355623998446, 0.0]
  - [0.06085166670983232, 0.011864792084935738]
  - [0.06085166670983232, -0.011864792084935738]
  - [5.650267686525345e-08, 0.0]
  arclength: 9.352670676794068
  newton_iterations: 2
- parameter: 12.836673634009573
  piece: 0
  frequency_hz: 12.836673634
  initial_state: [-0.06323248002598907, -1.0772623809076671, 86.85257983614696, -47.483669511187806]
  metrics:
    stroke_amplitude_deg: 66.8871968512245
    mean_lift_N: 0.04958388119843062
    mean_lift_gf: 5.056148756041117
    mean_drag_N: 0.029820494840406088
    lift_to_drag: 1.6627450840032876
    lift_coefficient: 1.276033566877767
    aero_power_W: 0.21821414515983903
    damping_power_W: 0.0032698370915462986
    input_power_W: 0.22148382660598934
    rotation_amplitude_deg: 69.28545376577347
    alpha_midstroke_deg: 24.73883583458658
    flip_phase_deg: -22.44248971435731
    flip_duration: 0.158
    floquet_multipliers:
    - [0.39927792748621305, 0.0]
    - [0.08765028749451903, 0.053559363449941305]
    - [0.08765028749451903, -0.053559363449941305]
    - [1.3942356245857078e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.027393303431773e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.39927792748621305, 0.0]
  - [0.08765028749451903, 0.053559363449941305]
  - [0.08765028749451903, -0.053559363449941305]
  - [1.3942356245857078e-08, 0.0]
  arclength: 9.381918102931792
  newton_iterations: 6
- parameter: 12.845272641502394
  piece: 0
  frequency_hz: 12.8452726415
  initial_state: [-0.06660817672222916, -1.073438550155957, 86.71560188274226, -43.20568716004014]
  metrics:
    stroke_amplitude_deg: 66.84129949959625
    mean_lift_N: 0.049497043981752434
    mean_lift_gf: 5.047293824267455
    mean_drag_N: 0.029754291799855913
    lift_to_drag: 1.6635262003443863
    lift_coefficient: 1.273841553517489
    aero_power_W: 0.21819713064321028
    damping_power_W: 0.00328330819959044
    input_power_W: 0.2214803904301245
    rotation_amplitude_deg: 69.29467024911965
    alpha_midstroke_deg: 24.770625399532374
    flip_phase_deg: -22.62026628702514
    flip_duration: 0.1565
    floquet_multipliers:
    - [0.6384024545367153, 0.0]
    - [0.11358361186458948, 0.055499448230377876]
    - [0.11358361186458948, -0.055499448230377876]
    - [7.431313464361444e-09, 0.0]
    stable: true
    periodicity_residual: 0.0011092226512668655
  verification: {status: verified, energy_balance_error: -2.1858673869499416e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.6431411294331568, 0.0]
  - [0.11056786860431334, 0.05380615585754316]
  - [0.11056786860431334, -0.05380615585754316]
  - [1.9453485092928257e-08, 0.0]
  arclength: 9.396541816000653
  newton_iterations: 4
- parameter: 12.847327838713817
  piece: 0
  frequency_hz: 12.8473278387
  initial_state: [-0.06781228837605777, -1.071233390302832, 86.63728233144148, -40.47219766408228]
  metrics:
    stroke_amplitude_deg: 66.83765300277678
    mean_lift_N: 0.04942104859390249
    mean_lift_gf: 5.039544451357242
    mean_drag_N: 0.02968603866232139
    lift_to_drag: 1.6647909529481784
    lift_coefficient: 1.2716176029456394
    aero_power_W: 0.21822682074959976
    damping_power_W: 0.003294762332004934
    input_power_W: 0.22152160705556778
    rotation_amplitude_deg: 69.30607110271768
    alpha_midstroke_deg: 24.743195830694564
    flip_phase_deg: -22.803260788437914
    flip_duration: 0.155
    floquet_multipliers:
    - [1.0822122329513222, 0.0]
    - [0.12806079286394229, 0.04656457395586701]
    - [0.12806079286394229, -0.04656457395586701]
    - [3.884920125829003e-09, 0.0]
    stable: false
    periodicity_residual: 0.002059901554200494
  verification: {status: verified, energy_balance_error: 1.0822403921342176e-07, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.018882856123959, 0.0]
  - [0.12755102347729336, 0.047608835267845075]
  - [0.12755102347729336, -0.047608835267845075]
  - [1.7669291979960573e-09, 0.0]
  arclength: 9.406047229495414
  newton_iterations: 3
- parameter: 12.84232200440156
  piece: 0
  frequency_hz: 12.8423220044
  initial_state: [-0.06693781980795795, -1.069545627905129, 86.58865322322195, -38.2291133887698]
  metrics:
    stroke_amplitude_deg: 66.88647890097734
    mean_lift_N: 0.049315095970133664
    mean_lift_gf: 5.028740290530779
    mean_drag_N: 0.029575574455537587
    lift_to_drag: 1.6674264787069975
    lift_coefficient: 1.2680275095500915
    aero_power_W: 0.21834240633793328
    damping_power_W: 0.0033100741864663776
    input_power_W: 0.2216525727880827
    rotation_amplitude_deg: 69.32306766126057
    alpha_midstroke_deg: 24.757538898693074
    flip_phase_deg: -23.10214669281239
    flip_duration: 0.153
    floquet_multipliers:
    - [2.2279565736026496, 0.0]
    - [0.13860441533548976, 0.029822106928990656]
    - [0.13860441533548976, -0.029822106928990656]
    - [3.3207808376834896e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.1625360753940296e-07, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [2.2279565736026496, 0.0]
  - [0.13860441533548976, 0.029822106928990656]
  - [0.13860441533548976, -0.029822106928990656]
  - [3.3207808376834896e-10, 0.0]
  arclength: 9.418404267038602
  newton_iterations: 3
- parameter: 12.830751779297916
  piece: 0
  frequency_hz: 12.8307517793
  initial_state: [-0.06383426746257735, -1.0691093243923364, 86.59322867089418, -37.654144460348554]
  metrics:
    stroke_amplitude_deg: 66.97520039884407
    mean_lift_N: 0.049217163182508454
    mean_lift_gf: 5.018753925398424
    mean_drag_N: 0.02946118759761442
    lift_to_drag: 1.6705763479301747
    lift_coefficient: 1.2644361360170873
    aero_power_W: 0.21849826629595703
    damping_power_W: 0.003322792134175799
    input_power_W: 0.22182118181917673
    rotation_amplitude_deg: 69.33895609988828
    alpha_midstroke_deg: 24.713394010985674
    flip_phase_deg: -23.409422963342557
    flip_duration: 0.151125
    floquet_multipliers:
    - [3.494927715856229, 0.0]
    - [0.15818571339358614, 0.0]
    - [0.12647388261979686, 0.0]
    - [1.1587233419236085e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.562545600395103e-07, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [3.494927715856229, 0.0]
  - [0.15818571339358614, 0.0]
  - [0.12647388261979686, 0.0]
  - [1.1587233419236085e-10, 0.0]
  arclength: 9.434468415844746
  newton_iterations: 5
- parameter: 12.823234193550155
  piece: 0
  frequency_hz: 12.8232341936
  initial_state: [-0.06172350102488607, -1.0687793749596535, 86.5867025409724, -37.20759123128201]
  metrics:
    stroke_amplitude_deg: 67.02650547127661
    mean_lift_N: 0.04914714033868021
    mean_lift_gf: 5.011613582485375
    mean_drag_N: 0.029383149201311156
    lift_to_drag: 1.6726301187786614
    lift_coefficient: 1.262183567213612
    aero_power_W: 0.21857639846908336
    damping_power_W: 0.003330186740982196
    input_power_W: 0.22190673073859624
    rotation_amplitude_deg: 69.34927763394712
    alpha_midstroke_deg: 24.75175947368442
    flip_phase_deg: -23.61536100572053
    flip_duration: 0.150375
    floquet_multipliers:
    - [1.1410862414520082, 0.0]
    - [0.185069845563396, 0.0]
    - [0.08676256793278021, 0.0]
    - [4.552854765072942e-09, 0.0]
    stable: false
    periodicity_residual: 0.00337330075420813
  verification: {status: verified, energy_balance_error: 6.558094483901112e-07, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.5052861852862913, 0.0]
  - [0.1813688118559245, 0.0]
  - [0.09491781416043414, 0.0]
  - [1.7914196038347792e-09, 0.0]
  arclength: 9.44491011256874
  newton_iterations: 4
- parameter: 12.822989548736956
  piece: 0
  frequency_hz: 12.8229895487
  initial_state: [-0.06167804185018342, -1.068439810597533, 86.57014688400994, -36.714425476686245]
  metrics:
    stroke_amplitude_deg: 67.0262527670455
    mean_lift_N: 0.04912696620708856
    mean_lift_gf: 5.0095563935787
    mean_drag_N: 0.02936500046684552
    lift_to_drag: 1.6729768576899988
    lift_coefficient: 1.2617231166569418
    aero_power_W: 0.21857530486404236
    damping_power_W: 0.003331880323257076
    input_power_W: 0.2219073443344267
    rotation_amplitude_deg: 69.35093403227849
    alpha_midstroke_deg: 24.79557761339857
    flip_phase_deg: -23.66272580860364
    flip_duration: 0.15000000000000002
    floquet_multipliers:
    - [0.6267724179663218, 0.0]
    - [0.19591525210513655, 0.0]
    - [0.0656898266746741, 0.0]
    - [1.0396055835260012e-08, 0.0]
    stable: true
    periodicity_residual: 0.0015581856056088958
  verification: {status: verified, energy_balance_error: 7.171782787326366e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.8030134020170103, 0.0]
  - [0.1916336945645493, 0.0]
  - [0.07566615016259409, 0.0]
  - [3.3116941346118613e-09, 0.0]
  arclength: 9.44660688828639
  newton_iterations: 3
- parameter: 12.82436181508832
  piece: 0
  frequency_hz: 12.8243618151
  initial_state: [-0.06211414808765262, -1.0679003037208727, 86.54150141656328, -35.90842919208582]
  metrics:
    stroke_amplitude_deg: 67.01366340182544
    mean_lift_N: 0.04910700955171034
    mean_lift_gf: 5.007521381074102
    mean_drag_N: 0.029350570440630566
    lift_to_drag: 1.6731194254313555
    lift_coefficient: 1.2614144872942488
    aero_power_W: 0.2185554386724945
    damping_power_W: 0.0033332901952983457
    input_power_W: 0.22188890791416954
    rotation_amplitude_deg: 69.35334839136317
    alpha_midstroke_deg: 24.774876810752247
    flip_phase_deg: -23.70001755969276
    flip_duration: 0.15025
    floquet_multipliers:
    - [0.3829636238185292, 0.0]
    - [0.21261810366589287, 0.0]
    - [0.04407256795698649, 0.0]
    - [1.511319003832737e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.069190045779116e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.3829636238185292, 0.0]
  - [0.21261810366589287, 0.0]
  - [0.04407256795698649, 0.0]
  - [1.511319003832737e-08, 0.0]
  arclength: 9.448812696719333
  newton_iterations: 2
- parameter: 12.827166989721036
  piece: 0
  frequency_hz: 12.8271669897
  initial_state: [-0.06297707459103909, -1.0672332790599626, 86.50409651748964, -34.87728439228451]
  metrics:
    stroke_amplitude_deg: 66.99039948964361
    mean_lift_N: 0.049089355187296055
    mean_lift_gf: 5.005721136911795
    mean_drag_N: 0.02934128302679014
    lift_to_drag: 1.6730473286554948
    lift_coefficient: 1.2612851022725293
    aero_power_W: 0.21851927128667115
    damping_power_W: 0.003334296343233557
    input_power_W: 0.22185377073764026
    rotation_amplitude_deg: 69.35397976753802
    alpha_midstroke_deg: 24.773882958856074
    flip_phase_deg: -23.723458322305845
    flip_duration: 0.15025
    floquet_multipliers:
    - [0.22237653994927822, 0.055402632415914525]
    - [0.22237653994927822, -0.055402632415914525]
    - [0.012746688496733086, 0.0]
    - [9.647080160708623e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.155027425567044e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.22237653994927822, 0.055402632415914525]
  - [0.22237653994927822, -0.055402632415914525]
  - [0.012746688496733086, 0.0]
  - [9.647080160708623e-08, 0.0]
  arclength: 9.452341990212043
  newton_iterations: 3
- parameter: 12.831023044639823
  piece: 0
  frequency_hz: 12.8310230446
  initial_state: [-0.0641530867746692, -1.066487914119984, 86.46032709671954, -33.67778592246592]
  metrics:
    stroke_amplitude_deg: 66.95932422644732
    mean_lift_N: 0.049073417455617836
    mean_lift_gf: 5.004095940572758
    mean_drag_N: 0.029335804437085524
    lift_to_drag: 1.6728164915628003
    lift_coefficient: 1.2612877577042108
    aero_power_W: 0.21847096222688694
    damping_power_W: 0.0033350122046510145
    input_power_W: 0.22180620472540513
    rotation_amplitude_deg: 69.35398331525352
    alpha_midstroke_deg: 24.78721401395869
    flip_phase_deg: -23.736566362707055
    flip_duration: 0.1505
    floquet_multipliers:
    - [0.1958100089444315, 0.06016831526990722]
    - [0.1958100089444315, -0.06016831526990722]
    - [7.27340029371348e-05, 0.0]
    - [2.4766704906715975e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0382661181990877e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.1958100089444315, 0.06016831526990722]
  - [0.1958100089444315, -0.06016831526990722]
  - [7.27340029371348e-05, 0.0]
  - [2.4766704906715975e-05, 0.0]
  arclength: 9.456930071752566
  newton_iterations: 2
- parameter: 12.83733305942813
  piece: 0
  frequency_hz: 12.8373330594
  initial_state: [-0.06606720819988418, -1.065428886400692, 86.39468114131661, -31.878033194834664]
  metrics:
    stroke_amplitude_deg: 66.90924636630213
    mean_lift_N: 0.04905381846281589
    mean_lift_gf: 5.00209739950094
    mean_drag_N: 0.029332537605439482
    lift_to_drag: 1.6723346313453376
    lift_coefficient: 1.2614309902895229
    aero_power_W: 0.2183925279766876
    damping_power_W: 0.0033356646575161703
    input_power_W: 0.22172846296602905
    rotation_amplitude_deg: 69.35370847039098
    alpha_midstroke_deg: 24.759906713079975
    flip_phase_deg: -23.742949065156544
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.18254442039315483, 0.05677527432902214]
    - [0.18254442039315483, -0.05677527432902214]
    - [0.007979824572491427, 0.0]
    - [2.926295275859558e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2192021794054131e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.18254442039315483, 0.05677527432902214]
  - [0.18254442039315483, -0.05677527432902214]
  - [0.007979824572491427, 0.0]
  - [2.926295275859558e-07, 0.0]
  arclength: 9.464271002217403
  newton_iterations: 2
- parameter: 12.847539022783739
  piece: 0
  frequency_hz: 12.8475390228
  initial_state: [-0.0691494781485994, -1.063934941546054, 86.2943219608285, -29.111416148046033]
  metrics:
    stroke_amplitude_deg: 66.82893172592216
    mean_lift_N: 0.04902831745045819
    mean_lift_gf: 4.99949701992609
    mean_drag_N: 0.029332818505225382
    lift_to_drag: 1.6714492486197408
    lift_coefficient: 1.2618003160329556
    aero_power_W: 0.21826493526932014
    damping_power_W: 0.0033362116329136832
    input_power_W: 0.2216014779336213
    rotation_amplitude_deg: 69.35252528888648
    alpha_midstroke_deg: 24.722044197623745
    flip_phase_deg: -23.738166951022716
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.17581230035388773, 0.05285929439770471]
    - [0.17581230035388773, -0.05285929439770471]
    - [0.033357206595531604, 0.0]
    - [8.417612280855197e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4938139879349764e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.17581230035388773, 0.05285929439770471]
  - [0.17581230035388773, -0.05285929439770471]
  - [0.033357206595531604, 0.0]
  - [8.417612280855197e-08, 0.0]
  arclength: 9.476016490961142
  newton_iterations: 2
- parameter: 12.863955799228945
  piece: 0
  frequency_hz: 12.8639557992
  initial_state: [-0.07407454497403365, -1.0619045639951685, 86.13909278644346, -24.76905353471258]
  metrics:
    stroke_amplitude_deg: 66.7008374583797
    mean_lift_N: 0.04899324364971373
    mean_lift_gf: 4.9959204875991015
    mean_drag_N: 0.029338721086280467
    lift_to_drag: 1.6699174959137608
    lift_coefficient: 1.2625166455530126
    aero_power_W: 0.21805734234175897
    damping_power_W: 0.0033365929288571195
    input_power_W: 0.22139436038934932
    rotation_amplitude_deg: 69.34973192070073
    alpha_midstroke_deg: 24.720617331890242
    flip_phase_deg: -23.715336772283784
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.16881032301419735, 0.05239516790213501]
    - [0.16881032301419735, -0.05239516790213501]
    - [0.0670762345167897, 0.0]
    - [1.5834130937618512e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9201877251001173e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.16881032301419735, 0.05239516790213501]
  - [0.16881032301419735, -0.05239516790213501]
  - [0.0670762345167897, 0.0]
  - [1.5834130937618512e-08, 0.0]
  arclength: 9.494809272951123
  newton_iterations: 2
- parameter: 12.89021072438734
  piece: 0
  frequency_hz: 12.8902107244
  initial_state: [-0.08189562183813485, -1.059397004683057, 85.89333920048666, -17.79898543474583]
  metrics:
    stroke_amplitude_deg: 66.49511952963347
    mean_lift_N: 0.048940498808398895
    mean_lift_gf: 4.990542010615133
    mean_drag_N: 0.029352398932017316
    lift_to_drag: 1.6673423838967747
    lift_coefficient: 1.2638088327872203
    aero_power_W: 0.21770698941329927
    damping_power_W: 0.0033366867228854778
    input_power_W: 0.22104425078581533
    rotation_amplitude_deg: 69.34533830262848
    alpha_midstroke_deg: 24.74189972447605
    flip_phase_deg: -23.66267233753205
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.17007138364513624, 0.0486009153081136]
    - [0.17007138364513624, -0.0486009153081136]
    - [0.09315754979033246, 0.0]
    - [3.947397462863207e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.599704034523203e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.17007138364513624, 0.0486009153081136]
  - [0.17007138364513624, -0.0486009153081136]
  - [0.09315754979033246, 0.0]
  - [3.947397462863207e-08, 0.0]
  arclength: 9.524877724135095
  newton_iterations: 2
- parameter: 12.93205770409989
  piece: 0
  frequency_hz: 12.9320577041
  initial_state: [-0.09422581381610703, -1.0571227378587966, 85.50055531442788, -6.367248177530924]
  metrics:
    stroke_amplitude_deg: 66.16544267105577
    mean_lift_N: 0.0488549376249955
    mean_lift_gf: 4.9818171980233314
    mean_drag_N: 0.029375931460928546
    lift_to_drag: 1.663094077203135
    lift_coefficient: 1.2659697306416018
    aero_power_W: 0.21710659501672483
    damping_power_W: 0.0033364088756846536
    input_power_W: 0.22044382010937275
    rotation_amplitude_deg: 69.33661089624579
    alpha_midstroke_deg: 24.816078369040213
    flip_phase_deg: -23.563012934246004
    flip_duration: 0.156125
    floquet_multipliers:
    - [0.16897355560953503, 0.047688992932670426]
    - [0.16897355560953503, -0.047688992932670426]
    - [0.11086054681676144, 0.0]
    - [3.647518100703105e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.702607597971071e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.16897355560953503, 0.047688992932670426]
  - [0.16897355560953503, -0.047688992932670426]
  - [0.11086054681676144, 0.0]
  - [3.647518100703105e-08, 0.0]
  arclength: 9.57298724602945
  newton_iterations: 2
- parameter: 12.998448634243807
  piece: 0
  frequency_hz: 12.9984486342
  initial_state: [-0.11342732154489164, -1.0579762730696152, 84.8761063388511, 12.792991740123654]
  metrics:
    stroke_amplitude_deg: 65.64059372023098
    mean_lift_N: 0.04870785297503039
    mean_lift_gf: 4.966818737798371
    mean_drag_N: 0.029408252066432595
    lift_to_drag: 1.6562648084286147
    lift_coefficient: 1.2693562092176884
    aero_power_W: 0.2160602961620472
    damping_power_W: 0.0033357818037806192
    input_power_W: 0.21939998136975364
    rotation_amplitude_deg: 69.31992780354479
    alpha_midstroke_deg: 24.75390378293352
    flip_phase_deg: -23.391511702859678
    flip_duration: 0.16
    floquet_multipliers:
    - [0.16802350030071972, 0.04748489598980988]
    - [0.16802350030071972, -0.04748489598980988]
    - [0.11504227264135716, 0.0]
    - [3.141870935111431e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7791268264725476e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.16802350030071972, 0.04748489598980988]
  - [0.16802350030071972, -0.04748489598980988]
  - [0.11504227264135716, 0.0]
  - [3.141870935111431e-08, 0.0]
  arclength: 9.649962481060419
  newton_iterations: 4
- parameter: 13.083940727852859
  piece: 0
  frequency_hz: 13.0839407279
  initial_state: [-0.13755673917068342, -1.0671650544551565, 84.04277551981062, 39.67093468842541]
  metrics:
    stroke_amplitude_deg: 64.9532542707634
    mean_lift_N: 0.04847955401655962
    mean_lift_gf: 4.943538722862509
    mean_drag_N: 0.029431608870955313
    lift_to_drag: 1.6471934724710833
    lift_coefficient: 1.273480271280677
    aero_power_W: 0.21451846042122827
    damping_power_W: 0.0033359901423838027
    input_power_W: 0.21785824390120762
    rotation_amplitude_deg: 69.30230495641473
    alpha_midstroke_deg: 24.773776611150993
    flip_phase_deg: -23.16925309345829
    flip_duration: 0.16525
    floquet_multipliers:
    - [0.16964375746241717, 0.04482699584265943]
    - [0.16964375746241717, -0.04482699584265943]
    - [0.09909314003291274, 0.0]
    - [5.8537450160808564e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7411953422631714e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.16964375746241717, 0.04482699584265943]
  - [0.16964375746241717, -0.04482699584265943]
  - [0.09909314003291274, 0.0]
  - [5.8537450160808564e-08, 0.0]
  arclength: 9.750030286600676
  newton_iterations: 2
- parameter: 13.21633925408167
  piece: 0
  frequency_hz: 13.2163392541
  initial_state: [-0.1737657287493073, -1.1024883156611116, 82.70457729821568, 87.08430186175632]
  metrics:
    stroke_amplitude_deg: 63.86541638872929
    mean_lift_N: 0.04802262313840548
    mean_lift_gf: 4.896944740396107
    mean_drag_N: 0.029404317986133688
    lift_to_drag: 1.6331826897346065
    lift_coefficient: 1.2788058008412422
    aero_power_W: 0.21169662186196234
    damping_power_W: 0.003341844868251613
    input_power_W: 0.2150398291901344
    rotation_amplitude_deg: 69.27351984711463
    alpha_midstroke_deg: 24.833279160811028
    flip_phase_deg: -22.868920699298755
    flip_duration: 0.171
    floquet_multipliers:
    - [0.17300989565699681, 0.033895501059894646]
    - [0.17300989565699681, -0.033895501059894646]
    - [0.05150439219108537, 0.0]
    - [1.39106449310601e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.335849156772228e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.17300989565699681, 0.033895501059894646]
  - [0.17300989565699681, -0.033895501059894646]
  - [0.05150439219108537, 0.0]
  - [1.39106449310601e-07, 0.0]
  arclength: 9.91013877546509
  newton_iterations: 4
- parameter: 13.257828096870789
  piece: 0
  frequency_hz: 13.2578280969
  initial_state: [-0.18485196603392565, -1.119844739914697, 82.28654038836484, 103.64289567703727]
  metrics:
    stroke_amplitude_deg: 63.52529406312893
    mean_lift_N: 0.047849234718868004
    mean_lift_gf: 4.8792640421416085
    mean_drag_N: 0.029376678130841015
    lift_to_drag: 1.628817067258317
    lift_coefficient: 1.279821589315179
    aero_power_W: 0.21072560876793872
    damping_power_W: 0.003346379205310131
    input_power_W: 0.21407609663393015
    rotation_amplitude_deg: 69.26493734205641
    alpha_midstroke_deg: 24.807102021703763
    flip_phase_deg: -22.80848137228192
    flip_duration: 0.17187500000000003
    floquet_multipliers:
    - [0.17362645476880728, 0.01672139801258753]
    - [0.17362645476880728, -0.01672139801258753]
    - [0.02225991849612015, 0.0]
    - [4.014527698489013e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9192524274793123e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.17362645476880728, 0.01672139801258753]
  - [0.17362645476880728, -0.01672139801258753]
  - [0.02225991849612015, 0.0]
  - [4.014527698489013e-07, 0.0]
  arclength: 9.962174034346024
  newton_iterations: 4
- parameter: 13.302408897806245
  piece: 0
  frequency_hz: 13.3024088978
  initial_state: [-0.1966649993607423, -1.1425738849253684, 81.91017531203481, 118.99166392370704]
  metrics:
    stroke_amplitude_deg: 63.1561348759274
    mean_lift_N: 0.047639681595915924
    mean_lift_gf: 4.857895570446169
    mean_drag_N: 0.029324163953227834
    lift_to_drag: 1.6245878884015728
    lift_coefficient: 1.2805299708676563
    aero_power_W: 0.20961720621121932
    damping_power_W: 0.003353654606200974
    input_power_W: 0.21297874275348008
    rotation_amplitude_deg: 69.25907623185918
    alpha_midstroke_deg: 24.810214157599756
    flip_phase_deg: -22.771985520873912
    flip_duration: 0.17200000000000001
    floquet_multipliers:
    - [0.19314497472256353, 0.0]
    - [0.1324009919053852, 0.0]
    - [-0.012917821508797969, 0.0]
    - [-7.512210013514096e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.700808802741151e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.19314497472256353, 0.0]
  - [0.1324009919053852, 0.0]
  - [-0.012917821508797969, 0.0]
  - [-7.512210013514096e-07, 0.0]
  arclength: 10.029819870891238
  newton_iterations: 5
- parameter: 13.352705759699646
  piece: 0
  frequency_hz: 13.3527057597
  initial_state: [-0.21012217575754086, -1.167466798686187, 82.59032522629302, 71.96997308466196]
  metrics:
    stroke_amplitude_deg: 62.74852646655955
    mean_lift_N: 0.047368425736143194
    mean_lift_gf: 4.830235170638617
    mean_drag_N: 0.02923485984493288
    lift_to_drag: 1.6202720309724115
    lift_coefficient: 1.2801353818281291
    aero_power_W: 0.20832830506224356
    damping_power_W: 0.003366632554336677
    input_power_W: 0.21171666121455246
    rotation_amplitude_deg: 69.25647247239468
    alpha_midstroke_deg: 24.824988781026917
    flip_phase_deg: -22.805509811094733
    flip_duration: 0.17075
    floquet_multipliers:
    - [0.23572015623629122, 0.0]
    - [0.1260444635266512, 0.0]
    - [-0.00016166766094315795, 0.0]
    - [-5.6935053774069015e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010260693630628019, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.23572015623629122, 0.0]
  - [0.1260444635266512, 0.0]
  - [-0.00016166766094315795, 0.0]
  - [-5.6935053774069015e-05, 0.0]
  arclength: 10.117759458400018
  newton_iterations: 4
- parameter: 13.398218925026201
  piece: 0
  frequency_hz: 13.398218925
  initial_state: [-0.2229169309348641, -1.1722899780962885, 84.04685813294536, -38.9062521319763]
  metrics:
    stroke_amplitude_deg: 62.374597042983616
    mean_lift_N: 0.04703929132826517
    mean_lift_gf: 4.796672801442406
    mean_drag_N: 0.02908962580827828
    lift_to_drag: 1.6170469719441631
    lift_coefficient: 1.2778023891035515
    aero_power_W: 0.20708083612010816
    damping_power_W: 0.0033889201822827108
    input_power_W: 0.21048737929295241
    rotation_amplitude_deg: 69.26121679060107
    alpha_midstroke_deg: 24.859556362506563
    flip_phase_deg: -22.986683730609144
    flip_duration: 0.168125
    floquet_multipliers:
    - [0.2923197082265715, 0.0]
    - [0.05818023783208465, 0.03636419320253186]
    - [0.05818023783208465, -0.03636419320253186]
    - [1.9256057832200646e-07, 0.0]
    stable: true
    periodicity_residual: 0.028257759268454818
  verification: {status: verified, energy_balance_error: 8.372468991127817e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.4111868071174123, 0.0]
  - [0.0679894708434001, 0.02841818568215253]
  - [0.0679894708434001, -0.02841818568215253]
  - [1.462635642110132e-07, 0.0]
  arclength: 10.23208092216143
  newton_iterations: 5
- parameter: 13.546836827916039
  piece: 0
  frequency_hz: 13.5468368279
  initial_state: [-0.2602395886315517, -1.0577583535653345, 82.87672511608437, -123.54219251384343]
  metrics:
    stroke_amplitude_deg: 60.928612781048265
    mean_lift_N: 0.04550409411129143
    mean_lift_gf: 4.640126252215734
    mean_drag_N: 0.028292565462443388
    lift_to_drag: 1.6083410382736507
    lift_coefficient: 1.2671985406464885
    aero_power_W: 0.20206758855835122
    damping_power_W: 0.0034517082995697305
    input_power_W: 0.20551739186043358
    rotation_amplitude_deg: 69.28887963136889
    alpha_midstroke_deg: 24.430218467208107
    flip_phase_deg: -24.382271714793337
    flip_duration: 0.169
    floquet_multipliers:
    - [0.16348257375302383, 0.10591599880098586]
    - [0.16348257375302383, -0.10591599880098586]
    - [0.1411167540837038, 0.0]
    - [8.731931713406229e-08, 0.0]
    stable: true
    periodicity_residual: 4.868640860067728e-05
  verification: {status: verified, energy_balance_error: -9.269276289102486e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.16314722476987073, 0.10590645479460209]
  - [0.16314722476987073, -0.10590645479460209]
  - [0.14063545213398215, 0.0]
  - [8.449760323814087e-08, 0.0]
  arclength: 10.380698825051265
  newton_iterations: 9
- parameter: 13.622683525333663
  piece: 0
  frequency_hz: 13.6226835253
  initial_state: [-0.276422280060629, -1.025421057968694, 81.647112043104, -115.09790037733065]
  metrics:
    stroke_amplitude_deg: 60.196804329048014
    mean_lift_N: 0.04512103339417524
    mean_lift_gf: 4.601064929835901
    mean_drag_N: 0.028250838773587892
    lift_to_drag: 1.597157300559852
    lift_coefficient: 1.2729736116774593
    aero_power_W: 0.1994099959740384
    damping_power_W: 0.003437018512613154
    input_power_W: 0.2028452952491624
    rotation_amplitude_deg: 69.2571359717948
    alpha_midstroke_deg: 24.457879888516974
    flip_phase_deg: -24.08450408720029
    flip_duration: 0.17625000000000002
    floquet_multipliers:
    - [0.16435126184932627, 0.1052621373329455]
    - [0.16435126184932627, -0.1052621373329455]
    - [0.12365613639585657, 0.0]
    - [1.2337928973716518e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.475609390202885e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.16435126184932627, 0.1052621373329455]
  - [0.16435126184932627, -0.1052621373329455]
  - [0.12365613639585657, 0.0]
  - [1.2337928973716518e-07, 0.0]
  arclength: 10.469869566785167
  newton_iterations: 2
- parameter: 13.741239485255331
  piece: 0
  frequency_hz: 13.7412394853
  initial_state: [-0.3006655485642462, -0.9792281621821989, 79.67189557473806, -99.03815476271338]
  metrics:
    stroke_amplitude_deg: 59.06185900192234
    mean_lift_N: 0.04445628114307909
    mean_lift_gf: 4.5332790650302695
    mean_drag_N: 0.028132864632674177
    lift_to_drag: 1.5802258932226372
    lift_coefficient: 1.2805002251174813
    aero_power_W: 0.19507240375109922
    damping_power_W: 0.003420880849515955
    input_power_W: 0.1985025787059481
    rotation_amplitude_deg: 69.21037600641326
    alpha_midstroke_deg: 24.41270098962106
    flip_phase_deg: -23.673617727188542
    flip_duration: 0.18475
    floquet_multipliers:
    - [0.167804035356231, 0.10178306105395826]
    - [0.167804035356231, -0.10178306105395826]
    - [0.07803352108424694, 0.0]
    - [2.991203980058643e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.682108108372587e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.167804035356231, 0.10178306105395826]
  - [0.167804035356231, -0.10178306105395826]
  - [0.07803352108424694, 0.0]
  - [2.991203980058643e-07, 0.0]
  arclength: 10.61254275355941
  newton_iterations: 4
- parameter: 13.886332844206592
  piece: 0
  frequency_hz: 13.8863328442
  initial_state: [-0.3289877579937938, -0.9290475979430993, 77.09180457834306, -73.10591601944803]
  metrics:
    stroke_amplitude_deg: 57.67500362454523
    mean_lift_N: 0.04345573626048727
    mean_lift_gf: 4.431251881171172
    mean_drag_N: 0.027849214871576048
    lift_to_drag: 1.5603935859908147
    lift_coefficient: 1.2853141277563955
    aero_power_W: 0.18938772758406464
    damping_power_W: 0.0034232248323869487
    input_power_W: 0.1928208673297512
    rotation_amplitude_deg: 69.16336155133588
    alpha_midstroke_deg: 24.52779040785043
    flip_phase_deg: -23.410535047723915
    flip_duration: 0.1845
    floquet_multipliers:
    - [0.17742734632193585, 0.0788938059362057]
    - [0.17742734632193585, -0.0788938059362057]
    - [0.005080724829128868, 0.0]
    - [3.985808892348493e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.142033347804156e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.17742734632193585, 0.0788938059362057]
  - [0.17742734632193585, -0.0788938059362057]
  - [0.005080724829128868, 0.0]
  - [3.985808892348493e-06, 0.0]
  arclength: 10.798017896365925
  newton_iterations: 3
- parameter: 13.961465480167028
  piece: 0
  frequency_hz: 13.9614654802
  initial_state: [-0.3438893276228034, -0.903579740363151, 75.60995950072312, -52.48466010237195]
  metrics:
    stroke_amplitude_deg: 56.96921642694953
    mean_lift_N: 0.042713697407605264
    mean_lift_gf: 4.355584976276839
    mean_drag_N: 0.027510482140653825
    lift_to_drag: 1.552633544887415
    lift_coefficient: 1.2809649067197042
    aero_power_W: 0.1862233177880728
    damping_power_W: 0.0034554887707400725
    input_power_W: 0.18968915926185656
    rotation_amplitude_deg: 69.16395606144252
    alpha_midstroke_deg: 24.450850640577766
    flip_phase_deg: -23.732561166682515
    flip_duration: 0.17800000000000002
    floquet_multipliers:
    - [0.37982488728385244, 0.0]
    - [0.06759538359079229, 0.0686868422527396]
    - [0.06759538359079229, -0.0686868422527396]
    - [3.4509112427698425e-07, 0.0]
    stable: true
    periodicity_residual: 0.00123501544164918
  verification: {status: verified, energy_balance_error: 5.457719926627753e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.3750938681783198, 0.0]
  - [0.06743024992057851, 0.06640396631616376]
  - [0.06743024992057851, -0.06640396631616376]
  - [4.7154038623599484e-07, 0.0]
  arclength: 10.918576739190161
  newton_iterations: 3
- parameter: 13.975015673621852
  piece: 0
  frequency_hz: 13.9750156736
  initial_state: [-0.3480977355748054, -0.8921539421616355, 75.16412471248331, -38.29874067607524]
  metrics:
    stroke_amplitude_deg: 56.85932895584122
    mean_lift_N: 0.042239723573576346
    mean_lift_gf: 4.307253095968179
    mean_drag_N: 0.02714279893762188
    lift_to_drag: 1.5562036793128597
    lift_coefficient: 1.2691868725645787
    aero_power_W: 0.18553503975191665
    damping_power_W: 0.003506542072603308
    input_power_W: 0.18905217417011877
    rotation_amplitude_deg: 69.19913038241079
    alpha_midstroke_deg: 24.572157945476597
    flip_phase_deg: -24.598572195762465
    flip_duration: 0.17025
    floquet_multipliers:
    - [1.7644544022963906, 0.0]
    - [0.11684563205342915, 0.11963693445946819]
    - [0.11684563205342915, -0.11963693445946819]
    - [2.880136009632465e-08, 0.0]
    stable: false
    periodicity_residual: 0.008263464464407866
  verification: {status: verified, energy_balance_error: 5.602868967419223e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.6382415084583855, 0.0]
  - [0.1153354620938145, 0.11966046519935203]
  - [0.1153354620938145, -0.11966046519935203]
  - [4.27450083776932e-08, 0.0]
  arclength: 10.996939987025915
  newton_iterations: 3
- parameter: 13.951380305170884
  piece: 0
  frequency_hz: 13.9513803052
  initial_state: [-0.3451186510627034, -0.8893642571369271, 75.41589868062644, -33.21516451553456]
  metrics:
    stroke_amplitude_deg: 57.09098235178308
    mean_lift_N: 0.04206844947386882
    mean_lift_gf: 4.289787998334683
    mean_drag_N: 0.026885364976570698
    lift_to_drag: 1.5647341782612751
    lift_coefficient: 1.2580551789997565
    aero_power_W: 0.18643326198368546
    damping_power_W: 0.0035459369491098198
    input_power_W: 0.1899818001059077
    rotation_amplitude_deg: 69.24261950354824
    alpha_midstroke_deg: 24.576431341796994
    flip_phase_deg: -25.44947248392186
    flip_duration: 0.165
    floquet_multipliers:
    - [6.695296740966255, 0.0]
    - [0.13311097001356545, 0.11074670992286631]
    - [0.13311097001356545, -0.11074670992286631]
    - [8.23841863044954e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3691696315016646e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [6.695296740966255, 0.0]
  - [0.13311097001356545, 0.11074670992286631]
  - [0.13311097001356545, -0.11074670992286631]
  - [8.23841863044954e-09, 0.0]
  arclength: 11.047876098119154
  newton_iterations: 6
- parameter: 13.931936851546345
  piece: 0
  frequency_hz: 13.9319368515
  initial_state: [-0.34213360938892223, -0.8888028144820612, 75.66796362143904, -31.661713742351534]
  metrics:
    stroke_amplitude_deg: 57.277410135854254
    mean_lift_N: 0.042011563907964004
    mean_lift_gf: 4.283987284950927
    mean_drag_N: 0.02674641526942514
    lift_to_drag: 1.5707362457648313
    lift_coefficient: 1.2516752940554443
    aero_power_W: 0.18720322547271764
    damping_power_W: 0.003565923659154075
    input_power_W: 0.19077179079044013
    rotation_amplitude_deg: 69.26771961470764
    alpha_midstroke_deg: 24.54766583213626
    flip_phase_deg: -25.950701211901173
    flip_duration: 0.1625
    floquet_multipliers:
    - [10.5456007849744, 0.0]
    - [0.1360891948456245, 0.10064235039861737]
    - [0.1360891948456245, -0.10064235039861737]
    - [3.640350205974291e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3847217963738692e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [10.5456007849744, 0.0]
  - [0.1360891948456245, 0.10064235039861737]
  - [0.1360891948456245, -0.10064235039861737]
  - [3.640350205974291e-09, 0.0]
  arclength: 11.073344153665774
  newton_iterations: 5
- parameter: 13.925471116803552
  piece: 0
  frequency_hz: 13.9254711168
  initial_state: [-0.34106073606986, -0.8886562627480757, 75.74864319390271, -31.23898699198765]
  metrics:
    stroke_amplitude_deg: 57.335715614776525
    mean_lift_N: 0.04199333077422312
    mean_lift_gf: 4.282128022742029
    mean_drag_N: 0.026701692666261427
    lift_to_drag: 1.5726842226479236
    lift_coefficient: 1.2497485040453953
    aero_power_W: 0.18744994105398705
    damping_power_W: 0.003571671847607638
    input_power_W: 0.19102426744606416
    rotation_amplitude_deg: 69.27611262610405
    alpha_midstroke_deg: 24.572084974554325
    flip_phase_deg: -26.11026108329124
    flip_duration: 0.162
    floquet_multipliers:
    - [6.962165910779264, 0.0]
    - [0.13941262209679864, 0.09135912883063857]
    - [0.13941262209679864, -0.09135912883063857]
    - [1.0922084079404388e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3896372984239443e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [6.962165910779264, 0.0]
  - [0.13941262209679864, 0.09135912883063857]
  - [0.13941262209679864, -0.09135912883063857]
  - [1.0922084079404388e-08, 0.0]
  arclength: 11.081621271718426
  newton_iterations: 3
- parameter: 13.921705214044868
  piece: 0
  frequency_hz: 13.921705214
  initial_state: [-0.34036067813986853, -0.8884232373106331, 75.79126074744522, -30.62742382741338]
  metrics:
    stroke_amplitude_deg: 57.367791057166855
    mean_lift_N: 0.041970193004409385
    mean_lift_gf: 4.279768626840908
    mean_drag_N: 0.02666435922226339
    lift_to_drag: 1.5740184361665215
    lift_coefficient: 1.2483386443730595
    aero_power_W: 0.18759317041549606
    damping_power_W: 0.0035755600855380226
    input_power_W: 0.19117139534209227
    rotation_amplitude_deg: 69.28087963386338
    alpha_midstroke_deg: 24.62730235377773
    flip_phase_deg: -26.235096201006776
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [1.9255018950310232, 0.0]
    - [0.1512631869809421, 0.04554090241233334]
    - [0.1512631869809421, -0.04554090241233334]
    - [3.180254922637594e-08, 0.0]
    stable: false
    periodicity_residual: 0.001402374886579994
  verification: {status: verified, energy_balance_error: 1.3939538671128976e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [2.1565832965027516, 0.0]
  - [0.15016337998477958, 0.053191720901651925]
  - [0.15016337998477958, -0.053191720901651925]
  - [1.519798538449873e-08, 0.0]
  arclength: 11.08700139845265
  newton_iterations: 4
- parameter: 13.921352898608832
  piece: 0
  frequency_hz: 13.9213528986
  initial_state: [-0.3402095165101792, -0.888182778286736, 75.78697596002294, -30.07960391491343]
  metrics:
    stroke_amplitude_deg: 57.367303543850795
    mean_lift_N: 0.04195077660269155
    mean_lift_gf: 4.27778870487797
    mean_drag_N: 0.026645680830888425
    lift_to_drag: 1.5743931209316682
    lift_coefficient: 1.2478454981941578
    aero_power_W: 0.18760044699974518
    damping_power_W: 0.0035767171076637543
    input_power_W: 0.1911798338194284
    rotation_amplitude_deg: 69.28294252577345
    alpha_midstroke_deg: 24.556470411059845
    flip_phase_deg: -26.288295287950547
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [0.5648091931730139, 0.0]
    - [0.33282009208274044, 0.0]
    - [0.06926144806047384, 0.0]
    - [1.1809311522566972e-07, 0.0]
    stable: true
    periodicity_residual: 0.0005012827988066222
  verification: {status: verified, energy_balance_error: 1.3964401820723339e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.6496983079460705, 0.0]
  - [0.3031637591810911, 0.0]
  - [0.07463152335801321, 0.0]
  - [7.297827040107008e-08, 0.0]
  arclength: 11.088749939641271
  newton_iterations: 4
- parameter: 13.922850441164698
  piece: 0
  frequency_hz: 13.9228504412
  initial_state: [-0.34032157656243084, -0.887839629294752, 75.75361011582031, -29.335402882007784]
  metrics:
    stroke_amplitude_deg: 57.34775810093644
    mean_lift_N: 0.04192547537202749
    mean_lift_gf: 4.275208697366327
    mean_drag_N: 0.02663011807589169
    lift_to_drag: 1.574363104682691
    lift_coefficient: 1.2476746791030897
    aero_power_W: 0.1875315468332945
    damping_power_W: 0.003576813888094395
    input_power_W: 0.19111103417896563
    rotation_amplitude_deg: 69.28353654659544
    alpha_midstroke_deg: 24.515831632855555
    flip_phase_deg: -26.321902202152536
    flip_duration: 0.16175
    floquet_multipliers:
    - [0.23724396864404013, 0.22062492984524418]
    - [0.23724396864404013, -0.22062492984524418]
    - [0.016301654191734086, 0.0]
    - [7.41989156701438e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3989027835117916e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.23724396864404013, 0.22062492984524418]
  - [0.23724396864404013, -0.22062492984524418]
  - [0.016301654191734086, 0.0]
  - [7.41989156701438e-07, 0.0]
  arclength: 11.09102304318648
  newton_iterations: 2
- parameter: 13.925731085700505
  piece: 0
  frequency_hz: 13.9257310857
  initial_state: [-0.34064333342380204, -0.8874524030367295, 75.6994244817396, -28.506107268715983]
  metrics:
    stroke_amplitude_deg: 57.31437968242529
    mean_lift_N: 0.04189792847429775
    mean_lift_gf: 4.2723996955431005
    mean_drag_N: 0.02661882284997462
    lift_to_drag: 1.5739962924144746
    lift_coefficient: 1.247791206092361
    aero_power_W: 0.18740599100936395
    damping_power_W: 0.003576030420193314
    input_power_W: 0.19098469731809475
    rotation_amplitude_deg: 69.28073271718915
    alpha_midstroke_deg: 24.62272482588156
    flip_phase_deg: -26.33538243742778
    flip_duration: 0.16175
    floquet_multipliers:
    - [0.1796029248803722, 0.2040106781371716]
    - [0.1796029248803722, -0.2040106781371716]
    - [-8.223610307278664e-05, 0.00011569768132489188]
    - [-8.223610307278664e-05, -0.00011569768132489188]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.40110101755155e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.1796029248803722, 0.2040106781371716]
  - [0.1796029248803722, -0.2040106781371716]
  - [-8.223610307278664e-05, 0.00011569768132489188]
  - [-8.223610307278664e-05, -0.00011569768132489188]
  arclength: 11.094660008858815
  newton_iterations: 3
- parameter: 13.929648464982572
  piece: 0
  frequency_hz: 13.929648465
  initial_state: [-0.3411166162266617, -0.8870269578423347, 75.62928814233841, -27.586321102509487]
  metrics:
    stroke_amplitude_deg: 57.2705387972596
    mean_lift_N: 0.04186781252797849
    mean_lift_gf: 4.269328723670009
    mean_drag_N: 0.02660991882188926
    lift_to_drag: 1.573391215817544
    lift_coefficient: 1.248101747072559
    aero_power_W: 0.18723782873527
    damping_power_W: 0.003574639236190679
    input_power_W: 0.19081514551824502
    rotation_amplitude_deg: 69.28083831532479
    alpha_midstroke_deg: 24.611817202803483
    flip_phase_deg: -26.335982799058126
    flip_duration: 0.16225
    floquet_multipliers:
    - [0.16327964845225276, 0.18909774236285048]
    - [0.16327964845225276, -0.18909774236285048]
    - [0.014380861974579379, 0.0]
    - [1.7783883506310096e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4032150210424896e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.16327964845225276, 0.18909774236285048]
  - [0.16327964845225276, -0.18909774236285048]
  - [0.014380861974579379, 0.0]
  - [1.7783883506310096e-06, 0.0]
  arclength: 11.099388064232851
  newton_iterations: 2
- parameter: 13.936034392120488
  piece: 0
  frequency_hz: 13.9360343921
  initial_state: [-0.34191444559451273, -0.8864239419039205, 75.51777330908493, -26.248363990775687]
  metrics:
    stroke_amplitude_deg: 57.20034131104473
    mean_lift_N: 0.04182442042535218
    mean_lift_gf: 4.264903960613683
    mean_drag_N: 0.026600404983920883
    lift_to_drag: 1.5723226939828074
    lift_coefficient: 1.2487251058417492
    aero_power_W: 0.18696577458458646
    damping_power_W: 0.0035721287090992454
    input_power_W: 0.1905405822651054
    rotation_amplitude_deg: 69.27773208916716
    alpha_midstroke_deg: 24.5264483924847
    flip_phase_deg: -26.32311704252006
    flip_duration: 0.16275000000000003
    floquet_multipliers:
    - [0.15527321362890667, 0.17933212092766587]
    - [0.15527321362890667, -0.17933212092766587]
    - [0.04682107154713527, 0.0]
    - [6.389558461417562e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4059846925204723e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.15527321362890667, 0.17933212092766587]
  - [0.15527321362890667, -0.17933212092766587]
  - [0.04682107154713527, 0.0]
  - [6.389558461417562e-07, 0.0]
  arclength: 11.106952952831309
  newton_iterations: 2
- parameter: 13.946348195375997
  piece: 0
  frequency_hz: 13.9463481954
  initial_state: [-0.3432252561149325, -0.8855646368440098, 75.34037819233515, -24.24359504995834]
  metrics:
    stroke_amplitude_deg: 57.08827803137749
    mean_lift_N: 0.041759762490625595
    mean_lift_gf: 4.258310686179847
    mean_drag_N: 0.026589842501538168
    lift_to_drag: 1.570515601520012
    lift_coefficient: 1.2498436737002028
    aero_power_W: 0.18652800950435533
    damping_power_W: 0.003567856683462057
    input_power_W: 0.1900985462222625
    rotation_amplitude_deg: 69.27028831046302
    alpha_midstroke_deg: 24.532900515097577
    flip_phase_deg: -26.288672609559715
    flip_duration: 0.16375
    floquet_multipliers:
    - [0.15129353777881394, 0.17291673339652455]
    - [0.15129353777881394, -0.17291673339652455]
    - [0.0858809368740938, 0.0]
    - [3.879488574126899e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4098132249644527e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.15129353777881394, 0.17291673339652455]
  - [0.15129353777881394, -0.17291673339652455]
  - [0.0858809368740938, 0.0]
  - [3.879488574126899e-07, 0.0]
  arclength: 11.11905677458884
  newton_iterations: 2
- parameter: 13.962949233305112
  piece: 0
  frequency_hz: 13.9629492333
  initial_state: [-0.3453549848836059, -0.8843650280777183, 75.05947060211459, -21.16138621949822]
  metrics:
    stroke_amplitude_deg: 56.910745071552846
    mean_lift_N: 0.041661186152306406
    mean_lift_gf: 4.248258697139839
    mean_drag_N: 0.02657741918686495
    lift_to_drag: 1.567540695331928
    lift_coefficient: 1.2517031382915988
    aero_power_W: 0.1858297895183867
    damping_power_W: 0.00356087655572722
    input_power_W: 0.18939334652772993
    rotation_amplitude_deg: 69.260869120181
    alpha_midstroke_deg: 24.552494635579887
    flip_phase_deg: -26.220467912201645
    flip_duration: 0.16525
    floquet_multipliers:
    - [0.1447908350540148, 0.16851240828588132]
    - [0.1447908350540148, -0.16851240828588132]
    - [0.12376448829763559, 0.0]
    - [1.5120553452378298e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4152839395711764e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.1447908350540148, 0.16851240828588132]
  - [0.1447908350540148, -0.16851240828588132]
  - [0.12376448829763559, 0.0]
  - [1.5120553452378298e-07, 0.0]
  arclength: 11.13842288940089
  newton_iterations: 2
- parameter: 13.989565939480588
  piece: 0
  frequency_hz: 13.9895659395
  initial_state: [-0.34874222768154883, -0.8827981816815818, 74.61158969766481, -16.357886958822213]
  metrics:
    stroke_amplitude_deg: 56.627931223809206
    mean_lift_N: 0.04150645772910668
    mean_lift_gf: 4.232480788965312
    mean_drag_N: 0.02656063296342711
    lift_to_drag: 1.5627058958368707
    lift_coefficient: 1.2547533709817962
    aero_power_W: 0.1847087133123089
    damping_power_W: 0.003549645960083731
    input_power_W: 0.18826103926856352
    rotation_amplitude_deg: 69.24646413843905
    alpha_midstroke_deg: 24.545237683301128
    flip_phase_deg: -26.097847280577454
    flip_duration: 0.168
    floquet_multipliers:
    - [0.1463942955823696, 0.1670455217199035]
    - [0.1463942955823696, -0.1670455217199035]
    - [0.14715916228182724, 0.0]
    - [2.247952446003138e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.423553264821822e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.1463942955823696, 0.1670455217199035]
  - [0.1463942955823696, -0.1670455217199035]
  - [0.14715916228182724, 0.0]
  - [2.247952446003138e-07, 0.0]
  arclength: 11.169408673100168
  newton_iterations: 2
- parameter: 14.032100523066685
  piece: 0
  frequency_hz: 14.0321005231
  initial_state: [-0.3540490126903966, -0.8809953687323478, 73.89390811889483, -8.766509036462734]
  metrics:
    stroke_amplitude_deg: 56.17744793221148
    mean_lift_N: 0.041258535265281
    mean_lift_gf: 4.207199733372864
    mean_drag_N: 0.026534278983100155
    lift_to_drag: 1.554914504801838
    lift_coefficient: 1.2596705927505087
    aero_power_W: 0.1829049480136197
    damping_power_W: 0.0035318979392699856
    input_power_W: 0.1864395248008537
    rotation_amplitude_deg: 69.22121733050811
    alpha_midstroke_deg: 24.522197168586764
    flip_phase_deg: -25.88803247814029
    flip_duration: 0.17300000000000001
    floquet_multipliers:
    - [0.14708619068133727, 0.1660250578838643]
    - [0.14708619068133727, -0.1660250578838643]
    - [0.1601838380525986, 0.0]
    - [2.9155342819733314e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4368455223684781e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.14708619068133727, 0.1660250578838643]
  - [0.14708619068133727, -0.1660250578838643]
  - [0.1601838380525986, 0.0]
  - [2.9155342819733314e-07, 0.0]
  arclength: 11.218985927019014
  newton_iterations: 2
- parameter: 14.099986035748222
  piece: 0
  frequency_hz: 14.0999860357
  initial_state: [-0.3622363890638292, -0.8798706896909321, 72.74981394209405, 3.391374652766964]
  metrics:
    stroke_amplitude_deg: 55.46574931343401
    mean_lift_N: 0.040854262402467215
    mean_lift_gf: 4.1659753741050425
    mean_drag_N: 0.026485377114598474
    lift_to_drag: 1.5425214534683274
    lift_coefficient: 1.2672514918474087
    aero_power_W: 0.1800139244158221
    damping_power_W: 0.003504959187335776
    input_power_W: 0.18352156021139046
    rotation_amplitude_deg: 69.1816823354311
    alpha_midstroke_deg: 24.586440939299592
    flip_phase_deg: -25.545472304774794
    flip_duration: 0.18175
    floquet_multipliers:
    - [0.14639272809731432, 0.16580820170432747]
    - [0.14639272809731432, -0.16580820170432747]
    - [0.1610187346982603, 0.0]
    - [3.2809851737553756e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4584707265517272e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.14639272809731432, 0.16580820170432747]
  - [0.14639272809731432, -0.16580820170432747]
  - [0.1610187346982603, 0.0]
  - [3.2809851737553756e-07, 0.0]
  arclength: 11.298309533289169
  newton_iterations: 2
- parameter: 14.207713225865392
  piece: 0
  frequency_hz: 14.2077132259
  initial_state: [-0.3744848524749, -0.8824109860918965, 70.92650334872583, 23.16188173740894]
  metrics:
    stroke_amplitude_deg: 54.34815631861034
    mean_lift_N: 0.040177859451937234
    mean_lift_gf: 4.097001468588889
    mean_drag_N: 0.02637944105114212
    lift_to_drag: 1.5230747070813202
    lift_coefficient: 1.2784429998747318
    aero_power_W: 0.17537092453255687
    damping_power_W: 0.0034667471659398856
    input_power_W: 0.17884034488460487
    rotation_amplitude_deg: 69.12245724391903
    alpha_midstroke_deg: 24.618618485243516
    flip_phase_deg: -25.009986230262076
    flip_duration: 0.2
    floquet_multipliers:
    - [0.14663294860784637, 0.16573295231701715]
    - [0.14663294860784637, -0.16573295231701715]
    - [0.13945836646690726, 0.0]
    - [4.817548305864006e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.494733254871522e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.14663294860784637, 0.16573295231701715]
  - [0.14663294860784637, -0.16573295231701715]
  - [0.13945836646690726, 0.0]
  - [4.817548305864006e-07, 0.0]
  arclength: 11.425227303321417
  newton_iterations: 2
- parameter: 14.376174971952027
  piece: 0
  frequency_hz: 14.376174972
  initial_state: [-0.39202086946602777, -0.8984378235165672, 68.07930748505852, 56.75424816779478]
  metrics:
    stroke_amplitude_deg: 52.638534217171554
    mean_lift_N: 0.0390100970117995
    mean_lift_gf: 3.977922839277378
    mean_drag_N: 0.026116822431043584
    lift_to_drag: 1.4936770012813814
    lift_coefficient: 1.2923951721443678
    aero_power_W: 0.16799480033115277
    damping_power_W: 0.003424322096349062
    input_power_W: 0.17142178151212142
    rotation_amplitude_deg: 69.03440456807036
    alpha_midstroke_deg: 24.59741677118928
    flip_phase_deg: -24.29557163561549
    flip_duration: 0.21050000000000002
    floquet_multipliers:
    - [0.15054217444604676, 0.16249806799915303]
    - [0.15054217444604676, -0.16249806799915303]
    - [0.07241958703950427, 0.0]
    - [1.304808209216753e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.551194134219341e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.15054217444604676, 0.16249806799915303]
  - [0.15054217444604676, -0.16249806799915303]
  - [0.07241958703950427, 0.0]
  - [1.304808209216753e-06, 0.0]
  arclength: 11.628295735373014
  newton_iterations: 3
- parameter: 14.572186652509188
  piece: 0
  frequency_hz: 14.5721866525
  initial_state: [-0.4109661504297949, -0.9515884857993445, 64.83194688197091, 111.26537262885397]
  metrics:
    stroke_amplitude_deg: 50.706506904965124
    mean_lift_N: 0.03727681374601489
    mean_lift_gf: 3.801177134496988
    mean_drag_N: 0.025482822820226653
    lift_to_drag: 1.4628212113309091
    lift_coefficient: 1.2953123811386722
    aero_power_W: 0.15902670303462765
    damping_power_W: 0.0034352550758512657
    input_power_W: 0.16245839069217638
    rotation_amplitude_deg: 68.96878890653961
    alpha_midstroke_deg: 24.694572712487826
    flip_phase_deg: -24.195774998038637
    flip_duration: 0.197
    floquet_multipliers:
    - [0.17912691471268125, 0.07436135724599414]
    - [0.17912691471268125, -0.07436135724599414]
    - [0.021383148285540502, 0.0]
    - [1.0434910825550765e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.1958966153362245e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.17912691471268125, 0.07436135724599414]
  - [0.17912691471268125, -0.07436135724599414]
  - [0.021383148285540502, 0.0]
  - [1.0434910825550765e-05, 0.0]
  arclength: 11.89228469704009
  newton_iterations: 5
- parameter: 14.609738912991178
  piece: 0
  frequency_hz: 14.609738913
  initial_state: [-0.41535432886688434, -0.9850919505935017, 64.32112448417328, 136.62138447687823]
  metrics:
    stroke_amplitude_deg: 50.356217177767356
    mean_lift_N: 0.03667248389557527
    mean_lift_gf: 3.7395526398490078
    mean_drag_N: 0.02511597889117618
    lift_to_drag: 1.4601256058731265
    lift_coefficient: 1.2854695458197594
    aero_power_W: 0.15711295582045343
    damping_power_W: 0.0034769992729395903
    input_power_W: 0.1605861282511288
    rotation_amplitude_deg: 68.98514178540994
    alpha_midstroke_deg: 24.71718095057899
    flip_phase_deg: -24.855113677857442
    flip_duration: 0.1885
    floquet_multipliers:
    - [0.6451407511449254, 0.0]
    - [0.06813294965992192, 0.14182999417625086]
    - [0.06813294965992192, -0.14182999417625086]
    - [4.954927864625476e-07, 0.0]
    stable: true
    periodicity_residual: 0.0007559098125144192
  verification: {status: verified, energy_balance_error: -2.38304659679259e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.6418490330355321, 0.0]
  - [0.06826422096146205, 0.14193091985438427]
  - [0.06826422096146205, -0.14193091985438427]
  - [6.091541026016437e-07, 0.0]
  arclength: 11.97808110958189
  newton_iterations: 3
- parameter: 14.566939782214723
  piece: 0
  frequency_hz: 14.5669397822
  initial_state: [-0.41426922910177133, -1.0422722834153741, 65.45877655702486, 176.11037652697414]
  metrics:
    stroke_amplitude_deg: 50.80597398229093
    mean_lift_N: 0.036155348875640834
    mean_lift_gf: 3.686819543436427
    mean_drag_N: 0.02442927211283731
    lift_to_drag: 1.480001070381528
    lift_coefficient: 1.2523303764423352
    aero_power_W: 0.15870830603020503
    damping_power_W: 0.0035836034781851025
    input_power_W: 0.16228543268899517
    rotation_amplitude_deg: 69.08404410842313
    alpha_midstroke_deg: 24.72658657207585
    flip_phase_deg: -27.180697297383194
    flip_duration: 0.17375000000000002
    floquet_multipliers:
    - [11.483004098460963, 0.0]
    - [0.11912235124278525, 0.1592953627026493]
    - [0.11912235124278525, -0.1592953627026493]
    - [2.075138239449011e-08, 0.0]
    stable: false
    periodicity_residual: 0.01338365087993948
  verification: {status: verified, energy_balance_error: -3.9910047917654866e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [11.964456621487377, 0.0]
  - [0.11679316840431664, 0.15792593381033793]
  - [0.11679316840431664, -0.15792593381033793]
  - [9.404194161727212e-08, 0.0]
  arclength: 12.089616445886229
  newton_iterations: 7
- parameter: 14.541833115955365
  piece: 0
  frequency_hz: 14.541833116
  initial_state: [-0.41241698423145723, -1.052793520633951, 65.99465279570205, 183.38599811702386]
  metrics:
    stroke_amplitude_deg: 51.054084955064106
    mean_lift_N: 0.03612293116716774
    mean_lift_gf: 3.6835138571446664
    mean_drag_N: 0.024272693872456237
    lift_to_drag: 1.4882126951783756
    lift_coefficient: 1.2433581592408167
    aero_power_W: 0.15980822221826607
    damping_power_W: 0.00360787980614045
    input_power_W: 0.1634095444001494
    rotation_amplitude_deg: 69.11602225187593
    alpha_midstroke_deg: 24.75151191316606
    flip_phase_deg: -27.840924753202625
    flip_duration: 0.171
    floquet_multipliers:
    - [14.935028084749323, 0.0]
    - [0.12803104612130295, 0.1501042369198525]
    - [0.12803104612130295, -0.1501042369198525]
    - [1.4699129323286896e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.01299953511904e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [14.935028084749323, 0.0]
  - [0.12803104612130295, 0.1501042369198525]
  - [0.12803104612130295, -0.1501042369198525]
  - [1.4699129323286896e-09, 0.0]
  arclength: 12.123077046777532
  newton_iterations: 5
- parameter: 14.534032558074063
  piece: 0
  frequency_hz: 14.5340325581
  initial_state: [-0.4116954877225756, -1.0568832917347895, 66.17145259680251, 186.13562225247742]
  metrics:
    stroke_amplitude_deg: 51.12848455539975
    mean_lift_N: 0.036104257352652304
    mean_lift_gf: 3.6816096580027127
    mean_drag_N: 0.02421552429237305
    lift_to_drag: 1.490955013682018
    lift_coefficient: 1.240431793088978
    aero_power_W: 0.1601584908967139
    damping_power_W: 0.003615043021825862
    input_power_W: 0.16376694415350515
    rotation_amplitude_deg: 69.12451134363013
    alpha_midstroke_deg: 24.703939286629495
    flip_phase_deg: -28.0726552951691
    flip_duration: 0.16999999999999998
    floquet_multipliers:
    - [3.830915277755757, 0.0]
    - [0.1449789772256247, 0.1205069830232642]
    - [0.1449789772256247, -0.1205069830232642]
    - [4.2719222528454166e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.0238676179036886e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [3.830915277755757, 0.0]
  - [0.1449789772256247, 0.1205069830232642]
  - [0.1449789772256247, -0.1205069830232642]
  - [4.2719222528454166e-08, 0.0]
  arclength: 12.133951742067204
  newton_iterations: 4
- parameter: 14.5331642197784
  piece: 0
  frequency_hz: 14.5331642198
  initial_state: [-0.41156329396458075, -1.0579859089017987, 66.19769867106403, 186.8397684151013]
  metrics:
    stroke_amplitude_deg: 51.13559776212267
    mean_lift_N: 0.03609565471476109
    mean_lift_gf: 3.6807324330695077
    mean_drag_N: 0.024202906431505442
    lift_to_drag: 1.491376864878286
    lift_coefficient: 1.2399393953506344
    aero_power_W: 0.16019960947096282
    damping_power_W: 0.003616047040364113
    input_power_W: 0.1638090578532365
    rotation_amplitude_deg: 69.12700236420285
    alpha_midstroke_deg: 24.734649725031293
    flip_phase_deg: -28.118037226662846
    flip_duration: 0.16999999999999998
    floquet_multipliers:
    - [2.154674176710257, 0.0]
    - [0.15783300287787272, 0.09321642422857179]
    - [0.15783300287787272, -0.09321642422857179]
    - [1.3400205559732475e-07, 0.0]
    stable: false
    periodicity_residual: 0.004174281589388058
  verification: {status: verified, energy_balance_error: -4.028262036860433e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.8613658581821952, 0.0]
  - [0.1642372500167456, 0.08297311679724462]
  - [0.1642372500167456, -0.08297311679724462]
  - [1.1481716730019508e-07, 0.0]
  arclength: 12.135718880051776
  newton_iterations: 3
- parameter: 14.533826484315673
  piece: 0
  frequency_hz: 14.5338264843
  initial_state: [-0.4114171921103635, -1.0604084386501935, 66.21057644728515, 188.3093935911748]
  metrics:
    stroke_amplitude_deg: 51.12454794381182
    mean_lift_N: 0.0360694839843259
    mean_lift_gf: 3.678063761256484
    mean_drag_N: 0.024181183294115543
    lift_to_drag: 1.4916343648535741
    lift_coefficient: 1.239463085186559
    aero_power_W: 0.16017824836967848
    damping_power_W: 0.0036164256375326707
    input_power_W: 0.16378805531819499
    rotation_amplitude_deg: 69.12679295017321
    alpha_midstroke_deg: 24.708359685747336
    flip_phase_deg: -28.181755522042234
    flip_duration: 0.16999999999999998
    floquet_multipliers:
    - [0.2738467831758613, 0.33125008417729207]
    - [0.2738467831758613, -0.33125008417729207]
    - [0.037020070322319305, 0.0]
    - [1.434270523140027e-06, 0.0]
    stable: true
    periodicity_residual: 0.0015875005924668143
  verification: {status: verified, energy_balance_error: -4.041008364928617e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.25733974676626137, 0.3330633059415632]
  - [0.25733974676626137, -0.3330633059415632]
  - [0.032580835502225285, 0.0]
  - [1.6523617833687459e-06, 0.0]
  arclength: 12.13801615943172
  newton_iterations: 4
- parameter: 14.536147237883712
  piece: 0
  frequency_hz: 14.5361472379
  initial_state: [-0.41142066667430577, -1.0621320950875128, 66.18752204264247, 189.297552895246]
  metrics:
    stroke_amplitude_deg: 51.09758869770562
    mean_lift_N: 0.03604569066778259
    mean_lift_gf: 3.675637518192511
    mean_drag_N: 0.02417010928406936
    lift_to_drag: 1.4913333756227773
    lift_coefficient: 1.2395569465559335
    aero_power_W: 0.16008261381574487
    damping_power_W: 0.0036154053457789883
    input_power_W: 0.16369138583248422
    rotation_amplitude_deg: 69.12766984462199
    alpha_midstroke_deg: 24.79139539538828
    flip_phase_deg: -28.20099972648147
    flip_duration: 0.17049999999999998
    floquet_multipliers:
    - [0.15197670877745284, 0.30575778548907073]
    - [0.15197670877745284, -0.30575778548907073]
    - [0.0004585491106642673, 0.0]
    - [0.0001829228732910553, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.052338494118648e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.15197670877745284, 0.30575778548907073]
  - [0.15197670877745284, -0.30575778548907073]
  - [0.0004585491106642673, 0.0]
  - [0.0001829228732910553, 0.0]
  arclength: 12.141002622625646
  newton_iterations: 3
- parameter: 14.539411999989753
  piece: 0
  frequency_hz: 14.539412
  initial_state: [-0.41148362427485297, -1.0638043161916846, 66.14763677495064, 190.22292586418482]
  metrics:
    stroke_amplitude_deg: 51.06112642182938
    mean_lift_N: 0.03601986828353729
    mean_lift_gf: 3.673004367805243
    mean_drag_N: 0.024161807306767202
    lift_to_drag: 1.4907770692074387
    lift_coefficient: 1.2398816215901605
    aero_power_W: 0.1599461098546384
    damping_power_W: 0.0036137213595218926
    input_power_W: 0.16355318342463415
    rotation_amplitude_deg: 69.12439522763839
    alpha_midstroke_deg: 24.76304428463645
    flip_phase_deg: -28.205294612901035
    flip_duration: 0.17075
    floquet_multipliers:
    - [0.12623034016333373, 0.278714678292716]
    - [0.12623034016333373, -0.278714678292716]
    - [0.0057849640791369185, 0.0]
    - [1.8422687310821603e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.064604177634169e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.12623034016333373, 0.278714678292716]
  - [0.12623034016333373, -0.278714678292716]
  - [0.0057849640791369185, 0.0]
  - [1.8422687310821603e-05, 0.0]
  arclength: 12.14488502477775
  newton_iterations: 2
- parameter: 14.544784637750983
  piece: 0
  frequency_hz: 14.5447846378
  initial_state: [-0.4116268870371743, -1.0660395059770016, 66.07675185316982, 191.42387163275936]
  metrics:
    stroke_amplitude_deg: 51.002077646369514
    mean_lift_N: 0.03598253127751037
    mean_lift_gf: 3.6691970527662727
    mean_drag_N: 0.02415308575176726
    lift_to_drag: 1.4897695328588627
    lift_coefficient: 1.2405490952266875
    aero_power_W: 0.15971986070639377
    damping_power_W: 0.0036107868180607077
    input_power_W: 0.16332398009314866
    rotation_amplitude_deg: 69.12260260223817
    alpha_midstroke_deg: 24.774574757174303
    flip_phase_deg: -28.196604613693264
    flip_duration: 0.17125
    floquet_multipliers:
    - [0.11637139414088157, 0.26042242299266066]
    - [0.11637139414088157, -0.26042242299266066]
    - [0.033255696509763476, 0.0]
    - [3.860065433446653e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.082334573288118e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.11637139414088157, 0.26042242299266066]
  - [0.11637139414088157, -0.26042242299266066]
  - [0.033255696509763476, 0.0]
  - [3.860065433446653e-06, 0.0]
  arclength: 12.151096868221117
  newton_iterations: 2
- parameter: 14.553493223906218
  piece: 0
  frequency_hz: 14.5534932239
  initial_state: [-0.41189549032296047, -1.0691835158148961, 65.95708070531924, 193.06556977091788]
  metrics:
    stroke_amplitude_deg: 50.907425591925296
    mean_lift_N: 0.03592679942959434
    mean_lift_gf: 3.6635139858763535
    mean_drag_N: 0.024143524557558225
    lift_to_drag: 1.4880511477909846
    lift_coefficient: 1.2417504734270421
    aero_power_W: 0.15935192350868888
    damping_power_W: 0.003605896603759754
    input_power_W: 0.1629511245813436
    rotation_amplitude_deg: 69.1174254893949
    alpha_midstroke_deg: 24.73150043045401
    flip_phase_deg: -28.167736801325226
    flip_duration: 0.17225
    floquet_multipliers:
    - [0.11227276135126324, 0.2491436994075179]
    - [0.11227276135126324, -0.2491436994075179]
    - [0.07085380439925724, 0.0]
    - [2.0622890756093682e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.108919850810656e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.11227276135126324, 0.2491436994075179]
  - [0.11227276135126324, -0.2491436994075179]
  - [0.07085380439925724, 0.0]
  - [2.0622890756093682e-06, 0.0]
  arclength: 12.161035817730504
  newton_iterations: 2
- parameter: 14.5675190081667
  piece: 0
  frequency_hz: 14.5675190082
  initial_state: [-0.4123589116541908, -1.07379689200941, 65.76014426988611, 195.40742835171295]
  metrics:
    stroke_amplitude_deg: 50.75635234301089
    mean_lift_N: 0.03584156175129141
    mean_lift_gf: 3.654822161624144
    mean_drag_N: 0.02413236399249799
    lift_to_drag: 1.485207241297763
    lift_coefficient: 1.2437912648992229
    aero_power_W: 0.15875916313930705
    damping_power_W: 0.0035979318525891464
    input_power_W: 0.16235035747908644
    rotation_amplitude_deg: 69.10724379302056
    alpha_midstroke_deg: 24.789746290276618
    flip_phase_deg: -28.106864877057113
    flip_duration: 0.17375000000000002
    floquet_multipliers:
    - [0.11043854237492826, 0.2423073990983706]
    - [0.11043854237492826, -0.2423073990983706]
    - [0.10739730037115329, 0.0]
    - [1.515857245418435e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.149983353515696e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.11043854237492826, 0.2423073990983706]
  - [0.11043854237492826, -0.2423073990983706]
  - [0.10739730037115329, 0.0]
  - [1.515857245418435e-06, 0.0]
  arclength: 12.176938136945523
  newton_iterations: 2
- parameter: 14.59004301699488
  piece: 0
  frequency_hz: 14.590043017
  initial_state: [-0.413125850788734, -1.080811902743834, 65.44104811820256, 198.86209381624977]
  metrics:
    stroke_amplitude_deg: 50.516080380286695
    mean_lift_N: 0.03570867201723944
    mean_lift_gf: 3.6412711799890323
    mean_drag_N: 0.02411805691051742
    lift_to_drag: 1.4805783131587014
    lift_coefficient: 1.247136053829438
    aero_power_W: 0.15780962214448185
    damping_power_W: 0.0035851667995339307
    input_power_W: 0.16138798655627706
    rotation_amplitude_deg: 69.09279009351395
    alpha_midstroke_deg: 24.775106324749324
    flip_phase_deg: -27.995281014819163
    flip_duration: 0.17650000000000002
    floquet_multipliers:
    - [0.10908056380840339, 0.2382933266179486]
    - [0.10908056380840339, -0.2382933266179486]
    - [0.13663363970686107, 0.0]
    - [1.2986019189885276e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.214928188814763e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.10908056380840339, 0.2382933266179486]
  - [0.10908056380840339, -0.2382933266179486]
  - [0.13663363970686107, 0.0]
  - [1.2986019189885276e-06, 0.0]
  arclength: 12.202381847689555
  newton_iterations: 2
- parameter: 14.62615731386289
  piece: 0
  frequency_hz: 14.6261573139
  initial_state: [-0.414306739152905, -1.0918413439686487, 64.92552284182491, 204.45486698043413]
  metrics:
    stroke_amplitude_deg: 50.12551317726999
    mean_lift_N: 0.035494142398929764
    mean_lift_gf: 3.6193952469935975
    mean_drag_N: 0.024104003036503605
    lift_to_drag: 1.4725414009107407
    lift_coefficient: 1.2528270283160112
    aero_power_W: 0.15627867069283322
    damping_power_W: 0.0035642007089694778
    input_power_W: 0.15982475608283833
    rotation_amplitude_deg: 69.06777234940961
    alpha_midstroke_deg: 24.751968927870514
    flip_phase_deg: -27.79223198665929
    flip_duration: 0.181125
    floquet_multipliers:
    - [0.13418607386961806, 0.22727441643211235]
    - [0.13418607386961806, -0.22727441643211235]
    - [0.11703210619811225, 0.0]
    - [1.1859912224947607e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011334488729000492, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.13418607386961806, 0.22727441643211235]
  - [0.13418607386961806, -0.22727441643211235]
  - [0.11703210619811225, 0.0]
  - [1.1859912224947607e-06, 0.0]
  arclength: 12.243091784880006
  newton_iterations: 4
- parameter: 14.670024905640975
  piece: 0
  frequency_hz: 14.6700249056
  initial_state: [-0.41583090971824027, -1.1052466260480456, 64.31410715843857, 210.2659392785614]
  metrics:
    stroke_amplitude_deg: 49.67875614194456
    mean_lift_N: 0.0352431727783839
    mean_lift_gf: 3.5938034678900443
    mean_drag_N: 0.024070634855073204
    lift_to_drag: 1.4641563461279434
    lift_coefficient: 1.258880310440203
    aero_power_W: 0.15446313641931989
    damping_power_W: 0.00354104133293876
    input_power_W: 0.15800203930665208
    rotation_amplitude_deg: 69.04109986494923
    alpha_midstroke_deg: 24.81722299172414
    flip_phase_deg: -27.56176737748994
    flip_duration: 0.18787500000000001
    floquet_multipliers:
    - [0.0903322103169538, 0.24100047133940386]
    - [0.0903322103169538, -0.24100047133940386]
    - [0.1963260560336888, 0.0]
    - [1.1061424695864683e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.353429117721179e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.0903322103169538, 0.24100047133940386]
  - [0.0903322103169538, -0.24100047133940386]
  - [0.1963260560336888, 0.0]
  - [1.1061424695864683e-06, 0.0]
  arclength: 12.296014703227591
  newton_iterations: 2
- parameter: 14.739723934006495
  piece: 0
  frequency_hz: 14.739723934
  initial_state: [-0.4181607135263247, -1.1266325991791961, 63.35418835303078, 218.81382640884905]
  metrics:
    stroke_amplitude_deg: 48.98668364446122
    mean_lift_N: 0.034843046903963344
    mean_lift_gf: 3.553001983752183
    mean_drag_N: 0.024011852479164122
    lift_to_drag: 1.4510770018347317
    lift_coefficient: 1.2679260347723145
    aero_power_W: 0.15161338541146724
    damping_power_W: 0.0035062331203318566
    input_power_W: 0.1551507324855632
    rotation_amplitude_deg: 68.9991339548551
    alpha_midstroke_deg: 24.842328592042254
    flip_phase_deg: -27.19793794013409
    flip_duration: 0.202875
    floquet_multipliers:
    - [0.06306277153210291, 0.2575056048664914]
    - [0.06306277153210291, -0.2575056048664914]
    - [0.2428419490337356, 0.0]
    - [9.938662633476198e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00020054016675033392, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.06306277153210291, 0.2575056048664914]
  - [0.06306277153210291, -0.2575056048664914]
  - [0.2428419490337356, 0.0]
  - [9.938662633476198e-07, 0.0]
  arclength: 12.380691372583728
  newton_iterations: 3
- parameter: 14.828011069636592
  piece: 0
  frequency_hz: 14.8280110696
  initial_state: [-0.42044152085482256, -1.1540237021972897, 62.32614467066898, 219.38236432604438]
  metrics:
    stroke_amplitude_deg: 48.07706913788514
    mean_lift_N: 0.03430097927620653
    mean_lift_gf: 3.497726468896772
    mean_drag_N: 0.023944102303963228
    lift_to_drag: 1.432543965973994
    lift_coefficient: 1.2804933229964937
    aero_power_W: 0.14796699875435979
    damping_power_W: 0.003462453193400681
    input_power_W: 0.1514265751793273
    rotation_amplitude_deg: 68.94766186725421
    alpha_midstroke_deg: 24.8116400259029
    flip_phase_deg: -26.67932825625922
    flip_duration: 0.27025
    floquet_multipliers:
    - [0.3528836728979072, 0.0]
    - [-0.015113865515396126, 0.3207542806308332]
    - [-0.015113865515396126, -0.3207542806308332]
    - [-2.7667910803275364e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.899777783225308e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.3528836728979072, 0.0]
  - [-0.015113865515396126, 0.3207542806308332]
  - [-0.015113865515396126, -0.3207542806308332]
  - [-2.7667910803275364e-06, 0.0]
  arclength: 12.490771042746706
  newton_iterations: 7
- parameter: 14.876392837558216
  piece: 0
  frequency_hz: 14.8763928376
  initial_state: [-0.4216157439614137, -1.1682794196127768, 62.08442351260296, 200.8434018761531]
  metrics:
    stroke_amplitude_deg: 47.58927999269638
    mean_lift_N: 0.033998530650142106
    mean_lift_gf: 3.4668852921376927
    mean_drag_N: 0.023898879106178696
    lift_to_drag: 1.42259938213388
    lift_coefficient: 1.2869425930310827
    aero_power_W: 0.14598427044806153
    damping_power_W: 0.0034400411297741402
    input_power_W: 0.14941322175265564
    rotation_amplitude_deg: 68.91283293742984
    alpha_midstroke_deg: 24.837166258365983
    flip_phase_deg: -26.40204868610968
    flip_duration: 0.26712500000000006
    floquet_multipliers:
    - [0.03315416883522197, 0.2799943216271894]
    - [0.03315416883522197, -0.2799943216271894]
    - [0.2728392914772831, 0.0]
    - [-3.818573110615574e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.422251558423264e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.03315416883522197, 0.2799943216271894]
  - [0.03315416883522197, -0.2799943216271894]
  - [0.2728392914772831, 0.0]
  - [-3.818573110615574e-07, 0.0]
  arclength: 12.556818844844493
  newton_iterations: 4
- parameter: 14.9358852150449
  piece: 0
  frequency_hz: 14.935885215
  initial_state: [-0.4229367940463519, -1.18357536424378, 62.00205071672717, 161.0657011685344]
  metrics:
    stroke_amplitude_deg: 46.99151589878112
    mean_lift_N: 0.03361676830573658
    mean_lift_gf: 3.427956366928215
    mean_drag_N: 0.023838330919021104
    lift_to_drag: 1.4101980721692666
    lift_coefficient: 1.294695644892203
    aero_power_W: 0.14356636000323703
    damping_power_W: 0.003414738520550883
    input_power_W: 0.14693739327639346
    rotation_amplitude_deg: 68.88575676224981
    alpha_midstroke_deg: 24.86393993517574
    flip_phase_deg: -26.062925319161522
    flip_duration: 0.263625
    floquet_multipliers:
    - [0.024709707496124104, 0.2860817046557789]
    - [0.024709707496124104, -0.2860817046557789]
    - [0.2635720877668234, 0.0]
    - [-5.054032338796815e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00029744128720341867, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.024709707496124104, 0.2860817046557789]
  - [0.024709707496124104, -0.2860817046557789]
  - [0.2635720877668234, 0.0]
  - [-5.054032338796815e-06, 0.0]
  arclength: 12.642680987571616
  newton_iterations: 4
- parameter: 15.0
  piece: 0
  frequency_hz: 15.0
  initial_state: [-0.42494364780256255, -1.1954334033508076, 62.152337773108975, 96.56657421015159]
  metrics:
    stroke_amplitude_deg: 46.42988034351836
    mean_lift_N: 0.03323755975518747
    mean_lift_gf: 3.389287856218736
    mean_drag_N: 0.023725996333938876
    lift_to_drag: 1.4008920547476764
    lift_coefficient: 1.3000619730467757
    aero_power_W: 0.14105890047266254
    damping_power_W: 0.0033924553252377546
    input_power_W: 0.14450524241056545
    rotation_amplitude_deg: 68.84527134410465
    alpha_midstroke_deg: 24.85433636551137
    flip_phase_deg: -25.800270489065788
    flip_duration: 0.26025
    floquet_multipliers:
    - [0.09979804885270274, 0.2349781374465944]
    - [0.09979804885270274, -0.2349781374465944]
    - [0.13991408896951216, 0.0]
    - [2.6521665209106586e-06, 0.0]
    stable: true
    periodicity_residual: 0.004064987316123202
  verification: {status: verified, energy_balance_error: 0.00037290420586996714, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.22826790820177673, 0.24104879974856563]
  - [0.22826790820177673, -0.24104879974856563]
  - [-0.04768304024845455, 0.0]
  - [-1.7579329389876505e-05, 0.0]
  arclength: 12.74042449275421
  newton_iterations: 4
- parameter: 13.448218925026202
  piece: 1
  frequency_hz: 13.448218925
  initial_state: [-0.23832467231600313, -1.1031840723716135, 84.44298139567621, -132.4339823476733]
  metrics:
    stroke_amplitude_deg: 61.88248881579132
    mean_lift_N: 0.04596336568079735
    mean_lift_gf: 4.686958918774234
    mean_drag_N: 0.028321742842797593
    lift_to_drag: 1.6229003255880539
    lift_coefficient: 1.2590973469178013
    aero_power_W: 0.20537632560601188
    damping_power_W: 0.003473745314331056
    input_power_W: 0.20884878872625917
    rotation_amplitude_deg: 69.33385464881937
    alpha_midstroke_deg: 24.498436669938414
    flip_phase_deg: -24.770441574278152
    flip_duration: 0.16025
    floquet_multipliers:
    - [0.16451273984434495, 0.10692753141884931]
    - [0.16451273984434495, -0.10692753141884931]
    - [0.12808319149852246, 0.0]
    - [7.790090893909267e-08, 0.0]
    stable: true
    periodicity_residual: 3.9137731981899296e-05
  verification: {status: verified, energy_balance_error: -6.139341729403679e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.16651101401111373, 0.10542639176223718]
  - [0.16651101401111373, -0.10542639176223718]
  - [0.11737256073572387, 0.0]
  - [9.744818441051831e-08, 0.0]
  arclength: 0.0
  newton_iterations: 3
- parameter: 13.497573722106544
  piece: 1
  frequency_hz: 13.4975737221
  initial_state: [-0.24943297619793148, -1.079955588555245, 83.66782302774534, -128.27579714182917]
  metrics:
    stroke_amplitude_deg: 61.40889281312892
    mean_lift_N: 0.04573968545946962
    mean_lift_gf: 4.664149883953197
    mean_drag_N: 0.028308295071948188
    lift_to_drag: 1.6157697008321383
    lift_coefficient: 1.2630827209737348
    aero_power_W: 0.2037542420793756
    damping_power_W: 0.0034627662559168952
    input_power_W: 0.20721903088693222
    rotation_amplitude_deg: 69.31137842290536
    alpha_midstroke_deg: 24.464039764626943
    flip_phase_deg: -24.584225158043097
    flip_duration: 0.1645
    floquet_multipliers:
    - [0.16445340834443667, 0.10580018377188331]
    - [0.16445340834443667, -0.10580018377188331]
    - [0.14139993994206837, 0.0]
    - [9.265733264127605e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.760453135394917e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.16445340834443667, 0.10580018377188331]
  - [0.16445340834443667, -0.10580018377188331]
  - [0.14139993994206837, 0.0]
  - [9.265733264127605e-08, 0.0]
  arclength: 0.05
  newton_iterations: 4
- parameter: 13.562320068704999
  piece: 1
  frequency_hz: 13.5623200687
  initial_state: [-0.26360785596533215, -1.0510035354645533, 82.63339024305682, -121.9244906739861]
  metrics:
    stroke_amplitude_deg: 60.783453127227084
    mean_lift_N: 0.045430273305796985
    mean_lift_gf: 4.632598624993957
    mean_drag_N: 0.02828400867248526
    lift_to_drag: 1.606217627488979
    lift_coefficient: 1.268291856935276
    aero_power_W: 0.20154636204362955
    damping_power_W: 0.003448862984604126
    input_power_W: 0.20499753156561487
    rotation_amplitude_deg: 69.28488944338805
    alpha_midstroke_deg: 24.442044997726466
    flip_phase_deg: -24.32644259757881
    flip_duration: 0.17075
    floquet_multipliers:
    - [0.1643437660753646, 0.10548618456158751]
    - [0.1643437660753646, -0.10548618456158751]
    - [0.1379758991519055, 0.0]
    - [1.1393547495480902e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1251537340856346e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.1643437660753646, 0.10548618456158751]
  - [0.1643437660753646, -0.10548618456158751]
  - [0.1379758991519055, 0.0]
  - [1.1393547495480902e-07, 0.0]
  arclength: 0.115
  newton_iterations: 2
- parameter: 13.665880142553373
  piece: 1
  frequency_hz: 13.6658801426
  initial_state: [-0.28539781695680666, -1.00799138450248, 80.93828975087656, -109.66087351518564]
  metrics:
    stroke_amplitude_deg: 59.78320214285946
    mean_lift_N: 0.044889597846037944
    mean_lift_gf: 4.577465071766397
    mean_drag_N: 0.028216280320768634
    lift_to_drag: 1.5909112517923523
    lift_coefficient: 1.27592375904464
    aero_power_W: 0.19786226777829324
    damping_power_W: 0.0034301390405502372
    input_power_W: 0.20129206219057671
    rotation_amplitude_deg: 69.24121808642663
    alpha_midstroke_deg: 24.43391732115772
    flip_phase_deg: -23.92616121879459
    flip_duration: 0.18
    floquet_multipliers:
    - [0.16470962414380186, 0.10479298388360438]
    - [0.16470962414380186, -0.10479298388360438]
    - [0.11052081250028042, 0.0]
    - [1.4065318067927932e-07, 0.0]
    stable: true
    periodicity_residual: 5.726674015315469e-05
  verification: {status: verified, energy_balance_error: -1.712080759745997e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.16511359087625938, 0.10474308819822722]
  - [0.16511359087625938, -0.10474308819822722]
  - [0.11016777479296337, 0.0]
  - [1.53964705668735e-07, 0.0]
  arclength: 0.21900000000000003
  newton_iterations: 4
- parameter: 13.448218925026202
  piece: 2
  frequency_hz: 13.448218925
  initial_state: [-0.23832467231685361, -1.1031840723684179, 84.44298139566999, -132.43398234725066]
  metrics:
    stroke_amplitude_deg: 61.88248881579222
    mean_lift_N: 0.04596336568082874
    mean_lift_gf: 4.686958918777436
    mean_drag_N: 0.028321742842827905
    lift_to_drag: 1.6229003255874253
    lift_coefficient: 1.2590973469186244
    aero_power_W: 0.20537632560592756
    damping_power_W: 0.0034737453143301677
    input_power_W: 0.20884878872617496
    rotation_amplitude_deg: 69.3338546488207
    alpha_midstroke_deg: 24.49843667013449
    flip_phase_deg: -24.770441574200333
    flip_duration: 0.16025
    floquet_multipliers:
    - [0.16453242251287278, 0.10688077049579275]
    - [0.16453242251287278, -0.10688077049579275]
    - [0.12800871717542833, 0.0]
    - [7.7947949746482e-08, 0.0]
    stable: true
    periodicity_residual: 3.910360388783731e-05
  verification: {status: verified, energy_balance_error: -6.139341724621828e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.16651072361244074, 0.10542669460124282]
  - [0.16651072361244074, -0.10542669460124282]
  - [0.11737419956618782, 0.0]
  - [9.744598084690959e-08, 0.0]
  arclength: 0.0
  newton_iterations: 2
- parameter: 13.413786720037626
  piece: 2
  frequency_hz: 13.41378672
  initial_state: [-0.23043351755398261, -1.1202453412503124, 84.98719284757009, -134.99504227746553]
  metrics:
    stroke_amplitude_deg: 62.217299038565194
    mean_lift_N: 0.04612002315502681
    mean_lift_gf: 4.70293353540983
    mean_drag_N: 0.028331286724344647
    lift_to_drag: 1.6278831104199925
    lift_coefficient: 1.2562526385178066
    aero_power_W: 0.20649515709288777
    damping_power_W: 0.00348165178420907
    input_power_W: 0.20997619966330305
    rotation_amplitude_deg: 69.34861470041044
    alpha_midstroke_deg: 24.36835850392331
    flip_phase_deg: -24.89076614073001
    flip_duration: 0.1575
    floquet_multipliers:
    - [0.17042925616089738, 0.10634394476056873]
    - [0.17042925616089738, -0.10634394476056873]
    - [0.07327195589435662, 0.0]
    - [1.352953118556206e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.9013468895949685e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.17042925616089738, 0.10634394476056873]
  - [0.17042925616089738, -0.10634394476056873]
  - [0.07327195589435662, 0.0]
  - [1.352953118556206e-07, 0.0]
  arclength: 0.05
  newton_iterations: 2
- parameter: 13.389169892363945
  piece: 2
  frequency_hz: 13.3891698924
  initial_state: [-0.22472832318617952, -1.1335649284912588, 85.3875128503266, -136.65957822104855]
  metrics:
    stroke_amplitude_deg: 62.45994025794158
    mean_lift_N: 0.046243990436657466
    mean_lift_gf: 4.715574680105588
    mean_drag_N: 0.028349179964780608
    lift_to_drag: 1.6312285044614463
    lift_coefficient: 1.2544617980109796
    aero_power_W: 0.2072916616154751
    damping_power_W: 0.0034866168673730416
    input_power_W: 0.21077801230485105
    rotation_amplitude_deg: 69.3577109512103
    alpha_midstroke_deg: 24.470340447446095
    flip_phase_deg: -24.943294548164197
    flip_duration: 0.15575
    floquet_multipliers:
    - [0.18223530392312465, 0.12318861703781586]
    - [0.18223530392312465, -0.12318861703781586]
    - [0.007355804487330148, 0.0]
    - [9.555217518522736e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.262835692331076e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.18223530392312465, 0.12318861703781586]
  - [0.18223530392312465, -0.12318861703781586]
  - [0.007355804487330148, 0.0]
  - [9.555217518522736e-07, 0.0]
  arclength: 0.09000000000000001
  newton_iterations: 4
- parameter: 13.38255330026753
  piece: 2
  frequency_hz: 13.3825533003
  initial_state: [-0.22317213352099644, -1.137866751910728, 85.4909755650287, -136.62238396006407]
  metrics:
    stroke_amplitude_deg: 62.52315088255407
    mean_lift_N: 0.046285924556955994
    mean_lift_gf: 4.719850770340126
    mean_drag_N: 0.02836296402488294
    lift_to_drag: 1.6319142285816521
    lift_coefficient: 1.2543012007368892
    aero_power_W: 0.20749505329808163
    damping_power_W: 0.003487047570059939
    input_power_W: 0.21098053038696643
    rotation_amplitude_deg: 69.3573374119693
    alpha_midstroke_deg: 24.372122486550676
    flip_phase_deg: -24.930956872725723
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.2236839749392702, 0.13591110705745052]
    - [0.2236839749392702, -0.13591110705745052]
    - [0.008416873566854624, 0.0]
    - [5.758097586219759e-07, 0.0]
    stable: true
    periodicity_residual: 0.0012861466859013602
  verification: {status: verified, energy_balance_error: -7.4437255999665245e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2115304022161114, 0.12522203309908556]
  - [0.2115304022161114, -0.12522203309908556]
  - [0.00577183786403456, 0.0]
  - [1.1725620371561019e-06, 0.0]
  arclength: 0.10300000000000001
  newton_iterations: 6
- parameter: 13.382810888075396
  piece: 2
  frequency_hz: 13.3828108881
  initial_state: [-0.22332469302450045, -1.1417753099789278, 85.50991143556621, -134.83433044738044]
  metrics:
    stroke_amplitude_deg: 62.5384158208208
    mean_lift_N: 0.04635947736874757
    mean_lift_gf: 4.727351069809524
    mean_drag_N: 0.028423974188307877
    lift_to_drag: 1.6309991369122976
    lift_coefficient: 1.2556328489032411
    aero_power_W: 0.20753576069080934
    damping_power_W: 0.0034829549794899222
    input_power_W: 0.21102231938975582
    rotation_amplitude_deg: 69.35355574862054
    alpha_midstroke_deg: 24.437699677638744
    flip_phase_deg: -24.77362749910091
    flip_duration: 0.1555
    floquet_multipliers:
    - [3.992836311112833, 0.0]
    - [0.14317745425530262, 0.038458073750232476]
    - [0.14317745425530262, -0.038458073750232476]
    - [3.6939207546576347e-09, 0.0]
    stable: false
    periodicity_residual: 0.0012020521345476166
  verification: {status: verified, energy_balance_error: 1.7077432695194984e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [2.9732513352663585, 0.0]
  - [0.14539609880633794, 0.03955834506001974]
  - [0.14539609880633794, -0.03955834506001974]
  - [1.8570707220807891e-09, 0.0]
  arclength: 0.116
  newton_iterations: 5
- parameter: 13.396862576852802
  piece: 2
  frequency_hz: 13.3968625769
  initial_state: [-0.22647663263752102, -1.1433867365082337, 85.3928597265333, -133.6842254379958]
  metrics:
    stroke_amplitude_deg: 62.42000682606787
    mean_lift_N: 0.04643591763772842
    mean_lift_gf: 4.735145807969941
    mean_drag_N: 0.028542272928038123
    lift_to_drag: 1.6269173010434188
    lift_coefficient: 1.259832404634661
    aero_power_W: 0.20714732459827198
    damping_power_W: 0.003469382458430214
    input_power_W: 0.2106171541227552
    rotation_amplitude_deg: 69.33492535042885
    alpha_midstroke_deg: 24.346956075015747
    flip_phase_deg: -24.4149859786152
    flip_duration: 0.15725
    floquet_multipliers:
    - [3.489461368078772, 0.0]
    - [0.14761455958993336, 0.07075723144924607]
    - [0.14761455958993336, -0.07075723144924607]
    - [7.054702289360293e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.1226478672290414e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [3.489461368078772, 0.0]
  - [0.14761455958993336, 0.07075723144924607]
  - [0.14761455958993336, -0.07075723144924607]
  - [7.054702289360293e-10, 0.0]
  arclength: 0.13290000000000002
  newton_iterations: 5
- parameter: 13.412330489923779
  piece: 2
  frequency_hz: 13.4123304899
  initial_state: [-0.2296583616988302, -1.146209850671622, 85.23393393876887, -130.8418270177052]
  metrics:
    stroke_amplitude_deg: 62.28120228612144
    mean_lift_N: 0.04653605459681662
    mean_lift_gf: 4.745356936039995
    mean_drag_N: 0.02868735974669778
    lift_to_drag: 1.6221797686409052
    lift_coefficient: 1.2652596656319166
    aero_power_W: 0.2066915433609652
    damping_power_W: 0.0034499797292123265
    input_power_W: 0.21014390569729743
    rotation_amplitude_deg: 69.31118563074364
    alpha_midstroke_deg: 24.45826296173361
    flip_phase_deg: -23.973023684036125
    flip_duration: 0.15975
    floquet_multipliers:
    - [3.020695425635659, 0.0]
    - [0.13258956046538337, 0.07290087784061097]
    - [0.13258956046538337, -0.07290087784061097]
    - [4.497198396176953e-09, 0.0]
    stable: false
    periodicity_residual: 0.004546811772606168
  verification: {status: verified, energy_balance_error: 1.1337978667494424e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [3.0646058931872777, 0.0]
  - [0.13311980658906702, 0.07361516486625229]
  - [0.13311980658906702, -0.07361516486625229]
  - [6.470295256675316e-10, 0.0]
  arclength: 0.15487000000000004
  newton_iterations: 4
- parameter: 13.418861261681126
  piece: 2
  frequency_hz: 13.4188612617
  initial_state: [-0.23031425114034518, -1.1534710986115533, 85.04760341542227, -119.92905802401079]
  metrics:
    stroke_amplitude_deg: 62.2152048446545
    mean_lift_N: 0.046671884788351235
    mean_lift_gf: 4.75920776089197
    mean_drag_N: 0.02883417778032679
    lift_to_drag: 1.6186306800187276
    lift_coefficient: 1.2704088621267215
    aero_power_W: 0.20649151679546107
    damping_power_W: 0.003428725053298995
    input_power_W: 0.20992457278967389
    rotation_amplitude_deg: 69.28992752132889
    alpha_midstroke_deg: 24.43660355935729
    flip_phase_deg: -23.562752257701632
    flip_duration: 0.16275000000000003
    floquet_multipliers:
    - [1.185024487885887, 0.0]
    - [0.11703220855786718, 0.0807453584969187]
    - [0.11703220855786718, -0.0807453584969187]
    - [1.2479964541474252e-08, 0.0]
    stable: false
    periodicity_residual: 0.005665315310857425
  verification: {status: verified, energy_balance_error: 2.0630938323536543e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [0.818959406161818, 0.0]
  - [0.1165480267689259, 0.08930290787849039]
  - [0.1165480267689259, -0.08930290787849039]
  - [1.0001719863779956e-08, 0.0]
  arclength: 0.18343100000000004
  newton_iterations: 3
- parameter: 13.414053031281284
  piece: 2
  frequency_hz: 13.4140530313
  initial_state: [-0.22833232925896904, -1.1615708621735814, 84.80749171313772, -99.76507354326755]
  metrics:
    stroke_amplitude_deg: 62.24162246690374
    mean_lift_N: 0.04678418584959154
    mean_lift_gf: 4.770659282180106
    mean_drag_N: 0.028926342583513502
    lift_to_drag: 1.6173557273796542
    lift_coefficient: 1.2732972451439473
    aero_power_W: 0.20660532974989618
    damping_power_W: 0.0034153551126286943
    input_power_W: 0.21001295800640338
    rotation_amplitude_deg: 69.27996930302284
    alpha_midstroke_deg: 24.324861691200915
    flip_phase_deg: -23.341812433138383
    flip_duration: 0.16437500000000002
    floquet_multipliers:
    - [0.32453665122693176, 0.0]
    - [0.07422304596660423, 0.09101030121484983]
    - [0.07422304596660423, -0.09101030121484983]
    - [8.538552725517214e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.679228269932951e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.32453665122693176, 0.0]
  - [0.07422304596660423, 0.09101030121484983]
  - [0.07422304596660423, -0.09101030121484983]
  - [8.538552725517214e-08, 0.0]
  arclength: 0.22056030000000004
  newton_iterations: 5
- parameter: 13.405478082917938
  piece: 2
  frequency_hz: 13.4054780829
  initial_state: [-0.22517656568471203, -1.1694170254546528, 84.34026263504197, -62.756955744137315]
  metrics:
    stroke_amplitude_deg: 62.31099927183295
    mean_lift_N: 0.046952576533162683
    mean_lift_gf: 4.787830353195299
    mean_drag_N: 0.02904388711741894
    lift_to_drag: 1.6166078715063965
    lift_coefficient: 1.276667946086256
    aero_power_W: 0.20686150324938313
    damping_power_W: 0.003396700405337425
    input_power_W: 0.21026417784515208
    rotation_amplitude_deg: 69.26665381770916
    alpha_midstroke_deg: 24.422296767417976
    flip_phase_deg: -23.07641107029804
    flip_duration: 0.16687500000000002
    floquet_multipliers:
    - [0.4741292579506915, 0.0]
    - [0.07807478010649507, 0.06192034881404193]
    - [0.07807478010649507, -0.06192034881404193]
    - [4.4428892958925886e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.841278287512698e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.4741292579506915, 0.0]
  - [0.07807478010649507, 0.06192034881404193]
  - [0.07807478010649507, -0.06192034881404193]
  - [4.4428892958925886e-08, 0.0]
  arclength: 0.26882839000000003
  newton_iterations: 6
- parameter: 13.391542298294201
  piece: 2
  frequency_hz: 13.3915422983
  initial_state: [-0.22098753727403642, -1.173333002235509, 83.8155107672951, -20.561178543975522]
  metrics:
    stroke_amplitude_deg: 62.42761963986369
    mean_lift_N: 0.04709249771575942
    mean_lift_gf: 4.802098343038593
    mean_drag_N: 0.029119022861352033
    lift_to_drag: 1.617241689049344
    lift_coefficient: 1.2783493367941936
    aero_power_W: 0.2072633241180828
    damping_power_W: 0.00338474835564277
    input_power_W: 0.21066387494137723
    rotation_amplitude_deg: 69.26034272962971
    alpha_midstroke_deg: 24.821464946536402
    flip_phase_deg: -22.944023234116674
    flip_duration: 0.168625
    floquet_multipliers:
    - [0.3084644920222375, 0.0]
    - [0.08094008619765447, 0.0]
    - [2.7149741764227365e-07, 0.0]
    - [0.038142995844545065, 0.0]
    stable: true
    periodicity_residual: 0.0003114786486947822
  verification: {status: verified, energy_balance_error: 7.501270759432452e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.3451669450175615, 0.0]
  - [0.08516226927647733, 0.0]
  - [0.03996133330386502, 0.0]
  - [2.1964892960678785e-07, 0.0]
  arclength: 0.31709648
  newton_iterations: 4
