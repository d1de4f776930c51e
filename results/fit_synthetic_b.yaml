format: thorax-ocp-result/1
name: fit_synthetic_b
status: {success: true, message: 'fit converged in 13 iterations: chi2 24.71 on 33 degrees of freedom',
  code: converged, identifiable: true}
problem:
  format: thorax-ocp/1
  name: fit_synthetic_b
  description: 'Calibration of case B (delaware_case_b, docs/model.md §8) against a synthetic bench sweep:
    the flap spring K1, the aerodynamic force scale kappa and the lock angle alpha* fitted to the stroke
    amplitude, mean lift and aero power measured at 12 frequencies, 7 to 12.5 Hz. The data (data/fit_synthetic_b.csv)
    are CVODES marches at the "true" parameters K1 = 0.0088 N m/rad, kappa = 0.8, alpha* = 28 deg, plus
    seeded noise of 0.5 deg, 0.05 gf and 0.004 W (examples/make_fit_data.py). The fit starts from the
    reference values of the model below.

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
    aero: {normal_coefficient: dickinson1999, velocity_point: 0.75, pressure_center: 0.5, force_scale: 1.0}
    excitation: {amplitude_deg: 30.0, frequency_hz: 10.0}
    smoothing: {eps_angle: 0.001, eps_velocity: 0.001}
  discretization: {intervals: 600, degree: 3, scheme: radau, max_intervals: 2400}
  verification: {periodicity_tolerance: 0.05, energy_tolerance: 0.001, integrator_tolerance: 1.0e-10}
  study:
    kind: fit
    data: data/fit_synthetic_b.csv
    parameters:
      model.flap_spring.K1: {lower: 0.004, upper: 0.016, initial: null}
      model.aero.force_scale: {lower: 0.3, upper: 1.5, initial: null}
      model.alpha_star_deg: {lower: 15.0, upper: 45.0, initial: null}
    weights: sd
    sd: {}
    profiles: true
    profile_points: 4
    max_iterations: 50
    tolerance: 1.0e-06
  mechanism: null
provenance:
  thorax_ocp: 0.1.0
  casadi: 3.8.2
  numpy: 2.4.6
  python: 3.11.7
  mesh: {intervals: 600, degree: 3, scheme: radau}
  data: {file: data/fit_synthetic_b.csv, sha256: 4e93dcb8d957344c65a35703237b2e4a5cbc39aede5c8d096b0680d000225dcb,
    rows: 12, values: 36}
  solver: {method: 'Levenberg-Marquardt on Gauss-Newton steps; orbits by Newton on the collocation equations,
      their parameter sensitivities by the implicit-function theorem', iterations: 13, orbit_solves: 2232,
    newton_iterations: 5132, marches: 0, solve_time_s: 24.479702979999956}
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 0.24506642200003625
  compile_time_s: 2.5443427289999363
  kernels: {condensed: compiled, cycle_ode: compiled, fit_node: compiled, interval_newton_events: compiled,
    model_outputs: compiled, model_rhs: compiled, orbit_interval_jacobian: compiled, reduced_node: compiled,
    reduced_node_values: compiled, variational_ode: compiled}
  wall_time_s: 27.283298031999948
  date: '2026-12-23T20:13:01Z'
