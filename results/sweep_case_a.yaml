format: thorax-ocp-result/1
name: sweep_case_a
status: {success: true, message: 'branch traced from 5 to 15: 355 points (343 unverified, 12 verified),
    10 folds', code: complete}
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
    solve_time_s: 0.55160162300308
    start: harmonic balance + CVODES cycles
    mesh: adapted
    attempts: ['adapted: Solve_Succeeded (1 it)']
    total_time_s: 0.7390109240004676
  continuation: {corrector: Newton (condensed collocation), time_s: 14.962593830001424, jacobian_evaluations: 2347,
    rejected_steps: 95, folds_stepped_over: 8, points: 355, continuation_time_s: 14.96265185300581, start_time_s: 0.8571286529986537,
    start: harmonic balance + CVODES cycles, verification_time_s: 19.35649306099367, total_time_s: 35.176273566998134}
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 0.7318760109992581
  wall_time_s: 35.917155813003774
  date: '2026-12-16T17:45:13Z'
sweep:
  parameter: frequency_hz
  key_path: model.excitation.frequency_hz
  points: 355
  special_points:
  - kind: fold
    parameter: 6.837154303046949
    frequency_hz: 6.83715430305
    between_points: [12, 13]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 41.62892261018813
    mean_lift_gf: 0.7339433341052605
    aero_power_W: 0.013424035033996725
    collocation_multipliers:
    - [0.9999999999772655, 0.0]
    - [0.341958282624387, 0.0]
    - [0.0004014808175735533, 0.0]
    - [2.6441319786049203e-05, 0.0]
    floquet_multipliers:
    - [0.9970409843350839, 0.0]
    - [0.342113797434299, 0.0]
    - [2.6532590092789786e-05, 0.0]
    - [0.00039942123734049997, 0.0]
    periodicity_residual: 5.674797674359677e-07
  - kind: fold
    parameter: 6.835247606443883
    frequency_hz: 6.83524760644
    between_points: [15, 16]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 41.720713918813665
    mean_lift_gf: 0.7370955625578701
    aero_power_W: 0.013571187185407832
    collocation_multipliers:
    - [1.0000000000065163, 0.0]
    - [0.29046251046482274, 0.0]
    - [0.0009873944033451391, 0.0]
    - [1.1662335513012448e-05, 0.0]
    floquet_multipliers:
    - [0.9972061642153187, 0.0]
    - [0.29078842296596236, 0.0]
    - [0.000981581265989991, 0.0]
    - [1.1703462112225977e-05, 0.0]
    periodicity_residual: 3.25285174905483e-06
  - kind: fold
    parameter: 9.307283585951529
    frequency_hz: 9.30728358595
    between_points: [157, 158]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 63.33824208408305
    mean_lift_gf: 2.5083369170241783
    aero_power_W: 0.07396993650990151
    collocation_multipliers:
    - [1.000000000059884, 0.0]
    - [0.07379025798472788, 0.03143626908349391]
    - [0.07379025798472788, -0.03143626908349391]
    - [8.096152001457263e-09, 0.0]
    floquet_multipliers:
    - [0.02748600364891664, 0.16781140458017493]
    - [0.02748600364891664, -0.16781140458017493]
    - [0.022893283315300023, 0.0]
    - [8.513787376141018e-08, 0.0]
    periodicity_residual: 0.0012544394053413419
  - kind: branch_point
    parameter: 10.471345252919452
    frequency_hz: 10.4713452529
    between_points: [237, 238]
    located: false
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 70.74607154640071
    mean_lift_gf: 3.85743025757444
    aero_power_W: 0.13880246891625161
    collocation_multipliers:
    - [2.200563425439966, 0.0]
    - [0.17301101215674541, 0.0]
    - [0.05534647181109266, 0.0]
    - [6.267260635834212e-10, 0.0]
    floquet_multipliers:
    - [0.1300944072838336, 0.17647397668359374]
    - [0.1300944072838336, -0.17647397668359374]
    - [0.11154513836693077, 0.0]
    - [2.393246645432651e-09, 0.0]
    periodicity_residual: 0.0009321832895250391
  - kind: fold
    parameter: 10.441323268469944
    frequency_hz: 10.4413232685
    between_points: [237, 238]
    located: false
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 70.72285298106893
    mean_lift_gf: 3.8175405456577347
    aero_power_W: 0.13739569330875392
    collocation_multipliers:
    - [3.575375962188151, 0.0]
    - [0.11797259738994105, 0.0]
    - [0.049476341618198416, 0.0]
    - [6.680441433506995e-10, 0.0]
    floquet_multipliers:
    - [0.13735697371566052, 0.10422145481620546]
    - [0.13735697371566052, -0.10422145481620546]
    - [0.04808656083028827, 0.0]
    - [9.71707360565835e-09, 0.0]
    periodicity_residual: 0.00017422901275009783
  - kind: branch_point
    parameter: 10.474382295564492
    frequency_hz: 10.4743822956
    between_points: [239, 240]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 70.74254042672787
    mean_lift_gf: 3.861506212946382
    aero_power_W: 0.13888103193124557
    collocation_multipliers:
    - [1.000000000018904, 0.0]
    - [0.10951938743704956, 0.02480683477569096]
    - [0.10951938743704956, -0.02480683477569096]
    - [1.021501033542492e-09, 0.0]
    floquet_multipliers:
    - [0.09943630253917068, 0.17251186183998696]
    - [0.09943630253917068, -0.17251186183998696]
    - [0.08929691517273992, 0.0]
    - [3.598815870502739e-09, 0.0]
    periodicity_residual: 0.008255389137069752
  - kind: fold
    parameter: 10.474382295564379
    frequency_hz: 10.4743822956
    between_points: [239, 240]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 70.742540426728
    mean_lift_gf: 3.8615062129461952
    aero_power_W: 0.13888103193124157
    collocation_multipliers:
    - [1.0000000008340284, 0.0]
    - [0.10951938742021464, 0.02480683474758687]
    - [0.10951938742021464, -0.02480683474758687]
    - [1.0215019075921276e-09, 0.0]
    floquet_multipliers:
    - [0.09923557784766687, 0.17247214537940972]
    - [0.09923557784766687, -0.17247214537940972]
    - [0.08936197447417142, 0.0]
    - [3.6008624657299005e-09, 0.0]
    periodicity_residual: 0.008255314184990866
  - kind: fold
    parameter: 12.106116761378473
    frequency_hz: 12.1061167614
    between_points: [296, 297]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 70.89208410379979
    mean_lift_gf: 5.067398521837667
    aero_power_W: 0.2135513363568316
    collocation_multipliers:
    - [1.000000040982428, 0.0]
    - [0.13668449368456334, 0.0]
    - [0.10216406867840286, 0.0]
    - [1.5666678537391952e-09, 0.0]
    floquet_multipliers:
    - [0.4489182174359778, 0.0]
    - [0.12147502277731789, 0.01656048605967167]
    - [0.12147502277731789, -0.01656048605967167]
    - [3.1570082355862843e-09, 0.0]
    periodicity_residual: 0.0015231924768332819
  - kind: fold
    parameter: 12.845727103401277
    frequency_hz: 12.8457271034
    between_points: [311, 312]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 66.85676195416536
    mean_lift_gf: 5.034332628401858
    aero_power_W: 0.21827978860383007
    collocation_multipliers:
    - [1.0000003828550987, 0.0]
    - [0.1202204502153463, 0.050563821388612575]
    - [0.1202204502153463, -0.050563821388612575]
    - [4.522744154800841e-09, 0.0]
    floquet_multipliers:
    - [1.5317341981756756, 0.0]
    - [0.1335001660182783, 0.03941658173975081]
    - [0.1335001660182783, -0.03941658173975081]
    - [2.6662055266936708e-09, 0.0]
    periodicity_residual: 0.0002158530566167514
  - kind: fold
    parameter: 13.407595205376655
    frequency_hz: 13.4075952054
    between_points: [321, 322]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 62.297658849981275
    mean_lift_gf: 4.785689465458826
    aero_power_W: 0.20681433344271438
    collocation_multipliers:
    - [1.0000000007698904, 0.0]
    - [0.07722504317281689, 0.04574960685384803]
    - [0.07722504317281689, -0.04574960685384803]
    - [3.3586597486290604e-08, 0.0]
    floquet_multipliers:
    - [0.34460288303266917, 0.0]
    - [0.068279364653364, 0.06376389316693465]
    - [0.068279364653364, -0.06376389316693465]
    - [9.127001781670754e-08, 0.0]
    periodicity_residual: 0.019638990635983133
  - kind: fold
    parameter: 13.969797257194191
    frequency_hz: 13.9697972572
    between_points: [332, 333]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 56.89328048865058
    mean_lift_gf: 4.341463259540358
    aero_power_W: 0.18584926538468896
    collocation_multipliers:
    - [0.9999999998904294, 0.0]
    - [0.07168328598511942, 0.07636982690470591]
    - [0.07168328598511942, -0.07636982690470591]
    - [1.1665451277032444e-07, 0.0]
    floquet_multipliers:
    - [0.49383007103806376, 0.0]
    - [0.075938030763268, 0.09521310192955867]
    - [0.075938030763268, -0.09521310192955867]
    - [1.7346113211531382e-07, 0.0]
    periodicity_residual: 0.0008267401333015403
  - kind: fold
    parameter: 14.609753090781714
    frequency_hz: 14.6097530908
    between_points: [348, 349]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 50.38205208833379
    mean_lift_gf: 3.7077652603489577
    aero_power_W: 0.15696937114991094
    collocation_multipliers:
    - [0.9956557499983905, 0.0]
    - [0.12704477522404245, 0.19529048727501058]
    - [0.12704477522404245, -0.19529048727501058]
    - [1.574674440772974e-07, 0.0]
    floquet_multipliers:
    - [1.8941094544256962, 0.0]
    - [0.09552215422294895, 0.16540534181936772]
    - [0.09552215422294895, -0.16540534181936772]
    - [1.2721204857906487e-07, 0.0]
    periodicity_residual: 0.0032676418194792357
  peaks:
    stroke_amplitude: {value_deg: 72.32516518732052, parameter: 11.315613417005634, frequency_hz: 11.315613417035191,
      stable: true}
    mean_lift: {value_gf: 5.103401201099665, parameter: 12.56581830819881, frequency_hz: 12.565818308238804,
      stable: true}
  jumps: []
  hysteresis_band: null
orbits:
- parameter: 5.0
  frequency_hz: 5.0
  initial_state: [0.5899598035019967, 0.1022076095988858, 1.4582748666728491, 36.31082087273296]
  metrics:
    stroke_amplitude_deg: 33.95149914000358
    mean_lift_N: 0.002889872117770062
    mean_lift_gf: 0.29468494519229926
    mean_drag_N: 0.004134626757449263
    lift_to_drag: 0.6989438919881813
    lift_coefficient: 1.902537722149942
    aero_power_W: 0.0062551813020831105
    damping_power_W: 8.496801161230888e-05
    input_power_W: 0.006340149313704913
    rotation_amplitude_deg: 46.67614864790915
    alpha_midstroke_deg: 44.596666821654175
    flip_phase_deg: 11.532302923594965
    flip_duration: 0.39325
    floquet_multipliers:
    - [0.0546144052776867, 0.0]
    - [0.017336551349620727, 0.0]
    - [-0.0004409798153802186, 0.001246531419760664]
    - [-0.0004409798153802186, -0.001246531419760664]
    stable: true
    periodicity_residual: 1.6378077027261425e-08
  verification: {status: verified, energy_balance_error: 1.4974356172725791e-12}
  stable: true
  collocation_multipliers:
  - [0.05461335454159022, 0.0]
  - [0.017340406243015843, 0.0]
  - [-0.00044099170253201385, 0.001246329687992002]
  - [-0.00044099170253201385, -0.001246329687992002]
  arclength: 0.0
  newton_iterations: 1
- parameter: 5.036853770221225
  frequency_hz: 5.03685377022
  initial_state: [0.59300653876466, 0.09285817182656386, 1.340435753698592, 38.129235290628436]
  metrics:
    stroke_amplitude_deg: 34.09589461530494
    mean_lift_N: 0.0029584138440224257
    mean_lift_gf: 0.3016742561448023
    mean_drag_N: 0.004192716402377605
    lift_to_drag: 0.7056079066890307
    lift_coefficient: 1.9030431336973728
    aero_power_W: 0.0063808653197619455
    damping_power_W: 9.001160382619315e-05
    input_power_W: 0.0064708769235984585
    rotation_amplitude_deg: 46.96488430653203
    alpha_midstroke_deg: 44.41678788091964
    flip_phase_deg: 10.09505254796639
    flip_duration: 0.39325
    floquet_multipliers:
    - [0.030126609114672357, 0.009725676649158528]
    - [0.030126609114672357, -0.009725676649158528]
    - [-0.0002545525434936032, 0.0012478436273978596]
    - [-0.0002545525434936032, -0.0012478436273978596]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.594813651283734e-12}
  stable: true
  collocation_multipliers:
  - [0.030126609114672357, 0.009725676649158528]
  - [0.030126609114672357, -0.009725676649158528]
  - [-0.0002545525434936032, 0.0012478436273978596]
  - [-0.0002545525434936032, -0.0012478436273978596]
  arclength: 0.05
  newton_iterations: 2
- parameter: 5.084661766134782
  frequency_hz: 5.08466176613
  initial_state: [0.5971643013248745, 0.07777722385679174, 1.2261125062508693, 40.37611087511427]
  metrics:
    stroke_amplitude_deg: 34.307089177654596
    mean_lift_N: 0.0030494339594350287
    mean_lift_gf: 0.31095572488413764
    mean_drag_N: 0.004269421300476003
    lift_to_drag: 0.7142499521176425
    lift_coefficient: 1.901253047518608
    aero_power_W: 0.006548847089385237
    damping_power_W: 9.656605996597393e-05
    input_power_W: 0.0066454131493640135
    rotation_amplitude_deg: 47.27550574831687
    alpha_midstroke_deg: 44.1966590785287
    flip_phase_deg: 8.391314749977012
    flip_duration: 0.39325
    floquet_multipliers:
    - [0.019415692984180992, 0.028585025140280974]
    - [0.019415692984180992, -0.028585025140280974]
    - [-3.508515715865937e-05, 0.001152312923233728]
    - [-3.508515715865937e-05, -0.001152312923233728]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9265233880912816e-12}
  stable: true
  collocation_multipliers:
  - [0.019415692984180992, 0.028585025140280974]
  - [0.019415692984180992, -0.028585025140280974]
  - [-3.508515715865937e-05, 0.001152312923233728]
  - [-3.508515715865937e-05, -0.001152312923233728]
  arclength: 0.115
  newton_iterations: 2
- parameter: 5.147057173326947
  frequency_hz: 5.14705717333
  initial_state: [0.6027310978159033, 0.05411167574572668, 1.1465720499768786, 43.02828600661902]
  metrics:
    stroke_amplitude_deg: 34.60652925272441
    mean_lift_N: 0.0031716305568941856
    mean_lift_gf: 0.32341631004412164
    mean_drag_N: 0.004369826698148244
    lift_to_drag: 0.7258023660842647
    lift_coefficient: 1.8965359919126374
    aero_power_W: 0.006775030857089775
    damping_power_W: 0.00010500975367642206
    input_power_W: 0.006880040610787789
    rotation_amplitude_deg: 47.591722785892536
    alpha_midstroke_deg: 44.020049908958974
    flip_phase_deg: 6.4915813384088885
    flip_duration: 0.39275000000000004
    floquet_multipliers:
    - [0.0011818597744228656, 0.04100375718816432]
    - [0.0011818597744228656, -0.04100375718816432]
    - [0.00013415573965985477, 0.0009492021674466291]
    - [0.00013415573965985477, -0.0009492021674466291]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.138380373335307e-12}
  stable: true
  collocation_multipliers:
  - [0.0011818597744228656, 0.04100375718816432]
  - [0.0011818597744228656, -0.04100375718816432]
  - [0.00013415573965985477, 0.0009492021674466291]
  - [0.00013415573965985477, -0.0009492021674466291]
  arclength: 0.1995
  newton_iterations: 2
- parameter: 5.229377666637418
  frequency_hz: 5.22937766664
  initial_state: [0.6099409342228824, 0.018563760446278995, 1.1558843686240265, 45.9414162597325]
  metrics:
    stroke_amplitude_deg: 35.01192231053051
    mean_lift_N: 0.0033380122323830785
    mean_lift_gf: 0.3403825192479673
    mean_drag_N: 0.004499160908363258
    lift_to_drag: 0.7419188378389001
    lift_coefficient: 1.8891592417335694
    aero_power_W: 0.0070818804715722964
    damping_power_W: 0.0001158079599496924
    input_power_W: 0.007197688431648109
    rotation_amplitude_deg: 47.90228885659133
    alpha_midstroke_deg: 43.8256537175879
    flip_phase_deg: 4.50915137543265
    flip_duration: 0.391
    floquet_multipliers:
    - [-0.027290374686348633, 0.045022306388979]
    - [-0.027290374686348633, -0.045022306388979]
    - [0.0002001361064092008, 0.0007124373095763191]
    - [0.0002001361064092008, -0.0007124373095763191]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7522255595930925e-11}
  stable: true
  collocation_multipliers:
  - [-0.027290374686348633, 0.045022306388979]
  - [-0.027290374686348633, -0.045022306388979]
  - [0.0002001361064092008, 0.0007124373095763191]
  - [0.0002001361064092008, -0.0007124373095763191]
  arclength: 0.30935
  newton_iterations: 2
- parameter: 5.339651934450725
  frequency_hz: 5.33965193445
  initial_state: [0.6188601535552465, -0.03158791053803398, 1.3285362730281942, 48.8195242569937]
  metrics:
    stroke_amplitude_deg: 35.53205789474511
    mean_lift_N: 0.003568210733403309
    mean_lift_gf: 0.36385623361732183
    mean_drag_N: 0.004661807004087312
    lift_to_drag: 0.7654136540347606
    lift_coefficient: 1.8806000677942045
    aero_power_W: 0.007500813730198336
    damping_power_W: 0.00012966542597825538
    input_power_W: 0.007630479157155164
    rotation_amplitude_deg: 48.22998784860712
    alpha_midstroke_deg: 43.605925630645196
    flip_phase_deg: 2.5540679695758297
    flip_duration: 0.38775000000000004
    floquet_multipliers:
    - [-0.06529789261959873, 0.02903152619780217]
    - [-0.06529789261959873, -0.02903152619780217]
    - [0.00019338018153144994, 0.0005125660986105566]
    - [0.00019338018153144994, -0.0005125660986105566]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.282451982377222e-10}
  stable: true
  collocation_multipliers:
  - [-0.06529789261959873, 0.02903152619780217]
  - [-0.06529789261959873, -0.02903152619780217]
  - [0.00019338018153144994, 0.0005125660986105566]
  - [0.00019338018153144994, -0.0005125660986105566]
  arclength: 0.45215500000000003
  newton_iterations: 2
- parameter: 5.489591114326703
  frequency_hz: 5.48959111433
  initial_state: [0.6294111139682887, -0.09692434952185937, 1.736727481501391, 51.29792000420849]
  metrics:
    stroke_amplitude_deg: 36.17059326486842
    mean_lift_N: 0.0038913226815336646
    mean_lift_gf: 0.3968044828288625
    mean_drag_N: 0.00486026454848601
    lift_to_drag: 0.800640097409065
    lift_coefficient: 1.8724859038935207
    aero_power_W: 0.00807462317703265
    damping_power_W: 0.00014794439850487716
    input_power_W: 0.008222567575551018
    rotation_amplitude_deg: 48.68226743425494
    alpha_midstroke_deg: 43.225975101108425
    flip_phase_deg: 0.6801041445356257
    flip_duration: 0.21975
    floquet_multipliers:
    - [-0.09768443585667305, 0.025692399290016724]
    - [-0.09768443585667305, -0.025692399290016724]
    - [0.0001600548598185598, 0.0003671783012482705]
    - [0.0001600548598185598, -0.0003671783012482705]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6407282225194948e-12}
  stable: true
  collocation_multipliers:
  - [-0.09768443585667305, 0.025692399290016724]
  - [-0.09768443585667305, -0.025692399290016724]
  - [0.0001600548598185598, 0.0003671783012482705]
  - [0.0001600548598185598, -0.0003671783012482705]
  arclength: 0.6378015
  newton_iterations: 3
- parameter: 5.6947350681872555
  frequency_hz: 5.69473506819
  initial_state: [0.6417849405837676, -0.17530530718597065, 2.412400844853429, 53.186322862962086]
  metrics:
    stroke_amplitude_deg: 36.9488746413875
    mean_lift_N: 0.004348432512084833
    mean_lift_gf: 0.4434167133613245
    mean_drag_N: 0.005094602449879994
    lift_to_drag: 0.8535371611159303
    lift_coefficient: 1.8633559529821515
    aero_power_W: 0.008859256712786711
    damping_power_W: 0.00017344784854740158
    input_power_W: 0.009032704561349589
    rotation_amplitude_deg: 49.49547876780639
    alpha_midstroke_deg: 42.41682051362917
    flip_phase_deg: -1.1474309605441753
    flip_duration: 0.20550000000000002
    floquet_multipliers:
    - [-0.07526044123273615, 0.12626116517766775]
    - [-0.07526044123273615, -0.12626116517766775]
    - [0.0001271265757162277, 0.0002668825579375217]
    - [0.0001271265757162277, -0.0002668825579375217]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7133907376518034e-12}
  stable: true
  collocation_multipliers:
  - [-0.07526044123273615, 0.12626116517766775]
  - [-0.07526044123273615, -0.12626116517766775]
  - [0.0001271265757162277, 0.0002668825579375217]
  - [0.0001271265757162277, -0.0002668825579375217]
  arclength: 0.8791419500000001
  newton_iterations: 3
- parameter: 5.973609144000578
  frequency_hz: 5.973609144
  initial_state: [0.6572900048595677, -0.26417729811115004, 3.3384879368941105, 54.67448155082822]
  metrics:
    stroke_amplitude_deg: 37.94739123651039
    mean_lift_N: 0.004994892946780547
    mean_lift_gf: 0.5093373319921224
    mean_drag_N: 0.005361836323424338
    lift_to_drag: 0.931563860865965
    lift_coefficient: 1.8441714732317451
    aero_power_W: 0.00992619585477856
    damping_power_W: 0.00021154886754843805
    input_power_W: 0.01013774472234561
    rotation_amplitude_deg: 53.12867569385263
    alpha_midstroke_deg: 40.76674365716408
    flip_phase_deg: -3.0473077973000877
    flip_duration: 0.218
    floquet_multipliers:
    - [0.07803165314348495, 0.2025809394508566]
    - [0.07803165314348495, -0.2025809394508566]
    - [0.00010662566693575497, 0.00019664446431710283]
    - [0.00010662566693575497, -0.00019664446431710283]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8359150303036047e-12}
  stable: true
  collocation_multipliers:
  - [0.07803165314348495, 0.2025809394508566]
  - [0.07803165314348495, -0.2025809394508566]
  - [0.00010662566693575497, 0.00019664446431710283]
  - [0.00010662566693575497, -0.00019664446431710283]
  arclength: 1.1928845350000001
  newton_iterations: 3
- parameter: 6.347784297126264
  frequency_hz: 6.34778429713
  initial_state: [0.6793506203099188, -0.36414266978002646, 4.500643169235175, 56.230454014180474]
  metrics:
    stroke_amplitude_deg: 39.359366991737225
    mean_lift_N: 0.005905610654225655
    mean_lift_gf: 0.602204693164909
    mean_drag_N: 0.005652827134183631
    lift_to_drag: 1.0447180700986587
    lift_coefficient: 1.794885920656019
    aero_power_W: 0.01136978868603815
    damping_power_W: 0.00027203914947514154
    input_power_W: 0.011641827835537239
    rotation_amplitude_deg: 58.48722166267753
    alpha_midstroke_deg: 37.952946147217496
    flip_phase_deg: -5.179597741254342
    flip_duration: 0.247
    floquet_multipliers:
    - [0.38877165254842566, 0.0]
    - [0.26038882275396547, 0.0]
    - [0.00010622460526638782, 0.00013871482349319823]
    - [0.00010622460526638782, -0.00013871482349319823]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0569692441942473e-12}
  stable: true
  collocation_multipliers:
  - [0.38877165254842566, 0.0]
  - [0.26038882275396547, 0.0]
  - [0.00010622460526638782, 0.00013871482349319823]
  - [0.00010622460526638782, -0.00013871482349319823]
  arclength: 1.6007498955000004
  newton_iterations: 3
- parameter: 6.580592867388305
  frequency_hz: 6.58059286739
  initial_state: [0.694989759568115, -0.42018794238765517, 5.189893362474351, 57.199478350576854]
  metrics:
    stroke_amplitude_deg: 40.342552712756664
    mean_lift_N: 0.006496776974373803
    mean_lift_gf: 0.6624868812870657
    mean_drag_N: 0.0058027814753745105
    lift_to_drag: 1.119597041857328
    lift_coefficient: 1.7488547235257923
    aero_power_W: 0.012281114798969574
    damping_power_W: 0.00031634277282392557
    input_power_W: 0.0125974575718333
    rotation_amplitude_deg: 61.59400020715165
    alpha_midstroke_deg: 35.990672149688606
    flip_phase_deg: -6.390273330156914
    flip_duration: 0.394
    floquet_multipliers:
    - [0.37646296899080844, 0.05052480143663705]
    - [0.37646296899080844, -0.05052480143663705]
    - [0.00011762434100360376, 0.00010214601226904034]
    - [0.00011762434100360376, -0.00010214601226904034]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.1594691520429632e-12}
  stable: true
  collocation_multipliers:
  - [0.37646296899080844, 0.05052480143663705]
  - [0.37646296899080844, -0.05052480143663705]
  - [0.00011762434100360376, 0.00010214601226904034]
  - [0.00011762434100360376, -0.00010214601226904034]
  arclength: 1.8507498955000004
  newton_iterations: 2
- parameter: 6.732855193478798
  frequency_hz: 6.73285519348
  initial_state: [0.7063281391667979, -0.4555635827863323, 5.639400817456931, 57.852421969888255]
  metrics:
    stroke_amplitude_deg: 41.04776540717229
    mean_lift_N: 0.00689453189938293
    mean_lift_gf: 0.7030465958694284
    mean_drag_N: 0.005891769677070394
    lift_to_drag: 1.1701971185695001
    lift_coefficient: 1.7125362345714823
    aero_power_W: 0.012889368815005537
    damping_power_W: 0.00034863897651345746
    input_power_W: 0.013238007791573355
    rotation_amplitude_deg: 63.56042011594969
    alpha_midstroke_deg: 34.67747355464146
    flip_phase_deg: -7.1519534766002675
    flip_duration: 0.39525
    floquet_multipliers:
    - [0.33669049130855216, 0.23117575629470555]
    - [0.33669049130855216, -0.23117575629470555]
    - [0.00013466762515861304, 6.420156086807971e-05]
    - [0.00013466762515861304, -6.420156086807971e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.106398978727808e-12}
  stable: true
  collocation_multipliers:
  - [0.33669049130855216, 0.23117575629470555]
  - [0.33669049130855216, -0.23117575629470555]
  - [0.00013466762515861304, 6.420156086807971e-05]
  - [0.00013466762515861304, -6.420156086807971e-05]
  arclength: 2.0132498955000004
  newton_iterations: 2
- parameter: 6.831889313790125
  frequency_hz: 6.83188931379
  initial_state: [0.7145569884938248, -0.4806454804744609, 5.982345781084987, 58.25401246671389]
  metrics:
    stroke_amplitude_deg: 41.56364741937968
    mean_lift_N: 0.007168748208388077
    mean_lift_gf: 0.7310088774849798
    mean_drag_N: 0.005966232199433187
    lift_to_drag: 1.2015536721935047
    lift_coefficient: 1.6867353646258798
    aero_power_W: 0.013338481170095203
    damping_power_W: 0.0003727188570877333
    input_power_W: 0.013711200027223397
    rotation_amplitude_deg: 64.84953866353523
    alpha_midstroke_deg: 33.93718276205951
    flip_phase_deg: -7.655167957372626
    flip_duration: 0.4
    floquet_multipliers:
    - [0.23198043681783914, 0.0]
    - [0.055929031495109485, 0.0]
    - [0.0011254756302367806, 0.0]
    - [0.0002561967336974706, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9509305307752746e-12}
  stable: true
  collocation_multipliers:
  - [0.23198043681783914, 0.0]
  - [0.055929031495109485, 0.0]
  - [0.0011254756302367806, 0.0]
  - [0.0002561967336974706, 0.0]
  arclength: 2.1188748955000003
  newton_iterations: 3
- parameter: 6.836888155691301
  frequency_hz: 6.83688815569
  initial_state: [0.7156607502174562, -0.4864050157855968, 6.089164136749739, 58.23117862002828]
  metrics:
    stroke_amplitude_deg: 41.644912546337174
    mean_lift_N: 0.0072031962042845635
    mean_lift_gf: 0.7345215954770042
    mean_drag_N: 0.006008121296726915
    lift_to_drag: 1.1989099168501638
    lift_coefficient: 1.685764702514941
    aero_power_W: 0.013450636538909306
    damping_power_W: 0.00037706651979913517
    input_power_W: 0.013827703061468124
    rotation_amplitude_deg: 64.99912639812828
    alpha_midstroke_deg: 34.07325700458065
    flip_phase_deg: -7.716133171285966
    flip_duration: 0.40725000000000006
    floquet_multipliers:
    - [1.5151054722992159, 0.0]
    - [0.33864285562213103, 0.0]
    - [1.4753380671995305e-05, 0.0]
    - [0.00047084647252283507, 0.0]
    stable: false
    periodicity_residual: 5.7962199480197185e-06
  verification: {status: verified, energy_balance_error: 1.9957636995139327e-10}
  stable: false
  collocation_multipliers:
  - [1.518350764487669, 0.0]
  - [0.33860734121817476, 0.0]
  - [0.00047182398160879724, 0.0]
  - [1.4743838867620798e-05, 0.0]
  arclength: 2.1360389580000003
  newton_iterations: 5
- parameter: 6.836055246270429
  frequency_hz: 6.83605524627
  initial_state: [0.7159675841048971, -0.488454540935957, 6.130914242248014, 58.21182090678251]
  metrics:
    stroke_amplitude_deg: 41.669943515080114
    mean_lift_N: 0.0072114836248447015
    mean_lift_gf: 0.7353666771878982
    mean_drag_N: 0.006027327647204402
    lift_to_drag: 1.1964645108001613
    lift_coefficient: 1.6860880160129121
    aero_power_W: 0.01349266442152982
    damping_power_W: 0.0003785133809232835
    input_power_W: 0.013871177814140783
    rotation_amplitude_deg: 65.02689000829714
    alpha_midstroke_deg: 34.14999641150402
    flip_phase_deg: -7.730353309980204
    flip_duration: 0.41050000000000003
    floquet_multipliers:
    - [1.5849004110741467, 0.0]
    - [0.3239184086643523, 0.0]
    - [0.0006069183890453518, 0.0]
    - [1.109210279741661e-05, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.425874105239694e-10}
  stable: false
  collocation_multipliers:
  - [1.5849004110741467, 0.0]
  - [0.3239184086643523, 0.0]
  - [0.0006069183890453518, 0.0]
  - [1.109210279741661e-05, 0.0]
  arclength: 2.147195598625
  newton_iterations: 4
- parameter: 6.8353282232286325
  frequency_hz: 6.83532822323
  initial_state: [0.716407842741532, -0.4910546124503422, 6.18329130022551, 58.194116038906735]
  metrics:
    stroke_amplitude_deg: 41.70437484553449
    mean_lift_N: 0.007222894443660583
    mean_lift_gf: 0.736530256882889
    mean_drag_N: 0.006051882618829207
    lift_to_drag: 1.19349546225302
    lift_coefficient: 1.68632726189581
    aero_power_W: 0.013546970434589871
    damping_power_W: 0.0003804672426982272
    input_power_W: 0.01392743770695409
    rotation_amplitude_deg: 65.05557354618095
    alpha_midstroke_deg: 34.22072102578244
    flip_phase_deg: -7.749635904804891
    flip_duration: 0.41400000000000003
    floquet_multipliers:
    - [1.181154480206036, 0.0]
    - [0.3003055314894488, 0.0]
    - [0.0008573114392807882, 0.0]
    - [1.1160743072719756e-05, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.130039428340742e-09}
  stable: false
  collocation_multipliers:
  - [1.181154480206036, 0.0]
  - [0.3003055314894488, 0.0]
  - [0.0008573114392807882, 0.0]
  - [1.1160743072719756e-05, 0.0]
  arclength: 2.1616992314375003
  newton_iterations: 4
- parameter: 6.835566770486097
  frequency_hz: 6.83556677049
  initial_state: [0.7170927747070032, -0.4944739008963501, 6.250431051721614, 58.184382762156524]
  metrics:
    stroke_amplitude_deg: 41.7551644109051
    mean_lift_N: 0.007240423421534487
    mean_lift_gf: 0.7383177151763841
    mean_drag_N: 0.006083489754312846
    lift_to_drag: 1.1901759868012338
    lift_coefficient: 1.686192214872313
    aero_power_W: 0.013619728153674744
    damping_power_W: 0.00038325938136374017
    input_power_W: 0.01400298761356328
    rotation_amplitude_deg: 65.08739141024371
    alpha_midstroke_deg: 34.26644097396011
    flip_phase_deg: -7.778859218357614
    flip_duration: 0.41875
    floquet_multipliers:
    - [0.7095538684931173, 0.0]
    - [0.2721702021320447, 0.0]
    - [1.2927882493431088e-05, 0.0]
    - [0.0013004070794727428, 0.0]
    stable: true
    periodicity_residual: 1.8149163459343583e-07
  verification: {status: verified, energy_balance_error: 5.607717268003957e-09}
  stable: true
  collocation_multipliers:
  - [0.7069026604474546, 0.0]
  - [0.2722142946417431, 0.0]
  - [0.0012956942964916017, 0.0]
  - [1.2930509659079071e-05, 0.0]
  arclength: 2.1805539540937504
  newton_iterations: 4
- parameter: 6.837923073131567
  frequency_hz: 6.83792307313
  initial_state: [0.7181655669852214, -0.4990135633312841, 6.3369340112297055, 58.19102995767263]
  metrics:
    stroke_amplitude_deg: 41.83104111230069
    mean_lift_N: 0.007267912642746555
    mean_lift_gf: 0.7411208356315924
    mean_drag_N: 0.0061240537795016195
    lift_to_drag: 1.1867813223772872
    lift_coefficient: 1.68529720743882
    aero_power_W: 0.013718451651545706
    damping_power_W: 0.00038730263967790246
    input_power_W: 0.014105755137072185
    rotation_amplitude_deg: 65.12452297284356
    alpha_midstroke_deg: 34.25874230443503
    flip_phase_deg: -7.823870533542368
    flip_duration: 0.42375
    floquet_multipliers:
    - [0.35598899588764743, 0.0]
    - [0.23875595971942273, 0.0]
    - [0.0023231557859702155, 0.0]
    - [1.5664357784893378e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.996478515470502e-08}
  stable: true
  collocation_multipliers:
  - [0.35598899588764743, 0.0]
  - [0.23875595971942273, 0.0]
  - [0.0023231557859702155, 0.0]
  - [1.5664357784893378e-05, 0.0]
  arclength: 2.2050650935468754
  newton_iterations: 5
- parameter: 6.84400880563945
  frequency_hz: 6.84400880564
  initial_state: [0.719820416046492, -0.5050465376994125, 6.448652482461432, 58.22475806237518]
  metrics:
    stroke_amplitude_deg: 41.94380902961219
    mean_lift_N: 0.007310673695908942
    mean_lift_gf: 0.7454812495509621
    mean_drag_N: 0.006175970542032942
    lift_to_drag: 1.1837287186124579
    lift_coefficient: 1.683112390820063
    aero_power_W: 0.013853173155853915
    damping_power_W: 0.0003931471037435216
    input_power_W: 0.01424631982881587
    rotation_amplitude_deg: 65.1683115935042
    alpha_midstroke_deg: 34.139638181116034
    flip_phase_deg: -7.892139557907842
    flip_duration: 0.42925
    floquet_multipliers:
    - [0.19815617511927608, 0.0]
    - [0.11699812384450003, 0.0]
    - [0.006375220731934934, 0.0]
    - [1.9595934075711494e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.0238094541701564e-08}
  stable: true
  collocation_multipliers:
  - [0.19815617511927608, 0.0]
  - [0.11699812384450003, 0.0]
  - [0.006375220731934934, 0.0]
  - [1.9595934075711494e-05, 0.0]
  arclength: 2.236929574835938
  newton_iterations: 5
- parameter: 6.856129525204273
  frequency_hz: 6.8561295252
  initial_state: [0.7223271263881677, -0.5130603956684434, 6.593717240802226, 58.297743221525046]
  metrics:
    stroke_amplitude_deg: 42.10987288965297
    mean_lift_N: 0.0073762721189524795
    mean_lift_gf: 0.7521704271032901
    mean_drag_N: 0.006242338593259284
    lift_to_drag: 1.1816520377343294
    lift_coefficient: 1.6788952982572165
    aero_power_W: 0.014038019837714508
    damping_power_W: 0.00040154662262158045
    input_power_W: 0.014439564990593031
    rotation_amplitude_deg: 65.22068825611947
    alpha_midstroke_deg: 33.86697317202104
    flip_phase_deg: -7.993580565335651
    flip_duration: 0.26125
    floquet_multipliers:
    - [0.1469585938901274, 0.0]
    - [-0.004645730665450314, 0.026859574897309592]
    - [-0.004645730665450314, -0.026859574897309592]
    - [2.4783479158347e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0178582648815487e-07}
  stable: true
  collocation_multipliers:
  - [0.1469585938901274, 0.0]
  - [-0.004645730665450314, 0.026859574897309592]
  - [-0.004645730665450314, -0.026859574897309592]
  - [2.4783479158347e-05, 0.0]
  arclength: 2.278353400511719
  newton_iterations: 6
- parameter: 6.871266261003088
  frequency_hz: 6.871266261
  initial_state: [0.7250122267922787, -0.520819009248106, 6.732459264530518, 58.38618805338927]
  metrics:
    stroke_amplitude_deg: 42.28448918818652
    mean_lift_N: 0.0074474859948992795
    mean_lift_gf: 0.7594322214924851
    mean_drag_N: 0.006304517242580303
    lift_to_drag: 1.1812936198507697
    lift_coefficient: 1.673734367650273
    aero_power_W: 0.014223022926782292
    damping_power_W: 0.0004102102503113
    input_power_W: 0.014633242675970822
    rotation_amplitude_deg: 65.2669862069341
    alpha_midstroke_deg: 33.53182309870456
    flip_phase_deg: -8.100028898091459
    flip_duration: 0.25275000000000003
    floquet_multipliers:
    - [0.11267897999076279, 0.0]
    - [-0.022922193756921012, 0.01483806965869977]
    - [-0.022922193756921012, -0.01483806965869977]
    - [3.0102968092854275e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.491300281733614e-07}
  stable: true
  collocation_multipliers:
  - [0.11267897999076279, 0.0]
  - [-0.022922193756921012, 0.01483806965869977]
  - [-0.022922193756921012, -0.01483806965869977]
  - [3.0102968092854275e-05, 0.0]
  arclength: 2.3197772261875
  newton_iterations: 4
- parameter: 6.895346474040114
  frequency_hz: 6.89534647404
  initial_state: [0.7288839235869214, -0.5311281611436998, 6.916435805387788, 58.51585338770912]
  metrics:
    stroke_amplitude_deg: 42.533147146509585
    mean_lift_N: 0.007551591991868136
    mean_lift_gf: 0.7700480787902225
    mean_drag_N: 0.006384872729039916
    lift_to_drag: 1.1827317962849446
    lift_coefficient: 1.6656504432200807
    aero_power_W: 0.014477524764562455
    damping_power_W: 0.0004223477343629562
    input_power_W: 0.014899916284973995
    rotation_amplitude_deg: 65.32468326697405
    alpha_midstroke_deg: 32.943110064171506
    flip_phase_deg: -8.249997263812263
    flip_duration: 0.24500000000000002
    floquet_multipliers:
    - [0.04048156056049924, 0.0]
    - [-0.030591892742650006, 0.02380367052817605]
    - [-0.030591892742650006, -0.02380367052817605]
    - [3.828162412931148e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9386774895917502e-06}
  stable: true
  collocation_multipliers:
  - [0.04048156056049924, 0.0]
  - [-0.030591892742650006, 0.02380367052817605]
  - [-0.030591892742650006, -0.02380367052817605]
  - [3.828162412931148e-05, 0.0]
  arclength: 2.373628199566016
  newton_iterations: 4
- parameter: 6.932651150934123
  frequency_hz: 6.93265115093
  initial_state: [0.7344479228256081, -0.5448273145958393, 7.163190374287067, 58.689700856296525]
  metrics:
    stroke_amplitude_deg: 42.88715673332226
    mean_lift_N: 0.007703466456175099
    mean_lift_gf: 0.7855349641493373
    mean_drag_N: 0.006488864519808542
    lift_to_drag: 1.1871825082275558
    lift_coefficient: 1.6532767664221775
    aero_power_W: 0.014830315156249385
    damping_power_W: 0.00043934148718387234
    input_power_W: 0.0152697247010829
    rotation_amplitude_deg: 65.3961953786542
    alpha_midstroke_deg: 32.08833593324174
    flip_phase_deg: -8.459121407677017
    flip_duration: 0.23700000000000004
    floquet_multipliers:
    - [-0.04559714275947229, 0.08712109255340424]
    - [-0.04559714275947229, -0.08712109255340424]
    - [0.004261462894704342, 0.0]
    - [5.119420387002344e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.457031870255232e-06}
  stable: true
  collocation_multipliers:
  - [-0.04559714275947229, 0.08712109255340424]
  - [-0.04559714275947229, -0.08712109255340424]
  - [0.004261462894704342, 0.0]
  - [5.119420387002344e-05, 0.0]
  arclength: 2.443634464958086
  newton_iterations: 4
- parameter: 6.9890205171065025
  frequency_hz: 6.98902051711
  initial_state: [0.7424097579506543, -0.5630013265059794, 7.498821379301019, 58.894382009047455]
  metrics:
    stroke_amplitude_deg: 43.390648850713895
    mean_lift_N: 0.007924328741636033
    mean_lift_gf: 0.8080566494813247
    mean_drag_N: 0.006623785890593471
    lift_to_drag: 1.1963443372904734
    lift_coefficient: 1.6347454429199164
    aero_power_W: 0.015323428682220638
    damping_power_W: 0.0004630786661163857
    input_power_W: 0.015786557937030182
    rotation_amplitude_deg: 65.48343739732341
    alpha_midstroke_deg: 30.81586314346161
    flip_phase_deg: -8.746812718484229
    flip_duration: 0.229
    floquet_multipliers:
    - [-0.057718765097422166, 0.11247972787922016]
    - [-0.057718765097422166, -0.11247972787922016]
    - [0.001410131828957743, 0.0]
    - [8.338085508905858e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.204542330298248e-06}
  stable: true
  collocation_multipliers:
  - [-0.057718765097422166, 0.11247972787922016]
  - [-0.057718765097422166, -0.11247972787922016]
  - [0.001410131828957743, 0.0]
  - [8.338085508905858e-05, 0.0]
  arclength: 2.5346426099677775
  newton_iterations: 4
- parameter: 7.072017906666512
  frequency_hz: 7.07201790667
  initial_state: [0.7537057060809581, -0.5868964754734127, 7.963100992826413, 59.06465798025102]
  metrics:
    stroke_amplitude_deg: 44.10356418690756
    mean_lift_N: 0.008244053776624787
    mean_lift_gf: 0.8406595296686215
    mean_drag_N: 0.006800420119107696
    lift_to_drag: 1.212285951784184
    lift_coefficient: 1.607752923416856
    aero_power_W: 0.01602158671935558
    damping_power_W: 0.0004960118125568877
    input_power_W: 0.016517210363040116
    rotation_amplitude_deg: 65.59208428430745
    alpha_midstroke_deg: 29.0174221385831
    flip_phase_deg: -9.133968644698683
    flip_duration: 0.221
    floquet_multipliers:
    - [-0.07921187207605399, 0.1393738358824714]
    - [-0.07921187207605399, -0.1393738358824714]
    - [0.000291864459170408, 0.0]
    - [0.00021625370001502695, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.350087356273657e-05}
  stable: true
  collocation_multipliers:
  - [-0.07921187207605399, 0.1393738358824714]
  - [-0.07921187207605399, -0.1393738358824714]
  - [0.000291864459170408, 0.0]
  - [0.00021625370001502695, 0.0]
  arclength: 2.6529531984803763
  newton_iterations: 4
- parameter: 7.128071859442165
  frequency_hz: 7.12807185944
  initial_state: [0.7609431460116028, -0.6011907159259223, 8.265997727184246, 59.032539335640905]
  metrics:
    stroke_amplitude_deg: 44.5623536281026
    mean_lift_N: 0.00845860462048747
    mean_lift_gf: 0.8625376270681089
    mean_drag_N: 0.006911066049837173
    lift_to_drag: 1.2239218319562664
    lift_coefficient: 1.5904899034776954
    aero_power_W: 0.016488839167333836
    damping_power_W: 0.0005165570590601952
    input_power_W: 0.017005783818485318
    rotation_amplitude_deg: 65.65409182394963
    alpha_midstroke_deg: 27.885176337090876
    flip_phase_deg: -9.37053980881308
    flip_duration: 0.2175
    floquet_multipliers:
    - [-0.10408396357803035, 0.1700799235945121]
    - [-0.10408396357803035, -0.1700799235945121]
    - [0.000530120762014892, 0.0]
    - [7.005287398895038e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.2791780456793684e-05}
  stable: true
  collocation_multipliers:
  - [-0.10408396357803035, 0.1700799235945121]
  - [-0.10408396357803035, -0.1700799235945121]
  - [0.000530120762014892, 0.0]
  - [7.005287398895038e-05, 0.0]
  arclength: 2.7298550810135653
  newton_iterations: 3
- parameter: 7.178457381977219
  frequency_hz: 7.17845738198
  initial_state: [0.7650789410153054, -0.6091647383930691, 8.552932523903861, 58.18723578978278]
  metrics:
    stroke_amplitude_deg: 44.85183461900949
    mean_lift_N: 0.008651732370503477
    mean_lift_gf: 0.882231176854836
    mean_drag_N: 0.007025827706860067
    lift_to_drag: 1.2314182373211153
    lift_coefficient: 1.5834084960401378
    aero_power_W: 0.01698103872952085
    damping_power_W: 0.0005280243939292313
    input_power_W: 0.01750921276706649
    rotation_amplitude_deg: 65.69508483842556
    alpha_midstroke_deg: 26.953726581921398
    flip_phase_deg: -9.514397279208886
    flip_duration: 0.21975
    floquet_multipliers:
    - [0.4529093311571485, 0.0]
    - [-0.013866237592911924, 0.026239480057605402]
    - [-0.013866237592911924, -0.026239480057605402]
    - [3.546754303572723e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.546564508579456e-06}
  stable: true
  collocation_multipliers:
  - [0.4529093311571485, 0.0]
  - [-0.013866237592911924, 0.026239480057605402]
  - [-0.013866237592911924, -0.026239480057605402]
  - [3.546754303572723e-06, 0.0]
  arclength: 2.7798413046601382
  newton_iterations: 5
- parameter: 7.184796221188172
  frequency_hz: 7.18479622119
  initial_state: [0.7648375203915762, -0.6094127701091046, 8.602112484956113, 57.81603175476727]
  metrics:
    stroke_amplitude_deg: 44.85064047880923
    mean_lift_N: 0.008676359973160588
    mean_lift_gf: 0.8847424934264594
    mean_drag_N: 0.007047513256739985
    lift_to_drag: 1.2311236115608344
    lift_coefficient: 1.5851994933075306
    aero_power_W: 0.017070603911888825
    damping_power_W: 0.0005275489643227355
    input_power_W: 0.017597717742528024
    rotation_amplitude_deg: 65.69795646166489
    alpha_midstroke_deg: 26.830394463772176
    flip_phase_deg: -9.522719178369227
    flip_duration: 0.22175000000000003
    floquet_multipliers:
    - [0.535381303676466, 0.0]
    - [0.02534988351720156, 0.0]
    - [0.00031976983046226354, 0.0]
    - [0.00031474617256604714, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.4726711151009286e-05}
  stable: true
  collocation_multipliers:
  - [0.535381303676466, 0.0]
  - [0.02534988351720156, 0.0]
  - [0.00031976983046226354, 0.0]
  - [0.00031474617256604714, 0.0]
  arclength: 2.7960868273452744
  newton_iterations: 5
- parameter: 7.188828366307047
  frequency_hz: 7.18882836631
  initial_state: [0.7646818619232303, -0.6097730296683594, 8.634802311574218, 57.581736479614946]
  metrics:
    stroke_amplitude_deg: 44.85011747923953
    mean_lift_N: 0.008691946322546716
    mean_lift_gf: 0.8863318587434766
    mean_drag_N: 0.007060986742697183
    lift_to_drag: 1.2309818215614625
    lift_coefficient: 1.5863032245059039
    aero_power_W: 0.01712679960819257
    damping_power_W: 0.000527284850378955
    input_power_W: 0.01765365305528847
    rotation_amplitude_deg: 65.6990693217189
    alpha_midstroke_deg: 26.759837521457456
    flip_phase_deg: -9.531422287877938
    flip_duration: 0.22325
    floquet_multipliers:
    - [0.46808384506519696, 0.0]
    - [-0.0056634516024388765, 0.03270074327135108]
    - [-0.0056634516024388765, -0.03270074327135108]
    - [2.6817769356199156e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.443705456908492e-05}
  stable: true
  collocation_multipliers:
  - [0.46808384506519696, 0.0]
  - [-0.0056634516024388765, 0.03270074327135108]
  - [-0.0056634516024388765, -0.03270074327135108]
  - [2.6817769356199156e-06, 0.0]
  arclength: 2.806646417090613
  newton_iterations: 4
- parameter: 7.194451761590222
  frequency_hz: 7.19445176159
  initial_state: [0.7645444207598702, -0.6105550988927896, 8.679604823403043, 57.28981804620431]
  metrics:
    stroke_amplitude_deg: 44.85349880872088
    mean_lift_N: 0.00871331349523545
    mean_lift_gf: 0.8885107039850969
    mean_drag_N: 0.0070781234900614476
    lift_to_drag: 1.2310202707638556
    lift_coefficient: 1.58747848838441
    aero_power_W: 0.017199763303623557
    damping_power_W: 0.0005271280340325519
    input_power_W: 0.017727186897062663
    rotation_amplitude_deg: 65.70073812819912
    alpha_midstroke_deg: 26.671125454233337
    flip_phase_deg: -9.548208264515122
    flip_duration: 0.22475
    floquet_multipliers:
    - [0.3911259576444689, 0.0]
    - [-0.0012027477114555792, 0.002949655689289101]
    - [-0.0012027477114555792, -0.002949655689289101]
    - [0.0003469618680117222, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.667266263227706e-05}
  stable: true
  collocation_multipliers:
  - [0.3911259576444689, 0.0]
  - [-0.0012027477114555792, 0.002949655689289101]
  - [-0.0012027477114555792, -0.002949655689289101]
  - [0.0003469618680117222, 0.0]
  arclength: 2.820373883759553
  newton_iterations: 4
- parameter: 7.201858383494957
  frequency_hz: 7.20185838349
  initial_state: [0.7644366029702272, -0.6120830668096232, 8.744837915202238, 56.913986436630445]
  metrics:
    stroke_amplitude_deg: 44.863407305067234
    mean_lift_N: 0.008742619663907582
    mean_lift_gf: 0.8914991015186207
    mean_drag_N: 0.007102539700136114
    lift_to_drag: 1.230914578870997
    lift_coefficient: 1.5888412009616257
    aero_power_W: 0.01730117947968552
    damping_power_W: 0.0005273648107421527
    input_power_W: 0.017829047803037255
    rotation_amplitude_deg: 65.70468256373985
    alpha_midstroke_deg: 26.55677266952967
    flip_phase_deg: -9.576848559600982
    flip_duration: 0.22675
    floquet_multipliers:
    - [0.27538513141555826, 0.0]
    - [-0.005571217622482216, 0.016454021672170416]
    - [-0.005571217622482216, -0.016454021672170416]
    - [1.660032731760577e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8241138570317553e-05}
  stable: true
  collocation_multipliers:
  - [0.27538513141555826, 0.0]
  - [-0.005571217622482216, 0.016454021672170416]
  - [-0.005571217622482216, -0.016454021672170416]
  - [1.660032731760577e-05, 0.0]
  arclength: 2.8382195904291754
  newton_iterations: 5
- parameter: 7.20654907376133
  frequency_hz: 7.20654907376
  initial_state: [0.7644076355732101, -0.6133370220405592, 8.790432856767584, 56.67735087342782]
  metrics:
    stroke_amplitude_deg: 44.87286005034658
    mean_lift_N: 0.00876199636892812
    mean_lift_gf: 0.893474975544974
    mean_drag_N: 0.007119503806545795
    lift_to_drag: 1.2307032353676375
    lift_coefficient: 1.5896204508809162
    aero_power_W: 0.017369915447534055
    damping_power_W: 0.0005277943082436625
    input_power_W: 0.017897627493753995
    rotation_amplitude_deg: 65.70726536538311
    alpha_midstroke_deg: 26.469577487620267
    flip_phase_deg: -9.598494611523302
    flip_duration: 0.22825
    floquet_multipliers:
    - [0.2150634152674524, 0.0]
    - [0.013520492639396357, 0.0]
    - [0.010531427664050677, 0.0]
    - [4.485095192934645e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.596252981046623e-06}
  stable: true
  collocation_multipliers:
  - [0.2150634152674524, 0.0]
  - [0.013520492639396357, 0.0]
  - [0.010531427664050677, 0.0]
  - [4.485095192934645e-05, 0.0]
  arclength: 2.84981929976443
  newton_iterations: 4
- parameter: 7.2130536554139715
  frequency_hz: 7.21305365541
  initial_state: [0.7644482705469161, -0.6152788080445756, 8.852963349452514, 56.38104281918954]
  metrics:
    stroke_amplitude_deg: 44.89016472457905
    mean_lift_N: 0.008788837301572355
    mean_lift_gf: 0.8962119889638516
    mean_drag_N: 0.007141923448727541
    lift_to_drag: 1.2305980825289076
    lift_coefficient: 1.590388667457214
    aero_power_W: 0.017461475625790333
    damping_power_W: 0.000528620505183135
    input_power_W: 0.017989585768637878
    rotation_amplitude_deg: 65.7136962295235
    alpha_midstroke_deg: 26.328724529377816
    flip_phase_deg: -9.631632426953908
    flip_duration: 0.22975
    floquet_multipliers:
    - [0.1556860194288707, 0.0]
    - [0.012807017716677641, 0.023136518729052372]
    - [0.012807017716677641, -0.023136518729052372]
    - [1.2655190401526639e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.8369877002954534e-05}
  stable: true
  collocation_multipliers:
  - [0.1556860194288707, 0.0]
  - [0.012807017716677641, 0.023136518729052372]
  - [0.012807017716677641, -0.023136518729052372]
  - [1.2655190401526639e-05, 0.0]
  arclength: 2.8648989219002607
  newton_iterations: 4
- parameter: 7.222296801283557
  frequency_hz: 7.22229680128
  initial_state: [0.7646400006678328, -0.6182414924657106, 8.937467782016858, 56.023150333448505]
  metrics:
    stroke_amplitude_deg: 44.92096953601287
    mean_lift_N: 0.008826244016689362
    mean_lift_gf: 0.9000264123517574
    mean_drag_N: 0.007170444413396836
    lift_to_drag: 1.2309200807970742
    lift_coefficient: 1.5908879608146334
    aero_power_W: 0.017580844966292013
    damping_power_W: 0.0005300418687779636
    input_power_W: 0.018111145533226534
    rotation_amplitude_deg: 65.72025794119286
    alpha_midstroke_deg: 26.18020290283608
    flip_phase_deg: -9.682330703071546
    flip_duration: 0.23175
    floquet_multipliers:
    - [0.048741637189442445, 0.05233690085763038]
    - [0.048741637189442445, -0.05233690085763038]
    - [0.0006408398807049589, 0.0]
    - [0.00041524174025488783, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4283920146456759e-05}
  stable: true
  collocation_multipliers:
  - [0.048741637189442445, 0.05233690085763038]
  - [0.048741637189442445, -0.05233690085763038]
  - [0.0006408398807049589, 0.0]
  - [0.00041524174025488783, 0.0]
  arclength: 2.8845024306768408
  newton_iterations: 5
- parameter: 7.234609531347757
  frequency_hz: 7.23460953135
  initial_state: [0.7650225225264385, -0.622756799373987, 9.056435743762405, 55.5741840516238]
  metrics:
    stroke_amplitude_deg: 44.97053332444636
    mean_lift_N: 0.008877628634588703
    mean_lift_gf: 0.9052661851487208
    mean_drag_N: 0.007210207744821923
    lift_to_drag: 1.23125836990817
    lift_coefficient: 1.5911945273012695
    aero_power_W: 0.017744952491991962
    damping_power_W: 0.0005325699432205736
    input_power_W: 0.018277931233562153
    rotation_amplitude_deg: 65.7300237579539
    alpha_midstroke_deg: 25.955004714955734
    flip_phase_deg: -9.75674567647647
    flip_duration: 0.23425
    floquet_multipliers:
    - [0.03372537045494503, 0.08050669101141984]
    - [0.03372537045494503, -0.08050669101141984]
    - [0.0002503162366673475, 0.00034069938381846803]
    - [0.0002503162366673475, -0.00034069938381846803]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.2365679375485292e-05}
  stable: true
  collocation_multipliers:
  - [0.03372537045494503, 0.08050669101141984]
  - [0.03372537045494503, -0.08050669101141984]
  - [0.0002503162366673475, 0.00034069938381846803]
  - [0.0002503162366673475, -0.00034069938381846803]
  arclength: 2.9099869920863948
  newton_iterations: 9
- parameter: 7.241746442900726
  frequency_hz: 7.2417464429
  initial_state: [0.7653029857457258, -0.6256025625273703, 9.12769515699835, 55.32905779412961]
  metrics:
    stroke_amplitude_deg: 45.00306151053154
    mean_lift_N: 0.008908035133860733
    mean_lift_gf: 0.9083667851774799
    mean_drag_N: 0.007233773782038318
    lift_to_drag: 1.2314506096361013
    lift_coefficient: 1.5911962415202296
    aero_power_W: 0.017841599196423523
    damping_power_W: 0.0005343041213659902
    input_power_W: 0.01837613120077173
    rotation_amplitude_deg: 65.73721706137576
    alpha_midstroke_deg: 25.825826230319223
    flip_phase_deg: -9.802552552209129
    flip_duration: 0.23550000000000001
    floquet_multipliers:
    - [-0.0010902283140912412, 0.09461383465062599]
    - [-0.0010902283140912412, -0.09461383465062599]
    - [0.0020351952325184954, 0.0]
    - [7.409574906746492e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.240103151891131e-05}
  stable: true
  collocation_multipliers:
  - [-0.0010902283140912412, 0.09461383465062599]
  - [-0.0010902283140912412, -0.09461383465062599]
  - [0.0020351952325184954, 0.0]
  - [7.409574906746492e-05, 0.0]
  arclength: 2.925277728932127
  newton_iterations: 4
- parameter: 7.251048678815624
  frequency_hz: 7.25104867882
  initial_state: [0.7657209517468291, -0.6295610101107898, 9.224140300231724, 55.01865427344449]
  metrics:
    stroke_amplitude_deg: 45.0492674031238
    mean_lift_N: 0.008948587800576648
    mean_lift_gf: 0.9125020063504508
    mean_drag_N: 0.007265680448539919
    lift_to_drag: 1.2316241904603606
    lift_coefficient: 1.5910724934896523
    aero_power_W: 0.01797132017628439
    damping_power_W: 0.000536876876204984
    input_power_W: 0.01850750959175574
    rotation_amplitude_deg: 65.74713373469389
    alpha_midstroke_deg: 25.63398742427631
    flip_phase_deg: -9.864931086860418
    flip_duration: 0.23700000000000004
    floquet_multipliers:
    - [-0.00023732472821012297, 0.101283619432484]
    - [-0.00023732472821012297, -0.101283619432484]
    - [-0.000342643219298731, 0.00011155196670207995]
    - [-0.000342643219298731, -0.00011155196670207995]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.7144961628932166e-05}
  stable: true
  collocation_multipliers:
  - [-0.00023732472821012297, 0.101283619432484]
  - [-0.00023732472821012297, -0.101283619432484]
  - [-0.000342643219298731, 0.00011155196670207995]
  - [-0.000342643219298731, -0.00011155196670207995]
  arclength: 2.945155686831579
  newton_iterations: 4
- parameter: 7.264147047469091
  frequency_hz: 7.26414704747
  initial_state: [0.7664221457611472, -0.63505446196332, 9.350896575546292, 54.65188984293186]
  metrics:
    stroke_amplitude_deg: 45.118295334313736
    mean_lift_N: 0.009004273933992946
    mean_lift_gf: 0.9181804116587158
    mean_drag_N: 0.00730539617464882
    lift_to_drag: 1.2325510785081812
    lift_coefficient: 1.5903277996970158
    aero_power_W: 0.018137822029001386
    damping_power_W: 0.0005405024992219283
    input_power_W: 0.018678693331826316
    rotation_amplitude_deg: 65.75857412088492
    alpha_midstroke_deg: 25.447380363491323
    flip_phase_deg: -9.952570614553837
    flip_duration: 0.23900000000000002
    floquet_multipliers:
    - [-0.016838781033605178, 0.10721500975087915]
    - [-0.016838781033605178, -0.10721500975087915]
    - [-0.0002672340649374858, 0.00020124669230650165]
    - [-0.0002672340649374858, -0.00020124669230650165]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9744614703502393e-05}
  stable: true
  collocation_multipliers:
  - [-0.016838781033605178, 0.10721500975087915]
  - [-0.016838781033605178, -0.10721500975087915]
  - [-0.0002672340649374858, 0.00020124669230650165]
  - [-0.0002672340649374858, -0.00020124669230650165]
  arclength: 2.9709970321008665
  newton_iterations: 5
- parameter: 7.272166055029852
  frequency_hz: 7.27216605503
  initial_state: [0.766889319759525, -0.6386644490576461, 9.433398507983107, 54.42715754104165]
  metrics:
    stroke_amplitude_deg: 45.16392472682993
    mean_lift_N: 0.009039556817952894
    mean_lift_gf: 0.9217782645401736
    mean_drag_N: 0.0073316624231928905
    lift_to_drag: 1.2329477676655258
    lift_coefficient: 1.5898230375559825
    aero_power_W: 0.01824593261791465
    damping_power_W: 0.0005430261088583553
    input_power_W: 0.018789072479654282
    rotation_amplitude_deg: 65.76777761569295
    alpha_midstroke_deg: 25.329269280181627
    flip_phase_deg: -10.008459487589937
    flip_duration: 0.23975
    floquet_multipliers:
    - [-0.03977897514712726, 0.10923437482814985]
    - [-0.03977897514712726, -0.10923437482814985]
    - [0.00023085874628070706, 0.00020607469150612384]
    - [0.00023085874628070706, -0.00020607469150612384]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.054204187056075e-06}
  stable: true
  collocation_multipliers:
  - [-0.03977897514712726, 0.10923437482814985]
  - [-0.03977897514712726, -0.10923437482814985]
  - [0.00023085874628070706, 0.00020607469150612384]
  - [0.00023085874628070706, -0.00020607469150612384]
  arclength: 2.9877939065259036
  newton_iterations: 3
- parameter: 7.282806907983972
  frequency_hz: 7.28280690798
  initial_state: [0.7675570305270676, -0.6435395781829447, 9.542901385502372, 54.14722860595891]
  metrics:
    stroke_amplitude_deg: 45.227168467363015
    mean_lift_N: 0.00908668392252521
    mean_lift_gf: 0.9265838918004834
    mean_drag_N: 0.007366135112821114
    lift_to_drag: 1.23357551597301
    lift_coefficient: 1.5889916102722306
    aero_power_W: 0.018388421600572205
    damping_power_W: 0.0005465340977672779
    input_power_W: 0.01893482209480054
    rotation_amplitude_deg: 65.7776864436982
    alpha_midstroke_deg: 25.200743871801855
    flip_phase_deg: -10.083321525430533
    flip_duration: 0.24125000000000002
    floquet_multipliers:
    - [-0.0362832587246788, 0.11089755734939126]
    - [-0.0362832587246788, -0.11089755734939126]
    - [-0.00017439075178268874, 0.0002534224861120532]
    - [-0.00017439075178268874, -0.0002534224861120532]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.055970120799889e-06}
  stable: true
  collocation_multipliers:
  - [-0.0362832587246788, 0.11089755734939126]
  - [-0.0362832587246788, -0.11089755734939126]
  - [-0.00017439075178268874, 0.0002534224861120532]
  - [-0.00017439075178268874, -0.0002534224861120532]
  arclength: 3.009629843278452
  newton_iterations: 4
- parameter: 7.29715522572608
  frequency_hz: 7.29715522573
  initial_state: [0.7685332866494825, -0.6501564129681533, 9.688421232912575, 53.805396812074655]
  metrics:
    stroke_amplitude_deg: 45.31621621615101
    mean_lift_N: 0.009150257770880636
    mean_lift_gf: 0.9330666201894261
    mean_drag_N: 0.007410976917819957
    lift_to_drag: 1.2346898219151805
    lift_coefficient: 1.5875647594073297
    aero_power_W: 0.018575884429483318
    damping_power_W: 0.0005514157268203862
    input_power_W: 0.01912756619044371
    rotation_amplitude_deg: 65.79336089074226
    alpha_midstroke_deg: 25.10699546316277
    flip_phase_deg: -10.184280320351236
    flip_duration: 0.24300000000000002
    floquet_multipliers:
    - [-0.04689636730705997, 0.11146374664585161]
    - [-0.04689636730705997, -0.11146374664585161]
    - [-0.0001601956494783412, 0.00024566189676992226]
    - [-0.0001601956494783412, -0.00024566189676992226]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3908415600748277e-05}
  stable: true
  collocation_multipliers:
  - [-0.04689636730705997, 0.11146374664585161]
  - [-0.04689636730705997, -0.11146374664585161]
  - [-0.0001601956494783412, 0.00024566189676992226]
  - [-0.0001601956494783412, -0.00024566189676992226]
  arclength: 3.0380165610567644
  newton_iterations: 4
- parameter: 7.316309631215996
  frequency_hz: 7.31630963122
  initial_state: [0.7699468756559599, -0.6592862660469758, 9.887302455403237, 53.3777922727046]
  metrics:
    stroke_amplitude_deg: 45.442572539193726
    mean_lift_N: 0.00923697090281403
    mean_lift_gf: 0.9419088988404838
    mean_drag_N: 0.007472126712305194
    lift_to_drag: 1.2361903455949788
    lift_coefficient: 1.5853756180420355
    aero_power_W: 0.018831127922311258
    damping_power_W: 0.0005584643268790996
    input_power_W: 0.019389648305356454
    rotation_amplitude_deg: 65.81409662362731
    alpha_midstroke_deg: 25.06875726409423
    flip_phase_deg: -10.3205710597327
    flip_duration: 0.24475
    floquet_multipliers:
    - [-0.07322664230178963, 0.11006417258739908]
    - [-0.07322664230178963, -0.11006417258739908]
    - [5.0877494481152226e-05, 0.0002615656142658437]
    - [5.0877494481152226e-05, -0.0002615656142658437]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8910357327647847e-06}
  stable: true
  collocation_multipliers:
  - [-0.07322664230178963, 0.11006417258739908]
  - [-0.07322664230178963, -0.11006417258739908]
  - [5.0877494481152226e-05, 0.0002615656142658437]
  - [5.0877494481152226e-05, -0.0002615656142658437]
  arclength: 3.074919294168571
  newton_iterations: 5
- parameter: 7.32817614409612
  frequency_hz: 7.3281761441
  initial_state: [0.7708789116433411, -0.6650035065336596, 10.010761077249796, 53.133787514960304]
  metrics:
    stroke_amplitude_deg: 45.524174146112806
    mean_lift_N: 0.009291256212908655
    mean_lift_gf: 0.9474444599234861
    mean_drag_N: 0.007509677971718926
    lift_to_drag: 1.2372376349424123
    lift_coefficient: 1.583839084635946
    aero_power_W: 0.01898896238554134
    damping_power_W: 0.0005630275234468701
    input_power_W: 0.01955192178769123
    rotation_amplitude_deg: 65.8270051392178
    alpha_midstroke_deg: 25.054877907209843
    flip_phase_deg: -10.404710763844353
    flip_duration: 0.24575000000000002
    floquet_multipliers:
    - [-0.08254357587023964, 0.10838231657277925]
    - [-0.08254357587023964, -0.10838231657277925]
    - [5.4693893312373014e-05, 0.00025096045741834414]
    - [5.4693893312373014e-05, -0.00025096045741834414]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.4841228252769238e-06}
  stable: true
  collocation_multipliers:
  - [-0.08254357587023964, 0.10838231657277925]
  - [-0.08254357587023964, -0.10838231657277925]
  - [5.4693893312373014e-05, 0.00025096045741834414]
  - [5.4693893312373014e-05, -0.00025096045741834414]
  arclength: 3.098906070691245
  newton_iterations: 4
- parameter: 7.343935022825637
  frequency_hz: 7.34393502283
  initial_state: [0.7721764376284593, -0.6726752213203994, 10.175939982128044, 52.82884102901408]
  metrics:
    stroke_amplitude_deg: 45.63631835214834
    mean_lift_N: 0.009364191301828733
    mean_lift_gf: 0.9548817691901651
    mean_drag_N: 0.007559649928973282
    lift_to_drag: 1.2387070022831779
    lift_coefficient: 1.5816267262237607
    aero_power_W: 0.019199710524531195
    damping_power_W: 0.0005693077826909379
    input_power_W: 0.01976876752676275
    rotation_amplitude_deg: 65.84548804440718
    alpha_midstroke_deg: 25.02421909253778
    flip_phase_deg: -10.516018285143685
    flip_duration: 0.2465
    floquet_multipliers:
    - [-0.08441436562595866, 0.10750410210211518]
    - [-0.08441436562595866, -0.10750410210211518]
    - [-2.4616379020385704e-05, 0.00025258843097790944]
    - [-2.4616379020385704e-05, -0.00025258843097790944]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2685690144410675e-05}
  stable: true
  collocation_multipliers:
  - [-0.08441436562595866, 0.10750410210211518]
  - [-0.08441436562595866, -0.10750410210211518]
  - [-2.4616379020385704e-05, 0.00025258843097790944]
  - [-2.4616379020385704e-05, -0.00025258843097790944]
  arclength: 3.130088880170721
  newton_iterations: 4
- parameter: 7.365224796215589
  frequency_hz: 7.36522479622
  initial_state: [0.7740245216155811, -0.6830293947604091, 10.397978008288023, 52.45606648306075]
  metrics:
    stroke_amplitude_deg: 45.79310963884385
    mean_lift_N: 0.009463579704500177
    mean_lift_gf: 0.9650165657487701
    mean_drag_N: 0.007625775410008434
    lift_to_drag: 1.2409990060918552
    lift_coefficient: 1.5783224373017457
    aero_power_W: 0.019482107812471373
    damping_power_W: 0.000578025459813092
    input_power_W: 0.02006023365474607
    rotation_amplitude_deg: 65.8668158427762
    alpha_midstroke_deg: 24.99496589534479
    flip_phase_deg: -10.664072591247093
    flip_duration: 0.24725000000000003
    floquet_multipliers:
    - [-0.08585197554380264, 0.10643953066033231]
    - [-0.08585197554380264, -0.10643953066033231]
    - [-0.00012604005175714637, 0.0002134931517839265]
    - [-0.00012604005175714637, -0.0002134931517839265]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.00405246181681e-06}
  stable: true
  collocation_multipliers:
  - [-0.08585197554380264, 0.10643953066033231]
  - [-0.08585197554380264, -0.10643953066033231]
  - [-0.00012604005175714637, 0.0002134931517839265]
  - [-0.00012604005175714637, -0.0002134931517839265]
  arclength: 3.1706265324940404
  newton_iterations: 5
- parameter: 7.378403502579388
  frequency_hz: 7.37840350258
  initial_state: [0.7752164682294588, -0.6894654798596597, 10.536312527320826, 52.24086449363297]
  metrics:
    stroke_amplitude_deg: 45.893237815191235
    mean_lift_N: 0.009525911947139426
    mean_lift_gf: 0.9713726855898218
    mean_drag_N: 0.007666606994209244
    lift_to_drag: 1.2425199249595753
    lift_coefficient: 1.5761477740000158
    aero_power_W: 0.019658160335228998
    damping_power_W: 0.0005836057767189264
    input_power_W: 0.020241954649300058
    rotation_amplitude_deg: 65.88227325122539
    alpha_midstroke_deg: 24.9871435796082
    flip_phase_deg: -10.754550468995758
    flip_duration: 0.24750000000000003
    floquet_multipliers:
    - [-0.1125665884628361, 0.09926122605960773]
    - [-0.1125665884628361, -0.09926122605960773]
    - [4.631483926044333e-05, 0.00022018495684642217]
    - [4.631483926044333e-05, -0.00022018495684642217]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.314187063426834e-06}
  stable: true
  collocation_multipliers:
  - [-0.1125665884628361, 0.09926122605960773]
  - [-0.1125665884628361, -0.09926122605960773]
  - [4.631483926044333e-05, 0.00022018495684642217]
  - [4.631483926044333e-05, -0.00022018495684642217]
  arclength: 3.196976006504198
  newton_iterations: 3
- parameter: 7.395798970488986
  frequency_hz: 7.39579897049
  initial_state: [0.7768471712426835, -0.6980795979466041, 10.722939083244375, 51.96597867686292]
  metrics:
    stroke_amplitude_deg: 46.029858814811085
    mean_lift_N: 0.009609850239958442
    mean_lift_gf: 0.9799320093975457
    mean_drag_N: 0.00772179772172743
    lift_to_drag: 1.2445094505542988
    lift_coefficient: 1.5731846837539067
    aero_power_W: 0.01989658129684784
    damping_power_W: 0.0005912996585880755
    input_power_W: 0.02048740142855656
    rotation_amplitude_deg: 65.90045518662042
    alpha_midstroke_deg: 25.001923475403622
    flip_phase_deg: -10.873231162092543
    flip_duration: 0.24775
    floquet_multipliers:
    - [-0.14482035166828527, 0.08329442291201376]
    - [-0.14482035166828527, -0.08329442291201376]
    - [0.00035057680996216327, 0.0]
    - [0.00011526035544157466, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.3405939549165696e-05}
  stable: true
  collocation_multipliers:
  - [-0.14482035166828527, 0.08329442291201376]
  - [-0.14482035166828527, -0.08329442291201376]
  - [0.00035057680996216327, 0.0]
  - [0.00011526035544157466, 0.0]
  arclength: 3.2312303227174026
  newton_iterations: 4
- parameter: 7.419341691650756
  frequency_hz: 7.41934169165
  initial_state: [0.7791422325527538, -0.7095365464296945, 10.971328137268367, 51.63787994858608]
  metrics:
    stroke_amplitude_deg: 46.21886331874139
    mean_lift_N: 0.009723836643008271
    mean_lift_gf: 0.9915553877224405
    mean_drag_N: 0.007793575599196297
    lift_to_drag: 1.2476733585558637
    lift_coefficient: 1.5688483280515715
    aero_power_W: 0.02021325520506642
    damping_power_W: 0.0006017701435523337
    input_power_W: 0.02081499573130126
    rotation_amplitude_deg: 65.92654279412491
    alpha_midstroke_deg: 24.983303411478452
    flip_phase_deg: -11.029031200654629
    flip_duration: 0.24625000000000002
    floquet_multipliers:
    - [-0.056489122821949324, 0.10221377747794133]
    - [-0.056489122821949324, -0.10221377747794133]
    - [-0.0002822530997582801, 6.8470848018498064e-06]
    - [-0.0002822530997582801, -6.8470848018498064e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.422883669022403e-06}
  stable: true
  collocation_multipliers:
  - [-0.056489122821949324, 0.10221377747794133]
  - [-0.056489122821949324, -0.10221377747794133]
  - [-0.0002822530997582801, 6.8470848018498064e-06]
  - [-0.0002822530997582801, -6.8470848018498064e-06]
  arclength: 3.275760933794569
  newton_iterations: 5
- parameter: 7.434058199555258
  frequency_hz: 7.43405819956
  initial_state: [0.7806301691913637, -0.7165502974361997, 11.123431148380735, 51.45975035589309]
  metrics:
    stroke_amplitude_deg: 46.33926147319128
    mean_lift_N: 0.009795194577765442
    mean_lift_gf: 0.9988318720220912
    mean_drag_N: 0.007836402407457964
    lift_to_drag: 1.249960641179335
    lift_coefficient: 1.56594141123548
    aero_power_W: 0.020406727805607365
    damping_power_W: 0.0006083212927100491
    input_power_W: 0.021016225728459036
    rotation_amplitude_deg: 65.94051077313284
    alpha_midstroke_deg: 24.980479638246802
    flip_phase_deg: -11.12334096383465
    flip_duration: 0.24450000000000002
    floquet_multipliers:
    - [-0.07273130401828148, 0.10353404932446433]
    - [-0.07273130401828148, -0.10353404932446433]
    - [-0.0002522017179734331, 5.929292180591864e-05]
    - [-0.0002522017179734331, -5.929292180591864e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.59867483735744e-05}
  stable: true
  collocation_multipliers:
  - [-0.07273130401828148, 0.10353404932446433]
  - [-0.07273130401828148, -0.10353404932446433]
  - [-0.0002522017179734331, 5.929292180591864e-05]
  - [-0.0002522017179734331, -5.929292180591864e-05]
  arclength: 3.3047058309947266
  newton_iterations: 3
- parameter: 7.453481485302075
  frequency_hz: 7.4534814853
  initial_state: [0.7826441321158291, -0.7259092928573806, 11.329499929186719, 51.22773176651408]
  metrics:
    stroke_amplitude_deg: 46.50266028588986
    mean_lift_N: 0.009891405257422124
    mean_lift_gf: 1.0086426310128458
    mean_drag_N: 0.007894873442374604
    lift_to_drag: 1.252889654232001
    lift_coefficient: 1.562056059834693
    aero_power_W: 0.02067078346837984
    damping_power_W: 0.0006173254505607614
    input_power_W: 0.021289653701915635
    rotation_amplitude_deg: 65.96397309642902
    alpha_midstroke_deg: 24.96082637441968
    flip_phase_deg: -11.246347000007209
    flip_duration: 0.2415
    floquet_multipliers:
    - [-0.1880195568006406, 0.0473402908123029]
    - [-0.1880195568006406, -0.0473402908123029]
    - [0.0006598716019328107, 0.0]
    - [4.2581616958887405e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.25602678494958e-05}
  stable: true
  collocation_multipliers:
  - [-0.1880195568006406, 0.0473402908123029]
  - [-0.1880195568006406, -0.0473402908123029]
  - [0.0006598716019328107, 0.0]
  - [4.2581616958887405e-05, 0.0]
  arclength: 3.342334197354932
  newton_iterations: 4
- parameter: 7.479248919467429
  frequency_hz: 7.47924891947
  initial_state: [0.7854100892540625, -0.7386472092540061, 11.61731789125587, 50.91250770130655]
  metrics:
    stroke_amplitude_deg: 46.729182843530424
    mean_lift_N: 0.010023756724316104
    mean_lift_gf: 1.022138724673166
    mean_drag_N: 0.007977954876125092
    lift_to_drag: 1.2564318650526967
    lift_coefficient: 1.556864232119716
    aero_power_W: 0.021044621351633878
    damping_power_W: 0.0006301290559260334
    input_power_W: 0.021673222711267027
    rotation_amplitude_deg: 65.99345041059186
    alpha_midstroke_deg: 24.954036271356507
    flip_phase_deg: -11.407857944597632
    flip_duration: 0.23550000000000001
    floquet_multipliers:
    - [-0.1821809048055737, 0.05200194806460963]
    - [-0.1821809048055737, -0.05200194806460963]
    - [0.0001627572140733179, 4.1407466762667056e-05]
    - [0.0001627572140733179, -4.1407466762667056e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.048773102350576e-05}
  stable: true
  collocation_multipliers:
  - [-0.1821809048055737, 0.05200194806460963]
  - [-0.1821809048055737, -0.05200194806460963]
  - [0.0001627572140733179, 4.1407466762667056e-05]
  - [0.0001627572140733179, -4.1407466762667056e-05]
  arclength: 3.391251073623199
  newton_iterations: 5
- parameter: 7.5149132799306
  frequency_hz: 7.51491327993
  initial_state: [0.7894049646517969, -0.7553260920487215, 11.995527488667012, 50.58424316947826]
  metrics:
    stroke_amplitude_deg: 47.04683850934636
    mean_lift_N: 0.010205468909126544
    mean_lift_gf: 1.0406682107678507
    mean_drag_N: 0.008081851351245995
    lift_to_drag: 1.262763748748379
    lift_coefficient: 1.548947503964853
    aero_power_W: 0.02153349003788637
    damping_power_W: 0.0006473019469080078
    input_power_W: 0.02218112924237336
    rotation_amplitude_deg: 66.03078066067724
    alpha_midstroke_deg: 24.96758798747385
    flip_phase_deg: -11.61664364929507
    flip_duration: 0.22575000000000003
    floquet_multipliers:
    - [-0.11824816228900778, 0.08917908409083379]
    - [-0.11824816228900778, -0.08917908409083379]
    - [-0.00013918246207949637, 0.0001568491970591796]
    - [-0.00013918246207949637, -0.0001568491970591796]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5204707357108595e-05}
  stable: true
  collocation_multipliers:
  - [-0.11824816228900778, 0.08917908409083379]
  - [-0.11824816228900778, -0.08917908409083379]
  - [-0.00013918246207949637, 0.0001568491970591796]
  - [-0.00013918246207949637, -0.0001568491970591796]
  arclength: 3.4548430127719465
  newton_iterations: 6
- parameter: 7.550087744642554
  frequency_hz: 7.55008774464
  initial_state: [0.7935203775997567, -0.7718179135164198, 12.3825929013766, 50.27798268219624]
  metrics:
    stroke_amplitude_deg: 47.374701981805835
    mean_lift_N: 0.010391068325016455
    mean_lift_gf: 1.0595940841180682
    mean_drag_N: 0.00818864710802482
    lift_to_drag: 1.2689603286033997
    lift_coefficient: 1.5409047427815177
    aero_power_W: 0.022041314984842218
    damping_power_W: 0.0006652060971485043
    input_power_W: 0.022705478942283648
    rotation_amplitude_deg: 66.06955168674038
    alpha_midstroke_deg: 24.973725945700245
    flip_phase_deg: -11.814260879040853
    flip_duration: 0.217
    floquet_multipliers:
    - [-0.20525477389137203, 0.02077689964604804]
    - [-0.20525477389137203, -0.02077689964604804]
    - [0.00036597300991184534, 0.0]
    - [5.807999228164132e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.589816007505583e-05}
  stable: true
  collocation_multipliers:
  - [-0.20525477389137203, 0.02077689964604804]
  - [-0.20525477389137203, -0.02077689964604804]
  - [0.00036597300991184534, 0.0]
  - [5.807999228164132e-05, 0.0]
  arclength: 3.5184349519206934
  newton_iterations: 6
- parameter: 7.585202116907114
  frequency_hz: 7.58520211691
  initial_state: [0.797806987187812, -0.7876679576086789, 12.763225436686708, 50.038335561678174]
  metrics:
    stroke_amplitude_deg: 47.710768164490204
    mean_lift_N: 0.010578507288448303
    mean_lift_gf: 1.0787075391135916
    mean_drag_N: 0.008290550463286146
    lift_to_drag: 1.2759716420874752
    lift_coefficient: 1.532391829490155
    aero_power_W: 0.022543339194474387
    damping_power_W: 0.0006831264332934431
    input_power_W: 0.02322636127341908
    rotation_amplitude_deg: 66.10668131612654
    alpha_midstroke_deg: 24.950386141271167
    flip_phase_deg: -11.998772692346485
    flip_duration: 0.20925000000000002
    floquet_multipliers:
    - [-0.07060874006395654, 0.09328744722706564]
    - [-0.07060874006395654, -0.09328744722706564]
    - [-0.00025403998513970116, 1.7071782331234378e-05]
    - [-0.00025403998513970116, -1.7071782331234378e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.492927132307244e-06}
  stable: true
  collocation_multipliers:
  - [-0.07060874006395654, 0.09328744722706564]
  - [-0.07060874006395654, -0.09328744722706564]
  - [-0.00025403998513970116, 1.7071782331234378e-05]
  - [-0.00025403998513970116, -1.7071782331234378e-05]
  arclength: 3.5820268910694404
  newton_iterations: 5
- parameter: 7.606706197652947
  frequency_hz: 7.60670619765
  initial_state: [0.8005247503170304, -0.7970181490272253, 12.992158123090947, 49.92623592759183]
  metrics:
    stroke_amplitude_deg: 47.92063194684969
    mean_lift_N: 0.01069406243930996
    mean_lift_gf: 1.0904908851962658
    mean_drag_N: 0.00834998781414922
    lift_to_drag: 1.2807279097088813
    lift_coefficient: 1.5269222680615384
    aero_power_W: 0.02284620164879207
    damping_power_W: 0.0006940356085660103
    input_power_W: 0.023542430860007835
    rotation_amplitude_deg: 66.12894733827346
    alpha_midstroke_deg: 24.9150397792809
    flip_phase_deg: -12.10523051092619
    flip_duration: 0.20525000000000002
    floquet_multipliers:
    - [-0.12953848372568372, 0.07688819515431004]
    - [-0.12953848372568372, -0.07688819515431004]
    - [-0.0001017946140423007, 0.00016613959540200148]
    - [-0.0001017946140423007, -0.00016613959540200148]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.317655694946789e-05}
  stable: true
  collocation_multipliers:
  - [-0.12953848372568372, 0.07688819515431004]
  - [-0.12953848372568372, -0.07688819515431004]
  - [-0.0001017946140423007, 0.00016613959540200148]
  - [-0.0001017946140423007, -0.00016613959540200148]
  arclength: 3.623361651516126
  newton_iterations: 4
- parameter: 7.63540986272876
  frequency_hz: 7.63540986273
  initial_state: [0.8042270596505089, -0.8096162906646883, 13.31162458756592, 49.76287217534666]
  metrics:
    stroke_amplitude_deg: 48.209512574605604
    mean_lift_N: 0.010853171166360566
    mean_lift_gf: 1.106715460056244
    mean_drag_N: 0.008434746065580498
    lift_to_drag: 1.2867217438410965
    lift_coefficient: 1.5196341099463486
    aero_power_W: 0.023275511765533278
    damping_power_W: 0.000709298771118776
    input_power_W: 0.02398658514079352
    rotation_amplitude_deg: 66.15700949552276
    alpha_midstroke_deg: 24.90491043171505
    flip_phase_deg: -12.243442951560803
    flip_duration: 0.20075
    floquet_multipliers:
    - [-0.2301824661680491, 0.026478731560203618]
    - [-0.2301824661680491, -0.026478731560203618]
    - [0.0004803722161719971, 0.0]
    - [3.188765056485663e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.398319231563295e-05}
  stable: true
  collocation_multipliers:
  - [-0.2301824661680491, 0.026478731560203618]
  - [-0.2301824661680491, -0.026478731560203618]
  - [0.0004803722161719971, 0.0]
  - [3.188765056485663e-05, 0.0]
  arclength: 3.677096840096817
  newton_iterations: 4
- parameter: 7.674251119617593
  frequency_hz: 7.67425111962
  initial_state: [0.809423251172079, -0.8262527919965201, 13.750140958709025, 49.57121236186544]
  metrics:
    stroke_amplitude_deg: 48.61305146939554
    mean_lift_N: 0.011073536557421035
    mean_lift_gf: 1.1291864762606023
    mean_drag_N: 0.00855047432315105
    lift_to_drag: 1.2950786282625988
    lift_coefficient: 1.5094583588951753
    aero_power_W: 0.023873229724933
    damping_power_W: 0.0007304933521376125
    input_power_W: 0.024603285349067108
    rotation_amplitude_deg: 66.20107011570593
    alpha_midstroke_deg: 24.947978842948864
    flip_phase_deg: -12.418915137058525
    flip_duration: 0.19500000000000003
    floquet_multipliers:
    - [-0.24136766276328714, 0.05691605220131685]
    - [-0.24136766276328714, -0.05691605220131685]
    - [0.0005720470846637845, 0.0]
    - [2.1893782966509006e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.7791445219320344e-05}
  stable: true
  collocation_multipliers:
  - [-0.24136766276328714, 0.05691605220131685]
  - [-0.24136766276328714, -0.05691605220131685]
  - [0.0005720470846637845, 0.0]
  - [2.1893782966509006e-05, 0.0]
  arclength: 3.746952585251716
  newton_iterations: 5
- parameter: 7.698225067152209
  frequency_hz: 7.69822506715
  initial_state: [0.8127298724516033, -0.8361600882948202, 14.02149205323927, 49.47352377840472]
  metrics:
    stroke_amplitude_deg: 48.86806446879561
    mean_lift_N: 0.011211810519766146
    mean_lift_gf: 1.143286496384203
    mean_drag_N: 0.008621429795641303
    lift_to_drag: 1.3004583677564074
    lift_coefficient: 1.502992578945396
    aero_power_W: 0.024247605203631922
    damping_power_W: 0.0007436968300408518
    input_power_W: 0.0249895252584895
    rotation_amplitude_deg: 66.22690596980166
    alpha_midstroke_deg: 24.915728184848792
    flip_phase_deg: -12.51980669765058
    flip_duration: 0.19175000000000003
    floquet_multipliers:
    - [-0.24380936307715878, 0.0692840083901555]
    - [-0.24380936307715878, -0.0692840083901555]
    - [0.000590220253081082, 0.0]
    - [1.9509107017701384e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.110079783013344e-05}
  stable: true
  collocation_multipliers:
  - [-0.24380936307715878, 0.0692840083901555]
  - [-0.24380936307715878, -0.0692840083901555]
  - [0.000590220253081082, 0.0]
  - [1.9509107017701384e-05, 0.0]
  arclength: 3.7923588196024
  newton_iterations: 4
- parameter: 7.730115765492418
  frequency_hz: 7.73011576549
  initial_state: [0.8172066162788137, -0.848758122715112, 14.380491569142702, 49.36555412238931]
  metrics:
    stroke_amplitude_deg: 49.21131917840486
    mean_lift_N: 0.011397477186642038
    mean_lift_gf: 1.162219227426495
    mean_drag_N: 0.008714352983974681
    lift_to_drag: 1.3078971218633795
    lift_coefficient: 1.494236334783472
    aero_power_W: 0.024748341813254728
    damping_power_W: 0.0007611219873190189
    input_power_W: 0.025506984123687834
    rotation_amplitude_deg: 66.25973354210521
    alpha_midstroke_deg: 24.905090369269946
    flip_phase_deg: -12.64421324937043
    flip_duration: 0.1885
    floquet_multipliers:
    - [-0.18273561263885857, 0.02919070605109948]
    - [-0.18273561263885857, -0.02919070605109948]
    - [9.84788246555459e-05, 0.00010162105187891045]
    - [9.84788246555459e-05, -0.00010162105187891045]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.721560470998231e-05}
  stable: true
  collocation_multipliers:
  - [-0.18273561263885857, 0.02919070605109948]
  - [-0.18273561263885857, -0.02919070605109948]
  - [9.84788246555459e-05, 0.00010162105187891045]
  - [9.84788246555459e-05, -0.00010162105187891045]
  arclength: 3.851386924258289
  newton_iterations: 4
- parameter: 7.7736324666515815
  frequency_hz: 7.77363246665
  initial_state: [0.8234514209469034, -0.8641536432026874, 14.855755710341752, 49.271412682458234]
  metrics:
    stroke_amplitude_deg: 49.68281291056324
    mean_lift_N: 0.011652796181482595
    mean_lift_gf: 1.1882545192785094
    mean_drag_N: 0.00883598364329891
    lift_to_drag: 1.3187887904613673
    lift_coefficient: 1.4821165654904565
    aero_power_W: 0.025426737710919706
    damping_power_W: 0.0007840970655630002
    input_power_W: 0.02621077332155334
    rotation_amplitude_deg: 66.30026280282173
    alpha_midstroke_deg: 24.93716426835487
    flip_phase_deg: -12.788378180586848
    flip_duration: 0.18425000000000002
    floquet_multipliers:
    - [-0.12882653713366476, 0.06435579087642763]
    - [-0.12882653713366476, -0.06435579087642763]
    - [3.5291526267292024e-05, 0.00017254142090387825]
    - [3.5291526267292024e-05, -0.00017254142090387825]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.3446438841561182e-06}
  stable: true
  collocation_multipliers:
  - [-0.12882653713366476, 0.06435579087642763]
  - [-0.12882653713366476, -0.06435579087642763]
  - [3.5291526267292024e-05, 0.00017254142090387825]
  - [3.5291526267292024e-05, -0.00017254142090387825]
  arclength: 3.9281234603109456
  newton_iterations: 5
- parameter: 7.801016802983118
  frequency_hz: 7.80101680298
  initial_state: [0.8272490227484796, -0.871502830371573, 15.13840441639112, 49.20796347942666]
  metrics:
    stroke_amplitude_deg: 49.96745215728941
    mean_lift_N: 0.011814777466824243
    mean_lift_gf: 1.2047720135646978
    mean_drag_N: 0.008912850808093627
    lift_to_drag: 1.3255890535153376
    lift_coefficient: 1.4752352459142226
    aero_power_W: 0.02585703677478114
    damping_power_W: 0.0007971550414748451
    input_power_W: 0.026656400929264225
    rotation_amplitude_deg: 66.32604217011077
    alpha_midstroke_deg: 24.894094483303217
    flip_phase_deg: -12.847656843430771
    flip_duration: 0.18250000000000002
    floquet_multipliers:
    - [-0.1683943490930327, 0.034160284987489575]
    - [-0.1683943490930327, -0.034160284987489575]
    - [0.0009243187532468327, 0.0]
    - [2.2427851793595802e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.287364127300748e-05}
  stable: true
  collocation_multipliers:
  - [-0.1683943490930327, 0.034160284987489575]
  - [-0.1683943490930327, -0.034160284987489575]
  - [0.0009243187532468327, 0.0]
  - [2.2427851793595802e-05, 0.0]
  arclength: 3.9780022087451723
  newton_iterations: 4
- parameter: 7.820903889078764
  frequency_hz: 7.82090388908
  initial_state: [0.8292800946479639, -0.8717002538455866, 15.307431734099476, 49.04703215183175]
  metrics:
    stroke_amplitude_deg: 50.12426467555703
    mean_lift_N: 0.011931923679221978
    mean_lift_gf: 1.2167176027717903
    mean_drag_N: 0.008976470140565055
    lift_to_drag: 1.329244512862701
    lift_coefficient: 1.473035152826785
    aero_power_W: 0.02618331226116366
    damping_power_W: 0.0008029356566283287
    input_power_W: 0.026987955596290303
    rotation_amplitude_deg: 66.33787677882312
    alpha_midstroke_deg: 24.878242890489346
    flip_phase_deg: -12.82583286694263
    flip_duration: 0.18250000000000002
    floquet_multipliers:
    - [-0.22582190107377914, 0.08046626184748153]
    - [-0.22582190107377914, -0.08046626184748153]
    - [0.003124067597527129, 0.0]
    - [3.2916576096159565e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.327557833052245e-05}
  stable: true
  collocation_multipliers:
  - [-0.22582190107377914, 0.08046626184748153]
  - [-0.22582190107377914, -0.08046626184748153]
  - [0.003124067597527129, 0.0]
  - [3.2916576096159565e-06, 0.0]
  arclength: 4.01042339522742
  newton_iterations: 3
- parameter: 7.8335372558020415
  frequency_hz: 7.8335372558
  initial_state: [0.8291916255123538, -0.8640879741902247, 15.354009623877825, 48.64443671318523]
  metrics:
    stroke_amplitude_deg: 50.132581264320294
    mean_lift_N: 0.012001424113137838
    mean_lift_gf: 1.2238046746990907
    mean_drag_N: 0.009026879181758915
    lift_to_drag: 1.3295208533852696
    lift_coefficient: 1.4763502267508999
    aero_power_W: 0.026402339127949516
    damping_power_W: 0.0008002371268904001
    input_power_W: 0.027202684282262305
    rotation_amplitude_deg: 66.33624468813228
    alpha_midstroke_deg: 24.905990402115147
    flip_phase_deg: -12.725713889387086
    flip_duration: 0.18525
    floquet_multipliers:
    - [0.30727800766181923, 0.0]
    - [0.015080453469439176, 0.0]
    - [0.013480088746196323, 0.0]
    - [9.248783357392429e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.9712045057085235e-06}
  stable: true
  collocation_multipliers:
  - [0.30727800766181923, 0.0]
  - [0.015080453469439176, 0.0]
  - [0.013480088746196323, 0.0]
  - [9.248783357392429e-06, 0.0]
  arclength: 4.0314971664408805
  newton_iterations: 5
- parameter: 7.839454523471062
  frequency_hz: 7.83945452347
  initial_state: [0.828895594827674, -0.8596706295290071, 15.361063866356787, 48.37167697426044]
  metrics:
    stroke_amplitude_deg: 50.118977636293245
    mean_lift_N: 0.012030118938042256
    mean_lift_gf: 1.2267307325174506
    mean_drag_N: 0.00904706375888386
    lift_to_drag: 1.3297263353791615
    lift_coefficient: 1.4784491614743682
    aero_power_W: 0.026490741624999727
    damping_power_W: 0.0007976736946143331
    input_power_W: 0.02729135328092535
    rotation_amplitude_deg: 66.33116448744343
    alpha_midstroke_deg: 24.896821428058605
    flip_phase_deg: -12.67737248785993
    flip_duration: 0.187
    floquet_multipliers:
    - [0.04521814646421413, 0.0492407353639969]
    - [0.04521814646421413, -0.0492407353639969]
    - [0.007880076762441944, 0.0]
    - [1.6331779861927677e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001076517269424978}
  stable: true
  collocation_multipliers:
  - [0.04521814646421413, 0.0492407353639969]
  - [0.04521814646421413, -0.0492407353639969]
  - [0.007880076762441944, 0.0]
  - [1.6331779861927677e-05, 0.0]
  arclength: 4.04519511772963
  newton_iterations: 4
- parameter: 7.84626864538536
  frequency_hz: 7.84626864539
  initial_state: [0.8286377131842276, -0.8565892136492568, 15.410134295403974, 47.98341066089359]
  metrics:
    stroke_amplitude_deg: 50.12144107430335
    mean_lift_N: 0.012070699371528394
    mean_lift_gf: 1.2308687851129991
    mean_drag_N: 0.009083409025960637
    lift_to_drag: 1.328873260802194
    lift_coefficient: 1.480715283550482
    aero_power_W: 0.026646816420950046
    damping_power_W: 0.0007969874161143982
    input_power_W: 0.02743963210002295
    rotation_amplitude_deg: 66.33477355361097
    alpha_midstroke_deg: 24.91707680615361
    flip_phase_deg: -12.643399390179795
    flip_duration: 0.18875000000000003
    floquet_multipliers:
    - [-0.06484855858207614, 0.05346339623693735]
    - [-0.06484855858207614, -0.05346339623693735]
    - [0.002233743569378822, 0.0]
    - [3.586040856453268e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015203327166658329}
  stable: true
  collocation_multipliers:
  - [-0.06484855858207614, 0.05346339623693735]
  - [-0.06484855858207614, -0.05346339623693735]
  - [0.002233743569378822, 0.0]
  - [3.586040856453268e-05, 0.0]
  arclength: 4.063002454405004
  newton_iterations: 4
- parameter: 7.856507808244457
  frequency_hz: 7.85650780824
  initial_state: [0.8284513876512564, -0.852577319115169, 15.449781666560511, 47.50068675577647]
  metrics:
    stroke_amplitude_deg: 50.12480187813353
    mean_lift_N: 0.01212040998146912
    mean_lift_gf: 1.2359378566043573
    mean_drag_N: 0.009113570414292395
    lift_to_drag: 1.3299299210396438
    lift_coefficient: 1.4827415254426604
    aero_power_W: 0.026796587172613583
    damping_power_W: 0.0007947687875896909
    input_power_W: 0.027594232335704412
    rotation_amplitude_deg: 66.33188622288796
    alpha_midstroke_deg: 24.880645964397253
    flip_phase_deg: -12.613516847260762
    flip_duration: 0.191
    floquet_multipliers:
    - [-0.029810037205668594, 0.06625544539259778]
    - [-0.029810037205668594, -0.06625544539259778]
    - [-0.000213525021214941, 0.00024788369319291595]
    - [-0.000213525021214941, -0.00024788369319291595]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010423828668775744}
  stable: true
  collocation_multipliers:
  - [-0.029810037205668594, 0.06625544539259778]
  - [-0.029810037205668594, -0.06625544539259778]
  - [-0.000213525021214941, 0.00024788369319291595]
  - [-0.000213525021214941, -0.00024788369319291595]
  arclength: 4.086151992082991
  newton_iterations: 5
- parameter: 7.868587967914916
  frequency_hz: 7.86858796791
  initial_state: [0.8284537449038369, -0.8506521658326709, 15.543139246790119, 46.898137445028674]
  metrics:
    stroke_amplitude_deg: 50.15604952553199
    mean_lift_N: 0.01218711478141185
    mean_lift_gf: 1.2427398532028624
    mean_drag_N: 0.00916084256942935
    lift_to_drag: 1.3303486757955512
    lift_coefficient: 1.4844761300325569
    aero_power_W: 0.027024609793539718
    damping_power_W: 0.0007949862829800037
    input_power_W: 0.027821672724763692
    rotation_amplitude_deg: 66.33693783912307
    alpha_midstroke_deg: 24.857484020037425
    flip_phase_deg: -12.609335334265568
    flip_duration: 0.1935
    floquet_multipliers:
    - [-0.015497033403117205, 0.0753379772256676]
    - [-0.015497033403117205, -0.0753379772256676]
    - [-0.0002854300061654024, 0.00011493495584357254]
    - [-0.0002854300061654024, -0.00011493495584357254]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.464138711264425e-05}
  stable: true
  collocation_multipliers:
  - [-0.015497033403117205, 0.0753379772256676]
  - [-0.015497033403117205, -0.0753379772256676]
  - [-0.0002854300061654024, 0.00011493495584357254]
  - [-0.0002854300061654024, -0.00011493495584357254]
  arclength: 4.116246391064373
  newton_iterations: 5
- parameter: 7.884604192479261
  frequency_hz: 7.88460419248
  initial_state: [0.8287213336396225, -0.850169322985473, 15.682206924695787, 46.13562648679107]
  metrics:
    stroke_amplitude_deg: 50.216724611025555
    mean_lift_N: 0.012276489093042629
    mean_lift_gf: 1.251853496662227
    mean_drag_N: 0.009220377348066014
    lift_to_drag: 1.33145191672851
    lift_coefficient: 1.4856968256040806
    aero_power_W: 0.027324483253139936
    damping_power_W: 0.0007967280861885785
    input_power_W: 0.0281235032187439
    rotation_amplitude_deg: 66.34504019822027
    alpha_midstroke_deg: 24.880559315731006
    flip_phase_deg: -12.63242841488094
    flip_duration: 0.196
    floquet_multipliers:
    - [-0.04396941250513904, 0.08266008524702191]
    - [-0.04396941250513904, -0.08266008524702191]
    - [-6.265336830271973e-05, 0.00024289842037190684]
    - [-6.265336830271973e-05, -0.00024289842037190684]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.149338286763781e-05}
  stable: true
  collocation_multipliers:
  - [-0.04396941250513904, 0.08266008524702191]
  - [-0.04396941250513904, -0.08266008524702191]
  - [-6.265336830271973e-05, 0.00024289842037190684]
  - [-6.265336830271973e-05, -0.00024289842037190684]
  arclength: 4.15536910974017
  newton_iterations: 5
- parameter: 7.894738505832154
  frequency_hz: 7.89473850583
  initial_state: [0.8289910945127871, -0.8509970719021409, 15.78855947160042, 45.65286705770894]
  metrics:
    stroke_amplitude_deg: 50.26668767758222
    mean_lift_N: 0.012336375229804259
    mean_lift_gf: 1.2579601831210718
    mean_drag_N: 0.009262241459012511
    lift_to_drag: 1.3318995498438986
    lift_coefficient: 1.4861549962468859
    aero_power_W: 0.027533828909077695
    damping_power_W: 0.0007989781383228442
    input_power_W: 0.028332038346781965
    rotation_amplitude_deg: 66.35187557069601
    alpha_midstroke_deg: 24.856560610662036
    flip_phase_deg: -12.659171826813884
    flip_duration: 0.197
    floquet_multipliers:
    - [-0.07158920214117093, 0.07147707433324994]
    - [-0.07158920214117093, -0.07147707433324994]
    - [4.3785752163256e-05, 0.00022651030862522268]
    - [4.3785752163256e-05, -0.00022651030862522268]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.713185013960358e-05}
  stable: true
  collocation_multipliers:
  - [-0.07158920214117093, 0.07147707433324994]
  - [-0.07158920214117093, -0.07147707433324994]
  - [4.3785752163256e-05, 0.00022651030862522268]
  - [4.3785752163256e-05, -0.00022651030862522268]
  arclength: 4.180798876879439
  newton_iterations: 4
- parameter: 7.9078646154158205
  frequency_hz: 7.90786461542
  initial_state: [0.8294312705304933, -0.8527414408736331, 15.930088419210541, 45.053062003166325]
  metrics:
    stroke_amplitude_deg: 50.337628495891
    mean_lift_N: 0.012414125862679289
    mean_lift_gf: 1.265888541212268
    mean_drag_N: 0.009314474544589923
    lift_to_drag: 1.3327779042447134
    lift_coefficient: 1.4863625758766625
    aero_power_W: 0.027801419996631237
    damping_power_W: 0.0008023262489771218
    input_power_W: 0.028600192151501308
    rotation_amplitude_deg: 66.36064185992531
    alpha_midstroke_deg: 24.88786814324083
    flip_phase_deg: -12.702785253386795
    flip_duration: 0.1985
    floquet_multipliers:
    - [-0.11577881429031636, 0.027624957219638164]
    - [-0.11577881429031636, -0.027624957219638164]
    - [0.0005487893023517984, 0.0]
    - [6.878552958971559e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012426818981577868}
  stable: true
  collocation_multipliers:
  - [-0.11577881429031636, 0.027624957219638164]
  - [-0.11577881429031636, -0.027624957219638164]
  - [0.0005487893023517984, 0.0]
  - [6.878552958971559e-05, 0.0]
  arclength: 4.213857574160487
  newton_iterations: 4
- parameter: 7.925175167776797
  frequency_hz: 7.92517516778
  initial_state: [0.8301714910791241, -0.8557110402608026, 16.10902848465647, 44.32291517886185]
  metrics:
    stroke_amplitude_deg: 50.437347336718084
    mean_lift_N: 0.012513867792916172
    mean_lift_gf: 1.2760593875498945
    mean_drag_N: 0.009374537914435155
    lift_to_drag: 1.3348783595666083
    lift_coefficient: 1.4858737772171315
    aero_power_W: 0.02812617918032652
    damping_power_W: 0.0008067450249085269
    input_power_W: 0.028932397368875824
    rotation_amplitude_deg: 66.3711519703266
    alpha_midstroke_deg: 24.878403957431193
    flip_phase_deg: -12.772438368038207
    flip_duration: 0.2
    floquet_multipliers:
    - [-0.10127725501966102, 0.05567565832008637]
    - [-0.10127725501966102, -0.05567565832008637]
    - [0.00027248609716881727, 0.0]
    - [0.00014529831241763736, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.820921897706765e-05}
  stable: true
  collocation_multipliers:
  - [-0.10127725501966102, 0.05567565832008637]
  - [-0.10127725501966102, -0.05567565832008637]
  - [0.00027248609716881727, 0.0]
  - [0.00014529831241763736, 0.0]
  arclength: 4.256833880625851
  newton_iterations: 5
- parameter: 7.947867862481774
  frequency_hz: 7.94786786248
  initial_state: [0.831318673243377, -0.8611028045869574, 16.365744847204247, 43.39308527012694]
  metrics:
    stroke_amplitude_deg: 50.58545383392658
    mean_lift_N: 0.012649345406010766
    mean_lift_gf: 1.2898742594067052
    mean_drag_N: 0.00945682317311275
    lift_to_drag: 1.3375892912933876
    lift_coefficient: 1.4846635464339115
    aero_power_W: 0.028573690647934483
    damping_power_W: 0.0008140795696679999
    input_power_W: 0.02938858467153663
    rotation_amplitude_deg: 66.3875840411797
    alpha_midstroke_deg: 24.84612747096104
    flip_phase_deg: -12.879167602113544
    flip_duration: 0.2015
    floquet_multipliers:
    - [-0.14597320034361871, 0.019735837427889636]
    - [-0.14597320034361871, -0.019735837427889636]
    - [0.0013329466818499485, 0.0]
    - [1.7247636758724093e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.771327517983263e-05}
  stable: true
  collocation_multipliers:
  - [-0.14597320034361871, 0.019735837427889636]
  - [-0.14597320034361871, -0.019735837427889636]
  - [0.0013329466818499485, 0.0]
  - [1.7247636758724093e-05, 0.0]
  arclength: 4.312703079030824
  newton_iterations: 5
- parameter: 7.96216957167348
  frequency_hz: 7.96216957167
  initial_state: [0.8321229675484091, -0.8651167296674752, 16.535945224152666, 42.82600819912218]
  metrics:
    stroke_amplitude_deg: 50.68631531881295
    mean_lift_N: 0.012736491137052323
    mean_lift_gf: 1.2987606508901943
    mean_drag_N: 0.009509732902237507
    lift_to_drag: 1.3393111318673951
    lift_coefficient: 1.4836042942575591
    aero_power_W: 0.02886343665583528
    damping_power_W: 0.0008193351200190631
    input_power_W: 0.029683586772780258
    rotation_amplitude_deg: 66.39860105182663
    alpha_midstroke_deg: 24.85231107436966
    flip_phase_deg: -12.952542582758069
    flip_duration: 0.20225
    floquet_multipliers:
    - [-0.1462417573057682, 0.011080523231568391]
    - [-0.1462417573057682, -0.011080523231568391]
    - [0.0011676159248358024, 0.0]
    - [1.879902366604546e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7456147134514695e-05}
  stable: true
  collocation_multipliers:
  - [-0.1462417573057682, 0.011080523231568391]
  - [-0.1462417573057682, -0.011080523231568391]
  - [0.0011676159248358024, 0.0]
  - [1.879902366604546e-05, 0.0]
  arclength: 4.349018057994056
  newton_iterations: 4
- parameter: 7.980831684263628
  frequency_hz: 7.98083168426
  initial_state: [0.8332628058262224, -0.8709117533195085, 16.765221345634714, 42.10741359560986]
  metrics:
    stroke_amplitude_deg: 50.82560966227648
    mean_lift_N: 0.012852134284606711
    mean_lift_gf: 1.310552970138295
    mean_drag_N: 0.009579249994961077
    lift_to_drag: 1.3416639393864083
    lift_coefficient: 1.4819253559120869
    aero_power_W: 0.029248112410382148
    damping_power_W: 0.000826821894125282
    input_power_W: 0.03007512458026767
    rotation_amplitude_deg: 66.41546072460336
    alpha_midstroke_deg: 24.91235438105601
    flip_phase_deg: -13.053773424109256
    flip_duration: 0.20275
    floquet_multipliers:
    - [-0.1409872211833508, 0.004583458086244908]
    - [-0.1409872211833508, -0.004583458086244908]
    - [0.000930039240187101, 0.0]
    - [2.536783296425364e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.326682362727716e-06}
  stable: true
  collocation_multipliers:
  - [-0.1409872211833508, 0.004583458086244908]
  - [-0.1409872211833508, -0.004583458086244908]
  - [0.000930039240187101, 0.0]
  - [2.536783296425364e-05, 0.0]
  arclength: 4.396227530646257
  newton_iterations: 4
- parameter: 8.005290233787532
  frequency_hz: 8.00529023379
  initial_state: [0.834888202429669, -0.8793203675726199, 17.079064190226973, 41.19432771506278]
  metrics:
    stroke_amplitude_deg: 51.020585666943354
    mean_lift_N: 0.013007806247860142
    mean_lift_gf: 1.3264270926218578
    mean_drag_N: 0.009671793969324043
    lift_to_drag: 1.3449217683003696
    lift_coefficient: 1.4793522188824644
    aero_power_W: 0.029767388541128644
    damping_power_W: 0.0008376321813775605
    input_power_W: 0.030603453780134696
    rotation_amplitude_deg: 66.43916351550311
    alpha_midstroke_deg: 24.870394948596616
    flip_phase_deg: -13.193282128524835
    flip_duration: 0.203
    floquet_multipliers:
    - [-0.15120892352623302, 0.016904360410773634]
    - [-0.15120892352623302, -0.016904360410773634]
    - [0.0009896431115795639, 0.0]
    - [2.0330498211144943e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.1201488000878226e-05}
  stable: true
  collocation_multipliers:
  - [-0.15120892352623302, 0.016904360410773634]
  - [-0.15120892352623302, -0.016904360410773634]
  - [0.0009896431115795639, 0.0]
  - [2.0330498211144943e-05, 0.0]
  arclength: 4.457599845094119
  newton_iterations: 5
- parameter: 8.020886283703703
  frequency_hz: 8.0208862837
  initial_state: [0.8359941166190057, -0.8850127346823051, 17.282834073754472, 40.63603034427978]
  metrics:
    stroke_amplitude_deg: 51.15036806822295
    mean_lift_N: 0.013108321270361805
    mean_lift_gf: 1.3366767724311366
    mean_drag_N: 0.00973028325999873
    lift_to_drag: 1.3471674893833991
    lift_coefficient: 1.4774656867005125
    aero_power_W: 0.03010053581824214
    damping_power_W: 0.0008448467655016118
    input_power_W: 0.030943656280648078
    rotation_amplitude_deg: 66.45063635023526
    alpha_midstroke_deg: 24.867529967983643
    flip_phase_deg: -13.28481673602264
    flip_duration: 0.20275
    floquet_multipliers:
    - [-0.15507608234684864, 0.020853050853252886]
    - [-0.15507608234684864, -0.020853050853252886]
    - [0.0009069308643280925, 0.0]
    - [2.049862672950271e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.5788594599668014e-05}
  stable: true
  collocation_multipliers:
  - [-0.15507608234684864, 0.020853050853252886]
  - [-0.15507608234684864, -0.020853050853252886]
  - [0.0009069308643280925, 0.0]
  - [2.049862672950271e-05, 0.0]
  arclength: 4.49749184948523
  newton_iterations: 4
- parameter: 8.041349456360864
  frequency_hz: 8.04134945636
  initial_state: [0.8375369468572614, -0.8927833280917591, 17.551022243241416, 39.938522823863934]
  metrics:
    stroke_amplitude_deg: 51.32635092928899
    mean_lift_N: 0.013241065867665797
    mean_lift_gf: 1.3502129542367471
    mean_drag_N: 0.009804807317180447
    lift_to_drag: 1.3504667087607296
    lift_coefficient: 1.4746768664854422
    aero_power_W: 0.03053464440846536
    damping_power_W: 0.0008545943731478975
    input_power_W: 0.031389017113026656
    rotation_amplitude_deg: 66.47078093237957
    alpha_midstroke_deg: 24.830122138803866
    flip_phase_deg: -13.407326038308005
    flip_duration: 0.20225
    floquet_multipliers:
    - [-0.14739076718005517, 0.015601068625860451]
    - [-0.14739076718005517, -0.015601068625860451]
    - [0.0004854522437291103, 0.0]
    - [4.280655839022524e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.061979220377386e-06}
  stable: true
  collocation_multipliers:
  - [-0.14739076718005517, 0.015601068625860451]
  - [-0.14739076718005517, -0.015601068625860451]
  - [0.0004854522437291103, 0.0]
  - [4.280655839022524e-05, 0.0]
  arclength: 4.549351455193674
  newton_iterations: 4
- parameter: 8.054720650595678
  frequency_hz: 8.0547206506
  initial_state: [0.8385717219731014, -0.8981091827215991, 17.735007058193624, 39.48193144090395]
  metrics:
    stroke_amplitude_deg: 51.4462760892919
    mean_lift_N: 0.01333053557343298
    mean_lift_gf: 1.3593363251908632
    mean_drag_N: 0.009856331678773528
    lift_to_drag: 1.3524844747403797
    lift_coefficient: 1.4728255688453045
    aero_power_W: 0.03083323728168947
    damping_power_W: 0.0008614702724330568
    input_power_W: 0.03169334421645371
    rotation_amplitude_deg: 66.48326766922321
    alpha_midstroke_deg: 24.841468945563957
    flip_phase_deg: -13.488002198744962
    flip_duration: 0.20125000000000004
    floquet_multipliers:
    - [-0.1286885362446819, 0.044126823873217424]
    - [-0.1286885362446819, -0.044126823873217424]
    - [0.0001784503537979304, 0.0]
    - [0.00013168345293524552, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.301652925952326e-05}
  stable: true
  collocation_multipliers:
  - [-0.1286885362446819, 0.044126823873217424]
  - [-0.1286885362446819, -0.044126823873217424]
  - [0.0001784503537979304, 0.0]
  - [0.00013168345293524552, 0.0]
  arclength: 4.583060198904162
  newton_iterations: 4
- parameter: 8.072391909531392
  frequency_hz: 8.07239190953
  initial_state: [0.8400068968605755, -0.905290341999054, 17.976760653276607, 38.908447540252624]
  metrics:
    stroke_amplitude_deg: 51.60825907841937
    mean_lift_N: 0.013448939503090424
    mean_lift_gf: 1.3714101658660627
    mean_drag_N: 0.009922123131831932
    lift_to_drag: 1.3554497686028344
    lift_coefficient: 1.470136689044086
    aero_power_W: 0.031222699483003998
    damping_power_W: 0.0008706628337273037
    input_power_W: 0.032092216080199715
    rotation_amplitude_deg: 66.50181713025688
    alpha_midstroke_deg: 24.821722040766325
    flip_phase_deg: -13.59545029786549
    flip_duration: 0.2005
    floquet_multipliers:
    - [-0.14291102660414667, 0.02817213021084285]
    - [-0.14291102660414667, -0.02817213021084285]
    - [0.0002686808713931115, 0.0]
    - [7.60878462638249e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.571696416109046e-05}
  stable: true
  collocation_multipliers:
  - [-0.14291102660414667, 0.02817213021084285]
  - [-0.14291102660414667, -0.02817213021084285]
  - [0.0002686808713931115, 0.0]
  - [7.60878462638249e-05, 0.0]
  arclength: 4.626881565727797
  newton_iterations: 4
- parameter: 8.095242327249032
  frequency_hz: 8.09524232725
  initial_state: [0.8419988873513031, -0.9147654289445728, 18.283065466032017, 38.23002326806745]
  metrics:
    stroke_amplitude_deg: 51.82312913553873
    mean_lift_N: 0.013601510099716163
    mean_lift_gf: 1.3869680369663608
    mean_drag_N: 0.010000990478561221
    lift_to_drag: 1.360016303272486
    lift_coefficient: 1.4661983516537849
    aero_power_W: 0.031708402775287886
    damping_power_W: 0.0008824550731117806
    input_power_W: 0.032595913421944886
    rotation_amplitude_deg: 66.5203210261103
    alpha_midstroke_deg: 24.828246452015488
    flip_phase_deg: -13.735331254726791
    flip_duration: 0.19825
    floquet_multipliers:
    - [-0.14409722486898363, 0.13248487583056756]
    - [-0.14409722486898363, -0.13248487583056756]
    - [0.0006937228706349973, 0.0]
    - [1.602424100504724e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00015509838548704802}
  stable: true
  collocation_multipliers:
  - [-0.14409722486898363, 0.13248487583056756]
  - [-0.14409722486898363, -0.13248487583056756]
  - [0.0006937228706349973, 0.0]
  - [1.602424100504724e-05, 0.0]
  arclength: 4.683849342598522
  newton_iterations: 4
- parameter: 8.126056225246415
  frequency_hz: 8.12605622525
  initial_state: [0.844768443908909, -0.9281354113288423, 18.723261348860703, 37.31671471722895]
  metrics:
    stroke_amplitude_deg: 52.128699162081325
    mean_lift_N: 0.013816298024706243
    mean_lift_gf: 1.4088703099127882
    mean_drag_N: 0.010116642746301769
    lift_to_drag: 1.3656999037310986
    lift_coefficient: 1.4608002780156981
    aero_power_W: 0.03241368002388911
    damping_power_W: 0.0008999489947985502
    input_power_W: 0.03331954829136402
    rotation_amplitude_deg: 66.55309735400583
    alpha_midstroke_deg: 24.81093802143333
    flip_phase_deg: -13.922291234761651
    flip_duration: 0.19475
    floquet_multipliers:
    - [-0.16385067414287446, 0.07249977965899804]
    - [-0.16385067414287446, -0.07249977965899804]
    - [0.000309717956497265, 0.0]
    - [4.2066236884988086e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00017765164835357167}
  stable: true
  collocation_multipliers:
  - [-0.16385067414287446, 0.07249977965899804]
  - [-0.16385067414287446, -0.07249977965899804]
  - [0.000309717956497265, 0.0]
  - [4.2066236884988086e-05, 0.0]
  arclength: 4.757907452530465
  newton_iterations: 4
- parameter: 8.165172759575624
  frequency_hz: 8.16517275958
  initial_state: [0.8483929687125664, -0.9456959133443045, 19.31534871867603, 36.176218466888585]
  metrics:
    stroke_amplitude_deg: 52.53746795781124
    mean_lift_N: 0.014101216758785399
    mean_lift_gf: 1.4379239351649542
    mean_drag_N: 0.010273603501068283
    lift_to_drag: 1.3725677419144224
    lift_coefficient: 1.4537848117395848
    aero_power_W: 0.03337352336344951
    damping_power_W: 0.0009240831809513961
    input_power_W: 0.03429640186211134
    rotation_amplitude_deg: 66.59702382675364
    alpha_midstroke_deg: 24.863900353846525
    flip_phase_deg: -14.154106975131386
    flip_duration: 0.19000000000000003
    floquet_multipliers:
    - [-0.12497015407645963, 0.17278445474658807]
    - [-0.12497015407645963, -0.17278445474658807]
    - [3.073269499543959e-05, 8.778727639167583e-05]
    - [3.073269499543959e-05, -8.778727639167583e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.5125617387225734e-05}
  stable: true
  collocation_multipliers:
  - [-0.12497015407645963, 0.17278445474658807]
  - [-0.12497015407645963, -0.17278445474658807]
  - [3.073269499543959e-05, 8.778727639167583e-05]
  - [3.073269499543959e-05, -8.778727639167583e-05]
  arclength: 4.854182995441991
  newton_iterations: 5
- parameter: 8.192443883580808
  frequency_hz: 8.19244388358
  initial_state: [0.8511870777155663, -0.9580609543249109, 19.715641588500727, 35.51059239462871]
  metrics:
    stroke_amplitude_deg: 52.832702589062215
    mean_lift_N: 0.014299187922021119
    mean_lift_gf: 1.4581113756503106
    mean_drag_N: 0.010372112625583197
    lift_to_drag: 1.3786186515899996
    lift_coefficient: 1.4480759487902333
    aero_power_W: 0.03401108957595361
    damping_power_W: 0.0009406576523828464
    input_power_W: 0.03495605376338373
    rotation_amplitude_deg: 66.62225913094434
    alpha_midstroke_deg: 24.842704591319755
    flip_phase_deg: -14.312292767940392
    flip_duration: 0.18625
    floquet_multipliers:
    - [-0.155730960833782, 0.1177333867706847]
    - [-0.155730960833782, -0.1177333867706847]
    - [4.564372455245128e-06, 9.790965257923239e-05]
    - [4.564372455245128e-06, -9.790965257923239e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012319854742254104}
  stable: true
  collocation_multipliers:
  - [-0.155730960833782, 0.1177333867706847]
  - [-0.155730960833782, -0.1177333867706847]
  - [4.564372455245128e-06, 9.790965257923239e-05]
  - [4.564372455245128e-06, -9.790965257923239e-05]
  arclength: 4.916762098334482
  newton_iterations: 4
- parameter: 8.22495184251013
  frequency_hz: 8.22495184251
  initial_state: [0.8546253163026858, -0.9731885057244047, 20.22078564598159, 34.73047242981056]
  metrics:
    stroke_amplitude_deg: 53.202619069059736
    mean_lift_N: 0.01454555139534652
    mean_lift_gf: 1.4832334584538573
    mean_drag_N: 0.01049869333590641
    lift_to_drag: 1.385463021917167
    lift_coefficient: 1.441152727537753
    aero_power_W: 0.034827279055752024
    damping_power_W: 0.0009620191479091383
    input_power_W: 0.03579225298328004
    rotation_amplitude_deg: 66.66050530328535
    alpha_midstroke_deg: 24.817591565825
    flip_phase_deg: -14.494856063479729
    flip_duration: 0.18200000000000002
    floquet_multipliers:
    - [-0.15676044857266197, 0.11400022067312067]
    - [-0.15676044857266197, -0.11400022067312067]
    - [-5.5528262977267066e-05, 7.918640087166954e-05]
    - [-5.5528262977267066e-05, -7.918640087166954e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.25536079065939e-05}
  stable: true
  collocation_multipliers:
  - [-0.15676044857266197, 0.11400022067312067]
  - [-0.15676044857266197, -0.11400022067312067]
  - [-5.5528262977267066e-05, 7.918640087166954e-05]
  - [-5.5528262977267066e-05, -7.918640087166954e-05]
  arclength: 4.998114932094722
  newton_iterations: 4
- parameter: 8.268377079736778
  frequency_hz: 8.26837707974
  initial_state: [0.8594419815801387, -0.9933799088957967, 20.909428341422032, 33.80631536346901]
  metrics:
    stroke_amplitude_deg: 53.71616293819107
    mean_lift_N: 0.014883527043834768
    mean_lift_gf: 1.517697383289377
    mean_drag_N: 0.010667566808260896
    lift_to_drag: 1.3952129207486246
    lift_coefficient: 1.4314227596016953
    aero_power_W: 0.035945360005677954
    damping_power_W: 0.000991303935788445
    input_power_W: 0.03693987490520167
    rotation_amplitude_deg: 66.70629156441368
    alpha_midstroke_deg: 24.801448742796445
    flip_phase_deg: -14.723444132537802
    flip_duration: 0.17625000000000002
    floquet_multipliers:
    - [-0.134079683834109, 0.15686341536068119]
    - [-0.134079683834109, -0.15686341536068119]
    - [-8.008884089083314e-05, 3.7753114335285234e-05]
    - [-8.008884089083314e-05, -3.7753114335285234e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.69240554687745e-05}
  stable: true
  collocation_multipliers:
  - [-0.134079683834109, 0.15686341536068119]
  - [-0.134079683834109, -0.15686341536068119]
  - [-8.008884089083314e-05, 3.7753114335285234e-05]
  - [-8.008884089083314e-05, -3.7753114335285234e-05]
  arclength: 5.103873615983033
  newton_iterations: 6
- parameter: 8.289899203831261
  frequency_hz: 8.28989920383
  initial_state: [0.8618824253777535, -1.0032531772927398, 21.257975996949355, 33.39077731396622]
  metrics:
    stroke_amplitude_deg: 53.977279661104745
    mean_lift_N: 0.015055221762035106
    mean_lift_gf: 1.535205372072533
    mean_drag_N: 0.010753095235187915
    lift_to_drag: 1.400082621120021
    lift_coefficient: 1.4265245219561786
    aero_power_W: 0.03651784390829087
    damping_power_W: 0.0010061810856168455
    input_power_W: 0.0375258952124458
    rotation_amplitude_deg: 66.73132193514498
    alpha_midstroke_deg: 24.841978790818846
    flip_phase_deg: -14.828544639934904
    flip_duration: 0.17400000000000002
    floquet_multipliers:
    - [-0.1557216260527451, 0.08748676810333204]
    - [-0.1557216260527451, -0.08748676810333204]
    - [-7.258750814384493e-05, 6.9285715550738e-05]
    - [-7.258750814384493e-05, -6.9285715550738e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.983807921169801e-05}
  stable: true
  collocation_multipliers:
  - [-0.1557216260527451, 0.08748676810333204]
  - [-0.1557216260527451, -0.08748676810333204]
  - [-7.258750814384493e-05, 6.9285715550738e-05]
  - [-7.258750814384493e-05, -6.9285715550738e-05]
  arclength: 5.156752957927188
  newton_iterations: 4
- parameter: 8.31955442198042
  frequency_hz: 8.31955442198
  initial_state: [0.8653517542128599, -1.0168120184055291, 21.757388723378213, 32.86885048165814]
  metrics:
    stroke_amplitude_deg: 54.350952943981746
    mean_lift_N: 0.015300083722475804
    mean_lift_gf: 1.560174343172827
    mean_drag_N: 0.010877840934106042
    lift_to_drag: 1.4065368132479672
    lift_coefficient: 1.4196847536313073
    aero_power_W: 0.03734927679524258
    damping_power_W: 0.0010276245369346198
    input_power_W: 0.038371379238890065
    rotation_amplitude_deg: 66.76433711106638
    alpha_midstroke_deg: 24.853331155540353
    flip_phase_deg: -14.962045581808606
    flip_duration: 0.17049999999999998
    floquet_multipliers:
    - [-0.14809879771434986, 0.08718060020125876]
    - [-0.14809879771434986, -0.08718060020125876]
    - [-9.302586280445741e-05, 3.867537094089377e-05]
    - [-9.302586280445741e-05, -3.867537094089377e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014391177478289077}
  stable: true
  collocation_multipliers:
  - [-0.14809879771434986, 0.08718060020125876]
  - [-0.14809879771434986, -0.08718060020125876]
  - [-9.302586280445741e-05, 3.867537094089377e-05]
  - [-9.302586280445741e-05, -3.867537094089377e-05]
  arclength: 5.22549610245459
  newton_iterations: 6
- parameter: 8.34912522508818
  frequency_hz: 8.34912522509
  initial_state: [0.8690031075556359, -1.028773911290198, 22.221069250594972, 32.612024934491416]
  metrics:
    stroke_amplitude_deg: 54.7180641285587
    mean_lift_N: 0.015540556101582203
    mean_lift_gf: 1.584695701547644
    mean_drag_N: 0.010987315187861684
    lift_to_drag: 1.414408873857623
    lift_coefficient: 1.4126537565457136
    aero_power_W: 0.038117899016486906
    damping_power_W: 0.0010467430810393958
    input_power_W: 0.03916832314036005
    rotation_amplitude_deg: 66.79253946325602
    alpha_midstroke_deg: 24.77736039593025
    flip_phase_deg: -15.063409164006242
    flip_duration: 0.16775000000000004
    floquet_multipliers:
    - [-0.1343053275383782, 0.10661510133191526]
    - [-0.1343053275383782, -0.10661510133191526]
    - [0.0002071657057485847, 0.0]
    - [4.659700408440654e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.398009765583321e-05}
  stable: true
  collocation_multipliers:
  - [-0.1343053275383782, 0.10661510133191526]
  - [-0.1343053275383782, -0.10661510133191526]
  - [0.0002071657057485847, 0.0]
  - [4.659700408440654e-05, 0.0]
  arclength: 5.294239246981992
  newton_iterations: 7
- parameter: 8.358907062712182
  frequency_hz: 8.35890706271
  initial_state: [0.8701629509760456, -1.0320206842915762, 22.381678038188685, 32.578925597503215]
  metrics:
    stroke_amplitude_deg: 54.83908709680187
    mean_lift_N: 0.015624498796230825
    mean_lift_gf: 1.5932554742170695
    mean_drag_N: 0.011031313987332238
    lift_to_drag: 1.4163769442310454
    lift_coefficient: 1.410714855937364
    aero_power_W: 0.03839999906412411
    damping_power_W: 0.001053130732973327
    input_power_W: 0.039453361865215066
    rotation_amplitude_deg: 66.80401631702746
    alpha_midstroke_deg: 27.32967941284865
    flip_phase_deg: -15.079978150601114
    flip_duration: 0.167
    floquet_multipliers:
    - [0.20458031170558877, 0.2371766406657562]
    - [0.20458031170558877, -0.2371766406657562]
    - [0.01317597818533447, 0.0]
    - [2.1288786129639093e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.882087271002981e-06}
  stable: true
  collocation_multipliers:
  - [0.20458031170558877, 0.2371766406657562]
  - [0.20458031170558877, -0.2371766406657562]
  - [0.01317597818533447, 0.0]
  - [2.1288786129639093e-07, 0.0]
  arclength: 5.314862190340213
  newton_iterations: 6
- parameter: 8.364351903534246
  frequency_hz: 8.36435190353
  initial_state: [0.8706392996695449, -1.0335179583958511, 22.47821568629749, 32.52252281128341]
  metrics:
    stroke_amplitude_deg: 54.90110903164011
    mean_lift_N: 0.01567345212506015
    mean_lift_gf: 1.5982473245257198
    mean_drag_N: 0.011061683822876641
    lift_to_drag: 1.4169137697324095
    lift_coefficient: 1.4101016007858018
    aero_power_W: 0.03858111584752166
    damping_power_W: 0.0010567913571006729
    input_power_W: 0.0396305728311397
    rotation_amplitude_deg: 66.81220967775536
    alpha_midstroke_deg: 27.27232741813509
    flip_phase_deg: -15.08510913374248
    flip_duration: 0.167
    floquet_multipliers:
    - [-0.13097784318953468, 0.11409779244134176]
    - [-0.13097784318953468, -0.11409779244134176]
    - [0.004114903359744297, 0.0]
    - [2.1564457301459034e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018506857102180204}
  stable: true
  collocation_multipliers:
  - [-0.13097784318953468, 0.11409779244134176]
  - [-0.13097784318953468, -0.11409779244134176]
  - [0.004114903359744297, 0.0]
  - [2.1564457301459034e-06, 0.0]
  arclength: 5.325173662019323
  newton_iterations: 4
- parameter: 8.371107510183846
  frequency_hz: 8.37110751018
  initial_state: [0.8712661548763814, -1.0340399795104753, 22.565892790420058, 32.606103994672836]
  metrics:
    stroke_amplitude_deg: 54.96467814645347
    mean_lift_N: 0.015728051031184777
    mean_lift_gf: 1.6038148635043339
    mean_drag_N: 0.011089149648819767
    lift_to_drag: 1.4183279628531964
    lift_coefficient: 1.4094648934489882
    aero_power_W: 0.03874957736983571
    damping_power_W: 0.0010592291598101285
    input_power_W: 0.03980369847699526
    rotation_amplitude_deg: 66.81584019387435
    alpha_midstroke_deg: 27.13038917516909
    flip_phase_deg: -15.070734605369049
    flip_duration: 0.16675
    floquet_multipliers:
    - [0.14312818300171642, 0.0]
    - [-0.019998971750833913, 0.025660951365457645]
    - [-0.019998971750833913, -0.025660951365457645]
    - [1.74405920943368e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001283311060536383}
  stable: true
  collocation_multipliers:
  - [0.14312818300171642, 0.0]
  - [-0.019998971750833913, 0.025660951365457645]
  - [-0.019998971750833913, -0.025660951365457645]
  - [1.74405920943368e-06, 0.0]
  arclength: 5.338578575202167
  newton_iterations: 3
- parameter: 8.38257798019642
  frequency_hz: 8.3825779802
  initial_state: [0.8716227810746341, -1.0285165823887519, 22.6664476955415, 32.9979963022107]
  metrics:
    stroke_amplitude_deg: 55.01047759683286
    mean_lift_N: 0.015819201259996293
    mean_lift_gf: 1.613109600117909
    mean_drag_N: 0.011148246954893823
    lift_to_drag: 1.4189855431083744
    lift_coefficient: 1.4114031656625918
    aero_power_W: 0.03903008627810464
    damping_power_W: 0.001058200264497939
    input_power_W: 0.04008092350022799
    rotation_amplitude_deg: 66.81595381644279
    alpha_midstroke_deg: 26.914404248780393
    flip_phase_deg: -14.948949099705164
    flip_duration: 0.16824999999999998
    floquet_multipliers:
    - [0.33136886310908403, 0.0]
    - [0.08487722759755267, 0.0]
    - [0.007293862784740853, 0.0]
    - [1.2592484057294704e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001837044092696791}
  stable: true
  collocation_multipliers:
  - [0.33136886310908403, 0.0]
  - [0.08487722759755267, 0.0]
  - [0.007293862784740853, 0.0]
  - [1.2592484057294704e-06, 0.0]
  arclength: 5.356004962339863
  newton_iterations: 5
- parameter: 8.387780041817482
  frequency_hz: 8.38778004182
  initial_state: [0.871366477688609, -1.0227593674178819, 22.680535417145258, 33.18596015055674]
  metrics:
    stroke_amplitude_deg: 54.995192489057
    mean_lift_N: 0.015856305141337228
    mean_lift_gf: 1.6168931430546851
    mean_drag_N: 0.011177424036614982
    lift_to_drag: 1.4186010201809627
    lift_coefficient: 1.4137448854453551
    aero_power_W: 0.03914054052026559
    damping_power_W: 0.001054803551483602
    input_power_W: 0.0401873552432705
    rotation_amplitude_deg: 66.81134922963976
    alpha_midstroke_deg: 26.793765241053922
    flip_phase_deg: -14.856236377995343
    flip_duration: 0.16975
    floquet_multipliers:
    - [-0.22575349313227172, 0.14927126137989974]
    - [-0.22575349313227172, -0.14927126137989974]
    - [0.09666593091342937, 0.0]
    - [3.591135478462573e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00019878960509666385}
  stable: true
  collocation_multipliers:
  - [-0.22575349313227172, 0.14927126137989974]
  - [-0.22575349313227172, -0.14927126137989974]
  - [0.09666593091342937, 0.0]
  - [3.591135478462573e-08, 0.0]
  arclength: 5.367332113979366
  newton_iterations: 5
- parameter: 8.391501246335878
  frequency_hz: 8.39150124634
  initial_state: [0.8711678424244235, -1.0188829193103266, 22.691046775003823, 33.243692068292944]
  metrics:
    stroke_amplitude_deg: 54.9846320776025
    mean_lift_N: 0.01588180915588403
    mean_lift_gf: 1.6194938287676253
    mean_drag_N: 0.011197032052394472
    lift_to_drag: 1.4183945425509188
    lift_coefficient: 1.4153067260177643
    aero_power_W: 0.039218187430680396
    damping_power_W: 0.0010525128586441768
    input_power_W: 0.04026303800604426
    rotation_amplitude_deg: 66.8085945054715
    alpha_midstroke_deg: 26.729249409714207
    flip_phase_deg: -14.799700044941599
    flip_duration: 0.17075
    floquet_multipliers:
    - [-0.21006070314134262, 0.1846806488419555]
    - [-0.21006070314134262, -0.1846806488419555]
    - [0.07573310474768524, 0.0]
    - [4.2465371443002367e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00019030564159512673}
  stable: true
  collocation_multipliers:
  - [-0.21006070314134262, 0.1846806488419555]
  - [-0.21006070314134262, -0.1846806488419555]
  - [0.07573310474768524, 0.0]
  - [4.2465371443002367e-08, 0.0]
  arclength: 5.374694762545042
  newton_iterations: 5
- parameter: 8.396575603873623
  frequency_hz: 8.39657560387
  initial_state: [0.8709590060217987, -1.0147253944854453, 22.716163233163726, 33.22629360244849]
  metrics:
    stroke_amplitude_deg: 54.97948055510939
    mean_lift_N: 0.015917052784111686
    mean_lift_gf: 1.6230876786784159
    mean_drag_N: 0.011222985438118803
    lift_to_drag: 1.4182547836201864
    lift_coefficient: 1.4169990446389629
    aero_power_W: 0.03933229657851833
    damping_power_W: 0.0010503893369866167
    input_power_W: 0.04037498820398302
    rotation_amplitude_deg: 66.80754673607854
    alpha_midstroke_deg: 26.66279891351719
    flip_phase_deg: -14.74357413672712
    flip_duration: 0.17200000000000001
    floquet_multipliers:
    - [-0.05074296335780671, 0.09344155603638087]
    - [-0.05074296335780671, -0.09344155603638087]
    - [0.047647492276637, 0.0]
    - [4.629190419357407e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00019065544943420984}
  stable: true
  collocation_multipliers:
  - [-0.05074296335780671, 0.09344155603638087]
  - [-0.05074296335780671, -0.09344155603638087]
  - [0.047647492276637, 0.0]
  - [4.629190419357407e-07, 0.0]
  arclength: 5.384266205680422
  newton_iterations: 4
- parameter: 8.40265441210945
  frequency_hz: 8.40265441211
  initial_state: [0.8707932904862792, -1.0103903872212219, 22.7442034130152, 33.14440449246371]
  metrics:
    stroke_amplitude_deg: 54.97783492374565
    mean_lift_N: 0.015957097609918675
    mean_lift_gf: 1.627171114490542
    mean_drag_N: 0.011249036005640823
    lift_to_drag: 1.4185302280050482
    lift_coefficient: 1.4185942748252924
    aero_power_W: 0.03945443686802054
    damping_power_W: 0.0010480571904880713
    input_power_W: 0.040499098228547276
    rotation_amplitude_deg: 66.80494098876926
    alpha_midstroke_deg: 26.530735085717076
    flip_phase_deg: -14.691864419324386
    flip_duration: 0.17375000000000002
    floquet_multipliers:
    - [0.6809463804181414, 0.0]
    - [0.024315160975971244, 0.0]
    - [0.0033771631764154793, 0.0]
    - [4.436722937240185e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.384952035652686e-05}
  stable: true
  collocation_multipliers:
  - [0.6809463804181414, 0.0]
  - [0.024315160975971244, 0.0]
  - [0.0033771631764154793, 0.0]
  - [4.436722937240185e-06, 0.0]
  arclength: 5.396709081756416
  newton_iterations: 4
- parameter: 8.409970744851922
  frequency_hz: 8.40997074485
  initial_state: [0.8707051757979297, -1.0062990148640527, 22.78235979611536, 32.976489891536865]
  metrics:
    stroke_amplitude_deg: 54.98484537020825
    mean_lift_N: 0.016004124348239643
    mean_lift_gf: 1.6319665072414784
    mean_drag_N: 0.011276231318028945
    lift_to_drag: 1.4192795355884134
    lift_coefficient: 1.4199383930238556
    aero_power_W: 0.039594538282153174
    damping_power_W: 0.0010459615200012697
    input_power_W: 0.04064527015738744
    rotation_amplitude_deg: 66.8002723222768
    alpha_midstroke_deg: 26.380930048998888
    flip_phase_deg: -14.650846786085289
    flip_duration: 0.175
    floquet_multipliers:
    - [-0.05885490129820426, 0.048259764015442505]
    - [-0.05885490129820426, -0.048259764015442505]
    - [0.013818361654964676, 0.0]
    - [3.0842484956841154e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011736556835579292}
  stable: true
  collocation_multipliers:
  - [-0.05885490129820426, 0.048259764015442505]
  - [-0.05885490129820426, -0.048259764015442505]
  - [0.013818361654964676, 0.0]
  - [3.0842484956841154e-06, 0.0]
  arclength: 5.412884820655208
  newton_iterations: 4
- parameter: 8.418494370030414
  frequency_hz: 8.41849437003
  initial_state: [0.8706437460941302, -1.0043614250805595, 22.885951248508327, 32.65216271513496]
  metrics:
    stroke_amplitude_deg: 55.02213955378586
    mean_lift_N: 0.01607071386787342
    mean_lift_gf: 1.6387567485199757
    mean_drag_N: 0.01132387414242838
    lift_to_drag: 1.4191886686253024
    lift_coefficient: 1.421032269400384
    aero_power_W: 0.03985011037591541
    damping_power_W: 0.0010473244969093126
    input_power_W: 0.040894434261121396
    rotation_amplitude_deg: 66.80453143729386
    alpha_midstroke_deg: 26.285162505777897
    flip_phase_deg: -14.635447283277951
    flip_duration: 0.17625000000000002
    floquet_multipliers:
    - [-0.1283532375894427, 0.002270345718201534]
    - [-0.1283532375894427, -0.002270345718201534]
    - [0.008856827397057185, 0.0]
    - [1.6464511720783179e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.33745742554661e-05}
  stable: true
  collocation_multipliers:
  - [-0.1283532375894427, 0.002270345718201534]
  - [-0.1283532375894427, -0.002270345718201534]
  - [0.008856827397057185, 0.0]
  - [1.6464511720783179e-06, 0.0]
  arclength: 5.433913281223637
  newton_iterations: 4
- parameter: 8.42909574736974
  frequency_hz: 8.42909574737
  initial_state: [0.8706993874242981, -1.0017748279526424, 22.98796879176254, 32.24610811101323]
  metrics:
    stroke_amplitude_deg: 55.064427876742776
    mean_lift_N: 0.016145980249467312
    mean_lift_gf: 1.6464317834803233
    mean_drag_N: 0.011369046289816515
    lift_to_drag: 1.4201701565706168
    lift_coefficient: 1.4219121048898589
    aero_power_W: 0.040108512425286395
    damping_power_W: 0.0010477728453014003
    input_power_W: 0.04115754115904118
    rotation_amplitude_deg: 66.80629676079934
    alpha_midstroke_deg: 26.139146449268548
    flip_phase_deg: -14.624164852545414
    flip_duration: 0.17750000000000002
    floquet_multipliers:
    - [-0.10451647593930871, 0.20467597021547881]
    - [-0.10451647593930871, -0.20467597021547881]
    - [0.003185258196804324, 0.0]
    - [1.4106012634758467e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.0514175969193355e-05}
  stable: true
  collocation_multipliers:
  - [-0.10451647593930871, 0.20467597021547881]
  - [-0.10451647593930871, -0.20467597021547881]
  - [0.003185258196804324, 0.0]
  - [1.4106012634758467e-06, 0.0]
  arclength: 5.461250279962595
  newton_iterations: 4
- parameter: 8.443654839858759
  frequency_hz: 8.44365483986
  initial_state: [0.8708774309158535, -1.0001506259511979, 23.156292262728403, 31.618290356015606]
  metrics:
    stroke_amplitude_deg: 55.14134575453243
    mean_lift_N: 0.016254388151682918
    mean_lift_gf: 1.6574863130307411
    mean_drag_N: 0.01143534531812485
    lift_to_drag: 1.421416467932976
    lift_coefficient: 1.4225499725752249
    aero_power_W: 0.04049949587624793
    damping_power_W: 0.001050533960975902
    input_power_W: 0.041551319086396116
    rotation_amplitude_deg: 66.81524628387355
    alpha_midstroke_deg: 25.887918230453263
    flip_phase_deg: -14.634506285253682
    flip_duration: 0.179
    floquet_multipliers:
    - [-0.10962930576863983, 0.14116177602381155]
    - [-0.10962930576863983, -0.14116177602381155]
    - [2.486291559314673e-05, 8.1454588263466e-05]
    - [2.486291559314673e-05, -8.1454588263466e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.102787590452462e-05}
  stable: true
  collocation_multipliers:
  - [-0.10962930576863983, 0.14116177602381155]
  - [-0.10962930576863983, -0.14116177602381155]
  - [2.486291559314673e-05, 8.1454588263466e-05]
  - [2.486291559314673e-05, -8.1454588263466e-05]
  arclength: 5.496788378323241
  newton_iterations: 4
- parameter: 8.45935447311494
  frequency_hz: 8.45935447311
  initial_state: [0.8711549615230407, -0.9999596122005523, 23.364053572813162, 30.88234798227591]
  metrics:
    stroke_amplitude_deg: 55.241326411167584
    mean_lift_N: 0.01637657202083439
    mean_lift_gf: 1.669945600264554
    mean_drag_N: 0.011511518199511357
    lift_to_drag: 1.4226248646794082
    lift_coefficient: 1.4227641955873243
    aero_power_W: 0.04095783933545223
    damping_power_W: 0.0010553635457596579
    input_power_W: 0.04200938544503666
    rotation_amplitude_deg: 66.8258292124119
    alpha_midstroke_deg: 25.692460177390107
    flip_phase_deg: -14.666378593437466
    flip_duration: 0.18025000000000002
    floquet_multipliers:
    - [-0.10801427023749238, 0.12894930111964836]
    - [-0.10801427023749238, -0.12894930111964836]
    - [5.549499661486194e-06, 8.907018799568061e-05]
    - [5.549499661486194e-06, -8.907018799568061e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.087103119437805e-05}
  stable: true
  collocation_multipliers:
  - [-0.10801427023749238, 0.12894930111964836]
  - [-0.10801427023749238, -0.12894930111964836]
  - [5.549499661486194e-06, 8.907018799568061e-05]
  - [5.549499661486194e-06, -8.907018799568061e-05]
  arclength: 5.54298790619208
  newton_iterations: 4
- parameter: 8.480553712838239
  frequency_hz: 8.48055371284
  initial_state: [0.8717514375100834, -1.000851092297172, 23.632668312087585, 29.89328590431196]
  metrics:
    stroke_amplitude_deg: 55.38429496020346
    mean_lift_N: 0.016536650308089283
    mean_lift_gf: 1.6862690427505094
    mean_drag_N: 0.01160041918407485
    lift_to_drag: 1.4255217889704306
    lift_coefficient: 1.422127165698189
    aero_power_W: 0.041530278061253686
    damping_power_W: 0.0010617967837947247
    input_power_W: 0.042595324581254555
    rotation_amplitude_deg: 66.83836538440785
    alpha_midstroke_deg: 25.438385122473626
    flip_phase_deg: -14.731805713573753
    flip_duration: 0.18150000000000002
    floquet_multipliers:
    - [-0.10333191649488035, 0.13891353654571573]
    - [-0.10333191649488035, -0.13891353654571573]
    - [0.0023318086856558783, 0.0]
    - [3.1835685697119347e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.629326077665926e-05}
  stable: true
  collocation_multipliers:
  - [-0.10333191649488035, 0.13891353654571573]
  - [-0.10333191649488035, -0.13891353654571573]
  - [0.0023318086856558783, 0.0]
  - [3.1835685697119347e-06, 0.0]
  arclength: 5.603047292421571
  newton_iterations: 4
- parameter: 8.505757701047173
  frequency_hz: 8.50575770105
  initial_state: [0.8725040487419135, -1.0040187047582256, 23.996101629245857, 28.690245105293545]
  metrics:
    stroke_amplitude_deg: 55.57777687611672
    mean_lift_N: 0.016737425646706224
    mean_lift_gf: 1.7067424295458922
    mean_drag_N: 0.011716723739013259
    lift_to_drag: 1.4285073216308326
    lift_coefficient: 1.4209306295516397
    aero_power_W: 0.042281473583994436
    damping_power_W: 0.0010723408844609688
    input_power_W: 0.04335420190104407
    rotation_amplitude_deg: 66.85724314750293
    alpha_midstroke_deg: 25.20368396531054
    flip_phase_deg: -14.8302840142263
    flip_duration: 0.18225
    floquet_multipliers:
    - [-0.09961561703153288, 0.1401877293826694]
    - [-0.09961561703153288, -0.1401877293826694]
    - [0.004868772898735372, 0.0]
    - [1.4711888121704544e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.936448410399426e-06}
  stable: true
  collocation_multipliers:
  - [-0.09961561703153288, 0.1401877293826694]
  - [-0.09961561703153288, -0.1401877293826694]
  - [0.004868772898735372, 0.0]
  - [1.4711888121704544e-06, 0.0]
  arclength: 5.681124494519909
  newton_iterations: 4
- parameter: 8.53785314944801
  frequency_hz: 8.53785314945
  initial_state: [0.8736875155301549, -1.0098376460516256, 24.476964265069032, 27.143069922559516]
  metrics:
    stroke_amplitude_deg: 55.84674764589357
    mean_lift_N: 0.01699788989606243
    mean_lift_gf: 1.7333023913428574
    mean_drag_N: 0.011861987402853033
    lift_to_drag: 1.4329715012152278
    lift_coefficient: 1.4184513641088823
    aero_power_W: 0.043255214543670324
    damping_power_W: 0.0010875549061878276
    input_power_W: 0.04434212573729107
    rotation_amplitude_deg: 66.88674739064052
    alpha_midstroke_deg: 25.093471571353813
    flip_phase_deg: -14.980735085784065
    flip_duration: 0.18250000000000002
    floquet_multipliers:
    - [-0.11430027284046673, 0.097660981778742]
    - [-0.11430027284046673, -0.097660981778742]
    - [0.0022023615692683377, 0.0]
    - [4.07588582804128e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.4516953266832204e-05}
  stable: true
  collocation_multipliers:
  - [-0.11430027284046673, 0.097660981778742]
  - [-0.11430027284046673, -0.097660981778742]
  - [0.0022023615692683377, 0.0]
  - [4.07588582804128e-06, 0.0]
  arclength: 5.782624857247749
  newton_iterations: 4
- parameter: 8.578489546092891
  frequency_hz: 8.57848954609
  initial_state: [0.8754930585021876, -1.0194650488577994, 25.110923067297485, 25.200237481845644]
  metrics:
    stroke_amplitude_deg: 56.21881760738245
    mean_lift_N: 0.017335684289294342
    mean_lift_gf: 1.7677478332860195
    mean_drag_N: 0.012042369822987576
    lift_to_drag: 1.4395575409254084
    lift_coefficient: 1.4140621346694924
    aero_power_W: 0.04451536135252984
    damping_power_W: 0.001109133259357749
    input_power_W: 0.04562784662667179
    rotation_amplitude_deg: 66.92422817965947
    alpha_midstroke_deg: 25.044416560719146
    flip_phase_deg: -15.198492003954893
    flip_duration: 0.18150000000000002
    floquet_multipliers:
    - [-0.0815907005762967, 0.1563656868977087]
    - [-0.0815907005762967, -0.1563656868977087]
    - [0.00698753827466252, 0.0]
    - [9.04733714860282e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.346423362088132e-05}
  stable: true
  collocation_multipliers:
  - [-0.0815907005762967, 0.1563656868977087]
  - [-0.0815907005762967, -0.1563656868977087]
  - [0.00698753827466252, 0.0]
  - [9.04733714860282e-07, 0.0]
  arclength: 5.9145753287939415
  newton_iterations: 5
- parameter: 8.633209509652998
  frequency_hz: 8.63320950965
  initial_state: [0.878084983036869, -1.0350447648647587, 26.026310207795834, 22.643949355075865]
  metrics:
    stroke_amplitude_deg: 56.76380839138884
    mean_lift_N: 0.01781144855837602
    mean_lift_gf: 1.8162622871598375
    mean_drag_N: 0.012294918125663
    lift_to_drag: 1.4486837875885037
    lift_coefficient: 1.4070975290719177
    aero_power_W: 0.04632545891176191
    damping_power_W: 0.0011423932696410246
    input_power_W: 0.04746941888854318
    rotation_amplitude_deg: 66.97700236064522
    alpha_midstroke_deg: 25.044241692367958
    flip_phase_deg: -15.50862324746774
    flip_duration: 0.17800000000000002
    floquet_multipliers:
    - [-0.015800947251871516, 0.19912953484702342]
    - [-0.015800947251871516, -0.19912953484702342]
    - [0.014488047476319833, 0.0]
    - [3.053323655846866e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.300455697441486e-05}
  stable: true
  collocation_multipliers:
  - [-0.015800947251871516, 0.19912953484702342]
  - [-0.015800947251871516, -0.19912953484702342]
  - [0.014488047476319833, 0.0]
  - [3.053323655846866e-07, 0.0]
  arclength: 6.086110941803991
  newton_iterations: 6
- parameter: 8.658832076937491
  frequency_hz: 8.65883207694
  initial_state: [0.879339851450437, -1.0431506537353465, 26.481896319456286, 21.4565861903328]
  metrics:
    stroke_amplitude_deg: 57.03682905096986
    mean_lift_N: 0.018043746331632724
    mean_lift_gf: 1.8399500677226905
    mean_drag_N: 0.012419292118241748
    lift_to_drag: 1.4528804186133641
    lift_coefficient: 1.403491876932112
    aero_power_W: 0.04722949047540999
    damping_power_W: 0.001159751202771227
    input_power_W: 0.0483841490078347
    rotation_amplitude_deg: 67.00449978617934
    alpha_midstroke_deg: 24.978120470593772
    flip_phase_deg: -15.657549077414354
    flip_duration: 0.17600000000000002
    floquet_multipliers:
    - [-0.13120203839363254, 0.09392399638623904]
    - [-0.13120203839363254, -0.09392399638623904]
    - [0.00012837615246558788, 0.0]
    - [4.811465827252486e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010525493267828297}
  stable: true
  collocation_multipliers:
  - [-0.13120203839363254, 0.09392399638623904]
  - [-0.13120203839363254, -0.09392399638623904]
  - [0.00012837615246558788, 0.0]
  - [4.811465827252486e-05, 0.0]
  arclength: 6.171878748309016
  newton_iterations: 5
- parameter: 8.674881878369288
  frequency_hz: 8.67488187837
  initial_state: [0.8803483586810442, -1.0486067859065678, 26.752892263877936, 20.758259463877643]
  metrics:
    stroke_amplitude_deg: 57.2133089207712
    mean_lift_N: 0.018186500245859903
    mean_lift_gf: 1.854506915803042
    mean_drag_N: 0.012486429082599892
    lift_to_drag: 1.4565013043803838
    lift_coefficient: 1.4006848537635412
    aero_power_W: 0.04775522786811961
    damping_power_W: 0.0011701676818668288
    input_power_W: 0.0489288662348553
    rotation_amplitude_deg: 67.02208101636934
    alpha_midstroke_deg: 25.01060783737153
    flip_phase_deg: -15.756087606547844
    flip_duration: 0.17425000000000002
    floquet_multipliers:
    - [-0.12254876974086194, 0.11068686002405276]
    - [-0.12254876974086194, -0.11068686002405276]
    - [0.0005526436518829279, 0.0]
    - [1.1060739589553236e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.093327795921529e-05}
  stable: true
  collocation_multipliers:
  - [-0.12254876974086194, 0.11068686002405276]
  - [-0.12254876974086194, -0.11068686002405276]
  - [0.0005526436518829279, 0.0]
  - [1.1060739589553236e-05, 0.0]
  arclength: 6.227627822537282
  newton_iterations: 3
- parameter: 8.695414085366313
  frequency_hz: 8.69541408537
  initial_state: [0.8814427862054843, -1.055512432145832, 27.123909063541188, 19.85067326841259]
  metrics:
    stroke_amplitude_deg: 57.44178401128056
    mean_lift_N: 0.018376422718019893
    mean_lift_gf: 1.8738736182100812
    mean_drag_N: 0.012584132014000927
    lift_to_drag: 1.4602852781244304
    lift_coefficient: 1.397452862230266
    aero_power_W: 0.048490575596845414
    damping_power_W: 0.001184607636279758
    input_power_W: 0.04967653132855559
    rotation_amplitude_deg: 67.04476173178159
    alpha_midstroke_deg: 25.012276574686133
    flip_phase_deg: -15.875493597089712
    flip_duration: 0.17225
    floquet_multipliers:
    - [-0.12492688945120434, 0.11972285787342657]
    - [-0.12492688945120434, -0.11972285787342657]
    - [0.00046940134283353786, 0.0]
    - [1.1449598089898391e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.713747104241196e-05}
  stable: true
  collocation_multipliers:
  - [-0.12492688945120434, 0.11972285787342657]
  - [-0.12492688945120434, -0.11972285787342657]
  - [0.00046940134283353786, 0.0]
  - [1.1449598089898391e-05, 0.0]
  arclength: 6.300101619034028
  newton_iterations: 4
- parameter: 8.724445179935008
  frequency_hz: 8.72444517994
  initial_state: [0.8830548310596943, -1.0657642597583568, 27.665629061524672, 18.58400161164644]
  metrics:
    stroke_amplitude_deg: 57.778495120492614
    mean_lift_N: 0.01865173582362612
    mean_lift_gf: 1.9019477419532789
    mean_drag_N: 0.012725430889510485
    lift_to_drag: 1.4657056397988584
    lift_coefficient: 1.3925914943286994
    aero_power_W: 0.04956732302258757
    damping_power_W: 0.001206153807092805
    input_power_W: 0.05076918709641339
    rotation_amplitude_deg: 67.07553255914745
    alpha_midstroke_deg: 24.992021405609332
    flip_phase_deg: -16.04466886446127
    flip_duration: 0.1695
    floquet_multipliers:
    - [-0.11214056827500926, 0.13725179716788982]
    - [-0.11214056827500926, -0.13725179716788982]
    - [0.0006678282030684647, 0.0]
    - [7.3900270997859175e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.449481885211842e-05}
  stable: true
  collocation_multipliers:
  - [-0.11214056827500926, 0.13725179716788982]
  - [-0.11214056827500926, -0.13725179716788982]
  - [0.0006678282030684647, 0.0]
  - [7.3900270997859175e-06, 0.0]
  arclength: 6.394317554479798
  newton_iterations: 4
- parameter: 8.742731183266617
  frequency_hz: 8.74273118327
  initial_state: [0.8841086382471365, -1.0722317876347003, 28.003560575764784, 17.828023126289334]
  metrics:
    stroke_amplitude_deg: 57.99211266202462
    mean_lift_N: 0.018825827495900095
    mean_lift_gf: 1.9197001520294998
    mean_drag_N: 0.012810876866659266
    lift_to_drag: 1.46951904165865
    lift_coefficient: 1.389423163393295
    aero_power_W: 0.05023825252098492
    damping_power_W: 0.001219506202576509
    input_power_W: 0.05145527943290082
    rotation_amplitude_deg: 67.09586086518937
    alpha_midstroke_deg: 24.993584822956155
    flip_phase_deg: -16.148201535910882
    flip_duration: 0.1675
    floquet_multipliers:
    - [0.06293064381330216, 0.21110671171720807]
    - [0.06293064381330216, -0.21110671171720807]
    - [0.006678563577612475, 0.0]
    - [4.4091168922912425e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.8183406793894484e-05}
  stable: true
  collocation_multipliers:
  - [0.06293064381330216, 0.21110671171720807]
  - [0.06293064381330216, -0.21110671171720807]
  - [0.006678563577612475, 0.0]
  - [4.4091168922912425e-07, 0.0]
  arclength: 6.455557912519549
  newton_iterations: 4
- parameter: 8.769948980045779
  frequency_hz: 8.76994898005
  initial_state: [0.8858006355712144, -1.0823047286643337, 28.516646190053823, 16.749020335277105]
  metrics:
    stroke_amplitude_deg: 58.32266097309841
    mean_lift_N: 0.019089586702281364
    mean_lift_gf: 1.946596105936417
    mean_drag_N: 0.012938935557079829
    lift_to_drag: 1.4753599025258355
    lift_coefficient: 1.3843321412815754
    aero_power_W: 0.05125813572142032
    damping_power_W: 0.0012401988003575865
    input_power_W: 0.05249742369824757
    rotation_amplitude_deg: 67.1268652184068
    alpha_midstroke_deg: 24.95251878067003
    flip_phase_deg: -16.300655642196798
    flip_duration: 0.16475
    floquet_multipliers:
    - [-0.1486201930290947, 0.050001443164540305]
    - [-0.1486201930290947, -0.050001443164540305]
    - [-5.192318924883333e-05, 5.2123996030412095e-05]
    - [-5.192318924883333e-05, -5.2123996030412095e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.7349871025522863e-05}
  stable: true
  collocation_multipliers:
  - [-0.1486201930290947, 0.050001443164540305]
  - [-0.1486201930290947, -0.050001443164540305]
  - [-5.192318924883333e-05, 5.2123996030412095e-05]
  - [-5.192318924883333e-05, -5.2123996030412095e-05]
  arclength: 6.535170377971224
  newton_iterations: 6
- parameter: 8.783126786657654
  frequency_hz: 8.78312678666
  initial_state: [0.8867056373822103, -1.0874931337402303, 28.772384573858563, 16.254577970790585]
  metrics:
    stroke_amplitude_deg: 58.49102034539413
    mean_lift_N: 0.019220589545456225
    mean_lift_gf: 1.959954678249578
    mean_drag_N: 0.01300152016897502
    lift_to_drag: 1.4783340175344655
    lift_coefficient: 1.3816644289715678
    aero_power_W: 0.05176438809269103
    damping_power_W: 0.0012506891863959715
    input_power_W: 0.05301539612892432
    rotation_amplitude_deg: 67.14284970626372
    alpha_midstroke_deg: 24.958775095818297
    flip_phase_deg: -16.37361674868234
    flip_duration: 0.16325000000000003
    floquet_multipliers:
    - [-0.12225440154906575, 0.1177785186512954]
    - [-0.12225440154906575, -0.1177785186512954]
    - [5.1590743362442604e-05, 4.5743244883374374e-05]
    - [5.1590743362442604e-05, -4.5743244883374374e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.014287557998361e-06}
  stable: true
  collocation_multipliers:
  - [-0.12225440154906575, 0.1177785186512954]
  - [-0.12225440154906575, -0.1177785186512954]
  - [5.1590743362442604e-05, 4.5743244883374374e-05]
  - [5.1590743362442604e-05, -4.5743244883374374e-05]
  arclength: 6.574976610697062
  newton_iterations: 5
- parameter: 8.798269245949427
  frequency_hz: 8.79826924595
  initial_state: [0.8877450641165999, -1.0932808054816816, 29.061419997993955, 15.730421599156626]
  metrics:
    stroke_amplitude_deg: 58.68225823069204
    mean_lift_N: 0.01937067253908444
    mean_lift_gf: 1.9752588844390733
    mean_drag_N: 0.013071114673822756
    lift_to_drag: 1.481944962037375
    lift_coefficient: 1.3786344856978423
    aero_power_W: 0.05233714671763201
    damping_power_W: 0.0012622853685347224
    input_power_W: 0.05360500954114067
    rotation_amplitude_deg: 67.15600050962867
    alpha_midstroke_deg: 24.94859222793648
    flip_phase_deg: -16.452226977537418
    flip_duration: 0.16175
    floquet_multipliers:
    - [0.022086073108616676, 0.22064754564880024]
    - [0.022086073108616676, -0.22064754564880024]
    - [0.0007429801302228266, 0.0]
    - [3.610597891586323e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010404727135913772}
  stable: true
  collocation_multipliers:
  - [0.022086073108616676, 0.22064754564880024]
  - [0.022086073108616676, -0.22064754564880024]
  - [0.0007429801302228266, 0.0]
  - [3.610597891586323e-06, 0.0]
  arclength: 6.626724713240652
  newton_iterations: 4
- parameter: 8.820283276897616
  frequency_hz: 8.8202832769
  initial_state: [0.8892057811021686, -1.1015444648821773, 29.491164541461355, 15.058754014175603]
  metrics:
    stroke_amplitude_deg: 58.96249754975913
    mean_lift_N: 0.019593526035935234
    mean_lift_gf: 1.9979836168248315
    mean_drag_N: 0.013177606433243887
    lift_to_drag: 1.486880499519666
    lift_coefficient: 1.3743848533685792
    aero_power_W: 0.05319817261989427
    damping_power_W: 0.0012794363699382713
    input_power_W: 0.05448523106042508
    rotation_amplitude_deg: 67.18016753525673
    alpha_midstroke_deg: 24.98550848230351
    flip_phase_deg: -16.553727317782048
    flip_duration: 0.1595
    floquet_multipliers:
    - [0.0397485989195899, 0.20986040786076712]
    - [0.0397485989195899, -0.20986040786076712]
    - [-5.2135802439095614e-05, 1.4024648711154852e-05]
    - [-5.2135802439095614e-05, -1.4024648711154852e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001398924156911915}
  stable: true
  collocation_multipliers:
  - [0.0397485989195899, 0.20986040786076712]
  - [0.0397485989195899, -0.20986040786076712]
  - [-5.2135802439095614e-05, 1.4024648711154852e-05]
  - [-5.2135802439095614e-05, -1.4024648711154852e-05]
  arclength: 6.693997246547317
  newton_iterations: 5
- parameter: 8.85327774185151
  frequency_hz: 8.85327774185
  initial_state: [0.8910547547111026, -1.1111151662282108, 30.123176489719263, 14.93626077875463]
  metrics:
    stroke_amplitude_deg: 59.3493629651088
    mean_lift_N: 0.019935779298093283
    mean_lift_gf: 2.0328837368615464
    mean_drag_N: 0.0133521051678645
    lift_to_drag: 1.493081356644359
    lift_coefficient: 1.3699524292469074
    aero_power_W: 0.05450124235386691
    damping_power_W: 0.0013013405114874893
    input_power_W: 0.05580646617649612
    rotation_amplitude_deg: 67.21292016632857
    alpha_midstroke_deg: 24.97333312544344
    flip_phase_deg: -16.600260659850644
    flip_duration: 0.1575
    floquet_multipliers:
    - [0.0372174952709948, 0.22198150438417047]
    - [0.0372174952709948, -0.22198150438417047]
    - [0.05007034394223863, 0.0]
    - [4.811386118453158e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.95853259985707e-05}
  stable: true
  collocation_multipliers:
  - [0.0372174952709948, 0.22198150438417047]
  - [0.0372174952709948, -0.22198150438417047]
  - [0.05007034394223863, 0.0]
  - [4.811386118453158e-08, 0.0]
  arclength: 6.781451539845983
  newton_iterations: 4
- parameter: 8.88543056772366
  frequency_hz: 8.88543056772
  initial_state: [0.8899060320911873, -1.0928065220404553, 30.450113132251722, 18.29326989188683]
  metrics:
    stroke_amplitude_deg: 59.37068327124055
    mean_lift_N: 0.020232078675824015
    mean_lift_gf: 2.063097864798276
    mean_drag_N: 0.013558562302850446
    lift_to_drag: 1.4921994105208767
    lift_coefficient: 1.3792786922087958
    aero_power_W: 0.055433693264366334
    damping_power_W: 0.0012881597553953453
    input_power_W: 0.05672280439769439
    rotation_amplitude_deg: 67.20162572974381
    alpha_midstroke_deg: 24.931890691997157
    flip_phase_deg: -16.123273148858107
    flip_duration: 0.16425
    floquet_multipliers:
    - [-0.06689519276034087, 0.015172790399116183]
    - [-0.06689519276034087, -0.015172790399116183]
    - [0.03427530171949266, 0.0]
    - [6.627506616675424e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6772406491819678e-05}
  stable: true
  collocation_multipliers:
  - [-0.06689519276034087, 0.015172790399116183]
  - [-0.06689519276034087, -0.015172790399116183]
  - [0.03427530171949266, 0.0]
  - [6.627506616675424e-07, 0.0]
  arclength: 6.809874185168049
  newton_iterations: 9
- parameter: 8.89314634182487
  frequency_hz: 8.89314634182
  initial_state: [0.8896884522200913, -1.0899130163780628, 30.543004120846835, 18.35958098734812]
  metrics:
    stroke_amplitude_deg: 59.396370992378195
    mean_lift_N: 0.020299821824829326
    mean_lift_gf: 2.0700057435341654
    mean_drag_N: 0.013600221124296723
    lift_to_drag: 1.492609689158936
    lift_coefficient: 1.380301935337691
    aero_power_W: 0.055676652637534824
    damping_power_W: 0.0012877307735893542
    input_power_W: 0.05696810318417975
    rotation_amplitude_deg: 67.20020751264988
    alpha_midstroke_deg: 24.917102674006337
    flip_phase_deg: -16.086040731385516
    flip_duration: 0.16550000000000004
    floquet_multipliers:
    - [-0.10879500544312143, 0.10540255210697229]
    - [-0.10879500544312143, -0.10540255210697229]
    - [0.022852723642390955, 0.0]
    - [2.0358215909358205e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.529571545576942e-05}
  stable: true
  collocation_multipliers:
  - [-0.10879500544312143, 0.10540255210697229]
  - [-0.10879500544312143, -0.10540255210697229]
  - [0.022852723642390955, 0.0]
  - [2.0358215909358205e-07, 0.0]
  arclength: 6.826927772361288
  newton_iterations: 4
- parameter: 8.90092476938734
  frequency_hz: 8.90092476939
  initial_state: [0.8894715454900493, -1.0878281222874497, 30.6518250850473, 18.292971760751392]
  metrics:
    stroke_amplitude_deg: 59.43261118248912
    mean_lift_N: 0.020370622658923025
    mean_lift_gf: 2.077225419375936
    mean_drag_N: 0.01364447962725808
    lift_to_drag: 1.4929570944008654
    lift_coefficient: 1.3810105346105748
    aero_power_W: 0.0559506524069188
    damping_power_W: 0.001288701503246099
    input_power_W: 0.05724106248859174
    rotation_amplitude_deg: 67.20121837562267
    alpha_midstroke_deg: 24.921187583505453
    flip_phase_deg: -16.066235157530357
    flip_duration: 0.16599999999999998
    floquet_multipliers:
    - [-0.07785754000940254, 0.1731690060182373]
    - [-0.07785754000940254, -0.1731690060182373]
    - [0.014514589642521437, 0.0]
    - [2.0417623883298615e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9848824472458146e-05}
  stable: true
  collocation_multipliers:
  - [-0.07785754000940254, 0.1731690060182373]
  - [-0.07785754000940254, -0.1731690060182373]
  - [0.014514589642521437, 0.0]
  - [2.0417623883298615e-07, 0.0]
  arclength: 6.8490974357125
  newton_iterations: 3
- parameter: 8.90977234293546
  frequency_hz: 8.90977234294
  initial_state: [0.8892272947762032, -1.0861703939694567, 30.787286996754318, 18.123188731346005]
  metrics:
    stroke_amplitude_deg: 59.481973169136126
    mean_lift_N: 0.020453254964494766
    mean_lift_gf: 2.0856515695466613
    mean_drag_N: 0.013696384553702048
    lift_to_drag: 1.4933324107759793
    lift_coefficient: 1.3815641496077098
    aero_power_W: 0.056283495868436076
    damping_power_W: 0.001290887631320772
    input_power_W: 0.05757098387973562
    rotation_amplitude_deg: 67.20662811923378
    alpha_midstroke_deg: 24.940965117369135
    flip_phase_deg: -16.057615981462092
    flip_duration: 0.167
    floquet_multipliers:
    - [-0.09382591401533796, 0.06289623075627673]
    - [-0.09382591401533796, -0.06289623075627673]
    - [0.006967231872069206, 0.0]
    - [1.1280180895022428e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.905092795239981e-05}
  stable: true
  collocation_multipliers:
  - [-0.09382591401533796, 0.06289623075627673]
  - [-0.09382591401533796, -0.06289623075627673]
  - [0.006967231872069206, 0.0]
  - [1.1280180895022428e-06, 0.0]
  arclength: 6.8779179980690754
  newton_iterations: 3
- parameter: 8.921907650534985
  frequency_hz: 8.92190765053
  initial_state: [0.889067647316851, -1.083964345511405, 30.955098232363227, 17.826725159074567]
  metrics:
    stroke_amplitude_deg: 59.55020090369069
    mean_lift_N: 0.02056161893353104
    mean_lift_gf: 2.096701619159554
    mean_drag_N: 0.013756549969361745
    lift_to_drag: 1.4946784607569035
    lift_coefficient: 1.3819361195929574
    aero_power_W: 0.05669284634269564
    damping_power_W: 0.0012931827277295495
    input_power_W: 0.05798878748665295
    rotation_amplitude_deg: 67.21340657220652
    alpha_midstroke_deg: 24.92609868842384
    flip_phase_deg: -16.056644622343175
    flip_duration: 0.168
    floquet_multipliers:
    - [-0.08061422614059978, 0.09827872991409117]
    - [-0.08061422614059978, -0.09827872991409117]
    - [0.0014605345032097103, 0.0]
    - [4.297461537862652e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.756809630468027e-05}
  stable: true
  collocation_multipliers:
  - [-0.08061422614059978, 0.09827872991409117]
  - [-0.08061422614059978, -0.09827872991409117]
  - [0.0014605345032097103, 0.0]
  - [4.297461537862652e-06, 0.0]
  arclength: 6.915384729132623
  newton_iterations: 4
- parameter: 8.935257621548594
  frequency_hz: 8.93525762155
  initial_state: [0.8888106564748989, -1.0827258633082881, 31.170352129174645, 17.381087140862036]
  metrics:
    stroke_amplitude_deg: 59.64002840009404
    mean_lift_N: 0.020687491471232423
    mean_lift_gf: 2.1095370459058316
    mean_drag_N: 0.013831364254847702
    lift_to_drag: 1.4956942128092494
    lift_coefficient: 1.38207166373976
    aero_power_W: 0.05720826989821697
    damping_power_W: 0.0012980050518715646
    input_power_W: 0.058503403828546276
    rotation_amplitude_deg: 67.22219419569853
    alpha_midstroke_deg: 24.954105306638994
    flip_phase_deg: -16.073637387321927
    flip_duration: 0.16875
    floquet_multipliers:
    - [-0.09189307778699696, 0.09096512761991193]
    - [-0.09189307778699696, -0.09096512761991193]
    - [3.0181368206324996e-05, 7.160943381777975e-05]
    - [3.0181368206324996e-05, -7.160943381777975e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.907614522182925e-05}
  stable: true
  collocation_multipliers:
  - [-0.09189307778699696, 0.09096512761991193]
  - [-0.09189307778699696, -0.09096512761991193]
  - [3.0181368206324996e-05, 7.160943381777975e-05]
  - [3.0181368206324996e-05, -7.160943381777975e-05]
  arclength: 6.964091479515235
  newton_iterations: 4
- parameter: 8.952559617217373
  frequency_hz: 8.95255961722
  initial_state: [0.8885782371816323, -1.0817877882771012, 31.449339071722182, 16.72149717868076]
  metrics:
    stroke_amplitude_deg: 59.76389457911888
    mean_lift_N: 0.020850259665407867
    mean_lift_gf: 2.1261347825616155
    mean_drag_N: 0.013923573722574493
    lift_to_drag: 1.4974790295111546
    lift_coefficient: 1.381821079800314
    aero_power_W: 0.057869300937709464
    damping_power_W: 0.0013048018127677803
    input_power_W: 0.0591688864350335
    rotation_amplitude_deg: 67.23542165852353
    alpha_midstroke_deg: 24.9081682639231
    flip_phase_deg: -16.111569844452916
    flip_duration: 0.1695
    floquet_multipliers:
    - [0.02439896705768525, 0.21083532287298673]
    - [0.02439896705768525, -0.21083532287298673]
    - [0.0013800351693148735, 0.0]
    - [1.6008760200417713e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.815977041367374e-05}
  stable: true
  collocation_multipliers:
  - [0.02439896705768525, 0.21083532287298673]
  - [0.02439896705768525, -0.21083532287298673]
  - [0.0013800351693148735, 0.0]
  - [1.6008760200417713e-06, 0.0]
  arclength: 7.027410255012631
  newton_iterations: 4
- parameter: 8.976656920554953
  frequency_hz: 8.97665692055
  initial_state: [0.8883210123343985, -1.081644910132452, 31.851734830686194, 15.687308184063651]
  metrics:
    stroke_amplitude_deg: 59.95095256353359
    mean_lift_N: 0.02107992025125574
    mean_lift_gf: 2.1495536448487242
    mean_drag_N: 0.014050173140620702
    lift_to_drag: 1.5003317069674547
    lift_coefficient: 1.380893242360804
    aero_power_W: 0.058810900747094066
    damping_power_W: 0.0013156229505010978
    input_power_W: 0.06012100770909149
    rotation_amplitude_deg: 67.25141992289826
    alpha_midstroke_deg: 24.94575847300794
    flip_phase_deg: -16.18696271397993
    flip_duration: 0.16999999999999998
    floquet_multipliers:
    - [-0.09670870214504035, 0.08265207241969763]
    - [-0.09670870214504035, -0.08265207241969763]
    - [0.00045166902713996505, 0.0]
    - [1.214632022940941e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.174810459537746e-05}
  stable: true
  collocation_multipliers:
  - [-0.09670870214504035, 0.08265207241969763]
  - [-0.09670870214504035, -0.08265207241969763]
  - [0.00045166902713996505, 0.0]
  - [1.214632022940941e-05, 0.0]
  arclength: 7.109724663159246
  newton_iterations: 5
- parameter: 9.005738610233742
  frequency_hz: 9.00573861023
  initial_state: [0.8881106166486286, -1.0827675576287663, 32.34714549132275, 14.355464432869418]
  metrics:
    stroke_amplitude_deg: 60.19170650797831
    mean_lift_N: 0.021359882592736162
    mean_lift_gf: 2.178101858711809
    mean_drag_N: 0.014198680091868393
    lift_to_drag: 1.5043569158917103
    lift_coefficient: 1.3791117060343279
    aero_power_W: 0.059961265016739596
    damping_power_W: 0.0013300922099039546
    input_power_W: 0.06128979883083637
    rotation_amplitude_deg: 67.27646525511283
    alpha_midstroke_deg: 24.914759399511397
    flip_phase_deg: -16.30048744245852
    flip_duration: 0.16999999999999998
    floquet_multipliers:
    - [-0.07453944766800955, 0.11607016523965283]
    - [-0.07453944766800955, -0.11607016523965283]
    - [0.0006303800041520529, 0.0]
    - [7.469284912914913e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.5426675187497285e-05}
  stable: true
  collocation_multipliers:
  - [-0.07453944766800955, 0.11607016523965283]
  - [-0.07453944766800955, -0.11607016523965283]
  - [0.0006303800041520529, 0.0]
  - [7.469284912914913e-06, 0.0]
  arclength: 7.216733393749845
  newton_iterations: 6
- parameter: 9.03152680875354
  frequency_hz: 9.03152680875
  initial_state: [0.8879667252080562, -1.0847290353016112, 32.80463895738334, 13.083675825054176]
  metrics:
    stroke_amplitude_deg: 60.42117335110788
    mean_lift_N: 0.021613666530480316
    mean_lift_gf: 2.2039806183029187
    mean_drag_N: 0.01433173869419138
    lift_to_drag: 1.5080980048317714
    lift_coefficient: 1.3770203465013386
    aero_power_W: 0.06102004987144216
    damping_power_W: 0.0013446041290787773
    input_power_W: 0.062364861414237194
    rotation_amplitude_deg: 67.29912050358557
    alpha_midstroke_deg: 24.88516808136156
    flip_phase_deg: -16.41882414209538
    flip_duration: 0.1695
    floquet_multipliers:
    - [0.0814571209097287, 0.19326776563980205]
    - [0.0814571209097287, -0.19326776563980205]
    - [0.01637272631061991, 0.0]
    - [1.2311883012845577e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.3258105855072526e-06}
  stable: true
  collocation_multipliers:
  - [0.0814571209097287, 0.19326776563980205]
  - [0.0814571209097287, -0.19326776563980205]
  - [0.01637272631061991, 0.0]
  - [1.2311883012845577e-07, 0.0]
  arclength: 7.323742124340444
  newton_iterations: 4
- parameter: 9.050330190224567
  frequency_hz: 9.05033019022
  initial_state: [0.8878847027257007, -1.086680737346391, 33.149111833099965, 12.10999324717517]
  metrics:
    stroke_amplitude_deg: 60.59787804659009
    mean_lift_N: 0.021802322721830705
    mean_lift_gf: 2.2232181960027844
    mean_drag_N: 0.014429509580941255
    lift_to_drag: 1.5109538269150595
    lift_coefficient: 1.3752183324195888
    aero_power_W: 0.06181540143069496
    damping_power_W: 0.0013561277589151169
    input_power_W: 0.06317263513065446
    rotation_amplitude_deg: 67.3183841816845
    alpha_midstroke_deg: 24.91957899376165
    flip_phase_deg: -16.514080039901664
    flip_duration: 0.169
    floquet_multipliers:
    - [0.10636599538563271, 0.18508278179453058]
    - [0.10636599538563271, -0.18508278179453058]
    - [0.028033708859878704, 0.0]
    - [6.762145658643983e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.750664733396303e-05}
  stable: true
  collocation_multipliers:
  - [0.10636599538563271, 0.18508278179453058]
  - [0.10636599538563271, -0.18508278179453058]
  - [0.028033708859878704, 0.0]
  - [6.762145658643983e-08, 0.0]
  arclength: 7.393297799224333
  newton_iterations: 5
- parameter: 9.062027146957137
  frequency_hz: 9.06202714696
  initial_state: [0.8876751925815031, -1.0879062262194734, 33.37034762141441, 11.573715045304438]
  metrics:
    stroke_amplitude_deg: 60.70418963808101
    mean_lift_N: 0.02192146813181473
    mean_lift_gf: 2.2353676466290455
    mean_drag_N: 0.014494400582708754
    lift_to_drag: 1.5124094305746023
    lift_coefficient: 1.374339909228014
    aero_power_W: 0.06233108937890925
    damping_power_W: 0.0013634913847700102
    input_power_W: 0.06369068607704306
    rotation_amplitude_deg: 67.32911207606585
    alpha_midstroke_deg: 24.90013711705062
    flip_phase_deg: -16.566443691799734
    flip_duration: 0.1685
    floquet_multipliers:
    - [-0.05483772004481721, 0.14480067146803924]
    - [-0.05483772004481721, -0.14480067146803924]
    - [0.0030580500761641406, 0.0]
    - [1.0918374420749416e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.1150018567656e-05}
  stable: true
  collocation_multipliers:
  - [-0.05483772004481721, 0.14480067146803924]
  - [-0.05483772004481721, -0.14480067146803924]
  - [0.0030580500761641406, 0.0]
  - [1.0918374420749416e-06, 0.0]
  arclength: 7.438508987898861
  newton_iterations: 5
- parameter: 9.075500160985422
  frequency_hz: 9.07550016099
  initial_state: [0.8877081493303737, -1.0895909485111064, 33.612797542872585, 10.866992845565496]
  metrics:
    stroke_amplitude_deg: 60.834729270431474
    mean_lift_N: 0.022056209706984735
    mean_lift_gf: 2.249107463505349
    mean_drag_N: 0.014559128160566641
    lift_to_drag: 1.5149402810206671
    lift_coefficient: 1.3727743519051683
    aero_power_W: 0.06288802684530292
    damping_power_W: 0.001371722112388873
    input_power_W: 0.06426367859325183
    rotation_amplitude_deg: 67.33816127150136
    alpha_midstroke_deg: 24.90590688245951
    flip_phase_deg: -16.63986224784023
    flip_duration: 0.16775000000000004
    floquet_multipliers:
    - [-0.11243081133288003, 0.10125620571775651]
    - [-0.11243081133288003, -0.10125620571775651]
    - [-2.063521561760491e-05, 5.631387552991641e-05]
    - [-2.063521561760491e-05, -5.631387552991641e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.114862463603713e-05}
  stable: true
  collocation_multipliers:
  - [-0.11243081133288003, 0.10125620571775651]
  - [-0.11243081133288003, -0.10125620571775651]
  - [-2.063521561760491e-05, 5.631387552991641e-05]
  - [-2.063521561760491e-05, -5.631387552991641e-05]
  arclength: 7.4972835331757475
  newton_iterations: 3
- parameter: 9.095202247236342
  frequency_hz: 9.09520224724
  initial_state: [0.8876755674990662, -1.0923289185011948, 33.98159408543317, 9.831157167373753]
  metrics:
    stroke_amplitude_deg: 61.030982360490896
    mean_lift_N: 0.02225771179591598
    mean_lift_gf: 2.2696549582085606
    mean_drag_N: 0.014659261198108552
    lift_to_drag: 1.5183378954178015
    lift_coefficient: 1.3704640364736027
    aero_power_W: 0.06373971308525805
    damping_power_W: 0.0013847230172808402
    input_power_W: 0.06513304836586742
    rotation_amplitude_deg: 67.36072866274128
    alpha_midstroke_deg: 24.935706071475924
    flip_phase_deg: -16.748415067359268
    flip_duration: 0.16675
    floquet_multipliers:
    - [-0.009683866336979437, 0.17090779820511506]
    - [-0.009683866336979437, -0.17090779820511506]
    - [0.017046328222125914, 0.0]
    - [1.6442517236471982e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013222570637485512}
  stable: true
  collocation_multipliers:
  - [-0.009683866336979437, 0.17090779820511506]
  - [-0.009683866336979437, -0.17090779820511506]
  - [0.017046328222125914, 0.0]
  - [1.6442517236471982e-07, 0.0]
  arclength: 7.5736904420357
  newton_iterations: 4
- parameter: 9.116105452189307
  frequency_hz: 9.11610545219
  initial_state: [0.8873191565234873, -1.0952699446781828, 34.399842677982974, 8.784319124258866]
  metrics:
    stroke_amplitude_deg: 61.239893188354046
    mean_lift_N: 0.02247908080902327
    mean_lift_gf: 2.2922283153802034
    mean_drag_N: 0.014778659579738444
    lift_to_drag: 1.5210500443383994
    lift_coefficient: 1.368370144233645
    aero_power_W: 0.06471935785434206
    damping_power_W: 0.0013998360839206888
    input_power_W: 0.06611558786798127
    rotation_amplitude_deg: 67.38365714427712
    alpha_midstroke_deg: 24.884200604220528
    flip_phase_deg: -16.85612019979454
    flip_duration: 0.16550000000000004
    floquet_multipliers:
    - [-0.02341606565167273, 0.1683501688762456]
    - [-0.02341606565167273, -0.1683501688762456]
    - [0.0038827831940360983, 0.0]
    - [6.920764818466116e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.4541907555541256e-05}
  stable: true
  collocation_multipliers:
  - [-0.02341606565167273, 0.1683501688762456]
  - [-0.02341606565167273, -0.1683501688762456]
  - [0.0038827831940360983, 0.0]
  - [6.920764818466116e-07, 0.0]
  arclength: 7.6730194235536375
  newton_iterations: 4
- parameter: 9.143865348622809
  frequency_hz: 9.14386534862
  initial_state: [0.8869585257601993, -1.0995163930136862, 34.95188184089237, 7.374527078820579]
  metrics:
    stroke_amplitude_deg: 61.52441731519728
    mean_lift_N: 0.02277369451814052
    mean_lift_gf: 2.3222705529554455
    mean_drag_N: 0.014930829850595566
    lift_to_drag: 1.5252798904028846
    lift_coefficient: 1.3651846587879344
    aero_power_W: 0.06601196074758864
    damping_power_W: 0.001420037191355579
    input_power_W: 0.0674212117221244
    rotation_amplitude_deg: 67.41254163836432
    alpha_midstroke_deg: 24.914522985476506
    flip_phase_deg: -17.005328862145245
    flip_duration: 0.16375
    floquet_multipliers:
    - [-0.11350188800681225, 0.1076991485963562]
    - [-0.11350188800681225, -0.1076991485963562]
    - [0.0004915204494938656, 0.0]
    - [6.32476192444311e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015998254175964455}
  stable: true
  collocation_multipliers:
  - [-0.11350188800681225, 0.1076991485963562]
  - [-0.11350188800681225, -0.1076991485963562]
  - [0.0004915204494938656, 0.0]
  - [6.32476192444311e-06, 0.0]
  arclength: 7.802147099526957
  newton_iterations: 4
- parameter: 9.153920889528061
  frequency_hz: 9.15392088953
  initial_state: [0.8871000857665617, -1.101440932010822, 35.1396397595711, 6.813760502291795]
  metrics:
    stroke_amplitude_deg: 61.635120943123695
    mean_lift_N: 0.02287835136240037
    mean_lift_gf: 2.332942581044533
    mean_drag_N: 0.014975678647447472
    lift_to_drag: 1.5277004736142537
    lift_coefficient: 1.3635356024550827
    aero_power_W: 0.06644117043782943
    damping_power_W: 0.001427010415578333
    input_power_W: 0.06786985035030874
    rotation_amplitude_deg: 67.42125946645871
    alpha_midstroke_deg: 24.901307675933893
    flip_phase_deg: -17.068635420584684
    flip_duration: 0.16275000000000003
    floquet_multipliers:
    - [-0.09957600961643862, 0.13178856272207431]
    - [-0.09957600961643862, -0.13178856272207431]
    - [-3.4293035393381536e-05, 3.9168263863361514e-05]
    - [-3.4293035393381536e-05, -3.9168263863361514e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.4598505703967977e-05}
  stable: true
  collocation_multipliers:
  - [-0.09957600961643862, 0.13178856272207431]
  - [-0.09957600961643862, -0.13178856272207431]
  - [-3.4293035393381536e-05, 3.9168263863361514e-05]
  - [-3.4293035393381536e-05, -3.9168263863361514e-05]
  arclength: 7.844113594218286
  newton_iterations: 4
- parameter: 9.167112993781043
  frequency_hz: 9.16711299378
  initial_state: [0.887097124630137, -1.10381097293492, 35.39607787802881, 6.121964155724596]
  metrics:
    stroke_amplitude_deg: 61.777155879855975
    mean_lift_N: 0.0230183944026358
    mean_lift_gf: 2.347222996908812
    mean_drag_N: 0.01504107891136467
    lift_to_drag: 1.5303685685236095
    lift_coefficient: 1.3616535066941235
    aero_power_W: 0.06703713020994424
    damping_power_W: 0.0014365948384442912
    input_power_W: 0.06848191521958497
    rotation_amplitude_deg: 67.43349049300116
    alpha_midstroke_deg: 24.920016302627147
    flip_phase_deg: -17.145038829799795
    flip_duration: 0.16175
    floquet_multipliers:
    - [0.09075210753639776, 0.17046435568921775]
    - [0.09075210753639776, -0.17046435568921775]
    - [0.038585858952666446, 0.0]
    - [5.169344872298984e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011959611775123434}
  stable: true
  collocation_multipliers:
  - [0.09075210753639776, 0.17046435568921775]
  - [0.09075210753639776, -0.17046435568921775]
  - [0.038585858952666446, 0.0]
  - [5.169344872298984e-08, 0.0]
  arclength: 7.898670037317014
  newton_iterations: 5
- parameter: 9.184322219351927
  frequency_hz: 9.18432221935
  initial_state: [0.8869832978888624, -1.1069539295735118, 35.74319039329978, 5.223581025684756]
  metrics:
    stroke_amplitude_deg: 61.96527359313571
    mean_lift_N: 0.023204839902470388
    mean_lift_gf: 2.366235146810622
    mean_drag_N: 0.015131775123621832
    lift_to_drag: 1.5335173641488962
    lift_coefficient: 1.3592526255716402
    aero_power_W: 0.06785005900028276
    damping_power_W: 0.001449768233126243
    input_power_W: 0.06930999555277162
    rotation_amplitude_deg: 67.45294943626932
    alpha_midstroke_deg: 24.888973924690973
    flip_phase_deg: -17.242921639463464
    flip_duration: 0.16025
    floquet_multipliers:
    - [0.00918707582039693, 0.17721111398164793]
    - [0.00918707582039693, -0.17721111398164793]
    - [0.009380661636891748, 0.0]
    - [2.41292155552207e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00014670783458455358}
  stable: true
  collocation_multipliers:
  - [0.00918707582039693, 0.17721111398164793]
  - [0.00918707582039693, -0.17721111398164793]
  - [0.009380661636891748, 0.0]
  - [2.41292155552207e-07, 0.0]
  arclength: 7.969593413345359
  newton_iterations: 6
- parameter: 9.197735857224451
  frequency_hz: 9.19773585722
  initial_state: [0.8864596400213014, -1.1088651487125516, 36.03418273692873, 4.597171734600129]
  metrics:
    stroke_amplitude_deg: 62.10282237150255
    mean_lift_N: 0.023354927375713663
    mean_lift_gf: 2.381539809793728
    mean_drag_N: 0.015216855646570188
    lift_to_drag: 1.5348063961543699
    lift_coefficient: 1.3580212008593042
    aero_power_W: 0.06855167820261572
    damping_power_W: 0.0014607197384408372
    input_power_W: 0.07000389435631708
    rotation_amplitude_deg: 67.46846965000918
    alpha_midstroke_deg: 24.923510951711553
    flip_phase_deg: -17.306347216379788
    flip_duration: 0.1595
    floquet_multipliers:
    - [-0.1020849113407144, 0.16058691956079832]
    - [-0.1020849113407144, -0.16058691956079832]
    - [0.00022962514113108516, 0.0]
    - [8.160616327187252e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012147302400336365}
  stable: true
  collocation_multipliers:
  - [-0.1020849113407144, 0.16058691956079832]
  - [-0.1020849113407144, -0.16058691956079832]
  - [0.00022962514113108516, 0.0]
  - [8.160616327187252e-06, 0.0]
  arclength: 8.040516789373704
  newton_iterations: 3
- parameter: 9.210234410334252
  frequency_hz: 9.21023441033
  initial_state: [0.8866291508832903, -1.1115648971156462, 36.275336974537225, 3.9212131336016034]
  metrics:
    stroke_amplitude_deg: 62.247020918042345
    mean_lift_N: 0.023489102279578337
    mean_lift_gf: 2.3952218422782843
    mean_drag_N: 0.01527286793387582
    lift_to_drag: 1.537962770402708
    lift_coefficient: 1.355815143079829
    aero_power_W: 0.06910668523374233
    damping_power_W: 0.0014699025446478866
    input_power_W: 0.07058523073142915
    rotation_amplitude_deg: 67.47866875002086
    alpha_midstroke_deg: 24.90923035852786
    flip_phase_deg: -17.382999321215134
    flip_duration: 0.15825000000000003
    floquet_multipliers:
    - [-0.016138076749500574, 0.17540011645825215]
    - [-0.016138076749500574, -0.17540011645825215]
    - [0.003106724998962609, 0.0]
    - [7.090408472634778e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012244704663244893}
  stable: true
  collocation_multipliers:
  - [-0.016138076749500574, 0.17540011645825215]
  - [-0.016138076749500574, -0.17540011645825215]
  - [0.003106724998962609, 0.0]
  - [7.090408472634778e-07, 0.0]
  arclength: 8.08661698379213
  newton_iterations: 5
- parameter: 9.221856136817225
  frequency_hz: 9.22185613682
  initial_state: [0.8863263770025279, -1.1136276067605617, 36.52862744470779, 3.335025223886946]
  metrics:
    stroke_amplitude_deg: 62.375858321784904
    mean_lift_N: 0.023620943389559817
    mean_lift_gf: 2.408665894016796
    mean_drag_N: 0.015343157301372328
    lift_to_drag: 1.5395099538898103
    lift_coefficient: 1.354378511663651
    aero_power_W: 0.06971406213603701
    damping_power_W: 0.0014798259812454672
    input_power_W: 0.07119121797312637
    rotation_amplitude_deg: 67.49652302513383
    alpha_midstroke_deg: 24.901240571407268
    flip_phase_deg: -17.44382035060623
    flip_duration: 0.1575
    floquet_multipliers:
    - [0.07379129130279147, 0.18008266868721506]
    - [0.07379129130279147, -0.18008266868721506]
    - [0.013876562727031973, 0.0]
    - [1.2706532413969343e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.7506650849985455e-05}
  stable: true
  collocation_multipliers:
  - [0.07379129130279147, 0.18008266868721506]
  - [0.07379129130279147, -0.18008266868721506]
  - [0.013876562727031973, 0.0]
  - [1.2706532413969343e-07, 0.0]
  arclength: 8.146547236536081
  newton_iterations: 4
- parameter: 9.22991637864522
  frequency_hz: 9.22991637865
  initial_state: [0.8861416649060013, -1.115041918950384, 36.7000280707406, 2.939452076982947]
  metrics:
    stroke_amplitude_deg: 62.464171089760455
    mean_lift_N: 0.023711415840495766
    mean_lift_gf: 2.4178915165215202
    mean_drag_N: 0.015389645136396833
    lift_to_drag: 1.5407383101003265
    lift_coefficient: 1.3533575902630695
    aero_power_W: 0.07012392660048085
    damping_power_W: 0.0014863931362466126
    input_power_W: 0.07160374195904974
    rotation_amplitude_deg: 67.50308895703344
    alpha_midstroke_deg: 24.865817804853464
    flip_phase_deg: -17.485185297488844
    flip_duration: 0.15675
    floquet_multipliers:
    - [0.3193344407311569, 0.0]
    - [0.1523778434653439, 0.0]
    - [0.060856933795530394, 0.0]
    - [2.2543031307210607e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.186360234472454e-05}
  stable: true
  collocation_multipliers:
  - [0.3193344407311569, 0.0]
  - [0.1523778434653439, 0.0]
  - [0.060856933795530394, 0.0]
  - [2.2543031307210607e-08, 0.0]
  arclength: 8.18550190081965
  newton_iterations: 4
- parameter: 9.230412912532683
  frequency_hz: 9.23041291253
  initial_state: [0.8859726604371275, -1.1148329874096745, 36.7139556936994, 2.9468709549651773]
  metrics:
    stroke_amplitude_deg: 62.463784852763816
    mean_lift_N: 0.0237171887805942
    mean_lift_gf: 2.4184801925830124
    mean_drag_N: 0.015396821520001361
    lift_to_drag: 1.5403951230962962
    lift_coefficient: 1.3535581921956437
    aero_power_W: 0.07016489462498311
    damping_power_W: 0.0014868120668776988
    input_power_W: 0.07163792110228448
    rotation_amplitude_deg: 67.50521479693525
    alpha_midstroke_deg: 24.89435851839747
    flip_phase_deg: -17.482869620175624
    flip_duration: 0.15725
    floquet_multipliers:
    - [0.18214204370683235, 0.10214521594794096]
    - [0.18214204370683235, -0.10214521594794096]
    - [0.04833019343752331, 0.0]
    - [3.114579291530289e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00019243424940609867}
  stable: true
  collocation_multipliers:
  - [0.18214204370683235, 0.10214521594794096]
  - [0.18214204370683235, -0.10214521594794096]
  - [0.04833019343752331, 0.0]
  - [3.114579291530289e-08, 0.0]
  arclength: 8.19183203376573
  newton_iterations: 3
- parameter: 9.230939550042189
  frequency_hz: 9.23093955004
  initial_state: [0.8858879052634612, -1.1147955920826154, 36.72704995903534, 2.9346144479103393]
  metrics:
    stroke_amplitude_deg: 62.46708660580908
    mean_lift_N: 0.0237233619634048
    mean_lift_gf: 2.419109682042777
    mean_drag_N: 0.015401849737772595
    lift_to_drag: 1.5402930405965416
    lift_coefficient: 1.3536129159032892
    aero_power_W: 0.07019962743243521
    damping_power_W: 0.0014872709460226484
    input_power_W: 0.07166964979492577
    rotation_amplitude_deg: 67.50726935990758
    alpha_midstroke_deg: 24.90898428575026
    flip_phase_deg: -17.483422704355515
    flip_duration: 0.157
    floquet_multipliers:
    - [0.06668355017767084, 0.17521065330947505]
    - [0.06668355017767084, -0.17521065330947505]
    - [0.016872207576882774, 0.0]
    - [1.1117108334330581e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00024066789193822417}
  stable: true
  collocation_multipliers:
  - [0.06668355017767084, 0.17521065330947505]
  - [0.06668355017767084, -0.17521065330947505]
  - [0.016872207576882774, 0.0]
  - [1.1117108334330581e-07, 0.0]
  arclength: 8.195946620180681
  newton_iterations: 3
- parameter: 9.232419808205792
  frequency_hz: 9.23241980821
  initial_state: [0.8859353142816069, -1.115171666673458, 36.75493394326487, 2.8520944758275455]
  metrics:
    stroke_amplitude_deg: 62.485241548850475
    mean_lift_N: 0.023739321947716545
    mean_lift_gf: 2.420737147518933
    mean_drag_N: 0.015407425075526952
    lift_to_drag: 1.5407715326439537
    lift_coefficient: 1.3533025097187468
    aero_power_W: 0.07026249274410146
    damping_power_W: 0.001488334018092472
    input_power_W: 0.0717373000173086
    rotation_amplitude_deg: 67.50871937341299
    alpha_midstroke_deg: 24.902416527369784
    flip_phase_deg: -17.49290881152474
    flip_duration: 0.157
    floquet_multipliers:
    - [-0.08745188590972502, 0.15056769099846287]
    - [-0.08745188590972502, -0.15056769099846287]
    - [-1.082038854021785e-05, 4.508815283288317e-05]
    - [-1.082038854021785e-05, -4.508815283288317e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018855943675134525}
  stable: true
  collocation_multipliers:
  - [-0.08745188590972502, 0.15056769099846287]
  - [-0.08745188590972502, -0.15056769099846287]
  - [-1.082038854021785e-05, 4.508815283288317e-05]
  - [-1.082038854021785e-05, -4.508815283288317e-05]
  arclength: 8.20129558252012
  newton_iterations: 3
- parameter: 9.23394868833883
  frequency_hz: 9.23394868834
  initial_state: [0.8860795704593987, -1.1157142243984528, 36.78039071205162, 2.7532286675596933]
  metrics:
    stroke_amplitude_deg: 62.506704982789174
    mean_lift_N: 0.023755310050398118
    mean_lift_gf: 2.422367480270849
    mean_drag_N: 0.01541018881217135
    lift_to_drag: 1.5415327054030372
    lift_coefficient: 1.3528359910870138
    aero_power_W: 0.07031509573045058
    damping_power_W: 0.0014893386974145113
    input_power_W: 0.07179924515819769
    rotation_amplitude_deg: 67.508488155951
    alpha_midstroke_deg: 24.879554770373865
    flip_phase_deg: -17.505138861344502
    flip_duration: 0.1565
    floquet_multipliers:
    - [-0.10828570573193143, 0.14572761778566204]
    - [-0.10828570573193143, -0.14572761778566204]
    - [0.0007257598104266361, 0.0]
    - [2.7611609715060458e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.227471063201239e-05}
  stable: true
  collocation_multipliers:
  - [-0.10828570573193143, 0.14572761778566204]
  - [-0.10828570573193143, -0.14572761778566204]
  - [0.0007257598104266361, 0.0]
  - [2.7611609715060458e-06, 0.0]
  arclength: 8.208249233561387
  newton_iterations: 3
- parameter: 9.23588059815474
  frequency_hz: 9.23588059815
  initial_state: [0.8862796375767141, -1.1164292056738045, 36.81207595157643, 2.6268926910535697]
  metrics:
    stroke_amplitude_deg: 62.53437194985552
    mean_lift_N: 0.02377535927879186
    mean_lift_gf: 2.424411932595928
    mean_drag_N: 0.015413573226795268
    lift_to_drag: 1.542494976924643
    lift_coefficient: 1.3522140847940551
    aero_power_W: 0.07038050471664181
    damping_power_W: 0.001490633480993312
    input_power_W: 0.07187636711565579
    rotation_amplitude_deg: 67.5075343659531
    alpha_midstroke_deg: 24.92417944449333
    flip_phase_deg: -17.520854286861194
    flip_duration: 0.15625000000000003
    floquet_multipliers:
    - [-0.07158624392488977, 0.16538654989718848]
    - [-0.07158624392488977, -0.16538654989718848]
    - [-3.802393421950521e-05, 2.064601242029117e-05]
    - [-3.802393421950521e-05, -2.064601242029117e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.274878003015223e-05}
  stable: true
  collocation_multipliers:
  - [-0.07158624392488977, 0.16538654989718848]
  - [-0.07158624392488977, -0.16538654989718848]
  - [-3.802393421950521e-05, 2.064601242029117e-05]
  - [-3.802393421950521e-05, -2.064601242029117e-05]
  arclength: 8.217288979915036
  newton_iterations: 2
- parameter: 9.239499459418104
  frequency_hz: 9.23949945942
  initial_state: [0.8860660719515111, -1.1169160017215567, 36.89620373777362, 2.4610562231079762]
  metrics:
    stroke_amplitude_deg: 62.57204732747348
    mean_lift_N: 0.023817696778304767
    mean_lift_gf: 2.428729156062954
    mean_drag_N: 0.015439347043754357
    lift_to_drag: 1.542662180648351
    lift_coefficient: 1.3519315837374148
    aero_power_W: 0.07058758981673083
    damping_power_W: 0.001493895073671316
    input_power_W: 0.07207817071627723
    rotation_amplitude_deg: 67.51509794093887
    alpha_midstroke_deg: 24.888404704216132
    flip_phase_deg: -17.53656816279408
    flip_duration: 0.15600000000000003
    floquet_multipliers:
    - [0.05658262026568499, 0.19030719390148146]
    - [0.05658262026568499, -0.19030719390148146]
    - [0.006108870044577072, 0.0]
    - [2.6436869975519183e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.5980275192621034e-05}
  stable: true
  collocation_multipliers:
  - [0.05658262026568499, 0.19030719390148146]
  - [0.05658262026568499, -0.19030719390148146]
  - [0.006108870044577072, 0.0]
  - [2.6436869975519183e-07, 0.0]
  arclength: 8.229040650174781
  newton_iterations: 5
- parameter: 9.243536276234158
  frequency_hz: 9.24353627623
  initial_state: [0.8861803945800087, -1.1179866926048436, 36.97581012251108, 2.2354024713806004]
  metrics:
    stroke_amplitude_deg: 62.62292685118833
    mean_lift_N: 0.023862314092663695
    mean_lift_gf: 2.433278855946087
    mean_drag_N: 0.015456261661667168
    lift_to_drag: 1.5438606446372636
    lift_coefficient: 1.3510832373656037
    aero_power_W: 0.0707684591128338
    damping_power_W: 0.001496999041472729
    input_power_W: 0.07227029988289203
    rotation_amplitude_deg: 67.51785575510885
    alpha_midstroke_deg: 24.87318120115497
    flip_phase_deg: -17.56189992999114
    flip_duration: 0.15575
    floquet_multipliers:
    - [-0.09415353237519841, 0.12745656245377612]
    - [-0.09415353237519841, -0.12745656245377612]
    - [6.34053275824842e-05, 0.0]
    - [4.057084601969825e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.699472111429399e-05}
  stable: true
  collocation_multipliers:
  - [-0.09415353237519841, 0.12745656245377612]
  - [-0.09415353237519841, -0.12745656245377612]
  - [6.34053275824842e-05, 0.0]
  - [4.057084601969825e-05, 0.0]
  arclength: 8.244317821512448
  newton_iterations: 4
- parameter: 9.248137461697167
  frequency_hz: 9.2481374617
  initial_state: [0.8858253980403666, -1.1184856853384915, 37.08632199788704, 2.034153432163508]
  metrics:
    stroke_amplitude_deg: 62.66899869244022
    mean_lift_N: 0.023916709068867396
    mean_lift_gf: 2.438825599860033
    mean_drag_N: 0.015491845053217625
    lift_to_drag: 1.5438257345531572
    lift_coefficient: 1.3508276066452962
    aero_power_W: 0.07104585650056805
    damping_power_W: 0.0015013390634839821
    input_power_W: 0.07253569217143574
    rotation_amplitude_deg: 67.52656603523943
    alpha_midstroke_deg: 24.861643318167566
    flip_phase_deg: -17.57987730821161
    flip_duration: 0.1555
    floquet_multipliers:
    - [0.19750373296771268, 0.08512816066480879]
    - [0.19750373296771268, -0.08512816066480879]
    - [0.032590894829600946, 0.0]
    - [4.291298467305323e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015858940987430867}
  stable: true
  collocation_multipliers:
  - [0.19750373296771268, 0.08512816066480879]
  - [0.19750373296771268, -0.08512816066480879]
  - [0.032590894829600946, 0.0]
  - [4.291298467305323e-08, 0.0]
  arclength: 8.264178144251416
  newton_iterations: 5
- parameter: 9.255768657966247
  frequency_hz: 9.25576865797
  initial_state: [0.8861474991110563, -1.120632047032735, 37.22971640988553, 1.6188587650228197]
  metrics:
    stroke_amplitude_deg: 62.765990157830814
    mean_lift_N: 0.0240000514393917
    mean_lift_gf: 2.447324156505198
    mean_drag_N: 0.015519505806540747
    lift_to_drag: 1.5464443094107287
    lift_coefficient: 1.3491212801199466
    aero_power_W: 0.07136690450020938
    damping_power_W: 0.0015068654331776056
    input_power_W: 0.07288369627513604
    rotation_amplitude_deg: 67.53229007629598
    alpha_midstroke_deg: 24.890890146433602
    flip_phase_deg: -17.627002108598564
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.09719519302524579, 0.17280450976397496]
    - [0.09719519302524579, -0.17280450976397496]
    - [0.010806271009026074, 0.0]
    - [1.5034232684377934e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.000136194269176148}
  stable: true
  collocation_multipliers:
  - [0.09719519302524579, 0.17280450976397496]
  - [0.09719519302524579, -0.17280450976397496]
  - [0.010806271009026074, 0.0]
  - [1.5034232684377934e-07, 0.0]
  arclength: 8.277087354031744
  newton_iterations: 9
- parameter: 9.256710942827674
  frequency_hz: 9.25671094283
  initial_state: [0.8860110946057289, -1.1206485504886543, 37.25538244692626, 1.5821454782906461]
  metrics:
    stroke_amplitude_deg: 62.77418768748883
    mean_lift_N: 0.02401179294063757
    mean_lift_gf: 2.4485214564237094
    mean_drag_N: 0.015528909139792057
    lift_to_drag: 1.5462639857366764
    lift_coefficient: 1.3491540862717348
    aero_power_W: 0.07143360477674104
    damping_power_W: 0.0015078614537627497
    input_power_W: 0.07294517825525791
    rotation_amplitude_deg: 67.53248779701862
    alpha_midstroke_deg: 24.915363547882784
    flip_phase_deg: -17.629518676840167
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.12417045130298582, 0.17290040612737348]
    - [0.12417045130298582, -0.17290040612737348]
    - [0.00943075043749667, 0.0]
    - [1.4892737074163917e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.088787008139127e-05}
  stable: true
  collocation_multipliers:
  - [0.12417045130298582, 0.17290040612737348]
  - [0.12417045130298582, -0.17290040612737348]
  - [0.00943075043749667, 0.0]
  - [1.4892737074163917e-07, 0.0]
  arclength: 8.284832879899941
  newton_iterations: 3
- parameter: 9.258057502619744
  frequency_hz: 9.25805750262
  initial_state: [0.885868185883281, -1.120789426115934, 37.29188444124901, 1.5188395775091779]
  metrics:
    stroke_amplitude_deg: 62.78836126790153
    mean_lift_N: 0.02402877206529816
    mean_lift_gf: 2.450252845293567
    mean_drag_N: 0.015541340642741826
    lift_to_drag: 1.5461196442225957
    lift_coefficient: 1.349106094756787
    aero_power_W: 0.07152645917801007
    damping_power_W: 0.0015093562661581436
    input_power_W: 0.07303199329675611
    rotation_amplitude_deg: 67.53598197933715
    alpha_midstroke_deg: 24.86356277080316
    flip_phase_deg: -17.634600870663135
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.06658602662785124, 0.18408955170349703]
    - [0.06658602662785124, -0.18408955170349703]
    - [0.006563950242759708, 0.0]
    - [2.4594713774566586e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.2335247054933815e-05}
  stable: true
  collocation_multipliers:
  - [0.06658602662785124, 0.18408955170349703]
  - [0.06658602662785124, -0.18408955170349703]
  - [0.006563950242759708, 0.0]
  - [2.4594713774566586e-07, 0.0]
  arclength: 8.294902063528598
  newton_iterations: 3
- parameter: 9.262013855972953
  frequency_hz: 9.26201385597
  initial_state: [0.8860286539184359, -1.1219299943843264, 37.36775041410679, 1.307792203280758]
  metrics:
    stroke_amplitude_deg: 62.839133224435145
    mean_lift_N: 0.02407248716629847
    mean_lift_gf: 2.4547105450177655
    mean_drag_N: 0.015556113681706655
    lift_to_drag: 1.547461509914698
    lift_coefficient: 1.3482247964727183
    aero_power_W: 0.07169574801293586
    damping_power_W: 0.0015122212501317163
    input_power_W: 0.07321553834734629
    rotation_amplitude_deg: 67.53685023803541
    alpha_midstroke_deg: 24.917540399205077
    flip_phase_deg: -17.65791707524745
    flip_duration: 0.15400000000000003
    floquet_multipliers:
    - [-0.05885041344413151, 0.15041389506173355]
    - [-0.05885041344413151, -0.15041389506173355]
    - [2.2456305918033774e-05, 4.3408940090302386e-05]
    - [2.2456305918033774e-05, -4.3408940090302386e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010338084578163852}
  stable: true
  collocation_multipliers:
  - [-0.05885041344413151, 0.15041389506173355]
  - [-0.05885041344413151, -0.15041389506173355]
  - [2.2456305918033774e-05, 4.3408940090302386e-05]
  - [2.2456305918033774e-05, -4.3408940090302386e-05]
  arclength: 8.307992002245852
  newton_iterations: 4
- parameter: 9.266188456782547
  frequency_hz: 9.26618845678
  initial_state: [0.8854697938137562, -1.1218141682417793, 37.46735083690384, 1.1779103242687756]
  metrics:
    stroke_amplitude_deg: 62.86936859085431
    mean_lift_N: 0.024120700868970134
    mean_lift_gf: 2.4596269744479646
    mean_drag_N: 0.015592378498285068
    lift_to_drag: 1.546954550367223
    lift_coefficient: 1.3484102317144464
    aero_power_W: 0.07195780285339418
    damping_power_W: 0.0015158011343909266
    input_power_W: 0.07345976615292832
    rotation_amplitude_deg: 67.54497766204223
    alpha_midstroke_deg: 24.856780715029107
    flip_phase_deg: -17.667079366397697
    flip_duration: 0.15400000000000003
    floquet_multipliers:
    - [0.18429841888877885, 0.12534625937082547]
    - [0.18429841888877885, -0.12534625937082547]
    - [0.012673425113511704, 0.0]
    - [9.942714267236192e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001883729772291468}
  stable: true
  collocation_multipliers:
  - [0.18429841888877885, 0.12534625937082547]
  - [0.18429841888877885, -0.12534625937082547]
  - [0.012673425113511704, 0.0]
  - [9.942714267236192e-08, 0.0]
  arclength: 8.325008922578283
  newton_iterations: 7
- parameter: 9.271487705926411
  frequency_hz: 9.27148770593
  initial_state: [0.8856897553014272, -1.1233318681091704, 37.56782105370382, 0.9040263680521495]
  metrics:
    stroke_amplitude_deg: 62.93680941658102
    mean_lift_N: 0.024179249773027937
    mean_lift_gf: 2.465597301119948
    mean_drag_N: 0.015611655402467058
    lift_to_drag: 1.5487947401918036
    lift_coefficient: 1.347246593185329
    aero_power_W: 0.0721826202994384
    damping_power_W: 0.0015195729719426727
    input_power_W: 0.07370356667172417
    rotation_amplitude_deg: 67.54903979945212
    alpha_midstroke_deg: 24.89926813375222
    flip_phase_deg: -17.696740360741607
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [-0.0924261591056108, 0.11594017201436065]
    - [-0.0924261591056108, -0.11594017201436065]
    - [0.00010163032733788976, 0.0]
    - [2.7791212196477063e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.863410965205018e-05}
  stable: true
  collocation_multipliers:
  - [-0.0924261591056108, 0.11594017201436065]
  - [-0.0924261591056108, -0.11594017201436065]
  - [0.00010163032733788976, 0.0]
  - [2.7791212196477063e-05, 0.0]
  arclength: 8.33521907477774
  newton_iterations: 6
- parameter: 9.274155990467403
  frequency_hz: 9.27415599047
  initial_state: [0.8857932536462925, -1.1241054863555453, 37.61933679402394, 0.7701072745923971]
  metrics:
    stroke_amplitude_deg: 62.970799348229534
    mean_lift_N: 0.02420911236302422
    mean_lift_gf: 2.46864243783802
    mean_drag_N: 0.015622368946710458
    lift_to_drag: 1.5496441317961474
    lift_coefficient: 1.346679447004028
    aero_power_W: 0.07229850167016913
    damping_power_W: 0.0015215264710234672
    input_power_W: 0.07382807540642092
    rotation_amplitude_deg: 67.54965314014682
    alpha_midstroke_deg: 24.88279983165298
    flip_phase_deg: -17.71079849170713
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.08912343365268441, 0.18050005009116485]
    - [0.08912343365268441, -0.18050005009116485]
    - [0.003806530564737524, 0.0]
    - [4.0089481084825814e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010900006784710167}
  stable: true
  collocation_multipliers:
  - [0.08912343365268441, 0.18050005009116485]
  - [0.08912343365268441, -0.18050005009116485]
  - [0.003806530564737524, 0.0]
  - [4.0089481084825814e-07, 0.0]
  arclength: 8.345429226977197
  newton_iterations: 4
- parameter: 9.275963800259348
  frequency_hz: 9.27596380026
  initial_state: [0.8856291343951016, -1.1244160332326552, 37.670426447835226, 0.6751477402577348]
  metrics:
    stroke_amplitude_deg: 62.99250977608285
    mean_lift_N: 0.024232763655458334
    mean_lift_gf: 2.4710541984733148
    mean_drag_N: 0.01563920708181615
    lift_to_drag: 1.54948799697358
    lift_coefficient: 1.3465410679326
    aero_power_W: 0.07242681954888167
    damping_power_W: 0.0015236977803973401
    input_power_W: 0.0739485539315991
    rotation_amplitude_deg: 67.5558668702489
    alpha_midstroke_deg: 24.91344990864806
    flip_phase_deg: -17.718222137068214
    flip_duration: 0.15325
    floquet_multipliers:
    - [0.060349496997684604, 0.20339994917119258]
    - [0.060349496997684604, -0.20339994917119258]
    - [0.0013308358776650262, 0.0]
    - [1.0119311462130602e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.6550859692514844e-05}
  stable: true
  collocation_multipliers:
  - [0.060349496997684604, 0.20339994917119258]
  - [0.060349496997684604, -0.20339994917119258]
  - [0.0013308358776650262, 0.0]
  - [1.0119311462130602e-06, 0.0]
  arclength: 8.358702424836492
  newton_iterations: 3
- parameter: 9.28096588074945
  frequency_hz: 9.28096588075
  initial_state: [0.8857510330751935, -1.125803086014611, 37.77151833984696, 0.43646121000547994]
  metrics:
    stroke_amplitude_deg: 63.05517085470189
    mean_lift_N: 0.024289737554005188
    mean_lift_gf: 2.4768639192797934
    mean_drag_N: 0.0156614735886166
    lift_to_drag: 1.5509228692030592
    lift_coefficient: 1.3455741267453523
    aero_power_W: 0.07265650737103593
    damping_power_W: 0.00152741173414312
    input_power_W: 0.0741916825216708
    rotation_amplitude_deg: 67.55773169250641
    alpha_midstroke_deg: 24.89336205357875
    flip_phase_deg: -17.74142726864859
    flip_duration: 0.15275
    floquet_multipliers:
    - [-0.05950488215670023, 0.12769063777026252]
    - [-0.05950488215670023, -0.12769063777026252]
    - [3.891726175631277e-06, 5.448125576312903e-05]
    - [3.891726175631277e-06, -5.448125576312903e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010463998426613115}
  stable: true
  collocation_multipliers:
  - [-0.05950488215670023, 0.12769063777026252]
  - [-0.05950488215670023, -0.12769063777026252]
  - [3.891726175631277e-06, 5.448125576312903e-05]
  - [3.891726175631277e-06, -5.448125576312903e-05]
  arclength: 8.375957582053577
  newton_iterations: 4
- parameter: 9.286481151796275
  frequency_hz: 9.2864811518
  initial_state: [0.8851896352566746, -1.1261739845467333, 37.90690416795158, 0.21638544026529832]
  metrics:
    stroke_amplitude_deg: 63.1062785112386
    mean_lift_N: 0.02435597943523512
    mean_lift_gf: 2.4836187113066255
    mean_drag_N: 0.015706718486671403
    lift_to_drag: 1.5506726918104128
    lift_coefficient: 1.3454596161877699
    aero_power_W: 0.07300305510843311
    damping_power_W: 0.0015325809346722207
    input_power_W: 0.0745202305283723
    rotation_amplitude_deg: 67.56905578479801
    alpha_midstroke_deg: 24.911436630400853
    flip_phase_deg: -17.75806998501972
    flip_duration: 0.1525
    floquet_multipliers:
    - [-0.04865489636068984, 0.14396833775602774]
    - [-0.04865489636068984, -0.14396833775602774]
    - [4.641370651202532e-05, 2.071809943875157e-05]
    - [4.641370651202532e-05, -2.071809943875157e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0002067292951699222}
  stable: true
  collocation_multipliers:
  - [-0.04865489636068984, 0.14396833775602774]
  - [-0.04865489636068984, -0.14396833775602774]
  - [4.641370651202532e-05, 2.071809943875157e-05]
  - [4.641370651202532e-05, -2.071809943875157e-05]
  arclength: 8.398389286435785
  newton_iterations: 4
- parameter: 9.294570654268231
  frequency_hz: 9.29457065427
  initial_state: [0.8855263302697642, -1.1286269417097652, 38.06094846193094, -0.10778508537041731]
  metrics:
    stroke_amplitude_deg: 63.206172713480896
    mean_lift_N: 0.024447376312801375
    mean_lift_gf: 2.4929385990936126
    mean_drag_N: 0.015738656145432826
    lift_to_drag: 1.5533331490881905
    lift_coefficient: 1.3439006852433981
    aero_power_W: 0.07334254847278945
    damping_power_W: 0.0015376911113104707
    input_power_W: 0.07488853375157029
    rotation_amplitude_deg: 67.57383919765877
    alpha_midstroke_deg: 24.847033567583537
    flip_phase_deg: -17.784656590880513
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.1152731765960044, 0.20449657000742316]
    - [0.1152731765960044, -0.20449657000742316]
    - [0.0004638638963697909, 0.0]
    - [2.3083584163912375e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011075350330499496}
  stable: true
  collocation_multipliers:
  - [0.1152731765960044, 0.20449657000742316]
  - [0.1152731765960044, -0.20449657000742316]
  - [0.0004638638963697909, 0.0]
  - [2.3083584163912375e-06, 0.0]
  arclength: 8.427550502132657
  newton_iterations: 3
- parameter: 9.332480234674165
  frequency_hz: 9.33248023467
  initial_state: [0.8837136267829973, -1.1319473977833, 38.66925316369038, 6.6256750857946605]
  metrics:
    stroke_amplitude_deg: 63.36007643429942
    mean_lift_N: 0.024881399672869897
    mean_lift_gf: 2.5371966648009154
    mean_drag_N: 0.016009874395053823
    lift_to_drag: 1.5541283497237737
    lift_coefficient: 1.3500872503153416
    aero_power_W: 0.07483899757086657
    damping_power_W: 0.0015331416645108572
    input_power_W: 0.07638322955482192
    rotation_amplitude_deg: 67.56777979901806
    alpha_midstroke_deg: 24.833746206462028
    flip_phase_deg: -17.316325252125203
    flip_duration: 0.15625000000000003
    floquet_multipliers:
    - [-0.08079450172720389, 0.18708984336538628]
    - [-0.08079450172720389, -0.18708984336538628]
    - [0.09739000275136626, 0.0]
    - [1.2706459647353733e-08, 0.0]
    stable: true
    periodicity_residual: 0.007523755754505407
  verification: {status: verified, energy_balance_error: 0.00014519312038957242}
  stable: true
  collocation_multipliers:
  - [0.0937422439296677, 0.0]
  - [-0.09170850407851339, 0.003497807535424139]
  - [-0.09170850407851339, -0.003497807535424139]
  - [6.494810816438441e-08, 0.0]
  arclength: 8.465460082538591
  newton_iterations: 6
- parameter: 9.352701251990679
  frequency_hz: 9.35270125199
  initial_state: [0.8822296248130752, -1.128072755127304, 38.98597551686076, 8.503705392921725]
  metrics:
    stroke_amplitude_deg: 63.43289305286592
    mean_lift_N: 0.02509173468287345
    mean_lift_gf: 2.5586448667866653
    mean_drag_N: 0.016139451418798204
    lift_to_drag: 1.5546832436725946
    lift_coefficient: 1.352508786624155
    aero_power_W: 0.07566042095106562
    damping_power_W: 0.0015332032445099608
    input_power_W: 0.07720551142223583
    rotation_amplitude_deg: 67.56886018776738
    alpha_midstroke_deg: 24.870948136139802
    flip_phase_deg: -17.20148028929188
    flip_duration: 0.1585
    floquet_multipliers:
    - [-0.062404386315328644, 0.06868635836571128]
    - [-0.062404386315328644, -0.06868635836571128]
    - [0.021184518117563833, 0.0]
    - [2.7427113774024033e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00015396862790327298}
  stable: true
  collocation_multipliers:
  - [-0.062404386315328644, 0.06868635836571128]
  - [-0.062404386315328644, -0.06868635836571128]
  - [0.021184518117563833, 0.0]
  - [2.7427113774024033e-07, 0.0]
  arclength: 8.503369662944525
  newton_iterations: 8
- parameter: 9.356062477569349
  frequency_hz: 9.35606247757
  initial_state: [0.8816196575627392, -1.1287677516898322, 39.08595415735022, 8.343971333711602]
  metrics:
    stroke_amplitude_deg: 63.465104455374124
    mean_lift_N: 0.02513576539543435
    mean_lift_gf: 2.563134749933397
    mean_drag_N: 0.016175265226945658
    lift_to_drag: 1.553963106185226
    lift_coefficient: 1.3525348386619829
    aero_power_W: 0.07592755639209325
    damping_power_W: 0.0015377347936626408
    input_power_W: 0.07744826467675771
    rotation_amplitude_deg: 67.57860355392808
    alpha_midstroke_deg: 24.90071785438144
    flip_phase_deg: -17.21680257358568
    flip_duration: 0.1585
    floquet_multipliers:
    - [-0.039688954447387834, 0.08104980997025078]
    - [-0.039688954447387834, -0.08104980997025078]
    - [0.008273275524462654, 0.0]
    - [7.259665930460279e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00021984364748841448}
  stable: true
  collocation_multipliers:
  - [-0.039688954447387834, 0.08104980997025078]
  - [-0.039688954447387834, -0.08104980997025078]
  - [0.008273275524462654, 0.0]
  - [7.259665930460279e-07, 0.0]
  arclength: 8.526115411188085
  newton_iterations: 5
- parameter: 9.367930390883407
  frequency_hz: 9.36793039088
  initial_state: [0.881150990244208, -1.1259938488365426, 39.24900683857303, 8.943971105535072]
  metrics:
    stroke_amplitude_deg: 63.515616291891334
    mean_lift_N: 0.02525141621506028
    mean_lift_gf: 2.574927851515072
    mean_drag_N: 0.016232009076700533
    lift_to_drag: 1.5556556243740787
    lift_coefficient: 1.3531625465343151
    aero_power_W: 0.0763361137497649
    damping_power_W: 0.0015371620974255046
    input_power_W: 0.077882622794563
    rotation_amplitude_deg: 67.57731350590993
    alpha_midstroke_deg: 24.857118592612537
    flip_phase_deg: -17.181805736526428
    flip_duration: 0.1595
    floquet_multipliers:
    - [0.08351315862077174, 0.21891963893294006]
    - [0.08351315862077174, -0.21891963893294006]
    - [0.011177229056090211, 0.0]
    - [8.056406479655093e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012001325889149605}
  stable: true
  collocation_multipliers:
  - [0.08351315862077174, 0.21891963893294006]
  - [0.08351315862077174, -0.21891963893294006]
  - [0.011177229056090211, 0.0]
  - [8.056406479655093e-08, 0.0]
  arclength: 8.555684883904712
  newton_iterations: 4
- parameter: 9.378417734052801
  frequency_hz: 9.37841773405
  initial_state: [0.8804235337011815, -1.124783401096376, 39.43427965666089, 9.071866854361376]
  metrics:
    stroke_amplitude_deg: 63.578568613461954
    mean_lift_N: 0.025361619913103896
    mean_lift_gf: 2.5861655012775917
    mean_drag_N: 0.016293778096085225
    lift_to_drag: 1.5565217448982769
    lift_coefficient: 1.3533462444657625
    aero_power_W: 0.07680923145340551
    damping_power_W: 0.0015405289431823135
    input_power_W: 0.07836030584558693
    rotation_amplitude_deg: 67.5826617175426
    alpha_midstroke_deg: 24.8297975104513
    flip_phase_deg: -17.182355455009848
    flip_duration: 0.16025
    floquet_multipliers:
    - [0.004455816400439436, 0.17408397773208756]
    - [0.004455816400439436, -0.17408397773208756]
    - [0.003779345686887712, 0.0]
    - [4.1302515599345735e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013457641449075912}
  stable: true
  collocation_multipliers:
  - [0.004455816400439436, 0.17408397773208756]
  - [0.004455816400439436, -0.17408397773208756]
  - [0.003779345686887712, 0.0]
  - [4.1302515599345735e-07, 0.0]
  arclength: 8.594125198436329
  newton_iterations: 5
- parameter: 9.390382744521059
  frequency_hz: 9.39038274452
  initial_state: [0.8795824520417521, -1.1235639285222268, 39.65125867138313, 9.105599086053259]
  metrics:
    stroke_amplitude_deg: 63.65529137397996
    mean_lift_N: 0.025488472098373433
    mean_lift_gf: 2.5991008242746942
    mean_drag_N: 0.016364738802080187
    lift_to_drag: 1.5575239181412104
    lift_coefficient: 1.3533831485932422
    aero_power_W: 0.07736608857328142
    damping_power_W: 0.001545169756187082
    input_power_W: 0.07891976512391105
    rotation_amplitude_deg: 67.59110220419906
    alpha_midstroke_deg: 24.815777546366423
    flip_phase_deg: -17.192587974400837
    flip_duration: 0.16075
    floquet_multipliers:
    - [0.148446479516476, 0.19731587132182296]
    - [0.148446479516476, -0.19731587132182296]
    - [0.0009946535565755249, 0.0]
    - [7.739089981695152e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010779041763733861}
  stable: true
  collocation_multipliers:
  - [0.148446479516476, 0.19731587132182296]
  - [0.148446479516476, -0.19731587132182296]
  - [0.0009946535565755249, 0.0]
  - [7.739089981695152e-07, 0.0]
  arclength: 8.64409760732743
  newton_iterations: 4
- parameter: 9.403858150607064
  frequency_hz: 9.40385815061
  initial_state: [0.8782987582475221, -1.1229461655393558, 39.92850723308755, 9.053473572544222]
  metrics:
    stroke_amplitude_deg: 63.75017455778449
    mean_lift_N: 0.025638707727445607
    mean_lift_gf: 2.614420594947878
    mean_drag_N: 0.016457667117137156
    lift_to_drag: 1.5578579603635532
    lift_coefficient: 1.3534237932314979
    aero_power_W: 0.07808757767137448
    damping_power_W: 0.0015529446788734955
    input_power_W: 0.07962459688316907
    rotation_amplitude_deg: 67.6048905481277
    alpha_midstroke_deg: 24.883305697661253
    flip_phase_deg: -17.213851181195547
    flip_duration: 0.16075
    floquet_multipliers:
    - [-0.05322968814166383, 0.0628603471339865]
    - [-0.05322968814166383, -0.0628603471339865]
    - [0.00017715145025911993, 0.0]
    - [3.800745744562468e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00020000687855621006}
  stable: true
  collocation_multipliers:
  - [-0.05322968814166383, 0.0628603471339865]
  - [-0.05322968814166383, -0.0628603471339865]
  - [0.00017715145025911993, 0.0]
  - [3.800745744562468e-05, 0.0]
  arclength: 8.709061738885861
  newton_iterations: 5
- parameter: 9.425139084384933
  frequency_hz: 9.42513908438
  initial_state: [0.8769033353879028, -1.121158651880002, 40.31749915420864, 8.799590953320742]
  metrics:
    stroke_amplitude_deg: 63.89991027871045
    mean_lift_N: 0.02586478218496919
    mean_lift_gf: 2.6374737739155765
    mean_drag_N: 0.016576465837367115
    lift_to_drag: 1.5603315229392323
    lift_coefficient: 1.3528366629023036
    aero_power_W: 0.07908359860180733
    damping_power_W: 0.001562316120866138
    input_power_W: 0.08063660533156194
    rotation_amplitude_deg: 67.61903875782016
    alpha_midstroke_deg: 24.83153563552893
    flip_phase_deg: -17.26156835814355
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [-0.07622255025403074, 0.021289041994003794]
    - [-0.07622255025403074, -0.021289041994003794]
    - [0.005245987430804984, 0.0]
    - [1.3232387217610272e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011544869818423236}
  stable: true
  collocation_multipliers:
  - [-0.07622255025403074, 0.021289041994003794]
  - [-0.07622255025403074, -0.021289041994003794]
  - [0.005245987430804984, 0.0]
  - [1.3232387217610272e-06, 0.0]
  arclength: 8.793515109911823
  newton_iterations: 4
- parameter: 9.457916815679638
  frequency_hz: 9.45791681568
  initial_state: [0.8748649389248363, -1.119129760217513, 40.92236703270144, 8.072431456420047]
  metrics:
    stroke_amplitude_deg: 64.14794109509671
    mean_lift_N: 0.02621452850094232
    mean_lift_gf: 2.673137972798287
    mean_drag_N: 0.016752535402291262
    lift_to_drag: 1.5648096166599912
    lift_coefficient: 1.3511333025374568
    aero_power_W: 0.08063377726379858
    damping_power_W: 0.0015783858275319393
    input_power_W: 0.08222262759381088
    rotation_amplitude_deg: 67.63935789969166
    alpha_midstroke_deg: 24.830968247833216
    flip_phase_deg: -17.36821155252863
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [0.07783868769546864, 0.1628585049509503]
    - [0.07783868769546864, -0.1628585049509503]
    - [0.012886362924430043, 0.0]
    - [1.04165117323458e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012727034864483465}
  stable: true
  collocation_multipliers:
  - [0.07783868769546864, 0.1628585049509503]
  - [0.07783868769546864, -0.1628585049509503]
  - [0.012886362924430043, 0.0]
  - [1.04165117323458e-07, 0.0]
  arclength: 8.903304492245573
  newton_iterations: 6
- parameter: 9.478400801541715
  frequency_hz: 9.47840080154
  initial_state: [0.8729324465488865, -1.1188826933322364, 41.3501723674609, 7.698668669731582]
  metrics:
    stroke_amplitude_deg: 64.30865379851416
    mean_lift_N: 0.026444980207210714
    mean_lift_gf: 2.696637506917318
    mean_drag_N: 0.016885781669586028
    lift_to_drag: 1.5661093294154287
    lift_coefficient: 1.350351534241317
    aero_power_W: 0.0817563148741208
    damping_power_W: 0.0015920007519394683
    input_power_W: 0.08333079689446125
    rotation_amplitude_deg: 67.66306130459384
    alpha_midstroke_deg: 24.80866514439119
    flip_phase_deg: -17.435457563941437
    flip_duration: 0.16125
    floquet_multipliers:
    - [0.07487650964239079, 0.15993919359505673]
    - [0.07487650964239079, -0.15993919359505673]
    - [0.017719549724818706, 0.0]
    - [7.309091899284972e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00021023117805056153}
  stable: true
  collocation_multipliers:
  - [0.07487650964239079, 0.15993919359505673]
  - [0.07487650964239079, -0.15993919359505673]
  - [0.017719549724818706, 0.0]
  - [7.309091899284972e-08, 0.0]
  arclength: 9.013093874579322
  newton_iterations: 6
- parameter: 9.503421772971535
  frequency_hz: 9.50342177297
  initial_state: [0.8714505260959408, -1.118031191600917, 41.81774420980273, 6.8921121413081]
  metrics:
    stroke_amplitude_deg: 64.51445104159278
    mean_lift_N: 0.026714974683916405
    mean_lift_gf: 2.724169281448446
    mean_drag_N: 0.017012507555506998
    lift_to_drag: 1.570313758671554
    lift_coefficient: 1.3483210580800482
    aero_power_W: 0.08296094612555888
    damping_power_W: 0.001605850319493555
    input_power_W: 0.08457438857108768
    rotation_amplitude_deg: 67.67999487575874
    alpha_midstroke_deg: 24.842484739632425
    flip_phase_deg: -17.54461343560022
    flip_duration: 0.16075
    floquet_multipliers:
    - [0.09764728062641362, 0.15341617814705769]
    - [0.09764728062641362, -0.15341617814705769]
    - [0.01737905113598785, 0.0]
    - [6.475777033323855e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.976861865060553e-05}
  stable: true
  collocation_multipliers:
  - [0.09764728062641362, 0.15341617814705769]
  - [0.09764728062641362, -0.15341617814705769]
  - [0.01737905113598785, 0.0]
  - [6.475777033323855e-08, 0.0]
  arclength: 9.122883256913072
  newton_iterations: 7
- parameter: 9.514181446210406
  frequency_hz: 9.51418144621
  initial_state: [0.8702148368063166, -1.1181280831399651, 42.059056654004245, 6.71059487584875]
  metrics:
    stroke_amplitude_deg: 64.60208336548676
    mean_lift_N: 0.02684043012703393
    mean_lift_gf: 2.7369621763837735
    mean_drag_N: 0.017089143671345765
    lift_to_drag: 1.5706129366820551
    lift_coefficient: 1.3479262636112566
    aero_power_W: 0.08360350024335102
    damping_power_W: 0.0016141951061259927
    input_power_W: 0.0851999629911353
    rotation_amplitude_deg: 67.6950094870604
    alpha_midstroke_deg: 24.82744412920969
    flip_phase_deg: -17.582351883768883
    flip_duration: 0.16050000000000003
    floquet_multipliers:
    - [-0.005415785288936707, 0.1452366422026789]
    - [-0.005415785288936707, -0.1452366422026789]
    - [0.003614437525324109, 0.0]
    - [5.132806954118407e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0002081263620214469}
  stable: true
  collocation_multipliers:
  - [-0.005415785288936707, 0.1452366422026789]
  - [-0.005415785288936707, -0.1452366422026789]
  - [0.003614437525324109, 0.0]
  - [5.132806954118407e-07, 0.0]
  arclength: 9.188756886313321
  newton_iterations: 4
- parameter: 9.530606566085222
  frequency_hz: 9.53060656609
  initial_state: [0.868951658730892, -1.1179733216694454, 42.384704498860295, 6.237882707084667]
  metrics:
    stroke_amplitude_deg: 64.73897366362846
    mean_lift_N: 0.027022393147701225
    mean_lift_gf: 2.7555172406174613
    mean_drag_N: 0.017180729325103557
    lift_to_drag: 1.5728315507664483
    lift_coefficient: 1.3466777222293176
    aero_power_W: 0.08445561860966623
    damping_power_W: 0.0016246255023950867
    input_power_W: 0.08606526367237818
    rotation_amplitude_deg: 67.70982949789939
    alpha_midstroke_deg: 24.870995174976187
    flip_phase_deg: -17.653766544852783
    flip_duration: 0.16025
    floquet_multipliers:
    - [0.18296052975636518, 0.09522074136582499]
    - [0.18296052975636518, -0.09522074136582499]
    - [0.06396207568552288, 0.0]
    - [1.3353051625943857e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00017405906917520998}
  stable: true
  collocation_multipliers:
  - [0.18296052975636518, 0.09522074136582499]
  - [0.18296052975636518, -0.09522074136582499]
  - [0.06396207568552288, 0.0]
  - [1.3353051625943857e-08, 0.0]
  arclength: 9.274392604533645
  newton_iterations: 3
- parameter: 9.54628537361194
  frequency_hz: 9.54628537361
  initial_state: [0.8681099981575109, -1.1177189873068656, 42.68096798386649, 5.58157829696941]
  metrics:
    stroke_amplitude_deg: 64.87906555945047
    mean_lift_N: 0.027193918647641206
    mean_lift_gf: 2.7730079739402553
    mean_drag_N: 0.017255502179610506
    lift_to_drag: 1.575956374064509
    lift_coefficient: 1.3449507052898857
    aero_power_W: 0.08522125333052716
    damping_power_W: 0.001634102190811896
    input_power_W: 0.08686458551810833
    rotation_amplitude_deg: 67.72056138922648
    alpha_midstroke_deg: 24.845945954816525
    flip_phase_deg: -17.736890315506198
    flip_duration: 0.1595
    floquet_multipliers:
    - [0.11454667243975367, 0.13478917236854074]
    - [0.11454667243975367, -0.13478917236854074]
    - [0.1098634328472386, 0.0]
    - [1.0941770246728724e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010625730514019552}
  stable: true
  collocation_multipliers:
  - [0.11454667243975367, 0.13478917236854074]
  - [0.11454667243975367, -0.13478917236854074]
  - [0.1098634328472386, 0.0]
  - [1.0941770246728724e-08, 0.0]
  arclength: 9.330055821376856
  newton_iterations: 7
- parameter: 9.553539150568925
  frequency_hz: 9.55353915057
  initial_state: [0.8675187253786106, -1.117737976427499, 42.82785891202156, 5.370923660391566]
  metrics:
    stroke_amplitude_deg: 64.94108010399324
    mean_lift_N: 0.027275523410631025
    mean_lift_gf: 2.781329343927949
    mean_drag_N: 0.01729627981950678
    lift_to_drag: 1.5769589585310497
    lift_coefficient: 1.3443677139452177
    aero_power_W: 0.0856085917311806
    damping_power_W: 0.0016390131562233705
    input_power_W: 0.08725691180897066
    rotation_amplitude_deg: 67.72476277036529
    alpha_midstroke_deg: 24.819880740469596
    flip_phase_deg: -17.769561805307344
    flip_duration: 0.159
    floquet_multipliers:
    - [-0.07888375711659892, 0.1259584070143503]
    - [-0.07888375711659892, -0.1259584070143503]
    - [0.0014148741074932654, 0.0]
    - [1.2383070577800379e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010666113862779962}
  stable: true
  collocation_multipliers:
  - [-0.07888375711659892, 0.1259584070143503]
  - [-0.07888375711659892, -0.1259584070143503]
  - [0.0014148741074932654, 0.0]
  - [1.2383070577800379e-06, 0.0]
  arclength: 9.363453751482783
  newton_iterations: 5
- parameter: 9.563084096465788
  frequency_hz: 9.56308409647
  initial_state: [0.8667413193978852, -1.1177730242396764, 43.02239087715919, 5.07262380312224]
  metrics:
    stroke_amplitude_deg: 65.02408149583086
    mean_lift_N: 0.027383240617177305
    mean_lift_gf: 2.792313442121143
    mean_drag_N: 0.017350275323985725
    lift_to_drag: 1.5782597166813601
    lift_coefficient: 1.3435474575104374
    aero_power_W: 0.08612105164510311
    damping_power_W: 0.0016455599976219664
    input_power_W: 0.08777727635529282
    rotation_amplitude_deg: 67.73368135087661
    alpha_midstroke_deg: 24.8141584387701
    flip_phase_deg: -17.814404523307164
    flip_duration: 0.15875
    floquet_multipliers:
    - [0.012357302368837864, 0.14956133033677274]
    - [0.012357302368837864, -0.14956133033677274]
    - [0.003541446836634022, 0.0]
    - [4.492544754429883e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012149741949814974}
  stable: true
  collocation_multipliers:
  - [0.012357302368837864, 0.14956133033677274]
  - [0.012357302368837864, -0.14956133033677274]
  - [0.003541446836634022, 0.0]
  - [4.492544754429883e-07, 0.0]
  arclength: 9.406871060620489
  newton_iterations: 4
- parameter: 9.57307080070674
  frequency_hz: 9.57307080071
  initial_state: [0.8657987377025921, -1.1178681517144289, 43.23136014784699, 4.818995059788673]
  metrics:
    stroke_amplitude_deg: 65.10885185754846
    mean_lift_N: 0.027497116144911946
    mean_lift_gf: 2.803925514310386
    mean_drag_N: 0.017410252469417915
    lift_to_drag: 1.5793634350341657
    lift_coefficient: 1.3428178433240614
    aero_power_W: 0.0866783240175458
    damping_power_W: 0.001652791207698444
    input_power_W: 0.08833493490364863
    rotation_amplitude_deg: 67.74534499344281
    alpha_midstroke_deg: 24.83353229029114
    flip_phase_deg: -17.857880583807347
    flip_duration: 0.15825000000000003
    floquet_multipliers:
    - [0.14158192205624368, 0.12940461804843598]
    - [0.14158192205624368, -0.12940461804843598]
    - [0.034717801965149266, 0.0]
    - [2.7938956662679458e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.324085831449523e-05}
  stable: true
  collocation_multipliers:
  - [0.14158192205624368, 0.12940461804843598]
  - [0.14158192205624368, -0.12940461804843598]
  - [0.034717801965149266, 0.0]
  - [2.7938956662679458e-08, 0.0]
  arclength: 9.463313562499504
  newton_iterations: 3
- parameter: 9.588132848658882
  frequency_hz: 9.58813284866
  initial_state: [0.8646797458555021, -1.1179576280862753, 43.537452054275406, 4.250636719534832]
  metrics:
    stroke_amplitude_deg: 65.2464423646292
    mean_lift_N: 0.027667959829219047
    mean_lift_gf: 2.8213467217876693
    mean_drag_N: 0.017491290009521557
    lift_to_drag: 1.581813566304013
    lift_coefficient: 1.3412444859390564
    aero_power_W: 0.08748538106461884
    damping_power_W: 0.0016634158907909689
    input_power_W: 0.08916076514487214
    rotation_amplitude_deg: 67.75985551021355
    alpha_midstroke_deg: 24.848395573818024
    flip_phase_deg: -17.93644977668169
    flip_duration: 0.15775
    floquet_multipliers:
    - [-0.03924732422367162, 0.14658788348338914]
    - [-0.03924732422367162, -0.14658788348338914]
    - [3.8759342188354e-05, 1.019589519751939e-05]
    - [3.8759342188354e-05, -1.019589519751939e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013423156971444428}
  stable: true
  collocation_multipliers:
  - [-0.03924732422367162, 0.14658788348338914]
  - [-0.03924732422367162, -0.14658788348338914]
  - [3.8759342188354e-05, 1.019589519751939e-05]
  - [3.8759342188354e-05, -1.019589519751939e-05]
  arclength: 9.536688814942226
  newton_iterations: 6
- parameter: 9.602624439110235
  frequency_hz: 9.60262443911
  initial_state: [0.8630757947533002, -1.1181908304892338, 43.849531538211195, 3.98262712862516]
  metrics:
    stroke_amplitude_deg: 65.36624963075226
    mean_lift_N: 0.02783498472444612
    mean_lift_gf: 2.838378521151068
    mean_drag_N: 0.0175832457694092
    lift_to_drag: 1.5830401900468563
    lift_coefficient: 1.340344802071017
    aero_power_W: 0.08832553713993613
    damping_power_W: 0.0016742354364910324
    input_power_W: 0.0899954926652354
    rotation_amplitude_deg: 67.77420272464589
    alpha_midstroke_deg: 24.863608058819853
    flip_phase_deg: -17.99456856429991
    flip_duration: 0.157
    floquet_multipliers:
    - [-0.05946407629967887, 0.1499935203100754]
    - [-0.05946407629967887, -0.1499935203100754]
    - [0.00033287997674119553, 0.0]
    - [3.9956810135736626e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.755695052057466e-05}
  stable: true
  collocation_multipliers:
  - [-0.05946407629967887, 0.1499935203100754]
  - [-0.05946407629967887, -0.1499935203100754]
  - [0.00033287997674119553, 0.0]
  - [3.9956810135736626e-06, 0.0]
  arclength: 9.610064067384947
  newton_iterations: 5
- parameter: 9.62303635741125
  frequency_hz: 9.62303635741
  initial_state: [0.8615422898606279, -1.1184432769050114, 44.26223280952036, 3.2221075293925314]
  metrics:
    stroke_amplitude_deg: 65.55390240083676
    mean_lift_N: 0.02806721482597744
    mean_lift_gf: 2.8620594011183673
    mean_drag_N: 0.017690617611603628
    lift_to_drag: 1.5865593526575124
    lift_coefficient: 1.3381060560199263
    aero_power_W: 0.08942190701432137
    damping_power_W: 0.0016887889803680193
    input_power_W: 0.09112069769080913
    rotation_amplitude_deg: 67.7962116610755
    alpha_midstroke_deg: 24.827739571810653
    flip_phase_deg: -18.101758220124673
    flip_duration: 0.15575
    floquet_multipliers:
    - [0.03911062065919502, 0.15649234308470567]
    - [0.03911062065919502, -0.15649234308470567]
    - [0.015479766588255296, 0.0]
    - [8.371083016121174e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010976316438751118}
  stable: true
  collocation_multipliers:
  - [0.03911062065919502, 0.15649234308470567]
  - [0.03911062065919502, -0.15649234308470567]
  - [0.015479766588255296, 0.0]
  - [8.371083016121174e-08, 0.0]
  arclength: 9.705451895560484
  newton_iterations: 5
- parameter: 9.64475175373629
  frequency_hz: 9.64475175374
  initial_state: [0.8593989007695328, -1.1188234678042308, 44.72284791039003, 2.6248961069993944]
  metrics:
    stroke_amplitude_deg: 65.74600841810643
    mean_lift_N: 0.028318413077161434
    mean_lift_gf: 2.8876744940587695
    mean_drag_N: 0.017817823277605886
    lift_to_drag: 1.5893306738962376
    lift_coefficient: 1.3361665459348988
    aero_power_W: 0.09066160699370943
    damping_power_W: 0.001705137456670365
    input_power_W: 0.09237199229376344
    rotation_amplitude_deg: 67.81234496124415
    alpha_midstroke_deg: 24.791452059330716
    flip_phase_deg: -18.203560808181162
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.02212020759117483, 0.15778033161897312]
    - [0.02212020759117483, -0.15778033161897312]
    - [0.010326736824747681, 0.0]
    - [1.3162259565635561e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.681206232906467e-05}
  stable: true
  collocation_multipliers:
  - [0.02212020759117483, 0.15778033161897312]
  - [0.02212020759117483, -0.15778033161897312]
  - [0.010326736824747681, 0.0]
  - [1.3162259565635561e-07, 0.0]
  arclength: 9.829456072188682
  newton_iterations: 3
- parameter: 9.674196987201661
  frequency_hz: 9.6741969872
  initial_state: [0.8567383242862905, -1.1194402379988693, 45.34420972508476, 1.603149902420965]
  metrics:
    stroke_amplitude_deg: 66.02036265956121
    mean_lift_N: 0.028661490505842678
    mean_lift_gf: 2.922658655692074
    mean_drag_N: 0.01798249752583294
    lift_to_drag: 1.5938548282666922
    lift_coefficient: 1.3329862784318183
    aero_power_W: 0.09233919178609129
    damping_power_W: 0.0017280356298203189
    input_power_W: 0.09407606631431376
    rotation_amplitude_deg: 67.84836289015874
    alpha_midstroke_deg: 24.785172598117256
    flip_phase_deg: -18.354801542517674
    flip_duration: 0.153
    floquet_multipliers:
    - [0.0448097049152474, 0.1527682524528912]
    - [0.0448097049152474, -0.1527682524528912]
    - [0.015726456955600706, 0.0]
    - [8.123804390823691e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.395480432414078e-05}
  stable: true
  collocation_multipliers:
  - [0.0448097049152474, 0.1527682524528912]
  - [0.0448097049152474, -0.1527682524528912]
  - [0.015726456955600706, 0.0]
  - [8.123804390823691e-08, 0.0]
  arclength: 9.99066150180534
  newton_iterations: 5
- parameter: 9.712449389450017
  frequency_hz: 9.71244938945
  initial_state: [0.8528240515028496, -1.1203165034510858, 46.16522224420571, 0.45723591665073793]
  metrics:
    stroke_amplitude_deg: 66.37037630759416
    mean_lift_N: 0.029111007201394225
    mean_lift_gf: 2.9684966019378916
    mean_drag_N: 0.018202952424886645
    lift_to_drag: 1.5992464585906596
    lift_coefficient: 1.329118507125851
    aero_power_W: 0.09457349671646287
    damping_power_W: 0.0017580544337592926
    input_power_W: 0.09633989062142057
    rotation_amplitude_deg: 67.88334679703158
    alpha_midstroke_deg: 24.819910294899156
    flip_phase_deg: -18.537378726445667
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.08835838742529852, 0.14841316182703354]
    - [0.08835838742529852, -0.14841316182703354]
    - [0.020143385673708516, 0.0]
    - [4.985132670426152e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.656301293900667e-05}
  stable: true
  collocation_multipliers:
  - [0.08835838742529852, 0.14841316182703354]
  - [0.08835838742529852, -0.14841316182703354]
  - [0.020143385673708516, 0.0]
  - [4.985132670426152e-08, 0.0]
  arclength: 10.200228560306995
  newton_iterations: 5
- parameter: 9.736127420100106
  frequency_hz: 9.7361274201
  initial_state: [0.850189232331608, -1.1208450994192332, 46.67861411219827, -0.16779280606126248]
  metrics:
    stroke_amplitude_deg: 66.58327609318854
    mean_lift_N: 0.02939140289928311
    mean_lift_gf: 2.997089005856547
    mean_drag_N: 0.018343486179682345
    lift_to_drag: 1.602280101578384
    lift_coefficient: 1.3268751769695286
    aero_power_W: 0.09598666007768011
    damping_power_W: 0.001776961974551662
    input_power_W: 0.09776253804382526
    rotation_amplitude_deg: 67.90982819820952
    alpha_midstroke_deg: 24.809683917740138
    flip_phase_deg: -18.64119176345986
    flip_duration: 0.14950000000000002
    floquet_multipliers:
    - [0.0741626703944091, 0.1492682138293885]
    - [0.0741626703944091, -0.1492682138293885]
    - [0.012671874361774148, 0.0]
    - [8.424238981460514e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.108817782565152e-05}
  stable: true
  collocation_multipliers:
  - [0.0741626703944091, 0.1492682138293885]
  - [0.0741626703944091, -0.1492682138293885]
  - [0.012671874361774148, 0.0]
  - [8.424238981460514e-08, 0.0]
  arclength: 10.33644714833307
  newton_iterations: 5
- parameter: 9.767533080678476
  frequency_hz: 9.76753308068
  initial_state: [0.8464940001094523, -1.1215193585527876, 47.36142355284438, -0.9292279660973556]
  metrics:
    stroke_amplitude_deg: 66.85900011051378
    mean_lift_N: 0.029765705156759803
    mean_lift_gf: 3.0352572139068696
    mean_drag_N: 0.018533024126801922
    lift_to_drag: 1.6060900235765356
    lift_coefficient: 1.3241561760616523
    aero_power_W: 0.09787288005677172
    damping_power_W: 0.0018015619383160105
    input_power_W: 0.09966019042433964
    rotation_amplitude_deg: 67.94134067917778
    alpha_midstroke_deg: 24.798700042098645
    flip_phase_deg: -18.76143669968358
    flip_duration: 0.148
    floquet_multipliers:
    - [0.10657011542959288, 0.15659659088667172]
    - [0.10657011542959288, -0.15659659088667172]
    - [0.002849010823553383, 0.0]
    - [2.8453412965091397e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014300164074951524}
  stable: true
  collocation_multipliers:
  - [0.10657011542959288, 0.15659659088667172]
  - [0.10657011542959288, -0.15659659088667172]
  - [0.002849010823553383, 0.0]
  - [2.8453412965091397e-07, 0.0]
  arclength: 10.513531312766968
  newton_iterations: 4
- parameter: 9.793189877648535
  frequency_hz: 9.79318987765
  initial_state: [0.8438963902244114, -1.1224121897804413, 47.91225096499495, -2.0151575005947]
  metrics:
    stroke_amplitude_deg: 67.08735458087878
    mean_lift_N: 0.030079658484269498
    mean_lift_gf: 3.0672715437248703
    mean_drag_N: 0.018682864087137672
    lift_to_drag: 1.6100132369414395
    lift_coefficient: 1.3220740729055471
    aero_power_W: 0.09934381070560734
    damping_power_W: 0.0018187135434572068
    input_power_W: 0.10116601460448829
    rotation_amplitude_deg: 67.96141800245684
    alpha_midstroke_deg: 24.784044229557473
    flip_phase_deg: -18.807359358586893
    flip_duration: 0.14700000000000002
    floquet_multipliers:
    - [0.1070358718391671, 0.1785516402413208]
    - [0.1070358718391671, -0.1785516402413208]
    - [0.014152214965117284, 0.0]
    - [4.148990211758735e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.450126445515455e-05}
  stable: true
  collocation_multipliers:
  - [0.1070358718391671, 0.1785516402413208]
  - [0.1070358718391671, -0.1785516402413208]
  - [0.014152214965117284, 0.0]
  - [4.148990211758735e-08, 0.0]
  arclength: 10.628636019649003
  newton_iterations: 6
- parameter: 9.801419149669956
  frequency_hz: 9.80141914967
  initial_state: [0.8427123935493691, -1.1227472256684303, 48.104492904693466, -2.3909690341847742]
  metrics:
    stroke_amplitude_deg: 67.1426748093004
    mean_lift_N: 0.030187155464002968
    mean_lift_gf: 3.078233185032908
    mean_drag_N: 0.018749709832343815
    lift_to_drag: 1.6100065405774555
    lift_coefficient: 1.322390016286256
    aero_power_W: 0.09983776196116803
    damping_power_W: 0.0018226497211284876
    input_power_W: 0.10164935669152099
    rotation_amplitude_deg: 67.9664827194381
    alpha_midstroke_deg: 24.75522209759031
    flip_phase_deg: -18.763502037791028
    flip_duration: 0.14725000000000002
    floquet_multipliers:
    - [0.3639759512988503, 0.0]
    - [0.07929969098344924, 0.11186564355334822]
    - [0.07929969098344924, -0.11186564355334822]
    - [3.979184794073492e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010875613122745318}
  stable: true
  collocation_multipliers:
  - [0.3639759512988503, 0.0]
  - [0.07929969098344924, 0.11186564355334822]
  - [0.07929969098344924, -0.11186564355334822]
  - [3.979184794073492e-09, 0.0]
  arclength: 10.657412196369512
  newton_iterations: 7
- parameter: 9.804999589591821
  frequency_hz: 9.80499958959
  initial_state: [0.8423911470383109, -1.1230712962145326, 48.17583523554663, -2.7663613077548517]
  metrics:
    stroke_amplitude_deg: 67.14866590064779
    mean_lift_N: 0.03023643795460648
    mean_lift_gf: 3.0832586005013414
    mean_drag_N: 0.01878031364864548
    lift_to_drag: 1.6100070808342044
    lift_coefficient: 1.3233455505528533
    aero_power_W: 0.09996520700010664
    damping_power_W: 0.0018202682322438686
    input_power_W: 0.10178263931357315
    rotation_amplitude_deg: 67.95918678139856
    alpha_midstroke_deg: 24.79322121835089
    flip_phase_deg: -18.679311222662562
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [0.07750924777287554, 0.342020170783929]
    - [0.07750924777287554, -0.342020170783929]
    - [0.05042405937271212, 0.0]
    - [4.326959901534484e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.786249989667844e-05}
  stable: true
  collocation_multipliers:
  - [0.07750924777287554, 0.342020170783929]
  - [0.07750924777287554, -0.342020170783929]
  - [0.05042405937271212, 0.0]
  - [4.326959901534484e-09, 0.0]
  arclength: 10.666045049385664
  newton_iterations: 5
- parameter: 9.807341346716376
  frequency_hz: 9.80734134672
  initial_state: [0.8421729533046586, -1.1232227588267134, 48.21715612832093, -2.9438079624346147]
  metrics:
    stroke_amplitude_deg: 67.14831530435784
    mean_lift_N: 0.03026613484280423
    mean_lift_gf: 3.086286840338365
    mean_drag_N: 0.018799058606555
    lift_to_drag: 1.6099814079121386
    lift_coefficient: 1.324026596504702
    aero_power_W: 0.10003792898641387
    damping_power_W: 0.0018184497838302236
    input_power_W: 0.10185804042048519
    rotation_amplitude_deg: 67.95980827838923
    alpha_midstroke_deg: 24.76171090988449
    flip_phase_deg: -18.62598156415011
    flip_duration: 0.148
    floquet_multipliers:
    - [0.06854997379465046, 0.3033609771896136]
    - [0.06854997379465046, -0.3033609771896136]
    - [0.06687987152354091, 0.0]
    - [3.959743243128982e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.63133929755245e-05}
  stable: true
  collocation_multipliers:
  - [0.06854997379465046, 0.3033609771896136]
  - [0.06854997379465046, -0.3033609771896136]
  - [0.06687987152354091, 0.0]
  - [3.959743243128982e-09, 0.0]
  arclength: 10.677267758306662
  newton_iterations: 3
- parameter: 9.815694700523554
  frequency_hz: 9.81569470052
  initial_state: [0.8408052291783623, -1.1236781704836312, 48.395089770645946, -3.4204576983471813]
  metrics:
    stroke_amplitude_deg: 67.1455628998787
    mean_lift_N: 0.0303724586914126
    mean_lift_gf: 3.097128855563582
    mean_drag_N: 0.018879843784397166
    lift_to_drag: 1.6087240465682906
    lift_coefficient: 1.3265260998106518
    aero_power_W: 0.10040532293780179
    damping_power_W: 0.0018146378836581861
    input_power_W: 0.1022059347576717
    rotation_amplitude_deg: 67.95705420923112
    alpha_midstroke_deg: 24.757276368966444
    flip_phase_deg: -18.461323631269508
    flip_duration: 0.14950000000000002
    floquet_multipliers:
    - [0.5705104992263007, 0.0]
    - [0.138186973044439, 0.0]
    - [0.023897533902140805, 0.0]
    - [1.349586353957373e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001372333595062369}
  stable: true
  collocation_multipliers:
  - [0.5705104992263007, 0.0]
  - [0.138186973044439, 0.0]
  - [0.023897533902140805, 0.0]
  - [1.349586353957373e-08, 0.0]
  arclength: 10.69185727990396
  newton_iterations: 6
- parameter: 9.820325106950396
  frequency_hz: 9.82032510695
  initial_state: [0.8401186662870059, -1.1239444095370168, 48.490581459203646, -3.687033247977983]
  metrics:
    stroke_amplitude_deg: 67.14745237159566
    mean_lift_N: 0.030428126321238487
    mean_lift_gf: 3.102805374030733
    mean_drag_N: 0.01891888766131098
    lift_to_drag: 1.6083464771273965
    lift_coefficient: 1.3276297354015258
    aero_power_W: 0.10060245303986336
    damping_power_W: 0.001812881754721171
    input_power_W: 0.10239855142440601
    rotation_amplitude_deg: 67.95459599249315
    alpha_midstroke_deg: 24.756900592209874
    flip_phase_deg: -18.390452012838544
    flip_duration: 0.15025
    floquet_multipliers:
    - [0.09345356384581936, 0.0]
    - [0.08479158313513098, 0.0]
    - [0.01900525947705219, 0.0]
    - [1.6943704716360086e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00016390241800347697}
  stable: true
  collocation_multipliers:
  - [0.09345356384581936, 0.0]
  - [0.08479158313513098, 0.0]
  - [0.01900525947705219, 0.0]
  - [1.6943704716360086e-07, 0.0]
  arclength: 10.699152040702609
  newton_iterations: 4
- parameter: 9.826671327867391
  frequency_hz: 9.82667132787
  initial_state: [0.8392861607220224, -1.1243471415691122, 48.618129411562755, -4.07554869766984]
  metrics:
    stroke_amplitude_deg: 67.15537448067174
    mean_lift_N: 0.030501944244309086
    mean_lift_gf: 3.1103327073270775
    mean_drag_N: 0.018966253416881528
    lift_to_drag: 1.6082219072935007
    lift_coefficient: 1.3288185516030264
    aero_power_W: 0.10086567632536324
    damping_power_W: 0.0018109350419446282
    input_power_W: 0.10266291988522194
    rotation_amplitude_deg: 67.95328082302854
    alpha_midstroke_deg: 24.75274792116873
    flip_phase_deg: -18.31412198292295
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.26775175399951345, 0.0]
    - [0.055661479475511755, 0.0009601503001400283]
    - [0.055661479475511755, -0.0009601503001400283]
    - [3.012748319335745e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013336345879535067}
  stable: true
  collocation_multipliers:
  - [0.26775175399951345, 0.0]
  - [0.055661479475511755, 0.0009601503001400283]
  - [0.055661479475511755, -0.0009601503001400283]
  - [3.012748319335745e-08, 0.0]
  arclength: 10.708635229740853
  newton_iterations: 4
- parameter: 9.833614674743986
  frequency_hz: 9.83361467474
  initial_state: [0.8385173674763972, -1.1248561364780882, 48.753436490246635, -4.540041637028053]
  metrics:
    stroke_amplitude_deg: 67.1701932257861
    mean_lift_N: 0.03057989661801841
    mean_lift_gf: 3.118281637258229
    mean_drag_N: 0.019010990730938235
    lift_to_drag: 1.6085377690628764
    lift_coefficient: 1.3297469884481026
    aero_power_W: 0.10114231594936739
    damping_power_W: 0.001809190957451893
    input_power_W: 0.10295008191447019
    rotation_amplitude_deg: 67.95181117955843
    alpha_midstroke_deg: 24.740485623619076
    flip_phase_deg: -18.252130206676778
    flip_duration: 0.15225
    floquet_multipliers:
    - [0.09310271786533167, 0.0]
    - [0.038359560058289686, 0.029051015807624973]
    - [0.038359560058289686, -0.029051015807624973]
    - [1.1504945917187328e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.3841585383785862e-05}
  stable: true
  collocation_multipliers:
  - [0.09310271786533167, 0.0]
  - [0.038359560058289686, 0.029051015807624973]
  - [0.038359560058289686, -0.029051015807624973]
  - [1.1504945917187328e-07, 0.0]
  arclength: 10.72096337549057
  newton_iterations: 3
- parameter: 9.83919304671725
  frequency_hz: 9.83919304672
  initial_state: [0.8376797300141617, -1.125097452040503, 48.87318193774721, -4.757613296502293]
  metrics:
    stroke_amplitude_deg: 67.19130071531927
    mean_lift_N: 0.030643677778328153
    mean_lift_gf: 3.124785505583268
    mean_drag_N: 0.01905056284364586
    lift_to_drag: 1.6085444839520355
    lift_coefficient: 1.3301738268521617
    aero_power_W: 0.10142894864684404
    damping_power_W: 0.0018101455614924393
    input_power_W: 0.1032353640927462
    rotation_amplitude_deg: 67.9478526387882
    alpha_midstroke_deg: 24.785383176764896
    flip_phase_deg: -18.228496493486524
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.2944424648163938, 0.08937903405968975]
    - [0.2944424648163938, -0.08937903405968975]
    - [0.04936510042888728, 0.0]
    - [5.222456409967484e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.6132149317883164e-05}
  stable: true
  collocation_multipliers:
  - [0.2944424648163938, 0.08937903405968975]
  - [0.2944424648163938, -0.08937903405968975]
  - [0.04936510042888728, 0.0]
  - [5.222456409967484e-09, 0.0]
  arclength: 10.7369899649652
  newton_iterations: 5
- parameter: 9.844494028889043
  frequency_hz: 9.84449402889
  initial_state: [0.8369021800763775, -1.1252139642008356, 48.98260520033806, -4.87388033758373]
  metrics:
    stroke_amplitude_deg: 67.21526722943423
    mean_lift_N: 0.030704156325234926
    mean_lift_gf: 3.130952601065086
    mean_drag_N: 0.019085474394679225
    lift_to_drag: 1.6087709265322132
    lift_coefficient: 1.3304148404659817
    aero_power_W: 0.1017080491013332
    damping_power_W: 0.0018118573814726129
    input_power_W: 0.10351305851168388
    rotation_amplitude_deg: 67.9550235988665
    alpha_midstroke_deg: 24.745952723608745
    flip_phase_deg: -18.218150847687795
    flip_duration: 0.153
    floquet_multipliers:
    - [0.020171117721666826, 0.022766606895822127]
    - [0.020171117721666826, -0.022766606895822127]
    - [0.01124090694835474, 0.0]
    - [2.306864735515247e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.61556253905842e-05}
  stable: true
  collocation_multipliers:
  - [0.020171117721666826, 0.022766606895822127]
  - [0.020171117721666826, -0.022766606895822127]
  - [0.01124090694835474, 0.0]
  - [2.306864735515247e-06, 0.0]
  arclength: 10.757824531282221
  newton_iterations: 4
- parameter: 9.853879556923292
  frequency_hz: 9.85387955692
  initial_state: [0.835924816671893, -1.1258544846813694, 49.16669866027276, -5.424659688397258]
  metrics:
    stroke_amplitude_deg: 67.25364626766346
    mean_lift_N: 0.03080717887133068
    mean_lift_gf: 3.1414579771206963
    mean_drag_N: 0.01913754870716184
    lift_to_drag: 1.6097766408192975
    lift_coefficient: 1.3308169739463498
    aero_power_W: 0.10211659942293061
    damping_power_W: 0.001812126212980434
    input_power_W: 0.1039434761733401
    rotation_amplitude_deg: 67.95283976725432
    alpha_midstroke_deg: 24.755793444989962
    flip_phase_deg: -18.188812019219263
    flip_duration: 0.15375000000000003
    floquet_multipliers:
    - [0.215471013588458, 0.1504551331352256]
    - [0.215471013588458, -0.1504551331352256]
    - [0.021247422399080392, 0.0]
    - [1.61258348332432e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00014190921808750299}
  stable: true
  collocation_multipliers:
  - [0.215471013588458, 0.1504551331352256]
  - [0.215471013588458, -0.1504551331352256]
  - [0.021247422399080392, 0.0]
  - [1.61258348332432e-08, 0.0]
  arclength: 10.784909467494348
  newton_iterations: 4
- parameter: 9.857689999503291
  frequency_hz: 9.8576899995
  initial_state: [0.8349421414279298, -1.1255316505616846, 49.25823735551484, -5.181435722836724]
  metrics:
    stroke_amplitude_deg: 67.27768842611466
    mean_lift_N: 0.030853762776945848
    mean_lift_gf: 3.146208213502659
    mean_drag_N: 0.019172083701390327
    lift_to_drag: 1.6093067012172697
    lift_coefficient: 1.330847434318905
    aero_power_W: 0.10241292777223429
    damping_power_W: 0.0018164515936671508
    input_power_W: 0.1042154215709895
    rotation_amplitude_deg: 67.9633913340269
    alpha_midstroke_deg: 24.78569878775851
    flip_phase_deg: -18.200679229663134
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.05019703047896664, 0.0]
    - [0.020276469248629886, 0.03574947076749822]
    - [0.020276469248629886, -0.03574947076749822]
    - [2.7947972970220787e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001339321446052962}
  stable: true
  collocation_multipliers:
  - [0.05019703047896664, 0.0]
  - [0.020276469248629886, 0.03574947076749822]
  - [0.020276469248629886, -0.03574947076749822]
  - [2.7947972970220787e-07, 0.0]
  arclength: 10.820119884570113
  newton_iterations: 3
- parameter: 9.871470390571165
  frequency_hz: 9.87147039057
  initial_state: [0.8332790858449466, -1.1261845860941875, 49.535243749169126, -5.759367512828243]
  metrics:
    stroke_amplitude_deg: 67.34494403472584
    mean_lift_N: 0.031006633609772648
    mean_lift_gf: 3.1617967001751515
    mean_drag_N: 0.019250443205760612
    lift_to_drag: 1.610697129326043
    lift_coefficient: 1.3310473389967619
    aero_power_W: 0.10308178944112933
    damping_power_W: 0.0018197008974943833
    input_power_W: 0.10490557274614366
    rotation_amplitude_deg: 67.96669057504569
    alpha_midstroke_deg: 24.769390105895592
    flip_phase_deg: -18.18859237249391
    flip_duration: 0.15425
    floquet_multipliers:
    - [0.1505573751849371, 0.0]
    - [0.017630534009454968, 0.021011412970279197]
    - [0.017630534009454968, -0.021011412970279197]
    - [2.0608245613361274e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.891506821877071e-05}
  stable: true
  collocation_multipliers:
  - [0.1505573751849371, 0.0]
  - [0.017630534009454968, 0.021011412970279197]
  - [0.017630534009454968, -0.021011412970279197]
  - [2.0608245613361274e-07, 0.0]
  arclength: 10.865893426768608
  newton_iterations: 5
- parameter: 9.894330524739592
  frequency_hz: 9.89433052474
  initial_state: [0.8301557255928859, -1.126890451099302, 50.0066551289819, -6.408285248508523]
  metrics:
    stroke_amplitude_deg: 67.47029098869821
    mean_lift_N: 0.03126260388909935
    mean_lift_gf: 3.187898404562144
    mean_drag_N: 0.01938526163141955
    lift_to_drag: 1.6126996108439957
    lift_coefficient: 1.3308825308101921
    aero_power_W: 0.10429120447356524
    damping_power_W: 0.001828863089454849
    input_power_W: 0.10613436323318343
    rotation_amplitude_deg: 67.97910999624555
    alpha_midstroke_deg: 24.79289833887685
    flip_phase_deg: -18.20623830016561
    flip_duration: 0.155
    floquet_multipliers:
    - [0.015884704382505974, 0.0]
    - [0.011570944255072867, 0.0]
    - [0.00043231610466150833, 0.0]
    - [0.00027237842644784556, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013469407765633797}
  stable: true
  collocation_multipliers:
  - [0.015884704382505974, 0.0]
  - [0.011570944255072867, 0.0]
  - [0.00043231610466150833, 0.0]
  - [0.00027237842644784556, 0.0]
  arclength: 10.925399031626652
  newton_iterations: 5
- parameter: 9.900660014682458
  frequency_hz: 9.90066001468
  initial_state: [0.8286479353725857, -1.1265137632718585, 50.154017521297334, -6.148740114476142]
  metrics:
    stroke_amplitude_deg: 67.5058341188043
    mean_lift_N: 0.03133822861963259
    mean_lift_gf: 3.1956099809448273
    mean_drag_N: 0.019439110177170094
    lift_to_drag: 1.6121225886376835
    lift_coefficient: 1.330994023591937
    aero_power_W: 0.10474352295657038
    damping_power_W: 0.0018344985697394244
    input_power_W: 0.10655766493064436
    rotation_amplitude_deg: 67.98827852294266
    alpha_midstroke_deg: 24.776026631797084
    flip_phase_deg: -18.21606782743824
    flip_duration: 0.15475
    floquet_multipliers:
    - [-0.01300341686326331, 0.0924789310584395]
    - [-0.01300341686326331, -0.0924789310584395]
    - [0.0001749994744284534, 0.0]
    - [1.4569648151386717e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00019103830474039127}
  stable: true
  collocation_multipliers:
  - [-0.01300341686326331, 0.0924789310584395]
  - [-0.01300341686326331, -0.0924789310584395]
  - [0.0001749994744284534, 0.0]
  - [1.4569648151386717e-05, 0.0]
  arclength: 10.935068692416085
  newton_iterations: 9
- parameter: 9.902378163966853
  frequency_hz: 9.90237816397
  initial_state: [0.8285504386074857, -1.1266745438441197, 50.18539192998414, -6.284054166139888]
  metrics:
    stroke_amplitude_deg: 67.51567050124156
    mean_lift_N: 0.031356470134739585
    mean_lift_gf: 3.1974700978152155
    mean_drag_N: 0.019445039670863352
    lift_to_drag: 1.6125691006804395
    lift_coefficient: 1.3309187795178874
    aero_power_W: 0.10480977331335632
    damping_power_W: 0.0018345977626669481
    input_power_W: 0.10663370968839565
    rotation_amplitude_deg: 67.9887531126056
    alpha_midstroke_deg: 24.76934272466832
    flip_phase_deg: -18.21809515967901
    flip_duration: 0.155
    floquet_multipliers:
    - [-0.025464853534104204, 0.03681011432759292]
    - [-0.025464853534104204, -0.03681011432759292]
    - [0.00039102041012149016, 0.0]
    - [2.8639509296288903e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.998140042929789e-05}
  stable: true
  collocation_multipliers:
  - [-0.025464853534104204, 0.03681011432759292]
  - [-0.025464853534104204, -0.03681011432759292]
  - [0.00039102041012149016, 0.0]
  - [2.8639509296288903e-05, 0.0]
  arclength: 10.940870488889743
  newton_iterations: 3
- parameter: 9.904545803036976
  frequency_hz: 9.90454580304
  initial_state: [0.8284593952073156, -1.1268997130511256, 50.22382869617768, -6.4692872480047425]
  metrics:
    stroke_amplitude_deg: 67.5282987981427
    mean_lift_N: 0.031378838277687185
    mean_lift_gf: 3.199751013617003
    mean_drag_N: 0.019451809500022135
    lift_to_drag: 1.6131578030132094
    lift_coefficient: 1.3307874138138476
    aero_power_W: 0.10488882893214048
    damping_power_W: 0.001834631713068096
    input_power_W: 0.10672606779536731
    rotation_amplitude_deg: 67.98737631524205
    alpha_midstroke_deg: 24.756891956666152
    flip_phase_deg: -18.221275900311525
    flip_duration: 0.15525
    floquet_multipliers:
    - [-0.026464346743009987, 0.06381314692809989]
    - [-0.026464346743009987, -0.06381314692809989]
    - [0.0002873102097323291, 0.0]
    - [1.622078048660995e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.4428428898280485e-05}
  stable: true
  collocation_multipliers:
  - [-0.026464346743009987, 0.06381314692809989]
  - [-0.026464346743009987, -0.06381314692809989]
  - [0.0002873102097323291, 0.0]
  - [1.622078048660995e-05, 0.0]
  arclength: 10.9484128243055
  newton_iterations: 2
- parameter: 9.906744005299231
  frequency_hz: 9.9067440053
  initial_state: [0.8281496501286725, -1.1270050115118475, 50.271810295436076, -6.559786707383965]
  metrics:
    stroke_amplitude_deg: 67.54140392481283
    mean_lift_N: 0.03140379545575531
    mean_lift_gf: 3.2022959375276274
    mean_drag_N: 0.01946490086558893
    lift_to_drag: 1.613355016427162
    lift_coefficient: 1.3307383174680867
    aero_power_W: 0.10500969183295787
    damping_power_W: 0.0018356171076156429
    input_power_W: 0.1068493600666745
    rotation_amplitude_deg: 67.98469177053883
    alpha_midstroke_deg: 24.77606676518502
    flip_phase_deg: -18.224982384028547
    flip_duration: 0.155
    floquet_multipliers:
    - [0.10276741120365136, 0.13767546522537086]
    - [0.10276741120365136, -0.13767546522537086]
    - [-2.198216381528656e-05, 1.6043516947230782e-05]
    - [-2.198216381528656e-05, -1.6043516947230782e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.791436933699224e-05}
  stable: true
  collocation_multipliers:
  - [0.10276741120365136, 0.13767546522537086]
  - [0.10276741120365136, -0.13767546522537086]
  - [-2.198216381528656e-05, 1.6043516947230782e-05]
  - [-2.198216381528656e-05, -1.6043516947230782e-05]
  arclength: 10.958217860345984
  newton_iterations: 4
- parameter: 9.908118603090557
  frequency_hz: 9.90811860309
  initial_state: [0.8277575542984943, -1.1269264442205498, 50.30827358424297, -6.5052130144054505]
  metrics:
    stroke_amplitude_deg: 67.54939281609958
    mean_lift_N: 0.031420925532687036
    mean_lift_gf: 3.2040427192453116
    mean_drag_N: 0.01947905374453933
    lift_to_drag: 1.6130622126085277
    lift_coefficient: 1.3307799598122325
    aero_power_W: 0.10512127255842635
    damping_power_W: 0.0018370942445467137
    input_power_W: 0.10695120515312889
    rotation_amplitude_deg: 67.98957160515289
    alpha_midstroke_deg: 24.730342589581767
    flip_phase_deg: -18.227059008422323
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.1560048999302926, 0.12887550749794216]
    - [0.1560048999302926, -0.12887550749794216]
    - [0.0001623340255254794, 0.0]
    - [3.3469918732952917e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.69618433370276e-05}
  stable: true
  collocation_multipliers:
  - [0.1560048999302926, 0.12887550749794216]
  - [0.1560048999302926, -0.12887550749794216]
  - [0.0001623340255254794, 0.0]
  - [3.3469918732952917e-06, 0.0]
  arclength: 10.970964407198613
  newton_iterations: 3
- parameter: 9.910662976468437
  frequency_hz: 9.91066297647
  initial_state: [0.8272496511822619, -1.126828010184309, 50.36300995239341, -6.4414238650342615]
  metrics:
    stroke_amplitude_deg: 67.56346749127974
    mean_lift_N: 0.03145059392593909
    mean_lift_gf: 3.207068053406524
    mean_drag_N: 0.01949745879535793
    lift_to_drag: 1.6130611817693405
    lift_coefficient: 1.3307980209591646
    aero_power_W: 0.10528355014495464
    damping_power_W: 0.0018389204825519463
    input_power_W: 0.10710766131085388
    rotation_amplitude_deg: 67.99156225285847
    alpha_midstroke_deg: 24.779339873566407
    flip_phase_deg: -18.230983560850074
    flip_duration: 0.155
    floquet_multipliers:
    - [-0.008888262831419797, 0.10454888556414152]
    - [-0.008888262831419797, -0.10454888556414152]
    - [-3.6834031613086816e-05, 2.568075613393818e-05]
    - [-3.6834031613086816e-05, -2.568075613393818e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013826570827388157}
  stable: true
  collocation_multipliers:
  - [-0.008888262831419797, 0.10454888556414152]
  - [-0.008888262831419797, -0.10454888556414152]
  - [-3.6834031613086816e-05, 2.568075613393818e-05]
  - [-3.6834031613086816e-05, -2.568075613393818e-05]
  arclength: 10.98753491810703
  newton_iterations: 4
- parameter: 9.917064185109394
  frequency_hz: 9.91706418511
  initial_state: [0.8269959863616366, -1.1275058174540482, 50.476966627749704, -6.9894771641870115]
  metrics:
    stroke_amplitude_deg: 67.60317117954062
    mean_lift_N: 0.03151757377337452
    mean_lift_gf: 3.2138980970437934
    mean_drag_N: 0.019516305550113994
    lift_to_drag: 1.6149354544815693
    lift_coefficient: 1.3303470894901834
    aero_power_W: 0.1055205649557559
    damping_power_W: 0.0018393497129099334
    input_power_W: 0.10738566181088818
    rotation_amplitude_deg: 67.99146624549536
    alpha_midstroke_deg: 24.74247060172865
    flip_phase_deg: -18.245598579184602
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.12548085059954134, 0.13435560548474154]
    - [0.12548085059954134, -0.13435560548474154]
    - [0.002276777871330519, 0.0]
    - [2.86885392668915e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00023976331465638028}
  stable: true
  collocation_multipliers:
  - [0.12548085059954134, 0.13435560548474154]
  - [0.12548085059954134, -0.13435560548474154]
  - [0.002276777871330519, 0.0]
  - [2.86885392668915e-07, 0.0]
  arclength: 11.009076582287975
  newton_iterations: 4
- parameter: 9.919158377108273
  frequency_hz: 9.91915837711
  initial_state: [0.8261121245520444, -1.127108175154959, 50.53802783294362, -6.699101655006755]
  metrics:
    stroke_amplitude_deg: 67.61367044666021
    mean_lift_N: 0.031545566690333385
    mean_lift_gf: 3.216752580170944
    mean_drag_N: 0.019545169163558987
    lift_to_drag: 1.613982791673584
    lift_coefficient: 1.3305531592983026
    aero_power_W: 0.10573623476988603
    damping_power_W: 0.001842695014042408
    input_power_W: 0.10757144136795412
    rotation_amplitude_deg: 67.99881487355158
    alpha_midstroke_deg: 24.761929950392492
    flip_phase_deg: -18.246912413016094
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.38035685941865177, 0.0]
    - [0.14810755871057096, 0.0]
    - [0.0024314812644910485, 0.0]
    - [1.589880624335987e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.961342043104504e-05}
  stable: true
  collocation_multipliers:
  - [0.38035685941865177, 0.0]
  - [0.14810755871057096, 0.0]
  - [0.0024314812644910485, 0.0]
  - [1.589880624335987e-07, 0.0]
  arclength: 11.037080745723202
  newton_iterations: 3
- parameter: 9.924778555929873
  frequency_hz: 9.92477855593
  initial_state: [0.82549047931675, -1.1273261193952573, 50.6463987849169, -6.8951176153636835]
  metrics:
    stroke_amplitude_deg: 67.6470969703477
    mean_lift_N: 0.031606802263242244
    mean_lift_gf: 3.222996870821559
    mean_drag_N: 0.019571770191694787
    lift_to_drag: 1.6149179125685054
    lift_coefficient: 1.3303109073555477
    aero_power_W: 0.10601124014555849
    damping_power_W: 0.0018447359306503802
    input_power_W: 0.10786073275162467
    rotation_amplitude_deg: 68.00083532496674
    alpha_midstroke_deg: 24.7934636784357
    flip_phase_deg: -18.25909663213453
    flip_duration: 0.1555
    floquet_multipliers:
    - [-0.02382153523171541, 0.09208764104675174]
    - [-0.02382153523171541, -0.09208764104675174]
    - [-2.5538772282561498e-06, 4.890699947172476e-05]
    - [-2.5538772282561498e-06, -4.890699947172476e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.410015855121955e-05}
  stable: true
  collocation_multipliers:
  - [-0.02382153523171541, 0.09208764104675174]
  - [-0.02382153523171541, -0.09208764104675174]
  - [-2.5538772282561498e-06, 4.890699947172476e-05]
  - [-2.5538772282561498e-06, -4.890699947172476e-05]
  arclength: 11.055283451956099
  newton_iterations: 7
- parameter: 9.92692672512415
  frequency_hz: 9.92692672512
  initial_state: [0.8251298986909883, -1.1273713499874007, 50.694241263386914, -6.939180456619384]
  metrics:
    stroke_amplitude_deg: 67.66013361612573
    mean_lift_N: 0.031631437516809996
    mean_lift_gf: 3.225508967568945
    mean_drag_N: 0.019585797382629777
    lift_to_drag: 1.615019133449386
    lift_coefficient: 1.330258877360832
    aero_power_W: 0.10613975067804146
    damping_power_W: 0.0018460081225634625
    input_power_W: 0.10798873550818455
    rotation_amplitude_deg: 68.00009769665976
    alpha_midstroke_deg: 24.733851787470492
    flip_phase_deg: -18.263867101563413
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.13649140193460957, 0.12107878313916971]
    - [0.13649140193460957, -0.12107878313916971]
    - [0.0012350121431263848, 0.0]
    - [5.306220931489804e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.756498226986817e-05}
  stable: true
  collocation_multipliers:
  - [0.13649140193460957, 0.12107878313916971]
  - [0.13649140193460957, -0.12107878313916971]
  - [0.0012350121431263848, 0.0]
  - [5.306220931489804e-07, 0.0]
  arclength: 11.066205075695837
  newton_iterations: 4
- parameter: 9.928353286594636
  frequency_hz: 9.92835328659
  initial_state: [0.8246859729771436, -1.1272586169832863, 50.732796734628764, -6.859462926207806]
  metrics:
    stroke_amplitude_deg: 67.66812701277544
    mean_lift_N: 0.031649628557449946
    mean_lift_gf: 3.227363937476095
    mean_drag_N: 0.01960112625421223
    lift_to_drag: 1.614684184315609
    lift_coefficient: 1.3303270810245207
    aero_power_W: 0.10626056439022974
    damping_power_W: 0.001847654298165725
    input_power_W: 0.10809821277014668
    rotation_amplitude_deg: 68.00367901397274
    alpha_midstroke_deg: 24.782090684779256
    flip_phase_deg: -18.265758848053487
    flip_duration: 0.1555
    floquet_multipliers:
    - [0.13853884101706065, 0.1268628242903413]
    - [0.13853884101706065, -0.1268628242903413]
    - [0.0046558368678116515, 0.0]
    - [1.3064854288964413e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.256321628608723e-05}
  stable: true
  collocation_multipliers:
  - [0.13853884101706065, 0.1268628242903413]
  - [0.13853884101706065, -0.1268628242903413]
  - [0.0046558368678116515, 0.0]
  - [1.3064854288964413e-07, 0.0]
  arclength: 11.080403186557497
  newton_iterations: 3
- parameter: 9.935572213138384
  frequency_hz: 9.93557221314
  initial_state: [0.8242220627715808, -1.1278517172771425, 50.8659635637305, -7.345680546654914]
  metrics:
    stroke_amplitude_deg: 67.71485831674755
    mean_lift_N: 0.03172677918429291
    mean_lift_gf: 3.235231111979413
    mean_drag_N: 0.019626376771723856
    lift_to_drag: 1.6165377620795687
    lift_coefficient: 1.329795443344815
    aero_power_W: 0.10656500837379787
    damping_power_W: 0.0018492755056925916
    input_power_W: 0.10843977181539724
    rotation_amplitude_deg: 68.0057081116297
    alpha_midstroke_deg: 24.77125782542467
    flip_phase_deg: -18.287474175759314
    flip_duration: 0.1555
    floquet_multipliers:
    - [-0.03974137200967923, 0.08930722688367033]
    - [-0.03974137200967923, -0.08930722688367033]
    - [0.0005977260411586103, 0.0]
    - [3.684109615909526e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0002350423233107459}
  stable: true
  collocation_multipliers:
  - [-0.03974137200967923, 0.08930722688367033]
  - [-0.03974137200967923, -0.08930722688367033]
  - [0.0005977260411586103, 0.0]
  - [3.684109615909526e-06, 0.0]
  arclength: 11.098860730677655
  newton_iterations: 7
- parameter: 9.937860821359962
  frequency_hz: 9.93786082136
  initial_state: [0.8236078445429338, -1.127667595964652, 50.920673272834996, -7.221523882007779]
  metrics:
    stroke_amplitude_deg: 67.72693306771689
    mean_lift_N: 0.0317542367710745
    mean_lift_gf: 3.2380310066204565
    mean_drag_N: 0.019647510057349424
    lift_to_drag: 1.616196488938627
    lift_coefficient: 1.3298590415839096
    aero_power_W: 0.10673700277475695
    damping_power_W: 0.0018514310238541129
    input_power_W: 0.1085989822110799
    rotation_amplitude_deg: 68.0066892750937
    alpha_midstroke_deg: 24.748214783717998
    flip_phase_deg: -18.29018109807337
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.3051812142218847, 0.0]
    - [0.1501877049048048, 0.0]
    - [0.006765028737240451, 0.0]
    - [6.577928823788275e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.71317801886419e-05}
  stable: true
  collocation_multipliers:
  - [0.3051812142218847, 0.0]
  - [0.1501877049048048, 0.0]
  - [0.006765028737240451, 0.0]
  - [6.577928823788275e-08, 0.0]
  arclength: 11.10993525714975
  newton_iterations: 4
- parameter: 9.938752708193835
  frequency_hz: 9.93875270819
  initial_state: [0.823140447683321, -1.1274322989282353, 50.94901100987338, -7.048041670387257]
  metrics:
    stroke_amplitude_deg: 67.73046015894177
    mean_lift_N: 0.03176685303430339
    mean_lift_gf: 3.2393175074366263
    mean_drag_N: 0.019662210052261864
    lift_to_drag: 1.615629827464337
    lift_coefficient: 1.330010112187493
    aero_power_W: 0.10684271090288064
    damping_power_W: 0.0018531436721210006
    input_power_W: 0.10868682910788721
    rotation_amplitude_deg: 68.012668162324
    alpha_midstroke_deg: 24.80653673795782
    flip_phase_deg: -18.289203091914885
    flip_duration: 0.1555
    floquet_multipliers:
    - [0.2580108354029219, 0.0]
    - [0.17401180481965203, 0.0]
    - [0.014976595145485543, 0.0]
    - [3.168294086413297e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.304103807710266e-05}
  stable: true
  collocation_multipliers:
  - [0.2580108354029219, 0.0]
  - [0.17401180481965203, 0.0]
  - [0.014976595145485543, 0.0]
  - [3.168294086413297e-08, 0.0]
  arclength: 11.124332141563475
  newton_iterations: 3
- parameter: 9.944674731874374
  frequency_hz: 9.94467473187
  initial_state: [0.8225235320207472, -1.1276834687358899, 51.062439135686525, -7.273612324805701]
  metrics:
    stroke_amplitude_deg: 67.76738694330814
    mean_lift_N: 0.031831461340312964
    mean_lift_gf: 3.245905721149726
    mean_drag_N: 0.01968819973217373
    lift_to_drag: 1.6167786681021505
    lift_coefficient: 1.3296780589804325
    aero_power_W: 0.10712863582771158
    damping_power_W: 0.0018553011949033334
    input_power_W: 0.10899210639919354
    rotation_amplitude_deg: 68.01414406166775
    alpha_midstroke_deg: 24.744167349306238
    flip_phase_deg: -18.305517633633578
    flip_duration: 0.1555
    floquet_multipliers:
    - [-0.0018754922354305738, 0.12093226182701726]
    - [-0.0018754922354305738, -0.12093226182701726]
    - [0.0008607936496114745, 0.0]
    - [1.6659071374402305e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.49538370119245e-05}
  stable: true
  collocation_multipliers:
  - [-0.0018754922354305738, 0.12093226182701726]
  - [-0.0018754922354305738, -0.12093226182701726]
  - [0.0008607936496114745, 0.0]
  - [1.6659071374402305e-06, 0.0]
  arclength: 11.143048091301315
  newton_iterations: 6
- parameter: 9.947446109305913
  frequency_hz: 9.94744610931
  initial_state: [0.821831168263047, -1.1275700804863267, 51.13036366200809, -7.199343072430623]
  metrics:
    stroke_amplitude_deg: 67.78320187046761
    mean_lift_N: 0.031864802482350546
    mean_lift_gf: 3.2493055714592187
    mean_drag_N: 0.01971273092307543
    lift_to_drag: 1.6164580446360215
    lift_coefficient: 1.329708523073875
    aero_power_W: 0.1073326355695376
    damping_power_W: 0.0018578275867236643
    input_power_W: 0.10918285638124446
    rotation_amplitude_deg: 68.01557338191131
    alpha_midstroke_deg: 24.72482686818806
    flip_phase_deg: -18.310446340294174
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.14018957839427454, 0.11516213102116572]
    - [0.14018957839427454, -0.11516213102116572]
    - [0.00571916844165594, 0.0]
    - [1.1177714236067467e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.967004957476954e-05}
  stable: true
  collocation_multipliers:
  - [0.14018957839427454, 0.11516213102116572]
  - [0.14018957839427454, -0.11516213102116572]
  - [0.00571916844165594, 0.0]
  - [1.1177714236067467e-07, 0.0]
  arclength: 11.161764041039156
  newton_iterations: 4
- parameter: 9.955152293052103
  frequency_hz: 9.95515229305
  initial_state: [0.8212669769764805, -1.1281494184554175, 51.27548588841416, -7.680374472746233]
  metrics:
    stroke_amplitude_deg: 67.83522501935492
    mean_lift_N: 0.031948077065980546
    mean_lift_gf: 3.2577972157648682
    mean_drag_N: 0.019740677221580447
    lift_to_drag: 1.6183880982084549
    lift_coefficient: 1.3290794350880764
    aero_power_W: 0.10767493260255936
    damping_power_W: 0.0018601139160222724
    input_power_W: 0.10956292477666874
    rotation_amplitude_deg: 68.01924842960696
    alpha_midstroke_deg: 24.72487586956812
    flip_phase_deg: -18.338138936706795
    flip_duration: 0.1555
    floquet_multipliers:
    - [-0.014077470973718054, 0.11574829483232309]
    - [-0.014077470973718054, -0.11574829483232309]
    - [0.00010076913758663682, 0.0]
    - [1.5586058070539018e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0002544497433226157}
  stable: true
  collocation_multipliers:
  - [-0.014077470973718054, 0.11574829483232309]
  - [-0.014077470973718054, -0.11574829483232309]
  - [0.00010076913758663682, 0.0]
  - [1.5586058070539018e-05, 0.0]
  arclength: 11.186094775698349
  newton_iterations: 5
- parameter: 9.959827134104884
  frequency_hz: 9.9598271341
  initial_state: [0.8197483839782551, -1.1275862291494743, 51.39266019106777, -7.268711447999536]
  metrics:
    stroke_amplitude_deg: 67.85700419974886
    mean_lift_N: 0.032005780499889995
    mean_lift_gf: 3.263681328475065
    mean_drag_N: 0.019790170016212034
    lift_to_drag: 1.6172564699379024
    lift_coefficient: 1.3293765933396264
    aero_power_W: 0.10806500281950479
    damping_power_W: 0.0018653801165356581
    input_power_W: 0.10991218252103527
    rotation_amplitude_deg: 68.03116224540477
    alpha_midstroke_deg: 24.80607984573711
    flip_phase_deg: -18.340147949427326
    flip_duration: 0.1555
    floquet_multipliers:
    - [-0.04016180783881114, 0.09852755293292545]
    - [-0.04016180783881114, -0.09852755293292545]
    - [0.0006636527076058234, 0.0]
    - [2.6780577030930036e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001655905158802385}
  stable: true
  collocation_multipliers:
  - [-0.04016180783881114, 0.09852755293292545]
  - [-0.04016180783881114, -0.09852755293292545]
  - [0.0006636527076058234, 0.0]
  - [2.6780577030930036e-06, 0.0]
  arclength: 11.217724730755299
  newton_iterations: 4
- parameter: 9.96897905537881
  frequency_hz: 9.96897905538
  initial_state: [0.8183383350486725, -1.1277067415764528, 51.58410370336293, -7.410439295191557]
  metrics:
    stroke_amplitude_deg: 67.91347724255361
    mean_lift_N: 0.032109141134735834
    mean_lift_gf: 3.2742211799886642
    mean_drag_N: 0.01984323132654387
    lift_to_drag: 1.618140745644794
    lift_coefficient: 1.3290091113673346
    aero_power_W: 0.10858665497137693
    damping_power_W: 0.0018705091742090268
    input_power_W: 0.11044109358391896
    rotation_amplitude_deg: 68.03533211844885
    alpha_midstroke_deg: 24.73168126104822
    flip_phase_deg: -18.36526275907226
    flip_duration: 0.1555
    floquet_multipliers:
    - [-0.030019780111554872, 0.1086884801931073]
    - [-0.030019780111554872, -0.1086884801931073]
    - [3.932789808507179e-05, 9.916763337034095e-06]
    - [3.932789808507179e-05, -9.916763337034095e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014551251844300702}
  stable: true
  collocation_multipliers:
  - [-0.030019780111554872, 0.1086884801931073]
  - [-0.030019780111554872, -0.1086884801931073]
  - [3.932789808507179e-05, 9.916763337034095e-06]
  - [3.932789808507179e-05, -9.916763337034095e-06]
  arclength: 11.258843672329334
  newton_iterations: 5
- parameter: 9.980320396913942
  frequency_hz: 9.98032039691
  initial_state: [0.81676358563745, -1.1279760777063752, 51.816144048165015, -7.680975123011088]
  metrics:
    stroke_amplitude_deg: 67.98561996234373
    mean_lift_N: 0.03223604646873185
    mean_lift_gf: 3.287161922647576
    mean_drag_N: 0.01990385933951004
    lift_to_drag: 1.6195877351656054
    lift_coefficient: 1.3284072971904615
    aero_power_W: 0.10920900826684546
    damping_power_W: 0.0018765027506750206
    input_power_W: 0.1110808123061624
    rotation_amplitude_deg: 68.04394432876126
    alpha_midstroke_deg: 24.748665636338565
    flip_phase_deg: -18.40079048451633
    flip_duration: 0.1555
    floquet_multipliers:
    - [-0.05879672319275245, 0.09865020382197745]
    - [-0.05879672319275245, -0.09865020382197745]
    - [0.003088287996707933, 0.0]
    - [5.03403038179355e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.22999369605494e-05}
  stable: true
  collocation_multipliers:
  - [-0.05879672319275245, 0.09865020382197745]
  - [-0.05879672319275245, -0.09865020382197745]
  - [0.003088287996707933, 0.0]
  - [5.03403038179355e-07, 0.0]
  arclength: 11.31229829637558
  newton_iterations: 4
- parameter: 9.996843633298589
  frequency_hz: 9.9968436333
  initial_state: [0.8138466936084137, -1.127926063024859, 52.16916789927328, -7.715476966136003]
  metrics:
    stroke_amplitude_deg: 68.08577627288732
    mean_lift_N: 0.032424759298263564
    mean_lift_gf: 3.3064052758346185
    mean_drag_N: 0.02000780206880104
    lift_to_drag: 1.620605761030832
    lift_coefficient: 1.3278552867056033
    aero_power_W: 0.11020965542941588
    damping_power_W: 0.0018872493224025102
    input_power_W: 0.11207582394553907
    rotation_amplitude_deg: 68.05742430221335
    alpha_midstroke_deg: 24.720394548049235
    flip_phase_deg: -18.446321154651155
    flip_duration: 0.15525
    floquet_multipliers:
    - [-0.012914528004482879, 0.12237073634120971]
    - [-0.012914528004482879, -0.12237073634120971]
    - [2.0055238431082597e-05, 3.018732965816665e-05]
    - [2.0055238431082597e-05, -3.018732965816665e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018809414499211486}
  stable: true
  collocation_multipliers:
  - [-0.012914528004482879, 0.12237073634120971]
  - [-0.012914528004482879, -0.12237073634120971]
  - [2.0055238431082597e-05, 3.018732965816665e-05]
  - [2.0055238431082597e-05, -3.018732965816665e-05]
  arclength: 11.3817893076357
  newton_iterations: 5
- parameter: 10.01425171249513
  frequency_hz: 10.0142517125
  initial_state: [0.8110246375651446, -1.128021928419642, 52.5324692310704, -7.874761547392586]
  metrics:
    stroke_amplitude_deg: 68.19443735463355
    mean_lift_N: 0.03262172508779956
    mean_lift_gf: 3.3264901967338036
    mean_drag_N: 0.020108663043109792
    lift_to_drag: 1.622272202675222
    lift_coefficient: 1.3270417512430839
    aero_power_W: 0.11122465942877266
    damping_power_W: 0.0018978323433387833
    input_power_W: 0.11310154548450943
    rotation_amplitude_deg: 68.07378618699418
    alpha_midstroke_deg: 24.75519353900804
    flip_phase_deg: -18.500509629089883
    flip_duration: 0.155
    floquet_multipliers:
    - [0.17061727929150422, 0.06548777351105058]
    - [0.17061727929150422, -0.06548777351105058]
    - [0.03931193325127612, 0.0]
    - [1.5339495966665278e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001851989511927718}
  stable: true
  collocation_multipliers:
  - [0.17061727929150422, 0.06548777351105058]
  - [0.17061727929150422, -0.06548777351105058]
  - [0.03931193325127612, 0.0]
  - [1.5339495966665278e-08, 0.0]
  arclength: 11.472127622273854
  newton_iterations: 4
- parameter: 10.027327936667874
  frequency_hz: 10.0273279367
  initial_state: [0.8093461973421299, -1.1284472759490143, 52.797226687319096, -8.286306124463138]
  metrics:
    stroke_amplitude_deg: 68.28373061492476
    mean_lift_N: 0.03276784303720248
    mean_lift_gf: 3.341390080935129
    mean_drag_N: 0.020170761163492295
    lift_to_drag: 1.6245218894619629
    lift_coefficient: 1.3260365906650786
    aero_power_W: 0.11192697169968005
    damping_power_W: 0.0019046861505922046
    input_power_W: 0.11384068124739025
    rotation_amplitude_deg: 68.07672309358534
    alpha_midstroke_deg: 24.767297378638137
    flip_phase_deg: -18.55369057350785
    flip_duration: 0.15475
    floquet_multipliers:
    - [-0.08509544684142148, 0.1147155482248646]
    - [-0.08509544684142148, -0.1147155482248646]
    - [0.009426065731342246, 0.0]
    - [9.570394328987741e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.926337948015829e-05}
  stable: true
  collocation_multipliers:
  - [-0.08509544684142148, 0.1147155482248646]
  - [-0.08509544684142148, -0.1147155482248646]
  - [0.009426065731342246, 0.0]
  - [9.570394328987741e-08, 0.0]
  arclength: 11.530847526788655
  newton_iterations: 6
- parameter: 10.043359486440798
  frequency_hz: 10.0433594864
  initial_state: [0.8062805043810197, -1.1282023018401666, 53.13967927801253, -8.14883592912462]
  metrics:
    stroke_amplitude_deg: 68.37912785818226
    mean_lift_N: 0.0329511030167373
    mean_lift_gf: 3.3600773981672947
    mean_drag_N: 0.020273626288492448
    lift_to_drag: 1.625318655273859
    lift_coefficient: 1.3254928755193425
    aero_power_W: 0.11292560634750562
    damping_power_W: 0.0019157760187330955
    input_power_W: 0.1148283891522785
    rotation_amplitude_deg: 68.09278574261529
    alpha_midstroke_deg: 24.75426515594573
    flip_phase_deg: -18.599179222758963
    flip_duration: 0.1545
    floquet_multipliers:
    - [-0.058858848465863076, 0.12115227701939]
    - [-0.058858848465863076, -0.12115227701939]
    - [0.004665810884367548, 0.0]
    - [2.2621922744423866e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011315332433154387}
  stable: true
  collocation_multipliers:
  - [-0.058858848465863076, 0.12115227701939]
  - [-0.058858848465863076, -0.12115227701939]
  - [0.004665810884367548, 0.0]
  - [2.2621922744423866e-07, 0.0]
  arclength: 11.589567431303456
  newton_iterations: 6
- parameter: 10.056220503589238
  frequency_hz: 10.0562205036
  initial_state: [0.8045479625683931, -1.1285773727281878, 53.40273035937437, -8.524381996211519]
  metrics:
    stroke_amplitude_deg: 68.46874146621805
    mean_lift_N: 0.03309585300350024
    mean_lift_gf: 3.374837789000346
    mean_drag_N: 0.020335046639351075
    lift_to_drag: 1.627527764773122
    lift_coefficient: 1.3244387682689605
    aero_power_W: 0.11363607062106279
    damping_power_W: 0.0019231833769552814
    input_power_W: 0.11557154716848396
    rotation_amplitude_deg: 68.10235513125136
    alpha_midstroke_deg: 24.773360844630687
    flip_phase_deg: -18.65523220358724
    flip_duration: 0.15425
    floquet_multipliers:
    - [0.01982837230903889, 0.13239839120136837]
    - [0.01982837230903889, -0.13239839120136837]
    - [0.0015225296976609844, 0.0]
    - [6.998828858664553e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010636848573089166}
  stable: true
  collocation_multipliers:
  - [0.01982837230903889, 0.13239839120136837]
  - [0.01982837230903889, -0.13239839120136837]
  - [0.0015225296976609844, 0.0]
  - [6.998828858664553e-07, 0.0]
  arclength: 11.648287335818257
  newton_iterations: 4
- parameter: 10.068600108618694
  frequency_hz: 10.0686001086
  initial_state: [0.8019248263530109, -1.1281647088147246, 53.66669943045475, -8.208001474464037]
  metrics:
    stroke_amplitude_deg: 68.53715205951983
    mean_lift_N: 0.03323742824604612
    mean_lift_gf: 3.3892744460183772
    mean_drag_N: 0.020420056479414098
    lift_to_drag: 1.627685421906325
    lift_coefficient: 1.324188130598213
    aero_power_W: 0.11443350344110895
    damping_power_W: 0.001932213096002595
    input_power_W: 0.11634840146001059
    rotation_amplitude_deg: 68.11563876325299
    alpha_midstroke_deg: 24.7286360870541
    flip_phase_deg: -18.684644753330687
    flip_duration: 0.15400000000000003
    floquet_multipliers:
    - [0.33757579068914473, 0.0]
    - [0.10984393414944618, 0.0]
    - [0.09773662223709831, 0.0]
    - [4.968638308013164e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014882092820934893}
  stable: true
  collocation_multipliers:
  - [0.33757579068914473, 0.0]
  - [0.10984393414944618, 0.0]
  - [0.09773662223709831, 0.0]
  - [4.968638308013164e-09, 0.0]
  arclength: 11.724623211687497
  newton_iterations: 4
- parameter: 10.087175493139409
  frequency_hz: 10.0871754931
  initial_state: [0.798542935384942, -1.128048943583097, 54.05726515732104, -8.15601193316575]
  metrics:
    stroke_amplitude_deg: 68.65211366692785
    mean_lift_N: 0.03344849287293139
    mean_lift_gf: 3.410797048220482
    mean_drag_N: 0.020530025993972502
    lift_to_drag: 1.6292474682083538
    lift_coefficient: 1.3232507422235247
    aero_power_W: 0.11556523888212641
    damping_power_W: 0.0019447612816593232
    input_power_W: 0.1174844093924824
    rotation_amplitude_deg: 68.13268820475385
    alpha_midstroke_deg: 24.72279940633833
    flip_phase_deg: -18.747531952434898
    flip_duration: 0.15375000000000003
    floquet_multipliers:
    - [0.12008243669955329, 0.1067430765221029]
    - [0.12008243669955329, -0.1067430765221029]
    - [0.039542145601475946, 0.0]
    - [1.8078477817007824e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0002178227003537142}
  stable: true
  collocation_multipliers:
  - [0.12008243669955329, 0.1067430765221029]
  - [0.12008243669955329, -0.1067430765221029]
  - [0.039542145601475946, 0.0]
  - [1.8078477817007824e-08, 0.0]
  arclength: 11.823859850317511
  newton_iterations: 5
- parameter: 10.11095564749766
  frequency_hz: 10.1109556475
  initial_state: [0.7949856873511784, -1.1284714988209885, 54.547174801962456, -8.63461143971817]
  metrics:
    stroke_amplitude_deg: 68.8169554630712
    mean_lift_N: 0.033717399979719245
    mean_lift_gf: 3.4382179418781385
    mean_drag_N: 0.0206473588850518
    lift_to_drag: 1.6330127338528437
    lift_coefficient: 1.3212692516514188
    aero_power_W: 0.11692682456821335
    damping_power_W: 0.0019595577106520405
    input_power_W: 0.11889984738561797
    rotation_amplitude_deg: 68.14729300760031
    alpha_midstroke_deg: 24.778847090403215
    flip_phase_deg: -18.853197043429578
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.12877693586408112, 0.10039549582518009]
    - [0.12877693586408112, -0.10039549582518009]
    - [0.04026429012539605, 0.0]
    - [1.7240160432240316e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.000113247468761758}
  stable: true
  collocation_multipliers:
  - [0.12877693586408112, 0.10039549582518009]
  - [0.12877693586408112, -0.10039549582518009]
  - [0.04026429012539605, 0.0]
  - [1.7240160432240316e-08, 0.0]
  arclength: 11.95286748053653
  newton_iterations: 6
- parameter: 10.13092686412633
  frequency_hz: 10.1309268641
  initial_state: [0.7908204731805053, -1.127917613979806, 54.96390425167335, -8.127683808633419]
  metrics:
    stroke_amplitude_deg: 68.92831395204549
    mean_lift_N: 0.03394348100806331
    mean_lift_gf: 3.461271790883055
    mean_drag_N: 0.02077493627084672
    lift_to_drag: 1.6338669137433597
    lift_coefficient: 1.320612119456095
    aero_power_W: 0.11818744789199424
    damping_power_W: 0.0019736171307345443
    input_power_W: 0.12014541964431329
    rotation_amplitude_deg: 68.16595496750952
    alpha_midstroke_deg: 24.758092444556812
    flip_phase_deg: -18.90800031043426
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.15109768710260402, 0.06774711344283967]
    - [0.15109768710260402, -0.06774711344283967]
    - [0.11363254176139921, 0.0]
    - [5.747828261451054e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001302203484895116}
  stable: true
  collocation_multipliers:
  - [0.15109768710260402, 0.06774711344283967]
  - [0.15109768710260402, -0.06774711344283967]
  - [0.11363254176139921, 0.0]
  - [5.747828261451054e-09, 0.0]
  arclength: 12.081875110755547
  newton_iterations: 5
- parameter: 10.162501978120197
  frequency_hz: 10.1625019781
  initial_state: [0.7854781844017242, -1.1281446459463886, 55.62243467805689, -8.413958354866914]
  metrics:
    stroke_amplitude_deg: 69.1422024837286
    mean_lift_N: 0.034302492766282354
    mean_lift_gf: 3.497880801933622
    mean_drag_N: 0.020940137253483777
    lift_to_drag: 1.6381216775728393
    lift_coefficient: 1.3181066377623705
    aero_power_W: 0.12007713997463292
    damping_power_W: 0.001995156698845214
    input_power_W: 0.12208488358416622
    rotation_amplitude_deg: 68.19273957110808
    alpha_midstroke_deg: 24.775183217003875
    flip_phase_deg: -19.04629143699983
    flip_duration: 0.15150000000000002
    floquet_multipliers:
    - [0.0036522309368863283, 0.14308796254034475]
    - [0.0036522309368863283, -0.14308796254034475]
    - [4.1616273946118925e-06, 2.881310762788819e-05]
    - [4.1616273946118925e-06, -2.881310762788819e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010309966572899744}
  stable: true
  collocation_multipliers:
  - [0.0036522309368863283, 0.14308796254034475]
  - [0.0036522309368863283, -0.14308796254034475]
  - [4.1616273946118925e-06, 2.881310762788819e-05]
  - [4.1616273946118925e-06, -2.881310762788819e-05]
  arclength: 12.24958503004027
  newton_iterations: 7
- parameter: 10.180160134047108
  frequency_hz: 10.180160134
  initial_state: [0.7821233883284029, -1.1279877930940534, 55.98909097270914, -8.257397721822906]
  metrics:
    stroke_amplitude_deg: 69.25244452276984
    mean_lift_N: 0.03450256212494594
    mean_lift_gf: 3.5182821988085577
    mean_drag_N: 0.021039829624158103
    lift_to_drag: 1.6398688934880832
    lift_coefficient: 1.3169960808483943
    aero_power_W: 0.12116402346853494
    damping_power_W: 0.002007521051494287
    input_power_W: 0.12318375907583769
    rotation_amplitude_deg: 68.20791823599201
    alpha_midstroke_deg: 24.75257358719433
    flip_phase_deg: -19.11268771063054
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.052999887453091636, 0.13612721832326163]
    - [0.052999887453091636, -0.13612721832326163]
    - [0.002839452318130713, 0.0]
    - [2.873768903502228e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.915719328663725e-05}
  stable: true
  collocation_multipliers:
  - [0.052999887453091636, 0.13612721832326163]
  - [0.052999887453091636, -0.13612721832326163]
  - [0.002839452318130713, 0.0]
  - [2.873768903502228e-07, 0.0]
  arclength: 12.350210981611104
  newton_iterations: 5
- parameter: 10.200779280718749
  frequency_hz: 10.2007792807
  initial_state: [0.7776697877609122, -1.1274092810094234, 56.41058707470037, -7.550809609231115]
  metrics:
    stroke_amplitude_deg: 69.36326005239363
    mean_lift_N: 0.0347335954010222
    mean_lift_gf: 3.5418410365437945
    mean_drag_N: 0.021166914052191836
    lift_to_drag: 1.6409380845681438
    lift_coefficient: 1.3162446459775448
    aero_power_W: 0.12246179371076105
    damping_power_W: 0.0020218909066763583
    input_power_W: 0.12447217754152509
    rotation_amplitude_deg: 68.22156198764473
    alpha_midstroke_deg: 24.740697165673065
    flip_phase_deg: -19.16997818514484
    flip_duration: 0.15025
    floquet_multipliers:
    - [0.12968140614627904, 0.0891723159337568]
    - [0.12968140614627904, -0.0891723159337568]
    - [0.1004949499192499, 0.0]
    - [6.479898152733642e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.2446972002832e-05}
  stable: true
  collocation_multipliers:
  - [0.12968140614627904, 0.0891723159337568]
  - [0.12968140614627904, -0.0891723159337568]
  - [0.1004949499192499, 0.0]
  - [6.479898152733642e-09, 0.0]
  arclength: 12.481024718653188
  newton_iterations: 4
- parameter: 10.229056986542009
  frequency_hz: 10.2290569865
  initial_state: [0.7722089443124384, -1.1272471405183608, 56.997973189064886, -7.28453756012091]
  metrics:
    stroke_amplitude_deg: 69.54209717255999
    mean_lift_N: 0.035054200864819696
    mean_lift_gf: 3.574533695484156
    mean_drag_N: 0.02132339287263317
    lift_to_drag: 1.6439316704523552
    lift_coefficient: 1.314273886294082
    aero_power_W: 0.12421587394954806
    damping_power_W: 0.002042278742135368
    input_power_W: 0.12624904727229241
    rotation_amplitude_deg: 68.25248214433245
    alpha_midstroke_deg: 24.771619556240097
    flip_phase_deg: -19.282802139493004
    flip_duration: 0.14950000000000002
    floquet_multipliers:
    - [0.15038077480160084, 0.07852792487703104]
    - [0.15038077480160084, -0.07852792487703104]
    - [0.035544395008479696, 0.0]
    - [1.573183210682291e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.212267805373174e-05}
  stable: true
  collocation_multipliers:
  - [0.15038077480160084, 0.07852792487703104]
  - [0.15038077480160084, -0.07852792487703104]
  - [0.035544395008479696, 0.0]
  - [1.573183210682291e-08, 0.0]
  arclength: 12.651082576807898
  newton_iterations: 4
- parameter: 10.26518998880345
  frequency_hz: 10.2651899888
  initial_state: [0.7645766422906023, -1.1266776856484966, 57.73577479621359, -6.257420698197196]
  metrics:
    stroke_amplitude_deg: 69.74813135615197
    mean_lift_N: 0.03545953638397838
    mean_lift_gf: 3.615866415542349
    mean_drag_N: 0.02153179845161621
    lift_to_drag: 1.6468450818754867
    lift_coefficient: 1.3123403655122923
    aero_power_W: 0.12647982582966083
    damping_power_W: 0.002067989512627005
    input_power_W: 0.1285220399714475
    rotation_amplitude_deg: 68.28450321792225
    alpha_midstroke_deg: 24.700734895902503
    flip_phase_deg: -19.404031365470402
    flip_duration: 0.1485
    floquet_multipliers:
    - [0.21906334239479514, 0.0]
    - [0.20165866542109429, 0.0]
    - [0.13298265325087308, 0.0]
    - [2.760160463528072e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0002005521453444974}
  stable: true
  collocation_multipliers:
  - [0.21906334239479514, 0.0]
  - [0.20165866542109429, 0.0]
  - [0.13298265325087308, 0.0]
  - [2.760160463528072e-09, 0.0]
  arclength: 12.87215779240902
  newton_iterations: 6
- parameter: 10.285514354292976
  frequency_hz: 10.2855143543
  initial_state: [0.7605639506342188, -1.126527436255822, 58.14585397081115, -5.870481605185224]
  metrics:
    stroke_amplitude_deg: 69.87119242828936
    mean_lift_N: 0.0356873018425393
    mean_lift_gf: 3.6390920286274415
    mean_drag_N: 0.021638611430150695
    lift_to_drag: 1.649241771254024
    lift_coefficient: 1.310925302592552
    aero_power_W: 0.12771907455901885
    damping_power_W: 0.0020818648848314127
    input_power_W: 0.12979021205784722
    rotation_amplitude_deg: 68.29376683646889
    alpha_midstroke_deg: 24.706578864454123
    flip_phase_deg: -19.48078804989365
    flip_duration: 0.14775000000000002
    floquet_multipliers:
    - [-0.019982266745124648, 0.1653997594070426]
    - [-0.019982266745124648, -0.1653997594070426]
    - [0.003106588251634218, 0.0]
    - [1.8589512080662455e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.265173338543688e-05}
  stable: true
  collocation_multipliers:
  - [-0.019982266745124648, 0.1653997594070426]
  - [-0.019982266745124648, -0.1653997594070426]
  - [0.003106588251634218, 0.0]
  - [1.8589512080662455e-07, 0.0]
  arclength: 12.98269540020958
  newton_iterations: 6
- parameter: 10.309195924514302
  frequency_hz: 10.3091959245
  initial_state: [0.7554930601693824, -1.126275876712709, 58.62738316908594, -5.156183865754829]
  metrics:
    stroke_amplitude_deg: 70.00706494896797
    mean_lift_N: 0.03595257151089061
    mean_lift_gf: 3.6661420067903525
    mean_drag_N: 0.02177189888404843
    lift_to_drag: 1.6513291606930944
    lift_coefficient: 1.3095111563396524
    aero_power_W: 0.12920612166357867
    damping_power_W: 0.002098922296081874
    input_power_W: 0.1312893092643846
    rotation_amplitude_deg: 68.31762108683263
    alpha_midstroke_deg: 24.705253921934393
    flip_phase_deg: -19.563335794893487
    flip_duration: 0.14700000000000002
    floquet_multipliers:
    - [0.06131342306946918, 0.13407213380386002]
    - [0.06131342306946918, -0.13407213380386002]
    - [0.0036342712769510646, 0.0]
    - [1.9297088091918573e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011984749835395143}
  stable: true
  collocation_multipliers:
  - [0.06131342306946918, 0.13407213380386002]
  - [0.06131342306946918, -0.13407213380386002]
  - [0.0036342712769510646, 0.0]
  - [1.9297088091918573e-07, 0.0]
  arclength: 13.093233008010142
  newton_iterations: 6
- parameter: 10.326414244589861
  frequency_hz: 10.3264142446
  initial_state: [0.7518521415779168, -1.1261453278638367, 58.97596331057548, -4.670433604206025]
  metrics:
    stroke_amplitude_deg: 70.10730716969374
    mean_lift_N: 0.03614535287459493
    mean_lift_gf: 3.6858002350032812
    mean_drag_N: 0.021865911269265292
    lift_to_drag: 1.6530458040137028
    lift_coefficient: 1.308396525793036
    aero_power_W: 0.1302802459547576
    damping_power_W: 0.00211119852754603
    input_power_W: 0.13237821876623818
    rotation_amplitude_deg: 68.33091920045979
    alpha_midstroke_deg: 24.684708913390683
    flip_phase_deg: -19.62470536913943
    flip_duration: 0.14625
    floquet_multipliers:
    - [0.0759099269516515, 0.13091608881085148]
    - [0.0759099269516515, -0.13091608881085148]
    - [0.007458243963165959, 0.0]
    - [8.769122342334035e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.990855133656328e-05}
  stable: true
  collocation_multipliers:
  - [0.0759099269516515, 0.13091608881085148]
  - [0.0759099269516515, -0.13091608881085148]
  - [0.007458243963165959, 0.0]
  - [8.769122342334035e-08, 0.0]
  arclength: 13.203770615810702
  newton_iterations: 4
- parameter: 10.349053587649
  frequency_hz: 10.3490535876
  initial_state: [0.7471846701427948, -1.126075751808759, 59.436726734006065, -4.200606778530818]
  metrics:
    stroke_amplitude_deg: 70.2452643210753
    mean_lift_N: 0.03640004247954693
    mean_lift_gf: 3.7117713469479314
    mean_drag_N: 0.021985635815055596
    lift_to_drag: 1.6556283741687587
    lift_coefficient: 1.3067096192144514
    aero_power_W: 0.1316845441423316
    damping_power_W: 0.002127202475832547
    input_power_W: 0.13381617876408594
    rotation_amplitude_deg: 68.34536628167207
    alpha_midstroke_deg: 24.7241730416557
    flip_phase_deg: -19.709593862333055
    flip_duration: 0.14575000000000002
    floquet_multipliers:
    - [0.15274636181599766, 0.06394602923337196]
    - [0.15274636181599766, -0.06394602923337196]
    - [0.060928434452686586, 0.0]
    - [9.131537672451835e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.3121151438666325e-05}
  stable: true
  collocation_multipliers:
  - [0.15274636181599766, 0.06394602923337196]
  - [0.15274636181599766, -0.06394602923337196]
  - [0.060928434452686586, 0.0]
  - [9.131537672451835e-09, 0.0]
  arclength: 13.347469505951432
  newton_iterations: 4
- parameter: 10.379035346335995
  frequency_hz: 10.3790353463
  initial_state: [0.7403936218477947, -1.1258383002890882, 60.03545972041425, -2.9076986237412217]
  metrics:
    stroke_amplitude_deg: 70.40435621019385
    mean_lift_N: 0.03673332185947932
    mean_lift_gf: 3.74575638566476
    mean_drag_N: 0.022154854343014972
    lift_to_drag: 1.6580258795996408
    lift_coefficient: 1.3051479038708116
    aero_power_W: 0.13357100600756758
    damping_power_W: 0.002148465822082021
    input_power_W: 0.13571148524443444
    rotation_amplitude_deg: 68.37459634165742
    alpha_midstroke_deg: 24.73661724447744
    flip_phase_deg: -19.797615080079343
    flip_duration: 0.14475000000000002
    floquet_multipliers:
    - [0.1285069952551694, 0.10238969697282678]
    - [0.1285069952551694, -0.10238969697282678]
    - [0.012497650800741222, 0.0]
    - [4.38807820985773e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.884973700476351e-05}
  stable: true
  collocation_multipliers:
  - [0.1285069952551694, 0.10238969697282678]
  - [0.1285069952551694, -0.10238969697282678]
  - [0.012497650800741222, 0.0]
  - [4.38807820985773e-08, 0.0]
  arclength: 13.53427806313438
  newton_iterations: 5
- parameter: 10.421594986811897
  frequency_hz: 10.4215949868
  initial_state: [0.7313546427405653, -1.1258544506483494, 60.88780793854001, -1.9014512367725347]
  metrics:
    stroke_amplitude_deg: 70.6433763016735
    mean_lift_N: 0.03721806252103603
    mean_lift_gf: 3.7951861768326625
    mean_drag_N: 0.022386515760998545
    lift_to_drag: 1.662521444532998
    lift_coefficient: 1.3027319205098749
    aero_power_W: 0.1361696526343062
    damping_power_W: 0.0021757752237258733
    input_power_W: 0.13837362518667448
    rotation_amplitude_deg: 68.40308019258916
    alpha_midstroke_deg: 24.731506604643613
    flip_phase_deg: -19.891112339933578
    flip_duration: 0.14375
    floquet_multipliers:
    - [0.9340337926310889, 0.0]
    - [0.11750438399821646, 0.0]
    - [0.021206903717292416, 0.0]
    - [6.04856088460435e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00020377675734357047}
  stable: true
  collocation_multipliers:
  - [0.9340337926310889, 0.0]
  - [0.11750438399821646, 0.0]
  - [0.021206903717292416, 0.0]
  - [6.04856088460435e-09, 0.0]
  arclength: 13.777129187472212
  newton_iterations: 5
- parameter: 10.431881945214554
  frequency_hz: 10.4318819452
  initial_state: [0.7281925971155124, -1.1257551035903184, 61.08904308963084, -0.6663212533003596]
  metrics:
    stroke_amplitude_deg: 70.6745089966578
    mean_lift_N: 0.03732515520884874
    mean_lift_gf: 3.806106591838063
    mean_drag_N: 0.022458287937767323
    lift_to_drag: 1.6619768751864796
    lift_coefficient: 1.3027565527899543
    aero_power_W: 0.1368706845378609
    damping_power_W: 0.0021839128194173626
    input_power_W: 0.13903797304061444
    rotation_amplitude_deg: 68.41240085943183
    alpha_midstroke_deg: 24.71057688807246
    flip_phase_deg: -19.90959955569392
    flip_duration: 0.14350000000000002
    floquet_multipliers:
    - [0.20580120742540742, 0.07329894783667433]
    - [0.20580120742540742, -0.07329894783667433]
    - [0.008853879858854913, 0.0]
    - [3.0549245663994103e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001195667363401222}
  stable: true
  collocation_multipliers:
  - [0.20580120742540742, 0.07329894783667433]
  - [0.20580120742540742, -0.07329894783667433]
  - [0.008853879858854913, 0.0]
  - [3.0549245663994103e-08, 0.0]
  arclength: 13.856055802882008
  newton_iterations: 6
- parameter: 10.471345252919452
  frequency_hz: 10.4713452529
  initial_state: [0.7198701695143502, -1.1260793513042293, 61.853823079487434, -1.9215203783567334]
  metrics:
    stroke_amplitude_deg: 70.74607154640071
    mean_lift_N: 0.03782846843544238
    mean_lift_gf: 3.85743025757444
    mean_drag_N: 0.022771010367642296
    lift_to_drag: 1.6612555975643837
    lift_coefficient: 1.3077409206149666
    aero_power_W: 0.13880246891625161
    damping_power_W: 0.002179817827223819
    input_power_W: 0.1409938397032987
    rotation_amplitude_deg: 68.40315279690068
    alpha_midstroke_deg: 24.711589299897913
    flip_phase_deg: -19.459548251110878
    flip_duration: 0.14700000000000002
    floquet_multipliers:
    - [0.1300944072838336, 0.17647397668359374]
    - [0.1300944072838336, -0.17647397668359374]
    - [0.11154513836693077, 0.0]
    - [2.393246645432651e-09, 0.0]
    stable: true
    periodicity_residual: 0.0009321832895250391
  verification: {status: verified, energy_balance_error: 8.193946521056995e-05}
  stable: true
  collocation_multipliers:
  - [2.200563425439966, 0.0]
  - [0.17301101215674541, 0.0]
  - [0.05534647181109266, 0.0]
  - [6.267260635834212e-10, 0.0]
  arclength: 13.895519110586905
  newton_iterations: 4
- parameter: 10.474135743555312
  frequency_hz: 10.4741357436
  initial_state: [0.7195195867464425, -1.126169993886581, 61.90448735347931, -2.380107404622837]
  metrics:
    stroke_amplitude_deg: 70.74354820588812
    mean_lift_N: 0.037864751724338265
    mean_lift_gf: 3.8611301233691693
    mean_drag_N: 0.02279244141358596
    lift_to_drag: 1.6612854690401049
    lift_coefficient: 1.3083911918642899
    aero_power_W: 0.13887953082497062
    damping_power_W: 0.0021770680943954943
    input_power_W: 0.14108182011271247
    rotation_amplitude_deg: 68.398265524891
    alpha_midstroke_deg: 24.671507967932516
    flip_phase_deg: -19.405498687695587
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [2.202801068210484, 0.0]
    - [0.12439173371847598, 0.0]
    - [0.07471480750516671, 0.0]
    - [6.299807299350619e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001787699742334649}
  stable: false
  collocation_multipliers:
  - [2.202801068210484, 0.0]
  - [0.12439173371847598, 0.0]
  - [0.07471480750516671, 0.0]
  - [6.299807299350619e-10, 0.0]
  arclength: 13.908344685590997
  newton_iterations: 3
- parameter: 10.482472367307972
  frequency_hz: 10.4824723673
  initial_state: [0.7172069143271765, -1.1261223297217986, 62.065434764401964, -1.8257287805209883]
  metrics:
    stroke_amplitude_deg: 70.76391010901538
    mean_lift_N: 0.037955653932003494
    mean_lift_gf: 3.8703995688643413
    mean_drag_N: 0.022851459016610537
    lift_to_drag: 1.6609728903705379
    lift_coefficient: 1.308693521814199
    aero_power_W: 0.1393903331022831
    damping_power_W: 0.002181198356874683
    input_power_W: 0.14157367650038358
    rotation_amplitude_deg: 68.40830264108976
    alpha_midstroke_deg: 24.726090748081358
    flip_phase_deg: -19.39065464468218
    flip_duration: 0.14775000000000002
    floquet_multipliers:
    - [0.09256315178462268, 0.1681757485914032]
    - [0.09256315178462268, -0.1681757485914032]
    - [0.0817104527949225, 0.0]
    - [4.193478146921311e-09, 0.0]
    stable: true
    periodicity_residual: 0.0018775618320733785
  verification: {status: verified, energy_balance_error: 1.5151412881367128e-05}
  stable: true
  collocation_multipliers:
  - [0.11345837399707681, 0.0]
  - [0.012488114987803924, 0.0]
  - [0.00034069482800815575, 0.0]
  - [2.651948197543455e-05, 0.0]
  arclength: 13.916681309343657
  newton_iterations: 4
- parameter: 10.485490957729477
  frequency_hz: 10.4854909577
  initial_state: [0.7165036178947983, -1.1261317584175163, 62.12217116972473, -1.7831362999123317]
  metrics:
    stroke_amplitude_deg: 70.77017835395789
    mean_lift_N: 0.037989690400534654
    mean_lift_gf: 3.873870322743715
    mean_drag_N: 0.022871162470301083
    lift_to_drag: 1.661030148767709
    lift_coefficient: 1.3088811254678543
    aero_power_W: 0.13954599103419418
    damping_power_W: 0.0021815790575689465
    input_power_W: 0.1417336310076241
    rotation_amplitude_deg: 68.40557260809192
    alpha_midstroke_deg: 24.661367768710377
    flip_phase_deg: -19.37724190779291
    flip_duration: 0.148
    floquet_multipliers:
    - [0.2950256354661257, 0.06787471299781198]
    - [0.2950256354661257, -0.06787471299781198]
    - [0.05059284254999804, 0.0]
    - [2.7835328771116845e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.276272200095359e-05}
  stable: true
  collocation_multipliers:
  - [0.2950256354661257, 0.06787471299781198]
  - [0.2950256354661257, -0.06787471299781198]
  - [0.05059284254999804, 0.0]
  - [2.7835328771116845e-09, 0.0]
  arclength: 13.927518920222115
  newton_iterations: 4
- parameter: 10.486451168757865
  frequency_hz: 10.4864511688
  initial_state: [0.7160647945464916, -1.1261050041277632, 62.14237229217977, -1.5182994601430297]
  metrics:
    stroke_amplitude_deg: 70.77370184976694
    mean_lift_N: 0.03799871599198676
    mean_lift_gf: 3.8747906769372578
    mean_drag_N: 0.022878902644128625
    lift_to_drag: 1.660862698838325
    lift_coefficient: 1.3088220131677126
    aero_power_W: 0.13963433217853732
    damping_power_W: 0.002183184311165451
    input_power_W: 0.14181255317410113
    rotation_amplitude_deg: 68.40784861024592
    alpha_midstroke_deg: 24.709620442510015
    flip_phase_deg: -19.385965895163174
    flip_duration: 0.148
    floquet_multipliers:
    - [0.8944358107847812, 0.0]
    - [0.16920827647645353, 0.0]
    - [0.05365945870507135, 0.0]
    - [1.4680938926159864e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.499912730258098e-05}
  stable: true
  collocation_multipliers:
  - [0.8944358107847812, 0.0]
  - [0.16920827647645353, 0.0]
  - [0.05365945870507135, 0.0]
  - [1.4680938926159864e-09, 0.0]
  arclength: 13.94160781436411
  newton_iterations: 3
- parameter: 10.488434197863654
  frequency_hz: 10.4884341979
  initial_state: [0.7154959610147549, -1.1260663129835171, 62.17600509931084, -1.1605321170469216]
  metrics:
    stroke_amplitude_deg: 70.78234071015486
    mean_lift_N: 0.038018157579659116
    mean_lift_gf: 3.876773167152811
    mean_drag_N: 0.02288935285746144
    lift_to_drag: 1.660953798755652
    lift_coefficient: 1.308677034725354
    aero_power_W: 0.13977100504327133
    damping_power_W: 0.0021852656945728177
    input_power_W: 0.14194352107122088
    rotation_amplitude_deg: 68.41226771971014
    alpha_midstroke_deg: 24.667822843869505
    flip_phase_deg: -19.399207024014597
    flip_duration: 0.14775000000000002
    floquet_multipliers:
    - [-0.03589508802042196, 0.14405782573248277]
    - [-0.03589508802042196, -0.14405782573248277]
    - [0.12686076919052428, 0.0]
    - [4.5733244142051485e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.982211042148024e-05}
  stable: true
  collocation_multipliers:
  - [-0.03589508802042196, 0.14405782573248277]
  - [-0.03589508802042196, -0.14405782573248277]
  - [0.12686076919052428, 0.0]
  - [4.5733244142051485e-09, 0.0]
  arclength: 13.959923376748703
  newton_iterations: 3
- parameter: 10.497983847931595
  frequency_hz: 10.4979838479
  initial_state: [0.7137391296390012, -1.126147620353399, 62.34898224112535, -1.4899166076556334]
  metrics:
    stroke_amplitude_deg: 70.80201683153491
    mean_lift_N: 0.038127505757325
    mean_lift_gf: 3.8879235781153607
    mean_drag_N: 0.02294632658445726
    lift_to_drag: 1.661595184614462
    lift_coefficient: 1.3093263500427639
    aero_power_W: 0.140195156594404
    damping_power_W: 0.0021842450262657066
    input_power_W: 0.1423981739297082
    rotation_amplitude_deg: 68.40884843018212
    alpha_midstroke_deg: 24.69118703908169
    flip_phase_deg: -19.3424011385732
    flip_duration: 0.1485
    floquet_multipliers:
    - [0.2491167568577788, 0.10660360003513313]
    - [0.2491167568577788, -0.10660360003513313]
    - [0.0462565699947384, 0.0]
    - [3.6407563349348435e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013182970343239637}
  stable: true
  collocation_multipliers:
  - [0.2491167568577788, 0.10660360003513313]
  - [0.2491167568577788, -0.10660360003513313]
  - [0.0462565699947384, 0.0]
  - [3.6407563349348435e-09, 0.0]
  arclength: 13.983733607848674
  newton_iterations: 4
- parameter: 10.500926317007485
  frequency_hz: 10.500926317
  initial_state: [0.7126152128020901, -1.1261107575781397, 62.40960936027609, -0.9755218121517858]
  metrics:
    stroke_amplitude_deg: 70.81031733592083
    mean_lift_N: 0.038157564540375555
    mean_lift_gf: 3.8909887209572642
    mean_drag_N: 0.022969955994989327
    lift_to_drag: 1.6611944989663565
    lift_coefficient: 1.309317326428012
    aero_power_W: 0.1404287958530268
    damping_power_W: 0.002187645000201686
    input_power_W: 0.14260812670780687
    rotation_amplitude_deg: 68.41602039986297
    alpha_midstroke_deg: 24.698290987939032
    flip_phase_deg: -19.35160981105402
    flip_duration: 0.1485
    floquet_multipliers:
    - [0.8129863859187999, 0.0]
    - [0.14947433076726094, 0.0]
    - [0.05004554270885893, 0.0]
    - [2.056427877748837e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.830064256198921e-05}
  stable: true
  collocation_multipliers:
  - [0.8129863859187999, 0.0]
  - [0.14947433076726094, 0.0]
  - [0.05004554270885893, 0.0]
  - [2.056427877748837e-09, 0.0]
  arclength: 14.014686908278636
  newton_iterations: 3
- parameter: 10.509365458831757
  frequency_hz: 10.5093654588
  initial_state: [0.7105967342633469, -1.1261238180981243, 62.565569369424615, -0.6452488498120594]
  metrics:
    stroke_amplitude_deg: 70.83296739639111
    mean_lift_N: 0.03824946140429842
    mean_lift_gf: 3.900359593163661
    mean_drag_N: 0.023021611850777425
    lift_to_drag: 1.66145887838895
    lift_coefficient: 1.3095257235525868
    aero_power_W: 0.14089013836096764
    damping_power_W: 0.002190284073921602
    input_power_W: 0.1430765920515713
    rotation_amplitude_deg: 68.41547968048225
    alpha_midstroke_deg: 24.711762066149046
    flip_phase_deg: -19.337427451728416
    flip_duration: 0.14875
    floquet_multipliers:
    - [0.19820630660486685, 0.11961082094342995]
    - [0.19820630660486685, -0.11961082094342995]
    - [0.04632557868406478, 0.0]
    - [5.0031925937023675e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.6771558247341052e-05}
  stable: true
  collocation_multipliers:
  - [0.19820630660486685, 0.11961082094342995]
  - [0.19820630660486685, -0.11961082094342995]
  - [0.04632557868406478, 0.0]
  - [5.0031925937023675e-09, 0.0]
  arclength: 14.054926198837586
  newton_iterations: 4
- parameter: 10.521067186685798
  frequency_hz: 10.5210671867
  initial_state: [0.7080303296967282, -1.12616200343412, 62.779505215270326, -0.41118999641298626]
  metrics:
    stroke_amplitude_deg: 70.86641165671048
    mean_lift_N: 0.038377275028134934
    mean_lift_gf: 3.9133929556102167
    mean_drag_N: 0.023088577918443456
    lift_to_drag: 1.6621757807560191
    lift_coefficient: 1.3097434412585627
    aero_power_W: 0.14150265709964302
    damping_power_W: 0.0021932479415906645
    input_power_W: 0.1437079790279054
    rotation_amplitude_deg: 68.41887463385912
    alpha_midstroke_deg: 24.731942499911707
    flip_phase_deg: -19.317903347430345
    flip_duration: 0.14925000000000002
    floquet_multipliers:
    - [0.11154041968711999, 0.13691847663646595]
    - [0.11154041968711999, -0.13691847663646595]
    - [0.029503983484735527, 0.0]
    - [1.3283874068547549e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.401751074228534e-05}
  stable: true
  collocation_multipliers:
  - [0.11154041968711999, 0.13691847663646595]
  - [0.11154041968711999, -0.13691847663646595]
  - [0.029503983484735527, 0.0]
  - [1.3283874068547549e-08, 0.0]
  arclength: 14.107237276564224
  newton_iterations: 4
- parameter: 10.53140342952103
  frequency_hz: 10.5314034295
  initial_state: [0.7052583137869183, -1.1261721249415728, 62.96813057658244, 0.496402664508242]
  metrics:
    stroke_amplitude_deg: 70.89687995793007
    mean_lift_N: 0.0384860838259716
    mean_lift_gf: 3.9244883651370857
    mean_drag_N: 0.023151599435481555
    lift_to_drag: 1.6623509720451022
    lift_coefficient: 1.3097534375372177
    aero_power_W: 0.1421246724558253
    damping_power_W: 0.002199015840186339
    input_power_W: 0.14432109880018212
    rotation_amplitude_deg: 68.42698142997234
    alpha_midstroke_deg: 24.639206745388076
    flip_phase_deg: -19.324082633186013
    flip_duration: 0.14950000000000002
    floquet_multipliers:
    - [0.03531217555958196, 0.10432616368407993]
    - [0.03531217555958196, -0.10432616368407993]
    - [0.03105032749743493, 0.0]
    - [3.272562369771675e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.7942600569455958e-05}
  stable: true
  collocation_multipliers:
  - [0.03531217555958196, 0.10432616368407993]
  - [0.03531217555958196, -0.10432616368407993]
  - [0.03105032749743493, 0.0]
  - [3.272562369771675e-08, 0.0]
  arclength: 14.17524167760885
  newton_iterations: 3
- parameter: 10.545865658440574
  frequency_hz: 10.5458656584
  initial_state: [0.7014705568055088, -1.1262542256563037, 63.23755489973493, 1.4487033358495682]
  metrics:
    stroke_amplitude_deg: 70.93860301171676
    mean_lift_N: 0.038639331956976136
    mean_lift_gf: 3.9401153255164747
    mean_drag_N: 0.023241066720640503
    lift_to_drag: 1.6625455458402156
    lift_coefficient: 1.3098225038219937
    aero_power_W: 0.14297853796285795
    damping_power_W: 0.0022061892475000473
    input_power_W: 0.14516622911132107
    rotation_amplitude_deg: 68.43777650054476
    alpha_midstroke_deg: 24.686585743608862
    flip_phase_deg: -19.32460875085947
    flip_duration: 0.14975000000000002
    floquet_multipliers:
    - [0.026442296437123567, 0.10911714839488527]
    - [0.026442296437123567, -0.10911714839488527]
    - [0.03336323005729659, 0.0]
    - [2.8268569977184028e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012742701350146427}
  stable: true
  collocation_multipliers:
  - [0.026442296437123567, 0.10911714839488527]
  - [0.026442296437123567, -0.10911714839488527]
  - [0.03336323005729659, 0.0]
  - [2.8268569977184028e-08, 0.0]
  arclength: 14.263647398966867
  newton_iterations: 4
- parameter: 10.564889106204024
  frequency_hz: 10.5648891062
  initial_state: [0.6966357614757486, -1.1264287280553853, 63.58285912653474, 2.779339646271521]
  metrics:
    stroke_amplitude_deg: 70.9955022719325
    mean_lift_N: 0.038839630996170896
    mean_lift_gf: 3.960540143287554
    mean_drag_N: 0.023351270303574433
    lift_to_drag: 1.6632770076849148
    lift_coefficient: 1.309773226137498
    aero_power_W: 0.14407486856158222
    damping_power_W: 0.0022152659145713753
    input_power_W: 0.14626679489380495
    rotation_amplitude_deg: 68.44634484495845
    alpha_midstroke_deg: 24.702577329964686
    flip_phase_deg: -19.332971466570996
    flip_duration: 0.15025
    floquet_multipliers:
    - [0.0006331325686197847, 0.058676106391631594]
    - [0.0006331325686197847, -0.058676106391631594]
    - [0.02160764530854218, 0.0]
    - [1.5942351502890047e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015956856349787717}
  stable: true
  collocation_multipliers:
  - [0.0006331325686197847, 0.058676106391631594]
  - [0.0006331325686197847, -0.058676106391631594]
  - [0.02160764530854218, 0.0]
  - [1.5942351502890047e-07, 0.0]
  arclength: 14.378574836732287
  newton_iterations: 4
- parameter: 10.591947812623001
  frequency_hz: 10.5919478126
  initial_state: [0.6900309770694764, -1.1267405266386041, 64.07565888854319, 4.249440799944999]
  metrics:
    stroke_amplitude_deg: 71.08033782514053
    mean_lift_N: 0.03912514260487963
    mean_lift_gf: 3.989654224926925
    mean_drag_N: 0.023500747140101988
    lift_to_drag: 1.6648467545151346
    lift_coefficient: 1.3095373015761806
    aero_power_W: 0.14559705217038
    damping_power_W: 0.002227188062534677
    input_power_W: 0.14781474052423793
    rotation_amplitude_deg: 68.46089343801388
    alpha_midstroke_deg: 24.703938359066647
    flip_phase_deg: -19.349207552537244
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.17861512890705925, 0.0663752824035968]
    - [0.17861512890705925, -0.0663752824035968]
    - [0.003377974355050138, 0.0]
    - [9.581762773476256e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.426766804884878e-05}
  stable: true
  collocation_multipliers:
  - [0.17861512890705925, 0.0663752824035968]
  - [0.17861512890705925, -0.0663752824035968]
  - [0.003377974355050138, 0.0]
  - [9.581762773476256e-08, 0.0]
  arclength: 14.527980505827335
  newton_iterations: 5
- parameter: 10.625578057629427
  frequency_hz: 10.6255780576
  initial_state: [0.6815722038881005, -1.1273708533130078, 64.67895567799687, 6.631543847232005]
  metrics:
    stroke_amplitude_deg: 71.18593269885949
    mean_lift_N: 0.03947466279594053
    mean_lift_gf: 4.025295365485719
    mean_drag_N: 0.023682666391852583
    lift_to_drag: 1.666816655810377
    lift_coefficient: 1.308993555900547
    aero_power_W: 0.14751295405203696
    damping_power_W: 0.0022435104318258388
    input_power_W: 0.14976005662572645
    rotation_amplitude_deg: 68.47664513099286
    alpha_midstroke_deg: 24.645874790825406
    flip_phase_deg: -19.388296508279133
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.15267597791109416, 0.07183056766183957]
    - [0.15267597791109416, -0.07183056766183957]
    - [-1.9704867158481773e-05, 4.452261400727489e-06]
    - [-1.9704867158481773e-05, -4.452261400727489e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.3985980938990926e-05}
  stable: true
  collocation_multipliers:
  - [0.15267597791109416, 0.07183056766183957]
  - [0.15267597791109416, -0.07183056766183957]
  - [-1.9704867158481773e-05, 4.452261400727489e-06]
  - [-1.9704867158481773e-05, -4.452261400727489e-06]
  arclength: 14.722207875650897
  newton_iterations: 6
- parameter: 10.656394170523676
  frequency_hz: 10.6563941705
  initial_state: [0.6733799439211425, -1.128402989376427, 65.21976669372356, 9.678022030810968]
  metrics:
    stroke_amplitude_deg: 71.27643804795228
    mean_lift_N: 0.03978974284059804
    mean_lift_gf: 4.0574245884780265
    mean_drag_N: 0.023852664680930145
    lift_to_drag: 1.6681466566881877
    lift_coefficient: 1.308492309376284
    aero_power_W: 0.14930802709750968
    damping_power_W: 0.0022602698016525036
    input_power_W: 0.15156153534627181
    rotation_amplitude_deg: 68.49909330961789
    alpha_midstroke_deg: 24.695274292817224
    flip_phase_deg: -19.43090735749667
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.061291242089265785, 0.09577326310738334]
    - [0.061291242089265785, -0.09577326310738334]
    - [-6.592851162740185e-06, 2.906036570368576e-05]
    - [-6.592851162740185e-06, -2.906036570368576e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.461259167715814e-05}
  stable: true
  collocation_multipliers:
  - [0.061291242089265785, 0.09577326310738334]
  - [0.061291242089265785, -0.09577326310738334]
  - [-6.592851162740185e-06, 2.906036570368576e-05]
  - [-6.592851162740185e-06, -2.906036570368576e-05]
  arclength: 14.916435245474458
  newton_iterations: 4
- parameter: 10.69716267000487
  frequency_hz: 10.69716267
  initial_state: [0.6623449220106589, -1.130241017492965, 65.93936090106706, 13.688176255854911]
  metrics:
    stroke_amplitude_deg: 71.3942353611852
    mean_lift_N: 0.0402024419974743
    mean_lift_gf: 4.099508190612931
    mean_drag_N: 0.024074400797520948
    lift_to_drag: 1.6699249271289915
    lift_coefficient: 1.3076800908232868
    aero_power_W: 0.1516830486124487
    damping_power_W: 0.002282643077556399
    input_power_W: 0.1539508615035662
    rotation_amplitude_deg: 68.52254899838594
    alpha_midstroke_deg: 24.635876243096167
    flip_phase_deg: -19.49538913993509
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.15172557597644248, 0.055145954415001565]
    - [0.15172557597644248, -0.055145954415001565]
    - [0.0020283367956681906, 0.0]
    - [2.0554944096728427e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.633064923468597e-05}
  stable: true
  collocation_multipliers:
  - [0.15172557597644248, 0.055145954415001565]
  - [0.15172557597644248, -0.055145954415001565]
  - [0.0020283367956681906, 0.0]
  - [2.0554944096728427e-07, 0.0]
  arclength: 15.168930826245088
  newton_iterations: 5
- parameter: 10.72197660677593
  frequency_hz: 10.7219766068
  initial_state: [0.6555292414489948, -1.1317496341736648, 66.36994267913475, 16.41925040805797]
  metrics:
    stroke_amplitude_deg: 71.46280992091866
    mean_lift_N: 0.040450871721675
    mean_lift_gf: 4.12484097236824
    mean_drag_N: 0.02420718324450244
    lift_to_drag: 1.6710276166006044
    lift_coefficient: 1.307165473647673
    aero_power_W: 0.1531252602196303
    damping_power_W: 0.0022965413035484494
    input_power_W: 0.15539965272346276
    rotation_amplitude_deg: 68.53873820759264
    alpha_midstroke_deg: 24.690160860892938
    flip_phase_deg: -19.536545370262196
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.14821037920474067, 0.05392165769136686]
    - [0.14821037920474067, -0.05392165769136686]
    - [0.0037794789557936462, 0.0]
    - [1.210161705938114e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001425279872111541}
  stable: true
  collocation_multipliers:
  - [0.14821037920474067, 0.05392165769136686]
  - [0.14821037920474067, -0.05392165769136686]
  - [0.0037794789557936462, 0.0]
  - [1.210161705938114e-07, 0.0]
  arclength: 15.333052953745998
  newton_iterations: 6
- parameter: 10.747475341767915
  frequency_hz: 10.7474753418
  initial_state: [0.6487214565432666, -1.1333356719639123, 66.81267108115073, 18.919087659938807]
  metrics:
    stroke_amplitude_deg: 71.5366827283946
    mean_lift_N: 0.0407057084145573
    mean_lift_gf: 4.1508270831076155
    mean_drag_N: 0.024336912776368742
    lift_to_drag: 1.6725912932589682
    lift_coefficient: 1.3064637951790945
    aero_power_W: 0.15457665172714186
    damping_power_W: 0.0023100978140461795
    input_power_W: 0.15687730295454982
    rotation_amplitude_deg: 68.55429664888258
    alpha_midstroke_deg: 24.63006844791184
    flip_phase_deg: -19.584559820957132
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.015173952991439001, 0.09108623533680137]
    - [0.015173952991439001, -0.09108623533680137]
    - [0.0006532090758770241, 0.0]
    - [1.9837374815017307e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.0216401355064974e-05}
  stable: true
  collocation_multipliers:
  - [0.015173952991439001, 0.09108623533680137]
  - [0.015173952991439001, -0.09108623533680137]
  - [0.0006532090758770241, 0.0]
  - [1.9837374815017307e-06, 0.0]
  arclength: 15.497175081246908
  newton_iterations: 5
- parameter: 10.784888665689492
  frequency_hz: 10.7848886657
  initial_state: [0.6385523245683219, -1.1362925926370782, 67.47385626887777, 21.882375340180456]
  metrics:
    stroke_amplitude_deg: 71.63855416493456
    mean_lift_N: 0.04107487892051101
    mean_lift_gf: 4.188471998135042
    mean_drag_N: 0.024525079994662857
    lift_to_drag: 1.6748112107870685
    lift_coefficient: 1.3054610131120674
    aero_power_W: 0.1566949799103436
    damping_power_W: 0.002330071423201768
    input_power_W: 0.15903425632382126
    rotation_amplitude_deg: 68.5722133633945
    alpha_midstroke_deg: 24.686809683772193
    flip_phase_deg: -19.65402303590096
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.14286120418307463, 0.06066403392710597]
    - [0.14286120418307463, -0.06066403392710597]
    - [0.02150765071172262, 0.0]
    - [2.1003543126277717e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.7880550320927054e-05}
  stable: true
  collocation_multipliers:
  - [0.14286120418307463, 0.06066403392710597]
  - [0.14286120418307463, -0.06066403392710597]
  - [0.02150765071172262, 0.0]
  - [2.1003543126277717e-08, 0.0]
  arclength: 15.710533846998091
  newton_iterations: 6
- parameter: 10.817681388577522
  frequency_hz: 10.8176813886
  initial_state: [0.6293349959254556, -1.139162974674629, 68.13340271403567, 20.394994872170024]
  metrics:
    stroke_amplitude_deg: 71.72119831801264
    mean_lift_N: 0.0413938515592608
    mean_lift_gf: 4.220998155257993
    mean_drag_N: 0.024691319982658708
    lift_to_drag: 1.6764535710659727
    lift_coefficient: 1.3046227954867748
    aero_power_W: 0.1585641132604066
    damping_power_W: 0.0023483582257676537
    input_power_W: 0.160924143044646
    rotation_amplitude_deg: 68.59260383031776
    alpha_midstroke_deg: 24.689712271904764
    flip_phase_deg: -19.715324308885144
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.131034541989139, 0.0706902880130269]
    - [0.131034541989139, -0.0706902880130269]
    - [0.023005675431031127, 0.0]
    - [2.145483800510169e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.252832453187137e-05}
  stable: true
  collocation_multipliers:
  - [0.131034541989139, 0.0706902880130269]
  - [0.131034541989139, -0.0706902880130269]
  - [0.023005675431031127, 0.0]
  - [2.145483800510169e-08, 0.0]
  arclength: 15.923892612749274
  newton_iterations: 5
- parameter: 10.859745492279485
  frequency_hz: 10.8597454923
  initial_state: [0.6169084481087238, -1.1422133438992632, 69.11663044226427, 10.86802600740614]
  metrics:
    stroke_amplitude_deg: 71.81368459064802
    mean_lift_N: 0.04179465868330812
    mean_lift_gf: 4.261869107524804
    mean_drag_N: 0.02490879140295179
    lift_to_drag: 1.6779079324721988
    lift_coefficient: 1.3037059260188315
    aero_power_W: 0.16098170359091485
    damping_power_W: 0.00237287636467581
    input_power_W: 0.16334514223476654
    rotation_amplitude_deg: 68.62177064603503
    alpha_midstroke_deg: 24.619319438333335
    flip_phase_deg: -19.78960671904498
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.13202410716802906, 0.06462062069246642]
    - [0.13202410716802906, -0.06462062069246642]
    - [0.02509387601754712, 0.0]
    - [2.0346272752707556e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.777778693017929e-05}
  stable: true
  collocation_multipliers:
  - [0.13202410716802906, 0.06462062069246642]
  - [0.13202410716802906, -0.06462062069246642]
  - [0.02509387601754712, 0.0]
  - [2.0346272752707556e-08, 0.0]
  arclength: 16.20125900822581
  newton_iterations: 6
- parameter: 10.902841323728522
  frequency_hz: 10.9028413237
  initial_state: [0.6045226083301879, -1.143013173414495, 70.15618312804293, -2.771177665945886]
  metrics:
    stroke_amplitude_deg: 71.9111718140745
    mean_lift_N: 0.04220232364754907
    mean_lift_gf: 4.303439364874761
    mean_drag_N: 0.025117455282086525
    lift_to_drag: 1.6801990159268752
    lift_coefficient: 1.3024972656595644
    aero_power_W: 0.1633806158713371
    damping_power_W: 0.002396349506012545
    input_power_W: 0.16578512244563995
    rotation_amplitude_deg: 68.6446741595342
    alpha_midstroke_deg: 24.605606426278523
    flip_phase_deg: -19.872218421850263
    flip_duration: 0.151
    floquet_multipliers:
    - [0.14984769904949224, 0.02815186477113573]
    - [0.14984769904949224, -0.02815186477113573]
    - [0.043169613364792185, 0.0]
    - [1.0794985587031074e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.920265564230904e-05}
  stable: true
  collocation_multipliers:
  - [0.14984769904949224, 0.02815186477113573]
  - [0.14984769904949224, -0.02815186477113573]
  - [0.043169613364792185, 0.0]
  - [1.0794985587031074e-08, 0.0]
  arclength: 16.47862540370235
  newton_iterations: 5
- parameter: 10.928792240503842
  frequency_hz: 10.9287922405
  initial_state: [0.5966168309484329, -1.142183189569824, 70.78955468526267, -12.10437478452702]
  metrics:
    stroke_amplitude_deg: 71.95916530314821
    mean_lift_N: 0.042441904198546626
    mean_lift_gf: 4.327869782091399
    mean_drag_N: 0.025246440415415836
    lift_to_drag: 1.6811044844417353
    lift_coefficient: 1.3019396630438143
    aero_power_W: 0.1648379348155311
    damping_power_W: 0.002411194178831814
    input_power_W: 0.16724836515896163
    rotation_amplitude_deg: 68.66050370930037
    alpha_midstroke_deg: 24.62176894111431
    flip_phase_deg: -19.91688674909598
    flip_duration: 0.151
    floquet_multipliers:
    - [0.14871455102569886, 0.04048510150912793]
    - [0.14871455102569886, -0.04048510150912793]
    - [0.018711083443096566, 0.0]
    - [1.9199032025045847e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.567072452773657e-06}
  stable: true
  collocation_multipliers:
  - [0.14871455102569886, 0.04048510150912793]
  - [0.14871455102569886, -0.04048510150912793]
  - [0.018711083443096566, 0.0]
  - [1.9199032025045847e-08, 0.0]
  arclength: 16.658913560762098
  newton_iterations: 4
- parameter: 10.963203630068934
  frequency_hz: 10.9632036301
  initial_state: [0.5860903186852744, -1.139674204393301, 71.55094149462558, -21.283902588159695]
  metrics:
    stroke_amplitude_deg: 72.02071547429018
    mean_lift_N: 0.04275603690574393
    mean_lift_gf: 4.359902403546974
    mean_drag_N: 0.02541461789816144
    lift_to_drag: 1.682340339605775
    lift_coefficient: 1.301128500644362
    aero_power_W: 0.16674953760608546
    damping_power_W: 0.002430652338803449
    input_power_W: 0.16917421572261376
    rotation_amplitude_deg: 68.68027243986052
    alpha_midstroke_deg: 24.59954082901099
    flip_phase_deg: -19.978153909838763
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.06951214115556875, 0.10425369858745853]
    - [0.06951214115556875, -0.10425369858745853]
    - [0.003590790569628761, 0.0]
    - [1.9367500694945367e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.531402376910775e-05}
  stable: true
  collocation_multipliers:
  - [0.06951214115556875, 0.10425369858745853]
  - [0.06951214115556875, -0.10425369858745853]
  - [0.003590790569628761, 0.0]
  - [1.9367500694945367e-07, 0.0]
  arclength: 16.893288164939772
  newton_iterations: 4
- parameter: 11.011533404236525
  frequency_hz: 11.0115334042
  initial_state: [0.5714253259156208, -1.1349049353572114, 72.40454730193785, -24.33049598917827]
  metrics:
    stroke_amplitude_deg: 72.10414687625625
    mean_lift_N: 0.043192410333587755
    mean_lift_gf: 4.404400109475484
    mean_drag_N: 0.02564010811329789
    lift_to_drag: 1.684564282753028
    lift_coefficient: 1.2998819848549072
    aero_power_W: 0.16937436805497083
    damping_power_W: 0.002456942527989444
    input_power_W: 0.17183970114658068
    rotation_amplitude_deg: 68.70601555703733
    alpha_midstroke_deg: 24.61485249105199
    flip_phase_deg: -20.065260601351874
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.21672890333365652, 0.0]
    - [0.11483906364243114, 0.0]
    - [0.027983939283315856, 0.0]
    - [1.5257176536759642e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.882785272795378e-05}
  stable: true
  collocation_multipliers:
  - [0.21672890333365652, 0.0]
  - [0.11483906364243114, 0.0]
  - [0.027983939283315856, 0.0]
  - [1.5257176536759642e-08, 0.0]
  arclength: 17.19797515037075
  newton_iterations: 5
- parameter: 11.039821658963627
  frequency_hz: 11.039821659
  initial_state: [0.5625151239610673, -1.1320285982713951, 72.80990991844325, -21.585278091668464]
  metrics:
    stroke_amplitude_deg: 72.14381355214616
    mean_lift_N: 0.0434413652276607
    mean_lift_gf: 4.429786443654122
    mean_drag_N: 0.02577352289983587
    lift_to_drag: 1.6855035842980295
    lift_coefficient: 1.2992530048476734
    aero_power_W: 0.17091008303672434
    damping_power_W: 0.002472867683599795
    input_power_W: 0.17338622155888972
    rotation_amplitude_deg: 68.72394017161584
    alpha_midstroke_deg: 24.682329971741847
    flip_phase_deg: -20.11402846237252
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.09285403292230979, 0.09473660797512888]
    - [0.09285403292230979, -0.09473660797512888]
    - [0.013324531875875654, 0.0]
    - [4.588429799956773e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8864466485171283e-05}
  stable: true
  collocation_multipliers:
  - [0.09285403292230979, 0.09473660797512888]
  - [0.09285403292230979, -0.09473660797512888]
  - [0.013324531875875654, 0.0]
  - [4.588429799956773e-08, 0.0]
  arclength: 17.396021690900884
  newton_iterations: 5
- parameter: 11.077862642656337
  frequency_hz: 11.0778626427
  initial_state: [0.5506193030707714, -1.1288383461957823, 73.33813005950599, -17.192362660701285]
  metrics:
    stroke_amplitude_deg: 72.19452086020007
    mean_lift_N: 0.04377252920914283
    mean_lift_gf: 4.463555771761288
    mean_drag_N: 0.025947215425992112
    lift_to_drag: 1.6869836894056294
    lift_coefficient: 1.2983559833334164
    aero_power_W: 0.1729337936558185
    damping_power_W: 0.00249343590689194
    input_power_W: 0.17543910946373875
    rotation_amplitude_deg: 68.74299868001698
    alpha_midstroke_deg: 24.62677002529253
    flip_phase_deg: -20.178607655255107
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.14261910559123103, 0.03796790682306388]
    - [0.14261910559123103, -0.03796790682306388]
    - [0.04944768551616997, 0.0]
    - [9.992834168062691e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.771523786578546e-05}
  stable: true
  collocation_multipliers:
  - [0.14261910559123103, 0.03796790682306388]
  - [0.14261910559123103, -0.03796790682306388]
  - [0.04944768551616997, 0.0]
  - [9.992834168062691e-09, 0.0]
  arclength: 17.653482193590058
  newton_iterations: 5
- parameter: 11.100882759220932
  frequency_hz: 11.1008827592
  initial_state: [0.5430280424119398, -1.1270522100956173, 73.64019175020763, -13.852684852365533]
  metrics:
    stroke_amplitude_deg: 72.21187032955527
    mean_lift_N: 0.0439657162064442
    mean_lift_gf: 4.48325536308976
    mean_drag_N: 0.026057910303190844
    lift_to_drag: 1.6872310824195487
    lift_coefficient: 1.29805921417299
    aero_power_W: 0.17416085632682626
    damping_power_W: 0.0025063183558361353
    input_power_W: 0.17665967711316943
    rotation_amplitude_deg: 68.75585272347375
    alpha_midstroke_deg: 24.616784744559048
    flip_phase_deg: -20.20723233415901
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.1088351896841235, 0.08289625942768582]
    - [0.1088351896841235, -0.08289625942768582]
    - [0.01751242094228382, 0.0]
    - [3.259660147225256e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.244075170681054e-05}
  stable: true
  collocation_multipliers:
  - [0.1088351896841235, 0.08289625942768582]
  - [0.1088351896841235, -0.08289625942768582]
  - [0.01751242094228382, 0.0]
  - [3.259660147225256e-08, 0.0]
  arclength: 17.82083152033802
  newton_iterations: 4
- parameter: 11.132310394498342
  frequency_hz: 11.1323103945
  initial_state: [0.5332076048981921, -1.1255157548112737, 74.06582685952307, -9.743990071853224]
  metrics:
    stroke_amplitude_deg: 72.24934337956786
    mean_lift_N: 0.044233461256323436
    mean_lift_gf: 4.510557759920404
    mean_drag_N: 0.026194907758496647
    lift_to_drag: 1.6886282503505192
    lift_coefficient: 1.2972541611013693
    aero_power_W: 0.17579392594603793
    damping_power_W: 0.0025230304346523617
    input_power_W: 0.1783237250871733
    rotation_amplitude_deg: 68.77286408860691
    alpha_midstroke_deg: 24.62072125734225
    flip_phase_deg: -20.26250603143922
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.07592477716167681, 0.10984110284005644]
    - [0.07592477716167681, -0.10984110284005644]
    - [0.013367694250466574, 0.0]
    - [4.2015229039470425e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.795740852603765e-05}
  stable: true
  collocation_multipliers:
  - [0.07592477716167681, 0.10984110284005644]
  - [0.07592477716167681, -0.10984110284005644]
  - [0.013367694250466574, 0.0]
  - [4.2015229039470425e-08, 0.0]
  arclength: 18.038385645110374
  newton_iterations: 4
- parameter: 11.176908536170037
  frequency_hz: 11.1769085362
  initial_state: [0.5189367407263732, -1.1243093975076583, 74.65595049317805, -3.2022144206919614]
  metrics:
    stroke_amplitude_deg: 72.29119540850321
    mean_lift_N: 0.044603232259495286
    mean_lift_gf: 4.548263908622749
    mean_drag_N: 0.02638972830507788
    lift_to_drag: 1.6901739852665623
    lift_coefficient: 1.2961781507016052
    aero_power_W: 0.1780933008182321
    damping_power_W: 0.0025470588962035485
    input_power_W: 0.18065662977608188
    rotation_amplitude_deg: 68.79459214200972
    alpha_midstroke_deg: 24.60704273677954
    flip_phase_deg: -20.338632415979244
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.29918082943747915, 0.0]
    - [0.10325116175138431, 0.0]
    - [0.09029700010827425, 0.0]
    - [3.948783180540584e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.006069506772633e-05}
  stable: true
  collocation_multipliers:
  - [0.29918082943747915, 0.0]
  - [0.10325116175138431, 0.0]
  - [0.09029700010827425, 0.0]
  - [3.948783180540584e-09, 0.0]
  arclength: 18.321206007314434
  newton_iterations: 6
- parameter: 11.197821794716942
  frequency_hz: 11.1978217947
  initial_state: [0.5121290743195942, -1.1241784816028564, 74.91944094184753, 0.33276026589541846]
  metrics:
    stroke_amplitude_deg: 72.30298724333541
    mean_lift_N: 0.044772389679561646
    mean_lift_gf: 4.565513165001468
    mean_drag_N: 0.026481043443340613
    lift_to_drag: 1.6907335911954366
    lift_coefficient: 1.2958157703268192
    aero_power_W: 0.1791483020866825
    damping_power_W: 0.0025579323354550576
    input_power_W: 0.1817248030919671
    rotation_amplitude_deg: 68.80574064071872
    alpha_midstroke_deg: 24.630723633964678
    flip_phase_deg: -20.366845164767184
    flip_duration: 0.1505
    floquet_multipliers:
    - [0.13197356606293698, 0.054891247564304274]
    - [0.13197356606293698, -0.054891247564304274]
    - [0.034963830651099134, 0.0]
    - [1.4923026081384513e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010218016205598727}
  stable: true
  collocation_multipliers:
  - [0.13197356606293698, 0.054891247564304274]
  - [0.13197356606293698, -0.054891247564304274]
  - [0.034963830651099134, 0.0]
  - [1.4923026081384513e-08, 0.0]
  arclength: 18.46261618841646
  newton_iterations: 6
- parameter: 11.216269024401473
  frequency_hz: 11.2162690244
  initial_state: [0.5055233854011895, -1.1244196584962158, 75.13067598431218, 4.4000106762539115]
  metrics:
    stroke_amplitude_deg: 72.2943606628214
    mean_lift_N: 0.0449118958757491
    mean_lift_gf: 4.57973883800779
    mean_drag_N: 0.02657304701436731
    lift_to_drag: 1.6901296961340746
    lift_coefficient: 1.295890428154434
    aero_power_W: 0.1800962150976544
    damping_power_W: 0.002568499764653212
    input_power_W: 0.18264065693459391
    rotation_amplitude_deg: 68.81894792298756
    alpha_midstroke_deg: 24.672293130947025
    flip_phase_deg: -20.37614503158852
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.1285056088681196, 0.0594709780318542]
    - [0.1285056088681196, -0.0594709780318542]
    - [0.02572414833252068, 0.0]
    - [2.132729517608684e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013172273970905263}
  stable: true
  collocation_multipliers:
  - [0.1285056088681196, 0.0594709780318542]
  - [0.1285056088681196, -0.0594709780318542]
  - [0.02572414833252068, 0.0]
  - [2.132729517608684e-08, 0.0]
  arclength: 18.60402636951849
  newton_iterations: 4
- parameter: 11.24267574525976
  frequency_hz: 11.2426757453
  initial_state: [0.4972375976216443, -1.1251537774310145, 75.47390968235527, 8.575775399198509]
  metrics:
    stroke_amplitude_deg: 72.3180352979057
    mean_lift_N: 0.04512561555364138
    mean_lift_gf: 4.601532180065708
    mean_drag_N: 0.026678165059704106
    lift_to_drag: 1.691481233909941
    lift_coefficient: 1.2950993997266924
    aero_power_W: 0.1813974716836506
    damping_power_W: 0.0025817741452137046
    input_power_W: 0.1839860613346873
    rotation_amplitude_deg: 68.8271892366947
    alpha_midstroke_deg: 24.669088033561287
    flip_phase_deg: -20.425459485171412
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.21290724862315316, 0.0]
    - [0.10877465637608533, 0.0]
    - [0.04463686250115077, 0.0]
    - [1.028265186008048e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.704359870281933e-05}
  stable: true
  collocation_multipliers:
  - [0.21290724862315316, 0.0]
  - [0.10877465637608533, 0.0]
  - [0.04463686250115077, 0.0]
  - [1.028265186008048e-08, 0.0]
  arclength: 18.787859604951127
  newton_iterations: 4
- parameter: 11.276996501985252
  frequency_hz: 11.276996502
  initial_state: [0.48581625265917766, -1.1271802708981324, 75.88292705616675, 15.525101036586932]
  metrics:
    stroke_amplitude_deg: 72.32150176203865
    mean_lift_N: 0.04539044507774363
    mean_lift_gf: 4.628537276005938
    mean_drag_N: 0.02682548536197686
    lift_to_drag: 1.692064261475814
    lift_coefficient: 1.2946585671350432
    aero_power_W: 0.1830789293125623
    damping_power_W: 0.0025996443948220686
    input_power_W: 0.18567430212506314
    rotation_amplitude_deg: 68.84792414630219
    alpha_midstroke_deg: 24.583753579263156
    flip_phase_deg: -20.46423907975034
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.14007206955059465, 0.03776870013899519]
    - [0.14007206955059465, -0.03776870013899519]
    - [0.0727547765682349, 0.0]
    - [6.839255331355407e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.300578094195483e-05}
  stable: true
  collocation_multipliers:
  - [0.14007206955059465, 0.03776870013899519]
  - [0.14007206955059465, -0.03776870013899519]
  - [0.0727547765682349, 0.0]
  - [6.839255331355407e-09, 0.0]
  arclength: 19.026842811013555
  newton_iterations: 4
- parameter: 11.322975818070267
  frequency_hz: 11.3229758181
  initial_state: [0.4705302901467746, -1.1315927462665782, 76.43098869802982, 25.081630550151214]
  metrics:
    stroke_amplitude_deg: 72.32503214475793
    mean_lift_N: 0.045737141634677334
    mean_lift_gf: 4.6638904860148305
    mean_drag_N: 0.027015389709352897
    lift_to_drag: 1.6930032150838397
    lift_coefficient: 1.293847707079723
    aero_power_W: 0.1852868074645394
    damping_power_W: 0.0026231759902050626
    input_power_W: 0.1879102277264355
    rotation_amplitude_deg: 68.86723086742472
    alpha_midstroke_deg: 24.63461785038425
    flip_phase_deg: -20.5251917318244
    flip_duration: 0.151
    floquet_multipliers:
    - [0.11909765818017598, 0.0727049388675107]
    - [0.11909765818017598, -0.0727049388675107]
    - [0.04103974830502113, 0.0]
    - [1.4239449187342395e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2999382417667793e-06}
  stable: true
  collocation_multipliers:
  - [0.11909765818017598, 0.0727049388675107]
  - [0.11909765818017598, -0.0727049388675107]
  - [0.04103974830502113, 0.0]
  - [1.4239449187342395e-08, 0.0]
  arclength: 19.337520978894712
  newton_iterations: 6
- parameter: 11.36899542708831
  frequency_hz: 11.3689954271
  initial_state: [0.45513389435136736, -1.138054180919563, 77.02203323093872, 32.471727452910294]
  metrics:
    stroke_amplitude_deg: 72.31817705462663
    mean_lift_N: 0.04607458416031917
    mean_lift_gf: 4.69830004744935
    mean_drag_N: 0.027200973025734956
    lift_to_drag: 1.693857940917327
    lift_coefficient: 1.293108216842692
    aero_power_W: 0.18744356523347713
    damping_power_W: 0.0026464443681936665
    input_power_W: 0.19009258666810364
    rotation_amplitude_deg: 68.88905119652205
    alpha_midstroke_deg: 24.589248086021602
    flip_phase_deg: -20.581891088275228
    flip_duration: 0.151
    floquet_multipliers:
    - [0.2951154592826325, 0.0]
    - [0.09133784496473121, 0.0]
    - [0.04903010313274389, 0.0]
    - [8.272398166906065e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3556901286928404e-05}
  stable: true
  collocation_multipliers:
  - [0.2951154592826325, 0.0]
  - [0.09133784496473121, 0.0]
  - [0.04903010313274389, 0.0]
  - [8.272398166906065e-09, 0.0]
  arclength: 19.64819914677587
  newton_iterations: 5
- parameter: 11.398085472188002
  frequency_hz: 11.3980854722
  initial_state: [0.4452677784585397, -1.1425012100485572, 77.55191819902484, 28.590225577002705]
  metrics:
    stroke_amplitude_deg: 72.30511058194799
    mean_lift_N: 0.04628126467779285
    mean_lift_gf: 4.719375594906809
    mean_drag_N: 0.027317746012738543
    lift_to_drag: 1.6941831385434005
    lift_coefficient: 1.2927542704773132
    aero_power_W: 0.18877400366091354
    damping_power_W: 0.002660829339183892
    input_power_W: 0.19143497492939762
    rotation_amplitude_deg: 68.90118542376577
    alpha_midstroke_deg: 24.597689371993294
    flip_phase_deg: -20.611118319729684
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.31137043090301736, 0.0]
    - [0.08764045977317349, 0.0]
    - [0.08721743153755036, 0.0]
    - [4.837010222452599e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.413969168420678e-07}
  stable: true
  collocation_multipliers:
  - [0.31137043090301736, 0.0]
  - [0.08764045977317349, 0.0]
  - [0.08721743153755036, 0.0]
  - [4.837010222452599e-09, 0.0]
  arclength: 19.850139955898623
  newton_iterations: 5
- parameter: 11.437254262707201
  frequency_hz: 11.4372542627
  initial_state: [0.431632790485176, -1.14664304616906, 78.46047985931251, 10.999468072016068]
  metrics:
    stroke_amplitude_deg: 72.27493288850484
    mean_lift_N: 0.046549061408663536
    mean_lift_gf: 4.746683261731941
    mean_drag_N: 0.027474737622442853
    lift_to_drag: 1.6942495338204702
    lift_coefficient: 1.2924226288289689
    aero_power_W: 0.1905394033170228
    damping_power_W: 0.002680616024831296
    input_power_W: 0.19319835030678562
    rotation_amplitude_deg: 68.9192135496052
    alpha_midstroke_deg: 24.649879485198475
    flip_phase_deg: -20.645435390647027
    flip_duration: 0.15150000000000002
    floquet_multipliers:
    - [0.08984665246806181, 0.0878538364494621]
    - [0.08984665246806181, -0.0878538364494621]
    - [0.003855711212019007, 0.0]
    - [1.9033948587085872e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011215952431304187}
  stable: true
  collocation_multipliers:
  - [0.08984665246806181, 0.0878538364494621]
  - [0.08984665246806181, -0.0878538364494621]
  - [0.003855711212019007, 0.0]
  - [1.9033948587085872e-07, 0.0]
  arclength: 20.1126630077582
  newton_iterations: 5
- parameter: 11.462387901333916
  frequency_hz: 11.4623879013
  initial_state: [0.4234538719577222, -1.1471700311672173, 79.04540994742982, -1.4034911867997732]
  metrics:
    stroke_amplitude_deg: 72.27447166691276
    mean_lift_N: 0.04672796927495794
    mean_lift_gf: 4.76492678692091
    mean_drag_N: 0.027561999034657367
    lift_to_drag: 1.695376638545
    lift_coefficient: 1.291723095695083
    aero_power_W: 0.1916378364415616
    damping_power_W: 0.0026921648613159313
    input_power_W: 0.19434835261335104
    rotation_amplitude_deg: 68.92782829900483
    alpha_midstroke_deg: 24.625488824478147
    flip_phase_deg: -20.686851120161712
    flip_duration: 0.15150000000000002
    floquet_multipliers:
    - [0.24776206150050611, 0.0]
    - [0.09876382259602667, 0.0]
    - [0.02520655988655498, 0.0]
    - [1.9571641890746792e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.442483163218743e-05}
  stable: true
  collocation_multipliers:
  - [0.24776206150050611, 0.0]
  - [0.09876382259602667, 0.0]
  - [0.02520655988655498, 0.0]
  - [1.9571641890746792e-08, 0.0]
  arclength: 20.283302991466925
  newton_iterations: 5
- parameter: 11.493339005887584
  frequency_hz: 11.4933390059
  initial_state: [0.41243515455582397, -1.1454942020555121, 79.78426071665174, -20.035350778076165]
  metrics:
    stroke_amplitude_deg: 72.24179815303997
    mean_lift_N: 0.046929144634174
    mean_lift_gf: 4.785440964465337
    mean_drag_N: 0.02768243813136243
    lift_to_drag: 1.6952677510369392
    lift_coefficient: 1.291474041701845
    aero_power_W: 0.19298430289134094
    damping_power_W: 0.002707627799446247
    input_power_W: 0.19569263289451044
    rotation_amplitude_deg: 68.94082711921034
    alpha_midstroke_deg: 24.607934160829476
    flip_phase_deg: -20.712798910597645
    flip_duration: 0.15175000000000002
    floquet_multipliers:
    - [0.2590881933012279, 0.0]
    - [0.09741050813731511, 0.0]
    - [0.02669652909363236, 0.0]
    - [1.844582197864184e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.5882992265372315e-06}
  stable: true
  collocation_multipliers:
  - [0.2590881933012279, 0.0]
  - [0.09741050813731511, 0.0]
  - [0.02669652909363236, 0.0]
  - [1.844582197864184e-08, 0.0]
  arclength: 20.50513497028827
  newton_iterations: 4
- parameter: 11.536177795174899
  frequency_hz: 11.5361777952
  initial_state: [0.3974327463055063, -1.1395006410396826, 80.57045367446699, -35.505217572986076]
  metrics:
    stroke_amplitude_deg: 72.19826211450636
    mean_lift_N: 0.047205233137545516
    mean_lift_gf: 4.813594156775812
    mean_drag_N: 0.027839500466837912
    lift_to_drag: 1.695620695269868
    lift_coefficient: 1.2909973444624414
    aero_power_W: 0.19478202956661214
    damping_power_W: 0.0027277990107001
    input_power_W: 0.19751576752861602
    rotation_amplitude_deg: 68.95735865565393
    alpha_midstroke_deg: 24.61859229549255
    flip_phase_deg: -20.751436905370372
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.19192276652064494, 0.0]
    - [0.11519743464216983, 0.0]
    - [0.022560160330185416, 0.0]
    - [2.524358484322747e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.0068238997268123e-05}
  stable: true
  collocation_multipliers:
  - [0.19192276652064494, 0.0]
  - [0.11519743464216983, 0.0]
  - [0.022560160330185416, 0.0]
  - [2.524358484322747e-08, 0.0]
  arclength: 20.793516542756016
  newton_iterations: 5
- parameter: 11.562493277314742
  frequency_hz: 11.5624932773
  initial_state: [0.3881558081218416, -1.1348989977854906, 80.86796460908985, -36.06347697771056]
  metrics:
    stroke_amplitude_deg: 72.16782175055842
    mean_lift_N: 0.04736985666441088
    mean_lift_gf: 4.830381084714034
    mean_drag_N: 0.02793407072281575
    lift_to_drag: 1.6957734923224255
    lift_coefficient: 1.2906974767011423
    aero_power_W: 0.19586496200140738
    damping_power_W: 0.002740234118100853
    input_power_W: 0.19861161211353945
    rotation_amplitude_deg: 68.9678215292907
    alpha_midstroke_deg: 24.581359920286705
    flip_phase_deg: -20.77526329740456
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.14214804601143655, 0.022409642835258793]
    - [0.14214804601143655, -0.022409642835258793]
    - [0.04038639768386747, 0.0]
    - [1.530935545951427e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.230422412336014e-05}
  stable: true
  collocation_multipliers:
  - [0.14214804601143655, 0.022409642835258793]
  - [0.14214804601143655, -0.022409642835258793]
  - [0.04038639768386747, 0.0]
  - [1.530935545951427e-08, 0.0]
  arclength: 20.980964564860052
  newton_iterations: 4
- parameter: 11.59668262062414
  frequency_hz: 11.5966826206
  initial_state: [0.3758439207049675, -1.129157194586158, 81.12055719894938, -30.453262292931043]
  metrics:
    stroke_amplitude_deg: 72.11650632456514
    mean_lift_N: 0.047573983396402994
    mean_lift_gf: 4.85119621852549
    mean_drag_N: 0.02805794587283145
    lift_to_drag: 1.6955618779801322
    lift_coefficient: 1.290461898704396
    aero_power_W: 0.19724673874937498
    damping_power_W: 0.0027567199900648313
    input_power_W: 0.19999175131070768
    rotation_amplitude_deg: 68.98413769722167
    alpha_midstroke_deg: 24.63510789269876
    flip_phase_deg: -20.799793387977598
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.3209465150138581, 0.0]
    - [0.08838923609082144, 0.0]
    - [0.02983700695748392, 0.0]
    - [1.53031355581827e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.85395580338156e-05}
  stable: true
  collocation_multipliers:
  - [0.3209465150138581, 0.0]
  - [0.08838923609082144, 0.0]
  - [0.02983700695748392, 0.0]
  - [1.53031355581827e-08, 0.0]
  arclength: 21.2246469935953
  newton_iterations: 4
- parameter: 11.619333089856271
  frequency_hz: 11.6193330899
  initial_state: [0.3678856641839614, -1.126066591429588, 81.28702176956638, -26.456960308765623]
  metrics:
    stroke_amplitude_deg: 72.08551988639938
    mean_lift_N: 0.047709103210635706
    mean_lift_gf: 4.8649746050522555
    mean_drag_N: 0.028135340283752426
    lift_to_drag: 1.6957002378317323
    lift_coefficient: 1.2901949893423499
    aero_power_W: 0.19813378632658302
    damping_power_W: 0.0027669949790160527
    input_power_W: 0.20089641187537416
    rotation_amplitude_deg: 68.98958708583274
    alpha_midstroke_deg: 24.617348927980967
    flip_phase_deg: -20.819508858357885
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.24120141934903722, 0.0]
    - [0.09801794398018862, 0.0]
    - [0.0770894171168807, 0.0]
    - [6.819082787031291e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.1749667821947544e-05}
  stable: true
  collocation_multipliers:
  - [0.24120141934903722, 0.0]
  - [0.09801794398018862, 0.0]
  - [0.0770894171168807, 0.0]
  - [6.819082787031291e-09, 0.0]
  arclength: 21.38304057227321
  newton_iterations: 4
- parameter: 11.648844660190829
  frequency_hz: 11.6488446602
  initial_state: [0.3573386265514795, -1.1226364597625103, 81.49289389073311, -20.755991647349912]
  metrics:
    stroke_amplitude_deg: 72.03774867293728
    mean_lift_N: 0.04787837694534177
    mean_lift_gf: 4.882235722223366
    mean_drag_N: 0.028235919963307085
    lift_to_drag: 1.695654932000101
    lift_coefficient: 1.2899296321186706
    aero_power_W: 0.19927083102393478
    damping_power_W: 0.002780672489911368
    input_power_W: 0.20204650285707765
    rotation_amplitude_deg: 69.00218493456975
    alpha_midstroke_deg: 24.6628553183164
    flip_phase_deg: -20.84269779413919
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.15462572834052124, 0.0]
    - [0.13933398291844715, 0.0]
    - [0.03404856863915948, 0.0]
    - [1.648441337704883e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.475002881904778e-05}
  stable: true
  collocation_multipliers:
  - [0.15462572834052124, 0.0]
  - [0.13933398291844715, 0.0]
  - [0.03404856863915948, 0.0]
  - [1.648441337704883e-08, 0.0]
  arclength: 21.588952224554493
  newton_iterations: 5
- parameter: 11.687670302349627
  frequency_hz: 11.6876703023
  initial_state: [0.34368270346133484, -1.1195928771456423, 81.76864406399731, -13.012350625555989]
  metrics:
    stroke_amplitude_deg: 71.97818485900869
    mean_lift_N: 0.04809878288542674
    mean_lift_gf: 4.904710873277494
    mean_drag_N: 0.028360085417286553
    lift_to_drag: 1.6960027509687505
    lift_coefficient: 1.2894038808814963
    aero_power_W: 0.20073029623154537
    damping_power_W: 0.0027982957227548786
    input_power_W: 0.20353993539268248
    rotation_amplitude_deg: 69.01588495465852
    alpha_midstroke_deg: 24.592278820624056
    flip_phase_deg: -20.880742181788325
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.08938344968232739, 0.08156842984168407]
    - [0.08938344968232739, -0.08156842984168407]
    - [0.002058156364360954, 0.0]
    - [4.473789179261652e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.573077519329652e-05}
  stable: true
  collocation_multipliers:
  - [0.08938344968232739, 0.08156842984168407]
  - [0.08938344968232739, -0.08156842984168407]
  - [0.002058156364360954, 0.0]
  - [4.473789179261652e-07, 0.0]
  arclength: 21.85663737252016
  newton_iterations: 5
- parameter: 11.71282708013686
  frequency_hz: 11.7128270801
  initial_state: [0.33427636240417685, -1.1181396237725305, 81.90160382473775, -6.613241697801408]
  metrics:
    stroke_amplitude_deg: 71.91396942268109
    mean_lift_N: 0.04822332132078303
    mean_lift_gf: 4.917410259444666
    mean_drag_N: 0.028449553331370045
    lift_to_drag: 1.6950466940234643
    lift_coefficient: 1.2894951235104404
    aero_power_W: 0.20164421504720922
    damping_power_W: 0.002810387293196793
    input_power_W: 0.20442846510263887
    rotation_amplitude_deg: 69.02427080500189
    alpha_midstroke_deg: 24.59588161482984
    flip_phase_deg: -20.885280314260555
    flip_duration: 0.15325
    floquet_multipliers:
    - [0.2848554350922743, 0.0]
    - [0.09229908117473273, 0.0]
    - [0.022527170617098573, 0.0]
    - [2.3901856721764485e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012785517786880135}
  stable: true
  collocation_multipliers:
  - [0.2848554350922743, 0.0]
  - [0.09229908117473273, 0.0]
  - [0.022527170617098573, 0.0]
  - [2.3901856721764485e-08, 0.0]
  arclength: 22.030632718697845
  newton_iterations: 5
- parameter: 11.746582596121963
  frequency_hz: 11.7465825961
  initial_state: [0.3227522843431597, -1.1177345233005562, 82.14569284193624, 0.5085238600532539]
  metrics:
    stroke_amplitude_deg: 71.86524669999295
    mean_lift_N: 0.04841220786129071
    mean_lift_gf: 4.936671326221565
    mean_drag_N: 0.02854650713454899
    lift_to_drag: 1.6959065301092076
    lift_coefficient: 1.2888623737947946
    aero_power_W: 0.2028448712801309
    damping_power_W: 0.0028246968357337806
    input_power_W: 0.20568789028178464
    rotation_amplitude_deg: 69.0349549711961
    alpha_midstroke_deg: 24.57544227221074
    flip_phase_deg: -20.923893823536986
    flip_duration: 0.15325
    floquet_multipliers:
    - [0.2189682880613654, 0.0]
    - [0.10351583662304972, 0.0]
    - [0.017083390288888868, 0.0]
    - [3.650211622915202e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.907751396960521e-05}
  stable: true
  collocation_multipliers:
  - [0.2189682880613654, 0.0]
  - [0.10351583662304972, 0.0]
  - [0.017083390288888868, 0.0]
  - [3.650211622915202e-08, 0.0]
  arclength: 22.256826668728834
  newton_iterations: 5
- parameter: 11.78940035325099
  frequency_hz: 11.7894003533
  initial_state: [0.3073984995987335, -1.1190443533406504, 82.39794074922905, 11.615486553878352]
  metrics:
    stroke_amplitude_deg: 71.77098895370915
    mean_lift_N: 0.04862361652113034
    mean_lift_gf: 4.958229010021806
    mean_drag_N: 0.028676434537278684
    lift_to_drag: 1.6955949128864258
    lift_coefficient: 1.2884825331831882
    aero_power_W: 0.20431416082328363
    damping_power_W: 0.0028440853911334434
    input_power_W: 0.20717551910301074
    rotation_amplitude_deg: 69.05049887984578
    alpha_midstroke_deg: 24.635011037242922
    flip_phase_deg: -20.956403176607086
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.23132086348403175, 0.0]
    - [0.10071506661255883, 0.0]
    - [0.008644590500276852, 0.0]
    - [7.153002879774667e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.337321257092685e-05}
  stable: true
  collocation_multipliers:
  - [0.23132086348403175, 0.0]
  - [0.10071506661255883, 0.0]
  - [0.008644590500276852, 0.0]
  - [7.153002879774667e-08, 0.0]
  arclength: 22.55087880376912
  newton_iterations: 5
- parameter: 11.814944135565879
  frequency_hz: 11.8149441356
  initial_state: [0.2978465237444183, -1.12124304001746, 82.51645748165387, 19.531599213373454]
  metrics:
    stroke_amplitude_deg: 71.69679385700759
    mean_lift_N: 0.04873285776469869
    mean_lift_gf: 4.969368516741057
    mean_drag_N: 0.02875784228450569
    lift_to_drag: 1.694593679267629
    lift_coefficient: 1.2884620614699107
    aero_power_W: 0.2051637039158452
    damping_power_W: 0.0028566288271315585
    input_power_W: 0.2079999517853618
    rotation_amplitude_deg: 69.05911532861512
    alpha_midstroke_deg: 24.66363931810224
    flip_phase_deg: -20.967940482150045
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.0478762007865902, 0.0704323866106168]
    - [0.0478762007865902, -0.0704323866106168]
    - [0.001884407840694395, 0.0]
    - [1.109609061908274e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.798539586204378e-05}
  stable: true
  collocation_multipliers:
  - [0.0478762007865902, 0.0704323866106168]
  - [0.0478762007865902, -0.0704323866106168]
  - [0.001884407840694395, 0.0]
  - [1.109609061908274e-06, 0.0]
  arclength: 22.742012691545305
  newton_iterations: 4
- parameter: 11.855936854877866
  frequency_hz: 11.8559368549
  initial_state: [0.2831491630213929, -1.1264607452263018, 82.74775166970095, 31.428433607057595]
  metrics:
    stroke_amplitude_deg: 71.59866088384878
    mean_lift_N: 0.048918537246381344
    mean_lift_gf: 4.988302554529971
    mean_drag_N: 0.02887185996115372
    lift_to_drag: 1.6943327278602718
    lift_coefficient: 1.2879662382041501
    aero_power_W: 0.2064868625783035
    damping_power_W: 0.0028753087806480367
    input_power_W: 0.20934675929055863
    rotation_amplitude_deg: 69.0730062899642
    alpha_midstroke_deg: 24.590804609485694
    flip_phase_deg: -21.006543450239025
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.33291441757555085, 0.0]
    - [0.09196493847471507, 0.0]
    - [0.020341473761706943, 0.0]
    - [2.5502502733763582e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.361980880501316e-05}
  stable: true
  collocation_multipliers:
  - [0.33291441757555085, 0.0]
  - [0.09196493847471507, 0.0]
  - [0.020341473761706943, 0.0]
  - [2.5502502733763582e-08, 0.0]
  arclength: 22.990486745654348
  newton_iterations: 6
- parameter: 11.893848419376733
  frequency_hz: 11.8938484194
  initial_state: [0.2698111538275096, -1.1333002430698258, 82.96254933151823, 42.7960255511612]
  metrics:
    stroke_amplitude_deg: 71.50867035852448
    mean_lift_N: 0.04908679719789018
    mean_lift_gf: 5.0054602945848155
    mean_drag_N: 0.028970230631299367
    lift_to_drag: 1.6943875187813286
    lift_coefficient: 1.2874046195872446
    aero_power_W: 0.20766116242445218
    damping_power_W: 0.002892040117191675
    input_power_W: 0.21055752271491898
    rotation_amplitude_deg: 69.0832306279941
    alpha_midstroke_deg: 24.622590277392135
    flip_phase_deg: -21.04527942744787
    flip_duration: 0.15375000000000003
    floquet_multipliers:
    - [0.08638170546933792, 0.06245600195554431]
    - [0.08638170546933792, -0.06245600195554431]
    - [4.7629025328907836e-05, 0.0]
    - [2.9450223223506493e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0517781646672467e-05}
  stable: true
  collocation_multipliers:
  - [0.08638170546933792, 0.06245600195554431]
  - [0.08638170546933792, -0.06245600195554431]
  - [4.7629025328907836e-05, 0.0]
  - [2.9450223223506493e-05, 0.0]
  arclength: 23.23896079976339
  newton_iterations: 6
- parameter: 11.930157495342739
  frequency_hz: 11.9301574953
  initial_state: [0.25681699862051033, -1.1418736111906271, 83.29915793020524, 46.983240158368545]
  metrics:
    stroke_amplitude_deg: 71.41156466220592
    mean_lift_N: 0.04923311505448406
    mean_lift_gf: 5.020380563646511
    mean_drag_N: 0.029060063454103408
    lift_to_drag: 1.6941847058331914
    lift_coefficient: 1.286887062120832
    aero_power_W: 0.20874165647548337
    damping_power_W: 0.0029087747092779253
    input_power_W: 0.21166193724386057
    rotation_amplitude_deg: 69.09525309868073
    alpha_midstroke_deg: 24.659347726288065
    flip_phase_deg: -21.085761040523504
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.26412881821536416, 0.0]
    - [0.10140797323228386, 0.0]
    - [0.001559982253156339, 0.0]
    - [4.1076515791653303e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.436054894466385e-05}
  stable: true
  collocation_multipliers:
  - [0.26412881821536416, 0.0]
  - [0.10140797323228386, 0.0]
  - [0.001559982253156339, 0.0]
  - [4.1076515791653303e-07, 0.0]
  arclength: 23.487434853872433
  newton_iterations: 5
- parameter: 11.976586142929479
  frequency_hz: 11.9765861429
  initial_state: [0.2398389011452039, -1.1511217796191104, 84.24646428776235, 21.7246860682973]
  metrics:
    stroke_amplitude_deg: 71.27345263635047
    mean_lift_N: 0.04939519603809567
    mean_lift_gf: 5.036908224326928
    mean_drag_N: 0.029168219886746647
    lift_to_drag: 1.693459396215663
    lift_coefficient: 1.2861025655103537
    aero_power_W: 0.21006850438914754
    damping_power_W: 0.002931818798724937
    input_power_W: 0.21299839679538962
    rotation_amplitude_deg: 69.11403240690872
    alpha_midstroke_deg: 24.588296584316495
    flip_phase_deg: -21.150269458198114
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.08316404998611626, 0.04124989341298578]
    - [0.08316404998611626, -0.04124989341298578]
    - [0.00019359997208790128, 0.0]
    - [1.0286331383595472e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.044164237078688e-06}
  stable: true
  collocation_multipliers:
  - [0.08316404998611626, 0.04124989341298578]
  - [0.08316404998611626, -0.04124989341298578]
  - [0.00019359997208790128, 0.0]
  - [1.0286331383595472e-05, 0.0]
  arclength: 23.810451124214186
  newton_iterations: 5
- parameter: 12.006020794838864
  frequency_hz: 12.0060207948
  initial_state: [0.22906331457713744, -1.1524357014129671, 84.98466032720128, -5.304646802656691]
  metrics:
    stroke_amplitude_deg: 71.18777478782953
    mean_lift_N: 0.04949375767957496
    mean_lift_gf: 5.046958714706343
    mean_drag_N: 0.02922800412274846
    lift_to_drag: 1.69336768503647
    lift_coefficient: 1.2854464249180693
    aero_power_W: 0.21087280865024835
    damping_power_W: 0.002946272833662945
    input_power_W: 0.21382775654552924
    rotation_amplitude_deg: 69.12140316793936
    alpha_midstroke_deg: 24.594223204304065
    flip_phase_deg: -21.2013008460491
    flip_duration: 0.15325
    floquet_multipliers:
    - [0.2870362392926611, 0.0]
    - [0.09765071642403292, 0.0]
    - [0.00503546257317784, 0.0]
    - [1.1732106527058443e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.057032519114752e-05}
  stable: true
  collocation_multipliers:
  - [0.2870362392926611, 0.0]
  - [0.09765071642403292, 0.0]
  - [0.00503546257317784, 0.0]
  - [1.1732106527058443e-07, 0.0]
  arclength: 24.020411699936325
  newton_iterations: 5
- parameter: 12.04120068363668
  frequency_hz: 12.0412006836
  initial_state: [0.2158528275943994, -1.1478745367747798, 85.80894793285381, -38.8199070938897]
  metrics:
    stroke_amplitude_deg: 71.0785189976691
    mean_lift_N: 0.04958830067604551
    mean_lift_gf: 5.056599417338797
    mean_drag_N: 0.029289303591902106
    lift_to_drag: 1.6930515442420988
    lift_coefficient: 1.284326570474881
    aero_power_W: 0.21182022340139345
    damping_power_W: 0.0029664143626339096
    input_power_W: 0.21478226753175
    rotation_amplitude_deg: 69.13727852748359
    alpha_midstroke_deg: 24.60316918547305
    flip_phase_deg: -21.29200955415774
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.5496432187405427, 0.0]
    - [0.102385700080309, 0.0]
    - [0.04541155603921841, 0.0]
    - [7.382910114190269e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.0347267619323573e-05}
  stable: true
  collocation_multipliers:
  - [0.5496432187405427, 0.0]
  - [0.102385700080309, 0.0]
  - [0.04541155603921841, 0.0]
  - [7.382910114190269e-09, 0.0]
  arclength: 24.293360448375108
  newton_iterations: 5
- parameter: 12.063808114011886
  frequency_hz: 12.063808114
  initial_state: [0.20736363525445506, -1.1421381295634665, 86.15373387014867, -51.47403244931112]
  metrics:
    stroke_amplitude_deg: 71.01085406959263
    mean_lift_N: 0.049645508349016654
    mean_lift_gf: 5.062432976502338
    mean_drag_N: 0.029320972214637114
    lift_to_drag: 1.6931740184329043
    lift_coefficient: 1.2834360078184628
    aero_power_W: 0.212408294547476
    damping_power_W: 0.0029793820545428815
    input_power_W: 0.2153911229296423
    rotation_amplitude_deg: 69.1466952021169
    alpha_midstroke_deg: 24.585656070316194
    flip_phase_deg: -21.362243548389593
    flip_duration: 0.15225
    floquet_multipliers:
    - [0.16984171588358316, 0.0]
    - [0.08301252710589031, 0.0]
    - [0.02862691487908902, 0.0]
    - [4.9595309150281635e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.60003233955735e-05}
  stable: true
  collocation_multipliers:
  - [0.16984171588358316, 0.0]
  - [0.08301252710589031, 0.0]
  - [0.02862691487908902, 0.0]
  - [4.9595309150281635e-08, 0.0]
  arclength: 24.470777134860317
  newton_iterations: 6
- parameter: 12.083986803032024
  frequency_hz: 12.083986803
  initial_state: [0.19966861701765196, -1.1356294894707628, 86.28417831911146, -54.2206234403726]
  metrics:
    stroke_amplitude_deg: 70.95188680362473
    mean_lift_N: 0.049682452579231956
    mean_lift_gf: 5.066200239554991
    mean_drag_N: 0.029339388704378914
    lift_to_drag: 1.6933704065830395
    lift_coefficient: 1.2822337834376076
    aero_power_W: 0.2129493531794714
    damping_power_W: 0.0029934668845371095
    input_power_W: 0.21593914078057413
    rotation_amplitude_deg: 69.15896357201514
    alpha_midstroke_deg: 24.641127739667734
    flip_phase_deg: -21.457889244329497
    flip_duration: 0.15150000000000002
    floquet_multipliers:
    - [0.2518691587549495, 0.0]
    - [0.08665611241162922, 0.02489320879909078]
    - [0.08665611241162922, -0.02489320879909078]
    - [9.96622136162832e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.7038520302827212e-05}
  stable: true
  collocation_multipliers:
  - [0.2518691587549495, 0.0]
  - [0.08665611241162922, 0.02489320879909078]
  - [0.08665611241162922, -0.02489320879909078]
  - [9.96622136162832e-09, 0.0]
  arclength: 24.648193821345526
  newton_iterations: 5
- parameter: 12.314628495462795
  frequency_hz: 12.3146284955
  initial_state: [0.11536211372545489, -1.103170055283649, 85.8147875024243, 13.692205600687682]
  metrics:
    stroke_amplitude_deg: 69.93958943427626
    mean_lift_N: 0.049831007925169854
    mean_lift_gf: 5.081348669032733
    mean_drag_N: 0.0294648544228374
    lift_to_drag: 1.6912015654334
    lift_coefficient: 1.2744519213264835
    aero_power_W: 0.2170564733013593
    damping_power_W: 0.0031109609247143167
    input_power_W: 0.22015470542243804
    rotation_amplitude_deg: 69.24732359746366
    alpha_midstroke_deg: 24.651037377955397
    flip_phase_deg: -22.38079668743
    flip_duration: 0.15175000000000002
    floquet_multipliers:
    - [0.19764722469519988, 0.0]
    - [0.1265085310289438, 0.0]
    - [0.08618754809144338, 0.0]
    - [1.4399029845410996e-08, 0.0]
    stable: true
    periodicity_residual: 0.001656473866451686
  verification: {status: verified, energy_balance_error: -5.7817540675116046e-05}
  stable: true
  collocation_multipliers:
  - [0.2550583524337082, 0.0]
  - [0.18530492196504034, 0.0]
  - [0.10954663514766357, 0.0]
  - [6.137893748814349e-09, 0.0]
  arclength: 24.8788355137763
  newton_iterations: 3
- parameter: 12.36512196160305
  frequency_hz: 12.3651219616
  initial_state: [0.0979519097276905, -1.108303153266133, 85.739474324414, 29.644811251764132]
  metrics:
    stroke_amplitude_deg: 69.67224120537935
    mean_lift_N: 0.049902499674673736
    mean_lift_gf: 5.08863879863906
    mean_drag_N: 0.029556228351332522
    lift_to_drag: 1.6883920059584976
    lift_coefficient: 1.2756117202404076
    aero_power_W: 0.21756845076193468
    damping_power_W: 0.0031221685314275997
    input_power_W: 0.22067836562950555
    rotation_amplitude_deg: 69.24745889617601
    alpha_midstroke_deg: 24.699664338861012
    flip_phase_deg: -22.326449208855234
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.14764141181075485, 0.035275023831712236]
    - [0.14764141181075485, -0.035275023831712236]
    - [0.022282205144393503, 0.0]
    - [6.547455908053956e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.552725488870324e-05}
  stable: true
  collocation_multipliers:
  - [0.14764141181075485, 0.035275023831712236]
  - [0.14764141181075485, -0.035275023831712236]
  - [0.022282205144393503, 0.0]
  - [6.547455908053956e-08, 0.0]
  arclength: 25.1786697139363
  newton_iterations: 6
- parameter: 12.41516322897988
  frequency_hz: 12.415163229
  initial_state: [0.08090574846775199, -1.1172252825557627, 85.65912345590436, 46.493339344587476]
  metrics:
    stroke_amplitude_deg: 69.4032173165437
    mean_lift_N: 0.04996148236370071
    mean_lift_gf: 5.094653359067644
    mean_drag_N: 0.02963904144051635
    lift_to_drag: 1.685664580751378
    lift_coefficient: 1.276685165286349
    aero_power_W: 0.21799449541338953
    damping_power_W: 0.003133149713295075
    input_power_W: 0.22112104262622606
    rotation_amplitude_deg: 69.24843271543799
    alpha_midstroke_deg: 24.642524662762
    flip_phase_deg: -22.272906933960332
    flip_duration: 0.1555
    floquet_multipliers:
    - [0.15139992656015022, 0.030460380756317188]
    - [0.15139992656015022, -0.030460380756317188]
    - [0.030382757902482932, 0.0]
    - [4.877957350336852e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.9859213669239254e-05}
  stable: true
  collocation_multipliers:
  - [0.15139992656015022, 0.030460380756317188]
  - [0.15139992656015022, -0.030460380756317188]
  - [0.030382757902482932, 0.0]
  - [4.877957350336852e-08, 0.0]
  arclength: 25.478503914096304
  newton_iterations: 5
- parameter: 12.446285541308796
  frequency_hz: 12.4462855413
  initial_state: [0.07024089132943932, -1.1250614201542497, 85.59058947367284, 57.85032817556732]
  metrics:
    stroke_amplitude_deg: 69.22437740085815
    mean_lift_N: 0.04998413996279259
    mean_lift_gf: 5.096963791181759
    mean_drag_N: 0.029689844573370316
    lift_to_drag: 1.6835433354752156
    lift_coefficient: 1.2774595509474922
    aero_power_W: 0.21820354558261956
    damping_power_W: 0.003140204128078996
    input_power_W: 0.22132234784514648
    rotation_amplitude_deg: 69.25097127914461
    alpha_midstroke_deg: 24.674760588984615
    flip_phase_deg: -22.234015043107853
    flip_duration: 0.1565
    floquet_multipliers:
    - [0.2027532314574097, 0.0]
    - [0.12318280083496667, 0.0]
    - [0.109350425556416, 0.0]
    - [1.3907472457871662e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.669997521917462e-05}
  stable: true
  collocation_multipliers:
  - [0.2027532314574097, 0.0]
  - [0.12318280083496667, 0.0]
  - [0.109350425556416, 0.0]
  - [1.3907472457871662e-08, 0.0]
  arclength: 25.673396144200307
  newton_iterations: 5
- parameter: 12.486884579133305
  frequency_hz: 12.4868845791
  initial_state: [0.05653710961470018, -1.1376577052851886, 85.53165228655438, 71.9423793330669]
  metrics:
    stroke_amplitude_deg: 68.99482394850062
    mean_lift_N: 0.05001019910635487
    mean_lift_gf: 5.099621084300436
    mean_drag_N: 0.029748073597936457
    lift_to_drag: 1.6811239538490297
    lift_coefficient: 1.2782916097308599
    aero_power_W: 0.21843287654293314
    damping_power_W: 0.0031491697711196983
    input_power_W: 0.22156320000369858
    rotation_amplitude_deg: 69.25119093062304
    alpha_midstroke_deg: 24.719499339402365
    flip_phase_deg: -22.19013261194962
    flip_duration: 0.15775
    floquet_multipliers:
    - [0.20945984201683365, 0.0]
    - [0.12098413098137185, 0.0]
    - [0.06713325618670228, 0.0]
    - [2.3671967549825264e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.506065246367504e-05}
  stable: true
  collocation_multipliers:
  - [0.20945984201683365, 0.0]
  - [0.12098413098137185, 0.0]
  - [0.06713325618670228, 0.0]
  - [2.3671967549825264e-08, 0.0]
  arclength: 25.92675604333551
  newton_iterations: 4
- parameter: 12.54232288143534
  frequency_hz: 12.5423228814
  initial_state: [0.03803836407601554, -1.1547884906486294, 86.17843741384453, 51.171166051090374]
  metrics:
    stroke_amplitude_deg: 68.68516282787594
    mean_lift_N: 0.05003680307047624
    mean_lift_gf: 5.10233393365484
    mean_drag_N: 0.029816073450669417
    lift_to_drag: 1.6781821775849173
    lift_coefficient: 1.2791465607389838
    aero_power_W: 0.21868203931601388
    damping_power_W: 0.0031617144928847278
    input_power_W: 0.2218425339219882
    rotation_amplitude_deg: 69.25290920074104
    alpha_midstroke_deg: 24.69306340464466
    flip_phase_deg: -22.14118058712203
    flip_duration: 0.15925000000000003
    floquet_multipliers:
    - [0.33420423179617387, 0.0]
    - [0.274601235791974, 0.0]
    - [0.10903070128142577, 0.0]
    - [4.269545000649215e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.49888647974303e-06}
  stable: true
  collocation_multipliers:
  - [0.33420423179617387, 0.0]
  - [0.274601235791974, 0.0]
  - [0.10903070128142577, 0.0]
  - [4.269545000649215e-09, 0.0]
  arclength: 26.256123912211272
  newton_iterations: 6
- parameter: 12.570951570453628
  frequency_hz: 12.5709515705
  initial_state: [0.028502679349871, -1.1595992049456003, 86.79986502916927, 20.536770427573384]
  metrics:
    stroke_amplitude_deg: 68.52841022266198
    mean_lift_N: 0.05004679294321283
    mean_lift_gf: 5.103352617174349
    mean_drag_N: 0.02984271344636814
    lift_to_drag: 1.677018848609543
    lift_coefficient: 1.2794143090192576
    aero_power_W: 0.2187789737141987
    damping_power_W: 0.0031683628970683828
    input_power_W: 0.22197091290114845
    rotation_amplitude_deg: 69.25173541275264
    alpha_midstroke_deg: 24.651057631037546
    flip_phase_deg: -22.125164220254746
    flip_duration: 0.16
    floquet_multipliers:
    - [0.10318022072438518, 0.06834860738154805]
    - [0.10318022072438518, -0.06834860738154805]
    - [0.00420127021200605, 0.0]
    - [7.083176094507727e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010621342036775133}
  stable: true
  collocation_multipliers:
  - [0.10318022072438518, 0.06834860738154805]
  - [0.10318022072438518, -0.06834860738154805]
  - [0.00420127021200605, 0.0]
  - [7.083176094507727e-07, 0.0]
  arclength: 26.420807846649154
  newton_iterations: 6
- parameter: 12.600948727082233
  frequency_hz: 12.6009487271
  initial_state: [0.0180369469463981, -1.159517324429399, 87.5138079446721, -21.9720589028455]
  metrics:
    stroke_amplitude_deg: 68.32886146359118
    mean_lift_N: 0.05002596498215019
    mean_lift_gf: 5.1012287562164635
    mean_drag_N: 0.02988048573444115
    lift_to_drag: 1.674201866286556
    lift_coefficient: 1.2802452949718919
    aero_power_W: 0.2187833520862349
    damping_power_W: 0.0031757424669332773
    input_power_W: 0.22194341901971665
    rotation_amplitude_deg: 69.25278062347503
    alpha_midstroke_deg: 24.71276659533602
    flip_phase_deg: -22.08225468902835
    flip_duration: 0.16100000000000003
    floquet_multipliers:
    - [0.14087917307988834, 0.035156739449337435]
    - [0.14087917307988834, -0.035156739449337435]
    - [0.0013213817758083051, 0.0]
    - [1.396311567770735e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.062851208096165e-05}
  stable: true
  collocation_multipliers:
  - [0.14087917307988834, 0.035156739449337435]
  - [0.14087917307988834, -0.035156739449337435]
  - [0.0013213817758083051, 0.0]
  - [1.396311567770735e-06, 0.0]
  arclength: 26.585491781087036
  newton_iterations: 5
- parameter: 12.636253861231092
  frequency_hz: 12.6362538612
  initial_state: [0.006218447980390172, -1.1526831597505023, 88.16295955113077, -61.170733677163604]
  metrics:
    stroke_amplitude_deg: 68.13902821355698
    mean_lift_N: 0.050027745483898156
    mean_lift_gf: 5.101410316866428
    mean_drag_N: 0.029902139447739333
    lift_to_drag: 1.6730490328738121
    lift_coefficient: 1.2802504803572288
    aero_power_W: 0.21885048206669655
    damping_power_W: 0.003184543894889527
    input_power_W: 0.22206364384730876
    rotation_amplitude_deg: 69.25374306001221
    alpha_midstroke_deg: 24.715905017348316
    flip_phase_deg: -22.078616244090423
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [0.23161940237519724, 0.0]
    - [0.10985702409809193, 0.0]
    - [0.03354557852428074, 0.0]
    - [5.549891557041937e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012887244947829823}
  stable: true
  collocation_multipliers:
  - [0.23161940237519724, 0.0]
  - [0.10985702409809193, 0.0]
  - [0.03354557852428074, 0.0]
  - [5.549891557041937e-08, 0.0]
  arclength: 26.79958089585628
  newton_iterations: 5
- parameter: 12.679456734889927
  frequency_hz: 12.6794567349
  initial_state: [-0.008902446431594196, -1.1357411364907017, 88.34329066516374, -83.25585992067033]
  metrics:
    stroke_amplitude_deg: 67.85477344069191
    mean_lift_N: 0.04997711234956465
    mean_lift_gf: 5.096247174067051
    mean_drag_N: 0.02993479575568711
    lift_to_drag: 1.6695324316709206
    lift_coefficient: 1.2809188848018471
    aero_power_W: 0.21877229737574655
    damping_power_W: 0.003196819087240627
    input_power_W: 0.22195968126921586
    rotation_amplitude_deg: 69.2559009317906
    alpha_midstroke_deg: 24.738734032052136
    flip_phase_deg: -22.047393898388837
    flip_duration: 0.16175
    floquet_multipliers:
    - [0.08441229303496917, 0.04253336802873578]
    - [0.08441229303496917, -0.04253336802873578]
    - [0.0031985016958045813, 0.0]
    - [1.8641405286655592e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.25085930803294e-05}
  stable: true
  collocation_multipliers:
  - [0.08441229303496917, 0.04253336802873578]
  - [0.08441229303496917, -0.04253336802873578]
  - [0.0031985016958045813, 0.0]
  - [1.8641405286655592e-06, 0.0]
  arclength: 27.0778967450563
  newton_iterations: 5
- parameter: 12.710468818292606
  frequency_hz: 12.7104688183
  initial_state: [-0.019445254361281576, -1.1234828281775089, 88.1060559466315, -78.44327310236541]
  metrics:
    stroke_amplitude_deg: 67.67018824431976
    mean_lift_N: 0.04994692494774568
    mean_lift_gf: 5.093168915760803
    mean_drag_N: 0.029943810193611142
    lift_to_drag: 1.6680216921226154
    lift_coefficient: 1.280865176070927
    aero_power_W: 0.21872458462838337
    damping_power_W: 0.003206055899025077
    input_power_W: 0.2219361009751071
    rotation_amplitude_deg: 69.25812865941478
    alpha_midstroke_deg: 24.71107142996135
    flip_phase_deg: -22.052901321379398
    flip_duration: 0.162
    floquet_multipliers:
    - [0.07626782220870525, 0.03476474671483689]
    - [0.07626782220870525, -0.03476474671483689]
    - [0.003495355092456172, 0.0]
    - [2.297116291756388e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.4603693020930896e-05}
  stable: true
  collocation_multipliers:
  - [0.07626782220870525, 0.03476474671483689]
  - [0.07626782220870525, -0.03476474671483689]
  - [0.003495355092456172, 0.0]
  - [2.297116291756388e-06, 0.0]
  arclength: 27.258802047036312
  newton_iterations: 5
- parameter: 12.751376333189356
  frequency_hz: 12.7513763332
  initial_state: [-0.03363863485121913, -1.107327928483877, 87.72299891617197, -70.30532669562453]
  metrics:
    stroke_amplitude_deg: 67.40702069831764
    mean_lift_N: 0.049868902716820374
    mean_lift_gf: 5.085212862376078
    mean_drag_N: 0.029945103064663615
    lift_to_drag: 1.6653441669288365
    lift_coefficient: 1.2806132537256896
    aero_power_W: 0.21858050083305805
    damping_power_W: 0.003221054489970523
    input_power_W: 0.22178938964069897
    rotation_amplitude_deg: 69.26156254539387
    alpha_midstroke_deg: 24.72116166149273
    flip_phase_deg: -22.080990882725633
    flip_duration: 0.16175
    floquet_multipliers:
    - [0.2394001354241277, 0.0]
    - [0.105664334983791, 0.0]
    - [0.0003052641362500435, 0.0]
    - [7.931934751075907e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.485240907742302e-05}
  stable: true
  collocation_multipliers:
  - [0.2394001354241277, 0.0]
  - [0.105664334983791, 0.0]
  - [0.0003052641362500435, 0.0]
  - [7.931934751075907e-06, 0.0]
  arclength: 27.49397893961033
  newton_iterations: 6
- parameter: 12.784274771794127
  frequency_hz: 12.7842747718
  initial_state: [-0.0447843713693338, -1.0958354289518617, 87.43354866476221, -63.09110123457205]
  metrics:
    stroke_amplitude_deg: 67.20928514027264
    mean_lift_N: 0.04980202975862062
    mean_lift_gf: 5.078393718407471
    mean_drag_N: 0.029927738075439875
    lift_to_drag: 1.6640759696934977
    lift_coefficient: 1.2798199321963084
    aero_power_W: 0.21845752746036223
    damping_power_W: 0.0032343512559240206
    input_power_W: 0.2216997097489227
    rotation_amplitude_deg: 69.26616331489544
    alpha_midstroke_deg: 24.710185615866358
    flip_phase_deg: -22.14062319451316
    flip_duration: 0.16100000000000003
    floquet_multipliers:
    - [0.544915322821087, 0.0]
    - [0.10060988119340898, 0.0]
    - [0.006209869004078542, 0.0]
    - [1.8797122256955244e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.532270134819557e-05}
  stable: true
  collocation_multipliers:
  - [0.544915322821087, 0.0]
  - [0.10060988119340898, 0.0]
  - [0.006209869004078542, 0.0]
  - [1.8797122256955244e-07, 0.0]
  arclength: 27.729155832184347
  newton_iterations: 4
- parameter: 12.823808150645519
  frequency_hz: 12.8238081506
  initial_state: [-0.0587497208192557, -1.0813665710729534, 86.9881736191784, -51.66740477945157]
  metrics:
    stroke_amplitude_deg: 66.95801772907095
    mean_lift_N: 0.049642490755667075
    mean_lift_gf: 5.062125267616064
    mean_drag_N: 0.029857331555760397
    lift_to_drag: 1.6626566464239003
    lift_coefficient: 1.2774000663251988
    aero_power_W: 0.21825809106799426
    damping_power_W: 0.0032599334788431873
    input_power_W: 0.22150707208751896
    rotation_amplitude_deg: 69.27946841091924
    alpha_midstroke_deg: 24.707331225209728
    flip_phase_deg: -22.338037019512456
    flip_duration: 0.159
    floquet_multipliers:
    - [0.7436436607698171, 0.0]
    - [0.07751184503630719, 0.022634634537189214]
    - [0.07751184503630719, -0.022634634537189214]
    - [1.4814578138806782e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.944519023826308e-05}
  stable: true
  collocation_multipliers:
  - [0.7436436607698171, 0.0]
  - [0.07751184503630719, 0.022634634537189214]
  - [0.07751184503630719, -0.022634634537189214]
  - [1.4814578138806782e-08, 0.0]
  arclength: 28.03488579253057
  newton_iterations: 7
- parameter: 12.841692351936638
  frequency_hz: 12.8416923519
  initial_state: [-0.06514848589257774, -1.075341085854808, 86.78291187250619, -45.29290529718805]
  metrics:
    stroke_amplitude_deg: 66.85961429828554
    mean_lift_N: 0.04954336645246374
    mean_lift_gf: 5.052017401708405
    mean_drag_N: 0.02978889329349101
    lift_to_drag: 1.6631489449555736
    lift_coefficient: 1.2750459265116523
    aero_power_W: 0.21819807920333056
    damping_power_W: 0.0032763238953835705
    input_power_W: 0.22147681024048094
    rotation_amplitude_deg: 69.28981536995728
    alpha_midstroke_deg: 24.756591797487285
    flip_phase_deg: -22.522752554985193
    flip_duration: 0.15725
    floquet_multipliers:
    - [0.1298918397770165, 0.0]
    - [0.0002950330544879737, 0.08981587652101748]
    - [0.0002950330544879737, -0.08981587652101748]
    - [6.507853669867417e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0868595065049372e-05}
  stable: true
  collocation_multipliers:
  - [0.1298918397770165, 0.0]
  - [0.0002950330544879737, 0.08981587652101748]
  - [0.0002950330544879737, -0.08981587652101748]
  - [6.507853669867417e-08, 0.0]
  arclength: 28.218323768738305
  newton_iterations: 6
- parameter: 13.025130328144371
  frequency_hz: 13.0251303281
  initial_state: [-0.12102829305719541, -1.0597123185339612, 84.60823014305006, 20.959758103250973]
  metrics:
    stroke_amplitude_deg: 65.42062141257969
    mean_lift_N: 0.04863849604104874
    mean_lift_gf: 4.959746298792017
    mean_drag_N: 0.029419666685355395
    lift_to_drag: 1.6532646872325085
    lift_coefficient: 1.2708644275386527
    aero_power_W: 0.21558516083788518
    damping_power_W: 0.003335454206433462
    input_power_W: 0.21891341130604972
    rotation_amplitude_deg: 69.31744621164394
    alpha_midstroke_deg: 24.787948400474022
    flip_phase_deg: -23.313761881290187
    flip_duration: 0.16175
    floquet_multipliers:
    - [0.16828944313835092, 0.04688510057354118]
    - [0.16828944313835092, -0.04688510057354118]
    - [0.11206791627954152, 0.0]
    - [3.5660887184920214e-08, 0.0]
    stable: true
    periodicity_residual: 0.0006825288797670813
  verification: {status: verified, energy_balance_error: -3.290679280883043e-05}
  stable: true
  collocation_multipliers:
  - [0.1692795409515187, 0.05865850692862191]
  - [0.1692795409515187, -0.05865850692862191]
  - [0.16739980937402174, 0.0]
  - [2.3047513612006678e-08, 0.0]
  arclength: 28.40176174494604
  newton_iterations: 3
- parameter: 13.06999726370842
  frequency_hz: 13.0699972637
  initial_state: [-0.13367009996644652, -1.0649833353370786, 84.1752668048517, 35.13492016561235]
  metrics:
    stroke_amplitude_deg: 65.06265435844077
    mean_lift_N: 0.048518452812423916
    mean_lift_gf: 4.947505296143323
    mean_drag_N: 0.029429902462547355
    lift_to_drag: 1.6486107242172734
    lift_coefficient: 1.2729313039468937
    aero_power_W: 0.21477326977904176
    damping_power_W: 0.0033356551500140965
    input_power_W: 0.2181093666251936
    rotation_amplitude_deg: 69.30476262046348
    alpha_midstroke_deg: 24.74792218254098
    flip_phase_deg: -23.200718191059085
    flip_duration: 0.1645
    floquet_multipliers:
    - [0.1701006100477315, 0.033337053660706]
    - [0.1701006100477315, -0.033337053660706]
    - [0.05974014516951802, 0.0]
    - [7.563835023181183e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0251131098299605e-06}
  stable: true
  collocation_multipliers:
  - [0.1701006100477315, 0.033337053660706]
  - [0.1701006100477315, -0.033337053660706]
  - [0.05974014516951802, 0.0]
  - [7.563835023181183e-08, 0.0]
  arclength: 28.640231114016093
  newton_iterations: 5
- parameter: 13.130537618548253
  frequency_hz: 13.1305376185
  initial_state: [-0.1503897893176265, -1.0762098331042966, 83.57634716045112, 55.36965732390595]
  metrics:
    stroke_amplitude_deg: 64.57039281706908
    mean_lift_N: 0.048336420227127336
    mean_lift_gf: 4.928943138291602
    mean_drag_N: 0.02943390758182563
    lift_to_drag: 1.642201943209651
    lift_coefficient: 1.2757194627831683
    aero_power_W: 0.2135787677989399
    damping_power_W: 0.003336654594055624
    input_power_W: 0.21691385521013914
    rotation_amplitude_deg: 69.29334105387396
    alpha_midstroke_deg: 24.79759020122407
    flip_phase_deg: -23.045812118860123
    flip_duration: 0.16775000000000004
    floquet_multipliers:
    - [0.30542470719091785, 0.0]
    - [0.1650906002790381, 0.06795099181486979]
    - [0.1650906002790381, -0.06795099181486979]
    - [1.5085702796958197e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.224908961439523e-06}
  stable: true
  collocation_multipliers:
  - [0.30542470719091785, 0.0]
  - [0.1650906002790381, 0.06795099181486979]
  - [0.1650906002790381, -0.06795099181486979]
  - [1.5085702796958197e-08, 0.0]
  arclength: 28.95024129380716
  newton_iterations: 5
- parameter: 13.168772814459825
  frequency_hz: 13.1687728145
  initial_state: [-0.16087888125587563, -1.086397630188919, 83.18926798696636, 69.08506741005975]
  metrics:
    stroke_amplitude_deg: 64.25723103600845
    mean_lift_N: 0.048204152823166035
    mean_lift_gf: 4.915455616664818
    mean_drag_N: 0.029425451488276883
    lift_to_drag: 1.6381788684659808
    lift_coefficient: 1.2772102668914358
    aero_power_W: 0.21276494894602752
    damping_power_W: 0.0033383866717321097
    input_power_W: 0.21610396253977265
    rotation_amplitude_deg: 69.28422531049824
    alpha_midstroke_deg: 24.834737284119722
    flip_phase_deg: -22.960931252115955
    flip_duration: 0.16975
    floquet_multipliers:
    - [0.21300305416015858, 0.0]
    - [0.14585488354576384, 0.0]
    - [0.004334363555199657, 0.0]
    - [1.060898925243912e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9010204424786677e-06}
  stable: true
  collocation_multipliers:
  - [0.21300305416015858, 0.0]
  - [0.14585488354576384, 0.0]
  - [0.004334363555199657, 0.0]
  - [1.060898925243912e-06, 0.0]
  arclength: 29.151747910671354
  newton_iterations: 4
- parameter: 13.217719200612141
  frequency_hz: 13.2177192006
  initial_state: [-0.17409988340736446, -1.1028702015897889, 82.69937741936036, 87.47845787734855]
  metrics:
    stroke_amplitude_deg: 63.85851525080034
    mean_lift_N: 0.04802119962017156
    mean_lift_gf: 4.896799581933847
    mean_drag_N: 0.029404593630358366
    lift_to_drag: 1.6331189685475789
    lift_coefficient: 1.2787772456649293
    aero_power_W: 0.21167955166387395
    damping_power_W: 0.0033419114686218847
    input_power_W: 0.2150285173426515
    rotation_amplitude_deg: 69.27444037225042
    alpha_midstroke_deg: 24.767281273017005
    flip_phase_deg: -22.868705437377663
    flip_duration: 0.171
    floquet_multipliers:
    - [0.16403685560205206, 0.013753234000280636]
    - [0.16403685560205206, -0.013753234000280636]
    - [0.022787821745062442, 0.0]
    - [2.892533213207104e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.280592845467916e-05}
  stable: true
  collocation_multipliers:
  - [0.16403685560205206, 0.013753234000280636]
  - [0.16403685560205206, -0.013753234000280636]
  - [0.022787821745062442, 0.0]
  - [2.892533213207104e-07, 0.0]
  arclength: 29.413706512594807
  newton_iterations: 5
- parameter: 13.24707116470813
  frequency_hz: 13.2470711647
  initial_state: [-0.18201308237299435, -1.1151278727908098, 82.37548204884592, 99.50907392215117]
  metrics:
    stroke_amplitude_deg: 63.601836551844066
    mean_lift_N: 0.04788761548409447
    mean_lift_gf: 4.883177790998401
    mean_drag_N: 0.029387988343039115
    lift_to_drag: 1.6294962052221313
    lift_coefficient: 1.2798431013971372
    aero_power_W: 0.21095371006490876
    damping_power_W: 0.003345133535288947
    input_power_W: 0.21427860254900372
    rotation_amplitude_deg: 69.26957566394854
    alpha_midstroke_deg: 24.847256307629365
    flip_phase_deg: -22.81097279934047
    flip_duration: 0.17175
    floquet_multipliers:
    - [0.24523062378715818, 0.0]
    - [0.16262354633158888, 0.0]
    - [0.04322256335505382, 0.0]
    - [1.0728174147116944e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.446137389926042e-05}
  stable: true
  collocation_multipliers:
  - [0.24523062378715818, 0.0]
  - [0.16262354633158888, 0.0]
  - [0.04322256335505382, 0.0]
  - [1.0728174147116944e-07, 0.0]
  arclength: 29.58397960384505
  newton_iterations: 4
- parameter: 13.285557599687182
  frequency_hz: 13.2855575997
  initial_state: [-0.1921910790319637, -1.1333853304615735, 82.00722561513258, 115.28731575171605]
  metrics:
    stroke_amplitude_deg: 63.29530607523152
    mean_lift_N: 0.047722612513514895
    mean_lift_gf: 4.86635217056945
    mean_drag_N: 0.02934783241025781
    lift_to_drag: 1.6261034834325492
    lift_coefficient: 1.2803661970958289
    aero_power_W: 0.2100431805505062
    damping_power_W: 0.0033504756637723863
    input_power_W: 0.21339823980409983
    rotation_amplitude_deg: 69.26273140057454
    alpha_midstroke_deg: 24.845099387768713
    flip_phase_deg: -22.778822907855233
    flip_duration: 0.17200000000000001
    floquet_multipliers:
    - [0.1728628107629614, 0.0]
    - [0.16505778854132666, 0.0]
    - [0.024557589850643873, 0.0]
    - [2.8127924186327913e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.1479042308226454e-05}
  stable: true
  collocation_multipliers:
  - [0.1728628107629614, 0.0]
  - [0.16505778854132666, 0.0]
  - [0.024557589850643873, 0.0]
  - [2.8127924186327913e-07, 0.0]
  arclength: 29.80533462247037
  newton_iterations: 4
- parameter: 13.333936358198462
  frequency_hz: 13.3339363582
  initial_state: [-0.20501016899049349, -1.1592471633684522, 82.1773527919756, 100.48649374433398]
  metrics:
    stroke_amplitude_deg: 62.897918862932926
    mean_lift_N: 0.04747440533377645
    mean_lift_gf: 4.841042082033768
    mean_drag_N: 0.029275698957779546
    lift_to_drag: 1.6216318319928922
    lift_coefficient: 1.2805094764613079
    aero_power_W: 0.20881631124956052
    damping_power_W: 0.0033611851316663562
    input_power_W: 0.21218556687138113
    rotation_amplitude_deg: 69.25864768879278
    alpha_midstroke_deg: 24.807170295209787
    flip_phase_deg: -22.77868341812949
    flip_duration: 0.17125
    floquet_multipliers:
    - [0.20805972803683612, 0.0]
    - [0.1419566877630074, 0.0]
    - [0.0034739772354782424, 0.0]
    - [2.2047550770493215e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.803505711180737e-05}
  stable: true
  collocation_multipliers:
  - [0.20805972803683612, 0.0]
  - [0.1419566877630074, 0.0]
  - [0.0034739772354782424, 0.0]
  - [2.2047550770493215e-06, 0.0]
  arclength: 30.093096146683283
  newton_iterations: 6
- parameter: 13.354794227816024
  frequency_hz: 13.3547942278
  initial_state: [-0.21065296879360673, -1.1682174969883858, 82.6380380230664, 68.61457488099555]
  metrics:
    stroke_amplitude_deg: 62.726678740582145
    mean_lift_N: 0.04735047339763887
    mean_lift_gf: 4.828404541575244
    mean_drag_N: 0.029231347859212865
    lift_to_drag: 1.6198525509563662
    lift_coefficient: 1.2801412994047103
    aero_power_W: 0.2082627064365203
    damping_power_W: 0.003367704242885115
    input_power_W: 0.2116427030297261
    rotation_amplitude_deg: 69.25672957227609
    alpha_midstroke_deg: 24.82818772067774
    flip_phase_deg: -22.808194358635607
    flip_duration: 0.17075
    floquet_multipliers:
    - [0.31620605752607056, 0.0]
    - [0.12832408700507544, 0.0]
    - [-6.222182368276495e-05, 4.3205411112695716e-05]
    - [-6.222182368276495e-05, -4.3205411112695716e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.808067155022562e-05}
  stable: true
  collocation_multipliers:
  - [0.31620605752607056, 0.0]
  - [0.12832408700507544, 0.0]
  - [-6.222182368276495e-05, 4.3205411112695716e-05]
  - [-6.222182368276495e-05, -4.3205411112695716e-05]
  arclength: 30.23697690878974
  newton_iterations: 4
- parameter: 13.380356755232507
  frequency_hz: 13.3803567552
  initial_state: [-0.21774683105881362, -1.1738184672426142, 83.41966343874847, 10.6200092336847]
  metrics:
    stroke_amplitude_deg: 62.51645117518748
    mean_lift_N: 0.04717539896900072
    mean_lift_gf: 4.810551918239227
    mean_drag_N: 0.029158021346703332
    lift_to_drag: 1.6179218201421088
    lift_coefficient: 1.2790989232082632
    aero_power_W: 0.20756591210554454
    damping_power_W: 0.003378860383114122
    input_power_W: 0.21095783405191848
    rotation_amplitude_deg: 69.25713743963114
    alpha_midstroke_deg: 24.856595107681944
    flip_phase_deg: -22.889540664769886
    flip_duration: 0.16925
    floquet_multipliers:
    - [0.3646862205614143, 0.0]
    - [0.10263386979865691, 0.0]
    - [0.015756617109552958, 0.0]
    - [4.055320243194661e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.191551652263841e-05}
  stable: true
  collocation_multipliers:
  - [0.3646862205614143, 0.0]
  - [0.10263386979865691, 0.0]
  - [0.015756617109552958, 0.0]
  - [4.055320243194661e-07, 0.0]
  arclength: 30.42402189952813
  newton_iterations: 4
- parameter: 13.623515243192418
  frequency_hz: 13.6235152432
  initial_state: [-0.2766277526666681, -1.0251071308991881, 81.6438055282954, -114.98366606624]
  metrics:
    stroke_amplitude_deg: 60.19627378512334
    mean_lift_N: 0.045120586385748396
    mean_lift_gf: 4.601019347661882
    mean_drag_N: 0.028247874965006137
    lift_to_drag: 1.5973090521550528
    lift_coefficient: 1.2728280122795628
    aero_power_W: 0.1994010156178599
    damping_power_W: 0.0034372103057381917
    input_power_W: 0.20284698627889516
    rotation_amplitude_deg: 69.25775483038333
    alpha_midstroke_deg: 24.480640095336085
    flip_phase_deg: -24.08998968488292
    flip_duration: 0.17625000000000002
    floquet_multipliers:
    - [0.16402336390754335, 0.10543701918180134]
    - [0.16402336390754335, -0.10543701918180134]
    - [0.1246948831085896, 0.0]
    - [1.1472183037246051e-07, 0.0]
    stable: true
    periodicity_residual: 0.000170679676735963
  verification: {status: verified, energy_balance_error: 4.318701232779646e-05}
  stable: true
  collocation_multipliers:
  - [0.3281159905704947, 0.0]
  - [0.14412850221802526, 0.12881804020706134]
  - [0.14412850221802526, -0.12881804020706134]
  - [4.4030784214439966e-08, 0.0]
  arclength: 30.667180387488045
  newton_iterations: 3
- parameter: 13.658440898676226
  frequency_hz: 13.6584408987
  initial_state: [-0.2838521165561184, -1.01086152999038, 81.05243438857885, -110.63714437253344]
  metrics:
    stroke_amplitude_deg: 59.84937601830569
    mean_lift_N: 0.04492704110009749
    mean_lift_gf: 4.581283221089515
    mean_drag_N: 0.0282251584770203
    lift_to_drag: 1.5917374259094113
    lift_coefficient: 1.2755540873485827
    aero_power_W: 0.19811642853861955
    damping_power_W: 0.0034309944251908757
    input_power_W: 0.20154011712291603
    rotation_amplitude_deg: 69.24327484513496
    alpha_midstroke_deg: 24.502190214007705
    flip_phase_deg: -23.946898606270704
    flip_duration: 0.1795
    floquet_multipliers:
    - [0.15990945077385393, 0.1118984640941666]
    - [0.15990945077385393, -0.1118984640941666]
    - [0.1803375422601644, 0.0]
    - [8.749040488990595e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.625005779836686e-05}
  stable: true
  collocation_multipliers:
  - [0.15990945077385393, 0.1118984640941666]
  - [0.15990945077385393, -0.1118984640941666]
  - [0.1803375422601644, 0.0]
  - [8.749040488990595e-08, 0.0]
  arclength: 30.825233404661986
  newton_iterations: 4
- parameter: 13.703269913225997
  frequency_hz: 13.7032699132
  initial_state: [-0.29303248882520516, -0.9932651562395903, 80.30210222010243, -104.5682886160591]
  metrics:
    stroke_amplitude_deg: 59.418882436756405
    mean_lift_N: 0.04467448492362193
    mean_lift_gf: 4.55552965830553
    mean_drag_N: 0.02818129139601526
    lift_to_drag: 1.585253290767887
    lift_coefficient: 1.2784234917764783
    aero_power_W: 0.19647345255432988
    damping_power_W: 0.0034248820353245625
    input_power_W: 0.19989221051285508
    rotation_amplitude_deg: 69.22512526506462
    alpha_midstroke_deg: 24.414496464406845
    flip_phase_deg: -23.79022351606175
    flip_duration: 0.18275000000000002
    floquet_multipliers:
    - [0.17053145415829474, 0.09479908818975669]
    - [0.17053145415829474, -0.09479908818975669]
    - [0.05587600990076997, 0.0]
    - [3.0551722535999397e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.063689567318324e-05}
  stable: true
  collocation_multipliers:
  - [0.17053145415829474, 0.09479908818975669]
  - [0.17053145415829474, -0.09479908818975669]
  - [0.05587600990076997, 0.0]
  - [3.0551722535999397e-07, 0.0]
  arclength: 31.030702326988113
  newton_iterations: 5
- parameter: 13.76229982629004
  frequency_hz: 13.7622998263
  initial_state: [-0.30483059512437644, -0.971412436434787, 79.29893111939855, -95.78300078961765]
  metrics:
    stroke_amplitude_deg: 58.853353401394784
    mean_lift_N: 0.044321678232433326
    mean_lift_gf: 4.519553388000319
    mean_drag_N: 0.02810708682794373
    lift_to_drag: 1.576886231708981
    lift_coefficient: 1.2817529045905378
    aero_power_W: 0.19426153974911253
    damping_power_W: 0.0034193101948943815
    input_power_W: 0.1976741345518492
    rotation_amplitude_deg: 69.20476451021554
    alpha_midstroke_deg: 24.496752680016442
    flip_phase_deg: -23.605332323501656
    flip_duration: 0.18550000000000003
    floquet_multipliers:
    - [0.17543141379732533, 0.051700755374680885]
    - [0.17543141379732533, -0.051700755374680885]
    - [0.026720212703130092, 0.0]
    - [8.009863133219693e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.3972032673533115e-05}
  stable: true
  collocation_multipliers:
  - [0.17543141379732533, 0.051700755374680885]
  - [0.17543141379732533, -0.051700755374680885]
  - [0.026720212703130092, 0.0]
  - [8.009863133219693e-07, 0.0]
  arclength: 31.297811926012077
  newton_iterations: 6
- parameter: 13.819220297992011
  frequency_hz: 13.819220298
  initial_state: [-0.3160041387870112, -0.9512820224884819, 78.29955695835794, -86.21051248720845]
  metrics:
    stroke_amplitude_deg: 58.30825970571521
    mean_lift_N: 0.04394691576618014
    mean_lift_gf: 4.481338251714923
    mean_drag_N: 0.02801100147442561
    lift_to_drag: 1.5689162633583171
    lift_coefficient: 1.2841440185980686
    aero_power_W: 0.19205585068053377
    damping_power_W: 0.0034176652407017587
    input_power_W: 0.19546949851469364
    rotation_amplitude_deg: 69.18357525977729
    alpha_midstroke_deg: 24.47896424706296
    flip_phase_deg: -23.470320296406292
    flip_duration: 0.18625
    floquet_multipliers:
    - [0.17763935138854475, 0.1321904851849813]
    - [0.17763935138854475, -0.1321904851849813]
    - [0.07238930912462684, 0.0]
    - [2.0856722094963598e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.055260064825301e-05}
  stable: true
  collocation_multipliers:
  - [0.17763935138854475, 0.1321904851849813]
  - [0.17763935138854475, -0.1321904851849813]
  - [0.07238930912462684, 0.0]
  - [2.0856722094963598e-07, 0.0]
  arclength: 31.56492152503604
  newton_iterations: 6
- parameter: 13.845149216088185
  frequency_hz: 13.8451492161
  initial_state: [-0.32102408784841346, -0.9425988628077844, 77.84100372858904, -81.45231933284771]
  metrics:
    stroke_amplitude_deg: 58.06326012666155
    mean_lift_N: 0.04376641240247634
    mean_lift_gf: 4.46293203106834
    mean_drag_N: 0.027956903820589393
    lift_to_drag: 1.565495688769503
    lift_coefficient: 1.284858802768382
    aero_power_W: 0.19103878648170503
    damping_power_W: 0.0034185341473590867
    input_power_W: 0.19445840070630263
    rotation_amplitude_deg: 69.1736326781647
    alpha_midstroke_deg: 24.48939462883491
    flip_phase_deg: -23.430030911923815
    flip_duration: 0.18600000000000003
    floquet_multipliers:
    - [0.18451066112909542, 0.10523215763715153]
    - [0.18451066112909542, -0.10523215763715153]
    - [0.02857243563320492, 0.0]
    - [6.900855150534934e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.554284281862094e-06}
  stable: true
  collocation_multipliers:
  - [0.18451066112909542, 0.10523215763715153]
  - [0.18451066112909542, -0.10523215763715153]
  - [0.02857243563320492, 0.0]
  - [6.900855150534934e-07, 0.0]
  arclength: 31.69847632454802
  newton_iterations: 4
- parameter: 13.87633019356563
  frequency_hz: 13.8763301936
  initial_state: [-0.3270680447914921, -0.9318079349967895, 77.24766596653969, -75.11842186888563]
  metrics:
    stroke_amplitude_deg: 57.75579608989179
    mean_lift_N: 0.043519969860080276
    mean_lift_gf: 4.437801885463464
    mean_drag_N: 0.02787906753182443
    lift_to_drag: 1.5610267384445873
    lift_coefficient: 1.2854664822602913
    aero_power_W: 0.18975634703791233
    damping_power_W: 0.003422321065121061
    input_power_W: 0.1931595237962956
    rotation_amplitude_deg: 69.16827945096203
    alpha_midstroke_deg: 24.48582479538709
    flip_phase_deg: -23.404683926257242
    flip_duration: 0.18500000000000003
    floquet_multipliers:
    - [0.15974745425298595, 0.06176418702756477]
    - [0.15974745425298595, -0.06176418702756477]
    - [0.0031756688527367965, 0.0]
    - [1.0118144037389641e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.911137883095019e-05}
  stable: true
  collocation_multipliers:
  - [0.15974745425298595, 0.06176418702756477]
  - [0.15974745425298595, -0.06176418702756477]
  - [0.0031756688527367965, 0.0]
  - [1.0118144037389641e-05, 0.0]
  arclength: 31.8720975639136
  newton_iterations: 5
- parameter: 13.914928931010394
  frequency_hz: 13.914928931
  initial_state: [-0.334544578820096, -0.9191643981755713, 76.52256615289487, -66.32822653214228]
  metrics:
    stroke_amplitude_deg: 57.39082902602603
    mean_lift_N: 0.04319517442740675
    mean_lift_gf: 4.404681968603626
    mean_drag_N: 0.02775428367462268
    lift_to_drag: 1.5563426148484083
    lift_coefficient: 1.2849931765504046
    aero_power_W: 0.18817052537265413
    damping_power_W: 0.003430987701490718
    input_power_W: 0.19158671778004152
    rotation_amplitude_deg: 69.16156606912772
    alpha_midstroke_deg: 24.546085575325897
    flip_phase_deg: -23.4462842281416
    flip_duration: 0.18275000000000002
    floquet_multipliers:
    - [0.2720272268852456, 0.0]
    - [0.2018029302669333, 0.0]
    - [-6.29468335483377e-05, 0.0001245851549976708]
    - [-6.29468335483377e-05, -0.0001245851549976708]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.722505127061057e-05}
  stable: true
  collocation_multipliers:
  - [0.2720272268852456, 0.0]
  - [0.2018029302669333, 0.0]
  - [-6.29468335483377e-05, 0.0001245851549976708]
  - [-6.29468335483377e-05, -0.0001245851549976708]
  arclength: 32.09780517508885
  newton_iterations: 5
- parameter: 13.92704198210663
  frequency_hz: 13.9270419821
  initial_state: [-0.33688785738086074, -0.9158670085983329, 76.3239608689929, -63.46494905411136]
  metrics:
    stroke_amplitude_deg: 57.29282204030267
    mean_lift_N: 0.043103998753580466
    mean_lift_gf: 4.3953846373206416
    mean_drag_N: 0.027708461273255103
    lift_to_drag: 1.5556258548065072
    lift_coefficient: 1.2844344165048345
    aero_power_W: 0.1877149856983899
    damping_power_W: 0.0034340868397686455
    input_power_W: 0.19116147796605049
    rotation_amplitude_deg: 69.15897919820131
    alpha_midstroke_deg: 24.435287289499286
    flip_phase_deg: -23.479327275963538
    flip_duration: 0.18200000000000002
    floquet_multipliers:
    - [0.20406159090382348, 0.0]
    - [0.18971468168923294, 0.0]
    - [0.0038667570963485795, 0.0]
    - [7.345833941942232e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.489501977036e-05}
  stable: true
  collocation_multipliers:
  - [0.20406159090382348, 0.0]
  - [0.18971468168923294, 0.0]
  - [0.0038667570963485795, 0.0]
  - [7.345833941942232e-06, 0.0]
  arclength: 32.17116014872081
  newton_iterations: 5
- parameter: 13.939959255796676
  frequency_hz: 13.9399592558
  initial_state: [-0.33944658614645096, -0.9114922282472138, 76.06544154912208, -59.83253551623984]
  metrics:
    stroke_amplitude_deg: 57.17021242297563
    mean_lift_N: 0.0429722274536822
    mean_lift_gf: 4.381947704229497
    mean_drag_N: 0.027647941605033952
    lift_to_drag: 1.5542649817322423
    lift_coefficient: 1.2836239641230476
    aero_power_W: 0.18716393551768545
    damping_power_W: 0.003440098638993772
    input_power_W: 0.19061411996572242
    rotation_amplitude_deg: 69.15969801755863
    alpha_midstroke_deg: 24.44971680654507
    flip_phase_deg: -23.53950762689992
    flip_duration: 0.18075
    floquet_multipliers:
    - [0.104213560851421, 0.019191820773907693]
    - [0.104213560851421, -0.019191820773907693]
    - [0.014052488789082707, 0.0]
    - [6.9328315796625376e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.291218218779108e-05}
  stable: true
  collocation_multipliers:
  - [0.104213560851421, 0.019191820773907693]
  - [0.104213560851421, -0.019191820773907693]
  - [0.014052488789082707, 0.0]
  - [6.9328315796625376e-06, 0.0]
  arclength: 32.266521614442354
  newton_iterations: 4
- parameter: 13.953914502027645
  frequency_hz: 13.953914502
  initial_state: [-0.3423563625492836, -0.9057425843506792, 75.74072838683637, -54.87959038217454]
  metrics:
    stroke_amplitude_deg: 57.02635309928461
    mean_lift_N: 0.04278596956362347
    mean_lift_gf: 4.362954685200703
    mean_drag_N: 0.027555780518364666
    lift_to_drag: 1.5527039611564832
    lift_coefficient: 1.28194866981066
    aero_power_W: 0.18651130666813384
    damping_power_W: 0.003451275219649344
    input_power_W: 0.18995045903825533
    rotation_amplitude_deg: 69.163124548924
    alpha_midstroke_deg: 24.523236335223885
    flip_phase_deg: -23.668981148204175
    flip_duration: 0.17875000000000002
    floquet_multipliers:
    - [0.11112652971988549, 0.0]
    - [-0.00416353107788181, 0.06973933569524253]
    - [-0.00416353107788181, -0.06973933569524253]
    - [2.1845613087927352e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.382111203749522e-05}
  stable: true
  collocation_multipliers:
  - [0.11112652971988549, 0.0]
  - [-0.00416353107788181, 0.06973933569524253]
  - [-0.00416353107788181, -0.06973933569524253]
  - [2.1845613087927352e-06, 0.0]
  arclength: 32.39049151988036
  newton_iterations: 5
- parameter: 14.115075379097053
  frequency_hz: 14.1150753791
  initial_state: [-0.3638271252191296, -0.8795768054687709, 72.46809636762895, 5.946654508526572]
  metrics:
    stroke_amplitude_deg: 55.28929970863036
    mean_lift_N: 0.04075286756173371
    mean_lift_gf: 4.155635977804216
    mean_drag_N: 0.026481337784876227
    lift_to_drag: 1.5389278250515013
    lift_coefficient: 1.2694691821271855
    aero_power_W: 0.17932583253633694
    damping_power_W: 0.0034982102748854662
    input_power_W: 0.18279811670059515
    rotation_amplitude_deg: 69.17457968554575
    alpha_midstroke_deg: 24.56280660309595
    flip_phase_deg: -25.446663677063725
    flip_duration: 0.18475
    floquet_multipliers:
    - [0.14556567322274358, 0.16567220078707898]
    - [0.14556567322274358, -0.16567220078707898]
    - [0.16017453660105554, 0.0]
    - [3.0183001319037816e-07, 0.0]
    stable: true
    periodicity_residual: 0.001286902119934132
  verification: {status: verified, energy_balance_error: -0.000141829199858335}
  stable: true
  collocation_multipliers:
  - [0.5002350389046332, 0.0]
  - [0.09222182461335927, 0.18797084605741676]
  - [0.09222182461335927, -0.18797084605741676]
  - [1.0440161793898258e-07, 0.0]
  arclength: 32.55165239694976
  newton_iterations: 5
- parameter: 14.178526154799572
  frequency_hz: 14.1785261548
  initial_state: [-0.37110007457851324, -0.8808779801646656, 71.39994075285964, 17.570679034194345]
  metrics:
    stroke_amplitude_deg: 54.63401581893064
    mean_lift_N: 0.04035784359994222
    mean_lift_gf: 4.11535474396886
    mean_drag_N: 0.0264203239955293
    lift_to_drag: 1.5275302303927594
    lift_coefficient: 1.2760041846246954
    aero_power_W: 0.17660733748547733
    damping_power_W: 0.003475721537314229
    input_power_W: 0.18005762948853762
    rotation_amplitude_deg: 69.13855326759185
    alpha_midstroke_deg: 24.549280297318788
    flip_phase_deg: -25.132946561497867
    flip_duration: 0.1955
    floquet_multipliers:
    - [0.5310434834234021, 0.0]
    - [0.0811799175419297, 0.19936131027575113]
    - [0.0811799175419297, -0.19936131027575113]
    - [1.085174061340385e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014122997357105612}
  stable: true
  collocation_multipliers:
  - [0.5310434834234021, 0.0]
  - [0.0811799175419297, 0.19936131027575113]
  - [0.0811799175419297, -0.19936131027575113]
  - [1.085174061340385e-07, 0.0]
  arclength: 32.76116153713999
  newton_iterations: 7
- parameter: 14.214488727757711
  frequency_hz: 14.2144887278
  initial_state: [-0.37514629602205196, -0.8825672116606894, 70.79892129145831, 24.379911553972793]
  metrics:
    stroke_amplitude_deg: 54.269546097322944
    mean_lift_N: 0.04012816957177699
    mean_lift_gf: 4.091934510946857
    mean_drag_N: 0.026375776139579747
    lift_to_drag: 1.5214024171049991
    lift_coefficient: 1.2793431728754567
    aero_power_W: 0.1750587692586676
    damping_power_W: 0.0034641993660799227
    input_power_W: 0.17851055845262837
    rotation_amplitude_deg: 69.11748592352826
    alpha_midstroke_deg: 24.66004842629125
    flip_phase_deg: -24.9674532189914
    flip_duration: 0.2015
    floquet_multipliers:
    - [0.25198399447825104, 0.0]
    - [0.17437485043949466, 0.0]
    - [0.02726539042722735, 0.0]
    - [2.4292814849092314e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.952066156042675e-05}
  stable: true
  collocation_multipliers:
  - [0.25198399447825104, 0.0]
  - [0.17437485043949466, 0.0]
  - [0.02726539042722735, 0.0]
  - [2.4292814849092314e-06, 0.0]
  arclength: 32.886867021254126
  newton_iterations: 6
- parameter: 14.250868544737328
  frequency_hz: 14.2508685447
  initial_state: [-0.37922376465514906, -0.885290118333409, 70.21770381890188, 31.360923794576458]
  metrics:
    stroke_amplitude_deg: 53.91703291184166
    mean_lift_N: 0.03990216046214219
    mean_lift_gf: 4.068887995609326
    mean_drag_N: 0.026323477554766574
    lift_to_drag: 1.5158392495491855
    lift_coefficient: 1.2822548326273706
    aero_power_W: 0.17353085869485652
    damping_power_W: 0.0034538291247297155
    input_power_W: 0.17700013423756333
    rotation_amplitude_deg: 69.09961862041052
    alpha_midstroke_deg: 24.64144525279211
    flip_phase_deg: -24.81677889249904
    flip_duration: 0.20600000000000002
    floquet_multipliers:
    - [0.15194539121256084, 0.1616016006952769]
    - [0.15194539121256084, -0.1616016006952769]
    - [0.10368080098997669, 0.0]
    - [5.658743834826711e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.72678319914189e-05}
  stable: true
  collocation_multipliers:
  - [0.15194539121256084, 0.1616016006952769]
  - [0.15194539121256084, -0.1616016006952769]
  - [0.10368080098997669, 0.0]
  - [5.658743834826711e-07, 0.0]
  arclength: 33.01257250536826
  newton_iterations: 4
- parameter: 14.295910724222592
  frequency_hz: 14.2959107242
  initial_state: [-0.38390583426767727, -0.8888707100202795, 69.44377686851932, 40.13708128078471]
  metrics:
    stroke_amplitude_deg: 53.451339411365254
    mean_lift_N: 0.03959048021109604
    mean_lift_gf: 4.037105455083647
    mean_drag_N: 0.026259715728472362
    lift_to_drag: 1.5076507537425343
    lift_coefficient: 1.286359922891692
    aero_power_W: 0.17154375171074865
    damping_power_W: 0.0034412425075933117
    input_power_W: 0.17499254056200825
    rotation_amplitude_deg: 69.07502242189952
    alpha_midstroke_deg: 24.637546975044366
    flip_phase_deg: -24.609597520565575
    flip_duration: 0.20975000000000002
    floquet_multipliers:
    - [0.13467021414645491, 0.17924534479310483]
    - [0.13467021414645491, -0.17924534479310483]
    - [0.13100248836989123, 0.0]
    - [5.225738565260945e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.3123801974936215e-05}
  stable: true
  collocation_multipliers:
  - [0.13467021414645491, 0.17924534479310483]
  - [0.13467021414645491, -0.17924534479310483]
  - [0.13100248836989123, 0.0]
  - [5.225738565260945e-07, 0.0]
  arclength: 33.17598963471664
  newton_iterations: 5
- parameter: 14.324152781211128
  frequency_hz: 14.3241527812
  initial_state: [-0.38679615861044003, -0.891785887090919, 68.96519879203002, 45.78945128830266]
  metrics:
    stroke_amplitude_deg: 53.16446166723518
    mean_lift_N: 0.03939242309300757
    mean_lift_gf: 4.016909249642596
    mean_drag_N: 0.026213779667688907
    lift_to_drag: 1.5027372470656206
    lift_coefficient: 1.2886783624604725
    aero_power_W: 0.1703004460052316
    damping_power_W: 0.0034343291671928037
    input_power_W: 0.17374337656317662
    rotation_amplitude_deg: 69.05890264531692
    alpha_midstroke_deg: 24.600356837404494
    flip_phase_deg: -24.490283908222022
    flip_duration: 0.21050000000000002
    floquet_multipliers:
    - [0.13295368718591838, 0.1831234116603847]
    - [0.13295368718591838, -0.1831234116603847]
    - [0.12860135706378253, 0.0]
    - [5.222136052946505e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.950629441176339e-05}
  stable: true
  collocation_multipliers:
  - [0.13295368718591838, 0.1831234116603847]
  - [0.13295368718591838, -0.1831234116603847]
  - [0.12860135706378253, 0.0]
  - [5.222136052946505e-07, 0.0]
  arclength: 33.28221076879309
  newton_iterations: 4
- parameter: 14.360474770488517
  frequency_hz: 14.3604747705
  initial_state: [-0.3903884017172167, -0.896047518354104, 68.3339010261096, 53.34190884257626]
  metrics:
    stroke_amplitude_deg: 52.78847748118771
    mean_lift_N: 0.039121398293966395
    mean_lift_gf: 3.9892724114724594
    mean_drag_N: 0.026151669177357673
    lift_to_drag: 1.4959426883480929
    lift_coefficient: 1.2915495458169048
    aero_power_W: 0.16867766471126683
    damping_power_W: 0.0034269469762705424
    input_power_W: 0.17209217523416745
    rotation_amplitude_deg: 69.04365156816395
    alpha_midstroke_deg: 24.55996396849715
    flip_phase_deg: -24.34258852068099
    flip_duration: 0.21075
    floquet_multipliers:
    - [0.15265872223093357, 0.1576581214931725]
    - [0.15265872223093357, -0.1576581214931725]
    - [0.06898604604351943, 0.0]
    - [1.1979115024282878e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.226623379592274e-05}
  stable: true
  collocation_multipliers:
  - [0.15265872223093357, 0.1576581214931725]
  - [0.15265872223093357, -0.1576581214931725]
  - [0.06898604604351943, 0.0]
  - [1.1979115024282878e-06, 0.0]
  arclength: 33.420298243092475
  newton_iterations: 5
- parameter: 14.407464054088523
  frequency_hz: 14.4074640541
  initial_state: [-0.3950812829703047, -0.9034444834613564, 67.55394825131165, 63.62269960300626]
  metrics:
    stroke_amplitude_deg: 52.32569341574505
    mean_lift_N: 0.03877380860925175
    mean_lift_gf: 3.953828127775719
    mean_drag_N: 0.02605055803758984
    lift_to_drag: 1.4884060661312057
    lift_coefficient: 1.2943328076110074
    aero_power_W: 0.16660396118447635
    damping_power_W: 0.0034196679083371598
    input_power_W: 0.17002640081990142
    rotation_amplitude_deg: 69.02057254881225
    alpha_midstroke_deg: 24.686184902145918
    flip_phase_deg: -24.193528873652827
    flip_duration: 0.20950000000000002
    floquet_multipliers:
    - [0.13935007226373758, 0.18584298765734353]
    - [0.13935007226373758, -0.18584298765734353]
    - [0.08126516530791048, 0.0]
    - [9.700384050791176e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6301745343943217e-05}
  stable: true
  collocation_multipliers:
  - [0.13935007226373758, 0.18584298765734353]
  - [0.13935007226373758, -0.18584298765734353]
  - [0.08126516530791048, 0.0]
  - [9.700384050791176e-07, 0.0]
  arclength: 33.59981195968167
  newton_iterations: 6
- parameter: 14.429660341984881
  frequency_hz: 14.429660342
  initial_state: [-0.3972657248204832, -0.90761033817208, 67.19039934837654, 68.68383800293068]
  metrics:
    stroke_amplitude_deg: 52.1098947311851
    mean_lift_N: 0.03860538203362453
    mean_lift_gf: 3.9366533967893753
    mean_drag_N: 0.025997865066364447
    lift_to_drag: 1.4849443188922251
    lift_coefficient: 1.2954117058731927
    aero_power_W: 0.1656208721425302
    damping_power_W: 0.0034171990082838546
    input_power_W: 0.16905252445662264
    rotation_amplitude_deg: 69.01017591559814
    alpha_midstroke_deg: 24.667943614580363
    flip_phase_deg: -24.135435081806946
    flip_duration: 0.20875000000000002
    floquet_multipliers:
    - [0.14444428223973443, 0.18292123591872297]
    - [0.14444428223973443, -0.18292123591872297]
    - [0.06394964633977991, 0.0]
    - [1.3243889283271424e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.549594781283478e-05}
  stable: true
  collocation_multipliers:
  - [0.14444428223973443, 0.18292123591872297]
  - [0.14444428223973443, -0.18292123591872297]
  - [0.06394964633977991, 0.0]
  - [1.3243889283271424e-06, 0.0]
  arclength: 33.689568817976266
  newton_iterations: 4
- parameter: 14.457235118902052
  frequency_hz: 14.4572351189
  initial_state: [-0.3998809946843293, -0.9132008906419851, 66.71628871960638, 75.4072955907046]
  metrics:
    stroke_amplitude_deg: 51.83044532065678
    mean_lift_N: 0.03837552670906183
    mean_lift_gf: 3.913214676679787
    mean_drag_N: 0.025926572191500914
    lift_to_drag: 1.4801619907795545
    lift_coefficient: 1.296661308079035
    aero_power_W: 0.1643636058854132
    damping_power_W: 0.0034157681017043056
    input_power_W: 0.16778152067077662
    rotation_amplitude_deg: 68.99863894461303
    alpha_midstroke_deg: 24.609347056472107
    flip_phase_deg: -24.071956648710046
    flip_duration: 0.20725000000000002
    floquet_multipliers:
    - [0.14566145033150535, 0.19135066733923448]
    - [0.14566145033150535, -0.19135066733923448]
    - [0.0574724205101949, 0.0]
    - [1.453865213303954e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2794517837956577e-05}
  stable: true
  collocation_multipliers:
  - [0.14566145033150535, 0.19135066733923448]
  - [0.14566145033150535, -0.19135066733923448]
  - [0.0574724205101949, 0.0]
  - [1.453865213303954e-06, 0.0]
  arclength: 33.806252733759244
  newton_iterations: 4
- parameter: 14.492396321275677
  frequency_hz: 14.4923963213
  initial_state: [-0.4031779464459434, -0.9217191905645006, 66.11495563688118, 84.65154184991407]
  metrics:
    stroke_amplitude_deg: 51.47537956749672
    mean_lift_N: 0.03806691107609542
    mean_lift_gf: 3.881744640228357
    mean_drag_N: 0.025822775386505507
    lift_to_drag: 1.4741603296440577
    lift_coefficient: 1.297719077519968
    aero_power_W: 0.16274217132127622
    damping_power_W: 0.003416471953517474
    input_power_W: 0.16614607346109644
    rotation_amplitude_deg: 68.98687055654285
    alpha_midstroke_deg: 24.698602026286327
    flip_phase_deg: -24.023500816795707
    flip_duration: 0.20500000000000002
    floquet_multipliers:
    - [0.1594791717789234, 0.15380460619206654]
    - [0.1594791717789234, -0.15380460619206654]
    - [0.015092058405519857, 0.0]
    - [7.143246074428113e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.56551956684802e-05}
  stable: true
  collocation_multipliers:
  - [0.1594791717789234, 0.15380460619206654]
  - [0.1594791717789234, -0.15380460619206654]
  - [0.015092058405519857, 0.0]
  - [7.143246074428113e-06, 0.0]
  arclength: 33.957941824277114
  newton_iterations: 6
- parameter: 14.52441627120386
  frequency_hz: 14.5244162712
  initial_state: [-0.40623195213403424, -0.9314466244293566, 65.58405811004837, 94.0644531908771]
  metrics:
    stroke_amplitude_deg: 51.160701736646864
    mean_lift_N: 0.03777064344499486
    mean_lift_gf: 3.851533749546977
    mean_drag_N: 0.025709028004530163
    lift_to_drag: 1.4691587499278205
    lift_coefficient: 1.297766604628396
    aero_power_W: 0.1612654187747041
    damping_power_W: 0.0034204916398717215
    input_power_W: 0.16466648692883462
    rotation_amplitude_deg: 68.97916324761009
    alpha_midstroke_deg: 24.64047514874672
    flip_phase_deg: -24.031053945026443
    flip_duration: 0.20225
    floquet_multipliers:
    - [0.18416014155786065, 0.16025551440813945]
    - [0.18416014155786065, -0.16025551440813945]
    - [0.0016581621068978449, 0.0]
    - [5.9230336170093655e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011795651989341889}
  stable: true
  collocation_multipliers:
  - [0.18416014155786065, 0.16025551440813945]
  - [0.18416014155786065, -0.16025551440813945]
  - [0.0016581621068978449, 0.0]
  - [5.9230336170093655e-05, 0.0]
  arclength: 34.109630914794984
  newton_iterations: 5
- parameter: 14.563667974416562
  frequency_hz: 14.5636679744
  initial_state: [-0.41013735395688583, -0.9471978444363548, 64.97348120208584, 107.53633525390705]
  metrics:
    stroke_amplitude_deg: 50.793277371116815
    mean_lift_N: 0.03738318103393976
    mean_lift_gf: 3.8120235792997366
    mean_drag_N: 0.025532153703802428
    lift_to_drag: 1.4641608956150218
    lift_coefficient: 1.2960889694642208
    aero_power_W: 0.15944891295750696
    damping_power_W: 0.0034306730993661784
    input_power_W: 0.16288647080062035
    rotation_amplitude_deg: 68.97021670012008
    alpha_midstroke_deg: 24.686193395386965
    flip_phase_deg: -24.141586333630006
    flip_duration: 0.1985
    floquet_multipliers:
    - [0.23237962053793138, 0.08218910103638453]
    - [0.23237962053793138, -0.08218910103638453]
    - [0.008354524317544692, 0.0]
    - [1.2829716978755463e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.2267130679264116e-05}
  stable: true
  collocation_multipliers:
  - [0.23237962053793138, 0.08218910103638453]
  - [0.23237962053793138, -0.08218910103638453]
  - [0.008354524317544692, 0.0]
  - [1.2829716978755463e-05, 0.0]
  arclength: 34.30682673246822
  newton_iterations: 6
- parameter: 14.592876289253214
  frequency_hz: 14.5928762893
  initial_state: [-0.4131631692804615, -0.965044276237882, 64.52362115492512, 121.80685093403092]
  metrics:
    stroke_amplitude_deg: 50.510033327003235
    mean_lift_N: 0.03700396835948552
    mean_lift_gf: 3.773354648068966
    mean_drag_N: 0.02533511826475533
    lift_to_drag: 1.4605800522732584
    lift_coefficient: 1.292182218329165
    aero_power_W: 0.15801181709207768
    damping_power_W: 0.0034501383697391782
    input_power_W: 0.1614554185261653
    rotation_amplitude_deg: 68.97374616301718
    alpha_midstroke_deg: 24.70484752843015
    flip_phase_deg: -24.4059876725624
    flip_duration: 0.19375
    floquet_multipliers:
    - [0.09718783235981807, 0.0]
    - [-0.011723525619759118, 0.053972017381020344]
    - [-0.011723525619759118, -0.053972017381020344]
    - [2.4059140863077765e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.0487558183136045e-05}
  stable: true
  collocation_multipliers:
  - [0.09718783235981807, 0.0]
  - [-0.011723525619759118, 0.053972017381020344]
  - [-0.011723525619759118, -0.053972017381020344]
  - [2.4059140863077765e-05, 0.0]
  arclength: 34.50402255014145
  newton_iterations: 6
- parameter: 14.610733547257553
  frequency_hz: 14.6107335473
  initial_state: [-0.41553496992829436, -0.9873844116625363, 64.31956108541428, 138.19078893694913]
  metrics:
    stroke_amplitude_deg: 50.34947324164948
    mean_lift_N: 0.03664211721890428
    mean_lift_gf: 3.736456100595441
    mean_drag_N: 0.025091645918553788
    lift_to_drag: 1.460331352428722
    lift_coefficient: 1.2845742936701383
    aero_power_W: 0.15706209134266705
    damping_power_W: 0.003480454060079691
    input_power_W: 0.16053799216997797
    rotation_amplitude_deg: 68.98874317563825
    alpha_midstroke_deg: 24.71036388405956
    flip_phase_deg: -24.915905529930363
    flip_duration: 0.188
    floquet_multipliers:
    - [0.01711548639172, 0.23713165921274496]
    - [0.01711548639172, -0.23713165921274496]
    - [0.20714751377498908, 0.0]
    - [6.95400499231466e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.836233783185492e-05}
  stable: true
  collocation_multipliers:
  - [0.01711548639172, 0.23713165921274496]
  - [0.01711548639172, -0.23713165921274496]
  - [0.20714751377498908, 0.0]
  - [6.95400499231466e-07, 0.0]
  arclength: 34.70121836781468
  newton_iterations: 8
- parameter: 14.61382344460008
  frequency_hz: 14.6138234446
  initial_state: [-0.4164235557749105, -1.0010746953773277, 64.3551861169574, 147.6449231995771]
  metrics:
    stroke_amplitude_deg: 50.33577426915381
    mean_lift_N: 0.03647268454456723
    mean_lift_gf: 3.719178776092471
    mean_drag_N: 0.024943298530699223
    lift_to_drag: 1.4622237912791725
    lift_coefficient: 1.2787895614750404
    aero_power_W: 0.15685530317115787
    damping_power_W: 0.003500659907412401
    input_power_W: 0.16036626467923448
    rotation_amplitude_deg: 69.00301456225057
    alpha_midstroke_deg: 24.761885328842343
    flip_phase_deg: -25.30515570882052
    flip_duration: 0.1845
    floquet_multipliers:
    - [-0.05858076545841698, 0.3205873763019519]
    - [-0.05858076545841698, -0.3205873763019519]
    - [0.17631565687447148, 0.0]
    - [4.590501077119769e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.423795356722784e-05}
  stable: true
  collocation_multipliers:
  - [-0.05858076545841698, 0.3205873763019519]
  - [-0.05858076545841698, -0.3205873763019519]
  - [0.17631565687447148, 0.0]
  - [4.590501077119769e-07, 0.0]
  arclength: 34.81953585841862
  newton_iterations: 5
- parameter: 14.767636182385198
  frequency_hz: 14.7676361824
  initial_state: [-0.41888694248392483, -1.1355681405277211, 62.96285398419515, 222.9619665096997]
  metrics:
    stroke_amplitude_deg: 48.68841002255945
    mean_lift_N: 0.03466923555930028
    mean_lift_gf: 3.5352781591369404
    mean_drag_N: 0.023996411513356956
    lift_to_drag: 1.4447675036745633
    lift_coefficient: 1.272282879786043
    aero_power_W: 0.15044217612888966
    damping_power_W: 0.003491367984817505
    input_power_W: 0.1539430818693202
    rotation_amplitude_deg: 68.97969126780114
    alpha_midstroke_deg: 24.76368684340086
    flip_phase_deg: -27.023156155047623
    flip_duration: 0.2735
    floquet_multipliers:
    - [0.09837426519557743, 0.2360937143635237]
    - [0.09837426519557743, -0.2360937143635237]
    - [0.18477834958929293, 0.0]
    - [1.3107396970968954e-06, 0.0]
    stable: true
    periodicity_residual: 0.0009215534449100681
  verification: {status: verified, energy_balance_error: 6.195637697535749e-05}
  stable: true
  collocation_multipliers:
  - [0.1199125606705711, 0.22875783139992004]
  - [0.1199125606705711, -0.22875783139992004]
  - [0.1600643586065174, 0.0]
  - [1.5051818532590745e-06, 0.0]
  arclength: 34.973348596203735
  newton_iterations: 3
- parameter: 14.85072500133831
  frequency_hz: 14.8507250013
  initial_state: [-0.4209140906721501, -1.1605094575444455, 62.171450305392, 212.63961925573352]
  metrics:
    stroke_amplitude_deg: 47.84271137920389
    mean_lift_N: 0.03415732765689018
    mean_lift_gf: 3.483078080373031
    mean_drag_N: 0.023927026221710248
    lift_to_drag: 1.427562595551362
    lift_coefficient: 1.2837178379502685
    aero_power_W: 0.14703068922507045
    damping_power_W: 0.003451513075333162
    input_power_W: 0.15046682489407623
    rotation_amplitude_deg: 68.92882700315877
    alpha_midstroke_deg: 24.803287246995076
    flip_phase_deg: -26.542586162243886
    flip_duration: 0.26875
    floquet_multipliers:
    - [0.4032990204107182, 0.0]
    - [0.03285040805392042, 0.24379167260186904]
    - [0.03285040805392042, -0.24379167260186904]
    - [7.751929807429005e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010219798509214735}
  stable: true
  collocation_multipliers:
  - [0.4032990204107182, 0.0]
  - [0.03285040805392042, 0.24379167260186904]
  - [0.03285040805392042, -0.24379167260186904]
  - [7.751929807429005e-07, 0.0]
  arclength: 35.17330515532439
  newton_iterations: 6
- parameter: 14.890106192936022
  frequency_hz: 14.8901061929
  initial_state: [-0.4220526519850186, -1.1722373635382997, 62.06057786243209, 192.84462736060627]
  metrics:
    stroke_amplitude_deg: 47.46380226115313
    mean_lift_N: 0.03391876462426602
    mean_lift_gf: 3.4587514211546266
    mean_drag_N: 0.02387934295265735
    lift_to_drag: 1.420422860524789
    lift_coefficient: 1.288344343974487
    aero_power_W: 0.14544024952549317
    damping_power_W: 0.003434464464177573
    input_power_W: 0.14888061330551977
    rotation_amplitude_deg: 68.90363664640405
    alpha_midstroke_deg: 24.78282750141916
    flip_phase_deg: -26.33824295773594
    flip_duration: 0.2665
    floquet_multipliers:
    - [0.08618281294972582, 0.2378985847605779]
    - [0.08618281294972582, -0.2378985847605779]
    - [0.18240268554971403, 0.0]
    - [1.709844745435678e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.9624473046209245e-05}
  stable: true
  collocation_multipliers:
  - [0.08618281294972582, 0.2378985847605779]
  - [0.08618281294972582, -0.2378985847605779]
  - [0.18240268554971403, 0.0]
  - [1.709844745435678e-06, 0.0]
  arclength: 35.27328343488472
  newton_iterations: 6
- parameter: 14.928383515243961
  frequency_hz: 14.9283835152
  initial_state: [-0.4230382723940453, -1.1820897357175815, 62.037604335169775, 165.59863114784534]
  metrics:
    stroke_amplitude_deg: 47.09258391194425
    mean_lift_N: 0.03367974828373399
    mean_lift_gf: 3.4343785373939104
    mean_drag_N: 0.0238330986888751
    lift_to_drag: 1.4131502044027178
    lift_coefficient: 1.2928579196491214
    aero_power_W: 0.1438972287731931
    damping_power_W: 0.0034186469050328334
    input_power_W: 0.1473263285121612
    rotation_amplitude_deg: 68.87924262055058
    alpha_midstroke_deg: 24.758841997548835
    flip_phase_deg: -26.13658344799576
    flip_duration: 0.26425000000000004
    floquet_multipliers:
    - [0.11888630556442578, 0.22646069399188776]
    - [0.11888630556442578, -0.22646069399188776]
    - [0.1404939180599583, 0.0]
    - [2.318830727796043e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.09502099239763e-05}
  stable: true
  collocation_multipliers:
  - [0.11888630556442578, 0.22646069399188776]
  - [0.11888630556442578, -0.22646069399188776]
  - [0.1404939180599583, 0.0]
  - [2.318830727796043e-06, 0.0]
  arclength: 35.37326171444504
  newton_iterations: 4
- parameter: 14.978887198052002
  frequency_hz: 14.9788871981
  initial_state: [-0.42427997155820685, -1.1923954692266436, 62.113467506673146, 118.66741225674097]
  metrics:
    stroke_amplitude_deg: 46.60689632509968
    mean_lift_N: 0.03335977903639836
    mean_lift_gf: 3.401750754477662
    mean_drag_N: 0.023767522833125027
    lift_to_drag: 1.4035867040339818
    lift_coefficient: 1.2986026053946123
    aero_power_W: 0.1418732913113321
    damping_power_W: 0.003399110729169905
    input_power_W: 0.14528513244360095
    rotation_amplitude_deg: 68.85204992616843
    alpha_midstroke_deg: 24.76683834058801
    flip_phase_deg: -25.87590506733523
    flip_duration: 0.2615
    floquet_multipliers:
    - [0.2598703525698086, 0.0]
    - [0.0750237669617171, 0.23342933521620174]
    - [0.0750237669617171, -0.23342933521620174]
    - [1.4153496189706737e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.762357775232471e-05}
  stable: true
  collocation_multipliers:
  - [0.2598703525698086, 0.0]
  - [0.0750237669617171, 0.23342933521620174]
  - [0.0750237669617171, -0.23342933521620174]
  - [1.4153496189706737e-06, 0.0]
  arclength: 35.50323347787347
  newton_iterations: 6
- parameter: 15.0
  frequency_hz: 15.0
  initial_state: [-0.42477002104532613, -1.1955927445747516, 62.166510661298666, 96.05894302735214]
  metrics:
    stroke_amplitude_deg: 46.404319603554065
    mean_lift_N: 0.03322416561973825
    mean_lift_gf: 3.3879220345110967
    mean_drag_N: 0.023738302895953224
    lift_to_drag: 1.3996015538837074
    lift_coefficient: 1.3009701065093957
    aero_power_W: 0.14102842047381295
    damping_power_W: 0.003391402020725033
    input_power_W: 0.14443202474885253
    rotation_amplitude_deg: 68.84043174897398
    alpha_midstroke_deg: 24.856901629885794
    flip_phase_deg: -25.768325814333984
    flip_duration: 0.26
    floquet_multipliers:
    - [0.09563776717966097, 0.23709936979991336]
    - [0.09563776717966097, -0.23709936979991336]
    - [0.1458343045988364, 0.0]
    - [2.5361181303772444e-06, 0.0]
    stable: true
    periodicity_residual: 0.009436870214151558
  verification: {status: verified, energy_balance_error: 8.448440943595312e-05}
  stable: true
  collocation_multipliers:
  - [0.05427307944031325, 0.24934773854404757]
  - [0.05427307944031325, -0.24934773854404757]
  - [0.23053102185167762, 0.0]
  - [1.634777107490029e-06, 0.0]
  arclength: 35.557032456819684
  newton_iterations: 5
