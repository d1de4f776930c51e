format: thorax-ocp-result/1
name: sweep_case_a
status: {success: true, message: 'branch traced from 5 to 15: 371 points (356 unverified, 15 verified),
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
    method: newton
    status: Newton_Converged
    iterations: 2
    solve_time_s: 0.10752997799863806
    start: harmonic balance + CVODES cycles
    mesh: adapted
    attempts: ['adapted (Newton): Newton_Converged (2 it)']
    total_time_s: 0.174342878999596
  continuation: {corrector: Newton (condensed collocation), time_s: 23.41806716300198, jacobian_evaluations: 2522,
    rejected_steps: 108, folds_stepped_over: 8, points: 371, continuation_time_s: 23.418138006003574,
    start_time_s: 0.32101853999483865, start: harmonic balance + CVODES cycles, verification_time_s: 13.201703026999894,
    total_time_s: 36.940859572998306}
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 0.7105983520013979
  wall_time_s: 37.66376062999916
  date: '2026-12-16T20:18:57Z'
sweep:
  parameter: frequency_hz
  key_path: model.excitation.frequency_hz
  points: 371
  special_points:
  - kind: fold
    parameter: 6.837154303046954
    frequency_hz: 6.83715430305
    between_points: [12, 13]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 41.62892261018807
    mean_lift_gf: 0.7339433341052539
    aero_power_W: 0.013424035033996404
    collocation_multipliers:
    - [0.9999999999980341, 0.0]
    - [0.3419582826163207, 0.0]
    - [0.0004014808175727067, 0.0]
    - [2.6441319785862866e-05, 0.0]
    floquet_multipliers:
    - [0.9970537441546722, 0.0]
    - [0.3421138734506363, 0.0]
    - [2.6532262748482052e-05, 0.0]
    - [0.0003994221795932518, 0.0]
    periodicity_residual: 5.579611066430844e-07
  - kind: fold
    parameter: 6.83524760644389
    frequency_hz: 6.83524760644
    between_points: [15, 16]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 41.720713918815115
    mean_lift_gf: 0.7370955625579216
    aero_power_W: 0.013571187185409856
    collocation_multipliers:
    - [0.9999999999863217, 0.0]
    - [0.2904625104569361, 0.0]
    - [0.0009873944034026483, 0.0]
    - [1.1662335512724609e-05, 0.0]
    floquet_multipliers:
    - [0.9972070086383249, 0.0]
    - [0.29078833738901944, 0.0]
    - [0.0009815834133920787, 0.0]
    - [1.170342322571681e-05, 0.0]
    periodicity_residual: 3.2395738029085804e-06
  - kind: fold
    parameter: 9.30728358593497
    frequency_hz: 9.30728358593
    between_points: [157, 158]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 63.33824204974578
    mean_lift_gf: 2.508336916940239
    aero_power_W: 0.07396993710474566
    collocation_multipliers:
    - [1.000000001559413, 0.0]
    - [0.07379281632648696, 0.03143792404426081]
    - [0.07379281632648696, -0.03143792404426081]
    - [8.095542090975858e-09, 0.0]
    floquet_multipliers:
    - [0.02748480316663547, 0.16782077763455563]
    - [0.02748480316663547, -0.16782077763455563]
    - [0.02288929129079506, 0.0]
    - [8.514073403820843e-08, 0.0]
    periodicity_residual: 0.001254421709790131
  - kind: branch_point
    parameter: 9.79281079914831
    frequency_hz: 9.79281079915
    between_points: [190, 191]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 67.08440180255425
    mean_lift_gf: 3.0667768592352505
    aero_power_W: 0.09932168594624566
    collocation_multipliers:
    - [0.06410182633299114, 0.1517625510391417]
    - [0.06410182633299114, -0.1517625510391417]
    - [0.011906718651485529, 0.0]
    - [8.236643146002178e-08, 0.0]
    floquet_multipliers:
    - [0.08101434284139696, 0.14620430199050524]
    - [0.08101434284139696, -0.14620430199050524]
    - [0.019804321727716317, 0.0]
    - [4.947056337244803e-08, 0.0]
    periodicity_residual: 0.00034337675853037664
  - kind: fold
    parameter: 9.78706555072212
    frequency_hz: 9.78706555072
    between_points: [190, 191]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 67.02982989418734
    mean_lift_gf: 3.0594129571114697
    aero_power_W: 0.09904161137950933
    collocation_multipliers:
    - [0.08884816530532341, 0.14575714558495473]
    - [0.08884816530532341, -0.14575714558495473]
    - [0.0009240651541730418, 0.0]
    - [1.0298487718531098e-06, 0.0]
    floquet_multipliers:
    - [0.07957768005135762, 0.1489984660326469]
    - [0.07957768005135762, -0.1489984660326469]
    - [0.001646908246760825, 0.0]
    - [5.891462625957248e-07, 0.0]
    periodicity_residual: 0.004147286623231233
  - kind: branch_point
    parameter: 9.825772955176568
    frequency_hz: 9.82577295518
    between_points: [191, 192]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 67.13402837741212
    mean_lift_gf: 3.1090665138909346
    aero_power_W: 0.1007063474844126
    collocation_multipliers:
    - [1.0000001555030185, 0.0]
    - [0.13055549075361852, 0.0]
    - [0.08529766678397915, 0.0]
    - [2.1945063780749655e-09, 0.0]
    floquet_multipliers:
    - [0.0012908858463731784, 0.18305930316406377]
    - [0.0012908858463731784, -0.18305930316406377]
    - [0.07042078061020643, 0.0]
    - [1.0406981613081801e-08, 0.0]
    periodicity_residual: 0.003192219405996476
  - kind: fold
    parameter: 9.825772955176534
    frequency_hz: 9.82577295518
    between_points: [191, 192]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 67.13402837720251
    mean_lift_gf: 3.109066513889556
    aero_power_W: 0.10070634748293802
    collocation_multipliers:
    - [0.999999836996762, 0.0]
    - [0.13055549348705547, 0.0]
    - [0.08529767731109825, 0.0]
    - [2.19450710151438e-09, 0.0]
    floquet_multipliers:
    - [0.0012894398521113432, 0.1830583737193689]
    - [0.0012894398521113432, -0.1830583737193689]
    - [0.07042087774344341, 0.0]
    - [1.0407850080756584e-08, 0.0]
    periodicity_residual: 0.003192163574636164
  - kind: fold
    parameter: 10.442490277156965
    frequency_hz: 10.4424902772
    between_points: [242, 243]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 70.72967591870322
    mean_lift_gf: 3.8194253155839997
    aero_power_W: 0.13744944980720009
    collocation_multipliers:
    - [5.728633968511056, 0.0]
    - [0.1190930676865387, 0.0]
    - [0.05998628101379802, 0.0]
    - [3.3944848596340033e-10, 0.0]
    floquet_multipliers:
    - [0.14501835527525148, 0.09653650363728324]
    - [0.14501835527525148, -0.09653650363728324]
    - [0.07854890480261406, 0.0]
    - [5.807165179082857e-09, 0.0]
    periodicity_residual: 0.0035060378398269285
  - kind: fold
    parameter: 12.11489756315456
    frequency_hz: 12.1148975632
    between_points: [293, 294]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 70.87450062393206
    mean_lift_gf: 5.066182718402411
    aero_power_W: 0.21382102307224182
    collocation_multipliers:
    - [1.0000115542928059, 0.0]
    - [0.151255899258634, 0.0]
    - [0.11061204398083384, 0.0]
    - [1.3080525280014811e-09, 0.0]
    floquet_multipliers:
    - [0.700637484545824, 0.0]
    - [0.14901114013250968, 0.0]
    - [0.11129992390356387, 0.0]
    - [1.8822799194430253e-09, 0.0]
    periodicity_residual: 0.004260002131794576
  - kind: fold
    parameter: 12.096435679412084
    frequency_hz: 12.0964356794
    between_points: [295, 296]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 70.97953635345559
    mean_lift_gf: 5.040017097322778
    aero_power_W: 0.21367463781837526
    collocation_multipliers:
    - [1.0000000000219083, 0.0]
    - [0.17154774191516842, 0.0]
    - [0.07650739861691669, 0.0]
    - [1.8164976971987e-09, 0.0]
    floquet_multipliers:
    - [0.7742063620832615, 0.0]
    - [0.17324791035903053, 0.0]
    - [0.07784315992162, 0.0]
    - [2.217001566083927e-09, 0.0]
    periodicity_residual: 0.0038783541916252175
  - kind: fold
    parameter: 12.839773034791161
    frequency_hz: 12.8397730348
    between_points: [324, 325]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 66.87518181186302
    mean_lift_gf: 5.05621179346977
    aero_power_W: 0.21821006482196986
    collocation_multipliers:
    - [1.0131004633796257, 0.0]
    - [0.08634792851168194, 0.0315298059704491]
    - [0.08634792851168194, -0.0315298059704491]
    - [8.713509252171984e-09, 0.0]
    floquet_multipliers:
    - [0.4072314914873727, 0.0]
    - [0.08898899700980276, 0.054339456376613436]
    - [0.08898899700980276, -0.054339456376613436]
    - [1.6524441450604982e-08, 0.0]
    periodicity_residual: 0.0039051346627569103
  - kind: fold
    parameter: 13.420023753973087
    frequency_hz: 13.420023754
    between_points: [334, 335]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 62.2069991625088
    mean_lift_gf: 4.765927699371586
    aero_power_W: 0.20647533130317283
    collocation_multipliers:
    - [0.9999999999750713, 0.0]
    - [0.09029572211097439, 0.07305156718359042]
    - [0.09029572211097439, -0.07305156718359042]
    - [2.203248753365452e-08, 0.0]
    floquet_multipliers:
    - [0.39254560405001926, 0.0]
    - [0.0914886661888214, 0.10404066610643518]
    - [0.0914886661888214, -0.10404066610643518]
    - [3.9068654659862005e-08, 0.0]
    periodicity_residual: 0.0267749687555601
  - kind: fold
    parameter: 13.95188168185311
    frequency_hz: 13.9518816819
    between_points: [346, 347]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 57.0599284639576
    mean_lift_gf: 4.368517965147231
    aero_power_W: 0.18665454050763866
    collocation_multipliers:
    - [0.23381623531038648, 0.0]
    - [0.06732112524906614, 0.03797810471018981]
    - [0.06732112524906614, -0.03797810471018981]
    - [8.595616527733643e-07, 0.0]
    floquet_multipliers:
    - [0.31208662793419784, 0.0]
    - [0.06647803692423243, 0.027502797220267182]
    - [0.06647803692423243, -0.027502797220267182]
    - [7.239260741789859e-07, 0.0]
    periodicity_residual: 0.0012471957198847224
  - kind: fold
    parameter: 14.607048313192807
    frequency_hz: 14.6070483132
    between_points: [360, 361]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 50.3826138226241
    mean_lift_gf: 3.748518921520498
    aero_power_W: 0.1572821397902148
    collocation_multipliers:
    - [0.9999999997357796, 0.0]
    - [0.062394014890711225, 0.10829119403871636]
    - [0.062394014890711225, -0.10829119403871636]
    - [4.994858121046778e-07, 0.0]
    floquet_multipliers:
    - [0.5263563966517398, 0.0]
    - [0.06417770060352618, 0.12959476374899584]
    - [0.06417770060352618, -0.12959476374899584]
    - [7.001834933251249e-07, 0.0]
    periodicity_residual: 0.0010962917496327136
  - kind: fold
    parameter: 14.574336949460221
    frequency_hz: 14.5743369495
    between_points: [364, 365]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 50.72720101007546
    mean_lift_gf: 3.688834629103349
    aero_power_W: 0.15838326910200418
    collocation_multipliers:
    - [1.8187939443917376, 0.0]
    - [0.27770218943778213, 0.1767317571081073]
    - [0.27770218943778213, -0.1767317571081073]
    - [4.785002341590439e-08, 0.0]
    floquet_multipliers:
    - [8.572152205110442, 0.0]
    - [0.11595082301693356, 0.1608966292011689]
    - [0.11595082301693356, -0.1608966292011689]
    - [2.760100609211198e-08, 0.0]
    periodicity_residual: 0.024395884122926186
  - kind: fold
    parameter: 14.574336949460221
    frequency_hz: 14.5743369495
    between_points: [364, 365]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 50.72720101007546
    mean_lift_gf: 3.688834629103349
    aero_power_W: 0.15838326910200418
    collocation_multipliers:
    - [1.8187939443917376, 0.0]
    - [0.27770218943778213, 0.1767317571081073]
    - [0.27770218943778213, -0.1767317571081073]
    - [4.785002341590439e-08, 0.0]
    floquet_multipliers:
    - [8.572152205110442, 0.0]
    - [0.11595082301693356, 0.1608966292011689]
    - [0.11595082301693356, -0.1608966292011689]
    - [2.760100609211198e-08, 0.0]
    periodicity_residual: 0.024395884122926186
  peaks:
    stroke_amplitude: {value_deg: 72.32812575749082, parameter: 11.307078791457851, frequency_hz: 11.307078791444106,
      stable: true}
    mean_lift: {value_gf: 5.103346827942232, parameter: 12.536869603947885, frequency_hz: 12.536869603951986,
      stable: true}
  jumps: []
  hysteresis_band: null
orbits:
- parameter: 5.0
  frequency_hz: 5.0
  initial_state: [0.5899598035019963, 0.1022076095988811, 1.45827486667286, 36.31082087273329]
  metrics:
    stroke_amplitude_deg: 33.95149914000361
    mean_lift_N: 0.0028898721177700606
    mean_lift_gf: 0.29468494519229915
    mean_drag_N: 0.00413462675744927
    lift_to_drag: 0.6989438919881799
    lift_coefficient: 1.9025377221499367
    aero_power_W: 0.006255181302083122
    damping_power_W: 8.49680116123087e-05
    input_power_W: 0.0063401493137049195
    rotation_amplitude_deg: 46.67614864790904
    alpha_midstroke_deg: 44.596666821654246
    flip_phase_deg: 11.532302923594647
    flip_duration: 0.39325
    floquet_multipliers:
    - [0.0546134836879799, 0.0]
    - [0.017336968214038413, 0.0]
    - [-0.0004409757804278468, 0.00124651825182765]
    - [-0.0004409757804278468, -0.00124651825182765]
    stable: true
    periodicity_residual: 1.683969542262221e-08
  verification: {status: verified, energy_balance_error: 1.4966425779723783e-12}
  stable: true
  collocation_multipliers:
  - [0.05461335454081095, 0.0]
  - [0.017340406244379967, 0.0]
  - [-0.0004409917025331974, 0.0012463296879459108]
  - [-0.0004409917025331974, -0.0012463296879459108]
  arclength: 0.0
  newton_iterations: 1
- parameter: 5.036853770221235
  frequency_hz: 5.03685377022
  initial_state: [0.5930065387646619, 0.09285817182656265, 1.3404357536984863, 38.12923529062925]
  metrics:
    stroke_amplitude_deg: 34.095894615305
    mean_lift_N: 0.002958413844022453
    mean_lift_gf: 0.3016742561448051
    mean_drag_N: 0.004192716402377623
    lift_to_drag: 0.7056079066890342
    lift_coefficient: 1.9030431336973839
    aero_power_W: 0.006380865319761997
    damping_power_W: 9.001160382619306e-05
    input_power_W: 0.006470876923598497
    rotation_amplitude_deg: 46.96488430653162
    alpha_midstroke_deg: 44.41678788091952
    flip_phase_deg: 10.095052547966224
    flip_duration: 0.39325
    floquet_multipliers:
    - [0.03012660911532833, 0.009725676649473314]
    - [0.03012660911532833, -0.009725676649473314]
    - [-0.00025455254349734263, 0.0012478436273676084]
    - [-0.00025455254349734263, -0.0012478436273676084]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.592817699493538e-12}
  stable: true
  collocation_multipliers:
  - [0.03012660911532833, 0.009725676649473314]
  - [0.03012660911532833, -0.009725676649473314]
  - [-0.00025455254349734263, 0.0012478436273676084]
  - [-0.00025455254349734263, -0.0012478436273676084]
  arclength: 0.05
  newton_iterations: 2
- parameter: 5.084661766134802
  frequency_hz: 5.08466176613
  initial_state: [0.5971643013248759, 0.0777772238567902, 1.2261125062507903, 40.376110875114975]
  metrics:
    stroke_amplitude_deg: 34.307089177654646
    mean_lift_N: 0.0030494339594350794
    mean_lift_gf: 0.31095572488414286
    mean_drag_N: 0.004269421300476024
    lift_to_drag: 0.714249952117651
    lift_coefficient: 1.9012530475186342
    aero_power_W: 0.006548847089385316
    damping_power_W: 9.656605996597444e-05
    input_power_W: 0.006645413149364094
    rotation_amplitude_deg: 47.275505748317315
    alpha_midstroke_deg: 44.196659078528384
    flip_phase_deg: 8.391314749976555
    flip_duration: 0.39325
    floquet_multipliers:
    - [0.019415692984009206, 0.028585025140924127]
    - [0.019415692984009206, -0.028585025140924127]
    - [-3.508515717671315e-05, 0.0011523129232184983]
    - [-3.508515717671315e-05, -0.0011523129232184983]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9267069323520336e-12}
  stable: true
  collocation_multipliers:
  - [0.019415692984009206, 0.028585025140924127]
  - [0.019415692984009206, -0.028585025140924127]
  - [-3.508515717671315e-05, 0.0011523129232184983]
  - [-3.508515717671315e-05, -0.0011523129232184983]
  arclength: 0.115
  newton_iterations: 2
- parameter: 5.147057173326962
  frequency_hz: 5.14705717333
  initial_state: [0.6027310978159066, 0.054111675745702636, 1.1465720499769965, 43.0282860066204]
  metrics:
    stroke_amplitude_deg: 34.6065292527246
    mean_lift_N: 0.003171630556894218
    mean_lift_gf: 0.32341631004412497
    mean_drag_N: 0.004369826698148295
    lift_to_drag: 0.7258023660842637
    lift_coefficient: 1.896535991912636
    aero_power_W: 0.0067750308570898666
    damping_power_W: 0.00010500975367642374
    input_power_W: 0.006880040610787884
    rotation_amplitude_deg: 47.591722785891925
    alpha_midstroke_deg: 44.02004990895975
    flip_phase_deg: 6.491581338408023
    flip_duration: 0.39275000000000004
    floquet_multipliers:
    - [0.0011818597745654807, 0.04100375718864721]
    - [0.0011818597745654807, -0.04100375718864721]
    - [0.0001341557396613189, 0.0009492021674348299]
    - [0.0001341557396613189, -0.0009492021674348299]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.1386403912168144e-12}
  stable: true
  collocation_multipliers:
  - [0.0011818597745654807, 0.04100375718864721]
  - [0.0011818597745654807, -0.04100375718864721]
  - [0.0001341557396613189, 0.0009492021674348299]
  - [0.0001341557396613189, -0.0009492021674348299]
  arclength: 0.1995
  newton_iterations: 2
- parameter: 5.2293776666374505
  frequency_hz: 5.22937766664
  initial_state: [0.6099409342228851, 0.018563760446260277, 1.1558843686240845, 45.94141625973252]
  metrics:
    stroke_amplitude_deg: 35.01192231053067
    mean_lift_N: 0.003338012232383141
    mean_lift_gf: 0.34038251924797364
    mean_drag_N: 0.004499160908363296
    lift_to_drag: 0.7419188378389077
    lift_coefficient: 1.8891592417335874
    aero_power_W: 0.007081880471572393
    damping_power_W: 0.00011580795994969673
    input_power_W: 0.007197688431648225
    rotation_amplitude_deg: 47.90228885659163
    alpha_midstroke_deg: 43.82565371758772
    flip_phase_deg: 4.509151375431862
    flip_duration: 0.391
    floquet_multipliers:
    - [-0.02729037468634582, 0.045022306388824915]
    - [-0.02729037468634582, -0.045022306388824915]
    - [0.00020013610641463671, 0.0007124373095768676]
    - [0.00020013610641463671, -0.0007124373095768676]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7524426579567867e-11}
  stable: true
  collocation_multipliers:
  - [-0.02729037468634582, 0.045022306388824915]
  - [-0.02729037468634582, -0.045022306388824915]
  - [0.00020013610641463671, 0.0007124373095768676]
  - [0.00020013610641463671, -0.0007124373095768676]
  arclength: 0.30935
  newton_iterations: 2
- parameter: 5.3396519344507825
  frequency_hz: 5.33965193445
  initial_state: [0.6188601535552501, -0.03158791053804864, 1.3285362730282249, 48.819524256994505]
  metrics:
    stroke_amplitude_deg: 35.532057894745314
    mean_lift_N: 0.003568210733403427
    mean_lift_gf: 0.3638562336173338
    mean_drag_N: 0.004661807004087371
    lift_to_drag: 0.7654136540347761
    lift_coefficient: 1.880600067794245
    aero_power_W: 0.007500813730198522
    damping_power_W: 0.0001296654259782621
    input_power_W: 0.007630479157155342
    rotation_amplitude_deg: 48.22998784860758
    alpha_midstroke_deg: 43.6059256306445
    flip_phase_deg: 2.554067969575168
    flip_duration: 0.38775000000000004
    floquet_multipliers:
    - [-0.0652978926195179, 0.029031526197963453]
    - [-0.0652978926195179, -0.029031526197963453]
    - [0.00019338018153310023, 0.0005125660986102284]
    - [0.00019338018153310023, -0.0005125660986102284]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.282432942538655e-10}
  stable: true
  collocation_multipliers:
  - [-0.0652978926195179, 0.029031526197963453]
  - [-0.0652978926195179, -0.029031526197963453]
  - [0.00019338018153310023, 0.0005125660986102284]
  - [0.00019338018153310023, -0.0005125660986102284]
  arclength: 0.45215500000000003
  newton_iterations: 2
- parameter: 5.48959111432671
  frequency_hz: 5.48959111433
  initial_state: [0.6294111139682904, -0.096924349521857, 1.7367274815012494, 51.29792000420922]
  metrics:
    stroke_amplitude_deg: 36.17059326486847
    mean_lift_N: 0.0038913226815336715
    mean_lift_gf: 0.3968044828288632
    mean_drag_N: 0.00486026454848602
    lift_to_drag: 0.8006400974090648
    lift_coefficient: 1.8724859038935184
    aero_power_W: 0.008074623177032664
    damping_power_W: 0.00014794439850487876
    input_power_W: 0.008222567575551043
    rotation_amplitude_deg: 48.68226743425445
    alpha_midstroke_deg: 43.2259751011091
    flip_phase_deg: 0.6801041445355367
    flip_duration: 0.21975
    floquet_multipliers:
    - [-0.09768443585661282, 0.02569239929036432]
    - [-0.09768443585661282, -0.02569239929036432]
    - [0.0001600548598188926, 0.00036717830124789296]
    - [0.0001600548598188926, -0.00036717830124789296]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6417995597350863e-12}
  stable: true
  collocation_multipliers:
  - [-0.09768443585661282, 0.02569239929036432]
  - [-0.09768443585661282, -0.02569239929036432]
  - [0.0001600548598188926, 0.00036717830124789296]
  - [0.0001600548598188926, -0.00036717830124789296]
  arclength: 0.6378015
  newton_iterations: 3
- parameter: 5.694735068187259
  frequency_hz: 5.69473506819
  initial_state: [0.641784940583767, -0.17530530718598233, 2.4124008448536456, 53.186322862961816]
  metrics:
    stroke_amplitude_deg: 36.94887464138749
    mean_lift_N: 0.0043484325120848304
    mean_lift_gf: 0.44341671336132427
    mean_drag_N: 0.0050946024498800015
    lift_to_drag: 0.8535371611159284
    lift_coefficient: 1.8633559529821508
    aero_power_W: 0.008859256712786721
    damping_power_W: 0.0001734478485474013
    input_power_W: 0.009032704561349613
    rotation_amplitude_deg: 49.49547876780575
    alpha_midstroke_deg: 42.41682051362874
    flip_phase_deg: -1.1474309605441753
    flip_duration: 0.20550000000000002
    floquet_multipliers:
    - [-0.07526044123264025, 0.12626116517786776]
    - [-0.07526044123264025, -0.12626116517786776]
    - [0.0001271265757133968, 0.000266882557938615]
    - [0.0001271265757133968, -0.000266882557938615]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7149571387506987e-12}
  stable: true
  collocation_multipliers:
  - [-0.07526044123264025, 0.12626116517786776]
  - [-0.07526044123264025, -0.12626116517786776]
  - [0.0001271265757133968, 0.000266882557938615]
  - [0.0001271265757133968, -0.000266882557938615]
  arclength: 0.8791419500000001
  newton_iterations: 3
- parameter: 5.973609144000565
  frequency_hz: 5.973609144
  initial_state: [0.6572900048595651, -0.26417729811113494, 3.338487936894051, 54.67448155082734]
  metrics:
    stroke_amplitude_deg: 37.94739123651033
    mean_lift_N: 0.004994892946780512
    mean_lift_gf: 0.5093373319921188
    mean_drag_N: 0.005361836323424331
    lift_to_drag: 0.9315638608659598
    lift_coefficient: 1.8441714732317382
    aero_power_W: 0.009926195854778521
    damping_power_W: 0.0002115488675484338
    input_power_W: 0.010137744722345549
    rotation_amplitude_deg: 53.12867569385276
    alpha_midstroke_deg: 40.76674365716409
    flip_phase_deg: -3.0473077972998968
    flip_duration: 0.218
    floquet_multipliers:
    - [0.07803165314336163, 0.20258093945020475]
    - [0.07803165314336163, -0.20258093945020475]
    - [0.00010662566693673414, 0.00019664446431723345]
    - [0.00010662566693673414, -0.00019664446431723345]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8341102983674915e-12}
  stable: true
  collocation_multipliers:
  - [0.07803165314336163, 0.20258093945020475]
  - [0.07803165314336163, -0.20258093945020475]
  - [0.00010662566693673414, 0.00019664446431723345]
  - [0.00010662566693673414, -0.00019664446431723345]
  arclength: 1.1928845350000001
  newton_iterations: 3
- parameter: 6.347784297126245
  frequency_hz: 6.34778429713
  initial_state: [0.6793506203099191, -0.3641426697800116, 4.500643169234889, 56.23045401418102]
  metrics:
    stroke_amplitude_deg: 39.3593669917372
    mean_lift_N: 0.0059056106542255925
    mean_lift_gf: 0.6022046931649027
    mean_drag_N: 0.005652827134183615
    lift_to_drag: 1.0447180700986507
    lift_coefficient: 1.7948859206560024
    aero_power_W: 0.011369788686038057
    damping_power_W: 0.00027203914947513866
    input_power_W: 0.011641827835537131
    rotation_amplitude_deg: 58.487221662676994
    alpha_midstroke_deg: 37.9529461472173
    flip_phase_deg: -5.179597741254291
    flip_duration: 0.247
    floquet_multipliers:
    - [0.388771652549436, 0.0]
    - [0.2603888227546475, 0.0]
    - [0.0001062246052660596, 0.00013871482349272671]
    - [0.0001062246052660596, -0.00013871482349272671]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.056023975787433e-12}
  stable: true
  collocation_multipliers:
  - [0.388771652549436, 0.0]
  - [0.2603888227546475, 0.0]
  - [0.0001062246052660596, 0.00013871482349272671]
  - [0.0001062246052660596, -0.00013871482349272671]
  arclength: 1.6007498955000004
  newton_iterations: 3
- parameter: 6.580592867388288
  frequency_hz: 6.58059286739
  initial_state: [0.6949897595681067, -0.42018794238764506, 5.189893362474384, 57.19947835057517]
  metrics:
    stroke_amplitude_deg: 40.34255271275658
    mean_lift_N: 0.0064967769743737615
    mean_lift_gf: 0.6624868812870615
    mean_drag_N: 0.005802781475374479
    lift_to_drag: 1.119597041857327
    lift_coefficient: 1.748854723525789
    aero_power_W: 0.012281114798969477
    damping_power_W: 0.0003163427728239211
    input_power_W: 0.01259745757183324
    rotation_amplitude_deg: 61.59400020715065
    alpha_midstroke_deg: 35.990672149689054
    flip_phase_deg: -6.390273330156926
    flip_duration: 0.394
    floquet_multipliers:
    - [0.3764629689805923, 0.05052480148017542]
    - [0.3764629689805923, -0.05052480148017542]
    - [0.00011762434100309253, 0.00010214601227217393]
    - [0.00011762434100309253, -0.00010214601227217393]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.1627138084881087e-12}
  stable: true
  collocation_multipliers:
  - [0.3764629689805923, 0.05052480148017542]
  - [0.3764629689805923, -0.05052480148017542]
  - [0.00011762434100309253, 0.00010214601227217393]
  - [0.00011762434100309253, -0.00010214601227217393]
  arclength: 1.8507498955000004
  newton_iterations: 2
- parameter: 6.732855193478782
  frequency_hz: 6.73285519348
  initial_state: [0.7063281391667996, -0.4555635827863316, 5.6394008174569095, 57.852421969888695]
  metrics:
    stroke_amplitude_deg: 41.04776540717228
    mean_lift_N: 0.006894531899382902
    mean_lift_gf: 0.7030465958694255
    mean_drag_N: 0.005891769677070393
    lift_to_drag: 1.1701971185694957
    lift_coefficient: 1.7125362345714765
    aero_power_W: 0.012889368815005482
    damping_power_W: 0.00034863897651345383
    input_power_W: 0.013238007791573296
    rotation_amplitude_deg: 63.560420115949576
    alpha_midstroke_deg: 34.677473554641196
    flip_phase_deg: -7.151953476600153
    flip_duration: 0.39525
    floquet_multipliers:
    - [0.3366904913164685, 0.23117575628625903]
    - [0.3366904913164685, -0.23117575628625903]
    - [0.00013466762515705686, 6.420156086988147e-05]
    - [0.00013466762515705686, -6.420156086988147e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.106411263833594e-12}
  stable: true
  collocation_multipliers:
  - [0.3366904913164685, 0.23117575628625903]
  - [0.3366904913164685, -0.23117575628625903]
  - [0.00013466762515705686, 6.420156086988147e-05]
  - [0.00013466762515705686, -6.420156086988147e-05]
  arclength: 2.0132498955000004
  newton_iterations: 2
- parameter: 6.8318893137901044
  frequency_hz: 6.83188931379
  initial_state: [0.7145569884938235, -0.48064548047444083, 5.982345781084614, 58.25401246671476]
  metrics:
    stroke_amplitude_deg: 41.56364741937951
    mean_lift_N: 0.007168748208388042
    mean_lift_gf: 0.7310088774849762
    mean_drag_N: 0.005966232199433166
    lift_to_drag: 1.2015536721935032
    lift_coefficient: 1.686735364625885
    aero_power_W: 0.013338481170095125
    damping_power_W: 0.0003727188570877263
    input_power_W: 0.013711200027223302
    rotation_amplitude_deg: 64.84953866353499
    alpha_midstroke_deg: 33.93718276205916
    flip_phase_deg: -7.655167957372423
    flip_duration: 0.4
    floquet_multipliers:
    - [0.23198043681608055, 0.0]
    - [0.055929031495376084, 0.0]
    - [0.0011254756302179864, 0.0]
    - [0.00025619673370237944, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.950179325875785e-12}
  stable: true
  collocation_multipliers:
  - [0.23198043681608055, 0.0]
  - [0.055929031495376084, 0.0]
  - [0.0011254756302179864, 0.0]
  - [0.00025619673370237944, 0.0]
  arclength: 2.1188748955000003
  newton_iterations: 3
- parameter: 6.8368881556913115
  frequency_hz: 6.83688815569
  initial_state: [0.7156607502174582, -0.4864050157855686, 6.089164136749043, 58.2311786200295]
  metrics:
    stroke_amplitude_deg: 41.64491254633705
    mean_lift_N: 0.007203196204284529
    mean_lift_gf: 0.7345215954770007
    mean_drag_N: 0.006008121296726808
    lift_to_drag: 1.1989099168501793
    lift_coefficient: 1.6857647025149425
    aero_power_W: 0.013450636538909079
    damping_power_W: 0.00037706651979912725
    input_power_W: 0.013827703061467926
    rotation_amplitude_deg: 64.99912639812815
    alpha_midstroke_deg: 34.07325700457894
    flip_phase_deg: -7.716133171285826
    flip_duration: 0.40725000000000006
    floquet_multipliers:
    - [1.5150910100798487, 0.0]
    - [0.33864323030464033, 0.0]
    - [1.4753658273922856e-05, 0.0]
    - [0.0004708425401981237, 0.0]
    stable: false
    periodicity_residual: 5.794953439934391e-06
  verification: {status: verified, energy_balance_error: 1.995790750264751e-10}
  stable: false
  collocation_multipliers:
  - [1.5183507645009224, 0.0]
  - [0.338607341215841, 0.0]
  - [0.00047182398160156334, 0.0]
  - [1.4743838868308138e-05, 0.0]
  arclength: 2.1360389580000003
  newton_iterations: 5
- parameter: 6.836055246270423
  frequency_hz: 6.83605524627
  initial_state: [0.7159675841048938, -0.48845454093594215, 6.130914242247704, 58.21182090678259]
  metrics:
    stroke_amplitude_deg: 41.66994351507996
    mean_lift_N: 0.007211483624844623
    mean_lift_gf: 0.7353666771878902
    mean_drag_N: 0.006027327647204283
    lift_to_drag: 1.196464510800172
    lift_coefficient: 1.6860880160129068
    aero_power_W: 0.013492664421529516
    damping_power_W: 0.00037851338092327385
    input_power_W: 0.013871177814140411
    rotation_amplitude_deg: 65.02689000829697
    alpha_midstroke_deg: 34.14999641150329
    flip_phase_deg: -7.730353309980051
    flip_duration: 0.41050000000000003
    floquet_multipliers:
    - [1.584900411081021, 0.0]
    - [0.32391840866402904, 0.0]
    - [0.000606918389018954, 0.0]
    - [1.1092102797710445e-05, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.425832288447571e-10}
  stable: false
  collocation_multipliers:
  - [1.584900411081021, 0.0]
  - [0.32391840866402904, 0.0]
  - [0.000606918389018954, 0.0]
  - [1.1092102797710445e-05, 0.0]
  arclength: 2.147195598625
  newton_iterations: 4
- parameter: 6.83532822322863
  frequency_hz: 6.83532822323
  initial_state: [0.7164078427415317, -0.49105461245034315, 6.183291300225421, 58.19411603890685]
  metrics:
    stroke_amplitude_deg: 41.704374845534346
    mean_lift_N: 0.00722289444366051
    mean_lift_gf: 0.7365302568828815
    mean_drag_N: 0.006051882618829087
    lift_to_drag: 1.1934954622530318
    lift_coefficient: 1.686327261895805
    aero_power_W: 0.013546970434589578
    damping_power_W: 0.0003804672426982195
    input_power_W: 0.013927437706953791
    rotation_amplitude_deg: 65.05557354618077
    alpha_midstroke_deg: 34.22072102578222
    flip_phase_deg: -7.7496359048049674
    flip_duration: 0.41400000000000003
    floquet_multipliers:
    - [1.1811544801746527, 0.0]
    - [0.30030553148970096, 0.0]
    - [0.0008573114393327622, 0.0]
    - [1.1160743072236283e-05, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.1300396073877197e-09}
  stable: false
  collocation_multipliers:
  - [1.1811544801746527, 0.0]
  - [0.30030553148970096, 0.0]
  - [0.0008573114393327622, 0.0]
  - [1.1160743072236283e-05, 0.0]
  arclength: 2.1616992314375003
  newton_iterations: 4
- parameter: 6.835566770486092
  frequency_hz: 6.83556677049
  initial_state: [0.7170927747070012, -0.4944739008963256, 6.250431051721098, 58.184382762157476]
  metrics:
    stroke_amplitude_deg: 41.75516441090496
    mean_lift_N: 0.007240423421534432
    mean_lift_gf: 0.7383177151763785
    mean_drag_N: 0.006083489754312736
    lift_to_drag: 1.1901759868012463
    lift_coefficient: 1.6861922148723116
    aero_power_W: 0.013619728153674494
    damping_power_W: 0.000383259381363732
    input_power_W: 0.014002987613562926
    rotation_amplitude_deg: 65.0873914102436
    alpha_midstroke_deg: 34.26644097395983
    flip_phase_deg: -7.7788592183575
    flip_duration: 0.41875
    floquet_multipliers:
    - [0.7095513410346843, 0.0]
    - [0.27216991845189525, 0.0]
    - [1.2927855952136394e-05, 0.0]
    - [0.001300410087265709, 0.0]
    stable: true
    periodicity_residual: 1.8013834058753878e-07
  verification: {status: verified, energy_balance_error: 5.6077104196311085e-09}
  stable: true
  collocation_multipliers:
  - [0.7069026604463662, 0.0]
  - [0.2722142946416909, 0.0]
  - [0.0012956942964740946, 0.0]
  - [1.2930509659453194e-05, 0.0]
  arclength: 2.1805539540937504
  newton_iterations: 4
- parameter: 6.837923073131583
  frequency_hz: 6.83792307313
  initial_state: [0.7181655669852214, -0.49901356333128305, 6.336934011229646, 58.19102995767291]
  metrics:
    stroke_amplitude_deg: 41.831041112300596
    mean_lift_N: 0.0072679126427465345
    mean_lift_gf: 0.7411208356315903
    mean_drag_N: 0.0061240537795015215
    lift_to_drag: 1.1867813223773027
    lift_coefficient: 1.6852972074388226
    aero_power_W: 0.01371845165154551
    damping_power_W: 0.00038730263967789557
    input_power_W: 0.014105755137072006
    rotation_amplitude_deg: 65.12452297284355
    alpha_midstroke_deg: 34.258742304434485
    flip_phase_deg: -7.823870533542342
    flip_duration: 0.42375
    floquet_multipliers:
    - [0.3559889958875776, 0.0]
    - [0.23875595971899297, 0.0]
    - [0.0023231557859406623, 0.0]
    - [1.5664357785182562e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.996478687258037e-08}
  stable: true
  collocation_multipliers:
  - [0.3559889958875776, 0.0]
  - [0.23875595971899297, 0.0]
  - [0.0023231557859406623, 0.0]
  - [1.5664357785182562e-05, 0.0]
  arclength: 2.2050650935468754
  newton_iterations: 5
- parameter: 6.8440088056394375
  frequency_hz: 6.84400880564
  initial_state: [0.7198204160464933, -0.5050465376993957, 6.448652482460845, 58.22475806237641]
  metrics:
    stroke_amplitude_deg: 41.943809029612005
    mean_lift_N: 0.007310673695908879
    mean_lift_gf: 0.7454812495509556
    mean_drag_N: 0.006175970542032866
    lift_to_drag: 1.1837287186124623
    lift_coefficient: 1.6831123908200634
    aero_power_W: 0.013853173155853733
    damping_power_W: 0.00039314710374351106
    input_power_W: 0.014246319828815673
    rotation_amplitude_deg: 65.16831159350417
    alpha_midstroke_deg: 34.1396381811157
    flip_phase_deg: -7.892139557907791
    flip_duration: 0.42925
    floquet_multipliers:
    - [0.19815617512503134, 0.0]
    - [0.11699812384548779, 0.0]
    - [0.006375220731662232, 0.0]
    - [1.9595934075863204e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.0238094899390866e-08}
  stable: true
  collocation_multipliers:
  - [0.19815617512503134, 0.0]
  - [0.11699812384548779, 0.0]
  - [0.006375220731662232, 0.0]
  - [1.9595934075863204e-05, 0.0]
  arclength: 2.236929574835938
  newton_iterations: 5
- parameter: 6.856129525204261
  frequency_hz: 6.8561295252
  initial_state: [0.7223271263881642, -0.5130603956684386, 6.593717240802137, 58.29774322152465]
  metrics:
    stroke_amplitude_deg: 42.10987288965278
    mean_lift_N: 0.007376272118952405
    mean_lift_gf: 0.7521704271032824
    mean_drag_N: 0.006242338593259184
    lift_to_drag: 1.1816520377343362
    lift_coefficient: 1.6788952982572147
    aero_power_W: 0.01403801983771424
    damping_power_W: 0.00040154662262157075
    input_power_W: 0.014439564990592735
    rotation_amplitude_deg: 65.22068825611939
    alpha_midstroke_deg: 33.86697317202118
    flip_phase_deg: -7.993580565335549
    flip_duration: 0.26125
    floquet_multipliers:
    - [0.14695859389510604, 0.0]
    - [-0.004645730664784395, 0.026859574896850903]
    - [-0.004645730664784395, -0.026859574896850903]
    - [2.4783479158561742e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.017858278584676e-07}
  stable: true
  collocation_multipliers:
  - [0.14695859389510604, 0.0]
  - [-0.004645730664784395, 0.026859574896850903]
  - [-0.004645730664784395, -0.026859574896850903]
  - [2.4783479158561742e-05, 0.0]
  arclength: 2.278353400511719
  newton_iterations: 6
- parameter: 6.871266261003088
  frequency_hz: 6.871266261
  initial_state: [0.7250122267922797, -0.5208190092480928, 6.7324592645301795, 58.38618805339029]
  metrics:
    stroke_amplitude_deg: 42.28448918818638
    mean_lift_N: 0.007447485994899247
    mean_lift_gf: 0.7594322214924819
    mean_drag_N: 0.006304517242580215
    lift_to_drag: 1.181293619850781
    lift_coefficient: 1.6737343676502765
    aero_power_W: 0.014223022926782092
    damping_power_W: 0.00041021025031129105
    input_power_W: 0.014633242675970583
    rotation_amplitude_deg: 65.26698620693399
    alpha_midstroke_deg: 33.5318230987043
    flip_phase_deg: -8.100028898091383
    flip_duration: 0.25275000000000003
    floquet_multipliers:
    - [0.1126789799945025, 0.0]
    - [-0.022922193755946927, 0.01483806965920305]
    - [-0.022922193755946927, -0.01483806965920305]
    - [3.010296809304144e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.491300260580533e-07}
  stable: true
  collocation_multipliers:
  - [0.1126789799945025, 0.0]
  - [-0.022922193755946927, 0.01483806965920305]
  - [-0.022922193755946927, -0.01483806965920305]
  - [3.010296809304144e-05, 0.0]
  arclength: 2.3197772261875
  newton_iterations: 4
- parameter: 6.89534647404008
  frequency_hz: 6.89534647404
  initial_state: [0.7288839235869097, -0.5311281611436983, 6.916435805388024, 58.51585338770741]
  metrics:
    stroke_amplitude_deg: 42.53314714650932
    mean_lift_N: 0.007551591991867995
    mean_lift_gf: 0.7700480787902081
    mean_drag_N: 0.006384872729039854
    lift_to_drag: 1.182731796284934
    lift_coefficient: 1.6656504432200694
    aero_power_W: 0.014477524764562197
    damping_power_W: 0.0004223477343629485
    input_power_W: 0.01489991628497386
    rotation_amplitude_deg: 65.32468326697406
    alpha_midstroke_deg: 32.94311006417298
    flip_phase_deg: -8.249997263812237
    flip_duration: 0.24500000000000002
    floquet_multipliers:
    - [0.0404815605595137, 0.0]
    - [-0.030591892743102075, 0.023803670528311432]
    - [-0.030591892743102075, -0.023803670528311432]
    - [3.8281624129420145e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9386774983745917e-06}
  stable: true
  collocation_multipliers:
  - [0.0404815605595137, 0.0]
  - [-0.030591892743102075, 0.023803670528311432]
  - [-0.030591892743102075, -0.023803670528311432]
  - [3.8281624129420145e-05, 0.0]
  arclength: 2.373628199566016
  newton_iterations: 4
- parameter: 6.9326511509341024
  frequency_hz: 6.93265115093
  initial_state: [0.7344479228256039, -0.5448273145958338, 7.16319037428708, 58.689700856295616]
  metrics:
    stroke_amplitude_deg: 42.887156733322065
    mean_lift_N: 0.0077034664561750135
    mean_lift_gf: 0.7855349641493287
    mean_drag_N: 0.006488864519808499
    lift_to_drag: 1.1871825082275504
    lift_coefficient: 1.6532767664221735
    aero_power_W: 0.014830315156249229
    damping_power_W: 0.00043934148718386144
    input_power_W: 0.015269724701082676
    rotation_amplitude_deg: 65.39619537865414
    alpha_midstroke_deg: 32.08833593324256
    flip_phase_deg: -8.45912140767689
    flip_duration: 0.23700000000000004
    floquet_multipliers:
    - [-0.04559714275836362, 0.08712109255326092]
    - [-0.04559714275836362, -0.08712109255326092]
    - [0.004261462894746363, 0.0]
    - [5.119420386999982e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.457031866538269e-06}
  stable: true
  collocation_multipliers:
  - [-0.04559714275836362, 0.08712109255326092]
  - [-0.04559714275836362, -0.08712109255326092]
  - [0.004261462894746363, 0.0]
  - [5.119420386999982e-05, 0.0]
  arclength: 2.443634464958086
  newton_iterations: 4
- parameter: 6.989020517106484
  frequency_hz: 6.98902051711
  initial_state: [0.7424097579506512, -0.563001326505985, 7.498821379301212, 58.894382009047035]
  metrics:
    stroke_amplitude_deg: 43.39064885071374
    mean_lift_N: 0.007924328741635976
    mean_lift_gf: 0.808056649481319
    mean_drag_N: 0.006623785890593448
    lift_to_drag: 1.1963443372904687
    lift_coefficient: 1.6347454429199166
    aero_power_W: 0.015323428682220532
    damping_power_W: 0.0004630786661163784
    input_power_W: 0.015786557937030047
    rotation_amplitude_deg: 65.48343739732337
    alpha_midstroke_deg: 30.8158631434618
    flip_phase_deg: -8.746812718484064
    flip_duration: 0.229
    floquet_multipliers:
    - [-0.05771876510094734, 0.11247972787874924]
    - [-0.05771876510094734, -0.11247972787874924]
    - [0.0014101318289939009, 0.0]
    - [8.338085508558302e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.2045423288937936e-06}
  stable: true
  collocation_multipliers:
  - [-0.05771876510094734, 0.11247972787874924]
  - [-0.05771876510094734, -0.11247972787874924]
  - [0.0014101318289939009, 0.0]
  - [8.338085508558302e-05, 0.0]
  arclength: 2.5346426099677775
  newton_iterations: 4
- parameter: 7.072017906666488
  frequency_hz: 7.07201790667
  initial_state: [0.7537057060809569, -0.5868964754734111, 7.963100992826374, 59.064657980250914]
  metrics:
    stroke_amplitude_deg: 44.103564186907406
    mean_lift_N: 0.008244053776624695
    mean_lift_gf: 0.840659529668612
    mean_drag_N: 0.006800420119107666
    lift_to_drag: 1.2122859517841758
    lift_coefficient: 1.6077529234168504
    aero_power_W: 0.01602158671935542
    damping_power_W: 0.000496011812556883
    input_power_W: 0.016517210363039967
    rotation_amplitude_deg: 65.59208428430745
    alpha_midstroke_deg: 29.01742213858343
    flip_phase_deg: -9.133968644698646
    flip_duration: 0.221
    floquet_multipliers:
    - [-0.07921187207630292, 0.13937383588107488]
    - [-0.07921187207630292, -0.13937383588107488]
    - [0.00029186445905112363, 0.0]
    - [0.0002162537001066475, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.350087356181781e-05}
  stable: true
  collocation_multipliers:
  - [-0.07921187207630292, 0.13937383588107488]
  - [-0.07921187207630292, -0.13937383588107488]
  - [0.00029186445905112363, 0.0]
  - [0.0002162537001066475, 0.0]
  arclength: 2.6529531984803763
  newton_iterations: 4
- parameter: 7.128071859442167
  frequency_hz: 7.12807185944
  initial_state: [0.760943146011604, -0.6011907159259264, 8.265997727184146, 59.03253933564097]
  metrics:
    stroke_amplitude_deg: 44.562353628102606
    mean_lift_N: 0.008458604620487446
    mean_lift_gf: 0.8625376270681064
    mean_drag_N: 0.006911066049837142
    lift_to_drag: 1.2239218319562684
    lift_coefficient: 1.5904899034776907
    aero_power_W: 0.016488839167333735
    damping_power_W: 0.000516557059060196
    input_power_W: 0.01700578381848521
    rotation_amplitude_deg: 65.65409182394961
    alpha_midstroke_deg: 27.885176337090737
    flip_phase_deg: -9.370539808813156
    flip_duration: 0.2175
    floquet_multipliers:
    - [-0.10408396357768449, 0.1700799235950185]
    - [-0.10408396357768449, -0.1700799235950185]
    - [0.0005301207620257196, 0.0]
    - [7.005287398743685e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.2791780456334792e-05}
  stable: true
  collocation_multipliers:
  - [-0.10408396357768449, 0.1700799235950185]
  - [-0.10408396357768449, -0.1700799235950185]
  - [0.0005301207620257196, 0.0]
  - [7.005287398743685e-05, 0.0]
  arclength: 2.7298550810135653
  newton_iterations: 3
- parameter: 7.178457381977287
  frequency_hz: 7.17845738198
  initial_state: [0.7650789410153134, -0.6091647383930957, 8.552932523904522, 58.18723578978196]
  metrics:
    stroke_amplitude_deg: 44.851834619009615
    mean_lift_N: 0.00865173237050371
    mean_lift_gf: 0.8822311768548596
    mean_drag_N: 0.007025827706860234
    lift_to_drag: 1.231418237321119
    lift_coefficient: 1.5834084960401715
    aero_power_W: 0.016981038729521593
    damping_power_W: 0.0005280243939292301
    input_power_W: 0.017509212767067243
    rotation_amplitude_deg: 65.69508483842556
    alpha_midstroke_deg: 26.953726581920026
    flip_phase_deg: -9.514397279209014
    flip_duration: 0.21975
    floquet_multipliers:
    - [0.4529093311516561, 0.0]
    - [-0.013866237592902174, 0.02623948005822907]
    - [-0.013866237592902174, -0.02623948005822907]
    - [3.5467543033814266e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.546564509241653e-06}
  stable: true
  collocation_multipliers:
  - [0.4529093311516561, 0.0]
  - [-0.013866237592902174, 0.02623948005822907]
  - [-0.013866237592902174, -0.02623948005822907]
  - [3.5467543033814266e-06, 0.0]
  arclength: 2.7798413046601382
  newton_iterations: 5
- parameter: 7.184796221188219
  frequency_hz: 7.18479622119
  initial_state: [0.7648375203915777, -0.6094127701091214, 8.602112484956761, 57.8160317547645]
  metrics:
    stroke_amplitude_deg: 44.85064047880928
    mean_lift_N: 0.008676359973160805
    mean_lift_gf: 0.8847424934264815
    mean_drag_N: 0.007047513256740173
    lift_to_drag: 1.2311236115608322
    lift_coefficient: 1.585199493307566
    aero_power_W: 0.01707060391188961
    damping_power_W: 0.0005275489643227352
    input_power_W: 0.01759771774252881
    rotation_amplitude_deg: 65.69795646166497
    alpha_midstroke_deg: 26.83039446377196
    flip_phase_deg: -9.522719178369407
    flip_duration: 0.22175000000000003
    floquet_multipliers:
    - [0.5353813036826147, 0.0]
    - [0.02534988351573901, 0.0]
    - [0.00031976983046679204, 0.0]
    - [0.00031474617257482284, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.4726711150798704e-05}
  stable: true
  collocation_multipliers:
  - [0.5353813036826147, 0.0]
  - [0.02534988351573901, 0.0]
  - [0.00031976983046679204, 0.0]
  - [0.00031474617257482284, 0.0]
  arclength: 2.7960868273452744
  newton_iterations: 5
- parameter: 7.18882836630711
  frequency_hz: 7.18882836631
  initial_state: [0.76468186192323, -0.609773029668363, 8.634802311574472, 57.58173647961157]
  metrics:
    stroke_amplitude_deg: 44.85011747923962
    mean_lift_N: 0.008691946322546945
    mean_lift_gf: 0.8863318587435001
    mean_drag_N: 0.007060986742697327
    lift_to_drag: 1.2309818215614698
    lift_coefficient: 1.5863032245059392
    aero_power_W: 0.01712679960819325
    damping_power_W: 0.0005272848503789535
    input_power_W: 0.01765365305528914
    rotation_amplitude_deg: 65.69906932171898
    alpha_midstroke_deg: 26.759837521457086
    flip_phase_deg: -9.531422287878204
    flip_duration: 0.22325
    floquet_multipliers:
    - [0.4680838450789876, 0.0]
    - [-0.005663451601302272, 0.032700743271756885]
    - [-0.005663451601302272, -0.032700743271756885]
    - [2.6817769354219352e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.4437054569587598e-05}
  stable: true
  collocation_multipliers:
  - [0.4680838450789876, 0.0]
  - [-0.005663451601302272, 0.032700743271756885]
  - [-0.005663451601302272, -0.032700743271756885]
  - [2.6817769354219352e-06, 0.0]
  arclength: 2.806646417090613
  newton_iterations: 4
- parameter: 7.194451761590258
  frequency_hz: 7.19445176159
  initial_state: [0.7645444207598622, -0.6105550988927833, 8.679604823403233, 57.28981804620074]
  metrics:
    stroke_amplitude_deg: 44.85349880872078
    mean_lift_N: 0.008713313495235613
    mean_lift_gf: 0.8885107039851134
    mean_drag_N: 0.007078123490061586
    lift_to_drag: 1.2310202707638545
    lift_coefficient: 1.587478488384446
    aero_power_W: 0.017199763303624178
    damping_power_W: 0.0005271280340325469
    input_power_W: 0.017727186897063207
    rotation_amplitude_deg: 65.70073812819913
    alpha_midstroke_deg: 26.67112545423241
    flip_phase_deg: -9.548208264515274
    flip_duration: 0.22475
    floquet_multipliers:
    - [0.39112595765947844, 0.0]
    - [-0.001202747711437502, 0.0029496556892887904]
    - [-0.001202747711437502, -0.0029496556892887904]
    - [0.00034696186800072746, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.667266262825219e-05}
  stable: true
  collocation_multipliers:
  - [0.39112595765947844, 0.0]
  - [-0.001202747711437502, 0.0029496556892887904]
  - [-0.001202747711437502, -0.0029496556892887904]
  - [0.00034696186800072746, 0.0]
  arclength: 2.820373883759553
  newton_iterations: 4
- parameter: 7.201858383495027
  frequency_hz: 7.2018583835
  initial_state: [0.764436602970224, -0.6120830668096225, 8.744837915202545, 56.91398643662613]
  metrics:
    stroke_amplitude_deg: 44.86340730506745
    mean_lift_N: 0.008742619663907842
    mean_lift_gf: 0.8914991015186472
    mean_drag_N: 0.007102539700136304
    lift_to_drag: 1.2309145788710008
    lift_coefficient: 1.5888412009572455
    aero_power_W: 0.017301179479686346
    damping_power_W: 0.0005273648107421566
    input_power_W: 0.017829047803038095
    rotation_amplitude_deg: 65.70468256373994
    alpha_midstroke_deg: 26.55677266952938
    flip_phase_deg: -9.576848559601263
    flip_duration: 0.22675
    floquet_multipliers:
    - [0.2753851314139051, 0.0]
    - [-0.005571217622500527, 0.016454021671813663]
    - [-0.005571217622500527, -0.016454021671813663]
    - [1.6600327318698015e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8241138570875683e-05}
  stable: true
  collocation_multipliers:
  - [0.2753851314139051, 0.0]
  - [-0.005571217622500527, 0.016454021671813663]
  - [-0.005571217622500527, -0.016454021671813663]
  - [1.6600327318698015e-05, 0.0]
  arclength: 2.8382195904291754
  newton_iterations: 5
- parameter: 7.206549073761384
  frequency_hz: 7.20654907376
  initial_state: [0.7644076355732081, -0.6133370220405662, 8.790432856767877, 56.677350873425056]
  metrics:
    stroke_amplitude_deg: 44.87286005034669
    mean_lift_N: 0.008761996368928306
    mean_lift_gf: 0.893474975544993
    mean_drag_N: 0.00711950380654593
    lift_to_drag: 1.2307032353676401
    lift_coefficient: 1.5896204508809424
    aero_power_W: 0.017369915447534662
    damping_power_W: 0.0005277943082436691
    input_power_W: 0.017897627493754852
    rotation_amplitude_deg: 65.70726536538305
    alpha_midstroke_deg: 26.469577487619212
    flip_phase_deg: -9.598494611523709
    flip_duration: 0.22825
    floquet_multipliers:
    - [0.21506341527173914, 0.0]
    - [0.013520492639309248, 0.0]
    - [0.01053142766401576, 0.0]
    - [4.485095192860352e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.596252967458761e-06}
  stable: true
  collocation_multipliers:
  - [0.21506341527173914, 0.0]
  - [0.013520492639309248, 0.0]
  - [0.01053142766401576, 0.0]
  - [4.485095192860352e-05, 0.0]
  arclength: 2.84981929976443
  newton_iterations: 4
- parameter: 7.213053655414026
  frequency_hz: 7.21305365541
  initial_state: [0.7644482705469199, -0.615278808044607, 8.852963349453324, 56.3810428191866]
  metrics:
    stroke_amplitude_deg: 44.89016472457931
    mean_lift_N: 0.008788837301572594
    mean_lift_gf: 0.8962119889638759
    mean_drag_N: 0.007141923448727748
    lift_to_drag: 1.2305980825289053
    lift_coefficient: 1.5903886674572396
    aero_power_W: 0.017461475625791145
    damping_power_W: 0.0005286205051831456
    input_power_W: 0.017989585768638804
    rotation_amplitude_deg: 65.71369622952352
    alpha_midstroke_deg: 26.32872452937719
    flip_phase_deg: -9.631632426954303
    flip_duration: 0.22975
    floquet_multipliers:
    - [0.15568601942763308, 0.0]
    - [0.01280701771668658, 0.023136518729186865]
    - [0.01280701771668658, -0.023136518729186865]
    - [1.265519040140409e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.8369876997179368e-05}
  stable: true
  collocation_multipliers:
  - [0.15568601942763308, 0.0]
  - [0.01280701771668658, 0.023136518729186865]
  - [0.01280701771668658, -0.023136518729186865]
  - [1.265519040140409e-05, 0.0]
  arclength: 2.8648989219002607
  newton_iterations: 4
- parameter: 7.222296801283625
  frequency_hz: 7.22229680128
  initial_state: [0.7646400006678333, -0.6182414924657492, 8.937467782017993, 56.02315033344576]
  metrics:
    stroke_amplitude_deg: 44.9209695360132
    mean_lift_N: 0.008826244016689671
    mean_lift_gf: 0.9000264123517889
    mean_drag_N: 0.007170444413397102
    lift_to_drag: 1.2309200807970715
    lift_coefficient: 1.5908879608146653
    aero_power_W: 0.01758084496629305
    damping_power_W: 0.0005300418687779818
    input_power_W: 0.01811114553322757
    rotation_amplitude_deg: 65.72025794119294
    alpha_midstroke_deg: 26.18020290283599
    flip_phase_deg: -9.682330703071965
    flip_duration: 0.23175
    floquet_multipliers:
    - [0.04874163719034277, 0.0523369008570098]
    - [0.04874163719034277, -0.0523369008570098]
    - [0.0006408398809458227, 0.0]
    - [0.00041524174009678584, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4283920145258666e-05}
  stable: true
  collocation_multipliers:
  - [0.04874163719034277, 0.0523369008570098]
  - [0.04874163719034277, -0.0523369008570098]
  - [0.0006408398809458227, 0.0]
  - [0.00041524174009678584, 0.0]
  arclength: 2.8845024306768408
  newton_iterations: 5
- parameter: 7.2346095313478225
  frequency_hz: 7.23460953135
  initial_state: [0.7650225225264444, -0.6227567993740258, 9.056435743763222, 55.57418405162139]
  metrics:
    stroke_amplitude_deg: 44.97053332444673
    mean_lift_N: 0.008877628634588979
    mean_lift_gf: 0.9052661851487489
    mean_drag_N: 0.007210207744822083
    lift_to_drag: 1.231258369908181
    lift_coefficient: 1.5911945273012928
    aero_power_W: 0.01774495249199272
    damping_power_W: 0.0005325699432205888
    input_power_W: 0.018277931233562906
    rotation_amplitude_deg: 65.73002375795394
    alpha_midstroke_deg: 25.95500471495455
    flip_phase_deg: -9.75674567647698
    flip_duration: 0.23425
    floquet_multipliers:
    - [0.03372537045264157, 0.08050669101130599]
    - [0.03372537045264157, -0.08050669101130599]
    - [0.00025031623666304793, 0.0003406993838275405]
    - [0.00025031623666304793, -0.0003406993838275405]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.236567937446411e-05}
  stable: true
  collocation_multipliers:
  - [0.03372537045264157, 0.08050669101130599]
  - [0.03372537045264157, -0.08050669101130599]
  - [0.00025031623666304793, 0.0003406993838275405]
  - [0.00025031623666304793, -0.0003406993838275405]
  arclength: 2.9099869920863948
  newton_iterations: 9
- parameter: 7.241746442900798
  frequency_hz: 7.2417464429
  initial_state: [0.7653029857457281, -0.6256025625273918, 9.127695156998877, 55.32905779412808]
  metrics:
    stroke_amplitude_deg: 45.00306151053195
    mean_lift_N: 0.008908035133861042
    mean_lift_gf: 0.9083667851775113
    mean_drag_N: 0.007233773782038525
    lift_to_drag: 1.2314506096361089
    lift_coefficient: 1.5911962415202558
    aero_power_W: 0.017841599196424418
    damping_power_W: 0.0005343041213660049
    input_power_W: 0.0183761312007726
    rotation_amplitude_deg: 65.7372170613758
    alpha_midstroke_deg: 25.825826230318143
    flip_phase_deg: -9.802552552209535
    flip_duration: 0.23550000000000001
    floquet_multipliers:
    - [-0.0010902283107169179, 0.09461383465072017]
    - [-0.0010902283107169179, -0.09461383465072017]
    - [0.002035195232709045, 0.0]
    - [7.409574906045002e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.24010315167867e-05}
  stable: true
  collocation_multipliers:
  - [-0.0010902283107169179, 0.09461383465072017]
  - [-0.0010902283107169179, -0.09461383465072017]
  - [0.002035195232709045, 0.0]
  - [7.409574906045002e-05, 0.0]
  arclength: 2.925277728932127
  newton_iterations: 4
- parameter: 7.251048678815698
  frequency_hz: 7.25104867882
  initial_state: [0.7657209517468332, -0.6295610101108173, 9.224140300232374, 55.01865427344229]
  metrics:
    stroke_amplitude_deg: 45.049267403124276
    mean_lift_N: 0.008948587800576988
    mean_lift_gf: 0.9125020063504854
    mean_drag_N: 0.007265680448540186
    lift_to_drag: 1.2316241904603622
    lift_coefficient: 1.5910724934896794
    aero_power_W: 0.01797132017628545
    damping_power_W: 0.0005368768762050078
    input_power_W: 0.018507509591756767
    rotation_amplitude_deg: 65.747133734694
    alpha_midstroke_deg: 25.633987424275446
    flip_phase_deg: -9.864931086860953
    flip_duration: 0.23700000000000004
    floquet_multipliers:
    - [-0.00023732472924778078, 0.10128361943288715]
    - [-0.00023732472924778078, -0.10128361943288715]
    - [-0.0003426432193135582, 0.00011155196665174998]
    - [-0.0003426432193135582, -0.00011155196665174998]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.714496163208766e-05}
  stable: true
  collocation_multipliers:
  - [-0.00023732472924778078, 0.10128361943288715]
  - [-0.00023732472924778078, -0.10128361943288715]
  - [-0.0003426432193135582, 0.00011155196665174998]
  - [-0.0003426432193135582, -0.00011155196665174998]
  arclength: 2.945155686831579
  newton_iterations: 4
- parameter: 7.26414704746915
  frequency_hz: 7.26414704747
  initial_state: [0.7664221457611539, -0.6350544619633686, 9.350896575547244, 54.65188984292975]
  metrics:
    stroke_amplitude_deg: 45.11829533431409
    mean_lift_N: 0.009004273933993234
    mean_lift_gf: 0.9181804116587452
    mean_drag_N: 0.007305396174649039
    lift_to_drag: 1.232551078508184
    lift_coefficient: 1.5903277996970417
    aero_power_W: 0.018137822029002288
    damping_power_W: 0.0005405024992219502
    input_power_W: 0.01867869333182721
    rotation_amplitude_deg: 65.75857412088494
    alpha_midstroke_deg: 25.447380363490154
    flip_phase_deg: -9.952570614554334
    flip_duration: 0.23900000000000002
    floquet_multipliers:
    - [-0.01683878103258081, 0.10721500975100588]
    - [-0.01683878103258081, -0.10721500975100588]
    - [-0.00026723406491683773, 0.00020124669233413789]
    - [-0.00026723406491683773, -0.00020124669233413789]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9744614701957456e-05}
  stable: true
  collocation_multipliers:
  - [-0.01683878103258081, 0.10721500975100588]
  - [-0.01683878103258081, -0.10721500975100588]
  - [-0.00026723406491683773, 0.00020124669233413789]
  - [-0.00026723406491683773, -0.00020124669233413789]
  arclength: 2.9709970321008665
  newton_iterations: 5
- parameter: 7.272166055029909
  frequency_hz: 7.27216605503
  initial_state: [0.7668893197595311, -0.6386644490576904, 9.43339850798408, 54.42715754103916]
  metrics:
    stroke_amplitude_deg: 45.16392472683029
    mean_lift_N: 0.009039556817953157
    mean_lift_gf: 0.9217782645402005
    mean_drag_N: 0.007331662423193107
    lift_to_drag: 1.2329477676655252
    lift_coefficient: 1.589823037556004
    aero_power_W: 0.01824593261791551
    damping_power_W: 0.0005430261088583781
    input_power_W: 0.01878907247965526
    rotation_amplitude_deg: 65.76777761569306
    alpha_midstroke_deg: 25.329269280180952
    flip_phase_deg: -10.008459487590407
    flip_duration: 0.23975
    floquet_multipliers:
    - [-0.03977897514516032, 0.10923437482872878]
    - [-0.03977897514516032, -0.10923437482872878]
    - [0.0002308587462623003, 0.00020607469152702162]
    - [0.0002308587462623003, -0.00020607469152702162]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.0542041921221595e-06}
  stable: true
  collocation_multipliers:
  - [-0.03977897514516032, 0.10923437482872878]
  - [-0.03977897514516032, -0.10923437482872878]
  - [0.0002308587462623003, 0.00020607469152702162]
  - [0.0002308587462623003, -0.00020607469152702162]
  arclength: 2.9877939065259036
  newton_iterations: 3
- parameter: 7.282806907984045
  frequency_hz: 7.28280690798
  initial_state: [0.7675570305270729, -0.6435395781829708, 9.54290138550292, 54.14722860595792]
  metrics:
    stroke_amplitude_deg: 45.22716846736338
    mean_lift_N: 0.009086683922525547
    mean_lift_gf: 0.9265838918005177
    mean_drag_N: 0.007366135112821347
    lift_to_drag: 1.2335755159730164
    lift_coefficient: 1.5889916102722645
    aero_power_W: 0.018388421600573194
    damping_power_W: 0.0005465340977672976
    input_power_W: 0.018934822094801414
    rotation_amplitude_deg: 65.77768644369827
    alpha_midstroke_deg: 25.200743871800988
    flip_phase_deg: -10.083321525430927
    flip_duration: 0.24125000000000002
    floquet_multipliers:
    - [-0.03628325872642239, 0.11089755734914147]
    - [-0.03628325872642239, -0.11089755734914147]
    - [-0.0001743907517800585, 0.00025342248611292937]
    - [-0.0001743907517800585, -0.00025342248611292937]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.0559701278883136e-06}
  stable: true
  collocation_multipliers:
  - [-0.03628325872642239, 0.11089755734914147]
  - [-0.03628325872642239, -0.11089755734914147]
  - [-0.0001743907517800585, 0.00025342248611292937]
  - [-0.0001743907517800585, -0.00025342248611292937]
  arclength: 3.009629843278452
  newton_iterations: 4
- parameter: 7.297155225726139
  frequency_hz: 7.29715522573
  initial_state: [0.7685332866494873, -0.65015641296819, 9.688421232913376, 53.80539681207277]
  metrics:
    stroke_amplitude_deg: 45.31621621615134
    mean_lift_N: 0.009150257770880903
    mean_lift_gf: 0.9330666201894533
    mean_drag_N: 0.0074109769178202
    lift_to_drag: 1.234689821915176
    lift_coefficient: 1.5875647594073534
    aero_power_W: 0.01857588442948423
    damping_power_W: 0.000551415726820409
    input_power_W: 0.01912756619044472
    rotation_amplitude_deg: 65.7933608907423
    alpha_midstroke_deg: 25.106995463161866
    flip_phase_deg: -10.18428032035158
    flip_duration: 0.24300000000000002
    floquet_multipliers:
    - [-0.04689636730751289, 0.1114637466456091]
    - [-0.04689636730751289, -0.1114637466456091]
    - [-0.00016019564948268087, 0.00024566189676695284]
    - [-0.00016019564948268087, -0.00024566189676695284]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3908415604635975e-05}
  stable: true
  collocation_multipliers:
  - [-0.04689636730751289, 0.1114637466456091]
  - [-0.04689636730751289, -0.1114637466456091]
  - [-0.00016019564948268087, 0.00024566189676695284]
  - [-0.00016019564948268087, -0.00024566189676695284]
  arclength: 3.0380165610567644
  newton_iterations: 4
- parameter: 7.316309631216064
  frequency_hz: 7.31630963122
  initial_state: [0.7699468756559633, -0.659286266046999, 9.887302455403729, 53.377792272703864]
  metrics:
    stroke_amplitude_deg: 45.44257253919413
    mean_lift_N: 0.009236970902814327
    mean_lift_gf: 0.9419088988405141
    mean_drag_N: 0.007472126712305394
    lift_to_drag: 1.2361903455949854
    lift_coefficient: 1.5853756180420584
    aero_power_W: 0.01883112792231211
    damping_power_W: 0.0005584643268791202
    input_power_W: 0.01938964830535729
    rotation_amplitude_deg: 65.81409662362738
    alpha_midstroke_deg: 25.068757264093186
    flip_phase_deg: -10.320571059733018
    flip_duration: 0.24475
    floquet_multipliers:
    - [-0.07322664230177814, 0.11006417258744153]
    - [-0.07322664230177814, -0.11006417258744153]
    - [5.087749448670872e-05, 0.00026156561426466047]
    - [5.087749448670872e-05, -0.00026156561426466047]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.891035730807581e-06}
  stable: true
  collocation_multipliers:
  - [-0.07322664230177814, 0.11006417258744153]
  - [-0.07322664230177814, -0.11006417258744153]
  - [5.087749448670872e-05, 0.00026156561426466047]
  - [5.087749448670872e-05, -0.00026156561426466047]
  arclength: 3.074919294168571
  newton_iterations: 5
- parameter: 7.328176144096165
  frequency_hz: 7.3281761441
  initial_state: [0.7708789116433452, -0.6650035065336874, 10.01076107725043, 53.133787514958264]
  metrics:
    stroke_amplitude_deg: 45.524174146113104
    mean_lift_N: 0.009291256212908886
    mean_lift_gf: 0.9474444599235097
    mean_drag_N: 0.007509677971719125
    lift_to_drag: 1.2372376349424103
    lift_coefficient: 1.5838390846359653
    aero_power_W: 0.018988962385542152
    damping_power_W: 0.0005630275234468907
    input_power_W: 0.01955192178769217
    rotation_amplitude_deg: 65.8270051392179
    alpha_midstroke_deg: 25.054877907209384
    flip_phase_deg: -10.404710763844799
    flip_duration: 0.24575000000000002
    floquet_multipliers:
    - [-0.08254357587034872, 0.10838231657236186]
    - [-0.08254357587034872, -0.10838231657236186]
    - [5.469389330258901e-05, 0.0002509604574209442]
    - [5.469389330258901e-05, -0.0002509604574209442]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.4841228199422302e-06}
  stable: true
  collocation_multipliers:
  - [-0.08254357587034872, 0.10838231657236186]
  - [-0.08254357587034872, -0.10838231657236186]
  - [5.469389330258901e-05, 0.0002509604574209442]
  - [5.469389330258901e-05, -0.0002509604574209442]
  arclength: 3.098906070691245
  newton_iterations: 4
- parameter: 7.343935022825696
  frequency_hz: 7.34393502283
  initial_state: [0.7721764376284647, -0.6726752213204227, 10.175939982128327, 52.82884102901435]
  metrics:
    stroke_amplitude_deg: 45.63631835214875
    mean_lift_N: 0.009364191301828957
    mean_lift_gf: 0.954881769190188
    mean_drag_N: 0.007559649928973396
    lift_to_drag: 1.2387070022831888
    lift_coefficient: 1.5816267262237704
    aero_power_W: 0.019199710524531715
    damping_power_W: 0.0005693077826909603
    input_power_W: 0.019768767526763334
    rotation_amplitude_deg: 65.84548804440726
    alpha_midstroke_deg: 25.024219092536278
    flip_phase_deg: -10.51601828514408
    flip_duration: 0.2465
    floquet_multipliers:
    - [-0.08441436562450952, 0.10750410210321983]
    - [-0.08441436562450952, -0.10750410210321983]
    - [-2.461637903655416e-05, 0.0002525884309763381]
    - [-2.461637903655416e-05, -0.0002525884309763381]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.268569014238655e-05}
  stable: true
  collocation_multipliers:
  - [-0.08441436562450952, 0.10750410210321983]
  - [-0.08441436562450952, -0.10750410210321983]
  - [-2.461637903655416e-05, 0.0002525884309763381]
  - [-2.461637903655416e-05, -0.0002525884309763381]
  arclength: 3.130088880170721
  newton_iterations: 4
- parameter: 7.365224796215644
  frequency_hz: 7.36522479622
  initial_state: [0.7740245216155852, -0.6830293947604328, 10.397978008288538, 52.45606648305983]
  metrics:
    stroke_amplitude_deg: 45.79310963884422
    mean_lift_N: 0.009463579704500423
    mean_lift_gf: 0.9650165657487952
    mean_drag_N: 0.007625775410008561
    lift_to_drag: 1.2409990060918668
    lift_coefficient: 1.5783224373017612
    aero_power_W: 0.01948210781247198
    damping_power_W: 0.0005780254598131095
    input_power_W: 0.02006023365474663
    rotation_amplitude_deg: 65.86681584277626
    alpha_midstroke_deg: 24.994965895343775
    flip_phase_deg: -10.664072591247438
    flip_duration: 0.24725000000000003
    floquet_multipliers:
    - [-0.08585197554640321, 0.1064395306583752]
    - [-0.08585197554640321, -0.1064395306583752]
    - [-0.0001260400517509366, 0.00021349315178742514]
    - [-0.0001260400517509366, -0.00021349315178742514]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.004052458525188e-06}
  stable: true
  collocation_multipliers:
  - [-0.08585197554640321, 0.1064395306583752]
  - [-0.08585197554640321, -0.1064395306583752]
  - [-0.0001260400517509366, 0.00021349315178742514]
  - [-0.0001260400517509366, -0.00021349315178742514]
  arclength: 3.1706265324940404
  newton_iterations: 5
- parameter: 7.378403502579443
  frequency_hz: 7.37840350258
  initial_state: [0.7752164682294617, -0.6894654798596884, 10.536312527321568, 52.240864493630944]
  metrics:
    stroke_amplitude_deg: 45.893237815191604
    mean_lift_N: 0.009525911947139705
    mean_lift_gf: 0.9713726855898502
    mean_drag_N: 0.007666606994209423
    lift_to_drag: 1.2425199249595826
    lift_coefficient: 1.576147774000037
    aero_power_W: 0.019658160335229803
    damping_power_W: 0.0005836057767189491
    input_power_W: 0.020241954649300918
    rotation_amplitude_deg: 65.88227325122546
    alpha_midstroke_deg: 24.987143579607746
    flip_phase_deg: -10.754550468996179
    flip_duration: 0.24750000000000003
    floquet_multipliers:
    - [-0.11256658846362616, 0.09926122605956422]
    - [-0.11256658846362616, -0.09926122605956422]
    - [4.6314839265805674e-05, 0.00022018495684460117]
    - [4.6314839265805674e-05, -0.00022018495684460117]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.314187065049372e-06}
  stable: true
  collocation_multipliers:
  - [-0.11256658846362616, 0.09926122605956422]
  - [-0.11256658846362616, -0.09926122605956422]
  - [4.6314839265805674e-05, 0.00022018495684460117]
  - [4.6314839265805674e-05, -0.00022018495684460117]
  arclength: 3.196976006504198
  newton_iterations: 3
- parameter: 7.395798970489046
  frequency_hz: 7.39579897049
  initial_state: [0.77684717124269, -0.6980795979466307, 10.722939083244944, 51.9659786768623]
  metrics:
    stroke_amplitude_deg: 46.02985881481152
    mean_lift_N: 0.009609850239958681
    mean_lift_gf: 0.9799320093975701
    mean_drag_N: 0.00772179772172755
    lift_to_drag: 1.2445094505543106
    lift_coefficient: 1.5731846837539167
    aero_power_W: 0.019896581296848417
    damping_power_W: 0.0005912996585880975
    input_power_W: 0.020487401428557234
    rotation_amplitude_deg: 65.90045518662049
    alpha_midstroke_deg: 25.001923475402513
    flip_phase_deg: -10.873231162092848
    flip_duration: 0.24775
    floquet_multipliers:
    - [-0.14482035167086676, 0.08329442290704772]
    - [-0.14482035167086676, -0.08329442290704772]
    - [0.0003505768099333719, 0.0]
    - [0.00011526035545143449, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.340593954549754e-05}
  stable: true
  collocation_multipliers:
  - [-0.14482035167086676, 0.08329442290704772]
  - [-0.14482035167086676, -0.08329442290704772]
  - [0.0003505768099333719, 0.0]
  - [0.00011526035545143449, 0.0]
  arclength: 3.2312303227174026
  newton_iterations: 4
- parameter: 7.419341691650821
  frequency_hz: 7.41934169165
  initial_state: [0.7791422325527568, -0.7095365464297141, 10.97132813726857, 51.63787994858617]
  metrics:
    stroke_amplitude_deg: 46.21886331874191
    mean_lift_N: 0.009723836643008554
    mean_lift_gf: 0.9915553877224693
    mean_drag_N: 0.007793575599196383
    lift_to_drag: 1.2476733585558861
    lift_coefficient: 1.5688483280515821
    aero_power_W: 0.020213255205066984
    damping_power_W: 0.0006017701435523575
    input_power_W: 0.020814995731301855
    rotation_amplitude_deg: 65.92654279412497
    alpha_midstroke_deg: 24.983303411477536
    flip_phase_deg: -11.02903120065505
    flip_duration: 0.24625000000000002
    floquet_multipliers:
    - [-0.05648912282141731, 0.1022137774785818]
    - [-0.05648912282141731, -0.1022137774785818]
    - [-0.00028225309975761015, 6.847084798872499e-06]
    - [-0.00028225309975761015, -6.847084798872499e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.422883668496278e-06}
  stable: true
  collocation_multipliers:
  - [-0.05648912282141731, 0.1022137774785818]
  - [-0.05648912282141731, -0.1022137774785818]
  - [-0.00028225309975761015, 6.847084798872499e-06]
  - [-0.00028225309975761015, -6.847084798872499e-06]
  arclength: 3.275760933794569
  newton_iterations: 5
- parameter: 7.4340581995553245
  frequency_hz: 7.43405819956
  initial_state: [0.780630169191369, -0.7165502974362332, 11.123431148381318, 51.45975035589198]
  metrics:
    stroke_amplitude_deg: 46.33926147319188
    mean_lift_N: 0.00979519457776579
    mean_lift_gf: 0.9988318720221269
    mean_drag_N: 0.007836402407458155
    lift_to_drag: 1.2499606411793491
    lift_coefficient: 1.5659414112354955
    aero_power_W: 0.020406727805608278
    damping_power_W: 0.000608321292710081
    input_power_W: 0.021016225728459872
    rotation_amplitude_deg: 65.94051077313294
    alpha_midstroke_deg: 24.980479638245733
    flip_phase_deg: -11.123340963835286
    flip_duration: 0.24450000000000002
    floquet_multipliers:
    - [-0.07273130401677305, 0.1035340493259215]
    - [-0.07273130401677305, -0.1035340493259215]
    - [-0.00025220171797210307, 5.929292180867696e-05]
    - [-0.00025220171797210307, -5.929292180867696e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.598674836842361e-05}
  stable: true
  collocation_multipliers:
  - [-0.07273130401677305, 0.1035340493259215]
  - [-0.07273130401677305, -0.1035340493259215]
  - [-0.00025220171797210307, 5.929292180867696e-05]
  - [-0.00025220171797210307, -5.929292180867696e-05]
  arclength: 3.3047058309947266
  newton_iterations: 3
- parameter: 7.453481485302153
  frequency_hz: 7.4534814853
  initial_state: [0.7826441321158369, -0.7259092928574056, 11.329499929187296, 51.22773176651378]
  metrics:
    stroke_amplitude_deg: 46.50266028589055
    mean_lift_N: 0.00989140525742252
    mean_lift_gf: 1.0086426310128862
    mean_drag_N: 0.007894873442374849
    lift_to_drag: 1.2528896542320123
    lift_coefficient: 1.5620560598347093
    aero_power_W: 0.020670783468380943
    damping_power_W: 0.0006173254505607976
    input_power_W: 0.02128965370191667
    rotation_amplitude_deg: 65.96397309642914
    alpha_midstroke_deg: 24.960826374418303
    flip_phase_deg: -11.24634700000768
    flip_duration: 0.2415
    floquet_multipliers:
    - [-0.18801955680199778, 0.04734029080952879]
    - [-0.18801955680199778, -0.04734029080952879]
    - [0.0006598716019326182, 0.0]
    - [4.258161695862776e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.256026784453205e-05}
  stable: true
  collocation_multipliers:
  - [-0.18801955680199778, 0.04734029080952879]
  - [-0.18801955680199778, -0.04734029080952879]
  - [0.0006598716019326182, 0.0]
  - [4.258161695862776e-05, 0.0]
  arclength: 3.342334197354932
  newton_iterations: 4
- parameter: 7.479248919467516
  frequency_hz: 7.47924891947
  initial_state: [0.7854100892540709, -0.7386472092540407, 11.617317891256732, 50.91250770130591]
  metrics:
    stroke_amplitude_deg: 46.72918284353117
    mean_lift_N: 0.010023756724316525
    mean_lift_gf: 1.022138724673209
    mean_drag_N: 0.007977954876125317
    lift_to_drag: 1.256431865052714
    lift_coefficient: 1.5568642321197317
    aero_power_W: 0.021044621351634964
    damping_power_W: 0.0006301290559260697
    input_power_W: 0.02167322271126805
    rotation_amplitude_deg: 65.99345041059192
    alpha_midstroke_deg: 24.954036271355694
    flip_phase_deg: -11.407857944598103
    flip_duration: 0.23550000000000001
    floquet_multipliers:
    - [-0.18218090480623514, 0.052001948063598424]
    - [-0.18218090480623514, -0.052001948063598424]
    - [0.00016275721407422203, 4.140746675762259e-05]
    - [0.00016275721407422203, -4.140746675762259e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.04877310280547e-05}
  stable: true
  collocation_multipliers:
  - [-0.18218090480623514, 0.052001948063598424]
  - [-0.18218090480623514, -0.052001948063598424]
  - [0.00016275721407422203, 4.140746675762259e-05]
  - [0.00016275721407422203, -4.140746675762259e-05]
  arclength: 3.391251073623199
  newton_iterations: 5
- parameter: 7.51491327993071
  frequency_hz: 7.51491327993
  initial_state: [0.7894049646518073, -0.7553260920487692, 11.995527488668115, 50.58424316947695]
  metrics:
    stroke_amplitude_deg: 47.046838509347424
    mean_lift_N: 0.010205468909127127
    mean_lift_gf: 1.0406682107679102
    mean_drag_N: 0.008081851351246276
    lift_to_drag: 1.2627637487484071
    lift_coefficient: 1.548947503964871
    aero_power_W: 0.021533490037887806
    damping_power_W: 0.0006473019469080592
    input_power_W: 0.022181129242374864
    rotation_amplitude_deg: 66.03078066067737
    alpha_midstroke_deg: 24.967587987472296
    flip_phase_deg: -11.616643649295758
    flip_duration: 0.22575000000000003
    floquet_multipliers:
    - [-0.1182481622870718, 0.08917908409406437]
    - [-0.1182481622870718, -0.08917908409406437]
    - [-0.00013918246208185505, 0.00015684919705623372]
    - [-0.00013918246208185505, -0.00015684919705623372]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5204707357918964e-05}
  stable: true
  collocation_multipliers:
  - [-0.1182481622870718, 0.08917908409406437]
  - [-0.1182481622870718, -0.08917908409406437]
  - [-0.00013918246208185505, 0.00015684919705623372]
  - [-0.00013918246208185505, -0.00015684919705623372]
  arclength: 3.4548430127719465
  newton_iterations: 6
- parameter: 7.55008774464265
  frequency_hz: 7.55008774464
  initial_state: [0.7935203775997626, -0.7718179135164643, 12.382592901377814, 50.27798268219455]
  metrics:
    stroke_amplitude_deg: 47.374701981806666
    mean_lift_N: 0.010391068325016965
    mean_lift_gf: 1.0595940841181204
    mean_drag_N: 0.008188647108025148
    lift_to_drag: 1.2689603286034112
    lift_coefficient: 1.5409047427815397
    aero_power_W: 0.022041314984843723
    damping_power_W: 0.0006652060971485518
    input_power_W: 0.022705478942285258
    rotation_amplitude_deg: 66.06955168674047
    alpha_midstroke_deg: 24.973725945698924
    flip_phase_deg: -11.814260879041324
    flip_duration: 0.217
    floquet_multipliers:
    - [-0.2052547738903664, 0.020776899648154525]
    - [-0.2052547738903664, -0.020776899648154525]
    - [0.0003659730098999538, 0.0]
    - [5.8079992283712545e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.589816007255999e-05}
  stable: true
  collocation_multipliers:
  - [-0.2052547738903664, 0.020776899648154525]
  - [-0.2052547738903664, -0.020776899648154525]
  - [0.0003659730098999538, 0.0]
  - [5.8079992283712545e-05, 0.0]
  arclength: 3.5184349519206934
  newton_iterations: 6
- parameter: 7.5852021169071895
  frequency_hz: 7.58520211691
  initial_state: [0.7978069871878176, -0.7876679576087087, 12.763225436687383, 50.03833556167852]
  metrics:
    stroke_amplitude_deg: 47.71076816449095
    mean_lift_N: 0.010578507288448714
    mean_lift_gf: 1.0787075391136334
    mean_drag_N: 0.008290550463286346
    lift_to_drag: 1.275971642087494
    lift_coefficient: 1.5323918294901662
    aero_power_W: 0.022543339194475445
    damping_power_W: 0.0006831264332934824
    input_power_W: 0.02322636127342021
    rotation_amplitude_deg: 66.10668131612667
    alpha_midstroke_deg: 24.950386141270187
    flip_phase_deg: -11.998772692347007
    flip_duration: 0.20925000000000002
    floquet_multipliers:
    - [-0.07060874006229437, 0.09328744722714225]
    - [-0.07060874006229437, -0.09328744722714225]
    - [-0.00025403998514284416, 1.7071782314649388e-05]
    - [-0.00025403998514284416, -1.7071782314649388e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.492927130864619e-06}
  stable: true
  collocation_multipliers:
  - [-0.07060874006229437, 0.09328744722714225]
  - [-0.07060874006229437, -0.09328744722714225]
  - [-0.00025403998514284416, 1.7071782314649388e-05]
  - [-0.00025403998514284416, -1.7071782314649388e-05]
  arclength: 3.5820268910694404
  newton_iterations: 5
- parameter: 7.606706197653025
  frequency_hz: 7.60670619765
  initial_state: [0.8005247503170435, -0.7970181490272665, 12.99215812309182, 49.926235927591826]
  metrics:
    stroke_amplitude_deg: 47.920631946850555
    mean_lift_N: 0.01069406243931043
    mean_lift_gf: 1.0904908851963138
    mean_drag_N: 0.008349987814149482
    lift_to_drag: 1.2807279097088973
    lift_coefficient: 1.5269222680615502
    aero_power_W: 0.022846201648793356
    damping_power_W: 0.0006940356085660573
    input_power_W: 0.0235424308600091
    rotation_amplitude_deg: 66.1289473382735
    alpha_midstroke_deg: 24.91503977927959
    flip_phase_deg: -12.105230510926585
    flip_duration: 0.20525000000000002
    floquet_multipliers:
    - [-0.1295384837273262, 0.07688819515655126]
    - [-0.1295384837273262, -0.07688819515655126]
    - [-0.00010179461403400338, 0.00016613959540319497]
    - [-0.00010179461403400338, -0.00016613959540319497]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.317655694657995e-05}
  stable: true
  collocation_multipliers:
  - [-0.1295384837273262, 0.07688819515655126]
  - [-0.1295384837273262, -0.07688819515655126]
  - [-0.00010179461403400338, 0.00016613959540319497]
  - [-0.00010179461403400338, -0.00016613959540319497]
  arclength: 3.623361651516126
  newton_iterations: 4
- parameter: 7.635409862728845
  frequency_hz: 7.63540986273
  initial_state: [0.8042270596505207, -0.8096162906647251, 13.311624587566905, 49.762872175346224]
  metrics:
    stroke_amplitude_deg: 48.20951257460641
    mean_lift_N: 0.010853171166360993
    mean_lift_gf: 1.1067154600562876
    mean_drag_N: 0.008434746065580697
    lift_to_drag: 1.2867217438411167
    lift_coefficient: 1.5196341099463582
    aero_power_W: 0.023275511765534378
    damping_power_W: 0.0007092987711188188
    input_power_W: 0.02398658514079481
    rotation_amplitude_deg: 66.15700949552284
    alpha_midstroke_deg: 24.904910431714057
    flip_phase_deg: -12.243442951561262
    flip_duration: 0.20075
    floquet_multipliers:
    - [-0.23018246616807891, 0.026478731557733004]
    - [-0.23018246616807891, -0.026478731557733004]
    - [0.0004803722161860457, 0.0]
    - [3.18876505638889e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.398319232179883e-05}
  stable: true
  collocation_multipliers:
  - [-0.23018246616807891, 0.026478731557733004]
  - [-0.23018246616807891, -0.026478731557733004]
  - [0.0004803722161860457, 0.0]
  - [3.18876505638889e-05, 0.0]
  arclength: 3.677096840096817
  newton_iterations: 4
- parameter: 7.674251119617674
  frequency_hz: 7.67425111962
  initial_state: [0.8094232511720884, -0.8262527919965513, 13.75014095870993, 49.571212361865406]
  metrics:
    stroke_amplitude_deg: 48.61305146939637
    mean_lift_N: 0.011073536557421488
    mean_lift_gf: 1.1291864762606483
    mean_drag_N: 0.008550474323151295
    lift_to_drag: 1.2950786282626148
    lift_coefficient: 1.5094583588951858
    aero_power_W: 0.02387322972493422
    damping_power_W: 0.000730493352137656
    input_power_W: 0.02460328534906846
    rotation_amplitude_deg: 66.20107011570602
    alpha_midstroke_deg: 24.94797884294772
    flip_phase_deg: -12.418915137058779
    flip_duration: 0.19500000000000003
    floquet_multipliers:
    - [-0.24136766276423433, 0.05691605220390006]
    - [-0.24136766276423433, -0.05691605220390006]
    - [0.000572047084661334, 0.0]
    - [2.1893782966342394e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.7791445215727874e-05}
  stable: true
  collocation_multipliers:
  - [-0.24136766276423433, 0.05691605220390006]
  - [-0.24136766276423433, -0.05691605220390006]
  - [0.000572047084661334, 0.0]
  - [2.1893782966342394e-05, 0.0]
  arclength: 3.746952585251716
  newton_iterations: 5
- parameter: 7.698225067152275
  frequency_hz: 7.69822506715
  initial_state: [0.81272987245161, -0.8361600882948503, 14.02149205324016, 49.47352377840406]
  metrics:
    stroke_amplitude_deg: 48.868064468796234
    mean_lift_N: 0.011211810519766486
    mean_lift_gf: 1.1432864963842377
    mean_drag_N: 0.00862142979564148
    lift_to_drag: 1.30045836775642
    lift_coefficient: 1.5029925789454033
    aero_power_W: 0.024247605203632887
    damping_power_W: 0.0007436968300408844
    input_power_W: 0.024989525258490693
    rotation_amplitude_deg: 66.22690596980173
    alpha_midstroke_deg: 24.915728184848398
    flip_phase_deg: -12.519806697650871
    flip_duration: 0.19175000000000003
    floquet_multipliers:
    - [-0.2438093630777532, 0.06928400839078828]
    - [-0.2438093630777532, -0.06928400839078828]
    - [0.0005902202530758051, 0.0]
    - [1.950910701758438e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.110079782227279e-05}
  stable: true
  collocation_multipliers:
  - [-0.2438093630777532, 0.06928400839078828]
  - [-0.2438093630777532, -0.06928400839078828]
  - [0.0005902202530758051, 0.0]
  - [1.950910701758438e-05, 0.0]
  arclength: 3.7923588196024
  newton_iterations: 4
- parameter: 7.730115765492477
  frequency_hz: 7.73011576549
  initial_state: [0.8172066162788236, -0.8487581227151325, 14.380491569143231, 49.36555412238991]
  metrics:
    stroke_amplitude_deg: 49.21131917840535
    mean_lift_N: 0.011397477186642338
    mean_lift_gf: 1.1622192274265257
    mean_drag_N: 0.008714352983974794
    lift_to_drag: 1.307897121863397
    lift_coefficient: 1.4942363347834817
    aero_power_W: 0.024748341813255456
    damping_power_W: 0.0007611219873190432
    input_power_W: 0.025506984123688722
    rotation_amplitude_deg: 66.2597335421052
    alpha_midstroke_deg: 24.905090369269246
    flip_phase_deg: -12.644213249370672
    flip_duration: 0.1885
    floquet_multipliers:
    - [-0.18273561263978894, 0.029190706047537512]
    - [-0.18273561263978894, -0.029190706047537512]
    - [9.847882465755654e-05, 0.00010162105187657058]
    - [9.847882465755654e-05, -0.00010162105187657058]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.721560470467416e-05}
  stable: true
  collocation_multipliers:
  - [-0.18273561263978894, 0.029190706047537512]
  - [-0.18273561263978894, -0.029190706047537512]
  - [9.847882465755654e-05, 0.00010162105187657058]
  - [9.847882465755654e-05, -0.00010162105187657058]
  arclength: 3.851386924258289
  newton_iterations: 4
- parameter: 7.7736324666516
  frequency_hz: 7.77363246665
  initial_state: [0.8234514209469047, -0.8641536432027069, 14.855755710342336, 49.271412682456784]
  metrics:
    stroke_amplitude_deg: 49.682812910563506
    mean_lift_N: 0.01165279618148273
    mean_lift_gf: 1.1882545192785232
    mean_drag_N: 0.008835983643299053
    lift_to_drag: 1.318788790461361
    lift_coefficient: 1.4821165654904582
    aero_power_W: 0.02542673771092034
    damping_power_W: 0.0007840970655630204
    input_power_W: 0.026210773321553894
    rotation_amplitude_deg: 66.3002628028218
    alpha_midstroke_deg: 24.93716426835445
    flip_phase_deg: -12.788378180587001
    flip_duration: 0.18425000000000002
    floquet_multipliers:
    - [-0.12882653713461037, 0.06435579087454393]
    - [-0.12882653713461037, -0.06435579087454393]
    - [3.529152626594725e-05, 0.00017254142090414608]
    - [3.529152626594725e-05, -0.00017254142090414608]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.344643887969899e-06}
  stable: true
  collocation_multipliers:
  - [-0.12882653713461037, 0.06435579087454393]
  - [-0.12882653713461037, -0.06435579087454393]
  - [3.529152626594725e-05, 0.00017254142090414608]
  - [3.529152626594725e-05, -0.00017254142090414608]
  arclength: 3.9281234603109456
  newton_iterations: 5
- parameter: 7.801016802983146
  frequency_hz: 7.80101680298
  initial_state: [0.827249022748483, -0.8715028303715837, 15.138404416391637, 49.20796347942619]
  metrics:
    stroke_amplitude_deg: 49.96745215728975
    mean_lift_N: 0.011814777466824447
    mean_lift_gf: 1.2047720135647186
    mean_drag_N: 0.008912850808093757
    lift_to_drag: 1.3255890535153412
    lift_coefficient: 1.4752352459142282
    aero_power_W: 0.025857036774781756
    damping_power_W: 0.000797155041474862
    input_power_W: 0.02665640092926498
    rotation_amplitude_deg: 66.32604217011081
    alpha_midstroke_deg: 24.894094483303167
    flip_phase_deg: -12.847656843430745
    flip_duration: 0.18250000000000002
    floquet_multipliers:
    - [-0.16839434909311313, 0.03416028498522818]
    - [-0.16839434909311313, -0.03416028498522818]
    - [0.0009243187532386949, 0.0]
    - [2.242785179386198e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.28736412775768e-05}
  stable: true
  collocation_multipliers:
  - [-0.16839434909311313, 0.03416028498522818]
  - [-0.16839434909311313, -0.03416028498522818]
  - [0.0009243187532386949, 0.0]
  - [2.242785179386198e-05, 0.0]
  arclength: 3.9780022087451723
  newton_iterations: 4
- parameter: 7.82090388907879
  frequency_hz: 7.82090388908
  initial_state: [0.8292800946479651, -0.8717002538455846, 15.307431734099671, 49.04703215183109]
  metrics:
    stroke_amplitude_deg: 50.12426467555713
    mean_lift_N: 0.011931923679222111
    mean_lift_gf: 1.2167176027718039
    mean_drag_N: 0.008976470140565119
    lift_to_drag: 1.3292445128627064
    lift_coefficient: 1.473035152826796
    aero_power_W: 0.026183312261164004
    damping_power_W: 0.0008029356566283291
    input_power_W: 0.026987955596290747
    rotation_amplitude_deg: 66.33787677882313
    alpha_midstroke_deg: 24.878242890489144
    flip_phase_deg: -12.825832866942553
    flip_duration: 0.18250000000000002
    floquet_multipliers:
    - [-0.22582190107649808, 0.08046626184521896]
    - [-0.22582190107649808, -0.08046626184521896]
    - [0.0031240675973463502, 0.0]
    - [3.291657609751085e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.327557833423344e-05}
  stable: true
  collocation_multipliers:
  - [-0.22582190107649808, 0.08046626184521896]
  - [-0.22582190107649808, -0.08046626184521896]
  - [0.0031240675973463502, 0.0]
  - [3.291657609751085e-06, 0.0]
  arclength: 4.01042339522742
  newton_iterations: 3
- parameter: 7.833537255802078
  frequency_hz: 7.8335372558
  initial_state: [0.8291916255123519, -0.8640879741902098, 15.35400962387798, 48.64443671318437]
  metrics:
    stroke_amplitude_deg: 50.13258126432028
    mean_lift_N: 0.01200142411313804
    mean_lift_gf: 1.2238046746991114
    mean_drag_N: 0.009026879181759073
    lift_to_drag: 1.329520853385269
    lift_coefficient: 1.476350226750925
    aero_power_W: 0.026402339127950248
    damping_power_W: 0.000800237126890394
    input_power_W: 0.027202684282263002
    rotation_amplitude_deg: 66.33624468813227
    alpha_midstroke_deg: 24.905990402115137
    flip_phase_deg: -12.725713889386869
    flip_duration: 0.18525
    floquet_multipliers:
    - [0.30727800766958147, 0.0]
    - [0.01508045346982535, 0.0]
    - [0.01348008874611151, 0.0]
    - [9.248783357181282e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.971204504656212e-06}
  stable: true
  collocation_multipliers:
  - [0.30727800766958147, 0.0]
  - [0.01508045346982535, 0.0]
  - [0.01348008874611151, 0.0]
  - [9.248783357181282e-06, 0.0]
  arclength: 4.0314971664408805
  newton_iterations: 5
- parameter: 7.8394545234710975
  frequency_hz: 7.83945452347
  initial_state: [0.8288955948276712, -0.8596706295289809, 15.36106386635683, 48.371676974258236]
  metrics:
    stroke_amplitude_deg: 50.11897763629331
    mean_lift_N: 0.012030118938042475
    mean_lift_gf: 1.2267307325174728
    mean_drag_N: 0.00904706375888404
    lift_to_drag: 1.329726335379159
    lift_coefficient: 1.4784491614743915
    aero_power_W: 0.026490741625000546
    damping_power_W: 0.0007976736946143312
    input_power_W: 0.02729135328092613
    rotation_amplitude_deg: 66.33116448744347
    alpha_midstroke_deg: 24.896821428058836
    flip_phase_deg: -12.677372487859802
    flip_duration: 0.187
    floquet_multipliers:
    - [0.04521814646107236, 0.04924073536731496]
    - [0.04521814646107236, -0.04924073536731496]
    - [0.00788007676237248, 0.0]
    - [1.6331779862050256e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010765172694116784}
  stable: true
  collocation_multipliers:
  - [0.04521814646107236, 0.04924073536731496]
  - [0.04521814646107236, -0.04924073536731496]
  - [0.00788007676237248, 0.0]
  - [1.6331779862050256e-05, 0.0]
  arclength: 4.04519511772963
  newton_iterations: 4
- parameter: 7.846268645385377
  frequency_hz: 7.84626864539
  initial_state: [0.8286377131842222, -0.8565892136492254, 15.410134295404111, 47.98341066089105]
  metrics:
    stroke_amplitude_deg: 50.12144107430318
    mean_lift_N: 0.012070699371528515
    mean_lift_gf: 1.2308687851130116
    mean_drag_N: 0.009083409025960809
    lift_to_drag: 1.3288732608021825
    lift_coefficient: 1.4807152835505069
    aero_power_W: 0.02664681642095068
    damping_power_W: 0.00079698741611439
    input_power_W: 0.027439632100023613
    rotation_amplitude_deg: 66.33477355361093
    alpha_midstroke_deg: 24.91707680615413
    flip_phase_deg: -12.643399390179514
    flip_duration: 0.18875000000000003
    floquet_multipliers:
    - [-0.0648485585804081, 0.05346339623853601]
    - [-0.0648485585804081, -0.05346339623853601]
    - [0.002233743569275927, 0.0]
    - [3.586040856677242e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001520332716652678}
  stable: true
  collocation_multipliers:
  - [-0.0648485585804081, 0.05346339623853601]
  - [-0.0648485585804081, -0.05346339623853601]
  - [0.002233743569275927, 0.0]
  - [3.586040856677242e-05, 0.0]
  arclength: 4.063002454405004
  newton_iterations: 4
- parameter: 7.856507808244475
  frequency_hz: 7.85650780824
  initial_state: [0.8284513876512591, -0.8525773191151618, 15.44978166656048, 47.500686755775426]
  metrics:
    stroke_amplitude_deg: 50.124801878133525
    mean_lift_N: 0.012120409981469195
    mean_lift_gf: 1.2359378566043648
    mean_drag_N: 0.009113570414292397
    lift_to_drag: 1.3299299210396518
    lift_coefficient: 1.4827415254426701
    aero_power_W: 0.0267965871726137
    damping_power_W: 0.000794768787589685
    input_power_W: 0.02759423233570467
    rotation_amplitude_deg: 66.33188622288795
    alpha_midstroke_deg: 24.880645964397164
    flip_phase_deg: -12.613516847260826
    flip_duration: 0.191
    floquet_multipliers:
    - [-0.02981003720732483, 0.06625544539198007]
    - [-0.02981003720732483, -0.06625544539198007]
    - [-0.00021352502122222762, 0.000247883693186512]
    - [-0.00021352502122222762, -0.000247883693186512]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010423828669299787}
  stable: true
  collocation_multipliers:
  - [-0.02981003720732483, 0.06625544539198007]
  - [-0.02981003720732483, -0.06625544539198007]
  - [-0.00021352502122222762, 0.000247883693186512]
  - [-0.00021352502122222762, -0.000247883693186512]
  arclength: 4.086151992082991
  newton_iterations: 5
- parameter: 7.868587967914952
  frequency_hz: 7.86858796791
  initial_state: [0.8284537449038362, -0.8506521658326432, 15.543139246789943, 46.898137445026194]
  metrics:
    stroke_amplitude_deg: 50.15604952553212
    mean_lift_N: 0.012187114781412014
    mean_lift_gf: 1.242739853202879
    mean_drag_N: 0.00916084256942942
    lift_to_drag: 1.330348675795559
    lift_coefficient: 1.4844761300325695
    aero_power_W: 0.02702460979354012
    damping_power_W: 0.000794986282979997
    input_power_W: 0.02782167272476404
    rotation_amplitude_deg: 66.33693783912308
    alpha_midstroke_deg: 24.857484020037234
    flip_phase_deg: -12.609335334265593
    flip_duration: 0.1935
    floquet_multipliers:
    - [-0.015497033405576366, 0.07533797722520061]
    - [-0.015497033405576366, -0.07533797722520061]
    - [-0.0002854300061651781, 0.00011493495584353081]
    - [-0.0002854300061651781, -0.00011493495584353081]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.464138711088967e-05}
  stable: true
  collocation_multipliers:
  - [-0.015497033405576366, 0.07533797722520061]
  - [-0.015497033405576366, -0.07533797722520061]
  - [-0.0002854300061651781, 0.00011493495584353081]
  - [-0.0002854300061651781, -0.00011493495584353081]
  arclength: 4.116246391064373
  newton_iterations: 5
- parameter: 7.884604192479283
  frequency_hz: 7.88460419248
  initial_state: [0.8287213336396211, -0.850169322985457, 15.682206924695693, 46.135626486789626]
  metrics:
    stroke_amplitude_deg: 50.21672461102551
    mean_lift_N: 0.012276489093042683
    mean_lift_gf: 1.2518534966622326
    mean_drag_N: 0.009220377348065991
    lift_to_drag: 1.331451916728519
    lift_coefficient: 1.48569682560409
    aero_power_W: 0.027324483253139964
    damping_power_W: 0.0007967280861885656
    input_power_W: 0.02812350321874403
    rotation_amplitude_deg: 66.34504019822023
    alpha_midstroke_deg: 24.88055931573079
    flip_phase_deg: -12.632428414880863
    flip_duration: 0.196
    floquet_multipliers:
    - [-0.043969412505371494, 0.082660085247294]
    - [-0.043969412505371494, -0.082660085247294]
    - [-6.265336830092128e-05, 0.00024289842037127012]
    - [-6.265336830092128e-05, -0.00024289842037127012]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.149338287179713e-05}
  stable: true
  collocation_multipliers:
  - [-0.043969412505371494, 0.082660085247294]
  - [-0.043969412505371494, -0.082660085247294]
  - [-6.265336830092128e-05, 0.00024289842037127012]
  - [-6.265336830092128e-05, -0.00024289842037127012]
  arclength: 4.15536910974017
  newton_iterations: 5
- parameter: 7.894738505832168
  frequency_hz: 7.89473850583
  initial_state: [0.8289910945127866, -0.8509970719021357, 15.788559471600419, 45.65286705770816]
  metrics:
    stroke_amplitude_deg: 50.26668767758218
    mean_lift_N: 0.012336375229804283
    mean_lift_gf: 1.2579601831210743
    mean_drag_N: 0.009262241459012485
    lift_to_drag: 1.331899549843905
    lift_coefficient: 1.4861549962468912
    aero_power_W: 0.027533828909077653
    damping_power_W: 0.0007989781383228428
    input_power_W: 0.028332038346782204
    rotation_amplitude_deg: 66.35187557069598
    alpha_midstroke_deg: 24.85656061066214
    flip_phase_deg: -12.659171826813896
    flip_duration: 0.197
    floquet_multipliers:
    - [-0.07158920213954362, 0.07147707433516388]
    - [-0.07158920213954362, -0.07147707433516388]
    - [4.3785752162861985e-05, 0.0002265103086248002]
    - [4.3785752162861985e-05, -0.0002265103086248002]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.7131850129634615e-05}
  stable: true
  collocation_multipliers:
  - [-0.07158920213954362, 0.07147707433516388]
  - [-0.07158920213954362, -0.07147707433516388]
  - [4.3785752162861985e-05, 0.0002265103086248002]
  - [4.3785752162861985e-05, -0.0002265103086248002]
  arclength: 4.180798876879439
  newton_iterations: 4
- parameter: 7.907864615415853
  frequency_hz: 7.90786461542
  initial_state: [0.8294312705304951, -0.8527414408736335, 15.930088419210751, 45.05306200316528]
  metrics:
    stroke_amplitude_deg: 50.33762849589113
    mean_lift_N: 0.012414125862679485
    mean_lift_gf: 1.265888541212288
    mean_drag_N: 0.009314474544590081
    lift_to_drag: 1.3327779042447119
    lift_coefficient: 1.4863625758766787
    aero_power_W: 0.027801419996631983
    damping_power_W: 0.0008023262489771316
    input_power_W: 0.02860019215150199
    rotation_amplitude_deg: 66.36064185992535
    alpha_midstroke_deg: 24.887868143240766
    flip_phase_deg: -12.702785253386859
    flip_duration: 0.1985
    floquet_multipliers:
    - [-0.11577881429066206, 0.02762495721644658]
    - [-0.11577881429066206, -0.02762495721644658]
    - [0.0005487893023468267, 0.0]
    - [6.878552959085504e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012426818981830045}
  stable: true
  collocation_multipliers:
  - [-0.11577881429066206, 0.02762495721644658]
  - [-0.11577881429066206, -0.02762495721644658]
  - [0.0005487893023468267, 0.0]
  - [6.878552959085504e-05, 0.0]
  arclength: 4.213857574160487
  newton_iterations: 4
- parameter: 7.925175167776825
  frequency_hz: 7.92517516778
  initial_state: [0.8301714910791241, -0.8557110402608024, 16.109028484656513, 44.322915178861365]
  metrics:
    stroke_amplitude_deg: 50.43734733671813
    mean_lift_N: 0.012513867792916295
    mean_lift_gf: 1.2760593875499069
    mean_drag_N: 0.009374537914435228
    lift_to_drag: 1.334878359566611
    lift_coefficient: 1.4858737772171433
    aero_power_W: 0.028126179180326935
    damping_power_W: 0.0008067450249085312
    input_power_W: 0.028932397368876275
    rotation_amplitude_deg: 66.37115197032661
    alpha_midstroke_deg: 24.878403957431498
    flip_phase_deg: -12.772438368038308
    flip_duration: 0.2
    floquet_multipliers:
    - [-0.10127725501922191, 0.05567565832050304]
    - [-0.10127725501922191, -0.05567565832050304]
    - [0.0002724860971500465, 0.0]
    - [0.00014529831242810404, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.820921897601436e-05}
  stable: true
  collocation_multipliers:
  - [-0.10127725501922191, 0.05567565832050304]
  - [-0.10127725501922191, -0.05567565832050304]
  - [0.0002724860971500465, 0.0]
  - [0.00014529831242810404, 0.0]
  arclength: 4.256833880625851
  newton_iterations: 5
- parameter: 7.9478678624817904
  frequency_hz: 7.94786786248
  initial_state: [0.8313186732433772, -0.8611028045869565, 16.365744847204404, 43.393085270126264]
  metrics:
    stroke_amplitude_deg: 50.58545383392666
    mean_lift_N: 0.012649345406010872
    mean_lift_gf: 1.289874259406716
    mean_drag_N: 0.009456823173112841
    lift_to_drag: 1.3375892912933856
    lift_coefficient: 1.4846635464339195
    aero_power_W: 0.028573690647934927
    damping_power_W: 0.000814079569668004
    input_power_W: 0.029388584671537023
    rotation_amplitude_deg: 66.3875840411797
    alpha_midstroke_deg: 24.846127470961076
    flip_phase_deg: -12.879167602113531
    flip_duration: 0.2015
    floquet_multipliers:
    - [-0.1459732003432588, 0.019735837429586872]
    - [-0.1459732003432588, -0.019735837429586872]
    - [0.0013329466818423937, 0.0]
    - [1.7247636758837355e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7713275177924945e-05}
  stable: true
  collocation_multipliers:
  - [-0.1459732003432588, 0.019735837429586872]
  - [-0.1459732003432588, -0.019735837429586872]
  - [0.0013329466818423937, 0.0]
  - [1.7247636758837355e-05, 0.0]
  arclength: 4.312703079030824
  newton_iterations: 5
- parameter: 7.962169571673505
  frequency_hz: 7.96216957167
  initial_state: [0.8321229675484106, -0.8651167296674818, 16.535945224152822, 42.82600819912193]
  metrics:
    stroke_amplitude_deg: 50.686315318813186
    mean_lift_N: 0.01273649113705245
    mean_lift_gf: 1.2987606508902072
    mean_drag_N: 0.009509732902237573
    lift_to_drag: 1.3393111318673991
    lift_coefficient: 1.4836042942575607
    aero_power_W: 0.028863436655835656
    damping_power_W: 0.0008193351200190745
    input_power_W: 0.0296835867727807
    rotation_amplitude_deg: 66.39860105182663
    alpha_midstroke_deg: 24.852311074369787
    flip_phase_deg: -12.952542582758184
    flip_duration: 0.20225
    floquet_multipliers:
    - [-0.14624175730524824, 0.011080523231977732]
    - [-0.14624175730524824, -0.011080523231977732]
    - [0.0011676159248385834, 0.0]
    - [1.8799023666092243e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.745614713635151e-05}
  stable: true
  collocation_multipliers:
  - [-0.14624175730524824, 0.011080523231977732]
  - [-0.14624175730524824, -0.011080523231977732]
  - [0.0011676159248385834, 0.0]
  - [1.8799023666092243e-05, 0.0]
  arclength: 4.349018057994056
  newton_iterations: 4
- parameter: 7.980831684263649
  frequency_hz: 7.98083168426
  initial_state: [0.8332628058262256, -0.8709117533195196, 16.765221345635194, 42.10741359560855]
  metrics:
    stroke_amplitude_deg: 50.825609662276655
    mean_lift_N: 0.012852134284606862
    mean_lift_gf: 1.3105529701383103
    mean_drag_N: 0.009579249994961181
    lift_to_drag: 1.3416639393864096
    lift_coefficient: 1.481925355912094
    aero_power_W: 0.02924811241038271
    damping_power_W: 0.0008268218941252915
    input_power_W: 0.030075124580268155
    rotation_amplitude_deg: 66.41546072460339
    alpha_midstroke_deg: 24.912354381055614
    flip_phase_deg: -13.053773424109409
    flip_duration: 0.20275
    floquet_multipliers:
    - [-0.1409872211835108, 0.004583458085485509]
    - [-0.1409872211835108, -0.004583458085485509]
    - [0.000930039240177684, 0.0]
    - [2.5367832964460227e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.326682359872469e-06}
  stable: true
  collocation_multipliers:
  - [-0.1409872211835108, 0.004583458085485509]
  - [-0.1409872211835108, -0.004583458085485509]
  - [0.000930039240177684, 0.0]
  - [2.5367832964460227e-05, 0.0]
  arclength: 4.396227530646257
  newton_iterations: 4
- parameter: 8.005290233787564
  frequency_hz: 8.00529023379
  initial_state: [0.8348882024296727, -0.8793203675726395, 17.079064190227655, 41.19432771506105]
  metrics:
    stroke_amplitude_deg: 51.020585666943774
    mean_lift_N: 0.01300780624786043
    mean_lift_gf: 1.3264270926218873
    mean_drag_N: 0.009671793969324233
    lift_to_drag: 1.344921768300373
    lift_coefficient: 1.4793522188824726
    aero_power_W: 0.02976738854112964
    damping_power_W: 0.0008376321813775812
    input_power_W: 0.03060345378013549
    rotation_amplitude_deg: 66.43916351550313
    alpha_midstroke_deg: 24.870394948596537
    flip_phase_deg: -13.193282128525038
    flip_duration: 0.203
    floquet_multipliers:
    - [-0.15120892352570198, 0.016904360406083705]
    - [-0.15120892352570198, -0.016904360406083705]
    - [0.0009896431115541597, 0.0]
    - [2.0330498211906233e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.1201488008128895e-05}
  stable: true
  collocation_multipliers:
  - [-0.15120892352570198, 0.016904360406083705]
  - [-0.15120892352570198, -0.016904360406083705]
  - [0.0009896431115541597, 0.0]
  - [2.0330498211906233e-05, 0.0]
  arclength: 4.457599845094119
  newton_iterations: 5
- parameter: 8.020886283703726
  frequency_hz: 8.0208862837
  initial_state: [0.8359941166190105, -0.8850127346823279, 17.282834073755176, 40.63603034427798]
  metrics:
    stroke_amplitude_deg: 51.15036806822318
    mean_lift_N: 0.01310832127036202
    mean_lift_gf: 1.3366767724311583
    mean_drag_N: 0.009730283259998872
    lift_to_drag: 1.3471674893834016
    lift_coefficient: 1.4774656867005231
    aero_power_W: 0.03010053581824293
    damping_power_W: 0.0008448467655016241
    input_power_W: 0.03094365628064876
    rotation_amplitude_deg: 66.45063635023527
    alpha_midstroke_deg: 24.867529967983312
    flip_phase_deg: -13.284816736022856
    flip_duration: 0.20275
    floquet_multipliers:
    - [-0.1550760823460562, 0.020853050856608366]
    - [-0.1550760823460562, -0.020853050856608366]
    - [0.0009069308643198411, 0.0]
    - [2.049862672975797e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.5788594603541976e-05}
  stable: true
  collocation_multipliers:
  - [-0.1550760823460562, 0.020853050856608366]
  - [-0.1550760823460562, -0.020853050856608366]
  - [0.0009069308643198411, 0.0]
  - [2.049862672975797e-05, 0.0]
  arclength: 4.49749184948523
  newton_iterations: 4
- parameter: 8.041349456360903
  frequency_hz: 8.04134945636
  initial_state: [0.8375369468572701, -0.89278332809179, 17.55102224324223, 39.938522823861746]
  metrics:
    stroke_amplitude_deg: 51.32635092928957
    mean_lift_N: 0.013241065867666109
    mean_lift_gf: 1.350212954236779
    mean_drag_N: 0.009804807317180607
    lift_to_drag: 1.3504667087607394
    lift_coefficient: 1.474676866485444
    aero_power_W: 0.03053464440846631
    damping_power_W: 0.0008545943731479255
    input_power_W: 0.031389017113027606
    rotation_amplitude_deg: 66.47078093237964
    alpha_midstroke_deg: 24.830122138803304
    flip_phase_deg: -13.407326038308284
    flip_duration: 0.20225
    floquet_multipliers:
    - [-0.14739076718012376, 0.015601068629046519]
    - [-0.14739076718012376, -0.015601068629046519]
    - [0.0004854522437278896, 0.0]
    - [4.28065583901566e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.061979221268325e-06}
  stable: true
  collocation_multipliers:
  - [-0.14739076718012376, 0.015601068629046519]
  - [-0.14739076718012376, -0.015601068629046519]
  - [0.0004854522437278896, 0.0]
  - [4.28065583901566e-05, 0.0]
  arclength: 4.549351455193674
  newton_iterations: 4
- parameter: 8.054720650595716
  frequency_hz: 8.0547206506
  initial_state: [0.8385717219731034, -0.8981091827216225, 17.735007058194295, 39.481931440903715]
  metrics:
    stroke_amplitude_deg: 51.44627608929233
    mean_lift_N: 0.013330535573433243
    mean_lift_gf: 1.35933632519089
    mean_drag_N: 0.009856331678773695
    lift_to_drag: 1.3524844747403835
    lift_coefficient: 1.4728255688453091
    aero_power_W: 0.03083323728169038
    damping_power_W: 0.0008614702724330809
    input_power_W: 0.03169334421645457
    rotation_amplitude_deg: 66.48326766922327
    alpha_midstroke_deg: 24.841468945563626
    flip_phase_deg: -13.488002198745178
    flip_duration: 0.20125000000000004
    floquet_multipliers:
    - [-0.12868853624260607, 0.044126823878850266]
    - [-0.12868853624260607, -0.044126823878850266]
    - [0.00017845035377594054, 0.0]
    - [0.00013168345295120056, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.3016529261814106e-05}
  stable: true
  collocation_multipliers:
  - [-0.12868853624260607, 0.044126823878850266]
  - [-0.12868853624260607, -0.044126823878850266]
  - [0.00017845035377594054, 0.0]
  - [0.00013168345295120056, 0.0]
  arclength: 4.583060198904162
  newton_iterations: 4
- parameter: 8.072391909531431
  frequency_hz: 8.07239190953
  initial_state: [0.8400068968605804, -0.9052903419990848, 17.976760653277424, 38.908447540251494]
  metrics:
    stroke_amplitude_deg: 51.608259078419934
    mean_lift_N: 0.01344893950309074
    mean_lift_gf: 1.3714101658660949
    mean_drag_N: 0.009922123131832099
    lift_to_drag: 1.3554497686028435
    lift_coefficient: 1.4701366890440881
    aero_power_W: 0.031222699483005024
    damping_power_W: 0.0008706628337273356
    input_power_W: 0.032092216080200735
    rotation_amplitude_deg: 66.5018171302569
    alpha_midstroke_deg: 24.821722040765906
    flip_phase_deg: -13.595450297865808
    flip_duration: 0.2005
    floquet_multipliers:
    - [-0.14291102660415583, 0.028172130208273857]
    - [-0.14291102660415583, -0.028172130208273857]
    - [0.00026868087139765226, 0.0]
    - [7.60878462631305e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.571696416229879e-05}
  stable: true
  collocation_multipliers:
  - [-0.14291102660415583, 0.028172130208273857]
  - [-0.14291102660415583, -0.028172130208273857]
  - [0.00026868087139765226, 0.0]
  - [7.60878462631305e-05, 0.0]
  arclength: 4.626881565727797
  newton_iterations: 4
- parameter: 8.095242327249101
  frequency_hz: 8.09524232725
  initial_state: [0.84199888735131, -0.9147654289445996, 18.28306546603289, 38.2300232680659]
  metrics:
    stroke_amplitude_deg: 51.82312913553945
    mean_lift_N: 0.013601510099716652
    mean_lift_gf: 1.3869680369664108
    mean_drag_N: 0.010000990478561522
    lift_to_drag: 1.3600163032724941
    lift_coefficient: 1.4661983516537964
    aero_power_W: 0.03170840277528958
    damping_power_W: 0.0008824550731118271
    input_power_W: 0.03259591342194647
    rotation_amplitude_deg: 66.52032102611044
    alpha_midstroke_deg: 24.828246452014927
    flip_phase_deg: -13.735331254727225
    flip_duration: 0.19825
    floquet_multipliers:
    - [-0.14409722486738386, 0.13248487583528556]
    - [-0.14409722486738386, -0.13248487583528556]
    - [0.0006937228706153091, 0.0]
    - [1.6024241005078454e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00015509838548220754}
  stable: true
  collocation_multipliers:
  - [-0.14409722486738386, 0.13248487583528556]
  - [-0.14409722486738386, -0.13248487583528556]
  - [0.0006937228706153091, 0.0]
  - [1.6024241005078454e-05, 0.0]
  arclength: 4.683849342598522
  newton_iterations: 4
- parameter: 8.126056225246561
  frequency_hz: 8.12605622525
  initial_state: [0.8447684439089228, -0.9281354113289113, 18.723261348862778, 37.31671471722497]
  metrics:
    stroke_amplitude_deg: 52.12869916208268
    mean_lift_N: 0.013816298024707234
    mean_lift_gf: 1.4088703099128892
    mean_drag_N: 0.010116642746302258
    lift_to_drag: 1.3656999037311306
    lift_coefficient: 1.4608002780157274
    aero_power_W: 0.03241368002389225
    damping_power_W: 0.0008999489947986259
    input_power_W: 0.03331954829136742
    rotation_amplitude_deg: 66.553097354006
    alpha_midstroke_deg: 24.810938021432285
    flip_phase_deg: -13.92229123476244
    flip_duration: 0.19475
    floquet_multipliers:
    - [-0.1638506741397427, 0.07249977967155376]
    - [-0.1638506741397427, -0.07249977967155376]
    - [0.0003097179565061071, 0.0]
    - [4.206623688261942e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00017765164835919592}
  stable: true
  collocation_multipliers:
  - [-0.1638506741397427, 0.07249977967155376]
  - [-0.1638506741397427, -0.07249977967155376]
  - [0.0003097179565061071, 0.0]
  - [4.206623688261942e-05, 0.0]
  arclength: 4.757907452530465
  newton_iterations: 4
- parameter: 8.165172759575581
  frequency_hz: 8.16517275958
  initial_state: [0.8483929687125651, -0.9456959133442951, 19.315348718675388, 36.17621846688983]
  metrics:
    stroke_amplitude_deg: 52.53746795781104
    mean_lift_N: 0.014101216758785092
    mean_lift_gf: 1.437923935164923
    mean_drag_N: 0.01027360350106802
    lift_to_drag: 1.3725677419144278
    lift_coefficient: 1.4537848117395642
    aero_power_W: 0.033373523363448156
    damping_power_W: 0.0009240831809513713
    input_power_W: 0.03429640186211016
    rotation_amplitude_deg: 66.59702382675356
    alpha_midstroke_deg: 24.863900353846333
    flip_phase_deg: -14.154106975131272
    flip_duration: 0.19000000000000003
    floquet_multipliers:
    - [-0.12497015407600309, 0.17278445474737303]
    - [-0.12497015407600309, -0.17278445474737303]
    - [3.073269499449517e-05, 8.7787276390941e-05]
    - [3.073269499449517e-05, -8.7787276390941e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.512561738144498e-05}
  stable: true
  collocation_multipliers:
  - [-0.12497015407600309, 0.17278445474737303]
  - [-0.12497015407600309, -0.17278445474737303]
  - [3.073269499449517e-05, 8.7787276390941e-05]
  - [3.073269499449517e-05, -8.7787276390941e-05]
  arclength: 4.854182995441991
  newton_iterations: 5
- parameter: 8.192443883580772
  frequency_hz: 8.19244388358
  initial_state: [0.851187077715566, -0.9580609543248982, 19.715641588500002, 35.510592394630116]
  metrics:
    stroke_amplitude_deg: 52.83270258906177
    mean_lift_N: 0.01429918792202082
    mean_lift_gf: 1.4581113756502802
    mean_drag_N: 0.010372112625582991
    lift_to_drag: 1.3786186515899983
    lift_coefficient: 1.4480759487902275
    aero_power_W: 0.034011089575952495
    damping_power_W: 0.0009406576523828181
    input_power_W: 0.03495605376338251
    rotation_amplitude_deg: 66.62225913094429
    alpha_midstroke_deg: 24.842704591319592
    flip_phase_deg: -14.312292767940212
    flip_duration: 0.18625
    floquet_multipliers:
    - [-0.1557309608316939, 0.11773338677393828]
    - [-0.1557309608316939, -0.11773338677393828]
    - [4.5643724555263315e-06, 9.790965257925994e-05]
    - [4.5643724555263315e-06, -9.790965257925994e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012319854742037732}
  stable: true
  collocation_multipliers:
  - [-0.1557309608316939, 0.11773338677393828]
  - [-0.1557309608316939, -0.11773338677393828]
  - [4.5643724555263315e-06, 9.790965257925994e-05]
  - [4.5643724555263315e-06, -9.790965257925994e-05]
  arclength: 4.916762098334482
  newton_iterations: 4
- parameter: 8.224951842510093
  frequency_hz: 8.22495184251
  initial_state: [0.854625316302679, -0.9731885057243884, 20.220785645981056, 34.73047242981127]
  metrics:
    stroke_amplitude_deg: 53.202619069059345
    mean_lift_N: 0.014545551395346282
    mean_lift_gf: 1.4832334584538331
    mean_drag_N: 0.010498693335906363
    lift_to_drag: 1.3854630219171506
    lift_coefficient: 1.4411527275377507
    aero_power_W: 0.034827279055751496
    damping_power_W: 0.000962019147909121
    input_power_W: 0.03579225298327927
    rotation_amplitude_deg: 66.66050530328535
    alpha_midstroke_deg: 24.81759156582532
    flip_phase_deg: -14.494856063479588
    flip_duration: 0.18200000000000002
    floquet_multipliers:
    - [-0.15676044856792304, 0.1140002206803303]
    - [-0.15676044856792304, -0.1140002206803303]
    - [-5.552826297950642e-05, 7.918640086994879e-05]
    - [-5.552826297950642e-05, -7.918640086994879e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.255360790029504e-05}
  stable: true
  collocation_multipliers:
  - [-0.15676044856792304, 0.1140002206803303]
  - [-0.15676044856792304, -0.1140002206803303]
  - [-5.552826297950642e-05, 7.918640086994879e-05]
  - [-5.552826297950642e-05, -7.918640086994879e-05]
  arclength: 4.998114932094722
  newton_iterations: 4
- parameter: 8.268377079736728
  frequency_hz: 8.26837707974
  initial_state: [0.8594419815801296, -0.9933799088957708, 20.909428341421442, 33.80631536346818]
  metrics:
    stroke_amplitude_deg: 53.71616293819023
    mean_lift_N: 0.014883527043834319
    mean_lift_gf: 1.517697383289331
    mean_drag_N: 0.010667566808260719
    lift_to_drag: 1.3952129207486057
    lift_coefficient: 1.431422759601697
    aero_power_W: 0.03594536000567673
    damping_power_W: 0.0009913039357884053
    input_power_W: 0.036939874905200495
    rotation_amplitude_deg: 66.70629156441363
    alpha_midstroke_deg: 24.801448742797373
    flip_phase_deg: -14.723444132537624
    flip_duration: 0.17625000000000002
    floquet_multipliers:
    - [-0.13407968383621408, 0.15686341535811463]
    - [-0.13407968383621408, -0.15686341535811463]
    - [-8.008884089067794e-05, 3.7753114336009955e-05]
    - [-8.008884089067794e-05, -3.7753114336009955e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.692405547116638e-05}
  stable: true
  collocation_multipliers:
  - [-0.13407968383621408, 0.15686341535811463]
  - [-0.13407968383621408, -0.15686341535811463]
  - [-8.008884089067794e-05, 3.7753114336009955e-05]
  - [-8.008884089067794e-05, -3.7753114336009955e-05]
  arclength: 5.103873615983033
  newton_iterations: 6
- parameter: 8.289899203831247
  frequency_hz: 8.28989920383
  initial_state: [0.8618824253777538, -1.00325317729274, 21.257975996949337, 33.390777313966424]
  metrics:
    stroke_amplitude_deg: 53.977279661104696
    mean_lift_N: 0.015055221762035009
    mean_lift_gf: 1.5352053720725232
    mean_drag_N: 0.01075309523518788
    lift_to_drag: 1.4000826211200166
    lift_coefficient: 1.4265245219561717
    aero_power_W: 0.036517843908290645
    damping_power_W: 0.0010061810856168407
    input_power_W: 0.03752589521244533
    rotation_amplitude_deg: 66.73132193514495
    alpha_midstroke_deg: 24.841978790818487
    flip_phase_deg: -14.828544639934917
    flip_duration: 0.17400000000000002
    floquet_multipliers:
    - [-0.15572162605197112, 0.08748676810348822]
    - [-0.15572162605197112, -0.08748676810348822]
    - [-7.258750814382204e-05, 6.928571555130363e-05]
    - [-7.258750814382204e-05, -6.928571555130363e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.983807920516902e-05}
  stable: true
  collocation_multipliers:
  - [-0.15572162605197112, 0.08748676810348822]
  - [-0.15572162605197112, -0.08748676810348822]
  - [-7.258750814382204e-05, 6.928571555130363e-05]
  - [-7.258750814382204e-05, -6.928571555130363e-05]
  arclength: 5.156752957927188
  newton_iterations: 4
- parameter: 8.319554421980545
  frequency_hz: 8.31955442198
  initial_state: [0.8653517542128756, -1.0168120184055793, 21.75738872338005, 32.868850481656985]
  metrics:
    stroke_amplitude_deg: 54.35095294398326
    mean_lift_N: 0.01530008372247681
    mean_lift_gf: 1.5601743431729296
    mean_drag_N: 0.010877840934106476
    lift_to_drag: 1.4065368132480036
    lift_coefficient: 1.4196847536313213
    aero_power_W: 0.03734927679524576
    damping_power_W: 0.0010276245369346985
    input_power_W: 0.03837137923889325
    rotation_amplitude_deg: 66.76433711106658
    alpha_midstroke_deg: 24.853331155538893
    flip_phase_deg: -14.962045581809141
    flip_duration: 0.17049999999999998
    floquet_multipliers:
    - [-0.14809879772099538, 0.0871806001874366]
    - [-0.14809879772099538, -0.0871806001874366]
    - [-9.302586279911896e-05, 3.8675370955522666e-05]
    - [-9.302586279911896e-05, -3.8675370955522666e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014391177478474934}
  stable: true
  collocation_multipliers:
  - [-0.14809879772099538, 0.0871806001874366]
  - [-0.14809879772099538, -0.0871806001874366]
  - [-9.302586279911896e-05, 3.8675370955522666e-05]
  - [-9.302586279911896e-05, -3.8675370955522666e-05]
  arclength: 5.22549610245459
  newton_iterations: 6
- parameter: 8.349125225088217
  frequency_hz: 8.34912522509
  initial_state: [0.8690031075556386, -1.0287739112902075, 22.2210692505957, 32.61202493449025]
  metrics:
    stroke_amplitude_deg: 54.71806412855902
    mean_lift_N: 0.0155405561015825
    mean_lift_gf: 1.5846957015476744
    mean_drag_N: 0.010987315187861852
    lift_to_drag: 1.4144088738576286
    lift_coefficient: 1.412653756545724
    aero_power_W: 0.03811789901648793
    damping_power_W: 0.0010467430810394175
    input_power_W: 0.039168323140361186
    rotation_amplitude_deg: 66.79253946325608
    alpha_midstroke_deg: 24.777360395930067
    flip_phase_deg: -15.063409164006305
    flip_duration: 0.16775000000000004
    floquet_multipliers:
    - [-0.13430532753411012, 0.10661510133458225]
    - [-0.13430532753411012, -0.10661510133458225]
    - [0.00020716570575984468, 0.0]
    - [4.659700408301869e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.398009765811135e-05}
  stable: true
  collocation_multipliers:
  - [-0.13430532753411012, 0.10661510133458225]
  - [-0.13430532753411012, -0.10661510133458225]
  - [0.00020716570575984468, 0.0]
  - [4.659700408301869e-05, 0.0]
  arclength: 5.294239246981992
  newton_iterations: 7
- parameter: 8.358907062712385
  frequency_hz: 8.35890706271
  initial_state: [0.8701629509760477, -1.032020684291666, 22.38167803819403, 32.5789255974908]
  metrics:
    stroke_amplitude_deg: 54.83908709680422
    mean_lift_N: 0.015624498796232966
    mean_lift_gf: 1.5932554742172877
    mean_drag_N: 0.011031313987334146
    lift_to_drag: 1.4163769442309946
    lift_coefficient: 1.410714855937436
    aero_power_W: 0.038399999064134466
    damping_power_W: 0.001053130732973545
    input_power_W: 0.039453361865224565
    rotation_amplitude_deg: 66.80401631702776
    alpha_midstroke_deg: 27.329679412852215
    flip_phase_deg: -15.079978150601955
    flip_duration: 0.167
    floquet_multipliers:
    - [0.20458031167383733, 0.2371766406864449]
    - [0.20458031167383733, -0.2371766406864449]
    - [0.013175978184829094, 0.0]
    - [2.128878613413835e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.8820872438452325e-06}
  stable: true
  collocation_multipliers:
  - [0.20458031167383733, 0.2371766406864449]
  - [0.20458031167383733, -0.2371766406864449]
  - [0.013175978184829094, 0.0]
  - [2.128878613413835e-07, 0.0]
  arclength: 5.314862190340213
  newton_iterations: 6
- parameter: 8.36435190353539
  frequency_hz: 8.36435190354
  initial_state: [0.8706392996696675, -1.0335179583960545, 22.478215686313696, 32.52252281129315]
  metrics:
    stroke_amplitude_deg: 54.90110903165235
    mean_lift_N: 0.015673452125069567
    mean_lift_gf: 1.59824732452668
    mean_drag_N: 0.011061683822881361
    lift_to_drag: 1.416913769732656
    lift_coefficient: 1.410101600782649
    aero_power_W: 0.038581115847551584
    damping_power_W: 0.0010567913571012204
    input_power_W: 0.039630572831170205
    rotation_amplitude_deg: 66.81220967775644
    alpha_midstroke_deg: 27.272327418125297
    flip_phase_deg: -15.085109133741792
    flip_duration: 0.167
    floquet_multipliers:
    - [-0.13097784319245806, 0.11409779228376148]
    - [-0.13097784319245806, -0.11409779228376148]
    - [0.004114903354660701, 0.0]
    - [2.1564457351892435e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001850685710207677}
  stable: true
  collocation_multipliers:
  - [-0.13097784319245806, 0.11409779228376148]
  - [-0.13097784319245806, -0.11409779228376148]
  - [0.004114903354660701, 0.0]
  - [2.1564457351892435e-06, 0.0]
  arclength: 5.325173662019323
  newton_iterations: 4
- parameter: 8.371107510185055
  frequency_hz: 8.37110751019
  initial_state: [0.8712661548764795, -1.0340399795104105, 22.565892790434447, 32.60610399469691]
  metrics:
    stroke_amplitude_deg: 54.96467814646338
    mean_lift_N: 0.015728051031194533
    mean_lift_gf: 1.6038148635053289
    mean_drag_N: 0.011089149648824927
    lift_to_drag: 1.418327962853416
    lift_coefficient: 1.4094648934459868
    aero_power_W: 0.03874957736986546
    damping_power_W: 0.0010592291598104332
    input_power_W: 0.039803698477025626
    rotation_amplitude_deg: 66.8158401938748
    alpha_midstroke_deg: 27.130389175159767
    flip_phase_deg: -15.070734605363858
    flip_duration: 0.16675
    floquet_multipliers:
    - [0.14312818304699002, 0.0]
    - [-0.01999897174281278, 0.025660951367268887]
    - [-0.01999897174281278, -0.025660951367268887]
    - [1.7440592092575102e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012833110604567932}
  stable: true
  collocation_multipliers:
  - [0.14312818304699002, 0.0]
  - [-0.01999897174281278, 0.025660951367268887]
  - [-0.01999897174281278, -0.025660951367268887]
  - [1.7440592092575102e-06, 0.0]
  arclength: 5.338578575202167
  newton_iterations: 3
- parameter: 8.382577980197784
  frequency_hz: 8.3825779802
  initial_state: [0.8716227810745927, -1.0285165823874038, 22.666447695547273, 32.997996302269264]
  metrics:
    stroke_amplitude_deg: 55.01047759683109
    mean_lift_N: 0.01581920126000655
    mean_lift_gf: 1.6131096001189549
    mean_drag_N: 0.011148246954901788
    lift_to_drag: 1.4189855431082805
    lift_coefficient: 1.4114031656635977
    aero_power_W: 0.03903008627813622
    damping_power_W: 0.0010582002644972444
    input_power_W: 0.04008092350025821
    rotation_amplitude_deg: 66.81595381644203
    alpha_midstroke_deg: 26.91440424877383
    flip_phase_deg: -14.948949099682022
    flip_duration: 0.16824999999999998
    floquet_multipliers:
    - [0.33136886279761524, 0.0]
    - [0.08487722760126697, 0.0]
    - [0.0072938628072786605, 0.0]
    - [1.2592484029696683e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001837044092861441}
  stable: true
  collocation_multipliers:
  - [0.33136886279761524, 0.0]
  - [0.08487722760126697, 0.0]
  - [0.0072938628072786605, 0.0]
  - [1.2592484029696683e-06, 0.0]
  arclength: 5.356004962339863
  newton_iterations: 5
- parameter: 8.387780041818742
  frequency_hz: 8.38778004182
  initial_state: [0.871366477688535, -1.0227593674164293, 22.680535417147453, 33.18596015059067]
  metrics:
    stroke_amplitude_deg: 54.99519248905216
    mean_lift_N: 0.01585630514134575
    mean_lift_gf: 1.616893143055554
    mean_drag_N: 0.011177424036621628
    lift_to_drag: 1.4186010201808816
    lift_coefficient: 1.4137448854463641
    aero_power_W: 0.03914054052029029
    damping_power_W: 0.0010548035514826865
    input_power_W: 0.04018735524329485
    rotation_amplitude_deg: 66.81134922963838
    alpha_midstroke_deg: 26.793765241046952
    flip_phase_deg: -14.85623637797327
    flip_duration: 0.16975
    floquet_multipliers:
    - [-0.2257534931101948, 0.1492712614611706]
    - [-0.2257534931101948, -0.1492712614611706]
    - [0.09666593091616463, 0.0]
    - [3.5911355036952633e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00019878960508256844}
  stable: true
  collocation_multipliers:
  - [-0.2257534931101948, 0.1492712614611706]
  - [-0.2257534931101948, -0.1492712614611706]
  - [0.09666593091616463, 0.0]
  - [3.5911355036952633e-08, 0.0]
  arclength: 5.367332113979366
  newton_iterations: 5
- parameter: 8.391501246337443
  frequency_hz: 8.39150124634
  initial_state: [0.8711678424243455, -1.0188829193088662, 22.691046775010378, 33.24369206830109]
  metrics:
    stroke_amplitude_deg: 54.98463207759931
    mean_lift_N: 0.015881809155894943
    mean_lift_gf: 1.619493828768738
    mean_drag_N: 0.011197032052402852
    lift_to_drag: 1.4183945425508317
    lift_coefficient: 1.4153067260189012
    aero_power_W: 0.03921818743071537
    damping_power_W: 0.001052512858643378
    input_power_W: 0.04026303800607828
    rotation_amplitude_deg: 66.80859450547092
    alpha_midstroke_deg: 26.729249409708608
    flip_phase_deg: -14.799700044920861
    flip_duration: 0.17075
    floquet_multipliers:
    - [-0.21006070316471953, 0.18468064876217372]
    - [-0.21006070316471953, -0.18468064876217372]
    - [0.07573310473571433, 0.0]
    - [4.246537128290237e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00019030564159890824}
  stable: true
  collocation_multipliers:
  - [-0.21006070316471953, 0.18468064876217372]
  - [-0.21006070316471953, -0.18468064876217372]
  - [0.07573310473571433, 0.0]
  - [4.246537128290237e-08, 0.0]
  arclength: 5.374694762545042
  newton_iterations: 5
- parameter: 8.396575603875009
  frequency_hz: 8.39657560388
  initial_state: [0.8709590060217478, -1.0147253944844494, 22.716163233171265, 33.226293602434914]
  metrics:
    stroke_amplitude_deg: 54.979480555108694
    mean_lift_N: 0.01591705278412115
    mean_lift_gf: 1.6230876786793809
    mean_drag_N: 0.011222985438125442
    lift_to_drag: 1.4182547836201909
    lift_coefficient: 1.4169990446364658
    aero_power_W: 0.039332296578548566
    damping_power_W: 0.0010503893369860893
    input_power_W: 0.040374988204013126
    rotation_amplitude_deg: 66.80754673607827
    alpha_midstroke_deg: 26.66279891351061
    flip_phase_deg: -14.743574136713786
    flip_duration: 0.17200000000000001
    floquet_multipliers:
    - [-0.05074296323118695, 0.09344155604184999]
    - [-0.05074296323118695, -0.09344155604184999]
    - [0.04764749227119307, 0.0]
    - [4.629190424908598e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001906554494240997}
  stable: true
  collocation_multipliers:
  - [-0.05074296323118695, 0.09344155604184999]
  - [-0.05074296323118695, -0.09344155604184999]
  - [0.04764749227119307, 0.0]
  - [4.629190424908598e-07, 0.0]
  arclength: 5.384266205680422
  newton_iterations: 4
- parameter: 8.402654412110683
  frequency_hz: 8.40265441211
  initial_state: [0.87079329048626, -1.0103903872203128, 22.744203413019253, 33.14440449244372]
  metrics:
    stroke_amplitude_deg: 54.97783492374567
    mean_lift_N: 0.01595709760992647
    mean_lift_gf: 1.627171114491337
    mean_drag_N: 0.011249036005645502
    lift_to_drag: 1.4185302280051513
    lift_coefficient: 1.4185942748259843
    aero_power_W: 0.0394544368680433
    damping_power_W: 0.0010480571904876103
    input_power_W: 0.04049909822857123
    rotation_amplitude_deg: 66.80494098876845
    alpha_midstroke_deg: 26.530735085709725
    flip_phase_deg: -14.691864419315353
    flip_duration: 0.17375000000000002
    floquet_multipliers:
    - [0.6809463804462753, 0.0]
    - [0.024315160970269676, 0.0]
    - [0.0033771631781322584, 0.0]
    - [4.436722935856549e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.38495203156247e-05}
  stable: true
  collocation_multipliers:
  - [0.6809463804462753, 0.0]
  - [0.024315160970269676, 0.0]
  - [0.0033771631781322584, 0.0]
  - [4.436722935856549e-06, 0.0]
  arclength: 5.396709081756416
  newton_iterations: 4
- parameter: 8.409970744853105
  frequency_hz: 8.40997074485
  initial_state: [0.8707051757979231, -1.006299014863491, 22.782359796123494, 32.97648989150227]
  metrics:
    stroke_amplitude_deg: 54.98484537021075
    mean_lift_N: 0.01600412434824767
    mean_lift_gf: 1.6319665072422966
    mean_drag_N: 0.011276231318033854
    lift_to_drag: 1.4192795355885073
    lift_coefficient: 1.419938393024438
    aero_power_W: 0.039594538282179015
    damping_power_W: 0.0010459615200010851
    input_power_W: 0.04064527015741382
    rotation_amplitude_deg: 66.80027232227751
    alpha_midstroke_deg: 26.38093004899253
    flip_phase_deg: -14.650846786080429
    flip_duration: 0.175
    floquet_multipliers:
    - [-0.0588549014015838, 0.0482597639853288]
    - [-0.0588549014015838, -0.0482597639853288]
    - [0.013818361655369102, 0.0]
    - [3.084248490716228e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001173655683735728}
  stable: true
  collocation_multipliers:
  - [-0.0588549014015838, 0.0482597639853288]
  - [-0.0588549014015838, -0.0482597639853288]
  - [0.013818361655369102, 0.0]
  - [3.084248490716228e-06, 0.0]
  arclength: 5.412884820655208
  newton_iterations: 4
- parameter: 8.418494370030738
  frequency_hz: 8.41849437003
  initial_state: [0.8706437460941342, -1.0043614250804744, 22.885951248511223, 32.65216271512318]
  metrics:
    stroke_amplitude_deg: 55.022139553787035
    mean_lift_N: 0.016070713867875692
    mean_lift_gf: 1.6387567485202075
    mean_drag_N: 0.011323874142429765
    lift_to_drag: 1.4191886686253294
    lift_coefficient: 1.4210322694005244
    aero_power_W: 0.03985011037592321
    damping_power_W: 0.001047324496909318
    input_power_W: 0.04089443426112916
    rotation_amplitude_deg: 66.80453143729429
    alpha_midstroke_deg: 26.285162505776473
    flip_phase_deg: -14.635447283277456
    flip_duration: 0.17625000000000002
    floquet_multipliers:
    - [-0.12835323757863265, 0.002270345699618991]
    - [-0.12835323757863265, -0.002270345699618991]
    - [0.008856827397144572, 0.0]
    - [1.6464511723349888e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.337457425643313e-05}
  stable: true
  collocation_multipliers:
  - [-0.12835323757863265, 0.002270345699618991]
  - [-0.12835323757863265, -0.002270345699618991]
  - [0.008856827397144572, 0.0]
  - [1.6464511723349888e-06, 0.0]
  arclength: 5.433913281223637
  newton_iterations: 4
- parameter: 8.42909574736998
  frequency_hz: 8.42909574737
  initial_state: [0.8706993874242972, -1.0017748279526386, 22.987968791766896, 32.24610811100064]
  metrics:
    stroke_amplitude_deg: 55.06442787674439
    mean_lift_N: 0.016145980249469522
    mean_lift_gf: 1.6464317834805486
    mean_drag_N: 0.011369046289818274
    lift_to_drag: 1.4201701565705915
    lift_coefficient: 1.4219121048899703
    aero_power_W: 0.04010851242529593
    damping_power_W: 0.0010477728453015182
    input_power_W: 0.0411575411590502
    rotation_amplitude_deg: 66.80629676079998
    alpha_midstroke_deg: 26.13914644927014
    flip_phase_deg: -14.624164852545567
    flip_duration: 0.17750000000000002
    floquet_multipliers:
    - [-0.10451647591561065, 0.20467597022663592]
    - [-0.10451647591561065, -0.20467597022663592]
    - [0.0031852581966278, 0.0]
    - [1.4106012633308821e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.0514175953844657e-05}
  stable: true
  collocation_multipliers:
  - [-0.10451647591561065, 0.20467597022663592]
  - [-0.10451647591561065, -0.20467597022663592]
  - [0.0031852581966278, 0.0]
  - [1.4106012633308821e-06, 0.0]
  arclength: 5.461250279962595
  newton_iterations: 4
- parameter: 8.443654839859338
  frequency_hz: 8.44365483986
  initial_state: [0.8708774309158608, -1.0001506259512019, 23.156292262737523, 31.618290355987668]
  metrics:
    stroke_amplitude_deg: 55.14134575453655
    mean_lift_N: 0.016254388151687914
    mean_lift_gf: 1.6574863130312505
    mean_drag_N: 0.011435345318128527
    lift_to_drag: 1.421416467932956
    lift_coefficient: 1.4225499725754494
    aero_power_W: 0.040499495876268624
    damping_power_W: 0.0010505339609761667
    input_power_W: 0.04155131908641593
    rotation_amplitude_deg: 66.8152462838736
    alpha_midstroke_deg: 25.887918230454485
    flip_phase_deg: -14.63450628525466
    flip_duration: 0.179
    floquet_multipliers:
    - [-0.1096293057602746, 0.14116177602473395]
    - [-0.1096293057602746, -0.14116177602473395]
    - [2.486291556446325e-05, 8.145458827408943e-05]
    - [2.486291556446325e-05, -8.145458827408943e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.102787587709642e-05}
  stable: true
  collocation_multipliers:
  - [-0.1096293057602746, 0.14116177602473395]
  - [-0.1096293057602746, -0.14116177602473395]
  - [2.486291556446325e-05, 8.145458827408943e-05]
  - [2.486291556446325e-05, -8.145458827408943e-05]
  arclength: 5.496788378323241
  newton_iterations: 4
- parameter: 8.459354473115486
  frequency_hz: 8.45935447312
  initial_state: [0.8711549615230454, -0.9999596122005915, 23.364053572821803, 30.882347982249627]
  metrics:
    stroke_amplitude_deg: 55.24132641117159
    mean_lift_N: 0.016376572020838982
    mean_lift_gf: 1.6699456002650224
    mean_drag_N: 0.011511518199514539
    lift_to_drag: 1.422624864679414
    lift_coefficient: 1.4227641955841535
    aero_power_W: 0.040957839335470946
    damping_power_W: 0.001055363545759924
    input_power_W: 0.04200938544505487
    rotation_amplitude_deg: 66.82582921241232
    alpha_midstroke_deg: 25.692460177391123
    flip_phase_deg: -14.666378593438893
    flip_duration: 0.18025000000000002
    floquet_multipliers:
    - [-0.10801427023707338, 0.1289493011103879]
    - [-0.10801427023707338, -0.1289493011103879]
    - [5.549499663054789e-06, 8.90701879994806e-05]
    - [5.549499663054789e-06, -8.90701879994806e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.087103121256466e-05}
  stable: true
  collocation_multipliers:
  - [-0.10801427023707338, 0.1289493011103879]
  - [-0.10801427023707338, -0.1289493011103879]
  - [5.549499663054789e-06, 8.90701879994806e-05]
  - [5.549499663054789e-06, -8.90701879994806e-05]
  arclength: 5.54298790619208
  newton_iterations: 4
- parameter: 8.480553712838493
  frequency_hz: 8.48055371284
  initial_state: [0.8717514375100893, -1.0008510922971807, 23.63266831209138, 29.893285904298487]
  metrics:
    stroke_amplitude_deg: 55.38429496020543
    mean_lift_N: 0.016536650308091417
    mean_lift_gf: 1.686269042750727
    mean_drag_N: 0.011600419184076262
    lift_to_drag: 1.425521788970441
    lift_coefficient: 1.4221271656982717
    aero_power_W: 0.04153027806126212
    damping_power_W: 0.0010617967837948325
    input_power_W: 0.04259532458126266
    rotation_amplitude_deg: 66.83836538440794
    alpha_midstroke_deg: 25.43838512247298
    flip_phase_deg: -14.731805713574529
    flip_duration: 0.18150000000000002
    floquet_multipliers:
    - [-0.10333191649852952, 0.13891353654787084]
    - [-0.10333191649852952, -0.13891353654787084]
    - [0.0023318086858264736, 0.0]
    - [3.183568569353378e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.629326076645823e-05}
  stable: true
  collocation_multipliers:
  - [-0.10333191649852952, 0.13891353654787084]
  - [-0.10333191649852952, -0.13891353654787084]
  - [0.0023318086858264736, 0.0]
  - [3.183568569353378e-06, 0.0]
  arclength: 5.603047292421571
  newton_iterations: 4
- parameter: 8.505757701047497
  frequency_hz: 8.50575770105
  initial_state: [0.87250404874192, -1.0040187047582638, 23.996101629250745, 28.69024510527797]
  metrics:
    stroke_amplitude_deg: 55.577776876119295
    mean_lift_N: 0.01673742564670894
    mean_lift_gf: 1.7067424295461693
    mean_drag_N: 0.011716723739014976
    lift_to_drag: 1.428507321630855
    lift_coefficient: 1.4209306295517392
    aero_power_W: 0.04228147358400515
    damping_power_W: 0.0010723408844611287
    input_power_W: 0.04335420190105462
    rotation_amplitude_deg: 66.85724314750362
    alpha_midstroke_deg: 25.203683965310375
    flip_phase_deg: -14.830284014227546
    flip_duration: 0.18225
    floquet_multipliers:
    - [-0.09961561702933344, 0.14018772938333526]
    - [-0.09961561702933344, -0.14018772938333526]
    - [0.004868772898807808, 0.0]
    - [1.4711888121654739e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.936448403029892e-06}
  stable: true
  collocation_multipliers:
  - [-0.09961561702933344, 0.14018772938333526]
  - [-0.09961561702933344, -0.14018772938333526]
  - [0.004868772898807808, 0.0]
  - [1.4711888121654739e-06, 0.0]
  arclength: 5.681124494519909
  newton_iterations: 4
- parameter: 8.537853149448411
  frequency_hz: 8.53785314945
  initial_state: [0.8736875155301698, -1.0098376460517071, 24.476964265075168, 27.14306992253959]
  metrics:
    stroke_amplitude_deg: 55.846747645897096
    mean_lift_N: 0.016997889896065738
    mean_lift_gf: 1.7333023913431944
    mean_drag_N: 0.011861987402854886
    lift_to_drag: 1.4329715012152826
    lift_coefficient: 1.4184513641089793
    aero_power_W: 0.043255214543682745
    damping_power_W: 0.0010875549061880267
    input_power_W: 0.044342125737303784
    rotation_amplitude_deg: 66.8867473906402
    alpha_midstroke_deg: 25.093471571352477
    flip_phase_deg: -14.98073508578614
    flip_duration: 0.18250000000000002
    floquet_multipliers:
    - [-0.11430027285611072, 0.09766098173318973]
    - [-0.11430027285611072, -0.09766098173318973]
    - [0.0022023615680600173, 0.0]
    - [4.075885831048018e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.451695326474483e-05}
  stable: true
  collocation_multipliers:
  - [-0.11430027285611072, 0.09766098173318973]
  - [-0.11430027285611072, -0.09766098173318973]
  - [0.0022023615680600173, 0.0]
  - [4.075885831048018e-06, 0.0]
  arclength: 5.782624857247749
  newton_iterations: 4
- parameter: 8.578489546093381
  frequency_hz: 8.57848954609
  initial_state: [0.8754930585022068, -1.0194650488579406, 25.110923067306423, 25.200237481821993]
  metrics:
    stroke_amplitude_deg: 56.218817607387294
    mean_lift_N: 0.017335684289298728
    mean_lift_gf: 1.7677478332864667
    mean_drag_N: 0.01204236982299023
    lift_to_drag: 1.4395575409254555
    lift_coefficient: 1.4140621346696058
    aero_power_W: 0.0445153613525475
    damping_power_W: 0.0011091332593580823
    input_power_W: 0.0456278466266893
    rotation_amplitude_deg: 66.92422817966008
    alpha_midstroke_deg: 25.044416560719245
    flip_phase_deg: -15.198492003957462
    flip_duration: 0.18150000000000002
    floquet_multipliers:
    - [-0.08159070055020386, 0.15636568692496794]
    - [-0.08159070055020386, -0.15636568692496794]
    - [0.006987538277417456, 0.0]
    - [9.047337143802887e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.346423361020307e-05}
  stable: true
  collocation_multipliers:
  - [-0.08159070055020386, 0.15636568692496794]
  - [-0.08159070055020386, -0.15636568692496794]
  - [0.006987538277417456, 0.0]
  - [9.047337143802887e-07, 0.0]
  arclength: 5.9145753287939415
  newton_iterations: 5
- parameter: 8.633209509654945
  frequency_hz: 8.63320950965
  initial_state: [0.8780849830368818, -1.0350447648652281, 26.026310207834566, 22.643949354982464]
  metrics:
    stroke_amplitude_deg: 56.76380839140729
    mean_lift_N: 0.01781144855839465
    mean_lift_gf: 1.8162622871617373
    mean_drag_N: 0.012294918125675434
    lift_to_drag: 1.4486837875885539
    lift_coefficient: 1.407097529072475
    aero_power_W: 0.046325458911842685
    damping_power_W: 0.0011423932696424427
    input_power_W: 0.04746941888862169
    rotation_amplitude_deg: 66.97700236065116
    alpha_midstroke_deg: 25.044241692380773
    flip_phase_deg: -15.508623247475972
    flip_duration: 0.17800000000000002
    floquet_multipliers:
    - [-0.015800947122609328, 0.19912953489177662]
    - [-0.015800947122609328, -0.19912953489177662]
    - [0.014488047491539268, 0.0]
    - [3.0533236509399117e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.3004556896685956e-05}
  stable: true
  collocation_multipliers:
  - [-0.015800947122609328, 0.19912953489177662]
  - [-0.015800947122609328, -0.19912953489177662]
  - [0.014488047491539268, 0.0]
  - [3.0533236509399117e-07, 0.0]
  arclength: 6.086110941803991
  newton_iterations: 6
- parameter: 8.658832076950002
  frequency_hz: 8.65883207695
  initial_state: [0.8793398514513032, -1.0431506537395676, 26.481896319653977, 21.456586189804344]
  metrics:
    stroke_amplitude_deg: 57.036829051104476
    mean_lift_N: 0.018043746331740336
    mean_lift_gf: 1.839950067733664
    mean_drag_N: 0.012419292118287573
    lift_to_drag: 1.4528804186166682
    lift_coefficient: 1.4034918769306153
    aero_power_W: 0.04722949047578451
    damping_power_W: 0.0011597512027785488
    input_power_W: 0.04838414900823268
    rotation_amplitude_deg: 67.00449978620199
    alpha_midstroke_deg: 24.97812047050044
    flip_phase_deg: -15.657549077492977
    flip_duration: 0.17600000000000002
    floquet_multipliers:
    - [-0.13120203870776964, 0.09392399576786595]
    - [-0.13120203870776964, -0.09392399576786595]
    - [0.00012837612887047005, 0.0]
    - [4.811466718021603e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010525493234386653}
  stable: true
  collocation_multipliers:
  - [-0.13120203870776964, 0.09392399576786595]
  - [-0.13120203870776964, -0.09392399576786595]
  - [0.00012837612887047005, 0.0]
  - [4.811466718021603e-05, 0.0]
  arclength: 6.171878748309016
  newton_iterations: 5
- parameter: 8.674881878388
  frequency_hz: 8.67488187839
  initial_state: [0.8803483586822985, -1.0486067859129626, 26.75289226418439, 20.75825946309549]
  metrics:
    stroke_amplitude_deg: 57.21330892097693
    mean_lift_N: 0.018186500246024827
    mean_lift_gf: 1.8545069158198597
    mean_drag_N: 0.012486429082671698
    lift_to_drag: 1.4565013043852162
    lift_coefficient: 1.4006848537597114
    aero_power_W: 0.04775522786870866
    damping_power_W: 0.0011701676818785
    input_power_W: 0.048928866235473704
    rotation_amplitude_deg: 67.02208101639185
    alpha_midstroke_deg: 25.01060783724478
    flip_phase_deg: -15.75608760666298
    flip_duration: 0.17425000000000002
    floquet_multipliers:
    - [-0.12254876935501138, 0.11068686071857942]
    - [-0.12254876935501138, -0.11068686071857942]
    - [0.0005526436720654541, 0.0]
    - [1.1060739163104626e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.093327831966584e-05}
  stable: true
  collocation_multipliers:
  - [-0.12254876935501138, 0.11068686071857942]
  - [-0.12254876935501138, -0.11068686071857942]
  - [0.0005526436720654541, 0.0]
  - [1.1060739163104626e-05, 0.0]
  arclength: 6.227627822537282
  newton_iterations: 3
- parameter: 8.695414085370011
  frequency_hz: 8.69541408537
  initial_state: [0.8814427862058234, -1.055512432147292, 27.12390906359864, 19.850673268271148]
  metrics:
    stroke_amplitude_deg: 57.44178401132437
    mean_lift_N: 0.018376422718051944
    mean_lift_gf: 1.8738736182133495
    mean_drag_N: 0.012584132014012022
    lift_to_drag: 1.4602852781256899
    lift_coefficient: 1.3974528622305715
    aero_power_W: 0.048490575596950615
    damping_power_W: 0.0011846076362820078
    input_power_W: 0.049676531328670184
    rotation_amplitude_deg: 67.04476173178315
    alpha_midstroke_deg: 25.01227657464429
    flip_phase_deg: -15.875493597114685
    flip_duration: 0.17225
    floquet_multipliers:
    - [-0.12492688938359817, 0.11972285795769985]
    - [-0.12492688938359817, -0.11972285795769985]
    - [0.0004694013457662309, 0.0]
    - [1.144959801712448e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.713747118618641e-05}
  stable: true
  collocation_multipliers:
  - [-0.12492688938359817, 0.11972285795769985]
  - [-0.12492688938359817, -0.11972285795769985]
  - [0.0004694013457662309, 0.0]
  - [1.144959801712448e-05, 0.0]
  arclength: 6.300101619034028
  newton_iterations: 4
- parameter: 8.724445179932841
  frequency_hz: 8.72444517993
  initial_state: [0.8830548310594926, -1.0657642597574548, 27.66562906148909, 18.584001611726222]
  metrics:
    stroke_amplitude_deg: 57.77849512046587
    mean_lift_N: 0.018651735823606637
    mean_lift_gf: 1.9019477419512918
    mean_drag_N: 0.012725430889503337
    lift_to_drag: 1.4657056397981507
    lift_coefficient: 1.3925914943317266
    aero_power_W: 0.04956732302252177
    damping_power_W: 0.0012061538070913683
    input_power_W: 0.05076918709634244
    rotation_amplitude_deg: 67.07553255914262
    alpha_midstroke_deg: 24.992021405631775
    flip_phase_deg: -16.044668864447008
    flip_duration: 0.1695
    floquet_multipliers:
    - [-0.11214056813693346, 0.13725179730978326]
    - [-0.11214056813693346, -0.13725179730978326]
    - [0.0006678282081227304, 0.0]
    - [7.39002704225096e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.449481892548592e-05}
  stable: true
  collocation_multipliers:
  - [-0.11214056813693346, 0.13725179730978326]
  - [-0.11214056813693346, -0.13725179730978326]
  - [0.0006678282081227304, 0.0]
  - [7.39002704225096e-06, 0.0]
  arclength: 6.394317554479798
  newton_iterations: 4
- parameter: 8.74273118325769
  frequency_hz: 8.74273118326
  initial_state: [0.8841086382473261, -1.0722317876326812, 28.003560575559362, 17.828023126761316]
  metrics:
    stroke_amplitude_deg: 57.99211266193497
    mean_lift_N: 0.018825827495804588
    mean_lift_gf: 1.919700152019761
    mean_drag_N: 0.012810876866591214
    lift_to_drag: 1.4695190416590012
    lift_coefficient: 1.38942316339372
    aero_power_W: 0.050238252520535265
    damping_power_W: 0.0012195062025686515
    input_power_W: 0.05145527943247412
    rotation_amplitude_deg: 67.09586086518634
    alpha_midstroke_deg: 24.993584822834034
    flip_phase_deg: -16.148201535876417
    flip_duration: 0.1675
    floquet_multipliers:
    - [0.06293064424487821, 0.21110671168770584]
    - [0.06293064424487821, -0.21110671168770584]
    - [0.006678563590628744, 0.0]
    - [4.40911687781496e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.818340619549658e-05}
  stable: true
  collocation_multipliers:
  - [0.06293064424487821, 0.21110671168770584]
  - [0.06293064424487821, -0.21110671168770584]
  - [0.006678563590628744, 0.0]
  - [4.40911687781496e-07, 0.0]
  arclength: 6.455557912519549
  newton_iterations: 4
- parameter: 8.769948980080224
  frequency_hz: 8.76994898008
  initial_state: [0.885800635574992, -1.082304728679027, 28.51664619057803, 16.74902033433682]
  metrics:
    stroke_amplitude_deg: 58.322660973535164
    mean_lift_N: 0.019089586702587064
    mean_lift_gf: 1.9465961059675896
    mean_drag_N: 0.012938935557160754
    lift_to_drag: 1.4753599025402344
    lift_coefficient: 1.384332141273539
    aero_power_W: 0.051258135722348774
    damping_power_W: 0.0012401988003780148
    input_power_W: 0.05249742369930036
    rotation_amplitude_deg: 67.12686521839802
    alpha_midstroke_deg: 24.9525187801931
    flip_phase_deg: -16.300655642406333
    flip_duration: 0.16475
    floquet_multipliers:
    - [-0.1486201932298721, 0.05000144269819945]
    - [-0.1486201932298721, -0.05000144269819945]
    - [-5.192318764392394e-05, 5.212399761894825e-05]
    - [-5.192318764392394e-05, -5.212399761894825e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.7349869045845048e-05}
  stable: true
  collocation_multipliers:
  - [-0.1486201932298721, 0.05000144269819945]
  - [-0.1486201932298721, -0.05000144269819945]
  - [-5.192318764392394e-05, 5.212399761894825e-05]
  - [-5.192318764392394e-05, -5.212399761894825e-05]
  arclength: 6.535170377971224
  newton_iterations: 6
- parameter: 8.78312678672994
  frequency_hz: 8.78312678673
  initial_state: [0.8867056373885318, -1.08749313376934, 28.77238457511411, 16.254577968555996]
  metrics:
    stroke_amplitude_deg: 58.4910203463101
    mean_lift_N: 0.019220589546140362
    mean_lift_gf: 1.9599546783193407
    mean_drag_N: 0.013001520169230825
    lift_to_drag: 1.478334017557999
    lift_coefficient: 1.3816644289554496
    aero_power_W: 0.05176438809506113
    damping_power_W: 0.001250689186444901
    input_power_W: 0.05301539613146963
    rotation_amplitude_deg: 67.14284970623169
    alpha_midstroke_deg: 24.958775095168548
    flip_phase_deg: -16.37361674908257
    flip_duration: 0.16325000000000003
    floquet_multipliers:
    - [-0.12225440013480104, 0.11777852161664767]
    - [-0.12225440013480104, -0.11777852161664767]
    - [5.1590753911451496e-05, 4.574323225953605e-05]
    - [5.1590753911451496e-05, -4.574323225953605e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.014289939746257e-06}
  stable: true
  collocation_multipliers:
  - [-0.12225440013480104, 0.11777852161664767]
  - [-0.12225440013480104, -0.11777852161664767]
  - [5.1590753911451496e-05, 4.574323225953605e-05]
  - [5.1590753911451496e-05, -4.574323225953605e-05]
  arclength: 6.574976610697062
  newton_iterations: 5
- parameter: 8.798269245952824
  frequency_hz: 8.79826924595
  initial_state: [0.8877450641166572, -1.0932808054827945, 29.061419998073532, 15.730421598996777]
  metrics:
    stroke_amplitude_deg: 58.68225823073371
    mean_lift_N: 0.019370672539122016
    mean_lift_gf: 1.975258884442905
    mean_drag_N: 0.013071114673846824
    lift_to_drag: 1.4819449620375211
    lift_coefficient: 1.3786344856985588
    aero_power_W: 0.05233714671780128
    damping_power_W: 0.001262285368537967
    input_power_W: 0.053605009541304635
    rotation_amplitude_deg: 67.15600050962804
    alpha_midstroke_deg: 24.948592227958258
    flip_phase_deg: -16.452226977552915
    flip_duration: 0.16175
    floquet_multipliers:
    - [0.022086073229605076, 0.22064754564741387]
    - [0.022086073229605076, -0.22064754564741387]
    - [0.0007429801306165975, 0.0]
    - [3.6105978901985123e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010404727119939595}
  stable: true
  collocation_multipliers:
  - [0.022086073229605076, 0.22064754564741387]
  - [0.022086073229605076, -0.22064754564741387]
  - [0.0007429801306165975, 0.0]
  - [3.6105978901985123e-06, 0.0]
  arclength: 6.626724713240652
  newton_iterations: 4
- parameter: 8.820283276904425
  frequency_hz: 8.8202832769
  initial_state: [0.8892057811023814, -1.1015444648843162, 29.491164541605645, 15.05875401393266]
  metrics:
    stroke_amplitude_deg: 58.96249754984017
    mean_lift_N: 0.019593526036006958
    mean_lift_gf: 1.9979836168321452
    mean_drag_N: 0.013177606433284668
    lift_to_drag: 1.4868804995205074
    lift_coefficient: 1.374384853369832
    aero_power_W: 0.053198172620196535
    damping_power_W: 0.0012794363699437847
    input_power_W: 0.054485231060725864
    rotation_amplitude_deg: 67.18016753524891
    alpha_midstroke_deg: 24.985508482318608
    flip_phase_deg: -16.553727317808775
    flip_duration: 0.1595
    floquet_multipliers:
    - [0.03974859919234026, 0.20986040788423482]
    - [0.03974859919234026, -0.20986040788423482]
    - [-5.213580236088866e-05, 1.4024648927202241e-05]
    - [-5.213580236088866e-05, -1.4024648927202241e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013989241556210244}
  stable: true
  collocation_multipliers:
  - [0.03974859919234026, 0.20986040788423482]
  - [0.03974859919234026, -0.20986040788423482]
  - [-5.213580236088866e-05, 1.4024648927202241e-05]
  - [-5.213580236088866e-05, -1.4024648927202241e-05]
  arclength: 6.693997246547317
  newton_iterations: 5
- parameter: 8.853277741920044
  frequency_hz: 8.85327774192
  initial_state: [0.8910547547133629, -1.111115166232539, 30.12317649088556, 14.936260782771452]
  metrics:
    stroke_amplitude_deg: 59.34936296570031
    mean_lift_N: 0.01993577929881201
    mean_lift_gf: 2.0328837369348363
    mean_drag_N: 0.013352105168278235
    lift_to_drag: 1.4930813566519223
    lift_coefficient: 1.3699524292473264
    aero_power_W: 0.05450124235642624
    damping_power_W: 0.0013013405115098356
    input_power_W: 0.05580646617905423
    rotation_amplitude_deg: 67.21292016635698
    alpha_midstroke_deg: 24.973333125049102
    flip_phase_deg: -16.600260659449535
    flip_duration: 0.1575
    floquet_multipliers:
    - [0.037217495340875636, 0.22198150431794178]
    - [0.037217495340875636, -0.22198150431794178]
    - [0.050070344693134844, 0.0]
    - [4.8113860470618684e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.958532557307294e-05}
  stable: true
  collocation_multipliers:
  - [0.037217495340875636, 0.22198150431794178]
  - [0.037217495340875636, -0.22198150431794178]
  - [0.050070344693134844, 0.0]
  - [4.8113860470618684e-08, 0.0]
  arclength: 6.781451539845983
  newton_iterations: 4
- parameter: 8.885430567270499
  frequency_hz: 8.88543056727
  initial_state: [0.8899060321041599, -1.09280652224641, 30.450113127424203, 18.293269882010904]
  metrics:
    stroke_amplitude_deg: 59.37068327017247
    mean_lift_N: 0.020232078671939293
    mean_lift_gf: 2.063097864402145
    mean_drag_N: 0.013558562300472865
    lift_to_drag: 1.492199410496029
    lift_coefficient: 1.3792786921332967
    aero_power_W: 0.05543369325118647
    damping_power_W: 0.0012881597554741443
    input_power_W: 0.05672280438433522
    rotation_amplitude_deg: 67.20162572972463
    alpha_midstroke_deg: 24.931890693693294
    flip_phase_deg: -16.123273151823604
    flip_duration: 0.16425
    floquet_multipliers:
    - [-0.06689518988503004, 0.015172793138363568]
    - [-0.06689518988503004, -0.015172793138363568]
    - [0.03427530271814079, 0.0]
    - [6.627506835281603e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6772401945449988e-05}
  stable: true
  collocation_multipliers:
  - [-0.06689518988503004, 0.015172793138363568]
  - [-0.06689518988503004, -0.015172793138363568]
  - [0.03427530271814079, 0.0]
  - [6.627506835281603e-07, 0.0]
  arclength: 6.809874185168049
  newton_iterations: 9
- parameter: 8.893146341475124
  frequency_hz: 8.89314634148
  initial_state: [0.8896884522302319, -1.08991301648463, 30.543004116152225, 18.359580988168073]
  metrics:
    stroke_amplitude_deg: 59.396370990909396
    mean_lift_N: 0.020299821821671324
    mean_lift_gf: 2.070005743212139
    mean_drag_N: 0.013600221122339974
    lift_to_drag: 1.4926096891414848
    lift_coefficient: 1.380301935296769
    aero_power_W: 0.05567665262565915
    damping_power_W: 0.001287730773571335
    input_power_W: 0.056968103172234316
    rotation_amplitude_deg: 67.20020751252024
    alpha_midstroke_deg: 24.91710267402781
    flip_phase_deg: -16.086040732572435
    flip_duration: 0.16550000000000004
    floquet_multipliers:
    - [-0.10879500626152101, 0.1054025516551822]
    - [-0.10879500626152101, -0.1054025516551822]
    - [0.022852724245040507, 0.0]
    - [2.0358215245494706e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.529571456127779e-05}
  stable: true
  collocation_multipliers:
  - [-0.10879500626152101, 0.1054025516551822]
  - [-0.10879500626152101, -0.1054025516551822]
  - [0.022852724245040507, 0.0]
  - [2.0358215245494706e-07, 0.0]
  arclength: 6.826927772361288
  newton_iterations: 4
- parameter: 8.900924769111532
  frequency_hz: 8.90092476911
  initial_state: [0.8894715454995202, -1.087828122340676, 30.651825080606155, 18.29297176552072]
  metrics:
    stroke_amplitude_deg: 59.432611180942914
    mean_lift_N: 0.020370622656270758
    mean_lift_gf: 2.0772254191054804
    mean_drag_N: 0.013644479625478143
    lift_to_drag: 1.4929570944012394
    lift_coefficient: 1.3810105345895094
    aero_power_W: 0.0559506523958975
    damping_power_W: 0.0012887015031639811
    input_power_W: 0.05724106247787464
    rotation_amplitude_deg: 67.20121837485098
    alpha_midstroke_deg: 24.92118758245965
    flip_phase_deg: -16.066235157915738
    flip_duration: 0.16599999999999998
    floquet_multipliers:
    - [-0.07785754517898075, 0.17316899623292736]
    - [-0.07785754517898075, -0.17316899623292736]
    - [0.01451458962107706, 0.0]
    - [2.0417625366790454e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.984883122703067e-05}
  stable: true
  collocation_multipliers:
  - [-0.07785754517898075, 0.17316899623292736]
  - [-0.07785754517898075, -0.17316899623292736]
  - [0.01451458962107706, 0.0]
  - [2.0417625366790454e-07, 0.0]
  arclength: 6.8490974357125
  newton_iterations: 3
- parameter: 8.909772342557561
  frequency_hz: 8.90977234256
  initial_state: [0.8892272947811584, -1.0861703940539238, 30.787286991856806, 18.123188738398323]
  metrics:
    stroke_amplitude_deg: 59.48197316722383
    mean_lift_N: 0.02045325496123002
    mean_lift_gf: 2.08565156921375
    mean_drag_N: 0.013696384551872599
    lift_to_drag: 1.493332410737081
    lift_coefficient: 1.3815641495938642
    aero_power_W: 0.056283495856285774
    damping_power_W: 0.0012908876312774419
    input_power_W: 0.057570983867312256
    rotation_amplitude_deg: 67.2066281188971
    alpha_midstroke_deg: 24.940965118135825
    flip_phase_deg: -16.05761598179852
    flip_duration: 0.167
    floquet_multipliers:
    - [-0.0938259022978295, 0.0628961836722363]
    - [-0.0938259022978295, -0.0628961836722363]
    - [0.0069672319856303525, 0.0]
    - [1.1280186860043839e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.9050931955507075e-05}
  stable: true
  collocation_multipliers:
  - [-0.0938259022978295, 0.0628961836722363]
  - [-0.0938259022978295, -0.0628961836722363]
  - [0.0069672319856303525, 0.0]
  - [1.1280186860043839e-06, 0.0]
  arclength: 6.8779179980690754
  newton_iterations: 3
- parameter: 8.921907650315195
  frequency_hz: 8.92190765032
  initial_state: [0.889067647319937, -1.0839643455432284, 30.955098229124836, 17.826725165575905]
  metrics:
    stroke_amplitude_deg: 59.55020090233773
    mean_lift_N: 0.020561618931523383
    mean_lift_gf: 2.09670161895483
    mean_drag_N: 0.013756549968243758
    lift_to_drag: 1.4946784607324333
    lift_coefficient: 1.3819361195858724
    aero_power_W: 0.056692846334940414
    damping_power_W: 0.0012931827276767998
    input_power_W: 0.05798878747872481
    rotation_amplitude_deg: 67.21340657229356
    alpha_midstroke_deg: 24.92609868847651
    flip_phase_deg: -16.056644622208367
    flip_duration: 0.168
    floquet_multipliers:
    - [-0.08061422626438536, 0.09827873105878815]
    - [-0.08061422626438536, -0.09827873105878815]
    - [0.0014605345675488361, 0.0]
    - [4.297461291610377e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.7568094239048486e-05}
  stable: true
  collocation_multipliers:
  - [-0.08061422626438536, 0.09827873105878815]
  - [-0.08061422626438536, -0.09827873105878815]
  - [0.0014605345675488361, 0.0]
  - [4.297461291610377e-06, 0.0]
  arclength: 6.915384729132623
  newton_iterations: 4
- parameter: 8.935257621312081
  frequency_hz: 8.93525762131
  initial_state: [0.8888106564755612, -1.0827258633347443, 31.170352125903666, 17.381087148903035]
  metrics:
    stroke_amplitude_deg: 59.640028398585294
    mean_lift_N: 0.020687491469136923
    mean_lift_gf: 2.10953704569215
    mean_drag_N: 0.013831364253815731
    lift_to_drag: 1.495694212769341
    lift_coefficient: 1.382071663743936
    aero_power_W: 0.05720826989045469
    damping_power_W: 0.0012980050518157432
    input_power_W: 0.058503403820462624
    rotation_amplitude_deg: 67.22219419564557
    alpha_midstroke_deg: 24.954105307184076
    flip_phase_deg: -16.073637386942526
    flip_duration: 0.16875
    floquet_multipliers:
    - [-0.09189307773651557, 0.09096512793580898]
    - [-0.09189307773651557, -0.09096512793580898]
    - [3.018137579017992e-05, 7.160943061272645e-05]
    - [3.018137579017992e-05, -7.160943061272645e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.90761497676023e-05}
  stable: true
  collocation_multipliers:
  - [-0.09189307773651557, 0.09096512793580898]
  - [-0.09189307773651557, -0.09096512793580898]
  - [3.018137579017992e-05, 7.160943061272645e-05]
  - [3.018137579017992e-05, -7.160943061272645e-05]
  arclength: 6.964091479515235
  newton_iterations: 4
- parameter: 8.952559617041183
  frequency_hz: 8.95255961704
  initial_state: [0.8885782371944015, -1.0817877882568727, 31.449339067362818, 16.72149718532316]
  metrics:
    stroke_amplitude_deg: 59.76389457754102
    mean_lift_N: 0.020850259663374553
    mean_lift_gf: 2.126134782354275
    mean_drag_N: 0.013923573720977907
    lift_to_drag: 1.4974790295368334
    lift_coefficient: 1.3818210797940895
    aero_power_W: 0.0578693009273811
    damping_power_W: 0.001304801812610585
    input_power_W: 0.059168886425423395
    rotation_amplitude_deg: 67.23542165785426
    alpha_midstroke_deg: 24.90816826067541
    flip_phase_deg: -16.11156984404929
    flip_duration: 0.1695
    floquet_multipliers:
    - [0.024398972135046618, 0.21083532384777112]
    - [0.024398972135046618, -0.21083532384777112]
    - [0.0013800352015585964, 0.0]
    - [1.6008759518211056e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.81597556321382e-05}
  stable: true
  collocation_multipliers:
  - [0.024398972135046618, 0.21083532384777112]
  - [0.024398972135046618, -0.21083532384777112]
  - [0.0013800352015585964, 0.0]
  - [1.6008759518211056e-06, 0.0]
  arclength: 7.027410255012631
  newton_iterations: 4
- parameter: 8.976656920406334
  frequency_hz: 8.97665692041
  initial_state: [0.8883210123312347, -1.0816449101364425, 31.851734828765043, 15.687308190974303]
  metrics:
    stroke_amplitude_deg: 59.950952562431155
    mean_lift_N: 0.0210799202500255
    mean_lift_gf: 2.1495536447232744
    mean_drag_N: 0.014050173140094404
    lift_to_drag: 1.5003317069360942
    lift_coefficient: 1.3808932423740732
    aero_power_W: 0.05881090074263913
    damping_power_W: 0.0013156229504615107
    input_power_W: 0.06012100770430727
    rotation_amplitude_deg: 67.25141992313603
    alpha_midstroke_deg: 24.94575847391478
    flip_phase_deg: -16.186962713385764
    flip_duration: 0.16999999999999998
    floquet_multipliers:
    - [-0.09670869728657741, 0.08265209143476948]
    - [-0.09670869728657741, -0.08265209143476948]
    - [0.0004516696186105896, 0.0]
    - [1.214630325720928e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.174810942126319e-05}
  stable: true
  collocation_multipliers:
  - [-0.09670869728657741, 0.08265209143476948]
  - [-0.09670869728657741, -0.08265209143476948]
  - [0.0004516696186105896, 0.0]
  - [1.214630325720928e-05, 0.0]
  arclength: 7.109724663159246
  newton_iterations: 5
- parameter: 9.005738609059676
  frequency_hz: 9.00573860906
  initial_state: [0.888110616637603, -1.082767557571209, 32.347145472333594, 14.355464494400128]
  metrics:
    stroke_amplitude_deg: 60.19170649770803
    mean_lift_N: 0.02135988258161941
    mean_lift_gf: 2.178101857578216
    mean_drag_N: 0.014198680086797637
    lift_to_drag: 1.5043569156460166
    lift_coefficient: 1.379111706145535
    aero_power_W: 0.059961264973684716
    damping_power_W: 0.0013300922093746558
    input_power_W: 0.06128979878548603
    rotation_amplitude_deg: 67.27646525621635
    alpha_midstroke_deg: 24.914759402014
    flip_phase_deg: -16.300487436771906
    flip_duration: 0.16999999999999998
    floquet_multipliers:
    - [-0.07453942039330344, 0.11607019929118353]
    - [-0.07453942039330344, -0.11607019929118353]
    - [0.0006303823606781875, 0.0]
    - [7.469255983004136e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.5426704022911133e-05}
  stable: true
  collocation_multipliers:
  - [-0.07453942039330344, 0.11607019929118353]
  - [-0.07453942039330344, -0.11607019929118353]
  - [0.0006303823606781875, 0.0]
  - [7.469255983004136e-06, 0.0]
  arclength: 7.216733393749845
  newton_iterations: 6
- parameter: 9.031526807309113
  frequency_hz: 9.03152680731
  initial_state: [0.8879667253649124, -1.0847290351000611, 32.80463891428209, 13.083675893264406]
  metrics:
    stroke_amplitude_deg: 60.42117333606209
    mean_lift_N: 0.0216136665116781
    mean_lift_gf: 2.203980616385626
    mean_drag_N: 0.014331738677922002
    lift_to_drag: 1.5080980052318345
    lift_coefficient: 1.3770203464283444
    aero_power_W: 0.061020049766682
    damping_power_W: 0.0013446041273162425
    input_power_W: 0.06236486131932274
    rotation_amplitude_deg: 67.29912049570133
    alpha_midstroke_deg: 24.885168042479954
    flip_phase_deg: -16.418824137630516
    flip_duration: 0.1695
    floquet_multipliers:
    - [0.08145693009760963, 0.19326777117090022]
    - [0.08145693009760963, -0.19326777117090022]
    - [0.016372700058763248, 0.0]
    - [1.231191144286018e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.325996724909859e-06}
  stable: true
  collocation_multipliers:
  - [0.08145693009760963, 0.19326777117090022]
  - [0.08145693009760963, -0.19326777117090022]
  - [0.016372700058763248, 0.0]
  - [1.231191144286018e-07, 0.0]
  arclength: 7.323742124340444
  newton_iterations: 4
- parameter: 9.05033018604737
  frequency_hz: 9.05033018605
  initial_state: [0.8878847033135414, -1.0866807368325333, 33.14911170078885, 12.109993404906694]
  metrics:
    stroke_amplitude_deg: 60.597878005320865
    mean_lift_N: 0.02180232266545896
    mean_lift_gf: 2.223218190254466
    mean_drag_N: 0.014429509529128826
    lift_to_drag: 1.5109538284337836
    lift_coefficient: 1.3752183320042692
    aero_power_W: 0.06181540110440248
    damping_power_W: 0.0013561277535281769
    input_power_W: 0.06317263483910171
    rotation_amplitude_deg: 67.31838416669578
    alpha_midstroke_deg: 24.9195788586203
    flip_phase_deg: -16.514080031845282
    flip_duration: 0.169
    floquet_multipliers:
    - [0.10636548990467312, 0.18508294391158145]
    - [0.10636548990467312, -0.18508294391158145]
    - [0.028033440734021774, 0.0]
    - [6.762216163001003e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.750728260537802e-05}
  stable: true
  collocation_multipliers:
  - [0.10636548990467312, 0.18508294391158145]
  - [0.10636548990467312, -0.18508294391158145]
  - [0.028033440734021774, 0.0]
  - [6.762216163001003e-08, 0.0]
  arclength: 7.393297799224333
  newton_iterations: 5
- parameter: 9.062027118618506
  frequency_hz: 9.06202711862
  initial_state: [0.8876751924312782, -1.0879062227256022, 33.370347111802296, 11.573716590902551]
  metrics:
    stroke_amplitude_deg: 60.70418936036475
    mean_lift_N: 0.02192146784628021
    mean_lift_gf: 2.2353676175126274
    mean_drag_N: 0.01449440045149938
    lift_to_drag: 1.5124094245659214
    lift_coefficient: 1.3743399124977826
    aero_power_W: 0.06233108822518832
    damping_power_W: 0.0013634913680909291
    input_power_W: 0.06369068487334817
    rotation_amplitude_deg: 67.32911208435695
    alpha_midstroke_deg: 24.900137124016414
    flip_phase_deg: -16.56644353270363
    flip_duration: 0.1685
    floquet_multipliers:
    - [-0.054835736349061644, 0.14480215457536486]
    - [-0.054835736349061644, -0.14480215457536486]
    - [0.003058315285010435, 0.0]
    - [1.0917305870605736e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.115054248237638e-05}
  stable: true
  collocation_multipliers:
  - [-0.054835736349061644, 0.14480215457536486]
  - [-0.054835736349061644, -0.14480215457536486]
  - [0.003058315285010435, 0.0]
  - [1.0917305870605736e-06, 0.0]
  arclength: 7.438508987898861
  newton_iterations: 5
- parameter: 9.07550012250983
  frequency_hz: 9.07550012251
  initial_state: [0.8877081474266493, -1.0895909431527917, 33.61279700406659, 10.866995073508859]
  metrics:
    stroke_amplitude_deg: 60.834728890874764
    mean_lift_N: 0.022056209361757503
    mean_lift_gf: 2.249107428301969
    mean_drag_N: 0.01455912805271118
    lift_to_drag: 1.514940268531413
    lift_coefficient: 1.3727743591892572
    aero_power_W: 0.06288802565837738
    damping_power_W: 0.001371722095155621
    input_power_W: 0.06426367726615634
    rotation_amplitude_deg: 67.33816129924949
    alpha_midstroke_deg: 24.905907255775197
    flip_phase_deg: -16.639861991140982
    flip_duration: 0.16775000000000004
    floquet_multipliers:
    - [-0.11243527347779307, 0.10124986673314751]
    - [-0.11243527347779307, -0.10124986673314751]
    - [-2.0577557360902775e-05, 5.633504968942373e-05]
    - [-2.0577557360902775e-05, -5.633504968942373e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.11467128944732e-05}
  stable: true
  collocation_multipliers:
  - [-0.11243527347779307, 0.10124986673314751]
  - [-0.11243527347779307, -0.10124986673314751]
  - [-2.0577557360902775e-05, 5.633504968942373e-05]
  - [-2.0577557360902775e-05, -5.633504968942373e-05]
  arclength: 7.4972835331757475
  newton_iterations: 3
- parameter: 9.095202544507288
  frequency_hz: 9.09520254451
  initial_state: [0.8876755626371714, -1.092328955552879, 33.98159975264569, 9.831143416152885]
  metrics:
    stroke_amplitude_deg: 61.03098516457126
    mean_lift_N: 0.022257714871438655
    mean_lift_gf: 2.269655271824594
    mean_drag_N: 0.01465926284044878
    lift_to_drag: 1.5183379351125172
    lift_coefficient: 1.3704640103236698
    aero_power_W: 0.06373972636506095
    damping_power_W: 0.0013847232151769301
    input_power_W: 0.06513306173429484
    rotation_amplitude_deg: 67.36072905397059
    alpha_midstroke_deg: 24.935707363242063
    flip_phase_deg: -16.748416486923123
    flip_duration: 0.16675
    floquet_multipliers:
    - [-0.00965143522240091, 0.17091707240548099]
    - [-0.00965143522240091, -0.17091707240548099]
    - [0.017056283265539835, 0.0]
    - [1.6431520771301644e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001322240015691491}
  stable: true
  collocation_multipliers:
  - [-0.00965143522240091, 0.17091707240548099]
  - [-0.00965143522240091, -0.17091707240548099]
  - [0.017056283265539835, 0.0]
  - [1.6431520771301644e-07, 0.0]
  arclength: 7.5736904420357
  newton_iterations: 4
- parameter: 9.116105652448683
  frequency_hz: 9.11610565245
  initial_state: [0.8873191539841075, -1.0952699787116857, 34.39984689773616, 8.784307742484376]
  metrics:
    stroke_amplitude_deg: 61.239895375137415
    mean_lift_N: 0.022479083004153758
    mean_lift_gf: 2.292228539221218
    mean_drag_N: 0.014778660751543538
    lift_to_drag: 1.5210500722676077
    lift_coefficient: 1.3683701200131633
    aero_power_W: 0.06471936766590816
    damping_power_W: 0.0013998362437283684
    input_power_W: 0.06611559772456294
    rotation_amplitude_deg: 67.3836573170993
    alpha_midstroke_deg: 24.884201465918515
    flip_phase_deg: -16.856121384500053
    flip_duration: 0.16550000000000004
    floquet_multipliers:
    - [-0.023436165552252756, 0.16833970462829437]
    - [-0.023436165552252756, -0.16833970462829437]
    - [0.0038810986893996805, 0.0]
    - [6.924456924333276e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.4543635657927366e-05}
  stable: true
  collocation_multipliers:
  - [-0.023436165552252756, 0.16833970462829437]
  - [-0.023436165552252756, -0.16833970462829437]
  - [0.0038810986893996805, 0.0]
  - [6.924456924333276e-07, 0.0]
  arclength: 7.6730194235536375
  newton_iterations: 4
- parameter: 9.143865494723366
  frequency_hz: 9.14386549472
  initial_state: [0.886958533589667, -1.0995164232990529, 34.95188408833889, 7.374518529559443]
  metrics:
    stroke_amplitude_deg: 61.52441893517655
    mean_lift_N: 0.022773695924155964
    mean_lift_gf: 2.3222706963291198
    mean_drag_N: 0.014930830218931417
    lift_to_drag: 1.5252799469436236
    lift_coefficient: 1.365184627554391
    aero_power_W: 0.06601196559446074
    damping_power_W: 0.0014200372672297248
    input_power_W: 0.06742121723480009
    rotation_amplitude_deg: 67.41254150594987
    alpha_midstroke_deg: 24.914521592968573
    flip_phase_deg: -17.005329899653276
    flip_duration: 0.16375
    floquet_multipliers:
    - [-0.11350658408124964, 0.10769537576037849]
    - [-0.11350658408124964, -0.10769537576037849]
    - [0.0004918029893614064, 0.0]
    - [6.321053586513354e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001599737787707341}
  stable: true
  collocation_multipliers:
  - [-0.11350658408124964, 0.10769537576037849]
  - [-0.11350658408124964, -0.10769537576037849]
  - [0.0004918029893614064, 0.0]
  - [6.321053586513354e-06, 0.0]
  arclength: 7.802147099526957
  newton_iterations: 4
- parameter: 9.153921143780366
  frequency_hz: 9.15392114378
  initial_state: [0.8871000999368339, -1.101440991353696, 35.13964384243975, 6.813745069224533]
  metrics:
    stroke_amplitude_deg: 61.635123896002746
    mean_lift_N: 0.022878353866455172
    mean_lift_gf: 2.332942836387061
    mean_drag_N: 0.014975679325257915
    lift_to_drag: 1.5277005716774825
    lift_coefficient: 1.3635355452994966
    aero_power_W: 0.06644117922330392
    damping_power_W: 0.0014270105609415049
    input_power_W: 0.06786986028181582
    rotation_amplitude_deg: 67.4212594596582
    alpha_midstroke_deg: 24.901305361140302
    flip_phase_deg: -17.068637294057062
    flip_duration: 0.16275000000000003
    floquet_multipliers:
    - [-0.0995777297002016, 0.1317873412051407]
    - [-0.0995777297002016, -0.1317873412051407]
    - [-3.428143020865573e-05, 3.917785580152615e-05]
    - [-3.428143020865573e-05, -3.917785580152615e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.4613246048591633e-05}
  stable: true
  collocation_multipliers:
  - [-0.0995777297002016, 0.1317873412051407]
  - [-0.0995777297002016, -0.1317873412051407]
  - [-3.428143020865573e-05, 3.917785580152615e-05]
  - [-3.428143020865573e-05, -3.917785580152615e-05]
  arclength: 7.844113594218286
  newton_iterations: 4
- parameter: 9.167113381423778
  frequency_hz: 9.16711338142
  initial_state: [0.887097078743626, -1.1038109826315083, 35.39608744295085, 6.121952558100145]
  metrics:
    stroke_amplitude_deg: 61.77715891897469
    mean_lift_N: 0.023018398947707363
    mean_lift_gf: 2.347223460377128
    mean_drag_N: 0.015041082426193151
    lift_to_drag: 1.5303685130813585
    lift_coefficient: 1.3616535264275715
    aero_power_W: 0.06703715440073521
    damping_power_W: 0.0014365951792006644
    input_power_W: 0.06848193773147812
    rotation_amplitude_deg: 67.43349021118362
    alpha_midstroke_deg: 24.920025203563107
    flip_phase_deg: -17.145039581672336
    flip_duration: 0.16175
    floquet_multipliers:
    - [0.09079463337355706, 0.17045174869463914]
    - [0.09079463337355706, -0.17045174869463914]
    - [0.038602039268100304, 0.0]
    - [5.166682888883549e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011956658665752318}
  stable: true
  collocation_multipliers:
  - [0.09079463337355706, 0.17045174869463914]
  - [0.09079463337355706, -0.17045174869463914]
  - [0.038602039268100304, 0.0]
  - [5.166682888883549e-08, 0.0]
  arclength: 7.898670037317014
  newton_iterations: 5
- parameter: 9.184324470937861
  frequency_hz: 9.18432447094
  initial_state: [0.886983250481955, -1.1069543310533638, 35.74323890143635, 5.223463691179759]
  metrics:
    stroke_amplitude_deg: 61.96529847797744
    mean_lift_N: 0.02320486520836268
    mean_lift_gf: 2.3662377272934876
    mean_drag_N: 0.015131788817836441
    lift_to_drag: 1.53351764868739
    lift_coefficient: 1.359252349704569
    aero_power_W: 0.06785017444274064
    damping_power_W: 0.0014497701424549766
    input_power_W: 0.06931011070940227
    rotation_amplitude_deg: 67.4529562926978
    alpha_midstroke_deg: 24.888985736588513
    flip_phase_deg: -17.24293393983053
    flip_duration: 0.16025
    floquet_multipliers:
    - [0.00948993102196308, 0.1772616674845911]
    - [0.00948993102196308, -0.1772616674845911]
    - [0.009430119797851792, 0.0]
    - [2.3981911444299834e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00014667591932264142}
  stable: true
  collocation_multipliers:
  - [0.00948993102196308, 0.1772616674845911]
  - [0.00948993102196308, -0.1772616674845911]
  - [0.009430119797851792, 0.0]
  - [2.3981911444299834e-07, 0.0]
  arclength: 7.969593413345359
  newton_iterations: 6
- parameter: 9.197736079230683
  frequency_hz: 9.19773607923
  initial_state: [0.8864596618245595, -1.1088652246939859, 36.03418629885017, 4.597156209283259]
  metrics:
    stroke_amplitude_deg: 62.10282545550541
    mean_lift_N: 0.023354929630583394
    mean_lift_gf: 2.3815400397264503
    mean_drag_N: 0.015216855999272414
    lift_to_drag: 1.5348065087623946
    lift_coefficient: 1.3580211315374129
    aero_power_W: 0.0685516854786165
    damping_power_W: 0.0014607198809256654
    input_power_W: 0.07000390301102342
    rotation_amplitude_deg: 67.46846939449757
    alpha_midstroke_deg: 24.923507469494197
    flip_phase_deg: -17.30634917305905
    flip_duration: 0.1595
    floquet_multipliers:
    - [-0.10208958417699236, 0.1605863372629134]
    - [-0.10208958417699236, -0.1605863372629134]
    - [0.00022979879856587692, 0.0]
    - [8.154328769499123e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012145534967381453}
  stable: true
  collocation_multipliers:
  - [-0.10208958417699236, 0.1605863372629134]
  - [-0.10208958417699236, -0.1605863372629134]
  - [0.00022979879856587692, 0.0]
  - [8.154328769499123e-06, 0.0]
  arclength: 8.040516789373704
  newton_iterations: 3
- parameter: 9.210234896443698
  frequency_hz: 9.21023489644
  initial_state: [0.8866291501082693, -1.1115650047806773, 36.275347310853476, 3.9211858694191175]
  metrics:
    stroke_amplitude_deg: 62.247026745276315
    mean_lift_N: 0.02348910779003341
    mean_lift_gf: 2.395222404188322
    mean_drag_N: 0.015272870618180487
    lift_to_drag: 1.5379628608961367
    lift_coefficient: 1.355815064182556
    aero_power_W: 0.06910670949233619
    damping_power_W: 0.0014699029634966639
    input_power_W: 0.07058525538468818
    rotation_amplitude_deg: 67.47867041492638
    alpha_midstroke_deg: 24.909231260441086
    flip_phase_deg: -17.38300228726929
    flip_duration: 0.15825000000000003
    floquet_multipliers:
    - [-0.016102468124329077, 0.17541269801340478]
    - [-0.016102468124329077, -0.17541269801340478]
    - [0.003109467333273559, 0.0]
    - [7.083479580157899e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012244666124997287}
  stable: true
  collocation_multipliers:
  - [-0.016102468124329077, 0.17541269801340478]
  - [-0.016102468124329077, -0.17541269801340478]
  - [0.003109467333273559, 0.0]
  - [7.083479580157899e-07, 0.0]
  arclength: 8.08661698379213
  newton_iterations: 5
- parameter: 9.221856271299005
  frequency_hz: 9.2218562713
  initial_state: [0.886326365305287, -1.113627622360413, 36.52863089058288, 3.3350189490700837]
  metrics:
    stroke_amplitude_deg: 62.37585971807543
    mean_lift_N: 0.023620945012572808
    mean_lift_gf: 2.4086660595180627
    mean_drag_N: 0.015343158458384819
    lift_to_drag: 1.5395099435777708
    lift_coefficient: 1.3543785045870795
    aero_power_W: 0.06971407079109916
    damping_power_W: 0.0014798261200752636
    input_power_W: 0.07119122612454931
    rotation_amplitude_deg: 67.49652333283072
    alpha_midstroke_deg: 24.90124283686175
    flip_phase_deg: -17.443820900910406
    flip_duration: 0.1575
    floquet_multipliers:
    - [0.07376273800317824, 0.1800817537365638]
    - [0.07376273800317824, -0.1800817537365638]
    - [0.013874577897649794, 0.0]
    - [1.2709439853571663e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.7515671108695e-05}
  stable: true
  collocation_multipliers:
  - [0.07376273800317824, 0.1800817537365638]
  - [0.07376273800317824, -0.1800817537365638]
  - [0.013874577897649794, 0.0]
  - [1.2709439853571663e-07, 0.0]
  arclength: 8.146547236536081
  newton_iterations: 4
- parameter: 9.22991636331751
  frequency_hz: 9.22991636332
  initial_state: [0.886141671421294, -1.1150419274067602, 36.70002759257259, 2.9394516639051598]
  metrics:
    stroke_amplitude_deg: 62.46417113719585
    mean_lift_N: 0.02371141565132452
    mean_lift_gf: 2.417891497231422
    mean_drag_N: 0.015389644878997185
    lift_to_drag: 1.5407383235778471
    lift_coefficient: 1.353357581906002
    aero_power_W: 0.07012392517355166
    damping_power_W: 0.0014863931221543421
    input_power_W: 0.07160374079094906
    rotation_amplitude_deg: 67.50308895857314
    alpha_midstroke_deg: 24.865816699662158
    flip_phase_deg: -17.485185402131624
    flip_duration: 0.15675
    floquet_multipliers:
    - [0.3193311611549603, 0.0]
    - [0.15237923660641933, 0.0]
    - [0.06085630454353799, 0.0]
    - [2.254325111131365e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.185979229985977e-05}
  stable: true
  collocation_multipliers:
  - [0.3193311611549603, 0.0]
  - [0.15237923660641933, 0.0]
  - [0.06085630454353799, 0.0]
  - [2.254325111131365e-08, 0.0]
  arclength: 8.18550190081965
  newton_iterations: 4
- parameter: 9.230412890479272
  frequency_hz: 9.23041289048
  initial_state: [0.8859726664345111, -1.1148329936307313, 36.71395509391173, 2.946870968026416]
  metrics:
    stroke_amplitude_deg: 62.46378480592595
    mean_lift_N: 0.023717188519043215
    mean_lift_gf: 2.4184801659122344
    mean_drag_N: 0.015396821244215425
    lift_to_drag: 1.5403951337003243
    lift_coefficient: 1.3535581857655063
    aero_power_W: 0.07016489293116313
    damping_power_W: 0.0014868120476026593
    input_power_W: 0.07163791963896998
    rotation_amplitude_deg: 67.5052146825986
    alpha_midstroke_deg: 24.894357503833415
    flip_phase_deg: -17.482869672920312
    flip_duration: 0.15725
    floquet_multipliers:
    - [0.18214826273353868, 0.10213625967360508]
    - [0.18214826273353868, -0.10213625967360508]
    - [0.04833255295687111, 0.0]
    - [3.114409343935777e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00019243076662856144}
  stable: true
  collocation_multipliers:
  - [0.18214826273353868, 0.10213625967360508]
  - [0.18214826273353868, -0.10213625967360508]
  - [0.04833255295687111, 0.0]
  - [3.114409343935777e-08, 0.0]
  arclength: 8.19183203376573
  newton_iterations: 3
- parameter: 9.230939506608433
  frequency_hz: 9.23093950661
  initial_state: [0.8858879082298842, -1.114795587927802, 36.727048982534164, 2.934616217833491]
  metrics:
    stroke_amplitude_deg: 62.467086194740666
    mean_lift_N: 0.023723361466405773
    mean_lift_gf: 2.4191096313629807
    mean_drag_N: 0.015401849436067679
    lift_to_drag: 1.5402930385003621
    lift_coefficient: 1.3536129180975065
    aero_power_W: 0.07019962500501115
    damping_power_W: 0.0014872709097035865
    input_power_W: 0.0716696474369671
    rotation_amplitude_deg: 67.50726924296055
    alpha_midstroke_deg: 24.908983744758547
    flip_phase_deg: -17.483422540016573
    flip_duration: 0.157
    floquet_multipliers:
    - [0.06669289986381, 0.17520906085400942]
    - [0.06669289986381, -0.17520906085400942]
    - [0.016874102379512552, 0.0]
    - [1.1115632993267271e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00024066642385534137}
  stable: true
  collocation_multipliers:
  - [0.06669289986381, 0.17520906085400942]
  - [0.06669289986381, -0.17520906085400942]
  - [0.016874102379512552, 0.0]
  - [1.1115632993267271e-07, 0.0]
  arclength: 8.195946620180681
  newton_iterations: 3
- parameter: 9.232419779886754
  frequency_hz: 9.23241977989
  initial_state: [0.8859353120431556, -1.1151716573698411, 36.754933458564466, 2.852096244971442]
  metrics:
    stroke_amplitude_deg: 62.48524116471876
    mean_lift_N: 0.023739321649614786
    mean_lift_gf: 2.4207371171210132
    mean_drag_N: 0.015407425012083064
    lift_to_drag: 1.5407715196405334
    lift_coefficient: 1.3533025176663172
    aero_power_W: 0.07026249172213442
    damping_power_W: 0.0014883339993578407
    input_power_W: 0.07173729883786577
    rotation_amplitude_deg: 67.50871937008623
    alpha_midstroke_deg: 24.902416876863775
    flip_phase_deg: -17.49290859578773
    flip_duration: 0.157
    floquet_multipliers:
    - [-0.0874508877024362, 0.15056801914102544]
    - [-0.0874508877024362, -0.15056801914102544]
    - [-1.0828744448312202e-05, 4.5086207417342154e-05]
    - [-1.0828744448312202e-05, -4.5086207417342154e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018856137386861016}
  stable: true
  collocation_multipliers:
  - [-0.0874508877024362, 0.15056801914102544]
  - [-0.0874508877024362, -0.15056801914102544]
  - [-1.0828744448312202e-05, 4.5086207417342154e-05]
  - [-1.0828744448312202e-05, -4.5086207417342154e-05]
  arclength: 8.20129558252012
  newton_iterations: 3
- parameter: 9.233948662159417
  frequency_hz: 9.23394866216
  initial_state: [0.8860795677560289, -1.1157142147128933, 36.78039028263992, 2.7532303909884233]
  metrics:
    stroke_amplitude_deg: 62.50670460784761
    mean_lift_N: 0.02375530977836303
    mean_lift_gf: 2.4223674525309895
    mean_drag_N: 0.0154101887713895
    lift_to_drag: 1.5415326918296453
    lift_coefficient: 1.352835999495802
    aero_power_W: 0.07031509485153359
    damping_power_W: 0.0014893386801485228
    input_power_W: 0.07179924411316375
    rotation_amplitude_deg: 67.50848816450099
    alpha_midstroke_deg: 24.879555204479615
    flip_phase_deg: -17.505138646615688
    flip_duration: 0.1565
    floquet_multipliers:
    - [-0.108285652255489, 0.1457276206264695]
    - [-0.108285652255489, -0.1457276206264695]
    - [0.000725757063568524, 0.0]
    - [2.7611735349110134e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.227678483881583e-05}
  stable: true
  collocation_multipliers:
  - [-0.108285652255489, 0.1457276206264695]
  - [-0.108285652255489, -0.1457276206264695]
  - [0.000725757063568524, 0.0]
  - [2.7611735349110134e-06, 0.0]
  arclength: 8.208249233561387
  newton_iterations: 3
- parameter: 9.235880571079925
  frequency_hz: 9.23588057108
  initial_state: [0.8862796351581517, -1.116429196122742, 36.8120754863679, 2.626894416737531]
  metrics:
    stroke_amplitude_deg: 62.53437156891088
    mean_lift_N: 0.02377535899128385
    mean_lift_gf: 2.4244119032782705
    mean_drag_N: 0.015413573165287017
    lift_to_drag: 1.5424949644270969
    lift_coefficient: 1.352214092843462
    aero_power_W: 0.07038050373722471
    damping_power_W: 0.0014906334619888529
    input_power_W: 0.07187636598667062
    rotation_amplitude_deg: 67.50753438318834
    alpha_midstroke_deg: 24.924179833464976
    flip_phase_deg: -17.52085407660998
    flip_duration: 0.15625000000000003
    floquet_multipliers:
    - [-0.07158938051177538, 0.1653847888465098]
    - [-0.07158938051177538, -0.1653847888465098]
    - [-3.8032931328100724e-05, 2.0629649119018247e-05]
    - [-3.8032931328100724e-05, -2.0629649119018247e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.274696467021925e-05}
  stable: true
  collocation_multipliers:
  - [-0.07158938051177538, 0.1653847888465098]
  - [-0.07158938051177538, -0.1653847888465098]
  - [-3.8032931328100724e-05, 2.0629649119018247e-05]
  - [-3.8032931328100724e-05, -2.0629649119018247e-05]
  arclength: 8.217288979915036
  newton_iterations: 2
- parameter: 9.239499500067648
  frequency_hz: 9.23949950007
  initial_state: [0.8860660693041091, -1.1169160093669641, 36.89620481354723, 2.46105396556477]
  metrics:
    stroke_amplitude_deg: 62.572047818477785
    mean_lift_N: 0.023817697281913477
    mean_lift_gf: 2.4287292074167506
    mean_drag_N: 0.015439347389484267
    lift_to_drag: 1.5426621787223793
    lift_coefficient: 1.3519315792099078
    aero_power_W: 0.07058759249297708
    damping_power_W: 0.0014938951201116527
    input_power_W: 0.07207817324705715
    rotation_amplitude_deg: 67.51509796613654
    alpha_midstroke_deg: 24.888405252494714
    flip_phase_deg: -17.536568370743158
    flip_duration: 0.15600000000000003
    floquet_multipliers:
    - [0.056568874898800345, 0.19030483092476952]
    - [0.056568874898800345, -0.19030483092476952]
    - [0.006108385732797138, 0.0]
    - [2.6440072856462603e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.598293605783762e-05}
  stable: true
  collocation_multipliers:
  - [0.056568874898800345, 0.19030483092476952]
  - [0.056568874898800345, -0.19030483092476952]
  - [0.006108385732797138, 0.0]
  - [2.6440072856462603e-07, 0.0]
  arclength: 8.229040650174781
  newton_iterations: 5
- parameter: 9.243536242909824
  frequency_hz: 9.24353624291
  initial_state: [0.8861803928200801, -1.1179866831572636, 36.97580952865407, 2.2354043053341326]
  metrics:
    stroke_amplitude_deg: 62.62292642960349
    mean_lift_N: 0.023862313738278424
    mean_lift_gf: 2.4332788198088466
    mean_drag_N: 0.015456261559240958
    lift_to_drag: 1.543860631939919
    lift_coefficient: 1.3510832452320718
    aero_power_W: 0.0707684578074641
    damping_power_W: 0.00149699901921706
    input_power_W: 0.0722702984342128
    rotation_amplitude_deg: 67.51785573499511
    alpha_midstroke_deg: 24.873181478721126
    flip_phase_deg: -17.56189971528641
    flip_duration: 0.15575
    floquet_multipliers:
    - [-0.09415339635932772, 0.12745722242703003]
    - [-0.09415339635932772, -0.12745722242703003]
    - [6.339570725682887e-05, 0.0]
    - [4.0576870524147084e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.699304744183694e-05}
  stable: true
  collocation_multipliers:
  - [-0.09415339635932772, 0.12745722242703003]
  - [-0.09415339635932772, -0.12745722242703003]
  - [6.339570725682887e-05, 0.0]
  - [4.0576870524147084e-05, 0.0]
  arclength: 8.244317821512448
  newton_iterations: 4
- parameter: 9.248137418712556
  frequency_hz: 9.24813741871
  initial_state: [0.8858254106966862, -1.1184856984970977, 37.08632075580793, 2.0341537123589295]
  metrics:
    stroke_amplitude_deg: 62.66899859518743
    mean_lift_N: 0.023916708539340102
    mean_lift_gf: 2.438825545863277
    mean_drag_N: 0.015491844473365591
    lift_to_drag: 1.5438257581567507
    lift_coefficient: 1.350827593488545
    aero_power_W: 0.07104585295694124
    damping_power_W: 0.0015013390207368055
    input_power_W: 0.07253568913547319
    rotation_amplitude_deg: 67.5265658768248
    alpha_midstroke_deg: 24.86164124020374
    flip_phase_deg: -17.579877390924658
    flip_duration: 0.1555
    floquet_multipliers:
    - [0.19751100415731368, 0.08511445051906094]
    - [0.19751100415731368, -0.08511445051906094]
    - [0.03259234670235442, 0.0]
    - [4.291051857382494e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001585818283655428}
  stable: true
  collocation_multipliers:
  - [0.19751100415731368, 0.08511445051906094]
  - [0.19751100415731368, -0.08511445051906094]
  - [0.03259234670235442, 0.0]
  - [4.291051857382494e-08, 0.0]
  arclength: 8.264178144251416
  newton_iterations: 5
- parameter: 9.249111775119603
  frequency_hz: 9.24911177512
  initial_state: [0.8857151339030239, -1.1185152580002933, 37.110129016942714, 1.9987885532422833]
  metrics:
    stroke_amplitude_deg: 62.67728203350149
    mean_lift_N: 0.023928235355849245
    mean_lift_gf: 2.4400009540311163
    mean_drag_N: 0.01550009361188961
    lift_to_drag: 1.5437477963032873
    lift_coefficient: 1.350836778883582
    aero_power_W: 0.0711072453606631
    damping_power_W: 0.0015022356289759494
    input_power_W: 0.07259329184246487
    rotation_amplitude_deg: 67.5282239600025
    alpha_midstroke_deg: 24.88050392432351
    flip_phase_deg: -17.582647131237824
    flip_duration: 0.1555
    floquet_multipliers:
    - [-0.0019938425564512653, 0.17602222275925639]
    - [-0.0019938425564512653, -0.17602222275925639]
    - [0.003445303850608143, 0.0]
    - [6.010685056851303e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0002230116139286216}
  stable: true
  collocation_multipliers:
  - [-0.0019938425564512653, 0.17602222275925639]
  - [-0.0019938425564512653, -0.17602222275925639]
  - [0.003445303850608143, 0.0]
  - [6.010685056851303e-07, 0.0]
  arclength: 8.27063274914158
  newton_iterations: 4
- parameter: 9.251315130905569
  frequency_hz: 9.25131513091
  initial_state: [0.8858610849521861, -1.1192226772976372, 37.14972955852118, 1.870146721609359]
  metrics:
    stroke_amplitude_deg: 62.70682499256906
    mean_lift_N: 0.02395203238536822
    mean_lift_gf: 2.4424275757132374
    mean_drag_N: 0.015506134436509583
    lift_to_drag: 1.544681073380388
    lift_coefficient: 1.3502630026634992
    aero_power_W: 0.07119254327808433
    damping_power_W: 0.0015037541386173023
    input_power_W: 0.07268942054683977
    rotation_amplitude_deg: 67.52610331160272
    alpha_midstroke_deg: 24.858273937926768
    flip_phase_deg: -17.597771579172317
    flip_duration: 0.15525
    floquet_multipliers:
    - [-0.10478691938012577, 0.13223749189326267]
    - [-0.10478691938012577, -0.13223749189326267]
    - [0.0006474393282387708, 0.0]
    - [3.3576700711203786e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.460620005119986e-05}
  stable: true
  collocation_multipliers:
  - [-0.10478691938012577, 0.13223749189326267]
  - [-0.10478691938012577, -0.13223749189326267]
  - [0.0006474393282387708, 0.0]
  - [3.3576700711203786e-06, 0.0]
  arclength: 8.279023735498793
  newton_iterations: 3
- parameter: 9.253754394283199
  frequency_hz: 9.25375439428
  initial_state: [0.8860935063637589, -1.120115193522352, 37.19081757380209, 1.7229277529627707]
  metrics:
    stroke_amplitude_deg: 62.741305163754085
    mean_lift_N: 0.02397785282864353
    mean_lift_gf: 2.4450605281766484
    mean_drag_N: 0.015510958217518283
    lift_to_drag: 1.545865348380774
    lift_coefficient: 1.3495215580004527
    aero_power_W: 0.07127798819414931
    damping_power_W: 0.0015053667679241207
    input_power_W: 0.07278930298540674
    rotation_amplitude_deg: 67.52978112449492
    alpha_midstroke_deg: 24.898557256974453
    flip_phase_deg: -17.615510530498728
    flip_duration: 0.155
    floquet_multipliers:
    - [-0.08798104572563392, 0.13888179992672767]
    - [-0.08798104572563392, -0.13888179992672767]
    - [2.9758449922740122e-05, 3.748484830341762e-05]
    - [2.9758449922740122e-05, -3.748484830341762e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.171562426564319e-05}
  stable: true
  collocation_multipliers:
  - [-0.08798104572563392, 0.13888179992672767]
  - [-0.08798104572563392, -0.13888179992672767]
  - [2.9758449922740122e-05, 3.748484830341762e-05]
  - [2.9758449922740122e-05, -3.748484830341762e-05]
  arclength: 8.28993201776317
  newton_iterations: 3
- parameter: 9.258186275532633
  frequency_hz: 9.25818627553
  initial_state: [0.8858603430904147, -1.120808576311282, 37.294989194748155, 1.5127351031092289]
  metrics:
    stroke_amplitude_deg: 62.78976740334761
    mean_lift_N: 0.024030323158742435
    mean_lift_gf: 2.4504110128068644
    mean_drag_N: 0.015542273753073425
    lift_to_drag: 1.5461266183135225
    lift_coefficient: 1.3490952235348115
    aero_power_W: 0.07153412063824804
    damping_power_W: 0.0015094790159216576
    input_power_W: 0.07303944113010974
    rotation_amplitude_deg: 67.53633861507203
    alpha_midstroke_deg: 24.864985542210743
    flip_phase_deg: -17.635157497131097
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.054427580099621925, 0.18396422411300214]
    - [0.054427580099621925, -0.18396422411300214]
    - [0.00594028793111214, 0.0]
    - [2.844384353795393e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.6935321459471505e-05}
  stable: true
  collocation_multipliers:
  - [0.054427580099621925, 0.18396422411300214]
  - [0.054427580099621925, -0.18396422411300214]
  - [0.00594028793111214, 0.0]
  - [2.844384353795393e-07, 0.0]
  arclength: 8.304112784706863
  newton_iterations: 5
- parameter: 9.263586994100743
  frequency_hz: 9.2635869941
  initial_state: [0.8860854233105621, -1.122374817395255, 37.398226378515716, 1.2262225987450508]
  metrics:
    stroke_amplitude_deg: 62.85911372893541
    mean_lift_N: 0.02408996781606971
    mean_lift_gf: 2.4564930752162777
    mean_drag_N: 0.015562424329385033
    lift_to_drag: 1.5479572659243672
    lift_coefficient: 1.3478883367235814
    aero_power_W: 0.07176441985420327
    damping_power_W: 0.0015133834161317247
    input_power_W: 0.07328921090284324
    rotation_amplitude_deg: 67.53770256856482
    alpha_midstroke_deg: 24.909101447475685
    flip_phase_deg: -17.66678569861927
    flip_duration: 0.15400000000000003
    floquet_multipliers:
    - [-0.024705348041656052, 0.16574551974451146]
    - [-0.024705348041656052, -0.16574551974451146]
    - [0.0010540459712155476, 0.0]
    - [1.8937598296960168e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00015565227634068316}
  stable: true
  collocation_multipliers:
  - [-0.024705348041656052, 0.16574551974451146]
  - [-0.024705348041656052, -0.16574551974451146]
  - [0.0010540459712155476, 0.0]
  - [1.8937598296960168e-06, 0.0]
  arclength: 8.322547781733663
  newton_iterations: 4
- parameter: 9.267798806188647
  frequency_hz: 9.26779880619
  initial_state: [0.8854173190939281, -1.1221345948921373, 37.504636748287844, 1.0970208991093304]
  metrics:
    stroke_amplitude_deg: 62.88825523173125
    mean_lift_N: 0.024139866350236176
    mean_lift_gf: 2.4615813096456156
    mean_drag_N: 0.015602669265921376
    lift_to_drag: 1.5471626001174907
    lift_coefficient: 1.3482025568508795
    aero_power_W: 0.07204811200727931
    damping_power_W: 0.0015172973901771175
    input_power_W: 0.07354923308169187
    rotation_amplitude_deg: 67.54683030051063
    alpha_midstroke_deg: 24.86705925031686
    flip_phase_deg: -17.67481176183694
    flip_duration: 0.15425
    floquet_multipliers:
    - [-0.07713090508148238, 0.13814148867502188]
    - [-0.07713090508148238, -0.13814148867502188]
    - [-4.720767572481269e-05, 1.2631243924862303e-05]
    - [-4.720767572481269e-05, -1.2631243924862303e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00021993860556773897}
  stable: true
  collocation_multipliers:
  - [-0.07713090508148238, 0.13814148867502188]
  - [-0.07713090508148238, -0.13814148867502188]
  - [-4.720767572481269e-05, 1.2631243924862303e-05]
  - [-4.720767572481269e-05, -1.2631243924862303e-05]
  arclength: 8.346513277868501
  newton_iterations: 4
- parameter: 9.275301702836181
  frequency_hz: 9.27530170284
  initial_state: [0.8856769410346069, -1.1242713531100696, 37.65169887728321, 0.7120309171822453]
  metrics:
    stroke_amplitude_deg: 62.98397260625458
    mean_lift_N: 0.02422408994824287
    mean_lift_gf: 2.4701697264858917
    mean_drag_N: 0.01563320592644457
    lift_to_drag: 1.549527976681115
    lift_coefficient: 1.3466162545852849
    aero_power_W: 0.07238020959963146
    damping_power_W: 0.0015228829982928882
    input_power_W: 0.07390463795396014
    rotation_amplitude_deg: 67.55411803608013
    alpha_midstroke_deg: 24.904050420550433
    flip_phase_deg: -17.71524895326102
    flip_duration: 0.15325
    floquet_multipliers:
    - [0.08480258817858008, 0.20343743323806]
    - [0.08480258817858008, -0.20343743323806]
    - [0.0016779057709501968, 0.0]
    - [7.560552093334131e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.091013606967757e-05}
  stable: true
  collocation_multipliers:
  - [0.08480258817858008, 0.20343743323806]
  - [0.08480258817858008, -0.20343743323806]
  - [0.0016779057709501968, 0.0]
  - [7.560552093334131e-07, 0.0]
  arclength: 8.377668422843792
  newton_iterations: 4
- parameter: 9.284413196636736
  frequency_hz: 9.28441319664
  initial_state: [0.8855078024146887, -1.126184633678773, 37.85090837661109, 0.29779370086618384]
  metrics:
    stroke_amplitude_deg: 63.088891029373194
    mean_lift_N: 0.024330270167189617
    mean_lift_gf: 2.480997095561646
    mean_drag_N: 0.015686203863889837
    lift_to_drag: 1.5510617086393164
    lift_coefficient: 1.3453794668905665
    aero_power_W: 0.0728546568395976
    damping_power_W: 0.0015303554764006565
    input_power_W: 0.0743844852514231
    rotation_amplitude_deg: 67.56159014399373
    alpha_midstroke_deg: 24.857256955270408
    flip_phase_deg: -17.752650374900224
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.5492923094396611, 0.0]
    - [0.11983538048674794, 0.0]
    - [0.0020673109913954793, 0.0]
    - [4.41707986446957e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.085678866685463e-06}
  stable: true
  collocation_multipliers:
  - [0.5492923094396611, 0.0]
  - [0.11983538048674794, 0.0]
  - [0.0020673109913954793, 0.0]
  - [4.41707986446957e-07, 0.0]
  arclength: 8.41817011131167
  newton_iterations: 4
- parameter: 9.285400350024448
  frequency_hz: 9.28540035002
  initial_state: [0.8852007395268338, -1.1259149828199893, 37.88286985308588, 0.2667045956283498]
  metrics:
    stroke_amplitude_deg: 63.0932128656163
    mean_lift_N: 0.024343142701523553
    mean_lift_gf: 2.482309728757889
    mean_drag_N: 0.015700563395327036
    lift_to_drag: 1.550463004962536
    lift_coefficient: 1.3456207092221582
    aero_power_W: 0.07294634427240893
    damping_power_W: 0.0015316693090483362
    input_power_W: 0.07446268666408212
    rotation_amplitude_deg: 67.56736543344591
    alpha_midstroke_deg: 24.909588305302794
    flip_phase_deg: -17.753754532311003
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.09481734890866447, 0.19274290808669767]
    - [0.09481734890866447, -0.19274290808669767]
    - [0.0010136964081107346, 0.0]
    - [1.229283157017653e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0002058335263174381}
  stable: true
  collocation_multipliers:
  - [0.09481734890866447, 0.19274290808669767]
  - [0.09481734890866447, -0.19274290808669767]
  - [0.0010136964081107346, 0.0]
  - [1.229283157017653e-06, 0.0]
  arclength: 8.43133316006373
  newton_iterations: 3
- parameter: 9.293522601406123
  frequency_hz: 9.29352260141
  initial_state: [0.8855848537729104, -1.1284363047107928, 38.03554133176955, -0.0663481805014722]
  metrics:
    stroke_amplitude_deg: 63.19471404626785
    mean_lift_N: 0.024434419149862434
    mean_lift_gf: 2.4916173361813088
    mean_drag_N: 0.015730897973901117
    lift_to_drag: 1.553275546659904
    lift_coefficient: 1.34397863764802
    aero_power_W: 0.0732806986901513
    damping_power_W: 0.0015367558772156334
    input_power_W: 0.07482813263049012
    rotation_amplitude_deg: 67.57175346795053
    alpha_midstroke_deg: 24.91600477888193
    flip_phase_deg: -17.7821568677251
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.0037472421350711127, 0.17390688198458332]
    - [0.0037472421350711127, -0.17390688198458332]
    - [-3.302508792303073e-05, 2.7247594040508673e-05]
    - [-3.302508792303073e-05, -2.7247594040508673e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001427011840041188}
  stable: true
  collocation_multipliers:
  - [0.0037472421350711127, 0.17390688198458332]
  - [0.0037472421350711127, -0.17390688198458332]
  - [-3.302508792303073e-05, 2.7247594040508673e-05]
  - [-3.302508792303073e-05, -2.7247594040508673e-05]
  arclength: 8.448445123441408
  newton_iterations: 5
- parameter: 9.297574356182068
  frequency_hz: 9.29757435618
  initial_state: [0.8852313736296213, -1.1289432369940435, 38.13789987792244, -0.22876875688943932]
  metrics:
    stroke_amplitude_deg: 63.235988912913506
    mean_lift_N: 0.024484613861199406
    mean_lift_gf: 2.4967357722769146
    mean_drag_N: 0.015764170906510444
    lift_to_drag: 1.553181198453482
    lift_coefficient: 1.3438100373464728
    aero_power_W: 0.07353699751727177
    damping_power_W: 0.0015405879915858724
    input_power_W: 0.0750730102680918
    rotation_amplitude_deg: 67.57683213999613
    alpha_midstroke_deg: 24.89589431429777
    flip_phase_deg: -17.79181749050874
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.024419110606555446, 0.1551249797856366]
    - [0.024419110606555446, -0.1551249797856366]
    - [0.000618966501932827, 0.0]
    - [3.879683083614816e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.0943883154722275e-05}
  stable: true
  collocation_multipliers:
  - [0.024419110606555446, 0.1551249797856366]
  - [0.024419110606555446, -0.1551249797856366]
  - [0.000618966501932827, 0.0]
  - [3.879683083614816e-06, 0.0]
  arclength: 8.47069067583239
  newton_iterations: 4
- parameter: 9.326493574290344
  frequency_hz: 9.32649357429
  initial_state: [0.8841839385714347, -1.1331376992138502, 38.59116673925728, 5.331944817743084]
  metrics:
    stroke_amplitude_deg: 63.35372315033466
    mean_lift_N: 0.024819079782788373
    mean_lift_gf: 2.530841804570202
    mean_drag_N: 0.01596810254036386
    lift_to_drag: 1.5542911075408732
    lift_coefficient: 1.3487056308905685
    aero_power_W: 0.07462413262792764
    damping_power_W: 0.0015351515424249901
    input_power_W: 0.07617010949634065
    rotation_amplitude_deg: 67.56947800178077
    alpha_midstroke_deg: 24.843795745525505
    flip_phase_deg: -17.389984746081325
    flip_duration: 0.15525
    floquet_multipliers:
    - [-0.07270239727809405, 0.21624821736868746]
    - [-0.07270239727809405, -0.21624821736868746]
    - [0.15109536893604722, 0.0]
    - [6.642842732150982e-09, 0.0]
    stable: true
    periodicity_residual: 0.013222877809050591
  verification: {status: verified, energy_balance_error: 0.0001421203942019089}
  stable: true
  collocation_multipliers:
  - [0.11906485820266527, 0.0]
  - [-0.04758788212012408, 0.048053121123904585]
  - [-0.04758788212012408, -0.048053121123904585]
  - [9.507969842367318e-08, 0.0]
  arclength: 8.499609893940667
  newton_iterations: 6
- parameter: 9.331150279169258
  frequency_hz: 9.33115027917
  initial_state: [0.8838115193833187, -1.1322277833378156, 38.651505515348376, 6.384551926594452]
  metrics:
    stroke_amplitude_deg: 63.35800477468971
    mean_lift_N: 0.024867706843892723
    mean_lift_gf: 2.5358003848299595
    mean_drag_N: 0.016001014212169977
    lift_to_drag: 1.5541331639452554
    lift_coefficient: 1.3498172001028883
    aero_power_W: 0.07479130943838444
    damping_power_W: 0.0015335173914025843
    input_power_W: 0.07633550322432477
    rotation_amplitude_deg: 67.56792292039567
    alpha_midstroke_deg: 24.835941274255937
    flip_phase_deg: -17.330593068378217
    flip_duration: 0.15600000000000003
    floquet_multipliers:
    - [0.0956436034974226, 0.0]
    - [-0.05429220991062907, 0.034952731831159656]
    - [-0.05429220991062907, -0.034952731831159656]
    - [1.306537112070543e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013986145485105832}
  stable: true
  collocation_multipliers:
  - [0.0956436034974226, 0.0]
  - [-0.05429220991062907, 0.034952731831159656]
  - [-0.05429220991062907, -0.034952731831159656]
  - [1.306537112070543e-07, 0.0]
  arclength: 8.506839698467736
  newton_iterations: 4
- parameter: 9.334031466802124
  frequency_hz: 9.3340314668
  initial_state: [0.8836006660149486, -1.131627246834117, 38.69067458434664, 6.872150574020987]
  metrics:
    stroke_amplitude_deg: 63.36319487123891
    mean_lift_N: 0.02489735046059887
    mean_lift_gf: 2.538823192486616
    mean_drag_N: 0.01602006497374614
    lift_to_drag: 1.5541354233831712
    lift_coefficient: 1.350370831836021
    aero_power_W: 0.07489593848939734
    damping_power_W: 0.0015328010550414448
    input_power_W: 0.07644027493896854
    rotation_amplitude_deg: 67.56784102012554
    alpha_midstroke_deg: 24.83233010725737
    flip_phase_deg: -17.301540057532723
    flip_duration: 0.1565
    floquet_multipliers:
    - [-0.09475967981817737, 0.16390902494031012]
    - [-0.09475967981817737, -0.16390902494031012]
    - [0.0884965742840219, 0.0]
    - [1.6417648195439305e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00015090728727718821}
  stable: true
  collocation_multipliers:
  - [-0.09475967981817737, 0.16390902494031012]
  - [-0.09475967981817737, -0.16390902494031012]
  - [0.0884965742840219, 0.0]
  - [1.6417648195439305e-08, 0.0]
  arclength: 8.511539071410331
  newton_iterations: 4
- parameter: 9.335879803404463
  frequency_hz: 9.3358798034
  initial_state: [0.8833858440678538, -1.1315253340631917, 38.72912778246598, 6.965878312867631]
  metrics:
    stroke_amplitude_deg: 63.37334935838647
    mean_lift_N: 0.024918487025707228
    mean_lift_gf: 2.5409785222993815
    mean_drag_N: 0.016035159124431042
    lift_to_drag: 1.553990629736977
    lift_coefficient: 1.350549219108589
    aero_power_W: 0.07499683402364132
    damping_power_W: 0.0015336368309006962
    input_power_W: 0.07653642009385239
    rotation_amplitude_deg: 67.56988194995836
    alpha_midstroke_deg: 24.85843192341269
    flip_phase_deg: -17.296458960404816
    flip_duration: 0.1565
    floquet_multipliers:
    - [0.6242435102709838, 0.0]
    - [0.2652352213352996, 0.0]
    - [0.06588076312299156, 0.0]
    - [4.722972369964887e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.773082805646224e-05}
  stable: true
  collocation_multipliers:
  - [0.6242435102709838, 0.0]
  - [0.2652352213352996, 0.0]
  - [0.06588076312299156, 0.0]
  - [4.722972369964887e-09, 0.0]
  arclength: 8.517648256235704
  newton_iterations: 4
- parameter: 9.337867489227818
  frequency_hz: 9.33786748923
  initial_state: [0.8831499341796102, -1.1312897285039816, 38.76944697036519, 7.137972220224747]
  metrics:
    stroke_amplitude_deg: 63.382404530967946
    mean_lift_N: 0.02494130001779564
    mean_lift_gf: 2.5433048000892904
    mean_drag_N: 0.0160521360320005
    lift_to_drag: 1.5537682940185826
    lift_coefficient: 1.350824168760892
    aero_power_W: 0.0751037558470241
    damping_power_W: 0.0015342833144817638
    input_power_W: 0.0766373179797306
    rotation_amplitude_deg: 67.5703351003007
    alpha_midstroke_deg: 24.882403795131026
    flip_phase_deg: -17.286122291389713
    flip_duration: 0.15675
    floquet_multipliers:
    - [0.07135878555458995, 0.2901014874354869]
    - [0.07135878555458995, -0.2901014874354869]
    - [0.04636697668336271, 0.0]
    - [1.1663202592464964e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.410321163036229e-06}
  stable: true
  collocation_multipliers:
  - [0.07135878555458995, 0.2901014874354869]
  - [0.07135878555458995, -0.2901014874354869]
  - [0.04636697668336271, 0.0]
  - [1.1663202592464964e-08, 0.0]
  arclength: 8.52559019650869
  newton_iterations: 4
- parameter: 9.341708504280192
  frequency_hz: 9.34170850428
  initial_state: [0.8828099082014932, -1.1305905540650178, 38.834016818159064, 7.550236715251313]
  metrics:
    stroke_amplitude_deg: 63.395837754183205
    mean_lift_N: 0.024982693207504958
    mean_lift_gf: 2.5475257307546366
    mean_drag_N: 0.016079758574058092
    lift_to_drag: 1.553673402025464
    lift_coefficient: 1.3513807002412856
    aero_power_W: 0.07527358205023069
    damping_power_W: 0.0015344864228425143
    input_power_W: 0.07680306576630946
    rotation_amplitude_deg: 67.57098736347905
    alpha_midstroke_deg: 24.898238418148537
    flip_phase_deg: -17.26085702906167
    flip_duration: 0.15725
    floquet_multipliers:
    - [-0.07123754088828613, 0.15114275858363277]
    - [-0.07123754088828613, -0.15114275858363277]
    - [0.0501787233090431, 0.0]
    - [3.620091347350584e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.513681080073564e-05}
  stable: true
  collocation_multipliers:
  - [-0.07123754088828613, 0.15114275858363277]
  - [-0.07123754088828613, -0.15114275858363277]
  - [0.0501787233090431, 0.0]
  - [3.620091347350584e-08, 0.0]
  arclength: 8.535914718863571
  newton_iterations: 3
- parameter: 9.348412777636897
  frequency_hz: 9.34841277764
  initial_state: [0.8824346441886161, -1.1290364458445667, 38.92660433177773, 8.207444510180773]
  metrics:
    stroke_amplitude_deg: 63.41669662178339
    mean_lift_N: 0.02504965386101796
    mean_lift_gf: 2.5543538171565174
    mean_drag_N: 0.016117175140605497
    lift_to_drag: 1.5542211114842353
    lift_coefficient: 1.3521700362651727
    aero_power_W: 0.0755101496817756
    damping_power_W: 0.0015335353053704925
    input_power_W: 0.07704812875058206
    rotation_amplitude_deg: 67.57102516642135
    alpha_midstroke_deg: 24.882470348745695
    flip_phase_deg: -17.219752582011644
    flip_duration: 0.158
    floquet_multipliers:
    - [0.05792625009676809, 0.0]
    - [0.015445248217903173, 0.010465322519255313]
    - [0.015445248217903173, -0.010465322519255313]
    - [2.500043375778452e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.7675163667480236e-05}
  stable: true
  collocation_multipliers:
  - [0.05792625009676809, 0.0]
  - [0.015445248217903173, 0.010465322519255313]
  - [0.015445248217903173, -0.010465322519255313]
  - [2.500043375778452e-06, 0.0]
  arclength: 8.549336597924917
  newton_iterations: 4
- parameter: 9.354213828950238
  frequency_hz: 9.35421382895
  initial_state: [0.8818020383075843, -1.1290704657792372, 39.0501082051887, 8.241794353512448]
  metrics:
    stroke_amplitude_deg: 63.455721891552564
    mean_lift_N: 0.025115054816521543
    mean_lift_gf: 2.5610228586236423
    mean_drag_N: 0.016161210172782665
    lift_to_drag: 1.554033054951428
    lift_coefficient: 1.3523544571689845
    aero_power_W: 0.07583333040766714
    damping_power_W: 0.001537126187430243
    input_power_W: 0.07735798232665114
    rotation_amplitude_deg: 67.57732925228034
    alpha_midstroke_deg: 24.886047006020124
    flip_phase_deg: -17.222854609936306
    flip_duration: 0.15825000000000003
    floquet_multipliers:
    - [0.21472969958348773, 0.23602576102715386]
    - [0.21472969958348773, -0.23602576102715386]
    - [0.03031158594051394, 0.0]
    - [1.5343308172061303e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00016125379787657024}
  stable: true
  collocation_multipliers:
  - [0.21472969958348773, 0.23602576102715386]
  - [0.21472969958348773, -0.23602576102715386]
  - [0.03031158594051394, 0.0]
  - [1.5343308172061303e-08, 0.0]
  arclength: 8.566785040704666
  newton_iterations: 8
- parameter: 9.358855832915173
  frequency_hz: 9.35885583292
  initial_state: [0.8814906297756598, -1.1281177379790077, 39.12476386229551, 8.528973485364324]
  metrics:
    stroke_amplitude_deg: 63.47597989282888
    mean_lift_N: 0.02516339470638842
    mean_lift_gf: 2.5659521555667246
    mean_drag_N: 0.016189322249033883
    lift_to_drag: 1.5543204538960904
    lift_coefficient: 1.352749738477234
    aero_power_W: 0.07602535046972529
    damping_power_W: 0.0015375317391715024
    input_power_W: 0.07755122867115505
    rotation_amplitude_deg: 67.5770872716079
    alpha_midstroke_deg: 24.89168163931598
    flip_phase_deg: -17.205585272992284
    flip_duration: 0.15875
    floquet_multipliers:
    - [0.15259650964723975, 0.0]
    - [0.015000456263577629, 0.03303928036992501]
    - [0.015000456263577629, -0.03303928036992501]
    - [2.2879311908518868e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015026889891276134}
  stable: true
  collocation_multipliers:
  - [0.15259650964723975, 0.0]
  - [0.015000456263577629, 0.03303928036992501]
  - [0.015000456263577629, -0.03303928036992501]
  - [2.2879311908518868e-07, 0.0]
  arclength: 8.577254106372514
  newton_iterations: 4
- parameter: 9.36419997677669
  frequency_hz: 9.36419997678
  initial_state: [0.8813452808507841, -1.126741054691348, 39.19076659843218, 8.825640059352844]
  metrics:
    stroke_amplitude_deg: 63.49664711918842
    mean_lift_N: 0.025213732038587778
    mean_lift_gf: 2.5710851349428987
    mean_drag_N: 0.016211665176144162
    lift_to_drag: 1.5552832953699516
    lift_coefficient: 1.3530279187475933
    aero_power_W: 0.0761884968740634
    damping_power_W: 0.0015367164074078388
    input_power_W: 0.07773039210130711
    rotation_amplitude_deg: 67.57769200561918
    alpha_midstroke_deg: 24.857914758260343
    flip_phase_deg: -17.1877938379997
    flip_duration: 0.15925000000000003
    floquet_multipliers:
    - [0.15384560525656776, 0.0]
    - [0.010854073242276495, 0.029003522679645722]
    - [0.010854073242276495, -0.029003522679645722]
    - [3.355652838354731e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.662541762458822e-05}
  stable: true
  collocation_multipliers:
  - [0.15384560525656776, 0.0]
  - [0.010854073242276495, 0.029003522679645722]
  - [0.010854073242276495, -0.029003522679645722]
  - [3.355652838354731e-07, 0.0]
  arclength: 8.59086389174072
  newton_iterations: 3
- parameter: 9.370806617000383
  frequency_hz: 9.370806617
  initial_state: [0.880716960841397, -1.1262373158780976, 39.32296750976079, 8.917291347891364]
  metrics:
    stroke_amplitude_deg: 63.53837881732575
    mean_lift_N: 0.025286762870425344
    mean_lift_gf: 2.5785322072701016
    mean_drag_N: 0.016258611497949105
    lift_to_drag: 1.555284279571787
    lift_coefficient: 1.3532548641363684
    aero_power_W: 0.07653151574108649
    damping_power_W: 0.0015398699259071835
    input_power_W: 0.07806468891229135
    rotation_amplitude_deg: 67.58340434836366
    alpha_midstroke_deg: 24.846303861579027
    flip_phase_deg: -17.18737908237918
    flip_duration: 0.1595
    floquet_multipliers:
    - [-0.0378956130197248, 0.1469666295383525]
    - [-0.0378956130197248, -0.1469666295383525]
    - [0.00996557976332323, 0.0]
    - [2.0894665615098428e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.57846844154205e-05}
  stable: true
  collocation_multipliers:
  - [-0.0378956130197248, 0.1469666295383525]
  - [-0.0378956130197248, -0.1469666295383525]
  - [0.00996557976332323, 0.0]
  - [2.0894665615098428e-07, 0.0]
  arclength: 8.608556612719385
  newton_iterations: 5
- parameter: 9.378633132120115
  frequency_hz: 9.37863313212
  initial_state: [0.8804013723893164, -1.124771227038898, 39.43882654978427, 9.072507596930832]
  metrics:
    stroke_amplitude_deg: 63.58004172227329
    mean_lift_N: 0.025364062580653775
    mean_lift_gf: 2.5864145840479447
    mean_drag_N: 0.016295376556923882
    lift_to_drag: 1.5565189605806697
    lift_coefficient: 1.3533517056871773
    aero_power_W: 0.07682104077183624
    damping_power_W: 0.0015406527271438473
    input_power_W: 0.07837175471943308
    rotation_amplitude_deg: 67.58296772263184
    alpha_midstroke_deg: 24.832492153314785
    flip_phase_deg: -17.182538182571175
    flip_duration: 0.16025
    floquet_multipliers:
    - [0.03355806583436849, 0.19087846534894215]
    - [0.03355806583436849, -0.19087846534894215]
    - [0.003954458004583225, 0.0]
    - [3.1746788069799457e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012837814451156296}
  stable: true
  collocation_multipliers:
  - [0.03355806583436849, 0.19087846534894215]
  - [0.03355806583436849, -0.19087846534894215]
  - [0.003954458004583225, 0.0]
  - [3.1746788069799457e-07, 0.0]
  arclength: 8.63155714999165
  newton_iterations: 3
- parameter: 9.382539617766842
  frequency_hz: 9.38253961777
  initial_state: [0.8797877212088285, -1.1250550348787873, 39.54133203150443, 9.049579155971498]
  metrics:
    stroke_amplitude_deg: 63.6110330505583
    mean_lift_N: 0.02541270971234043
    mean_lift_gf: 2.5913752109375197
    mean_drag_N: 0.016332903406125095
    lift_to_drag: 1.555921141541207
    lift_coefficient: 1.3534986772666813
    aero_power_W: 0.0770943223957768
    damping_power_W: 0.0015444937805188259
    input_power_W: 0.07862385334339086
    rotation_amplitude_deg: 67.59171625622163
    alpha_midstroke_deg: 24.847522558152225
    flip_phase_deg: -17.189493840245404
    flip_duration: 0.16025
    floquet_multipliers:
    - [-0.04376681821734447, 0.04287058188548784]
    - [-0.04376681821734447, -0.04287058188548784]
    - [0.0005836116745225248, 0.0]
    - [2.1407674820350804e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00019030907629779677}
  stable: true
  collocation_multipliers:
  - [-0.04376681821734447, 0.04287058188548784]
  - [-0.04376681821734447, -0.04287058188548784]
  - [0.0005836116745225248, 0.0]
  - [2.1407674820350804e-05, 0.0]
  arclength: 8.661457848445595
  newton_iterations: 4
- parameter: 9.393446357673874
  frequency_hz: 9.39344635767
  initial_state: [0.879159138199285, -1.1235663406927725, 39.72642372882995, 9.092416107596199]
  metrics:
    stroke_amplitude_deg: 63.67856663424569
    mean_lift_N: 0.025525473351872774
    mean_lift_gf: 2.602873902084073
    mean_drag_N: 0.016391654039958452
    lift_to_drag: 1.5572237731255505
    lift_coefficient: 1.3534739398121973
    aero_power_W: 0.07756480659516701
    damping_power_W: 0.0015477272450207706
    input_power_W: 0.07910608099183075
    rotation_amplitude_deg: 67.59437217121737
    alpha_midstroke_deg: 24.877899952600316
    flip_phase_deg: -17.197521223733478
    flip_duration: 0.16075
    floquet_multipliers:
    - [-0.02792344735153101, 0.11912701620209394]
    - [-0.02792344735153101, -0.11912701620209394]
    - [0.0003007340447315095, 0.0]
    - [1.0398684701482731e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.157208998507016e-05}
  stable: true
  collocation_multipliers:
  - [-0.02792344735153101, 0.11912701620209394]
  - [-0.02792344735153101, -0.11912701620209394]
  - [0.0003007340447315095, 0.0]
  - [1.0398684701482731e-05, 0.0]
  arclength: 8.700328756435722
  newton_iterations: 4
- parameter: 9.404457922936125
  frequency_hz: 9.40445792294
  initial_state: [0.8782903081755109, -1.12283279160857, 39.93673773736124, 9.047786625698285]
  metrics:
    stroke_amplitude_deg: 63.75390952913657
    mean_lift_N: 0.025644484320399494
    mean_lift_gf: 2.615009643496963
    mean_drag_N: 0.016459703307569545
    lift_to_drag: 1.5580161951404081
    lift_coefficient: 1.3533974769536858
    aero_power_W: 0.07810758963118902
    damping_power_W: 0.0015530056455340517
    input_power_W: 0.07964702447767223
    rotation_amplitude_deg: 67.6043163704089
    alpha_midstroke_deg: 24.87987081649504
    flip_phase_deg: -17.214897753954467
    flip_duration: 0.16100000000000003
    floquet_multipliers:
    - [-0.053261092988537824, 0.03139632106475092]
    - [-0.053261092988537824, -0.03139632106475092]
    - [0.0009440184728142675, 0.0]
    - [1.2135518311460825e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00017038676761423587}
  stable: true
  collocation_multipliers:
  - [-0.053261092988537824, 0.03139632106475092]
  - [-0.053261092988537824, -0.03139632106475092]
  - [0.0009440184728142675, 0.0]
  - [1.2135518311460825e-05, 0.0]
  arclength: 8.750860936822887
  newton_iterations: 4
- parameter: 9.4228786920561
  frequency_hz: 9.42287869206
  initial_state: [0.8769519196693852, -1.1214667068409168, 40.283680910904785, 8.8491266748023]
  metrics:
    stroke_amplitude_deg: 63.884128987647856
    mean_lift_N: 0.02584234071611371
    mean_lift_gf: 2.635185380952079
    mean_drag_N: 0.016568300967561282
    lift_to_drag: 1.559745973151373
    lift_coefficient: 1.3529796459777974
    aero_power_W: 0.07900031307512867
    damping_power_W: 0.001561785331921008
    input_power_W: 0.08054505757629504
    rotation_amplitude_deg: 67.61629546525064
    alpha_midstroke_deg: 24.839548783617737
    flip_phase_deg: -17.254962073898483
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [0.021929891972441953, 0.16179647324376878]
    - [0.021929891972441953, -0.16179647324376878]
    - [0.0009007125024886856, 0.0]
    - [1.8264304363549912e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00021156891890596036}
  stable: true
  collocation_multipliers:
  - [0.021929891972441953, 0.16179647324376878]
  - [0.021929891972441953, -0.16179647324376878]
  - [0.0009007125024886856, 0.0]
  - [1.8264304363549912e-06, 0.0]
  arclength: 8.816552771326203
  newton_iterations: 5
- parameter: 9.44138323848228
  frequency_hz: 9.44138323848
  initial_state: [0.8756885874797172, -1.1202861867388176, 40.63045886728822, 8.522633338041508]
  metrics:
    stroke_amplitude_deg: 64.02075688514768
    mean_lift_N: 0.026040844757022133
    mean_lift_gf: 2.6554271598376746
    mean_drag_N: 0.016672540478562314
    lift_to_drag: 1.5619002269333615
    lift_coefficient: 1.3522431119670657
    aero_power_W: 0.07989173127612653
    damping_power_W: 0.001570943081662631
    input_power_W: 0.08144904144866388
    rotation_amplitude_deg: 67.6317912311772
    alpha_midstroke_deg: 24.868164677647655
    flip_phase_deg: -17.30770635788355
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [0.1254554066991465, 0.16153398499848184]
    - [0.1254554066991465, -0.16153398499848184]
    - [0.016054677072714064, 0.0]
    - [6.607801430826167e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00016737961408510847}
  stable: true
  collocation_multipliers:
  - [0.1254554066991465, 0.16153398499848184]
  - [0.1254554066991465, -0.16153398499848184]
  - [0.016054677072714064, 0.0]
  - [6.607801430826167e-08, 0.0]
  arclength: 8.901952156180513
  newton_iterations: 4
- parameter: 9.46932466538843
  frequency_hz: 9.46932466539
  initial_state: [0.8738360094522115, -1.1189009410886082, 41.158896931838555, 7.837728660337698]
  metrics:
    stroke_amplitude_deg: 64.23818455546298
    mean_lift_N: 0.026342474797858853
    mean_lift_gf: 2.6861848641339146
    mean_drag_N: 0.016825637070137366
    lift_to_drag: 1.5656152981340747
    lift_coefficient: 1.3506555663521351
    aero_power_W: 0.08125280423914953
    damping_power_W: 0.0015858741639714342
    input_power_W: 0.08283526076525004
    rotation_amplitude_deg: 67.65378784546591
    alpha_midstroke_deg: 24.86667910351935
    flip_phase_deg: -17.40698643212656
    flip_duration: 0.16125
    floquet_multipliers:
    - [0.08225806618715573, 0.16265844110279548]
    - [0.08225806618715573, -0.16265844110279548]
    - [0.00999727874358051, 0.0]
    - [1.2827797662064094e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.1258249679604944e-05}
  stable: true
  collocation_multipliers:
  - [0.08225806618715573, 0.16265844110279548]
  - [0.08225806618715573, -0.16265844110279548]
  - [0.00999727874358051, 0.0]
  - [1.2827797662064094e-07, 0.0]
  arclength: 9.012971356491118
  newton_iterations: 7
- parameter: 9.484771779511576
  frequency_hz: 9.48477177951
  initial_state: [0.8729681905027022, -1.118252395798397, 41.4435001716716, 7.351615621517818]
  metrics:
    stroke_amplitude_deg: 64.36344427966881
    mean_lift_N: 0.026507995069245442
    mean_lift_gf: 2.7030632345648558
    mean_drag_N: 0.01690297660316859
    lift_to_drag: 1.568244202874677
    lift_coefficient: 1.3494510280416763
    aero_power_W: 0.08198334745294372
    damping_power_W: 0.0015940557703284014
    input_power_W: 0.08359079339426077
    rotation_amplitude_deg: 67.66430029959079
    alpha_midstroke_deg: 24.848195742615314
    flip_phase_deg: -17.472001755383513
    flip_duration: 0.16125
    floquet_multipliers:
    - [0.01790791861754333, 0.15258824555912884]
    - [0.01790791861754333, -0.15258824555912884]
    - [0.013215631135601792, 0.0]
    - [1.3413103673138777e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001601871503419548}
  stable: true
  collocation_multipliers:
  - [0.01790791861754333, 0.15258824555912884]
  - [0.01790791861754333, -0.15258824555912884]
  - [0.013215631135601792, 0.0]
  - [1.3413103673138777e-07, 0.0]
  arclength: 9.07958287667748
  newton_iterations: 5
- parameter: 9.501015654665201
  frequency_hz: 9.50101565467
  initial_state: [0.8716021235588157, -1.1180929307407892, 41.77165700572003, 6.9744680701198165]
  metrics:
    stroke_amplitude_deg: 64.49418244576525
    mean_lift_N: 0.026688646542053402
    mean_lift_gf: 2.7214845581369174
    mean_drag_N: 0.01699974149165337
    lift_to_drag: 1.5699442579851668
    lift_coefficient: 1.3485217956085533
    aero_power_W: 0.0828415812359998
    damping_power_W: 0.0016044098004052375
    input_power_W: 0.084451888354334
    rotation_amplitude_deg: 67.6793809527384
    alpha_midstroke_deg: 24.82930519576194
    flip_phase_deg: -17.533581652227664
    flip_duration: 0.16100000000000003
    floquet_multipliers:
    - [-0.10000390519557734, 0.0974591417297476]
    - [-0.10000390519557734, -0.0974591417297476]
    - [0.002710546699193989, 0.0]
    - [7.759810620952795e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.983050401684423e-05}
  stable: true
  collocation_multipliers:
  - [-0.10000390519557734, 0.0974591417297476]
  - [-0.10000390519557734, -0.0974591417297476]
  - [0.002710546699193989, 0.0]
  - [7.759810620952795e-07, 0.0]
  arclength: 9.16617785291975
  newton_iterations: 3
- parameter: 9.515514724585595
  frequency_hz: 9.51551472459
  initial_state: [0.8702095678006717, -1.1180470617536273, 42.08016674957609, 6.633557605702803]
  metrics:
    stroke_amplitude_deg: 64.61428416598554
    mean_lift_N: 0.02685414305136404
    mean_lift_gf: 2.7383605055104483
    mean_drag_N: 0.017092933457902176
    lift_to_drag: 1.5710669627014309
    lift_coefficient: 1.3477279133175408
    aero_power_W: 0.08365522897930595
    damping_power_W: 0.0016147373634609647
    input_power_W: 0.0852585762930706
    rotation_amplitude_deg: 67.6954795057731
    alpha_midstroke_deg: 24.82097701319311
    flip_phase_deg: -17.590608435231477
    flip_duration: 0.16075
    floquet_multipliers:
    - [-0.10234692402959522, 0.1008441411669837]
    - [-0.10234692402959522, -0.1008441411669837]
    - [0.004426620626527362, 0.0]
    - [4.324685897108858e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001335941812723672}
  stable: true
  collocation_multipliers:
  - [-0.10234692402959522, 0.1008441411669837]
  - [-0.10234692402959522, -0.1008441411669837]
  - [0.004426620626527362, 0.0]
  - [4.324685897108858e-07, 0.0]
  arclength: 9.222464587477226
  newton_iterations: 5
- parameter: 9.533683142325689
  frequency_hz: 9.53368314233
  initial_state: [0.8687986676054538, -1.117911814505394, 42.4409153304445, 6.116865775001945]
  metrics:
    stroke_amplitude_deg: 64.7656228632273
    mean_lift_N: 0.027055514867119476
    mean_lift_gf: 2.7588947160467105
    mean_drag_N: 0.01719415508052166
    lift_to_drag: 1.5735297687159528
    lift_coefficient: 1.3463496240405812
    aero_power_W: 0.08459965657006438
    damping_power_W: 0.001626305667603321
    input_power_W: 0.08621747561328577
    rotation_amplitude_deg: 67.70848970505406
    alpha_midstroke_deg: 24.79792723007211
    flip_phase_deg: -17.669390871758754
    flip_duration: 0.16
    floquet_multipliers:
    - [-0.10296825610915511, 0.1039364936146266]
    - [-0.10296825610915511, -0.1039364936146266]
    - [0.003913791548912174, 0.0]
    - [4.5083118533663125e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.843276344571967e-05}
  stable: true
  collocation_multipliers:
  - [-0.10296825610915511, 0.1039364936146266]
  - [-0.10296825610915511, -0.1039364936146266]
  - [0.003913791548912174, 0.0]
  - [4.5083118533663125e-07, 0.0]
  arclength: 9.295637342401946
  newton_iterations: 5
- parameter: 9.557651198881649
  frequency_hz: 9.55765119888
  initial_state: [0.8668581542398605, -1.1178819073546598, 42.925473538889165, 5.410779569336484]
  metrics:
    stroke_amplitude_deg: 64.97008734833216
    mean_lift_N: 0.027324543730815335
    mean_lift_gf: 2.78632802545368
    mean_drag_N: 0.017329843570987994
    lift_to_drag: 1.5767334320639532
    lift_coefficient: 1.3444239308808308
    aero_power_W: 0.08587552957211717
    damping_power_W: 0.0016424013932901888
    input_power_W: 0.08751030601067793
    rotation_amplitude_deg: 67.73147176596913
    alpha_midstroke_deg: 24.82230412132288
    flip_phase_deg: -17.777704442261886
    flip_duration: 0.159
    floquet_multipliers:
    - [0.022438773420564474, 0.15295825991928416]
    - [0.022438773420564474, -0.15295825991928416]
    - [0.011000988360661936, 0.0]
    - [1.4374326046412208e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.713207708926038e-05}
  stable: true
  collocation_multipliers:
  - [0.022438773420564474, 0.15295825991928416]
  - [0.022438773420564474, -0.15295825991928416]
  - [0.011000988360661936, 0.0]
  - [1.4374326046412208e-07, 0.0]
  arclength: 9.39076192380408
  newton_iterations: 6
- parameter: 9.574944654620504
  frequency_hz: 9.57494465462
  initial_state: [0.8654952390310698, -1.1179172048936372, 43.27882947830763, 4.8061301784613715]
  metrics:
    stroke_amplitude_deg: 65.12430154383445
    mean_lift_N: 0.027520263481183357
    mean_lift_gf: 2.8062858857187067
    mean_drag_N: 0.017426041128989347
    lift_to_drag: 1.5792607900713387
    lift_coefficient: 1.3427849251906154
    aero_power_W: 0.08680767910987697
    damping_power_W: 0.0016545594468749278
    input_power_W: 0.08845799020101275
    rotation_amplitude_deg: 67.74993983653385
    alpha_midstroke_deg: 24.788280011899577
    flip_phase_deg: -17.86403034486125
    flip_duration: 0.15825000000000003
    floquet_multipliers:
    - [0.0030690172820782777, 0.15306084378884738]
    - [0.0030690172820782777, -0.15306084378884738]
    - [0.008689722054201352, 0.0]
    - [1.8457261429613195e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.8026817356948614e-05}
  stable: true
  collocation_multipliers:
  - [0.0030690172820782777, 0.15306084378884738]
  - [0.0030690172820782777, -0.15306084378884738]
  - [0.008689722054201352, 0.0]
  - [1.8457261429613195e-07, 0.0]
  arclength: 9.485886505206214
  newton_iterations: 4
- parameter: 9.59794058271707
  frequency_hz: 9.59794058272
  initial_state: [0.8636103648250812, -1.1181158668553892, 43.749683582255365, 4.041812869739498]
  metrics:
    stroke_amplitude_deg: 65.32902884789746
    mean_lift_N: 0.027781366872632662
    mean_lift_gf: 2.8329110218711446
    mean_drag_N: 0.017553842214763762
    lift_to_drag: 1.5826373811920778
    lift_coefficient: 1.3405952069311542
    aero_power_W: 0.0880565825866367
    damping_power_W: 0.0016709049949489225
    input_power_W: 0.08972777832528694
    rotation_amplitude_deg: 67.77177411765128
    alpha_midstroke_deg: 24.804060443868142
    flip_phase_deg: -17.977561729460867
    flip_duration: 0.15725
    floquet_multipliers:
    - [0.19490003359916055, 0.046463060219469686]
    - [0.19490003359916055, -0.046463060219469686]
    - [0.0964279290862748, 0.0]
    - [9.113255965250176e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.24028641678851e-06}
  stable: true
  collocation_multipliers:
  - [0.19490003359916055, 0.046463060219469686]
  - [0.19490003359916055, -0.046463060219469686]
  - [0.0964279290862748, 0.0]
  - [9.113255965250176e-09, 0.0]
  arclength: 9.609548461028988
  newton_iterations: 4
- parameter: 9.632878816414616
  frequency_hz: 9.63287881641
  initial_state: [0.8601626726162985, -1.1186392179497915, 44.4891591569684, 3.1255737035170794]
  metrics:
    stroke_amplitude_deg: 65.63352207592742
    mean_lift_N: 0.028184128944023584
    mean_lift_gf: 2.8739813232881346
    mean_drag_N: 0.017761651642593954
    lift_to_drag: 1.586796628554275
    lift_coefficient: 1.3376841277738196
    aero_power_W: 0.09004567650647402
    damping_power_W: 0.0016971088358810516
    input_power_W: 0.0917262108132361
    rotation_amplitude_deg: 67.80900829801438
    alpha_midstroke_deg: 24.822725240125475
    flip_phase_deg: -18.13747305335202
    flip_duration: 0.1555
    floquet_multipliers:
    - [0.10997056055860743, 0.13018960503584434]
    - [0.10997056055860743, -0.13018960503584434]
    - [0.09639633388156028, 0.0]
    - [1.2409571893546612e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018069566999462803}
  stable: true
  collocation_multipliers:
  - [0.10997056055860743, 0.13018960503584434]
  - [0.10997056055860743, -0.13018960503584434]
  - [0.09639633388156028, 0.0]
  - [1.2409571893546612e-08, 0.0]
  arclength: 9.770309003598594
  newton_iterations: 7
- parameter: 9.652036020430623
  frequency_hz: 9.65203602043
  initial_state: [0.8585489693855287, -1.1189723271160732, 44.88805542973104, 2.422190538918391]
  metrics:
    stroke_amplitude_deg: 65.81243279883724
    mean_lift_N: 0.028405230252170316
    mean_lift_gf: 2.8965273821509196
    mean_drag_N: 0.017865463533140315
    lift_to_drag: 1.589952043476443
    lift_coefficient: 1.3355406986834384
    aero_power_W: 0.09111297751201872
    damping_power_W: 0.001711461384585719
    input_power_W: 0.09281783265039399
    rotation_amplitude_deg: 67.824377044415
    alpha_midstroke_deg: 24.800668889589687
    flip_phase_deg: -18.238584614861203
    flip_duration: 0.1545
    floquet_multipliers:
    - [0.006390576645393487, 0.15810023274380397]
    - [0.006390576645393487, -0.15810023274380397]
    - [0.006358767700598926, 0.0]
    - [2.0575894409607335e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.117432094463241e-05}
  stable: true
  collocation_multipliers:
  - [0.006390576645393487, 0.15810023274380397]
  - [0.006390576645393487, -0.15810023274380397]
  - [0.006358767700598926, 0.0]
  - [2.0575894409607335e-07, 0.0]
  arclength: 9.866765329140359
  newton_iterations: 5
- parameter: 9.67562627154386
  frequency_hz: 9.67562627154
  initial_state: [0.8565069071979472, -1.1194606059475871, 45.37752441072915, 1.6066575429194323]
  metrics:
    stroke_amplitude_deg: 66.0310635327339
    mean_lift_N: 0.028678427734248082
    mean_lift_gf: 2.924385772332864
    mean_drag_N: 0.01799306757028101
    lift_to_drag: 1.593859836419221
    lift_coefficient: 1.332947837153971
    aero_power_W: 0.09243161803559138
    damping_power_W: 0.0017292028046978825
    input_power_W: 0.09416583363284542
    rotation_amplitude_deg: 67.84954358205205
    alpha_midstroke_deg: 24.812492036786324
    flip_phase_deg: -18.35911203089754
    flip_duration: 0.153
    floquet_multipliers:
    - [0.07599801783897984, 0.15027568180366102]
    - [0.07599801783897984, -0.15027568180366102]
    - [0.024010171182414514, 0.0]
    - [4.8590232828644234e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.323366621164977e-05}
  stable: true
  collocation_multipliers:
  - [0.07599801783897984, 0.15027568180366102]
  - [0.07599801783897984, -0.15027568180366102]
  - [0.024010171182414514, 0.0]
  - [4.8590232828644234e-08, 0.0]
  arclength: 9.992158552344652
  newton_iterations: 4
- parameter: 9.70384543171964
  frequency_hz: 9.70384543172
  initial_state: [0.8534132893279861, -1.1200356286064777, 45.986290681189246, 0.9064100148078696]
  metrics:
    stroke_amplitude_deg: 66.28106468786702
    mean_lift_N: 0.029009267739774226
    mean_lift_gf: 2.9581220640865356
    mean_drag_N: 0.018161147041035344
    lift_to_drag: 1.5973257456826606
    lift_coefficient: 1.3304012526002698
    aero_power_W: 0.0940953043081238
    damping_power_W: 0.0017513172785723146
    input_power_W: 0.09584045988110149
    rotation_amplitude_deg: 67.87512728802828
    alpha_midstroke_deg: 24.780166375457185
    flip_phase_deg: -18.48685570775815
    flip_duration: 0.15150000000000002
    floquet_multipliers:
    - [0.049862274557488984, 0.159510281953141]
    - [0.049862274557488984, -0.159510281953141]
    - [0.00746255000773786, 0.0]
    - [1.3931903362539226e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.429127742362065e-05}
  stable: true
  collocation_multipliers:
  - [0.049862274557488984, 0.159510281953141]
  - [0.049862274557488984, -0.159510281953141]
  - [0.00746255000773786, 0.0]
  - [1.3931903362539226e-07, 0.0]
  arclength: 10.155169742510234
  newton_iterations: 4
- parameter: 9.744011482770226
  frequency_hz: 9.74401148277
  initial_state: [0.8496521101634793, -1.1211310384467539, 46.8398675132052, -0.5653767570349497]
  metrics:
    stroke_amplitude_deg: 66.6632905762915
    mean_lift_N: 0.029485075067680066
    mean_lift_gf: 3.006640908738465
    mean_drag_N: 0.018380979279063195
    lift_to_drag: 1.6041079542081287
    lift_coefficient: 1.3257625304761746
    aero_power_W: 0.09641848435080291
    damping_power_W: 0.001782822820475839
    input_power_W: 0.09821552730427885
    rotation_amplitude_deg: 67.91600356266169
    alpha_midstroke_deg: 24.83903357770159
    flip_phase_deg: -18.68134016074436
    flip_duration: 0.14900000000000002
    floquet_multipliers:
    - [0.012365130405483024, 0.15564159625633486]
    - [0.012365130405483024, -0.15564159625633486]
    - [0.0011801916191198345, 0.0]
    - [1.0185252300794626e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001447849784081668}
  stable: true
  collocation_multipliers:
  - [0.012365130405483024, 0.15564159625633486]
  - [0.012365130405483024, -0.15564159625633486]
  - [0.0011801916191198345, 0.0]
  - [1.0185252300794626e-06, 0.0]
  arclength: 10.36708428972549
  newton_iterations: 5
- parameter: 9.757384270558205
  frequency_hz: 9.75738427056
  initial_state: [0.8477301545119852, -1.1213399320631936, 47.14321980576159, -0.7336549319155686]
  metrics:
    stroke_amplitude_deg: 66.7737059791825
    mean_lift_N: 0.02964533060641045
    mean_lift_gf: 3.0229824258447535
    mean_drag_N: 0.018471372240338242
    lift_to_drag: 1.6049338522706094
    lift_coefficient: 1.3249243757803746
    aero_power_W: 0.09726682730203087
    damping_power_W: 0.0017938586460444972
    input_power_W: 0.09905235701575016
    rotation_amplitude_deg: 67.92818833992591
    alpha_midstroke_deg: 24.774301468009
    flip_phase_deg: -18.72717246638643
    flip_duration: 0.14825
    floquet_multipliers:
    - [0.03857839516217205, 0.15861023524217047]
    - [0.03857839516217205, -0.15861023524217047]
    - [0.0016026196867395355, 0.0]
    - [6.820787376349159e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.408615984662275e-05}
  stable: true
  collocation_multipliers:
  - [0.03857839516217205, 0.15861023524217047]
  - [0.03857839516217205, -0.15861023524217047]
  - [0.0016026196867395355, 0.0]
  - [6.820787376349159e-07, 0.0]
  arclength: 10.435956517570448
  newton_iterations: 5
- parameter: 9.774061475157458
  frequency_hz: 9.77406147516
  initial_state: [0.8459548032622896, -1.1218186943505564, 47.5047657132859, -1.3168827253223316]
  metrics:
    stroke_amplitude_deg: 66.92671989972288
    mean_lift_N: 0.0298466772748154
    mean_lift_gf: 3.0435140720649154
    mean_drag_N: 0.01856805191566949
    lift_to_drag: 1.6074210375094833
    lift_coefficient: 1.3233031525165286
    aero_power_W: 0.09825234220617547
    damping_power_W: 0.0018065281911994156
    input_power_W: 0.10005499472810364
    rotation_amplitude_deg: 67.94534642079533
    alpha_midstroke_deg: 24.828335854441782
    flip_phase_deg: -18.7857060417075
    flip_duration: 0.14775000000000002
    floquet_multipliers:
    - [0.14932110095816603, 0.12852426396599995]
    - [0.14932110095816603, -0.12852426396599995]
    - [0.0010807212870073406, 0.0]
    - [6.83187918757988e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.8735390289894866e-05}
  stable: true
  collocation_multipliers:
  - [0.14932110095816603, 0.12852426396599995]
  - [0.14932110095816603, -0.12852426396599995]
  - [0.0010807212870073406, 0.0]
  - [6.83187918757988e-07, 0.0]
  arclength: 10.525490413768894
  newton_iterations: 3
- parameter: 9.785902537151639
  frequency_hz: 9.78590253715
  initial_state: [0.844570920973457, -1.1221142200275989, 47.760253849915614, -1.6560490012630273]
  metrics:
    stroke_amplitude_deg: 67.02651105457531
    mean_lift_N: 0.029989789980222004
    mean_lift_gf: 3.0581075066635397
    mean_drag_N: 0.018641043746961024
    lift_to_drag: 1.6088042272370677
    lift_coefficient: 1.32248573516006
    aero_power_W: 0.09894976129598305
    damping_power_W: 0.0018148484740300912
    input_power_W: 0.10075848432908759
    rotation_amplitude_deg: 67.95745249148378
    alpha_midstroke_deg: 24.758010179859635
    flip_phase_deg: -18.81050956675205
    flip_duration: 0.14725000000000002
    floquet_multipliers:
    - [0.5006806191943012, 0.0]
    - [0.13793824687422798, 0.0]
    - [0.005269132099108153, 0.0]
    - [7.801995490945562e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.0793301589905677e-05}
  stable: true
  collocation_multipliers:
  - [0.5006806191943012, 0.0]
  - [0.13793824687422798, 0.0]
  - [0.005269132099108153, 0.0]
  - [7.801995490945562e-08, 0.0]
  arclength: 10.583687446297883
  newton_iterations: 4
- parameter: 9.823730608295483
  frequency_hz: 9.8237306083
  initial_state: [0.839887740488189, -1.1244611155007358, 48.55136167590063, -4.167022592350306]
  metrics:
    stroke_amplitude_deg: 67.13731659635604
    mean_lift_N: 0.030466848952837747
    mean_lift_gf: 3.1067539835558264
    mean_drag_N: 0.018943285184363688
    lift_to_drag: 1.608319183094278
    lift_coefficient: 1.328798911300859
    aero_power_W: 0.10066445651819111
    damping_power_W: 0.001808330587186398
    input_power_W: 0.10247348657630306
    rotation_amplitude_deg: 67.94728620573383
    alpha_midstroke_deg: 24.777612843108656
    flip_phase_deg: -18.307610076444984
    flip_duration: 0.15150000000000002
    floquet_multipliers:
    - [0.004707419983875135, 0.19342478903162882]
    - [0.004707419983875135, -0.19342478903162882]
    - [0.08411779997284223, 0.0]
    - [7.836898710445968e-09, 0.0]
    stable: true
    periodicity_residual: 0.00037501946509123656
  verification: {status: verified, energy_balance_error: 6.825872222373957e-06}
  stable: true
  collocation_multipliers:
  - [4.330349455332938, 0.0]
  - [0.08576354073881529, 0.04405825195220747]
  - [0.08576354073881529, -0.04405825195220747]
  - [6.031530175866403e-10, 0.0]
  arclength: 10.621515517441727
  newton_iterations: 3
- parameter: 9.836024731417233
  frequency_hz: 9.83602473142
  initial_state: [0.8382383943115586, -1.1250335814411065, 48.80192737161901, -4.695400816971846]
  metrics:
    stroke_amplitude_deg: 67.17716364407232
    mean_lift_N: 0.030606838648985807
    mean_lift_gf: 3.1210289598370298
    mean_drag_N: 0.019026258336168902
    lift_to_drag: 1.6086630438945648
    lift_coefficient: 1.3299903654624061
    aero_power_W: 0.10124549310215519
    damping_power_W: 0.0018089070632847193
    input_power_W: 0.10305671358650662
    rotation_amplitude_deg: 67.95072358736402
    alpha_midstroke_deg: 24.741652861084795
    flip_phase_deg: -18.236104355641814
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.0022873682639034873, 0.16628878497228503]
    - [0.0022873682639034873, -0.16628878497228503]
    - [0.0483877111382366, 0.0]
    - [1.8027008155865308e-08, 0.0]
    stable: true
    periodicity_residual: 0.0004083078229440175
  verification: {status: verified, energy_balance_error: 2.244803842654252e-05}
  stable: true
  collocation_multipliers:
  - [-0.012200231223818506, 0.1011773145373387]
  - [-0.012200231223818506, -0.1011773145373387]
  - [0.021044340934442095, 0.0]
  - [1.1331219968838301e-07, 0.0]
  arclength: 10.633809640563477
  newton_iterations: 3
- parameter: 9.83933870724927
  frequency_hz: 9.83933870725
  initial_state: [0.8376360174713214, -1.1250756950790781, 48.876812835223866, -4.740152361809755]
  metrics:
    stroke_amplitude_deg: 67.19251516465593
    mean_lift_N: 0.030645454498615686
    mean_lift_gf: 3.12496668063158
    mean_drag_N: 0.01905196578403037
    lift_to_drag: 1.6085192911853299
    lift_coefficient: 1.3301634803057902
    aero_power_W: 0.10144200128070129
    damping_power_W: 0.0018103812286988045
    input_power_W: 0.10324731150103374
    rotation_amplitude_deg: 67.94878181218341
    alpha_midstroke_deg: 24.791830006202332
    flip_phase_deg: -18.22978684662098
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.3125788892973654, 0.011854157271863456]
    - [0.3125788892973654, -0.011854157271863456]
    - [0.05142491940627609, 0.0]
    - [4.877914780691559e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.9115161379311715e-05}
  stable: true
  collocation_multipliers:
  - [0.3125788892973654, 0.011854157271863456]
  - [0.3125788892973654, -0.011854157271863456]
  - [0.05142491940627609, 0.0]
  - [4.877914780691559e-09, 0.0]
  arclength: 10.649792000621751
  newton_iterations: 4
- parameter: 9.846850067054694
  frequency_hz: 9.84685006705
  initial_state: [0.8367093688464206, -1.125412697525014, 49.02638793430544, -5.045916660869971]
  metrics:
    stroke_amplitude_deg: 67.2234616289779
    mean_lift_N: 0.030729710757573882
    mean_lift_gf: 3.133558427962034
    mean_drag_N: 0.019097397033826437
    lift_to_drag: 1.6091046702932135
    lift_coefficient: 1.3305605671176486
    aero_power_W: 0.10179765735980743
    damping_power_W: 0.0018115171455906404
    input_power_W: 0.10361014017514956
    rotation_amplitude_deg: 67.95355064044053
    alpha_midstroke_deg: 24.737752082171937
    flip_phase_deg: -18.207002197645522
    flip_duration: 0.15325
    floquet_multipliers:
    - [0.37912271861471925, 0.0]
    - [0.03623259705297442, 0.020644701272652423]
    - [0.03623259705297442, -0.020644701272652423]
    - [3.6645629856420336e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.320224351192874e-06}
  stable: true
  collocation_multipliers:
  - [0.37912271861471925, 0.0]
  - [0.03623259705297442, 0.020644701272652423]
  - [0.03623259705297442, -0.020644701272652423]
  - [3.6645629856420336e-08, 0.0]
  arclength: 10.670569068697507
  newton_iterations: 5
- parameter: 9.857704564831787
  frequency_hz: 9.85770456483
  initial_state: [0.8349409821662035, -1.1255329204941789, 49.25851131599084, -5.182533750799979]
  metrics:
    stroke_amplitude_deg: 67.27774719929974
    mean_lift_N: 0.03085392020388971
    mean_lift_gf: 3.1462242665833604
    mean_drag_N: 0.01917215330921444
    lift_to_drag: 1.6093090695796193
    lift_coefficient: 1.3308479667186333
    aero_power_W: 0.1024134930489529
    damping_power_W: 0.0018164503159362664
    input_power_W: 0.10421604106745909
    rotation_amplitude_deg: 67.96337657174554
    alpha_midstroke_deg: 24.785655164080623
    flip_phase_deg: -18.200632888303204
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.05138030250539383, 0.0]
    - [0.02039591682121652, 0.03565372332456582]
    - [0.02039591682121652, -0.03565372332456582]
    - [2.733545268288175e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013339882505308037}
  stable: true
  collocation_multipliers:
  - [0.05138030250539383, 0.0]
  - [0.02039591682121652, 0.03565372332456582]
  - [0.02039591682121652, -0.03565372332456582]
  - [2.733545268288175e-07, 0.0]
  arclength: 10.69757925719599
  newton_iterations: 10
- parameter: 9.863191925466102
  frequency_hz: 9.86319192547
  initial_state: [0.8344569739192871, -1.125992339554592, 49.36462585225011, -5.571891918509898]
  metrics:
    stroke_amplitude_deg: 67.30172040935685
    mean_lift_N: 0.03091327955481618
    mean_lift_gf: 3.152277235836517
    mean_drag_N: 0.019199256981586237
    lift_to_drag: 1.6101289536602752
    lift_coefficient: 1.3309763918118742
    aero_power_W: 0.10264012784747764
    damping_power_W: 0.0018164007765120993
    input_power_W: 0.1044610146476359
    rotation_amplitude_deg: 67.96105104018802
    alpha_midstroke_deg: 24.779243390343733
    flip_phase_deg: -18.18779033354256
    flip_duration: 0.15425
    floquet_multipliers:
    - [0.04593503532874832, 0.1539945912205338]
    - [0.04593503532874832, -0.1539945912205338]
    - [0.00812217395641685, 0.0]
    - [1.1327836811862384e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.294447704998508e-05}
  stable: true
  collocation_multipliers:
  - [0.04593503532874832, 0.1539945912205338]
  - [0.04593503532874832, -0.1539945912205338]
  - [0.00812217395641685, 0.0]
  - [1.1327836811862384e-07, 0.0]
  arclength: 10.71378537029508
  newton_iterations: 3
- parameter: 9.865734794526206
  frequency_hz: 9.86573479453
  initial_state: [0.833825786298923, -1.1258143959455758, 49.42532892536356, -5.44045823989727]
  metrics:
    stroke_amplitude_deg: 67.31701008636844
    mean_lift_N: 0.03094392029119629
    mean_lift_gf: 3.155401721402955
    mean_drag_N: 0.019222223308273508
    lift_to_drag: 1.6097992305540225
    lift_coefficient: 1.3310041038528375
    aero_power_W: 0.10282935591999146
    damping_power_W: 0.0018188964784605181
    input_power_W: 0.10463752046222069
    rotation_amplitude_deg: 67.96142890515553
    alpha_midstroke_deg: 24.762461804022188
    flip_phase_deg: -18.19357468212579
    flip_duration: 0.15400000000000003
    floquet_multipliers:
    - [0.08745411444184703, 0.1737123782765868]
    - [0.08745411444184703, -0.1737123782765868]
    - [0.012903145642395447, 0.0]
    - [4.790042318119382e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001025629829900085}
  stable: true
  collocation_multipliers:
  - [0.08745411444184703, 0.1737123782765868]
  - [0.08745411444184703, -0.1737123782765868]
  - [0.012903145642395447, 0.0]
  - [4.790042318119382e-08, 0.0]
  arclength: 10.734853317323896
  newton_iterations: 4
- parameter: 9.875785793458327
  frequency_hz: 9.87578579346
  initial_state: [0.8329327318137504, -1.126527542123431, 49.61672695370111, -6.043208897101562]
  metrics:
    stroke_amplitude_deg: 67.36685338678261
    mean_lift_N: 0.03105279249387858
    mean_lift_gf: 3.16650359642473
    mean_drag_N: 0.01926970069024933
    lift_to_drag: 1.611482865927005
    lift_coefficient: 1.330997943148306
    aero_power_W: 0.10326071926953029
    damping_power_W: 0.001820007415668541
    input_power_W: 0.1051017182708438
    rotation_amplitude_deg: 67.96485791050983
    alpha_midstroke_deg: 24.765125034038217
    flip_phase_deg: -18.186928579914127
    flip_duration: 0.1545
    floquet_multipliers:
    - [0.09037267398769341, 0.15192038344867412]
    - [0.09037267398769341, -0.15192038344867412]
    - [0.0022936332132688433, 0.0]
    - [3.264738561108048e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00019972637926697818}
  stable: true
  collocation_multipliers:
  - [0.09037267398769341, 0.15192038344867412]
  - [0.09037267398769341, -0.15192038344867412]
  - [0.0022936332132688433, 0.0]
  - [3.264738561108048e-07, 0.0]
  arclength: 10.762241648461357
  newton_iterations: 5
- parameter: 9.878587200201613
  frequency_hz: 9.8785872002
  initial_state: [0.8318711036232669, -1.1260096849663506, 49.69375932429731, -5.651282928884463]
  metrics:
    stroke_amplitude_deg: 67.38469709990473
    mean_lift_N: 0.03108956601075535
    mean_lift_gf: 3.170253451561476
    mean_drag_N: 0.019304188143860534
    lift_to_drag: 1.6105088584439131
    lift_coefficient: 1.3311132122730736
    aero_power_W: 0.10353908799570981
    damping_power_W: 0.0018246850145709008
    input_power_W: 0.10534508656160879
    rotation_amplitude_deg: 67.9748436766405
    alpha_midstroke_deg: 24.818075103459684
    flip_phase_deg: -18.19710520436236
    flip_duration: 0.1545
    floquet_multipliers:
    - [0.09134738366341505, 0.16163011046928916]
    - [0.09134738366341505, -0.16163011046928916]
    - [0.005413186667815762, 0.0]
    - [1.2394395926931555e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001773832010759128}
  stable: true
  collocation_multipliers:
  - [0.09134738366341505, 0.16163011046928916]
  - [0.09134738366341505, -0.16163011046928916]
  - [0.005413186667815762, 0.0]
  - [1.2394395926931555e-07, 0.0]
  arclength: 10.797846478940057
  newton_iterations: 4
- parameter: 9.888707481253258
  frequency_hz: 9.88870748125
  initial_state: [0.8304711890054183, -1.1263483101601646, 49.90456601946405, -5.9647185000821885]
  metrics:
    stroke_amplitude_deg: 67.43931486114018
    mean_lift_N: 0.031203175247684064
    mean_lift_gf: 3.181838369645502
    mean_drag_N: 0.019364757087321896
    lift_to_drag: 1.6113383249259956
    lift_coefficient: 1.3310856518093972
    aero_power_W: 0.10407495147388551
    damping_power_W: 0.0018285650132554953
    input_power_W: 0.10588967604991324
    rotation_amplitude_deg: 67.97619085682933
    alpha_midstroke_deg: 24.815630083214984
    flip_phase_deg: -18.202160498844282
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.06077212198558443, 0.15802204768673545]
    - [0.06077212198558443, -0.15802204768673545]
    - [0.002413342156509268, 0.0]
    - [3.225189042960655e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013070620049155843}
  stable: true
  collocation_multipliers:
  - [0.06077212198558443, 0.15802204768673545]
  - [0.06077212198558443, -0.15802204768673545]
  - [0.002413342156509268, 0.0]
  - [3.225189042960655e-07, 0.0]
  arclength: 10.844132758562367
  newton_iterations: 4
- parameter: 9.900136581892696
  frequency_hz: 9.90013658189
  initial_state: [0.8287061014061126, -1.1264895752688813, 50.143724029098486, -6.126992874415901]
  metrics:
    stroke_amplitude_deg: 67.50287616368954
    mean_lift_N: 0.03133245747142931
    mean_lift_gf: 3.195021487605789
    mean_drag_N: 0.019436497005832186
    lift_to_drag: 1.6120424098039674
    lift_coefficient: 1.3310062733657593
    aero_power_W: 0.10471803652924838
    damping_power_W: 0.0018343288682302681
    input_power_W: 0.10653104367363188
    rotation_amplitude_deg: 67.98714374824284
    alpha_midstroke_deg: 24.77359670874835
    flip_phase_deg: -18.215439454632968
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.03458316667443612, 0.1394987654691997]
    - [0.03458316667443612, -0.1394987654691997]
    - [0.0003286183809803625, 0.0]
    - [3.3061922616598683e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00020014563935084187}
  stable: true
  collocation_multipliers:
  - [0.03458316667443612, 0.1394987654691997]
  - [0.03458316667443612, -0.1394987654691997]
  - [0.0003286183809803625, 0.0]
  - [3.3061922616598683e-06, 0.0]
  arclength: 10.90430492207137
  newton_iterations: 4
- parameter: 9.918004639020893
  frequency_hz: 9.91800463902
  initial_state: [0.8266793189041519, -1.1273872234873847, 50.502026056113074, -6.90696089028637]
  metrics:
    stroke_amplitude_deg: 67.60813098486237
    mean_lift_N: 0.03152931352832128
    mean_lift_gf: 3.2150952188893536
    mean_drag_N: 0.01952725204400391
    lift_to_drag: 1.6146313601765976
    lift_coefficient: 1.3303950242937412
    aero_power_W: 0.10560351827751528
    damping_power_W: 0.001840507261881842
    input_power_W: 0.10745961866443196
    rotation_amplitude_deg: 67.99099766749919
    alpha_midstroke_deg: 24.779376211957494
    flip_phase_deg: -18.246555209796487
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.19162172497355484, 0.07926337637643052]
    - [0.19162172497355484, -0.07926337637643052]
    - [0.0019108798733232788, 0.0]
    - [2.699546215230393e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00014510683388454794}
  stable: true
  collocation_multipliers:
  - [0.19162172497355484, 0.07926337637643052]
  - [0.19162172497355484, -0.07926337637643052]
  - [0.0019108798733232788, 0.0]
  - [2.699546215230393e-07, 0.0]
  arclength: 10.982528734633075
  newton_iterations: 4
- parameter: 9.937942593424
  frequency_hz: 9.93794259342
  initial_state: [0.8235675941981688, -1.1276534752622078, 50.923473569547966, -7.211253778246765]
  metrics:
    stroke_amplitude_deg: 67.72734433236937
    mean_lift_N: 0.03175540633150938
    mean_lift_gf: 3.2381502685942074
    mean_drag_N: 0.019648795717268516
    lift_to_drag: 1.616150261239719
    lift_coefficient: 1.3298699858359233
    aero_power_W: 0.10674651731131878
    damping_power_W: 0.001851582543314651
    input_power_W: 0.10860705622670226
    rotation_amplitude_deg: 68.00672177404648
    alpha_midstroke_deg: 24.753087602182845
    flip_phase_deg: -18.290203749746297
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.32674054153283805, 0.0]
    - [0.14369014191539722, 0.0]
    - [0.006688197244592619, 0.0]
    - [6.195250591662176e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.24658395135951e-05}
  stable: true
  collocation_multipliers:
  - [0.32674054153283805, 0.0]
  - [0.14369014191539722, 0.0]
  - [0.006688197244592619, 0.0]
  - [6.195250591662176e-08, 0.0]
  arclength: 11.08421969096329
  newton_iterations: 4
- parameter: 9.948713329387646
  frequency_hz: 9.94871332939
  initial_state: [0.8214800419606533, -1.1274664291125491, 51.16066057263503, -7.122551933639269]
  metrics:
    stroke_amplitude_deg: 67.789653964983
    mean_lift_N: 0.03188005773682073
    mean_lift_gf: 3.2508611744908538
    mean_drag_N: 0.01972451584658307
    lift_to_drag: 1.6162656657726482
    lift_coefficient: 1.3297530726002744
    aero_power_W: 0.10742910986593265
    damping_power_W: 0.001859060650364645
    input_power_W: 0.10927157892023524
    rotation_amplitude_deg: 68.01982713370387
    alpha_midstroke_deg: 24.762860591945433
    flip_phase_deg: -18.31191987097738
    flip_duration: 0.1555
    floquet_multipliers:
    - [0.09124962442210818, 0.1351643146393343]
    - [0.09124962442210818, -0.1351643146393343]
    - [0.007874598681115159, 0.0]
    - [1.0075782670393341e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001518381652942599}
  stable: true
  collocation_multipliers:
  - [0.09124962442210818, 0.1351643146393343]
  - [0.09124962442210818, -0.1351643146393343]
  - [0.007874598681115159, 0.0]
  - [1.0075782670393341e-07, 0.0]
  arclength: 11.150318812577929
  newton_iterations: 4
- parameter: 9.965818760839293
  frequency_hz: 9.96581876084
  initial_state: [0.8191117830743739, -1.1278717091058925, 51.5101209510899, -7.524040470012026]
  metrics:
    stroke_amplitude_deg: 67.89619826391193
    mean_lift_N: 0.03207138404287806
    mean_lift_gf: 3.270371028116437
    mean_drag_N: 0.01981681608420948
    lift_to_drag: 1.618392374768685
    lift_coefficient: 1.3289645281811164
    aero_power_W: 0.10836112919743435
    damping_power_W: 0.0018677724106231993
    input_power_W: 0.11022872407770377
    rotation_amplitude_deg: 68.03096903126297
    alpha_midstroke_deg: 24.74538838473574
    flip_phase_deg: -18.360216429739644
    flip_duration: 0.1555
    floquet_multipliers:
    - [0.18481200617067983, 0.05888342751368498]
    - [0.18481200617067983, -0.05888342751368498]
    - [0.014671772455145619, 0.0]
    - [3.657961255122183e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.6105634466667082e-06}
  stable: true
  collocation_multipliers:
  - [0.18481200617067983, 0.05888342751368498]
  - [0.18481200617067983, -0.05888342751368498]
  - [0.014671772455145619, 0.0]
  - [3.657961255122183e-08, 0.0]
  arclength: 11.23624767067696
  newton_iterations: 5
- parameter: 9.985988816238951
  frequency_hz: 9.98598881624
  initial_state: [0.8156766482220574, -1.1279139935395066, 51.94045261461394, -7.656392816789334]
  metrics:
    stroke_amplitude_deg: 68.01936354008835
    mean_lift_N: 0.03230142186611465
    mean_lift_gf: 3.2938283579116874
    mean_drag_N: 0.019941941526612914
    lift_to_drag: 1.6197731711833456
    lift_coefficient: 1.3282717391158345
    aero_power_W: 0.1095655060938524
    damping_power_W: 0.0018804297454221703
    input_power_W: 0.11143143511534184
    rotation_amplitude_deg: 68.04766294705396
    alpha_midstroke_deg: 24.754176885266443
    flip_phase_deg: -18.415255224943166
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.14120810831351707, 0.10531522695483536]
    - [0.14120810831351707, -0.10531522695483536]
    - [0.022097494578628175, 0.0]
    - [3.0023590660448734e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013013135761666492}
  stable: true
  collocation_multipliers:
  - [0.14120810831351707, 0.10531522695483536]
  - [0.14120810831351707, -0.10531522695483536]
  - [0.022097494578628175, 0.0]
  - [3.0023590660448734e-08, 0.0]
  arclength: 11.3479551862057
  newton_iterations: 10
- parameter: 9.999494960044268
  frequency_hz: 9.99949496004
  initial_state: [0.813779312094042, -1.1282183676087578, 52.21697120361008, -7.965117752007747]
  metrics:
    stroke_amplitude_deg: 68.10679066487707
    mean_lift_N: 0.032452886489367
    mean_lift_gf: 3.309273451113989
    mean_drag_N: 0.02001306766909841
    lift_to_drag: 1.6215848077841932
    lift_coefficient: 1.3274829092097085
    aero_power_W: 0.11031194917427704
    damping_power_W: 0.0018878049520724446
    input_power_W: 0.11220041082906368
    rotation_amplitude_deg: 68.05798825095073
    alpha_midstroke_deg: 24.793412091863697
    flip_phase_deg: -18.461234971035026
    flip_duration: 0.15525
    floquet_multipliers:
    - [-0.03838213256566064, 0.1141770145438459]
    - [-0.03838213256566064, -0.1141770145438459]
    - [0.0008513738113552211, 0.0]
    - [1.6495060978666714e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.852943936109923e-06}
  stable: true
  collocation_multipliers:
  - [-0.03838213256566064, 0.1141770145438459]
  - [-0.03838213256566064, -0.1141770145438459]
  - [0.0008513738113552211, 0.0]
  - [1.6495060978666714e-06, 0.0]
  arclength: 11.414979695522945
  newton_iterations: 6
- parameter: 10.013505143874061
  frequency_hz: 10.0135051439
  initial_state: [0.8114261337637156, -1.1282352912337286, 52.51158796091839, -8.049009605995009]
  metrics:
    stroke_amplitude_deg: 68.19366241611922
    mean_lift_N: 0.0326121050357854
    mean_lift_gf: 3.3255092244329507
    mean_drag_N: 0.020096626048878137
    lift_to_drag: 1.6227651823976652
    lift_coefficient: 1.3268783940301463
    aero_power_W: 0.1111422256110057
    damping_power_W: 0.0018966358524587497
    input_power_W: 0.11303454861217178
    rotation_amplitude_deg: 68.07048814994208
    alpha_midstroke_deg: 24.799077695880186
    flip_phase_deg: -18.50396747446439
    flip_duration: 0.155
    floquet_multipliers:
    - [0.37520351077891834, 0.0]
    - [0.10886421731112078, 0.0]
    - [0.09224664257521446, 0.0]
    - [5.3804049534040915e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.815516004283689e-05}
  stable: true
  collocation_multipliers:
  - [0.37520351077891834, 0.0]
  - [0.10886421731112078, 0.0]
  - [0.09224664257521446, 0.0]
  - [5.3804049534040915e-09, 0.0]
  arclength: 11.48200420484019
  newton_iterations: 4
- parameter: 10.019162792419428
  frequency_hz: 10.0191627924
  initial_state: [0.8106997569475877, -1.1284017339178734, 52.62550988518435, -8.21344366345067]
  metrics:
    stroke_amplitude_deg: 68.23191162995661
    mean_lift_N: 0.032675109275173454
    mean_lift_gf: 3.3319338688719853
    mean_drag_N: 0.02012344693237606
    lift_to_drag: 1.6237332195113834
    lift_coefficient: 1.3264524178898593
    aero_power_W: 0.11144545947291447
    damping_power_W: 0.0018995581513126048
    input_power_W: 0.11335314930683732
    rotation_amplitude_deg: 68.07238730608547
    alpha_midstroke_deg: 24.751847064734772
    flip_phase_deg: -18.526075735181735
    flip_duration: 0.155
    floquet_multipliers:
    - [-0.001259272899546339, 0.12896702426182852]
    - [-0.001259272899546339, -0.12896702426182852]
    - [0.0004832388256349365, 0.0]
    - [2.4042648438136773e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.173759758747386e-05}
  stable: true
  collocation_multipliers:
  - [-0.001259272899546339, 0.12896702426182852]
  - [-0.001259272899546339, -0.12896702426182852]
  - [0.0004832388256349365, 0.0]
  - [2.4042648438136773e-06, 0.0]
  arclength: 11.503787170368295
  newton_iterations: 8
- parameter: 10.021455053866879
  frequency_hz: 10.0214550539
  initial_state: [0.8102740208444308, -1.1283830832648416, 52.67481495375419, -8.208270989511995]
  metrics:
    stroke_amplitude_deg: 68.24583977166803
    mean_lift_N: 0.03270144826300303
    mean_lift_gf: 3.33461969816431
    mean_drag_N: 0.020138052823911436
    lift_to_drag: 1.6238634662917422
    lift_coefficient: 1.326372862535668
    aero_power_W: 0.11158754761285533
    damping_power_W: 0.0019011501496860855
    input_power_W: 0.11349390819755188
    rotation_amplitude_deg: 68.0719633764518
    alpha_midstroke_deg: 24.787835336907186
    flip_phase_deg: -18.532910002391468
    flip_duration: 0.155
    floquet_multipliers:
    - [0.1870031185651732, 0.011088921867315726]
    - [0.1870031185651732, -0.011088921867315726]
    - [0.04765429405051265, 0.0]
    - [1.1921004231350993e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.5909380452349465e-05}
  stable: true
  collocation_multipliers:
  - [0.1870031185651732, 0.011088921867315726]
  - [0.1870031185651732, -0.011088921867315726]
  - [0.04765429405051265, 0.0]
  - [1.1921004231350993e-08, 0.0]
  arclength: 11.516856949685158
  newton_iterations: 3
- parameter: 10.022895904469086
  frequency_hz: 10.0228959045
  initial_state: [0.8096792649573917, -1.1281313286812025, 52.71203688436005, -8.000738920934802]
  metrics:
    stroke_amplitude_deg: 68.24994492440078
    mean_lift_N: 0.03271924243950529
    mean_lift_gf: 3.3364341991919044
    mean_drag_N: 0.020156138540842472
    lift_to_drag: 1.623289221455099
    lift_coefficient: 1.3265534718955703
    aero_power_W: 0.1117203972671895
    damping_power_W: 0.0019029432279209428
    input_power_W: 0.11360850069331771
    rotation_amplitude_deg: 68.07769867156976
    alpha_midstroke_deg: 24.764959153887503
    flip_phase_deg: -18.530573858781157
    flip_duration: 0.155
    floquet_multipliers:
    - [0.15447266364039006, 0.0833779899468775]
    - [0.15447266364039006, -0.0833779899468775]
    - [0.047390993283396944, 0.0]
    - [1.3757819057825364e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013062228356307666}
  stable: true
  collocation_multipliers:
  - [0.15447266364039006, 0.0833779899468775]
  - [0.15447266364039006, -0.0833779899468775]
  - [0.047390993283396944, 0.0]
  - [1.3757819057825364e-08, 0.0]
  arclength: 11.53384766279708
  newton_iterations: 3
- parameter: 10.030338532718645
  frequency_hz: 10.0303385327
  initial_state: [0.8092170286237831, -1.1287396516607802, 52.853482159490156, -8.53981725154912]
  metrics:
    stroke_amplitude_deg: 68.30845730231964
    mean_lift_N: 0.032800696287759404
    mean_lift_gf: 3.3447401801593206
    mean_drag_N: 0.020178133285011182
    lift_to_drag: 1.6255565281712443
    lift_coefficient: 1.3256091633173122
    aero_power_W: 0.11205739064825311
    damping_power_W: 0.001905792729894161
    input_power_W: 0.11399180497107791
    rotation_amplitude_deg: 68.07908405784218
    alpha_midstroke_deg: 24.756165464964372
    flip_phase_deg: -18.571857353625244
    flip_duration: 0.1545
    floquet_multipliers:
    - [0.11331767800957335, 0.11566353720596556]
    - [0.11331767800957335, -0.11566353720596556]
    - [0.03259361584984814, 0.0]
    - [2.3311494147975066e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0002510846541811035}
  stable: true
  collocation_multipliers:
  - [0.11331767800957335, 0.11566353720596556]
  - [0.11331767800957335, -0.11566353720596556]
  - [0.03259361584984814, 0.0]
  - [2.3311494147975066e-08, 0.0]
  arclength: 11.555935589842576
  newton_iterations: 5
- parameter: 10.03225045000337
  frequency_hz: 10.03225045
  initial_state: [0.8081206955422653, -1.1281776556925018, 52.90856343993262, -8.077633092149211]
  metrics:
    stroke_amplitude_deg: 68.30910514005348
    mean_lift_N: 0.03282544463822882
    mean_lift_gf: 3.347263809581133
    mean_drag_N: 0.020210678873540215
    lift_to_drag: 1.6241633862781242
    lift_coefficient: 1.3260785967697126
    aero_power_W: 0.11227493109294769
    damping_power_W: 0.0019089436824483944
    input_power_W: 0.11416718329853655
    rotation_amplitude_deg: 68.0877759912935
    alpha_midstroke_deg: 24.79619383025494
    flip_phase_deg: -18.562059360274432
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.28371497521975686, 0.0]
    - [0.1274932961882173, 0.0]
    - [0.0667910807695666, 0.0]
    - [7.956658301759483e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014620205541802096}
  stable: true
  collocation_multipliers:
  - [0.28371497521975686, 0.0]
  - [0.1274932961882173, 0.0]
  - [0.0667910807695666, 0.0]
  - [7.956658301759483e-09, 0.0]
  arclength: 11.584649895001723
  newton_iterations: 4
- parameter: 10.038083098649519
  frequency_hz: 10.0380830986
  initial_state: [0.8076137059288326, -1.1285508953857057, 53.02277176149074, -8.419370323298484]
  metrics:
    stroke_amplitude_deg: 68.35348207840424
    mean_lift_N: 0.03288996157297122
    mean_lift_gf: 3.35384270601798
    mean_drag_N: 0.020230715254987694
    lift_to_drag: 1.6257438829238877
    lift_coefficient: 1.3254186499600844
    aero_power_W: 0.11255776582943822
    damping_power_W: 0.0019114912640076835
    input_power_W: 0.11448125317468345
    rotation_amplitude_deg: 68.08770856852134
    alpha_midstroke_deg: 24.717937123634826
    flip_phase_deg: -18.592396708978853
    flip_duration: 0.1545
    floquet_multipliers:
    - [0.025854786676490993, 0.13355064449301365]
    - [0.025854786676490993, -0.13355064449301365]
    - [0.004518617841852765, 0.0]
    - [2.329703026331728e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001047864248939405}
  stable: true
  collocation_multipliers:
  - [0.025854786676490993, 0.13355064449301365]
  - [0.025854786676490993, -0.13355064449301365]
  - [0.004518617841852765, 0.0]
  - [2.329703026331728e-07, 0.0]
  arclength: 11.60331419335517
  newton_iterations: 5
- parameter: 10.041339547220158
  frequency_hz: 10.0413395472
  initial_state: [0.8065715369197233, -1.1281527613264344, 53.097722121577235, -8.09785811617835]
  metrics:
    stroke_amplitude_deg: 68.36530800733853
    mean_lift_N: 0.03292828523389629
    mean_lift_gf: 3.357750631856576
    mean_drag_N: 0.02026342683721994
    lift_to_drag: 1.6250106903642523
    lift_coefficient: 1.325643756606052
    aero_power_W: 0.11281212351638903
    damping_power_W: 0.0019146107845559692
    input_power_W: 0.11471011842997375
    rotation_amplitude_deg: 68.09241410708563
    alpha_midstroke_deg: 24.73478982978728
    flip_phase_deg: -18.590864065535833
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.1521907087627008, 0.08347495625248884]
    - [0.1521907087627008, -0.08347495625248884]
    - [0.04751080242215224, 0.0]
    - [1.3628278475012289e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001448509616995186}
  stable: true
  collocation_multipliers:
  - [0.1521907087627008, 0.08347495625248884]
  - [0.1521907087627008, -0.08347495625248884]
  - [0.04751080242215224, 0.0]
  - [1.3628278475012289e-08, 0.0]
  arclength: 11.627577781214649
  newton_iterations: 4
- parameter: 10.04676805232605
  frequency_hz: 10.0467680523
  initial_state: [0.8062867470753942, -1.1286392275758412, 53.200797945643004, -8.53466365241153]
  metrics:
    stroke_amplitude_deg: 68.41009777195029
    mean_lift_N: 0.032987893308299175
    mean_lift_gf: 3.3638289638458776
    mean_drag_N: 0.020277232259144254
    lift_to_drag: 1.6268439837701667
    lift_coefficient: 1.324872172706967
    aero_power_W: 0.11305288362754709
    damping_power_W: 0.0019166512914690456
    input_power_W: 0.11499010982446492
    rotation_amplitude_deg: 68.09227654755087
    alpha_midstroke_deg: 24.721485788560784
    flip_phase_deg: -18.62422721884044
    flip_duration: 0.1545
    floquet_multipliers:
    - [-0.07333173263036476, 0.12000006538147832]
    - [-0.07333173263036476, -0.12000006538147832]
    - [0.0075783574995679235, 0.0]
    - [1.280770611874261e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001789276093412897}
  stable: true
  collocation_multipliers:
  - [-0.07333173263036476, 0.12000006538147832]
  - [-0.07333173263036476, -0.12000006538147832]
  - [0.0075783574995679235, 0.0]
  - [1.280770611874261e-07, 0.0]
  arclength: 11.64334911332331
  newton_iterations: 4
- parameter: 10.051907057611366
  frequency_hz: 10.0519070576
  initial_state: [0.8047269393629781, -1.12816452524905, 53.3215946980488, -8.146028263110624]
  metrics:
    stroke_amplitude_deg: 68.4320156145081
    mean_lift_N: 0.033048642332993
    mean_lift_gf: 3.370023640386166
    mean_drag_N: 0.02032594708571784
    lift_to_drag: 1.6259336991098852
    lift_coefficient: 1.3251059420341427
    aero_power_W: 0.1134504979273068
    damping_power_W: 0.0019216669458643149
    input_power_W: 0.11535124582968992
    rotation_amplitude_deg: 68.10409805114602
    alpha_midstroke_deg: 24.790353430555854
    flip_phase_deg: -18.627106788950336
    flip_duration: 0.15425
    floquet_multipliers:
    - [-0.02029598713998783, 0.12701314880188638]
    - [-0.02029598713998783, -0.12701314880188638]
    - [0.00034039806728465674, 0.0]
    - [3.1967625592129062e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001813508240047956}
  stable: true
  collocation_multipliers:
  - [-0.02029598713998783, 0.12701314880188638]
  - [-0.02029598713998783, -0.12701314880188638]
  - [0.00034039806728465674, 0.0]
  - [3.1967625592129062e-06, 0.0]
  arclength: 11.66385184506457
  newton_iterations: 5
- parameter: 10.057389467183254
  frequency_hz: 10.0573894672
  initial_state: [0.8043510248806979, -1.1285940533362253, 53.427972981826635, -8.543011407201199]
  metrics:
    stroke_amplitude_deg: 68.47659192866153
    mean_lift_N: 0.03310907128474477
    mean_lift_gf: 3.376185678569621
    mean_drag_N: 0.020342113982387753
    lift_to_drag: 1.6276121210121366
    lift_coefficient: 1.3243560462797488
    aero_power_W: 0.11370791238397454
    damping_power_W: 0.0019240212936458088
    input_power_W: 0.11564319590797727
    rotation_amplitude_deg: 68.1038281135162
    alpha_midstroke_deg: 24.788882376515467
    flip_phase_deg: -18.66000434930994
    flip_duration: 0.15400000000000003
    floquet_multipliers:
    - [0.14138759792013722, 0.09270320067840393]
    - [0.14138759792013722, -0.09270320067840393]
    - [0.04471474935103702, 0.0]
    - [1.4933030782674128e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.738774744585221e-05}
  stable: true
  collocation_multipliers:
  - [0.14138759792013722, 0.09270320067840393]
  - [0.14138759792013722, -0.09270320067840393]
  - [0.04471474935103702, 0.0]
  - [1.4933030782674128e-08, 0.0]
  arclength: 11.69050539632821
  newton_iterations: 3
- parameter: 10.061928813649699
  frequency_hz: 10.0619288136
  initial_state: [0.8031726023699379, -1.1282535862253475, 53.52672928895959, -8.264239626305532]
  metrics:
    stroke_amplitude_deg: 68.49718342866183
    mean_lift_N: 0.03316156362320882
    mean_lift_gf: 3.3815384074285126
    mean_drag_N: 0.020378679554009155
    lift_to_drag: 1.627267533959768
    lift_coefficient: 1.3244624881761569
    aero_power_W: 0.11402227998879078
    damping_power_W: 0.00192759667340369
    input_power_W: 0.11594060152395032
    rotation_amplitude_deg: 68.10760694120366
    alpha_midstroke_deg: 24.718379381079714
    flip_phase_deg: -18.664371213104722
    flip_duration: 0.15400000000000003
    floquet_multipliers:
    - [-0.07977148992719249, 0.11572045609914595]
    - [-0.07977148992719249, -0.11572045609914595]
    - [0.009258035467160747, 0.0]
    - [1.0425230978215166e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.999905229257997e-05}
  stable: true
  collocation_multipliers:
  - [-0.07977148992719249, 0.11572045609914595]
  - [-0.07977148992719249, -0.11572045609914595]
  - [0.009258035467160747, 0.0]
  - [1.0425230978215166e-07, 0.0]
  arclength: 11.725155012970939
  newton_iterations: 3
- parameter: 10.072469808648348
  frequency_hz: 10.0724698086
  initial_state: [0.8015443296774921, -1.1283888905617958, 53.74442085930462, -8.425490756250163]
  metrics:
    stroke_amplitude_deg: 68.56743517418793
    mean_lift_N: 0.0332806868054459
    mean_lift_gf: 3.39368559145538
    mean_drag_N: 0.020434144105914903
    lift_to_drag: 1.6286802438577506
    lift_coefficient: 1.3237229347977102
    aero_power_W: 0.11463044003432904
    damping_power_W: 0.0019341508595751092
    input_power_W: 0.11656533344893993
    rotation_amplitude_deg: 68.11522516451538
    alpha_midstroke_deg: 24.742183749301084
    flip_phase_deg: -18.706305393696883
    flip_duration: 0.15400000000000003
    floquet_multipliers:
    - [-0.030890343244245517, 0.12844473810866364]
    - [-0.030890343244245517, -0.12844473810866364]
    - [0.0018564045756240804, 0.0]
    - [5.289267217748245e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.370290495590344e-06}
  stable: true
  collocation_multipliers:
  - [-0.030890343244245517, 0.12844473810866364]
  - [-0.030890343244245517, -0.12844473810866364]
  - [0.0018564045756240804, 0.0]
  - [5.289267217748245e-07, 0.0]
  arclength: 11.770199514606487
  newton_iterations: 5
- parameter: 10.084088599181358
  frequency_hz: 10.0840885992
  initial_state: [0.8000447359905459, -1.1287626118652188, 53.98000247106089, -8.802433035127164]
  metrics:
    stroke_amplitude_deg: 68.65117208739824
    mean_lift_N: 0.033411442128918764
    mean_lift_gf: 3.407018923783225
    mean_drag_N: 0.020486353385123914
    lift_to_drag: 1.6309121248089156
    lift_coefficient: 1.322630624587029
    aero_power_W: 0.11526624049073281
    damping_power_W: 0.001940873264050331
    input_power_W: 0.11723725596129965
    rotation_amplitude_deg: 68.12342464896223
    alpha_midstroke_deg: 24.741724527598183
    flip_phase_deg: -18.761745151569023
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [-0.00737630753473421, 0.1256408844009022]
    - [-0.00737630753473421, -0.1256408844009022]
    - [0.0012453812535940304, 0.0]
    - [8.527502991572305e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0002571043331691514}
  stable: true
  collocation_multipliers:
  - [-0.00737630753473421, 0.1256408844009022]
  - [-0.00737630753473421, -0.1256408844009022]
  - [0.0012453812535940304, 0.0]
  - [8.527502991572305e-07, 0.0]
  arclength: 11.8287573667327
  newton_iterations: 4
- parameter: 10.096771827428384
  frequency_hz: 10.0967718274
  initial_state: [0.7969196038659079, -1.1281025971700585, 54.25779370424548, -8.231844480709983]
  metrics:
    stroke_amplitude_deg: 68.71472644327434
    mean_lift_N: 0.03355710113954169
    mean_lift_gf: 3.421872009253077
    mean_drag_N: 0.020582526542297766
    lift_to_drag: 1.6303684132548426
    lift_coefficient: 1.3226114568388176
    aero_power_W: 0.1161348818479068
    damping_power_W: 0.0019510037259783475
    input_power_W: 0.11806598645329443
    rotation_amplitude_deg: 68.13807474407693
    alpha_midstroke_deg: 24.754932267333164
    flip_phase_deg: -18.78526826147337
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.0013969053731758552, 0.14137578357112232]
    - [0.0013969053731758552, -0.14137578357112232]
    - [7.580844609877339e-05, 0.0]
    - [1.2271864551392325e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00016854236506622962}
  stable: true
  collocation_multipliers:
  - [0.0013969053731758552, 0.14137578357112232]
  - [0.0013969053731758552, -0.14137578357112232]
  - [7.580844609877339e-05, 0.0]
  - [1.2271864551392325e-05, 0.0]
  arclength: 11.904882574496778
  newton_iterations: 5
- parameter: 10.114739018847427
  frequency_hz: 10.1147390188
  initial_state: [0.7937127207812368, -1.1280393600097849, 54.63200100259737, -8.21248284104003]
  metrics:
    stroke_amplitude_deg: 68.8280604186447
    mean_lift_N: 0.03376070448205201
    mean_lift_gf: 3.4426337721905047
    mean_drag_N: 0.020684612413165618
    lift_to_drag: 1.6321651964125539
    lift_coefficient: 1.3215501427836698
    aero_power_W: 0.1172194389072612
    damping_power_W: 0.0019630473738423966
    input_power_W: 0.11916295619809508
    rotation_amplitude_deg: 68.15245681439652
    alpha_midstroke_deg: 24.726454151872836
    flip_phase_deg: -18.850900463513412
    flip_duration: 0.153
    floquet_multipliers:
    - [-0.020764657463950148, 0.12943049669708906]
    - [-0.020764657463950148, -0.12943049669708906]
    - [0.0010859722848964252, 0.0]
    - [9.652626646671094e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00016389391159492072}
  stable: true
  collocation_multipliers:
  - [-0.020764657463950148, 0.12943049669708906]
  - [-0.020764657463950148, -0.12943049669708906]
  - [0.0010859722848964252, 0.0]
  - [9.652626646671094e-07, 0.0]
  arclength: 12.00384534459008
  newton_iterations: 4
- parameter: 10.139096657011416
  frequency_hz: 10.139096657
  initial_state: [0.7897247673289449, -1.1282055888735452, 55.13407041998934, -8.43995076103323]
  metrics:
    stroke_amplitude_deg: 68.99107187382772
    mean_lift_N: 0.0340364979866077
    mean_lift_gf: 3.470756882993448
    mean_drag_N: 0.020811011281598894
    lift_to_drag: 1.6355042782905405
    lift_coefficient: 1.3196936563513095
    aero_power_W: 0.11865075139164281
    damping_power_W: 0.0019789034602381126
    input_power_W: 0.12063611664413082
    rotation_amplitude_deg: 68.1721937039273
    alpha_midstroke_deg: 24.733149472519333
    flip_phase_deg: -18.953246973341283
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.33740920914679795, 0.0]
    - [0.19357908379831393, 0.0]
    - [0.10108302379930524, 0.0]
    - [2.6179079565480836e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.3564325756231794e-05}
  stable: true
  collocation_multipliers:
  - [0.33740920914679795, 0.0]
  - [0.19357908379831393, 0.0]
  - [0.10108302379930524, 0.0]
  - [2.6179079565480836e-09, 0.0]
  arclength: 12.13249694571137
  newton_iterations: 5
- parameter: 10.14075245146578
  frequency_hz: 10.1407524515
  initial_state: [0.7888905558937239, -1.1278249848668214, 55.172454854806375, -8.036754840328472]
  metrics:
    stroke_amplitude_deg: 68.98890980005356
    mean_lift_N: 0.0340554565778416
    mean_lift_gf: 3.4726901212790913
    mean_drag_N: 0.020834294393537303
    lift_to_drag: 1.6345865108062136
    lift_coefficient: 1.32008030589157
    aero_power_W: 0.11880666732817009
    damping_power_W: 0.0019808356590643034
    input_power_W: 0.12076240090595466
    rotation_amplitude_deg: 68.17718363414032
    alpha_midstroke_deg: 24.728085817695913
    flip_phase_deg: -18.94348374430712
    flip_duration: 0.15225
    floquet_multipliers:
    - [0.1385362868294185, 0.0943262971735034]
    - [0.1385362868294185, -0.0943262971735034]
    - [0.028612264479685724, 0.0]
    - [2.233679229087402e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00020786338373050893}
  stable: true
  collocation_multipliers:
  - [0.1385362868294185, 0.0943262971735034]
  - [0.1385362868294185, -0.0943262971735034]
  - [0.028612264479685724, 0.0]
  - [2.233679229087402e-08, 0.0]
  arclength: 12.15340283089358
  newton_iterations: 3
- parameter: 10.146712462332307
  frequency_hz: 10.1467124623
  initial_state: [0.7883512447243045, -1.1281860688125291, 55.29341727075276, -8.436388766261588]
  metrics:
    stroke_amplitude_deg: 69.04039406711372
    mean_lift_N: 0.034123158389837746
    mean_lift_gf: 3.4795937848131366
    mean_drag_N: 0.020852884669114786
    lift_to_drag: 1.6363759226260703
    lift_coefficient: 1.3191815328965875
    aero_power_W: 0.11911501313417816
    damping_power_W: 0.0019841749177767314
    input_power_W: 0.12110736926496363
    rotation_amplitude_deg: 68.17623445397847
    alpha_midstroke_deg: 24.740352100795853
    flip_phase_deg: -18.983242198928235
    flip_duration: 0.15175000000000002
    floquet_multipliers:
    - [0.22664708645781328, 0.0]
    - [0.13800372324944638, 0.0]
    - [0.09853241591318837, 0.0]
    - [5.782926800078225e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.755338720004665e-05}
  stable: true
  collocation_multipliers:
  - [0.22664708645781328, 0.0]
  - [0.13800372324944638, 0.0]
  - [0.09853241591318837, 0.0]
  - [5.782926800078225e-09, 0.0]
  arclength: 12.180580481630452
  newton_iterations: 4
- parameter: 10.154501996127252
  frequency_hz: 10.1545019961
  initial_state: [0.7872869561742182, -1.1283404502079757, 55.447963614930416, -8.613927710133716]
  metrics:
    stroke_amplitude_deg: 69.09609891250261
    mean_lift_N: 0.03421090378286362
    mean_lift_gf: 3.488541324801397
    mean_drag_N: 0.020886743968965005
    lift_to_drag: 1.637924218044545
    lift_coefficient: 1.3184170279255707
    aero_power_W: 0.11954388012050647
    damping_power_W: 0.0019887790142428855
    input_power_W: 0.12156375417975644
    rotation_amplitude_deg: 68.18273185724141
    alpha_midstroke_deg: 24.713971766091685
    flip_phase_deg: -19.020901078643618
    flip_duration: 0.15150000000000002
    floquet_multipliers:
    - [0.030033566964265623, 0.13951518909814836]
    - [0.030033566964265623, -0.13951518909814836]
    - [0.0014416925906564186, 0.0]
    - [6.042395346532798e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0002557920756634836}
  stable: true
  collocation_multipliers:
  - [0.030033566964265623, 0.13951518909814836]
  - [0.030033566964265623, -0.13951518909814836]
  - [0.0014416925906564186, 0.0]
  - [6.042395346532798e-07, 0.0]
  arclength: 12.215911427588386
  newton_iterations: 6
- parameter: 10.158864854230572
  frequency_hz: 10.1588648542
  initial_state: [0.7855383259845938, -1.1277462676429335, 55.55055581380758, -7.964826299634139]
  metrics:
    stroke_amplitude_deg: 69.10381996075645
    mean_lift_N: 0.03426092300202477
    mean_lift_gf: 3.493641865675309
    mean_drag_N: 0.02093625752966821
    lift_to_drag: 1.6364397005278777
    lift_coefficient: 1.318916051912938
    aero_power_W: 0.11991584238781038
    damping_power_W: 0.0019934521040238153
    input_power_W: 0.12188454380904144
    rotation_amplitude_deg: 68.19316986886298
    alpha_midstroke_deg: 24.70720895964372
    flip_phase_deg: -19.013274432770984
    flip_duration: 0.15175000000000002
    floquet_multipliers:
    - [0.07712726426905903, 0.12958090070517028]
    - [0.07712726426905903, -0.12958090070517028]
    - [0.013061607381858057, 0.0]
    - [5.366179856431564e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00020306662370189827}
  stable: true
  collocation_multipliers:
  - [0.07712726426905903, 0.12958090070517028]
  - [0.07712726426905903, -0.12958090070517028]
  - [0.013061607381858057, 0.0]
  - [5.366179856431564e-08, 0.0]
  arclength: 12.25124237354632
  newton_iterations: 5
- parameter: 10.16645864099823
  frequency_hz: 10.166458641
  initial_state: [0.7841806239316492, -1.1276858360382607, 55.70312167521924, -7.8996971060249725]
  metrics:
    stroke_amplitude_deg: 69.15041531184983
    mean_lift_N: 0.03434588586008128
    mean_lift_gf: 3.5023056660614253
    mean_drag_N: 0.02097627474319777
    lift_to_drag: 1.6373682305633908
    lift_coefficient: 1.318433749044955
    aero_power_W: 0.1203620984516674
    damping_power_W: 0.0019981828717885158
    input_power_W: 0.12234342922441041
    rotation_amplitude_deg: 68.1961949990456
    alpha_midstroke_deg: 24.715516430055526
    flip_phase_deg: -19.040854035284656
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.11681823722396782, 0.10935971157873649]
    - [0.11681823722396782, -0.10935971157873649]
    - [0.029404436880030284, 0.0]
    - [2.3134153507598986e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013774421031302543}
  stable: true
  collocation_multipliers:
  - [0.11681823722396782, 0.10935971157873649]
  - [0.11681823722396782, -0.10935971157873649]
  - [0.029404436880030284, 0.0]
  - [2.3134153507598986e-08, 0.0]
  arclength: 12.297172603291635
  newton_iterations: 3
- parameter: 10.175812620673822
  frequency_hz: 10.1758126207
  initial_state: [0.7824277047951702, -1.1276592765739624, 55.89965113379962, -7.87095328610314]
  metrics:
    stroke_amplitude_deg: 69.21069368483191
    mean_lift_N: 0.03445245463055974
    mean_lift_gf: 3.513172656366826
    mean_drag_N: 0.021028885513604052
    lift_to_drag: 1.6383395405463441
    lift_coefficient: 1.3177958454199363
    aero_power_W: 0.12094108694124472
    damping_power_W: 0.002004929891607654
    input_power_W: 0.12292871954011683
    rotation_amplitude_deg: 68.20689424678507
    alpha_midstroke_deg: 24.755255303189088
    flip_phase_deg: -19.07865289466331
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.1776957110548172, 0.047851462238725974]
    - [0.1776957110548172, -0.047851462238725974]
    - [0.015827849516432315, 0.0]
    - [3.0443156352550287e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014070993987618454}
  stable: true
  collocation_multipliers:
  - [0.1776957110548172, 0.047851462238725974]
  - [0.1776957110548172, -0.047851462238725974]
  - [0.015827849516432315, 0.0]
  - [3.0443156352550287e-08, 0.0]
  arclength: 12.356881901960545
  newton_iterations: 3
- parameter: 10.19045272529715
  frequency_hz: 10.1904527253
  initial_state: [0.7802947328959211, -1.1279042742168812, 56.195696514209594, -8.176550397748045]
  metrics:
    stroke_amplitude_deg: 69.31663941395067
    mean_lift_N: 0.03461825526872311
    mean_lift_gf: 3.5300796162525536
    mean_drag_N: 0.02109355357006486
    lift_to_drag: 1.6411770142823146
    lift_coefficient: 1.3163027588468454
    aero_power_W: 0.12177109412672688
    damping_power_W: 0.0020140669096138045
    input_power_W: 0.12380842583267236
    rotation_amplitude_deg: 68.21289388149225
    alpha_midstroke_deg: 24.696573829886663
    flip_phase_deg: -19.151048332705244
    flip_duration: 0.1505
    floquet_multipliers:
    - [0.16095906703099538, 0.056173543037819774]
    - [0.16095906703099538, -0.056173543037819774]
    - [0.06777515776906447, 0.0]
    - [8.84564655652842e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00018790963680552646}
  stable: true
  collocation_multipliers:
  - [0.16095906703099538, 0.056173543037819774]
  - [0.16095906703099538, -0.056173543037819774]
  - [0.06777515776906447, 0.0]
  - [8.84564655652842e-09, 0.0]
  arclength: 12.434503990230127
  newton_iterations: 5
- parameter: 10.207095308711336
  frequency_hz: 10.2070953087
  initial_state: [0.7770650753535036, -1.1277321181244278, 56.539411281339255, -7.96683122529934]
  metrics:
    stroke_amplitude_deg: 69.4193444532946
    mean_lift_N: 0.03480646269030198
    mean_lift_gf: 3.5492714321712286
    mean_drag_N: 0.02118695954285499
    lift_to_drag: 1.6428248055082533
    lift_coefficient: 1.3152463457110084
    aero_power_W: 0.12279902841421148
    damping_power_W: 0.002025803771420985
    input_power_W: 0.12484797035098058
    rotation_amplitude_deg: 68.22791311406473
    alpha_midstroke_deg: 24.75444599977989
    flip_phase_deg: -19.213328484925146
    flip_duration: 0.14975000000000002
    floquet_multipliers:
    - [0.12638729903153345, 0.09617246621955917]
    - [0.12638729903153345, -0.09617246621955917]
    - [0.06113683312487898, 0.0]
    - [1.1034718673510372e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001853307289103133}
  stable: true
  collocation_multipliers:
  - [0.12638729903153345, 0.09617246621955917]
  - [0.12638729903153345, -0.09617246621955917]
  - [0.06113683312487898, 0.0]
  - [1.1034718673510372e-08, 0.0]
  arclength: 12.535412704980583
  newton_iterations: 6
- parameter: 10.22258703737378
  frequency_hz: 10.2225870374
  initial_state: [0.773887177249567, -1.127524472062686, 56.86180185954193, -7.68117850177464]
  metrics:
    stroke_amplitude_deg: 69.51239259840304
    mean_lift_N: 0.03498199496682303
    mean_lift_gf: 3.5671707429981723
    mean_drag_N: 0.021276881423127204
    lift_to_drag: 1.6441316878703314
    lift_coefficient: 1.3143500201590859
    aero_power_W: 0.12377656002105697
    damping_power_W: 0.002037203895136853
    input_power_W: 0.12582762785758078
    rotation_amplitude_deg: 68.24343976696801
    alpha_midstroke_deg: 24.72407783924303
    flip_phase_deg: -19.26959070539686
    flip_duration: 0.14950000000000002
    floquet_multipliers:
    - [0.02246797848212922, 0.15172598967285297]
    - [0.02246797848212922, -0.15172598967285297]
    - [0.00013604415985698536, 0.0]
    - [5.274401093409677e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011018201346568432}
  stable: true
  collocation_multipliers:
  - [0.02246797848212922, 0.15172598967285297]
  - [0.02246797848212922, -0.15172598967285297]
  - [0.00013604415985698536, 0.0]
  - [5.274401093409677e-06, 0.0]
  arclength: 12.63632141973104
  newton_iterations: 5
- parameter: 10.245469475961889
  frequency_hz: 10.245469476
  initial_state: [0.769095175455134, -1.1270925646052106, 57.32754827969465, -7.026715069069184]
  metrics:
    stroke_amplitude_deg: 69.64200429915086
    mean_lift_N: 0.03523831028262244
    mean_lift_gf: 3.5933076313136945
    mean_drag_N: 0.021409725678924886
    lift_to_drag: 1.6459019985160301
    lift_coefficient: 1.3131713399472529
    aero_power_W: 0.12520177219958373
    damping_power_W: 0.0020530994349463065
    input_power_W: 0.12726034090176874
    rotation_amplitude_deg: 68.25899189203555
    alpha_midstroke_deg: 24.714873444816433
    flip_phase_deg: -19.343646820053134
    flip_duration: 0.14875
    floquet_multipliers:
    - [0.12337016552256662, 0.10663233622960501]
    - [0.12337016552256662, -0.10663233622960501]
    - [0.021840207864042477, 0.0]
    - [2.844763585918652e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.2976996603603404e-05}
  stable: true
  collocation_multipliers:
  - [0.12337016552256662, 0.10663233622960501]
  - [0.12337016552256662, -0.10663233622960501]
  - [0.021840207864042477, 0.0]
  - [2.844763585918652e-08, 0.0]
  arclength: 12.767502748906633
  newton_iterations: 5
- parameter: 10.2728511034931
  frequency_hz: 10.2728511035
  initial_state: [0.7636527701841892, -1.1268734287276123, 57.887826054276495, -6.570809881433876]
  metrics:
    stroke_amplitude_deg: 69.8101032560966
    mean_lift_N: 0.03554701599345908
    mean_lift_gf: 3.624786853151594
    mean_drag_N: 0.021558582568637217
    lift_to_drag: 1.6488568244357502
    lift_coefficient: 1.3112852412412537
    aero_power_W: 0.12689781854952714
    damping_power_W: 0.002072641445630841
    input_power_W: 0.12898179523102676
    rotation_amplitude_deg: 68.28485615555878
    alpha_midstroke_deg: 24.737816083345663
    flip_phase_deg: -19.448814909352265
    flip_duration: 0.14775000000000002
    floquet_multipliers:
    - [0.14935619943685885, 0.07247249926683899]
    - [0.14935619943685885, -0.07247249926683899]
    - [0.05028311137350071, 0.0]
    - [1.1387939541049891e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.788244766230623e-05}
  stable: true
  collocation_multipliers:
  - [0.14935619943685885, 0.07247249926683899]
  - [0.14935619943685885, -0.07247249926683899]
  - [0.05028311137350071, 0.0]
  - [1.1387939541049891e-08, 0.0]
  arclength: 12.938038476834905
  newton_iterations: 4
- parameter: 10.308030705855883
  frequency_hz: 10.3080307059
  initial_state: [0.7558389457870042, -1.1263208769487931, 58.60347009823546, -5.2686398125300045]
  metrics:
    stroke_amplitude_deg: 70.00304225438927
    mean_lift_N: 0.03593980487125428
    mean_lift_gf: 3.6648401718481116
    mean_drag_N: 0.021763315568107414
    lift_to_drag: 1.6513938218090953
    lift_coefficient: 1.3094926047053073
    aero_power_W: 0.12912491480941526
    damping_power_W: 0.002097965404775957
    input_power_W: 0.13121309828834454
    rotation_amplitude_deg: 68.3133890481553
    alpha_midstroke_deg: 24.67537123276515
    flip_phase_deg: -19.561727837972754
    flip_duration: 0.14700000000000002
    floquet_multipliers:
    - [0.16631082245474196, 0.010564370376332503]
    - [0.16631082245474196, -0.010564370376332503]
    - [0.11643758157677707, 0.0]
    - [4.749097890335065e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.454991898127639e-05}
  stable: true
  collocation_multipliers:
  - [0.16631082245474196, 0.010564370376332503]
  - [0.16631082245474196, -0.010564370376332503]
  - [0.11643758157677707, 0.0]
  - [4.749097890335065e-09, 0.0]
  arclength: 13.159734923141658
  newton_iterations: 8
- parameter: 10.331204927579495
  frequency_hz: 10.3312049276
  initial_state: [0.7512558353597175, -1.1262882710547126, 59.07773140160731, -4.972793859019346]
  metrics:
    stroke_amplitude_deg: 70.15054579928255
    mean_lift_N: 0.036201699155343214
    mean_lift_gf: 3.6915459566052844
    mean_drag_N: 0.021882818061874126
    lift_to_drag: 1.6543435609153334
    lift_coefficient: 1.3076076870019018
    aero_power_W: 0.13055561770657187
    damping_power_W: 0.0021144556367606628
    input_power_W: 0.13268367771009693
    rotation_amplitude_deg: 68.3305337866666
    alpha_midstroke_deg: 24.705614361538576
    flip_phase_deg: -19.65557826688073
    flip_duration: 0.14625
    floquet_multipliers:
    - [0.2015209679122007, 0.0]
    - [0.1540603047761362, 0.0]
    - [0.049832691896210195, 0.0]
    - [9.762647866573618e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010253233102354905}
  stable: true
  collocation_multipliers:
  - [0.2015209679122007, 0.0]
  - [0.1540603047761362, 0.0]
  - [0.049832691896210195, 0.0]
  - [9.762647866573618e-09, 0.0]
  arclength: 13.292752790925709
  newton_iterations: 6
- parameter: 10.351169363062434
  frequency_hz: 10.3511693631
  initial_state: [0.7464698081602583, -1.1259711065971656, 59.47629248139904, -3.862687335440268]
  metrics:
    stroke_amplitude_deg: 70.24793259405318
    mean_lift_N: 0.03642189592108496
    mean_lift_gf: 3.713999777812501
    mean_drag_N: 0.022002772091296904
    lift_to_drag: 1.6553321449660188
    lift_coefficient: 1.306860394203062
    aero_power_W: 0.1318329939615402
    damping_power_W: 0.0021289173765307846
    input_power_W: 0.13394858759022124
    rotation_amplitude_deg: 68.35300760148158
    alpha_midstroke_deg: 24.696005531693626
    flip_phase_deg: -19.708896544834584
    flip_duration: 0.14575000000000002
    floquet_multipliers:
    - [0.14963670949989566, 0.07409353347043166]
    - [0.14963670949989566, -0.07409353347043166]
    - [0.049074761752871565, 0.0]
    - [1.03408031048919e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.946911788644069e-05}
  stable: true
  collocation_multipliers:
  - [0.14963670949989566, 0.07409353347043166]
  - [0.14963670949989566, -0.07409353347043166]
  - [0.049074761752871565, 0.0]
  - [1.03408031048919e-08, 0.0]
  arclength: 13.42577065870976
  newton_iterations: 5
- parameter: 10.379242236922996
  frequency_hz: 10.3792422369
  initial_state: [0.7403412944087361, -1.1258372242919792, 60.039825879677146, -2.8979045705277438]
  metrics:
    stroke_amplitude_deg: 70.40545528400915
    mean_lift_N: 0.03673564841002715
    mean_lift_gf: 3.745993627796153
    mean_drag_N: 0.022156064464015524
    lift_to_drag: 1.658040328854019
    lift_coefficient: 1.305137783926217
    aero_power_W: 0.13358444696004357
    damping_power_W: 0.002148612489560476
    input_power_W: 0.13572518670292352
    rotation_amplitude_deg: 68.3740947709481
    alpha_midstroke_deg: 24.740467024230945
    flip_phase_deg: -19.798218062758927
    flip_duration: 0.14475000000000002
    floquet_multipliers:
    - [0.1132982361301223, 0.11199911288644353]
    - [0.1132982361301223, -0.11199911288644353]
    - [0.009581061991954309, 0.0]
    - [5.940098698729846e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.800505323859688e-05}
  stable: true
  collocation_multipliers:
  - [0.1132982361301223, 0.11199911288644353]
  - [0.1132982361301223, -0.11199911288644353]
  - [0.009581061991954309, 0.0]
  - [5.940098698729846e-08, 0.0]
  arclength: 13.598693886829029
  newton_iterations: 4
- parameter: 10.414698913853139
  frequency_hz: 10.4146989139
  initial_state: [0.7321614863937994, -1.1257284177656275, 60.74585199478874, -1.3133001690518231]
  metrics:
    stroke_amplitude_deg: 70.58833589030493
    mean_lift_N: 0.037130693201106346
    mean_lift_gf: 3.786276985627747
    mean_drag_N: 0.022357395457583563
    lift_to_drag: 1.6607790147806203
    lift_coefficient: 1.3034257693818314
    aero_power_W: 0.13580402668239291
    damping_power_W: 0.0021728856122815872
    input_power_W: 0.13796293032786103
    rotation_amplitude_deg: 68.4020120882313
    alpha_midstroke_deg: 24.73920489753548
    flip_phase_deg: -19.886170119795572
    flip_duration: 0.144
    floquet_multipliers:
    - [0.049584677410436206, 0.10158051550885072]
    - [0.049584677410436206, -0.10158051550885072]
    - [0.00011621897149349355, 0.0]
    - [9.862599753293735e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010134582369515276}
  stable: true
  collocation_multipliers:
  - [0.049584677410436206, 0.10158051550885072]
  - [0.049584677410436206, -0.10158051550885072]
  - [0.00011621897149349355, 0.0]
  - [9.862599753293735e-06, 0.0]
  arclength: 13.823494083384077
  newton_iterations: 5
- parameter: 10.421714209569696
  frequency_hz: 10.4217142096
  initial_state: [0.7306169030175252, -1.1257151448363858, 60.87888525070893, -0.9677838658400613]
  metrics:
    stroke_amplitude_deg: 70.62204619751994
    mean_lift_N: 0.03720826579284635
    mean_lift_gf: 3.794187188575747
    mean_drag_N: 0.022395748385102037
    lift_to_drag: 1.6613986348229293
    lift_coefficient: 1.3031460372978714
    aero_power_W: 0.13622327198120704
    damping_power_W: 0.0021771168551343823
    input_power_W: 0.13838879136831628
    rotation_amplitude_deg: 68.40598930711792
    alpha_midstroke_deg: 24.74466372722462
    flip_phase_deg: -19.89900380479371
    flip_duration: 0.14375
    floquet_multipliers:
    - [0.6335870793982307, 0.0]
    - [0.11448342903662141, 0.0]
    - [-1.2581321580029689e-05, 5.982242404552347e-06]
    - [-1.2581321580029689e-05, -5.982242404552347e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.380352130020383e-05}
  stable: true
  collocation_multipliers:
  - [0.6335870793982307, 0.0]
  - [0.11448342903662141, 0.0]
  - [-1.2581321580029689e-05, 5.982242404552347e-06]
  - [-1.2581321580029689e-05, -5.982242404552347e-06]
  arclength: 13.860024115324272
  newton_iterations: 5
- parameter: 10.431068251439513
  frequency_hz: 10.4310682514
  initial_state: [0.7284960431565927, -1.1257654223785691, 61.0734467881063, -0.8269731965330606]
  metrics:
    stroke_amplitude_deg: 70.67331472081406
    mean_lift_N: 0.037317448258093036
    mean_lift_gf: 3.8053207015742414
    mean_drag_N: 0.02245199849177338
    lift_to_drag: 1.6620991789112445
    lift_coefficient: 1.3027347988787272
    aero_power_W: 0.13681054972928286
    damping_power_W: 0.002183128101480032
    input_power_W: 0.1389835782768461
    rotation_amplitude_deg: 68.41241217023735
    alpha_midstroke_deg: 24.682187265056665
    flip_phase_deg: -19.907183215825636
    flip_duration: 0.14375
    floquet_multipliers:
    - [0.33291127112682467, 0.0]
    - [0.1804197217561531, 0.0]
    - [0.010024800287850506, 0.0]
    - [2.3626649787493136e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.266724631795174e-05}
  stable: true
  collocation_multipliers:
  - [0.33291127112682467, 0.0]
  - [0.1804197217561531, 0.0]
  - [0.010024800287850506, 0.0]
  - [2.3626649787493136e-08, 0.0]
  arclength: 13.907513156846527
  newton_iterations: 6
- parameter: 10.478557292961767
  frequency_hz: 10.478557293
  initial_state: [0.7179275944662177, -1.1260779668782792, 61.99418852318356, -1.6361241996280664]
  metrics:
    stroke_amplitude_deg: 70.75882241471717
    mean_lift_N: 0.037909623727624575
    mean_lift_gf: 3.8657057942951543
    mean_drag_N: 0.02282547052195708
    lift_to_drag: 1.660847415660379
    lift_coefficient: 1.308271459200618
    aero_power_W: 0.1392238426690227
    damping_power_W: 0.002182184334105805
    input_power_W: 0.14139702037908813
    rotation_amplitude_deg: 68.41011951713914
    alpha_midstroke_deg: 24.72368272553594
    flip_phase_deg: -19.425649638074518
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [0.10809639809217725, 0.17500255215867888]
    - [0.10809639809217725, -0.17500255215867888]
    - [0.09490192136012403, 0.0]
    - [3.1626995685880223e-09, 0.0]
    stable: true
    periodicity_residual: 0.001677532152905319
  verification: {status: verified, energy_balance_error: -6.369741042800225e-05}
  stable: true
  collocation_multipliers:
  - [0.3206406905295147, 0.0]
  - [0.12956772277651968, 0.0]
  - [0.01170901115384626, 0.0]
  - [2.6437738302836352e-08, 0.0]
  arclength: 13.955002198368781
  newton_iterations: 5
- parameter: 10.498765382846182
  frequency_hz: 10.4987653828
  initial_state: [0.7134627240519604, -1.1261362390649572, 62.364776324585726, -1.3663577018044832]
  metrics:
    stroke_amplitude_deg: 70.80445608892056
    mean_lift_N: 0.03813561144668115
    mean_lift_gf: 3.8887501284007433
    mean_drag_N: 0.022952182314665222
    lift_to_drag: 1.6615244216805705
    lift_coefficient: 1.3093195185371886
    aero_power_W: 0.14025271030626107
    damping_power_W: 0.002184988306157384
    input_power_W: 0.14245241429980704
    rotation_amplitude_deg: 68.40828724788122
    alpha_midstroke_deg: 24.71378073248935
    flip_phase_deg: -19.344598406786893
    flip_duration: 0.1485
    floquet_multipliers:
    - [0.22365671882547147, 0.13205136319252944]
    - [0.22365671882547147, -0.13205136319252944]
    - [0.040141337208038586, 0.0]
    - [4.726964175909384e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010330247796018645}
  stable: true
  collocation_multipliers:
  - [0.22365671882547147, 0.13205136319252944]
  - [0.22365671882547147, -0.13205136319252944]
  - [0.040141337208038586, 0.0]
  - [4.726964175909384e-09, 0.0]
  arclength: 14.016737952347711
  newton_iterations: 6
- parameter: 10.508890721061785
  frequency_hz: 10.5088907211
  initial_state: [0.7107444844786187, -1.1261267076519226, 62.55691109523697, -0.7143142368180844]
  metrics:
    stroke_amplitude_deg: 70.83155571646395
    mean_lift_N: 0.03824460945965953
    mean_lift_gf: 3.8998648325023866
    mean_drag_N: 0.02301859437383469
    lift_to_drag: 1.6614658931186652
    lift_coefficient: 1.3095301097226562
    aero_power_W: 0.14085833184549823
    damping_power_W: 0.0021898953603869302
    input_power_W: 0.1430462342782569
    rotation_amplitude_deg: 68.4156495276706
    alpha_midstroke_deg: 24.69886010431088
    flip_phase_deg: -19.3362377244999
    flip_duration: 0.14875
    floquet_multipliers:
    - [0.17687783282980662, 0.13340629824210096]
    - [0.17687783282980662, -0.13340629824210096]
    - [0.04344130867340476, 0.0]
    - [5.858738489311224e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.3932052376660053e-05}
  stable: true
  collocation_multipliers:
  - [0.17687783282980662, 0.13340629824210096]
  - [0.17687783282980662, -0.13340629824210096]
  - [0.04344130867340476, 0.0]
  - [5.858738489311224e-09, 0.0]
  arclength: 14.07847370632664
  newton_iterations: 4
- parameter: 10.523533537896586
  frequency_hz: 10.5235335379
  initial_state: [0.7071520641927871, -1.126153088306559, 62.826701720037754, 0.01958910671561989]
  metrics:
    stroke_amplitude_deg: 70.87300047248594
    mean_lift_N: 0.038402212808386994
    mean_lift_gf: 3.9159359014940875
    mean_drag_N: 0.023106683572669623
    lift_to_drag: 1.6619525985896473
    lift_coefficient: 1.309736719219741
    aero_power_W: 0.14168744136585282
    damping_power_W: 0.002195870090905112
    input_power_W: 0.14387493063680618
    rotation_amplitude_deg: 68.42594133957931
    alpha_midstroke_deg: 24.717380642930287
    flip_phase_deg: -19.324595805940213
    flip_duration: 0.14950000000000002
    floquet_multipliers:
    - [0.23477475138426412, 0.06869746801543382]
    - [0.23477475138426412, -0.06869746801543382]
    - [0.026710314637672036, 0.0]
    - [7.779518563910953e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.825073148365559e-05}
  stable: true
  collocation_multipliers:
  - [0.23477475138426412, 0.06869746801543382]
  - [0.23477475138426412, -0.06869746801543382]
  - [0.026710314637672036, 0.0]
  - [7.779518563910953e-09, 0.0]
  arclength: 14.15873018649925
  newton_iterations: 4
- parameter: 10.543468284426291
  frequency_hz: 10.5434682844
  initial_state: [0.7024357825828769, -1.1262337353853045, 63.190295462434804, 0.9266264969876248]
  metrics:
    stroke_amplitude_deg: 70.93303523150658
    mean_lift_N: 0.03861563273724501
    mean_lift_gf: 3.937698677656999
    mean_drag_N: 0.02322056130648061
    lift_to_drag: 1.6629930787447331
    lift_coefficient: 1.3098200891702088
    aero_power_W: 0.14278805480658227
    damping_power_W: 0.0022033983551031635
    input_power_W: 0.1449952587285207
    rotation_amplitude_deg: 68.43279690879268
    alpha_midstroke_deg: 24.69261782619163
    flip_phase_deg: -19.317707240881532
    flip_duration: 0.14975000000000002
    floquet_multipliers:
    - [0.16016261552331773, 0.1041251321153316]
    - [0.16016261552331773, -0.1041251321153316]
    - [0.011737984302905884, 0.0]
    - [2.874580136631588e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6246146726734935e-05}
  stable: true
  collocation_multipliers:
  - [0.16016261552331773, 0.1041251321153316]
  - [0.16016261552331773, -0.1041251321153316]
  - [0.011737984302905884, 0.0]
  - [2.874580136631588e-08, 0.0]
  arclength: 14.263063610723641
  newton_iterations: 5
- parameter: 10.564090007282068
  frequency_hz: 10.5640900073
  initial_state: [0.6967753105084287, -1.1264257590923727, 63.569305254978, 2.7759305394044564]
  metrics:
    stroke_amplitude_deg: 70.99266737101185
    mean_lift_N: 0.03883105676059402
    mean_lift_gf: 3.9596658145843913
    mean_drag_N: 0.023347899528488522
    lift_to_drag: 1.6631498997677858
    lift_coefficient: 1.3097867939572352
    aero_power_W: 0.14403844668374513
    damping_power_W: 0.0022151769118906417
    input_power_W: 0.1462258388145688
    rotation_amplitude_deg: 68.44598974784634
    alpha_midstroke_deg: 24.69826818243995
    flip_phase_deg: -19.33312013775415
    flip_duration: 0.15000000000000002
    floquet_multipliers:
    - [0.027230242571401053, 0.10204003648640105]
    - [0.027230242571401053, -0.10204003648640105]
    - [0.021930751222655732, 0.0]
    - [4.778191509950745e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001900128000100468}
  stable: true
  collocation_multipliers:
  - [0.027230242571401053, 0.10204003648640105]
  - [0.027230242571401053, -0.10204003648640105]
  - [0.021930751222655732, 0.0]
  - [4.778191509950745e-08, 0.0]
  arclength: 14.398697062215351
  newton_iterations: 4
- parameter: 10.596463873058031
  frequency_hz: 10.5964638731
  initial_state: [0.6892630120277677, -1.1267496884395363, 64.15420519628493, 4.190798262095734]
  metrics:
    stroke_amplitude_deg: 71.09784594333975
    mean_lift_N: 0.03917367151941958
    mean_lift_gf: 3.9946027970223854
    mean_drag_N: 0.023518764339832812
    lift_to_drag: 1.6656347652190493
    lift_coefficient: 1.309399101943059
    aero_power_W: 0.14580609053304444
    damping_power_W: 0.0022278931473557846
    input_power_W: 0.14804930051537413
    rotation_amplitude_deg: 68.45761163374827
    alpha_midstroke_deg: 24.630713916183957
    flip_phase_deg: -19.3522378637529
    flip_duration: 0.1505
    floquet_multipliers:
    - [0.02474179470711102, 0.08363374164815796]
    - [0.02474179470711102, -0.08363374164815796]
    - [0.0007674247645374541, 0.0]
    - [2.026911516330763e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010345766525462695}
  stable: true
  collocation_multipliers:
  - [0.02474179470711102, 0.08363374164815796]
  - [0.02474179470711102, -0.08363374164815796]
  - [0.0007674247645374541, 0.0]
  - [2.026911516330763e-06, 0.0]
  arclength: 14.575020549154573
  newton_iterations: 4
- parameter: 10.63529920867666
  frequency_hz: 10.6352992087
  initial_state: [0.6788150822419752, -1.127742490375609, 64.84718590195207, 7.904571549818279]
  metrics:
    stroke_amplitude_deg: 71.21221617807211
    mean_lift_N: 0.03957320519436375
    mean_lift_gf: 4.035343893619508
    mean_drag_N: 0.023739589443060614
    lift_to_drag: 1.6669709174743754
    lift_coefficient: 1.3088966907851316
    aero_power_W: 0.14809918707774
    damping_power_W: 0.0022494058353244952
    input_power_W: 0.1503388374253169
    rotation_amplitude_deg: 68.48265210723419
    alpha_midstroke_deg: 24.643853214882192
    flip_phase_deg: -19.400940421127604
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.27507573395173535, 0.0]
    - [0.14093764735529435, 0.0]
    - [-5.548517630975562e-06, 1.6145504063539788e-05]
    - [-5.548517630975562e-06, -1.6145504063539788e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.489000390499752e-05}
  stable: true
  collocation_multipliers:
  - [0.27507573395173535, 0.0]
  - [0.14093764735529435, 0.0]
  - [-5.548517630975562e-06, 1.6145504063539788e-05]
  - [-5.548517630975562e-06, -1.6145504063539788e-05]
  arclength: 14.804241082175562
  newton_iterations: 5
- parameter: 10.66144827899945
  frequency_hz: 10.661448279
  initial_state: [0.672160359189634, -1.128474099440194, 65.31528279132657, 9.793457769339305]
  metrics:
    stroke_amplitude_deg: 71.29431447417728
    mean_lift_N: 0.03984242988757959
    mean_lift_gf: 4.062797172080129
    mean_drag_N: 0.023877881057703658
    lift_to_drag: 1.6685915216386142
    lift_coefficient: 1.3083266400429228
    aero_power_W: 0.14958945258317496
    damping_power_W: 0.002262513873696078
    input_power_W: 0.15185457686676496
    rotation_amplitude_deg: 68.5000909742726
    alpha_midstroke_deg: 24.666877205106438
    flip_phase_deg: -19.440340589538692
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.11866614714219659, 0.09506039477524753]
    - [0.11866614714219659, -0.09506039477524753]
    - [0.0018812426790974501, 0.0]
    - [2.5787783152582625e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.719019569758769e-05}
  stable: true
  collocation_multipliers:
  - [0.11866614714219659, 0.09506039477524753]
  - [0.11866614714219659, -0.09506039477524753]
  - [0.0018812426790974501, 0.0]
  - [2.5787783152582625e-07, 0.0]
  arclength: 14.953234428639204
  newton_iterations: 6
- parameter: 10.684916882328057
  frequency_hz: 10.6849168823
  initial_state: [0.6660231505195477, -1.1293788556121611, 65.72884108925751, 11.880699276380216]
  metrics:
    stroke_amplitude_deg: 71.36560618520845
    mean_lift_N: 0.040081518272964536
    mean_lift_gf: 4.087177402371303
    mean_drag_N: 0.02400068933311488
    lift_to_drag: 1.6700152948383102
    lift_coefficient: 1.3077855089070956
    aero_power_W: 0.15093336330611454
    damping_power_W: 0.0022747131691684846
    input_power_W: 0.15322082901625506
    rotation_amplitude_deg: 68.51021281407984
    alpha_midstroke_deg: 24.664237408042613
    flip_phase_deg: -19.47907845336039
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.035544604615613755, 0.0962271497870241]
    - [0.035544604615613755, -0.0962271497870241]
    - [1.694510830291101e-05, 2.824588241104918e-05]
    - [1.694510830291101e-05, -2.824588241104918e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.322981316515881e-05}
  stable: true
  collocation_multipliers:
  - [0.035544604615613755, 0.0962271497870241]
  - [0.035544604615613755, -0.0962271497870241]
  - [1.694510830291101e-05, 2.824588241104918e-05]
  - [1.694510830291101e-05, -2.824588241104918e-05]
  arclength: 15.102227775102847
  newton_iterations: 4
- parameter: 10.716412648647161
  frequency_hz: 10.7164126486
  initial_state: [0.6573923168559295, -1.1311315686112615, 66.27600075777886, 15.34260907413012]
  metrics:
    stroke_amplitude_deg: 71.4536334073068
    mean_lift_N: 0.0403976289779087
    mean_lift_gf: 4.119411723464047
    mean_drag_N: 0.02417086652284859
    lift_to_drag: 1.6713355700227397
    lift_coefficient: 1.307136541685335
    aero_power_W: 0.15276809560587876
    damping_power_W: 0.0022923735726880024
    input_power_W: 0.15506325496389967
    rotation_amplitude_deg: 68.53195251316274
    alpha_midstroke_deg: 24.644334823537466
    flip_phase_deg: -19.53064381126274
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [-0.014220826131100976, 0.079030058913037]
    - [-0.014220826131100976, -0.079030058913037]
    - [0.0048970280333198585, 0.0]
    - [3.5989968265252035e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7965476950394935e-05}
  stable: true
  collocation_multipliers:
  - [-0.014220826131100976, 0.079030058913037]
  - [-0.014220826131100976, -0.079030058913037]
  - [0.0048970280333198585, 0.0]
  - [3.5989968265252035e-07, 0.0]
  arclength: 15.295919125505582
  newton_iterations: 5
- parameter: 10.740976755807463
  frequency_hz: 10.7409767558
  initial_state: [0.6506267226441995, -1.1327566747558948, 66.70132449531813, 18.045458700750896]
  metrics:
    stroke_amplitude_deg: 71.52123905002829
    mean_lift_N: 0.04064222517477421
    mean_lift_gf: 4.144353594221697
    mean_drag_N: 0.0243006860898132
    lift_to_drag: 1.6724723336849059
    lift_coefficient: 1.3065692594375438
    aero_power_W: 0.15419262402725928
    damping_power_W: 0.0023062230130972703
    input_power_W: 0.15649590708121403
    rotation_amplitude_deg: 68.5474665884347
    alpha_midstroke_deg: 24.693935818793364
    flip_phase_deg: -19.574339645329086
    flip_duration: 0.15150000000000002
    floquet_multipliers:
    - [0.005438998823757769, 0.09245195031737093]
    - [0.005438998823757769, -0.09245195031737093]
    - [0.0012232410795200597, 0.0]
    - [1.0389200086612048e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.8786172733565037e-05}
  stable: true
  collocation_multipliers:
  - [0.005438998823757769, 0.09245195031737093]
  - [0.005438998823757769, -0.09245195031737093]
  - [0.0012232410795200597, 0.0]
  - [1.0389200086612048e-06, 0.0]
  arclength: 15.42181850326736
  newton_iterations: 5
- parameter: 10.770343426527864
  frequency_hz: 10.7703434265
  initial_state: [0.6424106408959841, -1.135278784419539, 67.20725133132206, 21.297139674809436]
  metrics:
    stroke_amplitude_deg: 71.59607912047315
    mean_lift_N: 0.040931184210369086
    mean_lift_gf: 4.173819215569954
    mean_drag_N: 0.02445444841922155
    lift_to_drag: 1.673772538586337
    lift_coefficient: 1.305958267668787
    aero_power_W: 0.15587922567810047
    damping_power_W: 0.002322508483114179
    input_power_W: 0.15819602043415665
    rotation_amplitude_deg: 68.56578493875624
    alpha_midstroke_deg: 24.645669251900216
    flip_phase_deg: -19.622902740314917
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.14800635499643117, 0.048705545680060566]
    - [0.14800635499643117, -0.048705545680060566]
    - [0.009804605585602698, 0.0]
    - [4.686355270676945e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.611802017727758e-05}
  stable: true
  collocation_multipliers:
  - [0.14800635499643117, 0.048705545680060566]
  - [0.14800635499643117, -0.048705545680060566]
  - [0.009804605585602698, 0.0]
  - [4.686355270676945e-08, 0.0]
  arclength: 15.585487694357672
  newton_iterations: 5
- parameter: 10.803059266963267
  frequency_hz: 10.803059267
  initial_state: [0.6333222634260457, -1.1380433177811105, 67.83309760537152, 21.559344151931736]
  metrics:
    stroke_amplitude_deg: 71.6818006234054
    mean_lift_N: 0.04125122485435534
    mean_lift_gf: 4.206454278918422
    mean_drag_N: 0.024620440483741506
    lift_to_drag: 1.675486873664841
    lift_coefficient: 1.305082871739006
    aero_power_W: 0.15774612378959035
    damping_power_W: 0.00234064158201834
    input_power_W: 0.16008538555832597
    rotation_amplitude_deg: 68.58598253177226
    alpha_midstroke_deg: 24.638850250879674
    flip_phase_deg: -19.68510593563416
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.15388230029450262, 0.03237304358360919]
    - [0.15388230029450262, -0.03237304358360919]
    - [0.010475951758721638, 0.0]
    - [4.2883533146209886e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.619233279261668e-06}
  stable: true
  collocation_multipliers:
  - [0.15388230029450262, 0.03237304358360919]
  - [0.15388230029450262, -0.03237304358360919]
  - [0.010475951758721638, 0.0]
  - [4.2883533146209886e-08, 0.0]
  arclength: 15.798257642775077
  newton_iterations: 5
- parameter: 10.846747374303305
  frequency_hz: 10.8467473743
  initial_state: [0.6209512479957193, -1.1413668404452475, 68.78983720918167, 15.034120172102162]
  metrics:
    stroke_amplitude_deg: 71.78939858649551
    mean_lift_N: 0.04167265765928217
    mean_lift_gf: 4.249428465304887
    mean_drag_N: 0.02483901370390522
    lift_to_drag: 1.6777098380814672
    lift_coefficient: 1.3038994094919494
    aero_power_W: 0.1602217760011747
    damping_power_W: 0.0023648191309223895
    input_power_W: 0.16259494975519287
    rotation_amplitude_deg: 68.61095905476144
    alpha_midstroke_deg: 24.63995188332268
    flip_phase_deg: -19.768705932491468
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.04721072723725048, 0.11010163096881145]
    - [0.04721072723725048, -0.11010163096881145]
    - [0.001547280717519806, 0.0]
    - [4.929685920075358e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.138304177558492e-05}
  stable: true
  collocation_multipliers:
  - [0.04721072723725048, 0.11010163096881145]
  - [0.04721072723725048, -0.11010163096881145]
  - [0.001547280717519806, 0.0]
  - [4.929685920075358e-07, 0.0]
  arclength: 16.074858575717705
  newton_iterations: 5
- parameter: 10.874510125996236
  frequency_hz: 10.874510126
  initial_state: [0.6126470862021944, -1.1427606264168808, 69.47402197151939, 6.331112403604858]
  metrics:
    stroke_amplitude_deg: 71.84678692583573
    mean_lift_N: 0.041934682365946586
    mean_lift_gf: 4.276147549463536
    mean_drag_N: 0.024981431012386823
    lift_to_drag: 1.678634116082207
    lift_coefficient: 1.3033222919716323
    aero_power_W: 0.16180858334785997
    damping_power_W: 0.0023809971761917974
    input_power_W: 0.1641836082611936
    rotation_amplitude_deg: 68.62944368072836
    alpha_midstroke_deg: 24.691196848548515
    flip_phase_deg: -19.816938926984612
    flip_duration: 0.151
    floquet_multipliers:
    - [0.146745666587839, 0.04243129678008837]
    - [0.146745666587839, -0.04243129678008837]
    - [0.018109661365343647, 0.0]
    - [2.5543482558780585e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.637551227807138e-05}
  stable: true
  collocation_multipliers:
  - [0.146745666587839, 0.04243129678008837]
  - [0.146745666587839, -0.04243129678008837]
  - [0.018109661365343647, 0.0]
  - [2.5543482558780585e-08, 0.0]
  arclength: 16.254649182130414
  newton_iterations: 5
- parameter: 10.909951891995401
  frequency_hz: 10.909951892
  initial_state: [0.6023960205001704, -1.1429067735257652, 70.32948515411208, -5.226045411148122]
  metrics:
    stroke_amplitude_deg: 71.92568175012477
    mean_lift_N: 0.04226828617315941
    mean_lift_gf: 4.310165670556144
    mean_drag_N: 0.025152102223850732
    lift_to_drag: 1.680507092289013
    lift_coefficient: 1.3023075701205968
    aero_power_W: 0.16377815053580771
    damping_power_W: 0.0024003114951726733
    input_power_W: 0.16618810360266903
    rotation_amplitude_deg: 68.64695547469238
    alpha_midstroke_deg: 24.642776117777892
    flip_phase_deg: -19.885918602515833
    flip_duration: 0.151
    floquet_multipliers:
    - [0.13506631099296146, 0.0586492546244087]
    - [0.13506631099296146, -0.0586492546244087]
    - [0.03388043979584432, 0.0]
    - [1.4675294628499339e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.801601606630501e-05}
  stable: true
  collocation_multipliers:
  - [0.13506631099296146, 0.0586492546244087]
  - [0.13506631099296146, -0.0586492546244087]
  - [0.03388043979584432, 0.0]
  - [1.4675294628499339e-08, 0.0]
  arclength: 16.488376970466934
  newton_iterations: 5
- parameter: 10.956128643527919
  frequency_hz: 10.9561286435
  initial_state: [0.5883311944120319, -1.140335236436058, 71.4014548954544, -19.705553240723503]
  metrics:
    stroke_amplitude_deg: 72.00972745299589
    mean_lift_N: 0.042692292359776354
    mean_lift_gf: 4.353402268845769
    mean_drag_N: 0.025378970446031865
    lift_to_drag: 1.682191657481185
    lift_coefficient: 1.3012641519046246
    aero_power_W: 0.16635020935972522
    damping_power_W: 0.0024263673544068125
    input_power_W: 0.16877840329465083
    rotation_amplitude_deg: 68.67383238021131
    alpha_midstroke_deg: 24.649842169484575
    flip_phase_deg: -19.966063772219208
    flip_duration: 0.151
    floquet_multipliers:
    - [0.07440209994909323, 0.10175883966930463]
    - [0.07440209994909323, -0.10175883966930463]
    - [0.0046389560365007075, 0.0]
    - [1.4729949760467724e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0822359277821732e-05}
  stable: true
  collocation_multipliers:
  - [0.07440209994909323, 0.10175883966930463]
  - [0.07440209994909323, -0.10175883966930463]
  - [0.0046389560365007075, 0.0]
  - [1.4729949760467724e-07, 0.0]
  arclength: 16.792223095304408
  newton_iterations: 5
- parameter: 10.98493576484387
  frequency_hz: 10.9849357648
  initial_state: [0.5792929295605654, -1.1373831657374027, 71.96815383913184, -24.323071320861683]
  metrics:
    stroke_amplitude_deg: 72.05364369619464
    mean_lift_N: 0.04295107050443929
    mean_lift_gf: 4.379790295813483
    mean_drag_N: 0.02552087891230508
    lift_to_drag: 1.6829777160899468
    lift_coefficient: 1.3007074420085107
    aero_power_W: 0.1679471816618191
    damping_power_W: 0.0024428671570281713
    input_power_W: 0.17037617160142401
    rotation_amplitude_deg: 68.6936027885216
    alpha_midstroke_deg: 24.63466688851726
    flip_phase_deg: -20.012098342878225
    flip_duration: 0.151
    floquet_multipliers:
    - [0.06718807803596533, 0.10444373170887077]
    - [0.06718807803596533, -0.10444373170887077]
    - [0.00278917991724882, 0.0]
    - [2.5224874506671475e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.145045925624717e-05}
  stable: true
  collocation_multipliers:
  - [0.06718807803596533, 0.10444373170887077]
  - [0.06718807803596533, -0.10444373170887077]
  - [0.00278917991724882, 0.0]
  - [2.5224874506671475e-07, 0.0]
  arclength: 16.989723076448765
  newton_iterations: 5
- parameter: 11.024548187489271
  frequency_hz: 11.0245481875
  initial_state: [0.5672494883139165, -1.1334577217620563, 72.59183838711586, -23.130033516717635]
  metrics:
    stroke_amplitude_deg: 72.1206124420321
    mean_lift_N: 0.04330661118926145
    mean_lift_gf: 4.416045355882126
    mean_drag_N: 0.02570342861014055
    lift_to_drag: 1.6848573723808997
    lift_coefficient: 1.2996498461924562
    aero_power_W: 0.17008753171820862
    damping_power_W: 0.0024644405573892338
    input_power_W: 0.1725520838581322
    rotation_amplitude_deg: 68.7132463729582
    alpha_midstroke_deg: 24.684151776431634
    flip_phase_deg: -20.08568227903245
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.05894064912067269, 0.11539320179457356]
    - [0.05894064912067269, -0.11539320179457356]
    - [0.001715706375353963, 0.0]
    - [3.6991337119873395e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.466600220223603e-07}
  stable: true
  collocation_multipliers:
  - [0.05894064912067269, 0.11539320179457356]
  - [0.05894064912067269, -0.11539320179457356]
  - [0.001715706375353963, 0.0]
  - [3.6991337119873395e-07, 0.0]
  arclength: 17.24647305193643
  newton_iterations: 5
- parameter: 11.050109025266078
  frequency_hz: 11.0501090253
  initial_state: [0.5592917260979987, -1.1310961561129453, 72.95460850059611, -20.456804748462]
  metrics:
    stroke_amplitude_deg: 72.1579233167525
    mean_lift_N: 0.04353123026642643
    mean_lift_gf: 4.438950127355053
    mean_drag_N: 0.02582101715713784
    lift_to_drag: 1.6858836350834019
    lift_coefficient: 1.2990095225045695
    aero_power_W: 0.1714602227207589
    damping_power_W: 0.002478396923021092
    input_power_W: 0.1739445100732392
    rotation_amplitude_deg: 68.72814794647697
    alpha_midstroke_deg: 24.683954209552628
    flip_phase_deg: -20.13128878456915
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.2390378077632334, 0.0]
    - [0.10369614839647737, 0.0]
    - [0.055472144656443664, 0.0]
    - [7.886076230526798e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.386384230651659e-05}
  stable: true
  collocation_multipliers:
  - [0.2390378077632334, 0.0]
  - [0.10369614839647737, 0.0]
  - [0.055472144656443664, 0.0]
  - [7.886076230526798e-09, 0.0]
  arclength: 17.413360536003413
  newton_iterations: 5
- parameter: 11.081683523968552
  frequency_hz: 11.081683524
  initial_state: [0.5492070129200733, -1.128448640618727, 73.38727461020807, -16.53986166555953]
  metrics:
    stroke_amplitude_deg: 72.19450568828701
    mean_lift_N: 0.04380306254911551
    mean_lift_gf: 4.466669305941938
    mean_drag_N: 0.025969359655190937
    lift_to_drag: 1.6867209330808373
    lift_coefficient: 1.298366394823708
    aero_power_W: 0.17315348709928063
    damping_power_W: 0.0024960673940870597
    input_power_W: 0.17564430262816436
    rotation_amplitude_deg: 68.74844460306414
    alpha_midstroke_deg: 24.62439926776896
    flip_phase_deg: -20.181340929741168
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.22890197127038894, 0.0]
    - [0.1048765837339238, 0.0]
    - [0.06829486073928077, 0.0]
    - [6.339470253322497e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.990057249084729e-05}
  stable: true
  collocation_multipliers:
  - [0.22890197127038894, 0.0]
  - [0.1048765837339238, 0.0]
  - [0.06829486073928077, 0.0]
  - [6.339470253322497e-09, 0.0]
  arclength: 17.63031426529049
  newton_iterations: 4
- parameter: 11.1251336590342
  frequency_hz: 11.125133659
  initial_state: [0.5355305052167614, -1.1258473007540029, 73.97074384399652, -10.785920364113743]
  metrics:
    stroke_amplitude_deg: 72.24297153547526
    mean_lift_N: 0.04417327913755293
    mean_lift_gf: 4.50442089169624
    mean_drag_N: 0.026162688081184347
    lift_to_drag: 1.6884075138028887
    lift_coefficient: 1.2973899621635843
    aero_power_W: 0.17541746306803624
    damping_power_W: 0.0025190321631334603
    input_power_W: 0.17794581248490074
    rotation_amplitude_deg: 68.7672422963944
    alpha_midstroke_deg: 24.67370027468945
    flip_phase_deg: -20.25149726692065
    flip_duration: 0.1505
    floquet_multipliers:
    - [0.13879971649218648, 0.044384058983613486]
    - [0.13879971649218648, -0.044384058983613486]
    - [0.04609704338502062, 0.0]
    - [1.1032936092747922e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.236006175661306e-05}
  stable: true
  collocation_multipliers:
  - [0.13879971649218648, 0.044384058983613486]
  - [0.13879971649218648, -0.044384058983613486]
  - [0.04609704338502062, 0.0]
  - [1.1032936092747922e-08, 0.0]
  arclength: 17.91235411336369
  newton_iterations: 6
- parameter: 11.166415423236806
  frequency_hz: 11.1664154232
  initial_state: [0.5220952989724037, -1.1244123858005983, 74.5096192793202, -4.471641782569716]
  metrics:
    stroke_amplitude_deg: 72.27490540016727
    mean_lift_N: 0.044514293781264716
    mean_lift_gf: 4.53919470780182
    mean_drag_N: 0.026348711616392444
    lift_to_drag: 1.6894296172557763
    lift_coefficient: 1.296610198949665
    aero_power_W: 0.17755904785719828
    damping_power_W: 0.0025415246861049227
    input_power_W: 0.18010181528679578
    rotation_amplitude_deg: 68.79010558757857
    alpha_midstroke_deg: 24.61907002616816
    flip_phase_deg: -20.312868777248994
    flip_duration: 0.1505
    floquet_multipliers:
    - [0.052635181457997046, 0.11059543042999598]
    - [0.052635181457997046, -0.11059543042999598]
    - [-2.6227507283202588e-05, 6.362166406054437e-06]
    - [-2.6227507283202588e-05, -6.362166406054437e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.900227466314532e-06}
  stable: true
  collocation_multipliers:
  - [0.052635181457997046, 0.11059543042999598]
  - [0.052635181457997046, -0.11059543042999598]
  - [-2.6227507283202588e-05, 6.362166406054437e-06]
  - [-2.6227507283202588e-05, -6.362166406054437e-06]
  arclength: 18.19439396143689
  newton_iterations: 6
- parameter: 11.212346667534144
  frequency_hz: 11.2123466675
  initial_state: [0.5073580874561361, -1.124300876416942, 75.10207364905166, 2.8560894912223485]
  metrics:
    stroke_amplitude_deg: 72.31020372507899
    mean_lift_N: 0.044888340411543964
    mean_lift_gf: 4.5773368491323705
    mean_drag_N: 0.026544400403350446
    lift_to_drag: 1.6910662787424702
    lift_coefficient: 1.295549217028135
    aero_power_W: 0.17988123026151465
    damping_power_W: 0.0025656735465163557
    input_power_W: 0.18246387849080753
    rotation_amplitude_deg: 68.81268607573625
    alpha_midstroke_deg: 24.63151696790464
    flip_phase_deg: -20.38760933632159
    flip_duration: 0.1505
    floquet_multipliers:
    - [0.138396498075243, 0.041889614262394195]
    - [0.138396498075243, -0.041889614262394195]
    - [0.0369563036491026, 0.0]
    - [1.4031172913889827e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.303037355627988e-05}
  stable: true
  collocation_multipliers:
  - [0.138396498075243, 0.041889614262394195]
  - [0.138396498075243, -0.041889614262394195]
  - [0.0369563036491026, 0.0]
  - [1.4031172913889827e-08, 0.0]
  arclength: 18.47643380951009
  newton_iterations: 6
- parameter: 11.252924275026803
  frequency_hz: 11.252924275
  initial_state: [0.4937703644973514, -1.1256633327047871, 75.59466220380166, 10.70997287319817]
  metrics:
    stroke_amplitude_deg: 72.31770721203081
    mean_lift_N: 0.045204404381021066
    mean_lift_gf: 4.6095664045337665
    mean_drag_N: 0.026724169574732053
    lift_to_drag: 1.6915176449023226
    lift_coefficient: 1.2950103292529656
    aero_power_W: 0.1819075752422486
    damping_power_W: 0.00258732102885377
    input_power_W: 0.18449095053831244
    rotation_amplitude_deg: 68.83569941099121
    alpha_midstroke_deg: 24.588156585718604
    flip_phase_deg: -20.435366736932252
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.17490179876795636, 0.0]
    - [0.12569163040906048, 0.0]
    - [0.12035035006994654, 0.0]
    - [4.104165507445856e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.1387134590711335e-05}
  stable: true
  collocation_multipliers:
  - [0.17490179876795636, 0.0]
  - [0.12569163040906048, 0.0]
  - [0.12035035006994654, 0.0]
  - [4.104165507445856e-09, 0.0]
  arclength: 18.75847365758329
  newton_iterations: 5
- parameter: 11.31217215011105
  frequency_hz: 11.3121721501
  initial_state: [0.4741359708649513, -1.1302926790555274, 76.30953409641786, 22.609743676047966]
  metrics:
    stroke_amplitude_deg: 72.32803187615649
    mean_lift_N: 0.045657443312010826
    mean_lift_gf: 4.655763518837811
    mean_drag_N: 0.026970728745257102
    lift_to_drag: 1.6928516742447994
    lift_coefficient: 1.2939540467495176
    aero_power_W: 0.1847834284049982
    damping_power_W: 0.002618017600801274
    input_power_W: 0.18740022032173964
    rotation_amplitude_deg: 68.86404137866086
    alpha_midstroke_deg: 24.604998294957976
    flip_phase_deg: -20.515626445218576
    flip_duration: 0.151
    floquet_multipliers:
    - [0.26873562138892754, 0.0]
    - [0.09456208428059226, 0.0]
    - [0.066934210054089, 0.0]
    - [6.531821380677947e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.540462213596775e-06}
  stable: true
  collocation_multipliers:
  - [0.26873562138892754, 0.0]
  - [0.09456208428059226, 0.0]
  - [0.066934210054089, 0.0]
  - [6.531821380677947e-09, 0.0]
  arclength: 19.125125460078454
  newton_iterations: 6
- parameter: 11.370328316361825
  frequency_hz: 11.3703283164
  initial_state: [0.45449075271662537, -1.1384120527884287, 77.04486302510466, 32.459093713261645]
  metrics:
    stroke_amplitude_deg: 72.3133757151063
    mean_lift_N: 0.04608129606837767
    mean_lift_gf: 4.698984471596077
    mean_drag_N: 0.027209332294512115
    lift_to_drag: 1.693584229469382
    lift_coefficient: 1.2931650996060597
    aero_power_W: 0.1875159568642249
    damping_power_W: 0.002647588811429228
    input_power_W: 0.19015263970556462
    rotation_amplitude_deg: 68.88972137765903
    alpha_midstroke_deg: 24.635629980611636
    flip_phase_deg: -20.58137486378146
    flip_duration: 0.151
    floquet_multipliers:
    - [0.2185748146334901, 0.0]
    - [0.10667231735307767, 0.0]
    - [0.02253943357571065, 0.0]
    - [2.1512613492981207e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.735376646042562e-05}
  stable: true
  collocation_multipliers:
  - [0.2185748146334901, 0.0]
  - [0.10667231735307767, 0.0]
  - [0.02253943357571065, 0.0]
  - [2.1512613492981207e-08, 0.0]
  arclength: 19.491777262573617
  newton_iterations: 7
- parameter: 11.402179604952318
  frequency_hz: 11.402179605
  initial_state: [0.4439983422214994, -1.1428198921220818, 77.63117052974701, 27.918315666082627]
  metrics:
    stroke_amplitude_deg: 72.31068075060209
    mean_lift_N: 0.04631273621255783
    mean_lift_gf: 4.722584798331523
    mean_drag_N: 0.02733015740328921
    lift_to_drag: 1.6945652939043832
    lift_coefficient: 1.2925053697034852
    aero_power_W: 0.18896756077177548
    damping_power_W: 0.0026630395733133706
    input_power_W: 0.191642077807943
    rotation_amplitude_deg: 68.90300590362793
    alpha_midstroke_deg: 24.668464474624113
    flip_phase_deg: -20.625448551442172
    flip_duration: 0.151
    floquet_multipliers:
    - [0.013131158438942189, 0.11433380830482942]
    - [0.013131158438942189, -0.11433380830482942]
    - [0.01204749214660229, 0.0]
    - [7.280982021624399e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.9890098173848226e-05}
  stable: true
  collocation_multipliers:
  - [0.013131158438942189, 0.11433380830482942]
  - [0.013131158438942189, -0.11433380830482942]
  - [0.01204749214660229, 0.0]
  - [7.280982021624399e-08, 0.0]
  arclength: 19.711768344070716
  newton_iterations: 5
- parameter: 11.426953078372689
  frequency_hz: 11.4269530784
  initial_state: [0.43539817397686503, -1.1457862676036732, 78.19616774901766, 17.433051465385315]
  metrics:
    stroke_amplitude_deg: 72.2900965413408
    mean_lift_N: 0.0464822059574032
    mean_lift_gf: 4.739865902974328
    mean_drag_N: 0.027430720827887792
    lift_to_drag: 1.6945309694576627
    lift_coefficient: 1.292351955193585
    aero_power_W: 0.19007744739743243
    damping_power_W: 0.0026752068547052327
    input_power_W: 0.1927518663031349
    rotation_amplitude_deg: 68.91230032452027
    alpha_midstroke_deg: 24.60720540186208
    flip_phase_deg: -20.643273191001168
    flip_duration: 0.15150000000000002
    floquet_multipliers:
    - [0.2636504832790878, 0.0]
    - [0.19780002780655626, 0.0]
    - [0.08972866096380656, 0.0]
    - [2.5535401601131746e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.0878929884095945e-06}
  stable: true
  collocation_multipliers:
  - [0.2636504832790878, 0.0]
  - [0.19780002780655626, 0.0]
  - [0.08972866096380656, 0.0]
  - [2.5535401601131746e-09, 0.0]
  arclength: 19.85476254704383
  newton_iterations: 6
- parameter: 11.448606122631814
  frequency_hz: 11.4486061226
  initial_state: [0.4281549221197588, -1.1469680616192852, 78.70613672492632, 6.8704788051623344]
  metrics:
    stroke_amplitude_deg: 72.28482510627724
    mean_lift_N: 0.04663428888090907
    mean_lift_gf: 4.75537404525593
    mean_drag_N: 0.02750988715138987
    lift_to_drag: 1.6951828491434937
    lift_coefficient: 1.291868867278319
    aero_power_W: 0.19104147739473726
    damping_power_W: 0.002685758005510239
    input_power_W: 0.19374219494861297
    rotation_amplitude_deg: 68.92284733880823
    alpha_midstroke_deg: 24.639637171928506
    flip_phase_deg: -20.675069085083482
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.3095977103784182, 0.0]
    - [0.08945429618888705, 0.0]
    - [0.037571064476760264, 0.0]
    - [1.1627286886951826e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.721368269541572e-05}
  stable: true
  collocation_multipliers:
  - [0.3095977103784182, 0.0]
  - [0.08945429618888705, 0.0]
  - [0.037571064476760264, 0.0]
  - [1.1627286886951826e-08, 0.0]
  arclength: 19.997756750016944
  newton_iterations: 6
- parameter: 11.468574132515391
  frequency_hz: 11.4685741325
  initial_state: [0.4211052943065796, -1.1470309477330825, 79.21089304301859, -6.1935158388630684]
  metrics:
    stroke_amplitude_deg: 72.26185499116676
    mean_lift_N: 0.046765800453408835
    mean_lift_gf: 4.768784493523153
    mean_drag_N: 0.027589325948847495
    lift_to_drag: 1.6950686124088656
    lift_coefficient: 1.291825577812741
    aero_power_W: 0.19190810962139102
    damping_power_W: 0.0026954025645490576
    input_power_W: 0.19460526756812405
    rotation_amplitude_deg: 68.93115122915259
    alpha_midstroke_deg: 24.581127983671152
    flip_phase_deg: -20.685469073549267
    flip_duration: 0.15150000000000002
    floquet_multipliers:
    - [0.1446014283213481, 0.015320411699878671]
    - [0.1446014283213481, -0.015320411699878671]
    - [0.05759776345154231, 0.0]
    - [9.274973350263072e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.020219266977256e-06}
  stable: true
  collocation_multipliers:
  - [0.1446014283213481, 0.015320411699878671]
  - [0.1446014283213481, -0.015320411699878671]
  - [0.05759776345154231, 0.0]
  - [9.274973350263072e-09, 0.0]
  arclength: 20.140750952990057
  newton_iterations: 5
- parameter: 11.494080142128261
  frequency_hz: 11.4940801421
  initial_state: [0.4120867572655956, -1.1453742986900781, 79.8035024981198, -20.64882332470837]
  metrics:
    stroke_amplitude_deg: 72.2389480016662
    mean_lift_N: 0.046932407485788585
    mean_lift_gf: 4.785773682734531
    mean_drag_N: 0.027686314895339254
    lift_to_drag: 1.695148222622045
    lift_coefficient: 1.2914991849025734
    aero_power_W: 0.1930210677275602
    damping_power_W: 0.0027082637145932707
    input_power_W: 0.19572235002114352
    rotation_amplitude_deg: 68.94416345030271
    alpha_midstroke_deg: 24.63492230090279
    flip_phase_deg: -20.71288430499943
    flip_duration: 0.15175000000000002
    floquet_multipliers:
    - [0.2709852180238306, 0.0]
    - [0.09524754824396851, 0.0]
    - [0.03897569204717738, 0.0]
    - [1.1905811393826019e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.567002444632846e-05}
  stable: true
  collocation_multipliers:
  - [0.2709852180238306, 0.0]
  - [0.09524754824396851, 0.0]
  - [0.03897569204717738, 0.0]
  - [1.1905811393826019e-08, 0.0]
  arclength: 20.326643416855106
  newton_iterations: 4
- parameter: 11.52926862362878
  frequency_hz: 11.5292686236
  initial_state: [0.3997079887320051, -1.1404773296007609, 80.46719486690884, -34.37361152611354]
  metrics:
    stroke_amplitude_deg: 72.20089816554433
    mean_lift_N: 0.04715832610151077
    mean_lift_gf: 4.808810970261075
    mean_drag_N: 0.02781681334764302
    lift_to_drag: 1.69531734322496
    lift_coefficient: 1.2911664599745551
    aero_power_W: 0.19449839398046753
    damping_power_W: 0.002724856696177871
    input_power_W: 0.19721617975009248
    rotation_amplitude_deg: 68.95548748672907
    alpha_midstroke_deg: 24.59215620683699
    flip_phase_deg: -20.742124733013924
    flip_duration: 0.15175000000000002
    floquet_multipliers:
    - [0.12867348880681756, 0.05249647741660111]
    - [0.12867348880681756, -0.05249647741660111]
    - [0.033647335402234274, 0.0]
    - [1.915203008597165e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.5853683819874956e-05}
  stable: true
  collocation_multipliers:
  - [0.12867348880681756, 0.05249647741660111]
  - [0.12867348880681756, -0.05249647741660111]
  - [0.033647335402234274, 0.0]
  - [1.915203008597165e-08, 0.0]
  arclength: 20.568303619879668
  newton_iterations: 5
- parameter: 11.576175280373024
  frequency_hz: 11.5761752804
  initial_state: [0.3832741372548385, -1.132550410183146, 80.97533669185789, -34.06002207150689]
  metrics:
    stroke_amplitude_deg: 72.14954281058516
    mean_lift_N: 0.04745307206425367
    mean_lift_gf: 4.838866693952947
    mean_drag_N: 0.027983132397905917
    lift_to_drag: 1.6957741324128803
    lift_coefficient: 1.2905640097843063
    aero_power_W: 0.19642284329692866
    damping_power_W: 0.0027468360180611428
    input_power_W: 0.19917173437186717
    rotation_amplitude_deg: 68.97480986946162
    alpha_midstroke_deg: 24.580990059211285
    flip_phase_deg: -20.78702102011434
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.14379557869740145, 0.013165517334178268]
    - [0.14379557869740145, -0.013165517334178268]
    - [0.029665653098145322, 0.0]
    - [2.0693556526415294e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0318014671316103e-05}
  stable: true
  collocation_multipliers:
  - [0.14379557869740145, 0.013165517334178268]
  - [0.14379557869740145, -0.013165517334178268]
  - [0.029665653098145322, 0.0]
  - [2.0693556526415294e-08, 0.0]
  arclength: 20.882461883811597
  newton_iterations: 5
- parameter: 11.604744345431664
  frequency_hz: 11.6047443454
  initial_state: [0.3731067328984928, -1.128070659363252, 81.18342922195681, -29.147171091571515]
  metrics:
    stroke_amplitude_deg: 72.10796655275055
    mean_lift_N: 0.047624025359606456
    mean_lift_gf: 4.856299078646272
    mean_drag_N: 0.02808464183876344
    lift_to_drag: 1.6957319816652976
    lift_coefficient: 1.2903306697793364
    aero_power_W: 0.19756068479337233
    damping_power_W: 0.0027601386416729215
    input_power_W: 0.20031825465699477
    rotation_amplitude_deg: 68.98547531175116
    alpha_midstroke_deg: 24.59771861653043
    flip_phase_deg: -20.807586316489285
    flip_duration: 0.15225
    floquet_multipliers:
    - [0.21852054743909466, 0.0]
    - [0.10322684336322485, 0.0]
    - [0.04517441699979188, 0.0]
    - [1.172146984138478e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2823484583974498e-05}
  stable: true
  collocation_multipliers:
  - [0.21852054743909466, 0.0]
  - [0.10322684336322485, 0.0]
  - [0.04517441699979188, 0.0]
  - [1.172146984138478e-08, 0.0]
  arclength: 21.08666475536735
  newton_iterations: 4
- parameter: 11.642997487458672
  frequency_hz: 11.6429974875
  initial_state: [0.3593811052396648, -1.1232323667297657, 81.45165921244458, -21.8848838081804]
  metrics:
    stroke_amplitude_deg: 72.04639143644354
    mean_lift_N: 0.04784432492766243
    mean_lift_gf: 4.878763382772142
    mean_drag_N: 0.028216770106729842
    lift_to_drag: 1.6955989203119783
    lift_coefficient: 1.2899976768442591
    aero_power_W: 0.19904862529284448
    damping_power_W: 0.002778043444292809
    input_power_W: 0.20181934367539373
    rotation_amplitude_deg: 68.99776637504186
    alpha_midstroke_deg: 24.638351566858113
    flip_phase_deg: -20.837529015186004
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.09408194581434914, 0.08005959418503433]
    - [0.09408194581434914, -0.08005959418503433]
    - [0.0035169888624736532, 0.0]
    - [2.5151514476372914e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.62951420322878e-05}
  stable: true
  collocation_multipliers:
  - [0.09408194581434914, 0.08005959418503433]
  - [0.09408194581434914, -0.08005959418503433]
  - [0.0035169888624736532, 0.0]
  - [2.5151514476372914e-07, 0.0]
  arclength: 21.352128488389834
  newton_iterations: 4
- parameter: 11.66813735725791
  frequency_hz: 11.6681373573
  initial_state: [0.3505486016873434, -1.1208998443401434, 81.62712694212149, -16.90667343528348]
  metrics:
    stroke_amplitude_deg: 72.00722044405988
    mean_lift_N: 0.04798865133289544
    mean_lift_gf: 4.893480580309834
    mean_drag_N: 0.028298021145040746
    lift_to_drag: 1.6958306408398982
    lift_coefficient: 1.2897215480850743
    aero_power_W: 0.1999960728064522
    damping_power_W: 0.002789304430534851
    input_power_W: 0.20278800179510437
    rotation_amplitude_deg: 69.00917524104244
    alpha_midstroke_deg: 24.577627065626245
    flip_phase_deg: -20.858885391341346
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.36460098304725813, 0.0]
    - [0.08582091737276214, 0.0]
    - [0.026030712045979256, 0.0]
    - [1.6631712315551795e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.294237377988449e-05}
  stable: true
  collocation_multipliers:
  - [0.36460098304725813, 0.0]
  - [0.08582091737276214, 0.0]
  - [0.026030712045979256, 0.0]
  - [1.6631712315551795e-08, 0.0]
  arclength: 21.524679914854445
  newton_iterations: 5
- parameter: 11.700432508731762
  frequency_hz: 11.7004325087
  initial_state: [0.3388824657041249, -1.1187383502872492, 81.83618849631175, -9.797617088121804]
  metrics:
    stroke_amplitude_deg: 71.9452718642151
    mean_lift_N: 0.04816195263188664
    mean_lift_gf: 4.911152394740981
    mean_drag_N: 0.028406276470374497
    lift_to_drag: 1.6954686997472461
    lift_coefficient: 1.2894612919789739
    aero_power_W: 0.20119659988906424
    damping_power_W: 0.0028044592946253177
    input_power_W: 0.20399231202987864
    rotation_amplitude_deg: 69.02099000462346
    alpha_midstroke_deg: 24.600364911959044
    flip_phase_deg: -20.882590515541207
    flip_duration: 0.153
    floquet_multipliers:
    - [0.05575295559505002, 0.08165071397107324]
    - [0.05575295559505002, -0.08165071397107324]
    - [0.001253655289469382, 0.0]
    - [1.1395283240356862e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.2879820929931896e-05}
  stable: true
  collocation_multipliers:
  - [0.05575295559505002, 0.08165071397107324]
  - [0.05575295559505002, -0.08165071397107324]
  - [0.001253655289469382, 0.0]
  - [1.1395283240356862e-06, 0.0]
  arclength: 21.74899676925844
  newton_iterations: 5
- parameter: 11.748477022907
  frequency_hz: 11.7484770229
  initial_state: [0.3217802911647932, -1.1177404595750604, 82.14004045257191, 1.481733273769631]
  metrics:
    stroke_amplitude_deg: 71.85136886493531
    mean_lift_N: 0.04841425020414994
    mean_lift_gf: 4.936879587234166
    mean_drag_N: 0.028556928289419567
    lift_to_drag: 1.6953591686570706
    lift_coefficient: 1.2889988944352477
    aero_power_W: 0.20291167696691614
    damping_power_W: 0.002826152944341672
    input_power_W: 0.20573292224209835
    rotation_amplitude_deg: 69.03779220402483
    alpha_midstroke_deg: 24.654229246389605
    flip_phase_deg: -20.91970871471968
    flip_duration: 0.15325
    floquet_multipliers:
    - [0.1918187267886824, 0.0]
    - [0.10786972602321125, 0.0]
    - [0.022947913605882476, 0.0]
    - [2.856643872070394e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.3854563994800856e-05}
  stable: true
  collocation_multipliers:
  - [0.1918187267886824, 0.0]
  - [0.10786972602321125, 0.0]
  - [0.022947913605882476, 0.0]
  - [2.856643872070394e-08, 0.0]
  arclength: 22.040608679983634
  newton_iterations: 5
- parameter: 11.775522054357998
  frequency_hz: 11.7755220544
  initial_state: [0.31234132125928066, -1.118367276835947, 82.31696457188696, 7.941655641134272]
  metrics:
    stroke_amplitude_deg: 71.80174567243668
    mean_lift_N: 0.04855558374468358
    mean_lift_gf: 4.951291597506139
    mean_drag_N: 0.02863523183661857
    lift_to_drag: 1.6956588311113645
    lift_coefficient: 1.2886097239432412
    aero_power_W: 0.20384600723639967
    damping_power_W: 0.0028379178218059706
    input_power_W: 0.20669922843812033
    rotation_amplitude_deg: 69.04611895554439
    alpha_midstroke_deg: 24.626538992308184
    flip_phase_deg: -20.94608118898672
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.2995796326791174, 0.0]
    - [0.09068722368809623, 0.0]
    - [0.026703692573276983, 0.0]
    - [2.012218288694402e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.403694745414992e-05}
  stable: true
  collocation_multipliers:
  - [0.2995796326791174, 0.0]
  - [0.09068722368809623, 0.0]
  - [0.026703692573276983, 0.0]
  - [2.012218288694402e-08, 0.0]
  arclength: 22.230156421955012
  newton_iterations: 4
- parameter: 11.81110774188769
  frequency_hz: 11.8111077419
  initial_state: [0.2995582821864632, -1.1206477873421339, 82.52063153990213, 17.63217305594191]
  metrics:
    stroke_amplitude_deg: 71.71931303568043
    mean_lift_N: 0.04872542119590745
    mean_lift_gf: 4.968610197764522
    mean_drag_N: 0.02874061066759865
    lift_to_drag: 1.6953509359785144
    lift_coefficient: 1.288293064251931
    aero_power_W: 0.20503615491789323
    damping_power_W: 0.0028539410183269598
    input_power_W: 0.20790620371235652
    rotation_amplitude_deg: 69.05442345300082
    alpha_midstroke_deg: 24.628366564424184
    flip_phase_deg: -20.972890537137896
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.3060986388507297, 0.0]
    - [0.0907564272250143, 0.0]
    - [0.024322151020844417, 0.0]
    - [2.2598662655295563e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.747616881414761e-05}
  stable: true
  collocation_multipliers:
  - [0.3060986388507297, 0.0]
  - [0.0907564272250143, 0.0]
  - [0.024322151020844417, 0.0]
  - [2.2598662655295563e-08, 0.0]
  arclength: 22.476568486517802
  newton_iterations: 5
- parameter: 11.859336877726399
  frequency_hz: 11.8593368777
  initial_state: [0.2822167006699969, -1.1267816606181205, 82.77635159395514, 32.07400368955548]
  metrics:
    stroke_amplitude_deg: 71.59747898996243
    mean_lift_N: 0.04894097721498597
    mean_lift_gf: 4.990590794510457
    mean_drag_N: 0.0288779142849942
    lift_to_drag: 1.6947545702917028
    lift_coefficient: 1.2878608311642612
    aero_power_W: 0.20658876243638324
    damping_power_W: 0.002876092071634335
    input_power_W: 0.209469947719429
    rotation_amplitude_deg: 69.07463683504741
    alpha_midstroke_deg: 24.63342239632682
    flip_phase_deg: -21.010466071331255
    flip_duration: 0.15375000000000003
    floquet_multipliers:
    - [0.09279673622974513, 0.06991328878923153]
    - [0.09279673622974513, -0.06991328878923153]
    - [0.0023858975161946986, 0.0]
    - [4.890614419639956e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.4314759548462105e-05}
  stable: true
  collocation_multipliers:
  - [0.09279673622974513, 0.06991328878923153]
  - [0.09279673622974513, -0.06991328878923153]
  - [0.0023858975161946986, 0.0]
  - [4.890614419639956e-07, 0.0]
  arclength: 22.79690417044943
  newton_iterations: 5
- parameter: 11.889124813958153
  frequency_hz: 11.889124814
  initial_state: [0.2714830160600763, -1.132425807858419, 82.93126976306417, 41.51502694774603]
  metrics:
    stroke_amplitude_deg: 71.51893236710156
    mean_lift_N: 0.049066029409022036
    mean_lift_gf: 5.00334256948316
    mean_drag_N: 0.028957171143568834
    lift_to_drag: 1.6944344862194602
    lift_coefficient: 1.2875131334732146
    aero_power_W: 0.20750928177907313
    damping_power_W: 0.0028898162860454594
    input_power_W: 0.21040410026399645
    rotation_amplitude_deg: 69.08043888004069
    alpha_midstroke_deg: 24.624913848817076
    flip_phase_deg: -21.039253852506704
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.26960549066755335, 0.0]
    - [0.09656629282884842, 0.0]
    - [0.00553358934412651, 0.0]
    - [1.068672634619241e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.377424618427819e-05}
  stable: true
  collocation_multipliers:
  - [0.26960549066755335, 0.0]
  - [0.09656629282884842, 0.0]
  - [0.00553358934412651, 0.0]
  - [1.068672634619241e-07, 0.0]
  arclength: 23.005122365004986
  newton_iterations: 5
- parameter: 11.92707706225078
  frequency_hz: 11.9270770623
  initial_state: [0.2576418379483256, -1.1415358945584277, 83.25697366115254, 47.186168324580464]
  metrics:
    stroke_amplitude_deg: 71.41162109490129
    mean_lift_N: 0.04921237814159908
    mean_lift_gf: 5.018265987018919
    mean_drag_N: 0.02905558844875874
    lift_to_drag: 1.6937319382943505
    lift_coefficient: 1.287007533397427
    aero_power_W: 0.2086552552566875
    damping_power_W: 0.002908276667280493
    input_power_W: 0.21155062574870087
    rotation_amplitude_deg: 69.09877859980149
    alpha_midstroke_deg: 24.626667277687204
    flip_phase_deg: -21.08137301943199
    flip_duration: 0.15375000000000003
    floquet_multipliers:
    - [0.17513389569111987, 0.0]
    - [0.11493550475696111, 0.0]
    - [0.00019612086865670436, 0.0]
    - [4.32574161618424e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.100750220631088e-05}
  stable: true
  collocation_multipliers:
  - [0.17513389569111987, 0.0]
  - [0.11493550475696111, 0.0]
  - [0.00019612086865670436, 0.0]
  - [4.32574161618424e-06, 0.0]
  arclength: 23.275806017927213
  newton_iterations: 5
- parameter: 11.951529791796137
  frequency_hz: 11.9515297918
  initial_state: [0.24904951663447814, -1.1467937970902344, 83.67028607732105, 39.68453638729026]
  metrics:
    stroke_amplitude_deg: 71.35000286731162
    mean_lift_N: 0.04931159409690174
    mean_lift_gf: 5.02838319883974
    mean_drag_N: 0.029110911734505
    lift_to_drag: 1.693921322239213
    lift_coefficient: 1.2865498745222979
    aero_power_W: 0.20935720393904655
    damping_power_W: 0.0029189336579864417
    input_power_W: 0.21228835142247401
    rotation_amplitude_deg: 69.10183545484449
    alpha_midstroke_deg: 24.668650025098593
    flip_phase_deg: -21.112820604538694
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.3286163947936807, 0.0]
    - [0.09637053957743082, 0.0]
    - [-7.74987095174728e-06, 2.224609078734735e-05]
    - [-7.74987095174728e-06, -2.224609078734735e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.753412921235347e-05}
  stable: true
  collocation_multipliers:
  - [0.3286163947936807, 0.0]
  - [0.09637053957743082, 0.0]
  - [-7.74987095174728e-06, 2.224609078734735e-05]
  - [-7.74987095174728e-06, -2.224609078734735e-05]
  arclength: 23.45175039232666
  newton_iterations: 4
- parameter: 11.982188815869348
  frequency_hz: 11.9821888159
  initial_state: [0.23766990205924463, -1.151764154116282, 84.39584282600326, 16.153073260706062]
  metrics:
    stroke_amplitude_deg: 71.25373066646947
    mean_lift_N: 0.04941035545781666
    mean_lift_gf: 5.038454054933811
    mean_drag_N: 0.029180625218007933
    lift_to_drag: 1.6932589719607711
    lift_coefficient: 1.2860060620616218
    aero_power_W: 0.21022655002218327
    damping_power_W: 0.002935115747134844
    input_power_W: 0.21314980186736796
    rotation_amplitude_deg: 69.11592749468784
    alpha_midstroke_deg: 24.638052380248034
    flip_phase_deg: -21.160522286753782
    flip_duration: 0.15325
    floquet_multipliers:
    - [0.12437484497480951, 0.025538325735366702]
    - [0.12437484497480951, -0.025538325735366702]
    - [0.002215773776016503, 0.0]
    - [5.097404587465994e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.565992483323218e-05}
  stable: true
  collocation_multipliers:
  - [0.12437484497480951, 0.025538325735366702]
  - [0.12437484497480951, -0.025538325735366702]
  - [0.002215773776016503, 0.0]
  - [5.097404587465994e-07, 0.0]
  arclength: 23.68047807904594
  newton_iterations: 5
- parameter: 12.023249859884418
  frequency_hz: 12.0232498599
  initial_state: [0.22263177817711283, -1.151067069504158, 85.4170261743419, -22.84582932631453]
  metrics:
    stroke_amplitude_deg: 71.13430268801457
    mean_lift_N: 0.04954217765168428
    mean_lift_gf: 5.051896177765524
    mean_drag_N: 0.029260679784418077
    lift_to_drag: 1.6931314657312413
    lift_coefficient: 1.2849486173307052
    aero_power_W: 0.2113454779947749
    damping_power_W: 0.0029560738428890355
    input_power_W: 0.21429713294795294
    rotation_amplitude_deg: 69.13275011881055
    alpha_midstroke_deg: 24.634303475266673
    flip_phase_deg: -21.241296762044236
    flip_duration: 0.153
    floquet_multipliers:
    - [0.0898537007289238, 0.025726981800413946]
    - [0.0898537007289238, -0.025726981800413946]
    - [0.007228310569166266, 0.0]
    - [2.938927758117331e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.06203865176033e-05}
  stable: true
  collocation_multipliers:
  - [0.0898537007289238, 0.025726981800413946]
  - [0.0898537007289238, -0.025726981800413946]
  - [0.007228310569166266, 0.0]
  - [2.938927758117331e-07, 0.0]
  arclength: 23.977824071781004
  newton_iterations: 6
- parameter: 12.061897236153545
  frequency_hz: 12.0618972362
  initial_state: [0.20806562330454287, -1.1425680138403314, 86.1330678619965, -50.93557807896194]
  metrics:
    stroke_amplitude_deg: 71.01655749985673
    mean_lift_N: 0.04963910597036833
    mean_lift_gf: 5.061780115571406
    mean_drag_N: 0.029317502547310508
    lift_to_drag: 1.6931560213993078
    lift_coefficient: 1.2834709447185182
    aero_power_W: 0.21236356825527708
    damping_power_W: 0.0029786828821840787
    input_power_W: 0.21534121026809117
    rotation_amplitude_deg: 69.14508172714972
    alpha_midstroke_deg: 24.640732471910386
    flip_phase_deg: -21.359929971831505
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.2752643809290666, 0.0]
    - [0.09565080433864684, 0.0]
    - [0.05045474745349447, 0.0]
    - [1.4966591973905797e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.833581870823287e-06}
  stable: true
  collocation_multipliers:
  - [0.2752643809290666, 0.0]
  - [0.09565080433864684, 0.0]
  - [0.05045474745349447, 0.0]
  - [1.4966591973905797e-08, 0.0]
  arclength: 24.275170064516068
  newton_iterations: 6
- parameter: 12.095928214253505
  frequency_hz: 12.0959282143
  initial_state: [0.19497074446743254, -1.1313365892483256, 86.27137617945702, -51.58574180103648]
  metrics:
    stroke_amplitude_deg: 70.91800926377086
    mean_lift_N: 0.0496919825876974
    mean_lift_gf: 5.0671720299691945
    mean_drag_N: 0.029337744019572894
    lift_to_drag: 1.69379017536403
    lift_coefficient: 1.2811719508594055
    aero_power_W: 0.21326704122732731
    damping_power_W: 0.0030034009480969454
    input_power_W: 0.21627237082560055
    rotation_amplitude_deg: 69.16580091027213
    alpha_midstroke_deg: 24.614953218627512
    flip_phase_deg: -21.545664920763674
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.6199969863452424, 0.0]
    - [0.11088746905271413, 0.0]
    - [0.10779211731724633, 0.0]
    - [2.8759090008977626e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.917691006621392e-06}
  stable: true
  collocation_multipliers:
  - [0.6199969863452424, 0.0]
  - [0.11088746905271413, 0.0]
  - [0.10779211731724633, 0.0]
  - [2.8759090008977626e-09, 0.0]
  arclength: 24.572516057251132
  newton_iterations: 5
- parameter: 12.108214823613576
  frequency_hz: 12.1082148236
  initial_state: [0.18958331567684802, -1.125019316533691, 86.19421366052109, -46.614388534895646]
  metrics:
    stroke_amplitude_deg: 70.89779488784822
    mean_lift_N: 0.04964279844648001
    mean_lift_gf: 5.062156643347117
    mean_drag_N: 0.029279956528305135
    lift_to_drag: 1.6954532838356495
    lift_coefficient: 1.2780361434779872
    aero_power_W: 0.2136925360059105
    damping_power_W: 0.0030242696009978908
    input_power_W: 0.21671108991778487
    rotation_amplitude_deg: 69.18527260587516
    alpha_midstroke_deg: 24.603718280448835
    flip_phase_deg: -21.809724037847477
    flip_duration: 0.14875
    floquet_multipliers:
    - [0.15520313149550097, 0.0]
    - [0.08727928188153283, 0.11155550785215644]
    - [0.08727928188153283, -0.11155550785215644]
    - [7.225928521802822e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.6374696032852897e-05}
  stable: true
  collocation_multipliers:
  - [0.15520313149550097, 0.0]
  - [0.08727928188153283, 0.11155550785215644]
  - [0.08727928188153283, -0.11155550785215644]
  - [7.225928521802822e-09, 0.0]
  arclength: 24.765790952528924
  newton_iterations: 6
- parameter: 12.107963555738877
  frequency_hz: 12.1079635557
  initial_state: [0.18899083867392358, -1.122411575642241, 86.12763885342548, -44.242270430333114]
  metrics:
    stroke_amplitude_deg: 70.92521113901424
    mean_lift_N: 0.049559612863602234
    mean_lift_gf: 5.053674074592469
    mean_drag_N: 0.02919235522488069
    lift_to_drag: 1.6976914840143662
    lift_coefficient: 1.2749612679562812
    aero_power_W: 0.2138276159468096
    damping_power_W: 0.003038653095595609
    input_power_W: 0.21686781583925868
    rotation_amplitude_deg: 69.1976799795924
    alpha_midstroke_deg: 24.669380814257043
    flip_phase_deg: -22.072717507362395
    flip_duration: 0.14700000000000002
    floquet_multipliers:
    - [1.724895773171171, 0.0]
    - [0.1710796953885257, 0.0]
    - [0.10051016492672686, 0.0]
    - [7.617531894669632e-10, 0.0]
    stable: false
    periodicity_residual: 0.0007330677964725005
  verification: {status: verified, energy_balance_error: 7.1324407795851984e-06}
  stable: false
  collocation_multipliers:
  - [7.048220771190573, 0.0]
  - [0.16425599420471357, 0.0]
  - [0.08172083482398959, 0.0]
  - [2.2599140928561752e-10, 0.0]
  arclength: 24.86242840016782
  newton_iterations: 6
- parameter: 12.098311032417843
  frequency_hz: 12.0983110324
  initial_state: [0.19197930492158125, -1.1221943236504566, 86.05213005519725, -44.045695048242656]
  metrics:
    stroke_amplitude_deg: 70.97262012119714
    mean_lift_N: 0.04945694622097012
    mean_lift_gf: 5.043204990590071
    mean_drag_N: 0.029100442097288137
    lift_to_drag: 1.6995255967461402
    lift_coefficient: 1.2726491739731092
    aero_power_W: 0.21370638481409637
    damping_power_W: 0.0030459390738779347
    input_power_W: 0.21674694606178896
    rotation_amplitude_deg: 69.21141361806177
    alpha_midstroke_deg: 24.68359236858939
    flip_phase_deg: -22.284204294013726
    flip_duration: 0.14575000000000002
    floquet_multipliers:
    - [4.484988826018558, 0.0]
    - [0.17027415516724959, 0.0]
    - [0.07990154600660375, 0.0]
    - [3.6662702255039776e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.4811543060061265e-05}
  stable: false
  collocation_multipliers:
  - [4.484988826018558, 0.0]
  - [0.17027415516724959, 0.0]
  - [0.07990154600660375, 0.0]
  - [3.6662702255039776e-10, 0.0]
  arclength: 24.886587762077543
  newton_iterations: 5
- parameter: 12.100280894909242
  frequency_hz: 12.1002808949
  initial_state: [0.19115930728129327, -1.121314126177894, 86.0394276311281, -43.175589331473205]
  metrics:
    stroke_amplitude_deg: 70.9682118591599
    mean_lift_N: 0.04944396451723262
    mean_lift_gf: 5.04188122521275
    mean_drag_N: 0.029083944253245175
    lift_to_drag: 1.7000432983471863
    lift_coefficient: 1.27205891966024
    aero_power_W: 0.21376154745740245
    damping_power_W: 0.0030489922084364724
    input_power_W: 0.21681406688296506
    rotation_amplitude_deg: 69.21208825509876
    alpha_midstroke_deg: 24.681945938897666
    flip_phase_deg: -22.341089638687837
    flip_duration: 0.14550000000000002
    floquet_multipliers:
    - [0.826828357961433, 0.0]
    - [0.17377283392545959, 0.0]
    - [0.07996136278373245, 0.0]
    - [2.020901780559692e-09, 0.0]
    stable: true
    periodicity_residual: 0.000184005961207618
  verification: {status: verified, energy_balance_error: 1.62683961278582e-05}
  stable: true
  collocation_multipliers:
  - [0.14903980298051045, 0.05674300479577528]
  - [0.14903980298051045, -0.05674300479577528]
  - [0.071338302729982, 0.0]
  - [1.3072466342326246e-08, 0.0]
  arclength: 24.917994932560184
  newton_iterations: 5
- parameter: 12.103125958125805
  frequency_hz: 12.1031259581
  initial_state: [0.19015697037520327, -1.120770995102062, 86.0435668477683, -42.60119446413567]
  metrics:
    stroke_amplitude_deg: 70.95971695542721
    mean_lift_N: 0.04945217337502916
    mean_lift_gf: 5.042718295751267
    mean_drag_N: 0.0290902591973094
    lift_to_drag: 1.6999564369506568
    lift_coefficient: 1.2719765336944773
    aero_power_W: 0.21383766151058684
    damping_power_W: 0.0030504882756072042
    input_power_W: 0.21688482940761794
    rotation_amplitude_deg: 69.21829235117112
    alpha_midstroke_deg: 24.649582612697277
    flip_phase_deg: -22.34602511574694
    flip_duration: 0.14575000000000002
    floquet_multipliers:
    - [0.954484834570074, 0.0]
    - [0.1693211126797254, 0.0]
    - [0.09184764262425313, 0.0]
    - [1.593290107254695e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.5309409077470623e-05}
  stable: true
  collocation_multipliers:
  - [0.954484834570074, 0.0]
  - [0.1693211126797254, 0.0]
  - [0.09184764262425313, 0.0]
  - [1.593290107254695e-09, 0.0]
  arclength: 24.9384095933739
  newton_iterations: 4
- parameter: 12.103667224063367
  frequency_hz: 12.1036672241
  initial_state: [0.18985107456547323, -1.1199999007190842, 86.01779558755827, -41.88485839860666]
  metrics:
    stroke_amplitude_deg: 70.95432824161969
    mean_lift_N: 0.04943089672087647
    mean_lift_gf: 5.040548680831525
    mean_drag_N: 0.029071097081700026
    lift_to_drag: 1.7003450740767792
    lift_coefficient: 1.2715086680725525
    aero_power_W: 0.21384039134627444
    damping_power_W: 0.0030525125250442636
    input_power_W: 0.21689615930241674
    rotation_amplitude_deg: 69.21710458003938
    alpha_midstroke_deg: 24.623951972034106
    flip_phase_deg: -22.400450914757123
    flip_duration: 0.14550000000000002
    floquet_multipliers:
    - [0.37250880886699467, 0.0]
    - [0.16956408212720267, 0.0]
    - [0.055847973085259274, 0.0]
    - [6.827251390475432e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5009168942861098e-05}
  stable: true
  collocation_multipliers:
  - [0.37250880886699467, 0.0]
  - [0.16956408212720267, 0.0]
  - [0.055847973085259274, 0.0]
  - [6.827251390475432e-09, 0.0]
  arclength: 24.964948652431733
  newton_iterations: 3
- parameter: 12.106915085046861
  frequency_hz: 12.106915085
  initial_state: [0.18863839004959554, -1.1189456162362204, 85.9996688565774, -40.82003671097023]
  metrics:
    stroke_amplitude_deg: 70.93725039220257
    mean_lift_N: 0.04942637671023249
    mean_lift_gf: 5.040087768017875
    mean_drag_N: 0.029069023832702608
    lift_to_drag: 1.7003108530472184
    lift_coefficient: 1.271322261686231
    aero_power_W: 0.2139013291680038
    damping_power_W: 0.0030545261277489873
    input_power_W: 0.21695434919347725
    rotation_amplitude_deg: 69.2189939082391
    alpha_midstroke_deg: 24.63692305164843
    flip_phase_deg: -22.427521575508493
    flip_duration: 0.14575000000000002
    floquet_multipliers:
    - [0.4585746111330157, 0.0]
    - [0.16219112120526294, 0.0]
    - [0.03315610848677658, 0.0]
    - [9.909366835954931e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.942023891845809e-06}
  stable: true
  collocation_multipliers:
  - [0.4585746111330157, 0.0]
  - [0.16219112120526294, 0.0]
  - [0.03315610848677658, 0.0]
  - [9.909366835954931e-09, 0.0]
  arclength: 24.999449429206916
  newton_iterations: 3
- parameter: 12.112726079247915
  frequency_hz: 12.1127260792
  initial_state: [0.1865563221088774, -1.1178375721298723, 86.00514087074754, -39.59544116401146]
  metrics:
    stroke_amplitude_deg: 70.9169421058993
    mean_lift_N: 0.04943985384057933
    mean_lift_gf: 5.041462052849783
    mean_drag_N: 0.029077056348434063
    lift_to_drag: 1.700304640474444
    lift_coefficient: 1.27117679267314
    aero_power_W: 0.2140341609336729
    damping_power_W: 0.0030572101846757086
    input_power_W: 0.2170885827237966
    rotation_amplitude_deg: 69.22431305072777
    alpha_midstroke_deg: 24.670951305159655
    flip_phase_deg: -22.442173150697005
    flip_duration: 0.14550000000000002
    floquet_multipliers:
    - [0.23166505232977092, 0.0]
    - [0.15784503292453717, 0.0]
    - [0.008221307772101427, 0.0]
    - [7.598434396653451e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2844501157107198e-05}
  stable: true
  collocation_multipliers:
  - [0.23166505232977092, 0.0]
  - [0.15784503292453717, 0.0]
  - [0.008221307772101427, 0.0]
  - [7.598434396653451e-08, 0.0]
  arclength: 25.044300439014652
  newton_iterations: 4
- parameter: 12.119738163546675
  frequency_hz: 12.1197381635
  initial_state: [0.18400090832182628, -1.1161489059806844, 85.9858355401992, -37.743094455187254]
  metrics:
    stroke_amplitude_deg: 70.88093820120991
    mean_lift_N: 0.04944633486250283
    mean_lift_gf: 5.0421229331629895
    mean_drag_N: 0.029084776591641645
    lift_to_drag: 1.700076144876171
    lift_coefficient: 1.2711631289933456
    aero_power_W: 0.21415013894011106
    damping_power_W: 0.0030596413935131466
    input_power_W: 0.2172075417026127
    rotation_amplitude_deg: 69.22347602347625
    alpha_midstroke_deg: 24.663219256952544
    flip_phase_deg: -22.46064896155096
    flip_duration: 0.14575000000000002
    floquet_multipliers:
    - [0.25012746161318233, 0.0]
    - [0.14545535401229945, 0.0]
    - [-1.619919784382372e-05, 2.0392804221387033e-05]
    - [-1.619919784382372e-05, -2.0392804221387033e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0306414749537709e-05}
  stable: true
  collocation_multipliers:
  - [0.25012746161318233, 0.0]
  - [0.14545535401229945, 0.0]
  - [-1.619919784382372e-05, 2.0392804221387033e-05]
  - [-1.619919784382372e-05, -2.0392804221387033e-05]
  arclength: 25.102606751764707
  newton_iterations: 3
- parameter: 12.1299128394335
  frequency_hz: 12.1299128394
  initial_state: [0.18032743140893182, -1.1143442123172318, 85.98725053065381, -35.439328489415935]
  metrics:
    stroke_amplitude_deg: 70.84069379776157
    mean_lift_N: 0.04946985778887256
    mean_lift_gf: 5.044521604102579
    mean_drag_N: 0.029100613203246736
    lift_to_drag: 1.6999592910074224
    lift_coefficient: 1.2710781721838866
    aero_power_W: 0.2143523965596518
    damping_power_W: 0.003063381073184037
    input_power_W: 0.21742057881650903
    rotation_amplitude_deg: 69.22559767796736
    alpha_midstroke_deg: 24.706758855985107
    flip_phase_deg: -22.474550309162286
    flip_duration: 0.146
    floquet_multipliers:
    - [0.1895490806807494, 0.0]
    - [0.14576132897041696, 0.0]
    - [0.0010426439439306927, 0.0]
    - [8.614796094759625e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.2082471214684486e-05}
  stable: true
  collocation_multipliers:
  - [0.1895490806807494, 0.0]
  - [0.14576132897041696, 0.0]
  - [0.0010426439439306927, 0.0]
  - [8.614796094759625e-07, 0.0]
  arclength: 25.17840495833978
  newton_iterations: 4
- parameter: 12.143523021052156
  frequency_hz: 12.1435230211
  initial_state: [0.17546504027358842, -1.1118721890427492, 85.97050751629315, -32.17169289171042]
  metrics:
    stroke_amplitude_deg: 70.77436261439308
    mean_lift_N: 0.04949588572840165
    mean_lift_gf: 5.047175715295402
    mean_drag_N: 0.029126051936252447
    lift_to_drag: 1.699368175155775
    lift_coefficient: 1.2712774305710934
    aero_power_W: 0.2145832905600587
    damping_power_W: 0.0030672859425524028
    input_power_W: 0.21765140818307654
    rotation_amplitude_deg: 69.22769455238578
    alpha_midstroke_deg: 24.635155154072898
    flip_phase_deg: -22.480613356324216
    flip_duration: 0.14650000000000002
    floquet_multipliers:
    - [0.19224874864880018, 0.0]
    - [0.14039422466923265, 0.0]
    - [0.0072469410361820094, 0.0]
    - [1.2632685785557078e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.821158210649024e-06}
  stable: true
  collocation_multipliers:
  - [0.19224874864880018, 0.0]
  - [0.14039422466923265, 0.0]
  - [0.0072469410361820094, 0.0]
  - [1.2632685785557078e-07, 0.0]
  arclength: 25.276942626887376
  newton_iterations: 4
- parameter: 12.16164273522425
  frequency_hz: 12.1616427352
  initial_state: [0.1690445512948633, -1.109271798206347, 85.97084832278867, -27.97786451156879]
  metrics:
    stroke_amplitude_deg: 70.69814267622331
    mean_lift_N: 0.04953864271686508
    mean_lift_gf: 5.051535714730829
    mean_drag_N: 0.029160270044228262
    lift_to_drag: 1.6988403276694053
    lift_coefficient: 1.2713238165308158
    aero_power_W: 0.21491918526945225
    damping_power_W: 0.0030730522323744068
    input_power_W: 0.21799695933065855
    rotation_amplitude_deg: 69.23143379304442
    alpha_midstroke_deg: 24.64984180258865
    flip_phase_deg: -22.488900046153756
    flip_duration: 0.14700000000000002
    floquet_multipliers:
    - [0.1960410549881778, 0.0]
    - [0.13630213849206174, 0.0]
    - [0.013110684246270826, 0.0]
    - [7.517342445732231e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.166006739904348e-05}
  stable: true
  collocation_multipliers:
  - [0.1960410549881778, 0.0]
  - [0.13630213849206174, 0.0]
  - [0.013110684246270826, 0.0]
  - [7.517342445732231e-08, 0.0]
  arclength: 25.40504159599925
  newton_iterations: 4
- parameter: 12.186183781860628
  frequency_hz: 12.1861837819
  initial_state: [0.16035087874001103, -1.106191914375047, 85.95091290458612, -21.951246761885482]
  metrics:
    stroke_amplitude_deg: 70.5801467518084
    mean_lift_N: 0.04959149255240497
    mean_lift_gf: 5.0569248981461525
    mean_drag_N: 0.029210903494273844
    lift_to_drag: 1.69770485059205
    lift_coefficient: 1.2718010802504252
    aero_power_W: 0.2153184256082644
    damping_power_W: 0.0030796121188800415
    input_power_W: 0.21839460049624798
    rotation_amplitude_deg: 69.23595297641974
    alpha_midstroke_deg: 24.61489428644949
    flip_phase_deg: -22.479572450546065
    flip_duration: 0.14775000000000002
    floquet_multipliers:
    - [0.2549056373407859, 0.0]
    - [0.11627285728028283, 0.0]
    - [0.0671314226180574, 0.0]
    - [1.3548615812271445e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.573862581144772e-05}
  stable: true
  collocation_multipliers:
  - [0.2549056373407859, 0.0]
  - [0.11627285728028283, 0.0]
  - [0.0671314226180574, 0.0]
  - [1.3548615812271445e-08, 0.0]
  arclength: 25.571570255844687
  newton_iterations: 4
- parameter: 12.219222062706129
  frequency_hz: 12.2192220627
  initial_state: [0.14865081079092662, -1.1032565181466005, 85.9153951897782, -13.358661079514608]
  metrics:
    stroke_amplitude_deg: 70.4155605533482
    mean_lift_N: 0.04965777828440063
    mean_lift_gf: 5.063684161706661
    mean_drag_N: 0.02928012623686386
    lift_to_drag: 1.6959550612142231
    lift_coefficient: 1.2725517707997878
    aero_power_W: 0.21580919778909208
    damping_power_W: 0.003087749558929688
    input_power_W: 0.21888584912212178
    rotation_amplitude_deg: 69.23871187624155
    alpha_midstroke_deg: 24.676440845478606
    flip_phase_deg: -22.455810215685652
    flip_duration: 0.14875
    floquet_multipliers:
    - [0.21635216982159183, 0.0]
    - [0.12474061723172027, 0.0]
    - [0.08600673852427906, 0.0]
    - [1.0536557862560136e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.070325900234554e-05}
  stable: true
  collocation_multipliers:
  - [0.21635216982159183, 0.0]
  - [0.12474061723172027, 0.0]
  - [0.08600673852427906, 0.0]
  - [1.0536557862560136e-08, 0.0]
  arclength: 25.788057513643754
  newton_iterations: 3
- parameter: 12.263548068355497
  frequency_hz: 12.2635480684
  initial_state: [0.13326800440644548, -1.1017401146233916, 85.89583492969663, -1.589070064550286]
  metrics:
    stroke_amplitude_deg: 70.21173707731782
    mean_lift_N: 0.04975153150467047
    mean_lift_gf: 5.073244329579466
    mean_drag_N: 0.02936159285033356
    lift_to_drag: 1.6944425242278798
    lift_coefficient: 1.2731140595837827
    aero_power_W: 0.21645341700519527
    damping_power_W: 0.0030990343818364137
    input_power_W: 0.2195671917036343
    rotation_amplitude_deg: 69.24178030065202
    alpha_midstroke_deg: 24.6658027736071
    flip_phase_deg: -22.438175602188196
    flip_duration: 0.15000000000000002
    floquet_multipliers:
    - [0.156354578612281, 0.021838235418553058]
    - [0.156354578612281, -0.021838235418553058]
    - [0.009703967807571073, 0.0]
    - [1.2317702833921903e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.713351156089293e-05}
  stable: true
  collocation_multipliers:
  - [0.156354578612281, 0.021838235418553058]
  - [0.156354578612281, -0.021838235418553058]
  - [0.009703967807571073, 0.0]
  - [1.2317702833921903e-07, 0.0]
  arclength: 26.06949094878254
  newton_iterations: 5
- parameter: 12.292663622138065
  frequency_hz: 12.2926636221
  initial_state: [0.1229968255508085, -1.1020289075842722, 85.83576280244122, 7.15105070283756]
  metrics:
    stroke_amplitude_deg: 70.04714438002948
    mean_lift_N: 0.049794737142917864
    mean_lift_gf: 5.077650078560759
    mean_drag_N: 0.029425613932942053
    lift_to_drag: 1.6922242389366946
    lift_coefficient: 1.2741576023427967
    aero_power_W: 0.21677628498144044
    damping_power_W: 0.0031049622747097603
    input_power_W: 0.21987238686052624
    rotation_amplitude_deg: 69.23953689964254
    alpha_midstroke_deg: 24.64969378660425
    flip_phase_deg: -22.392163098419857
    flip_duration: 0.151
    floquet_multipliers:
    - [0.1494719646032725, 0.038422624020607164]
    - [0.1494719646032725, -0.038422624020607164]
    - [0.018839800911001396, 0.0]
    - [6.870811107248886e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.0297900752706477e-05}
  stable: true
  collocation_multipliers:
  - [0.1494719646032725, 0.038422624020607164]
  - [0.1494719646032725, -0.038422624020607164]
  - [0.018839800911001396, 0.0]
  - [6.870811107248886e-08, 0.0]
  arclength: 26.252422681622754
  newton_iterations: 5
- parameter: 12.330421433703096
  frequency_hz: 12.3304214337
  initial_state: [0.10994553141279395, -1.104343094473775, 85.79799339147472, 18.46514255762304]
  metrics:
    stroke_amplitude_deg: 69.86018120949429
    mean_lift_N: 0.049857212419264135
    mean_lift_gf: 5.084020783780815
    mean_drag_N: 0.02949261415164572
    lift_to_drag: 1.6904982434892788
    lift_coefficient: 1.274750842766197
    aero_power_W: 0.2172333356617694
    damping_power_W: 0.003114574687272934
    input_power_W: 0.22034089907443616
    rotation_amplitude_deg: 69.24804931111518
    alpha_midstroke_deg: 24.70159203683142
    flip_phase_deg: -22.367387190847055
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.2557859542195242, 0.0]
    - [0.22679820011878873, 0.0]
    - [0.10796359796589126, 0.0]
    - [4.7729530036955906e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.182012343426071e-05}
  stable: true
  collocation_multipliers:
  - [0.2557859542195242, 0.0]
  - [0.22679820011878873, 0.0]
  - [0.10796359796589126, 0.0]
  - [4.7729530036955906e-09, 0.0]
  arclength: 26.49023393431503
  newton_iterations: 5
- parameter: 12.35512833050044
  frequency_hz: 12.3551283305
  initial_state: [0.10145016201966181, -1.106916624159668, 85.75366323843916, 26.37105395001347]
  metrics:
    stroke_amplitude_deg: 69.72426038226006
    mean_lift_N: 0.0498910549198799
    mean_lift_gf: 5.087471758437377
    mean_drag_N: 0.02953975609335112
    lift_to_drag: 1.688946068553
    lift_coefficient: 1.2754778016506578
    aero_power_W: 0.21746437755567355
    damping_power_W: 0.003119445155150434
    input_power_W: 0.2205742192467116
    rotation_amplitude_deg: 69.24562872439358
    alpha_midstroke_deg: 24.66732300341269
    flip_phase_deg: -22.332038630154624
    flip_duration: 0.15325
    floquet_multipliers:
    - [0.4022530139014503, 0.0]
    - [0.22220552561892584, 0.0]
    - [0.11211451939094398, 0.0]
    - [3.3179999905143253e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.3538470385019505e-05}
  stable: true
  collocation_multipliers:
  - [0.4022530139014503, 0.0]
  - [0.22220552561892584, 0.0]
  - [0.11211451939094398, 0.0]
  - [3.3179999905143253e-09, 0.0]
  arclength: 26.64481124856501
  newton_iterations: 4
- parameter: 12.388212097367186
  frequency_hz: 12.3882120974
  initial_state: [0.09006555238816198, -1.1119381764063359, 85.69710422169163, 37.36880533516794]
  metrics:
    stroke_amplitude_deg: 69.5447339975322
    mean_lift_N: 0.04993033427994706
    mean_lift_gf: 5.091477138466964
    mean_drag_N: 0.029597453951916947
    lift_to_drag: 1.68698072344541
    lift_coefficient: 1.2762368480971096
    aero_power_W: 0.21776300559188055
    damping_power_W: 0.003126878990426206
    input_power_W: 0.22087615307627295
    rotation_amplitude_deg: 69.24836744161081
    alpha_midstroke_deg: 24.631769389527243
    flip_phase_deg: -22.295383411960557
    flip_duration: 0.1545
    floquet_multipliers:
    - [0.27703209659758765, 0.0]
    - [0.20385603788227613, 0.0]
    - [0.11433629137838767, 0.0]
    - [5.153616151015632e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.216835019336066e-05}
  stable: true
  collocation_multipliers:
  - [0.27703209659758765, 0.0]
  - [0.20385603788227613, 0.0]
  - [0.11433629137838767, 0.0]
  - [5.153616151015632e-09, 0.0]
  arclength: 26.84576175708998
  newton_iterations: 6
- parameter: 12.42029921220976
  frequency_hz: 12.4202992122
  initial_state: [0.07913863343708556, -1.1184388658294575, 85.64548336525117, 48.396942876905115]
  metrics:
    stroke_amplitude_deg: 69.37271463804454
    mean_lift_N: 0.049965035034832586
    mean_lift_gf: 5.095015630702899
    mean_drag_N: 0.029648005857169195
    lift_to_drag: 1.6852747289494523
    lift_coefficient: 1.2768423301965341
    aero_power_W: 0.21802667671513187
    damping_power_W: 0.0031342174327070402
    input_power_W: 0.22115193544874828
    rotation_amplitude_deg: 69.24864469672681
    alpha_midstroke_deg: 24.666071448386358
    flip_phase_deg: -22.2652517618668
    flip_duration: 0.15575
    floquet_multipliers:
    - [0.26695782212980695, 0.0]
    - [0.23752884647871025, 0.0]
    - [0.11115575113944151, 0.0]
    - [5.1743186425522986e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.050925022407015e-05}
  stable: true
  collocation_multipliers:
  - [0.26695782212980695, 0.0]
  - [0.23752884647871025, 0.0]
  - [0.11115575113944151, 0.0]
  - [5.1743186425522986e-09, 0.0]
  arclength: 27.046712265614953
  newton_iterations: 6
- parameter: 12.453014007896085
  frequency_hz: 12.4530140079
  initial_state: [0.0680333958546795, -1.126842742543816, 85.58371930306389, 60.18577209420977]
  metrics:
    stroke_amplitude_deg: 69.19042405813725
    mean_lift_N: 0.0499922994002423
    mean_lift_gf: 5.097795822247384
    mean_drag_N: 0.029698327467604715
    lift_to_drag: 1.6833371998734437
    lift_coefficient: 1.2775407030842147
    aero_power_W: 0.21824852427018374
    damping_power_W: 0.003141481775624862
    input_power_W: 0.22138039803454673
    rotation_amplitude_deg: 69.24930942135038
    alpha_midstroke_deg: 24.71999898779205
    flip_phase_deg: -22.229175077077777
    flip_duration: 0.15675
    floquet_multipliers:
    - [0.2509713306506921, 0.0]
    - [0.16652151945395421, 0.0]
    - [0.11038729641364892, 0.0]
    - [8.160652062712479e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.340046068742599e-05}
  stable: true
  collocation_multipliers:
  - [0.2509713306506921, 0.0]
  - [0.16652151945395421, 0.0]
  - [0.11038729641364892, 0.0]
  - [8.160652062712479e-09, 0.0]
  arclength: 27.247662774139926
  newton_iterations: 4
- parameter: 12.496154673122897
  frequency_hz: 12.4961546731
  initial_state: [0.053436250442096024, -1.1407872114881963, 85.56433978287068, 72.76284010023089]
  metrics:
    stroke_amplitude_deg: 68.94059924992033
    mean_lift_N: 0.05001537187385023
    mean_lift_gf: 5.1001485597885345
    mean_drag_N: 0.029761616808075046
    lift_to_drag: 1.6805327545336801
    lift_coefficient: 1.2785366474063253
    aero_power_W: 0.21847601103089154
    damping_power_W: 0.003151138352470372
    input_power_W: 0.22160493359452502
    rotation_amplitude_deg: 69.25277949931855
    alpha_midstroke_deg: 24.63670466769648
    flip_phase_deg: -22.17683112973501
    flip_duration: 0.158
    floquet_multipliers:
    - [0.15040352646240798, 0.02456544607531047]
    - [0.15040352646240798, -0.02456544607531047]
    - [0.031103894271475446, 0.0]
    - [5.641930650287337e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001002495227725439}
  stable: true
  collocation_multipliers:
  - [0.15040352646240798, 0.02456544607531047]
  - [0.15040352646240798, -0.02456544607531047]
  - [0.031103894271475446, 0.0]
  - [5.641930650287337e-08, 0.0]
  arclength: 27.508898435222388
  newton_iterations: 6
- parameter: 12.53904999459745
  frequency_hz: 12.5390499946
  initial_state: [0.03931316295861878, -1.1536442588144782, 86.11288497628286, 55.06382250902022]
  metrics:
    stroke_amplitude_deg: 68.71860259055379
    mean_lift_N: 0.05004665054808128
    mean_lift_gf: 5.10333809691192
    mean_drag_N: 0.029805821022245098
    lift_to_drag: 1.6790898164063242
    lift_coefficient: 1.2788207701377696
    aero_power_W: 0.21869957407070542
    damping_power_W: 0.003160949462074148
    input_power_W: 0.2218878931143909
    rotation_amplitude_deg: 69.2495719679074
    alpha_midstroke_deg: 24.686872206932257
    flip_phase_deg: -22.15753844872948
    flip_duration: 0.15925000000000003
    floquet_multipliers:
    - [0.12168492279322221, 0.05901526779941651]
    - [0.12168492279322221, -0.05901526779941651]
    - [-4.5051785108344784e-05, 1.826863626058447e-05]
    - [-4.5051785108344784e-05, -1.826863626058447e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012334869301412844}
  stable: true
  collocation_multipliers:
  - [0.12168492279322221, 0.05901526779941651]
  - [0.12168492279322221, -0.05901526779941651]
  - [-4.5051785108344784e-05, 1.826863626058447e-05]
  - [-4.5051785108344784e-05, -1.826863626058447e-05]
  arclength: 27.77013409630485
  newton_iterations: 5
- parameter: 12.56807864744491
  frequency_hz: 12.5680786474
  initial_state: [0.029190215488613173, -1.1595462255133702, 86.75150653632083, 21.364531092244125]
  metrics:
    stroke_amplitude_deg: 68.52238558869749
    mean_lift_N: 0.05002973654486462
    mean_lift_gf: 5.101613348581281
    mean_drag_N: 0.029848533220995288
    lift_to_drag: 1.6761204369558094
    lift_coefficient: 1.2797880740594645
    aero_power_W: 0.21872512967890478
    damping_power_W: 0.003167784682086894
    input_power_W: 0.22187256525710203
    rotation_amplitude_deg: 69.25316251872361
    alpha_midstroke_deg: 24.731409697044487
    flip_phase_deg: -22.10803146409434
    flip_duration: 0.16
    floquet_multipliers:
    - [0.2274293495692648, 0.0]
    - [0.11759194213379354, 0.0]
    - [0.054495087342457046, 0.0]
    - [2.7228984508168788e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.171527748854185e-05}
  stable: true
  collocation_multipliers:
  - [0.2274293495692648, 0.0]
  - [0.11759194213379354, 0.0]
  - [0.054495087342457046, 0.0]
  - [2.7228984508168788e-08, 0.0]
  arclength: 27.939937276008454
  newton_iterations: 5
- parameter: 12.603472938917575
  frequency_hz: 12.6034729389
  initial_state: [0.017480712395829413, -1.159482426441721, 87.55112012456, -22.24093357165897]
  metrics:
    stroke_amplitude_deg: 68.33676816024736
    mean_lift_N: 0.05004331138639257
    mean_lift_gf: 5.102997597180747
    mean_drag_N: 0.029874625923539476
    lift_to_drag: 1.675110895596565
    lift_coefficient: 1.2798800577585674
    aero_power_W: 0.21883377555301853
    damping_power_W: 0.003176098807636084
    input_power_W: 0.22203883899382848
    rotation_amplitude_deg: 69.25292828999335
    alpha_midstroke_deg: 24.717169195098357
    flip_phase_deg: -22.098729109967245
    flip_duration: 0.16075
    floquet_multipliers:
    - [0.12628339618154744, 0.04744067619531413]
    - [0.12628339618154744, -0.04744067619531413]
    - [0.00030093275012318076, 0.0]
    - [8.71013428921292e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013044849858304857}
  stable: true
  collocation_multipliers:
  - [0.12628339618154744, 0.04744067619531413]
  - [0.12628339618154744, -0.04744067619531413]
  - [0.00030093275012318076, 0.0]
  - [8.71013428921292e-06, 0.0]
  arclength: 28.160681409623137
  newton_iterations: 4
- parameter: 12.652648547756513
  frequency_hz: 12.6526485478
  initial_state: [0.0005132831678263007, -1.1470369208108249, 88.34090183118522, -74.84394689413223]
  metrics:
    stroke_amplitude_deg: 68.0346129696765
    mean_lift_N: 0.05001269309091851
    mean_lift_gf: 5.099875399949882
    mean_drag_N: 0.02991547680125889
    lift_to_drag: 1.6717999657225555
    lift_coefficient: 1.280471998019626
    aero_power_W: 0.21883571405515914
    damping_power_W: 0.003188996625120439
    input_power_W: 0.22204369974080973
    rotation_amplitude_deg: 69.25454798848907
    alpha_midstroke_deg: 24.730651891094126
    flip_phase_deg: -22.067196185313918
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [0.31304701142193864, 0.0]
    - [0.1082864111049533, 0.0]
    - [0.09402875843356884, 0.0]
    - [1.6142493948969367e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.551947455530311e-05}
  stable: true
  collocation_multipliers:
  - [0.31304701142193864, 0.0]
  - [0.1082864111049533, 0.0]
  - [0.09402875843356884, 0.0]
  - [1.6142493948969367e-08, 0.0]
  arclength: 28.447648783322226
  newton_iterations: 6
- parameter: 12.700149695015744
  frequency_hz: 12.700149695
  initial_state: [-0.01602322730303505, -1.1272949561800059, 88.17788538055336, -80.10654099297702]
  metrics:
    stroke_amplitude_deg: 67.72804958349484
    mean_lift_N: 0.04995367892806202
    mean_lift_gf: 5.093857630083874
    mean_drag_N: 0.02994245977889371
    lift_to_drag: 1.6683224857589727
    lift_coefficient: 1.2809295105906209
    aero_power_W: 0.21873807468871725
    damping_power_W: 0.0032031798284272344
    input_power_W: 0.22193209906989564
    rotation_amplitude_deg: 69.25813546431499
    alpha_midstroke_deg: 24.668972937676653
    flip_phase_deg: -22.049109170479504
    flip_duration: 0.162
    floquet_multipliers:
    - [0.3627607892353581, 0.0]
    - [0.10695942734074293, 0.0]
    - [0.03331179350222489, 0.0]
    - [4.32561581162887e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.125337113117097e-05}
  stable: true
  collocation_multipliers:
  - [0.3627607892353581, 0.0]
  - [0.10695942734074293, 0.0]
  - [0.03331179350222489, 0.0]
  - [4.32561581162887e-08, 0.0]
  arclength: 28.734616157021314
  newton_iterations: 7
- parameter: 12.727530819905155
  frequency_hz: 12.7275308199
  initial_state: [-0.025195975155036663, -1.1171342188132904, 87.97486349036778, -75.43066205359119]
  metrics:
    stroke_amplitude_deg: 67.57094855684282
    mean_lift_N: 0.04992877778168833
    mean_lift_gf: 5.091318419815975
    mean_drag_N: 0.029944594125732665
    lift_to_drag: 1.6673719995016532
    lift_coefficient: 1.2807228566020745
    aero_power_W: 0.21868809474367068
    damping_power_W: 0.0032112697625537607
    input_power_W: 0.22192294020334527
    rotation_amplitude_deg: 69.2582677820319
    alpha_midstroke_deg: 24.73166432768044
    flip_phase_deg: -22.06275441985258
    flip_duration: 0.162
    floquet_multipliers:
    - [0.31101221709325255, 0.0]
    - [0.1042065938610821, 0.0]
    - [0.005075457185511648, 0.0]
    - [3.5022126444609197e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010623370931922282}
  stable: true
  collocation_multipliers:
  - [0.31101221709325255, 0.0]
  - [0.1042065938610821, 0.0]
  - [0.005075457185511648, 0.0]
  - [3.5022126444609197e-07, 0.0]
  arclength: 28.906796581240766
  newton_iterations: 5
- parameter: 12.75847121478777
  frequency_hz: 12.7584712148
  initial_state: [-0.03606717062614277, -1.1047063032868472, 87.65774721976246, -68.7924073958174]
  metrics:
    stroke_amplitude_deg: 67.36245323877519
    mean_lift_N: 0.04985414136911302
    mean_lift_gf: 5.08370762381782
    mean_drag_N: 0.029942891203469768
    lift_to_drag: 1.664974201400296
    lift_coefficient: 1.2805034282448675
    aero_power_W: 0.21855470432752544
    damping_power_W: 0.0032239700716843065
    input_power_W: 0.22176424425026942
    rotation_amplitude_deg: 69.26446627144706
    alpha_midstroke_deg: 24.715287985974246
    flip_phase_deg: -22.090494844420114
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [0.39026849164394606, 0.0]
    - [0.10305877490532962, 0.0]
    - [2.2269923169888242e-06, 3.922983400060751e-05]
    - [2.2269923169888242e-06, -3.922983400060751e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.506977258266104e-05}
  stable: true
  collocation_multipliers:
  - [0.39026849164394606, 0.0]
  - [0.10305877490532962, 0.0]
  - [2.2269923169888242e-06, 3.922983400060751e-05]
  - [2.2269923169888242e-06, -3.922983400060751e-05]
  arclength: 29.130631132726055
  newton_iterations: 5
- parameter: 12.778234570620837
  frequency_hz: 12.7782345706
  initial_state: [-0.04285855349305287, -1.097536317677378, 87.47018933020772, -64.2956583682476]
  metrics:
    stroke_amplitude_deg: 67.23914371934177
    mean_lift_N: 0.04980738048334781
    mean_lift_gf: 5.0789393404830205
    mean_drag_N: 0.029932099145161362
    lift_to_drag: 1.664012277982828
    lift_coefficient: 1.2800301875907183
    aero_power_W: 0.21847040197231488
    damping_power_W: 0.003232401790093876
    input_power_W: 0.22169150752443678
    rotation_amplitude_deg: 69.2653976376913
    alpha_midstroke_deg: 24.67357295594845
    flip_phase_deg: -22.12832873844793
    flip_duration: 0.16100000000000003
    floquet_multipliers:
    - [0.2686813401912643, 0.0]
    - [0.09943819427640513, 0.0]
    - [0.002809962407062905, 0.0]
    - [8.465100879379716e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.0954761858548566e-05}
  stable: true
  collocation_multipliers:
  - [0.2686813401912643, 0.0]
  - [0.09943819427640513, 0.0]
  - [0.002809962407062905, 0.0]
  - [8.465100879379716e-07, 0.0]
  arclength: 29.276123591191492
  newton_iterations: 5
- parameter: 12.802608074610033
  frequency_hz: 12.8026080746
  initial_state: [-0.05120436786280876, -1.0892630152698959, 87.23855729639607, -58.258893685669726]
  metrics:
    stroke_amplitude_deg: 67.09161629385376
    mean_lift_N: 0.04974139696160988
    mean_lift_gf: 5.072210893792466
    mean_drag_N: 0.029907646918151988
    lift_to_drag: 1.6631665171698982
    lift_coefficient: 1.2790783229098737
    aero_power_W: 0.21836724898708476
    damping_power_W: 0.003244300450053506
    input_power_W: 0.2216084128845057
    rotation_amplitude_deg: 69.27061030762012
    alpha_midstroke_deg: 24.673333488846907
    flip_phase_deg: -22.201126263413645
    flip_duration: 0.16025
    floquet_multipliers:
    - [0.33523364411057693, 0.0]
    - [0.08988235631583748, 0.0]
    - [0.014145734894636166, 0.0]
    - [1.5922869789375392e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.4153581047513049e-05}
  stable: true
  collocation_multipliers:
  - [0.33523364411057693, 0.0]
  - [0.08988235631583748, 0.0]
  - [0.014145734894636166, 0.0]
  - [1.5922869789375392e-07, 0.0]
  arclength: 29.46526378719656
  newton_iterations: 4
- parameter: 12.83011956830226
  frequency_hz: 12.8301195683
  initial_state: [-0.06089281800304294, -1.0795427909764717, 86.93067591946792, -49.813697573105614]
  metrics:
    stroke_amplitude_deg: 66.92455667554867
    mean_lift_N: 0.04962062183135407
    mean_lift_gf: 5.0598952579478285
    mean_drag_N: 0.029842496562409095
    lift_to_drag: 1.6627503576178129
    lift_coefficient: 1.2768572893075736
    aero_power_W: 0.2182387457425962
    damping_power_W: 0.0032640346727694125
    input_power_W: 0.2215008461907234
    rotation_amplitude_deg: 69.28264624597901
    alpha_midstroke_deg: 24.698938653656327
    flip_phase_deg: -22.378509018416125
    flip_duration: 0.15875
    floquet_multipliers:
    - [0.9464351379410351, 0.0]
    - [0.07947443214120835, 0.02276703997765129]
    - [0.07947443214120835, -0.02276703997765129]
    - [1.1320424993841473e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.732357801140318e-06}
  stable: true
  collocation_multipliers:
  - [0.9464351379410351, 0.0]
  - [0.07947443214120835, 0.02276703997765129]
  - [0.07947443214120835, -0.02276703997765129]
  - [1.1320424993841473e-08, 0.0]
  arclength: 29.711146042003147
  newton_iterations: 5
- parameter: 13.149766499550825
  frequency_hz: 13.1497664996
  initial_state: [-0.15566089942024117, -1.080960781101527, 83.37785474093018, 62.170142775377585]
  metrics:
    stroke_amplitude_deg: 64.40954751189952
    mean_lift_N: 0.048270265006462795
    mean_lift_gf: 4.922197183183125
    mean_drag_N: 0.029432709530772025
    lift_to_drag: 1.6400211117497023
    lift_coefficient: 1.276602456201973
    aero_power_W: 0.21316573803338434
    damping_power_W: 0.0033371902479955237
    input_power_W: 0.21649675554255082
    rotation_amplitude_deg: 69.28649606077543
    alpha_midstroke_deg: 24.775050821502955
    flip_phase_deg: -22.99622360508541
    flip_duration: 0.16875
    floquet_multipliers:
    - [0.1701909370845637, 0.042042737567384095]
    - [0.1701909370845637, -0.042042737567384095]
    - [0.07842804115802228, 0.0]
    - [6.334231501520258e-08, 0.0]
    stable: true
    periodicity_residual: 0.001074025532230742
  verification: {status: verified, energy_balance_error: -2.8511923024324872e-05}
  stable: true
  collocation_multipliers:
  - [0.17681944283107787, 0.03829962619040359]
  - [0.17681944283107787, -0.03829962619040359]
  - [0.06415367243106095, 0.0]
  - [7.370363785834842e-08, 0.0]
  arclength: 30.030792973251714
  newton_iterations: 3
- parameter: 13.186662546909835
  frequency_hz: 13.1866625469
  initial_state: [-0.16573337491667625, -1.0919522052042332, 83.00931831557749, 75.6818055281141]
  metrics:
    stroke_amplitude_deg: 64.11094916193753
    mean_lift_N: 0.048139211352083
    mean_lift_gf: 4.908833429569017
    mean_drag_N: 0.029419704927697545
    lift_to_drag: 1.6362914403931275
    lift_coefficient: 1.277842545852983
    aero_power_W: 0.21237542719633407
    damping_power_W: 0.0033395197266478703
    input_power_W: 0.215714920027822
    rotation_amplitude_deg: 69.2804161244173
    alpha_midstroke_deg: 24.784830911988216
    flip_phase_deg: -22.92416834805734
    flip_duration: 0.17025
    floquet_multipliers:
    - [0.16832105567839162, 0.010683479159828055]
    - [0.16832105567839162, -0.010683479159828055]
    - [0.011698873443773048, 0.0]
    - [5.055596748150879e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.246791827535662e-07}
  stable: true
  collocation_multipliers:
  - [0.16832105567839162, 0.010683479159828055]
  - [0.16832105567839162, -0.010683479159828055]
  - [0.011698873443773048, 0.0]
  - [5.055596748150879e-07, 0.0]
  arclength: 30.238563478563282
  newton_iterations: 4
- parameter: 13.236368184471145
  frequency_hz: 13.2363681845
  initial_state: [-0.17906980821106977, -1.110179127878762, 82.51882019354613, 94.69561220772317]
  metrics:
    stroke_amplitude_deg: 63.7094202193482
    mean_lift_N: 0.04794911906508176
    mean_lift_gf: 4.889449410867295
    mean_drag_N: 0.029391886708287487
    lift_to_drag: 1.631372614523646
    lift_coefficient: 1.2792287752519862
    aero_power_W: 0.2112611986801644
    damping_power_W: 0.0033438202264308233
    input_power_W: 0.21461709074502333
    rotation_amplitude_deg: 69.27031199856967
    alpha_midstroke_deg: 24.826707244948246
    flip_phase_deg: -22.84136490119843
    flip_duration: 0.1715
    floquet_multipliers:
    - [0.1728225392040848, 0.026948327370234622]
    - [0.1728225392040848, -0.026948327370234622]
    - [0.062440402310322454, 0.0]
    - [9.596346877914142e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.62482623643507e-05}
  stable: true
  collocation_multipliers:
  - [0.1728225392040848, 0.026948327370234622]
  - [0.1728225392040848, -0.026948327370234622]
  - [0.062440402310322454, 0.0]
  - [9.596346877914142e-08, 0.0]
  arclength: 30.50866513546832
  newton_iterations: 5
- parameter: 13.265440581734945
  frequency_hz: 13.2654405817
  initial_state: [-0.18694063339910627, -1.1237470423058242, 82.19264155577407, 107.11052847247417]
  metrics:
    stroke_amplitude_deg: 63.453804107803435
    mean_lift_N: 0.04780724880390433
    mean_lift_gf: 4.874982670321091
    mean_drag_N: 0.029369440982406743
    lift_to_drag: 1.6277888582401836
    lift_coefficient: 1.2801110267046858
    aero_power_W: 0.21051854806049108
    damping_power_W: 0.003347733100567533
    input_power_W: 0.2138533434813794
    rotation_amplitude_deg: 69.26738137117876
    alpha_midstroke_deg: 24.828731856879806
    flip_phase_deg: -22.79503461910773
    flip_duration: 0.17175
    floquet_multipliers:
    - [0.15331899538972046, 0.0017895367632648513]
    - [0.15331899538972046, -0.0017895367632648513]
    - [0.003293550416590282, 0.0]
    - [2.549725672405373e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.049790697022098e-05}
  stable: true
  collocation_multipliers:
  - [0.15331899538972046, 0.0017895367632648513]
  - [0.15331899538972046, -0.0017895367632648513]
  - [0.003293550416590282, 0.0]
  - [2.549725672405373e-06, 0.0]
  arclength: 30.684231212456595
  newton_iterations: 4
- parameter: 13.304829345246077
  frequency_hz: 13.3048293452
  initial_state: [-0.19729653982533613, -1.1438722255763973, 81.90614276664924, 118.82926812329703]
  metrics:
    stroke_amplitude_deg: 63.13425089162245
    mean_lift_N: 0.04762656750855153
    mean_lift_gf: 4.85655830569578
    mean_drag_N: 0.029323223182739045
    lift_to_drag: 1.624192784393042
    lift_coefficient: 1.2805990442029365
    aero_power_W: 0.20955636631068117
    damping_power_W: 0.0033542979835091665
    input_power_W: 0.21290991290112382
    rotation_amplitude_deg: 69.26180190609703
    alpha_midstroke_deg: 24.788040644423692
    flip_phase_deg: -22.768617108952736
    flip_duration: 0.17175
    floquet_multipliers:
    - [0.29312482519191563, 0.0]
    - [0.14335734271900522, 0.0]
    - [0.01471193670658172, 0.0]
    - [3.299233456390328e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.529159616271162e-06}
  stable: true
  collocation_multipliers:
  - [0.29312482519191563, 0.0]
  - [0.14335734271900522, 0.0]
  - [0.01471193670658172, 0.0]
  - [3.299233456390328e-07, 0.0]
  arclength: 30.912467112541353
  newton_iterations: 5
- parameter: 13.3275081119192
  frequency_hz: 13.3275081119
  initial_state: [-0.20338939840991313, -1.156520552974264, 82.08195094930015, 106.16242469174844]
  metrics:
    stroke_amplitude_deg: 62.94147048502808
    mean_lift_N: 0.04749891589790317
    mean_lift_gf: 4.843541463996693
    mean_drag_N: 0.029287286479936434
    lift_to_drag: 1.6218271341198784
    lift_coefficient: 1.2806327017384294
    aero_power_W: 0.20895715436178242
    damping_power_W: 0.0033599938689840075
    input_power_W: 0.21230636411550802
    rotation_amplitude_deg: 69.26009612229305
    alpha_midstroke_deg: 24.84225517595002
    flip_phase_deg: -22.772845070953263
    flip_duration: 0.1715
    floquet_multipliers:
    - [0.4358359932126251, 0.0]
    - [0.13587653983100084, 0.0]
    - [0.006515664874636761, 0.0]
    - [5.285362434308352e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.079506355513052e-05}
  stable: true
  collocation_multipliers:
  - [0.4358359932126251, 0.0]
  - [0.13587653983100084, 0.0]
  - [0.006515664874636761, 0.0]
  - [5.285362434308352e-07, 0.0]
  arclength: 31.060820447596445
  newton_iterations: 5
- parameter: 13.356793038016473
  frequency_hz: 13.356793038
  initial_state: [-0.21136516436809744, -1.1694514575176487, 82.7209315430067, 61.494102174482265]
  metrics:
    stroke_amplitude_deg: 62.694211503154044
    mean_lift_N: 0.04731675863552172
    mean_lift_gf: 4.824966592620489
    mean_drag_N: 0.02922434060902812
    lift_to_drag: 1.6190872967345722
    lift_coefficient: 1.2801718545364138
    aero_power_W: 0.20816414466181765
    damping_power_W: 0.0033698111730352566
    input_power_W: 0.2115135009847819
    rotation_amplitude_deg: 69.25866276619352
    alpha_midstroke_deg: 24.844460948506526
    flip_phase_deg: -22.814813401968657
    flip_duration: 0.17049999999999998
    floquet_multipliers:
    - [0.29844864736695653, 0.0]
    - [0.11926878900851426, 0.0]
    - [0.0007704400109425614, 0.0]
    - [8.752180882898427e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.670706586475456e-05}
  stable: true
  collocation_multipliers:
  - [0.29844864736695653, 0.0]
  - [0.11926878900851426, 0.0]
  - [0.0007704400109425614, 0.0]
  - [8.752180882898427e-06, 0.0]
  arclength: 31.253679783168064
  newton_iterations: 6
- parameter: 13.381959733733426
  frequency_hz: 13.3819597337
  initial_state: [-0.21840575283069827, -1.1739360887410741, 83.52612764941411, 1.2743487250916206]
  metrics:
    stroke_amplitude_deg: 62.48725266721982
    mean_lift_N: 0.04713697530319583
    mean_lift_gf: 4.806633794740898
    mean_drag_N: 0.029146221582243
    lift_to_drag: 1.617258524237443
    lift_coefficient: 1.2789453383262153
    aero_power_W: 0.20747656664811442
    damping_power_W: 0.0033818673852417424
    input_power_W: 0.21083667468652365
    rotation_amplitude_deg: 69.26292284194409
    alpha_midstroke_deg: 24.880607415881112
    flip_phase_deg: -22.910262819337813
    flip_duration: 0.169
    floquet_multipliers:
    - [0.39588444202929196, 0.0]
    - [0.09495361527269486, 0.0]
    - [0.027999536033463477, 0.0]
    - [2.4272041294638515e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010320475251696044}
  stable: true
  collocation_multipliers:
  - [0.39588444202929196, 0.0]
  - [0.09495361527269486, 0.0]
  - [0.027999536033463477, 0.0]
  - [2.4272041294638515e-07, 0.0]
  arclength: 31.446539118739683
  newton_iterations: 4
- parameter: 13.41071615052147
  frequency_hz: 13.4107161505
  initial_state: [-0.2268060588438377, -1.1666634901261295, 84.54158800603408, -78.73980798070285]
  metrics:
    stroke_amplitude_deg: 62.273209840844345
    mean_lift_N: 0.04689315355490643
    mean_lift_gf: 4.781770895760166
    mean_drag_N: 0.02900435674141635
    lift_to_drag: 1.6167624047992084
    lift_coefficient: 1.275603102181474
    aero_power_W: 0.20672329829140035
    damping_power_W: 0.0034025840771741258
    input_power_W: 0.21013850722232147
    rotation_amplitude_deg: 69.26837124172849
    alpha_midstroke_deg: 24.454043068725287
    flip_phase_deg: -23.156387887884698
    flip_duration: 0.16599999999999998
    floquet_multipliers:
    - [0.6044405098721884, 0.0]
    - [0.07756789608904809, 0.05982939561360926]
    - [0.07756789608904809, -0.05982939561360926]
    - [4.816698599396257e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.007872575985479e-05}
  stable: true
  collocation_multipliers:
  - [0.6044405098721884, 0.0]
  - [0.07756789608904809, 0.05982939561360926]
  - [0.07756789608904809, -0.05982939561360926]
  - [4.816698599396257e-08, 0.0]
  arclength: 31.697256254982786
  newton_iterations: 6
- parameter: 13.415429113332113
  frequency_hz: 13.4154291133
  initial_state: [-0.228963360635247, -1.1589813802425872, 84.89162799216997, -107.28866893742136]
  metrics:
    stroke_amplitude_deg: 62.228755113910154
    mean_lift_N: 0.04674588283644188
    mean_lift_gf: 4.766753461828644
    mean_drag_N: 0.02890014279321876
    lift_to_drag: 1.617496604460048
    lift_coefficient: 1.2725198738036063
    aero_power_W: 0.20655420145657505
    damping_power_W: 0.003419353984592221
    input_power_W: 0.2099619771911068
    rotation_amplitude_deg: 69.28240976707501
    alpha_midstroke_deg: 24.37040360365796
    flip_phase_deg: -23.403423218182127
    flip_duration: 0.164
    floquet_multipliers:
    - [0.09005231328825641, 0.18204340388186466]
    - [0.09005231328825641, -0.18204340388186466]
    - [0.17853124384688318, 0.0]
    - [3.895593445272355e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.514450861709997e-05}
  stable: true
  collocation_multipliers:
  - [0.09005231328825641, 0.18204340388186466]
  - [0.09005231328825641, -0.18204340388186466]
  - [0.17853124384688318, 0.0]
  - [3.895593445272355e-08, 0.0]
  arclength: 31.822614823104338
  newton_iterations: 4
- parameter: 13.578395251890132
  frequency_hz: 13.5783952519
  initial_state: [-0.2670364130928145, -1.0441592053803863, 82.37593601654801, -120.20506448153137]
  metrics:
    stroke_amplitude_deg: 60.627932790957374
    mean_lift_N: 0.04535130653486765
    mean_lift_gf: 4.624546255333641
    mean_drag_N: 0.028277268515014095
    lift_to_drag: 1.6038078964659521
    lift_coefficient: 1.2695796739120793
    aero_power_W: 0.2009861639871646
    damping_power_W: 0.0034453904663415847
    input_power_W: 0.20443489766549297
    rotation_amplitude_deg: 69.27704035076049
    alpha_midstroke_deg: 24.463600847932536
    flip_phase_deg: -24.260247921652994
    flip_duration: 0.17225
    floquet_multipliers:
    - [0.1636235772552414, 0.10575316141100537]
    - [0.1636235772552414, -0.10575316141100537]
    - [0.13585310511186505, 0.0]
    - [9.646749249484236e-08, 0.0]
    stable: true
    periodicity_residual: 9.852945975404773e-05
  verification: {status: verified, energy_balance_error: 1.635343096979806e-05}
  stable: true
  collocation_multipliers:
  - [0.15847557399328177, 0.1175275990244774]
  - [0.15847557399328177, -0.1175275990244774]
  - [0.15130808711230334, 0.0]
  - [8.543807226037321e-08, 0.0]
  arclength: 31.985580961662357
  newton_iterations: 2
- parameter: 13.625207759535783
  frequency_hz: 13.6252077595
  initial_state: [-0.2769453586601607, -1.0244676475787124, 81.61129602750248, -114.80237711106585]
  metrics:
    stroke_amplitude_deg: 60.1752583829505
    mean_lift_N: 0.04510982448885277
    mean_lift_gf: 4.599921939587196
    mean_drag_N: 0.028249415148393672
    lift_to_drag: 1.5968410054470745
    lift_coefficient: 1.2730970583533678
    aero_power_W: 0.19933101818338755
    damping_power_W: 0.003436654060579236
    input_power_W: 0.2027675087134745
    rotation_amplitude_deg: 69.25771230633386
    alpha_midstroke_deg: 24.386616120759072
    flip_phase_deg: -24.07672657351544
    flip_duration: 0.17650000000000002
    floquet_multipliers:
    - [0.3963435856925264, 0.0]
    - [0.14161927674963198, 0.1298683037193091]
    - [0.14161927674963198, -0.1298683037193091]
    - [3.813076168143792e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.064925852298025e-07}
  stable: true
  collocation_multipliers:
  - [0.3963435856925264, 0.0]
  - [0.14161927674963198, 0.1298683037193091]
  - [0.14161927674963198, -0.1298683037193091]
  - [3.813076168143792e-08, 0.0]
  arclength: 32.19743694178778
  newton_iterations: 5
- parameter: 13.655541160978068
  frequency_hz: 13.655541161
  initial_state: [-0.2832836524801815, -1.0119605094434199, 81.10324856076605, -110.98890432962381]
  metrics:
    stroke_amplitude_deg: 59.88055374321699
    mean_lift_N: 0.04494401356468888
    mean_lift_gf: 4.583013930821318
    mean_drag_N: 0.028225513911440663
    lift_to_drag: 1.5923186981007171
    lift_coefficient: 1.2752489574886163
    aero_power_W: 0.198228312197254
    damping_power_W: 0.0034316639786342927
    input_power_W: 0.201658370173191
    rotation_amplitude_deg: 69.24290251065098
    alpha_midstroke_deg: 24.424973299940454
    flip_phase_deg: -23.962663081447204
    flip_duration: 0.17925000000000002
    floquet_multipliers:
    - [0.2094265575026069, 0.0]
    - [0.15231279991579721, 0.12321489225304141]
    - [0.15231279991579721, -0.12321489225304141]
    - [6.914076238245263e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.96397737385832e-06}
  stable: true
  collocation_multipliers:
  - [0.2094265575026069, 0.0]
  - [0.15231279991579721, 0.12321489225304141]
  - [0.15231279991579721, -0.12321489225304141]
  - [6.914076238245263e-08, 0.0]
  arclength: 32.33514332886931
  newton_iterations: 4
- parameter: 13.694604729257774
  frequency_hz: 13.6946047293
  initial_state: [-0.2912354021716323, -0.9967440065072334, 80.44885442387675, -105.81442054644641]
  metrics:
    stroke_amplitude_deg: 59.500171468689445
    mean_lift_N: 0.04472494152598807
    mean_lift_gf: 4.560674799853984
    mean_drag_N: 0.028192182430045988
    lift_to_drag: 1.5864306226367986
    lift_coefficient: 1.2779884085939495
    aero_power_W: 0.19679305061666064
    damping_power_W: 0.0034258113244601636
    input_power_W: 0.20020726059819277
    rotation_amplitude_deg: 69.22879683537263
    alpha_midstroke_deg: 24.429139972848105
    flip_phase_deg: -23.814974683688924
    flip_duration: 0.18250000000000002
    floquet_multipliers:
    - [0.15745511720182326, 0.12487575964152677]
    - [0.15745511720182326, -0.12487575964152677]
    - [0.14896744751216495, 0.0]
    - [1.0591906481081139e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.79466643385737e-05}
  stable: true
  collocation_multipliers:
  - [0.15745511720182326, 0.12487575964152677]
  - [0.15745511720182326, -0.12487575964152677]
  - [0.14896744751216495, 0.0]
  - [1.0591906481081139e-07, 0.0]
  arclength: 32.51416163207529
  newton_iterations: 4
- parameter: 13.745429393492499
  frequency_hz: 13.7454293935
  initial_state: [-0.30149246776617583, -0.9774671641566934, 79.58563306464262, -98.3867209166496]
  metrics:
    stroke_amplitude_deg: 59.013963013144256
    mean_lift_N: 0.044423991906432224
    mean_lift_gf: 4.529986479218921
    mean_drag_N: 0.0281306388436965
    lift_to_drag: 1.57920309429399
    lift_coefficient: 1.2808668019230836
    aero_power_W: 0.19489403434191982
    damping_power_W: 0.0034204578631716826
    input_power_W: 0.1983096811707481
    rotation_amplitude_deg: 69.2073381451392
    alpha_midstroke_deg: 24.412294748132076
    flip_phase_deg: -23.654522419433558
    flip_duration: 0.18500000000000003
    floquet_multipliers:
    - [0.1573744128688131, 0.12233272975105387]
    - [0.1573744128688131, -0.12233272975105387]
    - [0.1745321152873238, 0.0]
    - [1.0157506079959291e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.426020915873493e-05}
  stable: true
  collocation_multipliers:
  - [0.1573744128688131, 0.12233272975105387]
  - [0.1573744128688131, -0.12233272975105387]
  - [0.1745321152873238, 0.0]
  - [1.0157506079959291e-07, 0.0]
  arclength: 32.74688542624307
  newton_iterations: 6
- parameter: 13.769333695673659
  frequency_hz: 13.7693336957
  initial_state: [-0.3062126408224433, -0.9687891284130759, 79.17010056355896, -94.66094412059186]
  metrics:
    stroke_amplitude_deg: 58.78182806710078
    mean_lift_N: 0.04427387067536534
    mean_lift_gf: 4.514678373895809
    mean_drag_N: 0.0280980714610508
    lift_to_drag: 1.575690727982425
    lift_coefficient: 1.2821771616357909
    aero_power_W: 0.19397888080333148
    damping_power_W: 0.003418711606446521
    input_power_W: 0.19738708850085845
    rotation_amplitude_deg: 69.20017920506592
    alpha_midstroke_deg: 24.440844005317388
    flip_phase_deg: -23.582040944611723
    flip_duration: 0.18575
    floquet_multipliers:
    - [0.17000094368267277, 0.09153780736308438]
    - [0.17000094368267277, -0.09153780736308438]
    - [0.059375600687804855, 0.0]
    - [3.3807300686207144e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.321477204674591e-05}
  stable: true
  collocation_multipliers:
  - [0.17000094368267277, 0.09153780736308438]
  - [0.17000094368267277, -0.09153780736308438]
  - [0.059375600687804855, 0.0]
  - [3.3807300686207144e-07, 0.0]
  arclength: 32.86324732332696
  newton_iterations: 4
- parameter: 13.799458731622027
  frequency_hz: 13.7994587316
  initial_state: [-0.3121493623699761, -0.9581345936002558, 78.649018289731, -89.665107470166]
  metrics:
    stroke_amplitude_deg: 58.49703074037457
    mean_lift_N: 0.0440806902869946
    mean_lift_gf: 4.494979456490708
    mean_drag_N: 0.028047469662069203
    lift_to_drag: 1.571645885283134
    lift_coefficient: 1.2834212018338849
    aero_power_W: 0.19282702460365392
    damping_power_W: 0.0034177043056632843
    input_power_W: 0.1962402128965847
    rotation_amplitude_deg: 69.18946686172137
    alpha_midstroke_deg: 24.406070121201182
    flip_phase_deg: -23.51108759941999
    flip_duration: 0.18625
    floquet_multipliers:
    - [0.16156798448417659, 0.13153733888837066]
    - [0.16156798448417659, -0.13153733888837066]
    - [0.14640136691201727, 0.0]
    - [1.242675463957343e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.3012677503003778e-05}
  stable: true
  collocation_multipliers:
  - [0.16156798448417659, 0.13153733888837066]
  - [0.16156798448417659, -0.13153733888837066]
  - [0.14640136691201727, 0.0]
  - [1.242675463957343e-07, 0.0]
  arclength: 33.014517789536015
  newton_iterations: 4
- parameter: 13.839630241309266
  frequency_hz: 13.8396302413
  initial_state: [-0.3199753664682615, -0.9441245485098355, 77.92277721759176, -82.42762428906138]
  metrics:
    stroke_amplitude_deg: 58.10832191663998
    mean_lift_N: 0.04379834481041395
    mean_lift_gf: 4.46618823047768
    mean_drag_N: 0.0279691209634636
    lift_to_drag: 1.5659535695679623
    lift_coefficient: 1.2848269206737155
    aero_power_W: 0.1912366983410083
    damping_power_W: 0.003418571506284705
    input_power_W: 0.19464108327074325
    rotation_amplitude_deg: 69.17765074397926
    alpha_midstroke_deg: 24.468606830806124
    flip_phase_deg: -23.43468486296362
    flip_duration: 0.18600000000000003
    floquet_multipliers:
    - [0.17919329642208942, 0.11871982968814179]
    - [0.17919329642208942, -0.11871982968814179]
    - [0.05828676949394698, 0.0]
    - [3.2359075883860264e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.288582816817674e-05}
  stable: true
  collocation_multipliers:
  - [0.17919329642208942, 0.11871982968814179]
  - [0.17919329642208942, -0.11871982968814179]
  - [0.05828676949394698, 0.0]
  - [3.2359075883860264e-07, 0.0]
  arclength: 33.21116939560779
  newton_iterations: 6
- parameter: 13.857856159640956
  frequency_hz: 13.8578561596
  initial_state: [-0.32348439721985794, -0.9380553791196921, 77.59252584401123, -78.9236176741911]
  metrics:
    stroke_amplitude_deg: 57.93339370635272
    mean_lift_N: 0.04366414581237166
    mean_lift_gf: 4.452503741070769
    mean_drag_N: 0.02792761358134087
    lift_to_drag: 1.56347572216284
    lift_coefficient: 1.285249671310777
    aero_power_W: 0.19050710680009553
    damping_power_W: 0.0034198783067704024
    input_power_W: 0.19391156415864239
    rotation_amplitude_deg: 69.17362347300842
    alpha_midstroke_deg: 24.522917278260543
    flip_phase_deg: -23.41274094816087
    flip_duration: 0.18550000000000003
    floquet_multipliers:
    - [0.1965646927849506, 0.10325564719501128]
    - [0.1965646927849506, -0.10325564719501128]
    - [0.02064151435028773, 0.0]
    - [8.543372788701711e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.952567599799124e-05}
  stable: true
  collocation_multipliers:
  - [0.1965646927849506, 0.10325564719501128]
  - [0.1965646927849506, -0.10325564719501128]
  - [0.02064151435028773, 0.0]
  - [8.543372788701711e-07, 0.0]
  arclength: 33.309495198643674
  newton_iterations: 4
- parameter: 13.88101023209428
  frequency_hz: 13.8810102321
  initial_state: [-0.3279463899508782, -0.9307390518443471, 77.18624909667797, -74.24378784331084]
  metrics:
    stroke_amplitude_deg: 57.722154808385454
    mean_lift_N: 0.04349510878800092
    mean_lift_gf: 4.43526676163633
    mean_drag_N: 0.027866435988277004
    lift_to_drag: 1.5608421832737658
    lift_coefficient: 1.2853629381013327
    aero_power_W: 0.18959740242567885
    damping_power_W: 0.003422435774917974
    input_power_W: 0.193022250640618
    rotation_amplitude_deg: 69.16497598183584
    alpha_midstroke_deg: 24.47961135699746
    flip_phase_deg: -23.407185266026488
    flip_duration: 0.18475
    floquet_multipliers:
    - [0.2081798091484781, 0.10451227598902102]
    - [0.2081798091484781, -0.10451227598902102]
    - [0.01847312141754187, 0.0]
    - [9.70962023020527e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2498248327212e-05}
  stable: true
  collocation_multipliers:
  - [0.2081798091484781, 0.10451227598902102]
  - [0.2081798091484781, -0.10451227598902102]
  - [0.01847312141754187, 0.0]
  - [9.70962023020527e-07, 0.0]
  arclength: 33.43731874259033
  newton_iterations: 4
- parameter: 13.90883724829118
  frequency_hz: 13.9088372483
  initial_state: [-0.33336454875650023, -0.921074192726096, 76.634000896142, -67.78852973070829]
  metrics:
    stroke_amplitude_deg: 57.44601372473434
    mean_lift_N: 0.043247182474061514
    mean_lift_gf: 4.409985313441544
    mean_drag_N: 0.027776143796571992
    lift_to_drag: 1.556990156401728
    lift_coefficient: 1.2851947532903358
    aero_power_W: 0.18841830840838358
    damping_power_W: 0.003429397326375669
    input_power_W: 0.1918266080124367
    rotation_amplitude_deg: 69.16236647919442
    alpha_midstroke_deg: 24.455812322278543
    flip_phase_deg: -23.43297348783805
    flip_duration: 0.18325000000000002
    floquet_multipliers:
    - [0.14263315768691348, 0.04504393158780781]
    - [0.14263315768691348, -0.04504393158780781]
    - [-2.1062320404148223e-05, 0.00021114923781021913]
    - [-2.1062320404148223e-05, -0.00021114923781021913]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010998329450304675}
  stable: true
  collocation_multipliers:
  - [0.14263315768691348, 0.04504393158780781]
  - [0.14263315768691348, -0.04504393158780781]
  - [-2.1062320404148223e-05, 0.00021114923781021913]
  - [-2.1062320404148223e-05, -0.00021114923781021913]
  arclength: 33.603489349720974
  newton_iterations: 6
- parameter: 13.93520300849877
  frequency_hz: 13.9352030085
  initial_state: [-0.33849475202211304, -0.9132308731280292, 76.1669770222513, -61.26537535382411]
  metrics:
    stroke_amplitude_deg: 57.21776580877868
    mean_lift_N: 0.04302626655917884
    mean_lift_gf: 4.387458159430472
    mean_drag_N: 0.027672184272987732
    lift_to_drag: 1.5548561737925053
    lift_coefficient: 1.2839787705846477
    aero_power_W: 0.18737448957424138
    damping_power_W: 0.0034373877401696275
    input_power_W: 0.19082837898140262
    rotation_amplitude_deg: 69.15895636454377
    alpha_midstroke_deg: 24.498223878003085
    flip_phase_deg: -23.512375869082128
    flip_duration: 0.18125
    floquet_multipliers:
    - [0.6203254367798992, 0.0]
    - [0.13073194307819014, 0.0]
    - [0.009395979963268318, 0.0]
    - [1.4466343317993477e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.64738624291182e-05}
  stable: true
  collocation_multipliers:
  - [0.6203254367798992, 0.0]
  - [0.13073194307819014, 0.0]
  - [0.009395979963268318, 0.0]
  - [1.4466343317993477e-06, 0.0]
  arclength: 33.76965995685162
  newton_iterations: 4
- parameter: 14.151224797768611
  frequency_hz: 14.1512247978
  initial_state: [-0.36807451125530233, -0.8801827786571104, 71.866857830585, 12.61670824620753]
  metrics:
    stroke_amplitude_deg: 54.92107378322405
    mean_lift_N: 0.04053225653495314
    mean_lift_gf: 4.13313991372723
    mean_drag_N: 0.02644507476066629
    lift_to_drag: 1.5326958574244516
    lift_coefficient: 1.2730552567136124
    aero_power_W: 0.17778936305394105
    damping_power_W: 0.0034854499971017955
    input_power_W: 0.18125965572051428
    rotation_amplitude_deg: 69.15363608677235
    alpha_midstroke_deg: 24.533013605246765
    flip_phase_deg: -25.274623417086772
    flip_duration: 0.19050000000000003
    floquet_multipliers:
    - [0.14549508937377767, 0.16573725794571065]
    - [0.14549508937377767, -0.16573725794571065]
    - [0.15419996500564848, 0.0]
    - [3.3694793933334897e-07, 0.0]
    stable: true
    periodicity_residual: 0.00047943448433810553
  verification: {status: verified, energy_balance_error: -8.36221963917868e-05}
  stable: true
  collocation_multipliers:
  - [0.4060818085196433, 0.0]
  - [0.1132284806064139, 0.0]
  - [0.017504408644457008, 0.0]
  - [3.228029796360197e-06, 0.0]
  arclength: 33.985681746121465
  newton_iterations: 3
- parameter: 14.248086811170278
  frequency_hz: 14.2480868112
  initial_state: [-0.37885982409172814, -0.884875759892587, 70.24871244053618, 30.805423379283344]
  metrics:
    stroke_amplitude_deg: 53.93619692660981
    mean_lift_N: 0.03991409148137026
    mean_lift_gf: 4.070104620983747
    mean_drag_N: 0.02632937414838636
    lift_to_drag: 1.5159529146581125
    lift_coefficient: 1.2822274580379887
    aero_power_W: 0.1736251330652445
    damping_power_W: 0.0034542742524512936
    input_power_W: 0.17708446277914133
    rotation_amplitude_deg: 69.0998705816323
    alpha_midstroke_deg: 24.58532763467637
    flip_phase_deg: -24.82071214137568
    flip_duration: 0.20600000000000002
    floquet_multipliers:
    - [0.19693149225803286, 0.08675787004230644]
    - [0.19693149225803286, -0.08675787004230644]
    - [0.04581519764396535, 0.0]
    - [1.4563783058494677e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.854830608065852e-05}
  stable: true
  collocation_multipliers:
  - [0.19693149225803286, 0.08675787004230644]
  - [0.19693149225803286, -0.08675787004230644]
  - [0.04581519764396535, 0.0]
  - [1.4563783058494677e-06, 0.0]
  arclength: 34.26651007217226
  newton_iterations: 7
- parameter: 14.296043154270093
  frequency_hz: 14.2960431543
  initial_state: [-0.3839193994033008, -0.8888803467143199, 69.44138837175005, 40.16469503102647]
  metrics:
    stroke_amplitude_deg: 53.449938420734355
    mean_lift_N: 0.03958945528174461
    mean_lift_gf: 4.0370009413759655
    mean_drag_N: 0.026259603849888125
    lift_to_drag: 1.5076181464143936
    lift_coefficient: 1.2863702219554662
    aero_power_W: 0.17153808929445077
    damping_power_W: 0.0034412191301000797
    input_power_W: 0.1749864285987139
    rotation_amplitude_deg: 69.07509606315105
    alpha_midstroke_deg: 24.64114171547374
    flip_phase_deg: -24.609012243839015
    flip_duration: 0.20975000000000002
    floquet_multipliers:
    - [0.15758381517591996, 0.13485854702496028]
    - [0.15758381517591996, -0.13485854702496028]
    - [0.08737630526301575, 0.0]
    - [8.631452951589588e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.068986503739517e-05}
  stable: true
  collocation_multipliers:
  - [0.15758381517591996, 0.13485854702496028]
  - [0.15758381517591996, -0.13485854702496028]
  - [0.08737630526301575, 0.0]
  - [8.631452951589588e-07, 0.0]
  arclength: 34.43500706780274
  newton_iterations: 5
- parameter: 14.325230090766377
  frequency_hz: 14.3252300908
  initial_state: [-0.38690546409888377, -0.8918859664739351, 68.9456007586843, 46.02181853462366]
  metrics:
    stroke_amplitude_deg: 53.15307299846167
    mean_lift_N: 0.039383994467059445
    mean_lift_gf: 4.016049768989354
    mean_drag_N: 0.02621234919814023
    lift_to_drag: 1.5024977032525473
    lift_coefficient: 1.2887609384878551
    aero_power_W: 0.17025332690307993
    damping_power_W: 0.003434165411430554
    input_power_W: 0.17369315361306262
    rotation_amplitude_deg: 69.05871480833305
    alpha_midstroke_deg: 24.63008908383217
    flip_phase_deg: -24.48583289707351
    flip_duration: 0.21050000000000002
    floquet_multipliers:
    - [0.1385152499929297, 0.1797849706343506]
    - [0.1385152499929297, -0.1797849706343506]
    - [0.09999227275593375, 0.0]
    - [7.018984060567345e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.2593677035471446e-05}
  stable: true
  collocation_multipliers:
  - [0.1385152499929297, 0.1797849706343506]
  - [0.1385152499929297, -0.1797849706343506]
  - [0.09999227275593375, 0.0]
  - [7.018984060567345e-07, 0.0]
  arclength: 34.54453011496255
  newton_iterations: 4
- parameter: 14.362806077043496
  frequency_hz: 14.362806077
  initial_state: [-0.3906155732260542, -0.8963578190174857, 68.29478920537052, 53.81404545737917]
  metrics:
    stroke_amplitude_deg: 52.76503163259711
    mean_lift_N: 0.039104783594952855
    mean_lift_gf: 3.987578183676674
    mean_drag_N: 0.026147107692079015
    lift_to_drag: 1.4955682309290075
    lift_coefficient: 1.291729145609413
    aero_power_W: 0.16857167790829358
    damping_power_W: 0.003426333781744651
    input_power_W: 0.17198917905020106
    rotation_amplitude_deg: 69.03953471781962
    alpha_midstroke_deg: 24.617760389742493
    flip_phase_deg: -24.333192713365147
    flip_duration: 0.21075
    floquet_multipliers:
    - [0.14420118485210348, 0.16931937528170674]
    - [0.14420118485210348, -0.16931937528170674]
    - [0.10148697207427144, 0.0]
    - [7.645471468178058e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.135578811384174e-05}
  stable: true
  collocation_multipliers:
  - [0.14420118485210348, 0.16931937528170674]
  - [0.14420118485210348, -0.16931937528170674]
  - [0.10148697207427144, 0.0]
  - [7.645471468178058e-07, 0.0]
  arclength: 34.6869100762703
  newton_iterations: 4
- parameter: 14.411430291145914
  frequency_hz: 14.4114302911
  initial_state: [-0.3954095176594737, -0.9039610076406652, 67.47263303495801, 64.53983853935878]
  metrics:
    stroke_amplitude_deg: 52.27783770532907
    mean_lift_N: 0.03873584541553608
    mean_lift_gf: 3.94995695936289
    mean_drag_N: 0.02604401679166035
    lift_to_drag: 1.4873222408587845
    lift_coefficient: 1.2947210442188517
    aero_power_W: 0.16641038841716077
    damping_power_W: 0.0034194408678450035
    input_power_W: 0.16981425998449445
    rotation_amplitude_deg: 69.02104665130565
    alpha_midstroke_deg: 24.68558594289559
    flip_phase_deg: -24.176076725539193
    flip_duration: 0.20950000000000002
    floquet_multipliers:
    - [0.15328953712671128, 0.15961201493095298]
    - [0.15328953712671128, -0.15961201493095298]
    - [0.05341697775702645, 0.0]
    - [1.659457782185742e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.168429384400522e-05}
  stable: true
  collocation_multipliers:
  - [0.15328953712671128, 0.15961201493095298]
  - [0.15328953712671128, -0.15961201493095298]
  - [0.05341697775702645, 0.0]
  - [1.659457782185742e-06, 0.0]
  arclength: 34.872004025970384
  newton_iterations: 6
- parameter: 14.433965382709257
  frequency_hz: 14.4339653827
  initial_state: [-0.39762577959741213, -0.9082643349891945, 67.10273155500349, 69.75159848134909]
  metrics:
    stroke_amplitude_deg: 52.05876229620174
    mean_lift_N: 0.038563051596811046
    mean_lift_gf: 3.932336893517261
    mean_drag_N: 0.02598840159620082
    lift_to_drag: 1.4838562292514552
    lift_coefficient: 1.2957611925351729
    aero_power_W: 0.16540940746188304
    damping_power_W: 0.0034170716654678083
    input_power_W: 0.1688233397393054
    rotation_amplitude_deg: 69.00949770043198
    alpha_midstroke_deg: 24.684221625329226
    flip_phase_deg: -24.119610252467925
    flip_duration: 0.2085
    floquet_multipliers:
    - [0.13917058388346154, 0.19145671683081109]
    - [0.13917058388346154, -0.19145671683081109]
    - [0.07633794657125254, 0.0]
    - [1.0663307327348987e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.859569921010223e-05}
  stable: true
  collocation_multipliers:
  - [0.13917058388346154, 0.19145671683081109]
  - [0.13917058388346154, -0.19145671683081109]
  - [0.07633794657125254, 0.0]
  - [1.0663307327348987e-06, 0.0]
  arclength: 34.96455100082042
  newton_iterations: 3
- parameter: 14.462775168554627
  frequency_hz: 14.4627751686
  initial_state: [-0.40041210938438393, -0.9144572236388362, 66.62322300443705, 76.81282425365438]
  metrics:
    stroke_amplitude_deg: 51.77549132032261
    mean_lift_N: 0.03832879732982346
    mean_lift_gf: 3.9084496061166103
    mean_drag_N: 0.025912162459745182
    lift_to_drag: 1.4791817313343743
    lift_coefficient: 1.2968389205600621
    aero_power_W: 0.16411684348088787
    damping_power_W: 0.003415852206793524
    input_power_W: 0.1675292874872769
    rotation_amplitude_deg: 68.99918034753824
    alpha_midstroke_deg: 24.649101885757787
    flip_phase_deg: -24.062790091896662
    flip_duration: 0.20700000000000002
    floquet_multipliers:
    - [0.16529207504083288, 0.11393031757229011]
    - [0.16529207504083288, -0.11393031757229011]
    - [0.015366440425387954, 0.0]
    - [7.284180368573987e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.0343907955439486e-05}
  stable: true
  collocation_multipliers:
  - [0.16529207504083288, 0.11393031757229011]
  - [0.16529207504083288, -0.11393031757229011]
  - [0.015366440425387954, 0.0]
  - [7.284180368573987e-06, 0.0]
  arclength: 35.084862068125474
  newton_iterations: 5
- parameter: 14.499026578896318
  frequency_hz: 14.4990265789
  initial_state: [-0.40395998420679297, -0.9239049412896099, 66.04151969713324, 86.32255575071136]
  metrics:
    stroke_amplitude_deg: 51.43135280125252
    mean_lift_N: 0.03802954870619305
    mean_lift_gf: 3.877934738793885
    mean_drag_N: 0.02579912329393265
    lift_to_drag: 1.4740636056860394
    lift_coefficient: 1.2974784562338844
    aero_power_W: 0.16248974199895613
    damping_power_W: 0.003416216959228513
    input_power_W: 0.16593068277505885
    rotation_amplitude_deg: 68.98271338792156
    alpha_midstroke_deg: 24.61401595343267
    flip_phase_deg: -24.029629160721345
    flip_duration: 0.20475000000000002
    floquet_multipliers:
    - [0.15768965812749133, 0.19792017302948764]
    - [0.15768965812749133, -0.19792017302948764]
    - [0.034043467740815264, 0.0]
    - [2.4899022880484676e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00014900087470691957}
  stable: true
  collocation_multipliers:
  - [0.15768965812749133, 0.19792017302948764]
  - [0.15768965812749133, -0.19792017302948764]
  - [0.034043467740815264, 0.0]
  - [2.4899022880484676e-06, 0.0]
  arclength: 35.24126645562204
  newton_iterations: 5
- parameter: 14.520625217030636
  frequency_hz: 14.520625217
  initial_state: [-0.4059937383606465, -0.9303842939907224, 65.67889805218236, 92.63585673236729]
  metrics:
    stroke_amplitude_deg: 51.21643242472739
    mean_lift_N: 0.03782827961852768
    mean_lift_gf: 3.8574110036075195
    mean_drag_N: 0.025723019738681314
    lift_to_drag: 1.4706002639978901
    lift_coefficient: 1.2975971471085892
    aero_power_W: 0.16148400061140156
    damping_power_W: 0.0034186904561929595
    input_power_W: 0.16492233798737652
    rotation_amplitude_deg: 68.97633483463908
    alpha_midstroke_deg: 24.7033529619779
    flip_phase_deg: -24.030904530312462
    flip_duration: 0.20275
    floquet_multipliers:
    - [0.1819023054871095, 0.20140063054421636]
    - [0.1819023054871095, -0.20140063054421636]
    - [0.013391707846696075, 0.0]
    - [5.806113385697928e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011912831228176871}
  stable: true
  collocation_multipliers:
  - [0.1819023054871095, 0.20140063054421636]
  - [0.1819023054871095, -0.20140063054421636]
  - [0.013391707846696075, 0.0]
  - [5.806113385697928e-06, 0.0]
  arclength: 35.342929307494806
  newton_iterations: 5
- parameter: 14.54705216645205
  frequency_hz: 14.5470521665
  initial_state: [-0.4085004439215131, -0.9398981702557375, 65.23924557925264, 101.31871372921378]
  metrics:
    stroke_amplitude_deg: 50.953846563054526
    mean_lift_N: 0.03756189048746439
    mean_lift_gf: 3.830246872016885
    mean_drag_N: 0.02561411655470343
    lift_to_drag: 1.466452704204902
    lift_coefficient: 1.2970480673534024
    aero_power_W: 0.16023805210043998
    damping_power_W: 0.0034248217003887966
    input_power_W: 0.16367008204923555
    rotation_amplitude_deg: 68.97271046436249
    alpha_midstroke_deg: 24.660722323777193
    flip_phase_deg: -24.07624723588432
    flip_duration: 0.20025
    floquet_multipliers:
    - [0.2014760585008964, 0.14610417806958023]
    - [0.2014760585008964, -0.14610417806958023]
    - [-0.0002614545583786008, 0.00016250902971727405]
    - [-0.0002614545583786008, -0.00016250902971727405]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.4041331907000284e-05}
  stable: true
  collocation_multipliers:
  - [0.2014760585008964, 0.14610417806958023]
  - [0.2014760585008964, -0.14610417806958023]
  - [-0.0002614545583786008, 0.00016250902971727405]
  - [-0.0002614545583786008, -0.00016250902971727405]
  arclength: 35.475091014929404
  newton_iterations: 4
- parameter: 14.5767098320942
  frequency_hz: 14.5767098321
  initial_state: [-0.4114533729427511, -0.9540149019995924, 64.77052191406541, 113.10065839932837]
  metrics:
    stroke_amplitude_deg: 50.66799817192589
    mean_lift_N: 0.037230018091492394
    mean_lift_gf: 3.7964053057356377
    mean_drag_N: 0.025457075176886886
    lift_to_drag: 1.462462511219453
    lift_coefficient: 1.2948495453396076
    aero_power_W: 0.15882402993191141
    damping_power_W: 0.0034372842449713103
    input_power_W: 0.162263958078097
    rotation_amplitude_deg: 68.969837393885
    alpha_midstroke_deg: 24.626142542385825
    flip_phase_deg: -24.224559609890118
    flip_duration: 0.1965
    floquet_multipliers:
    - [0.09378209147211244, 0.07443039515572795]
    - [0.09378209147211244, -0.07443039515572795]
    - [0.04412383030369851, 0.0]
    - [1.009042535761901e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6293829175482468e-05}
  stable: true
  collocation_multipliers:
  - [0.09378209147211244, 0.07443039515572795]
  - [0.09378209147211244, -0.07443039515572795]
  - [0.04412383030369851, 0.0]
  - [1.009042535761901e-05, 0.0]
  arclength: 35.64690123459438
  newton_iterations: 6
- parameter: 14.587743057029563
  frequency_hz: 14.587743057
  initial_state: [-0.4125888494651953, -0.9612833033923336, 64.59301588066606, 118.97466138068543]
  metrics:
    stroke_amplitude_deg: 50.555886926518426
    mean_lift_N: 0.03707324374244704
    mean_lift_gf: 3.7804187711855772
    mean_drag_N: 0.025375636784534458
    lift_to_drag: 1.4609778685452282
    lift_coefficient: 1.2931636238416584
    aero_power_W: 0.1582605198031715
    damping_power_W: 0.0034460164495343937
    input_power_W: 0.1616948963220033
    rotation_amplitude_deg: 68.9730687099313
    alpha_midstroke_deg: 24.694751806799626
    flip_phase_deg: -24.34185424280328
    flip_duration: 0.19450000000000003
    floquet_multipliers:
    - [0.10425124065361135, 0.0]
    - [0.003504738908818158, 0.08047167893762454]
    - [0.003504738908818158, -0.08047167893762454]
    - [1.0167156811403866e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.198700124346445e-05}
  stable: true
  collocation_multipliers:
  - [0.10425124065361135, 0.0]
  - [0.003504738908818158, 0.08047167893762454]
  - [0.003504738908818158, -0.08047167893762454]
  - [1.0167156811403866e-05, 0.0]
  arclength: 35.73280634442687
  newton_iterations: 4
- parameter: 14.600120813754081
  frequency_hz: 14.6001208138
  initial_state: [-0.41400728263017966, -0.9721158525326483, 64.418211920656, 127.24341400591082]
  metrics:
    stroke_amplitude_deg: 50.43757257390086
    mean_lift_N: 0.03687267573855145
    mean_lift_gf: 3.7599665266478817
    mean_drag_N: 0.025256119886563056
    lift_to_drag: 1.4599501389826992
    lift_coefficient: 1.2900186005824545
    aero_power_W: 0.15761857125487388
    damping_power_W: 0.0034596046793659036
    input_power_W: 0.16106585099115414
    rotation_amplitude_deg: 68.97518359327559
    alpha_midstroke_deg: 24.69503830799656
    flip_phase_deg: -24.553621222336908
    flip_duration: 0.1915
    floquet_multipliers:
    - [0.47265923590397807, 0.0]
    - [0.06407065100635587, 0.10771840975819486]
    - [0.06407065100635587, -0.10771840975819486]
    - [9.623300830663191e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.652114343172587e-05}
  stable: true
  collocation_multipliers:
  - [0.47265923590397807, 0.0]
  - [0.06407065100635587, 0.10771840975819486]
  - [0.06407065100635587, -0.10771840975819486]
  - [9.623300830663191e-07, 0.0]
  arclength: 35.844482987209105
  newton_iterations: 4
- parameter: 14.607044025216766
  frequency_hz: 14.6070440252
  initial_state: [-0.4149150393216474, -0.9794915913697358, 64.34547637512296, 132.50841606894056]
  metrics:
    stroke_amplitude_deg: 50.38225895024115
    mean_lift_N: 0.03675898769069144
    mean_lift_gf: 3.7483735720854154
    mean_drag_N: 0.025178089056186057
    lift_to_drag: 1.4599593959915735
    lift_coefficient: 1.2876450601366667
    aero_power_W: 0.15728029665093962
    damping_power_W: 0.003468376447634143
    input_power_W: 0.16075123565291596
    rotation_amplitude_deg: 68.97940183076419
    alpha_midstroke_deg: 24.64225244353441
    flip_phase_deg: -24.70703414907651
    flip_duration: 0.18975
    floquet_multipliers:
    - [0.5275724968865463, 0.0]
    - [0.06422454866549548, 0.1298392308310482]
    - [0.06422454866549548, -0.1298392308310482]
    - [6.964057038898726e-07, 0.0]
    stable: true
    periodicity_residual: 0.0009011357836190485
  verification: {status: verified, energy_balance_error: 1.594111753972462e-05}
  stable: true
  collocation_multipliers:
  - [1.095450851108659, 0.0]
  - [0.06216740637654852, 0.10679245099048973]
  - [0.06216740637654852, -0.10679245099048973]
  - [4.58999299432069e-07, 0.0]
  arclength: 35.91707280501756
  newton_iterations: 3
- parameter: 14.610859682113118
  frequency_hz: 14.6108596821
  initial_state: [-0.4156159975692821, -0.9894279682208313, 64.31975118757829, 139.75222017384658]
  metrics:
    stroke_amplitude_deg: 50.34503089288807
    mean_lift_N: 0.03661032941645813
    mean_lift_gf: 3.7332146468425127
    mean_drag_N: 0.025067552589063336
    lift_to_drag: 1.460466843996201
    lift_coefficient: 1.2836642447853275
    aero_power_W: 0.15702394104564937
    damping_power_W: 0.0034839850926566677
    input_power_W: 0.1605001931181003
    rotation_amplitude_deg: 68.98978639142608
    alpha_midstroke_deg: 24.707250079266654
    flip_phase_deg: -24.979954088050622
    flip_duration: 0.18725000000000003
    floquet_multipliers:
    - [1.0593158473254343, 0.0]
    - [0.06792062601445993, 0.13481591024616496]
    - [0.06792062601445993, -0.13481591024616496]
    - [3.418398684056537e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.818075327833504e-05}
  stable: false
  collocation_multipliers:
  - [1.0593158473254343, 0.0]
  - [0.06792062601445993, 0.13481591024616496]
  - [0.06792062601445993, -0.13481591024616496]
  - [3.418398684056537e-07, 0.0]
  arclength: 36.01143956816855
  newton_iterations: 4
- parameter: 14.611879346299013
  frequency_hz: 14.6118793463
  initial_state: [-0.41636101419661525, -1.0038771837953795, 64.3958527059577, 149.71440668158573]
  metrics:
    stroke_amplitude_deg: 50.350185622516754
    mean_lift_N: 0.03643854685159547
    mean_lift_gf: 3.7156977001927745
    mean_drag_N: 0.024908836584240375
    lift_to_drag: 1.4628763060997338
    lift_coefficient: 1.2772011869418678
    aero_power_W: 0.156901094830733
    damping_power_W: 0.0035064537247303565
    input_power_W: 0.16041189628844665
    rotation_amplitude_deg: 69.00631298840595
    alpha_midstroke_deg: 24.767951884109497
    flip_phase_deg: -25.41881633715248
    flip_duration: 0.18375000000000002
    floquet_multipliers:
    - [2.2797709201705176, 0.0]
    - [0.06951141311598055, 0.13886632625608955]
    - [0.06951141311598055, -0.13886632625608955]
    - [1.5871079378622767e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7103557054634663e-05}
  stable: false
  collocation_multipliers:
  - [2.2797709201705176, 0.0]
  - [0.06951141311598055, 0.13886632625608955]
  - [0.06951141311598055, -0.13886632625608955]
  - [1.5871079378622767e-07, 0.0]
  arclength: 36.134116360264834
  newton_iterations: 5
- parameter: 14.596465141213468
  frequency_hz: 14.5964651412
  initial_state: [-0.4160308115278009, -1.0249119833591107, 64.80507622467594, 164.1752901368442]
  metrics:
    stroke_amplitude_deg: 50.51126257932899
    mean_lift_N: 0.03624899184382585
    mean_lift_gf: 3.6963684687253906
    mean_drag_N: 0.024661708746958253
    lift_to_drag: 1.469849158294709
    lift_coefficient: 1.2651344043904105
    aero_power_W: 0.15746891658344137
    damping_power_W: 0.003545893645665587
    input_power_W: 0.16101042053606154
    rotation_amplitude_deg: 69.04467810057137
    alpha_midstroke_deg: 24.68765828753977
    flip_phase_deg: -26.262617531336964
    flip_duration: 0.17825000000000002
    floquet_multipliers:
    - [10.29858832321315, 0.0]
    - [0.07530308408727973, 0.1383089483307892]
    - [0.07530308408727973, -0.1383089483307892]
    - [3.498330392491173e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.726340960289132e-05}
  stable: false
  collocation_multipliers:
  - [10.29858832321315, 0.0]
  - [0.07530308408727973, 0.1383089483307892]
  - [0.07530308408727973, -0.1383089483307892]
  - [3.498330392491173e-08, 0.0]
  arclength: 36.293596189990005
  newton_iterations: 5
- parameter: 14.70012703053483
  frequency_hz: 14.7001270305
  initial_state: [-0.4168261713043323, -1.1144891565342157, 63.89475174698005, 214.20453048197962]
  metrics:
    stroke_amplitude_deg: 49.37266593237713
    mean_lift_N: 0.03506857707816561
    mean_lift_gf: 3.5759996612671614
    mean_drag_N: 0.024048486437586586
    lift_to_drag: 1.458244666215466
    lift_coefficient: 1.2630349962532441
    aero_power_W: 0.15322006345553452
    damping_power_W: 0.0035255003182769803
    input_power_W: 0.15674937499552555
    rotation_amplitude_deg: 69.02123685046664
    alpha_midstroke_deg: 24.83311182652613
    flip_phase_deg: -27.39878663754006
    flip_duration: 0.19325
    floquet_multipliers:
    - [0.10528358041046752, 0.23419025617107536]
    - [0.10528358041046752, -0.23419025617107536]
    - [0.17359635315506278, 0.0]
    - [1.2185250172548426e-06, 0.0]
    stable: true
    periodicity_residual: 0.0001017649433200223
  verification: {status: verified, energy_balance_error: 2.4314111071637908e-05}
  stable: true
  collocation_multipliers:
  - [0.11785333567173067, 0.22941496747387158]
  - [0.11785333567173067, -0.22941496747387158]
  - [0.13646497487700804, 0.0]
  - [1.5731646366324368e-06, 0.0]
  arclength: 36.397258079311364
  newton_iterations: 2
- parameter: 14.752754984302461
  frequency_hz: 14.7527549843
  initial_state: [-0.4183613522064789, -1.130550362897135, 63.15617246330002, 220.97946388658744]
  metrics:
    stroke_amplitude_deg: 48.83232246933784
    mean_lift_N: 0.0347553863266994
    mean_lift_gf: 3.544063092564678
    mean_drag_N: 0.024011144196789173
    lift_to_drag: 1.447468976982237
    lift_coefficient: 1.2704970835321805
    aero_power_W: 0.1510450392201581
    damping_power_W: 0.003498513376767991
    input_power_W: 0.15454115969439128
    rotation_amplitude_deg: 68.99058321139155
    alpha_midstroke_deg: 24.82074680801598
    flip_phase_deg: -27.099203389653773
    flip_duration: 0.21000000000000002
    floquet_multipliers:
    - [0.6660399305312295, 0.0]
    - [-0.007160291315272533, 0.23425533216757308]
    - [-0.007160291315272533, -0.23425533216757308]
    - [4.3133226207760255e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.548391729136088e-05}
  stable: true
  collocation_multipliers:
  - [0.6660399305312295, 0.0]
  - [-0.007160291315272533, 0.23425533216757308]
  - [-0.007160291315272533, -0.23425533216757308]
  - [4.3133226207760255e-07, 0.0]
  arclength: 36.53201853542913
  newton_iterations: 5
- parameter: 14.827076220124841
  frequency_hz: 14.8270762201
  initial_state: [-0.4202774645968961, -1.1532144564693663, 62.31777813373309, 219.6058017376659]
  metrics:
    stroke_amplitude_deg: 48.07688989201587
    mean_lift_N: 0.03430237374717557
    mean_lift_gf: 3.4978686653623376
    mean_drag_N: 0.023951514387364984
    lift_to_drag: 1.4321588686380065
    lift_coefficient: 1.2807164121803336
    aero_power_W: 0.14799264544791485
    damping_power_W: 0.0034621188307342086
    input_power_W: 0.15143954590240077
    rotation_amplitude_deg: 68.94210700733633
    alpha_midstroke_deg: 24.790132966130198
    flip_phase_deg: -26.671834582085914
    flip_duration: 0.27
    floquet_multipliers:
    - [0.07879138341502545, 0.24005819095481026]
    - [0.07879138341502545, -0.24005819095481026]
    - [0.23403801374064717, 0.0]
    - [1.1934353669239773e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010049142816429591}
  stable: true
  collocation_multipliers:
  - [0.07879138341502545, 0.24005819095481026]
  - [0.07879138341502545, -0.24005819095481026]
  - [0.23403801374064717, 0.0]
  - [1.1934353669239773e-06, 0.0]
  arclength: 36.70720712838223
  newton_iterations: 6
- parameter: 14.898566538922875
  frequency_hz: 14.8985665389
  initial_state: [-0.4221110731906688, -1.1739984692639598, 62.00668267594478, 188.90650434839415]
  metrics:
    stroke_amplitude_deg: 47.37195652458149
    mean_lift_N: 0.033862186057066285
    mean_lift_gf: 3.4529820129265634
    mean_drag_N: 0.023875931331557375
    lift_to_drag: 1.4182561336281716
    lift_coefficient: 1.2897215273145737
    aero_power_W: 0.14509558997978195
    damping_power_W: 0.003430572015608228
    input_power_W: 0.1485110743356412
    rotation_amplitude_deg: 68.90040171303139
    alpha_midstroke_deg: 24.838195383001217
    flip_phase_deg: -26.28038454535933
    flip_duration: 0.266
    floquet_multipliers:
    - [0.07245256022583427, 0.24508932354235408]
    - [0.07245256022583427, -0.24508932354235408]
    - [0.19755904847313913, 0.0]
    - [1.5916922174730069e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010159282610045741}
  stable: true
  collocation_multipliers:
  - [0.07245256022583427, 0.24508932354235408]
  - [0.07245256022583427, -0.24508932354235408]
  - [0.19755904847313913, 0.0]
  - [1.5916922174730069e-06, 0.0]
  arclength: 36.88239572133533
  newton_iterations: 5
- parameter: 14.942350749423289
  frequency_hz: 14.9423507494
  initial_state: [-0.4232214949208115, -1.1848862704127718, 62.00382109173006, 155.47158709671126]
  metrics:
    stroke_amplitude_deg: 46.947119983289134
    mean_lift_N: 0.033586255896698405
    mean_lift_gf: 3.424844967108891
    mean_drag_N: 0.023821024546591088
    lift_to_drag: 1.4099417021718645
    lift_coefficient: 1.2948468366365469
    aero_power_W: 0.14332633500103192
    damping_power_W: 0.0034128206740246664
    input_power_W: 0.14672910049927712
    rotation_amplitude_deg: 68.873529743579
    alpha_midstroke_deg: 24.820121687423438
    flip_phase_deg: -26.05088807907488
    flip_duration: 0.26325000000000004
    floquet_multipliers:
    - [0.4580866684753826, 0.0]
    - [0.010823065938886853, 0.24675398947950908]
    - [0.010823065938886853, -0.24675398947950908]
    - [7.961952403984402e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.85288449615949e-05}
  stable: true
  collocation_multipliers:
  - [0.4580866684753826, 0.0]
  - [0.010823065938886853, 0.24675398947950908]
  - [0.010823065938886853, -0.24675398947950908]
  - [7.961952403984402e-07, 0.0]
  arclength: 36.99626830675484
  newton_iterations: 4
- parameter: 15.0
  frequency_hz: 15.0
  initial_state: [-0.42477002104533, -1.1955927445747607, 62.16651066129968, 96.05894302729203]
  metrics:
    stroke_amplitude_deg: 46.404319603553986
    mean_lift_N: 0.033224165619738136
    mean_lift_gf: 3.387922034511085
    mean_drag_N: 0.023738302895953214
    lift_to_drag: 1.3996015538837034
    lift_coefficient: 1.300970106509396
    aero_power_W: 0.14102842047381267
    damping_power_W: 0.0033914020207250354
    input_power_W: 0.14443202474885167
    rotation_amplitude_deg: 68.84043174897403
    alpha_midstroke_deg: 24.85690162988587
    flip_phase_deg: -25.768325814333934
    flip_duration: 0.26
    floquet_multipliers:
    - [0.0957040124905219, 0.23705587315573387]
    - [0.0957040124905219, -0.23705587315573387]
    - [0.14570052233945224, 0.0]
    - [2.5382904800576966e-06, 0.0]
    stable: true
    periodicity_residual: 0.009435291604762832
  verification: {status: verified, energy_balance_error: 8.448440943190303e-05}
  stable: true
  collocation_multipliers:
  - [0.05427306710961788, 0.2493477491555813]
  - [0.05427306710961788, -0.2493477491555813]
  - [0.23053101727884387, 0.0]
  - [1.6347771167872644e-06, 0.0]
  arclength: 37.147149121030175
  newton_iterations: 5