fit:
  parameters:
    model.flap_spring.K1:
      estimate: 0.008808930937217834
      initial: 0.008
      standard_error: 1.422059226460094e-05
      ci95: [0.008781059088540388, 0.00883680278589528]
      at_bound: false
      lower: 0.004
      upper: 0.016
      unit: N m/rad
      profile_ci95: [0.008781524266251806, 0.008835836812614472]
    model.aero.force_scale:
      estimate: 0.7992273798766759
      initial: 1.0
      standard_error: 0.00574066613172428
      ci95: [0.7879758810112275, 0.8104788787421243]
      at_bound: false
      lower: 0.3
      upper: 1.5
      unit: '1'
      profile_ci95: [0.789918025748659, 0.8067369582994065]
    model.alpha_star_deg:
      estimate: 28.006424331126556
      initial: 25.0
      standard_error: 0.080916252714211
      ci95: [27.84783139004276, 28.165017272210353]
      at_bound: false
      lower: 15.0
      upper: 45.0
      unit: deg
      profile_ci95: [27.872429447185077, 28.152691065827476]
  correlation:
  - [1.0, -0.10675303007495474, 0.4822797113038301]
  - [-0.10675303007495499, 1.0, -0.6827105655372999]
  - [0.48227971130383024, -0.6827105655372997, 1.0]
  chi2: 24.71245526129471
  dof: 33
  reduced_chi2: 0.7488622806452943
  initial_chi2: 3962.669177692352
  points:
  - frequency_hz: 7.0
    direction: up
    stroke_amplitude_deg: {measured: 56.062, sd: 0.5, fitted: 56.41155258038117, initial: 60.71859925031894,
      residual: 0.6991051607623433}
    mean_lift_gf: {measured: 1.1211, sd: 0.05, fitted: 1.106709372670667, initial: 1.4401954379309434,
      residual: -0.287812546586661}
    aero_power_W: {measured: 0.020119, sd: 0.004, fitted: 0.027652185451620463, initial: 0.03107459224006806,
      residual: 1.8832963629051152}
    stable: true
    verification: verified
  - frequency_hz: 7.5
    direction: up
    stroke_amplitude_deg: {measured: 65.149, sd: 0.5, fitted: 64.38211996756532, initial: 69.2215524412814,
      residual: -1.5337600648693694}
    mean_lift_gf: {measured: 1.6069, sd: 0.05, fitted: 1.5713108815370196, initial: 2.0550574636314316,
      residual: -0.7117823692596081}
    aero_power_W: {measured: 0.043272, sd: 0.004, fitted: 0.04434449212532171, initial: 0.051231353627725656,
      residual: 0.26812303133042814}
    stable: true
    verification: verified
  - frequency_hz: 8.0
    direction: up
    stroke_amplitude_deg: {measured: 72.261, sd: 0.5, fitted: 72.35236804706007, initial: 77.53678907051027,
      residual: 0.1827360941201448}
    mean_lift_gf: {measured: 2.2159, sd: 0.05, fitted: 2.195972182201524, initial: 2.8504784016271256,
      residual: -0.39855635596952155}
    aero_power_W: {measured: 0.070178, sd: 0.004, fitted: 0.07108739531846946, initial: 0.08227614958573758,
      residual: 0.22734882961736314}
    stable: true
    verification: verified
  - frequency_hz: 8.5
    direction: up
    stroke_amplitude_deg: {measured: 79.961, sd: 0.5, fitted: 80.0215469267152, initial: 84.58461960864713,
      residual: 0.12109385343040913}
    mean_lift_gf: {measured: 3.0088, sd: 0.05, fitted: 2.967423629215608, initial: 3.7537313201043774,
      residual: -0.8275274156878343}
    aero_power_W: {measured: 0.11168, sd: 0.004, fitted: 0.10941416228873917, initial: 0.12333036375472524,
      residual: -0.5664594278152086}
    stable: true
    verification: verified
  - frequency_hz: 9.0
    direction: up
    stroke_amplitude_deg: {measured: 86.1, sd: 0.5, fitted: 86.10482612861807, initial: 89.44877308153703,
      residual: 0.009652257236155037}
    mean_lift_gf: {measured: 3.8054, sd: 0.05, fitted: 3.804676177228315, initial: 4.654832357592373,
      residual: -0.014476455433705127}
    aero_power_W: {measured: 0.15739, sd: 0.004, fitted: 0.15655943558621513, initial: 0.16941168711062105,
      residual: -0.20764110344621833}
    stable: true
    verification: verified
  - frequency_hz: 9.5
    direction: up
    stroke_amplitude_deg: {measured: 89.894, sd: 0.5, fitted: 90.19426802684603, initial: 91.96370173386316,
      residual: 0.6005360536920534}
    mean_lift_gf: {measured: 4.5862, sd: 0.05, fitted: 4.602509175294643, initial: 5.432194055347667,
      residual: 0.3261835058928675}
    aero_power_W: {measured: 0.20942, sd: 0.004, fitted: 0.20711951538810766, initial: 0.21376717988888458,
      residual: -0.5751211529730834}
    stable: true
    verification: verified
  - frequency_hz: 10.0
    direction: up
    stroke_amplitude_deg: {measured: 91.835, sd: 0.5, fitted: 91.92377405171821, initial: 91.87322748126797,
      residual: 0.17754810343643612}
    mean_lift_gf: {measured: 5.1806, sd: 0.05, fitted: 5.247840751291393, initial: 5.968954325057084,
      residual: 1.3448150258278524}
    aero_power_W: {measured: 0.25065, sd: 0.004, fitted: 0.2526178635626842, initial: 0.24737558937683832,
      residual: 0.4919658906710478}
    stable: true
    verification: verified
  - frequency_hz: 10.5
    direction: up
    stroke_amplitude_deg: {measured: 91.092, sd: 0.5, fitted: 90.84095810129257, initial: 88.8535438320697,
      residual: -0.5020837974148549}
    mean_lift_gf: {measured: 5.6233, sd: 0.05, fitted: 5.638552556041709, initial: 6.124622327030971,
      residual: 0.30505112083417885}
    aero_power_W: {measured: 0.28119, sd: 0.004, fitted: 0.2820871383364634, initial: 0.2601810269522533,
      residual: 0.22428458411585805}
    stable: true
    verification: verified
  - frequency_hz: 11.0
    direction: up
    stroke_amplitude_deg: {measured: 86.982, sd: 0.5, fitted: 86.73697513569925, initial: 82.35698636996494,
      residual: -0.4900497286014911}
    mean_lift_gf: {measured: 5.7236, sd: 0.05, fitted: 5.637786116523877, initial: 5.750973450089231,
      residual: -1.7162776695224657}
    aero_power_W: {measured: 0.28253, sd: 0.004, fitted: 0.2859467262921589, initial: 0.24259568091278574,
      residual: 0.8541815730397223}
    stable: true
    verification: verified
  - frequency_hz: 11.5
    direction: up
    stroke_amplitude_deg: {measured: 79.734, sd: 0.5, fitted: 79.17145886007688, initial: 71.93586877703075,
      residual: -1.1250822798462252}
    mean_lift_gf: {measured: 5.0691, sd: 0.05, fitted: 5.140026383385899, initial: 4.799889234689487,
      residual: 1.4185276677179814}
    aero_power_W: {measured: 0.25623, sd: 0.004, fitted: 0.25637488194926566, initial: 0.19311594537121318,
      residual: 0.03622048731641292}
    stable: true
    verification: verified
  - frequency_hz: 12.0
    direction: up
    stroke_amplitude_deg: {measured: 67.618, sd: 0.5, fitted: 68.33443817213397, initial: 59.37303117179257,
      residual: 1.432876344267953}
    mean_lift_gf: {measured: 4.2827, sd: 0.05, fitted: 4.226724944888838, initial: 3.6027383332708216,
      residual: -1.1195011022232393}
    aero_power_W: {measured: 0.20215, sd: 0.004, fitted: 0.1997258323181799, initial: 0.1342071401929486,
      residual: -0.6060419204550263}
    stable: true
    verification: verified
  - frequency_hz: 12.5
    direction: up
    stroke_amplitude_deg: {measured: 57.147, sd: 0.5, fitted: 56.7049549429276, initial: 48.477796578156166,
      residual: -0.8840901141447972}
    mean_lift_gf: {measured: 3.1677, sd: 0.05, fitted: 3.221868273485823, initial: 2.6436489039419997,
      residual: 1.0833654697164619}
    aero_power_W: {measured: 0.14476, sd: 0.004, fitted: 0.14273465670017732, initial: 0.09223507745622603,
      residual: -0.5063358249556699}
    stable: true
    verification: verified
  identifiable: true
  covariance:
    method: gauss_newton
    condition_number: 23.562126064499374
    scaled_by_reduced_chi2: false
    matrix:
    - [2.0222524435602808e-10, -8.714855389460372e-09, 5.549481894148207e-07]
    - [-8.714855389460391e-09, 3.295524763592621e-05, -0.000317128063642909]
    - [5.549481894148208e-07, -0.0003171280636429089, 0.00654743995331006]
    intervals: normal
  profiles:
    model.flap_spring.K1:
    - [0.00876626916042403, 34.39024512301089]
    - [0.00877693460462248, 29.868735852063445]
    - [0.008787600048820931, 26.813356316012555]
    - [0.008798265493019382, 25.525380258776874]
    - [0.008808930937217834, 24.71245526129471]
    - [0.008819596381416285, 25.510373113239343]
    - [0.008830261825614735, 26.931352591541767]
    - [0.008840927269813186, 30.035456517835772]
    - [0.008851592714011636, 34.69503285916131]
    model.aero.force_scale:
    - [0.7820053814815031, 34.19126082443314]
    - [0.7863108810802962, 32.63616742806829]
    - [0.7906163806790895, 27.76357656752622]
    - [0.7949218802778827, 25.34384265444371]
    - [0.7992273798766759, 24.71245526129471]
    - [0.803532879475469, 25.904619415421756]
    - [0.8078383790742623, 29.464624568469876]
    - [0.8121438786730555, 30.186498174289515]
    - [0.8164493782718487, 34.688078376515925]
    model.alpha_star_deg:
    - [27.76367557298392, 34.102895266153425]
    - [27.82436276251958, 30.095944212585948]
    - [27.88504995205524, 28.14903492486421]
    - [27.945737141590897, 25.202001513702648]
    - [28.006424331126556, 24.71245526129471]
    - [28.067111520662213, 25.305256883722027]
    - [28.127798710197872, 27.055594645161516]
    - [28.18848589973353, 30.708474951095813]
    - [28.24917308926919, 33.689410254234396]
