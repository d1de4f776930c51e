format: thorax-ocp-result/1
name: sweep_case_b
status: {success: true, message: 'branch traced from 5 to 15: 541 points (524 unverified, 17 verified),
    17 folds', code: complete}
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
    solve_time_s: 0.48029139299615053
    start: harmonic balance + CVODES cycles
    mesh: adapted
    attempts: ['adapted: Solve_Succeeded (1 it)']
    total_time_s: 0.666899440002453
  continuation: {corrector: Newton (condensed collocation), time_s: 20.942448833993694, jacobian_evaluations: 3586,
    rejected_steps: 115, folds_stepped_over: 5, points: 541, continuation_time_s: 20.942488173997845,
    start_time_s: 0.7948035750014242, start: harmonic balance + CVODES cycles, verification_time_s: 24.986217375997512,
    total_time_s: 46.72350912499678}
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 0.8047186339972541
  wall_time_s: 47.542054133999045
  date: '2026-12-16T17:46:02Z'
sweep:
  parameter: frequency_hz
  key_path: model.excitation.frequency_hz
  points: 541
  special_points:
  - kind: fold
    parameter: 11.121928126151083
    frequency_hz: 11.1219281262
    between_points: [405, 406]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 80.18018607871056
    mean_lift_gf: 5.576216909947344
    aero_power_W: 0.23315553185274795
    collocation_multipliers:
    - [0.9999998952478751, 0.0]
    - [0.12514558405775264, 0.0]
    - [0.06672869034650751, 0.0]
    - [3.0644457822428963e-10, 0.0]
    floquet_multipliers:
    - [0.47927379462961295, 0.0]
    - [0.09331865183008158, 0.024952759201663077]
    - [0.09331865183008158, -0.024952759201663077]
    - [6.405088840224483e-10, 0.0]
    periodicity_residual: 0.0033746889908208913
  - kind: fold
    parameter: 11.604632860774496
    frequency_hz: 11.6046328608
    between_points: [418, 419]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 69.39234918527617
    mean_lift_gf: 4.567051130220516
    aero_power_W: 0.18051185123473973
    collocation_multipliers:
    - [1.0001107370044464, 0.0]
    - [0.12012763850245023, 0.08445621778802735]
    - [0.12012763850245023, -0.08445621778802735]
    - [2.3880974782237045e-09, 0.0]
    floquet_multipliers:
    - [0.5434914068643153, 0.0]
    - [0.10151692899050256, 0.07771796706771568]
    - [0.10151692899050256, -0.07771796706771568]
    - [6.214962049745961e-09, 0.0]
    periodicity_residual: 0.0036606676379346706
  - kind: fold
    parameter: 11.60733819864014
    frequency_hz: 11.6073381986
    between_points: [419, 420]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 69.3007002484225
    mean_lift_gf: 4.543759465116913
    aero_power_W: 0.17993436340585803
    collocation_multipliers:
    - [0.9999980309129219, 0.0]
    - [0.16733089745378837, 0.1620158062700421]
    - [0.16733089745378837, -0.1620158062700421]
    - [1.1162933669063232e-09, 0.0]
    floquet_multipliers:
    - [0.991974322267404, 0.0]
    - [0.18172234861005315, 0.1648861555738919]
    - [0.18172234861005315, -0.1648861555738919]
    - [9.973809937321467e-10, 0.0]
    periodicity_residual: 0.002607255726208221
  - kind: fold
    parameter: 11.76277023433616
    frequency_hz: 11.7627702343
    between_points: [429, 430]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 65.37681574539396
    mean_lift_gf: 4.176417222744484
    aero_power_W: 0.16109316081846553
    collocation_multipliers:
    - [0.999999999998249, 0.0]
    - [0.10984246749882443, 0.11787358373503076]
    - [0.10984246749882443, -0.11787358373503076]
    - [6.4258300487512405e-09, 0.0]
    floquet_multipliers:
    - [0.6278799530498689, 0.0]
    - [0.11170694398866562, 0.13548705824011104]
    - [0.11170694398866562, -0.13548705824011104]
    - [8.484795873690772e-09, 0.0]
    periodicity_residual: 0.0026926974842368797
  - kind: fold
    parameter: 11.876268689669544
    frequency_hz: 11.8762686897
    between_points: [430, 431]
    located: false
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 62.475799474126774
    mean_lift_gf: 3.9134848231663364
    aero_power_W: 0.1480804153144895
    collocation_multipliers:
    - [0.29016645225564697, 0.20635582608706418]
    - [0.29016645225564697, -0.20635582608706418]
    - [0.08544206787637383, 0.0]
    - [3.2549236690881714e-08, 0.0]
    floquet_multipliers:
    - [0.2937360613015427, 0.17328713868727474]
    - [0.2937360613015427, -0.17328713868727474]
    - [0.031011243553056393, 0.0]
    - [9.612676609898863e-08, 0.0]
    periodicity_residual: 0.0004679267582671677
  - kind: fold
    parameter: 11.761665673086258
    frequency_hz: 11.7616656731
    between_points: [430, 431]
    located: false
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 65.37770822453729
    mean_lift_gf: 4.151968829555882
    aero_power_W: 0.1608455124988446
    collocation_multipliers:
    - [-0.016643148261316347, 0.3398037798902975]
    - [-0.016643148261316347, -0.3398037798902975]
    - [0.24963456230590003, 0.0]
    - [6.361209965807238e-09, 0.0]
    floquet_multipliers:
    - [1.9206909341156047, 0.0]
    - [0.21533212396805543, 0.19012499296757446]
    - [0.21533212396805543, -0.19012499296757446]
    - [1.1372405606730716e-09, 0.0]
    periodicity_residual: 0.010115006708694621
  - kind: fold
    parameter: 11.936901950231835
    frequency_hz: 11.9369019502
    between_points: [436, 437]
    located: true
    confirmed_by_cvodes: true
    stepped_over: true
    stroke_amplitude_deg: 60.95396796096698
    mean_lift_gf: 3.7532884845807604
    aero_power_W: 0.14077807993042496
    collocation_multipliers:
    - [1.0000000012299501, 0.0]
    - [0.11745213310621948, 0.15040834476285714]
    - [0.11745213310621948, -0.15040834476285714]
    - [1.4883308562742138e-08, 0.0]
    floquet_multipliers:
    - [0.7773164913348705, 0.0]
    - [0.11797582627666914, 0.19817979025513685]
    - [0.11797582627666914, -0.19817979025513685]
    - [1.3126948652938455e-08, 0.0]
    periodicity_residual: 0.0036948343564335065
  - kind: fold
    parameter: 12.14435257025467
    frequency_hz: 12.1443525703
    between_points: [445, 446]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 55.972630395637346
    mean_lift_gf: 3.3093068441201843
    aero_power_W: 0.11982765692837632
    collocation_multipliers:
    - [0.9999999999873574, 0.0]
    - [0.10011546670585508, 0.14713330125004054]
    - [0.10011546670585508, -0.14713330125004054]
    - [6.316872152117941e-08, 0.0]
    floquet_multipliers:
    - [0.586266539696332, 0.0]
    - [0.09305829425722592, 0.16045531762839504]
    - [0.09305829425722592, -0.16045531762839504]
    - [9.704881174474608e-08, 0.0]
    periodicity_residual: 0.0027336223728725607
  - kind: fold
    parameter: 12.142814228819754
    frequency_hz: 12.1428142288
    between_points: [446, 447]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 55.970285669512066
    mean_lift_gf: 3.306298167537052
    aero_power_W: 0.11985380641060642
    collocation_multipliers:
    - [1.0000000000043614, 0.0]
    - [0.09661916656374434, 0.16799740144890266]
    - [0.09661916656374434, -0.16799740144890266]
    - [5.348263913398416e-08, 0.0]
    floquet_multipliers:
    - [0.6084141009794686, 0.0]
    - [0.09235250151974554, 0.16627652734167403]
    - [0.09235250151974554, -0.16627652734167403]
    - [8.87210476952635e-08, 0.0]
    periodicity_residual: 0.005612130539074822
  - kind: fold
    parameter: 12.14707611387692
    frequency_hz: 12.1470761139
    between_points: [449, 450]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 55.897146753257324
    mean_lift_gf: 3.2889753051090573
    aero_power_W: 0.1193090217237385
    collocation_multipliers:
    - [1.0000514715378854, 0.0]
    - [0.13026601433101842, 0.2697295653592425]
    - [0.13026601433101842, -0.2697295653592425]
    - [2.327485438059927e-08, 0.0]
    floquet_multipliers:
    - [1.0472593791127474, 0.0]
    - [0.11031417741754905, 0.2531834919771114]
    - [0.11031417741754905, -0.2531834919771114]
    - [2.65179977416252e-08, 0.0]
    periodicity_residual: 0.005135687755793023
  - kind: fold
    parameter: 12.135232289605689
    frequency_hz: 12.1352322896
    between_points: [453, 454]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 56.11514745302342
    mean_lift_gf: 3.2662558048623014
    aero_power_W: 0.11982648294157888
    collocation_multipliers:
    - [0.9999999990200023, 0.0]
    - [0.41027930400250456, 0.0]
    - [0.15523006764491065, 0.0]
    - [3.857454523725294e-08, 0.0]
    floquet_multipliers:
    - [0.6788986973995742, 0.0]
    - [0.2733656950438787, 0.1556195455024105]
    - [0.2733656950438787, -0.1556195455024105]
    - [3.557230447102568e-08, 0.0]
    periodicity_residual: 0.004551208996340048
  - kind: fold
    parameter: 12.423497923733905
    frequency_hz: 12.4234979237
    between_points: [474, 475]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 49.97718808861374
    mean_lift_gf: 2.8021885269892044
    aero_power_W: 0.09733708911324332
    collocation_multipliers:
    - [1.2398936866607846, 0.0]
    - [0.09883483161000592, 0.13836356998461274]
    - [0.09883483161000592, -0.13836356998461274]
    - [2.5245071001958414e-07, 0.0]
    floquet_multipliers:
    - [0.4322514744719358, 0.0]
    - [0.10097079248467586, 0.14556750808515884]
    - [0.10097079248467586, -0.14556750808515884]
    - [6.791123371191373e-07, 0.0]
    periodicity_residual: 0.0008468162448797982
  - kind: fold
    parameter: 12.884034424264613
    frequency_hz: 12.8840344243
    between_points: [493, 494]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 42.04968467477084
    mean_lift_gf: 2.1763409730701744
    aero_power_W: 0.07186734865570857
    collocation_multipliers:
    - [1.0000000000075757, 0.0]
    - [0.03499866057410332, 0.23424159201432737]
    - [0.03499866057410332, -0.23424159201432737]
    - [1.3611084402473202e-06, 0.0]
    floquet_multipliers:
    - [0.6183074509764365, 0.0]
    - [0.017331698246650935, 0.2562643771355809]
    - [0.017331698246650935, -0.2562643771355809]
    - [1.8505722346818003e-06, 0.0]
    periodicity_residual: 0.0011219682720472637
  - kind: fold
    parameter: 12.856542571476048
    frequency_hz: 12.8565425715
    between_points: [499, 500]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 42.45018103912947
    mean_lift_gf: 2.1243584262226545
    aero_power_W: 0.07190353438858829
    collocation_multipliers:
    - [0.9999999999921048, 0.0]
    - [0.16244063450365154, 0.4940433603020843]
    - [0.16244063450365154, -0.4940433603020843]
    - [3.915370061447617e-07, 0.0]
    floquet_multipliers:
    - [2.3153275759484684, 0.0]
    - [0.13098920137264364, 0.38602573408454455]
    - [0.13098920137264364, -0.38602573408454455]
    - [2.692080916566577e-07, 0.0]
    periodicity_residual: 0.001190934927019963
  - kind: fold
    parameter: 12.856542571476048
    frequency_hz: 12.8565425715
    between_points: [499, 500]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 42.45018103912947
    mean_lift_gf: 2.1243584262226545
    aero_power_W: 0.07190353438858829
    collocation_multipliers:
    - [0.9999999999921048, 0.0]
    - [0.16244063450365154, 0.4940433603020843]
    - [0.16244063450365154, -0.4940433603020843]
    - [3.915370061447617e-07, 0.0]
    floquet_multipliers:
    - [2.3153275759484684, 0.0]
    - [0.13098920137264364, 0.38602573408454455]
    - [0.13098920137264364, -0.38602573408454455]
    - [2.692080916566577e-07, 0.0]
    periodicity_residual: 0.001190934927019963
  - kind: fold
    parameter: 13.913128741135527
    frequency_hz: 13.9131287411
    between_points: [527, 528]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 30.62978098467253
    mean_lift_gf: 1.389963729956969
    aero_power_W: 0.04324771870917482
    collocation_multipliers:
    - [1.0000000000071605, 0.0]
    - [-0.12209251342701938, 0.30518892607434156]
    - [-0.12209251342701938, -0.30518892607434156]
    - [1.557224189990599e-05, 0.0]
    floquet_multipliers:
    - [0.8168261972811866, 0.0]
    - [-0.1516088400234896, 0.32174538619829174]
    - [-0.1516088400234896, -0.32174538619829174]
    - [1.6550474341257962e-05, 0.0]
    periodicity_residual: 0.0003874238893986004
  - kind: fold
    parameter: 13.843209991105395
    frequency_hz: 13.8432099911
    between_points: [532, 533]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 31.31506974510256
    mean_lift_gf: 1.3306070698470918
    aero_power_W: 0.043078140145969085
    collocation_multipliers:
    - [1.000277010849014, 0.0]
    - [-0.05792982218694185, 0.5886145093679854]
    - [-0.05792982218694185, -0.5886145093679854]
    - [7.3984929017891534e-06, 0.0]
    floquet_multipliers:
    - [1.3588771208147357, 0.0]
    - [-0.02697731142969864, 0.5309281566708528]
    - [-0.02697731142969864, -0.5309281566708528]
    - [6.902814414684995e-06, 0.0]
    periodicity_residual: 0.00027638118447135027
  peaks:
    stroke_amplitude: {value_deg: 92.25735253287533, parameter: 9.71849611765261, frequency_hz: 9.718496117654336,
      stable: true}
    mean_lift: {value_gf: 6.128523199851968, parameter: 10.430065126937553, frequency_hz: 10.43006512688703,
      stable: true}
  jumps: []
  hysteresis_band: null
orbits:
- parameter: 5.0
  frequency_hz: 5.0
  initial_state: [0.687593890274875, -0.08909991220350774, 3.002404883286043, 41.98580389812643]
  metrics:
    stroke_amplitude_deg: 39.76521614301092
    mean_lift_N: 0.003817326611019409
    mean_lift_gf: 0.3892589835488581
    mean_drag_N: 0.00483271387659398
    lift_to_drag: 0.7898929480405738
    lift_coefficient: 1.8319988112944483
    aero_power_W: 0.008048822211381817
    damping_power_W: 0.00010806695224246749
    input_power_W: 0.008156889163642874
    rotation_amplitude_deg: 47.34218881539748
    alpha_midstroke_deg: 43.96774184616237
    flip_phase_deg: 4.057246133828087
    flip_duration: 0.23475000000000004
    floquet_multipliers:
    - [0.2657435547462146, 0.0]
    - [0.15804727595999574, 0.0]
    - [8.709940105105634e-05, 0.00010301420011303716]
    - [8.709940105105634e-05, -0.00010301420011303716]
    stable: true
    periodicity_residual: 5.650592985464742e-08
  verification: {status: verified, energy_balance_error: 2.2789805357555597e-12}
  stable: true
  collocation_multipliers:
  - [0.26576957197869544, 0.0]
  - [0.158048568157878, 0.0]
  - [8.708652195395828e-05, 0.00010303134737771055]
  - [8.708652195395828e-05, -0.00010303134737771055]
  arclength: 0.0
  newton_iterations: 1
- parameter: 5.043439867458414
  frequency_hz: 5.04343986746
  initial_state: [0.6915391608233723, -0.10310854051880453, 3.110924589476736, 42.618254673540385]
  metrics:
    stroke_amplitude_deg: 40.00653974776346
    mean_lift_N: 0.003939477491723646
    mean_lift_gf: 0.40171490689722245
    mean_drag_N: 0.004894265914016868
    lift_to_drag: 0.8049169295115804
    lift_coefficient: 1.8358429264389309
    aero_power_W: 0.008254956201707634
    damping_power_W: 0.00011296201276252114
    input_power_W: 0.008367918214489446
    rotation_amplitude_deg: 47.80116209343055
    alpha_midstroke_deg: 43.535083977799154
    flip_phase_deg: 3.6210813578271757
    flip_duration: 0.2315
    floquet_multipliers:
    - [0.2779229075863635, 0.0]
    - [0.16935037687010346, 0.0]
    - [8.39287842835698e-05, 9.709358149426698e-05]
    - [8.39287842835698e-05, -9.709358149426698e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.3052769522709625e-12}
  stable: true
  collocation_multipliers:
  - [0.2779229075863635, 0.0]
  - [0.16935037687010346, 0.0]
  - [8.39287842835698e-05, 9.709358149426698e-05]
  - [8.39287842835698e-05, -9.709358149426698e-05]
  arclength: 0.05
  newton_iterations: 2
- parameter: 5.100042112160879
  frequency_hz: 5.10004211216
  initial_state: [0.6967594612178736, -0.12131079609570057, 3.256157887717877, 43.407008473202275]
  metrics:
    stroke_amplitude_deg: 40.32629172176032
    mean_lift_N: 0.004101709268718084
    mean_lift_gf: 0.41825794422336715
    mean_drag_N: 0.004972676805728205
    lift_to_drag: 0.8248493575921076
    lift_coefficient: 1.8397268465285508
    aero_power_W: 0.008526576648986244
    damping_power_W: 0.0001195718053099658
    input_power_W: 0.00864614845431642
    rotation_amplitude_deg: 48.40404452969375
    alpha_midstroke_deg: 42.929769605875855
    flip_phase_deg: 3.0713290692709547
    flip_duration: 0.22850000000000004
    floquet_multipliers:
    - [0.263492028650247, 0.0]
    - [0.20601510089571415, 0.0]
    - [7.965590584186705e-05, 9.038358132492226e-05]
    - [7.965590584186705e-05, -9.038358132492226e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.3375278372895084e-12}
  stable: true
  collocation_multipliers:
  - [0.263492028650247, 0.0]
  - [0.20601510089571415, 0.0]
  - [7.965590584186705e-05, 9.038358132492226e-05]
  - [7.965590584186705e-05, -9.038358132492226e-05]
  arclength: 0.115
  newton_iterations: 2
- parameter: 5.17384207832202
  frequency_hz: 5.17384207832
  initial_state: [0.703719692649807, -0.14492222262106919, 3.451318026267181, 44.38172170823473]
  metrics:
    stroke_amplitude_deg: 40.75312149284199
    mean_lift_N: 0.004318401975622663
    mean_lift_gf: 0.44035445086983455
    mean_drag_N: 0.0050718069499894654
    lift_to_drag: 0.8514523557785717
    lift_coefficient: 1.842839623051892
    aero_power_W: 0.008885723251270045
    damping_power_W: 0.00012860010518555442
    input_power_W: 0.00901432335647713
    rotation_amplitude_deg: 49.19835246208342
    alpha_midstroke_deg: 42.15685447217791
    flip_phase_deg: 2.382724258597733
    flip_duration: 0.2255
    floquet_multipliers:
    - [0.24116634571106788, 0.081463961532744]
    - [0.24116634571106788, -0.081463961532744]
    - [7.410484768811509e-05, 8.32924373356313e-05]
    - [7.410484768811509e-05, -8.32924373356313e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.3885570000134578e-12}
  stable: true
  collocation_multipliers:
  - [0.24116634571106788, 0.081463961532744]
  - [0.24116634571106788, -0.081463961532744]
  - [7.410484768811509e-05, 8.32924373356313e-05]
  - [7.410484768811509e-05, -8.32924373356313e-05]
  arclength: 0.1995
  newton_iterations: 2
- parameter: 5.270138288714449
  frequency_hz: 5.27013828871
  initial_state: [0.7131052642181183, -0.1754707128354434, 3.7145368272474126, 45.574808210912884]
  metrics:
    stroke_amplitude_deg: 41.328979577440464
    mean_lift_N: 0.004609862133193303
    mean_lift_gf: 0.47007511568102284
    mean_drag_N: 0.0051957775928207755
    lift_to_drag: 0.8872323826106305
    lift_coefficient: 1.8435168888713083
    aero_power_W: 0.009362556886679736
    damping_power_W: 0.00014111661888910156
    input_power_W: 0.009503673505592676
    rotation_amplitude_deg: 50.24849488002016
    alpha_midstroke_deg: 41.13137470149923
    flip_phase_deg: 1.525947261353708
    flip_duration: 0.22300000000000003
    floquet_multipliers:
    - [0.23409075625539344, 0.16035403282955005]
    - [0.23409075625539344, -0.16035403282955005]
    - [6.676120612798413e-05, 7.623998868766836e-05]
    - [6.676120612798413e-05, -7.623998868766836e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.508356068619063e-12}
  stable: true
  collocation_multipliers:
  - [0.23409075625539344, 0.16035403282955005]
  - [0.23409075625539344, -0.16035403282955005]
  - [6.676120612798413e-05, 7.623998868766836e-05]
  - [6.676120612798413e-05, -7.623998868766836e-05]
  arclength: 0.30935
  newton_iterations: 2
- parameter: 5.395895538229108
  frequency_hz: 5.39589553823
  initial_state: [0.7259751407335845, -0.21484925836529284, 4.070635520434827, 47.022910239844]
  metrics:
    stroke_amplitude_deg: 42.11796187332043
    mean_lift_N: 0.005005205439842569
    mean_lift_gf: 0.510388913629279
    mean_drag_N: 0.005348302539487898
    lift_to_drag: 0.9358493471317012
    lift_coefficient: 1.8385384552984065
    aero_power_W: 0.00999867852354439
    damping_power_W: 0.0001588052899068941
    input_power_W: 0.010157483813479733
    rotation_amplitude_deg: 51.642427686463336
    alpha_midstroke_deg: 39.7616373783589
    flip_phase_deg: 0.46701006474925416
    flip_duration: 0.2205
    floquet_multipliers:
    - [0.19664909018603954, 0.2565139564437993]
    - [0.19664909018603954, -0.2565139564437993]
    - [5.730248485315249e-05, 6.969877717499692e-05]
    - [5.730248485315249e-05, -6.969877717499692e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8007631207588395e-12}
  stable: true
  collocation_multipliers:
  - [0.19664909018603954, 0.2565139564437993]
  - [0.19664909018603954, -0.2565139564437993]
  - [5.730248485315249e-05, 6.969877717499692e-05]
  - [5.730248485315249e-05, -6.969877717499692e-05]
  arclength: 0.45215500000000003
  newton_iterations: 2
- parameter: 5.560267692871145
  frequency_hz: 5.56026769287
  initial_state: [0.7440620356603915, -0.2653664968877848, 4.5535341864809045, 48.772118955260154]
  metrics:
    stroke_amplitude_deg: 43.22351552520206
    mean_lift_N: 0.005546860642253438
    mean_lift_gf: 0.5656223728034995
    mean_drag_N: 0.0055312130325646655
    lift_to_drag: 1.0028289652914555
    lift_coefficient: 1.8219155863402827
    aero_power_W: 0.010851847837633342
    damping_power_W: 0.0001844268571234978
    input_power_W: 0.011036274694796733
    rotation_amplitude_deg: 53.90898011175197
    alpha_midstroke_deg: 37.924212757946385
    flip_phase_deg: -0.8334384862379894
    flip_duration: 0.22175000000000003
    floquet_multipliers:
    - [0.10120135427788249, 0.3627394018005895]
    - [0.10120135427788249, -0.3627394018005895]
    - [4.478539350668122e-05, 6.412628715844203e-05]
    - [4.478539350668122e-05, -6.412628715844203e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.614672098004241e-12}
  stable: true
  collocation_multipliers:
  - [0.10120135427788249, 0.3627394018005895]
  - [0.10120135427788249, -0.3627394018005895]
  - [4.478539350668122e-05, 6.412628715844203e-05]
  - [4.478539350668122e-05, -6.412628715844203e-05]
  arclength: 0.6378015
  newton_iterations: 2
- parameter: 5.775256156813905
  frequency_hz: 5.77525615681
  initial_state: [0.7703980587052001, -0.3297920328023276, 5.209665941665466, 50.8905669063216]
  metrics:
    stroke_amplitude_deg: 44.82357508532627
    mean_lift_N: 0.00629772299863326
    mean_lift_gf: 0.642189024655031
    mean_drag_N: 0.005741422640195056
    lift_to_drag: 1.0968924242823734
    lift_coefficient: 1.782956047000219
    aero_power_W: 0.012002619676724294
    damping_power_W: 0.00022272872175513472
    input_power_W: 0.012225348398521773
    rotation_amplitude_deg: 57.6876850030202
    alpha_midstroke_deg: 35.48620209638744
    flip_phase_deg: -2.42034384161778
    flip_duration: 0.2305
    floquet_multipliers:
    - [-0.084969754545073, 0.4398065369444321]
    - [-0.084969754545073, -0.4398065369444321]
    - [2.7601918682382055e-05, 5.9226609220224424e-05]
    - [2.7601918682382055e-05, -5.9226609220224424e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.4636944256130243e-12}
  stable: true
  collocation_multipliers:
  - [-0.084969754545073, 0.4398065369444321]
  - [-0.084969754545073, -0.4398065369444321]
  - [2.7601918682382055e-05, 5.9226609220224424e-05]
  - [2.7601918682382055e-05, -5.9226609220224424e-05]
  arclength: 0.8791419500000001
  newton_iterations: 2
- parameter: 6.056445693433134
  frequency_hz: 6.05644569343
  initial_state: [0.8107092279062523, -0.4114544454396032, 6.105149630023278, 53.48619604775749]
  metrics:
    stroke_amplitude_deg: 47.249192527083096
    mean_lift_N: 0.007352914867230073
    mean_lift_gf: 0.7497886502760955
    mean_drag_N: 0.005966386085719854
    lift_to_drag: 1.232390053474545
    lift_coefficient: 1.7035217081353817
    aero_power_W: 0.01356632596965769
    damping_power_W: 0.00028236940029510526
    input_power_W: 0.013848695369963348
    rotation_amplitude_deg: 62.491720598080704
    alpha_midstroke_deg: 32.25392077233405
    flip_phase_deg: -4.3422546157135855
    flip_duration: 0.24125000000000002
    floquet_multipliers:
    - [-0.3646705270702941, 0.39459283969069037]
    - [-0.3646705270702941, -0.39459283969069037]
    - [5.262585168843683e-07, 5.150807854365077e-05]
    - [5.262585168843683e-07, -5.150807854365077e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.619840896767967e-13}
  stable: true
  collocation_multipliers:
  - [-0.3646705270702941, 0.39459283969069037]
  - [-0.3646705270702941, -0.39459283969069037]
  - [5.262585168843683e-07, 5.150807854365077e-05]
  - [5.262585168843683e-07, -5.150807854365077e-05]
  arclength: 1.1928845350000001
  newton_iterations: 2
- parameter: 6.14805196769711
  frequency_hz: 6.1480519677
  initial_state: [0.8256317485293706, -0.43769271624015477, 6.41147803110009, 54.29559481943013]
  metrics:
    stroke_amplitude_deg: 48.14175498915635
    mean_lift_N: 0.007716692258484321
    mean_lift_gf: 0.7868836206537727
    mean_drag_N: 0.006030732762258103
    lift_to_drag: 1.2795613008716606
    lift_coefficient: 1.6711862584808765
    aero_power_W: 0.014098497680655627
    damping_power_W: 0.0003045926205083737
    input_power_W: 0.014403090301219536
    rotation_amplitude_deg: 64.02158307776064
    alpha_midstroke_deg: 31.19138853943117
    flip_phase_deg: -4.937240727185955
    flip_duration: 0.24425
    floquet_multipliers:
    - [-0.44030115269365583, 0.3318886296808995]
    - [-0.44030115269365583, -0.3318886296808995]
    - [-2.0252295048297448e-05, 4.42329810554719e-05]
    - [-2.0252295048297448e-05, -4.42329810554719e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.8557662492917675e-12}
  stable: true
  collocation_multipliers:
  - [-0.44030115269365583, 0.3318886296808995]
  - [-0.44030115269365583, -0.3318886296808995]
  - [-2.0252295048297448e-05, 4.42329810554719e-05]
  - [-2.0252295048297448e-05, -4.42329810554719e-05]
  arclength: 1.294850875125
  newton_iterations: 2
- parameter: 6.206233114916205
  frequency_hz: 6.20623311492
  initial_state: [0.836587404109495, -0.45770800181280125, 6.701338297000318, 54.67173408657284]
  metrics:
    stroke_amplitude_deg: 48.81368030416474
    mean_lift_N: 0.007986662186280788
    mean_lift_gf: 0.8144128918928266
    mean_drag_N: 0.006121825581721499
    lift_to_drag: 1.304620995757753
    lift_coefficient: 1.6509678380224817
    aero_power_W: 0.01457895734205332
    damping_power_W: 0.00032198225756029217
    input_power_W: 0.014900939610301762
    rotation_amplitude_deg: 65.00412378548153
    alpha_midstroke_deg: 30.40948947222504
    flip_phase_deg: -5.323532138779645
    flip_duration: 0.24450000000000002
    floquet_multipliers:
    - [0.04230002938031932, 0.11147172424918078]
    - [0.04230002938031932, -0.11147172424918078]
    - [0.1126205717807617, 0.0]
    - [4.0027996799970404e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.172803084527811e-10}
  stable: true
  collocation_multipliers:
  - [0.04230002938031932, 0.11147172424918078]
  - [0.04230002938031932, -0.11147172424918078]
  - [0.1126205717807617, 0.0]
  - [4.0027996799970404e-07, 0.0]
  arclength: 1.36112899620625
  newton_iterations: 6
- parameter: 6.223442258172636
  frequency_hz: 6.22344225817
  initial_state: [0.842092198315373, -0.46966781681556413, 6.944902002098075, 54.54988559738433]
  metrics:
    stroke_amplitude_deg: 49.17651424008156
    mean_lift_N: 0.008129886458659112
    mean_lift_gf: 0.829017703156441
    mean_drag_N: 0.006248306727075088
    lift_to_drag: 1.3011343414737924
    lift_coefficient: 1.6467218170384283
    aero_power_W: 0.014975193859285413
    damping_power_W: 0.0003325504972710396
    input_power_W: 0.01530774834354486
    rotation_amplitude_deg: 65.14472395938932
    alpha_midstroke_deg: 29.62304456421272
    flip_phase_deg: -5.479576553838745
    flip_duration: 0.24100000000000002
    floquet_multipliers:
    - [-0.21608573653599145, 0.076081844663567]
    - [-0.21608573653599145, -0.076081844663567]
    - [0.007851250384127855, 0.0]
    - [1.3349108463269916e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6045557571490616e-07}
  stable: true
  collocation_multipliers:
  - [-0.21608573653599145, 0.076081844663567]
  - [-0.21608573653599145, -0.076081844663567]
  - [0.007851250384127855, 0.0]
  - [1.3349108463269916e-06, 0.0]
  arclength: 1.4274071172875
  newton_iterations: 7
- parameter: 6.229574215228884
  frequency_hz: 6.22957421523
  initial_state: [0.8437517778493265, -0.4728530425255483, 7.0033821365071525, 54.543424931381665]
  metrics:
    stroke_amplitude_deg: 49.28216644409303
    mean_lift_N: 0.008170530559425883
    mean_lift_gf: 0.8331622480078195
    mean_drag_N: 0.006276906285930825
    lift_to_drag: 1.3016811446969445
    lift_coefficient: 1.6446236049166658
    aero_power_W: 0.015074373232691077
    damping_power_W: 0.00033552738966193126
    input_power_W: 0.015409902612176882
    rotation_amplitude_deg: 65.17034612724918
    alpha_midstroke_deg: 29.373398495439435
    flip_phase_deg: -5.530104963444226
    flip_duration: 0.23975
    floquet_multipliers:
    - [-0.24697866796325954, 0.06178712814582852]
    - [-0.24697866796325954, -0.06178712814582852]
    - [0.004964502828317514, 0.0]
    - [1.6501240485554593e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2912631077454032e-07}
  stable: true
  collocation_multipliers:
  - [-0.24697866796325954, 0.06178712814582852]
  - [-0.24697866796325954, -0.06178712814582852]
  - [0.004964502828317514, 0.0]
  - [1.6501240485554593e-06, 0.0]
  arclength: 1.447290553611875
  newton_iterations: 4
- parameter: 6.238361893381899
  frequency_hz: 6.23836189338
  initial_state: [0.8460449875074579, -0.477125170808683, 7.079640602503637, 54.5426584816282]
  metrics:
    stroke_amplitude_deg: 49.42702658510755
    mean_lift_N: 0.008226006393670545
    mean_lift_gf: 0.8388192087685953
    mean_drag_N: 0.00631329889656591
    lift_to_drag: 1.3029648252746346
    lift_coefficient: 1.6414645719327827
    aero_power_W: 0.015205220033124188
    damping_power_W: 0.0003395710566299328
    input_power_W: 0.015544789139487581
    rotation_amplitude_deg: 65.20127531199873
    alpha_midstroke_deg: 29.049283819904723
    flip_phase_deg: -5.600948812540926
    flip_duration: 0.23850000000000002
    floquet_multipliers:
    - [-0.2946473084155441, 0.043921379073914434]
    - [-0.2946473084155441, -0.043921379073914434]
    - [0.002497629426928799, 0.0]
    - [2.2829779626383447e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.254611125216743e-07}
  stable: true
  collocation_multipliers:
  - [-0.2946473084155441, 0.043921379073914434]
  - [-0.2946473084155441, -0.043921379073914434]
  - [0.002497629426928799, 0.0]
  - [2.2829779626383447e-06, 0.0]
  arclength: 1.4731390208335624
  newton_iterations: 4
- parameter: 6.250935723697889
  frequency_hz: 6.2509357237
  initial_state: [0.8492195395069108, -0.48288229797040255, 7.179714410081769, 54.54970480363795]
  metrics:
    stroke_amplitude_deg: 49.626190573454195
    mean_lift_N: 0.008302053116933262
    mean_lift_gf: 0.8465738164340791
    mean_drag_N: 0.0063597027801517506
    lift_to_drag: 1.3054152692235037
    lift_coefficient: 1.6367642642475349
    aero_power_W: 0.015378925859223215
    damping_power_W: 0.00034507883773073896
    input_power_W: 0.01572397819260212
    rotation_amplitude_deg: 65.23990137379884
    alpha_midstroke_deg: 28.624126266435542
    flip_phase_deg: -5.700334816501705
    flip_duration: 0.23700000000000004
    floquet_multipliers:
    - [-0.3225100757944457, 0.03134130263552928]
    - [-0.3225100757944457, -0.03134130263552928]
    - [0.0014935224021000336, 0.0]
    - [3.0298306131657455e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.6856009025215848e-06}
  stable: true
  collocation_multipliers:
  - [-0.3225100757944457, 0.03134130263552928]
  - [-0.3225100757944457, -0.03134130263552928]
  - [0.0014935224021000336, 0.0]
  - [3.0298306131657455e-06, 0.0]
  arclength: 1.506742028221756
  newton_iterations: 4
- parameter: 6.269064232133688
  frequency_hz: 6.26906423213
  initial_state: [0.8536496961668518, -0.49075401854990713, 7.313383628477516, 54.56330513671738]
  metrics:
    stroke_amplitude_deg: 49.90265003486204
    mean_lift_N: 0.008407711680634505
    mean_lift_gf: 0.857347991478691
    mean_drag_N: 0.006419531201841373
    lift_to_drag: 1.309708048186267
    lift_coefficient: 1.6298127997272425
    aero_power_W: 0.0156133802262719
    damping_power_W: 0.00035263954571457604
    input_power_W: 0.01596599900056863
    rotation_amplitude_deg: 65.28658058627917
    alpha_midstroke_deg: 28.010993600903618
    flip_phase_deg: -5.841052822906368
    flip_duration: 0.23525
    floquet_multipliers:
    - [-0.3623326453019361, 0.01888287855459708]
    - [-0.3623326453019361, -0.01888287855459708]
    - [0.0006972057665296046, 0.0]
    - [4.797865245903346e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.3009782754846443e-06}
  stable: true
  collocation_multipliers:
  - [-0.3623326453019361, 0.01888287855459708]
  - [-0.3623326453019361, -0.01888287855459708]
  - [0.0006972057665296046, 0.0]
  - [4.797865245903346e-06, 0.0]
  arclength: 1.550425937826408
  newton_iterations: 4
- parameter: 6.295350932863487
  frequency_hz: 6.29535093286
  initial_state: [0.8598060527276109, -0.501812218808879, 7.499159125857077, 54.550588040080314]
  metrics:
    stroke_amplitude_deg: 50.287005546629494
    mean_lift_N: 0.008557013111232865
    mean_lift_gf: 0.8725725004188857
    mean_drag_N: 0.0064993820675730216
    lift_to_drag: 1.316588719091598
    lift_coefficient: 1.6198818089320755
    aero_power_W: 0.015941160518755406
    damping_power_W: 0.00036301484065041456
    input_power_W: 0.01630417194770449
    rotation_amplitude_deg: 65.34528109777301
    alpha_midstroke_deg: 27.183721751911417
    flip_phase_deg: -6.043454431867011
    flip_duration: 0.23299999999999998
    floquet_multipliers:
    - [-0.36884582402911453, 0.002306038770916747]
    - [-0.36884582402911453, -0.002306038770916747]
    - [0.00028367130564298904, 0.0]
    - [1.0302783998380009e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.092532721702967e-07}
  stable: true
  collocation_multipliers:
  - [-0.36884582402911453, 0.002306038770916747]
  - [-0.36884582402911453, -0.002306038770916747]
  - [0.00028367130564298904, 0.0]
  - [1.0302783998380009e-05, 0.0]
  arclength: 1.6072150203124556
  newton_iterations: 4
- parameter: 6.3132395078577925
  frequency_hz: 6.31323950786
  initial_state: [0.8636165339071036, -0.5096394355211635, 7.63302069633528, 54.44682667567232]
  metrics:
    stroke_amplitude_deg: 50.52999755148892
    mean_lift_N: 0.008658344811344445
    mean_lift_gf: 0.8829054581681252
    mean_drag_N: 0.0065552867103341505
    lift_to_drag: 1.32081862989988
    lift_coefficient: 1.6141517553097215
    aero_power_W: 0.016174885056088162
    damping_power_W: 0.0003694775522199234
    input_power_W: 0.016544325468049598
    rotation_amplitude_deg: 65.38022464321284
    alpha_midstroke_deg: 26.650440973752165
    flip_phase_deg: -6.186124607645775
    flip_duration: 0.23275
    floquet_multipliers:
    - [-0.3154755984405657, 0.03850618464351555]
    - [-0.3154755984405657, -0.03850618464351555]
    - [-2.4472826664502763e-05, 5.567859363388983e-05]
    - [-2.4472826664502763e-05, -5.567859363388983e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.244894091285952e-06}
  stable: true
  collocation_multipliers:
  - [-0.3154755984405657, 0.03850618464351555]
  - [-0.3154755984405657, -0.03850618464351555]
  - [-2.4472826664502763e-05, 5.567859363388983e-05]
  - [-2.4472826664502763e-05, -5.567859363388983e-05]
  arclength: 1.6441279239283864
  newton_iterations: 3
- parameter: 6.32615408533808
  frequency_hz: 6.32615408534
  initial_state: [0.8656346391312392, -0.5167078535594591, 7.757235960605971, 54.18163458290997]
  metrics:
    stroke_amplitude_deg: 50.672935576583136
    mean_lift_N: 0.008734253982021396
    mean_lift_gf: 0.8906460393734247
    mean_drag_N: 0.006606237721595147
    lift_to_drag: 1.3221222653659541
    lift_coefficient: 1.6125260050237837
    aero_power_W: 0.016381140401915843
    damping_power_W: 0.0003732509590643263
    input_power_W: 0.016754489532789192
    rotation_amplitude_deg: 65.40229775399456
    alpha_midstroke_deg: 26.29133598624135
    flip_phase_deg: -6.308119838305
    flip_duration: 0.234
    floquet_multipliers:
    - [-0.12589496370129372, 0.11667834357318758]
    - [-0.12589496370129372, -0.11667834357318758]
    - [0.004084204375975454, 0.0]
    - [2.9916935067663e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.859433009308945e-06}
  stable: true
  collocation_multipliers:
  - [-0.12589496370129372, 0.11667834357318758]
  - [-0.12589496370129372, -0.11667834357318758]
  - [0.004084204375975454, 0.0]
  - [2.9916935067663e-06, 0.0]
  arclength: 1.6681213112787414
  newton_iterations: 4
- parameter: 6.329307066151049
  frequency_hz: 6.32930706615
  initial_state: [0.8659310257699977, -0.519026830364723, 7.797626154836646, 54.06878190743906]
  metrics:
    stroke_amplitude_deg: 50.69986206902868
    mean_lift_N: 0.008754165451698452
    mean_lift_gf: 0.8926764442188161
    mean_drag_N: 0.006622593296663179
    lift_to_drag: 1.321863665719783
    lift_coefficient: 1.6128776877310904
    aero_power_W: 0.016444589828728935
    damping_power_W: 0.0003740185916969016
    input_power_W: 0.016818701106223063
    rotation_amplitude_deg: 65.40784796189283
    alpha_midstroke_deg: 26.201483051511815
    flip_phase_deg: -6.345333028148716
    flip_duration: 0.23525
    floquet_multipliers:
    - [-0.0731346762127664, 0.12637786238472812]
    - [-0.0731346762127664, -0.12637786238472812]
    - [0.012986888182533666, 0.0]
    - [1.286504829011762e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.510877245589967e-06}
  stable: true
  collocation_multipliers:
  - [-0.0731346762127664, 0.12637786238472812]
  - [-0.0731346762127664, -0.12637786238472812]
  - [0.012986888182533666, 0.0]
  - [1.286504829011762e-06, 0.0]
  arclength: 1.6759191621676068
  newton_iterations: 3
- parameter: 6.332917994326923
  frequency_hz: 6.33291799433
  initial_state: [0.8662133781696723, -0.5220113222331946, 7.848475942710144, 53.931485086878396]
  metrics:
    stroke_amplitude_deg: 50.72882495586857
    mean_lift_N: 0.008777786855212504
    mean_lift_gf: 0.8950851570324733
    mean_drag_N: 0.006642905081509411
    lift_to_drag: 1.321377732709979
    lift_coefficient: 1.6135419758167908
    aero_power_W: 0.016522487456728845
    damping_power_W: 0.00037491279430821537
    input_power_W: 0.016897513625402316
    rotation_amplitude_deg: 65.41405227631489
    alpha_midstroke_deg: 26.101850040681207
    flip_phase_deg: -6.39160320029225
    flip_duration: 0.23625000000000002
    floquet_multipliers:
    - [-0.060868512374779304, 0.1253712262496565]
    - [-0.060868512374779304, -0.1253712262496565]
    - [0.02177347871871923, 0.0]
    - [8.348397708582757e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.709529447323025e-06}
  stable: true
  collocation_multipliers:
  - [-0.060868512374779304, 0.1253712262496565]
  - [-0.060868512374779304, -0.1253712262496565]
  - [0.02177347871871923, 0.0]
  - [8.348397708582757e-07, 0.0]
  arclength: 1.6860563683231318
  newton_iterations: 4
- parameter: 6.3373926144038135
  frequency_hz: 6.3373926144
  initial_state: [0.8665948814261785, -0.5259282072809547, 7.913640370612386, 53.77912207288542]
  metrics:
    stroke_amplitude_deg: 50.76707983335445
    mean_lift_N: 0.008807828329842404
    mean_lift_gf: 0.8981485349066606
    mean_drag_N: 0.006668568988164914
    lift_to_drag: 1.3207973622937925
    lift_coefficient: 1.6143430171638729
    aero_power_W: 0.01662061605632721
    damping_power_W: 0.0003761759393989092
    input_power_W: 0.016996917559367872
    rotation_amplitude_deg: 65.42217769515834
    alpha_midstroke_deg: 25.98050802483279
    flip_phase_deg: -6.450540376185274
    flip_duration: 0.2375
    floquet_multipliers:
    - [-0.08946404398256408, 0.11447226494423365]
    - [-0.08946404398256408, -0.11447226494423365]
    - [0.020197819583785304, 0.0]
    - [8.197537925885858e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.3874360637711335e-06}
  stable: true
  collocation_multipliers:
  - [-0.08946404398256408, 0.11447226494423365]
  - [-0.08946404398256408, -0.11447226494423365]
  - [0.020197819583785304, 0.0]
  - [8.197537925885858e-07, 0.0]
  arclength: 1.6992347363253142
  newton_iterations: 6
- parameter: 6.341840299256582
  frequency_hz: 6.34184029926
  initial_state: [0.8670650704562171, -0.5298187026124662, 7.9773417584622175, 53.65800054963513]
  metrics:
    stroke_amplitude_deg: 50.80982687237062
    mean_lift_N: 0.008838047564430625
    mean_lift_gf: 0.901230039252
    mean_drag_N: 0.006693371233322325
    lift_to_drag: 1.3204179562656302
    lift_coefficient: 1.6148897301654002
    aero_power_W: 0.0167158701117662
    damping_power_W: 0.00037762396321238236
    input_power_W: 0.01709358081078563
    rotation_amplitude_deg: 65.43089217179048
    alpha_midstroke_deg: 25.83255196259104
    flip_phase_deg: -6.507787505791517
    flip_duration: 0.23875000000000002
    floquet_multipliers:
    - [-0.11779631854051259, 0.10015213110737492]
    - [-0.11779631854051259, -0.10015213110737492]
    - [0.015263434312574637, 0.0]
    - [9.485912495943582e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.074174218190179e-06}
  stable: true
  collocation_multipliers:
  - [-0.11779631854051259, 0.10015213110737492]
  - [-0.11779631854051259, -0.10015213110737492]
  - [0.015263434312574637, 0.0]
  - [9.485912495943582e-07, 0.0]
  arclength: 1.7124131043274966
  newton_iterations: 5
- parameter: 6.3477567090375695
  frequency_hz: 6.34775670904
  initial_state: [0.8678158801914352, -0.5348698200392559, 8.059407276218176, 53.53516591112126]
  metrics:
    stroke_amplitude_deg: 50.872855786765946
    mean_lift_N: 0.008878469108172983
    mean_lift_gf: 0.9053518896027678
    mean_drag_N: 0.006725027697433437
    lift_to_drag: 1.3202130173473325
    lift_coefficient: 1.6152430358012646
    aero_power_W: 0.016838357711601817
    damping_power_W: 0.00037977204436530105
    input_power_W: 0.017218078271252567
    rotation_amplitude_deg: 65.44254340185667
    alpha_midstroke_deg: 25.669678837402536
    flip_phase_deg: -6.580755443013832
    flip_duration: 0.23975
    floquet_multipliers:
    - [-0.15404648639103685, 0.07645007444004438]
    - [-0.15404648639103685, -0.07645007444004438]
    - [0.009638057964801668, 0.0]
    - [1.1818782598446285e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.990154519020524e-06}
  stable: true
  collocation_multipliers:
  - [-0.15404648639103685, 0.07645007444004438]
  - [-0.15404648639103685, -0.07645007444004438]
  - [0.009638057964801668, 0.0]
  - [1.1818782598446285e-06, 0.0]
  arclength: 1.729544982730334
  newton_iterations: 6
- parameter: 6.353679039744886
  frequency_hz: 6.35367903974
  initial_state: [0.8686746722043542, -0.539719639043998, 8.137875034310037, 53.44601615155084]
  metrics:
    stroke_amplitude_deg: 50.940862890019105
    mean_lift_N: 0.008918799104088774
    mean_lift_gf: 0.9094644046732344
    mean_drag_N: 0.006754910779482792
    lift_to_drag: 1.3203429912321751
    lift_coefficient: 1.6152353603345442
    aero_power_W: 0.016955440183686894
    damping_power_W: 0.0003820660242550092
    input_power_W: 0.01733739527087281
    rotation_amplitude_deg: 65.4528164710906
    alpha_midstroke_deg: 25.505173596961846
    flip_phase_deg: -6.649853772177913
    flip_duration: 0.24025000000000002
    floquet_multipliers:
    - [-0.1996384499142974, 0.04160286805086677]
    - [-0.1996384499142974, -0.04160286805086677]
    - [0.005279956605750027, 0.0]
    - [1.504243841773541e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.3987160332588646e-06}
  stable: true
  collocation_multipliers:
  - [-0.1996384499142974, 0.04160286805086677]
  - [-0.1996384499142974, -0.04160286805086677]
  - [0.005279956605750027, 0.0]
  - [1.504243841773541e-06, 0.0]
  arclength: 1.7466768611331713
  newton_iterations: 5
- parameter: 6.361684319334892
  frequency_hz: 6.36168431933
  initial_state: [0.8699542585221871, -0.545980338195985, 8.239238655775777, 53.36269321774701]
  metrics:
    stroke_amplitude_deg: 51.038071993326504
    mean_lift_N: 0.00897304764335068
    mean_lift_gf: 0.9149962161748079
    mean_drag_N: 0.0067929607705701864
    lift_to_drag: 1.3209332346250988
    lift_coefficient: 1.614803920572929
    aero_power_W: 0.017106813542060898
    damping_power_W: 0.0003853011711143768
    input_power_W: 0.017492061524306827
    rotation_amplitude_deg: 65.4686985861537
    alpha_midstroke_deg: 25.291180233611616
    flip_phase_deg: -6.737840261623252
    flip_duration: 0.24075000000000002
    floquet_multipliers:
    - [-0.21231844585704324, 0.02969717714984349]
    - [-0.21231844585704324, -0.02969717714984349]
    - [0.003662184830996556, 0.0]
    - [1.919664636076288e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.0407432751235532e-06}
  stable: true
  collocation_multipliers:
  - [-0.21231844585704324, 0.02969717714984349]
  - [-0.21231844585704324, -0.02969717714984349]
  - [0.003662184830996556, 0.0]
  - [1.919664636076288e-06, 0.0]
  arclength: 1.7689483030568598
  newton_iterations: 5
- parameter: 6.3726672778168005
  frequency_hz: 6.37266727782
  initial_state: [0.8718662685491161, -0.5541546074992078, 8.372650660222284, 53.29361809233858]
  metrics:
    stroke_amplitude_deg: 51.178566328998166
    mean_lift_N: 0.009047381597520426
    mean_lift_gf: 0.9225761699989727
    mean_drag_N: 0.0068423604101289
    lift_to_drag: 1.3222603100718553
    lift_coefficient: 1.6136775590300312
    aero_power_W: 0.017306557734504763
    damping_power_W: 0.0003899155756708365
    input_power_W: 0.01769660657310677
    rotation_amplitude_deg: 65.48818754430769
    alpha_midstroke_deg: 25.120921576230078
    flip_phase_deg: -6.850659995880465
    flip_duration: 0.24025000000000002
    floquet_multipliers:
    - [-0.269625798865196, 0.019887757231051812]
    - [-0.269625798865196, -0.019887757231051812]
    - [0.001405766839660016, 0.0]
    - [3.008733849044263e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.530422887617271e-06}
  stable: true
  collocation_multipliers:
  - [-0.269625798865196, 0.019887757231051812]
  - [-0.269625798865196, -0.019887757231051812]
  - [0.001405766839660016, 0.0]
  - [3.008733849044263e-06, 0.0]
  arclength: 1.7979011775576548
  newton_iterations: 6
- parameter: 6.383262049360844
  frequency_hz: 6.38326204936
  initial_state: [0.8738391961540218, -0.5617630300204882, 8.499009148655327, 53.25658515630879]
  metrics:
    stroke_amplitude_deg: 51.320630219687786
    mean_lift_N: 0.009119732933916939
    mean_lift_gf: 0.9299539530743871
    mean_drag_N: 0.006888868259714983
    lift_to_drag: 1.323836164388235
    lift_coefficient: 1.6122240019733896
    aero_power_W: 0.01749667506795798
    damping_power_W: 0.00039457178174137576
    input_power_W: 0.01789124041750393
    rotation_amplitude_deg: 65.50707334417385
    alpha_midstroke_deg: 25.059051413716396
    flip_phase_deg: -6.9531740411553535
    flip_duration: 0.23925
    floquet_multipliers:
    - [-0.23189010037169794, 0.007205693900695945]
    - [-0.23189010037169794, -0.007205693900695945]
    - [0.001713198334505482, 0.0]
    - [3.2376886359923e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.5951646028734725e-07}
  stable: true
  collocation_multipliers:
  - [-0.23189010037169794, 0.007205693900695945]
  - [-0.23189010037169794, -0.007205693900695945]
  - [0.001713198334505482, 0.0]
  - [3.2376886359923e-06, 0.0]
  arclength: 1.8268540520584498
  newton_iterations: 4
- parameter: 6.39817744882136
  frequency_hz: 6.39817744882
  initial_state: [0.8767717589185468, -0.5719208111025206, 8.671053464118476, 53.24201864897591]
  metrics:
    stroke_amplitude_deg: 51.52764244354946
    mean_lift_N: 0.009221655902888046
    mean_lift_gf: 0.9403472034678556
    mean_drag_N: 0.006951327121306455
    lift_to_drag: 1.326603645888398
    lift_coefficient: 1.6096385976351855
    aero_power_W: 0.01775686597799144
    damping_power_W: 0.0004012554451372427
    input_power_W: 0.018157984684812507
    rotation_amplitude_deg: 65.53466324837913
    alpha_midstroke_deg: 25.01811059303338
    flip_phase_deg: -7.087323323346211
    flip_duration: 0.23700000000000004
    floquet_multipliers:
    - [-0.2889252215322352, 0.04502605360658355]
    - [-0.2889252215322352, -0.04502605360658355]
    - [0.0005830079555398566, 0.0]
    - [5.708054523238834e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.530478659958402e-06}
  stable: true
  collocation_multipliers:
  - [-0.2889252215322352, 0.04502605360658355]
  - [-0.2889252215322352, -0.04502605360658355]
  - [0.0005830079555398566, 0.0]
  - [5.708054523238834e-06, 0.0]
  arclength: 1.8644927889094833
  newton_iterations: 5
- parameter: 6.406726125157878
  frequency_hz: 6.40672612516
  initial_state: [0.8785117179330109, -0.5773898494540565, 8.765060196351675, 53.250951532690955]
  metrics:
    stroke_amplitude_deg: 51.648336903487944
    mean_lift_N: 0.009279500357222222
    mean_lift_gf: 0.9462456962593976
    mean_drag_N: 0.006984697755336233
    lift_to_drag: 1.3285471586988549
    lift_coefficient: 1.6078745548094162
    aero_power_W: 0.01789945671581583
    damping_power_W: 0.00040504430533211096
    input_power_W: 0.018304760459649846
    rotation_amplitude_deg: 65.54832110748099
    alpha_midstroke_deg: 24.98782491163443
    flip_phase_deg: -7.158919377718183
    flip_duration: 0.23525
    floquet_multipliers:
    - [-0.2979657163074676, 0.05582149444611329]
    - [-0.2979657163074676, -0.05582149444611329]
    - [0.0004168721356959709, 0.0]
    - [7.1851267804448195e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4173280359246897e-05}
  stable: true
  collocation_multipliers:
  - [-0.2979657163074676, 0.05582149444611329]
  - [-0.2979657163074676, -0.05582149444611329]
  - [0.0004168721356959709, 0.0]
  - [7.1851267804448195e-06, 0.0]
  arclength: 1.8889579678626551
  newton_iterations: 4
- parameter: 6.418161713993409
  frequency_hz: 6.41816171399
  initial_state: [0.8809114419072296, -0.5846497629291086, 8.893038887875347, 53.26685831669546]
  metrics:
    stroke_amplitude_deg: 51.81446181124209
    mean_lift_N: 0.009358312354167937
    mean_lift_gf: 0.9542822833656689
    mean_drag_N: 0.007030458525695793
    lift_to_drag: 1.3311098159478525
    lift_coefficient: 1.605413141305217
    aero_power_W: 0.018094920441744617
    damping_power_W: 0.00041031776905168073
    input_power_W: 0.01850518551687574
    rotation_amplitude_deg: 65.56789252366482
    alpha_midstroke_deg: 24.9852068945086
    flip_phase_deg: -7.251671539708437
    flip_duration: 0.23275
    floquet_multipliers:
    - [-0.273672399444707, 0.03679625396150906]
    - [-0.273672399444707, -0.03679625396150906]
    - [0.0004702401822461872, 0.0]
    - [7.376668436461122e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.8475218748386717e-06}
  stable: true
  collocation_multipliers:
  - [-0.273672399444707, 0.03679625396150906]
  - [-0.273672399444707, -0.03679625396150906]
  - [0.0004702401822461872, 0.0]
  - [7.376668436461122e-06, 0.0]
  arclength: 1.9207627005017784
  newton_iterations: 4
- parameter: 6.434342672945609
  frequency_hz: 6.43434267295
  initial_state: [0.884404547151401, -0.5943286296661113, 9.067428914995796, 53.309756047475105]
  metrics:
    stroke_amplitude_deg: 52.05313571161892
    mean_lift_N: 0.009469232957985841
    mean_lift_gf: 0.9655930371723107
    mean_drag_N: 0.007091593390453412
    lift_to_drag: 1.335275788757597
    lift_coefficient: 1.6014935942775022
    aero_power_W: 0.018362518909874385
    damping_power_W: 0.0004177048768611553
    input_power_W: 0.018780407728762695
    rotation_amplitude_deg: 65.5936512713754
    alpha_midstroke_deg: 24.961524165636412
    flip_phase_deg: -7.374147987650964
    flip_duration: 0.22850000000000004
    floquet_multipliers:
    - [-0.3265649856120111, 0.09383529028034512]
    - [-0.3265649856120111, -0.09383529028034512]
    - [0.00010736577784937958, 0.0]
    - [2.0051204344135998e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.794357492702113e-06}
  stable: true
  collocation_multipliers:
  - [-0.3265649856120111, 0.09383529028034512]
  - [-0.3265649856120111, -0.09383529028034512]
  - [0.00010736577784937958, 0.0]
  - [2.0051204344135998e-05, 0.0]
  arclength: 1.9621088529326387
  newton_iterations: 4
- parameter: 6.457616791603655
  frequency_hz: 6.4576167916
  initial_state: [0.8896282421726311, -0.6076368993611448, 9.317383811581195, 53.38261672867306]
  metrics:
    stroke_amplitude_deg: 52.40738804622592
    mean_lift_N: 0.009630886419200436
    mean_lift_gf: 0.9820771027007629
    mean_drag_N: 0.007178730175078295
    lift_to_drag: 1.3415863508333348
    lift_coefficient: 1.5953253369519909
    aero_power_W: 0.018750080324661834
    damping_power_W: 0.00042858900010451465
    input_power_W: 0.01917817963287074
    rotation_amplitude_deg: 65.6315300646666
    alpha_midstroke_deg: 24.947078973266258
    flip_phase_deg: -7.53824649626785
    flip_duration: 0.2225
    floquet_multipliers:
    - [-0.2980811429365403, 0.07045002296539589]
    - [-0.2980811429365403, -0.07045002296539589]
    - [0.00013266723399540562, 0.0]
    - [1.84876984331587e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.553380482323054e-05}
  stable: true
  collocation_multipliers:
  - [-0.2980811429365403, 0.07045002296539589]
  - [-0.2980811429365403, -0.07045002296539589]
  - [0.00013266723399540562, 0.0]
  - [1.84876984331587e-05, 0.0]
  arclength: 2.015858851092757
  newton_iterations: 5
- parameter: 6.470470186130089
  frequency_hz: 6.47047018613
  initial_state: [0.89257251007359, -0.6144001064227183, 9.447868839888223, 53.43500779959314]
  metrics:
    stroke_amplitude_deg: 52.60421908384651
    mean_lift_N: 0.00971895241010112
    mean_lift_gf: 0.9910573345741022
    mean_drag_N: 0.007222672860218937
    lift_to_drag: 1.3456171417691087
    lift_coefficient: 1.5915459806543637
    aero_power_W: 0.0189532812566008
    damping_power_W: 0.00043438665899321453
    input_power_W: 0.01938804334290867
    rotation_amplitude_deg: 65.64954843350323
    alpha_midstroke_deg: 24.955996101806903
    flip_phase_deg: -7.621720803526038
    flip_duration: 0.21950000000000003
    floquet_multipliers:
    - [-0.3195487043432431, 0.09622840011808528]
    - [-0.3195487043432431, -0.09622840011808528]
    - [3.8191709925489496e-05, 2.2894912920988027e-05]
    - [3.8191709925489496e-05, -2.2894912920988027e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.936385781781793e-05}
  stable: true
  collocation_multipliers:
  - [-0.3195487043432431, 0.09622840011808528]
  - [-0.3195487043432431, -0.09622840011808528]
  - [3.8191709925489496e-05, 2.2894912920988027e-05]
  - [3.8191709925489496e-05, -2.2894912920988027e-05]
  arclength: 2.050796349896834
  newton_iterations: 4
- parameter: 6.488159673264003
  frequency_hz: 6.48815967326
  initial_state: [0.8967229470696315, -0.6235528604489782, 9.630810820533059, 53.49963981163086]
  metrics:
    stroke_amplitude_deg: 52.88160297339231
    mean_lift_N: 0.009842322068321845
    mean_lift_gf: 1.0036375386418241
    mean_drag_N: 0.007284676281842565
    lift_to_drag: 1.3510994432044077
    lift_coefficient: 1.5861996962252811
    aero_power_W: 0.01924078448778463
    damping_power_W: 0.00044259990186569433
    input_power_W: 0.019683728505086207
    rotation_amplitude_deg: 65.67654291061015
    alpha_midstroke_deg: 24.95110070516178
    flip_phase_deg: -7.7323541230507855
    flip_duration: 0.21575
    floquet_multipliers:
    - [-0.3090481538376645, 0.08901087937366238]
    - [-0.3090481538376645, -0.08901087937366238]
    - [3.106723724474219e-05, 3.2131626262223e-05]
    - [3.106723724474219e-05, -3.2131626262223e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.748222831839304e-05}
  stable: true
  collocation_multipliers:
  - [-0.3090481538376645, 0.08901087937366238]
  - [-0.3090481538376645, -0.08901087937366238]
  - [3.106723724474219e-05, 3.2131626262223e-05]
  - [3.106723724474219e-05, -3.2131626262223e-05]
  arclength: 2.096215098342134
  newton_iterations: 4
- parameter: 6.513728787799367
  frequency_hz: 6.5137287878
  initial_state: [0.9028788986340422, -0.6361293773592089, 9.893449938339385, 53.58472012506322]
  metrics:
    stroke_amplitude_deg: 53.29088504960604
    mean_lift_N: 0.010022203928488165
    mean_lift_gf: 1.0219803835650467
    mean_drag_N: 0.007372875695638103
    lift_to_drag: 1.3593344499782416
    lift_coefficient: 1.5780130728085595
    aero_power_W: 0.01965774311021169
    damping_power_W: 0.0004545253880854113
    input_power_W: 0.020112265339097796
    rotation_amplitude_deg: 65.71382086081262
    alpha_midstroke_deg: 24.927339578867848
    flip_phase_deg: -7.882578953525124
    flip_duration: 0.21075
    floquet_multipliers:
    - [-0.32015527954227285, 0.1084634849963959]
    - [-0.32015527954227285, -0.1084634849963959]
    - [1.2553066144929328e-05, 3.890074354224949e-05]
    - [1.2553066144929328e-05, -3.890074354224949e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.5707824311103038e-07}
  stable: true
  collocation_multipliers:
  - [-0.32015527954227285, 0.1084634849963959]
  - [-0.32015527954227285, -0.1084634849963959]
  - [1.2553066144929328e-05, 3.890074354224949e-05]
  - [1.2553066144929328e-05, -3.890074354224949e-05]
  arclength: 2.155259471321024
  newton_iterations: 5
- parameter: 6.5281370261358465
  frequency_hz: 6.52813702614
  initial_state: [0.9064079383201966, -0.6427734416524404, 10.037517871731346, 53.62952770036122]
  metrics:
    stroke_amplitude_deg: 53.52376552187378
    mean_lift_N: 0.010123382478421667
    mean_lift_gf: 1.0322977243423255
    mean_drag_N: 0.0074202834482620245
    lift_to_drag: 1.364285144766641
    lift_coefficient: 1.573136379108659
    aero_power_W: 0.01988830345219276
    damping_power_W: 0.00046112190906083723
    input_power_W: 0.020349845555989732
    rotation_amplitude_deg: 65.73426818803556
    alpha_midstroke_deg: 24.920556081890606
    flip_phase_deg: -7.962149679683619
    flip_duration: 0.208
    floquet_multipliers:
    - [-0.33832314931420315, 0.13763353916454144]
    - [-0.33832314931420315, -0.13763353916454144]
    - [-1.8079941418523338e-06, 3.68013103976773e-05]
    - [-1.8079941418523338e-06, -3.68013103976773e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0648546691912896e-05}
  stable: true
  collocation_multipliers:
  - [-0.33832314931420315, 0.13763353916454144]
  - [-0.33832314931420315, -0.13763353916454144]
  - [-1.8079941418523338e-06, 3.68013103976773e-05]
  - [-1.8079941418523338e-06, -3.68013103976773e-05]
  arclength: 2.1936383137573023
  newton_iterations: 4
- parameter: 6.548113017753485
  frequency_hz: 6.54811301775
  initial_state: [0.9113790719500288, -0.6517391419333917, 10.239697832410393, 53.67249583573075]
  metrics:
    stroke_amplitude_deg: 53.85180154067047
    mean_lift_N: 0.010265474127959086
    mean_lift_gf: 1.046787040218534
    mean_drag_N: 0.007487053087563051
    lift_to_drag: 1.3710967463301877
    lift_coefficient: 1.56624168213624
    aero_power_W: 0.020215020657599832
    damping_power_W: 0.0004703698057254753
    input_power_W: 0.02068559243796053
    rotation_amplitude_deg: 65.7593007634593
    alpha_midstroke_deg: 24.900872521704937
    flip_phase_deg: -8.068536442364211
    flip_duration: 0.20500000000000002
    floquet_multipliers:
    - [-0.36812498188964937, 0.19825850374601356]
    - [-0.36812498188964937, -0.19825850374601356]
    - [-1.7083162811981045e-05, 2.591667043183409e-05]
    - [-1.7083162811981045e-05, -2.591667043183409e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.764024686727919e-06}
  stable: true
  collocation_multipliers:
  - [-0.36812498188964937, 0.19825850374601356]
  - [-0.36812498188964937, -0.19825850374601356]
  - [-1.7083162811981045e-05, 2.591667043183409e-05]
  - [-1.7083162811981045e-05, -2.591667043183409e-05]
  arclength: 2.2435308089244645
  newton_iterations: 4
- parameter: 6.577279741257232
  frequency_hz: 6.57727974126
  initial_state: [0.9187145124939307, -0.6639346190254173, 10.53167406558817, 53.688944732148215]
  metrics:
    stroke_amplitude_deg: 54.33441339251748
    mean_lift_N: 0.010473970607638144
    mean_lift_gf: 1.0680477642862898
    mean_drag_N: 0.007582824609591511
    lift_to_drag: 1.3812755993841166
    lift_coefficient: 1.5558987424909672
    aero_power_W: 0.02069396148075983
    damping_power_W: 0.0004836264078883184
    input_power_W: 0.021177631797735387
    rotation_amplitude_deg: 65.80020914620737
    alpha_midstroke_deg: 24.91203334810442
    flip_phase_deg: -8.214203547133241
    flip_duration: 0.20125000000000004
    floquet_multipliers:
    - [-0.3583063848127584, 0.18759762454472348]
    - [-0.3583063848127584, -0.18759762454472348]
    - [-1.957088139947131e-05, 2.3489374333159666e-05]
    - [-1.957088139947131e-05, -2.3489374333159666e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0733709820067224e-06}
  stable: true
  collocation_multipliers:
  - [-0.3583063848127584, 0.18759762454472348]
  - [-0.3583063848127584, -0.18759762454472348]
  - [-1.957088139947131e-05, 2.3489374333159666e-05]
  - [-1.957088139947131e-05, -2.3489374333159666e-05]
  arclength: 2.3083910526417752
  newton_iterations: 5
- parameter: 6.594241945283612
  frequency_hz: 6.59424194528
  initial_state: [0.9229452660092813, -0.6704169228053681, 10.700285530267307, 53.645762190994624]
  metrics:
    stroke_amplitude_deg: 54.61313908543919
    mean_lift_N: 0.010595725628118453
    mean_lift_gf: 1.080463321125813
    mean_drag_N: 0.007638616398756439
    lift_to_drag: 1.387126290285166
    lift_coefficient: 1.5499555381645838
    aero_power_W: 0.020976498896020917
    damping_power_W: 0.0004910138052656322
    input_power_W: 0.0214676485555785
    rotation_amplitude_deg: 65.82091863220457
    alpha_midstroke_deg: 28.079647617305525
    flip_phase_deg: -8.292928118039791
    flip_duration: 0.19949999999999998
    floquet_multipliers:
    - [-0.34664836549514333, 0.1633544286545376]
    - [-0.34664836549514333, -0.1633544286545376]
    - [-2.2490086869181868e-05, 2.188518587629406e-05]
    - [-2.2490086869181868e-05, -2.188518587629406e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.328326625900734e-06}
  stable: true
  collocation_multipliers:
  - [-0.34664836549514333, 0.1633544286545376]
  - [-0.34664836549514333, -0.1633544286545376]
  - [-2.2490086869181868e-05, 2.188518587629406e-05]
  - [-2.2490086869181868e-05, -2.188518587629406e-05]
  arclength: 2.350550211058027
  newton_iterations: 4
- parameter: 6.62146006499705
  frequency_hz: 6.621460065
  initial_state: [0.9289201893007308, -0.6786366339601645, 10.972287688437676, 53.24660005407056]
  metrics:
    stroke_amplitude_deg: 55.018215244741825
    mean_lift_N: 0.010791056047434518
    mean_lift_gf: 1.1003814806722498
    mean_drag_N: 0.007735882255569752
    lift_to_drag: 1.394935405029604
    lift_coefficient: 1.542609476844003
    aero_power_W: 0.021460474994061018
    damping_power_W: 0.0005007924832334668
    input_power_W: 0.021960871330093737
    rotation_amplitude_deg: 65.85299746228016
    alpha_midstroke_deg: 28.258826269036682
    flip_phase_deg: -8.401090453535796
    flip_duration: 0.19875
    floquet_multipliers:
    - [-0.2989082120544063, 0.06312893529341664]
    - [-0.2989082120544063, -0.06312893529341664]
    - [-1.0396778991162767e-05, 3.628432909702907e-05]
    - [-1.0396778991162767e-05, -3.628432909702907e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.8038774272347628e-05}
  stable: true
  collocation_multipliers:
  - [-0.2989082120544063, 0.06312893529341664]
  - [-0.2989082120544063, -0.06312893529341664]
  - [-1.0396778991162767e-05, 3.628432909702907e-05]
  - [-1.0396778991162767e-05, -3.628432909702907e-05]
  arclength: 2.4053571169991548
  newton_iterations: 5
- parameter: 6.62971275923043
  frequency_hz: 6.62971275923
  initial_state: [0.9299173163935129, -0.6797966005908954, 11.054017061627912, 52.85318298194829]
  metrics:
    stroke_amplitude_deg: 55.09790037298831
    mean_lift_N: 0.010847893095004836
    mean_lift_gf: 1.1061772465627748
    mean_drag_N: 0.007770477729983215
    lift_to_drag: 1.3960394034908674
    lift_coefficient: 1.5424050697022824
    aero_power_W: 0.021624477719905562
    damping_power_W: 0.0005018336403967438
    input_power_W: 0.022126863215088693
    rotation_amplitude_deg: 65.85940936677932
    alpha_midstroke_deg: 28.282505221614514
    flip_phase_deg: -8.428391507347525
    flip_duration: 0.20012500000000003
    floquet_multipliers:
    - [-0.18677375991166098, 0.033012797650548945]
    - [-0.18677375991166098, -0.033012797650548945]
    - [0.0008715231976153705, 0.0]
    - [4.140732866831702e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.4940488899100398e-05}
  stable: true
  collocation_multipliers:
  - [-0.18677375991166098, 0.033012797650548945]
  - [-0.18677375991166098, -0.033012797650548945]
  - [0.0008715231976153705, 0.0]
  - [4.140732866831702e-06, 0.0]
  arclength: 2.423169361430021
  newton_iterations: 4
- parameter: 6.633607797622756
  frequency_hz: 6.63360779762
  initial_state: [0.9301752631063982, -0.6804807536809525, 11.099275236696469, 52.59111706209613]
  metrics:
    stroke_amplitude_deg: 55.126438220746074
    mean_lift_N: 0.010875718645978229
    mean_lift_gf: 1.109014663109036
    mean_drag_N: 0.007790839413350042
    lift_to_drag: 1.3959623692592191
    lift_coefficient: 1.5429472791183236
    aero_power_W: 0.021716159805777666
    damping_power_W: 0.0005021233400396484
    input_power_W: 0.022218255094373224
    rotation_amplitude_deg: 65.86233523326395
    alpha_midstroke_deg: 28.297339970812875
    flip_phase_deg: -8.445393719819558
    flip_duration: 0.201
    floquet_multipliers:
    - [-0.15027681805932785, 0.014881377635228782]
    - [-0.15027681805932785, -0.014881377635228782]
    - [0.0023560306990083398, 0.0]
    - [2.387128229380802e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2625403737177319e-06}
  stable: true
  collocation_multipliers:
  - [-0.15027681805932785, 0.014881377635228782]
  - [-0.15027681805932785, -0.014881377635228782]
  - [0.0023560306990083398, 0.0]
  - [2.387128229380802e-06, 0.0]
  arclength: 2.4347473203100845
  newton_iterations: 4
- parameter: 6.6382362862083015
  frequency_hz: 6.63823628621
  initial_state: [0.9304216333482859, -0.6816139907018084, 11.15489003423084, 52.2682293268928]
  metrics:
    stroke_amplitude_deg: 55.15778968405051
    mean_lift_N: 0.010908632090130235
    mean_lift_gf: 1.1123709003717104
    mean_drag_N: 0.007815162015115637
    lift_to_drag: 1.3958292955451705
    lift_coefficient: 1.5437029815253507
    aero_power_W: 0.02182589820987051
    damping_power_W: 0.0005024147594791756
    input_power_W: 0.02232830830979876
    rotation_amplitude_deg: 65.86595074077744
    alpha_midstroke_deg: 28.309535005060887
    flip_phase_deg: -8.471688446800291
    flip_duration: 0.20225
    floquet_multipliers:
    - [-0.13792661195129202, 0.0354740482659585]
    - [-0.13792661195129202, -0.0354740482659585]
    - [0.0026390638777833435, 0.0]
    - [2.3736798204172106e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.0868356256500067e-07}
  stable: true
  collocation_multipliers:
  - [-0.13792661195129202, 0.0354740482659585]
  - [-0.13792661195129202, -0.0354740482659585]
  - [0.0026390638777833435, 0.0]
  - [2.3736798204172106e-06, 0.0]
  arclength: 2.4497986668541665
  newton_iterations: 5
- parameter: 6.641207158669427
  frequency_hz: 6.64120715867
  initial_state: [0.930603937933063, -0.6825836520024763, 11.19148438139169, 52.07407487675605]
  metrics:
    stroke_amplitude_deg: 55.1794876181776
    mean_lift_N: 0.010929870122141371
    mean_lift_gf: 1.1145365769290605
    mean_drag_N: 0.007830444031894255
    lift_to_drag: 1.3958174118380535
    lift_coefficient: 1.5441098412539755
    aero_power_W: 0.021895681135953336
    damping_power_W: 0.0005027172949157247
    input_power_W: 0.02239855440463187
    rotation_amplitude_deg: 65.86820753171557
    alpha_midstroke_deg: 28.318072278103035
    flip_phase_deg: -8.491827494343287
    flip_duration: 0.20325000000000001
    floquet_multipliers:
    - [-0.15615892809390147, 0.014114814262924123]
    - [-0.15615892809390147, -0.014114814262924123]
    - [0.0018142758577972384, 0.0]
    - [2.8301840912696784e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.96356380830559e-06}
  stable: true
  collocation_multipliers:
  - [-0.15615892809390147, 0.014114814262924123]
  - [-0.15615892809390147, -0.014114814262924123]
  - [0.0018142758577972384, 0.0]
  - [2.8301840912696784e-06, 0.0]
  arclength: 2.45958204210782
  newton_iterations: 4
- parameter: 6.645126001023308
  frequency_hz: 6.64512600102
  initial_state: [0.9309029870717241, -0.684211694652758, 11.243664139051333, 51.8351499353928]
  metrics:
    stroke_amplitude_deg: 55.21250488480435
    mean_lift_N: 0.010959077457862404
    mean_lift_gf: 1.117514896306323
    mean_drag_N: 0.007851697322644183
    lift_to_drag: 1.3957590324141227
    lift_coefficient: 1.5445615730740063
    aero_power_W: 0.02199201769108608
    damping_power_W: 0.0005034045862187909
    input_power_W: 0.022495155822356554
    rotation_amplitude_deg: 65.8717449925758
    alpha_midstroke_deg: 28.331155456479078
    flip_phase_deg: -8.52154604713129
    flip_duration: 0.20375000000000001
    floquet_multipliers:
    - [-0.1738033013506582, 0.0016564277354511067]
    - [-0.1738033013506582, -0.0016564277354511067]
    - [0.00104335828361631, 0.0]
    - [3.981730679763888e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.1844992336182438e-05}
  stable: true
  collocation_multipliers:
  - [-0.1738033013506582, 0.0016564277354511067]
  - [-0.1738033013506582, -0.0016564277354511067]
  - [0.00104335828361631, 0.0]
  - [3.981730679763888e-06, 0.0]
  arclength: 2.4723004299375693
  newton_iterations: 4
- parameter: 6.6505009532510275
  frequency_hz: 6.65050095325
  initial_state: [0.9314092053558221, -0.6867062726847619, 11.313235402483304, 51.55463384277292]
  metrics:
    stroke_amplitude_deg: 55.262254289251125
    mean_lift_N: 0.010998657063602651
    mean_lift_gf: 1.1215508928739837
    mean_drag_N: 0.007878391751670474
    lift_to_drag: 1.396053586859346
    lift_coefficient: 1.5448500036746724
    aero_power_W: 0.022116312954727886
    damping_power_W: 0.0005045079489527642
    input_power_W: 0.02262103545769589
    rotation_amplitude_deg: 65.87723870400156
    alpha_midstroke_deg: 28.344634227767838
    flip_phase_deg: -8.565167807930887
    flip_duration: 0.20475000000000002
    floquet_multipliers:
    - [-0.1974597050123283, 0.01313970327821583]
    - [-0.1974597050123283, -0.01313970327821583]
    - [0.0005893535045309912, 0.0]
    - [5.3476529769546165e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.48471238817556e-06}
  stable: true
  collocation_multipliers:
  - [-0.1974597050123283, 0.01313970327821583]
  - [-0.1974597050123283, -0.01313970327821583]
  - [0.0005893535045309912, 0.0]
  - [5.3476529769546165e-06, 0.0]
  arclength: 2.4888343341162433
  newton_iterations: 5
- parameter: 6.653996429048707
  frequency_hz: 6.65399642905
  initial_state: [0.9317987025341683, -0.6885127150169842, 11.359338750163626, 51.391950985277994]
  metrics:
    stroke_amplitude_deg: 55.29809359529531
    mean_lift_N: 0.01102483578000042
    mean_lift_gf: 1.1242203790285592
    mean_drag_N: 0.007895587170531624
    lift_to_drag: 1.3963288026440848
    lift_coefficient: 1.544896022106486
    aero_power_W: 0.022197002614391892
    damping_power_W: 0.0005054116416715503
    input_power_W: 0.022702789208577275
    rotation_amplitude_deg: 65.88071476024348
    alpha_midstroke_deg: 28.3510162549438
    flip_phase_deg: -8.595203348240931
    flip_duration: 0.20550000000000002
    floquet_multipliers:
    - [-0.21932211222740278, 0.0523148270730551]
    - [-0.21932211222740278, -0.0523148270730551]
    - [0.00035760038253675457, 0.0]
    - [6.7898463758400695e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6515702559164596e-05}
  stable: true
  collocation_multipliers:
  - [-0.21932211222740278, 0.0523148270730551]
  - [-0.21932211222740278, -0.0523148270730551]
  - [0.00035760038253675457, 0.0]
  - [6.7898463758400695e-06, 0.0]
  arclength: 2.4995813718323814
  newton_iterations: 4
- parameter: 6.658612236598152
  frequency_hz: 6.6586122366
  initial_state: [0.9323688703339842, -0.6911354050746978, 11.423880040913993, 51.19175520460712]
  metrics:
    stroke_amplitude_deg: 55.34961602596444
    mean_lift_N: 0.011060692603964585
    mean_lift_gf: 1.1278767575027746
    mean_drag_N: 0.007919562712770598
    lift_to_drag: 1.3966292085961762
    lift_coefficient: 1.5448923403185637
    aero_power_W: 0.022308351508897886
    damping_power_W: 0.0005068634518817218
    input_power_W: 0.022815063883352263
    rotation_amplitude_deg: 65.88783127729289
    alpha_midstroke_deg: 28.36239870412815
    flip_phase_deg: -8.636086028790054
    flip_duration: 0.20600000000000002
    floquet_multipliers:
    - [-0.22272005053591043, 0.060196463841103914]
    - [-0.22272005053591043, -0.060196463841103914]
    - [0.00022056405520515444, 0.0]
    - [1.0348912756202445e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.621827934278329e-06}
  stable: true
  collocation_multipliers:
  - [-0.22272005053591043, 0.060196463841103914]
  - [-0.22272005053591043, -0.060196463841103914]
  - [0.00022056405520515444, 0.0]
  - [1.0348912756202445e-05, 0.0]
  arclength: 2.513552520863361
  newton_iterations: 4
- parameter: 6.664792132210859
  frequency_hz: 6.66479213221
  initial_state: [0.9332095687883691, -0.6947609397174634, 11.508307807653077, 50.96066131527867]
  metrics:
    stroke_amplitude_deg: 55.422090354098295
    mean_lift_N: 0.011108354340465998
    mean_lift_gf: 1.1327369020476918
    mean_drag_N: 0.007949655746770761
    lift_to_drag: 1.397337783460414
    lift_coefficient: 1.5446257629678686
    aero_power_W: 0.022451178733246806
    damping_power_W: 0.0005089018421278105
    input_power_W: 0.022960122165790277
    rotation_amplitude_deg: 65.89236235110141
    alpha_midstroke_deg: 28.37259553209047
    flip_phase_deg: -8.691397856908067
    flip_duration: 0.20625
    floquet_multipliers:
    - [-0.23368115692533065, 0.06964509874711187]
    - [-0.23368115692533065, -0.06964509874711187]
    - [0.00012101132230366283, 0.0]
    - [1.6459139902784798e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8114196152907428e-06}
  stable: true
  collocation_multipliers:
  - [-0.23368115692533065, 0.06964509874711187]
  - [-0.23368115692533065, -0.06964509874711187]
  - [0.00012101132230366283, 0.0]
  - [1.6459139902784798e-05, 0.0]
  arclength: 2.531715014603635
  newton_iterations: 4
- parameter: 6.67303479391474
  frequency_hz: 6.67303479391
  initial_state: [0.9344473836834497, -0.6998658710286465, 11.62297816356502, 50.69393877958736]
  metrics:
    stroke_amplitude_deg: 55.525693951328584
    mean_lift_N: 0.011173112101946929
    mean_lift_gf: 1.1393403559775181
    mean_drag_N: 0.007989620906189536
    lift_to_drag: 1.3984533475538434
    lift_coefficient: 1.5440165768134995
    aero_power_W: 0.022642368164725382
    damping_power_W: 0.0005119710497235145
    input_power_W: 0.02315428464218048
    rotation_amplitude_deg: 65.9041659653555
    alpha_midstroke_deg: 28.38437617295657
    flip_phase_deg: -8.765873287785716
    flip_duration: 0.20650000000000002
    floquet_multipliers:
    - [-0.24992473347368632, 0.1170618832098369]
    - [-0.24992473347368632, -0.1170618832098369]
    - [1.60538086310799e-05, 3.580992625992045e-05]
    - [1.60538086310799e-05, -3.580992625992045e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.3568971903231905e-06}
  stable: true
  collocation_multipliers:
  - [-0.24992473347368632, 0.1170618832098369]
  - [-0.24992473347368632, -0.1170618832098369]
  - [1.60538086310799e-05, 3.580992625992045e-05]
  - [1.60538086310799e-05, -3.580992625992045e-05]
  arclength: 2.5553262564659907
  newton_iterations: 5
- parameter: 6.67821677012331
  frequency_hz: 6.67821677012
  initial_state: [0.9352893278271484, -0.7031977156520114, 11.695955134378224, 50.546803337061064]
  metrics:
    stroke_amplitude_deg: 55.594566749053605
    mean_lift_N: 0.011214424467183473
    mean_lift_gf: 1.1435530448403353
    mean_drag_N: 0.008014595984630958
    lift_to_drag: 1.3992501292253043
    lift_coefficient: 1.5434900616288405
    aero_power_W: 0.02276274456062852
    damping_power_W: 0.0005140660844054352
    input_power_W: 0.023276654915043424
    rotation_amplitude_deg: 65.90955022090907
    alpha_midstroke_deg: 28.386859154839186
    flip_phase_deg: -8.812965184660937
    flip_duration: 0.20675000000000002
    floquet_multipliers:
    - [-0.24536287844344445, 0.1025435986884069]
    - [-0.24536287844344445, -0.1025435986884069]
    - [8.681283660988906e-06, 3.9388490145436794e-05]
    - [8.681283660988906e-06, -3.9388490145436794e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.690393920456128e-06}
  stable: true
  collocation_multipliers:
  - [-0.24536287844344445, 0.1025435986884069]
  - [-0.24536287844344445, -0.1025435986884069]
  - [8.681283660988906e-06, 3.9388490145436794e-05]
  - [8.681283660988906e-06, -3.9388490145436794e-05]
  arclength: 2.570673563676522
  newton_iterations: 4
- parameter: 6.685061293816944
  frequency_hz: 6.68506129382
  initial_state: [0.9364532197799377, -0.7076303151174035, 11.791418499739, 50.37611072079932]
  metrics:
    stroke_amplitude_deg: 55.68803673733337
    mean_lift_N: 0.011269046535308018
    mean_lift_gf: 1.1491229456856336
    mean_drag_N: 0.008046526062930685
    lift_to_drag: 1.4004859298502832
    lift_coefficient: 1.5426419663411008
    aero_power_W: 0.022918737640527
    damping_power_W: 0.0005169080201257555
    input_power_W: 0.023435756698261617
    rotation_amplitude_deg: 65.9186197954606
    alpha_midstroke_deg: 28.387126086444905
    flip_phase_deg: -8.87437951043064
    flip_duration: 0.20675000000000002
    floquet_multipliers:
    - [-0.24668199423982803, 0.10331551380660653]
    - [-0.24668199423982803, -0.10331551380660653]
    - [-2.965580223381622e-06, 3.9708779239903886e-05]
    - [-2.965580223381622e-06, -3.9708779239903886e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.737957058110974e-06}
  stable: true
  collocation_multipliers:
  - [-0.24668199423982803, 0.10331551380660653]
  - [-0.24668199423982803, -0.10331551380660653]
  - [-2.965580223381622e-06, 3.9708779239903886e-05]
  - [-2.965580223381622e-06, -3.9708779239903886e-05]
  arclength: 2.590625063050213
  newton_iterations: 4
- parameter: 6.694126854019144
  frequency_hz: 6.69412685402
  initial_state: [0.9380825233482897, -0.7135828922853515, 11.918123619095994, 50.181965989527654]
  metrics:
    stroke_amplitude_deg: 55.81669234846552
    mean_lift_N: 0.011342085026959405
    mean_lift_gf: 1.1565707990964709
    mean_drag_N: 0.008088041291692879
    lift_to_drag: 1.4023277846774487
    lift_coefficient: 1.541307883992321
    aero_power_W: 0.023124250578209896
    damping_power_W: 0.0005208728199683594
    input_power_W: 0.023645584729742746
    rotation_amplitude_deg: 65.93070968654317
    alpha_midstroke_deg: 28.37694779063754
    flip_phase_deg: -8.954533517577568
    flip_duration: 0.20625
    floquet_multipliers:
    - [-0.25714780048887065, 0.14298837213080456]
    - [-0.25714780048887065, -0.14298837213080456]
    - [-2.2094926687918237e-05, 2.826389854967018e-05]
    - [-2.2094926687918237e-05, -2.826389854967018e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9510262476649442e-05}
  stable: true
  collocation_multipliers:
  - [-0.25714780048887065, 0.14298837213080456]
  - [-0.25714780048887065, -0.14298837213080456]
  - [-2.2094926687918237e-05, 2.826389854967018e-05]
  - [-2.2094926687918237e-05, -2.826389854967018e-05]
  arclength: 2.6165620122360105
  newton_iterations: 4
- parameter: 6.7063089396927715
  frequency_hz: 6.70630893969
  initial_state: [0.9403986550568963, -0.721779358144619, 12.093983756107647, 49.95377087047432]
  metrics:
    stroke_amplitude_deg: 55.99835752309612
    mean_lift_N: 0.011442945544861876
    mean_lift_gf: 1.1668557096319208
    mean_drag_N: 0.008145507366364301
    lift_to_drag: 1.4048167941157195
    lift_coefficient: 1.5393334684356699
    aero_power_W: 0.02340880671434183
    damping_power_W: 0.0005266466383918892
    input_power_W: 0.023935126337297625
    rotation_amplitude_deg: 65.94774942427281
    alpha_midstroke_deg: 28.359795858800062
    flip_phase_deg: -9.059862030696841
    flip_duration: 0.20525000000000002
    floquet_multipliers:
    - [-0.25950798523245794, 0.16029902518262662]
    - [-0.25950798523245794, -0.16029902518262662]
    - [-3.01242726940439e-05, 1.5401086256223695e-05]
    - [-3.01242726940439e-05, -1.5401086256223695e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.3662574054780767e-05}
  stable: true
  collocation_multipliers:
  - [-0.25950798523245794, 0.16029902518262662]
  - [-0.25950798523245794, -0.16029902518262662]
  - [-3.01242726940439e-05, 1.5401086256223695e-05]
  - [-3.01242726940439e-05, -1.5401086256223695e-05]
  arclength: 2.6502800461775475
  newton_iterations: 5
- parameter: 6.71373458717011
  frequency_hz: 6.71373458717
  initial_state: [0.9418842915661723, -0.7267509456179426, 12.19970612353905, 49.84219172234774]
  metrics:
    stroke_amplitude_deg: 56.1126333341786
    mean_lift_N: 0.01150454848748058
    mean_lift_gf: 1.173137461567465
    mean_drag_N: 0.008179055743754996
    lift_to_drag: 1.4065863894208959
    lift_coefficient: 1.5379156362365636
    aero_power_W: 0.02357849512340371
    damping_power_W: 0.0005302329349133527
    input_power_W: 0.024108592065112254
    rotation_amplitude_deg: 65.9562655372083
    alpha_midstroke_deg: 28.338216801618756
    flip_phase_deg: -9.122307958897078
    flip_duration: 0.20425000000000001
    floquet_multipliers:
    - [-0.2573705324534331, 0.1474224971945609]
    - [-0.2573705324534331, -0.1474224971945609]
    - [-3.099717384600668e-05, 1.5086531451254357e-05]
    - [-3.099717384600668e-05, -1.5086531451254357e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.640860504845612e-06}
  stable: true
  collocation_multipliers:
  - [-0.2573705324534331, 0.1474224971945609]
  - [-0.2573705324534331, -0.1474224971945609]
  - [-3.099717384600668e-05, 1.5086531451254357e-05]
  - [-3.099717384600668e-05, -1.5086531451254357e-05]
  arclength: 2.6721967682395467
  newton_iterations: 4
- parameter: 6.723594472137066
  frequency_hz: 6.72359447214
  initial_state: [0.9439142489914074, -0.733317973226271, 12.340345396625098, 49.713947511787424]
  metrics:
    stroke_amplitude_deg: 56.26763843616725
    mean_lift_N: 0.011587028567303623
    mean_lift_gf: 1.181548089031792
    mean_drag_N: 0.008223123278005898
    lift_to_drag: 1.4090787861949055
    lift_coefficient: 1.5359046304961819
    aero_power_W: 0.02380377667279025
    damping_power_W: 0.0005351028789802521
    input_power_W: 0.02433897380458845
    rotation_amplitude_deg: 65.97054729157063
    alpha_midstroke_deg: 28.296243700215538
    flip_phase_deg: -9.202710720713643
    flip_duration: 0.20275
    floquet_multipliers:
    - [-0.26089376806000386, 0.1742875210421801]
    - [-0.26089376806000386, -0.1742875210421801]
    - [-3.203476194046553e-05, 7.573634012868843e-08]
    - [-3.203476194046553e-05, -7.573634012868843e-08]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.8725058298121475e-06}
  stable: true
  collocation_multipliers:
  - [-0.26089376806000386, 0.1742875210421801]
  - [-0.26089376806000386, -0.1742875210421801]
  - [-3.203476194046553e-05, 7.573634012868843e-08]
  - [-3.203476194046553e-05, -7.573634012868843e-08]
  arclength: 2.7006885069201454
  newton_iterations: 4
- parameter: 6.736730871393979
  frequency_hz: 6.73673087139
  initial_state: [0.9467367801547067, -0.7420403936418014, 12.529277131982807, 49.574474565527666]
  metrics:
    stroke_amplitude_deg: 56.481134606823254
    mean_lift_N: 0.011698502862653932
    mean_lift_gf: 1.192915303661692
    mean_drag_N: 0.00828170924285791
    lift_to_drag: 1.4125710671070275
    lift_coefficient: 1.5329840504914847
    aero_power_W: 0.024106227001810462
    damping_power_W: 0.0005418429679839654
    input_power_W: 0.0246481198903001
    rotation_amplitude_deg: 65.98684633583167
    alpha_midstroke_deg: 28.22773915115817
    flip_phase_deg: -9.30591558751099
    flip_duration: 0.20075
    floquet_multipliers:
    - [-0.26317780648513867, 0.2213757913739201]
    - [-0.26317780648513867, -0.2213757913739201]
    - [-2.0643877104916358e-05, 1.9828088411379462e-05]
    - [-2.0643877104916358e-05, -1.9828088411379462e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0253271200789964e-06}
  stable: true
  collocation_multipliers:
  - [-0.26317780648513867, 0.2213757913739201]
  - [-0.26317780648513867, -0.2213757913739201]
  - [-2.0643877104916358e-05, 1.9828088411379462e-05]
  - [-2.0643877104916358e-05, -1.9828088411379462e-05]
  arclength: 2.737727767204924
  newton_iterations: 4
- parameter: 6.754695899017528
  frequency_hz: 6.75469589902
  initial_state: [0.9507646808323297, -0.7538292959457027, 12.79107194232374, 49.424311151991276]
  metrics:
    stroke_amplitude_deg: 56.783572946528274
    mean_lift_N: 0.011853802481393807
    mean_lift_gf: 1.2087514575715261
    mean_drag_N: 0.008361865462602841
    lift_to_drag: 1.4176026311841678
    lift_coefficient: 1.5286681700028888
    aero_power_W: 0.024525904575203622
    damping_power_W: 0.0005513996857089017
    input_power_W: 0.025076700692064073
    rotation_amplitude_deg: 66.01233008318503
    alpha_midstroke_deg: 28.11970436563436
    flip_phase_deg: -9.4393037099508
    flip_duration: 0.198
    floquet_multipliers:
    - [-0.26122750837227315, 0.20158881444209445]
    - [-0.26122750837227315, -0.20158881444209445]
    - [-1.9285582840159642e-05, 2.1503164847948426e-05]
    - [-1.9285582840159642e-05, -2.1503164847948426e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.4068909856296195e-05}
  stable: true
  collocation_multipliers:
  - [-0.26122750837227315, 0.20158881444209445]
  - [-0.26122750837227315, -0.20158881444209445]
  - [-1.9285582840159642e-05, 2.1503164847948426e-05]
  - [-1.9285582840159642e-05, -2.1503164847948426e-05]
  arclength: 2.7858788055751362
  newton_iterations: 6
- parameter: 6.77218387086684
  frequency_hz: 6.77218387087
  initial_state: [0.954865140592198, -0.7649011706797122, 13.042478653563279, 49.33283388386324]
  metrics:
    stroke_amplitude_deg: 57.086704764505406
    mean_lift_N: 0.012005932029249357
    mean_lift_gf: 1.2242643542136566
    mean_drag_N: 0.008436620689410142
    lift_to_drag: 1.423073582568374
    lift_coefficient: 1.523986148398325
    aero_power_W: 0.02492822745728948
    damping_power_W: 0.0005607682209764157
    input_power_W: 0.02548909184268902
    rotation_amplitude_deg: 66.03364078097876
    alpha_midstroke_deg: 27.955113929532224
    flip_phase_deg: -9.559662573174021
    flip_duration: 0.19475
    floquet_multipliers:
    - [-0.2571877485257734, 0.18014517937681734]
    - [-0.2571877485257734, -0.18014517937681734]
    - [-2.2788169605885122e-05, 1.8869570842657108e-05]
    - [-2.2788169605885122e-05, -1.8869570842657108e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.7727677281597923e-06}
  stable: true
  collocation_multipliers:
  - [-0.2571877485257734, 0.18014517937681734]
  - [-0.2571877485257734, -0.18014517937681734]
  - [-2.2788169605885122e-05, 1.8869570842657108e-05]
  - [-2.2788169605885122e-05, -1.8869570842657108e-05]
  arclength: 2.8340298439453484
  newton_iterations: 5
- parameter: 6.782674142443214
  frequency_hz: 6.78267414244
  initial_state: [0.9573956821230777, -0.7713566333630899, 13.193061750898666, 49.29464854145837]
  metrics:
    stroke_amplitude_deg: 57.27237341853154
    mean_lift_N: 0.01209801552067676
    mean_lift_gf: 1.2336542571292706
    mean_drag_N: 0.008480676317224071
    lift_to_drag: 1.4265390009174093
    lift_coefficient: 1.521018304641832
    aero_power_W: 0.025169697286493868
    damping_power_W: 0.0005664396628555107
    input_power_W: 0.02573682648919476
    rotation_amplitude_deg: 66.04667779216999
    alpha_midstroke_deg: 27.833865515924938
    flip_phase_deg: -9.627488950498961
    flip_duration: 0.19275000000000003
    floquet_multipliers:
    - [-0.2570927345342363, 0.1693174184600854]
    - [-0.2570927345342363, -0.1693174184600854]
    - [-2.5037953214246594e-05, 1.5660602028427092e-05]
    - [-2.5037953214246594e-05, -1.5660602028427092e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.67919529888101e-05}
  stable: true
  collocation_multipliers:
  - [-0.2570927345342363, 0.1693174184600854]
  - [-0.2570927345342363, -0.1693174184600854]
  - [-2.5037953214246594e-05, 1.5660602028427092e-05]
  - [-2.5037953214246594e-05, -1.5660602028427092e-05]
  arclength: 2.8653280188859864
  newton_iterations: 4
- parameter: 6.7966705310224755
  frequency_hz: 6.79667053102
  initial_state: [0.9608492203342779, -0.7797469090384392, 13.394245762664433, 49.257790970692014]
  metrics:
    stroke_amplitude_deg: 57.52448355787892
    mean_lift_N: 0.012221951710510505
    mean_lift_gf: 1.2462922313440885
    mean_drag_N: 0.008538965607658919
    lift_to_drag: 1.4313152519958832
    lift_coefficient: 1.5168940294740425
    aero_power_W: 0.02549350647765246
    damping_power_W: 0.0005740746437897481
    input_power_W: 0.0260689845082794
    rotation_amplitude_deg: 66.06669948706454
    alpha_midstroke_deg: 27.666038299119176
    flip_phase_deg: -9.713078259336603
    flip_duration: 0.19050000000000003
    floquet_multipliers:
    - [-0.2580706321076136, 0.2129671718551673]
    - [-0.2580706321076136, -0.2129671718551673]
    - [3.520250750625654e-06, 2.62893912697411e-05]
    - [3.520250750625654e-06, -2.62893912697411e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.383358284435354e-05}
  stable: true
  collocation_multipliers:
  - [-0.2580706321076136, 0.2129671718551673]
  - [-0.2580706321076136, -0.2129671718551673]
  - [3.520250750625654e-06, 2.62893912697411e-05]
  - [3.520250750625654e-06, -2.62893912697411e-05]
  arclength: 2.906015646308816
  newton_iterations: 4
- parameter: 6.815735543070722
  frequency_hz: 6.81573554307
  initial_state: [0.9656775857258412, -0.7907380479075001, 13.670079606137602, 49.22118962441226]
  metrics:
    stroke_amplitude_deg: 57.87539905539095
    mean_lift_N: 0.012393126823750917
    mean_lift_gf: 1.2637472351670465
    mean_drag_N: 0.008618491339637397
    lift_to_drag: 1.437969400369825
    lift_coefficient: 1.5110540736722526
    aero_power_W: 0.025940879798112937
    damping_power_W: 0.0005845912941414947
    input_power_W: 0.026527345048891
    rotation_amplitude_deg: 66.09288573174848
    alpha_midstroke_deg: 27.39690852463724
    flip_phase_deg: -9.820657959865871
    flip_duration: 0.18725000000000003
    floquet_multipliers:
    - [-0.2528411142716025, 0.29333435157714466]
    - [-0.2528411142716025, -0.29333435157714466]
    - [0.00018987705431097753, 0.0]
    - [2.5573283744531443e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.064244963505993e-05}
  stable: true
  collocation_multipliers:
  - [-0.2528411142716025, 0.29333435157714466]
  - [-0.2528411142716025, -0.29333435157714466]
  - [0.00018987705431097753, 0.0]
  - [2.5573283744531443e-06, 0.0]
  arclength: 2.9589095619584938
  newton_iterations: 6
- parameter: 6.8349428051629815
  frequency_hz: 6.83494280516
  initial_state: [0.9706135583932646, -0.8012577769004142, 13.953189157626957, 49.170529500736286]
  metrics:
    stroke_amplitude_deg: 58.23499906495975
    mean_lift_N: 0.012568971989664056
    mean_lift_gf: 1.2816784518325886
    mean_drag_N: 0.008701031790456722
    lift_to_drag: 1.4445381067851841
    lift_coefficient: 1.5051313942033013
    aero_power_W: 0.026407053513421996
    damping_power_W: 0.0005952991989591646
    input_power_W: 0.027002880042135018
    rotation_amplitude_deg: 66.11828420243985
    alpha_midstroke_deg: 27.098721625359364
    flip_phase_deg: -9.91862625758411
    flip_duration: 0.1845
    floquet_multipliers:
    - [-0.19613928340158276, 0.4328908847360021]
    - [-0.19613928340158276, -0.4328908847360021]
    - [0.0005997923735672308, 0.0]
    - [5.046009539716968e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.952864853802912e-05}
  stable: true
  collocation_multipliers:
  - [-0.19613928340158276, 0.4328908847360021]
  - [-0.19613928340158276, -0.4328908847360021]
  - [0.0005997923735672308, 0.0]
  - [5.046009539716968e-07, 0.0]
  arclength: 3.0118034776081717
  newton_iterations: 5
- parameter: 6.846869772078088
  frequency_hz: 6.84686977208
  initial_state: [0.9737047882741484, -0.8072927800471266, 14.128843613876555, 49.12847711390664]
  metrics:
    stroke_amplitude_deg: 58.459835215741705
    mean_lift_N: 0.012679279711261418
    mean_lift_gf: 1.2929267090455372
    mean_drag_N: 0.008752706013768066
    lift_to_drag: 1.4486125423745326
    lift_coefficient: 1.5014395267883964
    aero_power_W: 0.026700940677532682
    damping_power_W: 0.0006018473521182026
    input_power_W: 0.02730217450088361
    rotation_amplitude_deg: 66.13313441387052
    alpha_midstroke_deg: 26.88933677678083
    flip_phase_deg: -9.972467375025996
    flip_duration: 0.183
    floquet_multipliers:
    - [-0.1378861376986516, 0.49438099032114036]
    - [-0.1378861376986516, -0.49438099032114036]
    - [0.0008644941873347358, 0.0]
    - [2.7821022889290093e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.2471791294647098e-05}
  stable: true
  collocation_multipliers:
  - [-0.1378861376986516, 0.49438099032114036]
  - [-0.1378861376986516, -0.49438099032114036]
  - [0.0008644941873347358, 0.0]
  - [2.7821022889290093e-07, 0.0]
  arclength: 3.0461845227804623
  newton_iterations: 4
- parameter: 6.8634680066969915
  frequency_hz: 6.8634680067
  initial_state: [0.9778538770844412, -0.8144568063861515, 14.369330094535092, 49.00797295662056]
  metrics:
    stroke_amplitude_deg: 58.76366103207537
    mean_lift_N: 0.012832912697256942
    mean_lift_gf: 1.3085929137123218
    mean_drag_N: 0.008825559637310652
    lift_to_drag: 1.4540622039428448
    lift_coefficient: 1.4966935733924842
    aero_power_W: 0.02711517928033312
    damping_power_W: 0.0006102842370913813
    input_power_W: 0.027723275654995563
    rotation_amplitude_deg: 66.15310643860607
    alpha_midstroke_deg: 26.576497529989748
    flip_phase_deg: -10.033615663494729
    flip_duration: 0.18150000000000002
    floquet_multipliers:
    - [-0.2561506078546746, 0.2399494333674479]
    - [-0.2561506078546746, -0.2399494333674479]
    - [0.00031125922580655795, 0.0]
    - [1.6016431386086915e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.891789037363039e-05}
  stable: true
  collocation_multipliers:
  - [-0.2561506078546746, 0.2399494333674479]
  - [-0.2561506078546746, -0.2399494333674479]
  - [0.00031125922580655795, 0.0]
  - [1.6016431386086915e-06, 0.0]
  arclength: 3.0908798815044403
  newton_iterations: 4
- parameter: 6.890949147510924
  frequency_hz: 6.89094914751
  initial_state: [0.9819395638892431, -0.8146922922272255, 14.69965103608358, 47.85031830602829]
  metrics:
    stroke_amplitude_deg: 59.098744105037966
    mean_lift_N: 0.013069653090292354
    mean_lift_gf: 1.3327337154168195
    mean_drag_N: 0.00895674606525386
    lift_to_drag: 1.4591965648098257
    lift_coefficient: 1.4950717575528238
    aero_power_W: 0.027808617342128476
    damping_power_W: 0.0006151490683244834
    input_power_W: 0.02842473459571964
    rotation_amplitude_deg: 66.17065159062429
    alpha_midstroke_deg: 26.048224116976254
    flip_phase_deg: -10.046108351758791
    flip_duration: 0.184
    floquet_multipliers:
    - [-0.12526433370654333, 0.05337599571453473]
    - [-0.12526433370654333, -0.05337599571453473]
    - [0.0035093195935291975, 0.0]
    - [8.674608032150453e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.4061365231786334e-05}
  stable: true
  collocation_multipliers:
  - [-0.12526433370654333, 0.05337599571453473]
  - [-0.12526433370654333, -0.05337599571453473]
  - [0.0035093195935291975, 0.0]
  - [8.674608032150453e-07, 0.0]
  arclength: 3.148983847845612
  newton_iterations: 8
- parameter: 6.895927090425484
  frequency_hz: 6.89592709043
  initial_state: [0.9821985897087229, -0.8143427134741638, 14.758368792377627, 47.46100738568409]
  metrics:
    stroke_amplitude_deg: 59.134614336414685
    mean_lift_N: 0.013110494566415335
    mean_lift_gf: 1.3368983869532751
    mean_drag_N: 0.008983415090654367
    lift_to_drag: 1.459410973901724
    lift_coefficient: 1.495763000562029
    aero_power_W: 0.027943217288824217
    damping_power_W: 0.0006151303492486039
    input_power_W: 0.02856036290179622
    rotation_amplitude_deg: 66.17322931887938
    alpha_midstroke_deg: 25.975065839421433
    flip_phase_deg: -10.057075052647859
    flip_duration: 0.18500000000000003
    floquet_multipliers:
    - [-0.19994961739560585, 0.17740774103491785]
    - [-0.19994961739560585, -0.17740774103491785]
    - [0.001401739699549637, 0.0]
    - [5.607424774977799e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.056155870035923e-05}
  stable: true
  collocation_multipliers:
  - [-0.19994961739560585, 0.17740774103491785]
  - [-0.19994961739560585, -0.17740774103491785]
  - [0.001401739699549637, 0.0]
  - [5.607424774977799e-07, 0.0]
  arclength: 3.166415037747963
  newton_iterations: 4
- parameter: 6.902702126427844
  frequency_hz: 6.90270212643
  initial_state: [0.9827323383505866, -0.8153806253342275, 14.854390306986184, 46.972038740369086]
  metrics:
    stroke_amplitude_deg: 59.19896627226462
    mean_lift_N: 0.013170271828656205
    mean_lift_gf: 1.34299397130072
    mean_drag_N: 0.009022837900878797
    lift_to_drag: 1.4596595853033623
    lift_coefficient: 1.4963762214370577
    aero_power_W: 0.028144093089060115
    damping_power_W: 0.0006161976095860797
    input_power_W: 0.028761399548446382
    rotation_amplitude_deg: 66.1784282287327
    alpha_midstroke_deg: 25.854457984275633
    flip_phase_deg: -10.087257808445846
    flip_duration: 0.18625
    floquet_multipliers:
    - [-0.17516505661168183, 0.04434252791986323]
    - [-0.17516505661168183, -0.04434252791986323]
    - [-3.269447756898831e-05, 2.4394208738718155e-05]
    - [-3.269447756898831e-05, -2.4394208738718155e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.8553402045652977e-05}
  stable: true
  collocation_multipliers:
  - [-0.17516505661168183, 0.04434252791986323]
  - [-0.17516505661168183, -0.04434252791986323]
  - [-3.269447756898831e-05, 2.4394208738718155e-05]
  - [-3.269447756898831e-05, -2.4394208738718155e-05]
  arclength: 3.18907558462102
  newton_iterations: 6
- parameter: 6.9093257093109175
  frequency_hz: 6.90932570931
  initial_state: [0.9834224975455967, -0.8174478156122092, 14.957723568150262, 46.54307856930122]
  metrics:
    stroke_amplitude_deg: 59.27427895272528
    mean_lift_N: 0.013231423247342543
    mean_lift_gf: 1.349229680608826
    mean_drag_N: 0.009062423913144756
    lift_to_drag: 1.4600313750663094
    lift_coefficient: 1.4966327403909303
    aero_power_W: 0.02834890962287647
    damping_power_W: 0.0006180447255870903
    input_power_W: 0.028965891519986763
    rotation_amplitude_deg: 66.18553532178395
    alpha_midstroke_deg: 25.732363207914712
    flip_phase_deg: -10.126699119011032
    flip_duration: 0.18725000000000003
    floquet_multipliers:
    - [-0.1858391883580666, 0.11045031348903828]
    - [-0.1858391883580666, -0.11045031348903828]
    - [8.897947280813261e-05, 0.0]
    - [1.2860673847183926e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.669241376760474e-05}
  stable: true
  collocation_multipliers:
  - [-0.1858391883580666, 0.11045031348903828]
  - [-0.1858391883580666, -0.11045031348903828]
  - [8.897947280813261e-05, 0.0]
  - [1.2860673847183926e-05, 0.0]
  arclength: 3.2117361314940767
  newton_iterations: 4
- parameter: 6.9183041350397465
  frequency_hz: 6.91830413504
  initial_state: [0.9845083212475688, -0.8208078688666216, 15.088651901287927, 46.06097823351368]
  metrics:
    stroke_amplitude_deg: 59.380893212073815
    mean_lift_N: 0.013311088006211006
    mean_lift_gf: 1.3573532252309408
    mean_drag_N: 0.00910749817341849
    lift_to_drag: 1.4615526407747501
    lift_coefficient: 1.4963506401553728
    aero_power_W: 0.028597226414699584
    damping_power_W: 0.0006205083115242648
    input_power_W: 0.029218997834086914
    rotation_amplitude_deg: 66.19563870711721
    alpha_midstroke_deg: 25.56945379702007
    flip_phase_deg: -10.186366529204665
    flip_duration: 0.18775000000000003
    floquet_multipliers:
    - [-0.18266297643062884, 0.23339998188582242]
    - [-0.18266297643062884, -0.23339998188582242]
    - [0.0011278729677350317, 0.0]
    - [5.36466062026812e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.3228993350080055e-05}
  stable: true
  collocation_multipliers:
  - [-0.18266297643062884, 0.23339998188582242]
  - [-0.18266297643062884, -0.23339998188582242]
  - [0.0011278729677350317, 0.0]
  - [5.36466062026812e-07, 0.0]
  arclength: 3.2411948424290506
  newton_iterations: 5
- parameter: 6.924129902076917
  frequency_hz: 6.92412990208
  initial_state: [0.9853261582996393, -0.8237042308593098, 15.18837621381028, 45.75697280103016]
  metrics:
    stroke_amplitude_deg: 59.4616116072449
    mean_lift_N: 0.013367651320161059
    mean_lift_gf: 1.3631210780604037
    mean_drag_N: 0.009142377161869794
    lift_to_drag: 1.4621636236922777
    lift_coefficient: 1.4961113389603513
    aero_power_W: 0.028783062683381856
    damping_power_W: 0.0006229625884269798
    input_power_W: 0.029404815740527893
    rotation_amplitude_deg: 66.20095274579903
    alpha_midstroke_deg: 25.48504614831752
    flip_phase_deg: -10.229657079672213
    flip_duration: 0.188
    floquet_multipliers:
    - [-0.203396295502007, 0.11790460721959395]
    - [-0.203396295502007, -0.11790460721959395]
    - [0.00010793287535141448, 0.0]
    - [8.758484634446475e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.1133782017740393e-05}
  stable: true
  collocation_multipliers:
  - [-0.203396295502007, 0.11790460721959395]
  - [-0.203396295502007, -0.11790460721959395]
  - [0.00010793287535141448, 0.0]
  - [8.758484634446475e-06, 0.0]
  arclength: 3.2603430045367836
  newton_iterations: 4
- parameter: 6.9314977852709685
  frequency_hz: 6.93149778527
  initial_state: [0.9864437253772312, -0.8274403369055477, 15.303879141061152, 45.42235731377486]
  metrics:
    stroke_amplitude_deg: 59.564150943890816
    mean_lift_N: 0.013436037447579562
    mean_lift_gf: 1.370094522347546
    mean_drag_N: 0.009179866364073391
    lift_to_drag: 1.4636419436521704
    lift_coefficient: 1.4954079601397428
    aero_power_W: 0.02899342922494992
    damping_power_W: 0.0006258097683924399
    input_power_W: 0.029619313865465534
    rotation_amplitude_deg: 66.20854006731885
    alpha_midstroke_deg: 25.356305656929
    flip_phase_deg: -10.287169597267889
    flip_duration: 0.18825000000000003
    floquet_multipliers:
    - [-0.19131735265668584, 0.26456750313897504]
    - [-0.19131735265668584, -0.26456750313897504]
    - [0.0013540263514305244, 0.0]
    - [3.5547591978544526e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5278142334120367e-06}
  stable: true
  collocation_multipliers:
  - [-0.19131735265668584, 0.26456750313897504]
  - [-0.19131735265668584, -0.26456750313897504]
  - [0.0013540263514305244, 0.0]
  - [3.5547591978544526e-07, 0.0]
  arclength: 3.2852356152768367
  newton_iterations: 4
- parameter: 6.941627731072099
  frequency_hz: 6.94162773107
  initial_state: [0.9881019289476876, -0.8331052686110547, 15.469562404086533, 45.01269586033199]
  metrics:
    stroke_amplitude_deg: 59.71422716572384
    mean_lift_N: 0.013532478951079178
    mean_lift_gf: 1.3799288188197987
    mean_drag_N: 0.009232069615157676
    lift_to_drag: 1.4658120567961137
    lift_coefficient: 1.494210076042888
    aero_power_W: 0.029289636966747547
    damping_power_W: 0.0006302275934958784
    input_power_W: 0.02992093708783096
    rotation_amplitude_deg: 66.21993130834002
    alpha_midstroke_deg: 25.20040076653163
    flip_phase_deg: -10.367592712526674
    flip_duration: 0.188
    floquet_multipliers:
    - [-0.20327810387815037, 0.13198568126143437]
    - [-0.20327810387815037, -0.13198568126143437]
    - [2.178790684024885e-05, 1.933662544944428e-05]
    - [2.178790684024885e-05, -1.933662544944428e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.5845387608856876e-05}
  stable: true
  collocation_multipliers:
  - [-0.20327810387815037, 0.13198568126143437]
  - [-0.20327810387815037, -0.13198568126143437]
  - [2.178790684024885e-05, 1.933662544944428e-05]
  - [2.178790684024885e-05, -1.933662544944428e-05]
  arclength: 3.3175960092389056
  newton_iterations: 5
- parameter: 6.948171066250908
  frequency_hz: 6.94817106625
  initial_state: [0.9892395311626309, -0.8371029431459142, 15.585209344941415, 44.75895857120653]
  metrics:
    stroke_amplitude_deg: 59.81799897965221
    mean_lift_N: 0.013597917221184119
    mean_lift_gf: 1.3866016653173223
    mean_drag_N: 0.00926913924568746
    lift_to_drag: 1.4670097040036005
    lift_coefficient: 1.4934139282186054
    aero_power_W: 0.02949653169470042
    damping_power_W: 0.0006336193546069143
    input_power_W: 0.030128947351829534
    rotation_amplitude_deg: 66.22994311324814
    alpha_midstroke_deg: 25.1348516076517
    flip_phase_deg: -10.420142021853568
    flip_duration: 0.1875
    floquet_multipliers:
    - [-0.15509987025344638, 0.32611676405748413]
    - [-0.15509987025344638, -0.32611676405748413]
    - [0.0010003909607914942, 0.0]
    - [3.727594900339835e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.995152780301008e-05}
  stable: true
  collocation_multipliers:
  - [-0.15509987025344638, 0.32611676405748413]
  - [-0.15509987025344638, -0.32611676405748413]
  - [0.0010003909607914942, 0.0]
  - [3.727594900339835e-07, 0.0]
  arclength: 3.3386302653142503
  newton_iterations: 4
- parameter: 6.956436046479499
  frequency_hz: 6.95643604648
  initial_state: [0.9908142412874087, -0.8423002779428379, 15.721740555473627, 44.495337546801956]
  metrics:
    stroke_amplitude_deg: 59.95279507247292
    mean_lift_N: 0.013678005970508157
    mean_lift_gf: 1.3947684449336069
    mean_drag_N: 0.00930956239158133
    lift_to_drag: 1.469242634098164
    lift_coefficient: 1.4919109310306802
    aero_power_W: 0.029733842117196686
    damping_power_W: 0.0006376937290391944
    input_power_W: 0.030372649573243374
    rotation_amplitude_deg: 66.23855818715798
    alpha_midstroke_deg: 25.058294107868107
    flip_phase_deg: -10.48949471633799
    flip_duration: 0.187
    floquet_multipliers:
    - [-0.20431962445961788, 0.19952653596366257]
    - [-0.20431962445961788, -0.19952653596366257]
    - [0.0002204774032252893, 0.0]
    - [2.6542745970747255e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.666874715055822e-05}
  stable: true
  collocation_multipliers:
  - [-0.20431962445961788, 0.19952653596366257]
  - [-0.20431962445961788, -0.19952653596366257]
  - [0.0002204774032252893, 0.0]
  - [2.6542745970747255e-06, 0.0]
  arclength: 3.3659747982121986
  newton_iterations: 5
- parameter: 6.968130262521893
  frequency_hz: 6.96813026252
  initial_state: [0.9929981952081223, -0.8497574161566137, 15.931007796245357, 44.121536163834854]
  metrics:
    stroke_amplitude_deg: 60.14757891632937
    mean_lift_N: 0.013796629933558855
    mean_lift_gf: 1.406864722770656
    mean_drag_N: 0.009373462598687569
    lift_to_drag: 1.471881899383756
    lift_coefficient: 1.4901046284187225
    aero_power_W: 0.03010146794413401
    damping_power_W: 0.0006440236712849747
    input_power_W: 0.030744309003861638
    rotation_amplitude_deg: 66.25307817840073
    alpha_midstroke_deg: 25.082848191043038
    flip_phase_deg: -10.580531525617694
    flip_duration: 0.18575
    floquet_multipliers:
    - [-0.20449799829571697, 0.19727068594676508]
    - [-0.20449799829571697, -0.19727068594676508]
    - [0.0001327586056548353, 0.0]
    - [4.266476348493108e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.846603145964137e-05}
  stable: true
  collocation_multipliers:
  - [-0.20449799829571697, 0.19727068594676508]
  - [-0.20449799829571697, -0.19727068594676508]
  - [0.0001327586056548353, 0.0]
  - [4.266476348493108e-06, 0.0]
  arclength: 3.4015226909795313
  newton_iterations: 4
- parameter: 6.974871117284902
  frequency_hz: 6.97487111728
  initial_state: [0.9943854540573787, -0.8541394966453034, 16.043233853906496, 43.95933274282084]
  metrics:
    stroke_amplitude_deg: 60.26337536594824
    mean_lift_N: 0.013862948216042953
    mean_lift_gf: 1.4136273055572446
    mean_drag_N: 0.00940487218868876
    lift_to_drag: 1.4740177152769731
    lift_coefficient: 1.4886372842817697
    aero_power_W: 0.030293206805078667
    damping_power_W: 0.0006475489354701321
    input_power_W: 0.030942019199098773
    rotation_amplitude_deg: 66.26195337741115
    alpha_midstroke_deg: 25.02770289272191
    flip_phase_deg: -10.634365045294771
    flip_duration: 0.18500000000000003
    floquet_multipliers:
    - [-0.20025183552066667, 0.21808425371337964]
    - [-0.20025183552066667, -0.21808425371337964]
    - [0.00013003081656220137, 0.0]
    - [3.947407330582248e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.083309954159453e-05}
  stable: true
  collocation_multipliers:
  - [-0.20025183552066667, 0.21808425371337964]
  - [-0.20025183552066667, -0.21808425371337964]
  - [0.00013003081656220137, 0.0]
  - [3.947407330582248e-06, 0.0]
  arclength: 3.4246288212782976
  newton_iterations: 4
- parameter: 6.984712960916322
  frequency_hz: 6.98471296092
  initial_state: [0.9963794906687479, -0.8607060618051539, 16.224392230626798, 43.69291327298294]
  metrics:
    stroke_amplitude_deg: 60.43778412066521
    mean_lift_N: 0.01396564613220273
    mean_lift_gf: 1.424099578571962
    mean_drag_N: 0.009459110650133018
    lift_to_drag: 1.4764227472068252
    lift_coefficient: 1.4868234832583067
    aero_power_W: 0.03060973030775943
    damping_power_W: 0.0006533714210651639
    input_power_W: 0.03126158254010858
    rotation_amplitude_deg: 66.27750783155523
    alpha_midstroke_deg: 25.014401565735636
    flip_phase_deg: -10.709605883642398
    flip_duration: 0.18375000000000002
    floquet_multipliers:
    - [-0.18135872852292795, 0.2693195483977557]
    - [-0.18135872852292795, -0.2693195483977557]
    - [7.713918776044033e-05, 0.0]
    - [5.336841469807421e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.8596027218600536e-05}
  stable: true
  collocation_multipliers:
  - [-0.18135872852292795, 0.2693195483977557]
  - [-0.18135872852292795, -0.2693195483977557]
  - [7.713918776044033e-05, 0.0]
  - [5.336841469807421e-06, 0.0]
  arclength: 3.4546667906666935
  newton_iterations: 4
- parameter: 6.996571039813142
  frequency_hz: 6.99657103981
  initial_state: [0.9989997964499326, -0.8687022889330166, 16.43196517052543, 43.4626757201592]
  metrics:
    stroke_amplitude_deg: 60.655203920691534
    mean_lift_N: 0.01408710319113354
    mean_lift_gf: 1.436484751789198
    mean_drag_N: 0.009516672834520483
    lift_to_drag: 1.4802550677201407
    lift_coefficient: 1.4839785945329143
    aero_power_W: 0.03096377828598532
    damping_power_W: 0.0006602290329341996
    input_power_W: 0.031624854579395505
    rotation_amplitude_deg: 66.29209033904463
    alpha_midstroke_deg: 25.030328104924394
    flip_phase_deg: -10.79957569617617
    flip_duration: 0.18200000000000002
    floquet_multipliers:
    - [-0.2092988556981682, 0.22293396653733955]
    - [-0.2092988556981682, -0.22293396653733955]
    - [1.9047028989651854e-05, 9.12251530464919e-06]
    - [1.9047028989651854e-05, -9.12251530464919e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6790968282824048e-05}
  stable: true
  collocation_multipliers:
  - [-0.2092988556981682, 0.22293396653733955]
  - [-0.2092988556981682, -0.22293396653733955]
  - [1.9047028989651854e-05, 9.12251530464919e-06]
  - [1.9047028989651854e-05, -9.12251530464919e-06]
  arclength: 3.493716150871608
  newton_iterations: 5
- parameter: 7.013371087200157
  frequency_hz: 7.0133710872
  initial_state: [1.002716828242246, -0.8799215554242836, 16.739008593784387, 43.14263378767198]
  metrics:
    stroke_amplitude_deg: 60.96907624719896
    mean_lift_N: 0.014264297825824565
    mean_lift_gf: 1.454553575973912
    mean_drag_N: 0.00960329841369791
    lift_to_drag: 1.4853540118547517
    lift_coefficient: 1.4800967392121482
    aero_power_W: 0.03149269106232694
    damping_power_W: 0.0006703570698155428
    input_power_W: 0.032163445988707684
    rotation_amplitude_deg: 66.31183164460087
    alpha_midstroke_deg: 25.016019788760033
    flip_phase_deg: -10.918116896137008
    flip_duration: 0.1795
    floquet_multipliers:
    - [-0.19400624395679258, 0.2472112718094416]
    - [-0.19400624395679258, -0.2472112718094416]
    - [-2.593668637242667e-06, 1.9760973927727813e-05]
    - [-2.593668637242667e-06, -1.9760973927727813e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2369836408151653e-05}
  stable: true
  collocation_multipliers:
  - [-0.19400624395679258, 0.2472112718094416]
  - [-0.19400624395679258, -0.2472112718094416]
  - [-2.593668637242667e-06, 1.9760973927727813e-05]
  - [-2.593668637242667e-06, -1.9760973927727813e-05]
  arclength: 3.5444803191379974
  newton_iterations: 5
- parameter: 7.02328627040574
  frequency_hz: 7.02328627041
  initial_state: [1.005099897523669, -0.8866375300518441, 16.9198950166887, 43.01168558485061]
  metrics:
    stroke_amplitude_deg: 61.164091629592576
    mean_lift_N: 0.014370239607365132
    mean_lift_gf: 1.4653566312007802
    mean_drag_N: 0.009652725999303696
    lift_to_drag: 1.4887234557783715
    lift_coefficient: 1.4774159347619527
    aero_power_W: 0.03180208679572591
    damping_power_W: 0.0006766340683250342
    input_power_W: 0.03247938793885327
    rotation_amplitude_deg: 66.32908500925848
    alpha_midstroke_deg: 25.013410113717445
    flip_phase_deg: -10.98546658322568
    flip_duration: 0.17800000000000002
    floquet_multipliers:
    - [-0.07892904981037438, 0.38892233062532466]
    - [-0.07892904981037438, -0.38892233062532466]
    - [0.00011407576916353154, 0.0]
    - [2.112422941570498e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0538404343826263e-05}
  stable: true
  collocation_multipliers:
  - [-0.07892904981037438, 0.38892233062532466]
  - [-0.07892904981037438, -0.38892233062532466]
  - [0.00011407576916353154, 0.0]
  - [2.112422941570498e-06, 0.0]
  arclength: 3.5774770285111503
  newton_iterations: 4
- parameter: 7.0374836742642675
  frequency_hz: 7.03748367426
  initial_state: [1.0083860376489484, -0.8958442840158285, 17.184760236814746, 42.79890453061717]
  metrics:
    stroke_amplitude_deg: 61.439669604413844
    mean_lift_N: 0.014523842922293745
    mean_lift_gf: 1.4810198102607663
    mean_drag_N: 0.009726297615128204
    lift_to_drag: 1.4932550387624866
    lift_coefficient: 1.473878116019114
    aero_power_W: 0.032260280163031896
    damping_power_W: 0.0006854344533526488
    input_power_W: 0.032945683323550204
    rotation_amplitude_deg: 66.344002944301
    alpha_midstroke_deg: 24.988185528202536
    flip_phase_deg: -11.074227099794733
    flip_duration: 0.17600000000000002
    floquet_multipliers:
    - [-0.16855818326409638, 0.2996922026702125]
    - [-0.16855818326409638, -0.2996922026702125]
    - [-6.591582087343161e-06, 1.6143575974766496e-05]
    - [-6.591582087343161e-06, -1.6143575974766496e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.498310911747779e-07}
  stable: true
  collocation_multipliers:
  - [-0.16855818326409638, 0.2996922026702125]
  - [-0.16855818326409638, -0.2996922026702125]
  - [-6.591582087343161e-06, 1.6143575974766496e-05]
  - [-6.591582087343161e-06, -1.6143575974766496e-05]
  arclength: 3.6203727506962493
  newton_iterations: 4
- parameter: 7.055608940005555
  frequency_hz: 7.05560894001
  initial_state: [1.0128857779803266, -0.9072755802965018, 17.521811134809308, 42.62491904606357]
  metrics:
    stroke_amplitude_deg: 61.806951723376685
    mean_lift_N: 0.014722584064299982
    mean_lift_gf: 1.5012857667297173
    mean_drag_N: 0.009817965603212754
    lift_to_drag: 1.4995554740467087
    lift_coefficient: 1.4687671823027384
    aero_power_W: 0.032843045973669716
    damping_power_W: 0.0006969346474280644
    input_power_W: 0.033540108372299135
    rotation_amplitude_deg: 66.36771354609856
    alpha_midstroke_deg: 24.979696505457103
    flip_phase_deg: -11.17617516513723
    flip_duration: 0.17325000000000002
    floquet_multipliers:
    - [-0.17611020197651897, 0.2869399406071346]
    - [-0.17611020197651897, -0.2869399406071346]
    - [1.0376354770824809e-05, 1.36577400162018e-05]
    - [1.0376354770824809e-05, -1.36577400162018e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.808908425012269e-06}
  stable: true
  collocation_multipliers:
  - [-0.17611020197651897, 0.2869399406071346]
  - [-0.17611020197651897, -0.2869399406071346]
  - [1.0376354770824809e-05, 1.36577400162018e-05]
  - [1.0376354770824809e-05, -1.36577400162018e-05]
  arclength: 3.676137189536878
  newton_iterations: 5
- parameter: 7.0674796957804356
  frequency_hz: 7.06747969578
  initial_state: [1.0157242756284564, -0.9139760610152495, 17.739378957113516, 42.50372837364724]
  metrics:
    stroke_amplitude_deg: 62.0408915750181
    mean_lift_N: 0.014852585162981765
    mean_lift_gf: 1.514542189532793
    mean_drag_N: 0.00987738815069243
    lift_to_drag: 1.503695606205428
    lift_coefficient: 1.4656471329815053
    aero_power_W: 0.03322497440431304
    damping_power_W: 0.0007039797948493432
    input_power_W: 0.03392973676479736
    rotation_amplitude_deg: 66.38346446365424
    alpha_midstroke_deg: 24.97970512988192
    flip_phase_deg: -11.232564887763203
    flip_duration: 0.17175
    floquet_multipliers:
    - [-0.18807910369077865, 0.27221708493196334]
    - [-0.18807910369077865, -0.27221708493196334]
    - [1.6099849450250926e-05, 5.52725563844471e-06]
    - [1.6099849450250926e-05, -5.52725563844471e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.3064300215535965e-05}
  stable: true
  collocation_multipliers:
  - [-0.18807910369077865, 0.27221708493196334]
  - [-0.18807910369077865, -0.27221708493196334]
  - [1.6099849450250926e-05, 5.52725563844471e-06]
  - [1.6099849450250926e-05, -5.52725563844471e-06]
  arclength: 3.712384074783287
  newton_iterations: 3
- parameter: 7.083445657094299
  frequency_hz: 7.08344565709
  initial_state: [1.0194980197790497, -0.9211918035821711, 18.028302197897442, 42.33813368868956]
  metrics:
    stroke_amplitude_deg: 62.35159230991037
    mean_lift_N: 0.01502939488601191
    mean_lift_gf: 1.5325717636513905
    mean_drag_N: 0.009961321855541293
    lift_to_drag: 1.5087751509255114
    lift_coefficient: 1.461739005887705
    aero_power_W: 0.03375007929293898
    damping_power_W: 0.0007128406400223437
    input_power_W: 0.034462841213839954
    rotation_amplitude_deg: 66.40293234371961
    alpha_midstroke_deg: 24.97136998048685
    flip_phase_deg: -11.283639987999502
    flip_duration: 0.17049999999999998
    floquet_multipliers:
    - [-0.18330378663337088, 0.263081059593839]
    - [-0.18330378663337088, -0.263081059593839]
    - [0.0005881093947431811, 0.0]
    - [4.921158429009336e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.2841738695436512e-06}
  stable: true
  collocation_multipliers:
  - [-0.18330378663337088, 0.263081059593839]
  - [-0.18330378663337088, -0.263081059593839]
  - [0.0005881093947431811, 0.0]
  - [4.921158429009336e-07, 0.0]
  arclength: 3.759505025603618
  newton_iterations: 4
- parameter: 7.0946581934997495
  frequency_hz: 7.0946581935
  initial_state: [1.0215098106277833, -0.9222035761334989, 18.20476610724734, 42.08622171757876]
  metrics:
    stroke_amplitude_deg: 62.525883916524066
    mean_lift_N: 0.015147992025706433
    mean_lift_gf: 1.544665306267322
    mean_drag_N: 0.010021653648004178
    lift_to_drag: 1.5115261969488607
    lift_coefficient: 1.4604443244549388
    aero_power_W: 0.034108044039780135
    damping_power_W: 0.0007163405725286008
    input_power_W: 0.034825302087629795
    rotation_amplitude_deg: 66.41321223530946
    alpha_midstroke_deg: 24.95013378492866
    flip_phase_deg: -11.279580774919964
    flip_duration: 0.17075
    floquet_multipliers:
    - [-0.21117253219913706, 0.22007262191838547]
    - [-0.21117253219913706, -0.22007262191838547]
    - [0.00544973793028872, 0.0]
    - [5.639078804827736e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.634507860838416e-05}
  stable: true
  collocation_multipliers:
  - [-0.21117253219913706, 0.22007262191838547]
  - [-0.21117253219913706, -0.22007262191838547]
  - [0.00544973793028872, 0.0]
  - [5.639078804827736e-08, 0.0]
  arclength: 3.7901336436368336
  newton_iterations: 4
- parameter: 7.109061095253461
  frequency_hz: 7.10906109525
  initial_state: [1.0225160181873962, -0.9174397539760496, 18.397769250150965, 41.201179956427666]
  metrics:
    stroke_amplitude_deg: 62.65633514053488
    mean_lift_N: 0.015290298680626061
    mean_lift_gf: 1.559176546590942
    mean_drag_N: 0.010110254882003265
    lift_to_drag: 1.5123554113203932
    lift_coefficient: 1.4620898744680726
    aero_power_W: 0.03458023523278407
    damping_power_W: 0.0007163262911660948
    input_power_W: 0.035297446862828916
    rotation_amplitude_deg: 66.41888923585991
    alpha_midstroke_deg: 24.931410674044372
    flip_phase_deg: -11.242476466165357
    flip_duration: 0.17325000000000002
    floquet_multipliers:
    - [-0.20035849163116237, 0.1022318885172832]
    - [-0.20035849163116237, -0.1022318885172832]
    - [0.0024914139685803484, 0.0]
    - [2.1748505998100965e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5082235612982498e-05}
  stable: true
  collocation_multipliers:
  - [-0.20035849163116237, 0.1022318885172832]
  - [-0.20035849163116237, -0.1022318885172832]
  - [0.0024914139685803484, 0.0]
  - [2.1748505998100965e-07, 0.0]
  arclength: 3.8299508470800134
  newton_iterations: 8
- parameter: 7.115694891166326
  frequency_hz: 7.11569489117
  initial_state: [1.022946769794156, -0.9167041801982352, 18.49734633477739, 40.70449021550028]
  metrics:
    stroke_amplitude_deg: 62.72034360559422
    mean_lift_N: 0.015357029474918594
    mean_lift_gf: 1.5659811938754409
    mean_drag_N: 0.010152242948840562
    lift_to_drag: 1.5126735591638343
    lift_coefficient: 1.4627438982101968
    aero_power_W: 0.03481034477926441
    damping_power_W: 0.0007170169303047618
    input_power_W: 0.03552754866293807
    rotation_amplitude_deg: 66.42352095961739
    alpha_midstroke_deg: 24.96684534267682
    flip_phase_deg: -11.251866185464376
    flip_duration: 0.17425000000000002
    floquet_multipliers:
    - [-0.1879850808189151, 0.16121269364640456]
    - [-0.1879850808189151, -0.16121269364640456]
    - [3.515020067841067e-05, 0.0]
    - [1.2486412141194276e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.262208509612282e-06}
  stable: true
  collocation_multipliers:
  - [-0.1879850808189151, 0.16121269364640456]
  - [-0.1879850808189151, -0.16121269364640456]
  - [3.515020067841067e-05, 0.0]
  - [1.2486412141194276e-05, 0.0]
  arclength: 3.8538411691459213
  newton_iterations: 4
- parameter: 7.1241105223594
  frequency_hz: 7.12411052236
  initial_state: [1.023691481401503, -0.9173660231924898, 18.631844358017453, 40.10388683305034]
  metrics:
    stroke_amplitude_deg: 62.81572720239467
    mean_lift_N: 0.015443271476787496
    mean_lift_gf: 1.5747754306299804
    mean_drag_N: 0.010203211467143803
    lift_to_drag: 1.5135696762257296
    lift_coefficient: 1.4630319032241659
    aero_power_W: 0.03510311168472725
    damping_power_W: 0.0007187800087796053
    input_power_W: 0.035822302216639304
    rotation_amplitude_deg: 66.42998548175093
    alpha_midstroke_deg: 24.92885270244127
    flip_phase_deg: -11.283423142460068
    flip_duration: 0.17550000000000002
    floquet_multipliers:
    - [-0.17811276093172995, 0.16527489446101615]
    - [-0.17811276093172995, -0.16527489446101615]
    - [5.2534333962986153e-05, 0.0]
    - [8.490054039566877e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1459987411267296e-05}
  stable: true
  collocation_multipliers:
  - [-0.17811276093172995, 0.16527489446101615]
  - [-0.17811276093172995, -0.16527489446101615]
  - [5.2534333962986153e-05, 0.0]
  - [8.490054039566877e-06, 0.0]
  arclength: 3.884898587831602
  newton_iterations: 5
- parameter: 7.134998536342135
  frequency_hz: 7.13499853634
  initial_state: [1.0249401120560135, -0.9202288928661068, 18.820227976189535, 39.39299613459629]
  metrics:
    stroke_amplitude_deg: 62.96040645383267
    mean_lift_N: 0.015558692949285035
    mean_lift_gf: 1.586545145313133
    mean_drag_N: 0.010268459287309423
    lift_to_drag: 1.5151925438817975
    lift_coefficient: 1.462725587046362
    aero_power_W: 0.03549148623098859
    damping_power_W: 0.0007224042709585467
    input_power_W: 0.03621420819439618
    rotation_amplitude_deg: 66.44330175103524
    alpha_midstroke_deg: 24.926432995840173
    flip_phase_deg: -11.344598901083081
    flip_duration: 0.17600000000000002
    floquet_multipliers:
    - [-0.1716434499336176, 0.13851523141836503]
    - [-0.1716434499336176, -0.13851523141836503]
    - [-2.1716460134984013e-05, 7.268572433015356e-06]
    - [-2.1716460134984013e-05, -7.268572433015356e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.772591335792866e-06}
  stable: true
  collocation_multipliers:
  - [-0.1716434499336176, 0.13851523141836503]
  - [-0.1716434499336176, -0.13851523141836503]
  - [-2.1716460134984013e-05, 7.268572433015356e-06]
  - [-2.1716460134984013e-05, -7.268572433015356e-06]
  arclength: 3.9252732321229864
  newton_iterations: 5
- parameter: 7.149872528756013
  frequency_hz: 7.14987252876
  initial_state: [1.0270024597430543, -0.9263139094485778, 19.09365155408472, 38.5418602341489]
  metrics:
    stroke_amplitude_deg: 63.18384847510552
    mean_lift_N: 0.015721170868811425
    mean_lift_gf: 1.6031132821923313
    mean_drag_N: 0.010355731721738358
    lift_to_drag: 1.5181129920361052
    lift_coefficient: 1.4614659830008467
    aero_power_W: 0.036030878368440725
    damping_power_W: 0.00072875426469157
    input_power_W: 0.03676126778178402
    rotation_amplitude_deg: 66.45438323095665
    alpha_midstroke_deg: 24.943388037513028
    flip_phase_deg: -11.44541096942334
    flip_duration: 0.17600000000000002
    floquet_multipliers:
    - [-0.13035176504601398, 0.28056363521683475]
    - [-0.13035176504601398, -0.28056363521683475]
    - [0.0014056851221062473, 0.0]
    - [1.8043881041059678e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.448020295250378e-05}
  stable: true
  collocation_multipliers:
  - [-0.13035176504601398, 0.28056363521683475]
  - [-0.13035176504601398, -0.28056363521683475]
  - [0.0014056851221062473, 0.0]
  - [1.8043881041059678e-07, 0.0]
  arclength: 3.977760269701786
  newton_iterations: 6
- parameter: 7.16455416238641
  frequency_hz: 7.16455416239
  initial_state: [1.029339136001317, -0.9338997424969602, 19.378876767685398, 37.79530962507036]
  metrics:
    stroke_amplitude_deg: 63.4271570655663
    mean_lift_N: 0.01588702206149782
    mean_lift_gf: 1.6200253972047356
    mean_drag_N: 0.010442518382485246
    lift_to_drag: 1.5213784146307456
    lift_coefficient: 1.459574400497235
    aero_power_W: 0.03657994704245723
    damping_power_W: 0.0007363862947040147
    input_power_W: 0.03731734683617031
    rotation_amplitude_deg: 66.47202169719495
    alpha_midstroke_deg: 24.954269503794986
    flip_phase_deg: -11.555388712768082
    flip_duration: 0.17550000000000002
    floquet_multipliers:
    - [-0.07762903963066245, 0.3390426600367246]
    - [-0.07762903963066245, -0.3390426600367246]
    - [0.0026191089210025123, 0.0]
    - [7.024884252543717e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7158924601897127e-05}
  stable: true
  collocation_multipliers:
  - [-0.07762903963066245, 0.3390426600367246]
  - [-0.07762903963066245, -0.3390426600367246]
  - [0.0026191089210025123, 0.0]
  - [7.024884252543717e-08, 0.0]
  arclength: 4.030247307280586
  newton_iterations: 5
- parameter: 7.185214123611765
  frequency_hz: 7.18521412361
  initial_state: [1.032986822030003, -0.9459833486937921, 19.79284856393713, 36.89860587165661]
  metrics:
    stroke_amplitude_deg: 63.794518899236564
    mean_lift_N: 0.01612612005622366
    mean_lift_gf: 1.6444066073759804
    mean_drag_N: 0.010562706127083038
    lift_to_drag: 1.5267034661577765
    lift_coefficient: 1.456117082744409
    aero_power_W: 0.03736198663229145
    damping_power_W: 0.0007483079404559335
    input_power_W: 0.03811142935413725
    rotation_amplitude_deg: 66.50172620067204
    alpha_midstroke_deg: 24.90100266298532
    flip_phase_deg: -11.713273647928707
    flip_duration: 0.17350000000000002
    floquet_multipliers:
    - [-0.18723711873288523, 0.09452314911866844]
    - [-0.18723711873288523, -0.09452314911866844]
    - [0.000217625269623324, 0.0]
    - [2.214636847995051e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9775356345815633e-05}
  stable: true
  collocation_multipliers:
  - [-0.18723711873288523, 0.09452314911866844]
  - [-0.18723711873288523, -0.09452314911866844]
  - [0.000217625269623324, 0.0]
  - [2.214636847995051e-06, 0.0]
  arclength: 4.098480456133026
  newton_iterations: 5
- parameter: 7.21466636706748
  frequency_hz: 7.21466636707
  initial_state: [1.0386643633646706, -0.9645238387823196, 20.405115872805553, 35.85915942820706]
  metrics:
    stroke_amplitude_deg: 64.35411154919962
    mean_lift_N: 0.016478074706090987
    mean_lift_gf: 1.680295993646249
    mean_drag_N: 0.010732659055125382
    lift_to_drag: 1.535320801812099
    lift_coefficient: 1.4502201519215707
    aero_power_W: 0.03850413708169166
    damping_power_W: 0.00076673374529927
    input_power_W: 0.03927376598362306
    rotation_amplitude_deg: 66.5391255293174
    alpha_midstroke_deg: 24.888785068800214
    flip_phase_deg: -11.928164240687165
    flip_duration: 0.16975
    floquet_multipliers:
    - [-0.17017507266391274, 0.2036266925916444]
    - [-0.17017507266391274, -0.2036266925916444]
    - [0.0001579461094090144, 0.0]
    - [1.7339337776531588e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.371731637185584e-05}
  stable: true
  collocation_multipliers:
  - [-0.17017507266391274, 0.2036266925916444]
  - [-0.17017507266391274, -0.2036266925916444]
  - [0.0001579461094090144, 0.0]
  - [1.7339337776531588e-06, 0.0]
  arclength: 4.1871835496411975
  newton_iterations: 5
- parameter: 7.2250352991703695
  frequency_hz: 7.22503529917
  initial_state: [1.0407663746229137, -0.9714093038030481, 20.638509279953634, 35.52082321814081]
  metrics:
    stroke_amplitude_deg: 64.56488167042599
    mean_lift_N: 0.01660913444875562
    mean_lift_gf: 1.6936603680926332
    mean_drag_N: 0.010799038062348831
    lift_to_drag: 1.538019808140492
    lift_coefficient: 1.448061164857896
    aero_power_W: 0.03894359821765567
    damping_power_W: 0.0007741416453011251
    input_power_W: 0.039715650396894356
    rotation_amplitude_deg: 66.55169595041637
    alpha_midstroke_deg: 24.935875244689587
    flip_phase_deg: -12.000046378880175
    flip_duration: 0.1685
    floquet_multipliers:
    - [-0.09991758391206873, 0.29893509297018656]
    - [-0.09991758391206873, -0.29893509297018656]
    - [0.0001306215877966025, 0.0]
    - [1.3975847966453403e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.261064697557878e-05}
  stable: true
  collocation_multipliers:
  - [-0.09991758391206873, 0.29893509297018656]
  - [-0.09991758391206873, -0.29893509297018656]
  - [0.0001306215877966025, 0.0]
  - [1.3975847966453403e-06, 0.0]
  arclength: 4.216012055031353
  newton_iterations: 5
- parameter: 7.23599742345038
  frequency_hz: 7.23599742345
  initial_state: [1.043140758427067, -0.9786430642344405, 20.874561138228415, 35.24744693841486]
  metrics:
    stroke_amplitude_deg: 64.79077839975268
    mean_lift_N: 0.016745252555059854
    mean_lift_gf: 1.7075405520804612
    mean_drag_N: 0.0108617810390742
    lift_to_drag: 1.5416672914709326
    lift_coefficient: 1.4453767712978347
    aero_power_W: 0.03938028902878859
    damping_power_W: 0.0007815675197063186
    input_power_W: 0.040161182957353825
    rotation_amplitude_deg: 66.56476173732914
    alpha_midstroke_deg: 24.880487090143927
    flip_phase_deg: -12.072311359822566
    flip_duration: 0.16675
    floquet_multipliers:
    - [0.010891015645304935, 0.39923415197560674]
    - [0.010891015645304935, -0.39923415197560674]
    - [-7.943401457719097e-06, 6.971028170375828e-06]
    - [-7.943401457719097e-06, -6.971028170375828e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.677219373237851e-05}
  stable: true
  collocation_multipliers:
  - [0.010891015645304935, 0.39923415197560674]
  - [0.010891015645304935, -0.39923415197560674]
  - [-7.943401457719097e-06, 6.971028170375828e-06]
  - [-7.943401457719097e-06, -6.971028170375828e-06]
  arclength: 4.253489112038555
  newton_iterations: 5
- parameter: 7.254695863011139
  frequency_hz: 7.25469586301
  initial_state: [1.0470173072810443, -0.9900928115043334, 21.284961426877558, 34.78746867278394]
  metrics:
    stroke_amplitude_deg: 65.17141900955396
    mean_lift_N: 0.016981276583116028
    mean_lift_gf: 1.731608304886585
    mean_drag_N: 0.01097439328450174
    lift_to_drag: 1.5473544771807413
    lift_coefficient: 1.4412195070760743
    aero_power_W: 0.04015334181998624
    damping_power_W: 0.0007941569188676726
    input_power_W: 0.04094409104692906
    rotation_amplitude_deg: 66.59218332478416
    alpha_midstroke_deg: 24.909324332527145
    flip_phase_deg: -12.179353475243587
    flip_duration: 0.16475
    floquet_multipliers:
    - [-0.02711285731528104, 0.3600277355937363]
    - [-0.02711285731528104, -0.3600277355937363]
    - [0.00023230403966304131, 0.0]
    - [5.472954394513677e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.322792954294028e-05}
  stable: true
  collocation_multipliers:
  - [-0.02711285731528104, 0.3600277355937363]
  - [-0.02711285731528104, -0.3600277355937363]
  - [0.00023230403966304131, 0.0]
  - [5.472954394513677e-07, 0.0]
  arclength: 4.302209286147918
  newton_iterations: 7
- parameter: 7.263263491241306
  frequency_hz: 7.26326349124
  initial_state: [1.0490622854527403, -0.9949199999025287, 21.456147621858264, 34.72545447733222]
  metrics:
    stroke_amplitude_deg: 65.35116184201867
    mean_lift_N: 0.017086177135169384
    mean_lift_gf: 1.742305184254499
    mean_drag_N: 0.011016512161803885
    lift_to_drag: 1.5509606746870443
    lift_coefficient: 1.4387563405536183
    aero_power_W: 0.04046661685520088
    damping_power_W: 0.0007992395430341057
    input_power_W: 0.04127020708759946
    rotation_amplitude_deg: 66.5980208637221
    alpha_midstroke_deg: 24.898596620497514
    flip_phase_deg: -12.216835614225953
    flip_duration: 0.16375
    floquet_multipliers:
    - [-0.15998407837133388, 0.17552278723259157]
    - [-0.15998407837133388, -0.17552278723259157]
    - [0.0010302875979020301, 0.0]
    - [2.716531756985155e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001054196155410361}
  stable: true
  collocation_multipliers:
  - [-0.15998407837133388, 0.17552278723259157]
  - [-0.15998407837133388, -0.17552278723259157]
  - [0.0010302875979020301, 0.0]
  - [2.716531756985155e-07, 0.0]
  arclength: 4.331441390613536
  newton_iterations: 5
- parameter: 7.270415391028016
  frequency_hz: 7.27041539103
  initial_state: [1.0504378274996897, -0.9984036727023058, 21.619295659563452, 34.55957722808112]
  metrics:
    stroke_amplitude_deg: 65.49403804125933
    mean_lift_N: 0.01717999814834656
    mean_lift_gf: 1.7518722650799772
    mean_drag_N: 0.011065434656395992
    lift_to_drag: 1.5525823143708373
    lift_coefficient: 1.4375193487651672
    aero_power_W: 0.04078682168819363
    damping_power_W: 0.0008039226228341895
    input_power_W: 0.04158987042197766
    rotation_amplitude_deg: 66.60802703294254
    alpha_midstroke_deg: 24.859684006689307
    flip_phase_deg: -12.242786138834317
    flip_duration: 0.163
    floquet_multipliers:
    - [-0.02593327467751151, 0.4129516184475158]
    - [-0.02593327467751151, -0.4129516184475158]
    - [0.0013037466708407338, 0.0]
    - [6.861548454943178e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.101206474770613e-05}
  stable: true
  collocation_multipliers:
  - [-0.02593327467751151, 0.4129516184475158]
  - [-0.02593327467751151, -0.4129516184475158]
  - [0.0013037466708407338, 0.0]
  - [6.861548454943178e-08, 0.0]
  arclength: 4.350442258516188
  newton_iterations: 5
- parameter: 7.282686036315432
  frequency_hz: 7.28268603632
  initial_state: [1.0525481660802902, -1.0012254201294755, 21.854938349628156, 34.37687688847057]
  metrics:
    stroke_amplitude_deg: 65.70498395888532
    mean_lift_N: 0.01732931935639097
    mean_lift_gf: 1.767098790758411
    mean_drag_N: 0.011137244183549963
    lift_to_drag: 1.555979115730163
    lift_coefficient: 1.4358671977943382
    aero_power_W: 0.0412627776545343
    damping_power_W: 0.0008089360942447432
    input_power_W: 0.04207449641141169
    rotation_amplitude_deg: 66.61953245027793
    alpha_midstroke_deg: 24.879541662319262
    flip_phase_deg: -12.251693457220565
    flip_duration: 0.16275000000000003
    floquet_multipliers:
    - [-0.06971265941065323, 0.07305477124396619]
    - [-0.06971265941065323, -0.07305477124396619]
    - [0.04866646716072533, 0.0]
    - [2.9569576366949185e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.613656418932581e-05}
  stable: true
  collocation_multipliers:
  - [-0.06971265941065323, 0.07305477124396619]
  - [-0.06971265941065323, -0.07305477124396619]
  - [0.04866646716072533, 0.0]
  - [2.9569576366949185e-08, 0.0]
  arclength: 4.375143386789635
  newton_iterations: 8
- parameter: 7.290153886812187
  frequency_hz: 7.29015388681
  initial_state: [1.0533294596244023, -0.9999725714660539, 21.991766177597842, 34.1740016284522]
  metrics:
    stroke_amplitude_deg: 65.8041234905809
    mean_lift_N: 0.01741998246806679
    mean_lift_gf: 1.7763438552478972
    mean_drag_N: 0.011190627399367267
    lift_to_drag: 1.5566582503722481
    lift_coefficient: 1.4360867512053301
    aero_power_W: 0.04157460726115572
    damping_power_W: 0.0008105094488285258
    input_power_W: 0.04238410431993729
    rotation_amplitude_deg: 66.62568281392886
    alpha_midstroke_deg: 24.854378819063047
    flip_phase_deg: -12.227685448964754
    flip_duration: 0.16325000000000003
    floquet_multipliers:
    - [-0.10517946845147769, 0.3475266903544325]
    - [-0.10517946845147769, -0.3475266903544325]
    - [0.016838882593965307, 0.0]
    - [6.469528248565192e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.388607859480989e-05}
  stable: true
  collocation_multipliers:
  - [-0.10517946845147769, 0.3475266903544325]
  - [-0.10517946845147769, -0.3475266903544325]
  - [0.016838882593965307, 0.0]
  - [6.469528248565192e-09, 0.0]
  arclength: 4.389964063753704
  newton_iterations: 7
- parameter: 7.293011431964575
  frequency_hz: 7.29301143196
  initial_state: [1.0534969033281816, -0.9988160980867086, 22.04214808319111, 34.05282805511438]
  metrics:
    stroke_amplitude_deg: 65.83449507324315
    mean_lift_N: 0.0174544142154241
    mean_lift_gf: 1.779854916350038
    mean_drag_N: 0.011213293194892308
    lift_to_drag: 1.5565823449060123
    lift_coefficient: 1.4364715947945912
    aero_power_W: 0.04169868444253223
    damping_power_W: 0.0008107784520102134
    input_power_W: 0.04250550716348242
    rotation_amplitude_deg: 66.62700286014214
    alpha_midstroke_deg: 24.853582157440837
    flip_phase_deg: -12.21386421159092
    flip_duration: 0.16375
    floquet_multipliers:
    - [-0.10510655519240125, 0.14967002928797382]
    - [-0.10510655519240125, -0.14967002928797382]
    - [0.004483169225369616, 0.0]
    - [9.438950519038506e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.30639656835978e-05}
  stable: true
  collocation_multipliers:
  - [-0.10510655519240125, 0.14967002928797382]
  - [-0.10510655519240125, -0.14967002928797382]
  - [0.004483169225369616, 0.0]
  - [9.438950519038506e-08, 0.0]
  arclength: 4.398856469932144
  newton_iterations: 3
- parameter: 7.296841655593519
  frequency_hz: 7.29684165559
  initial_state: [1.0536485626576404, -0.9965851102315458, 22.09281867855249, 33.871206136930155]
  metrics:
    stroke_amplitude_deg: 65.8638173932455
    mean_lift_N: 0.017495019944136905
    mean_lift_gf: 1.783995548340861
    mean_drag_N: 0.011237205139151663
    lift_to_drag: 1.5568835602353048
    lift_coefficient: 1.437021852571443
    aero_power_W: 0.04183235560192006
    damping_power_W: 0.0008101509843126049
    input_power_W: 0.04264107674159632
    rotation_amplitude_deg: 66.62898927791167
    alpha_midstroke_deg: 24.898385939195485
    flip_phase_deg: -12.193681657153924
    flip_duration: 0.1645
    floquet_multipliers:
    - [-0.011742195131927024, 0.04389178742241433]
    - [-0.011742195131927024, -0.04389178742241433]
    - [0.0369821767637911, 0.0]
    - [1.791425522120432e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.3532095003316375e-05}
  stable: true
  collocation_multipliers:
  - [-0.011742195131927024, 0.04389178742241433]
  - [-0.011742195131927024, -0.04389178742241433]
  - [0.0369821767637911, 0.0]
  - [1.791425522120432e-07, 0.0]
  arclength: 4.410416597964118
  newton_iterations: 3
- parameter: 7.301240231982131
  frequency_hz: 7.30124023198
  initial_state: [1.0538152624017552, -0.9941510564919562, 22.144233277565714, 33.61442239748885]
  metrics:
    stroke_amplitude_deg: 65.89457147273463
    mean_lift_N: 0.01753885229972766
    mean_lift_gf: 1.7884652047057517
    mean_drag_N: 0.011260521317500315
    lift_to_drag: 1.5575524263223943
    lift_coefficient: 1.4375441426941835
    aero_power_W: 0.041969617699795486
    damping_power_W: 0.0008091668531522367
    input_power_W: 0.04278434152421468
    rotation_amplitude_deg: 66.62400710367699
    alpha_midstroke_deg: 24.86622700895794
    flip_phase_deg: -12.179066503309308
    flip_duration: 0.16550000000000004
    floquet_multipliers:
    - [-0.09652034142626228, 0.08696274040102382]
    - [-0.09652034142626228, -0.08696274040102382]
    - [0.0019615222498619786, 0.0]
    - [4.177059054647464e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001298832953596849}
  stable: true
  collocation_multipliers:
  - [-0.09652034142626228, 0.08696274040102382]
  - [-0.09652034142626228, -0.08696274040102382]
  - [0.0019615222498619786, 0.0]
  - [4.177059054647464e-07, 0.0]
  arclength: 4.425444764405683
  newton_iterations: 4
- parameter: 7.306195608981142
  frequency_hz: 7.30619560898
  initial_state: [1.054097313186588, -0.9939622286798352, 22.258591832490836, 33.23696012917531]
  metrics:
    stroke_amplitude_deg: 65.96143639156908
    mean_lift_N: 0.017605090132639667
    mean_lift_gf: 1.7952195839190412
    mean_drag_N: 0.011307775605021846
    lift_to_drag: 1.556901264013512
    lift_coefficient: 1.4380964839386674
    aero_power_W: 0.042235775189854996
    damping_power_W: 0.0008113885042623148
    input_power_W: 0.04303944969348401
    rotation_amplitude_deg: 66.63377458075148
    alpha_midstroke_deg: 24.84279629584089
    flip_phase_deg: -12.185834335079013
    flip_duration: 0.16599999999999998
    floquet_multipliers:
    - [-0.10703558400570622, 0.3711367933813475]
    - [-0.10703558400570622, -0.3711367933813475]
    - [0.0011693536417585195, 0.0]
    - [7.758553609388958e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00017923093088413378}
  stable: true
  collocation_multipliers:
  - [-0.10703558400570622, 0.3711367933813475]
  - [-0.10703558400570622, -0.3711367933813475]
  - [0.0011693536417585195, 0.0]
  - [7.758553609388958e-08, 0.0]
  arclength: 4.444981380779718
  newton_iterations: 5
- parameter: 7.316064479110567
  frequency_hz: 7.31606447911
  initial_state: [1.054879678588646, -0.9931681889670856, 22.414077576430838, 32.56325535754871]
  metrics:
    stroke_amplitude_deg: 66.0728162934693
    mean_lift_N: 0.017712752410644846
    mean_lift_gf: 1.8061980809598432
    mean_drag_N: 0.011362741378587645
    lift_to_drag: 1.5588449847167505
    lift_coefficient: 1.438129308778162
    aero_power_W: 0.04259269201002302
    damping_power_W: 0.0008125735240829203
    input_power_W: 0.0434078347840664
    rotation_amplitude_deg: 66.64034516262343
    alpha_midstroke_deg: 24.84778908842506
    flip_phase_deg: -12.212006945605175
    flip_duration: 0.16725
    floquet_multipliers:
    - [-0.02779061890344422, 0.4030899915086653]
    - [-0.02779061890344422, -0.4030899915086653]
    - [0.0016597465053100528, 0.0]
    - [4.9537019391824456e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.9188622819896585e-05}
  stable: true
  collocation_multipliers:
  - [-0.02779061890344422, 0.4030899915086653]
  - [-0.02779061890344422, -0.4030899915086653]
  - [0.0016597465053100528, 0.0]
  - [4.9537019391824456e-08, 0.0]
  arclength: 4.470378982065964
  newton_iterations: 6
- parameter: 7.325764638776303
  frequency_hz: 7.32576463878
  initial_state: [1.0558738260447964, -0.9949037817494626, 22.599444568088114, 31.908213003958892]
  metrics:
    stroke_amplitude_deg: 66.21006668414874
    mean_lift_N: 0.01782803505469257
    mean_lift_gf: 1.8179536390808857
    mean_drag_N: 0.011423387423767237
    lift_to_drag: 1.5606609837638852
    lift_coefficient: 1.4376794887817994
    aero_power_W: 0.042993400316418864
    damping_power_W: 0.0008159460879034785
    input_power_W: 0.04381515766839348
    rotation_amplitude_deg: 66.644752679175
    alpha_midstroke_deg: 24.88271450688319
    flip_phase_deg: -12.26069174511231
    flip_duration: 0.16725
    floquet_multipliers:
    - [-0.017253957812551526, 0.36650629868379475]
    - [-0.017253957812551526, -0.36650629868379475]
    - [0.004085330451804229, 0.0]
    - [2.361086609174024e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013263136276076972}
  stable: true
  collocation_multipliers:
  - [-0.017253957812551526, 0.36650629868379475]
  - [-0.017253957812551526, -0.36650629868379475]
  - [0.004085330451804229, 0.0]
  - [2.361086609174024e-08, 0.0]
  arclength: 4.495776583352209
  newton_iterations: 5
- parameter: 7.336690959202146
  frequency_hz: 7.3366909592
  initial_state: [1.0571621435160283, -0.9982253255886716, 22.821609790914543, 31.2052523962582]
  metrics:
    stroke_amplitude_deg: 66.38031801591976
    mean_lift_N: 0.017962118260794628
    mean_lift_gf: 1.831626320995919
    mean_drag_N: 0.011492647582269096
    lift_to_drag: 1.562922566990278
    lift_coefficient: 1.4367824465927441
    aero_power_W: 0.04346244288726636
    damping_power_W: 0.0008208790278233594
    input_power_W: 0.04429045152337864
    rotation_amplitude_deg: 66.65872581015627
    alpha_midstroke_deg: 24.845428044205583
    flip_phase_deg: -12.326940710491881
    flip_duration: 0.16725
    floquet_multipliers:
    - [-0.05936997229425577, 0.309914833858211]
    - [-0.05936997229425577, -0.309914833858211]
    - [0.0018376395787724536, 0.0]
    - [6.776683694441744e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00016097393554807726}
  stable: true
  collocation_multipliers:
  - [-0.05936997229425577, 0.309914833858211]
  - [-0.05936997229425577, -0.309914833858211]
  - [0.0018376395787724536, 0.0]
  - [6.776683694441744e-08, 0.0]
  arclength: 4.528793465024329
  newton_iterations: 5
- parameter: 7.347566728500749
  frequency_hz: 7.3475667285
  initial_state: [1.058571138671727, -1.0025377805017621, 23.05660695876262, 30.525876159983515]
  metrics:
    stroke_amplitude_deg: 66.56349532606833
    mean_lift_N: 0.01810013050356769
    mean_lift_gf: 1.8456996531504326
    mean_drag_N: 0.011564259177297937
    lift_to_drag: 1.5651785580091868
    lift_coefficient: 1.435604996427557
    aero_power_W: 0.04395097947854708
    damping_power_W: 0.0008266839531199566
    input_power_W: 0.044784358665838235
    rotation_amplitude_deg: 66.67030702359091
    alpha_midstroke_deg: 24.88069031228548
    flip_phase_deg: -12.400477307237926
    flip_duration: 0.16675
    floquet_multipliers:
    - [-0.05422781865391879, 0.3072494967919807]
    - [-0.05422781865391879, -0.3072494967919807]
    - [0.0022220416024508792, 0.0]
    - [5.4899423720890445e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00014949938707746924}
  stable: true
  collocation_multipliers:
  - [-0.05422781865391879, 0.3072494967919807]
  - [-0.05422781865391879, -0.3072494967919807]
  - [0.0022220416024508792, 0.0]
  - [5.4899423720890445e-08, 0.0]
  arclength: 4.571715411198083
  newton_iterations: 4
- parameter: 7.3611269800030055
  frequency_hz: 7.36112698
  initial_state: [1.0604717667605401, -1.008990088708513, 23.367126239105115, 29.708343100460958]
  metrics:
    stroke_amplitude_deg: 66.80848721457161
    mean_lift_N: 0.018278633333985425
    mean_lift_gf: 1.863901876174374
    mean_drag_N: 0.011657423778427076
    lift_to_drag: 1.5679822301571797
    lift_coefficient: 1.4338522351699767
    aero_power_W: 0.044591575131876615
    damping_power_W: 0.0008351493923579362
    input_power_W: 0.04542827301099096
    rotation_amplitude_deg: 66.69014114169063
    alpha_midstroke_deg: 24.849585966789828
    flip_phase_deg: -12.498549087748959
    flip_duration: 0.16599999999999998
    floquet_multipliers:
    - [0.0647748155648514, 0.3619573020287715]
    - [0.0647748155648514, -0.3619573020287715]
    - [0.006721215925397544, 0.0]
    - [1.2572639273003328e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.4086410373498345e-05}
  stable: true
  collocation_multipliers:
  - [0.0647748155648514, 0.3619573020287715]
  - [0.0647748155648514, -0.3619573020287715]
  - [0.006721215925397544, 0.0]
  - [1.2572639273003328e-08, 0.0]
  arclength: 4.627513941223964
  newton_iterations: 4
- parameter: 7.386015905434343
  frequency_hz: 7.38601590543
  initial_state: [1.0641833083723733, -1.0220411064586679, 23.949939726990202, 28.366328718435586]
  metrics:
    stroke_amplitude_deg: 67.2777663198123
    mean_lift_N: 0.01861235697984042
    mean_lift_gf: 1.8979322174076183
    mean_drag_N: 0.011825500674290789
    lift_to_drag: 1.5739170367902127
    lift_coefficient: 1.4300470930368354
    aero_power_W: 0.045781669398124857
    damping_power_W: 0.0008515281795280728
    input_power_W: 0.046628253575014184
    rotation_amplitude_deg: 66.72493088500963
    alpha_midstroke_deg: 24.853081644567865
    flip_phase_deg: -12.676354996016917
    flip_duration: 0.1635
    floquet_multipliers:
    - [-0.0322641815553725, 0.3147902846585129]
    - [-0.0322641815553725, -0.3147902846585129]
    - [0.0015745909338108267, 0.0]
    - [6.731222052482666e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010603019113276474}
  stable: true
  collocation_multipliers:
  - [-0.0322641815553725, 0.3147902846585129]
  - [-0.0322641815553725, -0.3147902846585129]
  - [0.0015745909338108267, 0.0]
  - [6.731222052482666e-08, 0.0]
  arclength: 4.700052030257609
  newton_iterations: 8
- parameter: 7.3964027850107525
  frequency_hz: 7.39640278501
  initial_state: [1.0657878120747521, -1.0278671678095321, 24.20495350946933, 27.83983865094599]
  metrics:
    stroke_amplitude_deg: 67.48300946361458
    mean_lift_N: 0.018756466970599996
    mean_lift_gf: 1.912627346810582
    mean_drag_N: 0.011898966774781004
    lift_to_drag: 1.5763105591951871
    lift_coefficient: 1.4283466373316671
    aero_power_W: 0.04630357351249655
    damping_power_W: 0.0008590240208333493
    input_power_W: 0.04715150188574381
    rotation_amplitude_deg: 66.73937368051735
    alpha_midstroke_deg: 24.833125312648868
    flip_phase_deg: -12.74890983342005
    flip_duration: 0.1625
    floquet_multipliers:
    - [0.07030090409767462, 0.3714436056075585]
    - [0.07030090409767462, -0.3714436056075585]
    - [0.0014411064334560115, 0.0]
    - [4.98752234360556e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00023531907028070164}
  stable: true
  collocation_multipliers:
  - [0.07030090409767462, 0.3714436056075585]
  - [0.07030090409767462, -0.3714436056075585]
  - [0.0014411064334560115, 0.0]
  - [4.98752234360556e-08, 0.0]
  arclength: 4.7435748836777964
  newton_iterations: 3
- parameter: 7.4066798083060545
  frequency_hz: 7.40667980831
  initial_state: [1.0678441177978732, -1.0341621734864452, 24.41732905528934, 27.489851559940554]
  metrics:
    stroke_amplitude_deg: 67.68992539590624
    mean_lift_N: 0.018887268777025006
    mean_lift_gf: 1.9259654190804205
    mean_drag_N: 0.011946286910793719
    lift_to_drag: 1.5810158351345107
    lift_coefficient: 1.4255633450717209
    aero_power_W: 0.04671001786357666
    damping_power_W: 0.0008649536810869261
    input_power_W: 0.04758341100327247
    rotation_amplitude_deg: 66.74961506625692
    alpha_midstroke_deg: 24.82518308596409
    flip_phase_deg: -12.824675460280895
    flip_duration: 0.16125
    floquet_multipliers:
    - [0.08370639891960838, 0.3473262826631259]
    - [0.08370639891960838, -0.3473262826631259]
    - [0.001106741788588867, 0.0]
    - [6.947068315566256e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00017736136251989216}
  stable: true
  collocation_multipliers:
  - [0.08370639891960838, 0.3473262826631259]
  - [0.08370639891960838, -0.3473262826631259]
  - [0.001106741788588867, 0.0]
  - [6.947068315566256e-08, 0.0]
  arclength: 4.757719811039357
  newton_iterations: 5
- parameter: 7.4094344942243024
  frequency_hz: 7.40943449422
  initial_state: [1.068088873558261, -1.035552972209619, 24.505444826460675, 27.29956820985468]
  metrics:
    stroke_amplitude_deg: 67.74575318553151
    mean_lift_N: 0.018932141936081094
    mean_lift_gf: 1.9305412078621236
    mean_drag_N: 0.011977319186384523
    lift_to_drag: 1.580666060699344
    lift_coefficient: 1.4255355299927002
    aero_power_W: 0.046902561468025766
    damping_power_W: 0.0008677188637328124
    input_power_W: 0.04776579273837031
    rotation_amplitude_deg: 66.75427698907299
    alpha_midstroke_deg: 24.807143729998973
    flip_phase_deg: -12.840106707933423
    flip_duration: 0.16100000000000003
    floquet_multipliers:
    - [0.028885607736892013, 0.3502984068680492]
    - [0.028885607736892013, -0.3502984068680492]
    - [0.0005969284736554636, 0.0]
    - [1.3097825360039364e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.394994055365424e-05}
  stable: true
  collocation_multipliers:
  - [0.028885607736892013, 0.3502984068680492]
  - [0.028885607736892013, -0.3502984068680492]
  - [0.0005969284736554636, 0.0]
  - [1.3097825360039364e-07, 0.0]
  arclength: 4.776108216609386
  newton_iterations: 3
- parameter: 7.418532241382759
  frequency_hz: 7.41853224138
  initial_state: [1.0698848373440104, -1.0410868906375312, 24.704808536415097, 27.01672359792781]
  metrics:
    stroke_amplitude_deg: 67.93336392350885
    mean_lift_N: 0.019052339792449267
    mean_lift_gf: 1.9427979781525053
    mean_drag_N: 0.012024415650870618
    lift_to_drag: 1.5844711581531032
    lift_coefficient: 1.4231761973540302
    aero_power_W: 0.0472897084182351
    damping_power_W: 0.0008733527756768185
    input_power_W: 0.04817154991677754
    rotation_amplitude_deg: 66.76255266664748
    alpha_midstroke_deg: 24.837910467626788
    flip_phase_deg: -12.900746427840822
    flip_duration: 0.15975
    floquet_multipliers:
    - [0.028737548752404765, 0.340126892078338]
    - [0.028737548752404765, -0.340126892078338]
    - [0.00018584913143798246, 0.0]
    - [4.377857147714887e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001762185954216661}
  stable: true
  collocation_multipliers:
  - [0.028737548752404765, 0.340126892078338]
  - [0.028737548752404765, -0.340126892078338]
  - [0.00018584913143798246, 0.0]
  - [4.377857147714887e-07, 0.0]
  arclength: 4.800013143850424
  newton_iterations: 4
- parameter: 7.425187576292033
  frequency_hz: 7.42518757629
  initial_state: [1.0707800150467734, -1.0446906376785108, 24.89118028279881, 26.677353289294103]
  metrics:
    stroke_amplitude_deg: 68.07053224387809
    mean_lift_N: 0.01915329625900392
    mean_lift_gf: 1.9530926727275797
    mean_drag_N: 0.01208292366162402
    lift_to_drag: 1.5851541229078325
    lift_coefficient: 1.4224039380812914
    aero_power_W: 0.04768444354935249
    damping_power_W: 0.0008790778311582839
    input_power_W: 0.04855654060836791
    rotation_amplitude_deg: 66.77763718621858
    alpha_midstroke_deg: 24.804215333070253
    flip_phase_deg: -12.938914945417872
    flip_duration: 0.159
    floquet_multipliers:
    - [-0.1548461757202848, 0.14385978315431422]
    - [-0.1548461757202848, -0.14385978315431422]
    - [0.00032236649405011086, 0.0]
    - [6.353036590193551e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014376584607143802}
  stable: true
  collocation_multipliers:
  - [-0.1548461757202848, 0.14385978315431422]
  - [-0.1548461757202848, -0.14385978315431422]
  - [0.00032236649405011086, 0.0]
  - [6.353036590193551e-07, 0.0]
  arclength: 4.831089549263773
  newton_iterations: 3
- parameter: 7.429246985349729
  frequency_hz: 7.42924698535
  initial_state: [1.0716989237955508, -1.0471328943910754, 24.970417156559325, 26.623494219572272]
  metrics:
    stroke_amplitude_deg: 68.15497330068031
    mean_lift_N: 0.019204429117278786
    mean_lift_gf: 1.9583067731874582
    mean_drag_N: 0.012098142662295728
    lift_to_drag: 1.5873865644790288
    lift_coefficient: 1.4211151696074702
    aero_power_W: 0.04783104373628971
    damping_power_W: 0.0008811431739965074
    input_power_W: 0.04871705844730038
    rotation_amplitude_deg: 66.77718218564458
    alpha_midstroke_deg: 24.866066836498867
    flip_phase_deg: -12.962281414283666
    flip_duration: 0.15875
    floquet_multipliers:
    - [-0.14475242503149666, 0.15622912993505472]
    - [-0.14475242503149666, -0.15622912993505472]
    - [0.0007904866316089334, 0.0]
    - [2.5182918784742847e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.999653446701455e-05}
  stable: true
  collocation_multipliers:
  - [-0.14475242503149666, 0.15622912993505472]
  - [-0.14475242503149666, -0.15622912993505472]
  - [0.0007904866316089334, 0.0]
  - [2.5182918784742847e-07, 0.0]
  arclength: 4.85128921278245
  newton_iterations: 3
- parameter: 7.435777082830522
  frequency_hz: 7.43577708283
  initial_state: [1.072663807293958, -1.05057365538133, 25.14557856786321, 26.354855306568105]
  metrics:
    stroke_amplitude_deg: 68.28985488980761
    mean_lift_N: 0.019301649032195927
    mean_lift_gf: 1.9682204455339924
    mean_drag_N: 0.012151124442188995
    lift_to_drag: 1.588466081803931
    lift_coefficient: 1.4201750634168735
    aero_power_W: 0.04819842804466042
    damping_power_W: 0.0008863299074432955
    input_power_W: 0.049079711013055714
    rotation_amplitude_deg: 66.78839006660453
    alpha_midstroke_deg: 24.807041509404254
    flip_phase_deg: -12.995526940218488
    flip_duration: 0.158
    floquet_multipliers:
    - [0.006035471963618616, 0.34628288112167804]
    - [0.006035471963618616, -0.34628288112167804]
    - [6.442931181355663e-05, 0.0]
    - [1.1341959334159335e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010283147442863493}
  stable: true
  collocation_multipliers:
  - [0.006035471963618616, 0.34628288112167804]
  - [0.006035471963618616, -0.34628288112167804]
  - [6.442931181355663e-05, 0.0]
  - [1.1341959334159335e-06, 0.0]
  arclength: 4.86441899406959
  newton_iterations: 7
- parameter: 7.438261717023052
  frequency_hz: 7.43826171702
  initial_state: [1.0731145196757939, -1.0518326949752876, 25.202238671983476, 26.298510320485175]
  metrics:
    stroke_amplitude_deg: 68.34014994837702
    mean_lift_N: 0.019335685995001253
    mean_lift_gf: 1.9716912498153043
    mean_drag_N: 0.012165781226111259
    lift_to_drag: 1.589350131786138
    lift_coefficient: 1.419637265251458
    aero_power_W: 0.04831213335429348
    damping_power_W: 0.0008878289440506648
    input_power_W: 0.049197004195172776
    rotation_amplitude_deg: 66.79252993468191
    alpha_midstroke_deg: 24.855133416976173
    flip_phase_deg: -13.006627799773808
    flip_duration: 0.15775
    floquet_multipliers:
    - [-0.1254887087383283, 0.19686489247666109]
    - [-0.1254887087383283, -0.19686489247666109]
    - [0.0006034266376012864, 0.0]
    - [2.576104312554698e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.0127709395268956e-05}
  stable: true
  collocation_multipliers:
  - [-0.1254887087383283, 0.19686489247666109]
  - [-0.1254887087383283, -0.19686489247666109]
  - [0.0006034266376012864, 0.0]
  - [2.576104312554698e-07, 0.0]
  arclength: 4.872296862841874
  newton_iterations: 3
- parameter: 7.440645006373116
  frequency_hz: 7.44064500637
  initial_state: [1.0735939006718367, -1.0529777441090076, 25.25093065865238, 26.27397430674628]
  metrics:
    stroke_amplitude_deg: 68.3876535043485
    mean_lift_N: 0.0193667573971784
    mean_lift_gf: 1.9748596510713037
    mean_drag_N: 0.012176933682082489
    lift_to_drag: 1.5904461585165104
    lift_coefficient: 1.4190343506760885
    aero_power_W: 0.04840666021727379
    damping_power_W: 0.0008889781547688747
    input_power_W: 0.04929799702129717
    rotation_amplitude_deg: 66.7931602114175
    alpha_midstroke_deg: 24.817874737613884
    flip_phase_deg: -13.015696913981275
    flip_duration: 0.1575
    floquet_multipliers:
    - [-0.12380076903618832, 0.18539389466026318]
    - [-0.12380076903618832, -0.18539389466026318]
    - [0.00115469142373121, 0.0]
    - [1.4521484246223832e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.784472792031516e-05}
  stable: true
  collocation_multipliers:
  - [-0.12380076903618832, 0.18539389466026318]
  - [-0.12380076903618832, -0.18539389466026318]
  - [0.00115469142373121, 0.0]
  - [1.4521484246223832e-07, 0.0]
  arclength: 4.882538092245843
  newton_iterations: 2
- parameter: 7.443941868788658
  frequency_hz: 7.44394186879
  initial_state: [1.0742313498447318, -1.0544088127315632, 25.319683312583532, 26.24948020099013]
  metrics:
    stroke_amplitude_deg: 68.45261659552142
    mean_lift_N: 0.019410286509732796
    mean_lift_gf: 1.9792983852521295
    mean_drag_N: 0.012193845684183618
    lift_to_drag: 1.5918100829264612
    lift_coefficient: 1.4182685214641628
    aero_power_W: 0.04854275459469073
    damping_power_W: 0.0008905743084272994
    input_power_W: 0.049441386951886004
    rotation_amplitude_deg: 66.7925978609685
    alpha_midstroke_deg: 24.843492883623544
    flip_phase_deg: -13.025286179551182
    flip_duration: 0.15725
    floquet_multipliers:
    - [-0.10246499519178373, 0.23534631898043254]
    - [-0.10246499519178373, -0.23534631898043254]
    - [4.301372189759671e-05, 0.0]
    - [2.965921235157421e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001629818511325141}
  stable: true
  collocation_multipliers:
  - [-0.10246499519178373, 0.23534631898043254]
  - [-0.10246499519178373, -0.23534631898043254]
  - [4.301372189759671e-05, 0.0]
  - [2.965921235157421e-06, 0.0]
  arclength: 4.895851690471003
  newton_iterations: 3
- parameter: 7.446634614729186
  frequency_hz: 7.44663461473
  initial_state: [1.0746516691210086, -1.0554395148706943, 25.38359300823428, 26.196896986949646]
  metrics:
    stroke_amplitude_deg: 68.50465436287406
    mean_lift_N: 0.019448338128523753
    mean_lift_gf: 1.983178570513249
    mean_drag_N: 0.012212499036128168
    lift_to_drag: 1.5924945476752828
    lift_coefficient: 1.417864794879718
    aero_power_W: 0.048676284380636654
    damping_power_W: 0.0008921624623266872
    input_power_W: 0.049576157760091305
    rotation_amplitude_deg: 66.79767719865123
    alpha_midstroke_deg: 24.830608039906224
    flip_phase_deg: -13.032065414460792
    flip_duration: 0.157
    floquet_multipliers:
    - [0.10941260514198747, 0.3798024333073335]
    - [0.10941260514198747, -0.3798024333073335]
    - [0.004670825813550197, 0.0]
    - [1.1548719192058361e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00015553680390638827}
  stable: true
  collocation_multipliers:
  - [0.10941260514198747, 0.3798024333073335]
  - [0.10941260514198747, -0.3798024333073335]
  - [0.004670825813550197, 0.0]
  - [1.1548719192058361e-08, 0.0]
  arclength: 4.904505529317357
  newton_iterations: 5
- parameter: 7.447779131399194
  frequency_hz: 7.4477791314
  initial_state: [1.074682012304983, -1.0559933084968698, 25.42779383404525, 26.09181008551466]
  metrics:
    stroke_amplitude_deg: 68.52862077466338
    mean_lift_N: 0.01946951281700155
    mean_lift_gf: 1.9853377878278058
    mean_drag_N: 0.012229513375120845
    lift_to_drag: 1.592010427545664
    lift_coefficient: 1.4179799674775342
    aero_power_W: 0.04877764088766472
    damping_power_W: 0.0008936524681064039
    input_power_W: 0.049669119623026656
    rotation_amplitude_deg: 66.80269010567207
    alpha_midstroke_deg: 24.799804935677685
    flip_phase_deg: -13.0383903419232
    flip_duration: 0.157
    floquet_multipliers:
    - [0.3553900374996659, 0.2850830159565773]
    - [0.3553900374996659, -0.2850830159565773]
    - [0.010056456840764994, 0.0]
    - [4.027289713770093e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.376426965009122e-05}
  stable: true
  collocation_multipliers:
  - [0.3553900374996659, 0.2850830159565773]
  - [0.3553900374996659, -0.2850830159565773]
  - [0.010056456840764994, 0.0]
  - [4.027289713770093e-09, 0.0]
  arclength: 4.915755519817617
  newton_iterations: 3
- parameter: 7.448299438520873
  frequency_hz: 7.44829943852
  initial_state: [1.074668120995433, -1.056267222485934, 25.450901375752505, 26.028069552687924]
  metrics:
    stroke_amplitude_deg: 68.53978487026409
    mean_lift_N: 0.019480056218463028
    mean_lift_gf: 1.986412915568826
    mean_drag_N: 0.012238814562425836
    lift_to_drag: 1.5916620126158623
    lift_coefficient: 1.4180875600505893
    aero_power_W: 0.04883178371593712
    damping_power_W: 0.0008944872015821875
    input_power_W: 0.04971774205049946
    rotation_amplitude_deg: 66.8048649145203
    alpha_midstroke_deg: 24.82589484172103
    flip_phase_deg: -13.042014547174373
    flip_duration: 0.157
    floquet_multipliers:
    - [0.26268766624654855, 0.3537215636106594]
    - [0.26268766624654855, -0.3537215636106594]
    - [0.00716352931046476, 0.0]
    - [6.002959475136633e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00017154574339241346}
  stable: true
  collocation_multipliers:
  - [0.26268766624654855, 0.3537215636106594]
  - [0.26268766624654855, -0.3537215636106594]
  - [0.00716352931046476, 0.0]
  - [6.002959475136633e-09, 0.0]
  arclength: 4.923068013642786
  newton_iterations: 2
- parameter: 7.448927885378726
  frequency_hz: 7.44892788538
  initial_state: [1.074711065435469, -1.0565489295519055, 25.47237829452587, 25.985684377141656]
  metrics:
    stroke_amplitude_deg: 68.55273565720523
    mean_lift_N: 0.01949091649295556
    mean_lift_gf: 1.9875203553665686
    mean_drag_N: 0.012246641531811752
    lift_to_drag: 1.591531559270854
    lift_coefficient: 1.418102790467381
    aero_power_W: 0.04888021882467261
    damping_power_W: 0.0008951799221153408
    input_power_W: 0.04976295332990245
    rotation_amplitude_deg: 66.8059647270804
    alpha_midstroke_deg: 24.83991270067779
    flip_phase_deg: -13.044742051406518
    flip_duration: 0.157
    floquet_multipliers:
    - [0.09907459431348584, 0.37844077851562224]
    - [0.09907459431348584, -0.37844077851562224]
    - [0.004179101828336886, 0.0]
    - [1.2873179627895503e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0002500940167878284}
  stable: true
  collocation_multipliers:
  - [0.09907459431348584, 0.37844077851562224]
  - [0.09907459431348584, -0.37844077851562224]
  - [0.004179101828336886, 0.0]
  - [1.2873179627895503e-08, 0.0]
  arclength: 4.927821134629146
  newton_iterations: 3
- parameter: 7.452715303770032
  frequency_hz: 7.45271530377
  initial_state: [1.0753141859467772, -1.057620522740027, 25.55417884874775, 25.960943993130275]
  metrics:
    stroke_amplitude_deg: 68.62213665403604
    mean_lift_N: 0.019542307889698244
    mean_lift_gf: 1.9927608194131783
    mean_drag_N: 0.012269931580593862
    lift_to_drag: 1.5926990106942716
    lift_coefficient: 1.4175255224847847
    aero_power_W: 0.04905074171457798
    damping_power_W: 0.0008968910373937227
    input_power_W: 0.049937994356973436
    rotation_amplitude_deg: 66.81184621461409
    alpha_midstroke_deg: 24.80564796189441
    flip_phase_deg: -13.0481394789096
    flip_duration: 0.1565
    floquet_multipliers:
    - [-0.07889190684687598, 0.11228223712338041]
    - [-0.07889190684687598, -0.11228223712338041]
    - [0.03211436070792936, 0.0]
    - [1.3446433277124558e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00019300725073918395}
  stable: true
  collocation_multipliers:
  - [-0.07889190684687598, 0.11228223712338041]
  - [-0.07889190684687598, -0.11228223712338041]
  - [0.03211436070792936, 0.0]
  - [1.3446433277124558e-08, 0.0]
  arclength: 4.934000191911414
  newton_iterations: 5
- parameter: 7.454770481733642
  frequency_hz: 7.45477048173
  initial_state: [1.0756444576908617, -1.0578458270846696, 25.59169684651113, 25.98450260700846]
  metrics:
    stroke_amplitude_deg: 68.6559810630521
    mean_lift_N: 0.019568375202006952
    mean_lift_gf: 1.9954189455121731
    mean_drag_N: 0.012280355258928732
    lift_to_drag: 1.5934697970385903
    lift_coefficient: 1.4172355232695801
    aero_power_W: 0.04912884530010922
    damping_power_W: 0.000897350043801373
    input_power_W: 0.05002089857100776
    rotation_amplitude_deg: 66.8122428860287
    alpha_midstroke_deg: 24.84666808981315
    flip_phase_deg: -13.044750538327104
    flip_duration: 0.15675
    floquet_multipliers:
    - [-0.049095610553814235, 0.0937220765612319]
    - [-0.049095610553814235, -0.0937220765612319]
    - [0.10241298801622462, 0.0]
    - [7.031817528707415e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010589119856194575}
  stable: true
  collocation_multipliers:
  - [-0.049095610553814235, 0.0937220765612319]
  - [-0.049095610553814235, -0.0937220765612319]
  - [0.10241298801622462, 0.0]
  - [7.031817528707415e-09, 0.0]
  arclength: 4.942032966378362
  newton_iterations: 2
- parameter: 7.457584738541808
  frequency_hz: 7.45758473854
  initial_state: [1.0760321005435176, -1.0576909909977141, 25.6397346924302, 26.026203415262597]
  metrics:
    stroke_amplitude_deg: 68.69706170048065
    mean_lift_N: 0.019603091627799475
    mean_lift_gf: 1.998959035735901
    mean_drag_N: 0.012295044890668573
    lift_to_drag: 1.5943895937035093
    lift_coefficient: 1.4169822942452994
    aero_power_W: 0.04923277327533558
    damping_power_W: 0.0008976380690583735
    input_power_W: 0.05013094832099119
    rotation_amplitude_deg: 66.81192794729681
    alpha_midstroke_deg: 24.805690228288054
    flip_phase_deg: -13.03489879525034
    flip_duration: 0.15675
    floquet_multipliers:
    - [0.27390596169973835, 0.0]
    - [-0.020659175893015996, 0.08785049565987578]
    - [-0.020659175893015996, -0.08785049565987578]
    - [3.514748322136689e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0711478940984617e-05}
  stable: true
  collocation_multipliers:
  - [0.27390596169973835, 0.0]
  - [-0.020659175893015996, 0.08785049565987578]
  - [-0.020659175893015996, -0.08785049565987578]
  - [3.514748322136689e-09, 0.0]
  arclength: 4.952475573185395
  newton_iterations: 3
- parameter: 7.46173746120321
  frequency_hz: 7.4617374612
  initial_state: [1.0764324981592348, -1.056328833944642, 25.705424889127443, 26.090736683231068]
  metrics:
    stroke_amplitude_deg: 68.74577845024758
    mean_lift_N: 0.019653342256667736
    mean_lift_gf: 2.0040831738328313
    mean_drag_N: 0.012318834304838128
    lift_to_drag: 1.5953897723057315
    lift_coefficient: 1.417023299853498
    aero_power_W: 0.049386162235801154
    damping_power_W: 0.0008973794388318912
    input_power_W: 0.05029140649635598
    rotation_amplitude_deg: 66.81015142173592
    alpha_midstroke_deg: 24.83037777834049
    flip_phase_deg: -13.008895780555406
    flip_duration: 0.15725
    floquet_multipliers:
    - [0.09571185411640715, 0.0]
    - [-0.02600012329981076, 0.07832503453518003]
    - [-0.02600012329981076, -0.07832503453518003]
    - [1.190069378732182e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00015638500234639254}
  stable: true
  collocation_multipliers:
  - [0.09571185411640715, 0.0]
  - [-0.02600012329981076, 0.07832503453518003]
  - [-0.02600012329981076, -0.07832503453518003]
  - [1.190069378732182e-08, 0.0]
  arclength: 4.966050962034537
  newton_iterations: 3
- parameter: 7.465313685932571
  frequency_hz: 7.46531368593
  initial_state: [1.07661532896123, -1.0547761603045176, 25.768449844568774, 26.071851459678935]
  metrics:
    stroke_amplitude_deg: 68.78328969516292
    mean_lift_N: 0.019698376254230307
    mean_lift_gf: 2.0086753635778076
    mean_drag_N: 0.012344787703451833
    lift_to_drag: 1.5956836786040698
    lift_coefficient: 1.4173626741355083
    aero_power_W: 0.049541328817154125
    damping_power_W: 0.0008973204130897139
    input_power_W: 0.050447397039419216
    rotation_amplitude_deg: 66.8124015686954
    alpha_midstroke_deg: 24.81933224705535
    flip_phase_deg: -12.986883336908152
    flip_duration: 0.15775
    floquet_multipliers:
    - [0.01242267751945536, 0.44751479535909877]
    - [0.01242267751945536, -0.44751479535909877]
    - [0.03669641122224589, 0.0]
    - [1.0543340251218802e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00017340456968556513}
  stable: true
  collocation_multipliers:
  - [0.01242267751945536, 0.44751479535909877]
  - [0.01242267751945536, -0.44751479535909877]
  - [0.03669641122224589, 0.0]
  - [1.0543340251218802e-09, 0.0]
  arclength: 4.97487496478648
  newton_iterations: 5
- parameter: 7.466974944531206
  frequency_hz: 7.46697494453
  initial_state: [1.0766660165007806, -1.0549858407885084, 25.819456905606675, 25.976929174001576]
  metrics:
    stroke_amplitude_deg: 68.81123334433855
    mean_lift_N: 0.01972548787608183
    mean_lift_gf: 2.01143997961402
    mean_drag_N: 0.012364625018561178
    lift_to_drag: 1.5953163032822169
    lift_coefficient: 1.4175299792558156
    aero_power_W: 0.04966030683015074
    damping_power_W: 0.0008986229831925245
    input_power_W: 0.050559201996535366
    rotation_amplitude_deg: 66.81626882438268
    alpha_midstroke_deg: 24.854333179635503
    flip_phase_deg: -12.988572070434346
    flip_duration: 0.15775
    floquet_multipliers:
    - [0.09959744176800069, 0.49320119272521756]
    - [0.09959744176800069, -0.49320119272521756]
    - [0.039620217439580836, 0.0]
    - [7.741018297620533e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.383455065592066e-06}
  stable: true
  collocation_multipliers:
  - [0.09959744176800069, 0.49320119272521756]
  - [0.09959744176800069, -0.49320119272521756]
  - [0.039620217439580836, 0.0]
  - [7.741018297620533e-10, 0.0]
  arclength: 4.986346168364006
  newton_iterations: 3
- parameter: 7.472558779014279
  frequency_hz: 7.47255877901
  initial_state: [1.0768326750728185, -1.0527262945378433, 25.925067589699793, 25.816396407810178]
  metrics:
    stroke_amplitude_deg: 68.86890889344531
    mean_lift_N: 0.019797130230764716
    mean_lift_gf: 2.0187454666746256
    mean_drag_N: 0.012408127238649033
    lift_to_drag: 1.5954970359346654
    lift_coefficient: 1.4181746778463507
    aero_power_W: 0.04992198761289986
    damping_power_W: 0.0008989362226485404
    input_power_W: 0.050819070245331666
    rotation_amplitude_deg: 66.81835213226368
    alpha_midstroke_deg: 24.790353959528954
    flip_phase_deg: -12.965226436513724
    flip_duration: 0.1585
    floquet_multipliers:
    - [0.05494177511773753, 0.0]
    - [-0.020390786929826786, 0.04359184725897473]
    - [-0.020390786929826786, -0.04359184725897473]
    - [5.964643630881921e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.647430399224774e-05}
  stable: true
  collocation_multipliers:
  - [0.05494177511773753, 0.0]
  - [-0.020390786929826786, 0.04359184725897473]
  - [-0.020390786929826786, -0.04359184725897473]
  - [5.964643630881921e-08, 0.0]
  arclength: 5.001258733014788
  newton_iterations: 5
- parameter: 7.478089359744418
  frequency_hz: 7.47808935974
  initial_state: [1.0770282625704835, -1.049700709695679, 26.001667127384795, 25.60104804740913]
  metrics:
    stroke_amplitude_deg: 68.91360025895882
    mean_lift_N: 0.019858908188241507
    mean_lift_gf: 2.025045065159
    mean_drag_N: 0.012439398186666565
    lift_to_drag: 1.5964524883147244
    lift_coefficient: 1.4186548901498766
    aero_power_W: 0.050120164360035024
    damping_power_W: 0.0008978150136962444
    input_power_W: 0.05102709412441525
    rotation_amplitude_deg: 66.8136221656411
    alpha_midstroke_deg: 24.82334342263224
    flip_phase_deg: -12.946231056395003
    flip_duration: 0.1595
    floquet_multipliers:
    - [-0.13912351950315766, 0.2002399231417351]
    - [-0.13912351950315766, -0.2002399231417351]
    - [0.004624161921728801, 0.0]
    - [2.6763339867807028e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00017862570542932345}
  stable: true
  collocation_multipliers:
  - [-0.13912351950315766, 0.2002399231417351]
  - [-0.13912351950315766, -0.2002399231417351]
  - [0.004624161921728801, 0.0]
  - [2.6763339867807028e-08, 0.0]
  arclength: 5.020645067060807
  newton_iterations: 4
- parameter: 7.482852398398439
  frequency_hz: 7.4828523984
  initial_state: [1.0771770066600617, -1.050484617826017, 26.146041870958374, 25.27329411120399]
  metrics:
    stroke_amplitude_deg: 68.99397618502844
    mean_lift_N: 0.019935632591369754
    mean_lift_gf: 2.0328687769390927
    mean_drag_N: 0.012494174427562316
    lift_to_drag: 1.5955942272897585
    lift_coefficient: 1.4190114047637201
    aero_power_W: 0.05045679366056052
    damping_power_W: 0.0009016137872607453
    input_power_W: 0.05134486253202139
    rotation_amplitude_deg: 66.82777305657399
    alpha_midstroke_deg: 24.84467056157488
    flip_phase_deg: -12.95962180130378
    flip_duration: 0.15975
    floquet_multipliers:
    - [-0.11014356324636723, 0.15683638850521645]
    - [-0.11014356324636723, -0.15683638850521645]
    - [0.0012564284631812138, 0.0]
    - [1.5703479945937558e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00026380274738159893}
  stable: true
  collocation_multipliers:
  - [-0.11014356324636723, 0.15683638850521645]
  - [-0.11014356324636723, -0.15683638850521645]
  - [0.0012564284631812138, 0.0]
  - [1.5703479945937558e-07, 0.0]
  arclength: 5.04584730132063
  newton_iterations: 5
- parameter: 7.4912122317657355
  frequency_hz: 7.49121223177
  initial_state: [1.0777638423260152, -1.0486738421362325, 26.274493312260713, 24.77017205157705]
  metrics:
    stroke_amplitude_deg: 69.0861014806572
    mean_lift_N: 0.020031163088856652
    mean_lift_gf: 2.0426101766512166
    mean_drag_N: 0.012535944206432635
    lift_to_drag: 1.5978982323946493
    lift_coefficient: 1.4188391497683068
    aero_power_W: 0.05076231651585318
    damping_power_W: 0.000901687330520256
    input_power_W: 0.05167084179235418
    rotation_amplitude_deg: 66.82833644452613
    alpha_midstroke_deg: 24.843881514821128
    flip_phase_deg: -12.97505057553707
    flip_duration: 0.16050000000000003
    floquet_multipliers:
    - [0.04543797528382915, 0.36904612510084916]
    - [0.04543797528382915, -0.36904612510084916]
    - [0.0005462060829675042, 0.0]
    - [9.589346350753655e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013233664758587003}
  stable: true
  collocation_multipliers:
  - [0.04543797528382915, 0.36904612510084916]
  - [0.04543797528382915, -0.36904612510084916]
  - [0.0005462060829675042, 0.0]
  - [9.589346350753655e-08, 0.0]
  arclength: 5.078610205858401
  newton_iterations: 4
- parameter: 7.494443840423712
  frequency_hz: 7.49444384042
  initial_state: [1.077911370941067, -1.049470644166973, 26.370088926829016, 24.546266214747188]
  metrics:
    stroke_amplitude_deg: 69.14226092194352
    mean_lift_N: 0.020082322343931654
    mean_lift_gf: 2.0478269688356017
    mean_drag_N: 0.01257037839582237
    lift_to_drag: 1.5975909166430342
    lift_coefficient: 1.4189285670759988
    aero_power_W: 0.05098194110284091
    damping_power_W: 0.0009042498874234672
    input_power_W: 0.0518804497083904
    rotation_amplitude_deg: 66.83339968997375
    alpha_midstroke_deg: 24.82412500973149
    flip_phase_deg: -12.988378840899058
    flip_duration: 0.16050000000000003
    floquet_multipliers:
    - [-0.08560443122614883, 0.2485475663362939]
    - [-0.08560443122614883, -0.2485475663362939]
    - [7.224639793250859e-05, 0.0]
    - [1.4193338344548281e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011066368750180357}
  stable: true
  collocation_multipliers:
  - [-0.08560443122614883, 0.2485475663362939]
  - [-0.08560443122614883, -0.2485475663362939]
  - [7.224639793250859e-05, 0.0]
  - [1.4193338344548281e-06, 0.0]
  arclength: 5.0999060938079515
  newton_iterations: 4
- parameter: 7.501252407437158
  frequency_hz: 7.50125240744
  initial_state: [1.078536348970436, -1.049786578997394, 26.494883710830454, 24.08364946244843]
  metrics:
    stroke_amplitude_deg: 69.2366990913117
    mean_lift_N: 0.020165963788530472
    mean_lift_gf: 2.056356022549033
    mean_drag_N: 0.012607111483038294
    lift_to_drag: 1.5995705134885114
    lift_coefficient: 1.4183757158255004
    aero_power_W: 0.05126345957611289
    damping_power_W: 0.0009058694798131548
    input_power_W: 0.05217677201091791
    rotation_amplitude_deg: 66.83434914781203
    alpha_midstroke_deg: 24.77888105269365
    flip_phase_deg: -13.020902511490338
    flip_duration: 0.16075
    floquet_multipliers:
    - [0.06034655872309948, 0.35971554889895174]
    - [0.06034655872309948, -0.35971554889895174]
    - [0.00447903736949282, 0.0]
    - [1.1772983111385357e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00014264882063431576}
  stable: true
  collocation_multipliers:
  - [0.06034655872309948, 0.35971554889895174]
  - [0.06034655872309948, -0.35971554889895174]
  - [0.00447903736949282, 0.0]
  - [1.1772983111385357e-08, 0.0]
  arclength: 5.127590748142367
  newton_iterations: 4
- parameter: 7.5030369673061985
  frequency_hz: 7.50303696731
  initial_state: [1.078558595830569, -1.0505256201417628, 26.562942800704267, 23.955334199621493]
  metrics:
    stroke_amplitude_deg: 69.27288183222652
    mean_lift_N: 0.02019905448764511
    mean_lift_gf: 2.0597303347876297
    mean_drag_N: 0.012633024751626483
    lift_to_drag: 1.5989088032970498
    lift_coefficient: 1.4185443852379225
    aero_power_W: 0.05142063665666599
    damping_power_W: 0.000908038039130645
    input_power_W: 0.052321815751989784
    rotation_amplitude_deg: 66.84376437548981
    alpha_midstroke_deg: 24.83898681815257
    flip_phase_deg: -13.028216175528895
    flip_duration: 0.16075
    floquet_multipliers:
    - [0.09380494955591867, 0.36502557493401777]
    - [0.09380494955591867, -0.36502557493401777]
    - [0.0037136264168977093, 0.0]
    - [1.3045458482084362e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001310914712777662}
  stable: true
  collocation_multipliers:
  - [0.09380494955591867, 0.36502557493401777]
  - [0.09380494955591867, -0.36502557493401777]
  - [0.0037136264168977093, 0.0]
  - [1.3045458482084362e-08, 0.0]
  arclength: 5.145585773459738
  newton_iterations: 3
- parameter: 7.503732204552638
  frequency_hz: 7.50373220455
  initial_state: [1.0785808270041393, -1.0507590902530726, 26.5869023926191, 23.901067665665213]
  metrics:
    stroke_amplitude_deg: 69.28634898971154
    mean_lift_N: 0.020211219903063304
    mean_lift_gf: 2.060970861921584
    mean_drag_N: 0.012641976576069854
    lift_to_drag: 1.5987389140809958
    lift_coefficient: 1.4185841125553447
    aero_power_W: 0.05147636917811131
    damping_power_W: 0.0009087889096617696
    input_power_W: 0.05237370208659162
    rotation_amplitude_deg: 66.8463097916852
    alpha_midstroke_deg: 24.78293449487774
    flip_phase_deg: -13.031536889764162
    flip_duration: 0.16075
    floquet_multipliers:
    - [0.035682496998631914, 0.33842931311940727]
    - [0.035682496998631914, -0.33842931311940727]
    - [0.0022752851373858646, 0.0]
    - [2.5917341921264786e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0002187357533466584}
  stable: true
  collocation_multipliers:
  - [0.035682496998631914, 0.33842931311940727]
  - [0.035682496998631914, -0.33842931311940727]
  - [0.0022752851373858646, 0.0]
  - [2.5917341921264786e-08, 0.0]
  arclength: 5.151434156687883
  newton_iterations: 3
- parameter: 7.506382262242828
  frequency_hz: 7.50638226224
  initial_state: [1.0788379890428477, -1.0511365390986571, 26.639402949280093, 23.719290665039708]
  metrics:
    stroke_amplitude_deg: 69.32614655946726
    mean_lift_N: 0.020245054459064188
    mean_lift_gf: 2.0644210264528855
    mean_drag_N: 0.012657179689213902
    lift_to_drag: 1.59949174746381
    lift_coefficient: 1.4183259355284088
    aero_power_W: 0.05159375766609147
    damping_power_W: 0.0009097268462593837
    input_power_W: 0.05249551805058663
    rotation_amplitude_deg: 66.84900141690747
    alpha_midstroke_deg: 24.841609485996955
    flip_phase_deg: -13.0463428396792
    flip_duration: 0.16075
    floquet_multipliers:
    - [-0.15001261106926145, 0.05141324973949277]
    - [-0.15001261106926145, -0.05141324973949277]
    - [0.011235438083277318, 0.0]
    - [2.340187110573984e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015175508424447785}
  stable: true
  collocation_multipliers:
  - [-0.15001261106926145, 0.05141324973949277]
  - [-0.15001261106926145, -0.05141324973949277]
  - [0.011235438083277318, 0.0]
  - [2.340187110573984e-08, 0.0]
  arclength: 5.159037054884473
  newton_iterations: 4
- parameter: 7.508201045760936
  frequency_hz: 7.50820104576
  initial_state: [1.079077319403266, -1.0513246664032638, 26.66450264886997, 23.600603096105413]
  metrics:
    stroke_amplitude_deg: 69.35091108953574
    mean_lift_N: 0.020264700109630676
    mean_lift_gf: 2.0664243252926
    mean_drag_N: 0.012662070573629372
    lift_to_drag: 1.6004254589952216
    lift_coefficient: 1.4180012842148835
    aero_power_W: 0.05164691076773571
    damping_power_W: 0.0009098605697267577
    input_power_W: 0.05255734853566816
    rotation_amplitude_deg: 66.84918515503676
    alpha_midstroke_deg: 24.807807781822568
    flip_phase_deg: -13.057971529877097
    flip_duration: 0.16075
    floquet_multipliers:
    - [-0.1640608245400358, 0.01448524521408287]
    - [-0.1640608245400358, -0.01448524521408287]
    - [0.019715356901777743, 0.0]
    - [1.219317968795692e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0982255037036866e-05}
  stable: true
  collocation_multipliers:
  - [-0.1640608245400358, 0.01448524521408287]
  - [-0.1640608245400358, -0.01448524521408287]
  - [0.019715356901777743, 0.0]
  - [1.219317968795692e-08, 0.0]
  arclength: 5.168920822540039
  newton_iterations: 3
- parameter: 7.510878030612035
  frequency_hz: 7.51087803061
  initial_state: [1.0794160345290917, -1.0518033714912116, 26.709135117981948, 23.42049965910274]
  metrics:
    stroke_amplitude_deg: 69.39070774361578
    mean_lift_N: 0.020296201138275915
    mean_lift_gf: 2.069636536256103
    mean_drag_N: 0.012672285010322169
    lift_to_drag: 1.6016212641795626
    lift_coefficient: 1.417565960695853
    aero_power_W: 0.05174270429532956
    damping_power_W: 0.0009104659735108431
    input_power_W: 0.05266297391131803
    rotation_amplitude_deg: 66.84797214635697
    alpha_midstroke_deg: 24.77300323377169
    flip_phase_deg: -13.075831164541128
    flip_duration: 0.16050000000000003
    floquet_multipliers:
    - [-0.05407700915895818, 0.26802139839295364]
    - [-0.05407700915895818, -0.26802139839295364]
    - [0.0012062271454226822, 0.0]
    - [7.550913327947277e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001861581629274432}
  stable: true
  collocation_multipliers:
  - [-0.05407700915895818, 0.26802139839295364]
  - [-0.05407700915895818, -0.26802139839295364]
  - [0.0012062271454226822, 0.0]
  - [7.550913327947277e-08, 0.0]
  arclength: 5.181769720492274
  newton_iterations: 4
- parameter: 7.513649736190521
  frequency_hz: 7.51364973619
  initial_state: [1.0795626313079822, -1.0527147518294158, 26.79518171224953, 23.21474451209639]
  metrics:
    stroke_amplitude_deg: 69.44259644128158
    mean_lift_N: 0.02034151839821553
    mean_lift_gf: 2.0742576107249193
    mean_drag_N: 0.012702917158540373
    lift_to_drag: 1.6013265413243762
    lift_coefficient: 1.4175622728287474
    aero_power_W: 0.05193957331368485
    damping_power_W: 0.0009129326834009193
    input_power_W: 0.052850965165388536
    rotation_amplitude_deg: 66.85477938670101
    alpha_midstroke_deg: 24.81859917683967
    flip_phase_deg: -13.090514398096719
    flip_duration: 0.16050000000000003
    floquet_multipliers:
    - [0.025465995256664157, 0.3246082811267434]
    - [0.025465995256664157, -0.3246082811267434]
    - [0.004242067999181881, 0.0]
    - [1.4863364455538475e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.915427736112747e-05}
  stable: true
  collocation_multipliers:
  - [0.025465995256664157, 0.3246082811267434]
  - [0.025465995256664157, -0.3246082811267434]
  - [0.004242067999181881, 0.0]
  - [1.4863364455538475e-08, 0.0]
  arclength: 5.19847328783018
  newton_iterations: 4
- parameter: 7.5207031069013235
  frequency_hz: 7.5207031069
  initial_state: [1.0803923178326522, -1.0547041284481535, 26.94074521591148, 22.73602957914182]
  metrics:
    stroke_amplitude_deg: 69.55951340453794
    mean_lift_N: 0.02043348542126721
    mean_lift_gf: 2.0836356371714304
    mean_drag_N: 0.012741835042378446
    lift_to_drag: 1.6036532691960677
    lift_coefficient: 1.4165276753305007
    aero_power_W: 0.05225556093795714
    damping_power_W: 0.0009159802084729694
    input_power_W: 0.05318191185993813
    rotation_amplitude_deg: 66.8578152210739
    alpha_midstroke_deg: 25.053266817845714
    flip_phase_deg: -13.139105018654762
    flip_duration: 0.16025
    floquet_multipliers:
    - [-0.060454412997026086, 0.2627533084652489]
    - [-0.060454412997026086, -0.2627533084652489]
    - [0.0007623467046106218, 0.0]
    - [1.194706381598755e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00019500452588718965}
  stable: true
  collocation_multipliers:
  - [-0.060454412997026086, 0.2627533084652489]
  - [-0.060454412997026086, -0.2627533084652489]
  - [0.0007623467046106218, 0.0]
  - [1.194706381598755e-07, 0.0]
  arclength: 5.220187925369458
  newton_iterations: 5
- parameter: 7.525892892580272
  frequency_hz: 7.52589289258
  initial_state: [1.0806397386273474, -1.0564687620420405, 27.102572251143027, 22.369745370920693]
  metrics:
    stroke_amplitude_deg: 69.65619967252648
    mean_lift_N: 0.02051865207854726
    mean_lift_gf: 2.0923202192947907
    mean_drag_N: 0.012798379509033994
    lift_to_drag: 1.6032226629991522
    lift_coefficient: 1.4165300091472368
    aero_power_W: 0.052626746284990936
    damping_power_W: 0.0009207123277418558
    input_power_W: 0.053535088623424806
    rotation_amplitude_deg: 66.87073952770074
    alpha_midstroke_deg: 25.02199301863809
    flip_phase_deg: -13.165640635275743
    flip_duration: 0.16025
    floquet_multipliers:
    - [-0.13724866706006417, 0.16288398253400585]
    - [-0.13724866706006417, -0.16288398253400585]
    - [0.0014617161738657272, 0.0]
    - [9.353898721976951e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00023106320781492932}
  stable: true
  collocation_multipliers:
  - [-0.13724866706006417, 0.16288398253400585]
  - [-0.13724866706006417, -0.16288398253400585]
  - [0.0014617161738657272, 0.0]
  - [9.353898721976951e-08, 0.0]
  arclength: 5.248416954170519
  newton_iterations: 4
- parameter: 7.529151055588618
  frequency_hz: 7.52915105559
  initial_state: [1.0811811456342422, -1.0575632358290454, 27.15353546088949, 22.167022774113697]
  metrics:
    stroke_amplitude_deg: 69.70982001087826
    mean_lift_N: 0.020556133370224668
    mean_lift_gf: 2.0961422473754716
    mean_drag_N: 0.01280677155881585
    lift_to_drag: 1.6050987773006975
    lift_coefficient: 1.4157092001166116
    aero_power_W: 0.052729176884046214
    damping_power_W: 0.0009215173669315474
    input_power_W: 0.05365392914384669
    rotation_amplitude_deg: 66.87324300752819
    alpha_midstroke_deg: 25.05668830921452
    flip_phase_deg: -13.192530543443947
    flip_duration: 0.15975
    floquet_multipliers:
    - [-0.19342552067413457, 0.11970925806955594]
    - [-0.19342552067413457, -0.11970925806955594]
    - [0.00951089443927277, 0.0]
    - [1.2896141163400885e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.02918168444579e-05}
  stable: true
  collocation_multipliers:
  - [-0.19342552067413457, 0.11970925806955594]
  - [-0.19342552067413457, -0.11970925806955594]
  - [0.00951089443927277, 0.0]
  - [1.2896141163400885e-08, 0.0]
  arclength: 5.266765822891209
  newton_iterations: 4
- parameter: 7.530140418324547
  frequency_hz: 7.53014041832
  initial_state: [1.0813529511613298, -1.057948488862128, 27.170092952408666, 22.103176893511925]
  metrics:
    stroke_amplitude_deg: 69.72704024579508
    mean_lift_N: 0.020567943267113004
    mean_lift_gf: 2.097346521708535
    mean_drag_N: 0.012809617901218089
    lift_to_drag: 1.6056640741139643
    lift_coefficient: 1.4154509548867837
    aero_power_W: 0.05276244321606911
    damping_power_W: 0.0009218294067183958
    input_power_W: 0.053692038757138724
    rotation_amplitude_deg: 66.87338991471304
    alpha_midstroke_deg: 25.035226393429575
    flip_phase_deg: -13.201207915841911
    flip_duration: 0.15975
    floquet_multipliers:
    - [-0.13505433496569008, 0.19499253163268845]
    - [-0.13505433496569008, -0.19499253163268845]
    - [0.0006345111176230919, 0.0]
    - [1.757602459605857e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001446421952115328}
  stable: true
  collocation_multipliers:
  - [-0.13505433496569008, 0.19499253163268845]
  - [-0.13505433496569008, -0.19499253163268845]
  - [0.0006345111176230919, 0.0]
  - [1.757602459605857e-07, 0.0]
  arclength: 5.272729205225433
  newton_iterations: 3
- parameter: 7.5309935855300525
  frequency_hz: 7.53099358553
  initial_state: [1.0814698261868216, -1.0582710538314246, 27.187835058140116, 22.048274765735822]
  metrics:
    stroke_amplitude_deg: 69.74211193177267
    mean_lift_N: 0.020579163760970257
    mean_lift_gf: 2.098490693658921
    mean_drag_N: 0.012813872359404586
    lift_to_drag: 1.60600661406358
    lift_coefficient: 1.4152903640300916
    aero_power_W: 0.05280005329117486
    damping_power_W: 0.0009222279198255912
    input_power_W: 0.053731960165128496
    rotation_amplitude_deg: 66.87319386321435
    alpha_midstroke_deg: 25.02599757396938
    flip_phase_deg: -13.207655539865808
    flip_duration: 0.1595
    floquet_multipliers:
    - [-0.022212227969493153, 0.2896255280617366]
    - [-0.022212227969493153, -0.2896255280617366]
    - [0.0039045530832337552, 0.0]
    - [1.897969985462514e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001801340226244939}
  stable: true
  collocation_multipliers:
  - [-0.022212227969493153, 0.2896255280617366]
  - [-0.022212227969493153, -0.2896255280617366]
  - [0.0039045530832337552, 0.0]
  - [1.897969985462514e-08, 0.0]
  arclength: 5.276605403742678
  newton_iterations: 4
- parameter: 7.531929546635221
  frequency_hz: 7.53192954664
  initial_state: [1.0815252426281396, -1.0585810724089308, 27.21479104337364, 21.98687951774835]
  metrics:
    stroke_amplitude_deg: 69.75895030133101
    mean_lift_N: 0.020593716750748316
    mean_lift_gf: 2.0999746856213197
    mean_drag_N: 0.012822889097964288
    lift_to_drag: 1.6060122327672393
    lift_coefficient: 1.4152557707983346
    aero_power_W: 0.052860928885446856
    damping_power_W: 0.000922941529362728
    input_power_W: 0.05379117024063491
    rotation_amplitude_deg: 66.87230089123123
    alpha_midstroke_deg: 25.03619424995059
    flip_phase_deg: -13.212468624136013
    flip_duration: 0.15975
    floquet_multipliers:
    - [0.10480509737205433, 0.33157631216758315]
    - [0.10480509737205433, -0.33157631216758315]
    - [0.01302595365896228, 0.0]
    - [4.008991168561524e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001357067673498673}
  stable: true
  collocation_multipliers:
  - [0.10480509737205433, 0.33157631216758315]
  - [0.10480509737205433, -0.33157631216758315]
  - [0.01302595365896228, 0.0]
  - [4.008991168561524e-09, 0.0]
  arclength: 5.281644461815098
  newton_iterations: 3
- parameter: 7.532657425381606
  frequency_hz: 7.53265742538
  initial_state: [1.0815330717434852, -1.058810090919774, 27.23999055324702, 21.936590406636036]
  metrics:
    stroke_amplitude_deg: 69.7725244466753
    mean_lift_N: 0.02060641782270658
    mean_lift_gf: 2.1012698345211236
    mean_drag_N: 0.012832199381682043
    lift_to_drag: 1.605836786803845
    lift_coefficient: 1.415304104119469
    aero_power_W: 0.052919262957868876
    damping_power_W: 0.0009236673820212633
    input_power_W: 0.05384597593886207
    rotation_amplitude_deg: 66.87350910782077
    alpha_midstroke_deg: 25.0539667624687
    flip_phase_deg: -13.215294117195969
    flip_duration: 0.1595
    floquet_multipliers:
    - [0.10920288108779627, 0.3366493724013322]
    - [0.10920288108779627, -0.3366493724013322]
    - [0.01043318915957758, 0.0]
    - [4.837053336869619e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.65613106425502e-05}
  stable: true
  collocation_multipliers:
  - [0.10920288108779627, 0.3366493724013322]
  - [0.10920288108779627, -0.3366493724013322]
  - [0.01043318915957758, 0.0]
  - [4.837053336869619e-09, 0.0]
  arclength: 5.288195237309243
  newton_iterations: 2
- parameter: 7.533793572790094
  frequency_hz: 7.53379357279
  initial_state: [1.0815841815832277, -1.059227297040351, 27.27709392826321, 21.853156157408815]
  metrics:
    stroke_amplitude_deg: 69.7945438187461
    mean_lift_N: 0.02062564150264201
    mean_lift_gf: 2.1032301043314496
    mean_drag_N: 0.012845306115804951
    lift_to_drag: 1.6056948208703319
    lift_coefficient: 1.4153037503093546
    aero_power_W: 0.053004353695810205
    damping_power_W: 0.0009247692294742228
    input_power_W: 0.053926888223213156
    rotation_amplitude_deg: 66.87826039193443
    alpha_midstroke_deg: 25.019450510143372
    flip_phase_deg: -13.221416216143199
    flip_duration: 0.1595
    floquet_multipliers:
    - [0.035536354293683056, 0.32429157957415156]
    - [0.035536354293683056, -0.32429157957415156]
    - [0.003951679802889515, 0.0]
    - [1.4728946485537571e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.143947750188439e-05}
  stable: true
  collocation_multipliers:
  - [0.035536354293683056, 0.32429157957415156]
  - [0.035536354293683056, -0.32429157957415156]
  - [0.003951679802889515, 0.0]
  - [1.4728946485537571e-08, 0.0]
  arclength: 5.2967112454516325
  newton_iterations: 3
- parameter: 7.535942744007423
  frequency_hz: 7.53594274401
  initial_state: [1.0817875512731656, -1.060058820162072, 27.334627141662214, 21.7036260719635]
  metrics:
    stroke_amplitude_deg: 69.83492795957258
    mean_lift_N: 0.020658069492558127
    mean_lift_gf: 2.1065368390386245
    mean_drag_N: 0.012863057419778598
    lift_to_drag: 1.6059999437453882
    lift_coefficient: 1.4150824536328057
    aero_power_W: 0.05313271786512294
    damping_power_W: 0.0009263767691660883
    input_power_W: 0.05405383793157218
    rotation_amplitude_deg: 66.88164659411039
    alpha_midstroke_deg: 25.021251932679384
    flip_phase_deg: -13.235841370272958
    flip_duration: 0.1595
    floquet_multipliers:
    - [-0.07025331609970893, 0.2569841001924472]
    - [-0.07025331609970893, -0.2569841001924472]
    - [0.0003086835017742283, 0.0]
    - [2.707855604727788e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.724938909062092e-05}
  stable: true
  collocation_multipliers:
  - [-0.07025331609970893, 0.2569841001924472]
  - [-0.07025331609970893, -0.2569841001924472]
  - [0.0003086835017742283, 0.0]
  - [2.707855604727788e-07, 0.0]
  arclength: 5.307782056036738
  newton_iterations: 3
- parameter: 7.539183653983661
  frequency_hz: 7.53918365398
  initial_state: [1.0822722152841229, -1.061347203895648, 27.397615485032468, 21.508498610955435]
  metrics:
    stroke_amplitude_deg: 69.89216253057391
    mean_lift_N: 0.020699325441029936
    mean_lift_gf: 2.110743774992473
    mean_drag_N: 0.012876854376650995
    lift_to_drag: 1.607483072773042
    lift_coefficient: 1.4143704099081245
    aero_power_W: 0.053263417587190234
    damping_power_W: 0.000927723038373774
    input_power_W: 0.054195944497091544
    rotation_amplitude_deg: 66.88273269960082
    alpha_midstroke_deg: 25.0286526374381
    flip_phase_deg: -13.261054216259968
    flip_duration: 0.159
    floquet_multipliers:
    - [-0.1391757396940217, 0.18179097444557452]
    - [-0.1391757396940217, -0.18179097444557452]
    - [0.0013418010819006088, 0.0]
    - [8.74875297435433e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.863894839573964e-05}
  stable: true
  collocation_multipliers:
  - [-0.1391757396940217, 0.18179097444557452]
  - [-0.1391757396940217, -0.18179097444557452]
  - [0.0013418010819006088, 0.0]
  - [8.74875297435433e-08, 0.0]
  arclength: 5.322174109797375
  newton_iterations: 3
- parameter: 7.545817846590848
  frequency_hz: 7.54581784659
  initial_state: [1.0827989918057495, -1.063995671917498, 27.590048288777705, 21.04529272600163]
  metrics:
    stroke_amplitude_deg: 70.0199046766601
    mean_lift_N: 0.02080429213572421
    mean_lift_gf: 2.1214473990327187
    mean_drag_N: 0.012938849380615968
    lift_to_drag: 1.6078935246662405
    lift_coefficient: 1.413871205249432
    aero_power_W: 0.05369761611160779
    damping_power_W: 0.00093333095029435
    input_power_W: 0.05461847329078175
    rotation_amplitude_deg: 66.89745438278473
    alpha_midstroke_deg: 25.01508366808306
    flip_phase_deg: -13.30296289574303
    flip_duration: 0.15875
    floquet_multipliers:
    - [-0.06652830657259474, 0.26069009494489565]
    - [-0.06652830657259474, -0.26069009494489565]
    - [0.0005860352882857448, 0.0]
    - [1.3747759008124756e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0002283800767184328}
  stable: true
  collocation_multipliers:
  - [-0.06652830657259474, 0.26069009494489565]
  - [-0.06652830657259474, -0.26069009494489565]
  - [0.0005860352882857448, 0.0]
  - [1.3747759008124756e-07, 0.0]
  arclength: 5.340883779686203
  newton_iterations: 5
- parameter: 7.55084390074893
  frequency_hz: 7.55084390075
  initial_state: [1.083714797269578, -1.0664523758072073, 27.682024766820305, 20.764465303533846]
  metrics:
    stroke_amplitude_deg: 70.11406713699967
    mean_lift_N: 0.020867023274267663
    mean_lift_gf: 2.127844194935851
    mean_drag_N: 0.012954721549120342
    lift_to_drag: 1.6107658659544548
    lift_coefficient: 1.412445720096551
    aero_power_W: 0.05388028623618471
    damping_power_W: 0.0009353724125142327
    input_power_W: 0.05482475753194681
    rotation_amplitude_deg: 66.899629284514
    alpha_midstroke_deg: 25.02230363757919
    flip_phase_deg: -13.346378789399958
    flip_duration: 0.158
    floquet_multipliers:
    - [-0.059547391839483294, 0.26607058001154466]
    - [-0.059547391839483294, -0.26607058001154466]
    - [0.0006527101021358648, 0.0]
    - [1.2326393834865816e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00016596303672775876}
  stable: true
  collocation_multipliers:
  - [-0.059547391839483294, 0.26607058001154466]
  - [-0.059547391839483294, -0.26607058001154466]
  - [0.0006527101021358648, 0.0]
  - [1.2326393834865816e-07, 0.0]
  arclength: 5.36520635054168
  newton_iterations: 5
- parameter: 7.558129920564819
  frequency_hz: 7.55812992056
  initial_state: [1.0843556153488043, -1.0693269753816972, 27.881539340165162, 20.303530546875848]
  metrics:
    stroke_amplitude_deg: 70.25161387697176
    mean_lift_N: 0.020978666256921352
    mean_lift_gf: 2.139228610883569
    mean_drag_N: 0.013015974304937684
    lift_to_drag: 1.6117630355925776
    lift_coefficient: 1.4117218217642165
    aero_power_W: 0.05432565816055415
    damping_power_W: 0.0009408554095340554
    input_power_W: 0.05526522870219247
    rotation_amplitude_deg: 66.90705471268446
    alpha_midstroke_deg: 24.99669695303372
    flip_phase_deg: -13.390697973098314
    flip_duration: 0.1575
    floquet_multipliers:
    - [-0.13106448135903742, 0.20588244098443856]
    - [-0.13106448135903742, -0.20588244098443856]
    - [0.0005880258312509182, 0.0]
    - [1.6442691845641662e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.324911930901382e-05}
  stable: true
  collocation_multipliers:
  - [-0.13106448135903742, 0.20588244098443856]
  - [-0.13106448135903742, -0.20588244098443856]
  - [0.0005880258312509182, 0.0]
  - [1.6442691845641662e-07, 0.0]
  arclength: 5.3968256926538
  newton_iterations: 4
- parameter: 7.564297172757122
  frequency_hz: 7.56429717276
  initial_state: [1.0850502457655755, -1.0721493828850177, 28.04539966577215, 19.920147015156353]
  metrics:
    stroke_amplitude_deg: 70.37328759090094
    mean_lift_N: 0.0210719959874187
    mean_lift_gf: 2.1487455948176697
    mean_drag_N: 0.01306316881601687
    lift_to_drag: 1.6130845650239267
    lift_coefficient: 1.4107998378038575
    aero_power_W: 0.0546850126126339
    damping_power_W: 0.0009454180525019268
    input_power_W: 0.055626316980385185
    rotation_amplitude_deg: 66.91568347369912
    alpha_midstroke_deg: 24.988163260572946
    flip_phase_deg: -13.433012077681402
    flip_duration: 0.15675
    floquet_multipliers:
    - [0.06788419657172731, 0.3374783414124839]
    - [0.06788419657172731, -0.3374783414124839]
    - [0.0024626111629489807, 0.0]
    - [1.9163750753526755e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.395213226309104e-05}
  stable: true
  collocation_multipliers:
  - [0.06788419657172731, 0.3374783414124839]
  - [0.06788419657172731, -0.3374783414124839]
  - [0.0024626111629489807, 0.0]
  - [1.9163750753526755e-08, 0.0]
  arclength: 5.417378265026678
  newton_iterations: 7
- parameter: 7.5664797543317555
  frequency_hz: 7.56647975433
  initial_state: [1.0852658026029693, -1.0731915360651347, 28.109693517225384, 19.774636191451222]
  metrics:
    stroke_amplitude_deg: 70.41839961837421
    mean_lift_N: 0.021107302824624433
    mean_lift_gf: 2.1523458902504355
    mean_drag_N: 0.013083123895906823
    lift_to_drag: 1.6133228571830653
    lift_coefficient: 1.4105395308395272
    aero_power_W: 0.05483007332714501
    damping_power_W: 0.0009474650147625741
    input_power_W: 0.055767281791699236
    rotation_amplitude_deg: 66.92484411500402
    alpha_midstroke_deg: 24.992270203585058
    flip_phase_deg: -13.447874607292738
    flip_duration: 0.15675
    floquet_multipliers:
    - [-0.07004841681311749, 0.26639160500172676]
    - [-0.07004841681311749, -0.26639160500172676]
    - [0.00011401318235056318, 0.0]
    - [6.260806624823167e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018391698284059751}
  stable: true
  collocation_multipliers:
  - [-0.07004841681311749, 0.26639160500172676]
  - [-0.07004841681311749, -0.26639160500172676]
  - [0.00011401318235056318, 0.0]
  - [6.260806624823167e-07, 0.0]
  arclength: 5.429709808450405
  newton_iterations: 3
- parameter: 7.570067989662631
  frequency_hz: 7.57006798966
  initial_state: [1.085925143307448, -1.0750976034778983, 28.179726367921877, 19.609817139753623]
  metrics:
    stroke_amplitude_deg: 70.48829887163694
    mean_lift_N: 0.021153852916322866
    mean_lift_gf: 2.1570926785724858
    mean_drag_N: 0.013095611337577126
    lift_to_drag: 1.6153390911673642
    lift_coefficient: 1.4095108784108004
    aero_power_W: 0.05496944532094081
    damping_power_W: 0.0009491142775739538
    input_power_W: 0.05592249626513712
    rotation_amplitude_deg: 66.92581173478315
    alpha_midstroke_deg: 24.98518430030422
    flip_phase_deg: -13.476002011263622
    flip_duration: 0.15600000000000003
    floquet_multipliers:
    - [-0.14949651821365556, 0.17910539322116661]
    - [-0.14949651821365556, -0.17910539322116661]
    - [0.0012247699590209465, 0.0]
    - [8.31867579192737e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.039504466498069e-05}
  stable: true
  collocation_multipliers:
  - [-0.14949651821365556, 0.17910539322116661]
  - [-0.14949651821365556, -0.17910539322116661]
  - [0.0012247699590209465, 0.0]
  - [8.31867579192737e-08, 0.0]
  arclength: 5.44574081490125
  newton_iterations: 3
- parameter: 7.576983038478994
  frequency_hz: 7.57698303848
  initial_state: [1.0867041641939903, -1.0783982958821583, 28.370489732752546, 19.20055905537199]
  metrics:
    stroke_amplitude_deg: 70.62893212329735
    mean_lift_N: 0.021261473411264227
    mean_lift_gf: 2.168066914926527
    mean_drag_N: 0.013151137688731995
    lift_to_drag: 1.6167022134884372
    lift_coefficient: 1.4084713546149
    aero_power_W: 0.055390343693260555
    damping_power_W: 0.000954627780077941
    input_power_W: 0.0563423893821363
    rotation_amplitude_deg: 66.93593893117892
    alpha_midstroke_deg: 24.979337258718452
    flip_phase_deg: -13.521361977618605
    flip_duration: 0.1555
    floquet_multipliers:
    - [-0.0008069230327111092, 0.3006790431326585]
    - [-0.0008069230327111092, -0.3006790431326585]
    - [0.0011382474946182851, 0.0]
    - [5.047589527686073e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.582857117900305e-05}
  stable: true
  collocation_multipliers:
  - [-0.0008069230327111092, 0.3006790431326585]
  - [-0.0008069230327111092, -0.3006790431326585]
  - [0.0011382474946182851, 0.0]
  - [5.047589527686073e-08, 0.0]
  arclength: 5.466581123287349
  newton_iterations: 5
- parameter: 7.583197906964474
  frequency_hz: 7.58319790696
  initial_state: [1.0876588726906595, -1.0816959407297833, 28.52120753072214, 18.90416519501556]
  metrics:
    stroke_amplitude_deg: 70.75669083407548
    mean_lift_N: 0.02135201285378799
    mean_lift_gf: 2.1772993686720734
    mean_drag_N: 0.013187891098493016
    lift_to_drag: 1.6190619633057093
    lift_coefficient: 1.4070566580513215
    aero_power_W: 0.05570830480624091
    damping_power_W: 0.0009586833046646272
    input_power_W: 0.05667378492895034
    rotation_amplitude_deg: 66.93856417778449
    alpha_midstroke_deg: 24.974678196236404
    flip_phase_deg: -13.56402100048784
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.07659006730728724, 0.32046040902257805]
    - [0.07659006730728724, -0.32046040902257805]
    - [0.0014383128265499658, 0.0]
    - [3.403178534215581e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011992878282832776}
  stable: true
  collocation_multipliers:
  - [0.07659006730728724, 0.32046040902257805]
  - [0.07659006730728724, -0.32046040902257805]
  - [0.0014383128265499658, 0.0]
  - [3.403178534215581e-08, 0.0]
  arclength: 5.493673524189276
  newton_iterations: 4
- parameter: 7.591516868430525
  frequency_hz: 7.59151686843
  initial_state: [1.0886353322913334, -1.0854677970594362, 28.739162859376673, 18.495483618965793]
  metrics:
    stroke_amplitude_deg: 70.92167015659683
    mean_lift_N: 0.02147853348070429
    mean_lift_gf: 2.1902008821263417
    mean_drag_N: 0.013248814454180486
    lift_to_drag: 1.6211664488913593
    lift_coefficient: 1.4057308139093931
    aero_power_W: 0.05618792716203265
    damping_power_W: 0.0009647440555095122
    input_power_W: 0.0571562875857939
    rotation_amplitude_deg: 66.95375355318338
    alpha_midstroke_deg: 25.01079053655995
    flip_phase_deg: -13.61184021369337
    flip_duration: 0.15400000000000003
    floquet_multipliers:
    - [-0.03300570763362215, 0.2731137631808284]
    - [-0.03300570763362215, -0.2731137631808284]
    - [0.0003331123993973691, 0.0]
    - [2.0366946392413895e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.327157351340022e-05}
  stable: true
  collocation_multipliers:
  - [-0.03300570763362215, 0.2731137631808284]
  - [-0.03300570763362215, -0.2731137631808284]
  - [0.0003331123993973691, 0.0]
  - [2.0366946392413895e-07, 0.0]
  arclength: 5.528893645361782
  newton_iterations: 5
- parameter: 7.604734480144137
  frequency_hz: 7.60473448014
  initial_state: [1.0901822579220863, -1.091236945206527, 29.087787798590405, 17.945401251596785]
  metrics:
    stroke_amplitude_deg: 71.18458135284742
    mean_lift_N: 0.02168124303617204
    mean_lift_gf: 2.210871504149943
    mean_drag_N: 0.01334647117016512
    lift_to_drag: 1.6244925538548782
    lift_coefficient: 1.4036433353531574
    aero_power_W: 0.056953303443018057
    damping_power_W: 0.0009738873236712991
    input_power_W: 0.05793053181596799
    rotation_amplitude_deg: 66.96620081547076
    alpha_midstroke_deg: 24.977267991563778
    flip_phase_deg: -13.67693445005517
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.018341460206826, 0.312051801839543]
    - [0.018341460206826, -0.312051801839543]
    - [3.7143076327581727e-05, 0.0]
    - [1.3427743911537554e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.7673374883665114e-05}
  stable: true
  collocation_multipliers:
  - [0.018341460206826, 0.312051801839543]
  - [0.018341460206826, -0.312051801839543]
  - [3.7143076327581727e-05, 0.0]
  - [1.3427743911537554e-06, 0.0]
  arclength: 5.574679802886039
  newton_iterations: 5
- parameter: 7.620115494032429
  frequency_hz: 7.62011549403
  initial_state: [1.0918236156359793, -1.0957765243899065, 29.478339215435884, 17.716147799583172]
  metrics:
    stroke_amplitude_deg: 71.47028321272052
    mean_lift_N: 0.021916241318475912
    mean_lift_gf: 2.2348346599986653
    mean_drag_N: 0.013462771703505533
    lift_to_drag: 1.627914503873612
    lift_coefficient: 1.4018596362620839
    aero_power_W: 0.05782660599030385
    damping_power_W: 0.0009826094213987936
    input_power_W: 0.05881117637114476
    rotation_amplitude_deg: 66.98392691208487
    alpha_midstroke_deg: 24.966104184197995
    flip_phase_deg: -13.702709427086994
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [-0.011216277019519195, 0.308789276453658]
    - [-0.011216277019519195, -0.308789276453658]
    - [0.010893862805900162, 0.0]
    - [4.396412095150137e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.334331266803169e-05}
  stable: true
  collocation_multipliers:
  - [-0.011216277019519195, 0.308789276453658]
  - [-0.011216277019519195, -0.308789276453658]
  - [0.010893862805900162, 0.0]
  - [4.396412095150137e-09, 0.0]
  arclength: 5.634201807667575
  newton_iterations: 4
- parameter: 7.643280632807184
  frequency_hz: 7.64328063281
  initial_state: [1.092454683875824, -1.0898884445354602, 29.97854827014512, 17.843371513599497]
  metrics:
    stroke_amplitude_deg: 71.75056802691262
    mean_lift_N: 0.022244876254672728
    mean_lift_gf: 2.2683460972577514
    mean_drag_N: 0.01364809176809728
    lift_to_drag: 1.6298891180282524
    lift_coefficient: 1.4032410050866406
    aero_power_W: 0.05904618271826553
    damping_power_W: 0.0009859251954713573
    input_power_W: 0.06003088883156554
    rotation_amplitude_deg: 67.00264029939143
    alpha_midstroke_deg: 24.986531987059507
    flip_phase_deg: -13.610457359464146
    flip_duration: 0.15425
    floquet_multipliers:
    - [-0.03028576638905662, 0.29826553897364094]
    - [-0.03028576638905662, -0.29826553897364094]
    - [0.009390281116343529, 0.0]
    - [4.77873038686386e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.0307581564679146e-05}
  stable: true
  collocation_multipliers:
  - [-0.03028576638905662, 0.29826553897364094]
  - [-0.03028576638905662, -0.29826553897364094]
  - [0.009390281116343529, 0.0]
  - [4.77873038686386e-09, 0.0]
  arclength: 5.711580413883571
  newton_iterations: 6
- parameter: 7.661054078822548
  frequency_hz: 7.66105407882
  initial_state: [1.092972575246404, -1.0878372453910148, 30.37838832973655, 16.985955924630723]
  metrics:
    stroke_amplitude_deg: 71.98880116987549
    mean_lift_N: 0.02249678779930484
    mean_lift_gf: 2.294033925887519
    mean_drag_N: 0.013781817222334455
    lift_to_drag: 1.632352790374199
    lift_coefficient: 1.403221222455938
    aero_power_W: 0.060011918887341816
    damping_power_W: 0.0009911897840404883
    input_power_W: 0.06100686280123645
    rotation_amplitude_deg: 67.00739555041206
    alpha_midstroke_deg: 24.937661345807093
    flip_phase_deg: -13.64173399843302
    flip_duration: 0.15525
    floquet_multipliers:
    - [-0.07354396108936005, 0.19151637031958899]
    - [-0.07354396108936005, -0.19151637031958899]
    - [6.498731921539056e-05, 0.0]
    - [1.4297958862878914e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.15361892378331e-05}
  stable: true
  collocation_multipliers:
  - [-0.07354396108936005, 0.19151637031958899]
  - [-0.07354396108936005, -0.19151637031958899]
  - [6.498731921539056e-05, 0.0]
  - [1.4297958862878914e-06, 0.0]
  arclength: 5.788959020099567
  newton_iterations: 6
- parameter: 7.676957716559197
  frequency_hz: 7.67695771656
  initial_state: [1.0936072703036261, -1.0891062484022007, 30.77905771422384, 15.939796172423808]
  metrics:
    stroke_amplitude_deg: 72.24090809360746
    mean_lift_N: 0.022735468487766128
    mean_lift_gf: 2.31837258266239
    mean_drag_N: 0.01390847523887387
    lift_to_drag: 1.6346485216597297
    lift_coefficient: 1.4023996301477182
    aero_power_W: 0.06096704670141055
    damping_power_W: 0.0009995633888507042
    input_power_W: 0.061962830143005826
    rotation_amplitude_deg: 67.023655956838
    alpha_midstroke_deg: 24.96769053408135
    flip_phase_deg: -13.714756754510024
    flip_duration: 0.15525
    floquet_multipliers:
    - [-0.09769090033112228, 0.18073230407927077]
    - [-0.09769090033112228, -0.18073230407927077]
    - [0.0006707323094017118, 0.0]
    - [1.3174065076673765e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.100346363628064e-05}
  stable: true
  collocation_multipliers:
  - [-0.09769090033112228, 0.18073230407927077]
  - [-0.09769090033112228, -0.18073230407927077]
  - [0.0006707323094017118, 0.0]
  - [1.3174065076673765e-07, 0.0]
  arclength: 5.866337626315563
  newton_iterations: 5
- parameter: 7.687285877098205
  frequency_hz: 7.6872858771
  initial_state: [1.0943065027387313, -1.0908329607431109, 31.031936377014432, 15.168657478255684]
  metrics:
    stroke_amplitude_deg: 72.416748714626
    mean_lift_N: 0.022889158477791494
    mean_lift_gf: 2.3340446001225184
    mean_drag_N: 0.01398239373497147
    lift_to_drag: 1.6369985648840117
    lift_coefficient: 1.4012585910448
    aero_power_W: 0.06156192034419161
    damping_power_W: 0.0010053120928545452
    input_power_W: 0.06256812205841852
    rotation_amplitude_deg: 67.03850451377566
    alpha_midstroke_deg: 24.931680125431157
    flip_phase_deg: -13.779957702670268
    flip_duration: 0.15475
    floquet_multipliers:
    - [-0.10442194119681074, 0.18299342978697286]
    - [-0.10442194119681074, -0.18299342978697286]
    - [0.0013714796082096297, 0.0]
    - [5.9416368373721345e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4218444522534103e-05}
  stable: true
  collocation_multipliers:
  - [-0.10442194119681074, 0.18299342978697286]
  - [-0.10442194119681074, -0.18299342978697286]
  - [0.0013714796082096297, 0.0]
  - [5.9416368373721345e-08, 0.0]
  arclength: 5.91663372035596
  newton_iterations: 5
- parameter: 7.702626516158623
  frequency_hz: 7.70262651616
  initial_state: [1.0950650475772217, -1.0944299304159257, 31.44805712835355, 14.086091539161627]
  metrics:
    stroke_amplitude_deg: 72.68922889130478
    mean_lift_N: 0.023130084036173185
    mean_lift_gf: 2.3586121699227753
    mean_drag_N: 0.01410775743612171
    lift_to_drag: 1.6395294674510477
    lift_coefficient: 1.3998193016606564
    aero_power_W: 0.06254529839755513
    damping_power_W: 0.0010158324528340172
    input_power_W: 0.06354924412664062
    rotation_amplitude_deg: 67.06457464958638
    alpha_midstroke_deg: 24.920398455525287
    flip_phase_deg: -13.873262595299636
    flip_duration: 0.15400000000000003
    floquet_multipliers:
    - [-0.016300696446281883, 0.2655317307589938]
    - [-0.016300696446281883, -0.2655317307589938]
    - [0.0019527085300837445, 0.0]
    - [2.4369208899113974e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018704744504650383}
  stable: true
  collocation_multipliers:
  - [-0.016300696446281883, 0.2655317307589938]
  - [-0.016300696446281883, -0.2655317307589938]
  - [0.0019527085300837445, 0.0]
  - [2.4369208899113974e-08, 0.0]
  arclength: 5.982018642608476
  newton_iterations: 7
- parameter: 7.7100818324850025
  frequency_hz: 7.71008183249
  initial_state: [1.095588499150691, -1.0963980505044795, 31.636396685131764, 13.578582626011269]
  metrics:
    stroke_amplitude_deg: 72.82187551935876
    mean_lift_N: 0.023243208322523353
    mean_lift_gf: 2.370147636810058
    mean_drag_N: 0.014159893774253932
    lift_to_drag: 1.6414818284007933
    lift_coefficient: 1.398836483829368
    aero_power_W: 0.06298234604080986
    damping_power_W: 0.0010202660249824577
    input_power_W: 0.06399684729920924
    rotation_amplitude_deg: 67.06556052011163
    alpha_midstroke_deg: 24.912767518059727
    flip_phase_deg: -13.921220794019652
    flip_duration: 0.15325
    floquet_multipliers:
    - [0.18186874853896506, 0.27687799474849906]
    - [0.18186874853896506, -0.27687799474849906]
    - [0.038227872676622206, 0.0]
    - [7.669366437162786e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.007891523363451e-05}
  stable: true
  collocation_multipliers:
  - [0.18186874853896506, 0.27687799474849906]
  - [0.18186874853896506, -0.27687799474849906]
  - [0.038227872676622206, 0.0]
  - [7.669366437162786e-10, 0.0]
  arclength: 6.021249595959985
  newton_iterations: 4
- parameter: 7.710619302086458
  frequency_hz: 7.71061930209
  initial_state: [1.095529263332294, -1.096422303874129, 31.65578066223467, 13.558710439813078]
  metrics:
    stroke_amplitude_deg: 72.829925431943
    mean_lift_N: 0.023252995496873576
    mean_lift_gf: 2.3711456508464743
    mean_drag_N: 0.014167253762488303
    lift_to_drag: 1.6413198977519743
    lift_coefficient: 1.398921116318865
    aero_power_W: 0.06303096948725188
    damping_power_W: 0.001020766629865915
    input_power_W: 0.06404175190380644
    rotation_amplitude_deg: 67.06861994831276
    alpha_midstroke_deg: 24.933523889333
    flip_phase_deg: -13.921391643955332
    flip_duration: 0.15325
    floquet_multipliers:
    - [0.14181004315750143, 0.29083461102270514]
    - [0.14181004315750143, -0.29083461102270514]
    - [0.02332667834087364, 0.0]
    - [1.2979914451050597e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015590162690045265}
  stable: true
  collocation_multipliers:
  - [0.14181004315750143, 0.29083461102270514]
  - [0.14181004315750143, -0.29083461102270514]
  - [0.02332667834087364, 0.0]
  - [1.2979914451050597e-09, 0.0]
  arclength: 6.027624625879605
  newton_iterations: 3
- parameter: 7.717867112338601
  frequency_hz: 7.71786711234
  initial_state: [1.0964563374592176, -1.0990407267862412, 31.815913201328986, 13.024226575055007]
  metrics:
    stroke_amplitude_deg: 72.96704879039929
    mean_lift_N: 0.023356930694177477
    mean_lift_gf: 2.381744091425459
    mean_drag_N: 0.014202372611821668
    lift_to_drag: 1.6445794891154881
    lift_coefficient: 1.3972695272164188
    aero_power_W: 0.06338695751361013
    damping_power_W: 0.0010244805623843213
    input_power_W: 0.06442629404745134
    rotation_amplitude_deg: 67.0743503181061
    alpha_midstroke_deg: 24.957668866674894
    flip_phase_deg: -13.980910370650081
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.18444926861151772, 0.2854455563767234]
    - [0.18444926861151772, -0.2854455563767234]
    - [0.01935965180287878, 0.0]
    - [1.4209547521394563e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00023058863894834768}
  stable: true
  collocation_multipliers:
  - [0.18444926861151772, 0.2854455563767234]
  - [0.18444926861151772, -0.2854455563767234]
  - [0.01935965180287878, 0.0]
  - [1.4209547521394563e-09, 0.0]
  arclength: 6.0359121647751115
  newton_iterations: 8
- parameter: 7.718189115268522
  frequency_hz: 7.71818911527
  initial_state: [1.0963980559709112, -1.0990272210329426, 31.829227483776513, 13.010574520937679]
  metrics:
    stroke_amplitude_deg: 72.9717297941147
    mean_lift_N: 0.023363298747806162
    mean_lift_gf: 2.382393452178487
    mean_drag_N: 0.014207744096141114
    lift_to_drag: 1.64440593733327
    lift_coefficient: 1.3973545696681458
    aero_power_W: 0.06342092293020973
    damping_power_W: 0.0010248373455919004
    input_power_W: 0.06445704842840227
    rotation_amplitude_deg: 67.07527805306457
    alpha_midstroke_deg: 24.91706989962253
    flip_phase_deg: -13.980636897622723
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.24249685240291174, 0.2547113208093096]
    - [0.24249685240291174, -0.2547113208093096]
    - [0.033595701991090715, 0.0]
    - [7.570818001014795e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001751267375076897}
  stable: true
  collocation_multipliers:
  - [0.24249685240291174, 0.2547113208093096]
  - [0.24249685240291174, -0.2547113208093096]
  - [0.033595701991090715, 0.0]
  - [7.570818001014795e-10, 0.0]
  arclength: 6.040884688112415
  newton_iterations: 3
- parameter: 7.718551606970668
  frequency_hz: 7.71855160697
  initial_state: [1.0963147412663476, -1.0989824339503185, 31.845424726351695, 12.99772063276605]
  metrics:
    stroke_amplitude_deg: 72.97684093423882
    mean_lift_N: 0.02337081066673334
    mean_lift_gf: 2.3831594547305492
    mean_drag_N: 0.014214611915443166
    lift_to_drag: 1.6441399037663924
    lift_coefficient: 1.3974767940916075
    aero_power_W: 0.06346300318146364
    damping_power_W: 0.0010252890729590927
    input_power_W: 0.06449445187633084
    rotation_amplitude_deg: 67.07626376312326
    alpha_midstroke_deg: 24.938748876969356
    flip_phase_deg: -13.97975733067367
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.23265630957403197, 0.2679376994390536]
    - [0.23265630957403197, -0.2679376994390536]
    - [0.027269360093026957, 0.0]
    - [9.34253749378818e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.550622927867121e-05}
  stable: true
  collocation_multipliers:
  - [0.23265630957403197, 0.2679376994390536]
  - [0.23265630957403197, -0.2679376994390536]
  - [0.027269360093026957, 0.0]
  - [9.34253749378818e-10, 0.0]
  arclength: 6.04734896845091
  newton_iterations: 3
- parameter: 7.71917633048027
  frequency_hz: 7.71917633048
  initial_state: [1.096244114274987, -1.099082822576541, 31.872594113546953, 12.95477791844513]
  metrics:
    stroke_amplitude_deg: 72.98903095336793
    mean_lift_N: 0.023383782690486334
    mean_lift_gf: 2.3844822330241553
    mean_drag_N: 0.014225363419643054
    lift_to_drag: 1.6438091597854647
    lift_coefficient: 1.397559216739478
    aero_power_W: 0.06353231565664078
    damping_power_W: 0.0010261890941283718
    input_power_W: 0.06455700462036958
    rotation_amplitude_deg: 67.07789361336165
    alpha_midstroke_deg: 24.96062570579366
    flip_phase_deg: -13.98156054758795
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.16130368207747708, 0.3180965464185032]
    - [0.16130368207747708, -0.3180965464185032]
    - [0.006350020345185428, 0.0]
    - [3.941519440679425e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.3237298700466096e-05}
  stable: true
  collocation_multipliers:
  - [0.16130368207747708, 0.3180965464185032]
  - [0.16130368207747708, -0.3180965464185032]
  - [0.006350020345185428, 0.0]
  - [3.941519440679425e-09, 0.0]
  arclength: 6.055752532890954
  newton_iterations: 3
- parameter: 7.7202871604371595
  frequency_hz: 7.72028716044
  initial_state: [1.0962393777772819, -1.09948071686419, 31.915287472558422, 12.85738794759977]
  metrics:
    stroke_amplitude_deg: 73.01353432931812
    mean_lift_N: 0.023405419401793123
    mean_lift_gf: 2.386688563555661
    mean_drag_N: 0.014240455822512725
    lift_to_drag: 1.6435863917215006
    lift_coefficient: 1.397511359364186
    aero_power_W: 0.06363848970305708
    damping_power_W: 0.0010277069800610683
    input_power_W: 0.06465546802258365
    rotation_amplitude_deg: 67.08501563430511
    alpha_midstroke_deg: 24.917932831355092
    flip_phase_deg: -13.989085611038677
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.05048955176928081, 0.31194590849459347]
    - [0.05048955176928081, -0.31194590849459347]
    - [0.0012626756179514869, 0.0]
    - [2.4866426521122462e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00016593585759439993}
  stable: true
  collocation_multipliers:
  - [0.05048955176928081, 0.31194590849459347]
  - [0.05048955176928081, -0.31194590849459347]
  - [0.0012626756179514869, 0.0]
  - [2.4866426521122462e-08, 0.0]
  arclength: 6.06667716666301
  newton_iterations: 3
- parameter: 7.72422856728505
  frequency_hz: 7.72422856729
  initial_state: [1.0967411279360249, -1.10097600032735, 32.00342574071135, 12.583668813974201]
  metrics:
    stroke_amplitude_deg: 73.08873023338906
    mean_lift_N: 0.02346239399564863
    mean_lift_gf: 2.3924983552638905
    mean_drag_N: 0.014259403903932983
    lift_to_drag: 1.6453979530783407
    lift_coefficient: 1.3966057562825234
    aero_power_W: 0.06383346295497339
    damping_power_W: 0.0010297194837415083
    input_power_W: 0.06486671467222076
    rotation_amplitude_deg: 67.08425714184493
    alpha_midstroke_deg: 24.92954888970634
    flip_phase_deg: -14.020292291894938
    flip_duration: 0.15225
    floquet_multipliers:
    - [-0.11298878582364362, 0.2069334675755178]
    - [-0.11298878582364362, -0.2069334675755178]
    - [0.0020244019394578573, 0.0]
    - [2.489393683711236e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.445371364515655e-05}
  stable: true
  collocation_multipliers:
  - [-0.11298878582364362, 0.2069334675755178]
  - [-0.11298878582364362, -0.2069334675755178]
  - [0.0020244019394578573, 0.0]
  - [2.489393683711236e-08, 0.0]
  arclength: 6.080879190566684
  newton_iterations: 5
- parameter: 7.726001602740024
  frequency_hz: 7.72600160274
  initial_state: [1.096945104779503, -1.1016881683025153, 32.04713467867411, 12.45762814644322]
  metrics:
    stroke_amplitude_deg: 73.1238666808762
    mean_lift_N: 0.023489454811120962
    mean_lift_gf: 2.3952577904912444
    mean_drag_N: 0.014269934658245654
    lift_to_drag: 1.6460800538808322
    lift_coefficient: 1.3962321178005377
    aero_power_W: 0.06393189570853636
    damping_power_W: 0.0010308299993126496
    input_power_W: 0.06497048150625617
    rotation_amplitude_deg: 67.08619945342491
    alpha_midstroke_deg: 24.914370168606233
    flip_phase_deg: -14.03419045912964
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.018912773953287818, 0.29441367468259094]
    - [0.018912773953287818, -0.29441367468259094]
    - [0.0012298541993164237, 0.0]
    - [2.7225074831642667e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011937418697472621}
  stable: true
  collocation_multipliers:
  - [0.018912773953287818, 0.29441367468259094]
  - [0.018912773953287818, -0.29441367468259094]
  - [0.0012298541993164237, 0.0]
  - [2.7225074831642667e-08, 0.0]
  arclength: 6.090110506104072
  newton_iterations: 4
- parameter: 7.727535067364926
  frequency_hz: 7.72753506736
  initial_state: [1.0969175502949502, -1.1020562797060094, 32.10025419223921, 12.352865481647296]
  metrics:
    stroke_amplitude_deg: 73.1530252663141
    mean_lift_N: 0.023517314665729736
    mean_lift_gf: 2.3980987050348217
    mean_drag_N: 0.014288256538103658
    lift_to_drag: 1.6459191226735184
    lift_coefficient: 1.3962196625363708
    aero_power_W: 0.06406268873453425
    damping_power_W: 0.001032412850246701
    input_power_W: 0.0650944282802984
    rotation_amplitude_deg: 67.09001050880883
    alpha_midstroke_deg: 24.93918480096543
    flip_phase_deg: -14.041466445478411
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.1752975912136721, 0.2744090385692766]
    - [0.1752975912136721, -0.2744090385692766]
    - [0.019630135674158142, 0.0]
    - [1.3688405074151435e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0343504049870272e-05}
  stable: true
  collocation_multipliers:
  - [0.1752975912136721, 0.2744090385692766]
  - [0.1752975912136721, -0.2744090385692766]
  - [0.019630135674158142, 0.0]
  - [1.3688405074151435e-09, 0.0]
  arclength: 6.102111216302676
  newton_iterations: 3
- parameter: 7.729180598344889
  frequency_hz: 7.72918059834
  initial_state: [1.0968166779546542, -1.1022268200469127, 32.1544502042363, 12.265810541507516]
  metrics:
    stroke_amplitude_deg: 73.17915448357621
    mean_lift_N: 0.023545794105778152
    mean_lift_gf: 2.401002799710212
    mean_drag_N: 0.014307452936104928
    lift_to_drag: 1.645701314617658
    lift_coefficient: 1.3963176525025072
    aero_power_W: 0.06419760033555977
    damping_power_W: 0.0010338290899890492
    input_power_W: 0.06522158670173231
    rotation_amplitude_deg: 67.09180770135875
    alpha_midstroke_deg: 24.925097150757022
    flip_phase_deg: -14.045910246594271
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.10446315883871274, 0.29092242877729113]
    - [0.10446315883871274, -0.29092242877729113]
    - [0.010041811205957034, 0.0]
    - [3.1292174828592197e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015091205710036077}
  stable: true
  collocation_multipliers:
  - [0.10446315883871274, 0.29092242877729113]
  - [0.10446315883871274, -0.29092242877729113]
  - [0.010041811205957034, 0.0]
  - [3.1292174828592197e-09, 0.0]
  arclength: 6.117712139560862
  newton_iterations: 3
- parameter: 7.7360574241679405
  frequency_hz: 7.73605742417
  initial_state: [1.097651528775065, -1.1049499372776446, 32.31586650066822, 11.818900065981154]
  metrics:
    stroke_amplitude_deg: 73.3128365759214
    mean_lift_N: 0.02364825483494791
    mean_lift_gf: 2.4114508863830064
    mean_drag_N: 0.01434403454809343
    lift_to_drag: 1.6486473701425357
    lift_coefficient: 1.3948010050909256
    aero_power_W: 0.06455842318557929
    damping_power_W: 0.00103770289968406
    input_power_W: 0.0656070167319398
    rotation_amplitude_deg: 67.09734073101188
    alpha_midstroke_deg: 24.91451093162254
    flip_phase_deg: -14.097059488256695
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.31876414320425317, 0.13933789326032953]
    - [0.31876414320425317, -0.13933789326032953]
    - [0.03949819655050699, 0.0]
    - [6.061110628909601e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00016599819987167367}
  stable: true
  collocation_multipliers:
  - [0.31876414320425317, 0.13933789326032953]
  - [0.31876414320425317, -0.13933789326032953]
  - [0.03949819655050699, 0.0]
  - [6.061110628909601e-10, 0.0]
  arclength: 6.137993339796503
  newton_iterations: 6
- parameter: 7.737633789640921
  frequency_hz: 7.73763378964
  initial_state: [1.097426943131375, -1.1050083042713428, 32.37990855714364, 11.720767062127484]
  metrics:
    stroke_amplitude_deg: 73.33900453611588
    mean_lift_N: 0.02367924422109561
    mean_lift_gf: 2.4146109243315106
    mean_drag_N: 0.014369206734379466
    lift_to_drag: 1.647915898129654
    lift_coefficient: 1.3950637166589512
    aero_power_W: 0.06472310499258596
    damping_power_W: 0.0010396278866379458
    input_power_W: 0.06575633434798422
    rotation_amplitude_deg: 67.10317563251715
    alpha_midstroke_deg: 24.92038740182088
    flip_phase_deg: -14.100063575286093
    flip_duration: 0.151
    floquet_multipliers:
    - [0.11480345845114517, 0.3264366468729514]
    - [0.11480345845114517, -0.3264366468729514]
    - [0.0018569063273844557, 0.0]
    - [1.3404251765990876e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.730668996573928e-05}
  stable: true
  collocation_multipliers:
  - [0.11480345845114517, 0.3264366468729514]
  - [0.11480345845114517, -0.3264366468729514]
  - [0.0018569063273844557, 0.0]
  - [1.3404251765990876e-08, 0.0]
  arclength: 6.158274540032144
  newton_iterations: 4
- parameter: 7.7441509079434505
  frequency_hz: 7.74415090794
  initial_state: [1.0980784896860318, -1.1075981821805188, 32.54951609651283, 11.306401941495356]
  metrics:
    stroke_amplitude_deg: 73.46891903882417
    mean_lift_N: 0.023781668758077905
    mean_lift_gf: 2.425055320428271
    mean_drag_N: 0.014412578400649731
    lift_to_drag: 1.65006344437341
    lift_coefficient: 1.3937984658179126
    aero_power_W: 0.06511205638419817
    damping_power_W: 0.001044078589152661
    input_power_W: 0.06615848684339297
    rotation_amplitude_deg: 67.10787235130266
    alpha_midstroke_deg: 24.9404646805883
    flip_phase_deg: -14.145122960311488
    flip_duration: 0.1505
    floquet_multipliers:
    - [0.06345225698189787, 0.31274793097409026]
    - [0.06345225698189787, -0.31274793097409026]
    - [0.0011569383041428554, 0.0]
    - [2.341462887411959e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.554903012973147e-05}
  stable: true
  collocation_multipliers:
  - [0.06345225698189787, 0.31274793097409026]
  - [0.06345225698189787, -0.31274793097409026]
  - [0.0011569383041428554, 0.0]
  - [2.341462887411959e-08, 0.0]
  arclength: 6.184640100338477
  newton_iterations: 6
- parameter: 7.748202487858136
  frequency_hz: 7.74820248786
  initial_state: [1.0982144061499588, -1.1088260060177069, 32.671604657645, 11.055134963498881]
  metrics:
    stroke_amplitude_deg: 73.54635164395211
    mean_lift_N: 0.023850195971720597
    mean_lift_gf: 2.4320431515064365
    mean_drag_N: 0.014449792306554589
    lift_to_drag: 1.6505563170552895
    lift_coefficient: 1.3934145194102108
    aero_power_W: 0.06540535100274388
    damping_power_W: 0.0010474930926909149
    input_power_W: 0.06644657446821556
    rotation_amplitude_deg: 67.1157377709485
    alpha_midstroke_deg: 24.90877241173052
    flip_phase_deg: -14.167160993244124
    flip_duration: 0.15025
    floquet_multipliers:
    - [0.0016047649407337355, 0.2703193768115676]
    - [0.0016047649407337355, -0.2703193768115676]
    - [0.0009623584722091598, 0.0]
    - [4.114248612355719e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.435591329438737e-05}
  stable: true
  collocation_multipliers:
  - [0.0016047649407337355, 0.2703193768115676]
  - [0.0016047649407337355, -0.2703193768115676]
  - [0.0009623584722091598, 0.0]
  - [4.114248612355719e-08, 0.0]
  arclength: 6.21100566064481
  newton_iterations: 3
- parameter: 7.755142804569472
  frequency_hz: 7.75514280457
  initial_state: [1.098761430182724, -1.1112083144648748, 32.85324587335175, 10.680408908393131]
  metrics:
    stroke_amplitude_deg: 73.67791579407016
    mean_lift_N: 0.023959451319114172
    mean_lift_gf: 2.4431840964156133
    mean_drag_N: 0.014497923076346423
    lift_to_drag: 1.6526126668587704
    lift_coefficient: 1.3923075451390443
    aero_power_W: 0.06582571017732261
    damping_power_W: 0.0010518997246496801
    input_power_W: 0.06687917944779453
    rotation_amplitude_deg: 67.12292131748553
    alpha_midstroke_deg: 24.895959228503393
    flip_phase_deg: -14.206424316944235
    flip_duration: 0.14950000000000002
    floquet_multipliers:
    - [0.20325076592503885, 0.27240632471976434]
    - [0.20325076592503885, -0.27240632471976434]
    - [0.003389837733233186, 0.0]
    - [6.911146230121085e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.346837738146907e-05}
  stable: true
  collocation_multipliers:
  - [0.20325076592503885, 0.27240632471976434]
  - [0.20325076592503885, -0.27240632471976434]
  - [0.003389837733233186, 0.0]
  - [6.911146230121085e-09, 0.0]
  arclength: 6.245280889043044
  newton_iterations: 4
- parameter: 7.77117486924744
  frequency_hz: 7.77117486925
  initial_state: [1.1001075021472468, -1.1169581968213587, 33.28454873242832, 10.074259253150624]
  metrics:
    stroke_amplitude_deg: 73.99107516909237
    mean_lift_N: 0.024219260031746386
    mean_lift_gf: 2.469677212070012
    mean_drag_N: 0.014616000947298612
    lift_to_drag: 1.6570373879335776
    lift_coefficient: 1.3897651005436682
    aero_power_W: 0.06683127956931448
    damping_power_W: 0.0010626002317044199
    input_power_W: 0.0679043790106273
    rotation_amplitude_deg: 67.14425512322936
    alpha_midstroke_deg: 24.942045498654178
    flip_phase_deg: -14.276315285265806
    flip_duration: 0.14825
    floquet_multipliers:
    - [-0.05029174252002962, 0.2230173287532887]
    - [-0.05029174252002962, -0.2230173287532887]
    - [0.00030692198058813, 0.0]
    - [1.6559420015510982e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001546175631289474}
  stable: true
  collocation_multipliers:
  - [-0.05029174252002962, 0.2230173287532887]
  - [-0.05029174252002962, -0.2230173287532887]
  - [0.00030692198058813, 0.0]
  - [1.6559420015510982e-07, 0.0]
  arclength: 6.289838685960747
  newton_iterations: 6
- parameter: 7.7814768604649105
  frequency_hz: 7.78147686046
  initial_state: [1.1002455891571683, -1.118983789605644, 33.58363639127799, 9.81586009680081]
  metrics:
    stroke_amplitude_deg: 74.16935034343227
    mean_lift_N: 0.024391814207039945
    mean_lift_gf: 2.4872728410864
    mean_drag_N: 0.014710847033911218
    lift_to_drag: 1.6580835998642574
    lift_coefficient: 1.389260423084953
    aero_power_W: 0.06755704416872477
    damping_power_W: 0.0010694107778897533
    input_power_W: 0.0686202916065795
    rotation_amplitude_deg: 67.15687071052778
    alpha_midstroke_deg: 24.89591492075761
    flip_phase_deg: -14.296857975262137
    flip_duration: 0.148
    floquet_multipliers:
    - [-0.03265389983811899, 0.231019814847818]
    - [-0.03265389983811899, -0.231019814847818]
    - [3.5129200134717564e-05, 0.0]
    - [1.3345276605358399e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.981803910658921e-05}
  stable: true
  collocation_multipliers:
  - [-0.03265389983811899, 0.231019814847818]
  - [-0.03265389983811899, -0.231019814847818]
  - [3.5129200134717564e-05, 0.0]
  - [1.3345276605358399e-06, 0.0]
  arclength: 6.334396482878451
  newton_iterations: 5
- parameter: 7.798942487872817
  frequency_hz: 7.79894248787
  initial_state: [1.1004310200270333, -1.1165526227730924, 33.98434682419089, 10.796503217833628]
  metrics:
    stroke_amplitude_deg: 74.38776495013833
    mean_lift_N: 0.02465715136795637
    mean_lift_gf: 2.514329701575601
    mean_drag_N: 0.014851366885900472
    lift_to_drag: 1.6602614127973143
    lift_coefficient: 1.3898918769745563
    aero_power_W: 0.06854063507896577
    damping_power_W: 0.0010713401006198046
    input_power_W: 0.06961764438779401
    rotation_amplitude_deg: 67.16132803587895
    alpha_midstroke_deg: 24.894192081801478
    flip_phase_deg: -14.20702054323471
    flip_duration: 0.14925000000000002
    floquet_multipliers:
    - [-0.07215473127120309, 0.24526501534640002]
    - [-0.07215473127120309, -0.24526501534640002]
    - [0.022621097481253547, 0.0]
    - [1.4972890180982585e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.143349661273316e-05}
  stable: true
  collocation_multipliers:
  - [-0.07215473127120309, 0.24526501534640002]
  - [-0.07215473127120309, -0.24526501534640002]
  - [0.022621097481253547, 0.0]
  - [1.4972890180982585e-09, 0.0]
  arclength: 6.392321618871465
  newton_iterations: 5
- parameter: 7.814887842367406
  frequency_hz: 7.81488784237
  initial_state: [1.1001819268144846, -1.1129114075284472, 34.36354339708135, 10.707357207278825]
  metrics:
    stroke_amplitude_deg: 74.5846616884557
    mean_lift_N: 0.02489819055007582
    mean_lift_gf: 2.5389088577726153
    mean_drag_N: 0.014982187598064842
    lift_to_drag: 1.6618528093515375
    lift_coefficient: 1.390387357713555
    aero_power_W: 0.06949695149614007
    damping_power_W: 0.0010749913144692137
    input_power_W: 0.0705788696642902
    rotation_amplitude_deg: 67.1714163904755
    alpha_midstroke_deg: 24.91129742349427
    flip_phase_deg: -14.193997231502689
    flip_duration: 0.1505
    floquet_multipliers:
    - [-0.05231815959700779, 0.1432777092572715]
    - [-0.05231815959700779, -0.1432777092572715]
    - [-1.982288119709277e-06, 9.575933534849825e-06]
    - [-1.982288119709277e-06, -9.575933534849825e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.81434487950012e-05}
  stable: true
  collocation_multipliers:
  - [-0.05231815959700779, 0.1432777092572715]
  - [-0.05231815959700779, -0.1432777092572715]
  - [-1.982288119709277e-06, 9.575933534849825e-06]
  - [-1.982288119709277e-06, -9.575933534849825e-06]
  arclength: 6.467624295662384
  newton_iterations: 5
- parameter: 7.835847374622615
  frequency_hz: 7.83584737462
  initial_state: [1.099932486503048, -1.1125118359166675, 34.92384203815006, 9.725976877357366]
  metrics:
    stroke_amplitude_deg: 74.90033691337254
    mean_lift_N: 0.025232250074058146
    mean_lift_gf: 2.572973449043062
    mean_drag_N: 0.015160053222488902
    lift_to_drag: 1.6643905996733461
    lift_coefficient: 1.38972564702245
    aero_power_W: 0.07089886297794218
    damping_power_W: 0.0010858347678994044
    input_power_W: 0.07197810085877619
    rotation_amplitude_deg: 67.19697295037057
    alpha_midstroke_deg: 24.910006155768965
    flip_phase_deg: -14.265506579406818
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.04619561282288295, 0.2847076347557708]
    - [0.04619561282288295, -0.2847076347557708]
    - [0.0041931636917862435, 0.0]
    - [6.084384532647407e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.16513076433358e-05}
  stable: true
  collocation_multipliers:
  - [0.04619561282288295, 0.2847076347557708]
  - [0.04619561282288295, -0.2847076347557708]
  - [0.0041931636917862435, 0.0]
  - [6.084384532647407e-09, 0.0]
  arclength: 6.565517775490578
  newton_iterations: 7
- parameter: 7.846998428741562
  frequency_hz: 7.84699842874
  initial_state: [1.1001937158383455, -1.112841236710929, 35.209930740662266, 8.946364010512164]
  metrics:
    stroke_amplitude_deg: 75.08337045532515
    mean_lift_N: 0.025407621614803744
    mean_lift_gf: 2.590856369382383
    mean_drag_N: 0.015243236963406612
    lift_to_drag: 1.66681274297566
    lift_coefficient: 1.3886152600688522
    aero_power_W: 0.07160807073928485
    damping_power_W: 0.0010917941688808035
    input_power_W: 0.07270206345747998
    rotation_amplitude_deg: 67.20658262219133
    alpha_midstroke_deg: 24.888569474462052
    flip_phase_deg: -14.329496003209654
    flip_duration: 0.1505
    floquet_multipliers:
    - [-0.12161560028743958, 0.150289641975594]
    - [-0.12161560028743958, -0.150289641975594]
    - [0.007463379218630374, 0.0]
    - [7.0221265166653755e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.0240535271913194e-05}
  stable: true
  collocation_multipliers:
  - [-0.12161560028743958, 0.150289641975594]
  - [-0.12161560028743958, -0.150289641975594]
  - [0.007463379218630374, 0.0]
  - [7.0221265166653755e-09, 0.0]
  arclength: 6.624253863387495
  newton_iterations: 6
- parameter: 7.863445013141522
  frequency_hz: 7.86344501314
  initial_state: [1.1002589705114707, -1.1145335309175346, 35.65851759135257, 7.936028778146715]
  metrics:
    stroke_amplitude_deg: 75.35693786863173
    mean_lift_N: 0.025674369007347934
    mean_lift_gf: 2.6180570334770725
    mean_drag_N: 0.01537501452235171
    lift_to_drag: 1.669876081744401
    lift_coefficient: 1.3872034377378442
    aero_power_W: 0.07272396826724335
    damping_power_W: 0.001101944375776616
    input_power_W: 0.0738265763684681
    rotation_amplitude_deg: 67.22673877175882
    alpha_midstroke_deg: 24.898140730235703
    flip_phase_deg: -14.417176014005111
    flip_duration: 0.14975000000000002
    floquet_multipliers:
    - [-0.13770289879667963, 0.16404349883530264]
    - [-0.13770289879667963, -0.16404349883530264]
    - [0.009158348082488905, 0.0]
    - [4.652629397864949e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.990332218754194e-06}
  stable: true
  collocation_multipliers:
  - [-0.13770289879667963, 0.16404349883530264]
  - [-0.13770289879667963, -0.16404349883530264]
  - [0.009158348082488905, 0.0]
  - [4.652629397864949e-09, 0.0]
  arclength: 6.682989951284412
  newton_iterations: 6
- parameter: 7.872096982709751
  frequency_hz: 7.87209698271
  initial_state: [1.100390857558617, -1.1157162714140827, 35.891460662566594, 7.355209858862392]
  metrics:
    stroke_amplitude_deg: 75.50508657460044
    mean_lift_N: 0.025814253546009868
    mean_lift_gf: 2.632321286678924
    mean_drag_N: 0.015440280981421015
    lift_to_drag: 1.6718771877967538
    lift_coefficient: 1.3862413557663675
    aero_power_W: 0.0732994640793333
    damping_power_W: 0.0011072478862433302
    input_power_W: 0.07441320543008084
    rotation_amplitude_deg: 67.23369906771985
    alpha_midstroke_deg: 24.860173090900954
    flip_phase_deg: -14.468982440027448
    flip_duration: 0.14925000000000002
    floquet_multipliers:
    - [-0.07310625650722029, 0.20371871135338573]
    - [-0.07310625650722029, -0.20371871135338573]
    - [0.0012647377546821429, 0.0]
    - [3.1526983335209086e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.726226032978249e-05}
  stable: true
  collocation_multipliers:
  - [-0.07310625650722029, 0.20371871135338573]
  - [-0.07310625650722029, -0.20371871135338573]
  - [0.0012647377546821429, 0.0]
  - [3.1526983335209086e-08, 0.0]
  arclength: 6.71235799523287
  newton_iterations: 7
- parameter: 7.874726192892263
  frequency_hz: 7.87472619289
  initial_state: [1.1004587828844812, -1.1162856993502583, 35.971795878687686, 7.106677659144721]
  metrics:
    stroke_amplitude_deg: 75.55809304977109
    mean_lift_N: 0.02586028418819995
    mean_lift_gf: 2.637015105892425
    mean_drag_N: 0.015463431800451977
    lift_to_drag: 1.6723509064426492
    lift_coefficient: 1.385839586853135
    aero_power_W: 0.07350086237737972
    damping_power_W: 0.001109617644297906
    input_power_W: 0.07461391289891571
    rotation_amplitude_deg: 67.23560031407031
    alpha_midstroke_deg: 24.855408914311845
    flip_phase_deg: -14.490422084303914
    flip_duration: 0.14900000000000002
    floquet_multipliers:
    - [0.12027181252025144, 0.3194420807535306]
    - [0.12027181252025144, -0.3194420807535306]
    - [1.1617665111473917e-05, 0.0]
    - [1.3478207200629911e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.600854056173216e-05}
  stable: true
  collocation_multipliers:
  - [0.12027181252025144, 0.3194420807535306]
  - [0.12027181252025144, -0.3194420807535306]
  - [1.1617665111473917e-05, 0.0]
  - [1.3478207200629911e-06, 0.0]
  arclength: 6.729978821601946
  newton_iterations: 5
- parameter: 7.877455534735947
  frequency_hz: 7.87745553474
  initial_state: [1.1002731402115722, -1.116631997843839, 36.0640402640685, 6.954052814330345]
  metrics:
    stroke_amplitude_deg: 75.60582528650046
    mean_lift_N: 0.025910208736598342
    mean_lift_gf: 2.642105993035169
    mean_drag_N: 0.015494756227190112
    lift_to_drag: 1.672192085934934
    lift_coefficient: 1.3858015582224261
    aero_power_W: 0.07373938728995699
    damping_power_W: 0.001112274709676886
    input_power_W: 0.07484105247908039
    rotation_amplitude_deg: 67.24734706488294
    alpha_midstroke_deg: 24.902470265081675
    flip_phase_deg: -14.50269772217885
    flip_duration: 0.14875
    floquet_multipliers:
    - [-0.09956120575882278, 0.22268432885996906]
    - [-0.09956120575882278, -0.22268432885996906]
    - [0.0028496232401406156, 0.0]
    - [1.0709811721090655e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014176070755354974}
  stable: true
  collocation_multipliers:
  - [-0.09956120575882278, 0.22268432885996906]
  - [-0.09956120575882278, -0.22268432885996906]
  - [0.0028496232401406156, 0.0]
  - [1.0709811721090655e-08, 0.0]
  arclength: 6.752885895881743
  newton_iterations: 4
- parameter: 7.886206416223477
  frequency_hz: 7.88620641622
  initial_state: [1.1004182962592355, -1.1180388150829634, 36.29930852077321, 6.386115429845709]
  metrics:
    stroke_amplitude_deg: 75.757060268786
    mean_lift_N: 0.0260520545801148
    mean_lift_gf: 2.6565702436728955
    mean_drag_N: 0.015559368883774327
    lift_to_drag: 1.6743644793512475
    lift_coefficient: 1.3847521327916628
    aero_power_W: 0.07432079345994227
    damping_power_W: 0.0011176585804091638
    input_power_W: 0.0754355410256985
    rotation_amplitude_deg: 67.25448065601687
    alpha_midstroke_deg: 24.86580872473995
    flip_phase_deg: -14.554462699249573
    flip_duration: 0.14825
    floquet_multipliers:
    - [-0.09437358141745542, 0.18611247256527172]
    - [-0.09437358141745542, -0.18611247256527172]
    - [0.002793561622993836, 0.0]
    - [1.3786920481163925e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.858943163081651e-05}
  stable: true
  collocation_multipliers:
  - [-0.09437358141745542, 0.18611247256527172]
  - [-0.09437358141745542, -0.18611247256527172]
  - [0.002793561622993836, 0.0]
  - [1.3786920481163925e-08, 0.0]
  arclength: 6.782665092445479
  newton_iterations: 8
- parameter: 7.889413618918148
  frequency_hz: 7.88941361892
  initial_state: [1.1006284652471765, -1.1187406225825425, 36.378994433012906, 6.139511664905658]
  metrics:
    stroke_amplitude_deg: 75.81615814421886
    mean_lift_N: 0.02610260538996625
    mean_lift_gf: 2.661724991711364
    mean_drag_N: 0.015578227041199797
    lift_to_drag: 1.6755825499867598
    lift_coefficient: 1.3841508735869419
    aero_power_W: 0.0745126751032655
    damping_power_W: 0.0011194151096794573
    input_power_W: 0.07563944033008271
    rotation_amplitude_deg: 67.25434055231567
    alpha_midstroke_deg: 24.90545936245531
    flip_phase_deg: -14.577572779997006
    flip_duration: 0.148
    floquet_multipliers:
    - [0.0686643363171644, 0.303780821421908]
    - [0.0686643363171644, -0.303780821421908]
    - [6.384815866045118e-05, 0.0]
    - [2.9228346364856014e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.717307671351298e-05}
  stable: true
  collocation_multipliers:
  - [0.0686643363171644, 0.303780821421908]
  - [0.0686643363171644, -0.303780821421908]
  - [6.384815866045118e-05, 0.0]
  - [2.9228346364856014e-07, 0.0]
  arclength: 6.800532610383722
  newton_iterations: 4
- parameter: 7.891689950392502
  frequency_hz: 7.89168995039
  initial_state: [1.1003936012998872, -1.1190683263165861, 36.465524040393696, 5.998734178556303]
  metrics:
    stroke_amplitude_deg: 75.85862304876504
    mean_lift_N: 0.026147257296038208
    mean_lift_gf: 2.6662782189675585
    mean_drag_N: 0.015608634822984139
    lift_to_drag: 1.6751790014034835
    lift_coefficient: 1.3841678968584006
    aero_power_W: 0.07473959733582539
    damping_power_W: 0.0011221343945419988
    input_power_W: 0.0758515091721607
    rotation_amplitude_deg: 67.26041883005577
    alpha_midstroke_deg: 24.894201467081984
    flip_phase_deg: -14.588153244323108
    flip_duration: 0.148
    floquet_multipliers:
    - [0.21148164387487328, 0.2261736008693302]
    - [0.21148164387487328, -0.2261736008693302]
    - [0.05327553128586987, 0.0]
    - [3.4301210773493e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001347706633428074}
  stable: true
  collocation_multipliers:
  - [0.21148164387487328, 0.2261736008693302]
  - [0.21148164387487328, -0.2261736008693302]
  - [0.05327553128586987, 0.0]
  - [3.4301210773493e-10, 0.0]
  arclength: 6.823760383703436
  newton_iterations: 4
- parameter: 7.897692340230693
  frequency_hz: 7.89769234023
  initial_state: [1.1006735881685348, -1.1203057514428831, 36.617896343191326, 5.58831581310241]
  metrics:
    stroke_amplitude_deg: 75.96591175183153
    mean_lift_N: 0.026242663606577107
    mean_lift_gf: 2.676006955135251
    mean_drag_N: 0.015646717163076505
    lift_to_drag: 1.6771993340881224
    lift_coefficient: 1.3831922670001384
    aero_power_W: 0.07511063924107635
    damping_power_W: 0.0011255133503150845
    input_power_W: 0.07624036069231899
    rotation_amplitude_deg: 67.26629808541153
    alpha_midstroke_deg: 24.878117181232334
    flip_phase_deg: -14.626666084346851
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [0.21599891645591468, 0.22526999587646027]
    - [0.21599891645591468, -0.22526999587646027]
    - [0.03812217135922402, 0.0]
    - [4.6124583648144805e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.5195186504149116e-05}
  stable: true
  collocation_multipliers:
  - [0.21599891645591468, 0.22526999587646027]
  - [0.21599891645591468, -0.22526999587646027]
  - [0.03812217135922402, 0.0]
  - [4.6124583648144805e-10, 0.0]
  arclength: 6.83885843636125
  newton_iterations: 5
- parameter: 7.89988463746508
  frequency_hz: 7.89988463747
  initial_state: [1.1004582544543478, -1.1204335550979385, 36.69170526878343, 5.502631572226706]
  metrics:
    stroke_amplitude_deg: 76.00120307143577
    mean_lift_N: 0.02628255059336045
    mean_lift_gf: 2.680074295846232
    mean_drag_N: 0.015672018294695847
    lift_to_drag: 1.6770367478613593
    lift_coefficient: 1.383240344987243
    aero_power_W: 0.07530322877628323
    damping_power_W: 0.0011274567303314025
    input_power_W: 0.07642388054772561
    rotation_amplitude_deg: 67.27062319496822
    alpha_midstroke_deg: 24.86243249910823
    flip_phase_deg: -14.633471820693272
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [0.01584223845697478, 0.27796520014923115]
    - [0.01584223845697478, -0.27796520014923115]
    - [3.160930681992169e-05, 0.0]
    - [6.913248565646519e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.904231033872278e-05}
  stable: true
  collocation_multipliers:
  - [0.01584223845697478, 0.27796520014923115]
  - [0.01584223845697478, -0.27796520014923115]
  - [3.160930681992169e-05, 0.0]
  - [6.913248565646519e-07, 0.0]
  arclength: 6.858485904816409
  newton_iterations: 4
- parameter: 7.904462211088293
  frequency_hz: 7.90446221109
  initial_state: [1.1008004969067753, -1.1217034526340337, 36.80806983125176, 5.142004707421468]
  metrics:
    stroke_amplitude_deg: 76.08981157746068
    mean_lift_N: 0.026356294773556804
    mean_lift_gf: 2.6875941094621307
    mean_drag_N: 0.01569922736114876
    lift_to_drag: 1.678827509612437
    lift_coefficient: 1.3822902822444247
    aero_power_W: 0.07558324293566815
    damping_power_W: 0.001130227588928529
    input_power_W: 0.07672118414888263
    rotation_amplitude_deg: 67.27356966659393
    alpha_midstroke_deg: 24.887652705829645
    flip_phase_deg: -14.667171413474705
    flip_duration: 0.14700000000000002
    floquet_multipliers:
    - [0.00024576584623204646, 0.2836942053217487]
    - [0.00024576584623204646, -0.2836942053217487]
    - [9.51891736198085e-05, 0.0]
    - [2.1123285735294498e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010054099622575629}
  stable: true
  collocation_multipliers:
  - [0.00024576584623204646, 0.2836942053217487]
  - [0.00024576584623204646, -0.2836942053217487]
  - [9.51891736198085e-05, 0.0]
  - [2.1123285735294498e-07, 0.0]
  arclength: 6.884001613808116
  newton_iterations: 4
- parameter: 7.908874087304241
  frequency_hz: 7.9088740873
  initial_state: [1.100660001302543, -1.1226468142809674, 36.954465528319204, 4.839734672384822]
  metrics:
    stroke_amplitude_deg: 76.1745479200668
    mean_lift_N: 0.026437186001545765
    mean_lift_gf: 2.6958427191289345
    mean_drag_N: 0.015745298880858925
    lift_to_drag: 1.679052662105045
    lift_coefficient: 1.3819066410656249
    aero_power_W: 0.07595941497649339
    damping_power_W: 0.0011346012505059505
    input_power_W: 0.07708548869051307
    rotation_amplitude_deg: 67.28576205352435
    alpha_midstroke_deg: 24.865689049589395
    flip_phase_deg: -14.692366036891642
    flip_duration: 0.14650000000000002
    floquet_multipliers:
    - [0.06330258559513666, 0.26405692002252107]
    - [0.06330258559513666, -0.26405692002252107]
    - [0.003979727610782401, 0.0]
    - [5.7130531619488316e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011062440715016206}
  stable: true
  collocation_multipliers:
  - [0.06330258559513666, 0.26405692002252107]
  - [0.06330258559513666, -0.26405692002252107]
  - [0.003979727610782401, 0.0]
  - [5.7130531619488316e-09, 0.0]
  arclength: 6.917172035497335
  newton_iterations: 4
- parameter: 7.915853214951999
  frequency_hz: 7.91585321495
  initial_state: [1.1006324226463284, -1.1237731483866473, 37.149280280754596, 4.471213043767904]
  metrics:
    stroke_amplitude_deg: 76.29372210927266
    mean_lift_N: 0.026553352253050923
    mean_lift_gf: 2.7076883801350027
    mean_drag_N: 0.01580017134384991
    lift_to_drag: 1.6805736896889163
    lift_coefficient: 1.3812072739207033
    aero_power_W: 0.07644660609288505
    damping_power_W: 0.0011390045930478013
    input_power_W: 0.07757981952635125
    rotation_amplitude_deg: 67.29179401504577
    alpha_midstroke_deg: 24.841550680224813
    flip_phase_deg: -14.725700379803323
    flip_duration: 0.146
    floquet_multipliers:
    - [0.02953935259500095, 0.2702325277395843]
    - [0.02953935259500095, -0.2702325277395843]
    - [0.0005001477686057103, 0.0]
    - [4.437091833020601e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.464775784420103e-05}
  stable: true
  collocation_multipliers:
  - [0.02953935259500095, 0.2702325277395843]
  - [0.02953935259500095, -0.2702325277395843]
  - [0.0005001477686057103, 0.0]
  - [4.437091833020601e-08, 0.0]
  arclength: 6.960293583693319
  newton_iterations: 4
- parameter: 7.92473357736279
  frequency_hz: 7.92473357736
  initial_state: [1.1007613310999982, -1.1258900205474958, 37.40695949734391, 3.9460969993235055]
  metrics:
    stroke_amplitude_deg: 76.45996131334127
    mean_lift_N: 0.026706120495520295
    mean_lift_gf: 2.723266405502419
    mean_drag_N: 0.01587264320487919
    lift_to_drag: 1.682525093697749
    lift_coefficient: 1.3800216075466318
    aero_power_W: 0.07709095034486142
    damping_power_W: 0.0011455321669908468
    input_power_W: 0.07823082023631256
    rotation_amplitude_deg: 67.30460145327243
    alpha_midstroke_deg: 24.851100351626
    flip_phase_deg: -14.771950202888535
    flip_duration: 0.14525000000000002
    floquet_multipliers:
    - [0.10795163762713761, 0.27446429589796234]
    - [0.10795163762713761, -0.27446429589796234]
    - [0.0008941146682736624, 0.0]
    - [2.0441298444228037e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.237908950214138e-05}
  stable: true
  collocation_multipliers:
  - [0.10795163762713761, 0.27446429589796234]
  - [0.10795163762713761, -0.27446429589796234]
  - [0.0008941146682736624, 0.0]
  - [2.0441298444228037e-08, 0.0]
  arclength: 7.016351596348098
  newton_iterations: 3
- parameter: 7.940016914329063
  frequency_hz: 7.94001691433
  initial_state: [1.1010293378049911, -1.1294776893137246, 37.83329716854128, 3.5097490624593677]
  metrics:
    stroke_amplitude_deg: 76.73255038061907
    mean_lift_N: 0.02696631225164298
    mean_lift_gf: 2.749798580722569
    mean_drag_N: 0.01599337838374197
    lift_to_drag: 1.686092306742115
    lift_coefficient: 1.3782627179128628
    aero_power_W: 0.07814832011400018
    damping_power_W: 0.0011545215500462008
    input_power_W: 0.07931011683020225
    rotation_amplitude_deg: 67.31402428733968
    alpha_midstroke_deg: 24.890529008353685
    flip_phase_deg: -14.813740670485544
    flip_duration: 0.14450000000000002
    floquet_multipliers:
    - [0.010224974069213893, 0.24848608917857737]
    - [0.010224974069213893, -0.24848608917857737]
    - [0.0003502052430592979, 0.0]
    - [6.705602460655452e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.173061958099662e-05}
  stable: true
  collocation_multipliers:
  - [0.010224974069213893, 0.24848608917857737]
  - [0.010224974069213893, -0.24848608917857737]
  - [0.0003502052430592979, 0.0]
  - [6.705602460655452e-08, 0.0]
  arclength: 7.089227012799311
  newton_iterations: 5
- parameter: 7.960590404354947
  frequency_hz: 7.96059040435
  initial_state: [1.1001394441456656, -1.1305018731315455, 38.38723930034997, 4.615173303724601]
  metrics:
    stroke_amplitude_deg: 77.01501876746799
    mean_lift_N: 0.02731071548115468
    mean_lift_gf: 2.7849179364160728
    mean_drag_N: 0.01617793923771081
    lift_to_drag: 1.6881455097502989
    lift_coefficient: 1.3784919690593453
    aero_power_W: 0.07956516139702664
    damping_power_W: 0.0011615403712711722
    input_power_W: 0.08072737001511197
    rotation_amplitude_deg: 67.3310862534412
    alpha_midstroke_deg: 24.83895622719972
    flip_phase_deg: -14.761729521982613
    flip_duration: 0.14550000000000002
    floquet_multipliers:
    - [-0.03077246336449309, 0.19368655603153617]
    - [-0.03077246336449309, -0.19368655603153617]
    - [0.011204538250991262, 0.0]
    - [3.1839813745273523e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.277822181417975e-06}
  stable: true
  collocation_multipliers:
  - [-0.03077246336449309, 0.19368655603153617]
  - [-0.03077246336449309, -0.19368655603153617]
  - [0.011204538250991262, 0.0]
  - [3.1839813745273523e-09, 0.0]
  arclength: 7.183965054185888
  newton_iterations: 6
- parameter: 7.979319552474668
  frequency_hz: 7.97931955247
  initial_state: [1.09895032334778, -1.1278099180276857, 38.8704150120225, 5.644840357720282]
  metrics:
    stroke_amplitude_deg: 77.2420498443971
    mean_lift_N: 0.027614554216585985
    mean_lift_gf: 2.815900864881074
    mean_drag_N: 0.016343787211544974
    lift_to_drag: 1.6896055889102333
    lift_coefficient: 1.3791493882610306
    aero_power_W: 0.08082768767118803
    damping_power_W: 0.0011663075665908854
    input_power_W: 0.08199104489592393
    rotation_amplitude_deg: 67.34586160072514
    alpha_midstroke_deg: 24.841976529710614
    flip_phase_deg: -14.727171480878122
    flip_duration: 0.14675000000000002
    floquet_multipliers:
    - [0.11591869508906576, 0.32281567198742944]
    - [0.11591869508906576, -0.32281567198742944]
    - [0.004488473110844688, 0.0]
    - [2.4207664687118324e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.598370844926007e-05}
  stable: true
  collocation_multipliers:
  - [0.11591869508906576, 0.32281567198742944]
  - [0.11591869508906576, -0.32281567198742944]
  - [0.004488473110844688, 0.0]
  - [2.4207664687118324e-09, 0.0]
  arclength: 7.278703095572466
  newton_iterations: 5
- parameter: 8.002554973552504
  frequency_hz: 8.00255497355
  initial_state: [1.097847910503429, -1.1259777900447707, 39.48855564470402, 5.217067567315564]
  metrics:
    stroke_amplitude_deg: 77.57243383870858
    mean_lift_N: 0.02799422361121603
    mean_lift_gf: 2.854616368608651
    mean_drag_N: 0.01653204307793605
    lift_to_drag: 1.6933311556983301
    lift_coefficient: 1.3781891632554084
    aero_power_W: 0.08243723732233285
    damping_power_W: 0.0011766343472468712
    input_power_W: 0.08362050269703838
    rotation_amplitude_deg: 67.36624694245934
    alpha_midstroke_deg: 24.81367305105283
    flip_phase_deg: -14.795503167537856
    flip_duration: 0.14675000000000002
    floquet_multipliers:
    - [0.16656901845320632, 0.2738971948316248]
    - [0.16656901845320632, -0.2738971948316248]
    - [0.0004914487577842547, 0.0]
    - [2.355113239689402e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.929906236855153e-05}
  stable: true
  collocation_multipliers:
  - [0.16656901845320632, 0.2738971948316248]
  - [0.16656901845320632, -0.2738971948316248]
  - [0.0004914487577842547, 0.0]
  - [2.355113239689402e-08, 0.0]
  arclength: 7.401862549375015
  newton_iterations: 7
- parameter: 8.01239710848369
  frequency_hz: 8.01239710848
  initial_state: [1.097037101961521, -1.1259311268490853, 39.78644141324834, 4.889612765316044]
  metrics:
    stroke_amplitude_deg: 77.72432986657331
    mean_lift_N: 0.028165903576430642
    mean_lift_gf: 2.872122853005934
    mean_drag_N: 0.016625760447010467
    lift_to_drag: 1.6941121981277703
    lift_coefficient: 1.3778354540071338
    aero_power_W: 0.08322422140110139
    damping_power_W: 0.0011833269239889905
    input_power_W: 0.08439758058578753
    rotation_amplitude_deg: 67.3741675996821
    alpha_midstroke_deg: 24.86240164488598
    flip_phase_deg: -14.834653709265444
    flip_duration: 0.14650000000000002
    floquet_multipliers:
    - [-0.054332125582795536, 0.1904489511664006]
    - [-0.054332125582795536, -0.1904489511664006]
    - [0.0010672335901899753, 0.0]
    - [2.6839629885478646e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011810456216476994}
  stable: true
  collocation_multipliers:
  - [-0.054332125582795536, 0.1904489511664006]
  - [-0.054332125582795536, -0.1904489511664006]
  - [0.0010672335901899753, 0.0]
  - [2.6839629885478646e-08, 0.0]
  arclength: 7.4757582216565455
  newton_iterations: 5
- parameter: 8.02908138913659
  frequency_hz: 8.02908138914
  initial_state: [1.0965337821925378, -1.1256996914358341, 40.24220864283181, 3.9653011343619755]
  metrics:
    stroke_amplitude_deg: 77.9927031654543
    mean_lift_N: 0.028444390067583626
    mean_lift_gf: 2.9005205720183374
    mean_drag_N: 0.016753946816612575
    lift_to_drag: 1.6977724937851213
    lift_coefficient: 1.3761619014889104
    aero_power_W: 0.08441233587062168
    damping_power_W: 0.001192918651870973
    input_power_W: 0.08561178749975226
    rotation_amplitude_deg: 67.39181428042967
    alpha_midstroke_deg: 24.826769569445002
    flip_phase_deg: -14.927500915282254
    flip_duration: 0.14575000000000002
    floquet_multipliers:
    - [-0.10863390841504403, 0.14618876280458043]
    - [-0.10863390841504403, -0.14618876280458043]
    - [0.01272137659907591, 0.0]
    - [2.6175148329110316e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.630931966735261e-05}
  stable: true
  collocation_multipliers:
  - [-0.10863390841504403, 0.14618876280458043]
  - [-0.10863390841504403, -0.14618876280458043]
  - [0.01272137659907591, 0.0]
  - [2.6175148329110316e-09, 0.0]
  arclength: 7.5718225956225345
  newton_iterations: 5
- parameter: 8.056017179842199
  frequency_hz: 8.05601717984
  initial_state: [1.094965886423156, -1.126791153640737, 41.03909212969784, 2.4973739160278674]
  metrics:
    stroke_amplitude_deg: 78.43928365462858
    mean_lift_N: 0.02891379508843246
    mean_lift_gf: 2.948386563039617
    mean_drag_N: 0.01698681129190554
    lift_to_drag: 1.7021320006192275
    lift_coefficient: 1.373756198355269
    aero_power_W: 0.08651918124630392
    damping_power_W: 0.0012119880339276946
    input_power_W: 0.08772543701830277
    rotation_amplitude_deg: 67.4297995462618
    alpha_midstroke_deg: 24.81732469060591
    flip_phase_deg: -15.074283201473616
    flip_duration: 0.14450000000000002
    floquet_multipliers:
    - [-0.014239229208316759, 0.2311918469236972]
    - [-0.014239229208316759, -0.2311918469236972]
    - [-3.9700322897509724e-06, 1.8949457618805032e-06]
    - [-3.9700322897509724e-06, -1.8949457618805032e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.534321313959967e-05}
  stable: true
  collocation_multipliers:
  - [-0.014239229208316759, 0.2311918469236972]
  - [-0.014239229208316759, -0.2311918469236972]
  - [-3.9700322897509724e-06, 1.8949457618805032e-06]
  - [-3.9700322897509724e-06, -1.8949457618805032e-06]
  arclength: 7.6967062817783205
  newton_iterations: 8
- parameter: 8.068305567208535
  frequency_hz: 8.06830556721
  initial_state: [1.0942012679344342, -1.1274642509634614, 41.39932804765206, 1.8865171514629755]
  metrics:
    stroke_amplitude_deg: 78.64015755525732
    mean_lift_N: 0.029127432066636916
    mean_lift_gf: 2.9701714720762866
    mean_drag_N: 0.01709044085187233
    lift_to_drag: 1.7043113351546975
    lift_coefficient: 1.3726548343694063
    aero_power_W: 0.08747308435769315
    damping_power_W: 0.0012203157390440003
    input_power_W: 0.08868685884579562
    rotation_amplitude_deg: 67.44196117548539
    alpha_midstroke_deg: 24.84368718739003
    flip_phase_deg: -15.136293172038899
    flip_duration: 0.14375
    floquet_multipliers:
    - [0.1447680431336571, 0.26033696186712757]
    - [0.1447680431336571, -0.26033696186712757]
    - [0.005630374134980717, 0.0]
    - [1.8947206235779926e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.375671014459983e-05}
  stable: true
  collocation_multipliers:
  - [0.1447680431336571, 0.26033696186712757]
  - [0.1447680431336571, -0.26033696186712757]
  - [0.005630374134980717, 0.0]
  - [1.8947206235779926e-09, 0.0]
  arclength: 7.771636493471792
  newton_iterations: 5
- parameter: 8.082827978095345
  frequency_hz: 8.0828279781
  initial_state: [1.093475801788145, -1.128643414614187, 41.82887640989311, 0.964816455375427]
  metrics:
    stroke_amplitude_deg: 78.8902260056561
    mean_lift_N: 0.0293833547131801
    mean_lift_gf: 2.996268319271117
    mean_drag_N: 0.017210993547880554
    lift_to_drag: 1.7072433750809528
    lift_coefficient: 1.3710108017301215
    aero_power_W: 0.08860923211386397
    damping_power_W: 0.0012307179615601435
    input_power_W: 0.08983664452539805
    rotation_amplitude_deg: 67.45734276098679
    alpha_midstroke_deg: 24.844352510705903
    flip_phase_deg: -15.21586116917573
    flip_duration: 0.14300000000000002
    floquet_multipliers:
    - [0.14876012970456487, 0.249100601069665]
    - [0.14876012970456487, -0.249100601069665]
    - [0.006241347550042292, 0.0]
    - [1.7569603096756536e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.679511900210352e-05}
  stable: true
  collocation_multipliers:
  - [0.14876012970456487, 0.249100601069665]
  - [0.14876012970456487, -0.249100601069665]
  - [0.006241347550042292, 0.0]
  - [1.7569603096756536e-09, 0.0]
  arclength: 7.869045768673305
  newton_iterations: 6
- parameter: 8.097144120746513
  frequency_hz: 8.09714412075
  initial_state: [1.0925021415021812, -1.1297391896657116, 42.25488031346114, 0.22747589821062553]
  metrics:
    stroke_amplitude_deg: 79.12596655072336
    mean_lift_N: 0.029636165092172068
    mean_lift_gf: 3.0220478034978373
    mean_drag_N: 0.017333478346188147
    lift_to_drag: 1.709764451212381
    lift_coefficient: 1.3697231050293996
    aero_power_W: 0.08974107375000942
    damping_power_W: 0.0012404913185928318
    input_power_W: 0.09097668195714548
    rotation_amplitude_deg: 67.47428226795196
    alpha_midstroke_deg: 24.81166560398338
    flip_phase_deg: -15.277654719973299
    flip_duration: 0.14200000000000002
    floquet_multipliers:
    - [0.11780257416724822, 0.2629970654622148]
    - [0.11780257416724822, -0.2629970654622148]
    - [0.0006401074341245573, 0.0]
    - [1.5415710809745883e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.3674319086230984e-05}
  stable: true
  collocation_multipliers:
  - [0.11780257416724822, 0.2629970654622148]
  - [0.11780257416724822, -0.2629970654622148]
  - [0.0006401074341245573, 0.0]
  - [1.5415710809745883e-08, 0.0]
  arclength: 7.966455043874818
  newton_iterations: 6
- parameter: 8.11254500576441
  frequency_hz: 8.11254500576
  initial_state: [1.0915494176988778, -1.1313533233234712, 42.71086354438786, -0.6410728967901684]
  metrics:
    stroke_amplitude_deg: 79.37742458758879
    mean_lift_N: 0.02990960808474904
    mean_lift_gf: 3.0499312287834313
    mean_drag_N: 0.017464819444911198
    lift_to_drag: 1.7125632577589536
    lift_coefficient: 1.3684062438598816
    aero_power_W: 0.0909394202044379
    damping_power_W: 0.0012499891314821407
    input_power_W: 0.09218864898701024
    rotation_amplitude_deg: 67.49110410877526
    alpha_midstroke_deg: 24.805492812542443
    flip_phase_deg: -15.32003864283618
    flip_duration: 0.14150000000000001
    floquet_multipliers:
    - [0.13380315874660886, 0.26226478949783694]
    - [0.13380315874660886, -0.26226478949783694]
    - [0.004696732601956311, 0.0]
    - [2.0953230966334137e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.247749784427627e-06}
  stable: true
  collocation_multipliers:
  - [0.13380315874660886, 0.26226478949783694]
  - [0.13380315874660886, -0.26226478949783694]
  - [0.004696732601956311, 0.0]
  - [2.0953230966334137e-09, 0.0]
  arclength: 8.06386431907633
  newton_iterations: 5
- parameter: 8.138657010931936
  frequency_hz: 8.13865701093
  initial_state: [1.0891074812556356, -1.1339305133368713, 43.458995466390284, -1.0429164358351537]
  metrics:
    stroke_amplitude_deg: 79.71460684233423
    mean_lift_N: 0.03036306513453971
    mean_lift_gf: 3.0961709793395005
    mean_drag_N: 0.01770017695675669
    lift_to_drag: 1.7154102588194304
    lift_coefficient: 1.368601062524966
    aero_power_W: 0.09286144580097773
    damping_power_W: 0.0012582758843175841
    input_power_W: 0.09412328084587154
    rotation_amplitude_deg: 67.50976821657454
    alpha_midstroke_deg: 24.771054948340435
    flip_phase_deg: -15.251284712404956
    flip_duration: 0.14250000000000002
    floquet_multipliers:
    - [0.0014820272457758618, 0.1473791980524999]
    - [0.0014820272457758618, -0.1473791980524999]
    - [-2.977804504044453e-05, 0.0]
    - [-1.1960016037966714e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.781381762560724e-05}
  stable: true
  collocation_multipliers:
  - [0.0014820272457758618, 0.1473791980524999]
  - [0.0014820272457758618, -0.1473791980524999]
  - [-2.977804504044453e-05, 0.0]
  - [-1.1960016037966714e-06, 0.0]
  arclength: 8.190496376838297
  newton_iterations: 6
- parameter: 8.16122902086461
  frequency_hz: 8.16122902086
  initial_state: [1.086608928763596, -1.1346206019457457, 44.065538552817365, 1.7985666272313559]
  metrics:
    stroke_amplitude_deg: 79.99248352733855
    mean_lift_N: 0.030746733989088205
    mean_lift_gf: 3.1352943144792773
    mean_drag_N: 0.017899892890518243
    lift_to_drag: 1.7177049146129286
    lift_coefficient: 1.368680469563841
    aero_power_W: 0.09453778183618952
    damping_power_W: 0.0012657535823657135
    input_power_W: 0.095812668718467
    rotation_amplitude_deg: 67.5214483642089
    alpha_midstroke_deg: 24.762582797089323
    flip_phase_deg: -15.244622509205977
    flip_duration: 0.14325000000000002
    floquet_multipliers:
    - [0.04191477131472472, 0.23299895873464843]
    - [0.04191477131472472, -0.23299895873464843]
    - [0.00018258563463042653, 0.0]
    - [6.893965775057655e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.532455398564961e-05}
  stable: true
  collocation_multipliers:
  - [0.04191477131472472, 0.23299895873464843]
  - [0.04191477131472472, -0.23299895873464843]
  - [0.00018258563463042653, 0.0]
  - [6.893965775057655e-08, 0.0]
  arclength: 8.317128434600264
  newton_iterations: 7
- parameter: 8.17189349824238
  frequency_hz: 8.17189349824
  initial_state: [1.0854607221320396, -1.134291900931148, 44.3544437454924, 3.080041951771398]
  metrics:
    stroke_amplitude_deg: 80.13794655687107
    mean_lift_N: 0.030930459782203282
    mean_lift_gf: 3.1540291314774445
    mean_drag_N: 0.01799165830017097
    lift_to_drag: 1.719155581223403
    lift_coefficient: 1.368286780743229
    aero_power_W: 0.09536176127646159
    damping_power_W: 0.0012709947980530268
    input_power_W: 0.09664314219163997
    rotation_amplitude_deg: 67.53689832848569
    alpha_midstroke_deg: 24.761520363050398
    flip_phase_deg: -15.273726303122908
    flip_duration: 0.14350000000000002
    floquet_multipliers:
    - [0.05590780211727173, 0.23582029366583687]
    - [0.05590780211727173, -0.23582029366583687]
    - [0.0003276036073574187, 0.0]
    - [3.449801940916037e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010746874418418717}
  stable: true
  collocation_multipliers:
  - [0.05590780211727173, 0.23582029366583687]
  - [0.05590780211727173, -0.23582029366583687]
  - [0.0003276036073574187, 0.0]
  - [3.449801940916037e-08, 0.0]
  arclength: 8.393107669257443
  newton_iterations: 4
- parameter: 8.184831715656502
  frequency_hz: 8.18483171566
  initial_state: [1.083927558403379, -1.1339220205534188, 44.72592441463767, 3.667662869220615]
  metrics:
    stroke_amplitude_deg: 80.32102550987574
    mean_lift_N: 0.031156348337806245
    mean_lift_gf: 3.177063353724895
    mean_drag_N: 0.018105768008549777
    lift_to_drag: 1.7207968379520724
    lift_coefficient: 1.367669378442771
    aero_power_W: 0.0964015081347091
    damping_power_W: 0.0012784102337950862
    input_power_W: 0.09768675569363358
    rotation_amplitude_deg: 67.54765320254467
    alpha_midstroke_deg: 24.80621114877182
    flip_phase_deg: -15.319323809512598
    flip_duration: 0.14325000000000002
    floquet_multipliers:
    - [0.013579668358907317, 0.21824533018489178]
    - [0.013579668358907317, -0.21824533018489178]
    - [0.000260884735178722, 0.0]
    - [5.127754587836867e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.999234523497265e-05}
  stable: true
  collocation_multipliers:
  - [0.013579668358907317, 0.21824533018489178]
  - [0.013579668358907317, -0.21824533018489178]
  - [0.000260884735178722, 0.0]
  - [5.127754587836867e-08, 0.0]
  arclength: 8.491880674311776
  newton_iterations: 4
- parameter: 8.202560786906897
  frequency_hz: 8.20256078691
  initial_state: [1.0816942284111533, -1.1334952571124106, 45.24778220515446, 3.9624090706932185]
  metrics:
    stroke_amplitude_deg: 80.57656456022258
    mean_lift_N: 0.03146878778354638
    mean_lift_gf: 3.2089233105644004
    mean_drag_N: 0.018262477858717527
    lift_to_drag: 1.7231389971829518
    lift_coefficient: 1.366709382407297
    aero_power_W: 0.09785748455565087
    damping_power_W: 0.0012894037892998696
    input_power_W: 0.0991465394040069
    rotation_amplitude_deg: 67.56433194199064
    alpha_midstroke_deg: 24.78145231331418
    flip_phase_deg: -15.390320361835602
    flip_duration: 0.14275000000000002
    floquet_multipliers:
    - [-0.024301502171478834, 0.19863957368585883]
    - [-0.024301502171478834, -0.19863957368585883]
    - [0.003580531533650154, 0.0]
    - [4.5364779195143125e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.5194465276459207e-06}
  stable: true
  collocation_multipliers:
  - [-0.024301502171478834, 0.19863957368585883]
  - [-0.024301502171478834, -0.19863957368585883]
  - [0.003580531533650154, 0.0]
  - [4.5364779195143125e-09, 0.0]
  arclength: 8.62028558088241
  newton_iterations: 5
- parameter: 8.214426010213451
  frequency_hz: 8.21442601021
  initial_state: [1.08044029619725, -1.1329327076815423, 45.59101779864056, 3.934802858778951]
  metrics:
    stroke_amplitude_deg: 80.7566788715091
    mean_lift_N: 0.031677568918746096
    mean_lift_gf: 3.2302130614171096
    mean_drag_N: 0.018361554405085474
    lift_to_drag: 1.7252117233589208
    lift_coefficient: 1.365692960628468
    aero_power_W: 0.09881571723064475
    damping_power_W: 0.0012969507932462407
    input_power_W: 0.10011719277718803
    rotation_amplitude_deg: 67.57930660667283
    alpha_midstroke_deg: 24.785084250270543
    flip_phase_deg: -15.45105718987606
    flip_duration: 0.14225000000000002
    floquet_multipliers:
    - [0.1734522218665143, 0.25128168563269826]
    - [0.1734522218665143, -0.25128168563269826]
    - [0.0002615410232217954, 0.0]
    - [2.5427128115858e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.5194568200773075e-05}
  stable: true
  collocation_multipliers:
  - [0.1734522218665143, 0.25128168563269826]
  - [0.1734522218665143, -0.25128168563269826]
  - [0.0002615410232217954, 0.0]
  - [2.5427128115858e-08, 0.0]
  arclength: 8.703748770153322
  newton_iterations: 5
- parameter: 8.22821572874039
  frequency_hz: 8.22821572874
  initial_state: [1.078688180534547, -1.1326233166041713, 46.004556158457234, 3.7966972786147415]
  metrics:
    stroke_amplitude_deg: 80.96394004534181
    mean_lift_N: 0.03192364229145826
    mean_lift_gf: 3.255305562190785
    mean_drag_N: 0.018482598922066242
    lift_to_drag: 1.7272269135995184
    lift_coefficient: 1.3646786545337881
    aero_power_W: 0.09997331639235811
    damping_power_W: 0.0013063198638462647
    input_power_W: 0.10127961514973058
    rotation_amplitude_deg: 67.59823696678765
    alpha_midstroke_deg: 24.777877141590025
    flip_phase_deg: -15.516482846203427
    flip_duration: 0.14175
    floquet_multipliers:
    - [0.2214075360802838, 0.19743283343460424]
    - [0.2214075360802838, -0.19743283343460424]
    - [0.0457264670918301, 0.0]
    - [1.4555286130693343e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.083980450144074e-07}
  stable: true
  collocation_multipliers:
  - [0.2214075360802838, 0.19743283343460424]
  - [0.2214075360802838, -0.19743283343460424]
  - [0.0457264670918301, 0.0]
  - [1.4555286130693343e-10, 0.0]
  arclength: 8.812250916205507
  newton_iterations: 6
- parameter: 8.244852554368176
  frequency_hz: 8.24485255437
  initial_state: [1.0765582510265732, -1.1324290835256097, 46.49692665613361, 3.617063327820328]
  metrics:
    stroke_amplitude_deg: 81.21021003511781
    mean_lift_N: 0.032218844584448306
    mean_lift_gf: 3.2854078186178057
    mean_drag_N: 0.01862441182844916
    lift_to_drag: 1.7299254806658313
    lift_coefficient: 1.36343826654963
    aero_power_W: 0.10135031228854127
    damping_power_W: 0.0013170246594775925
    input_power_W: 0.10267041350746287
    rotation_amplitude_deg: 67.61120347910624
    alpha_midstroke_deg: 24.80234631466006
    flip_phase_deg: -15.591657579359762
    flip_duration: 0.14100000000000001
    floquet_multipliers:
    - [-0.0071792525072125295, 0.2186660227134661]
    - [-0.0071792525072125295, -0.2186660227134661]
    - [0.0009967401467335046, 0.0]
    - [1.1605681145166815e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9965394497774405e-05}
  stable: true
  collocation_multipliers:
  - [-0.0071792525072125295, 0.2186660227134661]
  - [-0.0071792525072125295, -0.2186660227134661]
  - [0.0009967401467335046, 0.0]
  - [1.1605681145166815e-08, 0.0]
  arclength: 8.920753062257692
  newton_iterations: 6
- parameter: 8.260078991647436
  frequency_hz: 8.26007899165
  initial_state: [1.074907343969314, -1.131969835879768, 46.94928054720666, 3.0256616868846424]
  metrics:
    stroke_amplitude_deg: 81.45308413529165
    mean_lift_N: 0.03249258632376479
    mean_lift_gf: 3.3133217075927854
    mean_drag_N: 0.018749640846896558
    lift_to_drag: 1.7329711320386687
    lift_coefficient: 1.3618001742105044
    aero_power_W: 0.10261399100382647
    damping_power_W: 0.0013275032148226179
    input_power_W: 0.1039573979371419
    rotation_amplitude_deg: 67.62987228444248
    alpha_midstroke_deg: 24.744462553840723
    flip_phase_deg: -15.674365589470405
    flip_duration: 0.14025
    floquet_multipliers:
    - [0.11428911589973423, 0.23811493314102458]
    - [0.11428911589973423, -0.23811493314102458]
    - [0.0030836192031562923, 0.0]
    - [2.5825866593500303e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00015298303736333046}
  stable: true
  collocation_multipliers:
  - [0.11428911589973423, 0.23811493314102458]
  - [0.11428911589973423, -0.23811493314102458]
  - [0.0030836192031562923, 0.0]
  - [2.5825866593500303e-09, 0.0]
  arclength: 9.029255208309877
  newton_iterations: 6
- parameter: 8.273502167719677
  frequency_hz: 8.27350216772
  initial_state: [1.0730250725329356, -1.1319226260072637, 47.35519432369272, 2.788012541313804]
  metrics:
    stroke_amplitude_deg: 81.6529676300299
    mean_lift_N: 0.03273470650372823
    mean_lift_gf: 3.3380110948925705
    mean_drag_N: 0.018867383400425333
    lift_to_drag: 1.734989203801852
    lift_coefficient: 1.3608125486940603
    aero_power_W: 0.10375779568389294
    damping_power_W: 0.0013365557530979624
    input_power_W: 0.1051080444461823
    rotation_amplitude_deg: 67.6428814308694
    alpha_midstroke_deg: 24.73762518420049
    flip_phase_deg: -15.728967293715854
    flip_duration: 0.13975
    floquet_multipliers:
    - [0.10807402763433019, 0.23159379854611822]
    - [0.10807402763433019, -0.23159379854611822]
    - [0.002715125655925731, 0.0]
    - [3.01529578921029e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013027555848404865}
  stable: true
  collocation_multipliers:
  - [0.10807402763433019, 0.23159379854611822]
  - [0.10807402763433019, -0.23159379854611822]
  - [0.002715125655925731, 0.0]
  - [3.01529578921029e-09, 0.0]
  arclength: 9.137757354362062
  newton_iterations: 4
- parameter: 8.289372452217911
  frequency_hz: 8.28937245222
  initial_state: [1.0702102401969953, -1.1319912531822367, 47.862276330283585, 2.6625407912886674]
  metrics:
    stroke_amplitude_deg: 81.88448693596081
    mean_lift_N: 0.03302817213077541
    mean_lift_gf: 3.3679362606777454
    mean_drag_N: 0.0190232848310294
    lift_to_drag: 1.7361971091818096
    lift_coefficient: 1.3600364222403867
    aero_power_W: 0.10520794743810641
    damping_power_W: 0.001348668133547872
    input_power_W: 0.10653769053202289
    rotation_amplitude_deg: 67.66593355763676
    alpha_midstroke_deg: 24.742987913866873
    flip_phase_deg: -15.782998887446174
    flip_duration: 0.13925
    floquet_multipliers:
    - [0.22761934678327161, 0.2078458166769461]
    - [0.22761934678327161, -0.2078458166769461]
    - [0.0008986423269969428, 0.0]
    - [5.815052086376468e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00017763703659132163}
  stable: true
  collocation_multipliers:
  - [0.22761934678327161, 0.2078458166769461]
  - [0.22761934678327161, -0.2078458166769461]
  - [0.0008986423269969428, 0.0]
  - [5.815052086376468e-09, 0.0]
  arclength: 9.278810144229904
  newton_iterations: 4
- parameter: 8.297030156944004
  frequency_hz: 8.29703015694
  initial_state: [1.0692897767452305, -1.1319087918761626, 48.085044827766545, 2.3544722898724486]
  metrics:
    stroke_amplitude_deg: 81.99755109132265
    mean_lift_N: 0.03316542124466974
    mean_lift_gf: 3.3819317753432356
    mean_drag_N: 0.0190852989575361
    lift_to_drag: 1.7377470124236072
    lift_coefficient: 1.3594116502194677
    aero_power_W: 0.10582581768678269
    damping_power_W: 0.0013528789553377395
    input_power_W: 0.1071708502324342
    rotation_amplitude_deg: 67.67395089321714
    alpha_midstroke_deg: 24.781563490274536
    flip_phase_deg: -15.804512434805488
    flip_duration: 0.13875
    floquet_multipliers:
    - [0.16701424760821215, 0.2378295068698503]
    - [0.16701424760821215, -0.2378295068698503]
    - [0.00021964907677485336, 0.0]
    - [2.6309098610385275e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.321402852749605e-05}
  stable: true
  collocation_multipliers:
  - [0.16701424760821215, 0.2378295068698503]
  - [0.16701424760821215, -0.2378295068698503]
  - [0.00021964907677485336, 0.0]
  - [2.6309098610385275e-08, 0.0]
  arclength: 9.324652300936952
  newton_iterations: 6
- parameter: 8.30372732811504
  frequency_hz: 8.30372732812
  initial_state: [1.0683328401764418, -1.131859988608807, 48.28773306310768, 2.061922722629787]
  metrics:
    stroke_amplitude_deg: 82.09386096815189
    mean_lift_N: 0.033287831604115685
    mean_lift_gf: 3.394414158159584
    mean_drag_N: 0.019145054921623956
    lift_to_drag: 1.7387169553908015
    lift_coefficient: 1.359034727885585
    aero_power_W: 0.10638682214743403
    damping_power_W: 0.0013565818449770917
    input_power_W: 0.10773930318004066
    rotation_amplitude_deg: 67.67662256038324
    alpha_midstroke_deg: 24.755367850637697
    flip_phase_deg: -15.814054157801905
    flip_duration: 0.13875
    floquet_multipliers:
    - [0.34146868746952375, 0.13909897367236868]
    - [0.34146868746952375, -0.13909897367236868]
    - [0.005856239858987301, 0.0]
    - [5.950840002802978e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.8062362103925975e-05}
  stable: true
  collocation_multipliers:
  - [0.34146868746952375, 0.13909897367236868]
  - [0.34146868746952375, -0.13909897367236868]
  - [0.005856239858987301, 0.0]
  - [5.950840002802978e-10, 0.0]
  arclength: 9.370494457644
  newton_iterations: 4
- parameter: 8.312899095123292
  frequency_hz: 8.31289909512
  initial_state: [1.0668154911274583, -1.1318874501207679, 48.5647926000199, 1.9069239532949565]
  metrics:
    stroke_amplitude_deg: 82.21585773166244
    mean_lift_N: 0.033454075384684756
    mean_lift_gf: 3.411366305994887
    mean_drag_N: 0.019229683489369154
    lift_to_drag: 1.739710141520496
    lift_coefficient: 1.35876828206845
    aero_power_W: 0.10716395518542651
    damping_power_W: 0.0013615449824709654
    input_power_W: 0.10851628093989972
    rotation_amplitude_deg: 67.68586921958646
    alpha_midstroke_deg: 24.77172031513434
    flip_phase_deg: -15.819619327607644
    flip_duration: 0.1385
    floquet_multipliers:
    - [0.15230594095907918, 0.25024169830145293]
    - [0.15230594095907918, -0.25024169830145293]
    - [0.021171408097125654, 0.0]
    - [2.5528288038766536e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.495709508201588e-05}
  stable: true
  collocation_multipliers:
  - [0.15230594095907918, 0.25024169830145293]
  - [0.15230594095907918, -0.25024169830145293]
  - [0.021171408097125654, 0.0]
  - [2.5528288038766536e-10, 0.0]
  arclength: 9.430089261363163
  newton_iterations: 7
- parameter: 8.320169285076435
  frequency_hz: 8.32016928508
  initial_state: [1.065829926309244, -1.1318602171173393, 48.77156471586773, 1.542236101720006]
  metrics:
    stroke_amplitude_deg: 82.30518517722926
    mean_lift_N: 0.03358331051342103
    mean_lift_gf: 3.424544621600754
    mean_drag_N: 0.019292095093309217
    lift_to_drag: 1.7407808924323735
    lift_coefficient: 1.3586805489832905
    aero_power_W: 0.10771508468991457
    damping_power_W: 0.001363411898957142
    input_power_W: 0.10908304730978227
    rotation_amplitude_deg: 67.68864538807233
    alpha_midstroke_deg: 24.72045223782901
    flip_phase_deg: -15.801241523543707
    flip_duration: 0.13875
    floquet_multipliers:
    - [0.6848925162041355, 0.0]
    - [0.26655153189783354, 0.0]
    - [0.05171921352470896, 0.0]
    - [4.789580549709846e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.171794813940029e-05}
  stable: true
  collocation_multipliers:
  - [0.6848925162041355, 0.0]
  - [0.26655153189783354, 0.0]
  - [0.05171921352470896, 0.0]
  - [4.789580549709846e-11, 0.0]
  arclength: 9.46584614359466
  newton_iterations: 4
- parameter: 8.320693548807785
  frequency_hz: 8.32069354881
  initial_state: [1.0653561086606043, -1.1319152732205002, 48.80672016310224, 1.7643995612464747]
  metrics:
    stroke_amplitude_deg: 82.31455008848074
    mean_lift_N: 0.033596948717697944
    mean_lift_gf: 3.425935331402461
    mean_drag_N: 0.019307037421702367
    lift_to_drag: 1.7401400320451437
    lift_coefficient: 1.358751809892488
    aero_power_W: 0.10784003564263736
    damping_power_W: 0.0013655819764363086
    input_power_W: 0.10918626020429067
    rotation_amplitude_deg: 67.69574899139806
    alpha_midstroke_deg: 24.714703643482558
    flip_phase_deg: -15.81334743036051
    flip_duration: 0.13875
    floquet_multipliers:
    - [0.34797822508320053, 0.15784864033673476]
    - [0.34797822508320053, -0.15784864033673476]
    - [0.04295217181070974, 0.0]
    - [7.318825067960544e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00017728800992703784}
  stable: true
  collocation_multipliers:
  - [0.34797822508320053, 0.15784864033673476]
  - [0.34797822508320053, -0.15784864033673476]
  - [0.04295217181070974, 0.0]
  - [7.318825067960544e-11, 0.0]
  arclength: 9.489088117045133
  newton_iterations: 3
- parameter: 8.330287931829876
  frequency_hz: 8.33028793183
  initial_state: [1.0640619660189343, -1.1318880186898808, 49.07199949252724, 1.1593630800493646]
  metrics:
    stroke_amplitude_deg: 82.41898573381046
    mean_lift_N: 0.03376443088170493
    mean_lift_gf: 3.443013759204716
    mean_drag_N: 0.019388176535052884
    lift_to_drag: 1.7414959483508143
    lift_coefficient: 1.358931131643137
    aero_power_W: 0.10852483612664221
    damping_power_W: 0.0013663681415357256
    input_power_W: 0.10989561559660249
    rotation_amplitude_deg: 67.69396985528373
    alpha_midstroke_deg: 24.71630608282172
    flip_phase_deg: -15.76799699280615
    flip_duration: 0.13925
    floquet_multipliers:
    - [0.22941935279020292, 0.26843468511666124]
    - [0.22941935279020292, -0.26843468511666124]
    - [0.033647409659338476, 0.0]
    - [1.0582908107272138e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.014107751804005e-05}
  stable: true
  collocation_multipliers:
  - [0.22941935279020292, 0.26843468511666124]
  - [0.22941935279020292, -0.26843468511666124]
  - [0.033647409659338476, 0.0]
  - [1.0582908107272138e-10, 0.0]
  arclength: 9.51930268253075
  newton_iterations: 9
- parameter: 8.332241680823916
  frequency_hz: 8.33224168082
  initial_state: [1.0635673261027536, -1.1319048852363265, 49.138509989196486, 1.1521515069423853]
  metrics:
    stroke_amplitude_deg: 82.442130359627
    mean_lift_N: 0.03380125811744478
    mean_lift_gf: 3.4467690921410243
    mean_drag_N: 0.019410879733677652
    lift_to_drag: 1.7413563208472198
    lift_coefficient: 1.3590120528296494
    aero_power_W: 0.10871504104761892
    damping_power_W: 0.0013676938461984612
    input_power_W: 0.1100770406725858
    rotation_amplitude_deg: 67.7006600477029
    alpha_midstroke_deg: 24.74748927303924
    flip_phase_deg: -15.76541152258275
    flip_duration: 0.13925
    floquet_multipliers:
    - [0.06462383554934853, 0.23003363472530333]
    - [0.06462383554934853, -0.23003363472530333]
    - [0.013701768484929917, 0.0]
    - [5.603497322313742e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.172941784041641e-05}
  stable: true
  collocation_multipliers:
  - [0.06462383554934853, 0.23003363472530333]
  - [0.06462383554934853, -0.23003363472530333]
  - [0.013701768484929917, 0.0]
  - [5.603497322313742e-10, 0.0]
  arclength: 9.53743142182212
  newton_iterations: 3
- parameter: 8.338136479877473
  frequency_hz: 8.33813647988
  initial_state: [1.0628500366191254, -1.1319245851121256, 49.29442624804965, 0.7544704380231849]
  metrics:
    stroke_amplitude_deg: 82.50276257043728
    mean_lift_N: 0.03390063864614159
    mean_lift_gf: 3.45690308577767
    mean_drag_N: 0.01945621752003574
    lift_to_drag: 1.7424064369773407
    lift_coefficient: 1.359081404101988
    aero_power_W: 0.10910834243543668
    damping_power_W: 0.0013676354781913956
    input_power_W: 0.11049218583576995
    rotation_amplitude_deg: 67.69761794477161
    alpha_midstroke_deg: 24.73892364196466
    flip_phase_deg: -15.743252743880822
    flip_duration: 0.1395
    floquet_multipliers:
    - [0.09791956464696289, 0.25770173695810183]
    - [0.09791956464696289, -0.25770173695810183]
    - [0.020497985704778465, 0.0]
    - [2.760386207617854e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001466884017115678}
  stable: true
  collocation_multipliers:
  - [0.09791956464696289, 0.25770173695810183]
  - [0.09791956464696289, -0.25770173695810183]
  - [0.020497985704778465, 0.0]
  - [2.760386207617854e-10, 0.0]
  arclength: 9.560998782900901
  newton_iterations: 4
- parameter: 8.338863221329705
  frequency_hz: 8.33886322133
  initial_state: [1.0622290973831034, -1.1319555311666474, 49.339907635896964, 1.1637552205192216]
  metrics:
    stroke_amplitude_deg: 82.51899885361506
    mean_lift_N: 0.03391990750924551
    mean_lift_gf: 3.4588679629889425
    mean_drag_N: 0.019475040727787087
    lift_to_drag: 1.741711762422577
    lift_coefficient: 1.359081901552125
    aero_power_W: 0.10927933313905676
    damping_power_W: 0.001370752422167298
    input_power_W: 0.11063753814221544
    rotation_amplitude_deg: 67.70141058633955
    alpha_midstroke_deg: 24.764563736223373
    flip_phase_deg: -15.762638705352003
    flip_duration: 0.1395
    floquet_multipliers:
    - [0.2567855801307612, 0.2527379007746336]
    - [0.2567855801307612, -0.2527379007746336]
    - [0.046490737859902036, 0.0]
    - [6.659877690373159e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011341014288013497}
  stable: true
  collocation_multipliers:
  - [0.2567855801307612, 0.2527379007746336]
  - [0.2567855801307612, -0.2527379007746336]
  - [0.046490737859902036, 0.0]
  - [6.659877690373159e-11, 0.0]
  arclength: 9.591636352303315
  newton_iterations: 4
- parameter: 8.347265977279656
  frequency_hz: 8.34726597728
  initial_state: [1.0609670525897144, -1.131991116031771, 49.576056865716595, 0.7509603830104297]
  metrics:
    stroke_amplitude_deg: 82.61091194206713
    mean_lift_N: 0.034064886245232684
    mean_lift_gf: 3.473651679751259
    mean_drag_N: 0.019545341867627727
    lift_to_drag: 1.7428646925666302
    lift_coefficient: 1.3591149112703282
    aero_power_W: 0.10990189229147322
    damping_power_W: 0.001372340173180496
    input_power_W: 0.11127753036781869
    rotation_amplitude_deg: 67.70828968806885
    alpha_midstroke_deg: 24.71760629504936
    flip_phase_deg: -15.7468697453501
    flip_duration: 0.13975
    floquet_multipliers:
    - [0.29727708707543177, 0.210519000946433]
    - [0.29727708707543177, -0.210519000946433]
    - [0.01601953539716711, 0.0]
    - [1.9680012453678963e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9636739367534915e-05}
  stable: true
  collocation_multipliers:
  - [0.29727708707543177, 0.210519000946433]
  - [0.29727708707543177, -0.210519000946433]
  - [0.01601953539716711, 0.0]
  - [1.9680012453678963e-10, 0.0]
  arclength: 9.631465192526454
  newton_iterations: 7
- parameter: 8.349222670282181
  frequency_hz: 8.34922267028
  initial_state: [1.0603753846613335, -1.1320105838120493, 49.64499941000612, 0.8588891215386696]
  metrics:
    stroke_amplitude_deg: 82.63524680610746
    mean_lift_N: 0.03410216355674546
    mean_lift_gf: 3.4774529076438396
    mean_drag_N: 0.01956882130041199
    lift_to_drag: 1.7426784696545567
    lift_coefficient: 1.3591636771350444
    aero_power_W: 0.11010912072188128
    damping_power_W: 0.0013741868454949118
    input_power_W: 0.11147322316893324
    rotation_amplitude_deg: 67.7093618472766
    alpha_midstroke_deg: 24.70338786780923
    flip_phase_deg: -15.751243276270044
    flip_duration: 0.13975
    floquet_multipliers:
    - [0.026420169343730947, 0.18715951512958928]
    - [0.026420169343730947, -0.18715951512958928]
    - [0.0016009324783309135, 0.0]
    - [7.2768289141084195e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.046476056112945e-05}
  stable: true
  collocation_multipliers:
  - [0.026420169343730947, 0.18715951512958928]
  - [0.026420169343730947, -0.18715951512958928]
  - [0.0016009324783309135, 0.0]
  - [7.2768289141084195e-09, 0.0]
  arclength: 9.655362496660336
  newton_iterations: 4
- parameter: 8.354685873159896
  frequency_hz: 8.35468587316
  initial_state: [1.0596597987774528, -1.132049371498687, 49.79629374387425, 0.45677622416596114]
  metrics:
    stroke_amplitude_deg: 82.69702217388691
    mean_lift_N: 0.03419504243664587
    mean_lift_gf: 3.486923917611607
    mean_drag_N: 0.01961112104460739
    lift_to_drag: 1.7436556716398792
    lift_coefficient: 1.3590509057404991
    aero_power_W: 0.11049845220677548
    damping_power_W: 0.0013749959867579284
    input_power_W: 0.11188204840153922
    rotation_amplitude_deg: 67.70773134370947
    alpha_midstroke_deg: 24.701999897395442
    flip_phase_deg: -15.748480418302107
    flip_duration: 0.14
    floquet_multipliers:
    - [0.16340092627229552, 0.23510992027688538]
    - [0.16340092627229552, -0.23510992027688538]
    - [0.0011820226695659173, 0.0]
    - [4.258840043896441e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.686852474259018e-05}
  stable: true
  collocation_multipliers:
  - [0.16340092627229552, 0.23510992027688538]
  - [0.16340092627229552, -0.23510992027688538]
  - [0.0011820226695659173, 0.0]
  - [4.258840043896441e-09, 0.0]
  arclength: 9.686428992034385
  newton_iterations: 3
- parameter: 8.360771611928675
  frequency_hz: 8.36077161193
  initial_state: [1.0586840912120186, -1.132102045843227, 49.97252646580608, 0.23812489020574085]
  metrics:
    stroke_amplitude_deg: 82.77055961577778
    mean_lift_N: 0.03430109118545297
    mean_lift_gf: 3.49773788046407
    mean_drag_N: 0.019662198869706174
    lift_to_drag: 1.744519593802967
    lift_coefficient: 1.3588640337106177
    aero_power_W: 0.11098197533528895
    damping_power_W: 0.0013774575454897431
    input_power_W: 0.11237296711647587
    rotation_amplitude_deg: 67.71834850165754
    alpha_midstroke_deg: 24.73679729365478
    flip_phase_deg: -15.757120671103205
    flip_duration: 0.14
    floquet_multipliers:
    - [0.007188638038310144, 0.19099619929130468]
    - [0.007188638038310144, -0.19099619929130468]
    - [0.0001422046859811149, 0.0]
    - [7.17593581946841e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012044031624756582}
  stable: true
  collocation_multipliers:
  - [0.007188638038310144, 0.19099619929130468]
  - [0.007188638038310144, -0.19099619929130468]
  - [0.0001422046859811149, 0.0]
  - [7.17593581946841e-08, 0.0]
  arclength: 9.726815436020647
  newton_iterations: 5
- parameter: 8.367806885816101
  frequency_hz: 8.36780688582
  initial_state: [1.0573474531028981, -1.1321593790910982, 50.185775139411945, 0.1180008949496064]
  metrics:
    stroke_amplitude_deg: 82.85761672111573
    mean_lift_N: 0.03442600010094157
    mean_lift_gf: 3.5104750450909914
    mean_drag_N: 0.019725301323851453
    lift_to_drag: 1.7452711893082373
    lift_coefficient: 1.3586605470291477
    aero_power_W: 0.11157854707258527
    damping_power_W: 0.0013810234492839992
    input_power_W: 0.11297346934036832
    rotation_amplitude_deg: 67.71945975340891
    alpha_midstroke_deg: 24.74261795980903
    flip_phase_deg: -15.772398283617239
    flip_duration: 0.14025
    floquet_multipliers:
    - [0.016545057450715862, 0.18757535693878782]
    - [0.016545057450715862, -0.18757535693878782]
    - [1.066877109049993e-05, 0.0]
    - [1.0467053445553855e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001230272787071689}
  stable: true
  collocation_multipliers:
  - [0.016545057450715862, 0.18757535693878782]
  - [0.016545057450715862, -0.18757535693878782]
  - [1.066877109049993e-05, 0.0]
  - [1.0467053445553855e-06, 0.0]
  arclength: 9.77931781320279
  newton_iterations: 5
- parameter: 8.376587019988987
  frequency_hz: 8.37658701999
  initial_state: [1.0556394768050033, -1.132236320164223, 50.45647157350711, -0.06302864496362982]
  metrics:
    stroke_amplitude_deg: 82.96912165889118
    mean_lift_N: 0.03458354478935273
    mean_lift_gf: 3.526540132395133
    mean_drag_N: 0.01980563214562316
    lift_to_drag: 1.7461469815794461
    lift_coefficient: 1.358359996567968
    aero_power_W: 0.11234161393178357
    damping_power_W: 0.0013860386121022847
    input_power_W: 0.11373740254781767
    rotation_amplitude_deg: 67.73109186852147
    alpha_midstroke_deg: 24.76201537866458
    flip_phase_deg: -15.796252853803555
    flip_duration: 0.14
    floquet_multipliers:
    - [0.14816276410781015, 0.2252459125164823]
    - [0.14816276410781015, -0.2252459125164823]
    - [0.00021459861099036587, 0.0]
    - [2.5043554023431366e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.572381392049083e-05}
  stable: true
  collocation_multipliers:
  - [0.14816276410781015, 0.2252459125164823]
  - [0.14816276410781015, -0.2252459125164823]
  - [0.00021459861099036587, 0.0]
  - [2.5043554023431366e-08, 0.0]
  arclength: 9.847570903539573
  newton_iterations: 6
- parameter: 8.383842657457151
  frequency_hz: 8.38384265746
  initial_state: [1.0539512637653572, -1.132261824865964, 50.68568532392668, 0.11755167162749504]
  metrics:
    stroke_amplitude_deg: 83.05948162397553
    mean_lift_N: 0.03471563946068133
    mean_lift_gf: 3.5400100401953094
    mean_drag_N: 0.01987711909396088
    lift_to_drag: 1.7465126257269714
    lift_coefficient: 1.3582292205404407
    aero_power_W: 0.11301133518995911
    damping_power_W: 0.0013909264022315209
    input_power_W: 0.11439686820384612
    rotation_amplitude_deg: 67.73723790443572
    alpha_midstroke_deg: 24.74732707476184
    flip_phase_deg: -15.815137125837746
    flip_duration: 0.14
    floquet_multipliers:
    - [0.16553302444133933, 0.2218110810044621]
    - [0.16553302444133933, -0.2218110810044621]
    - [0.0010083765760597434, 0.0]
    - [4.918047818800649e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.7146293680867296e-05}
  stable: true
  collocation_multipliers:
  - [0.16553302444133933, 0.2218110810044621]
  - [0.16553302444133933, -0.2218110810044621]
  - [0.0010083765760597434, 0.0]
  - [4.918047818800649e-09, 0.0]
  arclength: 9.915823993876357
  newton_iterations: 4
- parameter: 8.396166427367536
  frequency_hz: 8.39616642737
  initial_state: [1.0519965398599207, -1.1324033483139448, 51.04756455096252, -0.41833069213812113]
  metrics:
    stroke_amplitude_deg: 83.22169147093553
    mean_lift_N: 0.03493193469740764
    mean_lift_gf: 3.5620660161632816
    mean_drag_N: 0.019975390789615976
    lift_to_drag: 1.7487485008587011
    lift_coefficient: 1.3573756580895326
    aero_power_W: 0.11401466039113448
    damping_power_W: 0.0013970331491906806
    input_power_W: 0.11542720543083791
    rotation_amplitude_deg: 67.74633283831
    alpha_midstroke_deg: 24.745625831241824
    flip_phase_deg: -15.862076376111833
    flip_duration: 0.13975
    floquet_multipliers:
    - [0.10442967906675121, 0.2268945636420703]
    - [0.10442967906675121, -0.2268945636420703]
    - [-3.1392761300523206e-06, 0.0]
    - [-1.7596641755109642e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013438678043756308}
  stable: true
  collocation_multipliers:
  - [0.10442967906675121, 0.2268945636420703]
  - [0.10442967906675121, -0.2268945636420703]
  - [-3.1392761300523206e-06, 0.0]
  - [-1.7596641755109642e-06, 0.0]
  arclength: 10.004553011314176
  newton_iterations: 5
- parameter: 8.40977670933791
  frequency_hz: 8.40977670934
  initial_state: [1.0491269290580745, -1.1324595711647627, 51.46487195263966, -0.30769832039487577]
  metrics:
    stroke_amplitude_deg: 83.39527288751019
    mean_lift_N: 0.035176867322782066
    mean_lift_gf: 3.587042193081436
    mean_drag_N: 0.02009912685693253
    lift_to_drag: 1.7501689288880211
    lift_coefficient: 1.3568065576206885
    aero_power_W: 0.11522515298303629
    damping_power_W: 0.0014055649975351252
    input_power_W: 0.1166376324558309
    rotation_amplitude_deg: 67.76338513216427
    alpha_midstroke_deg: 24.718366955056187
    flip_phase_deg: -15.907109628009385
    flip_duration: 0.13975
    floquet_multipliers:
    - [0.21735258123815693, 0.19506576548780383]
    - [0.21735258123815693, -0.19506576548780383]
    - [0.011440620303506257, 0.0]
    - [3.6421833504929674e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.928168391201137e-05}
  stable: true
  collocation_multipliers:
  - [0.21735258123815693, 0.19506576548780383]
  - [0.21735258123815693, -0.19506576548780383]
  - [0.011440620303506257, 0.0]
  - [3.6421833504929674e-10, 0.0]
  arclength: 10.119900733983341
  newton_iterations: 5
- parameter: 8.429289712327607
  frequency_hz: 8.42928971233
  initial_state: [1.0452730701541946, -1.132598249401539, 52.0593001713967, -0.5325082923169413]
  metrics:
    stroke_amplitude_deg: 83.65242387364988
    mean_lift_N: 0.035527367310719885
    mean_lift_gf: 3.6227832451163122
    mean_drag_N: 0.020268616791191803
    lift_to_drag: 1.752826434912871
    lift_coefficient: 1.3556156599383076
    aero_power_W: 0.11693943718851162
    damping_power_W: 0.001417805404528731
    input_power_W: 0.11836572327861294
    rotation_amplitude_deg: 67.78608740314414
    alpha_midstroke_deg: 24.714497333382802
    flip_phase_deg: -15.985299348299703
    flip_duration: 0.139
    floquet_multipliers:
    - [0.18230064931350826, 0.20814321510234512]
    - [0.18230064931350826, -0.20814321510234512]
    - [0.007687869444151511, 0.0]
    - [5.373349409619933e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.164815402373539e-05}
  stable: true
  collocation_multipliers:
  - [0.18230064931350826, 0.20814321510234512]
  - [0.18230064931350826, -0.20814321510234512]
  - [0.007687869444151511, 0.0]
  - [5.373349409619933e-10, 0.0]
  arclength: 10.269852773453255
  newton_iterations: 6
- parameter: 8.44622913326685
  frequency_hz: 8.44622913327
  initial_state: [1.041519043783141, -1.1326814056022858, 52.587855050932845, -0.49540528214678864]
  metrics:
    stroke_amplitude_deg: 83.87414748544536
    mean_lift_N: 0.035835234319309885
    mean_lift_gf: 3.6541769431263362
    mean_drag_N: 0.020423588972824338
    lift_to_drag: 1.7546002500829951
    lift_coefficient: 1.3546929287513814
    aero_power_W: 0.11849016911022453
    damping_power_W: 0.0014294916554989873
    input_power_W: 0.11991334923168495
    rotation_amplitude_deg: 67.80295344284801
    alpha_midstroke_deg: 24.72115198515315
    flip_phase_deg: -16.051674751792746
    flip_duration: 0.1385
    floquet_multipliers:
    - [0.01640611372701665, 0.2014618750875574]
    - [0.01640611372701665, -0.2014618750875574]
    - [0.00016272166496413665, 0.0]
    - [4.833463174600339e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.263412354842664e-05}
  stable: true
  collocation_multipliers:
  - [0.01640611372701665, 0.2014618750875574]
  - [0.01640611372701665, -0.2014618750875574]
  - [0.00016272166496413665, 0.0]
  - [4.833463174600339e-08, 0.0]
  arclength: 10.41980481292317
  newton_iterations: 5
- parameter: 8.47179204517567
  frequency_hz: 8.47179204518
  initial_state: [1.0361455020212975, -1.1328515116448503, 53.37541899811373, -0.7673433423134166]
  metrics:
    stroke_amplitude_deg: 84.21593349862479
    mean_lift_N: 0.036299171020583776
    mean_lift_gf: 3.7014853207347844
    mean_drag_N: 0.020646026621395232
    lift_to_drag: 1.758167403647895
    lift_coefficient: 1.3529139371856684
    aero_power_W: 0.12079095652752603
    damping_power_W: 0.0014465374916439772
    input_power_W: 0.12223426295037017
    rotation_amplitude_deg: 67.833906158293
    alpha_midstroke_deg: 24.710670770820244
    flip_phase_deg: -16.160222614813282
    flip_duration: 0.1375
    floquet_multipliers:
    - [0.08136272161540442, 0.20656723785290054]
    - [0.08136272161540442, -0.20656723785290054]
    - [0.003918639082710403, 0.0]
    - [1.5378551289579883e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.643341336421399e-05}
  stable: true
  collocation_multipliers:
  - [0.08136272161540442, 0.20656723785290054]
  - [0.08136272161540442, -0.20656723785290054]
  - [0.003918639082710403, 0.0]
  - [1.5378551289579883e-09, 0.0]
  arclength: 10.614742464234057
  newton_iterations: 6
- parameter: 8.495258768289261
  frequency_hz: 8.49525876829
  initial_state: [1.0310793702666305, -1.132962254100832, 54.088082237537016, -0.7887051346323906]
  metrics:
    stroke_amplitude_deg: 84.52171083967215
    mean_lift_N: 0.03672419133554408
    mean_lift_gf: 3.7448253313357855
    mean_drag_N: 0.020847765764955346
    lift_to_drag: 1.7615408648382203
    lift_coefficient: 1.3513723535635511
    aero_power_W: 0.1228879372693164
    damping_power_W: 0.0014613874843151856
    input_power_W: 0.12435617297991125
    rotation_amplitude_deg: 67.85502043987329
    alpha_midstroke_deg: 24.682097148770982
    flip_phase_deg: -16.24729790512223
    flip_duration: 0.13675
    floquet_multipliers:
    - [0.23438564171366988, 0.1595923160643067]
    - [0.23438564171366988, -0.1595923160643067]
    - [0.011669431341649371, 0.0]
    - [3.085559982112759e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.506945184591549e-05}
  stable: true
  collocation_multipliers:
  - [0.23438564171366988, 0.1595923160643067]
  - [0.23438564171366988, -0.1595923160643067]
  - [0.011669431341649371, 0.0]
  - [3.085559982112759e-10, 0.0]
  arclength: 10.809680115544944
  newton_iterations: 5
- parameter: 8.511089480976793
  frequency_hz: 8.51108948098
  initial_state: [1.0272691256675126, -1.133023100756214, 54.58120998620713, -0.6942774251641153]
  metrics:
    stroke_amplitude_deg: 84.723795831342
    mean_lift_N: 0.0370143449840938
    mean_lift_gf: 3.77441276930387
    mean_drag_N: 0.020992291346338118
    lift_to_drag: 1.7632351025154078
    lift_coefficient: 1.3505215441239826
    aero_power_W: 0.12435638170678087
    damping_power_W: 0.0014720575740854978
    input_power_W: 0.1258252077676967
    rotation_amplitude_deg: 67.87272548506776
    alpha_midstroke_deg: 24.664236311486654
    flip_phase_deg: -16.296193968749034
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.1473750022658648, 0.20626017585311462]
    - [0.1473750022658648, -0.20626017585311462]
    - [0.0006196285161881069, 0.0]
    - [7.0255216888510216e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.5682557787860868e-05}
  stable: true
  collocation_multipliers:
  - [0.1473750022658648, 0.20626017585311462]
  - [0.1473750022658648, -0.20626017585311462]
  - [0.0006196285161881069, 0.0]
  - [7.0255216888510216e-09, 0.0]
  arclength: 10.936389588897022
  newton_iterations: 6
- parameter: 8.52624049251122
  frequency_hz: 8.52624049251
  initial_state: [1.0236743741641805, -1.1330776773788265, 55.04316313302586, -0.5901281140947513]
  metrics:
    stroke_amplitude_deg: 84.91102065104407
    mean_lift_N: 0.03729056600850889
    mean_lift_gf: 3.8025794750000146
    mean_drag_N: 0.021128181932239413
    lift_to_drag: 1.7649680473267488
    lift_coefficient: 1.3497964059658534
    aero_power_W: 0.125727859901734
    damping_power_W: 0.0014811729723507134
    input_power_W: 0.1272051792673765
    rotation_amplitude_deg: 67.88902412860766
    alpha_midstroke_deg: 24.691926993562102
    flip_phase_deg: -16.33033584290633
    flip_duration: 0.136
    floquet_multipliers:
    - [0.04759257381685188, 0.1900032057430978]
    - [0.04759257381685188, -0.1900032057430978]
    - [5.22053201795569e-05, 0.0]
    - [1.248418442252704e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.0294416708398407e-05}
  stable: true
  collocation_multipliers:
  - [0.04759257381685188, 0.1900032057430978]
  - [0.04759257381685188, -0.1900032057430978]
  - [5.22053201795569e-05, 0.0]
  - [1.248418442252704e-07, 0.0]
  arclength: 11.0630990622491
  newton_iterations: 5
- parameter: 8.5489884994644
  frequency_hz: 8.54898849946
  initial_state: [1.018004969821915, -1.1331672886240196, 55.73573747111338, -0.47538089184546584]
  metrics:
    stroke_amplitude_deg: 85.17456809144397
    mean_lift_N: 0.037706858724855755
    mean_lift_gf: 3.8450295182203664
    mean_drag_N: 0.021338764309250757
    lift_to_drag: 1.767059150117194
    lift_coefficient: 1.3492225132933895
    aero_power_W: 0.1277745343604096
    damping_power_W: 0.0014931707031010817
    input_power_W: 0.12925884291375056
    rotation_amplitude_deg: 67.91017721450488
    alpha_midstroke_deg: 24.651027512498967
    flip_phase_deg: -16.341025085911497
    flip_duration: 0.13575
    floquet_multipliers:
    - [0.03444556680031968, 0.10537487041460372]
    - [0.03444556680031968, -0.10537487041460372]
    - [0.03894102957580195, 0.0]
    - [5.233757362643393e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.856126482596801e-05}
  stable: true
  collocation_multipliers:
  - [0.03444556680031968, 0.10537487041460372]
  - [0.03444556680031968, -0.10537487041460372]
  - [0.03894102957580195, 0.0]
  - [5.233757362643393e-10, 0.0]
  arclength: 11.2278213776068
  newton_iterations: 6
- parameter: 8.565664647724684
  frequency_hz: 8.56566464772
  initial_state: [1.0137168218221766, -1.1332211154006322, 56.23125559739339, -0.26087449422391795]
  metrics:
    stroke_amplitude_deg: 85.34934540886108
    mean_lift_N: 0.03800862110472718
    mean_lift_gf: 3.8758007173425355
    mean_drag_N: 0.021492893753377738
    lift_to_drag: 1.7684273481672934
    lift_coefficient: 1.3491870418462157
    aero_power_W: 0.12923040116380702
    damping_power_W: 0.0014999814240781245
    input_power_W: 0.13072349490400073
    rotation_amplitude_deg: 67.92039259477671
    alpha_midstroke_deg: 24.683540674723666
    flip_phase_deg: -16.32312174938806
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.1354216306840745, 0.0]
    - [0.05067003496076015, 0.09483714151144618]
    - [0.05067003496076015, -0.09483714151144618]
    - [1.4891544573204142e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.268895151150743e-05}
  stable: true
  collocation_multipliers:
  - [0.1354216306840745, 0.0]
  - [0.05067003496076015, 0.09483714151144618]
  - [0.05067003496076015, -0.09483714151144618]
  - [1.4891544573204142e-10, 0.0]
  arclength: 11.31018253528565
  newton_iterations: 9
- parameter: 8.577192814908297
  frequency_hz: 8.57719281491
  initial_state: [1.010786793622028, -1.1332664057501112, 56.5688094911892, -0.20750210972840552]
  metrics:
    stroke_amplitude_deg: 85.46478639120768
    mean_lift_N: 0.03821496531805931
    mean_lift_gf: 3.896841971321431
    mean_drag_N: 0.021596453391072995
    lift_to_drag: 1.7695019004303578
    lift_coefficient: 1.3492153444615202
    aero_power_W: 0.13020712744612392
    damping_power_W: 0.0015036559425163545
    input_power_W: 0.1317161496162862
    rotation_amplitude_deg: 67.92107526325158
    alpha_midstroke_deg: 24.65066739194736
    flip_phase_deg: -16.306478575764334
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.09369650024145575, 0.19113521491702093]
    - [0.09369650024145575, -0.19113521491702093]
    - [0.00023520018477666548, 0.0]
    - [2.1154270923669453e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.0740848115817775e-05}
  stable: true
  collocation_multipliers:
  - [0.09369650024145575, 0.19113521491702093]
  - [0.09369650024145575, -0.19113521491702093]
  - [0.00023520018477666548, 0.0]
  - [2.1154270923669453e-08, 0.0]
  arclength: 11.35959922989296
  newton_iterations: 6
- parameter: 8.584484857267775
  frequency_hz: 8.58448485727
  initial_state: [1.0090047340761619, -1.133302021824612, 56.78082391398685, -0.28638063513306417]
  metrics:
    stroke_amplitude_deg: 85.53801763389579
    mean_lift_N: 0.03834488687061885
    mean_lift_gf: 3.9100902826774533
    mean_drag_N: 0.021660947757636665
    lift_to_drag: 1.7702312613306677
    lift_coefficient: 1.3491902432327705
    aero_power_W: 0.13081897911249848
    damping_power_W: 0.001506022261160072
    input_power_W: 0.1323366032956365
    rotation_amplitude_deg: 67.92638976977261
    alpha_midstroke_deg: 24.702810127812214
    flip_phase_deg: -16.298290587464084
    flip_duration: 0.13675
    floquet_multipliers:
    - [0.18032741269300445, 0.23496119154463824]
    - [0.18032741269300445, -0.23496119154463824]
    - [0.02830157650191809, 0.0]
    - [9.255338898137293e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.766978816916865e-05}
  stable: true
  collocation_multipliers:
  - [0.18032741269300445, 0.23496119154463824]
  - [0.18032741269300445, -0.23496119154463824]
  - [0.02830157650191809, 0.0]
  - [9.255338898137293e-11, 0.0]
  arclength: 11.409015924500268
  newton_iterations: 4
- parameter: 8.592479501248981
  frequency_hz: 8.59247950125
  initial_state: [1.0067834965267746, -1.1333285489749456, 57.02142728781696, -0.13700840501894668]
  metrics:
    stroke_amplitude_deg: 85.6198144745383
    mean_lift_N: 0.038488144268596175
    mean_lift_gf: 3.9246984718121043
    mean_drag_N: 0.021734719503866927
    lift_to_drag: 1.7708139395012006
    lift_coefficient: 1.3491305249910444
    aero_power_W: 0.13153094058769704
    damping_power_W: 0.00150956259980443
    input_power_W: 0.1330527152195595
    rotation_amplitude_deg: 67.92951042531394
    alpha_midstroke_deg: 24.655546060046863
    flip_phase_deg: -16.300416065543363
    flip_duration: 0.137
    floquet_multipliers:
    - [0.29286324414099335, 0.16193457550585377]
    - [0.29286324414099335, -0.16193457550585377]
    - [0.015541843512158324, 0.0]
    - [1.2945291627208292e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.178341109291065e-05}
  stable: true
  collocation_multipliers:
  - [0.29286324414099335, 0.16193457550585377]
  - [0.29286324414099335, -0.16193457550585377]
  - [0.015541843512158324, 0.0]
  - [1.2945291627208292e-10, 0.0]
  arclength: 11.473257627489772
  newton_iterations: 5
- parameter: 8.601757848637302
  frequency_hz: 8.60175784864
  initial_state: [1.0039222027143693, -1.1333537725229752, 57.306023613551346, 0.46158101939516716]
  metrics:
    stroke_amplitude_deg: 85.71626243404465
    mean_lift_N: 0.0386559005549069
    mean_lift_gf: 3.9418048523101055
    mean_drag_N: 0.021824783654759528
    lift_to_drag: 1.7711928405062038
    lift_coefficient: 1.3490482721490542
    aero_power_W: 0.1324121110914352
    damping_power_W: 0.0015152925759029491
    input_power_W: 0.13392067960837678
    rotation_amplitude_deg: 67.94324841143022
    alpha_midstroke_deg: 24.66332997686455
    flip_phase_deg: -16.313142691792294
    flip_duration: 0.13675
    floquet_multipliers:
    - [0.15754751841009795, 0.2179666723371086]
    - [0.15754751841009795, -0.2179666723371086]
    - [0.006009600843226546, 0.0]
    - [4.832266329913103e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.020926552212624e-05}
  stable: true
  collocation_multipliers:
  - [0.15754751841009795, 0.2179666723371086]
  - [0.15754751841009795, -0.2179666723371086]
  - [0.006009600843226546, 0.0]
  - [4.832266329913103e-10, 0.0]
  arclength: 11.556771841376127
  newton_iterations: 6
- parameter: 8.612621547403151
  frequency_hz: 8.6126215474
  initial_state: [1.001139371204254, -1.133400833709505, 57.62225607724924, 0.5726380626773274]
  metrics:
    stroke_amplitude_deg: 85.82996562797678
    mean_lift_N: 0.03884809015796846
    mean_lift_gf: 3.9614027377308725
    mean_drag_N: 0.02191744451602744
    lift_to_drag: 1.772473525805449
    lift_coefficient: 1.348756773862504
    aero_power_W: 0.13334763985927287
    damping_power_W: 0.0015199139766584658
    input_power_W: 0.1348718515766683
    rotation_amplitude_deg: 67.95233868814405
    alpha_midstroke_deg: 24.69960452391588
    flip_phase_deg: -16.326360598068536
    flip_duration: 0.137
    floquet_multipliers:
    - [0.0029116243892987406, 0.1327162507561845]
    - [0.0029116243892987406, -0.1327162507561845]
    - [6.198076848080662e-05, 0.0]
    - [1.9635210764329122e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.186536469055046e-05}
  stable: true
  collocation_multipliers:
  - [0.0029116243892987406, 0.1327162507561845]
  - [0.0029116243892987406, -0.1327162507561845]
  - [6.198076848080662e-05, 0.0]
  - [1.9635210764329122e-07, 0.0]
  arclength: 11.640286055262482
  newton_iterations: 6
- parameter: 8.625092147081816
  frequency_hz: 8.62509214708
  initial_state: [0.9973760185417381, -1.133473251422269, 58.005595762204166, 1.058432536541445]
  metrics:
    stroke_amplitude_deg: 85.96188731413713
    mean_lift_N: 0.039072813576389934
    mean_lift_gf: 3.9843181490508925
    mean_drag_N: 0.022035232502039183
    lift_to_drag: 1.7731972454919211
    lift_coefficient: 1.348490481551525
    aero_power_W: 0.13451888359741437
    damping_power_W: 0.001527334163395549
    input_power_W: 0.13603606680992666
    rotation_amplitude_deg: 67.96436706469675
    alpha_midstroke_deg: 24.657678199971674
    flip_phase_deg: -16.35021493703242
    flip_duration: 0.137
    floquet_multipliers:
    - [-0.019629057085489714, 0.11304839331533159]
    - [-0.019629057085489714, -0.11304839331533159]
    - [0.00045111945533327444, 0.0]
    - [3.5140474317700077e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.461955583765437e-05}
  stable: true
  collocation_multipliers:
  - [-0.019629057085489714, 0.11304839331533159]
  - [-0.019629057085489714, -0.11304839331533159]
  - [0.00045111945533327444, 0.0]
  - [3.5140474317700077e-08, 0.0]
  arclength: 11.723800269148837
  newton_iterations: 6
- parameter: 8.641391679762519
  frequency_hz: 8.64139167976
  initial_state: [0.9931448447732303, -1.1335603060053578, 58.47951576896744, 1.3726578379022456]
  metrics:
    stroke_amplitude_deg: 86.13825505398633
    mean_lift_N: 0.039360664073133884
    mean_lift_gf: 4.013670730895248
    mean_drag_N: 0.022168977756740666
    lift_to_drag: 1.775483944502851
    lift_coefficient: 1.347769014908301
    aero_power_W: 0.1359382488485058
    damping_power_W: 0.001535028813091221
    input_power_W: 0.1374871279325654
    rotation_amplitude_deg: 67.97314273566596
    alpha_midstroke_deg: 24.680259314818436
    flip_phase_deg: -16.390128838128366
    flip_duration: 0.137
    floquet_multipliers:
    - [0.12727162577134477, 0.19820237272717808]
    - [0.12727162577134477, -0.19820237272717808]
    - [0.0007738266654488606, 0.0]
    - [4.687353495866523e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010073867406094841}
  stable: true
  collocation_multipliers:
  - [0.12727162577134477, 0.19820237272717808]
  - [0.12727162577134477, -0.19820237272717808]
  - [0.0007738266654488606, 0.0]
  - [4.687353495866523e-09, 0.0]
  arclength: 11.807314483035192
  newton_iterations: 6
- parameter: 8.649465972862915
  frequency_hz: 8.64946597286
  initial_state: [0.990490512972092, -1.1336450423491555, 58.73156129889853, 1.854008083791656]
  metrics:
    stroke_amplitude_deg: 86.2232514433148
    mean_lift_N: 0.039506661537779104
    mean_lift_gf: 4.0285583290704885
    mean_drag_N: 0.02224644558073722
    lift_to_drag: 1.7758639866490484
    lift_coefficient: 1.3475829951944225
    aero_power_W: 0.13672246495759532
    damping_power_W: 0.001540405670229155
    input_power_W: 0.13826379817833062
    rotation_amplitude_deg: 67.98108586016868
    alpha_midstroke_deg: 24.67294723566159
    flip_phase_deg: -16.41087824578017
    flip_duration: 0.13675
    floquet_multipliers:
    - [0.21477036396117855, 0.17377726697675058]
    - [0.21477036396117855, -0.17377726697675058]
    - [0.0018593990610239035, 0.0]
    - [1.353215907374749e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.708556530072985e-06}
  stable: true
  collocation_multipliers:
  - [0.21477036396117855, 0.17377726697675058]
  - [0.21477036396117855, -0.17377726697675058]
  - [0.0018593990610239035, 0.0]
  - [1.353215907374749e-09, 0.0]
  arclength: 11.890828696921547
  newton_iterations: 4
- parameter: 8.662307355328155
  frequency_hz: 8.66230735533
  initial_state: [0.9869182375904075, -1.133757124420898, 59.10967227336609, 2.3139725035923675]
  metrics:
    stroke_amplitude_deg: 86.36261996753473
    mean_lift_N: 0.03973462378020414
    mean_lift_gf: 4.05180400852525
    mean_drag_N: 0.02235467648893965
    lift_to_drag: 1.7774636014018592
    lift_coefficient: 1.3469853738771351
    aero_power_W: 0.13787642693204033
    damping_power_W: 0.0015473245828970118
    input_power_W: 0.13943575371115569
    rotation_amplitude_deg: 67.99308679284981
    alpha_midstroke_deg: 24.852670270382546
    flip_phase_deg: -16.44779913916332
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.22724493400777895, 0.15993837304004146]
    - [0.22724493400777895, -0.15993837304004146]
    - [0.008095639308721005, 0.0]
    - [2.8729542411908395e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.607689132018726e-05}
  stable: true
  collocation_multipliers:
  - [0.22724493400777895, 0.15993837304004146]
  - [0.22724493400777895, -0.15993837304004146]
  - [0.008095639308721005, 0.0]
  - [2.8729542411908395e-10, 0.0]
  arclength: 11.999397174973808
  newton_iterations: 4
- parameter: 8.677146611880032
  frequency_hz: 8.67714661188
  initial_state: [0.982085493011829, -1.1340102323115975, 59.56434014763139, 3.3087668171080957]
  metrics:
    stroke_amplitude_deg: 86.51811759000631
    mean_lift_N: 0.040001164127378426
    mean_lift_gf: 4.078983559867888
    mean_drag_N: 0.022493619896093005
    lift_to_drag: 1.778333781408228
    lift_coefficient: 1.346533638310492
    aero_power_W: 0.13930773191213378
    damping_power_W: 0.0015572783614616402
    input_power_W: 0.14085345177398634
    rotation_amplitude_deg: 68.0117540590857
    alpha_midstroke_deg: 24.86522603033722
    flip_phase_deg: -16.488556951386645
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.22665368640860906, 0.1563422049601521]
    - [0.22665368640860906, -0.1563422049601521]
    - [0.00964371501821837, 0.0]
    - [2.562960405752329e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.206046400356927e-05}
  stable: true
  collocation_multipliers:
  - [0.22665368640860906, 0.1563422049601521]
  - [0.22665368640860906, -0.1563422049601521]
  - [0.00964371501821837, 0.0]
  - [2.562960405752329e-10, 0.0]
  arclength: 12.140536196441746
  newton_iterations: 8
- parameter: 8.68847526352381
  frequency_hz: 8.68847526352
  initial_state: [0.9792079613173519, -1.1340717886894038, 59.88983009702027, 3.39915197881873]
  metrics:
    stroke_amplitude_deg: 86.6450557301725
    mean_lift_N: 0.040200303542879665
    mean_lift_gf: 4.0992901289308445
    mean_drag_N: 0.022579718241994583
    lift_to_drag: 1.7803722399030504
    lift_coefficient: 1.3457586957144996
    aero_power_W: 0.14028606151389555
    damping_power_W: 0.0015627689045528957
    input_power_W: 0.14186734184483127
    rotation_amplitude_deg: 68.01728921150233
    alpha_midstroke_deg: 24.874298626853566
    flip_phase_deg: -16.529472401693408
    flip_duration: 0.136
    floquet_multipliers:
    - [0.19728821308056593, 0.16819069556715147]
    - [0.19728821308056593, -0.16819069556715147]
    - [0.02036016264643098, 0.0]
    - [1.2664750175382078e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013048405744477205}
  stable: true
  collocation_multipliers:
  - [0.19728821308056593, 0.16819069556715147]
  - [0.19728821308056593, -0.16819069556715147]
  - [0.02036016264643098, 0.0]
  - [1.2664750175382078e-10, 0.0]
  arclength: 12.225219609322508
  newton_iterations: 6
- parameter: 8.696668531494467
  frequency_hz: 8.69666853149
  initial_state: [0.9762970286784584, -1.1343294415292213, 60.14186511025347, 4.206794877306937]
  metrics:
    stroke_amplitude_deg: 86.72635677463607
    mean_lift_N: 0.04034736837852111
    mean_lift_gf: 4.114286568657096
    mean_drag_N: 0.02265940464900311
    lift_to_drag: 1.7806014325401165
    lift_coefficient: 1.3456116671816285
    aero_power_W: 0.14109743312333103
    damping_power_W: 0.0015686128643498509
    input_power_W: 0.14266239902400754
    rotation_amplitude_deg: 68.0285913509791
    alpha_midstroke_deg: 24.83084009392838
    flip_phase_deg: -16.548855132869647
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.258832269055841, 0.1210816178093477]
    - [0.258832269055841, -0.1210816178093477]
    - [0.014477693113718201, 0.0]
    - [1.5218240761051335e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.5563594179641123e-05}
  stable: true
  collocation_multipliers:
  - [0.258832269055841, 0.1210816178093477]
  - [0.258832269055841, -0.1210816178093477]
  - [0.014477693113718201, 0.0]
  - [1.5218240761051335e-10, 0.0]
  arclength: 12.30990302220327
  newton_iterations: 5
- parameter: 8.710081156098344
  frequency_hz: 8.7100811561
  initial_state: [0.9722697418845064, -1.1345162005796066, 60.54522938810647, 4.60587766019709]
  metrics:
    stroke_amplitude_deg: 86.8729524055334
    mean_lift_N: 0.04058660210039319
    mean_lift_gf: 4.138681619145498
    mean_drag_N: 0.022773708563089922
    lift_to_drag: 1.782169205685419
    lift_coefficient: 1.3448743141705746
    aero_power_W: 0.1423434368118564
    damping_power_W: 0.0015768094106353085
    input_power_W: 0.14392306043912367
    rotation_amplitude_deg: 68.04050245642095
    alpha_midstroke_deg: 24.832283112829035
    flip_phase_deg: -16.595966031217515
    flip_duration: 0.13575
    floquet_multipliers:
    - [0.20744700004766686, 0.15985489155643556]
    - [0.20744700004766686, -0.15985489155643556]
    - [0.017285679005623087, 0.0]
    - [1.4427856528995675e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.955361860269761e-05}
  stable: true
  collocation_multipliers:
  - [0.20744700004766686, 0.15985489155643556]
  - [0.20744700004766686, -0.15985489155643556]
  - [0.017285679005623087, 0.0]
  - [1.4427856528995675e-10, 0.0]
  arclength: 12.419991458948262
  newton_iterations: 7
- parameter: 8.716578649277418
  frequency_hz: 8.71657864928
  initial_state: [0.9700110587791653, -1.134725930762941, 60.74465246662317, 5.0476262514737655]
  metrics:
    stroke_amplitude_deg: 86.93822397561826
    mean_lift_N: 0.04070265972725691
    mean_lift_gf: 4.150516203520765
    mean_drag_N: 0.022834324985763328
    lift_to_drag: 1.7825208212913706
    lift_coefficient: 1.3446886101167712
    aero_power_W: 0.14297547946991446
    damping_power_W: 0.0015812062989620486
    input_power_W: 0.14454966016067605
    rotation_amplitude_deg: 68.04432232898915
    alpha_midstroke_deg: 24.862954881895966
    flip_phase_deg: -16.613884785217845
    flip_duration: 0.13575
    floquet_multipliers:
    - [0.25517681213452614, 0.11775434099985414]
    - [0.25517681213452614, -0.11775434099985414]
    - [0.01954775255761423, 0.0]
    - [1.0918948859573213e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.860342246840324e-05}
  stable: true
  collocation_multipliers:
  - [0.25517681213452614, 0.11775434099985414]
  - [0.25517681213452614, -0.11775434099985414]
  - [0.01954775255761423, 0.0]
  - [1.0918948859573213e-10, 0.0]
  arclength: 12.486044520995257
  newton_iterations: 4
- parameter: 8.72828682418912
  frequency_hz: 8.72828682419
  initial_state: [0.966900828453042, -1.1348336678497863, 61.081672917725435, 5.199621703134436]
  metrics:
    stroke_amplitude_deg: 87.06906821452529
    mean_lift_N: 0.04090912455608605
    mean_lift_gf: 4.171569756857443
    mean_drag_N: 0.022922817663719834
    lift_to_drag: 1.7846464233248829
    lift_coefficient: 1.343838083784406
    aero_power_W: 0.14400055844861384
    damping_power_W: 0.0015871758280943554
    input_power_W: 0.14561236293294685
    rotation_amplitude_deg: 68.05271730419679
    alpha_midstroke_deg: 24.821163615247084
    flip_phase_deg: -16.657800939825854
    flip_duration: 0.13525
    floquet_multipliers:
    - [0.17742242861456048, 0.17189562527266836]
    - [0.17742242861456048, -0.17189562527266836]
    - [0.019804414000912998, 0.0]
    - [1.3269427193013097e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00016913849718927024}
  stable: true
  collocation_multipliers:
  - [0.17742242861456048, 0.17189562527266836]
  - [0.17742242861456048, -0.17189562527266836]
  - [0.019804414000912998, 0.0]
  - [1.3269427193013097e-10, 0.0]
  arclength: 12.57191350165635
  newton_iterations: 5
- parameter: 8.738908779908952
  frequency_hz: 8.73890877991
  initial_state: [0.9629712273931894, -1.1353110244235314, 61.41280285601464, 5.842007892224135]
  metrics:
    stroke_amplitude_deg: 87.1712194156751
    mean_lift_N: 0.04109861612693541
    mean_lift_gf: 4.190892519559219
    mean_drag_N: 0.023025414160588675
    lift_to_drag: 1.7849240773823576
    lift_coefficient: 1.3436282151515002
    aero_power_W: 0.1450565655762766
    damping_power_W: 0.0015947861499647745
    input_power_W: 0.14664783848064805
    rotation_amplitude_deg: 68.06719829852616
    alpha_midstroke_deg: 24.81382495176954
    flip_phase_deg: -16.683511105522353
    flip_duration: 0.13525
    floquet_multipliers:
    - [-0.016043637671636676, 0.1607226759444619]
    - [-0.016043637671636676, -0.1607226759444619]
    - [0.006529853896184667, 0.0]
    - [9.674978320092193e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.395702268598095e-05}
  stable: true
  collocation_multipliers:
  - [-0.016043637671636676, 0.1607226759444619]
  - [-0.016043637671636676, -0.1607226759444619]
  - [0.006529853896184667, 0.0]
  - [9.674978320092193e-10, 0.0]
  arclength: 12.683543176515773
  newton_iterations: 5
- parameter: 8.749172660848577
  frequency_hz: 8.74917266085
  initial_state: [0.9599855822196462, -1.13546606897929, 61.714943722209895, 5.952100915579414]
  metrics:
    stroke_amplitude_deg: 87.2828118895376
    mean_lift_N: 0.041280259698767655
    mean_lift_gf: 4.209415009077275
    mean_drag_N: 0.023106763629632862
    lift_to_drag: 1.7865011457436866
    lift_coefficient: 1.34296149107632
    aero_power_W: 0.14598385568061178
    damping_power_W: 0.0016005291635000473
    input_power_W: 0.14759883332299148
    rotation_amplitude_deg: 68.07790772886786
    alpha_midstroke_deg: 24.83122677422391
    flip_phase_deg: -16.720318330975367
    flip_duration: 0.135
    floquet_multipliers:
    - [0.2432017410788316, 0.1385701989711517]
    - [0.2432017410788316, -0.1385701989711517]
    - [0.005745849118580875, 0.0]
    - [3.6135563553093066e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.789019705887261e-05}
  stable: true
  collocation_multipliers:
  - [0.2432017410788316, 0.1385701989711517]
  - [0.2432017410788316, -0.1385701989711517]
  - [0.005745849118580875, 0.0]
  - [3.6135563553093066e-10, 0.0]
  arclength: 12.756102465174397
  newton_iterations: 5
- parameter: 8.756998233837926
  frequency_hz: 8.75699823384
  initial_state: [0.9566240496889563, -1.1359854420676725, 61.97588106015507, 6.070119676309461]
  metrics:
    stroke_amplitude_deg: 87.35130121238507
    mean_lift_N: 0.04142048002360235
    mean_lift_gf: 4.223713502939572
    mean_drag_N: 0.02319067977840768
    lift_to_drag: 1.7860830479910308
    lift_coefficient: 1.3430074352926564
    aero_power_W: 0.14681179023030383
    damping_power_W: 0.001606983946177963
    input_power_W: 0.1483916258459536
    rotation_amplitude_deg: 68.08788819328348
    alpha_midstroke_deg: 24.816713471532946
    flip_phase_deg: -16.734535304887128
    flip_duration: 0.135
    floquet_multipliers:
    - [0.2785540295441963, 0.05064507261319508]
    - [0.2785540295441963, -0.05064507261319508]
    - [0.035445834785878906, 0.0]
    - [5.493611086999253e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001829505564981346}
  stable: true
  collocation_multipliers:
  - [0.2785540295441963, 0.05064507261319508]
  - [0.2785540295441963, -0.05064507261319508]
  - [0.035445834785878906, 0.0]
  - [5.493611086999253e-11, 0.0]
  arclength: 12.850429540430609
  newton_iterations: 4
- parameter: 8.76660326109565
  frequency_hz: 8.7666032611
  initial_state: [0.9540724032932124, -1.1360658569053634, 62.249365601207224, 6.058138553250074]
  metrics:
    stroke_amplitude_deg: 87.45747773428724
    mean_lift_N: 0.04158904187718626
    mean_lift_gf: 4.240902028438485
    mean_drag_N: 0.023259955521383928
    lift_to_drag: 1.7880103785646355
    lift_coefficient: 1.342254549590756
    aero_power_W: 0.147639039759687
    damping_power_W: 0.0016114898973582609
    input_power_W: 0.14925911658360907
    rotation_amplitude_deg: 68.09224889167272
    alpha_midstroke_deg: 24.809861218176643
    flip_phase_deg: -16.77026982417974
    flip_duration: 0.13475
    floquet_multipliers:
    - [0.05328558020041938, 0.18916102679737296]
    - [0.05328558020041938, -0.18916102679737296]
    - [6.576364590595616e-05, 0.0]
    - [6.123238596712412e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.7530332219249215e-05}
  stable: true
  collocation_multipliers:
  - [0.05328558020041938, 0.18916102679737296]
  - [0.05328558020041938, -0.18916102679737296]
  - [6.576364590595616e-05, 0.0]
  - [6.123238596712412e-08, 0.0]
  arclength: 12.911742139347146
  newton_iterations: 5
- parameter: 8.776020625522756
  frequency_hz: 8.77602062552
  initial_state: [0.9510180393687397, -1.136320467586964, 62.5350322517928, 5.92179584847407]
  metrics:
    stroke_amplitude_deg: 87.553668326549
    mean_lift_N: 0.04175572179220233
    mean_lift_gf: 4.257898649610451
    mean_drag_N: 0.023338874250331522
    lift_to_drag: 1.789106078739389
    lift_coefficient: 1.3417901586188685
    aero_power_W: 0.14851663082488642
    damping_power_W: 0.0016171741385339973
    input_power_W: 0.15014636934917602
    rotation_amplitude_deg: 68.1022505301715
    alpha_midstroke_deg: 24.84696512415397
    flip_phase_deg: -16.798776784272896
    flip_duration: 0.1345
    floquet_multipliers:
    - [0.43541523504463203, 0.0]
    - [0.20435816874724835, 0.0]
    - [0.02408598598525569, 0.0]
    - [7.193601912617663e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.368091622906149e-05}
  stable: true
  collocation_multipliers:
  - [0.43541523504463203, 0.0]
  - [0.20435816874724835, 0.0]
  - [0.02408598598525569, 0.0]
  - [7.193601912617663e-11, 0.0]
  arclength: 12.991448517938645
  newton_iterations: 5
- parameter: 8.782385525246047
  frequency_hz: 8.78238552525
  initial_state: [0.9488944659241145, -1.1364883883314802, 62.730426544030976, 5.768347199138057]
  metrics:
    stroke_amplitude_deg: 87.61825299957876
    mean_lift_N: 0.041868452351626485
    mean_lift_gf: 4.269393967524739
    mean_drag_N: 0.023392875670408184
    lift_to_drag: 1.7897950188565217
    lift_coefficient: 1.3414834041980488
    aero_power_W: 0.14911349853460798
    damping_power_W: 0.0016209907207742967
    input_power_W: 0.15075090889031426
    rotation_amplitude_deg: 68.1068929017803
    alpha_midstroke_deg: 24.85377759298617
    flip_phase_deg: -16.817854331964195
    flip_duration: 0.13425
    floquet_multipliers:
    - [0.2346748285384325, 0.11710316626631095]
    - [0.2346748285384325, -0.11710316626631095]
    - [0.020538272688978867, 0.0]
    - [1.0227010186313342e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010891897802039768}
  stable: true
  collocation_multipliers:
  - [0.2346748285384325, 0.11710316626631095]
  - [0.2346748285384325, -0.11710316626631095]
  - [0.020538272688978867, 0.0]
  - [1.0227010186313342e-10, 0.0]
  arclength: 13.04325766402312
  newton_iterations: 5
- parameter: 8.783723808141472
  frequency_hz: 8.78372380814
  initial_state: [0.9476892210796517, -1.1367359778405615, 62.798948046902154, 5.3920308864547]
  metrics:
    stroke_amplitude_deg: 87.62209732356378
    mean_lift_N: 0.0418935650497668
    mean_lift_gf: 4.27195475006927
    mean_drag_N: 0.023420673813221313
    lift_to_drag: 1.7887429449667358
    lift_coefficient: 1.3417612923432718
    aero_power_W: 0.14933471937994042
    damping_power_W: 0.001623672346121053
    input_power_W: 0.15093053365936993
    rotation_amplitude_deg: 68.11343085748517
    alpha_midstroke_deg: 24.81601789532876
    flip_phase_deg: -16.815473804799602
    flip_duration: 0.13425
    floquet_multipliers:
    - [0.19744200974825837, 0.1755941057725941]
    - [0.19744200974825837, -0.1755941057725941]
    - [0.001083411145610154, 0.0]
    - [2.0139087369341828e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001845754203348725}
  stable: true
  collocation_multipliers:
  - [0.19744200974825837, 0.1755941057725941]
  - [0.19744200974825837, -0.1755941057725941]
  - [0.001083411145610154, 0.0]
  - [2.0139087369341828e-09, 0.0]
  arclength: 13.076933608978027
  newton_iterations: 3
- parameter: 8.789911895863968
  frequency_hz: 8.78991189586
  initial_state: [0.9462123671126025, -1.1367313772353032, 62.9677314214928, 5.434176818331486]
  metrics:
    stroke_amplitude_deg: 87.69195257094886
    mean_lift_N: 0.04200184272805753
    mean_lift_gf: 4.2829960004749354
    mean_drag_N: 0.023460660947831172
    lift_to_drag: 1.790309438487512
    lift_coefficient: 1.3411964367921336
    aero_power_W: 0.14984259641670122
    damping_power_W: 0.0016260326367018509
    input_power_W: 0.15147605979624945
    rotation_amplitude_deg: 68.11715197963807
    alpha_midstroke_deg: 24.831442058272938
    flip_phase_deg: -16.838332752753367
    flip_duration: 0.13425
    floquet_multipliers:
    - [0.39877166836355454, 0.0]
    - [0.21683287448323396, 0.0]
    - [0.016882084574355492, 0.0]
    - [1.027663705084268e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.905555938259859e-05}
  stable: true
  collocation_multipliers:
  - [0.39877166836355454, 0.0]
  - [0.21683287448323396, 0.0]
  - [0.016882084574355492, 0.0]
  - [1.027663705084268e-10, 0.0]
  arclength: 13.120712337419409
  newton_iterations: 4
- parameter: 8.792123234381135
  frequency_hz: 8.79212323438
  initial_state: [0.9451428584555086, -1.1368934078596824, 63.04667748033723, 5.1095026396653]
  metrics:
    stroke_amplitude_deg: 87.7083931570514
    mean_lift_N: 0.04204071898020313
    mean_lift_gf: 4.286960274936205
    mean_drag_N: 0.023485571281135976
    lift_to_drag: 1.7900658441283468
    lift_coefficient: 1.3412596606512677
    aero_power_W: 0.15008287355792949
    damping_power_W: 0.0016279561158075682
    input_power_W: 0.1517022350374017
    rotation_amplitude_deg: 68.11784965858723
    alpha_midstroke_deg: 24.828830038011876
    flip_phase_deg: -16.841242695396218
    flip_duration: 0.13425
    floquet_multipliers:
    - [0.02139856579437025, 0.1721433326785678]
    - [0.02139856579437025, -0.1721433326785678]
    - [0.0008696504245989606, 0.0]
    - [5.7028780462063444e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.665464541919065e-05}
  stable: true
  collocation_multipliers:
  - [0.02139856579437025, 0.1721433326785678]
  - [0.02139856579437025, -0.1721433326785678]
  - [0.0008696504245989606, 0.0]
  - [5.7028780462063444e-09, 0.0]
  arclength: 13.149168510906307
  newton_iterations: 5
- parameter: 8.796694407870243
  frequency_hz: 8.79669440787
  initial_state: [0.9434153799404432, -1.1370605952549364, 63.19499913094024, 4.701643862069598]
  metrics:
    stroke_amplitude_deg: 87.75087535604914
    mean_lift_N: 0.04212145337373343
    mean_lift_gf: 4.295192891938983
    mean_drag_N: 0.023528097732534007
    lift_to_drag: 1.790261747998821
    lift_coefficient: 1.3411396238755715
    aero_power_W: 0.15053161369965978
    damping_power_W: 0.0016310500838995655
    input_power_W: 0.1521460759357232
    rotation_amplitude_deg: 68.12499375700745
    alpha_midstroke_deg: 24.83486668847349
    flip_phase_deg: -16.85206244718131
    flip_duration: 0.13425
    floquet_multipliers:
    - [0.4792431566147405, 0.0]
    - [0.1924345605291354, 0.0]
    - [0.017019107505439925, 0.0]
    - [9.20113023941764e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010902580125131539}
  stable: true
  collocation_multipliers:
  - [0.4792431566147405, 0.0]
  - [0.1924345605291354, 0.0]
  - [0.017019107505439925, 0.0]
  - [9.20113023941764e-11, 0.0]
  arclength: 13.186161536439274
  newton_iterations: 5
- parameter: 8.802338604233174
  frequency_hz: 8.80233860423
  initial_state: [0.9422283388291625, -1.1369916012950436, 63.34281043442151, 4.940642233240295]
  metrics:
    stroke_amplitude_deg: 87.81808189323246
    mean_lift_N: 0.042221324775055594
    mean_lift_gf: 4.305376940653087
    mean_drag_N: 0.02356193444903258
    lift_to_drag: 1.7919294727852508
    lift_coefficient: 1.340541895589632
    aero_power_W: 0.15098259855981014
    damping_power_W: 0.001633037373663527
    input_power_W: 0.15263782266222706
    rotation_amplitude_deg: 68.1260624432073
    alpha_midstroke_deg: 24.828174700179012
    flip_phase_deg: -16.873869041524966
    flip_duration: 0.134
    floquet_multipliers:
    - [0.06319925953308766, 0.1838740594860869]
    - [0.06319925953308766, -0.1838740594860869]
    - [2.554335444779298e-08, 1.9770835149528987e-06]
    - [2.554335444779298e-08, -1.9770835149528987e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00014535538024863705}
  stable: true
  collocation_multipliers:
  - [0.06319925953308766, 0.1838740594860869]
  - [0.06319925953308766, -0.1838740594860869]
  - [2.554335444779298e-08, 1.9770835149528987e-06]
  - [2.554335444779298e-08, -1.9770835149528987e-06]
  arclength: 13.210207003035702
  newton_iterations: 6
- parameter: 8.804138803422635
  frequency_hz: 8.80413880342
  initial_state: [0.9410791338005856, -1.137155782170424, 63.41862753771621, 4.461583932821461]
  metrics:
    stroke_amplitude_deg: 87.82867780588123
    mean_lift_N: 0.04225320810022947
    mean_lift_gf: 4.308628135013432
    mean_drag_N: 0.02358756561799248
    lift_to_drag: 1.7913339928559193
    lift_coefficient: 1.3406820918285567
    aero_power_W: 0.15121368464376198
    damping_power_W: 0.0016352653366507272
    input_power_W: 0.1528438525479049
    rotation_amplitude_deg: 68.13147974347925
    alpha_midstroke_deg: 24.834386636766663
    flip_phase_deg: -16.875231698330616
    flip_duration: 0.134
    floquet_multipliers:
    - [0.2773205747096734, 0.06578064158442945]
    - [0.2773205747096734, -0.06578064158442945]
    - [0.008092874527197662, 0.0]
    - [2.199622188876543e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.3350589002029866e-05}
  stable: true
  collocation_multipliers:
  - [0.2773205747096734, 0.06578064158442945]
  - [0.2773205747096734, -0.06578064158442945]
  - [0.008092874527197662, 0.0]
  - [2.199622188876543e-10, 0.0]
  arclength: 13.23425246963213
  newton_iterations: 4
- parameter: 8.808902850339699
  frequency_hz: 8.80890285034
  initial_state: [0.9397980243217281, -1.1371977159838378, 63.55210800789625, 4.361055227012082]
  metrics:
    stroke_amplitude_deg: 87.87889341612875
    mean_lift_N: 0.042336658572816877
    mean_lift_gf: 4.317137715001237
    mean_drag_N: 0.023620502325585442
    lift_to_drag: 1.7923691033004967
    lift_coefficient: 1.3403442313610332
    aero_power_W: 0.15161289995461258
    damping_power_W: 0.0016371416413614231
    input_power_W: 0.1532677336210029
    rotation_amplitude_deg: 68.13034193392377
    alpha_midstroke_deg: 24.804221379029
    flip_phase_deg: -16.889369708835556
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.1287128298067226, 0.18515587968348518]
    - [0.1287128298067226, -0.18515587968348518]
    - [0.0010194860687934499, 0.0]
    - [2.8083110110931555e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011543215659893288}
  stable: true
  collocation_multipliers:
  - [0.1287128298067226, 0.18515587968348518]
  - [0.1287128298067226, -0.18515587968348518]
  - [0.0010194860687934499, 0.0]
  - [2.8083110110931555e-09, 0.0]
  arclength: 13.265511576207487
  newton_iterations: 5
- parameter: 8.810834205159505
  frequency_hz: 8.81083420516
  initial_state: [0.9382022462063954, -1.1374239047044377, 63.64882333639788, 3.380119349589168]
  metrics:
    stroke_amplitude_deg: 87.8849230382319
    mean_lift_N: 0.04237123197420825
    mean_lift_gf: 4.320663220794894
    mean_drag_N: 0.023655976328230202
    lift_to_drag: 1.7911428125519355
    lift_coefficient: 1.3406667885090802
    aero_power_W: 0.15190427776844548
    damping_power_W: 0.0016404544406780398
    input_power_W: 0.15351071325642135
    rotation_amplitude_deg: 68.14123235965769
    alpha_midstroke_deg: 24.84227967518668
    flip_phase_deg: -16.888139004001328
    flip_duration: 0.134
    floquet_multipliers:
    - [0.18078540498538176, 0.16844149191650765]
    - [0.18078540498538176, -0.16844149191650765]
    - [0.003909563515990591, 0.0]
    - [6.001794652682829e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00022160637508956055}
  stable: true
  collocation_multipliers:
  - [0.18078540498538176, 0.16844149191650765]
  - [0.18078540498538176, -0.16844149191650765]
  - [0.003909563515990591, 0.0]
  - [6.001794652682829e-10, 0.0]
  arclength: 13.306148414755452
  newton_iterations: 4
- parameter: 8.817861847475653
  frequency_hz: 8.81786184748
  initial_state: [0.9362835163465333, -1.1374438191161158, 63.84751070262435, 3.375725265994893]
  metrics:
    stroke_amplitude_deg: 87.96137226880056
    mean_lift_N: 0.04249524218403252
    mean_lift_gf: 4.333308742948154
    mean_drag_N: 0.023705691833843776
    lift_to_drag: 1.792617675193245
    lift_coefficient: 1.3401157366868315
    aero_power_W: 0.15250945313789588
    damping_power_W: 0.0016435949021471495
    input_power_W: 0.15414789299675072
    rotation_amplitude_deg: 68.1409462188042
    alpha_midstroke_deg: 24.813224325636
    flip_phase_deg: -16.910092792785594
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.2700310653310246, 0.094657235994651]
    - [0.2700310653310246, -0.094657235994651]
    - [0.0025134691227656925, 0.0]
    - [6.704441965585038e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.3442191080861856e-05}
  stable: true
  collocation_multipliers:
  - [0.2700310653310246, 0.094657235994651]
  - [0.2700310653310246, -0.094657235994651]
  - [0.0025134691227656925, 0.0]
  - [6.704441965585038e-10, 0.0]
  arclength: 13.358976304867804
  newton_iterations: 4
- parameter: 8.824085753268493
  frequency_hz: 8.82408575327
  initial_state: [0.9336906250630074, -1.1376010377754224, 64.05747240792942, 2.3878002439710895]
  metrics:
    stroke_amplitude_deg: 88.01469059123343
    mean_lift_N: 0.04260456866614065
    mean_lift_gf: 4.344456941579505
    mean_drag_N: 0.023766581668716757
    lift_to_drag: 1.7926250085101543
    lift_coefficient: 1.3400437294737653
    aero_power_W: 0.15313846499940117
    damping_power_W: 0.0016481519971355634
    input_power_W: 0.15476148746785234
    rotation_amplitude_deg: 68.15045782349253
    alpha_midstroke_deg: 24.80356435523257
    flip_phase_deg: -16.92306278525231
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.4700478235473425, 0.0]
    - [0.20384415389549862, 0.0]
    - [0.003276221965995029, 0.0]
    - [4.5106228949807824e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001623758539385641}
  stable: true
  collocation_multipliers:
  - [0.4700478235473425, 0.0]
  - [0.20384415389549862, 0.0]
  - [0.003276221965995029, 0.0]
  - [4.5106228949807824e-10, 0.0]
  arclength: 13.427652562013863
  newton_iterations: 4
- parameter: 8.837251705125047
  frequency_hz: 8.83725170513
  initial_state: [0.9297832346745875, -1.1376798019844834, 64.43857630847111, 1.9567111974973723]
  metrics:
    stroke_amplitude_deg: 88.14964280947991
    mean_lift_N: 0.0428366077627787
    mean_lift_gf: 4.3681183444681615
    mean_drag_N: 0.02386543625746681
    lift_to_drag: 1.7949224686549092
    lift_coefficient: 1.3392204716268907
    aero_power_W: 0.1542891872529838
    damping_power_W: 0.0016540664614538322
    input_power_W: 0.15596181150786415
    rotation_amplitude_deg: 68.15318953256597
    alpha_midstroke_deg: 24.820826601375593
    flip_phase_deg: -16.95462766032636
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.21762544727908556, 0.1538554975033499]
    - [0.21762544727908556, -0.1538554975033499]
    - [2.4114995120570456e-05, 0.0]
    - [7.934524947063732e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001189893426288045}
  stable: true
  collocation_multipliers:
  - [0.21762544727908556, 0.1538554975033499]
  - [0.21762544727908556, -0.1538554975033499]
  - [2.4114995120570456e-05, 0.0]
  - [7.934524947063732e-08, 0.0]
  arclength: 13.51693169630374
  newton_iterations: 6
- parameter: 8.845688949988734
  frequency_hz: 8.84568894999
  initial_state: [0.9263637062227496, -1.1377707274550857, 64.71773860382577, 0.7035128448321762]
  metrics:
    stroke_amplitude_deg: 88.22313288168272
    mean_lift_N: 0.042984997776484755
    mean_lift_gf: 4.38324991475017
    mean_drag_N: 0.0239453295903135
    lift_to_drag: 1.79513076294733
    lift_coefficient: 1.3390635868967695
    aero_power_W: 0.15513099745898706
    damping_power_W: 0.0016600266997483424
    input_power_W: 0.15678654970592798
    rotation_amplitude_deg: 68.1685139191543
    alpha_midstroke_deg: 24.828506870511394
    flip_phase_deg: -16.970758245823017
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.5151725375276122, 0.0]
    - [0.1889354976068323, 0.0]
    - [0.0001961355819781916, 0.0]
    - [6.539811262001437e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.8538499098411278e-05}
  stable: true
  collocation_multipliers:
  - [0.5151725375276122, 0.0]
  - [0.1889354976068323, 0.0]
  - [0.0001961355819781916, 0.0]
  - [6.539811262001437e-09, 0.0]
  arclength: 13.606210830593616
  newton_iterations: 4
- parameter: 8.860053674925418
  frequency_hz: 8.86005367493
  initial_state: [0.9211539118422687, -1.137797996627035, 65.16412209770374, -0.6941498784432444]
  metrics:
    stroke_amplitude_deg: 88.35413926833338
    mean_lift_N: 0.04323762938115828
    mean_lift_gf: 4.409011169069792
    mean_drag_N: 0.024069593002179042
    lift_to_drag: 1.7963589736329957
    lift_coefficient: 1.3385911184688275
    aero_power_W: 0.1564774652384361
    damping_power_W: 0.0016680787539106576
    input_power_W: 0.15814339062220706
    rotation_amplitude_deg: 68.17750898780683
    alpha_midstroke_deg: 24.807319131063338
    flip_phase_deg: -16.994026918172043
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.2878829469057575, 0.07871270070343078]
    - [0.2878829469057575, -0.07871270070343078]
    - [0.002595884643905996, 0.0]
    - [5.354428504889578e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.3616567415263143e-05}
  stable: true
  collocation_multipliers:
  - [0.2878829469057575, 0.07871270070343078]
  - [0.2878829469057575, -0.07871270070343078]
  - [0.002595884643905996, 0.0]
  - [5.354428504889578e-10, 0.0]
  arclength: 13.722273705170455
  newton_iterations: 7
- parameter: 8.866342831522601
  frequency_hz: 8.86634283152
  initial_state: [0.918440252891561, -1.1377303102991083, 65.37591517444666, -1.9335345211456347]
  metrics:
    stroke_amplitude_deg: 88.40482728458568
    mean_lift_N: 0.043346922403777986
    mean_lift_gf: 4.42015595578286
    mean_drag_N: 0.0241307290450119
    lift_to_drag: 1.7963370407467358
    lift_coefficient: 1.3385353325977674
    aero_power_W: 0.1571112035047946
    damping_power_W: 0.0016726063823754521
    input_power_W: 0.1587608940778961
    rotation_amplitude_deg: 68.18791809105505
    alpha_midstroke_deg: 24.79925848213531
    flip_phase_deg: -17.005662473570858
    flip_duration: 0.133
    floquet_multipliers:
    - [0.7843019176032884, 0.0]
    - [0.16131801983226352, 0.0]
    - [0.005268834574963191, 0.0]
    - [1.926002308457069e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014434164916403373}
  stable: true
  collocation_multipliers:
  - [0.7843019176032884, 0.0]
  - [0.16131801983226352, 0.0]
  - [0.005268834574963191, 0.0]
  - [1.926002308457069e-10, 0.0]
  arclength: 13.791911429916558
  newton_iterations: 5
- parameter: 8.879929304161921
  frequency_hz: 8.87992930416
  initial_state: [0.9139351363069187, -1.1376541661398505, 65.77368021759696, -2.838272207803005]
  metrics:
    stroke_amplitude_deg: 88.52793178557451
    mean_lift_N: 0.04358469061980934
    mean_lift_gf: 4.444401566264661
    mean_drag_N: 0.024238542304856944
    lift_to_drag: 1.7981564267202568
    lift_coefficient: 1.3380331884676284
    aero_power_W: 0.158306061210786
    damping_power_W: 0.0016781882789899207
    input_power_W: 0.15999501131168586
    rotation_amplitude_deg: 68.18877672512464
    alpha_midstroke_deg: 24.792920344035554
    flip_phase_deg: -17.01823800788443
    flip_duration: 0.133
    floquet_multipliers:
    - [0.1849389877137304, 0.1754122693080838]
    - [0.1849389877137304, -0.1754122693080838]
    - [0.009093597009208906, 0.0]
    - [2.119296459641935e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.726348416564438e-05}
  stable: true
  collocation_multipliers:
  - [0.1849389877137304, 0.1754122693080838]
  - [0.1849389877137304, -0.1754122693080838]
  - [0.009093597009208906, 0.0]
  - [2.119296459641935e-10, 0.0]
  arclength: 13.882440472086493
  newton_iterations: 6
- parameter: 8.889387335057679
  frequency_hz: 8.88938733506
  initial_state: [0.9102023790571954, -1.1375084273641407, 66.06956147841645, -3.771573135240525]
  metrics:
    stroke_amplitude_deg: 88.60671710409267
    mean_lift_N: 0.04375042191292218
    mean_lift_gf: 4.4613014549231576
    mean_drag_N: 0.024324865910805314
    lift_to_drag: 1.7985884104498955
    lift_coefficient: 1.3378821651872121
    aero_power_W: 0.1592115852153374
    damping_power_W: 0.0016836715181118883
    input_power_W: 0.1608941771698096
    rotation_amplitude_deg: 68.20415836684231
    alpha_midstroke_deg: 24.787918750694345
    flip_phase_deg: -17.02495980257799
    flip_duration: 0.133
    floquet_multipliers:
    - [0.14313137250750818, 0.1803123845180784]
    - [0.14313137250750818, -0.1803123845180784]
    - [0.000945971458315047, 0.0]
    - [2.4298595594043363e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.709774453441958e-06}
  stable: true
  collocation_multipliers:
  - [0.14313137250750818, 0.1803123845180784]
  - [0.14313137250750818, -0.1803123845180784]
  - [0.000945971458315047, 0.0]
  - [2.4298595594043363e-09, 0.0]
  arclength: 13.972969514256429
  newton_iterations: 4
- parameter: 8.902871653878117
  frequency_hz: 8.90287165388
  initial_state: [0.9052050404096298, -1.1372320180678563, 66.47284907002829, -4.898675986425668]
  metrics:
    stroke_amplitude_deg: 88.71774282706724
    mean_lift_N: 0.04398457351234032
    mean_lift_gf: 4.485178273145296
    mean_drag_N: 0.0244392197294825
    lift_to_drag: 1.7997535927580817
    lift_coefficient: 1.3376169506640028
    aero_power_W: 0.16043769181069484
    damping_power_W: 0.0016899759434874223
    input_power_W: 0.1621358352549688
    rotation_amplitude_deg: 68.2115985455573
    alpha_midstroke_deg: 24.817595002204357
    flip_phase_deg: -17.032618526030035
    flip_duration: 0.133
    floquet_multipliers:
    - [0.07742149637374982, 0.16069021158393826]
    - [0.07742149637374982, -0.16069021158393826]
    - [0.007097533393911968, 0.0]
    - [5.421689028262289e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.037443310232917e-05}
  stable: true
  collocation_multipliers:
  - [0.07742149637374982, 0.16069021158393826]
  - [0.07742149637374982, -0.16069021158393826]
  - [0.007097533393911968, 0.0]
  - [5.421689028262289e-10, 0.0]
  arclength: 14.090657269077344
  newton_iterations: 4
- parameter: 8.920094765532715
  frequency_hz: 8.92009476553
  initial_state: [0.8984099317603328, -1.1367863098790694, 66.99172793544449, -5.909381693410593]
  metrics:
    stroke_amplitude_deg: 88.85373655426973
    mean_lift_N: 0.044284112433632124
    mean_lift_gf: 4.515722742591214
    mean_drag_N: 0.024593548117276137
    lift_to_drag: 1.800639428782707
    lift_coefficient: 1.3374273114980635
    aero_power_W: 0.16204510192220964
    damping_power_W: 0.0016986127434914528
    input_power_W: 0.16374497788896497
    rotation_amplitude_deg: 68.22185539353217
    alpha_midstroke_deg: 24.835900041498533
    flip_phase_deg: -17.035120265357072
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.09840586677539603, 0.1610316111696608]
    - [0.09840586677539603, -0.1610316111696608]
    - [-3.0636196610319398e-06, 0.0]
    - [-1.0789735521209963e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.714577144074649e-06}
  stable: true
  collocation_multipliers:
  - [0.09840586677539603, 0.1610316111696608]
  - [0.09840586677539603, -0.1610316111696608]
  - [-3.0636196610319398e-06, 0.0]
  - [-1.0789735521209963e-06, 0.0]
  arclength: 14.243651350344534
  newton_iterations: 4
- parameter: 8.942624020996888
  frequency_hz: 8.942624021
  initial_state: [0.8892381750500157, -1.1360334551001174, 67.6576237881044, -6.37096088819342]
  metrics:
    stroke_amplitude_deg: 89.02464091394837
    mean_lift_N: 0.04467287480530274
    mean_lift_gf: 4.555365471930042
    mean_drag_N: 0.02479556128797139
    lift_to_drag: 1.8016480565404287
    lift_coefficient: 1.3372298653167314
    aero_power_W: 0.1641548218871181
    damping_power_W: 0.0017101706752973478
    input_power_W: 0.16585198880068833
    rotation_amplitude_deg: 68.24329476440109
    alpha_midstroke_deg: 24.81852768797255
    flip_phase_deg: -17.041851304370354
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.10563611867571386, 0.1687555075639265]
    - [0.10563611867571386, -0.1687555075639265]
    - [0.003742783343382757, 0.0]
    - [6.903214557578968e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.840582329558644e-05}
  stable: true
  collocation_multipliers:
  - [0.10563611867571386, 0.1687555075639265]
  - [0.10563611867571386, -0.1687555075639265]
  - [0.003742783343382757, 0.0]
  - [6.903214557578968e-10, 0.0]
  arclength: 14.44254365599188
  newton_iterations: 6
- parameter: 8.966191726029761
  frequency_hz: 8.96619172603
  initial_state: [0.8802056918424525, -1.1354233908271294, 68.31682051174842, -5.797472900251253]
  metrics:
    stroke_amplitude_deg: 89.20316677768106
    mean_lift_N: 0.045076142107633416
    mean_lift_gf: 4.5964872925650875
    mean_drag_N: 0.024991017280675973
    lift_to_drag: 1.8036937672996627
    lift_coefficient: 1.3368501318157955
    aero_power_W: 0.16626152956724122
    damping_power_W: 0.001719986763409102
    input_power_W: 0.16799363329824935
    rotation_amplitude_deg: 68.25537019245986
    alpha_midstroke_deg: 24.822045415724887
    flip_phase_deg: -17.048255987457225
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.11835933962900835, 0.16941737005255889]
    - [0.11835933962900835, -0.16941737005255889]
    - [0.0025531715070658823, 0.0]
    - [9.480327016783148e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.212754055693181e-05}
  stable: true
  collocation_multipliers:
  - [0.11835933962900835, 0.16941737005255889]
  - [0.11835933962900835, -0.16941737005255889]
  - [0.0025531715070658823, 0.0]
  - [9.480327016783148e-10, 0.0]
  arclength: 14.641435961639226
  newton_iterations: 5
- parameter: 8.994697103752815
  frequency_hz: 8.99469710375
  initial_state: [0.8683686465052582, -1.1347019045026845, 69.11095479519386, -3.5339649813407816]
  metrics:
    stroke_amplitude_deg: 89.41182718851576
    mean_lift_N: 0.045559315605740086
    mean_lift_gf: 4.645757277535151
    mean_drag_N: 0.025235309238920936
    lift_to_drag: 1.8053797230855018
    lift_coefficient: 1.336370057571668
    aero_power_W: 0.16890628493535262
    damping_power_W: 0.001734682107650851
    input_power_W: 0.17064634346914337
    rotation_amplitude_deg: 68.27938288730972
    alpha_midstroke_deg: 24.815908647690584
    flip_phase_deg: -17.076661041366048
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.03006535360976484, 0.09352144208434102]
    - [0.03006535360976484, -0.09352144208434102]
    - [0.012344416252695152, 0.0]
    - [8.469643686289715e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.1506248716495044e-05}
  stable: true
  collocation_multipliers:
  - [0.03006535360976484, 0.09352144208434102]
  - [0.03006535360976484, -0.09352144208434102]
  - [0.012344416252695152, 0.0]
  - [8.469643686289715e-10, 0.0]
  arclength: 14.899995958980778
  newton_iterations: 5
- parameter: 9.010187283433643
  frequency_hz: 9.01018728343
  initial_state: [0.8620713544208262, -1.1345150075747248, 69.53323706811547, -2.0446725566997874]
  metrics:
    stroke_amplitude_deg: 89.52580178431245
    mean_lift_N: 0.0458205175722209
    mean_lift_gf: 4.672392465543371
    mean_drag_N: 0.025362484994047363
    lift_to_drag: 1.806625714435123
    lift_coefficient: 1.3360062408826976
    aero_power_W: 0.17031454159804077
    damping_power_W: 0.0017420983223291589
    input_power_W: 0.17207413761576307
    rotation_amplitude_deg: 68.28920775560965
    alpha_midstroke_deg: 24.811060660076876
    flip_phase_deg: -17.095822099148194
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.02099322996941272, 0.09607802290641307]
    - [0.02099322996941272, -0.09607802290641307]
    - [0.003580047120564352, 0.0]
    - [2.8410437326287943e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010168695677098789}
  stable: true
  collocation_multipliers:
  - [0.02099322996941272, 0.09607802290641307]
  - [0.02099322996941272, -0.09607802290641307]
  - [0.003580047120564352, 0.0]
  - [2.8410437326287943e-09, 0.0]
  arclength: 14.984027958116782
  newton_iterations: 6
- parameter: 9.017814373352383
  frequency_hz: 9.01781437335
  initial_state: [0.8585948011011143, -1.1344394099050261, 69.74277369033081, -0.8277420257720411]
  metrics:
    stroke_amplitude_deg: 89.5780963405507
    mean_lift_N: 0.045947908679762936
    mean_lift_gf: 4.685382743318354
    mean_drag_N: 0.02543065902976279
    lift_to_drag: 1.8067918973703263
    lift_coefficient: 1.335894248340819
    aero_power_W: 0.17104794201103235
    damping_power_W: 0.0017467855813871971
    input_power_W: 0.17280066186018628
    rotation_amplitude_deg: 68.29504892812766
    alpha_midstroke_deg: 24.811195714455327
    flip_phase_deg: -17.108003408453392
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.0984749101223378, 0.16448655745946802]
    - [0.0984749101223378, -0.16448655745946802]
    - [0.0003471822592360143, 0.0]
    - [7.887936558805427e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.434169581787749e-05}
  stable: true
  collocation_multipliers:
  - [0.0984749101223378, 0.16448655745946802]
  - [0.0984749101223378, -0.16448655745946802]
  - [0.0003471822592360143, 0.0]
  - [7.887936558805427e-09, 0.0]
  arclength: 15.026043957684784
  newton_iterations: 5
- parameter: 9.02257212182161
  frequency_hz: 9.02257212182
  initial_state: [0.8562297889406368, -1.134428105719973, 69.8758084542914, 0.0931135905896002]
  metrics:
    stroke_amplitude_deg: 89.60857920562093
    mean_lift_N: 0.046026899423223196
    mean_lift_gf: 4.693437557496515
    mean_drag_N: 0.025475495947703167
    lift_to_drag: 1.806712596202584
    lift_coefficient: 1.3358705745965065
    aero_power_W: 0.17152923096817363
    damping_power_W: 0.001750320082998435
    input_power_W: 0.1732654293536184
    rotation_amplitude_deg: 68.29971717319371
    alpha_midstroke_deg: 24.780231324531417
    flip_phase_deg: -17.115980543480244
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.05698534871813535, 0.14671110315281163]
    - [0.05698534871813535, -0.14671110315281163]
    - [7.697445515004838e-06, 0.0]
    - [5.122749060198388e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.15032612468378e-05}
  stable: true
  collocation_multipliers:
  - [0.05698534871813535, 0.14671110315281163]
  - [0.05698534871813535, -0.14671110315281163]
  - [7.697445515004838e-06, 0.0]
  - [5.122749060198388e-07, 0.0]
  arclength: 15.080664757123188
  newton_iterations: 4
- parameter: 9.030531982422577
  frequency_hz: 9.03053198242
  initial_state: [0.8527761425192483, -1.1344745508060212, 70.09065626492966, 1.250374038933716]
  metrics:
    stroke_amplitude_deg: 89.66417333232252
    mean_lift_N: 0.046159695880065715
    mean_lift_gf: 4.7069790275033485
    mean_drag_N: 0.025542544147549594
    lift_to_drag: 1.807169074991851
    lift_coefficient: 1.3357062012040326
    aero_power_W: 0.17227049170131464
    damping_power_W: 0.00175470702201075
    input_power_W: 0.1740084628189833
    rotation_amplitude_deg: 68.30918867042202
    alpha_midstroke_deg: 24.77015103187188
    flip_phase_deg: -17.12831655116983
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.029759889213769018, 0.12178847607313413]
    - [0.029759889213769018, -0.12178847607313413]
    - [0.00019375835065536925, 0.0]
    - [3.1311464229093366e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.61786804559191e-05}
  stable: true
  collocation_multipliers:
  - [0.029759889213769018, 0.12178847607313413]
  - [0.029759889213769018, -0.12178847607313413]
  - [0.00019375835065536925, 0.0]
  - [3.1311464229093366e-08, 0.0]
  arclength: 15.151671796393112
  newton_iterations: 4
- parameter: 9.043247168341624
  frequency_hz: 9.04324716834
  initial_state: [0.8471955120904907, -1.1346642333069277, 70.4362254782655, 3.0033109112454546]
  metrics:
    stroke_amplitude_deg: 89.75198527967373
    mean_lift_N: 0.04637071879867991
    mean_lift_gf: 4.72849737664543
    mean_drag_N: 0.025650136967829227
    lift_to_drag: 1.8078156407834678
    lift_coefficient: 1.3354248992498647
    aero_power_W: 0.17345784866078634
    damping_power_W: 0.0017617256087557854
    input_power_W: 0.17519749195601578
    rotation_amplitude_deg: 68.31843836160863
    alpha_midstroke_deg: 24.761359775469767
    flip_phase_deg: -17.14837629992009
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.41542852191068835, 0.0]
    - [0.21162458755272454, 0.0]
    - [0.0002656036725142975, 0.0]
    - [4.137930243697713e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012604240665666652}
  stable: true
  collocation_multipliers:
  - [0.41542852191068835, 0.0]
  - [0.21162458755272454, 0.0]
  - [0.0002656036725142975, 0.0]
  - [4.137930243697713e-09, 0.0]
  arclength: 15.243980947444012
  newton_iterations: 5
- parameter: 9.057240636390244
  frequency_hz: 9.05724063639
  initial_state: [0.8413382389883716, -1.1349738531805627, 70.8128832570705, 4.58375328253429]
  metrics:
    stroke_amplitude_deg: 89.85119259073998
    mean_lift_N: 0.04660327821891752
    mean_lift_gf: 4.752211837775135
    mean_drag_N: 0.025761140411607902
    lift_to_drag: 1.8090533832857107
    lift_coefficient: 1.3350254166622317
    aero_power_W: 0.1747233535103505
    damping_power_W: 0.0017685294589700254
    input_power_W: 0.17648558757403365
    rotation_amplitude_deg: 68.3257103757844
    alpha_midstroke_deg: 24.80048920001559
    flip_phase_deg: -17.171634658833735
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.5075894275258115, 0.0]
    - [0.18459444518457171, 0.0]
    - [1.3302483056573141e-05, 0.0]
    - [7.639453349995351e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.5670874734975564e-05}
  stable: true
  collocation_multipliers:
  - [0.5075894275258115, 0.0]
  - [0.18459444518457171, 0.0]
  - [1.3302483056573141e-05, 0.0]
  - [7.639453349995351e-08, 0.0]
  arclength: 15.363982843810183
  newton_iterations: 5
- parameter: 9.064680822986457
  frequency_hz: 9.06468082299
  initial_state: [0.837766570008511, -1.1352984363765721, 71.01789673430056, 5.745753867710743]
  metrics:
    stroke_amplitude_deg: 89.89794010236254
    mean_lift_N: 0.04672489740535202
    mean_lift_gf: 4.764613543396778
    mean_drag_N: 0.0258272277407616
    lift_to_drag: 1.8091332865590082
    lift_coefficient: 1.3349236064519163
    aero_power_W: 0.17544383225219212
    damping_power_W: 0.0017733864785937806
    input_power_W: 0.17719298886020737
    rotation_amplitude_deg: 68.33302902317872
    alpha_midstroke_deg: 24.805909762966575
    flip_phase_deg: -17.18426868117841
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.23931040201806814, 0.11165145868054002]
    - [0.23931040201806814, -0.11165145868054002]
    - [6.277439460604807e-05, 0.0]
    - [2.117462109277662e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013674282901591112}
  stable: true
  collocation_multipliers:
  - [0.23931040201806814, 0.11165145868054002]
  - [0.23931040201806814, -0.11165145868054002]
  - [6.277439460604807e-05, 0.0]
  - [2.117462109277662e-08, 0.0]
  arclength: 15.441984076448193
  newton_iterations: 4
- parameter: 9.077524440427533
  frequency_hz: 9.07752444043
  initial_state: [0.8327743536106316, -1.135622300207465, 71.36186416843884, 6.516850329883462]
  metrics:
    stroke_amplitude_deg: 89.99322149149258
    mean_lift_N: 0.04693827825326127
    mean_lift_gf: 4.786372334411983
    mean_drag_N: 0.025921346793905845
    lift_to_drag: 1.8107962763839318
    lift_coefficient: 1.3343976714555048
    aero_power_W: 0.1765576011997815
    damping_power_W: 0.001778581899287391
    input_power_W: 0.17835075316559879
    rotation_amplitude_deg: 68.33884927414621
    alpha_midstroke_deg: 24.798758477151758
    flip_phase_deg: -17.208174829475944
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.2499710080085749, 0.09254631713343126]
    - [0.2499710080085749, -0.09254631713343126]
    - [0.00032950013197902313, 0.0]
    - [3.925124752037943e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.169332773358515e-05}
  stable: true
  collocation_multipliers:
  - [0.2499710080085749, 0.09254631713343126]
  - [0.2499710080085749, -0.09254631713343126]
  - [0.00032950013197902313, 0.0]
  - [3.925124752037943e-09, 0.0]
  arclength: 15.543385678877607
  newton_iterations: 6
- parameter: 9.08624853875352
  frequency_hz: 9.08624853875
  initial_state: [0.8283155841800401, -1.136225233337808, 71.61045947412151, 7.502799348503796]
  metrics:
    stroke_amplitude_deg: 90.04325005175005
    mean_lift_N: 0.04707920241902791
    mean_lift_gf: 4.800742600075246
    mean_drag_N: 0.02600103360139769
    lift_to_drag: 1.8106665735202605
    lift_coefficient: 1.3343511046098422
    aero_power_W: 0.1774213808889636
    damping_power_W: 0.00178483562900781
    input_power_W: 0.17918773470778032
    rotation_amplitude_deg: 68.34946033690962
    alpha_midstroke_deg: 24.788149333693703
    flip_phase_deg: -17.222367147498954
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.6259838271251074, 0.0]
    - [0.1631445058308061, 0.0]
    - [0.0009785713577517346, 0.0]
    - [8.705397873939552e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010314216104810578}
  stable: true
  collocation_multipliers:
  - [0.6259838271251074, 0.0]
  - [0.1631445058308061, 0.0]
  - [0.0009785713577517346, 0.0]
  - [8.705397873939552e-10, 0.0]
  arclength: 15.644787281307021
  newton_iterations: 4
- parameter: 9.100887017322387
  frequency_hz: 9.10088701732
  initial_state: [0.8216295369813736, -1.136997577204125, 72.02610962296076, 7.875696942928963]
  metrics:
    stroke_amplitude_deg: 90.13774461652389
    mean_lift_N: 0.04731769938928791
    mean_lift_gf: 4.825062522807269
    mean_drag_N: 0.026121603635088787
    lift_to_drag: 1.8114392994512292
    lift_coefficient: 1.3339985943292867
    aero_power_W: 0.17878319311108523
    damping_power_W: 0.0017931731934718261
    input_power_W: 0.18055056490237045
    rotation_amplitude_deg: 68.3626361433953
    alpha_midstroke_deg: 24.754936338384177
    flip_phase_deg: -17.248809743767517
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.4101527703321524, 0.0]
    - [0.20252558777329538, 0.0]
    - [0.0005599053366696929, 0.0]
    - [1.818961705464229e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001429040235933695}
  stable: true
  collocation_multipliers:
  - [0.4101527703321524, 0.0]
  - [0.20252558777329538, 0.0]
  - [0.0005599053366696929, 0.0]
  - [1.818961705464229e-09, 0.0]
  arclength: 15.77660936446526
  newton_iterations: 5
- parameter: 9.121114353330867
  frequency_hz: 9.12111435333
  initial_state: [0.8131540170339051, -1.137757365865624, 72.59341416228013, 7.382701469530389]
  metrics:
    stroke_amplitude_deg: 90.27780098568888
    mean_lift_N: 0.04764886924074678
    mean_lift_gf: 4.8588324494854795
    mean_drag_N: 0.026272570716411446
    lift_to_drag: 1.8136355880462964
    lift_coefficient: 1.3332372067909983
    aero_power_W: 0.1805726250077334
    damping_power_W: 0.0018025309845206045
    input_power_W: 0.1823911260285821
    rotation_amplitude_deg: 68.37317955330568
    alpha_midstroke_deg: 24.784196176305766
    flip_phase_deg: -17.289881277827664
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.4432943914768306, 0.0]
    - [0.18348269028330003, 0.0]
    - [0.005800971848800733, 0.0]
    - [1.7864709827164709e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.755928358914204e-05}
  stable: true
  collocation_multipliers:
  - [0.4432943914768306, 0.0]
  - [0.18348269028330003, 0.0]
  - [0.005800971848800733, 0.0]
  - [1.7864709827164709e-10, 0.0]
  arclength: 15.94797807257097
  newton_iterations: 6
- parameter: 9.13820936771545
  frequency_hz: 9.13820936772
  initial_state: [0.8045053131410643, -1.138699081849538, 73.11872424694515, 5.109505199071576]
  metrics:
    stroke_amplitude_deg: 90.37372213001315
    mean_lift_N: 0.04792162326944572
    mean_lift_gf: 4.886645620007415
    mean_drag_N: 0.026420742516072456
    lift_to_drag: 1.8137879069936695
    lift_coefficient: 1.3330226989725704
    aero_power_W: 0.18221593023684257
    damping_power_W: 0.0018137742274697407
    input_power_W: 0.1840038358812003
    rotation_amplitude_deg: 68.39085198372085
    alpha_midstroke_deg: 24.778855344783093
    flip_phase_deg: -17.318692939172948
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.07171396677689443, 0.15844092460152767]
    - [0.07171396677689443, -0.15844092460152767]
    - [1.2219273564250555e-05, 0.0]
    - [2.3018509758052793e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014058719476208264}
  stable: true
  collocation_multipliers:
  - [0.07171396677689443, 0.15844092460152767]
  - [0.07171396677689443, -0.15844092460152767]
  - [1.2219273564250555e-05, 0.0]
  - [2.3018509758052793e-07, 0.0]
  arclength: 16.11934678067668
  newton_iterations: 6
- parameter: 9.15830712121221
  frequency_hz: 9.15830712121
  initial_state: [0.7959887920182322, -1.1391102992205462, 73.69430095775058, 2.8125083977218295]
  metrics:
    stroke_amplitude_deg: 90.50844680845964
    mean_lift_N: 0.04824658615992175
    mean_lift_gf: 4.919782612810873
    mean_drag_N: 0.026566465196857087
    lift_to_drag: 1.816070967756354
    lift_coefficient: 1.332203373267809
    aero_power_W: 0.18397345017073066
    damping_power_W: 0.0018228552739772358
    input_power_W: 0.1858185848780179
    rotation_amplitude_deg: 68.40072021538771
    alpha_midstroke_deg: 24.750153682771995
    flip_phase_deg: -17.361488988252084
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.4308222457017481, 0.0]
    - [0.1917652426018002, 0.0]
    - [0.0011872592103798602, 0.0]
    - [8.119762864070303e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011989884286664194}
  stable: true
  collocation_multipliers:
  - [0.4308222457017481, 0.0]
  - [0.1917652426018002, 0.0]
  - [0.0011872592103798602, 0.0]
  - [8.119762864070303e-10, 0.0]
  arclength: 16.29071548878239
  newton_iterations: 5
- parameter: 9.180069705277832
  frequency_hz: 9.18006970528
  initial_state: [0.7848986218609987, -1.1391890849993007, 74.36954905896673, -2.246177728981714]
  metrics:
    stroke_amplitude_deg: 90.62409892884862
    mean_lift_N: 0.04858856223885116
    mean_lift_gf: 4.954654468024367
    mean_drag_N: 0.026749538073188063
    lift_to_drag: 1.8164262166288796
    lift_coefficient: 1.3318866284830522
    aero_power_W: 0.1860250209028626
    damping_power_W: 0.0018365447721388202
    input_power_W: 0.18784299732136317
    rotation_amplitude_deg: 68.41821087080884
    alpha_midstroke_deg: 24.758138277143004
    flip_phase_deg: -17.398143153216846
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.3704433231183162, 0.0]
    - [0.2006231906513209, 0.0]
    - [0.0068320858495312204, 0.0]
    - [1.4788827893938424e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.885039050184472e-05}
  stable: true
  collocation_multipliers:
  - [0.3704433231183162, 0.0]
  - [0.2006231906513209, 0.0]
  - [0.0068320858495312204, 0.0]
  - [1.4788827893938424e-10, 0.0]
  arclength: 16.513494809319813
  newton_iterations: 6
- parameter: 9.203964247832523
  frequency_hz: 9.20396424783
  initial_state: [0.7733192039118674, -1.1385404977588316, 75.07081482491768, -6.153876307753928]
  metrics:
    stroke_amplitude_deg: 90.75906676518906
    mean_lift_N: 0.04896458919608847
    mean_lift_gf: 4.9929985465055315
    mean_drag_N: 0.02693668588634774
    lift_to_drag: 1.8177659049328365
    lift_coefficient: 1.3312658673877005
    aero_power_W: 0.1882068886147577
    damping_power_W: 0.0018501468289279276
    input_power_W: 0.19003069136187778
    rotation_amplitude_deg: 68.44388466230193
    alpha_midstroke_deg: 24.79273491936188
    flip_phase_deg: -17.44402701782765
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.02638698219360599, 0.1418596876931436]
    - [0.02638698219360599, -0.1418596876931436]
    - [0.0017719240216511457, 0.0]
    - [2.2098199726205626e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001386306686517639}
  stable: true
  collocation_multipliers:
  - [0.02638698219360599, 0.1418596876931436]
  - [0.02638698219360599, -0.1418596876931436]
  - [0.0017719240216511457, 0.0]
  - [2.2098199726205626e-09, 0.0]
  arclength: 16.736274129857236
  newton_iterations: 7
- parameter: 9.222493654982799
  frequency_hz: 9.22249365498
  initial_state: [0.7647677188170333, -1.1378251520173306, 75.58394397698542, -7.795835945144132]
  metrics:
    stroke_amplitude_deg: 90.86780843594876
    mean_lift_N: 0.049255755707712116
    mean_lift_gf: 5.022689267763417
    mean_drag_N: 0.02707225661437592
    lift_to_drag: 1.8194181744552578
    lift_coefficient: 1.3306159346343962
    aero_power_W: 0.18983444478605174
    damping_power_W: 0.0018591078964517375
    input_power_W: 0.1916985798966512
    rotation_amplitude_deg: 68.45024924994586
    alpha_midstroke_deg: 24.780853564628337
    flip_phase_deg: -17.481993083505515
    flip_duration: 0.133
    floquet_multipliers:
    - [0.32857097238319555, 0.0]
    - [0.2167251351335695, 0.0]
    - [0.0038303777704027197, 0.0]
    - [2.717747648391593e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6224576887506252e-05}
  stable: true
  collocation_multipliers:
  - [0.32857097238319555, 0.0]
  - [0.2167251351335695, 0.0]
  - [0.0038303777704027197, 0.0]
  - [2.717747648391593e-10, 0.0]
  arclength: 16.86994172217969
  newton_iterations: 6
- parameter: 9.23624814582023
  frequency_hz: 9.23624814582
  initial_state: [0.7581833792882883, -1.1371584880092165, 75.95632373775224, -8.338456691354388]
  metrics:
    stroke_amplitude_deg: 90.94417699974619
    mean_lift_N: 0.049469767900384994
    mean_lift_gf: 5.044512438027766
    mean_drag_N: 0.027174750213117906
    lift_to_drag: 1.8204313751706445
    lift_coefficient: 1.330183219567188
    aero_power_W: 0.19105817434781036
    damping_power_W: 0.001866324038425155
    input_power_W: 0.1929392381166547
    rotation_amplitude_deg: 68.4595504674422
    alpha_midstroke_deg: 24.782198943826305
    flip_phase_deg: -17.509381634486424
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.22305135899867717, 0.10165771591029338]
    - [0.22305135899867717, -0.10165771591029338]
    - [0.0035142822987244107, 0.0]
    - [3.684780707688572e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.639571174356376e-05}
  stable: true
  collocation_multipliers:
  - [0.22305135899867717, 0.10165771591029338]
  - [0.22305135899867717, -0.10165771591029338]
  - [0.0035142822987244107, 0.0]
  - [3.684780707688572e-10, 0.0]
  arclength: 17.003609314502143
  newton_iterations: 5
- parameter: 9.252037749911548
  frequency_hz: 9.25203774991
  initial_state: [0.749776822801991, -1.136136017841282, 76.37505821131047, -7.746879111249944]
  metrics:
    stroke_amplitude_deg: 91.01709268543173
    mean_lift_N: 0.04970990764400834
    mean_lift_gf: 5.068999877023074
    mean_drag_N: 0.027303374558597687
    lift_to_drag: 1.8206506868710466
    lift_coefficient: 1.3299484797276855
    aero_power_W: 0.19251820355795643
    damping_power_W: 0.0018761019713798726
    input_power_W: 0.194382185746198
    rotation_amplitude_deg: 68.47183937844432
    alpha_midstroke_deg: 24.74875063389258
    flip_phase_deg: -17.535606858072057
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.24133722022777432, 0.0665708221064815]
    - [0.24133722022777432, -0.0665708221064815]
    - [0.008548699558896868, 0.0]
    - [1.453474551203635e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.235027706768355e-05}
  stable: true
  collocation_multipliers:
  - [0.24133722022777432, 0.0665708221064815]
  - [0.24133722022777432, -0.0665708221064815]
  - [0.008548699558896868, 0.0]
  - [1.453474551203635e-10, 0.0]
  arclength: 17.177377184521333
  newton_iterations: 5
- parameter: 9.275224006717368
  frequency_hz: 9.27522400672
  initial_state: [0.7380421455598327, -1.135123202416736, 76.95098130633653, -4.75681255575119]
  metrics:
    stroke_amplitude_deg: 91.13087953497008
    mean_lift_N: 0.05006310336535462
    mean_lift_gf: 5.105015817364198
    mean_drag_N: 0.027479633164542282
    lift_to_drag: 1.8218257523885872
    lift_coefficient: 1.329383857655512
    aero_power_W: 0.19459615676969355
    damping_power_W: 0.0018891613134945722
    input_power_W: 0.19646443119799611
    rotation_amplitude_deg: 68.49596472940127
    alpha_midstroke_deg: 24.789946428134453
    flip_phase_deg: -17.577756687975512
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.25711515839188287, 0.016060121673967972]
    - [0.25711515839188287, -0.016060121673967972]
    - [0.0041812114335970695, 0.0]
    - [2.677528002490432e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010631382517764392}
  stable: true
  collocation_multipliers:
  - [0.25711515839188287, 0.016060121673967972]
  - [0.25711515839188287, -0.016060121673967972]
  - [0.0041812114335970695, 0.0]
  - [2.677528002490432e-10, 0.0]
  arclength: 17.40327541554628
  newton_iterations: 5
- parameter: 9.289764157013423
  frequency_hz: 9.28976415701
  initial_state: [0.7307103220544571, -1.1348106132314788, 77.30230607134116, -2.2036516139098397]
  metrics:
    stroke_amplitude_deg: 91.2018238274812
    mean_lift_N: 0.05028335265264416
    mean_lift_gf: 5.1274749942787965
    mean_drag_N: 0.027587678018628947
    lift_to_drag: 1.8226743337619662
    lift_coefficient: 1.328985902639486
    aero_power_W: 0.19588265976247043
    damping_power_W: 0.0018970215331149838
    input_power_W: 0.19776256051124558
    rotation_amplitude_deg: 68.50715108706969
    alpha_midstroke_deg: 24.756571972902265
    flip_phase_deg: -17.60539625549485
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.24524763417436707, 0.05959420252967389]
    - [0.24524763417436707, -0.05959420252967389]
    - [0.003485142204029239, 0.0]
    - [3.418902484689275e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.657242450533186e-05}
  stable: true
  collocation_multipliers:
  - [0.24524763417436707, 0.05959420252967389]
  - [0.24524763417436707, -0.05959420252967389]
  - [0.003485142204029239, 0.0]
  - [3.418902484689275e-10, 0.0]
  arclength: 17.550109265712496
  newton_iterations: 4
- parameter: 9.308776436349296
  frequency_hz: 9.30877643635
  initial_state: [0.7210085926765466, -1.1348077483024268, 77.74923822234705, 1.8874101252371314]
  metrics:
    stroke_amplitude_deg: 91.28892612168426
    mean_lift_N: 0.05056810385406445
    mean_lift_gf: 5.156511535954118
    mean_drag_N: 0.02772729806911879
    lift_to_drag: 1.8237660131184779
    lift_coefficient: 1.328519224812038
    aero_power_W: 0.1975437956008956
    damping_power_W: 0.0019068510118237893
    input_power_W: 0.19944475905964354
    rotation_amplitude_deg: 68.51277825315826
    alpha_midstroke_deg: 24.741859515139822
    flip_phase_deg: -17.638443499415605
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.11970825816165734, 0.15273803503591954]
    - [0.11970825816165734, -0.15273803503591954]
    - [5.731069465096734e-05, 0.0]
    - [3.440925593797712e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.951971815962649e-05}
  stable: true
  collocation_multipliers:
  - [0.11970825816165734, 0.15273803503591954]
  - [0.11970825816165734, -0.15273803503591954]
  - [5.731069465096734e-05, 0.0]
  - [3.440925593797712e-08, 0.0]
  arclength: 17.740993270928577
  newton_iterations: 5
- parameter: 9.333088673115762
  frequency_hz: 9.33308867312
  initial_state: [0.707889114259417, -1.1357034866749167, 78.32852425260671, 7.197632424253285]
  metrics:
    stroke_amplitude_deg: 91.38719047255165
    mean_lift_N: 0.05092545677274437
    mean_lift_gf: 5.192951392447408
    mean_drag_N: 0.02791360235620107
    lift_to_drag: 1.8243957237368598
    lift_coefficient: 1.3280856011607742
    aero_power_W: 0.1997198546699717
    damping_power_W: 0.0019214086193375304
    input_power_W: 0.20160087587270992
    rotation_amplitude_deg: 68.53988594519001
    alpha_midstroke_deg: 24.774559220249543
    flip_phase_deg: -17.678636692581325
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.2009141034298858, 0.11822842219349997]
    - [0.2009141034298858, -0.11822842219349997]
    - [0.0008682826238389234, 0.0]
    - [1.5631104649135808e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0002003335373642188}
  stable: true
  collocation_multipliers:
  - [0.2009141034298858, 0.11822842219349997]
  - [0.2009141034298858, -0.11822842219349997]
  - [0.0008682826238389234, 0.0]
  - [1.5631104649135808e-09, 0.0]
  arclength: 17.989142477709482
  newton_iterations: 5
- parameter: 9.348672461921971
  frequency_hz: 9.34867246192
  initial_state: [0.6998906527668927, -1.1365497856822921, 78.71176208139293, 9.159332719387795]
  metrics:
    stroke_amplitude_deg: 91.45624056563771
    mean_lift_N: 0.051155228534165605
    mean_lift_gf: 5.2163815914879805
    mean_drag_N: 0.02802476430378243
    lift_to_drag: 1.8253580290508034
    lift_coefficient: 1.3276268336745374
    aero_power_W: 0.2010619462352407
    damping_power_W: 0.001929375396828926
    input_power_W: 0.20296481315507475
    rotation_amplitude_deg: 68.54332853164865
    alpha_midstroke_deg: 24.751101369898386
    flip_phase_deg: -17.70819208527335
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.07246979775869952, 0.1518010111695476]
    - [0.07246979775869952, -0.1518010111695476]
    - [1.3080376249765227e-05, 0.0]
    - [1.962349492594147e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001306062690513103}
  stable: true
  collocation_multipliers:
  - [0.07246979775869952, 0.1518010111695476]
  - [0.07246979775869952, -0.1518010111695476]
  - [1.3080376249765227e-05, 0.0]
  - [1.962349492594147e-07, 0.0]
  arclength: 18.15043946211707
  newton_iterations: 4
- parameter: 9.372660260462116
  frequency_hz: 9.37266026046
  initial_state: [0.6880534233139751, -1.1379867026493213, 79.31459781986146, 10.129861008767579]
  metrics:
    stroke_amplitude_deg: 91.56617004695298
    mean_lift_N: 0.0515093493473567
    mean_lift_gf: 5.2524918649443695
    mean_drag_N: 0.02818432946839798
    lift_to_drag: 1.827588249176273
    lift_coefficient: 1.3267918238631549
    aero_power_W: 0.20306323598835554
    damping_power_W: 0.0019402188733931797
    input_power_W: 0.20503122924224174
    rotation_amplitude_deg: 68.55537514099967
    alpha_midstroke_deg: 24.75725127553688
    flip_phase_deg: -17.754690095771704
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.11343885249633004, 0.151221826775639]
    - [0.11343885249633004, -0.151221826775639]
    - [9.258845239893964e-05, 0.0]
    - [2.134409794912336e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013546414658713437}
  stable: true
  collocation_multipliers:
  - [0.11343885249633004, 0.151221826775639]
  - [0.11343885249633004, -0.151221826775639]
  - [9.258845239893964e-05, 0.0]
  - [2.134409794912336e-08, 0.0]
  arclength: 18.360125541846934
  newton_iterations: 6
- parameter: 9.393556470791333
  frequency_hz: 9.39355647079
  initial_state: [0.6769286348282727, -1.1393730088742962, 79.87388291473259, 8.62722534489292]
  metrics:
    stroke_amplitude_deg: 91.64761894179455
    mean_lift_N: 0.05181050016253102
    mean_lift_gf: 5.283200701822847
    mean_drag_N: 0.028333341703883998
    lift_to_drag: 1.828605347862258
    lift_coefficient: 1.3262575904688427
    aero_power_W: 0.20485681581021198
    damping_power_W: 0.0019514785596432833
    input_power_W: 0.20683848770083307
    rotation_amplitude_deg: 68.57294079667292
    alpha_midstroke_deg: 24.761295146194254
    flip_phase_deg: -17.791936253319296
    flip_duration: 0.132
    floquet_multipliers:
    - [0.22119629088411996, 0.08149024593621583]
    - [0.22119629088411996, -0.08149024593621583]
    - [0.006893138392316902, 0.0]
    - [1.753367940103701e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00014597540000139028}
  stable: true
  collocation_multipliers:
  - [0.22119629088411996, 0.08149024593621583]
  - [0.22119629088411996, -0.08149024593621583]
  - [0.006893138392316902, 0.0]
  - [1.753367940103701e-10, 0.0]
  arclength: 18.569811621576797
  newton_iterations: 5
- parameter: 9.419414153785166
  frequency_hz: 9.41941415379
  initial_state: [0.6624737039911943, -1.1406213851067115, 80.60314510130227, 2.8113027968331368]
  metrics:
    stroke_amplitude_deg: 91.72978688246098
    mean_lift_N: 0.05217252632749336
    mean_lift_gf: 5.320117096816279
    mean_drag_N: 0.028521142232233183
    lift_to_drag: 1.8292579554731352
    lift_coefficient: 1.325824023993249
    aero_power_W: 0.20707700257422196
    damping_power_W: 0.0019660892066941044
    input_power_W: 0.20904878202504534
    rotation_amplitude_deg: 68.59415390310564
    alpha_midstroke_deg: 24.772075021835395
    flip_phase_deg: -17.83129209001011
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.18333865279902084, 0.12072017880968348]
    - [0.18333865279902084, -0.12072017880968348]
    - [0.004072377427972828, 0.0]
    - [3.5769192198183485e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.721969520300451e-05}
  stable: true
  collocation_multipliers:
  - [0.18333865279902084, 0.12072017880968348]
  - [0.18333865279902084, -0.12072017880968348]
  - [0.004072377427972828, 0.0]
  - [3.5769192198183485e-10, 0.0]
  arclength: 18.84240352522562
  newton_iterations: 6
- parameter: 9.44485127447831
  frequency_hz: 9.44485127448
  initial_state: [0.648178200399904, -1.140492134144309, 81.32064965371703, -4.404713715809181]
  metrics:
    stroke_amplitude_deg: 91.80654179406774
    mean_lift_N: 0.052524141132097274
    mean_lift_gf: 5.355971828514046
    mean_drag_N: 0.02870132554443784
    lift_to_drag: 1.8300249251824596
    lift_coefficient: 1.3253605105696054
    aero_power_W: 0.20923018300729446
    damping_power_W: 0.0019801972090224256
    input_power_W: 0.21119865498693868
    rotation_amplitude_deg: 68.61224980230705
    alpha_midstroke_deg: 24.76796022764782
    flip_phase_deg: -17.870657392554246
    flip_duration: 0.132
    floquet_multipliers:
    - [0.45817134160270384, 0.0]
    - [0.1602944896584497, 0.0]
    - [0.00677487163804564, 0.0]
    - [1.394131931354042e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.551753811559303e-05}
  stable: true
  collocation_multipliers:
  - [0.45817134160270384, 0.0]
  - [0.1602944896584497, 0.0]
  - [0.00677487163804564, 0.0]
  - [1.394131931354042e-10, 0.0]
  arclength: 19.114995428874444
  newton_iterations: 5
- parameter: 9.462295432837506
  frequency_hz: 9.46229543284
  initial_state: [0.6386331001391594, -1.1397437315610879, 81.78790849956323, -8.187981151574801]
  metrics:
    stroke_amplitude_deg: 91.86280868327022
    mean_lift_N: 0.05276513602446126
    mean_lift_gf: 5.380546468412889
    mean_drag_N: 0.028818142747026154
    lift_to_drag: 1.8309693475963602
    lift_coefficient: 1.3249124670951213
    aero_power_W: 0.21066170981121354
    damping_power_W: 0.00198870511519823
    input_power_W: 0.21265766278722106
    rotation_amplitude_deg: 68.61619787960579
    alpha_midstroke_deg: 24.728689868202316
    flip_phase_deg: -17.899861779598446
    flip_duration: 0.132
    floquet_multipliers:
    - [0.16215484177262363, 0.13076870956574968]
    - [0.16215484177262363, -0.13076870956574968]
    - [0.003909610335338664, 0.0]
    - [3.8324077337886843e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.408229317624865e-05}
  stable: true
  collocation_multipliers:
  - [0.16215484177262363, 0.13076870956574968]
  - [0.16215484177262363, -0.13076870956574968]
  - [0.003909610335338664, 0.0]
  - [3.8324077337886843e-10, 0.0]
  arclength: 19.29218016624618
  newton_iterations: 5
- parameter: 9.484331232100361
  frequency_hz: 9.4843312321
  initial_state: [0.6265814232494057, -1.138367315044952, 82.34292394819613, -10.777557434942532]
  metrics:
    stroke_amplitude_deg: 91.93226887197106
    mean_lift_N: 0.053067191988456996
    mean_lift_gf: 5.411347604784202
    mean_drag_N: 0.0289630976986955
    lift_to_drag: 1.8322346780899457
    lift_coefficient: 1.3243088948450463
    aero_power_W: 0.21246096547220356
    damping_power_W: 0.001999749709628203
    input_power_W: 0.21448502561814925
    rotation_amplitude_deg: 68.63188909169337
    alpha_midstroke_deg: 24.74487668066153
    flip_phase_deg: -17.938387375392917
    flip_duration: 0.132
    floquet_multipliers:
    - [0.505636822609838, 0.0]
    - [0.15494985202235131, 0.0]
    - [0.0035517455431598854, 0.0]
    - [2.4421018524114525e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011334328001420254}
  stable: true
  collocation_multipliers:
  - [0.505636822609838, 0.0]
  - [0.15494985202235131, 0.0]
  - [0.0035517455431598854, 0.0]
  - [2.4421018524114525e-10, 0.0]
  arclength: 19.522520324829436
  newton_iterations: 4
- parameter: 9.497622926156792
  frequency_hz: 9.49762292616
  initial_state: [0.6187083743496747, -1.137193633272515, 82.65641317223054, -10.901989437945746]
  metrics:
    stroke_amplitude_deg: 91.96083134468883
    mean_lift_N: 0.05324199088150527
    mean_lift_gf: 5.429172131309394
    mean_drag_N: 0.029056808503408044
    lift_to_drag: 1.8323413211488992
    lift_coefficient: 1.3241318557902793
    aero_power_W: 0.21356261542745633
    damping_power_W: 0.002007263227500489
    input_power_W: 0.21557825226208258
    rotation_amplitude_deg: 68.63994007156498
    alpha_midstroke_deg: 24.738017804082833
    flip_phase_deg: -17.956986978379973
    flip_duration: 0.132
    floquet_multipliers:
    - [0.6503705716904877, 0.0]
    - [0.13511478952156208, 0.0]
    - [0.020770672746250506, 0.0]
    - [3.753798740856898e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.884254110927395e-05}
  stable: true
  collocation_multipliers:
  - [0.6503705716904877, 0.0]
  - [0.13511478952156208, 0.0]
  - [0.020770672746250506, 0.0]
  - [3.753798740856898e-11, 0.0]
  arclength: 19.672241427908553
  newton_iterations: 10
- parameter: 9.504901937461733
  frequency_hz: 9.50490193746
  initial_state: [0.613875185615038, -1.1363413575264243, 82.81294293626875, -9.929972672823808]
  metrics:
    stroke_amplitude_deg: 91.96473536213072
    mean_lift_N: 0.05333211364735095
    mean_lift_gf: 5.43836209585852
    mean_drag_N: 0.029113678890472946
    lift_to_drag: 1.8318575899661775
    lift_coefficient: 1.3242300381287646
    aero_power_W: 0.2141871960484042
    damping_power_W: 0.0020123224067711267
    input_power_W: 0.21617011548869608
    rotation_amplitude_deg: 68.65011934383531
    alpha_midstroke_deg: 24.727621429875498
    flip_phase_deg: -17.962254362155765
    flip_duration: 0.132
    floquet_multipliers:
    - [0.19853687162562433, 0.10512765903117703]
    - [0.19853687162562433, -0.10512765903117703]
    - [0.00186929758321341, 0.0]
    - [7.260724935206642e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001360177211025191}
  stable: true
  collocation_multipliers:
  - [0.19853687162562433, 0.10512765903117703]
  - [0.19853687162562433, -0.10512765903117703]
  - [0.00186929758321341, 0.0]
  - [7.260724935206642e-10, 0.0]
  arclength: 19.762074089756023
  newton_iterations: 6
- parameter: 9.513665749076726
  frequency_hz: 9.51366574908
  initial_state: [0.6092993823349577, -1.1358917133063169, 83.00388820518427, -8.913455084145133]
  metrics:
    stroke_amplitude_deg: 91.99504194610154
    mean_lift_N: 0.05345261891197594
    mean_lift_gf: 5.450650213067249
    mean_drag_N: 0.029166924802997297
    lift_to_drag: 1.8326450002189794
    lift_coefficient: 1.323905352664071
    aero_power_W: 0.2148733070382593
    damping_power_W: 0.002016079918779638
    input_power_W: 0.21688357503480046
    rotation_amplitude_deg: 68.65633056531921
    alpha_midstroke_deg: 24.77169457067875
    flip_phase_deg: -17.97879664382078
    flip_duration: 0.132
    floquet_multipliers:
    - [0.06217453789383909, 0.1403993060560072]
    - [0.06217453789383909, -0.1403993060560072]
    - [0.0008545530771112806, 0.0]
    - [3.3743201490905083e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.6797429162352148e-05}
  stable: true
  collocation_multipliers:
  - [0.06217453789383909, 0.1403993060560072]
  - [0.06217453789383909, -0.1403993060560072]
  - [0.0008545530771112806, 0.0]
  - [3.3743201490905083e-09, 0.0]
  arclength: 19.851906751603494
  newton_iterations: 3
- parameter: 9.52581010880713
  frequency_hz: 9.52581010881
  initial_state: [0.6020529781980193, -1.1351557088521602, 83.25023416018415, -6.0796474498070205]
  metrics:
    stroke_amplitude_deg: 92.01779933688584
    mean_lift_N: 0.05360931088794778
    mean_lift_gf: 5.466628347901453
    mean_drag_N: 0.02925050666085999
    lift_to_drag: 1.8327652067539133
    lift_coefficient: 1.3237478594931738
    aero_power_W: 0.21586408655414718
    damping_power_W: 0.002022951605554514
    input_power_W: 0.21786523716203837
    rotation_amplitude_deg: 68.66610057827563
    alpha_midstroke_deg: 24.74588379458704
    flip_phase_deg: -17.995507384679406
    flip_duration: 0.132
    floquet_multipliers:
    - [0.07254783866105943, 0.1415441096988248]
    - [0.07254783866105943, -0.1415441096988248]
    - [0.00027467512084414605, 0.0]
    - [9.734645992802442e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010006643532171397}
  stable: true
  collocation_multipliers:
  - [0.07254783866105943, 0.1415441096988248]
  - [0.07254783866105943, -0.1415441096988248]
  - [0.00027467512084414605, 0.0]
  - [9.734645992802442e-09, 0.0]
  arclength: 19.968689212005206
  newton_iterations: 5
- parameter: 9.541759708500715
  frequency_hz: 9.5417597085
  initial_state: [0.5930712104597708, -1.1347204135589333, 83.56720341796967, -2.0127719624129656]
  metrics:
    stroke_amplitude_deg: 92.05629714284244
    mean_lift_N: 0.05381779177798751
    mean_lift_gf: 5.487887482268411
    mean_drag_N: 0.029350302991748997
    lift_to_drag: 1.833636667843492
    lift_coefficient: 1.3233492953379495
    aero_power_W: 0.2171150870428099
    damping_power_W: 0.0020304538234730616
    input_power_W: 0.2191419527987603
    rotation_amplitude_deg: 68.66936587304443
    alpha_midstroke_deg: 24.749492369481068
    flip_phase_deg: -18.02085422679481
    flip_duration: 0.132
    floquet_multipliers:
    - [0.2317104676117388, 0.04752210473768427]
    - [0.2317104676117388, -0.04752210473768427]
    - [0.005556942275819822, 0.0]
    - [2.2118380340466845e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.6373257045648412e-05}
  stable: true
  collocation_multipliers:
  - [0.2317104676117388, 0.04752210473768427]
  - [0.2317104676117388, -0.04752210473768427]
  - [0.005556942275819822, 0.0]
  - [2.2118380340466845e-10, 0.0]
  arclength: 20.12050641052743
  newton_iterations: 5
- parameter: 9.560359362882743
  frequency_hz: 9.56035936288
  initial_state: [0.5825916822888141, -1.1348092003512449, 83.9342599809507, 3.0381516228173133]
  metrics:
    stroke_amplitude_deg: 92.10044004311148
    mean_lift_N: 0.05406018041431501
    mean_lift_gf: 5.512604244498887
    mean_drag_N: 0.02946637525752429
    lift_to_drag: 1.834639650851207
    lift_coefficient: 1.322873196538216
    aero_power_W: 0.2185651115410988
    damping_power_W: 0.0020393572108882135
    input_power_W: 0.22062159950850407
    rotation_amplitude_deg: 68.67796025048838
    alpha_midstroke_deg: 24.72613357625099
    flip_phase_deg: -18.051269861760836
    flip_duration: 0.132
    floquet_multipliers:
    - [0.20508346023639068, 0.08967761980832846]
    - [0.20508346023639068, -0.08967761980832846]
    - [0.006235851545548622, 0.0]
    - [2.1949723328642774e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.764768524574564e-05}
  stable: true
  collocation_multipliers:
  - [0.20508346023639068, 0.08967761980832846]
  - [0.20508346023639068, -0.08967761980832846]
  - [0.006235851545548622, 0.0]
  - [2.1949723328642774e-10, 0.0]
  arclength: 20.31786876860632
  newton_iterations: 4
- parameter: 9.583797569590146
  frequency_hz: 9.58379756959
  initial_state: [0.5688296860781211, -1.1359651645360505, 84.39535607337993, 9.583808642920703]
  metrics:
    stroke_amplitude_deg: 92.14141920682714
    mean_lift_N: 0.054355511344431104
    mean_lift_gf: 5.54271961826221
    mean_drag_N: 0.029616580846407427
    lift_to_drag: 1.8353067704310837
    lift_coefficient: 1.3224251456333818
    aero_power_W: 0.22039760507559664
    damping_power_W: 0.0020515708450535063
    input_power_W: 0.22246007633679063
    rotation_amplitude_deg: 68.69951570151663
    alpha_midstroke_deg: 24.747404804612845
    flip_phase_deg: -18.08557198108704
    flip_duration: 0.132
    floquet_multipliers:
    - [0.4323940764895914, 0.0]
    - [0.15637212207087867, 0.0]
    - [0.010229285023248498, 0.0]
    - [9.889693739380634e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.899942641386324e-05}
  stable: true
  collocation_multipliers:
  - [0.4323940764895914, 0.0]
  - [0.15637212207087867, 0.0]
  - [0.010229285023248498, 0.0]
  - [9.889693739380634e-11, 0.0]
  arclength: 20.57443983410888
  newton_iterations: 5
- parameter: 9.615438589275959
  frequency_hz: 9.61543858928
  initial_state: [0.5491086173080778, -1.1393143010700346, 85.08293902624986, 13.130057788343397]
  metrics:
    stroke_amplitude_deg: 92.16742984464483
    mean_lift_N: 0.05473431155376058
    mean_lift_gf: 5.5813464897554805
    mean_drag_N: 0.029825082529819087
    lift_to_drag: 1.8351772035848442
    lift_coefficient: 1.322144978704109
    aero_power_W: 0.2228602036295201
    damping_power_W: 0.0020694058903645085
    input_power_W: 0.22488858404711143
    rotation_amplitude_deg: 68.72053450125453
    alpha_midstroke_deg: 24.736237568807034
    flip_phase_deg: -18.124125953633058
    flip_duration: 0.132
    floquet_multipliers:
    - [0.18695391218765925, 0.10695254855189447]
    - [0.18695391218765925, -0.10695254855189447]
    - [0.0017207879758971895, 0.0]
    - [8.258863191422605e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018242576850675208}
  stable: true
  collocation_multipliers:
  - [0.18695391218765925, 0.10695254855189447]
  - [0.18695391218765925, -0.10695254855189447]
  - [0.0017207879758971895, 0.0]
  - [8.258863191422605e-10, 0.0]
  arclength: 20.907982219262205
  newton_iterations: 7
- parameter: 9.633979792744181
  frequency_hz: 9.63397979274
  initial_state: [0.5385381486428313, -1.140898046968659, 85.5290545734279, 10.718059008890261]
  metrics:
    stroke_amplitude_deg: 92.19923071719823
    mean_lift_N: 0.054963390203506296
    mean_lift_gf: 5.60470601107476
    mean_drag_N: 0.02993230019783292
    lift_to_drag: 1.8362568142185616
    lift_coefficient: 1.3216608537293348
    aero_power_W: 0.22422432022246747
    damping_power_W: 0.0020774814314598626
    input_power_W: 0.22629241936264985
    rotation_amplitude_deg: 68.72824756578181
    alpha_midstroke_deg: 24.717189103634194
    flip_phase_deg: -18.151875954810798
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.37785673401966635, 0.0]
    - [0.16951017605586796, 0.0]
    - [0.0036618506461116463, 0.0]
    - [2.5123473985143815e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.146091726759698e-05}
  stable: true
  collocation_multipliers:
  - [0.37785673401966635, 0.0]
  - [0.16951017605586796, 0.0]
  - [0.0036618506461116463, 0.0]
  - [2.5123473985143815e-10, 0.0]
  arclength: 21.1081076503542
  newton_iterations: 4
- parameter: 9.658077710155059
  frequency_hz: 9.65807771016
  initial_state: [0.5241139667505529, -1.1422584094771062, 86.14513307507278, 3.6358353810362773]
  metrics:
    stroke_amplitude_deg: 92.22520767614671
    mean_lift_N: 0.05525002195379268
    mean_lift_gf: 5.633934315366886
    mean_drag_N: 0.03007556426390395
    lift_to_drag: 1.837040245329747
    lift_coefficient: 1.321187181572623
    aero_power_W: 0.22600142498371417
    damping_power_W: 0.002089180567406668
    input_power_W: 0.22809081304262954
    rotation_amplitude_deg: 68.74015578345998
    alpha_midstroke_deg: 24.75022470012065
    flip_phase_deg: -18.185919064808644
    flip_duration: 0.132
    floquet_multipliers:
    - [0.34523890172222493, 0.0]
    - [0.1757957145615519, 0.0]
    - [0.003601762432873152, 0.0]
    - [3.166440593453159e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.096881454113919e-07}
  stable: true
  collocation_multipliers:
  - [0.34523890172222493, 0.0]
  - [0.1757957145615519, 0.0]
  - [0.003601762432873152, 0.0]
  - [3.166440593453159e-10, 0.0]
  arclength: 21.368270710773793
  newton_iterations: 5
- parameter: 9.672636831083638
  frequency_hz: 9.67263683108
  initial_state: [0.515126987136747, -1.1423692568881543, 86.52314291927576, -1.8733906216981555]
  metrics:
    stroke_amplitude_deg: 92.23460350796333
    mean_lift_N: 0.0554183649761531
    mean_lift_gf: 5.65110052629115
    mean_drag_N: 0.03016272019471096
    lift_to_drag: 1.8373132336343698
    lift_coefficient: 1.3209571964063298
    aero_power_W: 0.2270748308019387
    damping_power_W: 0.0020968564295494123
    input_power_W: 0.22916261349657807
    rotation_amplitude_deg: 68.75264846036917
    alpha_midstroke_deg: 24.757233559797367
    flip_phase_deg: -18.2062605846198
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.14856609482421734, 0.1265983717435837]
    - [0.14856609482421734, -0.1265983717435837]
    - [0.001758324681508623, 0.0]
    - [9.613124025429091e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.959517990993671e-05}
  stable: true
  collocation_multipliers:
  - [0.14856609482421734, 0.1265983717435837]
  - [0.14856609482421734, -0.1265983717435837]
  - [0.001758324681508623, 0.0]
  - [9.613124025429091e-10, 0.0]
  arclength: 21.53737670004653
  newton_iterations: 5
- parameter: 9.692423124338493
  frequency_hz: 9.69242312434
  initial_state: [0.5031976908992206, -1.1415606090075003, 87.01726074445773, -8.967632490450834]
  metrics:
    stroke_amplitude_deg: 92.24906730657445
    mean_lift_N: 0.05564677625739426
    mean_lift_gf: 5.674391994962017
    mean_drag_N: 0.030275205757167956
    lift_to_drag: 1.838031315252724
    lift_coefficient: 1.320577468099936
    aero_power_W: 0.22848726126557228
    damping_power_W: 0.0021061078707707323
    input_power_W: 0.23059647156439167
    rotation_amplitude_deg: 68.76214395665174
    alpha_midstroke_deg: 24.728724481639645
    flip_phase_deg: -18.232678159951586
    flip_duration: 0.132
    floquet_multipliers:
    - [0.17823138945333658, 0.10801342519577294]
    - [0.17823138945333658, -0.10801342519577294]
    - [0.002147804578000276, 0.0]
    - [7.226765108097163e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3453926799515428e-05}
  stable: true
  collocation_multipliers:
  - [0.17823138945333658, 0.10801342519577294]
  - [0.17823138945333658, -0.10801342519577294]
  - [0.002147804578000276, 0.0]
  - [7.226765108097163e-10, 0.0]
  arclength: 21.757214486101088
  newton_iterations: 5
- parameter: 9.717703422988137
  frequency_hz: 9.71770342299
  initial_state: [0.4874845201147374, -1.139243513150039, 87.59016901775293, -14.448240895487924]
  metrics:
    stroke_amplitude_deg: 92.25734448587855
    mean_lift_N: 0.055928568812962084
    mean_lift_gf: 5.703126838722916
    mean_drag_N: 0.030421246448826857
    lift_to_drag: 1.8384706526421397
    lift_coefficient: 1.3201312033805845
    aero_power_W: 0.23027960105968395
    damping_power_W: 0.002118573966709907
    input_power_W: 0.23240144751615666
    rotation_amplitude_deg: 68.77459742088055
    alpha_midstroke_deg: 24.736659698801777
    flip_phase_deg: -18.266992338923988
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.16374846632883344, 0.11650913629393327]
    - [0.16374846632883344, -0.11650913629393327]
    - [0.0004021192505527837, 0.0]
    - [4.199092517130816e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4081193545789468e-05}
  stable: true
  collocation_multipliers:
  - [0.16374846632883344, 0.11650913629393327]
  - [0.16374846632883344, -0.11650913629393327]
  - [0.0004021192505527837, 0.0]
  - [4.199092517130816e-09, 0.0]
  arclength: 22.04300360797201
  newton_iterations: 5
- parameter: 9.733473269762918
  frequency_hz: 9.73347326976
  initial_state: [0.4774796310172911, -1.1373389741215605, 87.89492497485858, -14.526213389212728]
  metrics:
    stroke_amplitude_deg: 92.25438397222078
    mean_lift_N: 0.05609876409959051
    mean_lift_gf: 5.7204819280376595
    mean_drag_N: 0.0305113726851512
    lift_to_drag: 1.8386181663629897
    lift_coefficient: 1.3199459784702035
    aero_power_W: 0.2313799487729658
    damping_power_W: 0.0021266282169784163
    input_power_W: 0.23349845584524542
    rotation_amplitude_deg: 68.78563369512958
    alpha_midstroke_deg: 24.72586139279149
    flip_phase_deg: -18.285977006967045
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.39757013907733396, 0.0]
    - [0.15941423111985734, 0.0]
    - [0.0033614668705183376, 0.0]
    - [3.2901590799855885e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.478029295482928e-05}
  stable: true
  collocation_multipliers:
  - [0.39757013907733396, 0.0]
  - [0.15941423111985734, 0.0]
  - [0.0033614668705183376, 0.0]
  - [3.2901590799855885e-10, 0.0]
  arclength: 22.22876653718811
  newton_iterations: 4
- parameter: 9.755252351249796
  frequency_hz: 9.75525235125
  initial_state: [0.4640161472387786, -1.1352578625105327, 88.25997262805518, -10.18871611620619]
  metrics:
    stroke_amplitude_deg: 92.25583318262709
    mean_lift_N: 0.05633449122191846
    mean_lift_gf: 5.744519404885303
    mean_drag_N: 0.030629168499177118
    lift_to_drag: 1.8392432436888368
    lift_coefficient: 1.319539089451821
    aero_power_W: 0.23285707831913918
    damping_power_W: 0.002136639795190799
    input_power_W: 0.23499980566791573
    rotation_amplitude_deg: 68.7939205236717
    alpha_midstroke_deg: 24.734420735093906
    flip_phase_deg: -18.314850222692744
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.18875206145214346, 0.0949861166537452]
    - [0.18875206145214346, -0.0949861166537452]
    - [0.003055007003942052, 0.0]
    - [5.141437949453044e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.590450476520694e-05}
  stable: true
  collocation_multipliers:
  - [0.18875206145214346, 0.0949861166537452]
  - [0.18875206145214346, -0.0949861166537452]
  - [0.003055007003942052, 0.0]
  - [5.141437949453044e-10, 0.0]
  arclength: 22.470258345169043
  newton_iterations: 4
- parameter: 9.78299111910541
  frequency_hz: 9.78299111911
  initial_state: [0.44622253685980595, -1.1341322856401006, 88.6571199384693, 0.5564581355163917]
  metrics:
    stroke_amplitude_deg: 92.23940385999208
    mean_lift_N: 0.05661955068974636
    mean_lift_gf: 5.773587380986
    mean_drag_N: 0.030780863054958668
    lift_to_drag: 1.839439998438419
    lift_coefficient: 1.3191758627423682
    aero_power_W: 0.23471599051564687
    damping_power_W: 0.0021504536906592426
    input_power_W: 0.2368593379658243
    rotation_amplitude_deg: 68.80758233135901
    alpha_midstroke_deg: 24.758143203030578
    flip_phase_deg: -18.34882095692992
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.09240446942090721, 0.1313903693970611]
    - [0.09240446942090721, -0.1313903693970611]
    - [0.00011970627243298936, 0.0]
    - [2.171047820916954e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.0001943528302536e-05}
  stable: true
  collocation_multipliers:
  - [0.09240446942090721, 0.1313903693970611]
  - [0.09240446942090721, -0.1313903693970611]
  - [0.00011970627243298936, 0.0]
  - [2.171047820916954e-08, 0.0]
  arclength: 22.784197695544254
  newton_iterations: 6
- parameter: 9.798389262910117
  frequency_hz: 9.79838926291
  initial_state: [0.43679373982849373, -1.1344977885528456, 88.89053087174193, 6.042244738624084]
  metrics:
    stroke_amplitude_deg: 92.23974147839904
    mean_lift_N: 0.05678220351955454
    mean_lift_gf: 5.790173353750214
    mean_drag_N: 0.030859000173212085
    lift_to_drag: 1.8400532486741334
    lift_coefficient: 1.318801041348701
    aero_power_W: 0.23572124799686622
    damping_power_W: 0.0021572815979037556
    input_power_W: 0.23789079001621838
    rotation_amplitude_deg: 68.81737092572877
    alpha_midstroke_deg: 24.75529788168466
    flip_phase_deg: -18.371721901730865
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.5761575455331829, 0.0]
    - [0.1351926757960257, 0.0]
    - [0.006403798650531899, 0.0]
    - [1.4554824436062655e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.153802485402567e-05}
  stable: true
  collocation_multipliers:
  - [0.5761575455331829, 0.0]
  - [0.1351926757960257, 0.0]
  - [0.006403798650531899, 0.0]
  - [1.4554824436062655e-10, 0.0]
  arclength: 22.941167370731858
  newton_iterations: 5
- parameter: 9.81573540694745
  frequency_hz: 9.81573540695
  initial_state: [0.4252624129427925, -1.1360556509465154, 89.12993171844347, 13.531595341038967]
  metrics:
    stroke_amplitude_deg: 92.21410709334444
    mean_lift_N: 0.05694684138582537
    mean_lift_gf: 5.80696174390086
    mean_drag_N: 0.03095250072627402
    lift_to_drag: 1.8398139100110273
    lift_coefficient: 1.318687212818196
    aero_power_W: 0.23684299322110425
    damping_power_W: 0.0021663385046230815
    input_power_W: 0.23899620327806492
    rotation_amplitude_deg: 68.82724915352603
    alpha_midstroke_deg: 24.744872457759847
    flip_phase_deg: -18.390399328899687
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.4083233445429682, 0.0]
    - [0.1529106693895566, 0.0]
    - [0.005292812460427382, 0.0]
    - [2.2288926874296275e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.493161599363146e-05}
  stable: true
  collocation_multipliers:
  - [0.4083233445429682, 0.0]
  - [0.1529106693895566, 0.0]
  - [0.005292812460427382, 0.0]
  - [2.2288926874296275e-10, 0.0]
  arclength: 23.145227948475746
  newton_iterations: 5
- parameter: 9.83940003819009
  frequency_hz: 9.83940003819
  initial_state: [0.41003448746140225, -1.1391895171205584, 89.53400370037275, 17.86571446679613]
  metrics:
    stroke_amplitude_deg: 92.18854308463727
    mean_lift_N: 0.05717509615075587
    mean_lift_gf: 5.83023725234977
    mean_drag_N: 0.031072074638321553
    lift_to_drag: 1.8400797763352805
    lift_coefficient: 1.318342751570101
    aero_power_W: 0.23833235088049565
    damping_power_W: 0.0021776593531998463
    input_power_W: 0.24049349182568824
    rotation_amplitude_deg: 68.83934703313722
    alpha_midstroke_deg: 24.75520927560856
    flip_phase_deg: -18.419997351329375
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.2048586647409134, 0.0709745682180409]
    - [0.2048586647409134, -0.0709745682180409]
    - [0.0015132636234984182, 0.0]
    - [1.0546968251260548e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.868546787628784e-05}
  stable: true
  collocation_multipliers:
  - [0.2048586647409134, 0.0709745682180409]
  - [0.2048586647409134, -0.0709745682180409]
  - [0.0015132636234984182, 0.0]
  - [1.0546968251260548e-09, 0.0]
  arclength: 23.4105066995428
  newton_iterations: 5
- parameter: 9.855086487921842
  frequency_hz: 9.85508648792
  initial_state: [0.4006598965488017, -1.1408948897207405, 89.84782355030313, 17.07249748038046]
  metrics:
    stroke_amplitude_deg: 92.18836433754464
    mean_lift_N: 0.05733627553837468
    mean_lift_gf: 5.846672975825045
    mean_drag_N: 0.031143510164002908
    lift_to_drag: 1.8410344638879712
    lift_coefficient: 1.3178590116538635
    aero_power_W: 0.23928807074888853
    damping_power_W: 0.002183619096572152
    input_power_W: 0.24149962595102198
    rotation_amplitude_deg: 68.84206184958533
    alpha_midstroke_deg: 24.73695169187221
    flip_phase_deg: -18.44454052914271
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.31777387221145914, 0.0]
    - [0.1740252611149258, 0.0]
    - [0.0026536765344187274, 0.0]
    - [4.867667034329306e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011567763490849611}
  stable: true
  collocation_multipliers:
  - [0.31777387221145914, 0.0]
  - [0.1740252611149258, 0.0]
  - [0.0026536765344187274, 0.0]
  - [4.867667034329306e-10, 0.0]
  arclength: 23.582937887736385
  newton_iterations: 4
- parameter: 9.87276447682643
  frequency_hz: 9.87276447683
  initial_state: [0.3885551526477386, -1.1433288345094295, 90.24274469921164, 11.050512163803125]
  metrics:
    stroke_amplitude_deg: 92.14713727373748
    mean_lift_N: 0.0574877705914466
    mean_lift_gf: 5.862121172005384
    mean_drag_N: 0.0312334921862013
    lift_to_drag: 1.840580945887448
    lift_coefficient: 1.3177917654878686
    aero_power_W: 0.24036238277941155
    damping_power_W: 0.0021930831543801477
    input_power_W: 0.2425483641669005
    rotation_amplitude_deg: 68.85427442102923
    alpha_midstroke_deg: 24.751671163889952
    flip_phase_deg: -18.463514277219968
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.2112751477380148, 0.0575330324367783]
    - [0.2112751477380148, -0.0575330324367783]
    - [0.0011819253677353937, 0.0]
    - [1.3575831600817389e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.9279797105948876e-05}
  stable: true
  collocation_multipliers:
  - [0.2112751477380148, 0.0575330324367783]
  - [0.2112751477380148, -0.0575330324367783]
  - [0.0011819253677353937, 0.0]
  - [1.3575831600817389e-09, 0.0]
  arclength: 23.807098432388045
  newton_iterations: 5
- parameter: 9.898753290449054
  frequency_hz: 9.89875329045
  initial_state: [0.37205628721205636, -1.1443717130095983, 90.84600382318092, -0.784025502209039]
  metrics:
    stroke_amplitude_deg: 92.11706431920206
    mean_lift_N: 0.05772907855477668
    mean_lift_gf: 5.88672773625822
    mean_drag_N: 0.03135233356264203
    lift_to_drag: 1.8413008537126543
    lift_coefficient: 1.3172433601126436
    aero_power_W: 0.2418964980720102
    damping_power_W: 0.002204601821868807
    input_power_W: 0.2441145453715594
    rotation_amplitude_deg: 68.86963733272015
    alpha_midstroke_deg: 24.765429731404033
    flip_phase_deg: -18.499699530325636
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.38677749170407316, 0.0]
    - [0.15628137188282468, 0.0]
    - [0.0014604010573406676, 0.0]
    - [8.640361668546598e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.507856018963384e-05}
  stable: true
  collocation_multipliers:
  - [0.38677749170407316, 0.0]
  - [0.15628137188282468, 0.0]
  - [0.0014604010573406676, 0.0]
  - [8.640361668546598e-10, 0.0]
  arclength: 24.098507140435203
  newton_iterations: 5
- parameter: 9.914145163987161
  frequency_hz: 9.91414516399
  initial_state: [0.3617598126837956, -1.1436620332823617, 91.20261787744883, -9.77755820973163]
  metrics:
    stroke_amplitude_deg: 92.08308740464737
    mean_lift_N: 0.05785868414272179
    mean_lift_gf: 5.899943828190238
    mean_drag_N: 0.03142212092072136
    lift_to_drag: 1.8413360539443029
    lift_coefficient: 1.3170759883884195
    aero_power_W: 0.24277164414036245
    damping_power_W: 0.0022118511092015583
    input_power_W: 0.2449938610888874
    rotation_amplitude_deg: 68.87124836764777
    alpha_midstroke_deg: 24.771392658362497
    flip_phase_deg: -18.518653995634374
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.218436320525983, 0.03815552372219788]
    - [0.218436320525983, -0.03815552372219788]
    - [0.00038645708080079806, 0.0]
    - [4.186744074696393e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.2310608426359383e-05}
  stable: true
  collocation_multipliers:
  - [0.218436320525983, 0.03815552372219788]
  - [0.218436320525983, -0.03815552372219788]
  - [0.00038645708080079806, 0.0]
  - [4.186744074696393e-09, 0.0]
  arclength: 24.287922800665854
  newton_iterations: 4
- parameter: 9.934610501715095
  frequency_hz: 9.93461050172
  initial_state: [0.3481246858912992, -1.141267831293515, 91.61963728979363, -18.058071578589797]
  metrics:
    stroke_amplitude_deg: 92.03913599340174
    mean_lift_N: 0.05802853241905742
    mean_lift_gf: 5.917263532302817
    mean_drag_N: 0.03151447910247837
    lift_to_drag: 1.8413292579058977
    lift_coefficient: 1.3167623566408926
    aero_power_W: 0.24392085669773766
    damping_power_W: 0.0022215264092319154
    input_power_W: 0.24614850376627684
    rotation_amplitude_deg: 68.88143938880883
    alpha_midstroke_deg: 24.739209996512656
    flip_phase_deg: -18.54623103927658
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.1712643260634642, 0.09936222445350372]
    - [0.1712643260634642, -0.09936222445350372]
    - [0.00016528027658200688, 0.0]
    - [1.1265764851106629e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.4865718107593585e-05}
  stable: true
  collocation_multipliers:
  - [0.1712643260634642, 0.09936222445350372]
  - [0.1712643260634642, -0.09936222445350372]
  - [0.00016528027658200688, 0.0]
  - [1.1265764851106629e-08, 0.0]
  arclength: 24.5341631589657
  newton_iterations: 5
- parameter: 9.961449355299019
  frequency_hz: 9.9614493553
  initial_state: [0.32979068418259677, -1.1366962120654067, 92.02027564275613, -19.10171383022021]
  metrics:
    stroke_amplitude_deg: 91.9667544848707
    mean_lift_N: 0.05823603842921436
    mean_lift_gf: 5.938423256587557
    mean_drag_N: 0.031632683737032825
    lift_to_drag: 1.8410084617966391
    lift_coefficient: 1.3164295171769533
    aero_power_W: 0.24538946374502932
    damping_power_W: 0.002235177928632165
    input_power_W: 0.24759996272115592
    rotation_amplitude_deg: 68.90042808263178
    alpha_midstroke_deg: 24.49964087629456
    flip_phase_deg: -18.583690575165477
    flip_duration: 0.133
    floquet_multipliers:
    - [0.1011467162890683, 0.11192762462671951]
    - [0.1011467162890683, -0.11192762462671951]
    - [2.6183854516128735e-05, 0.0]
    - [1.399411036648593e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.967268263831247e-05}
  stable: true
  collocation_multipliers:
  - [0.1011467162890683, 0.11192762462671951]
  - [0.1011467162890683, -0.11192762462671951]
  - [2.6183854516128735e-05, 0.0]
  - [1.399411036648593e-07, 0.0]
  arclength: 24.854275624755502
  newton_iterations: 5
- parameter: 9.98125709889493
  frequency_hz: 9.98125709889
  initial_state: [0.3170891834475973, -1.1343122064837898, 92.2408571384137, -13.116076314604737]
  metrics:
    stroke_amplitude_deg: 91.92917136619582
    mean_lift_N: 0.05840028569602325
    mean_lift_gf: 5.95517181667779
    mean_drag_N: 0.03170807317754985
    lift_to_drag: 1.841811243748869
    lift_coefficient: 1.3159832670254965
    aero_power_W: 0.24641538154830248
    damping_power_W: 0.0022429635716914855
    input_power_W: 0.24867453659808308
    rotation_amplitude_deg: 68.90457968718509
    alpha_midstroke_deg: 24.46985496618688
    flip_phase_deg: -18.61322349332012
    flip_duration: 0.133
    floquet_multipliers:
    - [0.5603059412183509, 0.0]
    - [0.1366949942047261, 0.0]
    - [4.738911820762119e-06, 0.0]
    - [2.2052010545247794e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.51111219935345e-05}
  stable: true
  collocation_multipliers:
  - [0.5603059412183509, 0.0]
  - [0.1366949942047261, 0.0]
  - [4.738911820762119e-06, 0.0]
  - [2.2052010545247794e-07, 0.0]
  arclength: 25.062348727518874
  newton_iterations: 5
- parameter: 10.00357191065002
  frequency_hz: 10.0035719107
  initial_state: [0.3016906277537926, -1.132835039063548, 92.41832435227292, -1.7661661550476988]
  metrics:
    stroke_amplitude_deg: 91.85757079194022
    mean_lift_N: 0.05855640470638069
    mean_lift_gf: 5.971091525279345
    mean_drag_N: 0.031798955582916344
    lift_to_drag: 1.841456853942697
    lift_coefficient: 1.315669678100672
    aero_power_W: 0.2475566434058203
    damping_power_W: 0.00225432647656112
    input_power_W: 0.24980235503087928
    rotation_amplitude_deg: 68.91701788165261
    alpha_midstroke_deg: 24.504364485776758
    flip_phase_deg: -18.648350228099737
    flip_duration: 0.133
    floquet_multipliers:
    - [0.6002321453018743, 0.0]
    - [0.1343786804719672, 0.0]
    - [0.00027919464294202685, 0.0]
    - [3.874011859670993e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.448667047621311e-05}
  stable: true
  collocation_multipliers:
  - [0.6002321453018743, 0.0]
  - [0.1343786804719672, 0.0]
  - [0.00027919464294202685, 0.0]
  - [3.874011859670993e-09, 0.0]
  arclength: 25.332843761111256
  newton_iterations: 5
- parameter: 10.019223973877052
  frequency_hz: 10.0192239739
  initial_state: [0.29161660039764464, -1.133058178124793, 92.56628519633557, 5.439981583858051]
  metrics:
    stroke_amplitude_deg: 91.82256470796727
    mean_lift_N: 0.05867821207795683
    mean_lift_gf: 5.9835124204449865
    mean_drag_N: 0.03185565883401004
    lift_to_drag: 1.8420027783355792
    lift_coefficient: 1.3152927780126806
    aero_power_W: 0.24832724409287882
    damping_power_W: 0.0022606027173646837
    input_power_W: 0.25060748116805187
    rotation_amplitude_deg: 68.92076149572826
    alpha_midstroke_deg: 24.46083088393897
    flip_phase_deg: -18.673215456235074
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.4739092857220717, 0.0]
    - [0.14312121923775767, 0.0]
    - [0.0003644622978049029, 0.0]
    - [3.6102224236261443e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.834705379446613e-05}
  stable: true
  collocation_multipliers:
  - [0.4739092857220717, 0.0]
  - [0.14312121923775767, 0.0]
  - [0.0003644622978049029, 0.0]
  - [3.6102224236261443e-09, 0.0]
  arclength: 25.508665532946306
  newton_iterations: 6
- parameter: 10.032189165503015
  frequency_hz: 10.0321891655
  initial_state: [0.2823625977353584, -1.134275962766784, 92.64948531313019, 13.704827168396314]
  metrics:
    stroke_amplitude_deg: 91.76923351168927
    mean_lift_N: 0.05875529081861053
    mean_lift_gf: 5.991372264597037
    mean_drag_N: 0.031906166090862526
    lift_to_drag: 1.8415026942217672
    lift_coefficient: 1.3151458461112335
    aero_power_W: 0.24895873807762237
    damping_power_W: 0.0022680846940184474
    input_power_W: 0.25121181034393314
    rotation_amplitude_deg: 68.93223581543455
    alpha_midstroke_deg: 24.44558507434505
    flip_phase_deg: -18.697758538818658
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.17676419301733826, 0.0841405458506421]
    - [0.17676419301733826, -0.0841405458506421]
    - [0.00044842166942988865, 0.0]
    - [5.0502445287672844e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.976003949464034e-05}
  stable: true
  collocation_multipliers:
  - [0.17676419301733826, 0.0841405458506421]
  - [0.17676419301733826, -0.0841405458506421]
  - [0.00044842166942988865, 0.0]
  - [5.0502445287672844e-09, 0.0]
  arclength: 25.684487304781356
  newton_iterations: 4
- parameter: 10.05116277383821
  frequency_hz: 10.0511627738
  initial_state: [0.2698597906300124, -1.1368941280247518, 92.84306707697118, 21.565758300979915]
  metrics:
    stroke_amplitude_deg: 91.71563834312894
    mean_lift_N: 0.058889196702343535
    mean_lift_gf: 6.005026864662605
    mean_drag_N: 0.0319706319136648
    lift_to_drag: 1.8419778771145674
    lift_coefficient: 1.3147064775041057
    aero_power_W: 0.24984275979595716
    damping_power_W: 0.0022759766235809506
    input_power_W: 0.2521327033510787
    rotation_amplitude_deg: 68.93619002486065
    alpha_midstroke_deg: 24.495483791834538
    flip_phase_deg: -18.730770700501747
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.4208634447996369, 0.0]
    - [0.1492746755035022, 0.0]
    - [0.002181877723060421, 0.0]
    - [6.800236334883991e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.539516038552968e-05}
  stable: true
  collocation_multipliers:
  - [0.4208634447996369, 0.0]
  - [0.1492746755035022, 0.0]
  - [0.002181877723060421, 0.0]
  - [6.800236334883991e-10, 0.0]
  arclength: 25.91305560816692
  newton_iterations: 4
- parameter: 10.074781885959766
  frequency_hz: 10.074781886
  initial_state: [0.25348135613879275, -1.1419872852729014, 93.16887199392377, 23.49689223680784]
  metrics:
    stroke_amplitude_deg: 91.6241322847569
    mean_lift_N: 0.0590275761656802
    mean_lift_gf: 6.019137642893363
    mean_drag_N: 0.03205033154174675
    lift_to_drag: 1.8417149940803133
    lift_coefficient: 1.3142454030977988
    aero_power_W: 0.25091607233887475
    damping_power_W: 0.0022883993285040156
    input_power_W: 0.25319384877747275
    rotation_amplitude_deg: 68.95078318814382
    alpha_midstroke_deg: 24.509042322046817
    flip_phase_deg: -18.782481570850653
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.18405518793624254, 0.07248173558840318]
    - [0.18405518793624254, -0.07248173558840318]
    - [0.002471676940709493, 0.0]
    - [9.639945032256382e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.1955560758316504e-05}
  stable: true
  collocation_multipliers:
  - [0.18405518793624254, 0.07248173558840318]
  - [0.18405518793624254, -0.07248173558840318]
  - [0.002471676940709493, 0.0]
  - [9.639945032256382e-10, 0.0]
  arclength: 26.210194402568156
  newton_iterations: 6
- parameter: 10.098895815095737
  frequency_hz: 10.0988958151
  initial_state: [0.23709763367024544, -1.1458401026784026, 93.63647315753475, 12.932440268039292]
  metrics:
    stroke_amplitude_deg: 91.5367508128628
    mean_lift_N: 0.05917056149668175
    mean_lift_gf: 6.033718088917393
    mean_drag_N: 0.0321228376221349
    lift_to_drag: 1.842009170942889
    lift_coefficient: 1.3136494631879387
    aero_power_W: 0.2519529212761387
    damping_power_W: 0.0022995791002637543
    input_power_W: 0.2542583338013581
    rotation_amplitude_deg: 68.9584734553588
    alpha_midstroke_deg: 24.493420097322012
    flip_phase_deg: -18.836701258286325
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.2531030969291642, 0.0]
    - [0.1877588728664417, 0.0]
    - [0.005516812002274274, 0.0]
    - [3.777513280153611e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.2942905620461673e-05}
  stable: true
  collocation_multipliers:
  - [0.2531030969291642, 0.0]
  - [0.1877588728664417, 0.0]
  - [0.005516812002274274, 0.0]
  - [3.777513280153611e-10, 0.0]
  arclength: 26.50733319696939
  newton_iterations: 5
- parameter: 10.113567604441624
  frequency_hz: 10.1135676044
  initial_state: [0.22697271208904318, -1.1468137299388095, 93.95437974917122, 1.9388181596377534]
  metrics:
    stroke_amplitude_deg: 91.47823342766112
    mean_lift_N: 0.059250091221035917
    mean_lift_gf: 6.041827863851154
    mean_drag_N: 0.03216509358590941
    lift_to_drag: 1.8420618321157833
    lift_coefficient: 1.3132798849848228
    aero_power_W: 0.2525637516073771
    damping_power_W: 0.0023069552264177854
    input_power_W: 0.25487660483525465
    rotation_amplitude_deg: 68.96670950837837
    alpha_midstroke_deg: 24.487125121140824
    flip_phase_deg: -18.874437375536445
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.21205327618434755, 0.017588586424520707]
    - [0.21205327618434755, -0.017588586424520707]
    - [0.00770028441614719, 0.0]
    - [2.938795673235282e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.3140615293352064e-05}
  stable: true
  collocation_multipliers:
  - [0.21205327618434755, 0.017588586424520707]
  - [0.21205327618434755, -0.017588586424520707]
  - [0.00770028441614719, 0.0]
  - [2.938795673235282e-10, 0.0]
  arclength: 26.700473413330194
  newton_iterations: 4
- parameter: 10.132461155867766
  frequency_hz: 10.1324611559
  initial_state: [0.21376009455275996, -1.1457910764945487, 94.35397127370396, -13.788049476646936]
  metrics:
    stroke_amplitude_deg: 91.39663536807996
    mean_lift_N: 0.05934181928566429
    mean_lift_gf: 6.051181523319817
    mean_drag_N: 0.03221580035087696
    lift_to_drag: 1.8420097790321983
    lift_coefficient: 1.3127532936936936
    aero_power_W: 0.253326554784955
    damping_power_W: 0.002317053642082844
    input_power_W: 0.25563830788802755
    rotation_amplitude_deg: 68.97906253736448
    alpha_midstroke_deg: 24.457713775774636
    flip_phase_deg: -18.930732751344124
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.18161549742987876, 0.06311638178219878]
    - [0.18161549742987876, -0.06311638178219878]
    - [0.004416401252469415, 0.0]
    - [6.486929491040125e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.0734525486857253e-05}
  stable: true
  collocation_multipliers:
  - [0.18161549742987876, 0.06311638178219878]
  - [0.18161549742987876, -0.06311638178219878]
  - [0.004416401252469415, 0.0]
  - [6.486929491040125e-10, 0.0]
  arclength: 26.951555694599236
  newton_iterations: 5
- parameter: 10.1579306151745
  frequency_hz: 10.1579306152
  initial_state: [0.19598913965522996, -1.140862170209766, 94.76454032797794, -27.25225402842239]
  metrics:
    stroke_amplitude_deg: 91.28356609327277
    mean_lift_N: 0.05945839412276133
    mean_lift_gf: 6.063068848461128
    mean_drag_N: 0.032275468561283875
    lift_to_drag: 1.842216295322349
    lift_coefficient: 1.3119886158984106
    aero_power_W: 0.25428965032502715
    damping_power_W: 0.002329978376913443
    input_power_W: 0.25662132771490714
    rotation_amplitude_deg: 68.9861019910295
    alpha_midstroke_deg: 24.523793588071392
    flip_phase_deg: -19.011750777248395
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.17465377340763283, 0.06737869748265685]
    - [0.17465377340763283, -0.06737869748265685]
    - [0.002687908181021054, 0.0]
    - [1.0288045189129632e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.620700553923024e-06}
  stable: true
  collocation_multipliers:
  - [0.17465377340763283, 0.06737869748265685]
  - [0.17465377340763283, -0.06737869748265685]
  - [0.002687908181021054, 0.0]
  - [1.0288045189129632e-09, 0.0]
  arclength: 27.277962660248992
  newton_iterations: 6
- parameter: 10.184037103036305
  frequency_hz: 10.184037103
  initial_state: [0.1778878024888559, -1.1347367089042606, 94.95765092858, -24.00590063469512]
  metrics:
    stroke_amplitude_deg: 91.1626564221652
    mean_lift_N: 0.059571223991845654
    mean_lift_gf: 6.074574293142475
    mean_drag_N: 0.03233278806089359
    lift_to_drag: 1.8424400605247175
    lift_coefficient: 1.3112189145070994
    aero_power_W: 0.2552161571959586
    damping_power_W: 0.002342630400459787
    input_power_W: 0.2575701438726594
    rotation_amplitude_deg: 68.9990381726095
    alpha_midstroke_deg: 24.516085366338597
    flip_phase_deg: -19.090935531036074
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.2547597875721417, 0.0]
    - [0.18330880573694674, 0.0]
    - [0.016172058881476076, 0.0]
    - [1.5449325601871017e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.409003338004945e-05}
  stable: true
  collocation_multipliers:
  - [0.2547597875721417, 0.0]
  - [0.18330880573694674, 0.0]
  - [0.016172058881476076, 0.0]
  - [1.5449325601871017e-10, 0.0]
  arclength: 27.604369625898748
  newton_iterations: 5
- parameter: 10.200355377774907
  frequency_hz: 10.2003553778
  initial_state: [0.16672562932376767, -1.1319454499942647, 95.00423752056152, -15.912364835409512]
  metrics:
    stroke_amplitude_deg: 91.08560673546009
    mean_lift_N: 0.05964056305056785
    mean_lift_gf: 6.08164490937964
    mean_drag_N: 0.032366017170698286
    lift_to_drag: 1.8426908302008147
    lift_coefficient: 1.3107630473918763
    aero_power_W: 0.2557590858910001
    damping_power_W: 0.002349911557892091
    input_power_W: 0.25813517293423394
    rotation_amplitude_deg: 69.00659272215061
    alpha_midstroke_deg: 24.473714881860687
    flip_phase_deg: -19.136662638268053
    flip_duration: 0.132
    floquet_multipliers:
    - [0.5673549038948096, 0.0]
    - [0.1401113194391473, 0.0]
    - [0.016102346060624103, 0.0]
    - [9.280993788659807e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010140224226014261}
  stable: true
  collocation_multipliers:
  - [0.5673549038948096, 0.0]
  - [0.1401113194391473, 0.0]
  - [0.016102346060624103, 0.0]
  - [9.280993788659807e-11, 0.0]
  arclength: 27.816534153571087
  newton_iterations: 4
- parameter: 10.220873175703563
  frequency_hz: 10.2208731757
  initial_state: [0.15171177109377657, -1.1300282089036733, 95.00541994043309, -2.8437934348295215]
  metrics:
    stroke_amplitude_deg: 90.9548701235719
    mean_lift_N: 0.05969446972558745
    mean_lift_gf: 6.087141860430163
    mean_drag_N: 0.03241047727418874
    lift_to_drag: 1.8418263088377074
    lift_coefficient: 1.3104448693486468
    aero_power_W: 0.25637885759031076
    damping_power_W: 0.002360874092121953
    input_power_W: 0.25872165246535983
    rotation_amplitude_deg: 69.02114139472955
    alpha_midstroke_deg: 24.467242844477077
    flip_phase_deg: -19.193044800543618
    flip_duration: 0.132
    floquet_multipliers:
    - [0.5838728628379473, 0.0]
    - [0.13801985390846477, 0.0]
    - [0.002003255984994957, 0.0]
    - [7.790824823712839e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.987902597484981e-05}
  stable: true
  collocation_multipliers:
  - [0.5838728628379473, 0.0]
  - [0.13801985390846477, 0.0]
  - [0.002003255984994957, 0.0]
  - [7.790824823712839e-10, 0.0]
  arclength: 28.09234803954513
  newton_iterations: 6
- parameter: 10.243306155125904
  frequency_hz: 10.2433061551
  initial_state: [0.1362235337328404, -1.1308001832456394, 95.03987242755878, 10.9703093175929]
  metrics:
    stroke_amplitude_deg: 90.82764882228707
    mean_lift_N: 0.059772744344490356
    mean_lift_gf: 6.095123650226158
    mean_drag_N: 0.03245393859133694
    lift_to_drag: 1.8417716597407296
    lift_coefficient: 1.3100845243518136
    aero_power_W: 0.2570031108200668
    damping_power_W: 0.0023696394663691484
    input_power_W: 0.25937026624565723
    rotation_amplitude_deg: 69.0258979030126
    alpha_midstroke_deg: 24.52026869253621
    flip_phase_deg: -19.236078854664086
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.1778274629178669, 0.07581418272326969]
    - [0.1778274629178669, -0.07581418272326969]
    - [3.0181010237841165e-05, 0.0]
    - [1.1482511818631154e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.577199478947729e-06}
  stable: true
  collocation_multipliers:
  - [0.1778274629178669, 0.07581418272326969]
  - [0.1778274629178669, -0.07581418272326969]
  - [3.0181010237841165e-05, 0.0]
  - [1.1482511818631154e-07, 0.0]
  arclength: 28.36816192551917
  newton_iterations: 5
- parameter: 10.256788243016986
  frequency_hz: 10.256788243
  initial_state: [0.12661794782825173, -1.1326626701970472, 95.05072747145248, 19.89468503107023]
  metrics:
    stroke_amplitude_deg: 90.74000088578832
    mean_lift_N: 0.05980900096268486
    mean_lift_gf: 6.098820796366227
    mean_drag_N: 0.03248304845013
    lift_to_drag: 1.8412373165809042
    lift_coefficient: 1.3099622551331933
    aero_power_W: 0.25735214388288924
    damping_power_W: 0.002375418455260985
    input_power_W: 0.259710243490404
    rotation_amplitude_deg: 69.02834681898416
    alpha_midstroke_deg: 24.505614512820767
    flip_phase_deg: -19.256897167054124
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.4877783533941225, 0.0]
    - [0.13888288273338703, 0.0]
    - [0.0003244113164262701, 0.0]
    - [6.0258072096738535e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.66852701436159e-05}
  stable: true
  collocation_multipliers:
  - [0.4877783533941225, 0.0]
  - [0.13888288273338703, 0.0]
  - [0.0003244113164262701, 0.0]
  - [6.0258072096738535e-09, 0.0]
  arclength: 28.547440951402297
  newton_iterations: 4
- parameter: 10.276156956893495
  frequency_hz: 10.2761569569
  initial_state: [0.11351226322657514, -1.1368010578608765, 95.10576000400565, 30.922056083100518]
  metrics:
    stroke_amplitude_deg: 90.62799824640176
    mean_lift_N: 0.05987504944747475
    mean_lift_gf: 6.105555867444515
    mean_drag_N: 0.03251813748278706
    lift_to_drag: 1.8412816379526231
    lift_coefficient: 1.30970119282482
    aero_power_W: 0.25782772711187646
    damping_power_W: 0.0023818456851659444
    input_power_W: 0.2602179929037254
    rotation_amplitude_deg: 69.03097124320429
    alpha_midstroke_deg: 24.53343949738431
    flip_phase_deg: -19.282373454901126
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.42720228244998293, 0.0]
    - [0.14784212909387867, 0.0]
    - [0.0004939692722388669, 0.0]
    - [4.186411035118334e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.2357895735876736e-05}
  stable: true
  collocation_multipliers:
  - [0.42720228244998293, 0.0]
  - [0.14784212909387867, 0.0]
  - [0.0004939692722388669, 0.0]
  - [4.186411035118334e-09, 0.0]
  arclength: 28.780503685050363
  newton_iterations: 5
- parameter: 10.301319528161054
  frequency_hz: 10.3013195282
  initial_state: [0.09621685444895633, -1.143821894804757, 95.33004762289308, 32.19357122845367]
  metrics:
    stroke_amplitude_deg: 90.46889564143508
    mean_lift_N: 0.05994674152796822
    mean_lift_gf: 6.112866425126646
    mean_drag_N: 0.03256225107450616
    lift_to_drag: 1.8409888613291265
    lift_coefficient: 1.3094648890073823
    aero_power_W: 0.2583816128696811
    damping_power_W: 0.002390321186473946
    input_power_W: 0.26079902674674316
    rotation_amplitude_deg: 69.03699652147544
    alpha_midstroke_deg: 24.490692226760512
    flip_phase_deg: -19.3094354246226
    flip_duration: 0.133
    floquet_multipliers:
    - [0.12845725122087537, 0.1076542447973906]
    - [0.12845725122087537, -0.1076542447973906]
    - [3.101107278962526e-05, 0.0]
    - [1.6790855815867048e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010388340373076682}
  stable: true
  collocation_multipliers:
  - [0.12845725122087537, 0.1076542447973906]
  - [0.12845725122087537, -0.1076542447973906]
  - [3.101107278962526e-05, 0.0]
  - [1.6790855815867048e-07, 0.0]
  arclength: 29.08348523879285
  newton_iterations: 5
- parameter: 10.31807062271257
  frequency_hz: 10.3180706227
  initial_state: [0.08419185331266574, -1.148067661781488, 95.58703889582924, 21.320412542892367]
  metrics:
    stroke_amplitude_deg: 90.34184276519899
    mean_lift_N: 0.05997426882180549
    mean_lift_gf: 6.115673427909173
    mean_drag_N: 0.03259425613376737
    lift_to_drag: 1.8400256958057302
    lift_coefficient: 1.3094914014940817
    aero_power_W: 0.25869073219586947
    damping_power_W: 0.0023966358569420896
    input_power_W: 0.2610925418558979
    rotation_amplitude_deg: 69.04480004817401
    alpha_midstroke_deg: 24.503106125547326
    flip_phase_deg: -19.321231045989244
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.536899613666824, 0.0]
    - [0.13338252774904277, 0.0]
    - [0.008302496764614514, 0.0]
    - [2.4995040088855087e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.981597425030714e-05}
  stable: true
  collocation_multipliers:
  - [0.536899613666824, 0.0]
  - [0.13338252774904277, 0.0]
  - [0.008302496764614514, 0.0]
  - [2.4995040088855087e-10, 0.0]
  arclength: 29.280423248725466
  newton_iterations: 6
- parameter: 10.334161289245452
  frequency_hz: 10.3341612892
  initial_state: [0.07307911673219163, -1.1499500030172696, 95.88205425732245, 5.6066243025206575]
  metrics:
    stroke_amplitude_deg: 90.23163328660108
    mean_lift_N: 0.060010376214206664
    mean_lift_gf: 6.1193553572531565
    mean_drag_N: 0.032619415881143275
    lift_to_drag: 1.8397133913393475
    lift_coefficient: 1.3093954046526886
    aero_power_W: 0.25897667309796646
    damping_power_W: 0.002401629025027824
    input_power_W: 0.26139538129919404
    rotation_amplitude_deg: 69.04737480342847
    alpha_midstroke_deg: 24.537615461852198
    flip_phase_deg: -19.33309526326379
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.6055438629436827, 0.0]
    - [0.1294377823454993, 0.0]
    - [0.01435550303485319, 0.0]
    - [1.246396603763862e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.533847734749656e-05}
  stable: true
  collocation_multipliers:
  - [0.6055438629436827, 0.0]
  - [0.1294377823454993, 0.0]
  - [0.01435550303485319, 0.0]
  - [1.246396603763862e-10, 0.0]
  arclength: 29.47736125865808
  newton_iterations: 5
- parameter: 10.344529574103031
  frequency_hz: 10.3445295741
  initial_state: [0.06583466243370258, -1.1499281223310622, 96.07471964273451, -6.171756560209697]
  metrics:
    stroke_amplitude_deg: 90.15663824599453
    mean_lift_N: 0.06002947026881685
    mean_lift_gf: 6.121302408958906
    mean_drag_N: 0.03263532302582817
    lift_to_drag: 1.839401749488077
    lift_coefficient: 1.3093633247719982
    aero_power_W: 0.2591437061993874
    damping_power_W: 0.002404924058164313
    input_power_W: 0.26156797912977814
    rotation_amplitude_deg: 69.04873920151127
    alpha_midstroke_deg: 24.507229619468582
    flip_phase_deg: -19.339439555052426
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.5544176001838457, 0.0]
    - [0.13061500465405881, 0.0]
    - [0.018035008847945237, 0.0]
    - [1.2367058151269563e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.397263338874166e-05}
  stable: true
  collocation_multipliers:
  - [0.5544176001838457, 0.0]
  - [0.13061500465405881, 0.0]
  - [0.018035008847945237, 0.0]
  - [1.2367058151269563e-10, 0.0]
  arclength: 29.605370965114282
  newton_iterations: 4
- parameter: 10.357087712558155
  frequency_hz: 10.3570877126
  initial_state: [0.05652719174387556, -1.1481930243789569, 96.28692485331915, -21.653875053076167]
  metrics:
    stroke_amplitude_deg: 90.04615335892736
    mean_lift_N: 0.060034987502658455
    mean_lift_gf: 6.121865010238813
    mean_drag_N: 0.03265692514218486
    lift_to_drag: 1.8383539552873505
    lift_coefficient: 1.3095176520478091
    aero_power_W: 0.25931030022275353
    damping_power_W: 0.0024100331984930152
    input_power_W: 0.26169943570290133
    rotation_amplitude_deg: 69.05669678443608
    alpha_midstroke_deg: 24.500957364810304
    flip_phase_deg: -19.341936334347505
    flip_duration: 0.134
    floquet_multipliers:
    - [0.16885268235396345, 0.09138182147528223]
    - [0.16885268235396345, -0.09138182147528223]
    - [0.0006396106527281676, 0.0]
    - [6.879873469355525e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.985389150377313e-05}
  stable: true
  collocation_multipliers:
  - [0.16885268235396345, 0.09138182147528223]
  - [0.16885268235396345, -0.09138182147528223]
  - [0.0006396106527281676, 0.0]
  - [6.879873469355525e-09, 0.0]
  arclength: 29.771783583507343
  newton_iterations: 5
- parameter: 10.375500095192434
  frequency_hz: 10.3755000952
  initial_state: [0.04410508067548139, -1.1439904435124089, 96.51620769662613, -35.04832806314729]
  metrics:
    stroke_amplitude_deg: 89.92445775511385
    mean_lift_N: 0.06007569785907912
    mean_lift_gf: 6.126016311286639
    mean_drag_N: 0.03267809223198077
    lift_to_drag: 1.8384089693059067
    lift_coefficient: 1.309295462332123
    aero_power_W: 0.25957299573297554
    damping_power_W: 0.002414591468491397
    input_power_W: 0.2620127834474635
    rotation_amplitude_deg: 69.0547297314526
    alpha_midstroke_deg: 24.49279723911248
    flip_phase_deg: -19.355808490628633
    flip_duration: 0.134
    floquet_multipliers:
    - [0.48802388023280285, 0.0]
    - [0.13550902121244512, 0.0]
    - [0.013342995695381851, 0.0]
    - [1.9769717550192516e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.616418582719666e-05}
  stable: true
  collocation_multipliers:
  - [0.48802388023280285, 0.0]
  - [0.13550902121244512, 0.0]
  - [0.013342995695381851, 0.0]
  - [1.9769717550192516e-10, 0.0]
  arclength: 29.988119987418322
  newton_iterations: 4
- parameter: 10.397863616202782
  frequency_hz: 10.3978636162
  initial_state: [0.027855613100680573, -1.1358998749279101, 96.56062413187261, -38.21179249586813]
  metrics:
    stroke_amplitude_deg: 89.73011651639455
    mean_lift_N: 0.06008210315298659
    mean_lift_gf: 6.126669469491273
    mean_drag_N: 0.0327080919918245
    lift_to_drag: 1.8369186184264226
    lift_coefficient: 1.3094623046713532
    aero_power_W: 0.25978665276851154
    damping_power_W: 0.002422357783737802
    input_power_W: 0.2621986062664921
    rotation_amplitude_deg: 69.0616974181952
    alpha_midstroke_deg: 24.5274095985331
    flip_phase_deg: -19.36036133699713
    flip_duration: 0.1345
    floquet_multipliers:
    - [0.42740473418755837, 0.0]
    - [0.14024374393728534, 0.0]
    - [0.010044483051059554, 0.0]
    - [2.8388792574540243e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.968093463723262e-05}
  stable: true
  collocation_multipliers:
  - [0.42740473418755837, 0.0]
  - [0.14024374393728534, 0.0]
  - [0.010044483051059554, 0.0]
  - [2.8388792574540243e-10, 0.0]
  arclength: 30.269357312502596
  newton_iterations: 6
- parameter: 10.42104348334683
  frequency_hz: 10.4210434833
  initial_state: [0.011663128511560605, -1.129349393684972, 96.45177222419386, -26.974655670016148]
  metrics:
    stroke_amplitude_deg: 89.54570316311728
    mean_lift_N: 0.0600988544793746
    mean_lift_gf: 6.128377629401947
    mean_drag_N: 0.032730205227196954
    lift_to_drag: 1.8361893566568854
    lift_coefficient: 1.3093834488243243
    aero_power_W: 0.25998776016855674
    damping_power_W: 0.002429222761777378
    input_power_W: 0.2624161264428607
    rotation_amplitude_deg: 69.06333207484353
    alpha_midstroke_deg: 24.536395296069777
    flip_phase_deg: -19.37216790145409
    flip_duration: 0.135
    floquet_multipliers:
    - [0.3067714243472148, 0.0]
    - [0.16201506752024317, 0.0]
    - [0.006011987512116903, 0.0]
    - [6.435679544133754e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.2638522830306224e-06}
  stable: true
  collocation_multipliers:
  - [0.3067714243472148, 0.0]
  - [0.16201506752024317, 0.0]
  - [0.006011987512116903, 0.0]
  - [6.435679544133754e-10, 0.0]
  arclength: 30.55059463758687
  newton_iterations: 5
- parameter: 10.451160731129688
  frequency_hz: 10.4511607311
  initial_state: [-0.009712142428121833, -1.1243717412191, 96.25737702252057, -8.969356788927797]
  metrics:
    stroke_amplitude_deg: 89.28144141073986
    mean_lift_N: 0.06009247157533736
    mean_lift_gf: 6.127726754328681
    mean_drag_N: 0.03275442650999972
    lift_to_drag: 1.8346366576435558
    lift_coefficient: 1.3094267166823632
    aero_power_W: 0.26013118872828916
    damping_power_W: 0.002438703747235982
    input_power_W: 0.2625538713368003
    rotation_amplitude_deg: 69.07218929010561
    alpha_midstroke_deg: 24.54457544373025
    flip_phase_deg: -19.383854248881686
    flip_duration: 0.13525
    floquet_multipliers:
    - [0.16774953891605596, 0.08664970820288574]
    - [0.16774953891605596, -0.08664970820288574]
    - [2.5733941027694054e-05, 0.0]
    - [2.18034191256944e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.102038657160167e-05}
  stable: true
  collocation_multipliers:
  - [0.16774953891605596, 0.08664970820288574]
  - [0.16774953891605596, -0.08664970820288574]
  - [2.5733941027694054e-05, 0.0]
  - [2.18034191256944e-07, 0.0]
  arclength: 30.916203160196424
  newton_iterations: 6
- parameter: 10.466076101173032
  frequency_hz: 10.4660761012
  initial_state: [-0.02002660814547874, -1.1238132356184136, 96.1730350327464, 0.2332188020180048]
  metrics:
    stroke_amplitude_deg: 89.15605913996222
    mean_lift_N: 0.060090995846635055
    mean_lift_gf: 6.1275762718803115
    mean_drag_N: 0.03276175711564849
    lift_to_drag: 1.8341811043441527
    lift_coefficient: 1.309340099613915
    aero_power_W: 0.2601804631119615
    damping_power_W: 0.002442893492458433
    input_power_W: 0.2626196131217885
    rotation_amplitude_deg: 69.0733331356043
    alpha_midstroke_deg: 24.56590277024437
    flip_phase_deg: -19.393341845000858
    flip_duration: 0.1355
    floquet_multipliers:
    - [0.18536681154864054, 0.0687367746897283]
    - [0.18536681154864054, -0.0687367746897283]
    - [0.0002498090559070468, 0.0]
    - [2.219607065565305e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.425439093051888e-05}
  stable: true
  collocation_multipliers:
  - [0.18536681154864054, 0.0687367746897283]
  - [0.18536681154864054, -0.0687367746897283]
  - [0.0002498090559070468, 0.0]
  - [2.219607065565305e-08, 0.0]
  arclength: 31.099007421501202
  newton_iterations: 5
- parameter: 10.484841003657637
  frequency_hz: 10.4848410037
  initial_state: [-0.03334778675056289, -1.124958206621535, 96.03658149959767, 13.357604627081928]
  metrics:
    stroke_amplitude_deg: 88.98072157904863
    mean_lift_N: 0.06006972244923729
    mean_lift_gf: 6.125406989057149
    mean_drag_N: 0.0327687175665463
    lift_to_drag: 1.833142304920797
    lift_coefficient: 1.3093406516579809
    aero_power_W: 0.2601753585022969
    damping_power_W: 0.0024487431193406387
    input_power_W: 0.262614449422654
    rotation_amplitude_deg: 69.07279729357585
    alpha_midstroke_deg: 24.500587436016474
    flip_phase_deg: -19.403949973494512
    flip_duration: 0.13575
    floquet_multipliers:
    - [0.2985215830411886, 0.0]
    - [0.16323996909606908, 0.0]
    - [0.0012963181144330022, 0.0]
    - [3.5747158429437413e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.6754257066805174e-05}
  stable: true
  collocation_multipliers:
  - [0.2985215830411886, 0.0]
  - [0.16323996909606908, 0.0]
  - [0.0012963181144330022, 0.0]
  - [3.5747158429437413e-09, 0.0]
  arclength: 31.336652961197412
  newton_iterations: 5
- parameter: 10.509967003330948
  frequency_hz: 10.5099670033
  initial_state: [-0.050657562447554275, -1.1297264379402359, 95.88442180437995, 30.916360091653374]
  metrics:
    stroke_amplitude_deg: 88.75963663425252
    mean_lift_N: 0.06004777375193923
    mean_lift_gf: 6.1231688448082915
    mean_drag_N: 0.032770521418997826
    lift_to_drag: 1.832371630105591
    lift_coefficient: 1.3091088099096282
    aero_power_W: 0.26015273762624813
    damping_power_W: 0.002455929525854608
    input_power_W: 0.26262204186421356
    rotation_amplitude_deg: 69.07284078305453
    alpha_midstroke_deg: 24.57359812237669
    flip_phase_deg: -19.42665236749544
    flip_duration: 0.136
    floquet_multipliers:
    - [0.32431350340054305, 0.0]
    - [0.1560641951444911, 0.0]
    - [0.0004851486685817315, 0.0]
    - [9.734513791599544e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.092760689804502e-05}
  stable: true
  collocation_multipliers:
  - [0.32431350340054305, 0.0]
  - [0.1560641951444911, 0.0]
  - [0.0004851486685817315, 0.0]
  - [9.734513791599544e-09, 0.0]
  arclength: 31.645592162802487
  newton_iterations: 5
- parameter: 10.524805759945222
  frequency_hz: 10.5248057599
  initial_state: [-0.06121965375832163, -1.1348878356779295, 95.76754680514482, 42.74958318619255]
  metrics:
    stroke_amplitude_deg: 88.61156536948609
    mean_lift_N: 0.060014755444428115
    mean_lift_gf: 6.119801914458874
    mean_drag_N: 0.03276908339015097
    lift_to_drag: 1.8314444358997868
    lift_coefficient: 1.3090662182227926
    aero_power_W: 0.26007843213577564
    damping_power_W: 0.002461133570693684
    input_power_W: 0.26253829689513974
    rotation_amplitude_deg: 69.07626035086878
    alpha_midstroke_deg: 24.56181004239853
    flip_phase_deg: -19.441238352301184
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.3178204381489633, 0.0]
    - [0.15573049498574768, 0.0]
    - [0.0004930400565250446, 0.0]
    - [1.0187204296465157e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.83286188942331e-06}
  stable: true
  collocation_multipliers:
  - [0.3178204381489633, 0.0]
  - [0.15573049498574768, 0.0]
  - [0.0004930400565250446, 0.0]
  - [1.0187204296465157e-08, 0.0]
  arclength: 31.846402643845785
  newton_iterations: 4
- parameter: 10.544563132737096
  frequency_hz: 10.5445631327
  initial_state: [-0.07504100582452736, -1.1435287026601104, 95.75317933806224, 48.01509271165425]
  metrics:
    stroke_amplitude_deg: 88.41870303550746
    mean_lift_N: 0.05996995945982714
    mean_lift_gf: 6.115233995281481
    mean_drag_N: 0.03276087434563166
    lift_to_drag: 1.8305359871392914
    lift_coefficient: 1.3088831091434538
    aero_power_W: 0.259955071996562
    damping_power_W: 0.0024677787576021758
    input_power_W: 0.26241934396450767
    rotation_amplitude_deg: 69.0817194112031
    alpha_midstroke_deg: 24.538149284759026
    flip_phase_deg: -19.4676905535638
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.3303094707677471, 0.0]
    - [0.15241193530644692, 0.0]
    - [5.4019344587787604e-05, 0.0]
    - [9.67380123472068e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.3363304714930389e-05}
  stable: true
  collocation_multipliers:
  - [0.3303094707677471, 0.0]
  - [0.15241193530644692, 0.0]
  - [5.4019344587787604e-05, 0.0]
  - [9.67380123472068e-08, 0.0]
  arclength: 32.107456269202075
  newton_iterations: 5
- parameter: 10.570519696879106
  frequency_hz: 10.5705196969
  initial_state: [-0.09347143141115213, -1.1531066587895193, 96.06174821794767, 23.06115285208077]
  metrics:
    stroke_amplitude_deg: 88.15268630373477
    mean_lift_N: 0.05988680230167548
    mean_lift_gf: 6.10675432504224
    mean_drag_N: 0.03273973467619289
    lift_to_drag: 1.8291779971333402
    lift_coefficient: 1.3085186392008166
    aero_power_W: 0.2597189107511196
    damping_power_W: 0.002477960403283605
    input_power_W: 0.2621712780620211
    rotation_amplitude_deg: 69.09046029288807
    alpha_midstroke_deg: 24.575596311505805
    flip_phase_deg: -19.519688196248055
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.4309948216106283, 0.0]
    - [0.14087229464001244, 0.0]
    - [0.0026261949212946466, 0.0]
    - [1.8212499008539278e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.761974145776853e-05}
  stable: true
  collocation_multipliers:
  - [0.4309948216106283, 0.0]
  - [0.14087229464001244, 0.0]
  - [0.0026261949212946466, 0.0]
  - [1.8212499008539278e-09, 0.0]
  arclength: 32.44682598216525
  newton_iterations: 7
- parameter: 10.585639702910198
  frequency_hz: 10.5856397029
  initial_state: [-0.10383372693747446, -1.1546306013206176, 96.32573908532481, -1.2486930784175712]
  metrics:
    stroke_amplitude_deg: 88.01098341294016
    mean_lift_N: 0.05984576441789255
    mean_lift_gf: 6.102569625498264
    mean_drag_N: 0.032720565135353555
    lift_to_drag: 1.8289954397282417
    lift_coefficient: 1.3080912065933257
    aero_power_W: 0.25957472886413535
    damping_power_W: 0.0024829945110534726
    input_power_W: 0.2620584267386129
    rotation_amplitude_deg: 69.08611847297183
    alpha_midstroke_deg: 24.555731645767178
    flip_phase_deg: -19.559798639959045
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.3035810372034369, 0.0]
    - [0.15040930279372305, 0.0]
    - [0.0042834116218796875, 0.0]
    - [1.4736800942351428e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6839946832993443e-06}
  stable: true
  collocation_multipliers:
  - [0.3035810372034369, 0.0]
  - [0.15040930279372305, 0.0]
  - [0.0042834116218796875, 0.0]
  - [1.4736800942351428e-09, 0.0]
  arclength: 32.65044780994315
  newton_iterations: 5
- parameter: 10.604473659648846
  frequency_hz: 10.6044736596
  initial_state: [-0.1171118125265096, -1.1513925419988698, 96.61800944018644, -33.66556854470699]
  metrics:
    stroke_amplitude_deg: 87.82233065665699
    mean_lift_N: 0.05977299565623364
    mean_lift_gf: 6.095149276892072
    mean_drag_N: 0.03268953265557596
    lift_to_drag: 1.828505665284816
    lift_coefficient: 1.3074631007394633
    aero_power_W: 0.25934480925200615
    damping_power_W: 0.002490839578886974
    input_power_W: 0.261846961681823
    rotation_amplitude_deg: 69.09051813483262
    alpha_midstroke_deg: 24.600065480414628
    flip_phase_deg: -19.627385543418775
    flip_duration: 0.136
    floquet_multipliers:
    - [0.24475169444420836, 0.0]
    - [0.15021806873527618, 0.0]
    - [0.0032979677650918963, 0.0]
    - [2.6718852846889416e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.320405651145647e-05}
  stable: true
  collocation_multipliers:
  - [0.24475169444420836, 0.0]
  - [0.15021806873527618, 0.0]
  - [0.0032979677650918963, 0.0]
  - [2.6718852846889416e-09, 0.0]
  arclength: 32.915156186054425
  newton_iterations: 5
- parameter: 10.61479085289083
  frequency_hz: 10.6147908529
  initial_state: [-0.12496198520905473, -1.1462907621466158, 96.70395534388902, -49.50204168657417]
  metrics:
    stroke_amplitude_deg: 87.6992433815496
    mean_lift_N: 0.05970096755588229
    mean_lift_gf: 6.087804454720245
    mean_drag_N: 0.03266223778511522
    lift_to_drag: 1.827828452803963
    lift_coefficient: 1.3070113672095556
    aero_power_W: 0.25916841790940054
    damping_power_W: 0.002497888585147757
    input_power_W: 0.2616398482326251
    rotation_amplitude_deg: 69.1030922561958
    alpha_midstroke_deg: 24.534751306049326
    flip_phase_deg: -19.692053762373053
    flip_duration: 0.136
    floquet_multipliers:
    - [0.6597192603836977, 0.0]
    - [0.13441962639850794, 0.0]
    - [0.02306417395125847, 0.0]
    - [1.6246296327435103e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010112474113529436}
  stable: true
  collocation_multipliers:
  - [0.6597192603836977, 0.0]
  - [0.13441962639850794, 0.0]
  - [0.02306417395125847, 0.0]
  - [1.6246296327435103e-10, 0.0]
  arclength: 33.087216630526754
  newton_iterations: 5
- parameter: 10.630520897428003
  frequency_hz: 10.6305208974
  initial_state: [-0.13576510452846147, -1.1382655701901465, 96.68981189350649, -56.797310920910704]
  metrics:
    stroke_amplitude_deg: 87.55128254937493
    mean_lift_N: 0.05963570367001442
    mean_lift_gf: 6.081149390466104
    mean_drag_N: 0.03262131913680093
    lift_to_drag: 1.8281205434987418
    lift_coefficient: 1.3061251832769643
    aero_power_W: 0.25895224009235385
    damping_power_W: 0.002504539810698004
    input_power_W: 0.2614732658655793
    rotation_amplitude_deg: 69.10187211900428
    alpha_midstroke_deg: 24.55468975974867
    flip_phase_deg: -19.779793805589488
    flip_duration: 0.13575
    floquet_multipliers:
    - [0.4227775976294097, 0.0]
    - [0.1371650591291108, 0.0]
    - [0.04669504456022779, 0.0]
    - [1.3248149512254392e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.305027962556383e-05}
  stable: true
  collocation_multipliers:
  - [0.4227775976294097, 0.0]
  - [0.1371650591291108, 0.0]
  - [0.04669504456022779, 0.0]
  - [1.3248149512254392e-10, 0.0]
  arclength: 33.31089520834078
  newton_iterations: 5
- parameter: 10.648523730385147
  frequency_hz: 10.6485237304
  initial_state: [-0.14912475253810065, -1.1273603755919466, 96.37872508775196, -47.63957946176056]
  metrics:
    stroke_amplitude_deg: 87.33504063534502
    mean_lift_N: 0.059499718641757425
    mean_lift_gf: 6.067282776662512
    mean_drag_N: 0.032561665458084275
    lift_to_drag: 1.8272934693205345
    lift_coefficient: 1.3051836471266927
    aero_power_W: 0.2585728719128259
    damping_power_W: 0.0025157158759249246
    input_power_W: 0.2610666133661517
    rotation_amplitude_deg: 69.11269077078666
    alpha_midstroke_deg: 24.612421108319744
    flip_phase_deg: -19.910626369974704
    flip_duration: 0.135
    floquet_multipliers:
    - [0.22945781239660737, 0.0]
    - [0.1605105449336342, 0.0]
    - [0.008604722605052281, 0.0]
    - [1.2295680635121236e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.417170742660175e-05}
  stable: true
  collocation_multipliers:
  - [0.22945781239660737, 0.0]
  - [0.1605105449336342, 0.0]
  - [0.008604722605052281, 0.0]
  - [1.2295680635121236e-09, 0.0]
  arclength: 33.601677359499014
  newton_iterations: 6
- parameter: 10.670093542532886
  frequency_hz: 10.6700935425
  initial_state: [-0.16373923716492303, -1.1189986010173585, 96.06942557826443, -35.81050837842398]
  metrics:
    stroke_amplitude_deg: 87.1019068339167
    mean_lift_N: 0.05939669197136588
    mean_lift_gf: 6.056776980045773
    mean_drag_N: 0.03251316313750044
    lift_to_drag: 1.8268506118636663
    lift_coefficient: 1.3046170509183255
    aero_power_W: 0.2581255110927937
    damping_power_W: 0.0025221012477087334
    input_power_W: 0.2606571885275742
    rotation_amplitude_deg: 69.11693590026107
    alpha_midstroke_deg: 24.580149911598383
    flip_phase_deg: -19.983187103701333
    flip_duration: 0.13525
    floquet_multipliers:
    - [0.6724459974714792, 0.0]
    - [0.13973392375014212, 0.0]
    - [0.001363318340067609, 0.0]
    - [3.1241202971255997e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.673862641525761e-05}
  stable: true
  collocation_multipliers:
  - [0.6724459974714792, 0.0]
  - [0.13973392375014212, 0.0]
  - [0.001363318340067609, 0.0]
  - [3.1241202971255997e-09, 0.0]
  arclength: 33.89245951065725
  newton_iterations: 6
- parameter: 10.693228370294111
  frequency_hz: 10.6932283703
  initial_state: [-0.17949711689165984, -1.1127865555290333, 95.70668958232385, -21.93270092349405]
  metrics:
    stroke_amplitude_deg: 86.82574134925527
    mean_lift_N: 0.05927365291855355
    mean_lift_gf: 6.044230488347555
    mean_drag_N: 0.03246976852793538
    lift_to_drag: 1.8255027863089766
    lift_coefficient: 1.304546547364792
    aero_power_W: 0.25752039302220775
    damping_power_W: 0.0025269470367248054
    input_power_W: 0.26007093885898164
    rotation_amplitude_deg: 69.114659611816
    alpha_midstroke_deg: 24.59740512012324
    flip_phase_deg: -20.0153900207798
    flip_duration: 0.13575
    floquet_multipliers:
    - [0.4249172530393218, 0.0]
    - [0.1485112769690892, 0.0]
    - [0.004067947628550077, 0.0]
    - [1.7482312351345801e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.07398579503656e-05}
  stable: true
  collocation_multipliers:
  - [0.4249172530393218, 0.0]
  - [0.1485112769690892, 0.0]
  - [0.004067947628550077, 0.0]
  - [1.7482312351345801e-09, 0.0]
  arclength: 34.18324166181548
  newton_iterations: 6
- parameter: 10.714919679350976
  frequency_hz: 10.7149196794
  initial_state: [-0.19480393829351253, -1.1095303855114835, 95.28449131159078, -6.380633749619084]
  metrics:
    stroke_amplitude_deg: 86.5188273706076
    mean_lift_N: 0.05911886433100511
    mean_lift_gf: 6.028446445116845
    mean_drag_N: 0.03243355884974365
    lift_to_drag: 1.8227683432733246
    lift_coefficient: 1.3050873042542455
    aero_power_W: 0.2567835710721311
    damping_power_W: 0.0025316158419968846
    input_power_W: 0.25928042882569935
    rotation_amplitude_deg: 69.11655899798126
    alpha_midstroke_deg: 24.570771376322817
    flip_phase_deg: -20.011105898671396
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.19882340158607437, 0.05527675547951268]
    - [0.19882340158607437, -0.05527675547951268]
    - [0.0006432554232068695, 0.0]
    - [1.7623176978804392e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.000134055966299037}
  stable: true
  collocation_multipliers:
  - [0.19882340158607437, 0.05527675547951268]
  - [0.19882340158607437, -0.05527675547951268]
  - [0.0006432554232068695, 0.0]
  - [1.7623176978804392e-08, 0.0]
  arclength: 34.47402381297371
  newton_iterations: 6
- parameter: 10.739423329157052
  frequency_hz: 10.7394233292
  initial_state: [-0.2108700306350075, -1.1098535853393467, 94.91246064812822, 9.75577515076966]
  metrics:
    stroke_amplitude_deg: 86.22158920274039
    mean_lift_N: 0.058990686432886935
    mean_lift_gf: 6.015375937031192
    mean_drag_N: 0.03238984335445502
    lift_to_drag: 1.8212711246339859
    lift_coefficient: 1.3052750918146883
    aero_power_W: 0.25602941383220945
    damping_power_W: 0.002534248130346318
    input_power_W: 0.25856096470789547
    rotation_amplitude_deg: 69.11070776866013
    alpha_midstroke_deg: 24.589655142073475
    flip_phase_deg: -20.00650560143163
    flip_duration: 0.13725
    floquet_multipliers:
    - [0.5590554454184892, 0.0]
    - [0.13766807868324935, 0.0]
    - [0.04967540070348326, 0.0]
    - [1.3449342038609994e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.04317937680505e-05}
  stable: true
  collocation_multipliers:
  - [0.5590554454184892, 0.0]
  - [0.13766807868324935, 0.0]
  - [0.04967540070348326, 0.0]
  - [1.3449342038609994e-10, 0.0]
  arclength: 34.764805964131945
  newton_iterations: 6
- parameter: 10.76433493444434
  frequency_hz: 10.7643349344
  initial_state: [-0.22743985087283028, -1.1140915146182162, 94.48934549181556, 28.23916126740156]
  metrics:
    stroke_amplitude_deg: 85.89256519738343
    mean_lift_N: 0.058830395592723204
    mean_lift_gf: 5.9990308201805105
    mean_drag_N: 0.03234092634670363
    lift_to_drag: 1.8190695888560882
    lift_coefficient: 1.3056560591675053
    aero_power_W: 0.2551304890645208
    damping_power_W: 0.002537207438448424
    input_power_W: 0.25766941174211844
    rotation_amplitude_deg: 69.10802281629257
    alpha_midstroke_deg: 24.586089966596766
    flip_phase_deg: -19.992957191615712
    flip_duration: 0.138
    floquet_multipliers:
    - [0.6049087489584353, 0.0]
    - [0.13758683163737656, 0.0]
    - [0.030495357023975548, 0.0]
    - [2.2840791914269895e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.65674337370087e-06}
  stable: true
  collocation_multipliers:
  - [0.6049087489584353, 0.0]
  - [0.13758683163737656, 0.0]
  - [0.030495357023975548, 0.0]
  - [2.2840791914269895e-10, 0.0]
  arclength: 35.05558811529018
  newton_iterations: 6
- parameter: 10.789094884060097
  frequency_hz: 10.7890948841
  initial_state: [-0.24356626616675056, -1.1223047564722466, 94.07993472102298, 47.424643774785736]
  metrics:
    stroke_amplitude_deg: 85.56821755161182
    mean_lift_N: 0.05866939086078915
    mean_lift_gf: 5.982612906628579
    mean_drag_N: 0.03228634899421286
    lift_to_drag: 1.817157798526718
    lift_coefficient: 1.3059578327161985
    aero_power_W: 0.2541936581145481
    damping_power_W: 0.0025398473724837695
    input_power_W: 0.25675313339482164
    rotation_amplitude_deg: 69.10483795685681
    alpha_midstroke_deg: 24.641179235041275
    flip_phase_deg: -19.98062851649743
    flip_duration: 0.13875
    floquet_multipliers:
    - [0.5250545876854908, 0.0]
    - [0.14099600943121557, 0.0]
    - [0.02449725786495324, 0.0]
    - [3.445449074089863e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.644661442011512e-05}
  stable: true
  collocation_multipliers:
  - [0.5250545876854908, 0.0]
  - [0.14099600943121557, 0.0]
  - [0.02449725786495324, 0.0]
  - [3.445449074089863e-10, 0.0]
  arclength: 35.34637026644841
  newton_iterations: 6
- parameter: 10.812545581254325
  frequency_hz: 10.8125455813
  initial_state: [-0.25898799835260045, -1.1348784725869872, 93.65611645307315, 67.68443520659676]
  metrics:
    stroke_amplitude_deg: 85.23786122780434
    mean_lift_N: 0.058487082976463003
    mean_lift_gf: 5.9640226760884705
    mean_drag_N: 0.032227651421508546
    lift_to_drag: 1.8148105864589643
    lift_coefficient: 1.3063259144195842
    aero_power_W: 0.2531872161045935
    damping_power_W: 0.0025428800207662914
    input_power_W: 0.2557425552790966
    rotation_amplitude_deg: 69.09915761853269
    alpha_midstroke_deg: 24.62998454563022
    flip_phase_deg: -19.968212081131657
    flip_duration: 0.1395
    floquet_multipliers:
    - [0.24603960814924836, 0.0]
    - [0.1868602501036581, 0.0]
    - [0.001722829342784632, 0.0]
    - [8.730308152602086e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.8717561780970086e-05}
  stable: true
  collocation_multipliers:
  - [0.24603960814924836, 0.0]
  - [0.1868602501036581, 0.0]
  - [0.001722829342784632, 0.0]
  - [8.730308152602086e-09, 0.0]
  arclength: 35.63715241760664
  newton_iterations: 6
- parameter: 10.834679882437415
  frequency_hz: 10.8346798824
  initial_state: [-0.27385075110184537, -1.1502296814651567, 93.4903591106653, 65.74162055474002]
  metrics:
    stroke_amplitude_deg: 84.90181043607127
    mean_lift_N: 0.05828153399620131
    mean_lift_gf: 5.943062513315078
    mean_drag_N: 0.032163840855640016
    lift_to_drag: 1.8120203447649346
    lift_coefficient: 1.3067047631915516
    aero_power_W: 0.25212197650806234
    damping_power_W: 0.0025472189438096008
    input_power_W: 0.2546408980490066
    rotation_amplitude_deg: 69.09839463277721
    alpha_midstroke_deg: 24.623466766868717
    flip_phase_deg: -19.963358503715718
    flip_duration: 0.14
    floquet_multipliers:
    - [0.46550244551351583, 0.0]
    - [0.14506140413505406, 0.0]
    - [0.005679330056593932, 0.0]
    - [1.9468434222192716e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011112670070741609}
  stable: true
  collocation_multipliers:
  - [0.46550244551351583, 0.0]
  - [0.14506140413505406, 0.0]
  - [0.005679330056593932, 0.0]
  - [1.9468434222192716e-09, 0.0]
  arclength: 35.927934568764876
  newton_iterations: 6
- parameter: 10.857659965521261
  frequency_hz: 10.8576599655
  initial_state: [-0.28858337085904506, -1.1602848826908803, 93.73021197215216, 26.05407577685594]
  metrics:
    stroke_amplitude_deg: 84.58834544305616
    mean_lift_N: 0.05809321792201359
    mean_lift_gf: 5.923859617913721
    mean_drag_N: 0.03208771362937088
    lift_to_drag: 1.810450522995165
    lift_coefficient: 1.3066054683962034
    aero_power_W: 0.2510703304271149
    damping_power_W: 0.002550765740176677
    input_power_W: 0.2536210942850897
    rotation_amplitude_deg: 69.092842353107
    alpha_midstroke_deg: 24.657396557448774
    flip_phase_deg: -19.980637087040996
    flip_duration: 0.14025
    floquet_multipliers:
    - [0.5114095645229902, 0.0]
    - [0.1423576501533796, 0.0]
    - [0.0006956290699487508, 0.0]
    - [1.613373698182633e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.421314336742116e-09}
  stable: true
  collocation_multipliers:
  - [0.5114095645229902, 0.0]
  - [0.1423576501533796, 0.0]
  - [0.0006956290699487508, 0.0]
  - [1.613373698182633e-08, 0.0]
  arclength: 36.21871671992311
  newton_iterations: 6
- parameter: 10.879485692532292
  frequency_hz: 10.8794856925
  initial_state: [-0.3028319420371622, -1.1596925198078438, 94.05804892783046, -31.57667843660067]
  metrics:
    stroke_amplitude_deg: 84.27891323721958
    mean_lift_N: 0.05788755978888738
    mean_lift_gf: 5.9028883246457635
    mean_drag_N: 0.03200168995828476
    lift_to_drag: 1.8088907137199846
    lift_coefficient: 1.306300909806877
    aero_power_W: 0.249990133681462
    damping_power_W: 0.0025556424199503778
    input_power_W: 0.2525621716051809
    rotation_amplitude_deg: 69.08981474740959
    alpha_midstroke_deg: 24.62073301976452
    flip_phase_deg: -20.021063936801013
    flip_duration: 0.14025
    floquet_multipliers:
    - [0.6690867591165461, 0.0]
    - [0.13896244860023355, 0.0]
    - [0.0019707652242787373, 0.0]
    - [4.937009679084506e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.491670413001818e-05}
  stable: true
  collocation_multipliers:
  - [0.6690867591165461, 0.0]
  - [0.13896244860023355, 0.0]
  - [0.0019707652242787373, 0.0]
  - [4.937009679084506e-09, 0.0]
  arclength: 36.50949887108134
  newton_iterations: 6
- parameter: 10.900280093715084
  frequency_hz: 10.9002800937
  initial_state: [-0.31677296443848946, -1.1473607023680854, 94.16139341556179, -76.56498458987006]
  metrics:
    stroke_amplitude_deg: 83.97211497865884
    mean_lift_N: 0.05765394557803415
    mean_lift_gf: 5.879066304806856
    mean_drag_N: 0.031897565959076994
    lift_to_drag: 1.8074716312837578
    lift_coefficient: 1.3055578067232114
    aero_power_W: 0.2488861409617394
    damping_power_W: 0.002563566411659652
    input_power_W: 0.2514609301567078
    rotation_amplitude_deg: 69.09451487024337
    alpha_midstroke_deg: 24.689858183835376
    flip_phase_deg: -20.11108419062215
    flip_duration: 0.14
    floquet_multipliers:
    - [0.5080227990790331, 0.0]
    - [0.13525529005141315, 0.0]
    - [0.011853065959427287, 0.0]
    - [1.2173444283143845e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.463032607789504e-05}
  stable: true
  collocation_multipliers:
  - [0.5080227990790331, 0.0]
  - [0.13525529005141315, 0.0]
  - [0.011853065959427287, 0.0]
  - [1.2173444283143845e-09, 0.0]
  arclength: 36.800281022239574
  newton_iterations: 6
- parameter: 10.91726516772901
  frequency_hz: 10.9172651677
  initial_state: [-0.3284469616557447, -1.1307982872737308, 93.82813042835218, -81.74588631899302]
  metrics:
    stroke_amplitude_deg: 83.72109021674785
    mean_lift_N: 0.05741922686663205
    mean_lift_gf: 5.855131657256254
    mean_drag_N: 0.03177433916624352
    lift_to_drag: 1.8070942897101443
    lift_coefficient: 1.3039845435976885
    aero_power_W: 0.24794307940447427
    damping_power_W: 0.002574699424626282
    input_power_W: 0.25052730544419305
    rotation_amplitude_deg: 69.10132994592006
    alpha_midstroke_deg: 24.70700258414311
    flip_phase_deg: -20.28659193425765
    flip_duration: 0.139
    floquet_multipliers:
    - [0.39443959413135254, 0.0]
    - [0.10169258839608608, 0.0]
    - [0.06410390757683028, 0.0]
    - [4.1774035169098393e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.802625456576901e-05}
  stable: true
  collocation_multipliers:
  - [0.39443959413135254, 0.0]
  - [0.10169258839608608, 0.0]
  - [0.06410390757683028, 0.0]
  - [4.1774035169098393e-10, 0.0]
  arclength: 37.09106317339781
  newton_iterations: 7
- parameter: 10.925555336545115
  frequency_hz: 10.9255553365
  initial_state: [-0.33436665481621136, -1.121716681044363, 93.54591238564295, -76.81208125872425]
  metrics:
    stroke_amplitude_deg: 83.58663414364119
    mean_lift_N: 0.057273233738786455
    mean_lift_gf: 5.840244501311504
    mean_drag_N: 0.03169651477695416
    lift_to_drag: 1.8069252768581536
    lift_coefficient: 1.3028774245606918
    aero_power_W: 0.24743878932455396
    damping_power_W: 0.0025825694002101587
    input_power_W: 0.2500073460660788
    rotation_amplitude_deg: 69.1111593821401
    alpha_midstroke_deg: 24.652356116917097
    flip_phase_deg: -20.42169395795688
    flip_duration: 0.1385
    floquet_multipliers:
    - [0.2314364374449125, 0.0]
    - [0.10787709039890934, 0.0]
    - [0.0005649732374851173, 0.0]
    - [7.902809919429877e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.604898778310957e-05}
  stable: true
  collocation_multipliers:
  - [0.2314364374449125, 0.0]
  - [0.10787709039890934, 0.0]
  - [0.0005649732374851173, 0.0]
  - [7.902809919429877e-08, 0.0]
  arclength: 37.26553246409275
  newton_iterations: 5
- parameter: 10.940012961503191
  frequency_hz: 10.9400129615
  initial_state: [-0.343743623578259, -1.1100225981453469, 93.12071969742208, -69.2976189967825]
  metrics:
    stroke_amplitude_deg: 83.35732484439646
    mean_lift_N: 0.05707828833567169
    mean_lift_gf: 5.820365602491339
    mean_drag_N: 0.03160194447951302
    lift_to_drag: 1.8061638065554648
    lift_coefficient: 1.3021478614711146
    aero_power_W: 0.2465530940541771
    damping_power_W: 0.0025877013428255735
    input_power_W: 0.2491353452528829
    rotation_amplitude_deg: 69.11039239846914
    alpha_midstroke_deg: 24.67930267373052
    flip_phase_deg: -20.529820514864372
    flip_duration: 0.13825
    floquet_multipliers:
    - [0.40979272688917423, 0.0]
    - [0.16007248236979235, 0.0]
    - [0.001137805096241302, 0.0]
    - [1.6631012006195314e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.187623805148826e-05}
  stable: true
  collocation_multipliers:
  - [0.40979272688917423, 0.0]
  - [0.16007248236979235, 0.0]
  - [0.001137805096241302, 0.0]
  - [1.6631012006195314e-08, 0.0]
  arclength: 37.49234254199617
  newton_iterations: 5
- parameter: 10.962618223768676
  frequency_hz: 10.9626182238
  initial_state: [-0.3576926269458709, -1.096339381306531, 92.4898377326101, -58.16501755334583]
  metrics:
    stroke_amplitude_deg: 82.98773890793045
    mean_lift_N: 0.05682084660186527
    mean_lift_gf: 5.794113851505383
    mean_drag_N: 0.031500960478985596
    lift_to_drag: 1.8037814002455785
    lift_coefficient: 1.3024582999225183
    aero_power_W: 0.24511739364813723
    damping_power_W: 0.0025885374445840407
    input_power_W: 0.24771021511503766
    rotation_amplitude_deg: 69.10398396862749
    alpha_midstroke_deg: 24.680958939176882
    flip_phase_deg: -20.547802155468826
    flip_duration: 0.13925
    floquet_multipliers:
    - [0.4239079516016399, 0.0]
    - [0.16288468880202692, 0.0]
    - [0.010545637324292197, 0.0]
    - [1.8725581407952613e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7294491930419188e-05}
  stable: true
  collocation_multipliers:
  - [0.4239079516016399, 0.0]
  - [0.16288468880202692, 0.0]
  - [0.010545637324292197, 0.0]
  - [1.8725581407952613e-09, 0.0]
  arclength: 37.78719564327062
  newton_iterations: 6
- parameter: 10.986459534534788
  frequency_hz: 10.9864595345
  initial_state: [-0.3721186904746717, -1.084668108652456, 91.80040300074927, -45.6655480270889]
  metrics:
    stroke_amplitude_deg: 82.57524176834472
    mean_lift_N: 0.05654456513555921
    mean_lift_gf: 5.765940982451623
    mean_drag_N: 0.031407250000540676
    lift_to_drag: 1.8003666393773983
    lift_coefficient: 1.3034314953767108
    aero_power_W: 0.24349095221213735
    damping_power_W: 0.002586840475188883
    input_power_W: 0.24607469085676748
    rotation_amplitude_deg: 69.09170514375981
    alpha_midstroke_deg: 24.724252513610864
    flip_phase_deg: -20.505897601605742
    flip_duration: 0.1405
    floquet_multipliers:
    - [0.38911982098243586, 0.0]
    - [0.16710185930074284, 0.0]
    - [0.016349893102937604, 0.0]
    - [1.4324794781107513e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2605240091754673e-05}
  stable: true
  collocation_multipliers:
  - [0.38911982098243586, 0.0]
  - [0.16710185930074284, 0.0]
  - [0.016349893102937604, 0.0]
  - [1.4324794781107513e-09, 0.0]
  arclength: 38.08204874454507
  newton_iterations: 6
- parameter: 11.010479800739695
  frequency_hz: 11.0104798007
  initial_state: [-0.38642942740634684, -1.0762763673398223, 91.11493181885977, -32.186864780242054]
  metrics:
    stroke_amplitude_deg: 82.1651349755949
    mean_lift_N: 0.056265936292487356
    mean_lift_gf: 5.737528747583258
    mean_drag_N: 0.03130999811353179
    lift_to_drag: 1.7970597151895045
    lift_coefficient: 1.304278953156478
    aero_power_W: 0.24183344236927168
    damping_power_W: 0.002585571804444153
    input_power_W: 0.2444102313633117
    rotation_amplitude_deg: 69.08743026650505
    alpha_midstroke_deg: 24.743756612391458
    flip_phase_deg: -20.461996840101616
    flip_duration: 0.14150000000000001
    floquet_multipliers:
    - [0.43307032996587463, 0.0]
    - [0.1586382229846216, 0.0]
    - [0.03976241003841658, 0.0]
    - [5.875353490193302e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.5934708441414804e-05}
  stable: true
  collocation_multipliers:
  - [0.43307032996587463, 0.0]
  - [0.1586382229846216, 0.0]
  - [0.03976241003841658, 0.0]
  - [5.875353490193302e-10, 0.0]
  arclength: 38.37690184581952
  newton_iterations: 6
- parameter: 11.035034699124148
  frequency_hz: 11.0350346991
  initial_state: [-0.4007809451017867, -1.0706361381328962, 90.40299154567496, -17.424483161082886]
  metrics:
    stroke_amplitude_deg: 81.7373155733404
    mean_lift_N: 0.05596938457036136
    mean_lift_gf: 5.707288887679417
    mean_drag_N: 0.0312028444021383
    lift_to_drag: 1.7937270028666308
    lift_coefficient: 1.3051936599593397
    aero_power_W: 0.24005000868594084
    damping_power_W: 0.0025835736244108755
    input_power_W: 0.242634154948714
    rotation_amplitude_deg: 69.07354199686358
    alpha_midstroke_deg: 24.726567467507202
    flip_phase_deg: -20.41104904983797
    flip_duration: 0.14275000000000002
    floquet_multipliers:
    - [0.47580575067803554, 0.0]
    - [0.15925144584832515, 0.0]
    - [0.007564748083971855, 0.0]
    - [3.317481183806088e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.360089668297255e-06}
  stable: true
  collocation_multipliers:
  - [0.47580575067803554, 0.0]
  - [0.15925144584832515, 0.0]
  - [0.007564748083971855, 0.0]
  - [3.317481183806088e-09, 0.0]
  arclength: 38.671754947093966
  newton_iterations: 6
- parameter: 11.05919749673928
  frequency_hz: 11.0591974967
  initial_state: [-0.41467440553931795, -1.0685372635849737, 89.71199017257915, -1.8554130352020402]
  metrics:
    stroke_amplitude_deg: 81.32516036100469
    mean_lift_N: 0.05567112286189069
    mean_lift_gf: 5.676874657695613
    mean_drag_N: 0.03108763304696973
    lift_to_drag: 1.7907803652268481
    lift_coefficient: 1.3057062044616057
    aero_power_W: 0.23827952561749433
    damping_power_W: 0.002582688279300864
    input_power_W: 0.24088459756007446
    rotation_amplitude_deg: 69.0646398142028
    alpha_midstroke_deg: 24.75642198401929
    flip_phase_deg: -20.38366805996299
    flip_duration: 0.14350000000000002
    floquet_multipliers:
    - [0.49418733599953857, 0.0]
    - [0.15799403198204734, 0.0]
    - [0.015812304765456232, 0.0]
    - [1.5277678380606278e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.292276677711999e-05}
  stable: true
  collocation_multipliers:
  - [0.49418733599953857, 0.0]
  - [0.15799403198204734, 0.0]
  - [0.015812304765456232, 0.0]
  - [1.5277678380606278e-09, 0.0]
  arclength: 38.966608048368414
  newton_iterations: 6
- parameter: 11.082137494422936
  frequency_hz: 11.0821374944
  initial_state: [-0.42797621847848577, -1.0697100395635553, 88.9943215165209, 15.104767616165613]
  metrics:
    stroke_amplitude_deg: 80.90242723812173
    mean_lift_N: 0.055342345146532745
    mean_lift_gf: 5.64334866101398
    mean_drag_N: 0.030963331156828356
    lift_to_drag: 1.7873511369376054
    lift_coefficient: 1.3061707632335848
    aero_power_W: 0.23644611260481194
    damping_power_W: 0.002583655577594542
    input_power_W: 0.23903762477994236
    rotation_amplitude_deg: 69.05669039164461
    alpha_midstroke_deg: 24.761265953600294
    flip_phase_deg: -20.371253106048176
    flip_duration: 0.144
    floquet_multipliers:
    - [0.3949790436236067, 0.0]
    - [0.15762744391607475, 0.0]
    - [0.00021805450119927473, 0.0]
    - [1.658308318747024e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.28676188241039e-05}
  stable: true
  collocation_multipliers:
  - [0.3949790436236067, 0.0]
  - [0.15762744391607475, 0.0]
  - [0.00021805450119927473, 0.0]
  - [1.658308318747024e-07, 0.0]
  arclength: 39.26146114964286
  newton_iterations: 6
- parameter: 11.104030112344374
  frequency_hz: 11.1040301123
  initial_state: [-0.44046211275737485, -1.0747370699551215, 88.33789894223311, 32.44665228419665]
  metrics:
    stroke_amplitude_deg: 80.51891666487315
    mean_lift_N: 0.055023199083233915
    mean_lift_gf: 5.61080481950859
    mean_drag_N: 0.030823361875804645
    lift_to_drag: 1.785113489726939
    lift_coefficient: 1.305874075495708
    aero_power_W: 0.23471467326853487
    damping_power_W: 0.0025868248337423076
    input_power_W: 0.23732626348428143
    rotation_amplitude_deg: 69.05104594563693
    alpha_midstroke_deg: 24.726784958727926
    flip_phase_deg: -20.415047904071344
    flip_duration: 0.144
    floquet_multipliers:
    - [0.6105186633738366, 0.0]
    - [0.14796463187379036, 0.0]
    - [0.004398707417661501, 0.0]
    - [6.58678082738802e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010435162817910872}
  stable: true
  collocation_multipliers:
  - [0.6105186633738366, 0.0]
  - [0.14796463187379036, 0.0]
  - [0.004398707417661501, 0.0]
  - [6.58678082738802e-09, 0.0]
  arclength: 39.55631425091731
  newton_iterations: 6
- parameter: 11.398883213618824
  frequency_hz: 11.3988832136
  initial_state: [-0.5846246276469828, -1.0016674091561741, 80.52007021134959, -97.76715647433662]
  metrics:
    stroke_amplitude_deg: 74.32167864482955
    mean_lift_N: 0.049478874084132915
    mean_lift_gf: 5.0454410103483776
    mean_drag_N: 0.028464728187403983
    lift_to_drag: 1.738252118846087
    lift_coefficient: 1.3079066592993673
    aero_power_W: 0.20512851263978732
    damping_power_W: 0.002585827415714066
    input_power_W: 0.20771151446367092
    rotation_amplitude_deg: 68.9313845504035
    alpha_midstroke_deg: 24.562811693428955
    flip_phase_deg: -21.037809128981188
    flip_duration: 0.15150000000000002
    floquet_multipliers:
    - [0.40070505840039095, 0.0]
    - [0.20771487742613523, 0.0]
    - [0.021345562018918664, 0.0]
    - [8.078571450611181e-09, 0.0]
    stable: true
    periodicity_residual: 0.00017210384666041246
  verification: {status: verified, energy_balance_error: -1.3603443399661636e-05}
  stable: true
  collocation_multipliers:
  - [0.4681865499373481, 0.0]
  - [0.21175906910587525, 0.0]
  - [0.12570088465079812, 0.0]
  - [1.1476751359884538e-09, 0.0]
  arclength: 39.85116735219176
  newton_iterations: 3
- parameter: 11.415955509084778
  frequency_hz: 11.4159555091
  initial_state: [-0.5913466968182672, -0.9873734078798336, 79.78923353139406, -91.49945184574932]
  metrics:
    stroke_amplitude_deg: 73.93454587163514
    mean_lift_N: 0.04914288755432272
    mean_lift_gf: 5.011179919169413
    mean_drag_N: 0.028330586514856117
    lift_to_drag: 1.7346230205489377
    lift_coefficient: 1.308741542254591
    aero_power_W: 0.2031993457527287
    damping_power_W: 0.002581529601933511
    input_power_W: 0.205786835052335
    rotation_amplitude_deg: 68.91499590925797
    alpha_midstroke_deg: 24.556875507229464
    flip_phase_deg: -20.991957373304153
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.37847031924478225, 0.0]
    - [0.1959430907679354, 0.0]
    - [0.01059607779266998, 0.0]
    - [2.0582388219510772e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.89605390514117e-05}
  stable: true
  collocation_multipliers:
  - [0.37847031924478225, 0.0]
  - [0.1959430907679354, 0.0]
  - [0.01059607779266998, 0.0]
  - [2.0582388219510772e-08, 0.0]
  arclength: 40.04282186802015
  newton_iterations: 5
- parameter: 11.43523906871771
  frequency_hz: 11.4352390687
  initial_state: [-0.5989248943902745, -0.9716737675105876, 78.95379958387328, -83.47304256911951]
  metrics:
    stroke_amplitude_deg: 73.49634085978458
    mean_lift_N: 0.04873687803527207
    mean_lift_gf: 4.96977847024948
    mean_drag_N: 0.028158428786833573
    lift_to_drag: 1.7308095705276227
    lift_coefficient: 1.3090262178893315
    aero_power_W: 0.2009907955895933
    damping_power_W: 0.0025801755457627897
    input_power_W: 0.20357754705610426
    rotation_amplitude_deg: 68.90542797530848
    alpha_midstroke_deg: 24.532235201051787
    flip_phase_deg: -20.99348568801079
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.5612208846247513, 0.0]
    - [0.1797179476921299, 0.0]
    - [0.00020281848376798635, 0.0]
    - [8.65813135306888e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.230179773393708e-05}
  stable: true
  collocation_multipliers:
  - [0.5612208846247513, 0.0]
  - [0.1797179476921299, 0.0]
  - [0.00020281848376798635, 0.0]
  - [8.65813135306888e-07, 0.0]
  arclength: 40.29197273859706
  newton_iterations: 5
- parameter: 11.44550867673682
  frequency_hz: 11.4455086767
  initial_state: [-0.6031408380382108, -0.9625290305845621, 78.48450249462448, -78.282158171076]
  metrics:
    stroke_amplitude_deg: 73.26116552243018
    mean_lift_N: 0.04849191413917062
    mean_lift_gf: 4.944799104604591
    mean_drag_N: 0.028042723950288
    lift_to_drag: 1.7292155435803376
    lift_coefficient: 1.3084708548724062
    aero_power_W: 0.19976527338029382
    damping_power_W: 0.0025824418098303824
    input_power_W: 0.2023596659996978
    rotation_amplitude_deg: 68.89808329646
    alpha_midstroke_deg: 24.52315060615178
    flip_phase_deg: -21.055383638603768
    flip_duration: 0.15175000000000002
    floquet_multipliers:
    - [0.6291180897122142, 0.0]
    - [0.15003012023785442, 0.0]
    - [0.04066371090475159, 0.0]
    - [5.03142037092487e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.905727069943323e-05}
  stable: true
  collocation_multipliers:
  - [0.6291180897122142, 0.0]
  - [0.15003012023785442, 0.0]
  - [0.04066371090475159, 0.0]
  - [5.03142037092487e-09, 0.0]
  arclength: 40.453920804472055
  newton_iterations: 4
- parameter: 11.455833070485001
  frequency_hz: 11.4558330705
  initial_state: [-0.6077981235274835, -0.9514421564988007, 77.98103023822652, -71.19292892934631]
  metrics:
    stroke_amplitude_deg: 73.02767159778078
    mean_lift_N: 0.04818882740178676
    mean_lift_gf: 4.913892858599701
    mean_drag_N: 0.027875749329804057
    lift_to_drag: 1.728700700801053
    lift_coefficient: 1.306263129444283
    aero_power_W: 0.1984842724985804
    damping_power_W: 0.0025917462225520946
    input_power_W: 0.20109270731429513
    rotation_amplitude_deg: 68.9039260487676
    alpha_midstroke_deg: 24.56742212783322
    flip_phase_deg: -21.265026217613705
    flip_duration: 0.15025
    floquet_multipliers:
    - [0.6207664033191692, 0.0]
    - [0.12285176842239574, 0.10535167602712996]
    - [0.12285176842239574, -0.10535167602712996]
    - [1.30996219219595e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.298954937515828e-05}
  stable: true
  collocation_multipliers:
  - [0.6207664033191692, 0.0]
  - [0.12285176842239574, 0.10535167602712996]
  - [0.12285176842239574, -0.10535167602712996]
  - [1.30996219219595e-09, 0.0]
  arclength: 40.66445329010954
  newton_iterations: 5
- parameter: 11.460626217713742
  frequency_hz: 11.4606262177
  initial_state: [-0.6108694139453041, -0.9389004523127895, 77.60969519367467, -61.88281943044688]
  metrics:
    stroke_amplitude_deg: 72.88919572257954
    mean_lift_N: 0.04784211121865802
    mean_lift_gf: 4.8785376472758815
    mean_drag_N: 0.027636086244535583
    lift_to_drag: 1.7311464002294366
    lift_coefficient: 1.300708248216751
    aero_power_W: 0.1976657292956453
    damping_power_W: 0.0026151601327733015
    input_power_W: 0.20027198409024405
    rotation_amplitude_deg: 68.92977806111617
    alpha_midstroke_deg: 24.562095454752132
    flip_phase_deg: -21.841603517921747
    flip_duration: 0.14725000000000002
    floquet_multipliers:
    - [0.49851540722032683, 0.0]
    - [0.25996367437535267, 0.0]
    - [0.023623655488302978, 0.0]
    - [7.957791047345587e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.4466220350313744e-05}
  stable: true
  collocation_multipliers:
  - [0.49851540722032683, 0.0]
  - [0.25996367437535267, 0.0]
  - [0.023623655488302978, 0.0]
  - [7.957791047345587e-09, 0.0]
  arclength: 40.93814552143828
  newton_iterations: 8
- parameter: 11.473830247163143
  frequency_hz: 11.4738302472
  initial_state: [-0.6149310946872851, -0.9322883096332388, 77.050203064815, -55.71661278128632]
  metrics:
    stroke_amplitude_deg: 72.57525061347242
    mean_lift_N: 0.04757175458905291
    mean_lift_gf: 4.850968943426441
    mean_drag_N: 0.027525151771566173
    lift_to_drag: 1.7283012636535262
    lift_coefficient: 1.3015708451968502
    aero_power_W: 0.19615309160433017
    damping_power_W: 0.0026092717169335865
    input_power_W: 0.19876535356230068
    rotation_amplitude_deg: 68.91645103452748
    alpha_midstroke_deg: 24.587037959706905
    flip_phase_deg: -21.83925900028359
    flip_duration: 0.14825
    floquet_multipliers:
    - [0.33024727136735277, 0.08711924107065418]
    - [0.33024727136735277, -0.08711924107065418]
    - [0.11069798045150826, 0.0]
    - [2.037453734362238e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5044075757344185e-05}
  stable: true
  collocation_multipliers:
  - [0.33024727136735277, 0.08711924107065418]
  - [0.33024727136735277, -0.08711924107065418]
  - [0.11069798045150826, 0.0]
  - [2.037453734362238e-09, 0.0]
  arclength: 41.10236086023552
  newton_iterations: 4
- parameter: 11.496205764399127
  frequency_hz: 11.4962057644
  initial_state: [-0.6214382693814264, -0.9238667220329098, 76.1119220327545, -46.52472194133835]
  metrics:
    stroke_amplitude_deg: 72.03771237982095
    mean_lift_N: 0.047150087297004345
    mean_lift_gf: 4.807970846007999
    mean_drag_N: 0.02737449530903665
    lift_to_drag: 1.7224093728383565
    lift_coefficient: 1.3042660494812408
    aero_power_W: 0.19358621069540066
    damping_power_W: 0.0025951572000799464
    input_power_W: 0.19619716216639504
    rotation_amplitude_deg: 68.89075573785135
    alpha_midstroke_deg: 24.639941188940917
    flip_phase_deg: -21.703082759977903
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.35298973929906174, 0.0]
    - [0.24082995829610926, 0.0]
    - [0.053623396315627535, 0.0]
    - [5.970755560826496e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.050203550365886e-05}
  stable: true
  collocation_multipliers:
  - [0.35298973929906174, 0.0]
  - [0.24082995829610926, 0.0]
  - [0.053623396315627535, 0.0]
  - [5.970755560826496e-09, 0.0]
  arclength: 41.315840800671936
  newton_iterations: 7
- parameter: 11.508534833872998
  frequency_hz: 11.5085348339
  initial_state: [-0.6248960105642131, -0.9198455787352585, 75.58403776028192, -41.47699553843703]
  metrics:
    stroke_amplitude_deg: 71.73399775098895
    mean_lift_N: 0.04691330227740535
    mean_lift_gf: 4.78382549366046
    mean_drag_N: 0.027294041874978157
    lift_to_drag: 1.718811105086388
    lift_coefficient: 1.305925592212312
    aero_power_W: 0.19214461621963425
    damping_power_W: 0.002587170542562851
    input_power_W: 0.19474652087308553
    rotation_amplitude_deg: 68.87848443648006
    alpha_midstroke_deg: 24.57540305642925
    flip_phase_deg: -21.61059213113888
    flip_duration: 0.15225
    floquet_multipliers:
    - [0.3239370710219016, 0.0]
    - [0.23743471959800647, 0.0]
    - [0.006800200663974487, 0.0]
    - [5.55260546005802e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.565789017628827e-05}
  stable: true
  collocation_multipliers:
  - [0.3239370710219016, 0.0]
  - [0.23743471959800647, 0.0]
  - [0.006800200663974487, 0.0]
  - [5.55260546005802e-08, 0.0]
  arclength: 41.44392876493379
  newton_iterations: 5
- parameter: 11.524941863682647
  frequency_hz: 11.5249418637
  initial_state: [-0.6294549084237839, -0.9145672483746908, 74.849225593839, -34.38159757732568]
  metrics:
    stroke_amplitude_deg: 71.31579032781491
    mean_lift_N: 0.04657782004270167
    mean_lift_gf: 4.749615826271119
    mean_drag_N: 0.027182638983919066
    lift_to_drag: 1.713513543341269
    lift_coefficient: 1.3081057185089007
    aero_power_W: 0.19016894906630238
    damping_power_W: 0.002577566751526065
    input_power_W: 0.19273842301577637
    rotation_amplitude_deg: 68.86145367398325
    alpha_midstroke_deg: 24.61471486676145
    flip_phase_deg: -21.487358813003144
    flip_duration: 0.15425
    floquet_multipliers:
    - [0.29786421920826006, 0.0]
    - [0.23278333631692624, 0.0]
    - [0.002742712734476925, 0.0]
    - [1.6214842434470607e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.198852478633254e-05}
  stable: true
  collocation_multipliers:
  - [0.29786421920826006, 0.0]
  - [0.23278333631692624, 0.0]
  - [0.002742712734476925, 0.0]
  - [1.6214842434470607e-07, 0.0]
  arclength: 41.61044311847419
  newton_iterations: 5
- parameter: 11.54949176869052
  frequency_hz: 11.5494917687
  initial_state: [-0.6361921369620859, -0.9093273175540078, 73.81238137362155, -23.585807501018095]
  metrics:
    stroke_amplitude_deg: 70.72861200218065
    mean_lift_N: 0.04609689367608366
    mean_lift_gf: 4.700574984942224
    mean_drag_N: 0.027002706926825236
    lift_to_drag: 1.7071212082922596
    lift_coefficient: 1.310594115162921
    aero_power_W: 0.18731027539304848
    damping_power_W: 0.002564938274936433
    input_power_W: 0.1898799851843931
    rotation_amplitude_deg: 68.83542567093264
    alpha_midstroke_deg: 24.600677723264905
    flip_phase_deg: -21.337567116278173
    flip_duration: 0.1565
    floquet_multipliers:
    - [0.2988513778669084, 0.0]
    - [0.2133483942772853, 0.0]
    - [0.0005714931633131311, 0.0]
    - [9.623282795700054e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5129117234580153e-05}
  stable: true
  collocation_multipliers:
  - [0.2988513778669084, 0.0]
  - [0.2133483942772853, 0.0]
  - [0.0005714931633131311, 0.0]
  - [9.623282795700054e-07, 0.0]
  arclength: 41.82691177807671
  newton_iterations: 6
- parameter: 11.571297092750319
  frequency_hz: 11.5712970928
  initial_state: [-0.6422229948131362, -0.905909666880944, 72.8729341502138, -12.841953428063285]
  metrics:
    stroke_amplitude_deg: 70.2089237030242
    mean_lift_N: 0.04564156409058395
    mean_lift_gf: 4.654144288883967
    mean_drag_N: 0.02682091728762996
    lift_to_drag: 1.70171525459475
    lift_coefficient: 1.311971408804665
    aero_power_W: 0.1847282834450343
    damping_power_W: 0.002557197404285354
    input_power_W: 0.18730196222896667
    rotation_amplitude_deg: 68.81665902763523
    alpha_midstroke_deg: 24.623889523118606
    flip_phase_deg: -21.257330444111552
    flip_duration: 0.1575
    floquet_multipliers:
    - [0.4294695639468564, 0.0]
    - [0.24565627983922633, 0.0]
    - [0.015814513271253126, 0.0]
    - [2.640903039398537e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.799363045037232e-05}
  stable: true
  collocation_multipliers:
  - [0.4294695639468564, 0.0]
  - [0.24565627983922633, 0.0]
  - [0.015814513271253126, 0.0]
  - [2.640903039398537e-08, 0.0]
  arclength: 42.04338043767924
  newton_iterations: 6
- parameter: 11.588707302951311
  frequency_hz: 11.588707303
  initial_state: [-0.6471183591069982, -0.9043227927318075, 72.09691333149101, -2.8883178311110598]
  metrics:
    stroke_amplitude_deg: 69.7876135001069
    mean_lift_N: 0.045241780608413815
    mean_lift_gf: 4.613377719039001
    mean_drag_N: 0.02664873479201788
    lift_to_drag: 1.6977083888412268
    lift_coefficient: 1.3122771846070205
    aero_power_W: 0.18259904465026086
    damping_power_W: 0.0025548965797160205
    input_power_W: 0.18517342351642016
    rotation_amplitude_deg: 68.80243110222413
    alpha_midstroke_deg: 24.63322773400928
    flip_phase_deg: -21.25617747907363
    flip_duration: 0.1575
    floquet_multipliers:
    - [0.3176832896487651, 0.0]
    - [0.21129981323043528, 0.0]
    - [1.4639056984708432e-05, 2.2942690541244298e-05]
    - [1.4639056984708432e-05, -2.2942690541244298e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010521102906298622}
  stable: true
  collocation_multipliers:
  - [0.3176832896487651, 0.0]
  - [0.21129981323043528, 0.0]
  - [1.4639056984708432e-05, 2.2942690541244298e-05]
  - [1.4639056984708432e-05, -2.2942690541244298e-05]
  arclength: 42.259849097281766
  newton_iterations: 5
- parameter: 11.603566678586802
  frequency_hz: 11.6035666786
  initial_state: [-0.6518932104847535, -0.9041713670276117, 71.31818343384745, 10.742417724079141]
  metrics:
    stroke_amplitude_deg: 69.38326396995988
    mean_lift_N: 0.044752867257881856
    mean_lift_gf: 4.563522432011121
    mean_drag_N: 0.02640823771809604
    lift_to_drag: 1.6946555743556984
    lift_coefficient: 1.309908557261864
    aero_power_W: 0.18050107489232792
    damping_power_W: 0.002566294039564946
    input_power_W: 0.18304260877745582
    rotation_amplitude_deg: 68.80376113799416
    alpha_midstroke_deg: 24.701945666006466
    flip_phase_deg: -21.49786561683897
    flip_duration: 0.155
    floquet_multipliers:
    - [0.5744389213705946, 0.0]
    - [0.10754664743918063, 0.09811938019832739]
    - [0.10754664743918063, -0.09811938019832739]
    - [4.557708526375101e-09, 0.0]
    stable: true
    periodicity_residual: 0.007304884460486116
  verification: {status: verified, energy_balance_error: -0.00013526989482077123}
  stable: true
  collocation_multipliers:
  - [1.8735381401702096, 0.0]
  - [0.12753617642736903, 0.09485955308321817]
  - [0.12753617642736903, -0.09485955308321817]
  - [1.2056951636040063e-09, 0.0]
  arclength: 42.54125835476505
  newton_iterations: 7
- parameter: 11.608839853477976
  frequency_hz: 11.6088398535
  initial_state: [-0.6542192196360929, -0.9065420142656686, 71.08336549916775, 19.198652376501915]
  metrics:
    stroke_amplitude_deg: 69.28458620303125
    mean_lift_N: 0.04453708771296144
    mean_lift_gf: 4.541519041972686
    mean_drag_N: 0.02624996106457958
    lift_to_drag: 1.6966534770620145
    lift_coefficient: 1.3061212373094686
    aero_power_W: 0.179805557818364
    damping_power_W: 0.0025789957094183857
    input_power_W: 0.18240165098570835
    rotation_amplitude_deg: 68.812374807759
    alpha_midstroke_deg: 24.665664542124244
    flip_phase_deg: -21.82358862384157
    flip_duration: 0.15275
    floquet_multipliers:
    - [1.0637327667861356, 0.0]
    - [0.19027800356041857, 0.1656195012018152]
    - [0.19027800356041857, -0.1656195012018152]
    - [8.913247443341487e-10, 0.0]
    stable: false
    periodicity_residual: 0.00814537869114241
  verification: {status: verified, energy_balance_error: 9.373521475037662e-05}
  stable: false
  collocation_multipliers:
  - [0.49732669431343346, 0.0]
  - [0.20336831733196742, 0.22260793518367103]
  - [0.20336831733196742, -0.22260793518367103]
  - [1.3319321069927328e-09, 0.0]
  arclength: 42.71010390925502
  newton_iterations: 6
- parameter: 11.6091030856928
  frequency_hz: 11.6091030857
  initial_state: [-0.6549867179372096, -0.9091316460558021, 70.9978974773336, 27.530474843263242]
  metrics:
    stroke_amplitude_deg: 69.25897413337599
    mean_lift_N: 0.04435046622715909
    mean_lift_gf: 4.522488946496417
    mean_drag_N: 0.026100066233590638
    lift_to_drag: 1.6992472674295473
    lift_coefficient: 1.3015513788435071
    aero_power_W: 0.17958234718954907
    damping_power_W: 0.0025961380239900257
    input_power_W: 0.18218094609118934
    rotation_amplitude_deg: 68.835016417349
    alpha_midstroke_deg: 24.678054686602746
    flip_phase_deg: -22.2771062253447
    flip_duration: 0.1505
    floquet_multipliers:
    - [0.8495049420534176, 0.0]
    - [0.255060211493648, 0.0]
    - [0.05855210480823216, 0.0]
    - [5.187332369628371e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3507876114621272e-05}
  stable: true
  collocation_multipliers:
  - [0.8495049420534176, 0.0]
  - [0.255060211493648, 0.0]
  - [0.05855210480823216, 0.0]
  - [5.187332369628371e-09, 0.0]
  arclength: 42.87894946374499
  newton_iterations: 6
- parameter: 11.623717780130281
  frequency_hz: 11.6237177801
  initial_state: [-0.6575512397193567, -0.9125519460176164, 70.38293087530234, 35.72031833573281]
  metrics:
    stroke_amplitude_deg: 68.88078871988914
    mean_lift_N: 0.04403075302176326
    mean_lift_gf: 4.48988727259189
    mean_drag_N: 0.02597355636226484
    lift_to_drag: 1.6952146409081064
    lift_coefficient: 1.3031138106310256
    aero_power_W: 0.17784507949278394
    damping_power_W: 0.002587151194505001
    input_power_W: 0.18043694998096693
    rotation_amplitude_deg: 68.81854066839153
    alpha_midstroke_deg: 24.70452208266568
    flip_phase_deg: -22.264747930030875
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.2985943586132811, 0.18888606349522846]
    - [0.2985943586132811, -0.18888606349522846]
    - [0.15412098102789915, 0.0]
    - [3.725357751898789e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.615480741880808e-05}
  stable: true
  collocation_multipliers:
  - [0.2985943586132811, 0.18888606349522846]
  - [0.2985943586132811, -0.18888606349522846]
  - [0.15412098102789915, 0.0]
  - [3.725357751898789e-09, 0.0]
  arclength: 43.04779501823496
  newton_iterations: 5
- parameter: 11.650013732698158
  frequency_hz: 11.6500137327
  initial_state: [-0.6620702941195789, -0.9187770571648176, 69.30720762669446, 47.405489393968345]
  metrics:
    stroke_amplitude_deg: 68.2236741961186
    mean_lift_N: 0.043525476596877985
    mean_lift_gf: 4.438363416342786
    mean_drag_N: 0.025798329359212367
    lift_to_drag: 1.6871432250838911
    lift_coefficient: 1.3071728604338801
    aero_power_W: 0.1748013976808038
    damping_power_W: 0.002566726944160599
    input_power_W: 0.177386038722126
    rotation_amplitude_deg: 68.78665606207626
    alpha_midstroke_deg: 24.706837794996208
    flip_phase_deg: -22.060844557384595
    flip_duration: 0.15600000000000003
    floquet_multipliers:
    - [0.2906603904463063, 0.1533369394526296]
    - [0.2906603904463063, -0.1533369394526296]
    - [0.19440304331028632, 0.0]
    - [4.007767799556497e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010098932977277562}
  stable: true
  collocation_multipliers:
  - [0.2906603904463063, 0.1533369394526296]
  - [0.2906603904463063, -0.1533369394526296]
  - [0.19440304331028632, 0.0]
  - [4.007767799556497e-09, 0.0]
  arclength: 43.267294239071916
  newton_iterations: 8
- parameter: 11.664786528051827
  frequency_hz: 11.6647865281
  initial_state: [-0.6644492042577861, -0.9227882472110338, 68.6893727053956, 53.890879735662466]
  metrics:
    stroke_amplitude_deg: 67.84543905804387
    mean_lift_N: 0.04323300768684235
    mean_lift_gf: 4.4085398874072546
    mean_drag_N: 0.0257011004892522
    lift_to_drag: 1.682146167434415
    lift_coefficient: 1.309583262662069
    aero_power_W: 0.1730643433348809
    damping_power_W: 0.002555521803095513
    input_power_W: 0.1756316201306878
    rotation_amplitude_deg: 68.76699930760837
    alpha_midstroke_deg: 24.73858074243288
    flip_phase_deg: -21.92982290639644
    flip_duration: 0.158
    floquet_multipliers:
    - [0.2844328031346801, 0.1765195227708008]
    - [0.2844328031346801, -0.1765195227708008]
    - [0.30931584778688265, 0.0]
    - [2.576626946669364e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.692981994153337e-05}
  stable: true
  collocation_multipliers:
  - [0.2844328031346801, 0.1765195227708008]
  - [0.2844328031346801, -0.1765195227708008]
  - [0.30931584778688265, 0.0]
  - [2.576626946669364e-09, 0.0]
  arclength: 43.39899377157409
  newton_iterations: 5
- parameter: 11.684875467644398
  frequency_hz: 11.6848754676
  initial_state: [-0.6677113630845848, -0.929500291860274, 67.86675661388625, 62.92600232652965]
  metrics:
    stroke_amplitude_deg: 67.34543018269802
    mean_lift_N: 0.04283758213757265
    mean_lift_gf: 4.368217703045652
    mean_drag_N: 0.02556061969140125
    lift_to_drag: 1.6759211104722738
    lift_coefficient: 1.3124207315093013
    aero_power_W: 0.17072797952196295
    damping_power_W: 0.002541715078556563
    input_power_W: 0.17328648397856308
    rotation_amplitude_deg: 68.74313165766634
    alpha_midstroke_deg: 24.706865321905223
    flip_phase_deg: -21.768214883364706
    flip_duration: 0.16050000000000003
    floquet_multipliers:
    - [0.30177026674507557, 0.1435516264803778]
    - [0.30177026674507557, -0.1435516264803778]
    - [0.091880029124807, 0.0]
    - [9.80847179436846e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.688798374863259e-05}
  stable: true
  collocation_multipliers:
  - [0.30177026674507557, 0.1435516264803778]
  - [0.30177026674507557, -0.1435516264803778]
  - [0.091880029124807, 0.0]
  - [9.80847179436846e-09, 0.0]
  arclength: 43.57020316382692
  newton_iterations: 6
- parameter: 11.702854388734947
  frequency_hz: 11.7028543887
  initial_state: [-0.6705432673353061, -0.936617059052262, 67.1158869400715, 71.51542128012514]
  metrics:
    stroke_amplitude_deg: 66.89021109408606
    mean_lift_N: 0.042465313168148264
    mean_lift_gf: 4.330256832674589
    mean_drag_N: 0.025425567247315428
    lift_to_drag: 1.6701815442340617
    lift_coefficient: 1.3147348242361963
    aero_power_W: 0.16859282088774674
    damping_power_W: 0.0025307594346121224
    input_power_W: 0.17113956793244525
    rotation_amplitude_deg: 68.72298245256714
    alpha_midstroke_deg: 24.723250028836144
    flip_phase_deg: -21.63558598457402
    flip_duration: 0.16225
    floquet_multipliers:
    - [0.29697686231502385, 0.0906486273709239]
    - [0.29697686231502385, -0.0906486273709239]
    - [0.01604718573889893, 0.0]
    - [6.99870093741684e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.341854884604624e-05}
  stable: true
  collocation_multipliers:
  - [0.29697686231502385, 0.0906486273709239]
  - [0.29697686231502385, -0.0906486273709239]
  - [0.01604718573889893, 0.0]
  - [6.99870093741684e-08, 0.0]
  arclength: 43.741412556079744
  newton_iterations: 5
- parameter: 11.724900308876766
  frequency_hz: 11.7249003089
  initial_state: [-0.674016775585966, -0.9476065291948541, 66.18422880829544, 83.20741038868613]
  metrics:
    stroke_amplitude_deg: 66.32843691251286
    mean_lift_N: 0.04198115768835186
    mean_lift_gf: 4.280886713439539
    mean_drag_N: 0.025240168412269604
    lift_to_drag: 1.6632677327122833
    lift_coefficient: 1.3168889042689031
    aero_power_W: 0.16592958103191896
    damping_power_W: 0.0025207656631400428
    input_power_W: 0.16845660103003982
    rotation_amplitude_deg: 68.69839787308548
    alpha_midstroke_deg: 24.792403720856456
    flip_phase_deg: -21.515984026640893
    flip_duration: 0.16375
    floquet_multipliers:
    - [0.27834690044764016, 0.055567898276011336]
    - [0.27834690044764016, -0.055567898276011336]
    - [0.0028224007291425433, 0.0]
    - [5.52449148844922e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.7127277545491566e-05}
  stable: true
  collocation_multipliers:
  - [0.27834690044764016, 0.055567898276011336]
  - [0.27834690044764016, -0.055567898276011336]
  - [0.0028224007291425433, 0.0]
  - [5.52449148844922e-07, 0.0]
  arclength: 43.96398476600842
  newton_iterations: 5
- parameter: 11.750203101639313
  frequency_hz: 11.7502031016
  initial_state: [-0.6783330274603148, -0.966498481727724, 65.11778715443621, 100.26151773159751]
  metrics:
    stroke_amplitude_deg: 65.69117382222913
    mean_lift_N: 0.04136429395013403
    mean_lift_gf: 4.21798411793365
    mean_drag_N: 0.02497016339979727
    lift_to_drag: 1.6565487893631432
    lift_coefficient: 1.3171444174591838
    aero_power_W: 0.1627945053711629
    damping_power_W: 0.002518083724990818
    input_power_W: 0.16531340944155393
    rotation_amplitude_deg: 68.68277822555523
    alpha_midstroke_deg: 24.81245159586806
    flip_phase_deg: -21.53513347518539
    flip_duration: 0.163
    floquet_multipliers:
    - [0.7618565181117387, 0.0]
    - [0.20917943403374623, 0.0]
    - [0.012901575224042405, 0.0]
    - [7.022517642212686e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.962364535144722e-06}
  stable: true
  collocation_multipliers:
  - [0.7618565181117387, 0.0]
  - [0.20917943403374623, 0.0]
  - [0.012901575224042405, 0.0]
  - [7.022517642212686e-08, 0.0]
  arclength: 44.253328638915704
  newton_iterations: 7
- parameter: 11.759499391452847
  frequency_hz: 11.7594993915
  initial_state: [-0.6802864108244948, -0.9793022533432741, 64.69944458020588, 110.86147511116154]
  metrics:
    stroke_amplitude_deg: 65.44230329268372
    mean_lift_N: 0.04105609779727907
    mean_lift_gf: 4.186556856549287
    mean_drag_N: 0.024809418702939682
    lift_to_drag: 1.6548593213276017
    lift_coefficient: 1.3152109617742962
    aero_power_W: 0.1614936653988378
    damping_power_W: 0.0025254243639906042
    input_power_W: 0.16401057935744756
    rotation_amplitude_deg: 68.68039149907649
    alpha_midstroke_deg: 24.775463942377396
    flip_phase_deg: -21.710546420811323
    flip_duration: 0.16100000000000003
    floquet_multipliers:
    - [0.19807243896615906, 0.0]
    - [0.07009628050996894, 0.062202355213567984]
    - [0.07009628050996894, -0.062202355213567984]
    - [9.240568856030308e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.188936844311642e-05}
  stable: true
  collocation_multipliers:
  - [0.19807243896615906, 0.0]
  - [0.07009628050996894, 0.062202355213567984]
  - [0.07009628050996894, -0.062202355213567984]
  - [9.240568856030308e-08, 0.0]
  arclength: 44.42693496266007
  newton_iterations: 6
- parameter: 11.763424579235705
  frequency_hz: 11.7634245792
  initial_state: [-0.6818245774591916, -0.9939531764150926, 64.52732857183936, 122.09926978528344]
  metrics:
    stroke_amplitude_deg: 65.33941167314323
    mean_lift_N: 0.04082199099626045
    mean_lift_gf: 4.162684606492579
    mean_drag_N: 0.02464944237223874
    lift_to_drag: 1.6561020074935215
    lift_coefficient: 1.3109579742721575
    aero_power_W: 0.16081803886803558
    damping_power_W: 0.0025407855672541727
    input_power_W: 0.16334939689550168
    rotation_amplitude_deg: 68.69377529708397
    alpha_midstroke_deg: 24.802227505997305
    flip_phase_deg: -22.069208822320363
    flip_duration: 0.15825000000000003
    floquet_multipliers:
    - [0.98368045534427, 0.0]
    - [0.1596428108553844, 0.19217597412758722]
    - [0.1596428108553844, -0.19217597412758722]
    - [2.801251872642138e-09, 0.0]
    stable: true
    periodicity_residual: 0.006109188986476827
  verification: {status: verified, energy_balance_error: -5.77139552838842e-05}
  stable: true
  collocation_multipliers:
  - [7.23880048382615, 0.0]
  - [0.1511227259449056, 0.1449745264021962]
  - [0.1511227259449056, -0.1449745264021962]
  - [5.435299292397693e-10, 0.0]
  arclength: 44.600541286404436
  newton_iterations: 5
- parameter: 11.876268689669544
  frequency_hz: 11.8762686897
  initial_state: [-0.6890018604089988, -1.1061016607955791, 60.366102093899315, 185.7832858579217]
  metrics:
    stroke_amplitude_deg: 62.475799474126774
    mean_lift_N: 0.03837817594110415
    mean_lift_gf: 3.9134848231663364
    mean_drag_N: 0.023663876809147263
    lift_to_drag: 1.6218042483330155
    lift_coefficient: 1.322553432384577
    aero_power_W: 0.1480804153144895
    damping_power_W: 0.002477402393935675
    input_power_W: 0.15056096721424334
    rotation_amplitude_deg: 68.58046474723886
    alpha_midstroke_deg: 24.867618333785654
    flip_phase_deg: -21.8644023502415
    flip_duration: 0.171
    floquet_multipliers:
    - [0.2937360613015427, 0.17328713868727474]
    - [0.2937360613015427, -0.17328713868727474]
    - [0.031011243553056393, 0.0]
    - [9.612676609898863e-08, 0.0]
    stable: true
    periodicity_residual: 0.0004679267582671677
  verification: {status: verified, energy_balance_error: 2.0918474930277965e-05}
  stable: true
  collocation_multipliers:
  - [0.29016645225564697, 0.20635582608706418]
  - [0.29016645225564697, -0.20635582608706418]
  - [0.08544206787637383, 0.0]
  - [3.2549236690881714e-08, 0.0]
  arclength: 44.71338539683828
  newton_iterations: 3
- parameter: 11.892505246371867
  frequency_hz: 11.8925052464
  initial_state: [-0.6898217283818012, -1.1231752146002216, 59.76777524958305, 193.65296010076216]
  metrics:
    stroke_amplitude_deg: 62.06493029914706
    mean_lift_N: 0.038031179797543536
    mean_lift_gf: 3.8781010638233786
    mean_drag_N: 0.023530405751166033
    lift_to_drag: 1.616256863554464
    lift_coefficient: 1.324381550248241
    aero_power_W: 0.14623894606119336
    damping_power_W: 0.0024695856576601935
    input_power_W: 0.14870316894124702
    rotation_amplitude_deg: 68.5631155213686
    alpha_midstroke_deg: 24.873477924712688
    flip_phase_deg: -21.767194512876916
    flip_duration: 0.17175
    floquet_multipliers:
    - [0.2953519117236299, 0.1589549468997438]
    - [0.2953519117236299, -0.1589549468997438]
    - [0.014222640570171587, 0.0]
    - [2.402230228111083e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.606364036973129e-05}
  stable: true
  collocation_multipliers:
  - [0.2953519117236299, 0.1589549468997438]
  - [0.2953519117236299, -0.1589549468997438]
  - [0.014222640570171587, 0.0]
  - [2.402230228111083e-07, 0.0]
  arclength: 44.86008274040227
  newton_iterations: 5
- parameter: 11.901849563860091
  frequency_hz: 11.9018495639
  initial_state: [-0.6903969065631287, -1.1345823391745304, 59.436517641392804, 198.74238660799722]
  metrics:
    stroke_amplitude_deg: 61.83510641507375
    mean_lift_N: 0.03782655001858072
    mean_lift_gf: 3.857234633496731
    mean_drag_N: 0.02344534450006066
    lift_to_drag: 1.6133928003695084
    lift_coefficient: 1.3249825725649764
    aero_power_W: 0.1451799573440014
    damping_power_W: 0.0024663725544679885
    input_power_W: 0.14764219606292417
    rotation_amplitude_deg: 68.55468702365418
    alpha_midstroke_deg: 24.939555085630744
    flip_phase_deg: -21.73685460307954
    flip_duration: 0.17200000000000001
    floquet_multipliers:
    - [0.32254432554009277, 0.17589949701334842]
    - [0.32254432554009277, -0.17589949701334842]
    - [0.018598854860772628, 0.0]
    - [1.6225193014921838e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.799901149849188e-05}
  stable: true
  collocation_multipliers:
  - [0.32254432554009277, 0.17589949701334842]
  - [0.32254432554009277, -0.17589949701334842]
  - [0.018598854860772628, 0.0]
  - [1.6225193014921838e-07, 0.0]
  arclength: 44.95543601371887
  newton_iterations: 4
- parameter: 11.913144442787889
  frequency_hz: 11.9131444428
  initial_state: [-0.6911160259333687, -1.150495389820505, 59.13537692002722, 197.61802255955448]
  metrics:
    stroke_amplitude_deg: 61.55064529741002
    mean_lift_N: 0.037559460441272036
    mean_lift_gf: 3.8299990762668226
    mean_drag_N: 0.023330174668335445
    lift_to_drag: 1.6099090973480406
    lift_coefficient: 1.3252990300164704
    aero_power_W: 0.14386030039138184
    damping_power_W: 0.002464533280648689
    input_power_W: 0.14631434028280818
    rotation_amplitude_deg: 68.54657045973838
    alpha_midstroke_deg: 24.893605974070883
    flip_phase_deg: -21.731869246740686
    flip_duration: 0.1715
    floquet_multipliers:
    - [0.25945042768094295, 0.10945738301514563]
    - [0.25945042768094295, -0.10945738301514563]
    - [-7.389065060068643e-05, 4.132596123499813e-06]
    - [-7.389065060068643e-05, -4.132596123499813e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.171811868929433e-05}
  stable: true
  collocation_multipliers:
  - [0.25945042768094295, 0.10945738301514563]
  - [0.25945042768094295, -0.10945738301514563]
  - [-7.389065060068643e-05, 4.132596123499813e-06]
  - [-7.389065060068643e-05, -4.132596123499813e-06]
  arclength: 45.07939526903044
  newton_iterations: 5
- parameter: 11.92611444506277
  frequency_hz: 11.9261144451
  initial_state: [-0.6923080151103547, -1.1711608891646264, 59.13481070236889, 168.74740109546713]
  metrics:
    stroke_amplitude_deg: 61.24319981928125
    mean_lift_N: 0.03724096847020097
    mean_lift_gf: 3.797521933606376
    mean_drag_N: 0.023172405425939298
    lift_to_drag: 1.6071257077400025
    lift_coefficient: 1.3244020533643226
    aero_power_W: 0.14234443493910312
    damping_power_W: 0.002465694714926623
    input_power_W: 0.14481856472833943
    rotation_amplitude_deg: 68.53675009701689
    alpha_midstroke_deg: 24.96556629471947
    flip_phase_deg: -21.808404141111332
    flip_duration: 0.17025
    floquet_multipliers:
    - [0.18507502924669283, 0.09356150127742369]
    - [0.18507502924669283, -0.09356150127742369]
    - [-0.00010025922219171098, 1.7567422939584877e-05]
    - [-0.00010025922219171098, -1.7567422939584877e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.82458079563674e-05}
  stable: true
  collocation_multipliers:
  - [0.18507502924669283, 0.09356150127742369]
  - [0.18507502924669283, -0.09356150127742369]
  - [-0.00010025922219171098, 1.7567422939584877e-05]
  - [-0.00010025922219171098, -1.7567422939584877e-05]
  arclength: 45.24054230093549
  newton_iterations: 5
- parameter: 11.933041769396132
  frequency_hz: 11.9330417694
  initial_state: [-0.6931795372290841, -1.183043935123898, 59.36284040061089, 130.96347460894452]
  metrics:
    stroke_amplitude_deg: 61.07993301160859
    mean_lift_N: 0.03704518407594044
    mean_lift_gf: 3.777557481498824
    mean_drag_N: 0.02306467188988505
    lift_to_drag: 1.6061439873413725
    lift_coefficient: 1.322954483701214
    aero_power_W: 0.1414923946414269
    damping_power_W: 0.002469392207772595
    input_power_W: 0.14398453886751678
    rotation_amplitude_deg: 68.53407349567539
    alpha_midstroke_deg: 24.966422124043973
    flip_phase_deg: -21.920933472088738
    flip_duration: 0.16875
    floquet_multipliers:
    - [0.4776810057736999, 0.0]
    - [0.10498471828935796, 0.046187765826308236]
    - [0.10498471828935796, -0.046187765826308236]
    - [8.186769678261634e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00015801709333673858}
  stable: true
  collocation_multipliers:
  - [0.4776810057736999, 0.0]
  - [0.10498471828935796, 0.046187765826308236]
  - [0.10498471828935796, -0.046187765826308236]
  - [8.186769678261634e-08, 0.0]
  arclength: 45.34528787167377
  newton_iterations: 6
- parameter: 12.037787340134411
  frequency_hz: 12.0377873401
  initial_state: [-0.6935955184154182, -1.1055119005894118, 59.21006071277496, -223.68816096465457]
  metrics:
    stroke_amplitude_deg: 58.46656108451584
    mean_lift_N: 0.03467584352342652
    mean_lift_gf: 3.5359519839523714
    mean_drag_N: 0.0220149955635524
    lift_to_drag: 1.5751010906781728
    lift_coefficient: 1.328101208840724
    aero_power_W: 0.13057743076511819
    damping_power_W: 0.002431692582106091
    input_power_W: 0.13300687169568412
    rotation_amplitude_deg: 68.45223907447553
    alpha_midstroke_deg: 24.412110943363274
    flip_phase_deg: -22.426007029686435
    flip_duration: 0.17825000000000002
    floquet_multipliers:
    - [0.27191564926726, 0.2498770011535409]
    - [0.27191564926726, -0.2498770011535409]
    - [0.05377304056367769, 0.0]
    - [1.4270386318445483e-07, 0.0]
    stable: true
    periodicity_residual: 6.057459274407192e-05
  verification: {status: verified, energy_balance_error: -1.6928836168011914e-05}
  stable: true
  collocation_multipliers:
  - [0.27798471885585607, 0.23897117871535203]
  - [0.27798471885585607, -0.23897117871535203]
  - [0.04667589661759061, 0.0]
  - [1.694894046665033e-07, 0.0]
  arclength: 45.45003344241205
  newton_iterations: 2
- parameter: 12.057985071439232
  frequency_hz: 12.0579850714
  initial_state: [-0.69308403227826, -1.0885981963862827, 58.46921859589107, -224.05467129577212]
  metrics:
    stroke_amplitude_deg: 57.99087208923495
    mean_lift_N: 0.03431753876375933
    mean_lift_gf: 3.4994150666903914
    mean_drag_N: 0.021887021752405394
    lift_to_drag: 1.5679400857719628
    lift_coefficient: 1.3315575475480315
    aero_power_W: 0.1286394751997186
    damping_power_W: 0.0024174376902340914
    input_power_W: 0.1310573110052816
    rotation_amplitude_deg: 68.42870030098901
    alpha_midstroke_deg: 24.496188981855532
    flip_phase_deg: -22.246936077712096
    flip_duration: 0.18100000000000002
    floquet_multipliers:
    - [0.274001389773977, 0.2422448132533465]
    - [0.274001389773977, -0.2422448132533465]
    - [0.03871290063872774, 0.0]
    - [2.261811149041953e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.0377193446084903e-06}
  stable: true
  collocation_multipliers:
  - [0.274001389773977, 0.2422448132533465]
  - [0.274001389773977, -0.2422448132533465]
  - [0.03871290063872774, 0.0]
  - [2.261811149041953e-07, 0.0]
  arclength: 45.58620268437181
  newton_iterations: 5
- parameter: 12.083440962131787
  frequency_hz: 12.0834409621
  initial_state: [-0.6925723027540006, -1.0646498385962864, 57.54139004335559, -224.75387597607542]
  metrics:
    stroke_amplitude_deg: 57.39641573061617
    mean_lift_N: 0.03384793638812417
    mean_lift_gf: 3.451528951081579
    mean_drag_N: 0.02170819300254944
    lift_to_drag: 1.5592240397046875
    lift_coefficient: 1.3350390624127948
    aero_power_W: 0.1261771794165064
    damping_power_W: 0.002402720976146199
    input_power_W: 0.12858479927863575
    rotation_amplitude_deg: 68.39696809154731
    alpha_midstroke_deg: 24.499263596356066
    flip_phase_deg: -22.063397207637614
    flip_duration: 0.183
    floquet_multipliers:
    - [0.2707633109853712, 0.2610623668478607]
    - [0.2707633109853712, -0.2610623668478607]
    - [0.049827046457036735, 0.0]
    - [1.8884950701733594e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.809848450690604e-05}
  stable: true
  collocation_multipliers:
  - [0.2707633109853712, 0.2610623668478607]
  - [0.2707633109853712, -0.2610623668478607]
  - [0.049827046457036735, 0.0]
  - [1.8884950701733594e-07, 0.0]
  arclength: 45.763222698919506
  newton_iterations: 7
- parameter: 12.097140089974085
  frequency_hz: 12.09714009
  initial_state: [-0.692427014941403, -1.0499780807131383, 57.04823015342972, -225.32271509280764]
  metrics:
    stroke_amplitude_deg: 57.08202519049572
    mean_lift_N: 0.03358690616040553
    mean_lift_gf: 3.4249112755533773
    mean_drag_N: 0.021601566490958696
    lift_to_drag: 1.554836598283892
    lift_coefficient: 1.3363444253491719
    aero_power_W: 0.12484727838906107
    damping_power_W: 0.0023968179487419495
    input_power_W: 0.12725226247719917
    rotation_amplitude_deg: 68.38616101245529
    alpha_midstroke_deg: 24.520958971579432
    flip_phase_deg: -21.994794680846958
    flip_duration: 0.18325000000000002
    floquet_multipliers:
    - [0.2770675361388959, 0.20478630608865467]
    - [0.2770675361388959, -0.20478630608865467]
    - [0.0104078431039785, 0.0]
    - [1.1573076627929115e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.41728424877362e-05}
  stable: true
  collocation_multipliers:
  - [0.2770675361388959, 0.20478630608865467]
  - [0.2770675361388959, -0.20478630608865467]
  - [0.0104078431039785, 0.0]
  - [1.1573076627929115e-06, 0.0]
  arclength: 45.86943470764812
  newton_iterations: 5
- parameter: 12.105190839049426
  frequency_hz: 12.105190839
  initial_state: [-0.6923596026214689, -1.0405087064000393, 56.75728115677439, -225.73367369279896]
  metrics:
    stroke_amplitude_deg: 56.8955629611145
    mean_lift_N: 0.03342653708830118
    mean_lift_gf: 3.408558181264874
    mean_drag_N: 0.02153401382949307
    lift_to_drag: 1.5522669091314534
    lift_coefficient: 1.336915256090563
    aero_power_W: 0.12405189613390451
    damping_power_W: 0.002394154325281883
    input_power_W: 0.1264555523482202
    rotation_amplitude_deg: 68.37896053145177
    alpha_midstroke_deg: 24.429549333109254
    flip_phase_deg: -21.967493182810898
    flip_duration: 0.18325000000000002
    floquet_multipliers:
    - [0.2890769055790753, 0.24045071262720516]
    - [0.2890769055790753, -0.24045071262720516]
    - [0.011661643792043022, 0.0]
    - [8.796137375206964e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.514014890896971e-05}
  stable: true
  collocation_multipliers:
  - [0.2890769055790753, 0.24045071262720516]
  - [0.2890769055790753, -0.24045071262720516]
  - [0.011661643792043022, 0.0]
  - [8.796137375206964e-07, 0.0]
  arclength: 45.93847251332172
  newton_iterations: 3
- parameter: 12.114214795283582
  frequency_hz: 12.1142147953
  initial_state: [-0.6920785002491552, -1.028453771197419, 56.406028605180694, -226.2680702001489]
  metrics:
    stroke_amplitude_deg: 56.66090714750223
    mean_lift_N: 0.03321623205214075
    mean_lift_gf: 3.387113035760504
    mean_drag_N: 0.02144952965426263
    lift_to_drag: 1.5485762432809216
    lift_coefficient: 1.337535602013145
    aero_power_W: 0.12308987207189839
    damping_power_W: 0.0023928871661990734
    input_power_W: 0.12546745704068507
    rotation_amplitude_deg: 68.37015427889594
    alpha_midstroke_deg: 24.473600718348226
    flip_phase_deg: -21.950704048577265
    flip_duration: 0.18250000000000002
    floquet_multipliers:
    - [0.313873424131484, 0.22940342824104892]
    - [0.313873424131484, -0.22940342824104892]
    - [0.002614967793185994, 0.0]
    - [3.942230910312416e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012196148525934873}
  stable: true
  collocation_multipliers:
  - [0.313873424131484, 0.22940342824104892]
  - [0.313873424131484, -0.22940342824104892]
  - [0.002614967793185994, 0.0]
  - [3.942230910312416e-06, 0.0]
  arclength: 46.0282216606974
  newton_iterations: 4
- parameter: 12.12551444070393
  frequency_hz: 12.1255144407
  initial_state: [-0.6921878783740204, -1.0103336194182235, 55.99515731799923, -227.34188403383467]
  metrics:
    stroke_amplitude_deg: 56.393289219647805
    mean_lift_N: 0.03295709742474538
    mean_lift_gf: 3.3606886576705994
    mean_drag_N: 0.02132949215258209
    lift_to_drag: 1.545142152892547
    lift_coefficient: 1.3372306684599744
    aero_power_W: 0.12191150335702822
    damping_power_W: 0.0023932932777776987
    input_power_W: 0.12428475709279815
    rotation_amplitude_deg: 68.36313917742223
    alpha_midstroke_deg: 24.54490632660898
    flip_phase_deg: -21.987445482065585
    flip_duration: 0.18125
    floquet_multipliers:
    - [0.2020223052420012, 0.12659000663627415]
    - [0.2020223052420012, -0.12659000663627415]
    - [0.0006641766314744004, 0.0]
    - [4.472121225463181e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00016123893610540875}
  stable: true
  collocation_multipliers:
  - [0.2020223052420012, 0.12659000663627415]
  - [0.2020223052420012, -0.12659000663627415]
  - [0.0006641766314744004, 0.0]
  - [4.472121225463181e-05, 0.0]
  arclength: 46.14489555228578
  newton_iterations: 7
- parameter: 12.13254530118151
  frequency_hz: 12.1325453012
  initial_state: [-0.6926341176250878, -0.9980830442832235, 55.77043081151105, -228.1719273794025]
  metrics:
    stroke_amplitude_deg: 56.25648280263771
    mean_lift_N: 0.03281557666912131
    mean_lift_gf: 3.3462575567723243
    mean_drag_N: 0.021249743170341374
    lift_to_drag: 1.5442810958262576
    lift_coefficient: 1.3364219989949662
    aero_power_W: 0.121224743024512
    damping_power_W: 0.0023933066949924286
    input_power_W: 0.12363217746199444
    rotation_amplitude_deg: 68.35738605930511
    alpha_midstroke_deg: 24.448720583957673
    flip_phase_deg: -22.035502818979996
    flip_duration: 0.18050000000000002
    floquet_multipliers:
    - [0.5101952452741163, 0.0]
    - [0.3160311254231883, 0.0]
    - [0.018121018321693844, 0.0]
    - [5.824001680944284e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011427237455518807}
  stable: true
  collocation_multipliers:
  - [0.5101952452741163, 0.0]
  - [0.3160311254231883, 0.0]
  - [0.018121018321693844, 0.0]
  - [5.824001680944284e-07, 0.0]
  arclength: 46.214899887238815
  newton_iterations: 4
- parameter: 12.13893388587931
  frequency_hz: 12.1389338859
  initial_state: [-0.6929869239210313, -0.9825902493470464, 55.54252463667882, -229.31195820070462]
  metrics:
    stroke_amplitude_deg: 56.104222164330785
    mean_lift_N: 0.03263897183843224
    mean_lift_gf: 3.3282488758579376
    mean_drag_N: 0.021155798468898063
    lift_to_drag: 1.542790828075623
    lift_coefficient: 1.3350479287674684
    aero_power_W: 0.12050383985967895
    damping_power_W: 0.002397165796790283
    input_power_W: 0.1229145252229172
    rotation_amplitude_deg: 68.35389387648478
    alpha_midstroke_deg: 24.467083478461564
    flip_phase_deg: -22.13932856579821
    flip_duration: 0.17875000000000002
    floquet_multipliers:
    - [0.19534947471076622, 0.10222805300956599]
    - [0.19534947471076622, -0.10222805300956599]
    - [0.06597547095151687, 0.0]
    - [5.693161085801631e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010999160940042326}
  stable: true
  collocation_multipliers:
  - [0.19534947471076622, 0.10222805300956599]
  - [0.19534947471076622, -0.10222805300956599]
  - [0.06597547095151687, 0.0]
  - [5.693161085801631e-07, 0.0]
  arclength: 46.305905522677755
  newton_iterations: 5
- parameter: 12.143545765339486
  frequency_hz: 12.1435457653
  initial_state: [-0.6935834015590635, -0.9612302024503839, 55.36603971607517, -231.14531758842068]
  metrics:
    stroke_amplitude_deg: 55.970483697430296
    mean_lift_N: 0.03243652002880353
    mean_lift_gf: 3.307604536595426
    mean_drag_N: 0.021037867952952913
    lift_to_drag: 1.5418159340738082
    lift_coefficient: 1.3321026053457685
    aero_power_W: 0.11983893296999044
    damping_power_W: 0.0024072858759314037
    input_power_W: 0.12223834666527103
    rotation_amplitude_deg: 68.36273238609493
    alpha_midstroke_deg: 24.49199449254721
    flip_phase_deg: -22.367973460504682
    flip_duration: 0.17625000000000002
    floquet_multipliers:
    - [0.5988729068264074, 0.0]
    - [0.09262008797548325, 0.163912315290685]
    - [0.09262008797548325, -0.163912315290685]
    - [9.213183781565568e-08, 0.0]
    stable: true
    periodicity_residual: 0.0016319016545464904
  verification: {status: verified, energy_balance_error: -6.440025463019554e-05}
  stable: true
  collocation_multipliers:
  - [4.226438909114122, 0.0]
  - [0.10868736412264499, 0.1570588784951383]
  - [0.10868736412264499, -0.1570588784951383]
  - [1.2478243042391323e-08, 0.0]
  arclength: 46.424212848748375
  newton_iterations: 5
- parameter: 12.145983046288492
  frequency_hz: 12.1459830463
  initial_state: [-0.6940397477744031, -0.9531120361554755, 55.30179353539638, -231.8160587146684]
  metrics:
    stroke_amplitude_deg: 55.93087528126758
    mean_lift_N: 0.03237378156513985
    mean_lift_gf: 3.301206993737907
    mean_drag_N: 0.020992187566224382
    lift_to_drag: 1.5421823696558434
    lift_coefficient: 1.3308755006985042
    aero_power_W: 0.11958483464887876
    damping_power_W: 0.002409622694651364
    input_power_W: 0.12200665431315533
    rotation_amplitude_deg: 68.3622776879478
    alpha_midstroke_deg: 24.57061508537881
    flip_phase_deg: -22.448583434143053
    flip_duration: 0.17550000000000002
    floquet_multipliers:
    - [0.7040539133484163, 0.0]
    - [0.09180645650474134, 0.19862914597177664]
    - [0.09180645650474134, -0.19862914597177664]
    - [5.981683098691034e-08, 0.0]
    stable: true
    periodicity_residual: 0.003524511987530586
  verification: {status: verified, energy_balance_error: 9.996970815952336e-05}
  stable: true
  collocation_multipliers:
  - [0.5640189104989605, 0.0]
  - [0.11304649145322182, 0.2218305298242558]
  - [0.11304649145322182, -0.2218305298242558]
  - [5.110189021950575e-08, 0.0]
  arclength: 46.46266272972133
  newton_iterations: 6
- parameter: 12.146528011483868
  frequency_hz: 12.1465280115
  initial_state: [-0.6943618153707111, -0.9456925463627354, 55.28494836775203, -232.52433237349388]
  metrics:
    stroke_amplitude_deg: 55.9121270814355
    mean_lift_N: 0.03232118452200398
    mean_lift_gf: 3.2958435879738723
    mean_drag_N: 0.020954662769321147
    lift_to_drag: 1.5424340099294789
    lift_coefficient: 1.3294851739337568
    aero_power_W: 0.11945420641116677
    damping_power_W: 0.002413825506698112
    input_power_W: 0.12187992285075272
    rotation_amplitude_deg: 68.36396485834427
    alpha_midstroke_deg: 24.513980169412896
    flip_phase_deg: -22.55238718142329
    flip_duration: 0.1745
    floquet_multipliers:
    - [0.6953979089547755, 0.0]
    - [0.0817193363131679, 0.19784111919044453]
    - [0.0817193363131679, -0.19784111919044453]
    - [6.513302661032572e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.75626880105137e-05}
  stable: true
  collocation_multipliers:
  - [0.6953979089547755, 0.0]
  - [0.0817193363131679, 0.19784111919044453]
  - [0.0817193363131679, -0.19784111919044453]
  - [6.513302661032572e-08, 0.0]
  arclength: 46.501112610694285
  newton_iterations: 3
- parameter: 12.146898917885181
  frequency_hz: 12.1468989179
  initial_state: [-0.6948575247380618, -0.9356665058797528, 55.280329686535474, -233.503380348098]
  metrics:
    stroke_amplitude_deg: 55.898584536716825
    mean_lift_N: 0.03225880439982295
    mean_lift_gf: 3.2894825857783183
    mean_drag_N: 0.020905890967972494
    lift_to_drag: 1.5430485335087103
    lift_coefficient: 1.3274812077497036
    aero_power_W: 0.11932488497995067
    damping_power_W: 0.0024199072843654303
    input_power_W: 0.12175411218481377
    rotation_amplitude_deg: 68.37020574883114
    alpha_midstroke_deg: 24.505000825499177
    flip_phase_deg: -22.701751589007547
    flip_duration: 0.17325000000000002
    floquet_multipliers:
    - [0.33854210571551036, 0.0]
    - [0.006825209869358404, 0.316948946646495]
    - [0.006825209869358404, -0.316948946646495]
    - [6.224514423619762e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.654706958502954e-05}
  stable: true
  collocation_multipliers:
  - [0.33854210571551036, 0.0]
  - [0.006825209869358404, 0.316948946646495]
  - [0.006825209869358404, -0.316948946646495]
  - [6.224514423619762e-08, 0.0]
  arclength: 46.55109745595912
  newton_iterations: 4
- parameter: 12.144525362695752
  frequency_hz: 12.1445253627
  initial_state: [-0.6955208755473619, -0.9219045283328033, 55.362947901831106, -235.03641465827647]
  metrics:
    stroke_amplitude_deg: 55.92468367210837
    mean_lift_N: 0.03219479773220854
    mean_lift_gf: 3.2829557221078085
    mean_drag_N: 0.02084700097700553
    lift_to_drag: 1.5443371335627487
    lift_coefficient: 1.324128420469383
    aero_power_W: 0.11936076683128502
    damping_power_W: 0.002431253852994501
    input_power_W: 0.12177873069500042
    rotation_amplitude_deg: 68.38185199145315
    alpha_midstroke_deg: 24.553571692037984
    flip_phase_deg: -22.963322119862948
    flip_duration: 0.1715
    floquet_multipliers:
    - [1.3717627910787398, 0.0]
    - [0.1266947648175115, 0.2691184724672723]
    - [0.1266947648175115, -0.2691184724672723]
    - [1.7634022631192013e-08, 0.0]
    stable: false
    periodicity_residual: 0.008304055937687403
  verification: {status: verified, energy_balance_error: -0.00010913226967676568}
  stable: false
  collocation_multipliers:
  - [1.0213304962189755, 0.0]
  - [0.1725017768264316, 0.3354484442786037]
  - [0.1725017768264316, -0.3354484442786037]
  - [1.4816075247191059e-08, 0.0]
  arclength: 46.61607775480341
  newton_iterations: 4
- parameter: 12.142260669875721
  frequency_hz: 12.1422606699
  initial_state: [-0.6967093418186919, -0.9030346182366344, 55.481361241253616, -237.05814085005304]
  metrics:
    stroke_amplitude_deg: 55.97458722068196
    mean_lift_N: 0.03212689506624568
    mean_lift_gf: 3.276031577169133
    mean_drag_N: 0.020765643891187183
    lift_to_drag: 1.5471176927906456
    lift_coefficient: 1.319472741178619
    aero_power_W: 0.11941472949037998
    damping_power_W: 0.002444415573133509
    input_power_W: 0.1218512123115739
    rotation_amplitude_deg: 68.39417150471829
    alpha_midstroke_deg: 24.532896571711003
    flip_phase_deg: -23.31210243862974
    flip_duration: 0.16925
    floquet_multipliers:
    - [4.098060911527327, 0.0]
    - [0.17390919090873175, 0.271928194795753]
    - [0.17390919090873175, -0.271928194795753]
    - [5.360164360537697e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.510195335031141e-05}
  stable: false
  collocation_multipliers:
  - [4.098060911527327, 0.0]
  - [0.17390919090873175, 0.271928194795753]
  - [0.17390919090873175, -0.271928194795753]
  - [5.360164360537697e-09, 0.0]
  arclength: 46.70055214330099
  newton_iterations: 4
- parameter: 12.140841455725106
  frequency_hz: 12.1408414557
  initial_state: [-0.6975750802913016, -0.8903873092643396, 55.56971384970672, -238.374391012513]
  metrics:
    stroke_amplitude_deg: 56.0153700574857
    mean_lift_N: 0.032089204669340544
    mean_lift_gf: 3.272188226289359
    mean_drag_N: 0.020711504816603638
    lift_to_drag: 1.549342018046696
    lift_coefficient: 1.3163140896608712
    aero_power_W: 0.11946611794792539
    damping_power_W: 0.002452372883313093
    input_power_W: 0.12192811914571453
    rotation_amplitude_deg: 68.40133789446197
    alpha_midstroke_deg: 24.502582778629996
    flip_phase_deg: -23.54660058517055
    flip_duration: 0.16775000000000004
    floquet_multipliers:
    - [6.596004244614958, 0.0]
    - [0.1445672283736161, 0.24800977151351722]
    - [0.1445672283736161, -0.24800977151351722]
    - [4.29242386407634e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.896713689594231e-05}
  stable: false
  collocation_multipliers:
  - [6.596004244614958, 0.0]
  - [0.1445672283736161, 0.24800977151351722]
  - [0.1445672283736161, -0.24800977151351722]
  - [4.29242386407634e-09, 0.0]
  arclength: 46.755460495824416
  newton_iterations: 4
- parameter: 12.13825644507342
  frequency_hz: 12.1382564451
  initial_state: [-0.6986705995185659, -0.8734252230592342, 55.71893000215636, -240.1328144274596]
  metrics:
    stroke_amplitude_deg: 56.08280101048072
    mean_lift_N: 0.03204845455104772
    mean_lift_gf: 3.268032870658963
    mean_drag_N: 0.020642289065175682
    lift_to_drag: 1.5525630151703798
    lift_coefficient: 1.312041746674673
    aero_power_W: 0.11961959960365026
    damping_power_W: 0.002463451089699812
    input_power_W: 0.12210513780979151
    rotation_amplitude_deg: 68.41490167531084
    alpha_midstroke_deg: 24.52618254938373
    flip_phase_deg: -23.879480086430398
    flip_duration: 0.16599999999999998
    floquet_multipliers:
    - [1.6881374386176558, 0.0]
    - [0.23564324724092928, 0.28686899448834896]
    - [0.23564324724092928, -0.28686899448834896]
    - [1.039005375372954e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00018088605309832565}
  stable: false
  collocation_multipliers:
  - [1.6881374386176558, 0.0]
  - [0.23564324724092928, 0.28686899448834896]
  - [0.23564324724092928, -0.28686899448834896]
  - [1.039005375372954e-08, 0.0]
  arclength: 46.826841354104864
  newton_iterations: 5
- parameter: 12.142963755833394
  frequency_hz: 12.1429637558
  initial_state: [-0.6984189782791974, -0.8550436179473865, 55.627479643591094, -241.14384111031248]
  metrics:
    stroke_amplitude_deg: 55.96628418197763
    mean_lift_N: 0.03190602135571399
    mean_lift_gf: 3.253508726804158
    mean_drag_N: 0.020555995816475908
    lift_to_drag: 1.5521515785745046
    lift_coefficient: 1.3106383710448983
    aero_power_W: 0.11921951547566528
    damping_power_W: 0.0024650680733010136
    input_power_W: 0.12170296172839631
    rotation_amplitude_deg: 68.41789997098363
    alpha_midstroke_deg: 24.53305155588608
    flip_phase_deg: -24.118818602027293
    flip_duration: 0.16625
    floquet_multipliers:
    - [0.2585081325565945, 0.3473412970735764]
    - [0.2585081325565945, -0.3473412970735764]
    - [0.005078675065838197, 0.0]
    - [2.66188005556054e-06, 0.0]
    stable: true
    periodicity_residual: 0.000858984150425656
  verification: {status: verified, energy_balance_error: 0.0001510084813797024}
  stable: true
  collocation_multipliers:
  - [0.3102946816991048, 0.12599570367293092]
  - [0.3102946816991048, -0.12599570367293092]
  - [7.747718326507798e-05, 0.00012162984001679535]
  - [7.747718326507798e-05, -0.00012162984001679535]
  arclength: 46.91963646986945
  newton_iterations: 5
- parameter: 12.170026378738875
  frequency_hz: 12.1700263787
  initial_state: [-0.6954348722562419, -0.8386047185513413, 54.77807542893145, -239.7398890950196]
  metrics:
    stroke_amplitude_deg: 55.357796741412336
    mean_lift_N: 0.03150997778405189
    mean_lift_gf: 3.213123521697204
    mean_drag_N: 0.020430086279875567
    lift_to_drag: 1.5423320955374744
    lift_coefficient: 1.3171038994499653
    aero_power_W: 0.11709745121183954
    damping_power_W: 0.0024394450399414236
    input_power_W: 0.11956422641876659
    rotation_amplitude_deg: 68.38459571480509
    alpha_midstroke_deg: 24.52854465897796
    flip_phase_deg: -23.926080894071816
    flip_duration: 0.17125
    floquet_multipliers:
    - [0.27652274095652934, 0.30212840629358195]
    - [0.27652274095652934, -0.30212840629358195]
    - [0.02501001076376642, 0.0]
    - [7.039851985074304e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00022858147293910015}
  stable: true
  collocation_multipliers:
  - [0.27652274095652934, 0.30212840629358195]
  - [0.27652274095652934, -0.30212840629358195]
  - [0.02501001076376642, 0.0]
  - [7.039851985074304e-07, 0.0]
  arclength: 47.04027012036342
  newton_iterations: 5
- parameter: 12.203744870399268
  frequency_hz: 12.2037448704
  initial_state: [-0.691454479581355, -0.8235969826905781, 53.705222652634724, -237.55948710093625]
  metrics:
    stroke_amplitude_deg: 54.604049364254365
    mean_lift_N: 0.031031413379906593
    mean_lift_gf: 3.164323533511096
    mean_drag_N: 0.020290178484642648
    lift_to_drag: 1.5293809960022695
    lift_coefficient: 1.3258005264765895
    aero_power_W: 0.11448961809198979
    damping_power_W: 0.0024073711788841767
    input_power_W: 0.11692194527349373
    rotation_amplitude_deg: 68.34217253147916
    alpha_midstroke_deg: 24.565029536305396
    flip_phase_deg: -23.591833831466932
    flip_duration: 0.17800000000000002
    floquet_multipliers:
    - [0.1615276288789274, 0.38158033156984256]
    - [0.1615276288789274, -0.38158033156984256]
    - [0.18914309704733182, 0.0]
    - [1.0410861051897953e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0002134415619016878}
  stable: true
  collocation_multipliers:
  - [0.1615276288789274, 0.38158033156984256]
  - [0.1615276288789274, -0.38158033156984256]
  - [0.18914309704733182, 0.0]
  - [1.0410861051897953e-07, 0.0]
  arclength: 47.19709386600557
  newton_iterations: 6
- parameter: 12.21979665389383
  frequency_hz: 12.2197966539
  initial_state: [-0.6893800456110936, -0.8174021400364643, 53.18967288047771, -236.43546484323068]
  metrics:
    stroke_amplitude_deg: 54.239994789478914
    mean_lift_N: 0.030799434372616598
    mean_lift_gf: 3.140668258030683
    mean_drag_N: 0.020225871027713737
    lift_to_drag: 1.522774190066516
    lift_coefficient: 1.3301115837990898
    aero_power_W: 0.11325521808984698
    damping_power_W: 0.0023925851121119196
    input_power_W: 0.11565856742204692
    rotation_amplitude_deg: 68.32295046730518
    alpha_midstroke_deg: 24.624419753934788
    flip_phase_deg: -23.416763263289134
    flip_duration: 0.18200000000000002
    floquet_multipliers:
    - [0.23716836806947772, 0.3308449581112933]
    - [0.23716836806947772, -0.3308449581112933]
    - [0.06800306762749651, 0.0]
    - [2.8499968092324614e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.306893841019352e-05}
  stable: true
  collocation_multipliers:
  - [0.23716836806947772, 0.3308449581112933]
  - [0.23716836806947772, -0.3308449581112933]
  - [0.06800306762749651, 0.0]
  - [2.8499968092324614e-07, 0.0]
  arclength: 47.275505738826645
  newton_iterations: 5
- parameter: 12.240716541353702
  frequency_hz: 12.2407165414
  initial_state: [-0.6868723466783382, -0.8086782239154428, 52.527949062483415, -235.05580871008416]
  metrics:
    stroke_amplitude_deg: 53.779031340302275
    mean_lift_N: 0.030499296883236084
    mean_lift_gf: 3.110062751626303
    mean_drag_N: 0.020135956055031733
    lift_to_drag: 1.5146684269612656
    lift_coefficient: 1.3352505496171825
    aero_power_W: 0.11165875517354576
    damping_power_W: 0.002374455327927648
    input_power_W: 0.11403609244317534
    rotation_amplitude_deg: 68.29653692624397
    alpha_midstroke_deg: 24.611915269794963
    flip_phase_deg: -23.197692180542127
    flip_duration: 0.18675
    floquet_multipliers:
    - [0.12858742138998652, 0.39158644168886564]
    - [0.12858742138998652, -0.39158644168886564]
    - [0.3118637008446442, 0.0]
    - [7.333046020271539e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.527218918312238e-05}
  stable: true
  collocation_multipliers:
  - [0.12858742138998652, 0.39158644168886564]
  - [0.12858742138998652, -0.39158644168886564]
  - [0.3118637008446442, 0.0]
  - [7.333046020271539e-08, 0.0]
  arclength: 47.37744117349404
  newton_iterations: 4
- parameter: 12.269908871836087
  frequency_hz: 12.2699088718
  initial_state: [-0.6837209026227962, -0.7948451651002129, 51.62229555802017, -233.30770823186683]
  metrics:
    stroke_amplitude_deg: 53.15827682282063
    mean_lift_N: 0.03008110958202205
    mean_lift_gf: 3.0674195145153593
    mean_drag_N: 0.019998357266536537
    lift_to_drag: 1.5041790273622668
    lift_coefficient: 1.3414730728135644
    aero_power_W: 0.1094488619154351
    damping_power_W: 0.002351530358853213
    input_power_W: 0.11180702003506338
    rotation_amplitude_deg: 68.2631808658497
    alpha_midstroke_deg: 24.655882528318738
    flip_phase_deg: -22.91629230252507
    flip_duration: 0.193
    floquet_multipliers:
    - [0.14140216746330306, 0.3915668021932444]
    - [0.14140216746330306, -0.3915668021932444]
    - [0.25440455749326635, 0.0]
    - [9.843382030299802e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.927857457418329e-05}
  stable: true
  collocation_multipliers:
  - [0.14140216746330306, 0.3915668021932444]
  - [0.14140216746330306, -0.3915668021932444]
  - [0.25440455749326635, 0.0]
  - [9.843382030299802e-08, 0.0]
  arclength: 47.50995723856166
  newton_iterations: 9
- parameter: 12.277395964525722
  frequency_hz: 12.2773959645
  initial_state: [-0.6826385710464558, -0.7920948321093604, 51.37913753773623, -232.76716602675126]
  metrics:
    stroke_amplitude_deg: 52.9847984440084
    mean_lift_N: 0.02996551549185652
    mean_lift_gf: 3.055632197728737
    mean_drag_N: 0.01996614035956383
    lift_to_drag: 1.5008166301657277
    lift_coefficient: 1.3434429409855944
    aero_power_W: 0.10887450551566108
    damping_power_W: 0.002345824177985255
    input_power_W: 0.11120914892395427
    rotation_amplitude_deg: 68.25618300716187
    alpha_midstroke_deg: 24.578326614897165
    flip_phase_deg: -22.830753775376007
    flip_duration: 0.19500000000000003
    floquet_multipliers:
    - [0.32874724661646165, 0.11555687251640531]
    - [0.32874724661646165, -0.11555687251640531]
    - [0.00013885503620447216, 0.00013357326599026907]
    - [0.00013885503620447216, -0.00013357326599026907]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010053821830533073}
  stable: true
  collocation_multipliers:
  - [0.32874724661646165, 0.11555687251640531]
  - [0.32874724661646165, -0.11555687251640531]
  - [0.00013885503620447216, 0.00013357326599026907]
  - [0.00013885503620447216, -0.00013357326599026907]
  arclength: 47.549712058081944
  newton_iterations: 4
- parameter: 12.288743733610854
  frequency_hz: 12.2887437336
  initial_state: [-0.6813184892122537, -0.7866954632905411, 51.024372172553605, -232.0790659391074]
  metrics:
    stroke_amplitude_deg: 52.739668694646014
    mean_lift_N: 0.029796510558681037
    mean_lift_gf: 3.038398490685508
    mean_drag_N: 0.01991093354886902
    lift_to_drag: 1.4964898800726267
    lift_coefficient: 1.3458238133487808
    aero_power_W: 0.10801171638495519
    damping_power_W: 0.0023377109745028784
    input_power_W: 0.11033310424971471
    rotation_amplitude_deg: 68.24108514998683
    alpha_midstroke_deg: 24.630159460283654
    flip_phase_deg: -22.72110441536585
    flip_duration: 0.19675000000000004
    floquet_multipliers:
    - [0.20736527233028948, 0.3495187111986617]
    - [0.20736527233028948, -0.3495187111986617]
    - [0.09414237943564087, 0.0]
    - [2.983871287547095e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014794390001402033}
  stable: true
  collocation_multipliers:
  - [0.20736527233028948, 0.3495187111986617]
  - [0.20736527233028948, -0.3495187111986617]
  - [0.09414237943564087, 0.0]
  - [2.983871287547095e-07, 0.0]
  arclength: 47.60139332345832
  newton_iterations: 5
- parameter: 12.301529018235247
  frequency_hz: 12.3015290182
  initial_state: [-0.6800183430053279, -0.7797338308777589, 50.63315123369667, -231.3892884219131]
  metrics:
    stroke_amplitude_deg: 52.47405769050678
    mean_lift_N: 0.02960861218451088
    mean_lift_gf: 3.019238188832158
    mean_drag_N: 0.019843845636925032
    lift_to_drag: 1.4920803520773094
    lift_coefficient: 1.3481031860254455
    aero_power_W: 0.10704910469472034
    damping_power_W: 0.002329406339515179
    input_power_W: 0.10936287304320476
    rotation_amplitude_deg: 68.22796783781072
    alpha_midstroke_deg: 24.6202732962586
    flip_phase_deg: -22.611779252162293
    flip_duration: 0.19875
    floquet_multipliers:
    - [0.1624713741798387, 0.38379166989350727]
    - [0.1624713741798387, -0.38379166989350727]
    - [0.19066795220056962, 0.0]
    - [1.4645408004988799e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001429917722130926}
  stable: true
  collocation_multipliers:
  - [0.1624713741798387, 0.38379166989350727]
  - [0.1624713741798387, -0.38379166989350727]
  - [0.19066795220056962, 0.0]
  - [1.4645408004988799e-07, 0.0]
  arclength: 47.6685789684476
  newton_iterations: 3
- parameter: 12.319377058762097
  frequency_hz: 12.3193770588
  initial_state: [-0.6787575917762435, -0.7678734054527451, 50.113218389203524, -230.64707760158515]
  metrics:
    stroke_amplitude_deg: 52.13573479606334
    mean_lift_N: 0.02935921427018808
    mean_lift_gf: 2.9938066791603735
    mean_drag_N: 0.019737966004442498
    lift_to_drag: 1.487448821402372
    lift_coefficient: 1.3502323417581075
    aero_power_W: 0.1057243858644758
    damping_power_W: 0.002318701591684579
    input_power_W: 0.1080678068317215
    rotation_amplitude_deg: 68.206532219891
    alpha_midstroke_deg: 24.650730348294214
    flip_phase_deg: -22.496030680001258
    flip_duration: 0.20025
    floquet_multipliers:
    - [0.25091932507403014, 0.2913397530243376]
    - [0.25091932507403014, -0.2913397530243376]
    - [0.028334153165459182, 0.0]
    - [1.2903867046544077e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00022873949500623966}
  stable: true
  collocation_multipliers:
  - [0.25091932507403014, 0.2913397530243376]
  - [0.25091932507403014, -0.2913397530243376]
  - [0.028334153165459182, 0.0]
  - [1.2903867046544077e-06, 0.0]
  arclength: 47.75592030693367
  newton_iterations: 6
- parameter: 12.334824345252104
  frequency_hz: 12.3348243453
  initial_state: [-0.6768240584954647, -0.7594353978024194, 49.624550060004296, -229.75759638794324]
  metrics:
    stroke_amplitude_deg: 51.79406017509247
    mean_lift_N: 0.029110971201249752
    mean_lift_gf: 2.9684929309447927
    mean_drag_N: 0.019654678024546457
    lift_to_drag: 1.4811217545712763
    lift_coefficient: 1.3531421212893147
    aero_power_W: 0.10453568893129493
    damping_power_W: 0.0023103614395909695
    input_power_W: 0.10684550939902218
    rotation_amplitude_deg: 68.19292269887166
    alpha_midstroke_deg: 24.68505559817512
    flip_phase_deg: -22.363135086590525
    flip_duration: 0.20125000000000004
    floquet_multipliers:
    - [0.19246452277813816, 0.3782953777604305]
    - [0.19246452277813816, -0.3782953777604305]
    - [0.09815807123092592, 0.0]
    - [3.244952250421836e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.063122135524105e-06}
  stable: true
  collocation_multipliers:
  - [0.19246452277813816, 0.3782953777604305]
  - [0.19246452277813816, -0.3782953777604305]
  - [0.09815807123092592, 0.0]
  - [3.244952250421836e-07, 0.0]
  arclength: 47.84326164541974
  newton_iterations: 4
- parameter: 12.355341970334784
  frequency_hz: 12.3553419703
  initial_state: [-0.6749184221567314, -0.7448080245213871, 49.00332148982818, -228.87071706670113]
  metrics:
    stroke_amplitude_deg: 51.37548817650522
    mean_lift_N: 0.028789394110859595
    mean_lift_gf: 2.9357011936654818
    mean_drag_N: 0.01952573948285418
    lift_to_drag: 1.4744329727506584
    lift_coefficient: 1.3555752544777764
    aero_power_W: 0.10296915105643209
    damping_power_W: 0.002301308910844891
    input_power_W: 0.1052743097576488
    rotation_amplitude_deg: 68.17241619628206
    alpha_midstroke_deg: 24.696066440420203
    flip_phase_deg: -22.243539961850193
    flip_duration: 0.20125000000000004
    floquet_multipliers:
    - [0.21473143781793064, 0.3756244005221738]
    - [0.21473143781793064, -0.3756244005221738]
    - [0.05298692948160944, 0.0]
    - [5.830746136735692e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.656913429955383e-05}
  stable: true
  collocation_multipliers:
  - [0.21473143781793064, 0.3756244005221738]
  - [0.21473143781793064, -0.3756244005221738]
  - [0.05298692948160944, 0.0]
  - [5.830746136735692e-07, 0.0]
  arclength: 47.956805385451624
  newton_iterations: 6
- parameter: 12.364797546084786
  frequency_hz: 12.3647975461
  initial_state: [-0.6742041871885747, -0.7370227540271661, 48.724188225615045, -228.54033964808744]
  metrics:
    stroke_amplitude_deg: 51.1914109298166
    mean_lift_N: 0.028642217430908636
    mean_lift_gf: 2.9206933489936557
    mean_drag_N: 0.019460678735077185
    lift_to_drag: 1.4717995102237649
    lift_coefficient: 1.356285095818416
    aero_power_W: 0.10224973880209981
    damping_power_W: 0.00229784791169446
    input_power_W: 0.10456273447894074
    rotation_amplitude_deg: 68.16333221956059
    alpha_midstroke_deg: 24.620537640671248
    flip_phase_deg: -22.206434435248273
    flip_duration: 0.201
    floquet_multipliers:
    - [0.2085232776029189, 0.3980209967355135]
    - [0.2085232776029189, -0.3980209967355135]
    - [0.07078497609750685, 0.0]
    - [4.573605438823308e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00014486772196570317}
  stable: true
  collocation_multipliers:
  - [0.2085232776029189, 0.3980209967355135]
  - [0.2085232776029189, -0.3980209967355135]
  - [0.07078497609750685, 0.0]
  - [4.573605438823308e-07, 0.0]
  arclength: 48.01357725546757
  newton_iterations: 5
- parameter: 12.375674902332005
  frequency_hz: 12.3756749023
  initial_state: [-0.672919090319414, -0.727892375700301, 48.376062502252836, -228.0815879289428]
  metrics:
    stroke_amplitude_deg: 50.94645914565167
    mean_lift_N: 0.028443444833952565
    mean_lift_gf: 2.9004241850124726
    mean_drag_N: 0.019385003259142847
    lift_to_drag: 1.4672912072138726
    lift_coefficient: 1.3574660267933218
    aero_power_W: 0.1013737541667346
    damping_power_W: 0.002295454468999131
    input_power_W: 0.10365884814324403
    rotation_amplitude_deg: 68.15552169937389
    alpha_midstroke_deg: 24.687949346081318
    flip_phase_deg: -22.161924209026534
    flip_duration: 0.2
    floquet_multipliers:
    - [0.2508142440826835, 0.3360331642441032]
    - [0.2508142440826835, -0.3360331642441032]
    - [0.012307553338282212, 0.0]
    - [3.180283290656276e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.994798008350593e-05}
  stable: true
  collocation_multipliers:
  - [0.2508142440826835, 0.3360331642441032]
  - [0.2508142440826835, -0.3360331642441032]
  - [0.012307553338282212, 0.0]
  - [3.180283290656276e-06, 0.0]
  arclength: 48.087380686488295
  newton_iterations: 7
- parameter: 12.38252623272
  frequency_hz: 12.3825262327
  initial_state: [-0.6725972201795859, -0.7209274081727551, 48.18144145644164, -227.93133043187984]
  metrics:
    stroke_amplitude_deg: 50.82281614514404
    mean_lift_N: 0.02833730162480881
    mean_lift_gf: 2.8896005898863333
    mean_drag_N: 0.01933124767435461
    lift_to_drag: 1.4658806354440272
    lift_coefficient: 1.3574851844390314
    aero_power_W: 0.10085298970010537
    damping_power_W: 0.0022937300770270747
    input_power_W: 0.10315503059164126
    rotation_amplitude_deg: 68.14897148441452
    alpha_midstroke_deg: 24.632028417304014
    flip_phase_deg: -22.157505286319058
    flip_duration: 0.19975
    floquet_multipliers:
    - [0.2553531797715475, 0.35809392277271324]
    - [0.2553531797715475, -0.35809392277271324]
    - [0.014966708074663347, 0.0]
    - [2.3304315440766165e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.056625509343492e-05}
  stable: true
  collocation_multipliers:
  - [0.2553531797715475, 0.35809392277271324]
  - [0.2553531797715475, -0.35809392277271324]
  - [0.014966708074663347, 0.0]
  - [2.3304315440766165e-06, 0.0]
  arclength: 48.13166274510073
  newton_iterations: 5
- parameter: 12.390031324438807
  frequency_hz: 12.3900313244
  initial_state: [-0.6718644474395762, -0.7129127834737595, 47.94540909444869, -227.7140244641117]
  metrics:
    stroke_amplitude_deg: 50.65898935908376
    mean_lift_N: 0.028195020895361897
    mean_lift_gf: 2.875091993225199
    mean_drag_N: 0.01927071459313888
    lift_to_drag: 1.463101991319015
    lift_coefficient: 1.3577729128676652
    aero_power_W: 0.10023906009325151
    damping_power_W: 0.002293333331956503
    input_power_W: 0.10252909509113817
    rotation_amplitude_deg: 68.14335745951163
    alpha_midstroke_deg: 24.67768006710959
    flip_phase_deg: -22.155091393043875
    flip_duration: 0.19875
    floquet_multipliers:
    - [0.279430872282611, 0.34857264759923506]
    - [0.279430872282611, -0.34857264759923506]
    - [0.004551317839510108, 0.0]
    - [8.14623795675184e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.216973744781891e-05}
  stable: true
  collocation_multipliers:
  - [0.279430872282611, 0.34857264759923506]
  - [0.279430872282611, -0.34857264759923506]
  - [0.004551317839510108, 0.0]
  - [8.14623795675184e-06, 0.0]
  arclength: 48.1892294212969
  newton_iterations: 6
- parameter: 12.397332715007913
  frequency_hz: 12.397332715
  initial_state: [-0.67134448183129, -0.7039065746706848, 47.72302628763811, -227.58101334109077]
  metrics:
    stroke_amplitude_deg: 50.508941474694694
    mean_lift_N: 0.028058134304346716
    mean_lift_gf: 2.861133445605453
    mean_drag_N: 0.019205986027677084
    lift_to_drag: 1.4609056917938557
    lift_coefficient: 1.35762026885146
    aero_power_W: 0.09964332687752596
    damping_power_W: 0.002293502884308921
    input_power_W: 0.10193218985670183
    rotation_amplitude_deg: 68.13975606714318
    alpha_midstroke_deg: 24.717609290650383
    flip_phase_deg: -22.173084562879023
    flip_duration: 0.1975
    floquet_multipliers:
    - [0.3404370292548192, 0.3320567711351106]
    - [0.3404370292548192, -0.3320567711351106]
    - [-0.00018308521492128296, 2.0834709297762835e-05]
    - [-0.00018308521492128296, -2.0834709297762835e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.5519527634752746e-05}
  stable: true
  collocation_multipliers:
  - [0.3404370292548192, 0.3320567711351106]
  - [0.3404370292548192, -0.3320567711351106]
  - [-0.00018308521492128296, 2.0834709297762835e-05]
  - [-0.00018308521492128296, -2.0834709297762835e-05]
  arclength: 48.24679609749307
  newton_iterations: 6
- parameter: 12.403629957646274
  frequency_hz: 12.4036299576
  initial_state: [-0.6708548396234179, -0.6947246035638965, 47.52422475818146, -227.51052457047504]
  metrics:
    stroke_amplitude_deg: 50.37104924315778
    mean_lift_N: 0.02792563528041509
    mean_lift_gf: 2.8476223053147702
    mean_drag_N: 0.019143695540694436
    lift_to_drag: 1.458737954803584
    lift_coefficient: 1.3572380777352846
    aero_power_W: 0.09910190670897691
    damping_power_W: 0.0022949402055518374
    input_power_W: 0.10138332225864001
    rotation_amplitude_deg: 68.13629195789873
    alpha_midstroke_deg: 24.648866851493583
    flip_phase_deg: -22.20973573036945
    flip_duration: 0.19625
    floquet_multipliers:
    - [0.28706212940940323, 0.2621556888496398]
    - [0.28706212940940323, -0.2621556888496398]
    - [0.003373639461196644, 0.0]
    - [1.586508153251024e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001334011905255265}
  stable: true
  collocation_multipliers:
  - [0.28706212940940323, 0.2621556888496398]
  - [0.28706212940940323, -0.2621556888496398]
  - [0.003373639461196644, 0.0]
  - [1.586508153251024e-05, 0.0]
  arclength: 48.304362773689235
  newton_iterations: 4
- parameter: 12.408278792761436
  frequency_hz: 12.4082787928
  initial_state: [-0.6707993719698823, -0.6879261639692126, 47.39569347547397, -227.50440656405078]
  metrics:
    stroke_amplitude_deg: 50.291873717152065
    mean_lift_N: 0.02784659652033151
    mean_lift_gf: 2.83956259480368
    mean_drag_N: 0.01909746704998714
    lift_to_drag: 1.4581303608192513
    lift_coefficient: 1.3566442395089746
    aero_power_W: 0.09873518575082585
    damping_power_W: 0.0022951013423019775
    input_power_W: 0.10103542691161628
    rotation_amplitude_deg: 68.13145802865981
    alpha_midstroke_deg: 24.648681866102258
    flip_phase_deg: -22.240774089727466
    flip_duration: 0.19575
    floquet_multipliers:
    - [0.4203922008003602, 0.21186775401324903]
    - [0.4203922008003602, -0.21186775401324903]
    - [0.01210463488165506, 0.0]
    - [2.8578135413433654e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.087144821934385e-05}
  stable: true
  collocation_multipliers:
  - [0.4203922008003602, 0.21186775401324903]
  - [0.4203922008003602, -0.21186775401324903]
  - [0.01210463488165506, 0.0]
  - [2.8578135413433654e-06, 0.0]
  arclength: 48.34178111321674
  newton_iterations: 4
- parameter: 12.412602414445358
  frequency_hz: 12.4126024144
  initial_state: [-0.6705326926734201, -0.6795706477002719, 47.2567252899488, -227.5359035238999]
  metrics:
    stroke_amplitude_deg: 50.194317564753106
    mean_lift_N: 0.027742810072203507
    mean_lift_gf: 2.8289793224193285
    mean_drag_N: 0.019045512057342652
    lift_to_drag: 1.4566586599863967
    lift_coefficient: 1.355901753056198
    aero_power_W: 0.09833985218035138
    damping_power_W: 0.002297590833359285
    input_power_W: 0.10063370619337692
    rotation_amplitude_deg: 68.12958588424415
    alpha_midstroke_deg: 24.731249254198445
    flip_phase_deg: -22.297999214984443
    flip_duration: 0.19450000000000003
    floquet_multipliers:
    - [0.3989553725367391, 0.10774397362421656]
    - [0.3989553725367391, -0.10774397362421656]
    - [0.03208166320777346, 0.0]
    - [1.4199240021837858e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.7132889914315717e-05}
  stable: true
  collocation_multipliers:
  - [0.3989553725367391, 0.10774397362421656]
  - [0.3989553725367391, -0.10774397362421656]
  - [0.03208166320777346, 0.0]
  - [1.4199240021837858e-06, 0.0]
  arclength: 48.3904249546025
  newton_iterations: 4
- parameter: 12.417363803609797
  frequency_hz: 12.4173638036
  initial_state: [-0.6703398232530522, -0.6680846416569604, 47.10235070513831, -227.6601997370301]
  metrics:
    stroke_amplitude_deg: 50.08519673378497
    mean_lift_N: 0.027616153457235667
    mean_lift_gf: 2.8160639420429674
    mean_drag_N: 0.01897800518473103
    lift_to_drag: 1.4551662932126586
    lift_coefficient: 1.3545597915002046
    aero_power_W: 0.09788263081078279
    damping_power_W: 0.002301972604360108
    input_power_W: 0.10016796173354553
    rotation_amplitude_deg: 68.1337962820007
    alpha_midstroke_deg: 24.677740696578535
    flip_phase_deg: -22.396883880492858
    flip_duration: 0.19275000000000003
    floquet_multipliers:
    - [0.46274926650866477, 0.0]
    - [0.16542499080224582, 0.0]
    - [0.1278481506703046, 0.0]
    - [8.996059433992625e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00016613776809827713}
  stable: true
  collocation_multipliers:
  - [0.46274926650866477, 0.0]
  - [0.16542499080224582, 0.0]
  - [0.1278481506703046, 0.0]
  - [8.996059433992625e-07, 0.0]
  arclength: 48.45366194840399
  newton_iterations: 4
- parameter: 12.499571895551732
  frequency_hz: 12.4995718956
  initial_state: [-0.6635900167505089, -0.4843887076428559, 45.16290610213099, -226.67169431956577]
  metrics:
    stroke_amplitude_deg: 48.479960052259024
    mean_lift_N: 0.02592981347782375
    mean_lift_gf: 2.6441051202830477
    mean_drag_N: 0.018028291163672674
    lift_to_drag: 1.4382845962723734
    lift_coefficient: 1.3396679871475896
    aero_power_W: 0.09226871606042036
    damping_power_W: 0.0023191765012765078
    input_power_W: 0.09458040201186348
    rotation_amplitude_deg: 68.12101850463235
    alpha_midstroke_deg: 24.8111590762146
    flip_phase_deg: -24.50768190084375
    flip_duration: 0.19175000000000003
    floquet_multipliers:
    - [0.17726637216277746, 0.4218249104482499]
    - [0.17726637216277746, -0.4218249104482499]
    - [1.7150688663844893e-06, 0.0]
    - [0.0487754605845216, 0.0]
    stable: true
    periodicity_residual: 0.0005585119367409619
  verification: {status: verified, energy_balance_error: -7.91976950199005e-05}
  stable: true
  collocation_multipliers:
  - [0.10983816052958899, 0.45918544475102047]
  - [0.10983816052958899, -0.45918544475102047]
  - [0.07416829163298518, 0.0]
  - [1.0870919998432116e-06, 0.0]
  arclength: 48.53587004034593
  newton_iterations: 3
- parameter: 12.53188381593759
  frequency_hz: 12.5318838159
  initial_state: [-0.6584537996736182, -0.47975951275459056, 44.38281527010311, -224.47725154213828]
  metrics:
    stroke_amplitude_deg: 47.898360219573675
    mean_lift_N: 0.025593577250967812
    mean_lift_gf: 2.6098185670914953
    mean_drag_N: 0.01792890310782264
    lift_to_drag: 1.4275037963589063
    lift_coefficient: 1.3476265296275847
    aero_power_W: 0.0905507789929925
    damping_power_W: 0.0022930941098460366
    input_power_W: 0.09284927581959276
    rotation_amplitude_deg: 68.08697443656979
    alpha_midstroke_deg: 24.819403873438457
    flip_phase_deg: -24.229674764749795
    flip_duration: 0.2005
    floquet_multipliers:
    - [0.24010480375956134, 0.364670449801055]
    - [0.24010480375956134, -0.364670449801055]
    - [0.025199877803799644, 0.0]
    - [4.086471279852065e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.8188033310226985e-05}
  stable: true
  collocation_multipliers:
  - [0.24010480375956134, 0.364670449801055]
  - [0.24010480375956134, -0.364670449801055]
  - [0.025199877803799644, 0.0]
  - [4.086471279852065e-06, 0.0]
  arclength: 48.64274055987044
  newton_iterations: 5
- parameter: 12.552308868230686
  frequency_hz: 12.5523088682
  initial_state: [-0.6553184356591432, -0.4766052066195541, 43.89554956632231, -223.12435656835171]
  metrics:
    stroke_amplitude_deg: 47.538990835115754
    mean_lift_N: 0.025382034537021293
    mean_lift_gf: 2.5882472135766337
    mean_drag_N: 0.01786277350295764
    lift_to_drag: 1.4209458868645817
    lift_coefficient: 1.3523585499490158
    aero_power_W: 0.08947343088609108
    damping_power_W: 0.0022774007021138317
    input_power_W: 0.09176773679246111
    rotation_amplitude_deg: 68.06581518856149
    alpha_midstroke_deg: 24.833417574901944
    flip_phase_deg: -24.055077233418228
    flip_duration: 0.20675000000000002
    floquet_multipliers:
    - [0.1647364484443185, 0.42147304731140717]
    - [0.1647364484443185, -0.42147304731140717]
    - [0.06373200976696007, 0.0]
    - [1.6128434286168738e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00018421729517457389}
  stable: true
  collocation_multipliers:
  - [0.1647364484443185, 0.42147304731140717]
  - [0.1647364484443185, -0.42147304731140717]
  - [0.06373200976696007, 0.0]
  - [1.6128434286168738e-06, 0.0]
  arclength: 48.712206397561374
  newton_iterations: 3
- parameter: 12.57977760063368
  frequency_hz: 12.5797776006
  initial_state: [-0.6505793816133427, -0.47462590078552874, 43.241040248620656, -221.25477640874348]
  metrics:
    stroke_amplitude_deg: 47.037216266532525
    mean_lift_N: 0.02509052571682745
    mean_lift_gf: 2.5585215865588604
    mean_drag_N: 0.017784720581046583
    lift_to_drag: 1.410791111532377
    lift_coefficient: 1.3595437338200178
    aero_power_W: 0.08805943847821569
    damping_power_W: 0.0022567270101551276
    input_power_W: 0.0903143938003601
    rotation_amplitude_deg: 68.03734125766869
    alpha_midstroke_deg: 24.852483009682704
    flip_phase_deg: -23.7905314579143
    flip_duration: 0.218
    floquet_multipliers:
    - [0.1567688530063801, 0.41691624262137367]
    - [0.1567688530063801, -0.41691624262137367]
    - [0.058150097567050904, 0.0]
    - [1.943582855203087e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.9616895338218845e-05}
  stable: true
  collocation_multipliers:
  - [0.1567688530063801, 0.41691624262137367]
  - [0.1567688530063801, -0.41691624262137367]
  - [0.058150097567050904, 0.0]
  - [1.943582855203087e-06, 0.0]
  arclength: 48.80251198655959
  newton_iterations: 5
- parameter: 12.61627560979781
  frequency_hz: 12.6162756098
  initial_state: [-0.6447636319830748, -0.4699180614643932, 42.383621760078526, -218.89103826871047]
  metrics:
    stroke_amplitude_deg: 46.39608685433757
    mean_lift_N: 0.024704025726900846
    mean_lift_gf: 2.519109555954464
    mean_drag_N: 0.017666488133641557
    lift_to_drag: 1.3983552101596242
    lift_coefficient: 1.3679028704127887
    aero_power_W: 0.08618288916215686
    damping_power_W: 0.0022318400065563463
    input_power_W: 0.08840428967632112
    rotation_amplitude_deg: 68.00391676862961
    alpha_midstroke_deg: 24.82675058756662
    flip_phase_deg: -23.4629915121078
    flip_duration: 0.23325
    floquet_multipliers:
    - [0.2055018194185752, 0.3737653520551522]
    - [0.2055018194185752, -0.3737653520551522]
    - [0.029190354333815362, 0.0]
    - [4.820454578375469e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011808807502785018}
  stable: true
  collocation_multipliers:
  - [0.2055018194185752, 0.3737653520551522]
  - [0.2055018194185752, -0.3737653520551522]
  - [0.029190354333815362, 0.0]
  - [4.820454578375469e-06, 0.0]
  arclength: 48.91990925225727
  newton_iterations: 6
- parameter: 12.633313384700344
  frequency_hz: 12.6333133847
  initial_state: [-0.6422669829584274, -0.4668085269438376, 41.98986942265984, -217.84078157259768]
  metrics:
    stroke_amplitude_deg: 46.10896235809527
    mean_lift_N: 0.02452576403748043
    mean_lift_gf: 2.5009319224689808
    mean_drag_N: 0.01760504536818425
    lift_to_drag: 1.3931099593644483
    lift_coefficient: 1.3712918029730157
    aero_power_W: 0.08530835488485841
    damping_power_W: 0.00222107647620278
    input_power_W: 0.08752631201794941
    rotation_amplitude_deg: 67.98699379856203
    alpha_midstroke_deg: 24.880725182350623
    flip_phase_deg: -23.322458221388143
    flip_duration: 0.23675000000000002
    floquet_multipliers:
    - [0.14695074176071662, 0.41737125156760696]
    - [0.14695074176071662, -0.41737125156760696]
    - [0.06762127277966141, 0.0]
    - [2.0443819110783565e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.56389186275477e-05}
  stable: true
  collocation_multipliers:
  - [0.14695074176071662, 0.41737125156760696]
  - [0.14695074176071662, -0.41737125156760696]
  - [0.06762127277966141, 0.0]
  - [2.0443819110783565e-06, 0.0]
  arclength: 48.97860788510611
  newton_iterations: 4
- parameter: 12.655572136599249
  frequency_hz: 12.6555721366
  initial_state: [-0.6387697029400755, -0.46342058269169906, 41.474994314026645, -216.4548493811619]
  metrics:
    stroke_amplitude_deg: 45.724552206286354
    mean_lift_N: 0.024286408322619163
    mean_lift_gf: 2.476524432157685
    mean_drag_N: 0.017528499206335472
    lift_to_drag: 1.3855383759176099
    lift_coefficient: 1.3759839695592953
    aero_power_W: 0.08417771316045966
    damping_power_W: 0.002207778733949957
    input_power_W: 0.08637381943413958
    rotation_amplitude_deg: 67.96590354006126
    alpha_midstroke_deg: 24.80747204612947
    flip_phase_deg: -23.13015500877099
    flip_duration: 0.23900000000000002
    floquet_multipliers:
    - [0.27020752502109546, 0.2815751360247889]
    - [0.27020752502109546, -0.2815751360247889]
    - [0.007739321476967598, 0.0]
    - [2.4946478474862526e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001351388690058091}
  stable: true
  collocation_multipliers:
  - [0.27020752502109546, 0.2815751360247889]
  - [0.27020752502109546, -0.2815751360247889]
  - [0.007739321476967598, 0.0]
  - [2.4946478474862526e-05, 0.0]
  arclength: 49.0549161078096
  newton_iterations: 5
- parameter: 12.685775331782768
  frequency_hz: 12.6857753318
  initial_state: [-0.6343009139001368, -0.4572614113911359, 40.78459774913803, -214.65587061686313]
  metrics:
    stroke_amplitude_deg: 45.21821532902572
    mean_lift_N: 0.02396195696916553
    mean_lift_gf: 2.443439601613755
    mean_drag_N: 0.017414261330515927
    lift_to_drag: 1.3759961743066145
    lift_coefficient: 1.38157348113413
    aero_power_W: 0.08264453327424193
    damping_power_W: 0.002191499220873392
    input_power_W: 0.08482442552924702
    rotation_amplitude_deg: 67.93985619924409
    alpha_midstroke_deg: 24.869275929420557
    flip_phase_deg: -22.892550479544717
    flip_duration: 0.23925
    floquet_multipliers:
    - [0.054998907110467475, 0.45140646749026553]
    - [0.054998907110467475, -0.45140646749026553]
    - [0.16509958155041984, 0.0]
    - [9.243644528353404e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001368351839211784}
  stable: true
  collocation_multipliers:
  - [0.054998907110467475, 0.45140646749026553]
  - [0.054998907110467475, -0.45140646749026553]
  - [0.16509958155041984, 0.0]
  - [9.243644528353404e-07, 0.0]
  arclength: 49.15411679732414
  newton_iterations: 4
- parameter: 12.704761837266869
  frequency_hz: 12.7047618373
  initial_state: [-0.6317750014814224, -0.45181023398888426, 40.3552980104969, -213.5880079960893]
  metrics:
    stroke_amplitude_deg: 44.91352947840558
    mean_lift_N: 0.023758245492852284
    mean_lift_gf: 2.4226668120971264
    mean_drag_N: 0.017334056327264598
    lift_to_drag: 1.3706108393961505
    lift_coefficient: 1.3843296168024775
    aero_power_W: 0.08167409800676023
    damping_power_W: 0.002182405134750872
    input_power_W: 0.0838577471170252
    rotation_amplitude_deg: 67.92336772333425
    alpha_midstroke_deg: 24.824528018388072
    flip_phase_deg: -22.766609153091224
    flip_duration: 0.23850000000000002
    floquet_multipliers:
    - [0.235564085621736, 0.3047752407821171]
    - [0.235564085621736, -0.3047752407821171]
    - [0.008894469177179298, 0.0]
    - [2.485589743786963e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4834354092121344e-05}
  stable: true
  collocation_multipliers:
  - [0.235564085621736, 0.3047752407821171]
  - [0.235564085621736, -0.3047752407821171]
  - [0.008894469177179298, 0.0]
  - [2.485589743786963e-05, 0.0]
  arclength: 49.2185972455086
  newton_iterations: 5
- parameter: 12.728322794652863
  frequency_hz: 12.7283227947
  initial_state: [-0.628414651088019, -0.4454487340033926, 39.823578522169115, -212.26338154543276]
  metrics:
    stroke_amplitude_deg: 44.52696485272677
    mean_lift_N: 0.023499094647025896
    mean_lift_gf: 2.396240780187515
    mean_drag_N: 0.017236006881557162
    lift_to_drag: 1.3633723175273473
    lift_coefficient: 1.3879542619151595
    aero_power_W: 0.08048299629598095
    damping_power_W: 0.002172229250033202
    input_power_W: 0.08265608377579127
    rotation_amplitude_deg: 67.90307629565443
    alpha_midstroke_deg: 24.844104450070432
    flip_phase_deg: -22.608345636540566
    flip_duration: 0.23725000000000002
    floquet_multipliers:
    - [0.17742150470486084, 0.37555549947273126]
    - [0.17742150470486084, -0.37555549947273126]
    - [0.018210926456961398, 0.0]
    - [1.175925494524382e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0383141057669902e-05}
  stable: true
  collocation_multipliers:
  - [0.17742150470486084, 0.37555549947273126]
  - [0.17742150470486084, -0.37555549947273126]
  - [0.018210926456961398, 0.0]
  - [1.175925494524382e-05, 0.0]
  arclength: 49.30242182814838
  newton_iterations: 5
- parameter: 12.757895880271857
  frequency_hz: 12.7578958803
  initial_state: [-0.6243310574130798, -0.4355909758108378, 39.15865185647588, -210.66856951502032]
  metrics:
    stroke_amplitude_deg: 44.04788252486914
    mean_lift_N: 0.02316611825704751
    mean_lift_gf: 2.362286637847533
    mean_drag_N: 0.017104053927287595
    lift_to_drag: 1.3544226623425557
    lift_coefficient: 1.3917385647861387
    aero_power_W: 0.07898330863052365
    damping_power_W: 0.0021618690660317012
    input_power_W: 0.08114429010983887
    rotation_amplitude_deg: 67.88020425783469
    alpha_midstroke_deg: 24.89492983368383
    flip_phase_deg: -22.44210908254964
    flip_duration: 0.23475000000000004
    floquet_multipliers:
    - [0.17025202776231935, 0.35405655447487044]
    - [0.17025202776231935, -0.35405655447487044]
    - [0.02180980947038323, 0.0]
    - [1.1114627073783426e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0938375519472703e-05}
  stable: true
  collocation_multipliers:
  - [0.17025202776231935, 0.35405655447487044]
  - [0.17025202776231935, -0.35405655447487044]
  - [0.02180980947038323, 0.0]
  - [1.1114627073783426e-05, 0.0]
  arclength: 49.4113937855801
  newton_iterations: 6
- parameter: 12.771032668658128
  frequency_hz: 12.7710326687
  initial_state: [-0.6225201490217191, -0.4304589330513158, 38.86225872205146, -209.9803933538748]
  metrics:
    stroke_amplitude_deg: 43.83427883490294
    mean_lift_N: 0.02301267458017804
    mean_lift_gf: 2.3466397373392587
    mean_drag_N: 0.01704213233401948
    lift_to_drag: 1.350340094134827
    lift_coefficient: 1.3931564946010149
    aero_power_W: 0.07831299371046052
    damping_power_W: 0.0021583544871181235
    input_power_W: 0.08046545823200449
    rotation_amplitude_deg: 67.8711783993174
    alpha_midstroke_deg: 24.852328249044938
    flip_phase_deg: -22.38185722871899
    flip_duration: 0.23299999999999998
    floquet_multipliers:
    - [0.09155657263611178, 0.4651050100490739]
    - [0.09155657263611178, -0.4651050100490739]
    - [0.06487504170940941, 0.0]
    - [2.952668745552192e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.31986830569411e-05}
  stable: true
  collocation_multipliers:
  - [0.09155657263611178, 0.4651050100490739]
  - [0.09155657263611178, -0.4651050100490739]
  - [0.06487504170940941, 0.0]
  - [2.952668745552192e-06, 0.0]
  arclength: 49.46587976429596
  newton_iterations: 4
- parameter: 12.788864773448891
  frequency_hz: 12.7888647734
  initial_state: [-0.620394813380207, -0.421757373740406, 38.464555551674366, -209.102013265464]
  metrics:
    stroke_amplitude_deg: 43.56028701691306
    mean_lift_N: 0.022808021988910788
    mean_lift_gf: 2.3257709808049425
    mean_drag_N: 0.016947830179015386
    lift_to_drag: 1.3457782942120475
    lift_coefficient: 1.3942952195519065
    aero_power_W: 0.07739164447716777
    damping_power_W: 0.002154075375157811
    input_power_W: 0.0795555812252624
    rotation_amplitude_deg: 67.85626970955914
    alpha_midstroke_deg: 24.861349462424
    flip_phase_deg: -22.328309463746248
    flip_duration: 0.231
    floquet_multipliers:
    - [0.12555018560412437, 0.4388759498358913]
    - [0.12555018560412437, -0.4388759498358913]
    - [0.03469399284085245, 0.0]
    - [6.2576868853484685e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012395576507573204}
  stable: true
  collocation_multipliers:
  - [0.12555018560412437, 0.4388759498358913]
  - [0.12555018560412437, -0.4388759498358913]
  - [0.03469399284085245, 0.0]
  - [6.2576868853484685e-06, 0.0]
  arclength: 49.53671153662658
  newton_iterations: 5
- parameter: 12.81006358328247
  frequency_hz: 12.8100635833
  initial_state: [-0.6176195857150243, -0.4102058541386492, 37.98282838614556, -208.0643558235001]
  metrics:
    stroke_amplitude_deg: 43.21838245094995
    mean_lift_N: 0.022544486046914784
    mean_lift_gf: 2.2988977935293686
    mean_drag_N: 0.016832313427822064
    lift_to_drag: 1.3393575484194045
    lift_coefficient: 1.3954469239286937
    aero_power_W: 0.0762856827949609
    damping_power_W: 0.0021516755986852563
    input_power_W: 0.07843898352427547
    rotation_amplitude_deg: 67.84290736439789
    alpha_midstroke_deg: 24.88068808098765
    flip_phase_deg: -22.290084584570252
    flip_duration: 0.22800000000000004
    floquet_multipliers:
    - [0.16719253969879055, 0.4011148408551786]
    - [0.16719253969879055, -0.4011148408551786]
    - [0.005748881333512738, 0.0]
    - [4.525532414794992e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0718405011183466e-05}
  stable: true
  collocation_multipliers:
  - [0.16719253969879055, 0.4011148408551786]
  - [0.16719253969879055, -0.4011148408551786]
  - [0.005748881333512738, 0.0]
  - [4.525532414794992e-05, 0.0]
  arclength: 49.62879284065639
  newton_iterations: 5
- parameter: 12.834922680243498
  frequency_hz: 12.8349226802
  initial_state: [-0.6147324709583201, -0.39197668903574867, 37.41276331851764, -206.927855223303]
  metrics:
    stroke_amplitude_deg: 42.82830431150861
    mean_lift_N: 0.022220335134825648
    mean_lift_gf: 2.2658435994784814
    mean_drag_N: 0.016675007414677034
    lift_to_drag: 1.3325532386431036
    lift_coefficient: 1.3951307234225232
    aero_power_W: 0.0749525571536365
    damping_power_W: 0.0021522310904304575
    input_power_W: 0.0771077247924495
    rotation_amplitude_deg: 67.82844380174922
    alpha_midstroke_deg: 24.924134907681072
    flip_phase_deg: -22.3274136861548
    flip_duration: 0.22375
    floquet_multipliers:
    - [0.18830463643330064, 0.40665232213627733]
    - [0.18830463643330064, -0.40665232213627733]
    - [-0.0003547070229781761, 0.0003864891489537279]
    - [-0.0003547070229781761, -0.0003864891489537279]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.808371198150103e-05}
  stable: true
  collocation_multipliers:
  - [0.18830463643330064, 0.40665232213627733]
  - [0.18830463643330064, -0.40665232213627733]
  - [-0.0003547070229781761, 0.0003864891489537279]
  - [-0.0003547070229781761, -0.0003864891489537279]
  arclength: 49.74849853589514
  newton_iterations: 6
- parameter: 12.8555073314227
  frequency_hz: 12.8555073314
  initial_state: [-0.6125633614042434, -0.3706439660830947, 36.9242015500419, -206.0409728631102]
  metrics:
    stroke_amplitude_deg: 42.50279291260387
    mean_lift_N: 0.021919744873150113
    mean_lift_gf: 2.235191923149099
    mean_drag_N: 0.016517434401429047
    lift_to_drag: 1.3270671667540372
    lift_coefficient: 1.3929473048397485
    aero_power_W: 0.07379125544854287
    damping_power_W: 0.0021576114241265982
    input_power_W: 0.0759500116898458
    rotation_amplitude_deg: 67.82041206166909
    alpha_midstroke_deg: 24.947766842074074
    flip_phase_deg: -22.47048668123147
    flip_duration: 0.21925
    floquet_multipliers:
    - [0.1251236755574009, 0.22073292491246463]
    - [0.1251236755574009, -0.22073292491246463]
    - [0.014796311678959924, 0.0]
    - [6.460361209937674e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5073298224239362e-05}
  stable: true
  collocation_multipliers:
  - [0.1251236755574009, 0.22073292491246463]
  - [0.1251236755574009, -0.22073292491246463]
  - [0.014796311678959924, 0.0]
  - [6.460361209937674e-05, 0.0]
  arclength: 49.86820423113389
  newton_iterations: 5
- parameter: 12.86543978916978
  frequency_hz: 12.8654397892
  initial_state: [-0.6116853526721029, -0.3562533843883895, 36.6766530445565, -205.630586122938]
  metrics:
    stroke_amplitude_deg: 42.34468803501496
    mean_lift_N: 0.021754451788752863
    mean_lift_gf: 2.2183367193437986
    mean_drag_N: 0.016424355078941535
    lift_to_drag: 1.3245239575126637
    lift_coefficient: 1.390636314505755
    aero_power_W: 0.07319206165419936
    damping_power_W: 0.002163027577777553
    input_power_W: 0.07535556239959387
    rotation_amplitude_deg: 67.81753321887145
    alpha_midstroke_deg: 24.94166901937736
    flip_phase_deg: -22.612090869708773
    flip_duration: 0.21625000000000003
    floquet_multipliers:
    - [0.1440857543604125, 0.24333229522097272]
    - [0.1440857543604125, -0.24333229522097272]
    - [0.05724402607882331, 0.0]
    - [1.3847213907203456e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.279133243631952e-06}
  stable: true
  collocation_multipliers:
  - [0.1440857543604125, 0.24333229522097272]
  - [0.1440857543604125, -0.24333229522097272]
  - [0.05724402607882331, 0.0]
  - [1.3847213907203456e-05, 0.0]
  arclength: 49.94601293303907
  newton_iterations: 4
- parameter: 12.875630131162168
  frequency_hz: 12.8756301312
  initial_state: [-0.6110763710003654, -0.33593436981743985, 36.40674701907228, -205.21226045749472]
  metrics:
    stroke_amplitude_deg: 42.18428110155198
    mean_lift_N: 0.021560385091764934
    mean_lift_gf: 2.198547423612032
    mean_drag_N: 0.016304887107664867
    lift_to_drag: 1.3223265484389326
    lift_coefficient: 1.3865348663815693
    aero_power_W: 0.07252594459347805
    damping_power_W: 0.002171905006439335
    input_power_W: 0.07470195518756145
    rotation_amplitude_deg: 67.81630377602322
    alpha_midstroke_deg: 24.964750444789534
    flip_phase_deg: -22.854236875434555
    flip_duration: 0.21275000000000002
    floquet_multipliers:
    - [0.04791812501093079, 0.22972029929311766]
    - [0.04791812501093079, -0.22972029929311766]
    - [0.1532554926486122, 0.0]
    - [8.178336548558111e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.4959574133717056e-05}
  stable: true
  collocation_multipliers:
  - [0.04791812501093079, 0.22972029929311766]
  - [0.04791812501093079, -0.22972029929311766]
  - [0.1532554926486122, 0.0]
  - [8.178336548558111e-06, 0.0]
  arclength: 50.047164245515816
  newton_iterations: 7
- parameter: 12.879693997207005
  frequency_hz: 12.8796939972
  initial_state: [-0.6109583034919357, -0.32318629416837663, 36.28322586075176, -205.0386408391468]
  metrics:
    stroke_amplitude_deg: 42.1146361910098
    mean_lift_N: 0.021457432182687964
    mean_lift_gf: 2.188049148556129
    mean_drag_N: 0.01623811564651884
    lift_to_drag: 1.321423781538842
    lift_coefficient: 1.3836081869659134
    aero_power_W: 0.07221759692306241
    damping_power_W: 0.0021787421239589724
    input_power_W: 0.07439524558907172
    rotation_amplitude_deg: 67.81972781897036
    alpha_midstroke_deg: 24.972933269406195
    flip_phase_deg: -23.033105585758538
    flip_duration: 0.21050000000000002
    floquet_multipliers:
    - [-0.033783335124970386, 0.21289419072181676]
    - [-0.033783335124970386, -0.21289419072181676]
    - [0.1577101493186493, 0.0]
    - [9.913142392042039e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.4697954701362603e-05}
  stable: true
  collocation_multipliers:
  - [-0.033783335124970386, 0.21289419072181676]
  - [-0.033783335124970386, -0.21289419072181676]
  - [0.1577101493186493, 0.0]
  - [9.913142392042039e-06, 0.0]
  arclength: 50.10785503300186
  newton_iterations: 4
- parameter: 12.88394184558326
  frequency_hz: 12.8839418456
  initial_state: [-0.6111324626186606, -0.30541231972835375, 36.14222716072193, -204.83570344972105]
  metrics:
    stroke_amplitude_deg: 42.047027502743646
    mean_lift_N: 0.02133336825570081
    mean_lift_gf: 2.175398148776678
    mean_drag_N: 0.016149465411263567
    lift_to_drag: 1.3209953216669135
    lift_coefficient: 1.3791258273140148
    aero_power_W: 0.07185687817474942
    damping_power_W: 0.002187978019285026
    input_power_W: 0.07404757630636896
    rotation_amplitude_deg: 67.82407147721364
    alpha_midstroke_deg: 25.06623513274207
    flip_phase_deg: -23.296540143661606
    flip_duration: 0.20775000000000002
    floquet_multipliers:
    - [0.6294700155159831, 0.0]
    - [0.015867696176535665, 0.25844889374608776]
    - [0.015867696176535665, -0.25844889374608776]
    - [1.7928993880015093e-06, 0.0]
    stable: true
    periodicity_residual: 0.0003286056092986119
  verification: {status: verified, energy_balance_error: 3.673465723252287e-05}
  stable: true
  collocation_multipliers:
  - [1.3591142655335735, 0.0]
  - [0.0372982724839751, 0.22707611270062722]
  - [0.0372982724839751, -0.22707611270062722]
  - [1.0377087532467711e-06, 0.0]
  arclength: 50.18675305673372
  newton_iterations: 5
- parameter: 12.886209947602978
  frequency_hz: 12.8862099476
  initial_state: [-0.6118637226399596, -0.2803988012517765, 36.017047772878726, -204.65159379630063]
  metrics:
    stroke_amplitude_deg: 42.00480915424966
    mean_lift_N: 0.021191784786875365
    mean_lift_gf: 2.160960652911582
    mean_drag_N: 0.01603764672694149
    lift_to_drag: 1.3213774531693288
    lift_coefficient: 1.3722450368930459
    aero_power_W: 0.07152738484837862
    damping_power_W: 0.002202364763695382
    input_power_W: 0.07373057312972534
    rotation_amplitude_deg: 67.83375204359632
    alpha_midstroke_deg: 25.08842446590665
    flip_phase_deg: -23.708275468541757
    flip_duration: 0.20425000000000001
    floquet_multipliers:
    - [1.7813359803748396, 0.0]
    - [0.022234326138374567, 0.27816412773421334]
    - [0.022234326138374567, -0.27816412773421334]
    - [5.78021979898433e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.116928319392567e-05}
  stable: false
  collocation_multipliers:
  - [1.7813359803748396, 0.0]
  - [0.022234326138374567, 0.27816412773421334]
  - [0.022234326138374567, -0.27816412773421334]
  - [5.78021979898433e-07, 0.0]
  arclength: 50.28932048758514
  newton_iterations: 5
- parameter: 12.884650063959905
  frequency_hz: 12.884650064
  initial_state: [-0.6136683339413451, -0.24534876681146942, 35.93819966737594, -204.46480613969948]
  metrics:
    stroke_amplitude_deg: 42.02313802363517
    mean_lift_N: 0.021043224088783362
    mean_lift_gf: 2.1458116776660083
    mean_drag_N: 0.0158970898755979
    lift_to_drag: 1.3237154883979614
    lift_coefficient: 1.3617664677541947
    aero_power_W: 0.07129972551930758
    damping_power_W: 0.0022229408300999125
    input_power_W: 0.07352811573829768
    rotation_amplitude_deg: 67.84892462643727
    alpha_midstroke_deg: 25.20041945110592
    flip_phase_deg: -24.3354209440009
    flip_duration: 0.19949999999999998
    floquet_multipliers:
    - [3.8800243946716644, 0.0]
    - [0.0242163080211626, 0.3086857262305559]
    - [0.0242163080211626, -0.3086857262305559]
    - [2.2944794105508742e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.411299521918449e-05}
  stable: false
  collocation_multipliers:
  - [3.8800243946716644, 0.0]
  - [0.0242163080211626, 0.3086857262305559]
  - [0.0242163080211626, -0.3086857262305559]
  - [2.2944794105508742e-07, 0.0]
  arclength: 50.422658147691976
  newton_iterations: 5
- parameter: 12.873898109258745
  frequency_hz: 12.8738981093
  initial_state: [-0.6174875887806409, -0.1951497847911243, 35.99827550550819, -204.25806226461103]
  metrics:
    stroke_amplitude_deg: 42.180043068569184
    mean_lift_N: 0.02091387965254147
    mean_lift_gf: 2.1326222157965735
    mean_drag_N: 0.015726777953049883
    lift_to_drag: 1.3298260912042479
    lift_coefficient: 1.3455907806631189
    aero_power_W: 0.07141851141101627
    damping_power_W: 0.0022541820517321186
    input_power_W: 0.07367297693410567
    rotation_amplitude_deg: 67.88024445239496
    alpha_midstroke_deg: 26.07618464014255
    flip_phase_deg: -25.326654521106203
    flip_duration: 0.1935
    floquet_multipliers:
    - [17.645908566895066, 0.0]
    - [0.02552583978154296, 0.3057130269755883]
    - [0.02552583978154296, -0.3057130269755883]
    - [5.914874690790792e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.84769788164348e-06}
  stable: false
  collocation_multipliers:
  - [17.645908566895066, 0.0]
  - [0.02552583978154296, 0.3057130269755883]
  - [0.02552583978154296, -0.3057130269755883]
  - [5.914874690790792e-08, 0.0]
  arclength: 50.59599710583087
  newton_iterations: 7
- parameter: 12.865393865047642
  frequency_hz: 12.865393865
  initial_state: [-0.6202108207347239, -0.16526381289484202, 36.07948835606754, -204.04088247396982]
  metrics:
    stroke_amplitude_deg: 42.31582108935747
    mean_lift_N: 0.02086545379707329
    mean_lift_gf: 2.1276841528017507
    mean_drag_N: 0.015631649994134772
    lift_to_drag: 1.334820943720101
    lift_coefficient: 1.3356377594457938
    aero_power_W: 0.07161464247587862
    damping_power_W: 0.0022718654731640297
    input_power_W: 0.07389442816791265
    rotation_amplitude_deg: 67.89775449349321
    alpha_midstroke_deg: 26.593949289627826
    flip_phase_deg: -25.939578548864517
    flip_duration: 0.19050000000000003
    floquet_multipliers:
    - [17.12032746562603, 0.0]
    - [0.04159143843296123, 0.3449361552296997]
    - [0.04159143843296123, -0.3449361552296997]
    - [4.9058742669416484e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010718289682148415}
  stable: false
  collocation_multipliers:
  - [17.12032746562603, 0.0]
  - [0.04159143843296123, 0.3449361552296997]
  - [0.04159143843296123, -0.3449361552296997]
  - [4.9058742669416484e-08, 0.0]
  arclength: 50.7000004807142
  newton_iterations: 10
- parameter: 12.859035546100335
  frequency_hz: 12.8590355461
  initial_state: [-0.6218867801594237, -0.14765515105777097, 36.15714148766721, -203.89491122133893]
  metrics:
    stroke_amplitude_deg: 42.41130129985532
    mean_lift_N: 0.0208470234857687
    mean_lift_gf: 2.1258047840769985
    mean_drag_N: 0.015582077579372536
    lift_to_drag: 1.337884719131797
    lift_coefficient: 1.3297703249154798
    aero_power_W: 0.07181476400856932
    damping_power_W: 0.0022827069765211077
    input_power_W: 0.07409909304210198
    rotation_amplitude_deg: 67.91034107395191
    alpha_midstroke_deg: 26.958836088139996
    flip_phase_deg: -26.320978401533722
    flip_duration: 0.18875000000000003
    floquet_multipliers:
    - [16.791929795571214, 0.0]
    - [0.05103146696691982, 0.3230543141952465]
    - [0.05103146696691982, -0.3230543141952465]
    - [5.6726918440252544e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.189037604866554e-05}
  stable: false
  collocation_multipliers:
  - [16.791929795571214, 0.0]
  - [0.05103146696691982, 0.3230543141952465]
  - [0.05103146696691982, -0.3230543141952465]
  - [5.6726918440252544e-08, 0.0]
  arclength: 50.762402505644204
  newton_iterations: 5
- parameter: 12.940158178509337
  frequency_hz: 12.9401581785
  initial_state: [-0.6077982122474687, -0.12632646747268203, 34.93088547787995, -199.2442748357895]
  metrics:
    stroke_amplitude_deg: 41.254765085038024
    mean_lift_N: 0.020226805929850256
    mean_lift_gf: 2.0625601943426406
    mean_drag_N: 0.015379268127836621
    lift_to_drag: 1.315199511558001
    lift_coefficient: 1.3465189555092874
    aero_power_W: 0.06942448343550964
    damping_power_W: 0.0022321030941175072
    input_power_W: 0.07165490795073048
    rotation_amplitude_deg: 67.85539628258
    alpha_midstroke_deg: 28.96000501023991
    flip_phase_deg: -26.43568946104448
    flip_duration: 0.202
    floquet_multipliers:
    - [0.06359882756993437, 0.5345765209373567]
    - [0.06359882756993437, -0.5345765209373567]
    - [0.019641251726720713, 0.0]
    - [2.4112563917753817e-05, 0.0]
    stable: true
    periodicity_residual: 6.343808589487343e-05
  verification: {status: verified, energy_balance_error: -2.342587471907121e-05}
  stable: true
  collocation_multipliers:
  - [0.03050515515311611, 0.5493041091532701]
  - [0.03050515515311611, -0.5493041091532701]
  - [0.02065798639414441, 0.0]
  - [2.2354417088367912e-05, 0.0]
  arclength: 50.8435251380532
  newton_iterations: 2
- parameter: 12.988391431025045
  frequency_hz: 12.988391431
  initial_state: [-0.5993344940144921, -0.1301187815166807, 34.23612158623815, -197.04835867053652]
  metrics:
    stroke_amplitude_deg: 40.58926288767258
    mean_lift_N: 0.01991387122817547
    mean_lift_gf: 2.0306497354525215
    mean_drag_N: 0.01530799782444003
    lift_to_drag: 1.3008801971726125
    lift_coefficient: 1.3593622326933152
    aero_power_W: 0.06801756276909199
    damping_power_W: 0.0021989073992858908
    input_power_W: 0.07021483920144259
    rotation_amplitude_deg: 67.81787854752757
    alpha_midstroke_deg: 29.766039991925638
    flip_phase_deg: -26.15135195985195
    flip_duration: 0.21450000000000002
    floquet_multipliers:
    - [0.06262117465969562, 0.5202102685036839]
    - [0.06262117465969562, -0.5202102685036839]
    - [0.028147968590009675, 0.0]
    - [2.0761625325372727e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.3228237133945765e-05}
  stable: true
  collocation_multipliers:
  - [0.06262117465969562, 0.5202102685036839]
  - [0.06262117465969562, -0.5202102685036839]
  - [0.028147968590009675, 0.0]
  - [2.0761625325372727e-05, 0.0]
  arclength: 50.948984560184904
  newton_iterations: 4
- parameter: 13.055627030510184
  frequency_hz: 13.0556270305
  initial_state: [-0.5880623144718289, -0.13578544843020215, 33.28491555647802, -194.0949724107471]
  metrics:
    stroke_amplitude_deg: 39.69530151985513
    mean_lift_N: 0.01948230607097283
    mean_lift_gf: 1.9866423366769315
    mean_drag_N: 0.015200727771701426
    lift_to_drag: 1.281669296600538
    lift_coefficient: 1.3761927108976015
    aero_power_W: 0.06607610460127442
    damping_power_W: 0.002155178116064236
    input_power_W: 0.06823608428897612
    rotation_amplitude_deg: 67.76593654795788
    alpha_midstroke_deg: 30.69679850793744
    flip_phase_deg: -25.72092830894147
    flip_duration: 0.335
    floquet_multipliers:
    - [0.08802144310573698, 0.4945784519594882]
    - [0.08802144310573698, -0.4945784519594882]
    - [0.03223415378632594, 0.0]
    - [2.2638054379338383e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.03670453471059e-05}
  stable: true
  collocation_multipliers:
  - [0.08802144310573698, 0.4945784519594882]
  - [0.08802144310573698, -0.4945784519594882]
  - [0.03223415378632594, 0.0]
  - [2.2638054379338383e-05, 0.0]
  arclength: 51.086081808956116
  newton_iterations: 5
- parameter: 13.098081462790079
  frequency_hz: 13.0980814628
  initial_state: [-0.5810611645112742, -0.14005020676536822, 32.70114124681322, -192.29572955263336]
  metrics:
    stroke_amplitude_deg: 39.14362881344758
    mean_lift_N: 0.019212399908728306
    mean_lift_gf: 1.9591195677145923
    mean_drag_N: 0.015133589048341754
    lift_to_drag: 1.2695203925095009
    lift_coefficient: 1.386617400425424
    aero_power_W: 0.06488652842593554
    damping_power_W: 0.0021291311833114665
    input_power_W: 0.06701582588386285
    rotation_amplitude_deg: 67.73402024040207
    alpha_midstroke_deg: 31.256258143388543
    flip_phase_deg: -25.429465948197908
    flip_duration: 0.33225000000000005
    floquet_multipliers:
    - [0.17116123994792062, 0.4471226181888427]
    - [0.17116123994792062, -0.4471226181888427]
    - [0.023571523471467834, 0.0]
    - [3.6086628196268645e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.481124624667491e-06}
  stable: true
  collocation_multipliers:
  - [0.17116123994792062, 0.4471226181888427]
  - [0.17116123994792062, -0.4471226181888427]
  - [0.023571523471467834, 0.0]
  - [3.6086628196268645e-05, 0.0]
  arclength: 51.175195020657405
  newton_iterations: 5
- parameter: 13.155704333197992
  frequency_hz: 13.1557043332
  initial_state: [-0.5719890426022067, -0.14507405619418004, 31.920798587166708, -189.91575930545204]
  metrics:
    stroke_amplitude_deg: 38.42098480533846
    mean_lift_N: 0.01885044825341157
    mean_lift_gf: 1.9222107705905247
    mean_drag_N: 0.015033798650553211
    lift_to_drag: 1.2538712730942365
    lift_coefficient: 1.399809895599492
    aero_power_W: 0.06328415516795599
    damping_power_W: 0.002095929534396676
    input_power_W: 0.06538430547570187
    rotation_amplitude_deg: 67.69160980577584
    alpha_midstroke_deg: 31.954587611459328
    flip_phase_deg: -25.031526341787444
    flip_duration: 0.3285
    floquet_multipliers:
    - [-0.018107330877341205, 0.5173252202082009]
    - [-0.018107330877341205, -0.5173252202082009]
    - [0.05492789193540859, 0.0]
    - [1.5903353650312326e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.455331013299313e-05}
  stable: true
  collocation_multipliers:
  - [-0.018107330877341205, 0.5173252202082009]
  - [-0.018107330877341205, -0.5173252202082009]
  - [0.05492789193540859, 0.0]
  - [1.5903353650312326e-05, 0.0]
  arclength: 51.29104219586908
  newton_iterations: 5
- parameter: 13.237437961333093
  frequency_hz: 13.2374379613
  initial_state: [-0.5595551955694195, -0.15184477414590566, 30.847181834384347, -186.6717063286368]
  metrics:
    stroke_amplitude_deg: 37.43071632115606
    mean_lift_N: 0.01834341224070582
    mean_lift_gf: 1.8705074863185511
    mean_drag_N: 0.014885980886097022
    lift_to_drag: 1.232260902460107
    lift_coefficient: 1.417517878473943
    aero_power_W: 0.06107628410113164
    damping_power_W: 0.0020532717412195473
    input_power_W: 0.06313186903376972
    rotation_amplitude_deg: 67.63482876906211
    alpha_midstroke_deg: 32.92395234090601
    flip_phase_deg: -24.457628133457348
    flip_duration: 0.32275
    floquet_multipliers:
    - [-0.02664222120151917, 0.5072084015856752]
    - [-0.02664222120151917, -0.5072084015856752]
    - [0.06116089317203435, 0.0]
    - [1.7393574957819793e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.664062943063567e-05}
  stable: true
  collocation_multipliers:
  - [-0.02664222120151917, 0.5072084015856752]
  - [-0.02664222120151917, -0.5072084015856752]
  - [0.06116089317203435, 0.0]
  - [1.7393574957819793e-05, 0.0]
  arclength: 51.44164352364426
  newton_iterations: 5
- parameter: 13.285852895269153
  frequency_hz: 13.2858528953
  initial_state: [-0.5524432009566868, -0.15528338614649875, 30.227973957079758, -184.81981438130128]
  metrics:
    stroke_amplitude_deg: 36.8631821337223
    mean_lift_N: 0.01804610942138644
    mean_lift_gf: 1.8401910358161493
    mean_drag_N: 0.01479426015527268
    lift_to_drag: 1.2198047913166379
    lift_coefficient: 1.4273537963162675
    aero_power_W: 0.05979895444202735
    damping_power_W: 0.002030537842496257
    input_power_W: 0.061829113442090786
    rotation_amplitude_deg: 67.60217759578114
    alpha_midstroke_deg: 33.50345896648257
    flip_phase_deg: -24.120794437686865
    flip_duration: 0.31925
    floquet_multipliers:
    - [-0.0409145091336757, 0.5037708156994574]
    - [-0.0409145091336757, -0.5037708156994574]
    - [0.06493832612478197, 0.0]
    - [1.829835777192675e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.127249959242425e-06}
  stable: true
  collocation_multipliers:
  - [-0.0409145091336757, 0.5037708156994574]
  - [-0.0409145091336757, -0.5037708156994574]
  - [0.06493832612478197, 0.0]
  - [1.829835777192675e-05, 0.0]
  arclength: 51.53953438669812
  newton_iterations: 5
- parameter: 13.35206080321817
  frequency_hz: 13.3520608032
  initial_state: [-0.5431018480257769, -0.15852117419040476, 29.396821154851537, -182.3666341271351]
  metrics:
    stroke_amplitude_deg: 36.11211161165462
    mean_lift_N: 0.017642571337505346
    mean_lift_gf: 1.7990416031473893
    mean_drag_N: 0.014659821955608597
    lift_to_drag: 1.2034642297108935
    lift_coefficient: 1.4397002582156206
    aero_power_W: 0.05807513444357203
    damping_power_W: 0.002002726731457197
    input_power_W: 0.06007769158488607
    rotation_amplitude_deg: 67.55847068829947
    alpha_midstroke_deg: 34.25297389221617
    flip_phase_deg: -23.678682730422814
    flip_duration: 0.314
    floquet_multipliers:
    - [-0.007012235861129423, 0.4890398328473537]
    - [-0.007012235861129423, -0.4890398328473537]
    - [0.05301456612937982, 0.0]
    - [2.742651419413743e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.8228471946477928e-06}
  stable: true
  collocation_multipliers:
  - [-0.007012235861129423, 0.4890398328473537]
  - [-0.007012235861129423, -0.4890398328473537]
  - [0.05301456612937982, 0.0]
  - [2.742651419413743e-05, 0.0]
  arclength: 51.666792508668145
  newton_iterations: 5
- parameter: 13.391508198580393
  frequency_hz: 13.3915081986
  initial_state: [-0.5377391813919514, -0.15953928054242822, 28.9099592557984, -180.9498426895472]
  metrics:
    stroke_amplitude_deg: 35.67787790957137
    mean_lift_N: 0.01740366347813928
    mean_lift_gf: 1.7746797813870467
    mean_drag_N: 0.014574689551690603
    lift_to_drag: 1.1941018308771132
    lift_coefficient: 1.446426051190525
    aero_power_W: 0.05706010239183627
    damping_power_W: 0.0019879759810307205
    input_power_W: 0.05905036546329975
    rotation_amplitude_deg: 67.53425816734342
    alpha_midstroke_deg: 34.67412033168072
    flip_phase_deg: -23.429339789798163
    flip_duration: 0.31125
    floquet_multipliers:
    - [-0.037430419547748194, 0.49235328484339597]
    - [-0.037430419547748194, -0.49235328484339597]
    - [0.06066091579008993, 0.0]
    - [2.6075880243030772e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.87311816754282e-05}
  stable: true
  collocation_multipliers:
  - [-0.037430419547748194, 0.49235328484339597]
  - [-0.037430419547748194, -0.49235328484339597]
  - [0.06066091579008993, 0.0]
  - [2.6075880243030772e-05, 0.0]
  arclength: 51.74951028794866
  newton_iterations: 5
- parameter: 13.444786148467463
  frequency_hz: 13.4447861485
  initial_state: [-0.5306262048397702, -0.16016022780508132, 28.26476363246162, -179.09537008629775]
  metrics:
    stroke_amplitude_deg: 35.10250282231905
    mean_lift_N: 0.017081787257929026
    mean_lift_gf: 1.7418575413550015
    mean_drag_N: 0.014456923390636242
    lift_to_drag: 1.181564486188874
    lift_coefficient: 1.4549963922682065
    aero_power_W: 0.05571401894902045
    damping_power_W: 0.0019703371191239923
    input_power_W: 0.05768510744217318
    rotation_amplitude_deg: 67.50205981031642
    alpha_midstroke_deg: 35.22532506136456
    flip_phase_deg: -23.10801795298578
    flip_duration: 0.30675
    floquet_multipliers:
    - [-0.010703542402081573, 0.4792164116589251]
    - [-0.010703542402081573, -0.4792164116589251]
    - [0.04771727329058432, 0.0]
    - [3.878200225740131e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3025442129767711e-05}
  stable: true
  collocation_multipliers:
  - [-0.010703542402081573, 0.4792164116589251]
  - [-0.010703542402081573, -0.4792164116589251]
  - [0.04771727329058432, 0.0]
  - [3.878200225740131e-05, 0.0]
  arclength: 51.85704340101333
  newton_iterations: 5
- parameter: 13.476927236303656
  frequency_hz: 13.4769272363
  initial_state: [-0.5264349914001715, -0.15985763164091368, 27.880582989540322, -178.0081337268389]
  metrics:
    stroke_amplitude_deg: 34.76225438849672
    mean_lift_N: 0.016887567935102713
    mean_lift_gf: 1.722052682119043
    mean_drag_N: 0.014382916953242437
    lift_to_drag: 1.1741406830062824
    lift_coefficient: 1.4597619741178323
    aero_power_W: 0.05491010586157048
    damping_power_W: 0.0019610562143442564
    input_power_W: 0.05687039110477103
    rotation_amplitude_deg: 67.48462448925497
    alpha_midstroke_deg: 35.547142467350376
    flip_phase_deg: -22.927538319768804
    flip_duration: 0.30400000000000005
    floquet_multipliers:
    - [0.03697636896306116, 0.45074663400479387]
    - [0.03697636896306116, -0.45074663400479387]
    - [0.0287771600456846, 0.0]
    - [7.740385155942683e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.3556635161642778e-05}
  stable: true
  collocation_multipliers:
  - [0.03697636896306116, 0.45074663400479387]
  - [0.03697636896306116, -0.45074663400479387]
  - [0.0287771600456846, 0.0]
  - [7.740385155942683e-05, 0.0]
  arclength: 51.92693992450536
  newton_iterations: 4
- parameter: 13.518933484919168
  frequency_hz: 13.5189334849
  initial_state: [-0.521131688890491, -0.15830304181739363, 27.381881643370278, -176.6212119185]
  metrics:
    stroke_amplitude_deg: 34.327584729576
    mean_lift_N: 0.016633406956698786
    mean_lift_gf: 1.6961354750805613
    mean_drag_N: 0.014280925930122212
    lift_to_drag: 1.1647288864942977
    lift_coefficient: 1.4652860880808896
    aero_power_W: 0.053861007964176116
    damping_power_W: 0.0019504530330194296
    input_power_W: 0.055812387520882745
    rotation_amplitude_deg: 67.46057454986446
    alpha_midstroke_deg: 35.9930032614011
    flip_phase_deg: -22.713959797383765
    flip_duration: 0.30075
    floquet_multipliers:
    - [0.023243382744335996, 0.45414970529737314]
    - [0.023243382744335996, -0.45414970529737314]
    - [0.0288961604596272, 0.0]
    - [8.409986832344872e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6600681826270638e-05}
  stable: true
  collocation_multipliers:
  - [0.023243382744335996, 0.45414970529737314]
  - [0.023243382744335996, -0.45414970529737314]
  - [0.0288961604596272, 0.0]
  - [8.409986832344872e-05, 0.0]
  arclength: 52.01780540504501
  newton_iterations: 5
- parameter: 13.575027162733164
  frequency_hz: 13.5750271627
  initial_state: [-0.5142381305103584, -0.15454431340124802, 26.725218446131088, -174.83644259510427]
  metrics:
    stroke_amplitude_deg: 33.760047831569274
    mean_lift_N: 0.01629286392325744
    mean_lift_gf: 1.6614097498388787
    mean_drag_N: 0.01413809386424972
    lift_to_drag: 1.1524088098224032
    lift_coefficient: 1.471710811974008
    aero_power_W: 0.05247539318631081
    damping_power_W: 0.0019391607971031084
    input_power_W: 0.054416470522374326
    rotation_amplitude_deg: 67.43185929959297
    alpha_midstroke_deg: 36.570073134879294
    flip_phase_deg: -22.467153859809898
    flip_duration: 0.29550000000000004
    floquet_multipliers:
    - [0.034252858586424115, 0.43670063513981844]
    - [0.034252858586424115, -0.43670063513981844]
    - [0.01795993255020027, 0.0]
    - [0.00016393530272177447, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.521983219437598e-05}
  stable: true
  collocation_multipliers:
  - [0.034252858586424115, 0.43670063513981844]
  - [0.034252858586424115, -0.43670063513981844]
  - [0.01795993255020027, 0.0]
  - [0.00016393530272177447, 0.0]
  arclength: 52.13593052974655
  newton_iterations: 7
- parameter: 13.605317878293878
  frequency_hz: 13.6053178783
  initial_state: [-0.5105967267673226, -0.15151841636249047, 26.373610616808588, -173.9044033663462]
  metrics:
    stroke_amplitude_deg: 33.45874715424801
    mean_lift_N: 0.016106825282427337
    mean_lift_gf: 1.6424390880093953
    mean_drag_N: 0.014057314573438904
    lift_to_drag: 1.14579674505264
    lift_coefficient: 1.4746392272103197
    aero_power_W: 0.05173188987481875
    damping_power_W: 0.00193463611886922
    input_power_W: 0.053667267257306625
    rotation_amplitude_deg: 67.4169645056478
    alpha_midstroke_deg: 36.91566615437124
    flip_phase_deg: -22.357137922611777
    flip_duration: 0.29275
    floquet_multipliers:
    - [-0.037149125007043066, 0.47389068161163456]
    - [-0.037149125007043066, -0.47389068161163456]
    - [0.033733952532985056, 0.0]
    - [7.858877621630487e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3812210990783783e-05}
  stable: true
  collocation_multipliers:
  - [-0.037149125007043066, 0.47389068161163456]
  - [-0.037149125007043066, -0.47389068161163456]
  - [0.033733952532985056, 0.0]
  - [7.858877621630487e-05, 0.0]
  arclength: 52.20680560456748
  newton_iterations: 4
- parameter: 13.645194039798536
  frequency_hz: 13.6451940398
  initial_state: [-0.5059254112676143, -0.14620213350601743, 25.91287671402741, -172.7101713953492]
  metrics:
    stroke_amplitude_deg: 33.06911475894107
    mean_lift_N: 0.015859834481526495
    mean_lift_gf: 1.6172530355958963
    mean_drag_N: 0.013945665804540324
    lift_to_drag: 1.1372590383144683
    lift_coefficient: 1.477769338806928
    aero_power_W: 0.050754771114948916
    damping_power_W: 0.001930356494689471
    input_power_W: 0.052685230203288885
    rotation_amplitude_deg: 67.397454578712
    alpha_midstroke_deg: 37.33732501923362
    flip_phase_deg: -22.243359487693738
    flip_duration: 0.28875
    floquet_multipliers:
    - [-0.00507649464399057, 0.45237374230481847]
    - [-0.00507649464399057, -0.45237374230481847]
    - [0.01634036942034105, 0.0]
    - [0.00019732253998868996, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9472943385228806e-06}
  stable: true
  collocation_multipliers:
  - [-0.00507649464399057, 0.45237374230481847]
  - [-0.00507649464399057, -0.45237374230481847]
  - [0.01634036942034105, 0.0]
  - [0.00019732253998868996, 0.0]
  arclength: 52.29894320183468
  newton_iterations: 5
- parameter: 13.668922893673136
  frequency_hz: 13.6689228937
  initial_state: [-0.5032281543917297, -0.14209631699649342, 25.63828929918258, -172.01499514536388]
  metrics:
    stroke_amplitude_deg: 32.841339524391124
    mean_lift_N: 0.015710865972353834
    mean_lift_gf: 1.6020624751932449
    mean_drag_N: 0.013875214559960072
    lift_to_drag: 1.1322971550790235
    lift_coefficient: 1.4791165012236447
    aero_power_W: 0.050170265588136156
    damping_power_W: 0.0019288099881921098
    input_power_W: 0.05210021366003663
    rotation_amplitude_deg: 67.38766426848258
    alpha_midstroke_deg: 37.59607142038488
    flip_phase_deg: -22.196930406175426
    flip_duration: 0.28625
    floquet_multipliers:
    - [-0.02332128136678943, 0.46258459728339363]
    - [-0.02332128136678943, -0.46258459728339363]
    - [0.016518374614124316, 0.0]
    - [0.00019612778869279162, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.1844127469204784e-05}
  stable: true
  collocation_multipliers:
  - [-0.02332128136678943, 0.46258459728339363]
  - [-0.02332128136678943, -0.46258459728339363]
  - [0.016518374614124316, 0.0]
  - [0.00019612778869279162, 0.0]
  arclength: 52.35883264005836
  newton_iterations: 4
- parameter: 13.699530320457633
  frequency_hz: 13.6995303205
  initial_state: [-0.49979934080623667, -0.1357809960205753, 25.28428598444612, -171.13721726135793]
  metrics:
    stroke_amplitude_deg: 32.55018172210258
    mean_lift_N: 0.015515426431186438
    mean_lift_gf: 1.5821331883147087
    mean_drag_N: 0.01378102391679877
    lift_to_drag: 1.1258544013027558
    lift_coefficient: 1.48032848722068
    aero_power_W: 0.04941679058489994
    damping_power_W: 0.001928093142387513
    input_power_W: 0.05134563328146903
    rotation_amplitude_deg: 67.37488713201648
    alpha_midstroke_deg: 37.90842649284025
    flip_phase_deg: -22.162401276948234
    flip_duration: 0.28300000000000003
    floquet_multipliers:
    - [-0.00358922554345395, 0.4447779920981548]
    - [-0.00358922554345395, -0.4447779920981548]
    - [0.0051152716054377444, 0.0]
    - [0.0007332939321718392, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4598206968548692e-05}
  stable: true
  collocation_multipliers:
  - [-0.00358922554345395, 0.4447779920981548]
  - [-0.00358922554345395, -0.4447779920981548]
  - [0.0051152716054377444, 0.0]
  - [0.0007332939321718392, 0.0]
  arclength: 52.436688909749144
  newton_iterations: 5
- parameter: 13.718032282849594
  frequency_hz: 13.7180322828
  initial_state: [-0.49776990909787117, -0.13125996483399677, 25.069519168334917, -170.61514103510743]
  metrics:
    stroke_amplitude_deg: 32.37613330237171
    mean_lift_N: 0.015395302609385042
    mean_lift_gf: 1.5698839674491332
    mean_drag_N: 0.013721332704224046
    lift_to_drag: 1.1219976179606572
    lift_coefficient: 1.4807004242795303
    aero_power_W: 0.048959256909993934
    damping_power_W: 0.0019283961480654418
    input_power_W: 0.05088824651313979
    rotation_amplitude_deg: 67.36777002828616
    alpha_midstroke_deg: 38.108618458140455
    flip_phase_deg: -22.15833385065858
    flip_duration: 0.281
    floquet_multipliers:
    - [0.0013893439740819413, 0.4350061906941811]
    - [0.0013893439740819413, -0.4350061906941811]
    - [0.0035808527311885436, 0.0]
    - [0.0011509983853583, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1661928265962073e-05}
  stable: true
  collocation_multipliers:
  - [0.0013893439740819413, 0.4350061906941811]
  - [0.0013893439740819413, -0.4350061906941811]
  - [0.0035808527311885436, 0.0]
  - [0.0011509983853583, 0.0]
  arclength: 52.48729548504816
  newton_iterations: 4
- parameter: 13.741548258917314
  frequency_hz: 13.7415482589
  initial_state: [-0.4952283325991385, -0.12464942873082675, 24.79535073198534, -169.96033210180642]
  metrics:
    stroke_amplitude_deg: 32.15647765123984
    mean_lift_N: 0.015239609795375898
    mean_lift_gf: 1.554007718780205
    mean_drag_N: 0.01364239698735827
    lift_to_drag: 1.117077138973282
    lift_coefficient: 1.480737726269794
    aero_power_W: 0.04837582621975933
    damping_power_W: 0.001929719228513749
    input_power_W: 0.05030482347941168
    rotation_amplitude_deg: 67.35911156895388
    alpha_midstroke_deg: 38.379502612833186
    flip_phase_deg: -22.17442455746738
    flip_duration: 0.278
    floquet_multipliers:
    - [0.025110504245162944, 0.4002733908048359]
    - [0.025110504245162944, -0.4002733908048359]
    - [-0.0016654747490583459, 0.0015342594761306937]
    - [-0.0016654747490583459, -0.0015342594761306937]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.4351881419374112e-05}
  stable: true
  collocation_multipliers:
  - [0.025110504245162944, 0.4002733908048359]
  - [0.025110504245162944, -0.4002733908048359]
  - [-0.0016654747490583459, 0.0015342594761306937]
  - [-0.0016654747490583459, -0.0015342594761306937]
  arclength: 52.55308403293687
  newton_iterations: 4
- parameter: 13.770875176579318
  frequency_hz: 13.7708751766
  initial_state: [-0.4921661983826445, -0.11455244119437037, 24.448333554055388, -169.1498646120548]
  metrics:
    stroke_amplitude_deg: 31.88636880480513
    mean_lift_N: 0.0150392855965941
    mean_lift_gf: 1.5335803354452437
    mean_drag_N: 0.01353648870418376
    lift_to_drag: 1.111018220843775
    lift_coefficient: 1.4798120672963704
    aero_power_W: 0.04763694444332283
    damping_power_W: 0.0019329463373629649
    input_power_W: 0.049569016897296626
    rotation_amplitude_deg: 67.34939702859947
    alpha_midstroke_deg: 38.731869452404624
    flip_phase_deg: -22.237588264857774
    flip_duration: 0.27425
    floquet_multipliers:
    - [0.01653653565289563, 0.4024288603948493]
    - [0.01653653565289563, -0.4024288603948493]
    - [-0.0022911305989345696, 0.0004835000592174505]
    - [-0.0022911305989345696, -0.0004835000592174505]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.7629629229473898e-05}
  stable: true
  collocation_multipliers:
  - [0.01653653565289563, 0.4024288603948493]
  - [0.01653653565289563, -0.4024288603948493]
  - [-0.0022911305989345696, 0.0004835000592174505]
  - [-0.0022911305989345696, -0.0004835000592174505]
  arclength: 52.6386091451922
  newton_iterations: 6
- parameter: 13.797864234042397
  frequency_hz: 13.797864234
  initial_state: [-0.4894289363881745, -0.10306302798940856, 24.122523465175124, -168.4058559427439]
  metrics:
    stroke_amplitude_deg: 31.639791764642332
    mean_lift_N: 0.01484648363036966
    mean_lift_gf: 1.5139200063599354
    mean_drag_N: 0.013430883369075646
    lift_to_drag: 1.1053988946515168
    lift_coefficient: 1.4779005377667807
    aero_power_W: 0.046946181955577634
    damping_power_W: 0.0019379499020985584
    input_power_W: 0.04888120985950835
    rotation_amplitude_deg: 67.34204909681728
    alpha_midstroke_deg: 39.06815956804781
    flip_phase_deg: -22.34857633607261
    flip_duration: 0.2705
    floquet_multipliers:
    - [0.01631521968015892, 0.3915850846360291]
    - [0.01631521968015892, -0.3915850846360291]
    - [-0.0018733371522805054, 0.0016592865882659805]
    - [-0.0018733371522805054, -0.0016592865882659805]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.977753366258243e-05}
  stable: true
  collocation_multipliers:
  - [0.01631521968015892, 0.3915850846360291]
  - [0.01631521968015892, -0.3915850846360291]
  - [-0.0018733371522805054, 0.0016592865882659805]
  - [-0.0018733371522805054, -0.0016592865882659805]
  arclength: 52.724134257447524
  newton_iterations: 6
- parameter: 13.809896031493208
  frequency_hz: 13.8098960315
  initial_state: [-0.4882584185779026, -0.09702859494183906, 23.973785817701486, -168.06982642602648]
  metrics:
    stroke_amplitude_deg: 31.531302468065928
    mean_lift_N: 0.014757404474837348
    mean_lift_gf: 1.5048364604464672
    mean_drag_N: 0.013379935116435732
    lift_to_drag: 1.1029503765462623
    lift_coefficient: 1.4765831654849757
    aero_power_W: 0.04663099245234863
    damping_power_W: 0.0019408243828925734
    input_power_W: 0.04856931710275081
    rotation_amplitude_deg: 67.33795055318876
    alpha_midstroke_deg: 39.202224196798404
    flip_phase_deg: -22.41895646175233
    flip_duration: 0.2685
    floquet_multipliers:
    - [0.005052335809912281, 0.4284607175801136]
    - [0.005052335809912281, -0.4284607175801136]
    - [-0.001914793221867663, 0.0012630898553492337]
    - [-0.001914793221867663, -0.0012630898553492337]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.146731804162234e-05}
  stable: true
  collocation_multipliers:
  - [0.005052335809912281, 0.4284607175801136]
  - [0.005052335809912281, -0.4284607175801136]
  - [-0.001914793221867663, 0.0012630898553492337]
  - [-0.001914793221867663, -0.0012630898553492337]
  arclength: 52.76689681357519
  newton_iterations: 4
- parameter: 13.82490666853691
  frequency_hz: 13.8249066685
  initial_state: [-0.48687283203256365, -0.08850156427781966, 23.78360324714427, -167.64070006474617]
  metrics:
    stroke_amplitude_deg: 31.39840596774055
    mean_lift_N: 0.014643283556505543
    mean_lift_gf: 1.49319936538018
    mean_drag_N: 0.013311745492406435
    lift_to_drag: 1.1000273078281637
    lift_coefficient: 1.4743867742456642
    aero_power_W: 0.04622753220412783
    damping_power_W: 0.0019449344666837586
    input_power_W: 0.04817369442958098
    rotation_amplitude_deg: 67.33516004602697
    alpha_midstroke_deg: 39.40588289130913
    flip_phase_deg: -22.52842636837871
    flip_duration: 0.2665
    floquet_multipliers:
    - [0.01786264365917682, 0.35179058685666914]
    - [0.01786264365917682, -0.35179058685666914]
    - [0.007128710588945775, 0.0]
    - [0.0011664545179292224, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.548608289087217e-05}
  stable: true
  collocation_multipliers:
  - [0.01786264365917682, 0.35179058685666914]
  - [0.01786264365917682, -0.35179058685666914]
  - [0.007128710588945775, 0.0]
  - [0.0011664545179292224, 0.0]
  arclength: 52.82248813654115
  newton_iterations: 3
- parameter: 13.842831944708008
  frequency_hz: 13.8428319447
  initial_state: [-0.4852213623741593, -0.07660652316994182, 23.55044957607341, -167.11819460425866]
  metrics:
    stroke_amplitude_deg: 31.237769568068195
    mean_lift_N: 0.014498336328885853
    mean_lift_gf: 1.47841886157718
    mean_drag_N: 0.01322511787898807
    lift_to_drag: 1.0962727486853376
    lift_coefficient: 1.4710275773893964
    aero_power_W: 0.04574023582411639
    damping_power_W: 0.0019515415215771567
    input_power_W: 0.04769128622977305
    rotation_amplitude_deg: 67.33142646731753
    alpha_midstroke_deg: 39.64409481671381
    flip_phase_deg: -22.7019480335358
    flip_duration: 0.26325000000000004
    floquet_multipliers:
    - [0.023418676648749047, 0.3974915836570021]
    - [0.023418676648749047, -0.3974915836570021]
    - [0.010733143757348539, 0.0]
    - [0.0006551371852674761, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0297812437551694e-05}
  stable: true
  collocation_multipliers:
  - [0.023418676648749047, 0.3974915836570021]
  - [0.023418676648749047, -0.3974915836570021]
  - [0.010733143757348539, 0.0]
  - [0.0006551371852674761, 0.0]
  arclength: 52.8947568563969
  newton_iterations: 5
- parameter: 13.86385910506148
  frequency_hz: 13.8638591051
  initial_state: [-0.4834475626262143, -0.059077260701632814, 23.259826160371787, -166.457270286703]
  metrics:
    stroke_amplitude_deg: 31.05235803874908
    mean_lift_N: 0.014314584205092703
    mean_lift_gf: 1.45968135959708
    mean_drag_N: 0.013108784386729968
    lift_to_drag: 1.0919841064426514
    lift_coefficient: 1.4653246874176111
    aero_power_W: 0.045139087053763724
    damping_power_W: 0.001961608194817481
    input_power_W: 0.04710055206414284
    rotation_amplitude_deg: 67.32894178129547
    alpha_midstroke_deg: 39.94276947136843
    flip_phase_deg: -22.986225000983623
    flip_duration: 0.25925000000000004
    floquet_multipliers:
    - [0.01011553764905554, 0.337174826775164]
    - [0.01011553764905554, -0.337174826775164]
    - [0.05464919531689512, 0.0]
    - [0.00018782743652979167, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.0399736752360393e-06}
  stable: true
  collocation_multipliers:
  - [0.01011553764905554, 0.337174826775164]
  - [0.01011553764905554, -0.337174826775164]
  - [0.05464919531689512, 0.0]
  - [0.00018782743652979167, 0.0]
  arclength: 52.98870619220938
  newton_iterations: 5
- parameter: 13.886199003864244
  frequency_hz: 13.8861990039
  initial_state: [-0.48182169411349174, -0.03314787572352839, 22.914703013419604, -165.6341328568658]
  metrics:
    stroke_amplitude_deg: 30.85720554435617
    mean_lift_N: 0.014089023283075357
    mean_lift_gf: 1.436680546677546
    mean_drag_N: 0.012956396550036794
    lift_to_drag: 1.0874183441873233
    lift_coefficient: 1.4558395097046075
    aero_power_W: 0.04444323045267619
    damping_power_W: 0.001977123751458189
    input_power_W: 0.046420777288824586
    rotation_amplitude_deg: 67.33028495908731
    alpha_midstroke_deg: 40.33153027187959
    flip_phase_deg: -23.45459355593335
    flip_duration: 0.25375000000000003
    floquet_multipliers:
    - [-0.015639960680897444, 0.2973198093269741]
    - [-0.015639960680897444, -0.2973198093269741]
    - [0.19615834608804322, 0.0]
    - [7.722270674116733e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.114123349892486e-06}
  stable: true
  collocation_multipliers:
  - [-0.015639960680897444, 0.2973198093269741]
  - [-0.015639960680897444, -0.2973198093269741]
  - [0.19615834608804322, 0.0]
  - [7.722270674116733e-05, 0.0]
  arclength: 53.1108403287656
  newton_iterations: 6
- parameter: 13.901810466357277
  frequency_hz: 13.9018104664
  initial_state: [-0.48106835961112315, -0.004683340285644931, 22.617882272023593, -164.84571544846472]
  metrics:
    stroke_amplitude_deg: 30.72321921055187
    mean_lift_N: 0.013887257214693702
    mean_lift_gf: 1.4161061335617873
    mean_drag_N: 0.012808006268977516
    lift_to_drag: 1.0842637740059713
    lift_coefficient: 1.444284947912166
    aero_power_W: 0.043872133901155394
    damping_power_W: 0.0019943501817085785
    input_power_W: 0.04586795992301682
    rotation_amplitude_deg: 67.33354687932665
    alpha_midstroke_deg: 40.66026640858897
    flip_phase_deg: -24.01349744057572
    flip_duration: 0.24850000000000003
    floquet_multipliers:
    - [0.3434377716637411, 0.0]
    - [-0.1555645611996731, 0.2832022147964267]
    - [-0.1555645611996731, -0.2832022147964267]
    - [4.0840204477396754e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.21758402886673e-05}
  stable: true
  collocation_multipliers:
  - [0.3434377716637411, 0.0]
  - [-0.1555645611996731, 0.2832022147964267]
  - [-0.1555645611996731, -0.2832022147964267]
  - [4.0840204477396754e-05, 0.0]
  arclength: 53.23297446532182
  newton_iterations: 5
- parameter: 13.91247907523601
  frequency_hz: 13.9124790752
  initial_state: [-0.48133977099969905, 0.03702097867433157, 22.29144005577, -163.77670532223834]
  metrics:
    stroke_amplitude_deg: 30.633931222792405
    mean_lift_N: 0.013653612528523571
    mean_lift_gf: 1.3922810061054052
    mean_drag_N: 0.012617380295004114
    lift_to_drag: 1.082127367907723
    lift_coefficient: 1.4260857192353542
    aero_power_W: 0.043302627096751256
    damping_power_W: 0.002019601539301785
    input_power_W: 0.04532225344293929
    rotation_amplitude_deg: 67.34507489843844
    alpha_midstroke_deg: 41.03972079909417
    flip_phase_deg: -24.891897195425557
    flip_duration: 0.24175000000000002
    floquet_multipliers:
    - [0.8652004870797972, 0.0]
    - [-0.12925611594314834, 0.308748246133543]
    - [-0.12925611594314834, -0.308748246133543]
    - [1.7230594348898262e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.473445021777448e-07}
  stable: true
  collocation_multipliers:
  - [0.8652004870797972, 0.0]
  - [-0.12925611594314834, 0.308748246133543]
  - [-0.12925611594314834, -0.308748246133543]
  - [1.7230594348898262e-05, 0.0]
  arclength: 53.391748842844905
  newton_iterations: 7
- parameter: 13.913764146432701
  frequency_hz: 13.9137641464
  initial_state: [-0.48209506898010607, 0.061635516391753783, 22.14067169102021, -163.14155300152095]
  metrics:
    stroke_amplitude_deg: 30.626296915701808
    mean_lift_N: 0.013541720575647844
    mean_lift_gf: 1.380871202260491
    mean_drag_N: 0.012514687023663816
    lift_to_drag: 1.082066259431181
    lift_coefficient: 1.4148427297741033
    aero_power_W: 0.04307315519766543
    damping_power_W: 0.0020341122385955555
    input_power_W: 0.045107973367927295
    rotation_amplitude_deg: 67.35431328763833
    alpha_midstroke_deg: 41.197315367870644
    flip_phase_deg: -25.432200507919283
    flip_duration: 0.23825000000000002
    floquet_multipliers:
    - [-0.16761363632500026, 0.3411232706568604]
    - [-0.16761363632500026, -0.3411232706568604]
    - [1.2060422423690746e-05, 0.0]
    - [1.034531145868072, 0.0]
    stable: false
    periodicity_residual: 0.0001129910118567511
  verification: {status: verified, energy_balance_error: 1.564982005629902e-05}
  stable: false
  collocation_multipliers:
  - [1.4705933650995684, 0.0]
  - [-0.12353601716271184, 0.30830230664666614]
  - [-0.12353601716271184, -0.30830230664666614]
  - [1.1069815978381492e-05, 0.0]
  arclength: 53.48701346935876
  newton_iterations: 5
- parameter: 13.910423819996518
  frequency_hz: 13.91042382
  initial_state: [-0.4837336322464514, 0.09591906427783908, 21.97319987023046, -162.22542918450134]
  metrics:
    stroke_amplitude_deg: 30.66055404277672
    mean_lift_N: 0.013411451346730142
    mean_lift_gf: 1.3675874377825397
    mean_drag_N: 0.01238249387776476
    lift_to_drag: 1.0830977571338098
    lift_coefficient: 1.398774248862249
    aero_power_W: 0.04286859940602945
    damping_power_W: 0.0020540447787001375
    input_power_W: 0.04492165468170013
    rotation_amplitude_deg: 67.36818189178923
    alpha_midstroke_deg: 41.39699757173118
    flip_phase_deg: -26.208047172965916
    flip_duration: 0.2335
    floquet_multipliers:
    - [1.6982667315096107, 0.0]
    - [-0.1725536708823136, 0.36769631221429644]
    - [-0.1725536708823136, -0.36769631221429644]
    - [7.097124907046729e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.202730590558025e-05}
  stable: false
  collocation_multipliers:
  - [1.6982667315096107, 0.0]
  - [-0.1725536708823136, 0.36769631221429644]
  - [-0.1725536708823136, -0.36769631221429644]
  - [7.097124907046729e-06, 0.0]
  arclength: 53.61085748382676
  newton_iterations: 5
- parameter: 13.89831357688738
  frequency_hz: 13.8983135769
  initial_state: [-0.48695061512026316, 0.14351667469808022, 21.79844536380352, -160.82852705614192]
  metrics:
    stroke_amplitude_deg: 30.777669598239488
    mean_lift_N: 0.013269608769297694
    mean_lift_gf: 1.3531235201926952
    mean_drag_N: 0.012212218958813265
    lift_to_drag: 1.0865845768120082
    lift_coefficient: 1.3758624286682366
    aero_power_W: 0.04274800250303371
    damping_power_W: 0.002080622980843874
    input_power_W: 0.04482733921215666
    rotation_amplitude_deg: 67.39008139190328
    alpha_midstroke_deg: 41.57848702167285
    flip_phase_deg: -27.315840085544142
    flip_duration: 0.22775
    floquet_multipliers:
    - [1.591661829279016, 0.0]
    - [-0.2704051367569719, 0.53282821098972]
    - [-0.2704051367569719, -0.53282821098972]
    - [3.5439815523622123e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.86939118745665e-05}
  stable: false
  collocation_multipliers:
  - [1.591661829279016, 0.0]
  - [-0.2704051367569719, 0.53282821098972]
  - [-0.2704051367569719, -0.53282821098972]
  - [3.5439815523622123e-06, 0.0]
  arclength: 53.771854702635174
  newton_iterations: 5
- parameter: 13.869220356064217
  frequency_hz: 13.8692203561
  initial_state: [-0.49303376773121155, 0.2109391717687632, 21.643493717511916, -158.53388235995723]
  metrics:
    stroke_amplitude_deg: 31.05657776688022
    mean_lift_N: 0.013130711544020207
    mean_lift_gf: 1.338959944937385
    mean_drag_N: 0.011990538029830085
    lift_to_drag: 1.095089437300778
    lift_coefficient: 1.3427326213326922
    aero_power_W: 0.04285328247857541
    damping_power_W: 0.0021164902918067953
    input_power_W: 0.044968171642148835
    rotation_amplitude_deg: 67.42340232255887
    alpha_midstroke_deg: 41.68787434044592
    flip_phase_deg: -28.940406574746202
    flip_duration: 0.22025
    floquet_multipliers:
    - [6.459936406206954, 0.0]
    - [-0.16859112471244098, 0.5377179526036565]
    - [-0.16859112471244098, -0.5377179526036565]
    - [1.1902527697030356e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.560581128602386e-05}
  stable: false
  collocation_multipliers:
  - [6.459936406206954, 0.0]
  - [-0.16859112471244098, 0.5377179526036565]
  - [-0.16859112471244098, -0.5377179526036565]
  - [1.1902527697030356e-06, 0.0]
  arclength: 53.98115108708611
  newton_iterations: 9
- parameter: 13.849649480229639
  frequency_hz: 13.8496494802
  initial_state: [-0.4968722357654818, 0.24758273765616895, 21.58966609763203, -157.07770065419433]
  metrics:
    stroke_amplitude_deg: 31.24780206415927
    mean_lift_N: 0.01307705732218368
    mean_lift_gf: 1.333488736947243
    mean_drag_N: 0.011875301144585619
    lift_to_drag: 1.1011979538848147
    lift_coefficient: 1.324665070201687
    aero_power_W: 0.04301259801369612
    damping_power_W: 0.002134767326939687
    input_power_W: 0.045146730921383146
    rotation_amplitude_deg: 67.44452319278638
    alpha_midstroke_deg: 24.52681977120032
    flip_phase_deg: -29.848241239644366
    flip_duration: 0.21675000000000003
    floquet_multipliers:
    - [16.02094195886412, 0.0]
    - [-0.11803519677432547, 0.4035841355541493]
    - [-0.11803519677432547, -0.4035841355541493]
    - [8.990788113459618e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.4052385183001297e-05}
  stable: false
  collocation_multipliers:
  - [16.02094195886412, 0.0]
  - [-0.11803519677432547, 0.4035841355541493]
  - [-0.11803519677432547, -0.4035841355541493]
  - [8.990788113459618e-07, 0.0]
  arclength: 54.10672891775667
  newton_iterations: 5
- parameter: 13.937204304212415
  frequency_hz: 13.9372043042
  initial_state: [-0.48659654019761184, 0.27104051358529896, 21.010155891515787, -153.20882724882014]
  metrics:
    stroke_amplitude_deg: 30.54865277582187
    mean_lift_N: 0.012733445718747616
    mean_lift_gf: 1.2984501046481334
    mean_drag_N: 0.011731904991461923
    lift_to_drag: 1.0853689769917656
    lift_coefficient: 1.3326713316229408
    aero_power_W: 0.0421763797645118
    damping_power_W: 0.0021011563705783495
    input_power_W: 0.04427731448957631
    rotation_amplitude_deg: 67.41307115232391
    alpha_midstroke_deg: 24.45675711839482
    flip_phase_deg: -30.600614977188318
    flip_duration: 0.2265
    floquet_multipliers:
    - [-0.19184294012995756, 0.642469221068231]
    - [-0.19184294012995756, -0.642469221068231]
    - [-0.0026784998292808926, 0.0005113164560504799]
    - [-0.0026784998292808926, -0.0005113164560504799]
    stable: true
    periodicity_residual: 3.22541166771967e-06
  verification: {status: verified, energy_balance_error: -5.005848172985895e-06}
  stable: true
  collocation_multipliers:
  - [-0.19444372106024646, 0.6436471203175216]
  - [-0.19444372106024646, -0.6436471203175216]
  - [-0.002695229185882825, 0.000466544289584545]
  - [-0.002695229185882825, -0.000466544289584545]
  arclength: 54.2699800976284
  newton_iterations: 8
- parameter: 14.00366609917973
  frequency_hz: 14.0036660992
  initial_state: [-0.47831908221614344, 0.2655156538820262, 20.672718834700984, -151.68945613588068]
  metrics:
    stroke_amplitude_deg: 30.01803695753518
    mean_lift_N: 0.012541751626552043
    mean_lift_gf: 1.2789027472737422
    mean_drag_N: 0.011698460092298761
    lift_to_drag: 1.0720856871417146
    lift_coefficient: 1.3465506601442288
    aero_power_W: 0.04153831663482939
    damping_power_W: 0.0020713260538462756
    input_power_W: 0.04360945331306471
    rotation_amplitude_deg: 67.38272053573141
    alpha_midstroke_deg: 24.447321146033385
    flip_phase_deg: -30.54400711029493
    flip_duration: 0.2375
    floquet_multipliers:
    - [-0.20910438281516328, 0.6290222348428178]
    - [-0.20910438281516328, -0.6290222348428178]
    - [-0.002216224284019638, 0.001927265684232887]
    - [-0.002216224284019638, -0.001927265684232887]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.342535770692521e-06}
  stable: true
  collocation_multipliers:
  - [-0.20910438281516328, 0.6290222348428178]
  - [-0.20910438281516328, -0.6290222348428178]
  - [-0.002216224284019638, 0.001927265684232887]
  - [-0.002216224284019638, -0.001927265684232887]
  arclength: 54.36793080555144
  newton_iterations: 2
- parameter: 14.095218733867936
  frequency_hz: 14.0952187339
  initial_state: [-0.4673016752644012, 0.2559988329677727, 20.221974132505206, -149.73663172271895]
  metrics:
    stroke_amplitude_deg: 29.311470196987873
    mean_lift_N: 0.01228386380196202
    mean_lift_gf: 1.2526055076873366
    mean_drag_N: 0.011652330350691555
    lift_to_drag: 1.0541980386981549
    lift_coefficient: 1.365301978948026
    aero_power_W: 0.040667094722286454
    damping_power_W: 0.002031032725306855
    input_power_W: 0.04269809700876294
    rotation_amplitude_deg: 67.34099990227851
    alpha_midstroke_deg: 24.480921129500516
    flip_phase_deg: -30.393464408582513
    flip_duration: 0.47200000000000003
    floquet_multipliers:
    - [-0.2215672906656175, 0.6070153536437218]
    - [-0.2215672906656175, -0.6070153536437218]
    - [-0.0007580704444862087, 0.003214029370558104]
    - [-0.0007580704444862087, -0.003214029370558104]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.128849410592386e-07}
  stable: true
  collocation_multipliers:
  - [-0.2215672906656175, 0.6070153536437218]
  - [-0.2215672906656175, -0.6070153536437218]
  - [-0.0007580704444862087, 0.003214029370558104]
  - [-0.0007580704444862087, -0.003214029370558104]
  arclength: 54.49526672585139
  newton_iterations: 3
- parameter: 14.220969501407618
  frequency_hz: 14.2209695014
  initial_state: [-0.45286388912395387, 0.24075653255956359, 19.62532866112534, -147.24274855169173]
  metrics:
    stroke_amplitude_deg: 28.384334412369178
    mean_lift_N: 0.011939778999156138
    mean_lift_gf: 1.2175186224812895
    mean_drag_N: 0.011585752985729968
    lift_to_drag: 1.030557013761835
    lift_coefficient: 1.390250370953702
    aero_power_W: 0.03949107068060794
    damping_power_W: 0.001977759777823332
    input_power_W: 0.0414687443464566
    rotation_amplitude_deg: 67.28517279893754
    alpha_midstroke_deg: 24.60111118126583
    flip_phase_deg: -30.087615186371824
    flip_duration: 0.47125
    floquet_multipliers:
    - [-0.23936922960681423, 0.5821866989252146]
    - [-0.23936922960681423, -0.5821866989252146]
    - [0.002354931355375959, 0.0029091967955745873]
    - [0.002354931355375959, -0.0029091967955745873]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.0765512925242525e-06}
  stable: true
  collocation_multipliers:
  - [-0.23936922960681423, 0.5821866989252146]
  - [-0.23936922960681423, -0.5821866989252146]
  - [0.002354931355375959, 0.0029091967955745873]
  - [0.002354931355375959, -0.0029091967955745873]
  arclength: 54.66080342224132
  newton_iterations: 3
- parameter: 14.39340191631728
  frequency_hz: 14.3934019163
  initial_state: [-0.4342823279501552, 0.21762315179103905, 18.84476777707545, -144.08957932803852]
  metrics:
    stroke_amplitude_deg: 27.188614627060964
    mean_lift_N: 0.011486527345337085
    mean_lift_gf: 1.1712998164854547
    mean_drag_N: 0.0114864833406355
    lift_to_drag: 1.000003830998599
    lift_coefficient: 1.4229847918840952
    aero_power_W: 0.03792498282070685
    damping_power_W: 0.0019092989357290023
    input_power_W: 0.03983462937020622
    rotation_amplitude_deg: 67.21122405117458
    alpha_midstroke_deg: 24.579086134414766
    flip_phase_deg: -29.53256781450301
    flip_duration: 0.47025
    floquet_multipliers:
    - [-0.23058853628972598, 0.5510768862784143]
    - [-0.23058853628972598, -0.5510768862784143]
    - [0.01881118843172114, 0.0]
    - [0.0010429604239910542, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.726421605122908e-06}
  stable: true
  collocation_multipliers:
  - [-0.23058853628972598, 0.5510768862784143]
  - [-0.23058853628972598, -0.5510768862784143]
  - [0.01881118843172114, 0.0]
  - [0.0010429604239910542, 0.0]
  arclength: 54.876001127548236
  newton_iterations: 4
- parameter: 14.62882955877635
  frequency_hz: 14.6288295588
  initial_state: [-0.41094204929766287, 0.1846609261686246, 17.845323017555685, -140.15882616141738]
  metrics:
    stroke_amplitude_deg: 25.683444980396544
    mean_lift_N: 0.01090352247274766
    mean_lift_gf: 1.111849864402998
    mean_drag_N: 0.011338121429148765
    lift_to_drag: 0.9616692272069154
    lift_coefficient: 1.465391546263629
    aero_power_W: 0.035894905537274535
    damping_power_W: 0.0018253490276208396
    input_power_W: 0.037720141061923396
    rotation_amplitude_deg: 67.1144632029987
    alpha_midstroke_deg: 24.52030702829005
    flip_phase_deg: -28.608931137534448
    flip_duration: 0.4685
    floquet_multipliers:
    - [-0.32914478634989297, 0.5144668933436582]
    - [-0.32914478634989297, -0.5144668933436582]
    - [0.02611418310928883, 0.0]
    - [0.0009791955367702682, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.0090813232318975e-06}
  stable: true
  collocation_multipliers:
  - [-0.32914478634989297, 0.5144668933436582]
  - [-0.32914478634989297, -0.5144668933436582]
  - [0.02611418310928883, 0.0]
  - [0.0009791955367702682, 0.0]
  arclength: 55.15575814444722
  newton_iterations: 4
- parameter: 14.947288819274629
  frequency_hz: 14.9472888193
  initial_state: [-0.382698453638089, 0.14204751654332642, 16.60063793429248, -135.3506908925206]
  metrics:
    stroke_amplitude_deg: 23.856322642631536
    mean_lift_N: 0.010180590408807592
    mean_lift_gf: 1.0381313097548697
    mean_drag_N: 0.011116994408188322
    lift_to_drag: 0.9157682404975384
    lift_coefficient: 1.518985695945605
    aero_power_W: 0.03335239987132167
    damping_power_W: 0.0017301682485688927
    input_power_W: 0.035081802735856094
    rotation_amplitude_deg: 66.9941747386627
    alpha_midstroke_deg: 24.592075433041487
    flip_phase_deg: -27.206456503699172
    flip_duration: 0.46625000000000005
    floquet_multipliers:
    - [-0.3757137582843738, 0.46612506398099895]
    - [-0.3757137582843738, -0.46612506398099895]
    - [0.04500495185350281, 0.0]
    - [0.000835736666759452, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.1817123830106787e-05}
  stable: true
  collocation_multipliers:
  - [-0.3757137582843738, 0.46612506398099895]
  - [-0.3757137582843738, -0.46612506398099895]
  - [0.04500495185350281, 0.0]
  - [0.000835736666759452, 0.0]
  arclength: 55.5194422664159
  newton_iterations: 4
- parameter: 15.0
  frequency_hz: 15.0
  initial_state: [-0.37835579995459184, 0.13544763149217479, 16.40579406147366, -134.60319070017366]
  metrics:
    stroke_amplitude_deg: 23.574878584628646
    mean_lift_N: 0.010068143926904187
    mean_lift_gf: 1.0266649596859465
    mean_drag_N: 0.011078595798242035
    lift_to_drag: 0.9087924237205055
    lift_coefficient: 1.527497608275809
    aero_power_W: 0.03295399180105611
    damping_power_W: 0.0017164246781427956
    input_power_W: 0.03466980218848076
    rotation_amplitude_deg: 66.97523110705797
    alpha_midstroke_deg: 24.564691221697892
    flip_phase_deg: -26.96738958587262
    flip_duration: 0.46575
    floquet_multipliers:
    - [-0.30742722544273005, 0.4720754779394355]
    - [-0.30742722544273005, -0.4720754779394355]
    - [0.05390778065083757, 0.0]
    - [0.000832090351786727, 0.0]
    stable: true
    periodicity_residual: 4.438339104170606e-05
  verification: {status: verified, energy_balance_error: -1.7718321979744433e-05}
  stable: true
  collocation_multipliers:
  - [-0.35159146668854646, 0.46241830466074446]
  - [-0.35159146668854646, -0.46241830466074446]
  - [0.050367126083958325, 0.0]
  - [0.0008318128067484901, 0.0]
  arclength: 55.57974868472251
  newton_iterations: 4
