format: thorax-ocp-result/1
name: sweep_case_b
status: {success: true, message: 'branch traced from 5 to 15: 719 points (694 unverified, 25 verified),
    24 folds', code: complete}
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
provenance:
  thorax_ocp: 0.1.0
  casadi: 3.8.2
  numpy: 2.4.6
  python: 3.11.7
  mesh: {intervals: 1200, degree: 3, scheme: radau}
  start_orbit:
    ipopt_status: Solve_Succeeded
    iterations: 1
    solve_time_s: 0.371317523999096
    start: harmonic balance + CVODES cycles
    mesh: adapted
    attempts: ['adapted: Solve_Succeeded (1 it)']
    total_time_s: 0.5880133049995493
  continuation: {corrector: Newton (condensed collocation), time_s: 51.16937736, jacobian_evaluations: 5312,
    rejected_steps: 62, folds_stepped_over: 6, points: 719, continuation_time_s: 51.16960427900085, start_time_s: 0.6585547869999573,
    start: harmonic balance + CVODES cycles, verification_time_s: 31.108467039999596, total_time_s: 82.9366261060004}
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 2.5050737530000333
  wall_time_s: 85.45995681400018
  date: '2026-12-14T04:05:05Z'
sweep:
  parameter: frequency_hz
  key_path: model.excitation.frequency_hz
  points: 719
  special_points:
  - kind: fold
    parameter: 8.561896268480675
    frequency_hz: 8.56189626848
    between_points: [319, 320]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 85.3097227990742
    mean_lift_gf: 3.868814674192041
    aero_power_W: 0.1288642523869563
    collocation_multipliers:
    - [1.0000000006915954, 0.0]
    - [0.15612922647164942, 0.0]
    - [0.09628962732561541, 0.0]
    - [1.5946759404741416e-11, 0.0]
    floquet_multipliers:
    - [0.08965024549989095, 0.21283314920167032]
    - [0.08965024549989095, -0.21283314920167032]
    - [0.018338978969336943, 0.0]
    - [2.429473453758784e-10, 0.0]
    periodicity_residual: 0.0031957916914244007
  - kind: fold
    parameter: 11.121928027620534
    frequency_hz: 11.1219280276
    between_points: [538, 539]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 80.18018757738375
    mean_lift_gf: 5.576217047987039
    aero_power_W: 0.23315553907272396
    collocation_multipliers:
    - [0.9999999999913372, 0.0]
    - [0.1251475915857995, 0.0]
    - [0.0667217904690304, 0.0]
    - [3.064662449649639e-10, 0.0]
    floquet_multipliers:
    - [0.4793166522930259, 0.0]
    - [0.09332033746671661, 0.024951353169396732]
    - [0.09332033746671661, -0.024951353169396732]
    - [6.404835948928861e-10, 0.0]
    periodicity_residual: 0.0033746327983006892
  - kind: fold
    parameter: 11.302884253452293
    frequency_hz: 11.3028842535
    between_points: [544, 545]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 76.510998507552
    mean_lift_gf: 5.2344050213205815
    aero_power_W: 0.2156640135284092
    collocation_multipliers:
    - [1.004328782213093, 0.0]
    - [0.19038123713429145, 0.08139548618893462]
    - [0.19038123713429145, -0.08139548618893462]
    - [1.921981454789305e-10, 0.0]
    floquet_multipliers:
    - [0.6792527018220655, 0.0]
    - [0.17207912532948239, 0.10135752267907623]
    - [0.17207912532948239, -0.10135752267907623]
    - [3.072066635970638e-10, 0.0]
    periodicity_residual: 0.00033368103801218276
  - kind: fold
    parameter: 11.3026553159343
    frequency_hz: 11.3026553159
    between_points: [545, 546]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 76.51011876044383
    mean_lift_gf: 5.232684176277691
    aero_power_W: 0.2156542930920574
    collocation_multipliers:
    - [1.0000000005212184, 0.0]
    - [0.17157150300775953, 0.08023613961956057]
    - [0.17157150300775953, -0.08023613961956057]
    - [2.401196600609676e-10, 0.0]
    floquet_multipliers:
    - [0.6748873453500938, 0.0]
    - [0.17297769786232936, 0.09733389370294272]
    - [0.17297769786232936, -0.09733389370294272]
    - [3.1434570644317214e-10, 0.0]
    periodicity_residual: 0.0013752579038885287
  - kind: fold
    parameter: 11.451561553172509
    frequency_hz: 11.4515615532
    between_points: [555, 556]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 73.12194466518132
    mean_lift_gf: 4.927771532674221
    aero_power_W: 0.1990211847241673
    collocation_multipliers:
    - [0.9999999999955265, 0.0]
    - [0.11185560727760867, 0.04838897333299325]
    - [0.11185560727760867, -0.04838897333299325]
    - [1.36610188182381e-09, 0.0]
    floquet_multipliers:
    - [0.5150377338087584, 0.0]
    - [0.09518047633047697, 0.042589473777550325]
    - [0.09518047633047697, -0.042589473777550325]
    - [3.5704103807281773e-09, 0.0]
    periodicity_residual: 0.001158563032569116
  - kind: fold
    parameter: 11.455779365375827
    frequency_hz: 11.4557793654
    between_points: [557, 558]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 72.99524347355324
    mean_lift_gf: 4.898014974528541
    aero_power_W: 0.19826455755954275
    collocation_multipliers:
    - [1.0000000000260982, 0.0]
    - [0.18023461001388852, 0.12788113041918064]
    - [0.18023461001388852, -0.12788113041918064]
    - [4.3602789049953686e-10, 0.0]
    floquet_multipliers:
    - [0.921505280394646, 0.0]
    - [0.19533186697626853, 0.12892608818942713]
    - [0.19533186697626853, -0.12892608818942713]
    - [4.361220136517721e-10, 0.0]
    periodicity_residual: 0.005658908345734399
  - kind: fold
    parameter: 11.608005692289655
    frequency_hz: 11.6080056923
    between_points: [571, 572]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 69.30846765858603
    mean_lift_gf: 4.552339060921485
    aero_power_W: 0.18001386518901963
    collocation_multipliers:
    - [1.0000000002665481, 0.0]
    - [0.14610655733261854, 0.12938387574804253]
    - [0.14610655733261854, -0.12938387574804253]
    - [1.5112273740475205e-09, 0.0]
    floquet_multipliers:
    - [0.6952437091676733, 0.0]
    - [0.13598616780759107, 0.14417688231577458]
    - [0.13598616780759107, -0.14417688231577458]
    - [2.1223481735961145e-09, 0.0]
    periodicity_residual: 0.006268368156671893
  - kind: fold
    parameter: 11.605844362284184
    frequency_hz: 11.6058443623
    between_points: [574, 575]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 69.31298243929525
    mean_lift_gf: 4.528446029506609
    aero_power_W: 0.1798999774262967
    collocation_multipliers:
    - [1.0000000000110503, 0.0]
    - [0.18970855574111756, 0.028249620724093313]
    - [0.18970855574111756, -0.028249620724093313]
    - [1.555070836397345e-09, 0.0]
    floquet_multipliers:
    - [0.5848955915907631, 0.0]
    - [0.19193055469446657, 0.05570037308582403]
    - [0.19193055469446657, -0.05570037308582403]
    - [2.7099432606609987e-09, 0.0]
    periodicity_residual: 0.00910312072110005
  - kind: fold
    parameter: 11.76498792318322
    frequency_hz: 11.7649879232
    between_points: [590, 591]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 65.319710483657
    mean_lift_gf: 4.157813159021122
    aero_power_W: 0.16064781229589165
    collocation_multipliers:
    - [1.0000000000005405, 0.0]
    - [0.13466300636707268, 0.18909263366445714]
    - [0.13466300636707268, -0.18909263366445714]
    - [3.335816336984394e-09, 0.0]
    floquet_multipliers:
    - [1.247455982628365, 0.0]
    - [0.18366837093846114, 0.20010320660870318]
    - [0.18366837093846114, -0.20010320660870318]
    - [1.922101544074216e-09, 0.0]
    periodicity_residual: 0.01758837526055497
  - kind: fold
    parameter: 11.75987200869692
    frequency_hz: 11.7598720087
    between_points: [592, 593]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 65.40295269100017
    mean_lift_gf: 4.144961080869396
    aero_power_W: 0.16093548013922332
    collocation_multipliers:
    - [0.9999999999528091, 0.0]
    - [0.21820278522170772, 0.05345869786850239]
    - [0.21820278522170772, -0.05345869786850239]
    - [3.6722883621102623e-09, 0.0]
    floquet_multipliers:
    - [0.685780488624447, 0.0]
    - [0.21761907504215028, 0.09735157829797536]
    - [0.21761907504215028, -0.09735157829797536]
    - [4.778974385897852e-09, 0.0]
    periodicity_residual: 0.012935186481031199
  - kind: fold
    parameter: 11.934569431355978
    frequency_hz: 11.9345694314
    between_points: [604, 605]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 61.02149373378718
    mean_lift_gf: 3.768057824159867
    aero_power_W: 0.1411981177445622
    collocation_multipliers:
    - [1.000000000393139, 0.0]
    - [0.10807885028454153, 0.1193517040750662]
    - [0.10807885028454153, -0.1193517040750662]
    - [2.0442241637614142e-08, 0.0]
    floquet_multipliers:
    - [0.5260533885595113, 0.0]
    - [0.09941230128316739, 0.1252937832218464]
    - [0.09941230128316739, -0.1252937832218464]
    - [3.838936807531926e-08, 0.0]
    periodicity_residual: 0.010848266897259136
  - kind: fold
    parameter: 11.930101603860491
    frequency_hz: 11.9301016039
    between_points: [611, 612]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 61.07992306043061
    mean_lift_gf: 3.728411033971302
    aero_power_W: 0.14100668295845606
    collocation_multipliers:
    - [0.9999999999991354, 0.0]
    - [0.24264193016480645, 0.08843267886984128]
    - [0.24264193016480645, -0.08843267886984128]
    - [9.421113964367296e-09, 0.0]
    floquet_multipliers:
    - [2.9443935274994857, 0.0]
    - [0.1897665970597145, 0.14520013707024224]
    - [0.1897665970597145, -0.14520013707024224]
    - [3.6330959604476035e-09, 0.0]
    periodicity_residual: 0.137982947088817
  - kind: fold
    parameter: 11.930101603860491
    frequency_hz: 11.9301016039
    between_points: [611, 612]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 61.07992306043061
    mean_lift_gf: 3.728411033971302
    aero_power_W: 0.14100668295845606
    collocation_multipliers:
    - [0.9999999999991354, 0.0]
    - [0.24264193016480645, 0.08843267886984128]
    - [0.24264193016480645, -0.08843267886984128]
    - [9.421113964367296e-09, 0.0]
    floquet_multipliers:
    - [2.9443935274994857, 0.0]
    - [0.1897665970597145, 0.14520013707024224]
    - [0.1897665970597145, -0.14520013707024224]
    - [3.6330959604476035e-09, 0.0]
    periodicity_residual: 0.137982947088817
  - kind: fold
    parameter: 12.146565917836915
    frequency_hz: 12.1465659178
    between_points: [625, 626]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 55.91055946711527
    mean_lift_gf: 3.2954339409990716
    aero_power_W: 0.11944474339825198
    collocation_multipliers:
    - [0.9999999999834185, 0.0]
    - [0.0926750487155954, 0.19703867522407564]
    - [0.0926750487155954, -0.19703867522407564]
    - [4.416201672537611e-08, 0.0]
    floquet_multipliers:
    - [0.8236655955241663, 0.0]
    - [0.09666311151552742, 0.22433732515959065]
    - [0.09666311151552742, -0.22433732515959065]
    - [4.1901748284049295e-08, 0.0]
    periodicity_residual: 0.003335428153352958
  - kind: fold
    parameter: 12.14613329529103
    frequency_hz: 12.1461332953
    between_points: [626, 627]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 55.904839888788764
    mean_lift_gf: 3.287710911687059
    aero_power_W: 0.11933897562235728
    collocation_multipliers:
    - [1.0000000000268563, 0.0]
    - [0.09513151080698658, 0.2399621972482833]
    - [0.09513151080698658, -0.2399621972482833]
    - [3.19226195104892e-08, 0.0]
    floquet_multipliers:
    - [1.0894415110793711, 0.0]
    - [0.11232037524561747, 0.25518825520595434]
    - [0.11232037524561747, -0.25518825520595434]
    - [2.4973753093553525e-08, 0.0]
    periodicity_residual: 0.0002596773321557182
  - kind: fold
    parameter: 12.145839538543571
    frequency_hz: 12.1458395385
    between_points: [627, 628]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 55.91439564944093
    mean_lift_gf: 3.2793565320384674
    aero_power_W: 0.11923335250523284
    collocation_multipliers:
    - [0.9999999999003555, 0.0]
    - [0.12884211025693, 0.312876377001532]
    - [0.12884211025693, -0.312876377001532]
    - [1.9630792276816064e-08, 0.0]
    floquet_multipliers:
    - [1.8895259906309647, 0.0]
    - [0.1495961743476788, 0.283901158863813]
    - [0.1495961743476788, -0.283901158863813]
    - [1.1423340299282674e-08, 0.0]
    periodicity_residual: 0.009336124746442678
  - kind: fold
    parameter: 12.425171081458389
    frequency_hz: 12.4251710815
    between_points: [643, 644]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 49.93337994881904
    mean_lift_gf: 2.795156973794433
    aero_power_W: 0.09713133098069725
    collocation_multipliers:
    - [0.9999999999852129, 0.0]
    - [0.08578282237263513, 0.16099239905358526]
    - [0.08578282237263513, -0.16099239905358526]
    - [2.6531343066354347e-07, 0.0]
    floquet_multipliers:
    - [0.5159177620347892, 0.0]
    - [0.08272111439794486, 0.17645058631984967]
    - [0.08272111439794486, -0.17645058631984967]
    - [4.811965572685669e-07, 0.0]
    periodicity_residual: 2.9221403819667947e-06
  - kind: fold
    parameter: 12.427042529708615
    frequency_hz: 12.4270425297
    between_points: [645, 646]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 49.88046859530894
    mean_lift_gf: 2.7844439452542344
    aero_power_W: 0.09685168626655563
    collocation_multipliers:
    - [0.9999991657988008, 0.0]
    - [0.07462783207781247, 0.2155187937650954]
    - [0.07462783207781247, -0.2155187937650954]
    - [1.9207023693180129e-07, 0.0]
    floquet_multipliers:
    - [0.661613929814042, 0.0]
    - [0.06637655496374861, 0.21866386548063993]
    - [0.06637655496374861, -0.21866386548063993]
    - [2.831257434493459e-07, 0.0]
    periodicity_residual: 0.0018131734396883664
  - kind: fold
    parameter: 12.421603324567462
    frequency_hz: 12.4216033246
    between_points: [650, 651]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 49.979383020962615
    mean_lift_gf: 2.7487618039117607
    aero_power_W: 0.09652357408033538
    collocation_multipliers:
    - [0.9999999970147533, 0.0]
    - [0.23131353449378333, 0.5984221174748943]
    - [0.23131353449378333, -0.5984221174748943]
    - [2.8325783440186663e-08, 0.0]
    floquet_multipliers:
    - [5.268520182798886, 0.0]
    - [0.1452868882400054, 0.34333838888036666]
    - [0.1452868882400054, -0.34333838888036666]
    - [1.6520679478708892e-08, 0.0]
    periodicity_residual: 0.020388812175887682
  - kind: fold
    parameter: 12.882413532470505
    frequency_hz: 12.8824135325
    between_points: [671, 672]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 42.07190632560274
    mean_lift_gf: 2.180652831702562
    aero_power_W: 0.07199795163207436
    collocation_multipliers:
    - [1.0001783449883388, 0.0]
    - [0.047973582978326546, 0.2248965125819047]
    - [0.047973582978326546, -0.2248965125819047]
    - [1.3063151309146596e-06, 0.0]
    floquet_multipliers:
    - [0.5488504399565368, 0.0]
    - [0.02778978744049601, 0.24331143545196224]
    - [0.02778978744049601, -0.24331143545196224]
    - [2.2468076412641903e-06, 0.0]
    periodicity_residual: 0.00028365763493029154
  - kind: fold
    parameter: 12.886110823408044
    frequency_hz: 12.8861108234
    between_points: [673, 674]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 42.003967205424296
    mean_lift_gf: 2.1525120106730014
    aero_power_W: 0.07137501211246979
    collocation_multipliers:
    - [0.69400784160796, 0.0]
    - [-0.05341139472874464, 0.39981517744772005]
    - [-0.05341139472874464, -0.39981517744772005]
    - [7.543562018385005e-07, 0.0]
    floquet_multipliers:
    - [1.2394142548280631, 0.0]
    - [-0.007043476651752166, 0.3361496314289303]
    - [-0.007043476651752166, -0.3361496314289303]
    - [6.033988325355435e-07, 0.0]
    periodicity_residual: 0.0013780014638130114
  - kind: fold
    parameter: 12.881019299140966
    frequency_hz: 12.8810192991
    between_points: [674, 675]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 42.07330746718701
    mean_lift_gf: 2.1393280634020173
    aero_power_W: 0.07130254165208055
    collocation_multipliers:
    - [1.0000000000382214, 0.0]
    - [-0.046964209796904216, 0.4959265708319484]
    - [-0.046964209796904216, -0.4959265708319484]
    - [3.66154121547912e-07, 0.0]
    floquet_multipliers:
    - [2.4030040603812672, 0.0]
    - [0.011669157583063493, 0.3859674122423305]
    - [0.011669157583063493, -0.3859674122423305]
    - [2.5485143062994066e-07, 0.0]
    periodicity_residual: 0.0016093551996815099
  - kind: fold
    parameter: 13.913128725848232
    frequency_hz: 13.9131287258
    between_points: [702, 703]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 30.629781093858508
    mean_lift_gf: 1.3899638056470414
    aero_power_W: 0.04324772033165596
    collocation_multipliers:
    - [1.0000000000068705, 0.0]
    - [-0.12209225353867872, 0.3051887745733472]
    - [-0.12209225353867872, -0.3051887745733472]
    - [1.5572267512759434e-05, 0.0]
    floquet_multipliers:
    - [0.8171261163797269, 0.0]
    - [-0.15155996167767186, 0.32172141510453284]
    - [-0.15155996167767186, -0.32172141510453284]
    - [1.6549824475084166e-05, 0.0]
    periodicity_residual: 0.0003873904862080241
  - kind: fold
    parameter: 13.843210107560969
    frequency_hz: 13.8432101076
    between_points: [708, 709]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 31.31552436374419
    mean_lift_gf: 1.3304775769193524
    aero_power_W: 0.04307750610198211
    collocation_multipliers:
    - [0.9999999999911217, 0.0]
    - [-0.036193437796025775, 0.5663997885967088]
    - [-0.036193437796025775, -0.5663997885967088]
    - [8.287676373588723e-06, 0.0]
    floquet_multipliers:
    - [1.1746602880684882, 0.0]
    - [-0.018452464181945186, 0.5388728725736062]
    - [-0.018452464181945186, -0.5388728725736062]
    - [7.77276777768403e-06, 0.0]
    periodicity_residual: 0.00014496150965290276
  peaks:
    stroke_amplitude: {value_deg: 92.25962572145902, parameter: 9.731666469101878, frequency_hz: 9.7316664691033,
      stable: true}
    mean_lift: {value_gf: 6.129520379620724, parameter: 10.419981840665686, frequency_hz: 10.419981840689747,
      stable: true}
  jumps: []
  hysteresis_band: null
orbits:
- parameter: 5.0
  frequency_hz: 5.0
  initial_state: [0.6875938902753087, -0.0890999122040462, 3.0024048832809678, 41.98580389822593]
  metrics:
    stroke_amplitude_deg: 39.76521614302143
    mean_lift_N: 0.0038173266110237405
    mean_lift_gf: 0.3892589835492998
    mean_drag_N: 0.004832713876463461
    lift_to_drag: 0.7898929480628032
    lift_coefficient: 1.8319988112955574
    aero_power_W: 0.008048822211391575
    damping_power_W: 0.00010806695224299323
    input_power_W: 0.008156889163653112
    rotation_amplitude_deg: 47.34218881544931
    alpha_midstroke_deg: 43.96774184616592
    flip_phase_deg: 4.05724613380917
    flip_duration: 0.23475000000000004
    floquet_multipliers:
    - [0.2657436792864177, 0.0]
    - [0.15804727518515715, 0.0]
    - [8.709882501650547e-05, 0.00010301418778991304]
    - [8.709882501650547e-05, -0.00010301418778991304]
    stable: true
    periodicity_residual: 5.629340730272173e-08
  verification: {status: verified, energy_balance_error: 2.273436169240853e-12}
  stable: true
  collocation_multipliers:
  - [0.26576957659101, 0.0]
  - [0.15804856579196, 0.0]
  - [8.708652594824112e-05, 0.00010303135251939583]
  - [8.708652594824112e-05, -0.00010303135251939583]
  arclength: 0.0
  newton_iterations: 1
- parameter: 5.043439867399815
  frequency_hz: 5.0434398674
  initial_state: [0.691539160817737, -0.10310854049899776, 3.1109245893209305, 42.61825467267157]
  metrics:
    stroke_amplitude_deg: 40.00653974746099
    mean_lift_N: 0.003939477491591186
    mean_lift_gf: 0.40171490688371525
    mean_drag_N: 0.004894265913713728
    lift_to_drag: 0.804916929534371
    lift_coefficient: 1.8358429264486433
    aero_power_W: 0.008254956201456352
    damping_power_W: 0.00011296201275724666
    input_power_W: 0.008367918214232797
    rotation_amplitude_deg: 47.80116209278146
    alpha_midstroke_deg: 43.53508397839765
    flip_phase_deg: 3.621081358345313
    flip_duration: 0.2315
    floquet_multipliers:
    - [0.2779228960251599, 0.0]
    - [0.1693503795437155, 0.0]
    - [8.392881561692788e-05, 9.709356844895344e-05]
    - [8.392881561692788e-05, -9.709356844895344e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.294192535228415e-12}
  stable: true
  collocation_multipliers:
  - [0.2779228960251599, 0.0]
  - [0.1693503795437155, 0.0]
  - [8.392881561692788e-05, 9.709356844895344e-05]
  - [8.392881561692788e-05, -9.709356844895344e-05]
  arclength: 0.05
  newton_iterations: 3
- parameter: 5.100042112152764
  frequency_hz: 5.10004211215
  initial_state: [0.6967594612174735, -0.12131079609483474, 3.256157887714757, 43.40700847311759]
  metrics:
    stroke_amplitude_deg: 40.3262917216745
    mean_lift_N: 0.004101709268645712
    mean_lift_gf: 0.4182579442159873
    mean_drag_N: 0.0049726768056612405
    lift_to_drag: 0.8248493575886615
    lift_coefficient: 1.8397268465111356
    aero_power_W: 0.008526576648903182
    damping_power_W: 0.00011957180530672365
    input_power_W: 0.008646148454229964
    rotation_amplitude_deg: 48.404044529617444
    alpha_midstroke_deg: 42.929769605683255
    flip_phase_deg: 3.0713290694325908
    flip_duration: 0.22850000000000004
    floquet_multipliers:
    - [0.263491961149016, 0.0]
    - [0.2060151444038797, 0.0]
    - [7.965597577993494e-05, 9.038355154356396e-05]
    - [7.965597577993494e-05, -9.038355154356396e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.3198672194926177e-12}
  stable: true
  collocation_multipliers:
  - [0.263491961149016, 0.0]
  - [0.2060151444038797, 0.0]
  - [7.965597577993494e-05, 9.038355154356396e-05]
  - [7.965597577993494e-05, -9.038355154356396e-05]
  arclength: 0.115
  newton_iterations: 3
- parameter: 5.173842078544989
  frequency_hz: 5.17384207854
  initial_state: [0.703719692672174, -0.14492222269462562, 3.4513180268792696, 44.38172171123122]
  metrics:
    stroke_amplitude_deg: 40.75312149408465
    mean_lift_N: 0.004318401976235689
    mean_lift_gf: 0.4403544509323458
    mean_drag_N: 0.005071806950269482
    lift_to_drag: 0.8514523558524321
    lift_coefficient: 1.8428396230443886
    aero_power_W: 0.008885723252298246
    damping_power_W: 0.00012860010521008216
    input_power_W: 0.009014323357529736
    rotation_amplitude_deg: 49.19835246408648
    alpha_midstroke_deg: 42.15685446999609
    flip_phase_deg: 2.382724256672238
    flip_duration: 0.2255
    floquet_multipliers:
    - [0.24116631631090796, 0.08146403230418357]
    - [0.24116631631090796, -0.08146403230418357]
    - [7.410496630622283e-05, 8.329238347725669e-05]
    - [7.410496630622283e-05, -8.329238347725669e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.3748395799274682e-12}
  stable: true
  collocation_multipliers:
  - [0.24116631631090796, 0.08146403230418357]
  - [0.24116631631090796, -0.08146403230418357]
  - [7.410496630622283e-05, 8.329238347725669e-05]
  - [7.410496630622283e-05, -8.329238347725669e-05]
  arclength: 0.1995
  newton_iterations: 3
- parameter: 5.270138289545015
  frequency_hz: 5.27013828955
  initial_state: [0.7131052643000352, -0.17547071309679887, 3.7145368295593633, 45.57480822075159]
  metrics:
    stroke_amplitude_deg: 41.32897958251113
    mean_lift_N: 0.004609862135733362
    mean_lift_gf: 0.4700751159400368
    mean_drag_N: 0.005195777594037701
    lift_to_drag: 0.8872323828916978
    lift_coefficient: 1.8435168888470619
    aero_power_W: 0.009362556890830646
    damping_power_W: 0.00014111661900068247
    input_power_W: 0.0095036735098545
    rotation_amplitude_deg: 50.248494889425594
    alpha_midstroke_deg: 41.13137469254039
    flip_phase_deg: 1.525947254152894
    flip_duration: 0.22300000000000003
    floquet_multipliers:
    - [0.23409063426093646, 0.1603541280793271]
    - [0.23409063426093646, -0.1603541280793271]
    - [6.676153606636234e-05, 7.62398242503505e-05]
    - [6.676153606636234e-05, -7.62398242503505e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.4380784382582346e-12}
  stable: true
  collocation_multipliers:
  - [0.23409063426093646, 0.1603541280793271]
  - [0.23409063426093646, -0.1603541280793271]
  - [6.676153606636234e-05, 7.62398242503505e-05]
  - [6.676153606636234e-05, -7.62398242503505e-05]
  arclength: 0.30935
  newton_iterations: 3
- parameter: 5.395895540231301
  frequency_hz: 5.39589554023
  initial_state: [0.7259751409457597, -0.21484925899311275, 4.07063552627892, 47.02291026207299]
  metrics:
    stroke_amplitude_deg: 42.11796188620835
    mean_lift_N: 0.005005205446229554
    mean_lift_gf: 0.5103889142805702
    mean_drag_N: 0.005348302542104613
    lift_to_drag: 0.9358493478680346
    lift_coefficient: 1.8385384551564201
    aero_power_W: 0.00999867853374374
    damping_power_W: 0.00015880529019844926
    input_power_W: 0.010157483823968031
    rotation_amplitude_deg: 51.64242770889961
    alpha_midstroke_deg: 39.76163735677892
    flip_phase_deg: 0.4670100484281233
    flip_duration: 0.2205
    floquet_multipliers:
    - [0.1966488524178711, 0.2565140353828069]
    - [0.1966488524178711, -0.2565140353828069]
    - [5.730304878150477e-05, 6.969842585433988e-05]
    - [5.730304878150477e-05, -6.969842585433988e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5440578978574903e-12}
  stable: true
  collocation_multipliers:
  - [0.1966488524178711, 0.2565140353828069]
  - [0.1966488524178711, -0.2565140353828069]
  - [5.730304878150477e-05, 6.969842585433988e-05]
  - [5.730304878150477e-05, -6.969842585433988e-05]
  arclength: 0.45215500000000003
  newton_iterations: 3
- parameter: 5.560267696555588
  frequency_hz: 5.56026769656
  initial_state: [0.7440620360850392, -0.2653664980123869, 4.553534197571171, 48.77211899294121]
  metrics:
    stroke_amplitude_deg: 43.223515551007054
    mean_lift_N: 0.00554686065472474
    mean_lift_gf: 0.5656223740752184
    mean_drag_N: 0.005531213036614355
    lift_to_drag: 1.002828966811946
    lift_coefficient: 1.821915585842997
    aero_power_W: 0.010851847856996444
    damping_power_W: 0.00018442685773021315
    input_power_W: 0.011036274714756317
    rotation_amplitude_deg: 53.908980178922626
    alpha_midstroke_deg: 37.924212716719545
    flip_phase_deg: -0.8334385144599417
    flip_duration: 0.22175000000000003
    floquet_multipliers:
    - [0.10120079259007785, 0.36273959146756624]
    - [0.10120079259007785, -0.36273959146756624]
    - [4.4786024562548136e-05, 6.412603393487259e-05]
    - [4.4786024562548136e-05, -6.412603393487259e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.687508776141574e-12}
  stable: true
  collocation_multipliers:
  - [0.10120079259007785, 0.36273959146756624]
  - [0.10120079259007785, -0.36273959146756624]
  - [4.4786024562548136e-05, 6.412603393487259e-05]
  - [4.4786024562548136e-05, -6.412603393487259e-05]
  arclength: 0.6378015
  newton_iterations: 3
- parameter: 5.775256163457506
  frequency_hz: 5.77525616346
  initial_state: [0.7703980595747311, -0.32979203476666624, 5.20966596236963, 50.89056696940507]
  metrics:
    stroke_amplitude_deg: 44.82357513788618
    mean_lift_N: 0.00629772302264275
    mean_lift_gf: 0.6421890271033177
    mean_drag_N: 0.005741422646179169
    lift_to_drag: 1.0968924273209169
    lift_coefficient: 1.7829560455101836
    aero_power_W: 0.012002619712919143
    damping_power_W: 0.00022272872303077257
    input_power_W: 0.012225348435985873
    rotation_amplitude_deg: 57.687685121524524
    alpha_midstroke_deg: 35.48620201943707
    flip_phase_deg: -2.420343888958453
    flip_duration: 0.2305
    floquet_multipliers:
    - [-0.08497110418377314, 0.43980669091403823]
    - [-0.08497110418377314, -0.43980669091403823]
    - [2.760186432807677e-05, 5.9227495497092555e-05]
    - [2.760186432807677e-05, -5.9227495497092555e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.941212546891928e-12}
  stable: true
  collocation_multipliers:
  - [-0.08497110418377314, 0.43980669091403823]
  - [-0.08497110418377314, -0.43980669091403823]
  - [2.760186432807677e-05, 5.9227495497092555e-05]
  - [2.760186432807677e-05, -5.9227495497092555e-05]
  arclength: 0.8791419500000001
  newton_iterations: 3
- parameter: 6.056445707462507
  frequency_hz: 6.05644570746
  initial_state: [0.8107092301167889, -0.41145444942033493, 6.105149675997562, 53.486196174242785]
  metrics:
    stroke_amplitude_deg: 47.24919265945831
    mean_lift_N: 0.007352914922309083
    mean_lift_gf: 0.7497886558925915
    mean_drag_N: 0.005966386096089249
    lift_to_drag: 1.2323900605642422
    lift_coefficient: 1.703521703458213
    aero_power_W: 0.013566326050113677
    damping_power_W: 0.0002823694035690774
    input_power_W: 0.013848695453728719
    rotation_amplitude_deg: 62.491720840186176
    alpha_midstroke_deg: 32.25392060882813
    flip_phase_deg: -4.342254706813501
    flip_duration: 0.24125000000000002
    floquet_multipliers:
    - [-0.36467401528144483, 0.39459261888702574]
    - [-0.36467401528144483, -0.39459261888702574]
    - [5.197498773404995e-07, 5.1509182986055776e-05]
    - [5.197498773404995e-07, -5.1509182986055776e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.3190398175292984e-12}
  stable: true
  collocation_multipliers:
  - [-0.36467401528144483, 0.39459261888702574]
  - [-0.36467401528144483, -0.39459261888702574]
  - [5.197498773404995e-07, 5.1509182986055776e-05]
  - [5.197498773404995e-07, -5.1509182986055776e-05]
  arclength: 1.1928845350000001
  newton_iterations: 3
- parameter: 6.148051977555476
  frequency_hz: 6.14805197756
  initial_state: [0.8256317501966147, -0.4376927190880159, 6.4114780653298205, 54.2955949045632]
  metrics:
    stroke_amplitude_deg: 48.14175508896648
    mean_lift_N: 0.007716692298500947
    mean_lift_gf: 0.786883624734333
    mean_drag_N: 0.00603073276962332
    lift_to_drag: 1.279561305944407
    lift_coefficient: 1.6711862548572314
    aero_power_W: 0.014098497739932044
    damping_power_W: 0.0003045926230057232
    input_power_W: 0.014403090362988097
    rotation_amplitude_deg: 64.021583242884
    alpha_midstroke_deg: 31.191388423346368
    flip_phase_deg: -4.937240790578328
    flip_duration: 0.24425
    floquet_multipliers:
    - [-0.44030075647074696, 0.33188814594435295]
    - [-0.44030075647074696, -0.33188814594435295]
    - [-2.02529173644915e-05, 4.423284186433056e-05]
    - [-2.02529173644915e-05, -4.423284186433056e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.4943263743576713e-12}
  stable: true
  collocation_multipliers:
  - [-0.44030075647074696, 0.33188814594435295]
  - [-0.44030075647074696, -0.33188814594435295]
  - [-2.02529173644915e-05, 4.423284186433056e-05]
  - [-2.02529173644915e-05, -4.423284186433056e-05]
  arclength: 1.294850875125
  newton_iterations: 3
- parameter: 6.20623308434518
  frequency_hz: 6.20623308435
  initial_state: [0.8365873920025293, -0.4577079713799143, 6.701337620458685, 54.67173462070771]
  metrics:
    stroke_amplitude_deg: 48.81367947336649
    mean_lift_N: 0.007986661843829726
    mean_lift_gf: 0.8144128569725365
    mean_drag_N: 0.00612182522081452
    lift_to_drag: 1.3046210167311973
    lift_coefficient: 1.650967839695048
    aero_power_W: 0.014578956281453366
    damping_power_W: 0.00032198223261984673
    input_power_W: 0.014900938524761164
    rotation_amplitude_deg: 65.00412317631955
    alpha_midstroke_deg: 30.40949035394739
    flip_phase_deg: -5.323531829582913
    flip_duration: 0.24450000000000002
    floquet_multipliers:
    - [0.04229925436242088, 0.11147187305006875]
    - [0.04229925436242088, -0.11147187305006875]
    - [0.11262049600562414, 0.0]
    - [4.0028083058886056e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.172669654688658e-10}
  stable: true
  collocation_multipliers:
  - [0.04229925436242088, 0.11147187305006875]
  - [0.04229925436242088, -0.11147187305006875]
  - [0.11262049600562414, 0.0]
  - [4.0028083058886056e-07, 0.0]
  arclength: 1.36112899620625
  newton_iterations: 7
- parameter: 6.213649098752989
  frequency_hz: 6.21364909875
  initial_state: [0.8392408460746008, -0.4638820331867873, 6.833270603407204, 54.583091826168726]
  metrics:
    stroke_amplitude_deg: 48.99219223933697
    mean_lift_N: 0.008058252482208282
    mean_lift_gf: 0.821713070437742
    mean_drag_N: 0.006191819555201509
    lift_to_drag: 1.3014352906067579
    lift_coefficient: 1.649704837167943
    aero_power_W: 0.014789574673076934
    damping_power_W: 0.00032727360967679385
    input_power_W: 0.015116848589332972
    rotation_amplitude_deg: 65.09049487297784
    alpha_midstroke_deg: 30.033032952799687
    flip_phase_deg: -5.395347458240483
    flip_duration: 0.24275000000000002
    floquet_multipliers:
    - [-0.11146696703262499, 0.11596895398928725]
    - [-0.11146696703262499, -0.11596895398928725]
    - [0.029782234456161915, 0.0]
    - [7.631108417082435e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.028063202739945e-08}
  stable: true
  collocation_multipliers:
  - [-0.11146696703262499, 0.11596895398928725]
  - [-0.11146696703262499, -0.11596895398928725]
  - [0.029782234456161915, 0.0]
  - [7.631108417082435e-07, 0.0]
  arclength: 1.4008958688550002
  newton_iterations: 7
- parameter: 6.219745895510792
  frequency_hz: 6.21974589551
  initial_state: [0.8410552042585266, -0.4676210101072117, 6.906355686472254, 54.55779398293743]
  metrics:
    stroke_amplitude_deg: 49.10999740532679
    mean_lift_N: 0.00810416900925441
    mean_lift_gf: 0.8263952531449995
    mean_drag_N: 0.006229096863816444
    lift_to_drag: 1.3010182995114232
    lift_coefficient: 1.6479193523797646
    aero_power_W: 0.014910487267201135
    damping_power_W: 0.000330660772823817
    input_power_W: 0.015241149711102069
    rotation_amplitude_deg: 65.12696777263633
    alpha_midstroke_deg: 29.77892638195404
    flip_phase_deg: -5.44845951559699
    flip_duration: 0.2415
    floquet_multipliers:
    - [-0.18488660248081382, 0.08885147594570893]
    - [-0.18488660248081382, -0.08885147594570893]
    - [0.011985804018211898, 0.0]
    - [1.1152587838000563e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0964245799628247e-07}
  stable: true
  collocation_multipliers:
  - [-0.18488660248081382, 0.08885147594570893]
  - [-0.18488660248081382, -0.08885147594570893]
  - [0.011985804018211898, 0.0]
  - [1.1152587838000563e-06, 0.0]
  arclength: 1.42475599244425
  newton_iterations: 6
- parameter: 6.226832615235232
  frequency_hz: 6.22683261524
  initial_state: [0.8430177607080174, -0.4714565357403621, 6.97795213762472, 54.54545464404142]
  metrics:
    stroke_amplitude_deg: 49.23553544516161
    mean_lift_N: 0.008152619014255062
    mean_lift_gf: 0.8313357787068022
    mean_drag_N: 0.006264547951190138
    lift_to_drag: 1.3013898333568075
    lift_coefficient: 1.6455762282466215
    aero_power_W: 0.015031106173183553
    damping_power_W: 0.00033421761590015747
    input_power_W: 0.015365321839898673
    rotation_amplitude_deg: 65.15945544609993
    alpha_midstroke_deg: 29.477102517706154
    flip_phase_deg: -5.507651103967282
    flip_duration: 0.24025000000000002
    floquet_multipliers:
    - [-0.23926879810470364, 0.06604440981796922]
    - [-0.23926879810470364, -0.06604440981796922]
    - [0.005653030976138408, 0.0]
    - [1.540880188172338e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.268561152410819e-07}
  stable: true
  collocation_multipliers:
  - [-0.23926879810470364, 0.06604440981796922]
  - [-0.23926879810470364, -0.06604440981796922]
  - [0.005653030976138408, 0.0]
  - [1.540880188172338e-06, 0.0]
  arclength: 1.4486161160335
  newton_iterations: 5
- parameter: 6.237365865054489
  frequency_hz: 6.23736586505
  initial_state: [0.845789821524863, -0.47665678015120383, 7.071403329924728, 54.54229120150242]
  metrics:
    stroke_amplitude_deg: 49.410972251863555
    mean_lift_N: 0.008219867363108552
    mean_lift_gf: 0.8381932018689922
    mean_drag_N: 0.006309425902515225
    lift_to_drag: 1.3027916469914858
    lift_coefficient: 1.641829835645319
    aero_power_W: 0.015191013126169434
    damping_power_W: 0.0003391260369530986
    input_power_W: 0.015530127558409114
    rotation_amplitude_deg: 65.19839617628162
    alpha_midstroke_deg: 29.100918883566244
    flip_phase_deg: -5.593012793645359
    flip_duration: 0.23875000000000002
    floquet_multipliers:
    - [-0.28677614352805336, 0.046192402837811404]
    - [-0.28677614352805336, -0.046192402837811404]
    - [0.0027726516368755186, 0.0]
    - [2.17300651052556e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.47238770280972e-07}
  stable: true
  collocation_multipliers:
  - [-0.28677614352805336, 0.046192402837811404]
  - [-0.28677614352805336, -0.046192402837811404]
  - [0.0027726516368755186, 0.0]
  - [2.17300651052556e-06, 0.0]
  arclength: 1.479634276699525
  newton_iterations: 5
- parameter: 6.2529341094251745
  frequency_hz: 6.25293410943
  initial_state: [0.8497125438637226, -0.4837612831007254, 7.194710426526318, 54.551610486234544]
  metrics:
    stroke_amplitude_deg: 49.656983984801556
    mean_lift_N: 0.008313804955023821
    mean_lift_gf: 0.8477721704174026
    mean_drag_N: 0.006366491664669851
    lift_to_drag: 1.3058691337271944
    lift_coefficient: 1.6360027206179846
    aero_power_W: 0.015405111496073943
    damping_power_W: 0.0003459208029390582
    input_power_W: 0.015751040661864595
    rotation_amplitude_deg: 65.24539103776931
    alpha_midstroke_deg: 28.545377576567258
    flip_phase_deg: -5.715901909360939
    flip_duration: 0.23675000000000002
    floquet_multipliers:
    - [-0.33485773333724245, 0.028578672236028033]
    - [-0.33485773333724245, -0.028578672236028033]
    - [0.0012563447567106533, 0.0]
    - [3.3225411509729176e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.309396231921911e-07}
  stable: true
  collocation_multipliers:
  - [-0.33485773333724245, 0.028578672236028033]
  - [-0.33485773333724245, -0.028578672236028033]
  - [0.0012563447567106533, 0.0]
  - [3.3225411509729176e-06, 0.0]
  arclength: 1.5199578855653575
  newton_iterations: 6
- parameter: 6.269513576855232
  frequency_hz: 6.26951357686
  initial_state: [0.8537570519079368, -0.49094300758152926, 7.316546672473493, 54.56365110564519]
  metrics:
    stroke_amplitude_deg: 49.90933145213484
    mean_lift_N: 0.00841027250492454
    mean_lift_gf: 0.8576091228834046
    mean_drag_N: 0.006420909304221918
    lift_to_drag: 1.309825774893684
    lift_coefficient: 1.6296391133090138
    aero_power_W: 0.01561894992018063
    damping_power_W: 0.00035281989798896247
    input_power_W: 0.015971759883690515
    rotation_amplitude_deg: 65.2878875633446
    alpha_midstroke_deg: 27.999126704441522
    flip_phase_deg: -5.844501897227801
    flip_duration: 0.23525
    floquet_multipliers:
    - [-0.3647365163040599, 0.018441245129402796]
    - [-0.3647365163040599, -0.018441245129402796]
    - [0.0006713001848451691, 0.0]
    - [4.90698459000008e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.22002781740295e-07}
  stable: true
  collocation_multipliers:
  - [-0.3647365163040599, 0.018441245129402796]
  - [-0.3647365163040599, -0.018441245129402796]
  - [0.0006713001848451691, 0.0]
  - [4.90698459000008e-06, 0.0]
  arclength: 1.56028149443119
  newton_iterations: 5
- parameter: 6.293357915696992
  frequency_hz: 6.2933579157
  initial_state: [0.8593545287592542, -0.5009742932237778, 7.485047013247606, 54.55474060923256]
  metrics:
    stroke_amplitude_deg: 50.25867993209934
    mean_lift_N: 0.008545777786227025
    mean_lift_gf: 0.8714268161122325
    mean_drag_N: 0.006493433239614665
    lift_to_drag: 1.3160646257347448
    lift_coefficient: 1.6206049039520958
    aero_power_W: 0.01591628711829334
    damping_power_W: 0.00036225656028259846
    input_power_W: 0.01627853532304043
    rotation_amplitude_deg: 65.34027205994563
    alpha_midstroke_deg: 27.25808589438809
    flip_phase_deg: -6.028032918538427
    flip_duration: 0.23299999999999998
    floquet_multipliers:
    - [-0.3681859836625426, 0.004293388339754768]
    - [-0.3681859836625426, -0.004293388339754768]
    - [0.0003219826754121806, 0.0]
    - [9.167474674253602e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.132854610560146e-07}
  stable: true
  collocation_multipliers:
  - [-0.3681859836625426, 0.004293388339754768]
  - [-0.3681859836625426, -0.004293388339754768]
  - [0.0003219826754121806, 0.0]
  - [9.167474674253602e-06, 0.0]
  arclength: 1.6127021859567723
  newton_iterations: 5
- parameter: 6.331742823567776
  frequency_hz: 6.33174282357
  initial_state: [0.8661230789660506, -0.5210110158698021, 7.831571296999473, 53.97571228241126]
  metrics:
    stroke_amplitude_deg: 50.71939141486631
    mean_lift_N: 0.008770019111570056
    mean_lift_gf: 0.8942930676194272
    mean_drag_N: 0.006636186419709197
    lift_to_drag: 1.321545019519564
    lift_coefficient: 1.6133125409334697
    aero_power_W: 0.016496776532912434
    damping_power_W: 0.0003746133695804967
    input_power_W: 0.01687149560017035
    rotation_amplitude_deg: 65.41202293163546
    alpha_midstroke_deg: 26.126889717757102
    flip_phase_deg: -6.376267385563398
    flip_duration: 0.23575000000000002
    floquet_multipliers:
    - [-0.05920321470502033, 0.12662549458877168]
    - [-0.05920321470502033, -0.12662549458877168]
    - [0.02003304448847868, 0.0]
    - [9.055588595185419e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.264867082634011e-06}
  stable: true
  collocation_multipliers:
  - [-0.05920321470502033, 0.12662549458877168]
  - [-0.05920321470502033, -0.12662549458877168]
  - [0.02003304448847868, 0.0]
  - [9.055588595185419e-07, 0.0]
  arclength: 1.6808490849400293
  newton_iterations: 7
- parameter: 6.338953254124505
  frequency_hz: 6.33895325412
  initial_state: [0.8667493050328556, -0.5273005363558981, 7.93619307442153, 53.733284781240066]
  metrics:
    stroke_amplitude_deg: 50.781555144233394
    mean_lift_N: 0.008818411700938987
    mean_lift_gf: 0.8992277384161754
    mean_drag_N: 0.006677377040467362
    lift_to_drag: 1.3206400728154435
    lift_coefficient: 1.6145661765775503
    aero_power_W: 0.01665437811972706
    damping_power_W: 0.00037666431606304544
    input_power_W: 0.017031161472451185
    rotation_amplitude_deg: 65.42518440168446
    alpha_midstroke_deg: 25.922081163909453
    flip_phase_deg: -6.470846554892245
    flip_duration: 0.23800000000000002
    floquet_multipliers:
    - [-0.10043361074631564, 0.10961978608471079]
    - [-0.10043361074631564, -0.10961978608471079]
    - [0.01822265019061503, 0.0]
    - [8.598353739866521e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.98934487077582e-06}
  stable: true
  collocation_multipliers:
  - [-0.10043361074631564, 0.10961978608471079]
  - [-0.10043361074631564, -0.10961978608471079]
  - [0.01822265019061503, 0.0]
  - [8.598353739866521e-07, 0.0]
  arclength: 1.7012931546350063
  newton_iterations: 9
- parameter: 6.343070258447632
  frequency_hz: 6.34307025845
  initial_state: [0.867210506922341, -0.5308828015105955, 7.994671166766222, 53.62921613154448]
  metrics:
    stroke_amplitude_deg: 50.82240641813056
    mean_lift_N: 0.008846443533175569
    mean_lift_gf: 0.9020861897972874
    mean_drag_N: 0.006700082267625855
    lift_to_drag: 1.3203484942148729
    lift_coefficient: 1.6149972513445292
    aero_power_W: 0.016741743579463515
    damping_power_W: 0.00037805306324502884
    input_power_W: 0.017119860693310243
    rotation_amplitude_deg: 65.43335830908997
    alpha_midstroke_deg: 25.80376023074206
    flip_phase_deg: -6.523281539574586
    flip_duration: 0.23900000000000002
    floquet_multipliers:
    - [-0.12482158770568932, 0.09629447416265735]
    - [-0.12482158770568932, -0.09629447416265735]
    - [0.013763622241429642, 0.0]
    - [9.967704927015557e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.7413039069942037e-06}
  stable: true
  collocation_multipliers:
  - [-0.12482158770568932, 0.09629447416265735]
  - [-0.12482158770568932, -0.09629447416265735]
  - [0.013763622241429642, 0.0]
  - [9.967704927015557e-07, 0.0]
  arclength: 1.7135595964519925
  newton_iterations: 5
- parameter: 6.34852762848165
  frequency_hz: 6.34852762848
  initial_state: [0.867922351492789, -0.5355144942779693, 8.069854567072978, 53.521805670257045]
  metrics:
    stroke_amplitude_deg: 50.88147298862668
    mean_lift_N: 0.008883738187290467
    mean_lift_gf: 0.905889186143124
    mean_drag_N: 0.006729034860268607
    lift_to_drag: 1.3202098624491074
    lift_coefficient: 1.6152618782791426
    aero_power_W: 0.016853948011567733
    damping_power_W: 0.00038006513196809136
    input_power_W: 0.0172339434700214
    rotation_amplitude_deg: 65.44398154348491
    alpha_midstroke_deg: 25.651225735471826
    flip_phase_deg: -6.589978289076187
    flip_duration: 0.24000000000000002
    floquet_multipliers:
    - [-0.15978003315399114, 0.07215755669971799]
    - [-0.15978003315399114, -0.07215755669971799]
    - [0.009023311355723098, 0.0]
    - [1.2151115312596387e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.042807413614497e-06}
  stable: true
  collocation_multipliers:
  - [-0.15978003315399114, 0.07215755669971799]
  - [-0.15978003315399114, -0.07215755669971799]
  - [0.009023311355723098, 0.0]
  - [1.2151115312596387e-06, 0.0]
  arclength: 1.7295059708140745
  newton_iterations: 6
- parameter: 6.353994791456165
  frequency_hz: 6.35399479146
  initial_state: [0.868722830064998, -0.5399715421441119, 8.141944201799262, 53.442059958780284]
  metrics:
    stroke_amplitude_deg: 50.944587398528306
    mean_lift_N: 0.008920937860257707
    mean_lift_gf: 0.9096824971073412
    mean_drag_N: 0.006756446709000443
    lift_to_drag: 1.3203593907392015
    lift_coefficient: 1.615225930182139
    aero_power_W: 0.016961511258231858
    damping_power_W: 0.00038219044231209854
    input_power_W: 0.017343593581466275
    rotation_amplitude_deg: 65.4535233070583
    alpha_midstroke_deg: 25.49763135066535
    flip_phase_deg: -6.653419476516149
    flip_duration: 0.24025000000000002
    floquet_multipliers:
    - [-0.20168661164774015, 0.0400702969984628]
    - [-0.20168661164774015, -0.0400702969984628]
    - [0.005107851266709952, 0.0]
    - [1.5256437079810063e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.233948989488151e-06}
  stable: true
  collocation_multipliers:
  - [-0.20168661164774015, 0.0400702969984628]
  - [-0.20168661164774015, -0.0400702969984628]
  - [0.005107851266709952, 0.0]
  - [1.5256437079810063e-06, 0.0]
  arclength: 1.7454523451761566
  newton_iterations: 5
- parameter: 6.361344011442456
  frequency_hz: 6.36134401144
  initial_state: [0.8698975934852823, -0.5457169833764661, 8.234952771418207, 53.36568905866469]
  metrics:
    stroke_amplitude_deg: 51.033821411329946
    mean_lift_N: 0.008970726305144597
    mean_lift_gf: 0.9147595055543531
    mean_drag_N: 0.006791352443761603
    lift_to_drag: 1.3209042498427428
    lift_coefficient: 1.6148278634508058
    aero_power_W: 0.01710040241669117
    damping_power_W: 0.0003851591822744502
    input_power_W: 0.01748551288872764
    rotation_amplitude_deg: 65.46811590594577
    alpha_midstroke_deg: 25.29937649822079
    flip_phase_deg: -6.734185800857496
    flip_duration: 0.24075000000000002
    floquet_multipliers:
    - [-0.21259174420126514, 0.02960932428149851]
    - [-0.21259174420126514, -0.02960932428149851]
    - [0.003686259682891928, 0.0]
    - [1.9049831630054043e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.7857483100563416e-06}
  stable: true
  collocation_multipliers:
  - [-0.21259174420126514, 0.02960932428149851]
  - [-0.21259174420126514, -0.02960932428149851]
  - [0.003686259682891928, 0.0]
  - [1.9049831630054043e-06, 0.0]
  arclength: 1.7661826318468634
  newton_iterations: 6
- parameter: 6.368563724088582
  frequency_hz: 6.36856372409
  initial_state: [0.871135211429364, -0.5511936039672264, 8.324324000195562, 53.312862267964334]
  metrics:
    stroke_amplitude_deg: 51.12557093978704
    mean_lift_N: 0.009019861266277112
    mean_lift_gf: 0.9197698772034397
    mean_drag_N: 0.0068246846875968424
    lift_to_drag: 1.3216524541668242
    lift_coefficient: 1.6141841905134782
    aero_power_W: 0.017234209989915435
    damping_power_W: 0.0003882023875393895
    input_power_W: 0.01762231869168562
    rotation_amplitude_deg: 65.48176162043688
    alpha_midstroke_deg: 25.17128584170987
    flip_phase_deg: -6.809839410787334
    flip_duration: 0.24050000000000002
    floquet_multipliers:
    - [-0.24920587490588592, 0.0010774799224798895]
    - [-0.24920587490588592, -0.0010774799224798895]
    - [0.0019848404369663527, 0.0]
    - [2.5301255805602142e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.316313411610432e-06}
  stable: true
  collocation_multipliers:
  - [-0.24920587490588592, 0.0010774799224798895]
  - [-0.24920587490588592, -0.0010774799224798895]
  - [0.0019848404369663527, 0.0]
  - [2.5301255805602142e-06, 0.0]
  arclength: 1.7869129185175703
  newton_iterations: 5
- parameter: 6.378470950215516
  frequency_hz: 6.37847095022
  initial_state: [0.8729312866124359, -0.5583031795476238, 8.441029443051008, 53.27226077999608]
  metrics:
    stroke_amplitude_deg: 51.255274517420595
    mean_lift_N: 0.0090866271551048
    mean_lift_gf: 0.9265781031345873
    mean_drag_N: 0.006867389930279135
    lift_to_drag: 1.3231558492172968
    lift_coefficient: 1.6128908859497955
    aero_power_W: 0.017409204874915832
    damping_power_W: 0.0003924070362164337
    input_power_W: 0.017801888641653118
    rotation_amplitude_deg: 65.49916869478918
    alpha_midstroke_deg: 25.0777767996702
    flip_phase_deg: -6.907110956267734
    flip_duration: 0.23975
    floquet_multipliers:
    - [-0.23780649383947636, 0.004757761437791599]
    - [-0.23780649383947636, -0.004757761437791599]
    - [0.0017582882690398288, 0.0]
    - [3.0434272635709517e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5545009095544567e-05}
  stable: true
  collocation_multipliers:
  - [-0.23780649383947636, 0.004757761437791599]
  - [-0.23780649383947636, -0.004757761437791599]
  - [0.0017582882690398288, 0.0]
  - [3.0434272635709517e-06, 0.0]
  arclength: 1.813862291189489
  newton_iterations: 6
- parameter: 6.387986981034379
  frequency_hz: 6.38798698103
  initial_state: [0.8747517128618343, -0.5650766810361838, 8.554812984642213, 53.24684948259375]
  metrics:
    stroke_amplitude_deg: 51.38563751718744
    mean_lift_N: 0.00915219101772354
    mean_lift_gf: 0.9332637565043659
    mean_drag_N: 0.006909335112686141
    lift_to_drag: 1.3246124074832208
    lift_coefficient: 1.6114843948745465
    aero_power_W: 0.017580954545774442
    damping_power_W: 0.00039669744372335163
    input_power_W: 0.01797749286862667
    rotation_amplitude_deg: 65.51659052555192
    alpha_midstroke_deg: 25.021713542027026
    flip_phase_deg: -6.997104275044594
    flip_duration: 0.23900000000000002
    floquet_multipliers:
    - [-0.26352484590234304, 0.01915007624028712]
    - [-0.26352484590234304, -0.01915007624028712]
    - [0.0010351854100325185, 0.0]
    - [4.044553782607354e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.85111579731796e-06}
  stable: true
  collocation_multipliers:
  - [-0.26352484590234304, 0.01915007624028712]
  - [-0.26352484590234304, -0.01915007624028712]
  - [0.0010351854100325185, 0.0]
  - [4.044553782607354e-06, 0.0]
  arclength: 1.8408116638614078
  newton_iterations: 5
- parameter: 6.401392587490854
  frequency_hz: 6.40139258749
  initial_state: [0.8774207194790776, -0.5739987267402485, 8.706610217280556, 53.244325428911374]
  metrics:
    stroke_amplitude_deg: 51.5727996808843
    mean_lift_N: 0.009243400513456759
    mean_lift_gf: 0.9425645366620363
    mean_drag_N: 0.006963982642976243
    lift_to_drag: 1.327315271639785
    lift_coefficient: 1.608992430199195
    aero_power_W: 0.017810737948055815
    damping_power_W: 0.0004026768836550835
    input_power_W: 0.018213421461157543
    rotation_amplitude_deg: 65.53894576413572
    alpha_midstroke_deg: 24.998782375011242
    flip_phase_deg: -7.114621482891689
    flip_duration: 0.23650000000000002
    floquet_multipliers:
    - [-0.30428229086402464, 0.06033089485001241]
    - [-0.30428229086402464, -0.06033089485001241]
    - [0.0004231471180781704, 0.0]
    - [6.885486065659726e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.639868906191499e-07}
  stable: true
  collocation_multipliers:
  - [-0.30428229086402464, 0.06033089485001241]
  - [-0.30428229086402464, -0.06033089485001241]
  - [0.0004231471180781704, 0.0]
  - [6.885486065659726e-06, 0.0]
  arclength: 1.8758458483349023
  newton_iterations: 6
- parameter: 6.414490353047495
  frequency_hz: 6.41449035305
  initial_state: [0.8801322908937296, -0.5823244267292548, 8.851634033400277, 53.261453906102986]
  metrics:
    stroke_amplitude_deg: 51.76056071324521
    mean_lift_N: 0.009332831513646646
    mean_lift_gf: 0.9516839607456823
    mean_drag_N: 0.007015607037349259
    lift_to_drag: 1.330295648539191
    lift_coefficient: 1.606215229549366
    aero_power_W: 0.018031517038699745
    damping_power_W: 0.0004086003412633755
    input_power_W: 0.018440266323647418
    rotation_amplitude_deg: 65.56159768919656
    alpha_midstroke_deg: 24.981279464067345
    flip_phase_deg: -7.222238263028835
    flip_duration: 0.2335
    floquet_multipliers:
    - [-0.2764200495141349, 0.03851530261180107]
    - [-0.2764200495141349, -0.03851530261180107]
    - [0.00047400975680228486, 0.0]
    - [7.267005935048653e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.077089651711352e-06}
  stable: true
  collocation_multipliers:
  - [-0.2764200495141349, 0.03851530261180107]
  - [-0.2764200495141349, -0.03851530261180107]
  - [0.00047400975680228486, 0.0]
  - [7.267005935048653e-06, 0.0]
  arclength: 1.9108800328083968
  newton_iterations: 5
- parameter: 6.433143883688975
  frequency_hz: 6.43314388369
  initial_state: [0.8841418981582657, -0.593639960911096, 9.054889885305018, 53.305658883012114]
  metrics:
    stroke_amplitude_deg: 52.03534573927743
    mean_lift_N: 0.009461075969099727
    mean_lift_gf: 0.9647612557906856
    mean_drag_N: 0.007087264477963837
    lift_to_drag: 1.3349404411979675
    lift_coefficient: 1.6018051366333266
    aero_power_W: 0.018343239946014646
    damping_power_W: 0.0004171653910717848
    input_power_W: 0.01876051691585219
    rotation_amplitude_deg: 65.59150884221431
    alpha_midstroke_deg: 24.988270898340623
    flip_phase_deg: -7.36542950214286
    flip_duration: 0.22875
    floquet_multipliers:
    - [-0.33054276844418684, 0.09845686555506206]
    - [-0.33054276844418684, -0.09845686555506206]
    - [0.00010972598378427918, 0.0]
    - [1.935011299200483e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.9475315238067145e-06}
  stable: true
  collocation_multipliers:
  - [-0.33054276844418684, 0.09845686555506206]
  - [-0.33054276844418684, -0.09845686555506206]
  - [0.00010972598378427918, 0.0]
  - [1.935011299200483e-05, 0.0]
  arclength: 1.9564244726239395
  newton_iterations: 6
- parameter: 6.451321394255225
  frequency_hz: 6.45132139426
  initial_state: [0.8881883735527671, -0.6040312675726751, 9.24809121397423, 53.3648880919914]
  metrics:
    stroke_amplitude_deg: 52.30955567025822
    mean_lift_N: 0.009586385932735976
    mean_lift_gf: 0.9775393159474414
    mean_drag_N: 0.007154313516976305
    lift_to_drag: 1.3399449031676711
    lift_coefficient: 1.5970115664188158
    aero_power_W: 0.018641954927859274
    damping_power_W: 0.0004255477055391916
    input_power_W: 0.01906768154069042
    rotation_amplitude_deg: 65.6198923283343
    alpha_midstroke_deg: 24.949023664900025
    flip_phase_deg: -7.494654634406106
    flip_duration: 0.22425
    floquet_multipliers:
    - [-0.2916984695437564, 0.06251925383783727]
    - [-0.2916984695437564, -0.06251925383783727]
    - [0.0001664480787217931, 0.0]
    - [1.583360932080754e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.382750156139928e-06}
  stable: true
  collocation_multipliers:
  - [-0.2916984695437564, 0.06251925383783727]
  - [-0.2916984695437564, -0.06251925383783727]
  - [0.0001664480787217931, 0.0]
  - [1.583360932080754e-05, 0.0]
  arclength: 2.0019689124394824
  newton_iterations: 6
- parameter: 6.469252563073834
  frequency_hz: 6.46925256307
  initial_state: [0.8922896154046277, -0.6137549079820556, 9.435203037209444, 53.430494584675195]
  metrics:
    stroke_amplitude_deg: 52.585260127107745
    mean_lift_N: 0.009710480140640205
    mean_lift_gf: 0.990193403521101
    mean_drag_N: 0.0072183544356287715
    lift_to_drag: 1.345248453402434
    lift_coefficient: 1.5919044955961497
    aero_power_W: 0.01893345743483312
    damping_power_W: 0.00043382114721580983
    input_power_W: 0.019367650938308008
    rotation_amplitude_deg: 65.64796662445663
    alpha_midstroke_deg: 24.945777717218434
    flip_phase_deg: -7.613874071161716
    flip_duration: 0.21975
    floquet_multipliers:
    - [-0.3383571981109254, 0.12104553819538992]
    - [-0.3383571981109254, -0.12104553819538992]
    - [1.5306651658868474e-05, 3.857404079057077e-05]
    - [1.5306651658868474e-05, -3.857404079057077e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9225679988884725e-05}
  stable: true
  collocation_multipliers:
  - [-0.3383571981109254, 0.12104553819538992]
  - [-0.3383571981109254, -0.12104553819538992]
  - [1.5306651658868474e-05, 3.857404079057077e-05]
  - [1.5306651658868474e-05, -3.857404079057077e-05]
  arclength: 2.047513352255025
  newton_iterations: 6
- parameter: 6.486950602094922
  frequency_hz: 6.48695060209
  initial_state: [0.8964343240006071, -0.6229296936492239, 9.618086863216751, 53.49565014736897]
  metrics:
    stroke_amplitude_deg: 52.8623078817623
    mean_lift_N: 0.00983377296775282
    mean_lift_gf: 1.0027657729961628
    mean_drag_N: 0.007280325364646633
    lift_to_drag: 1.3507326218558535
    lift_coefficient: 1.5865703265880113
    aero_power_W: 0.01922066216117336
    damping_power_W: 0.000442024328309951
    input_power_W: 0.019663103710510534
    rotation_amplitude_deg: 65.67431218237797
    alpha_midstroke_deg: 24.938246758429383
    flip_phase_deg: -7.724927808389517
    flip_duration: 0.21600000000000003
    floquet_multipliers:
    - [-0.3202765082457797, 0.10219165121727344]
    - [-0.3202765082457797, -0.10219165121727344]
    - [2.4208143748641997e-05, 3.54180996817035e-05]
    - [2.4208143748641997e-05, -3.54180996817035e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.1218472595488238e-05}
  stable: true
  collocation_multipliers:
  - [-0.3202765082457797, 0.10219165121727344]
  - [-0.3202765082457797, -0.10219165121727344]
  - [2.4208143748641997e-05, 3.54180996817035e-05]
  - [2.4208143748641997e-05, -3.54180996817035e-05]
  arclength: 2.0930577920705677
  newton_iterations: 5
- parameter: 6.51277716856472
  frequency_hz: 6.51277716856
  initial_state: [0.9026461558932614, -0.6356629651006311, 9.88341844000708, 53.58227588544304]
  metrics:
    stroke_amplitude_deg: 53.275375801178726
    mean_lift_N: 0.010015389952919182
    mean_lift_gf: 1.021285551428794
    mean_drag_N: 0.007369469830853374
    lift_to_drag: 1.3590380560333217
    lift_coefficient: 1.5783196091399154
    aero_power_W: 0.019641688461618668
    damping_power_W: 0.00045406871989702206
    input_power_W: 0.020095846404071492
    rotation_amplitude_deg: 65.71220428966618
    alpha_midstroke_deg: 24.90579770139719
    flip_phase_deg: -7.8771025101956615
    flip_duration: 0.21075
    floquet_multipliers:
    - [-0.31337906231894763, 0.09831316990867918]
    - [-0.31337906231894763, -0.09831316990867918]
    - [2.049378198663283e-05, 3.6743041558526515e-05]
    - [2.049378198663283e-05, -3.6743041558526515e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.439850604359359e-06}
  stable: true
  collocation_multipliers:
  - [-0.31337906231894763, 0.09831316990867918]
  - [-0.31337906231894763, -0.09831316990867918]
  - [2.049378198663283e-05, 3.6743041558526515e-05]
  - [2.049378198663283e-05, -3.6743041558526515e-05]
  arclength: 2.1522655638307735
  newton_iterations: 6
- parameter: 6.538222152246241
  frequency_hz: 6.53822215225
  initial_state: [0.9089205033831765, -0.6474777368656067, 10.14294871248588, 53.64883106790327]
  metrics:
    stroke_amplitude_deg: 53.6905246313052
    mean_lift_N: 0.01019602069865048
    mean_lift_gf: 1.0397047614272437
    mean_drag_N: 0.007455778650162439
    lift_to_drag: 1.3675326450884293
    lift_coefficient: 1.5697433028688024
    aero_power_W: 0.020058659896968395
    damping_power_W: 0.00046594054405231283
    input_power_W: 0.02052408541477979
    rotation_amplitude_deg: 65.74844760088912
    alpha_midstroke_deg: 24.927934614572056
    flip_phase_deg: -8.017197927089232
    flip_duration: 0.20625
    floquet_multipliers:
    - [-0.35197240474655456, 0.16392413380154905]
    - [-0.35197240474655456, -0.16392413380154905]
    - [-1.0797013765905176e-05, 3.238694852457394e-05]
    - [-1.0797013765905176e-05, -3.238694852457394e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.509374866202546e-05}
  stable: true
  collocation_multipliers:
  - [-0.35197240474655456, 0.16392413380154905]
  - [-0.35197240474655456, -0.16392413380154905]
  - [-1.0797013765905176e-05, 3.238694852457394e-05]
  - [-1.0797013765905176e-05, -3.238694852457394e-05]
  arclength: 2.2114733355909793
  newton_iterations: 6
- parameter: 6.563545722340631
  frequency_hz: 6.56354572234
  initial_state: [0.9152592357009321, -0.6583526605780425, 10.39515745477752, 53.68968462141215]
  metrics:
    stroke_amplitude_deg: 54.10732789764401
    mean_lift_N: 0.010375828753107878
    mean_lift_gf: 1.0580400802626664
    mean_drag_N: 0.007538187157409999
    lift_to_drag: 1.3764355456349333
    lift_coefficient: 1.5607960712120927
    aero_power_W: 0.020468877970000857
    damping_power_W: 0.0004774633112551685
    input_power_W: 0.02094627923766732
    rotation_amplitude_deg: 65.78114044182162
    alpha_midstroke_deg: 24.905260665805727
    flip_phase_deg: -8.14717017889421
    flip_duration: 0.20275
    floquet_multipliers:
    - [-0.3587013060847328, 0.18469580198701646]
    - [-0.3587013060847328, -0.18469580198701646]
    - [-1.6984195748417908e-05, 2.6440791007390747e-05]
    - [-1.6984195748417908e-05, -2.6440791007390747e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.962033877250302e-06}
  stable: true
  collocation_multipliers:
  - [-0.3587013060847328, 0.18469580198701646]
  - [-0.3587013060847328, -0.18469580198701646]
  - [-1.6984195748417908e-05, 2.6440791007390747e-05]
  - [-1.6984195748417908e-05, -2.6440791007390747e-05]
  arclength: 2.270681107351185
  newton_iterations: 6
- parameter: 6.589283832345962
  frequency_hz: 6.58928383235
  initial_state: [0.9217201847942557, -0.6685705926220754, 10.650723829419272, 53.66564447183516]
  metrics:
    stroke_amplitude_deg: 54.532181102842934
    mean_lift_N: 0.010560017712594197
    mean_lift_gf: 1.0768221270866398
    mean_drag_N: 0.007622058340154566
    lift_to_drag: 1.3854548523935928
    lift_coefficient: 1.55165459153973
    aero_power_W: 0.0208927666473721
    damping_power_W: 0.0004888844172460886
    input_power_W: 0.02138184774093335
    rotation_amplitude_deg: 65.81600591143246
    alpha_midstroke_deg: 28.040150535105827
    flip_phase_deg: -8.270436671603028
    flip_duration: 0.2
    floquet_multipliers:
    - [-0.3542013823926025, 0.1789579046572881]
    - [-0.3542013823926025, -0.1789579046572881]
    - [-2.198198413042781e-05, 2.1263127743464044e-05]
    - [-2.198198413042781e-05, -2.1263127743464044e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.19828433642765e-06}
  stable: true
  collocation_multipliers:
  - [-0.3542013823926025, 0.1789579046572881]
  - [-0.3542013823926025, -0.1789579046572881]
  - [-2.198198413042781e-05, 2.1263127743464044e-05]
  - [-2.198198413042781e-05, -2.1263127743464044e-05]
  arclength: 2.3298888791113908
  newton_iterations: 5
- parameter: 6.605268267311215
  frequency_hz: 6.60526826731
  initial_state: [0.9255953480769913, -0.6742696284583002, 10.81071567363749, 53.56653955920637]
  metrics:
    stroke_amplitude_deg: 54.78938551225564
    mean_lift_N: 0.01067527607760643
    mean_lift_gf: 1.0885752094350702
    mean_drag_N: 0.007676305950165681
    lift_to_drag: 1.3906788169869677
    lift_coefficient: 1.5463859869487113
    aero_power_W: 0.021166362100846655
    damping_power_W: 0.0004955508733637503
    input_power_W: 0.021661729923552187
    rotation_amplitude_deg: 65.83523870938419
    alpha_midstroke_deg: 28.157219672579405
    flip_phase_deg: -8.34068802660763
    flip_duration: 0.19875
    floquet_multipliers:
    - [-0.34280694453223204, 0.15164229876799412]
    - [-0.34280694453223204, -0.15164229876799412]
    - [-2.818276102156548e-05, 1.3534470279389113e-05]
    - [-2.818276102156548e-05, -1.3534470279389113e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.450417342666082e-06}
  stable: true
  collocation_multipliers:
  - [-0.34280694453223204, 0.15164229876799412]
  - [-0.34280694453223204, -0.15164229876799412]
  - [-2.818276102156548e-05, 1.3534470279389113e-05]
  - [-2.818276102156548e-05, -1.3534470279389113e-05]
  arclength: 2.3683739307555243
  newton_iterations: 5
- parameter: 6.638585727941752
  frequency_hz: 6.63858572794
  initial_state: [0.9304413036046949, -0.6817149860913161, 11.159053447911482, 52.244884374160755]
  metrics:
    stroke_amplitude_deg: 55.160204294672155
    mean_lift_N: 0.010911091749915168
    mean_lift_gf: 1.112621715867821
    mean_drag_N: 0.007816918794749578
    lift_to_drag: 1.3958302544020114
    lift_coefficient: 1.5437533429208676
    aero_power_W: 0.02183394498814318
    damping_power_W: 0.0005024400368118851
    input_power_W: 0.022336426481923903
    rotation_amplitude_deg: 65.86597172422799
    alpha_midstroke_deg: 28.309871259236534
    flip_phase_deg: -8.47392294681742
    flip_duration: 0.20225
    floquet_multipliers:
    - [-0.13951215436662162, 0.03369605731921878]
    - [-0.13951215436662162, -0.03369605731921878]
    - [0.002552185837852167, 0.0]
    - [2.413632018401849e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8560251288263092e-06}
  stable: true
  collocation_multipliers:
  - [-0.13951215436662162, 0.03369605731921878]
  - [-0.13951215436662162, -0.03369605731921878]
  - [0.002552185837852167, 0.0]
  - [2.413632018401849e-06, 0.0]
  arclength: 2.418404497892898
  newton_iterations: 8
- parameter: 6.648301056864556
  frequency_hz: 6.64830105686
  initial_state: [0.9311883882096893, -0.6856508446095602, 11.28491920461273, 51.66386076893969]
  metrics:
    stroke_amplitude_deg: 55.24119957777717
    mean_lift_N: 0.010982473925082213
    mean_lift_gf: 1.1199006720013678
    mean_drag_N: 0.007867705584087807
    lift_to_drag: 1.3958928441976692
    lift_coefficient: 1.5447748681566904
    aero_power_W: 0.022066169664039386
    damping_power_W: 0.0005040266512240025
    input_power_W: 0.02257014709102024
    rotation_amplitude_deg: 65.87424958216495
    alpha_midstroke_deg: 28.34138243279862
    flip_phase_deg: -8.54693052100441
    flip_duration: 0.20450000000000002
    floquet_multipliers:
    - [-0.18399432027077411, 0.0018194429147329405]
    - [-0.18399432027077411, -0.0018194429147329405]
    - [0.0007501841422060066, 0.0]
    - [4.909283655514929e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.1809447209792664e-06}
  stable: true
  collocation_multipliers:
  - [-0.18399432027077411, 0.0018194429147329405]
  - [-0.18399432027077411, -0.0018194429147329405]
  - [0.0007501841422060066, 0.0]
  - [4.909283655514929e-06, 0.0]
  arclength: 2.448422838175322
  newton_iterations: 9
- parameter: 6.654260007352526
  frequency_hz: 6.65426000735
  initial_state: [0.9318298195209338, -0.6886568280141494, 11.362945664539103, 51.38003122655995]
  metrics:
    stroke_amplitude_deg: 55.30092959795686
    mean_lift_N: 0.011026856826730859
    mean_lift_gf: 1.1244264684403806
    mean_drag_N: 0.007896933719473495
    lift_to_drag: 1.3963466350919358
    lift_coefficient: 1.5448983541642545
    aero_power_W: 0.022203275671986707
    damping_power_W: 0.0005054887368633263
    input_power_W: 0.022709121244655604
    rotation_amplitude_deg: 65.88088643047405
    alpha_midstroke_deg: 28.351390321071186
    flip_phase_deg: -8.59751998506581
    flip_duration: 0.20550000000000002
    floquet_multipliers:
    - [-0.22051279910279448, 0.05566486699761601]
    - [-0.22051279910279448, -0.05566486699761601]
    - [0.00034280175158633326, 0.0]
    - [6.9552734414316825e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5713325131587035e-05}
  stable: true
  collocation_multipliers:
  - [-0.22051279910279448, 0.05566486699761601]
  - [-0.22051279910279448, -0.05566486699761601]
  - [0.00034280175158633326, 0.0]
  - [6.9552734414316825e-06, 0.0]
  arclength: 2.4664338423447765
  newton_iterations: 7
- parameter: 6.657800042155165
  frequency_hz: 6.65780004216
  initial_state: [0.9322652211532324, -0.6906663175642597, 11.412534758628238, 51.22528786396396]
  metrics:
    stroke_amplitude_deg: 55.340377550909466
    mean_lift_N: 0.011054378035515663
    mean_lift_gf: 1.1272328507202423
    mean_drag_N: 0.007915404159596979
    lift_to_drag: 1.3965652053424027
    lift_coefficient: 1.5449027739604542
    aero_power_W: 0.02228893262829567
    damping_power_W: 0.0005066021035652604
    input_power_W: 0.022795444083714346
    rotation_amplitude_deg: 65.88689804058318
    alpha_midstroke_deg: 28.358750126661022
    flip_phase_deg: -8.628871180363301
    flip_duration: 0.20575
    floquet_multipliers:
    - [-0.22351383785384016, 0.0642190289962377]
    - [-0.22351383785384016, -0.0642190289962377]
    - [0.0002314583845692853, 0.0]
    - [9.742801619061057e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.976590508672034e-06}
  stable: true
  collocation_multipliers:
  - [-0.22351383785384016, 0.0642190289962377]
  - [-0.22351383785384016, -0.0642190289962377]
  - [0.0002314583845692853, 0.0]
  - [9.742801619061057e-06, 0.0]
  arclength: 2.477240444846449
  newton_iterations: 5
- parameter: 6.662512524994397
  frequency_hz: 6.66251252499
  initial_state: [0.9328882131613142, -0.6934068270718273, 11.477373118607021, 51.04153514284525]
  metrics:
    stroke_amplitude_deg: 55.39481132543005
    mean_lift_N: 0.01109078834550676
    mean_lift_gf: 1.1309456690619895
    mean_drag_N: 0.007938767706605614
    lift_to_drag: 1.3970415504510156
    lift_coefficient: 1.544759008617519
    aero_power_W: 0.022399134969392775
    damping_power_W: 0.0005081305198735191
    input_power_W: 0.02290716748379586
    rotation_amplitude_deg: 65.89066891109844
    alpha_midstroke_deg: 28.36958645786608
    flip_phase_deg: -8.670866613796708
    flip_duration: 0.20625
    floquet_multipliers:
    - [-0.22866085990316276, 0.06194881152145009]
    - [-0.22866085990316276, -0.06194881152145009]
    - [0.00015889996756323268, 0.0]
    - [1.3503390075844822e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.278375774909222e-06}
  stable: true
  collocation_multipliers:
  - [-0.22866085990316276, 0.06194881152145009]
  - [-0.22866085990316276, -0.06194881152145009]
  - [0.00015889996756323268, 0.0]
  - [1.3503390075844822e-05, 0.0]
  arclength: 2.4912890280986235
  newton_iterations: 5
- parameter: 6.668742238315864
  frequency_hz: 6.66874223832
  initial_state: [0.9337865168230098, -0.6971665903423369, 11.56274827699757, 50.82808582354114]
  metrics:
    stroke_amplitude_deg: 55.47068498683696
    mean_lift_N: 0.011139143781222544
    mean_lift_gf: 1.1358765512404891
    mean_drag_N: 0.00796870371862702
    lift_to_drag: 1.3978614558330926
    lift_coefficient: 1.5443632574369734
    aero_power_W: 0.022542263612278308
    damping_power_W: 0.0005103199273662282
    input_power_W: 0.02305265387078413
    rotation_amplitude_deg: 65.89898894380022
    alpha_midstroke_deg: 28.37845851765913
    flip_phase_deg: -8.72698156557888
    flip_duration: 0.20675000000000002
    floquet_multipliers:
    - [-0.23516021727822684, 0.07946046227927099]
    - [-0.23516021727822684, -0.07946046227927099]
    - [5.268804101674249e-05, 0.0]
    - [3.656632858200247e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.050891233170451e-06}
  stable: true
  collocation_multipliers:
  - [-0.23516021727822684, 0.07946046227927099]
  - [-0.23516021727822684, -0.07946046227927099]
  - [5.268804101674249e-05, 0.0]
  - [3.656632858200247e-05, 0.0]
  arclength: 2.5095521863264505
  newton_iterations: 5
- parameter: 6.677026848288835
  frequency_hz: 6.67702684829
  initial_state: [0.9350945805758504, -0.7024308291964877, 11.679154487796476, 50.5795333887089]
  metrics:
    stroke_amplitude_deg: 55.57865330512217
    mean_lift_N: 0.011204913471787627
    mean_lift_gf: 1.1425831932196648
    mean_drag_N: 0.008008884422535709
    lift_to_drag: 1.3990604534457767
    lift_coefficient: 1.5436143040691763
    aero_power_W: 0.022735104930235884
    damping_power_W: 0.0005135806136654132
    input_power_W: 0.0232485547592063
    rotation_amplitude_deg: 65.90766425863195
    alpha_midstroke_deg: 28.385394152160302
    flip_phase_deg: -8.802243219033695
    flip_duration: 0.20675000000000002
    floquet_multipliers:
    - [-0.24711303260417608, 0.10878520168058818]
    - [-0.24711303260417608, -0.10878520168058818]
    - [8.859721538095539e-06, 3.888398525336002e-05]
    - [8.859721538095539e-06, -3.888398525336002e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.625497857911076e-06}
  stable: true
  collocation_multipliers:
  - [-0.24711303260417608, 0.10878520168058818]
  - [-0.24711303260417608, -0.10878520168058818]
  - [8.859721538095539e-06, 3.888398525336002e-05]
  - [8.859721538095539e-06, -3.888398525336002e-05]
  arclength: 2.5332942920226253
  newton_iterations: 6
- parameter: 6.685299811753246
  frequency_hz: 6.68529981175
  initial_state: [0.9364947096341902, -0.7077852088704968, 11.794731045979676, 50.370588592338095]
  metrics:
    stroke_amplitude_deg: 55.69134163467688
    mean_lift_N: 0.011270946987845507
    mean_lift_gf: 1.1493167379120808
    mean_drag_N: 0.008047617219517836
    lift_to_drag: 1.4005321923749243
    lift_coefficient: 1.542608927044064
    aero_power_W: 0.022924128787559672
    damping_power_W: 0.000517008832817432
    input_power_W: 0.023441258562165487
    rotation_amplitude_deg: 65.91890024548768
    alpha_midstroke_deg: 28.38717354533603
    flip_phase_deg: -8.876501026025577
    flip_duration: 0.20675000000000002
    floquet_multipliers:
    - [-0.24512364452744684, 0.09969432944904713]
    - [-0.24512364452744684, -0.09969432944904713]
    - [-2.1230381435686655e-06, 4.007557209815881e-05]
    - [-2.1230381435686655e-06, -4.007557209815881e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.159355589307537e-06}
  stable: true
  collocation_multipliers:
  - [-0.24512364452744684, 0.09969432944904713]
  - [-0.24512364452744684, -0.09969432944904713]
  - [-2.1230381435686655e-06, 4.007557209815881e-05]
  - [-2.1230381435686655e-06, -4.007557209815881e-05]
  arclength: 2.5570363977188
  newton_iterations: 5
- parameter: 6.696345568346806
  frequency_hz: 6.69634556835
  initial_state: [0.9384926076907406, -0.7150634345441625, 11.949869671274541, 50.137221970237235]
  metrics:
    stroke_amplitude_deg: 55.849038642334236
    mean_lift_N: 0.011360291341543734
    mean_lift_gf: 1.1584273265124925
    mean_drag_N: 0.008098453676033067
    lift_to_drag: 1.4027728991231867
    lift_coefficient: 1.5409726182255918
    aero_power_W: 0.023175732583054928
    damping_power_W: 0.0005218950720739964
    input_power_W: 0.023697972634017284
    rotation_amplitude_deg: 65.93471909869335
    alpha_midstroke_deg: 28.377052978889925
    flip_phase_deg: -8.973921444888772
    flip_duration: 0.20600000000000002
    floquet_multipliers:
    - [-0.25893869304746464, 0.15471402220408007]
    - [-0.25893869304746464, -0.15471402220408007]
    - [-2.5125588634150226e-05, 2.406727189221687e-05]
    - [-2.5125588634150226e-05, -2.406727189221687e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4557316513417207e-05}
  stable: true
  collocation_multipliers:
  - [-0.25893869304746464, 0.15471402220408007]
  - [-0.25893869304746464, -0.15471402220408007]
  - [-2.5125588634150226e-05, 2.406727189221687e-05]
  - [-2.5125588634150226e-05, -2.406727189221687e-05]
  arclength: 2.5879011351238277
  newton_iterations: 7
- parameter: 6.7026324002733055
  frequency_hz: 6.70263240027
  initial_state: [0.9396899431938373, -0.7193057697244537, 12.040717094160911, 50.018773225572595]
  metrics:
    stroke_amplitude_deg: 55.94293144281636
    mean_lift_N: 0.01141236898889501
    mean_lift_gf: 1.1637377686462769
    mean_drag_N: 0.008128214637559025
    lift_to_drag: 1.4040437534905261
    lift_coefficient: 1.5399518191464485
    aero_power_W: 0.023322785043501604
    damping_power_W: 0.0005248849802777255
    input_power_W: 0.023847567056860853
    rotation_amplitude_deg: 65.9438897180528
    alpha_midstroke_deg: 28.36781960410292
    flip_phase_deg: -9.028542339336353
    flip_duration: 0.20550000000000002
    floquet_multipliers:
    - [-0.26148185607978935, 0.1759604264652313]
    - [-0.26148185607978935, -0.1759604264652313]
    - [-2.9895468562338016e-05, 1.3774606131249996e-05]
    - [-2.9895468562338016e-05, -1.3774606131249996e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.317711665548738e-06}
  stable: true
  collocation_multipliers:
  - [-0.26148185607978935, 0.1759604264652313]
  - [-0.26148185607978935, -0.1759604264652313]
  - [-2.9895468562338016e-05, 1.3774606131249996e-05]
  - [-2.9895468562338016e-05, -1.3774606131249996e-05]
  arclength: 2.606419977566844
  newton_iterations: 5
- parameter: 6.710913045383988
  frequency_hz: 6.71091304538
  initial_state: [0.9413194866038392, -0.7248673556395724, 12.159406692116528, 49.88390968551273]
  metrics:
    stroke_amplitude_deg: 56.0691553307854
    mean_lift_N: 0.011481073675464769
    mean_lift_gf: 1.1707436969265517
    mean_drag_N: 0.008166298749481419
    lift_to_drag: 1.405909093907916
    lift_coefficient: 1.5384515532463983
    aero_power_W: 0.023513783446878503
    damping_power_W: 0.0005288644815481814
    input_power_W: 0.024042493165910676
    rotation_amplitude_deg: 65.95198764758746
    alpha_midstroke_deg: 28.342432425389624
    flip_phase_deg: -9.098850590701268
    flip_duration: 0.20450000000000002
    floquet_multipliers:
    - [-0.25752168038432244, 0.15260553994838064]
    - [-0.25752168038432244, -0.15260553994838064]
    - [-3.1144444020304884e-05, 1.4240197594928107e-05]
    - [-3.1144444020304884e-05, -1.4240197594928107e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.43704107309608e-06}
  stable: true
  collocation_multipliers:
  - [-0.25752168038432244, 0.15260553994838064]
  - [-0.25752168038432244, -0.15260553994838064]
  - [-3.1144444020304884e-05, 1.4240197594928107e-05]
  - [-3.1144444020304884e-05, -1.4240197594928107e-05]
  arclength: 2.6304944727427655
  newton_iterations: 5
- parameter: 6.721889871744355
  frequency_hz: 6.72188987174
  initial_state: [0.9435587199380412, -0.7321843272667443, 12.315952818624943, 49.7347723272301]
  metrics:
    stroke_amplitude_deg: 56.240552395226494
    mean_lift_N: 0.0115727042834135
    mean_lift_gf: 1.1800874185795864
    mean_drag_N: 0.008215499723606409
    lift_to_drag: 1.4086427694910029
    lift_coefficient: 1.5362626985667038
    aero_power_W: 0.023764729043917923
    damping_power_W: 0.0005342520085881589
    input_power_W: 0.024299037258319427
    rotation_amplitude_deg: 65.96820191472432
    alpha_midstroke_deg: 28.310973956793912
    flip_phase_deg: -9.188988880145311
    flip_duration: 0.203
    floquet_multipliers:
    - [-0.25948678954507504, 0.1593969621029853]
    - [-0.25948678954507504, -0.1593969621029853]
    - [-3.2460755343656516e-05, 6.602485213872463e-06]
    - [-3.2460755343656516e-05, -6.602485213872463e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.3130880761988582e-06}
  stable: true
  collocation_multipliers:
  - [-0.25948678954507504, 0.1593969621029853]
  - [-0.25948678954507504, -0.1593969621029853]
  - [-3.2460755343656516e-05, 6.602485213872463e-06]
  - [-3.2460755343656516e-05, -6.602485213872463e-06]
  arclength: 2.6617913164714633
  newton_iterations: 5
- parameter: 6.736625418468146
  frequency_hz: 6.73662541847
  initial_state: [0.9467138735686067, -0.7419704105671672, 12.527735419548495, 49.575559929288225]
  metrics:
    stroke_amplitude_deg: 56.47939834048065
    mean_lift_N: 0.01169759656403635
    mean_lift_gf: 1.1928228869222772
    mean_drag_N: 0.008281230656539459
    lift_to_drag: 1.4125432618881448
    lift_coefficient: 1.5330075283098663
    aero_power_W: 0.024103751556314387
    damping_power_W: 0.0005417875941590633
    input_power_W: 0.024645596651881832
    rotation_amplitude_deg: 65.98673056513964
    alpha_midstroke_deg: 28.228077394026545
    flip_phase_deg: -9.305105560449753
    flip_duration: 0.20075
    floquet_multipliers:
    - [-0.26317919938036866, 0.22103791259591593]
    - [-0.26317919938036866, -0.22103791259591593]
    - [-2.0793340524066253e-05, 1.9691956207567362e-05]
    - [-2.0793340524066253e-05, -1.9691956207567362e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.333131114429447e-06}
  stable: true
  collocation_multipliers:
  - [-0.26317919938036866, 0.22103791259591593]
  - [-0.26317919938036866, -0.22103791259591593]
  - [-2.0793340524066253e-05, 1.9691956207567362e-05]
  - [-2.0793340524066253e-05, -1.9691956207567362e-05]
  arclength: 2.7024772133187707
  newton_iterations: 7
- parameter: 6.744896886681234
  frequency_hz: 6.74489688668
  initial_state: [0.9485465774338934, -0.7474447167248538, 12.648528353010361, 49.499489898885855]
  metrics:
    stroke_amplitude_deg: 56.6175225788791
    mean_lift_N: 0.011768937120207247
    mean_lift_gf: 1.20009759909931
    mean_drag_N: 0.008318499999453326
    lift_to_drag: 1.4147907821098367
    lift_coefficient: 1.5310785079239215
    aero_power_W: 0.02429744103880501
    damping_power_W: 0.0005461714778604624
    input_power_W: 0.02484327906513928
    rotation_amplitude_deg: 65.99904595621469
    alpha_midstroke_deg: 28.1811931660125
    flip_phase_deg: -9.367770289945206
    flip_duration: 0.19949999999999998
    floquet_multipliers:
    - [-0.26196921838601794, 0.23708648423018255]
    - [-0.26196921838601794, -0.23708648423018255]
    - [-1.1274100801867659e-05, 2.5038995670939715e-05]
    - [-1.1274100801867659e-05, -2.5038995670939715e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.3422202653687137e-05}
  stable: true
  collocation_multipliers:
  - [-0.26196921838601794, 0.23708648423018255]
  - [-0.26196921838601794, -0.23708648423018255]
  - [-1.1274100801867659e-05, 2.5038995670939715e-05]
  - [-1.1274100801867659e-05, -2.5038995670939715e-05]
  arclength: 2.726888751427155
  newton_iterations: 5
- parameter: 6.755817166204398
  frequency_hz: 6.7558171662
  initial_state: [0.951022759306724, -0.7545514679574263, 12.80724541753927, 49.41710658490783]
  metrics:
    stroke_amplitude_deg: 56.80275720946589
    mean_lift_N: 0.011863515389056781
    mean_lift_gf: 1.2097418985134354
    mean_drag_N: 0.008366733935085174
    lift_to_drag: 1.4179386462031687
    lift_coefficient: 1.5283800491628678
    aero_power_W: 0.0245517747331534
    damping_power_W: 0.0005519970833190768
    input_power_W: 0.025103198607488664
    rotation_amplitude_deg: 66.0137553486579
    alpha_midstroke_deg: 28.09652908377988
    flip_phase_deg: -9.447309054957612
    flip_duration: 0.19775
    floquet_multipliers:
    - [-0.2605649459205299, 0.2012362959459079]
    - [-0.2605649459205299, -0.2012362959459079]
    - [-1.9259858081994002e-05, 2.1647757469039028e-05]
    - [-1.9259858081994002e-05, -2.1647757469039028e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.283410145363359e-05}
  stable: true
  collocation_multipliers:
  - [-0.2605649459205299, 0.2012362959459079]
  - [-0.2605649459205299, -0.2012362959459079]
  - [-1.9259858081994002e-05, 2.1647757469039028e-05]
  - [-1.9259858081994002e-05, -2.1647757469039028e-05]
  arclength: 2.7586237509680545
  newton_iterations: 5
- parameter: 6.770304197603852
  frequency_hz: 6.7703041976
  initial_state: [0.9544128096086051, -0.7637295441099485, 13.015661769844934, 49.33965492994803]
  metrics:
    stroke_amplitude_deg: 57.05357653236226
    mean_lift_N: 0.01198952747120939
    mean_lift_gf: 1.2225915548336477
    mean_drag_N: 0.008428759060162685
    lift_to_drag: 1.4224546443468962
    lift_coefficient: 1.524517888329007
    aero_power_W: 0.024885343726878777
    damping_power_W: 0.0005597541625662357
    input_power_W: 0.02544504752932253
    rotation_amplitude_deg: 66.03136995486092
    alpha_midstroke_deg: 27.969631463238905
    flip_phase_deg: -9.547148300769788
    flip_duration: 0.19500000000000003
    floquet_multipliers:
    - [-0.257835589199961, 0.17599704612734582]
    - [-0.257835589199961, -0.17599704612734582]
    - [-2.4408267082391577e-05, 1.6996108316193235e-05]
    - [-2.4408267082391577e-05, -1.6996108316193235e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.9791718771872544e-06}
  stable: true
  collocation_multipliers:
  - [-0.257835589199961, 0.17599704612734582]
  - [-0.257835589199961, -0.17599704612734582]
  - [-2.4408267082391577e-05, 1.6996108316193235e-05]
  - [-2.4408267082391577e-05, -1.6996108316193235e-05]
  arclength: 2.799879250371224
  newton_iterations: 6
- parameter: 6.784629220785938
  frequency_hz: 6.78462922079
  initial_state: [0.9578673035210559, -0.7725459962256426, 13.221289509356996, 49.287255983063524]
  metrics:
    stroke_amplitude_deg: 57.30706416534421
    mean_lift_N: 0.012115263448009079
    mean_lift_gf: 1.2354130562433736
    mean_drag_N: 0.008488920861951915
    lift_to_drag: 1.4271853448782574
    lift_coefficient: 1.5204665710257832
    aero_power_W: 0.025215113630449308
    damping_power_W: 0.0005674984379879872
    input_power_W: 0.025783358374700034
    rotation_amplitude_deg: 66.04956710508803
    alpha_midstroke_deg: 27.819205200788236
    flip_phase_deg: -9.639813337662808
    flip_duration: 0.19225000000000003
    floquet_multipliers:
    - [-0.25750442167955256, 0.17053819516216076]
    - [-0.25750442167955256, -0.17053819516216076]
    - [-2.420909846021234e-05, 1.6691923784571035e-05]
    - [-2.420909846021234e-05, -1.6691923784571035e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.894526973146963e-05}
  stable: true
  collocation_multipliers:
  - [-0.25750442167955256, 0.17053819516216076]
  - [-0.25750442167955256, -0.17053819516216076]
  - [-2.420909846021234e-05, 1.6691923784571035e-05]
  - [-2.420909846021234e-05, -1.6691923784571035e-05]
  arclength: 2.8411347497743935
  newton_iterations: 5
- parameter: 6.804115105080157
  frequency_hz: 6.80411510508
  initial_state: [0.9627280034870376, -0.7840946799576354, 13.501335561895306, 49.24472314572334]
  metrics:
    stroke_amplitude_deg: 57.66087658432026
    mean_lift_N: 0.012288417160136043
    mean_lift_gf: 1.2530698210026914
    mean_drag_N: 0.00856977704861302
    lift_to_drag: 1.4339249539898902
    lift_coefficient: 1.5146166704224098
    aero_power_W: 0.025666553326653112
    damping_power_W: 0.0005781718338709339
    input_power_W: 0.026246459229661845
    rotation_amplitude_deg: 66.07700122321
    alpha_midstroke_deg: 27.56829740622735
    flip_phase_deg: -9.756233875260271
    flip_duration: 0.189
    floquet_multipliers:
    - [-0.2510589736703429, 0.26478629363862405]
    - [-0.2510589736703429, -0.26478629363862405]
    - [0.00010483425894638825, 0.0]
    - [5.523229071578406e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.606868845145865e-05}
  stable: true
  collocation_multipliers:
  - [-0.2510589736703429, 0.26478629363862405]
  - [-0.2510589736703429, -0.26478629363862405]
  - [0.00010483425894638825, 0.0]
  - [5.523229071578406e-06, 0.0]
  arclength: 2.894766898998514
  newton_iterations: 6
- parameter: 6.823491287264045
  frequency_hz: 6.82349128726
  initial_state: [0.9676988293327354, -0.795007645219653, 13.781757468520857, 49.21375751977938]
  metrics:
    stroke_amplitude_deg: 58.021054078209914
    mean_lift_N: 0.012463309834152263
    mean_lift_gf: 1.2709039105252318
    mean_drag_N: 0.008650506156153783
    lift_to_drag: 1.4407607611822961
    lift_coefficient: 1.5085560509288847
    aero_power_W: 0.02612322006908619
    damping_power_W: 0.0005888837417897271
    input_power_W: 0.02671423760374964
    rotation_amplitude_deg: 66.10311079996774
    alpha_midstroke_deg: 27.277529965333912
    flip_phase_deg: -9.861004274191698
    flip_duration: 0.18600000000000003
    floquet_multipliers:
    - [-0.24572822370070777, 0.32959787730014745]
    - [-0.24572822370070777, -0.32959787730014745]
    - [0.0002898601379506878, 0.0]
    - [1.452756047294289e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.987474339981083e-05}
  stable: true
  collocation_multipliers:
  - [-0.24572822370070777, 0.32959787730014745]
  - [-0.24572822370070777, -0.32959787730014745]
  - [0.0002898601379506878, 0.0]
  - [1.452756047294289e-06, 0.0]
  arclength: 2.9483990482226345
  newton_iterations: 7
- parameter: 6.834695801800863
  frequency_hz: 6.8346958018
  initial_state: [0.9705514077327654, -0.8011233318063438, 13.949390893409758, 49.171896676615454]
  metrics:
    stroke_amplitude_deg: 58.23038299799496
    mean_lift_N: 0.012566658977456414
    mean_lift_gf: 1.2814425902276938
    mean_drag_N: 0.008699892462572124
    lift_to_drag: 1.444461415071455
    lift_coefficient: 1.5052017970547316
    aero_power_W: 0.026400710810297642
    damping_power_W: 0.000595158798331989
    input_power_W: 0.02699646318157182
    rotation_amplitude_deg: 66.1179617709723
    alpha_midstroke_deg: 27.101036281904463
    flip_phase_deg: -9.917410757632432
    flip_duration: 0.1845
    floquet_multipliers:
    - [-0.20150021124119188, 0.42605708019441624]
    - [-0.20150021124119188, -0.42605708019441624]
    - [0.000575339854354909, 0.0]
    - [5.34601599097766e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.198706320138518e-05}
  stable: true
  collocation_multipliers:
  - [-0.20150021124119188, 0.42605708019441624]
  - [-0.20150021124119188, -0.42605708019441624]
  - [0.000575339854354909, 0.0]
  - [5.34601599097766e-07, 0.0]
  arclength: 2.9805783377571067
  newton_iterations: 5
- parameter: 6.849438959145104
  frequency_hz: 6.84943895915
  initial_state: [0.9743832064881573, -0.8084699974469408, 14.165042534884897, 49.12206808454349]
  metrics:
    stroke_amplitude_deg: 58.50834535968556
    mean_lift_N: 0.012702760451216488
    mean_lift_gf: 1.2953210781680276
    mean_drag_N: 0.008763221999295377
    lift_to_drag: 1.449553651868899
    lift_coefficient: 1.5006003642242438
    aero_power_W: 0.02676200532090011
    damping_power_W: 0.0006031965895026665
    input_power_W: 0.02736469743540806
    rotation_amplitude_deg: 66.13624022763376
    alpha_midstroke_deg: 26.851897296974144
    flip_phase_deg: -9.9827428327117
    flip_duration: 0.18250000000000002
    floquet_multipliers:
    - [-0.180044679210154, 0.452231281786712]
    - [-0.180044679210154, -0.452231281786712]
    - [0.0007672999668864095, 0.0]
    - [3.5063933409699643e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.843524840379076e-05}
  stable: true
  collocation_multipliers:
  - [-0.180044679210154, 0.452231281786712]
  - [-0.180044679210154, -0.452231281786712]
  - [0.0007672999668864095, 0.0]
  - [3.5063933409699643e-07, 0.0]
  arclength: 3.0224114141519207
  newton_iterations: 5
- parameter: 6.870466429103675
  frequency_hz: 6.8704664291
  initial_state: [0.9794617347222607, -0.8163828855213876, 14.462352374836252, 48.9097618925547]
  metrics:
    stroke_amplitude_deg: 58.8814331270006
    mean_lift_N: 0.012895996742074343
    mean_lift_gf: 1.315025696040375
    mean_drag_N: 0.008855459119982027
    lift_to_drag: 1.4562764693899368
    lift_coefficient: 1.4949900371711402
    aero_power_W: 0.02728467461986644
    damping_power_W: 0.0006131022816742095
    input_power_W: 0.02789613009082096
    rotation_amplitude_deg: 66.16082250413224
    alpha_midstroke_deg: 26.442586384257485
    flip_phase_deg: -10.04890931651296
    flip_duration: 0.18100000000000002
    floquet_multipliers:
    - [-0.24351084031207934, 0.13970386870890814]
    - [-0.24351084031207934, -0.13970386870890814]
    - [0.00020823462122920115, 0.0]
    - [3.643897579055019e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.903366217210839e-05}
  stable: true
  collocation_multipliers:
  - [-0.24351084031207934, 0.13970386870890814]
  - [-0.24351084031207934, -0.13970386870890814]
  - [0.00020823462122920115, 0.0]
  - [3.643897579055019e-06, 0.0]
  arclength: 3.0767944134651786
  newton_iterations: 6
- parameter: 6.881257397281917
  frequency_hz: 6.88125739728
  initial_state: [0.9812782410772282, -0.8164321741425652, 14.585921827199009, 48.545851783595495]
  metrics:
    stroke_amplitude_deg: 59.021547446971674
    mean_lift_N: 0.012987919756647499
    mean_lift_gf: 1.3243992348709803
    mean_drag_N: 0.008902671884801242
    lift_to_drag: 1.4588788539787303
    lift_coefficient: 1.4938100535449526
    aero_power_W: 0.02754081454690982
    damping_power_W: 0.000615131353081584
    input_power_W: 0.028157387323905193
    rotation_amplitude_deg: 66.16611085263543
    alpha_midstroke_deg: 26.227594749812383
    flip_phase_deg: -10.048953239059783
    flip_duration: 0.18175
    floquet_multipliers:
    - [-0.2561456625181703, 0.08610180357450294]
    - [-0.2561456625181703, -0.08610180357450294]
    - [0.0013304402872590917, 0.0]
    - [5.972789725875514e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.1191678304818074e-05}
  stable: true
  collocation_multipliers:
  - [-0.2561456625181703, 0.08610180357450294]
  - [-0.2561456625181703, -0.08610180357450294]
  - [0.0013304402872590917, 0.0]
  - [5.972789725875514e-07, 0.0]
  arclength: 3.1039859131218077
  newton_iterations: 5
- parameter: 6.887629852265009
  frequency_hz: 6.88762985227
  initial_state: [0.981805490012813, -0.8155649319668089, 14.667725377693998, 48.11169334265908]
  metrics:
    stroke_amplitude_deg: 59.079590474067956
    mean_lift_N: 0.013044207828851635
    mean_lift_gf: 1.3301390208533632
    mean_drag_N: 0.008941061998008367
    lift_to_drag: 1.4589103432855346
    lift_coefficient: 1.4945681707435672
    aero_power_W: 0.02772845391173748
    damping_power_W: 0.0006156209919065598
    input_power_W: 0.0283428001366497
    rotation_amplitude_deg: 66.17150832050704
    alpha_midstroke_deg: 26.115660228569475
    flip_phase_deg: -10.046303177541766
    flip_duration: 0.183
    floquet_multipliers:
    - [-0.22509263193845302, 0.04231383080837871]
    - [-0.22509263193845302, -0.04231383080837871]
    - [0.0005261244319936829, 0.0]
    - [2.061246526466591e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.497674852854e-05}
  stable: true
  collocation_multipliers:
  - [-0.22509263193845302, 0.04231383080837871]
  - [-0.22509263193845302, -0.04231383080837871]
  - [0.0005261244319936829, 0.0]
  - [2.061246526466591e-06, 0.0]
  arclength: 3.1216603878986167
  newton_iterations: 5
- parameter: 6.891021669943125
  frequency_hz: 6.89102166994
  initial_state: [0.9819421005084261, -0.814673941659757, 14.70028903584223, 47.84460395029443]
  metrics:
    stroke_amplitude_deg: 59.09912087808987
    mean_lift_N: 0.013070183454274017
    mean_lift_gf: 1.3327877974919078
    mean_drag_N: 0.008957056013414216
    lift_to_drag: 1.4592052829300077
    lift_coefficient: 1.4950818940265789
    aero_power_W: 0.027810230359696618
    damping_power_W: 0.0006151358316621198
    input_power_W: 0.028426410054241534
    rotation_amplitude_deg: 66.17070712463651
    alpha_midstroke_deg: 26.04751122905496
    flip_phase_deg: -10.046148248452727
    flip_duration: 0.184
    floquet_multipliers:
    - [-0.12461342648827634, 0.053373578820749785]
    - [-0.12461342648827634, -0.053373578820749785]
    - [0.0035509479356894175, 0.0]
    - [8.640736509239829e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.672158674994359e-05}
  stable: true
  collocation_multipliers:
  - [-0.12461342648827634, 0.053373578820749785]
  - [-0.12461342648827634, -0.053373578820749785]
  - [0.0035509479356894175, 0.0]
  - [8.640736509239829e-07, 0.0]
  arclength: 3.1331487965035425
  newton_iterations: 5
- parameter: 6.895257611298898
  frequency_hz: 6.8952576113
  initial_state: [0.9821469080930411, -0.8142205278442014, 14.746806449505094, 47.51408856647033]
  metrics:
    stroke_amplitude_deg: 59.127564730478426
    mean_lift_N: 0.013103872832887787
    mean_lift_gf: 1.336223158049669
    mean_drag_N: 0.00897833532234224
    lift_to_drag: 1.4594991568514162
    lift_coefficient: 1.4956544376238001
    aero_power_W: 0.027918844450855157
    damping_power_W: 0.0006149366260070919
    input_power_W: 0.02853673787891088
    rotation_amplitude_deg: 66.17301753981769
    alpha_midstroke_deg: 25.97521446928912
    flip_phase_deg: -10.05446667852947
    flip_duration: 0.18500000000000003
    floquet_multipliers:
    - [-0.19219846627963133, 0.13117126647303412]
    - [-0.19219846627963133, -0.13117126647303412]
    - [0.000573746074294883, 0.0]
    - [1.8097960272226362e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010361387700229427}
  stable: true
  collocation_multipliers:
  - [-0.19219846627963133, 0.13117126647303412]
  - [-0.19219846627963133, -0.13117126647303412]
  - [0.000573746074294883, 0.0]
  - [1.8097960272226362e-06, 0.0]
  arclength: 3.148083727689946
  newton_iterations: 5
- parameter: 6.900660359601451
  frequency_hz: 6.9006603596
  initial_state: [0.982566911639249, -0.8151055296006635, 14.82957560040279, 47.10984669277393]
  metrics:
    stroke_amplitude_deg: 59.18084408228737
    mean_lift_N: 0.013153629547076664
    mean_lift_gf: 1.3412969308659597
    mean_drag_N: 0.00901322917506032
    lift_to_drag: 1.4593692550803952
    lift_coefficient: 1.4962858266931
    aero_power_W: 0.02809239414723235
    damping_power_W: 0.0006160376743878034
    input_power_W: 0.02870820859910869
    rotation_amplitude_deg: 66.17867889766647
    alpha_midstroke_deg: 25.87362002476322
    flip_phase_deg: -10.077407259313762
    flip_duration: 0.18600000000000003
    floquet_multipliers:
    - [-0.17521768467566323, 0.023176861948267038]
    - [-0.17521768467566323, -0.023176861948267038]
    - [-6.5561978306097705e-06, 4.152507000693945e-05]
    - [-6.5561978306097705e-06, -4.152507000693945e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.77556393653226e-06}
  stable: true
  collocation_multipliers:
  - [-0.17521768467566323, 0.023176861948267038]
  - [-0.17521768467566323, -0.023176861948267038]
  - [-6.5561978306097705e-06, 4.152507000693945e-05]
  - [-6.5561978306097705e-06, -4.152507000693945e-05]
  arclength: 3.1674991382322704
  newton_iterations: 5
- parameter: 6.90801487002177
  frequency_hz: 6.90801487002
  initial_state: [0.9832752193903488, -0.8169754866472354, 14.93670845660946, 46.624206381267165]
  metrics:
    stroke_amplitude_deg: 59.258588396005564
    mean_lift_N: 0.01321916815911731
    mean_lift_gf: 1.3479800093933514
    mean_drag_N: 0.009054591386573583
    lift_to_drag: 1.4599408846564943
    lift_coefficient: 1.4966062931592585
    aero_power_W: 0.028307994965597338
    damping_power_W: 0.0006176353267354118
    input_power_W: 0.02892501439004349
    rotation_amplitude_deg: 66.18418701566691
    alpha_midstroke_deg: 25.740245090577126
    flip_phase_deg: -10.118375470127539
    flip_duration: 0.187
    floquet_multipliers:
    - [-0.1887593701863426, 0.16974914287515114]
    - [-0.1887593701863426, -0.16974914287515114]
    - [0.0009113224747030329, 0.0]
    - [9.198839475078109e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.129306768718691e-05}
  stable: true
  collocation_multipliers:
  - [-0.1887593701863426, 0.16974914287515114]
  - [-0.1887593701863426, -0.16974914287515114]
  - [0.0009113224747030329, 0.0]
  - [9.198839475078109e-07, 0.0]
  arclength: 3.1927391719372924
  newton_iterations: 6
- parameter: 6.915883026608446
  frequency_hz: 6.91588302661
  initial_state: [0.9841895604602208, -0.819715382798565, 15.04884703918796, 46.19142612456864]
  metrics:
    stroke_amplitude_deg: 59.34909078913793
    mean_lift_N: 0.013288108004236989
    mean_lift_gf: 1.3550099171722239
    mean_drag_N: 0.00909341318482244
    lift_to_drag: 1.4612893678267909
    lift_coefficient: 1.4964158587052339
    aero_power_W: 0.02852210466771162
    damping_power_W: 0.0006195832352876979
    input_power_W: 0.029143831958557267
    rotation_amplitude_deg: 66.18907780975161
    alpha_midstroke_deg: 25.629202062943847
    flip_phase_deg: -10.169215206469389
    flip_duration: 0.18775000000000003
    floquet_multipliers:
    - [-0.18386973669359274, 0.09477579647684906]
    - [-0.18386973669359274, -0.09477579647684906]
    - [-3.344070076544482e-05, 1.1512833095690055e-05]
    - [-3.344070076544482e-05, -1.1512833095690055e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.356807303158147e-05}
  stable: true
  collocation_multipliers:
  - [-0.18386973669359274, 0.09477579647684906]
  - [-0.18386973669359274, -0.09477579647684906]
  - [-3.344070076544482e-05, 1.1512833095690055e-05]
  - [-3.344070076544482e-05, -1.1512833095690055e-05]
  arclength: 3.2179792056423144
  newton_iterations: 6
- parameter: 6.923580381842375
  frequency_hz: 6.92358038184
  initial_state: [0.985247413457587, -0.8234504724231763, 15.180258807637976, 45.78268206927231]
  metrics:
    stroke_amplitude_deg: 59.4543934955891
    mean_lift_N: 0.01336272422959833
    mean_lift_gf: 1.3626186546474413
    mean_drag_N: 0.009139761615891456
    lift_to_drag: 1.4620429712700973
    lift_coefficient: 1.4961605294683409
    aero_power_W: 0.028768237830142353
    damping_power_W: 0.0006227842936863638
    input_power_W: 0.029389543605970736
    rotation_amplitude_deg: 66.20012856017107
    alpha_midstroke_deg: 25.49129874761441
    flip_phase_deg: -10.225490822708588
    flip_duration: 0.188
    floquet_multipliers:
    - [-0.20153339373599363, 0.11863169793498234]
    - [-0.20153339373599363, -0.11863169793498234]
    - [9.827004983283546e-05, 0.0]
    - [9.726824302163055e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.0307615450011685e-05}
  stable: true
  collocation_multipliers:
  - [-0.20153339373599363, 0.11863169793498234]
  - [-0.20153339373599363, -0.11863169793498234]
  - [9.827004983283546e-05, 0.0]
  - [9.726824302163055e-06, 0.0]
  arclength: 3.2432192393473365
  newton_iterations: 5
- parameter: 6.928317602375496
  frequency_hz: 6.92831760238
  initial_state: [0.9859478869500661, -0.8257258133259925, 15.251078926059929, 45.56680339496753]
  metrics:
    stroke_amplitude_deg: 59.51805715783771
    mean_lift_N: 0.013405523969751296
    mean_lift_gf: 1.3669830135419634
    mean_drag_N: 0.009162446354997834
    lift_to_drag: 1.4630944019049008
    lift_coefficient: 1.4956958764349224
    aero_power_W: 0.028897193104339886
    damping_power_W: 0.0006244222310691035
    input_power_W: 0.02952211313728107
    rotation_amplitude_deg: 66.20575585360133
    alpha_midstroke_deg: 25.389612622936916
    flip_phase_deg: -10.262063240151763
    flip_duration: 0.18825000000000003
    floquet_multipliers:
    - [-0.2105436886899099, 0.1799264520465527]
    - [-0.2105436886899099, -0.1799264520465527]
    - [0.0006649060412190311, 0.0]
    - [1.009684687777365e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6862000012233482e-05}
  stable: true
  collocation_multipliers:
  - [-0.2105436886899099, 0.1799264520465527]
  - [-0.2105436886899099, -0.1799264520465527]
  - [0.0006649060412190311, 0.0]
  - [1.009684687777365e-06, 0.0]
  arclength: 3.259625261255601
  newton_iterations: 5
- parameter: 6.934761035646456
  frequency_hz: 6.93476103565
  initial_state: [0.9869686471607675, -0.8293278682949636, 15.361915589702956, 45.2742272231363]
  metrics:
    stroke_amplitude_deg: 59.613755765506674
    mean_lift_N: 0.01346856917378805
    mean_lift_gf: 1.3734118352126414
    mean_drag_N: 0.00919929574326271
    lift_to_drag: 1.4640869855338685
    lift_coefficient: 1.4951269288259594
    aero_power_W: 0.029099062782689457
    damping_power_W: 0.0006274181278829638
    input_power_W: 0.02972502324516344
    rotation_amplitude_deg: 66.21430215425767
    alpha_midstroke_deg: 25.28334342200034
    flip_phase_deg: -10.313217645090436
    flip_duration: 0.18825000000000003
    floquet_multipliers:
    - [-0.20284395169878291, 0.2106765495405193]
    - [-0.20284395169878291, -0.2106765495405193]
    - [0.0007252726112112377, 0.0]
    - [8.163672375542907e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.903832696637032e-05}
  stable: true
  collocation_multipliers:
  - [-0.20284395169878291, 0.2106765495405193]
  - [-0.20284395169878291, -0.2106765495405193]
  - [0.0007252726112112377, 0.0]
  - [8.163672375542907e-07, 0.0]
  arclength: 3.2809530897363444
  newton_iterations: 5
- parameter: 6.943215105155809
  frequency_hz: 6.94321510516
  initial_state: [0.9883692714378065, -0.8339988386413881, 15.494833571470815, 44.955053237216575]
  metrics:
    stroke_amplitude_deg: 59.73788982182034
    mean_lift_N: 0.013547420744796732
    mean_lift_gf: 1.3814524577502747
    mean_drag_N: 0.009239719773873832
    lift_to_drag: 1.4662155429327333
    lift_coefficient: 1.4939917342840672
    aero_power_W: 0.029334309855710096
    damping_power_W: 0.0006309129626659869
    input_power_W: 0.02996670122911306
    rotation_amplitude_deg: 66.2229169434011
    alpha_midstroke_deg: 25.181396468414217
    flip_phase_deg: -10.380050913390216
    flip_duration: 0.188
    floquet_multipliers:
    - [-0.20566548855027822, 0.16884801414571415]
    - [-0.20566548855027822, -0.16884801414571415]
    - [0.0002036112755402027, 0.0]
    - [3.4386653537277116e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.9335117858787896e-05}
  stable: true
  collocation_multipliers:
  - [-0.20566548855027822, 0.16884801414571415]
  - [-0.20566548855027822, -0.16884801414571415]
  - [0.0002036112755402027, 0.0]
  - [3.4386653537277116e-06, 0.0]
  arclength: 3.308679266761311
  newton_iterations: 5
- parameter: 6.954273069582393
  frequency_hz: 6.95427306958
  initial_state: [0.9904021116387561, -0.8409573337899506, 15.686551245198157, 44.56022734752222]
  metrics:
    stroke_amplitude_deg: 59.917702207332866
    mean_lift_N: 0.013657175695434707
    mean_lift_gf: 1.3926443480122883
    mean_drag_N: 0.00929934377844715
    lift_to_drag: 1.4686171434039885
    lift_coefficient: 1.4923121933662145
    aero_power_W: 0.02967293986842072
    damping_power_W: 0.0006366486937778997
    input_power_W: 0.03030990999326726
    rotation_amplitude_deg: 66.23735902064601
    alpha_midstroke_deg: 25.09070673221282
    flip_phase_deg: -10.471788617238854
    flip_duration: 0.187
    floquet_multipliers:
    - [-0.20454548735481048, 0.2093071139029327]
    - [-0.20454548735481048, -0.2093071139029327]
    - [0.0003133131725197095, 0.0]
    - [1.7839135597881745e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.060481765573266e-05}
  stable: true
  collocation_multipliers:
  - [-0.20454548735481048, 0.2093071139029327]
  - [-0.20454548735481048, -0.2093071139029327]
  - [0.0003133131725197095, 0.0]
  - [1.7839135597881745e-06, 0.0]
  arclength: 3.3447232968937675
  newton_iterations: 6
- parameter: 6.966172050803704
  frequency_hz: 6.9661720508
  initial_state: [0.9926226649949762, -0.8485171152203052, 15.897213686754613, 44.177857441922505]
  metrics:
    stroke_amplitude_deg: 60.11491817324906
    mean_lift_N: 0.01377713257772368
    mean_lift_gf: 1.4048765457851233
    mean_drag_N: 0.009363467629082713
    lift_to_drag: 1.4713707702616738
    lift_coefficient: 1.490453719815266
    aero_power_W: 0.030042806976239317
    damping_power_W: 0.0006430096929546185
    input_power_W: 0.030684397497280726
    rotation_amplitude_deg: 66.25068077510046
    alpha_midstroke_deg: 25.058746164476442
    flip_phase_deg: -10.56533448183405
    flip_duration: 0.18625
    floquet_multipliers:
    - [-0.20399466583511516, 0.20525950298303433]
    - [-0.20399466583511516, -0.20525950298303433]
    - [0.0001303845346823128, 0.0]
    - [4.235641690518662e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.625060385609539e-05}
  stable: true
  collocation_multipliers:
  - [-0.20399466583511516, 0.20525950298303433]
  - [-0.20399466583511516, -0.20525950298303433]
  - [0.0001303845346823128, 0.0]
  - [4.235641690518662e-06, 0.0]
  arclength: 3.380767327026224
  newton_iterations: 5
- parameter: 6.981176448692637
  frequency_hz: 6.98117644869
  initial_state: [0.9956539243238317, -0.858323220285258, 16.15848617906669, 43.78730555377664]
  metrics:
    stroke_amplitude_deg: 60.374282706858125
    mean_lift_N: 0.01392845021392459
    mean_lift_gf: 1.4203066504794797
    mean_drag_N: 0.009439291855934461
    lift_to_drag: 1.4755821121441228
    lift_coefficient: 1.4874903928391066
    aero_power_W: 0.030494676932397984
    damping_power_W: 0.0006512523648854417
    input_power_W: 0.031145394931662986
    rotation_amplitude_deg: 66.27418088966607
    alpha_midstroke_deg: 25.054261796065674
    flip_phase_deg: -10.682654007648924
    flip_duration: 0.1845
    floquet_multipliers:
    - [-0.1648025936101256, 0.3188268044824697]
    - [-0.1648025936101256, -0.3188268044824697]
    - [8.408705756943005e-05, 0.0]
    - [4.069769822825631e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.7157130985544018e-05}
  stable: true
  collocation_multipliers:
  - [-0.1648025936101256, 0.3188268044824697]
  - [-0.1648025936101256, -0.3188268044824697]
  - [8.408705756943005e-05, 0.0]
  - [4.069769822825631e-06, 0.0]
  arclength: 3.4276245661984173
  newton_iterations: 6
- parameter: 6.988594322202919
  frequency_hz: 6.9885943222
  initial_state: [0.9972658951393645, -0.863389679295136, 16.291261072311336, 43.62315584765429]
  metrics:
    stroke_amplitude_deg: 60.509949821582744
    mean_lift_N: 0.01400505623511992
    mean_lift_gf: 1.4281182906619405
    mean_drag_N: 0.009477326700648686
    lift_to_drag: 1.4777433212428277
    lift_coefficient: 1.485813091186135
    aero_power_W: 0.03072254260273915
    damping_power_W: 0.0006556176537835482
    input_power_W: 0.0313780559281536
    rotation_amplitude_deg: 66.27963006671354
    alpha_midstroke_deg: 25.04570067068947
    flip_phase_deg: -10.74036001567514
    flip_duration: 0.1835
    floquet_multipliers:
    - [-0.17095882812897115, 0.28114243257117894]
    - [-0.17095882812897115, -0.28114243257117894]
    - [5.1450943138237786e-05, 0.0]
    - [7.674418716421556e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.3248831392956057e-06}
  stable: true
  collocation_multipliers:
  - [-0.17095882812897115, 0.28114243257117894]
  - [-0.17095882812897115, -0.28114243257117894]
  - [5.1450943138237786e-05, 0.0]
  - [7.674418716421556e-06, 0.0]
  arclength: 3.451053185784514
  newton_iterations: 5
- parameter: 6.99828208853953
  frequency_hz: 6.99828208854
  initial_state: [0.9993543415307939, -0.8698291425949974, 16.46384051639923, 43.42203850679823]
  metrics:
    stroke_amplitude_deg: 60.686156141275134
    mean_lift_N: 0.014105216178632751
    mean_lift_gf: 1.4383317624910394
    mean_drag_N: 0.009525958936296812
    lift_to_drag: 1.480713519023011
    lift_coefficient: 1.4836455869428118
    aero_power_W: 0.03101935822913289
    damping_power_W: 0.0006612540551655392
    input_power_W: 0.03168101723972593
    rotation_amplitude_deg: 66.29366860916585
    alpha_midstroke_deg: 25.013527151013637
    flip_phase_deg: -10.81171845203771
    flip_duration: 0.18200000000000002
    floquet_multipliers:
    - [-0.2030630159965304, 0.24783696395884613]
    - [-0.2030630159965304, -0.24783696395884613]
    - [9.713874355794608e-06, 1.7612590546199896e-05]
    - [9.713874355794608e-06, -1.7612590546199896e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2782273512204029e-05}
  stable: true
  collocation_multipliers:
  - [-0.2030630159965304, 0.24783696395884613]
  - [-0.2030630159965304, -0.24783696395884613]
  - [9.713874355794608e-06, 1.7612590546199896e-05]
  - [9.713874355794608e-06, -1.7612590546199896e-05]
  arclength: 3.48151039124644
  newton_iterations: 4
- parameter: 7.011151193872846
  frequency_hz: 7.01115119387
  initial_state: [1.0022057060406726, -0.8784483619565582, 16.699421985064443, 43.17574639017495]
  metrics:
    stroke_amplitude_deg: 60.92693727799295
    mean_lift_N: 0.014241054964638646
    mean_lift_gf: 1.4521834637351845
    mean_drag_N: 0.00959260762439159
    lift_to_drag: 1.48458641510857
    lift_coefficient: 1.480666920691533
    aero_power_W: 0.03142520382354794
    damping_power_W: 0.0006690299863423207
    input_power_W: 0.03209427617655597
    rotation_amplitude_deg: 66.3073865709974
    alpha_midstroke_deg: 24.996801255544714
    flip_phase_deg: -10.902889499528257
    flip_duration: 0.18
    floquet_multipliers:
    - [-0.1955508824554798, 0.2420530079722078]
    - [-0.1955508824554798, -0.2420530079722078]
    - [1.8261999179176145e-06, 2.0126099003555903e-05]
    - [1.8261999179176145e-06, -2.0126099003555903e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3200692073103045e-06}
  stable: true
  collocation_multipliers:
  - [-0.1955508824554798, 0.2420530079722078]
  - [-0.1955508824554798, -0.2420530079722078]
  - [1.8261999179176145e-06, 2.0126099003555903e-05]
  - [1.8261999179176145e-06, -2.0126099003555903e-05]
  arclength: 3.5211047583469433
  newton_iterations: 5
- parameter: 7.027597990065533
  frequency_hz: 7.02759799007
  initial_state: [1.006112709531223, -0.889527498007205, 17.00185896397165, 42.94513457301079]
  metrics:
    stroke_amplitude_deg: 61.249145705666244
    mean_lift_N: 0.014417293081252136
    mean_lift_gf: 1.4701547502207315
    mean_drag_N: 0.009675924010936188
    lift_to_drag: 1.4900171875013724
    lift_coefficient: 1.4763264719119131
    aero_power_W: 0.03194398349938314
    damping_power_W: 0.0006794192717263768
    input_power_W: 0.032623194834389496
    rotation_amplitude_deg: 66.3340904990601
    alpha_midstroke_deg: 25.009913008711294
    flip_phase_deg: -11.013463241025022
    flip_duration: 0.17750000000000002
    floquet_multipliers:
    - [-0.19148512432840298, 0.263134551280296]
    - [-0.19148512432840298, -0.263134551280296]
    - [-1.738499523009357e-05, 6.83931126888192e-06]
    - [-1.738499523009357e-05, -6.83931126888192e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.373891983214497e-06}
  stable: true
  collocation_multipliers:
  - [-0.19148512432840298, 0.263134551280296]
  - [-0.19148512432840298, -0.263134551280296]
  - [-1.738499523009357e-05, 6.83931126888192e-06]
  - [-1.738499523009357e-05, -6.83931126888192e-06]
  arclength: 3.572577435577598
  newton_iterations: 6
- parameter: 7.044644367832124
  frequency_hz: 7.04464436783
  initial_state: [1.0101227479374635, -0.9004288858590556, 17.317991641959555, 42.717425306872315]
  metrics:
    stroke_amplitude_deg: 61.58266527308249
    mean_lift_N: 0.01460199790341405
    mean_lift_gf: 1.4889894003981023
    mean_drag_N: 0.009762616266461906
    lift_to_drag: 1.4957054036403292
    lift_coefficient: 1.4719387663534036
    aero_power_W: 0.032490679167442804
    damping_power_W: 0.0006899732722871343
    input_power_W: 0.03318030588306616
    rotation_amplitude_deg: 66.35694024304466
    alpha_midstroke_deg: 24.991272805597365
    flip_phase_deg: -11.116403719947886
    flip_duration: 0.17475000000000002
    floquet_multipliers:
    - [-0.1327444792660588, 0.34968971510135943]
    - [-0.1327444792660588, -0.34968971510135943]
    - [0.00013711291981648676, 0.0]
    - [1.821935012189449e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0444649455545724e-05}
  stable: true
  collocation_multipliers:
  - [-0.1327444792660588, 0.34968971510135943]
  - [-0.1327444792660588, -0.34968971510135943]
  - [0.00013711291981648676, 0.0]
  - [1.821935012189449e-06, 0.0]
  arclength: 3.6240501128082525
  newton_iterations: 6
- parameter: 7.061267253705887
  frequency_hz: 7.06126725371
  initial_state: [1.014248821385837, -0.9105511745309998, 17.62543839424524, 42.56851332010651]
  metrics:
    stroke_amplitude_deg: 61.918918996406305
    mean_lift_N: 0.014784404588554536
    mean_lift_gf: 1.5075897058174337
    mean_drag_N: 0.009846087236462825
    lift_to_drag: 1.5015512490894591
    lift_coefficient: 1.4672508875661734
    aero_power_W: 0.03302411308851766
    damping_power_W: 0.0007003189811779355
    input_power_W: 0.03372505954258827
    rotation_amplitude_deg: 66.37582234733081
    alpha_midstroke_deg: 24.95275644862681
    flip_phase_deg: -11.204236226438596
    flip_duration: 0.17275
    floquet_multipliers:
    - [-0.19086823455668517, 0.26296234567666354]
    - [-0.19086823455668517, -0.26296234567666354]
    - [-9.192273110758079e-06, 1.4998543704991192e-05]
    - [-9.192273110758079e-06, -1.4998543704991192e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8605538468525616e-05}
  stable: true
  collocation_multipliers:
  - [-0.19086823455668517, 0.26296234567666354]
  - [-0.19086823455668517, -0.26296234567666354]
  - [-9.192273110758079e-06, 1.4998543704991192e-05]
  - [-9.192273110758079e-06, -1.4998543704991192e-05]
  arclength: 3.675522790038907
  newton_iterations: 6
- parameter: 7.078647130033522
  frequency_hz: 7.07864713003
  initial_state: [1.0184255456885531, -0.9194476098156743, 17.944281160448188, 42.39796572476582]
  metrics:
    stroke_amplitude_deg: 62.26253717018275
    mean_lift_N: 0.014976816577659119
    mean_lift_gf: 1.5272102683035613
    mean_drag_N: 0.009936194890419168
    lift_to_drag: 1.5072989955239604
    lift_coefficient: 1.4627763411438803
    aero_power_W: 0.03359400696645985
    damping_power_W: 0.0007104890647336584
    input_power_W: 0.03430407119647412
    rotation_amplitude_deg: 66.40092164959258
    alpha_midstroke_deg: 24.9823384499414
    flip_phase_deg: -11.272810232135573
    flip_duration: 0.17075
    floquet_multipliers:
    - [-0.1231179925828096, 0.35644283739828087]
    - [-0.1231179925828096, -0.35644283739828087]
    - [0.0015296744065892627, 0.0]
    - [1.3862654755505803e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2384381928236924e-05}
  stable: true
  collocation_multipliers:
  - [-0.1231179925828096, 0.35644283739828087]
  - [-0.1231179925828096, -0.35644283739828087]
  - [0.0015296744065892627, 0.0]
  - [1.3862654755505803e-07, 0.0]
  arclength: 3.7269954672695618
  newton_iterations: 6
- parameter: 7.098727469897283
  frequency_hz: 7.0987274699
  initial_state: [1.0219388270819154, -0.9211326510761624, 18.261145758785513, 41.90335912844887]
  metrics:
    stroke_amplitude_deg: 62.570602687190785
    mean_lift_N: 0.01518915155207268
    mean_lift_gf: 1.5488624099027375
    mean_drag_N: 0.01004615639720912
    lift_to_drag: 1.511936600578139
    lift_coefficient: 1.4606440823455102
    aero_power_W: 0.03424010790717915
    damping_power_W: 0.0007166559002166255
    input_power_W: 0.03495738932271151
    rotation_amplitude_deg: 66.41368291675394
    alpha_midstroke_deg: 24.97523277153202
    flip_phase_deg: -11.266750201423584
    flip_duration: 0.17125
    floquet_multipliers:
    - [-0.2250960362690677, 0.20697074687229633]
    - [-0.2250960362690677, -0.20697074687229633]
    - [0.008580362448612005, 0.0]
    - [3.517772324125568e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.789365075173992e-05}
  stable: true
  collocation_multipliers:
  - [-0.2250960362690677, 0.20697074687229633]
  - [-0.2250960362690677, -0.20697074687229633]
  - [0.008580362448612005, 0.0]
  - [3.517772324125568e-08, 0.0]
  arclength: 3.7784681445002164
  newton_iterations: 6
- parameter: 7.106974279039311
  frequency_hz: 7.10697427904
  initial_state: [1.0224139971321116, -0.9180646543857929, 18.370328440611633, 41.35757241055039]
  metrics:
    stroke_amplitude_deg: 62.63967209316492
    mean_lift_N: 0.015270170495905374
    mean_lift_gf: 1.557124042961192
    mean_drag_N: 0.010097711498225949
    lift_to_drag: 1.5122407189577725
    lift_coefficient: 1.4618002057898645
    aero_power_W: 0.034512283440087534
    damping_power_W: 0.0007163677396885794
    input_power_W: 0.03522936347161542
    rotation_amplitude_deg: 66.41455634511095
    alpha_midstroke_deg: 24.940313156611317
    flip_phase_deg: -11.24409730904299
    flip_duration: 0.17275
    floquet_multipliers:
    - [-0.20343468343176607, 0.08812332469169132]
    - [-0.20343468343176607, -0.08812332469169132]
    - [0.0042929659373543505, 0.0]
    - [1.3023139475723006e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0218697390910708e-05}
  stable: true
  collocation_multipliers:
  - [-0.20343468343176607, 0.08812332469169132]
  - [-0.20343468343176607, -0.08812332469169132]
  - [0.0042929659373543505, 0.0]
  - [1.3023139475723006e-07, 0.0]
  arclength: 3.8042044831155435
  newton_iterations: 6
- parameter: 7.114226688991335
  frequency_hz: 7.11422668899
  initial_state: [1.0228378090918036, -0.916734327508854, 18.474139252116295, 40.81319953489852]
  metrics:
    stroke_amplitude_deg: 62.70494066153448
    mean_lift_N: 0.015341990601777012
    mean_lift_gf: 1.5644476555987021
    mean_drag_N: 0.01014294823525391
    lift_to_drag: 1.5125770383459867
    lift_coefficient: 1.4626329809026466
    aero_power_W: 0.03475844819717813
    damping_power_W: 0.000716794496263733
    input_power_W: 0.03547545829026884
    rotation_amplitude_deg: 66.42276356838741
    alpha_midstroke_deg: 24.971145727370576
    flip_phase_deg: -11.24827391114952
    flip_duration: 0.17400000000000002
    floquet_multipliers:
    - [-0.19305682381140696, 0.15787852058556598]
    - [-0.19305682381140696, -0.15787852058556598]
    - [0.0001944745474055001, 0.0]
    - [2.23473352477119e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.077351424435e-06}
  stable: true
  collocation_multipliers:
  - [-0.19305682381140696, 0.15787852058556598]
  - [-0.19305682381140696, -0.15787852058556598]
  - [0.0001944745474055001, 0.0]
  - [2.23473352477119e-06, 0.0]
  arclength: 3.8299408217308706
  newton_iterations: 6
- parameter: 7.1211792957731515
  frequency_hz: 7.12117929577
  initial_state: [1.0234100929876324, -0.916999141361882, 18.58516096558604, 40.30836579459657]
  metrics:
    stroke_amplitude_deg: 62.78136896784742
    mean_lift_N: 0.015413407495504926
    mean_lift_gf: 1.5717301520401896
    mean_drag_N: 0.010185965114855198
    lift_to_drag: 1.5132004990892844
    lift_coefficient: 1.4630050583161818
    aero_power_W: 0.0350030424332957
    damping_power_W: 0.0007181182051146425
    input_power_W: 0.03572104422960802
    rotation_amplitude_deg: 66.42759114048634
    alpha_midstroke_deg: 24.945042274148662
    flip_phase_deg: -11.270552360945075
    flip_duration: 0.175
    floquet_multipliers:
    - [-0.17843658020492165, 0.16721134564279097]
    - [-0.17843658020492165, -0.16721134564279097]
    - [-5.618407188394618e-06, 2.0270128688753434e-05]
    - [-5.618407188394618e-06, -2.0270128688753434e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.258829769273518e-06}
  stable: true
  collocation_multipliers:
  - [-0.17843658020492165, 0.16721134564279097]
  - [-0.17843658020492165, -0.16721134564279097]
  - [-5.618407188394618e-06, 2.0270128688753434e-05]
  - [-5.618407188394618e-06, -2.0270128688753434e-05]
  arclength: 3.8556771603461977
  newton_iterations: 5
- parameter: 7.130146769391778
  frequency_hz: 7.13014676939
  initial_state: [1.024350899104981, -0.9188123875382153, 18.738162485193392, 39.696317601841315]
  metrics:
    stroke_amplitude_deg: 62.89497511047365
    mean_lift_N: 0.015507886848284008
    mean_lift_gf: 1.5813643648222386
    mean_drag_N: 0.010240891995211252
    lift_to_drag: 1.514310165123864
    lift_coefficient: 1.462973152467412
    aero_power_W: 0.03532408198849703
    damping_power_W: 0.000720754685636628
    input_power_W: 0.036044455642977605
    rotation_amplitude_deg: 66.43384016307307
    alpha_midstroke_deg: 24.960480866999667
    flip_phase_deg: -11.315433530277957
    flip_duration: 0.17575000000000002
    floquet_multipliers:
    - [-0.1602865644217265, 0.21460268597061632]
    - [-0.1602865644217265, -0.21460268597061632]
    - [0.0006112901686938232, 0.0]
    - [5.889758035356112e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.057114469489822e-05}
  stable: true
  collocation_multipliers:
  - [-0.1602865644217265, 0.21460268597061632]
  - [-0.1602865644217265, -0.21460268597061632]
  - [0.0006112901686938232, 0.0]
  - [5.889758035356112e-07, 0.0]
  arclength: 3.8891344005461232
  newton_iterations: 6
- parameter: 7.139240886417468
  frequency_hz: 7.13924088642
  initial_state: [1.025493153371152, -0.9217730989114985, 18.897044413852147, 39.13777029308372]
  metrics:
    stroke_amplitude_deg: 63.02173234675719
    mean_lift_N: 0.015604608714037701
    mean_lift_gf: 1.5912272502880904
    mean_drag_N: 0.01029356019275202
    lift_to_drag: 1.51595836832288
    lift_coefficient: 1.462448929313076
    aero_power_W: 0.03564476614423562
    damping_power_W: 0.000724062001972354
    input_power_W: 0.03636969375877398
    rotation_amplitude_deg: 66.44259896890998
    alpha_midstroke_deg: 24.958267615526047
    flip_phase_deg: -11.371890094351508
    flip_duration: 0.17600000000000002
    floquet_multipliers:
    - [-0.1426274229218233, 0.2563078383400733]
    - [-0.1426274229218233, -0.2563078383400733]
    - [0.0012547464825560426, 0.0]
    - [2.3231468336824552e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.380038093672623e-05}
  stable: true
  collocation_multipliers:
  - [-0.1426274229218233, 0.2563078383400733]
  - [-0.1426274229218233, -0.2563078383400733]
  - [0.0012547464825560426, 0.0]
  - [2.3231468336824552e-07, 0.0]
  arclength: 3.922591640746049
  newton_iterations: 6
- parameter: 7.148451186662772
  frequency_hz: 7.14845118666
  initial_state: [1.026794112694674, -0.9256425884453384, 19.065754493012918, 38.619775288841694]
  metrics:
    stroke_amplitude_deg: 63.16114680310852
    mean_lift_N: 0.01570506131453441
    mean_lift_gf: 1.6014705648243193
    mean_drag_N: 0.01034690360878518
    lift_to_drag: 1.5178513213556775
    lift_coefficient: 1.461599150657575
    aero_power_W: 0.03597648328656296
    damping_power_W: 0.0007280549871452582
    input_power_W: 0.0367063746574952
    rotation_amplitude_deg: 66.45435304500624
    alpha_midstroke_deg: 24.95105263837755
    flip_phase_deg: -11.435418602512714
    flip_duration: 0.17600000000000002
    floquet_multipliers:
    - [-0.15478304663271483, 0.23123218224463943]
    - [-0.15478304663271483, -0.23123218224463943]
    - [0.0006552871509760031, 0.0]
    - [4.818451603764205e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.00290155079767e-05}
  stable: true
  collocation_multipliers:
  - [-0.15478304663271483, 0.23123218224463943]
  - [-0.15478304663271483, -0.23123218224463943]
  - [0.0006552871509760031, 0.0]
  - [4.818451603764205e-07, 0.0]
  arclength: 3.9560488809459744
  newton_iterations: 5
- parameter: 7.160228858466665
  frequency_hz: 7.16022885847
  initial_state: [1.0286395937688655, -0.9315234197658888, 19.290036816566637, 38.0117615696347]
  metrics:
    stroke_amplitude_deg: 63.35280246101167
    mean_lift_N: 0.015836605660443204
    mean_lift_gf: 1.6148843550491965
    mean_drag_N: 0.010415279455475593
    lift_to_drag: 1.520516634060882
    lift_coefficient: 1.4601222015025175
    aero_power_W: 0.03640925297016891
    damping_power_W: 0.0007339399481868629
    input_power_W: 0.03714550446672281
    rotation_amplitude_deg: 66.46963020879163
    alpha_midstroke_deg: 24.91930621478093
    flip_phase_deg: -11.523134407725848
    flip_duration: 0.17550000000000002
    floquet_multipliers:
    - [-0.17340452663447753, 0.19887871850182223]
    - [-0.17340452663447753, -0.19887871850182223]
    - [0.00020710086378562998, 0.0]
    - [1.5276543238652437e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.222955914114413e-05}
  stable: true
  collocation_multipliers:
  - [-0.17340452663447753, 0.19887871850182223]
  - [-0.17340452663447753, -0.19887871850182223]
  - [0.00020710086378562998, 0.0]
  - [1.5276543238652437e-06, 0.0]
  arclength: 3.9995432932058774
  newton_iterations: 6
- parameter: 7.172781276506943
  frequency_hz: 7.17278127651
  initial_state: [1.0307710390084397, -0.9385486675756869, 19.537829145173742, 37.42830155739754]
  metrics:
    stroke_amplitude_deg: 63.569702831666454
    mean_lift_N: 0.015980078984278157
    mean_lift_gf: 1.62951456249363
    mean_drag_N: 0.010488376162011169
    lift_to_drag: 1.523598957306461
    lift_coefficient: 1.4581961743363367
    aero_power_W: 0.036879971946486435
    damping_power_W: 0.0007408362573371269
    input_power_W: 0.03762369141890644
    rotation_amplitude_deg: 66.48115873520959
    alpha_midstroke_deg: 24.935130990376592
    flip_phase_deg: -11.619095713803476
    flip_duration: 0.17475000000000002
    floquet_multipliers:
    - [-0.17133483690112106, 0.19447535809545333]
    - [-0.17133483690112106, -0.19447535809545333]
    - [6.190446873847797e-05, 0.0]
    - [5.201459224158655e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.663296646716035e-05}
  stable: true
  collocation_multipliers:
  - [-0.17133483690112106, 0.19447535809545333]
  - [-0.17133483690112106, -0.19447535809545333]
  - [6.190446873847797e-05, 0.0]
  - [5.201459224158655e-06, 0.0]
  arclength: 4.043037705465781
  newton_iterations: 5
- parameter: 7.18954462097253
  frequency_hz: 7.18954462097
  initial_state: [1.0337834200047389, -0.9485691275550625, 19.87830329811963, 36.73608565225982]
  metrics:
    stroke_amplitude_deg: 63.87267118078156
    mean_lift_N: 0.016175962589607504
    mean_lift_gf: 1.6494891313147204
    mean_drag_N: 0.010586019591557678
    lift_to_drag: 1.5280495609990925
    lift_coefficient: 1.4552907880976946
    aero_power_W: 0.037520627754108374
    damping_power_W: 0.0007507201202463271
    input_power_W: 0.03827445235721446
    rotation_amplitude_deg: 66.50418172749472
    alpha_midstroke_deg: 24.922625592162554
    flip_phase_deg: -11.745346186572077
    flip_duration: 0.17300000000000001
    floquet_multipliers:
    - [-0.13393465340532387, 0.3005205828331086]
    - [-0.13393465340532387, -0.3005205828331086]
    - [0.00017103637127802385, 0.0]
    - [1.1161336049156974e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.111109809710486e-05}
  stable: true
  collocation_multipliers:
  - [-0.13393465340532387, 0.3005205828331086]
  - [-0.13393465340532387, -0.3005205828331086]
  - [0.00017103637127802385, 0.0]
  - [1.1161336049156974e-06, 0.0]
  arclength: 4.0995804414036545
  newton_iterations: 6
- parameter: 7.197600862491894
  frequency_hz: 7.19760086249
  initial_state: [1.0352568122480097, -0.9535958992279818, 20.052483621328488, 36.411583820797915]
  metrics:
    stroke_amplitude_deg: 64.0245535674474
    mean_lift_N: 0.01627406709108499
    mean_lift_gf: 1.6594930063869915
    mean_drag_N: 0.01063708550355236
    lift_to_drag: 1.5299366622229467
    lift_coefficient: 1.453918412233697
    aero_power_W: 0.03785057367135498
    damping_power_W: 0.0007559938406803954
    input_power_W: 0.03860613180917127
    rotation_amplitude_deg: 66.51656252618824
    alpha_midstroke_deg: 24.934248037679335
    flip_phase_deg: -11.80431329629327
    flip_duration: 0.17225
    floquet_multipliers:
    - [-0.1846484864186147, 0.1444565131458459]
    - [-0.1846484864186147, -0.1444565131458459]
    - [-1.9224499812047965e-05, 1.9607199701468407e-06]
    - [-1.9224499812047965e-05, -1.9607199701468407e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.128584615157682e-05}
  stable: true
  collocation_multipliers:
  - [-0.1846484864186147, 0.1444565131458459]
  - [-0.1846484864186147, -0.1444565131458459]
  - [-1.9224499812047965e-05, 1.9607199701468407e-06]
  - [-1.9224499812047965e-05, -1.9607199701468407e-06]
  arclength: 4.127851809372592
  newton_iterations: 5
- parameter: 7.202912510040229
  frequency_hz: 7.20291251004
  initial_state: [1.0362513998746472, -0.9567978608198284, 20.159248245253153, 36.22727719475002]
  metrics:
    stroke_amplitude_deg: 64.1223507908901
    mean_lift_N: 0.016336191819274728
    mean_lift_gf: 1.6658279656431838
    mean_drag_N: 0.01066601671473353
    lift_to_drag: 1.531611308719279
    lift_coefficient: 1.4528749798054914
    aero_power_W: 0.0380488279416989
    damping_power_W: 0.0007590466810546821
    input_power_W: 0.038809566499932294
    rotation_amplitude_deg: 66.51828274375558
    alpha_midstroke_deg: 24.88859753596535
    flip_phase_deg: -11.841982407459767
    flip_duration: 0.1715
    floquet_multipliers:
    - [-0.10917865577008536, 0.3311281053571374]
    - [-0.10917865577008536, -0.3311281053571374]
    - [0.00018987845062977304, 0.0]
    - [8.623213451498727e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.3594333338269405e-05}
  stable: true
  collocation_multipliers:
  - [-0.10917865577008536, 0.3311281053571374]
  - [-0.10917865577008536, -0.3311281053571374]
  - [0.00018987845062977304, 0.0]
  - [8.623213451498727e-07, 0.0]
  arclength: 4.146228198552401
  newton_iterations: 5
- parameter: 7.2094330518537415
  frequency_hz: 7.20943305185
  initial_state: [1.037457664413027, -0.9610712131625463, 20.31298503140495, 35.95577793633408]
  metrics:
    stroke_amplitude_deg: 64.2519674257927
    mean_lift_N: 0.01642032425798803
    mean_lift_gf: 1.6744070868225163
    mean_drag_N: 0.010713219800165468
    lift_to_drag: 1.5327160801586852
    lift_coefficient: 1.4518415213893505
    aero_power_W: 0.03834482525163865
    damping_power_W: 0.0007639840211021969
    input_power_W: 0.03910206965758255
    rotation_amplitude_deg: 66.5329315673936
    alpha_midstroke_deg: 24.925955903900547
    flip_phase_deg: -11.888700450826576
    flip_duration: 0.17075
    floquet_multipliers:
    - [-0.18208064138462343, 0.16472776210850454]
    - [-0.18208064138462343, -0.16472776210850454]
    - [-7.878371211635293e-06, 1.6059521075422926e-05]
    - [-7.878371211635293e-06, -1.6059521075422926e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.000172359550717445}
  stable: true
  collocation_multipliers:
  - [-0.18208064138462343, 0.16472776210850454]
  - [-0.18208064138462343, -0.16472776210850454]
  - [-7.878371211635293e-06, 1.6059521075422926e-05]
  - [-7.878371211635293e-06, -1.6059521075422926e-05]
  arclength: 4.170117504486153
  newton_iterations: 4
- parameter: 7.217127902507621
  frequency_hz: 7.21712790251
  initial_state: [1.039241260553369, -0.9662364697287353, 20.453554376924703, 35.80717211925788]
  metrics:
    stroke_amplitude_deg: 64.40485607284451
    mean_lift_N: 0.01650706030281498
    mean_lift_gf: 1.6832517019384783
    mean_drag_N: 0.010744228116346434
    lift_to_drag: 1.5363653976874228
    lift_coefficient: 1.4494935160290074
    aero_power_W: 0.03859044917762784
    damping_power_W: 0.0007682779177414868
    input_power_W: 0.03936413474656361
    rotation_amplitude_deg: 66.54022824557383
    alpha_midstroke_deg: 24.907846095860922
    flip_phase_deg: -11.94669932374222
    flip_duration: 0.1695
    floquet_multipliers:
    - [0.013863489229955239, 0.3602024155178639]
    - [0.013863489229955239, -0.3602024155178639]
    - [0.00026150748718685023, 0.0]
    - [5.64831012869279e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013737508087244187}
  stable: true
  collocation_multipliers:
  - [0.013863489229955239, 0.3602024155178639]
  - [0.013863489229955239, -0.3602024155178639]
  - [0.00026150748718685023, 0.0]
  - [5.64831012869279e-07, 0.0]
  arclength: 4.20117360220003
  newton_iterations: 7
- parameter: 7.222790648507716
  frequency_hz: 7.22279064851
  initial_state: [1.0402497850911796, -0.9698524150027324, 20.591773458460384, 35.57082899858835]
  metrics:
    stroke_amplitude_deg: 64.51779512689015
    mean_lift_N: 0.016581807597723663
    mean_lift_gf: 1.690873804787941
    mean_drag_N: 0.010787060263373519
    lift_to_drag: 1.5371943043672132
    lift_coefficient: 1.4486896401224814
    aero_power_W: 0.03885857019128919
    damping_power_W: 0.0007726149531147797
    input_power_W: 0.0396282096995574
    rotation_amplitude_deg: 66.54991307590218
    alpha_midstroke_deg: 24.90620245272561
    flip_phase_deg: -11.98397509644448
    flip_duration: 0.169
    floquet_multipliers:
    - [0.01905725497814164, 0.3576483808918362]
    - [0.01905725497814164, -0.3576483808918362]
    - [0.0001544046034637385, 0.0]
    - [9.300019021856762e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.508400881905606e-05}
  stable: true
  collocation_multipliers:
  - [0.01905725497814164, 0.3576483808918362]
  - [0.01905725497814164, -0.3576483808918362]
  - [0.0001544046034637385, 0.0]
  - [9.300019021856762e-07, 0.0]
  arclength: 4.2198072608283566
  newton_iterations: 5
- parameter: 7.228941417161924
  frequency_hz: 7.22894141716
  initial_state: [1.0416861516070677, -0.9739972812093955, 20.712782500668666, 35.45693828904668]
  metrics:
    stroke_amplitude_deg: 64.64462200264686
    mean_lift_N: 0.01665454247128919
    mean_lift_gf: 1.6982906977703078
    mean_drag_N: 0.010816008450889395
    lift_to_drag: 1.5398048685806727
    lift_coefficient: 1.4468751786353278
    aero_power_W: 0.039075010032558054
    damping_power_W: 0.0007764391476747011
    input_power_W: 0.03985457515351602
    rotation_amplitude_deg: 66.55612489502407
    alpha_midstroke_deg: 24.925880549218075
    flip_phase_deg: -12.026870233990003
    flip_duration: 0.16775000000000004
    floquet_multipliers:
    - [-0.17110308138335134, 0.1961396994893302]
    - [-0.17110308138335134, -0.1961396994893302]
    - [0.00025049739437689456, 0.0]
    - [1.0653749552224348e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.843449017400646e-05}
  stable: true
  collocation_multipliers:
  - [-0.17110308138335134, 0.1961396994893302]
  - [-0.17110308138335134, -0.1961396994893302]
  - [0.00025049739437689456, 0.0]
  - [1.0653749552224348e-06, 0.0]
  arclength: 4.244031017045181
  newton_iterations: 5
- parameter: 7.240216086910982
  frequency_hz: 7.24021608691
  initial_state: [1.0439758140669155, -0.9813862086799937, 20.976017972655022, 35.10814337508672]
  metrics:
    stroke_amplitude_deg: 64.878733530484
    mean_lift_N: 0.016801161537945936
    mean_lift_gf: 1.7132416817104654
    mean_drag_N: 0.010892148983453483
    lift_to_drag: 1.542501995103902
    lift_coefficient: 1.4445883071108558
    aero_power_W: 0.03957575575822142
    damping_power_W: 0.000784871466867779
    input_power_W: 0.040354486447348986
    rotation_amplitude_deg: 66.57567529644315
    alpha_midstroke_deg: 24.92590529632749
    flip_phase_deg: -12.098467155801918
    flip_duration: 0.1665
    floquet_multipliers:
    - [-0.1621727969024101, 0.21023673456495198]
    - [-0.1621727969024101, -0.21023673456495198]
    - [0.00018074427989755976, 0.0]
    - [1.3498264275488888e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001521708806336831}
  stable: true
  collocation_multipliers:
  - [-0.1621727969024101, 0.21023673456495198]
  - [-0.1621727969024101, -0.21023673456495198]
  - [0.00018074427989755976, 0.0]
  - [1.3498264275488888e-06, 0.0]
  arclength: 4.275521900127052
  newton_iterations: 9
- parameter: 7.245101006176076
  frequency_hz: 7.24510100618
  initial_state: [1.0450585887749266, -0.984234295579584, 21.065543311112865, 35.04098477971764]
  metrics:
    stroke_amplitude_deg: 64.9735936755153
    mean_lift_N: 0.016857054116799466
    mean_lift_gf: 1.7189411385946747
    mean_drag_N: 0.010911984414037422
    lift_to_drag: 1.5448202157541733
    lift_coefficient: 1.4432168372549075
    aero_power_W: 0.03973498669721798
    damping_power_W: 0.0007873791861664698
    input_power_W: 0.04052402300875742
    rotation_amplitude_deg: 66.5786147396319
    alpha_midstroke_deg: 24.912255776105876
    flip_phase_deg: -12.126282005309163
    flip_duration: 0.16599999999999998
    floquet_multipliers:
    - [-0.16921717424861427, 0.11287764025331183]
    - [-0.16921717424861427, -0.11287764025331183]
    - [0.0016839552921807878, 0.0]
    - [2.4894384108120824e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.089242009886582e-05}
  stable: true
  collocation_multipliers:
  - [-0.16921717424861427, 0.11287764025331183]
  - [-0.16921717424861427, -0.11287764025331183]
  - [0.0016839552921807878, 0.0]
  - [2.4894384108120824e-07, 0.0]
  arclength: 4.294416429976176
  newton_iterations: 4
- parameter: 7.254349368152459
  frequency_hz: 7.25434936815
  initial_state: [1.0469455835570138, -0.9898838500499006, 21.27699979533812, 34.79598858190206]
  metrics:
    stroke_amplitude_deg: 65.16419791700467
    mean_lift_N: 0.016976762875912793
    mean_lift_gf: 1.7311480348450075
    mean_drag_N: 0.01097211733703222
    lift_to_drag: 1.547264065306171
    lift_coefficient: 1.4412934438979588
    aero_power_W: 0.04013811527544258
    damping_power_W: 0.0007939085239369807
    input_power_W: 0.04092883564875496
    rotation_amplitude_deg: 66.59142212327583
    alpha_midstroke_deg: 24.91178326944783
    flip_phase_deg: -12.17752833858095
    flip_duration: 0.16475
    floquet_multipliers:
    - [-0.017838951028222486, 0.3668404188251596]
    - [-0.017838951028222486, -0.3668404188251596]
    - [0.0002552330983832003, 0.0]
    - [4.827557890137593e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.789497487683727e-05}
  stable: true
  collocation_multipliers:
  - [-0.017838951028222486, 0.3668404188251596]
  - [-0.017838951028222486, -0.3668404188251596]
  - [0.0002552330983832003, 0.0]
  - [4.827557890137593e-07, 0.0]
  arclength: 4.318979318780036
  newton_iterations: 8
- parameter: 7.258715315158293
  frequency_hz: 7.25871531516
  initial_state: [1.0479797747295554, -0.9925191891239222, 21.369002995568177, 34.74698447603101]
  metrics:
    stroke_amplitude_deg: 65.25768512434553
    mean_lift_N: 0.017031562345429088
    mean_lift_gf: 1.736736025597843
    mean_drag_N: 0.010995715249353059
    lift_to_drag: 1.5489271920197418
    lift_coefficient: 1.4400719925362622
    aero_power_W: 0.04030787860739748
    damping_power_W: 0.0007967654645781712
    input_power_W: 0.04110333531826005
    rotation_amplitude_deg: 66.5970787913839
    alpha_midstroke_deg: 24.915016771204478
    flip_phase_deg: -12.198803562851456
    flip_duration: 0.164
    floquet_multipliers:
    - [-0.13368573522107968, 0.24686432285141757]
    - [-0.13368573522107968, -0.24686432285141757]
    - [0.00011551298673076963, 0.0]
    - [1.7785476020237752e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.184057219365584e-05}
  stable: true
  collocation_multipliers:
  - [-0.13368573522107968, 0.24686432285141757]
  - [-0.13368573522107968, -0.24686432285141757]
  - [0.00011551298673076963, 0.0]
  - [1.7785476020237752e-06, 0.0]
  arclength: 4.333717052062352
  newton_iterations: 5
- parameter: 7.263464666345527
  frequency_hz: 7.26346466635
  initial_state: [1.0491059145058654, -0.9950165537662579, 21.460025942423716, 34.723497964690544]
  metrics:
    stroke_amplitude_deg: 65.35509948265452
    mean_lift_N: 0.017088589618982138
    mean_lift_gf: 1.7425511891402403
    mean_drag_N: 0.011017479039569698
    lift_to_drag: 1.5510435334260961
    lift_coefficient: 1.4387063980393133
    aero_power_W: 0.04047381647277651
    damping_power_W: 0.0007993425927974972
    input_power_W: 0.0412777261246798
    rotation_amplitude_deg: 66.59832955141772
    alpha_midstroke_deg: 24.8958626232344
    flip_phase_deg: -12.217566529407305
    flip_duration: 0.1635
    floquet_multipliers:
    - [-0.16048901965727844, 0.17518190883795268]
    - [-0.16048901965727844, -0.17518190883795268]
    - [0.001001627039076588, 0.0]
    - [2.788715605984999e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011064221638570191}
  stable: true
  collocation_multipliers:
  - [-0.16048901965727844, 0.17518190883795268]
  - [-0.16048901965727844, -0.17518190883795268]
  - [0.001001627039076588, 0.0]
  - [2.788715605984999e-07, 0.0]
  arclength: 4.352876105329362
  newton_iterations: 4
- parameter: 7.267595893604116
  frequency_hz: 7.2675958936
  initial_state: [1.0499223564269018, -0.9969696801403082, 21.546880353247552, 34.646991378411066]
  metrics:
    stroke_amplitude_deg: 65.43528705534113
    mean_lift_N: 0.017140286206371185
    mean_lift_gf: 1.7478227739718646
    mean_drag_N: 0.011041697650264571
    lift_to_drag: 1.5523234514540873
    lift_coefficient: 1.4378880520321298
    aero_power_W: 0.040640793838438154
    damping_power_W: 0.0008017038501651318
    input_power_W: 0.04144771261075093
    rotation_amplitude_deg: 66.60427797260601
    alpha_midstroke_deg: 24.860900899375665
    flip_phase_deg: -12.232626502278238
    flip_duration: 0.16325000000000003
    floquet_multipliers:
    - [-0.13606575763788084, 0.3086570166724791]
    - [-0.13606575763788084, -0.3086570166724791]
    - [-2.442045358484114e-06, 1.1239366128414447e-05]
    - [-2.442045358484114e-06, -1.1239366128414447e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001258192990435007}
  stable: true
  collocation_multipliers:
  - [-0.13606575763788084, 0.3086570166724791]
  - [-0.13606575763788084, -0.3086570166724791]
  - [-2.442045358484114e-06, 1.1239366128414447e-05]
  - [-2.442045358484114e-06, -1.1239366128414447e-05]
  arclength: 4.365329489952919
  newton_iterations: 5
- parameter: 7.272263418010451
  frequency_hz: 7.27226341801
  initial_state: [1.0507522934406988, -0.999302738327581, 21.667628454517708, 34.49540301479642]
  metrics:
    stroke_amplitude_deg: 65.53178723416725
    mean_lift_N: 0.017206303959553384
    mean_lift_gf: 1.7545547112982909
    mean_drag_N: 0.011081759531192382
    lift_to_drag: 1.5526689521751433
    lift_coefficient: 1.4373314669038624
    aero_power_W: 0.04088558397927808
    damping_power_W: 0.0008054049043754315
    input_power_W: 0.041685268252061994
    rotation_amplitude_deg: 66.61338794386312
    alpha_midstroke_deg: 24.86368506536192
    flip_phase_deg: -12.24913041926322
    flip_duration: 0.16275000000000003
    floquet_multipliers:
    - [0.02086169544090898, 0.4109061711317403]
    - [0.02086169544090898, -0.4109061711317403]
    - [0.003163698665532434, 0.0]
    - [2.8445756077407165e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.000137233891765424}
  stable: true
  collocation_multipliers:
  - [0.02086169544090898, 0.4109061711317403]
  - [0.02086169544090898, -0.4109061711317403]
  - [0.003163698665532434, 0.0]
  - [2.8445756077407165e-08, 0.0]
  arclength: 4.3815188899635436
  newton_iterations: 5
- parameter: 7.283581638206267
  frequency_hz: 7.28358163821
  initial_state: [1.052677057936384, -1.001069102986346, 21.86833798528975, 34.371149162085906]
  metrics:
    stroke_amplitude_deg: 65.71715667206861
    mean_lift_N: 0.017339342103074452
    mean_lift_gf: 1.7681208264875827
    mean_drag_N: 0.011141892828697967
    lift_to_drag: 1.5562294817998814
    lift_coefficient: 1.4358123078175418
    aero_power_W: 0.041292304085160436
    damping_power_W: 0.0008090150240939638
    input_power_W: 0.04210522024379327
    rotation_amplitude_deg: 66.62003608850367
    alpha_midstroke_deg: 24.867542418179845
    flip_phase_deg: -12.248227166114559
    flip_duration: 0.16275000000000003
    floquet_multipliers:
    - [-0.089953941842174, 0.07408949699558193]
    - [-0.089953941842174, -0.07408949699558193]
    - [0.012435178617476375, 0.0]
    - [8.671367865697624e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.26520397300192e-05}
  stable: true
  collocation_multipliers:
  - [-0.089953941842174, 0.07408949699558193]
  - [-0.089953941842174, -0.07408949699558193]
  - [0.012435178617476375, 0.0]
  - [8.671367865697624e-08, 0.0]
  arclength: 4.402565109977354
  newton_iterations: 7
- parameter: 7.290246213595939
  frequency_hz: 7.2902462136
  initial_state: [1.0533359969692742, -0.9999483661356202, 21.993600214411394, 34.1701230374995]
  metrics:
    stroke_amplitude_deg: 65.80526138998175
    mean_lift_N: 0.017421154933715113
    mean_lift_gf: 1.7764634134709725
    mean_drag_N: 0.011191417693913741
    lift_to_drag: 1.5566530899109687
    lift_coefficient: 1.4360973644532857
    aero_power_W: 0.041578962388846036
    damping_power_W: 0.0008105313550426543
    input_power_W: 0.042388326835919574
    rotation_amplitude_deg: 66.62569783709607
    alpha_midstroke_deg: 24.85460117960303
    flip_phase_deg: -12.227340949907635
    flip_duration: 0.16325000000000003
    floquet_multipliers:
    - [-0.10879607005333203, 0.33879700317556977]
    - [-0.10879607005333203, -0.33879700317556977]
    - [0.01635457586124411, 0.0]
    - [6.9334238949683185e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.7528993386161614e-05}
  stable: true
  collocation_multipliers:
  - [-0.10879607005333203, 0.33879700317556977]
  - [-0.10879607005333203, -0.33879700317556977]
  - [0.01635457586124411, 0.0]
  - [6.9334238949683185e-09, 0.0]
  arclength: 4.415192841985641
  newton_iterations: 8
- parameter: 7.292660661180047
  frequency_hz: 7.29266066118
  initial_state: [1.0534798751032277, -0.9989934334211893, 22.03657276981421, 34.06826299475289]
  metrics:
    stroke_amplitude_deg: 65.83123365142873
    mean_lift_N: 0.017450379626506626
    mean_lift_gf: 1.7794435027768531
    mean_drag_N: 0.011210696673513806
    lift_to_drag: 1.5565829791590549
    lift_coefficient: 1.4364200279427801
    aero_power_W: 0.041684491203990204
    damping_power_W: 0.0008107832345228282
    input_power_W: 0.04249149930978305
    rotation_amplitude_deg: 66.62635913693616
    alpha_midstroke_deg: 24.854335718909574
    flip_phase_deg: -12.215770869058318
    flip_duration: 0.16375
    floquet_multipliers:
    - [-0.11110083713746578, 0.16387113464368763]
    - [-0.11110083713746578, -0.16387113464368763]
    - [0.005588313709090038, 0.0]
    - [6.440716067788994e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.884432866115277e-05}
  stable: true
  collocation_multipliers:
  - [-0.11110083713746578, 0.16387113464368763]
  - [-0.11110083713746578, -0.16387113464368763]
  - [0.005588313709090038, 0.0]
  - [6.440716067788994e-08, 0.0]
  arclength: 4.422769481190613
  newton_iterations: 4
- parameter: 7.295909966817238
  frequency_hz: 7.29590996682
  initial_state: [1.0536150007914475, -0.9971572002150425, 22.08202546746072, 33.917731904979846]
  metrics:
    stroke_amplitude_deg: 65.85752489619135
    mean_lift_N: 0.017485682262574385
    mean_lift_gf: 1.7830433698127683
    mean_drag_N: 0.01123212258588494
    lift_to_drag: 1.5567567152933408
    lift_coefficient: 1.4368962521874011
    aero_power_W: 0.04180319591834391
    damping_power_W: 0.0008103854851593632
    input_power_W: 0.04261079527467372
    rotation_amplitude_deg: 66.62935431778784
    alpha_midstroke_deg: 24.905240164854636
    flip_phase_deg: -12.198245361920824
    flip_duration: 0.16425
    floquet_multipliers:
    - [-0.021920967893430888, 0.05075755267141545]
    - [-0.021920967893430888, -0.05075755267141545]
    - [0.01778468893931406, 0.0]
    - [2.5409580568086256e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.538551584384819e-05}
  stable: true
  collocation_multipliers:
  - [-0.021920967893430888, 0.05075755267141545]
  - [-0.021920967893430888, -0.05075755267141545]
  - [0.01778468893931406, 0.0]
  - [2.5409580568086256e-07, 0.0]
  arclength: 4.432619112157077
  newton_iterations: 4
- parameter: 7.299752976030168
  frequency_hz: 7.29975297603
  initial_state: [1.053752824660925, -0.9948613998248826, 22.12541860418879, 33.70842898533379]
  metrics:
    stroke_amplitude_deg: 65.88311147914806
    mean_lift_N: 0.017523666947762036
    mean_lift_gf: 1.7869167297458393
    mean_drag_N: 0.011252256480509027
    lift_to_drag: 1.5573469177596726
    lift_coefficient: 1.437384743496349
    aero_power_W: 0.041920672725208434
    damping_power_W: 0.0008093939696457331
    input_power_W: 0.042733678903124406
    rotation_amplitude_deg: 66.62593875284567
    alpha_midstroke_deg: 24.87559193376438
    flip_phase_deg: -12.182305090980808
    flip_duration: 0.16525
    floquet_multipliers:
    - [-0.04100098389847405, 0.02863614938623774]
    - [-0.04100098389847405, -0.02863614938623774]
    - [1.8996037141656415e-05, 7.165874893275915e-05]
    - [1.8996037141656415e-05, -7.165874893275915e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.45283711338616e-05}
  stable: true
  collocation_multipliers:
  - [-0.04100098389847405, 0.02863614938623774]
  - [-0.04100098389847405, -0.02863614938623774]
  - [1.8996037141656415e-05, 7.165874893275915e-05]
  - [1.8996037141656415e-05, -7.165874893275915e-05]
  arclength: 4.44542363241348
  newton_iterations: 5
- parameter: 7.304536066175971
  frequency_hz: 7.30453606618
  initial_state: [1.0539823366125556, -0.9935412047079012, 22.211485178183164, 33.36162537399932]
  metrics:
    stroke_amplitude_deg: 65.93375973125968
    mean_lift_N: 0.017580317871024802
    mean_lift_gf: 1.7926935162389606
    mean_drag_N: 0.01128926531844728
    lift_to_drag: 1.5572596953937823
    lift_coefficient: 1.4379319601499019
    aero_power_W: 0.04213102818775303
    damping_power_W: 0.0008101159121710104
    input_power_W: 0.04294080261871467
    rotation_amplitude_deg: 66.63073552715542
    alpha_midstroke_deg: 24.87887222629771
    flip_phase_deg: -12.180268637022277
    flip_duration: 0.16599999999999998
    floquet_multipliers:
    - [-0.04465440653130684, 0.36781642151608196]
    - [-0.04465440653130684, -0.36781642151608196]
    - [0.0012373618164474517, 0.0]
    - [8.060188921260077e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.952371370464313e-06}
  stable: true
  collocation_multipliers:
  - [-0.04465440653130684, 0.36781642151608196]
  - [-0.04465440653130684, -0.36781642151608196]
  - [0.0012373618164474517, 0.0]
  - [8.060188921260077e-08, 0.0]
  arclength: 4.462069508746803
  newton_iterations: 5
- parameter: 7.313408606358893
  frequency_hz: 7.31340860636
  initial_state: [1.05464808954073, -0.9925382899491895, 22.35077610495171, 32.74978443798797]
  metrics:
    stroke_amplitude_deg: 66.0315558272928
    mean_lift_N: 0.017677330946621182
    mean_lift_gf: 1.8025860968446088
    mean_drag_N: 0.011339853142889971
    lift_to_drag: 1.5588677140589582
    lift_coefficient: 1.4380915234703424
    aero_power_W: 0.04245436365503179
    damping_power_W: 0.0008111003649937953
    input_power_W: 0.04327313247463786
    rotation_amplitude_deg: 66.63511016409358
    alpha_midstroke_deg: 24.893961591804505
    flip_phase_deg: -12.200445254587827
    flip_duration: 0.167
    floquet_multipliers:
    - [-0.13776969875294726, 0.12008814018117242]
    - [-0.13776969875294726, -0.12008814018117242]
    - [0.000535134006355312, 0.0]
    - [7.577323315601937e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00017721052703485404}
  stable: true
  collocation_multipliers:
  - [-0.13776969875294726, 0.12008814018117242]
  - [-0.13776969875294726, -0.12008814018117242]
  - [0.000535134006355312, 0.0]
  - [7.577323315601937e-07, 0.0]
  arclength: 4.483709147980124
  newton_iterations: 7
- parameter: 7.317437767660734
  frequency_hz: 7.31743776766
  initial_state: [1.0549960341374889, -0.9936802534653933, 22.452359802599233, 32.4697128488896]
  metrics:
    stroke_amplitude_deg: 66.09661364707875
    mean_lift_N: 0.017732837623575345
    mean_lift_gf: 1.8082462026864776
    mean_drag_N: 0.011376768196168709
    lift_to_drag: 1.5586884884889485
    lift_coefficient: 1.438183539968018
    aero_power_W: 0.04267526131724027
    damping_power_W: 0.000813619084762636
    input_power_W: 0.04348666900762525
    rotation_amplitude_deg: 66.64246956253054
    alpha_midstroke_deg: 24.868276390756176
    flip_phase_deg: -12.21833046898283
    flip_duration: 0.167
    floquet_multipliers:
    - [-0.07439858800063559, 0.3477387015788266]
    - [-0.07439858800063559, -0.3477387015788266]
    - [0.0011130441706895444, 0.0]
    - [9.402714464415153e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.085223651558122e-05}
  stable: true
  collocation_multipliers:
  - [-0.07439858800063559, 0.3477387015788266]
  - [-0.07439858800063559, -0.3477387015788266]
  - [0.0011130441706895444, 0.0]
  - [9.402714464415153e-08, 0.0]
  arclength: 4.4966929315201165
  newton_iterations: 5
- parameter: 7.323804488541387
  frequency_hz: 7.32380448854
  initial_state: [1.055664718836144, -0.9943907538536098, 22.55846024764075, 32.039352656947045]
  metrics:
    stroke_amplitude_deg: 66.18023478288329
    mean_lift_N: 0.017803697926019067
    mean_lift_gf: 1.8154719426123158
    mean_drag_N: 0.011410000862311968
    lift_to_drag: 1.5603590342246096
    lift_coefficient: 1.4377808563899361
    aero_power_W: 0.042905632634005736
    damping_power_W: 0.0008150611267559245
    input_power_W: 0.04372712097651969
    rotation_amplitude_deg: 66.64464948758203
    alpha_midstroke_deg: 24.88352956756075
    flip_phase_deg: -12.249952523930308
    flip_duration: 0.1675
    floquet_multipliers:
    - [-0.14983226433770608, 0.16991376682912263]
    - [-0.14983226433770608, -0.16991376682912263]
    - [-1.537949217091568e-05, 3.760203000813724e-06]
    - [-1.537949217091568e-05, -3.760203000813724e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00014698465424887224}
  stable: true
  collocation_multipliers:
  - [-0.14983226433770608, 0.16991376682912263]
  - [-0.14983226433770608, -0.16991376682912263]
  - [-1.537949217091568e-05, 3.760203000813724e-06]
  - [-1.537949217091568e-05, -3.760203000813724e-06]
  arclength: 4.513571850122107
  newton_iterations: 6
- parameter: 7.329096621175163
  frequency_hz: 7.32909662118
  initial_state: [1.0561624972360104, -0.9963698665071452, 22.701063153985988, 31.663155423544026]
  metrics:
    stroke_amplitude_deg: 66.27260600071247
    mean_lift_N: 0.017879793879796435
    mean_lift_gf: 1.8232315703931958
    mean_drag_N: 0.011461369493052992
    lift_to_drag: 1.5600050142902908
    lift_coefficient: 1.4378251897301018
    aero_power_W: 0.0432144495570395
    damping_power_W: 0.000819025815644463
    input_power_W: 0.044023244897304324
    rotation_amplitude_deg: 66.65669074545484
    alpha_midstroke_deg: 24.875320328983904
    flip_phase_deg: -12.278211452769552
    flip_duration: 0.16725
    floquet_multipliers:
    - [-0.08867017375969127, 0.26198426598945346]
    - [-0.08867017375969127, -0.26198426598945346]
    - [0.0003954306522768586, 0.0]
    - [4.2013044167932614e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0002323880350824653}
  stable: true
  collocation_multipliers:
  - [-0.08867017375969127, 0.26198426598945346]
  - [-0.08867017375969127, -0.26198426598945346]
  - [0.0003954306522768586, 0.0]
  - [4.2013044167932614e-07, 0.0]
  arclength: 4.530450768724097
  newton_iterations: 6
- parameter: 7.334153578537314
  frequency_hz: 7.33415357854
  initial_state: [1.0568243410184046, -0.9974734838706752, 22.777385181658566, 31.35526543170727]
  metrics:
    stroke_amplitude_deg: 66.34231298648682
    mean_lift_N: 0.017933341435868954
    mean_lift_gf: 1.8286919015024452
    mean_drag_N: 0.011480692855511104
    lift_to_drag: 1.562043481309612
    lift_coefficient: 1.437118469020316
    aero_power_W: 0.043371348149472244
    damping_power_W: 0.0008200457568252396
    input_power_W: 0.044194336116884975
    rotation_amplitude_deg: 66.65904033690279
    alpha_midstroke_deg: 24.872413973910046
    flip_phase_deg: -12.310511498518126
    flip_duration: 0.1675
    floquet_multipliers:
    - [-0.15966433870522506, 0.058239494532161526]
    - [-0.15966433870522506, -0.058239494532161526]
    - [0.004979802813629038, 0.0]
    - [8.554652717809632e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.657438138021567e-05}
  stable: true
  collocation_multipliers:
  - [-0.15966433870522506, 0.058239494532161526]
  - [-0.15966433870522506, -0.058239494532161526]
  - [0.004979802813629038, 0.0]
  - [8.554652717809632e-08, 0.0]
  arclength: 4.547329687326087
  newton_iterations: 5
- parameter: 7.337087633939905
  frequency_hz: 7.33708763394
  initial_state: [1.0572053510274644, -0.99839017996464, 22.831839551564435, 31.17778033481595]
  metrics:
    stroke_amplitude_deg: 66.38734757094976
    mean_lift_N: 0.01796768610194331
    mean_lift_gf: 1.8321940827849788
    mean_drag_N: 0.0114961049580584
    lift_to_drag: 1.5629368527423317
    lift_coefficient: 1.4367680962199942
    aero_power_W: 0.04348423340695509
    damping_power_W: 0.0008211596065362262
    input_power_W: 0.04431168112145022
    rotation_amplitude_deg: 66.65846089262365
    alpha_midstroke_deg: 24.84837892817853
    flip_phase_deg: -12.329397503253
    flip_duration: 0.16725
    floquet_multipliers:
    - [-0.021168986782487798, 0.34185241708965913]
    - [-0.021168986782487798, -0.34185241708965913]
    - [0.002514402013248854, 0.0]
    - [4.185845889987616e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00014190632807778184}
  stable: true
  collocation_multipliers:
  - [-0.021168986782487798, 0.34185241708965913]
  - [-0.021168986782487798, -0.34185241708965913]
  - [0.002514402013248854, 0.0]
  - [4.185845889987616e-08, 0.0]
  arclength: 4.5583009844173805
  newton_iterations: 5
- parameter: 7.33956579078804
  frequency_hz: 7.33956579079
  initial_state: [1.0574668529671072, -0.9995276228279095, 22.902191607862086, 30.99286158586459]
  metrics:
    stroke_amplitude_deg: 66.43406993935291
    mean_lift_N: 0.01800452328223657
    mean_lift_gf: 1.8359504297835212
    mean_drag_N: 0.011521311165376956
    lift_to_drag: 1.5627147833957051
    lift_coefficient: 1.4367186971341617
    aero_power_W: 0.043635536300665426
    damping_power_W: 0.0008232486682176506
    input_power_W: 0.04445661597007711
    rotation_amplitude_deg: 66.66640336176312
    alpha_midstroke_deg: 24.877107961170168
    flip_phase_deg: -12.345373239397393
    flip_duration: 0.16725
    floquet_multipliers:
    - [-0.047413612383107755, 0.31592327538204534]
    - [-0.047413612383107755, -0.31592327538204534]
    - [0.0010237225765585593, 0.0]
    - [1.1918455893314719e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.878911178100823e-05}
  stable: true
  collocation_multipliers:
  - [-0.047413612383107755, 0.31592327538204534]
  - [-0.047413612383107755, -0.31592327538204534]
  - [0.0010237225765585593, 0.0]
  - [1.1918455893314719e-07, 0.0]
  arclength: 4.572563670636062
  newton_iterations: 4
- parameter: 7.345281130223441
  frequency_hz: 7.34528113022
  initial_state: [1.0582471938736475, -1.00159996395671, 23.010805757922743, 30.6606907396897]
  metrics:
    stroke_amplitude_deg: 66.52527709706031
    mean_lift_N: 0.01807227850367685
    mean_lift_gf: 1.8428595395651777
    mean_drag_N: 0.011551427152673209
    lift_to_drag: 1.5645061224746242
    lift_coefficient: 1.4359365582032366
    aero_power_W: 0.04385741183912556
    damping_power_W: 0.0008255927568195354
    input_power_W: 0.04468782713571619
    rotation_amplitude_deg: 66.66906745914424
    alpha_midstroke_deg: 24.89641890795882
    flip_phase_deg: -12.38410645439279
    flip_duration: 0.167
    floquet_multipliers:
    - [-0.14770598387564554, 0.1630130363816857]
    - [-0.14770598387564554, -0.1630130363816857]
    - [0.000270352297681774, 0.0]
    - [9.308281653495775e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010791618389604577}
  stable: true
  collocation_multipliers:
  - [-0.14770598387564554, 0.1630130363816857]
  - [-0.14770598387564554, -0.1630130363816857]
  - [0.000270352297681774, 0.0]
  - [9.308281653495775e-07, 0.0]
  arclength: 4.591105162720348
  newton_iterations: 6
- parameter: 7.350914591332841
  frequency_hz: 7.35091459133
  initial_state: [1.0589008492235212, -1.0042804485677885, 23.162748286525506, 30.271180279436265]
  metrics:
    stroke_amplitude_deg: 66.63093140543457
    mean_lift_N: 0.018153734617679662
    mean_lift_gf: 1.8511657515746622
    mean_drag_N: 0.011603051618803688
    lift_to_drag: 1.5645655310418563
    lift_coefficient: 1.4356349802041994
    aero_power_W: 0.044180845127473396
    damping_power_W: 0.0008300740078651765
    input_power_W: 0.04500104533998396
    rotation_amplitude_deg: 66.68274904923274
    alpha_midstroke_deg: 24.872882066491925
    flip_phase_deg: -12.421714601701227
    flip_duration: 0.16675
    floquet_multipliers:
    - [0.0004851335880904084, 0.3475497193706667]
    - [0.0004851335880904084, -0.3475497193706667]
    - [0.00458310045369799, 0.0]
    - [2.1354356772392776e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00021941257764158427}
  stable: true
  collocation_multipliers:
  - [0.0004851335880904084, 0.3475497193706667]
  - [0.0004851335880904084, -0.3475497193706667]
  - [0.00458310045369799, 0.0]
  - [2.1354356772392776e-08, 0.0]
  arclength: 4.609646654804634
  newton_iterations: 7
- parameter: 7.356854113022618
  frequency_hz: 7.35685411302
  initial_state: [1.059881632254872, -1.0068853758700245, 23.26523030858684, 29.963451753681163]
  metrics:
    stroke_amplitude_deg: 66.7297682579066
    mean_lift_N: 0.01822112072459041
    mean_lift_gf: 1.8580372221492976
    mean_drag_N: 0.011626298124795794
    lift_to_drag: 1.5672332266905848
    lift_coefficient: 1.434379717034792
    aero_power_W: 0.04438067166127614
    damping_power_W: 0.0008323082849209268
    input_power_W: 0.04521776008700814
    rotation_amplitude_deg: 66.68529171226024
    alpha_midstroke_deg: 24.851220549589158
    flip_phase_deg: -12.468288578348513
    flip_duration: 0.16625
    floquet_multipliers:
    - [-0.17647333391697423, 0.11147731361462444]
    - [-0.17647333391697423, -0.11147731361462444]
    - [0.00290941525562996, 0.0]
    - [9.273397761923987e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010571379037513567}
  stable: true
  collocation_multipliers:
  - [-0.17647333391697423, 0.11147731361462444]
  - [-0.17647333391697423, -0.11147731361462444]
  - [0.00290941525562996, 0.0]
  - [9.273397761923987e-08, 0.0]
  arclength: 4.620771550055206
  newton_iterations: 6
- parameter: 7.359788771712175
  frequency_hz: 7.35978877171
  initial_state: [1.0603345789797005, -1.0082991477470435, 23.326034529091938, 29.803546007554107]
  metrics:
    stroke_amplitude_deg: 66.78180964451234
    mean_lift_N: 0.01825765133294094
    mean_lift_gf: 1.8617623075097958
    mean_drag_N: 0.011642722522969894
    lift_to_drag: 1.568159964039379
    lift_coefficient: 1.433872096414608
    aero_power_W: 0.04450321486203308
    damping_power_W: 0.0008338792731252191
    input_power_W: 0.04534418204570635
    rotation_amplitude_deg: 66.68722316781697
    alpha_midstroke_deg: 24.830151293541107
    flip_phase_deg: -12.490261346542361
    flip_duration: 0.16625
    floquet_multipliers:
    - [0.0016061368725462447, 0.34995590463348203]
    - [0.0016061368725462447, -0.34995590463348203]
    - [0.0025119752514964383, 0.0]
    - [3.7568419382130226e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00015631356059980168}
  stable: true
  collocation_multipliers:
  - [0.0016061368725462447, 0.34995590463348203]
  - [0.0016061368725462447, -0.34995590463348203]
  - [0.0025119752514964383, 0.0]
  - [3.7568419382130226e-08, 0.0]
  arclength: 4.631896445305778
  newton_iterations: 6
- parameter: 7.36158175507116
  frequency_hz: 7.36158175507
  initial_state: [1.0605127905640261, -1.009205262651145, 23.380969204191594, 29.676921521920242]
  metrics:
    stroke_amplitude_deg: 66.81720175178793
    mean_lift_N: 0.018285729157176217
    mean_lift_gf: 1.8646254487695815
    mean_drag_N: 0.011662379618965686
    lift_to_drag: 1.5679243648902883
    lift_coefficient: 1.433857549398956
    aero_power_W: 0.04462145758897888
    damping_power_W: 0.0008355639268228575
    input_power_W: 0.04545668753209305
    rotation_amplitude_deg: 66.69193677172717
    alpha_midstroke_deg: 24.85709401554134
    flip_phase_deg: -12.501052534062532
    flip_duration: 0.16599999999999998
    floquet_multipliers:
    - [0.06159965994226674, 0.3576660448732667]
    - [0.06159965994226674, -0.3576660448732667]
    - [0.007494957172872375, 0.0]
    - [1.1500354816490852e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.347295344645924e-06}
  stable: true
  collocation_multipliers:
  - [0.06159965994226674, 0.3576660448732667]
  - [0.06159965994226674, -0.3576660448732667]
  - [0.007494957172872375, 0.0]
  - [1.1500354816490852e-08, 0.0]
  arclength: 4.64302134055635
  newton_iterations: 4
- parameter: 7.368767813702442
  frequency_hz: 7.3687678137
  initial_state: [1.06167473435791, -1.0128527899776818, 23.529540264156502, 29.306528230720676]
  metrics:
    stroke_amplitude_deg: 66.94750827891396
    mean_lift_N: 0.018375524326338606
    mean_lift_gf: 1.87378200775378
    mean_drag_N: 0.011701140404943236
    lift_to_drag: 1.5704045665989723
    lift_coefficient: 1.4324970336013243
    aero_power_W: 0.04491725798725642
    damping_power_W: 0.0008394263944551731
    input_power_W: 0.04576425563918301
    rotation_amplitude_deg: 66.69740993226219
    alpha_midstroke_deg: 24.861620536836373
    flip_phase_deg: -12.555680233423516
    flip_duration: 0.16525
    floquet_multipliers:
    - [-0.13870710499382416, 0.1934634831273496]
    - [-0.13870710499382416, -0.1934634831273496]
    - [-1.5438419030418162e-05, 0.0]
    - [-1.2480553281694154e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00016544041557480727}
  stable: true
  collocation_multipliers:
  - [-0.13870710499382416, 0.1934634831273496]
  - [-0.13870710499382416, -0.1934634831273496]
  - [-1.5438419030418162e-05, 0.0]
  - [-1.2480553281694154e-05, 0.0]
  arclength: 4.657483704382093
  newton_iterations: 6
- parameter: 7.374578749830796
  frequency_hz: 7.37457874983
  initial_state: [1.0622754639622722, -1.0156826163205053, 23.69658065840349, 28.927776322929066]
  metrics:
    stroke_amplitude_deg: 67.05857504232452
    mean_lift_N: 0.0184631166968734
    mean_lift_gf: 1.88271394379053
    mean_drag_N: 0.011758245781198221
    lift_to_drag: 1.5702271444603126
    lift_coefficient: 1.4323017061332681
    aero_power_W: 0.04527533104928192
    damping_power_W: 0.0008444407818877351
    input_power_W: 0.04610782174702542
    rotation_amplitude_deg: 66.7124379420431
    alpha_midstroke_deg: 24.866921333830046
    flip_phase_deg: -12.590109228575999
    flip_duration: 0.165
    floquet_multipliers:
    - [-0.12700516992976746, 0.2299975692905149]
    - [-0.12700516992976746, -0.2299975692905149]
    - [6.940802109329256e-05, 0.0]
    - [2.2291073955513695e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00025917693986500176}
  stable: true
  collocation_multipliers:
  - [-0.12700516992976746, 0.2299975692905149]
  - [-0.12700516992976746, -0.2299975692905149]
  - [6.940802109329256e-05, 0.0]
  - [2.2291073955513695e-06, 0.0]
  arclength: 4.671946068207836
  newton_iterations: 7
- parameter: 7.376273346132139
  frequency_hz: 7.37627334613
  initial_state: [1.0626120813519857, -1.0166598115881242, 23.727326790951157, 28.85463490936058]
  metrics:
    stroke_amplitude_deg: 67.09049143739722
    mean_lift_N: 0.01848306880159263
    mean_lift_gf: 1.8847484922570532
    mean_drag_N: 0.011764447421386402
    lift_to_drag: 1.5710953638156053
    lift_coefficient: 1.431827504570632
    aero_power_W: 0.04533290522887801
    damping_power_W: 0.0008452261044948987
    input_power_W: 0.04617107943320489
    rotation_amplitude_deg: 66.71173072034077
    alpha_midstroke_deg: 24.836190277166377
    flip_phase_deg: -12.604695509641124
    flip_duration: 0.16475
    floquet_multipliers:
    - [-0.18029711393165804, 0.15305392084701003]
    - [-0.18029711393165804, -0.15305392084701003]
    - [0.0011265404604058613, 0.0]
    - [1.6883115042068696e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015273414125426113}
  stable: true
  collocation_multipliers:
  - [-0.18029711393165804, 0.15305392084701003]
  - [-0.18029711393165804, -0.15305392084701003]
  - [0.0011265404604058613, 0.0]
  - [1.6883115042068696e-07, 0.0]
  arclength: 4.680623486503282
  newton_iterations: 4
- parameter: 7.378293011103654
  frequency_hz: 7.3782930111
  initial_state: [1.0630370018689557, -1.017858157853451, 23.76196262298168, 28.776059741014993]
  metrics:
    stroke_amplitude_deg: 67.1287026922064
    mean_lift_N: 0.018506261590248426
    mean_lift_gf: 1.8871134985187017
    mean_drag_N: 0.01177053738060648
    lift_to_drag: 1.5722529050151903
    lift_coefficient: 1.4312086851622872
    aero_power_W: 0.04539612404874334
    damping_power_W: 0.0008461020873688418
    input_power_W: 0.04624212397763545
    rotation_amplitude_deg: 66.71115609492249
    alpha_midstroke_deg: 24.860413781560155
    flip_phase_deg: -12.622329604636857
    flip_duration: 0.1645
    floquet_multipliers:
    - [-0.18496694782904471, 0.13288324374969296]
    - [-0.18496694782904471, -0.13288324374969296]
    - [0.0015238671538293951, 0.0]
    - [1.3448803554410318e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.2092081406576604e-06}
  stable: true
  collocation_multipliers:
  - [-0.18496694782904471, 0.13288324374969296]
  - [-0.18496694782904471, -0.13288324374969296]
  - [0.0015238671538293951, 0.0]
  - [1.3448803554410318e-07, 0.0]
  arclength: 4.691904130287361
  newton_iterations: 4
- parameter: 7.381076857602499
  frequency_hz: 7.3810768576
  initial_state: [1.063614551040746, -1.0195257687858033, 23.811632974046002, 28.67043517278722]
  metrics:
    stroke_amplitude_deg: 67.18184417984706
    mean_lift_N: 0.018538774531798797
    mean_lift_gf: 1.8904288958817534
    mean_drag_N: 0.011779868998311727
    lift_to_drag: 1.5737674616293056
    lift_coefficient: 1.430376268266161
    aero_power_W: 0.04548805699788244
    damping_power_W: 0.0008474104417774558
    input_power_W: 0.04634358964997484
    rotation_amplitude_deg: 66.71549688117567
    alpha_midstroke_deg: 24.873787049374606
    flip_phase_deg: -12.64594038201406
    flip_duration: 0.164
    floquet_multipliers:
    - [-0.14312671267952015, 0.20369414938466526]
    - [-0.14312671267952015, -0.20369414938466526]
    - [-1.2947066777298971e-05, 1.6088537661571286e-06]
    - [-1.2947066777298971e-05, -1.6088537661571286e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00017526070760357328}
  stable: true
  collocation_multipliers:
  - [-0.14312671267952015, 0.20369414938466526]
  - [-0.14312671267952015, -0.20369414938466526]
  - [-1.2947066777298971e-05, 1.6088537661571286e-06]
  - [-1.2947066777298971e-05, -1.6088537661571286e-06]
  arclength: 4.706568967206665
  newton_iterations: 4
- parameter: 7.388203759205159
  frequency_hz: 7.38820375921
  initial_state: [1.0645881104485575, -1.0233136217777203, 23.99537794194265, 28.27399796142891]
  metrics:
    stroke_amplitude_deg: 67.32028569040959
    mean_lift_N: 0.018640031912276152
    mean_lift_gf: 1.9007542751373967
    mean_drag_N: 0.011836290419114945
    lift_to_drag: 1.574820425339813
    lift_coefficient: 1.4295178851994794
    aero_power_W: 0.04586986011925226
    damping_power_W: 0.0008527679707543289
    input_power_W: 0.04672123743039818
    rotation_amplitude_deg: 66.72563782794911
    alpha_midstroke_deg: 24.825988735736427
    flip_phase_deg: -12.693210726002592
    flip_duration: 0.1635
    floquet_multipliers:
    - [-0.14776578739437898, 0.20248085058144671]
    - [-0.14776578739437898, -0.20248085058144671]
    - [-9.169222938518374e-06, 9.118118850482251e-06]
    - [-9.169222938518374e-06, -9.118118850482251e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.9765042299631788e-05}
  stable: true
  collocation_multipliers:
  - [-0.14776578739437898, 0.20248085058144671]
  - [-0.14776578739437898, -0.20248085058144671]
  - [-9.169222938518374e-06, 9.118118850482251e-06]
  - [-9.169222938518374e-06, -9.118118850482251e-06]
  arclength: 4.7256332552017595
  newton_iterations: 6
- parameter: 7.392244227086678
  frequency_hz: 7.39224422709
  initial_state: [1.0653987828745892, -1.0257696107195406, 24.07542855349435, 28.123567113001183]
  metrics:
    stroke_amplitude_deg: 67.39997687460668
    mean_lift_N: 0.018690088761073406
    mean_lift_gf: 1.9058586531663113
    mean_drag_N: 0.011853593753379712
    lift_to_drag: 1.5767445004384821
    lift_coefficient: 1.4284065283337797
    aero_power_W: 0.04602169120485161
    damping_power_W: 0.0008549533939630254
    input_power_W: 0.04688430786766281
    rotation_amplitude_deg: 66.72704999561756
    alpha_midstroke_deg: 24.83110798357989
    flip_phase_deg: -12.725061660398133
    flip_duration: 0.16275000000000003
    floquet_multipliers:
    - [-0.10353485405723645, 0.25988343633681416]
    - [-0.10353485405723645, -0.25988343633681416]
    - [0.0002593514302828877, 0.0]
    - [5.065923750165088e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001634506127253404}
  stable: true
  collocation_multipliers:
  - [-0.10353485405723645, 0.25988343633681416]
  - [-0.10353485405723645, -0.25988343633681416]
  - [0.0002593514302828877, 0.0]
  - [5.065923750165088e-07, 0.0]
  arclength: 4.744697543196854
  newton_iterations: 4
- parameter: 7.397083913024933
  frequency_hz: 7.39708391302
  initial_state: [1.0658817487582681, -1.028264092934106, 24.224249599609706, 27.80009167086014]
  metrics:
    stroke_amplitude_deg: 67.49722318644726
    mean_lift_N: 0.018766764680242312
    mean_lift_gf: 1.913677420958463
    mean_drag_N: 0.011905108073693375
    lift_to_drag: 1.5763623953747288
    lift_coefficient: 1.4282659272296114
    aero_power_W: 0.046344348343078504
    damping_power_W: 0.0008596461607783084
    input_power_W: 0.047191012008273435
    rotation_amplitude_deg: 66.74214248668602
    alpha_midstroke_deg: 24.836924968430562
    flip_phase_deg: -12.753550050966354
    flip_duration: 0.16275000000000003
    floquet_multipliers:
    - [-0.05968308212966437, 0.31077396958187053]
    - [-0.05968308212966437, -0.31077396958187053]
    - [0.0004462196150933304, 0.0]
    - [2.2720424032386368e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00027510525905019643}
  stable: true
  collocation_multipliers:
  - [-0.05968308212966437, 0.31077396958187053]
  - [-0.05968308212966437, -0.31077396958187053]
  - [0.0004462196150933304, 0.0]
  - [2.2720424032386368e-07, 0.0]
  arclength: 4.757089330393666
  newton_iterations: 7
- parameter: 7.39911534630256
  frequency_hz: 7.3991153463
  initial_state: [1.066253590024874, -1.0294361437229314, 24.267262987227017, 27.7206750300919]
  metrics:
    stroke_amplitude_deg: 67.5369459725395
    mean_lift_N: 0.01879284657354203
    mean_lift_gf: 1.9163370339047512
    mean_drag_N: 0.011915381534813339
    lift_to_drag: 1.5771921795902804
    lift_coefficient: 1.427784648579526
    aero_power_W: 0.046428198583131075
    damping_power_W: 0.0008608201882419849
    input_power_W: 0.047279065511202055
    rotation_amplitude_deg: 66.74385650003512
    alpha_midstroke_deg: 24.81424308000281
    flip_phase_deg: -12.768215832047428
    flip_duration: 0.16225
    floquet_multipliers:
    - [-0.16180477906738372, 0.1620723814733358]
    - [-0.16180477906738372, -0.1620723814733358]
    - [7.902135255049181e-05, 0.0]
    - [2.458241125618495e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0002105215080582914}
  stable: true
  collocation_multipliers:
  - [-0.16180477906738372, 0.1620723814733358]
  - [-0.16180477906738372, -0.1620723814733358]
  - [7.902135255049181e-05, 0.0]
  - [2.458241125618495e-06, 0.0]
  arclength: 4.764524402711753
  newton_iterations: 4
- parameter: 7.401020696558522
  frequency_hz: 7.40102069656
  initial_state: [1.0666608524966343, -1.030611344019213, 24.30279558812102, 27.66388398740233]
  metrics:
    stroke_amplitude_deg: 67.57470806630856
    mean_lift_N: 0.018815871883897477
    mean_lift_gf: 1.9186849621325812
    mean_drag_N: 0.011922008014672143
    lift_to_drag: 1.5782468742464535
    lift_coefficient: 1.4272016028995849
    aero_power_W: 0.04649349708104291
    damping_power_W: 0.0008617463575969131
    input_power_W: 0.04735125126870088
    rotation_amplitude_deg: 66.74324499590527
    alpha_midstroke_deg: 24.84718238746612
    flip_phase_deg: -12.782835881379953
    flip_duration: 0.162
    floquet_multipliers:
    - [-0.17389699535037986, 0.14098593369090856]
    - [-0.17389699535037986, -0.14098593369090856]
    - [0.00026497775769153387, 0.0]
    - [7.614770982546053e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.430970316478384e-05}
  stable: true
  collocation_multipliers:
  - [-0.17389699535037986, 0.14098593369090856]
  - [-0.17389699535037986, -0.14098593369090856]
  - [0.00026497775769153387, 0.0]
  - [7.614770982546053e-07, 0.0]
  arclength: 4.774189996725266
  newton_iterations: 4
- parameter: 7.40339741713959
  frequency_hz: 7.40339741714
  initial_state: [1.0671910962642548, -1.0321284890381457, 24.346849997415227, 27.600507228932905]
  metrics:
    stroke_amplitude_deg: 67.62279645821114
    mean_lift_N: 0.018844568925425992
    mean_lift_gf: 1.9216112459836938
    mean_drag_N: 0.011929890227974436
    lift_to_drag: 1.5796095827635785
    lift_coefficient: 1.4264297867761055
    aero_power_W: 0.0465737353744535
    damping_power_W: 0.0008629311689018438
    input_power_W: 0.04744026197403578
    rotation_amplitude_deg: 66.74315332970423
    alpha_midstroke_deg: 24.866606412289865
    flip_phase_deg: -12.801165743283448
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [-0.16771308819048472, 0.14420100625117857]
    - [-0.16771308819048472, -0.14420100625117857]
    - [8.398021659407787e-05, 0.0]
    - [2.393892655513795e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.578859244923685e-05}
  stable: true
  collocation_multipliers:
  - [-0.16771308819048472, 0.14420100625117857]
  - [-0.16771308819048472, -0.14420100625117857]
  - [8.398021659407787e-05, 0.0]
  - [2.393892655513795e-06, 0.0]
  arclength: 4.786755268942833
  newton_iterations: 4
- parameter: 7.405017889702083
  frequency_hz: 7.4050178897
  initial_state: [1.0675479099986107, -1.0331704961346313, 24.378301679722515, 27.5565255510767]
  metrics:
    stroke_amplitude_deg: 67.65600635567942
    mean_lift_N: 0.018864561651447703
    mean_lift_gf: 1.9236499366702904
    mean_drag_N: 0.011935983747494225
    lift_to_drag: 1.5804781617106363
    lift_coefficient: 1.4259173336326683
    aero_power_W: 0.04663206610233937
    damping_power_W: 0.0008638108494135317
    input_power_W: 0.047503741478498014
    rotation_amplitude_deg: 66.7462735546028
    alpha_midstroke_deg: 24.83583407370159
    flip_phase_deg: -12.813341518463092
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [-0.13064219958272827, 0.22444232893871496]
    - [-0.13064219958272827, -0.22444232893871496]
    - [3.764416675339837e-05, 0.0]
    - [3.902473983645043e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00016555594360223897}
  stable: true
  collocation_multipliers:
  - [-0.13064219958272827, 0.22444232893871496]
  - [-0.13064219958272827, -0.22444232893871496]
  - [3.764416675339837e-05, 0.0]
  - [3.902473983645043e-06, 0.0]
  arclength: 4.794922695884251
  newton_iterations: 4
- parameter: 7.410398827201159
  frequency_hz: 7.4103988272
  initial_state: [1.0682399074764863, -1.0361094855269253, 24.530295342561757, 27.254363717475933]
  metrics:
    stroke_amplitude_deg: 67.7655681048332
    mean_lift_N: 0.018945994987474186
    mean_lift_gf: 1.9319538259725988
    mean_drag_N: 0.011984521797704357
    lift_to_drag: 1.580872003679221
    lift_coefficient: 1.425373425284436
    aero_power_W: 0.04695371788665168
    damping_power_W: 0.000868469016899956
    input_power_W: 0.04781674142361464
    rotation_amplitude_deg: 66.75695788191695
    alpha_midstroke_deg: 24.80659854346936
    flip_phase_deg: -12.846385713950937
    flip_duration: 0.16100000000000003
    floquet_multipliers:
    - [-0.06996812281941263, 0.29640065627322976]
    - [-0.06996812281941263, -0.29640065627322976]
    - [0.0002549901498017092, 0.0]
    - [4.110985695409152e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011388228839677958}
  stable: true
  collocation_multipliers:
  - [-0.06996812281941263, 0.29640065627322976]
  - [-0.06996812281941263, -0.29640065627322976]
  - [0.0002549901498017092, 0.0]
  - [4.110985695409152e-07, 0.0]
  arclength: 4.805540350908095
  newton_iterations: 8
- parameter: 7.411991056514804
  frequency_hz: 7.41199105651
  initial_state: [1.0685445396360804, -1.0370503614810036, 24.564655948994332, 27.20142164213266]
  metrics:
    stroke_amplitude_deg: 67.79767886581197
    mean_lift_N: 0.01896680168808871
    mean_lift_gf: 1.9340755189681196
    mean_drag_N: 0.011992633126568616
    lift_to_drag: 1.5815377230267673
    lift_coefficient: 1.4249750168548259
    aero_power_W: 0.04702046922749778
    damping_power_W: 0.0008694141521913069
    input_power_W: 0.047886917517792685
    rotation_amplitude_deg: 66.75827660671499
    alpha_midstroke_deg: 24.857155311501874
    flip_phase_deg: -12.857095659465575
    flip_duration: 0.16075
    floquet_multipliers:
    - [-0.13920604041431905, 0.2069774689565037]
    - [-0.13920604041431905, -0.2069774689565037]
    - [1.0553863441861077e-05, 6.695675582981864e-06]
    - [1.0553863441861077e-05, -6.695675582981864e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.193470054320945e-05}
  stable: true
  collocation_multipliers:
  - [-0.13920604041431905, 0.2069774689565037]
  - [-0.13920604041431905, -0.2069774689565037]
  - [1.0553863441861077e-05, 6.695675582981864e-06]
  - [1.0553863441861077e-05, -6.695675582981864e-06]
  arclength: 4.811910943922402
  newton_iterations: 4
- parameter: 7.413753011911781
  frequency_hz: 7.41375301191
  initial_state: [1.0689173430888848, -1.0381368516461018, 24.60021049635598, 27.154683755096556]
  metrics:
    stroke_amplitude_deg: 67.83375309659328
    mean_lift_N: 0.01898913057452707
    mean_lift_gf: 1.9363524317200136
    mean_drag_N: 0.01200000550404871
    lift_to_drag: 1.5824268220643969
    lift_coefficient: 1.4244582747619532
    aero_power_W: 0.047087270703722
    damping_power_W: 0.0008703707150922657
    input_power_W: 0.04795912435128645
    rotation_amplitude_deg: 66.75818047115465
    alpha_midstroke_deg: 24.82764742198825
    flip_phase_deg: -12.869250707255084
    flip_duration: 0.16025
    floquet_multipliers:
    - [-0.1400747271235388, 0.20732535669800023]
    - [-0.1400747271235388, -0.20732535669800023]
    - [4.030167255196305e-05, 0.0]
    - [3.8390388552512656e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.0920757879659714e-05}
  stable: true
  collocation_multipliers:
  - [-0.1400747271235388, 0.20732535669800023]
  - [-0.1400747271235388, -0.20732535669800023]
  - [4.030167255196305e-05, 0.0]
  - [3.8390388552512656e-06, 0.0]
  arclength: 4.820192714841
  newton_iterations: 3
- parameter: 7.416052915782306
  frequency_hz: 7.41605291578
  initial_state: [1.0694116008986794, -1.0395942027182676, 24.648018949429975, 27.096301623057442]
  metrics:
    stroke_amplitude_deg: 67.88186862224286
    mean_lift_N: 0.019018750480026714
    mean_lift_gf: 1.9393728215064996
    mean_drag_N: 0.012010273162575918
    lift_to_drag: 1.5835402095007507
    lift_coefficient: 1.4237749056356548
    aero_power_W: 0.04717760365347605
    damping_power_W: 0.0008717086201636202
    input_power_W: 0.048055822001300486
    rotation_amplitude_deg: 66.75714562390392
    alpha_midstroke_deg: 24.861455955886687
    flip_phase_deg: -12.8849507712535
    flip_duration: 0.16025
    floquet_multipliers:
    - [-0.1098552130579919, 0.24847969261524466]
    - [-0.1098552130579919, -0.24847969261524466]
    - [0.000149544341823253, 0.0]
    - [8.633992795118102e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013546178984597494}
  stable: true
  collocation_multipliers:
  - [-0.1098552130579919, 0.24847969261524466]
  - [-0.1098552130579919, -0.24847969261524466]
  - [0.000149544341823253, 0.0]
  - [8.633992795118102e-07, 0.0]
  arclength: 4.830959017035178
  newton_iterations: 3
- parameter: 7.4177065770591195
  frequency_hz: 7.41770657706
  initial_state: [1.0697432076932114, -1.040608153402962, 24.684505187701983, 27.04846582214097]
  metrics:
    stroke_amplitude_deg: 67.91631437972644
    mean_lift_N: 0.019040700061124193
    mean_lift_gf: 1.9416110558778168
    mean_drag_N: 0.012018889544483935
    lift_to_drag: 1.5842312212497964
    lift_coefficient: 1.4233377346309841
    aero_power_W: 0.047248553334688685
    damping_power_W: 0.0008727547413780181
    input_power_W: 0.04812995807612401
    rotation_amplitude_deg: 66.76041217216512
    alpha_midstroke_deg: 24.84149639671596
    flip_phase_deg: -12.89567666242009
    flip_duration: 0.16
    floquet_multipliers:
    - [-0.05670991202724035, 0.2984312495353923]
    - [-0.05670991202724035, -0.2984312495353923]
    - [0.00018280583697128885, 0.0]
    - [5.651603570454393e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001797217451057386}
  stable: true
  collocation_multipliers:
  - [-0.05670991202724035, 0.2984312495353923]
  - [-0.05670991202724035, -0.2984312495353923]
  - [0.00018280583697128885, 0.0]
  - [5.651603570454393e-07, 0.0]
  arclength: 4.8379571134613935
  newton_iterations: 4
- parameter: 7.420663278025652
  frequency_hz: 7.42066327803
  initial_state: [1.0699710026717868, -1.0420583820456284, 24.782694085689386, 26.8343528970032]
  metrics:
    stroke_amplitude_deg: 67.97654302826236
    mean_lift_N: 0.019090238614084834
    mean_lift_gf: 1.94666258243996
    mean_drag_N: 0.012054246846213583
    lift_to_drag: 1.5836940173563279
    lift_coefficient: 1.423378258869544
    aero_power_W: 0.04746631681876193
    damping_power_W: 0.000875909729422262
    input_power_W: 0.048334332256041015
    rotation_amplitude_deg: 66.76920955599458
    alpha_midstroke_deg: 24.833592050531177
    flip_phase_deg: -12.9115928116518
    flip_duration: 0.15975
    floquet_multipliers:
    - [0.17539040285279628, 0.37399783979544515]
    - [0.17539040285279628, -0.37399783979544515]
    - [0.00016615752574144412, 0.0]
    - [3.235380894532228e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00016332680673761908}
  stable: true
  collocation_multipliers:
  - [0.17539040285279628, 0.37399783979544515]
  - [0.17539040285279628, -0.37399783979544515]
  - [0.00016615752574144412, 0.0]
  - [3.235380894532228e-07, 0.0]
  arclength: 4.847054638815473
  newton_iterations: 7
- parameter: 7.421493096798433
  frequency_hz: 7.4214930968
  initial_state: [1.070061951792957, -1.0425403991873325, 24.810393704088934, 26.77947755847705]
  metrics:
    stroke_amplitude_deg: 67.994879434681
    mean_lift_N: 0.019104303289570194
    mean_lift_gf: 1.9480967802022295
    mean_drag_N: 0.012063886293334013
    lift_to_drag: 1.5835944425409922
    lift_coefficient: 1.4233404230653213
    aero_power_W: 0.047526945811320595
    damping_power_W: 0.0008768538592057549
    input_power_W: 0.04839140640033732
    rotation_amplitude_deg: 66.77297193062671
    alpha_midstroke_deg: 24.846901381173378
    flip_phase_deg: -12.916575255190956
    flip_duration: 0.15975
    floquet_multipliers:
    - [0.02110427670884492, 0.36319549142327856]
    - [0.02110427670884492, -0.36319549142327856]
    - [0.00010799619810414985, 0.0]
    - [6.305887838002603e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00025610477377955963}
  stable: true
  collocation_multipliers:
  - [0.02110427670884492, 0.36319549142327856]
  - [0.02110427670884492, -0.36319549142327856]
  - [0.00010799619810414985, 0.0]
  - [6.305887838002603e-07, 0.0]
  arclength: 4.852513154027921
  newton_iterations: 4
- parameter: 7.423975331969467
  frequency_hz: 7.42397533197
  initial_state: [1.0705192084032282, -1.0439707156436697, 24.86716369899344, 26.700213471681337]
  metrics:
    stroke_amplitude_deg: 68.04575149961802
    mean_lift_N: 0.019137975420283018
    mean_lift_gf: 1.9515303819635674
    mean_drag_N: 0.012078152355348558
    lift_to_drag: 1.5845118406548468
    lift_coefficient: 1.4227660505959194
    aero_power_W: 0.04763959232035614
    damping_power_W: 0.0008784578645718968
    input_power_W: 0.048507704207497455
    rotation_amplitude_deg: 66.77738798983165
    alpha_midstroke_deg: 24.824694216201838
    flip_phase_deg: -12.93158591793427
    flip_duration: 0.15925000000000003
    floquet_multipliers:
    - [-0.15012840766318758, 0.16737627583302267]
    - [-0.15012840766318758, -0.16737627583302267]
    - [0.00015362468751113807, 0.0]
    - [1.1755057711463509e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00021328524199628495}
  stable: true
  collocation_multipliers:
  - [-0.15012840766318758, 0.16737627583302267]
  - [-0.15012840766318758, -0.16737627583302267]
  - [0.00015362468751113807, 0.0]
  - [1.1755057711463509e-06, 0.0]
  arclength: 4.859609223804104
  newton_iterations: 4
- parameter: 7.425904857752558
  frequency_hz: 7.42590485775
  initial_state: [1.0709409142830708, -1.045128497513139, 24.905267812198602, 26.666137215995448]
  metrics:
    stroke_amplitude_deg: 68.08545099215257
    mean_lift_N: 0.01916235405516683
    mean_lift_gf: 1.9540163108876965
    mean_drag_N: 0.01208561680449269
    lift_to_drag: 1.5855503583436008
    lift_coefficient: 1.4221782515350458
    aero_power_W: 0.04771045453280151
    damping_power_W: 0.0008794454205363089
    input_power_W: 0.048585051007547175
    rotation_amplitude_deg: 66.77768136384063
    alpha_midstroke_deg: 24.861477425431243
    flip_phase_deg: -12.943249814791388
    flip_duration: 0.159
    floquet_multipliers:
    - [-0.1549279360533402, 0.13908512849863933]
    - [-0.1549279360533402, -0.13908512849863933]
    - [0.000463008672757301, 0.0]
    - [4.548126379562478e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.98032458562393e-05}
  stable: true
  collocation_multipliers:
  - [-0.1549279360533402, 0.13908512849863933]
  - [-0.1549279360533402, -0.13908512849863933]
  - [0.000463008672757301, 0.0]
  - [4.548126379562478e-07, 0.0]
  arclength: 4.868834114513142
  newton_iterations: 3
- parameter: 7.4282743859081855
  frequency_hz: 7.42827438591
  initial_state: [1.071481867460787, -1.046564932681436, 24.951307578778515, 26.635893335973787]
  metrics:
    stroke_amplitude_deg: 68.13486338180549
    mean_lift_N: 0.019192084489696806
    mean_lift_gf: 1.957047971498606
    mean_drag_N: 0.012094386003850925
    lift_to_drag: 1.5868589346814241
    lift_coefficient: 1.421412284288384
    aero_power_W: 0.047795388392735796
    damping_power_W: 0.0008806480057340401
    input_power_W: 0.048678195382046374
    rotation_amplitude_deg: 66.77742850074186
    alpha_midstroke_deg: 24.814000651669037
    flip_phase_deg: -12.956973579799111
    flip_duration: 0.15875
    floquet_multipliers:
    - [-0.14854828348173926, 0.13845850372502347]
    - [-0.14854828348173926, -0.13845850372502347]
    - [0.0008657516260713228, 0.0]
    - [2.5472249184397926e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.4352169582151854e-05}
  stable: true
  collocation_multipliers:
  - [-0.14854828348173926, 0.13845850372502347]
  - [-0.14854828348173926, -0.13845850372502347]
  - [0.0008657516260713228, 0.0]
  - [2.5472249184397926e-07, 0.0]
  arclength: 4.88082647243489
  newton_iterations: 4
- parameter: 7.431785702327815
  frequency_hz: 7.43178570233
  initial_state: [1.0722258279669579, -1.0485593978812409, 25.023953471351426, 26.579547731645835]
  metrics:
    stroke_amplitude_deg: 68.2073741235731
    mean_lift_N: 0.019237801540857326
    mean_lift_gf: 1.9617098133263986
    mean_drag_N: 0.012110190989996859
    lift_to_drag: 1.5885630174410914
    lift_coefficient: 1.4204272475761495
    aero_power_W: 0.047934408449598453
    damping_power_W: 0.0008825735642881682
    input_power_W: 0.04882659464146373
    rotation_amplitude_deg: 66.78136205092012
    alpha_midstroke_deg: 24.82821062704703
    flip_phase_deg: -12.975399146801728
    flip_duration: 0.15825000000000003
    floquet_multipliers:
    - [-0.04486989061804902, 0.3084384582693819]
    - [-0.04486989061804902, -0.3084384582693819]
    - [-1.011824873391866e-05, 0.0]
    - [-9.163879430887429e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00019687278311532238}
  stable: true
  collocation_multipliers:
  - [-0.04486989061804902, 0.3084384582693819]
  - [-0.04486989061804902, -0.3084384582693819]
  - [-1.011824873391866e-05, 0.0]
  - [-9.163879430887429e-06, 0.0]
  arclength: 4.896416537733163
  newton_iterations: 5
- parameter: 7.437198937260561
  frequency_hz: 7.43719893726
  initial_state: [1.0729080300485794, -1.0513007828115548, 25.179626986865415, 26.315498901066196]
  metrics:
    stroke_amplitude_deg: 68.31881783163895
    mean_lift_N: 0.01932159777557475
    mean_lift_gf: 1.9702546512391845
    mean_drag_N: 0.012160399062111783
    lift_to_drag: 1.5888950417569065
    lift_coefficient: 1.419894658275701
    aero_power_W: 0.04826779322535958
    damping_power_W: 0.0008872666603983885
    input_power_W: 0.049150209187103756
    rotation_amplitude_deg: 66.79159330571585
    alpha_midstroke_deg: 24.798227044116604
    flip_phase_deg: -13.002082531468403
    flip_duration: 0.15775
    floquet_multipliers:
    - [-0.10458789839608938, 0.2482229552795435]
    - [-0.10458789839608938, -0.2482229552795435]
    - [7.684791749038054e-05, 0.0]
    - [1.5419129973005042e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.86913124977374e-05}
  stable: true
  collocation_multipliers:
  - [-0.10458789839608938, 0.2482229552795435]
  - [-0.10458789839608938, -0.2482229552795435]
  - [7.684791749038054e-05, 0.0]
  - [1.5419129973005042e-06, 0.0]
  arclength: 4.916683622620918
  newton_iterations: 6
- parameter: 7.4421340394739355
  frequency_hz: 7.44213403947
  initial_state: [1.073890004270607, -1.0536510379256216, 25.281471985839136, 26.263488628257512]
  metrics:
    stroke_amplitude_deg: 68.41717404507374
    mean_lift_N: 0.01938617313586493
    mean_lift_gf: 1.9768395054238634
    mean_drag_N: 0.012184243825329002
    lift_to_drag: 1.5910854554276337
    lift_coefficient: 1.4186635780792798
    aero_power_W: 0.048466547201599826
    damping_power_W: 0.000889689294984332
    input_power_W: 0.04936149126673637
    rotation_amplitude_deg: 66.79304923675818
    alpha_midstroke_deg: 24.79561604916041
    flip_phase_deg: -13.020427316953356
    flip_duration: 0.1575
    floquet_multipliers:
    - [-0.116502329305844, 0.18717100701007197]
    - [-0.116502329305844, -0.18717100701007197]
    - [0.0011432653117112311, 0.0]
    - [1.457008580561491e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010645485007363867}
  stable: true
  collocation_multipliers:
  - [-0.116502329305844, 0.18717100701007197]
  - [-0.116502329305844, -0.18717100701007197]
  - [0.0011432653117112311, 0.0]
  - [1.457008580561491e-07, 0.0]
  arclength: 4.936950707508673
  newton_iterations: 5
- parameter: 7.445763583741145
  frequency_hz: 7.44576358374
  initial_state: [1.0745384301399532, -1.055102661875458, 25.360475929569837, 26.22496511649298]
  metrics:
    stroke_amplitude_deg: 68.48765785780576
    mean_lift_N: 0.019435284270951085
    mean_lift_gf: 1.9818474474923735
    mean_drag_N: 0.0122050423375283
    lift_to_drag: 1.5923979395951047
    lift_coefficient: 1.417948163750523
    aero_power_W: 0.04862660613622176
    damping_power_W: 0.00089154048831589
    input_power_W: 0.04952735811541023
    rotation_amplitude_deg: 66.7951422049743
    alpha_midstroke_deg: 24.82799353585395
    flip_phase_deg: -13.029604671540524
    flip_duration: 0.157
    floquet_multipliers:
    - [-0.031228457230126766, 0.324261394793273]
    - [-0.031228457230126766, -0.324261394793273]
    - [0.001316193369532185, 0.0]
    - [6.042425229487387e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001859879311776872}
  stable: true
  collocation_multipliers:
  - [-0.031228457230126766, 0.324261394793273]
  - [-0.031228457230126766, -0.324261394793273]
  - [0.001316193369532185, 0.0]
  - [6.042425229487387e-08, 0.0]
  arclength: 4.950124312685714
  newton_iterations: 5
- parameter: 7.449309227521464
  frequency_hz: 7.44930922752
  initial_state: [1.0747566506831228, -1.0566971532024723, 25.482885439224283, 25.971697590033216]
  metrics:
    stroke_amplitude_deg: 68.56020738476724
    mean_lift_N: 0.019496703569506432
    mean_lift_gf: 1.9881104729450354
    mean_drag_N: 0.012250080640241245
    lift_to_drag: 1.5915571613022848
    lift_coefficient: 1.4180694776663052
    aero_power_W: 0.04890311722282368
    damping_power_W: 0.0008954759498447116
    input_power_W: 0.04978514928610596
    rotation_amplitude_deg: 66.80727693010036
    alpha_midstroke_deg: 24.842060556095696
    flip_phase_deg: -13.045867411112388
    flip_duration: 0.15675
    floquet_multipliers:
    - [0.012457943816671466, 0.34990034586495355]
    - [0.012457943816671466, -0.34990034586495355]
    - [0.002628717420214428, 0.0]
    - [2.5347092885827617e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0002700380887716548}
  stable: true
  collocation_multipliers:
  - [0.012457943816671466, 0.34990034586495355]
  - [0.012457943816671466, -0.34990034586495355]
  - [0.002628717420214428, 0.0]
  - [2.5347092885827617e-08, 0.0]
  arclength: 4.967249999415867
  newton_iterations: 5
- parameter: 7.461782682871746
  frequency_hz: 7.46178268287
  initial_state: [1.0764355570254642, -1.056308844907643, 25.706132112148502, 26.091113047636284]
  metrics:
    stroke_amplitude_deg: 68.7462410047839
    mean_lift_N: 0.01965388542247783
    mean_lift_gf: 2.00413856133112
    mean_drag_N: 0.012319111391931616
    lift_to_drag: 1.595397979382678
    lift_coefficient: 1.4170262176744794
    aero_power_W: 0.049387871729719104
    damping_power_W: 0.0008973738259140187
    input_power_W: 0.05029317378026065
    rotation_amplitude_deg: 66.81012341448786
    alpha_midstroke_deg: 24.829954708978264
    flip_phase_deg: -13.008573899846231
    flip_duration: 0.15725
    floquet_multipliers:
    - [0.0911645958075778, 0.0]
    - [-0.026662949944908587, 0.07811256749668007]
    - [-0.026662949944908587, -0.07811256749668007]
    - [1.2486943792492912e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00015764017324036545}
  stable: true
  collocation_multipliers:
  - [0.0911645958075778, 0.0]
  - [-0.026662949944908587, 0.07811256749668007]
  - [-0.026662949944908587, -0.07811256749668007]
  - [1.2486943792492912e-08, 0.0]
  arclength: 4.989513392165066
  newton_iterations: 6
- parameter: 7.463737939963424
  frequency_hz: 7.46373793996
  initial_state: [1.0765510142628425, -1.0553441589746009, 25.736915855825828, 26.099896988156406]
  metrics:
    stroke_amplitude_deg: 68.76545255711498
    mean_lift_N: 0.019677489635967445
    mean_lift_gf: 2.0065455212501155
    mean_drag_N: 0.012331692597186852
    lift_to_drag: 1.5956844107885353
    lift_coefficient: 1.417192637934267
    aero_power_W: 0.04946420747960213
    damping_power_W: 0.0008971325043585453
    input_power_W: 0.05037141094582424
    rotation_amplitude_deg: 66.80982436586984
    alpha_midstroke_deg: 24.816201227894183
    flip_phase_deg: -12.99462020835795
    flip_duration: 0.1575
    floquet_multipliers:
    - [-0.13079716368148245, 0.15307364926897607]
    - [-0.13079716368148245, -0.15307364926897607]
    - [0.011476636079845429, 0.0]
    - [1.6491230053895346e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00019993408313281376}
  stable: true
  collocation_multipliers:
  - [-0.13079716368148245, 0.15307364926897607]
  - [-0.13079716368148245, -0.15307364926897607]
  - [0.011476636079845429, 0.0]
  - [1.6491230053895346e-08, 0.0]
  arclength: 4.995079240352366
  newton_iterations: 4
- parameter: 7.466198189416937
  frequency_hz: 7.46619818942
  initial_state: [1.0766427841867674, -1.0548417198367173, 25.794790522623572, 26.024458019116533]
  metrics:
    stroke_amplitude_deg: 68.79771333722549
    mean_lift_N: 0.01971258768021391
    mean_lift_gf: 2.010124525726309
    mean_drag_N: 0.012355125003631605
    lift_to_drag: 1.595498845573775
    lift_coefficient: 1.4174546529430734
    aero_power_W: 0.04960303349963952
    damping_power_W: 0.0008979595816184962
    input_power_W: 0.050505542329996274
    rotation_amplitude_deg: 66.81474483547032
    alpha_midstroke_deg: 24.836359630380596
    flip_phase_deg: -12.987233468124554
    flip_duration: 0.158
    floquet_multipliers:
    - [0.1507686832083634, 0.4976742380699488]
    - [0.1507686832083634, -0.4976742380699488]
    - [0.040805380972250394, 0.0]
    - [7.056870516071776e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.007424786237282e-05}
  stable: true
  collocation_multipliers:
  - [0.1507686832083634, 0.4976742380699488]
  - [0.1507686832083634, -0.4976742380699488]
  - [0.040805380972250394, 0.0]
  - [7.056870516071776e-10, 0.0]
  arclength: 5.0023148429958555
  newton_iterations: 5
- parameter: 7.467559621785848
  frequency_hz: 7.46755962179
  initial_state: [1.0766844812247516, -1.0550112861116776, 25.836087479009926, 25.947117102898645]
  metrics:
    stroke_amplitude_deg: 68.8203871985235
    mean_lift_N: 0.019734631198216293
    mean_lift_gf: 2.0123723389961192
    mean_drag_N: 0.012371071660878152
    lift_to_drag: 1.5952240629746255
    lift_coefficient: 1.4175877933419787
    aero_power_W: 0.04969928480810608
    damping_power_W: 0.0008990039599668252
    input_power_W: 0.05059613065267819
    rotation_amplitude_deg: 66.81678828171896
    alpha_midstroke_deg: 24.792134856426358
    flip_phase_deg: -12.988663895396535
    flip_duration: 0.15775
    floquet_multipliers:
    - [0.04004027354593078, 0.4748988975614524]
    - [0.04004027354593078, -0.4748988975614524]
    - [0.03770769198574847, 0.0]
    - [9.032687123824455e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.265376357583312e-05}
  stable: true
  collocation_multipliers:
  - [0.04004027354593078, 0.4748988975614524]
  - [0.04004027354593078, -0.4748988975614524]
  - [0.03770769198574847, 0.0]
  - [9.032687123824455e-10, 0.0]
  arclength: 5.011721126432392
  newton_iterations: 4
- parameter: 7.472488790717351
  frequency_hz: 7.47248879072
  initial_state: [1.076830509297135, -1.052773139199515, 25.924174147256743, 25.81807422250724]
  metrics:
    stroke_amplitude_deg: 68.86841104926863
    mean_lift_N: 0.019796360119226725
    mean_lift_gf: 2.0186669371525165
    mean_drag_N: 0.012407735124609999
    lift_to_drag: 1.5954853903966593
    lift_coefficient: 1.4181665787284023
    aero_power_W: 0.04991959311346524
    damping_power_W: 0.0008989573147835593
    input_power_W: 0.05081654546952792
    rotation_amplitude_deg: 66.81837916784696
    alpha_midstroke_deg: 24.790909597179066
    flip_phase_deg: -12.965626361923004
    flip_duration: 0.1585
    floquet_multipliers:
    - [0.052972503661681936, 0.0]
    - [-0.020835625353986177, 0.043656709091880096]
    - [-0.020835625353986177, -0.043656709091880096]
    - [6.124356384568695e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.945484098447298e-05}
  stable: true
  collocation_multipliers:
  - [0.052972503661681936, 0.0]
  - [-0.020835625353986177, 0.043656709091880096]
  - [-0.020835625353986177, -0.043656709091880096]
  - [6.124356384568695e-08, 0.0]
  arclength: 5.023949294899889
  newton_iterations: 5
- parameter: 7.476980625506119
  frequency_hz: 7.47698062551
  initial_state: [1.076981555073197, -1.0501196077530845, 25.983613736709877, 25.657259628435384]
  metrics:
    stroke_amplitude_deg: 68.90268579951947
    mean_lift_N: 0.019845777666869218
    mean_lift_gf: 2.0237061246061825
    mean_drag_N: 0.012432563194564443
    lift_to_drag: 1.596274023006443
    lift_coefficient: 1.418586689125643
    aero_power_W: 0.05007535138239743
    damping_power_W: 0.0008978410250165649
    input_power_W: 0.050980912971587425
    rotation_amplitude_deg: 66.81492384884868
    alpha_midstroke_deg: 24.8274746402958
    flip_phase_deg: -12.947499453775874
    flip_duration: 0.1595
    floquet_multipliers:
    - [-0.11997141605388215, 0.08181933581644181]
    - [-0.11997141605388215, -0.08181933581644181]
    - [0.0028128853747905985, 0.0]
    - [1.2235497310079556e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001514402885984501}
  stable: true
  collocation_multipliers:
  - [-0.11997141605388215, 0.08181933581644181]
  - [-0.11997141605388215, -0.08181933581644181]
  - [0.0028128853747905985, 0.0]
  - [1.2235497310079556e-07, 0.0]
  arclength: 5.039845913907636
  newton_iterations: 5
- parameter: 7.483087940152612
  frequency_hz: 7.48308794015
  initial_state: [1.077189203655747, -1.0504209631547496, 26.150002040026017, 25.260456987462632]
  metrics:
    stroke_amplitude_deg: 68.99650965209737
    mean_lift_N: 0.01993844820712129
    mean_lift_gf: 2.0331558898422286
    mean_drag_N: 0.012495589985241161
    lift_to_drag: 1.5956387998222625
    lift_coefficient: 1.4190182619990512
    aero_power_W: 0.050466371896750475
    damping_power_W: 0.0009016242259499959
    input_power_W: 0.051354763866057626
    rotation_amplitude_deg: 66.82820999638963
    alpha_midstroke_deg: 24.843464920052146
    flip_phase_deg: -12.959690509929482
    flip_duration: 0.15975
    floquet_multipliers:
    - [-0.10657663398981612, 0.11775508738234129]
    - [-0.10657663398981612, -0.11775508738234129]
    - [0.0007994925297379959, 0.0]
    - [3.5895569700775103e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00025766366441402113}
  stable: true
  collocation_multipliers:
  - [-0.10657663398981612, 0.11775508738234129]
  - [-0.10657663398981612, -0.11775508738234129]
  - [0.0007994925297379959, 0.0]
  - [3.5895569700775103e-07, 0.0]
  arclength: 5.060511518617707
  newton_iterations: 7
- parameter: 7.486183491789263
  frequency_hz: 7.48618349179
  initial_state: [1.0773939997751707, -1.049345605271795, 26.18966218856682, 25.093363431170197]
  metrics:
    stroke_amplitude_deg: 69.0256104023461
    mean_lift_N: 0.019971431247054562
    mean_lift_gf: 2.036519223899554
    mean_drag_N: 0.012508568357973817
    lift_to_drag: 1.5966200667819357
    lift_coefficient: 1.4189931974091545
    aero_power_W: 0.05056329115014735
    damping_power_W: 0.0009011384073543121
    input_power_W: 0.051461591202053875
    rotation_amplitude_deg: 66.82852214560691
    alpha_midstroke_deg: 24.803659389573916
    flip_phase_deg: -12.961169912655597
    flip_duration: 0.16025
    floquet_multipliers:
    - [-0.0342346335088708, 0.01868860424464355]
    - [-0.0342346335088708, -0.01868860424464355]
    - [0.00633040055112341, 0.0]
    - [7.360752191859671e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.5154832594321145e-05}
  stable: true
  collocation_multipliers:
  - [-0.0342346335088708, 0.01868860424464355]
  - [-0.0342346335088708, -0.01868860424464355]
  - [0.00633040055112341, 0.0]
  - [7.360752191859671e-07, 0.0]
  arclength: 5.072910881443749
  newton_iterations: 4
- parameter: 7.489707709222855
  frequency_hz: 7.48970770922
  initial_state: [1.077678555392504, -1.048487344073174, 26.236043889626146, 24.87588948361662]
  metrics:
    stroke_amplitude_deg: 69.06233357284214
    mean_lift_N: 0.020009257518176664
    mean_lift_gf: 2.0403764300935245
    mean_drag_N: 0.012522215532574488
    lift_to_drag: 1.5979007441714979
    lift_coefficient: 1.4188330894705419
    aero_power_W: 0.050673590654510464
    damping_power_W: 0.0009008259173794342
    input_power_W: 0.051584174526663036
    rotation_amplitude_deg: 66.8255964525362
    alpha_midstroke_deg: 24.830253906315686
    flip_phase_deg: -12.969180192853782
    flip_duration: 0.16050000000000003
    floquet_multipliers:
    - [-0.10703997158973147, 0.17577153496152553]
    - [-0.10703997158973147, -0.17577153496152553]
    - [0.00013237319804636674, 0.0]
    - [1.288157018943864e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00018916566684795905}
  stable: true
  collocation_multipliers:
  - [-0.10703997158973147, 0.17577153496152553]
  - [-0.10703997158973147, -0.17577153496152553]
  - [0.00013237319804636674, 0.0]
  - [1.288157018943864e-06, 0.0]
  arclength: 5.089030053117605
  newton_iterations: 5
- parameter: 7.494600539072581
  frequency_hz: 7.49460053907
  initial_state: [1.0779228051526244, -1.0494783567446346, 26.37336534168856, 24.535768866035323]
  metrics:
    stroke_amplitude_deg: 69.14449344581583
    mean_lift_N: 0.02008437775348293
    mean_lift_gf: 2.048036562279976
    mean_drag_N: 0.01257143958883787
    lift_to_drag: 1.5976195575338696
    lift_coefficient: 1.41892282107852
    aero_power_W: 0.05098944672110215
    damping_power_W: 0.0009043049073527223
    input_power_W: 0.05188806448736859
    rotation_amplitude_deg: 66.83320086158784
    alpha_midstroke_deg: 24.824062271225923
    flip_phase_deg: -12.989010850625862
    flip_duration: 0.16050000000000003
    floquet_multipliers:
    - [-0.09590879348355695, 0.2292557020630853]
    - [-0.09590879348355695, -0.2292557020630853]
    - [4.3415255150200825e-06, 9.777066143604535e-06]
    - [4.3415255150200825e-06, -9.777066143604535e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010960403211166638}
  stable: true
  collocation_multipliers:
  - [-0.09590879348355695, 0.2292557020630853]
  - [-0.09590879348355695, -0.2292557020630853]
  - [4.3415255150200825e-06, 9.777066143604535e-06]
  - [4.3415255150200825e-06, -9.777066143604535e-06]
  arclength: 5.1099849762936165
  newton_iterations: 5
- parameter: 7.501097712409941
  frequency_hz: 7.50109771241
  initial_state: [1.078530682902039, -1.0497354718769554, 26.489863223953645, 24.094432659399384]
  metrics:
    stroke_amplitude_deg: 69.2338339745225
    mean_lift_N: 0.02016337627003288
    mean_lift_gf: 2.0560921690926954
    mean_drag_N: 0.01260528319340367
    lift_to_drag: 1.599597245112617
    lift_coefficient: 1.418369603778218
    aero_power_W: 0.051251982500396406
    damping_power_W: 0.0009057259839708807
    input_power_W: 0.05216591245156793
    rotation_amplitude_deg: 66.83357080817572
    alpha_midstroke_deg: 24.77541653594924
    flip_phase_deg: -13.020222915255465
    flip_duration: 0.16075
    floquet_multipliers:
    - [0.037983678903889796, 0.3487700790080809]
    - [0.037983678903889796, -0.3487700790080809]
    - [0.003821227191574054, 0.0]
    - [1.4938193050248433e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00015726682070902842}
  stable: true
  collocation_multipliers:
  - [0.037983678903889796, 0.3487700790080809]
  - [0.037983678903889796, -0.3487700790080809]
  - [0.003821227191574054, 0.0]
  - [1.4938193050248433e-08, 0.0]
  arclength: 5.137226376422432
  newton_iterations: 5
- parameter: 7.511127587346355
  frequency_hz: 7.51112758735
  initial_state: [1.0794376646758586, -1.0518715040788198, 26.715316159446928, 23.4028394596644]
  metrics:
    stroke_amplitude_deg: 69.39498065395841
    mean_lift_N: 0.020299782732358412
    mean_lift_gf: 2.070001757211526
    mean_drag_N: 0.01267427129961822
    lift_to_drag: 1.601652848710118
    lift_coefficient: 1.4175473174991386
    aero_power_W: 0.051756521659468174
    damping_power_W: 0.0009106138035245229
    input_power_W: 0.0526767909967048
    rotation_amplitude_deg: 66.84770108523479
    alpha_midstroke_deg: 24.773879985770833
    flip_phase_deg: -13.077319281870231
    flip_duration: 0.16050000000000003
    floquet_multipliers:
    - [-0.02089401465134036, 0.29650775151089]
    - [-0.02089401465134036, -0.29650775151089]
    - [0.002477874291412516, 0.0]
    - [3.1070103248757194e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00018329768251657536}
  stable: true
  collocation_multipliers:
  - [-0.02089401465134036, 0.29650775151089]
  - [-0.02089401465134036, -0.29650775151089]
  - [0.002477874291412516, 0.0]
  - [3.1070103248757194e-08, 0.0]
  arclength: 5.172640196589892
  newton_iterations: 8
- parameter: 7.514309293979374
  frequency_hz: 7.51430929398
  initial_state: [1.0796063361513906, -1.0529204917346011, 26.81406848460704, 23.166484182280904]
  metrics:
    stroke_amplitude_deg: 69.45456148115467
    mean_lift_N: 0.020351823466945418
    mean_lift_gf: 2.075308435290891
    mean_drag_N: 0.012709349828208193
    lift_to_drag: 1.6013268768300704
    lift_coefficient: 1.4175429189266247
    aero_power_W: 0.05198263519313195
    damping_power_W: 0.0009134612886735399
    input_power_W: 0.05289253949947874
    rotation_amplitude_deg: 66.85596120890978
    alpha_midstroke_deg: 24.826264830661223
    flip_phase_deg: -13.09425604266215
    flip_duration: 0.16050000000000003
    floquet_multipliers:
    - [-0.005402293481923275, 0.3053138304513349]
    - [-0.005402293481923275, -0.3053138304513349]
    - [0.003146765354336549, 0.0]
    - [2.240193006660884e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.72492257019289e-05}
  stable: true
  collocation_multipliers:
  - [-0.005402293481923275, 0.3053138304513349]
  - [-0.005402293481923275, -0.3053138304513349]
  - [0.003146765354336549, 0.0]
  - [2.240193006660884e-08, 0.0]
  arclength: 5.1938884886903685
  newton_iterations: 4
- parameter: 7.521803937024668
  frequency_hz: 7.52180393702
  initial_state: [1.080476968647156, -1.0550853288377393, 26.971651471270093, 22.65686052680932]
  metrics:
    stroke_amplitude_deg: 69.57982272379496
    mean_lift_N: 0.02045049185027175
    mean_lift_gf: 2.0853698103095093
    mean_drag_N: 0.012751986005127065
    lift_to_drag: 1.6037103430045658
    lift_coefficient: 1.4164644364731782
    aero_power_W: 0.05232523556427264
    damping_power_W: 0.0009168297613192907
    input_power_W: 0.053249940113344
    rotation_amplitude_deg: 66.8570363761116
    alpha_midstroke_deg: 25.05889281269789
    flip_phase_deg: -13.145786124622784
    flip_duration: 0.16
    floquet_multipliers:
    - [0.07576023639366439, 0.3386305377813786]
    - [0.07576023639366439, -0.3386305377813786]
    - [0.0075298912117068816, 0.0]
    - [7.258809784361015e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00014788350438161608}
  stable: true
  collocation_multipliers:
  - [0.07576023639366439, 0.3386305377813786]
  - [0.07576023639366439, -0.3386305377813786]
  - [0.0075298912117068816, 0.0]
  - [7.258809784361015e-09, 0.0]
  arclength: 5.221511268420987
  newton_iterations: 5
- parameter: 7.523552527721174
  frequency_hz: 7.52355252772
  initial_state: [1.080463564824345, -1.0556775578853692, 27.037898136078738, 22.534515335269326]
  metrics:
    stroke_amplitude_deg: 69.61358996601113
    mean_lift_N: 0.02048281995221034
    mean_lift_gf: 2.088666359277668
    mean_drag_N: 0.012777356461830864
    lift_to_drag: 1.6030561574608653
    lift_coefficient: 1.4166688413300126
    aero_power_W: 0.05248040592508653
    damping_power_W: 0.0009189002545700493
    input_power_W: 0.053392560648865606
    rotation_amplitude_deg: 66.8664624793973
    alpha_midstroke_deg: 24.771896048737524
    flip_phase_deg: -13.151560873312844
    flip_duration: 0.16025
    floquet_multipliers:
    - [0.1374893448005229, 0.3505290601693661]
    - [0.1374893448005229, -0.3505290601693661]
    - [0.010449305535410108, 0.0]
    - [4.326912156172323e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.000126338401998256}
  stable: true
  collocation_multipliers:
  - [0.1374893448005229, 0.3505290601693661]
  - [0.1374893448005229, -0.3505290601693661]
  - [0.010449305535410108, 0.0]
  - [4.326912156172323e-09, 0.0]
  arclength: 5.23946607524589
  newton_iterations: 4
- parameter: 7.524189494981637
  frequency_hz: 7.52418949498
  initial_state: [1.0804743871422555, -1.0559076415387743, 27.060738742211992, 22.48679689826932]
  metrics:
    stroke_amplitude_deg: 69.6260514178312
    mean_lift_N: 0.020494240728249243
    mean_lift_gf: 2.0898309543268336
    mean_drag_N: 0.012785827006733433
    lift_to_drag: 1.6028873781458413
    lift_coefficient: 1.4167115094022016
    aero_power_W: 0.05253359761127404
    damping_power_W: 0.0009196231947943514
    input_power_W: 0.05344192245703482
    rotation_amplitude_deg: 66.86940483503903
    alpha_midstroke_deg: 24.791237306817415
    flip_phase_deg: -13.154486602696435
    flip_duration: 0.16
    floquet_multipliers:
    - [0.07402648336661294, 0.3395152111876156]
    - [0.07402648336661294, -0.3395152111876156]
    - [0.00641987176033251, 0.0]
    - [8.25974997315404e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00021141359655712114}
  stable: true
  collocation_multipliers:
  - [0.07402648336661294, 0.3395152111876156]
  - [0.07402648336661294, -0.3395152111876156]
  - [0.00641987176033251, 0.0]
  - [8.25974997315404e-09, 0.0]
  arclength: 5.245301387463983
  newton_iterations: 4
- parameter: 7.524792367398439
  frequency_hz: 7.5247923674
  initial_state: [1.0805124047790724, -1.0561160541247032, 27.078599600361215, 22.44308374659656]
  metrics:
    stroke_amplitude_deg: 69.63730150425927
    mean_lift_N: 0.020503815522512868
    mean_lift_gf: 2.090807311621488
    mean_drag_N: 0.012791887172148856
    lift_to_drag: 1.6028765143547241
    lift_coefficient: 1.4166884331897873
    aero_power_W: 0.052574483959059004
    damping_power_W: 0.000920150727734162
    input_power_W: 0.05348108451072295
    rotation_amplitude_deg: 66.8709642715834
    alpha_midstroke_deg: 24.79966195819686
    flip_phase_deg: -13.157985285656054
    flip_duration: 0.16
    floquet_multipliers:
    - [-0.008674202952094506, 0.30183484430557816]
    - [-0.008674202952094506, -0.30183484430557816]
    - [0.002902972148961725, 0.0]
    - [2.3895952408301438e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0002533638985481126}
  stable: true
  collocation_multipliers:
  - [-0.008674202952094506, 0.30183484430557816]
  - [-0.008674202952094506, -0.30183484430557816]
  - [0.002902972148961725, 0.0]
  - [2.3895952408301438e-08, 0.0]
  arclength: 5.249094340405744
  newton_iterations: 4
- parameter: 7.5260655453941805
  frequency_hz: 7.52606554539
  initial_state: [1.0806640279188926, -1.0565219535261927, 27.105666276879976, 22.358920426394995]
  metrics:
    stroke_amplitude_deg: 69.65902978664514
    mean_lift_N: 0.020520765995644362
    mean_lift_gf: 2.0925357788484713
    mean_drag_N: 0.012799045490462596
    lift_to_drag: 1.6033044035147561
    lift_coefficient: 1.416495841708752
    aero_power_W: 0.052633215713353575
    damping_power_W: 0.0009207689498296928
    input_power_W: 0.053542201828536876
    rotation_amplitude_deg: 66.87081463213191
    alpha_midstroke_deg: 25.01951478844486
    flip_phase_deg: -13.166922443166262
    flip_duration: 0.16025
    floquet_multipliers:
    - [-0.14703268237079198, 0.14398729953493133]
    - [-0.14703268237079198, -0.14398729953493133]
    - [0.002708087130109789, 0.0]
    - [5.4138957581722755e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0002200663073985114}
  stable: true
  collocation_multipliers:
  - [-0.14703268237079198, 0.14398729953493133]
  - [-0.14703268237079198, -0.14398729953493133]
  - [0.002708087130109789, 0.0]
  - [5.4138957581722755e-08, 0.0]
  arclength: 5.254025179230033
  newton_iterations: 4
- parameter: 7.527264535094049
  frequency_hz: 7.52726453509
  initial_state: [1.0808490362570828, -1.0568907522367577, 27.12491049250584, 22.286407255194735]
  metrics:
    stroke_amplitude_deg: 69.67829175598449
    mean_lift_N: 0.020534650456032554
    mean_lift_gf: 2.0939515997851004
    mean_drag_N: 0.012802569604272614
    lift_to_drag: 1.603947573866695
    lift_coefficient: 1.4162193960885219
    aero_power_W: 0.05267253254381685
    damping_power_W: 0.000921067140965144
    input_power_W: 0.053587030940562136
    rotation_amplitude_deg: 66.87233599975653
    alpha_midstroke_deg: 25.04897371234166
    flip_phase_deg: -13.176124198034387
    flip_duration: 0.16
    floquet_multipliers:
    - [-0.18186185428520096, 0.07527732734761937]
    - [-0.18186185428520096, -0.07527732734761937]
    - [0.011662244083328244, 0.0]
    - [1.3939521580213842e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001225808578038375}
  stable: true
  collocation_multipliers:
  - [-0.18186185428520096, 0.07527732734761937]
  - [-0.18186185428520096, -0.07527732734761937]
  - [0.011662244083328244, 0.0]
  - [1.3939521580213842e-08, 0.0]
  arclength: 5.260435269701609
  newton_iterations: 4
- parameter: 7.528615842008959
  frequency_hz: 7.52861584201
  initial_state: [1.081083155671635, -1.057357730467826, 27.14530316002361, 22.201932166758603]
  metrics:
    stroke_amplitude_deg: 69.70062546547844
    mean_lift_N: 0.02054997944198226
    mean_lift_gf: 2.0955147213352427
    mean_drag_N: 0.012805592293027964
    lift_to_drag: 1.6047660250100846
    lift_coefficient: 1.4158600825838938
    aero_power_W: 0.052712973255971414
    damping_power_W: 0.0009213771256629123
    input_power_W: 0.05363476438275278
    rotation_amplitude_deg: 66.87306916808957
    alpha_midstroke_deg: 25.01895197513936
    flip_phase_deg: -13.187650374939041
    flip_duration: 0.15975
    floquet_multipliers:
    - [-0.20320232560902626, 0.0946662526072921]
    - [-0.20320232560902626, -0.0946662526072921]
    - [0.013300433891855092, 0.0]
    - [9.466111924833652e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.718895071517551e-06}
  stable: true
  collocation_multipliers:
  - [-0.20320232560902626, 0.0946662526072921]
  - [-0.20320232560902626, -0.0946662526072921]
  - [0.013300433891855092, 0.0]
  - [9.466111924833652e-09, 0.0]
  arclength: 5.2687683873146565
  newton_iterations: 4
- parameter: 7.530419957121381
  frequency_hz: 7.53041995712
  initial_state: [1.0813959480989974, -1.058056167004278, 27.175396639048785, 22.085262917312953]
  metrics:
    stroke_amplitude_deg: 69.73195137514163
    mean_lift_N: 0.020571470403303996
    mean_lift_gf: 2.0977061895044686
    mean_drag_N: 0.01281074504774848
    lift_to_drag: 1.605798127012096
    lift_coefficient: 1.4153891946007389
    aero_power_W: 0.05277343927048002
    damping_power_W: 0.000921940885981604
    input_power_W: 0.05370407464307271
    rotation_amplitude_deg: 66.8733734303569
    alpha_midstroke_deg: 25.030856247459795
    flip_phase_deg: -13.20346734001781
    flip_duration: 0.15975
    floquet_multipliers:
    - [-0.10557702244343056, 0.22626176501280296]
    - [-0.10557702244343056, -0.22626176501280296]
    - [-4.719116755483408e-06, 8.843573592737015e-06]
    - [-4.719116755483408e-06, -8.843573592737015e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00016189621865515862}
  stable: true
  collocation_multipliers:
  - [-0.10557702244343056, 0.22626176501280296]
  - [-0.10557702244343056, -0.22626176501280296]
  - [-4.719116755483408e-06, 8.843573592737015e-06]
  - [-4.719116755483408e-06, -8.843573592737015e-06]
  arclength: 5.279601440211619
  newton_iterations: 4
- parameter: 7.533115302594559
  frequency_hz: 7.53311530259
  initial_state: [1.0815463194477086, -1.0589712859212972, 27.255604792154053, 21.90316223148172]
  metrics:
    stroke_amplitude_deg: 69.78137196417539
    mean_lift_N: 0.020614358496173844
    mean_lift_gf: 2.102079557868777
    mean_drag_N: 0.012837865107323964
    lift_to_drag: 1.605746619382487
    lift_coefficient: 1.4153184178539835
    aero_power_W: 0.0529552915866434
    damping_power_W: 0.0009241320879454771
    input_power_W: 0.053879955699406935
    rotation_amplitude_deg: 66.87571402841075
    alpha_midstroke_deg: 25.011681560785046
    flip_phase_deg: -13.217507752921788
    flip_duration: 0.1595
    floquet_multipliers:
    - [0.08290278138609591, 0.335562691106935]
    - [0.08290278138609591, -0.335562691106935]
    - [0.007271430884259725, 0.0]
    - [7.227524962339673e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.87426235137055e-06}
  stable: true
  collocation_multipliers:
  - [0.08290278138609591, 0.335562691106935]
  - [0.08290278138609591, -0.335562691106935]
  - [0.007271430884259725, 0.0]
  - [7.227524962339673e-09, 0.0]
  arclength: 5.286642924594644
  newton_iterations: 7
- parameter: 7.533705814538136
  frequency_hz: 7.53370581454
  initial_state: [1.0815782484852638, -1.059193572104021, 27.27442764596411, 21.85958537422574]
  metrics:
    stroke_amplitude_deg: 69.79284655170203
    mean_lift_N: 0.020624217766172875
    mean_lift_gf: 2.1030849236153912
    mean_drag_N: 0.012844408444799248
    lift_to_drag: 1.6056961949480595
    lift_coefficient: 1.4153078605938039
    aero_power_W: 0.05299830261161573
    damping_power_W: 0.0009246908884148199
    input_power_W: 0.05392105297890007
    rotation_amplitude_deg: 66.87798078436676
    alpha_midstroke_deg: 25.018732068257865
    flip_phase_deg: -13.220878803136623
    flip_duration: 0.1595
    floquet_multipliers:
    - [0.04129969318421657, 0.3260384243083662]
    - [0.04129969318421657, -0.3260384243083662]
    - [0.004329528354730932, 0.0]
    - [1.327947433527016e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.5988190572567264e-05}
  stable: true
  collocation_multipliers:
  - [0.04129969318421657, 0.3260384243083662]
  - [0.04129969318421657, -0.3260384243083662]
  - [0.004329528354730932, 0.0]
  - [1.327947433527016e-08, 0.0]
  arclength: 5.290867815224459
  newton_iterations: 3
- parameter: 7.534630303443467
  frequency_hz: 7.53463030344
  initial_state: [1.08165178120258, -1.059551074663438, 27.30110421861375, 21.793066944986588]
  metrics:
    stroke_amplitude_deg: 69.81051756978782
    mean_lift_N: 0.02063877254305498
    mean_lift_gf: 2.104569097811687
    mean_drag_N: 0.012853117878428537
    lift_to_drag: 1.6057405478007132
    lift_coefficient: 1.4152423772046894
    aero_power_W: 0.053058488272423085
    damping_power_W: 0.0009254622975590216
    input_power_W: 0.053979632376769796
    rotation_amplitude_deg: 66.88034252387993
    alpha_midstroke_deg: 25.023300209565008
    flip_phase_deg: -13.226794696208394
    flip_duration: 0.1595
    floquet_multipliers:
    - [-0.000254490833012537, 0.30816100445059325]
    - [-0.000254490833012537, -0.30816100445059325]
    - [0.002395483255960742, 0.0]
    - [2.7079867500609183e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.999671398594793e-05}
  stable: true
  collocation_multipliers:
  - [-0.000254490833012537, 0.30816100445059325]
  - [-0.000254490833012537, -0.30816100445059325]
  - [0.002395483255960742, 0.0]
  - [2.7079867500609183e-08, 0.0]
  arclength: 5.296360173043219
  newton_iterations: 3
- parameter: 7.536102177520575
  frequency_hz: 7.53610217752
  initial_state: [1.0818071455993616, -1.0601201523167678, 27.33825091732287, 21.693343915049947]
  metrics:
    stroke_amplitude_deg: 69.83781169320419
    mean_lift_N: 0.02066027571198512
    mean_lift_gf: 2.1067618108105335
    mean_drag_N: 0.012864020676207925
    lift_to_drag: 1.606051189749439
    lift_coefficient: 1.4150568316200538
    aero_power_W: 0.05314055046572735
    damping_power_W: 0.0009264669853276231
    input_power_W: 0.054061926005369215
    rotation_amplitude_deg: 66.88159362760969
    alpha_midstroke_deg: 25.02016219128791
    flip_phase_deg: -13.236996861601318
    flip_duration: 0.1595
    floquet_multipliers:
    - [-0.08146159249080337, 0.24576640520843082]
    - [-0.08146159249080337, -0.24576640520843082]
    - [0.00011263518498301858, 0.0]
    - [7.863538395578936e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.417802993643798e-05}
  stable: true
  collocation_multipliers:
  - [-0.08146159249080337, 0.24576640520843082]
  - [-0.08146159249080337, -0.24576640520843082]
  - [0.00011263518498301858, 0.0]
  - [7.863538395578936e-07, 0.0]
  arclength: 5.303500238207607
  newton_iterations: 4
- parameter: 7.5381303172814915
  frequency_hz: 7.53813031728
  initial_state: [1.0821036729428493, -1.0609108921222437, 27.378051179013468, 21.570932521136747]
  metrics:
    stroke_amplitude_deg: 69.87349578220767
    mean_lift_N: 0.020686239046137575
    mean_lift_gf: 2.109409334088356
    mean_drag_N: 0.012872895396521842
    lift_to_drag: 1.6069608591495925
    lift_coefficient: 1.4146268101424149
    aero_power_W: 0.05322348347063532
    damping_power_W: 0.0009273199924331534
    input_power_W: 0.054151726374982376
    rotation_amplitude_deg: 66.88204940907083
    alpha_midstroke_deg: 25.045383435738557
    flip_phase_deg: -13.25254276209673
    flip_duration: 0.15925000000000003
    floquet_multipliers:
    - [-0.14644265665177664, 0.16347693802377372]
    - [-0.14644265665177664, -0.16347693802377372]
    - [0.0020953141341586057, 0.0]
    - [6.065809343418804e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.704307462912804e-05}
  stable: true
  collocation_multipliers:
  - [-0.14644265665177664, 0.16347693802377372]
  - [-0.14644265665177664, -0.16347693802377372]
  - [0.0020953141341586057, 0.0]
  - [6.065809343418804e-08, 0.0]
  arclength: 5.312782322921311
  newton_iterations: 4
- parameter: 7.54055621473808
  frequency_hz: 7.54055621474
  initial_state: [1.0824786053077604, -1.0619386328748468, 27.4257883529499, 21.424022347825858]
  metrics:
    stroke_amplitude_deg: 69.91724049308127
    mean_lift_N: 0.02071735085316826
    mean_lift_gf: 2.112581855492779
    mean_drag_N: 0.012883193245079982
    lift_to_drag: 1.6080912906495521
    lift_coefficient: 1.414071827551522
    aero_power_W: 0.05332201616521917
    damping_power_W: 0.0009283700271513729
    input_power_W: 0.054259003436057635
    rotation_amplitude_deg: 66.88319353749716
    alpha_midstroke_deg: 25.01143854182878
    flip_phase_deg: -13.27201962399284
    flip_duration: 0.15875
    floquet_multipliers:
    - [-0.06759444557371827, 0.2590395927185272]
    - [-0.06759444557371827, -0.2590395927185272]
    - [0.0005200894275667725, 0.0]
    - [1.6470159002876348e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00015881684405142467}
  stable: true
  collocation_multipliers:
  - [-0.06759444557371827, 0.2590395927185272]
  - [-0.06759444557371827, -0.2590395927185272]
  - [0.0005200894275667725, 0.0]
  - [1.6470159002876348e-07, 0.0]
  arclength: 5.324849033049127
  newton_iterations: 4
- parameter: 7.543833883919994
  frequency_hz: 7.54383388392
  initial_state: [1.0826676237712827, -1.0632186142412878, 27.5299819554503, 21.185229357876917]
  metrics:
    stroke_amplitude_deg: 69.98158852515596
    mean_lift_N: 0.0207720525267669
    mean_lift_gf: 2.118159873837335
    mean_drag_N: 0.012918928326714593
    lift_to_drag: 1.6078773719808563
    lift_coefficient: 1.4139698765310467
    aero_power_W: 0.05356029623419806
    damping_power_W: 0.0009314946058769237
    input_power_W: 0.054486870334033724
    rotation_amplitude_deg: 66.89049307841499
    alpha_midstroke_deg: 24.99727118970975
    flip_phase_deg: -13.291070288408049
    flip_duration: 0.15875
    floquet_multipliers:
    - [0.11319984711916559, 0.34207838704495447]
    - [0.11319984711916559, -0.34207838704495447]
    - [0.005956537405325338, 0.0]
    - [7.7843914937122e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.0306270319645e-05}
  stable: true
  collocation_multipliers:
  - [0.11319984711916559, 0.34207838704495447]
  - [0.11319984711916559, -0.34207838704495447]
  - [0.005956537405325338, 0.0]
  - [7.7843914937122e-09, 0.0]
  arclength: 5.340535756215288
  newton_iterations: 5
- parameter: 7.545197786231394
  frequency_hz: 7.54519778623
  initial_state: [1.0827318709423137, -1.0637444618877938, 27.57447203273983, 21.085027722747483]
  metrics:
    stroke_amplitude_deg: 70.00831520440018
    mean_lift_N: 0.020795208380767906
    mean_lift_gf: 2.1205211138123525
    mean_drag_N: 0.012934391851103618
    lift_to_drag: 1.6077453520935017
    lift_coefficient: 1.4139541863670182
    aero_power_W: 0.053663252861578414
    damping_power_W: 0.0009328996369697806
    input_power_W: 0.05458399620535697
    rotation_amplitude_deg: 66.89658185999943
    alpha_midstroke_deg: 25.01623443833564
    flip_phase_deg: -13.298717227564085
    flip_duration: 0.15875
    floquet_multipliers:
    - [0.02781669841204567, 0.315041887315012]
    - [0.02781669841204567, -0.315041887315012]
    - [0.004318251364029666, 0.0]
    - [1.3536584341760684e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0002227080103385992}
  stable: true
  collocation_multipliers:
  - [0.02781669841204567, 0.315041887315012]
  - [0.02781669841204567, -0.315041887315012]
  - [0.004318251364029666, 0.0]
  - [1.3536584341760684e-08, 0.0]
  arclength: 5.350732126273292
  newton_iterations: 4
- parameter: 7.550863367093933
  frequency_hz: 7.55086336709
  initial_state: [1.0837175106613175, -1.066461541368184, 27.682479487322627, 20.7632923726053]
  metrics:
    stroke_amplitude_deg: 70.11444336170887
    mean_lift_N: 0.02086729739708844
    mean_lift_gf: 2.1278721476843203
    mean_drag_N: 0.012954833768133635
    lift_to_drag: 1.6107730728601026
    lift_coefficient: 1.4124418340984353
    aero_power_W: 0.053881249322380795
    damping_power_W: 0.000935384099548655
    input_power_W: 0.05482576204004909
    rotation_amplitude_deg: 66.89963391578647
    alpha_midstroke_deg: 25.02214855953144
    flip_phase_deg: -13.346527165631665
    flip_duration: 0.158
    floquet_multipliers:
    - [-0.05707949438923894, 0.2676986390990776]
    - [-0.05707949438923894, -0.2676986390990776]
    - [0.000729480715195911, 0.0]
    - [1.0942904380993651e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00016650234816565151}
  stable: true
  collocation_multipliers:
  - [-0.05707949438923894, 0.2676986390990776]
  - [-0.05707949438923894, -0.2676986390990776]
  - [0.000729480715195911, 0.0]
  - [1.0942904380993651e-07, 0.0]
  arclength: 5.363987407348698
  newton_iterations: 6
- parameter: 7.554032162160108
  frequency_hz: 7.55403216216
  initial_state: [1.0838672823309408, -1.0675210865561189, 27.779579794331283, 20.551582061914022]
  metrics:
    stroke_amplitude_deg: 70.17319774921857
    mean_lift_N: 0.020918925931080412
    mean_lift_gf: 2.13313679300071
    mean_drag_N: 0.012987935582076249
    lift_to_drag: 1.610642876913339
    lift_coefficient: 1.4123806507953414
    aero_power_W: 0.054103731705406624
    damping_power_W: 0.000938096465409632
    input_power_W: 0.05503981035972828
    rotation_amplitude_deg: 66.90304531117003
    alpha_midstroke_deg: 25.010631054080292
    flip_phase_deg: -13.362222579170982
    flip_duration: 0.15775
    floquet_multipliers:
    - [0.08842441249739916, 0.3215817697328276]
    - [0.08842441249739916, -0.3215817697328276]
    - [0.007359225128887491, 0.0]
    - [7.142849446169578e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.666093823333934e-05}
  stable: true
  collocation_multipliers:
  - [0.08842441249739916, 0.3215817697328276]
  - [0.08842441249739916, -0.3215817697328276]
  - [0.007359225128887491, 0.0]
  - [7.142849446169578e-09, 0.0]
  arclength: 5.377242688424103
  newton_iterations: 6
- parameter: 7.556905576410923
  frequency_hz: 7.55690557641
  initial_state: [1.08415539221393, -1.0687263105933595, 27.856069803176094, 20.370361479806128]
  metrics:
    stroke_amplitude_deg: 70.22814643044235
    mean_lift_N: 0.020962395024139973
    mean_lift_gf: 2.137569406896338
    mean_drag_N: 0.013010524194531251
    lift_to_drag: 1.611187582507333
    lift_coefficient: 1.4120272188229728
    aero_power_W: 0.054273213216599864
    damping_power_W: 0.0009402321894197842
    input_power_W: 0.055208621405765906
    rotation_amplitude_deg: 66.90825640113526
    alpha_midstroke_deg: 25.01332954141672
    flip_phase_deg: -13.380984998561036
    flip_duration: 0.15775
    floquet_multipliers:
    - [-0.07875005239489732, 0.2519746232081012]
    - [-0.07875005239489732, -0.2519746232081012]
    - [0.0001445937233836588, 0.0]
    - [5.643026737124492e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.737766187434128e-05}
  stable: true
  collocation_multipliers:
  - [-0.07875005239489732, 0.2519746232081012]
  - [-0.07875005239489732, -0.2519746232081012]
  - [0.0001445937233836588, 0.0]
  - [5.643026737124492e-07, 0.0]
  arclength: 5.390497969499509
  newton_iterations: 5
- parameter: 7.560324033892547
  frequency_hz: 7.56032403389
  initial_state: [1.0847752612465387, -1.0705885497441474, 27.926116737692745, 20.184408358328046]
  metrics:
    stroke_amplitude_deg: 70.29614673269607
    mean_lift_N: 0.02100763636704546
    mean_lift_gf: 2.1421827399821
    mean_drag_N: 0.013024323134825818
    lift_to_drag: 1.6129541742459546
    lift_coefficient: 1.4110613726247543
    aero_power_W: 0.05441443743726709
    damping_power_W: 0.000941994372283577
    input_power_W: 0.055363387325623306
    rotation_amplitude_deg: 66.90953088772694
    alpha_midstroke_deg: 25.008609069908037
    flip_phase_deg: -13.410177095923029
    flip_duration: 0.157
    floquet_multipliers:
    - [-0.06510604258197945, 0.26386146290517903]
    - [-0.06510604258197945, -0.26386146290517903]
    - [0.000377365374452423, 0.0]
    - [2.0749867330044418e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012563386036575222}
  stable: true
  collocation_multipliers:
  - [-0.06510604258197945, 0.26386146290517903]
  - [-0.06510604258197945, -0.26386146290517903]
  - [0.000377365374452423, 0.0]
  - [2.0749867330044418e-07, 0.0]
  arclength: 5.407729834897536
  newton_iterations: 4
- parameter: 7.563986732964767
  frequency_hz: 7.56398673296
  initial_state: [1.0850289351727676, -1.0720085708314793, 28.03521671648061, 19.942799167112735]
  metrics:
    stroke_amplitude_deg: 70.36678827468921
    mean_lift_N: 0.0210666451318509
    mean_lift_gf: 2.148199959400091
    mean_drag_N: 0.01305972777400973
    lift_to_drag: 1.6130998667350327
    lift_coefficient: 1.4108179468405553
    aero_power_W: 0.05466162070778327
    damping_power_W: 0.0009450880947622889
    input_power_W: 0.055604038711967785
    rotation_amplitude_deg: 66.91382884961861
    alpha_midstroke_deg: 24.985503350043683
    flip_phase_deg: -13.431039316839813
    flip_duration: 0.15675
    floquet_multipliers:
    - [0.07562974086965568, 0.33628901899218544]
    - [0.07562974086965568, -0.33628901899218544]
    - [0.002926363695844787, 0.0]
    - [1.6122542923631706e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.801972373995825e-05}
  stable: true
  collocation_multipliers:
  - [0.07562974086965568, 0.33628901899218544]
  - [0.07562974086965568, -0.33628901899218544]
  - [0.002926363695844787, 0.0]
  - [1.6122542923631706e-08, 0.0]
  arclength: 5.418930547406253
  newton_iterations: 5
- parameter: 7.566514833803437
  frequency_hz: 7.5665148338
  initial_state: [1.0852707092932803, -1.0732086344407017, 28.110534747941387, 19.772679475505562]
  metrics:
    stroke_amplitude_deg: 70.41909290836753
    mean_lift_N: 0.021107809435189848
    mean_lift_gf: 2.152397550151157
    mean_drag_N: 0.013083337462238363
    lift_to_drag: 1.6133352438635806
    lift_coefficient: 1.4105325325706264
    aero_power_W: 0.05483188022571334
    damping_power_W: 0.0009474886459866515
    input_power_W: 0.0557691392529838
    rotation_amplitude_deg: 66.92489416335792
    alpha_midstroke_deg: 24.99200197738062
    flip_phase_deg: -13.448128502193114
    flip_duration: 0.15675
    floquet_multipliers:
    - [-0.0738025870316664, 0.2629241469483835]
    - [-0.0738025870316664, -0.2629241469483835]
    - [8.186212716978182e-05, 0.0]
    - [8.877358674571789e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018342794694728283}
  stable: true
  collocation_multipliers:
  - [-0.0738025870316664, 0.2629241469483835]
  - [-0.0738025870316664, -0.2629241469483835]
  - [8.186212716978182e-05, 0.0]
  - [8.877358674571789e-07, 0.0]
  arclength: 5.433491473667586
  newton_iterations: 4
- parameter: 7.570677610122895
  frequency_hz: 7.57067761012
  initial_state: [1.0860356970978353, -1.0754374014794137, 28.19256987990321, 19.581023831465544]
  metrics:
    stroke_amplitude_deg: 70.5006020316527
    mean_lift_N: 0.02116209365003137
    mean_lift_gf: 2.157932999549425
    mean_drag_N: 0.013098095742751373
    lift_to_drag: 1.615661853879996
    lift_coefficient: 1.409340871210227
    aero_power_W: 0.054995279235432314
    damping_power_W: 0.0009494328940853527
    input_power_W: 0.05595077403461916
    rotation_amplitude_deg: 66.92630895815998
    alpha_midstroke_deg: 24.975730293346043
    flip_phase_deg: -13.480772881353571
    flip_duration: 0.15600000000000003
    floquet_multipliers:
    - [-0.10256577912971701, 0.2347846664225921]
    - [-0.10256577912971701, -0.2347846664225921]
    - [-5.662252565757801e-06, 7.232736167275143e-06]
    - [-5.662252565757801e-06, -7.232736167275143e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010834354316075009}
  stable: true
  collocation_multipliers:
  - [-0.10256577912971701, 0.2347846664225921]
  - [-0.10256577912971701, -0.2347846664225921]
  - [-5.662252565757801e-06, 7.232736167275143e-06]
  - [-5.662252565757801e-06, -7.232736167275143e-06]
  arclength: 5.452420677807319
  newton_iterations: 5
- parameter: 7.577157322515734
  frequency_hz: 7.57715732252
  initial_state: [1.0867259890773922, -1.0784829582046758, 28.37505323873462, 19.19102848679198]
  metrics:
    stroke_amplitude_deg: 70.63245480209258
    mean_lift_N: 0.021264123634128072
    mean_lift_gf: 2.1683371624487537
    mean_drag_N: 0.013152390256013849
    lift_to_drag: 1.6167497481611894
    lift_coefficient: 1.4084416207612838
    aero_power_W: 0.05540032404013744
    damping_power_W: 0.0009547593948742526
    input_power_W: 0.056352449083963835
    rotation_amplitude_deg: 66.93624515232264
    alpha_midstroke_deg: 24.978708087427346
    flip_phase_deg: -13.522505511445004
    flip_duration: 0.1555
    floquet_multipliers:
    - [-0.0032883442242759983, 0.2990969516808192]
    - [-0.0032883442242759983, -0.2990969516808192]
    - [0.0011028586605980725, 0.0]
    - [5.290086124274167e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.674776501612948e-05}
  stable: true
  collocation_multipliers:
  - [-0.0032883442242759983, 0.2990969516808192]
  - [-0.0032883442242759983, -0.2990969516808192]
  - [0.0011028586605980725, 0.0]
  - [5.290086124274167e-08, 0.0]
  arclength: 5.477028643188971
  newton_iterations: 5
- parameter: 7.584216429919745
  frequency_hz: 7.58421642992
  initial_state: [1.0877099322690527, -1.0820524207198798, 28.552483620457053, 18.838791592321577]
  metrics:
    stroke_amplitude_deg: 70.77598969373545
    mean_lift_N: 0.021368778268736822
    mean_lift_gf: 2.1790089652161364
    mean_drag_N: 0.013198370441031771
    lift_to_drag: 1.6190467121838366
    lift_coefficient: 1.407015643191784
    aero_power_W: 0.05578040940736506
    damping_power_W: 0.0009595735452467126
    input_power_W: 0.056743282193112074
    rotation_amplitude_deg: 66.93867488974178
    alpha_midstroke_deg: 24.986718567948007
    flip_phase_deg: -13.569062367306575
    flip_duration: 0.1545
    floquet_multipliers:
    - [0.16192286738070205, 0.2942449281799014]
    - [0.16192286738070205, -0.2942449281799014]
    - [0.0033019811122498985, 0.0]
    - [1.4069365859221855e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.814327921800249e-05}
  stable: true
  collocation_multipliers:
  - [0.16192286738070205, 0.2942449281799014]
  - [0.16192286738070205, -0.2942449281799014]
  - [0.0033019811122498985, 0.0]
  - [1.4069365859221855e-08, 0.0]
  arclength: 5.50901899818512
  newton_iterations: 5
- parameter: 7.5954750735389265
  frequency_hz: 7.59547507354
  initial_state: [1.0889493633436664, -1.0869526662898197, 28.849968551755868, 18.281998657848096]
  metrics:
    stroke_amplitude_deg: 70.99676391560884
    mean_lift_N: 0.021540551654994924
    mean_lift_gf: 2.196524975908687
    mean_drag_N: 0.013282513339523884
    lift_to_drag: 1.6217225689431947
    lift_coefficient: 1.4053432093710314
    aero_power_W: 0.05643688618475435
    damping_power_W: 0.0009676360770799824
    input_power_W: 0.05740350341801499
    rotation_amplitude_deg: 66.95474478847757
    alpha_midstroke_deg: 24.978815705070584
    flip_phase_deg: -13.63149637156319
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.06598267090333038, 0.31730548313039186]
    - [0.06598267090333038, -0.31730548313039186]
    - [0.0003279739671233819, 0.0]
    - [1.4645441631069287e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.7748809021641122e-05}
  stable: true
  collocation_multipliers:
  - [0.06598267090333038, 0.31730548313039186]
  - [0.06598267090333038, -0.31730548313039186]
  - [0.0003279739671233819, 0.0]
  - [1.4645441631069287e-07, 0.0]
  arclength: 5.550606459680113
  newton_iterations: 8
- parameter: 7.60204591282508
  frequency_hz: 7.60204591283
  initial_state: [1.089837145848605, -1.0900444718110218, 29.017775884909323, 18.03400220004075]
  metrics:
    stroke_amplitude_deg: 71.1302832224569
    mean_lift_N: 0.02164003777141861
    mean_lift_gf: 2.206669736497031
    mean_drag_N: 0.013327431656842272
    lift_to_drag: 1.6237215337966986
    lift_coefficient: 1.4041080631371339
    aero_power_W: 0.05680124314425577
    damping_power_W: 0.0009721330962479202
    input_power_W: 0.05777513483355631
    rotation_amplitude_deg: 66.96349027969585
    alpha_midstroke_deg: 24.991200709643604
    flip_phase_deg: -13.66518883665844
    flip_duration: 0.153
    floquet_multipliers:
    - [-0.07242461941968703, 0.24667105330388694]
    - [-0.07242461941968703, -0.24667105330388694]
    - [0.000137108098365335, 0.0]
    - [5.420842231426363e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.0438579809304144e-05}
  stable: true
  collocation_multipliers:
  - [-0.07242461941968703, 0.24667105330388694]
  - [-0.07242461941968703, -0.24667105330388694]
  - [0.000137108098365335, 0.0]
  - [5.420842231426363e-07, 0.0]
  arclength: 5.575558936577108
  newton_iterations: 5
- parameter: 7.610545422007521
  frequency_hz: 7.61054542201
  initial_state: [1.0907884171587616, -1.093484358415943, 29.2469855305078, 17.749658294449738]
  metrics:
    stroke_amplitude_deg: 71.29941693928676
    mean_lift_N: 0.0217732112623001
    mean_lift_gf: 2.2202496532761034
    mean_drag_N: 0.013394422904278743
    lift_to_drag: 1.6255430650427514
    lift_coefficient: 1.4029155736609165
    aero_power_W: 0.05731118263432647
    damping_power_W: 0.0009781611322862234
    input_power_W: 0.058285755905858876
    rotation_amplitude_deg: 66.9799478157587
    alpha_midstroke_deg: 24.96976114549372
    flip_phase_deg: -13.69793269712324
    flip_duration: 0.15225
    floquet_multipliers:
    - [0.022147399822659793, 0.3056972933893778]
    - [0.022147399822659793, -0.3056972933893778]
    - [0.0010584335384154213, 0.0]
    - [4.62021051957181e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.155639054611031e-05}
  stable: true
  collocation_multipliers:
  - [0.022147399822659793, 0.3056972933893778]
  - [0.022147399822659793, -0.3056972933893778]
  - [0.0010584335384154213, 0.0]
  - [4.62021051957181e-08, 0.0]
  arclength: 5.6079971565432025
  newton_iterations: 5
- parameter: 7.622338798365749
  frequency_hz: 7.62233879837
  initial_state: [1.0919754407795805, -1.0959051944094416, 29.53215845677578, 17.726076413853647]
  metrics:
    stroke_amplitude_deg: 71.50529630573278
    mean_lift_N: 0.021949647176350527
    mean_lift_gf: 2.2382411094869834
    mean_drag_N: 0.013480767185468577
    lift_to_drag: 1.6282194384315807
    lift_coefficient: 1.4018036831811838
    aero_power_W: 0.05795152717420181
    damping_power_W: 0.0009834762752652952
    input_power_W: 0.05893594793361981
    rotation_amplitude_deg: 66.98370421048774
    alpha_midstroke_deg: 24.96191080051678
    flip_phase_deg: -13.69878597873486
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [-0.023595601406385662, 0.3096486572206242]
    - [-0.023595601406385662, -0.3096486572206242]
    - [0.018588889738034096, 0.0]
    - [2.513676287221682e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6025603826191515e-05}
  stable: true
  collocation_multipliers:
  - [-0.023595601406385662, 0.3096486572206242]
  - [-0.023595601406385662, -0.3096486572206242]
  - [0.018588889738034096, 0.0]
  - [2.513676287221682e-09, 0.0]
  arclength: 5.650166842499125
  newton_iterations: 5
- parameter: 7.639376268817101
  frequency_hz: 7.63937626882
  initial_state: [1.092429292109961, -1.0913610710822146, 29.895910905624753, 17.920255155462783]
  metrics:
    stroke_amplitude_deg: 71.70758203037973
    mean_lift_N: 0.022190301599859373
    mean_lift_gf: 2.2627810312246663
    mean_drag_N: 0.013615987344565546
    lift_to_drag: 1.6297240176795578
    lift_coefficient: 1.4029100193063275
    aero_power_W: 0.05883657937716059
    damping_power_W: 0.0009853621766636113
    input_power_W: 0.05982368173852975
    rotation_amplitude_deg: 66.99086386736589
    alpha_midstroke_deg: 24.991714363889418
    flip_phase_deg: -13.621221444532921
    flip_duration: 0.15375000000000003
    floquet_multipliers:
    - [-0.10207749730658328, 0.1855940741051444]
    - [-0.10207749730658328, -0.1855940741051444]
    - [0.01216220102979462, 0.0]
    - [7.680484801819085e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9088559162154218e-05}
  stable: true
  collocation_multipliers:
  - [-0.10207749730658328, 0.1855940741051444]
  - [-0.10207749730658328, -0.1855940741051444]
  - [0.01216220102979462, 0.0]
  - [7.680484801819085e-09, 0.0]
  arclength: 5.704987434241825
  newton_iterations: 7
- parameter: 7.647290056966132
  frequency_hz: 7.64729005697
  initial_state: [1.092521966123997, -1.0886897291542725, 30.06394707682843, 17.70011701622773]
  metrics:
    stroke_amplitude_deg: 71.7979261766141
    mean_lift_N: 0.022300581673338767
    mean_lift_gf: 2.2740264691141996
    mean_drag_N: 0.01367879850750553
    lift_to_drag: 1.6303026659178057
    lift_coefficient: 1.40342702675241
    aero_power_W: 0.05925714456179121
    damping_power_W: 0.0009865131818982999
    input_power_W: 0.060244173954562955
    rotation_amplitude_deg: 66.99938966945436
    alpha_midstroke_deg: 24.97819778711956
    flip_phase_deg: -13.607629770333455
    flip_duration: 0.15475
    floquet_multipliers:
    - [-0.0859039504162898, 0.17925126163520533]
    - [-0.0859039504162898, -0.17925126163520533]
    - [0.0017206853634416654, 0.0]
    - [5.971148134905469e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.568643896346347e-06}
  stable: true
  collocation_multipliers:
  - [-0.0859039504162898, 0.17925126163520533]
  - [-0.0859039504162898, -0.17925126163520533]
  - [0.0017206853634416654, 0.0]
  - [5.971148134905469e-08, 0.0]
  arclength: 5.737879789287445
  newton_iterations: 5
- parameter: 7.6567302984687275
  frequency_hz: 7.65673029847
  initial_state: [1.0927433371932944, -1.088265416155842, 30.291169089984283, 17.22808386173507]
  metrics:
    stroke_amplitude_deg: 71.93092091777254
    mean_lift_N: 0.02243858501296693
    mean_lift_gf: 2.2880988934005932
    mean_drag_N: 0.013754955735047297
    lift_to_drag: 1.6313091401518622
    lift_coefficient: 1.4034278718735618
    aero_power_W: 0.059803961695262566
    damping_power_W: 0.0009902526309758788
    input_power_W: 0.060789950576774276
    rotation_amplitude_deg: 67.00410143339023
    alpha_midstroke_deg: 24.96068737506749
    flip_phase_deg: -13.628445029250226
    flip_duration: 0.155
    floquet_multipliers:
    - [-0.07841651271538147, 0.189157876670788]
    - [-0.07841651271538147, -0.189157876670788]
    - [0.0001571375066709829, 0.0]
    - [5.944155932676167e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.013905133518647e-05}
  stable: true
  collocation_multipliers:
  - [-0.07841651271538147, 0.189157876670788]
  - [-0.07841651271538147, -0.189157876670788]
  - [0.0001571375066709829, 0.0]
  - [5.944155932676167e-07, 0.0]
  arclength: 5.78063985084675
  newton_iterations: 6
- parameter: 7.665300307283327
  frequency_hz: 7.66530030728
  initial_state: [1.0930650969087108, -1.088017106410829, 30.495470464249163, 16.688485878169796]
  metrics:
    stroke_amplitude_deg: 72.05771742713219
    mean_lift_N: 0.02256395508896909
    mean_lift_gf: 2.300883083312761
    mean_drag_N: 0.013822055226712197
    lift_to_drag: 1.6324602035565947
    lift_coefficient: 1.4031640456383592
    aero_power_W: 0.06029769422261406
    damping_power_W: 0.000993998794203067
    input_power_W: 0.061284524061233726
    rotation_amplitude_deg: 67.02098757880107
    alpha_midstroke_deg: 24.95536701607927
    flip_phase_deg: -13.659497464476678
    flip_duration: 0.1555
    floquet_multipliers:
    - [-0.010935082501472307, 0.2743338020658181]
    - [-0.010935082501472307, -0.2743338020658181]
    - [0.0004529341421553249, 0.0]
    - [1.1285722437017237e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011697823705436208}
  stable: true
  collocation_multipliers:
  - [-0.010935082501472307, 0.2743338020658181]
  - [-0.010935082501472307, -0.2743338020658181]
  - [0.0004529341421553249, 0.0]
  - [1.1285722437017237e-07, 0.0]
  arclength: 5.823399912406056
  newton_iterations: 5
- parameter: 7.675939106478968
  frequency_hz: 7.67593910648
  initial_state: [1.0935177332526795, -1.0890283156446088, 30.75886259964756, 16.010862097663956]
  metrics:
    stroke_amplitude_deg: 72.22536419394432
    mean_lift_N: 0.022721878753314183
    mean_lift_gf: 2.3169868154073185
    mean_drag_N: 0.013903434362431574
    lift_to_drag: 1.6342637481506657
    lift_coefficient: 1.4025368696688008
    aero_power_W: 0.060920841471241285
    damping_power_W: 0.0009992857624053606
    input_power_W: 0.06191293065183488
    rotation_amplitude_deg: 67.02561834758303
    alpha_midstroke_deg: 24.977475943738625
    flip_phase_deg: -13.70874073402073
    flip_duration: 0.15525
    floquet_multipliers:
    - [-0.08353992150765026, 0.19631402569932552]
    - [-0.08353992150765026, -0.19631402569932552]
    - [0.00012469570542102313, 0.0]
    - [6.588611079985177e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011623713715367623}
  stable: true
  collocation_multipliers:
  - [-0.08353992150765026, 0.19631402569932552]
  - [-0.08353992150765026, -0.19631402569932552]
  - [0.00012469570542102313, 0.0]
  - [6.588611079985177e-07, 0.0]
  arclength: 5.878987992433154
  newton_iterations: 5
- parameter: 7.690270644200688
  frequency_hz: 7.6902706442
  initial_state: [1.0945858186533182, -1.0914654795974306, 31.09807213115773, 14.950462479717993]
  metrics:
    stroke_amplitude_deg: 72.46756181940401
    mean_lift_N: 0.02293150384661439
    mean_lift_gf: 2.338362626035842
    mean_drag_N: 0.013999534548762339
    lift_to_drag: 1.638019018899575
    lift_coefficient: 1.4007949262447785
    aero_power_W: 0.06171343586983165
    damping_power_W: 0.0010066834119926446
    input_power_W: 0.06272779373127944
    rotation_amplitude_deg: 67.04225126126103
    alpha_midstroke_deg: 24.964801834047744
    flip_phase_deg: -13.800703920990243
    flip_duration: 0.15475
    floquet_multipliers:
    - [-0.013657189343735929, 0.2686067857970343]
    - [-0.013657189343735929, -0.2686067857970343]
    - [0.0017019460361158009, 0.0]
    - [2.839179859446315e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012234527947894313}
  stable: true
  collocation_multipliers:
  - [-0.013657189343735929, 0.2686067857970343]
  - [-0.013657189343735929, -0.2686067857970343]
  - [0.0017019460361158009, 0.0]
  - [2.839179859446315e-08, 0.0]
  arclength: 5.951252496468381
  newton_iterations: 5
- parameter: 7.707583668109368
  frequency_hz: 7.70758366811
  initial_state: [1.0956650083571253, -1.095921606766842, 31.552452966569742, 13.728627365465604]
  metrics:
    stroke_amplitude_deg: 72.7779896093428
    mean_lift_N: 0.023199089211554166
    mean_lift_gf: 2.3656487395343127
    mean_drag_N: 0.014130621471327981
    lift_to_drag: 1.641760007415579
    lift_coefficient: 1.398771906628221
    aero_power_W: 0.06277679729697011
    damping_power_W: 0.0010179479293843633
    input_power_W: 0.06380186891246514
    rotation_amplitude_deg: 67.06330024801056
    alpha_midstroke_deg: 24.91808590181446
    flip_phase_deg: -13.91187276555391
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [-0.05643051890875355, 0.24547599608899912]
    - [-0.05643051890875355, -0.24547599608899912]
    - [-7.079733054498243e-06, 1.5528174757492343e-06]
    - [-7.079733054498243e-06, -1.5528174757492343e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011165325141874193}
  stable: true
  collocation_multipliers:
  - [-0.05643051890875355, 0.24547599608899912]
  - [-0.05643051890875355, -0.24547599608899912]
  - [-7.079733054498243e-06, 1.5528174757492343e-06]
  - [-7.079733054498243e-06, -1.5528174757492343e-06]
  arclength: 6.045196351714177
  newton_iterations: 5
- parameter: 7.719172723200875
  frequency_hz: 7.7191727232
  initial_state: [1.0962444740655441, -1.0990818199919834, 31.87242597189155, 12.955091108893921]
  metrics:
    stroke_amplitude_deg: 72.98894963474042
    mean_lift_N: 0.023383704559066385
    mean_lift_gf: 2.3844742658365887
    mean_drag_N: 0.014225298394234207
    lift_to_drag: 1.6438111813910532
    lift_coefficient: 1.3975589674167366
    aero_power_W: 0.06353188997239684
    damping_power_W: 0.001026182942985281
    input_power_W: 0.06455662283988924
    rotation_amplitude_deg: 67.0778839355598
    alpha_midstroke_deg: 24.96051346356043
    flip_phase_deg: -13.981542232162603
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.15972484427112957, 0.3181595487881365]
    - [0.15972484427112957, -0.3181595487881365]
    - [0.006286846780694161, 0.0]
    - [3.986657875814565e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.2462071730110386e-05}
  stable: true
  collocation_multipliers:
  - [0.15972484427112957, 0.3181595487881365]
  - [0.15972484427112957, -0.3181595487881365]
  - [0.006286846780694161, 0.0]
  - [3.986657875814565e-09, 0.0]
  arclength: 6.106259857623943
  newton_iterations: 5
- parameter: 7.736909229191927
  frequency_hz: 7.73690922919
  initial_state: [1.0974429425557573, -1.1047732670284993, 32.35236356467981, 11.777702476360263]
  metrics:
    stroke_amplitude_deg: 73.32369490389695
    mean_lift_N: 0.023665350154806947
    mean_lift_gf: 2.4131941238656367
    mean_drag_N: 0.014359443425759292
    lift_to_drag: 1.64806876235564
    lift_coefficient: 1.3950886941908827
    aero_power_W: 0.06465438494305642
    damping_power_W: 0.0010386914087958548
    input_power_W: 0.06569249557074341
    rotation_amplitude_deg: 67.10076694209589
    alpha_midstroke_deg: 24.907819481809398
    flip_phase_deg: -14.095850696482092
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.16434802960113604, 0.30572329523262604]
    - [0.16434802960113604, -0.30572329523262604]
    - [0.005507217736997485, 0.0]
    - [4.1793669952784805e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.840904943775617e-06}
  stable: true
  collocation_multipliers:
  - [0.16434802960113604, 0.30572329523262604]
  - [0.16434802960113604, -0.30572329523262604]
  - [0.005507217736997485, 0.0]
  - [4.1793669952784805e-09, 0.0]
  arclength: 6.18564241530664
  newton_iterations: 6
- parameter: 7.755459577418966
  frequency_hz: 7.75545957742
  initial_state: [1.0987368909607231, -1.1112469856729246, 32.86458391169188, 10.659835494221271]
  metrics:
    stroke_amplitude_deg: 73.68337258921589
    mean_lift_N: 0.02396526724781987
    mean_lift_gf: 2.4437771560950856
    mean_drag_N: 0.014502004577763107
    lift_to_drag: 1.6525485921144596
    lift_coefficient: 1.392325504476436
    aero_power_W: 0.06585442497287726
    damping_power_W: 0.0010522321388125426
    input_power_W: 0.0669059295736903
    rotation_amplitude_deg: 67.12442937983795
    alpha_midstroke_deg: 24.90450207702373
    flip_phase_deg: -14.207551687801965
    flip_duration: 0.14950000000000002
    floquet_multipliers:
    - [0.11198099971024894, 0.2882716269042752]
    - [0.11198099971024894, -0.2882716269042752]
    - [0.0018880795299348325, 0.0]
    - [1.3778717963759025e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0874043662967105e-05}
  stable: true
  collocation_multipliers:
  - [0.11198099971024894, 0.2882716269042752]
  - [0.11198099971024894, -0.2882716269042752]
  - [0.0018880795299348325, 0.0]
  - [1.3778717963759025e-08, 0.0]
  arclength: 6.2650249729893375
  newton_iterations: 6
- parameter: 7.775452304846228
  frequency_hz: 7.77545230485
  initial_state: [1.1002208300201701, -1.1179224097119045, 33.407103592107326, 9.96229220439371]
  metrics:
    stroke_amplitude_deg: 74.06673336032445
    mean_lift_N: 0.024290390463292354
    mean_lift_gf: 2.4769304974983664
    mean_drag_N: 0.014653943005821892
    lift_to_drag: 1.657600992008907
    lift_coefficient: 1.389470599887333
    aero_power_W: 0.06712540308427647
    damping_power_W: 0.0010653383345608145
    input_power_W: 0.06819721539315486
    rotation_amplitude_deg: 67.14370798196971
    alpha_midstroke_deg: 24.904715594753135
    flip_phase_deg: -14.286185603695378
    flip_duration: 0.148
    floquet_multipliers:
    - [0.2164052524151028, 0.28070825667035615]
    - [0.2164052524151028, -0.28070825667035615]
    - [0.011049735813580566, 0.0]
    - [1.8233359047042133e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.493018564247504e-05}
  stable: true
  collocation_multipliers:
  - [0.2164052524151028, 0.28070825667035615]
  - [0.2164052524151028, -0.28070825667035615]
  - [0.011049735813580566, 0.0]
  - [1.8233359047042133e-09, 0.0]
  arclength: 6.344407530672035
  newton_iterations: 6
- parameter: 7.80302810266856
  frequency_hz: 7.80302810267
  initial_state: [1.1003424359000908, -1.1156983010161985, 34.08176010994399, 10.841521223439326]
  metrics:
    stroke_amplitude_deg: 74.43663075254031
    mean_lift_N: 0.024718968504062314
    mean_lift_gf: 2.520633295168311
    mean_drag_N: 0.0148852282071684
    lift_to_drag: 1.660637523323841
    lift_coefficient: 1.3900907666235158
    aero_power_W: 0.06878464121181208
    damping_power_W: 0.0010721255242294471
    input_power_W: 0.06986283234644536
    rotation_amplitude_deg: 67.16126210089654
    alpha_midstroke_deg: 24.9088192677052
    flip_phase_deg: -14.198491362522098
    flip_duration: 0.14975000000000002
    floquet_multipliers:
    - [-0.013741411151254525, 0.3674502208810337]
    - [-0.013741411151254525, -0.3674502208810337]
    - [0.030032322420989705, 0.0]
    - [5.726599434133268e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.682170762497526e-05}
  stable: true
  collocation_multipliers:
  - [-0.013741411151254525, 0.3674502208810337]
  - [-0.013741411151254525, -0.3674502208810337]
  - [0.030032322420989705, 0.0]
  - [5.726599434133268e-10, 0.0]
  arclength: 6.423790088354732
  newton_iterations: 8
- parameter: 7.813149690529561
  frequency_hz: 7.81314969053
  initial_state: [1.1001433096571775, -1.1133984396362937, 34.32888467980136, 10.749292114694788]
  metrics:
    stroke_amplitude_deg: 74.56387914841538
    mean_lift_N: 0.024873973266050016
    mean_lift_gf: 2.536439382057075
    mean_drag_N: 0.014971447034048437
    lift_to_drag: 1.6614274631891632
    lift_coefficient: 1.3904278457976793
    aero_power_W: 0.06941028370377715
    damping_power_W: 0.0010748460872864723
    input_power_W: 0.0704878436242173
    rotation_amplitude_deg: 67.17154090011076
    alpha_midstroke_deg: 24.924241647232755
    flip_phase_deg: -14.192474946778313
    flip_duration: 0.1505
    floquet_multipliers:
    - [-0.045716490591294914, 0.13261233076660872]
    - [-0.045716490591294914, -0.13261233076660872]
    - [8.22425487726603e-05, 0.0]
    - [1.404466291673959e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.8500725999536944e-05}
  stable: true
  collocation_multipliers:
  - [-0.045716490591294914, 0.13261233076660872]
  - [-0.045716490591294914, -0.13261233076660872]
  - [8.22425487726603e-05, 0.0]
  - [1.404466291673959e-06, 0.0]
  arclength: 6.47141962296435
  newton_iterations: 6
- parameter: 7.823889669632785
  frequency_hz: 7.82388966963
  initial_state: [1.1000816251478707, -1.1126940429818715, 34.5970595424363, 10.358204124282059]
  metrics:
    stroke_amplitude_deg: 74.71529013015119
    mean_lift_N: 0.02503910377169157
    mean_lift_gf: 2.5532780074430685
    mean_drag_N: 0.015055773841934761
    lift_to_drag: 1.6630897909711087
    lift_coefficient: 1.3901668936827363
    aero_power_W: 0.07007811164032388
    damping_power_W: 0.0010790854676035883
    input_power_W: 0.071162024068379
    rotation_amplitude_deg: 67.17942641373543
    alpha_midstroke_deg: 24.909014416427656
    flip_phase_deg: -14.218911217642495
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.04894299308755351, 0.3018349959956693]
    - [0.04894299308755351, -0.3018349959956693]
    - [6.837008380400543e-05, 0.0]
    - [3.4071356187671503e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.783056714208974e-05}
  stable: true
  collocation_multipliers:
  - [0.04894299308755351, 0.3018349959956693]
  - [0.04894299308755351, -0.3018349959956693]
  - [6.837008380400543e-05, 0.0]
  - [3.4071356187671503e-07, 0.0]
  arclength: 6.519049157573969
  newton_iterations: 6
- parameter: 7.833557033269397
  frequency_hz: 7.83355703327
  initial_state: [1.1001949828732052, -1.112120192436506, 34.83786552119182, 9.816742907586075]
  metrics:
    stroke_amplitude_deg: 74.8611990868151
    mean_lift_N: 0.025188426234467837
    mean_lift_gf: 2.568504661068544
    mean_drag_N: 0.015129294419429618
    lift_to_drag: 1.6648777884922312
    lift_coefficient: 1.389575112478276
    aero_power_W: 0.07067876656414815
    damping_power_W: 0.001083384479704745
    input_power_W: 0.07177238702964094
    rotation_amplitude_deg: 67.19119860897204
    alpha_midstroke_deg: 24.899025620523357
    flip_phase_deg: -14.259116645408799
    flip_duration: 0.15075
    floquet_multipliers:
    - [-0.016809230952817597, 0.2367099796003096]
    - [-0.016809230952817597, -0.2367099796003096]
    - [2.7629394880061283e-05, 0.0]
    - [1.2861933676764622e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00014261732417808972}
  stable: true
  collocation_multipliers:
  - [-0.016809230952817597, 0.2367099796003096]
  - [-0.016809230952817597, -0.2367099796003096]
  - [2.7629394880061283e-05, 0.0]
  - [1.2861933676764622e-06, 0.0]
  arclength: 6.566678692183587
  newton_iterations: 6
- parameter: 7.841411716714528
  frequency_hz: 7.84141171671
  initial_state: [1.1001406943106702, -1.1124960774740635, 35.0514747481118, 9.379505418134155]
  metrics:
    stroke_amplitude_deg: 74.98550851127443
    mean_lift_N: 0.025314735490805314
    mean_lift_gf: 2.581384620722195
    mean_drag_N: 0.01519448503229668
    lift_to_drag: 1.6660476111561207
    lift_coefficient: 1.3891296097873784
    aero_power_W: 0.07121004769388896
    damping_power_W: 0.0010878489310948934
    input_power_W: 0.07230534646172079
    rotation_amplitude_deg: 67.19798172702909
    alpha_midstroke_deg: 24.888226102430668
    flip_phase_deg: -14.294508280077675
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.043275724977714765, 0.2743041121160747]
    - [0.043275724977714765, -0.2743041121160747]
    - [0.0028692876030256328, 0.0]
    - [8.643190736571517e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010303299965355823}
  stable: true
  collocation_multipliers:
  - [0.043275724977714765, 0.2743041121160747]
  - [0.043275724977714765, -0.2743041121160747]
  - [0.0028692876030256328, 0.0]
  - [8.643190736571517e-09, 0.0]
  arclength: 6.614308226793206
  newton_iterations: 5
- parameter: 7.8512157202032755
  frequency_hz: 7.8512157202
  initial_state: [1.1002224357294608, -1.1132030770555292, 35.32077920828047, 8.70394287248159]
  metrics:
    stroke_amplitude_deg: 75.15102431120953
    mean_lift_N: 0.025474616651398743
    mean_lift_gf: 2.5976879618828796
    mean_drag_N: 0.015275051755459639
    lift_to_drag: 1.6677270269996667
    lift_coefficient: 1.3882785044400825
    aero_power_W: 0.07188250199956456
    damping_power_W: 0.0010941297149668898
    input_power_W: 0.07298042249169653
    rotation_amplitude_deg: 67.21239829701955
    alpha_midstroke_deg: 24.906590816545908
    flip_phase_deg: -14.350416786102729
    flip_duration: 0.15025
    floquet_multipliers:
    - [0.24612709920173384, 0.25754361422180794]
    - [0.24612709920173384, -0.25754361422180794]
    - [0.06214374114562384, 0.0]
    - [2.4539620052558325e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.194238448698695e-05}
  stable: true
  collocation_multipliers:
  - [0.24612709920173384, 0.25754361422180794]
  - [0.24612709920173384, -0.25754361422180794]
  - [0.06214374114562384, 0.0]
  - [2.4539620052558325e-10, 0.0]
  arclength: 6.67622662178571
  newton_iterations: 5
- parameter: 7.852536731401107
  frequency_hz: 7.8525367314
  initial_state: [1.0999411991467933, -1.1133787829514248, 35.37391003261, 8.734179041965255]
  metrics:
    stroke_amplitude_deg: 75.16944506405238
    mean_lift_N: 0.02550067480985342
    mean_lift_gf: 2.6003451545485383
    mean_drag_N: 0.015295686145194033
    lift_to_drag: 1.667180835680643
    lift_coefficient: 1.3885502562840732
    aero_power_W: 0.0720211511694164
    damping_power_W: 0.0010955316443477425
    input_power_W: 0.07310652179125117
    rotation_amplitude_deg: 67.21312525690483
    alpha_midstroke_deg: 24.915290254416455
    flip_phase_deg: -14.347407553941013
    flip_duration: 0.15025
    floquet_multipliers:
    - [0.04831525418332458, 0.2712908872615553]
    - [0.04831525418332458, -0.2712908872615553]
    - [0.008234906670709903, 0.0]
    - [3.187796596618402e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013898927570360947}
  stable: true
  collocation_multipliers:
  - [0.04831525418332458, 0.2712908872615553]
  - [0.04831525418332458, -0.2712908872615553]
  - [0.008234906670709903, 0.0]
  - [3.187796596618402e-09, 0.0]
  arclength: 6.6963501001582735
  newton_iterations: 5
- parameter: 7.858151448668954
  frequency_hz: 7.85815144867
  initial_state: [1.1002424593602458, -1.1138620447887706, 35.50533609613275, 8.317430542394103]
  metrics:
    stroke_amplitude_deg: 75.26294179072623
    mean_lift_N: 0.02558526994938075
    mean_lift_gf: 2.6089714580800525
    mean_drag_N: 0.015328771175609716
    lift_to_drag: 1.6691011729688157
    lift_coefficient: 1.3877122001264135
    aero_power_W: 0.0723396203449572
    damping_power_W: 0.0010980122403235599
    input_power_W: 0.07344374360944605
    rotation_amplitude_deg: 67.21573415125938
    alpha_midstroke_deg: 24.88096375094837
    flip_phase_deg: -14.38458392072188
    flip_duration: 0.15000000000000002
    floquet_multipliers:
    - [0.10921826808795862, 0.28627511185743637]
    - [0.10921826808795862, -0.28627511185743637]
    - [0.006903637919833069, 0.0]
    - [2.968748876757104e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.320687188546368e-05}
  stable: true
  collocation_multipliers:
  - [0.10921826808795862, 0.28627511185743637]
  - [0.10921826808795862, -0.28627511185743637]
  - [0.006903637919833069, 0.0]
  - [2.968748876757104e-09, 0.0]
  arclength: 6.7225106220426065
  newton_iterations: 5
- parameter: 7.863087845035286
  frequency_hz: 7.86308784504
  initial_state: [1.100212754088878, -1.1144857139232491, 35.65210921900882, 7.966560951829017]
  metrics:
    stroke_amplitude_deg: 75.35086787560465
    mean_lift_N: 0.025669541351765517
    mean_lift_gf: 2.617564749610266
    mean_drag_N: 0.01537405462166258
    lift_to_drag: 1.6696663296353997
    lift_coefficient: 1.3872920818329422
    aero_power_W: 0.0727093981236038
    damping_power_W: 0.0011018644369639701
    input_power_W: 0.07380938595891383
    rotation_amplitude_deg: 67.2267311337961
    alpha_midstroke_deg: 24.90523260649569
    flip_phase_deg: -14.41424164015413
    flip_duration: 0.14975000000000002
    floquet_multipliers:
    - [-0.13801123564307957, 0.15774786554670736]
    - [-0.13801123564307957, -0.15774786554670736]
    - [0.00901517132958263, 0.0]
    - [4.933416651183177e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.5424973119117387e-05}
  stable: true
  collocation_multipliers:
  - [-0.13801123564307957, 0.15774786554670736]
  - [-0.13801123564307957, -0.15774786554670736]
  - [0.00901517132958263, 0.0]
  - [4.933416651183177e-09, 0.0]
  arclength: 6.756519300492239
  newton_iterations: 5
- parameter: 7.87493969906427
  frequency_hz: 7.87493969906
  initial_state: [1.1004497960861206, -1.1163446226399354, 35.98047725527856, 7.082181467582944]
  metrics:
    stroke_amplitude_deg: 75.56309012300035
    mean_lift_N: 0.025864731216149406
    mean_lift_gf: 2.6374685765423878
    mean_drag_N: 0.015466353833779303
    lift_to_drag: 1.6723224810530015
    lift_coefficient: 1.3858194330663658
    aero_power_W: 0.07352351796739183
    damping_power_W: 0.0011099431015655216
    input_power_W: 0.07463507367092617
    rotation_amplitude_deg: 67.23759375183327
    alpha_midstroke_deg: 24.856946202342186
    flip_phase_deg: -14.492350403629775
    flip_duration: 0.14900000000000002
    floquet_multipliers:
    - [0.12969340950882147, 0.31064915593178954]
    - [0.12969340950882147, -0.31064915593178954]
    - [0.0005995286192973529, 0.0]
    - [2.6897535306183383e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.160648994507107e-05}
  stable: true
  collocation_multipliers:
  - [0.12969340950882147, 0.31064915593178954]
  - [0.12969340950882147, -0.31064915593178954]
  - [0.0005995286192973529, 0.0]
  - [2.6897535306183383e-08, 0.0]
  arclength: 6.800730582476762
  newton_iterations: 8
- parameter: 7.880543310614574
  frequency_hz: 7.88054331061
  initial_state: [1.1007683309600318, -1.1174664169195374, 36.12199534318216, 6.646837406356133]
  metrics:
    stroke_amplitude_deg: 75.66520384324836
    mean_lift_N: 0.025953608999919393
    mean_lift_gf: 2.646531588250768
    mean_drag_N: 0.015502092707170977
    lift_to_drag: 1.6742003476674954
    lift_coefficient: 1.3848591201847331
    aero_power_W: 0.07386830474439461
    damping_power_W: 0.0011132925571453035
    input_power_W: 0.07499528868925642
    rotation_amplitude_deg: 67.24654073677635
    alpha_midstroke_deg: 24.889181240998933
    flip_phase_deg: -14.53266374698489
    flip_duration: 0.1485
    floquet_multipliers:
    - [-0.0693550551849067, 0.21892173349032285]
    - [-0.0693550551849067, -0.21892173349032285]
    - [0.0006172676703916668, 0.0]
    - [5.703309809272805e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00018256330438620906}
  stable: true
  collocation_multipliers:
  - [-0.0693550551849067, 0.21892173349032285]
  - [-0.0693550551849067, -0.21892173349032285]
  - [0.0006172676703916668, 0.0]
  - [5.703309809272805e-08, 0.0]
  arclength: 6.827257351667475
  newton_iterations: 5
- parameter: 7.88875494831129
  frequency_hz: 7.88875494831
  initial_state: [1.1006205990248568, -1.118577326723643, 36.35822240909054, 6.196534407018167]
  metrics:
    stroke_amplitude_deg: 75.80284957239118
    mean_lift_N: 0.026090924722455
    mean_lift_gf: 2.6605338951074016
    mean_drag_N: 0.015572123341929688
    lift_to_drag: 1.675489215539557
    lift_coefficient: 1.3842484565813231
    aero_power_W: 0.0744605191760572
    damping_power_W: 0.0011188109780603888
    input_power_W: 0.07558764082222366
    rotation_amplitude_deg: 67.25249128745709
    alpha_midstroke_deg: 24.90422653164966
    flip_phase_deg: -14.572639052831391
    flip_duration: 0.148
    floquet_multipliers:
    - [0.0096215875023446, 0.2731384456072735]
    - [0.0096215875023446, -0.2731384456072735]
    - [1.023577266257258e-06, 4.811398584753442e-06]
    - [1.023577266257258e-06, -4.811398584753442e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010994744664170226}
  stable: true
  collocation_multipliers:
  - [0.0096215875023446, 0.2731384456072735]
  - [0.0096215875023446, -0.2731384456072735]
  - [1.023577266257258e-06, 4.811398584753442e-06]
  - [1.023577266257258e-06, -4.811398584753442e-06]
  arclength: 6.8617421516154025
  newton_iterations: 6
- parameter: 7.89295535000017
  frequency_hz: 7.89295535
  initial_state: [1.1002987875917247, -1.1191065677278398, 36.50322997206295, 5.964423138269908]
  metrics:
    stroke_amplitude_deg: 75.8770837680935
    mean_lift_N: 0.026168658174646434
    mean_lift_gf: 2.6684605012564364
    mean_drag_N: 0.015621366786112485
    lift_to_drag: 1.675183646408621
    lift_coefficient: 1.3841828733154573
    aero_power_W: 0.07483763833833404
    damping_power_W: 0.0011230160697396903
    input_power_W: 0.07594605054317687
    rotation_amplitude_deg: 67.26723752566114
    alpha_midstroke_deg: 24.855636458931688
    flip_phase_deg: -14.591213805802111
    flip_duration: 0.148
    floquet_multipliers:
    - [-0.006307250872998122, 0.26094142047865393]
    - [-0.006307250872998122, -0.26094142047865393]
    - [0.0003818205641722118, 0.0]
    - [6.750811142618282e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001922926181468957}
  stable: true
  collocation_multipliers:
  - [-0.006307250872998122, 0.26094142047865393]
  - [-0.006307250872998122, -0.26094142047865393]
  - [0.0003818205641722118, 0.0]
  - [6.750811142618282e-08, 0.0]
  arclength: 6.89622695156333
  newton_iterations: 5
- parameter: 7.901673663869893
  frequency_hz: 7.90167366387
  initial_state: [1.1005625189582253, -1.1209222039792683, 36.74023973151457, 5.356553088444996]
  metrics:
    stroke_amplitude_deg: 76.03643163673256
    mean_lift_N: 0.026312290404255628
    mean_lift_gf: 2.683106912580303
    mean_drag_N: 0.015684612149079392
    lift_to_drag: 1.6775862963114474
    lift_coefficient: 1.3828962249768615
    aero_power_W: 0.07542258560269904
    damping_power_W: 0.0011287591571129837
    input_power_W: 0.07654700889350168
    rotation_amplitude_deg: 67.2742817965022
    alpha_midstroke_deg: 24.851924068924127
    flip_phase_deg: -14.646858038155052
    flip_duration: 0.14725000000000002
    floquet_multipliers:
    - [-0.08426049899652525, 0.20928942832264105]
    - [-0.08426049899652525, -0.20928942832264105]
    - [0.002395503067794791, 0.0]
    - [1.4013534463364398e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.664318401238504e-05}
  stable: true
  collocation_multipliers:
  - [-0.08426049899652525, 0.20928942832264105]
  - [-0.08426049899652525, -0.20928942832264105]
  - [0.002395503067794791, 0.0]
  - [1.4013534463364398e-08, 0.0]
  arclength: 6.941057191495635
  newton_iterations: 7
- parameter: 7.906066225690515
  frequency_hz: 7.90606622569
  initial_state: [1.1008489220601878, -1.1222241112287186, 36.85969401837835, 5.000663952666941]
  metrics:
    stroke_amplitude_deg: 76.12450041831615
    mean_lift_N: 0.026385571490937648
    mean_lift_gf: 2.6905795037997327
    mean_drag_N: 0.015713909356421925
    lift_to_drag: 1.6791220372004025
    lift_coefficient: 1.3820039024949178
    aero_power_W: 0.07571253452859672
    damping_power_W: 0.0011318075911892164
    input_power_W: 0.07684999750803452
    rotation_amplitude_deg: 67.2743845432329
    alpha_midstroke_deg: 24.883422685268087
    flip_phase_deg: -14.679380920866588
    flip_duration: 0.14675000000000002
    floquet_multipliers:
    - [0.05821115960923022, 0.30247587824751065]
    - [0.05821115960923022, -0.30247587824751065]
    - [8.82728467697226e-05, 0.0]
    - [2.014493512622265e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.358996007765483e-05}
  stable: true
  collocation_multipliers:
  - [0.05821115960923022, 0.30247587824751065]
  - [0.05821115960923022, -0.30247587824751065]
  - [8.82728467697226e-05, 0.0]
  - [2.014493512622265e-07, 0.0]
  arclength: 6.967955335455018
  newton_iterations: 4
- parameter: 7.911975603486025
  frequency_hz: 7.91197560349
  initial_state: [1.1009973826776087, -1.1235766536779426, 37.02397918217351, 4.6266215554433145]
  metrics:
    stroke_amplitude_deg: 76.23334562999725
    mean_lift_N: 0.026484647167696634
    mean_lift_gf: 2.7006824111900225
    mean_drag_N: 0.015758834900132142
    lift_to_drag: 1.6806221611900098
    lift_coefficient: 1.3811693237686953
    aero_power_W: 0.07612148280654908
    damping_power_W: 0.001135953211561372
    input_power_W: 0.07726580149995867
    rotation_amplitude_deg: 67.28781611328249
    alpha_midstroke_deg: 24.885609674257612
    flip_phase_deg: -14.713281198060185
    flip_duration: 0.14625
    floquet_multipliers:
    - [0.05402633510163926, 0.26903664706578234]
    - [0.05402633510163926, -0.26903664706578234]
    - [0.0017387604061983404, 0.0]
    - [1.2754854519294531e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010826888074431579}
  stable: true
  collocation_multipliers:
  - [0.05402633510163926, 0.26903664706578234]
  - [0.05402633510163926, -0.26903664706578234]
  - [0.0017387604061983404, 0.0]
  - [1.2754854519294531e-08, 0.0]
  arclength: 7.002922922602217
  newton_iterations: 5
- parameter: 7.918295650584287
  frequency_hz: 7.91829565058
  initial_state: [1.1007600825528774, -1.1244623301317078, 37.21555133420509, 4.308540245869791]
  metrics:
    stroke_amplitude_deg: 76.34100916540025
    mean_lift_N: 0.0265941791880629
    mean_lift_gf: 2.7118515688907934
    mean_drag_N: 0.015817425907532705
    lift_to_drag: 1.6813215591165185
    lift_coefficient: 1.3807655470455982
    aero_power_W: 0.07660957639138267
    damping_power_W: 0.0011406745662792277
    input_power_W: 0.07774815725019796
    rotation_amplitude_deg: 67.29338510921886
    alpha_midstroke_deg: 24.89115920229233
    flip_phase_deg: -14.740530889253073
    flip_duration: 0.146
    floquet_multipliers:
    - [-0.06730105360469738, 0.21231658197291167]
    - [-0.06730105360469738, -0.21231658197291167]
    - [0.00046168414160840205, 0.0]
    - [7.02212051883441e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.692935161417481e-05}
  stable: true
  collocation_multipliers:
  - [-0.06730105360469738, 0.21231658197291167]
  - [-0.06730105360469738, -0.21231658197291167]
  - [0.00046168414160840205, 0.0]
  - [7.02212051883441e-08, 0.0]
  arclength: 7.048380785893575
  newton_iterations: 5
- parameter: 7.930261461817449
  frequency_hz: 7.93026146182
  initial_state: [1.1008005971808792, -1.1270035064898734, 37.56070119827712, 3.694473430511237]
  metrics:
    stroke_amplitude_deg: 76.55676404553802
    mean_lift_N: 0.026798831434786997
    mean_lift_gf: 2.7327202902914856
    mean_drag_N: 0.015915383307969034
    lift_to_drag: 1.683831982944984
    lift_coefficient: 1.3793874785908062
    aero_power_W: 0.0774733352569244
    damping_power_W: 0.0011488923430312795
    input_power_W: 0.0786213188000441
    rotation_amplitude_deg: 67.30706589748132
    alpha_midstroke_deg: 24.86502318979013
    flip_phase_deg: -14.794479252071538
    flip_duration: 0.14500000000000002
    floquet_multipliers:
    - [0.08965472468820174, 0.2771615095867364]
    - [0.08965472468820174, -0.2771615095867364]
    - [5.829303944097176e-05, 0.0]
    - [3.009208057758981e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.155920462104565e-05}
  stable: true
  collocation_multipliers:
  - [0.08965472468820174, 0.2771615095867364]
  - [0.08965472468820174, -0.2771615095867364]
  - [5.829303944097176e-05, 0.0]
  - [3.009208057758981e-07, 0.0]
  arclength: 7.10747600817234
  newton_iterations: 7
- parameter: 7.937555078024651
  frequency_hz: 7.93755507802
  initial_state: [1.1009920390251207, -1.128913836493042, 37.76554751306695, 3.4934505183570836]
  metrics:
    stroke_amplitude_deg: 76.69050138814193
    mean_lift_N: 0.026924315100251308
    mean_lift_gf: 2.745516063105271
    mean_drag_N: 0.015973455208309388
    lift_to_drag: 1.6855661313805972
    lift_coefficient: 1.3784803439483764
    aero_power_W: 0.07798087988909697
    damping_power_W: 0.001153353710898185
    input_power_W: 0.07913899187660595
    rotation_amplitude_deg: 67.31392327218788
    alpha_midstroke_deg: 24.837429548482056
    flip_phase_deg: -14.813521740250831
    flip_duration: 0.14475000000000002
    floquet_multipliers:
    - [-0.018583619059565328, 0.23030110452121266]
    - [-0.018583619059565328, -0.23030110452121266]
    - [0.0010752935673041361, 0.0]
    - [2.6369632875521583e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.0125565135008626e-05}
  stable: true
  collocation_multipliers:
  - [-0.018583619059565328, 0.23030110452121266]
  - [-0.018583619059565328, -0.23030110452121266]
  - [0.0010752935673041361, 0.0]
  - [2.6369632875521583e-08, 0.0]
  arclength: 7.1429331415396
  newton_iterations: 5
- parameter: 7.946468157468246
  frequency_hz: 7.94646815747
  initial_state: [1.1006472047832947, -1.1299835158004536, 38.02280095140334, 3.346329381548555]
  metrics:
    stroke_amplitude_deg: 76.83135668784587
    mean_lift_N: 0.02707680838760271
    mean_lift_gf: 2.761066050853524
    mean_drag_N: 0.016053182532727764
    lift_to_drag: 1.686694107688677
    lift_coefficient: 1.3781127280720302
    aero_power_W: 0.07863778839313477
    damping_power_W: 0.0011586083486180194
    input_power_W: 0.07979257626733387
    rotation_amplitude_deg: 67.3262225976441
    alpha_midstroke_deg: 24.847026578107403
    flip_phase_deg: -14.828037365068333
    flip_duration: 0.14450000000000002
    floquet_multipliers:
    - [0.058054241278158183, 0.275748185687079]
    - [0.058054241278158183, -0.275748185687079]
    - [0.007929913461289033, 0.0]
    - [2.3395787555862016e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.788007353123934e-05}
  stable: true
  collocation_multipliers:
  - [0.058054241278158183, 0.275748185687079]
  - [0.058054241278158183, -0.275748185687079]
  - [0.007929913461289033, 0.0]
  - [2.3395787555862016e-09, 0.0]
  arclength: 7.189027414917037
  newton_iterations: 6
- parameter: 7.958252377328142
  frequency_hz: 7.95825237733
  initial_state: [1.1002594036563076, -1.1307268055804605, 38.331013773808195, 4.328520222250633]
  metrics:
    stroke_amplitude_deg: 76.98938796908253
    mean_lift_N: 0.02727342176858978
    mean_lift_gf: 2.781115036081616
    mean_drag_N: 0.016157988563488816
    lift_to_drag: 1.6879218388740418
    lift_coefficient: 1.3783358435569024
    aero_power_W: 0.0794212443078776
    damping_power_W: 0.0011614953788155846
    input_power_W: 0.08058072607011693
    rotation_amplitude_deg: 67.33188281905052
    alpha_midstroke_deg: 24.839723954378222
    flip_phase_deg: -14.775873399914945
    flip_duration: 0.14500000000000002
    floquet_multipliers:
    - [-0.006249902545183945, 0.19822938356196512]
    - [-0.006249902545183945, -0.19822938356196512]
    - [0.002079354062305094, 0.0]
    - [1.7113037587790706e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.49888115242519e-05}
  stable: true
  collocation_multipliers:
  - [-0.006249902545183945, 0.19822938356196512]
  - [-0.006249902545183945, -0.19822938356196512]
  - [0.002079354062305094, 0.0]
  - [1.7113037587790706e-08, 0.0]
  arclength: 7.235121688294474
  newton_iterations: 6
- parameter: 7.967910020869885
  frequency_hz: 7.96791002087
  initial_state: [1.0996223118699755, -1.1300118515025626, 38.58254604899612, 5.007060293259512]
  metrics:
    stroke_amplitude_deg: 77.10620001050054
    mean_lift_N: 0.027431398864050074
    mean_lift_gf: 2.7972242166336185
    mean_drag_N: 0.01624492398786885
    lift_to_drag: 1.688613556119739
    lift_coefficient: 1.378773992954987
    aero_power_W: 0.08007654330591088
    damping_power_W: 0.0011639856143163387
    input_power_W: 0.08123383492238162
    rotation_amplitude_deg: 67.34118166565173
    alpha_midstroke_deg: 24.830822933247337
    flip_phase_deg: -14.747721256941931
    flip_duration: 0.14575000000000002
    floquet_multipliers:
    - [0.3232006544449593, 0.31899629143504815]
    - [0.3232006544449593, -0.31899629143504815]
    - [0.04438557320261389, 0.0]
    - [1.4518023375890495e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.240406047547092e-05}
  stable: true
  collocation_multipliers:
  - [0.3232006544449593, 0.31899629143504815]
  - [0.3232006544449593, -0.31899629143504815]
  - [0.04438557320261389, 0.0]
  - [1.4518023375890495e-10, 0.0]
  arclength: 7.281215961671911
  newton_iterations: 6
- parameter: 7.979579742214763
  frequency_hz: 7.97957974221
  initial_state: [1.0989227573044276, -1.1278287221941947, 38.87860937704136, 5.63848661052372]
  metrics:
    stroke_amplitude_deg: 77.24595696492973
    mean_lift_N: 0.027619123981665498
    mean_lift_gf: 2.816366851235182
    mean_drag_N: 0.016346418136210444
    lift_to_drag: 1.6896132077084125
    lift_coefficient: 1.379148136280323
    aero_power_W: 0.08084906806182848
    damping_power_W: 0.0011664856338709638
    input_power_W: 0.08201202312706693
    rotation_amplitude_deg: 67.34526339000415
    alpha_midstroke_deg: 24.847199814543846
    flip_phase_deg: -14.727929483099302
    flip_duration: 0.14675000000000002
    floquet_multipliers:
    - [0.045185368938321105, 0.30170079274408923]
    - [0.045185368938321105, -0.30170079274408923]
    - [0.004149875709950806, 0.0]
    - [3.309237562553434e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.3049402976522784e-05}
  stable: true
  collocation_multipliers:
  - [0.045185368938321105, 0.30170079274408923]
  - [0.045185368938321105, -0.30170079274408923]
  - [0.004149875709950806, 0.0]
  - [3.309237562553434e-09, 0.0]
  arclength: 7.327310235049349
  newton_iterations: 7
- parameter: 7.985655673376722
  frequency_hz: 7.98565567338
  initial_state: [1.098758579865451, -1.1270680668534048, 39.02262645826592, 5.641434851068771]
  metrics:
    stroke_amplitude_deg: 77.32479512147165
    mean_lift_N: 0.027713032615429983
    mean_lift_gf: 2.825942866874007
    mean_drag_N: 0.01638848155597138
    lift_to_drag: 1.691006730598073
    lift_coefficient: 1.3789163067902694
    aero_power_W: 0.0812182081880161
    damping_power_W: 0.001167933849254717
    input_power_W: 0.08239583795463798
    rotation_amplitude_deg: 67.3460447808444
    alpha_midstroke_deg: 24.850933044562744
    flip_phase_deg: -14.73836357758858
    flip_duration: 0.14675000000000002
    floquet_multipliers:
    - [0.02599461779779271, 0.2780607059614467]
    - [0.02599461779779271, -0.2780607059614467]
    - [0.00018907484934662747, 0.0]
    - [8.414497139797767e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011767484387375879}
  stable: true
  collocation_multipliers:
  - [0.02599461779779271, 0.2780607059614467]
  - [0.02599461779779271, -0.2780607059614467]
  - [0.00018907484934662747, 0.0]
  - [8.414497139797767e-08, 0.0]
  arclength: 7.354966799075811
  newton_iterations: 5
- parameter: 7.9901811189453
  frequency_hz: 7.99018111895
  initial_state: [1.0983383928993484, -1.1270120434996442, 39.162539259831206, 5.559765354173771]
  metrics:
    stroke_amplitude_deg: 77.392918986011
    mean_lift_N: 0.027792781124962078
    mean_lift_gf: 2.8340749516870773
    mean_drag_N: 0.016434898279366627
    lift_to_drag: 1.6910832456964355
    lift_coefficient: 1.3788876334091282
    aero_power_W: 0.08158914961783498
    damping_power_W: 0.0011710601649516732
    input_power_W: 0.08275734146905141
    rotation_amplitude_deg: 67.3510401221596
    alpha_midstroke_deg: 24.84222492706258
    flip_phase_deg: -14.750764870457402
    flip_duration: 0.14675000000000002
    floquet_multipliers:
    - [-0.04084850400167041, 0.15849468998739505]
    - [-0.04084850400167041, -0.15849468998739505]
    - [0.00014485579847389903, 0.0]
    - [3.2205191510172147e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.46593267053682e-05}
  stable: true
  collocation_multipliers:
  - [-0.04084850400167041, 0.15849468998739505]
  - [-0.04084850400167041, -0.15849468998739505]
  - [0.00014485579847389903, 0.0]
  - [3.2205191510172147e-07, 0.0]
  arclength: 7.390920332310212
  newton_iterations: 4
- parameter: 7.998585191551919
  frequency_hz: 7.99858519155
  initial_state: [1.0978945398728923, -1.1263904008620702, 39.390480574232846, 5.369938837319234]
  metrics:
    stroke_amplitude_deg: 77.51386265790296
    mean_lift_N: 0.027931242108649952
    mean_lift_gf: 2.848194042680217
    mean_drag_N: 0.016504251167029346
    lift_to_drag: 1.6923665197514919
    lift_coefficient: 1.3785347324157544
    aero_power_W: 0.08218258370093169
    damping_power_W: 0.0011750060284951268
    input_power_W: 0.0833573942900425
    rotation_amplitude_deg: 67.35826715005777
    alpha_midstroke_deg: 24.824741397118654
    flip_phase_deg: -14.777981852620698
    flip_duration: 0.14675000000000002
    floquet_multipliers:
    - [-0.05396502290463232, 0.16753428111987348]
    - [-0.05396502290463232, -0.16753428111987348]
    - [0.0005326442454127981, 0.0]
    - [7.229117484081852e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.344595653178428e-06}
  stable: true
  collocation_multipliers:
  - [-0.05396502290463232, 0.16753428111987348]
  - [-0.05396502290463232, -0.16753428111987348]
  - [0.0005326442454127981, 0.0]
  - [7.229117484081852e-08, 0.0]
  arclength: 7.437659925514933
  newton_iterations: 6
- parameter: 8.006590899487573
  frequency_hz: 8.00659089949
  initial_state: [1.097617210974258, -1.125744655760567, 39.60759264095391, 5.0278457648696735]
  metrics:
    stroke_amplitude_deg: 77.63711357823576
    mean_lift_N: 0.02806402132106023
    mean_lift_gf: 2.8617337542443373
    mean_drag_N: 0.016568821928278805
    lift_to_drag: 1.6937849560180265
    lift_coefficient: 1.3779340570303187
    aero_power_W: 0.08275026393621487
    damping_power_W: 0.0011792702927167782
    input_power_W: 0.08393301158557367
    rotation_amplitude_deg: 67.37040699369749
    alpha_midstroke_deg: 24.8312129701045
    flip_phase_deg: -14.815171575242037
    flip_duration: 0.14675000000000002
    floquet_multipliers:
    - [-0.03778305231427612, 0.20742683906245205]
    - [-0.03778305231427612, -0.20742683906245205]
    - [2.203151987231101e-06, 4.724772299601461e-06]
    - [2.203151987231101e-06, -4.724772299601461e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.14301426379443e-05}
  stable: true
  collocation_multipliers:
  - [-0.03778305231427612, 0.20742683906245205]
  - [-0.03778305231427612, -0.20742683906245205]
  - [2.203151987231101e-06, 4.724772299601461e-06]
  - [2.203151987231101e-06, -4.724772299601461e-06]
  arclength: 7.484399518719655
  newton_iterations: 5
- parameter: 8.017252273995116
  frequency_hz: 8.017252274
  initial_state: [1.0971654323226636, -1.125612352957592, 39.89669544437521, 4.589688694604667]
  metrics:
    stroke_amplitude_deg: 77.79957893951962
    mean_lift_N: 0.028240342739049438
    mean_lift_gf: 2.8797135351062226
    mean_drag_N: 0.016651822674403762
    lift_to_drag: 1.6959310275660628
    lift_coefficient: 1.3771363516445758
    aero_power_W: 0.08350320394222845
    damping_power_W: 0.0011849465983838363
    input_power_W: 0.08469919031023769
    rotation_amplitude_deg: 67.37685932526529
    alpha_midstroke_deg: 24.82477250733717
    flip_phase_deg: -14.864003483243344
    flip_duration: 0.14625
    floquet_multipliers:
    - [0.12547925574101793, 0.2664850507373922]
    - [0.12547925574101793, -0.2664850507373922]
    - [0.00368706174766517, 0.0]
    - [3.4467176920601852e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013034091099302416}
  stable: true
  collocation_multipliers:
  - [0.12547925574101793, 0.2664850507373922]
  - [0.12547925574101793, -0.2664850507373922]
  - [0.00368706174766517, 0.0]
  - [3.4467176920601852e-09, 0.0]
  arclength: 7.545160989885792
  newton_iterations: 6
- parameter: 8.02486091364142
  frequency_hz: 8.02486091364
  initial_state: [1.096535802593896, -1.1257361684372547, 40.130890691115496, 4.283540392170325]
  metrics:
    stroke_amplitude_deg: 77.92096432965052
    mean_lift_N: 0.028374569514278244
    mean_lift_gf: 2.893400856997878
    mean_drag_N: 0.01672529950539265
    lift_to_drag: 1.6965059133996123
    lift_coefficient: 1.3767598341000735
    aero_power_W: 0.08412513244205791
    damping_power_W: 0.0011905409422038715
    input_power_W: 0.085312234724927
    rotation_amplitude_deg: 67.38841898162384
    alpha_midstroke_deg: 24.842790337240558
    flip_phase_deg: -14.898392571203733
    flip_duration: 0.146
    floquet_multipliers:
    - [0.16238678634192152, 0.2626650692836896]
    - [0.16238678634192152, -0.2626650692836896]
    - [0.008877428022503294, 0.0]
    - [1.299025243499179e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.03067548971619e-05}
  stable: true
  collocation_multipliers:
  - [0.16238678634192152, 0.2626650692836896]
  - [0.16238678634192152, -0.2626650692836896]
  - [0.008877428022503294, 0.0]
  - [1.299025243499179e-09, 0.0]
  arclength: 7.60592246105193
  newton_iterations: 5
- parameter: 8.037894637359713
  frequency_hz: 8.03789463736
  initial_state: [1.0960500602385772, -1.1259436716582774, 40.49523708899021, 3.5475764025312935]
  metrics:
    stroke_amplitude_deg: 78.13371311823481
    mean_lift_N: 0.028595171574298472
    mean_lift_gf: 2.915896006719774
    mean_drag_N: 0.016827466521256745
    lift_to_drag: 1.699315315123436
    lift_coefficient: 1.3754465950026085
    aero_power_W: 0.08507800132874094
    damping_power_W: 0.0011985757910102325
    input_power_W: 0.08628276787077525
    rotation_amplitude_deg: 67.40155877908357
    alpha_midstroke_deg: 24.823375016739966
    flip_phase_deg: -14.971871762560902
    flip_duration: 0.14550000000000002
    floquet_multipliers:
    - [0.061003442568659375, 0.2526981924264332]
    - [0.061003442568659375, -0.2526981924264332]
    - [0.005608958734640551, 0.0]
    - [2.8741274329235725e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.174956456375571e-05}
  stable: true
  collocation_multipliers:
  - [0.061003442568659375, 0.2526981924264332]
  - [0.061003442568659375, -0.2526981924264332]
  - [0.005608958734640551, 0.0]
  - [2.8741274329235725e-09, 0.0]
  arclength: 7.684912373567908
  newton_iterations: 7
- parameter: 8.04492723437197
  frequency_hz: 8.04492723437
  initial_state: [1.0958603220286156, -1.1262128244018184, 40.689602826171395, 3.097816569797722]
  metrics:
    stroke_amplitude_deg: 78.25136507873168
    mean_lift_N: 0.028713919667176173
    mean_lift_gf: 2.928004942276534
    mean_drag_N: 0.01687994462302848
    lift_to_drag: 1.7010671722230166
    lift_coefficient: 1.3746019848241924
    aero_power_W: 0.08558512181401019
    damping_power_W: 0.0012029276841577135
    input_power_W: 0.08680312859393394
    rotation_amplitude_deg: 67.41090135239858
    alpha_midstroke_deg: 24.83832911227679
    flip_phase_deg: -15.0146287940018
    flip_duration: 0.14500000000000002
    floquet_multipliers:
    - [-0.05853402690808899, 0.200017445532451]
    - [-0.05853402690808899, -0.200017445532451]
    - [0.00195238854419911, 0.0]
    - [1.2599325655907356e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001737160400815853}
  stable: true
  collocation_multipliers:
  - [-0.05853402690808899, 0.200017445532451]
  - [-0.05853402690808899, -0.200017445532451]
  - [0.00195238854419911, 0.0]
  - [1.2599325655907356e-08, 0.0]
  arclength: 7.732306321077495
  newton_iterations: 5
- parameter: 8.055142328962136
  frequency_hz: 8.05514232896
  initial_state: [1.0949954050627961, -1.1267419785610324, 41.01482964583911, 2.5491305206833736]
  metrics:
    stroke_amplitude_deg: 78.42476320507306
    mean_lift_N: 0.028898920117450738
    mean_lift_gf: 2.9468697381318534
    mean_drag_N: 0.01698030714378058
    lift_to_drag: 1.7019079733216496
    lift_coefficient: 1.3738563219181699
    aero_power_W: 0.08645564108578352
    damping_power_W: 0.0012114428855340247
    input_power_W: 0.08766031463707216
    rotation_amplitude_deg: 67.42764433440651
    alpha_midstroke_deg: 24.814440808967515
    flip_phase_deg: -15.069291496399016
    flip_duration: 0.14450000000000002
    floquet_multipliers:
    - [0.09821075972287585, 0.2546508151391441]
    - [0.09821075972287585, -0.2546508151391441]
    - [0.007562412095633968, 0.0]
    - [1.8447456004721248e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.722233571038077e-05}
  stable: true
  collocation_multipliers:
  - [0.09821075972287585, 0.2546508151391441]
  - [0.09821075972287585, -0.2546508151391441]
  - [0.007562412095633968, 0.0]
  - [1.8447456004721248e-09, 0.0]
  arclength: 7.793918452839958
  newton_iterations: 6
- parameter: 8.06298891521561
  frequency_hz: 8.06298891522
  initial_state: [1.0943299187609254, -1.1270696008092524, 41.24970327814246, 2.2702099001275746]
  metrics:
    stroke_amplitude_deg: 78.54753466784399
    mean_lift_N: 0.029036201696511887
    mean_lift_gf: 2.96086856332304
    mean_drag_N: 0.01705076606044106
    lift_to_drag: 1.70292651917135
    lift_coefficient: 1.3733939596254667
    aero_power_W: 0.08708376902012345
    damping_power_W: 0.0012169326892284662
    input_power_W: 0.08828410462399101
    rotation_amplitude_deg: 67.4389789089747
    alpha_midstroke_deg: 24.838110104397614
    flip_phase_deg: -15.10291128746993
    flip_duration: 0.14425000000000002
    floquet_multipliers:
    - [0.023765695935271197, 0.24509186476123782]
    - [0.023765695935271197, -0.24509186476123782]
    - [0.00046302998554437316, 0.0]
    - [3.568963702201165e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001879963038826819}
  stable: true
  collocation_multipliers:
  - [0.023765695935271197, 0.24509186476123782]
  - [0.023765695935271197, -0.24509186476123782]
  - [0.00046302998554437316, 0.0]
  - [3.568963702201165e-08, 0.0]
  arclength: 7.8555305846024215
  newton_iterations: 5
- parameter: 8.075058550620808
  frequency_hz: 8.07505855062
  initial_state: [1.0941064847485986, -1.1280467896023216, 41.58359909641062, 1.4026686001244943]
  metrics:
    stroke_amplitude_deg: 78.75698445219247
    mean_lift_N: 0.029242094426917234
    mean_lift_gf: 2.981863778855902
    mean_drag_N: 0.01713729089493539
    lift_to_drag: 1.70634288734395
    lift_coefficient: 1.3716759636610563
    aero_power_W: 0.08795166390172632
    damping_power_W: 0.0012243876834479158
    input_power_W: 0.08918498238791496
    rotation_amplitude_deg: 67.44476365631662
    alpha_midstroke_deg: 24.84175921850303
    flip_phase_deg: -15.17704481225293
    flip_duration: 0.14350000000000002
    floquet_multipliers:
    - [0.14748688953123143, 0.25783192353290824]
    - [0.14748688953123143, -0.25783192353290824]
    - [0.004251588436400494, 0.0]
    - [2.4074414300320207e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010013796607461537}
  stable: true
  collocation_multipliers:
  - [0.14748688953123143, 0.25783192353290824]
  - [0.14748688953123143, -0.25783192353290824]
  - [0.004251588436400494, 0.0]
  - [2.4074414300320207e-09, 0.0]
  arclength: 7.935626355893624
  newton_iterations: 4
- parameter: 8.09001859103947
  frequency_hz: 8.09001859104
  initial_state: [1.0931423771927435, -1.1292466410179693, 42.03342221162285, 0.5568493920395071]
  metrics:
    stroke_amplitude_deg: 79.00928193408117
    mean_lift_N: 0.02950763215407287
    mean_lift_gf: 3.0089410914096937
    mean_drag_N: 0.017266706761975836
    lift_to_drag: 1.7089322567899046
    lift_coefficient: 1.370224293713646
    aero_power_W: 0.08914743921379599
    damping_power_W: 0.0012352011597371933
    input_power_W: 0.09038662014224182
    rotation_amplitude_deg: 67.46543234470853
    alpha_midstroke_deg: 24.810643292794797
    flip_phase_deg: -15.249454871203643
    flip_duration: 0.14250000000000002
    floquet_multipliers:
    - [0.22951665845986702, 0.2207069469624494]
    - [0.22951665845986702, -0.2207069469624494]
    - [0.005804385127815182, 0.0]
    - [1.5077524312110013e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.403050697515095e-05}
  stable: true
  collocation_multipliers:
  - [0.22951665845986702, 0.2207069469624494]
  - [0.22951665845986702, -0.2207069469624494]
  - [0.005804385127815182, 0.0]
  - [1.5077524312110013e-09, 0.0]
  arclength: 8.039750858572187
  newton_iterations: 10
- parameter: 8.09996586604011
  frequency_hz: 8.09996586604
  initial_state: [1.0923862224990724, -1.1300820340042272, 42.337936995946286, 0.029905354514284405]
  metrics:
    stroke_amplitude_deg: 79.17495208765955
    mean_lift_N: 0.02968651969320254
    mean_lift_gf: 3.027182543804718
    mean_drag_N: 0.01735648592814337
    lift_to_drag: 1.710399202701864
    lift_coefficient: 1.3693985421716075
    aero_power_W: 0.08996015086154735
    damping_power_W: 0.0012424538365616523
    input_power_W: 0.09119839897589009
    rotation_amplitude_deg: 67.47962967538774
    alpha_midstroke_deg: 24.81431064109871
    flip_phase_deg: -15.289181070912244
    flip_duration: 0.14200000000000002
    floquet_multipliers:
    - [-0.012057856246716033, 0.21503682453416345]
    - [-0.012057856246716033, -0.21503682453416345]
    - [-2.068119524695661e-06, 3.899267768373794e-06]
    - [-2.068119524695661e-06, -3.899267768373794e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.611618478108626e-05}
  stable: true
  collocation_multipliers:
  - [-0.012057856246716033, 0.21503682453416345]
  - [-0.012057856246716033, -0.21503682453416345]
  - [-2.068119524695661e-06, 3.899267768373794e-06]
  - [-2.068119524695661e-06, -3.899267768373794e-06]
  arclength: 8.102225560179326
  newton_iterations: 6
- parameter: 8.110816701470096
  frequency_hz: 8.11081670147
  initial_state: [1.0917513225431172, -1.1312620248831786, 42.656768822972545, -0.5841137683475062]
  metrics:
    stroke_amplitude_deg: 79.35147427317311
    mean_lift_N: 0.02987856440591609
    mean_lift_gf: 3.0467656545217876
    mean_drag_N: 0.017447724788879064
    lift_to_drag: 1.712461926552181
    lift_coefficient: 1.3684632046808494
    aero_power_W: 0.09079477032175229
    damping_power_W: 0.0012488816392899234
    input_power_W: 0.09204525408634331
    rotation_amplitude_deg: 67.48944791217336
    alpha_midstroke_deg: 24.783452362225468
    flip_phase_deg: -15.316655660261466
    flip_duration: 0.14150000000000001
    floquet_multipliers:
    - [0.07076649110218682, 0.2484085886497545]
    - [0.07076649110218682, -0.2484085886497545]
    - [0.001969091228952949, 0.0]
    - [6.562383158251324e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.740584364729769e-05}
  stable: true
  collocation_multipliers:
  - [0.07076649110218682, 0.2484085886497545]
  - [0.07076649110218682, -0.2484085886497545]
  - [0.001969091228952949, 0.0]
  - [6.562383158251324e-09, 0.0]
  arclength: 8.164700261786464
  newton_iterations: 6
- parameter: 8.121117849251624
  frequency_hz: 8.12111784925
  initial_state: [1.0909153215669722, -1.1321542786226388, 42.95525275478114, -0.9869166626897674]
  metrics:
    stroke_amplitude_deg: 79.50135468969086
    mean_lift_N: 0.03005856531205109
    mean_lift_gf: 3.0651206387554453
    mean_drag_N: 0.01753649326276322
    lift_to_drag: 1.7140579283246489
    lift_coefficient: 1.3680442199617766
    aero_power_W: 0.09157272487833648
    damping_power_W: 0.0012537197156843177
    input_power_W: 0.09283206762280603
    rotation_amplitude_deg: 67.49416183198271
    alpha_midstroke_deg: 24.777995464500595
    flip_phase_deg: -15.320493145703555
    flip_duration: 0.14150000000000001
    floquet_multipliers:
    - [0.1394288400937317, 0.2793407857431009]
    - [0.1394288400937317, -0.2793407857431009]
    - [0.020402226093406813, 0.0]
    - [4.145430759205984e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.0572051546689276e-05}
  stable: true
  collocation_multipliers:
  - [0.1394288400937317, 0.2793407857431009]
  - [0.1394288400937317, -0.2793407857431009]
  - [0.020402226093406813, 0.0]
  - [4.145430759205984e-10, 0.0]
  arclength: 8.227174963393603
  newton_iterations: 4
- parameter: 8.138245667125021
  frequency_hz: 8.13824566713
  initial_state: [1.089140005019558, -1.1338898417627408, 43.44875474621808, -1.0726363776743435]
  metrics:
    stroke_amplitude_deg: 79.71031890675982
    mean_lift_N: 0.03035637351958001
    mean_lift_gf: 3.095488624512959
    mean_drag_N: 0.017696923053448943
    lift_to_drag: 1.7153475453273146
    lift_coefficient: 1.3685849960838072
    aero_power_W: 0.09283547424430427
    damping_power_W: 0.0012582735878728128
    input_power_W: 0.09409647877995947
    rotation_amplitude_deg: 67.50991338724003
    alpha_midstroke_deg: 24.77170828919342
    flip_phase_deg: -15.253260131112459
    flip_duration: 0.14250000000000002
    floquet_multipliers:
    - [0.0006118063063831926, 0.15237627737612983]
    - [0.0006118063063831926, -0.15237627737612983]
    - [6.042554082435042e-05, 0.0]
    - [5.568502850637442e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9022847802522932e-05}
  stable: true
  collocation_multipliers:
  - [0.0006118063063831926, 0.15237627737612983]
  - [0.0006118063063831926, -0.15237627737612983]
  - [6.042554082435042e-05, 0.0]
  - [5.568502850637442e-07, 0.0]
  arclength: 8.308392075482882
  newton_iterations: 6
- parameter: 8.152205840788055
  frequency_hz: 8.15220584079
  initial_state: [1.087354111349724, -1.1344893370307099, 43.85056611662852, -0.38365653390214727]
  metrics:
    stroke_amplitude_deg: 79.88196385294914
    mean_lift_N: 0.030597374724955537
    mean_lift_gf: 3.120063908159824
    mean_drag_N: 0.01782818088639074
    lift_to_drag: 1.716236497707528
    lift_coefficient: 1.3688283651468518
    aero_power_W: 0.09391589872251038
    damping_power_W: 0.00126365349427611
    input_power_W: 0.09517278087927974
    rotation_amplitude_deg: 67.51805811406368
    alpha_midstroke_deg: 24.76718198805937
    flip_phase_deg: -15.243017364905931
    flip_duration: 0.14300000000000002
    floquet_multipliers:
    - [0.009474893547352644, 0.19171013865934716]
    - [0.009474893547352644, -0.19171013865934716]
    - [0.0008656154607014187, 0.0]
    - [2.2410766413686543e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.114783706211999e-05}
  stable: true
  collocation_multipliers:
  - [0.009474893547352644, 0.19171013865934716]
  - [0.009474893547352644, -0.19171013865934716]
  - [0.0008656154607014187, 0.0]
  - [2.2410766413686543e-08, 0.0]
  arclength: 8.38960918757216
  newton_iterations: 7
- parameter: 8.160838582454184
  frequency_hz: 8.16083858245
  initial_state: [1.0866489864269169, -1.1346272604121483, 44.055272984996364, 1.7356831855248191]
  metrics:
    stroke_amplitude_deg: 79.98728952834992
    mean_lift_N: 0.03074005384084728
    mean_lift_gf: 3.1346131289326404
    mean_drag_N: 0.017896534617278012
    lift_to_drag: 1.7176539759361924
    lift_coefficient: 1.3686917785853292
    aero_power_W: 0.09450826777195248
    damping_power_W: 0.0012655841871989238
    input_power_W: 0.09578284704007181
    rotation_amplitude_deg: 67.52032621617813
    alpha_midstroke_deg: 24.760739803150777
    flip_phase_deg: -15.24385861076107
    flip_duration: 0.14325000000000002
    floquet_multipliers:
    - [0.033496819874806266, 0.22460587071700336]
    - [0.033496819874806266, -0.22460587071700336]
    - [0.0001692353441729606, 0.0]
    - [8.148114211650717e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.391118763303387e-05}
  stable: true
  collocation_multipliers:
  - [0.033496819874806266, 0.22460587071700336]
  - [0.033496819874806266, -0.22460587071700336]
  - [0.0001692353441729606, 0.0]
  - [8.148114211650717e-08, 0.0]
  arclength: 8.438339454825728
  newton_iterations: 5
- parameter: 8.169250560009957
  frequency_hz: 8.16925056001
  initial_state: [1.0856054621745828, -1.1344692223392705, 44.29314141708384, 2.6614535504077734]
  metrics:
    stroke_amplitude_deg: 80.10206716181303
    mean_lift_N: 0.030887096564568898
    mean_lift_gf: 3.1496073138705776
    mean_drag_N: 0.017973872918679357
    lift_to_drag: 1.7184441385734661
    lift_coefficient: 1.3684778618017166
    aero_power_W: 0.09518490634993426
    damping_power_W: 0.0012701196276193173
    input_power_W: 0.09645805007494282
    rotation_amplitude_deg: 67.5301881699159
    alpha_midstroke_deg: 24.766492609047795
    flip_phase_deg: -15.264889931130204
    flip_duration: 0.14325000000000002
    floquet_multipliers:
    - [0.006369103946605633, 0.20034728572146904]
    - [0.006369103946605633, -0.20034728572146904]
    - [1.319006560466131e-05, 0.0]
    - [1.3098260070567156e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.135142569117538e-05}
  stable: true
  collocation_multipliers:
  - [0.006369103946605633, 0.20034728572146904]
  - [0.006369103946605633, -0.20034728572146904]
  - [1.319006560466131e-05, 0.0]
  - [1.3098260070567156e-06, 0.0]
  arclength: 8.501688802255366
  newton_iterations: 5
- parameter: 8.180573164117341
  frequency_hz: 8.18057316412
  initial_state: [1.084125888150579, -1.1342718468786634, 44.62493968614932, 3.2738865281146503]
  metrics:
    stroke_amplitude_deg: 80.26049043441196
    mean_lift_N: 0.031086733796158388
    mean_lift_gf: 3.1699646460471604
    mean_drag_N: 0.01807803534535172
    lift_to_drag: 1.7195858511335143
    lift_coefficient: 1.3680960238537943
    aero_power_W: 0.0961184520653678
    damping_power_W: 0.0012769808551122371
    input_power_W: 0.09738622118981047
    rotation_amplitude_deg: 67.5452383084835
    alpha_midstroke_deg: 24.81805328943883
    flip_phase_deg: -15.30035784041215
    flip_duration: 0.14325000000000002
    floquet_multipliers:
    - [0.005684574712852464, 0.2029009984796118]
    - [0.005684574712852464, -0.2029009984796118]
    - [0.00010617082129647859, 0.0]
    - [1.5358016110363681e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.458967148562628e-05}
  stable: true
  collocation_multipliers:
  - [0.005684574712852464, 0.2029009984796118]
  - [0.005684574712852464, -0.2029009984796118]
  - [0.00010617082129647859, 0.0]
  - [1.5358016110363681e-07, 0.0]
  arclength: 8.584042953913896
  newton_iterations: 7
- parameter: 8.187873344065315
  frequency_hz: 8.18787334407
  initial_state: [1.08339075762774, -1.1340264558046877, 44.823580387827555, 3.63000417289894]
  metrics:
    stroke_amplitude_deg: 80.36258011540771
    mean_lift_N: 0.031211326086247833
    mean_lift_gf: 3.1826695238687863
    mean_drag_N: 0.018136208007389513
    lift_to_drag: 1.7209400153290546
    lift_coefficient: 1.36764951767677
    aero_power_W: 0.09667221298383373
    damping_power_W: 0.0012805820831352194
    input_power_W: 0.09795120601932714
    rotation_amplitude_deg: 67.55236440345284
    alpha_midstroke_deg: 24.801062973721418
    flip_phase_deg: -15.327458655968183
    flip_duration: 0.14325000000000002
    floquet_multipliers:
    - [0.05188384897310434, 0.23157740552974973]
    - [0.05188384897310434, -0.23157740552974973]
    - [0.0007783323488990403, 0.0]
    - [1.5240406452967296e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.622284917553631e-05}
  stable: true
  collocation_multipliers:
  - [0.05188384897310434, 0.23157740552974973]
  - [0.05188384897310434, -0.23157740552974973]
  - [0.0007783323488990403, 0.0]
  - [1.5240406452967296e-08, 0.0]
  arclength: 8.633455444909012
  newton_iterations: 5
- parameter: 8.195556919235516
  frequency_hz: 8.19555691924
  initial_state: [1.082333166466121, -1.133871866443627, 45.05558071571631, 3.8106536934811115]
  metrics:
    stroke_amplitude_deg: 80.47342451231647
    mean_lift_N: 0.0313483885997527
    mean_lift_gf: 3.196646010590028
    mean_drag_N: 0.018208300271720917
    lift_to_drag: 1.7216537585575458
    lift_coefficient: 1.3673065216439586
    aero_power_W: 0.0973227055824572
    damping_power_W: 0.0012856500921413173
    input_power_W: 0.09859791310381924
    rotation_amplitude_deg: 67.56086397678706
    alpha_midstroke_deg: 24.752225519222936
    flip_phase_deg: -15.356787317995181
    flip_duration: 0.14300000000000002
    floquet_multipliers:
    - [0.0399028732002808, 0.23712053766938757]
    - [0.0399028732002808, -0.23712053766938757]
    - [0.004217861778305097, 0.0]
    - [2.689550314413272e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010591066738181812}
  stable: true
  collocation_multipliers:
  - [0.0399028732002808, 0.23712053766938757]
  - [0.0399028732002808, -0.23712053766938757]
  - [0.004217861778305097, 0.0]
  - [2.689550314413272e-09, 0.0]
  arclength: 8.697691683202665
  newton_iterations: 5
- parameter: 8.206902932922567
  frequency_hz: 8.20690293292
  initial_state: [1.081279630023874, -1.133203373373234, 45.3722865539997, 3.9759262151435606]
  metrics:
    stroke_amplitude_deg: 80.64376290986822
    mean_lift_N: 0.03154527096186985
    mean_lift_gf: 3.2167224242600527
    mean_drag_N: 0.018298545021716666
    lift_to_drag: 1.7239223623753692
    lift_coefficient: 1.366301897191373
    aero_power_W: 0.09820663209520275
    damping_power_W: 0.0012922187733309602
    input_power_W: 0.09950041749130684
    rotation_amplitude_deg: 67.57279017635172
    alpha_midstroke_deg: 24.79707528873173
    flip_phase_deg: -15.41415971855626
    flip_duration: 0.14275000000000002
    floquet_multipliers:
    - [0.2895993349188801, 0.15677255345241445]
    - [0.2895993349188801, -0.15677255345241445]
    - [0.06444279850589595, 0.0]
    - [8.937929587896517e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.574488642987266e-05}
  stable: true
  collocation_multipliers:
  - [0.2895993349188801, 0.15677255345241445]
  - [0.2895993349188801, -0.15677255345241445]
  - [0.06444279850589595, 0.0]
  - [8.937929587896517e-11, 0.0]
  arclength: 8.781198792984414
  newton_iterations: 6
- parameter: 8.214617437565057
  frequency_hz: 8.21461743757
  initial_state: [1.08039304023173, -1.132917731372815, 45.59891886404451, 3.9299491342404256]
  metrics:
    stroke_amplitude_deg: 80.76017789224528
    mean_lift_N: 0.031681621370216836
    mean_lift_gf: 3.2306262964638113
    mean_drag_N: 0.01836423550893505
    lift_to_drag: 1.725180520300029
    lift_coefficient: 1.365685666286579
    aero_power_W: 0.09883869524748065
    damping_power_W: 0.001297221330859224
    input_power_W: 0.1001387393477873
    rotation_amplitude_deg: 67.5807907511534
    alpha_midstroke_deg: 24.788642496969565
    flip_phase_deg: -15.452431787053307
    flip_duration: 0.14250000000000002
    floquet_multipliers:
    - [0.16676312265293514, 0.2494894898950502]
    - [0.16676312265293514, -0.2494894898950502]
    - [0.0007064103717697077, 0.0]
    - [9.595827210803953e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.818858581417158e-05}
  stable: true
  collocation_multipliers:
  - [0.16676312265293514, 0.2494894898950502]
  - [0.16676312265293514, -0.2494894898950502]
  - [0.0007064103717697077, 0.0]
  - [9.595827210803953e-09, 0.0]
  arclength: 8.822952347875288
  newton_iterations: 8
- parameter: 8.218365016565883
  frequency_hz: 8.21836501657
  initial_state: [1.0801003903427768, -1.1327094050602184, 45.70171527189349, 3.852422018260395]
  metrics:
    stroke_amplitude_deg: 80.81792294696471
    mean_lift_N: 0.0317459203732968
    mean_lift_gf: 3.237182970055707
    mean_drag_N: 0.01839140888367596
    lift_to_drag: 1.726127703107845
    lift_coefficient: 1.3652565584225103
    aero_power_W: 0.09911992501932024
    damping_power_W: 0.0012991885805507945
    input_power_W: 0.10043235092274462
    rotation_amplitude_deg: 67.578419689448
    alpha_midstroke_deg: 24.799250554125596
    flip_phase_deg: -15.47362491411258
    flip_duration: 0.14200000000000002
    floquet_multipliers:
    - [0.07724562757922253, 0.23587309390299574]
    - [0.07724562757922253, -0.23587309390299574]
    - [0.006529531912154028, 0.0]
    - [1.513450041829157e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013180337562516075}
  stable: true
  collocation_multipliers:
  - [0.07724562757922253, 0.23587309390299574]
  - [0.07724562757922253, -0.23587309390299574]
  - [0.006529531912154028, 0.0]
  - [1.513450041829157e-09, 0.0]
  arclength: 8.848004480809813
  newton_iterations: 5
- parameter: 8.220896641628395
  frequency_hz: 8.22089664163
  initial_state: [1.0791865731073145, -1.1331950897531213, 45.80107414402477, 4.019233301210677]
  metrics:
    stroke_amplitude_deg: 80.84463563906858
    mean_lift_N: 0.031795949573246995
    mean_lift_gf: 3.24228452868686
    mean_drag_N: 0.018429318194903725
    lift_to_drag: 1.7252916921277943
    lift_coefficient: 1.3656631112945696
    aero_power_W: 0.09941016603753117
    damping_power_W: 0.0013018479477867947
    input_power_W: 0.10069450800128316
    rotation_amplitude_deg: 67.59011252176464
    alpha_midstroke_deg: 24.78227657228213
    flip_phase_deg: -15.468376025636335
    flip_duration: 0.14225000000000002
    floquet_multipliers:
    - [0.22425901484083294, 0.2315782230052861]
    - [0.22425901484083294, -0.2315782230052861]
    - [0.0018831285128049465, 0.0]
    - [3.09774043634643e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00017385242137120619}
  stable: true
  collocation_multipliers:
  - [0.22425901484083294, 0.2315782230052861]
  - [0.22425901484083294, -0.2315782230052861]
  - [0.0018831285128049465, 0.0]
  - [3.09774043634643e-09, 0.0]
  arclength: 8.880572253624695
  newton_iterations: 6
- parameter: 8.227295041884899
  frequency_hz: 8.22729504188
  initial_state: [1.0790182029210922, -1.1325422500453337, 45.96562399816097, 3.7548263769408528]
  metrics:
    stroke_amplitude_deg: 80.9514984542629
    mean_lift_N: 0.031904605734047464
    mean_lift_gf: 3.2533643735676776
    mean_drag_N: 0.018468020590438096
    lift_to_drag: 1.7275595713038259
    lift_coefficient: 1.3645894992617418
    aero_power_W: 0.0998589289678982
    damping_power_W: 0.0013051370422352783
    input_power_W: 0.1011756190395445
    rotation_amplitude_deg: 67.59447211828359
    alpha_midstroke_deg: 24.74108558667198
    flip_phase_deg: -15.515235136637802
    flip_duration: 0.14175
    floquet_multipliers:
    - [0.12052568978776657, 0.25142747502699997]
    - [0.12052568978776657, -0.25142747502699997]
    - [0.0006761408753351739, 0.0]
    - [1.1484320478079572e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011418787965608202}
  stable: true
  collocation_multipliers:
  - [0.12052568978776657, 0.25142747502699997]
  - [0.12052568978776657, -0.25142747502699997]
  - [0.0006761408753351739, 0.0]
  - [1.1484320478079572e-08, 0.0]
  arclength: 8.913140026439578
  newton_iterations: 6
- parameter: 8.230854515633785
  frequency_hz: 8.23085451563
  initial_state: [1.078375921063443, -1.1326216593369618, 46.07908926201337, 3.7921843941366924]
  metrics:
    stroke_amplitude_deg: 81.00120771847348
    mean_lift_N: 0.031969166999293405
    mean_lift_gf: 3.2599477904578427
    mean_drag_N: 0.01850345360447049
    lift_to_drag: 1.7277405441527713
    lift_coefficient: 1.36449218378191
    aero_power_W: 0.10017832888114245
    damping_power_W: 0.0013076589610614272
    input_power_W: 0.10149046924408058
    rotation_amplitude_deg: 67.59487222795711
    alpha_midstroke_deg: 24.803940610367288
    flip_phase_deg: -15.526914375130254
    flip_duration: 0.14175
    floquet_multipliers:
    - [0.017904218223809915, 0.22498550966339032]
    - [0.017904218223809915, -0.22498550966339032]
    - [0.0005448036960083229, 0.0]
    - [2.0820953634657687e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.41558888246194e-05}
  stable: true
  collocation_multipliers:
  - [0.017904218223809915, 0.22498550966339032]
  - [0.017904218223809915, -0.22498550966339032]
  - [0.0005448036960083229, 0.0]
  - [2.0820953634657687e-08, 0.0]
  arclength: 8.94570779925446
  newton_iterations: 5
- parameter: 8.236058650157362
  frequency_hz: 8.23605865016
  initial_state: [1.0775261091876795, -1.1325008457380337, 46.250636398040704, 3.6978416341279656]
  metrics:
    stroke_amplitude_deg: 81.08345547556601
    mean_lift_N: 0.032066766963693635
    mean_lift_gf: 3.269900217066341
    mean_drag_N: 0.01855646641183059
    lift_to_drag: 1.7280642904755623
    lift_coefficient: 1.364157103139682
    aero_power_W: 0.10066697517580266
    damping_power_W: 0.0013122665077972661
    input_power_W: 0.10196918710600394
    rotation_amplitude_deg: 67.60792933811123
    alpha_midstroke_deg: 24.799015088953443
    flip_phase_deg: -15.553952072413308
    flip_duration: 0.14150000000000001
    floquet_multipliers:
    - [-0.0034875003568102213, 0.2169573636159998]
    - [-0.0034875003568102213, -0.2169573636159998]
    - [2.9441819457320724e-05, 0.0]
    - [4.23280945141011e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.860407718583797e-05}
  stable: true
  collocation_multipliers:
  - [-0.0034875003568102213, 0.2169573636159998]
  - [-0.0034875003568102213, -0.2169573636159998]
  - [2.9441819457320724e-05, 0.0]
  - [4.23280945141011e-07, 0.0]
  arclength: 8.988045903913807
  newton_iterations: 6
- parameter: 8.242739116225676
  frequency_hz: 8.24273911623
  initial_state: [1.0765749105918005, -1.1325994165462752, 46.44538114778239, 3.748318098049417]
  metrics:
    stroke_amplitude_deg: 81.175169516034
    mean_lift_N: 0.03218380051019151
    mean_lift_gf: 3.2818343175489604
    mean_drag_N: 0.018613304242284252
    lift_to_drag: 1.7290750793767646
    lift_coefficient: 1.3638304453682095
    aero_power_W: 0.10121283491221764
    damping_power_W: 0.001316183930549939
    input_power_W: 0.10251830669745952
    rotation_amplitude_deg: 67.61212422015248
    alpha_midstroke_deg: 24.750143681903094
    flip_phase_deg: -15.57673393025192
    flip_duration: 0.14125000000000001
    floquet_multipliers:
    - [0.01603976096063313, 0.22425924109600112]
    - [0.01603976096063313, -0.22425924109600112]
    - [-4.515536798887023e-06, 0.0]
    - [-2.438007834568708e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010449007258443722}
  stable: true
  collocation_multipliers:
  - [0.01603976096063313, 0.22425924109600112]
  - [0.01603976096063313, -0.22425924109600112]
  - [-4.515536798887023e-06, 0.0]
  - [-2.438007834568708e-06, 0.0]
  arclength: 9.030384008573154
  newton_iterations: 6
- parameter: 8.247933406729574
  frequency_hz: 8.24793340673
  initial_state: [1.0760087730634034, -1.1323362494802212, 46.604448274747966, 3.518045960356351]
  metrics:
    stroke_amplitude_deg: 81.26171448870784
    mean_lift_N: 0.03227862299792458
    mean_lift_gf: 3.291503520358592
    mean_drag_N: 0.01865854644634937
    lift_to_drag: 1.7299645012937246
    lift_coefficient: 1.3632180160842924
    aero_power_W: 0.10166035594757689
    damping_power_W: 0.0013202330165035245
    input_power_W: 0.10297008633405953
    rotation_amplitude_deg: 67.62184410021202
    alpha_midstroke_deg: 24.770567291414636
    flip_phase_deg: -15.609287667525084
    flip_duration: 0.14100000000000001
    floquet_multipliers:
    - [0.29523788506417714, 0.127526491182867]
    - [0.29523788506417714, -0.127526491182867]
    - [0.0422341562434785, 0.0]
    - [1.2807694859193252e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010199690409897299}
  stable: true
  collocation_multipliers:
  - [0.29523788506417714, 0.127526491182867]
  - [0.29523788506417714, -0.127526491182867]
  - [0.0422341562434785, 0.0]
  - [1.2807694859193252e-10, 0.0]
  arclength: 9.072722113232501
  newton_iterations: 6
- parameter: 8.24847103418084
  frequency_hz: 8.24847103418
  initial_state: [1.075746867349193, -1.1324429631475041, 46.62772629885724, 3.6052899491881134]
  metrics:
    stroke_amplitude_deg: 81.26629993448523
    mean_lift_N: 0.03228957484471714
    mean_lift_gf: 3.2926202979322334
    mean_drag_N: 0.018668181850409284
    lift_to_drag: 1.72965825507047
    lift_coefficient: 1.3633489159436007
    aero_power_W: 0.10173060278669421
    damping_power_W: 0.001320890032403154
    input_power_W: 0.10303174329400824
    rotation_amplitude_deg: 67.62264234437751
    alpha_midstroke_deg: 24.73644865581558
    flip_phase_deg: -15.607393413582823
    flip_duration: 0.14075000000000001
    floquet_multipliers:
    - [0.1593834523921356, 0.22134795237893543]
    - [0.1593834523921356, -0.22134795237893543]
    - [0.02157007226020382, 0.0]
    - [3.4158147963970587e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00019168388748666638}
  stable: true
  collocation_multipliers:
  - [0.1593834523921356, 0.22134795237893543]
  - [0.1593834523921356, -0.22134795237893543]
  - [0.02157007226020382, 0.0]
  - [3.4158147963970587e-10, 0.0]
  arclength: 9.083306639397337
  newton_iterations: 4
- parameter: 8.252557066729153
  frequency_hz: 8.25255706673
  initial_state: [1.075727564075501, -1.132170609550599, 46.72570551028306, 3.3342902898451454]
  metrics:
    stroke_amplitude_deg: 81.33320005416016
    mean_lift_N: 0.032357288026829294
    mean_lift_gf: 3.2995251208954426
    mean_drag_N: 0.018688088358666973
    lift_to_drag: 1.731439160914656
    lift_coefficient: 1.3626110098255118
    aero_power_W: 0.10199026124036398
    damping_power_W: 0.0013223899602389597
    input_power_W: 0.10332124630826256
    rotation_amplitude_deg: 67.62252074340972
    alpha_midstroke_deg: 24.77335215985372
    flip_phase_deg: -15.634505143360636
    flip_duration: 0.1405
    floquet_multipliers:
    - [-0.002716565490313307, 0.21928961824056037]
    - [-0.002716565490313307, -0.21928961824056037]
    - [7.38619731019984e-05, 0.0]
    - [1.5714938938478243e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.318819184564288e-05}
  stable: true
  collocation_multipliers:
  - [-0.002716565490313307, 0.21928961824056037]
  - [-0.002716565490313307, -0.21928961824056037]
  - [7.38619731019984e-05, 0.0]
  - [1.5714938938478243e-07, 0.0]
  arclength: 9.097066523411625
  newton_iterations: 5
- parameter: 8.25516636343948
  frequency_hz: 8.25516636344
  initial_state: [1.0751620400779058, -1.1322160256287537, 46.81557702608138, 3.3578605859972677]
  metrics:
    stroke_amplitude_deg: 81.37119797751878
    mean_lift_N: 0.03240682961345004
    mean_lift_gf: 3.304576956804825
    mean_drag_N: 0.018717397897674785
    lift_to_drag: 1.7313747236989527
    lift_coefficient: 1.3625612610648634
    aero_power_W: 0.10225056609065923
    damping_power_W: 0.001324826041742268
    input_power_W: 0.10357082193793749
    rotation_amplitude_deg: 67.62825533474353
    alpha_midstroke_deg: 24.75700294745924
    flip_phase_deg: -15.643939205411185
    flip_duration: 0.1405
    floquet_multipliers:
    - [0.12089013828411319, 0.2492975714096942]
    - [0.12089013828411319, -0.2492975714096942]
    - [0.0007006324784266949, 0.0]
    - [9.936227645571445e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.4126273968866166e-05}
  stable: true
  collocation_multipliers:
  - [0.12089013828411319, 0.2492975714096942]
  - [0.12089013828411319, -0.2492975714096942]
  - [0.0007006324784266949, 0.0]
  - [9.936227645571445e-09, 0.0]
  arclength: 9.1149543726302
  newton_iterations: 6
- parameter: 8.25802675807999
  frequency_hz: 8.25802675808
  initial_state: [1.075035902546911, -1.1320518406642381, 46.89298310892739, 3.1501903143877765]
  metrics:
    stroke_amplitude_deg: 81.41966458599933
    mean_lift_N: 0.03245668146767736
    mean_lift_gf: 3.309660431205087
    mean_drag_N: 0.01873565001306218
    lift_to_drag: 1.7323488347107847
    lift_coefficient: 1.3620890295662418
    aero_power_W: 0.10245997168386167
    damping_power_W: 0.0013263577715883189
    input_power_W: 0.10379509650535351
    rotation_amplitude_deg: 67.62428020632176
    alpha_midstroke_deg: 24.745633210736006
    flip_phase_deg: -15.662596560048115
    flip_duration: 0.1405
    floquet_multipliers:
    - [-0.015646237968666883, 0.2090836446026788]
    - [-0.015646237968666883, -0.2090836446026788]
    - [0.000959457885284318, 0.0]
    - [1.2599549087889112e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.446497184063817e-05}
  stable: true
  collocation_multipliers:
  - [-0.015646237968666883, 0.2090836446026788]
  - [-0.015646237968666883, -0.2090836446026788]
  - [0.000959457885284318, 0.0]
  - [1.2599549087889112e-08, 0.0]
  arclength: 9.132842221848774
  newton_iterations: 5
- parameter: 8.26131074407846
  frequency_hz: 8.26131074408
  initial_state: [1.0741565101502084, -1.1322323949278545, 47.008064842137685, 3.3268521432471747]
  metrics:
    stroke_amplitude_deg: 81.46114296018956
    mean_lift_N: 0.03251886880450493
    mean_lift_gf: 3.3160017747655854
    mean_drag_N: 0.018775635817562496
    lift_to_drag: 1.7319716424243372
    lift_coefficient: 1.362225752207475
    aero_power_W: 0.10279665495931983
    damping_power_W: 0.0013293284410875236
    input_power_W: 0.10411290379198337
    rotation_amplitude_deg: 67.6328010219462
    alpha_midstroke_deg: 24.76971239216587
    flip_phase_deg: -15.66859793141594
    flip_duration: 0.1405
    floquet_multipliers:
    - [0.3802799428695377, 0.0]
    - [0.2800237430643254, 0.0]
    - [0.05404597560637164, 0.0]
    - [9.536360525244217e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012562908100339975}
  stable: true
  collocation_multipliers:
  - [0.3802799428695377, 0.0]
  - [0.2800237430643254, 0.0]
  - [0.05404597560637164, 0.0]
  - [9.536360525244217e-11, 0.0]
  arclength: 9.15609642583292
  newton_iterations: 6
- parameter: 8.261859215884853
  frequency_hz: 8.26185921588
  initial_state: [1.0738603448323987, -1.1323504086480285, 47.03227972062228, 3.4471610513919066]
  metrics:
    stroke_amplitude_deg: 81.46499712079769
    mean_lift_N: 0.03253010684873761
    mean_lift_gf: 3.3171477363562083
    mean_drag_N: 0.018786087749466197
    lift_to_drag: 1.7316062440761222
    lift_coefficient: 1.362386675610134
    aero_power_W: 0.10287203116782126
    damping_power_W: 0.0013300720074594609
    input_power_W: 0.10417732301270284
    rotation_amplitude_deg: 67.63716151345142
    alpha_midstroke_deg: 24.738783313982104
    flip_phase_deg: -15.666230889864885
    flip_duration: 0.1405
    floquet_multipliers:
    - [0.15959591785316382, 0.22294864627070296]
    - [0.15959591785316382, -0.22294864627070296]
    - [0.01301494583906406, 0.0]
    - [5.558614595717888e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00023786522691562957}
  stable: true
  collocation_multipliers:
  - [0.15959591785316382, 0.22294864627070296]
  - [0.15959591785316382, -0.22294864627070296]
  - [0.01301494583906406, 0.0]
  - [5.558614595717888e-10, 0.0]
  arclength: 9.167723527824993
  newton_iterations: 5
- parameter: 8.266411357853608
  frequency_hz: 8.26641135785
  initial_state: [1.0738729966464815, -1.1320496864222518, 47.14213996506426, 3.0658883169426185]
  metrics:
    stroke_amplitude_deg: 81.5416263235726
    mean_lift_N: 0.03260639361044455
    mean_lift_gf: 3.3249268211310237
    mean_drag_N: 0.01880777815404054
    lift_to_drag: 1.7336653667110384
    lift_coefficient: 1.361515449239032
    aero_power_W: 0.1031621983692095
    damping_power_W: 0.0013317902932769698
    input_power_W: 0.10450220707556948
    rotation_amplitude_deg: 67.63535067946357
    alpha_midstroke_deg: 24.764098338621476
    flip_phase_deg: -15.696037444296449
    flip_duration: 0.14
    floquet_multipliers:
    - [0.006511020903681039, 0.21720117169607103]
    - [0.006511020903681039, -0.21720117169607103]
    - [3.8066094063388735e-05, 0.0]
    - [3.007071463798404e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.864344029654159e-05}
  stable: true
  collocation_multipliers:
  - [0.006511020903681039, 0.21720117169607103]
  - [0.006511020903681039, -0.21720117169607103]
  - [3.8066094063388735e-05, 0.0]
  - [3.007071463798404e-07, 0.0]
  arclength: 9.182838760414688
  newton_iterations: 6
- parameter: 8.2682409805038
  frequency_hz: 8.2682409805
  initial_state: [1.0735678420200498, -1.1320070051858517, 47.205011271849685, 2.981227204167274]
  metrics:
    stroke_amplitude_deg: 81.57253270487972
    mean_lift_N: 0.03264187578484577
    mean_lift_gf: 3.328544995981887
    mean_drag_N: 0.018827102188888417
    lift_to_drag: 1.7337705748530279
    lift_coefficient: 1.3613617181054203
    aero_power_W: 0.10334261719390016
    damping_power_W: 0.0013335947159537316
    input_power_W: 0.10467833413221268
    rotation_amplitude_deg: 67.64237746834928
    alpha_midstroke_deg: 24.780588149022822
    flip_phase_deg: -15.705682629594186
    flip_duration: 0.13975
    floquet_multipliers:
    - [0.13034401561271036, 0.23348354508911967]
    - [0.13034401561271036, -0.23348354508911967]
    - [0.002919909976006458, 0.0]
    - [2.370596115231341e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0273749829773678e-05}
  stable: true
  collocation_multipliers:
  - [0.13034401561271036, 0.23348354508911967]
  - [0.13034401561271036, -0.23348354508911967]
  - [0.002919909976006458, 0.0]
  - [2.370596115231341e-09, 0.0]
  arclength: 9.197953993004383
  newton_iterations: 5
- parameter: 8.270249849881303
  frequency_hz: 8.27024984988
  initial_state: [1.0731783558672732, -1.132029724209768, 47.27082891807616, 2.98782840554539]
  metrics:
    stroke_amplitude_deg: 81.60159765899164
    mean_lift_N: 0.0326791343848516
    mean_lift_gf: 3.3323443158317674
    mean_drag_N: 0.01884750375671926
    lift_to_drag: 1.7338706921971707
    lift_coefficient: 1.3612833470229175
    aero_power_W: 0.10353052329115653
    damping_power_W: 0.0013351705618952013
    input_power_W: 0.10486294277923897
    rotation_amplitude_deg: 67.64241335969895
    alpha_midstroke_deg: 24.745338729113485
    flip_phase_deg: -15.712802059680971
    flip_duration: 0.13975
    floquet_multipliers:
    - [0.005216422714941271, 0.2132028611886368]
    - [0.005216422714941271, -0.2132028611886368]
    - [-1.1961897197202856e-05, 0.0]
    - [-9.119865308631137e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.6234947635944063e-05}
  stable: true
  collocation_multipliers:
  - [0.005216422714941271, 0.2132028611886368]
  - [0.005216422714941271, -0.2132028611886368]
  - [-1.1961897197202856e-05, 0.0]
  - [-9.119865308631137e-07, 0.0]
  arclength: 9.217603795370986
  newton_iterations: 4
- parameter: 8.274223025357621
  frequency_hz: 8.27422302536
  initial_state: [1.0728059541632087, -1.1319602751507878, 47.38155518231651, 2.8373892065089446]
  metrics:
    stroke_amplitude_deg: 81.66192366153648
    mean_lift_N: 0.03274864256923067
    mean_lift_gf: 3.339432178086367
    mean_drag_N: 0.01887678534658643
    lift_to_drag: 1.7348633238102031
    lift_coefficient: 1.3608561381401383
    aero_power_W: 0.10383597732246658
    damping_power_W: 0.0013372799232489155
    input_power_W: 0.10518095425153562
    rotation_amplitude_deg: 67.64302038773285
    alpha_midstroke_deg: 24.76064702439352
    flip_phase_deg: -15.730334028497387
    flip_duration: 0.13975
    floquet_multipliers:
    - [0.2700999930377894, 0.16667971753215785]
    - [0.2700999930377894, -0.16667971753215785]
    - [0.009437853635433308, 0.0]
    - [5.597308313556779e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.317870307317331e-05}
  stable: true
  collocation_multipliers:
  - [0.2700999930377894, 0.16667971753215785]
  - [0.2700999930377894, -0.16667971753215785]
  - [0.009437853635433308, 0.0]
  - [5.597308313556779e-10, 0.0]
  arclength: 9.24314853844757
  newton_iterations: 5
- parameter: 8.279544223857188
  frequency_hz: 8.27954422386
  initial_state: [1.0721376950455546, -1.1318811687130514, 47.54250045024493, 2.6175520624384383]
  metrics:
    stroke_amplitude_deg: 81.74483683737712
    mean_lift_N: 0.032845598674843254
    mean_lift_gf: 3.349318949370402
    mean_drag_N: 0.018922568661765976
    lift_to_drag: 1.7357896415622196
    lift_coefficient: 1.3603674449746816
    aero_power_W: 0.10428758505530847
    damping_power_W: 0.0013409353827220076
    input_power_W: 0.10563774934701083
    rotation_amplitude_deg: 67.65285273743372
    alpha_midstroke_deg: 24.72518020687391
    flip_phase_deg: -15.752734011894852
    flip_duration: 0.13925
    floquet_multipliers:
    - [-0.036123196347724006, 0.17188139205590294]
    - [-0.036123196347724006, -0.17188139205590294]
    - [0.0006829039266233488, 0.0]
    - [2.483763804270487e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.736374106223925e-05}
  stable: true
  collocation_multipliers:
  - [-0.036123196347724006, 0.17188139205590294]
  - [-0.036123196347724006, -0.17188139205590294]
  - [0.0006829039266233488, 0.0]
  - [2.483763804270487e-08, 0.0]
  arclength: 9.27635670444713
  newton_iterations: 7
- parameter: 8.283204603706485
  frequency_hz: 8.28320460371
  initial_state: [1.0712718354745818, -1.1319649178818292, 47.66775403651414, 2.7088028252478034]
  metrics:
    stroke_amplitude_deg: 81.79506210969394
    mean_lift_N: 0.032914633227774395
    mean_lift_gf: 3.3563585146583588
    mean_drag_N: 0.01896352957733443
    lift_to_drag: 1.7356807493851034
    lift_coefficient: 1.3603499348394044
    aero_power_W: 0.1046522278924304
    damping_power_W: 0.00134414920229547
    input_power_W: 0.10598791880375141
    rotation_amplitude_deg: 67.65983615564778
    alpha_midstroke_deg: 24.736843967502214
    flip_phase_deg: -15.76319283091318
    flip_duration: 0.13925
    floquet_multipliers:
    - [0.10764997605225726, 0.22606453110753016]
    - [0.10764997605225726, -0.22606453110753016]
    - [0.0018853981493247613, 0.0]
    - [4.205231519320109e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.980429345076987e-05}
  stable: true
  collocation_multipliers:
  - [0.10764997605225726, 0.22606453110753016]
  - [0.10764997605225726, -0.22606453110753016]
  - [0.0018853981493247613, 0.0]
  - [4.205231519320109e-09, 0.0]
  arclength: 9.296281604046866
  newton_iterations: 6
- parameter: 8.287129251095111
  frequency_hz: 8.2871292511
  initial_state: [1.0710959676397958, -1.131843705655471, 47.76986423406556, 2.404322300351955]
  metrics:
    stroke_amplitude_deg: 81.85691493750876
    mean_lift_N: 0.032982427836395586
    mean_lift_gf: 3.363271640814711
    mean_drag_N: 0.01898762304488922
    lift_to_drag: 1.7370488006013614
    lift_coefficient: 1.359803710140791
    aero_power_W: 0.10492422088527477
    damping_power_W: 0.0013456522316324195
    input_power_W: 0.10628261842310187
    rotation_amplitude_deg: 67.65668129267472
    alpha_midstroke_deg: 24.789713979786416
    flip_phase_deg: -15.778259295869022
    flip_duration: 0.139
    floquet_multipliers:
    - [0.07554838272528464, 0.22455183629799153]
    - [0.07554838272528464, -0.22455183629799153]
    - [0.0001822075432924863, 0.0]
    - [4.9649511887909325e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011991900824217656}
  stable: true
  collocation_multipliers:
  - [0.07554838272528464, 0.22455183629799153]
  - [0.07554838272528464, -0.22455183629799153]
  - [0.0001822075432924863, 0.0]
  - [4.9649511887909325e-08, 0.0]
  arclength: 9.316206503646603
  newton_iterations: 5
- parameter: 8.289044829878467
  frequency_hz: 8.28904482988
  initial_state: [1.0703750012093811, -1.1319603774093425, 47.847287972322974, 2.610516576887524]
  metrics:
    stroke_amplitude_deg: 81.88080509288542
    mean_lift_N: 0.03302125532261773
    mean_lift_gf: 3.3672309425357008
    mean_drag_N: 0.01901715944990319
    lift_to_drag: 1.7363926200232722
    lift_coefficient: 1.3599813884940721
    aero_power_W: 0.10516109102129005
    damping_power_W: 0.0013481383403149045
    input_power_W: 0.10649673537393962
    rotation_amplitude_deg: 67.66531188255402
    alpha_midstroke_deg: 24.724315426825033
    flip_phase_deg: -15.782476796026495
    flip_duration: 0.13925
    floquet_multipliers:
    - [0.25903262743418687, 0.17883031451118714]
    - [0.25903262743418687, -0.17883031451118714]
    - [0.0010014483686083596, 0.0]
    - [4.853858833049465e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011731803441167962}
  stable: true
  collocation_multipliers:
  - [0.25903262743418687, 0.17883031451118714]
  - [0.25903262743418687, -0.17883031451118714]
  - [0.0010014483686083596, 0.0]
  - [4.853858833049465e-09, 0.0]
  arclength: 9.342108873126259
  newton_iterations: 5
- parameter: 8.294315426730641
  frequency_hz: 8.29431542673
  initial_state: [1.0700649872048988, -1.1318330760154482, 47.98647327111032, 2.2339703362506365]
  metrics:
    stroke_amplitude_deg: 81.96134804551616
    mean_lift_N: 0.03311290231466761
    mean_lift_gf: 3.376576334902093
    mean_drag_N: 0.01905143472433537
    lift_to_drag: 1.7380791942336402
    lift_coefficient: 1.359347644702273
    aero_power_W: 0.1055336391967141
    damping_power_W: 0.0013501408402378156
    input_power_W: 0.10689581706515568
    rotation_amplitude_deg: 67.6672572135159
    alpha_midstroke_deg: 24.77591409592264
    flip_phase_deg: -15.797489952245176
    flip_duration: 0.139
    floquet_multipliers:
    - [0.003631842777152325, 0.18238833591945852]
    - [0.003631842777152325, -0.18238833591945852]
    - [0.0001845059279051588, 0.0]
    - [8.157526538741476e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011260523128255089}
  stable: true
  collocation_multipliers:
  - [0.003631842777152325, 0.18238833591945852]
  - [0.003631842777152325, -0.18238833591945852]
  - [0.0001845059279051588, 0.0]
  - [8.157526538741476e-08, 0.0]
  arclength: 9.358945413288035
  newton_iterations: 7
- parameter: 8.295902070001237
  frequency_hz: 8.29590207
  initial_state: [1.0697002985793425, -1.1318614779377811, 48.03973612514297, 2.269262588769309]
  metrics:
    stroke_amplitude_deg: 81.98282608496615
    mean_lift_N: 0.03314268178968842
    mean_lift_gf: 3.379612996251362
    mean_drag_N: 0.019068762757058762
    lift_to_drag: 1.7380614679586308
    lift_coefficient: 1.3593372391884089
    aero_power_W: 0.10568829546511044
    damping_power_W: 0.0013514419834008088
    input_power_W: 0.10704537921552333
    rotation_amplitude_deg: 67.66985208284169
    alpha_midstroke_deg: 24.739727759440598
    flip_phase_deg: -15.801432085285375
    flip_duration: 0.13875
    floquet_multipliers:
    - [0.27879662302295105, 0.18304584775903607]
    - [0.27879662302295105, -0.18304584775903607]
    - [0.0006831881732163533, 0.0]
    - [6.567984734774901e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.2704442297557665e-05}
  stable: true
  collocation_multipliers:
  - [0.27879662302295105, 0.18304584775903607]
  - [0.27879662302295105, -0.18304584775903607]
  - [0.0006831881732163533, 0.0]
  - [6.567984734774901e-09, 0.0]
  arclength: 9.369047337385101
  newton_iterations: 5
- parameter: 8.296675239874709
  frequency_hz: 8.29667523987
  initial_state: [1.0693914532619766, -1.1319000632613796, 48.07200147019483, 2.3423874894311836]
  metrics:
    stroke_amplitude_deg: 81.99270180157707
    mean_lift_N: 0.03315852658933777
    mean_lift_gf: 3.3812287161607446
    mean_drag_N: 0.019080795460498932
    lift_to_drag: 1.7377958197802894
    lift_coefficient: 1.3594061154459538
    aero_power_W: 0.10578693330655135
    damping_power_W: 0.0013525008354928992
    input_power_W: 0.10713455960184885
    rotation_amplitude_deg: 67.67325459172507
    alpha_midstroke_deg: 24.772161264380703
    flip_phase_deg: -15.803625571627993
    flip_duration: 0.13875
    floquet_multipliers:
    - [0.20553077818576265, 0.22687701120863088]
    - [0.20553077818576265, -0.22687701120863088]
    - [0.00032804965597875896, 0.0]
    - [1.5391307410238693e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.5499232120013056e-05}
  stable: true
  collocation_multipliers:
  - [0.20553077818576265, 0.22687701120863088]
  - [0.20553077818576265, -0.22687701120863088]
  - [0.00032804965597875896, 0.0]
  - [1.5391307410238693e-08, 0.0]
  arclength: 9.382179838711288
  newton_iterations: 4
- parameter: 8.300097477667638
  frequency_hz: 8.30009747767
  initial_state: [1.06905195158563, -1.131851328777476, 48.16816859895434, 2.141900540352177]
  metrics:
    stroke_amplitude_deg: 82.04277213537222
    mean_lift_N: 0.03321934831608385
    mean_lift_gf: 3.387430806247174
    mean_drag_N: 0.01910694287023396
    lift_to_drag: 1.7386009128564002
    lift_coefficient: 1.359116363495847
    aero_power_W: 0.1060476896620699
    damping_power_W: 0.0013539664713458459
    input_power_W: 0.10740650838184126
    rotation_amplitude_deg: 67.67203666387928
    alpha_midstroke_deg: 24.775309839318137
    flip_phase_deg: -15.809237824399437
    flip_duration: 0.13875
    floquet_multipliers:
    - [0.00533390129656933, 0.17365939264832006]
    - [0.00533390129656933, -0.17365939264832006]
    - [0.0006454198108944755, 0.0]
    - [2.447704059372064e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.517648416862344e-05}
  stable: true
  collocation_multipliers:
  - [0.00533390129656933, 0.17365939264832006]
  - [0.00533390129656933, -0.17365939264832006]
  - [0.0006454198108944755, 0.0]
  - [2.447704059372064e-08, 0.0]
  arclength: 9.39925209043533
  newton_iterations: 5
- parameter: 8.303588056767474
  frequency_hz: 8.30358805677
  initial_state: [1.0684296518318244, -1.1318487368387824, 48.279754419901785, 2.0349163789741054]
  metrics:
    stroke_amplitude_deg: 82.09205115295862
    mean_lift_N: 0.03328444992537134
    mean_lift_gf: 3.3940693228953154
    mean_drag_N: 0.019141667575076213
    lift_to_drag: 1.7388479762708877
    lift_coefficient: 1.3590021688378089
    aero_power_W: 0.10636111193545
    damping_power_W: 0.0013562331806504786
    input_power_W: 0.10771749917919993
    rotation_amplitude_deg: 67.67430373217006
    alpha_midstroke_deg: 24.743827106007842
    flip_phase_deg: -15.813310567198462
    flip_duration: 0.13875
    floquet_multipliers:
    - [0.34718959322642123, 0.13105803201996824]
    - [0.34718959322642123, -0.13105803201996824]
    - [0.006294235779875091, 0.0]
    - [5.413143678486583e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4302513576617529e-06}
  stable: true
  collocation_multipliers:
  - [0.34718959322642123, 0.13105803201996824]
  - [0.34718959322642123, -0.13105803201996824]
  - [0.006294235779875091, 0.0]
  - [5.413143678486583e-10, 0.0]
  arclength: 9.421446017676583
  newton_iterations: 5
- parameter: 8.30414723150514
  frequency_hz: 8.30414723151
  initial_state: [1.0680926000959279, -1.1318895197278813, 48.30881192362133, 2.131341507763623]
  metrics:
    stroke_amplitude_deg: 82.09917341225362
    mean_lift_N: 0.033297070867801475
    mean_lift_gf: 3.395356300857222
    mean_drag_N: 0.019153875762366213
    lift_to_drag: 1.7383986030244594
    lift_coefficient: 1.3590985567734
    aero_power_W: 0.10645503166518269
    damping_power_W: 0.0013574751747349662
    input_power_W: 0.10779741498770722
    rotation_amplitude_deg: 67.68199338928558
    alpha_midstroke_deg: 24.783612975977444
    flip_phase_deg: -15.816056341405522
    flip_duration: 0.1385
    floquet_multipliers:
    - [0.29596160717469167, 0.18037587756413856]
    - [0.29596160717469167, -0.18037587756413856]
    - [0.00676659458388047, 0.0]
    - [5.967168453207072e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014000198624580839}
  stable: true
  collocation_multipliers:
  - [0.29596160717469167, 0.18037587756413856]
  - [0.29596160717469167, -0.18037587756413856]
  - [0.00676659458388047, 0.0]
  - [5.967168453207072e-10, 0.0]
  arclength: 9.435872070383398
  newton_iterations: 3
- parameter: 8.311491875160911
  frequency_hz: 8.31149187516
  initial_state: [1.0674879245476612, -1.131798417509552, 48.503292442050636, 1.5875506964760322]
  metrics:
    stroke_amplitude_deg: 82.1966431755989
    mean_lift_N: 0.033425152355729834
    mean_lift_gf: 3.40841697783951
    mean_drag_N: 0.019206767655555144
    lift_to_drag: 1.7402799344043882
    lift_coefficient: 1.3586882942636214
    aero_power_W: 0.10696298482461677
    damping_power_W: 0.00135892761663643
    input_power_W: 0.10833679141821675
    rotation_amplitude_deg: 67.68307750162342
    alpha_midstroke_deg: 24.757927558470627
    flip_phase_deg: -15.804804263270373
    flip_duration: 0.1385
    floquet_multipliers:
    - [0.1830328844729759, 0.2547954729952785]
    - [0.1830328844729759, -0.2547954729952785]
    - [0.018495177842828697, 0.0]
    - [2.584794689648568e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013734001873945062}
  stable: true
  collocation_multipliers:
  - [0.1830328844729759, 0.2547954729952785]
  - [0.1830328844729759, -0.2547954729952785]
  - [0.018495177842828697, 0.0]
  - [2.584794689648568e-10, 0.0]
  arclength: 9.454625938902259
  newton_iterations: 8
- parameter: 8.311923766472859
  frequency_hz: 8.31192376647
  initial_state: [1.0672435795734572, -1.1318249369415991, 48.52433531462884, 1.6866396238265133]
  metrics:
    stroke_amplitude_deg: 82.20264076571856
    mean_lift_N: 0.03343461964613195
    mean_lift_gf: 3.4093823727911112
    mean_drag_N: 0.0192149143756325
    lift_to_drag: 1.740034797580584
    lift_coefficient: 1.3587336037438105
    aero_power_W: 0.10703212473793491
    damping_power_W: 0.0013598790450515524
    input_power_W: 0.1083972753006324
    rotation_amplitude_deg: 67.68473753935979
    alpha_midstroke_deg: 24.72065744282759
    flip_phase_deg: -15.809466786278787
    flip_duration: 0.13875
    floquet_multipliers:
    - [0.7302001942404265, 0.0]
    - [0.2217610112858833, 0.0]
    - [0.04621506299987315, 0.0]
    - [6.243485673822858e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.863145896710782e-05}
  stable: true
  collocation_multipliers:
  - [0.7302001942404265, 0.0]
  - [0.2217610112858833, 0.0]
  - [0.04621506299987315, 0.0]
  - [6.243485673822858e-11, 0.0]
  arclength: 9.465878260013575
  newton_iterations: 4
- parameter: 8.312422151980721
  frequency_hz: 8.31242215198
  initial_state: [1.0669520356058206, -1.1318723196740599, 48.548001521205116, 1.8643437053075982]
  metrics:
    stroke_amplitude_deg: 82.20955113861282
    mean_lift_N: 0.03344502437142634
    mean_lift_gf: 3.410443359498538
    mean_drag_N: 0.019224027793420626
    lift_to_drag: 1.7397511453282861
    lift_coefficient: 1.3587650011836145
    aero_power_W: 0.10711307271680018
    damping_power_W: 0.0013610551554724126
    input_power_W: 0.10846816708325314
    rotation_amplitude_deg: 67.68465707419332
    alpha_midstroke_deg: 24.75875756531537
    flip_phase_deg: -15.817569209699977
    flip_duration: 0.1385
    floquet_multipliers:
    - [0.2198718769842941, 0.23004149555923523]
    - [0.2198718769842941, -0.23004149555923523]
    - [0.03214450375504146, 0.0]
    - [1.3828398888425113e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.4954270729689605e-05}
  stable: true
  collocation_multipliers:
  - [0.2198718769842941, 0.23004149555923523]
  - [0.2198718769842941, -0.23004149555923523]
  - [0.03214450375504146, 0.0]
  - [1.3828398888425113e-10, 0.0]
  arclength: 9.480506277458286
  newton_iterations: 4
- parameter: 8.317584208939817
  frequency_hz: 8.31758420894
  initial_state: [1.0663494105778297, -1.1318394812994588, 48.69041947317583, 1.5418476146310878]
  metrics:
    stroke_amplitude_deg: 82.27299535100224
    mean_lift_N: 0.03353583981855856
    mean_lift_gf: 3.4197039578814947
    mean_drag_N: 0.019265893151360687
    lift_to_drag: 1.740684408196774
    lift_coefficient: 1.3586660595383855
    aero_power_W: 0.10748620939207351
    damping_power_W: 0.00136198766826523
    input_power_W: 0.10885730978611766
    rotation_amplitude_deg: 67.68633315066128
    alpha_midstroke_deg: 24.757180950786942
    flip_phase_deg: -15.802166798887539
    flip_duration: 0.13875
    floquet_multipliers:
    - [0.017224868681784744, 0.13295325992655166]
    - [0.017224868681784744, -0.13295325992655166]
    - [0.0029113536304281548, 0.0]
    - [8.702637417469883e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.371257563519785e-05}
  stable: true
  collocation_multipliers:
  - [0.017224868681784744, 0.13295325992655166]
  - [0.017224868681784744, -0.13295325992655166]
  - [0.0029113536304281548, 0.0]
  - [8.702637417469883e-09, 0.0]
  arclength: 9.49952270013641
  newton_iterations: 5
- parameter: 8.320596817858789
  frequency_hz: 8.32059681786
  initial_state: [1.0654261342702838, -1.1319060770028682, 48.80126163109103, 1.7302298958353703]
  metrics:
    stroke_amplitude_deg: 82.31300008345657
    mean_lift_N: 0.033594651733959084
    mean_lift_gf: 3.4257011042465146
    mean_drag_N: 0.01930484714374649
    lift_to_drag: 1.7402184790073076
    lift_coefficient: 1.358741674405679
    aero_power_W: 0.10782094479181198
    damping_power_W: 0.0013652676074607964
    input_power_W: 0.10917013431628694
    rotation_amplitude_deg: 67.69497721497169
    alpha_midstroke_deg: 24.774472234835528
    flip_phase_deg: -15.811506264405754
    flip_duration: 0.13875
    floquet_multipliers:
    - [0.636747682801073, 0.0]
    - [0.2696522318823316, 0.0]
    - [0.04825213602856441, 0.0]
    - [5.513413586340953e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001472754713230541}
  stable: true
  collocation_multipliers:
  - [0.636747682801073, 0.0]
  - [0.2696522318823316, 0.0]
  - [0.04825213602856441, 0.0]
  - [5.513413586340953e-11, 0.0]
  arclength: 9.524244049617971
  newton_iterations: 6
- parameter: 8.32586758702303
  frequency_hz: 8.32586758702
  initial_state: [1.0647990869320554, -1.1318799948955713, 48.942545653171706, 1.3836776027943791]
  metrics:
    stroke_amplitude_deg: 82.37114984042856
    mean_lift_N: 0.03368587253153285
    mean_lift_gf: 3.4350030368711897
    mean_drag_N: 0.019347113819944986
    lift_to_drag: 1.7411316667195085
    lift_coefficient: 1.3587861635932945
    aero_power_W: 0.10818354108936207
    damping_power_W: 0.0013655221613130585
    input_power_W: 0.10954964037118906
    rotation_amplitude_deg: 67.69531215200097
    alpha_midstroke_deg: 24.767313967784467
    flip_phase_deg: -15.786554898673051
    flip_duration: 0.13875
    floquet_multipliers:
    - [0.16949448342229922, 0.0]
    - [0.04068171370421843, 0.0978611010381732]
    - [0.04068171370421843, -0.0978611010381732]
    - [2.0920014999559897e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.268118744835365e-06}
  stable: true
  collocation_multipliers:
  - [0.16949448342229922, 0.0]
  - [0.04068171370421843, 0.0978611010381732]
  - [0.04068171370421843, -0.0978611010381732]
  - [2.0920014999559897e-10, 0.0]
  arclength: 9.536604724358751
  newton_iterations: 7
- parameter: 8.32800058339601
  frequency_hz: 8.3280005834
  initial_state: [1.0645948351772385, -1.131871828507739, 48.996454461221575, 1.1990237974750997]
  metrics:
    stroke_amplitude_deg: 82.39246020761034
    mean_lift_N: 0.03372182314244558
    mean_lift_gf: 3.438668978952607
    mean_drag_N: 0.0193626803030731
    lift_to_drag: 1.741588592829966
    lift_coefficient: 1.358836430520494
    aero_power_W: 0.10831464968093658
    damping_power_W: 0.0013651781058896069
    input_power_W: 0.10969092823949869
    rotation_amplitude_deg: 67.69485711422142
    alpha_midstroke_deg: 24.755388626128138
    flip_phase_deg: -15.773018290051587
    flip_duration: 0.139
    floquet_multipliers:
    - [0.02309636148952706, 0.1200331928141339]
    - [0.02309636148952706, -0.1200331928141339]
    - [0.008495697137854023, 0.0]
    - [3.4322141759147436e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010119754523605056}
  stable: true
  collocation_multipliers:
  - [0.02309636148952706, 0.1200331928141339]
  - [0.02309636148952706, -0.1200331928141339]
  - [0.008495697137854023, 0.0]
  - [3.4322141759147436e-09, 0.0]
  arclength: 9.54402112920322
  newton_iterations: 4
- parameter: 8.32974783331228
  frequency_hz: 8.32974783331
  initial_state: [1.0642525897939865, -1.1318803385735863, 49.05033950801833, 1.1374368454462662]
  metrics:
    stroke_amplitude_deg: 82.41185374583482
    mean_lift_N: 0.0337533893295226
    mean_lift_gf: 3.44188783422704
    mean_drag_N: 0.01938025470038862
    lift_to_drag: 1.7416380667507823
    lift_coefficient: 1.3588980809323918
    aero_power_W: 0.10846024057495621
    damping_power_W: 0.0013657506607360381
    input_power_W: 0.10983592084560881
    rotation_amplitude_deg: 67.69352561674383
    alpha_midstroke_deg: 24.770154765007938
    flip_phase_deg: -15.767454726732263
    flip_duration: 0.13925
    floquet_multipliers:
    - [0.21614082495632528, 0.26993437309747514]
    - [0.21614082495632528, -0.26993437309747514]
    - [0.03030532527042182, 0.0]
    - [1.2339139526779875e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.040403030372115e-05}
  stable: true
  collocation_multipliers:
  - [0.21614082495632528, 0.26993437309747514]
  - [0.21614082495632528, -0.26993437309747514]
  - [0.03030532527042182, 0.0]
  - [1.2339139526779875e-10, 0.0]
  arclength: 9.553662455501028
  newton_iterations: 4
- parameter: 8.330706525294186
  frequency_hz: 8.33070652529
  initial_state: [1.0639356257250194, -1.1318930185945049, 49.0874514916625, 1.1699235022058534]
  metrics:
    stroke_amplitude_deg: 82.42428172596689
    mean_lift_N: 0.0337725422093413
    mean_lift_gf: 3.443840884434674
    mean_drag_N: 0.01939373108626091
    lift_to_drag: 1.7414154119764382
    lift_coefficient: 1.3589463485922133
    aero_power_W: 0.10857052396903064
    damping_power_W: 0.001366763272004419
    input_power_W: 0.10993822203427665
    rotation_amplitude_deg: 67.69626910100712
    alpha_midstroke_deg: 24.725654445128352
    flip_phase_deg: -15.768119161330587
    flip_duration: 0.13925
    floquet_multipliers:
    - [0.1569766693744856, 0.2715624140615608]
    - [0.1569766693744856, -0.2715624140615608]
    - [0.02870643301567205, 0.0]
    - [1.5128322409730246e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.502895756373084e-06}
  stable: true
  collocation_multipliers:
  - [0.1569766693744856, 0.2715624140615608]
  - [0.1569766693744856, -0.2715624140615608]
  - [0.02870643301567205, 0.0]
  - [1.5128322409730246e-10, 0.0]
  arclength: 9.566196179688179
  newton_iterations: 3
- parameter: 8.332804745119816
  frequency_hz: 8.33280474512
  initial_state: [1.063472229255667, -1.1319067866898598, 49.15488520382312, 1.1250485800801198]
  metrics:
    stroke_amplitude_deg: 82.44814443801475
    mean_lift_N: 0.03381121679242218
    mean_lift_gf: 3.4477845943744483
    mean_drag_N: 0.01941603431092412
    lift_to_drag: 1.7414069346487941
    lift_coefficient: 1.3590304533867137
    aero_power_W: 0.10875847011275669
    damping_power_W: 0.0013678142972257023
    input_power_W: 0.11012086481777988
    rotation_amplitude_deg: 67.70083725579036
    alpha_midstroke_deg: 24.74996684423854
    flip_phase_deg: -15.763352660577477
    flip_duration: 0.1395
    floquet_multipliers:
    - [0.024973063703040248, 0.17787235904447182]
    - [0.024973063703040248, -0.17787235904447182]
    - [0.0035032545320642003, 0.0]
    - [3.810527246079468e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.9214944066002544e-05}
  stable: true
  collocation_multipliers:
  - [0.024973063703040248, 0.17787235904447182]
  - [0.024973063703040248, -0.17787235904447182]
  - [0.0035032545320642003, 0.0]
  - [3.810527246079468e-09, 0.0]
  arclength: 9.582490021131475
  newton_iterations: 4
- parameter: 8.337962786368633
  frequency_hz: 8.33796278637
  initial_state: [1.0628826080793166, -1.1319233537490223, 49.289281272106344, 0.7554348293572686]
  metrics:
    stroke_amplitude_deg: 82.50075524033126
    mean_lift_N: 0.03389760425701128
    mean_lift_gf: 3.456593664198404
    mean_drag_N: 0.019454645967489286
    lift_to_drag: 1.7423912166614421
    lift_coefficient: 1.3590825077443836
    aero_power_W: 0.10909401301463603
    damping_power_W: 0.0013675628401942023
    input_power_W: 0.11047785493840542
    rotation_amplitude_deg: 67.69736048969327
    alpha_midstroke_deg: 24.73690573063056
    flip_phase_deg: -15.743253423544138
    flip_duration: 0.1395
    floquet_multipliers:
    - [0.05264679662048863, 0.23344825247450246]
    - [0.05264679662048863, -0.23344825247450246]
    - [0.015404309892799886, 0.0]
    - [4.849821694723568e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00014735155370517312}
  stable: true
  collocation_multipliers:
  - [0.05264679662048863, 0.23344825247450246]
  - [0.05264679662048863, -0.23344825247450246]
  - [0.015404309892799886, 0.0]
  - [4.849821694723568e-10, 0.0]
  arclength: 9.603672015007762
  newton_iterations: 4
- parameter: 8.33878147141214
  frequency_hz: 8.33878147141
  initial_state: [1.062279661028707, -1.1319519775439035, 49.33554350968113, 1.13326982680422]
  metrics:
    stroke_amplitude_deg: 82.51732594416512
    mean_lift_N: 0.033917948723051775
    mean_lift_gf: 3.458668222384991
    mean_drag_N: 0.01947327341741227
    lift_to_drag: 1.741769244236237
    lift_coefficient: 1.359085169415329
    aero_power_W: 0.10926358804362878
    damping_power_W: 0.0013704859117182923
    input_power_W: 0.11062399307869245
    rotation_amplitude_deg: 67.70122196601689
    alpha_midstroke_deg: 24.75835867834141
    flip_phase_deg: -15.761109761630134
    flip_duration: 0.1395
    floquet_multipliers:
    - [0.41867021082981515, 0.057514917464662814]
    - [0.41867021082981515, -0.057514917464662814]
    - [0.04883369069046153, 0.0]
    - [4.794154549218435e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.112739808128218e-05}
  stable: true
  collocation_multipliers:
  - [0.41867021082981515, 0.057514917464662814]
  - [0.41867021082981515, -0.057514917464662814]
  - [0.04883369069046153, 0.0]
  - [4.794154549218435e-11, 0.0]
  arclength: 9.631208607046933
  newton_iterations: 5
- parameter: 8.34381304136433
  frequency_hz: 8.34381304136
  initial_state: [1.06157963893657, -1.131968830423087, 49.474057727792456, 0.8217567656617273]
  metrics:
    stroke_amplitude_deg: 82.57076748592704
    mean_lift_N: 0.03400387244421369
    mean_lift_gf: 3.4674300035398113
    mean_drag_N: 0.019514622342457273
    lift_to_drag: 1.7424817066652973
    lift_coefficient: 1.3591243025157302
    aero_power_W: 0.10962274055031543
    damping_power_W: 0.0013710589316295633
    input_power_W: 0.11099505876659402
    rotation_amplitude_deg: 67.70655285325458
    alpha_midstroke_deg: 24.759246934378424
    flip_phase_deg: -15.747108114843966
    flip_duration: 0.13975
    floquet_multipliers:
    - [0.15883120562845957, 0.0]
    - [0.028145306005460856, 0.08648402728651232]
    - [0.028145306005460856, -0.08648402728651232]
    - [3.1798687856367755e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1345411795982958e-05}
  stable: true
  collocation_multipliers:
  - [0.15883120562845957, 0.0]
  - [0.028145306005460856, 0.08648402728651232]
  - [0.028145306005460856, -0.08648402728651232]
  - [3.1798687856367755e-10, 0.0]
  arclength: 9.649107391872395
  newton_iterations: 8
- parameter: 8.346328022315351
  frequency_hz: 8.34632802232
  initial_state: [1.061348017615475, -1.131985363246403, 49.53813953597421, 0.5723476703614496]
  metrics:
    stroke_amplitude_deg: 82.59697442083
    mean_lift_N: 0.03404524376577377
    mean_lift_gf: 3.4716487042745245
    mean_drag_N: 0.019531290638718148
    lift_to_drag: 1.743112853908572
    lift_coefficient: 1.3590950878536747
    aero_power_W: 0.10977800118848477
    damping_power_W: 0.0013708432788324856
    input_power_W: 0.11116412208540091
    rotation_amplitude_deg: 67.70326347421225
    alpha_midstroke_deg: 24.745905857588447
    flip_phase_deg: -15.740983905420773
    flip_duration: 0.14
    floquet_multipliers:
    - [0.07189155611041323, 0.23718181623055148]
    - [0.07189155611041323, -0.23718181623055148]
    - [0.00778415966133516, 0.0]
    - [8.804898946768491e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013743299364088585}
  stable: true
  collocation_multipliers:
  - [0.07189155611041323, 0.23718181623055148]
  - [0.07189155611041323, -0.23718181623055148]
  - [0.00778415966133516, 0.0]
  - [8.804898946768491e-10, 0.0]
  arclength: 9.659846662767672
  newton_iterations: 5
- parameter: 8.347170303032673
  frequency_hz: 8.34717030303
  initial_state: [1.061019417512825, -1.13198993014518, 49.571527065956644, 0.7262244654147804]
  metrics:
    stroke_amplitude_deg: 82.6094129916084
    mean_lift_N: 0.034062707323329784
    mean_lift_gf: 3.473429491552139
    mean_drag_N: 0.019543561400413363
    lift_to_drag: 1.7429119813653478
    lift_coefficient: 1.3591084520188228
    aero_power_W: 0.10988657091031684
    damping_power_W: 0.0013721289491941333
    input_power_W: 0.11126398780135484
    rotation_amplitude_deg: 67.70776223024022
    alpha_midstroke_deg: 24.71148308337641
    flip_phase_deg: -15.74608116581748
    flip_duration: 0.13975
    floquet_multipliers:
    - [0.31291420155982647, 0.20097983947966874]
    - [0.31291420155982647, -0.20097983947966874]
    - [0.01767366090620269, 0.0]
    - [1.725387963790645e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.7526085918359015e-05}
  stable: true
  collocation_multipliers:
  - [0.31291420155982647, 0.20097983947966874]
  - [0.31291420155982647, -0.20097983947966874]
  - [0.01767366090620269, 0.0]
  - [1.725387963790645e-10, 0.0]
  arclength: 9.673807714931533
  newton_iterations: 5
- parameter: 8.348229629011353
  frequency_hz: 8.34822962901
  initial_state: [1.0605933169035484, -1.1320030639245537, 49.61392180730272, 0.8583450844743427]
  metrics:
    stroke_amplitude_deg: 82.62357770881832
    mean_lift_N: 0.03408417638224623
    mean_lift_gf: 3.475618726297587
    mean_drag_N: 0.019559068697432142
    lift_to_drag: 1.7426277758675213
    lift_coefficient: 1.3591538175750426
    aero_power_W: 0.11002104242379096
    damping_power_W: 0.0013736346377822707
    input_power_W: 0.11138654017402183
    rotation_amplitude_deg: 67.70983597564634
    alpha_midstroke_deg: 24.75806186266541
    flip_phase_deg: -15.750642365071146
    flip_duration: 0.13975
    floquet_multipliers:
    - [0.17745235131913245, 0.253841047079896]
    - [0.17745235131913245, -0.253841047079896]
    - [0.012033888278818086, 0.0]
    - [3.580440894681546e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.305090488211138e-05}
  stable: true
  collocation_multipliers:
  - [0.17745235131913245, 0.253841047079896]
  - [0.17745235131913245, -0.253841047079896]
  - [0.012033888278818086, 0.0]
  - [3.580440894681546e-10, 0.0]
  arclength: 9.691957082744551
  newton_iterations: 4
- parameter: 8.353703990176703
  frequency_hz: 8.35370399018
  initial_state: [1.0599128339904114, -1.1320388693850556, 49.76153431814076, 0.49788749225222806]
  metrics:
    stroke_amplitude_deg: 82.684830520215
    mean_lift_N: 0.034176380289467886
    mean_lift_gf: 3.4850209082069705
    mean_drag_N: 0.019599517702931016
    lift_to_drag: 1.7437357800063096
    lift_coefficient: 1.3590292037460932
    aero_power_W: 0.11040091239456717
    damping_power_W: 0.001374296622226993
    input_power_W: 0.11178809040489708
    rotation_amplitude_deg: 67.70921838572741
    alpha_midstroke_deg: 24.758364273984462
    flip_phase_deg: -15.747831006995222
    flip_duration: 0.14
    floquet_multipliers:
    - [0.07199933362183622, 0.212730278078774]
    - [0.07199933362183622, -0.212730278078774]
    - [0.0003375059952909179, 0.0]
    - [2.3732598266225826e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011523041547858115}
  stable: true
  collocation_multipliers:
  - [0.07199933362183622, 0.212730278078774]
  - [0.07199933362183622, -0.212730278078774]
  - [0.0003375059952909179, 0.0]
  - [2.3732598266225826e-08, 0.0]
  arclength: 9.715551260901474
  newton_iterations: 6
- parameter: 8.355691450244949
  frequency_hz: 8.35569145024
  initial_state: [1.0592876008886656, -1.1320567961182757, 49.837231852459425, 0.5076875928895195]
  metrics:
    stroke_amplitude_deg: 82.71059373133363
    mean_lift_N: 0.034215811493833875
    mean_lift_gf: 3.489041772045895
    mean_drag_N: 0.0196263945377932
    lift_to_drag: 1.7433569588110966
    lift_coefficient: 1.3591029341324
    aero_power_W: 0.1106241728709652
    damping_power_W: 0.00137632992928702
    input_power_W: 0.11199620335871005
    rotation_amplitude_deg: 67.71554822099993
    alpha_midstroke_deg: 24.730360901425072
    flip_phase_deg: -15.750611877148547
    flip_duration: 0.14
    floquet_multipliers:
    - [0.23923037710668718, 0.22639762767798796]
    - [0.23923037710668718, -0.22639762767798796]
    - [0.0036093948676035065, 0.0]
    - [1.042728392973373e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.838917225073072e-05}
  stable: true
  collocation_multipliers:
  - [0.23923037710668718, 0.22639762767798796]
  - [0.23923037710668718, -0.22639762767798796]
  - [0.0036093948676035065, 0.0]
  - [1.042728392973373e-09, 0.0]
  arclength: 9.739145439058397
  newton_iterations: 5
- parameter: 8.361565756560394
  frequency_hz: 8.36156575656
  initial_state: [1.0584927857464772, -1.1321023411269378, 49.99702281924805, 0.295209280723597]
  metrics:
    stroke_amplitude_deg: 82.78018252936701
    mean_lift_N: 0.03431550328902257
    mean_lift_gf: 3.4992075060313734
    mean_drag_N: 0.019669801313850783
    lift_to_drag: 1.7445780331730547
    lift_coefficient: 1.3588607852839338
    aero_power_W: 0.11105450177501218
    damping_power_W: 0.0013779758218707726
    input_power_W: 0.1124448565302103
    rotation_amplitude_deg: 67.71889318416014
    alpha_midstroke_deg: 24.75504539295926
    flip_phase_deg: -15.75902190683906
    flip_duration: 0.14025
    floquet_multipliers:
    - [0.26089989654068846, 0.2135555549699156]
    - [0.26089989654068846, -0.2135555549699156]
    - [0.0007197578230178419, 0.0]
    - [4.907214488608874e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011008892455676014}
  stable: true
  collocation_multipliers:
  - [0.26089989654068846, 0.2135555549699156]
  - [0.26089989654068846, -0.2135555549699156]
  - [0.0007197578230178419, 0.0]
  - [4.907214488608874e-09, 0.0]
  arclength: 9.769817870662397
  newton_iterations: 7
- parameter: 8.3624562568286
  frequency_hz: 8.36245625683
  initial_state: [1.058045482086912, -1.1321015458834076, 50.03550877324253, 0.47833617913963533]
  metrics:
    stroke_amplitude_deg: 82.79160608928815
    mean_lift_N: 0.03433455074082274
    mean_lift_gf: 3.5011498055730286
    mean_drag_N: 0.01968489178386827
    lift_to_drag: 1.7442082546249933
    lift_coefficient: 1.358950403602545
    aero_power_W: 0.11118038451559956
    damping_power_W: 0.0013794377745022437
    input_power_W: 0.11255784915944281
    rotation_amplitude_deg: 67.71872576056909
    alpha_midstroke_deg: 24.738972310707986
    flip_phase_deg: -15.76192175691353
    flip_duration: 0.14
    floquet_multipliers:
    - [0.17136485919449557, 0.23383165905247483]
    - [0.17136485919449557, -0.23383165905247483]
    - [0.0005666722257518761, 0.0]
    - [8.461527393066238e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.752992504500716e-05}
  stable: true
  collocation_multipliers:
  - [0.17136485919449557, 0.23383165905247483]
  - [0.17136485919449557, -0.23383165905247483]
  - [0.0005666722257518761, 0.0]
  - [8.461527393066238e-09, 0.0]
  arclength: 9.788221329624797
  newton_iterations: 4
- parameter: 8.36613152079184
  frequency_hz: 8.36613152079
  initial_state: [1.0574650560106382, -1.13213558204824, 50.1434785479806, 0.28833265282795384]
  metrics:
    stroke_amplitude_deg: 82.83707501350654
    mean_lift_N: 0.034398633893546596
    mean_lift_gf: 3.507684468554154
    mean_drag_N: 0.019715799263039624
    lift_to_drag: 1.7447242911441212
    lift_coefficient: 1.358797941126481
    aero_power_W: 0.11147390427558448
    damping_power_W: 0.001380919447521626
    input_power_W: 0.11285705074413271
    rotation_amplitude_deg: 67.72377466819873
    alpha_midstroke_deg: 24.75318604246183
    flip_phase_deg: -15.768571388791472
    flip_duration: 0.14025
    floquet_multipliers:
    - [-0.01624766584489421, 0.14424767061961738]
    - [-0.01624766584489421, -0.14424767061961738]
    - [4.9311692093166864e-05, 0.0]
    - [3.7340046604976424e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9733113810077657e-05}
  stable: true
  collocation_multipliers:
  - [-0.01624766584489421, 0.14424767061961738]
  - [-0.01624766584489421, -0.14424767061961738]
  - [4.9311692093166864e-05, 0.0]
  - [3.7340046604976424e-07, 0.0]
  arclength: 9.812145826275918
  newton_iterations: 5
- parameter: 8.370989994096139
  frequency_hz: 8.3709899941
  initial_state: [1.056146563548625, -1.132160258977367, 50.30684659577272, 0.4945754773679352]
  metrics:
    stroke_amplitude_deg: 82.89759609751346
    mean_lift_N: 0.03448981314773203
    mean_lift_gf: 3.516982164932166
    mean_drag_N: 0.019770032149000666
    lift_to_drag: 1.744550180181443
    lift_coefficient: 1.3588323990723497
    aero_power_W: 0.11195986339067424
    damping_power_W: 0.001384920780229549
    input_power_W: 0.11332408291085597
    rotation_amplitude_deg: 67.73089019112471
    alpha_midstroke_deg: 24.718976261677653
    flip_phase_deg: -15.779667006949568
    flip_duration: 0.14
    floquet_multipliers:
    - [0.059004874334046185, 0.2073244904702395]
    - [0.059004874334046185, -0.2073244904702395]
    - [2.5460340304641163e-06, 1.4139067554044144e-06]
    - [2.5460340304641163e-06, -1.4139067554044144e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018267308692100574}
  stable: true
  collocation_multipliers:
  - [0.059004874334046185, 0.2073244904702395]
  - [0.059004874334046185, -0.2073244904702395]
  - [2.5460340304641163e-06, 1.4139067554044144e-06]
  - [2.5460340304641163e-06, -1.4139067554044144e-06]
  arclength: 9.843247671922375
  newton_iterations: 6
- parameter: 8.376452902784225
  frequency_hz: 8.37645290278
  initial_state: [1.0556777572504217, -1.132234319525216, 50.45138278303839, -0.05658595973517199]
  metrics:
    stroke_amplitude_deg: 82.96725003466646
    mean_lift_N: 0.0345808933561718
    mean_lift_gf: 3.526269761454911
    mean_drag_N: 0.019803952287884462
    lift_to_drag: 1.7461612133517148
    lift_coefficient: 1.3583606328692428
    aero_power_W: 0.11232694057833323
    damping_power_W: 0.0013859042367280628
    input_power_W: 0.11372346961509182
    rotation_amplitude_deg: 67.73033490963059
    alpha_midstroke_deg: 24.76002154741676
    flip_phase_deg: -15.795795361874248
    flip_duration: 0.14
    floquet_multipliers:
    - [0.14196569536776876, 0.2255429445035589]
    - [0.14196569536776876, -0.2255429445035589]
    - [0.00011609972766022837, 0.0]
    - [4.7321798319094166e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.34266257131234e-05}
  stable: true
  collocation_multipliers:
  - [0.14196569536776876, 0.2255429445035589]
  - [0.14196569536776876, -0.2255429445035589]
  - [0.00011609972766022837, 0.0]
  - [4.7321798319094166e-08, 0.0]
  arclength: 9.874349517568833
  newton_iterations: 5
- parameter: 8.381401464890628
  frequency_hz: 8.38140146489
  initial_state: [1.0547225262718067, -1.1322608580308977, 50.59910497239054, -0.04136150789853159]
  metrics:
    stroke_amplitude_deg: 83.02909589033398
    mean_lift_N: 0.03466855379916531
    mean_lift_gf: 3.5352086389506416
    mean_drag_N: 0.019847373544078447
    lift_to_drag: 1.746757762288846
    lift_coefficient: 1.3581708075260053
    aero_power_W: 0.11274925470908564
    damping_power_W: 0.001388622006204569
    input_power_W: 0.11414796995512713
    rotation_amplitude_deg: 67.73581569351754
    alpha_midstroke_deg: 24.750510207114726
    flip_phase_deg: -15.809510810395732
    flip_duration: 0.14
    floquet_multipliers:
    - [0.02695045819444671, 0.20670923351276937]
    - [0.02695045819444671, -0.20670923351276937]
    - [0.00023780496391751277, 0.0]
    - [3.6124167772398264e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.842242083574857e-05}
  stable: true
  collocation_multipliers:
  - [0.02695045819444671, 0.20670923351276937]
  - [0.02695045819444671, -0.20670923351276937]
  - [0.00023780496391751277, 0.0]
  - [3.6124167772398264e-08, 0.0]
  arclength: 9.914781916909226
  newton_iterations: 6
- parameter: 8.385451749476125
  frequency_hz: 8.38545174948
  initial_state: [1.0534830116773828, -1.1322677451633514, 50.74211473750015, 0.1829881905440222]
  metrics:
    stroke_amplitude_deg: 83.08020236098774
    mean_lift_N: 0.034746538569774235
    mean_lift_gf: 3.5431608724461703
    mean_drag_N: 0.019896619307355846
    lift_to_drag: 1.7463538922377795
    lift_coefficient: 1.3582386921447167
    aero_power_W: 0.1131832198174688
    damping_power_W: 0.0013925437634381159
    input_power_W: 0.11455810917830683
    rotation_amplitude_deg: 67.74753000748828
    alpha_midstroke_deg: 24.711506029055542
    flip_phase_deg: -15.819289296106419
    flip_duration: 0.14025
    floquet_multipliers:
    - [0.05100670747748316, 0.21109856302470098]
    - [0.05100670747748316, -0.21109856302470098]
    - [0.0003965234963315653, 0.0]
    - [1.884113558614327e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015410871152392178}
  stable: true
  collocation_multipliers:
  - [0.05100670747748316, 0.21109856302470098]
  - [0.05100670747748316, -0.21109856302470098]
  - [0.0003965234963315653, 0.0]
  - [1.884113558614327e-08, 0.0]
  arclength: 9.955214316249618
  newton_iterations: 6
- parameter: 8.39084287815899
  frequency_hz: 8.39084287816
  initial_state: [1.052615109649142, -1.132307779170253, 50.895840316117216, 0.06457816093788399]
  metrics:
    stroke_amplitude_deg: 83.14821111203887
    mean_lift_N: 0.0348399839700167
    mean_lift_gf: 3.552689651411715
    mean_drag_N: 0.0199383287024386
    lift_to_drag: 1.7473873808568279
    lift_coefficient: 1.3579179209747956
    aero_power_W: 0.11361034251455321
    damping_power_W: 0.0013948522336688384
    input_power_W: 0.11499993647245255
    rotation_amplitude_deg: 67.74662343972288
    alpha_midstroke_deg: 24.752006376219143
    flip_phase_deg: -15.836750963251474
    flip_duration: 0.14
    floquet_multipliers:
    - [0.17345299520460195, 0.21805086237179822]
    - [0.17345299520460195, -0.21805086237179822]
    - [0.003389170454645676, 0.0]
    - [1.41394322814178e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.572416238473582e-05}
  stable: true
  collocation_multipliers:
  - [0.17345299520460195, 0.21805086237179822]
  - [0.17345299520460195, -0.21805086237179822]
  - [0.003389170454645676, 0.0]
  - [1.41394322814178e-09, 0.0]
  arclength: 9.995646715590011
  newton_iterations: 4
- parameter: 8.397641941057474
  frequency_hz: 8.39764194106
  initial_state: [1.051407393739391, -1.1323853104659996, 51.104464793617225, -0.23985782858439944]
  metrics:
    stroke_amplitude_deg: 83.23943644862608
    mean_lift_N: 0.034961726932439145
    mean_lift_gf: 3.5651039786715284
    mean_drag_N: 0.019996873992853506
    lift_to_drag: 1.7483596158546475
    lift_coefficient: 1.3574769956493247
    aero_power_W: 0.11419430160461962
    damping_power_W: 0.001398807887215321
    input_power_W: 0.11559188674128087
    rotation_amplitude_deg: 67.75395110614548
    alpha_midstroke_deg: 24.72792587967013
    flip_phase_deg: -15.86405028554398
    flip_duration: 0.14
    floquet_multipliers:
    - [0.2514425476406014, 0.174576982890954]
    - [0.2514425476406014, -0.174576982890954]
    - [0.02295957782025762, 0.0]
    - [1.6771703219235833e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0578169355425384e-05}
  stable: true
  collocation_multipliers:
  - [0.2514425476406014, 0.174576982890954]
  - [0.2514425476406014, -0.174576982890954]
  - [0.02295957782025762, 0.0]
  - [1.6771703219235833e-10, 0.0]
  arclength: 10.048208834732522
  newton_iterations: 5
- parameter: 8.408550640717662
  frequency_hz: 8.40855064072
  initial_state: [1.0494980252585728, -1.1324701263337005, 51.424714969543516, -0.4213094678338392]
  metrics:
    stroke_amplitude_deg: 83.38124219029058
    mean_lift_N: 0.035154050167087024
    mean_lift_gf: 3.5847154907218086
    mean_drag_N: 0.020085684943766776
    lift_to_drag: 1.7502042009275087
    lift_coefficient: 1.3567784266251242
    aero_power_W: 0.11510328125596817
    damping_power_W: 0.0014046529360555642
    input_power_W: 0.11651933415274154
    rotation_amplitude_deg: 67.76144777701255
    alpha_midstroke_deg: 24.755176698052285
    flip_phase_deg: -15.905133623675242
    flip_duration: 0.1395
    floquet_multipliers:
    - [0.04785957219471319, 0.21341243713223454]
    - [0.04785957219471319, -0.21341243713223454]
    - [0.0015113891520002587, 0.0]
    - [4.992772211074756e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.783750311232247e-05}
  stable: true
  collocation_multipliers:
  - [0.04785957219471319, 0.21341243713223454]
  - [0.04785957219471319, -0.21341243713223454]
  - [0.0015113891520002587, 0.0]
  - [4.992772211074756e-09, 0.0]
  arclength: 10.116539589617787
  newton_iterations: 8
- parameter: 8.412391899400765
  frequency_hz: 8.4123918994
  initial_state: [1.0483241462495683, -1.1324817389312731, 51.56223475328924, -0.3241125110239971]
  metrics:
    stroke_amplitude_deg: 83.43139579235665
    mean_lift_N: 0.035228290380669734
    mean_lift_gf: 3.592285885666332
    mean_drag_N: 0.020131598875749522
    lift_to_drag: 1.7499002735995128
    lift_coefficient: 1.3567696714021473
    aero_power_W: 0.11551869978431634
    damping_power_W: 0.0014085199075761484
    input_power_W: 0.11691310696957943
    rotation_amplitude_deg: 67.7741162676714
    alpha_midstroke_deg: 24.697616715459013
    flip_phase_deg: -15.91807497152775
    flip_duration: 0.13975
    floquet_multipliers:
    - [0.03188710627554919, 0.2095669578276601]
    - [0.03188710627554919, -0.2095669578276601]
    - [0.0007037827790963523, 0.0]
    - [1.1233291839209108e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001207112074844067}
  stable: true
  collocation_multipliers:
  - [0.03188710627554919, 0.2095669578276601]
  - [0.03188710627554919, -0.2095669578276601]
  - [0.0007037827790963523, 0.0]
  - [1.1233291839209108e-08, 0.0]
  arclength: 10.157538042548946
  newton_iterations: 6
- parameter: 8.417943802396021
  frequency_hz: 8.4179438024
  initial_state: [1.0473752378160215, -1.1325193214544425, 51.72251924028994, -0.3944331211547821]
  metrics:
    stroke_amplitude_deg: 83.50345333402016
    mean_lift_N: 0.035325612263795256
    mean_lift_gf: 3.6022099558763956
    mean_drag_N: 0.020175032256482685
    lift_to_drag: 1.7509569161875493
    lift_coefficient: 1.3563799206642861
    aero_power_W: 0.11597286150325439
    damping_power_W: 0.0014112713384491471
    input_power_W: 0.11738150032983005
    rotation_amplitude_deg: 67.77532635192166
    alpha_midstroke_deg: 24.74516622718428
    flip_phase_deg: -15.939491964990975
    flip_duration: 0.1395
    floquet_multipliers:
    - [0.18071807320487138, 0.2048908010228646]
    - [0.18071807320487138, -0.2048908010228646]
    - [0.017938005447414192, 0.0]
    - [2.4927875389379687e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.2426974149173357e-05}
  stable: true
  collocation_multipliers:
  - [0.18071807320487138, 0.2048908010228646]
  - [0.18071807320487138, -0.2048908010228646]
  - [0.017938005447414192, 0.0]
  - [2.4927875389379687e-10, 0.0]
  arclength: 10.198536495480106
  newton_iterations: 5
- parameter: 8.424281749977977
  frequency_hz: 8.42428174998
  initial_state: [1.0460382932050825, -1.1325544130652867, 51.91821108807366, -0.40168946818695245]
  metrics:
    stroke_amplitude_deg: 83.58615861289735
    mean_lift_N: 0.03544011463434234
    mean_lift_gf: 3.613885948243522
    mean_drag_N: 0.020232058705060306
    lift_to_drag: 1.751681089452271
    lift_coefficient: 1.3560421498291078
    aero_power_W: 0.11654096044074416
    damping_power_W: 0.0014153776608172464
    input_power_W: 0.11795131589086501
    rotation_amplitude_deg: 67.7807118029737
    alpha_midstroke_deg: 24.682539309645286
    flip_phase_deg: -15.963660813401853
    flip_duration: 0.13925
    floquet_multipliers:
    - [0.2017270418617081, 0.1919800854575577]
    - [0.2017270418617081, -0.1919800854575577]
    - [0.024688854610938758, 0.0]
    - [1.6506431042988226e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.2578674586791644e-05}
  stable: true
  collocation_multipliers:
  - [0.2017270418617081, 0.1919800854575577]
  - [0.2017270418617081, -0.1919800854575577]
  - [0.024688854610938758, 0.0]
  - [1.6506431042988226e-10, 0.0]
  arclength: 10.251834484290612
  newton_iterations: 5
- parameter: 8.434904659870282
  frequency_hz: 8.43490465987
  initial_state: [1.0443590298628205, -1.1327123122813012, 52.23315215339034, -0.9559950302107434]
  metrics:
    stroke_amplitude_deg: 83.73494843113399
    mean_lift_N: 0.03562880700890577
    mean_lift_gf: 3.633127215604286
    mean_drag_N: 0.02031370085971437
    lift_to_drag: 1.7539298848081366
    lift_coefficient: 1.355002140592164
    aero_power_W: 0.11742712641117126
    damping_power_W: 0.0014215192816157888
    input_power_W: 0.11886563963146035
    rotation_amplitude_deg: 67.78861488106904
    alpha_midstroke_deg: 24.73547529553028
    flip_phase_deg: -16.018280756735585
    flip_duration: 0.13875
    floquet_multipliers:
    - [0.040970222935588274, 0.21070977391791937]
    - [0.040970222935588274, -0.21070977391791937]
    - [0.00010481804685916542, 0.0]
    - [6.985232479253462e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00014296762904734533}
  stable: true
  collocation_multipliers:
  - [0.040970222935588274, 0.21070977391791937]
  - [0.040970222935588274, -0.21070977391791937]
  - [0.00010481804685916542, 0.0]
  - [6.985232479253462e-08, 0.0]
  arclength: 10.321121869744271
  newton_iterations: 8
- parameter: 8.439063411553194
  frequency_hz: 8.43906341155
  initial_state: [1.0427931295226593, -1.1326223458708051, 52.375761485465695, -0.32216096205993283]
  metrics:
    stroke_amplitude_deg: 83.77748080219814
    mean_lift_N: 0.03570773205855693
    mean_lift_gf: 3.6411753308782235
    mean_drag_N: 0.020366900389563715
    lift_to_drag: 1.7532236803619892
    lift_coefficient: 1.3552884716384435
    aero_power_W: 0.11788424084119793
    damping_power_W: 0.0014254272343727599
    input_power_W: 0.11929023080368081
    rotation_amplitude_deg: 67.80084584272484
    alpha_midstroke_deg: 24.73565801958151
    flip_phase_deg: -16.019433710777147
    flip_duration: 0.139
    floquet_multipliers:
    - [0.0029510547306919946, 0.1998145633221389]
    - [0.0029510547306919946, -0.1998145633221389]
    - [0.0009516555226066077, 0.0]
    - [8.651186620921476e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00016294102005609217}
  stable: true
  collocation_multipliers:
  - [0.0029510547306919946, 0.1998145633221389]
  - [0.0029510547306919946, -0.1998145633221389]
  - [0.0009516555226066077, 0.0]
  - [8.651186620921476e-09, 0.0]
  arclength: 10.362694301016466
  newton_iterations: 6
- parameter: 8.444805868952072
  frequency_hz: 8.44480586895
  initial_state: [1.0417795255206737, -1.1326685127401286, 52.54549760385998, -0.4569705803119391]
  metrics:
    stroke_amplitude_deg: 83.85496535031481
    mean_lift_N: 0.03580991382283739
    mean_lift_gf: 3.6515949710489704
    mean_drag_N: 0.0204118612118044
    lift_to_drag: 1.7543678869484045
    lift_coefficient: 1.354811700480604
    aero_power_W: 0.1183676486411622
    damping_power_W: 0.0014286013752277554
    input_power_W: 0.1197889898706811
    rotation_amplitude_deg: 67.80410120845188
    alpha_midstroke_deg: 24.708633442558693
    flip_phase_deg: -16.045106556808253
    flip_duration: 0.1385
    floquet_multipliers:
    - [0.13525730278400042, 0.21376844289808575]
    - [0.13525730278400042, -0.21376844289808575]
    - [0.007606592491408033, 0.0]
    - [6.70836067923242e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.0607788050442635e-05}
  stable: true
  collocation_multipliers:
  - [0.13525730278400042, 0.21376844289808575]
  - [0.13525730278400042, -0.21376844289808575]
  - [0.007606592491408033, 0.0]
  - [6.70836067923242e-10, 0.0]
  arclength: 10.404266732288662
  newton_iterations: 6
- parameter: 8.44988884057439
  frequency_hz: 8.44988884057
  initial_state: [1.0409015350467907, -1.1327431861205495, 52.70080969016952, -0.7491413681869313]
  metrics:
    stroke_amplitude_deg: 83.9276526726717
    mean_lift_N: 0.03590177514339059
    mean_lift_gf: 3.6609622188403366
    mean_drag_N: 0.02045235817491199
    lift_to_drag: 1.7553856057258823
    lift_coefficient: 1.3543045847128472
    aero_power_W: 0.1188068727736038
    damping_power_W: 0.00143181557557882
    input_power_W: 0.12024104386322047
    rotation_amplitude_deg: 67.80368658154146
    alpha_midstroke_deg: 24.738521056793886
    flip_phase_deg: -16.07278867973564
    flip_duration: 0.13825
    floquet_multipliers:
    - [0.14195816892103763, 0.22943129520945782]
    - [0.14195816892103763, -0.22943129520945782]
    - [9.086505265178325e-05, 0.0]
    - [4.751757180537612e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.958993337194155e-05}
  stable: true
  collocation_multipliers:
  - [0.14195816892103763, 0.22943129520945782]
  - [0.14195816892103763, -0.22943129520945782]
  - [9.086505265178325e-05, 0.0]
  - [4.751757180537612e-08, 0.0]
  arclength: 10.445839163560857
  newton_iterations: 5
- parameter: 8.456285484259576
  frequency_hz: 8.45628548426
  initial_state: [1.0395860237161203, -1.1327655823704235, 52.89289027840736, -0.7141560562927058]
  metrics:
    stroke_amplitude_deg: 84.01062773520178
    mean_lift_N: 0.03601667348979232
    mean_lift_gf: 3.6726785895073566
    mean_drag_N: 0.02050719603952532
    lift_to_drag: 1.7562943963852602
    lift_coefficient: 1.3539057654939202
    aero_power_W: 0.11936963641632786
    damping_power_W: 0.0014357706874001273
    input_power_W: 0.120809957564847
    rotation_amplitude_deg: 67.8146400750118
    alpha_midstroke_deg: 24.736722860058503
    flip_phase_deg: -16.09699611964572
    flip_duration: 0.13825
    floquet_multipliers:
    - [0.21704574880641472, 0.17776847175437369]
    - [0.21704574880641472, -0.17776847175437369]
    - [0.025629987263697453, 0.0]
    - [1.5508972071225767e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.766627528667053e-05}
  stable: true
  collocation_multipliers:
  - [0.21704574880641472, 0.17776847175437369]
  - [0.21704574880641472, -0.17776847175437369]
  - [0.025629987263697453, 0.0]
  - [1.5508972071225767e-10, 0.0]
  arclength: 10.49988332421471
  newton_iterations: 5
- parameter: 8.463826686055093
  frequency_hz: 8.46382668606
  initial_state: [1.0376745653207091, -1.1327703827762978, 53.131792860071855, -0.4960981640291518]
  metrics:
    stroke_amplitude_deg: 84.10542634983409
    mean_lift_N: 0.03615467780386735
    mean_lift_gf: 3.6867511131596773
    mean_drag_N: 0.020580121698338238
    lift_to_drag: 1.7567766767281408
    lift_coefficient: 1.3536160958971897
    aero_power_W: 0.12008580501819009
    damping_power_W: 0.0014412728308224525
    input_power_W: 0.12151686487712902
    rotation_amplitude_deg: 67.82340599707436
    alpha_midstroke_deg: 24.719416089934555
    flip_phase_deg: -16.122429360886525
    flip_duration: 0.138
    floquet_multipliers:
    - [0.18510905996307453, 0.20729890416818167]
    - [0.18510905996307453, -0.20729890416818167]
    - [0.004320651756892676, 0.0]
    - [9.32321184646589e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.404571574362909e-05}
  stable: true
  collocation_multipliers:
  - [0.18510905996307453, 0.20729890416818167]
  - [0.18510905996307453, -0.20729890416818167]
  - [0.004320651756892676, 0.0]
  - [9.32321184646589e-10, 0.0]
  arclength: 10.57014073306472
  newton_iterations: 6
- parameter: 8.472626272300872
  frequency_hz: 8.4726262723
  initial_state: [1.0360399509950646, -1.1328620470504356, 53.39821808404068, -0.8094272636137153]
  metrics:
    stroke_amplitude_deg: 84.22754910391258
    mean_lift_N: 0.03631354300775312
    mean_lift_gf: 3.702950855567714
    mean_drag_N: 0.02065166542415542
    lift_to_drag: 1.7583832713694187
    lift_coefficient: 1.352809884104431
    aero_power_W: 0.12085500565334877
    damping_power_W: 0.0014469021057584171
    input_power_W: 0.12230232114845588
    rotation_amplitude_deg: 67.83266836492186
    alpha_midstroke_deg: 24.711874774726553
    flip_phase_deg: -16.164216145366264
    flip_duration: 0.1375
    floquet_multipliers:
    - [0.0229064561973406, 0.20709217487304643]
    - [0.0229064561973406, -0.20709217487304643]
    - [4.5703035079991306e-05, 0.0]
    - [1.5153012248217372e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.380061349724871e-06}
  stable: true
  collocation_multipliers:
  - [0.0229064561973406, 0.20709217487304643]
  - [0.0229064561973406, -0.20709217487304643]
  - [4.5703035079991306e-05, 0.0]
  - [1.5153012248217372e-07, 0.0]
  arclength: 10.64039814191473
  newton_iterations: 6
- parameter: 8.482223756167851
  frequency_hz: 8.48222375617
  initial_state: [1.0339344320927286, -1.1328860533872065, 53.68778942068643, -0.6943033319308417]
  metrics:
    stroke_amplitude_deg: 84.35015564932006
    mean_lift_N: 0.03648683044080247
    mean_lift_gf: 3.7206212560662886
    mean_drag_N: 0.020734320231531746
    lift_to_drag: 1.759731210542175
    lift_coefficient: 1.3522515364067533
    aero_power_W: 0.1217089069445439
    damping_power_W: 0.0014528173436377863
    input_power_W: 0.12316647972312895
    rotation_amplitude_deg: 67.84120713822911
    alpha_midstroke_deg: 24.684065065685562
    flip_phase_deg: -16.198282963709566
    flip_duration: 0.13725
    floquet_multipliers:
    - [0.18437149661791585, 0.19840860928648707]
    - [0.18437149661791585, -0.19840860928648707]
    - [0.007753822431910961, 0.0]
    - [5.277793900194235e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.860981460187343e-05}
  stable: true
  collocation_multipliers:
  - [0.18437149661791585, 0.19840860928648707]
  - [0.18437149661791585, -0.19840860928648707]
  - [0.007753822431910961, 0.0]
  - [5.277793900194235e-10, 0.0]
  arclength: 10.71065555076474
  newton_iterations: 6
- parameter: 8.489846356414754
  frequency_hz: 8.48984635641
  initial_state: [1.032123422342454, -1.1329344166495054, 53.93062188422102, -0.7542492069130066]
  metrics:
    stroke_amplitude_deg: 84.4516603955272
    mean_lift_N: 0.03662740419401134
    mean_lift_gf: 3.7349557895929126
    mean_drag_N: 0.020804968845475058
    lift_to_drag: 1.760512330782824
    lift_coefficient: 1.3517695693316867
    aero_power_W: 0.12242775439933479
    damping_power_W: 0.0014583845905955205
    input_power_W: 0.12388418967290744
    rotation_amplitude_deg: 67.84982504286448
    alpha_midstroke_deg: 24.70752423458856
    flip_phase_deg: -16.22815247422745
    flip_duration: 0.137
    floquet_multipliers:
    - [0.1960379717696189, 0.19191563568455194]
    - [0.1960379717696189, -0.19191563568455194]
    - [0.007200805353261329, 0.0]
    - [5.406807032938769e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.573499433632904e-05}
  stable: true
  collocation_multipliers:
  - [0.1960379717696189, 0.19191563568455194]
  - [0.1960379717696189, -0.19191563568455194]
  - [0.007200805353261329, 0.0]
  - [5.406807032938769e-10, 0.0]
  arclength: 10.78091295961475
  newton_iterations: 5
- parameter: 8.501553298806911
  frequency_hz: 8.50155329881
  initial_state: [1.0296785359348364, -1.1329842994266122, 54.27900663626642, -0.7541779918712294]
  metrics:
    stroke_amplitude_deg: 84.60245840345718
    mean_lift_N: 0.03683822747690512
    mean_lift_gf: 3.756453781556915
    mean_drag_N: 0.020902284358405188
    lift_to_drag: 1.762401986560469
    lift_coefficient: 1.3509795234825597
    aero_power_W: 0.12345143438952123
    damping_power_W: 0.0014652256477180855
    input_power_W: 0.12492698511593008
    rotation_amplitude_deg: 67.85872534459212
    alpha_midstroke_deg: 24.677660441152515
    flip_phase_deg: -16.267754057734834
    flip_duration: 0.13675
    floquet_multipliers:
    - [0.16116811876127884, 0.21281018682126715]
    - [0.16116811876127884, -0.21281018682126715]
    - [0.0012752311548441197, 0.0]
    - [2.892666823293347e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.264890632856415e-05}
  stable: true
  collocation_multipliers:
  - [0.16116811876127884, 0.21281018682126715]
  - [0.16116811876127884, -0.21281018682126715]
  - [0.0012752311548441197, 0.0]
  - [2.892666823293347e-09, 0.0]
  arclength: 10.872247591119763
  newton_iterations: 6
- parameter: 8.51127036173597
  frequency_hz: 8.51127036174
  initial_state: [1.0272164980647887, -1.1330220577847214, 54.586818535025685, -0.6806809765029714]
  metrics:
    stroke_amplitude_deg: 84.72581935599554
    mean_lift_N: 0.03701765350413502
    mean_lift_gf: 3.77475014445657
    mean_drag_N: 0.02099405392319972
    lift_to_drag: 1.7632446615385817
    lift_coefficient: 1.350520341545196
    aero_power_W: 0.12437388809306242
    damping_power_W: 0.0014721931837340628
    input_power_W: 0.1258422080007333
    rotation_amplitude_deg: 67.87274621604172
    alpha_midstroke_deg: 24.667866093289042
    flip_phase_deg: -16.29661227455285
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.1487004943424725, 0.2054991039958022]
    - [0.1487004943424725, -0.2054991039958022]
    - [0.000656535393528033, 0.0]
    - [6.610361299715826e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.07788310830317e-05}
  stable: true
  collocation_multipliers:
  - [0.1487004943424725, 0.2054991039958022]
  - [0.1487004943424725, -0.2054991039958022]
  - [0.000656535393528033, 0.0]
  - [6.610361299715826e-09, 0.0]
  arclength: 10.963582222624776
  newton_iterations: 5
- parameter: 8.525247678897768
  frequency_hz: 8.5252476789
  initial_state: [1.0238563810743742, -1.133066209751627, 55.01369864443394, -0.5291693456904207]
  metrics:
    stroke_amplitude_deg: 84.89799598124442
    mean_lift_N: 0.03727252654141484
    mean_lift_gf: 3.8007399612930857
    mean_drag_N: 0.02111975590141489
    lift_to_drag: 1.7648180554453194
    lift_coefficient: 1.3498717727285177
    aero_power_W: 0.125643850756934
    damping_power_W: 0.0014806941342116052
    input_power_W: 0.12711883728868578
    rotation_amplitude_deg: 67.88679854422666
    alpha_midstroke_deg: 24.689700059585746
    flip_phase_deg: -16.328944897817408
    flip_duration: 0.136
    floquet_multipliers:
    - [0.09255761253099781, 0.21129008650295145]
    - [0.09255761253099781, -0.21129008650295145]
    - [1.6073117697888812e-05, 0.0]
    - [3.1506424141959995e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.489973776939409e-05}
  stable: true
  collocation_multipliers:
  - [0.09255761253099781, 0.21129008650295145]
  - [0.09255761253099781, -0.21129008650295145]
  - [1.6073117697888812e-05, 0.0]
  - [3.1506424141959995e-07, 0.0]
  arclength: 11.082317243581294
  newton_iterations: 6
- parameter: 8.540199782614714
  frequency_hz: 8.54019978261
  initial_state: [1.0202751824615754, -1.1331339072379225, 55.46780630213436, -0.5364821283149527]
  metrics:
    stroke_amplitude_deg: 85.07649279199175
    mean_lift_N: 0.037545991305980006
    mean_lift_gf: 3.828625606703615
    mean_drag_N: 0.021255038629948996
    lift_to_drag: 1.7664513323008768
    lift_coefficient: 1.3493385538608988
    aero_power_W: 0.12698223760230204
    damping_power_W: 0.0014887421292152734
    input_power_W: 0.12846726475769066
    rotation_amplitude_deg: 67.89986180814213
    alpha_midstroke_deg: 24.694830753483206
    flip_phase_deg: -16.343797607513885
    flip_duration: 0.13575
    floquet_multipliers:
    - [0.1585491806661029, 0.21417263592920255]
    - [0.1585491806661029, -0.21417263592920255]
    - [0.01663874330602271, 0.0]
    - [2.133021244451327e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.891766889924761e-05}
  stable: true
  collocation_multipliers:
  - [0.1585491806661029, 0.21417263592920255]
  - [0.1585491806661029, -0.21417263592920255]
  - [0.01663874330602271, 0.0]
  - [2.133021244451327e-10, 0.0]
  arclength: 11.201052264537811
  newton_iterations: 5
- parameter: 8.694555309858185
  frequency_hz: 8.69455530986
  initial_state: [0.9774033061661387, -1.1341550482652212, 60.071167734174175, 3.64255240413652]
  metrics:
    stroke_amplitude_deg: 86.71105315593736
    mean_lift_N: 0.04030869659673963
    mean_lift_gf: 4.110343144370364
    mean_drag_N: 0.02263204796840994
    lift_to_drag: 1.78104503193891
    lift_coefficient: 1.3454502857113069
    aero_power_W: 0.14084942596492908
    damping_power_W: 0.0015665013472988616
    input_power_W: 0.14243491655011647
    rotation_amplitude_deg: 68.02416403890521
    alpha_midstroke_deg: 24.87223994424252
    flip_phase_deg: -16.549607929551456
    flip_duration: 0.136
    floquet_multipliers:
    - [0.12328997616011866, 0.1937183560219985]
    - [0.12328997616011866, -0.1937183560219985]
    - [0.0029337473090352358, 0.0]
    - [1.1409312306526633e-09, 0.0]
    stable: true
    periodicity_residual: 0.006331464191306374
  verification: {status: verified, energy_balance_error: 0.00013331869985580677}
  stable: true
  collocation_multipliers:
  - [0.010680579844087268, 0.17800229690511124]
  - [0.010680579844087268, -0.17800229690511124]
  - [0.0022037923767218564, 0.0]
  - [2.5606451271059563e-09, 0.0]
  arclength: 11.355407791781282
  newton_iterations: 5
- parameter: 8.722239509823497
  frequency_hz: 8.72223950982
  initial_state: [0.9685742491191905, -1.1348340617358905, 60.90041522000355, 5.238159864182518]
  metrics:
    stroke_amplitude_deg: 86.99863595625335
    mean_lift_N: 0.040801157401061744
    mean_lift_gf: 4.160560171012705
    mean_drag_N: 0.02287488229426366
    lift_to_drag: 1.7836663321888855
    lift_coefficient: 1.3443246157459379
    aero_power_W: 0.14345035311419424
    damping_power_W: 0.0015836314013897082
    input_power_W: 0.14504585893538469
    rotation_amplitude_deg: 68.051370915816
    alpha_midstroke_deg: 24.849593522174217
    flip_phase_deg: -16.631508669290604
    flip_duration: 0.1355
    floquet_multipliers:
    - [0.2579824829472164, 0.11067715362862429]
    - [0.2579824829472164, -0.11067715362862429]
    - [0.02243648044214283, 0.0]
    - [9.628580781005725e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.186665850300266e-05}
  stable: true
  collocation_multipliers:
  - [0.2579824829472164, 0.11067715362862429]
  - [0.2579824829472164, -0.11067715362862429]
  - [0.02243648044214283, 0.0]
  - [9.628580781005725e-11, 0.0]
  arclength: 11.556069977197795
  newton_iterations: 8
- parameter: 8.728980120065222
  frequency_hz: 8.72898012007
  initial_state: [0.9663820674847758, -1.1350001680099484, 61.10596285245089, 5.489433695191785]
  metrics:
    stroke_amplitude_deg: 87.06959416020047
    mean_lift_N: 0.04092147839485834
    mean_lift_gf: 4.172829497826306
    mean_drag_N: 0.02293425158165703
    lift_to_drag: 1.7842953474700527
    lift_coefficient: 1.3440141384737885
    aero_power_W: 0.14409092641763271
    damping_power_W: 0.0015879295454171226
    input_power_W: 0.14568966985437698
    rotation_amplitude_deg: 68.05462474130636
    alpha_midstroke_deg: 24.86205692844221
    flip_phase_deg: -16.653204897270445
    flip_duration: 0.13525
    floquet_multipliers:
    - [0.3970178315573399, 0.0]
    - [0.2180051034319296, 0.0]
    - [0.05705153752643832, 0.0]
    - [3.427857670123603e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.422551878902479e-05}
  stable: true
  collocation_multipliers:
  - [0.3970178315573399, 0.0]
  - [0.2180051034319296, 0.0]
  - [0.05705153752643832, 0.0]
  - [3.427857670123603e-11, 0.0]
  arclength: 11.616268632822749
  newton_iterations: 6
- parameter: 8.736181769339378
  frequency_hz: 8.73618176934
  initial_state: [0.9639360564145628, -1.1352386128601502, 61.326286091203926, 5.776867878044936]
  metrics:
    stroke_amplitude_deg: 87.14252558404593
    mean_lift_N: 0.0410495359459305
    mean_lift_gf: 4.185887733928559
    mean_drag_N: 0.022999460813963882
    lift_to_drag: 1.7848042733683436
    lift_coefficient: 1.3437460933756524
    aero_power_W: 0.14478415291300725
    damping_power_W: 0.0015927388810694173
    input_power_W: 0.14637904386882922
    rotation_amplitude_deg: 68.06395716722172
    alpha_midstroke_deg: 24.838987909822357
    flip_phase_deg: -16.674241132083356
    flip_duration: 0.13525
    floquet_multipliers:
    - [0.2821350782111225, 0.038453387553810316]
    - [0.2821350782111225, -0.038453387553810316]
    - [0.046078999415726726, 0.0]
    - [4.473096540572735e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4702068654554177e-05}
  stable: true
  collocation_multipliers:
  - [0.2821350782111225, 0.038453387553810316]
  - [0.2821350782111225, -0.038453387553810316]
  - [0.046078999415726726, 0.0]
  - [4.473096540572735e-11, 0.0]
  arclength: 11.676467288447702
  newton_iterations: 6
- parameter: 8.742981566090116
  frequency_hz: 8.74298156609
  initial_state: [0.9615711588015533, -1.1354640565964924, 61.537970730178984, 5.961502917321716]
  metrics:
    stroke_amplitude_deg: 87.21178323872462
    mean_lift_N: 0.041170938266646896
    mean_lift_gf: 4.198267325401324
    mean_drag_N: 0.023061996595740042
    lift_to_drag: 1.7852287028024232
    lift_coefficient: 1.3434882633849674
    aero_power_W: 0.14544645635365291
    damping_power_W: 0.0015973726151555785
    input_power_W: 0.1470377461812188
    rotation_amplitude_deg: 68.0689754700716
    alpha_midstroke_deg: 24.863392202202476
    flip_phase_deg: -16.69461652266802
    flip_duration: 0.135125
    floquet_multipliers:
    - [0.4921476315981962, 0.0]
    - [0.18803858186507375, 0.0]
    - [0.0627898826228401, 0.0]
    - [2.633423502242478e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.1368884845453284e-05}
  stable: true
  collocation_multipliers:
  - [0.4921476315981962, 0.0]
  - [0.18803858186507375, 0.0]
  - [0.0627898826228401, 0.0]
  - [2.633423502242478e-11, 0.0]
  arclength: 11.736665944072655
  newton_iterations: 7
- parameter: 8.743644262509628
  frequency_hz: 8.74364426251
  initial_state: [0.960935552792802, -1.135635831007361, 61.5691649732261, 6.048915335342889]
  metrics:
    stroke_amplitude_deg: 87.21221117225815
    mean_lift_N: 0.04118349960879898
    mean_lift_gf: 4.199548225826248
    mean_drag_N: 0.023076339422971975
    lift_to_drag: 1.7846634535025836
    lift_coefficient: 1.3436812729209768
    aero_power_W: 0.14555792612955643
    damping_power_W: 0.0015987095564578206
    input_power_W: 0.1471265269923066
    rotation_amplitude_deg: 68.0770191624012
    alpha_midstroke_deg: 24.85257054320177
    flip_phase_deg: -16.691464151867255
    flip_duration: 0.13525
    floquet_multipliers:
    - [0.22940591586377898, 0.1501703820047433]
    - [0.22940591586377898, -0.1501703820047433]
    - [0.005406926391445121, 0.0]
    - [4.028786018077482e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0002046449020659261}
  stable: true
  collocation_multipliers:
  - [0.22940591586377898, 0.1501703820047433]
  - [0.22940591586377898, -0.1501703820047433]
  - [0.005406926391445121, 0.0]
  - [4.028786018077482e-10, 0.0]
  arclength: 11.754725540760141
  newton_iterations: 4
- parameter: 8.74878900733513
  frequency_hz: 8.74878900734
  initial_state: [0.960183974949112, -1.1354526837379602, 61.70010699664064, 5.9443488449738755]
  metrics:
    stroke_amplitude_deg: 87.27887664030051
    mean_lift_N: 0.04127311952079954
    mean_lift_gf: 4.208686913553511
    mean_drag_N: 0.023101509482540437
    lift_to_drag: 1.7865983844905358
    lift_coefficient: 1.3429680629472083
    aero_power_W: 0.14593525255398546
    damping_power_W: 0.001600046495944767
    input_power_W: 0.14755411256162504
    rotation_amplitude_deg: 68.07713397333251
    alpha_midstroke_deg: 24.824914351399386
    flip_phase_deg: -16.718912465268154
    flip_duration: 0.135
    floquet_multipliers:
    - [0.18696666596479727, 0.18321186138371937]
    - [0.18696666596479727, -0.18321186138371937]
    - [0.0009098007486001997, 0.0]
    - [2.601188322112505e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012750245566323237}
  stable: true
  collocation_multipliers:
  - [0.18696666596479727, 0.18321186138371937]
  - [0.18696666596479727, -0.18321186138371937]
  - [0.0009098007486001997, 0.0]
  - [2.601188322112505e-09, 0.0]
  arclength: 11.778203016453872
  newton_iterations: 8
- parameter: 8.74958974387926
  frequency_hz: 8.74958974388
  initial_state: [0.9596823956749385, -1.1355274194638052, 61.732602049039365, 5.991024962779764]
  metrics:
    stroke_amplitude_deg: 87.28508282537322
    mean_lift_N: 0.0412881196400329
    mean_lift_gf: 4.210216500031397
    mean_drag_N: 0.023113827599685353
    lift_to_drag: 1.786295214929913
    lift_coefficient: 1.3430192539454393
    aero_power_W: 0.14604345938485536
    damping_power_W: 0.001601146067114138
    input_power_W: 0.14765067761009665
    rotation_amplitude_deg: 68.07832880977723
    alpha_midstroke_deg: 24.848386636024284
    flip_phase_deg: -16.72002003437772
    flip_duration: 0.135
    floquet_multipliers:
    - [0.26884285020791654, 0.08574815065580899]
    - [0.26884285020791654, -0.08574815065580899]
    - [0.023338375923033082, 0.0]
    - [8.010939180871214e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.112516261651255e-05}
  stable: true
  collocation_multipliers:
  - [0.26884285020791654, 0.08574815065580899]
  - [0.26884285020791654, -0.08574815065580899]
  - [0.023338375923033082, 0.0]
  - [8.010939180871214e-11, 0.0]
  arclength: 11.792289501870112
  newton_iterations: 4
- parameter: 8.750499201101077
  frequency_hz: 8.7504992011
  initial_state: [0.9590389304253087, -1.135724171717712, 61.76774797507305, 6.072637823361811]
  metrics:
    stroke_amplitude_deg: 87.28737017250458
    mean_lift_N: 0.04130415589711594
    mean_lift_gf: 4.2118517431657025
    mean_drag_N: 0.0231280231651812
    lift_to_drag: 1.785892188109642
    lift_coefficient: 1.3431912228181062
    aero_power_W: 0.14616166460674687
    damping_power_W: 0.0016022038863116516
    input_power_W: 0.14775251842991816
    rotation_amplitude_deg: 68.07835653938677
    alpha_midstroke_deg: 24.8408127064081
    flip_phase_deg: -16.716443000302366
    flip_duration: 0.135
    floquet_multipliers:
    - [0.22855530767803814, 0.13315172312303838]
    - [0.22855530767803814, -0.13315172312303838]
    - [0.02935508248920885, 0.0]
    - [7.857563298428078e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.681806889640847e-05}
  stable: true
  collocation_multipliers:
  - [0.22855530767803814, 0.13315172312303838]
  - [0.22855530767803814, -0.13315172312303838]
  - [0.02935508248920885, 0.0]
  - [7.857563298428078e-11, 0.0]
  arclength: 11.810601932911222
  newton_iterations: 4
- parameter: 8.754875989105898
  frequency_hz: 8.75487598911
  initial_state: [0.9581115683454955, -1.135700765769854, 61.885065070894136, 6.067260332458335]
  metrics:
    stroke_amplitude_deg: 87.33849479720426
    mean_lift_N: 0.04138044690753688
    mean_lift_gf: 4.2196312611887725
    mean_drag_N: 0.023154955623688474
    lift_to_drag: 1.7871097479108522
    lift_coefficient: 1.3427536586887985
    aero_power_W: 0.14650899731441802
    damping_power_W: 0.0016037077697377564
    input_power_W: 0.1481302181562582
    rotation_amplitude_deg: 68.0772539630754
    alpha_midstroke_deg: 24.84681223272847
    flip_phase_deg: -16.734710178839485
    flip_duration: 0.13475
    floquet_multipliers:
    - [0.10277285298803168, 0.19398713443548807]
    - [0.10277285298803168, -0.19398713443548807]
    - [0.000518352532700761, 0.0]
    - [6.455363334172688e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011822754546919673}
  stable: true
  collocation_multipliers:
  - [0.10277285298803168, 0.19398713443548807]
  - [0.10277285298803168, -0.19398713443548807]
  - [0.000518352532700761, 0.0]
  - [6.455363334172688e-09, 0.0]
  arclength: 11.834408093264667
  newton_iterations: 6
- parameter: 8.756398525038913
  frequency_hz: 8.75639852504
  initial_state: [0.9572493302077236, -1.1357747295853702, 61.946697401851964, 6.078653416147695]
  metrics:
    stroke_amplitude_deg: 87.35333020711899
    mean_lift_N: 0.04140976862704301
    mean_lift_gf: 4.222621244466052
    mean_drag_N: 0.023176962905390716
    lift_to_drag: 1.786677952416774
    lift_coefficient: 1.3427816693499297
    aero_power_W: 0.1467115902910334
    damping_power_W: 0.0016058625476057127
    input_power_W: 0.14831380011476694
    rotation_amplitude_deg: 68.0858814382093
    alpha_midstroke_deg: 24.82238908287742
    flip_phase_deg: -16.739685320441193
    flip_duration: 0.135
    floquet_multipliers:
    - [0.44382231665189076, 0.0]
    - [0.20478464726411985, 0.0]
    - [0.028887013517404896, 0.0]
    - [6.09000899764803e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.462834793080136e-05}
  stable: true
  collocation_multipliers:
  - [0.44382231665189076, 0.0]
  - [0.20478464726411985, 0.0]
  - [0.028887013517404896, 0.0]
  - [6.09000899764803e-11, 0.0]
  arclength: 11.858214253618112
  newton_iterations: 5
- parameter: 8.756895656676292
  frequency_hz: 8.75689565668
  initial_state: [0.956718012409119, -1.1359541427027202, 61.97119616040271, 6.0767105714298015]
  metrics:
    stroke_amplitude_deg: 87.35143797983713
    mean_lift_N: 0.04141861523068682
    mean_lift_gf: 4.22352334698259
    mean_drag_N: 0.02318856564233164
    lift_to_drag: 1.7861654692033002
    lift_coefficient: 1.3429742286709738
    aero_power_W: 0.14679614528816043
    damping_power_W: 0.001606815864504348
    input_power_W: 0.14837910091276288
    rotation_amplitude_deg: 68.087739474647
    alpha_midstroke_deg: 24.864490892641054
    flip_phase_deg: -16.73525969493294
    flip_duration: 0.135
    floquet_multipliers:
    - [0.3833012133255947, 0.0]
    - [0.2212329068901328, 0.0]
    - [0.04144342352668128, 0.0]
    - [4.3396472294571636e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00016080593395646862}
  stable: true
  collocation_multipliers:
  - [0.3833012133255947, 0.0]
  - [0.2212329068901328, 0.0]
  - [0.04144342352668128, 0.0]
  - [4.3396472294571636e-11, 0.0]
  arclength: 11.873688257847851
  newton_iterations: 4
- parameter: 8.762105129120686
  frequency_hz: 8.76210512912
  initial_state: [0.9557522169644025, -1.135899516692253, 62.10476603415421, 6.090043228079179]
  metrics:
    stroke_amplitude_deg: 87.41289620183699
    mean_lift_N: 0.04150876419189649
    mean_lift_gf: 4.232715982715452
    mean_drag_N: 0.023216912570452993
    lift_to_drag: 1.787867532598741
    lift_coefficient: 1.3424077049518164
    aero_power_W: 0.1471897296122282
    damping_power_W: 0.0016082655797742507
    input_power_W: 0.14881495126878277
    rotation_amplitude_deg: 68.08562052006133
    alpha_midstroke_deg: 24.863926110330002
    flip_phase_deg: -16.757283070055085
    flip_duration: 0.13475
    floquet_multipliers:
    - [0.2323863841346177, 0.13539876072780985]
    - [0.2323863841346177, -0.13539876072780985]
    - [0.01457102589243752, 0.0]
    - [1.5003581132258133e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011394068025930205}
  stable: true
  collocation_multipliers:
  - [0.2323863841346177, 0.13539876072780985]
  - [0.2323863841346177, -0.13539876072780985]
  - [0.01457102589243752, 0.0]
  - [1.5003581132258133e-10, 0.0]
  arclength: 11.89380446334651
  newton_iterations: 6
- parameter: 8.763268423567506
  frequency_hz: 8.76326842357
  initial_state: [0.9550394222223075, -1.1359868508082613, 62.15282126074099, 6.076178588404662]
  metrics:
    stroke_amplitude_deg: 87.422746299456
    mean_lift_N: 0.04153080466898139
    mean_lift_gf: 4.2349634858979766
    mean_drag_N: 0.02323410358788272
    lift_to_drag: 1.7874933074948045
    lift_coefficient: 1.3424613689457454
    aero_power_W: 0.14734691952181472
    damping_power_W: 0.0016099104960857634
    input_power_W: 0.1489560017580111
    rotation_amplitude_deg: 68.09270482999801
    alpha_midstroke_deg: 24.83787505003631
    flip_phase_deg: -16.75994235820646
    flip_duration: 0.13475
    floquet_multipliers:
    - [0.2117808993720065, 0.1620092500156832]
    - [0.2117808993720065, -0.1620092500156832]
    - [0.004432780167482697, 0.0]
    - [4.942930489683231e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.560433145414697e-06}
  stable: true
  collocation_multipliers:
  - [0.2117808993720065, 0.1620092500156832]
  - [0.2117808993720065, -0.1620092500156832]
  - [0.004432780167482697, 0.0]
  - [4.942930489683231e-10, 0.0]
  arclength: 11.91392066884517
  newton_iterations: 4
- parameter: 8.766239927554961
  frequency_hz: 8.76623992755
  initial_state: [0.954128033152268, -1.1360746546834672, 62.24039475511618, 6.054119034549975]
  metrics:
    stroke_amplitude_deg: 87.45298645404482
    mean_lift_N: 0.041582758060695446
    mean_lift_gf: 4.240261257482978
    mean_drag_N: 0.023258228931440104
    lift_to_drag: 1.7878729366398374
    lift_coefficient: 1.3423008554702547
    aero_power_W: 0.14761307156666725
    damping_power_W: 0.0016114250185467656
    input_power_W: 0.14922929198455642
    rotation_amplitude_deg: 68.09207982812882
    alpha_midstroke_deg: 24.81107013748701
    flip_phase_deg: -16.76859515000803
    flip_duration: 0.1345
    floquet_multipliers:
    - [0.0393192823508461, 0.18731094143050786]
    - [0.0393192823508461, -0.18731094143050786]
    - [3.620574936268059e-05, 0.0]
    - [1.1845539458898444e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.213443740589457e-05}
  stable: true
  collocation_multipliers:
  - [0.0393192823508461, 0.18731094143050786]
  - [0.0393192823508461, -0.18731094143050786]
  - [3.620574936268059e-05, 0.0]
  - [1.1845539458898444e-07, 0.0]
  arclength: 11.94007173599343
  newton_iterations: 5
- parameter: 8.769960910435508
  frequency_hz: 8.76996091044
  initial_state: [0.9525946336776203, -1.1362416359022387, 62.36580665388792, 5.967055771500398]
  metrics:
    stroke_amplitude_deg: 87.48858612668359
    mean_lift_N: 0.04165001137622189
    mean_lift_gf: 4.247119187104861
    mean_drag_N: 0.023296934165098607
    lift_to_drag: 1.7877893752482774
    lift_coefficient: 1.3422381672957984
    aero_power_W: 0.14800740235974513
    damping_power_W: 0.0016146124673207766
    input_power_W: 0.14960912383813793
    rotation_amplitude_deg: 68.10002210922563
    alpha_midstroke_deg: 24.81248807567523
    flip_phase_deg: -16.778497491253372
    flip_duration: 0.13475
    floquet_multipliers:
    - [0.2382721649632733, 0.13938901314717336]
    - [0.2382721649632733, -0.13938901314717336]
    - [0.004607026643978449, 0.0]
    - [4.2127326487095073e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.616445706830902e-05}
  stable: true
  collocation_multipliers:
  - [0.2382721649632733, 0.13938901314717336]
  - [0.2382721649632733, -0.13938901314717336]
  - [0.004607026643978449, 0.0]
  - [4.2127326487095073e-10, 0.0]
  arclength: 11.974068123286166
  newton_iterations: 6
- parameter: 8.775578723584072
  frequency_hz: 8.77557872358
  initial_state: [0.9513894602886206, -1.1362119625717988, 62.51519296766724, 6.000621790043796]
  metrics:
    stroke_amplitude_deg: 87.55355071683549
    mean_lift_N: 0.04174819347864807
    mean_lift_gf: 4.257130975271685
    mean_drag_N: 0.023330901569639854
    lift_to_drag: 1.7893947798817322
    lift_coefficient: 1.3416869592750873
    aero_power_W: 0.14845336917543803
    damping_power_W: 0.0016165482955500061
    input_power_W: 0.15009395591369062
    rotation_amplitude_deg: 68.10236597103354
    alpha_midstroke_deg: 24.819742642887853
    flip_phase_deg: -16.80064718342376
    flip_duration: 0.1345
    floquet_multipliers:
    - [0.23157627932149205, 0.13067630946810896]
    - [0.23157627932149205, -0.13067630946810896]
    - [0.016485794786408253, 0.0]
    - [1.2954483148354192e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00016015596734897324}
  stable: true
  collocation_multipliers:
  - [0.23157627932149205, 0.13067630946810896]
  - [0.23157627932149205, -0.13067630946810896]
  - [0.016485794786408253, 0.0]
  - [1.2954483148354192e-10, 0.0]
  arclength: 12.008064510578903
  newton_iterations: 6
- parameter: 8.777200252908585
  frequency_hz: 8.77720025291
  initial_state: [0.9501823081179782, -1.1364801346274622, 62.58626915538854, 5.758051847588701]
  metrics:
    stroke_amplitude_deg: 87.55982725134366
    mean_lift_N: 0.04177730020647802
    mean_lift_gf: 4.260099035499178
    mean_drag_N: 0.023357745976360113
    lift_to_drag: 1.7885844057367501
    lift_coefficient: 1.3419339366479874
    aero_power_W: 0.14868098517012873
    damping_power_W: 0.0016189003582466463
    input_power_W: 0.15028842484538768
    rotation_amplitude_deg: 68.1056951892438
    alpha_midstroke_deg: 24.837916311765476
    flip_phase_deg: -16.79860280256583
    flip_duration: 0.1345
    floquet_multipliers:
    - [0.1825924965489777, 0.17941293843739411]
    - [0.1825924965489777, -0.17941293843739411]
    - [0.0017605990381457568, 0.0]
    - [1.3389727639399027e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.625792205546452e-05}
  stable: true
  collocation_multipliers:
  - [0.1825924965489777, 0.17941293843739411]
  - [0.1825924965489777, -0.17941293843739411]
  - [0.0017605990381457568, 0.0]
  - [1.3389727639399027e-09, 0.0]
  arclength: 12.04206089787164
  newton_iterations: 4
- parameter: 8.782604131204964
  frequency_hz: 8.7826041312
  initial_state: [0.9486756620963884, -1.1365542861941562, 62.74178829910118, 5.684546584173832]
  metrics:
    stroke_amplitude_deg: 87.61772466265784
    mean_lift_N: 0.041872308907489934
    mean_lift_gf: 4.269787226778761
    mean_drag_N: 0.0233975787226167
    lift_to_drag: 1.7896000865685766
    lift_coefficient: 1.3415563625274405
    aero_power_W: 0.14914861679353936
    damping_power_W: 0.0016213703599178976
    input_power_W: 0.1507789399966329
    rotation_amplitude_deg: 68.10776837432226
    alpha_midstroke_deg: 24.81504304287301
    flip_phase_deg: -16.81649517253016
    flip_duration: 0.13425
    floquet_multipliers:
    - [0.45983585019004003, 0.0]
    - [0.19568173922073967, 0.0]
    - [0.025804324634911346, 0.0]
    - [6.579046433090869e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.9377278921269874e-05}
  stable: true
  collocation_multipliers:
  - [0.45983585019004003, 0.0]
  - [0.19568173922073967, 0.0]
  - [0.025804324634911346, 0.0]
  - [6.579046433090869e-11, 0.0]
  arclength: 12.086256201352196
  newton_iterations: 5
- parameter: 8.789850076273092
  frequency_hz: 8.78985007627
  initial_state: [0.9462745694050485, -1.1367148967228067, 62.964449717361674, 5.463446644779351]
  metrics:
    stroke_amplitude_deg: 87.69207104024505
    mean_lift_N: 0.04200075216383834
    mean_lift_gf: 4.282884793873376
    mean_drag_N: 0.023459401573617082
    lift_to_drag: 1.7903590606110447
    lift_coefficient: 1.3411768542978058
    aero_power_W: 0.14983270177603805
    damping_power_W: 0.0016259249562483842
    input_power_W: 0.15146805688163184
    rotation_amplitude_deg: 68.11698430218365
    alpha_midstroke_deg: 24.82689813340878
    flip_phase_deg: -16.838624759660856
    flip_duration: 0.13425
    floquet_multipliers:
    - [0.41244107943899866, 0.0]
    - [0.2118421542851454, 0.0]
    - [0.01700615372457853, 0.0]
    - [1.0025073568706279e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.225833710122709e-05}
  stable: true
  collocation_multipliers:
  - [0.41244107943899866, 0.0]
  - [0.2118421542851454, 0.0]
  - [0.01700615372457853, 0.0]
  - [1.0025073568706279e-10, 0.0]
  arclength: 12.14371009587692
  newton_iterations: 7
- parameter: 8.793753590220765
  frequency_hz: 8.79375359022
  initial_state: [0.9448970430329834, -1.13684770170645, 63.08599083819615, 5.223324313829363]
  metrics:
    stroke_amplitude_deg: 87.72907708405154
    mean_lift_N: 0.04206935000501182
    mean_lift_gf: 4.289879826955365
    mean_drag_N: 0.02349313794082373
    lift_to_drag: 1.7907079978408693
    lift_coefficient: 1.3410428896348068
    aero_power_W: 0.15019991465720212
    damping_power_W: 0.0016282428312969714
    input_power_W: 0.15183779706619133
    rotation_amplitude_deg: 68.11724599413034
    alpha_midstroke_deg: 24.81998320086865
    flip_phase_deg: -16.848521706291287
    flip_duration: 0.13425
    floquet_multipliers:
    - [0.04603327566111301, 0.18151194080672634]
    - [0.04603327566111301, -0.18151194080672634]
    - [0.00021269954552388494, 0.0]
    - [1.8476989530882962e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.348602178439916e-05}
  stable: true
  collocation_multipliers:
  - [0.04603327566111301, 0.18151194080672634]
  - [0.04603327566111301, -0.18151194080672634]
  - [0.00021269954552388494, 0.0]
  - [1.8476989530882962e-08, 0.0]
  arclength: 12.178182432591754
  newton_iterations: 6
- parameter: 8.796908500684788
  frequency_hz: 8.79690850068
  initial_state: [0.9431744534752875, -1.1371086648523183, 63.208042741003474, 4.553124984518076]
  metrics:
    stroke_amplitude_deg: 87.75053931875482
    mean_lift_N: 0.042125465983134824
    mean_lift_gf: 4.295602064225278
    mean_drag_N: 0.023533266192371716
    lift_to_drag: 1.7900390722979944
    lift_coefficient: 1.3412123720311144
    aero_power_W: 0.15057164162615583
    damping_power_W: 0.00163157465541085
    input_power_W: 0.15217687461469584
    rotation_amplitude_deg: 68.12686206196491
    alpha_midstroke_deg: 24.85128312176702
    flip_phase_deg: -16.851159167649374
    flip_duration: 0.13425
    floquet_multipliers:
    - [0.36646784361276835, 0.0]
    - [0.23879542406473195, 0.0]
    - [0.010081486417071855, 0.0]
    - [1.6791721388018204e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00017309901348371015}
  stable: true
  collocation_multipliers:
  - [0.36646784361276835, 0.0]
  - [0.23879542406473195, 0.0]
  - [0.010081486417071855, 0.0]
  - [1.6791721388018204e-10, 0.0]
  arclength: 12.212654769306589
  newton_iterations: 6
- parameter: 8.801161853049305
  frequency_hz: 8.80116185305
  initial_state: [0.9423912642670661, -1.137028718227229, 63.31520135937439, 4.83103879852605]
  metrics:
    stroke_amplitude_deg: 87.80299350698817
    mean_lift_N: 0.042200601792497745
    mean_lift_gf: 4.303263784523537
    mean_drag_N: 0.023556546505629876
    lift_to_drag: 1.791459617495801
    lift_coefficient: 1.3407029172414298
    aero_power_W: 0.15089765114291942
    damping_power_W: 0.0016327850712244546
    input_power_W: 0.15254088626878926
    rotation_amplitude_deg: 68.1260314196448
    alpha_midstroke_deg: 24.836273474694572
    flip_phase_deg: -16.868885440427196
    flip_duration: 0.134
    floquet_multipliers:
    - [-0.011471345934629302, 0.149470432607251]
    - [-0.011471345934629302, -0.149470432607251]
    - [0.0034579321676376446, 0.0]
    - [1.8766308898718408e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.850658142215583e-05}
  stable: true
  collocation_multipliers:
  - [-0.011471345934629302, 0.149470432607251]
  - [-0.011471345934629302, -0.149470432607251]
  - [0.0034579321676376446, 0.0]
  - [1.8766308898718408e-09, 0.0]
  arclength: 12.229890937664006
  newton_iterations: 6
- parameter: 8.803806469637259
  frequency_hz: 8.80380646964
  initial_state: [0.9413440285318978, -1.1371079703844913, 63.40276231153139, 4.615430620706035]
  metrics:
    stroke_amplitude_deg: 87.8278525880732
    mean_lift_N: 0.042247530226899414
    mean_lift_gf: 4.3080491530644425
    mean_drag_N: 0.023581925353264636
    lift_to_drag: 1.7915216672946828
    lift_coefficient: 1.3406283336794769
    aero_power_W: 0.15116612017175973
    damping_power_W: 0.0016347658526327947
    input_power_W: 0.15280385233183683
    rotation_amplitude_deg: 68.12971099631508
    alpha_midstroke_deg: 24.817392569339212
    flip_phase_deg: -16.875595148260278
    flip_duration: 0.134
    floquet_multipliers:
    - [0.328730294265624, 0.0]
    - [0.2591837143439052, 0.0]
    - [0.007305828009326208, 0.0]
    - [2.348768730102719e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.94125174138727e-05}
  stable: true
  collocation_multipliers:
  - [0.328730294265624, 0.0]
  - [0.2591837143439052, 0.0]
  - [0.007305828009326208, 0.0]
  - [2.348768730102719e-10, 0.0]
  arclength: 12.247127106021424
  newton_iterations: 5
- parameter: 8.805668082577599
  frequency_hz: 8.80566808258
  initial_state: [0.940504115651939, -1.1372110336673757, 63.46762083162394, 4.279967800307913]
  metrics:
    stroke_amplitude_deg: 87.84225343191001
    mean_lift_N: 0.04227995524654832
    mean_lift_gf: 4.311355584888654
    mean_drag_N: 0.023601603516473852
    lift_to_drag: 1.7914018095015039
    lift_coefficient: 1.340650365516762
    aero_power_W: 0.15135912586818906
    damping_power_W: 0.0016361851791016927
    input_power_W: 0.1529893095748386
    rotation_amplitude_deg: 68.12992888146188
    alpha_midstroke_deg: 24.85665974254339
    flip_phase_deg: -16.87854331595219
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.04648004981894381, 0.17809446988274774]
    - [0.04648004981894381, -0.17809446988274774]
    - [-1.452906448873253e-06, 1.4804626295670847e-06]
    - [-1.452906448873253e-06, -1.4804626295670847e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.922805108944736e-05}
  stable: true
  collocation_multipliers:
  - [0.04648004981894381, 0.17809446988274774]
  - [0.04648004981894381, -0.17809446988274774]
  - [-1.452906448873253e-06, 1.4804626295670847e-06]
  - [-1.452906448873253e-06, -1.4804626295670847e-06]
  arclength: 12.269534124886066
  newton_iterations: 5
- parameter: 8.809590366291104
  frequency_hz: 8.80959036629
  initial_state: [0.9394901342246545, -1.1372226750484302, 63.576154076895385, 4.276033801749937]
  metrics:
    stroke_amplitude_deg: 87.88483695351347
    mean_lift_N: 0.04234889686679234
    mean_lift_gf: 4.318385673679834
    mean_drag_N: 0.02362791417295762
    lift_to_drag: 1.792324813641869
    lift_coefficient: 1.3403411184006526
    aero_power_W: 0.1516874857346143
    damping_power_W: 0.0016377691225187329
    input_power_W: 0.1533383286835896
    rotation_amplitude_deg: 68.13144810620558
    alpha_midstroke_deg: 24.81596393872724
    flip_phase_deg: -16.890901740201084
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.2564091884415932, 0.11980687685267978]
    - [0.2564091884415932, -0.11980687685267978]
    - [0.002284507493010647, 0.0]
    - [7.974318655104794e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.526130791177076e-05}
  stable: true
  collocation_multipliers:
  - [0.2564091884415932, 0.11980687685267978]
  - [0.2564091884415932, -0.11980687685267978]
  - [0.002284507493010647, 0.0]
  - [7.974318655104794e-10, 0.0]
  arclength: 12.298663249410101
  newton_iterations: 5
- parameter: 8.81102746167003
  frequency_hz: 8.81102746167
  initial_state: [0.9381282340506222, -1.1374290251384738, 63.65515006584395, 3.354431611663663]
  metrics:
    stroke_amplitude_deg: 87.88669679167653
    mean_lift_N: 0.042374662761674994
    mean_lift_gf: 4.321013063755206
    mean_drag_N: 0.023657820440640583
    lift_to_drag: 1.7911482111378987
    lift_coefficient: 1.3406624099750508
    aero_power_W: 0.1519231947167451
    damping_power_W: 0.0016405851224264218
    input_power_W: 0.15352943070694308
    rotation_amplitude_deg: 68.14153966839952
    alpha_midstroke_deg: 24.844883903019944
    flip_phase_deg: -16.888590163218296
    flip_duration: 0.134
    floquet_multipliers:
    - [0.12166417426470236, 0.18499163967905266]
    - [0.12166417426470236, -0.18499163967905266]
    - [0.001380335459256753, 0.0]
    - [2.097476969129849e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00022372995242844914}
  stable: true
  collocation_multipliers:
  - [0.12166417426470236, 0.18499163967905266]
  - [0.12166417426470236, -0.18499163967905266]
  - [0.001380335459256753, 0.0]
  - [2.097476969129849e-09, 0.0]
  arclength: 12.336531111291347
  newton_iterations: 5
- parameter: 8.81761540657859
  frequency_hz: 8.81761540658
  initial_state: [0.936484741383729, -1.1374216424786077, 63.835302792285816, 3.494326223712655]
  metrics:
    stroke_amplitude_deg: 87.96043462969348
    mean_lift_N: 0.04249076531041637
    mean_lift_gf: 4.3328522288871705
    mean_drag_N: 0.023701427012036872
    lift_to_drag: 1.7927513515889677
    lift_coefficient: 1.340078027066732
    aero_power_W: 0.15247323798046797
    damping_power_W: 0.0016432005458140737
    input_power_W: 0.15411672237821653
    rotation_amplitude_deg: 68.14042315973099
    alpha_midstroke_deg: 24.801658200898796
    flip_phase_deg: -16.909992487752014
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.2843034803096585, 0.06304659737450088]
    - [0.2843034803096585, -0.06304659737450088]
    - [0.002605843114198623, 0.0]
    - [6.381389883481193e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.841798411639314e-06}
  stable: true
  collocation_multipliers:
  - [0.2843034803096585, 0.06304659737450088]
  - [0.2843034803096585, -0.06304659737450088]
  - [0.002605843114198623, 0.0]
  - [6.381389883481193e-10, 0.0]
  arclength: 12.385759331736965
  newton_iterations: 4
- parameter: 8.823827245709545
  frequency_hz: 8.82382724571
  initial_state: [0.934036447620458, -1.1375690419432851, 64.03908709562462, 2.6513946816332665]
  metrics:
    stroke_amplitude_deg: 88.01535479490285
    mean_lift_N: 0.04259981883333601
    mean_lift_gf: 4.343972593427522
    mean_drag_N: 0.0237592730277093
    lift_to_drag: 1.7929765268345492
    lift_coefficient: 1.3399526183993722
    aero_power_W: 0.15308334602077664
    damping_power_W: 0.0016473820730107144
    input_power_W: 0.1547194815377036
    rotation_amplitude_deg: 68.14881387702493
    alpha_midstroke_deg: 24.837045940884195
    flip_phase_deg: -16.923477914428936
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.27136622441364555, 0.07136998920914926]
    - [0.27136622441364555, -0.07136998920914926]
    - [0.0023627881208381865, 0.0]
    - [6.442249601138022e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.268998042122623e-05}
  stable: true
  collocation_multipliers:
  - [0.27136622441364555, 0.07136998920914926]
  - [0.27136622441364555, -0.07136998920914926]
  - [0.0023627881208381865, 0.0]
  - [6.442249601138022e-10, 0.0]
  arclength: 12.44975601831627
  newton_iterations: 6
- parameter: 8.831569203648998
  frequency_hz: 8.83156920365
  initial_state: [0.9314452206913815, -1.1376551492327809, 64.2759384415498, 2.064496659208958]
  metrics:
    stroke_amplitude_deg: 88.09117704965591
    mean_lift_N: 0.042736300564570256
    mean_lift_gf: 4.357889856839008
    mean_drag_N: 0.02382309204401916
    lift_to_drag: 1.7939023400322756
    lift_coefficient: 1.3395808102709035
    aero_power_W: 0.15379861438578912
    damping_power_W: 0.0016517179841005918
    input_power_W: 0.1554457259440155
    rotation_amplitude_deg: 68.15596464301542
    alpha_midstroke_deg: 24.848215006996707
    flip_phase_deg: -16.941818361536427
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.37808635346378705, 0.0]
    - [0.23322989705620595, 0.0]
    - [0.0012573698020065362, 0.0]
    - [1.230922350148922e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.96336605347543e-05}
  stable: true
  collocation_multipliers:
  - [0.37808635346378705, 0.0]
  - [0.23322989705620595, 0.0]
  - [0.0012573698020065362, 0.0]
  - [1.230922350148922e-09, 0.0]
  arclength: 12.513752704895575
  newton_iterations: 7
- parameter: 8.837274138884396
  frequency_hz: 8.83727413888
  initial_state: [0.9297704026869219, -1.13768044527167, 64.4394662687841, 1.9498515369018534]
  metrics:
    stroke_amplitude_deg: 88.14979139210362
    mean_lift_N: 0.042837008820051176
    mean_lift_gf: 4.3681592409284695
    mean_drag_N: 0.02386572054116583
    lift_to_drag: 1.7949178926386022
    lift_coefficient: 1.3392216959720453
    aero_power_W: 0.15429189519963682
    damping_power_W: 0.0016540932197333653
    input_power_W: 0.15596425534928854
    rotation_amplitude_deg: 68.15317070410298
    alpha_midstroke_deg: 24.821444305055135
    flip_phase_deg: -16.954667320071145
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.22566159237205086, 0.14804541760807907]
    - [0.22566159237205086, -0.14804541760807907]
    - [2.529150193434475e-05, 0.0]
    - [7.357798357507894e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011712254117101652}
  stable: true
  collocation_multipliers:
  - [0.22566159237205086, 0.14804541760807907]
  - [0.22566159237205086, -0.14804541760807907]
  - [2.529150193434475e-05, 0.0]
  - [7.357798357507894e-08, 0.0]
  arclength: 12.552150716843158
  newton_iterations: 6
- parameter: 8.838285601313922
  frequency_hz: 8.83828560131
  initial_state: [0.9284380191439793, -1.1377506781294855, 64.50995489004814, 0.6952109843312079]
  metrics:
    stroke_amplitude_deg: 88.14556189329505
    mean_lift_N: 0.04285396764731302
    mean_lift_gf: 4.369888560039669
    mean_drag_N: 0.02389221358774897
    lift_to_drag: 1.7936373911074914
    lift_coefficient: 1.3395738000701225
    aero_power_W: 0.15449666199303386
    damping_power_W: 0.0016569986144982598
    input_power_W: 0.15611902479899997
    rotation_amplitude_deg: 68.1657476770321
    alpha_midstroke_deg: 24.80490054102516
    flip_phase_deg: -16.954810074263865
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.15308563477647988, 0.18196373807504188]
    - [0.15308563477647988, -0.18196373807504188]
    - [0.0002019709436915728, 0.0]
    - [1.120765251691868e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00022185514274597354}
  stable: true
  collocation_multipliers:
  - [0.15308563477647988, 0.18196373807504188]
  - [0.15308563477647988, -0.18196373807504188]
  - [0.0002019709436915728, 0.0]
  - [1.120765251691868e-08, 0.0]
  arclength: 12.590548728790742
  newton_iterations: 5
- parameter: 8.845512487025559
  frequency_hz: 8.84551248703
  initial_state: [0.9265750172435855, -1.137762493891291, 64.70584636210138, 0.9482636203041662]
  metrics:
    stroke_amplitude_deg: 88.22368456847417
    mean_lift_N: 0.04298205269259364
    mean_lift_gf: 4.382949599770935
    mean_drag_N: 0.02394142646922086
    lift_to_drag: 1.7953004073442094
    lift_coefficient: 1.339008519452784
    aero_power_W: 0.1550986824628912
    damping_power_W: 0.0016595820506292583
    input_power_W: 0.15676117413884416
    rotation_amplitude_deg: 68.16688028208596
    alpha_midstroke_deg: 24.812828995538343
    flip_phase_deg: -16.970266510342196
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.485580703355711, 0.0]
    - [0.2037135542553622, 0.0]
    - [0.00030842971759951316, 0.0]
    - [4.264326177954121e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.856087988415456e-05}
  stable: true
  collocation_multipliers:
  - [0.485580703355711, 0.0]
  - [0.2037135542553622, 0.0]
  - [0.00030842971759951316, 0.0]
  - [4.264326177954121e-09, 0.0]
  arclength: 12.6404661443226
  newton_iterations: 5
- parameter: 8.85191222015731
  frequency_hz: 8.85191222016
  initial_state: [0.9239639193823188, -1.137791376948852, 64.91783700879132, -0.16267928915514773]
  metrics:
    stroke_amplitude_deg: 88.27784016824164
    mean_lift_N: 0.04309378578445677
    mean_lift_gf: 4.394343204300834
    mean_drag_N: 0.024001840176243947
    lift_to_drag: 1.795436744350513
    lift_coefficient: 1.3389045713683954
    aero_power_W: 0.15573028912526957
    damping_power_W: 0.0016638871810114786
    input_power_W: 0.15738293432431333
    rotation_amplitude_deg: 68.17134530042037
    alpha_midstroke_deg: 24.796401244133172
    flip_phase_deg: -16.98221131029965
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.9797857839091122, 0.0]
    - [0.14684086096970222, 0.0]
    - [0.0008376985347325235, 0.0]
    - [1.0713318055600612e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.143075592014806e-05}
  stable: true
  collocation_multipliers:
  - [0.9797857839091122, 0.0]
  - [0.14684086096970222, 0.0]
  - [0.0008376985347325235, 0.0]
  - [1.0713318055600612e-09, 0.0]
  arclength: 12.705358784514015
  newton_iterations: 7
- parameter: 8.8590704485887
  frequency_hz: 8.85907044859
  initial_state: [0.9218598961181047, -1.137805757089589, 65.11970351689389, -0.37995147375398153]
  metrics:
    stroke_amplitude_deg: 88.34784086481704
    mean_lift_N: 0.0432195028691738
    mean_lift_gf: 4.407162779254262
    mean_drag_N: 0.024054378563258788
    lift_to_drag: 1.7967416100779368
    lift_coefficient: 1.338517788673098
    aero_power_W: 0.15633839925602694
    damping_power_W: 0.0016665297444798653
    input_power_W: 0.15802163715456763
    rotation_amplitude_deg: 68.17759358438612
    alpha_midstroke_deg: 24.83316794247733
    flip_phase_deg: -16.992176249054012
    flip_duration: 0.133
    floquet_multipliers:
    - [0.1640850016783224, 0.18243290820621189]
    - [0.1640850016783224, -0.18243290820621189]
    - [0.00028994090885615356, 0.0]
    - [7.486664416843594e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010573333096455754}
  stable: true
  collocation_multipliers:
  - [0.1640850016783224, 0.18243290820621189]
  - [0.1640850016783224, -0.18243290820621189]
  - [0.00028994090885615356, 0.0]
  - [7.486664416843594e-09, 0.0]
  arclength: 12.744294368628864
  newton_iterations: 6
- parameter: 8.862371124088206
  frequency_hz: 8.86237112409
  initial_state: [0.9203629799692032, -1.137789020696479, 65.23421180877915, -1.026886940593139]
  metrics:
    stroke_amplitude_deg: 88.37453835768012
    mean_lift_N: 0.04327756635004052
    mean_lift_gf: 4.413083606536434
    mean_drag_N: 0.02408782291927164
    lift_to_drag: 1.7966574436835463
    lift_coefficient: 1.338508767178435
    aero_power_W: 0.1566792393383656
    damping_power_W: 0.001668979471374434
    input_power_W: 0.15835412333423776
    rotation_amplitude_deg: 68.17747178547819
    alpha_midstroke_deg: 24.833261455935503
    flip_phase_deg: -16.998004029484715
    flip_duration: 0.133
    floquet_multipliers:
    - [0.08030579523376598, 0.1678257183397491]
    - [0.08030579523376598, -0.1678257183397491]
    - [0.0006919463203454232, 0.0]
    - [5.505450989383326e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.728683771153852e-05}
  stable: true
  collocation_multipliers:
  - [0.08030579523376598, 0.1678257183397491]
  - [0.08030579523376598, -0.1678257183397491]
  - [0.0006919463203454232, 0.0]
  - [5.505450989383326e-09, 0.0]
  arclength: 12.783229952743714
  newton_iterations: 4
- parameter: 8.866435456070038
  frequency_hz: 8.86643545607
  initial_state: [0.9182896449813642, -1.1377123040065122, 65.38330815219716, -2.1086454934898695]
  metrics:
    stroke_amplitude_deg: 88.40398173529691
    mean_lift_N: 0.043348211064047744
    mean_lift_gf: 4.420287362559869
    mean_drag_N: 0.024133343611604706
    lift_to_drag: 1.796195826060481
    lift_coefficient: 1.3385727642724008
    aero_power_W: 0.1571321010871268
    damping_power_W: 0.0016729475193962683
    input_power_W: 0.15877626122494606
    rotation_amplitude_deg: 68.18753444507726
    alpha_midstroke_deg: 24.811921723137473
    flip_phase_deg: -17.0065613560863
    flip_duration: 0.133
    floquet_multipliers:
    - [0.45982488959409473, 0.0]
    - [0.20547039307212325, 0.0]
    - [0.0045064688690538, 0.0]
    - [3.044333536865193e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018130784384840895}
  stable: true
  collocation_multipliers:
  - [0.45982488959409473, 0.0]
  - [0.20547039307212325, 0.0]
  - [0.0045064688690538, 0.0]
  - [3.044333536865193e-10, 0.0]
  arclength: 12.833846212093018
  newton_iterations: 5
- parameter: 8.87689209906109
  frequency_hz: 8.87689209906
  initial_state: [0.9150079718162033, -1.1377113052655923, 65.68172414719787, -2.350885573122639]
  metrics:
    stroke_amplitude_deg: 88.50237632428487
    mean_lift_N: 0.04353275954796
    mean_lift_gf: 4.439106070672452
    mean_drag_N: 0.024214589752641406
    lift_to_drag: 1.7977905053382663
    lift_coefficient: 1.3381260444192131
    aero_power_W: 0.1580342973576795
    damping_power_W: 0.0016767018166638228
    input_power_W: 0.15971893753253075
    rotation_amplitude_deg: 68.18812217193214
    alpha_midstroke_deg: 24.809610719566177
    flip_phase_deg: -17.012691532785965
    flip_duration: 0.133
    floquet_multipliers:
    - [0.08506839558636647, 0.16742052598399731]
    - [0.08506839558636647, -0.16742052598399731]
    - [0.0026030018864305646, 0.0]
    - [1.3854935344169161e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.970204729680213e-05}
  stable: true
  collocation_multipliers:
  - [0.08506839558636647, 0.16742052598399731]
  - [0.08506839558636647, -0.16742052598399731]
  - [0.0026030018864305646, 0.0]
  - [1.3854935344169161e-09, 0.0]
  arclength: 12.899647349247113
  newton_iterations: 7
- parameter: 8.880715228614871
  frequency_hz: 8.88071522861
  initial_state: [0.9134608840431824, -1.1376188124265572, 65.80523883419966, -3.0780561767919576]
  metrics:
    stroke_amplitude_deg: 88.53332663052478
    mean_lift_N: 0.04359832070048651
    mean_lift_gf: 4.445791447689732
    mean_drag_N: 0.024249103748512517
    lift_to_drag: 1.7979353444417883
    lift_coefficient: 1.33805165163516
    aero_power_W: 0.1584059908425811
    damping_power_W: 0.0016792625871104342
    input_power_W: 0.16008346656006173
    rotation_amplitude_deg: 68.19698128690027
    alpha_midstroke_deg: 24.81344125781023
    flip_phase_deg: -17.020465726147062
    flip_duration: 0.133
    floquet_multipliers:
    - [0.5166006874459159, 0.0]
    - [0.22035013002037782, 0.0]
    - [0.007411617843598817, 0.0]
    - [1.5040053094045672e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.1162112291899264e-05}
  stable: true
  collocation_multipliers:
  - [0.5166006874459159, 0.0]
  - [0.22035013002037782, 0.0]
  - [0.007411617843598817, 0.0]
  - [1.5040053094045672e-10, 0.0]
  arclength: 12.93912803153957
  newton_iterations: 5
- parameter: 8.88686455113014
  frequency_hz: 8.88686455113
  initial_state: [0.9112289923275485, -1.1375225812714824, 65.98973828968626, -3.6764860775036685]
  metrics:
    stroke_amplitude_deg: 88.5851240647826
    mean_lift_N: 0.043705066279348274
    mean_lift_gf: 4.456676467432637
    mean_drag_N: 0.0243000475030586
    lift_to_drag: 1.798558882399189
    lift_coefficient: 1.3379061096780223
    aero_power_W: 0.15896123527603856
    damping_power_W: 0.0016821178296932185
    input_power_W: 0.16064854254043023
    rotation_amplitude_deg: 68.19789797373922
    alpha_midstroke_deg: 24.823275116041845
    flip_phase_deg: -17.026170247510784
    flip_duration: 0.133
    floquet_multipliers:
    - [0.06866257844355805, 0.1556426971830923]
    - [0.06866257844355805, -0.1556426971830923]
    - [0.0005360417227530553, 0.0]
    - [7.536792741656243e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.2303030057989225e-05}
  stable: true
  collocation_multipliers:
  - [0.06866257844355805, 0.1556426971830923]
  - [0.06866257844355805, -0.1556426971830923]
  - [0.0005360417227530553, 0.0]
  - [7.536792741656243e-09, 0.0]
  arclength: 12.990452918519763
  newton_iterations: 5
- parameter: 8.894758156885155
  frequency_hz: 8.89475815689
  initial_state: [0.9082703428097774, -1.1374205585044872, 66.22885555089118, -4.1996417645405915]
  metrics:
    stroke_amplitude_deg: 88.65166688283536
    mean_lift_N: 0.04384398321691955
    mean_lift_gf: 4.470842052782505
    mean_drag_N: 0.024369408731877096
    lift_to_drag: 1.7991402130150242
    lift_coefficient: 1.3377669842573272
    aero_power_W: 0.15969090355911036
    damping_power_W: 0.0016859210106620081
    input_power_W: 0.16138528409373387
    rotation_amplitude_deg: 68.20357184770123
    alpha_midstroke_deg: 24.840458784079576
    flip_phase_deg: -17.027608198335322
    flip_duration: 0.133
    floquet_multipliers:
    - [0.2554563105058625, 0.1336330807453488]
    - [0.2554563105058625, -0.1336330807453488]
    - [0.02993606352079786, 0.0]
    - [4.8678901870443754e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.241818675726336e-05}
  stable: true
  collocation_multipliers:
  - [0.2554563105058625, 0.1336330807453488]
  - [0.2554563105058625, -0.1336330807453488]
  - [0.02993606352079786, 0.0]
  - [4.8678901870443754e-11, 0.0]
  arclength: 13.057175271594016
  newton_iterations: 5
- parameter: 8.904203898354796
  frequency_hz: 8.90420389835
  initial_state: [0.9045513882992169, -1.1371845412015131, 66.51835516022909, -5.038774739932515]
  metrics:
    stroke_amplitude_deg: 88.72785582248524
    mean_lift_N: 0.0440081233141985
    mean_lift_gf: 4.487579684622016
    mean_drag_N: 0.02445383413863408
    lift_to_drag: 1.7996410323512835
    lift_coefficient: 1.3376277011664617
    aero_power_W: 0.16058212233017427
    damping_power_W: 0.0016911020764993428
    input_power_W: 0.162272694474352
    rotation_amplitude_deg: 68.21276129707293
    alpha_midstroke_deg: 24.83818859173892
    flip_phase_deg: -17.033486926520172
    flip_duration: 0.133
    floquet_multipliers:
    - [0.16872322250164468, 0.18295070464923113]
    - [0.16872322250164468, -0.18295070464923113]
    - [0.0025550726209989084, 0.0]
    - [7.707603666587427e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.265690036963773e-06}
  stable: true
  collocation_multipliers:
  - [0.16872322250164468, 0.18295070464923113]
  - [0.16872322250164468, -0.18295070464923113]
  - [0.0025550726209989084, 0.0]
  - [7.707603666587427e-10, 0.0]
  arclength: 13.143914330590544
  newton_iterations: 6
- parameter: 8.912961174535019
  frequency_hz: 8.91296117454
  initial_state: [0.9008767251899247, -1.136914893399414, 66.79082467290624, -5.676491989602014]
  metrics:
    stroke_amplitude_deg: 88.79616729861725
    mean_lift_N: 0.044160644936162965
    mean_lift_gf: 4.503132561696702
    mean_drag_N: 0.024536655665508916
    lift_to_drag: 1.7997825595376233
    lift_coefficient: 1.3375668832209788
    aero_power_W: 0.1614274389893648
    damping_power_W: 0.0016961056921242937
    input_power_W: 0.16311118101034408
    rotation_amplitude_deg: 68.22009870223305
    alpha_midstroke_deg: 24.835972969635524
    flip_phase_deg: -17.037519335564912
    flip_duration: 0.133
    floquet_multipliers:
    - [0.09462101126072418, 0.1658146988776969]
    - [0.09462101126072418, -0.1658146988776969]
    - [0.004894345611051681, 0.0]
    - [6.598740400906262e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.57990412945383e-05}
  stable: true
  collocation_multipliers:
  - [0.09462101126072418, 0.1658146988776969]
  - [0.09462101126072418, -0.1658146988776969]
  - [0.004894345611051681, 0.0]
  - [6.598740400906262e-10, 0.0]
  arclength: 13.230653389587072
  newton_iterations: 5
- parameter: 8.925745646995356
  frequency_hz: 8.925745647
  initial_state: [0.8960049575321952, -1.1365574173843986, 67.16391412936949, -6.1841389575923715]
  metrics:
    stroke_amplitude_deg: 88.89627153037775
    mean_lift_N: 0.044381414362542684
    mean_lift_gf: 4.525644778037626
    mean_drag_N: 0.024646056730767377
    lift_to_drag: 1.8007511240992276
    lift_coefficient: 1.3373885584737857
    aero_power_W: 0.16259177300803945
    damping_power_W: 0.0017020219757379108
    input_power_W: 0.16428343469456194
    rotation_amplitude_deg: 68.23250609501596
    alpha_midstroke_deg: 24.802809674941678
    flip_phase_deg: -17.03955742957369
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.3124373791941881, 0.06622500339119843]
    - [0.3124373791941881, -0.06622500339119843]
    - [0.0326763476327668, 0.0]
    - [3.5216426458797976e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.30635050617493e-05}
  stable: true
  collocation_multipliers:
  - [0.3124373791941881, 0.06622500339119843]
  - [0.3124373791941881, -0.06622500339119843]
  - [0.0326763476327668, 0.0]
  - [3.5216426458797976e-11, 0.0]
  arclength: 13.343414166282558
  newton_iterations: 5
- parameter: 8.942493287359547
  frequency_hz: 8.94249328736
  initial_state: [0.889287508392165, -1.136034502518731, 67.65384411738498, -6.371300897215916]
  metrics:
    stroke_amplitude_deg: 89.02362095425097
    mean_lift_N: 0.044670549528719225
    mean_lift_gf: 4.555128359706854
    mean_drag_N: 0.024794466285160167
    lift_to_drag: 1.8016338409935917
    lift_coefficient: 1.3372299993202783
    aero_power_W: 0.16414359663614772
    damping_power_W: 0.0017101423013487719
    input_power_W: 0.16584004884663447
    rotation_amplitude_deg: 68.24372860739291
    alpha_midstroke_deg: 24.817823947212986
    flip_phase_deg: -17.042028107412243
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.11578434414284326, 0.17421818229567476]
    - [0.11578434414284326, -0.17421818229567476]
    - [0.005022747859849198, 0.0]
    - [4.429803492871914e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.25499688237436e-05}
  stable: true
  collocation_multipliers:
  - [0.11578434414284326, 0.17421818229567476]
  - [0.11578434414284326, -0.17421818229567476]
  - [0.005022747859849198, 0.0]
  - [4.429803492871914e-10, 0.0]
  arclength: 13.490003175986692
  newton_iterations: 6
- parameter: 8.958860792339015
  frequency_hz: 8.95886079234
  initial_state: [0.882797087822277, -1.1355619290232644, 68.11936109451582, -6.013961674607557]
  metrics:
    stroke_amplitude_deg: 89.14656981364408
    mean_lift_N: 0.044951159761750306
    mean_lift_gf: 4.583742640121785
    mean_drag_N: 0.02493512599358489
    lift_to_drag: 1.802724388612072
    lift_coefficient: 1.3370222100804396
    aero_power_W: 0.16563505775961093
    damping_power_W: 0.0017175215959169658
    input_power_W: 0.16734659507038993
    rotation_amplitude_deg: 68.25149288713742
    alpha_midstroke_deg: 24.82093842925673
    flip_phase_deg: -17.046437661136014
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.12996943866695454, 0.17552678856816645]
    - [0.12996943866695454, -0.17552678856816645]
    - [0.00779759003476408, 0.0]
    - [2.935157811571229e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.575982609894046e-05}
  stable: true
  collocation_multipliers:
  - [0.12996943866695454, 0.17552678856816645]
  - [0.12996943866695454, -0.17552678856816645]
  - [0.00779759003476408, 0.0]
  - [2.935157811571229e-10, 0.0]
  arclength: 13.636592185690825
  newton_iterations: 5
- parameter: 8.980868189933615
  frequency_hz: 8.98086818993
  initial_state: [0.8742748418469598, -1.1350407110812477, 68.72612252568359, -4.90324849912498]
  metrics:
    stroke_amplitude_deg: 89.31204347882607
    mean_lift_N: 0.04532561022523953
    mean_lift_gf: 4.621925960979492
    mean_drag_N: 0.02511534967515269
    lift_to_drag: 1.8046975579273503
    lift_coefficient: 1.3365940813710764
    aero_power_W: 0.1676066306130934
    damping_power_W: 0.0017270849134112852
    input_power_W: 0.16934888950909302
    rotation_amplitude_deg: 68.26382165598356
    alpha_midstroke_deg: 24.812788058121306
    flip_phase_deg: -17.060194754800115
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.09026420809621546, 0.16361064401312977]
    - [0.09026420809621546, -0.16361064401312977]
    - [0.0014353903593477637, 0.0]
    - [1.87544044821321e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.960190192172558e-05}
  stable: true
  collocation_multipliers:
  - [0.09026420809621546, 0.16361064401312977]
  - [0.09026420809621546, -0.16361064401312977]
  - [0.0014353903593477637, 0.0]
  - [1.87544044821321e-09, 0.0]
  arclength: 13.827157898306197
  newton_iterations: 5
- parameter: 9.006786315841579
  frequency_hz: 9.00678631584
  initial_state: [0.8628566934007191, -1.1344786076681628, 69.44778993441511, -1.8190988846157088]
  metrics:
    stroke_amplitude_deg: 89.4953603847603
    mean_lift_N: 0.04576215011425564
    mean_lift_gf: 4.666440641223623
    mean_drag_N: 0.02534461976666582
    lift_to_drag: 1.8055962383954842
    lift_coefficient: 1.3362208112426903
    aero_power_W: 0.1700739719721756
    damping_power_W: 0.0017420997723663753
    input_power_W: 0.17180167709339844
    rotation_amplitude_deg: 68.28427860690563
    alpha_midstroke_deg: 24.76675460733146
    flip_phase_deg: -17.0942775940683
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.08286403730502145, 0.15714597204405747]
    - [0.08286403730502145, -0.15714597204405747]
    - [0.0008942312905497124, 0.0]
    - [3.3403183158672004e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.378644136120033e-05}
  stable: true
  collocation_multipliers:
  - [0.08286403730502145, 0.15714597204405747]
  - [0.08286403730502145, -0.15714597204405747]
  - [0.0008942312905497124, 0.0]
  - [3.3403183158672004e-09, 0.0]
  arclength: 14.074893324706181
  newton_iterations: 6
- parameter: 9.034481033727104
  frequency_hz: 9.03448103373
  initial_state: [0.8511506380722164, -1.1345094172300756, 70.1979566328666, 1.6473758112170032]
  metrics:
    stroke_amplitude_deg: 89.69280245449917
    mean_lift_N: 0.046225483208937684
    mean_lift_gf: 4.713687468089274
    mean_drag_N: 0.025574560331344497
    lift_to_drag: 1.8074790968071175
    lift_coefficient: 1.3355877352944372
    aero_power_W: 0.1726235535071215
    damping_power_W: 0.0017563690243486872
    input_power_W: 0.17437232250226525
    rotation_amplitude_deg: 68.30633822015494
    alpha_midstroke_deg: 24.809403694164775
    flip_phase_deg: -17.134128271706533
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.22858298616262762, 0.12655235772114082]
    - [0.22858298616262762, -0.12655235772114082]
    - [0.00017985245514187459, 0.0]
    - [7.661579695026894e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.3585066115246555e-05}
  stable: true
  collocation_multipliers:
  - [0.22858298616262762, 0.12655235772114082]
  - [0.22858298616262762, -0.12655235772114082]
  - [0.00017985245514187459, 0.0]
  - [7.661579695026894e-09, 0.0]
  arclength: 14.322628751106166
  newton_iterations: 6
- parameter: 9.0482057327622
  frequency_hz: 9.04820573276
  initial_state: [0.8455276313123128, -1.1347125072530033, 70.56419810410095, 3.252325945916058]
  metrics:
    stroke_amplitude_deg: 89.7915064203713
    mean_lift_N: 0.046453984040678964
    mean_lift_gf: 4.736988068369827
    mean_drag_N: 0.025682751892662642
    lift_to_drag: 1.8087619362141056
    lift_coefficient: 1.3351808309224025
    aero_power_W: 0.17385768780356206
    damping_power_W: 0.0017629090054693645
    input_power_W: 0.17562935620281528
    rotation_amplitude_deg: 68.31497357899985
    alpha_midstroke_deg: 24.787899427967677
    flip_phase_deg: -17.156281002789374
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.25245675324803385, 0.09823218067640767]
    - [0.25245675324803385, -0.09823218067640767]
    - [2.777937807996409e-06, 0.0]
    - [4.4951744702576465e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.98743147115908e-05}
  stable: true
  collocation_multipliers:
  - [0.25245675324803385, 0.09823218067640767]
  - [0.25245675324803385, -0.09823218067640767]
  - [2.777937807996409e-06, 0.0]
  - [4.4951744702576465e-07, 0.0]
  arclength: 14.446496464306158
  newton_iterations: 5
- parameter: 9.06406601069307
  frequency_hz: 9.06406601069
  initial_state: [0.8382127812452079, -1.1352102424718367, 71.00108613510521, 5.449361156405159]
  metrics:
    stroke_amplitude_deg: 89.89648686368515
    mean_lift_N: 0.04671571354489959
    mean_lift_gf: 4.763677050256672
    mean_drag_N: 0.02581971168529438
    lift_to_drag: 1.8093042290439878
    lift_coefficient: 1.3348854478297212
    aero_power_W: 0.1753694022006871
    damping_power_W: 0.0017725764193810458
    input_power_W: 0.1771285703802506
    rotation_amplitude_deg: 68.33005081594455
    alpha_midstroke_deg: 24.77888305328398
    flip_phase_deg: -17.183445700353595
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.26816456268559846, 0.06270692289526976]
    - [0.26816456268559846, -0.06270692289526976]
    - [0.00012117471233526817, 0.0]
    - [1.0190980527661157e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.56977814972543e-05}
  stable: true
  collocation_multipliers:
  - [0.26816456268559846, 0.06270692289526976]
  - [0.26816456268559846, -0.06270692289526976]
  - [0.00012117471233526817, 0.0]
  - [1.0190980527661157e-08, 0.0]
  arclength: 14.607524491466148
  newton_iterations: 7
- parameter: 9.07450370187655
  frequency_hz: 9.07450370188
  initial_state: [0.8336938133427195, -1.1356340781046603, 71.2828780991519, 6.572218717500641]
  metrics:
    stroke_amplitude_deg: 89.96721784177137
    mean_lift_N: 0.04688727338758637
    mean_lift_gf: 4.781171285565037
    mean_drag_N: 0.02590283472220095
    lift_to_drag: 1.8101213203279236
    lift_coefficient: 1.3346064026757438
    aero_power_W: 0.17632233248264712
    damping_power_W: 0.0017780662093982377
    input_power_W: 0.17809014773209209
    rotation_amplitude_deg: 68.33780054278976
    alpha_midstroke_deg: 24.79743720941042
    flip_phase_deg: -17.20168637486422
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.013873159051041306, 0.11406645041593778]
    - [0.013873159051041306, -0.11406645041593778]
    - [0.0004763111959333053, 0.0]
    - [1.43068101621783e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.7560511256849686e-05}
  stable: true
  collocation_multipliers:
  - [0.013873159051041306, 0.11406645041593778]
  - [0.013873159051041306, -0.11406645041593778]
  - [0.0004763111959333053, 0.0]
  - [1.43068101621783e-08, 0.0]
  arclength: 14.704141307762141
  newton_iterations: 7
- parameter: 9.083709154664731
  frequency_hz: 9.08370915466
  initial_state: [0.8303157109349263, -1.1358357539229533, 71.5262248162914, 6.927144744209073]
  metrics:
    stroke_amplitude_deg: 90.03740940076318
    mean_lift_N: 0.047039867865345114
    mean_lift_gf: 4.796731591863186
    mean_drag_N: 0.02596586722546345
    lift_to_drag: 1.8116039590318564
    lift_coefficient: 1.334154858155295
    aero_power_W: 0.17709613349349337
    damping_power_W: 0.0017812238237818777
    input_power_W: 0.1789066541416402
    rotation_amplitude_deg: 68.34070474174973
    alpha_midstroke_deg: 24.802504760707563
    flip_phase_deg: -17.21992234857118
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.005300299689584155, 0.11593767065079402]
    - [0.005300299689584155, -0.11593767065079402]
    - [0.001860406249063816, 0.0]
    - [3.68577157506313e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00016375480557448627}
  stable: true
  collocation_multipliers:
  - [0.005300299689584155, 0.11593767065079402]
  - [0.005300299689584155, -0.11593767065079402]
  - [0.001860406249063816, 0.0]
  - [3.68577157506313e-09, 0.0]
  arclength: 14.762111397539737
  newton_iterations: 6
- parameter: 9.0929589384759
  frequency_hz: 9.09295893848
  initial_state: [0.8252869860927431, -1.1365545877106338, 71.79954943884692, 7.766941024603505]
  metrics:
    stroke_amplitude_deg: 90.08728710370174
    mean_lift_N: 0.047188971165524
    mean_lift_gf: 4.811935897123279
    mean_drag_N: 0.02605570871252586
    lift_to_drag: 1.8110799320856188
    lift_coefficient: 1.3341836143589962
    aero_power_W: 0.17804108520957213
    damping_power_W: 0.001788508287765952
    input_power_W: 0.17981177225995837
    rotation_amplitude_deg: 68.35070921808304
    alpha_midstroke_deg: 24.75970370373358
    flip_phase_deg: -17.23459661922358
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.39194011490882597, 0.0]
    - [0.20639905067873449, 0.0]
    - [0.0015471143561607546, 0.0]
    - [7.033892122316645e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.911051515550176e-05}
  stable: true
  collocation_multipliers:
  - [0.39194011490882597, 0.0]
  - [0.20639905067873449, 0.0]
  - [0.0015471143561607546, 0.0]
  - [7.033892122316645e-10, 0.0]
  arclength: 14.820081487317333
  newton_iterations: 7
- parameter: 9.099931203068364
  frequency_hz: 9.09993120307
  initial_state: [0.8231990449729057, -1.1365424284948982, 71.97764616875835, 7.734814925134869]
  metrics:
    stroke_amplitude_deg: 90.1471738468736
    mean_lift_N: 0.04730593241934139
    mean_lift_gf: 4.82386262580406
    mean_drag_N: 0.02609524599911648
    lift_to_drag: 1.8128180290365168
    lift_coefficient: 1.33366799214468
    aero_power_W: 0.1785798430542571
    damping_power_W: 0.00178979756640896
    input_power_W: 0.18040828963730576
    rotation_amplitude_deg: 68.3539518830975
    alpha_midstroke_deg: 24.764873374539786
    flip_phase_deg: -17.251279937685727
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.40191858675837544, 0.0]
    - [0.20147358688434733, 0.0]
    - [0.0021625841758297253, 0.0]
    - [5.132877701600823e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00021423082452262342}
  stable: true
  collocation_multipliers:
  - [0.40191858675837544, 0.0]
  - [0.20147358688434733, 0.0]
  - [0.0021625841758297253, 0.0]
  - [5.132877701600823e-10, 0.0]
  arclength: 14.85486354118389
  newton_iterations: 6
- parameter: 9.100639151999994
  frequency_hz: 9.100639152
  initial_state: [0.821892905809896, -1.1369452269400868, 72.01557910470667, 7.878250392975121]
  metrics:
    stroke_amplitude_deg: 90.13790736868914
    mean_lift_N: 0.047314255504910294
    mean_lift_gf: 4.824711344333722
    mean_drag_N: 0.026116568301763843
    lift_to_drag: 1.8116566831529246
    lift_coefficient: 1.333969347175236
    aero_power_W: 0.1787420495182251
    damping_power_W: 0.0017925818902712327
    input_power_W: 0.18051925903266042
    rotation_amplitude_deg: 68.35893903351055
    alpha_midstroke_deg: 24.79822685039567
    flip_phase_deg: -17.24862404479525
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.24734263859796735, 0.07424926755199684]
    - [0.24734263859796735, -0.07424926755199684]
    - [0.0012090327666229347, 0.0]
    - [9.591704035679985e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.5156431054938e-05}
  stable: true
  collocation_multipliers:
  - [0.24734263859796735, 0.07424926755199684]
  - [0.24734263859796735, -0.07424926755199684]
  - [0.0012090327666229347, 0.0]
  - [9.591704035679985e-10, 0.0]
  arclength: 14.889645595050448
  newton_iterations: 5
- parameter: 9.106809096431759
  frequency_hz: 9.10680909643
  initial_state: [0.819603321527795, -1.1370398796641148, 72.18278634410314, 7.860892949433115]
  metrics:
    stroke_amplitude_deg: 90.18574154684411
    mean_lift_N: 0.047416811609575796
    mean_lift_gf: 4.8351691566004495
    mean_drag_N: 0.026159065331958584
    lift_to_drag: 1.8126340145512225
    lift_coefficient: 1.3336341030252732
    aero_power_W: 0.17926440198976495
    damping_power_W: 0.001794820051112467
    input_power_W: 0.18107126890431974
    rotation_amplitude_deg: 68.36219640068852
    alpha_midstroke_deg: 24.773440058831447
    flip_phase_deg: -17.262701151127175
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.5972201610379069, 0.0]
    - [0.1622566391980404, 0.0]
    - [0.0043729166076226745, 0.0]
    - [2.0979330110370383e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.653105992581288e-05}
  stable: true
  collocation_multipliers:
  - [0.5972201610379069, 0.0]
  - [0.1622566391980404, 0.0]
  - [0.0043729166076226745, 0.0]
  - [2.0979330110370383e-10, 0.0]
  arclength: 14.934862265076973
  newton_iterations: 6
- parameter: 9.11382733451427
  frequency_hz: 9.11382733451
  initial_state: [0.8170304476388294, -1.137214120321912, 72.3699974406655, 7.817170263883966]
  metrics:
    stroke_amplitude_deg: 90.23896029114646
    mean_lift_N: 0.047532337000411505
    mean_lift_gf: 4.846949468005028
    mean_drag_N: 0.026204870295503106
    lift_to_drag: 1.8138741563841398
    lift_coefficient: 1.3332511906490252
    aero_power_W: 0.17984811473482665
    damping_power_W: 0.0017971849209839639
    input_power_W: 0.18169091467876952
    rotation_amplitude_deg: 68.36380985210111
    alpha_midstroke_deg: 24.76267757107746
    flip_phase_deg: -17.27843241219227
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.09699797588312378, 0.16165967373264353]
    - [0.09699797588312378, -0.16165967373264353]
    - [4.60008007315522e-05, 0.0]
    - [5.4111101020963116e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00025105835940975984}
  stable: true
  collocation_multipliers:
  - [0.09699797588312378, 0.16165967373264353]
  - [0.09699797588312378, -0.16165967373264353]
  - [4.60008007315522e-05, 0.0]
  - [5.4111101020963116e-08, 0.0]
  arclength: 14.980078935103498
  newton_iterations: 9
- parameter: 9.114946292363896
  frequency_hz: 9.11494629236
  initial_state: [0.8156396209727267, -1.1376043365694473, 72.42160394921353, 7.557152976579619]
  metrics:
    stroke_amplitude_deg: 90.23295961085482
    mean_lift_N: 0.0475472969442355
    mean_lift_gf: 4.848474957731284
    mean_drag_N: 0.026227821206089175
    lift_to_drag: 1.812857292667402
    lift_coefficient: 1.3335207286777424
    aero_power_W: 0.18003378651357485
    damping_power_W: 0.0017998255720367536
    input_power_W: 0.181831938739551
    rotation_amplitude_deg: 68.36726264412073
    alpha_midstroke_deg: 24.79359824191346
    flip_phase_deg: -17.275900454978924
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.641498237798628, 0.0]
    - [0.15820000128046058, 0.0]
    - [0.0027832502431151098, 0.0]
    - [3.153473861573004e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.202707028266713e-06}
  stable: true
  collocation_multipliers:
  - [0.641498237798628, 0.0]
  - [0.15820000128046058, 0.0]
  - [0.0027832502431151098, 0.0]
  - [3.153473861573004e-10, 0.0]
  arclength: 15.007208937119414
  newton_iterations: 5
- parameter: 9.120274459456537
  frequency_hz: 9.12027445946
  initial_state: [0.8136517177821666, -1.1376583124731074, 72.56680161591159, 7.50004182220106]
  metrics:
    stroke_amplitude_deg: 90.27483721410191
    mean_lift_N: 0.04763592722898044
    mean_lift_gf: 4.857512731562811
    mean_drag_N: 0.026264302141905782
    lift_to_drag: 1.8137137994988013
    lift_coefficient: 1.333208121455641
    aero_power_W: 0.18048741326769469
    damping_power_W: 0.0018018563884795856
    input_power_W: 0.18231098389769704
    rotation_amplitude_deg: 68.37145504786854
    alpha_midstroke_deg: 24.75995531975611
    flip_phase_deg: -17.28926763381671
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.10216770192219723, 0.1624515707202875]
    - [0.10216770192219723, -0.1624515707202875]
    - [0.00031715558437383026, 0.0]
    - [7.621511661475916e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011910550345639969}
  stable: true
  collocation_multipliers:
  - [0.10216770192219723, 0.1624515707202875]
  - [0.10216770192219723, -0.1624515707202875]
  - [0.00031715558437383026, 0.0]
  - [7.621511661475916e-09, 0.0]
  arclength: 15.042477939740102
  newton_iterations: 6
- parameter: 9.12224563068566
  frequency_hz: 9.12224563069
  initial_state: [0.8119663189257803, -1.1380265214081078, 72.6433466960135, 6.962900843423706]
  metrics:
    stroke_amplitude_deg: 90.27535277041329
    mean_lift_N: 0.04766459150051153
    mean_lift_gf: 4.860435673804156
    mean_drag_N: 0.026292127893286582
    lift_to_drag: 1.812884514101355
    lift_coefficient: 1.3334186767871563
    aero_power_W: 0.18074002853126486
    damping_power_W: 0.0018046889412674993
    input_power_W: 0.1825249980899668
    rotation_amplitude_deg: 68.37372901014416
    alpha_midstroke_deg: 24.794066292561062
    flip_phase_deg: -17.28893500547294
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.2185809668293883, 0.1216394875165567]
    - [0.2185809668293883, -0.1216394875165567]
    - [0.0006516553673909386, 0.0]
    - [2.1413235715082276e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010803661291280453}
  stable: true
  collocation_multipliers:
  - [0.2185809668293883, 0.1216394875165567]
  - [0.2185809668293883, -0.1216394875165567]
  - [0.0006516553673909386, 0.0]
  - [2.1413235715082276e-09, 0.0]
  arclength: 15.077746942360791
  newton_iterations: 5
- parameter: 9.129050956168372
  frequency_hz: 9.12905095617
  initial_state: [0.8097602587004851, -1.1380901442058768, 72.81876023614169, 6.865169182419617]
  metrics:
    stroke_amplitude_deg: 90.33050396881045
    mean_lift_N: 0.04777743303442941
    mean_lift_gf: 4.871942307967492
    mean_drag_N: 0.02633137591217633
    lift_to_drag: 1.8144677738748871
    lift_coefficient: 1.3329542837750052
    aero_power_W: 0.18127409174379533
    damping_power_W: 0.001806234494454817
    input_power_W: 0.18311079292659482
    rotation_amplitude_deg: 68.37717183386734
    alpha_midstroke_deg: 24.759272710893534
    flip_phase_deg: -17.305489520366766
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.6438290719370342, 0.0]
    - [0.1544460342846976, 0.0]
    - [0.009017249224710212, 0.0]
    - [9.681687687757571e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00016638390265116877}
  stable: true
  collocation_multipliers:
  - [0.6438290719370342, 0.0]
  - [0.1544460342846976, 0.0]
  - [0.009017249224710212, 0.0]
  - [9.681687687757571e-11, 0.0]
  arclength: 15.123596645767687
  newton_iterations: 6
- parameter: 9.131940319543531
  frequency_hz: 9.13194031954
  initial_state: [0.8076559312507222, -1.138375068403315, 72.92532801405103, 6.189869106609352]
  metrics:
    stroke_amplitude_deg: 90.3393164470491
    mean_lift_N: 0.04782214968782657
    mean_lift_gf: 4.876502137613412
    mean_drag_N: 0.026367390201883868
    lift_to_drag: 1.8136853636887365
    lift_coefficient: 1.333097568365734
    aero_power_W: 0.1816227758901488
    damping_power_W: 0.0018098935368823295
    input_power_W: 0.18341782222587538
    rotation_amplitude_deg: 68.38701441213784
    alpha_midstroke_deg: 24.78689297306251
    flip_phase_deg: -17.308724765397503
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.033736755654786406, 0.14628587605714605]
    - [0.033736755654786406, -0.14628587605714605]
    - [0.0004946670391910901, 0.0]
    - [7.363700132172895e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.09474290751609e-05}
  stable: true
  collocation_multipliers:
  - [0.033736755654786406, 0.14628587605714605]
  - [0.033736755654786406, -0.14628587605714605]
  - [0.0004946670391910901, 0.0]
  - [7.363700132172895e-09, 0.0]
  arclength: 15.169446349174583
  newton_iterations: 7
- parameter: 9.135868691057714
  frequency_hz: 9.13586869106
  initial_state: [0.8060514446932484, -1.1385311358187862, 73.03538916794133, 5.732342000591755]
  metrics:
    stroke_amplitude_deg: 90.36477050240251
    mean_lift_N: 0.04788513179019101
    mean_lift_gf: 4.882924524704258
    mean_drag_N: 0.0263947476867967
    lift_to_drag: 1.8141916853459572
    lift_coefficient: 1.3329543016030667
    aero_power_W: 0.1819529103195896
    damping_power_W: 0.0018113152975233048
    input_power_W: 0.18376414747349784
    rotation_amplitude_deg: 68.38504505609397
    alpha_midstroke_deg: 24.778043132437734
    flip_phase_deg: -17.315783330695854
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.43880023808135726, 0.0]
    - [0.18688224904685213, 0.0]
    - [0.0029606197999215603, 0.0]
    - [3.581074869089811e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.252386340784027e-07}
  stable: true
  collocation_multipliers:
  - [0.43880023808135726, 0.0]
  - [0.18688224904685213, 0.0]
  - [0.0029606197999215603, 0.0]
  - [3.581074869089811e-10, 0.0]
  arclength: 15.196956171218721
  newton_iterations: 5
- parameter: 9.138438367334667
  frequency_hz: 9.13843836733
  initial_state: [0.804447423806865, -1.1386979755691118, 73.12412287210967, 5.1164297006873625]
  metrics:
    stroke_amplitude_deg: 90.37577813927626
    mean_lift_N: 0.04792547166241826
    mean_lift_gf: 4.887038046878216
    mean_drag_N: 0.026421631220163087
    lift_to_drag: 1.8138725524957366
    lift_coefficient: 1.3330022833566857
    aero_power_W: 0.18223182202077604
    damping_power_W: 0.0018137726519460036
    input_power_W: 0.1840226770877627
    rotation_amplitude_deg: 68.39056634951635
    alpha_midstroke_deg: 24.778440637300093
    flip_phase_deg: -17.31931797312909
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.04946318241368995, 0.15283604857181235]
    - [0.04946318241368995, -0.15283604857181235]
    - [0.0001332811134839623, 0.0]
    - [2.3915810377571666e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012453674363404623}
  stable: true
  collocation_multipliers:
  - [0.04946318241368995, 0.15283604857181235]
  - [0.04946318241368995, -0.15283604857181235]
  - [0.0001332811134839623, 0.0]
  - [2.3915810377571666e-08, 0.0]
  arclength: 15.2327189398761
  newton_iterations: 6
- parameter: 9.143677081797087
  frequency_hz: 9.1436770818
  initial_state: [0.8028014447957493, -1.1387398409816674, 73.2572621289769, 4.985551192064944]
  metrics:
    stroke_amplitude_deg: 90.4181188247329
    mean_lift_N: 0.04801187625184762
    mean_lift_gf: 4.895848862949898
    mean_drag_N: 0.026450671705856806
    lift_to_drag: 1.8151477129110734
    lift_coefficient: 1.3326268358730053
    aero_power_W: 0.18263258879508956
    damping_power_W: 0.0018147303866985621
    input_power_W: 0.18446798164050487
    rotation_amplitude_deg: 68.38908153283879
    alpha_midstroke_deg: 24.79522139016664
    flip_phase_deg: -17.332225560416493
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.5089770629301141, 0.0]
    - [0.1728122444275901, 0.0]
    - [0.003456634869930437, 0.0]
    - [2.744604021277295e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011201108470421517}
  stable: true
  collocation_multipliers:
  - [0.5089770629301141, 0.0]
  - [0.1728122444275901, 0.0]
  - [0.003456634869930437, 0.0]
  - [2.744604021277295e-10, 0.0]
  arclength: 15.26848170853348
  newton_iterations: 5
- parameter: 9.147199909195226
  frequency_hz: 9.1471999092
  initial_state: [0.8006863167098937, -1.1389133172918493, 73.37629949420823, 4.115791182491108]
  metrics:
    stroke_amplitude_deg: 90.43376567910087
    mean_lift_N: 0.04806714860881037
    mean_lift_gf: 4.9014850748023395
    mean_drag_N: 0.02648623050679884
    lift_to_drag: 1.814797639719697
    lift_coefficient: 1.3326722651308547
    aero_power_W: 0.18300483705661383
    damping_power_W: 0.0018179252416092855
    input_power_W: 0.1848159908691006
    rotation_amplitude_deg: 68.39533862301586
    alpha_midstroke_deg: 24.75727784730204
    flip_phase_deg: -17.337551546560615
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.05150885692664629, 0.15411164689263848]
    - [0.05150885692664629, -0.15411164689263848]
    - [5.891116155811302e-05, 0.0]
    - [5.508890037061749e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.663876210419151e-05}
  stable: true
  collocation_multipliers:
  - [0.05150885692664629, 0.15411164689263848]
  - [0.05150885692664629, -0.15411164689263848]
  - [5.891116155811302e-05, 0.0]
  - [5.508890037061749e-08, 0.0]
  arclength: 15.314973307788074
  newton_iterations: 5
- parameter: 9.154287971017036
  frequency_hz: 9.15428797102
  initial_state: [0.7973887287579656, -1.139095759838538, 73.58859290055325, 2.870191571937826]
  metrics:
    stroke_amplitude_deg: 90.47633685892862
    mean_lift_N: 0.04818020906521203
    mean_lift_gf: 4.913014032846286
    mean_drag_N: 0.02654109963089597
    lift_to_drag: 1.815305685719457
    lift_coefficient: 1.3324842775666519
    aero_power_W: 0.18364639937852947
    damping_power_W: 0.0018216241322171884
    input_power_W: 0.18546537260622267
    rotation_amplitude_deg: 68.39839295433538
    alpha_midstroke_deg: 24.794825468435928
    flip_phase_deg: -17.350483175985286
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.00047808802159777716, 0.12953480948584864]
    - [0.00047808802159777716, -0.12953480948584864]
    - [0.0045332417165231285, 0.0]
    - [1.1129046125956014e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.4293258556774271e-05}
  stable: true
  collocation_multipliers:
  - [0.00047808802159777716, 0.12953480948584864]
  - [0.00047808802159777716, -0.12953480948584864]
  - [0.0045332417165231285, 0.0]
  - [1.1129046125956014e-09, 0.0]
  arclength: 15.375412386819045
  newton_iterations: 6
- parameter: 9.164642668178567
  frequency_hz: 9.16464266818
  initial_state: [0.7928226188777655, -1.1392230201638807, 73.88976946514875, 1.443588370285869]
  metrics:
    stroke_amplitude_deg: 90.54320050507326
    mean_lift_N: 0.048346733776574335
    mean_lift_gf: 4.929994827650047
    mean_drag_N: 0.026619255480154497
    lift_to_drag: 1.8162316302429407
    lift_coefficient: 1.3321003856556368
    aero_power_W: 0.18456747068275367
    damping_power_W: 0.0018267620456760532
    input_power_W: 0.18640681334107329
    rotation_amplitude_deg: 68.406665942578
    alpha_midstroke_deg: 24.7926299534377
    flip_phase_deg: -17.37258275603704
    flip_duration: 0.133
    floquet_multipliers:
    - [0.2551019397404295, 0.06607309754055438]
    - [0.2551019397404295, -0.06607309754055438]
    - [0.001517775695082698, 0.0]
    - [7.561738710778183e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.74900901853977e-05}
  stable: true
  collocation_multipliers:
  - [0.2551019397404295, 0.06607309754055438]
  - [0.2551019397404295, -0.06607309754055438]
  - [0.001517775695082698, 0.0]
  - [7.561738710778183e-10, 0.0]
  arclength: 15.435851465850016
  newton_iterations: 6
- parameter: 9.17201915186749
  frequency_hz: 9.17201915187
  initial_state: [0.7899009356548513, -1.13926558272541, 74.09408866249917, 0.6552488417746564]
  metrics:
    stroke_amplitude_deg: 90.59480312785506
    mean_lift_N: 0.04846591443484197
    mean_lift_gf: 4.942147872600936
    mean_drag_N: 0.026667759616925316
    lift_to_drag: 1.8173973041245632
    lift_coefficient: 1.3317187224605613
    aero_power_W: 0.1851871954396119
    damping_power_W: 0.0018295222423934019
    input_power_W: 0.18706021593695532
    rotation_amplitude_deg: 68.40833838175426
    alpha_midstroke_deg: 24.79419770694712
    flip_phase_deg: -17.38952947783634
    flip_duration: 0.133
    floquet_multipliers:
    - [0.16962072697579628, 0.1477485922762866]
    - [0.16962072697579628, -0.1477485922762866]
    - [0.0008847840557946687, 0.0]
    - [1.8049495171107328e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00023253611000148607}
  stable: true
  collocation_multipliers:
  - [0.16962072697579628, 0.1477485922762866]
  - [0.16962072697579628, -0.1477485922762866]
  - [0.0008847840557946687, 0.0]
  - [1.8049495171107328e-09, 0.0]
  arclength: 15.496290544880987
  newton_iterations: 6
- parameter: 9.175295968395462
  frequency_hz: 9.1752959684
  initial_state: [0.7871519113731986, -1.139238075426998, 74.22781007707546, -1.3625807384303332]
  metrics:
    stroke_amplitude_deg: 90.5962058884474
    mean_lift_N: 0.04851314026590216
    mean_lift_gf: 4.946963567161279
    mean_drag_N: 0.026712075928712616
    lift_to_drag: 1.816150133571451
    lift_coefficient: 1.3320231539741805
    aero_power_W: 0.1855964765687595
    damping_power_W: 0.001834137394689958
    input_power_W: 0.1874067832753824
    rotation_amplitude_deg: 68.42042212825086
    alpha_midstroke_deg: 24.75332660404201
    flip_phase_deg: -17.389111373420054
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.014791979761595842, 0.13103932459967157]
    - [0.014791979761595842, -0.13103932459967157]
    - [0.0030794219380497105, 0.0]
    - [1.5489305143762246e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012716022147410606}
  stable: true
  collocation_multipliers:
  - [0.014791979761595842, 0.13103932459967157]
  - [0.014791979761595842, -0.13103932459967157]
  - [0.0030794219380497105, 0.0]
  - [1.5489305143762246e-09, 0.0]
  arclength: 15.556729623911957
  newton_iterations: 5
- parameter: 9.186964975930042
  frequency_hz: 9.18696497593
  initial_state: [0.7827307042060611, -1.139221360123167, 74.54187913469877, -2.0222715542976837]
  metrics:
    stroke_amplitude_deg: 90.68269182088044
    mean_lift_N: 0.048703060005543815
    mean_lift_gf: 4.966329990928994
    mean_drag_N: 0.026786092877552757
    lift_to_drag: 1.8182218746190446
    lift_coefficient: 1.3312998775453864
    aero_power_W: 0.18655852047367197
    damping_power_W: 0.0018380119636531023
    input_power_W: 0.18843864935107513
    rotation_amplitude_deg: 68.42109422526295
    alpha_midstroke_deg: 24.757909270904623
    flip_phase_deg: -17.419678063501717
    flip_duration: 0.133
    floquet_multipliers:
    - [0.46562008381666764, 0.0]
    - [0.17430099981064726, 0.0]
    - [0.00744116929569332, 0.0]
    - [1.3755151708384995e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0002235046467117774}
  stable: true
  collocation_multipliers:
  - [0.46562008381666764, 0.0]
  - [0.17430099981064726, 0.0]
  - [0.00744116929569332, 0.0]
  - [1.3755151708384995e-10, 0.0]
  arclength: 15.63530042665222
  newton_iterations: 6
- parameter: 9.193514815990103
  frequency_hz: 9.19351481599
  initial_state: [0.7790235066017354, -1.139014265488557, 74.75085157954707, -3.945855433472098]
  metrics:
    stroke_amplitude_deg: 90.71025374238728
    mean_lift_N: 0.048803374634741256
    mean_lift_gf: 4.976559236308144
    mean_drag_N: 0.026845568971928316
    lift_to_drag: 1.8179303514026326
    lift_coefficient: 1.331332397138226
    aero_power_W: 0.1871976366593411
    damping_power_W: 0.0018427474649637592
    input_power_W: 0.18905348997398846
    rotation_amplitude_deg: 68.42836469908761
    alpha_midstroke_deg: 24.77889971763888
    flip_phase_deg: -17.42785095880931
    flip_duration: 0.133
    floquet_multipliers:
    - [0.3819092021969655, 0.0]
    - [0.19118458964433302, 0.0]
    - [0.008699463894277622, 0.0]
    - [1.251189889001241e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.932350037758316e-05}
  stable: true
  collocation_multipliers:
  - [0.3819092021969655, 0.0]
  - [0.19118458964433302, 0.0]
  - [0.008699463894277622, 0.0]
  - [1.251189889001241e-10, 0.0]
  arclength: 15.713871229392483
  newton_iterations: 6
- parameter: 9.195820638941308
  frequency_hz: 9.19582063894
  initial_state: [0.7772485313997206, -1.1388459636475743, 74.83613774712414, -4.900490802024183]
  metrics:
    stroke_amplitude_deg: 90.71424754314027
    mean_lift_N: 0.04883714476543223
    mean_lift_gf: 4.98000283128614
    mean_drag_N: 0.026874106688642728
    lift_to_drag: 1.817256488978341
    lift_coefficient: 1.331468350280037
    aero_power_W: 0.18747193597292347
    damping_power_W: 0.0018456563335466061
    input_power_W: 0.18929214823755175
    rotation_amplitude_deg: 68.43481862825155
    alpha_midstroke_deg: 24.79272633529947
    flip_phase_deg: -17.42906533641835
    flip_duration: 0.133
    floquet_multipliers:
    - [0.1305057645306103, 0.15695951475293887]
    - [0.1305057645306103, -0.15695951475293887]
    - [0.00023759645164848984, 0.0]
    - [8.101307521518117e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013441692724832895}
  stable: true
  collocation_multipliers:
  - [0.1305057645306103, 0.15695951475293887]
  - [0.1305057645306103, -0.15695951475293887]
  - [0.00023759645164848984, 0.0]
  - [8.101307521518117e-09, 0.0]
  arclength: 15.753156630762614
  newton_iterations: 5
- parameter: 9.201800236567202
  frequency_hz: 9.20180023657
  initial_state: [0.7748735004581839, -1.138723713588299, 74.99639325599775, -5.486005843002962]
  metrics:
    stroke_amplitude_deg: 90.75405414477366
    mean_lift_N: 0.04893266076134896
    mean_lift_gf: 4.989742752249643
    mean_drag_N: 0.02691176721348855
    lift_to_drag: 1.8182626348232989
    lift_coefficient: 1.3311706430187202
    aero_power_W: 0.1879608268616815
    damping_power_W: 0.0018476323212409506
    input_power_W: 0.18981317201974776
    rotation_amplitude_deg: 68.43398433652503
    alpha_midstroke_deg: 24.789148955183965
    flip_phase_deg: -17.4421990934019
    flip_duration: 0.133
    floquet_multipliers:
    - [0.5094616611367426, 0.0]
    - [0.16073926567278085, 0.0]
    - [0.013705237195332365, 0.0]
    - [6.067685375081441e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.4828818649207614e-05}
  stable: true
  collocation_multipliers:
  - [0.5094616611367426, 0.0]
  - [0.16073926567278085, 0.0]
  - [0.013705237195332365, 0.0]
  - [6.067685375081441e-11, 0.0]
  arclength: 15.804227652543785
  newton_iterations: 4
- parameter: 9.204152229003064
  frequency_hz: 9.204152229
  initial_state: [0.7732815595508694, -1.1385460469749964, 75.07497459895413, -6.137168456768609]
  metrics:
    stroke_amplitude_deg: 90.76092169061296
    mean_lift_N: 0.04896774863279009
    mean_lift_gf: 4.993320719388383
    mean_drag_N: 0.026937238266057078
    lift_to_drag: 1.817845918320925
    lift_coefficient: 1.331242969808517
    aero_power_W: 0.18821892256816997
    damping_power_W: 0.0018501200646046183
    input_power_W: 0.19004587504597004
    rotation_amplitude_deg: 68.44339636385756
    alpha_midstroke_deg: 24.791542741373046
    flip_phase_deg: -17.44469134810907
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.022931160029911177, 0.14026466602354412]
    - [0.022931160029911177, -0.14026466602354412]
    - [0.0020982992886079336, 0.0]
    - [1.9159382779188348e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012190523366499936}
  stable: true
  collocation_multipliers:
  - [0.022931160029911177, 0.14026466602354412]
  - [0.022931160029911177, -0.14026466602354412]
  - [0.0020982992886079336, 0.0]
  - [1.9159382779188348e-09, 0.0]
  arclength: 15.837423816701547
  newton_iterations: 7
- parameter: 9.207386793736584
  frequency_hz: 9.20738679374
  initial_state: [0.7724152266226539, -1.1385842087874232, 75.15154829334445, -6.032814373554165]
  metrics:
    stroke_amplitude_deg: 90.78929547873669
    mean_lift_N: 0.049021273142924274
    mean_lift_gf: 4.9987787004659365
    mean_drag_N: 0.026951495836132967
    lift_to_drag: 1.8188702193368835
    lift_coefficient: 1.330929617698904
    aero_power_W: 0.1884459589268208
    damping_power_W: 0.001850190834365446
    input_power_W: 0.1903146164729298
    rotation_amplitude_deg: 68.43763751830161
    alpha_midstroke_deg: 24.787755267447206
    flip_phase_deg: -17.454814843031397
    flip_duration: 0.133
    floquet_multipliers:
    - [0.19063078134258254, 0.1312646117837495]
    - [0.19063078134258254, -0.1312646117837495]
    - [0.0038251686711245044, 0.0]
    - [3.9034797076677084e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.703254582218561e-05}
  stable: true
  collocation_multipliers:
  - [0.19063078134258254, 0.1312646117837495]
  - [0.19063078134258254, -0.1312646117837495]
  - [0.0038251686711245044, 0.0]
  - [3.9034797076677084e-10, 0.0]
  arclength: 15.857341515196204
  newton_iterations: 4
- parameter: 9.208664235550035
  frequency_hz: 9.20866423555
  initial_state: [0.7712668307645382, -1.1383994348410904, 75.20022757435956, -6.601896963300016]
  metrics:
    stroke_amplitude_deg: 90.78843372982945
    mean_lift_N: 0.049038858612791926
    mean_lift_gf: 5.000571919339624
    mean_drag_N: 0.026969716320298598
    lift_to_drag: 1.8182934529379204
    lift_coefficient: 1.3310629674900227
    aero_power_W: 0.1886080359102752
    damping_power_W: 0.0018520514196520978
    input_power_W: 0.19045014076166106
    rotation_amplitude_deg: 68.44037132077506
    alpha_midstroke_deg: 24.783632920947312
    flip_phase_deg: -17.4540253312954
    flip_duration: 0.133
    floquet_multipliers:
    - [0.23552836566086421, 0.09158080946090066]
    - [0.23552836566086421, -0.09158080946090066]
    - [0.001961078355874377, 0.0]
    - [6.375317768445537e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.222662596339908e-05}
  stable: true
  collocation_multipliers:
  - [0.23552836566086421, 0.09158080946090066]
  - [0.23552836566086421, -0.09158080946090066]
  - [0.001961078355874377, 0.0]
  - [6.375317768445537e-10, 0.0]
  arclength: 15.883234523239258
  newton_iterations: 4
- parameter: 9.213860498390408
  frequency_hz: 9.21386049839
  initial_state: [0.7695748373589083, -1.1384254028574239, 75.33050739907688, -6.554558010894173]
  metrics:
    stroke_amplitude_deg: 90.83096492048074
    mean_lift_N: 0.049124238234219
    mean_lift_gf: 5.0092782177623345
    mean_drag_N: 0.02699648703663276
    lift_to_drag: 1.8196529854999315
    lift_coefficient: 1.3306299035365956
    aero_power_W: 0.18900906161916575
    damping_power_W: 0.0018531729462134027
    input_power_W: 0.19089754036604348
    rotation_amplitude_deg: 68.4390634452014
    alpha_midstroke_deg: 24.788552294926063
    flip_phase_deg: -17.470092382230007
    flip_duration: 0.133
    floquet_multipliers:
    - [-0.0013774477190318987, 0.13307971773398075]
    - [-0.0013774477190318987, -0.13307971773398075]
    - [0.006639894975590876, 0.0]
    - [6.866578136792109e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001849463361163492}
  stable: true
  collocation_multipliers:
  - [-0.0013774477190318987, 0.13307971773398075]
  - [-0.0013774477190318987, -0.13307971773398075]
  - [0.006639894975590876, 0.0]
  - [6.866578136792109e-10, 0.0]
  arclength: 15.916895433695228
  newton_iterations: 6
- parameter: 9.21960081902418
  frequency_hz: 9.21960081902
  initial_state: [0.76599217725203, -1.1379019286120022, 75.50655138259997, -7.677614285139876]
  metrics:
    stroke_amplitude_deg: 90.84886573201194
    mean_lift_N: 0.04920968332853676
    mean_lift_gf: 5.017991192561859
    mean_drag_N: 0.02705239148855565
    lift_to_drag: 1.8190511308160913
    lift_coefficient: 1.3307604554150458
    aero_power_W: 0.18959106169312134
    damping_power_W: 0.0018580136658695613
    input_power_W: 0.19144090368145467
    rotation_amplitude_deg: 68.45114155929241
    alpha_midstroke_deg: 24.75719499087027
    flip_phase_deg: -17.475087495168186
    flip_duration: 0.133
    floquet_multipliers:
    - [0.03498806452965668, 0.14602960634649798]
    - [0.03498806452965668, -0.14602960634649798]
    - [0.0012964390718843222, 0.0]
    - [2.739297151111833e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.268511785671253e-05}
  stable: true
  collocation_multipliers:
  - [0.03498806452965668, 0.14602960634649798]
  - [0.03498806452965668, -0.14602960634649798]
  - [0.0012964390718843222, 0.0]
  - [2.739297151111833e-09, 0.0]
  arclength: 15.950556344151197
  newton_iterations: 8
- parameter: 9.222347412467238
  frequency_hz: 9.22234741247
  initial_state: [0.764893003292354, -1.1378448422796268, 75.5787946247882, -7.767929532798228]
  metrics:
    stroke_amplitude_deg: 90.86770170534447
    mean_lift_N: 0.04925367644566814
    mean_lift_gf: 5.02247724204169
    mean_drag_N: 0.02707021224024945
    lift_to_drag: 1.819478769081652
    lift_coefficient: 1.3306050891292218
    aero_power_W: 0.18981610937640062
    damping_power_W: 0.001858901110808179
    input_power_W: 0.19168295093000184
    rotation_amplitude_deg: 68.44991832711742
    alpha_midstroke_deg: 24.776060520882282
    flip_phase_deg: -17.481926518738724
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.293475477216444, 0.0]
    - [0.23470805201283282, 0.0]
    - [0.004692900974906563, 0.0]
    - [2.41179182780362e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.142487766660568e-05}
  stable: true
  collocation_multipliers:
  - [0.293475477216444, 0.0]
  - [0.23470805201283282, 0.0]
  - [0.004692900974906563, 0.0]
  - [2.41179182780362e-10, 0.0]
  arclength: 15.970752890424778
  newton_iterations: 5
- parameter: 9.22379340241943
  frequency_hz: 9.22379340242
  initial_state: [0.7637161039554355, -1.1376580310835362, 75.62774147993618, -8.004297267869799]
  metrics:
    stroke_amplitude_deg: 90.86926095149526
    mean_lift_N: 0.04927441267872091
    mean_lift_gf: 5.0245917493456895
    mean_drag_N: 0.027088551580916706
    lift_to_drag: 1.8190124537124996
    lift_coefficient: 1.3307022829330866
    aero_power_W: 0.18998897561416
    damping_power_W: 0.0018607596777493935
    input_power_W: 0.1918335969355615
    rotation_amplitude_deg: 68.45057714270791
    alpha_midstroke_deg: 24.764285279046128
    flip_phase_deg: -17.48266147938831
    flip_duration: 0.133
    floquet_multipliers:
    - [0.22619214553841271, 0.09741390175424361]
    - [0.22619214553841271, -0.09741390175424361]
    - [0.004859994877695259, 0.0]
    - [2.658954418368796e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.412685059180368e-05}
  stable: true
  collocation_multipliers:
  - [0.22619214553841271, 0.09741390175424361]
  - [0.22619214553841271, -0.09741390175424361]
  - [0.004859994877695259, 0.0]
  - [2.658954418368796e-10, 0.0]
  arclength: 15.997008400580434
  newton_iterations: 4
- parameter: 9.229672986731472
  frequency_hz: 9.22967298673
  initial_state: [0.7619094052220904, -1.137661554658975, 75.77075504940001, -8.008209251218265]
  metrics:
    stroke_amplitude_deg: 90.91673863843259
    mean_lift_N: 0.049370239688403705
    mean_lift_gf: 5.034363384887164
    mean_drag_N: 0.027116719524877663
    lift_to_drag: 1.8206567960077185
    lift_coefficient: 1.3302016501158245
    aero_power_W: 0.19042458699364112
    damping_power_W: 0.0018616128406728056
    input_power_W: 0.1923274860300272
    rotation_amplitude_deg: 68.45161542590026
    alpha_midstroke_deg: 24.773799238561622
    flip_phase_deg: -17.49978125878221
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.40031928313114595, 0.0]
    - [0.18260954092813883, 0.0]
    - [0.013114030842531793, 0.0]
    - [8.012408064697621e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00021466612269253535}
  stable: true
  collocation_multipliers:
  - [0.40031928313114595, 0.0]
  - [0.18260954092813883, 0.0]
  - [0.013114030842531793, 0.0]
  - [8.012408064697621e-11, 0.0]
  arclength: 16.031140563782788
  newton_iterations: 7
- parameter: 9.23037098421294
  frequency_hz: 9.23037098421
  initial_state: [0.7610461946874321, -1.13743168504288, 75.79694275793423, -8.212494365422636]
  metrics:
    stroke_amplitude_deg: 90.91155600221089
    mean_lift_N: 0.04937846466175316
    mean_lift_gf: 5.0352020987547395
    mean_drag_N: 0.027129615703386224
    lift_to_drag: 1.820094512270954
    lift_coefficient: 1.3303737235586908
    aero_power_W: 0.1905274697555322
    damping_power_W: 0.0018630275989781546
    input_power_W: 0.1924050066361345
    rotation_amplitude_deg: 68.45400435900642
    alpha_midstroke_deg: 24.76751901392336
    flip_phase_deg: -17.49707221278769
    flip_duration: 0.133
    floquet_multipliers:
    - [0.4514280634084586, 0.0]
    - [0.17552190428472558, 0.0]
    - [0.005314315026997066, 0.0]
    - [1.7584058602671925e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.541010433051292e-05}
  stable: true
  collocation_multipliers:
  - [0.4514280634084586, 0.0]
  - [0.17552190428472558, 0.0]
  - [0.005314315026997066, 0.0]
  - [1.7584058602671925e-10, 0.0]
  arclength: 16.0516198617042
  newton_iterations: 4
- parameter: 9.231348404085313
  frequency_hz: 9.23134840409
  initial_state: [0.7599057005005742, -1.1371842229520026, 75.8329337751674, -8.336630632983674]
  metrics:
    stroke_amplitude_deg: 90.90682516707469
    mean_lift_N: 0.04939053049239458
    mean_lift_gf: 5.036432471067549
    mean_drag_N: 0.0271474973903518
    lift_to_drag: 1.8193400954132861
    lift_coefficient: 1.3305555053168792
    aero_power_W: 0.19067490638242418
    damping_power_W: 0.0018651305071759692
    input_power_W: 0.19251636679631584
    rotation_amplitude_deg: 68.46033871108982
    alpha_midstroke_deg: 24.76659480285657
    flip_phase_deg: -17.495341549332014
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.4362569493652287, 0.0]
    - [0.17619935750824559, 0.0]
    - [0.008180536391341297, 0.0]
    - [1.26262013487166e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012295106996981832}
  stable: true
  collocation_multipliers:
  - [0.4362569493652287, 0.0]
  - [0.17619935750824559, 0.0]
  - [0.008180536391341297, 0.0]
  - [1.26262013487166e-10, 0.0]
  arclength: 16.078242949002036
  newton_iterations: 4
- parameter: 9.236516470583492
  frequency_hz: 9.23651647058
  initial_state: [0.7579780144102939, -1.137126241778031, 75.96473092019987, -8.345935243196793]
  metrics:
    stroke_amplitude_deg: 90.94463084362984
    mean_lift_N: 0.049473700946501636
    mean_lift_gf: 5.044913497116919
    mean_drag_N: 0.0271779287561719
    lift_to_drag: 1.8203631847870871
    lift_coefficient: 1.3301984083306513
    aero_power_W: 0.1910881835879404
    damping_power_W: 0.0018666092038569736
    input_power_W: 0.19296660575347785
    rotation_amplitude_deg: 68.4601552355957
    alpha_midstroke_deg: 24.789672352381604
    flip_phase_deg: -17.509597426020633
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.2514139867504335, 0.05260080834349465]
    - [0.2514139867504335, -0.05260080834349465]
    - [0.004437565808378545, 0.0]
    - [2.600578369945292e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.121764765636953e-05}
  stable: true
  collocation_multipliers:
  - [0.2514139867504335, 0.05260080834349465]
  - [0.2514139867504335, -0.05260080834349465]
  - [0.004437565808378545, 0.0]
  - [2.600578369945292e-10, 0.0]
  arclength: 16.11285296248922
  newton_iterations: 6
- parameter: 9.238461508576238
  frequency_hz: 9.23846150858
  initial_state: [0.7564228301136751, -1.136826081147048, 76.02321382972481, -8.344068877835848]
  metrics:
    stroke_amplitude_deg: 90.94542891392929
    mean_lift_N: 0.049500758196602504
    mean_lift_gf: 5.047672568777565
    mean_drag_N: 0.027201610428248348
    lift_to_drag: 1.819773072891189
    lift_coefficient: 1.3303421882488073
    aero_power_W: 0.1913116259762114
    damping_power_W: 0.0018689284069772754
    input_power_W: 0.19316098258448225
    rotation_amplitude_deg: 68.46284403662908
    alpha_midstroke_deg: 24.742300375970682
    flip_phase_deg: -17.509457993244375
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.15963511665345925, 0.1399496840479749]
    - [0.15963511665345925, -0.1399496840479749]
    - [0.004435441432308834, 0.0]
    - [3.625488512227568e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010132376862324428}
  stable: true
  collocation_multipliers:
  - [0.15963511665345925, 0.1399496840479749]
  - [0.15963511665345925, -0.1399496840479749]
  - [0.004435441432308834, 0.0]
  - [3.625488512227568e-10, 0.0]
  arclength: 16.147462975976406
  newton_iterations: 4
- parameter: 9.244395644723989
  frequency_hz: 9.24439564472
  initial_state: [0.7542394235125237, -1.1367042375481593, 76.169946788616, -8.290199909919947]
  metrics:
    stroke_amplitude_deg: 90.98719191927529
    mean_lift_N: 0.049595676612472675
    mean_lift_gf: 5.057351553534864
    mean_drag_N: 0.027234541048116394
    lift_to_drag: 1.821057917768834
    lift_coefficient: 1.3299607321492264
    aero_power_W: 0.1917750697984144
    damping_power_W: 0.0018704086041024658
    input_power_W: 0.19366894861106138
    rotation_amplitude_deg: 68.46346751185587
    alpha_midstroke_deg: 24.778101081210295
    flip_phase_deg: -17.524263002498035
    flip_duration: 0.133
    floquet_multipliers:
    - [0.40180300735792773, 0.0]
    - [0.18526183015689124, 0.0]
    - [0.005744821571459621, 0.0]
    - [1.7617480738214593e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012118725646429685}
  stable: true
  collocation_multipliers:
  - [0.40180300735792773, 0.0]
  - [0.18526183015689124, 0.0]
  - [0.005744821571459621, 0.0]
  - [1.7617480738214593e-10, 0.0]
  arclength: 16.19245599350975
  newton_iterations: 5
- parameter: 9.24995704044192
  frequency_hz: 9.24995704044
  initial_state: [0.7513705796687352, -1.136411068980749, 76.31765480867101, -8.069696427017025]
  metrics:
    stroke_amplitude_deg: 91.01536771601519
    mean_lift_N: 0.04968092802054446
    mean_lift_gf: 5.066044777833864
    mean_drag_N: 0.02727925308822246
    lift_to_drag: 1.8211982512818028
    lift_coefficient: 1.3298216013618416
    aero_power_W: 0.1922900322119564
    damping_power_W: 0.0018739256478225513
    input_power_W: 0.19417782834391792
    rotation_amplitude_deg: 68.4692184728939
    alpha_midstroke_deg: 24.74091542009342
    flip_phase_deg: -17.535209471198936
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.14998667229430096, 0.14833039901889422]
    - [0.14998667229430096, -0.14833039901889422]
    - [0.001641224217062556, 0.0]
    - [1.0617389927101546e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.143186355140512e-05}
  stable: true
  collocation_multipliers:
  - [0.14998667229430096, 0.14833039901889422]
  - [0.14998667229430096, -0.14833039901889422]
  - [0.001641224217062556, 0.0]
  - [1.0617389927101546e-09, 0.0]
  arclength: 16.250946916303093
  newton_iterations: 5
- parameter: 9.257807153751632
  frequency_hz: 9.25780715375
  initial_state: [0.7477647042237621, -1.136052863313845, 76.51418454576796, -7.594481515749581]
  metrics:
    stroke_amplitude_deg: 91.0590307182432
    mean_lift_N: 0.04980251862978644
    mean_lift_gf: 5.078443569392855
    mean_drag_N: 0.027333000418326495
    lift_to_drag: 1.8220655569300166
    lift_coefficient: 1.3295405015445028
    aero_power_W: 0.19295948021649495
    damping_power_W: 0.0018773743789165726
    input_power_W: 0.1948704100957209
    rotation_amplitude_deg: 68.47188650690194
    alpha_midstroke_deg: 24.77662447211965
    flip_phase_deg: -17.55047969781267
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.23012661416176886, 0.08724646891571139]
    - [0.23012661416176886, -0.08724646891571139]
    - [0.005722863099634577, 0.0]
    - [2.1673441206005375e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001721939225811273}
  stable: true
  collocation_multipliers:
  - [0.23012661416176886, 0.08724646891571139]
  - [0.23012661416176886, -0.08724646891571139]
  - [0.005722863099634577, 0.0]
  - [2.1673441206005375e-10, 0.0]
  arclength: 16.32698511593444
  newton_iterations: 4
- parameter: 9.26563848986483
  frequency_hz: 9.26563848986
  initial_state: [0.7430880237927926, -1.1355361978416885, 76.71690899543, -6.4079317760150545]
  metrics:
    stroke_amplitude_deg: 91.08764555946964
    mean_lift_N: 0.04991878439592656
    mean_lift_gf: 5.090299378067593
    mean_drag_N: 0.02740396075527841
    lift_to_drag: 1.8215901285842946
    lift_coefficient: 1.3295568618211977
    aero_power_W: 0.19372050190698797
    damping_power_W: 0.0018832324147267589
    input_power_W: 0.195601306279287
    rotation_amplitude_deg: 68.48200806142377
    alpha_midstroke_deg: 24.754619843973448
    flip_phase_deg: -17.56190957524427
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.24550249687308073, 0.05229615439769236]
    - [0.24550249687308073, -0.05229615439769236]
    - [0.009753043593725107, 0.0]
    - [1.2518096144657724e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2413221945733865e-05}
  stable: true
  collocation_multipliers:
  - [0.24550249687308073, 0.05229615439769236]
  - [0.24550249687308073, -0.05229615439769236]
  - [0.009753043593725107, 0.0]
  - [1.2518096144657724e-10, 0.0]
  arclength: 16.425834775455193
  newton_iterations: 5
- parameter: 9.278765708396353
  frequency_hz: 9.2787657084
  initial_state: [0.7365899072445999, -1.1350940138105716, 77.03873511875848, -4.542130905056637]
  metrics:
    stroke_amplitude_deg: 91.15420811015007
    mean_lift_N: 0.05011880315482299
    mean_lift_gf: 5.110695615202235
    mean_drag_N: 0.02750082343335295
    lift_to_drag: 1.8224473633047291
    lift_coefficient: 1.3291665398212893
    aero_power_W: 0.19488020509568396
    damping_power_W: 0.0018902119287354932
    input_power_W: 0.19677382535743246
    rotation_amplitude_deg: 68.49126467159226
    alpha_midstroke_deg: 24.754833606481995
    flip_phase_deg: -17.587306906117366
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.21739352955640778, 0.10156874246894598]
    - [0.21739352955640778, -0.10156874246894598]
    - [0.005865983838446177, 0.0]
    - [2.1429813962434628e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7321069033507015e-05}
  stable: true
  collocation_multipliers:
  - [0.21739352955640778, 0.10156874246894598]
  - [0.21739352955640778, -0.10156874246894598]
  - [0.005865983838446177, 0.0]
  - [2.1429813962434628e-10, 0.0]
  arclength: 16.55433933283217
  newton_iterations: 6
- parameter: 9.290360151349027
  frequency_hz: 9.29036015135
  initial_state: [0.7303565581782531, -1.1348008017079214, 77.31696542707037, -2.0600338869257855]
  metrics:
    stroke_amplitude_deg: 91.20401264014754
    mean_lift_N: 0.050292219002047944
    mean_lift_gf: 5.128379110302493
    mean_drag_N: 0.027592823452564717
    lift_to_drag: 1.8226557745533412
    lift_coefficient: 1.3289859099619497
    aero_power_W: 0.19594163766900302
    damping_power_W: 0.0018975490182160395
    input_power_W: 0.197817551196481
    rotation_amplitude_deg: 68.50985440832778
    alpha_midstroke_deg: 24.766677015284564
    flip_phase_deg: -17.6064089145976
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.11314588967794809, 0.15289384808571238]
    - [0.11314588967794809, -0.15289384808571238]
    - [0.0005404188083047773, 0.0]
    - [3.6212360015966366e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010937093603269492}
  stable: true
  collocation_multipliers:
  - [0.11314588967794809, 0.15289384808571238]
  - [0.11314588967794809, -0.15289384808571238]
  - [0.0005404188083047773, 0.0]
  - [3.6212360015966366e-09, 0.0]
  arclength: 16.68284389020915
  newton_iterations: 6
- parameter: 9.303418463124565
  frequency_hz: 9.30341846312
  initial_state: [0.7240004678162116, -1.1347511470620706, 77.62713107239757, 0.3100655245761035]
  metrics:
    stroke_amplitude_deg: 91.26989570956285
    mean_lift_N: 0.05049028270287573
    mean_lift_gf: 5.148575986996143
    mean_drag_N: 0.02768416870295081
    lift_to_drag: 1.823796236926343
    lift_coefficient: 1.3285568822554976
    aero_power_W: 0.1970608475315355
    damping_power_W: 0.0019036602667144118
    input_power_W: 0.19896935090115797
    rotation_amplitude_deg: 68.50933979977695
    alpha_midstroke_deg: 24.75752180710653
    flip_phase_deg: -17.6319245865676
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.23717653703097108, 0.07509772975626257]
    - [0.23717653703097108, -0.07509772975626257]
    - [0.002769872231369717, 0.0]
    - [4.3130558095157006e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.434094942829399e-05}
  stable: true
  collocation_multipliers:
  - [0.23717653703097108, 0.07509772975626257]
  - [0.23717653703097108, -0.07509772975626257]
  - [0.002769872231369717, 0.0]
  - [4.3130558095157006e-10, 0.0]
  arclength: 16.811348447586127
  newton_iterations: 5
- parameter: 9.318625510438027
  frequency_hz: 9.31862551044
  initial_state: [0.7157116697208948, -1.1350569005740907, 77.98052268689644, 4.244493657974218]
  metrics:
    stroke_amplitude_deg: 91.32866107670799
    mean_lift_N: 0.05071329404333061
    mean_lift_gf: 5.171316814950122
    mean_drag_N: 0.027803187964086
    lift_to_drag: 1.824010041900163
    lift_coefficient: 1.328362150036835
    aero_power_W: 0.1984310193889656
    damping_power_W: 0.0019129471379248628
    input_power_W: 0.20031778427987684
    rotation_amplitude_deg: 68.52882875789673
    alpha_midstroke_deg: 24.782834740625663
    flip_phase_deg: -17.65410913236355
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.5998666207112359, 0.0]
    - [0.1444066373247715, 0.0]
    - [0.02719739678918809, 0.0]
    - [3.1333145352610276e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013070355738877028}
  stable: true
  collocation_multipliers:
  - [0.5998666207112359, 0.0]
  - [0.1444066373247715, 0.0]
  - [0.02719739678918809, 0.0]
  - [3.1333145352610276e-11, 0.0]
  arclength: 16.978404372176197
  newton_iterations: 6
- parameter: 9.339530242898944
  frequency_hz: 9.3395302429
  initial_state: [0.7055896356810109, -1.1357550971032522, 78.4845991588248, 7.285517274906479]
  metrics:
    stroke_amplitude_deg: 91.43360789490914
    mean_lift_N: 0.05102772914998853
    mean_lift_gf: 5.203380272568974
    mean_drag_N: 0.02794503113865241
    lift_to_drag: 1.826003660429245
    lift_coefficient: 1.3275687879581437
    aero_power_W: 0.20020204378964795
    damping_power_W: 0.0019226550619311912
    input_power_W: 0.2021457062508506
    rotation_amplitude_deg: 68.53559062584866
    alpha_midstroke_deg: 24.73412218885989
    flip_phase_deg: -17.697970536976236
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.2492509603357163, 0.019684750862563268]
    - [0.2492509603357163, -0.019684750862563268]
    - [0.010390858788642892, 0.0]
    - [1.0453496746469549e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010392206523241308}
  stable: true
  collocation_multipliers:
  - [0.2492509603357163, 0.019684750862563268]
  - [0.2492509603357163, -0.019684750862563268]
  - [0.010390858788642892, 0.0]
  - [1.0453496746469549e-10, 0.0]
  arclength: 17.145460296766267
  newton_iterations: 7
- parameter: 9.346877142937156
  frequency_hz: 9.34687714294
  initial_state: [0.7007406086470178, -1.1364655647606974, 78.6676469523473, 9.024968366757149]
  metrics:
    stroke_amplitude_deg: 91.4471388161909
    mean_lift_N: 0.051128525315404225
    mean_lift_gf: 5.213658620977013
    mean_drag_N: 0.02801311907484528
    lift_to_drag: 1.8251636020537143
    lift_coefficient: 1.3277078576413894
    aero_power_W: 0.2009162248828805
    damping_power_W: 0.001928731164932747
    input_power_W: 0.20281000112523517
    rotation_amplitude_deg: 68.54888513192998
    alpha_midstroke_deg: 24.732236809514028
    flip_phase_deg: -17.704267068182308
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.5311180192610645, 0.0]
    - [0.15641619475608065, 0.0]
    - [0.004790899266905285, 0.0]
    - [1.832792181319402e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00017235305154643054}
  stable: true
  collocation_multipliers:
  - [0.5311180192610645, 0.0]
  - [0.15641619475608065, 0.0]
  - [0.004790899266905285, 0.0]
  - [1.832792181319402e-10, 0.0]
  arclength: 17.245693851520308
  newton_iterations: 5
- parameter: 9.354305243377336
  frequency_hz: 9.35430524338
  initial_state: [0.6972839739124592, -1.1368034029437932, 78.85101480239508, 9.508964527821913]
  metrics:
    stroke_amplitude_deg: 91.48581786280174
    mean_lift_N: 0.051240129952593
    mean_lift_gf: 5.2250391267755045
    mean_drag_N: 0.02805987449264195
    lift_to_drag: 1.8260997555790754
    lift_coefficient: 1.327370522969786
    aero_power_W: 0.2015252668108839
    damping_power_W: 0.0019317052580712377
    input_power_W: 0.2034503737243022
    rotation_amplitude_deg: 68.55017963316709
    alpha_midstroke_deg: 24.749144774089416
    flip_phase_deg: -17.720678243623567
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.4335543099402793, 0.0]
    - [0.1702537475548287, 0.0]
    - [0.005655129214692744, 0.0]
    - [1.7434218695864303e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.243220708890896e-05}
  stable: true
  collocation_multipliers:
  - [0.4335543099402793, 0.0]
  - [0.1702537475548287, 0.0]
  - [0.005655129214692744, 0.0]
  - [1.7434218695864303e-10, 0.0]
  arclength: 17.310845662110435
  newton_iterations: 6
- parameter: 9.360472402199296
  frequency_hz: 9.3604724022
  initial_state: [0.6939899216403752, -1.137267145407491, 79.00656186657959, 9.961453695981147]
  metrics:
    stroke_amplitude_deg: 91.50958385659362
    mean_lift_N: 0.051329413920465486
    mean_lift_gf: 5.234143557735361
    mean_drag_N: 0.028105226492939575
    lift_to_drag: 1.826329844143407
    lift_coefficient: 1.3272421994839185
    aero_power_W: 0.2020587043455882
    damping_power_W: 0.001935007877522531
    input_power_W: 0.2039864315075478
    rotation_amplitude_deg: 68.55122047280246
    alpha_midstroke_deg: 24.727766460497115
    flip_phase_deg: -17.73051038351647
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.5966396134965324, 0.0]
    - [0.1479025433546853, 0.0]
    - [0.007710048530859292, 0.0]
    - [1.0620835094969182e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.56921561356844e-05}
  stable: true
  collocation_multipliers:
  - [0.5966396134965324, 0.0]
  - [0.1479025433546853, 0.0]
  - [0.007710048530859292, 0.0]
  - [1.0620835094969182e-10, 0.0]
  arclength: 17.37599747270056
  newton_iterations: 6
- parameter: 9.362674262705024
  frequency_hz: 9.36267426271
  initial_state: [0.6924234000098044, -1.137591178433846, 79.06551275967306, 10.123066995875062]
  metrics:
    stroke_amplitude_deg: 91.51045122322576
    mean_lift_N: 0.051358169392258804
    mean_lift_gf: 5.237075799815309
    mean_drag_N: 0.02812672520335798
    lift_to_drag: 1.825956239872791
    lift_coefficient: 1.32733603449229
    aero_power_W: 0.20227450802322489
    damping_power_W: 0.0019369687118674667
    input_power_W: 0.2041818222565395
    rotation_amplitude_deg: 68.55430670671774
    alpha_midstroke_deg: 24.73314768281372
    flip_phase_deg: -17.730959849411544
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.0327165673754891, 0.1432576148105935]
    - [0.0327165673754891, -0.1432576148105935]
    - [0.002811571286492375, 0.0]
    - [1.1941313498630953e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001452356445109846}
  stable: true
  collocation_multipliers:
  - [0.0327165673754891, 0.1432576148105935]
  - [0.0327165673754891, -0.1432576148105935]
  - [0.002811571286492375, 0.0]
  - [1.1941313498630953e-09, 0.0]
  arclength: 17.408573377995626
  newton_iterations: 5
- parameter: 9.368197308803124
  frequency_hz: 9.3681973088
  initial_state: [0.6897387253038024, -1.1378677823291894, 79.2069909999979, 10.144227329075262]
  metrics:
    stroke_amplitude_deg: 91.53731108865256
    mean_lift_N: 0.05144003920562654
    mean_lift_gf: 5.245424197419765
    mean_drag_N: 0.02816203876807411
    lift_to_drag: 1.8265736947973215
    lift_coefficient: 1.3271056623964612
    aero_power_W: 0.20273494450335622
    damping_power_W: 0.0019394736345789846
    input_power_W: 0.20465946599924917
    rotation_amplitude_deg: 68.5595111190581
    alpha_midstroke_deg: 24.73448247179898
    flip_phase_deg: -17.743254639417984
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.46090895335725357, 0.0]
    - [0.16046109355458923, 0.0]
    - [0.015448530371372138, 0.0]
    - [6.332306540817117e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.305862259060733e-05}
  stable: true
  collocation_multipliers:
  - [0.46090895335725357, 0.0]
  - [0.16046109355458923, 0.0]
  - [0.015448530371372138, 0.0]
  - [6.332306540817117e-11, 0.0]
  arclength: 17.45092205487921
  newton_iterations: 6
- parameter: 9.373818928715657
  frequency_hz: 9.37381892872
  initial_state: [0.6872807109201684, -1.1380954742491107, 79.3480869605223, 10.105543677872575]
  metrics:
    stroke_amplitude_deg: 91.56893031394443
    mean_lift_N: 0.051525448003189075
    mean_lift_gf: 5.254133470980312
    mean_drag_N: 0.028195243771799966
    lift_to_drag: 1.827451765276925
    lift_coefficient: 1.3267984200358838
    aero_power_W: 0.20317879264207175
    damping_power_W: 0.0019412685132868964
    input_power_W: 0.20513844631581793
    rotation_amplitude_deg: 68.55633658406377
    alpha_midstroke_deg: 24.77849548295274
    flip_phase_deg: -17.756410941336956
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.45081689533206354, 0.0]
    - [0.16489488164507046, 0.0]
    - [0.008947934988025196, 0.0]
    - [1.0800145418689363e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.962318273082076e-05}
  stable: true
  collocation_multipliers:
  - [0.45081689533206354, 0.0]
  - [0.16489488164507046, 0.0]
  - [0.008947934988025196, 0.0]
  - [1.0800145418689363e-10, 0.0]
  arclength: 17.493270731762795
  newton_iterations: 5
- parameter: 9.379817673592521
  frequency_hz: 9.37981767359
  initial_state: [0.6843857537320054, -1.1384261036748249, 79.50214436233041, 9.93734739495444]
  metrics:
    stroke_amplitude_deg: 91.59739010963821
    mean_lift_N: 0.051614184101066496
    mean_lift_gf: 5.263182034748512
    mean_drag_N: 0.028234368302819605
    lift_to_drag: 1.8280622944169813
    lift_coefficient: 1.3265592297650626
    aero_power_W: 0.20367478908545167
    damping_power_W: 0.0019439650084098134
    input_power_W: 0.20565169499962932
    rotation_amplitude_deg: 68.56365654454285
    alpha_midstroke_deg: 24.7310152003642
    flip_phase_deg: -17.768751420257136
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.12475060067412738, 0.14791312796058262]
    - [0.12475060067412738, -0.14791312796058262]
    - [0.000325673783283635, 0.0]
    - [5.519561706313391e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00016017813890567372}
  stable: true
  collocation_multipliers:
  - [0.12475060067412738, 0.14791312796058262]
  - [0.12475060067412738, -0.14791312796058262]
  - [0.000325673783283635, 0.0]
  - [5.519561706313391e-09, 0.0]
  arclength: 17.548324011711454
  newton_iterations: 6
- parameter: 9.383665282563848
  frequency_hz: 9.38366528256
  initial_state: [0.6815336903011926, -1.1389881662914365, 79.61642219447042, 9.322669188419514]
  metrics:
    stroke_amplitude_deg: 91.5966923496208
    mean_lift_N: 0.051662901960052465
    mean_lift_gf: 5.268149873815468
    mean_drag_N: 0.028272197413267582
    lift_to_drag: 1.8273394602079316
    lift_coefficient: 1.3267428938651806
    aero_power_W: 0.20405600362620405
    damping_power_W: 0.0019475624624227337
    input_power_W: 0.2059926403252092
    rotation_amplitude_deg: 68.56878269257095
    alpha_midstroke_deg: 24.72974291617016
    flip_phase_deg: -17.769048433531655
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.03577979244725529, 0.14281144193772258]
    - [0.03577979244725529, -0.14281144193772258]
    - [0.00379815209558214, 0.0]
    - [8.723155131842707e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.303958141579152e-05}
  stable: true
  collocation_multipliers:
  - [0.03577979244725529, 0.14281144193772258]
  - [0.03577979244725529, -0.14281144193772258]
  - [0.00379815209558214, 0.0]
  - [8.723155131842707e-10, 0.0]
  arclength: 17.603377291660113
  newton_iterations: 5
- parameter: 9.392928332306447
  frequency_hz: 9.39292833231
  initial_state: [0.6772554689414648, -1.1393376493084943, 79.85690414960415, 8.702475842624004]
  metrics:
    stroke_amplitude_deg: 91.6451020431686
    mean_lift_N: 0.051801615098622245
    mean_lift_gf: 5.282294677450734
    mean_drag_N: 0.028329128862010243
    lift_to_drag: 1.8285636438361834
    lift_coefficient: 1.3262803527945255
    aero_power_W: 0.2048049080644147
    damping_power_W: 0.0019512135339974604
    input_power_W: 0.20678461700849854
    rotation_amplitude_deg: 68.57225450967385
    alpha_midstroke_deg: 24.75291580860019
    flip_phase_deg: -17.79080759082327
    flip_duration: 0.132
    floquet_multipliers:
    - [0.09475816659103604, 0.150248856348439]
    - [0.09475816659103604, -0.150248856348439]
    - [-8.619990628558193e-07, 1.2293472309295634e-06]
    - [-8.619990628558193e-07, -1.2293472309295634e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013780236895089744}
  stable: true
  collocation_multipliers:
  - [0.09475816659103604, 0.150248856348439]
  - [0.09475816659103604, -0.150248856348439]
  - [-8.619990628558193e-07, 1.2293472309295634e-06]
  - [-8.619990628558193e-07, -1.2293472309295634e-06]
  arclength: 17.67494655559337
  newton_iterations: 5
- parameter: 9.401263075700037
  frequency_hz: 9.4012630757
  initial_state: [0.6721834521017531, -1.139998457751173, 80.09770556036368, 6.771723611072162]
  metrics:
    stroke_amplitude_deg: 91.66353215688824
    mean_lift_N: 0.05191482454707915
    mean_lift_gf: 5.293838828456114
    mean_drag_N: 0.028394698076680998
    lift_to_drag: 1.8283281057217486
    lift_coefficient: 1.3262896291451105
    aero_power_W: 0.20554283323835873
    damping_power_W: 0.001956452346766665
    input_power_W: 0.20750270304468693
    rotation_amplitude_deg: 68.5757372819685
    alpha_midstroke_deg: 24.747334321676192
    flip_phase_deg: -17.799601247821073
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.38627716420197644, 0.0]
    - [0.17608012437536064, 0.0]
    - [0.00864642515454815, 0.0]
    - [1.2164190325491858e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.646947009071383e-05}
  stable: true
  collocation_multipliers:
  - [0.38627716420197644, 0.0]
  - [0.17608012437536064, 0.0]
  - [0.00864642515454815, 0.0]
  - [1.2164190325491858e-10, 0.0]
  arclength: 17.7679865987066
  newton_iterations: 6
- parameter: 9.409961164022082
  frequency_hz: 9.40996116402
  initial_state: [0.6673904693817413, -1.1403582363950213, 80.34225254388483, 4.995191831051293]
  metrics:
    stroke_amplitude_deg: 91.69427603030606
    mean_lift_N: 0.05203797501707781
    mean_lift_gf: 5.306396681545463
    mean_drag_N: 0.02845712508809714
    lift_to_drag: 1.8286448422312314
    lift_coefficient: 1.3260895281503702
    aero_power_W: 0.20629628659091626
    damping_power_W: 0.0019615703935856373
    input_power_W: 0.20825210040206865
    rotation_amplitude_deg: 68.58577741451356
    alpha_midstroke_deg: 24.757152075123503
    flip_phase_deg: -17.81524688177224
    flip_duration: 0.132
    floquet_multipliers:
    - [0.16999788772366906, 0.13077368561418282]
    - [0.16999788772366906, -0.13077368561418282]
    - [0.0022237832928920314, 0.0]
    - [6.876021412711988e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.764237394065775e-05}
  stable: true
  collocation_multipliers:
  - [0.16999788772366906, 0.13077368561418282]
  - [0.16999788772366906, -0.13077368561418282]
  - [0.0022237832928920314, 0.0]
  - [6.876021412711988e-10, 0.0]
  arclength: 17.86102664181983
  newton_iterations: 5
- parameter: 9.42119214992259
  frequency_hz: 9.42119214992
  initial_state: [0.6613486522142756, -1.140665158660735, 80.65642273163935, 2.185005739841244]
  metrics:
    stroke_amplitude_deg: 91.73300936459809
    mean_lift_N: 0.052195903102872185
    mean_lift_gf: 5.322500864502372
    mean_drag_N: 0.028534865027691904
    lift_to_drag: 1.8291974765683392
    lift_coefficient: 1.3258243231097961
    aero_power_W: 0.2072314321106796
    damping_power_W: 0.0019671192000008074
    input_power_W: 0.20920178824184021
    rotation_amplitude_deg: 68.59084037605017
    alpha_midstroke_deg: 24.750882821208254
    flip_phase_deg: -17.83344842694554
    flip_duration: 0.132
    floquet_multipliers:
    - [0.17772647792003352, 0.12841687731479504]
    - [0.17772647792003352, -0.12841687731479504]
    - [0.0007773997355491616, 0.0]
    - [1.8323842531333417e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.547277003228698e-05}
  stable: true
  collocation_multipliers:
  - [0.17772647792003352, 0.12841687731479504]
  - [0.17772647792003352, -0.12841687731479504]
  - [0.0007773997355491616, 0.0]
  - [1.8323842531333417e-09, 0.0]
  arclength: 17.98197869786703
  newton_iterations: 5
- parameter: 9.435783932309516
  frequency_hz: 9.43578393231
  initial_state: [0.6533855472721628, -1.1407160634905134, 81.06502601472822, -1.5116807017376044]
  metrics:
    stroke_amplitude_deg: 91.78345057052641
    mean_lift_N: 0.052400738164741265
    mean_lift_gf: 5.343388227859796
    mean_drag_N: 0.028635648596296567
    lift_to_drag: 1.8299127393090802
    lift_coefficient: 1.3254557678175967
    aero_power_W: 0.20845928215788628
    damping_power_W: 0.0019748500505717007
    input_power_W: 0.21044128574224985
    rotation_amplitude_deg: 68.60201018393501
    alpha_midstroke_deg: 24.725935618605387
    flip_phase_deg: -17.85910540412645
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.14593593339161126, 0.133388383901568]
    - [0.14593593339161126, -0.133388383901568]
    - [0.004262604177573586, 0.0]
    - [3.999397365164546e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.399301504282059e-05}
  stable: true
  collocation_multipliers:
  - [0.14593593339161126, 0.133388383901568]
  - [0.14593593339161126, -0.133388383901568]
  - [0.004262604177573586, 0.0]
  - [3.999397365164546e-10, 0.0]
  arclength: 18.139216370728395
  newton_iterations: 5
- parameter: 9.454747779123531
  frequency_hz: 9.45474777912
  initial_state: [0.6428061810561949, -1.1401478918198515, 81.587936127096, -6.573101402346461]
  metrics:
    stroke_amplitude_deg: 91.84029187742404
    mean_lift_N: 0.052661677711259985
    mean_lift_gf: 5.36999665647902
    mean_drag_N: 0.02876687272804701
    lift_to_drag: 1.8306361699134615
    lift_coefficient: 1.3250762068207171
    aero_power_W: 0.2100369203754628
    damping_power_W: 0.0019847108422809782
    input_power_W: 0.21203069079179182
    rotation_amplitude_deg: 68.61019142378761
    alpha_midstroke_deg: 24.72979700041701
    flip_phase_deg: -17.888205517752326
    flip_duration: 0.132
    floquet_multipliers:
    - [0.14510182630213775, 0.13883025339900848]
    - [0.14510182630213775, -0.13883025339900848]
    - [0.00214776004798946, 0.0]
    - [7.864696281382427e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.272765425714067e-05}
  stable: true
  collocation_multipliers:
  - [0.14510182630213775, 0.13883025339900848]
  - [0.14510182630213775, -0.13883025339900848]
  - [0.00214776004798946, 0.0]
  - [7.864696281382427e-10, 0.0]
  arclength: 18.343625345448164
  newton_iterations: 6
- parameter: 9.472747177691724
  frequency_hz: 9.47274717769
  initial_state: [0.6322098678064387, -1.1388725956476087, 82.0631940375878, -10.194034130860953]
  metrics:
    stroke_amplitude_deg: 91.88232442803061
    mean_lift_N: 0.05290255977522558
    mean_lift_gf: 5.394559791083151
    mean_drag_N: 0.028897291248259818
    lift_to_drag: 1.8307099901071644
    lift_coefficient: 1.3248704637840751
    aero_power_W: 0.211561324104163
    damping_power_W: 0.001995456089495109
    input_power_W: 0.21352980244308453
    rotation_amplitude_deg: 68.62948388886716
    alpha_midstroke_deg: 24.74896110049507
    flip_phase_deg: -17.91278768390365
    flip_duration: 0.132
    floquet_multipliers:
    - [0.11894901102478889, 0.14465082315695496]
    - [0.11894901102478889, -0.14465082315695496]
    - [0.001071589199178559, 0.0]
    - [1.8493671790028045e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012634185141802024}
  stable: true
  collocation_multipliers:
  - [0.11894901102478889, 0.14465082315695496]
  - [0.11894901102478889, -0.14465082315695496]
  - [0.001071589199178559, 0.0]
  - [1.8493671790028045e-09, 0.0]
  arclength: 18.548034320167933
  newton_iterations: 5
- parameter: 9.498166139456453
  frequency_hz: 9.49816613946
  initial_state: [0.6177082329487494, -1.1368197443682475, 82.66450563696685, -10.62524524798053]
  metrics:
    stroke_amplitude_deg: 91.9474974158421
    mean_lift_N: 0.05324273317263723
    mean_lift_gf: 5.429247823939595
    mean_drag_N: 0.02906957654556104
    lift_to_drag: 1.8315620487002746
    lift_coefficient: 1.324382892876813
    aero_power_W: 0.21364394998917846
    damping_power_W: 0.0020089250586733205
    input_power_W: 0.2156197426161252
    rotation_amplitude_deg: 68.649306889246
    alpha_midstroke_deg: 24.741613240877978
    flip_phase_deg: -17.951140238693053
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.48056566889566255, 0.0]
    - [0.1523892290634221, 0.0]
    - [0.012278150305656696, 0.0]
    - [7.616531008718776e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015366140096715873}
  stable: true
  collocation_multipliers:
  - [0.48056566889566255, 0.0]
  - [0.1523892290634221, 0.0]
  - [0.012278150305656696, 0.0]
  - [7.616531008718776e-11, 0.0]
  arclength: 18.813765987303633
  newton_iterations: 6
- parameter: 9.511163836928398
  frequency_hz: 9.51116383693
  initial_state: [0.6104571344813133, -1.1359424283564565, 82.94696454931106, -9.069089006093877]
  metrics:
    stroke_amplitude_deg: 91.98279009679857
    mean_lift_N: 0.05341635574789812
    mean_lift_gf: 5.4469523994328455
    mean_drag_N: 0.029153841755121417
    lift_to_drag: 1.8322235606741104
    lift_coefficient: 1.3240559691813731
    aero_power_W: 0.21468496614765092
    damping_power_W: 0.0020152765410643694
    input_power_W: 0.21667782983956638
    rotation_amplitude_deg: 68.65171196242483
    alpha_midstroke_deg: 24.756350315767612
    flip_phase_deg: -17.972303585092344
    flip_duration: 0.132
    floquet_multipliers:
    - [0.5061405120437699, 0.0]
    - [0.14942821814945226, 0.0]
    - [0.011795233027606373, 0.0]
    - [7.256965236253793e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010343858975102085}
  stable: true
  collocation_multipliers:
  - [0.5061405120437699, 0.0]
  - [0.14942821814945226, 0.0]
  - [0.011795233027606373, 0.0]
  - [7.256965236253793e-11, 0.0]
  arclength: 18.946631820871485
  newton_iterations: 8
- parameter: 9.518691962630188
  frequency_hz: 9.51869196263
  initial_state: [0.6061565048544528, -1.135540884621944, 83.10771322537799, -7.79816290510381]
  metrics:
    stroke_amplitude_deg: 92.00231508426043
    mean_lift_N: 0.053516202802036124
    mean_lift_gf: 5.457133965425107
    mean_drag_N: 0.02920313014393222
    lift_to_drag: 1.8325502279472474
    lift_coefficient: 1.323871415135466
    aero_power_W: 0.21529376447172868
    damping_power_W: 0.0020192485377126196
    input_power_W: 0.21729299671897806
    rotation_amplitude_deg: 68.65861323513433
    alpha_midstroke_deg: 24.747906631472137
    flip_phase_deg: -17.98572392475715
    flip_duration: 0.132
    floquet_multipliers:
    - [0.1025502765712639, 0.1434152901509491]
    - [0.1025502765712639, -0.1434152901509491]
    - [6.28691975995838e-06, 0.0]
    - [3.5273935861840506e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.211659264439658e-05}
  stable: true
  collocation_multipliers:
  - [0.1025502765712639, 0.1434152901509491]
  - [0.1025502765712639, -0.1434152901509491]
  - [6.28691975995838e-06, 0.0]
  - [3.5273935861840506e-07, 0.0]
  arclength: 19.026351321012196
  newton_iterations: 6
- parameter: 9.526532146480019
  frequency_hz: 9.52653214648
  initial_state: [0.6018473686335478, -1.135168202906488, 83.26710720179466, -6.12946597809387]
  metrics:
    stroke_amplitude_deg: 92.02348518689293
    mean_lift_N: 0.05362078207067081
    mean_lift_gf: 5.467798083001923
    mean_drag_N: 0.02925243097174856
    lift_to_drag: 1.8330367866676358
    lift_coefficient: 1.3236668307525288
    aero_power_W: 0.21590894636944338
    damping_power_W: 0.002022853578943614
    input_power_W: 0.21792308543733763
    rotation_amplitude_deg: 68.66550218078639
    alpha_midstroke_deg: 24.74350938069132
    flip_phase_deg: -17.997965614262505
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.05912408387657993, 0.139414324500657]
    - [0.05912408387657993, -0.139414324500657]
    - [0.0008535624104539669, 0.0]
    - [3.4682461598727405e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.998893018553604e-05}
  stable: true
  collocation_multipliers:
  - [0.05912408387657993, 0.139414324500657]
  - [0.05912408387657993, -0.139414324500657]
  - [0.0008535624104539669, 0.0]
  - [3.4682461598727405e-09, 0.0]
  arclength: 19.106070821152908
  newton_iterations: 5
- parameter: 9.537599218920553
  frequency_hz: 9.53759921892
  initial_state: [0.5953372626928198, -1.1347774015858478, 83.48420770953076, -3.014079176219835]
  metrics:
    stroke_amplitude_deg: 92.04496675489851
    mean_lift_N: 0.05376297835156556
    mean_lift_gf: 5.482298068307277
    mean_drag_N: 0.029326407220661658
    lift_to_drag: 1.833261672561354
    lift_coefficient: 1.3234808527632782
    aero_power_W: 0.21679718528654837
    damping_power_W: 0.0020287585994631543
    input_power_W: 0.21881041057377215
    rotation_amplitude_deg: 68.67236777449737
    alpha_midstroke_deg: 24.750915485744226
    flip_phase_deg: -18.013510064096444
    flip_duration: 0.132
    floquet_multipliers:
    - [0.36704640044885495, 0.0]
    - [0.17495710481587728, 0.0]
    - [0.005800507897795303, 0.0]
    - [1.783806340827253e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.09898226443725e-05}
  stable: true
  collocation_multipliers:
  - [0.36704640044885495, 0.0]
  - [0.17495710481587728, 0.0]
  - [0.005800507897795303, 0.0]
  - [1.783806340827253e-10, 0.0]
  arclength: 19.20970617133583
  newton_iterations: 6
- parameter: 9.548132258008268
  frequency_hz: 9.54813225801
  initial_state: [0.5898085110762933, -1.134692358376443, 83.69927614091381, -0.8033379435778356]
  metrics:
    stroke_amplitude_deg: 92.07858620711816
    mean_lift_N: 0.053904547926309505
    mean_lift_gf: 5.496734147370356
    mean_drag_N: 0.02938641636597829
    lift_to_drag: 1.8343355397603613
    lift_coefficient: 1.32307310781534
    aero_power_W: 0.2175970513795415
    damping_power_W: 0.0020328693344341415
    input_power_W: 0.21965271230705136
    rotation_amplitude_deg: 68.67179578676708
    alpha_midstroke_deg: 24.759183429582333
    flip_phase_deg: -18.03397028968489
    flip_duration: 0.132
    floquet_multipliers:
    - [0.23653096827295333, 0.023160484966354884]
    - [0.23653096827295333, -0.023160484966354884]
    - [0.008252737883984639, 0.0]
    - [1.473411076982372e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010376194692219265}
  stable: true
  collocation_multipliers:
  - [0.23653096827295333, 0.023160484966354884]
  - [0.23653096827295333, -0.023160484966354884]
  - [0.008252737883984639, 0.0]
  - [1.473411076982372e-10, 0.0]
  arclength: 19.313341521518755
  newton_iterations: 5
- parameter: 9.560022996102921
  frequency_hz: 9.5600229961
  initial_state: [0.5827950799476712, -1.1347995908253712, 83.92838396636431, 2.8994306954796674]
  metrics:
    stroke_amplitude_deg: 92.10010486653447
    mean_lift_N: 0.054056209162859636
    mean_lift_gf: 5.512199289549401
    mean_drag_N: 0.029464072767899696
    lift_to_drag: 1.8346482371490882
    lift_coefficient: 1.3228787317183628
    aero_power_W: 0.2185393841814941
    damping_power_W: 0.002039219361020773
    input_power_W: 0.2205956631777234
    rotation_amplitude_deg: 68.68006442924542
    alpha_midstroke_deg: 24.719684377389758
    flip_phase_deg: -18.051038148324167
    flip_duration: 0.132
    floquet_multipliers:
    - [0.20099839611126757, 0.09474541607247564]
    - [0.20099839611126757, -0.09474541607247564]
    - [0.005362037658724605, 0.0]
    - [2.6011109934356517e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.733440885812543e-05}
  stable: true
  collocation_multipliers:
  - [0.20099839611126757, 0.09474541607247564]
  - [0.20099839611126757, -0.09474541607247564]
  - [0.005362037658724605, 0.0]
  - [2.6011109934356517e-10, 0.0]
  arclength: 19.448067476756556
  newton_iterations: 5
- parameter: 9.575427800295524
  frequency_hz: 9.5754278003
  initial_state: [0.57371820042248, -1.135458527710629, 84.22473287870939, 7.6629897407092376]
  metrics:
    stroke_amplitude_deg: 92.12574484691254
    mean_lift_N: 0.05424961823701077
    mean_lift_gf: 5.531921526414298
    mean_drag_N: 0.029563627864702215
    lift_to_drag: 1.8350122145118273
    lift_coefficient: 1.322607134550631
    aero_power_W: 0.2197415552397573
    damping_power_W: 0.0020470329530846583
    input_power_W: 0.22180312025366666
    rotation_amplitude_deg: 68.6886347865901
    alpha_midstroke_deg: 24.739081133113075
    flip_phase_deg: -18.071718629637687
    flip_duration: 0.132
    floquet_multipliers:
    - [0.20033996607302207, 0.09662089535188027]
    - [0.20033996607302207, -0.09662089535188027]
    - [0.002909456228454455, 0.0]
    - [4.734031314581017e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.551783765748223e-05}
  stable: true
  collocation_multipliers:
  - [0.20033996607302207, 0.09662089535188027]
  - [0.20033996607302207, -0.09662089535188027]
  - [0.002909456228454455, 0.0]
  - [4.734031314581017e-10, 0.0]
  arclength: 19.623211218565697
  newton_iterations: 5
- parameter: 9.59610882709144
  frequency_hz: 9.59610882709
  initial_state: [0.5616279564577952, -1.136959580851268, 84.65032061954713, 11.947703961160551]
  metrics:
    stroke_amplitude_deg: 92.1620787883863
    mean_lift_N: 0.05450934427317601
    mean_lift_gf: 5.558406211415316
    mean_drag_N: 0.02969292416806038
    lift_to_drag: 1.8357688169968038
    lift_coefficient: 1.3221741916227394
    aero_power_W: 0.22134119276707265
    damping_power_W: 0.0020576435682015974
    input_power_W: 0.22341517152754797
    rotation_amplitude_deg: 68.70523864135745
    alpha_midstroke_deg: 24.764042840765537
    flip_phase_deg: -18.103705833009244
    flip_duration: 0.132
    floquet_multipliers:
    - [0.40654372802238925, 0.0]
    - [0.16070646726596297, 0.0]
    - [0.009407655589800728, 0.0]
    - [1.1099639996027477e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.311585942011162e-05}
  stable: true
  collocation_multipliers:
  - [0.40654372802238925, 0.0]
  - [0.16070646726596297, 0.0]
  - [0.009407655589800728, 0.0]
  - [1.1099639996027477e-10, 0.0]
  arclength: 19.85089808291758
  newton_iterations: 5
- parameter: 9.624655998964812
  frequency_hz: 9.62465599896
  initial_state: [0.5445472993688775, -1.1398585881548973, 85.29546773992686, 12.643932164297174]
  metrics:
    stroke_amplitude_deg: 92.19820005787017
    mean_lift_N: 0.054856713953072504
    mean_lift_gf: 5.593828060864057
    mean_drag_N: 0.029869741111769432
    lift_to_drag: 1.836531282537885
    lift_coefficient: 1.321682204587574
    aero_power_W: 0.2235064756109276
    damping_power_W: 0.0020719318771586417
    input_power_W: 0.2255963852141644
    rotation_amplitude_deg: 68.71927956865981
    alpha_midstroke_deg: 24.76535864409941
    flip_phase_deg: -18.142579284934097
    flip_duration: 0.132
    floquet_multipliers:
    - [0.10890051403369225, 0.1374003468675102]
    - [0.10890051403369225, -0.1374003468675102]
    - [-1.4307377374310056e-06, 4.2205574280445326e-07]
    - [-1.4307377374310056e-06, -4.2205574280445326e-07]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.968977898775447e-05}
  stable: true
  collocation_multipliers:
  - [0.10890051403369225, 0.1374003468675102]
  - [0.10890051403369225, -0.1374003468675102]
  - [-1.4307377374310056e-06, 4.2205574280445326e-07]
  - [-1.4307377374310056e-06, -4.2205574280445326e-07]
  arclength: 20.14689100657503
  newton_iterations: 7
- parameter: 9.640084520860825
  frequency_hz: 9.64008452086
  initial_state: [0.5345102699438308, -1.14142069515366, 85.68747081240878, 9.005577095325727]
  metrics:
    stroke_amplitude_deg: 92.1994079914274
    mean_lift_N: 0.055032131562981944
    mean_lift_gf: 5.6117156789507066
    mean_drag_N: 0.029973596013982896
    lift_to_drag: 1.8360203272676745
    lift_coefficient: 1.32163325416713
    aero_power_W: 0.22469932029382933
    damping_power_W: 0.0020813559468717538
    input_power_W: 0.22675059583067925
    rotation_amplitude_deg: 68.73359377516931
    alpha_midstroke_deg: 24.71585181384736
    flip_phase_deg: -18.15967050829926
    flip_duration: 0.132
    floquet_multipliers:
    - [0.4767101303812573, 0.0]
    - [0.15053187494488723, 0.0]
    - [0.0054046064404137725, 0.0]
    - [1.589128368532096e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013265857102443375}
  stable: true
  collocation_multipliers:
  - [0.4767101303812573, 0.0]
  - [0.15053187494488723, 0.0]
  - [0.0054046064404137725, 0.0]
  - [1.589128368532096e-10, 0.0]
  arclength: 20.324486760769496
  newton_iterations: 6
- parameter: 9.6575613071556
  frequency_hz: 9.65756130716
  initial_state: [0.5246132285184991, -1.1422216678595245, 86.1283078129681, 4.0829002144780375]
  metrics:
    stroke_amplitude_deg: 92.2284302842434
    mean_lift_N: 0.05524612222550744
    mean_lift_gf: 5.63353665375102
    mean_drag_N: 0.03007011888479812
    lift_to_drag: 1.837243225979961
    lift_coefficient: 1.3211428824999845
    aero_power_W: 0.22595519222906407
    damping_power_W: 0.002088557332074967
    input_power_W: 0.22805412594682023
    rotation_amplitude_deg: 68.73660260129252
    alpha_midstroke_deg: 24.731374933462853
    flip_phase_deg: -18.186263805065177
    flip_duration: 0.132
    floquet_multipliers:
    - [0.41526160092946307, 0.0]
    - [0.15666064915743289, 0.0]
    - [0.009191875242849505, 0.0]
    - [1.1309036370055754e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.549966214428447e-05}
  stable: true
  collocation_multipliers:
  - [0.41526160092946307, 0.0]
  - [0.15666064915743289, 0.0]
  - [0.009191875242849505, 0.0]
  - [1.1309036370055754e-10, 0.0]
  arclength: 20.502082514963966
  newton_iterations: 7
- parameter: 9.6655252448793
  frequency_hz: 9.66552524488
  initial_state: [0.5190781209588673, -1.1423957246334149, 86.34630144644458, 0.22851061717970586]
  metrics:
    stroke_amplitude_deg: 92.22120611331601
    mean_lift_N: 0.055330956667006624
    mean_lift_gf: 5.642187359292585
    mean_drag_N: 0.030125703062244623
    lift_to_drag: 1.8366693900117064
    lift_coefficient: 1.321198998238805
    aero_power_W: 0.22657427852698722
    damping_power_W: 0.0020941251650380744
    input_power_W: 0.22863549954281515
    rotation_amplitude_deg: 68.75151782913994
    alpha_midstroke_deg: 24.72551278315204
    flip_phase_deg: -18.194097171854942
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.22399499429284853, 0.051171189458648694]
    - [0.22399499429284853, -0.051171189458648694]
    - [0.00699492220317435, 0.0]
    - [1.7085240586314686e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.000143915311821419}
  stable: true
  collocation_multipliers:
  - [0.22399499429284853, 0.051171189458648694]
  - [0.22399499429284853, -0.051171189458648694]
  - [0.00699492220317435, 0.0]
  - [1.7085240586314686e-10, 0.0]
  arclength: 20.60863996748065
  newton_iterations: 5
- parameter: 9.677783754606478
  frequency_hz: 9.67778375461
  initial_state: [0.5117041578995456, -1.14221994534518, 86.65944550224279, -4.34080560944511]
  metrics:
    stroke_amplitude_deg: 92.23170068095791
    mean_lift_N: 0.055473759890640226
    mean_lift_gf: 5.656749235533054
    mean_drag_N: 0.03019649269881148
    lift_to_drag: 1.8370928188234141
    lift_coefficient: 1.3209546636010607
    aero_power_W: 0.22745796142681385
    damping_power_W: 0.002099920462474756
    input_power_W: 0.22953236554091672
    rotation_amplitude_deg: 68.75492796673849
    alpha_midstroke_deg: 24.745561685595245
    flip_phase_deg: -18.211177695699874
    flip_duration: 0.132
    floquet_multipliers:
    - [0.3063239956805698, 0.0]
    - [0.18438750690237227, 0.0]
    - [0.009830667970461969, 0.0]
    - [1.2513099402052264e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011116666842062129}
  stable: true
  collocation_multipliers:
  - [0.3063239956805698, 0.0]
  - [0.18438750690237227, 0.0]
  - [0.009830667970461969, 0.0]
  - [1.2513099402052264e-10, 0.0]
  arclength: 20.747164655752336
  newton_iterations: 5
- parameter: 9.694828430634061
  frequency_hz: 9.69482843063
  initial_state: [0.5016712702956134, -1.1414270837555598, 87.07558200005568, -9.55832843340479]
  metrics:
    stroke_amplitude_deg: 92.25077126299567
    mean_lift_N: 0.05567366370345596
    mean_lift_gf: 5.677133751429485
    mean_drag_N: 0.03029052671365813
    lift_to_drag: 1.8379892905048911
    lift_coefficient: 1.3205112510281418
    aero_power_W: 0.2286624966372643
    damping_power_W: 0.002107318570919652
    input_power_W: 0.2307745874310063
    rotation_amplitude_deg: 68.75856943963558
    alpha_midstroke_deg: 24.7613014399033
    flip_phase_deg: -18.237091890838084
    flip_duration: 0.132
    floquet_multipliers:
    - [0.18982487325149355, 0.09758933893289634]
    - [0.18982487325149355, -0.09758933893289634]
    - [0.0012637112626486646, 0.0]
    - [1.1560628610615039e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.067915222153589e-05}
  stable: true
  collocation_multipliers:
  - [0.18982487325149355, 0.09758933893289634]
  - [0.18982487325149355, -0.09758933893289634]
  - [0.0012637112626486646, 0.0]
  - [1.1560628610615039e-09, 0.0]
  arclength: 20.927246750505528
  newton_iterations: 6
- parameter: 9.71013099402106
  frequency_hz: 9.71013099402
  initial_state: [0.4920800504385146, -1.1399687893082409, 87.42749305847998, -13.53369545353648]
  metrics:
    stroke_amplitude_deg: 92.25230532511156
    mean_lift_N: 0.05584317115746503
    mean_lift_gf: 5.6944187013368515
    mean_drag_N: 0.03037898729684121
    lift_to_drag: 1.8382170087437895
    lift_coefficient: 1.3203163785003988
    aero_power_W: 0.22974913141318223
    damping_power_W: 0.0021150804643265283
    input_power_W: 0.23186024355000834
    rotation_amplitude_deg: 68.7722443231236
    alpha_midstroke_deg: 24.739568690834247
    flip_phase_deg: -18.25566045169169
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.18592275521760115, 0.1035772361022318]
    - [0.18592275521760115, -0.1035772361022318]
    - [0.0010446635730932085, 0.0]
    - [1.3233589145413764e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.711517006824864e-05}
  stable: true
  collocation_multipliers:
  - [0.18592275521760115, 0.1035772361022318]
  - [0.18592275521760115, -0.1035772361022318]
  - [0.0010446635730932085, 0.0]
  - [1.3233589145413764e-09, 0.0]
  arclength: 21.10732884525872
  newton_iterations: 5
- parameter: 9.730705038098543
  frequency_hz: 9.7307050381
  initial_state: [0.4794162556377601, -1.137796312683422, 87.84770015460565, -14.792186797376637]
  metrics:
    stroke_amplitude_deg: 92.25961113458148
    mean_lift_N: 0.056071600589170476
    mean_lift_gf: 5.717712020839989
    mean_drag_N: 0.030493889242917904
    lift_to_drag: 1.8387815389010407
    lift_coefficient: 1.319908022713973
    aero_power_W: 0.23118177648562138
    damping_power_W: 0.0021248122040221787
    input_power_W: 0.23331327965178714
    rotation_amplitude_deg: 68.78089186691889
    alpha_midstroke_deg: 24.719227451967658
    flip_phase_deg: -18.284436040944822
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.18850268293735897, 0.09714288422456481]
    - [0.18850268293735897, -0.09714288422456481]
    - [0.0030141415753519017, 0.0]
    - [5.151716736726715e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8678016757391484e-05}
  stable: true
  collocation_multipliers:
  - [0.18850268293735897, 0.09714288422456481]
  - [0.18850268293735897, -0.09714288422456481]
  - [0.0030141415753519017, 0.0]
  - [5.151716736726715e-10, 0.0]
  arclength: 21.34143556843787
  newton_iterations: 5
- parameter: 9.757458349244368
  frequency_hz: 9.75745834924
  initial_state: [0.46228858511672205, -1.135028877406409, 88.29015508200534, -9.23557979715568]
  metrics:
    stroke_amplitude_deg: 92.24913119994092
    mean_lift_N: 0.05635341333786414
    mean_lift_gf: 5.7464489237266685
    mean_drag_N: 0.030645036536236032
    lift_to_drag: 1.8389083423421406
    lift_coefficient: 1.3195772393758702
    aero_power_W: 0.23302311795289538
    damping_power_W: 0.0021385144862838784
    input_power_W: 0.23514685290215787
    rotation_amplitude_deg: 68.79884356453067
    alpha_midstroke_deg: 24.727944663028467
    flip_phase_deg: -18.316858608963248
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.21787901796699163, 0.04061166214410839]
    - [0.21787901796699163, -0.04061166214410839]
    - [0.0034140551331011742, 0.0]
    - [3.907266395089022e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.285237007844552e-05}
  stable: true
  collocation_multipliers:
  - [0.21787901796699163, 0.04061166214410839]
  - [0.21787901796699163, -0.04061166214410839]
  - [0.0034140551331011742, 0.0]
  - [3.907266395089022e-10, 0.0]
  arclength: 21.645774308570765
  newton_iterations: 6
- parameter: 9.770034718115957
  frequency_hz: 9.77003471812
  initial_state: [0.45419207340114426, -1.13430864928102, 88.46869318770109, -4.374247996500961]
  metrics:
    stroke_amplitude_deg: 92.24077387982204
    mean_lift_N: 0.0564824399618531
    mean_lift_gf: 5.759605977765404
    mean_drag_N: 0.030714230404059274
    lift_to_drag: 1.8389664731559814
    lift_coefficient: 1.319434788639745
    aero_power_W: 0.2338684210245618
    damping_power_W: 0.0021448046034768364
    input_power_W: 0.23599027766531872
    rotation_amplitude_deg: 68.8032074454
    alpha_midstroke_deg: 24.723816315318057
    flip_phase_deg: -18.331588129662574
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.16311448255641003, 0.11324273537493143]
    - [0.16311448255641003, -0.11324273537493143]
    - [0.0018568737474862931, 0.0]
    - [9.827001838747689e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.724113614738026e-05}
  stable: true
  collocation_multipliers:
  - [0.16311448255641003, 0.11324273537493143]
  - [0.16311448255641003, -0.11324273537493143]
  - [0.0018568737474862931, 0.0]
  - [9.827001838747689e-10, 0.0]
  arclength: 21.79794367863721
  newton_iterations: 5
- parameter: 9.787052504561501
  frequency_hz: 9.78705250456
  initial_state: [0.44354390570232183, -1.1341802816485327, 88.71700139985272, 2.1448085434761137]
  metrics:
    stroke_amplitude_deg: 92.23613016182495
    mean_lift_N: 0.056660053729638615
    mean_lift_gf: 5.7777175416313025
    mean_drag_N: 0.030804018140467994
    lift_to_drag: 1.8393721712299251
    lift_coefficient: 1.3191177669043237
    aero_power_W: 0.2349961915157528
    damping_power_W: 0.002152882682122518
    input_power_W: 0.2371305349490167
    rotation_amplitude_deg: 68.81386428575846
    alpha_midstroke_deg: 24.76766622761569
    flip_phase_deg: -18.354635284440043
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.6708036712109395, 0.0]
    - [0.1286779334917604, 0.0]
    - [0.01190709341267401, 0.0]
    - [6.940457898589214e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.818161782748069e-05}
  stable: true
  collocation_multipliers:
  - [0.6708036712109395, 0.0]
  - [0.1286779334917604, 0.0]
  - [0.01190709341267401, 0.0]
  - [6.940457898589214e-11, 0.0]
  arclength: 21.995763859723592
  newton_iterations: 5
- parameter: 9.812692431607964
  frequency_hz: 9.81269243161
  initial_state: [0.42733515115568366, -1.1357099540621391, 89.08446072070254, 12.432368110467571]
  metrics:
    stroke_amplitude_deg: 92.21927149324804
    mean_lift_N: 0.056918831516727525
    mean_lift_gf: 5.804105532136614
    mean_drag_N: 0.030935854647026667
    lift_to_drag: 1.8398984662348146
    lift_coefficient: 1.318708482469294
    aero_power_W: 0.23664854120140733
    damping_power_W: 0.0021647885659141957
    input_power_W: 0.23880274724661457
    rotation_amplitude_deg: 68.82742814178376
    alpha_midstroke_deg: 24.744449327788267
    flip_phase_deg: -18.386759396807133
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.07701960395555842, 0.12338701158653356]
    - [0.07701960395555842, -0.12338701158653356]
    - [0.0007921141521249084, 0.0]
    - [4.03155421780602e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.431490353006916e-05}
  stable: true
  collocation_multipliers:
  - [0.07701960395555842, 0.12338701158653356]
  - [0.07701960395555842, -0.12338701158653356]
  - [0.0007921141521249084, 0.0]
  - [4.03155421780602e-09, 0.0]
  arclength: 22.252930095135888
  newton_iterations: 7
- parameter: 9.827683478274281
  frequency_hz: 9.82768347827
  initial_state: [0.41754205633436287, -1.1375643220104104, 89.32247193582909, 16.66376025938297]
  metrics:
    stroke_amplitude_deg: 92.20078017913261
    mean_lift_N: 0.05706217628298842
    mean_lift_gf: 5.81872263035679
    mean_drag_N: 0.03101367122295757
    lift_to_drag: 1.8399039530911354
    lift_coefficient: 1.3185280979038174
    aero_power_W: 0.23760025780581992
    damping_power_W: 0.0021721426665458274
    input_power_W: 0.23975487139721388
    rotation_amplitude_deg: 68.83217958563104
    alpha_midstroke_deg: 24.727280595929575
    flip_phase_deg: -18.404947524217796
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.2730601656728778, 0.0]
    - [0.19359598383823412, 0.0]
    - [0.0028911913777107537, 0.0]
    - [4.836797345767944e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.31124879745398e-05}
  stable: true
  collocation_multipliers:
  - [0.2730601656728778, 0.0]
  - [0.19359598383823412, 0.0]
  - [0.0028911913777107537, 0.0]
  - [4.836797345767944e-10, 0.0]
  arclength: 22.407229836383266
  newton_iterations: 7
- parameter: 9.835511847552967
  frequency_hz: 9.83551184755
  initial_state: [0.4126226687064666, -1.138573150533438, 89.4625755225154, 17.634314032817503]
  metrics:
    stroke_amplitude_deg: 92.19522033093651
    mean_lift_N: 0.05713934030020814
    mean_lift_gf: 5.826591170298536
    mean_drag_N: 0.031052799267639826
    lift_to_drag: 1.8400705136993283
    lift_coefficient: 1.3183691996895741
    aero_power_W: 0.23809662217198468
    damping_power_W: 0.002175909163168903
    input_power_W: 0.2402534773829318
    rotation_amplitude_deg: 68.84146423365549
    alpha_midstroke_deg: 24.738037113531718
    flip_phase_deg: -18.415568656941183
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.0855718055367265, 0.12371244643699794]
    - [0.0855718055367265, -0.12371244643699794]
    - [0.0005874187764296879, 0.0]
    - [5.355782256124163e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.930770629982354e-05}
  stable: true
  collocation_multipliers:
  - [0.0855718055367265, 0.12371244643699794]
  - [0.0855718055367265, -0.12371244643699794]
  - [0.0005874187764296879, 0.0]
  - [5.355782256124163e-09, 0.0]
  arclength: 22.49980968113169
  newton_iterations: 5
- parameter: 9.847051627903788
  frequency_hz: 9.8470516279
  initial_state: [0.4051989000485281, -1.140205080901447, 89.68386812962966, 17.659703696863943]
  metrics:
    stroke_amplitude_deg: 92.18213055311067
    mean_lift_N: 0.05724931457507225
    mean_lift_gf: 5.8378054254074785
    mean_drag_N: 0.0311100971959433
    lift_to_drag: 1.8402165128091421
    lift_coefficient: 1.3181867735623374
    aero_power_W: 0.23881302242109018
    damping_power_W: 0.0021813761217915595
    input_power_W: 0.24097539452216582
    rotation_amplitude_deg: 68.84527889849211
    alpha_midstroke_deg: 24.763025484339753
    flip_phase_deg: -18.43048217329192
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.09717310801337706, 0.12391365183795061]
    - [0.09717310801337706, -0.12391365183795061]
    - [0.00023809199566176854, 0.0]
    - [1.2094818218198781e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.886290944185126e-05}
  stable: true
  collocation_multipliers:
  - [0.09717310801337706, 0.12391365183795061]
  - [0.09717310801337706, -0.12391365183795061]
  - [0.00023809199566176854, 0.0]
  - [1.2094818218198781e-08, 0.0]
  arclength: 22.620163479304644
  newton_iterations: 6
- parameter: 9.858080242965517
  frequency_hz: 9.85808024297
  initial_state: [0.3980085153491838, -1.1417395102497312, 89.91405082840538, 15.840788830733137]
  metrics:
    stroke_amplitude_deg: 92.16641178987547
    mean_lift_N: 0.05735141437591883
    mean_lift_gf: 5.848216707633986
    mean_drag_N: 0.031164466807016695
    lift_to_drag: 1.8402822269048456
    lift_coefficient: 1.3180340994767648
    aero_power_W: 0.23948989474431118
    damping_power_W: 0.002186719231870117
    input_power_W: 0.24165343962734934
    rotation_amplitude_deg: 68.85252851577054
    alpha_midstroke_deg: 24.729719257078187
    flip_phase_deg: -18.444295925411783
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.18700746606369295, 0.09126016351776792]
    - [0.18700746606369295, -0.09126016351776792]
    - [0.0003580525211802624, 0.0]
    - [4.832347656490513e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.589910604084116e-05}
  stable: true
  collocation_multipliers:
  - [0.18700746606369295, 0.09126016351776792]
  - [0.18700746606369295, -0.09126016351776792]
  - [0.0003580525211802624, 0.0]
  - [4.832347656490513e-09, 0.0]
  arclength: 22.740517277477597
  newton_iterations: 6
- parameter: 9.868370767799354
  frequency_hz: 9.8683707678
  initial_state: [0.39156738807906644, -1.1428617686834484, 90.14063493239195, 12.93374900202494]
  metrics:
    stroke_amplitude_deg: 92.15690103689145
    mean_lift_N: 0.05745039150528772
    mean_lift_gf: 5.858309565987133
    mean_drag_N: 0.03121085325973108
    lift_to_drag: 1.8407183881579892
    lift_coefficient: 1.3178285828970469
    aero_power_W: 0.24009697864705376
    damping_power_W: 0.002190774997304781
    input_power_W: 0.24228708707576513
    rotation_amplitude_deg: 68.85149855731677
    alpha_midstroke_deg: 24.724786220979997
    flip_phase_deg: -18.458123799704044
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.36630338341345414, 0.0]
    - [0.16005430762427078, 0.0]
    - [0.002582985902029085, 0.0]
    - [5.062937149086451e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.7511519555486015e-06}
  stable: true
  collocation_multipliers:
  - [0.36630338341345414, 0.0]
  - [0.16005430762427078, 0.0]
  - [0.002582985902029085, 0.0]
  - [5.062937149086451e-10, 0.0]
  arclength: 22.86087107565055
  newton_iterations: 5
- parameter: 9.881179477566867
  frequency_hz: 9.88117947757
  initial_state: [0.38308491655065047, -1.143946897548151, 90.43910721049254, 7.312618940859694]
  metrics:
    stroke_amplitude_deg: 92.13477799965584
    mean_lift_N: 0.05756422383268884
    mean_lift_gf: 5.8699172329683265
    mean_drag_N: 0.03127426657969319
    lift_to_drag: 1.8406258604339607
    lift_coefficient: 1.3176511988181567
    aero_power_W: 0.24087455140203945
    damping_power_W: 0.0021973831369389717
    input_power_W: 0.2430549937952738
    rotation_amplitude_deg: 68.86251987423195
    alpha_midstroke_deg: 24.724031480570297
    flip_phase_deg: -18.474595116952834
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.32373810913269696, 0.0]
    - [0.17162181674198598, 0.0]
    - [0.0011120659941517368, 0.0]
    - [1.2398406792344388e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.969922090513517e-05}
  stable: true
  collocation_multipliers:
  - [0.32373810913269696, 0.0]
  - [0.17162181674198598, 0.0]
  - [0.0011120659941517368, 0.0]
  - [1.2398406792344388e-09, 0.0]
  arclength: 23.017331013275392
  newton_iterations: 5
- parameter: 9.89893472616699
  frequency_hz: 9.89893472617
  initial_state: [0.3718698892138217, -1.1443686684339038, 90.85137881578082, -1.0306768154577364]
  metrics:
    stroke_amplitude_deg: 92.11520167854734
    mean_lift_N: 0.05772955668713488
    mean_lift_gf: 5.8867764921899814
    mean_drag_N: 0.031353834238389854
    lift_to_drag: 1.841227973848583
    lift_coefficient: 1.3172592533975263
    aero_power_W: 0.24190807331928083
    damping_power_W: 0.0022048221377853833
    input_power_W: 0.24412269604663087
    rotation_amplitude_deg: 68.87058540685767
    alpha_midstroke_deg: 24.716526362077698
    flip_phase_deg: -18.49969334441713
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.46033077046398396, 0.0]
    - [0.14463768599329527, 0.0]
    - [0.0023647093989954083, 0.0]
    - [4.962044579970981e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.0146163070333175e-05}
  stable: true
  collocation_multipliers:
  - [0.46033077046398396, 0.0]
  - [0.14463768599329527, 0.0]
  - [0.0023647093989954083, 0.0]
  - [4.962044579970981e-10, 0.0]
  arclength: 23.220728932187683
  newton_iterations: 5
- parameter: 9.921533549275575
  frequency_hz: 9.92153354928
  initial_state: [0.35674716553995317, -1.142967001359422, 91.36202148784128, -13.287886728802068]
  metrics:
    stroke_amplitude_deg: 92.0663245815526
    mean_lift_N: 0.057919320422473865
    mean_lift_gf: 5.906127007946023
    mean_drag_N: 0.03145783002583938
    lift_to_drag: 1.841173417711873
    lift_coefficient: 1.3169728033595163
    aero_power_W: 0.2431995017345548
    damping_power_W: 0.0022157514718905537
    input_power_W: 0.2454138471923062
    rotation_amplitude_deg: 68.88051692617998
    alpha_midstroke_deg: 24.733180310451225
    flip_phase_deg: -18.52865395052379
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.5196910204505208, 0.0]
    - [0.13860891597435937, 0.0]
    - [0.0015330070681452547, 0.0]
    - [7.204892717493707e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.729155690441443e-06}
  stable: true
  collocation_multipliers:
  - [0.5196910204505208, 0.0]
  - [0.13860891597435937, 0.0]
  - [0.0015330070681452547, 0.0]
  - [7.204892717493707e-10, 0.0]
  arclength: 23.48514622677366
  newton_iterations: 7
- parameter: 9.935144860649027
  frequency_hz: 9.93514486065
  initial_state: [0.3478472892838949, -1.1412236166641259, 91.6296093951718, -18.139763079706608]
  metrics:
    stroke_amplitude_deg: 92.03963920389877
    mean_lift_N: 0.0580344283958211
    mean_lift_gf: 5.917864754612543
    mean_drag_N: 0.031515936952788155
    lift_to_drag: 1.8414311617248904
    lift_coefficient: 1.3167400938380263
    aero_power_W: 0.24394809839135267
    damping_power_W: 0.0022215882147689765
    input_power_W: 0.24618101708089135
    rotation_amplitude_deg: 68.88203764210691
    alpha_midstroke_deg: 24.74463760749643
    flip_phase_deg: -18.547068500207033
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.16422012706988373, 0.10182956878658414]
    - [0.16422012706988373, -0.10182956878658414]
    - [0.00016004883194896917, 0.0]
    - [1.3487198425983433e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.602497342830064e-05}
  stable: true
  collocation_multipliers:
  - [0.16422012706988373, 0.10182956878658414]
  - [0.16422012706988373, -0.10182956878658414]
  - [0.00016004883194896917, 0.0]
  - [1.3487198425983433e-08, 0.0]
  arclength: 23.64379660352525
  newton_iterations: 6
- parameter: 9.948213685255153
  frequency_hz: 9.94821368526
  initial_state: [0.339246498590034, -1.1392360311663747, 91.8517209071162, -20.237204277536268]
  metrics:
    stroke_amplitude_deg: 92.01279218579296
    mean_lift_N: 0.05814307074095218
    mean_lift_gf: 5.928943190687154
    mean_drag_N: 0.03157098956463513
    lift_to_drag: 1.841661333481998
    lift_coefficient: 1.3165092220824375
    aero_power_W: 0.24466505754005566
    damping_power_W: 0.002227548127417639
    input_power_W: 0.2469083730445895
    rotation_amplitude_deg: 68.88925946975574
    alpha_midstroke_deg: 24.443509535096826
    flip_phase_deg: -18.565429139011556
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.39015496174836367, 0.0]
    - [0.15342578630604728, 0.0]
    - [0.0003205051975717915, 0.0]
    - [4.079177457552766e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.38592240586684e-05}
  stable: true
  collocation_multipliers:
  - [0.39015496174836367, 0.0]
  - [0.15342578630604728, 0.0]
  - [0.0003205051975717915, 0.0]
  - [4.079177457552766e-09, 0.0]
  arclength: 23.802446980276837
  newton_iterations: 5
- parameter: 9.965289622946429
  frequency_hz: 9.96528962295
  initial_state: [0.32785710027098364, -1.1365114100425227, 92.08418205615754, -18.82171418204402]
  metrics:
    stroke_amplitude_deg: 91.97270296824657
    mean_lift_N: 0.05827910002009287
    mean_lift_gf: 5.942814316825101
    mean_drag_N: 0.031643508482098785
    lift_to_drag: 1.8417395167499282
    lift_coefficient: 1.3162174891080074
    aero_power_W: 0.2455854969475499
    damping_power_W: 0.0022355488274377385
    input_power_W: 0.24783599347299204
    rotation_amplitude_deg: 68.8999765084852
    alpha_midstroke_deg: 24.45939839247456
    flip_phase_deg: -18.589798936043646
    flip_duration: 0.133
    floquet_multipliers:
    - [0.5747229909581447, 0.0]
    - [0.1349959699959911, 0.0]
    - [0.0002666401233137759, 0.0]
    - [3.922274155174959e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.031286172338459e-05}
  stable: true
  collocation_multipliers:
  - [0.5747229909581447, 0.0]
  - [0.1349959699959911, 0.0]
  - [0.0002666401233137759, 0.0]
  - [3.922274155174959e-09, 0.0]
  arclength: 24.0086924700539
  newton_iterations: 5
- parameter: 9.976279462213077
  frequency_hz: 9.97627946221
  initial_state: [0.32043179430486035, -1.134923383234006, 92.1973680522666, -15.284920125315203]
  metrics:
    stroke_amplitude_deg: 91.94299235702147
    mean_lift_N: 0.05836264639803994
    mean_lift_gf: 5.951333676437921
    mean_drag_N: 0.03168897136139018
    lift_to_drag: 1.8417336975837892
    lift_coefficient: 1.31605205152956
    aero_power_W: 0.24616295437629898
    damping_power_W: 0.002240774763964355
    input_power_W: 0.24841593160416223
    rotation_amplitude_deg: 68.90330710550656
    alpha_midstroke_deg: 24.497883198194412
    flip_phase_deg: -18.60582950443448
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.5718604430197466, 0.0]
    - [0.13528700464872961, 0.0]
    - [4.920191452637354e-05, 0.0]
    - [2.206089757693711e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.9121100325942174e-05}
  stable: true
  collocation_multipliers:
  - [0.5718604430197466, 0.0]
  - [0.13528700464872961, 0.0]
  - [4.920191452637354e-05, 0.0]
  - [2.206089757693711e-08, 0.0]
  arclength: 24.142752038408993
  newton_iterations: 5
- parameter: 9.990737249874929
  frequency_hz: 9.99073724987
  initial_state: [0.3107364459607463, -1.1334431346709315, 92.3222663811547, -8.690607681025172]
  metrics:
    stroke_amplitude_deg: 91.90330750762136
    mean_lift_N: 0.058470953023378916
    mean_lift_gf: 5.962377878621029
    mean_drag_N: 0.031746592990941555
    lift_to_drag: 1.8418024586154105
    lift_coefficient: 1.3158166749607088
    aero_power_W: 0.24690383962612178
    damping_power_W: 0.0022474201888565744
    input_power_W: 0.24916548774350294
    rotation_amplitude_deg: 68.9082417078206
    alpha_midstroke_deg: 24.471029068560103
    flip_phase_deg: -18.627686111434446
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.15029596142233015, 0.10384327969604963]
    - [0.15029596142233015, -0.10384327969604963]
    - [4.189101660291415e-06, 0.0]
    - [5.506100394961351e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.710232445689855e-05}
  stable: true
  collocation_multipliers:
  - [0.15029596142233015, 0.10384327969604963]
  - [0.15029596142233015, -0.10384327969604963]
  - [4.189101660291415e-06, 0.0]
  - [5.506100394961351e-07, 0.0]
  arclength: 24.317029477270612
  newton_iterations: 5
- parameter: 10.009144676417007
  frequency_hz: 10.0091446764
  initial_state: [0.29810585249449706, -1.1328214982784233, 92.47245813783213, 0.7002811745397863]
  metrics:
    stroke_amplitude_deg: 91.84561409710679
    mean_lift_N: 0.05860044235545853
    mean_lift_gf: 5.975582115753956
    mean_drag_N: 0.0318195805579394
    lift_to_drag: 1.841647228779606
    lift_coefficient: 1.315535849363591
    aero_power_W: 0.24783406070222858
    damping_power_W: 0.0022565818126015586
    input_power_W: 0.2500918985673031
    rotation_amplitude_deg: 68.9173225095339
    alpha_midstroke_deg: 24.470815278304826
    flip_phase_deg: -18.657082820513235
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.49809033075085263, 0.0]
    - [0.14112847321544708, 0.0]
    - [0.0003231669701179696, 0.0]
    - [3.862654779819502e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.022363699638703e-06}
  stable: true
  collocation_multipliers:
  - [0.49809033075085263, 0.0]
  - [0.14112847321544708, 0.0]
  - [0.0003231669701179696, 0.0]
  - [3.862654779819502e-09, 0.0]
  arclength: 24.543590147790717
  newton_iterations: 6
- parameter: 10.028174822900658
  frequency_hz: 10.0281748229
  initial_state: [0.2853971657405734, -1.1337180474471147, 92.6309225835435, 10.73127657572743]
  metrics:
    stroke_amplitude_deg: 91.79026714513273
    mean_lift_N: 0.05873586724916767
    mean_lift_gf: 5.989391611729558
    mean_drag_N: 0.03189032000521566
    lift_to_drag: 1.8418086503854907
    lift_coefficient: 1.3151609224664336
    aero_power_W: 0.24876729820543955
    damping_power_W: 0.0022654359881523933
    input_power_W: 0.25103584065832074
    rotation_amplitude_deg: 68.92760528714238
    alpha_midstroke_deg: 24.466864720798583
    flip_phase_deg: -18.689159630764514
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.0808557194889865, 0.0927732302133748]
    - [0.0808557194889865, -0.0927732302133748]
    - [0.00027832660445621725, 0.0]
    - [2.1171439369097637e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2374586515811762e-05}
  stable: true
  collocation_multipliers:
  - [0.0808557194889865, 0.0927732302133748]
  - [0.0808557194889865, -0.0927732302133748]
  - [0.00027832660445621725, 0.0]
  - [2.1171439369097637e-08, 0.0]
  arclength: 24.77015081831082
  newton_iterations: 6
- parameter: 10.03938207554143
  frequency_hz: 10.0393820755
  initial_state: [0.27796224592539115, -1.1349431395418081, 92.73009271251047, 16.405247962591424]
  metrics:
    stroke_amplitude_deg: 91.75765438281732
    mean_lift_N: 0.05881458015538309
    mean_lift_gf: 5.997418094393405
    mean_drag_N: 0.03192967790144502
    lift_to_drag: 1.84200355346276
    lift_coefficient: 1.3149189994337498
    aero_power_W: 0.24929891475496674
    damping_power_W: 0.002270352678842212
    input_power_W: 0.2515822051014456
    rotation_amplitude_deg: 68.9347573124532
    alpha_midstroke_deg: 24.501015952950397
    flip_phase_deg: -18.708608306322173
    flip_duration: 0.133
    floquet_multipliers:
    - [0.11936903665640211, 0.10056382916398877]
    - [0.11936903665640211, -0.10056382916398877]
    - [4.982475872526224e-06, 0.0]
    - [7.227680573882104e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.142520963042797e-05}
  stable: true
  collocation_multipliers:
  - [0.11936903665640211, 0.10056382916398877]
  - [0.11936903665640211, -0.10056382916398877]
  - [4.982475872526224e-06, 0.0]
  - [7.227680573882104e-07, 0.0]
  arclength: 24.883431153570875
  newton_iterations: 6
- parameter: 10.0476414709167
  frequency_hz: 10.0476414709
  initial_state: [0.27172683502656225, -1.1366332567180433, 92.79007876743404, 21.10030326811375]
  metrics:
    stroke_amplitude_deg: 91.71488577558667
    mean_lift_N: 0.0588543562569726
    mean_lift_gf: 6.0014741279613935
    mean_drag_N: 0.03196156388076221
    lift_to_drag: 1.8414104039632824
    lift_coefficient: 1.314871361575917
    aero_power_W: 0.24968983277507725
    damping_power_W: 0.0022758927181744243
    input_power_W: 0.2519405160105862
    rotation_amplitude_deg: 68.9411405409981
    alpha_midstroke_deg: 24.45475897411079
    flip_phase_deg: -18.727055509185572
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.2013844500208649, 0.05319140444123097]
    - [0.2013844500208649, -0.05319140444123097]
    - [0.0013488996185736124, 0.0]
    - [1.5178236079703802e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010006124884024617}
  stable: true
  collocation_multipliers:
  - [0.2013844500208649, 0.05319140444123097]
  - [0.2013844500208649, -0.05319140444123097]
  - [0.0013488996185736124, 0.0]
  - [1.5178236079703802e-09, 0.0]
  arclength: 24.99671148883093
  newton_iterations: 5
- parameter: 10.0598514897594
  frequency_hz: 10.0598514898
  initial_state: [0.26385063765368044, -1.138693963444408, 92.94458763397957, 23.87129112829525]
  metrics:
    stroke_amplitude_deg: 91.68283255650607
    mean_lift_N: 0.05894163273596806
    mean_lift_gf: 6.010373852025723
    mean_drag_N: 0.03200147419565037
    lift_to_drag: 1.8418411719288663
    lift_coefficient: 1.3145452780003632
    aero_power_W: 0.2502497221157875
    damping_power_W: 0.0022807275046775096
    input_power_W: 0.25252886959206167
    rotation_amplitude_deg: 68.94360048253866
    alpha_midstroke_deg: 24.493947411181168
    flip_phase_deg: -18.748803621427005
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.09651113199383865, 0.09098846583360362]
    - [0.09651113199383865, -0.09098846583360362]
    - [0.0004242762369546479, 0.0]
    - [1.2546237991456245e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.256822857100918e-06}
  stable: true
  collocation_multipliers:
  - [0.09651113199383865, 0.09098846583360362]
  - [0.09651113199383865, -0.09098846583360362]
  - [0.0004242762369546479, 0.0]
  - [1.2546237991456245e-08, 0.0]
  arclength: 25.143975924668997
  newton_iterations: 5
- parameter: 10.07698265282482
  frequency_hz: 10.0769826528
  initial_state: [0.2521404586749944, -1.1422790631614896, 93.20713650053781, 23.16739392520252]
  metrics:
    stroke_amplitude_deg: 91.62023206955155
    mean_lift_N: 0.05904506685862483
    mean_lift_gf: 6.020921197210549
    mean_drag_N: 0.0320557279188143
    lift_to_drag: 1.8419505870577912
    lift_coefficient: 1.3141725544227985
    aero_power_W: 0.25100435583332675
    damping_power_W: 0.002288708934042237
    input_power_W: 0.25330179557098115
    rotation_amplitude_deg: 68.94807660307767
    alpha_midstroke_deg: 24.471406057520895
    flip_phase_deg: -18.785533862873336
    flip_duration: 0.133
    floquet_multipliers:
    - [0.31365181681132687, 0.0]
    - [0.1678568734465096, 0.0]
    - [0.003696345654723245, 0.0]
    - [4.895100335885427e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.4467989429275375e-05}
  stable: true
  collocation_multipliers:
  - [0.31365181681132687, 0.0]
  - [0.1678568734465096, 0.0]
  - [0.003696345654723245, 0.0]
  - [4.895100335885427e-10, 0.0]
  arclength: 25.335419691258487
  newton_iterations: 7
- parameter: 10.085300645316437
  frequency_hz: 10.0853006453
  initial_state: [0.2463035452328244, -1.1439805047184486, 93.36154057351342, 20.095205365398783]
  metrics:
    stroke_amplitude_deg: 91.58537320137692
    mean_lift_N: 0.059089755369685096
    mean_lift_gf: 6.025478157136749
    mean_drag_N: 0.032083055904954604
    lift_to_drag: 1.841774534967532
    lift_coefficient: 1.3139983682595906
    aero_power_W: 0.25137634776313605
    damping_power_W: 0.0022935131791750676
    input_power_W: 0.2536605581838741
    rotation_amplitude_deg: 68.95573773032301
    alpha_midstroke_deg: 24.46970790016325
    flip_phase_deg: -18.806426925636387
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.18375859822199414, 0.07135203848262925]
    - [0.18375859822199414, -0.07135203848262925]
    - [0.0032386332758268504, 0.0]
    - [7.488983947177578e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.667404386242812e-05}
  stable: true
  collocation_multipliers:
  - [0.18375859822199414, 0.07135203848262925]
  - [0.18375859822199414, -0.07135203848262925]
  - [0.0032386332758268504, 0.0]
  - [7.488983947177578e-10, 0.0]
  arclength: 25.45028595121218
  newton_iterations: 4
- parameter: 10.096784616473244
  frequency_hz: 10.0967846165
  initial_state: [0.23850803058779022, -1.145645591711624, 93.5937628743529, 14.030292948308327]
  metrics:
    stroke_amplitude_deg: 91.54354093603288
    mean_lift_N: 0.059157107065116496
    mean_lift_gf: 6.032346118717044
    mean_drag_N: 0.032116992840372734
    lift_to_drag: 1.8419254679022417
    lift_coefficient: 1.313705144600862
    aero_power_W: 0.2518641620328098
    damping_power_W: 0.002298781310854638
    input_power_W: 0.2541639097323996
    rotation_amplitude_deg: 68.95766601084291
    alpha_midstroke_deg: 24.449221248359546
    flip_phase_deg: -18.833109362454945
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.1940092938996355, 0.057047322631691606]
    - [0.1940092938996355, -0.057047322631691606]
    - [0.002994654757068467, 0.0]
    - [7.896621968986201e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.802226430073813e-06}
  stable: true
  collocation_multipliers:
  - [0.1940092938996355, 0.057047322631691606]
  - [0.1940092938996355, -0.057047322631691606]
  - [0.002994654757068467, 0.0]
  - [7.896621968986201e-10, 0.0]
  arclength: 25.599612089151982
  newton_iterations: 5
- parameter: 10.111414939059845
  frequency_hz: 10.1114149391
  initial_state: [0.22838667603116156, -1.146778040038912, 93.91072048125716, 3.2110003384731782]
  metrics:
    stroke_amplitude_deg: 91.48484847127446
    mean_lift_N: 0.05923607779844195
    mean_lift_gf: 6.040398892429316
    mean_drag_N: 0.03215991426795236
    lift_to_drag: 1.8419227521844244
    lift_coefficient: 1.3133384355268378
    aero_power_W: 0.25248390099485424
    damping_power_W: 0.002306475279936243
    input_power_W: 0.2547817089513381
    rotation_amplitude_deg: 68.97170463405173
    alpha_midstroke_deg: 24.520698018644794
    flip_phase_deg: -18.871044115573397
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.26482182733689436, 0.0]
    - [0.18114440189056727, 0.0]
    - [0.007474190206583859, 0.0]
    - [2.776292847797071e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.401862515186046e-05}
  stable: true
  collocation_multipliers:
  - [0.26482182733689436, 0.0]
  - [0.18114440189056727, 0.0]
  - [0.007474190206583859, 0.0]
  - [2.776292847797071e-10, 0.0]
  arclength: 25.793736068473724
  newton_iterations: 5
- parameter: 10.130953371011575
  frequency_hz: 10.130953371
  initial_state: [0.21500225771640658, -1.1460187886215283, 94.32320981395249, -12.278042368684291]
  metrics:
    stroke_amplitude_deg: 91.4074488177218
    mean_lift_N: 0.059339414410812
    mean_lift_gf: 6.050936294332112
    mean_drag_N: 0.032211086872136654
    lift_to_drag: 1.8422046622134314
    lift_coefficient: 1.3127802019921913
    aero_power_W: 0.25326812315569225
    damping_power_W: 0.0023158633584798843
    input_power_W: 0.2555882873949626
    rotation_amplitude_deg: 68.97550244987232
    alpha_midstroke_deg: 24.48185378654957
    flip_phase_deg: -18.924547919416565
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.43364028664519594, 0.0]
    - [0.15035267175095815, 0.0]
    - [0.021385910027832643, 0.0]
    - [7.33660347561147e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.682737825856926e-05}
  stable: true
  collocation_multipliers:
  - [0.43364028664519594, 0.0]
  - [0.15035267175095815, 0.0]
  - [0.021385910027832643, 0.0]
  - [7.33660347561147e-11, 0.0]
  arclength: 26.046097241591987
  newton_iterations: 6
- parameter: 10.150691960364707
  frequency_hz: 10.1506919604
  initial_state: [0.20136968926116047, -1.1428029570756972, 94.67110825144978, -24.41162685278828]
  metrics:
    stroke_amplitude_deg: 91.32413090086834
    mean_lift_N: 0.059435424474195905
    mean_lift_gf: 6.060726596156272
    mean_drag_N: 0.03225913243753807
    lift_to_drag: 1.8424371637792207
    lift_coefficient: 1.3121864442942075
    aero_power_W: 0.25402620177007784
    damping_power_W: 0.002325521114749177
    input_power_W: 0.2563669695467471
    rotation_amplitude_deg: 68.98574073050823
    alpha_midstroke_deg: 24.456038101324662
    flip_phase_deg: -18.983305412246924
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.337239971976891, 0.0]
    - [0.1631037855170848, 0.0]
    - [0.022076664188643076, 0.0]
    - [8.44228504666566e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.9472021481664804e-05}
  stable: true
  collocation_multipliers:
  - [0.337239971976891, 0.0]
  - [0.1631037855170848, 0.0]
  - [0.022076664188643076, 0.0]
  - [8.44228504666566e-11, 0.0]
  arclength: 26.29845841471025
  newton_iterations: 6
- parameter: 10.169965140763091
  frequency_hz: 10.1699651408
  initial_state: [0.18792648297118517, -1.1381972710475536, 94.89154556847518, -28.07871409621474]
  metrics:
    stroke_amplitude_deg: 91.2360110358148
    mean_lift_N: 0.05951965793945521
    mean_lift_gf: 6.069316019176295
    mean_drag_N: 0.03230234928670051
    lift_to_drag: 1.8425798511181533
    lift_coefficient: 1.3116002508302935
    aero_power_W: 0.2547294959408221
    damping_power_W: 0.0023351425110515055
    input_power_W: 0.25708582274303315
    rotation_amplitude_deg: 68.98951978584137
    alpha_midstroke_deg: 24.505510894608186
    flip_phase_deg: -19.04444886326361
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.20078108337974507, 0.04451900099710793]
    - [0.20078108337974507, -0.04451900099710793]
    - [0.012846006052098685, 0.0]
    - [1.8276546173352233e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.240163122767184e-05}
  stable: true
  collocation_multipliers:
  - [0.20078108337974507, 0.04451900099710793]
  - [0.20078108337974507, -0.04451900099710793]
  - [0.012846006052098685, 0.0]
  - [1.8276546173352233e-10, 0.0]
  arclength: 26.550819587828514
  newton_iterations: 6
- parameter: 10.188757040140366
  frequency_hz: 10.1887570401
  initial_state: [0.1746274140598817, -1.133783354435734, 94.97142856659488, -21.750505389296976]
  metrics:
    stroke_amplitude_deg: 91.1401944174578
    mean_lift_N: 0.05959096009236256
    mean_lift_gf: 6.07658681531028
    mean_drag_N: 0.03234171857397718
    lift_to_drag: 1.8425415444778093
    lift_coefficient: 1.3110843697347812
    aero_power_W: 0.25537394985482365
    damping_power_W: 0.002344780276633736
    input_power_W: 0.2577353999294968
    rotation_amplitude_deg: 69.00105721145043
    alpha_midstroke_deg: 24.48480933923739
    flip_phase_deg: -19.105285806145897
    flip_duration: 0.132
    floquet_multipliers:
    - [0.1492852728627324, 0.0782008137775849]
    - [0.1492852728627324, -0.0782008137775849]
    - [0.0019753918932952827, 0.0]
    - [2.0996349006973894e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.467795283056784e-05}
  stable: true
  collocation_multipliers:
  - [0.1492852728627324, 0.0782008137775849]
  - [0.1492852728627324, -0.0782008137775849]
  - [0.0019753918932952827, 0.0]
  - [2.0996349006973894e-09, 0.0]
  arclength: 26.803180760946777
  newton_iterations: 6
- parameter: 10.208143210793198
  frequency_hz: 10.2081432108
  initial_state: [0.16095684304563637, -1.1308904537486901, 95.0035012856065, -10.998017028640765]
  metrics:
    stroke_amplitude_deg: 91.03564161224485
    mean_lift_N: 0.05966020367876847
    mean_lift_gf: 6.083647696080565
    mean_drag_N: 0.03238212318025009
    lift_to_drag: 1.8423808515173372
    lift_coefficient: 1.3106323389183643
    aero_power_W: 0.25599593098664025
    damping_power_W: 0.002354160203452455
    input_power_W: 0.2583615212377435
    rotation_amplitude_deg: 69.00738818025053
    alpha_midstroke_deg: 24.476962086886164
    flip_phase_deg: -19.160355106225065
    flip_duration: 0.132
    floquet_multipliers:
    - [0.14486747451128554, 0.08404550610031584]
    - [0.14486747451128554, -0.08404550610031584]
    - [0.00025339021960420747, 0.0]
    - [1.6953392917104054e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.424051846423882e-05}
  stable: true
  collocation_multipliers:
  - [0.14486747451128554, 0.08404550610031584]
  - [0.14486747451128554, -0.08404550610031584]
  - [0.00025339021960420747, 0.0]
  - [1.6953392917104054e-08, 0.0]
  arclength: 27.05554193406504
  newton_iterations: 6
- parameter: 10.228140223272062
  frequency_hz: 10.2281402233
  initial_state: [0.14694470628019007, -1.1299797313145763, 95.03267935235583, 0.8788409940292194]
  metrics:
    stroke_amplitude_deg: 90.92264664583851
    mean_lift_N: 0.059728493846580535
    mean_lift_gf: 6.09061135521106
    mean_drag_N: 0.032423130534454725
    lift_to_drag: 1.8421569065673509
    lift_coefficient: 1.310257486382257
    aero_power_W: 0.2565906476112716
    damping_power_W: 0.0023630318296982006
    input_power_W: 0.2589628493489388
    rotation_amplitude_deg: 69.01833095001943
    alpha_midstroke_deg: 24.47888606239442
    flip_phase_deg: -19.20670051959435
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.14410841345609798, 0.08989172075069182]
    - [0.14410841345609798, -0.08989172075069182]
    - [6.894323767694154e-05, 0.0]
    - [6.245145310067173e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.5410129260150206e-05}
  stable: true
  collocation_multipliers:
  - [0.14410841345609798, 0.08989172075069182]
  - [0.14410841345609798, -0.08989172075069182]
  - [6.894323767694154e-05, 0.0]
  - [6.245145310067173e-08, 0.0]
  arclength: 27.307903107183304
  newton_iterations: 6
- parameter: 10.248503484998603
  frequency_hz: 10.248503485
  initial_state: [0.13271378194214498, -1.131302911766233, 95.05572495420368, 13.87103419916694]
  metrics:
    stroke_amplitude_deg: 90.8006372788261
    mean_lift_N: 0.059793013392549756
    mean_lift_gf: 6.097190517918938
    mean_drag_N: 0.0324640151628595
    lift_to_drag: 1.8418243428174599
    lift_coefficient: 1.3099789372701447
    aero_power_W: 0.2571455798682442
    damping_power_W: 0.0023714130489772
    input_power_W: 0.25952405949555557
    rotation_amplitude_deg: 69.02392548004316
    alpha_midstroke_deg: 24.49070904266599
    flip_phase_deg: -19.24437428681142
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.15406982686504428, 0.09375413048260829]
    - [0.15406982686504428, -0.09375413048260829]
    - [-1.1412443506940752e-06, 1.5097981965120896e-06]
    - [-1.1412443506940752e-06, -1.5097981965120896e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.722899120757386e-05}
  stable: true
  collocation_multipliers:
  - [0.15406982686504428, 0.09375413048260829]
  - [0.15406982686504428, -0.09375413048260829]
  - [-1.1412443506940752e-06, 1.5097981965120896e-06]
  - [-1.1412443506940752e-06, -1.5097981965120896e-06]
  arclength: 27.560264280301567
  newton_iterations: 6
- parameter: 10.269113929583815
  frequency_hz: 10.2691139296
  initial_state: [0.11834090789021752, -1.1350646541131046, 95.08050619984238, 27.39327284922369]
  metrics:
    stroke_amplitude_deg: 90.67103426051534
    mean_lift_N: 0.05985343191692324
    mean_lift_gf: 6.103351492805722
    mean_drag_N: 0.032504569556249564
    lift_to_drag: 1.8413851570421853
    lift_coefficient: 1.309780574196125
    aero_power_W: 0.2576585728298194
    damping_power_W: 0.002379327768010922
    input_power_W: 0.260043294217955
    rotation_amplitude_deg: 69.03085477842049
    alpha_midstroke_deg: 24.505615453544113
    flip_phase_deg: -19.273641698409165
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.1285372041260316, 0.10356138104504899]
    - [0.1285372041260316, -0.10356138104504899]
    - [-2.393939741752243e-06, 0.0]
    - [-2.0537792881175186e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0741239034492317e-05}
  stable: true
  collocation_multipliers:
  - [0.1285372041260316, 0.10356138104504899]
  - [0.1285372041260316, -0.10356138104504899]
  - [-2.393939741752243e-06, 0.0]
  - [-2.0537792881175186e-06, 0.0]
  arclength: 27.81262545341983
  newton_iterations: 6
- parameter: 10.29183077901435
  frequency_hz: 10.291830779
  initial_state: [0.1029699702805273, -1.140911273605956, 95.22619086518345, 33.9781536113422]
  metrics:
    stroke_amplitude_deg: 90.5379113860613
    mean_lift_N: 0.059927509343860465
    mean_lift_gf: 6.11090528813208
    mean_drag_N: 0.032545143674520036
    lift_to_drag: 1.841365641005862
    lift_coefficient: 1.3094610435798315
    aero_power_W: 0.25819223461654955
    damping_power_W: 0.002386758767989555
    input_power_W: 0.2606143778884807
    rotation_amplitude_deg: 69.03477299716671
    alpha_midstroke_deg: 24.53187832217983
    flip_phase_deg: -19.30127896626812
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.40020768013856745, 0.0]
    - [0.14750115317559348, 0.0]
    - [0.0022860861140322542, 0.0]
    - [1.0609834664393065e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013577341445343617}
  stable: true
  collocation_multipliers:
  - [0.40020768013856745, 0.0]
  - [0.14750115317559348, 0.0]
  - [0.0022860861140322542, 0.0]
  - [1.0609834664393065e-09, 0.0]
  arclength: 28.064986626538094
  newton_iterations: 7
- parameter: 10.302903400974586
  frequency_hz: 10.302903401
  initial_state: [0.09494114665120577, -1.14442823514078, 95.34930116034964, 31.396145493028758]
  metrics:
    stroke_amplitude_deg: 90.45212172751636
    mean_lift_N: 0.05994515717134939
    mean_lift_gf: 6.11270486571351
    mean_drag_N: 0.032567003139306085
    lift_to_drag: 1.8406715814449564
    lift_coefficient: 1.3095132631374635
    aero_power_W: 0.2584054063910399
    damping_power_W: 0.0023911486832218325
    input_power_W: 0.26081203581173884
    rotation_amplitude_deg: 69.04092228644137
    alpha_midstroke_deg: 24.46973589775572
    flip_phase_deg: -19.309470799460826
    flip_duration: 0.133
    floquet_multipliers:
    - [0.6117077245644147, 0.0]
    - [0.12897453230350645, 0.0]
    - [0.00955964017039133, 0.0]
    - [1.9551193330341787e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.935591671948591e-05}
  stable: true
  collocation_multipliers:
  - [0.6117077245644147, 0.0]
  - [0.12897453230350645, 0.0]
  - [0.00955964017039133, 0.0]
  - [1.9551193330341787e-10, 0.0]
  arclength: 28.21640333040905
  newton_iterations: 5
- parameter: 10.318422131322869
  frequency_hz: 10.3184221313
  initial_state: [0.08378086722997925, -1.1482410612459213, 95.59410036379984, 20.496253913496385]
  metrics:
    stroke_amplitude_deg: 90.33339100448876
    mean_lift_N: 0.059969928880396824
    mean_lift_gf: 6.115230877047393
    mean_drag_N: 0.03259558624170685
    lift_to_drag: 1.8398174659507682
    lift_coefficient: 1.3095524456088132
    aero_power_W: 0.2586873011895777
    damping_power_W: 0.0023970137726246447
    input_power_W: 0.2610789953200143
    rotation_amplitude_deg: 69.04569244982217
    alpha_midstroke_deg: 24.527445006522743
    flip_phase_deg: -19.320122583824443
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.5146733069318061, 0.0]
    - [0.13403166456326948, 0.0]
    - [0.010836991064902195, 0.0]
    - [2.000737766946485e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.0375603872590523e-05}
  stable: true
  collocation_multipliers:
  - [0.5146733069318061, 0.0]
  - [0.13403166456326948, 0.0]
  - [0.010836991064902195, 0.0]
  - [2.000737766946485e-10, 0.0]
  arclength: 28.413245045441297
  newton_iterations: 6
- parameter: 10.33448043783777
  frequency_hz: 10.3344804378
  initial_state: [0.07265255484544438, -1.1500011554346157, 95.89086323148292, 4.3374730607668965]
  metrics:
    stroke_amplitude_deg: 90.22159591849757
    mean_lift_N: 0.06000467084474782
    mean_lift_gf: 6.118773571479335
    mean_drag_N: 0.032621045793270576
    lift_to_drag: 1.8394465715481825
    lift_coefficient: 1.3094813693339369
    aero_power_W: 0.25897002563026433
    damping_power_W: 0.0024020859563174475
    input_power_W: 0.26137417918642397
    rotation_amplitude_deg: 69.04865638364082
    alpha_midstroke_deg: 24.490111529698325
    flip_phase_deg: -19.3310598177505
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.5792868154496288, 0.0]
    - [0.1292165439837747, 0.0]
    - [0.01922576926199137, 0.0]
    - [1.0824351280743481e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.910497695780793e-06}
  stable: true
  collocation_multipliers:
  - [0.5792868154496288, 0.0]
  - [0.1292165439837747, 0.0]
  - [0.01922576926199137, 0.0]
  - [1.0824351280743481e-10, 0.0]
  arclength: 28.610086760473543
  newton_iterations: 5
- parameter: 10.344897333010401
  frequency_hz: 10.344897333
  initial_state: [0.06536413240373275, -1.1498575638681137, 96.08386909192816, -7.579316552071619]
  metrics:
    stroke_amplitude_deg: 90.14579569422256
    mean_lift_N: 0.06002353316306712
    mean_lift_gf: 6.120696992659789
    mean_drag_N: 0.03263701987322962
    lift_to_drag: 1.839124203012824
    lift_coefficient: 1.3094556807323463
    aero_power_W: 0.2591364056318758
    damping_power_W: 0.0024054055869006216
    input_power_W: 0.26154556281346086
    rotation_amplitude_deg: 69.04852121610078
    alpha_midstroke_deg: 24.53761235931123
    flip_phase_deg: -19.337144594707286
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.5598320383349453, 0.0]
    - [0.13035965782445388, 0.0]
    - [0.01823814105575728, 0.0]
    - [1.2103626731120416e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4343943151233981e-05}
  stable: true
  collocation_multipliers:
  - [0.5598320383349453, 0.0]
  - [0.13035965782445388, 0.0]
  - [0.01823814105575728, 0.0]
  - [1.2103626731120416e-10, 0.0]
  arclength: 28.738033875244504
  newton_iterations: 6
- parameter: 10.355271887172798
  frequency_hz: 10.3552718872
  initial_state: [0.05811973644984422, -1.1486721501098955, 96.25998623977799, -18.885409633332497]
  metrics:
    stroke_amplitude_deg: 90.0701396166829
    mean_lift_N: 0.06004136094173477
    mean_lift_gf: 6.122514920154667
    mean_drag_N: 0.03265208969906446
    lift_to_drag: 1.8388213892311787
    lift_coefficient: 1.3094183254929448
    aero_power_W: 0.2592927768896418
    damping_power_W: 0.0024086345206714016
    input_power_W: 0.2617085882708071
    rotation_amplitude_deg: 69.05006498523385
    alpha_midstroke_deg: 24.505974241000768
    flip_phase_deg: -19.34318791625624
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.5650960746479677, 0.0]
    - [0.13146045378902907, 0.0]
    - [0.015112565254562643, 0.0]
    - [1.286698314344491e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.742309888005469e-05}
  stable: true
  collocation_multipliers:
  - [0.5650960746479677, 0.0]
  - [0.13146045378902907, 0.0]
  - [0.015112565254562643, 0.0]
  - [1.286698314344491e-10, 0.0]
  arclength: 28.865980990015466
  newton_iterations: 6
- parameter: 10.36558870262415
  frequency_hz: 10.3655887026
  initial_state: [0.05091988590576849, -1.1465767350383387, 96.40743003023589, -28.474375594982593]
  metrics:
    stroke_amplitude_deg: 89.99433658587941
    mean_lift_N: 0.06005784048123218
    mean_lift_gf: 6.124195365515459
    mean_drag_N: 0.03266618164332598
    lift_to_drag: 1.8385326187489253
    lift_coefficient: 1.309374801403841
    aero_power_W: 0.2594380964396522
    damping_power_W: 0.002411787822752797
    input_power_W: 0.2618617600730967
    rotation_amplitude_deg: 69.05320864559641
    alpha_midstroke_deg: 24.547275877971867
    flip_phase_deg: -19.349152491798378
    flip_duration: 0.134
    floquet_multipliers:
    - [0.46815868246194003, 0.0]
    - [0.1361220886614508, 0.0]
    - [0.013003240574338805, 0.0]
    - [1.9800047958024648e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.5351450659965203e-05}
  stable: true
  collocation_multipliers:
  - [0.46815868246194003, 0.0]
  - [0.1361220886614508, 0.0]
  - [0.013003240574338805, 0.0]
  - [1.9800047958024648e-10, 0.0]
  arclength: 28.993928104786427
  newton_iterations: 6
- parameter: 10.375769536295572
  frequency_hz: 10.3757695363
  initial_state: [0.043829107661321545, -1.143814282125284, 96.51647585874213, -35.370519153321304]
  metrics:
    stroke_amplitude_deg: 89.9192016820113
    mean_lift_N: 0.060073263759229695
    mean_lift_gf: 6.125768102178593
    mean_drag_N: 0.03267904772937017
    lift_to_drag: 1.8382807313335228
    lift_coefficient: 1.3093274721861001
    aero_power_W: 0.259571285663993
    damping_power_W: 0.002414823902135713
    input_power_W: 0.26200495498884613
    rotation_amplitude_deg: 69.05474038083233
    alpha_midstroke_deg: 24.507470479312936
    flip_phase_deg: -19.355051711911585
    flip_duration: 0.134
    floquet_multipliers:
    - [0.45528777032750034, 0.0]
    - [0.13726127726686382, 0.0]
    - [0.012384001278350239, 0.0]
    - [2.160594120711827e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.192773403161565e-05}
  stable: true
  collocation_multipliers:
  - [0.45528777032750034, 0.0]
  - [0.13726127726686382, 0.0]
  - [0.012384001278350239, 0.0]
  - [2.160594120711827e-10, 0.0]
  arclength: 29.12187521955739
  newton_iterations: 6
- parameter: 10.385882709542214
  frequency_hz: 10.3858827095
  initial_state: [0.036774519363334784, -1.1406037192816667, 96.58118673613528, -39.066997918385596]
  metrics:
    stroke_amplitude_deg: 89.84310607821742
    mean_lift_N: 0.0600866109500805
    mean_lift_gf: 6.12712913686942
    mean_drag_N: 0.03269100992746578
    lift_to_drag: 1.8380163562826473
    lift_coefficient: 1.309284230150642
    aero_power_W: 0.25969259821665625
    damping_power_W: 0.002417839681783892
    input_power_W: 0.2621352799129404
    rotation_amplitude_deg: 69.0555860284134
    alpha_midstroke_deg: 24.542818222542316
    flip_phase_deg: -19.36063643075826
    flip_duration: 0.1345
    floquet_multipliers:
    - [0.47084242324303993, 0.0]
    - [0.13707386849930503, 0.0]
    - [0.011961797442004476, 0.0]
    - [2.299004271505043e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.476791719337397e-05}
  stable: true
  collocation_multipliers:
  - [0.47084242324303993, 0.0]
  - [0.13707386849930503, 0.0]
  - [0.011961797442004476, 0.0]
  - [2.299004271505043e-10, 0.0]
  arclength: 29.24982233432835
  newton_iterations: 5
- parameter: 10.398005724295091
  frequency_hz: 10.3980057243
  initial_state: [0.027722343482892146, -1.1358177481778107, 96.5582365381118, -38.13128807111825]
  metrics:
    stroke_amplitude_deg: 89.72779172751702
    mean_lift_N: 0.060081125684522514
    mean_lift_gf: 6.126569795447224
    mean_drag_N: 0.03270849808013557
    lift_to_drag: 1.8368659281549469
    lift_coefficient: 1.3094730620937567
    aero_power_W: 0.2597870968421392
    damping_power_W: 0.0024224957771610683
    input_power_W: 0.2621957799271696
    rotation_amplitude_deg: 69.06207007935798
    alpha_midstroke_deg: 24.534000627903392
    flip_phase_deg: -19.36013771375582
    flip_duration: 0.13475
    floquet_multipliers:
    - [0.4678040171621183, 0.0]
    - [0.13778185223227202, 0.0]
    - [0.009931819156848048, 0.0]
    - [2.8495601620896665e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.2680833133587886e-05}
  stable: true
  collocation_multipliers:
  - [0.4678040171621183, 0.0]
  - [0.13778185223227202, 0.0]
  - [0.009931819156848048, 0.0]
  - [2.8495601620896665e-10, 0.0]
  arclength: 29.416153583530598
  newton_iterations: 5
- parameter: 10.416174559979915
  frequency_hz: 10.41617456
  initial_state: [0.01543662203635568, -1.1309126097187499, 96.50539642615333, -30.30153739818681]
  metrics:
    stroke_amplitude_deg: 89.59948013946969
    mean_lift_N: 0.060109083068862694
    mean_lift_gf: 6.129420655255637
    mean_drag_N: 0.032723245770681864
    lift_to_drag: 1.8368924491810943
    lift_coefficient: 1.3092578775496884
    aero_power_W: 0.25997592486729104
    damping_power_W: 0.0024271463079753057
    input_power_W: 0.26242848954089304
    rotation_amplitude_deg: 69.06351499687226
    alpha_midstroke_deg: 24.52151801319762
    flip_phase_deg: -19.37393562642511
    flip_duration: 0.13475
    floquet_multipliers:
    - [0.32683786188115194, 0.0]
    - [0.15687784180059156, 0.0]
    - [0.0077346373003362705, 0.0]
    - [4.815334256094383e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.685825525711998e-05}
  stable: true
  collocation_multipliers:
  - [0.32683786188115194, 0.0]
  - [0.15687784180059156, 0.0]
  - [0.0077346373003362705, 0.0]
  - [4.815334256094383e-10, 0.0]
  arclength: 29.63238420749352
  newton_iterations: 6
- parameter: 10.432275774160782
  frequency_hz: 10.4322757742
  initial_state: [0.0036834958873802597, -1.12693459099521, 96.38186269662349, -20.544966667014393]
  metrics:
    stroke_amplitude_deg: 89.44862414917627
    mean_lift_N: 0.06009849205754801
    mean_lift_gf: 6.128340672660696
    mean_drag_N: 0.03274003179640507
    lift_to_drag: 1.8356271744411368
    lift_coefficient: 1.3093950615260688
    aero_power_W: 0.2600481474237273
    damping_power_W: 0.00243255568539865
    input_power_W: 0.2624804752764026
    rotation_amplitude_deg: 69.06530602993203
    alpha_midstroke_deg: 24.544680097454748
    flip_phase_deg: -19.376381124828203
    flip_duration: 0.135
    floquet_multipliers:
    - [0.3834813516503609, 0.0]
    - [0.14756042041878728, 0.0]
    - [0.005114976048775131, 0.0]
    - [6.759472617041166e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.679987457313975e-07}
  stable: true
  collocation_multipliers:
  - [0.3834813516503609, 0.0]
  - [0.14756042041878728, 0.0]
  - [0.005114976048775131, 0.0]
  - [6.759472617041166e-10, 0.0]
  arclength: 29.84861483145644
  newton_iterations: 6
- parameter: 10.449208287530151
  frequency_hz: 10.4492082875
  initial_state: [-0.008124664618878535, -1.1246500583909895, 96.28735862056914, -10.713665260301156]
  metrics:
    stroke_amplitude_deg: 89.30748546817446
    mean_lift_N: 0.0601005889265321
    mean_lift_gf: 6.128554493790652
    mean_drag_N: 0.032751809694741826
    lift_to_drag: 1.8350310864251573
    lift_coefficient: 1.3093290488347782
    aero_power_W: 0.26013560637340927
    damping_power_W: 0.0024375154742749747
    input_power_W: 0.26258032207129534
    rotation_amplitude_deg: 69.06533494648782
    alpha_midstroke_deg: 24.54438829993988
    flip_phase_deg: -19.385864694301013
    flip_duration: 0.1355
    floquet_multipliers:
    - [0.4474049334793778, 0.0]
    - [0.13903330035359623, 0.0]
    - [0.009519103065811439, 0.0]
    - [3.5110980495932836e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7421032750271364e-05}
  stable: true
  collocation_multipliers:
  - [0.4474049334793778, 0.0]
  - [0.13903330035359623, 0.0]
  - [0.009519103065811439, 0.0]
  - [3.5110980495932836e-10, 0.0]
  arclength: 30.064845455419363
  newton_iterations: 5
- parameter: 10.471531008626794
  frequency_hz: 10.4715310086
  initial_state: [-0.024003018480702673, -1.1239161394586425, 96.13002093146645, 4.041268331701658]
  metrics:
    stroke_amplitude_deg: 89.10272554356631
    mean_lift_N: 0.06008267232091991
    mean_lift_gf: 6.126727508468225
    mean_drag_N: 0.03276483925125562
    lift_to_drag: 1.8337545275341895
    lift_coefficient: 1.3093612020216383
    aero_power_W: 0.2601816531704161
    damping_power_W: 0.002444904266056588
    input_power_W: 0.26261205597125314
    rotation_amplitude_deg: 69.07659581322108
    alpha_midstroke_deg: 24.49905126868488
    flip_phase_deg: -19.39620475226784
    flip_duration: 0.13575
    floquet_multipliers:
    - [0.1842600953328714, 0.06941006866769042]
    - [0.1842600953328714, -0.06941006866769042]
    - [0.00014485941226379244, 0.0]
    - [3.8792049800129345e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.52201046745319e-05}
  stable: true
  collocation_multipliers:
  - [0.1842600953328714, 0.06941006866769042]
  - [0.1842600953328714, -0.06941006866769042]
  - [0.00014485941226379244, 0.0]
  - [3.8792049800129345e-08, 0.0]
  arclength: 30.345945266571164
  newton_iterations: 7
- parameter: 10.48469366248265
  frequency_hz: 10.4846936625
  initial_state: [-0.03325033981792486, -1.1249437874410912, 96.03692439138689, 13.278998802651145]
  metrics:
    stroke_amplitude_deg: 88.98175250923998
    mean_lift_N: 0.060069580533981745
    mean_lift_gf: 6.1253925177284545
    mean_drag_N: 0.03276866249148466
    lift_to_drag: 1.8331410551038376
    lift_coefficient: 1.3093440184968845
    aero_power_W: 0.2601745121739143
    damping_power_W: 0.002448698672585862
    input_power_W: 0.26261326921486194
    rotation_amplitude_deg: 69.07281963455884
    alpha_midstroke_deg: 24.497470655001038
    flip_phase_deg: -19.403742901694887
    flip_duration: 0.13575
    floquet_multipliers:
    - [0.3175894673685015, 0.0]
    - [0.1582372423105887, 0.0]
    - [0.0016498779629515905, 0.0]
    - [2.7305378614298147e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.785654726410764e-05}
  stable: true
  collocation_multipliers:
  - [0.3175894673685015, 0.0]
  - [0.1582372423105887, 0.0]
  - [0.0016498779629515905, 0.0]
  - [2.7305378614298147e-09, 0.0]
  arclength: 30.514605153262245
  newton_iterations: 6
- parameter: 10.498025886713231
  frequency_hz: 10.4980258867
  initial_state: [-0.042252664465495325, -1.126849655976665, 95.97140183067883, 21.910232018957753]
  metrics:
    stroke_amplitude_deg: 88.87282259255025
    mean_lift_N: 0.06006720100865942
    mean_lift_gf: 6.125149873673418
    mean_drag_N: 0.0327694710878222
    lift_to_drag: 1.8330232077191386
    lift_coefficient: 1.3091720978699035
    aero_power_W: 0.26019002852429296
    damping_power_W: 0.002452253224799605
    input_power_W: 0.2626550084205836
    rotation_amplitude_deg: 69.07330891291927
    alpha_midstroke_deg: 24.533572120125978
    flip_phase_deg: -19.41638017289185
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.41507432679496736, 0.0]
    - [0.14266763956474737, 0.0]
    - [0.0043268839448604105, 0.0]
    - [8.500415382966773e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.8453945605511826e-05}
  stable: true
  collocation_multipliers:
  - [0.41507432679496736, 0.0]
  - [0.14266763956474737, 0.0]
  - [0.0043268839448604105, 0.0]
  - [8.500415382966773e-10, 0.0]
  arclength: 30.683265039953326
  newton_iterations: 5
- parameter: 10.514170153998208
  frequency_hz: 10.514170154
  initial_state: [-0.05384694185669873, -1.1312386837235, 95.83565474882813, 34.84465644049466]
  metrics:
    stroke_amplitude_deg: 88.70983413216499
    mean_lift_N: 0.06003135347322923
    mean_lift_gf: 6.121494442366071
    mean_drag_N: 0.03277092445318176
    lift_to_drag: 1.8318480322089516
    lift_coefficient: 1.309173391183378
    aero_power_W: 0.2601177072512991
    damping_power_W: 0.002457827810328716
    input_power_W: 0.26256938044749933
    rotation_amplitude_deg: 69.07689265012657
    alpha_midstroke_deg: 24.56817396190187
    flip_phase_deg: -19.42911610511698
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.29748593800905115, 0.0]
    - [0.1620151449096748, 0.0]
    - [0.0004418526448310254, 0.0]
    - [1.1159132663302268e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.343995372962554e-05}
  stable: true
  collocation_multipliers:
  - [0.29748593800905115, 0.0]
  - [0.1620151449096748, 0.0]
  - [0.0004418526448310254, 0.0]
  - [1.1159132663302268e-08, 0.0]
  arclength: 30.90252289265173
  newton_iterations: 6
- parameter: 10.53095722309088
  frequency_hz: 10.5309572231
  initial_state: [-0.06544397343269472, -1.1373568076534575, 95.74165307930794, 46.372528437717605]
  metrics:
    stroke_amplitude_deg: 88.55477175664575
    mean_lift_N: 0.06000464871270106
    mean_lift_gf: 6.118771314638644
    mean_drag_N: 0.03276731855180202
    lift_to_drag: 1.8312346375807167
    lift_coefficient: 1.3089945409342214
    aero_power_W: 0.26005525892571424
    damping_power_W: 0.0024631385560837183
    input_power_W: 0.26251692485416045
    rotation_amplitude_deg: 69.07850758854225
    alpha_midstroke_deg: 24.50995125900164
    flip_phase_deg: -19.44888447957303
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.5845258724746665, 0.0]
    - [0.13198099097159663, 0.0]
    - [0.00255837823044088, 0.0]
    - [1.2935544528555308e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.609648362008679e-06}
  stable: true
  collocation_multipliers:
  - [0.5845258724746665, 0.0]
  - [0.13198099097159663, 0.0]
  - [0.00255837823044088, 0.0]
  - [1.2935544528555308e-09, 0.0]
  arclength: 31.121780745350136
  newton_iterations: 6
- parameter: 10.548794674942094
  frequency_hz: 10.5487946749
  initial_state: [-0.07773473275453296, -1.144855178223882, 95.78628658339781, 46.94237801406175]
  metrics:
    stroke_amplitude_deg: 88.38912734498948
    mean_lift_N: 0.059971081421589675
    mean_lift_gf: 6.115348403541441
    mean_drag_N: 0.032758591845362936
    lift_to_drag: 1.8306977816593402
    lift_coefficient: 1.3087330824162013
    aero_power_W: 0.2599500336625403
    damping_power_W: 0.0024685168245792343
    input_power_W: 0.2624369814024044
    rotation_amplitude_deg: 69.07801652673682
    alpha_midstroke_deg: 24.55089902716543
    flip_phase_deg: -19.474706467783342
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.38000674452035677, 0.0]
    - [0.1453349115927801, 0.0]
    - [4.527166838145872e-05, 0.0]
    - [1.0777449754252628e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.022987075354623e-05}
  stable: true
  collocation_multipliers:
  - [0.38000674452035677, 0.0]
  - [0.1453349115927801, 0.0]
  - [4.527166838145872e-05, 0.0]
  - [1.0777449754252628e-07, 0.0]
  arclength: 31.34103859804854
  newton_iterations: 6
- parameter: 10.56452354062825
  frequency_hz: 10.5645235406
  initial_state: [-0.0889086160463653, -1.1512001487632533, 95.96268754717106, 33.01174216080709]
  metrics:
    stroke_amplitude_deg: 88.22592797960772
    mean_lift_N: 0.05992024049866206
    mean_lift_gf: 6.110164072202236
    mean_drag_N: 0.03274631372840624
    lift_to_drag: 1.8298316261070764
    lift_coefficient: 1.308560535776383
    aero_power_W: 0.25980206857542687
    damping_power_W: 0.002474650014231665
    input_power_W: 0.2622800513041803
    rotation_amplitude_deg: 69.08627208877273
    alpha_midstroke_deg: 24.586767562569158
    flip_phase_deg: -19.504072327707945
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.17573634500536697, 0.05286489715420563]
    - [0.17573634500536697, -0.05286489715420563]
    - [4.3735183185244365e-06, 0.0]
    - [1.898300826108633e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2706702264237536e-05}
  stable: true
  collocation_multipliers:
  - [0.17573634500536697, 0.05286489715420563]
  - [0.17573634500536697, -0.05286489715420563]
  - [4.3735183185244365e-06, 0.0]
  - [1.898300826108633e-06, 0.0]
  arclength: 31.560296450746947
  newton_iterations: 6
- parameter: 10.580373694717082
  frequency_hz: 10.5803736947
  initial_state: [-0.10042473919270438, -1.1545290745390673, 96.23757423710796, 6.34956613006865]
  metrics:
    stroke_amplitude_deg: 88.05273065337755
    mean_lift_N: 0.059851868323278226
    mean_lift_gf: 6.1031920506266895
    mean_drag_N: 0.03272712183553375
    lift_to_drag: 1.8288155195576516
    lift_coefficient: 1.308285751287883
    aero_power_W: 0.25961013445446385
    damping_power_W: 0.0024817855489754673
    input_power_W: 0.26206883639617556
    rotation_amplitude_deg: 69.090502799255
    alpha_midstroke_deg: 24.577810760797703
    flip_phase_deg: -19.546972089919233
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.27617473321414243, 0.0]
    - [0.15515502506139, 0.0]
    - [0.001736568370540128, 0.0]
    - [4.0292515950037844e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.808222900969082e-05}
  stable: true
  collocation_multipliers:
  - [0.27617473321414243, 0.0]
  - [0.15515502506139, 0.0]
  - [0.001736568370540128, 0.0]
  - [4.0292515950037844e-09, 0.0]
  arclength: 31.77955430344535
  newton_iterations: 7
- parameter: 10.58934020106375
  frequency_hz: 10.5893402011
  initial_state: [-0.1067998313991689, -1.154356999135479, 96.39710380836229, -10.137055587246714]
  metrics:
    stroke_amplitude_deg: 87.96081963473978
    mean_lift_N: 0.05981681900630491
    mean_lift_gf: 6.09961801494954
    mean_drag_N: 0.032714023592819316
    lift_to_drag: 1.8284763669191282
    lift_coefficient: 1.3080355518087443
    aero_power_W: 0.25950541586642645
    damping_power_W: 0.0024856317413974606
    input_power_W: 0.26196569987990714
    rotation_amplitude_deg: 69.09391940683366
    alpha_midstroke_deg: 24.554355976000664
    flip_phase_deg: -19.576040442470987
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.25625435447771466, 0.0]
    - [0.1551239040456396, 0.0]
    - [0.0017645873670145919, 0.0]
    - [4.3576819269963905e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.675972056030615e-05}
  stable: true
  collocation_multipliers:
  - [0.25625435447771466, 0.0]
  - [0.1551239040456396, 0.0]
  - [0.0017645873670145919, 0.0]
  - [4.3576819269963905e-09, 0.0]
  arclength: 31.911109015064394
  newton_iterations: 5
- parameter: 10.602363791300567
  frequency_hz: 10.6023637913
  initial_state: [-0.11544537372193656, -1.1522503896616285, 96.58873425056507, -29.20726433160431]
  metrics:
    stroke_amplitude_deg: 87.84999980019674
    mean_lift_N: 0.05979057881910893
    mean_lift_gf: 6.096942260518008
    mean_drag_N: 0.03269583395441464
    lift_to_drag: 1.828691046769765
    lift_coefficient: 1.3075442513436732
    aero_power_W: 0.25939223855964016
    damping_power_W: 0.0024895017856246143
    input_power_W: 0.261898544825581
    rotation_amplitude_deg: 69.09218344183319
    alpha_midstroke_deg: 24.588632974220726
    flip_phase_deg: -19.61444991906187
    flip_duration: 0.136
    floquet_multipliers:
    - [0.5064732874302014, 0.0]
    - [0.13753982259558392, 0.0]
    - [0.023042013416637582, 0.0]
    - [1.9704307310739995e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.416408433050198e-05}
  stable: true
  collocation_multipliers:
  - [0.5064732874302014, 0.0]
  - [0.13753982259558392, 0.0]
  - [0.023042013416637582, 0.0]
  - [1.9704307310739995e-10, 0.0]
  arclength: 32.08213014016915
  newton_iterations: 5
- parameter: 10.616389278123789
  frequency_hz: 10.6163892781
  initial_state: [-0.12594235098105622, -1.1458941001540994, 96.71248714924019, -50.233945744119346]
  metrics:
    stroke_amplitude_deg: 87.68869326583958
    mean_lift_N: 0.05970164737079876
    mean_lift_gf: 6.08787377654946
    mean_drag_N: 0.0326612821087153
    lift_to_drag: 1.827902749563773
    lift_coefficient: 1.3069471321945978
    aero_power_W: 0.259154907067586
    damping_power_W: 0.0024977869338539695
    input_power_W: 0.2616417729472339
    rotation_amplitude_deg: 69.09984257827077
    alpha_midstroke_deg: 24.55955855354621
    flip_phase_deg: -19.69280641572501
    flip_duration: 0.13575
    floquet_multipliers:
    - [0.21509635428309382, 0.0]
    - [0.14369483560254986, 0.0]
    - [0.00883469247741949, 0.0]
    - [1.2417696815520704e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.174048388006133e-05}
  stable: true
  collocation_multipliers:
  - [0.21509635428309382, 0.0]
  - [0.14369483560254986, 0.0]
  - [0.00883469247741949, 0.0]
  - [1.2417696815520704e-09, 0.0]
  arclength: 32.30445760280533
  newton_iterations: 6
- parameter: 10.631111916688681
  frequency_hz: 10.6311119167
  initial_state: [-0.1362576774784797, -1.13775116832458, 96.6790441454152, -56.741072614840796]
  metrics:
    stroke_amplitude_deg: 87.54257185800859
    mean_lift_N: 0.05962845098801868
    mean_lift_gf: 6.080409822724241
    mean_drag_N: 0.03261889189189124
    lift_to_drag: 1.828034231991853
    lift_coefficient: 1.3060810123517268
    aero_power_W: 0.2589408896444433
    damping_power_W: 0.0025052915834803974
    input_power_W: 0.26145359427869724
    rotation_amplitude_deg: 69.10553796667799
    alpha_midstroke_deg: 24.583470184753033
    flip_phase_deg: -19.786825860885475
    flip_duration: 0.1355
    floquet_multipliers:
    - [0.5959569341259694, 0.0]
    - [0.13807110184820792, 0.0]
    - [0.04615693937287675, 0.0]
    - [9.026271635863851e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.835321806920731e-05}
  stable: true
  collocation_multipliers:
  - [0.5959569341259694, 0.0]
  - [0.13807110184820792, 0.0]
  - [0.04615693937287675, 0.0]
  - [9.026271635863851e-11, 0.0]
  arclength: 32.52678506544151
  newton_iterations: 6
- parameter: 10.645088803779853
  frequency_hz: 10.6450888038
  initial_state: [-0.14638145113367662, -1.1295696731887255, 96.46112022854736, -50.154946589858994]
  metrics:
    stroke_amplitude_deg: 87.38564213502073
    mean_lift_N: 0.05953558142995647
    mean_lift_gf: 6.070939763319428
    mean_drag_N: 0.03257362555038926
    lift_to_drag: 1.8277235163110364
    lift_coefficient: 1.3053002738992754
    aero_power_W: 0.2586705219174466
    damping_power_W: 0.002513108584006699
    input_power_W: 0.2611853159238455
    rotation_amplitude_deg: 69.1099809504038
    alpha_midstroke_deg: 24.543174724973174
    flip_phase_deg: -19.884467983514543
    flip_duration: 0.13525
    floquet_multipliers:
    - [0.23954067784752386, 0.0]
    - [0.14981622275016374, 0.0]
    - [0.01320775078329666, 0.0]
    - [8.061091080569896e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.452975299196412e-06}
  stable: true
  collocation_multipliers:
  - [0.23954067784752386, 0.0]
  - [0.14981622275016374, 0.0]
  - [0.01320775078329666, 0.0]
  - [8.061091080569896e-10, 0.0]
  arclength: 32.74911252807769
  newton_iterations: 6
- parameter: 10.660454517362753
  frequency_hz: 10.6604545174
  initial_state: [-0.15696074150863445, -1.1227432316629513, 96.23275760900346, -41.66962142382945]
  metrics:
    stroke_amplitude_deg: 87.2194388922006
    mean_lift_N: 0.05945589161137312
    mean_lift_gf: 6.0628136633175576
    mean_drag_N: 0.032534587350498176
    lift_to_drag: 1.8274672111512957
    lift_coefficient: 1.3047564348894312
    aero_power_W: 0.25836629515109377
    damping_power_W: 0.002518940174864152
    input_power_W: 0.2609005577648623
    rotation_amplitude_deg: 69.11312764173444
    alpha_midstroke_deg: 24.569268359629547
    flip_phase_deg: -19.954020129402444
    flip_duration: 0.135
    floquet_multipliers:
    - [0.3204673322315368, 0.0]
    - [0.1555043298777842, 0.0]
    - [0.0023670419157261107, 0.0]
    - [3.209027624765695e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.8729038510537085e-05}
  stable: true
  collocation_multipliers:
  - [0.3204673322315368, 0.0]
  - [0.1555043298777842, 0.0]
  - [0.0023670419157261107, 0.0]
  - [3.209027624765695e-09, 0.0]
  arclength: 32.97143999071387
  newton_iterations: 6
- parameter: 10.67492443603934
  frequency_hz: 10.674924436
  initial_state: [-0.1676333556803107, -1.1167172021224963, 95.93358520338326, -31.70885939132699]
  metrics:
    stroke_amplitude_deg: 87.01562593215182
    mean_lift_N: 0.05934090648889542
    mean_lift_gf: 6.051088443953381
    mean_drag_N: 0.032502153487287716
    lift_to_drag: 1.825753069319081
    lift_coefficient: 1.3047960441575954
    aero_power_W: 0.2579306505304947
    damping_power_W: 0.002524603375676471
    input_power_W: 0.26041661957328405
    rotation_amplitude_deg: 69.12047554675466
    alpha_midstroke_deg: 24.569688152786924
    flip_phase_deg: -19.993278305783832
    flip_duration: 0.1355
    floquet_multipliers:
    - [0.49119926087021004, 0.0]
    - [0.14409580125122942, 0.0]
    - [0.00038277099724116974, 0.0]
    - [1.577609731951987e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014835586511497225}
  stable: true
  collocation_multipliers:
  - [0.49119926087021004, 0.0]
  - [0.14409580125122942, 0.0]
  - [0.00038277099724116974, 0.0]
  - [1.577609731951987e-08, 0.0]
  arclength: 33.19376745335005
  newton_iterations: 6
- parameter: 10.693126780484537
  frequency_hz: 10.6931267805
  initial_state: [-0.17942436365128664, -1.112813825027897, 95.7089009201087, -22.008554816706503]
  metrics:
    stroke_amplitude_deg: 86.82728200504881
    mean_lift_N: 0.0592744224627717
    mean_lift_gf: 6.044308960019141
    mean_drag_N: 0.03246994129748436
    lift_to_drag: 1.8255167731813562
    lift_coefficient: 1.3045419756437167
    aero_power_W: 0.2575238166115674
    damping_power_W: 0.002526913695690948
    input_power_W: 0.26007498452606803
    rotation_amplitude_deg: 69.11461461547589
    alpha_midstroke_deg: 24.59366643607948
    flip_phase_deg: -20.01540782677693
    flip_duration: 0.13575
    floquet_multipliers:
    - [0.40262451851456194, 0.0]
    - [0.1506168135784463, 0.0]
    - [0.00364499896106918, 0.0]
    - [2.0399697064760974e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.3258561002541e-05}
  stable: true
  collocation_multipliers:
  - [0.40262451851456194, 0.0]
  - [0.1506168135784463, 0.0]
  - [0.00364499896106918, 0.0]
  - [2.0399697064760974e-09, 0.0]
  arclength: 33.41609491598623
  newton_iterations: 6
- parameter: 10.709426561849305
  frequency_hz: 10.7094265618
  initial_state: [-0.1907702242261068, -1.110120854249897, 95.41190843896412, -10.875140870018175]
  metrics:
    stroke_amplitude_deg: 86.60746102917581
    mean_lift_N: 0.05916790400753895
    mean_lift_gf: 6.03344710044092
    mean_drag_N: 0.032442317087892254
    lift_to_drag: 1.8237878585318712
    lift_coefficient: 1.3048353315002956
    aero_power_W: 0.2570049813669554
    damping_power_W: 0.0025302837391391712
    input_power_W: 0.2595309110076183
    rotation_amplitude_deg: 69.11601617163912
    alpha_midstroke_deg: 24.59067650416659
    flip_phase_deg: -20.016886050328083
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.5515609500279347, 0.0]
    - [0.13932088687300395, 0.0]
    - [0.02111456772267914, 0.0]
    - [2.8950344121935563e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.677680111134806e-05}
  stable: true
  collocation_multipliers:
  - [0.5515609500279347, 0.0]
  - [0.13932088687300395, 0.0]
  - [0.02111456772267914, 0.0]
  - [2.8950344121935563e-10, 0.0]
  arclength: 33.63842237862241
  newton_iterations: 6
- parameter: 10.727699993468807
  frequency_hz: 10.7276999935
  initial_state: [-0.20280582286009086, -1.1093075451231802, 95.13594942193167, 0.8584690495320925]
  metrics:
    stroke_amplitude_deg: 86.38813402113016
    mean_lift_N: 0.05907451738591204
    mean_lift_gf: 6.0239243152261
    mean_drag_N: 0.032410152277224796
    lift_to_drag: 1.8227164402255764
    lift_coefficient: 1.304942354696181
    aero_power_W: 0.25646287602622064
    damping_power_W: 0.0025324319749361226
    input_power_W: 0.2590157873719138
    rotation_amplitude_deg: 69.11178698366578
    alpha_midstroke_deg: 24.584561866636527
    flip_phase_deg: -20.017218020970816
    flip_duration: 0.13675
    floquet_multipliers:
    - [0.19860898732752336, 0.06046738507307894]
    - [0.19860898732752336, -0.06046738507307894]
    - [0.0007074730010905859, 0.0]
    - [1.6695544243309827e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.906611008078599e-05}
  stable: true
  collocation_multipliers:
  - [0.19860898732752336, 0.06046738507307894]
  - [0.19860898732752336, -0.06046738507307894]
  - [0.0007074730010905859, 0.0]
  - [1.6695544243309827e-08, 0.0]
  arclength: 33.86074984125859
  newton_iterations: 6
- parameter: 10.744792162728032
  frequency_hz: 10.7447921627
  initial_state: [-0.2147997349421512, -1.1105232804292091, 94.78632940911447, 14.469185035223447]
  metrics:
    stroke_amplitude_deg: 86.13201303381238
    mean_lift_N: 0.05893939950381809
    mean_lift_gf: 6.010146125722656
    mean_drag_N: 0.03238061117688005
    lift_to_drag: 1.820206517469972
    lift_coefficient: 1.3055486030848396
    aero_power_W: 0.2557892675985284
    damping_power_W: 0.0025354997995388874
    input_power_W: 0.25829064596074636
    rotation_amplitude_deg: 69.11226767950016
    alpha_midstroke_deg: 24.636361135149244
    flip_phase_deg: -19.99770069026771
    flip_duration: 0.1375
    floquet_multipliers:
    - [0.5165437400030395, 0.0]
    - [0.1420396626004916, 0.0]
    - [0.01705865043938562, 0.0]
    - [4.331084278498938e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013210481236744693}
  stable: true
  collocation_multipliers:
  - [0.5165437400030395, 0.0]
  - [0.1420396626004916, 0.0]
  - [0.01705865043938562, 0.0]
  - [4.331084278498938e-10, 0.0]
  arclength: 34.08307730389477
  newton_iterations: 6
- parameter: 10.763528536550226
  frequency_hz: 10.7635285366
  initial_state: [-0.22665823240485405, -1.1136721926238913, 94.52913981495337, 26.968285070479816]
  metrics:
    stroke_amplitude_deg: 85.91745211192232
    mean_lift_N: 0.058849251419757644
    mean_lift_gf: 6.000953579434123
    mean_drag_N: 0.03234173833157268
    lift_to_drag: 1.8196069369069063
    lift_coefficient: 1.30551360441923
    aero_power_W: 0.2552002022080042
    damping_power_W: 0.002536710425498914
    input_power_W: 0.25776193205961817
    rotation_amplitude_deg: 69.10474085584124
    alpha_midstroke_deg: 24.610747658763266
    flip_phase_deg: -19.99785361138968
    flip_duration: 0.138
    floquet_multipliers:
    - [0.4460194842702766, 0.0]
    - [0.14592534675028107, 0.0]
    - [0.022631187162043074, 0.0]
    - [3.932148679646751e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.706408512354635e-05}
  stable: true
  collocation_multipliers:
  - [0.4460194842702766, 0.0]
  - [0.14592534675028107, 0.0]
  - [0.022631187162043074, 0.0]
  - [3.932148679646751e-10, 0.0]
  arclength: 34.30540476653095
  newton_iterations: 6
- parameter: 10.780171295957329
  frequency_hz: 10.780171296
  initial_state: [-0.23797741225738325, -1.1191015620346711, 94.2048794028262, 40.995577860395855]
  metrics:
    stroke_amplitude_deg: 85.67322251841907
    mean_lift_N: 0.05871702616159334
    mean_lift_gf: 5.98747035548259
    mean_drag_N: 0.0323071872195354
    lift_to_drag: 1.8174601757372593
    lift_coefficient: 1.3059756926111612
    aero_power_W: 0.25450537465971007
    damping_power_W: 0.002539293701578376
    input_power_W: 0.25703545020403795
    rotation_amplitude_deg: 69.10761179404761
    alpha_midstroke_deg: 24.62857666135721
    flip_phase_deg: -19.980677821998768
    flip_duration: 0.13875
    floquet_multipliers:
    - [0.5138046785111232, 0.0]
    - [0.1416004789391139, 0.0]
    - [0.02248680331673847, 0.0]
    - [3.681303456521511e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.586336920910065e-05}
  stable: true
  collocation_multipliers:
  - [0.5138046785111232, 0.0]
  - [0.1416004789391139, 0.0]
  - [0.02248680331673847, 0.0]
  - [3.681303456521511e-10, 0.0]
  arclength: 34.52773222916713
  newton_iterations: 6
- parameter: 10.798516051557273
  frequency_hz: 10.7985160516
  initial_state: [-0.24965622149013794, -1.1265553317065702, 93.92370237776662, 55.03108506019659]
  metrics:
    stroke_amplitude_deg: 85.44380592840821
    mean_lift_N: 0.058604824907640345
    mean_lift_gf: 5.976029011705357
    mean_drag_N: 0.032264218514090726
    lift_to_drag: 1.8164030497762067
    lift_coefficient: 1.306040419371675
    aero_power_W: 0.2538228701618851
    damping_power_W: 0.002540899501736647
    input_power_W: 0.2563889870445354
    rotation_amplitude_deg: 69.10346561155576
    alpha_midstroke_deg: 24.62051725578689
    flip_phase_deg: -19.977113705151073
    flip_duration: 0.139
    floquet_multipliers:
    - [0.35308975591887626, 0.0]
    - [0.15798479937552107, 0.0]
    - [0.006478835501720428, 0.0]
    - [1.7466399271737428e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.835594424056097e-05}
  stable: true
  collocation_multipliers:
  - [0.35308975591887626, 0.0]
  - [0.15798479937552107, 0.0]
  - [0.006478835501720428, 0.0]
  - [1.7466399271737428e-09, 0.0]
  arclength: 34.75005969180331
  newton_iterations: 6
- parameter: 10.814612294725444
  frequency_hz: 10.8146122947
  initial_state: [-0.26060457421162553, -1.1366547386912458, 93.5997616060495, 69.71190863082862]
  metrics:
    stroke_amplitude_deg: 85.19399462073716
    mean_lift_N: 0.058456133819269604
    mean_lift_gf: 5.960866740351659
    mean_drag_N: 0.032222333925397716
    lift_to_drag: 1.8141495881275798
    lift_coefficient: 1.3064800617263457
    aero_power_W: 0.25305255422599326
    damping_power_W: 0.002543681845178007
    input_power_W: 0.25558467630354087
    rotation_amplitude_deg: 69.09871005693219
    alpha_midstroke_deg: 24.646999013076808
    flip_phase_deg: -19.963744230814303
    flip_duration: 0.1395
    floquet_multipliers:
    - [0.5788293573906141, 0.0]
    - [0.13974322567220177, 0.0]
    - [0.015254511498863473, 0.0]
    - [5.657951928681366e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.5228719489712866e-05}
  stable: true
  collocation_multipliers:
  - [0.5788293573906141, 0.0]
  - [0.13974322567220177, 0.0]
  - [0.015254511498863473, 0.0]
  - [5.657951928681366e-10, 0.0]
  arclength: 34.97238715443949
  newton_iterations: 6
- parameter: 10.832785965866229
  frequency_hz: 10.8327859659
  initial_state: [-0.27207976350405605, -1.1478133262119647, 93.50364408101495, 69.04718058591223]
  metrics:
    stroke_amplitude_deg: 84.95987123780108
    mean_lift_N: 0.05832914981299971
    mean_lift_gf: 5.9479179753534295
    mean_drag_N: 0.03217041829318848
    lift_to_drag: 1.813129978025492
    lift_coefficient: 1.3064422037065027
    aero_power_W: 0.2523004688747754
    damping_power_W: 0.0025456088805497334
    input_power_W: 0.2548702915378428
    rotation_amplitude_deg: 69.0944299799632
    alpha_midstroke_deg: 24.64857909991407
    flip_phase_deg: -19.968341134241808
    flip_duration: 0.13975
    floquet_multipliers:
    - [0.3824085332475133, 0.0]
    - [0.15226249032961678, 0.0]
    - [0.0035002225477102624, 0.0]
    - [3.6042465214012295e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.500433483849004e-05}
  stable: true
  collocation_multipliers:
  - [0.3824085332475133, 0.0]
  - [0.15226249032961678, 0.0]
  - [0.0035002225477102624, 0.0]
  - [3.6042465214012295e-09, 0.0]
  arclength: 35.19471461707567
  newton_iterations: 6
- parameter: 10.848567005504414
  frequency_hz: 10.8485670055
  initial_state: [-0.28268914070630446, -1.157248875999859, 93.60695152914865, 45.765417949269704]
  metrics:
    stroke_amplitude_deg: 84.71526075150248
    mean_lift_N: 0.05817247373532722
    mean_lift_gf: 5.931941461694587
    mean_drag_N: 0.032119276774317605
    lift_to_drag: 1.8111389662995652
    lift_coefficient: 1.3066583498797566
    aero_power_W: 0.25150007752471887
    damping_power_W: 0.002549087435111625
    input_power_W: 0.25404265844067353
    rotation_amplitude_deg: 69.09607456117163
    alpha_midstroke_deg: 24.670907519814683
    flip_phase_deg: -19.971347193403997
    flip_duration: 0.14025
    floquet_multipliers:
    - [0.4584526486831394, 0.0]
    - [0.14525205763472743, 0.0]
    - [0.0017965081965630046, 0.0]
    - [6.617110193374952e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.561191571880207e-05}
  stable: true
  collocation_multipliers:
  - [0.4584526486831394, 0.0]
  - [0.14525205763472743, 0.0]
  - [0.0017965081965630046, 0.0]
  - [6.617110193374952e-09, 0.0]
  arclength: 35.41704207971185
  newton_iterations: 6
- parameter: 10.865273007994748
  frequency_hz: 10.865273008
  initial_state: [-0.2934050494596156, -1.1614456119712824, 93.84847616126805, 7.580894290378676]
  metrics:
    stroke_amplitude_deg: 84.48707254159999
    mean_lift_N: 0.058030905120493984
    mean_lift_gf: 5.917505480515159
    mean_drag_N: 0.03206027886443769
    lift_to_drag: 1.810056155963876
    lift_coefficient: 1.306502078283849
    aero_power_W: 0.2507237946957717
    damping_power_W: 0.002552131043731888
    input_power_W: 0.2532871503730196
    rotation_amplitude_deg: 69.09568790244172
    alpha_midstroke_deg: 24.666440737269404
    flip_phase_deg: -19.99121963783228
    flip_duration: 0.14025
    floquet_multipliers:
    - [0.19526365129453005, 0.02202148063965267]
    - [0.19526365129453005, -0.02202148063965267]
    - [-2.214325201811246e-06, 3.99046248810117e-06]
    - [-2.214325201811246e-06, -3.99046248810117e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.4315842708324094e-05}
  stable: true
  collocation_multipliers:
  - [0.19526365129453005, 0.02202148063965267]
  - [0.19526365129453005, -0.02202148063965267]
  - [-2.214325201811246e-06, 3.99046248810117e-06]
  - [-2.214325201811246e-06, -3.99046248810117e-06]
  arclength: 35.63936954234803
  newton_iterations: 6
- parameter: 10.880597866623003
  frequency_hz: 10.8805978666
  initial_state: [-0.30396840006285303, -1.1588223677372105, 94.07702169651435, -38.370749088163386]
  metrics:
    stroke_amplitude_deg: 84.2406106710981
    mean_lift_N: 0.05785008762847707
    mean_lift_gf: 5.899067227695194
    mean_drag_N: 0.03199293903705405
    lift_to_drag: 1.8082142300673096
    lift_coefficient: 1.3063755999037174
    aero_power_W: 0.24986807211778916
    damping_power_W: 0.0025574662090214577
    input_power_W: 0.2524021506099551
    rotation_amplitude_deg: 69.09660840725294
    alpha_midstroke_deg: 24.641114823151327
    flip_phase_deg: -20.02874434863758
    flip_duration: 0.14
    floquet_multipliers:
    - [0.493512151374343, 0.0]
    - [0.1403526358826955, 0.0]
    - [0.001879327103086746, 0.0]
    - [6.8312982574440564e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.266052923489213e-05}
  stable: true
  collocation_multipliers:
  - [0.493512151374343, 0.0]
  - [0.1403526358826955, 0.0]
  - [0.001879327103086746, 0.0]
  - [6.8312982574440564e-09, 0.0]
  arclength: 35.86169700498421
  newton_iterations: 7
- parameter: 10.889454239430256
  frequency_hz: 10.8894542394
  initial_state: [-0.3098600816182525, -1.1544153095505119, 94.15067760230855, -59.325215115799516]
  metrics:
    stroke_amplitude_deg: 84.11295103605947
    mean_lift_N: 0.05775652876261177
    mean_lift_gf: 5.889526878456126
    mean_drag_N: 0.03195128442282755
    lift_to_drag: 1.8076434110845228
    lift_coefficient: 1.3060977647741312
    aero_power_W: 0.2494120973883285
    damping_power_W: 0.002560484038381117
    input_power_W: 0.2519499114212215
    rotation_amplitude_deg: 69.09604556446843
    alpha_midstroke_deg: 24.643121569926564
    flip_phase_deg: -20.06124820605526
    flip_duration: 0.14025
    floquet_multipliers:
    - [0.44672346635890736, 0.0]
    - [0.13951873433212017, 0.0]
    - [0.0064814520151104445, 0.0]
    - [2.3027024063359324e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.997822368848008e-05}
  stable: true
  collocation_multipliers:
  - [0.44672346635890736, 0.0]
  - [0.13951873433212017, 0.0]
  - [0.0064814520151104445, 0.0]
  - [2.3027024063359324e-09, 0.0]
  arclength: 35.99509348256592
  newton_iterations: 5
- parameter: 10.90111066727659
  frequency_hz: 10.9011106673
  initial_state: [-0.31746111252725867, -1.1463754577731873, 94.14871184430885, -78.03809302710333]
  metrics:
    stroke_amplitude_deg: 83.95391417228805
    mean_lift_N: 0.05763688606591974
    mean_lift_gf: 5.877326718698
    mean_drag_N: 0.031891942355890004
    lift_to_drag: 1.807255432194615
    lift_coefficient: 1.3055385049403199
    aero_power_W: 0.24882118857179475
    damping_power_W: 0.002564242933343691
    input_power_W: 0.25138761549426397
    rotation_amplitude_deg: 69.0958956133416
    alpha_midstroke_deg: 24.656625809152697
    flip_phase_deg: -20.11678727866271
    flip_duration: 0.13975
    floquet_multipliers:
    - [0.5195006251301609, 0.0]
    - [0.13535447305405315, 0.0]
    - [0.019305553485349094, 0.0]
    - [7.210930227433031e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.68773555625509e-06}
  stable: true
  collocation_multipliers:
  - [0.5195006251301609, 0.0]
  - [0.13535447305405315, 0.0]
  - [0.019305553485349094, 0.0]
  - [7.210930227433031e-10, 0.0]
  arclength: 36.16850890342214
  newton_iterations: 5
- parameter: 10.91463158244707
  frequency_hz: 10.9146315824
  initial_state: [-0.32654690062085784, -1.1339417763354043, 93.91736378303618, -83.20424928126471]
  metrics:
    stroke_amplitude_deg: 83.76275392778312
    mean_lift_N: 0.05746645940208012
    mean_lift_gf: 5.8599480354738995
    mean_drag_N: 0.031801220860631585
    lift_to_drag: 1.807051988787666
    lift_coefficient: 1.3043884803660784
    aero_power_W: 0.24810268406665226
    damping_power_W: 0.002571990880391701
    input_power_W: 0.25068740642602116
    rotation_amplitude_deg: 69.09985955522104
    alpha_midstroke_deg: 24.650410447910886
    flip_phase_deg: -20.239604427203744
    flip_duration: 0.139
    floquet_multipliers:
    - [0.5136996471329865, 0.0]
    - [0.12026535520858361, 0.0]
    - [0.05589251430849649, 0.0]
    - [3.0190367986973623e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.0786272668081945e-05}
  stable: true
  collocation_multipliers:
  - [0.5136996471329865, 0.0]
  - [0.12026535520858361, 0.0]
  - [0.05589251430849649, 0.0]
  - [3.0190367986973623e-10, 0.0]
  arclength: 36.39394895053523
  newton_iterations: 6
- parameter: 10.92524650720707
  frequency_hz: 10.9252465072
  initial_state: [-0.33420917291486374, -1.1218117928192306, 93.54843956346924, -76.88145212557268]
  metrics:
    stroke_amplitude_deg: 83.58874901695705
    mean_lift_N: 0.05727348208880802
    mean_lift_gf: 5.840269825965851
    mean_drag_N: 0.031697285283515744
    lift_to_drag: 1.8068891886647858
    lift_coefficient: 1.30289080244251
    aero_power_W: 0.2474477673010497
    damping_power_W: 0.002582614642014819
    input_power_W: 0.25001286841973747
    rotation_amplitude_deg: 69.1116665112697
    alpha_midstroke_deg: 24.648631876553146
    flip_phase_deg: -20.421605477387505
    flip_duration: 0.13825
    floquet_multipliers:
    - [0.29600192178847673, 0.0]
    - [0.11444423274441602, 0.0]
    - [0.04542797625913438, 0.0]
    - [7.357975497840943e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.00504875518966e-05}
  stable: true
  collocation_multipliers:
  - [0.29600192178847673, 0.0]
  - [0.11444423274441602, 0.0]
  - [0.04542797625913438, 0.0]
  - [7.357975497840943e-10, 0.0]
  arclength: 36.61938899764832
  newton_iterations: 7
- parameter: 10.93362911931324
  frequency_hz: 10.9336291193
  initial_state: [-0.3395100447124127, -1.1153837494297538, 93.33089185814597, -72.85831189971444]
  metrics:
    stroke_amplitude_deg: 83.47134611614997
    mean_lift_N: 0.057173702621081915
    mean_lift_gf: 5.83009515186959
    mean_drag_N: 0.03164265967349287
    lift_to_drag: 1.8068551509586428
    lift_coefficient: 1.302283022723484
    aero_power_W: 0.24698944891964633
    damping_power_W: 0.0025857417244218523
    input_power_W: 0.24957907827590292
    rotation_amplitude_deg: 69.11383095664533
    alpha_midstroke_deg: 24.71567519317951
    flip_phase_deg: -20.491579833874397
    flip_duration: 0.13825
    floquet_multipliers:
    - [0.265758332865186, 0.0]
    - [0.14899629222857488, 0.0]
    - [0.004963873545439444, 0.0]
    - [6.103577092573983e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5576753715068204e-05}
  stable: true
  collocation_multipliers:
  - [0.265758332865186, 0.0]
  - [0.14899629222857488, 0.0]
  - [0.004963873545439444, 0.0]
  - [6.103577092573983e-09, 0.0]
  arclength: 36.75465302591618
  newton_iterations: 6
- parameter: 10.942318768394385
  frequency_hz: 10.9423187684
  initial_state: [-0.34505380628910964, -1.1088776497457917, 93.07728725087797, -68.42009524533778]
  metrics:
    stroke_amplitude_deg: 83.33017906510237
    mean_lift_N: 0.05706163295044648
    mean_lift_gf: 5.818667225856585
    mean_drag_N: 0.031592342326003615
    lift_to_drag: 1.8061855737578256
    lift_coefficient: 1.3020672398283362
    aero_power_W: 0.24644553072477796
    damping_power_W: 0.002587773233939007
    input_power_W: 0.24903990292133257
    rotation_amplitude_deg: 69.10916751324491
    alpha_midstroke_deg: 24.663450299205323
    flip_phase_deg: -20.535592838358664
    flip_duration: 0.1385
    floquet_multipliers:
    - [0.48359219853346314, 0.0]
    - [0.15884505594254172, 0.0]
    - [0.0015571386418194231, 0.0]
    - [1.0575625798486287e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6497611580321753e-05}
  stable: true
  collocation_multipliers:
  - [0.48359219853346314, 0.0]
  - [0.15884505594254172, 0.0]
  - [0.0015571386418194231, 0.0]
  - [1.0575625798486287e-08, 0.0]
  arclength: 36.88991705418403
  newton_iterations: 6
- parameter: 10.951547458679164
  frequency_hz: 10.9515474587
  initial_state: [-0.3508587257954489, -1.10253763537641, 92.79932999315194, -63.70161020879379]
  metrics:
    stroke_amplitude_deg: 83.17011671664498
    mean_lift_N: 0.05694553196682675
    mean_lift_gf: 5.806828220322613
    mean_drag_N: 0.03154830684041469
    lift_to_drag: 1.805026566239592
    lift_coefficient: 1.3022267868608266
    aero_power_W: 0.24583284959966334
    damping_power_W: 0.0025885028483187945
    input_power_W: 0.24841972399909898
    rotation_amplitude_deg: 69.10890354253075
    alpha_midstroke_deg: 24.697117749243382
    flip_phase_deg: -20.548577594320385
    flip_duration: 0.13875
    floquet_multipliers:
    - [0.44838789472869633, 0.0]
    - [0.16019265336778113, 0.0]
    - [0.004163541813300557, 0.0]
    - [4.423339174758346e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.555231834812456e-06}
  stable: true
  collocation_multipliers:
  - [0.44838789472869633, 0.0]
  - [0.16019265336778113, 0.0]
  - [0.004163541813300557, 0.0]
  - [4.423339174758346e-09, 0.0]
  arclength: 37.02518108245189
  newton_iterations: 5
- parameter: 10.964576395468375
  frequency_hz: 10.9645763955
  initial_state: [-0.3588918315316726, -1.0951492042140327, 92.42859118798219, -57.13474199202376]
  metrics:
    stroke_amplitude_deg: 82.95131903655445
    mean_lift_N: 0.05679609815438454
    mean_lift_gf: 5.791590212191171
    mean_drag_N: 0.03149323567771874
    lift_to_drag: 1.8034380060403707
    lift_coefficient: 1.3025690775243908
    aero_power_W: 0.2449827274461835
    damping_power_W: 0.002588540346386446
    input_power_W: 0.2475665098764551
    rotation_amplitude_deg: 69.10508153691865
    alpha_midstroke_deg: 24.67914230811128
    flip_phase_deg: -20.543849416976098
    flip_duration: 0.13925
    floquet_multipliers:
    - [0.3905136223642289, 0.0]
    - [0.1666284899988856, 0.0]
    - [0.0069609019666467325, 0.0]
    - [3.0995734772295207e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.9218738904617656e-05}
  stable: true
  collocation_multipliers:
  - [0.3905136223642289, 0.0]
  - [0.1666284899988856, 0.0]
  - [0.0069609019666467325, 0.0]
  - [3.0995734772295207e-09, 0.0]
  arclength: 37.201024319200094
  newton_iterations: 5
- parameter: 10.982463368595933
  frequency_hz: 10.9824633686
  initial_state: [-0.3697104652748313, -1.0865389556890546, 91.92283727862701, -47.86226099435094]
  metrics:
    stroke_amplitude_deg: 82.64892865887428
    mean_lift_N: 0.05659402210509615
    mean_lift_gf: 5.77098418981978
    mean_drag_N: 0.03142224738438526
    lift_to_drag: 1.8010812979984228
    lift_coefficient: 1.3031942279517512
    aero_power_W: 0.24378083515112947
    damping_power_W: 0.0025873192723584464
    input_power_W: 0.24637099728877584
    rotation_amplitude_deg: 69.09609793867047
    alpha_midstroke_deg: 24.73215974164084
    flip_phase_deg: -20.51790703460015
    flip_duration: 0.14
    floquet_multipliers:
    - [0.3850318018615898, 0.0]
    - [0.16874144606858013, 0.0]
    - [0.008983032102699306, 0.0]
    - [2.555116314861124e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1538960832288778e-05}
  stable: true
  collocation_multipliers:
  - [0.3850318018615898, 0.0]
  - [0.16874144606858013, 0.0]
  - [0.008983032102699306, 0.0]
  - [2.555116314861124e-09, 0.0]
  arclength: 37.42962052697276
  newton_iterations: 6
- parameter: 11.000540499399257
  frequency_hz: 11.0005404994
  initial_state: [-0.38053372742709607, -1.0794366364357688, 91.40183570075894, -37.89678473707847]
  metrics:
    stroke_amplitude_deg: 82.33701027722609
    mean_lift_N: 0.05638338044071464
    mean_lift_gf: 5.749504717789932
    mean_drag_N: 0.031351190617591174
    lift_to_drag: 1.7984446309697053
    lift_coefficient: 1.3039034851921694
    aero_power_W: 0.242535227790028
    damping_power_W: 0.0025862619931329347
    input_power_W: 0.24511292051255523
    rotation_amplitude_deg: 69.09338761919895
    alpha_midstroke_deg: 24.7209245349427
    flip_phase_deg: -20.481870132515738
    flip_duration: 0.14100000000000001
    floquet_multipliers:
    - [0.40250830378297664, 0.0]
    - [0.16592289561576556, 0.0]
    - [0.0134626299916179, 0.0]
    - [1.8119346140961825e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.496050142028607e-05}
  stable: true
  collocation_multipliers:
  - [0.40250830378297664, 0.0]
  - [0.16592289561576556, 0.0]
  - [0.0134626299916179, 0.0]
  - [1.8119346140961825e-09, 0.0]
  arclength: 37.65821673474543
  newton_iterations: 6
- parameter: 11.018871873217508
  frequency_hz: 11.0188718732
  initial_state: [-0.39126438308395967, -1.0741433536201184, 90.89229417439265, -27.502807844120774]
  metrics:
    stroke_amplitude_deg: 82.03060946223724
    mean_lift_N: 0.05617540563266678
    mean_lift_gf: 5.728297189424195
    mean_drag_N: 0.0312731710655063
    lift_to_drag: 1.7962810843517933
    lift_coefficient: 1.304465643957646
    aero_power_W: 0.24126087077735925
    damping_power_W: 0.002584575844260348
    input_power_W: 0.24386117004196858
    rotation_amplitude_deg: 69.08137647410162
    alpha_midstroke_deg: 24.699231306054514
    flip_phase_deg: -20.450178843825576
    flip_duration: 0.14200000000000002
    floquet_multipliers:
    - [0.3564161254973036, 0.0]
    - [0.1717077272930619, 0.0]
    - [0.0074213914078966655, 0.0]
    - [3.84342543156218e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.44769331102651e-05}
  stable: true
  collocation_multipliers:
  - [0.3564161254973036, 0.0]
  - [0.1717077272930619, 0.0]
  - [0.0074213914078966655, 0.0]
  - [3.84342543156218e-09, 0.0]
  arclength: 37.8868129425181
  newton_iterations: 6
- parameter: 11.036829443561553
  frequency_hz: 11.0368294436
  initial_state: [-0.4018832153112239, -1.0703529658375357, 90.34459820366698, -16.133620521701317]
  metrics:
    stroke_amplitude_deg: 81.70454278863222
    mean_lift_N: 0.0559433843617156
    mean_lift_gf: 5.704637604249728
    mean_drag_N: 0.031194581957790984
    lift_to_drag: 1.79336861886503
    lift_coefficient: 1.305209530993309
    aero_power_W: 0.2399086786817599
    damping_power_W: 0.0025835700618805726
    input_power_W: 0.24249357479431105
    rotation_amplitude_deg: 69.07319255412287
    alpha_midstroke_deg: 24.71197052506586
    flip_phase_deg: -20.410890322765383
    flip_duration: 0.14275000000000002
    floquet_multipliers:
    - [0.3676542675108539, 0.0]
    - [0.16754780604503267, 0.0]
    - [0.013651701789032165, 0.0]
    - [2.2572847025899845e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.4683950768199384e-06}
  stable: true
  collocation_multipliers:
  - [0.3676542675108539, 0.0]
  - [0.16754780604503267, 0.0]
  - [0.013651701789032165, 0.0]
  - [2.2572847025899845e-09, 0.0]
  arclength: 38.115409150290766
  newton_iterations: 6
- parameter: 11.05469528545131
  frequency_hz: 11.0546952855
  initial_state: [-0.4122162300131401, -1.0685660390683709, 89.81843271179179, -4.501701536802289]
  metrics:
    stroke_amplitude_deg: 81.39003015516008
    mean_lift_N: 0.05571651337018156
    mean_lift_gf: 5.681503201417565
    mean_drag_N: 0.03110921430831465
    lift_to_drag: 1.7909971244529324
    lift_coefficient: 1.3057514943839306
    aero_power_W: 0.23857252779357807
    damping_power_W: 0.002582992356509893
    input_power_W: 0.24115759676743653
    rotation_amplitude_deg: 69.06816723434756
    alpha_midstroke_deg: 24.71030528780114
    flip_phase_deg: -20.3830071139585
    flip_duration: 0.14350000000000002
    floquet_multipliers:
    - [0.5625591778868438, 0.0]
    - [0.15351124877864808, 0.0]
    - [0.04160136881130608, 0.0]
    - [5.740540701987198e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.61103849269049e-06}
  stable: true
  collocation_multipliers:
  - [0.5625591778868438, 0.0]
  - [0.15351124877864808, 0.0]
  - [0.04160136881130608, 0.0]
  - [5.740540701987198e-10, 0.0]
  arclength: 38.344005358063434
  newton_iterations: 6
- parameter: 11.073074432806527
  frequency_hz: 11.0730744328
  initial_state: [-0.42277269800897443, -1.0686922961185066, 89.26689901039018, 8.38031371407821]
  metrics:
    stroke_amplitude_deg: 81.06257641210844
    mean_lift_N: 0.055468758792499816
    mean_lift_gf: 5.656239265447407
    mean_drag_N: 0.031014756478488788
    lift_to_drag: 1.7884634635442593
    lift_coefficient: 1.306122091172556
    aero_power_W: 0.23715484344864313
    damping_power_W: 0.0025831024437350525
    input_power_W: 0.23974119531955196
    rotation_amplitude_deg: 69.0575344208964
    alpha_midstroke_deg: 24.747159044397783
    flip_phase_deg: -20.36808161912904
    flip_duration: 0.14375
    floquet_multipliers:
    - [0.4291894404196781, 0.0]
    - [0.15807234059831704, 0.0]
    - [0.002984635918679283, 0.0]
    - [1.1028419497939641e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3553895772681544e-05}
  stable: true
  collocation_multipliers:
  - [0.4291894404196781, 0.0]
  - [0.15807234059831704, 0.0]
  - [0.002984635918679283, 0.0]
  - [1.1028419497939641e-08, 0.0]
  arclength: 38.5726015658361
  newton_iterations: 6
- parameter: 11.089402410141467
  frequency_hz: 11.0894024101
  initial_state: [-0.43227241270413935, -1.0709819033168353, 88.74973411471227, 21.170115024434313]
  metrics:
    stroke_amplitude_deg: 80.76079332050604
    mean_lift_N: 0.05522417624480506
    mean_lift_gf: 5.631298786517828
    mean_drag_N: 0.03091789865622456
    lift_to_drag: 1.7861555488890584
    lift_coefficient: 1.3062442088580248
    aero_power_W: 0.23582509373122224
    damping_power_W: 0.0025848369852642626
    input_power_W: 0.2384053198735986
    rotation_amplitude_deg: 69.0533650082436
    alpha_midstroke_deg: 24.75049096401146
    flip_phase_deg: -20.377974221756983
    flip_duration: 0.144
    floquet_multipliers:
    - [0.2569232377361049, 0.0]
    - [0.1668319999347425, 0.0]
    - [1.9389635162473186e-06, 7.2793663386846176e-06]
    - [1.9389635162473186e-06, -7.2793663386846176e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.9340352347655394e-05}
  stable: true
  collocation_multipliers:
  - [0.2569232377361049, 0.0]
  - [0.1668319999347425, 0.0]
  - [1.9389635162473186e-06, 7.2793663386846176e-06]
  - [1.9389635162473186e-06, -7.2793663386846176e-06]
  arclength: 38.80119777360877
  newton_iterations: 6
- parameter: 11.105318279011545
  frequency_hz: 11.105318279
  initial_state: [-0.44156015713173513, -1.0755907216873657, 88.2393401982588, 34.92324541785948]
  metrics:
    stroke_amplitude_deg: 80.46773264136787
    mean_lift_N: 0.05496712908054775
    mean_lift_gf: 5.605087270428511
    mean_drag_N: 0.030807007566745415
    lift_to_drag: 1.7842411003878855
    lift_coefficient: 1.3059004668519694
    aero_power_W: 0.2345073849786949
    damping_power_W: 0.002588800513100549
    input_power_W: 0.23708208948420395
    rotation_amplitude_deg: 69.05418077933375
    alpha_midstroke_deg: 24.767025061515568
    flip_phase_deg: -20.42899023998359
    flip_duration: 0.144
    floquet_multipliers:
    - [0.244137564448215, 0.0]
    - [0.14751334220458384, 0.0]
    - [7.272655245045559e-06, 4.603377673755527e-06]
    - [7.272655245045559e-06, -4.603377673755527e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.945623147726634e-05}
  stable: true
  collocation_multipliers:
  - [0.244137564448215, 0.0]
  - [0.14751334220458384, 0.0]
  - [7.272655245045559e-06, 4.603377673755527e-06]
  - [7.272655245045559e-06, -4.603377673755527e-06]
  arclength: 39.02979398138144
  newton_iterations: 7
- parameter: 11.114749052621114
  frequency_hz: 11.1147490526
  initial_state: [-0.4468407029238804, -1.0792702159609804, 87.97556209407219, 42.86217225245589]
  metrics:
    stroke_amplitude_deg: 80.3154968498107
    mean_lift_N: 0.05482945876576524
    mean_lift_gf: 5.59104880522556
    mean_drag_N: 0.030735842465089598
    lift_to_drag: 1.7838931478140436
    lift_coefficient: 1.3053546060413792
    aero_power_W: 0.2337863119740298
    damping_power_W: 0.002591198799928343
    input_power_W: 0.2363904394565713
    rotation_amplitude_deg: 69.0515440416482
    alpha_midstroke_deg: 24.72946327338313
    flip_phase_deg: -20.48033404584273
    flip_duration: 0.14350000000000002
    floquet_multipliers:
    - [0.3772498706108809, 0.0]
    - [0.13745330169140757, 0.0]
    - [0.009963948995505525, 0.0]
    - [5.392799367656569e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.46920706390192e-05}
  stable: true
  collocation_multipliers:
  - [0.3772498706108809, 0.0]
  - [0.13745330169140757, 0.0]
  - [0.009963948995505525, 0.0]
  - [5.392799367656569e-09, 0.0]
  arclength: 39.16695170604504
  newton_iterations: 6
- parameter: 11.251906777284717
  frequency_hz: 11.2519067773
  initial_state: [-0.5177719140117274, -1.1693040829439345, 85.81538127526144, -58.1610585982043]
  metrics:
    stroke_amplitude_deg: 77.54784673990676
    mean_lift_N: 0.052448864432740036
    mean_lift_gf: 5.348295741434642
    mean_drag_N: 0.02974836093412135
    lift_to_drag: 1.763084176264018
    lift_coefficient: 1.306943832212361
    aero_power_W: 0.2209416679505869
    damping_power_W: 0.0025917155942498738
    input_power_W: 0.22351323665104228
    rotation_amplitude_deg: 69.00203049942246
    alpha_midstroke_deg: 24.431441863164874
    flip_phase_deg: -20.69676976279244
    flip_duration: 0.14775000000000002
    floquet_multipliers:
    - [0.43034084867308675, 0.0]
    - [0.17487478742590962, 0.0]
    - [0.009108007108523814, 0.0]
    - [8.516915493612689e-09, 0.0]
    stable: true
    periodicity_residual: 0.01445049824837274
  verification: {status: verified, energy_balance_error: -9.013736321103645e-05}
  stable: true
  collocation_multipliers:
  - [0.3021932805598654, 0.0]
  - [0.18391651309943435, 0.0]
  - [1.0209521413911918e-05, 0.0]
  - [9.931632402614378e-06, 0.0]
  arclength: 39.30410943070864
  newton_iterations: 4
- parameter: 11.266141723483562
  frequency_hz: 11.2661417235
  initial_state: [-0.5247792726815663, -1.1587397963344719, 85.84313576546583, -103.285799818859]
  metrics:
    stroke_amplitude_deg: 77.27515984217877
    mean_lift_N: 0.05221553749461365
    mean_lift_gf: 5.3245030152614445
    mean_drag_N: 0.029645711290675714
    lift_to_drag: 1.7613184241943516
    lift_coefficient: 1.3070195375944038
    aero_power_W: 0.21958718259644644
    damping_power_W: 0.0025905628107106894
    input_power_W: 0.22218816750716713
    rotation_amplitude_deg: 68.99271798262802
    alpha_midstroke_deg: 24.451187644975185
    flip_phase_deg: -20.696515866842567
    flip_duration: 0.148
    floquet_multipliers:
    - [0.1939922673898595, 0.024947324843161672]
    - [0.1939922673898595, -0.024947324843161672]
    - [0.0004250179739934562, 0.0]
    - [3.9492669699074054e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.690663830992881e-05}
  stable: true
  collocation_multipliers:
  - [0.1939922673898595, 0.024947324843161672]
  - [0.1939922673898595, -0.024947324843161672]
  - [0.0004250179739934562, 0.0]
  - [3.9492669699074054e-07, 0.0]
  arclength: 39.482414472771325
  newton_iterations: 6
- parameter: 11.27958816209175
  frequency_hz: 11.2795881621
  initial_state: [-0.5317368695254983, -1.1418769280997219, 85.60873336514017, -129.76988806948012]
  metrics:
    stroke_amplitude_deg: 76.98124507130787
    mean_lift_N: 0.05194020234262838
    mean_lift_gf: 5.296426643413233
    mean_drag_N: 0.02952917336064613
    lift_to_drag: 1.7589453557765247
    lift_coefficient: 1.306952669833998
    aero_power_W: 0.21815038341390247
    damping_power_W: 0.002592252132290426
    input_power_W: 0.22074180787685233
    rotation_amplitude_deg: 68.98575858685868
    alpha_midstroke_deg: 24.46434724614775
    flip_phase_deg: -20.72606241357027
    flip_duration: 0.14775000000000002
    floquet_multipliers:
    - [0.5173425914176666, 0.0]
    - [0.15862172227046922, 0.0]
    - [0.0032411098674607064, 0.0]
    - [2.615553905589018e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.7494906313079476e-06}
  stable: true
  collocation_multipliers:
  - [0.5173425914176666, 0.0]
  - [0.15862172227046922, 0.0]
  - [0.0032411098674607064, 0.0]
  - [2.615553905589018e-08, 0.0]
  arclength: 39.66071951483401
  newton_iterations: 7
- parameter: 11.286115184617973
  frequency_hz: 11.2861151846
  initial_state: [-0.5351399584191171, -1.1324524756098897, 85.36572887222836, -131.356492921693]
  metrics:
    stroke_amplitude_deg: 76.84625392002938
    mean_lift_N: 0.051804303261919746
    mean_lift_gf: 5.282568793820494
    mean_drag_N: 0.02946614753781671
    lift_to_drag: 1.758095563576282
    lift_coefficient: 1.306604196301934
    aero_power_W: 0.21747687373328262
    damping_power_W: 0.0025943568643267195
    input_power_W: 0.22006546612608102
    rotation_amplitude_deg: 68.98653950534778
    alpha_midstroke_deg: 24.419172063770088
    flip_phase_deg: -20.76501105353642
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [0.3483955816244678, 0.0]
    - [0.14737879375894772, 0.0]
    - [0.007311407157305852, 0.0]
    - [1.9333186258721133e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.619434857176226e-05}
  stable: true
  collocation_multipliers:
  - [0.3483955816244678, 0.0]
  - [0.14737879375894772, 0.0]
  - [0.007311407157305852, 0.0]
  - [1.9333186258721133e-08, 0.0]
  arclength: 39.76770254007162
  newton_iterations: 5
- parameter: 11.293392202796928
  frequency_hz: 11.2933922028
  initial_state: [-0.5391084911783314, -1.1204015991918796, 85.03568132557844, -129.68207289232546]
  metrics:
    stroke_amplitude_deg: 76.69274483307608
    mean_lift_N: 0.051629612097284
    mean_lift_gf: 5.264755252536187
    mean_drag_N: 0.029376757557670354
    lift_to_drag: 1.7574986618563477
    lift_coefficient: 1.3057320034236395
    aero_power_W: 0.21668500436884985
    damping_power_W: 0.0025987259629846023
    input_power_W: 0.21928032331021674
    rotation_amplitude_deg: 68.98303862761794
    alpha_midstroke_deg: 24.46963581867672
    flip_phase_deg: -20.855321134480363
    flip_duration: 0.14675000000000002
    floquet_multipliers:
    - [0.6292540510696061, 0.0]
    - [0.11135652085488473, 0.05011719829551807]
    - [0.11135652085488473, -0.05011719829551807]
    - [7.888488805180795e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.553728837263667e-05}
  stable: true
  collocation_multipliers:
  - [0.6292540510696061, 0.0]
  - [0.11135652085488473, 0.05011719829551807]
  - [0.11135652085488473, -0.05011719829551807]
  - [7.888488805180795e-10, 0.0]
  arclength: 39.90678047288051
  newton_iterations: 6
- parameter: 11.299204627638893
  frequency_hz: 11.2992046276
  initial_state: [-0.5424707698142794, -1.1089439074465846, 84.76554159439436, -127.8767851654945]
  metrics:
    stroke_amplitude_deg: 76.57766809612751
    mean_lift_N: 0.05146650639608904
    mean_lift_gf: 5.248123099742424
    mean_drag_N: 0.02928007008834367
    lift_to_drag: 1.7577316666525924
    lift_coefficient: 1.3041791052121772
    aero_power_W: 0.216064738011786
    damping_power_W: 0.002606024814359543
    input_power_W: 0.21866762320205488
    rotation_amplitude_deg: 68.99043839682027
    alpha_midstroke_deg: 24.50013100802889
    flip_phase_deg: -21.00761750456174
    flip_duration: 0.14575000000000002
    floquet_multipliers:
    - [0.4464180697514111, 0.0]
    - [0.10455712968831798, 0.09781697962522731]
    - [0.10455712968831798, -0.09781697962522731]
    - [7.572491209158315e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.4357974192451836e-05}
  stable: true
  collocation_multipliers:
  - [0.4464180697514111, 0.0]
  - [0.10455712968831798, 0.09781697962522731]
  - [0.10455712968831798, -0.09781697962522731]
  - [7.572491209158315e-10, 0.0]
  arclength: 40.04585840568941
  newton_iterations: 6
- parameter: 11.302655334139882
  frequency_hz: 11.3026553341
  initial_state: [-0.5448523385632748, -1.0981308014364077, 84.57035229628507, -126.05578949136468]
  metrics:
    stroke_amplitude_deg: 76.51014224952355
    mean_lift_N: 0.05131519113185204
    mean_lift_gf: 5.232693236921073
    mean_drag_N: 0.029172413971422114
    lift_to_drag: 1.759031363743893
    lift_coefficient: 1.301845764684224
    aero_power_W: 0.21565441974626154
    damping_power_W: 0.002616100544481791
    input_power_W: 0.21827822412240763
    rotation_amplitude_deg: 68.99817108232996
    alpha_midstroke_deg: 24.5016590921826
    flip_phase_deg: -21.242450392876727
    flip_duration: 0.14450000000000002
    floquet_multipliers:
    - [0.6749598282182705, 0.0]
    - [0.17302974723904052, 0.09735771197183744]
    - [0.17302974723904052, -0.09735771197183744]
    - [3.14104299385851e-10, 0.0]
    stable: true
    periodicity_residual: 0.0013734409929817785
  verification: {status: verified, energy_balance_error: 3.529363359664644e-05}
  stable: true
  collocation_multipliers:
  - [1.0084920937674062, 0.0]
  - [0.1719925393988051, 0.07998241778097702]
  - [0.1719925393988051, -0.07998241778097702]
  - [2.374234840924828e-10, 0.0]
  arclength: 40.184936338498304
  newton_iterations: 6
- parameter: 11.307967113265084
  frequency_hz: 11.3079671133
  initial_state: [-0.5477131483817609, -1.0867505790439609, 84.29226525075423, -123.9329596237101]
  metrics:
    stroke_amplitude_deg: 76.38600912253492
    mean_lift_N: 0.05114388100521021
    mean_lift_gf: 5.215224465562676
    mean_drag_N: 0.029075251557996302
    lift_to_drag: 1.7590176615735789
    lift_coefficient: 1.3004975483103502
    aero_power_W: 0.21503448312332402
    damping_power_W: 0.0026220590024478158
    input_power_W: 0.2176515892448281
    rotation_amplitude_deg: 69.00652273092093
    alpha_midstroke_deg: 24.53289915227543
    flip_phase_deg: -21.409698745241357
    flip_duration: 0.144
    floquet_multipliers:
    - [0.43387251691636425, 0.0]
    - [0.2048411834301089, 0.0]
    - [0.015344680006756933, 0.0]
    - [6.518662221069687e-09, 0.0]
    stable: true
    periodicity_residual: 0.000130318850361679
  verification: {status: verified, energy_balance_error: -2.2756006335207363e-05}
  stable: true
  collocation_multipliers:
  - [0.49663355312885515, 0.0]
  - [0.18877757493642056, 0.0]
  - [0.004430104475448718, 0.0]
  - [2.1923954210371323e-08, 0.0]
  arclength: 40.3240142713072
  newton_iterations: 5
- parameter: 11.321453893899708
  frequency_hz: 11.3214538939
  initial_state: [-0.5535689599100668, -1.0713348900486614, 83.73912398978938, -120.36796338242951]
  metrics:
    stroke_amplitude_deg: 76.09113103020256
    mean_lift_N: 0.05088799491266622
    mean_lift_gf: 5.189131345838407
    mean_drag_N: 0.028966951901479163
    lift_to_drag: 1.7567604311887466
    lift_coefficient: 1.3009344868057509
    aero_power_W: 0.213613117258857
    damping_power_W: 0.002618784948670948
    input_power_W: 0.2162393977240992
    rotation_amplitude_deg: 68.9979822645083
    alpha_midstroke_deg: 24.4728335429059
    flip_phase_deg: -21.427877423639124
    flip_duration: 0.14475000000000002
    floquet_multipliers:
    - [0.3510671603399047, 0.0]
    - [0.21657709944281428, 0.0]
    - [0.007160779840662451, 0.0]
    - [1.81999984445525e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.4663047761547115e-05}
  stable: true
  collocation_multipliers:
  - [0.3510671603399047, 0.0]
  - [0.21657709944281428, 0.0]
  - [0.007160779840662451, 0.0]
  - [1.81999984445525e-08, 0.0]
  arclength: 40.50481558395876
  newton_iterations: 6
- parameter: 11.33699286803269
  frequency_hz: 11.336992868
  initial_state: [-0.5599834374922423, -1.0560685580645313, 83.09980136193107, -116.35258068340465]
  metrics:
    stroke_amplitude_deg: 75.73705171586577
    mean_lift_N: 0.05061005882036029
    mean_lift_gf: 5.1607897518887995
    mean_drag_N: 0.028868335030920515
    lift_to_drag: 1.7531339707036269
    lift_coefficient: 1.3023774753555741
    aero_power_W: 0.2119387714745624
    damping_power_W: 0.002611701437006642
    input_power_W: 0.21455693775154955
    rotation_amplitude_deg: 68.98385946884979
    alpha_midstroke_deg: 24.453947149562214
    flip_phase_deg: -21.35974138502216
    flip_duration: 0.14650000000000002
    floquet_multipliers:
    - [0.40732271552914123, 0.0]
    - [0.220525010294591, 0.0]
    - [0.12288303791829319, 0.0]
    - [9.538841341173482e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.0131116002432354e-05}
  stable: true
  collocation_multipliers:
  - [0.40732271552914123, 0.0]
  - [0.220525010294591, 0.0]
  - [0.12288303791829319, 0.0]
  - [9.538841341173482e-10, 0.0]
  arclength: 40.68561689661032
  newton_iterations: 6
- parameter: 11.35346477312065
  frequency_hz: 11.3534647731
  initial_state: [-0.5666281587344212, -1.0408070547324375, 82.40792135790281, -111.8799454316331]
  metrics:
    stroke_amplitude_deg: 75.3509101430959
    mean_lift_N: 0.05031122940512146
    mean_lift_gf: 5.130317631925425
    mean_drag_N: 0.028767571696025982
    lift_to_drag: 1.7488869042106732
    lift_coefficient: 1.3041983986877832
    aero_power_W: 0.21011780113098102
    damping_power_W: 0.00260357729861064
    input_power_W: 0.2127174241894207
    rotation_amplitude_deg: 68.9689809126661
    alpha_midstroke_deg: 24.475803864808057
    flip_phase_deg: -21.25980065590504
    flip_duration: 0.14825
    floquet_multipliers:
    - [0.35432884609613247, 0.0]
    - [0.21968931926765436, 0.0]
    - [0.010881156484320453, 0.0]
    - [1.3784075415663537e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.8589169110347715e-05}
  stable: true
  collocation_multipliers:
  - [0.35432884609613247, 0.0]
  - [0.21968931926765436, 0.0]
  - [0.010881156484320453, 0.0]
  - [1.3784075415663537e-08, 0.0]
  arclength: 40.86641820926188
  newton_iterations: 5
- parameter: 11.374954505751456
  frequency_hz: 11.3749545058
  initial_state: [-0.5752171702618498, -1.0217874810080378, 81.51720137908012, -105.55894141225679]
  metrics:
    stroke_amplitude_deg: 74.86253659309683
    mean_lift_N: 0.049923558199582135
    mean_lift_gf: 5.090786170566109
    mean_drag_N: 0.028630076433922028
    lift_to_drag: 1.7437451944917186
    lift_coefficient: 1.3061398771347934
    aero_power_W: 0.20776687936497523
    damping_power_W: 0.002594276717437941
    input_power_W: 0.21035775210365487
    rotation_amplitude_deg: 68.9465672743964
    alpha_midstroke_deg: 24.503323340534877
    flip_phase_deg: -21.144702932654
    flip_duration: 0.15000000000000002
    floquet_multipliers:
    - [0.34294735750571137, 0.0]
    - [0.2134636244335819, 0.0]
    - [0.004951569830044761, 0.0]
    - [3.566086668263996e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.618185554970383e-05}
  stable: true
  collocation_multipliers:
  - [0.34294735750571137, 0.0]
  - [0.2134636244335819, 0.0]
  - [0.004951569830044761, 0.0]
  - [3.566086668263996e-08, 0.0]
  arclength: 41.10145991570891
  newton_iterations: 7
- parameter: 11.387465884128487
  frequency_hz: 11.3874658841
  initial_state: [-0.580183981296507, -1.0114617398886276, 81.02754567166252, -101.63114562730128]
  metrics:
    stroke_amplitude_deg: 74.60100067874032
    mean_lift_N: 0.049709007658048185
    mean_lift_gf: 5.068908103995573
    mean_drag_N: 0.02854440219855965
    lift_to_drag: 1.741462557606356
    lift_coefficient: 1.3067851203446592
    aero_power_W: 0.2064623110631974
    damping_power_W: 0.00258997949086671
    input_power_W: 0.20906911368315095
    rotation_amplitude_deg: 68.93986629173628
    alpha_midstroke_deg: 24.518032815348075
    flip_phase_deg: -21.101549129518055
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.4185973205326555, 0.0]
    - [0.21509075763004132, 0.0]
    - [0.0449255659132321, 0.0]
    - [3.212485613491483e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.04668312333201e-05}
  stable: true
  collocation_multipliers:
  - [0.4185973205326555, 0.0]
  - [0.21509075763004132, 0.0]
  - [0.0449255659132321, 0.0]
  - [3.212485613491483e-09, 0.0]
  arclength: 41.242484939577125
  newton_iterations: 6
- parameter: 11.39897268473208
  frequency_hz: 11.3989726847
  initial_state: [-0.5846582962530394, -1.0015646962520424, 80.51388922309029, -97.73165966168406]
  metrics:
    stroke_amplitude_deg: 74.3180002208367
    mean_lift_N: 0.04947589320604649
    mean_lift_gf: 5.045137045377014
    mean_drag_N: 0.028464111147016122
    lift_to_drag: 1.7381850763055717
    lift_coefficient: 1.3079367984883055
    aero_power_W: 0.20511308155295208
    damping_power_W: 0.002585786154602287
    input_power_W: 0.20769438884262797
    rotation_amplitude_deg: 68.93123515439157
    alpha_midstroke_deg: 24.569506833952982
    flip_phase_deg: -21.0363445446371
    flip_duration: 0.15150000000000002
    floquet_multipliers:
    - [0.46442237866240965, 0.0]
    - [0.2119025705880015, 0.0]
    - [0.10712227924027509, 0.0]
    - [1.3225934442830468e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.1564689115321273e-05}
  stable: true
  collocation_multipliers:
  - [0.46442237866240965, 0.0]
  - [0.2119025705880015, 0.0]
  - [0.10712227924027509, 0.0]
  - [1.3225934442830468e-09, 0.0]
  arclength: 41.38350996344534
  newton_iterations: 5
- parameter: 11.414732192013128
  frequency_hz: 11.414732192
  initial_state: [-0.5908999848573934, -0.9879491257045085, 79.8222646949986, -91.8807950113959]
  metrics:
    stroke_amplitude_deg: 73.95220959944596
    mean_lift_N: 0.04915710896526543
    mean_lift_gf: 5.012630099500383
    mean_drag_N: 0.028339917873259172
    lift_to_drag: 1.7345536844921075
    lift_coefficient: 1.308775454899002
    aero_power_W: 0.20330229507699274
    damping_power_W: 0.0025819828587201068
    input_power_W: 0.20587767743246188
    rotation_amplitude_deg: 68.91745064169154
    alpha_midstroke_deg: 24.52089028165881
    flip_phase_deg: -20.991972001826
    flip_duration: 0.15225
    floquet_multipliers:
    - [0.343713809787355, 0.0]
    - [0.2009833068891922, 0.0]
    - [0.001194964908490584, 0.0]
    - [1.7823549925389256e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.206031529635246e-05}
  stable: true
  collocation_multipliers:
  - [0.343713809787355, 0.0]
  - [0.2009833068891922, 0.0]
  - [0.001194964908490584, 0.0]
  - [1.7823549925389256e-07, 0.0]
  arclength: 41.566842494474024
  newton_iterations: 6
- parameter: 11.429254566826605
  frequency_hz: 11.4292545668
  initial_state: [-0.5965576967948061, -0.976575551834998, 79.21445778113242, -86.120920854046]
  metrics:
    stroke_amplitude_deg: 73.63173855297455
    mean_lift_N: 0.04886741808922131
    mean_lift_gf: 4.983089851194985
    mean_drag_N: 0.028215226230046776
    lift_to_drag: 1.7319520208979127
    lift_coefficient: 1.3090795636200419
    aero_power_W: 0.20167488395121208
    damping_power_W: 0.0025798411129474264
    input_power_W: 0.20426596368999142
    rotation_amplitude_deg: 68.90397330329132
    alpha_midstroke_deg: 24.51768950573005
    flip_phase_deg: -20.981932053937665
    flip_duration: 0.15225
    floquet_multipliers:
    - [0.3954122294045588, 0.0]
    - [0.18890097102270487, 0.0]
    - [0.0014702106259822892, 0.0]
    - [1.577474773974097e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.50195716843435e-05}
  stable: true
  collocation_multipliers:
  - [0.3954122294045588, 0.0]
  - [0.18890097102270487, 0.0]
  - [0.0014702106259822892, 0.0]
  - [1.577474773974097e-07, 0.0]
  arclength: 41.750175025502706
  newton_iterations: 6
- parameter: 11.44158777597674
  frequency_hz: 11.441587776
  initial_state: [-0.6015348780933708, -0.9658650257074564, 78.65574255213717, -80.30357686139469]
  metrics:
    stroke_amplitude_deg: 73.34627234204467
    mean_lift_N: 0.04858324339942255
    mean_lift_gf: 4.954112097344409
    mean_drag_N: 0.02808774243098542
    lift_to_drag: 1.7296955609300662
    lift_coefficient: 1.3087912689106405
    aero_power_W: 0.20021844686217788
    damping_power_W: 0.002581383790507769
    input_power_W: 0.20280479824439507
    rotation_amplitude_deg: 68.90047609916797
    alpha_midstroke_deg: 24.595313634931053
    flip_phase_deg: -21.024744635616305
    flip_duration: 0.15225
    floquet_multipliers:
    - [0.3411016117835405, 0.0]
    - [0.16786320523759593, 0.0]
    - [0.00733968630301168, 0.0]
    - [4.3626759569302865e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.449444861473974e-05}
  stable: true
  collocation_multipliers:
  - [0.3411016117835405, 0.0]
  - [0.16786320523759593, 0.0]
  - [0.00733968630301168, 0.0]
  - [4.3626759569302865e-08, 0.0]
  arclength: 41.93350755653139
  newton_iterations: 5
- parameter: 11.453827195978013
  frequency_hz: 11.453827196
  initial_state: [-0.6069510248236504, -0.9530191123298881, 78.05742453456259, -72.39516808306229]
  metrics:
    stroke_amplitude_deg: 73.0620305324934
    mean_lift_N: 0.048233007414661265
    mean_lift_gf: 4.918397966141471
    mean_drag_N: 0.02790485129647928
    lift_to_drag: 1.728481076720404
    lift_coefficient: 1.3066888458665649
    aero_power_W: 0.19869671045797926
    damping_power_W: 0.0025908554487389813
    input_power_W: 0.20128449336169868
    rotation_amplitude_deg: 68.90587380160787
    alpha_midstroke_deg: 24.557073053348592
    flip_phase_deg: -21.229858443033088
    flip_duration: 0.1505
    floquet_multipliers:
    - [0.5637922979507535, 0.0]
    - [0.11095669103723732, 0.08988629121774562]
    - [0.11095669103723732, -0.08988629121774562]
    - [1.7879455450846916e-09, 0.0]
    stable: true
    periodicity_residual: 0.000772067925226296
  verification: {status: verified, energy_balance_error: -1.52646881448762e-05}
  stable: true
  collocation_multipliers:
  - [2.6698523122989544, 0.0]
  - [0.14665544033297864, 0.0815904379943101]
  - [0.14665544033297864, -0.0815904379943101]
  - [2.7780252482753314e-10, 0.0]
  arclength: 42.17183984686868
  newton_iterations: 7
- parameter: 11.4576390659698
  frequency_hz: 11.457639066
  initial_state: [-0.6091675787745746, -0.9463387110447985, 77.83995303052855, -67.61539799191121]
  metrics:
    stroke_amplitude_deg: 72.98092084459293
    mean_lift_N: 0.04805510349526645
    mean_lift_gf: 4.900256815045551
    mean_drag_N: 0.02778152039880942
    lift_to_drag: 1.7297506689851954
    lift_coefficient: 1.3038965497041746
    aero_power_W: 0.19817470929521974
    damping_power_W: 0.00260212049557171
    input_power_W: 0.20078430409873338
    rotation_amplitude_deg: 68.91224379185394
    alpha_midstroke_deg: 24.613949443226133
    flip_phase_deg: -21.490548453701102
    flip_duration: 0.1485
    floquet_multipliers:
    - [3.125726439889023, 0.0]
    - [0.16829048863079035, 0.09948511346674589]
    - [0.16829048863079035, -0.09948511346674589]
    - [1.8731282548300898e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.7225558917454673e-05}
  stable: false
  collocation_multipliers:
  - [3.125726439889023, 0.0]
  - [0.16829048863079035, 0.09948511346674589]
  - [0.16829048863079035, -0.09948511346674589]
  - [1.8731282548300898e-10, 0.0]
  arclength: 42.314839221071054
  newton_iterations: 7
- parameter: 11.458443662872424
  frequency_hz: 11.4584436629
  initial_state: [-0.6099531182723971, -0.9427986280047433, 77.76435137532974, -64.8750913676715]
  metrics:
    stroke_amplitude_deg: 72.96309073426109
    mean_lift_N: 0.04796280949002191
    mean_lift_gf: 4.890845445694698
    mean_drag_N: 0.027706266902474155
    lift_to_drag: 1.7311177163942955
    lift_coefficient: 1.301845580415637
    aero_power_W: 0.19801720907253106
    damping_power_W: 0.002610128004180797
    input_power_W: 0.2006424023762425
    rotation_amplitude_deg: 68.92142961003783
    alpha_midstroke_deg: 24.56225148067282
    flip_phase_deg: -21.69114396542595
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [0.7724939530471604, 0.0]
    - [0.1928582401327086, 0.106517290444739]
    - [0.1928582401327086, -0.106517290444739]
    - [6.06614707053461e-10, 0.0]
    stable: true
    periodicity_residual: 0.003967774835172177
  verification: {status: verified, energy_balance_error: 7.508532270459723e-05}
  stable: true
  collocation_multipliers:
  - [0.27411410606803693, 0.0]
  - [0.11887980637571174, 0.1839202340605078]
  - [0.11887980637571174, -0.1839202340605078]
  - [1.7453806624546765e-09, 0.0]
  arclength: 42.400638845592475
  newton_iterations: 6
- parameter: 11.460510162375622
  frequency_hz: 11.4605101624
  initial_state: [-0.6108377050880375, -0.9391401264620591, 77.62215079321439, -62.0328994531098]
  metrics:
    stroke_amplitude_deg: 72.89624218756785
    mean_lift_N: 0.04785016648241097
    mean_lift_gf: 4.879359055580751
    mean_drag_N: 0.02763910090109421
    lift_to_drag: 1.73124902483773
    lift_coefficient: 1.300702099347733
    aero_power_W: 0.1976937670604765
    damping_power_W: 0.0026150527222306625
    input_power_W: 0.20030376392135374
    rotation_amplitude_deg: 68.92933392078093
    alpha_midstroke_deg: 24.54427024291782
    flip_phase_deg: -21.837035759430005
    flip_duration: 0.14725000000000002
    floquet_multipliers:
    - [0.8192348686415611, 0.0]
    - [0.24251948031614995, 0.0]
    - [0.04077978989749245, 0.0]
    - [2.985324654636356e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.5240970286577832e-05}
  stable: true
  collocation_multipliers:
  - [0.8192348686415611, 0.0]
  - [0.24251948031614995, 0.0]
  - [0.04077978989749245, 0.0]
  - [2.985324654636356e-09, 0.0]
  arclength: 42.486438470113896
  newton_iterations: 5
- parameter: 11.468856913451269
  frequency_hz: 11.4688569135
  initial_state: [-0.6134548722601514, -0.9346401237429535, 77.26778087147585, -57.90076690907441]
  metrics:
    stroke_amplitude_deg: 72.69944639495564
    mean_lift_N: 0.04767298098818623
    mean_lift_gf: 4.8612911634642035
    mean_drag_N: 0.02756184978046213
    lift_to_drag: 1.7296727675361019
    lift_coefficient: 1.3010153000617253
    aero_power_W: 0.1967387878509635
    damping_power_W: 0.0026121397227472933
    input_power_W: 0.19935545805165647
    rotation_amplitude_deg: 68.92375174249813
    alpha_midstroke_deg: 24.558561082755496
    flip_phase_deg: -21.85868952758042
    flip_duration: 0.14775000000000002
    floquet_multipliers:
    - [0.4121995959538343, 0.0]
    - [0.3233509743994962, 0.0]
    - [0.023869036532970074, 0.0]
    - [7.003617132097138e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.272562783061797e-05}
  stable: true
  collocation_multipliers:
  - [0.4121995959538343, 0.0]
  - [0.3233509743994962, 0.0]
  - [0.023869036532970074, 0.0]
  - [7.003617132097138e-09, 0.0]
  arclength: 42.59797798199175
  newton_iterations: 5
- parameter: 11.482081399104782
  frequency_hz: 11.4820813991
  initial_state: [-0.6173361451689254, -0.9287417124114961, 76.68932818886898, -52.242950573577936]
  metrics:
    stroke_amplitude_deg: 72.36784312804177
    mean_lift_N: 0.04740769073864849
    mean_lift_gf: 4.834239086604344
    mean_drag_N: 0.02746833864062892
    lift_to_drag: 1.7259030973401104
    lift_coefficient: 1.3026533825686182
    aero_power_W: 0.1951755917043702
    damping_power_W: 0.0026039674781424796
    input_power_W: 0.1977809782601268
    rotation_amplitude_deg: 68.9081412663642
    alpha_midstroke_deg: 24.5611692635134
    flip_phase_deg: -21.790217276036472
    flip_duration: 0.14950000000000002
    floquet_multipliers:
    - [0.3210153706367852, 0.0]
    - [0.2551361218013983, 0.0]
    - [0.0028720558841026462, 0.0]
    - [1.1724471358460986e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.174995424730443e-06}
  stable: true
  collocation_multipliers:
  - [0.3210153706367852, 0.0]
  - [0.2551361218013983, 0.0]
  - [0.0028720558841026462, 0.0]
  - [1.1724471358460986e-07, 0.0]
  arclength: 42.74297934743295
  newton_iterations: 5
- parameter: 11.501429848938796
  frequency_hz: 11.5014298489
  initial_state: [-0.6228483073081045, -0.9217605616978117, 75.86130206951373, -44.340995205044486]
  metrics:
    stroke_amplitude_deg: 71.8911998654222
    mean_lift_N: 0.04703662883257975
    mean_lift_gf: 4.796401302440666
    mean_drag_N: 0.02734202695165857
    lift_to_drag: 1.7203051154818099
    lift_coefficient: 1.3052497693359002
    aero_power_W: 0.1929223385139251
    damping_power_W: 0.002591473457563974
    input_power_W: 0.19550986506547946
    rotation_amplitude_deg: 68.88747216198827
    alpha_midstroke_deg: 24.59425213964872
    flip_phase_deg: -21.65210032850056
    flip_duration: 0.15175000000000002
    floquet_multipliers:
    - [0.37007146485722076, 0.0]
    - [0.22157592939528828, 0.0]
    - [0.004358721660567252, 0.0]
    - [8.48254151156574e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.0187758854458816e-05}
  stable: true
  collocation_multipliers:
  - [0.37007146485722076, 0.0]
  - [0.22157592939528828, 0.0]
  - [0.004358721660567252, 0.0]
  - [8.48254151156574e-08, 0.0]
  arclength: 42.93148112250652
  newton_iterations: 7
- parameter: 11.512789165420992
  frequency_hz: 11.5127891654
  initial_state: [-0.625988594733063, -0.917905554517612, 75.35430114205145, -39.591799046565804]
  metrics:
    stroke_amplitude_deg: 71.59915565195104
    mean_lift_N: 0.04680705058473928
    mean_lift_gf: 4.772990836293666
    mean_drag_N: 0.027268388770256575
    lift_to_drag: 1.7165315845795337
    lift_coefficient: 1.3069137967023665
    aero_power_W: 0.19155615004330215
    damping_power_W: 0.0025842519955334617
    input_power_W: 0.19411878500496849
    rotation_amplitude_deg: 68.87585967989301
    alpha_midstroke_deg: 24.605193785817352
    flip_phase_deg: -21.559540223440372
    flip_duration: 0.15325
    floquet_multipliers:
    - [0.31966720147280386, 0.0]
    - [0.25449346089535263, 0.0]
    - [0.00044119734286261715, 0.0]
    - [8.05275003008133e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011135982468966347}
  stable: true
  collocation_multipliers:
  - [0.31966720147280386, 0.0]
  - [0.25449346089535263, 0.0]
  - [0.00044119734286261715, 0.0]
  - [8.05275003008133e-07, 0.0]
  arclength: 43.04458218755066
  newton_iterations: 6
- parameter: 11.52423511045109
  frequency_hz: 11.5242351105
  initial_state: [-0.6292019359275429, -0.9145376671985542, 74.86034541969534, -34.66814475654582]
  metrics:
    stroke_amplitude_deg: 71.31961384436441
    mean_lift_N: 0.046582021691227354
    mean_lift_gf: 4.750044275183407
    mean_drag_N: 0.027189299368581495
    lift_to_drag: 1.713248328313125
    lift_coefficient: 1.3082439003064843
    aero_power_W: 0.1902140472582468
    damping_power_W: 0.002577793391225709
    input_power_W: 0.19276767128713113
    rotation_amplitude_deg: 68.86443986801244
    alpha_midstroke_deg: 24.605202655689713
    flip_phase_deg: -21.481841388682284
    flip_duration: 0.1545
    floquet_multipliers:
    - [0.2926641584836205, 0.0]
    - [0.2564915028628809, 0.0]
    - [0.00016304460512741863, 0.0]
    - [2.808619931666497e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012538078703763753}
  stable: true
  collocation_multipliers:
  - [0.2926641584836205, 0.0]
  - [0.2564915028628809, 0.0]
  - [0.00016304460512741863, 0.0]
  - [2.808619931666497e-06, 0.0]
  arclength: 43.1576832525948
  newton_iterations: 6
- parameter: 11.535705425378016
  frequency_hz: 11.5357054254
  initial_state: [-0.6324167441308253, -0.9116070655810632, 74.3696225535063, -29.584578995264444]
  metrics:
    stroke_amplitude_deg: 71.04424801031554
    mean_lift_N: 0.04635577598955936
    mean_lift_gf: 4.726973634172665
    mean_drag_N: 0.027105788247543134
    lift_to_drag: 1.7101799647446534
    lift_coefficient: 1.30939376455347
    aero_power_W: 0.18887451567895291
    damping_power_W: 0.0025718961882249276
    input_power_W: 0.19142556426270763
    rotation_amplitude_deg: 68.85140333701932
    alpha_midstroke_deg: 24.608903342793425
    flip_phase_deg: -21.413077192519353
    flip_duration: 0.1555
    floquet_multipliers:
    - [0.3305364639110936, 0.0]
    - [0.2636599586411134, 0.0]
    - [0.024877386595986418, 0.0]
    - [1.6580908461493744e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010890710731616491}
  stable: true
  collocation_multipliers:
  - [0.3305364639110936, 0.0]
  - [0.2636599586411134, 0.0]
  - [0.024877386595986418, 0.0]
  - [1.6580908461493744e-08, 0.0]
  arclength: 43.27078431763894
  newton_iterations: 6
- parameter: 11.546120152006177
  frequency_hz: 11.546120152
  initial_state: [-0.6352903109478472, -0.9094750474127263, 73.93051584278201, -24.91600561217438]
  metrics:
    stroke_amplitude_deg: 70.79733213280502
    mean_lift_N: 0.04615082839542475
    mean_lift_gf: 4.706074795717677
    mean_drag_N: 0.027027845819480433
    lift_to_drag: 1.7075289204943351
    lift_coefficient: 1.3103464670834473
    aero_power_W: 0.1876632398064797
    damping_power_W: 0.0025667947687052686
    input_power_W: 0.19021761515395724
    rotation_amplitude_deg: 68.84017135412377
    alpha_midstroke_deg: 24.66454778488785
    flip_phase_deg: -21.354810977466393
    flip_duration: 0.15625000000000003
    floquet_multipliers:
    - [0.3326002712795097, 0.05010829078681721]
    - [0.3326002712795097, -0.05010829078681721]
    - [0.20751916795388237, 0.0]
    - [1.6107993730163552e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.529059476259462e-05}
  stable: true
  collocation_multipliers:
  - [0.3326002712795097, 0.05010829078681721]
  - [0.3326002712795097, -0.05010829078681721]
  - [0.20751916795388237, 0.0]
  - [1.6107993730163552e-09, 0.0]
  arclength: 43.38388538268308
  newton_iterations: 5
- parameter: 11.561198425532861
  frequency_hz: 11.5611984255
  initial_state: [-0.6394511409371686, -0.9073765711684048, 73.31887944737544, -17.991599925044625]
  metrics:
    stroke_amplitude_deg: 70.45597082433859
    mean_lift_N: 0.045861131556286155
    mean_lift_gf: 4.676533939345868
    mean_drag_N: 0.026908467942282736
    lift_to_drag: 1.7043382646182568
    lift_coefficient: 1.3113421479721805
    aero_power_W: 0.18595029099251775
    damping_power_W: 0.0025603582669317337
    input_power_W: 0.18852747485057614
    rotation_amplitude_deg: 68.82602631580919
    alpha_midstroke_deg: 24.626565356378812
    flip_phase_deg: -21.291181847452624
    flip_duration: 0.157
    floquet_multipliers:
    - [0.38220905491425994, 0.0]
    - [0.2744868823583694, 0.0]
    - [0.055045885606975785, 0.0]
    - [7.188118551422768e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.924742210644392e-05}
  stable: true
  collocation_multipliers:
  - [0.38220905491425994, 0.0]
  - [0.2744868823583694, 0.0]
  - [0.055045885606975785, 0.0]
  - [7.188118551422768e-09, 0.0]
  arclength: 43.53091676724046
  newton_iterations: 6
- parameter: 11.573145077832425
  frequency_hz: 11.5731450778
  initial_state: [-0.642708286099705, -0.9051672775704632, 72.75357825469344, -11.596489626967804]
  metrics:
    stroke_amplitude_deg: 70.14229194089667
    mean_lift_N: 0.04557909162173029
    mean_lift_gf: 4.647773869948483
    mean_drag_N: 0.02680235245550632
    lift_to_drag: 1.7005631015932126
    lift_coefficient: 1.3122468435594847
    aero_power_W: 0.18443145676448086
    damping_power_W: 0.0025571342825832224
    input_power_W: 0.18698048356864924
    rotation_amplitude_deg: 68.81614481844922
    alpha_midstroke_deg: 24.65786391216819
    flip_phase_deg: -21.24761729185316
    flip_duration: 0.1575
    floquet_multipliers:
    - [0.34398310615300093, 0.0]
    - [0.23608616531436014, 0.0]
    - [0.002679381708232985, 0.0]
    - [1.9701002784285433e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.336002485449353e-05}
  stable: true
  collocation_multipliers:
  - [0.34398310615300093, 0.0]
  - [0.23608616531436014, 0.0]
  - [0.002679381708232985, 0.0]
  - [1.9701002784285433e-07, 0.0]
  arclength: 43.67794815179784
  newton_iterations: 6
- parameter: 11.58494613907772
  frequency_hz: 11.5849461391
  initial_state: [-0.6460343063506957, -0.904478970638774, 72.25894407117877, -5.13823036147077]
  metrics:
    stroke_amplitude_deg: 69.87384504913817
    mean_lift_N: 0.04532662166455537
    mean_lift_gf: 4.6220290990863715
    mean_drag_N: 0.026688561304764345
    lift_to_drag: 1.698353880786516
    lift_coefficient: 1.3123467472678918
    aero_power_W: 0.18304656885035328
    damping_power_W: 0.002555009562809283
    input_power_W: 0.18561698181927927
    rotation_amplitude_deg: 68.80523931041631
    alpha_midstroke_deg: 24.639135487167998
    flip_phase_deg: -21.247602218612894
    flip_duration: 0.1575
    floquet_multipliers:
    - [0.6425144459117575, 0.0]
    - [0.22003359502768047, 0.0]
    - [0.002301299948926045, 0.0]
    - [1.3363011490367126e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.29848969945169e-05}
  stable: true
  collocation_multipliers:
  - [0.6425144459117575, 0.0]
  - [0.22003359502768047, 0.0]
  - [0.002301299948926045, 0.0]
  - [1.3363011490367126e-07, 0.0]
  arclength: 43.82497953635522
  newton_iterations: 6
- parameter: 11.595433818857028
  frequency_hz: 11.5954338189
  initial_state: [-0.6490953757701148, -0.9039408132127591, 71.76793249773513, 1.906613911983167]
  metrics:
    stroke_amplitude_deg: 69.61206765470214
    mean_lift_N: 0.04505669875515461
    mean_lift_gf: 4.594504622389359
    mean_drag_N: 0.026565137333632326
    lift_to_drag: 1.696083787909177
    lift_coefficient: 1.3119849987401346
    aero_power_W: 0.18170659721549118
    damping_power_W: 0.002556413399158819
    input_power_W: 0.1842724534358144
    rotation_amplitude_deg: 68.80019962520508
    alpha_midstroke_deg: 24.662574744827314
    flip_phase_deg: -21.29547421665641
    flip_duration: 0.157
    floquet_multipliers:
    - [0.2019600609719669, 0.02878398669687787]
    - [0.2019600609719669, -0.02878398669687787]
    - [0.0010165118694699334, 0.0]
    - [1.227123927535831e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.12438022521887e-05}
  stable: true
  collocation_multipliers:
  - [0.2019600609719669, 0.02878398669687787]
  - [0.2019600609719669, -0.02878398669687787]
  - [0.0010165118694699334, 0.0]
  - [1.227123927535831e-06, 0.0]
  arclength: 43.9720109209126
  newton_iterations: 6
- parameter: 11.603075930429059
  frequency_hz: 11.6030759304
  initial_state: [-0.6515662935791855, -0.9041802813716451, 71.38457053085969, 8.852943398303102]
  metrics:
    stroke_amplitude_deg: 69.41490810259337
    mean_lift_N: 0.04481471564110661
    mean_lift_gf: 4.569829211923196
    mean_drag_N: 0.026442028234558365
    lift_to_drag: 1.6948289761878437
    lift_coefficient: 1.3106340348094365
    aero_power_W: 0.18066139705138445
    damping_power_W: 0.0025621437051983856
    input_power_W: 0.18322229205985774
    rotation_amplitude_deg: 68.8010875012748
    alpha_midstroke_deg: 24.64605518486981
    flip_phase_deg: -21.424435473216306
    flip_duration: 0.15575
    floquet_multipliers:
    - [0.24949870084287595, 0.0]
    - [0.12831030330275747, 0.0]
    - [0.01440151571663191, 0.0]
    - [1.0950811369924461e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.815200874643289e-06}
  stable: true
  collocation_multipliers:
  - [0.24949870084287595, 0.0]
  - [0.12831030330275747, 0.0]
  - [0.01440151571663191, 0.0]
  - [1.0950811369924461e-07, 0.0]
  arclength: 44.11904230546998
  newton_iterations: 6
- parameter: 11.606123086923226
  frequency_hz: 11.6061230869
  initial_state: [-0.6531255289141157, -0.9050257543859861, 71.16525988487628, 15.792364511828188]
  metrics:
    stroke_amplitude_deg: 69.31717720442823
    mean_lift_N: 0.04461356444320831
    mean_lift_gf: 4.549317498147514
    mean_drag_N: 0.02631598433935677
    lift_to_drag: 1.6953028953010383
    lift_coefficient: 1.3077460370064389
    aero_power_W: 0.18008399669018046
    damping_power_W: 0.002574839549939735
    input_power_W: 0.18263217299741524
    rotation_amplitude_deg: 68.81392214376761
    alpha_midstroke_deg: 24.662653458635553
    flip_phase_deg: -21.691927152511884
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.7971923023850608, 0.0]
    - [0.15450074595441965, 0.15653815702476254]
    - [0.15450074595441965, -0.15653815702476254]
    - [1.5102659654923037e-09, 0.0]
    stable: true
    periodicity_residual: 0.007469401291048572
  verification: {status: verified, energy_balance_error: -0.00014599422581109995}
  stable: true
  collocation_multipliers:
  - [1.880005876278962, 0.0]
  - [0.1699234607410563, 0.1351058500658292]
  - [0.1699234607410563, -0.1351058500658292]
  - [6.753221467767502e-10, 0.0]
  arclength: 44.26607369002736
  newton_iterations: 7
- parameter: 11.60710250815905
  frequency_hz: 11.6071025082
  initial_state: [-0.6539359594255881, -0.9064790182938246, 71.1153387514652, 19.983319784055617]
  metrics:
    stroke_amplitude_deg: 69.30656355806718
    mean_lift_N: 0.044522958555176226
    mean_lift_gf: 4.540078268845755
    mean_drag_N: 0.026235691763434946
    lift_to_drag: 1.6970377208512757
    lift_coefficient: 1.305269576481435
    aero_power_W: 0.1799202413913647
    damping_power_W: 0.0025835108471815617
    input_power_W: 0.18249663126872104
    rotation_amplitude_deg: 68.82058636924266
    alpha_midstroke_deg: 24.71317727172558
    flip_phase_deg: -21.9090056798938
    flip_duration: 0.15225
    floquet_multipliers:
    - [11.761900940495158, 0.0]
    - [0.17699723822276808, 0.11786316790511872]
    - [0.17699723822276808, -0.11786316790511872]
    - [1.1485451353711634e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.901973299845479e-05}
  stable: false
  collocation_multipliers:
  - [11.761900940495158, 0.0]
  - [0.17699723822276808, 0.11786316790511872]
  - [0.17699723822276808, -0.11786316790511872]
  - [1.1485451353711634e-10, 0.0]
  arclength: 44.35429252076179
  newton_iterations: 6
- parameter: 11.607632775178198
  frequency_hz: 11.6076327752
  initial_state: [-0.6545748924532999, -0.9081685049978743, 71.08139379897011, 24.50827621582213]
  metrics:
    stroke_amplitude_deg: 69.30386223012877
    mean_lift_N: 0.04443125743322576
    mean_lift_gf: 4.53072735676564
    mean_drag_N: 0.02615135042377667
    lift_to_drag: 1.6990043234183845
    lift_coefficient: 1.3025637241727936
    aero_power_W: 0.17980765688700417
    damping_power_W: 0.0025927121847464977
    input_power_W: 0.18240934023701766
    rotation_amplitude_deg: 68.83003336843991
    alpha_midstroke_deg: 24.674716688139913
    flip_phase_deg: -22.15800445775345
    flip_duration: 0.15075
    floquet_multipliers:
    - [3.0303724958719753, 0.0]
    - [0.1823958117864788, 0.1044957295816319]
    - [0.1823958117864788, -0.1044957295816319]
    - [4.6315310557224673e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.918150164530714e-05}
  stable: false
  collocation_multipliers:
  - [3.0303724958719753, 0.0]
  - [0.1823958117864788, 0.1044957295816319]
  - [0.1823958117864788, -0.1044957295816319]
  - [4.6315310557224673e-10, 0.0]
  arclength: 44.442511351496215
  newton_iterations: 9
- parameter: 11.608958057486785
  frequency_hz: 11.6089580575
  initial_state: [-0.654972391381831, -0.9091732925928337, 71.0184422268593, 27.10556385108508]
  metrics:
    stroke_amplitude_deg: 69.27063870319951
    mean_lift_N: 0.044365856218485225
    mean_lift_gf: 4.524058288863702
    mean_drag_N: 0.026105677705896124
    lift_to_drag: 1.6994715371233182
    lift_coefficient: 1.3015970939123078
    aero_power_W: 0.17962692547439496
    damping_power_W: 0.0025957446643795432
    input_power_W: 0.1822340578192377
    rotation_amplitude_deg: 68.83360464509337
    alpha_midstroke_deg: 24.738289158301097
    flip_phase_deg: -22.265529139640773
    flip_duration: 0.1505
    floquet_multipliers:
    - [0.3512676515490879, 0.046862905516640546]
    - [0.3512676515490879, -0.046862905516640546]
    - [0.06329254931481249, 0.0]
    - [8.132596461995749e-09, 0.0]
    stable: true
    periodicity_residual: 0.003837793337794376
  verification: {status: verified, energy_balance_error: 6.248930962456086e-05}
  stable: true
  collocation_multipliers:
  - [0.7947084851575987, 0.0]
  - [0.22101936525379598, 0.0]
  - [0.06051666526494207, 0.0]
  - [6.0897370296089854e-09, 0.0]
  arclength: 44.49544264993687
  newton_iterations: 4
- parameter: 11.612694613242546
  frequency_hz: 11.6126946132
  initial_state: [-0.6555306879351315, -0.9099999961663731, 70.8215247143235, 30.334560400376443]
  metrics:
    stroke_amplitude_deg: 69.14853461391525
    mean_lift_N: 0.044244854412286067
    mean_lift_gf: 4.511719538505613
    mean_drag_N: 0.026056625358530358
    lift_to_drag: 1.698027039322699
    lift_coefficient: 1.3017973075395577
    aero_power_W: 0.1791015500007411
    damping_power_W: 0.0025949636808622637
    input_power_W: 0.18168333212826798
    rotation_amplitude_deg: 68.83148906975158
    alpha_midstroke_deg: 24.723195121464457
    flip_phase_deg: -22.309720775810515
    flip_duration: 0.151
    floquet_multipliers:
    - [0.3729625356621379, 0.1883246002657653]
    - [0.3729625356621379, -0.1883246002657653]
    - [0.009921291390176806, 0.0]
    - [3.921213981262031e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.255235348763294e-05}
  stable: true
  collocation_multipliers:
  - [0.3729625356621379, 0.1883246002657653]
  - [0.3729625356621379, -0.1883246002657653]
  - [0.009921291390176806, 0.0]
  - [3.921213981262031e-08, 0.0]
  arclength: 44.564253337909726
  newton_iterations: 5
- parameter: 11.62195078478742
  frequency_hz: 11.6219507848
  initial_state: [-0.657325283349119, -0.9123275277133116, 70.46749385014527, 34.90142364458134]
  metrics:
    stroke_amplitude_deg: 68.93486844416937
    mean_lift_N: 0.04407212970845481
    mean_lift_gf: 4.494106520417758
    mean_drag_N: 0.025983829354601598
    lift_to_drag: 1.6961368205972254
    lift_coefficient: 1.302688689541739
    aero_power_W: 0.17807095496649958
    damping_power_W: 0.0025886963014929744
    input_power_W: 0.1806762512464415
    rotation_amplitude_deg: 68.81996297136101
    alpha_midstroke_deg: 24.711957085630754
    flip_phase_deg: -22.282080410134185
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.3035161848528014, 0.10861119053902417]
    - [0.3035161848528014, -0.10861119053902417]
    - [0.015305528362221203, 0.0]
    - [4.550008300634975e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.18769253535887e-05}
  stable: true
  collocation_multipliers:
  - [0.3035161848528014, 0.10861119053902417]
  - [0.3035161848528014, -0.10861119053902417]
  - [0.015305528362221203, 0.0]
  - [4.550008300634975e-08, 0.0]
  arclength: 44.653707232274435
  newton_iterations: 6
- parameter: 11.631060955529348
  frequency_hz: 11.6310609555
  initial_state: [-0.658777936704031, -0.9140705788043653, 70.07540786812301, 39.0131123266673]
  metrics:
    stroke_amplitude_deg: 68.69106697271863
    mean_lift_N: 0.04388575153798345
    mean_lift_gf: 4.4751012362002776
    mean_drag_N: 0.025925009913760934
    lift_to_drag: 1.6927959404439417
    lift_coefficient: 1.304358350989705
    aero_power_W: 0.17698339965554874
    damping_power_W: 0.0025813279864008707
    input_power_W: 0.1795653127671546
    rotation_amplitude_deg: 68.8088951775986
    alpha_midstroke_deg: 24.721380450152683
    flip_phase_deg: -22.20769225323976
    flip_duration: 0.15325
    floquet_multipliers:
    - [0.30136887563397896, 0.1672799878229896]
    - [0.30136887563397896, -0.1672799878229896]
    - [0.11064789841698144, 0.0]
    - [5.759119821501091e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.2585647860770554e-06}
  stable: true
  collocation_multipliers:
  - [0.30136887563397896, 0.1672799878229896]
  - [0.30136887563397896, -0.1672799878229896]
  - [0.11064789841698144, 0.0]
  - [5.759119821501091e-09, 0.0]
  arclength: 44.743161126639144
  newton_iterations: 5
- parameter: 11.643735993588386
  frequency_hz: 11.6437359936
  initial_state: [-0.6610290490078644, -0.9171953955887104, 69.56669086742997, 44.661908086393986]
  metrics:
    stroke_amplitude_deg: 68.38250241870556
    mean_lift_N: 0.04364729773946566
    mean_lift_gf: 4.450785715760801
    mean_drag_N: 0.0258397518359353
    lift_to_drag: 1.6891531318333108
    lift_coefficient: 1.3061566131883315
    aero_power_W: 0.17553610244805068
    damping_power_W: 0.0025717233462807685
    input_power_W: 0.17812254773399416
    rotation_amplitude_deg: 68.79447860655728
    alpha_midstroke_deg: 24.73779498291618
    flip_phase_deg: -22.114569509373148
    flip_duration: 0.155
    floquet_multipliers:
    - [0.3041732703674411, 0.1593218695417598]
    - [0.3041732703674411, -0.1593218695417598]
    - [0.08475937332507243, 0.0]
    - [7.834211966117013e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.265062368578346e-05}
  stable: true
  collocation_multipliers:
  - [0.3041732703674411, 0.1593218695417598]
  - [0.3041732703674411, -0.1593218695417598]
  - [0.08475937332507243, 0.0]
  - [7.834211966117013e-09, 0.0]
  arclength: 44.85945118931327
  newton_iterations: 5
- parameter: 11.660016550463704
  frequency_hz: 11.6600165505
  initial_state: [-0.6635426470189056, -0.9211026544334374, 68.86399331914691, 51.755929564524365]
  metrics:
    stroke_amplitude_deg: 67.94879627579449
    mean_lift_N: 0.04331527692373241
    mean_lift_gf: 4.4169290148758655
    mean_drag_N: 0.025735658297929245
    lift_to_drag: 1.6830840859904355
    lift_coefficient: 1.3091571971394846
    aero_power_W: 0.17357952668463758
    damping_power_W: 0.0025587154748512404
    input_power_W: 0.17613056618373868
    rotation_amplitude_deg: 68.77440417696515
    alpha_midstroke_deg: 24.758108241737713
    flip_phase_deg: -21.956937593615237
    flip_duration: 0.1575
    floquet_multipliers:
    - [0.2830676531435494, 0.1756097348948574]
    - [0.2830676531435494, -0.1756097348948574]
    - [0.30101117922977727, 0.0]
    - [2.441488884667931e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.358116774651209e-05}
  stable: true
  collocation_multipliers:
  - [0.2830676531435494, 0.1756097348948574]
  - [0.2830676531435494, -0.1756097348948574]
  - [0.30101117922977727, 0.0]
  - [2.441488884667931e-09, 0.0]
  arclength: 45.01062827078963
  newton_iterations: 6
- parameter: 11.67804497217062
  frequency_hz: 11.6780449722
  initial_state: [-0.6665983336446838, -0.9270546021497017, 68.14589009402027, 59.7943764191883]
  metrics:
    stroke_amplitude_deg: 67.51445351845858
    mean_lift_N: 0.04297288191934612
    mean_lift_gf: 4.382014441154331
    mean_drag_N: 0.025609645583127744
    lift_to_drag: 1.6779959636636945
    lift_coefficient: 1.3115149666973775
    aero_power_W: 0.17152083969144744
    damping_power_W: 0.0025461182941194298
    input_power_W: 0.17408288562682334
    rotation_amplitude_deg: 68.75192572685778
    alpha_midstroke_deg: 24.710568480030986
    flip_phase_deg: -21.8203515483328
    flip_duration: 0.15975
    floquet_multipliers:
    - [0.2965861175902652, 0.11646766032823136]
    - [0.2965861175902652, -0.11646766032823136]
    - [0.05300898435947059, 0.0]
    - [1.724750600414492e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.149458431321346e-05}
  stable: true
  collocation_multipliers:
  - [0.2965861175902652, 0.11646766032823136]
  - [0.2965861175902652, -0.11646766032823136]
  - [0.05300898435947059, 0.0]
  - [1.724750600414492e-08, 0.0]
  arclength: 45.16180535226599
  newton_iterations: 9
- parameter: 11.687104271742383
  frequency_hz: 11.6871042717
  initial_state: [-0.6679086922228572, -0.9299478624514087, 67.74364451156391, 63.979590851671105]
  metrics:
    stroke_amplitude_deg: 67.26703145147184
    mean_lift_N: 0.0427759866832698
    mean_lift_gf: 4.361936714705816
    mean_drag_N: 0.02554686397801996
    lift_to_drag: 1.6744124335602777
    lift_coefficient: 1.3130892466422313
    aero_power_W: 0.170406166807048
    damping_power_W: 0.0025399669755887806
    input_power_W: 0.1729392019543195
    rotation_amplitude_deg: 68.7430616779828
    alpha_midstroke_deg: 24.73868152118227
    flip_phase_deg: -21.734452650665286
    flip_duration: 0.16100000000000003
    floquet_multipliers:
    - [0.3058028163112106, 0.1480574621094205]
    - [0.3058028163112106, -0.1480574621094205]
    - [0.08956928535807919, 0.0]
    - [9.726941933095183e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.00824581064159e-05}
  stable: true
  collocation_multipliers:
  - [0.3058028163112106, 0.1480574621094205]
  - [0.3058028163112106, -0.1480574621094205]
  - [0.08956928535807919, 0.0]
  - [9.726941933095183e-09, 0.0]
  arclength: 45.25251160115181
  newton_iterations: 5
- parameter: 11.69929105374488
  frequency_hz: 11.6992910537
  initial_state: [-0.6699052190740507, -0.9349039564225331, 67.24739661717956, 69.80755015734637]
  metrics:
    stroke_amplitude_deg: 66.9682281685255
    mean_lift_N: 0.04253061791312205
    mean_lift_gf: 4.3369160633980055
    mean_drag_N: 0.025454414053148963
    lift_to_drag: 1.6708543290102014
    lift_coefficient: 1.3144908141172988
    aero_power_W: 0.16898612665986143
    damping_power_W: 0.002532791512751599
    input_power_W: 0.17151962468183887
    rotation_amplitude_deg: 68.72890214320778
    alpha_midstroke_deg: 24.771746039150855
    flip_phase_deg: -21.65205769177663
    flip_duration: 0.162
    floquet_multipliers:
    - [0.2997372852415213, 0.164279764591726]
    - [0.2997372852415213, -0.164279764591726]
    - [0.258813560015222, 0.0]
    - [3.5997100969964884e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.119115973780748e-06}
  stable: true
  collocation_multipliers:
  - [0.2997372852415213, 0.164279764591726]
  - [0.2997372852415213, -0.164279764591726]
  - [0.258813560015222, 0.0]
  - [3.5997100969964884e-09, 0.0]
  arclength: 45.37042972470337
  newton_iterations: 6
- parameter: 11.711777368212578
  frequency_hz: 11.7117773682
  initial_state: [-0.6718541409262563, -0.9405153402099597, 66.7218555336817, 76.08228180684593]
  metrics:
    stroke_amplitude_deg: 66.64998608013452
    mean_lift_N: 0.04226321624684712
    mean_lift_gf: 4.309648681950219
    mean_drag_N: 0.025354967753968102
    lift_to_drag: 1.66686136842879
    lift_coefficient: 1.3159196516539886
    aero_power_W: 0.16748841351335012
    damping_power_W: 0.0025262270180404552
    input_power_W: 0.17001051441583742
    rotation_amplitude_deg: 68.71379144201462
    alpha_midstroke_deg: 24.766470898695683
    flip_phase_deg: -21.570789247872085
    flip_duration: 0.16325000000000003
    floquet_multipliers:
    - [0.32133143727471314, 0.13678296341578972]
    - [0.32133143727471314, -0.13678296341578972]
    - [0.08296498149689124, 0.0]
    - [1.1450039904318023e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.4269766886632076e-05}
  stable: true
  collocation_multipliers:
  - [0.32133143727471314, 0.13678296341578972]
  - [0.32133143727471314, -0.13678296341578972]
  - [0.08296498149689124, 0.0]
  - [1.1450039904318023e-08, 0.0]
  arclength: 45.48834784825493
  newton_iterations: 8
- parameter: 11.717927514312596
  frequency_hz: 11.7179275143
  initial_state: [-0.6727161824492083, -0.9434290095449875, 66.43504377099374, 79.50039335589095]
  metrics:
    stroke_amplitude_deg: 66.474573099793
    mean_lift_N: 0.042111816049506035
    mean_lift_gf: 4.294210158362543
    mean_drag_N: 0.025302500538041874
    lift_to_drag: 1.664334162791209
    lift_coefficient: 1.3167514746036504
    aero_power_W: 0.16669102202182023
    damping_power_W: 0.002523652581705572
    input_power_W: 0.16918753985610574
    rotation_amplitude_deg: 68.70849062662596
    alpha_midstroke_deg: 24.802267581147724
    flip_phase_deg: -21.529309130660113
    flip_duration: 0.1635
    floquet_multipliers:
    - [0.3290533981998138, 0.10666792040310952]
    - [0.3290533981998138, -0.10666792040310952]
    - [0.02841676583712861, 0.0]
    - [3.537532343359969e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00016038265845785566}
  stable: true
  collocation_multipliers:
  - [0.3290533981998138, 0.10666792040310952]
  - [0.3290533981998138, -0.10666792040310952]
  - [0.02841676583712861, 0.0]
  - [3.537532343359969e-08, 0.0]
  arclength: 45.55909872238587
  newton_iterations: 5
- parameter: 11.727065464279498
  frequency_hz: 11.7270654643
  initial_state: [-0.6743761609121506, -0.9489139058866013, 66.10393427388568, 84.29829945179208]
  metrics:
    stroke_amplitude_deg: 66.27946244414821
    mean_lift_N: 0.04193829546789213
    mean_lift_gf: 4.276515983326838
    mean_drag_N: 0.025221760229266088
    lift_to_drag: 1.662782259710367
    lift_coefficient: 1.3170027818939272
    aero_power_W: 0.16568881104026084
    damping_power_W: 0.0025199516447884226
    input_power_W: 0.1682188063382904
    rotation_amplitude_deg: 68.69820823246003
    alpha_midstroke_deg: 24.79283483434587
    flip_phase_deg: -21.508510860578184
    flip_duration: 0.16375
    floquet_multipliers:
    - [0.3334447716892699, 0.09006778824683671]
    - [0.3334447716892699, -0.09006778824683671]
    - [0.019666486895958072, 0.0]
    - [5.437719242532967e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.9705888180730764e-05}
  stable: true
  collocation_multipliers:
  - [0.3334447716892699, 0.09006778824683671]
  - [0.3334447716892699, -0.09006778824683671]
  - [0.019666486895958072, 0.0]
  - [5.437719242532967e-08, 0.0]
  arclength: 45.65107485875609
  newton_iterations: 5
- parameter: 11.737202503152227
  frequency_hz: 11.7372025032
  initial_state: [-0.6760639271293821, -0.9555348262025648, 65.67661438288204, 90.58250822625867]
  metrics:
    stroke_amplitude_deg: 66.02473209868862
    mean_lift_N: 0.041701363734375704
    mean_lift_gf: 4.252355670323271
    mean_drag_N: 0.02512209664504636
    lift_to_drag: 1.659947588116555
    lift_coefficient: 1.3174081271453026
    aero_power_W: 0.1644469323563509
    damping_power_W: 0.002517551863021247
    input_power_W: 0.16697351013618528
    rotation_amplitude_deg: 68.68844622426215
    alpha_midstroke_deg: 24.736876237769987
    flip_phase_deg: -21.492392061266305
    flip_duration: 0.164
    floquet_multipliers:
    - [0.48162465020103, 0.0]
    - [0.30668188086158393, 0.0]
    - [0.009635945506727235, 0.0]
    - [9.46348800944465e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.405598053102572e-05}
  stable: true
  collocation_multipliers:
  - [0.48162465020103, 0.0]
  - [0.30668188086158393, 0.0]
  - [0.009635945506727235, 0.0]
  - [9.46348800944465e-08, 0.0]
  arclength: 45.77064383603737
  newton_iterations: 5
- parameter: 11.749831305814487
  frequency_hz: 11.7498313058
  initial_state: [-0.6783046969754639, -0.9659254989990479, 65.15382842506858, 99.56551842050513]
  metrics:
    stroke_amplitude_deg: 65.71410903560005
    mean_lift_N: 0.04139109155540958
    mean_lift_gf: 4.220716713190496
    mean_drag_N: 0.024979170431206305
    lift_to_drag: 1.6570242662542536
    lift_coefficient: 1.3171612328686217
    aero_power_W: 0.16288844197382704
    damping_power_W: 0.0025172870457886944
    input_power_W: 0.16542113232384126
    rotation_amplitude_deg: 68.68020263591866
    alpha_midstroke_deg: 24.75505613152061
    flip_phase_deg: -21.527146784499482
    flip_duration: 0.163
    floquet_multipliers:
    - [0.49131495886324417, 0.0]
    - [0.22536697688609914, 0.0]
    - [0.005632548421877831, 0.0]
    - [2.3607189014054357e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.311569815256138e-05}
  stable: true
  collocation_multipliers:
  - [0.49131495886324417, 0.0]
  - [0.22536697688609914, 0.0]
  - [0.005632548421877831, 0.0]
  - [2.3607189014054357e-07, 0.0]
  arclength: 45.92608350650304
  newton_iterations: 6
- parameter: 11.758832844764319
  frequency_hz: 11.7588328448
  initial_state: [-0.6801045504224269, -0.9768410862883339, 64.76371537671861, 108.55628800448865]
  metrics:
    stroke_amplitude_deg: 65.48196874406565
    mean_lift_N: 0.04111922384192557
    mean_lift_gf: 4.192993921668007
    mean_drag_N: 0.02484119675649694
    lift_to_drag: 1.6552835294125388
    lift_coefficient: 1.3157869950480237
    aero_power_W: 0.1616845875378284
    damping_power_W: 0.0025220662075763176
    input_power_W: 0.16421957288696912
    rotation_amplitude_deg: 68.67706389434325
    alpha_midstroke_deg: 24.806857920991654
    flip_phase_deg: -21.65128390462972
    flip_duration: 0.16175
    floquet_multipliers:
    - [0.625430503321314, 0.0]
    - [0.1122719083786963, 0.07127218735403987]
    - [0.1122719083786963, -0.07127218735403987]
    - [1.4111982405099196e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.866992549834791e-05}
  stable: true
  collocation_multipliers:
  - [0.625430503321314, 0.0]
  - [0.1122719083786963, 0.07127218735403987]
  - [0.1122719083786963, -0.07127218735403987]
  - [1.4111982405099196e-08, 0.0]
  arclength: 46.08152317696871
  newton_iterations: 6
- parameter: 11.764503438080537
  frequency_hz: 11.7645034381
  initial_state: [-0.6816806322090958, -0.989368881868575, 64.5206732931017, 118.26925964817313]
  metrics:
    stroke_amplitude_deg: 65.33832525444446
    mean_lift_N: 0.040886967258115026
    mean_lift_gf: 4.16931034125976
    mean_drag_N: 0.02469876715486084
    lift_to_drag: 1.6554254308222938
    lift_coefficient: 1.3128474673310715
    aero_power_W: 0.16084996207517505
    damping_power_W: 0.002532512572753016
    input_power_W: 0.16339705964700613
    rotation_amplitude_deg: 68.68532006405357
    alpha_midstroke_deg: 24.803473502976495
    flip_phase_deg: -21.899285150702475
    flip_duration: 0.1595
    floquet_multipliers:
    - [0.6005964210291048, 0.0]
    - [0.08346569206694479, 0.11745310672186197]
    - [0.08346569206694479, -0.11745310672186197]
    - [1.2699696501726753e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.926108651877497e-05}
  stable: true
  collocation_multipliers:
  - [0.6005964210291048, 0.0]
  - [0.08346569206694479, 0.11745310672186197]
  - [0.08346569206694479, -0.11745310672186197]
  - [1.2699696501726753e-08, 0.0]
  arclength: 46.23696284743438
  newton_iterations: 6
- parameter: 11.760786401935292
  frequency_hz: 11.7607864019
  initial_state: [-0.6821195096141297, -1.0032260972676363, 64.6162354745276, 129.22929787899605]
  metrics:
    stroke_amplitude_deg: 65.3861999056897
    mean_lift_N: 0.04073450688256253
    mean_lift_gf: 4.153763709581002
    mean_drag_N: 0.024557287383077265
    lift_to_drag: 1.6587543341873006
    lift_coefficient: 1.3068631545921547
    aero_power_W: 0.16092890742759466
    damping_power_W: 0.002556232191418364
    input_power_W: 0.16346190724357132
    rotation_amplitude_deg: 68.7123116591909
    alpha_midstroke_deg: 24.79909079510997
    flip_phase_deg: -22.428127156983212
    flip_duration: 0.15600000000000003
    floquet_multipliers:
    - [1.8359271843979093, 0.0]
    - [0.2092459942384252, 0.19306680057084474]
    - [0.2092459942384252, -0.19306680057084474]
    - [1.1931765076995034e-09, 0.0]
    stable: false
    periodicity_residual: 0.02973666517565352
  verification: {status: verified, energy_balance_error: -0.0001421271526404659}
  stable: false
  collocation_multipliers:
  - [1.5682679303405744, 0.0]
  - [0.19117325502922858, 0.20050598139774742]
  - [0.19117325502922858, -0.20050598139774742]
  - [1.4473385230496415e-09, 0.0]
  arclength: 46.392402517900045
  newton_iterations: 7
- parameter: 11.759880366903571
  frequency_hz: 11.7598803669
  initial_state: [-0.6823621936811157, -1.0123159493256242, 64.66956397323025, 135.76163111977303]
  metrics:
    stroke_amplitude_deg: 65.40333300082942
    mean_lift_N: 0.0406493790235882
    mean_lift_gf: 4.1450830837837795
    mean_drag_N: 0.024472928636460164
    lift_to_drag: 1.660993648427843
    lift_coefficient: 1.3036497257170219
    aero_power_W: 0.16093659095490012
    damping_power_W: 0.0025668162313093818
    input_power_W: 0.16348213237574397
    rotation_amplitude_deg: 68.72303271852074
    alpha_midstroke_deg: 24.861080463764008
    flip_phase_deg: -22.731534950664813
    flip_duration: 0.15475
    floquet_multipliers:
    - [1.4201162741153468, 0.0]
    - [0.20839653331910699, 0.07099416085752007]
    - [0.20839653331910699, -0.07099416085752007]
    - [2.7140066945285274e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013013538639586572}
  stable: false
  collocation_multipliers:
  - [1.4201162741153468, 0.0]
  - [0.20839653331910699, 0.07099416085752007]
  - [0.20839653331910699, -0.07099416085752007]
  - [2.7140066945285274e-09, 0.0]
  arclength: 46.48566632017945
  newton_iterations: 5
- parameter: 11.769395334438999
  frequency_hz: 11.7693953344
  initial_state: [-0.6830812422909851, -1.0234782097670794, 64.32550989691387, 142.9901034104039]
  metrics:
    stroke_amplitude_deg: 65.1583393934428
    mean_lift_N: 0.04042471480962184
    mean_lift_gf: 4.1221737096380355
    mean_drag_N: 0.024371017290037357
    lift_to_drag: 1.658720862101521
    lift_coefficient: 1.3041009725593626
    aero_power_W: 0.15984563422556908
    damping_power_W: 0.002562145120081166
    input_power_W: 0.16239579762647963
    rotation_amplitude_deg: 68.71599834603035
    alpha_midstroke_deg: 24.80528547770829
    flip_phase_deg: -22.795629001021393
    flip_duration: 0.1555
    floquet_multipliers:
    - [0.30000493515316595, 0.19594790091412545]
    - [0.30000493515316595, -0.19594790091412545]
    - [0.0169572347571849, 0.0]
    - [9.228819991717487e-08, 0.0]
    stable: true
    periodicity_residual: 0.0015884725195109634
  verification: {status: verified, energy_balance_error: -7.378096813918631e-05}
  stable: true
  collocation_multipliers:
  - [0.30229876757263086, 0.16343080522089698]
  - [0.30229876757263086, -0.16343080522089698]
  - [0.009474850570077298, 0.0]
  - [1.8426068157826714e-07, 0.0]
  arclength: 46.60690926314267
  newton_iterations: 5
- parameter: 11.788601215462974
  frequency_hz: 11.7886012155
  initial_state: [-0.684383970885663, -1.0375043005743372, 63.627662973701405, 151.03781179534127]
  metrics:
    stroke_amplitude_deg: 64.68390514236468
    mean_lift_N: 0.04007046399171228
    mean_lift_gf: 4.086050179389729
    mean_drag_N: 0.024246243514535262
    lift_to_drag: 1.6526462735429772
    lift_coefficient: 1.307434455836148
    aero_power_W: 0.1577621454564982
    damping_power_W: 0.0025453980676536474
    input_power_W: 0.16031325258792173
    rotation_amplitude_deg: 68.69027717633202
    alpha_midstroke_deg: 24.881781124834415
    flip_phase_deg: -22.65535527450927
    flip_duration: 0.1585
    floquet_multipliers:
    - [0.3121753799968272, 0.13830844609593304]
    - [0.3121753799968272, -0.13830844609593304]
    - [0.019213277124230158, 0.0]
    - [1.0179244810424809e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.5611926510923906e-05}
  stable: true
  collocation_multipliers:
  - [0.3121753799968272, 0.13830844609593304]
  - [0.3121753799968272, -0.13830844609593304]
  - [0.019213277124230158, 0.0]
  - [1.0179244810424809e-07, 0.0]
  arclength: 46.76452508899486
  newton_iterations: 5
- parameter: 11.815987048960974
  frequency_hz: 11.815987049
  initial_state: [-0.6857470736063822, -1.056291217403698, 62.58291073367645, 161.42317206080082]
  metrics:
    stroke_amplitude_deg: 63.97469249660404
    mean_lift_N: 0.03954794659411823
    mean_lift_gf: 4.032768233200759
    mean_drag_N: 0.024080623848265644
    lift_to_drag: 1.6423140381791472
    lift_coefficient: 1.313046430641864
    aero_power_W: 0.15471701123615667
    damping_power_W: 0.0025209776375954805
    input_power_W: 0.15722782088265677
    rotation_amplitude_deg: 68.65752124932446
    alpha_midstroke_deg: 24.844521755209307
    flip_phase_deg: -22.38116875536168
    flip_duration: 0.163
    floquet_multipliers:
    - [0.26811626797549837, 0.2356157497455088]
    - [0.26811626797549837, -0.2356157497455088]
    - [0.18669993076675148, 0.0]
    - [1.08818733328402e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.467043197757585e-05}
  stable: true
  collocation_multipliers:
  - [0.26811626797549837, 0.2356157497455088]
  - [0.26811626797549837, -0.2356157497455088]
  - [0.18669993076675148, 0.0]
  - [1.08818733328402e-08, 0.0]
  arclength: 46.9694256626027
  newton_iterations: 5
- parameter: 11.833189579430066
  frequency_hz: 11.8331895794
  initial_state: [-0.6866219572281902, -1.0688920710605814, 61.93829146384933, 167.9273143711309]
  metrics:
    stroke_amplitude_deg: 63.53878703922154
    mean_lift_N: 0.03922021948198767
    mean_lift_gf: 3.9993493682335632
    mean_drag_N: 0.023971558404021882
    lift_to_drag: 1.6361147164886622
    lift_coefficient: 1.316258250338231
    aero_power_W: 0.15282007241170503
    damping_power_W: 0.0025067768090977953
    input_power_W: 0.15531407070387593
    rotation_amplitude_deg: 68.63426183388633
    alpha_midstroke_deg: 24.867785021074152
    flip_phase_deg: -22.21278766383445
    flip_duration: 0.16599999999999998
    floquet_multipliers:
    - [0.278380309536284, 0.2170560563498803]
    - [0.278380309536284, -0.2170560563498803]
    - [0.12258707775087922, 0.0]
    - [1.8708403121180296e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.227533325852477e-05}
  stable: true
  collocation_multipliers:
  - [0.278380309536284, 0.2170560563498803]
  - [0.278380309536284, -0.2170560563498803]
  - [0.12258707775087922, 0.0]
  - [1.8708403121180296e-08, 0.0]
  arclength: 47.1026110354478
  newton_iterations: 5
- parameter: 11.855490609149642
  frequency_hz: 11.8554906091
  initial_state: [-0.6879642395324667, -1.0872533678657539, 61.134316176045544, 176.83965250778292]
  metrics:
    stroke_amplitude_deg: 62.99803680068586
    mean_lift_N: 0.03879893340789807
    mean_lift_gf: 3.956390144228464
    mean_drag_N: 0.023817592117461758
    lift_to_drag: 1.6290031845600719
    lift_coefficient: 1.3195907565590426
    aero_power_W: 0.15039906000951758
    damping_power_W: 0.0024905414117973902
    input_power_W: 0.15289587157988424
    rotation_amplitude_deg: 68.60608067393098
    alpha_midstroke_deg: 24.901883763338308
    flip_phase_deg: -22.027375413083234
    flip_duration: 0.16875
    floquet_multipliers:
    - [0.2985569361423389, 0.15000707498452548]
    - [0.2985569361423389, -0.15000707498452548]
    - [0.024547599701271818, 0.0]
    - [1.1456755176307322e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.1009338607236495e-05}
  stable: true
  collocation_multipliers:
  - [0.2985569361423389, 0.15000707498452548]
  - [0.2985569361423389, -0.15000707498452548]
  - [0.024547599701271818, 0.0]
  - [1.1456755176307322e-07, 0.0]
  arclength: 47.27575202014643
  newton_iterations: 7
- parameter: 11.867438802078228
  frequency_hz: 11.8674388021
  initial_state: [-0.688444564193268, -1.0975624709191791, 60.67728224057265, 181.86661381139513]
  metrics:
    stroke_amplitude_deg: 62.68616633649607
    mean_lift_N: 0.038551238928653246
    mean_lift_gf: 3.931132336593357
    mean_drag_N: 0.02373150752719226
    lift_to_drag: 1.624474925770312
    lift_coefficient: 1.3215800911662177
    aero_power_W: 0.1490395418244371
    damping_power_W: 0.0024824415209288627
    input_power_W: 0.15151777355903867
    rotation_amplitude_deg: 68.58974041009532
    alpha_midstroke_deg: 24.872673285350068
    flip_phase_deg: -21.921074103530383
    flip_duration: 0.17025
    floquet_multipliers:
    - [0.29451965012817827, 0.1623784218341992]
    - [0.29451965012817827, -0.1623784218341992]
    - [0.015418139544879786, 0.0]
    - [1.896167773007587e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.7784108942512594e-05}
  stable: true
  collocation_multipliers:
  - [0.29451965012817827, 0.1623784218341992]
  - [0.29451965012817827, -0.1623784218341992]
  - [0.015418139544879786, 0.0]
  - [1.896167773007587e-07, 0.0]
  arclength: 47.379636610965605
  newton_iterations: 5
- parameter: 11.882680779708732
  frequency_hz: 11.8826807797
  initial_state: [-0.6892762997870904, -1.1124626611619912, 60.12351175826141, 188.78063581214872]
  metrics:
    stroke_amplitude_deg: 62.30915370841881
    mean_lift_N: 0.0382400392322321
    mean_lift_gf: 3.899398799001912
    mean_drag_N: 0.023612785448246965
    lift_to_drag: 1.6194632910227487
    lift_coefficient: 1.3234219531989873
    aero_power_W: 0.14734541050227046
    damping_power_W: 0.0024739700547156264
    input_power_W: 0.14981550402278226
    rotation_amplitude_deg: 68.57194218871855
    alpha_midstroke_deg: 24.8836670852543
    flip_phase_deg: -21.818607975003303
    flip_duration: 0.17125
    floquet_multipliers:
    - [0.2916077879245875, 0.1557116934480306]
    - [0.2916077879245875, -0.1557116934480306]
    - [0.01810398842449302, 0.0]
    - [1.8404240061808626e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.587538739134779e-05}
  stable: true
  collocation_multipliers:
  - [0.2916077879245875, 0.1557116934480306]
  - [0.2916077879245875, -0.1557116934480306]
  - [0.01810398842449302, 0.0]
  - [1.8404240061808626e-07, 0.0]
  arclength: 47.51468657903054
  newton_iterations: 5
- parameter: 11.901324174903573
  frequency_hz: 11.9013241749
  initial_state: [-0.6903977322712739, -1.1338817258939795, 59.46004430281626, 198.39750786850837]
  metrics:
    stroke_amplitude_deg: 61.85215834642561
    mean_lift_N: 0.03784189938616628
    mean_lift_gf: 3.8587998333953264
    mean_drag_N: 0.02345036999413882
    lift_to_drag: 1.6137015917285944
    lift_coefficient: 1.324906436484484
    aero_power_W: 0.14524931092262947
    damping_power_W: 0.0024663883120711154
    input_power_W: 0.14771736125229884
    rotation_amplitude_deg: 68.55390078787507
    alpha_midstroke_deg: 24.909040249901306
    flip_phase_deg: -21.7394530718243
    flip_duration: 0.17200000000000001
    floquet_multipliers:
    - [0.3192012472585837, 0.16937476275131702]
    - [0.3192012472585837, -0.16937476275131702]
    - [0.011836545558712556, 0.0]
    - [2.4856891368739353e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1251335551685448e-05}
  stable: true
  collocation_multipliers:
  - [0.3192012472585837, 0.16937476275131702]
  - [0.3192012472585837, -0.16937476275131702]
  - [0.011836545558712556, 0.0]
  - [2.4856891368739353e-07, 0.0]
  arclength: 47.690251537514946
  newton_iterations: 6
- parameter: 11.909783780714879
  frequency_hz: 11.9097837807
  initial_state: [-0.6910213112080377, -1.1451011175203778, 59.21900132259309, 199.6467229810481]
  metrics:
    stroke_amplitude_deg: 61.65341327452359
    mean_lift_N: 0.03765936555144975
    mean_lift_gf: 3.8401865623275784
    mean_drag_N: 0.023367995274120187
    lift_to_drag: 1.6115787901222791
    lift_coefficient: 1.3251454995929022
    aero_power_W: 0.14430465999950506
    damping_power_W: 0.0024642060835701873
    input_power_W: 0.14678250441972437
    rotation_amplitude_deg: 68.54419246302245
    alpha_midstroke_deg: 24.93719796700293
    flip_phase_deg: -21.72968804835896
    flip_duration: 0.17175
    floquet_multipliers:
    - [0.32084130658761645, 0.14618188707809499]
    - [0.32084130658761645, -0.14618188707809499]
    - [0.004319272388041019, 0.0]
    - [7.975751456179541e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.291527422181426e-05}
  stable: true
  collocation_multipliers:
  - [0.32084130658761645, 0.14618188707809499]
  - [0.32084130658761645, -0.14618188707809499]
  - [0.004319272388041019, 0.0]
  - [7.975751456179541e-07, 0.0]
  arclength: 47.778034016757154
  newton_iterations: 5
- parameter: 11.919467585181378
  frequency_hz: 11.9194675852
  initial_state: [-0.6917488336390878, -1.1597135224721227, 59.08775710339675, 188.85135093986975]
  metrics:
    stroke_amplitude_deg: 61.41503872030133
    mean_lift_N: 0.037425714916684144
    mean_lift_gf: 3.8163608282832713
    mean_drag_N: 0.02326077999882568
    lift_to_drag: 1.6089621637182234
    lift_coefficient: 1.3250110571416085
    aero_power_W: 0.14316825804821304
    damping_power_W: 0.0024635996149641928
    input_power_W: 0.14564938021755847
    rotation_amplitude_deg: 68.5383853636397
    alpha_midstroke_deg: 24.910344722205323
    flip_phase_deg: -21.751272146130876
    flip_duration: 0.17125
    floquet_multipliers:
    - [0.3374630229936438, 0.08491447405873034]
    - [0.3374630229936438, -0.08491447405873034]
    - [0.0007721831709450915, 0.0]
    - [4.871928498909966e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001203064122556677}
  stable: true
  collocation_multipliers:
  - [0.3374630229936438, 0.08491447405873034]
  - [0.3374630229936438, -0.08491447405873034]
  - [0.0007721831709450915, 0.0]
  - [4.871928498909966e-06, 0.0]
  arclength: 47.89215123977202
  newton_iterations: 5
- parameter: 11.923960524657868
  frequency_hz: 11.9239605247
  initial_state: [-0.6920056936970113, -1.168170993695082, 59.1070133761456, 175.1925812665272]
  metrics:
    stroke_amplitude_deg: 61.28022742802323
    mean_lift_N: 0.037280335309968764
    mean_lift_gf: 3.8015362340828687
    mean_drag_N: 0.02319618138565101
    lift_to_drag: 1.607175538514719
    lift_coefficient: 1.3246787970601177
    aero_power_W: 0.14255309195954183
    damping_power_W: 0.0024656935831578967
    input_power_W: 0.14501312251951348
    rotation_amplitude_deg: 68.53612546083981
    alpha_midstroke_deg: 24.887645088456026
    flip_phase_deg: -21.792884988358853
    flip_duration: 0.17025
    floquet_multipliers:
    - [0.4934888796122514, 0.0]
    - [0.24338885726121456, 0.0]
    - [0.01820386597079425, 0.0]
    - [2.1887779628061194e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.905179812592699e-05}
  stable: true
  collocation_multipliers:
  - [0.4934888796122514, 0.0]
  - [0.24338885726121456, 0.0]
  - [0.01820386597079425, 0.0]
  - [2.1887779628061194e-07, 0.0]
  arclength: 47.96632743473168
  newton_iterations: 5
- parameter: 11.929860345800202
  frequency_hz: 11.9298603458
  initial_state: [-0.692680314480245, -1.179005440742923, 59.26891841959637, 146.47888020341307]
  metrics:
    stroke_amplitude_deg: 61.134237550501624
    mean_lift_N: 0.03710794874932529
    mean_lift_gf: 3.7839576970041033
    mean_drag_N: 0.02310457599495996
    lift_to_drag: 1.6060865500158943
    lift_coefficient: 1.3235483149558172
    aero_power_W: 0.1418121987570744
    damping_power_W: 0.002469086262557576
    input_power_W: 0.1442793004908387
    rotation_amplitude_deg: 68.5332809517465
    alpha_midstroke_deg: 24.92570375607938
    flip_phase_deg: -21.88547963363322
    flip_duration: 0.169
    floquet_multipliers:
    - [0.7113327560027287, 0.0]
    - [0.10998429175521765, 0.011060940675009559]
    - [0.10998429175521765, -0.011060940675009559]
    - [5.775384777917317e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.375477138110619e-05}
  stable: true
  collocation_multipliers:
  - [0.7113327560027287, 0.0]
  - [0.10998429175521765, 0.011060940675009559]
  - [0.10998429175521765, -0.011060940675009559]
  - [5.775384777917317e-08, 0.0]
  arclength: 48.06275648817925
  newton_iterations: 6
- parameter: 11.934566749552392
  frequency_hz: 11.9345667496
  initial_state: [-0.6934424273343127, -1.1879558991100665, 59.56469672919957, 106.77212570564951]
  metrics:
    stroke_amplitude_deg: 61.02062229034415
    mean_lift_N: 0.03695025713489525
    mean_lift_gf: 3.7678776274156056
    mean_drag_N: 0.023012152801795048
    lift_to_drag: 1.6056845030167264
    lift_coefficient: 1.3217930254874262
    aero_power_W: 0.14119422083612163
    damping_power_W: 0.0024743479235891123
    input_power_W: 0.14367300985184564
    rotation_amplitude_deg: 68.53689930105966
    alpha_midstroke_deg: 24.94089708522058
    flip_phase_deg: -22.022369347568898
    flip_duration: 0.1675
    floquet_multipliers:
    - [0.540238921194589, 0.0]
    - [0.10001704708788356, 0.12617747134003135]
    - [0.10001704708788356, -0.12617747134003135]
    - [3.690027309457237e-08, 0.0]
    stable: true
    periodicity_residual: 0.007709278378545661
  verification: {status: verified, energy_balance_error: 3.091110946643178e-05}
  stable: true
  collocation_multipliers:
  - [1.0689366125895063, 0.0]
  - [0.10868193936281179, 0.11952982694347189]
  - [0.10868193936281179, -0.11952982694347189]
  - [1.896604548949513e-08, 0.0]
  arclength: 48.15918554162681
  newton_iterations: 6
- parameter: 11.937201139368396
  frequency_hz: 11.9372011394
  initial_state: [-0.6942257803072166, -1.1940696957292216, 60.00040522136271, 57.40776323736876]
  metrics:
    stroke_amplitude_deg: 60.952520143254816
    mean_lift_N: 0.03681299053956082
    mean_lift_gf: 3.753880330139326
    mean_drag_N: 0.022920046801726098
    lift_to_drag: 1.6061481400111475
    lift_coefficient: 1.3192445649602724
    aero_power_W: 0.1407690119087796
    damping_power_W: 0.002482617028040367
    input_power_W: 0.14325855687634287
    rotation_amplitude_deg: 68.54153418676901
    alpha_midstroke_deg: 24.933570105811885
    flip_phase_deg: -22.223595396272223
    flip_duration: 0.16599999999999998
    floquet_multipliers:
    - [2.212569277930644, 0.0]
    - [0.1293857599541715, 0.1713953614764899]
    - [0.1293857599541715, -0.1713953614764899]
    - [5.379121574050667e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.835969085515188e-05}
  stable: false
  collocation_multipliers:
  - [2.212569277930644, 0.0]
  - [0.1293857599541715, 0.1713953614764899]
  - [0.1293857599541715, -0.1713953614764899]
  - [5.379121574050667e-09, 0.0]
  arclength: 48.25561459507438
  newton_iterations: 7
- parameter: 11.93744838957651
  frequency_hz: 11.9374483896
  initial_state: [-0.6946780186189633, -1.1960064141700553, 60.32856298881669, 24.454617819557225]
  metrics:
    stroke_amplitude_deg: 60.939184314529435
    mean_lift_N: 0.03674348847076614
    mean_lift_gf: 3.7467930915007814
    mean_drag_N: 0.022866277082414396
    lift_to_drag: 1.6068854732379758
    lift_coefficient: 1.317275668498653
    aero_power_W: 0.14063779860478196
    damping_power_W: 0.002489321178239843
    input_power_W: 0.14312995151771665
    rotation_amplitude_deg: 68.54661430394145
    alpha_midstroke_deg: 24.946274362012044
    flip_phase_deg: -22.381768465871392
    flip_duration: 0.16475
    floquet_multipliers:
    - [6.213264722459072, 0.0]
    - [0.13802254899324823, 0.17295452991676366]
    - [0.13802254899324823, -0.17295452991676366]
    - [1.8769946964143536e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9784361447952662e-05}
  stable: false
  collocation_multipliers:
  - [6.213264722459072, 0.0]
  - [0.13802254899324823, 0.17295452991676366]
  - [0.13802254899324823, -0.17295452991676366]
  - [1.8769946964143536e-09, 0.0]
  arclength: 48.313472027142915
  newton_iterations: 5
- parameter: 11.937200688778935
  frequency_hz: 11.9372006888
  initial_state: [-0.6950183135650113, -1.196479255523053, 60.575499967308296, 1.1854480025875407]
  metrics:
    stroke_amplitude_deg: 60.943387178143084
    mean_lift_N: 0.036704613854886214
    mean_lift_gf: 3.7428289838921764
    mean_drag_N: 0.022829798548929248
    lift_to_drag: 1.6077502294301986
    lift_coefficient: 1.315755104500924
    aero_power_W: 0.1405983765198304
    damping_power_W: 0.0024942839079461496
    input_power_W: 0.14309813211710198
    rotation_amplitude_deg: 68.55321243235403
    alpha_midstroke_deg: 24.968825576243468
    flip_phase_deg: -22.503552726134817
    flip_duration: 0.16375
    floquet_multipliers:
    - [7.14846458148811, 0.0]
    - [0.14959067628695627, 0.18406384690201996]
    - [0.14959067628695627, -0.18406384690201996]
    - [1.4094248608639316e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.8237321790884195e-05}
  stable: false
  collocation_multipliers:
  - [7.14846458148811, 0.0]
  - [0.14959067628695627, 0.18406384690201996]
  - [0.14959067628695627, -0.18406384690201996]
  - [1.4094248608639316e-09, 0.0]
  arclength: 48.351079357987466
  newton_iterations: 5
- parameter: 11.936847441762678
  frequency_hz: 11.9368474418
  initial_state: [-0.6954998576422601, -1.1960173913302792, 60.90659160603362, -29.713712711078273]
  metrics:
    stroke_amplitude_deg: 60.9540315852846
    mean_lift_N: 0.03665759337627191
    mean_lift_gf: 3.738034229453678
    mean_drag_N: 0.02278287261875323
    lift_to_drag: 1.6089978638645421
    lift_coefficient: 1.3136883916641562
    aero_power_W: 0.14056725457597474
    damping_power_W: 0.0025006671577390387
    input_power_W: 0.1430783643334582
    rotation_amplitude_deg: 68.55940576969377
    alpha_midstroke_deg: 24.937473880281313
    flip_phase_deg: -22.667123273703588
    flip_duration: 0.16275000000000003
    floquet_multipliers:
    - [15.042769570969842, 0.0]
    - [0.15160053442274662, 0.18197766034925814]
    - [0.15160053442274662, -0.18197766034925814]
    - [6.87703643438262e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.298517699064742e-05}
  stable: false
  collocation_multipliers:
  - [15.042769570969842, 0.0]
  - [0.15160053442274662, 0.18197766034925814]
  - [0.15160053442274662, -0.18197766034925814]
  - [6.87703643438262e-10, 0.0]
  arclength: 48.39996888808538
  newton_iterations: 6
- parameter: 11.933262711459104
  frequency_hz: 11.9332627115
  initial_state: [-0.6957541018281966, -1.1943727931694819, 61.345410234987185, -61.05560151738161]
  metrics:
    stroke_amplitude_deg: 61.017421178651745
    mean_lift_N: 0.03663175509102397
    mean_lift_gf: 3.73539945761539
    mean_drag_N: 0.0227403710754532
    lift_to_drag: 1.6108688362858616
    lift_coefficient: 1.3108234346516972
    aero_power_W: 0.14080476702920358
    damping_power_W: 0.0025112340938719642
    input_power_W: 0.14330582735738334
    rotation_amplitude_deg: 68.57186724117909
    alpha_midstroke_deg: 24.96904770579691
    flip_phase_deg: -22.9108843798463
    flip_duration: 0.16100000000000003
    floquet_multipliers:
    - [17.311214114217925, 0.0]
    - [0.1707495298915912, 0.1883741303404058]
    - [0.1707495298915912, -0.1883741303404058]
    - [5.220296897253427e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.099338442694196e-05}
  stable: false
  collocation_multipliers:
  - [17.311214114217925, 0.0]
  - [0.1707495298915912, 0.1883741303404058]
  - [0.1707495298915912, -0.1883741303404058]
  - [5.220296897253427e-10, 0.0]
  arclength: 48.4488584181833
  newton_iterations: 6
- parameter: 11.930890386735925
  frequency_hz: 11.9308903867
  initial_state: [-0.6960917108811353, -1.1914125670222813, 61.749588923688265, -91.8385471750952]
  metrics:
    stroke_amplitude_deg: 61.06595188626445
    mean_lift_N: 0.036602714115197416
    mean_lift_gf: 3.7324381022262867
    mean_drag_N: 0.022696587971281965
    lift_to_drag: 1.6126967701713975
    lift_coefficient: 1.3082233220547965
    aero_power_W: 0.14096999765083496
    damping_power_W: 0.002519872933804912
    input_power_W: 0.1434709171849286
    rotation_amplitude_deg: 68.58392840413038
    alpha_midstroke_deg: 24.99788551950635
    flip_phase_deg: -23.133592745958293
    flip_duration: 0.16025
    floquet_multipliers:
    - [8.985153900260118, 0.0]
    - [0.17704723905994474, 0.18293492900341077]
    - [0.17704723905994474, -0.18293492900341077]
    - [1.0327649734728205e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013210621415930154}
  stable: false
  collocation_multipliers:
  - [8.985153900260118, 0.0]
  - [0.17704723905994474, 0.18293492900341077]
  - [0.17704723905994474, -0.18293492900341077]
  - [1.0327649734728205e-09, 0.0]
  arclength: 48.497747948281216
  newton_iterations: 5
- parameter: 11.994446775863214
  frequency_hz: 11.9944467759
  initial_state: [-0.69475078038349, -1.139120656743836, 60.80401244917986, -222.47162123288604]
  metrics:
    stroke_amplitude_deg: 59.498876102737256
    mean_lift_N: 0.03542142464800615
    mean_lift_gf: 3.6119801000347875
    mean_drag_N: 0.02226564697903466
    lift_to_drag: 1.5908553962684746
    lift_coefficient: 1.3194733647931105
    aero_power_W: 0.13473303943019396
    damping_power_W: 0.002467588160180231
    input_power_W: 0.1371902612325413
    rotation_amplitude_deg: 68.51040491824732
    alpha_midstroke_deg: 24.465755851315407
    flip_phase_deg: -22.852561897336003
    flip_duration: 0.17049999999999998
    floquet_multipliers:
    - [0.2742844241809387, 0.2545535354518939]
    - [0.2742844241809387, -0.2545535354518939]
    - [0.06186257129130525, 0.0]
    - [9.906764551787459e-08, 0.0]
    stable: true
    periodicity_residual: 0.0005436457895647979
  verification: {status: verified, energy_balance_error: -7.556190752725974e-05}
  stable: true
  collocation_multipliers:
  - [0.2880231677411438, 0.23487341825164748]
  - [0.2880231677411438, -0.23487341825164748]
  - [0.03233828055368177, 0.0]
  - [1.8661417236490933e-07, 0.0]
  arclength: 48.5613043374085
  newton_iterations: 4
- parameter: 12.007121969763798
  frequency_hz: 12.0071219698
  initial_state: [-0.6944547320242525, -1.1294756927938063, 60.34497680925389, -223.24358065816222]
  metrics:
    stroke_amplitude_deg: 59.19874969991402
    mean_lift_N: 0.035208323324778426
    mean_lift_gf: 3.5902498126045517
    mean_drag_N: 0.022194225867642012
    lift_to_drag: 1.5863731195107944
    lift_coefficient: 1.3220716780135182
    aero_power_W: 0.13352007155939172
    damping_power_W: 0.0024563321008637404
    input_power_W: 0.1359760712100459
    rotation_amplitude_deg: 68.490432009921
    alpha_midstroke_deg: 24.445235242554297
    flip_phase_deg: -22.72642301021037
    flip_duration: 0.17300000000000001
    floquet_multipliers:
    - [0.2990670752537621, 0.20561996028610216]
    - [0.2990670752537621, -0.20561996028610216]
    - [0.020121116350572874, 0.0]
    - [3.4404369296785796e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.4449170107524238e-06}
  stable: true
  collocation_multipliers:
  - [0.2990670752537621, 0.20561996028610216]
  - [0.2990670752537621, -0.20561996028610216]
  - [0.020121116350572874, 0.0]
  - [3.4404369296785796e-07, 0.0]
  arclength: 48.643927643273976
  newton_iterations: 4
- parameter: 12.023692719382225
  frequency_hz: 12.0236927194
  initial_state: [-0.6940235936653547, -1.1166546960544257, 59.73341770423228, -223.5024666008454]
  metrics:
    stroke_amplitude_deg: 58.804880655075976
    mean_lift_N: 0.0349244690968331
    mean_lift_gf: 3.561304736768733
    mean_drag_N: 0.022098547111929157
    lift_to_drag: 1.5803966170237633
    lift_coefficient: 1.3253784372256543
    aero_power_W: 0.13193694637716918
    damping_power_W: 0.0024427282497208624
    input_power_W: 0.13437926422291263
    rotation_amplitude_deg: 68.47246703178507
    alpha_midstroke_deg: 24.46583774504956
    flip_phase_deg: -22.563106136776142
    flip_duration: 0.17600000000000002
    floquet_multipliers:
    - [0.2573307888937262, 0.2710596940202584]
    - [0.2573307888937262, -0.2710596940202584]
    - [0.09067703213090039, 0.0]
    - [7.716027401043437e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.054072217084756e-06}
  stable: true
  collocation_multipliers:
  - [0.2573307888937262, 0.2710596940202584]
  - [0.2573307888937262, -0.2710596940202584]
  - [0.09067703213090039, 0.0]
  - [7.716027401043437e-08, 0.0]
  arclength: 48.75133794089909
  newton_iterations: 5
- parameter: 12.044964794383365
  frequency_hz: 12.0449647944
  initial_state: [-0.6934194764278122, -1.0996182099026042, 58.947181537157434, -223.81189070564443]
  metrics:
    stroke_amplitude_deg: 58.29792527831397
    mean_lift_N: 0.03455017359550693
    mean_lift_gf: 3.523137217654034
    mean_drag_N: 0.021970370757754803
    lift_to_drag: 1.572580361818058
    lift_coefficient: 1.3293689677012868
    aero_power_W: 0.12989228342406817
    damping_power_W: 0.0024264848385569977
    input_power_W: 0.1323166805908646
    rotation_amplitude_deg: 68.44554687019519
    alpha_midstroke_deg: 24.453695635663394
    flip_phase_deg: -22.36072853152949
    flip_duration: 0.17925000000000002
    floquet_multipliers:
    - [0.2583098536418378, 0.2779877100516926]
    - [0.2583098536418378, -0.2779877100516926]
    - [0.080376996764372, 0.0]
    - [8.929479150306593e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.577784260640898e-05}
  stable: true
  collocation_multipliers:
  - [0.2583098536418378, 0.2779877100516926]
  - [0.2583098536418378, -0.2779877100516926]
  - [0.080376996764372, 0.0]
  - [8.929479150306593e-08, 0.0]
  arclength: 48.89097132781175
  newton_iterations: 7
- parameter: 12.056966042626154
  frequency_hz: 12.0569660426
  initial_state: [-0.6931110346010455, -1.0894605899380267, 58.506609668462275, -224.03668186738764]
  metrics:
    stroke_amplitude_deg: 58.014868519649674
    mean_lift_N: 0.03433576151337832
    mean_lift_gf: 3.501273270013544
    mean_drag_N: 0.021893798883075688
    lift_to_drag: 1.5682870614071684
    lift_coefficient: 1.3313877440602422
    aero_power_W: 0.12873837321628695
    damping_power_W: 0.0024181603177397194
    input_power_W: 0.13115585539404123
    rotation_amplitude_deg: 68.43090415399182
    alpha_midstroke_deg: 24.45382151564842
    flip_phase_deg: -22.25583507925274
    flip_duration: 0.18075
    floquet_multipliers:
    - [0.2685158328805224, 0.25381520954581877]
    - [0.2685158328805224, -0.25381520954581877]
    - [0.053427756850274115, 0.0]
    - [1.520656417219525e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.170489593468537e-06}
  stable: true
  collocation_multipliers:
  - [0.2685158328805224, 0.25381520954581877]
  - [0.2685158328805224, -0.25381520954581877]
  - [0.053427756850274115, 0.0]
  - [1.520656417219525e-07, 0.0]
  arclength: 48.97475135995934
  newton_iterations: 5
- parameter: 12.07215270427065
  frequency_hz: 12.0721527043
  initial_state: [-0.6927755357156733, -1.0757010310511752, 57.95188142736356, -224.40189498434452]
  metrics:
    stroke_amplitude_deg: 57.659194074844606
    mean_lift_N: 0.03405898395025899
    mean_lift_gf: 3.4730498131634135
    mean_drag_N: 0.021790907301173338
    lift_to_drag: 1.5629906308869055
    lift_coefficient: 1.333637144127243
    aero_power_W: 0.12727830513927618
    damping_power_W: 0.0024089921572583426
    input_power_W: 0.12968357518002321
    rotation_amplitude_deg: 68.41622703517831
    alpha_midstroke_deg: 24.487574335868665
    flip_phase_deg: -22.137775419347843
    flip_duration: 0.18225
    floquet_multipliers:
    - [0.2827306919983279, 0.19676457324283222]
    - [0.2827306919983279, -0.19676457324283222]
    - [0.013193406673732533, 0.0]
    - [7.921054600787388e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.8701526050187272e-05}
  stable: true
  collocation_multipliers:
  - [0.2827306919983279, 0.19676457324283222]
  - [0.2827306919983279, -0.19676457324283222]
  - [0.013193406673732533, 0.0]
  - [7.921054600787388e-07, 0.0]
  arclength: 49.08366540175121
  newton_iterations: 6
- parameter: 12.086540509413268
  frequency_hz: 12.0865405094
  initial_state: [-0.6924245027229968, -1.0616088214549166, 57.421007495525345, -224.82132357008805]
  metrics:
    stroke_amplitude_deg: 57.316561196557046
    mean_lift_N: 0.03378349500669626
    mean_lift_gf: 3.4449577589387057
    mean_drag_N: 0.021685469657208866
    lift_to_drag: 1.5578862501354986
    lift_coefficient: 1.3355276115145207
    aero_power_W: 0.1258628695166396
    damping_power_W: 0.0024013547266527073
    input_power_W: 0.12825914204133096
    rotation_amplitude_deg: 68.3970796464834
    alpha_midstroke_deg: 24.409042384934274
    flip_phase_deg: -22.040506467657902
    flip_duration: 0.183
    floquet_multipliers:
    - [0.27975222183063103, 0.2502969974376228]
    - [0.27975222183063103, -0.2502969974376228]
    - [0.02091828954509727, 0.0]
    - [4.111379194952982e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.962448119073476e-05}
  stable: true
  collocation_multipliers:
  - [0.27975222183063103, 0.2502969974376228]
  - [0.27975222183063103, -0.2502969974376228]
  - [0.02091828954509727, 0.0]
  - [4.111379194952982e-07, 0.0]
  arclength: 49.19257944354308
  newton_iterations: 5
- parameter: 12.095278853504457
  frequency_hz: 12.0952788535
  initial_state: [-0.692320328923525, -1.052141684792347, 57.104701277772584, -225.19245674928223]
  metrics:
    stroke_amplitude_deg: 57.114326496314185
    mean_lift_N: 0.033615013232067475
    mean_lift_gf: 3.4277773992206795
    mean_drag_N: 0.021616370256487057
    lift_to_drag: 1.5550720510988487
    lift_coefficient: 1.3363615367117383
    aero_power_W: 0.1250087097421749
    damping_power_W: 0.0023976983415231446
    input_power_W: 0.1274025164920507
    rotation_amplitude_deg: 68.38896137878714
    alpha_midstroke_deg: 24.451721679291335
    flip_phase_deg: -21.99777532470256
    flip_duration: 0.18325000000000002
    floquet_multipliers:
    - [0.27607394455609197, 0.22041609938946277]
    - [0.27607394455609197, -0.22041609938946277]
    - [0.014113915350089575, 0.0]
    - [7.629259067493734e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.0545641911152826e-05}
  stable: true
  collocation_multipliers:
  - [0.27607394455609197, 0.22041609938946277]
  - [0.27607394455609197, -0.22041609938946277]
  - [0.014113915350089575, 0.0]
  - [7.629259067493734e-07, 0.0]
  arclength: 49.2633735707078
  newton_iterations: 5
- parameter: 12.106223636098065
  frequency_hz: 12.1062236361
  initial_state: [-0.6922802711968878, -1.0392469163858606, 56.71327794734714, -225.76913442194626]
  metrics:
    stroke_amplitude_deg: 56.86504914418962
    mean_lift_N: 0.03340025233103662
    mean_lift_gf: 3.4058778819511883
    mean_drag_N: 0.021524512106034264
    lift_to_drag: 1.5517309830996386
    lift_coefficient: 1.3370698527363825
    aero_power_W: 0.12393329705080006
    damping_power_W: 0.002393931888162488
    input_power_W: 0.12633187264654397
    rotation_amplitude_deg: 68.3774692134696
    alpha_midstroke_deg: 24.494828844588902
    flip_phase_deg: -21.96232467228019
    flip_duration: 0.183
    floquet_multipliers:
    - [0.29265498886925245, 0.2565127506222529]
    - [0.29265498886925245, -0.2565127506222529]
    - [0.019139555045801008, 0.0]
    - [5.107250654776527e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.6758004802293264e-05}
  stable: true
  collocation_multipliers:
  - [0.29265498886925245, 0.2565127506222529]
  - [0.29265498886925245, -0.2565127506222529]
  - [0.019139555045801008, 0.0]
  - [5.107250654776527e-07, 0.0]
  arclength: 49.35540593602193
  newton_iterations: 5
- parameter: 12.11911607322365
  frequency_hz: 12.1191160732
  initial_state: [-0.6922230226014038, -1.0214107477962373, 56.24027106986888, -226.68297554630837]
  metrics:
    stroke_amplitude_deg: 56.55786482274958
    mean_lift_N: 0.03311955168806133
    mean_lift_gf: 3.377254382287665
    mean_drag_N: 0.021401686911046165
    lift_to_drag: 1.5475206148804634
    lift_coefficient: 1.337424021806589
    aero_power_W: 0.1226127791434461
    damping_power_W: 0.002392091257385938
    input_power_W: 0.12500260577051592
    rotation_amplitude_deg: 68.36724036367391
    alpha_midstroke_deg: 24.48087178147357
    flip_phase_deg: -21.95803330357008
    flip_duration: 0.18225
    floquet_multipliers:
    - [0.31670077709813205, 0.21176764373345103]
    - [0.31670077709813205, -0.21176764373345103]
    - [5.783426201497997e-05, 8.822881948368674e-05]
    - [5.783426201497997e-05, -8.822881948368674e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.8116664865939763e-05}
  stable: true
  collocation_multipliers:
  - [0.31670077709813205, 0.21176764373345103]
  - [0.31670077709813205, -0.21176764373345103]
  - [5.783426201497997e-05, 8.822881948368674e-05]
  - [5.783426201497997e-05, -8.822881948368674e-05]
  arclength: 49.4750480109303
  newton_iterations: 6
- parameter: 12.129796991118747
  frequency_hz: 12.1297969911
  initial_state: [-0.6923823972173574, -1.0025504305075494, 55.849159697692194, -227.86354532487312]
  metrics:
    stroke_amplitude_deg: 56.30088168400821
    mean_lift_N: 0.03286141046484191
    mean_lift_gf: 3.3509313032321852
    mean_drag_N: 0.021278792663180206
    lift_to_drag: 1.5443268321188026
    lift_coefficient: 1.336784232466677
    aero_power_W: 0.12147102331671428
    damping_power_W: 0.002393752506235711
    input_power_W: 0.1238554840151538
    rotation_amplitude_deg: 68.36142658113145
    alpha_midstroke_deg: 24.444750948957978
    flip_phase_deg: -22.018632813301345
    flip_duration: 0.18075
    floquet_multipliers:
    - [0.25123477648164516, 0.15219643601105015]
    - [0.25123477648164516, -0.15219643601105015]
    - [0.00825171334224998, 0.0]
    - [2.4230416400812595e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.502136760496509e-05}
  stable: true
  collocation_multipliers:
  - [0.25123477648164516, 0.15219643601105015]
  - [0.25123477648164516, -0.15219643601105015]
  - [0.00825171334224998, 0.0]
  - [2.4230416400812595e-06, 0.0]
  arclength: 49.59469008583867
  newton_iterations: 8
- parameter: 12.136136058168793
  frequency_hz: 12.1361360582
  initial_state: [-0.6928300343105703, -0.9902905013913598, 55.64648171565884, -228.72860239908917]
  metrics:
    stroke_amplitude_deg: 56.175788169009415
    mean_lift_N: 0.032725698795840995
    mean_lift_gf: 3.3370925643151326
    mean_drag_N: 0.021201796707159423
    lift_to_drag: 1.5435342224930484
    lift_coefficient: 1.335802579398732
    aero_power_W: 0.12084115258054334
    damping_power_W: 0.002394855005820928
    input_power_W: 0.12325249004296346
    rotation_amplitude_deg: 68.35739503912193
    alpha_midstroke_deg: 24.457306606802813
    flip_phase_deg: -22.081148140679495
    flip_duration: 0.17975000000000002
    floquet_multipliers:
    - [0.2509507454737824, 0.12573425772893562]
    - [0.2509507454737824, -0.12573425772893562]
    - [0.017159586230264173, 0.0]
    - [1.1721999403248818e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013372919762872295}
  stable: true
  collocation_multipliers:
  - [0.2509507454737824, 0.12573425772893562]
  - [0.2509507454737824, -0.12573425772893562]
  - [0.017159586230264173, 0.0]
  - [1.1721999403248818e-06, 0.0]
  arclength: 49.66647533078369
  newton_iterations: 5
- parameter: 12.140971304204449
  frequency_hz: 12.1409713042
  initial_state: [-0.6931468158550873, -0.9744373134123189, 55.459770402923205, -229.98765706589626]
  metrics:
    stroke_amplitude_deg: 56.04236706269011
    mean_lift_N: 0.03255383729703275
    mean_lift_gf: 3.319567568642987
    mean_drag_N: 0.021110075245118144
    lift_to_drag: 1.542099538681704
    lift_coefficient: 1.3340587442896843
    aero_power_W: 0.12021588074651943
    damping_power_W: 0.002400918713434741
    input_power_W: 0.12261669372722851
    rotation_amplitude_deg: 68.35811873975544
    alpha_midstroke_deg: 24.482267616591756
    flip_phase_deg: -22.219016856916728
    flip_duration: 0.17775000000000002
    floquet_multipliers:
    - [0.13330908307499123, 0.12603873473855456]
    - [0.13330908307499123, -0.12603873473855456]
    - [-0.00020716525852985116, 0.00011521002442221104]
    - [-0.00020716525852985116, -0.00011521002442221104]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.623028597621402e-07}
  stable: true
  collocation_multipliers:
  - [0.13330908307499123, 0.12603873473855456]
  - [0.13330908307499123, -0.12603873473855456]
  - [-0.00020716525852985116, 0.00011521002442221104]
  - [-0.00020716525852985116, -0.00011521002442221104]
  arclength: 49.75979614921222
  newton_iterations: 6
- parameter: 12.144889371703481
  frequency_hz: 12.1448893717
  initial_state: [-0.6938427713696852, -0.9561400157991936, 55.328497864456445, -231.57444559711166]
  metrics:
    stroke_amplitude_deg: 55.94587255741344
    mean_lift_N: 0.03239601742258772
    mean_lift_gf: 3.3034744201728135
    mean_drag_N: 0.021009756720847168
    lift_to_drag: 1.5419510969606995
    lift_coefficient: 1.3313154293857945
    aero_power_W: 0.119685399387795
    damping_power_W: 0.0024089686019167673
    input_power_W: 0.12209652385381062
    rotation_amplitude_deg: 68.3617761481804
    alpha_midstroke_deg: 24.50132215872945
    flip_phase_deg: -22.421322682829167
    flip_duration: 0.17575000000000002
    floquet_multipliers:
    - [0.12440017462290373, 0.0]
    - [0.032765513515479044, 0.1144225162917348]
    - [0.032765513515479044, -0.1144225162917348]
    - [1.1432755220076039e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.765704731634715e-05}
  stable: true
  collocation_multipliers:
  - [0.12440017462290373, 0.0]
  - [0.032765513515479044, 0.1144225162917348]
  - [0.032765513515479044, -0.1144225162917348]
  - [1.1432755220076039e-06, 0.0]
  arclength: 49.85311696764075
  newton_iterations: 7
- parameter: 12.14656302515119
  frequency_hz: 12.1465630252
  initial_state: [-0.6943888407196214, -0.9449925472432046, 55.28348157051213, -232.59007728737612]
  metrics:
    stroke_amplitude_deg: 55.910278992526514
    mean_lift_N: 0.032316164462046326
    mean_lift_gf: 3.2953316843209786
    mean_drag_N: 0.02095122471833673
    lift_to_drag: 1.5424475130450432
    lift_coefficient: 1.3293588958318177
    aero_power_W: 0.11944310951044573
    damping_power_W: 0.0024142749726751888
    input_power_W: 0.121867827439951
    rotation_amplitude_deg: 68.36431410815784
    alpha_midstroke_deg: 24.532342039706297
    flip_phase_deg: -22.56227301275372
    flip_duration: 0.1745
    floquet_multipliers:
    - [0.8259760665901064, 0.0]
    - [0.09677323256532383, 0.22472720883834654]
    - [0.09677323256532383, -0.22472720883834654]
    - [4.1657460199216334e-08, 0.0]
    stable: true
    periodicity_residual: 0.0033003505277349058
  verification: {status: verified, energy_balance_error: 8.569084268961874e-05}
  stable: true
  collocation_multipliers:
  - [1.1144363993669673, 0.0]
  - [0.0949362806823665, 0.19623067676425696]
  - [0.0949362806823665, -0.19623067676425696]
  - [3.9457908835192385e-08, 0.0]
  arclength: 49.90910945869787
  newton_iterations: 5
- parameter: 12.146492428109935
  frequency_hz: 12.1464924281
  initial_state: [-0.6951269407693923, -0.9301121706741732, 55.29633890011055, -234.0830889199326]
  metrics:
    stroke_amplitude_deg: 55.900365442587926
    mean_lift_N: 0.03222837138026095
    mean_lift_gf: 3.2863792814325947
    mean_drag_N: 0.020880355132512317
    lift_to_drag: 1.5434781245688156
    lift_coefficient: 1.3262331191435426
    aero_power_W: 0.11929514279271547
    damping_power_W: 0.002423767538001832
    input_power_W: 0.12172533216821871
    rotation_amplitude_deg: 68.3712431486088
    alpha_midstroke_deg: 24.50850888512691
    flip_phase_deg: -22.79620319095552
    flip_duration: 0.17250000000000001
    floquet_multipliers:
    - [1.1672009887483106, 0.0]
    - [0.11721769298600898, 0.2615185464363449]
    - [0.11721769298600898, -0.2615185464363449]
    - [2.2262303933487977e-08, 0.0]
    stable: false
    periodicity_residual: 0.0027228579035939488
  verification: {status: verified, energy_balance_error: 5.2756787654783574e-05}
  stable: false
  collocation_multipliers:
  - [0.5504237263042742, 0.0]
  - [0.07878594347167137, 0.30222654947801764]
  - [0.07878594347167137, -0.30222654947801764]
  - [4.0526720307962994e-08, 0.0]
  arclength: 49.98189969707212
  newton_iterations: 5
- parameter: 12.241119737996462
  frequency_hz: 12.241119738
  initial_state: [-0.6867945264288919, -0.8086157606458029, 52.514079335535726, -235.01779307596925]
  metrics:
    stroke_amplitude_deg: 53.76866686034105
    mean_lift_N: 0.030492891729253173
    mean_lift_gf: 3.1094096076900035
    mean_drag_N: 0.020134740380993353
    lift_to_drag: 1.5144417634526657
    lift_coefficient: 1.3353968680163748
    aero_power_W: 0.11162752199109344
    damping_power_W: 0.002374080472388602
    input_power_W: 0.11400247800134991
    rotation_amplitude_deg: 68.2959467163842
    alpha_midstroke_deg: 24.62605039158993
    flip_phase_deg: -23.19184777125611
    flip_duration: 0.18675
    floquet_multipliers:
    - [0.236380989468511, 0.3283799999314943]
    - [0.236380989468511, -0.3283799999314943]
    - [0.06143875154771244, 0.0]
    - [3.82568575066496e-07, 0.0]
    stable: true
    periodicity_residual: 5.553951379244942e-05
  verification: {status: verified, energy_balance_error: 7.679989796900817e-06}
  stable: true
  collocation_multipliers:
  - [0.13065944932378934, 0.3924300311072557]
  - [0.13065944932378934, -0.3924300311072557]
  - [0.295953330694733, 0.0]
  - [7.667203360670928e-08, 0.0]
  arclength: 50.07652700695865
  newton_iterations: 3
- parameter: 12.267977826498496
  frequency_hz: 12.2679778265
  initial_state: [-0.6840844889277186, -0.7953005674733509, 51.689024431256, -233.47848566165516]
  metrics:
    stroke_amplitude_deg: 53.20792385193254
    mean_lift_N: 0.030113455668892328
    mean_lift_gf: 3.070717897436161
    mean_drag_N: 0.020005194266358297
    lift_to_drag: 1.5052818417031106
    lift_coefficient: 1.3408326468360865
    aero_power_W: 0.10960109669514108
    damping_power_W: 0.0023530968406007277
    input_power_W: 0.11197091162806208
    rotation_amplitude_deg: 68.26538543377652
    alpha_midstroke_deg: 24.58160476229451
    flip_phase_deg: -22.942656882413758
    flip_duration: 0.1925
    floquet_multipliers:
    - [0.14976968634832544, 0.39056626414411416]
    - [0.14976968634832544, -0.39056626414411416]
    - [0.23106099306952682, 0.0]
    - [1.0856056495569834e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00014930745920697298}
  stable: true
  collocation_multipliers:
  - [0.14976968634832544, 0.39056626414411416]
  - [0.14976968634832544, -0.39056626414411416]
  - [0.23106099306952682, 0.0]
  - [1.0856056495569834e-07, 0.0]
  arclength: 50.19954250981113
  newton_iterations: 7
- parameter: 12.28256341074741
  frequency_hz: 12.2825634107
  initial_state: [-0.6823347747210323, -0.7886723508166223, 51.23022376612143, -232.561731043348]
  metrics:
    stroke_amplitude_deg: 52.88945153803571
    mean_lift_N: 0.029896546785019747
    mean_lift_gf: 3.0485993468737793
    mean_drag_N: 0.01993645896186308
    lift_to_drag: 1.4995916196657366
    lift_coefficient: 1.3440562424602787
    aero_power_W: 0.10849128705197467
    damping_power_W: 0.002342289557299421
    input_power_W: 0.11083963403058006
    rotation_amplitude_deg: 68.24893363166072
    alpha_midstroke_deg: 24.627836096274855
    flip_phase_deg: -22.796797171888066
    flip_duration: 0.1955
    floquet_multipliers:
    - [0.18288704375854115, 0.3736287831003289]
    - [0.18288704375854115, -0.3736287831003289]
    - [0.12595593270963704, 0.0]
    - [2.076780711683288e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.4650318534073176e-05}
  stable: true
  collocation_multipliers:
  - [0.18288704375854115, 0.3736287831003289]
  - [0.18288704375854115, -0.3736287831003289]
  - [0.12595593270963704, 0.0]
  - [2.076780711683288e-07, 0.0]
  arclength: 50.27335181152262
  newton_iterations: 8
- parameter: 12.290810820161989
  frequency_hz: 12.2908108202
  initial_state: [-0.6812301855332059, -0.7852182520394881, 50.966673745347485, -232.0098479686383]
  metrics:
    stroke_amplitude_deg: 52.70361887866101
    mean_lift_N: 0.029769983544629824
    mean_lift_gf: 3.0356934880545166
    mean_drag_N: 0.01989820858931658
    lift_to_drag: 1.4961137537081322
    lift_coefficient: 1.3460129049263676
    aero_power_W: 0.10786101041670865
    damping_power_W: 0.002336371953713207
    input_power_W: 0.11018972194474619
    rotation_amplitude_deg: 68.23962635433203
    alpha_midstroke_deg: 24.580222894959473
    flip_phase_deg: -22.709471427796366
    flip_duration: 0.197
    floquet_multipliers:
    - [0.40412194332605045, 0.0]
    - [0.24846959640397293, 0.0]
    - [0.0001977637395685864, 9.069716717191486e-05]
    - [0.0001977637395685864, -9.069716717191486e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.952032857934819e-05}
  stable: true
  collocation_multipliers:
  - [0.40412194332605045, 0.0]
  - [0.24846959640397293, 0.0]
  - [0.0001977637395685864, 9.069716717191486e-05]
  - [0.0001977637395685864, -9.069716717191486e-05]
  arclength: 50.31763739254952
  newton_iterations: 5
- parameter: 12.304557644762463
  frequency_hz: 12.3045576448
  initial_state: [-0.6797807445908105, -0.7778398035996523, 50.54397114960106, -231.25269195490696]
  metrics:
    stroke_amplitude_deg: 52.415260737033556
    mean_lift_N: 0.02956609921988126
    mean_lift_gf: 3.0149030729026998
    mean_drag_N: 0.019826398702599033
    lift_to_drag: 1.491249099918759
    lift_coefficient: 1.3485252719045262
    aero_power_W: 0.10682316692846272
    damping_power_W: 0.0023274894075471413
    input_power_W: 0.1091410832445299
    rotation_amplitude_deg: 68.22595636855772
    alpha_midstroke_deg: 24.607737126147036
    flip_phase_deg: -22.590087161976218
    flip_duration: 0.19900000000000004
    floquet_multipliers:
    - [0.30528194339510806, 0.13341672713544886]
    - [0.30528194339510806, -0.13341672713544886]
    - [-3.907733670732052e-05, 0.00020821179814767773]
    - [-3.907733670732052e-05, -0.00020821179814767773]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.771299675042818e-05}
  stable: true
  collocation_multipliers:
  - [0.30528194339510806, 0.13341672713544886]
  - [0.30528194339510806, -0.13341672713544886]
  - [-3.907733670732052e-05, 0.00020821179814767773]
  - [-3.907733670732052e-05, -0.00020821179814767773]
  arclength: 50.375208647884484
  newton_iterations: 6
- parameter: 12.3165126083224
  frequency_hz: 12.3165126083
  initial_state: [-0.678526839384596, -0.7711361214210223, 50.17719744905262, -230.61613329976348]
  metrics:
    stroke_amplitude_deg: 52.16529264199973
    mean_lift_N: 0.029386292060913085
    mean_lift_gf: 2.996567845381765
    mean_drag_N: 0.019761880353012073
    lift_to_drag: 1.4870190253142623
    lift_coefficient: 1.3505745263080002
    aero_power_W: 0.10591869666040499
    damping_power_W: 0.0023202036846577344
    input_power_W: 0.10822883450221668
    rotation_amplitude_deg: 68.21158826149711
    alpha_midstroke_deg: 24.58371184983027
    flip_phase_deg: -22.49116845443456
    flip_duration: 0.20025
    floquet_multipliers:
    - [0.29488875227738354, 0.14816458489063553]
    - [0.29488875227738354, -0.14816458489063553]
    - [-0.00012933268060431636, 0.00017167994939050598]
    - [-0.00012933268060431636, -0.00017167994939050598]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.300518565442652e-05}
  stable: true
  collocation_multipliers:
  - [0.29488875227738354, 0.14816458489063553]
  - [0.29488875227738354, -0.14816458489063553]
  - [-0.00012933268060431636, 0.00017167994939050598]
  - [-0.00012933268060431636, -0.00017167994939050598]
  arclength: 50.43277990321945
  newton_iterations: 6
- parameter: 12.32803871054926
  frequency_hz: 12.3280387105
  initial_state: [-0.6772698886953128, -0.7643685983204359, 49.820484474040946, -230.01063324462828]
  metrics:
    stroke_amplitude_deg: 51.920617093312266
    mean_lift_N: 0.02920737298293456
    mean_lift_gf: 2.9783231769191882
    mean_drag_N: 0.01969763411362516
    lift_to_drag: 1.482785841916485
    lift_coefficient: 1.352500386653248
    aero_power_W: 0.10504158196777869
    damping_power_W: 0.0023139678030002666
    input_power_W: 0.10733655856430657
    rotation_amplitude_deg: 68.2010863177491
    alpha_midstroke_deg: 24.67587044929622
    flip_phase_deg: -22.399876106140223
    flip_duration: 0.20125000000000004
    floquet_multipliers:
    - [0.2616759658395307, 0.25064913273439193]
    - [0.2616759658395307, -0.25064913273439193]
    - [0.009432949693139634, 0.0]
    - [4.519427845196831e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001769313896998293}
  stable: true
  collocation_multipliers:
  - [0.2616759658395307, 0.25064913273439193]
  - [0.2616759658395307, -0.25064913273439193]
  - [0.009432949693139634, 0.0]
  - [4.519427845196831e-06, 0.0]
  arclength: 50.49035115855441
  newton_iterations: 6
- parameter: 12.338168107408276
  frequency_hz: 12.3381681074
  initial_state: [-0.6762775081598223, -0.7577899408473011, 49.51226314736599, -229.53330913408053]
  metrics:
    stroke_amplitude_deg: 51.711959632558305
    mean_lift_N: 0.029051276622825143
    mean_lift_gf: 2.962405778000147
    mean_drag_N: 0.01963723492218774
    lift_to_drag: 1.479397518945025
    lift_coefficient: 1.3539244621190174
    aero_power_W: 0.10426918851449825
    damping_power_W: 0.0023087932575459108
    input_power_W: 0.10656235102709802
    rotation_amplitude_deg: 68.18897101810548
    alpha_midstroke_deg: 24.60711198384314
    flip_phase_deg: -22.330463294269254
    flip_duration: 0.20125000000000004
    floquet_multipliers:
    - [0.22136786858546526, 0.3377653779967751]
    - [0.22136786858546526, -0.3377653779967751]
    - [0.05021411453663092, 0.0]
    - [7.112096547336757e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014668168255941005}
  stable: true
  collocation_multipliers:
  - [0.22136786858546526, 0.3377653779967751]
  - [0.22136786858546526, -0.3377653779967751]
  - [0.05021411453663092, 0.0]
  - [7.112096547336757e-07, 0.0]
  arclength: 50.547922413889374
  newton_iterations: 5
- parameter: 12.351000239913525
  frequency_hz: 12.3510002399
  initial_state: [-0.6751891580274643, -0.7483293841334939, 49.12829003048854, -229.01357283277727]
  metrics:
    stroke_amplitude_deg: 51.45598591035417
    mean_lift_N: 0.02885320928108751
    mean_lift_gf: 2.9422085300370164
    mean_drag_N: 0.019555164327205863
    lift_to_drag: 1.4754777202739158
    lift_coefficient: 1.3552849918172967
    aero_power_W: 0.10329513395270042
    damping_power_W: 0.0023031931943577133
    input_power_W: 0.10559062053187182
    rotation_amplitude_deg: 68.17814016444675
    alpha_midstroke_deg: 24.64921553618289
    flip_phase_deg: -22.260967419566303
    flip_duration: 0.20125000000000004
    floquet_multipliers:
    - [0.26724549804238684, 0.14417207713208843]
    - [0.26724549804238684, -0.14417207713208843]
    - [-0.00023079005168633732, 0.00011669436682524648]
    - [-0.00023079005168633732, -0.00011669436682524648]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.298579312716992e-05}
  stable: true
  collocation_multipliers:
  - [0.26724549804238684, 0.14417207713208843]
  - [0.26724549804238684, -0.14417207713208843]
  - [-0.00023079005168633732, 0.00011669436682524648]
  - [-0.00023079005168633732, -0.00011669436682524648]
  arclength: 50.62276504582483
  newton_iterations: 6
- parameter: 12.364537529197284
  frequency_hz: 12.3645375292
  initial_state: [-0.6742616220163663, -0.737159338722772, 48.73366180624609, -228.55949424127076]
  metrics:
    stroke_amplitude_deg: 51.198789967560515
    mean_lift_N: 0.028647765580001525
    mean_lift_gf: 2.9212591027518595
    mean_drag_N: 0.01946208407729124
    lift_to_drag: 1.4719783074736752
    lift_coefficient: 1.3562138565563628
    aero_power_W: 0.10227167512626824
    damping_power_W: 0.002297898812598365
    input_power_W: 0.10458710976976007
    rotation_amplitude_deg: 68.16326869927944
    alpha_midstroke_deg: 24.60741430191044
    flip_phase_deg: -22.20888584689978
    flip_duration: 0.201
    floquet_multipliers:
    - [0.2143663650659742, 0.3922306817451878]
    - [0.2143663650659742, -0.3922306817451878]
    - [0.06151112895812098, 0.0]
    - [5.290986979708899e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00016766722908849013}
  stable: true
  collocation_multipliers:
  - [0.2143663650659742, 0.3922306817451878]
  - [0.2143663650659742, -0.3922306817451878]
  - [0.06151112895812098, 0.0]
  - [5.290986979708899e-07, 0.0]
  arclength: 50.69760767776028
  newton_iterations: 5
- parameter: 12.380393975738393
  frequency_hz: 12.3803939757
  initial_state: [-0.6729334380483641, -0.7230208685835586, 48.25605816547984, -228.02535783237582]
  metrics:
    stroke_amplitude_deg: 50.87822398945584
    mean_lift_N: 0.028384306219512042
    mean_lift_gf: 2.8943937246166676
    mean_drag_N: 0.019347122062083305
    lift_to_drag: 1.4671074141378322
    lift_coefficient: 1.3572443368683673
    aero_power_W: 0.1010389591264593
    damping_power_W: 0.0022936808084390217
    input_power_W: 0.10335463186395141
    rotation_amplitude_deg: 68.14971457450049
    alpha_midstroke_deg: 24.616100370539677
    flip_phase_deg: -22.162891630182283
    flip_duration: 0.2
    floquet_multipliers:
    - [0.2387070199524228, 0.21903765255673271]
    - [0.2387070199524228, -0.21903765255673271]
    - [-1.1667889472778758e-05, 0.0002586786810167411]
    - [-1.1667889472778758e-05, -0.0002586786810167411]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00021278126249862426}
  stable: true
  collocation_multipliers:
  - [0.2387070199524228, 0.21903765255673271]
  - [0.2387070199524228, -0.21903765255673271]
  - [-1.1667889472778758e-05, 0.0002586786810167411]
  - [-1.1667889472778758e-05, -0.0002586786810167411]
  arclength: 50.79490309927637
  newton_iterations: 8
- parameter: 12.38822121718246
  frequency_hz: 12.3882212172
  initial_state: [-0.672170133813595, -0.7148907597325336, 48.009859112651995, -227.786461414514]
  metrics:
    stroke_amplitude_deg: 50.70788187637568
    mean_lift_N: 0.028237468325357118
    mean_lift_gf: 2.8794204264817362
    mean_drag_N: 0.019285371530289017
    lift_to_drag: 1.4641910466183248
    lift_coefficient: 1.3575926687094528
    aero_power_W: 0.10040115927805265
    damping_power_W: 0.002293012505353292
    input_power_W: 0.10270373104845437
    rotation_amplitude_deg: 68.14462872351987
    alpha_midstroke_deg: 24.673960861346448
    flip_phase_deg: -22.156182522514616
    flip_duration: 0.19900000000000004
    floquet_multipliers:
    - [0.2448682195988246, 0.2604130116739523]
    - [0.2448682195988246, -0.2604130116739523]
    - [0.00014486736464060915, 0.00018946986229429193]
    - [0.00014486736464060915, -0.00018946986229429193]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.307612246254325e-05}
  stable: true
  collocation_multipliers:
  - [0.2448682195988246, 0.2604130116739523]
  - [0.2448682195988246, -0.2604130116739523]
  - [0.00014486736464060915, 0.00018946986229429193]
  - [0.00014486736464060915, -0.00018946986229429193]
  arclength: 50.85328035218602
  newton_iterations: 5
- parameter: 12.397361761766238
  frequency_hz: 12.3973617618
  initial_state: [-0.6713360960386994, -0.7038586885907946, 47.72171911796632, -227.57985989433342]
  metrics:
    stroke_amplitude_deg: 50.50783163136914
    mean_lift_N: 0.028057104408677997
    mean_lift_gf: 2.861028425474346
    mean_drag_N: 0.019205677621896733
    lift_to_drag: 1.4608755265520856
    lift_coefficient: 1.3576237368564539
    aero_power_W: 0.0996401138067026
    damping_power_W: 0.002293533653562136
    input_power_W: 0.10192839610719229
    rotation_amplitude_deg: 68.13983821119147
    alpha_midstroke_deg: 24.720562196717623
    flip_phase_deg: -22.173260460930027
    flip_duration: 0.1975
    floquet_multipliers:
    - [0.3401732034284839, 0.3316370295491451]
    - [0.3401732034284839, -0.3316370295491451]
    - [-0.00018245010863217543, 2.652860193592355e-05]
    - [-0.00018245010863217543, -2.652860193592355e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.1520020651775816e-05}
  stable: true
  collocation_multipliers:
  - [0.3401732034284839, 0.3316370295491451]
  - [0.3401732034284839, -0.3316370295491451]
  - [-0.00018245010863217543, 2.652860193592355e-05]
  - [-0.00018245010863217543, -2.652860193592355e-05]
  arclength: 50.92917078096857
  newton_iterations: 5
- parameter: 12.408663226238367
  frequency_hz: 12.4086632262
  initial_state: [-0.6706602760810383, -0.6867035192581847, 47.37472733775888, -227.50665893309738]
  metrics:
    stroke_amplitude_deg: 50.2726884195441
    mean_lift_N: 0.027826137245192364
    mean_lift_gf: 2.837476329347164
    mean_drag_N: 0.01909076901377974
    lift_to_drag: 1.457570264723617
    lift_coefficient: 1.3565983273163578
    aero_power_W: 0.09868075673344928
    damping_power_W: 0.0022961115898752034
    input_power_W: 0.10096853149425956
    rotation_amplitude_deg: 68.13422697725875
    alpha_midstroke_deg: 24.710507095587687
    flip_phase_deg: -22.251640047868428
    flip_duration: 0.1955
    floquet_multipliers:
    - [0.4222938530513123, 0.20392687170643867]
    - [0.4222938530513123, -0.20392687170643867]
    - [0.015858983103816792, 0.0]
    - [2.4020404400122796e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.256858787131258e-05}
  stable: true
  collocation_multipliers:
  - [0.4222938530513123, 0.20392687170643867]
  - [0.4222938530513123, -0.20392687170643867]
  - [0.015858983103816792, 0.0]
  - [2.4020404400122796e-06, 0.0]
  arclength: 51.02782833838588
  newton_iterations: 6
- parameter: 12.417424540993876
  frequency_hz: 12.417424541
  initial_state: [-0.6703369325093012, -0.6678908736564728, 47.10020375482178, -227.6633026687922]
  metrics:
    stroke_amplitude_deg: 50.0835782886162
    mean_lift_N: 0.027614074517565205
    mean_lift_gf: 2.8158519491941902
    mean_drag_N: 0.018976920988069242
    lift_to_drag: 1.4551398793790693
    lift_coefficient: 1.354532109215808
    aero_power_W: 0.09787622409006051
    damping_power_W: 0.0023020754516674116
    input_power_W: 0.10016105412489003
    rotation_amplitude_deg: 68.13390158916137
    alpha_midstroke_deg: 24.6840173946355
    flip_phase_deg: -22.398858116978403
    flip_duration: 0.19275000000000003
    floquet_multipliers:
    - [0.2721939144535693, 0.05514466074791509]
    - [0.2721939144535693, -0.05514466074791509]
    - [0.10076158227343916, 0.0]
    - [1.1419881203710876e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00017217687042702802}
  stable: true
  collocation_multipliers:
  - [0.2721939144535693, 0.05514466074791509]
  - [0.2721939144535693, -0.05514466074791509]
  - [0.10076158227343916, 0.0]
  - [1.1419881203710876e-06, 0.0]
  arclength: 51.12648589580319
  newton_iterations: 7
- parameter: 12.423312787767053
  frequency_hz: 12.4233127878
  initial_state: [-0.6705640922473168, -0.6558650496935037, 46.94423630107551, -227.78968295058235]
  metrics:
    stroke_amplitude_deg: 49.992325989076086
    mean_lift_N: 0.027504738175479437
    mean_lift_gf: 2.8047027451249344
    mean_drag_N: 0.018902903694345045
    lift_to_drag: 1.4550536055319214
    lift_coefficient: 1.352815465416226
    aero_power_W: 0.09739139063516819
    damping_power_W: 0.002303944529743555
    input_power_W: 0.09971532411003889
    rotation_amplitude_deg: 68.12850548869896
    alpha_midstroke_deg: 24.680754221512842
    flip_phase_deg: -22.493787121070856
    flip_duration: 0.1915
    floquet_multipliers:
    - [0.33253722813518727, 0.0]
    - [0.12104352823918908, 0.11834148200830759]
    - [0.12104352823918908, -0.11834148200830759]
    - [9.7349254811612e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00020046011288179843}
  stable: true
  collocation_multipliers:
  - [0.33253722813518727, 0.0]
  - [0.12104352823918908, 0.11834148200830759]
  - [0.12104352823918908, -0.11834148200830759]
  - [9.7349254811612e-07, 0.0]
  arclength: 51.185680430253576
  newton_iterations: 6
- parameter: 12.425192445462692
  frequency_hz: 12.4251924455
  initial_state: [-0.6706033108811502, -0.6442312905339685, 46.867663585065316, -228.07892673953845]
  metrics:
    stroke_amplitude_deg: 49.92932805081353
    mean_lift_N: 0.02740315537231268
    mean_lift_gf: 2.7943441819900454
    mean_drag_N: 0.01884511591906576
    lift_to_drag: 1.454125062960673
    lift_coefficient: 1.35081369075929
    aero_power_W: 0.09711496129849664
    damping_power_W: 0.0023107500502457263
    input_power_W: 0.0994233833975596
    rotation_amplitude_deg: 68.13146589173752
    alpha_midstroke_deg: 24.693808533175194
    flip_phase_deg: -22.641562969357366
    flip_duration: 0.18975
    floquet_multipliers:
    - [0.5244363594259082, 0.0]
    - [0.08132072092037512, 0.17923363685172727]
    - [0.08132072092037512, -0.17923363685172727]
    - [4.649720529570886e-07, 0.0]
    stable: true
    periodicity_residual: 0.00043658876867375953
  verification: {status: verified, energy_balance_error: -2.3414523859652986e-05}
  stable: true
  collocation_multipliers:
  - [1.0610552786647263, 0.0]
  - [0.08350075560686304, 0.16340653482739745]
  - [0.08350075560686304, -0.16340653482739745]
  - [2.4301908930085604e-07, 0.0]
  arclength: 51.24487496470396
  newton_iterations: 5
- parameter: 12.427699400883167
  frequency_hz: 12.4276994009
  initial_state: [-0.6708504842343067, -0.635917950113377, 46.800205192086494, -228.24063288859548]
  metrics:
    stroke_amplitude_deg: 49.88904224645408
    mean_lift_N: 0.027340214428119847
    mean_lift_gf: 2.7879259918646886
    mean_drag_N: 0.01879918607555623
    lift_to_drag: 1.4543296884363066
    lift_coefficient: 1.3493439751843301
    aero_power_W: 0.09687799348063723
    damping_power_W: 0.0023135048830452373
    input_power_W: 0.09920492484794188
    rotation_amplitude_deg: 68.1319115155617
    alpha_midstroke_deg: 24.68026701910169
    flip_phase_deg: -22.73209173533961
    flip_duration: 0.18875000000000003
    floquet_multipliers:
    - [1.517467137908636, 0.0]
    - [0.08047880145180056, 0.18388616068473534]
    - [0.08047880145180056, -0.18388616068473534]
    - [1.4448858854696113e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013534090449634172}
  stable: false
  collocation_multipliers:
  - [1.517467137908636, 0.0]
  - [0.08047880145180056, 0.18388616068473534]
  - [0.08047880145180056, -0.18388616068473534]
  - [1.4448858854696113e-07, 0.0]
  arclength: 51.283351412096714
  newton_iterations: 5
- parameter: 12.427992193473477
  frequency_hz: 12.4279921935
  initial_state: [-0.6711364873353352, -0.625012760354974, 46.77722327059415, -228.5994616712628]
  metrics:
    stroke_amplitude_deg: 49.86373491777607
    mean_lift_N: 0.027267518979445193
    mean_lift_gf: 2.7805131191023635
    mean_drag_N: 0.01875098398796691
    lift_to_drag: 1.4541913638742163
    lift_coefficient: 1.3470590731426362
    aero_power_W: 0.09673300542047746
    damping_power_W: 0.002320653035027577
    input_power_W: 0.09904951854260778
    rotation_amplitude_deg: 68.13701545743821
    alpha_midstroke_deg: 24.729889454546434
    flip_phase_deg: -22.896133982374888
    flip_duration: 0.187
    floquet_multipliers:
    - [0.7345955696644558, 0.0]
    - [0.06301619988851953, 0.2356873151878562]
    - [0.06301619988851953, -0.2356873151878562]
    - [2.2753451725461096e-07, 0.0]
    stable: true
    periodicity_residual: 0.001166974597783529
  verification: {status: verified, energy_balance_error: -4.179639596602605e-05}
  stable: true
  collocation_multipliers:
  - [0.7286128695805943, 0.0]
  - [0.058244676772419166, 0.2112622973014203]
  - [0.058244676772419166, -0.2112622973014203]
  - [2.9030192505230507e-07, 0.0]
  arclength: 51.33337079370729
  newton_iterations: 5
- parameter: 12.428575043926616
  frequency_hz: 12.4285750439
  initial_state: [-0.6717493441533879, -0.6100633611302794, 46.75528541589053, -229.0793284690636]
  metrics:
    stroke_amplitude_deg: 49.84395866399726
    mean_lift_N: 0.02718194459673324
    mean_lift_gf: 2.7717869605556675
    mean_drag_N: 0.01868414041078674
    lift_to_drag: 1.4548137617848633
    lift_coefficient: 1.3437713018089503
    aero_power_W: 0.096553815639434
    damping_power_W: 0.0023294059679317535
    input_power_W: 0.09887324923995153
    rotation_amplitude_deg: 68.1462857633871
    alpha_midstroke_deg: 24.730586428809524
    flip_phase_deg: -23.12045846647781
    flip_duration: 0.18500000000000003
    floquet_multipliers:
    - [0.4699110276149242, 0.0]
    - [0.01213852020756051, 0.27351407639091435]
    - [0.01213852020756051, -0.27351407639091435]
    - [2.9432712729407493e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001008601162689782}
  stable: true
  collocation_multipliers:
  - [0.4699110276149242, 0.0]
  - [0.01213852020756051, 0.27351407639091435]
  - [0.01213852020756051, -0.27351407639091435]
  - [2.9432712729407493e-07, 0.0]
  arclength: 51.39839598980104
  newton_iterations: 5
- parameter: 12.427341909383513
  frequency_hz: 12.4273419094
  initial_state: [-0.6728466025560477, -0.58936426897676, 46.78776634818293, -229.82833227586445]
  metrics:
    stroke_amplitude_deg: 49.85662556879857
    mean_lift_N: 0.027089064788971898
    mean_lift_gf: 2.7623158559724166
    mean_drag_N: 0.018598767978943505
    lift_to_drag: 1.4564978077924644
    lift_coefficient: 1.338764929468169
    aero_power_W: 0.09644910547689346
    damping_power_W: 0.0023422960845191415
    input_power_W: 0.09877869892270755
    rotation_amplitude_deg: 68.1561800434761
    alpha_midstroke_deg: 24.69595693250603
    flip_phase_deg: -23.46470501663389
    flip_duration: 0.18275000000000002
    floquet_multipliers:
    - [0.7410350670652593, 0.0]
    - [0.03950667698029994, 0.36366682831952496]
    - [0.03950667698029994, -0.36366682831952496]
    - [1.0703212058683456e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001285969428995633}
  stable: true
  collocation_multipliers:
  - [0.7410350670652593, 0.0]
  - [0.03950667698029994, 0.36366682831952496]
  - [0.03950667698029994, -0.36366682831952496]
  - [1.0703212058683456e-07, 0.0]
  arclength: 51.48292874472291
  newton_iterations: 6
- parameter: 12.424572596828586
  frequency_hz: 12.4245725968
  initial_state: [-0.6742781492924649, -0.5675362151381734, 46.87462039339837, -230.65889114172876]
  metrics:
    stroke_amplitude_deg: 49.90682131666191
    mean_lift_N: 0.02701668520026997
    mean_lift_gf: 2.7549351919636136
    mean_drag_N: 0.01851469353814257
    lift_to_drag: 1.4592023975234718
    lift_coefficient: 1.333097452583442
    aero_power_W: 0.09646445634094931
    damping_power_W: 0.0023560853254238736
    input_power_W: 0.09881237457987727
    rotation_amplitude_deg: 68.16744270149536
    alpha_midstroke_deg: 24.731897193413342
    flip_phase_deg: -23.853370046008692
    flip_duration: 0.18
    floquet_multipliers:
    - [-0.32821032629931846, 0.40603669735386105]
    - [-0.32821032629931846, -0.40603669735386105]
    - [0.2681665826103223, 0.0]
    - [1.5765069088004656e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.265246666367933e-05}
  stable: true
  collocation_multipliers:
  - [-0.32821032629931846, 0.40603669735386105]
  - [-0.32821032629931846, -0.40603669735386105]
  - [0.2681665826103223, 0.0]
  - [1.5765069088004656e-07, 0.0]
  arclength: 51.567461499644786
  newton_iterations: 6
- parameter: 12.421523194575212
  frequency_hz: 12.4215231946
  initial_state: [-0.6759908935912036, -0.5447028260774516, 46.985174797318045, -231.4716343888816]
  metrics:
    stroke_amplitude_deg: 49.97900314425795
    mean_lift_N: 0.026958083744539302
    mean_lift_gf: 2.7489595065123464
    mean_drag_N: 0.018428731769802247
    lift_to_drag: 1.4628290259622452
    lift_coefficient: 1.327017654271479
    aero_power_W: 0.09653105334863296
    damping_power_W: 0.0023694897297250267
    input_power_W: 0.0989121385401906
    rotation_amplitude_deg: 68.18234583104267
    alpha_midstroke_deg: 24.738821516622174
    flip_phase_deg: -24.26484080472553
    flip_duration: 0.17750000000000002
    floquet_multipliers:
    - [-0.3560319176274913, 0.6281802823502922]
    - [-0.3560319176274913, -0.6281802823502922]
    - [0.3364507075759465, 0.0]
    - [5.917558231754245e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011722991741703778}
  stable: true
  collocation_multipliers:
  - [-0.3560319176274913, 0.6281802823502922]
  - [-0.3560319176274913, -0.6281802823502922]
  - [0.3364507075759465, 0.0]
  - [5.917558231754245e-08, 0.0]
  arclength: 51.65199425456666
  newton_iterations: 6
- parameter: 12.506055949497087
  frequency_hz: 12.5060559495
  initial_state: [-0.6625723852999805, -0.48340121907286254, 45.00633560751818, -226.23125694567767]
  metrics:
    stroke_amplitude_deg: 48.36353289722997
    mean_lift_N: 0.025862925077571895
    mean_lift_gf: 2.6372844016633503
    mean_drag_N: 0.018007933283553282
    lift_to_drag: 1.4361961847777729
    lift_coefficient: 1.3412614492835857
    aero_power_W: 0.09192239301477115
    damping_power_W: 0.002313788036806365
    input_power_W: 0.09423341355052609
    rotation_amplitude_deg: 68.11432456868812
    alpha_midstroke_deg: 24.76824214291884
    flip_phase_deg: -24.453065546085362
    flip_duration: 0.1935
    floquet_multipliers:
    - [0.17644411550215594, 0.420934999987685]
    - [0.17644411550215594, -0.420934999987685]
    - [1.7227308413847128e-06, 0.0]
    - [0.04985753939060285, 0.0]
    stable: true
    periodicity_residual: 0.00032268760571243745
  verification: {status: verified, energy_balance_error: -2.9368574767205832e-05}
  stable: true
  collocation_multipliers:
  - [0.3350454407987119, 0.2362787110643632]
  - [0.3350454407987119, -0.2362787110643632]
  - [0.005460982651117783, 0.0]
  - [1.9959219196387752e-05, 0.0]
  arclength: 51.73652700948853
  newton_iterations: 4
- parameter: 12.5431670150783
  frequency_hz: 12.5431670151
  initial_state: [-0.6563726134331377, -0.479352709419794, 44.10907724851193, -223.67529207951384]
  metrics:
    stroke_amplitude_deg: 47.684190294137665
    mean_lift_N: 0.025472275873438865
    mean_lift_gf: 2.597449268959213
    mean_drag_N: 0.01789969654572849
    lift_to_drag: 1.423056296421822
    lift_coefficient: 1.350880976344936
    aero_power_W: 0.08996464015802894
    damping_power_W: 0.0022840045841823853
    input_power_W: 0.09224130286339502
    rotation_amplitude_deg: 68.07629145828795
    alpha_midstroke_deg: 24.816539921994877
    flip_phase_deg: -24.116654353389702
    flip_duration: 0.20425000000000001
    floquet_multipliers:
    - [0.10840816631881706, 0.4472046322122195]
    - [0.10840816631881706, -0.4472046322122195]
    - [0.09473833477941608, 0.0]
    - [1.0220502940685699e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.959426621688665e-05}
  stable: true
  collocation_multipliers:
  - [0.10840816631881706, 0.4472046322122195]
  - [0.10840816631881706, -0.4472046322122195]
  - [0.09473833477941608, 0.0]
  - [1.0220502940685699e-06, 0.0]
  arclength: 51.846419590886974
  newton_iterations: 6
- parameter: 12.57748908612153
  frequency_hz: 12.5774890861
  initial_state: [-0.6509861172530927, -0.4746984890896601, 43.2949305203991, -221.41047127916895]
  metrics:
    stroke_amplitude_deg: 47.079077577769496
    mean_lift_N: 0.02511452065552202
    mean_lift_gf: 2.560968389360487
    mean_drag_N: 0.017790862128616348
    lift_to_drag: 1.4116528178320078
    lift_coefficient: 1.3589193294056499
    aero_power_W: 0.08817507707925695
    damping_power_W: 0.0022584574898388684
    input_power_W: 0.09043352398469212
    rotation_amplitude_deg: 68.04080904791743
    alpha_midstroke_deg: 24.7935204534901
    flip_phase_deg: -23.813636935708686
    flip_duration: 0.217
    floquet_multipliers:
    - [0.12579787191608002, 0.4335203449545189]
    - [0.12579787191608002, -0.4335203449545189]
    - [0.09924899960854505, 0.0]
    - [1.1098504494945104e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.1704070828472804e-07}
  stable: true
  collocation_multipliers:
  - [0.12579787191608002, 0.4335203449545189]
  - [0.12579787191608002, -0.4335203449545189]
  - [0.09924899960854505, 0.0]
  - [1.1098504494945104e-06, 0.0]
  arclength: 51.956312172285415
  newton_iterations: 7
- parameter: 12.597227704060833
  frequency_hz: 12.5972277041
  initial_state: [-0.6480348678901346, -0.4713388005291178, 42.83077654052649, -220.15062889564263]
  metrics:
    stroke_amplitude_deg: 46.73938729996442
    mean_lift_N: 0.02490786045152357
    mean_lift_gf: 2.5398949133010325
    mean_drag_N: 0.017722639123735628
    lift_to_drag: 1.4054261488722013
    lift_coefficient: 1.3631165973969557
    aero_power_W: 0.08714564968034388
    damping_power_W: 0.002244754365938216
    input_power_W: 0.08939984478102067
    rotation_amplitude_deg: 68.02073725534675
    alpha_midstroke_deg: 24.81058042234779
    flip_phase_deg: -23.64697139924831
    flip_duration: 0.22525000000000003
    floquet_multipliers:
    - [0.16052053863517965, 0.4142851751827899]
    - [0.16052053863517965, -0.4142851751827899]
    - [0.056708985415500485, 0.0]
    - [2.200832740209523e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010560124306362207}
  stable: true
  collocation_multipliers:
  - [0.16052053863517965, 0.4142851751827899]
  - [0.16052053863517965, -0.4142851751827899]
  - [0.056708985415500485, 0.0]
  - [2.200832740209523e-06, 0.0]
  arclength: 52.02224772112448
  newton_iterations: 5
- parameter: 12.622829353645386
  frequency_hz: 12.6228293536
  initial_state: [-0.643945908096249, -0.46808349916400854, 42.23241226825955, -218.50521580663215]
  metrics:
    stroke_amplitude_deg: 46.2912223830178
    mean_lift_N: 0.024636601075329896
    mean_lift_gf: 2.512234154918336
    mean_drag_N: 0.017639225997265272
    lift_to_drag: 1.3966939977496446
    lift_coefficient: 1.3689344161661976
    aero_power_W: 0.08583635319092789
    damping_power_W: 0.0022277101218561622
    input_power_W: 0.08806649448387521
    rotation_amplitude_deg: 67.99536486297521
    alpha_midstroke_deg: 24.798963823591563
    flip_phase_deg: -23.41701980890181
    flip_duration: 0.23450000000000001
    floquet_multipliers:
    - [0.23749324723580112, 0.3298073268250038]
    - [0.23749324723580112, -0.3298073268250038]
    - [0.013054485601620492, 0.0]
    - [1.2388484131242895e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.760608453203506e-05}
  stable: true
  collocation_multipliers:
  - [0.23749324723580112, 0.3298073268250038]
  - [0.23749324723580112, -0.3298073268250038]
  - [0.013054485601620492, 0.0]
  - [1.2388484131242895e-05, 0.0]
  arclength: 52.10796393461526
  newton_iterations: 6
- parameter: 12.649450011085703
  frequency_hz: 12.6494500111
  initial_state: [-0.6397423185216691, -0.46430003909101897, 41.615902699805986, -216.83439785265804]
  metrics:
    stroke_amplitude_deg: 45.83035299957431
    mean_lift_N: 0.024352509051243483
    mean_lift_gf: 2.4832648306244725
    mean_drag_N: 0.017548823637705935
    lift_to_drag: 1.3877003697797123
    lift_coefficient: 1.374695761715416
    aero_power_W: 0.08448550371370381
    damping_power_W: 0.002211351855747749
    input_power_W: 0.08668919362536856
    rotation_amplitude_deg: 67.97342112323169
    alpha_midstroke_deg: 24.833861377575232
    flip_phase_deg: -23.183586482181454
    flip_duration: 0.23875000000000002
    floquet_multipliers:
    - [0.048933398598570405, 0.4607747650337034]
    - [0.048933398598570405, -0.4607747650337034]
    - [0.15335534099663586, 0.0]
    - [8.678358495671349e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.838407375327633e-05}
  stable: true
  collocation_multipliers:
  - [0.048933398598570405, 0.4607747650337034]
  - [0.048933398598570405, -0.4607747650337034]
  - [0.15335534099663586, 0.0]
  - [8.678358495671349e-07, 0.0]
  arclength: 52.19368014810605
  newton_iterations: 9
- parameter: 12.664432749831535
  frequency_hz: 12.6644327498
  initial_state: [-0.6376799550411772, -0.46079279041636345, 41.274028194196646, -215.95269859012515]
  metrics:
    stroke_amplitude_deg: 45.58552902983486
    mean_lift_N: 0.024195113521666537
    mean_lift_gf: 2.4672149532884866
    mean_drag_N: 0.017490137140051067
    lift_to_drag: 1.3833575647764127
    lift_coefficient: 1.3772562518767264
    aero_power_W: 0.08371832003706275
    damping_power_W: 0.002202876209269706
    input_power_W: 0.08592424084591213
    rotation_amplitude_deg: 67.95800044247967
    alpha_midstroke_deg: 24.844838787575046
    flip_phase_deg: -23.071245860564655
    flip_duration: 0.23925
    floquet_multipliers:
    - [0.1119599843006979, 0.44245389983044714]
    - [0.1119599843006979, -0.44245389983044714]
    - [0.07241007982338414, 0.0]
    - [1.966519412724414e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.543353481737828e-05}
  stable: true
  collocation_multipliers:
  - [0.1119599843006979, 0.44245389983044714]
  - [0.1119599843006979, -0.44245389983044714]
  - [0.07241007982338414, 0.0]
  - [1.966519412724414e-06, 0.0]
  arclength: 52.245109876200516
  newton_iterations: 8
- parameter: 12.67300382909306
  frequency_hz: 12.6730038291
  initial_state: [-0.6364406263717574, -0.45894705243340944, 41.078317694002955, -215.44501147713]
  metrics:
    stroke_amplitude_deg: 45.44306329692586
    mean_lift_N: 0.024103140366582974
    mean_lift_gf: 2.4578363015487423
    mean_drag_N: 0.017457860994287137
    lift_to_drag: 1.3806468257749571
    lift_coefficient: 1.3787701431423027
    aero_power_W: 0.08328239816259904
    damping_power_W: 0.0021981863414931493
    input_power_W: 0.08548528367612322
    rotation_amplitude_deg: 67.9489501225687
    alpha_midstroke_deg: 24.887082454299264
    flip_phase_deg: -23.00504272747019
    flip_duration: 0.23925
    floquet_multipliers:
    - [0.24525994534179615, 0.32442895856403065]
    - [0.24525994534179615, -0.32442895856403065]
    - [0.016817400717801793, 0.0]
    - [1.0881676058399992e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.49705379564226e-05}
  stable: true
  collocation_multipliers:
  - [0.24525994534179615, 0.32442895856403065]
  - [0.24525994534179615, -0.32442895856403065]
  - [0.016817400717801793, 0.0]
  - [1.0881676058399992e-05, 0.0]
  arclength: 52.2759677130572
  newton_iterations: 4
- parameter: 12.684217189506967
  frequency_hz: 12.6842171895
  initial_state: [-0.634602306550414, -0.45724624386161616, 40.81994511376231, -214.7561955638477]
  metrics:
    stroke_amplitude_deg: 45.24697379718891
    mean_lift_N: 0.02397900315227114
    mean_lift_gf: 2.445177828541973
    mean_drag_N: 0.017418307653181093
    lift_to_drag: 1.3766551624716463
    lift_coefficient: 1.3811386546258198
    aero_power_W: 0.0827180774383667
    damping_power_W: 0.0021923243225769225
    input_power_W: 0.08490333875059888
    rotation_amplitude_deg: 67.94041144069078
    alpha_midstroke_deg: 24.82622491907164
    flip_phase_deg: -22.909017648048977
    flip_duration: 0.23925
    floquet_multipliers:
    - [0.07375967424765417, 0.45233694927673335]
    - [0.07375967424765417, -0.45233694927673335]
    - [0.12085629282555559, 0.0]
    - [1.2632723239118764e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.318884096527004e-05}
  stable: true
  collocation_multipliers:
  - [0.07375967424765417, 0.45233694927673335]
  - [0.07375967424765417, -0.45233694927673335]
  - [0.12085629282555559, 0.0]
  - [1.2632723239118764e-06, 0.0]
  arclength: 52.31608290097088
  newton_iterations: 5
- parameter: 12.699088526653377
  frequency_hz: 12.6990885267
  initial_state: [-0.632521914395648, -0.45361730659707644, 40.48461476821692, -213.90527104310596]
  metrics:
    stroke_amplitude_deg: 45.00484258046347
    mean_lift_N: 0.023820491488248313
    mean_lift_gf: 2.4290141371669542
    mean_drag_N: 0.017358886845570624
    lift_to_drag: 1.3722361174516475
    lift_coefficient: 1.383565403690221
    aero_power_W: 0.08196774886930502
    damping_power_W: 0.002184948891892183
    input_power_W: 0.08415060298953819
    rotation_amplitude_deg: 67.92676323802624
    alpha_midstroke_deg: 24.850559478743467
    flip_phase_deg: -22.80198313665365
    flip_duration: 0.23900000000000002
    floquet_multipliers:
    - [0.10411759362401046, 0.4357788109636953]
    - [0.10411759362401046, -0.4357788109636953]
    - [0.09421385045521438, 0.0]
    - [1.7706283188366427e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.4893127138669293e-05}
  stable: true
  collocation_multipliers:
  - [0.10411759362401046, 0.4357788109636953]
  - [0.10411759362401046, -0.4357788109636953]
  - [0.09421385045521438, 0.0]
  - [1.7706283188366427e-06, 0.0]
  arclength: 52.36823264525867
  newton_iterations: 5
- parameter: 12.717917576425732
  frequency_hz: 12.7179175764
  initial_state: [-0.6298230681226591, -0.448588006976846, 40.056778960797025, -212.83392035797922]
  metrics:
    stroke_amplitude_deg: 44.69381114626634
    mean_lift_N: 0.02361210796200661
    mean_lift_gf: 2.4077649311443365
    mean_drag_N: 0.017281766717613122
    lift_to_drag: 1.3663017414730967
    lift_coefficient: 1.3865021273721665
    aero_power_W: 0.08101191847950263
    damping_power_W: 0.002176671044049559
    input_power_W: 0.08318275144571882
    rotation_amplitude_deg: 67.91281254215818
    alpha_midstroke_deg: 24.830858991822396
    flip_phase_deg: -22.673032535199297
    flip_duration: 0.23800000000000002
    floquet_multipliers:
    - [0.16833648524406547, 0.38893086104246366]
    - [0.16833648524406547, -0.38893086104246366]
    - [0.03433697417852402, 0.0]
    - [5.734099920957335e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.018375482783446e-05}
  stable: true
  collocation_multipliers:
  - [0.16833648524406547, 0.38893086104246366]
  - [0.16833648524406547, -0.38893086104246366]
  - [0.03433697417852402, 0.0]
  - [5.734099920957335e-06, 0.0]
  arclength: 52.4360273128328
  newton_iterations: 5
- parameter: 12.741762163038638
  frequency_hz: 12.741762163
  initial_state: [-0.626646964653555, -0.44077864142496875, 39.5213026416687, -211.54069548294402]
  metrics:
    stroke_amplitude_deg: 44.31286794245799
    mean_lift_N: 0.023349879507117702
    mean_lift_gf: 2.3810250704488998
    mean_drag_N: 0.01717486146312501
    lift_to_drag: 1.3595381573965333
    lift_coefficient: 1.3895638559781904
    aero_power_W: 0.07979604054094375
    damping_power_W: 0.0021671511694836094
    input_power_W: 0.08197005688684766
    rotation_amplitude_deg: 67.89172815882382
    alpha_midstroke_deg: 24.866985590158873
    flip_phase_deg: -22.534032347396554
    flip_duration: 0.23625000000000002
    floquet_multipliers:
    - [0.1771325543150647, 0.3720737255564856]
    - [0.1771325543150647, -0.3720737255564856]
    - [0.019887289818407212, 0.0]
    - [1.1547509933172368e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.375224662567708e-05}
  stable: true
  collocation_multipliers:
  - [0.1771325543150647, 0.3720737255564856]
  - [0.1771325543150647, -0.3720737255564856]
  - [0.019887289818407212, 0.0]
  - [1.1547509933172368e-05, 0.0]
  arclength: 52.52416038067917
  newton_iterations: 6
- parameter: 12.76460351111343
  frequency_hz: 12.7646035111
  initial_state: [-0.6235783941040147, -0.4324321232693314, 39.00908643634884, -210.33381198706078]
  metrics:
    stroke_amplitude_deg: 43.946891307306906
    mean_lift_N: 0.023091374161326693
    mean_lift_gf: 2.354664861224444
    mean_drag_N: 0.01706914003960099
    lift_to_drag: 1.3528141492631682
    lift_coefficient: 1.3921671168356415
    aero_power_W: 0.07863454843544457
    damping_power_W: 0.002159760552283869
    input_power_W: 0.08080372268551833
    rotation_amplitude_deg: 67.87348120827536
    alpha_midstroke_deg: 24.91126578724543
    flip_phase_deg: -22.418268086281987
    flip_duration: 0.234
    floquet_multipliers:
    - [0.21142060598822396, 0.2867210718876314]
    - [0.21142060598822396, -0.2867210718876314]
    - [0.0009983341082966714, 0.0]
    - [0.00032428112671593705, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011650079324354385}
  stable: true
  collocation_multipliers:
  - [0.21142060598822396, 0.2867210718876314]
  - [0.21142060598822396, -0.2867210718876314]
  - [0.0009983341082966714, 0.0]
  - [0.00032428112671593705, 0.0]
  arclength: 52.61229344852554
  newton_iterations: 7
- parameter: 12.777746978846722
  frequency_hz: 12.7777469788
  initial_state: [-0.6217712352522733, -0.42715416145650986, 38.71353618252418, -209.65278846301217]
  metrics:
    stroke_amplitude_deg: 43.73383816860703
    mean_lift_N: 0.022937767729203876
    mean_lift_gf: 2.339001364299111
    mean_drag_N: 0.017006016976284843
    lift_to_drag: 1.3488030595989027
    lift_coefficient: 1.393541692133248
    aero_power_W: 0.07796569506446398
    damping_power_W: 0.0021565021721886637
    input_power_W: 0.08012665436688812
    rotation_amplitude_deg: 67.86465158990829
    alpha_midstroke_deg: 24.8706884214923
    flip_phase_deg: -22.36146136447668
    flip_duration: 0.23250000000000004
    floquet_multipliers:
    - [0.14859014982093624, 0.4047253637898608]
    - [0.14859014982093624, -0.4047253637898608]
    - [0.02872898486151834, 0.0]
    - [8.119627466390615e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.5626061897866816e-05}
  stable: true
  collocation_multipliers:
  - [0.14859014982093624, 0.4047253637898608]
  - [0.14859014982093624, -0.4047253637898608]
  - [0.02872898486151834, 0.0]
  - [8.119627466390615e-06, 0.0]
  arclength: 52.665173289233365
  newton_iterations: 5
- parameter: 12.7936031304701
  frequency_hz: 12.7936031305
  initial_state: [-0.6195437115686802, -0.41996964974457623, 38.35374095632606, -208.84454836299108]
  metrics:
    stroke_amplitude_deg: 43.47251889983609
    mean_lift_N: 0.022743963331703306
    mean_lift_gf: 2.3192388156713357
    mean_drag_N: 0.01692719480473461
    lift_to_drag: 1.3436345238575338
    lift_coefficient: 1.394965153541251
    aero_power_W: 0.07715130285847717
    damping_power_W: 0.0021538038182190855
    input_power_W: 0.07929564648565171
    rotation_amplitude_deg: 67.8549920307708
    alpha_midstroke_deg: 24.955849824457786
    flip_phase_deg: -22.308177683856435
    flip_duration: 0.23025000000000004
    floquet_multipliers:
    - [0.15509517571457243, 0.4072385833052466]
    - [0.15509517571457243, -0.4072385833052466]
    - [0.014667701715660194, 0.0]
    - [1.6122527181525446e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011930277970879383}
  stable: true
  collocation_multipliers:
  - [0.15509517571457243, 0.4072385833052466]
  - [0.15509517571457243, -0.4072385833052466]
  - [0.014667701715660194, 0.0]
  - [1.6122527181525446e-05, 0.0]
  arclength: 52.73391708215353
  newton_iterations: 5
- parameter: 12.803328030668792
  frequency_hz: 12.8033280307
  initial_state: [-0.61839657154285, -0.4144045279746803, 38.134986508534105, -208.38025839428317]
  metrics:
    stroke_amplitude_deg: 43.322197843250684
    mean_lift_N: 0.022627098534775382
    mean_lift_gf: 2.3073219228559583
    mean_drag_N: 0.016872090612025138
    lift_to_drag: 1.3410963143268395
    lift_coefficient: 1.395322930404547
    aero_power_W: 0.07664202180516458
    damping_power_W: 0.002152390923529472
    input_power_W: 0.07879102637230727
    rotation_amplitude_deg: 67.84704609379578
    alpha_midstroke_deg: 24.918931188007498
    flip_phase_deg: -22.29388358142669
    flip_duration: 0.229
    floquet_multipliers:
    - [0.18845318020065974, 0.2930235640518489]
    - [0.18845318020065974, -0.2930235640518489]
    - [0.00023145138452780015, 0.0005764730507625585]
    - [0.00023145138452780015, -0.0005764730507625585]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.297896020266157e-05}
  stable: true
  collocation_multipliers:
  - [0.18845318020065974, 0.2930235640518489]
  - [0.18845318020065974, -0.2930235640518489]
  - [0.00023145138452780015, 0.0005764730507625585]
  - [0.00023145138452780015, -0.0005764730507625585]
  arclength: 52.77860054755164
  newton_iterations: 5
- parameter: 12.815304730753937
  frequency_hz: 12.8153047308
  initial_state: [-0.6169216328413929, -0.4069292016828273, 37.86217182121143, -207.813007143915]
  metrics:
    stroke_amplitude_deg: 43.132226556891474
    mean_lift_N: 0.02247593716505938
    mean_lift_gf: 2.2919077529084224
    mean_drag_N: 0.016801758697298677
    lift_to_drag: 1.3377133650105912
    lift_coefficient: 1.3956250302484776
    aero_power_W: 0.0760082007149096
    damping_power_W: 0.0021516031535048774
    input_power_W: 0.07815677042959732
    rotation_amplitude_deg: 67.8404187332922
    alpha_midstroke_deg: 24.899173661597143
    flip_phase_deg: -22.288449330567886
    flip_duration: 0.227
    floquet_multipliers:
    - [0.17565079690933588, 0.3492494727313333]
    - [0.17565079690933588, -0.3492494727313333]
    - [0.0010688450556575288, 0.0]
    - [0.00029924593327943216, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.88122334186666e-05}
  stable: true
  collocation_multipliers:
  - [0.17565079690933588, 0.3492494727313333]
  - [0.17565079690933588, -0.3492494727313333]
  - [0.0010688450556575288, 0.0]
  - [0.00029924593327943216, 0.0]
  arclength: 52.836689052569184
  newton_iterations: 5
- parameter: 12.829630566211454
  frequency_hz: 12.8296305662
  initial_state: [-0.6151640870521834, -0.39649455494469266, 37.53158116776029, -207.15291766817253]
  metrics:
    stroke_amplitude_deg: 42.90207848651444
    mean_lift_N: 0.022285098428333205
    mean_lift_gf: 2.2724476175180315
    mean_drag_N: 0.01671223011456846
    lift_to_drag: 1.3334604822672194
    lift_coefficient: 1.3955395848468206
    aero_power_W: 0.07524011779910869
    damping_power_W: 0.0021523162521868812
    input_power_W: 0.07738192421627203
    rotation_amplitude_deg: 67.83329631650908
    alpha_midstroke_deg: 24.91809416178002
    flip_phase_deg: -22.309716935410517
    flip_duration: 0.22450000000000003
    floquet_multipliers:
    - [0.17989870301280764, 0.34241148735617283]
    - [0.17989870301280764, -0.34241148735617283]
    - [-0.0005815323587888628, 7.253094029203857e-05]
    - [-0.0005815323587888628, -7.253094029203857e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.000135817700709613}
  stable: true
  collocation_multipliers:
  - [0.17989870301280764, 0.34241148735617283]
  - [0.17989870301280764, -0.34241148735617283]
  - [-0.0005815323587888628, 7.253094029203857e-05]
  - [-0.0005815323587888628, -7.253094029203857e-05]
  arclength: 52.91220410909199
  newton_iterations: 6
- parameter: 12.84252881616993
  frequency_hz: 12.8425288162
  initial_state: [-0.613722320159269, -0.38492367286770135, 37.22981636890309, -206.58422250979115]
  metrics:
    stroke_amplitude_deg: 42.69770513989199
    mean_lift_N: 0.022104940268735378
    mean_lift_gf: 2.254076597893815
    mean_drag_N: 0.016621486012858695
    lift_to_drag: 1.3299015654577804
    lift_coefficient: 1.3947351676640913
    aero_power_W: 0.07452807366183176
    damping_power_W: 0.0021543899720625013
    input_power_W: 0.0766702161560215
    rotation_amplitude_deg: 67.8264359306299
    alpha_midstroke_deg: 24.92072546423517
    flip_phase_deg: -22.367104588054048
    flip_duration: 0.22175000000000003
    floquet_multipliers:
    - [0.1979974860319236, 0.36456727444141734]
    - [0.1979974860319236, -0.36456727444141734]
    - [0.00022214826397291192, 0.0005335709721925309]
    - [0.00022214826397291192, -0.0005335709721925309]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015974231568401616}
  stable: true
  collocation_multipliers:
  - [0.1979974860319236, 0.36456727444141734]
  - [0.1979974860319236, -0.36456727444141734]
  - [0.00022214826397291192, 0.0005335709721925309]
  - [0.00022214826397291192, -0.0005335709721925309]
  arclength: 52.98771916561479
  newton_iterations: 5
- parameter: 12.85788788937943
  frequency_hz: 12.8578878894
  initial_state: [-0.6123167397478185, -0.3674082556669606, 36.86435445776956, -205.9396110182016]
  metrics:
    stroke_amplitude_deg: 42.46314726815649
    mean_lift_N: 0.02187950091533254
    mean_lift_gf: 2.2310881815230013
    mean_drag_N: 0.016496321245915175
    lift_to_drag: 1.3263260692592507
    lift_coefficient: 1.3924716217963822
    aero_power_W: 0.07364747305489597
    damping_power_W: 0.0021588422297961615
    input_power_W: 0.07580545125620265
    rotation_amplitude_deg: 67.81907780828887
    alpha_midstroke_deg: 24.98743735398125
    flip_phase_deg: -22.500491031825476
    flip_duration: 0.21850000000000003
    floquet_multipliers:
    - [0.23055389289043132, 0.33653611039071396]
    - [0.23055389289043132, -0.33653611039071396]
    - [0.017517412133364708, 0.0]
    - [2.0276820723658953e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.1397973037015578e-05}
  stable: true
  collocation_multipliers:
  - [0.23055389289043132, 0.33653611039071396]
  - [0.23055389289043132, -0.33653611039071396]
  - [0.017517412133364708, 0.0]
  - [2.0276820723658953e-05, 0.0]
  arclength: 53.085888739094436
  newton_iterations: 5
- parameter: 12.873445720755527
  frequency_hz: 12.8734457208
  initial_state: [-0.6111664871630006, -0.34093239713249035, 36.466409377644894, -205.3030778814323]
  metrics:
    stroke_amplitude_deg: 42.21809328489917
    mean_lift_N: 0.021604577261959374
    mean_lift_gf: 2.203053770855427
    mean_drag_N: 0.016333399354203915
    lift_to_drag: 1.3227238735455737
    lift_coefficient: 1.3876230369106934
    aero_power_W: 0.07267542094729881
    damping_power_W: 0.0021696983105247416
    input_power_W: 0.07484666300154302
    rotation_amplitude_deg: 67.81807345381593
    alpha_midstroke_deg: 24.992748381536742
    flip_phase_deg: -22.791260177829624
    flip_duration: 0.21375000000000002
    floquet_multipliers:
    - [0.26617822308444483, 0.0]
    - [0.1314717308224117, 0.170697572419447]
    - [0.1314717308224117, -0.170697572419447]
    - [5.168868465300519e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0625418122337402e-05}
  stable: true
  collocation_multipliers:
  - [0.26617822308444483, 0.0]
  - [0.1314717308224117, 0.170697572419447]
  - [0.1314717308224117, -0.170697572419447]
  - [5.168868465300519e-06, 0.0]
  arclength: 53.213509184617976
  newton_iterations: 6
- parameter: 12.882385146163424
  frequency_hz: 12.8823851462
  initial_state: [-0.6110179722745234, -0.3124566249443628, 36.19435144056597, -204.91160648802747]
  metrics:
    stroke_amplitude_deg: 42.07002705496527
    mean_lift_N: 0.02137960785248566
    mean_lift_gf: 2.1801132754289854
    mean_drag_N: 0.01618421132550227
    lift_to_drag: 1.3210163549209681
    lift_coefficient: 1.3809379515956377
    aero_power_W: 0.071991638369339
    damping_power_W: 0.0021843868269375505
    input_power_W: 0.0741748439012599
    rotation_amplitude_deg: 67.82319971728533
    alpha_midstroke_deg: 24.98878775418881
    flip_phase_deg: -23.190477471636463
    flip_duration: 0.20900000000000002
    floquet_multipliers:
    - [0.5547208849788784, 0.0]
    - [0.02678180365465365, 0.24449214975688266]
    - [0.02678180365465365, -0.24449214975688266]
    - [2.2067787723622792e-06, 0.0]
    stable: true
    periodicity_residual: 0.0001671872712972456
  verification: {status: verified, energy_balance_error: -1.592581735957972e-05}
  stable: true
  collocation_multipliers:
  - [1.140826116781977, 0.0]
  - [0.04906205883817549, 0.22361467131439403]
  - [0.04906205883817549, -0.22361467131439403]
  - [1.2464430738689088e-06, 0.0]
  arclength: 53.341129630141516
  newton_iterations: 6
- parameter: 12.886293969520924
  frequency_hz: 12.8862939695
  initial_state: [-0.6118433933514342, -0.28088006239971186, 36.01700111076016, -204.65006295023034]
  metrics:
    stroke_amplitude_deg: 42.00440074797248
    mean_lift_N: 0.02119387562645158
    mean_lift_gf: 2.161173859213042
    mean_drag_N: 0.016039211356180062
    lift_to_drag: 1.3213789104590468
    lift_coefficient: 1.3723892167997673
    aero_power_W: 0.07152758794932942
    damping_power_W: 0.002201982206845626
    input_power_W: 0.07373148717435904
    rotation_amplitude_deg: 67.8338721749128
    alpha_midstroke_deg: 25.079083184572884
    flip_phase_deg: -23.698743926387536
    flip_duration: 0.20425000000000001
    floquet_multipliers:
    - [1.7884566152581622, 0.0]
    - [0.02127794917145461, 0.273871486398326]
    - [0.02127794917145461, -0.273871486398326]
    - [5.830407385205675e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5999993455385678e-05}
  stable: false
  collocation_multipliers:
  - [1.7884566152581622, 0.0]
  - [0.02127794917145461, 0.273871486398326]
  - [0.02127794917145461, -0.273871486398326]
  - [5.830407385205675e-07, 0.0]
  arclength: 53.468750075665056
  newton_iterations: 6
- parameter: 12.884906364401495
  frequency_hz: 12.8849063644
  initial_state: [-0.613534501483841, -0.24749144869449657, 35.93975741376424, -204.47399077560854]
  metrics:
    stroke_amplitude_deg: 42.01955453953604
    mean_lift_N: 0.021050789123927504
    mean_lift_gf: 2.1465830965648314
    mean_drag_N: 0.01590519660730433
    lift_to_drag: 1.323516435770439
    lift_coefficient: 1.3624341791068464
    aero_power_W: 0.07130537860393983
    damping_power_W: 0.0022216541118661253
    input_power_W: 0.07353238814466802
    rotation_amplitude_deg: 67.84703054030467
    alpha_midstroke_deg: 25.165445916039495
    flip_phase_deg: -24.29533281768007
    flip_duration: 0.19975
    floquet_multipliers:
    - [1.5975779638960046, 0.0]
    - [-0.0026090056068299866, 0.3591070603692983]
    - [-0.0026090056068299866, -0.3591070603692983]
    - [4.24512651145069e-07, 0.0]
    stable: false
    periodicity_residual: 0.002384581374277045
  verification: {status: verified, energy_balance_error: 7.283088441959578e-05}
  stable: false
  collocation_multipliers:
  - [0.4550825030586607, 0.0]
  - [-0.17469238210732313, 0.41111762622964126]
  - [-0.17469238210732313, -0.41111762622964126]
  - [9.74191750992356e-07, 0.0]
  arclength: 53.5963705211886
  newton_iterations: 6
- parameter: 13.012526809925033
  frequency_hz: 13.0125268099
  initial_state: [-0.5952183456497436, -0.13213665228611554, 33.89174054729858, -195.9738951503752]
  metrics:
    stroke_amplitude_deg: 40.26367645793577
    mean_lift_N: 0.0197580561818232
    mean_lift_gf: 2.0147610225533894
    mean_drag_N: 0.015270409271658843
    lift_to_drag: 1.293878626979122
    lift_coefficient: 1.365547015411226
    aero_power_W: 0.06731646875431366
    damping_power_W: 0.0021828863050099385
    input_power_W: 0.0694988308755691
    rotation_amplitude_deg: 67.80021317401052
    alpha_midstroke_deg: 30.115170763698156
    flip_phase_deg: -26.000075774049495
    flip_duration: 0.22400000000000003
    floquet_multipliers:
    - [0.051964289589350995, 0.5218240348143319]
    - [0.051964289589350995, -0.5218240348143319]
    - [0.030704403937475654, 0.0]
    - [1.9821777227526454e-05, 0.0]
    stable: true
    periodicity_residual: 2.89950017729929e-05
  verification: {status: verified, energy_balance_error: -7.542339171627758e-06}
  stable: true
  collocation_multipliers:
  - [-0.01880264467494644, 0.5522662560477133]
  - [-0.01880264467494644, -0.5522662560477133]
  - [0.033372425231417625, 0.0]
  - [1.607881714372047e-05, 0.0]
  arclength: 53.72399096671214
  newton_iterations: 3
- parameter: 13.051154272143913
  frequency_hz: 13.0511542721
  initial_state: [-0.5887702555595953, -0.13548837886802756, 33.347371801389826, -194.28752622871016]
  metrics:
    stroke_amplitude_deg: 39.75237874714196
    mean_lift_N: 0.019510141944754835
    mean_lift_gf: 1.9894808058567233
    mean_drag_N: 0.015208537970348601
    lift_to_drag: 1.282841387041468
    lift_coefficient: 1.375146318529283
    aero_power_W: 0.06620439606847184
    damping_power_W: 0.00215798062987658
    input_power_W: 0.06836523982711903
    rotation_amplitude_deg: 67.76793690586013
    alpha_midstroke_deg: 30.625951017253335
    flip_phase_deg: -25.749136469273218
    flip_duration: 0.3355000000000001
    floquet_multipliers:
    - [0.1259294646345531, 0.4833115724102696]
    - [0.1259294646345531, -0.4833115724102696]
    - [0.02682224100417747, 0.0]
    - [2.8142189074085777e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.187989068503895e-05}
  stable: true
  collocation_multipliers:
  - [0.1259294646345531, 0.4833115724102696]
  - [0.1259294646345531, -0.4833115724102696]
  - [0.02682224100417747, 0.0]
  - [2.8142189074085777e-05, 0.0]
  arclength: 53.80694425630244
  newton_iterations: 5
- parameter: 13.10315886883957
  frequency_hz: 13.1031588688
  initial_state: [-0.5803425142589342, -0.14007124977209728, 32.628364453662655, -192.07785891823153]
  metrics:
    stroke_amplitude_deg: 39.08231104498126
    mean_lift_N: 0.01918040128057268
    mean_lift_gf: 1.9558566157222577
    mean_drag_N: 0.015121855621164925
    lift_to_drag: 1.2683893935429005
    lift_coefficient: 1.3875791747151232
    aero_power_W: 0.06473218678327385
    damping_power_W: 0.0021261581352991074
    input_power_W: 0.06686536767403546
    rotation_amplitude_deg: 67.72989014179042
    alpha_midstroke_deg: 31.332802563803106
    flip_phase_deg: -25.399285477744233
    flip_duration: 0.33199999999999996
    floquet_multipliers:
    - [0.05625163033208126, 0.5037658916471799]
    - [0.05625163033208126, -0.5037658916471799]
    - [0.03853742610074684, 0.0]
    - [2.100326361404717e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010502829352174925}
  stable: true
  collocation_multipliers:
  - [0.05625163033208126, 0.5037658916471799]
  - [0.05625163033208126, -0.5037658916471799]
  - [0.03853742610074684, 0.0]
  - [2.100326361404717e-05, 0.0]
  arclength: 53.914783532769825
  newton_iterations: 6
- parameter: 13.156196632802153
  frequency_hz: 13.1561966328
  initial_state: [-0.5719085638168554, -0.14513658763832518, 31.914382033206994, -189.8960098517913]
  metrics:
    stroke_amplitude_deg: 38.414764537097454
    mean_lift_N: 0.01884740178754698
    mean_lift_gf: 1.921900117527084
    mean_drag_N: 0.015033059089713122
    lift_to_drag: 1.2537303069901422
    lift_coefficient: 1.3999321820742108
    aero_power_W: 0.06327114331278863
    damping_power_W: 0.0020956522764345974
    input_power_W: 0.06537081248034282
    rotation_amplitude_deg: 67.69130549177966
    alpha_midstroke_deg: 31.962390790243166
    flip_phase_deg: -25.027876677614714
    flip_duration: 0.32825
    floquet_multipliers:
    - [-0.022819227767028535, 0.5185461457413968]
    - [-0.022819227767028535, -0.5185461457413968]
    - [0.05565879141057283, 0.0]
    - [1.554859677153486e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.144777718345966e-05}
  stable: true
  collocation_multipliers:
  - [-0.022819227767028535, 0.5185461457413968]
  - [-0.022819227767028535, -0.5185461457413968]
  - [0.05565879141057283, 0.0]
  - [1.554859677153486e-05, 0.0]
  arclength: 54.02262280923721
  newton_iterations: 6
- parameter: 13.210026924816768
  frequency_hz: 13.2100269248
  initial_state: [-0.5636512400373838, -0.14975219273033405, 31.203740975725125, -187.7439041579569]
  metrics:
    stroke_amplitude_deg: 37.75779321454258
    mean_lift_N: 0.018512674715766696
    mean_lift_gf: 1.8877674553253858
    mean_drag_N: 0.014937168106697207
    lift_to_drag: 1.239369777693429
    lift_coefficient: 1.4117608315391823
    aero_power_W: 0.061811052461543954
    damping_power_W: 0.002066965270978293
    input_power_W: 0.06388063498390376
    rotation_amplitude_deg: 67.65336314054231
    alpha_midstroke_deg: 32.648559668667964
    flip_phase_deg: -24.649271665755307
    flip_duration: 0.32475000000000004
    floquet_multipliers:
    - [-0.001014931218194251, 0.5044402119321507]
    - [-0.001014931218194251, -0.5044402119321507]
    - [0.05458932533205792, 0.0]
    - [1.9161427806122092e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.097096690050593e-05}
  stable: true
  collocation_multipliers:
  - [-0.001014931218194251, 0.5044402119321507]
  - [-0.001014931218194251, -0.5044402119321507]
  - [0.05458932533205792, 0.0]
  - [1.9161427806122092e-05, 0.0]
  arclength: 54.1304620857046
  newton_iterations: 5
- parameter: 13.284471617565918
  frequency_hz: 13.2844716176
  initial_state: [-0.5526539373990706, -0.1551418259698108, 30.245096270636353, -184.87140930263058]
  metrics:
    stroke_amplitude_deg: 36.8795533246123
    mean_lift_N: 0.01805452833237261
    mean_lift_gf: 1.8410495258189707
    mean_drag_N: 0.014796537151728474
    lift_to_drag: 1.2201860575373575
    lift_coefficient: 1.4270488602875957
    aero_power_W: 0.05983380216372833
    damping_power_W: 0.0020311628526986513
    input_power_W: 0.061865353488066765
    rotation_amplitude_deg: 67.6029149126878
    alpha_midstroke_deg: 33.482831228466814
    flip_phase_deg: -24.130936599405132
    flip_duration: 0.31925
    floquet_multipliers:
    - [-0.046398695986075836, 0.5044298544915484]
    - [-0.046398695986075836, -0.5044298544915484]
    - [0.06657200966899082, 0.0]
    - [1.7717785761926076e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.279308496333472e-06}
  stable: true
  collocation_multipliers:
  - [-0.046398695986075836, 0.5044298544915484]
  - [-0.046398695986075836, -0.5044298544915484]
  - [0.06657200966899082, 0.0]
  - [1.7717785761926076e-05, 0.0]
  arclength: 54.270653145112206
  newton_iterations: 8
- parameter: 13.325207614306168
  frequency_hz: 13.3252076143
  initial_state: [-0.5468636518607729, -0.15730590912047032, 29.730935826284625, -183.34927248373063]
  metrics:
    stroke_amplitude_deg: 36.414257802333786
    mean_lift_N: 0.017805769513811666
    mean_lift_gf: 1.8156831857781879
    mean_drag_N: 0.014714697479070685
    lift_to_drag: 1.2100669782126028
    lift_coefficient: 1.4347704541572883
    aero_power_W: 0.05876821657352205
    damping_power_W: 0.0020135448083412793
    input_power_W: 0.06078259979786225
    rotation_amplitude_deg: 67.57510759026398
    alpha_midstroke_deg: 33.93732879287642
    flip_phase_deg: -23.856378854483044
    flip_duration: 0.31625000000000003
    floquet_multipliers:
    - [-0.020626659217270485, 0.49555299906090866]
    - [-0.020626659217270485, -0.49555299906090866]
    - [0.05873912535143982, 0.0]
    - [2.2917721218621284e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3793684404906993e-05}
  stable: true
  collocation_multipliers:
  - [-0.020626659217270485, 0.49555299906090866]
  - [-0.020626659217270485, -0.49555299906090866]
  - [0.05873912535143982, 0.0]
  - [2.2917721218621284e-05, 0.0]
  arclength: 54.354767780756774
  newton_iterations: 5
- parameter: 13.380027343659112
  frequency_hz: 13.3800273437
  initial_state: [-0.5392434934723539, -0.15951738305450175, 29.052412015385524, -181.3606241838114]
  metrics:
    stroke_amplitude_deg: 35.80171487313916
    mean_lift_N: 0.01747300742862315
    mean_lift_gf: 1.7817508964450806
    mean_drag_N: 0.014601257685188978
    lift_to_drag: 1.1966782454875224
    lift_coefficient: 1.444636461064132
    aero_power_W: 0.05735946820105479
    damping_power_W: 0.0019921240973107958
    input_power_W: 0.05935025015377648
    rotation_amplitude_deg: 67.54090791549093
    alpha_midstroke_deg: 34.52263278004333
    flip_phase_deg: -23.498065243730814
    flip_duration: 0.31200000000000006
    floquet_multipliers:
    - [0.034814489157659285, 0.46818562076106357]
    - [0.034814489157659285, -0.46818562076106357]
    - [0.042842902691781565, 0.0]
    - [3.894357397510178e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.2613966843072202e-05}
  stable: true
  collocation_multipliers:
  - [0.034814489157659285, 0.46818562076106357]
  - [0.034814489157659285, -0.46818562076106357]
  - [0.042842902691781565, 0.0]
  - [3.894357397510178e-05, 0.0]
  arclength: 54.464116807094705
  newton_iterations: 6
- parameter: 13.433907337049291
  frequency_hz: 13.433907337
  initial_state: [-0.5320194687847228, -0.16033862908462454, 28.396948554222384, -179.47067474533912]
  metrics:
    stroke_amplitude_deg: 35.2171978965798
    mean_lift_N: 0.017147367345243365
    mean_lift_gf: 1.7485448491832956
    mean_drag_N: 0.014483047384044436
    lift_to_drag: 1.1839612818041412
    lift_coefficient: 1.4534353898824015
    aero_power_W: 0.0559925774390337
    damping_power_W: 0.0019737536914050504
    input_power_W: 0.05796421021444921
    rotation_amplitude_deg: 67.50849694732183
    alpha_midstroke_deg: 35.083741291260324
    flip_phase_deg: -23.168945645864806
    flip_duration: 0.30750000000000005
    floquet_multipliers:
    - [-0.07369587129635893, 0.49571282032161434]
    - [-0.07369587129635893, -0.49571282032161434]
    - [0.0695075756276254, 0.0]
    - [2.3831540171292437e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.659009553814552e-05}
  stable: true
  collocation_multipliers:
  - [-0.07369587129635893, 0.49571282032161434]
  - [-0.07369587129635893, -0.49571282032161434]
  - [0.0695075756276254, 0.0]
  - [2.3831540171292437e-05, 0.0]
  arclength: 54.573465833432635
  newton_iterations: 6
- parameter: 13.487929710752114
  frequency_hz: 13.4879297108
  initial_state: [-0.5250324541693536, -0.15954578609798667, 27.749298415965697, -177.6407287466801]
  metrics:
    stroke_amplitude_deg: 34.647488114221396
    mean_lift_N: 0.016820927267327417
    mean_lift_gf: 1.7152572251816285
    mean_drag_N: 0.01435673400343446
    lift_to_drag: 1.1716402395770142
    lift_coefficient: 1.4612630647136755
    aero_power_W: 0.05463434694264915
    damping_power_W: 0.001958118637715501
    input_power_W: 0.05659198113448162
    rotation_amplitude_deg: 67.47835881796027
    alpha_midstroke_deg: 35.6921106967723
    flip_phase_deg: -22.86949554985511
    flip_duration: 0.30325
    floquet_multipliers:
    - [0.04084477765391729, 0.44852326242244994]
    - [0.04084477765391729, -0.44852326242244994]
    - [0.026712762717829942, 0.0]
    - [8.371717187928752e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.56032733465524e-06}
  stable: true
  collocation_multipliers:
  - [0.04084477765391729, 0.44852326242244994]
  - [0.04084477765391729, -0.44852326242244994]
  - [0.026712762717829942, 0.0]
  - [8.371717187928752e-05, 0.0]
  arclength: 54.682814859770566
  newton_iterations: 6
- parameter: 13.539905714297653
  frequency_hz: 13.5399057143
  initial_state: [-0.5184643165975519, -0.15743282716143936, 27.13725434457932, -175.94826913398316]
  metrics:
    stroke_amplitude_deg: 34.11115213354515
    mean_lift_N: 0.016505985260780873
    mean_lift_gf: 1.6831420781592974
    mean_drag_N: 0.014230530980788435
    lift_to_drag: 1.1598994642620404
    lift_coefficient: 1.4680132221293287
    aero_power_W: 0.053348855262641534
    damping_power_W: 0.0019459239670669007
    input_power_W: 0.055291224545636654
    rotation_amplitude_deg: 67.44934099430434
    alpha_midstroke_deg: 36.223002597537395
    flip_phase_deg: -22.612150622410145
    flip_duration: 0.29850000000000004
    floquet_multipliers:
    - [0.0025327847882884377, 0.4598315261725539]
    - [0.0025327847882884377, -0.4598315261725539]
    - [0.03267772999828895, 0.0]
    - [7.310461759338808e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.429020339108271e-05}
  stable: true
  collocation_multipliers:
  - [0.0025327847882884377, 0.4598315261725539]
  - [0.0025327847882884377, -0.4598315261725539]
  - [0.03267772999828895, 0.0]
  - [7.310461759338808e-05, 0.0]
  arclength: 54.7921638861085
  newton_iterations: 6
- parameter: 13.59035715204096
  frequency_hz: 13.590357152
  initial_state: [-0.5123865963913997, -0.15312680962233502, 26.54720984237569, -174.36212725967084]
  metrics:
    stroke_amplitude_deg: 33.60710387549175
    mean_lift_N: 0.016199084944758704
    mean_lift_gf: 1.6518469553577118
    mean_drag_N: 0.014097613770572642
    lift_to_drag: 1.1490657361157584
    lift_coefficient: 1.4732591163584619
    aero_power_W: 0.052098787263113136
    damping_power_W: 0.0019366980993202874
    input_power_W: 0.05403731485613083
    rotation_amplitude_deg: 67.42277125152322
    alpha_midstroke_deg: 36.72138360515094
    flip_phase_deg: -22.408921456307908
    flip_duration: 0.29425
    floquet_multipliers:
    - [-0.03577099021143161, 0.4751461944756077]
    - [-0.03577099021143161, -0.4751461944756077]
    - [0.032664706533904284, 0.0]
    - [7.61514267219279e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.3856117800752276e-05}
  stable: true
  collocation_multipliers:
  - [-0.03577099021143161, 0.4751461944756077]
  - [-0.03577099021143161, -0.4751461944756077]
  - [0.032664706533904284, 0.0]
  - [7.61514267219279e-05, 0.0]
  arclength: 54.90151291244643
  newton_iterations: 7
- parameter: 13.618086090378464
  frequency_hz: 13.6180860904
  initial_state: [-0.50908040785944, -0.15003951359584702, 26.226312214494303, -173.51861071458933]
  metrics:
    stroke_amplitude_deg: 33.33301519809985
    mean_lift_N: 0.016028261434111454
    mean_lift_gf: 1.6344278050212309
    mean_drag_N: 0.014022558117433807
    lift_to_drag: 1.143034052694281
    lift_coefficient: 1.4757664649687094
    aero_power_W: 0.051419881862914414
    damping_power_W: 0.0019330188939573462
    input_power_W: 0.053353292561564444
    rotation_amplitude_deg: 67.40979676554734
    alpha_midstroke_deg: 37.03440843155702
    flip_phase_deg: -22.31587331358491
    flip_duration: 0.29125
    floquet_multipliers:
    - [-0.030685587340327836, 0.4700671574509757]
    - [-0.030685587340327836, -0.4700671574509757]
    - [0.027630690297997477, 0.0]
    - [9.903422027764867e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.343589755625425e-06}
  stable: true
  collocation_multipliers:
  - [-0.030685587340327836, 0.4700671574509757]
  - [-0.030685587340327836, -0.4700671574509757]
  - [0.027630690297997477, 0.0]
  - [9.903422027764867e-05, 0.0]
  arclength: 54.96712232824919
  newton_iterations: 5
- parameter: 13.654023922010024
  frequency_hz: 13.654023922
  initial_state: [-0.504911600867295, -0.14476905761249156, 25.81080803729179, -172.45033555046552]
  metrics:
    stroke_amplitude_deg: 32.983874180804456
    mean_lift_N: 0.015804557032441408
    mean_lift_gf: 1.6116163044914835
    mean_drag_N: 0.013919917058696055
    lift_to_drag: 1.1353916094326135
    lift_coefficient: 1.478326118970308
    aero_power_W: 0.050537663412535946
    damping_power_W: 0.0019296941282184225
    input_power_W: 0.05246764202213296
    rotation_amplitude_deg: 67.39323345890385
    alpha_midstroke_deg: 37.40745170847765
    flip_phase_deg: -22.22401985940092
    flip_duration: 0.28775
    floquet_multipliers:
    - [0.005350286368818034, 0.4436550719597377]
    - [0.005350286368818034, -0.4436550719597377]
    - [0.012479501019219245, 0.0]
    - [0.0002648665235144247, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.422034755595872e-06}
  stable: true
  collocation_multipliers:
  - [0.005350286368818034, 0.4436550719597377]
  - [0.005350286368818034, -0.4436550719597377]
  - [0.012479501019219245, 0.0]
  - [0.0002648665235144247, 0.0]
  arclength: 55.05241456879278
  newton_iterations: 6
- parameter: 13.688262635370265
  frequency_hz: 13.6882626354
  initial_state: [-0.5010717616862601, -0.13820828527187143, 25.414307690577417, -171.4569245662205]
  metrics:
    stroke_amplitude_deg: 32.65779503298101
    mean_lift_N: 0.015588176801361856
    mean_lift_gf: 1.5895516615115106
    mean_drag_N: 0.01381578175570531
    lift_to_drag: 1.1282877130658657
    lift_coefficient: 1.4799175395597337
    aero_power_W: 0.04969245734530854
    damping_power_W: 0.0019281015162932965
    input_power_W: 0.051623310035500566
    rotation_amplitude_deg: 67.37920253702424
    alpha_midstroke_deg: 37.79937566376901
    flip_phase_deg: -22.17185149444095
    flip_duration: 0.28425
    floquet_multipliers:
    - [0.004979368460525158, 0.4385111751203119]
    - [0.004979368460525158, -0.4385111751203119]
    - [0.00909549143430993, 0.0]
    - [0.0004139130453650285, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.3293248666869e-05}
  stable: true
  collocation_multipliers:
  - [0.004979368460525158, 0.4385111751203119]
  - [0.004979368460525158, -0.4385111751203119]
  - [0.00909549143430993, 0.0]
  - [0.0004139130453650285, 0.0]
  arclength: 55.137706809336365
  newton_iterations: 6
- parameter: 13.721043368490704
  frequency_hz: 13.7210433685
  initial_state: [-0.49742261025397144, -0.1305690666886373, 25.035362270113172, -170.53265185516767]
  metrics:
    stroke_amplitude_deg: 32.347204993549404
    mean_lift_N: 0.015375572928419335
    mean_lift_gf: 1.5678720998933717
    mean_drag_N: 0.013712170420558188
    lift_to_drag: 1.1213084768380113
    lift_coefficient: 1.480798899780939
    aero_power_W: 0.04888764393557736
    damping_power_W: 0.0019285348419389387
    input_power_W: 0.05081507806348676
    rotation_amplitude_deg: 67.36661492929385
    alpha_midstroke_deg: 38.15048363090548
    flip_phase_deg: -22.157697040593877
    flip_duration: 0.2805
    floquet_multipliers:
    - [-0.012109805766021234, 0.45061572454033133]
    - [-0.012109805766021234, -0.45061572454033133]
    - [0.0032783905836173844, 0.0]
    - [0.0011720832704706118, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.166116970570096e-05}
  stable: true
  collocation_multipliers:
  - [-0.012109805766021234, 0.45061572454033133]
  - [-0.012109805766021234, -0.45061572454033133]
  - [0.0032783905836173844, 0.0]
  - [0.0011720832704706118, 0.0]
  arclength: 55.22299904987995
  newton_iterations: 6
- parameter: 13.751887699646355
  frequency_hz: 13.7518876996
  initial_state: [-0.49413213625055735, -0.12132678868865528, 24.673633999038987, -169.67415048559388]
  metrics:
    stroke_amplitude_deg: 32.06059119109822
    mean_lift_N: 0.015169628450397439
    mean_lift_gf: 1.5468716075721514
    mean_drag_N: 0.01360610562507601
    lift_to_drag: 1.1149133240917857
    lift_coefficient: 1.4805389175658827
    aero_power_W: 0.04811701209511963
    damping_power_W: 0.0019306911041910583
    input_power_W: 0.050046228703068824
    rotation_amplitude_deg: 67.3561249456718
    alpha_midstroke_deg: 38.51706805365735
    flip_phase_deg: -22.191194998655234
    flip_duration: 0.27675000000000005
    floquet_multipliers:
    - [0.025822235345554674, 0.3908848317427492]
    - [0.025822235345554674, -0.3908848317427492]
    - [-0.002216342124322654, 0.0006740761515879808]
    - [-0.002216342124322654, -0.0006740761515879808]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.9462684403480612e-05}
  stable: true
  collocation_multipliers:
  - [0.025822235345554674, 0.3908848317427492]
  - [0.025822235345554674, -0.3908848317427492]
  - [-0.002216342124322654, 0.0006740761515879808]
  - [-0.002216342124322654, -0.0006740761515879808]
  arclength: 55.30829129042354
  newton_iterations: 6
- parameter: 13.780318105246868
  frequency_hz: 13.7803181052
  initial_state: [-0.4912214122110457, -0.11073252171817675, 24.334432637548062, -168.88749605116084]
  metrics:
    stroke_amplitude_deg: 31.800817876616975
    mean_lift_N: 0.014973238449646343
    mean_lift_gf: 1.5268454007888874
    mean_drag_N: 0.013499604524207596
    lift_to_drag: 1.109161266376079
    lift_coefficient: 1.4792216235516775
    aero_power_W: 0.04739341887583518
    damping_power_W: 0.001934359345380103
    input_power_W: 0.04932872033272799
    rotation_amplitude_deg: 67.34627451436195
    alpha_midstroke_deg: 38.82083555854607
    flip_phase_deg: -22.270496168068643
    flip_duration: 0.273
    floquet_multipliers:
    - [-0.0031848747705119085, 0.43781362871125795]
    - [-0.0031848747705119085, -0.43781362871125795]
    - [-0.0018442048287423366, 0.0011211755033817303]
    - [-0.0018442048287423366, -0.0011211755033817303]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9098640839473862e-05}
  stable: true
  collocation_multipliers:
  - [-0.0031848747705119085, 0.43781362871125795]
  - [-0.0031848747705119085, -0.43781362871125795]
  - [-0.0018442048287423366, 0.0011211755033817303]
  - [-0.0018442048287423366, -0.0011211755033817303]
  arclength: 55.39358353096713
  newton_iterations: 7
- parameter: 13.795795085246437
  frequency_hz: 13.7957950852
  initial_state: [-0.4896556801996703, -0.1039993124827691, 24.147299951117468, -168.46113686413034]
  metrics:
    stroke_amplitude_deg: 31.659536996174737
    mean_lift_N: 0.014862092897183661
    mean_lift_gf: 1.515511708604229
    mean_drag_N: 0.013438655204037109
    lift_to_drag: 1.1059211410319492
    lift_coefficient: 1.4780528196884501
    aero_power_W: 0.046997112400153127
    damping_power_W: 0.0019373724319719978
    input_power_W: 0.04893391404602709
    rotation_amplitude_deg: 67.34188415646578
    alpha_midstroke_deg: 39.034475917618224
    flip_phase_deg: -22.33780899929683
    flip_duration: 0.271
    floquet_multipliers:
    - [-0.006611079738315845, 0.45499098241479907]
    - [-0.006611079738315845, -0.45499098241479907]
    - [-0.0020887157078539496, 0.00045364248975327274]
    - [-0.0020887157078539496, -0.00045364248975327274]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.1664427609460452e-05}
  stable: true
  collocation_multipliers:
  - [-0.006611079738315845, 0.45499098241479907]
  - [-0.006611079738315845, -0.45499098241479907]
  - [-0.0020887157078539496, 0.00045364248975327274]
  - [-0.0020887157078539496, -0.00045364248975327274]
  arclength: 55.44475887529328
  newton_iterations: 4
- parameter: 13.814996836680006
  frequency_hz: 13.8149968367
  initial_state: [-0.48780401050289063, -0.0942182546723473, 23.90909682609719, -167.92283283502363]
  metrics:
    stroke_amplitude_deg: 31.48700900826263
    mean_lift_N: 0.014719528229966635
    mean_lift_gf: 1.5009741583483285
    mean_drag_N: 0.013356695961346822
    lift_to_drag: 1.102033637103348
    lift_coefficient: 1.4758494764218226
    aero_power_W: 0.04649223744745121
    damping_power_W: 0.001942010180639811
    input_power_W: 0.048435037454610974
    rotation_amplitude_deg: 67.33683038420156
    alpha_midstroke_deg: 39.266197778607264
    flip_phase_deg: -22.453120030479358
    flip_duration: 0.268
    floquet_multipliers:
    - [0.01121404947093646, 0.4159909808319405]
    - [0.01121404947093646, -0.4159909808319405]
    - [-0.0011449401673464346, 0.0021263278257082014]
    - [-0.0011449401673464346, -0.0021263278257082014]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.630692493417675e-05}
  stable: true
  collocation_multipliers:
  - [0.01121404947093646, 0.4159909808319405]
  - [0.01121404947093646, -0.4159909808319405]
  - [-0.0011449401673464346, 0.0021263278257082014]
  - [-0.0011449401673464346, -0.0021263278257082014]
  arclength: 55.51128682291728
  newton_iterations: 4
- parameter: 13.837975465361266
  frequency_hz: 13.8379754654
  initial_state: [-0.48565882925308257, -0.08006341156345767, 23.614682563793664, -167.26237008924548]
  metrics:
    stroke_amplitude_deg: 31.281111246022956
    mean_lift_N: 0.01453854974151666
    mean_lift_gf: 1.4825194884610606
    mean_drag_N: 0.013249586831064069
    lift_to_drag: 1.097283253197796
    lift_coefficient: 1.472055552631293
    aero_power_W: 0.0458741432324863
    damping_power_W: 0.0019495952009988638
    input_power_W: 0.04782356522654108
    rotation_amplitude_deg: 67.33279483298763
    alpha_midstroke_deg: 39.57032810569687
    flip_phase_deg: -22.64959896620178
    flip_duration: 0.26425000000000004
    floquet_multipliers:
    - [0.019723947351010143, 0.39218997590743976]
    - [0.019723947351010143, -0.39218997590743976]
    - [0.0077356269797360854, 0.0]
    - [0.0009087487411008965, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.6217907063294252e-06}
  stable: true
  collocation_multipliers:
  - [0.019723947351010143, 0.39218997590743976]
  - [0.019723947351010143, -0.39218997590743976]
  - [0.0077356269797360854, 0.0]
  - [0.0009087487411008965, 0.0]
  arclength: 55.597773154828474
  newton_iterations: 6
- parameter: 13.857882270193818
  frequency_hz: 13.8578822702
  initial_state: [-0.48393323341687416, -0.06450996257624045, 23.344529414800437, -166.65175192640922]
  metrics:
    stroke_amplitude_deg: 31.104761941936157
    mean_lift_N: 0.014368620747586984
    mean_lift_gf: 1.4651915534445488
    mean_drag_N: 0.013143609679107842
    lift_to_drag: 1.093202027326354
    lift_coefficient: 1.4671690416598535
    aero_power_W: 0.045313079348378096
    damping_power_W: 0.00195845005722565
    input_power_W: 0.04727132539859308
    rotation_amplitude_deg: 67.32947915272379
    alpha_midstroke_deg: 39.87521992955898
    flip_phase_deg: -22.895094391819352
    flip_duration: 0.26025
    floquet_multipliers:
    - [0.013387097476287697, 0.336308548856526]
    - [0.013387097476287697, -0.336308548856526]
    - [0.05025479662249213, 0.0]
    - [0.0002065608134731743, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.31566089903491e-06}
  stable: true
  collocation_multipliers:
  - [0.013387097476287697, 0.336308548856526]
  - [0.013387097476287697, -0.336308548856526]
  - [0.05025479662249213, 0.0]
  - [0.0002065608134731743, 0.0]
  arclength: 55.68425948673967
  newton_iterations: 6
- parameter: 13.866348561752128
  frequency_hz: 13.8663485618
  initial_state: [-0.4832479923415919, -0.056596236048678174, 23.22342187165047, -166.37325278952795]
  metrics:
    stroke_amplitude_deg: 31.0302946987366
    mean_lift_N: 0.01429106603207262
    mean_lift_gf: 1.45728317336426
    mean_drag_N: 0.013093409138513378
    lift_to_drag: 1.0914702107670657
    lift_coefficient: 1.4644723311800314
    aero_power_W: 0.04506450772085829
    damping_power_W: 0.00196309153152208
    input_power_W: 0.04702747805451225
    rotation_amplitude_deg: 67.32943535677141
    alpha_midstroke_deg: 39.984871793069836
    flip_phase_deg: -23.029209346366304
    flip_duration: 0.25875000000000004
    floquet_multipliers:
    - [0.010965841002273928, 0.33687824735697275]
    - [0.010965841002273928, -0.33687824735697275]
    - [0.06173545346968202, 0.0]
    - [0.0001734874643172511, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.5771713290571728e-06}
  stable: true
  collocation_multipliers:
  - [0.010965841002273928, 0.33687824735697275]
  - [0.010965841002273928, -0.33687824735697275]
  - [0.06173545346968202, 0.0]
  - [0.0001734874643172511, 0.0]
  arclength: 55.72750265269527
  newton_iterations: 4
- parameter: 13.876450657373885
  frequency_hz: 13.8764506574
  initial_state: [-0.48249169350285986, -0.04575227005139109, 23.071692628337363, -166.01621291991216]
  metrics:
    stroke_amplitude_deg: 30.94235447712739
    mean_lift_N: 0.014192994085342987
    mean_lift_gf: 1.4472826179524085
    mean_drag_N: 0.013027699507536843
    lift_to_drag: 1.0894474559481506
    lift_coefficient: 1.4605723919360971
    aero_power_W: 0.044755684811437026
    damping_power_W: 0.0019694616716233655
    input_power_W: 0.046726377596794946
    rotation_amplitude_deg: 67.32928289989655
    alpha_midstroke_deg: 40.15285805891936
    flip_phase_deg: -23.22059292091263
    flip_duration: 0.25625
    floquet_multipliers:
    - [-0.01204674017826983, 0.3040045928369033]
    - [-0.01204674017826983, -0.3040045928369033]
    - [0.12687020663556464, 0.0]
    - [0.00010719561814098002, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6347296706338596e-05}
  stable: true
  collocation_multipliers:
  - [-0.01204674017826983, 0.3040045928369033]
  - [-0.01204674017826983, -0.3040045928369033]
  - [0.12687020663556464, 0.0]
  - [0.00010719561814098002, 0.0]
  arclength: 55.78371876843755
  newton_iterations: 5
- parameter: 13.887847958264373
  frequency_hz: 13.8878479583
  initial_state: [-0.48171813984841594, -0.030713308957010497, 22.886582985784397, -165.5638481582102]
  metrics:
    stroke_amplitude_deg: 30.84280056081402
    mean_lift_N: 0.014070003056044847
    mean_lift_gf: 1.4347410232897928
    mean_drag_N: 0.012943108700619122
    lift_to_drag: 1.087065200601446
    lift_coefficient: 1.4548869392852313
    aero_power_W: 0.044388221294582544
    damping_power_W: 0.0019786158015825976
    input_power_W: 0.046366878350197815
    rotation_amplitude_deg: 67.32980022055898
    alpha_midstroke_deg: 40.36416103939312
    flip_phase_deg: -23.501032793469463
    flip_duration: 0.25325000000000003
    floquet_multipliers:
    - [-0.07615222652301401, 0.2771312302313479]
    - [-0.07615222652301401, -0.2771312302313479]
    - [0.23409208117902833, 0.0]
    - [6.895982381537944e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.897306469909582e-07}
  stable: true
  collocation_multipliers:
  - [-0.07615222652301401, 0.2771312302313479]
  - [-0.07615222652301401, -0.2771312302313479]
  - [0.23409208117902833, 0.0]
  - [6.895982381537944e-05, 0.0]
  arclength: 55.856799718902515
  newton_iterations: 6
- parameter: 13.897001610318867
  frequency_hz: 13.8970016103
  initial_state: [-0.481226389305622, -0.014874044050614602, 22.717728618658704, -165.12401199440563]
  metrics:
    stroke_amplitude_deg: 30.763175598175135
    mean_lift_N: 0.013954823895028435
    mean_lift_gf: 1.4229960175012297
    mean_drag_N: 0.012860069768801635
    lift_to_drag: 1.085128163836456
    lift_coefficient: 1.4485463186929106
    aero_power_W: 0.0440626384190233
    damping_power_W: 0.0019883576706924457
    input_power_W: 0.046049525026092455
    rotation_amplitude_deg: 67.3318000602056
    alpha_midstroke_deg: 40.55742425045857
    flip_phase_deg: -23.8107146539557
    flip_duration: 0.25025000000000003
    floquet_multipliers:
    - [-0.11930978865866754, 0.2858584511859517]
    - [-0.11930978865866754, -0.2858584511859517]
    - [0.30475514041581486, 0.0]
    - [4.804225873485345e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.194525073733161e-05}
  stable: true
  collocation_multipliers:
  - [-0.11930978865866754, 0.2858584511859517]
  - [-0.11930978865866754, -0.2858584511859517]
  - [0.30475514041581486, 0.0]
  - [4.804225873485345e-05, 0.0]
  arclength: 55.92988066936748
  newton_iterations: 6
- parameter: 13.904160346519694
  frequency_hz: 13.9041603465
  initial_state: [-0.4810087066035478, 0.0017185342143962795, 22.562166845090818, -164.68284758279918]
  metrics:
    stroke_amplitude_deg: 30.70227990847497
    mean_lift_N: 0.013847252063345769
    mean_lift_gf: 1.412026743418575
    mean_drag_N: 0.012777760218126932
    lift_to_drag: 1.0836994768223638
    lift_coefficient: 1.4416020138774854
    aero_power_W: 0.04377156513227284
    damping_power_W: 0.0019984030930350898
    input_power_W: 0.04576923986794556
    rotation_amplitude_deg: 67.33534943085546
    alpha_midstroke_deg: 40.72875078643865
    flip_phase_deg: -24.14601747085953
    flip_duration: 0.24750000000000003
    floquet_multipliers:
    - [0.5431237523743131, 0.0]
    - [-0.07019954782664597, 0.2836681339593303]
    - [-0.07019954782664597, -0.2836681339593303]
    - [3.313533095724077e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.5913687106651156e-05}
  stable: true
  collocation_multipliers:
  - [0.5431237523743131, 0.0]
  - [-0.07019954782664597, 0.2836681339593303]
  - [-0.07019954782664597, -0.2836681339593303]
  - [3.313533095724077e-05, 0.0]
  arclength: 56.00296161983244
  newton_iterations: 6
- parameter: 13.909322300726839
  frequency_hz: 13.9093223007
  initial_state: [-0.48104929198248886, 0.019072149568088625, 22.419844800710568, -164.2347744022094]
  metrics:
    stroke_amplitude_deg: 30.659265400349035
    mean_lift_N: 0.013746628531705718
    mean_lift_gf: 1.4017659987565292
    mean_drag_N: 0.012696638107882848
    lift_to_drag: 1.0826983028815298
    lift_coefficient: 1.4340798624657025
    aero_power_W: 0.04351760809334617
    damping_power_W: 0.002008855192110131
    input_power_W: 0.045526338288621904
    rotation_amplitude_deg: 67.33972987555022
    alpha_midstroke_deg: 40.88374351749192
    flip_phase_deg: -24.50766765387123
    flip_duration: 0.24450000000000002
    floquet_multipliers:
    - [0.7147127138063017, 0.0]
    - [-0.09973805244283315, 0.29306926475314304]
    - [-0.09973805244283315, -0.29306926475314304]
    - [2.3657943681525407e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.7455938495505088e-06}
  stable: true
  collocation_multipliers:
  - [0.7147127138063017, 0.0]
  - [-0.09973805244283315, 0.29306926475314304]
  - [-0.09973805244283315, -0.29306926475314304]
  - [2.3657943681525407e-05, 0.0]
  arclength: 56.0760425702974
  newton_iterations: 5
- parameter: 13.913070659224873
  frequency_hz: 13.9130706592
  initial_state: [-0.4814863073261173, 0.04297573662006729, 22.25273405740472, -163.62496033974074]
  metrics:
    stroke_amplitude_deg: 30.629414997273074
    mean_lift_N: 0.013625083571052153
    mean_lift_gf: 1.3893718620581088
    mean_drag_N: 0.01259191412156338
    lift_to_drag: 1.0820502299741301
    lift_coefficient: 1.4234045840908804
    aero_power_W: 0.04324113979069703
    damping_power_W: 0.0020231549449859078
    input_power_W: 0.045264354869830964
    rotation_amplitude_deg: 67.34794245394966
    alpha_midstroke_deg: 41.0813496174821
    flip_phase_deg: -25.02152649570287
    flip_duration: 0.24100000000000002
    floquet_multipliers:
    - [0.8276825533668517, 0.0]
    - [-0.1525192790834366, 0.32274459912914283]
    - [-0.1525192790834366, -0.32274459912914283]
    - [1.6259641567155834e-05, 0.0]
    stable: true
    periodicity_residual: 3.368852250666423e-05
  verification: {status: verified, energy_balance_error: 1.328509998706455e-06}
  stable: true
  collocation_multipliers:
  - [1.0593317852303996, 0.0]
  - [-0.11630189375816026, 0.3049397960030978]
  - [-0.11630189375816026, -0.3049397960030978]
  - [1.5329247975485444e-05, 0.0]
  arclength: 56.17104780590186
  newton_iterations: 5
- parameter: 13.912893492520443
  frequency_hz: 13.9128934925
  initial_state: [-0.4827250040377201, 0.07644195048833617, 22.0641214640965, -162.75512423996256]
  metrics:
    stroke_amplitude_deg: 30.635503031263678
    mean_lift_N: 0.013482284034380908
    mean_lift_gf: 1.3748103617831684
    mean_drag_N: 0.01245676955275972
    lift_to_drag: 1.082325877289268
    lift_coefficient: 1.4079625098306603
    aero_power_W: 0.04297346279841717
    damping_power_W: 0.002042857066269249
    input_power_W: 0.04501527618438064
    rotation_amplitude_deg: 67.36024047606831
    alpha_midstroke_deg: 41.29502713357118
    flip_phase_deg: -25.765312913560123
    flip_duration: 0.23600000000000002
    floquet_multipliers:
    - [1.2475887014850662, 0.0]
    - [-0.1740580367308896, 0.35621976654826554]
    - [-0.1740580367308896, -0.35621976654826554]
    - [9.549598800148888e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.3185025045748996e-05}
  stable: false
  collocation_multipliers:
  - [1.2475887014850662, 0.0]
  - [-0.1740580367308896, 0.35621976654826554]
  - [-0.1740580367308896, -0.35621976654826554]
  - [9.549598800148888e-06, 0.0]
  arclength: 56.294554612187646
  newton_iterations: 6
- parameter: 13.907640528796874
  frequency_hz: 13.9076405288
  initial_state: [-0.48462983598115994, 0.11080898704060743, 21.91009180342126, -161.80151807239417]
  metrics:
    stroke_amplitude_deg: 30.68860924238237
    mean_lift_N: 0.013362264944471135
    mean_lift_gf: 1.3625718205983832
    mean_drag_N: 0.012326991312566076
    lift_to_drag: 1.0839842915156195
    lift_coefficient: 1.39165415688146
    aero_power_W: 0.042806475626163354
    damping_power_W: 0.002062366325411731
    input_power_W: 0.044869352470296046
    rotation_amplitude_deg: 67.37442590287122
    alpha_midstroke_deg: 41.46213046807831
    flip_phase_deg: -26.549519807661923
    flip_duration: 0.2315
    floquet_multipliers:
    - [2.5509941533354348, 0.0]
    - [-0.1518048065261622, 0.35402635410405875]
    - [-0.1518048065261622, -0.35402635410405875]
    - [5.259714062430308e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1377893659142038e-05}
  stable: false
  collocation_multipliers:
  - [2.5509941533354348, 0.0]
  - [-0.1518048065261622, 0.35402635410405875]
  - [-0.1518048065261622, -0.35402635410405875]
  - [5.259714062430308e-06, 0.0]
  arclength: 56.418061418473435
  newton_iterations: 6
- parameter: 13.897396938661121
  frequency_hz: 13.8973969387
  initial_state: [-0.4871619068388349, 0.14621423703139352, 21.790316800620076, -160.74432988308732]
  metrics:
    stroke_amplitude_deg: 30.786451637500807
    mean_lift_N: 0.013262790499175774
    mean_lift_gf: 1.3524282501339167
    mean_drag_N: 0.012202910058176055
    lift_to_drag: 1.0868547285808756
    lift_coefficient: 1.3745523485104485
    aero_power_W: 0.042745935520660236
    damping_power_W: 0.002082076992979371
    input_power_W: 0.044827142796345865
    rotation_amplitude_deg: 67.39075250320045
    alpha_midstroke_deg: 41.58466659122957
    flip_phase_deg: -27.37963212040016
    flip_duration: 0.22725
    floquet_multipliers:
    - [3.7814097248579777, 0.0]
    - [-0.1638397191632916, 0.3938784754505834]
    - [-0.1638397191632916, -0.3938784754505834]
    - [3.2098181814539804e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.940157769353134e-05}
  stable: false
  collocation_multipliers:
  - [3.7814097248579777, 0.0]
  - [-0.1638397191632916, 0.3938784754505834]
  - [-0.1638397191632916, -0.3938784754505834]
  - [3.2098181814539804e-06, 0.0]
  arclength: 56.541568224759224
  newton_iterations: 5
- parameter: 13.877316059115621
  frequency_hz: 13.8773160591
  initial_state: [-0.49141898654687644, 0.19462443375435104, 21.67284968063518, -159.12864012178568]
  metrics:
    stroke_amplitude_deg: 30.978600445386284
    mean_lift_N: 0.01315868654756773
    mean_lift_gf: 1.3418126014049374
    mean_drag_N: 0.012042754006668106
    lift_to_drag: 1.0926642311452786
    lift_coefficient: 1.350798492388603
    aero_power_W: 0.04280250943377632
    damping_power_W: 0.002108024500531803
    input_power_W: 0.04490867740940786
    rotation_amplitude_deg: 67.41499990689373
    alpha_midstroke_deg: 41.675465395843005
    flip_phase_deg: -28.54191267037533
    flip_duration: 0.222
    floquet_multipliers:
    - [7.596864390820022, 0.0]
    - [-0.1552060068955769, 0.43847660600470395]
    - [-0.1552060068955769, -0.43847660600470395]
    - [1.4602923872063682e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.1340003922588404e-05}
  stable: false
  collocation_multipliers:
  - [7.596864390820022, 0.0]
  - [-0.1552060068955769, 0.43847660600470395]
  - [-0.1552060068955769, -0.43847660600470395]
  - [1.4602923872063682e-06, 0.0]
  arclength: 56.70212707293075
  newton_iterations: 6
- parameter: 13.85187785154623
  frequency_hz: 13.8518778515
  initial_state: [-0.4964196216065493, 0.24324353243181426, 21.59675741046956, -157.26382843759265]
  metrics:
    stroke_amplitude_deg: 31.225337537959867
    mean_lift_N: 0.013083346850899286
    mean_lift_gf: 1.3341300903875724
    mean_drag_N: 0.011889134418554648
    lift_to_drag: 1.1004457002757833
    lift_coefficient: 1.3267828110871256
    aero_power_W: 0.04299400284555417
    damping_power_W: 0.002132733645580822
    input_power_W: 0.04512553478097981
    rotation_amplitude_deg: 67.44190605164644
    alpha_midstroke_deg: 24.518462029616053
    flip_phase_deg: -29.740277817105866
    flip_duration: 0.217
    floquet_multipliers:
    - [8.991893918081596, 0.0]
    - [-0.13346331094247715, 0.5383915944838381]
    - [-0.13346331094247715, -0.5383915944838381]
    - [8.958502444781958e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.66303803603806e-05}
  stable: false
  collocation_multipliers:
  - [8.991893918081596, 0.0]
  - [-0.13346331094247715, 0.5383915944838381]
  - [-0.13346331094247715, -0.5383915944838381]
  - [8.958502444781958e-07, 0.0]
  arclength: 56.862685921102276
  newton_iterations: 7
- parameter: 13.84449067314046
  frequency_hz: 13.8444906731
  initial_state: [-0.4982816437926007, 0.2684194296857515, 21.529765626784563, -155.98276410485883]
  metrics:
    stroke_amplitude_deg: 31.308516524429443
    mean_lift_N: 0.01303063431987854
    mean_lift_gf: 1.3287549081366765
    mean_drag_N: 0.011806540762854768
    lift_to_drag: 1.1036792724991018
    lift_coefficient: 1.3158281768723357
    aero_power_W: 0.04306702023598375
    damping_power_W: 0.0021416897570632277
    input_power_W: 0.04520855891017995
    rotation_amplitude_deg: 67.45279907771346
    alpha_midstroke_deg: 24.468854974651038
    flip_phase_deg: -30.38526325670803
    flip_duration: 0.21550000000000002
    floquet_multipliers:
    - [-0.046891892205766963, 0.6847132316110592]
    - [-0.046891892205766963, -0.6847132316110592]
    - [0.1775928618520226, 0.0]
    - [3.221351747522285e-05, 0.0]
    stable: true
    periodicity_residual: 2.7451844567311234e-05
  verification: {status: verified, energy_balance_error: -3.3419084941540844e-06}
  stable: true
  collocation_multipliers:
  - [-0.058307071863224855, 0.6765748335262903]
  - [-0.058307071863224855, -0.6765748335262903]
  - [0.17306708192262324, 0.0]
  - [3.376083011916704e-05, 0.0]
  arclength: 56.95902123000519
  newton_iterations: 7
- parameter: 13.867359241610952
  frequency_hz: 13.8673592416
  initial_state: [-0.4955056386959968, 0.2736781045793172, 21.381716359912286, -155.0126559956112]
  metrics:
    stroke_amplitude_deg: 31.121871371564414
    mean_lift_N: 0.012943846015403788
    mean_lift_gf: 1.3199049640196996
    mean_drag_N: 0.011773025830271188
    lift_to_drag: 1.0994493855710525
    lift_coefficient: 1.3184296748019617
    aero_power_W: 0.04284933681757476
    damping_power_W: 0.0021325247478805737
    input_power_W: 0.044982028516726794
    rotation_amplitude_deg: 67.44342801685991
    alpha_midstroke_deg: 24.438825074508863
    flip_phase_deg: -30.562332376545505
    flip_duration: 0.2175
    floquet_multipliers:
    - [-0.1521246942812467, 0.6511731305180206]
    - [-0.1521246942812467, -0.6511731305180206]
    - [-0.0008321768923200241, 0.0024025630900683633]
    - [-0.0008321768923200241, -0.0024025630900683633]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.71151050687249e-06}
  stable: true
  collocation_multipliers:
  - [-0.1521246942812467, 0.6511731305180206]
  - [-0.1521246942812467, -0.6511731305180206]
  - [-0.0008321768923200241, 0.0024025630900683633]
  - [-0.0008321768923200241, -0.0024025630900683633]
  arclength: 57.01682241534694
  newton_iterations: 5
- parameter: 13.912318087757304
  frequency_hz: 13.9123180878
  initial_state: [-0.48975263804124863, 0.27259791862514904, 21.139611787457813, -153.81206803299693]
  metrics:
    stroke_amplitude_deg: 30.751177721044748
    mean_lift_N: 0.0128066681564847
    mean_lift_gf: 1.3059167153395603
    mean_drag_N: 0.011745101282353738
    lift_to_drag: 1.090383799050409
    lift_coefficient: 1.3274746110851225
    aero_power_W: 0.042416053994379914
    damping_power_W: 0.002112373058970193
    input_power_W: 0.04452850916953643
    rotation_amplitude_deg: 67.42392976835514
    alpha_midstroke_deg: 24.45712341872004
    flip_phase_deg: -30.60500615509488
    flip_duration: 0.22300000000000003
    floquet_multipliers:
    - [-0.19252505331370218, 0.6540676124731579]
    - [-0.19252505331370218, -0.6540676124731579]
    - [-0.002588843706600284, 0.00035956296208048484]
    - [-0.002588843706600284, -0.00035956296208048484]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8441261082349258e-06}
  stable: true
  collocation_multipliers:
  - [-0.19252505331370218, 0.6540676124731579]
  - [-0.19252505331370218, -0.6540676124731579]
  - [-0.002588843706600284, 0.00035956296208048484]
  - [-0.002588843706600284, -0.00035956296208048484]
  arclength: 57.09196395629121
  newton_iterations: 4
- parameter: 13.977035486177488
  frequency_hz: 13.9770354862
  initial_state: [-0.48160898159573556, 0.2679161778430948, 20.806662592767324, -152.2853586940213]
  metrics:
    stroke_amplitude_deg: 30.228883055378144
    mean_lift_N: 0.012617949620828227
    mean_lift_gf: 1.2866727802897244
    mean_drag_N: 0.01171179191695949
    lift_to_drag: 1.0773713971605454
    lift_coefficient: 1.3409945836023396
    aero_power_W: 0.041793134084560354
    damping_power_W: 0.002083216611485893
    input_power_W: 0.04387641150362687
    rotation_amplitude_deg: 67.39452381898768
    alpha_midstroke_deg: 24.458978007422317
    flip_phase_deg: -30.573134243657748
    flip_duration: 0.23250000000000004
    floquet_multipliers:
    - [-0.20114411331525986, 0.6328025838559995]
    - [-0.20114411331525986, -0.6328025838559995]
    - [-0.0025052595494552176, 0.001451739386746066]
    - [-0.0025052595494552176, -0.001451739386746066]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.38588317827954e-06}
  stable: true
  collocation_multipliers:
  - [-0.20114411331525986, 0.6328025838559995]
  - [-0.20114411331525986, -0.6328025838559995]
  - [-0.0025052595494552176, 0.001451739386746066]
  - [-0.0025052595494552176, -0.001451739386746066]
  arclength: 57.189647959518766
  newton_iterations: 4
- parameter: 14.066850365686916
  frequency_hz: 14.0668503657
  initial_state: [-0.47066952358076, 0.25912998871898646, 20.360008058057605, -150.32738401739647]
  metrics:
    stroke_amplitude_deg: 29.527503283627244
    mean_lift_N: 0.012363054410915836
    mean_lift_gf: 1.2606807024739168
    mean_drag_N: 0.01166659837472811
    lift_to_drag: 1.0596965811128265
    lift_coefficient: 1.3595374128571014
    aero_power_W: 0.040935533811579466
    damping_power_W: 0.002043384717301583
    input_power_W: 0.042979088985919026
    rotation_amplitude_deg: 67.35339056107102
    alpha_midstroke_deg: 24.50015889365694
    flip_phase_deg: -30.447589466586237
    flip_duration: 0.256
    floquet_multipliers:
    - [-0.2170603197441174, 0.6126913489395831]
    - [-0.2170603197441174, -0.6126913489395831]
    - [-0.0013068607940056017, 0.002897972637706549]
    - [-0.0013068607940056017, -0.002897972637706549]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.966045860864537e-06}
  stable: true
  collocation_multipliers:
  - [-0.2170603197441174, 0.6126913489395831]
  - [-0.2170603197441174, -0.6126913489395831]
  - [-0.0013068607940056017, 0.002897972637706549]
  - [-0.0013068607940056017, -0.002897972637706549]
  arclength: 57.31663716371459
  newton_iterations: 4
- parameter: 14.19073447308978
  frequency_hz: 14.1907344731
  initial_state: [-0.45626451020862047, 0.24458987280094444, 19.766532219813257, -147.8254296457091]
  metrics:
    stroke_amplitude_deg: 28.602838479428943
    mean_lift_N: 0.012021499409848237
    mean_lift_gf: 1.2258517852526842
    mean_drag_N: 0.011601906526879983
    lift_to_drag: 1.0361658561889044
    lift_coefficient: 1.3843413630638497
    aero_power_W: 0.039770966112552125
    damping_power_W: 0.001990314047249103
    input_power_W: 0.04176155796471885
    rotation_amplitude_deg: 67.29809843267232
    alpha_midstroke_deg: 24.482753323178628
    flip_phase_deg: -30.169934392125256
    flip_duration: 0.47125
    floquet_multipliers:
    - [-0.2418385161407811, 0.5890480216657686]
    - [-0.2418385161407811, -0.5890480216657686]
    - [0.0012552728520189452, 0.0033809956686556156]
    - [0.0012552728520189452, -0.0033809956686556156]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.6521684334099264e-06}
  stable: true
  collocation_multipliers:
  - [-0.2418385161407811, 0.5890480216657686]
  - [-0.2418385161407811, -0.5890480216657686]
  - [0.0012552728520189452, 0.0033809956686556156]
  - [0.0012552728520189452, -0.0033809956686556156]
  arclength: 57.481723129169154
  newton_iterations: 4
- parameter: 14.361219123982305
  frequency_hz: 14.361219124
  initial_state: [-0.43764400807839743, 0.2220328819622718, 18.987788274052846, -144.65914506427384]
  metrics:
    stroke_amplitude_deg: 27.40531060790325
    mean_lift_N: 0.011569533487342847
    mean_lift_gf: 1.1797640873634572
    mean_drag_N: 0.011506072995756279
    lift_to_drag: 1.005515391012205
    lift_coefficient: 1.4170211871359284
    aero_power_W: 0.03821409469277026
    damping_power_W: 0.0019216374603442492
    input_power_W: 0.04013551212225084
    rotation_amplitude_deg: 67.22441832011351
    alpha_midstroke_deg: 24.608459793301744
    flip_phase_deg: -29.64562860160337
    flip_duration: 0.47025
    floquet_multipliers:
    - [-0.2489331491834238, 0.5571217025005138]
    - [-0.2489331491834238, -0.5571217025005138]
    - [0.013286633521556249, 0.0]
    - [0.001386343416193895, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.482198981321546e-06}
  stable: true
  collocation_multipliers:
  - [-0.2489331491834238, 0.5571217025005138]
  - [-0.2489331491834238, -0.5571217025005138]
  - [0.013286633521556249, 0.0]
  - [0.001386343416193895, 0.0]
  arclength: 57.69633488426009
  newton_iterations: 4
- parameter: 14.594761488714875
  frequency_hz: 14.5947614887
  initial_state: [-0.4141930028541576, 0.1894731205526909, 17.98462358585129, -140.70369408967065]
  metrics:
    stroke_amplitude_deg: 25.893013508018903
    mean_lift_N: 0.010985136274457113
    mean_lift_gf: 1.1201721560835873
    mean_drag_N: 0.01135991851827322
    lift_to_drag: 0.9670083686592256
    lift_coefficient: 1.459347841772115
    aero_power_W: 0.03617817926191587
    damping_power_W: 0.0018368048119337941
    input_power_W: 0.038015773004140954
    rotation_amplitude_deg: 67.1284524186367
    alpha_midstroke_deg: 24.55028244752344
    flip_phase_deg: -28.751381905407325
    flip_duration: 0.46875000000000006
    floquet_multipliers:
    - [-0.24273271084401998, 0.5237276388455259]
    - [-0.24273271084401998, -0.5237276388455259]
    - [0.03475568008189693, 0.0]
    - [0.000773238124782613, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.075270943998372e-05}
  stable: true
  collocation_multipliers:
  - [-0.24273271084401998, 0.5237276388455259]
  - [-0.24273271084401998, -0.5237276388455259]
  - [0.03475568008189693, 0.0]
  - [0.000773238124782613, 0.0]
  arclength: 57.975330165878304
  newton_iterations: 5
- parameter: 14.912252633249416
  frequency_hz: 14.9122526332
  initial_state: [-0.3856498386011189, 0.1466110559482365, 16.730397013223463, -135.85240958163564]
  metrics:
    stroke_amplitude_deg: 24.047024367516016
    mean_lift_N: 0.010256203762425902
    mean_lift_gf: 1.045841726015092
    mean_drag_N: 0.01114116294277246
    lift_to_drag: 0.9205685093295711
    lift_coefficient: 1.513178003648375
    aero_power_W: 0.03361602102112188
    damping_power_W: 0.0017396270614243052
    input_power_W: 0.035356696682500424
    rotation_amplitude_deg: 67.00708485923094
    alpha_midstroke_deg: 24.61589426645447
    flip_phase_deg: -27.365957152539487
    flip_duration: 0.4665
    floquet_multipliers:
    - [-0.2686758852197334, 0.4857978334525385]
    - [-0.2686758852197334, -0.4857978334525385]
    - [0.05307371009687525, 0.0]
    - [0.0007982082597995885, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9657746696682707e-05}
  stable: true
  collocation_multipliers:
  - [-0.2686758852197334, 0.4857978334525385]
  - [-0.2686758852197334, -0.4857978334525385]
  - [0.05307371009687525, 0.0]
  - [0.0007982082597995885, 0.0]
  arclength: 58.33802403198199
  newton_iterations: 6
- parameter: 15.0
  frequency_hz: 15.0
  initial_state: [-0.37835580269980057, 0.1354476381010633, 16.40579410385277, -134.6031912952085]
  metrics:
    stroke_amplitude_deg: 23.574878587074657
    mean_lift_N: 0.010068143925894548
    mean_lift_gf: 1.026664959582992
    mean_drag_N: 0.011078595798339728
    lift_to_drag: 0.9087924236213575
    lift_coefficient: 1.5274976078056597
    aero_power_W: 0.0329539917924903
    damping_power_W: 0.0017164246789960055
    input_power_W: 0.03466980217609545
    rotation_amplitude_deg: 66.97523117860693
    alpha_midstroke_deg: 24.564691204939294
    flip_phase_deg: -26.967389591430663
    flip_duration: 0.46575
    floquet_multipliers:
    - [-0.3073662748807142, 0.4720793162947087]
    - [-0.3073662748807142, -0.4720793162947087]
    - [0.05391122373507868, 0.0]
    - [0.0008320849980073294, 0.0]
    stable: true
    periodicity_residual: 4.438339906364997e-05
  verification: {status: verified, energy_balance_error: -1.7718456763399085e-05}
  stable: true
  collocation_multipliers:
  - [-0.3516319768025295, 0.4624141894978778]
  - [-0.3516319768025295, -0.4624141894978778]
  - [0.05036393029552213, 0.0]
  - [0.0008318226817256233, 0.0]
  arclength: 58.441090916259455
  newton_iterations: 4