fitted_problem: fit_synthetic_b.fitted.yaml
orbits:
- direction: up
  frequency_hz: 7.0
  initial_state: [0.9469123056114537, -0.6677024543234021, 12.811485891348095, 53.03342122844514]
  metrics:
    stroke_amplitude_deg: 56.41155258038117
    mean_lift_N: 0.010853111469500793
    mean_lift_gf: 1.1067093726706667
    mean_drag_N: 0.009008893927305882
    lift_to_drag: 1.2047107621730457
    lift_coefficient: 1.3204885788664924
    aero_power_W: 0.027652185451620463
    damping_power_W: 0.0006106720049279554
    input_power_W: 0.028263281876213676
    rotation_amplitude_deg: 63.24386978114818
    alpha_midstroke_deg: 33.06960190598331
    flip_phase_deg: -7.071497528897271
    flip_duration: 0.20675000000000002
    floquet_multipliers:
    - [-0.25095940088017155, 0.1563603314151468]
    - [-0.25095940088017155, -0.1563603314151468]
    - [2.2270375059483794e-05, 0.00016158823263138537]
    - [2.2270375059483794e-05, -0.00016158823263138537]
    stable: true
    periodicity_residual: 0.00013141411446446379
  verification: {status: verified, energy_balance_error: 1.5016644815582602e-05, intervals: 600}
  startup: null
- direction: up
  frequency_hz: 7.5
  initial_state: [1.0392355053631501, -0.9274087328709217, 21.289771561131865, 38.249053211228876]
  metrics:
    stroke_amplitude_deg: 64.38211996756532
    mean_lift_N: 0.015409295856425012
    mean_lift_gf: 1.5713108815370196
    mean_drag_N: 0.011702432219875152
    lift_to_drag: 1.3167601031052507
    lift_coefficient: 1.2538404950053075
    aero_power_W: 0.0443444921253217
    damping_power_W: 0.000882222080638822
    input_power_W: 0.04522680420249742
    rotation_amplitude_deg: 63.81689641506146
    alpha_midstroke_deg: 27.95859163393838
    flip_phase_deg: -10.28622474510188
    flip_duration: 0.15875
    floquet_multipliers:
    - [-0.0986816975615433, 0.31451244728450006]
    - [-0.0986816975615433, -0.31451244728450006]
    - [-7.336441574968686e-05, 2.804078257547744e-05]
    - [-7.336441574968686e-05, -2.804078257547744e-05]
    stable: true
    periodicity_residual: 0.0001468271546626889
  verification: {status: verified, energy_balance_error: 1.9898937916417996e-06, intervals: 600}
  startup: null
- direction: up
  frequency_hz: 8.0
  initial_state: [1.091245435326393, -1.0393517831476784, 32.55117470699341, 13.711679811367368]
  metrics:
    stroke_amplitude_deg: 72.35236804706007
    mean_lift_N: 0.021535130600586573
    mean_lift_gf: 2.195972182201524
    mean_drag_N: 0.015333206413788188
    lift_to_drag: 1.4044766645299567
    lift_coefficient: 1.2194797900916543
    aero_power_W: 0.07108739531846944
    damping_power_W: 0.0011411972483639412
    input_power_W: 0.07222947962102574
    rotation_amplitude_deg: 64.32118232445639
    alpha_midstroke_deg: 27.809875939326524
    flip_phase_deg: -12.185063115504834
    flip_duration: 0.14950000000000002
    floquet_multipliers:
    - [0.019006459115869408, 0.28207663300587044]
    - [0.019006459115869408, -0.28207663300587044]
    - [0.0067250009167289845, 0.0]
    - [3.214456229402722e-07, 0.0]
    stable: true
    periodicity_residual: 0.0006003450793525518
  verification: {status: verified, energy_balance_error: 1.2281054730201358e-05, intervals: 600}
  startup: null
- direction: up
  frequency_hz: 8.5
  initial_state: [1.079608385773502, -1.0704939868813774, 46.532884106390405, 0.9871526711857501]
  metrics:
    stroke_amplitude_deg: 80.0215469267152
    mean_lift_N: 0.029100484933447242
    mean_lift_gf: 2.967423629215608
    mean_drag_N: 0.019715237971595245
    lift_to_drag: 1.4760402575598532
    lift_coefficient: 1.1933313788882096
    aero_power_W: 0.10941416228873917
    damping_power_W: 0.001433101039041359
    input_power_W: 0.11084897623303652
    rotation_amplitude_deg: 64.82389760537498
    alpha_midstroke_deg: 27.84920298503725
    flip_phase_deg: -13.689440430744568
    flip_duration: 0.139
    floquet_multipliers:
    - [0.09284015558813835, 0.23809106240002853]
    - [0.09284015558813835, -0.23809106240002853]
    - [0.014824835424429132, 0.0]
    - [4.8683560919966395e-08, 0.0]
    stable: true
    periodicity_residual: 0.0027473264629928034
  verification: {status: verified, energy_balance_error: 1.5452603300509783e-05, intervals: 600}
  startup: null
- direction: up
  frequency_hz: 9.0
  initial_state: [0.9793112057970693, -1.084756045145029, 61.74732496136549, 10.056470517315677]
  metrics:
    stroke_amplitude_deg: 86.10482612861807
    mean_lift_N: 0.037311127633416055
    mean_lift_gf: 3.804676177228315
    mean_drag_N: 0.024461575783620005
    lift_to_drag: 1.5252953433359917
    lift_coefficient: 1.1787207768809773
    aero_power_W: 0.1565594355862151
    damping_power_W: 0.001716373178044453
    input_power_W: 0.15828175412708864
    rotation_amplitude_deg: 65.26647182524096
    alpha_midstroke_deg: 27.771491806651433
    flip_phase_deg: -14.499060228212164
    flip_duration: 0.13637500000000002
    floquet_multipliers:
    - [0.12555763632272376, 0.1929380110973847]
    - [0.12555763632272376, -0.1929380110973847]
    - [0.006677013892303844, 0.0]
    - [4.533325980533397e-08, 0.0]
    stable: true
    periodicity_residual: 0.009350105305643884
  verification: {status: verified, energy_balance_error: 3.756189626451882e-05, intervals: 600}
  startup: null
- direction: up
  frequency_hz: 9.5
  initial_state: [0.787984083434312, -1.0824014474228052, 76.57422016536212, 15.381151544460854]
  metrics:
    stroke_amplitude_deg: 90.19426802684603
    mean_lift_N: 0.045135196603903215
    mean_lift_gf: 4.602509175294643
    mean_drag_N: 0.02896058129557214
    lift_to_drag: 1.5585045114686304
    lift_coefficient: 1.1663336947434413
    aero_power_W: 0.20711951538810763
    damping_power_W: 0.0020129838199698965
    input_power_W: 0.20913436587722825
    rotation_amplitude_deg: 65.68432605926405
    alpha_midstroke_deg: 27.70239138985281
    flip_phase_deg: -15.430302517411572
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.16700036442312277, 0.14577374671199442]
    - [0.16700036442312277, -0.14577374671199442]
    - [0.020815426662680835, 0.0]
    - [8.384953594910363e-09, 0.0]
    stable: true
    periodicity_residual: 0.0035990509177676743
  verification: {status: verified, energy_balance_error: 8.92569302463123e-06, intervals: 600}
  startup: null
- direction: up
  frequency_hz: 10.0
  initial_state: [0.5191115130359472, -1.082070614748454, 89.64771423405375, -23.44738783316487]
  metrics:
    stroke_amplitude_deg: 91.92377405171821
    mean_lift_N: 0.051463737503651734
    mean_lift_gf: 5.247840751291393
    mean_drag_N: 0.03261934465226124
    lift_to_drag: 1.5777060530271616
    lift_coefficient: 1.1554687417109233
    aero_power_W: 0.2526178635626841
    damping_power_W: 0.0023078455901897536
    input_power_W: 0.2549343669491809
    rotation_amplitude_deg: 66.03889579266162
    alpha_midstroke_deg: 27.658580762332424
    flip_phase_deg: -16.454112870504122
    flip_duration: 0.1285
    floquet_multipliers:
    - [0.20501628935749766, 0.09417262303425593]
    - [0.20501628935749766, -0.09417262303425593]
    - [-0.0005073767376689908, 0.0]
    - [-2.9488113225184273e-07, 0.0]
    stable: true
    periodicity_residual: 0.007799531894196639
  verification: {status: verified, energy_balance_error: 3.3960883386022895e-05, intervals: 600}
  startup: null
- direction: up
  frequency_hz: 10.5
  initial_state: [0.19920482320785662, -1.0988800803260046, 97.29961515260551, 14.416572386459674]
  metrics:
    stroke_amplitude_deg: 90.84095810129257
    mean_lift_N: 0.05529531142370643
    mean_lift_gf: 5.638552556041709
    mean_drag_N: 0.03502091873760345
    lift_to_drag: 1.5789223531801153
    lift_coefficient: 1.153078486015803
    aero_power_W: 0.2820871383364634
    damping_power_W: 0.0025254258214035363
    input_power_W: 0.28469288608793797
    rotation_amplitude_deg: 66.25674176011115
    alpha_midstroke_deg: 27.631554310708907
    flip_phase_deg: -16.76722496059394
    flip_duration: 0.13425
    floquet_multipliers:
    - [0.27526618856442797, 0.0]
    - [0.18346292881101411, 0.0]
    - [0.0030190461072283955, 0.0]
    - [7.18565653065105e-08, 0.0]
    stable: true
    periodicity_residual: 0.046348233292384064
  verification: {status: verified, energy_balance_error: 0.00028213536058008183, intervals: 600}
  startup: null
- direction: up
  frequency_hz: 11.0
  initial_state: [-0.14290825096452692, -1.0430305914658495, 98.23965736891492, 3.913584775359623]
  metrics:
    stroke_amplitude_deg: 86.73697513569925
    mean_lift_N: 0.05528779521960888
    mean_lift_gf: 5.637786116523877
    mean_drag_N: 0.03545815846011637
    lift_to_drag: 1.5592404575042171
    lift_coefficient: 1.1522532114748472
    aero_power_W: 0.28594672629215884
    damping_power_W: 0.0027043765503304245
    input_power_W: 0.28866029677585914
    rotation_amplitude_deg: 66.35406642853249
    alpha_midstroke_deg: 27.686851380892463
    flip_phase_deg: -17.26284032852143
    flip_duration: 0.14025
    floquet_multipliers:
    - [0.36948496660017743, 0.0]
    - [0.1532830922691903, 0.0]
    - [0.030012141070534883, 0.0]
    - [1.800095085424958e-08, 0.0]
    stable: true
    periodicity_residual: 0.0023426782785938814
  verification: {status: verified, energy_balance_error: 3.1850356535228446e-05, intervals: 600}
  startup: null
- direction: up
  frequency_hz: 11.5
  initial_state: [-0.4458967212497499, -1.0286267218864853, 89.16070401809606, 83.82586775656007]
  metrics:
    stroke_amplitude_deg: 79.17145886007688
    mean_lift_N: 0.05040643973263133
    mean_lift_gf: 5.140026383385899
    mean_drag_N: 0.03325382294182597
    lift_to_drag: 1.5158088686769051
    lift_coefficient: 1.153627550274134
    aero_power_W: 0.25637488194926566
    damping_power_W: 0.0027993030144737602
    input_power_W: 0.25918562706345183
    rotation_amplitude_deg: 66.30921459616017
    alpha_midstroke_deg: 27.50913810217558
    flip_phase_deg: -18.150057853129862
    flip_duration: 0.1485
    floquet_multipliers:
    - [0.3939645281160802, 0.0]
    - [0.182384867266123, 0.0]
    - [0.07051547432384257, 0.0]
    - [3.6726258775715225e-08, 0.0]
    stable: true
    periodicity_residual: 0.001886649816835375
  verification: {status: verified, energy_balance_error: 4.4146351177114055e-05, intervals: 600}
  startup: null
- direction: up
  frequency_hz: 12.0
  initial_state: [-0.6340642525740185, -0.7905162573709963, 73.01882557525174, -29.45305134306043]
  metrics:
    stroke_amplitude_deg: 68.33443817213397
    mean_lift_N: 0.041450012180794124
    mean_lift_gf: 4.226724944888838
    mean_drag_N: 0.028968566592227504
    lift_to_drag: 1.4308616910273873
    lift_coefficient: 1.1694872336983657
    aero_power_W: 0.19972583231817986
    damping_power_W: 0.0027311686685368743
    input_power_W: 0.20246595347026933
    rotation_amplitude_deg: 66.02674094741513
    alpha_midstroke_deg: 27.830470642734593
    flip_phase_deg: -18.30064390336356
    flip_duration: 0.1695
    floquet_multipliers:
    - [0.29718214879879146, 0.06668641651821582]
    - [0.29718214879879146, -0.06668641651821582]
    - [0.03460559793050668, 0.0]
    - [6.148850135065065e-07, 0.0]
    stable: true
    periodicity_residual: 0.0007905855375261277
  verification: {status: verified, energy_balance_error: 4.421722960895008e-05, intervals: 600}
  startup: null
- direction: up
  frequency_hz: 12.5
  initial_state: [-0.6663280902878571, -1.07459988840294, 53.934311395857705, 207.86065512430113]
  metrics:
    stroke_amplitude_deg: 56.7049549429276
    mean_lift_N: 0.03159573450417975
    mean_lift_gf: 3.221868273485823
    mean_drag_N: 0.02402328742684236
    lift_to_drag: 1.3152127742881823
    lift_coefficient: 1.1931058677542266
    aero_power_W: 0.14273465670017732
    damping_power_W: 0.0025773432191973597
    input_power_W: 0.14532214859912596
    rotation_amplitude_deg: 65.65628560866291
    alpha_midstroke_deg: 27.470790581771364
    flip_phase_deg: -19.075832067624997
    flip_duration: 0.21375000000000002
    floquet_multipliers:
    - [0.25130594317547716, 0.2567691906977162]
    - [0.25130594317547716, -0.2567691906977162]
    - [0.08007099381700868, 0.0]
    - [2.51420062233923e-06, 0.0]
    stable: true
    periodicity_residual: 0.0013429836431164588
  verification: {status: verified, energy_balance_error: 6.983573976235898e-05, intervals: 600}
  startup: null
