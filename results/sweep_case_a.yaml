format: thorax-ocp-result/1
name: sweep_case_a
status: {success: true, message: 'branch traced from 5 to 15: 383 points (369 unverified, 14 verified),
    8 folds', code: complete}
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
    solve_time_s: 1.5031861240058788
    start: harmonic balance + CVODES cycles
    mesh: adapted
    attempts: ['adapted: Solve_Succeeded (1 it)']
    total_time_s: 2.2171970759955
  continuation: {corrector: Newton (condensed collocation), time_s: 50.58881064300658, jacobian_evaluations: 2447,
    rejected_steps: 107, folds_stepped_over: 6, points: 383, continuation_time_s: 50.588880175993836,
    start_time_s: 2.5725067950043012, start: harmonic balance + CVODES cycles, verification_time_s: 61.06677170400508,
    total_time_s: 114.22815867500321}
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 1.5986307089988259
  wall_time_s: 115.83669307600212
  date: '2026-12-16T13:24:47Z'
sweep:
  parameter: frequency_hz
  key_path: model.excitation.frequency_hz
  points: 383
  special_points:
  - kind: fold
    parameter: 6.837154302573367
    frequency_hz: 6.83715430257
    between_points: [12, 13]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 41.628922613406246
    mean_lift_gf: 0.7339433342362057
    aero_power_W: 0.013424035041215133
    collocation_multipliers:
    - [1.000000000011521, 0.0]
    - [0.34195831192543386, 0.0]
    - [0.00040148051715811615, 0.0]
    - [2.6441330250941374e-05, 0.0]
    floquet_multipliers:
    - [0.9970949655603627, 0.0]
    - [0.342113991919656, 0.0]
    - [2.653090334466204e-05, 0.0]
    - [0.00039942655279658176, 0.0]
    periodicity_residual: 5.708889823526014e-07
  - kind: fold
    parameter: 6.835247605866632
    frequency_hz: 6.83524760587
    between_points: [15, 16]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 41.720713871229535
    mean_lift_gf: 0.7370955608982234
    aero_power_W: 0.013571187118086154
    collocation_multipliers:
    - [0.9999999999938463, 0.0]
    - [0.29046256503136697, 0.0]
    - [0.0009873932345861526, 0.0]
    - [1.1662338334151764e-05, 0.0]
    floquet_multipliers:
    - [0.9972066609157191, 0.0]
    - [0.2907884401357869, 0.0]
    - [0.0009815812021436862, 0.0]
    - [1.1703459963817044e-05, 0.0]
    periodicity_residual: 3.245975318905502e-06
  - kind: fold
    parameter: 9.307282958591605
    frequency_hz: 9.30728295859
    between_points: [156, 157]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 63.338236469054145
    mean_lift_gf: 2.5083361506181774
    aero_power_W: 0.07396990756881283
    collocation_multipliers:
    - [0.9999999999342384, 0.0]
    - [0.07378766136266308, 0.03143173027078083]
    - [0.07378766136266308, -0.03143173027078083]
    - [8.097020281196483e-09, 0.0]
    floquet_multipliers:
    - [0.02755196248452358, 0.16788720642541935]
    - [0.02755196248452358, -0.16788720642541935]
    - [0.022886467353686185, 0.0]
    - [8.507860040078807e-08, 0.0]
    periodicity_residual: 0.0012543254214914242
  - kind: branch_point
    parameter: 10.438273797722077
    frequency_hz: 10.4382737977
    between_points: [256, 257]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 70.71401636181764
    mean_lift_gf: 3.8146823082599206
    aero_power_W: 0.13720188509256426
    collocation_multipliers:
    - [0.7218749066528062, 0.0]
    - [0.14294748124275966, 0.0]
    - [0.02451622927192263, 0.0]
    - [5.376107028859705e-09, 0.0]
    floquet_multipliers:
    - [0.1372868871851161, 0.10534322963168327]
    - [0.1372868871851161, -0.10534322963168327]
    - [0.05312936416874148, 0.0]
    - [8.741637979353054e-09, 0.0]
    periodicity_residual: 0.005868564973331501
  - kind: branch_point
    parameter: 10.464580685007983
    frequency_hz: 10.464580685
    between_points: [257, 258]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 70.75505808349565
    mean_lift_gf: 3.8482274992254766
    aero_power_W: 0.13860674956504662
    collocation_multipliers:
    - [0.5449479721173609, 0.0]
    - [0.1841815205245628, 0.0]
    - [0.0131168067725068, 0.0]
    - [9.066499069615762e-09, 0.0]
    floquet_multipliers:
    - [0.3552382886579136, 0.0]
    - [0.15183700405907924, 0.08992975658319914]
    - [0.15183700405907924, -0.08992975658319914]
    - [1.181910369473614e-09, 0.0]
    periodicity_residual: 0.00652845212949333
  - kind: branch_point
    parameter: 10.494203735303447
    frequency_hz: 10.4942037353
    between_points: [258, 259]
    located: false
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 70.79254643482065
    mean_lift_gf: 3.8836165015968045
    aero_power_W: 0.14001294498749067
    collocation_multipliers:
    - [1.2624474751775505, 0.0]
    - [0.11184212662545334, 0.0]
    - [0.01876784191308652, 0.0]
    - [4.248272773580192e-09, 0.0]
    floquet_multipliers:
    - [0.07911766610360815, 0.15406719543891603]
    - [0.07911766610360815, -0.15406719543891603]
    - [0.06329812803921374, 0.0]
    - [6.568616281900682e-09, 0.0]
    periodicity_residual: 0.001961910029803768
  - kind: branch_point
    parameter: 10.494719983720568
    frequency_hz: 10.4947199837
    between_points: [259, 260]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 70.79352455870121
    mean_lift_gf: 3.884212688161205
    aero_power_W: 0.140033529135812
    collocation_multipliers:
    - [0.5856397979061466, 0.0]
    - [0.10576440944494311, 0.0]
    - [0.01622547568245782, 0.0]
    - [1.191450050064507e-08, 0.0]
    floquet_multipliers:
    - [0.07842153532809698, 0.15285156813792383]
    - [0.07842153532809698, -0.15285156813792383]
    - [0.06178289897986355, 0.0]
    - [6.83622424783704e-09, 0.0]
    periodicity_residual: 0.002745397265009492
  - kind: fold
    parameter: 12.106116685135834
    frequency_hz: 12.1061166851
    between_points: [314, 315]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 70.89208434666574
    mean_lift_gf: 5.0673984971804185
    aero_power_W: 0.21355133461296988
    collocation_multipliers:
    - [1.00000002202438, 0.0]
    - [0.13668569251974827, 0.0]
    - [0.10216607682514348, 0.0]
    - [1.5666116609833943e-09, 0.0]
    floquet_multipliers:
    - [0.448414479204137, 0.0]
    - [0.12149219115865535, 0.01660762250516673]
    - [0.12149219115865535, -0.01660762250516673]
    - [3.1590092233078155e-09, 0.0]
    periodicity_residual: 0.0015233730839762116
  - kind: fold
    parameter: 12.847671022307228
    frequency_hz: 12.8476710223
    between_points: [331, 332]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 66.85805332692634
    mean_lift_gf: 5.032546996926223
    aero_power_W: 0.218307196213719
    collocation_multipliers:
    - [1.0000000000007387, 0.0]
    - [0.16823499607756529, 0.01474313620929997]
    - [0.16823499607756529, -0.01474313620929997]
    - [2.835499057400861e-09, 0.0]
    floquet_multipliers:
    - [1.8426263790358655, 0.0]
    - [0.13608692022287933, 0.03545294263190504]
    - [0.13608692022287933, -0.03545294263190504]
    - [2.2008621186650667e-09, 0.0]
    periodicity_residual: 0.008222085885338635
  - kind: fold
    parameter: 13.419205477546226
    frequency_hz: 13.4192054775
    between_points: [348, 349]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 62.22279936873328
    mean_lift_gf: 4.7519747667060335
    aero_power_W: 0.20649878560539553
    collocation_multipliers:
    - [1.0019886950474257, 0.0]
    - [0.16737047871128513, 0.074242355124703]
    - [0.16737047871128513, -0.074242355124703]
    - [8.889962396131917e-09, 0.0]
    floquet_multipliers:
    - [0.3516974385878121, 0.0]
    - [0.11604828260419377, 0.14751352994044595]
    - [0.11604828260419377, -0.14751352994044595]
    - [2.4837958638162696e-08, 0.0]
    periodicity_residual: 0.022971748279379676
  - kind: fold
    parameter: 13.969797198975725
    frequency_hz: 13.969797199
    between_points: [363, 364]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 56.893280840490604
    mean_lift_gf: 4.341463307650381
    aero_power_W: 0.18584926730599236
    collocation_multipliers:
    - [0.9999999980899746, 0.0]
    - [0.07168350928292044, 0.07636778915102957]
    - [0.07168350928292044, -0.07636778915102957]
    - [1.1665790621428586e-07, 0.0]
    floquet_multipliers:
    - [0.49347526940711844, 0.0]
    - [0.07594000005424631, 0.09523407068984358]
    - [0.07594000005424631, -0.09523407068984358]
    - [1.7352776430345726e-07, 0.0]
    periodicity_residual: 0.0008267876502878394
  - kind: fold
    parameter: 14.604922223969895
    frequency_hz: 14.604922224
    between_points: [376, 377]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 50.41371122831824
    mean_lift_gf: 3.757069631170495
    aero_power_W: 0.157446862095047
    collocation_multipliers:
    - [1.0000000011898793, 0.0]
    - [0.0691737089022543, 0.09886578743105044]
    - [0.0691737089022543, -0.09886578743105044]
    - [5.296702272421976e-07, 0.0]
    floquet_multipliers:
    - [0.44129669899558854, 0.0]
    - [0.06274054317680727, 0.11612409093778826]
    - [0.06274054317680727, -0.11612409093778826]
    - [9.80438200959265e-07, 0.0]
    periodicity_residual: 0.0062367732390670875
  peaks:
    stroke_amplitude: {value_deg: 72.32358245258264, parameter: 11.30352928081436, frequency_hz: 11.303529280835786,
      stable: true}
    mean_lift: {value_gf: 5.102929342187045, parameter: 12.558784241901417, frequency_hz: 12.558784241879934,
      stable: true}
  jumps: []
  hysteresis_band: null
orbits:
- parameter: 5.0
  frequency_hz: 5.0
  initial_state: [0.5899598035020148, 0.10220760959872817, 1.4582748666737029, 36.310820872740486]
  metrics:
    stroke_amplitude_deg: 33.951499140002255
    mean_lift_N: 0.0028898721177716435
    mean_lift_gf: 0.2946849451924606
    mean_drag_N: 0.004134626757448203
    lift_to_drag: 0.6989438919887431
    lift_coefficient: 1.9025377221511313
    aero_power_W: 0.006255181302084228
    damping_power_W: 8.496801161238543e-05
    input_power_W: 0.006340149313706108
    rotation_amplitude_deg: 46.67614864793757
    alpha_midstroke_deg: 44.59666682163006
    flip_phase_deg: 11.532302923594418
    flip_duration: 0.39325
    floquet_multipliers:
    - [0.054613361167309124, 0.0]
    - [0.017337068389956554, 0.0]
    - [-0.0004409724104693344, 0.0012465145646402625]
    - [-0.0004409724104693344, -0.0012465145646402625]
    stable: true
    periodicity_residual: 2.03073781984015e-08
  verification: {status: verified, energy_balance_error: 1.4975382207397083e-12}
  stable: true
  collocation_multipliers:
  - [0.05461335448867851, 0.0]
  - [0.01734040622252616, 0.0]
  - [-0.0004409917016929682, 0.0012463296910308977]
  - [-0.0004409917016929682, -0.0012463296910308977]
  arclength: 0.0
  newton_iterations: 1
- parameter: 5.036853770671576
  frequency_hz: 5.03685377067
  initial_state: [0.5930065388029145, 0.09285817169937371, 1.3404357524116297, 38.12923531247717]
  metrics:
    stroke_amplitude_deg: 34.09589461717801
    mean_lift_N: 0.002958413844869757
    mean_lift_gf: 0.3016742562312061
    mean_drag_N: 0.004192716403086809
    lift_to_drag: 0.7056079067717722
    lift_coefficient: 1.9030431336933022
    aero_power_W: 0.006380865321319853
    damping_power_W: 9.001160388805613e-05
    input_power_W: 0.006470876925218209
    rotation_amplitude_deg: 46.96488430980943
    alpha_midstroke_deg: 44.416787881722136
    flip_phase_deg: 10.09505253098682
    flip_duration: 0.39325
    floquet_multipliers:
    - [0.03012660917636628, 0.009725677639645481]
    - [0.03012660917636628, -0.009725677639645481]
    - [-0.0002545525473514644, 0.0012478436065260778]
    - [-0.0002545525473514644, -0.0012478436065260778]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5917097678285844e-12}
  stable: true
  collocation_multipliers:
  - [0.03012660917636628, 0.009725677639645481]
  - [0.03012660917636628, -0.009725677639645481]
  - [-0.0002545525473514644, 0.0012478436065260778]
  - [-0.0002545525473514644, -0.0012478436065260778]
  arclength: 0.05
  newton_iterations: 2
- parameter: 5.084661766998922
  frequency_hz: 5.084661767
  initial_state: [0.5971643014013883, 0.07777722355725276, 1.22611250460092, 40.37611091423207]
  metrics:
    stroke_amplitude_deg: 34.30708918166002
    mean_lift_N: 0.0030494339611016378
    mean_lift_gf: 0.3109557250540845
    mean_drag_N: 0.004269421301868463
    lift_to_drag: 0.7142499522750514
    lift_coefficient: 1.9012530474631313
    aero_power_W: 0.006548847092467554
    damping_power_W: 9.65660600840465e-05
    input_power_W: 0.006645413152564401
    rotation_amplitude_deg: 47.275505753366225
    alpha_midstroke_deg: 44.196659080884956
    flip_phase_deg: 8.39131472107343
    flip_duration: 0.39325
    floquet_multipliers:
    - [0.019415692939880484, 0.028585025581439157]
    - [0.019415692939880484, -0.028585025581439157]
    - [-3.508516480878955e-05, 0.0011523129065413094]
    - [-3.508516480878955e-05, -0.0011523129065413094]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9263398429027935e-12}
  stable: true
  collocation_multipliers:
  - [0.019415692939880484, 0.028585025581439157]
  - [0.019415692939880484, -0.028585025581439157]
  - [-3.508516480878955e-05, 0.0011523129065413094]
  - [-3.508516480878955e-05, -0.0011523129065413094]
  arclength: 0.115
  newton_iterations: 2
- parameter: 5.147057174369125
  frequency_hz: 5.14705717437
  initial_state: [0.6027310979088792, 0.0541116753214149, 1.1465720492924496, 43.028286047859964]
  metrics:
    stroke_amplitude_deg: 34.60652925784705
    mean_lift_N: 0.0031716305589615467
    mean_lift_gf: 0.32341631025493384
    mean_drag_N: 0.004369826699823356
    lift_to_drag: 0.7258023662791376
    lift_coefficient: 1.8965359918209659
    aero_power_W: 0.006775030860918305
    damping_power_W: 0.00010500975381550421
    input_power_W: 0.006880040614755393
    rotation_amplitude_deg: 47.591722790485086
    alpha_midstroke_deg: 44.02004991229808
    flip_phase_deg: 6.4915813097306545
    flip_duration: 0.39275000000000004
    floquet_multipliers:
    - [0.0011818594094834163, 0.04100375715566628]
    - [0.0011818594094834163, -0.04100375715566628]
    - [0.0001341557481975037, 0.0009492021696561109]
    - [0.0001341557481975037, -0.0009492021696561109]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.137145286588801e-12}
  stable: true
  collocation_multipliers:
  - [0.0011818594094834163, 0.04100375715566628]
  - [0.0011818594094834163, -0.04100375715566628]
  - [0.0001341557481975037, 0.0009492021696561109]
  - [0.0001341557481975037, -0.0009492021696561109]
  arclength: 0.1995
  newton_iterations: 2
- parameter: 5.22937766727919
  frequency_hz: 5.22937766728
  initial_state: [0.6099409342776244, 0.01856376015772242, 1.1558843691524088, 45.94141627977705]
  metrics:
    stroke_amplitude_deg: 35.011922313663135
    mean_lift_N: 0.0033380122337020508
    mean_lift_gf: 0.34038251938246505
    mean_drag_N: 0.00449916090934948
    lift_to_drag: 0.7419188379694301
    lift_coefficient: 1.8891592416795768
    aero_power_W: 0.00708188047399211
    damping_power_W: 0.00011580796003234947
    input_power_W: 0.007197688434150577
    rotation_amplitude_deg: 47.902288858715764
    alpha_midstroke_deg: 43.825653719358904
    flip_phase_deg: 4.509151361975927
    flip_duration: 0.391
    floquet_multipliers:
    - [-0.02729037508649155, 0.04502230630153854]
    - [-0.02729037508649155, -0.04502230630153854]
    - [0.0002001361085395474, 0.0007124373068542848]
    - [0.0002001361085395474, -0.0007124373068542848]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7522001398346285e-11}
  stable: true
  collocation_multipliers:
  - [-0.02729037508649155, 0.04502230630153854]
  - [-0.02729037508649155, -0.04502230630153854]
  - [0.0002001361085395474, 0.0007124373068542848]
  - [0.0002001361085395474, -0.0007124373068542848]
  arclength: 0.30935
  newton_iterations: 2
- parameter: 5.339651933700004
  frequency_hz: 5.3396519337
  initial_state: [0.6188601534978535, -0.03158791019886638, 1.3285362714052487, 48.819524240828365]
  metrics:
    stroke_amplitude_deg: 35.53205789135
    mean_lift_N: 0.0035682107318120286
    mean_lift_gf: 0.36385623345505635
    mean_drag_N: 0.004661807003027293
    lift_to_drag: 0.7654136538674589
    lift_coefficient: 1.8806000678432098
    aero_power_W: 0.007500813727330373
    damping_power_W: 0.0001296654258857133
    input_power_W: 0.007630479154194653
    rotation_amplitude_deg: 48.22998784642919
    alpha_midstroke_deg: 43.60592562976246
    flip_phase_deg: 2.554067980826457
    flip_duration: 0.38775000000000004
    floquet_multipliers:
    - [-0.06529789241141896, 0.029031526668428766]
    - [-0.06529789241141896, -0.029031526668428766]
    - [0.00019338017745223752, 0.0005125660982232962]
    - [0.00019338017745223752, -0.0005125660982232962]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2824437417506478e-10}
  stable: true
  collocation_multipliers:
  - [-0.06529789241141896, 0.029031526668428766]
  - [-0.06529789241141896, -0.029031526668428766]
  - [0.00019338017745223752, 0.0005125660982232962]
  - [0.00019338017745223752, -0.0005125660982232962]
  arclength: 0.45215500000000003
  newton_iterations: 2
- parameter: 5.489591110978231
  frequency_hz: 5.48959111098
  initial_state: [0.6294111137502891, -0.09692434813392282, 1.736727471116118, 51.29791996230261]
  metrics:
    stroke_amplitude_deg: 36.17059325142515
    mean_lift_N: 0.0038913226742045602
    mean_lift_gf: 0.3968044820815019
    mean_drag_N: 0.0048602645443593705
    lift_to_drag: 0.8006400965808897
    lift_coefficient: 1.8724859040440107
    aero_power_W: 0.008074623164210813
    damping_power_W: 0.00014794439809737327
    input_power_W: 0.008222567562321696
    rotation_amplitude_deg: 48.68226742312398
    alpha_midstroke_deg: 43.22597510603866
    flip_phase_deg: 0.6801041797626097
    flip_duration: 0.21975
    floquet_multipliers:
    - [-0.09768443536623339, 0.02569239823726263]
    - [-0.09768443536623339, -0.02569239823726263]
    - [0.00016005486162879492, 0.00036717830169378477]
    - [0.00016005486162879492, -0.00036717830169378477]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6430489063930947e-12}
  stable: true
  collocation_multipliers:
  - [-0.09768443536623339, 0.02569239823726263]
  - [-0.09768443536623339, -0.02569239823726263]
  - [0.00016005486162879492, 0.00036717830169378477]
  - [0.00016005486162879492, -0.00036717830169378477]
  arclength: 0.6378015
  newton_iterations: 3
- parameter: 5.694735061413862
  frequency_hz: 5.69473506141
  initial_state: [0.6417849401987831, -0.17530530481305945, 2.412400822087795, 53.18632281672317]
  metrics:
    stroke_amplitude_deg: 36.94887461681344
    mean_lift_N: 0.004348432496760829
    mean_lift_gf: 0.44341671179871095
    mean_drag_N: 0.005094602442710759
    lift_to_drag: 0.8535371593091561
    lift_coefficient: 1.8633559533311255
    aero_power_W: 0.00885925668693429
    damping_power_W: 0.00017344784768102463
    input_power_W: 0.009032704534630787
    rotation_amplitude_deg: 49.495478736819685
    alpha_midstroke_deg: 42.41682054397209
    flip_phase_deg: -1.1474309085055043
    flip_duration: 0.20550000000000002
    floquet_multipliers:
    - [-0.07526044338599745, 0.126261163279231]
    - [-0.07526044338599745, -0.126261163279231]
    - [0.00012712655927731142, 0.0002668825481089634]
    - [0.00012712655927731142, -0.0002668825481089634]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7128746105556425e-12}
  stable: true
  collocation_multipliers:
  - [-0.07526044338599745, 0.126261163279231]
  - [-0.07526044338599745, -0.126261163279231]
  - [0.00012712655927731142, 0.0002668825481089634]
  - [0.00012712655927731142, -0.0002668825481089634]
  arclength: 0.8791419500000001
  newton_iterations: 3
- parameter: 5.973609133697549
  frequency_hz: 5.9736091337
  initial_state: [0.6572900042843821, -0.2641772951070257, 3.3384879035874295, 54.67448150479838]
  metrics:
    stroke_amplitude_deg: 37.94739119940115
    mean_lift_N: 0.004994892922314106
    mean_lift_gf: 0.5093373294972398
    mean_drag_N: 0.0053618363142206756
    lift_to_drag: 0.9315638579019353
    lift_coefficient: 1.8441714741649615
    aero_power_W: 0.00992619581521947
    damping_power_W: 0.0002115488660387575
    input_power_W: 0.010137744681276813
    rotation_amplitude_deg: 53.12867553668896
    alpha_midstroke_deg: 40.76674372924564
    flip_phase_deg: -3.047307733660191
    flip_duration: 0.218
    floquet_multipliers:
    - [0.0780316420325243, 0.20258094433429633]
    - [0.0780316420325243, -0.20258094433429633]
    - [0.00010662562557831742, 0.00019664445443674748]
    - [0.00010662562557831742, -0.00019664445443674748]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8332787922651477e-12}
  stable: true
  collocation_multipliers:
  - [0.0780316420325243, 0.20258094433429633]
  - [0.0780316420325243, -0.20258094433429633]
  - [0.00010662562557831742, 0.00019664445443674748]
  - [0.00010662562557831742, -0.00019664445443674748]
  arclength: 1.1928845350000001
  newton_iterations: 3
- parameter: 6.347784283529677
  frequency_hz: 6.34778428353
  initial_state: [0.6793506194455035, -0.36414266640582854, 4.50064312856527, 56.2304539577676]
  metrics:
    stroke_amplitude_deg: 39.35936693715403
    mean_lift_N: 0.0059056106204555935
    mean_lift_gf: 0.6022046897213211
    mean_drag_N: 0.005652827124671403
    lift_to_drag: 1.0447180658826332
    lift_coefficient: 1.794885923061595
    aero_power_W: 0.011369788633233468
    damping_power_W: 0.0002720391470549305
    input_power_W: 0.011641827780312357
    rotation_amplitude_deg: 58.48722147958955
    alpha_midstroke_deg: 37.95294626519061
    flip_phase_deg: -5.179597668663181
    flip_duration: 0.247
    floquet_multipliers:
    - [0.3887716329255919, 0.0]
    - [0.2603888253400138, 0.0]
    - [0.00010622462760761967, 0.00013871482491943697]
    - [0.00010622462760761967, -0.00013871482491943697]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0579657438041364e-12}
  stable: true
  collocation_multipliers:
  - [0.3887716329255919, 0.0]
  - [0.2603888253400138, 0.0]
  - [0.00010622462760761967, 0.00013871482491943697]
  - [0.00010622462760761967, -0.00013871482491943697]
  arclength: 1.6007498955000004
  newton_iterations: 3
- parameter: 6.580592852524975
  frequency_hz: 6.58059285252
  initial_state: [0.6949897585077637, -0.4201879389031605, 5.189893318827258, 57.19947828739135]
  metrics:
    stroke_amplitude_deg: 40.34255264656235
    mean_lift_N: 0.006496776936102531
    mean_lift_gf: 0.662486877384482
    mean_drag_N: 0.005802781466115682
    lift_to_drag: 1.1195970370484072
    lift_coefficient: 1.7488547268663732
    aero_power_W: 0.012281114740271243
    damping_power_W: 0.00031634276981175227
    input_power_W: 0.012597457510122829
    rotation_amplitude_deg: 61.59400001382792
    alpha_midstroke_deg: 35.99067228154745
    flip_phase_deg: -6.390273254860323
    flip_duration: 0.394
    floquet_multipliers:
    - [0.37646296858469674, 0.050524731270554075]
    - [0.37646296858469674, -0.050524731270554075]
    - [0.00011762442550968029, 0.00010214598931827531]
    - [0.00011762442550968029, -0.00010214598931827531]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.16204251574779e-12}
  stable: true
  collocation_multipliers:
  - [0.37646296858469674, 0.050524731270554075]
  - [0.37646296858469674, -0.050524731270554075]
  - [0.00011762442550968029, 0.00010214598931827531]
  - [0.00011762442550968029, -0.00010214598931827531]
  arclength: 1.8507498955000004
  newton_iterations: 2
- parameter: 6.732855177910599
  frequency_hz: 6.73285517791
  initial_state: [0.706328137951417, -0.4555635791667531, 5.639400770582022, 57.85242190279127]
  metrics:
    stroke_amplitude_deg: 41.04776533197708
    mean_lift_N: 0.006894531858244387
    mean_lift_gf: 0.7030465916744645
    mean_drag_N: 0.0058917696678235315
    lift_to_drag: 1.1701971134236964
    lift_coefficient: 1.7125362385480516
    aero_power_W: 0.012889368751745685
    damping_power_W: 0.00034863897305966444
    input_power_W: 0.013238007724859734
    rotation_amplitude_deg: 63.56041991851397
    alpha_midstroke_deg: 34.67747369053731
    flip_phase_deg: -7.151953399684493
    flip_duration: 0.39525
    floquet_multipliers:
    - [0.3366904980953468, 0.2311757501553012]
    - [0.3366904980953468, -0.2311757501553012]
    - [0.00013466766499229085, 6.420155371556108e-05]
    - [0.00013466766499229085, -6.420155371556108e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.108249955367208e-12}
  stable: true
  collocation_multipliers:
  - [0.3366904980953468, 0.2311757501553012]
  - [0.3366904980953468, -0.2311757501553012]
  - [0.00013466766499229085, 6.420155371556108e-05]
  - [0.00013466766499229085, -6.420155371556108e-05]
  arclength: 2.0132498955000004
  newton_iterations: 2
- parameter: 6.831889297900455
  frequency_hz: 6.8318892979
  initial_state: [0.7145569867840937, -0.48064547389377243, 5.982345674192646, 58.25401243212501]
  metrics:
    stroke_amplitude_deg: 41.56364730503576
    mean_lift_N: 0.007168748152667005
    mean_lift_gf: 0.7310088718030117
    mean_drag_N: 0.005966232166570076
    lift_to_drag: 1.2015536694724778
    lift_coefficient: 1.686735368642082
    aero_power_W: 0.013338481046972292
    damping_power_W: 0.00037271885144033996
    input_power_W: 0.01371119989845309
    rotation_amplitude_deg: 64.84953841583346
    alpha_midstroke_deg: 33.93718275511992
    flip_phase_deg: -7.655167857328469
    flip_duration: 0.4
    floquet_multipliers:
    - [0.2319799237065028, 0.0]
    - [0.05592974374623668, 0.0]
    - [0.001125466106376735, 0.0]
    - [0.0002561958774398041, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.950756595247757e-12}
  stable: true
  collocation_multipliers:
  - [0.2319799237065028, 0.0]
  - [0.05592974374623668, 0.0]
  - [0.001125466106376735, 0.0]
  - [0.0002561958774398041, 0.0]
  arclength: 2.1188748955000003
  newton_iterations: 3
- parameter: 6.836888155537396
  frequency_hz: 6.83688815554
  initial_state: [0.7156607501524751, -0.48640501541764203, 6.08916412954812, 58.23117862235581]
  metrics:
    stroke_amplitude_deg: 41.64491254127913
    mean_lift_N: 0.007203196202527693
    mean_lift_gf: 0.7345215952978532
    mean_drag_N: 0.00600812129418823
    lift_to_drag: 1.1989099170643378
    lift_coefficient: 1.6857647025872442
    aero_power_W: 0.013450636531514813
    damping_power_W: 0.000377066519534615
    input_power_W: 0.013827703053809216
    rotation_amplitude_deg: 64.99912639334964
    alpha_midstroke_deg: 34.07325699233451
    flip_phase_deg: -7.716133167945328
    flip_duration: 0.40725000000000006
    floquet_multipliers:
    - [1.5151009714416475, 0.0]
    - [0.3386429952722734, 0.0]
    - [1.4753484122435983e-05, 0.0]
    - [0.0004708461252906974, 0.0]
    stable: false
    periodicity_residual: 5.789045487632555e-06
  verification: {status: verified, energy_balance_error: 1.9958395995375487e-10}
  stable: false
  collocation_multipliers:
  - [1.5183494916290643, 0.0]
  - [0.3386074136926322, 0.0]
  - [0.00047182310697000356, 0.0]
  - [1.4743857320654207e-05, 0.0]
  arclength: 2.1360389580000003
  newton_iterations: 5
- parameter: 6.836055247270325
  frequency_hz: 6.83605524727
  initial_state: [0.7159675841380252, -0.48845454086549867, 6.130914239646051, 58.211820912985914]
  metrics:
    stroke_amplitude_deg: 41.66994351631188
    mean_lift_N: 0.007211483625292207
    mean_lift_gf: 0.735366677233531
    mean_drag_N: 0.006027327645651925
    lift_to_drag: 1.1964645111825842
    lift_coefficient: 1.686088015524567
    aero_power_W: 0.01349266441960424
    damping_power_W: 0.000378513380902288
    input_power_W: 0.013871177812194187
    rotation_amplitude_deg: 65.02689000500715
    alpha_midstroke_deg: 34.14999638983081
    flip_phase_deg: -7.73035331204913
    flip_duration: 0.41050000000000003
    floquet_multipliers:
    - [1.584900411924496, 0.0]
    - [0.32391839954230356, 0.0]
    - [0.0006069184953448861, 0.0]
    - [1.1092102946515246e-05, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.425859216517561e-10}
  stable: false
  collocation_multipliers:
  - [1.584900411924496, 0.0]
  - [0.32391839954230356, 0.0]
  - [0.0006069184953448861, 0.0]
  - [1.1092102946515246e-05, 0.0]
  arclength: 2.147195598625
  newton_iterations: 4
- parameter: 6.835328222546597
  frequency_hz: 6.83532822255
  initial_state: [0.7164078426425862, -0.4910546120847794, 6.1832912938166915, 58.19411603670547]
  metrics:
    stroke_amplitude_deg: 41.704374838966466
    mean_lift_N: 0.007222894441430219
    mean_lift_gf: 0.7365302566554551
    mean_drag_N: 0.006051882616381602
    lift_to_drag: 1.1934954623671734
    lift_coefficient: 1.6863272622417702
    aero_power_W: 0.013546970427287395
    damping_power_W: 0.00038046724239839075
    input_power_W: 0.013927437699352263
    rotation_amplitude_deg: 65.05557354381222
    alpha_midstroke_deg: 34.220721026509096
    flip_phase_deg: -7.74963590004514
    flip_duration: 0.41400000000000003
    floquet_multipliers:
    - [1.1811547028867408, 0.0]
    - [0.3003055236871546, 0.0]
    - [0.0008573115907069798, 0.0]
    - [1.1160741721344427e-05, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.1300742969472817e-09}
  stable: false
  collocation_multipliers:
  - [1.1811547028867408, 0.0]
  - [0.3003055236871546, 0.0]
  - [0.0008573115907069798, 0.0]
  - [1.1160741721344427e-05, 0.0]
  arclength: 2.1616992314375003
  newton_iterations: 4
- parameter: 6.835566770977607
  frequency_hz: 6.83556677098
  initial_state: [0.7170927747158069, -0.49447390086577264, 6.250431050732291, 58.184382763786694]
  metrics:
    stroke_amplitude_deg: 41.7551644113527
    mean_lift_N: 0.007240423421720019
    mean_lift_gf: 0.7383177151953031
    mean_drag_N: 0.006083489754034398
    lift_to_drag: 1.1901759868862072
    lift_coefficient: 1.686192214637625
    aero_power_W: 0.013619728152827021
    damping_power_W: 0.0003832593813417577
    input_power_W: 0.01400298761269005
    rotation_amplitude_deg: 65.08739140952777
    alpha_midstroke_deg: 34.266440965225364
    flip_phase_deg: -7.778859219322684
    flip_duration: 0.41875
    floquet_multipliers:
    - [0.7095573765170065, 0.0]
    - [0.2721704135108099, 0.0]
    - [1.2927819113443353e-05, 0.0]
    - [0.0013003992124141711, 0.0]
    stable: true
    periodicity_residual: 1.9238955647739623e-07
  verification: {status: verified, energy_balance_error: 5.607465543222522e-09}
  stable: true
  collocation_multipliers:
  - [0.7069033177021106, 0.0]
  - [0.27221424913125736, 0.0]
  - [0.001295696083677397, 0.0]
  - [1.2930493726005002e-05, 0.0]
  arclength: 2.1805539540937504
  newton_iterations: 4
- parameter: 6.837923073156999
  frequency_hz: 6.83792307316
  initial_state: [0.718165567000065, -0.4990135633890949, 6.33693401229895, 58.19102995789206]
  metrics:
    stroke_amplitude_deg: 41.83104111322707
    mean_lift_N: 0.007267912643183444
    mean_lift_gf: 0.7411208356761426
    mean_drag_N: 0.006124053779388608
    lift_to_drag: 1.1867813224705273
    lift_coefficient: 1.685297207450694
    aero_power_W: 0.013718451652720138
    damping_power_W: 0.00038730263972660926
    input_power_W: 0.014105755138317438
    rotation_amplitude_deg: 65.1245229730234
    alpha_midstroke_deg: 34.258742305051456
    flip_phase_deg: -7.823870534081637
    flip_duration: 0.42375
    floquet_multipliers:
    - [0.3559883654667889, 0.0]
    - [0.23875597927564668, 0.0]
    - [0.0023231541630392926, 0.0]
    - [1.5664374210697024e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.99663529501846e-08}
  stable: true
  collocation_multipliers:
  - [0.3559883654667889, 0.0]
  - [0.23875597927564668, 0.0]
  - [0.0023231541630392926, 0.0]
  - [1.5664374210697024e-05, 0.0]
  arclength: 2.2050650935468754
  newton_iterations: 5
- parameter: 6.844008805984861
  frequency_hz: 6.84400880598
  initial_state: [0.719820416098615, -0.5050465378937516, 6.448652486073009, 58.224758062998184]
  metrics:
    stroke_amplitude_deg: 41.943809033121646
    mean_lift_N: 0.007310673696908302
    mean_lift_gf: 0.7454812496528684
    mean_drag_N: 0.0061759705431197595
    lift_to_drag: 1.1837287185659653
    lift_coefficient: 1.6831123906012604
    aero_power_W: 0.013853173160250472
    damping_power_W: 0.000393147103920994
    input_power_W: 0.014246319833084138
    rotation_amplitude_deg: 65.16831159501731
    alpha_midstroke_deg: 34.13963818026897
    flip_phase_deg: -7.892139560257025
    flip_duration: 0.42925
    floquet_multipliers:
    - [0.1981562529505036, 0.0]
    - [0.11699821785647345, 0.0]
    - [0.0063752041895170225, 0.0]
    - [1.9595946206162194e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.02595570679928e-08}
  stable: true
  collocation_multipliers:
  - [0.1981562529505036, 0.0]
  - [0.11699821785647345, 0.0]
  - [0.0063752041895170225, 0.0]
  - [1.9595946206162194e-05, 0.0]
  arclength: 2.236929574835938
  newton_iterations: 5
- parameter: 6.856129524400838
  frequency_hz: 6.8561295244
  initial_state: [0.7223271264378793, -0.5130603959938853, 6.593717248230737, 58.29774321847325]
  metrics:
    stroke_amplitude_deg: 42.10987289385736
    mean_lift_N: 0.007376272119642327
    mean_lift_gf: 0.7521704271736349
    mean_drag_N: 0.00624233859855968
    lift_to_drag: 1.1816520368414947
    lift_coefficient: 1.6788952984707781
    aero_power_W: 0.014038019847134497
    damping_power_W: 0.0004015466230056078
    input_power_W: 0.014439564999295239
    rotation_amplitude_deg: 65.2206882616581
    alpha_midstroke_deg: 33.86697318767974
    flip_phase_deg: -7.993580566026964
    flip_duration: 0.26125
    floquet_multipliers:
    - [0.146958740496891, 0.0]
    - [-0.004645647366711566, 0.02685955056566379]
    - [-0.004645647366711566, -0.02685955056566379]
    - [2.4783502389047728e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0186213129290196e-07}
  stable: true
  collocation_multipliers:
  - [0.146958740496891, 0.0]
  - [-0.004645647366711566, 0.02685955056566379]
  - [-0.004645647366711566, -0.02685955056566379]
  - [2.4783502389047728e-05, 0.0]
  arclength: 2.278353400511719
  newton_iterations: 6
- parameter: 6.871266264685564
  frequency_hz: 6.87126626469
  initial_state: [0.7250122272021423, -0.5208190101809701, 6.732459279064938, 58.386188072896246]
  metrics:
    stroke_amplitude_deg: 42.2844892133553
    mean_lift_N: 0.0074474860069614155
    mean_lift_gf: 0.7594322227224807
    mean_drag_N: 0.006304517246228703
    lift_to_drag: 1.1812936210804126
    lift_coefficient: 1.673734366570944
    aero_power_W: 0.014223022946552956
    damping_power_W: 0.0004102102513150715
    input_power_W: 0.014633242698568113
    rotation_amplitude_deg: 65.26698621243405
    alpha_midstroke_deg: 33.531823040650494
    flip_phase_deg: -8.100028915765572
    flip_duration: 0.25275000000000003
    floquet_multipliers:
    - [0.11267864483606715, 0.0]
    - [-0.022922327548246624, 0.014837953030850394]
    - [-0.022922327548246624, -0.014837953030850394]
    - [3.010295482211826e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.492545965929018e-07}
  stable: true
  collocation_multipliers:
  - [0.11267864483606715, 0.0]
  - [-0.022922327548246624, 0.014837953030850394]
  - [-0.022922327548246624, -0.014837953030850394]
  - [3.010295482211826e-05, 0.0]
  arclength: 2.3197772261875
  newton_iterations: 4
- parameter: 6.895346477829924
  frequency_hz: 6.89534647783
  initial_state: [0.7288839241252103, -0.5311281624850804, 6.916435828869807, 58.5158534066161]
  metrics:
    stroke_amplitude_deg: 42.53314718064491
    mean_lift_N: 0.00755159200704796
    mean_lift_gf: 0.7700480803381338
    mean_drag_N: 0.006384872738555052
    lift_to_drag: 1.1827317968998308
    lift_coefficient: 1.6656504420636864
    aero_power_W: 0.014477524797391408
    damping_power_W: 0.0004223477359287496
    input_power_W: 0.014899916320101278
    rotation_amplitude_deg: 65.32468326448154
    alpha_midstroke_deg: 32.94311000481897
    flip_phase_deg: -8.24999728490995
    flip_duration: 0.24500000000000002
    floquet_multipliers:
    - [0.040480876774918184, 0.0]
    - [-0.03059188365962648, 0.023804171470517915]
    - [-0.03059188365962648, -0.023804171470517915]
    - [3.8281641600251696e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9387266464656735e-06}
  stable: true
  collocation_multipliers:
  - [0.040480876774918184, 0.0]
  - [-0.03059188365962648, 0.023804171470517915]
  - [-0.03059188365962648, -0.023804171470517915]
  - [3.8281641600251696e-05, 0.0]
  arclength: 2.373628199566016
  newton_iterations: 4
- parameter: 6.932651152363692
  frequency_hz: 6.93265115236
  initial_state: [0.7344479229699411, -0.544827314869512, 7.1631903783481885, 58.68970086307593]
  metrics:
    stroke_amplitude_deg: 42.88715674211489
    mean_lift_N: 0.007703466461044258
    mean_lift_gf: 0.7855349646458534
    mean_drag_N: 0.006488864520732475
    lift_to_drag: 1.1871825088089027
    lift_coefficient: 1.6532767661072236
    aero_power_W: 0.014830315161834863
    damping_power_W: 0.00043934148743756876
    input_power_W: 0.015269724708486004
    rotation_amplitude_deg: 65.39619536520357
    alpha_midstroke_deg: 32.08833591132678
    flip_phase_deg: -8.459121413786276
    flip_duration: 0.23700000000000004
    floquet_multipliers:
    - [-0.04559697028685762, 0.0871209029623937]
    - [-0.04559697028685762, -0.0871209029623937]
    - [0.004261477496392869, 0.0]
    - [5.119424207298766e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.457134288374825e-06}
  stable: true
  collocation_multipliers:
  - [-0.04559697028685762, 0.0871209029623937]
  - [-0.04559697028685762, -0.0871209029623937]
  - [0.004261477496392869, 0.0]
  - [5.119424207298766e-05, 0.0]
  arclength: 2.443634464958086
  newton_iterations: 4
- parameter: 6.989020539390459
  frequency_hz: 6.98902053939
  initial_state: [0.7424097599775769, -0.5630013302064554, 7.498821435565307, 58.89438208374903]
  metrics:
    stroke_amplitude_deg: 43.390648972151816
    mean_lift_N: 0.00792432880712156
    mean_lift_gf: 0.80805665615899
    mean_drag_N: 0.006623785895001258
    lift_to_drag: 1.1963443463807877
    lift_coefficient: 1.6347454368561876
    aero_power_W: 0.015323428755109968
    damping_power_W: 0.000463078669815526
    input_power_W: 0.01578655803132055
    rotation_amplitude_deg: 65.48343741002478
    alpha_midstroke_deg: 30.815862826033197
    flip_phase_deg: -8.746812804367984
    flip_duration: 0.229
    floquet_multipliers:
    - [-0.05772143273747678, 0.11248289956585629]
    - [-0.05772143273747678, -0.11248289956585629]
    - [0.0014100622710262003, 0.0]
    - [8.33797015953746e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.2056636383580447e-06}
  stable: true
  collocation_multipliers:
  - [-0.05772143273747678, 0.11248289956585629]
  - [-0.05772143273747678, -0.11248289956585629]
  - [0.0014100622710262003, 0.0]
  - [8.33797015953746e-05, 0.0]
  arclength: 2.5346426099677775
  newton_iterations: 4
- parameter: 7.072017888707408
  frequency_hz: 7.07201788871
  initial_state: [0.7537057013910101, -0.5868964643068236, 7.963100732396768, 59.06465804369211]
  metrics:
    stroke_amplitude_deg: 44.10356387508003
    mean_lift_N: 0.008244053659307922
    mean_lift_gf: 0.8406595177056305
    mean_drag_N: 0.006800419979666227
    lift_to_drag: 1.212285959390489
    lift_coefficient: 1.6077529314385555
    aero_power_W: 0.016021586286370924
    damping_power_W: 0.0004960117927187885
    input_power_W: 0.01651720996246022
    rotation_amplitude_deg: 65.59208415913561
    alpha_midstroke_deg: 29.017422632404443
    flip_phase_deg: -9.133968523807505
    flip_duration: 0.221
    floquet_multipliers:
    - [-0.07920567295674447, 0.13936827283764402]
    - [-0.07920567295674447, -0.13936827283764402]
    - [0.00029183197596598944, 0.0]
    - [0.00021629916499564238, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.3497711197855645e-05}
  stable: true
  collocation_multipliers:
  - [-0.07920567295674447, 0.13936827283764402]
  - [-0.07920567295674447, -0.13936827283764402]
  - [0.00029183197596598944, 0.0]
  - [0.00021629916499564238, 0.0]
  arclength: 2.6529531984803763
  newton_iterations: 4
- parameter: 7.128071876464303
  frequency_hz: 7.12807187646
  initial_state: [0.7609431469087589, -0.6011907168583065, 8.265997725213856, 59.032539394955364]
  metrics:
    stroke_amplitude_deg: 44.562353675900454
    mean_lift_N: 0.008458604656311439
    mean_lift_gf: 0.8625376307211371
    mean_drag_N: 0.006911066021030178
    lift_to_drag: 1.2239218422414349
    lift_coefficient: 1.5904898992064551
    aero_power_W: 0.016488839137011144
    damping_power_W: 0.0005165570576725711
    input_power_W: 0.017005783819804814
    rotation_amplitude_deg: 65.65409179357205
    alpha_midstroke_deg: 27.885176191223884
    flip_phase_deg: -9.370539860183987
    flip_duration: 0.2175
    floquet_multipliers:
    - [-0.1040890219424177, 0.17008394211764974]
    - [-0.1040890219424177, -0.17008394211764974]
    - [0.0005301051642058116, 0.0]
    - [7.005049050839285e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.2793722724389846e-05}
  stable: true
  collocation_multipliers:
  - [-0.1040890219424177, 0.17008394211764974]
  - [-0.1040890219424177, -0.17008394211764974]
  - [0.0005301051642058116, 0.0]
  - [7.005049050839285e-05, 0.0]
  arclength: 2.7298550810135653
  newton_iterations: 3
- parameter: 7.178457109415394
  frequency_hz: 7.17845710942
  initial_state: [0.7650789477681931, -0.6091647320066673, 8.552930559543606, 58.187250426656426]
  metrics:
    stroke_amplitude_deg: 44.85183451570648
    mean_lift_N: 0.008651731316053238
    mean_lift_gf: 0.8822310693308355
    mean_drag_N: 0.007025826816018703
    lift_to_drag: 1.2314182433770664
    lift_coefficient: 1.5834084305937082
    aero_power_W: 0.016981035033824494
    damping_power_W: 0.0005280244080062016
    input_power_W: 0.01750920911137658
    rotation_amplitude_deg: 65.69508458775951
    alpha_midstroke_deg: 26.953729474983454
    flip_phase_deg: -9.514396992170239
    flip_duration: 0.21975
    floquet_multipliers:
    - [0.45290036543632894, 0.0]
    - [-0.013865678983122905, 0.026240182933947115]
    - [-0.013865678983122905, -0.026240182933947115]
    - [3.5467393939208946e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.548047198015736e-06}
  stable: true
  collocation_multipliers:
  - [0.45290036543632894, 0.0]
  - [-0.013865678983122905, 0.026240182933947115]
  - [-0.013865678983122905, -0.026240182933947115]
  - [3.5467393939208946e-06, 0.0]
  arclength: 2.7798413046601382
  newton_iterations: 5
- parameter: 7.184795963287606
  frequency_hz: 7.18479596329
  initial_state: [0.7648375287211218, -0.6094127529362378, 8.602110620548089, 57.816045473328444]
  metrics:
    stroke_amplitude_deg: 44.850640474925086
    mean_lift_N: 0.0086763590195873
    mean_lift_gf: 0.8847423961890453
    mean_drag_N: 0.007047512512325661
    lift_to_drag: 1.2311236062955389
    lift_coefficient: 1.5851994331633514
    aero_power_W: 0.017070600689447317
    damping_power_W: 0.0005275489846039449
    input_power_W: 0.01759771449339595
    rotation_amplitude_deg: 65.69795640546629
    alpha_midstroke_deg: 26.8303970249404
    flip_phase_deg: -9.522718676540025
    flip_duration: 0.22175000000000003
    floquet_multipliers:
    - [0.5353828326538598, 0.0]
    - [0.025347411320156454, 0.0]
    - [0.00031972323039614054, 0.0]
    - [0.00031482238785054603, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.4729384913913507e-05}
  stable: true
  collocation_multipliers:
  - [0.5353828326538598, 0.0]
  - [0.025347411320156454, 0.0]
  - [0.00031972323039614054, 0.0]
  - [0.00031482238785054603, 0.0]
  arclength: 2.7960868273452744
  newton_iterations: 5
- parameter: 7.188828145593281
  frequency_hz: 7.18882814559
  initial_state: [0.7646818714918105, -0.6097730039988907, 8.63480032646314, 57.58175028349262]
  metrics:
    stroke_amplitude_deg: 44.85011752022814
    mean_lift_N: 0.008691945432912221
    mean_lift_gf: 0.8863317680260049
    mean_drag_N: 0.007060985902169907
    lift_to_drag: 1.2309818421024046
    lift_coefficient: 1.586303156654951
    aero_power_W: 0.017126796211068517
    damping_power_W: 0.000527284860919179
    input_power_W: 0.017653649709559304
    rotation_amplitude_deg: 65.69906904768051
    alpha_midstroke_deg: 26.759839881064373
    flip_phase_deg: -9.531421748783625
    flip_duration: 0.22325
    floquet_multipliers:
    - [0.46808765000889596, 0.0]
    - [-0.005663088142871776, 0.032701203016423847]
    - [-0.005663088142871776, -0.032701203016423847]
    - [2.681691040183834e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.443474496708858e-05}
  stable: true
  collocation_multipliers:
  - [0.46808765000889596, 0.0]
  - [-0.005663088142871776, 0.032701203016423847]
  - [-0.005663088142871776, -0.032701203016423847]
  - [2.681691040183834e-06, 0.0]
  arclength: 2.806646417090613
  newton_iterations: 4
- parameter: 7.194451507024877
  frequency_hz: 7.19445150702
  initial_state: [0.7645444258677363, -0.610555055943969, 8.6796027098494, 57.28983106878196]
  metrics:
    stroke_amplitude_deg: 44.853498575134985
    mean_lift_N: 0.008713312514753147
    mean_lift_gf: 0.8885106040037267
    mean_drag_N: 0.007078122697678407
    lift_to_drag: 1.2310202700514183
    lift_coefficient: 1.5874784386280782
    aero_power_W: 0.01719975995389619
    damping_power_W: 0.0005271280347983197
    input_power_W: 0.017727183522024265
    rotation_amplitude_deg: 65.70073784530041
    alpha_midstroke_deg: 26.67112825148907
    flip_phase_deg: -9.548207403807218
    flip_duration: 0.22475
    floquet_multipliers:
    - [0.3911301466081847, 0.0]
    - [-0.0012024606850153056, 0.002949726318761304]
    - [-0.0012024606850153056, -0.002949726318761304]
    - [0.0003469675931341473, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6671194800237864e-05}
  stable: true
  collocation_multipliers:
  - [0.3911301466081847, 0.0]
  - [-0.0012024606850153056, 0.002949726318761304]
  - [-0.0012024606850153056, -0.002949726318761304]
  - [0.0003469675931341473, 0.0]
  arclength: 2.820373883759553
  newton_iterations: 4
- parameter: 7.201858136733983
  frequency_hz: 7.20185813673
  initial_state: [0.7644366055053422, -0.6120830060905683, 8.744835575089633, 56.913999100956296]
  metrics:
    stroke_amplitude_deg: 44.86340688084417
    mean_lift_N: 0.00874261865325566
    mean_lift_gf: 0.8914989984608057
    mean_drag_N: 0.007102538818315624
    lift_to_drag: 1.230914589401566
    lift_coefficient: 1.5888411562165736
    aero_power_W: 0.017301175893806395
    damping_power_W: 0.0005273647931896288
    input_power_W: 0.017829044224513035
    rotation_amplitude_deg: 65.70468228345494
    alpha_midstroke_deg: 26.556775668298695
    flip_phase_deg: -9.576847484727082
    flip_duration: 0.22675
    floquet_multipliers:
    - [0.27538918710563987, 0.0]
    - [-0.005571831187171715, 0.016452576403521803]
    - [-0.005571831187171715, -0.016452576403521803]
    - [1.6602368206417533e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.824254125293197e-05}
  stable: true
  collocation_multipliers:
  - [0.27538918710563987, 0.0]
  - [-0.005571831187171715, 0.016452576403521803]
  - [-0.005571831187171715, -0.016452576403521803]
  - [1.6602368206417533e-05, 0.0]
  arclength: 2.8382195904291754
  newton_iterations: 5
- parameter: 7.20654878363814
  frequency_hz: 7.20654878364
  initial_state: [0.764407633137535, -0.613336948629184, 8.790430461148178, 56.67736259945429]
  metrics:
    stroke_amplitude_deg: 44.872859339384114
    mean_lift_N: 0.008761995254177684
    mean_lift_gf: 0.8934748618720647
    mean_drag_N: 0.007119503003540499
    lift_to_drag: 1.2307032176010573
    lift_coefficient: 1.5896204270014558
    aero_power_W: 0.017369911972796324
    damping_power_W: 0.0005277942845320361
    input_power_W: 0.01789762392776963
    rotation_amplitude_deg: 65.70726543334987
    alpha_midstroke_deg: 26.469580938413703
    flip_phase_deg: -9.598493260155044
    flip_duration: 0.22825
    floquet_multipliers:
    - [0.21506658733280318, 0.0]
    - [0.013521259582151893, 0.0]
    - [0.010531156661640598, 0.0]
    - [4.4848906128946306e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.600027303228951e-06}
  stable: true
  collocation_multipliers:
  - [0.21506658733280318, 0.0]
  - [0.013521259582151893, 0.0]
  - [0.010531156661640598, 0.0]
  - [4.4848906128946306e-05, 0.0]
  arclength: 2.84981929976443
  newton_iterations: 4
- parameter: 7.213053409164111
  frequency_hz: 7.21305340916
  initial_state: [0.7644482686549541, -0.615278725589373, 8.852960770805, 56.3810546005839]
  metrics:
    stroke_amplitude_deg: 44.890164000941375
    mean_lift_N: 0.00878883624053422
    mean_lift_gf: 0.8962118807680727
    mean_drag_N: 0.007141922495557935
    lift_to_drag: 1.2305980982012361
    lift_coefficient: 1.5903886353213335
    aero_power_W: 0.017461471839317545
    damping_power_W: 0.0005286204648582737
    input_power_W: 0.017989582002987548
    rotation_amplitude_deg: 65.71369610621598
    alpha_midstroke_deg: 26.32872784536984
    flip_phase_deg: -9.63163108008307
    flip_duration: 0.22975
    floquet_multipliers:
    - [0.155689425372678, 0.0]
    - [0.012807257188790066, 0.023137695112642433]
    - [0.012807257188790066, -0.023137695112642433]
    - [1.2653818083526029e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.836648390084784e-05}
  stable: true
  collocation_multipliers:
  - [0.155689425372678, 0.0]
  - [0.012807257188790066, 0.023137695112642433]
  - [0.012807257188790066, -0.023137695112642433]
  - [1.2653818083526029e-05, 0.0]
  arclength: 2.8648989219002607
  newton_iterations: 4
- parameter: 7.222296512866613
  frequency_hz: 7.22229651287
  initial_state: [0.7646399928663526, -0.6182413970058633, 8.937465195188905, 56.023160649477106]
  metrics:
    stroke_amplitude_deg: 44.92096848781074
    mean_lift_N: 0.00882624285845524
    mean_lift_gf: 0.9000262942447462
    mean_drag_N: 0.007170443569417946
    lift_to_drag: 1.2309200641504667
    lift_coefficient: 1.59088795335196
    aero_power_W: 0.01758084138743453
    damping_power_W: 0.0005300418206574751
    input_power_W: 0.018111141864969427
    rotation_amplitude_deg: 65.72025780681412
    alpha_midstroke_deg: 26.18020665836808
    flip_phase_deg: -9.682329070504215
    flip_duration: 0.23175
    floquet_multipliers:
    - [0.04874239387687919, 0.05233559715347667]
    - [0.04874239387687919, -0.05233559715347667]
    - [0.000641252249894622, 0.0]
    - [0.0004149798625841134, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4281643827390841e-05}
  stable: true
  collocation_multipliers:
  - [0.04874239387687919, 0.05233559715347667]
  - [0.04874239387687919, -0.05233559715347667]
  - [0.000641252249894622, 0.0]
  - [0.0004149798625841134, 0.0]
  arclength: 2.8845024306768408
  newton_iterations: 5
- parameter: 7.234609269128227
  frequency_hz: 7.23460926913
  initial_state: [0.7650225134821745, -0.622756692260362, 9.056432971434262, 55.57419402907249]
  metrics:
    stroke_amplitude_deg: 44.97053215986206
    mean_lift_N: 0.008877627484676985
    mean_lift_gf: 0.9052660678903586
    mean_drag_N: 0.007210206789240299
    lift_to_drag: 1.2312583736051728
    lift_coefficient: 1.5911945189546486
    aero_power_W: 0.01774494866271574
    damping_power_W: 0.0005325698771475138
    input_power_W: 0.018277927385076387
    rotation_amplitude_deg: 65.73002355247321
    alpha_midstroke_deg: 25.95500849101933
    flip_phase_deg: -9.756743979899637
    flip_duration: 0.23425
    floquet_multipliers:
    - [0.033725532275523155, 0.08050611815372093]
    - [0.033725532275523155, -0.08050611815372093]
    - [0.00025031134907734333, 0.0003407042018709182]
    - [0.00025031134907734333, -0.0003407042018709182]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.236824802504361e-05}
  stable: true
  collocation_multipliers:
  - [0.033725532275523155, 0.08050611815372093]
  - [0.033725532275523155, -0.08050611815372093]
  - [0.00025031134907734333, 0.0003407042018709182]
  - [0.00025031134907734333, -0.0003407042018709182]
  arclength: 2.9099869920863948
  newton_iterations: 9
- parameter: 7.241746143346566
  frequency_hz: 7.24174614335
  initial_state: [0.7653029723248056, -0.6256024506824517, 9.127692484841704, 55.329066463636046]
  metrics:
    stroke_amplitude_deg: 45.00306013085373
    mean_lift_N: 0.008908033920437056
    mean_lift_gf: 0.9083666614427002
    mean_drag_N: 0.007233772962742941
    lift_to_drag: 1.2314505813656693
    lift_coefficient: 1.5911962539741078
    aero_power_W: 0.017841595666221434
    damping_power_W: 0.000534304055504502
    input_power_W: 0.01837612753891671
    rotation_amplitude_deg: 65.73721684043453
    alpha_midstroke_deg: 25.825830271582472
    flip_phase_deg: -9.802550687912117
    flip_duration: 0.23550000000000001
    floquet_multipliers:
    - [-0.001090644443985253, 0.09461353418700626]
    - [-0.001090644443985253, -0.09461353418700626]
    - [0.0020355932954791633, 0.0]
    - [7.408174256535519e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2397453723069668e-05}
  stable: true
  collocation_multipliers:
  - [-0.001090644443985253, 0.09461353418700626]
  - [-0.001090644443985253, -0.09461353418700626]
  - [0.0020355932954791633, 0.0]
  - [7.408174256535519e-05, 0.0]
  arclength: 2.925277728932127
  newton_iterations: 4
- parameter: 7.251048398548185
  frequency_hz: 7.25104839855
  initial_state: [0.7657209379802098, -0.6295608922651629, 9.224137506819897, 55.018662836054375]
  metrics:
    stroke_amplitude_deg: 45.04926597371478
    mean_lift_N: 0.008948586599302637
    mean_lift_gf: 0.9125018838545922
    mean_drag_N: 0.007265679550095827
    lift_to_drag: 1.231624177422553
    lift_coefficient: 1.5910725038678109
    aero_power_W: 0.01797131646658559
    damping_power_W: 0.0005368767999752919
    input_power_W: 0.018507505800578288
    rotation_amplitude_deg: 65.7471334693759
    alpha_midstroke_deg: 25.633991448819508
    flip_phase_deg: -9.86492921400704
    flip_duration: 0.23700000000000004
    floquet_multipliers:
    - [-0.00023353076808967088, 0.1012828153437455]
    - [-0.00023353076808967088, -0.1012828153437455]
    - [-0.0003426923478791886, 0.00011141052895587383]
    - [-0.0003426923478791886, -0.00011141052895587383]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.714525285049002e-05}
  stable: true
  collocation_multipliers:
  - [-0.00023353076808967088, 0.1012828153437455]
  - [-0.00023353076808967088, -0.1012828153437455]
  - [-0.0003426923478791886, 0.00011141052895587383]
  - [-0.0003426923478791886, -0.00011141052895587383]
  arclength: 2.945155686831579
  newton_iterations: 4
- parameter: 7.264146767865262
  frequency_hz: 7.26414676787
  initial_state: [0.7664221300616232, -0.6350543364790963, 9.35089367852452, 54.65189797486497]
  metrics:
    stroke_amplitude_deg: 45.118293773447604
    mean_lift_N: 0.009004272701603517
    mean_lift_gf: 0.9181802859899677
    mean_drag_N: 0.007305395242760573
    lift_to_drag: 1.2325510670386357
    lift_coefficient: 1.5903278144927788
    aero_power_W: 0.018137818207700898
    damping_power_W: 0.0005405024116873567
    input_power_W: 0.018678689443703635
    rotation_amplitude_deg: 65.75857386693994
    alpha_midstroke_deg: 25.44738449170984
    flip_phase_deg: -9.952568665482627
    flip_duration: 0.23900000000000002
    floquet_multipliers:
    - [-0.016841329302443815, 0.10721521911083223]
    - [-0.016841329302443815, -0.10721521911083223]
    - [-0.00026718028049503714, 0.0002013148755635351]
    - [-0.00026718028049503714, -0.0002013148755635351]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9745727690981533e-05}
  stable: true
  collocation_multipliers:
  - [-0.016841329302443815, 0.10721521911083223]
  - [-0.016841329302443815, -0.10721521911083223]
  - [-0.00026718028049503714, 0.0002013148755635351]
  - [-0.00026718028049503714, -0.0002013148755635351]
  arclength: 2.9709970321008665
  newton_iterations: 5
- parameter: 7.2721657596079154
  frequency_hz: 7.27216575961
  initial_state: [0.7668893017463767, -0.6386643219314806, 9.433395677827168, 54.42716486766514]
  metrics:
    stroke_amplitude_deg: 45.16392305484601
    mean_lift_N: 0.009039555558720158
    mean_lift_gf: 0.92177813613417
    mean_drag_N: 0.007331661563836586
    lift_to_drag: 1.232947740428685
    lift_coefficient: 1.5898230629692403
    aero_power_W: 0.01824592896790478
    damping_power_W: 0.0005430260213178141
    input_power_W: 0.018789068704124858
    rotation_amplitude_deg: 65.76777732367985
    alpha_midstroke_deg: 25.329273489722603
    flip_phase_deg: -10.00845748111339
    flip_duration: 0.23975
    floquet_multipliers:
    - [-0.039778719361857215, 0.109234325029826]
    - [-0.039778719361857215, -0.109234325029826]
    - [0.00023086101965708963, 0.00020607279203807108]
    - [0.00023086101965708963, -0.00020607279203807108]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.052184068090406e-06}
  stable: true
  collocation_multipliers:
  - [-0.039778719361857215, 0.109234325029826]
  - [-0.039778719361857215, -0.109234325029826]
  - [0.00023086101965708963, 0.00020607279203807108]
  - [0.00023086101965708963, -0.00020607279203807108]
  arclength: 2.9877939065259036
  newton_iterations: 3
- parameter: 7.282806623784434
  frequency_hz: 7.28280662378
  initial_state: [0.7675570120389792, -0.6435394468869531, 9.542898460331136, 54.147235830548006]
  metrics:
    stroke_amplitude_deg: 45.22716673905054
    mean_lift_N: 0.009086682660949134
    mean_lift_gf: 0.9265837631555255
    mean_drag_N: 0.007366134197220009
    lift_to_drag: 1.233575498037826
    lift_coefficient: 1.5889916351192823
    aero_power_W: 0.018388417807197188
    damping_power_W: 0.0005465340021511028
    input_power_W: 0.01893481820975432
    rotation_amplitude_deg: 65.77768625322334
    alpha_midstroke_deg: 25.200748062227937
    flip_phase_deg: -10.083319517851505
    flip_duration: 0.24125000000000002
    floquet_multipliers:
    - [-0.03628103029569464, 0.11089744648080486]
    - [-0.03628103029569464, -0.11089744648080486]
    - [-0.00017442757650915894, 0.0002533997825503178]
    - [-0.00017442757650915894, -0.0002533997825503178]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.055763223620266e-06}
  stable: true
  collocation_multipliers:
  - [-0.03628103029569464, 0.11089744648080486]
  - [-0.03628103029569464, -0.11089744648080486]
  - [-0.00017442757650915894, 0.0002533997825503178]
  - [-0.00017442757650915894, -0.0002533997825503178]
  arclength: 3.009629843278452
  newton_iterations: 4
- parameter: 7.2971549460978435
  frequency_hz: 7.2971549461
  initial_state: [0.7685332669088498, -0.6501562778514999, 9.68841824703176, 53.80540366052482]
  metrics:
    stroke_amplitude_deg: 45.31621440318147
    mean_lift_N: 0.00915025649057302
    mean_lift_gf: 0.9330664896343829
    mean_drag_N: 0.007410975976573982
    lift_to_drag: 1.234689805971155
    lift_coefficient: 1.58756478597458
    aero_power_W: 0.0185758805596388
    damping_power_W: 0.0005514156228576395
    input_power_W: 0.019127562244656678
    rotation_amplitude_deg: 65.79336051718352
    alpha_midstroke_deg: 25.10699963698034
    flip_phase_deg: -10.184278304707009
    flip_duration: 0.24300000000000002
    floquet_multipliers:
    - [-0.04689556452310152, 0.11146336624918324]
    - [-0.04689556452310152, -0.11146336624918324]
    - [-0.0001602065560250557, 0.0002456551342279747]
    - [-0.0001602065560250557, -0.0002456551342279747]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3909883383722677e-05}
  stable: true
  collocation_multipliers:
  - [-0.04689556452310152, 0.11146336624918324]
  - [-0.04689556452310152, -0.11146336624918324]
  - [-0.0001602065560250557, 0.0002456551342279747]
  - [-0.0001602065560250557, -0.0002456551342279747]
  arclength: 3.0380165610567644
  newton_iterations: 4
- parameter: 7.316309338442696
  frequency_hz: 7.31630933844
  initial_state: [0.7699468531397532, -0.6592861302820379, 9.887299552865622, 53.37779804489959]
  metrics:
    stroke_amplitude_deg: 45.442570592400656
    mean_lift_N: 0.009236969601119792
    mean_lift_gf: 0.9419087661046119
    mean_drag_N: 0.0074721258517310655
    lift_to_drag: 1.236190313761895
    lift_coefficient: 1.5853756573500681
    aero_power_W: 0.018831124248146938
    damping_power_W: 0.0005584642226641747
    input_power_W: 0.019389644488451867
    rotation_amplitude_deg: 65.81409644505364
    alpha_midstroke_deg: 25.06876148666375
    flip_phase_deg: -10.320569024217804
    flip_duration: 0.24475
    floquet_multipliers:
    - [-0.07322719949079491, 0.11006409289947972]
    - [-0.07322719949079491, -0.11006409289947972]
    - [5.088650420392592e-05, 0.0002615634330481683]
    - [5.088650420392592e-05, -0.0002615634330481683]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8890493988815796e-06}
  stable: true
  collocation_multipliers:
  - [-0.07322719949079491, 0.11006409289947972]
  - [-0.07322719949079491, -0.11006409289947972]
  - [5.088650420392592e-05, 0.0002615634330481683]
  - [5.088650420392592e-05, -0.0002615634330481683]
  arclength: 3.074919294168571
  newton_iterations: 5
- parameter: 7.3281758506654375
  frequency_hz: 7.32817585067
  initial_state: [0.7708788879873232, -0.6650033693825598, 10.01075816234201, 53.13379291826748]
  metrics:
    stroke_amplitude_deg: 45.524172127859494
    mean_lift_N: 0.009291254896317703
    mean_lift_gf: 0.9474443256685722
    mean_drag_N: 0.007509677114088163
    lift_to_drag: 1.2372376009199249
    lift_coefficient: 1.5838391274753907
    aero_power_W: 0.018988958708136924
    damping_power_W: 0.0005630274156269073
    input_power_W: 0.019551917960725786
    rotation_amplitude_deg: 65.82700502726328
    alpha_midstroke_deg: 25.05488214264617
    flip_phase_deg: -10.404708729060387
    flip_duration: 0.24575000000000002
    floquet_multipliers:
    - [-0.08254226809611508, 0.10838248778877903]
    - [-0.08254226809611508, -0.10838248778877903]
    - [5.4680010538321855e-05, 0.0002509646848208796]
    - [5.4680010538321855e-05, -0.0002509646848208796]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.486258390755373e-06}
  stable: true
  collocation_multipliers:
  - [-0.08254226809611508, 0.10838248778877903]
  - [-0.08254226809611508, -0.10838248778877903]
  - [5.4680010538321855e-05, 0.0002509646848208796]
  - [5.4680010538321855e-05, -0.0002509646848208796]
  arclength: 3.098906070691245
  newton_iterations: 4
- parameter: 7.343934740510914
  frequency_hz: 7.34393474051
  initial_state: [0.7721764138812176, -0.6726750817293075, 10.17593696442253, 52.828846464122016]
  metrics:
    stroke_amplitude_deg: 45.63631630003715
    mean_lift_N: 0.009364189976436718
    mean_lift_gf: 0.9548816340377925
    mean_drag_N: 0.007559649011108762
    lift_to_drag: 1.2387069773578399
    lift_coefficient: 1.581626766207479
    aero_power_W: 0.01919970665758307
    damping_power_W: 0.0005693076653696975
    input_power_W: 0.019768763566309383
    rotation_amplitude_deg: 65.84548761938674
    alpha_midstroke_deg: 25.02422323190143
    flip_phase_deg: -10.516016286908886
    flip_duration: 0.2465
    floquet_multipliers:
    - [-0.08441225369860583, 0.10750450597402365]
    - [-0.08441225369860583, -0.10750450597402365]
    - [-2.4642834537177413e-05, 0.00025258777019435043]
    - [-2.4642834537177413e-05, -0.00025258777019435043]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2684487957056448e-05}
  stable: true
  collocation_multipliers:
  - [-0.08441225369860583, 0.10750450597402365]
  - [-0.08441225369860583, -0.10750450597402365]
  - [-2.4642834537177413e-05, 0.00025258777019435043]
  - [-2.4642834537177413e-05, -0.00025258777019435043]
  arclength: 3.130088880170721
  newton_iterations: 4
- parameter: 7.365224515878472
  frequency_hz: 7.36522451588
  initial_state: [0.774024496265669, -0.6830292522349122, 10.397974913508824, 52.45607156163772]
  metrics:
    stroke_amplitude_deg: 45.79310747001327
    mean_lift_N: 0.00946357833761137
    mean_lift_gf: 0.9650164263649024
    mean_drag_N: 0.0076257744606950395
    lift_to_drag: 1.240998981334786
    lift_coefficient: 1.578322478987686
    aero_power_W: 0.019482103838451503
    damping_power_W: 0.000578025335101561
    input_power_W: 0.020060229586232645
    rotation_amplitude_deg: 65.86681546124169
    alpha_midstroke_deg: 24.994970007347725
    flip_phase_deg: -10.66407060949254
    flip_duration: 0.24725000000000003
    floquet_multipliers:
    - [-0.0858697512924763, 0.10643940060659836]
    - [-0.0858697512924763, -0.10643940060659836]
    - [-0.00012592393036729702, 0.00021354218383333107]
    - [-0.00012592393036729702, -0.00021354218383333107]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.0055598391185385e-06}
  stable: true
  collocation_multipliers:
  - [-0.0858697512924763, 0.10643940060659836]
  - [-0.0858697512924763, -0.10643940060659836]
  - [-0.00012592393036729702, 0.00021354218383333107]
  - [-0.00012592393036729702, -0.00021354218383333107]
  arclength: 3.1706265324940404
  newton_iterations: 5
- parameter: 7.378403214152865
  frequency_hz: 7.37840321415
  initial_state: [0.7752164416719787, -0.6894653416152812, 10.536309577255809, 52.24086881973687]
  metrics:
    stroke_amplitude_deg: 45.89323561731981
    mean_lift_N: 0.009525910592223507
    mean_lift_gf: 0.9713725474268488
    mean_drag_N: 0.007666606142893257
    lift_to_drag: 1.242519886202029
    lift_coefficient: 1.5761478240102005
    aero_power_W: 0.019658156607521307
    damping_power_W: 0.0005836056570441571
    input_power_W: 0.02024195077305449
    rotation_amplitude_deg: 65.88227299866104
    alpha_midstroke_deg: 24.9871477215979
    flip_phase_deg: -10.754548521547903
    flip_duration: 0.24750000000000003
    floquet_multipliers:
    - [-0.11256988186170863, 0.09926001985325321]
    - [-0.11256988186170863, -0.09926001985325321]
    - [4.6349963170831496e-05, 0.0002201756155914428]
    - [4.6349963170831496e-05, -0.0002201756155914428]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.312762941643552e-06}
  stable: true
  collocation_multipliers:
  - [-0.11256988186170863, 0.09926001985325321]
  - [-0.11256988186170863, -0.09926001985325321]
  - [4.6349963170831496e-05, 0.0002201756155914428]
  - [4.6349963170831496e-05, -0.0002201756155914428]
  arclength: 3.196976006504198
  newton_iterations: 3
- parameter: 7.395798675777429
  frequency_hz: 7.39579867578
  initial_state: [0.7768471429860462, -0.6980794639730195, 10.722936274604464, 51.965982115928526]
  metrics:
    stroke_amplitude_deg: 46.02985655740458
    mean_lift_N: 0.009609848887615579
    mean_lift_gf: 0.9799318714969515
    mean_drag_N: 0.007721796964192229
    lift_to_drag: 1.244509397511834
    lift_coefficient: 1.5731847420504315
    aero_power_W: 0.019896577799621843
    damping_power_W: 0.0005912995411481465
    input_power_W: 0.020487397738443224
    rotation_amplitude_deg: 65.90045483377997
    alpha_midstroke_deg: 25.001927688545873
    flip_phase_deg: -10.873229265091986
    flip_duration: 0.24775
    floquet_multipliers:
    - [-0.14481432292855023, 0.0832979219988669]
    - [-0.14481432292855023, -0.0832979219988669]
    - [0.0003504343726408634, 0.0]
    - [0.00011531198173074032, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.340962639024705e-05}
  stable: true
  collocation_multipliers:
  - [-0.14481432292855023, 0.0832979219988669]
  - [-0.14481432292855023, -0.0832979219988669]
  - [0.0003504343726408634, 0.0]
  - [0.00011531198173074032, 0.0]
  arclength: 3.2312303227174026
  newton_iterations: 4
- parameter: 7.419341433388505
  frequency_hz: 7.41934143339
  initial_state: [0.7791422063512429, -0.7095363980193304, 10.97132472371488, 51.6378851994471]
  metrics:
    stroke_amplitude_deg: 46.21886100363059
    mean_lift_N: 0.009723835204325397
    mean_lift_gf: 0.9915552410176153
    mean_drag_N: 0.0077935744766998265
    lift_to_drag: 1.2476733536577347
    lift_coefficient: 1.5688483623217009
    aero_power_W: 0.020213250651567108
    damping_power_W: 0.0006017699960794325
    input_power_W: 0.020814991192421584
    rotation_amplitude_deg: 65.92654236277824
    alpha_midstroke_deg: 24.98330716170516
    flip_phase_deg: -11.02902932728992
    flip_duration: 0.24625000000000002
    floquet_multipliers:
    - [-0.0564626845439838, 0.10220847903019652]
    - [-0.0564626845439838, -0.10220847903019652]
    - [-0.00028228655271229144, 7.009175283245249e-06]
    - [-0.00028228655271229144, -7.009175283245249e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.4150966812584642e-06}
  stable: true
  collocation_multipliers:
  - [-0.0564626845439838, 0.10220847903019652]
  - [-0.0564626845439838, -0.10220847903019652]
  - [-0.00028228655271229144, 7.009175283245249e-06]
  - [-0.00028228655271229144, -7.009175283245249e-06]
  arclength: 3.275760933794569
  newton_iterations: 5
- parameter: 7.434057936389857
  frequency_hz: 7.43405793639
  initial_state: [0.780630142274726, -0.7165501518704662, 11.12342780443268, 51.4597551685311]
  metrics:
    stroke_amplitude_deg: 46.33925913106937
    mean_lift_N: 0.009795193162317428
    mean_lift_gf: 0.9988317276865625
    mean_drag_N: 0.007836401350599697
    lift_to_drag: 1.2499606291308485
    lift_coefficient: 1.565941454115164
    aero_power_W: 0.020406723361337507
    damping_power_W: 0.0006083211478330118
    input_power_W: 0.021016221280478323
    rotation_amplitude_deg: 65.94051051392503
    alpha_midstroke_deg: 24.98048340852697
    flip_phase_deg: -11.123339133143507
    flip_duration: 0.24450000000000002
    floquet_multipliers:
    - [-0.07273943597511776, 0.10353365849486573]
    - [-0.07273943597511776, -0.10353365849486573]
    - [-0.0002521830292282603, 5.933396148653092e-05]
    - [-0.0002521830292282603, -5.933396148653092e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.599347723357692e-05}
  stable: true
  collocation_multipliers:
  - [-0.07273943597511776, 0.10353365849486573]
  - [-0.07273943597511776, -0.10353365849486573]
  - [-0.0002521830292282603, 5.933396148653092e-05]
  - [-0.0002521830292282603, -5.933396148653092e-05]
  arclength: 3.3047058309947266
  newton_iterations: 3
- parameter: 7.4534811931270015
  frequency_hz: 7.45348119313
  initial_state: [0.782644102248679, -0.7259091749501401, 11.329497499383299, 51.227733456402945]
  metrics:
    stroke_amplitude_deg: 46.502658031863206
    mean_lift_N: 0.009891403958815659
    mean_lift_gf: 1.0086424985918392
    mean_drag_N: 0.007894872889443169
    lift_to_drag: 1.2528895774930338
    lift_coefficient: 1.5620561286491186
    aero_power_W: 0.02067078055192012
    damping_power_W: 0.0006173253468925361
    input_power_W: 0.02128965048430871
    rotation_amplitude_deg: 65.9639730194019
    alpha_midstroke_deg: 24.960830559224704
    flip_phase_deg: -11.24634534041707
    flip_duration: 0.2415
    floquet_multipliers:
    - [-0.18803126585852345, 0.047328003825536376]
    - [-0.18803126585852345, -0.047328003825536376]
    - [0.0006600780913882066, 0.0]
    - [4.256464777948096e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.255100299524852e-05}
  stable: true
  collocation_multipliers:
  - [-0.18803126585852345, 0.047328003825536376]
  - [-0.18803126585852345, -0.047328003825536376]
  - [0.0006600780913882066, 0.0]
  - [4.256464777948096e-05, 0.0]
  arclength: 3.342334197354932
  newton_iterations: 4
- parameter: 7.479248638415422
  frequency_hz: 7.47924863842
  initial_state: [0.7854100579222288, -0.7386470852139253, 11.617315194059064, 50.912509632741546]
  metrics:
    stroke_amplitude_deg: 46.72918043177972
    mean_lift_N: 0.01002375536388344
    mean_lift_gf: 1.0221385859476415
    mean_drag_N: 0.00797795419344765
    lift_to_drag: 1.2564318020421854
    lift_coefficient: 1.5568642985296706
    aero_power_W: 0.0210446179621816
    damping_power_W: 0.0006301289334480106
    input_power_W: 0.02167321910910129
    rotation_amplitude_deg: 65.99345013578352
    alpha_midstroke_deg: 24.9540403351497
    flip_phase_deg: -11.40785632194143
    flip_duration: 0.23550000000000001
    floquet_multipliers:
    - [-0.1821605056673155, 0.05201932463359693]
    - [-0.1821605056673155, -0.05201932463359693]
    - [0.00016265813873373976, 4.184704570072894e-05]
    - [0.00016265813873373976, -4.184704570072894e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.049190619209294e-05}
  stable: true
  collocation_multipliers:
  - [-0.1821605056673155, 0.05201932463359693]
  - [-0.1821605056673155, -0.05201932463359693]
  - [0.00016265813873373976, 4.184704570072894e-05]
  - [0.00016265813873373976, -4.184704570072894e-05]
  arclength: 3.391251073623199
  newton_iterations: 5
- parameter: 7.514913019378322
  frequency_hz: 7.51491301938
  initial_state: [0.7894049352132998, -0.755325954146795, 11.995524167733736, 50.584246920093484]
  metrics:
    stroke_amplitude_deg: 47.04683601519806
    mean_lift_N: 0.010205467448965612
    mean_lift_gf: 1.0406680618728732
    mean_drag_N: 0.00808185033268299
    lift_to_drag: 1.262763727224039
    lift_coefficient: 1.548947553986716
    aero_power_W: 0.021533485551751975
    damping_power_W: 0.000647301794997558
    input_power_W: 0.022181124754555387
    rotation_amplitude_deg: 66.03078028126679
    alpha_midstroke_deg: 24.967591524732534
    flip_phase_deg: -11.616642036225953
    flip_duration: 0.22575000000000003
    floquet_multipliers:
    - [-0.11825982264671572, 0.08917493803176067]
    - [-0.11825982264671572, -0.08917493803176067]
    - [-0.0001391430444972258, 0.00015687137823054362]
    - [-0.0001391430444972258, -0.00015687137823054362]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.521148316809905e-05}
  stable: true
  collocation_multipliers:
  - [-0.11825982264671572, 0.08917493803176067]
  - [-0.11825982264671572, -0.08917493803176067]
  - [-0.0001391430444972258, 0.00015687137823054362]
  - [-0.0001391430444972258, -0.00015687137823054362]
  arclength: 3.4548430127719465
  newton_iterations: 6
- parameter: 7.550087472159739
  frequency_hz: 7.55008747216
  initial_state: [0.7935203458595779, -0.7718178019076011, 12.382590366311586, 50.277983812909284]
  metrics:
    stroke_amplitude_deg: 47.37469957941318
    mean_lift_N: 0.01039106697105598
    mean_lift_gf: 1.0595939460525234
    mean_drag_N: 0.008188646530669415
    lift_to_drag: 1.2689602527276895
    lift_coefficient: 1.5409048095023645
    aero_power_W: 0.022041311802599408
    damping_power_W: 0.0006652059815974604
    input_power_W: 0.0227054754963905
    rotation_amplitude_deg: 66.06955150722837
    alpha_midstroke_deg: 24.97373001211939
    flip_phase_deg: -11.814259485990702
    flip_duration: 0.217
    floquet_multipliers:
    - [-0.20522993186691407, 0.020799596720439083]
    - [-0.20522993186691407, -0.020799596720439083]
    - [0.00036575986025405056, 0.0]
    - [5.812448496745469e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.590468966541683e-05}
  stable: true
  collocation_multipliers:
  - [-0.20522993186691407, 0.020799596720439083]
  - [-0.20522993186691407, -0.020799596720439083]
  - [0.00036575986025405056, 0.0]
  - [5.812448496745469e-05, 0.0]
  arclength: 3.5184349519206934
  newton_iterations: 6
- parameter: 7.585201846320246
  frequency_hz: 7.58520184632
  initial_state: [0.7978069540817257, -0.7876678057524773, 12.763221472191006, 50.03833996847905]
  metrics:
    stroke_amplitude_deg: 47.7107652690911
    mean_lift_N: 0.010578505602268314
    mean_lift_gf: 1.0787073671710843
    mean_drag_N: 0.008290549192337113
    lift_to_drag: 1.275971634309334
    lift_coefficient: 1.5323918805540617
    aero_power_W: 0.022543333604157705
    damping_power_W: 0.000683126247373396
    input_power_W: 0.023226355797956254
    rotation_amplitude_deg: 66.10668082880017
    alpha_midstroke_deg: 24.950389372959233
    flip_phase_deg: -11.998771095445893
    flip_duration: 0.20925000000000002
    floquet_multipliers:
    - [-0.07059524154511193, 0.09328800063290257]
    - [-0.07059524154511193, -0.09328800063290257]
    - [-0.00025406036850071715, 1.70198869015889e-05]
    - [-0.00025406036850071715, -1.70198869015889e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.479978510302228e-06}
  stable: true
  collocation_multipliers:
  - [-0.07059524154511193, 0.09328800063290257]
  - [-0.07059524154511193, -0.09328800063290257]
  - [-0.00025406036850071715, 1.70198869015889e-05]
  - [-0.00025406036850071715, -1.70198869015889e-05]
  arclength: 3.5820268910694404
  newton_iterations: 5
- parameter: 7.6067059286740255
  frequency_hz: 7.60670592867
  initial_state: [0.8005247162424254, -0.7970180083458285, 12.992154436410088, 49.92623935226432]
  metrics:
    stroke_amplitude_deg: 47.920629070095345
    mean_lift_N: 0.010694060801122701
    mean_lift_gf: 1.090490718147655
    mean_drag_N: 0.008349986673121843
    lift_to_drag: 1.2807278885302065
    lift_coefficient: 1.526922325471481
    aero_power_W: 0.022846196481681878
    damping_power_W: 0.0006940354321423442
    input_power_W: 0.02354242575063102
    rotation_amplitude_deg: 66.12894684632948
    alpha_midstroke_deg: 24.91504311537576
    flip_phase_deg: -12.10522903910165
    flip_duration: 0.20525000000000002
    floquet_multipliers:
    - [-0.12955746126655088, 0.076879547606951]
    - [-0.12955746126655088, -0.076879547606951]
    - [-0.00010173730050955584, 0.00016615675788250302]
    - [-0.00010173730050955584, -0.00016615675788250302]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.318652334459524e-05}
  stable: true
  collocation_multipliers:
  - [-0.12955746126655088, 0.076879547606951]
  - [-0.12955746126655088, -0.076879547606951]
  - [-0.00010173730050955584, 0.00016615675788250302]
  - [-0.00010173730050955584, -0.00016615675788250302]
  arclength: 3.623361651516126
  newton_iterations: 4
- parameter: 7.635409600430731
  frequency_hz: 7.63540960043
  initial_state: [0.8042270262779121, -0.8096161921141013, 13.311622170139609, 49.76287246073178]
  metrics:
    stroke_amplitude_deg: 48.20951010867746
    mean_lift_N: 0.010853169827123624
    mean_lift_gf: 1.106715323492082
    mean_drag_N: 0.008434745536306585
    lift_to_drag: 1.2867216658057028
    lift_coefficient: 1.5196341822972945
    aero_power_W: 0.023275508657482912
    damping_power_W: 0.0007092986564488622
    input_power_W: 0.02398658177031173
    rotation_amplitude_deg: 66.15700924901078
    alpha_midstroke_deg: 24.904914447392514
    flip_phase_deg: -12.243441816413217
    flip_duration: 0.20075
    floquet_multipliers:
    - [-0.23018358754311985, 0.026481182162731258]
    - [-0.23018358754311985, -0.026481182162731258]
    - [0.000480390660753216, 0.0]
    - [3.188602250195794e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.397704253770841e-05}
  stable: true
  collocation_multipliers:
  - [-0.23018358754311985, 0.026481182162731258]
  - [-0.23018358754311985, -0.026481182162731258]
  - [0.000480390660753216, 0.0]
  - [3.188602250195794e-05, 0.0]
  arclength: 3.677096840096817
  newton_iterations: 4
- parameter: 7.674250876330132
  frequency_hz: 7.67425087633
  initial_state: [0.8094232196995812, -0.826252714775854, 13.75013906213423, 49.57121163166904]
  metrics:
    stroke_amplitude_deg: 48.61304925950755
    mean_lift_N: 0.01107353538174511
    mean_lift_gf: 1.129186356375022
    mean_drag_N: 0.008550474002923598
    lift_to_drag: 1.295078539266808
    lift_coefficient: 1.5094584315783708
    aero_power_W: 0.02387322741749097
    damping_power_W: 0.0007304932668334021
    input_power_W: 0.02460328266371184
    rotation_amplitude_deg: 66.20107026081229
    alpha_midstroke_deg: 24.947982958760345
    flip_phase_deg: -12.418914227887363
    flip_duration: 0.19500000000000003
    floquet_multipliers:
    - [-0.24136742060208188, 0.05691589018947303]
    - [-0.24136742060208188, -0.05691589018947303]
    - [0.0005720475411242924, 0.0]
    - [2.1893800308462705e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.780334025011074e-05}
  stable: true
  collocation_multipliers:
  - [-0.24136742060208188, 0.05691589018947303]
  - [-0.24136742060208188, -0.05691589018947303]
  - [0.0005720475411242924, 0.0]
  - [2.1893800308462705e-05, 0.0]
  arclength: 3.746952585251716
  newton_iterations: 5
- parameter: 7.698224822216152
  frequency_hz: 7.69822482222
  initial_state: [0.8127298379409186, -0.8361600072878673, 14.021489921417297, 49.47352312665026]
  metrics:
    stroke_amplitude_deg: 48.86806202267898
    mean_lift_N: 0.011211809248923324
    mean_lift_gf: 1.1432863667943003
    mean_drag_N: 0.008621429380165406
    lift_to_drag: 1.3004582830217675
    lift_coefficient: 1.5029926546891832
    aero_power_W: 0.024247602431594528
    damping_power_W: 0.0007436967254286173
    input_power_W: 0.02498952219028979
    rotation_amplitude_deg: 66.22690583433643
    alpha_midstroke_deg: 24.91573218732804
    flip_phase_deg: -12.519805815416248
    flip_duration: 0.19175000000000003
    floquet_multipliers:
    - [-0.24380352989708765, 0.06926674948156353]
    - [-0.24380352989708765, -0.06926674948156353]
    - [0.0005901676978390897, 0.0]
    - [1.9512431717160206e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.110847177559561e-05}
  stable: true
  collocation_multipliers:
  - [-0.24380352989708765, 0.06926674948156353]
  - [-0.24380352989708765, -0.06926674948156353]
  - [0.0005901676978390897, 0.0]
  - [1.9512431717160206e-05, 0.0]
  arclength: 3.7923588196024
  newton_iterations: 4
- parameter: 7.730115509166808
  frequency_hz: 7.73011550917
  initial_state: [0.8172065818520259, -0.8487580076956333, 14.380488120011082, 49.36555649635828]
  metrics:
    stroke_amplitude_deg: 49.21131632507291
    mean_lift_N: 0.01139747556791208
    mean_lift_gf: 1.1622190623619768
    mean_drag_N: 0.00871435198505073
    lift_to_drag: 1.3078970860328094
    lift_coefficient: 1.494236394933031
    aero_power_W: 0.02474833679911341
    damping_power_W: 0.0007611218221253932
    input_power_W: 0.02550697915225396
    rotation_amplitude_deg: 66.25973304665717
    alpha_midstroke_deg: 24.905093436023183
    flip_phase_deg: -12.644212183982102
    flip_duration: 0.1885
    floquet_multipliers:
    - [-0.18273055271627586, 0.029195783218772083]
    - [-0.18273055271627586, -0.029195783218772083]
    - [9.846388273441491e-05, 0.00010164041875754724]
    - [9.846388273441491e-05, -0.00010164041875754724]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.72074729055351e-05}
  stable: true
  collocation_multipliers:
  - [-0.18273055271627586, 0.029195783218772083]
  - [-0.18273055271627586, -0.029195783218772083]
  - [9.846388273441491e-05, 0.00010164041875754724]
  - [9.846388273441491e-05, -0.00010164041875754724]
  arclength: 3.851386924258289
  newton_iterations: 4
- parameter: 7.773632207181487
  frequency_hz: 7.77363220718
  initial_state: [0.8234513860034073, -0.8641535295587277, 14.855751876967338, 49.271415815824085]
  metrics:
    stroke_amplitude_deg: 49.682809908992596
    mean_lift_N: 0.011652794421759531
    mean_lift_gf: 1.1882543398366956
    mean_drag_N: 0.00883598243874502
    lift_to_drag: 1.3187887710893396
    lift_coefficient: 1.4821166196956417
    aero_power_W: 0.02542673186713757
    damping_power_W: 0.0007840968868928252
    input_power_W: 0.02621076761616142
    rotation_amplitude_deg: 66.30026238653375
    alpha_midstroke_deg: 24.93716684084658
    flip_phase_deg: -12.78837724538641
    flip_duration: 0.18425000000000002
    floquet_multipliers:
    - [-0.12883037605130115, 0.06435391577615071]
    - [-0.12883037605130115, -0.06435391577615071]
    - [3.5302328842180145e-05, 0.00017253606519744474]
    - [3.5302328842180145e-05, -0.00017253606519744474]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.3325478243041746e-06}
  stable: true
  collocation_multipliers:
  - [-0.12883037605130115, 0.06435391577615071]
  - [-0.12883037605130115, -0.06435391577615071]
  - [3.5302328842180145e-05, 0.00017253606519744474]
  - [3.5302328842180145e-05, -0.00017253606519744474]
  arclength: 3.9281234603109456
  newton_iterations: 5
- parameter: 7.801016536762089
  frequency_hz: 7.80101653676
  initial_state: [0.8272489880661338, -0.8715027640808566, 15.138401221057027, 49.207965694631035]
  metrics:
    stroke_amplitude_deg: 49.967449364821334
    mean_lift_N: 0.011814775744958358
    mean_lift_gf: 1.2047718379832417
    mean_drag_N: 0.008912849779648487
    lift_to_drag: 1.3255890132846289
    lift_coefficient: 1.4752352964938307
    aero_power_W: 0.025857031508215056
    damping_power_W: 0.0007971549006195319
    input_power_W: 0.02665639569357462
    rotation_amplitude_deg: 66.32604199325377
    alpha_midstroke_deg: 24.894097308887783
    flip_phase_deg: -12.847656454331036
    flip_duration: 0.18250000000000002
    floquet_multipliers:
    - [-0.16841384413952262, 0.034142685750972124]
    - [-0.16841384413952262, -0.034142685750972124]
    - [0.0009243605180463108, 0.0]
    - [2.2422896563672567e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.288009997411236e-05}
  stable: true
  collocation_multipliers:
  - [-0.16841384413952262, 0.034142685750972124]
  - [-0.16841384413952262, -0.034142685750972124]
  - [0.0009243605180463108, 0.0]
  - [2.2422896563672567e-05, 0.0]
  arclength: 3.9780022087451723
  newton_iterations: 4
- parameter: 7.820903651274627
  frequency_hz: 7.82090365127
  initial_state: [0.829280081734313, -0.8717003734731699, 15.307431785941418, 49.04703322931151]
  metrics:
    stroke_amplitude_deg: 50.12426407762178
    mean_lift_N: 0.011931922650105793
    mean_lift_gf: 1.2167174978311446
    mean_drag_N: 0.008976469920731605
    lift_to_drag: 1.3292444307698756
    lift_coefficient: 1.4730351505039276
    aero_power_W: 0.026183310686443903
    damping_power_W: 0.0008029357190295632
    input_power_W: 0.02698795364042977
    rotation_amplitude_deg: 66.33787693040203
    alpha_midstroke_deg: 24.87824616713155
    flip_phase_deg: -12.82583435461586
    flip_duration: 0.18250000000000002
    floquet_multipliers:
    - [-0.22582706742013797, 0.08048637132573638]
    - [-0.22582706742013797, -0.08048637132573638]
    - [0.0031238843697503787, 0.0]
    - [3.291533191019065e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.32591481017858e-05}
  stable: true
  collocation_multipliers:
  - [-0.22582706742013797, 0.08048637132573638]
  - [-0.22582706742013797, -0.08048637132573638]
  - [0.0031238843697503787, 0.0]
  - [3.291533191019065e-06, 0.0]
  arclength: 4.01042339522742
  newton_iterations: 3
- parameter: 7.833537078028937
  frequency_hz: 7.83353707803
  initial_state: [0.8291916342847979, -0.8640880937493689, 15.354008568707348, 48.644446245776734]
  metrics:
    stroke_amplitude_deg: 50.13258133793576
    mean_lift_N: 0.012001422994363761
    mean_lift_gf: 1.2238045606158843
    mean_drag_N: 0.00902687809703958
    lift_to_drag: 1.3295208892097148
    lift_coefficient: 1.476350151796538
    aero_power_W: 0.026402334692727233
    damping_power_W: 0.0008002371524153463
    input_power_W: 0.027202680158120857
    rotation_amplitude_deg: 66.3362445468322
    alpha_midstroke_deg: 24.905989495969713
    flip_phase_deg: -12.725715324646723
    flip_duration: 0.18525
    floquet_multipliers:
    - [0.3072786092895825, 0.0]
    - [0.015080560778684738, 0.0]
    - [0.01348030133127957, 0.0]
    - [9.248608774264005e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.981702451670266e-06}
  stable: true
  collocation_multipliers:
  - [0.3072786092895825, 0.0]
  - [0.015080560778684738, 0.0]
  - [0.01348030133127957, 0.0]
  - [9.248608774264005e-06, 0.0]
  arclength: 4.0314971664408805
  newton_iterations: 5
- parameter: 7.83945435065918
  frequency_hz: 7.83945435066
  initial_state: [0.828895602710586, -0.8596707324084932, 15.361063131142625, 48.37168596441098]
  metrics:
    stroke_amplitude_deg: 50.11897779937727
    mean_lift_N: 0.012030118002850958
    mean_lift_gf: 1.2267306371544777
    mean_drag_N: 0.009047062986138266
    lift_to_drag: 1.329726345586769
    lift_coefficient: 1.478449102102631
    aero_power_W: 0.026490738306868645
    damping_power_W: 0.000797673738770887
    input_power_W: 0.02729135006178673
    rotation_amplitude_deg: 66.3311643899289
    alpha_midstroke_deg: 24.896821295042873
    flip_phase_deg: -12.677373585394937
    flip_duration: 0.187
    floquet_multipliers:
    - [0.04520494102346978, 0.049255663727135635]
    - [0.04520494102346978, -0.049255663727135635]
    - [0.007880206030434518, 0.0]
    - [1.633049614146742e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010765374891852285}
  stable: true
  collocation_multipliers:
  - [0.04520494102346978, 0.049255663727135635]
  - [0.04520494102346978, -0.049255663727135635]
  - [0.007880206030434518, 0.0]
  - [1.633049614146742e-05, 0.0]
  arclength: 4.04519511772963
  newton_iterations: 4
- parameter: 7.846268425127369
  frequency_hz: 7.84626842513
  initial_state: [0.828637719647987, -0.8565893291407269, 15.410133891020312, 47.98342062799751]
  metrics:
    stroke_amplitude_deg: 50.12144129495572
    mean_lift_N: 0.012070698387991234
    mean_lift_gf: 1.2308686848201205
    mean_drag_N: 0.009083408487638379
    lift_to_drag: 1.3288732312785736
    lift_coefficient: 1.4807152329956044
    aero_power_W: 0.02664681372882586
    damping_power_W: 0.000796987495316743
    input_power_W: 0.027439629234950892
    rotation_amplitude_deg: 66.33477389496696
    alpha_midstroke_deg: 24.91707771126421
    flip_phase_deg: -12.643400396731804
    flip_duration: 0.18875000000000003
    floquet_multipliers:
    - [-0.06483608322932082, 0.05347352517088914]
    - [-0.06483608322932082, -0.05347352517088914]
    - [0.0022338641691730826, 0.0]
    - [3.586119595012685e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015204247681291334}
  stable: true
  collocation_multipliers:
  - [-0.06483608322932082, 0.05347352517088914]
  - [-0.06483608322932082, -0.05347352517088914]
  - [0.0022338641691730826, 0.0]
  - [3.586119595012685e-05, 0.0]
  arclength: 4.063002454405004
  newton_iterations: 4
- parameter: 7.856507480265318
  frequency_hz: 7.85650748027
  initial_state: [0.8284513905684958, -0.852577396353002, 15.449779363934955, 47.50070329754262]
  metrics:
    stroke_amplitude_deg: 50.12480126136642
    mean_lift_N: 0.012120408186819297
    mean_lift_gf: 1.235937673601005
    mean_drag_N: 0.009113569129969957
    lift_to_drag: 1.3299299115383187
    lift_coefficient: 1.4827414661787597
    aero_power_W: 0.026796581033901645
    damping_power_W: 0.0007947687993681508
    input_power_W: 0.027594226232389985
    rotation_amplitude_deg: 66.33188649594804
    alpha_midstroke_deg: 24.880646501752057
    flip_phase_deg: -12.613517292421387
    flip_duration: 0.191
    floquet_multipliers:
    - [-0.029819296266437638, 0.06625362818298955]
    - [-0.029819296266437638, -0.06625362818298955]
    - [-0.00021350577839716772, 0.0002478890136367716]
    - [-0.00021350577839716772, -0.0002478890136367716]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010423916568505966}
  stable: true
  collocation_multipliers:
  - [-0.029819296266437638, 0.06625362818298955]
  - [-0.029819296266437638, -0.06625362818298955]
  - [-0.00021350577839716772, 0.0002478890136367716]
  - [-0.00021350577839716772, -0.0002478890136367716]
  arclength: 4.086151992082991
  newton_iterations: 5
- parameter: 7.868587640031859
  frequency_hz: 7.86858764003
  initial_state: [0.8284537422017342, -0.8506521920030142, 15.543136325457843, 46.89815394253393]
  metrics:
    stroke_amplitude_deg: 50.156048400065345
    mean_lift_N: 0.012187112895846702
    mean_lift_gf: 1.2427396609287271
    mean_drag_N: 0.009160841191091718
    lift_to_drag: 1.3303486701306233
    lift_coefficient: 1.4844760906933911
    aero_power_W: 0.02702460314411394
    damping_power_W: 0.0007949862484996175
    input_power_W: 0.02782166615029992
    rotation_amplitude_deg: 66.33693760474739
    alpha_midstroke_deg: 24.85748444723874
    flip_phase_deg: -12.609335129188542
    flip_duration: 0.1935
    floquet_multipliers:
    - [-0.015499166144638764, 0.07533742215169435]
    - [-0.015499166144638764, -0.07533742215169435]
    - [-0.0002854331078367132, 0.00011492848546255535]
    - [-0.0002854331078367132, -0.00011492848546255535]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.464533846185769e-05}
  stable: true
  collocation_multipliers:
  - [-0.015499166144638764, 0.07533742215169435]
  - [-0.015499166144638764, -0.07533742215169435]
  - [-0.0002854331078367132, 0.00011492848546255535]
  - [-0.0002854331078367132, -0.00011492848546255535]
  arclength: 4.116246391064373
  newton_iterations: 5
- parameter: 7.884603851382332
  frequency_hz: 7.88460385138
  initial_state: [0.8287213252601188, -0.850169308118709, 15.682203535819212, 46.13564295846574]
  metrics:
    stroke_amplitude_deg: 50.21672302425766
    mean_lift_N: 0.012276487097857896
    mean_lift_gf: 1.251853293210005
    mean_drag_N: 0.009220375948648087
    lift_to_drag: 1.3314519024203024
    lift_coefficient: 1.485696806585731
    aero_power_W: 0.027324476303375426
    damping_power_W: 0.0007967280195829491
    input_power_W: 0.028123496297023997
    rotation_amplitude_deg: 66.34503983253198
    alpha_midstroke_deg: 24.880560004300904
    flip_phase_deg: -12.632427631563411
    flip_duration: 0.196
    floquet_multipliers:
    - [-0.04397431214775935, 0.08265869999313641]
    - [-0.04397431214775935, -0.08265869999313641]
    - [-6.264210228874938e-05, 0.00024289845536674864]
    - [-6.264210228874938e-05, -0.00024289845536674864]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.149676844641146e-05}
  stable: true
  collocation_multipliers:
  - [-0.04397431214775935, 0.08265869999313641]
  - [-0.04397431214775935, -0.08265869999313641]
  - [-6.264210228874938e-05, 0.00024289845536674864]
  - [-6.264210228874938e-05, -0.00024289845536674864]
  arclength: 4.15536910974017
  newton_iterations: 5
- parameter: 7.894738135905488
  frequency_hz: 7.89473813591
  initial_state: [0.8289910831738037, -0.8509970357410933, 15.788555670429222, 45.65288416265183]
  metrics:
    stroke_amplitude_deg: 50.26668579825454
    mean_lift_N: 0.01233637306609216
    mean_lift_gf: 1.2579599624838411
    mean_drag_N: 0.009262240003991751
    lift_to_drag: 1.3318995254685204
    lift_coefficient: 1.4861549859841796
    aero_power_W: 0.027533821490695946
    damping_power_W: 0.0007989780548639992
    input_power_W: 0.028332030909228492
    rotation_amplitude_deg: 66.35187537901845
    alpha_midstroke_deg: 24.856561682649293
    flip_phase_deg: -12.659170732470232
    flip_duration: 0.197
    floquet_multipliers:
    - [-0.07158663939922184, 0.07147899615466727]
    - [-0.07158663939922184, -0.07147899615466727]
    - [4.3777868193471065e-05, 0.0002265129408642553]
    - [4.3777868193471065e-05, -0.0002265129408642553]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.7129588200550906e-05}
  stable: true
  collocation_multipliers:
  - [-0.07158663939922184, 0.07147899615466727]
  - [-0.07158663939922184, -0.07147899615466727]
  - [4.3777868193471065e-05, 0.0002265129408642553]
  - [4.3777868193471065e-05, -0.0002265129408642553]
  arclength: 4.180798876879439
  newton_iterations: 4
- parameter: 7.907864266429618
  frequency_hz: 7.90786426643
  initial_state: [0.8294312574441257, -0.8527413913189156, 15.930084872551763, 45.05307706427279]
  metrics:
    stroke_amplitude_deg: 50.337626611467094
    mean_lift_N: 0.012414123863011346
    mean_lift_gf: 1.2658883373028857
    mean_drag_N: 0.009314473309164118
    lift_to_drag: 1.3327778663338496
    lift_coefficient: 1.48636257893167
    aero_power_W: 0.02780141341993203
    damping_power_W: 0.000802326168391813
    input_power_W: 0.028600185444752
    rotation_amplitude_deg: 66.36064148668704
    alpha_midstroke_deg: 24.887869685774444
    flip_phase_deg: -12.702783994078954
    flip_duration: 0.1985
    floquet_multipliers:
    - [-0.11577540114351267, 0.02763034273149492]
    - [-0.11577540114351267, -0.02763034273149492]
    - [0.0005487206376558818, 0.0]
    - [6.879653233658712e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012426994848372506}
  stable: true
  collocation_multipliers:
  - [-0.11577540114351267, 0.02763034273149492]
  - [-0.11577540114351267, -0.02763034273149492]
  - [0.0005487206376558818, 0.0]
  - [6.879653233658712e-05, 0.0]
  arclength: 4.213857574160487
  newton_iterations: 4
- parameter: 7.925174810264292
  frequency_hz: 7.92517481026
  initial_state: [0.8301714751048729, -0.85571096294416, 16.109024351645772, 44.322930575606286]
  metrics:
    stroke_amplitude_deg: 50.4373450985753
    mean_lift_N: 0.012513865627448132
    mean_lift_gf: 1.2760591667336074
    mean_drag_N: 0.0093745365056509
    lift_to_drag: 1.3348783291744468
    lift_coefficient: 1.4858737860251305
    aero_power_W: 0.028126171776182284
    damping_power_W: 0.0008067449091773351
    input_power_W: 0.028932389918436684
    rotation_amplitude_deg: 66.3711514184604
    alpha_midstroke_deg: 24.87840524967523
    flip_phase_deg: -12.772436830093179
    flip_duration: 0.2
    floquet_multipliers:
    - [-0.10127561153138895, 0.05567783236075506]
    - [-0.10127561153138895, -0.05567783236075506]
    - [0.000272441844543046, 0.0]
    - [0.00014532285974442632, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.8206823716254743e-05}
  stable: true
  collocation_multipliers:
  - [-0.10127561153138895, 0.05567783236075506]
  - [-0.10127561153138895, -0.05567783236075506]
  - [0.000272441844543046, 0.0]
  - [0.00014532285974442632, 0.0]
  arclength: 4.256833880625851
  newton_iterations: 5
- parameter: 7.9478675307490825
  frequency_hz: 7.94786753075
  initial_state: [0.8313186547305567, -0.861102716863884, 16.365741046495177, 43.393098447724135]
  metrics:
    stroke_amplitude_deg: 50.58545155197054
    mean_lift_N: 0.012649343416517729
    mean_lift_gf: 1.2898740565348747
    mean_drag_N: 0.009456822005012628
    lift_to_drag: 1.337589246135001
    lift_coefficient: 1.484663570809087
    aero_power_W: 0.028573684157993003
    damping_power_W: 0.0008140794551452013
    input_power_W: 0.029388578029279196
    rotation_amplitude_deg: 66.38758394531477
    alpha_midstroke_deg: 24.846129121332595
    flip_phase_deg: -12.879165920811946
    flip_duration: 0.2015
    floquet_multipliers:
    - [-0.14597488917750212, 0.019741734718715598]
    - [-0.14597488917750212, -0.019741734718715598]
    - [0.0013329834716129898, 0.0]
    - [1.7246751215776387e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7711995462333054e-05}
  stable: true
  collocation_multipliers:
  - [-0.14597488917750212, 0.019741734718715598]
  - [-0.14597488917750212, -0.019741734718715598]
  - [0.0013329834716129898, 0.0]
  - [1.7246751215776387e-05, 0.0]
  arclength: 4.312703079030824
  newton_iterations: 5
- parameter: 7.962169259729117
  frequency_hz: 7.96216925973
  initial_state: [0.8321229493033457, -0.8651166380555146, 16.535941479166116, 42.82602034557116]
  metrics:
    stroke_amplitude_deg: 50.686313066213565
    mean_lift_N: 0.012736489230765343
    mean_lift_gf: 1.2987604565030202
    mean_drag_N: 0.00950973176300813
    lift_to_drag: 1.3393110918552893
    lift_coefficient: 1.4836043203217626
    aero_power_W: 0.028863430334785466
    damping_power_W: 0.0008193350011437789
    input_power_W: 0.029683580335386706
    rotation_amplitude_deg: 66.39860070693086
    alpha_midstroke_deg: 24.85231259671566
    flip_phase_deg: -12.952540934731015
    flip_duration: 0.20225
    floquet_multipliers:
    - [-0.14624165337556622, 0.011081246985740503]
    - [-0.14624165337556622, -0.011081246985740503]
    - [0.0011676183532113276, 0.0]
    - [1.8798991675723013e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.745623837328873e-05}
  stable: true
  collocation_multipliers:
  - [-0.14624165337556622, 0.011081246985740503]
  - [-0.14624165337556622, -0.011081246985740503]
  - [0.0011676183532113276, 0.0]
  - [1.8798991675723013e-05, 0.0]
  arclength: 4.349018057994056
  newton_iterations: 4
- parameter: 7.9808313796537735
  frequency_hz: 7.98083137965
  initial_state: [0.8332627871396834, -0.8709116552977432, 16.765217512870258, 42.1074252253478]
  metrics:
    stroke_amplitude_deg: 50.82560735643084
    mean_lift_N: 0.012852132355213253
    mean_lift_gf: 1.310552773394916
    mean_drag_N: 0.009579248838954302
    lift_to_drag: 1.341663899882178
    lift_coefficient: 1.4819253810285886
    aero_power_W: 0.02924810601753998
    damping_power_W: 0.000826821768382126
    input_power_W: 0.03007511806583369
    rotation_amplitude_deg: 66.41546050689955
    alpha_midstroke_deg: 24.912355854264064
    flip_phase_deg: -13.053771766995942
    flip_duration: 0.20275
    floquet_multipliers:
    - [-0.14098488064434347, 0.004587627845528959]
    - [-0.14098488064434347, -0.004587627845528959]
    - [0.0009300201255435953, 0.0]
    - [2.5368910805430142e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.3268217657126395e-06}
  stable: true
  collocation_multipliers:
  - [-0.14098488064434347, 0.004587627845528959]
  - [-0.14098488064434347, -0.004587627845528959]
  - [0.0009300201255435953, 0.0]
  - [2.5368910805430142e-05, 0.0]
  arclength: 4.396227530646257
  newton_iterations: 4
- parameter: 8.005289945637646
  frequency_hz: 8.00528994564
  initial_state: [0.834888183126662, -0.8793202643964162, 17.079060358255038, 41.194338459616134]
  metrics:
    stroke_amplitude_deg: 51.02058331312296
    mean_lift_N: 0.013007804368046195
    mean_lift_gf: 1.326426900934182
    mean_drag_N: 0.00967179282157581
    lift_to_drag: 1.3449217335413162
    lift_coefficient: 1.47935224809232
    aero_power_W: 0.02976738219749974
    damping_power_W: 0.0008376320457041185
    input_power_W: 0.03060344736565495
    rotation_amplitude_deg: 66.43916304674298
    alpha_midstroke_deg: 24.870396237352562
    flip_phase_deg: -13.193280478933088
    flip_duration: 0.203
    floquet_multipliers:
    - [-0.15120544371108685, 0.016892413895932424]
    - [-0.15120544371108685, -0.016892413895932424]
    - [0.0009895667127967059, 0.0]
    - [2.033297239993296e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.1199380585731227e-05}
  stable: true
  collocation_multipliers:
  - [-0.15120544371108685, 0.016892413895932424]
  - [-0.15120544371108685, -0.016892413895932424]
  - [0.0009895667127967059, 0.0]
  - [2.033297239993296e-05, 0.0]
  arclength: 4.457599845094119
  newton_iterations: 5
- parameter: 8.020885999137471
  frequency_hz: 8.02088599914
  initial_state: [0.8359940961028369, -0.8850126267265876, 17.28283020527174, 40.63604067459937]
  metrics:
    stroke_amplitude_deg: 51.15036562667717
    mean_lift_N: 0.013108319390106423
    mean_lift_gf: 1.3366765806984469
    mean_drag_N: 0.009730282129325633
    lift_to_drag: 1.3471674526887443
    lift_coefficient: 1.477465720653174
    aero_power_W: 0.030100529458049932
    damping_power_W: 0.0008448466235498831
    input_power_W: 0.030943649844144834
    rotation_amplitude_deg: 66.45063572559424
    alpha_midstroke_deg: 24.867531247962404
    flip_phase_deg: -13.284815050689131
    flip_duration: 0.20275
    floquet_multipliers:
    - [-0.15507574012112335, 0.020849384875768994]
    - [-0.15507574012112335, -0.020849384875768994]
    - [0.0009068960467598166, 0.0]
    - [2.049978673774283e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.578648490646115e-05}
  stable: true
  collocation_multipliers:
  - [-0.15507574012112335, 0.020849384875768994]
  - [-0.15507574012112335, -0.020849384875768994]
  - [0.0009068960467598166, 0.0]
  - [2.049978673774283e-05, 0.0]
  arclength: 4.49749184948523
  newton_iterations: 4
- parameter: 8.041349179881305
  frequency_hz: 8.04134917988
  initial_state: [0.8375369260701176, -0.8927832158120289, 17.55101822576919, 39.93853298322555]
  metrics:
    stroke_amplitude_deg: 51.326348412904515
    mean_lift_N: 0.013241063961829566
    mean_lift_gf: 1.350212759895537
    mean_drag_N: 0.00980480612529878
    lift_to_drag: 1.3504666785470045
    lift_coefficient: 1.4746769002335929
    aero_power_W: 0.030534637750190358
    damping_power_W: 0.0008545942201263956
    input_power_W: 0.03138901043824673
    rotation_amplitude_deg: 66.47078046242565
    alpha_midstroke_deg: 24.830123005750885
    flip_phase_deg: -13.407324371243817
    flip_duration: 0.20225
    floquet_multipliers:
    - [-0.14739151769277314, 0.015599205954555509]
    - [-0.14739151769277314, -0.015599205954555509]
    - [0.000485468321280278, 0.0]
    - [4.280488644037242e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.057631538164873e-06}
  stable: true
  collocation_multipliers:
  - [-0.14739151769277314, 0.015599205954555509]
  - [-0.14739151769277314, -0.015599205954555509]
  - [0.000485468321280278, 0.0]
  - [4.280488644037242e-05, 0.0]
  arclength: 4.549351455193674
  newton_iterations: 4
- parameter: 8.054720361012143
  frequency_hz: 8.05472036101
  initial_state: [0.8385717001285822, -0.8981090613972287, 17.735002658849602, 39.48194225553175]
  metrics:
    stroke_amplitude_deg: 51.44627338320516
    mean_lift_N: 0.0133305334937957
    mean_lift_gf: 1.3593361131268782
    mean_drag_N: 0.009856330373563886
    lift_to_drag: 1.352484442846004
    lift_coefficient: 1.4728255999228244
    aero_power_W: 0.0308332299465199
    damping_power_W: 0.0008614701026750534
    input_power_W: 0.03169333689338448
    rotation_amplitude_deg: 66.48326745250812
    alpha_midstroke_deg: 24.84146962055253
    flip_phase_deg: -13.488000469177877
    flip_duration: 0.20125000000000004
    floquet_multipliers:
    - [-0.12867215150731878, 0.04414404604672828]
    - [-0.12867215150731878, -0.04414404604672828]
    - [0.00017804454044482426, 0.0]
    - [0.0001319990995334535, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.3010801136523924e-05}
  stable: true
  collocation_multipliers:
  - [-0.12867215150731878, 0.04414404604672828]
  - [-0.12867215150731878, -0.04414404604672828]
  - [0.00017804454044482426, 0.0]
  - [0.0001319990995334535, 0.0]
  arclength: 4.583060198904162
  newton_iterations: 4
- parameter: 8.072391794824346
  frequency_hz: 8.07239179482
  initial_state: [0.8400068900564452, -0.9052902878042997, 17.976758329846533, 38.908453281505395]
  metrics:
    stroke_amplitude_deg: 51.60825789486736
    mean_lift_N: 0.013448938535897847
    mean_lift_gf: 1.3714100672398675
    mean_drag_N: 0.009922122310862154
    lift_to_drag: 1.3554497832761792
    lift_coefficient: 1.4701366925300614
    aero_power_W: 0.03122269534113025
    damping_power_W: 0.0008706627382966173
    input_power_W: 0.03209221219246822
    rotation_amplitude_deg: 66.50181689972439
    alpha_midstroke_deg: 24.821721204966426
    flip_phase_deg: -13.595449653115061
    flip_duration: 0.2005
    floquet_multipliers:
    - [-0.14291176820645432, 0.028170636777357556]
    - [-0.14291176820645432, -0.028170636777357556]
    - [0.0002686929248039393, 0.0]
    - [7.608418264282678e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.570607572263671e-05}
  stable: true
  collocation_multipliers:
  - [-0.14291176820645432, 0.028170636777357556]
  - [-0.14291176820645432, -0.028170636777357556]
  - [0.0002686929248039393, 0.0]
  - [7.608418264282678e-05, 0.0]
  arclength: 4.626881565727797
  newton_iterations: 4
- parameter: 8.095242226374783
  frequency_hz: 8.09524222637
  initial_state: [0.8419988757182317, -0.9147653942576802, 18.28306487977772, 38.23002396563718]
  metrics:
    stroke_amplitude_deg: 51.82312831943992
    mean_lift_N: 0.013601509631853383
    mean_lift_gf: 1.3869679892576348
    mean_drag_N: 0.010000990530383603
    lift_to_drag: 1.3600162494436117
    lift_coefficient: 1.4661983839408936
    aero_power_W: 0.0317084022621401
    damping_power_W: 0.0008824550564046756
    input_power_W: 0.032595912521106066
    rotation_amplitude_deg: 66.52032106861691
    alpha_midstroke_deg: 24.828248628590845
    flip_phase_deg: -13.735330613314812
    flip_duration: 0.19825
    floquet_multipliers:
    - [-0.14408743982513572, 0.13250438468690964]
    - [-0.14408743982513572, -0.13250438468690964]
    - [0.0006937662833784788, 0.0]
    - [1.6022275259659365e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00015508700847135083}
  stable: true
  collocation_multipliers:
  - [-0.14408743982513572, 0.13250438468690964]
  - [-0.14408743982513572, -0.13250438468690964]
  - [0.0006937662833784788, 0.0]
  - [1.6022275259659365e-05, 0.0]
  arclength: 4.683849342598522
  newton_iterations: 4
- parameter: 8.126057033527065
  frequency_hz: 8.12605703353
  initial_state: [0.8447685229594264, -0.9281357675033485, 18.723272496934165, 37.316693529596215]
  metrics:
    stroke_amplitude_deg: 52.12870736779163
    mean_lift_N: 0.013816303595463405
    mean_lift_gf: 1.4088708779719277
    mean_drag_N: 0.0101166454513599
    lift_to_drag: 1.3657000892134843
    lift_coefficient: 1.4608001165116669
    aero_power_W: 0.03241369745122196
    damping_power_W: 0.0008999494402446226
    input_power_W: 0.033319566505388566
    rotation_amplitude_deg: 66.55309842168082
    alpha_midstroke_deg: 24.810932042686026
    flip_phase_deg: -13.922296169167897
    flip_duration: 0.19475
    floquet_multipliers:
    - [-0.16384182163658945, 0.07257987735786395]
    - [-0.16384182163658945, -0.07257987735786395]
    - [0.0003097674713748203, 0.0]
    - [4.204806899763589e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00017766179283951417}
  stable: true
  collocation_multipliers:
  - [-0.16384182163658945, 0.07257987735786395]
  - [-0.16384182163658945, -0.07257987735786395]
  - [0.0003097674713748203, 0.0]
  - [4.204806899763589e-05, 0.0]
  arclength: 4.757907452530465
  newton_iterations: 4
- parameter: 8.165172010364376
  frequency_hz: 8.16517201036
  initial_state: [0.8483929004845919, -0.9456955730933791, 19.31533683118206, 36.176240913632704]
  metrics:
    stroke_amplitude_deg: 52.53745994054619
    mean_lift_N: 0.014101211122522463
    mean_lift_gf: 1.4379233604260846
    mean_drag_N: 0.010273600290678727
    lift_to_drag: 1.3725676222109342
    lift_coefficient: 1.4537849411516028
    aero_power_W: 0.0333735038311541
    damping_power_W: 0.0009240826908898823
    input_power_W: 0.03429638218428342
    rotation_amplitude_deg: 66.59702266536335
    alpha_midstroke_deg: 24.8639033712501
    flip_phase_deg: -14.154102654129272
    flip_duration: 0.19000000000000003
    floquet_multipliers:
    - [-0.12495314149347578, 0.17280713561929237]
    - [-0.12495314149347578, -0.17280713561929237]
    - [3.0665721878427496e-05, 8.780686766028662e-05]
    - [3.0665721878427496e-05, -8.780686766028662e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.511559190388251e-05}
  stable: true
  collocation_multipliers:
  - [-0.12495314149347578, 0.17280713561929237]
  - [-0.12495314149347578, -0.17280713561929237]
  - [3.0665721878427496e-05, 8.780686766028662e-05]
  - [3.0665721878427496e-05, -8.780686766028662e-05]
  arclength: 4.854182995441991
  newton_iterations: 4
- parameter: 8.192443470081834
  frequency_hz: 8.19244347008
  initial_state: [0.8511870362845183, -0.9580607650072656, 19.715635217731656, 35.51060309556585]
  metrics:
    stroke_amplitude_deg: 52.832698029630244
    mean_lift_N: 0.014299184828841504
    mean_lift_gf: 1.4581110602337704
    mean_drag_N: 0.010372110995557307
    lift_to_drag: 1.3786185700255504
    lift_coefficient: 1.448076031659232
    aero_power_W: 0.03401107924461879
    damping_power_W: 0.0009406573859174138
    input_power_W: 0.0349560432131072
    rotation_amplitude_deg: 66.62225826554098
    alpha_midstroke_deg: 24.842706949171987
    flip_phase_deg: -14.312290411605959
    flip_duration: 0.18625
    floquet_multipliers:
    - [-0.1557317012707219, 0.11773150487312595]
    - [-0.1557317012707219, -0.11773150487312595]
    - [4.5674865559408795e-06, 9.790987357375343e-05]
    - [4.5674865559408795e-06, -9.790987357375343e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001231999441338073}
  stable: true
  collocation_multipliers:
  - [-0.1557317012707219, 0.11773150487312595]
  - [-0.1557317012707219, -0.11773150487312595]
  - [4.5674865559408795e-06, 9.790987357375343e-05]
  - [4.5674865559408795e-06, -9.790987357375343e-05]
  arclength: 4.916762098334482
  newton_iterations: 4
- parameter: 8.224951442182084
  frequency_hz: 8.22495144218
  initial_state: [0.8546252720494582, -0.9731883159618078, 20.220779291838316, 34.73048153256336]
  metrics:
    stroke_amplitude_deg: 53.20261434952897
    mean_lift_N: 0.014545548302243647
    mean_lift_gf: 1.4832331430451424
    mean_drag_N: 0.010498691747722073
    lift_to_drag: 1.385462936884458
    lift_coefficient: 1.4411528170521706
    aero_power_W: 0.03482726875962561
    damping_power_W: 0.0009620188742581238
    input_power_W: 0.03579224245654224
    rotation_amplitude_deg: 66.66050459007805
    alpha_midstroke_deg: 24.817593974329462
    flip_phase_deg: -14.494853848649079
    flip_duration: 0.18200000000000002
    floquet_multipliers:
    - [-0.15675832936514075, 0.11400566719059298]
    - [-0.15675832936514075, -0.11400566719059298]
    - [-5.553189861645533e-05, 7.918301912955726e-05]
    - [-5.553189861645533e-05, -7.918301912955726e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.25548346712349e-05}
  stable: true
  collocation_multipliers:
  - [-0.15675832936514075, 0.11400566719059298]
  - [-0.15675832936514075, -0.11400566719059298]
  - [-5.553189861645533e-05, 7.918301912955726e-05]
  - [-5.553189861645533e-05, -7.918301912955726e-05]
  arclength: 4.998114932094722
  newton_iterations: 4
- parameter: 8.268376734094703
  frequency_hz: 8.26837673409
  initial_state: [0.8594419353510919, -0.9933797366785232, 20.90942274934904, 33.80632059271313]
  metrics:
    stroke_amplitude_deg: 53.71615838839329
    mean_lift_N: 0.014883524270788966
    mean_lift_gf: 1.5176971005174005
    mean_drag_N: 0.01066756549395807
    lift_to_drag: 1.3952128326954023
    lift_coefficient: 1.4314228550671404
    aero_power_W: 0.03594535109045703
    damping_power_W: 0.0009913036837526602
    input_power_W: 0.036939865690745935
    rotation_amplitude_deg: 66.70629106953501
    alpha_midstroke_deg: 24.801451371767424
    flip_phase_deg: -14.723442334394127
    flip_duration: 0.17625000000000002
    floquet_multipliers:
    - [-0.13407509616481883, 0.1568699876293338]
    - [-0.13407509616481883, -0.1568699876293338]
    - [-8.008283507027513e-05, 3.7763334222519144e-05]
    - [-8.008283507027513e-05, -3.7763334222519144e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.69227994255542e-05}
  stable: true
  collocation_multipliers:
  - [-0.13407509616481883, 0.1568699876293338]
  - [-0.13407509616481883, -0.1568699876293338]
  - [-8.008283507027513e-05, 3.7763334222519144e-05]
  - [-8.008283507027513e-05, -3.7763334222519144e-05]
  arclength: 5.103873615983033
  newton_iterations: 6
- parameter: 8.289898860055434
  frequency_hz: 8.28989886006
  initial_state: [0.8618823833583407, -1.0032530135216011, 21.257970238223958, 33.390783437192574]
  metrics:
    stroke_amplitude_deg: 53.97727526931296
    mean_lift_N: 0.015055218943586059
    mean_lift_gf: 1.5352050846707141
    mean_drag_N: 0.010753093814090231
    lift_to_drag: 1.400082544045005
    lift_coefficient: 1.42652460534664
    aero_power_W: 0.03651783439955726
    damping_power_W: 0.0010061808340054964
    input_power_W: 0.03752588551732214
    rotation_amplitude_deg: 66.73132147129544
    alpha_midstroke_deg: 24.84198072165992
    flip_phase_deg: -14.828542976077339
    flip_duration: 0.17400000000000002
    floquet_multipliers:
    - [-0.15572159991848206, 0.08748876000546722]
    - [-0.15572159991848206, -0.08748876000546722]
    - [-7.259017817566035e-05, 6.928222198339818e-05]
    - [-7.259017817566035e-05, -6.928222198339818e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.983983012252739e-05}
  stable: true
  collocation_multipliers:
  - [-0.15572159991848206, 0.08748876000546722]
  - [-0.15572159991848206, -0.08748876000546722]
  - [-7.259017817566035e-05, 6.928222198339818e-05]
  - [-7.259017817566035e-05, -6.928222198339818e-05]
  arclength: 5.156752957927188
  newton_iterations: 4
- parameter: 8.319553999416323
  frequency_hz: 8.31955399942
  initial_state: [0.8653517005104542, -1.0168118240653665, 21.757381555691577, 32.86885630230746]
  metrics:
    stroke_amplitude_deg: 54.35094739473158
    mean_lift_N: 0.015300080169594742
    mean_lift_gf: 1.5601739808797848
    mean_drag_N: 0.010877839153085626
    lift_to_drag: 1.4065367169227443
    lift_coefficient: 1.4196848580772756
    aero_power_W: 0.03734926482013565
    damping_power_W: 0.0010276242225018745
    input_power_W: 0.03837136706076302
    rotation_amplitude_deg: 66.76433620397384
    alpha_midstroke_deg: 24.853333688872272
    flip_phase_deg: -14.96204379793061
    flip_duration: 0.17049999999999998
    floquet_multipliers:
    - [-0.14809741057873774, 0.08718288299080776]
    - [-0.14809741057873774, -0.08718288299080776]
    - [-9.30278323834308e-05, 3.867121082263752e-05]
    - [-9.30278323834308e-05, -3.867121082263752e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001439089169211542}
  stable: true
  collocation_multipliers:
  - [-0.14809741057873774, 0.08718288299080776]
  - [-0.14809741057873774, -0.08718288299080776]
  - [-9.30278323834308e-05, 3.867121082263752e-05]
  - [-9.30278323834308e-05, -3.867121082263752e-05]
  arclength: 5.22549610245459
  newton_iterations: 6
- parameter: 8.349125021614455
  frequency_hz: 8.34912502161
  initial_state: [0.869003083512932, -1.0287738311075525, 22.221065566778094, 32.61202713846474]
  metrics:
    stroke_amplitude_deg: 54.71806145334885
    mean_lift_N: 0.01554055427335984
    mean_lift_gf: 1.5846955151208455
    mean_drag_N: 0.01098731412674775
    lift_to_drag: 1.414408844062043
    lift_coefficient: 1.4126537973465554
    aero_power_W: 0.03811789247565375
    damping_power_W: 0.001046742924900348
    input_power_W: 0.03916831664900126
    rotation_amplitude_deg: 66.79253906112139
    alpha_midstroke_deg: 24.777360865628367
    flip_phase_deg: -15.063408634618385
    flip_duration: 0.16775000000000004
    floquet_multipliers:
    - [-0.1343040584644286, 0.10660953705394223]
    - [-0.1343040584644286, -0.10660953705394223]
    - [0.0002070929461672178, 0.0]
    - [4.661541382127395e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.398536271407811e-05}
  stable: true
  collocation_multipliers:
  - [-0.1343040584644286, 0.10660953705394223]
  - [-0.1343040584644286, -0.10660953705394223]
  - [0.0002070929461672178, 0.0]
  - [4.661541382127395e-05, 0.0]
  arclength: 5.294239246981992
  newton_iterations: 7
- parameter: 8.358907558499542
  frequency_hz: 8.3589075585
  initial_state: [0.8701629179284797, -1.0320209704439216, 22.381696013126994, 32.57887202355284]
  metrics:
    stroke_amplitude_deg: 54.83909314354895
    mean_lift_N: 0.015624505230231279
    mean_lift_gf: 1.5932561303025272
    mean_drag_N: 0.011031321194629316
    lift_to_drag: 1.416376602091705
    lift_coefficient: 1.4107149584070495
    aero_power_W: 0.038400036051740694
    damping_power_W: 0.0010531315207505459
    input_power_W: 0.03945339443320202
    rotation_amplitude_deg: 66.80401762940922
    alpha_midstroke_deg: 27.32969729393875
    flip_phase_deg: -15.07998144536337
    flip_duration: 0.167
    floquet_multipliers:
    - [0.2049094802539868, 0.23692030520048588]
    - [0.2049094802539868, -0.23692030520048588]
    - [0.01318474266815698, 0.0]
    - [2.1271781930595933e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.750093598747467e-06}
  stable: true
  collocation_multipliers:
  - [0.2049094802539868, 0.23692030520048588]
  - [0.2049094802539868, -0.23692030520048588]
  - [0.01318474266815698, 0.0]
  - [2.1271781930595933e-07, 0.0]
  arclength: 5.314862190340213
  newton_iterations: 6
- parameter: 8.364364673257793
  frequency_hz: 8.36436467326
  initial_state: [0.870640665175991, -1.0335202063786235, 22.478395950942758, 32.52262915253444]
  metrics:
    stroke_amplitude_deg: 54.90124537972455
    mean_lift_N: 0.01567355725953527
    mean_lift_gf: 1.598258045258602
    mean_drag_N: 0.01106173606058867
    lift_to_drag: 1.4169165828660328
    lift_coefficient: 1.4100997498581558
    aero_power_W: 0.038581447771263544
    damping_power_W: 0.0010567973489554326
    input_power_W: 0.03963091281448036
    rotation_amplitude_deg: 66.81222095174539
    alpha_midstroke_deg: 27.27221335225613
    flip_phase_deg: -15.085099697585663
    flip_duration: 0.167
    floquet_multipliers:
    - [-0.13089246639003108, 0.11235136356623467]
    - [-0.13089246639003108, -0.11235136356623467]
    - [0.004055954994805806, 0.0]
    - [2.2168453975612664e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018501480833757423}
  stable: true
  collocation_multipliers:
  - [-0.13089246639003108, 0.11235136356623467]
  - [-0.13089246639003108, -0.11235136356623467]
  - [0.004055954994805806, 0.0]
  - [2.2168453975612664e-06, 0.0]
  arclength: 5.325173662019323
  newton_iterations: 4
- parameter: 8.371121140436566
  frequency_hz: 8.37112114044
  initial_state: [0.8712672431228954, -1.0340392977059207, 22.56605374041225, 32.60636589945707]
  metrics:
    stroke_amplitude_deg: 54.96478901886955
    mean_lift_N: 0.015728160041066135
    mean_lift_gf: 1.6038259794186736
    mean_drag_N: 0.011089206627352764
    lift_to_drag: 1.418330505472851
    lift_coefficient: 1.4094643861653506
    aero_power_W: 0.03874990778657638
    damping_power_W: 0.0010592324950886287
    input_power_W: 0.03980403701449056
    rotation_amplitude_deg: 66.81584425737292
    alpha_midstroke_deg: 27.13028354376011
    flip_phase_deg: -15.070677999836354
    flip_duration: 0.16675
    floquet_multipliers:
    - [0.14378872683002877, 0.0]
    - [-0.019900280139400223, 0.02568544200896784]
    - [-0.019900280139400223, -0.02568544200896784]
    - [1.740433389751113e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012820978868523954}
  stable: true
  collocation_multipliers:
  - [0.14378872683002877, 0.0]
  - [-0.019900280139400223, 0.02568544200896784]
  - [-0.019900280139400223, -0.02568544200896784]
  - [1.740433389751113e-06, 0.0]
  arclength: 5.338578575202167
  newton_iterations: 3
- parameter: 8.382592900451366
  frequency_hz: 8.38259290045
  initial_state: [0.8716222975709237, -1.02850201773185, 22.66651480747856, 32.99861644497473]
  metrics:
    stroke_amplitude_deg: 55.01045763931295
    mean_lift_N: 0.01581931334211368
    mean_lift_gf: 1.6131210293131375
    mean_drag_N: 0.011148333760329431
    lift_to_drag: 1.4189845480232752
    lift_coefficient: 1.411409165463708
    aero_power_W: 0.03903042997789695
    damping_power_W: 0.0010581925881459203
    input_power_W: 0.04008125319252646
    rotation_amplitude_deg: 66.81594548651837
    alpha_midstroke_deg: 26.914326754315997
    flip_phase_deg: -14.948695345583745
    flip_duration: 0.16824999999999998
    floquet_multipliers:
    - [0.3282882929434038, 0.0]
    - [0.08495752479311268, 0.0]
    - [0.007508611479214758, 0.0]
    - [1.2334657014970918e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018386085587230246}
  stable: true
  collocation_multipliers:
  - [0.3282882929434038, 0.0]
  - [0.08495752479311268, 0.0]
  - [0.007508611479214758, 0.0]
  - [1.2334657014970918e-06, 0.0]
  arclength: 5.356004962339863
  newton_iterations: 5
- parameter: 8.387793812734106
  frequency_hz: 8.38779381273
  initial_state: [0.8713656904123155, -1.022743555873089, 22.68055897017667, 33.186328602108134]
  metrics:
    stroke_amplitude_deg: 54.995141992716434
    mean_lift_N: 0.0158563988106891
    mean_lift_gf: 1.6169026946703615
    mean_drag_N: 0.011177496876797267
    lift_to_drag: 1.4186001557830448
    lift_coefficient: 1.4137511910452245
    aero_power_W: 0.0391408134513188
    damping_power_W: 0.0010547937158624713
    input_power_W: 0.04018762097360119
    rotation_amplitude_deg: 66.81133476153829
    alpha_midstroke_deg: 26.793688810114546
    flip_phase_deg: -14.855998050118043
    flip_duration: 0.16975
    floquet_multipliers:
    - [-0.22556080534376827, 0.15013703711943904]
    - [-0.22556080534376827, -0.15013703711943904]
    - [0.09662638544743077, 0.0]
    - [3.584038938429377e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00019872272572000918}
  stable: true
  collocation_multipliers:
  - [-0.22556080534376827, 0.15013703711943904]
  - [-0.22556080534376827, -0.15013703711943904]
  - [0.09662638544743077, 0.0]
  - [3.584038938429377e-08, 0.0]
  arclength: 5.367332113979366
  newton_iterations: 5
- parameter: 8.391518598990176
  frequency_hz: 8.39151859899
  initial_state: [0.8711670138713423, -1.018867229425743, 22.69112426944675, 33.243763236530555]
  metrics:
    stroke_amplitude_deg: 54.984602965919265
    mean_lift_N: 0.01588193085708925
    mean_lift_gf: 1.619506238836835
    mean_drag_N: 0.011197125072185789
    lift_to_drag: 1.4183936282484464
    lift_coefficient: 1.4153132166871147
    aero_power_W: 0.039218580248177926
    damping_power_W: 0.0010525045441463457
    input_power_W: 0.040263419852723
    rotation_amplitude_deg: 66.80858930330487
    alpha_midstroke_deg: 26.72918881697189
    flip_phase_deg: -14.799478223376187
    flip_duration: 0.17075
    floquet_multipliers:
    - [-0.2103500656203608, 0.18373034046801948]
    - [-0.2103500656203608, -0.18373034046801948]
    - [0.07561201714347247, 0.0]
    - [4.265494917625508e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00019036981034671897}
  stable: true
  collocation_multipliers:
  - [-0.2103500656203608, 0.18373034046801948]
  - [-0.2103500656203608, -0.18373034046801948]
  - [0.07561201714347247, 0.0]
  - [4.265494917625508e-08, 0.0]
  arclength: 5.374694762545042
  newton_iterations: 5
- parameter: 8.39659115074362
  frequency_hz: 8.39659115074
  initial_state: [0.8709584661674366, -1.0147135306079014, 22.716239348683295, 33.22615632694858]
  metrics:
    stroke_amplitude_deg: 54.9794709479743
    mean_lift_N: 0.015917158390005015
    mean_lift_gf: 1.6230984474825771
    mean_drag_N: 0.011223059114281276
    lift_to_drag: 1.418254882908932
    lift_coefficient: 1.4170036939354074
    aero_power_W: 0.03933263097972163
    damping_power_W: 0.0010503831993988765
    input_power_W: 0.040375321201738826
    rotation_amplitude_deg: 66.80754260454243
    alpha_midstroke_deg: 26.66272606277187
    flip_phase_deg: -14.743422601496126
    flip_duration: 0.17200000000000001
    floquet_multipliers:
    - [-0.04932186202859, 0.09348510317475281]
    - [-0.04932186202859, -0.09348510317475281]
    - [0.04757583299257333, 0.0]
    - [4.691709767928672e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001905366236776845}
  stable: true
  collocation_multipliers:
  - [-0.04932186202859, 0.09348510317475281]
  - [-0.04932186202859, -0.09348510317475281]
  - [0.04757583299257333, 0.0]
  - [4.691709767928672e-07, 0.0]
  arclength: 5.384266205680422
  newton_iterations: 4
- parameter: 8.402668297789702
  frequency_hz: 8.40266829779
  initial_state: [0.8707930111037225, -1.0103812213765355, 22.74426408242557, 33.14415924408381]
  metrics:
    stroke_amplitude_deg: 54.97783585238333
    mean_lift_N: 0.015957186252992053
    mean_lift_gf: 1.6271801535684514
    mean_drag_N: 0.011249088979716815
    lift_to_drag: 1.418531427901796
    lift_coefficient: 1.4185974187495538
    aero_power_W: 0.03945469549790172
    damping_power_W: 0.0010480519918808855
    input_power_W: 0.04049936715994055
    rotation_amplitude_deg: 66.80493277752731
    alpha_midstroke_deg: 26.530632120985167
    flip_phase_deg: -14.691762833753325
    flip_duration: 0.17375000000000002
    floquet_multipliers:
    - [0.6815853441514046, 0.0]
    - [0.024268898125557964, 0.0]
    - [0.0033993134382769483, 0.0]
    - [4.4119983824970505e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.346623858850398e-05}
  stable: true
  collocation_multipliers:
  - [0.6815853441514046, 0.0]
  - [0.024268898125557964, 0.0]
  - [0.0033993134382769483, 0.0]
  - [4.4119983824970505e-06, 0.0]
  arclength: 5.396709081756416
  newton_iterations: 4
- parameter: 8.409984203807015
  frequency_hz: 8.40998420381
  initial_state: [0.870705080649785, -1.0062931987927974, 22.782458676341143, 32.97609016169681]
  metrics:
    stroke_amplitude_deg: 54.98487522010411
    mean_lift_N: 0.016004215957327313
    mean_lift_gf: 1.6319758487686735
    mean_drag_N: 0.011276287379013317
    lift_to_drag: 1.4192806035711103
    lift_coefficient: 1.41994043434858
    aero_power_W: 0.039594835145749505
    damping_power_W: 0.0010459596540472135
    input_power_W: 0.04064557383730896
    rotation_amplitude_deg: 66.80028147124071
    alpha_midstroke_deg: 26.380857827052882
    flip_phase_deg: -14.650794486033755
    flip_duration: 0.175
    floquet_multipliers:
    - [-0.06010736722344523, 0.04788707341345802]
    - [-0.06010736722344523, -0.04788707341345802]
    - [0.013829094986343144, 0.0]
    - [3.022751800121396e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011757830093317031}
  stable: true
  collocation_multipliers:
  - [-0.06010736722344523, 0.04788707341345802]
  - [-0.06010736722344523, -0.04788707341345802]
  - [0.013829094986343144, 0.0]
  - [3.022751800121396e-06, 0.0]
  arclength: 5.412884820655208
  newton_iterations: 4
- parameter: 8.418497024771062
  frequency_hz: 8.41849702477
  initial_state: [0.870643746497892, -1.0043606413803814, 22.885975894665386, 32.65206732879505]
  metrics:
    stroke_amplitude_deg: 55.022148923321154
    mean_lift_N: 0.016070732766440197
    mean_lift_gf: 1.6387586756374701
    mean_drag_N: 0.011323885687700465
    lift_to_drag: 1.419188890602769
    lift_coefficient: 1.4210325602813472
    aero_power_W: 0.0398501751702854
    damping_power_W: 0.0010473245174489015
    input_power_W: 0.0408944998624938
    rotation_amplitude_deg: 66.80453463465717
    alpha_midstroke_deg: 26.28515168226103
    flip_phase_deg: -14.635442143528405
    flip_duration: 0.17625000000000002
    floquet_multipliers:
    - [-0.12822519760009624, 0.0020845756820207805]
    - [-0.12822519760009624, -0.0020845756820207805]
    - [0.008852574175546753, 0.0]
    - [1.6506381249360611e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.335522504462351e-05}
  stable: true
  collocation_multipliers:
  - [-0.12822519760009624, 0.0020845756820207805]
  - [-0.12822519760009624, -0.0020845756820207805]
  - [0.008852574175546753, 0.0]
  - [1.6506381249360611e-06, 0.0]
  arclength: 5.433913281223637
  newton_iterations: 4
- parameter: 8.429097793522216
  frequency_hz: 8.42909779352
  initial_state: [0.8706993715883993, -1.0017750063856712, 22.988008883922816, 32.24600642926155]
  metrics:
    stroke_amplitude_deg: 55.06444365409201
    mean_lift_N: 0.016145999549415847
    mean_lift_gf: 1.6464337515273664
    mean_drag_N: 0.011369062348517051
    lift_to_drag: 1.4201698481776632
    lift_coefficient: 1.4219122993971742
    aero_power_W: 0.04010859902873757
    damping_power_W: 0.0010477741215885153
    input_power_W: 0.04115762226021288
    rotation_amplitude_deg: 66.80630306006772
    alpha_midstroke_deg: 26.13916514234688
    flip_phase_deg: -14.624167635245998
    flip_duration: 0.17750000000000002
    floquet_multipliers:
    - [-0.10448201792522986, 0.20471104764549478]
    - [-0.10448201792522986, -0.20471104764549478]
    - [0.0031847408179042054, 0.0]
    - [1.4106230704702476e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.0349418119799838e-05}
  stable: true
  collocation_multipliers:
  - [-0.10448201792522986, 0.20471104764549478]
  - [-0.10448201792522986, -0.20471104764549478]
  - [0.0031847408179042054, 0.0]
  - [1.4106230704702476e-06, 0.0]
  arclength: 5.461250279962595
  newton_iterations: 4
- parameter: 8.443657975925408
  frequency_hz: 8.44365797593
  initial_state: [0.870877447190403, -1.0001507394703937, 23.156344869749255, 31.618132648431963]
  metrics:
    stroke_amplitude_deg: 55.141368406083195
    mean_lift_N: 0.016254415521716165
    mean_lift_gf: 1.6574891039974062
    mean_drag_N: 0.011435365822283066
    lift_to_drag: 1.4214163127201975
    lift_coefficient: 1.422550142498382
    aero_power_W: 0.04049961075897051
    damping_power_W: 0.0010505354772200612
    input_power_W: 0.04155142935287863
    rotation_amplitude_deg: 66.81524663111475
    alpha_midstroke_deg: 25.887928219063483
    flip_phase_deg: -14.634511846133044
    flip_duration: 0.179
    floquet_multipliers:
    - [-0.10963179103509485, 0.14111514962596253]
    - [-0.10963179103509485, -0.14111514962596253]
    - [2.4791540764715132e-05, 8.14910333517244e-05]
    - [2.4791540764715132e-05, -8.14910333517244e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.0880205760478584e-05}
  stable: true
  collocation_multipliers:
  - [-0.10963179103509485, 0.14111514962596253]
  - [-0.10963179103509485, -0.14111514962596253]
  - [2.4791540764715132e-05, 8.14910333517244e-05]
  - [2.4791540764715132e-05, -8.14910333517244e-05]
  arclength: 5.496788378323241
  newton_iterations: 4
- parameter: 8.459357150208639
  frequency_hz: 8.45935715021
  initial_state: [0.871154994636811, -0.9999598198329697, 23.36409761357658, 30.882212799166627]
  metrics:
    stroke_amplitude_deg: 55.241346566641596
    mean_lift_N: 0.016376595090191008
    mean_lift_gf: 1.669947952684251
    mean_drag_N: 0.011511534495438031
    lift_to_drag: 1.4226248548081037
    lift_coefficient: 1.4227642610668392
    aero_power_W: 0.04095793437813222
    damping_power_W: 0.0010553649074086723
    input_power_W: 0.04200947702902734
    rotation_amplitude_deg: 66.82583166275529
    alpha_midstroke_deg: 25.69246497862402
    flip_phase_deg: -14.666385617043813
    flip_duration: 0.18025000000000002
    floquet_multipliers:
    - [-0.10804769275758214, 0.1288742800066352]
    - [-0.10804769275758214, -0.1288742800066352]
    - [5.514958763556558e-06, 8.909316073557957e-05]
    - [5.514958763556558e-06, -8.909316073557957e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.09855771571055e-05}
  stable: true
  collocation_multipliers:
  - [-0.10804769275758214, 0.1288742800066352]
  - [-0.10804769275758214, -0.1288742800066352]
  - [5.514958763556558e-06, 8.909316073557957e-05]
  - [5.514958763556558e-06, -8.909316073557957e-05]
  arclength: 5.54298790619208
  newton_iterations: 4
- parameter: 8.48055428039774
  frequency_hz: 8.4805542804
  initial_state: [0.8717514439942818, -1.0008511828190831, 23.63267859427995, 29.893257440301625]
  metrics:
    stroke_amplitude_deg: 55.38429965870209
    mean_lift_N: 0.016536655377700975
    mean_lift_gf: 1.686269559707033
    mean_drag_N: 0.01160042288818405
    lift_to_drag: 1.42552177080931
    lift_coefficient: 1.4221271700349112
    aero_power_W: 0.04153029949521695
    damping_power_W: 0.0010617971134297818
    input_power_W: 0.04259534530597868
    rotation_amplitude_deg: 66.83836553646402
    alpha_midstroke_deg: 25.438387586731913
    flip_phase_deg: -14.731807568660896
    flip_duration: 0.18150000000000002
    floquet_multipliers:
    - [-0.10332133392650747, 0.1389408789292867]
    - [-0.10332133392650747, -0.1389408789292867]
    - [0.0023325146818839776, 0.0]
    - [3.182073754381178e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.626883427310479e-05}
  stable: true
  collocation_multipliers:
  - [-0.10332133392650747, 0.1389408789292867]
  - [-0.10332133392650747, -0.1389408789292867]
  - [0.0023325146818839776, 0.0]
  - [3.182073754381178e-06, 0.0]
  arclength: 5.603047292421571
  newton_iterations: 4
- parameter: 8.5057588995581
  frequency_hz: 8.50575889956
  initial_state: [0.8725040734299032, -1.00401891723819, 23.99612203826092, 28.690186261846705]
  metrics:
    stroke_amplitude_deg: 55.5777868946885
    mean_lift_N: 0.016737436051073213
    mean_lift_gf: 1.7067434904960626
    mean_drag_N: 0.011716730583910227
    lift_to_drag: 1.428507375091271
    lift_coefficient: 1.4209306001197817
    aero_power_W: 0.0422815157029265
    damping_power_W: 0.001072341553052899
    input_power_W: 0.043354243201838685
    rotation_amplitude_deg: 66.85724587294855
    alpha_midstroke_deg: 25.203685827008503
    flip_phase_deg: -14.830288747258816
    flip_duration: 0.18225
    floquet_multipliers:
    - [-0.09961483926082895, 0.14018786792701265]
    - [-0.09961483926082895, -0.14018786792701265]
    - [0.004868562688060631, 0.0]
    - [1.4712175896698198e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.902147305147527e-06}
  stable: true
  collocation_multipliers:
  - [-0.09961483926082895, 0.14018786792701265]
  - [-0.09961483926082895, -0.14018786792701265]
  - [0.004868562688060631, 0.0]
  - [1.4712175896698198e-06, 0.0]
  arclength: 5.681124494519909
  newton_iterations: 4
- parameter: 8.537854628881135
  frequency_hz: 8.53785462888
  initial_state: [0.8736875781352959, -1.0098379507893436, 24.47698635401605, 27.1429990827409]
  metrics:
    stroke_amplitude_deg: 55.84676051278715
    mean_lift_N: 0.016997901773320386
    mean_lift_gf: 1.7333036024861075
    mean_drag_N: 0.011861993909043864
    lift_to_drag: 1.432971716530792
    lift_coefficient: 1.4184512100622555
    aero_power_W: 0.043255258442349384
    damping_power_W: 0.0010875555953776246
    input_power_W: 0.04434217093838439
    rotation_amplitude_deg: 66.88674576077432
    alpha_midstroke_deg: 25.093465058834617
    flip_phase_deg: -14.980742604482932
    flip_duration: 0.18250000000000002
    floquet_multipliers:
    - [-0.11433684296798063, 0.09749282984746396]
    - [-0.11433684296798063, -0.09749282984746396]
    - [0.0021969062076180263, 0.0]
    - [4.0895709856559905e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.4503109094751463e-05}
  stable: true
  collocation_multipliers:
  - [-0.11433684296798063, 0.09749282984746396]
  - [-0.11433684296798063, -0.09749282984746396]
  - [0.0021969062076180263, 0.0]
  - [4.0895709856559905e-06, 0.0]
  arclength: 5.782624857247749
  newton_iterations: 4
- parameter: 8.578491310745331
  frequency_hz: 8.57849131075
  initial_state: [0.8754931131041798, -1.019465510077016, 25.110955167160352, 25.200150094571793]
  metrics:
    stroke_amplitude_deg: 56.21883471383915
    mean_lift_N: 0.017335700319979098
    mean_lift_gf: 1.7677494679609345
    mean_drag_N: 0.012042379829355215
    lift_to_drag: 1.4395576759438007
    lift_coefficient: 1.4140619999651842
    aero_power_W: 0.044515426949177206
    damping_power_W: 0.001109134469566393
    input_power_W: 0.045627910833968846
    rotation_amplitude_deg: 66.92423070741324
    alpha_midstroke_deg: 25.044418021093676
    flip_phase_deg: -15.198500979006326
    flip_duration: 0.18150000000000002
    floquet_multipliers:
    - [-0.08149213044850172, 0.15647111287356288]
    - [-0.08149213044850172, -0.15647111287356288]
    - [0.006999596792700883, 0.0]
    - [9.026786611993423e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.340715724274562e-05}
  stable: true
  collocation_multipliers:
  - [-0.08149213044850172, 0.15647111287356288]
  - [-0.08149213044850172, -0.15647111287356288]
  - [0.006999596792700883, 0.0]
  - [9.026786611993423e-07, 0.0]
  arclength: 5.9145753287939415
  newton_iterations: 5
- parameter: 8.633217610973059
  frequency_hz: 8.63321761097
  initial_state: [0.8780850511139948, -1.0350467745653773, 26.026473305218897, 22.64355577904889]
  metrics:
    stroke_amplitude_deg: 56.763886288448894
    mean_lift_N: 0.01781152689131804
    mean_lift_gf: 1.8162702748969364
    mean_drag_N: 0.012294970561219181
    lift_to_drag: 1.4486839803829374
    lift_coefficient: 1.4070972145968206
    aero_power_W: 0.04632579961039053
    damping_power_W: 0.0011423992690983023
    input_power_W: 0.04746974819447443
    rotation_amplitude_deg: 66.97702757648565
    alpha_midstroke_deg: 25.04429634507574
    flip_phase_deg: -15.508658274980746
    flip_duration: 0.17800000000000002
    floquet_multipliers:
    - [-0.015248052833083645, 0.19933406783096416]
    - [-0.015248052833083645, -0.19933406783096416]
    - [0.01455010251333957, 0.0]
    - [3.0358929068995016e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.2637944049092385e-05}
  stable: true
  collocation_multipliers:
  - [-0.015248052833083645, 0.19933406783096416]
  - [-0.015248052833083645, -0.19933406783096416]
  - [0.01455010251333957, 0.0]
  - [3.0358929068995016e-07, 0.0]
  arclength: 6.086110941803991
  newton_iterations: 6
- parameter: 8.658885828595348
  frequency_hz: 8.6588858286
  initial_state: [0.8793435912495126, -1.0431687130397977, 26.48274027124669, 21.454323819990247]
  metrics:
    stroke_amplitude_deg: 57.037406901350636
    mean_lift_N: 0.018044207693326007
    mean_lift_gf: 1.8399971135225595
    mean_drag_N: 0.012419486562517089
    lift_to_drag: 1.4528948199666107
    lift_coefficient: 1.4034818996350513
    aero_power_W: 0.04723108875933385
    damping_power_W: 0.0011597824187119237
    input_power_W: 0.048385850008407505
    rotation_amplitude_deg: 67.00459540649817
    alpha_midstroke_deg: 25.038495018617045
    flip_phase_deg: -15.657887299833508
    flip_duration: 0.17600000000000002
    floquet_multipliers:
    - [-0.13260509741352255, 0.09111653718402107]
    - [-0.13260509741352255, -0.09111653718402107]
    - [5.766877017593168e-05, 5.3735724543839984e-05]
    - [5.766877017593168e-05, -5.3735724543839984e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00010377351307038048}
  stable: true
  collocation_multipliers:
  - [-0.13260509741352255, 0.09111653718402107]
  - [-0.13260509741352255, -0.09111653718402107]
  - [5.766877017593168e-05, 5.3735724543839984e-05]
  - [5.766877017593168e-05, -5.3735724543839984e-05]
  arclength: 6.171878748309016
  newton_iterations: 5
- parameter: 8.674963995815984
  frequency_hz: 8.67496399582
  initial_state: [0.8803538376552974, -1.0486348970956856, 26.754243228073264, 20.75481293102258]
  metrics:
    stroke_amplitude_deg: 57.21421290370744
    mean_lift_N: 0.018187225427952716
    mean_lift_gf: 1.8545808637967824
    mean_drag_N: 0.012486746569991046
    lift_to_drag: 1.456522347595444
    lift_coefficient: 1.4006699248032226
    aero_power_W: 0.04775782521515719
    damping_power_W: 0.0011702191827025951
    input_power_W: 0.04893158933855859
    rotation_amplitude_deg: 67.02217940634982
    alpha_midstroke_deg: 25.0100615441714
    flip_phase_deg: -15.756593061310053
    flip_duration: 0.17425000000000002
    floquet_multipliers:
    - [-0.12079938504668193, 0.11380637569656887]
    - [-0.12079938504668193, -0.11380637569656887]
    - [0.0006464860738495188, 0.0]
    - [9.366551675230327e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.244687423247803e-05}
  stable: true
  collocation_multipliers:
  - [-0.12079938504668193, 0.11380637569656887]
  - [-0.12079938504668193, -0.11380637569656887]
  - [0.0006464860738495188, 0.0]
  - [9.366551675230327e-06, 0.0]
  arclength: 6.227627822537282
  newton_iterations: 3
- parameter: 8.69543044926842
  frequency_hz: 8.69543044927
  initial_state: [0.881444295398737, -1.0555189197689927, 27.12416275888909, 19.8500479331895]
  metrics:
    stroke_amplitude_deg: 57.44197834555833
    mean_lift_N: 0.018376564366196196
    mean_lift_gf: 1.8738880623042726
    mean_drag_N: 0.012584180443456435
    lift_to_drag: 1.4602909143560243
    lift_coefficient: 1.3974489186643788
    aero_power_W: 0.04849103828680895
    damping_power_W: 0.0011846175737990575
    input_power_W: 0.049677037581310916
    rotation_amplitude_deg: 67.04476853138337
    alpha_midstroke_deg: 25.012088039181794
    flip_phase_deg: -15.875604611642993
    flip_duration: 0.17225
    floquet_multipliers:
    - [-0.1246432842429462, 0.12007535378990544]
    - [-0.1246432842429462, -0.12007535378990544]
    - [0.00048251458078675866, 0.0]
    - [1.113351402683078e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.781407205784845e-05}
  stable: true
  collocation_multipliers:
  - [-0.1246432842429462, 0.12007535378990544]
  - [-0.1246432842429462, -0.12007535378990544]
  - [0.00048251458078675866, 0.0]
  - [1.113351402683078e-05, 0.0]
  arclength: 6.300101619034028
  newton_iterations: 4
- parameter: 8.724434844270526
  frequency_hz: 8.72443484427
  initial_state: [0.8830538822591154, -1.0657599844423573, 27.66545796714415, 18.58438617192326]
  metrics:
    stroke_amplitude_deg: 57.778366733355995
    mean_lift_N: 0.01865164242861237
    mean_lift_gf: 1.9019382183123055
    mean_drag_N: 0.012725396067285248
    lift_to_drag: 1.465702311345928
    lift_coefficient: 1.392594009571161
    aero_power_W: 0.04956700549084398
    damping_power_W: 0.0012061468567177657
    input_power_W: 0.05076884577649653
    rotation_amplitude_deg: 67.07550912621532
    alpha_midstroke_deg: 24.992126247852593
    flip_phase_deg: -16.04460104749178
    flip_duration: 0.1695
    floquet_multipliers:
    - [-0.11162361392830522, 0.1378072192541944]
    - [-0.11162361392830522, -0.1378072192541944]
    - [0.0006881613441481728, 0.0]
    - [7.163898988331204e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.482704302908358e-05}
  stable: true
  collocation_multipliers:
  - [-0.11162361392830522, 0.1378072192541944]
  - [-0.11162361392830522, -0.1378072192541944]
  - [0.0006881613441481728, 0.0]
  - [7.163898988331204e-06, 0.0]
  arclength: 6.394317554479798
  newton_iterations: 5
- parameter: 8.742694486696628
  frequency_hz: 8.7426944867
  initial_state: [0.8841094066736627, -1.0722234850292651, 28.00271645496113, 17.829965083424057]
  metrics:
    stroke_amplitude_deg: 57.991743244173996
    mean_lift_N: 0.018825434682043143
    mean_lift_gf: 1.9196600961636383
    mean_drag_N: 0.012810597231707941
    lift_to_drag: 1.4695204557245525
    lift_coefficient: 1.3894235374149506
    aero_power_W: 0.05023640385458915
    damping_power_W: 0.0012194738932014251
    input_power_W: 0.05145352577647816
    rotation_amplitude_deg: 67.09584806852804
    alpha_midstroke_deg: 24.993084475874365
    flip_phase_deg: -16.1480591918307
    flip_duration: 0.1675
    floquet_multipliers:
    - [0.0645661235031666, 0.210987536213991]
    - [0.0645661235031666, -0.210987536213991]
    - [0.006730771911423064, 0.0]
    - [4.352326936917178e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.57105956670749e-05}
  stable: true
  collocation_multipliers:
  - [0.0645661235031666, 0.210987536213991]
  - [0.0645661235031666, -0.210987536213991]
  - [0.006730771911423064, 0.0]
  - [4.352326936917178e-07, 0.0]
  arclength: 6.455557912519549
  newton_iterations: 4
- parameter: 8.770085240414042
  frequency_hz: 8.77008524041
  initial_state: [0.8858157368879042, -1.0823632011206188, 28.51871615141517, 16.745320902226336]
  metrics:
    stroke_amplitude_deg: 58.32439530079425
    mean_lift_N: 0.019090795662212327
    mean_lift_gf: 1.9467193855406615
    mean_drag_N: 0.012939251320831478
    lift_to_drag: 1.4754173320273332
    lift_coefficient: 1.3842944631192458
    aero_power_W: 0.0512617924493001
    damping_power_W: 0.0012402796076069315
    input_power_W: 0.052501578126653646
    rotation_amplitude_deg: 67.12682698867981
    alpha_midstroke_deg: 24.95060609537003
    flip_phase_deg: -16.301487796330495
    flip_duration: 0.16475
    floquet_multipliers:
    - [-0.1493609501048459, 0.048530423575507735]
    - [-0.1493609501048459, -0.048530423575507735]
    - [-4.586057672183772e-05, 5.745218322772784e-05]
    - [-4.586057672183772e-05, -5.745218322772784e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.407912504868394e-06}
  stable: true
  collocation_multipliers:
  - [-0.1493609501048459, 0.048530423575507735]
  - [-0.1493609501048459, -0.048530423575507735]
  - [-4.586057672183772e-05, 5.745218322772784e-05]
  - [-4.586057672183772e-05, -5.745218322772784e-05]
  arclength: 6.535170377971224
  newton_iterations: 6
- parameter: 8.783410932237597
  frequency_hz: 8.78341093224
  initial_state: [0.8867297630466718, -1.0876068386496378, 28.777385663454616, 16.245602694050607]
  metrics:
    stroke_amplitude_deg: 58.49461894266051
    mean_lift_N: 0.019223296092831365
    mean_lift_gf: 1.9602306692735403
    mean_drag_N: 0.013002562870502632
    lift_to_drag: 1.4784236218877258
    lift_coefficient: 1.381599574425931
    aero_power_W: 0.05177388382158052
    damping_power_W: 0.0012508844164712321
    input_power_W: 0.053025541928184594
    rotation_amplitude_deg: 67.14270804183947
    alpha_midstroke_deg: 24.95637327858707
    flip_phase_deg: -16.37518233799081
    flip_duration: 0.16325000000000003
    floquet_multipliers:
    - [-0.1155938787800144, 0.1305915521734337]
    - [-0.1155938787800144, -0.1305915521734337]
    - [0.00017114835810752647, 0.0]
    - [2.61156736002193e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4590895344195097e-05}
  stable: true
  collocation_multipliers:
  - [-0.1155938787800144, 0.1305915521734337]
  - [-0.1155938787800144, -0.1305915521734337]
  - [0.00017114835810752647, 0.0]
  - [2.61156736002193e-05, 0.0]
  arclength: 6.574976610697062
  newton_iterations: 5
- parameter: 8.798297978999253
  frequency_hz: 8.798297979
  initial_state: [0.8877454751661873, -1.0932900159246148, 29.062092844422924, 15.729055835615574]
  metrics:
    stroke_amplitude_deg: 58.68260931744928
    mean_lift_N: 0.019370990594602774
    mean_lift_gf: 1.9752913170759407
    mean_drag_N: 0.013071320097335196
    lift_to_drag: 1.4819460047154587
    lift_coefficient: 1.3786316210883096
    aero_power_W: 0.052338585444599836
    damping_power_W: 0.0012623127752900394
    input_power_W: 0.053606399804934195
    rotation_amplitude_deg: 67.15599497373736
    alpha_midstroke_deg: 24.948787409262287
    flip_phase_deg: -16.4523569823195
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [0.023050583675646198, 0.22060728773500046]
    - [0.023050583675646198, -0.22060728773500046]
    - [0.0007465398536024603, 0.0]
    - [3.598464780053271e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010262925815459801}
  stable: true
  collocation_multipliers:
  - [0.023050583675646198, 0.22060728773500046]
  - [0.023050583675646198, -0.22060728773500046]
  - [0.0007465398536024603, 0.0]
  - [3.598464780053271e-06, 0.0]
  arclength: 6.626724713240652
  newton_iterations: 4
- parameter: 8.820341522857587
  frequency_hz: 8.82034152286
  initial_state: [0.8892075054673784, -1.1015625409974261, 29.49240261450396, 15.05664773952595]
  metrics:
    stroke_amplitude_deg: 58.96318841998425
    mean_lift_N: 0.019594141049489987
    mean_lift_gf: 1.9980463307541299
    mean_drag_N: 0.013177958502502104
    lift_to_drag: 1.4868874451053735
    lift_coefficient: 1.37437763346477
    aero_power_W: 0.05320077404788177
    damping_power_W: 0.0012794836681747673
    input_power_W: 0.05448781411021748
    rotation_amplitude_deg: 67.18009952866765
    alpha_midstroke_deg: 24.985656172956944
    flip_phase_deg: -16.553956032448077
    flip_duration: 0.1595
    floquet_multipliers:
    - [0.042112395218269344, 0.21001081362583726]
    - [0.042112395218269344, -0.21001081362583726]
    - [-5.146847891071709e-05, 1.5770726195030084e-05]
    - [-5.146847891071709e-05, -1.5770726195030084e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001386804423033709}
  stable: true
  collocation_multipliers:
  - [0.042112395218269344, 0.21001081362583726]
  - [0.042112395218269344, -0.21001081362583726]
  - [-5.146847891071709e-05, 1.5770726195030084e-05]
  - [-5.146847891071709e-05, -1.5770726195030084e-05]
  arclength: 6.693997246547317
  newton_iterations: 5
- parameter: 8.853996222202268
  frequency_hz: 8.8539962222
  initial_state: [0.8910781205530577, -1.111148232299975, 30.135205754449217, 14.982044901808809]
  metrics:
    stroke_amplitude_deg: 59.35539186790352
    mean_lift_N: 0.019943296351533742
    mean_lift_gf: 2.0336502629882522
    mean_drag_N: 0.01335644159979953
    lift_to_drag: 1.4931594019647476
    lift_coefficient: 1.369968230900614
    aero_power_W: 0.05452772414876948
    damping_power_W: 0.001301552165782618
    input_power_W: 0.05583295441516163
    rotation_amplitude_deg: 67.21319110145063
    alpha_midstroke_deg: 24.968916140930492
    flip_phase_deg: -16.59565839817497
    flip_duration: 0.1575
    floquet_multipliers:
    - [0.039731625221610514, 0.22208903778439526]
    - [0.039731625221610514, -0.22208903778439526]
    - [0.05888710342361079, 0.0]
    - [4.0616578681133945e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.587687590703815e-05}
  stable: true
  collocation_multipliers:
  - [0.039731625221610514, 0.22208903778439526]
  - [0.039731625221610514, -0.22208903778439526]
  - [0.05888710342361079, 0.0]
  - [4.0616578681133945e-08, 0.0]
  arclength: 6.781451539845983
  newton_iterations: 5
- parameter: 8.86678869439153
  frequency_hz: 8.86678869439
  initial_state: [0.8907801853109976, -1.104286655300826, 30.26932109589813, 17.025406859102386]
  metrics:
    stroke_amplitude_deg: 59.365711437684524
    mean_lift_N: 0.02006881687858077
    mean_lift_gf: 2.046449794637391
    mean_drag_N: 0.013445479224411992
    lift_to_drag: 1.4926070349462337
    lift_coefficient: 1.3741377484519084
    aero_power_W: 0.05489943321465242
    damping_power_W: 0.0012954460694938378
    input_power_W: 0.05619443889701431
    rotation_amplitude_deg: 67.20814773602643
    alpha_midstroke_deg: 24.931180802139387
    flip_phase_deg: -16.34845108931245
    flip_duration: 0.16025
    floquet_multipliers:
    - [0.11868198407566279, 0.0]
    - [-0.029447958541273717, 0.07154374815692303]
    - [-0.029447958541273717, -0.07154374815692303]
    - [1.583871686866113e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.836845435075833e-06}
  stable: true
  collocation_multipliers:
  - [0.11868198407566279, 0.0]
  - [-0.029447958541273717, 0.07154374815692303]
  - [-0.029447958541273717, -0.07154374815692303]
  - [1.583871686866113e-07, 0.0]
  arclength: 6.795662862507016
  newton_iterations: 5
- parameter: 8.87820794507084
  frequency_hz: 8.87820794507
  initial_state: [0.8901561490169919, -1.096454782971584, 30.375135076998205, 18.044673555810007]
  metrics:
    stroke_amplitude_deg: 59.35822542934346
    mean_lift_N: 0.02016988067399616
    mean_lift_gf: 2.0567554337104066
    mean_drag_N: 0.013518770645149192
    lift_to_drag: 1.4919907440868907
    lift_coefficient: 1.3778548103176766
    aero_power_W: 0.05522401867772561
    damping_power_W: 0.0012898682458558808
    input_power_W: 0.05651202950020489
    rotation_amplitude_deg: 67.20122859730859
    alpha_midstroke_deg: 24.957728604662652
    flip_phase_deg: -16.182047205250814
    flip_duration: 0.163
    floquet_multipliers:
    - [-0.11247531213280351, 0.0033687705985025046]
    - [-0.11247531213280351, -0.0033687705985025046]
    - [0.06052673722848484, 0.0]
    - [1.393666267155969e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.2867752105695996e-05}
  stable: true
  collocation_multipliers:
  - [-0.11247531213280351, 0.0033687705985025046]
  - [-0.11247531213280351, -0.0033687705985025046]
  - [0.06052673722848484, 0.0]
  - [1.393666267155969e-07, 0.0]
  arclength: 6.814137581966359
  newton_iterations: 10
- parameter: 8.884260213706705
  frequency_hz: 8.88426021371
  initial_state: [0.8899404424428998, -1.0933481042233233, 30.437725392145722, 18.265553852240178]
  metrics:
    stroke_amplitude_deg: 59.36804533162736
    mean_lift_N: 0.020222045090319114
    mean_lift_gf: 2.0620747238169113
    mean_drag_N: 0.013552389434998185
    lift_to_drag: 1.4921387248581397
    lift_coefficient: 1.3790804589110812
    aero_power_W: 0.05539973675897489
    damping_power_W: 0.001288376068010611
    input_power_W: 0.05668841227410707
    rotation_amplitude_deg: 67.20155359968399
    alpha_midstroke_deg: 24.936301812310948
    flip_phase_deg: -16.131212737648717
    flip_duration: 0.164
    floquet_multipliers:
    - [-0.06330816603753003, 0.019708528985100067]
    - [-0.06330816603753003, -0.019708528985100067]
    - [0.03717462852754314, 0.0]
    - [6.509423958764289e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.282333894343214e-06}
  stable: true
  collocation_multipliers:
  - [-0.06330816603753003, 0.019708528985100067]
  - [-0.06330816603753003, -0.019708528985100067]
  - [0.03717462852754314, 0.0]
  - [6.509423958764289e-07, 0.0]
  arclength: 6.825222413641965
  newton_iterations: 4
- parameter: 8.891049045194732
  frequency_hz: 8.89104904519
  initial_state: [0.8897497176415942, -1.0905777147427018, 30.515292311528178, 18.360104771923243]
  metrics:
    stroke_amplitude_deg: 59.38788406163513
    mean_lift_N: 0.020280960992681688
    mean_lift_gf: 2.0680824739010455
    mean_drag_N: 0.013588514622179498
    lift_to_drag: 1.492507573975644
    lift_coefficient: 1.3800645017268716
    aero_power_W: 0.05560622740176214
    damping_power_W: 0.0012876631218493684
    input_power_W: 0.05689721386074016
    rotation_amplitude_deg: 67.19941624274257
    alpha_midstroke_deg: 24.917715111013138
    flip_phase_deg: -16.09373573156484
    flip_duration: 0.165
    floquet_multipliers:
    - [-0.11340586543707816, 0.09226568158429048]
    - [-0.11340586543707816, -0.09226568158429048]
    - [0.026602705032246973, 0.0]
    - [1.8856380900907709e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.8409487972274075e-05}
  stable: true
  collocation_multipliers:
  - [-0.11340586543707816, 0.09226568158429048]
  - [-0.11340586543707816, -0.09226568158429048]
  - [0.026602705032246973, 0.0]
  - [1.8856380900907709e-07, 0.0]
  arclength: 6.839632694820253
  newton_iterations: 4
- parameter: 8.898008394407345
  frequency_hz: 8.89800839441
  initial_state: [0.8895549296209904, -1.0885245613119507, 30.6091876632323, 18.330282820042488]
  metrics:
    stroke_amplitude_deg: 59.41792653838376
    mean_lift_N: 0.020343722202155398
    mean_lift_gf: 2.07448233618569
    mean_drag_N: 0.013627367130488965
    lift_to_drag: 1.4928578651586855
    lift_coefficient: 1.3807733007673555
    aero_power_W: 0.05584371921149765
    damping_power_W: 0.0012881493091744748
    input_power_W: 0.05713553525875357
    rotation_amplitude_deg: 67.20115392647403
    alpha_midstroke_deg: 24.917182007252876
    flip_phase_deg: -16.072021951874554
    flip_duration: 0.16575
    floquet_multipliers:
    - [-0.09908222920285015, 0.11955863540503105]
    - [-0.09908222920285015, -0.11955863540503105]
    - [0.01576768607035069, 0.0]
    - [2.657540343582184e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.417613950468895e-05}
  stable: true
  collocation_multipliers:
  - [-0.09908222920285015, 0.11955863540503105]
  - [-0.09908222920285015, -0.11955863540503105]
  - [0.01576768607035069, 0.0]
  - [2.657540343582184e-07, 0.0]
  arclength: 6.858366060352027
  newton_iterations: 3
- parameter: 8.905275705378074
  frequency_hz: 8.90527570538
  initial_state: [0.8893118634599416, -1.0871422761657759, 30.725331729526708, 18.204190652592132]
  metrics:
    stroke_amplitude_deg: 59.45860423442399
    mean_lift_N: 0.02041308207555975
    mean_lift_gf: 2.0815550749297413
    mean_drag_N: 0.013673222905666372
    lift_to_drag: 1.4929239592152255
    lift_coefficient: 1.3813285666431836
    aero_power_W: 0.05613131954073326
    damping_power_W: 0.0012902448029381976
    input_power_W: 0.05741609069477524
    rotation_amplitude_deg: 67.20941735877896
    alpha_midstroke_deg: 24.943458801186697
    flip_phase_deg: -16.062375940005374
    flip_duration: 0.1665
    floquet_multipliers:
    - [-0.09462820821003401, 0.132877129004044]
    - [-0.09462820821003401, -0.132877129004044]
    - [0.011394728282931458, 0.0]
    - [3.5118366489034005e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.533301257513221e-05}
  stable: true
  collocation_multipliers:
  - [-0.09462820821003401, 0.132877129004044]
  - [-0.09462820821003401, -0.132877129004044]
  - [0.011394728282931458, 0.0]
  - [3.5118366489034005e-07, 0.0]
  arclength: 6.882719435543333
  newton_iterations: 4
- parameter: 8.916307323507858
  frequency_hz: 8.91630732351
  initial_state: [0.8891628057060821, -1.0847665871868002, 30.871372969210253, 17.98375744713777]
  metrics:
    stroke_amplitude_deg: 59.516062210580415
    mean_lift_N: 0.020510182531595263
    mean_lift_gf: 2.0914565658604376
    mean_drag_N: 0.01372684308721393
    lift_to_drag: 1.4941660220986845
    lift_coefficient: 1.3817951377898767
    aero_power_W: 0.05649109134771662
    damping_power_W: 0.0012917234009659235
    input_power_W: 0.05778467142610043
    rotation_amplitude_deg: 67.2105353589196
    alpha_midstroke_deg: 24.923093399620594
    flip_phase_deg: -16.054172474285703
    flip_duration: 0.1675
    floquet_multipliers:
    - [-0.08279519482831457, 0.04351072115297151]
    - [-0.08279519482831457, -0.04351072115297151]
    - [0.0024318859113645714, 0.0]
    - [4.858453516516158e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.213096781660985e-05}
  stable: true
  collocation_multipliers:
  - [-0.08279519482831457, 0.04351072115297151]
  - [-0.08279519482831457, -0.04351072115297151]
  - [0.0024318859113645714, 0.0]
  - [4.858453516516158e-06, 0.0]
  arclength: 6.91437882329203
  newton_iterations: 4
- parameter: 8.92880739022258
  frequency_hz: 8.92880739022
  initial_state: [0.8889466884365274, -1.0831429327160218, 31.0633027395597, 17.60270204942361]
  metrics:
    stroke_amplitude_deg: 59.595229159872716
    mean_lift_N: 0.02062610719756429
    mean_lift_gf: 2.1032775919977045
    mean_drag_N: 0.01379477531660333
    lift_to_drag: 1.4952115365546257
    lift_coefficient: 1.3820378724710567
    aero_power_W: 0.056954026451192116
    damping_power_W: 0.0012954729749353922
    input_power_W: 0.05824974417953772
    rotation_amplitude_deg: 67.2194565058346
    alpha_midstroke_deg: 24.93418225022822
    flip_phase_deg: -16.06348477396516
    flip_duration: 0.16824999999999998
    floquet_multipliers:
    - [-0.03523795476968643, 0.18136167106212964]
    - [-0.03523795476968643, -0.18136167106212964]
    - [0.000530541152326189, 0.0]
    - [5.378417349333731e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.201793735854779e-06}
  stable: true
  collocation_multipliers:
  - [-0.03523795476968643, 0.18136167106212964]
  - [-0.03523795476968643, -0.18136167106212964]
  - [0.000530541152326189, 0.0]
  - [5.378417349333731e-06, 0.0]
  arclength: 6.955536027365338
  newton_iterations: 4
- parameter: 8.944303926410788
  frequency_hz: 8.94430392641
  initial_state: [0.8887309820161724, -1.0820447946519225, 31.306911625598243, 17.055082583969973]
  metrics:
    stroke_amplitude_deg: 59.70159249289026
    mean_lift_N: 0.020770269828048825
    mean_lift_gf: 2.1179780891587674
    mean_drag_N: 0.01387586735267736
    lift_to_drag: 1.496862812258088
    lift_coefficient: 1.3819418916033646
    aero_power_W: 0.057531772116920434
    damping_power_W: 0.0013009518411047803
    input_power_W: 0.05883359291806207
    rotation_amplitude_deg: 67.22740074535196
    alpha_midstroke_deg: 24.952940317344968
    flip_phase_deg: -16.091297648599173
    flip_duration: 0.169
    floquet_multipliers:
    - [-0.07537431763988164, 0.11195117012774877]
    - [-0.07537431763988164, -0.11195117012774877]
    - [-7.383466018529052e-05, 1.0019248539317855e-05]
    - [-7.383466018529052e-05, -1.0019248539317855e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4769793815996633e-05}
  stable: true
  collocation_multipliers:
  - [-0.07537431763988164, 0.11195117012774877]
  - [-0.07537431763988164, -0.11195117012774877]
  - [-7.383466018529052e-05, 1.0019248539317855e-05]
  - [-7.383466018529052e-05, -1.0019248539317855e-05]
  arclength: 7.009040392660637
  newton_iterations: 4
- parameter: 8.962821770630864
  frequency_hz: 8.96282177063
  initial_state: [0.8885733274228107, -1.0813850221436545, 31.602642653203084, 16.296262732291567]
  metrics:
    stroke_amplitude_deg: 59.838565855595434
    mean_lift_N: 0.020943489481164444
    mean_lift_gf: 2.135641578027608
    mean_drag_N: 0.013969988370318136
    lift_to_drag: 1.4991773025139248
    lift_coefficient: 1.381369111996889
    aero_power_W: 0.058227383650787834
    damping_power_W: 0.0013083311987350074
    input_power_W: 0.05953977220318475
    rotation_amplitude_deg: 67.2422328523122
    alpha_midstroke_deg: 24.96335327283456
    flip_phase_deg: -16.141752725724483
    flip_duration: 0.16975
    floquet_multipliers:
    - [-0.0419567256557226, 0.16546918450740217]
    - [-0.0419567256557226, -0.16546918450740217]
    - [0.0028032771567647204, 0.0]
    - [1.1720032103004523e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.81452667985364e-05}
  stable: true
  collocation_multipliers:
  - [-0.0419567256557226, 0.16546918450740217]
  - [-0.0419567256557226, -0.16546918450740217]
  - [0.0028032771567647204, 0.0]
  - [1.1720032103004523e-06, 0.0]
  arclength: 7.0785960675445265
  newton_iterations: 3
- parameter: 8.985398947417139
  frequency_hz: 8.98539894742
  initial_state: [0.8882819245556063, -1.081818126129819, 31.993375318436243, 15.304509578312844]
  metrics:
    stroke_amplitude_deg: 60.02010130540939
    mean_lift_N: 0.021162095935599867
    mean_lift_gf: 2.1579332326125504
    mean_drag_N: 0.014092354341884628
    lift_to_drag: 1.5016721423689219
    lift_coefficient: 1.380394032392736
    aero_power_W: 0.059139706741427545
    damping_power_W: 0.0013195000897574614
    input_power_W: 0.06045769297276401
    rotation_amplitude_deg: 67.25990618217956
    alpha_midstroke_deg: 24.95008625648237
    flip_phase_deg: -16.218675057918002
    flip_duration: 0.16999999999999998
    floquet_multipliers:
    - [-0.05303951553380745, 0.14239178191605625]
    - [-0.05303951553380745, -0.14239178191605625]
    - [0.0028446731239434486, 0.0]
    - [1.4250031837897302e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.5039963428299014e-05}
  stable: true
  collocation_multipliers:
  - [-0.05303951553380745, 0.14239178191605625]
  - [-0.05303951553380745, -0.14239178191605625]
  - [0.0028446731239434486, 0.0]
  - [1.4250031837897302e-06, 0.0]
  arclength: 7.169018444893583
  newton_iterations: 4
- parameter: 9.013511116649754
  frequency_hz: 9.01351111665
  initial_state: [0.8879972382116363, -1.0833267119417074, 32.49353446045618, 13.970000495424053]
  metrics:
    stroke_amplitude_deg: 60.261608306421635
    mean_lift_N: 0.02143856880115094
    mean_lift_gf: 2.18612561895764
    mean_drag_N: 0.014243757023218935
    lift_to_drag: 1.505120367203937
    lift_coefficient: 1.3786020708595477
    aero_power_W: 0.060303369820393776
    damping_power_W: 0.0013349221542624566
    input_power_W: 0.061630437927721896
    rotation_amplitude_deg: 67.28492602200801
    alpha_midstroke_deg: 24.9422486304835
    flip_phase_deg: -16.3343991485752
    flip_duration: 0.16999999999999998
    floquet_multipliers:
    - [0.07109079076768549, 0.19705014173017404]
    - [0.07109079076768549, -0.19705014173017404]
    - [0.026841472465853597, 0.0]
    - [7.368206003746473e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012743779207845807}
  stable: true
  collocation_multipliers:
  - [0.07109079076768549, 0.19705014173017404]
  - [0.07109079076768549, -0.19705014173017404]
  - [0.026841472465853597, 0.0]
  - [7.368206003746473e-08, 0.0]
  arclength: 7.286567535447356
  newton_iterations: 4
- parameter: 9.035911752924047
  frequency_hz: 9.03591175292
  initial_state: [0.8878411034225757, -1.0851559621580762, 32.892520892392675, 12.881880548458946]
  metrics:
    stroke_amplitude_deg: 60.460929440261246
    mean_lift_N: 0.021659402456609408
    mean_lift_gf: 2.208644384841858
    mean_drag_N: 0.014358884038985262
    lift_to_drag: 1.5084321593379253
    lift_coefficient: 1.3767828334605219
    aero_power_W: 0.06122543642350115
    damping_power_W: 0.001347548367731373
    input_power_W: 0.06256790913088907
    rotation_amplitude_deg: 67.30149944213788
    alpha_midstroke_deg: 24.917387259758968
    flip_phase_deg: -16.437111014916315
    flip_duration: 0.1695
    floquet_multipliers:
    - [-0.10789800371404215, 0.0978245888793663]
    - [-0.10789800371404215, -0.0978245888793663]
    - [-6.293857222816309e-05, 1.4725583349018313e-05]
    - [-6.293857222816309e-05, -1.4725583349018313e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.112242224426147e-05}
  stable: true
  collocation_multipliers:
  - [-0.10789800371404215, 0.0978245888793663]
  - [-0.10789800371404215, -0.0978245888793663]
  - [-6.293857222816309e-05, 1.4725583349018313e-05]
  - [-6.293857222816309e-05, -1.4725583349018313e-05]
  arclength: 7.362974444307308
  newton_iterations: 5
- parameter: 9.062095861853214
  frequency_hz: 9.06209586185
  initial_state: [0.8876756690462015, -1.0879147031073646, 33.37157258929892, 11.569956640500896]
  metrics:
    stroke_amplitude_deg: 60.704862804455814
    mean_lift_N: 0.021922157555277676
    mean_lift_gf: 2.235437948257323
    mean_drag_N: 0.014494713071863001
    lift_to_drag: 1.51242438857467
    lift_coefficient: 1.3743318079892541
    aero_power_W: 0.062333858367812925
    damping_power_W: 0.0013635313061769868
    input_power_W: 0.06369358307987717
    rotation_amplitude_deg: 67.32908859527582
    alpha_midstroke_deg: 24.900095930090913
    flip_phase_deg: -16.566832148443083
    flip_duration: 0.1685
    floquet_multipliers:
    - [-0.059522122883406435, 0.14119915053123]
    - [-0.059522122883406435, -0.14119915053123]
    - [0.002455141774982508, 0.0]
    - [1.3971904527339801e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.976416977461516e-05}
  stable: true
  collocation_multipliers:
  - [-0.059522122883406435, 0.14119915053123]
  - [-0.059522122883406435, -0.14119915053123]
  - [0.002455141774982508, 0.0]
  - [1.3971904527339801e-06, 0.0]
  arclength: 7.462303425825246
  newton_iterations: 5
- parameter: 9.091462864911177
  frequency_hz: 9.09146286491
  initial_state: [0.8874771915301772, -1.0916838638588215, 33.9263235281404, 10.060981559230832]
  metrics:
    stroke_amplitude_deg: 60.99142258299238
    mean_lift_N: 0.022223020130495062
    mean_lift_gf: 2.266117392840069
    mean_drag_N: 0.014649201012993758
    lift_to_drag: 1.5170124371140359
    lift_coefficient: 1.3712308843574268
    aero_power_W: 0.0636192215765019
    damping_power_W: 0.0013828383711536876
    input_power_W: 0.06499813055926369
    rotation_amplitude_deg: 67.35531595710921
    alpha_midstroke_deg: 24.89781349803847
    flip_phase_deg: -16.72151863816578
    flip_duration: 0.167
    floquet_multipliers:
    - [-0.1178931054637972, 0.1308558555825804]
    - [-0.1178931054637972, -0.1308558555825804]
    - [-8.949181436774508e-06, 4.9663202345132676e-05]
    - [-8.949181436774508e-06, -4.9663202345132676e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.045386779729187e-05}
  stable: true
  collocation_multipliers:
  - [-0.1178931054637972, 0.1308558555825804]
  - [-0.1178931054637972, -0.1308558555825804]
  - [-8.949181436774508e-06, 4.9663202345132676e-05]
  - [-8.949181436774508e-06, -4.9663202345132676e-05]
  arclength: 7.591431101798565
  newton_iterations: 5
- parameter: 9.114730020220165
  frequency_hz: 9.11473002022
  initial_state: [0.8873994647331533, -1.0950477077733975, 34.36479712703405, 8.861198555972004]
  metrics:
    stroke_amplitude_deg: 61.22459669820123
    mean_lift_N: 0.022462493741577046
    mean_lift_gf: 2.290536905220136
    mean_drag_N: 0.014767300771418452
    lift_to_drag: 1.5210967860187656
    lift_coefficient: 1.3684566855575722
    aero_power_W: 0.06463523250036599
    damping_power_W: 0.0013984169377350391
    input_power_W: 0.06603547679231818
    rotation_amplitude_deg: 67.3801690339224
    alpha_midstroke_deg: 24.93838656950326
    flip_phase_deg: -16.84902798176591
    flip_duration: 0.16575
    floquet_multipliers:
    - [0.06579191480145008, 0.18578665378802886]
    - [0.06579191480145008, -0.18578665378802886]
    - [0.01782354615114338, 0.0]
    - [1.1255706870035155e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7672310490032155e-05}
  stable: true
  collocation_multipliers:
  - [0.06579191480145008, 0.18578665378802886]
  - [0.06579191480145008, -0.18578665378802886]
  - [0.01782354615114338, 0.0]
  - [1.1255706870035155e-07, 0.0]
  arclength: 7.675364091181223
  newton_iterations: 6
- parameter: 9.13377959589835
  frequency_hz: 9.1337795959
  initial_state: [0.887123818832619, -1.097914956268112, 34.745310574829304, 7.8957956492457155]
  metrics:
    stroke_amplitude_deg: 61.41886461397823
    mean_lift_N: 0.022664928507543945
    mean_lift_gf: 2.31117950651282
    mean_drag_N: 0.014873146591417762
    lift_to_drag: 1.52388254685947
    lift_coefficient: 1.366351071817487
    aero_power_W: 0.06552612845104272
    damping_power_W: 0.0014123138596249898
    input_power_W: 0.06693345624598218
    rotation_amplitude_deg: 67.40078940002287
    alpha_midstroke_deg: 24.869540356667
    flip_phase_deg: -16.950485545675743
    flip_duration: 0.1645
    floquet_multipliers:
    - [0.028524067204156185, 0.1777774155206345]
    - [0.028524067204156185, -0.1777774155206345]
    - [0.019155851113227335, 0.0]
    - [1.245913523177672e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.449286149522163e-05}
  stable: true
  collocation_multipliers:
  - [0.028524067204156185, 0.1777774155206345]
  - [0.028524067204156185, -0.1777774155206345]
  - [0.019155851113227335, 0.0]
  - [1.245913523177672e-07, 0.0]
  arclength: 7.75929708056388
  newton_iterations: 5
- parameter: 9.158573432801155
  frequency_hz: 9.1585734328
  initial_state: [0.8870686811101492, -1.1022508338141173, 35.23249598966445, 6.570029292360133]
  metrics:
    stroke_amplitude_deg: 61.685020859911155
    mean_lift_N: 0.022928335164144446
    mean_lift_gf: 2.338039510347004
    mean_drag_N: 0.015000300324687665
    lift_to_drag: 1.5285250740219334
    lift_coefficient: 1.3629188465838633
    aero_power_W: 0.06665786878609162
    damping_power_W: 0.0014304907639309016
    input_power_W: 0.06809060942575929
    rotation_amplitude_deg: 67.42670504125107
    alpha_midstroke_deg: 24.91385309314862
    flip_phase_deg: -17.095068444112574
    flip_duration: 0.1625
    floquet_multipliers:
    - [0.15365565785081237, 0.14761334705110446]
    - [0.15365565785081237, -0.14761334705110446]
    - [0.04656414721460775, 0.0]
    - [3.4250989787120963e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.3042379202367904e-05}
  stable: true
  collocation_multipliers:
  - [0.15365565785081237, 0.14761334705110446]
  - [0.15365565785081237, -0.14761334705110446]
  - [0.04656414721460775, 0.0]
  - [3.4250989787120963e-08, 0.0]
  arclength: 7.868409966761335
  newton_iterations: 4
- parameter: 9.16075078443347
  frequency_hz: 9.16075078443
  initial_state: [0.886738712698869, -1.102240741988716, 35.29090420346412, 6.516092573949927]
  metrics:
    stroke_amplitude_deg: 61.70103074884382
    mean_lift_N: 0.022954799279031914
    mean_lift_gf: 2.34073809904829
    mean_drag_N: 0.015023041693756248
    lift_to_drag: 1.5279728131602135
    lift_coefficient: 1.3631357108266637
    aero_power_W: 0.06680849417944798
    damping_power_W: 0.001432638748922425
    input_power_W: 0.06822681735915187
    rotation_amplitude_deg: 67.4297574477743
    alpha_midstroke_deg: 24.901410800000956
    flip_phase_deg: -17.097228598630235
    flip_duration: 0.1625
    floquet_multipliers:
    - [-0.02743099243873911, 0.16783039024919308]
    - [-0.02743099243873911, -0.16783039024919308]
    - [0.00725915680114271, 0.0]
    - [3.4831113946853313e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00020982320109080784}
  stable: true
  collocation_multipliers:
  - [-0.02743099243873911, 0.16783039024919308]
  - [-0.02743099243873911, -0.16783039024919308]
  - [0.00725915680114271, 0.0]
  - [3.4831113946853313e-07, 0.0]
  arclength: 7.886140810768421
  newton_iterations: 4
- parameter: 9.16645645474861
  frequency_hz: 9.16645645475
  initial_state: [0.8871382353519187, -1.103746087426499, 35.38150403866516, 6.148433644527116]
  metrics:
    stroke_amplitude_deg: 61.77109476567139
    mean_lift_N: 0.023011023523900345
    mean_lift_gf: 2.346471376453768
    mean_drag_N: 0.015036370560453878
    lift_to_drag: 1.5303575707571382
    lift_coefficient: 1.3616796637432327
    aero_power_W: 0.06700146747816038
    damping_power_W: 0.0014360624455717075
    input_power_W: 0.0684473958666988
    rotation_amplitude_deg: 67.43366494040714
    alpha_midstroke_deg: 24.911600330651833
    flip_phase_deg: -17.1425908040435
    flip_duration: 0.16175
    floquet_multipliers:
    - [0.0017165548192297833, 0.17424337003512574]
    - [0.0017165548192297833, -0.17424337003512574]
    - [0.012224733681425133, 0.0]
    - [2.0035628850168794e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001441390551355557}
  stable: true
  collocation_multipliers:
  - [0.0017165548192297833, 0.17424337003512574]
  - [0.0017165548192297833, -0.17424337003512574]
  - [0.012224733681425133, 0.0]
  - [2.0035628850168794e-07, 0.0]
  arclength: 7.909190907977634
  newton_iterations: 3
- parameter: 9.172216630589498
  frequency_hz: 9.17221663059
  initial_state: [0.8868851312435074, -1.1044442725558072, 35.50418872713966, 5.897814976013476]
  metrics:
    stroke_amplitude_deg: 61.82672879007923
    mean_lift_N: 0.02307437164227242
    mean_lift_gf: 2.352931086790333
    mean_drag_N: 0.01507317248525581
    lift_to_drag: 1.5308238305401982
    lift_coefficient: 1.3612607104051304
    aero_power_W: 0.06729684199110299
    damping_power_W: 0.0014404783423881923
    input_power_W: 0.06873924751387096
    rotation_amplitude_deg: 67.43753399216196
    alpha_midstroke_deg: 24.888732864405952
    flip_phase_deg: -17.167482749468174
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [-0.08605518751030794, 0.14840780334499096]
    - [-0.08605518751030794, -0.14840780334499096]
    - [-3.916013414872854e-05, 2.704857442702437e-05]
    - [-3.916013414872854e-05, -2.704857442702437e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8036099455327363e-05}
  stable: true
  collocation_multipliers:
  - [-0.08605518751030794, 0.14840780334499096]
  - [-0.08605518751030794, -0.14840780334499096]
  - [-3.916013414872854e-05, 2.704857442702437e-05]
  - [-3.916013414872854e-05, -2.704857442702437e-05]
  arclength: 7.93915603434961
  newton_iterations: 3
- parameter: 9.181253525500868
  frequency_hz: 9.1812535255
  initial_state: [0.8867936831080195, -1.106135316401488, 35.69240784146567, 5.412007942467986]
  metrics:
    stroke_amplitude_deg: 61.92753391371248
    mean_lift_N: 0.023174001866829337
    mean_lift_gf: 2.363090542318665
    mean_drag_N: 0.015123266608036107
    lift_to_drag: 1.532341025748715
    lift_coefficient: 1.360009923684567
    aero_power_W: 0.06773975697136447
    damping_power_W: 0.001447808020563729
    input_power_W: 0.06918656253477089
    rotation_amplitude_deg: 67.45088223459777
    alpha_midstroke_deg: 24.918249691348723
    flip_phase_deg: -17.219818847783724
    flip_duration: 0.16075
    floquet_multipliers:
    - [-0.13463972962629636, 0.12058304438363993]
    - [-0.13463972962629636, -0.12058304438363993]
    - [0.0020977281736934716, 0.0]
    - [1.0308048112891175e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.4489188660167505e-05}
  stable: true
  collocation_multipliers:
  - [-0.13463972962629636, 0.12058304438363993]
  - [-0.13463972962629636, -0.12058304438363993]
  - [0.0020977281736934716, 0.0]
  - [1.0308048112891175e-06, 0.0]
  arclength: 7.978110698633179
  newton_iterations: 4
- parameter: 9.196423139036364
  frequency_hz: 9.19642313904
  initial_state: [0.8863566138857286, -1.1084638285611532, 36.01246855272182, 4.683444330243357]
  metrics:
    stroke_amplitude_deg: 62.08553180249058
    mean_lift_N: 0.023341527956553757
    mean_lift_gf: 2.3801734492975437
    mean_drag_N: 0.01521402717505321
    lift_to_drag: 1.5342110072491126
    lift_coefficient: 1.3583858567505847
    aero_power_W: 0.06850598912384179
    damping_power_W: 0.0014598791050886802
    input_power_W: 0.06995109296793096
    rotation_amplitude_deg: 67.469645184332
    alpha_midstroke_deg: 24.863848151693013
    flip_phase_deg: -17.295664178643076
    flip_duration: 0.15975
    floquet_multipliers:
    - [-0.04513807546128648, 0.16865232058598814]
    - [-0.04513807546128648, -0.16865232058598814]
    - [0.00216941636545757, 0.0]
    - [1.0177461327712905e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00021122273252080937}
  stable: true
  collocation_multipliers:
  - [-0.04513807546128648, 0.16865232058598814]
  - [-0.04513807546128648, -0.16865232058598814]
  - [0.00216941636545757, 0.0]
  - [1.0177461327712905e-06, 0.0]
  arclength: 8.028751762201818
  newton_iterations: 5
- parameter: 9.211431901859786
  frequency_hz: 9.21143190186
  initial_state: [0.8865527402872219, -1.1117722881305714, 36.30639376129265, 3.8559060888979273]
  metrics:
    stroke_amplitude_deg: 62.26100437114826
    mean_lift_N: 0.02350399133526088
    mean_lift_gf: 2.3967401034258264
    mean_drag_N: 0.015282748639027146
    lift_to_drag: 1.5379426757853862
    lift_coefficient: 1.3557126653455902
    aero_power_W: 0.06918305739383332
    damping_power_W: 0.0014712173998794572
    input_power_W: 0.07065805384747025
    rotation_amplitude_deg: 67.48320736020823
    alpha_midstroke_deg: 24.925290697051157
    flip_phase_deg: -17.389112024493844
    flip_duration: 0.1585
    floquet_multipliers:
    - [0.12871178531256067, 0.1729422794942638]
    - [0.12871178531256067, -0.1729422794942638]
    - [0.016531374884142084, 0.0]
    - [8.865991116652412e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.348369438007136e-05}
  stable: true
  collocation_multipliers:
  - [0.12871178531256067, 0.1729422794942638]
  - [0.12871178531256067, -0.1729422794942638]
  - [0.016531374884142084, 0.0]
  - [8.865991116652412e-08, 0.0]
  arclength: 8.09458514484105
  newton_iterations: 4
- parameter: 9.230157720422994
  frequency_hz: 9.23015772042
  initial_state: [0.8860477787158423, -1.114919856072007, 36.70712306358975, 2.9451234593333906]
  metrics:
    stroke_amplitude_deg: 62.46359456306934
    mean_lift_N: 0.02371428242352935
    mean_lift_gf: 2.4181838266410396
    mean_drag_N: 0.015393446466869952
    lift_to_drag: 1.5405440538977186
    lift_coefficient: 1.3534754078589575
    aero_power_W: 0.07014508984532558
    damping_power_W: 0.0014866004008725637
    input_power_W: 0.07162115428751328
    rotation_amplitude_deg: 67.50385147959055
    alpha_midstroke_deg: 24.881674965755106
    flip_phase_deg: -17.483723770782476
    flip_duration: 0.15675
    floquet_multipliers:
    - [0.17243591152258758, 0.09705589107571724]
    - [0.17243591152258758, -0.09705589107571724]
    - [0.056916398422853086, 0.0]
    - [2.7439106726934838e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014710679811953683}
  stable: true
  collocation_multipliers:
  - [0.17243591152258758, 0.09705589107571724]
  - [0.17243591152258758, -0.09705589107571724]
  - [0.056916398422853086, 0.0]
  - [2.7439106726934838e-08, 0.0]
  arclength: 8.180168542272051
  newton_iterations: 6
- parameter: 9.236874514564846
  frequency_hz: 9.23687451456
  initial_state: [0.8863460774324933, -1.1167426584190883, 36.8298380489578, 2.567259295375172]
  metrics:
    stroke_amplitude_deg: 62.54767780606655
    mean_lift_N: 0.023786037567672697
    mean_lift_gf: 2.4255008150257935
    mean_drag_N: 0.015416531319147836
    lift_to_drag: 1.542891658004136
    lift_coefficient: 1.351954898140412
    aero_power_W: 0.07041910219194313
    damping_power_W: 0.0014913463247253449
    input_power_W: 0.07191946384095538
    rotation_amplitude_deg: 67.50960990781135
    alpha_midstroke_deg: 24.91375854250711
    flip_phase_deg: -17.52796131117946
    flip_duration: 0.15625000000000003
    floquet_multipliers:
    - [-1.6886394327706583e-05, 0.1791972977597359]
    - [-1.6886394327706583e-05, -0.1791972977597359]
    - [0.004625094145936259, 0.0]
    - [4.2485035631401747e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012535305194772016}
  stable: true
  collocation_multipliers:
  - [-1.6886394327706583e-05, 0.1791972977597359]
  - [-1.6886394327706583e-05, -0.1791972977597359]
  - [0.004625094145936259, 0.0]
  - [4.2485035631401747e-07, 0.0]
  arclength: 8.190866466950926
  newton_iterations: 8
- parameter: 9.238218831286778
  frequency_hz: 9.23821883129
  initial_state: [0.8862312870657192, -1.116816004495488, 36.85988919567599, 2.5191186553471443]
  metrics:
    stroke_amplitude_deg: 62.55917227327809
    mean_lift_N: 0.023801266836464583
    mean_lift_gf: 2.427053768255682
    mean_drag_N: 0.015426429128686808
    lift_to_drag: 1.5428889367665797
    lift_coefficient: 1.3519298767233092
    aero_power_W: 0.07049479399658172
    damping_power_W: 0.0014924158916642806
    input_power_W: 0.0719924827972642
    rotation_amplitude_deg: 67.51308683512352
    alpha_midstroke_deg: 24.857363599057077
    flip_phase_deg: -17.532148645668297
    flip_duration: 0.15625000000000003
    floquet_multipliers:
    - [0.14591110825613055, 0.14799791653684435]
    - [0.14591110825613055, -0.14799791653684435]
    - [0.02463835352432651, 0.0]
    - [6.096910575918048e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.32424944010331e-05}
  stable: true
  collocation_multipliers:
  - [0.14591110825613055, 0.14799791653684435]
  - [0.14591110825613055, -0.14799791653684435]
  - [0.02463835352432651, 0.0]
  - [6.096910575918048e-08, 0.0]
  arclength: 8.19728522175825
  newton_iterations: 4
- parameter: 9.239204535043338
  frequency_hz: 9.23920453504
  initial_state: [0.8860907558410206, -1.1168651170704724, 36.88798808127991, 2.4774115954219464]
  metrics:
    stroke_amplitude_deg: 62.56850781976727
    mean_lift_N: 0.02381389745892671
    mean_lift_gf: 2.4283417333061452
    mean_drag_N: 0.015436668057978577
    lift_to_drag: 1.5426837818552617
    lift_coefficient: 1.3519551732190398
    aero_power_W: 0.07056710694102657
    damping_power_W: 0.001493541348893553
    input_power_W: 0.07205890169042159
    rotation_amplitude_deg: 67.51481576010846
    alpha_midstroke_deg: 24.88346159518151
    flip_phase_deg: -17.53513088505324
    flip_duration: 0.15625000000000003
    floquet_multipliers:
    - [0.08712717537866389, 0.1884268022588058]
    - [0.08712717537866389, -0.1884268022588058]
    - [0.008293126924631572, 0.0]
    - [1.8146485699167825e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.4238497361976362e-05}
  stable: true
  collocation_multipliers:
  - [0.08712717537866389, 0.1884268022588058]
  - [0.08712717537866389, -0.1884268022588058]
  - [0.008293126924631572, 0.0]
  - [1.8146485699167825e-07, 0.0]
  arclength: 8.205629603007772
  newton_iterations: 3
- parameter: 9.24132533957466
  frequency_hz: 9.24132533957
  initial_state: [0.8860570538838682, -1.11735577138808, 36.93689255544447, 2.3578968552701816]
  metrics:
    stroke_amplitude_deg: 62.59490431208366
    mean_lift_N: 0.023838883729361326
    mean_lift_gf: 2.4308896238125484
    mean_drag_N: 0.015449773352724093
    lift_to_drag: 1.5429924559481043
    lift_coefficient: 1.351611901544173
    aero_power_W: 0.07068361974215404
    damping_power_W: 0.0014955607811411426
    input_power_W: 0.07217522321095332
    rotation_amplitude_deg: 67.51571292228056
    alpha_midstroke_deg: 24.892804663701558
    flip_phase_deg: -17.5474018767304
    flip_duration: 0.15600000000000003
    floquet_multipliers:
    - [-0.08154880240375326, 0.14020435916733603]
    - [-0.08154880240375326, -0.14020435916733603]
    - [-4.397986833311298e-05, 2.301326595457512e-05]
    - [-4.397986833311298e-05, -2.301326595457512e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.4829235931713144e-05}
  stable: true
  collocation_multipliers:
  - [-0.08154880240375326, 0.14020435916733603]
  - [-0.08154880240375326, -0.14020435916733603]
  - [-4.397986833311298e-05, 2.301326595457512e-05]
  - [-4.397986833311298e-05, -2.301326595457512e-05]
  arclength: 8.216477298632151
  newton_iterations: 3
- parameter: 9.244680911044014
  frequency_hz: 9.24468091104
  initial_state: [0.8862343368420513, -1.118307125488276, 36.99672430198929, 2.1724778873825272]
  metrics:
    stroke_amplitude_deg: 62.63739489266991
    mean_lift_N: 0.023874533383124404
    mean_lift_gf: 2.434524876805474
    mean_drag_N: 0.015460156738065748
    lift_to_drag: 1.5442620529416053
    lift_coefficient: 1.3508161306762523
    aero_power_W: 0.07081505691858592
    damping_power_W: 0.0014977993929982704
    input_power_W: 0.07232117936971515
    rotation_amplitude_deg: 67.51840455563348
    alpha_midstroke_deg: 24.864895442539908
    flip_phase_deg: -17.56919185725251
    flip_duration: 0.1555
    floquet_multipliers:
    - [-0.06574858756597055, 0.15453148285356236]
    - [-0.06574858756597055, -0.15453148285356236]
    - [-1.5933518733513885e-05, 4.289560473831184e-05]
    - [-1.5933518733513885e-05, -4.289560473831184e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011508465712942665}
  stable: true
  collocation_multipliers:
  - [-0.06574858756597055, 0.15453148285356236]
  - [-0.06574858756597055, -0.15453148285356236]
  - [-1.5933518733513885e-05, 4.289560473831184e-05]
  - [-1.5933518733513885e-05, -4.289560473831184e-05]
  arclength: 8.230579302943845
  newton_iterations: 3
- parameter: 9.248148583965747
  frequency_hz: 9.24814858397
  initial_state: [0.8858220838467978, -1.1184822204086193, 37.08664490344557, 2.034085332921942]
  metrics:
    stroke_amplitude_deg: 62.66902261015445
    mean_lift_N: 0.02391684635838346
    mean_lift_gf: 2.4388395994945737
    mean_drag_N: 0.015491996405695006
    lift_to_drag: 1.543819513771085
    lift_coefficient: 1.3508310805741748
    aero_power_W: 0.07104677899736664
    damping_power_W: 0.0015013501712039462
    input_power_W: 0.07253648129558371
    rotation_amplitude_deg: 67.52660741896321
    alpha_midstroke_deg: 24.862187148534286
    flip_phase_deg: -17.579854888266148
    flip_duration: 0.1555
    floquet_multipliers:
    - [0.19551945843850804, 0.08876937741884021]
    - [0.19551945843850804, -0.08876937741884021]
    - [0.03219320563787942, 0.0]
    - [4.3594034950099014e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00016057951500859254}
  stable: true
  collocation_multipliers:
  - [0.19551945843850804, 0.08876937741884021]
  - [0.19551945843850804, -0.08876937741884021]
  - [0.03219320563787942, 0.0]
  - [4.3594034950099014e-08, 0.0]
  arclength: 8.248911908549045
  newton_iterations: 4
- parameter: 9.248998591805492
  frequency_hz: 9.24899859181
  initial_state: [0.8857155968297479, -1.1184908034157348, 37.107759450652246, 2.004617139068177]
  metrics:
    stroke_amplitude_deg: 62.6759512803225
    mean_lift_N: 0.023926953593795305
    mean_lift_gf: 2.439870250676358
    mean_drag_N: 0.015499511671386993
    lift_to_drag: 1.54372306051202
    lift_coefficient: 1.350854840108481
    aero_power_W: 0.07110167122385981
    damping_power_W: 0.0015021438453499424
    input_power_W: 0.07258756937839558
    rotation_amplitude_deg: 67.52819591858587
    alpha_midstroke_deg: 24.880323836843562
    flip_phase_deg: -17.58202906384552
    flip_duration: 0.1555
    floquet_multipliers:
    - [0.015558962760090594, 0.17889282757615807]
    - [0.015558962760090594, -0.17889282757615807]
    - [0.005049579388665544, 0.0]
    - [3.945758229938217e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0002238081665123951}
  stable: true
  collocation_multipliers:
  - [0.015558962760090594, 0.17889282757615807]
  - [0.015558962760090594, -0.17889282757615807]
  - [0.005049579388665544, 0.0]
  - [3.945758229938217e-07, 0.0]
  arclength: 8.254870005370735
  newton_iterations: 4
- parameter: 9.251101942136973
  frequency_hz: 9.25110194214
  initial_state: [0.8858417583326424, -1.1191460955017563, 37.146097572735336, 1.883089684825991]
  metrics:
    stroke_amplitude_deg: 62.70383500540393
    mean_lift_N: 0.023949758033431343
    mean_lift_gf: 2.442195656358832
    mean_drag_N: 0.015505718038465335
    lift_to_drag: 1.5445758767197182
    lift_coefficient: 1.3503257861929032
    aero_power_W: 0.07118500503235348
    damping_power_W: 0.0015036140160400177
    input_power_W: 0.0726805929512685
    rotation_amplitude_deg: 67.52640002882676
    alpha_midstroke_deg: 24.861285001110865
    flip_phase_deg: -17.596212604023755
    flip_duration: 0.15525
    floquet_multipliers:
    - [-0.10314565087626557, 0.13311017272998324]
    - [-0.10314565087626557, -0.13311017272998324]
    - [0.0005694323409490096, 0.0]
    - [3.820740417278309e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011042971444081468}
  stable: true
  collocation_multipliers:
  - [-0.10314565087626557, 0.13311017272998324]
  - [-0.10314565087626557, -0.13311017272998324]
  - [0.0005694323409490096, 0.0]
  - [3.820740417278309e-06, 0.0]
  arclength: 8.262615531238932
  newton_iterations: 3
- parameter: 9.25335093051454
  frequency_hz: 9.25335093051
  initial_state: [0.8860576244536077, -1.119970850126201, 37.18388949914912, 1.7468246938321572]
  metrics:
    stroke_amplitude_deg: 62.73565499593012
    mean_lift_N: 0.023973531077947426
    mean_lift_gf: 2.444619832251322
    mean_drag_N: 0.015510005642573089
    lift_to_drag: 1.545681647732157
    lift_coefficient: 1.3496390585349873
    aero_power_W: 0.07126341527360565
    damping_power_W: 0.0015050933497347172
    input_power_W: 0.07277248292590162
    rotation_amplitude_deg: 67.52917948793035
    alpha_midstroke_deg: 24.904359989199666
    flip_phase_deg: -17.612657849990818
    flip_duration: 0.155
    floquet_multipliers:
    - [-0.09326541626837459, 0.13852317845747697]
    - [-0.09326541626837459, -0.13852317845747697]
    - [0.00018080683544038743, 0.0]
    - [1.252956510463109e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.4612710759087055e-05}
  stable: true
  collocation_multipliers:
  - [-0.09326541626837459, 0.13852317845747697]
  - [-0.09326541626837459, -0.13852317845747697]
  - [0.00018080683544038743, 0.0]
  - [1.252956510463109e-05, 0.0]
  arclength: 8.272684714867589
  newton_iterations: 2
- parameter: 9.257331585495084
  frequency_hz: 9.2573315855
  initial_state: [0.8859323842610192, -1.1207014789643468, 37.27308856302484, 1.5529867839856988]
  metrics:
    stroke_amplitude_deg: 62.78061789532676
    mean_lift_N: 0.024019837815184353
    mean_lift_gf: 2.4493418053243823
    mean_drag_N: 0.015535143703107733
    lift_to_drag: 1.546161289153656
    lift_coefficient: 1.34914873517934
    aero_power_W: 0.07147897349660123
    damping_power_W: 0.0015085912513540716
    input_power_W: 0.07298714395979225
    rotation_amplitude_deg: 67.53326184723038
    alpha_midstroke_deg: 24.85202107708879
    flip_phase_deg: -17.631711375294035
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.10027421676538523, 0.18147482485459784]
    - [0.10027421676538523, -0.18147482485459784]
    - [0.007726430184366822, 0.0]
    - [1.8860462264433e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.765236728360249e-06}
  stable: true
  collocation_multipliers:
  - [0.10027421676538523, 0.18147482485459784]
  - [0.10027421676538523, -0.18147482485459784]
  - [0.007726430184366822, 0.0]
  - [1.8860462264433e-07, 0.0]
  arclength: 8.285774653584843
  newton_iterations: 4
- parameter: 9.262225015919592
  frequency_hz: 9.26222501592
  initial_state: [0.8860393946501398, -1.1219938559053153, 37.37168181205683, 1.2966358304457373]
  metrics:
    stroke_amplitude_deg: 62.84187080302453
    mean_lift_N: 0.024074793069152056
    mean_lift_gf: 2.454945681670301
    mean_drag_N: 0.015556832104903124
    lift_to_drag: 1.547538271725918
    lift_coefficient: 1.3481749954240727
    aero_power_W: 0.07170443876794846
    damping_power_W: 0.0015123695593136732
    input_power_W: 0.07322505733014242
    rotation_amplitude_deg: 67.53668325336199
    alpha_midstroke_deg: 24.9158862840843
    flip_phase_deg: -17.659162818896462
    flip_duration: 0.15425
    floquet_multipliers:
    - [-0.06720964972519874, 0.1366106725146445]
    - [-0.06720964972519874, -0.1366106725146445]
    - [-3.149971476320546e-05, 4.0273771232314264e-05]
    - [-3.149971476320546e-05, -4.0273771232314264e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011265273365502095}
  stable: true
  collocation_multipliers:
  - [-0.06720964972519874, 0.1366106725146445]
  - [-0.06720964972519874, -0.1366106725146445]
  - [-3.149971476320546e-05, 4.0273771232314264e-05]
  - [-3.149971476320546e-05, -4.0273771232314264e-05]
  arclength: 8.302791573917274
  newton_iterations: 5
- parameter: 9.267909950172605
  frequency_hz: 9.26790995017
  initial_state: [0.885423041677382, -1.1221682371476427, 37.50670605291153, 1.0910839981896228]
  metrics:
    stroke_amplitude_deg: 62.88970375002745
    mean_lift_N: 0.024141094368838725
    mean_lift_gf: 2.4617065326935013
    mean_drag_N: 0.01560302617045509
    lift_to_drag: 1.5472059141034311
    lift_coefficient: 1.3481766971745175
    aero_power_W: 0.07205264286768409
    damping_power_W: 0.0015173738284481359
    input_power_W: 0.07355425715119684
    rotation_amplitude_deg: 67.54698987871271
    alpha_midstroke_deg: 24.866144875275378
    flip_phase_deg: -17.675465121559885
    flip_duration: 0.15400000000000003
    floquet_multipliers:
    - [-0.08179939089313111, 0.13372102758944776]
    - [-0.08179939089313111, -0.13372102758944776]
    - [-3.489093714884595e-05, 3.455582883112689e-05]
    - [-3.489093714884595e-05, -3.455582883112689e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00021425741412883195}
  stable: true
  collocation_multipliers:
  - [-0.08179939089313111, 0.13372102758944776]
  - [-0.08179939089313111, -0.13372102758944776]
  - [-3.489093714884595e-05, 3.455582883112689e-05]
  - [-3.489093714884595e-05, -3.455582883112689e-05]
  arclength: 8.324913570349432
  newton_iterations: 4
- parameter: 9.274932200922379
  frequency_hz: 9.27493220092
  initial_state: [0.8857110180115504, -1.1241978516857534, 37.64073093271885, 0.7328491842843384]
  metrics:
    stroke_amplitude_deg: 62.979244261248816
    mean_lift_N: 0.024219082775026324
    mean_lift_gf: 2.4696591369148817
    mean_drag_N: 0.015629612711996747
    lift_to_drag: 1.5495638453303835
    lift_coefficient: 1.3466473650058368
    aero_power_W: 0.0723527911426578
    damping_power_W: 0.0015224057722529967
    input_power_W: 0.07387895852958377
    rotation_amplitude_deg: 67.55282128204351
    alpha_midstroke_deg: 24.89755266856583
    flip_phase_deg: -17.71363806209116
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.07684301795542756, 0.1951040201660823]
    - [0.07684301795542756, -0.1951040201660823]
    - [0.002099046890146575, 0.0]
    - [6.513757278146829e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.091591364907154e-05}
  stable: true
  collocation_multipliers:
  - [0.07684301795542756, 0.1951040201660823]
  - [0.07684301795542756, -0.1951040201660823]
  - [0.002099046890146575, 0.0]
  - [6.513757278146829e-07, 0.0]
  arclength: 8.353672165711238
  newton_iterations: 4
- parameter: 9.284034052056482
  frequency_hz: 9.28403405206
  initial_state: [0.8856901541093628, -1.1264289437452661, 37.83797794886897, 0.3038917957910357]
  metrics:
    stroke_amplitude_deg: 63.08977544400637
    mean_lift_N: 0.024325554571116067
    mean_lift_gf: 2.4805162385846407
    mean_drag_N: 0.0156794321144568
    lift_to_drag: 1.5514308422361385
    lift_coefficient: 1.3451908623765596
    aero_power_W: 0.07281481872895257
    damping_power_W: 0.001529864669506342
    input_power_W: 0.07435189123591271
    rotation_amplitude_deg: 67.561493740238
    alpha_midstroke_deg: 24.903737914212297
    flip_phase_deg: -17.752912419673226
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.2390969333824176, 0.014934219562874614]
    - [0.2390969333824176, -0.014934219562874614]
    - [0.0011063603803648145, 0.0]
    - [9.506864057953202e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.694222075574479e-05}
  stable: true
  collocation_multipliers:
  - [0.2390969333824176, 0.014934219562874614]
  - [0.2390969333824176, -0.014934219562874614]
  - [0.0011063603803648145, 0.0]
  - [9.506864057953202e-07, 0.0]
  arclength: 8.391058339681587
  newton_iterations: 4
- parameter: 9.28668229485872
  frequency_hz: 9.28668229486
  initial_state: [0.8851975097601694, -1.1262340537591264, 37.91080059149246, 0.20722432388392745]
  metrics:
    stroke_amplitude_deg: 63.10881858970784
    mean_lift_N: 0.024358257676000483
    mean_lift_gf: 2.4838510272111765
    mean_drag_N: 0.01570749618161875
    lift_to_drag: 1.5507409579704396
    lift_coefficient: 1.345418870693629
    aero_power_W: 0.07301168825823925
    damping_power_W: 0.0015327165600728552
    input_power_W: 0.07452959756960648
    rotation_amplitude_deg: 67.5691125664096
    alpha_midstroke_deg: 24.91003736099346
    flip_phase_deg: -17.758920609731437
    flip_duration: 0.1525
    floquet_multipliers:
    - [-0.05748547044091532, 0.1333688488136564]
    - [-0.05748547044091532, -0.1333688488136564]
    - [1.674179194758549e-05, 5.060734853891937e-05]
    - [1.674179194758549e-05, -5.060734853891937e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00019867608558874297}
  stable: true
  collocation_multipliers:
  - [-0.05748547044091532, 0.1333688488136564]
  - [-0.05748547044091532, -0.1333688488136564]
  - [1.674179194758549e-05, 5.060734853891937e-05]
  - [1.674179194758549e-05, -5.060734853891937e-05]
  arclength: 8.415359352762314
  newton_iterations: 4
- parameter: 9.295246517222948
  frequency_hz: 9.29524651722
  initial_state: [0.8854483284220664, -1.1287174008217487, 38.08034791105892, -0.13813638072673098]
  metrics:
    stroke_amplitude_deg: 63.21354897226943
    mean_lift_N: 0.02445632136732011
    mean_lift_gf: 2.493850740805485
    mean_drag_N: 0.01574532050784602
    lift_to_drag: 1.5532437942519703
    lift_coefficient: 1.343883224403123
    aero_power_W: 0.07339165411168241
    damping_power_W: 0.0015384669618054916
    input_power_W: 0.07493428755668345
    rotation_amplitude_deg: 67.57483130161312
    alpha_midstroke_deg: 24.86058568290835
    flip_phase_deg: -17.786297607118133
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.13502684793585074, 0.20316204719527006]
    - [0.13502684793585074, -0.20316204719527006]
    - [0.0006961288491696465, 0.0]
    - [1.3947731678893377e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.560182569820609e-05}
  stable: true
  collocation_multipliers:
  - [0.13502684793585074, 0.20316204719527006]
  - [0.13502684793585074, -0.20316204719527006]
  - [0.0006961288491696465, 0.0]
  - [1.3947731678893377e-06, 0.0]
  arclength: 8.446950669767258
  newton_iterations: 3
- parameter: 9.336315229329376
  frequency_hz: 9.33631522933
  initial_state: [0.883316666928968, -1.1315225541835074, 38.740395981522354, 6.974836099008266]
  metrics:
    stroke_amplitude_deg: 63.37635971679482
    mean_lift_N: 0.024923917948861056
    mean_lift_gf: 2.541532322338521
    mean_drag_N: 0.01603955180283851
    lift_to_drag: 1.553903641151013
    lift_coefficient: 1.3505892556575931
    aero_power_W: 0.07502666101586031
    damping_power_W: 0.001533995631752225
    input_power_W: 0.07656384182016054
    rotation_amplitude_deg: 67.57031627202144
    alpha_midstroke_deg: 24.86911088930596
    flip_phase_deg: -17.296007899989732
    flip_duration: 0.1565
    floquet_multipliers:
    - [-0.07783678182446185, 0.17234915617786867]
    - [-0.07783678182446185, -0.17234915617786867]
    - [0.07505968817389827, 0.0]
    - [1.8958358287874313e-08, 0.0]
    stable: true
    periodicity_residual: 0.0015954286708124274
  verification: {status: verified, energy_balance_error: 4.1601524587718985e-05}
  stable: true
  collocation_multipliers:
  - [0.2706238937494241, 0.2614373833348968]
  - [0.2706238937494241, -0.2614373833348968]
  - [0.05559077308580489, 0.0]
  - [6.223554822590921e-09, 0.0]
  arclength: 8.488019381873686
  newton_iterations: 4
- parameter: 9.354121858024524
  frequency_hz: 9.35412185802
  initial_state: [0.8818216270074272, -1.129058544491308, 39.04709824771442, 8.244606272769976]
  metrics:
    stroke_amplitude_deg: 63.45485332619087
    mean_lift_N: 0.025113753244134604
    mean_lift_gf: 2.5608901351771096
    mean_drag_N: 0.01616006683691432
    lift_to_drag: 1.5540624613487022
    lift_coefficient: 1.3523479849425972
    aero_power_W: 0.07582520209344465
    damping_power_W: 0.0015369909634022302
    input_power_W: 0.07735077119615728
    rotation_amplitude_deg: 67.57698387036427
    alpha_midstroke_deg: 24.882685687499972
    flip_phase_deg: -17.22258603799014
    flip_duration: 0.15825000000000003
    floquet_multipliers:
    - [0.3006981607206578, 0.17173082419617833]
    - [0.3006981607206578, -0.17173082419617833]
    - [0.03318750411655987, 0.0]
    - [1.1970190258014694e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014766317792269342}
  stable: true
  collocation_multipliers:
  - [0.3006981607206578, 0.17173082419617833]
  - [0.3006981607206578, -0.17173082419617833]
  - [0.03318750411655987, 0.0]
  - [1.1970190258014694e-08, 0.0]
  arclength: 8.541408707612042
  newton_iterations: 5
- parameter: 9.38009250222744
  frequency_hz: 9.38009250223
  initial_state: [0.8801385875286629, -1.1248941624021844, 39.4807467796785, 9.061603716314064]
  metrics:
    stroke_amplitude_deg: 63.592304604347234
    mean_lift_N: 0.02538298775372328
    mean_lift_gf: 2.588344414629183
    mean_drag_N: 0.016311379546205956
    lift_to_drag: 1.5561521134260767
    lift_coefficient: 1.3534179761535725
    aero_power_W: 0.07693344912690904
    damping_power_W: 0.0015423031175702414
    input_power_W: 0.07847374210803959
    rotation_amplitude_deg: 67.58545619981058
    alpha_midstroke_deg: 24.874150439061392
    flip_phase_deg: -17.185242855165573
    flip_duration: 0.16
    floquet_multipliers:
    - [0.1900948003954861, 0.18716017123891943]
    - [0.1900948003954861, -0.18716017123891943]
    - [0.00504568571204245, 0.0]
    - [1.3104402089055131e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.5615401861726402e-05}
  stable: true
  collocation_multipliers:
  - [0.1900948003954861, 0.18716017123891943]
  - [0.1900948003954861, -0.18716017123891943]
  - [0.00504568571204245, 0.0]
  - [1.3104402089055131e-07, 0.0]
  arclength: 8.610814831071906
  newton_iterations: 6
- parameter: 9.400918411414771
  frequency_hz: 9.40091841141
  initial_state: [0.8788148884907351, -1.1225429121373334, 39.84852630080609, 9.053335181668945]
  metrics:
    stroke_amplitude_deg: 63.72678354114827
    mean_lift_N: 0.025601524920025195
    mean_lift_gf: 2.610629003790815
    mean_drag_N: 0.016428166478994623
    lift_to_drag: 1.5583921037542328
    lift_coefficient: 1.3532992471407832
    aero_power_W: 0.07787171913712779
    damping_power_W: 0.0015497636604901303
    input_power_W: 0.07942761578140396
    rotation_amplitude_deg: 67.59513231504378
    alpha_midstroke_deg: 24.883829917025977
    flip_phase_deg: -17.20859769527902
    flip_duration: 0.16100000000000003
    floquet_multipliers:
    - [0.16854862158326234, 0.1720768932522022]
    - [0.16854862158326234, -0.1720768932522022]
    - [-1.7082654622200444e-05, 2.2446082901818966e-05]
    - [-1.7082654622200444e-05, -2.2446082901818966e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.721475365600437e-05}
  stable: true
  collocation_multipliers:
  - [0.16854862158326234, 0.1720768932522022]
  - [0.16854862158326234, -0.1720768932522022]
  - [-1.7082654622200444e-05, 2.2446082901818966e-05]
  - [-1.7082654622200444e-05, -2.2446082901818966e-05]
  arclength: 8.68022095453177
  newton_iterations: 6
- parameter: 9.419873738273914
  frequency_hz: 9.41987373827
  initial_state: [0.877571642397561, -1.1210824242327768, 40.194522941808145, 8.836495906005744]
  metrics:
    stroke_amplitude_deg: 63.859747805101264
    mean_lift_N: 0.025802559686982883
    mean_lift_gf: 2.631128844914714
    mean_drag_N: 0.016534235473018716
    lift_to_drag: 1.5605535392966081
    lift_coefficient: 1.352791298214593
    aero_power_W: 0.07875787855716529
    damping_power_W: 0.0015581316265985442
    input_power_W: 0.08032720910369409
    rotation_amplitude_deg: 67.60946352917874
    alpha_midstroke_deg: 24.820922356752668
    flip_phase_deg: -17.25013060135418
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [0.024389238967343074, 0.16470652051521517]
    - [0.024389238967343074, -0.16470652051521517]
    - [0.0014779706199786213, 0.0]
    - [1.087366136372871e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013941627071595652}
  stable: true
  collocation_multipliers:
  - [0.024389238967343074, 0.16470652051521517]
  - [0.024389238967343074, -0.16470652051521517]
  - [0.0014779706199786213, 0.0]
  - [1.087366136372871e-06, 0.0]
  arclength: 8.749627077991633
  newton_iterations: 6
- parameter: 9.433002530459934
  frequency_hz: 9.43300253046
  initial_state: [0.8763958817973585, -1.1205714061379561, 40.46292918662634, 8.649776348095338]
  metrics:
    stroke_amplitude_deg: 63.95789319904912
    mean_lift_N: 0.025948530573429687
    mean_lift_gf: 2.6460137328679707
    mean_drag_N: 0.01662002529251516
    lift_to_drag: 1.5612810520279787
    lift_coefficient: 1.3524995827258839
    aero_power_W: 0.07945649699376724
    damping_power_W: 0.0015660727680559907
    input_power_W: 0.0810160167062014
    rotation_amplitude_deg: 67.62428811418685
    alpha_midstroke_deg: 24.874927978690195
    flip_phase_deg: -17.284379755826436
    flip_duration: 0.16175
    floquet_multipliers:
    - [0.01340745948666959, 0.15540974128043866]
    - [0.01340745948666959, -0.15540974128043866]
    - [0.001559922084052303, 0.0]
    - [1.1778711031738815e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.088592710738112e-05}
  stable: true
  collocation_multipliers:
  - [0.01340745948666959, 0.15540974128043866]
  - [0.01340745948666959, -0.15540974128043866]
  - [0.001559922084052303, 0.0]
  - [1.1778711031738815e-06, 0.0]
  arclength: 8.819033201451496
  newton_iterations: 3
- parameter: 9.451726954762902
  frequency_hz: 9.45172695476
  initial_state: [0.8750459043593168, -1.1196914637713333, 40.82095281825435, 8.290595189219667]
  metrics:
    stroke_amplitude_deg: 64.0992421737189
    mean_lift_N: 0.026151219003315067
    mean_lift_gf: 2.666682200681687
    mean_drag_N: 0.016727427064475588
    lift_to_drag: 1.563373667839987
    lift_coefficient: 1.351687771151675
    aero_power_W: 0.08038059762620288
    damping_power_W: 0.0015760569650356384
    input_power_W: 0.08194953659533644
    rotation_amplitude_deg: 67.63787795597058
    alpha_midstroke_deg: 24.837568089531693
    flip_phase_deg: -17.34208049237178
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [0.021443718764038333, 0.1554375557346634]
    - [0.021443718764038333, -0.1554375557346634]
    - [0.0049604840869685255, 0.0]
    - [3.513741521089721e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.685828130096367e-05}
  stable: true
  collocation_multipliers:
  - [0.021443718764038333, 0.1554375557346634]
  - [0.021443718764038333, -0.1554375557346634]
  - [0.0049604840869685255, 0.0]
  - [3.513741521089721e-07, 0.0]
  arclength: 8.909261161949319
  newton_iterations: 4
- parameter: 9.47646795598893
  frequency_hz: 9.47646795599
  initial_state: [0.8734416481787892, -1.1185897395062914, 41.288534824399186, 7.625559166105278]
  metrics:
    stroke_amplitude_deg: 64.29496034142947
    mean_lift_N: 0.026418452026640872
    mean_lift_gf: 2.6939323853345303
    mean_drag_N: 0.016860729319256564
    lift_to_drag: 1.5668629468162136
    lift_coefficient: 1.3501221912482044
    aero_power_W: 0.08158411566898152
    damping_power_W: 0.0015894494377155792
    input_power_W: 0.08317972899512134
    rotation_amplitude_deg: 67.65685892133342
    alpha_midstroke_deg: 24.814661643262035
    flip_phase_deg: -17.435927324775648
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [0.14848975956199303, 0.13842778676083778]
    - [0.14848975956199303, -0.13842778676083778]
    - [0.035129065312721544, 0.0]
    - [2.9169290348009665e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.410325206278946e-05}
  stable: true
  collocation_multipliers:
  - [0.14848975956199303, 0.13842778676083778]
  - [0.14848975956199303, -0.13842778676083778]
  - [0.035129065312721544, 0.0]
  - [2.9169290348009665e-08, 0.0]
  arclength: 9.026557510596486
  newton_iterations: 4
- parameter: 9.51223074220871
  frequency_hz: 9.51223074221
  initial_state: [0.870655627991743, -1.1179878409551869, 42.000828107053756, 6.675923877161182]
  metrics:
    stroke_amplitude_deg: 64.58703397451457
    mean_lift_N: 0.02681423915243117
    mean_lift_gf: 2.73429144024016
    mean_drag_N: 0.017066903228535255
    lift_to_drag: 1.5711250478996515
    lift_coefficient: 1.3477911941617344
    aero_power_W: 0.08344154574556499
    damping_power_W: 0.0016118161961173358
    input_power_W: 0.08505473185273316
    rotation_amplitude_deg: 67.6892300110625
    alpha_midstroke_deg: 24.849416716567124
    flip_phase_deg: -17.579755755496848
    flip_duration: 0.16075
    floquet_multipliers:
    - [0.16950133674382695, 0.10343195715620103]
    - [0.16950133674382695, -0.10343195715620103]
    - [0.09453737295175853, 0.0]
    - [1.0909926449011334e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6106229729839597e-05}
  stable: true
  collocation_multipliers:
  - [0.16950133674382695, 0.10343195715620103]
  - [0.16950133674382695, -0.10343195715620103]
  - [0.09453737295175853, 0.0]
  - [1.0909926449011334e-08, 0.0]
  arclength: 9.179042763837804
  newton_iterations: 8
- parameter: 9.531307186697596
  frequency_hz: 9.5313071867
  initial_state: [0.8688012924737903, -1.1180212713843025, 42.403896012619015, 6.253369768986113]
  metrics:
    stroke_amplitude_deg: 64.74376909066622
    mean_lift_N: 0.02703133660283523
    mean_lift_gf: 2.7564292192374795
    mean_drag_N: 0.01718769026774672
    lift_to_drag: 1.5727149012895842
    lift_coefficient: 1.3467258651951806
    aero_power_W: 0.08450852515549773
    damping_power_W: 0.0016253488921971551
    input_power_W: 0.08611372021617679
    rotation_amplitude_deg: 67.71098714411659
    alpha_midstroke_deg: 24.810853033080132
    flip_phase_deg: -17.654522638447578
    flip_duration: 0.16025
    floquet_multipliers:
    - [0.028326931764707994, 0.1531848132163199]
    - [0.028326931764707994, -0.1531848132163199]
    - [0.013868187004163961, 0.0]
    - [1.1316249212191326e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00023403740388289995}
  stable: true
  collocation_multipliers:
  - [0.028326931764707994, 0.1531848132163199]
  - [0.028326931764707994, -0.1531848132163199]
  - [0.013868187004163961, 0.0]
  - [1.1316249212191326e-07, 0.0]
  arclength: 9.270533915782595
  newton_iterations: 5
- parameter: 9.555440826061341
  frequency_hz: 9.55544082606
  initial_state: [0.867385617975287, -1.1177353900021336, 42.86552156383998, 5.302718783071549]
  metrics:
    stroke_amplitude_deg: 64.9578840009531
    mean_lift_N: 0.02729672743306901
    mean_lift_gf: 2.7834915524739854
    mean_drag_N: 0.017306609229321514
    lift_to_drag: 1.5772429521793248
    lift_coefficient: 1.3441816454424378
    aero_power_W: 0.08570804802883077
    damping_power_W: 0.0016403093243064076
    input_power_W: 0.08735809228478256
    rotation_amplitude_deg: 67.73036398035305
    alpha_midstroke_deg: 24.831621339905883
    flip_phase_deg: -17.77905185500114
    flip_duration: 0.15925000000000003
    floquet_multipliers:
    - [0.12629109178831321, 0.13306510238630234]
    - [0.12629109178831321, -0.13306510238630234]
    - [0.06477968979291766, 0.0]
    - [1.7600333600282412e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011143709060916593}
  stable: true
  collocation_multipliers:
  - [0.12629109178831321, 0.13306510238630234]
  - [0.12629109178831321, -0.13306510238630234]
  - [0.06477968979291766, 0.0]
  - [1.7600333600282412e-08, 0.0]
  arclength: 9.389472413310823
  newton_iterations: 5
- parameter: 9.588339707097877
  frequency_hz: 9.5883397071
  initial_state: [0.86467723570844, -1.117956950757813, 43.5410483869021, 4.237124180919683]
  metrics:
    stroke_amplitude_deg: 65.24855872450576
    mean_lift_N: 0.027670210256917162
    mean_lift_gf: 2.8215762015486594
    mean_drag_N: 0.01749200093385883
    lift_to_drag: 1.5818779316068194
    lift_coefficient: 1.341208693316725
    aero_power_W: 0.08749459599445775
    damping_power_W: 0.0016635421536089399
    input_power_W: 0.08917081894969701
    rotation_amplitude_deg: 67.76050959561306
    alpha_midstroke_deg: 24.847783929732334
    flip_phase_deg: -17.9378980069265
    flip_duration: 0.1575
    floquet_multipliers:
    - [-0.02863264486664713, 0.14784721528135553]
    - [-0.02863264486664713, -0.14784721528135553]
    - [0.0008534402951184133, 0.0]
    - [1.9029748130457485e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001422079754306316}
  stable: true
  collocation_multipliers:
  - [-0.02863264486664713, 0.14784721528135553]
  - [-0.02863264486664713, -0.14784721528135553]
  - [0.0008534402951184133, 0.0]
  - [1.9029748130457485e-06, 0.0]
  arclength: 9.54409246009752
  newton_iterations: 6
- parameter: 9.619051011012248
  frequency_hz: 9.61905101101
  initial_state: [0.8615850831176283, -1.1184110156940994, 44.193246791975184, 3.482346731760941]
  metrics:
    stroke_amplitude_deg: 65.51263561724471
    mean_lift_N: 0.028023711453176062
    mean_lift_gf: 2.8576232916618887
    mean_drag_N: 0.017677607727675095
    lift_to_drag: 1.5852660543713544
    lift_coefficient: 1.3388244179371998
    aero_power_W: 0.0892452806465362
    damping_power_W: 0.0016864010067486686
    input_power_W: 0.0909255932803657
    rotation_amplitude_deg: 67.79102505927848
    alpha_midstroke_deg: 24.841608502114184
    flip_phase_deg: -18.07401070331468
    flip_duration: 0.15600000000000003
    floquet_multipliers:
    - [-0.04163720615775161, 0.14606095663201593]
    - [-0.04163720615775161, -0.14606095663201593]
    - [8.672586555546501e-07, 3.916400383033634e-05]
    - [8.672586555546501e-07, -3.916400383033634e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.695994713379879e-05}
  stable: true
  collocation_multipliers:
  - [-0.04163720615775161, 0.14606095663201593]
  - [-0.04163720615775161, -0.14606095663201593]
  - [8.672586555546501e-07, 3.916400383033634e-05]
  - [8.672586555546501e-07, -3.916400383033634e-05]
  arclength: 9.698712506884217
  newton_iterations: 7
- parameter: 9.637671228265079
  frequency_hz: 9.63767122827
  initial_state: [0.8599922696410146, -1.1187042808776997, 44.577473246462, 2.8608279962714516]
  metrics:
    stroke_amplitude_deg: 65.68141148660445
    mean_lift_N: 0.028237184925044154
    mean_lift_gf: 2.8793915276923467
    mean_drag_N: 0.017779880527571547
    lift_to_drag: 1.588153805716315
    lift_coefficient: 1.3369180929753817
    aero_power_W: 0.09027328507524668
    damping_power_W: 0.0017000486133298596
    input_power_W: 0.09197353450661258
    rotation_amplitude_deg: 67.80928577199126
    alpha_midstroke_deg: 24.824594043218642
    flip_phase_deg: -18.167882153352057
    flip_duration: 0.155
    floquet_multipliers:
    - [-0.021398035502799707, 0.15901140684966567]
    - [-0.021398035502799707, -0.15901140684966567]
    - [0.000725267140062588, 0.0]
    - [1.8080708519816527e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.1834328442409235e-06}
  stable: true
  collocation_multipliers:
  - [-0.021398035502799707, 0.15901140684966567]
  - [-0.021398035502799707, -0.15901140684966567]
  - [0.000725267140062588, 0.0]
  - [1.8080708519816527e-06, 0.0]
  arclength: 9.791484534956234
  newton_iterations: 4
- parameter: 9.661620135640572
  frequency_hz: 9.66162013564
  initial_state: [0.8578236627388831, -1.1191545737923163, 45.07947647655082, 2.076746905533922]
  metrics:
    stroke_amplitude_deg: 65.90066948491716
    mean_lift_N: 0.02851443063076177
    mean_lift_gf: 2.907662721802223
    mean_drag_N: 0.01791347020126644
    lift_to_drag: 1.5917870915232197
    lift_coefficient: 1.3344358633829025
    aero_power_W: 0.09162354842779166
    damping_power_W: 0.0017181182521933671
    input_power_W: 0.09334754646396731
    rotation_amplitude_deg: 67.83149271329115
    alpha_midstroke_deg: 24.77605999556729
    flip_phase_deg: -18.288128905099818
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.019458545448411718, 0.1572670758695623]
    - [0.019458545448411718, -0.1572670758695623]
    - [0.005148617227051069, 0.0]
    - [2.593214652003976e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.29880934744511e-05}
  stable: true
  collocation_multipliers:
  - [0.019458545448411718, 0.1572670758695623]
  - [0.019458545448411718, -0.1572670758695623]
  - [0.005148617227051069, 0.0]
  - [2.593214652003976e-07, 0.0]
  arclength: 9.912088171449858
  newton_iterations: 5
- parameter: 9.689674768168434
  frequency_hz: 9.68967476817
  initial_state: [0.8550538775289748, -1.1197655007310674, 45.67892578332263, 1.2046258107226748]
  metrics:
    stroke_amplitude_deg: 66.15817041961928
    mean_lift_N: 0.02884296274007995
    mean_lift_gf: 2.9411636736377815
    mean_drag_N: 0.01807506339559279
    lift_to_drag: 1.5957323141180615
    lift_coefficient: 1.331579396151532
    aero_power_W: 0.09325222806371428
    damping_power_W: 0.0017402311989678353
    input_power_W: 0.09499453003200917
    rotation_amplitude_deg: 67.86307839606508
    alpha_midstroke_deg: 24.78671304715021
    flip_phase_deg: -18.425837741568817
    flip_duration: 0.15225
    floquet_multipliers:
    - [-0.02734800675361338, 0.15668059310147223]
    - [-0.02734800675361338, -0.15668059310147223]
    - [-3.449718406451399e-05, 8.158639441890631e-06]
    - [-3.449718406451399e-05, -8.158639441890631e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.179882700990545e-05}
  stable: true
  collocation_multipliers:
  - [-0.02734800675361338, 0.15668059310147223]
  - [-0.02734800675361338, -0.15668059310147223]
  - [-3.449718406451399e-05, 8.158639441890631e-06]
  - [-3.449718406451399e-05, -8.158639441890631e-06]
  arclength: 10.068872898891568
  newton_iterations: 4
- parameter: 9.709965787651418
  frequency_hz: 9.70996578765
  initial_state: [0.8531253313312862, -1.1202538067062355, 46.10845791289155, 0.5296843567896593]
  metrics:
    stroke_amplitude_deg: 66.34718467257962
    mean_lift_N: 0.029081154917152408
    mean_lift_gf: 2.965452516114311
    mean_drag_N: 0.018187155011542167
    lift_to_drag: 1.5989941746631922
    lift_coefficient: 1.3293637242556926
    aero_power_W: 0.09441866966314913
    damping_power_W: 0.0017559588939452628
    input_power_W: 0.09618431264198665
    rotation_amplitude_deg: 67.88104780475312
    alpha_midstroke_deg: 24.789408437801086
    flip_phase_deg: -18.52567662460835
    flip_duration: 0.151
    floquet_multipliers:
    - [0.057658967727552454, 0.15722340162142628]
    - [0.057658967727552454, -0.15722340162142628]
    - [0.008451407859988689, 0.0]
    - [1.3239618127764081e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010068258145489519}
  stable: true
  collocation_multipliers:
  - [0.057658967727552454, 0.15722340162142628]
  - [0.057658967727552454, -0.15722340162142628]
  - [0.008451407859988689, 0.0]
  - [1.3239618127764081e-07, 0.0]
  arclength: 10.17078297172868
  newton_iterations: 4
- parameter: 9.73220901588961
  frequency_hz: 9.73220901589
  initial_state: [0.8505386295572478, -1.1207307544559957, 46.59618631043755, -0.013901409322836792]
  metrics:
    stroke_amplitude_deg: 66.5456110619569
    mean_lift_N: 0.02934522722079976
    mean_lift_gf: 2.992380397057074
    mean_drag_N: 0.018323181807167615
    lift_to_drag: 1.601535559141839
    lift_coefficient: 1.3273588747734222
    aero_power_W: 0.09576380706011131
    damping_power_W: 0.001774005973522474
    input_power_W: 0.09753233119675214
    rotation_amplitude_deg: 67.90697210809066
    alpha_midstroke_deg: 24.78104723964672
    flip_phase_deg: -18.622249908968662
    flip_duration: 0.14975000000000002
    floquet_multipliers:
    - [0.13542341942673636, 0.12821916450415086]
    - [0.13542341942673636, -0.12821916450415086]
    - [0.024551321184771477, 0.0]
    - [3.613688307985563e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.62053302159296e-05}
  stable: true
  collocation_multipliers:
  - [0.13542341942673636, 0.12821916450415086]
  - [0.13542341942673636, -0.12821916450415086]
  - [0.024551321184771477, 0.0]
  - [3.613688307985563e-08, 0.0]
  arclength: 10.303266066416926
  newton_iterations: 3
- parameter: 9.76603112498
  frequency_hz: 9.76603112498
  initial_state: [0.8468632476991234, -1.1215544306181475, 47.32367218897175, -0.9994492964794808]
  metrics:
    stroke_amplitude_deg: 66.8508399004557
    mean_lift_N: 0.029747630930732828
    mean_lift_gf: 3.0334141557751964
    mean_drag_N: 0.018518712318835347
    lift_to_drag: 1.6063552594030293
    lift_coefficient: 1.3240823963501223
    aero_power_W: 0.09775856219476368
    damping_power_W: 0.0018000209652740083
    input_power_W: 0.09955707229033217
    rotation_amplitude_deg: 67.93711632500063
    alpha_midstroke_deg: 24.842713768330533
    flip_phase_deg: -18.75890960736006
    flip_duration: 0.148
    floquet_multipliers:
    - [0.2431425520502018, 0.0]
    - [0.1621602727289213, 0.0]
    - [0.018299673158859674, 0.0]
    - [4.057561227768532e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.5175915389671586e-05}
  stable: true
  collocation_multipliers:
  - [0.2431425520502018, 0.0]
  - [0.1621602727289213, 0.0]
  - [0.018299673158859674, 0.0]
  - [4.057561227768532e-08, 0.0]
  arclength: 10.475494089511646
  newton_iterations: 5
- parameter: 9.772792224324364
  frequency_hz: 9.77279222432
  initial_state: [0.8462092689115575, -1.1218115653120255, 47.47257058533822, -1.3201817991831981]
  metrics:
    stroke_amplitude_deg: 66.91703579620349
    mean_lift_N: 0.029830915463005616
    mean_lift_gf: 3.0419068145600807
    mean_drag_N: 0.018556941744312255
    lift_to_drag: 1.6075340362669868
    lift_coefficient: 1.3233308337582368
    aero_power_W: 0.09816009356113627
    damping_power_W: 0.0018052992789316762
    input_power_W: 0.09996761424404955
    rotation_amplitude_deg: 67.94174963799344
    alpha_midstroke_deg: 24.79966662844931
    flip_phase_deg: -18.782638468487562
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [0.10977541256891696, 0.15941474996134122]
    - [0.10977541256891696, -0.15941474996134122]
    - [0.0006607269991058739, 0.0]
    - [1.1293869251950415e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.2221236331489676e-05}
  stable: true
  collocation_multipliers:
  - [0.10977541256891696, 0.15941474996134122]
  - [0.10977541256891696, -0.15941474996134122]
  - [0.0006607269991058739, 0.0]
  - [1.1293869251950415e-06, 0.0]
  arclength: 10.503481143264537
  newton_iterations: 5
- parameter: 9.782241928070512
  frequency_hz: 9.78224192807
  initial_state: [0.845524925979474, -1.1222760188293703, 47.6698126674414, -1.8889598248904607]
  metrics:
    stroke_amplitude_deg: 67.00839970163213
    mean_lift_N: 0.029947470044991292
    mean_lift_gf: 3.0537920742548468
    mean_drag_N: 0.018606905898180724
    lift_to_drag: 1.6094814585975512
    lift_coefficient: 1.3223225960704812
    aero_power_W: 0.098674415448022
    damping_power_W: 0.0018112986556341178
    input_power_W: 0.10050595297341675
    rotation_amplitude_deg: 67.95230544695411
    alpha_midstroke_deg: 24.817661224608173
    flip_phase_deg: -18.800469548941255
    flip_duration: 0.14725000000000002
    floquet_multipliers:
    - [0.018943547052861342, 0.08950360521309501]
    - [0.018943547052861342, -0.08950360521309501]
    - [-2.88447852309993e-05, 4.896348482853958e-05]
    - [-2.88447852309993e-05, -4.896348482853958e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0002013698608079958}
  stable: true
  collocation_multipliers:
  - [0.018943547052861342, 0.08950360521309501]
  - [0.018943547052861342, -0.08950360521309501]
  - [-2.88447852309993e-05, 4.896348482853958e-05]
  - [-2.88447852309993e-05, -4.896348482853958e-05]
  arclength: 10.539864313143296
  newton_iterations: 4
- parameter: 9.784844219652406
  frequency_hz: 9.78484421965
  initial_state: [0.8450122715360767, -1.1222513350426295, 47.73176880937863, -1.845342187837415]
  metrics:
    stroke_amplitude_deg: 67.02568046458057
    mean_lift_N: 0.029978698826243964
    mean_lift_gf: 3.0569765237103357
    mean_drag_N: 0.01862776453694616
    lift_to_drag: 1.6093556887507598
    lift_coefficient: 1.3223153976398194
    aero_power_W: 0.09885123074668271
    damping_power_W: 0.0018134088110938278
    input_power_W: 0.10067618895497565
    rotation_amplitude_deg: 67.95154839484604
    alpha_midstroke_deg: 24.783965899079327
    flip_phase_deg: -18.805264109410103
    flip_duration: 0.14725000000000002
    floquet_multipliers:
    - [0.3338308480199861, 0.0]
    - [0.19917713582826635, 0.0]
    - [0.009524517197718905, 0.0]
    - [4.4435441429508867e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011471825978908755}
  stable: true
  collocation_multipliers:
  - [0.3338308480199861, 0.0]
  - [0.19917713582826635, 0.0]
  - [0.009524517197718905, 0.0]
  - [4.4435441429508867e-08, 0.0]
  arclength: 10.551688843353892
  newton_iterations: 4
- parameter: 9.78586182205191
  frequency_hz: 9.78586182205
  initial_state: [0.8445917336483367, -1.1221209049580552, 47.75911079930891, -1.66576371346224]
  metrics:
    stroke_amplitude_deg: 67.02659531001242
    mean_lift_N: 0.029989376527677036
    mean_lift_gf: 3.0580653462372
    mean_drag_N: 0.01864047692308695
    lift_to_drag: 1.6088309677599524
    lift_coefficient: 1.322475182508851
    aero_power_W: 0.0989456302272502
    damping_power_W: 0.001814786275064542
    input_power_W: 0.1007551648147169
    rotation_amplitude_deg: 67.95722171436068
    alpha_midstroke_deg: 24.75481161958614
    flip_phase_deg: -18.81030360792378
    flip_duration: 0.14725000000000002
    floquet_multipliers:
    - [0.5050146551899659, 0.0]
    - [0.13764136468467197, 0.0]
    - [0.0055617511463651416, 0.0]
    - [7.351175400041511e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.212325946265607e-05}
  stable: true
  collocation_multipliers:
  - [0.5050146551899659, 0.0]
  - [0.13764136468467197, 0.0]
  - [0.0055617511463651416, 0.0]
  - [7.351175400041511e-08, 0.0]
  arclength: 10.567060732627668
  newton_iterations: 3
- parameter: 9.792997121193089
  frequency_hz: 9.79299712119
  initial_state: [0.8439222353307053, -1.122405054853932, 47.90781917894409, -2.007213764587813]
  metrics:
    stroke_amplitude_deg: 67.0858616937454
    mean_lift_N: 0.030077185159534017
    mean_lift_gf: 3.0670193347915973
    mean_drag_N: 0.01868155039399641
    lift_to_drag: 1.6099940596579052
    lift_coefficient: 1.3220762448817016
    aero_power_W: 0.09933233582507224
    damping_power_W: 0.0018186044604753863
    input_power_W: 0.10115441621608073
    rotation_amplitude_deg: 67.96146876078755
    alpha_midstroke_deg: 24.782342985803275
    flip_phase_deg: -18.807721325602564
    flip_duration: 0.14700000000000002
    floquet_multipliers:
    - [0.08547532995658436, 0.1677463418639954]
    - [0.08547532995658436, -0.1677463418639954]
    - [0.013132267257495233, 0.0]
    - [5.534057056285041e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.4362617700069683e-05}
  stable: true
  collocation_multipliers:
  - [0.08547532995658436, 0.1677463418639954]
  - [0.08547532995658436, -0.1677463418639954]
  - [0.013132267257495233, 0.0]
  - [5.534057056285041e-08, 0.0]
  arclength: 10.587044188683578
  newton_iterations: 6
- parameter: 9.797304116511194
  frequency_hz: 9.79730411651
  initial_state: [0.8432412457748076, -1.1225634628236567, 48.01311292169206, -2.178642099704518]
  metrics:
    stroke_amplitude_deg: 67.11788531325156
    mean_lift_N: 0.030133538771940645
    mean_lift_gf: 3.0727658040146886
    mean_drag_N: 0.01871752858264909
    lift_to_drag: 1.6099101245596095
    lift_coefficient: 1.322126469712852
    aero_power_W: 0.09961089310531365
    damping_power_W: 0.0018213784199992357
    input_power_W: 0.10142475318070772
    rotation_amplitude_deg: 67.96274411142403
    alpha_midstroke_deg: 24.829384747073785
    flip_phase_deg: -18.794199102922523
    flip_duration: 0.14700000000000002
    floquet_multipliers:
    - [0.19242074134158205, 0.1894394990262337]
    - [0.19242074134158205, -0.1894394990262337]
    - [0.036926882273848716, 0.0]
    - [1.012149656667496e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.412731477663908e-05}
  stable: true
  collocation_multipliers:
  - [0.19242074134158205, 0.1894394990262337]
  - [0.19242074134158205, -0.1894394990262337]
  - [0.036926882273848716, 0.0]
  - [1.012149656667496e-08, 0.0]
  arclength: 10.607027644739487
  newton_iterations: 4
- parameter: 9.842264014892425
  frequency_hz: 9.84226401489
  initial_state: [0.8371442474503625, -1.1250698337240006, 48.93886106047672, -4.745536691415113]
  metrics:
    stroke_amplitude_deg: 67.20713070275309
    mean_lift_N: 0.030679302430965484
    mean_lift_gf: 3.128418209170867
    mean_drag_N: 0.019072455013319084
    lift_to_drag: 1.6085659874169769
    lift_coefficient: 1.3302624184662808
    aero_power_W: 0.1016107018643955
    damping_power_W: 0.001811838312462912
    input_power_W: 0.10341226434384368
    rotation_amplitude_deg: 67.95465435295824
    alpha_midstroke_deg: 24.74415236886514
    flip_phase_deg: -18.228046912879822
    flip_duration: 0.15275
    floquet_multipliers:
    - [-0.02655661101507572, 0.10896781753751211]
    - [-0.02655661101507572, -0.10896781753751211]
    - [0.035093371983323414, 0.0]
    - [5.122378357337204e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.93676434795284e-05}
  stable: true
  collocation_multipliers:
  - [-0.02655661101507572, 0.10896781753751211]
  - [-0.02655661101507572, -0.10896781753751211]
  - [0.035093371983323414, 0.0]
  - [5.122378357337204e-08, 0.0]
  arclength: 10.633006137612169
  newton_iterations: 10
- parameter: 9.849608961684993
  frequency_hz: 9.84960896168
  initial_state: [0.8365246055026155, -1.125682205979915, 49.07637470827162, -5.271447841268645]
  metrics:
    stroke_amplitude_deg: 67.2332934601141
    mean_lift_N: 0.030759120306602987
    mean_lift_gf: 3.136557367358169
    mean_drag_N: 0.0191099805162488
    lift_to_drag: 1.6095840746906664
    lift_coefficient: 1.3306986984819478
    aero_power_W: 0.10189500988769769
    damping_power_W: 0.0018109491226343311
    input_power_W: 0.10371914431113673
    rotation_amplitude_deg: 67.95314839144
    alpha_midstroke_deg: 24.810401020890993
    flip_phase_deg: -18.194994333693366
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.24785184961479967, 0.0]
    - [0.03060728261759898, 0.023215520909196433]
    - [0.03060728261759898, -0.023215520909196433]
    - [6.591532766872645e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012712504419776598}
  stable: true
  collocation_multipliers:
  - [0.24785184961479967, 0.0]
  - [0.03060728261759898, 0.023215520909196433]
  - [0.03060728261759898, -0.023215520909196433]
  - [6.591532766872645e-08, 0.0]
  arclength: 10.648593233335777
  newton_iterations: 4
- parameter: 9.856657474239679
  frequency_hz: 9.85665747424
  initial_state: [0.8350343499970883, -1.1254475123206278, 49.23836943828048, -5.108185527448635]
  metrics:
    stroke_amplitude_deg: 67.27347892533669
    mean_lift_N: 0.03084249622741877
    mean_lift_gf: 3.1450593451809503
    mean_drag_N: 0.01916682532607169
    lift_to_drag: 1.609160395773276
    lift_coefficient: 1.3308067281547178
    aero_power_W: 0.10237068872029732
    damping_power_W: 0.0018164864781508824
    input_power_W: 0.1041700373380721
    rotation_amplitude_deg: 67.96412190853883
    alpha_midstroke_deg: 24.787325426483825
    flip_phase_deg: -18.20392377866947
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [-0.000968569954666024, 0.05562803382727609]
    - [-0.000968569954666024, -0.05562803382727609]
    - [0.000837684567865611, 0.0]
    - [9.098729976298146e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001645181360594258}
  stable: true
  collocation_multipliers:
  - [-0.000968569954666024, 0.05562803382727609]
  - [-0.000968569954666024, -0.05562803382727609]
  - [0.000837684567865611, 0.0]
  - [9.098729976298146e-06, 0.0]
  arclength: 10.668856457776469
  newton_iterations: 6
- parameter: 9.863398966644548
  frequency_hz: 9.86339896664
  initial_state: [0.8344207549162935, -1.1259980633255946, 49.369426344992576, -5.577237172395704]
  metrics:
    stroke_amplitude_deg: 67.30281910511215
    mean_lift_N: 0.030915712116011813
    mean_lift_gf: 3.152525288045542
    mean_drag_N: 0.019200742906867296
    lift_to_drag: 1.610131038469067
    lift_coefficient: 1.3309817889462978
    aero_power_W: 0.10265251204166607
    damping_power_W: 0.001816501074860029
    input_power_W: 0.10447319818031091
    rotation_amplitude_deg: 67.96112179314905
    alpha_midstroke_deg: 24.781866846326718
    flip_phase_deg: -18.1877164146837
    flip_duration: 0.15425
    floquet_multipliers:
    - [0.06238805355660181, 0.16289094609777607]
    - [0.06238805355660181, -0.16289094609777607]
    - [0.009246589003433437, 0.0]
    - [8.425757052499392e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.0058731403833686e-05}
  stable: true
  collocation_multipliers:
  - [0.06238805355660181, 0.16289094609777607]
  - [0.06238805355660181, -0.16289094609777607]
  - [0.009246589003433437, 0.0]
  - [8.425757052499392e-08, 0.0]
  arclength: 10.68911968221716
  newton_iterations: 3
- parameter: 9.866878011641814
  frequency_hz: 9.86687801164
  initial_state: [0.8336354310087395, -1.125828238928866, 49.450004937713345, -5.455140525429206]
  metrics:
    stroke_amplitude_deg: 67.32295337364613
    mean_lift_N: 0.030957152961317055
    mean_lift_gf: 3.1567510782292683
    mean_drag_N: 0.019229909064899353
    lift_to_drag: 1.6098439600956627
    lift_coefficient: 1.33102970271438
    aero_power_W: 0.10289533164331875
    damping_power_W: 0.0018194812582241159
    input_power_W: 0.10470244069475847
    rotation_amplitude_deg: 67.9648756667139
    alpha_midstroke_deg: 24.77837386741328
    flip_phase_deg: -18.19373053460411
    flip_duration: 0.15400000000000003
    floquet_multipliers:
    - [0.030545548710075247, 0.14995559198730432]
    - [0.030545548710075247, -0.14995559198730432]
    - [0.008730126257743998, 0.0]
    - [1.000220605680736e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011816540953873354}
  stable: true
  collocation_multipliers:
  - [0.030545548710075247, 0.14995559198730432]
  - [0.030545548710075247, -0.14995559198730432]
  - [0.008730126257743998, 0.0]
  - [1.000220605680736e-07, 0.0]
  arclength: 10.71546187399006
  newton_iterations: 3
- parameter: 9.877008127969495
  frequency_hz: 9.87700812797
  initial_state: [0.8326361880973734, -1.1265262983234785, 49.648800732977385, -6.045254524434214]
  metrics:
    stroke_amplitude_deg: 67.37384382602973
    mean_lift_N: 0.0310676085409757
    mean_lift_gf: 3.1680144127684478
    mean_drag_N: 0.01928139323771565
    lift_to_drag: 1.6112740484025527
    lift_coefficient: 1.3310271742454387
    aero_power_W: 0.103351121850591
    damping_power_W: 0.0018210506330660287
    input_power_W: 0.10518583180717841
    rotation_amplitude_deg: 67.96650678188112
    alpha_midstroke_deg: 24.796239808141884
    flip_phase_deg: -18.18806196843336
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.17395503270059282, 0.13618990290196675]
    - [0.17395503270059282, -0.13618990290196675]
    - [0.0034152377513174074, 0.0]
    - [1.3665138753164475e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001298589675691422}
  stable: true
  collocation_multipliers:
  - [0.17395503270059282, 0.13618990290196675]
  - [0.17395503270059282, -0.13618990290196675]
  - [0.0034152377513174074, 0.0]
  - [1.3665138753164475e-07, 0.0]
  arclength: 10.749706723294828
  newton_iterations: 4
- parameter: 9.885534019572525
  frequency_hz: 9.88553401957
  initial_state: [0.8312667130333318, -1.126564488271296, 49.82871002524084, -6.117217245606481]
  metrics:
    stroke_amplitude_deg: 67.42107727912344
    mean_lift_N: 0.03116473592389591
    mean_lift_gf: 3.1779186494772333
    mean_drag_N: 0.019336122884852827
    lift_to_drag: 1.611736546642924
    lift_coefficient: 1.3310193747644794
    aero_power_W: 0.10384009174424097
    damping_power_W: 0.0018255517799356511
    input_power_W: 0.10567079083246633
    rotation_amplitude_deg: 67.97246013260828
    alpha_midstroke_deg: 24.729471448980732
    flip_phase_deg: -18.196777688442427
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.062040272119972165, 0.14060511166236467]
    - [0.062040272119972165, -0.14060511166236467]
    - [0.0007413879642836157, 0.0]
    - [1.307456433832524e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.871079556764382e-05}
  stable: true
  collocation_multipliers:
  - [0.062040272119972165, 0.14060511166236467]
  - [0.062040272119972165, -0.14060511166236467]
  - [0.0007413879642836157, 0.0]
  - [1.307456433832524e-06, 0.0]
  arclength: 10.794225027391027
  newton_iterations: 5
- parameter: 9.897902008370789
  frequency_hz: 9.89790200837
  initial_state: [0.8296286888200958, -1.1269863738309345, 50.08261844845069, -6.498629797053829]
  metrics:
    stroke_amplitude_deg: 67.49085690416365
    mean_lift_N: 0.031302727225653415
    mean_lift_gf: 3.191989846242439
    mean_drag_N: 0.01940742907213895
    lift_to_drag: 1.6129249839996167
    lift_coefficient: 1.330817685600592
    aero_power_W: 0.10448943486955906
    damping_power_W: 0.0018305279942351948
    input_power_W: 0.10633451036984104
    rotation_amplitude_deg: 67.9792133942785
    alpha_midstroke_deg: 24.74141202582152
    flip_phase_deg: -18.211249198230107
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.16999597566013958, 0.11741297236408618]
    - [0.16999597566013958, -0.11741297236408618]
    - [-1.2685758129972928e-05, 1.925917472393266e-05]
    - [-1.2685758129972928e-05, -1.925917472393266e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013680888731411596}
  stable: true
  collocation_multipliers:
  - [0.16999597566013958, 0.11741297236408618]
  - [0.16999597566013958, -0.11741297236408618]
  - [-1.2685758129972928e-05, 1.925917472393266e-05]
  - [-1.2685758129972928e-05, -1.925917472393266e-05]
  arclength: 10.852098822716085
  newton_iterations: 4
- parameter: 9.91000314292436
  frequency_hz: 9.91000314292
  initial_state: [0.8273279360683283, -1.12680460294713, 50.35001675075989, -6.419786857502282]
  metrics:
    stroke_amplitude_deg: 67.55965405532321
    mean_lift_N: 0.03144326040753834
    mean_lift_gf: 3.2063202426453823
    mean_drag_N: 0.01949408495335207
    lift_to_drag: 1.6129641623487216
    lift_coefficient: 1.3308151157551742
    aero_power_W: 0.10525030775645178
    damping_power_W: 0.0018386620494467978
    input_power_W: 0.1070732430444054
    rotation_amplitude_deg: 67.99187582252816
    alpha_midstroke_deg: 24.775249436287325
    flip_phase_deg: -18.22985803310897
    flip_duration: 0.155
    floquet_multipliers:
    - [0.04134497642122422, 0.14041178940540208]
    - [0.04134497642122422, -0.14041178940540208]
    - [-1.4710636801220113e-05, 2.8136114905966513e-05]
    - [-1.4710636801220113e-05, -2.8136114905966513e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001468785388956471}
  stable: true
  collocation_multipliers:
  - [0.04134497642122422, 0.14041178940540208]
  - [0.04134497642122422, -0.14041178940540208]
  - [-1.4710636801220113e-05, 2.8136114905966513e-05]
  - [-1.4710636801220113e-05, -2.8136114905966513e-05]
  arclength: 10.927334756638661
  newton_iterations: 4
- parameter: 9.928698355917374
  frequency_hz: 9.92869835592
  initial_state: [0.8245894427416832, -1.127219630429598, 50.740761438140275, -6.831388676193223]
  metrics:
    stroke_amplitude_deg: 67.66986187014474
    mean_lift_N: 0.03165381181907451
    mean_lift_gf: 3.227790511446264
    mean_drag_N: 0.019604347172572548
    lift_to_drag: 1.6146322823419368
    lift_coefficient: 1.3303422200779735
    aero_power_W: 0.10628679597720714
    damping_power_W: 0.0018479944310986264
    input_power_W: 0.1081223271708023
    rotation_amplitude_deg: 68.00475067624183
    alpha_midstroke_deg: 24.792775016015547
    flip_phase_deg: -18.266056895884113
    flip_duration: 0.1555
    floquet_multipliers:
    - [0.12243338667975108, 0.13422640435382666]
    - [0.12243338667975108, -0.13422640435382666]
    - [0.004436256213065605, 0.0]
    - [1.4938381136603365e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.000115269785895219}
  stable: true
  collocation_multipliers:
  - [0.12243338667975108, 0.13422640435382666]
  - [0.12243338667975108, -0.13422640435382666]
  - [0.004436256213065605, 0.0]
  - [1.4938381136603365e-07, 0.0]
  arclength: 11.02514147073801
  newton_iterations: 3
- parameter: 9.940446127994967
  frequency_hz: 9.94044612799
  initial_state: [0.8226948709428272, -1.1272462518180197, 50.986089625130845, -6.912592472606976]
  metrics:
    stroke_amplitude_deg: 67.73864550864275
    mean_lift_N: 0.03178691179267598
    mean_lift_gf: 3.2413629315491
    mean_drag_N: 0.01967697088221168
    lift_to_drag: 1.6154372531705017
    lift_coefficient: 1.3300750267338355
    aero_power_W: 0.10696623463625417
    damping_power_W: 0.0018547232992195306
    input_power_W: 0.10880023681886977
    rotation_amplitude_deg: 68.01692381908035
    alpha_midstroke_deg: 24.764898508098067
    flip_phase_deg: -18.290350975281665
    flip_duration: 0.1555
    floquet_multipliers:
    - [-0.023594879730399768, 0.10147201087461123]
    - [-0.023594879730399768, -0.10147201087461123]
    - [-4.400129213952335e-05, 5.665643799685943e-06]
    - [-4.400129213952335e-05, -5.665643799685943e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001904510248302366}
  stable: true
  collocation_multipliers:
  - [-0.023594879730399768, 0.10147201087461123]
  - [-0.023594879730399768, -0.10147201087461123]
  - [-4.400129213952335e-05, 5.665643799685943e-06]
  - [-4.400129213952335e-05, -5.665643799685943e-06]
  arclength: 11.088715834902587
  newton_iterations: 5
- parameter: 9.957819497791633
  frequency_hz: 9.95781949779
  initial_state: [0.8202241598127904, -1.12771175634995, 51.34803348926963, -7.358920519672878]
  metrics:
    stroke_amplitude_deg: 67.84657328592044
    mean_lift_N: 0.03198216773834565
    mean_lift_gf: 3.2612734968970694
    mean_drag_N: 0.01977428447506367
    lift_to_drag: 1.617361567680323
    lift_coefficient: 1.3293401840282517
    aero_power_W: 0.10792656134742243
    damping_power_W: 0.0018637231977492233
    input_power_W: 0.10978155426402925
    rotation_amplitude_deg: 68.0248779892833
    alpha_midstroke_deg: 24.757799451153918
    flip_phase_deg: -18.33745765959222
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.35110903449346786, 0.0]
    - [0.13174417099394373, 0.0]
    - [0.020375063223677273, 0.0]
    - [2.2597537968948957e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.952411678749464e-05}
  stable: true
  collocation_multipliers:
  - [0.35110903449346786, 0.0]
  - [0.13174417099394373, 0.0]
  - [0.020375063223677273, 0.0]
  - [2.2597537968948957e-08, 0.0]
  arclength: 11.171362508316538
  newton_iterations: 5
- parameter: 9.95934084331141
  frequency_hz: 9.95934084331
  initial_state: [0.819777597510662, -1.127545438091477, 51.38362529115576, -7.233648588432719]
  metrics:
    stroke_amplitude_deg: 67.85363023879334
    mean_lift_N: 0.03200049687243691
    mean_lift_gf: 3.26314254841734
    mean_drag_N: 0.019788723022273
    lift_to_drag: 1.6171077252644888
    lift_coefficient: 1.32941913593534
    aero_power_W: 0.10804472240951092
    damping_power_W: 0.0018652686340429844
    input_power_W: 0.1098887082347318
    rotation_amplitude_deg: 68.03127583931689
    alpha_midstroke_deg: 24.807142360703278
    flip_phase_deg: -18.3382736881366
    flip_duration: 0.1555
    floquet_multipliers:
    - [-0.004668152930419738, 0.11958615971164313]
    - [-0.004668152930419738, -0.11958615971164313]
    - [0.0005524879705392245, 0.0]
    - [2.5286792840538707e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00019367603063126716}
  stable: true
  collocation_multipliers:
  - [-0.004668152930419738, 0.11958615971164313]
  - [-0.004668152930419738, -0.11958615971164313]
  - [0.0005524879705392245, 0.0]
  - [2.5286792840538707e-06, 0.0]
  arclength: 11.184792592746305
  newton_iterations: 4
- parameter: 9.963785412052987
  frequency_hz: 9.96378541205
  initial_state: [0.8195975723144824, -1.1279805359909294, 51.46366476025641, -7.598937544937657]
  metrics:
    stroke_amplitude_deg: 67.88530092228638
    mean_lift_N: 0.03204751997296171
    mean_lift_gf: 3.267937570216303
    mean_drag_N: 0.019800039300526304
    lift_to_drag: 1.6185584021598307
    lift_coefficient: 1.328944278570906
    aero_power_W: 0.10821899703191945
    damping_power_W: 0.001866077170158572
    input_power_W: 0.11009459700331957
    rotation_amplitude_deg: 68.02687912209184
    alpha_midstroke_deg: 24.786094455657405
    flip_phase_deg: -18.357006259879302
    flip_duration: 0.15525
    floquet_multipliers:
    - [-0.001025445851448547, 0.12197966284087233]
    - [-0.001025445851448547, -0.12197966284087233]
    - [0.0009441524897659233, 0.0]
    - [1.492583032621034e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.649653571337014e-05}
  stable: true
  collocation_multipliers:
  - [-0.001025445851448547, 0.12197966284087233]
  - [-0.001025445851448547, -0.12197966284087233]
  - [0.0009441524897659233, 0.0]
  - [1.492583032621034e-06, 0.0]
  arclength: 11.202251702505002
  newton_iterations: 3
- parameter: 9.967070095719007
  frequency_hz: 9.96707009572
  initial_state: [0.8186950147764237, -1.1277485808518484, 51.5436635474195, -7.433174486828375]
  metrics:
    stroke_amplitude_deg: 67.90258032663832
    mean_lift_N: 0.03208722321368718
    mean_lift_gf: 3.271986174043856
    mean_drag_N: 0.01983062874509315
    lift_to_drag: 1.6180638358038333
    lift_coefficient: 1.3290371647384323
    aero_power_W: 0.10846946136026911
    damping_power_W: 0.0018692550787782697
    input_power_W: 0.11032578642577875
    rotation_amplitude_deg: 68.03157547598474
    alpha_midstroke_deg: 24.790160871922826
    flip_phase_deg: -18.36127871976243
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.13738530666151944, 0.1114684865410496]
    - [0.13738530666151944, -0.1114684865410496]
    - [0.019662190571060396, 0.0]
    - [3.425983598158533e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011719846907525168}
  stable: true
  collocation_multipliers:
  - [0.13738530666151944, 0.1114684865410496]
  - [0.13738530666151944, -0.1114684865410496]
  - [0.019662190571060396, 0.0]
  - [3.425983598158533e-08, 0.0]
  arclength: 11.224948545191308
  newton_iterations: 4
- parameter: 9.971452970571733
  frequency_hz: 9.97145297057
  initial_state: [0.8183328375347511, -1.1280387344343048, 51.627280759678236, -7.6829587685928695]
  metrics:
    stroke_amplitude_deg: 67.93264520279857
    mean_lift_N: 0.032134958263016634
    mean_lift_gf: 3.2768537944167107
    mean_drag_N: 0.01984710411057768
    lift_to_drag: 1.6191257970924857
    lift_coefficient: 1.3286676751587172
    aero_power_W: 0.10867160985944735
    damping_power_W: 0.001870759864632634
    input_power_W: 0.1105486215114138
    rotation_amplitude_deg: 68.03401292169681
    alpha_midstroke_deg: 24.796603676301203
    flip_phase_deg: -18.378299767120406
    flip_duration: 0.1555
    floquet_multipliers:
    - [-0.12897477012945258, 0.046346934840950774]
    - [-0.12897477012945258, -0.046346934840950774]
    - [0.019556698207457777, 0.0]
    - [5.436995930776132e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.6552377120066196e-05}
  stable: true
  collocation_multipliers:
  - [-0.12897477012945258, 0.046346934840950774]
  - [-0.12897477012945258, -0.046346934840950774]
  - [0.019556698207457777, 0.0]
  - [5.436995930776132e-08, 0.0]
  arclength: 11.239701492937407
  newton_iterations: 9
- parameter: 9.973519367309443
  frequency_hz: 9.97351936731
  initial_state: [0.8183492528617182, -1.1283356228625938, 51.66297809325857, -7.920514901233773]
  metrics:
    stroke_amplitude_deg: 67.94913357248103
    mean_lift_N: 0.03215635521278577
    mean_lift_gf: 3.279035676075497
    mean_drag_N: 0.019849905664487178
    lift_to_drag: 1.6199752158175575
    lift_coefficient: 1.3283565793088397
    aero_power_W: 0.10874135343164301
    damping_power_W: 0.0018709930996393138
    input_power_W: 0.11063724593681958
    rotation_amplitude_deg: 68.03171625269256
    alpha_midstroke_deg: 24.773678265569966
    flip_phase_deg: -18.389897838121005
    flip_duration: 0.15525
    floquet_multipliers:
    - [-0.060842721398612215, 0.09864990437841284]
    - [-0.060842721398612215, -0.09864990437841284]
    - [0.003533257596258556, 0.0]
    - [4.403135530505265e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00022505445906949594}
  stable: true
  collocation_multipliers:
  - [-0.060842721398612215, 0.09864990437841284]
  - [-0.060842721398612215, -0.09864990437841284]
  - [0.003533257596258556, 0.0]
  - [4.403135530505265e-07, 0.0]
  arclength: 11.248553261585066
  newton_iterations: 3
- parameter: 9.976392333459229
  frequency_hz: 9.97639233346
  initial_state: [0.8174219409819341, -1.1279802474258454, 51.73368390925599, -7.663935132653298]
  metrics:
    stroke_amplitude_deg: 67.96186130016538
    mean_lift_N: 0.032191561208693854
    mean_lift_gf: 3.2826256885576477
    mean_drag_N: 0.01988010396379673
    lift_to_drag: 1.6192853552132966
    lift_coefficient: 1.3285473623296409
    aero_power_W: 0.10897737433600298
    damping_power_W: 0.001874105754213267
    input_power_W: 0.11084887822302003
    rotation_amplitude_deg: 68.04012527469595
    alpha_midstroke_deg: 24.785531559414032
    flip_phase_deg: -18.390286620911343
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.36822225753906035, 0.0]
    - [0.12062503391834871, 0.0]
    - [0.030455958207892465, 0.0]
    - [1.5467129554108778e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.3472201414421032e-05}
  stable: true
  collocation_multipliers:
  - [0.36822225753906035, 0.0]
  - [0.12062503391834871, 0.0]
  - [0.030455958207892465, 0.0]
  - [1.5467129554108778e-08, 0.0]
  arclength: 11.260060560827023
  newton_iterations: 4
- parameter: 9.977499875808341
  frequency_hz: 9.97749987581
  initial_state: [0.8169107399504538, -1.1277291105134295, 51.76442788468971, -7.468885549882583]
  metrics:
    stroke_amplitude_deg: 67.96519219976625
    mean_lift_N: 0.032206012334300455
    mean_lift_gf: 3.2840992932653306
    mean_drag_N: 0.019895780928255117
    lift_to_drag: 1.6187357737017944
    lift_coefficient: 1.3287184492119595
    aero_power_W: 0.10909168873924827
    damping_power_W: 0.0018758031569949861
    input_power_W: 0.11094490647657831
    rotation_amplitude_deg: 68.04323848295701
    alpha_midstroke_deg: 24.756444877102872
    flip_phase_deg: -18.38798619969474
    flip_duration: 0.1555
    floquet_multipliers:
    - [0.09986704046715959, 0.12821626890229615]
    - [0.09986704046715959, -0.12821626890229615]
    - [0.017466272594828563, 0.0]
    - [4.5044896100954076e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00020357329040342824}
  stable: true
  collocation_multipliers:
  - [0.09986704046715959, 0.12821626890229615]
  - [0.09986704046715959, -0.12821626890229615]
  - [0.017466272594828563, 0.0]
  - [4.5044896100954076e-08, 0.0]
  arclength: 11.275020049841567
  newton_iterations: 3
- parameter: 9.983471056519319
  frequency_hz: 9.98347105652
  initial_state: [0.8165382572362381, -1.128208927246973, 51.87551991339409, -7.880246270962253]
  metrics:
    stroke_amplitude_deg: 68.00813017653114
    mean_lift_N: 0.03227028383908345
    mean_lift_gf: 3.2906531628113016
    mean_drag_N: 0.019914010763699606
    lift_to_drag: 1.6204813898116177
    lift_coefficient: 1.3280993409217474
    aero_power_W: 0.10934991808672316
    damping_power_W: 0.0018775295836593443
    input_power_W: 0.11123930478529337
    rotation_amplitude_deg: 68.04167535084707
    alpha_midstroke_deg: 24.748610069701385
    flip_phase_deg: -18.41450548215704
    flip_duration: 0.1555
    floquet_multipliers:
    - [0.07512267256505636, 0.13243485158480856]
    - [0.07512267256505636, -0.13243485158480856]
    - [0.016560789550135298, 0.0]
    - [5.165407582489339e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010659105550641416}
  stable: true
  collocation_multipliers:
  - [0.07512267256505636, 0.13243485158480856]
  - [0.07512267256505636, -0.13243485158480856]
  - [0.016560789550135298, 0.0]
  - [5.165407582489339e-08, 0.0]
  arclength: 11.294467385560475
  newton_iterations: 5
- parameter: 9.986015290309442
  frequency_hz: 9.98601529031
  initial_state: [0.8156684373113081, -1.1279114137296402, 51.941105717076724, -7.654401692826556]
  metrics:
    stroke_amplitude_deg: 68.0194877455719
    mean_lift_N: 0.03230174493950236
    mean_lift_gf: 3.29386130222883
    mean_drag_N: 0.019942206927895563
    lift_to_drag: 1.619767814881011
    lift_coefficient: 1.3282731304633448
    aero_power_W: 0.10956763411376509
    damping_power_W: 0.0018804574875828921
    input_power_W: 0.11143336274120241
    rotation_amplitude_deg: 68.04767372409297
    alpha_midstroke_deg: 24.75505735714686
    flip_phase_deg: -18.41527224287861
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.13998753638065714, 0.10618771079935115]
    - [0.13998753638065714, -0.10618771079935115]
    - [0.02225635348247753, 0.0]
    - [3.000377693667923e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00013217639478203382}
  stable: true
  collocation_multipliers:
  - [0.13998753638065714, 0.10618771079935115]
  - [0.13998753638065714, -0.10618771079935115]
  - [0.02225635348247753, 0.0]
  - [3.000377693667923e-08, 0.0]
  arclength: 11.319748921995055
  newton_iterations: 3
- parameter: 9.992322682124165
  frequency_hz: 9.99232268212
  initial_state: [0.8153728216879679, -1.128502564047849, 52.057166542335324, -8.153454231254539]
  metrics:
    stroke_amplitude_deg: 68.06708593458984
    mean_lift_N: 0.03236942893013116
    mean_lift_gf: 3.3007631484891538
    mean_drag_N: 0.019959319227557164
    lift_to_drag: 1.6217701897086636
    lift_coefficient: 1.3275179188276096
    aero_power_W: 0.10983133416231902
    damping_power_W: 0.0018822271512951023
    input_power_W: 0.11173923557334448
    rotation_amplitude_deg: 68.0476161650454
    alpha_midstroke_deg: 24.733545349487272
    flip_phase_deg: -18.44682923017625
    flip_duration: 0.15525
    floquet_multipliers:
    - [-0.05274866329495119, 0.10703374348666986]
    - [-0.05274866329495119, -0.10703374348666986]
    - [0.0026757926238229956, 0.0]
    - [5.426831365714783e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00022976942341348556}
  stable: true
  collocation_multipliers:
  - [-0.05274866329495119, 0.10703374348666986]
  - [-0.05274866329495119, -0.10703374348666986]
  - [0.0026757926238229956, 0.0]
  - [5.426831365714783e-07, 0.0]
  arclength: 11.336181920677532
  newton_iterations: 5
- parameter: 9.996919717110822
  frequency_hz: 9.99691971711
  initial_state: [0.8138419681496364, -1.127932312748379, 52.170600864875816, -7.720969320131567]
  metrics:
    stroke_amplitude_deg: 68.08634378870251
    mean_lift_N: 0.03242558779394931
    mean_lift_gf: 3.306489758882932
    mean_drag_N: 0.020008024267908958
    lift_to_drag: 1.62062917156478
    lift_coefficient: 1.3278468667358345
    aero_power_W: 0.11021295718956602
    damping_power_W: 0.0018872719890386394
    input_power_W: 0.11207964018218258
    rotation_amplitude_deg: 68.05752243892198
    alpha_midstroke_deg: 24.720286876973503
    flip_phase_deg: -18.446693719006383
    flip_duration: 0.15525
    floquet_multipliers:
    - [-0.020250682539783377, 0.12015464036754583]
    - [-0.020250682539783377, -0.12015464036754583]
    - [-3.628911330702046e-05, 5.468762734899453e-06]
    - [-3.628911330702046e-05, -5.468762734899453e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00018369970128924196}
  stable: true
  collocation_multipliers:
  - [-0.020250682539783377, 0.12015464036754583]
  - [-0.020250682539783377, -0.12015464036754583]
  - [-3.628911330702046e-05, 5.468762734899453e-06]
  - [-3.628911330702046e-05, -5.468762734899453e-06]
  arclength: 11.357544818964753
  newton_iterations: 5
- parameter: 10.002925601869217
  frequency_hz: 10.0029256019
  initial_state: [0.8133137389456255, -1.128297396913352, 52.28627813587417, -8.045746702360209]
  metrics:
    stroke_amplitude_deg: 68.1291813358805
    mean_lift_N: 0.032491244779420975
    mean_lift_gf: 3.313184908141004
    mean_drag_N: 0.020030316181755006
    lift_to_drag: 1.6221034398356748
    lift_coefficient: 1.3272676311097504
    aero_power_W: 0.11049869967284878
    damping_power_W: 0.0018896363028730676
    input_power_W: 0.11239414840449405
    rotation_amplitude_deg: 68.05826185222043
    alpha_midstroke_deg: 24.73417231939944
    flip_phase_deg: -18.473372721921876
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.18277084978669114, 0.03560826921429219]
    - [0.18277084978669114, -0.03560826921429219]
    - [0.05618226080272084, 0.0]
    - [9.999586678263785e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.171469204322131e-05}
  stable: true
  collocation_multipliers:
  - [0.18277084978669114, 0.03560826921429219]
  - [0.18277084978669114, -0.03560826921429219]
  - [0.05618226080272084, 0.0]
  - [9.999586678263785e-09, 0.0]
  arclength: 11.385316586738139
  newton_iterations: 3
- parameter: 10.011934454306333
  frequency_hz: 10.0119344543
  initial_state: [0.8122603599975943, -1.1286715711350206, 52.467111233736766, -8.387675991252387]
  metrics:
    stroke_amplitude_deg: 68.1917344608845
    mean_lift_N: 0.03259168798821181
    mean_lift_gf: 3.3234272649897583
    mean_drag_N: 0.020071411737713245
    lift_to_drag: 1.6237865285267181
    lift_coefficient: 1.3265387961550883
    aero_power_W: 0.1109707377648515
    damping_power_W: 0.001894167701864574
    input_power_W: 0.11289394433668543
    rotation_amplitude_deg: 68.06308514279866
    alpha_midstroke_deg: 24.790118535251036
    flip_phase_deg: -18.510732643309396
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.09853774860497357, 0.12344878896754354]
    - [0.09853774860497357, -0.12344878896754354]
    - [0.026035845309220425, 0.0]
    - [3.0630046051718235e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00025722256530205954}
  stable: true
  collocation_multipliers:
  - [0.09853774860497357, 0.12344878896754354]
  - [0.09853774860497357, -0.12344878896754354]
  - [0.026035845309220425, 0.0]
  - [3.0630046051718235e-08, 0.0]
  arclength: 11.42141988484354
  newton_iterations: 5
- parameter: 10.018220362504207
  frequency_hz: 10.0182203625
  initial_state: [0.8107529919628477, -1.1283209324213685, 52.6078108967386, -8.142858785816973]
  metrics:
    stroke_amplitude_deg: 68.22454434452428
    mean_lift_N: 0.03266494882757247
    mean_lift_gf: 3.3308977915570015
    mean_drag_N: 0.020120916358507594
    lift_to_drag: 1.6234324642854034
    lift_coefficient: 1.3265759060998512
    aero_power_W: 0.11140387745459401
    damping_power_W: 0.001899229658133015
    input_power_W: 0.1133054747733796
    rotation_amplitude_deg: 68.0721369629033
    alpha_midstroke_deg: 24.753595178367725
    flip_phase_deg: -18.520894492678927
    flip_duration: 0.155
    floquet_multipliers:
    - [-0.02912777882527865, 0.12183798852677397]
    - [-0.02912777882527865, -0.12183798852677397]
    - [0.00029842173752885157, 0.0]
    - [4.27428740857916e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.08962599318935e-05}
  stable: true
  collocation_multipliers:
  - [-0.02912777882527865, 0.12183798852677397]
  - [-0.02912777882527865, -0.12183798852677397]
  - [0.00029842173752885157, 0.0]
  - [4.27428740857916e-06, 0.0]
  arclength: 11.468354172380563
  newton_iterations: 3
- parameter: 10.030671045452536
  frequency_hz: 10.0306710455
  initial_state: [0.8091112042493158, -1.1287018840555754, 52.86137373331586, -8.510851222442458]
  metrics:
    stroke_amplitude_deg: 68.30979523145335
    mean_lift_N: 0.03280460510794056
    mean_lift_gf: 3.3451387688905547
    mean_drag_N: 0.02018159344561342
    lift_to_drag: 1.625471506813592
    lift_coefficient: 1.3256273092101944
    aero_power_W: 0.11208387221984702
    damping_power_W: 0.001906128398221841
    input_power_W: 0.11401556160827588
    rotation_amplitude_deg: 68.07917965134432
    alpha_midstroke_deg: 24.767112019724493
    flip_phase_deg: -18.571877514292733
    flip_duration: 0.1545
    floquet_multipliers:
    - [0.17682724198940766, 0.04185512377526951]
    - [0.17682724198940766, -0.04185512377526951]
    - [0.06255705778880757, 0.0]
    - [9.653965792096905e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00022418860940086427}
  stable: true
  collocation_multipliers:
  - [0.17682724198940766, 0.04185512377526951]
  - [0.17682724198940766, -0.04185512377526951]
  - [0.06255705778880757, 0.0]
  - [9.653965792096905e-09, 0.0]
  arclength: 11.529368746178692
  newton_iterations: 4
- parameter: 10.041743870906037
  frequency_hz: 10.0417438709
  initial_state: [0.8064532767721663, -1.1281210083647106, 53.10729847032794, -8.071537252020498]
  metrics:
    stroke_amplitude_deg: 68.36718190482864
    mean_lift_N: 0.03293298212312097
    mean_lift_gf: 3.358229581265873
    mean_drag_N: 0.020267147497970105
    lift_to_drag: 1.6249441183777558
    lift_coefficient: 1.3256534075992383
    aero_power_W: 0.11284310261436659
    damping_power_W: 0.0019149975653958698
    input_power_W: 0.11473845307464281
    rotation_amplitude_deg: 68.09345808319263
    alpha_midstroke_deg: 24.746761033864896
    flip_phase_deg: -18.591254389167872
    flip_duration: 0.1545
    floquet_multipliers:
    - [0.11736181601873219, 0.11228151481249475]
    - [0.11736181601873219, -0.11228151481249475]
    - [0.03118922185335308, 0.0]
    - [2.2915841664996157e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00017123383306261321}
  stable: true
  collocation_multipliers:
  - [0.11736181601873219, 0.11228151481249475]
  - [0.11736181601873219, -0.11228151481249475]
  - [0.03118922185335308, 0.0]
  - [2.2915841664996157e-08, 0.0]
  arclength: 11.60868769211626
  newton_iterations: 4
- parameter: 10.059566571694667
  frequency_hz: 10.0595665717
  initial_state: [0.803449288702367, -1.128146874059615, 53.478554196595496, -8.159767084131381]
  metrics:
    stroke_amplitude_deg: 68.47964292257703
    mean_lift_N: 0.03313495516947961
    mean_lift_gf: 3.3788251002615177
    mean_drag_N: 0.020368763945614297
    lift_to_drag: 1.626753359111615
    lift_coefficient: 1.3246997251919568
    aero_power_W: 0.1138971680305878
    damping_power_W: 0.0019263445437766168
    input_power_W: 0.11580567943918943
    rotation_amplitude_deg: 68.10665119171499
    alpha_midstroke_deg: 24.79465470236132
    flip_phase_deg: -18.652450980565902
    flip_duration: 0.15425
    floquet_multipliers:
    - [0.15127205991119735, 0.08262020658891171]
    - [0.15127205991119735, -0.08262020658891171]
    - [0.04931913361573825, 0.0]
    - [1.3010350574121591e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001539918876289203}
  stable: true
  collocation_multipliers:
  - [0.15127205991119735, 0.08262020658891171]
  - [0.15127205991119735, -0.08262020658891171]
  - [0.04931913361573825, 0.0]
  - [1.3010350574121591e-08, 0.0]
  arclength: 11.711802321835098
  newton_iterations: 5
- parameter: 10.085568567417138
  frequency_hz: 10.0855685674
  initial_state: [0.7994761402773164, -1.1285097857985038, 54.014597966150866, -8.586038936755545]
  metrics:
    stroke_amplitude_deg: 68.65427775117409
    mean_lift_N: 0.033428831826333286
    mean_lift_gf: 3.408792179422462
    mean_drag_N: 0.020503697688646585
    lift_to_drag: 1.6303806432360575
    lift_coefficient: 1.3228109874069536
    aero_power_W: 0.11539145376171553
    damping_power_W: 0.0019424083864045148
    input_power_W: 0.11734568926981555
    rotation_amplitude_deg: 68.12708858360361
    alpha_midstroke_deg: 24.707358090094274
    flip_phase_deg: -18.758122990389303
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.39155248320973457, 0.0]
    - [0.12473694811855641, 0.0]
    - [0.0995135849181339, 0.0]
    - [3.620307091441334e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010078871894739866}
  stable: true
  collocation_multipliers:
  - [0.39155248320973457, 0.0]
  - [0.12473694811855641, 0.0]
  - [0.0995135849181339, 0.0]
  - [3.620307091441334e-09, 0.0]
  arclength: 11.845851340469586
  newton_iterations: 7
- parameter: 10.102578585639092
  frequency_hz: 10.1025785856
  initial_state: [0.7967296887056607, -1.1286913898447175, 54.3688060709007, -8.805222027986018]
  metrics:
    stroke_amplitude_deg: 68.7687252191188
    mean_lift_N: 0.033621782832240016
    mean_lift_gf: 3.428467706325811
    mean_drag_N: 0.020593310118431928
    lift_to_drag: 1.6326555876098339
    lift_coefficient: 1.3215600064839486
    aero_power_W: 0.11639115513546712
    damping_power_W: 0.001953480117062217
    input_power_W: 0.11837195041569731
    rotation_amplitude_deg: 68.1398307675039
    alpha_midstroke_deg: 24.727210820897422
    flip_phase_deg: -18.829293013076548
    flip_duration: 0.153
    floquet_multipliers:
    - [0.22350494665437623, 0.0]
    - [0.14829774110951613, 0.0]
    - [0.05399857961699149, 0.0]
    - [1.0390829979410842e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0002307570591854862}
  stable: true
  collocation_multipliers:
  - [0.22350494665437623, 0.0]
  - [0.14829774110951613, 0.0]
  - [0.05399857961699149, 0.0]
  - [1.0390829979410842e-08, 0.0]
  arclength: 11.92628075165028
  newton_iterations: 4
- parameter: 10.110778127508489
  frequency_hz: 10.1107781275
  initial_state: [0.795026572581295, -1.1284753306734527, 54.54313526605489, -8.637788434155212]
  metrics:
    stroke_amplitude_deg: 68.81590095302738
    mean_lift_N: 0.033715397035233075
    mean_lift_gf: 3.438013698381514
    mean_drag_N: 0.020645942412861735
    lift_to_drag: 1.6330277572715453
    lift_coefficient: 1.3212776497850836
    aero_power_W: 0.11691437732075034
    damping_power_W: 0.0019594024650910922
    input_power_W: 0.11888805609171198
    rotation_amplitude_deg: 68.14675142862009
    alpha_midstroke_deg: 24.77522725071991
    flip_phase_deg: -18.852617378214557
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.046871841193744344, 0.12424920883012193]
    - [0.046871841193744344, -0.12424920883012193]
    - [0.012960002611886444, 0.0]
    - [7.235045038303054e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012008191856992922}
  stable: true
  collocation_multipliers:
  - [0.046871841193744344, 0.12424920883012193]
  - [0.046871841193744344, -0.12424920883012193]
  - [0.012960002611886444, 0.0]
  - [7.235045038303054e-08, 0.0]
  arclength: 11.978559868917731
  newton_iterations: 6
- parameter: 10.11996354724582
  frequency_hz: 10.1199635472
  initial_state: [0.7936462731546673, -1.128565439028362, 54.727729562735114, -8.756450783397307]
  metrics:
    stroke_amplitude_deg: 68.87779688294478
    mean_lift_N: 0.0338189009697403
    mean_lift_gf: 3.4485681623939164
    mean_drag_N: 0.020690890954407924
    lift_to_drag: 1.634482586770176
    lift_coefficient: 1.320552495057928
    aero_power_W: 0.11743357415519079
    damping_power_W: 0.001964930635854405
    input_power_W: 0.11942951111975927
    rotation_amplitude_deg: 68.15177170157881
    alpha_midstroke_deg: 24.775531811205102
    flip_phase_deg: -18.891173802824788
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.09278324778944991, 0.12381177994059739]
    - [0.09278324778944991, -0.12381177994059739]
    - [0.012944666517911011, 0.0]
    - [5.834291424777386e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00025962032686366386}
  stable: true
  collocation_multipliers:
  - [0.09278324778944991, 0.12381177994059739]
  - [0.09278324778944991, -0.12381177994059739]
  - [0.012944666517911011, 0.0]
  - [5.834291424777386e-08, 0.0]
  arclength: 12.030838986185183
  newton_iterations: 3
- parameter: 10.12937972577439
  frequency_hz: 10.1293797258
  initial_state: [0.79148234130392, -1.1282828478232365, 54.934407304539214, -8.492802101167943]
  metrics:
    stroke_amplitude_deg: 68.93067823799811
    mean_lift_N: 0.03392664279974301
    mean_lift_gf: 3.4595547714808834
    mean_drag_N: 0.020756568096137684
    lift_to_drag: 1.6345015535615433
    lift_coefficient: 1.320269680082475
    aero_power_W: 0.1180666917602721
    damping_power_W: 0.0019724603453099296
    input_power_W: 0.12004320659995169
    rotation_amplitude_deg: 68.16379991532571
    alpha_midstroke_deg: 24.781922938176702
    flip_phase_deg: -18.918159128604103
    flip_duration: 0.15225
    floquet_multipliers:
    - [0.2356712644841691, 0.0]
    - [0.19301618560217018, 0.0]
    - [0.1261685048161818, 0.0]
    - [3.1526747575762964e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.3775292117700066e-05}
  stable: true
  collocation_multipliers:
  - [0.2356712644841691, 0.0]
  - [0.19301618560217018, 0.0]
  - [0.1261685048161818, 0.0]
  - [3.1526747575762964e-09, 0.0]
  arclength: 12.098801838632868
  newton_iterations: 4
- parameter: 10.1316463079378
  frequency_hz: 10.1316463079
  initial_state: [0.7905959087651949, -1.1278629283070685, 54.980632846486195, -8.070349115370785]
  metrics:
    stroke_amplitude_deg: 68.93124116710507
    mean_lift_N: 0.033951897237743514
    mean_lift_gf: 3.46213000746876
    mean_drag_N: 0.020781498497765494
    lift_to_drag: 1.6337559700708855
    lift_coefficient: 1.3206398000122939
    aero_power_W: 0.1182426767848348
    damping_power_W: 0.001974308961978939
    input_power_W: 0.12019596701588323
    rotation_amplitude_deg: 68.16649807584942
    alpha_midstroke_deg: 24.779974918505374
    flip_phase_deg: -18.908655206935812
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.11981959886171009, 0.10910026621019514]
    - [0.11981959886171009, -0.10910026621019514]
    - [0.02493595668635552, 0.0]
    - [2.7003840492230268e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00017487051730890942}
  stable: true
  collocation_multipliers:
  - [0.11981959886171009, 0.10910026621019514]
  - [0.11981959886171009, -0.10910026621019514]
  - [0.02493595668635552, 0.0]
  - [2.7003840492230268e-08, 0.0]
  arclength: 12.120889765678365
  newton_iterations: 3
- parameter: 10.138372410002413
  frequency_hz: 10.13837241
  initial_state: [0.7901425320571679, -1.1283739701562194, 55.11442882820742, -8.613177837963153]
  metrics:
    stroke_amplitude_deg: 68.99191482088195
    mean_lift_N: 0.03402797352997757
    mean_lift_gf: 3.4698876303301915
    mean_drag_N: 0.020799373420628285
    lift_to_drag: 1.6360095490294675
    lift_coefficient: 1.3195194013153206
    aero_power_W: 0.11857360359170353
    damping_power_W: 0.0019778622627124845
    input_power_W: 0.120574120718325
    rotation_amplitude_deg: 68.16862662727924
    alpha_midstroke_deg: 24.775840308376658
    flip_phase_deg: -18.95696971470046
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.30159224159250253, 0.0]
    - [0.11533446072959738, 0.0]
    - [0.07676584296079231, 0.0]
    - [6.704622441089085e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001878915954271014}
  stable: true
  collocation_multipliers:
  - [0.30159224159250253, 0.0]
  - [0.11533446072959738, 0.0]
  - [0.07676584296079231, 0.0]
  - [6.704622441089085e-09, 0.0]
  arclength: 12.149604070837512
  newton_iterations: 5
- parameter: 10.142227109550912
  frequency_hz: 10.1422271096
  initial_state: [0.7887535806565877, -1.1279199590339666, 55.20309046530032, -8.142678834717934]
  metrics:
    stroke_amplitude_deg: 69.0019193835375
    mean_lift_N: 0.034072435507072146
    mean_lift_gf: 3.4744214902206303
    mean_drag_N: 0.020839183821895146
    lift_to_drag: 1.6350177530116698
    lift_coefficient: 1.3198565864593044
    aero_power_W: 0.11888484198921906
    damping_power_W: 0.001981728615138886
    input_power_W: 0.1208490896374223
    rotation_amplitude_deg: 68.17778574945521
    alpha_midstroke_deg: 24.731218199991822
    flip_phase_deg: -18.95364936447814
    flip_duration: 0.15225
    floquet_multipliers:
    - [-0.06632104185193742, 0.13735594511071814]
    - [-0.06632104185193742, -0.13735594511071814]
    - [0.00949292159052782, 0.0]
    - [7.168451143084222e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014465120910790315}
  stable: true
  collocation_multipliers:
  - [-0.06632104185193742, 0.13735594511071814]
  - [-0.06632104185193742, -0.13735594511071814]
  - [0.00949292159052782, 0.0]
  - [7.168451143084222e-08, 0.0]
  arclength: 12.186932667544404
  newton_iterations: 4
- parameter: 10.152715953194072
  frequency_hz: 10.1527159532
  initial_state: [0.7872464567811016, -1.1281062792877081, 55.4145279269848, -8.362585780946315]
  metrics:
    stroke_amplitude_deg: 69.07636518743828
    mean_lift_N: 0.03419099170527219
    mean_lift_gf: 3.4865108579659916
    mean_drag_N: 0.020886128466462206
    lift_to_drag: 1.6370191230114381
    lift_coefficient: 1.3188665189595712
    aero_power_W: 0.11947243119132334
    damping_power_W: 0.00198805270912872
    input_power_W: 0.1214713000275949
    rotation_amplitude_deg: 68.1829525617227
    alpha_midstroke_deg: 24.733817054326565
    flip_phase_deg: -19.0036393465759
    flip_duration: 0.15175000000000002
    floquet_multipliers:
    - [-0.13987601487845633, 0.18115442703056953]
    - [-0.13987601487845633, -0.18115442703056953]
    - [0.0212246303464454, 0.0]
    - [1.584676926451721e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.904265567578327e-05}
  stable: true
  collocation_multipliers:
  - [-0.13987601487845633, 0.18115442703056953]
  - [-0.13987601487845633, -0.18115442703056953]
  - [0.0212246303464454, 0.0]
  - [1.584676926451721e-08, 0.0]
  arclength: 12.235459843263364
  newton_iterations: 5
- parameter: 10.159537774281906
  frequency_hz: 10.1595377743
  initial_state: [0.7854859137204383, -1.1277963711153431, 55.5645719236042, -8.02252385151372]
  metrics:
    stroke_amplitude_deg: 69.11013032020948
    mean_lift_N: 0.03426876837201673
    mean_lift_gf: 3.4944418707730702
    mean_drag_N: 0.020938086271493864
    lift_to_drag: 1.6366714668986682
    lift_coefficient: 1.318802447778504
    aero_power_W: 0.11995072015570062
    damping_power_W: 0.0019938605106726627
    input_power_W: 0.12192418665158936
    rotation_amplitude_deg: 68.19203442809929
    alpha_midstroke_deg: 24.70733278698533
    flip_phase_deg: -19.018413100391495
    flip_duration: 0.15175000000000002
    floquet_multipliers:
    - [-0.03334018711560498, 0.15902520833129513]
    - [-0.03334018711560498, -0.15902520833129513]
    - [0.004365026949754682, 0.0]
    - [1.394556815823015e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00016726799943476926}
  stable: true
  collocation_multipliers:
  - [-0.03334018711560498, 0.15902520833129513]
  - [-0.03334018711560498, -0.15902520833129513]
  - [0.004365026949754682, 0.0]
  - [1.394556815823015e-07, 0.0]
  arclength: 12.251231175372025
  newton_iterations: 9
- parameter: 10.161319030838696
  frequency_hz: 10.1613190308
  initial_state: [0.7855001836636586, -1.128019785385304, 55.59935010665185, -8.274723637595958]
  metrics:
    stroke_amplitude_deg: 69.12993013139409
    mean_lift_N: 0.034289188586714786
    mean_lift_gf: 3.49652415317308
    mean_drag_N: 0.020938711542770456
    lift_to_drag: 1.637597830061032
    lift_coefficient: 1.3183701748798446
    aero_power_W: 0.12002439422295372
    damping_power_W: 0.001994606316413819
    input_power_W: 0.12202017541837007
    rotation_amplitude_deg: 68.19302696942252
    alpha_midstroke_deg: 24.78261646967308
    flip_phase_deg: -19.035886818678417
    flip_duration: 0.15150000000000002
    floquet_multipliers:
    - [-0.10117315079923792, 0.15188635612511234]
    - [-0.10117315079923792, -0.15188635612511234]
    - [0.014912696453138446, 0.0]
    - [3.3473175199005055e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.628563460955569e-06}
  stable: true
  collocation_multipliers:
  - [-0.10117315079923792, 0.15188635612511234]
  - [-0.10117315079923792, -0.15188635612511234]
  - [0.014912696453138446, 0.0]
  - [3.3473175199005055e-08, 0.0]
  arclength: 12.260693974637222
  newton_iterations: 3
- parameter: 10.16499502892072
  frequency_hz: 10.1649950289
  initial_state: [0.7847163463428567, -1.1278555173500742, 55.671209303382916, -8.101828073886564]
  metrics:
    stroke_amplitude_deg: 69.14765144808261
    mean_lift_N: 0.03432954123268716
    mean_lift_gf: 3.5006389779065388
    mean_drag_N: 0.02096149043257991
    lift_to_drag: 1.6377433342874146
    lift_coefficient: 1.3182912251648655
    aero_power_W: 0.12024799191385813
    damping_power_W: 0.001996836049987069
    input_power_W: 0.12224218632270738
    rotation_amplitude_deg: 68.19179782797424
    alpha_midstroke_deg: 24.750984946698523
    flip_phase_deg: -19.04266001021698
    flip_duration: 0.15150000000000002
    floquet_multipliers:
    - [0.227946372815977, 0.0]
    - [0.22730545730319063, 0.0]
    - [0.12744917065034123, 0.0]
    - [2.614769012421192e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.1609897673495066e-05}
  stable: true
  collocation_multipliers:
  - [0.227946372815977, 0.0]
  - [0.22730545730319063, 0.0]
  - [0.12744917065034123, 0.0]
  - [2.614769012421192e-09, 0.0]
  arclength: 12.272995613681978
  newton_iterations: 7
- parameter: 10.165667320215904
  frequency_hz: 10.1656673202
  initial_state: [0.7844226767705209, -1.1277351845644379, 55.68516661052473, -7.960416152298465]
  metrics:
    stroke_amplitude_deg: 69.147174374065
    mean_lift_N: 0.034336858993959746
    mean_lift_gf: 3.5013851818877746
    mean_drag_N: 0.020969361229932044
    lift_to_drag: 1.6374775853899972
    lift_coefficient: 1.3184160295587146
    aero_power_W: 0.12030263407730826
    damping_power_W: 0.0019974370278014733
    input_power_W: 0.12228868440811572
    rotation_amplitude_deg: 68.19409635710502
    alpha_midstroke_deg: 24.78351408682633
    flip_phase_deg: -19.03973609018386
    flip_duration: 0.15150000000000002
    floquet_multipliers:
    - [0.1620688574949336, 0.055699104497554115]
    - [0.1620688574949336, -0.055699104497554115]
    - [0.08216332455359364, 0.0]
    - [7.307617101849014e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.311325123114682e-05}
  stable: true
  collocation_multipliers:
  - [0.1620688574949336, 0.055699104497554115]
  - [0.1620688574949336, -0.055699104497554115]
  - [0.08216332455359364, 0.0]
  - [7.307617101849014e-09, 0.0]
  arclength: 12.280376597108832
  newton_iterations: 3
- parameter: 10.166826592245991
  frequency_hz: 10.1668265922
  initial_state: [0.7840932576813128, -1.1276808276322667, 55.711575806458775, -7.893083978502336]
  metrics:
    stroke_amplitude_deg: 69.15268125114329
    mean_lift_N: 0.03435020207082409
    mean_lift_gf: 3.5027457970687332
    mean_drag_N: 0.020978911914374503
    lift_to_drag: 1.637368144307224
    lift_coefficient: 1.3184175872031
    aero_power_W: 0.12038803878349383
    damping_power_W: 0.0019985216789129637
    input_power_W: 0.12236837975383477
    rotation_amplitude_deg: 68.19695202426396
    alpha_midstroke_deg: 24.722936323747906
    flip_phase_deg: -19.04224243995208
    flip_duration: 0.15150000000000002
    floquet_multipliers:
    - [0.10149498386242296, 0.11868161955330014]
    - [0.10149498386242296, -0.11868161955330014]
    - [0.020548494710861325, 0.0]
    - [3.48366526816053e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001485735825594303}
  stable: true
  collocation_multipliers:
  - [0.10149498386242296, 0.11868161955330014]
  - [0.10149498386242296, -0.11868161955330014]
  - [0.020548494710861325, 0.0]
  - [3.48366526816053e-08, 0.0]
  arclength: 12.289971875563742
  newton_iterations: 3
- parameter: 10.169694761488385
  frequency_hz: 10.1696947615
  initial_state: [0.7839330510813451, -1.1279040229514334, 55.768816931586, -8.15660023702264]
  metrics:
    stroke_amplitude_deg: 69.18010737847251
    mean_lift_N: 0.03438344354246581
    mean_lift_gf: 3.5061354838263634
    mean_drag_N: 0.02098514019867692
    lift_to_drag: 1.6384662297673678
    lift_coefficient: 1.3179035908393846
    aero_power_W: 0.12052776527122344
    damping_power_W: 0.0020000935804462866
    input_power_W: 0.12253126366796888
    rotation_amplitude_deg: 68.1974660459397
    alpha_midstroke_deg: 24.715561705673963
    flip_phase_deg: -19.064471519663673
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [-0.15506847210080077, 0.12604248303479432]
    - [-0.15506847210080077, -0.12604248303479432]
    - [0.023263054656836264, 0.0]
    - [1.8999144793024882e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7787327064333116e-05}
  stable: true
  collocation_multipliers:
  - [-0.15506847210080077, 0.12604248303479432]
  - [-0.15506847210080077, -0.12604248303479432]
  - [0.023263054656836264, 0.0]
  - [1.8999144793024882e-08, 0.0]
  arclength: 12.302445737555125
  newton_iterations: 3
- parameter: 10.171315121790933
  frequency_hz: 10.1713151218
  initial_state: [0.783997918206226, -1.1280875887028685, 55.79679590459406, -8.372886604809514]
  metrics:
    stroke_amplitude_deg: 69.197498811372
    mean_lift_N: 0.03440149245658487
    mean_lift_gf: 3.5079759608617493
    mean_drag_N: 0.020984814451354403
    lift_to_drag: 1.6393517577356769
    lift_coefficient: 1.3175127976375844
    aero_power_W: 0.12058539492142499
    damping_power_W: 0.0020005426792200076
    input_power_W: 0.12261039903080347
    rotation_amplitude_deg: 68.19814579272763
    alpha_midstroke_deg: 24.6918619451507
    flip_phase_deg: -19.078948944098013
    flip_duration: 0.151
    floquet_multipliers:
    - [-0.08356232037300809, 0.12845365297423986]
    - [-0.08356232037300809, -0.12845365297423986]
    - [0.012213031653533525, 0.0]
    - [6.180293239369037e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.000199505346624982}
  stable: true
  collocation_multipliers:
  - [-0.08356232037300809, 0.12845365297423986]
  - [-0.08356232037300809, -0.12845365297423986]
  - [0.012213031653533525, 0.0]
  - [6.180293239369037e-08, 0.0]
  arclength: 12.310553747849523
  newton_iterations: 3
- parameter: 10.173534981144707
  frequency_hz: 10.1735349811
  initial_state: [0.7834799126284199, -1.1280580354054721, 55.84716663367056, -8.335248646025823]
  metrics:
    stroke_amplitude_deg: 69.21119607190298
    mean_lift_N: 0.03442669379264996
    mean_lift_gf: 3.5105457819591765
    mean_drag_N: 0.02099991156396084
    lift_to_drag: 1.639373274872814
    lift_coefficient: 1.3173810540716204
    aero_power_W: 0.12073807554317886
    damping_power_W: 0.002002415140283915
    input_power_W: 0.12275966841527472
    rotation_amplitude_deg: 68.19679929097876
    alpha_midstroke_deg: 24.737037100457478
    flip_phase_deg: -19.087533631765776
    flip_duration: 0.151
    floquet_multipliers:
    - [0.24134398400197515, 0.0]
    - [0.14178367107164605, 0.0]
    - [0.12514568077077037, 0.0]
    - [4.060914440429799e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00015622176289256816}
  stable: true
  collocation_multipliers:
  - [0.24134398400197515, 0.0]
  - [0.14178367107164605, 0.0]
  - [0.12514568077077037, 0.0]
  - [4.060914440429799e-09, 0.0]
  arclength: 12.321094161232242
  newton_iterations: 4
- parameter: 10.174756533938984
  frequency_hz: 10.1747565339
  initial_state: [0.7829033673512004, -1.1277722618085377, 55.87086859610494, -8.011268803030493]
  metrics:
    stroke_amplitude_deg: 69.20793859408748
    mean_lift_N: 0.03443965825681354
    mean_lift_gf: 3.511867789389194
    mean_drag_N: 0.02101564520838646
    lift_to_drag: 1.638762831943419
    lift_coefficient: 1.317684766187086
    aero_power_W: 0.12083815870474941
    damping_power_W: 0.0020034048126732996
    input_power_W: 0.12284196555276251
    rotation_amplitude_deg: 68.20093631101786
    alpha_midstroke_deg: 24.70378600638878
    flip_phase_deg: -19.078736801097705
    flip_duration: 0.151
    floquet_multipliers:
    - [0.2552889373395519, 0.0]
    - [0.20092459658812406, 0.0]
    - [0.11614101768594068, 0.0]
    - [2.867098491008391e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.2727849802171928e-06}
  stable: true
  collocation_multipliers:
  - [0.2552889373395519, 0.0]
  - [0.20092459658812406, 0.0]
  - [0.11614101768594068, 0.0]
  - [2.867098491008391e-09, 0.0]
  arclength: 12.334796698629777
  newton_iterations: 3
- parameter: 10.176402670606763
  frequency_hz: 10.1764026706
  initial_state: [0.7822651043923291, -1.127665175770177, 55.915518918767006, -7.874356320350021]
  metrics:
    stroke_amplitude_deg: 69.21506905640427
    mean_lift_N: 0.034459705520583875
    mean_lift_gf: 3.5139120413784397
    mean_drag_N: 0.021033738432191845
    lift_to_drag: 1.638306268363772
    lift_coefficient: 1.3177537275352538
    aero_power_W: 0.12099031719843986
    damping_power_W: 0.002005706471904057
    input_power_W: 0.12297399875775814
    rotation_amplitude_deg: 68.20889780299738
    alpha_midstroke_deg: 24.770164568402446
    flip_phase_deg: -19.081949948484667
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.08662036413096655, 0.12909585457994086]
    - [0.08662036413096655, -0.12909585457994086]
    - [0.006429124104485337, 0.0]
    - [1.1175273527050757e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001791021907742443}
  stable: true
  collocation_multipliers:
  - [0.08662036413096655, 0.12909585457994086]
  - [0.08662036413096655, -0.12909585457994086]
  - [0.006429124104485337, 0.0]
  - [1.1175273527050757e-07, 0.0]
  arclength: 12.35260999724657
  newton_iterations: 4
- parameter: 10.181056327217856
  frequency_hz: 10.1810563272
  initial_state: [0.7819007065125987, -1.12796178197847, 56.00905370161102, -8.226415360755968]
  metrics:
    stroke_amplitude_deg: 69.25738007594035
    mean_lift_N: 0.034512718587511634
    mean_lift_gf: 3.5193178697630314
    mean_drag_N: 0.021045852588761294
    lift_to_drag: 1.639882178303472
    lift_coefficient: 1.3169641219913548
    aero_power_W: 0.12122536941924797
    damping_power_W: 0.002008239929646479
    input_power_W: 0.12324369493246916
    rotation_amplitude_deg: 68.20731230145714
    alpha_midstroke_deg: 24.772717817239013
    flip_phase_deg: -19.115442240956227
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.14995296096569938, 0.06800773300948003]
    - [0.14995296096569938, -0.06800773300948003]
    - [0.10345632602485151, 0.0]
    - [6.117776105493489e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.183447908013926e-05}
  stable: true
  collocation_multipliers:
  - [0.14995296096569938, 0.06800773300948003]
  - [0.14995296096569938, -0.06800773300948003]
  - [0.10345632602485151, 0.0]
  - [6.117776105493489e-09, 0.0]
  arclength: 12.375767285448402
  newton_iterations: 4
- parameter: 10.184695142991545
  frequency_hz: 10.184695143
  initial_state: [0.7807065695411707, -1.1275144657511074, 56.079672804186636, -7.701472503400545]
  metrics:
    stroke_amplitude_deg: 69.26273392278726
    mean_lift_N: 0.03455221556167124
    mean_lift_gf: 3.523345440254444
    mean_drag_N: 0.02107895357668118
    lift_to_drag: 1.6391807798227234
    lift_coefficient: 1.3173256376131803
    aero_power_W: 0.12148011824305069
    damping_power_W: 0.002010799971019703
    input_power_W: 0.12347420204206894
    rotation_amplitude_deg: 68.21204111195809
    alpha_midstroke_deg: 24.69859096647944
    flip_phase_deg: -19.10785177736622
    flip_duration: 0.151
    floquet_multipliers:
    - [0.07523929503540501, 0.13188847940520249]
    - [0.07523929503540501, -0.13188847940520249]
    - [0.005440964627607278, 0.0]
    - [1.3655613415694417e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001353818994170115}
  stable: true
  collocation_multipliers:
  - [0.07523929503540501, 0.13188847940520249]
  - [0.07523929503540501, -0.13188847940520249]
  - [0.005440964627607278, 0.0]
  - [1.3655613415694417e-07, 0.0]
  arclength: 12.405871760110784
  newton_iterations: 3
- parameter: 10.191629929395146
  frequency_hz: 10.1916299294
  initial_state: [0.779825780618984, -1.1277366023680202, 56.22066528552267, -7.97411931480649]
  metrics:
    stroke_amplitude_deg: 69.31732554294925
    mean_lift_N: 0.03463085544992458
    mean_lift_gf: 3.5313644771583137
    mean_drag_N: 0.02110632697947772
    lift_to_drag: 1.6407807707895903
    lift_coefficient: 1.3164516210070676
    aero_power_W: 0.12186425967542408
    damping_power_W: 0.002015093903686784
    input_power_W: 0.12388931349721269
    rotation_amplitude_deg: 68.21190160627806
    alpha_midstroke_deg: 24.74499972808307
    flip_phase_deg: -19.14787125569088
    flip_duration: 0.1505
    floquet_multipliers:
    - [0.210188070274339, 0.0]
    - [0.18174452409733738, 0.0]
    - [0.13536244000655165, 0.0]
    - [3.1828610964387085e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.039368223675056e-05}
  stable: true
  collocation_multipliers:
  - [0.210188070274339, 0.0]
  - [0.18174452409733738, 0.0]
  - [0.13536244000655165, 0.0]
  - [3.1828610964387085e-09, 0.0]
  arclength: 12.44500757717188
  newton_iterations: 3
- parameter: 10.194262102828873
  frequency_hz: 10.1942621028
  initial_state: [0.7788776737378577, -1.1275173655765172, 56.28350794111621, -7.691057833359452]
  metrics:
    stroke_amplitude_deg: 69.32590272883583
    mean_lift_N: 0.034661539882727146
    mean_lift_gf: 3.5344934185197947
    mean_drag_N: 0.021133046769056626
    lift_to_drag: 1.6401581968521062
    lift_coefficient: 1.3166118700439484
    aero_power_W: 0.12208372219660538
    damping_power_W: 0.002018081218991312
    input_power_W: 0.12408201203682905
    rotation_amplitude_deg: 68.22438887811815
    alpha_midstroke_deg: 24.74402444826306
    flip_phase_deg: -19.149162419886842
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.08946491143468373, 0.12947671559421997]
    - [0.08946491143468373, -0.12947671559421997]
    - [0.005296622739727546, 0.0]
    - [1.2776444169184022e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00015950240041053763}
  stable: true
  collocation_multipliers:
  - [0.08946491143468373, 0.12947671559421997]
  - [0.08946491143468373, -0.12947671559421997]
  - [0.005296622739727546, 0.0]
  - [1.2776444169184022e-07, 0.0]
  arclength: 12.470445858261593
  newton_iterations: 4
- parameter: 10.199964367610159
  frequency_hz: 10.1999643676
  initial_state: [0.7779349666068124, -1.1275085494156125, 56.39549559259327, -7.678414516624176]
  metrics:
    stroke_amplitude_deg: 69.36237412052154
    mean_lift_N: 0.034724848902227275
    mean_lift_gf: 3.5409491418809966
    mean_drag_N: 0.02115960318356787
    lift_to_drag: 1.6410916878249358
    lift_coefficient: 1.3161570890416954
    aero_power_W: 0.1224063202596687
    damping_power_W: 0.0020213591063465612
    input_power_W: 0.12442198327554421
    rotation_amplitude_deg: 68.22115490731919
    alpha_midstroke_deg: 24.71745156516042
    flip_phase_deg: -19.172000277776224
    flip_duration: 0.15025
    floquet_multipliers:
    - [0.19772519946893924, 0.0]
    - [0.14562715631942091, 0.06492543621646671]
    - [0.14562715631942091, -0.06492543621646671]
    - [3.355311525771163e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.5780418549000355e-05}
  stable: true
  collocation_multipliers:
  - [0.19772519946893924, 0.0]
  - [0.14562715631942091, 0.06492543621646671]
  - [0.14562715631942091, -0.06492543621646671]
  - [3.355311525771163e-09, 0.0]
  arclength: 12.50351562367822
  newton_iterations: 3
- parameter: 10.203911347786363
  frequency_hz: 10.2039113478
  initial_state: [0.7772186186504421, -1.1274882250877991, 56.476154783820775, -7.652300378649386]
  metrics:
    stroke_amplitude_deg: 69.38763195844065
    mean_lift_N: 0.034770049711323456
    mean_lift_gf: 3.545558341668506
    mean_drag_N: 0.02118106296226922
    lift_to_drag: 1.6415630213299923
    lift_coefficient: 1.315892454651055
    aero_power_W: 0.12264698519351774
    damping_power_W: 0.0020241880358853083
    input_power_W: 0.12466570566971066
    rotation_amplitude_deg: 68.22931182618396
    alpha_midstroke_deg: 24.764491390256055
    flip_phase_deg: -19.18755195347322
    flip_duration: 0.15025
    floquet_multipliers:
    - [-0.057622872314364845, 0.1605088597193892]
    - [-0.057622872314364845, -0.1605088597193892]
    - [0.00835743660248716, 0.0]
    - [6.896461970362899e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.385776876660847e-05}
  stable: true
  collocation_multipliers:
  - [-0.057622872314364845, 0.1605088597193892]
  - [-0.057622872314364845, -0.1605088597193892]
  - [0.00835743660248716, 0.0]
  - [6.896461970362899e-08, 0.0]
  arclength: 12.525010971199027
  newton_iterations: 5
- parameter: 10.210234912860487
  frequency_hz: 10.2102349129
  initial_state: [0.775991057822551, -1.1274134012864532, 56.60465823472477, -7.5484722792698395]
  metrics:
    stroke_amplitude_deg: 69.42555889493683
    mean_lift_N: 0.03484079335358903
    mean_lift_gf: 3.5527721855668375
    mean_drag_N: 0.02121588619026787
    lift_to_drag: 1.6422030661896725
    lift_coefficient: 1.3154985358552458
    aero_power_W: 0.12302991818270717
    damping_power_W: 0.0020283485893007602
    input_power_W: 0.12505675066577687
    rotation_amplitude_deg: 68.23044849034135
    alpha_midstroke_deg: 24.7654868202592
    flip_phase_deg: -19.210272316936862
    flip_duration: 0.15000000000000002
    floquet_multipliers:
    - [0.1454704246869345, 0.07849423139941336]
    - [0.1454704246869345, -0.07849423139941336]
    - [0.05962883389929274, 0.0]
    - [1.0466548527470467e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2123345784911618e-05}
  stable: true
  collocation_multipliers:
  - [0.1454704246869345, 0.07849423139941336]
  - [0.1454704246869345, -0.07849423139941336]
  - [0.05962883389929274, 0.0]
  - [1.0466548527470467e-08, 0.0]
  arclength: 12.552954922976076
  newton_iterations: 4
- parameter: 10.215910500406983
  frequency_hz: 10.2159105004
  initial_state: [0.7749139986909144, -1.1274371368481282, 56.72636048433666, -7.567286369852262]
  metrics:
    stroke_amplitude_deg: 69.4643346659014
    mean_lift_N: 0.03490572907157907
    mean_lift_gf: 3.5593937860104186
    mean_drag_N: 0.021246398523740665
    lift_to_drag: 1.6429009854340966
    lift_coefficient: 1.3150169929352404
    aero_power_W: 0.1233880229188189
    damping_power_W: 0.0020326842027837367
    input_power_W: 0.12542062287484151
    rotation_amplitude_deg: 68.23710938016808
    alpha_midstroke_deg: 24.7522614115947
    flip_phase_deg: -19.236548640612796
    flip_duration: 0.15000000000000002
    floquet_multipliers:
    - [0.13053089090658115, 0.09260613301666684]
    - [0.13053089090658115, -0.09260613301666684]
    - [0.08516137700708365, 0.0]
    - [7.696854453493607e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.717137834865909e-07}
  stable: true
  collocation_multipliers:
  - [0.13053089090658115, 0.09260613301666684]
  - [0.13053089090658115, -0.09260613301666684]
  - [0.08516137700708365, 0.0]
  - [7.696854453493607e-09, 0.0]
  arclength: 12.58928206028624
  newton_iterations: 4
- parameter: 10.224474765117922
  frequency_hz: 10.2244747651
  initial_state: [0.7735247738443088, -1.1274864064816457, 56.899053009311515, -7.634267789306255]
  metrics:
    stroke_amplitude_deg: 69.52315443898141
    mean_lift_N: 0.03500263346945906
    mean_lift_gf: 3.5692752845731275
    mean_drag_N: 0.021287019462414736
    lift_to_drag: 1.6443181973531427
    lift_coefficient: 1.3142329118086316
    aero_power_W: 0.12388660094734992
    damping_power_W: 0.002038242496287008
    input_power_W: 0.12594230825136268
    rotation_amplitude_deg: 68.24233123400761
    alpha_midstroke_deg: 24.748400212077705
    flip_phase_deg: -19.275418340259858
    flip_duration: 0.14925000000000002
    floquet_multipliers:
    - [0.12238140043515933, 0.0928165025003641]
    - [0.12238140043515933, -0.0928165025003641]
    - [0.12749156821573535, 0.0]
    - [5.63066325510909e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013867307950953217}
  stable: true
  collocation_multipliers:
  - [0.12238140043515933, 0.0928165025003641]
  - [0.12238140043515933, -0.0928165025003641]
  - [0.12749156821573535, 0.0]
  - [5.63066325510909e-09, 0.0]
  arclength: 12.636507338789455
  newton_iterations: 5
- parameter: 10.232994215183226
  frequency_hz: 10.2329942152
  initial_state: [0.771405839527528, -1.1271600824691768, 57.07532486560768, -7.150306764199709]
  metrics:
    stroke_amplitude_deg: 69.56333315329475
    mean_lift_N: 0.03509767396687885
    mean_lift_gf: 3.578966718183972
    mean_drag_N: 0.021344769222443837
    lift_to_drag: 1.6443220163736394
    lift_coefficient: 1.3140887063394495
    aero_power_W: 0.12445087005270258
    damping_power_W: 0.0020446805156325402
    input_power_W: 0.12648926594336135
    rotation_amplitude_deg: 68.2511653403261
    alpha_midstroke_deg: 24.739477250146905
    flip_phase_deg: -19.294305389275106
    flip_duration: 0.14925000000000002
    floquet_multipliers:
    - [0.10595952790177614, 0.11320514767902111]
    - [0.10595952790177614, -0.11320514767902111]
    - [0.05220139193348171, 0.0]
    - [1.3196635384899297e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.96850458171445e-05}
  stable: true
  collocation_multipliers:
  - [0.10595952790177614, 0.11320514767902111]
  - [0.10595952790177614, -0.11320514767902111]
  - [0.05220139193348171, 0.0]
  - [1.3196635384899297e-08, 0.0]
  arclength: 12.697900200843632
  newton_iterations: 4
- parameter: 10.245831038845383
  frequency_hz: 10.2458310388
  initial_state: [0.7689987545268264, -1.127092332879707, 57.33660251265879, -7.023588683819609]
  metrics:
    stroke_amplitude_deg: 69.64450832997701
    mean_lift_N: 0.03524267627386708
    mean_lift_gf: 3.5937528385194826
    mean_drag_N: 0.021412551612743563
    lift_to_drag: 1.6458886783438083
    lift_coefficient: 1.313146918225682
    aero_power_W: 0.12523040324352291
    damping_power_W: 0.0020535329859733813
    input_power_W: 0.12728701192924252
    rotation_amplitude_deg: 68.2608100085702
    alpha_midstroke_deg: 24.72286095352317
    flip_phase_deg: -19.34545198514355
    flip_duration: 0.14875
    floquet_multipliers:
    - [0.13322326436343673, 0.1041019195319034]
    - [0.13322326436343673, -0.1041019195319034]
    - [0.01386203685316577, 0.0]
    - [4.177247740142498e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.4163500262980023e-05}
  stable: true
  collocation_multipliers:
  - [0.13322326436343673, 0.1041019195319034]
  - [0.13322326436343673, -0.1041019195319034]
  - [0.01386203685316577, 0.0]
  - [4.177247740142498e-08, 0.0]
  arclength: 12.777710921514064
  newton_iterations: 4
- parameter: 10.262229699876682
  frequency_hz: 10.2622296999
  initial_state: [0.7658007281872251, -1.127005148492079, 57.673093352971996, -6.822061417835574]
  metrics:
    stroke_amplitude_deg: 69.74744659907164
    mean_lift_N: 0.03542757526332082
    mean_lift_gf: 3.6126072882504037
    mean_drag_N: 0.021499840467747208
    lift_to_drag: 1.6478064251903253
    lift_coefficient: 1.3119398136942957
    aero_power_W: 0.1262397707931605
    damping_power_W: 0.002065113158029216
    input_power_W: 0.12831779284952843
    rotation_amplitude_deg: 68.2742695074521
    alpha_midstroke_deg: 24.771648595470765
    flip_phase_deg: -19.41135914556609
    flip_duration: 0.14825
    floquet_multipliers:
    - [0.10886707713973318, 0.11132761734881796]
    - [0.10886707713973318, -0.11132761734881796]
    - [0.03431576714275884, 0.0]
    - [1.9555517756468894e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010060100046955043}
  stable: true
  collocation_multipliers:
  - [0.10886707713973318, 0.11132761734881796]
  - [0.10886707713973318, -0.11132761734881796]
  - [0.03431576714275884, 0.0]
  - [1.9555517756468894e-08, 0.0]
  arclength: 12.881464858385625
  newton_iterations: 4
- parameter: 10.281841091488841
  frequency_hz: 10.2818410915
  initial_state: [0.761234807739781, -1.1265640848391718, 58.075759121003045, -5.952682196948868]
  metrics:
    stroke_amplitude_deg: 69.849827075193
    mean_lift_N: 0.03564676750383437
    mean_lift_gf: 3.634958676391466
    mean_drag_N: 0.02162162176834192
    lift_to_drag: 1.6486629858648199
    lift_coefficient: 1.3111738505093278
    aero_power_W: 0.12750953793376796
    damping_power_W: 0.00207976888451306
    input_power_W: 0.12957042813657293
    rotation_amplitude_deg: 68.29592720739626
    alpha_midstroke_deg: 24.75444961479848
    flip_phase_deg: -19.468192807025737
    flip_duration: 0.14775000000000002
    floquet_multipliers:
    - [0.4299927383515324, 0.0]
    - [0.3405790215040119, 0.0]
    - [0.08834212103327253, 0.0]
    - [1.1585042683551365e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00014570208634476534}
  stable: true
  collocation_multipliers:
  - [0.4299927383515324, 0.0]
  - [0.3405790215040119, 0.0]
  - [0.08834212103327253, 0.0]
  - [1.1585042683551365e-09, 0.0]
  arclength: 13.016344976318655
  newton_iterations: 4
- parameter: 10.282785834604471
  frequency_hz: 10.2827858346
  initial_state: [0.760751388607, -1.126402705648349, 58.09196140368658, -5.638069973682069]
  metrics:
    stroke_amplitude_deg: 69.84497113693033
    mean_lift_N: 0.03565574559505606
    mean_lift_gf: 3.6358741869095015
    mean_drag_N: 0.02163340684760125
    lift_to_drag: 1.6481798658083127
    lift_coefficient: 1.3114454416153503
    aero_power_W: 0.12758376197933885
    damping_power_W: 0.0020804389805761034
    input_power_W: 0.12962936446040532
    rotation_amplitude_deg: 68.29863413432264
    alpha_midstroke_deg: 24.710514831782742
    flip_phase_deg: -19.460628291806504
    flip_duration: 0.148
    floquet_multipliers:
    - [0.131866262002852, 0.08686940366971298]
    - [0.131866262002852, -0.08686940366971298]
    - [0.08203912513258305, 0.0]
    - [7.528124754683034e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0002687392602335261}
  stable: true
  collocation_multipliers:
  - [0.131866262002852, 0.08686940366971298]
  - [0.131866262002852, -0.08686940366971298]
  - [0.08203912513258305, 0.0]
  - [7.528124754683034e-09, 0.0]
  arclength: 13.027303985900714
  newton_iterations: 4
- parameter: 10.286862697881414
  frequency_hz: 10.2868626979
  initial_state: [0.7605512514184498, -1.1266299762018568, 58.17284194754739, -6.058349768585485]
  metrics:
    stroke_amplitude_deg: 69.88676268094036
    mean_lift_N: 0.03570351714144129
    mean_lift_gf: 3.640745528946306
    mean_drag_N: 0.02163951509726415
    lift_to_drag: 1.6499222362868582
    lift_coefficient: 1.3105929829723257
    aero_power_W: 0.12778180681018428
    damping_power_W: 0.002082601089170975
    input_power_W: 0.1298689273782254
    rotation_amplitude_deg: 68.29556559715662
    alpha_midstroke_deg: 24.69520241067238
    flip_phase_deg: -19.49338272048371
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [-0.015955323125020175, 0.16494087005678007]
    - [-0.015955323125020175, -0.16494087005678007]
    - [0.002710260060659447, 0.0]
    - [2.1292859578700536e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.48003095226502e-05}
  stable: true
  collocation_multipliers:
  - [-0.015955323125020175, 0.16494087005678007]
  - [-0.015955323125020175, -0.16494087005678007]
  - [0.002710260060659447, 0.0]
  - [2.1292859578700536e-07, 0.0]
  arclength: 13.04155069835739
  newton_iterations: 4
- parameter: 10.290642590020365
  frequency_hz: 10.29064259
  initial_state: [0.7596582233988739, -1.1265582414667652, 58.25150229455791, -5.897391546315512]
  metrics:
    stroke_amplitude_deg: 69.90697252192963
    mean_lift_N: 0.035745833243181556
    mean_lift_gf: 3.645060570447763
    mean_drag_N: 0.02166389890097642
    lift_to_drag: 1.6500184665083737
    lift_coefficient: 1.3104245411951239
    aero_power_W: 0.12803071547845393
    damping_power_W: 0.002085558458801065
    input_power_W: 0.13011335259119977
    rotation_amplitude_deg: 68.3002565516419
    alpha_midstroke_deg: 24.764029100810685
    flip_phase_deg: -19.50500953613131
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [0.2809461053425125, 0.0]
    - [0.15983297972549437, 0.0]
    - [0.10814045074301552, 0.0]
    - [3.114110216381182e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.245231559288589e-05}
  stable: true
  collocation_multipliers:
  - [0.2809461053425125, 0.0]
  - [0.15983297972549437, 0.0]
  - [0.10814045074301552, 0.0]
  - [3.114110216381182e-09, 0.0]
  arclength: 13.060071424551069
  newton_iterations: 4
- parameter: 10.296165747725217
  frequency_hz: 10.2961657477
  initial_state: [0.7588736062856626, -1.1266611964503324, 58.363051548791965, -6.0620410811313015]
  metrics:
    stroke_amplitude_deg: 69.94988191055376
    mean_lift_N: 0.03580884510047935
    mean_lift_gf: 3.6514859916974047
    mean_drag_N: 0.02168525307954703
    lift_to_drag: 1.6512993862291296
    lift_coefficient: 1.3097182039187067
    aero_power_W: 0.12834367449508458
    damping_power_W: 0.0020890609488290494
    input_power_W: 0.1304531543942678
    rotation_amplitude_deg: 68.30187751986114
    alpha_midstroke_deg: 24.71235809028319
    flip_phase_deg: -19.535221251363527
    flip_duration: 0.14725000000000002
    floquet_multipliers:
    - [0.05298991079373251, 0.1377183225504934]
    - [0.05298991079373251, -0.1377183225504934]
    - [0.0015545749001706461, 0.0]
    - [4.7215660342154736e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00015652323969464038}
  stable: true
  collocation_multipliers:
  - [0.05298991079373251, 0.1377183225504934]
  - [0.05298991079373251, -0.1377183225504934]
  - [0.0015545749001706461, 0.0]
  - [4.7215660342154736e-07, 0.0]
  arclength: 13.084148368602852
  newton_iterations: 5
- parameter: 10.299736792952222
  frequency_hz: 10.299736793
  initial_state: [0.7571771320907528, -1.1262484843911873, 58.43652348213709, -5.168130166762914]
  metrics:
    stroke_amplitude_deg: 69.94353342065142
    mean_lift_N: 0.0358454963838417
    mean_lift_gf: 3.655223382484508
    mean_drag_N: 0.021727360183234068
    lift_to_drag: 1.6497860799261708
    lift_coefficient: 1.3103876165071906
    aero_power_W: 0.1286426024672766
    damping_power_W: 0.002092548760571765
    input_power_W: 0.13070005314863808
    rotation_amplitude_deg: 68.3115335299381
    alpha_midstroke_deg: 24.692189397983427
    flip_phase_deg: -19.52143937890897
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [0.17049121579265342, 0.0]
    - [0.16102601098605016, 0.0]
    - [0.1281700153656414, 0.0]
    - [4.3910227097622905e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00026853913494867765}
  stable: true
  collocation_multipliers:
  - [0.17049121579265342, 0.0]
  - [0.16102601098605016, 0.0]
  - [0.1281700153656414, 0.0]
  - [4.3910227097622905e-09, 0.0]
  arclength: 13.11544839587017
  newton_iterations: 4
- parameter: 10.307889977722969
  frequency_hz: 10.3078899777
  initial_state: [0.7558973847735015, -1.1263351029192459, 58.60082449304604, -5.300606023972591]
  metrics:
    stroke_amplitude_deg: 70.00320933711309
    mean_lift_N: 0.03593835749272559
    mean_lift_gf: 3.664692580312909
    mean_drag_N: 0.021761915682964997
    lift_to_drag: 1.6514335418024693
    lift_coefficient: 1.3094693719902732
    aero_power_W: 0.1291145081350409
    damping_power_W: 0.0020978594221943386
    input_power_W: 0.13120409125912025
    rotation_amplitude_deg: 68.31354415209148
    alpha_midstroke_deg: 24.76331455706124
    flip_phase_deg: -19.56220674275692
    flip_duration: 0.14700000000000002
    floquet_multipliers:
    - [0.21303753629455893, 0.0]
    - [0.13599859361563102, 0.0]
    - [0.13219580057226252, 0.0]
    - [3.8052975492863794e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.30795734765413e-05}
  stable: true
  collocation_multipliers:
  - [0.21303753629455893, 0.0]
  - [0.13599859361563102, 0.0]
  - [0.13219580057226252, 0.0]
  - [3.8052975492863794e-09, 0.0]
  arclength: 13.156138431317682
  newton_iterations: 5
- parameter: 10.316011624702861
  frequency_hz: 10.3160116247
  initial_state: [0.7540237209749948, -1.1262347793270087, 58.76866680887007, -4.992323170053411]
  metrics:
    stroke_amplitude_deg: 70.0479202363485
    mean_lift_N: 0.03602908593428975
    mean_lift_gf: 3.6739443065970288
    mean_drag_N: 0.021810348412466648
    lift_to_drag: 1.6519261981938707
    lift_coefficient: 1.3090362668700062
    aero_power_W: 0.12963976338170252
    damping_power_W: 0.002103989085790419
    input_power_W: 0.13172752866850868
    rotation_amplitude_deg: 68.32188454269792
    alpha_midstroke_deg: 24.720127538299575
    flip_phase_deg: -19.58916095121591
    flip_duration: 0.14675000000000002
    floquet_multipliers:
    - [0.3160297511873374, 0.0]
    - [0.27922118735431056, 0.0]
    - [0.09964219164410246, 0.0]
    - [1.7546475188995026e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012316179577841045}
  stable: true
  collocation_multipliers:
  - [0.3160297511873374, 0.0]
  - [0.27922118735431056, 0.0]
  - [0.09964219164410246, 0.0]
  - [1.7546475188995026e-09, 0.0]
  arclength: 13.20903547739945
  newton_iterations: 4
- parameter: 10.331032623197938
  frequency_hz: 10.3310326232
  initial_state: [0.7513251517078645, -1.1262977982556182, 59.07380037349202, -4.999186207567235]
  metrics:
    stroke_amplitude_deg: 70.15020567047755
    mean_lift_N: 0.03619981520714169
    mean_lift_gf: 3.691353847352734
    mean_drag_N: 0.02188110434281684
    lift_to_drag: 1.6543870291000837
    lift_coefficient: 1.3075959340704177
    aero_power_W: 0.13054160731598718
    damping_power_W: 0.002114279303987009
    input_power_W: 0.13267115162365228
    rotation_amplitude_deg: 68.32985519808109
    alpha_midstroke_deg: 24.699166062480227
    flip_phase_deg: -19.65552507808749
    flip_duration: 0.146
    floquet_multipliers:
    - [0.17060938167010167, 0.03949341585711096]
    - [0.17060938167010167, -0.03949341585711096]
    - [0.03941753192791216, 0.0]
    - [1.2715971914349197e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011505895208773124}
  stable: true
  collocation_multipliers:
  - [0.17060938167010167, 0.03949341585711096]
  - [0.17060938167010167, -0.03949341585711096]
  - [0.03941753192791216, 0.0]
  - [1.2715971914349197e-08, 0.0]
  arclength: 13.277801637305746
  newton_iterations: 5
- parameter: 10.343931236454674
  frequency_hz: 10.3439312365
  initial_state: [0.7481441300660941, -1.1260482416373812, 59.33064610753832, -4.190708113654996]
  metrics:
    stroke_amplitude_deg: 70.2100224351909
    mean_lift_N: 0.036341818768544205
    mean_lift_gf: 3.7058341807390094
    mean_drag_N: 0.021960426274517456
    lift_to_drag: 1.6548776564831393
    lift_coefficient: 1.3072232279194662
    aero_power_W: 0.13137306753228223
    damping_power_W: 0.002123713555494443
    input_power_W: 0.13348865328062987
    rotation_amplitude_deg: 68.34462063337362
    alpha_midstroke_deg: 24.758087791810162
    flip_phase_deg: -19.687209954015753
    flip_duration: 0.14575000000000002
    floquet_multipliers:
    - [0.05347099381195856, 0.13709398159595756]
    - [0.05347099381195856, -0.13709398159595756]
    - [0.0013073302746640153, 0.0]
    - [5.303617424115379e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.088762563001694e-05}
  stable: true
  collocation_multipliers:
  - [0.05347099381195856, 0.13709398159595756]
  - [0.05347099381195856, -0.13709398159595756]
  - [0.0013073302746640153, 0.0]
  - [5.303617424115379e-07, 0.0]
  arclength: 13.367197645183932
  newton_iterations: 4
- parameter: 10.362773213677462
  frequency_hz: 10.3627732137
  initial_state: [0.7441855897444624, -1.1259742263482908, 59.71057218296736, -3.6946698905495654]
  metrics:
    stroke_amplitude_deg: 70.32092374310787
    mean_lift_N: 0.03655317259418248
    mean_lift_gf: 3.7273862730068354
    mean_drag_N: 0.02206069241876845
    lift_to_drag: 1.6569367769746133
    lift_coefficient: 1.3059198597151391
    aero_power_W: 0.13254090331120333
    damping_power_W: 0.0021368923908396966
    input_power_W: 0.13468072528919955
    rotation_amplitude_deg: 68.35927168394088
    alpha_midstroke_deg: 24.745600569289348
    flip_phase_deg: -19.752492049822955
    flip_duration: 0.14525000000000002
    floquet_multipliers:
    - [0.08428112369025417, 0.12711307181955397]
    - [0.08428112369025417, -0.12711307181955397]
    - [0.003681155917280345, 0.0]
    - [1.731218326974317e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.175208924839446e-05}
  stable: true
  collocation_multipliers:
  - [0.08428112369025417, 0.12711307181955397]
  - [0.08428112369025417, -0.12711307181955397]
  - [0.003681155917280345, 0.0]
  - [1.731218326974317e-07, 0.0]
  arclength: 13.483412455425574
  newton_iterations: 4
- parameter: 10.38637828397466
  frequency_hz: 10.386378284
  initial_state: [0.7390019021345107, -1.125858493788154, 60.18112707923794, -2.8359476039042306]
  metrics:
    stroke_amplitude_deg: 70.4504188267473
    mean_lift_N: 0.03681703019548046
    mean_lift_gf: 3.7542922604029365
    mean_drag_N: 0.02219043382642814
    lift_to_drag: 1.6591397213529229
    lift_coefficient: 1.3045655147908373
    aero_power_W: 0.13400849684026284
    damping_power_W: 0.0021532344709960247
    input_power_W: 0.13616770550529286
    rotation_amplitude_deg: 68.38108239616288
    alpha_midstroke_deg: 24.726726660305843
    flip_phase_deg: -19.82229441966596
    flip_duration: 0.14475000000000002
    floquet_multipliers:
    - [0.38329072145734633, 0.0]
    - [0.10901519774300358, 0.0]
    - [0.029232857785800443, 0.0]
    - [1.0595798161021586e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.387379527203626e-05}
  stable: true
  collocation_multipliers:
  - [0.38329072145734633, 0.0]
  - [0.10901519774300358, 0.0]
  - [0.029232857785800443, 0.0]
  - [1.0595798161021586e-08, 0.0]
  arclength: 13.634491708739708
  newton_iterations: 4
- parameter: 10.42162888197784
  frequency_hz: 10.421628882
  initial_state: [0.7307258088822035, -1.1257242247093007, 60.877372004956754, -1.0594022320836403]
  metrics:
    stroke_amplitude_deg: 70.62389840958039
    mean_lift_N: 0.037208164060846836
    mean_lift_gf: 3.794176814798819
    mean_drag_N: 0.022393800207393594
    lift_to_drag: 1.661538627488607
    lift_coefficient: 1.3030954597611855
    aero_power_W: 0.1362105016737798
    damping_power_W: 0.0021768856628249155
    input_power_W: 0.13838099234058043
    rotation_amplitude_deg: 68.40565935471012
    alpha_midstroke_deg: 24.73079889083744
    flip_phase_deg: -19.89888556564234
    flip_duration: 0.14375
    floquet_multipliers:
    - [0.6995009491135147, 0.0]
    - [0.11130668009439688, 0.0]
    - [0.0001353872165342639, 0.0]
    - [1.3786783692409434e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.6212965495555125e-05}
  stable: true
  collocation_multipliers:
  - [0.6995009491135147, 0.0]
  - [0.11130668009439688, 0.0]
  - [0.0001353872165342639, 0.0]
  - [1.3786783692409434e-06, 0.0]
  arclength: 13.830894738048082
  newton_iterations: 7
- parameter: 10.429582647669195
  frequency_hz: 10.4295826477
  initial_state: [0.729221360959884, -1.1257919113795576, 61.04188851466141, -1.2224318785871917]
  metrics:
    stroke_amplitude_deg: 70.67326889122985
    mean_lift_N: 0.03730419243393028
    mean_lift_gf: 3.803968983692727
    mean_drag_N: 0.022437361824320774
    lift_to_drag: 1.662592631255549
    lift_coefficient: 1.3026447548288067
    aero_power_W: 0.13667944599978046
    damping_power_W: 0.002181162537070978
    input_power_W: 0.13887241975402193
    rotation_amplitude_deg: 68.40826348387856
    alpha_midstroke_deg: 24.701035343157614
    flip_phase_deg: -19.901504048244718
    flip_duration: 0.14375
    floquet_multipliers:
    - [0.18449300619320264, 0.11354328903480872]
    - [0.18449300619320264, -0.11354328903480872]
    - [0.00948306376476304, 0.0]
    - [3.226977363653479e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.505084876755603e-05}
  stable: true
  collocation_multipliers:
  - [0.18449300619320264, 0.11354328903480872]
  - [0.18449300619320264, -0.11354328903480872]
  - [0.00948306376476304, 0.0]
  - [3.226977363653479e-08, 0.0]
  arclength: 13.860355192444338
  newton_iterations: 5
- parameter: 10.435229723893825
  frequency_hz: 10.4352297239
  initial_state: [0.7276858580767525, -1.1257925012776382, 61.157742213186694, -0.8770908196223571]
  metrics:
    stroke_amplitude_deg: 70.69629918325694
    mean_lift_N: 0.03736802388178534
    mean_lift_gf: 3.8104779799202926
    mean_drag_N: 0.022475786084436893
    lift_to_drag: 1.6625902979055496
    lift_coefficient: 1.3026127202715894
    aero_power_W: 0.1370502056810903
    damping_power_W: 0.0021850446651118455
    input_power_W: 0.1392338489890967
    rotation_amplitude_deg: 68.41452341499817
    alpha_midstroke_deg: 24.71358038860891
    flip_phase_deg: -19.902137592851194
    flip_duration: 0.14375
    floquet_multipliers:
    - [0.1886050669862937, 0.0]
    - [0.1020287762591222, 0.0]
    - [0.03036606029505613, 0.0]
    - [2.4484462064131195e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.006477315420592e-05}
  stable: true
  collocation_multipliers:
  - [0.1886050669862937, 0.0]
  - [0.1020287762591222, 0.0]
  - [0.03036606029505613, 0.0]
  - [2.4484462064131195e-08, 0.0]
  arclength: 13.898653783159471
  newton_iterations: 3
- parameter: 10.452338838977843
  frequency_hz: 10.452338839
  initial_state: [0.7241604359652097, -1.1259231114806418, 61.496121146141455, -1.3758737968363381]
  metrics:
    stroke_amplitude_deg: 70.74638077681588
    mean_lift_N: 0.03758923955007264
    mean_lift_gf: 3.8330357002720232
    mean_drag_N: 0.022606815417833118
    lift_to_drag: 1.662739260498443
    lift_coefficient: 1.3041894909590408
    aero_power_W: 0.13793452711942705
    damping_power_W: 0.0021856988887096964
    input_power_W: 0.140134733927342
    rotation_amplitude_deg: 68.41094874695982
    alpha_midstroke_deg: 24.66986465412771
    flip_phase_deg: -19.734030596484494
    flip_duration: 0.14475000000000002
    floquet_multipliers:
    - [0.5440159784542025, 0.0]
    - [0.12110474582824421, 0.08914782568914906]
    - [0.12110474582824421, -0.08914782568914906]
    - [1.0949708639395952e-09, 0.0]
    stable: true
    periodicity_residual: 0.004725351187910474
  verification: {status: verified, energy_balance_error: 0.00010352836016205169}
  stable: true
  collocation_multipliers:
  - [17.839486827903762, 0.0]
  - [0.1256540840605241, 0.0]
  - [0.07544801520872033, 0.0]
  - [8.088161831070391e-11, 0.0]
  arclength: 13.923547867124308
  newton_iterations: 4
- parameter: 10.46774070465612
  frequency_hz: 10.4677407047
  initial_state: [0.720167014556462, -1.1259770392944206, 61.79429675328885, -1.2219018991732702]
  metrics:
    stroke_amplitude_deg: 70.7534726731164
    mean_lift_N: 0.037778476228189306
    mean_lift_gf: 3.8523324711485887
    mean_drag_N: 0.022742554693179783
    lift_to_drag: 1.6611359953997875
    lift_coefficient: 1.3066388736746553
    aero_power_W: 0.138748475768027
    damping_power_W: 0.0021853109135995196
    input_power_W: 0.14091143477696308
    rotation_amplitude_deg: 68.41312847807406
    alpha_midstroke_deg: 24.706108090914203
    flip_phase_deg: -19.55288889648692
    flip_duration: 0.146
    floquet_multipliers:
    - [0.18364588934799433, 0.12897422891637006]
    - [0.18364588934799433, -0.12897422891637006]
    - [0.17585428414126816, 0.0]
    - [1.4641585068169048e-09, 0.0]
    stable: true
    periodicity_residual: 0.006647336782599625
  verification: {status: verified, energy_balance_error: -0.0001586237816599651}
  stable: true
  collocation_multipliers:
  - [0.15583222047492282, 0.0]
  - [-0.0548493705802689, 0.042255338160216205]
  - [-0.0548493705802689, -0.042255338160216205]
  - [1.7572949929379894e-08, 0.0]
  arclength: 13.955910176278595
  newton_iterations: 6
- parameter: 10.494203735303447
  frequency_hz: 10.4942037353
  initial_state: [0.7145093118555602, -1.1261302836506728, 62.28003961819727, -1.478479301435061]
  metrics:
    stroke_amplitude_deg: 70.79254643482065
    mean_lift_N: 0.038085267765384304
    mean_lift_gf: 3.8836165015968045
    mean_drag_N: 0.022924369732942648
    lift_to_drag: 1.6613441594712735
    lift_coefficient: 1.3091684574265163
    aero_power_W: 0.14001294498749067
    damping_power_W: 0.002184021396227181
    input_power_W: 0.14220464726694784
    rotation_amplitude_deg: 68.40970395963124
    alpha_midstroke_deg: 24.66722441066857
    flip_phase_deg: -19.35640437403941
    flip_duration: 0.148375
    floquet_multipliers:
    - [0.07911766610360815, 0.15406719543891603]
    - [0.07911766610360815, -0.15406719543891603]
    - [0.06329812803921374, 0.0]
    - [6.568616281900682e-09, 0.0]
    stable: true
    periodicity_residual: 0.001961910029803768
  verification: {status: verified, energy_balance_error: 5.401288479391265e-05}
  stable: true
  collocation_multipliers:
  - [1.2624474751775505, 0.0]
  - [0.11184212662545334, 0.0]
  - [0.01876784191308652, 0.0]
  - [4.248272773580192e-09, 0.0]
  arclength: 13.988272485432882
  newton_iterations: 9
- parameter: 10.500840618125372
  frequency_hz: 10.5008406181
  initial_state: [0.7126731428247218, -1.126116146941471, 62.40804963952236, -1.0347309236347113]
  metrics:
    stroke_amplitude_deg: 70.80981033749975
    mean_lift_N: 0.03815712697839682
    mean_lift_gf: 3.8909441020528743
    mean_drag_N: 0.022969096022762522
    lift_to_drag: 1.6612376447285022
    lift_coefficient: 1.3093424326634129
    aero_power_W: 0.1404164159116366
    damping_power_W: 0.0021873119204345467
    input_power_W: 0.14259854740899092
    rotation_amplitude_deg: 68.41490846723907
    alpha_midstroke_deg: 24.689824357091773
    flip_phase_deg: -19.349329242624172
    flip_duration: 0.1485
    floquet_multipliers:
    - [0.07675413412585624, 0.14866994197420366]
    - [0.07675413412585624, -0.14866994197420366]
    - [0.056589712844668946, 0.0]
    - [7.820956466480177e-09, 0.0]
    stable: true
    periodicity_residual: 0.0008506069271438787
  verification: {status: verified, energy_balance_error: -3.6328722657744465e-05}
  stable: true
  collocation_multipliers:
  - [0.8097706547477046, 0.0]
  - [0.1545124339620823, 0.0]
  - [0.04550848613087214, 0.0]
  - [2.21741094524714e-09, 0.0]
  arclength: 14.007689870925454
  newton_iterations: 6
- parameter: 10.505312028451264
  frequency_hz: 10.5053120285
  initial_state: [0.7116545309417435, -1.126125169930908, 62.48995796747064, -0.9091115696115349]
  metrics:
    stroke_amplitude_deg: 70.82172951640464
    mean_lift_N: 0.038205825223821856
    mean_lift_gf: 3.895909941093223
    mean_drag_N: 0.022996708534731854
    lift_to_drag: 1.6613605884563751
    lift_coefficient: 1.3094568336979298
    aero_power_W: 0.14065701531347752
    damping_power_W: 0.0021885952749004485
    input_power_W: 0.1428409870002492
    rotation_amplitude_deg: 68.41557248602098
    alpha_midstroke_deg: 24.645284392410613
    flip_phase_deg: -19.33991304522089
    flip_duration: 0.14875
    floquet_multipliers:
    - [0.06787138167643202, 0.0]
    - [-0.012049376926918154, 0.0323079061690387]
    - [-0.012049376926918154, -0.0323079061690387]
    - [1.536308006648475e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.2368777518783094e-05}
  stable: true
  collocation_multipliers:
  - [0.06787138167643202, 0.0]
  - [-0.012049376926918154, 0.0323079061690387]
  - [-0.012049376926918154, -0.0323079061690387]
  - [1.536308006648475e-07, 0.0]
  arclength: 14.027107256418025
  newton_iterations: 4
- parameter: 10.509740626561033
  frequency_hz: 10.5097406266
  initial_state: [0.7104788174240724, -1.1261207238233208, 62.572181370915956, -0.5814677249396317]
  metrics:
    stroke_amplitude_deg: 70.83415334440942
    mean_lift_N: 0.03825319387503007
    mean_lift_gf: 3.900740199255614
    mean_drag_N: 0.023023894892523454
    lift_to_drag: 1.6614562415958571
    lift_coefficient: 1.3095161594492553
    aero_power_W: 0.14091583182389605
    damping_power_W: 0.002190629988699989
    input_power_W: 0.14310090602898515
    rotation_amplitude_deg: 68.41525651772267
    alpha_midstroke_deg: 24.72272242508102
    flip_phase_deg: -19.338796269931326
    flip_duration: 0.14875
    floquet_multipliers:
    - [0.2030020068159752, 0.1155792205255052]
    - [0.2030020068159752, -0.1155792205255052]
    - [0.05034196929621727, 0.0]
    - [4.516015741749272e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.8824237840744346e-05}
  stable: true
  collocation_multipliers:
  - [0.2030020068159752, 0.1155792205255052]
  - [0.2030020068159752, -0.1155792205255052]
  - [0.05034196929621727, 0.0]
  - [4.516015741749272e-09, 0.0]
  arclength: 14.052349857558369
  newton_iterations: 4
- parameter: 10.518353963309746
  frequency_hz: 10.5183539633
  initial_state: [0.7087415979516013, -1.1261594504470556, 62.727482520330874, -0.5618506633787682]
  metrics:
    stroke_amplitude_deg: 70.85851300291277
    mean_lift_N: 0.03834769508250548
    mean_lift_gf: 3.910376640596481
    mean_drag_N: 0.023071797409544514
    lift_to_drag: 1.6621026269345414
    lift_coefficient: 1.309701138350056
    aero_power_W: 0.1413441411244189
    damping_power_W: 0.0021920534806593693
    input_power_W: 0.1435485207693386
    rotation_amplitude_deg: 68.41673668354359
    alpha_midstroke_deg: 24.691551314678094
    flip_phase_deg: -19.319369091618974
    flip_duration: 0.14925000000000002
    floquet_multipliers:
    - [0.06440072523518442, 0.12643939759690814]
    - [0.06440072523518442, -0.12643939759690814]
    - [0.029552934971128736, 0.0]
    - [2.0659377038932643e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.586758117935823e-05}
  stable: true
  collocation_multipliers:
  - [0.06440072523518442, 0.12643939759690814]
  - [0.06440072523518442, -0.12643939759690814]
  - [0.029552934971128736, 0.0]
  - [2.0659377038932643e-08, 0.0]
  arclength: 14.085165239040816
  newton_iterations: 4
- parameter: 10.523846844778754
  frequency_hz: 10.5238468448
  initial_state: [0.7070334371381796, -1.1261525207915009, 62.8330549012582, 0.07463658211572287]
  metrics:
    stroke_amplitude_deg: 70.87382697422574
    mean_lift_N: 0.038405407766243446
    mean_lift_gf: 3.9162616965266883
    mean_drag_N: 0.023109431322099493
    lift_to_drag: 1.6618932431070448
    lift_coefficient: 1.309737147879831
    aero_power_W: 0.14171233723891669
    damping_power_W: 0.002196238357163192
    input_power_W: 0.14389688581514892
    rotation_amplitude_deg: 68.42770159477973
    alpha_midstroke_deg: 24.727875149197285
    flip_phase_deg: -19.325372195701668
    flip_duration: 0.14925000000000002
    floquet_multipliers:
    - [0.19348602504006182, 0.11508380406390235]
    - [0.19348602504006182, -0.11508380406390235]
    - [0.02802726434773625, 0.0]
    - [8.772096279434684e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.123720582787126e-05}
  stable: true
  collocation_multipliers:
  - [0.19348602504006182, 0.11508380406390235]
  - [0.19348602504006182, -0.11508380406390235]
  - [0.02802726434773625, 0.0]
  - [8.772096279434684e-09, 0.0]
  arclength: 14.127825234967997
  newton_iterations: 4
- parameter: 10.535269140504951
  frequency_hz: 10.5352691405
  initial_state: [0.7044952002565354, -1.1261944497457563, 63.038672027274025, 0.4550990449962839]
  metrics:
    stroke_amplitude_deg: 70.9084841522657
    mean_lift_N: 0.03852847000246
    mean_lift_gf: 3.928810552274222
    mean_drag_N: 0.023172348624214863
    lift_to_drag: 1.6626916255781752
    lift_coefficient: 1.3098050543315989
    aero_power_W: 0.14231814154500358
    damping_power_W: 0.002199777649503149
    input_power_W: 0.14452229283078893
    rotation_amplitude_deg: 68.4299486382633
    alpha_midstroke_deg: 24.666239327657316
    flip_phase_deg: -19.317439384122874
    flip_duration: 0.14975000000000002
    floquet_multipliers:
    - [0.07260138544944744, 0.11122119785715548]
    - [0.07260138544944744, -0.11122119785715548]
    - [0.015143066860584305, 0.0]
    - [4.4139316951978414e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.026271031644061e-05}
  stable: true
  collocation_multipliers:
  - [0.07260138544944744, 0.11122119785715548]
  - [0.07260138544944744, -0.11122119785715548]
  - [0.015143066860584305, 0.0]
  - [4.4139316951978414e-08, 0.0]
  arclength: 14.183283229673332
  newton_iterations: 4
- parameter: 10.545508206624207
  frequency_hz: 10.5455082066
  initial_state: [0.7015452158925183, -1.1262528858379492, 63.23139593814447, 1.4326493555426147]
  metrics:
    stroke_amplitude_deg: 70.9374047270891
    mean_lift_N: 0.03863550747042447
    mean_lift_gf: 3.9397253364221694
    mean_drag_N: 0.023239355332136388
    lift_to_drag: 1.6625034093350093
    lift_coefficient: 1.3098258976811268
    aero_power_W: 0.14296068814037236
    damping_power_W: 0.002206103487585941
    input_power_W: 0.14514681150463626
    rotation_amplitude_deg: 68.43812274907121
    alpha_midstroke_deg: 24.683031514526846
    flip_phase_deg: -19.324570585933078
    flip_duration: 0.14975000000000002
    floquet_multipliers:
    - [0.031191961840951375, 0.10863016333945225]
    - [0.031191961840951375, -0.10863016333945225]
    - [0.03111174026793908, 0.0]
    - [3.000603474449286e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001376545796281154}
  stable: true
  collocation_multipliers:
  - [0.031191961840951375, 0.10863016333945225]
  - [0.031191961840951375, -0.10863016333945225]
  - [0.03111174026793908, 0.0]
  - [3.000603474449286e-08, 0.0]
  arclength: 14.25537862279027
  newton_iterations: 4
- parameter: 10.563000732480432
  frequency_hz: 10.5630007325
  initial_state: [0.6975484641484727, -1.1263674309646043, 63.54780413840505, 2.1199337328540597]
  metrics:
    stroke_amplitude_deg: 70.9926797185762
    mean_lift_N: 0.03882230141052391
    mean_lift_gf: 3.9587730173427125
    mean_drag_N: 0.023333149519547798
    lift_to_drag: 1.6638260247721712
    lift_coefficient: 1.3097611049047577
    aero_power_W: 0.1439073252605782
    damping_power_W: 0.0022124202652938456
    input_power_W: 0.14612212583236903
    rotation_amplitude_deg: 68.44422455371114
    alpha_midstroke_deg: 24.702814918615626
    flip_phase_deg: -19.325100420526905
    flip_duration: 0.15025
    floquet_multipliers:
    - [0.5062024331434928, 0.0]
    - [0.12173157775165984, 0.0]
    - [0.006494720791112566, 0.0]
    - [3.0328275918260123e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6289843057108264e-05}
  stable: true
  collocation_multipliers:
  - [0.5062024331434928, 0.0]
  - [0.12173157775165984, 0.0]
  - [0.006494720791112566, 0.0]
  - [3.0328275918260123e-08, 0.0]
  arclength: 14.349102633842287
  newton_iterations: 3
- parameter: 10.581725200450505
  frequency_hz: 10.5817252005
  initial_state: [0.692320508217286, -1.1266452860095149, 63.889744525297544, 3.9462997852487987]
  metrics:
    stroke_amplitude_deg: 71.04618334934996
    mean_lift_N: 0.03901634674103499
    mean_lift_gf: 3.978560134300193
    mean_drag_N: 0.02344809259619191
    lift_to_drag: 1.6639454395267719
    lift_coefficient: 1.30967853806958
    aero_power_W: 0.14504936128535864
    damping_power_W: 0.002223520101146865
    input_power_W: 0.14724439013680746
    rotation_amplitude_deg: 68.45867242172267
    alpha_midstroke_deg: 24.684661272344194
    flip_phase_deg: -19.34358798219165
    flip_duration: 0.1505
    floquet_multipliers:
    - [0.7249176761366249, 0.0]
    - [0.1111944953573924, 0.0]
    - [0.010002144025310026, 0.0]
    - [1.4591318971885175e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00019349633403063597}
  stable: true
  collocation_multipliers:
  - [0.7249176761366249, 0.0]
  - [0.1111944953573924, 0.0]
  - [0.010002144025310026, 0.0]
  - [1.4591318971885175e-08, 0.0]
  arclength: 14.470943848209911
  newton_iterations: 6
- parameter: 10.607638437779071
  frequency_hz: 10.6076384378
  initial_state: [0.686289849413913, -1.1269687846327952, 64.35491252475133, 5.18191961899259]
  metrics:
    stroke_amplitude_deg: 71.13127504065909
    mean_lift_N: 0.03928945097948308
    mean_lift_gf: 4.006409016278044
    mean_drag_N: 0.023581984765835597
    lift_to_drag: 1.666079058638172
    lift_coefficient: 1.3092721424823455
    aero_power_W: 0.14646437606384932
    damping_power_W: 0.00223399892288426
    input_power_W: 0.14870728697513685
    rotation_amplitude_deg: 68.46700365639082
    alpha_midstroke_deg: 24.633388303880746
    flip_phase_deg: -19.365526454309666
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.16267158723228986, 0.06239334935536413]
    - [0.16267158723228986, -0.06239334935536413]
    - [0.00040224553099157257, 0.0]
    - [9.190373769152948e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.992973568781714e-05}
  stable: true
  collocation_multipliers:
  - [0.16267158723228986, 0.06239334935536413]
  - [0.16267158723228986, -0.06239334935536413]
  - [0.00040224553099157257, 0.0]
  - [9.190373769152948e-07, 0.0]
  arclength: 14.592785062577535
  newton_iterations: 10
- parameter: 10.617566547209439
  frequency_hz: 10.6175665472
  initial_state: [0.6833383207585981, -1.1272933242731213, 64.53213877565157, 6.488755027322664]
  metrics:
    stroke_amplitude_deg: 71.15754375549429
    mean_lift_N: 0.039389986439350815
    mean_lift_gf: 4.016660780118676
    mean_drag_N: 0.023643873799877178
    lift_to_drag: 1.665970084798686
    lift_coefficient: 1.3092015839137179
    aero_power_W: 0.14708591637261817
    damping_power_W: 0.0022405515662483255
    input_power_W: 0.14931156493881675
    rotation_amplitude_deg: 68.4758459474914
    alpha_midstroke_deg: 24.653032152342014
    flip_phase_deg: -19.3785753831249
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.42724463749429425, 0.0]
    - [0.11509696751113464, 0.0]
    - [0.0006336020597055861, 0.0]
    - [3.739156799093913e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.981142489429749e-05}
  stable: true
  collocation_multipliers:
  - [0.42724463749429425, 0.0]
  - [0.11509696751113464, 0.0]
  - [0.0006336020597055861, 0.0]
  - [3.739156799093913e-07, 0.0]
  arclength: 14.66588979119811
  newton_iterations: 4
- parameter: 10.634750898357082
  frequency_hz: 10.6347508984
  initial_state: [0.6790739557182036, -1.1276634347329795, 64.84026551723983, 7.620677715924279]
  metrics:
    stroke_amplitude_deg: 71.21237956439398
    mean_lift_N: 0.03956828476548702
    mean_lift_gf: 4.034842149509468
    mean_drag_N: 0.02373451261925534
    lift_to_drag: 1.6671201722248998
    lift_coefficient: 1.308862895812381
    aero_power_W: 0.1480543926570997
    damping_power_W: 0.00224863856110047
    input_power_W: 0.1503013400471244
    rotation_amplitude_deg: 68.48220326697528
    alpha_midstroke_deg: 24.71426589241167
    flip_phase_deg: -19.400411839104315
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.14616045698448699, 0.08297767169552328]
    - [0.14616045698448699, -0.08297767169552328]
    - [0.0002619496237596287, 0.0]
    - [1.4767994090142794e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.1251869579032627e-05}
  stable: true
  collocation_multipliers:
  - [0.14616045698448699, 0.08297767169552328]
  - [0.14616045698448699, -0.08297767169552328]
  - [0.0002619496237596287, 0.0]
  - [1.4767994090142794e-06, 0.0]
  arclength: 14.760925938404856
  newton_iterations: 5
- parameter: 10.654425886090722
  frequency_hz: 10.6544258861
  initial_state: [0.6738548050008004, -1.1283688870010202, 65.18334507404349, 9.60941523338737]
  metrics:
    stroke_amplitude_deg: 71.26972762458627
    mean_lift_N: 0.03976923149984776
    mean_lift_gf: 4.055333013806729
    mean_drag_N: 0.02384291029026011
    lift_to_drag: 1.6679688433879483
    lift_coefficient: 1.3085474227623204
    aero_power_W: 0.14920003194579645
    damping_power_W: 0.0022594480932476755
    input_power_W: 0.15144826865840766
    rotation_amplitude_deg: 68.49845634344166
    alpha_midstroke_deg: 24.668463834770236
    flip_phase_deg: -19.427623713263078
    flip_duration: 0.151
    floquet_multipliers:
    - [0.11514668749431016, 0.09774163449336562]
    - [0.11514668749431016, -0.09774163449336562]
    - [0.0006034282778870876, 0.0]
    - [8.445866967645545e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.402779005520342e-05}
  stable: true
  collocation_multipliers:
  - [0.11514668749431016, 0.09774163449336562]
  - [0.11514668749431016, -0.09774163449336562]
  - [0.0006034282778870876, 0.0]
  - [8.445866967645545e-07, 0.0]
  arclength: 14.884472929773626
  newton_iterations: 5
- parameter: 10.67984296314858
  frequency_hz: 10.6798429631
  initial_state: [0.6672110031598034, -1.129282404103186, 65.636132315063, 11.699592596142843]
  metrics:
    stroke_amplitude_deg: 71.34724025001321
    mean_lift_N: 0.04002861128002155
    mean_lift_gf: 4.081782390522916
    mean_drag_N: 0.02397787855892053
    lift_to_drag: 1.6693975316314897
    lift_coefficient: 1.3079736734206744
    aero_power_W: 0.15065897928684374
    damping_power_W: 0.0022726141744343837
    input_power_W: 0.15292931989227554
    rotation_amplitude_deg: 68.51099857886588
    alpha_midstroke_deg: 24.69875870754869
    flip_phase_deg: -19.46852315694919
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.1404464261599593, 0.0689436970296265]
    - [0.1404464261599593, -0.0689436970296265]
    - [0.005067246877626922, 0.0]
    - [8.091104298837818e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.4866796008689308e-05}
  stable: true
  collocation_multipliers:
  - [0.1404464261599593, 0.0689436970296265]
  - [0.1404464261599593, -0.0689436970296265]
  - [0.005067246877626922, 0.0]
  - [8.091104298837818e-08, 0.0]
  arclength: 15.045084018553027
  newton_iterations: 4
- parameter: 10.712725396365839
  frequency_hz: 10.7127253964
  initial_state: [0.6582279052638151, -1.1310637077396628, 66.20915615188459, 15.23023222679567]
  metrics:
    stroke_amplitude_deg: 71.43966577521716
    mean_lift_N: 0.0403594500087049
    mean_lift_gf: 4.115518552074858
    mean_drag_N: 0.02415466904422379
    lift_to_drag: 1.6708757190923396
    lift_coefficient: 1.307311366288833
    aero_power_W: 0.15256946217945966
    damping_power_W: 0.0022908050910366157
    input_power_W: 0.15485252954487144
    rotation_amplitude_deg: 68.52966916621226
    alpha_midstroke_deg: 24.700592527651036
    flip_phase_deg: -19.52184008386454
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.2713898691368376, 0.0]
    - [0.1148407591902934, 0.0]
    - [0.01090818461441046, 0.0]
    - [3.3553434882207184e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.9968351486241744e-05}
  stable: true
  collocation_multipliers:
  - [0.2713898691368376, 0.0]
  - [0.1148407591902934, 0.0]
  - [0.01090818461441046, 0.0]
  - [3.3553434882207184e-08, 0.0]
  arclength: 15.253878433966248
  newton_iterations: 6
- parameter: 10.746025492317814
  frequency_hz: 10.7460254923
  initial_state: [0.6490486143049949, -1.1333267566623983, 66.7856141568027, 18.9093602151124]
  metrics:
    stroke_amplitude_deg: 71.53081127921062
    mean_lift_N: 0.040690614946541546
    mean_lift_gf: 4.149287977703043
    mean_drag_N: 0.024330712337386082
    lift_to_drag: 1.6723971901150287
    lift_coefficient: 1.3065462568515094
    aero_power_W: 0.1544965688761532
    damping_power_W: 0.0023093773237135634
    input_power_W: 0.15679346826232407
    rotation_amplitude_deg: 68.5507030942803
    alpha_midstroke_deg: 24.71078940277825
    flip_phase_deg: -19.580122532712377
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.10183801635857631, 0.09181354576907065]
    - [0.10183801635857631, -0.09181354576907065]
    - [0.001566297976527183, 0.0]
    - [3.826081828453197e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.958199841477392e-05}
  stable: true
  collocation_multipliers:
  - [0.10183801635857631, 0.09181354576907065]
  - [0.10183801635857631, -0.09181354576907065]
  - [0.001566297976527183, 0.0]
  - [3.826081828453197e-07, 0.0]
  arclength: 15.46267284937947
  newton_iterations: 5
- parameter: 10.788815926018
  frequency_hz: 10.788815926
  initial_state: [0.6371933725106447, -1.1368458090937408, 67.55477873102599, 21.957918859837132]
  metrics:
    stroke_amplitude_deg: 71.64437828418387
    mean_lift_N: 0.04111212602387475
    mean_lift_gf: 4.192270145653689
    mean_drag_N: 0.02455081450524839
    lift_to_drag: 1.6745727933012544
    lift_coefficient: 1.3054814454352401
    aero_power_W: 0.15695119310781197
    damping_power_W: 0.00233322459494631
    input_power_W: 0.15927175136883123
    rotation_amplitude_deg: 68.58030312438154
    alpha_midstroke_deg: 24.68755959570926
    flip_phase_deg: -19.658341535225055
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.09995336567667809, 0.09286765161439309]
    - [0.09995336567667809, -0.09286765161439309]
    - [0.00897017572905161, 0.0]
    - [6.631062996480123e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.952655645580351e-05}
  stable: true
  collocation_multipliers:
  - [0.09995336567667809, 0.09286765161439309]
  - [0.09995336567667809, -0.09286765161439309]
  - [0.00897017572905161, 0.0]
  - [6.631062996480123e-08, 0.0]
  arclength: 15.734105589416657
  newton_iterations: 6
- parameter: 10.830907051753156
  frequency_hz: 10.8309070518
  initial_state: [0.6254833353326635, -1.14026821227544, 68.42742821181166, 18.338134917101193]
  metrics:
    stroke_amplitude_deg: 71.75190802235737
    mean_lift_N: 0.0415206661740391
    mean_lift_gf: 4.233929647131192
    mean_drag_N: 0.024759757824827866
    lift_to_drag: 1.676941530195591
    lift_coefficient: 1.30430847974629
    aero_power_W: 0.15932504118201468
    damping_power_W: 0.0023559822331284093
    input_power_W: 0.1616877607999837
    rotation_amplitude_deg: 68.6000739954248
    alpha_midstroke_deg: 24.64520968631942
    flip_phase_deg: -19.73905112462806
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.05715012898600581, 0.1064119528117831]
    - [0.05715012898600581, -0.1064119528117831]
    - [0.00278769152834564, 0.0]
    - [2.6452929354272967e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.166910845495341e-05}
  stable: true
  collocation_multipliers:
  - [0.05715012898600581, 0.1064119528117831]
  - [0.05715012898600581, -0.1064119528117831]
  - [0.00278769152834564, 0.0]
  - [2.6452929354272967e-07, 0.0]
  arclength: 16.005538329453845
  newton_iterations: 5
- parameter: 10.857843647621104
  frequency_hz: 10.8578436476
  initial_state: [0.61775748426597, -1.141999947097695, 69.0518661202709, 12.156232301491464]
  metrics:
    stroke_amplitude_deg: 71.81508589204267
    mean_lift_N: 0.041778556265731785
    mean_lift_gf: 4.260227117897731
    mean_drag_N: 0.024894109031128993
    lift_to_drag: 1.6782507143955034
    lift_coefficient: 1.3036093407738223
    aero_power_W: 0.16084933558695305
    damping_power_W: 0.0023711063537898702
    input_power_W: 0.16322876061017816
    rotation_amplitude_deg: 68.61631956395829
    alpha_midstroke_deg: 24.64808008154489
    flip_phase_deg: -19.790207693762405
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.25262740449348375, 0.0]
    - [0.1053601677933564, 0.0]
    - [0.04431522924200955, 0.0]
    - [8.878823524685772e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.0963257970837725e-05}
  stable: true
  collocation_multipliers:
  - [0.25262740449348375, 0.0]
  - [0.1053601677933564, 0.0]
  - [0.04431522924200955, 0.0]
  - [8.878823524685772e-09, 0.0]
  arclength: 16.181969610478017
  newton_iterations: 4
- parameter: 10.89365478109824
  frequency_hz: 10.8936547811
  initial_state: [0.6073026732948364, -1.1430394066153855, 69.92408090436359, 0.8107920396396188]
  metrics:
    stroke_amplitude_deg: 71.8941602887076
    mean_lift_N: 0.042116891876055815
    mean_lift_gf: 4.294727748625251
    mean_drag_N: 0.025070711043802027
    lift_to_drag: 1.6799241075560933
    lift_coefficient: 1.3026700760844425
    aero_power_W: 0.1628637381957807
    damping_power_W: 0.002391143812496231
    input_power_W: 0.165266960922825
    rotation_amplitude_deg: 68.63909612767641
    alpha_midstroke_deg: 24.623572703094165
    flip_phase_deg: -19.857942986751205
    flip_duration: 0.151
    floquet_multipliers:
    - [0.06419401807762304, 0.10573034686976247]
    - [0.06419401807762304, -0.10573034686976247]
    - [0.0037172333886096014, 0.0]
    - [1.889847605931889e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.3087291498667e-05}
  stable: true
  collocation_multipliers:
  - [0.06419401807762304, 0.10573034686976247]
  - [0.06419401807762304, -0.10573034686976247]
  - [0.0037172333886096014, 0.0]
  - [1.889847605931889e-07, 0.0]
  arclength: 16.41133027580944
  newton_iterations: 6
- parameter: 10.928372048199082
  frequency_hz: 10.9283720482
  initial_state: [0.596760132312796, -1.1422079000954828, 70.77896175588694, -11.948008397416244]
  metrics:
    stroke_amplitude_deg: 71.95855036364334
    mean_lift_N: 0.0424379713209429
    mean_lift_gf: 4.3274687401857825
    mean_drag_N: 0.02524433772872869
    lift_to_drag: 1.6810887168827338
    lift_coefficient: 1.3019413816334415
    aero_power_W: 0.16481227019634737
    damping_power_W: 0.0024108617359647625
    input_power_W: 0.1672238535307191
    rotation_amplitude_deg: 68.6586943303656
    alpha_midstroke_deg: 24.61220190287142
    flip_phase_deg: -19.916105791134733
    flip_duration: 0.151
    floquet_multipliers:
    - [0.12625035331083256, 0.07091809653372326]
    - [0.12625035331083256, -0.07091809653372326]
    - [0.019125199701223766, 0.0]
    - [2.553377141010737e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.315164324642228e-06}
  stable: true
  collocation_multipliers:
  - [0.12625035331083256, 0.07091809653372326]
  - [0.12625035331083256, -0.07091809653372326]
  - [0.019125199701223766, 0.0]
  - [2.553377141010737e-08, 0.0]
  arclength: 16.640690941140864
  newton_iterations: 5
- parameter: 10.9746362514534
  frequency_hz: 10.9746362515
  initial_state: [0.58301032224888, -1.1389619800155177, 71.76846086371175, -22.62833696387678]
  metrics:
    stroke_amplitude_deg: 72.05021001180364
    mean_lift_N: 0.04286359464146902
    mean_lift_gf: 4.370870240241981
    mean_drag_N: 0.025461377161807908
    lift_to_drag: 1.6834751069853542
    lift_coefficient: 1.3006198829131523
    aero_power_W: 0.1673521894055523
    damping_power_W: 0.0024362479081131427
    input_power_W: 0.16980768911237082
    rotation_amplitude_deg: 68.68531954049982
    alpha_midstroke_deg: 24.671513281384712
    flip_phase_deg: -20.006497193672644
    flip_duration: 0.151
    floquet_multipliers:
    - [0.1446126930774517, 0.03430374980389635]
    - [0.1446126930774517, -0.03430374980389635]
    - [0.0471362632762145, 0.0]
    - [1.0250033481741889e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011337412814467769}
  stable: true
  collocation_multipliers:
  - [0.1446126930774517, 0.03430374980389635]
  - [0.1446126930774517, -0.03430374980389635]
  - [0.0471362632762145, 0.0]
  - [1.0250033481741889e-08, 0.0]
  arclength: 16.938859806071715
  newton_iterations: 5
- parameter: 11.002516068626221
  frequency_hz: 11.0025160686
  initial_state: [0.5743175855359807, -1.1359775037468067, 72.26626842605222, -24.704014016470854]
  metrics:
    stroke_amplitude_deg: 72.0932309501314
    mean_lift_N: 0.04311308429243715
    mean_lift_gf: 4.396311104448221
    mean_drag_N: 0.025595286696016368
    lift_to_drag: 1.6844149786041365
    lift_coefficient: 1.300015895516429
    aero_power_W: 0.1688794487470613
    damping_power_W: 0.0024518319016594353
    input_power_W: 0.17134714792947706
    rotation_amplitude_deg: 68.70040060468202
    alpha_midstroke_deg: 24.62841784338011
    flip_phase_deg: -20.053367694454618
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.022604474713600768, 0.1183949712301714]
    - [0.022604474713600768, -0.1183949712301714]
    - [0.0011173056295317543, 0.0]
    - [6.708095070362176e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.260312148797575e-05}
  stable: true
  collocation_multipliers:
  - [0.022604474713600768, 0.1183949712301714]
  - [0.022604474713600768, -0.1183949712301714]
  - [0.0011173056295317543, 0.0]
  - [6.708095070362176e-07, 0.0]
  arclength: 17.132669568276768
  newton_iterations: 5
- parameter: 11.023274172082528
  frequency_hz: 11.0232741721
  initial_state: [0.5674434868994567, -1.1333997072727362, 72.5688084980597, -23.07076083375965]
  metrics:
    stroke_amplitude_deg: 72.11363811279551
    mean_lift_N: 0.04329324487003636
    mean_lift_gf: 4.41468237063996
    mean_drag_N: 0.025701528469817433
    lift_to_drag: 1.6844618762996038
    lift_coefficient: 1.299800434907916
    aero_power_W: 0.17003161486927476
    damping_power_W: 0.00246414189116002
    input_power_W: 0.17248137892831664
    rotation_amplitude_deg: 68.71574416866335
    alpha_midstroke_deg: 24.68171340397446
    flip_phase_deg: -20.078955861907406
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.04975153855372841, 0.12024767077024065]
    - [0.04975153855372841, -0.12024767077024065]
    - [0.0004151448730078667, 0.0]
    - [1.5484524836215574e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.335874984000255e-05}
  stable: true
  collocation_multipliers:
  - [0.04975153855372841, 0.12024767077024065]
  - [0.04975153855372841, -0.12024767077024065]
  - [0.0004151448730078667, 0.0]
  - [1.5484524836215574e-06, 0.0]
  arclength: 17.25864591371005
  newton_iterations: 5
- parameter: 11.049448696222138
  frequency_hz: 11.0494486962
  initial_state: [0.5595912552271831, -1.1312247634076718, 72.94739790031392, -20.62182900340118]
  metrics:
    stroke_amplitude_deg: 72.15919953223116
    mean_lift_N: 0.04352641445108561
    mean_lift_gf: 4.438459050856879
    mean_drag_N: 0.025816318369840996
    lift_to_drag: 1.686003938576068
    lift_coefficient: 1.2989751139467551
    aero_power_W: 0.17141878719232334
    damping_power_W: 0.002477843616900443
    input_power_W: 0.17390874622883057
    rotation_amplitude_deg: 68.7271078681637
    alpha_midstroke_deg: 24.66216129744283
    flip_phase_deg: -20.131894015100627
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.2389744749584175, 0.0]
    - [0.10440944057068231, 0.0]
    - [0.04904298158148723, 0.0]
    - [8.839928180853357e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.96653841138221e-05}
  stable: true
  collocation_multipliers:
  - [0.2389744749584175, 0.0]
  - [0.10440944057068231, 0.0]
  - [0.04904298158148723, 0.0]
  - [8.839928180853357e-09, 0.0]
  arclength: 17.42241516277332
  newton_iterations: 5
- parameter: 11.080298857974524
  frequency_hz: 11.080298858
  initial_state: [0.5497591191263279, -1.128612402487668, 73.37012681059396, -16.815677271038908]
  metrics:
    stroke_amplitude_deg: 72.19542667802385
    mean_lift_N: 0.04379227127655243
    mean_lift_gf: 4.465568902382814
    mean_drag_N: 0.025960189368459705
    lift_to_drag: 1.68690107206066
    lift_coefficient: 1.298337849491598
    aero_power_W: 0.17306920007013962
    damping_power_W: 0.0024949422336344312
    input_power_W: 0.1755698122728194
    rotation_amplitude_deg: 68.74320613679332
    alpha_midstroke_deg: 24.68537049293934
    flip_phase_deg: -20.1812074006806
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.12022088138230264, 0.0683555494076431]
    - [0.12022088138230264, -0.0683555494076431]
    - [0.024218940911317936, 0.0]
    - [2.283606070713593e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.2294669407820346e-05}
  stable: true
  collocation_multipliers:
  - [0.12022088138230264, 0.0683555494076431]
  - [0.12022088138230264, -0.0683555494076431]
  - [0.024218940911317936, 0.0]
  - [2.283606070713593e-08, 0.0]
  arclength: 17.63531518655557
  newton_iterations: 4
- parameter: 11.12087329086012
  frequency_hz: 11.1208732909
  initial_state: [0.5367484369538976, -1.126041901355335, 73.91520919797803, -11.321147319263405]
  metrics:
    stroke_amplitude_deg: 72.2370816432532
    mean_lift_N: 0.04413619136568553
    mean_lift_gf: 4.500638991468598
    mean_drag_N: 0.026145944143522004
    lift_to_drag: 1.6880702843779631
    lift_coefficient: 1.2975056436118488
    aero_power_W: 0.17521084199255305
    damping_power_W: 0.0025172822227797764
    input_power_W: 0.177726917790078
    rotation_amplitude_deg: 68.76619673345155
    alpha_midstroke_deg: 24.60590991012122
    flip_phase_deg: -20.24531475855095
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.11896319936711157, 0.07289361928427468]
    - [0.11896319936711157, -0.07289361928427468]
    - [0.022721452056805067, 0.0]
    - [2.4713470359939165e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.788084043970819e-06}
  stable: true
  collocation_multipliers:
  - [0.11896319936711157, 0.07289361928427468]
  - [0.11896319936711157, -0.07289361928427468]
  - [0.022721452056805067, 0.0]
  - [2.4713470359939165e-08, 0.0]
  arclength: 17.912085217472494
  newton_iterations: 5
- parameter: 11.14627824866674
  frequency_hz: 11.1462782487
  initial_state: [0.5287647897900096, -1.1250468231961503, 74.25724419501479, -7.882968460292256]
  metrics:
    stroke_amplitude_deg: 72.26585398373506
    mean_lift_N: 0.04435052628767795
    mean_lift_gf: 4.522495070964902
    mean_drag_N: 0.026255172234905737
    lift_to_drag: 1.6892110206275774
    lift_coefficient: 1.296836752259728
    aero_power_W: 0.17652415386493656
    damping_power_W: 0.002530786587220361
    input_power_W: 0.17906662359056655
    rotation_amplitude_deg: 68.78069937025549
    alpha_midstroke_deg: 24.59884729868671
    flip_phase_deg: -20.291055968576284
    flip_duration: 0.1505
    floquet_multipliers:
    - [0.09029581694062057, 0.10218185945969914]
    - [0.09029581694062057, -0.10218185945969914]
    - [0.015826507349419417, 0.0]
    - [3.760182516126736e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.524464568195857e-05}
  stable: true
  collocation_multipliers:
  - [0.09029581694062057, 0.10218185945969914]
  - [0.09029581694062057, -0.10218185945969914]
  - [0.015826507349419417, 0.0]
  - [3.760182516126736e-08, 0.0]
  arclength: 18.091985737568496
  newton_iterations: 4
- parameter: 11.180831932980947
  frequency_hz: 11.180831933
  initial_state: [0.5173737950109761, -1.1242075385823478, 74.69339064329473, -2.088281959377731]
  metrics:
    stroke_amplitude_deg: 72.2837568016884
    mean_lift_N: 0.04463119991474732
    mean_lift_gf: 4.551115815772698
    mean_drag_N: 0.026412750443787086
    lift_to_drag: 1.6897596488383002
    lift_coefficient: 1.2963475864333955
    aero_power_W: 0.1782975378335108
    damping_power_W: 0.00254933107570518
    input_power_W: 0.18084481999266916
    rotation_amplitude_deg: 68.79700092590278
    alpha_midstroke_deg: 24.617614005043688
    flip_phase_deg: -20.33387444176058
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.04777833849531717, 0.11377787302922074]
    - [0.04777833849531717, -0.11377787302922074]
    - [0.00016656805697913422, 0.0]
    - [4.3670480731287686e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.132969441368692e-05}
  stable: true
  collocation_multipliers:
  - [0.04777833849531717, 0.11377787302922074]
  - [0.04777833849531717, -0.11377787302922074]
  - [0.00016656805697913422, 0.0]
  - [4.3670480731287686e-06, 0.0]
  arclength: 18.325856413693298
  newton_iterations: 5
- parameter: 11.20480240423738
  frequency_hz: 11.2048024042
  initial_state: [0.509858672916827, -1.1242083115534067, 75.00756049500015, 1.5220916913792264]
  metrics:
    stroke_amplitude_deg: 72.30680661628574
    mean_lift_N: 0.044828683512520326
    mean_lift_gf: 4.571253538417332
    mean_drag_N: 0.026511620740127355
    lift_to_drag: 1.6909069404673815
    lift_coefficient: 1.2956920337818643
    aero_power_W: 0.17950188325143893
    damping_power_W: 0.00256166546868182
    input_power_W: 0.18207986768105178
    rotation_amplitude_deg: 68.80864024148602
    alpha_midstroke_deg: 24.6697264738375
    flip_phase_deg: -20.3762138329135
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.07733282634364017, 0.10293471258140686]
    - [0.07733282634364017, -0.10293471258140686]
    - [0.000930269456019227, 0.0]
    - [7.026912943323699e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.962528992835328e-05}
  stable: true
  collocation_multipliers:
  - [0.07733282634364017, 0.10293471258140686]
  - [0.07733282634364017, -0.10293471258140686]
  - [0.000930269456019227, 0.0]
  - [7.026912943323699e-07, 0.0]
  arclength: 18.47787235317442
  newton_iterations: 5
- parameter: 11.234096070504865
  frequency_hz: 11.2340960705
  initial_state: [0.500172510377981, -1.124820406506434, 75.36957071344288, 6.878384442834864]
  metrics:
    stroke_amplitude_deg: 72.3175193195365
    mean_lift_N: 0.045059962930030784
    mean_lift_gf: 4.594837475593682
    mean_drag_N: 0.026639077630117157
    lift_to_drag: 1.6914986155184162
    lift_coefficient: 1.2952097161973375
    aero_power_W: 0.18096873216411002
    damping_power_W: 0.0025771895056417374
    input_power_W: 0.18355713287353942
    rotation_amplitude_deg: 68.82557340511457
    alpha_midstroke_deg: 24.582555389864186
    flip_phase_deg: -20.415512282082293
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.12949100221827448, 0.06050473384468581]
    - [0.12949100221827448, -0.06050473384468581]
    - [0.008441461472178955, 0.0]
    - [6.498258793811321e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.107746188965227e-05}
  stable: true
  collocation_multipliers:
  - [0.12949100221827448, 0.06050473384468581]
  - [0.12949100221827448, -0.06050473384468581]
  - [0.008441461472178955, 0.0]
  - [6.498258793811321e-08, 0.0]
  arclength: 18.675493074499876
  newton_iterations: 5
- parameter: 11.271006941378886
  frequency_hz: 11.2710069414
  initial_state: [0.48782174251416205, -1.1267484248774657, 75.81135335239117, 14.293010192348682]
  metrics:
    stroke_amplitude_deg: 72.32114647070848
    mean_lift_N: 0.04534437928894389
    mean_lift_gf: 4.623839872835666
    mean_drag_N: 0.026799553039980672
    lift_to_drag: 1.6919826693115845
    lift_coefficient: 1.2947323328595137
    aero_power_W: 0.18278260321039913
    damping_power_W: 0.0025963462705470126
    input_power_W: 0.18538050211449947
    rotation_amplitude_deg: 68.84120166586223
    alpha_midstroke_deg: 24.658298168819307
    flip_phase_deg: -20.457337472911234
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.1345045133773451, 0.050691133592709534]
    - [0.1345045133773451, -0.050691133592709534]
    - [0.017201366635270998, 0.0]
    - [3.172933077163881e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.375387571050989e-06}
  stable: true
  collocation_multipliers:
  - [0.1345045133773451, 0.050691133592709534]
  - [0.1345045133773451, -0.050691133592709534]
  - [0.017201366635270998, 0.0]
  - [3.172933077163881e-08, 0.0]
  arclength: 18.93240001222297
  newton_iterations: 5
- parameter: 11.320557248383164
  frequency_hz: 11.3205572484
  initial_state: [0.4712055272206859, -1.1313661702584858, 76.40218146704036, 24.655268141087788]
  metrics:
    stroke_amplitude_deg: 72.32291731563355
    mean_lift_N: 0.04571769468526214
    mean_lift_gf: 4.6619074490536665
    mean_drag_N: 0.027007049938037278
    lift_to_drag: 1.692805944749723
    lift_coefficient: 1.293925915697543
    aero_power_W: 0.1851833595956156
    damping_power_W: 0.002622431939502682
    input_power_W: 0.18779564753039985
    rotation_amplitude_deg: 68.86713555305205
    alpha_midstroke_deg: 24.599732911444562
    flip_phase_deg: -20.522106800526494
    flip_duration: 0.151
    floquet_multipliers:
    - [0.11170008093915387, 0.07483043196539725]
    - [0.11170008093915387, -0.07483043196539725]
    - [0.033589458723329246, 0.0]
    - [1.812922903296591e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.401618648695762e-05}
  stable: true
  collocation_multipliers:
  - [0.11170008093915387, 0.07483043196539725]
  - [0.11170008093915387, -0.07483043196539725]
  - [0.033589458723329246, 0.0]
  - [1.812922903296591e-08, 0.0]
  arclength: 19.266379031262996
  newton_iterations: 6
- parameter: 11.370304434215111
  frequency_hz: 11.3703044342
  initial_state: [0.4545006249279885, -1.1384080485013393, 77.04443010129734, 32.45952200019785]
  metrics:
    stroke_amplitude_deg: 72.31339434311556
    mean_lift_N: 0.04608115735561094
    mean_lift_gf: 4.698970326830359
    mean_drag_N: 0.027209214058441664
    lift_to_drag: 1.6935864908348668
    lift_coefficient: 1.293165973030742
    aero_power_W: 0.18751462019812318
    damping_power_W: 0.002647569134756061
    input_power_W: 0.19015143140194327
    rotation_amplitude_deg: 68.88973116468723
    alpha_midstroke_deg: 24.635035659239286
    flip_phase_deg: -20.581325969880115
    flip_duration: 0.151
    floquet_multipliers:
    - [0.21073386159676386, 0.0]
    - [0.10891039414530213, 0.0]
    - [0.02175493154837279, 0.0]
    - [2.2553897804367125e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.6575597967665854e-05}
  stable: true
  collocation_multipliers:
  - [0.21073386159676386, 0.0]
  - [0.10891039414530213, 0.0]
  - [0.02175493154837279, 0.0]
  - [2.2553897804367125e-08, 0.0]
  arclength: 19.600358050303022
  newton_iterations: 6
- parameter: 11.421103105509673
  frequency_hz: 11.4211031055
  initial_state: [0.4372863773898414, -1.1453471947132186, 78.06578416224835, 19.73547926816306]
  metrics:
    stroke_amplitude_deg: 72.28924710973942
    mean_lift_N: 0.04643989663822749
    mean_lift_gf: 4.735551553101976
    mean_drag_N: 0.02741020100386978
    lift_to_drag: 1.694255968121908
    lift_coefficient: 1.2925290357532617
    aero_power_W: 0.18981781191200972
    damping_power_W: 0.002672504981374607
    input_power_W: 0.19247939534999658
    rotation_amplitude_deg: 68.91265667682251
    alpha_midstroke_deg: 24.59656218926841
    flip_phase_deg: -20.63298207539314
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.33406228683724204, 0.0]
    - [0.14300618771318305, 0.0]
    - [0.08418521247105192, 0.0]
    - [2.8104433168045334e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.674136375939675e-05}
  stable: true
  collocation_multipliers:
  - [0.33406228683724204, 0.0]
  - [0.14300618771318305, 0.0]
  - [0.08418521247105192, 0.0]
  - [2.8104433168045334e-09, 0.0]
  arclength: 19.934337069343048
  newton_iterations: 6
- parameter: 11.478068678335843
  frequency_hz: 11.4780686783
  initial_state: [0.4178415200542058, -1.1466806137650445, 79.43149047283534, -11.218571949480573]
  metrics:
    stroke_amplitude_deg: 72.2580468352229
    mean_lift_N: 0.04682984596603849
    mean_lift_gf: 4.775315318282847
    mean_drag_N: 0.027623685998481168
    lift_to_drag: 1.6952786810787428
    lift_coefficient: 1.2915916420133546
    aero_power_W: 0.19232659590546727
    damping_power_W: 0.002700152120727436
    input_power_W: 0.19503413079516332
    rotation_amplitude_deg: 68.9338849669801
    alpha_midstroke_deg: 24.576418029183454
    flip_phase_deg: -20.70078338486419
    flip_duration: 0.15150000000000002
    floquet_multipliers:
    - [0.26747712021066605, 0.0]
    - [0.09575247465152392, 0.0]
    - [0.023533813589546686, 0.0]
    - [2.033862260184097e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.785372815780912e-05}
  stable: true
  collocation_multipliers:
  - [0.26747712021066605, 0.0]
  - [0.09575247465152392, 0.0]
  - [0.023533813589546686, 0.0]
  - [2.033862260184097e-08, 0.0]
  arclength: 20.268316088383074
  newton_iterations: 7
- parameter: 11.506617535959153
  frequency_hz: 11.506617536
  initial_state: [0.4078778445973076, -1.1440364949683377, 80.06090338619447, -26.33379232475112]
  metrics:
    stroke_amplitude_deg: 72.23054340965457
    mean_lift_N: 0.04701690081794352
    mean_lift_gf: 4.794389604803222
    mean_drag_N: 0.027730617847624095
    lift_to_drag: 1.695486955115637
    lift_coefficient: 1.2913068339589973
    aero_power_W: 0.19354114510260412
    damping_power_W: 0.0027136346980513744
    input_power_W: 0.19626335986664933
    rotation_amplitude_deg: 68.9439946690387
    alpha_midstroke_deg: 24.583297083929526
    flip_phase_deg: -20.72502523867898
    flip_duration: 0.15175000000000002
    floquet_multipliers:
    - [0.21678241513615787, 0.0]
    - [0.10373764083651837, 0.0]
    - [0.055261192745025785, 0.0]
    - [1.0019940575923413e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.371710542238666e-05}
  stable: true
  collocation_multipliers:
  - [0.21678241513615787, 0.0]
  - [0.10373764083651837, 0.0]
  - [0.055261192745025785, 0.0]
  - [1.0019940575923413e-08, 0.0]
  arclength: 20.468703499807088
  newton_iterations: 4
- parameter: 11.543957443910244
  frequency_hz: 11.5439574439
  initial_state: [0.3945594703727506, -1.138009820438749, 80.67160531517715, -36.4967412302548]
  metrics:
    stroke_amplitude_deg: 72.18557739410095
    mean_lift_N: 0.04725175089375165
    mean_lift_gf: 4.818337647795287
    mean_drag_N: 0.02786963782647986
    lift_to_drag: 1.6954562232902866
    lift_coefficient: 1.2909819597493886
    aero_power_W: 0.19510787192591622
    damping_power_W: 0.0027317725999827435
    input_power_W: 0.19783499799234777
    rotation_amplitude_deg: 68.96032850326989
    alpha_midstroke_deg: 24.602054593310772
    flip_phase_deg: -20.75609665481185
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.12567190221362756, 0.05753243176295959]
    - [0.12567190221362756, -0.05753243176295959]
    - [0.02091816198615383, 0.0]
    - [3.158344782813968e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.348691383398291e-05}
  stable: true
  collocation_multipliers:
  - [0.12567190221362756, 0.05753243176295959]
  - [0.12567190221362756, -0.05753243176295959]
  - [0.02091816198615383, 0.0]
  - [3.158344782813968e-08, 0.0]
  arclength: 20.729207134658306
  newton_iterations: 5
- parameter: 11.56749383675935
  frequency_hz: 11.5674938368
  initial_state: [0.38622471079606197, -1.1339026092375417, 80.90418147792877, -35.294647797226204]
  metrics:
    stroke_amplitude_deg: 72.15764683571824
    mean_lift_N: 0.04739800566691225
    mean_lift_gf: 4.833251484137014
    mean_drag_N: 0.027954071334774365
    lift_to_drag: 1.695567171567956
    lift_coefficient: 1.2907120438652409
    aero_power_W: 0.1960783200657955
    damping_power_W: 0.0027431244087300936
    input_power_W: 0.19881245147552365
    rotation_amplitude_deg: 68.97190611518808
    alpha_midstroke_deg: 24.604232452723792
    flip_phase_deg: -20.777914783674667
    flip_duration: 0.15225
    floquet_multipliers:
    - [0.107138971407968, 0.061696968324973116]
    - [0.107138971407968, -0.061696968324973116]
    - [0.024440504619376024, 0.0]
    - [2.982356465124066e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.523358036787599e-05}
  stable: true
  collocation_multipliers:
  - [0.107138971407968, 0.061696968324973116]
  - [0.107138971407968, -0.061696968324973116]
  - [0.024440504619376024, 0.0]
  - [2.982356465124066e-08, 0.0]
  arclength: 20.898534497311598
  newton_iterations: 4
- parameter: 11.598557312036352
  frequency_hz: 11.598557312
  initial_state: [0.3751276611262292, -1.1288872506546404, 81.13485340917335, -30.111112412459974]
  metrics:
    stroke_amplitude_deg: 72.11367214908744
    mean_lift_N: 0.04758410704492371
    mean_lift_gf: 4.8522285433785965
    mean_drag_N: 0.02806455236000529
    lift_to_drag: 1.6955234644232446
    lift_coefficient: 1.2904207179222051
    aero_power_W: 0.19732198353707117
    damping_power_W: 0.002757676931821715
    input_power_W: 0.20006948339963712
    rotation_amplitude_deg: 68.98430350737307
    alpha_midstroke_deg: 24.583193126920875
    flip_phase_deg: -20.803127921173115
    flip_duration: 0.15225
    floquet_multipliers:
    - [0.09160190447814025, 0.07793040558668457]
    - [0.09160190447814025, -0.07793040558668457]
    - [0.005113881566308318, 0.0]
    - [1.7140932866141645e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.0867673984226156e-05}
  stable: true
  collocation_multipliers:
  - [0.09160190447814025, 0.07793040558668457]
  - [0.09160190447814025, -0.07793040558668457]
  - [0.005113881566308318, 0.0]
  - [1.7140932866141645e-07, 0.0]
  arclength: 21.118660068760878
  newton_iterations: 4
- parameter: 11.641154510288846
  frequency_hz: 11.6411545103
  initial_state: [0.3598775147170636, -1.1233079243245951, 81.43025714111255, -22.035954591831256]
  metrics:
    stroke_amplitude_deg: 72.04415195822952
    mean_lift_N: 0.047830432625112516
    mean_lift_gf: 4.877346762157568
    mean_drag_N: 0.028213365203532466
    lift_to_drag: 1.6953111505863145
    lift_coefficient: 1.2901116764831482
    aero_power_W: 0.19898205039282515
    damping_power_W: 0.002777581076699772
    input_power_W: 0.20173726971471007
    rotation_amplitude_deg: 69.00109051928087
    alpha_midstroke_deg: 24.617516434114997
    flip_phase_deg: -20.83240215926959
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.18198639832307648, 0.0]
    - [0.12071944047415309, 0.0]
    - [0.022929247105625127, 0.0]
    - [2.2047283448598247e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0001108459277082726}
  stable: true
  collocation_multipliers:
  - [0.18198639832307648, 0.0]
  - [0.12071944047415309, 0.0]
  - [0.022929247105625127, 0.0]
  - [2.2047283448598247e-08, 0.0]
  arclength: 21.404823311644943
  newton_iterations: 5
- parameter: 11.667837169967829
  frequency_hz: 11.66783717
  initial_state: [0.35071359650319844, -1.1209456524789934, 81.6272829796097, -17.03305925338426]
  metrics:
    stroke_amplitude_deg: 72.00921098255617
    mean_lift_N: 0.047988181350478415
    mean_lift_gf: 4.893432655440789
    mean_drag_N: 0.028296393869559226
    lift_to_drag: 1.6959115557867348
    lift_coefficient: 1.2897039754447899
    aero_power_W: 0.19998295338539523
    damping_power_W: 0.002789011358312024
    input_power_W: 0.20277890107701918
    rotation_amplitude_deg: 69.00815451350267
    alpha_midstroke_deg: 24.662326197536814
    flip_phase_deg: -20.859062647157646
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.29269797162107336, 0.0]
    - [0.09208204788688737, 0.0]
    - [0.022351842434547044, 0.0]
    - [2.2787009755320068e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.420638574862023e-05}
  stable: true
  collocation_multipliers:
  - [0.29269797162107336, 0.0]
  - [0.09208204788688737, 0.0]
  - [0.022351842434547044, 0.0]
  - [2.2787009755320068e-08, 0.0]
  arclength: 21.590829419519586
  newton_iterations: 4
- parameter: 11.703060525230077
  frequency_hz: 11.7030605252
  initial_state: [0.33829497445195605, -1.1187609259629148, 81.87384538180255, -9.76000793572535]
  metrics:
    stroke_amplitude_deg: 71.95252363402726
    mean_lift_N: 0.048184532533376956
    mean_lift_gf: 4.913454903904693
    mean_drag_N: 0.028408588983171584
    lift_to_drag: 1.6961255119682312
    lift_coefficient: 1.2892265994482983
    aero_power_W: 0.2012929702129359
    damping_power_W: 0.0028050818903854126
    input_power_W: 0.20411639805616683
    rotation_amplitude_deg: 69.02016820072795
    alpha_midstroke_deg: 24.616180255158387
    flip_phase_deg: -20.893340290705268
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.11765636871833582, 0.05858870049038528]
    - [0.11765636871833582, -0.05858870049038528]
    - [0.0067844407901231155, 0.0]
    - [1.1741287673226384e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.987985786648131e-05}
  stable: true
  collocation_multipliers:
  - [0.11765636871833582, 0.05858870049038528]
  - [0.11765636871833582, -0.05858870049038528]
  - [0.0067844407901231155, 0.0]
  - [1.1741287673226384e-07, 0.0]
  arclength: 21.83263735975662
  newton_iterations: 4
- parameter: 11.749329991774223
  frequency_hz: 11.7493299918
  initial_state: [0.3214243288294541, -1.117750175310005, 82.14297472758878, 1.7637989202921343]
  metrics:
    stroke_amplitude_deg: 71.8481115947605
    mean_lift_N: 0.04841718908310917
    mean_lift_gf: 4.937179269486437
    mean_drag_N: 0.028560590142053303
    lift_to_drag: 1.6952447005574487
    lift_coefficient: 1.289006847746777
    aero_power_W: 0.20294293829381949
    damping_power_W: 0.0028266718334764114
    input_power_W: 0.20576022896971707
    rotation_amplitude_deg: 69.0375032542837
    alpha_midstroke_deg: 24.581003699273808
    flip_phase_deg: -20.919784625239895
    flip_duration: 0.15325
    floquet_multipliers:
    - [0.15720887341145465, 0.0]
    - [0.1301729137440037, 0.0]
    - [0.010805406204604821, 0.0]
    - [6.576550994185962e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.559266689095724e-05}
  stable: true
  collocation_multipliers:
  - [0.15720887341145465, 0.0]
  - [0.1301729137440037, 0.0]
  - [0.010805406204604821, 0.0]
  - [6.576550994185962e-08, 0.0]
  arclength: 22.146987682064765
  newton_iterations: 5
- parameter: 11.777915519129202
  frequency_hz: 11.7779155191
  initial_state: [0.31119253122541407, -1.118518053394799, 82.3121408910636, 9.133602788227138]
  metrics:
    stroke_amplitude_deg: 71.78558780315885
    mean_lift_N: 0.048559299675282566
    mean_lift_gf: 4.951670516973948
    mean_drag_N: 0.028647814899580158
    lift_to_drag: 1.6950437527433975
    lift_coefficient: 1.2887645882739394
    aero_power_W: 0.20392655124999276
    damping_power_W: 0.0028395867844526607
    input_power_W: 0.20675557550114082
    rotation_amplitude_deg: 69.0459198732969
    alpha_midstroke_deg: 24.617274032956125
    flip_phase_deg: -20.940287811411835
    flip_duration: 0.15325
    floquet_multipliers:
    - [0.22697015750115473, 0.0]
    - [0.10281205361144133, 0.0]
    - [0.017037573490859974, 0.0]
    - [3.740677347493234e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.108705426201322e-05}
  stable: true
  collocation_multipliers:
  - [0.22697015750115473, 0.0]
  - [0.10281205361144133, 0.0]
  - [0.017037573490859974, 0.0]
  - [3.740677347493234e-08, 0.0]
  arclength: 22.35131539156506
  newton_iterations: 4
- parameter: 11.81655090492248
  frequency_hz: 11.8165509049
  initial_state: [0.29754026712754017, -1.1212347460138998, 82.54154169541012, 19.457172979781856]
  metrics:
    stroke_amplitude_deg: 71.70219580062403
    mean_lift_N: 0.04874802927441882
    mean_lift_gf: 4.970915580184754
    mean_drag_N: 0.02875819990391216
    lift_to_drag: 1.695100160555853
    lift_coefficient: 1.2883185576708867
    aero_power_W: 0.20521435265294724
    damping_power_W: 0.002856659198140354
    input_power_W: 0.208074907304859
    rotation_amplitude_deg: 69.0593929210017
    alpha_midstroke_deg: 24.66448203708577
    flip_phase_deg: -20.973735381076104
    flip_duration: 0.15375000000000003
    floquet_multipliers:
    - [0.04757058801635168, 0.0699320564890752]
    - [0.04757058801635168, -0.0699320564890752]
    - [0.002526429403946185, 0.0]
    - [8.492789050598866e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.872140096979835e-05}
  stable: true
  collocation_multipliers:
  - [0.04757058801635168, 0.0699320564890752]
  - [0.04757058801635168, -0.0699320564890752]
  - [0.002526429403946185, 0.0]
  - [8.492789050598866e-07, 0.0]
  arclength: 22.61694141391544
  newton_iterations: 4
- parameter: 11.843907277025563
  frequency_hz: 11.843907277
  initial_state: [0.28754744411312183, -1.1246353702480127, 82.68041590315808, 27.842664816614366]
  metrics:
    stroke_amplitude_deg: 71.62896904799271
    mean_lift_N: 0.04886691743323883
    mean_lift_gf: 4.98303879849274
    mean_drag_N: 0.028838847346050404
    lift_to_drag: 1.6944823365116688
    lift_coefficient: 1.2881312521304398
    aero_power_W: 0.2061008671106329
    damping_power_W: 0.0028696062647667747
    input_power_W: 0.20895616420054725
    rotation_amplitude_deg: 69.06935927634852
    alpha_midstroke_deg: 24.608915162563118
    flip_phase_deg: -20.993004974478392
    flip_duration: 0.15375000000000003
    floquet_multipliers:
    - [0.05645069787344621, 0.07244332537918123]
    - [0.05645069787344621, -0.07244332537918123]
    - [0.00013996382938014735, 0.0]
    - [1.2805100757991543e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.847931434417392e-05}
  stable: true
  collocation_multipliers:
  - [0.05645069787344621, 0.07244332537918123]
  - [0.05645069787344621, -0.07244332537918123]
  - [0.00013996382938014735, 0.0]
  - [1.2805100757991543e-05, 0.0]
  arclength: 22.78959832844319
  newton_iterations: 5
- parameter: 11.880756399090599
  frequency_hz: 11.8807563991
  initial_state: [0.27459388330417467, -1.1304665454636411, 82.89876911504233, 38.43591781466483]
  metrics:
    stroke_amplitude_deg: 71.54613789065098
    mean_lift_N: 0.04903513727494794
    mean_lift_gf: 5.000192448486276
    mean_drag_N: 0.028934301184783625
    lift_to_drag: 1.6947061192801582
    lift_coefficient: 1.2875360376683247
    aero_power_W: 0.2072583188550709
    damping_power_W: 0.002885696558948825
    input_power_W: 0.21015809114335227
    rotation_amplitude_deg: 69.07880905557329
    alpha_midstroke_deg: 24.612381783165457
    flip_phase_deg: -21.033555976611556
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.13027990371199105, 0.03720287000289141]
    - [0.13027990371199105, -0.03720287000289141]
    - [0.0034193355624453758, 0.0]
    - [2.6055921893192044e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.697686135215132e-05}
  stable: true
  collocation_multipliers:
  - [0.13027990371199105, 0.03720287000289141]
  - [0.13027990371199105, -0.03720287000289141]
  - [0.0034193355624453758, 0.0]
  - [2.6055921893192044e-07, 0.0]
  arclength: 23.014052317329263
  newton_iterations: 5
- parameter: 11.922034970610886
  frequency_hz: 11.9220349706
  initial_state: [0.2596963643240094, -1.1399546728673695, 83.19196104071295, 47.7338286203474]
  metrics:
    stroke_amplitude_deg: 71.43285417877352
    mean_lift_N: 0.0492000600888737
    mean_lift_gf: 5.01700989521128
    mean_drag_N: 0.029041215861318432
    lift_to_drag: 1.6941460138521929
    lift_coefficient: 1.2870084998978815
    aero_power_W: 0.20850467803177136
    damping_power_W: 0.0029050966539127766
    input_power_W: 0.2114165972865099
    rotation_amplitude_deg: 69.0942092175124
    alpha_midstroke_deg: 24.576616308389713
    flip_phase_deg: -21.07622984488841
    flip_duration: 0.15375000000000003
    floquet_multipliers:
    - [0.09175921836291581, 0.05886255353543453]
    - [0.09175921836291581, -0.05886255353543453]
    - [2.2285075405846278e-05, 2.9054738403014755e-05]
    - [2.2285075405846278e-05, -2.9054738403014755e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.2270885603773564e-05}
  stable: true
  collocation_multipliers:
  - [0.09175921836291581, 0.05886255353543453]
  - [0.09175921836291581, -0.05886255353543453]
  - [2.2285075405846278e-05, 2.9054738403014755e-05]
  - [2.2285075405846278e-05, -2.9054738403014755e-05]
  arclength: 23.30584250288116
  newton_iterations: 5
- parameter: 11.948102117773267
  frequency_hz: 11.9481021178
  initial_state: [0.25013072321712937, -1.1463651411477565, 83.61118368403262, 40.71167791822758]
  metrics:
    stroke_amplitude_deg: 71.35404613407081
    mean_lift_N: 0.049292952273332274
    mean_lift_gf: 5.0264822618664144
    mean_drag_N: 0.02910474988522126
    lift_to_drag: 1.6936394391886573
    lift_coefficient: 1.286655674877976
    aero_power_W: 0.20926167080767805
    damping_power_W: 0.00291804113055796
    input_power_W: 0.21217386080557774
    rotation_amplitude_deg: 69.10293037467055
    alpha_midstroke_deg: 24.615474770695215
    flip_phase_deg: -21.108158957493547
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.12363615385974636, 0.024225577967400713]
    - [0.12363615385974636, -0.024225577967400713]
    - [2.6655084740909278e-05, 1.9650547235104396e-05]
    - [2.6655084740909278e-05, -1.9650547235104396e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.7577066449446108e-05}
  stable: true
  collocation_multipliers:
  - [0.12363615385974636, 0.024225577967400713]
  - [0.12363615385974636, -0.024225577967400713]
  - [2.6655084740909278e-05, 1.9650547235104396e-05]
  - [2.6655084740909278e-05, -1.9650547235104396e-05]
  arclength: 23.49550612348989
  newton_iterations: 5
- parameter: 11.982011884547477
  frequency_hz: 11.9820118845
  initial_state: [0.23772908329699807, -1.1517525093773664, 84.39193236467008, 16.270426240106623]
  metrics:
    stroke_amplitude_deg: 71.25406299334198
    mean_lift_N: 0.04940951776352654
    mean_lift_gf: 5.038368633888896
    mean_drag_N: 0.02918019824906705
    lift_to_drag: 1.6932550403459394
    lift_coefficient: 1.286010242476889
    aero_power_W: 0.2102211018713201
    damping_power_W: 0.0029350285051067235
    input_power_W: 0.21314432866019822
    rotation_amplitude_deg: 69.11589091063536
    alpha_midstroke_deg: 24.63504251203822
    flip_phase_deg: -21.160272204333857
    flip_duration: 0.15325
    floquet_multipliers:
    - [0.16570063597272872, 0.0]
    - [0.11388746702315157, 0.0]
    - [0.0024642914119844127, 0.0]
    - [3.904773826245498e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.5369600039453554e-05}
  stable: true
  collocation_multipliers:
  - [0.16570063597272872, 0.0]
  - [0.11388746702315157, 0.0]
  - [0.0024642914119844127, 0.0]
  - [3.904773826245498e-07, 0.0]
  arclength: 23.74206883028124
  newton_iterations: 5
- parameter: 12.026862725908458
  frequency_hz: 12.0268627259
  initial_state: [0.22127714752818642, -1.1506172522463527, 85.4972120652265, -25.946296502735613]
  metrics:
    stroke_amplitude_deg: 71.12343952645789
    mean_lift_N: 0.04955363810194818
    mean_lift_gf: 5.053064818459737
    mean_drag_N: 0.02926650676752746
    lift_to_drag: 1.6931859512844298
    lift_coefficient: 1.2848662044687869
    aero_power_W: 0.21143449354621213
    damping_power_W: 0.002957673506626824
    input_power_W: 0.21439593147985708
    rotation_amplitude_deg: 69.1305730641342
    alpha_midstroke_deg: 24.620798218285966
    flip_phase_deg: -21.24828016239386
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.3723189708039132, 0.0]
    - [0.1002418022182746, 0.0]
    - [0.02437601285447032, 0.0]
    - [2.1041323673270947e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7558295029866806e-05}
  stable: true
  collocation_multipliers:
  - [0.3723189708039132, 0.0]
  - [0.1002418022182746, 0.0]
  - [0.02437601285447032, 0.0]
  - [2.1041323673270947e-08, 0.0]
  arclength: 24.062600349109996
  newton_iterations: 5
- parameter: 12.053602576102051
  frequency_hz: 12.0536025761
  initial_state: [0.2112841233536522, -1.1451698678926951, 86.01543178964656, -46.314022633879716]
  metrics:
    stroke_amplitude_deg: 71.04271557359468
    mean_lift_N: 0.049624748234359514
    mean_lift_gf: 5.060316033952422
    mean_drag_N: 0.02931015965582862
    lift_to_drag: 1.693090341952168
    lift_coefficient: 1.283920235965134
    aero_power_W: 0.21214250873052246
    damping_power_W: 0.0029727415790390564
    input_power_W: 0.21511825565097453
    rotation_amplitude_deg: 69.14186027008687
    alpha_midstroke_deg: 24.602926991814403
    flip_phase_deg: -21.321578673558854
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.33400848232930386, 0.0]
    - [0.09981159886143548, 0.0]
    - [0.04313588080766575, 0.0]
    - [1.3666622243524159e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3970647930023807e-05}
  stable: true
  collocation_multipliers:
  - [0.33400848232930386, 0.0]
  - [0.09981159886143548, 0.0]
  - [0.04313588080766575, 0.0]
  - [1.3666622243524159e-08, 0.0]
  arclength: 24.270945836348687
  newton_iterations: 6
- parameter: 12.07838699068728
  frequency_hz: 12.0783869907
  initial_state: [0.20185589661153447, -1.137690892317526, 86.27025274539292, -54.420786894766884]
  metrics:
    stroke_amplitude_deg: 70.96788791464122
    mean_lift_N: 0.049676673190098726
    mean_lift_gf: 5.065610905874965
    mean_drag_N: 0.02933805847068547
    lift_to_drag: 1.6932501937623297
    lift_coefficient: 1.2826950942575517
    aero_power_W: 0.21279237055459171
    damping_power_W: 0.002988681874287724
    input_power_W: 0.21578309380764554
    rotation_amplitude_deg: 69.1546185396531
    alpha_midstroke_deg: 24.671046486340405
    flip_phase_deg: -21.420044349740827
    flip_duration: 0.15150000000000002
    floquet_multipliers:
    - [0.267615706200528, 0.0]
    - [0.08566225116006514, 0.0]
    - [0.07099451821773213, 0.0]
    - [1.267296083775436e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.460327637736641e-06}
  stable: true
  collocation_multipliers:
  - [0.267615706200528, 0.0]
  - [0.08566225116006514, 0.0]
  - [0.07099451821773213, 0.0]
  - [1.267296083775436e-08, 0.0]
  arclength: 24.47929132358738
  newton_iterations: 5
- parameter: 12.106108303053668
  frequency_hz: 12.1061083031
  initial_state: [0.19096616434618824, -1.127784342469849, 86.25413786037143, -48.86963015932017]
  metrics:
    stroke_amplitude_deg: 70.89189477767925
    mean_lift_N: 0.04969516016255854
    mean_lift_gf: 5.06749605242958
    mean_drag_N: 0.0293307870774932
    lift_to_drag: 1.6943002596985137
    lift_coefficient: 1.2800424950546925
    aero_power_W: 0.21354950905072628
    damping_power_W: 0.003012836807049694
    input_power_W: 0.21656698396464014
    rotation_amplitude_deg: 69.17169892337989
    alpha_midstroke_deg: 24.645430843772814
    flip_phase_deg: -21.638030549090605
    flip_duration: 0.15000000000000002
    floquet_multipliers:
    - [0.9184762446529926, 0.0]
    - [0.13529201216461248, 0.0]
    - [0.10467242975333393, 0.0]
    - [1.6882589072903226e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.141650024048303e-05}
  stable: true
  collocation_multipliers:
  - [0.9184762446529926, 0.0]
  - [0.13529201216461248, 0.0]
  - [0.10467242975333393, 0.0]
  - [1.6882589072903226e-09, 0.0]
  arclength: 24.750140456997677
  newton_iterations: 5
- parameter: 12.282160239770363
  frequency_hz: 12.2821602398
  initial_state: [0.12663618267403748, -1.1018317907307067, 85.8571906691918, 4.019297950975003]
  metrics:
    stroke_amplitude_deg: 70.10721052378955
    mean_lift_N: 0.04977775131836464
    mean_lift_gf: 5.075918006491987
    mean_drag_N: 0.029402985282564766
    lift_to_drag: 1.6929488907332686
    lift_coefficient: 1.273717018979349
    aero_power_W: 0.216676656815665
    damping_power_W: 0.003103485147748905
    input_power_W: 0.2197691241201609
    rotation_amplitude_deg: 69.24389613843096
    alpha_midstroke_deg: 24.709346214384485
    flip_phase_deg: -22.412682410483086
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.19664697634896053, 0.0]
    - [0.12746083986401968, 0.0]
    - [0.08362233955896482, 0.0]
    - [1.4204771880715843e-08, 0.0]
    stable: true
    periodicity_residual: 0.001249989042958514
  verification: {status: verified, energy_balance_error: -5.013371781466747e-05}
  stable: true
  collocation_multipliers:
  - [0.3484421674944843, 0.0]
  - [0.22574271292495718, 0.0]
  - [0.11272239055033832, 0.0]
  - [3.3820304197577196e-09, 0.0]
  arclength: 24.92619239371437
  newton_iterations: 4
- parameter: 12.320475977819463
  frequency_hz: 12.3204759778
  initial_state: [0.11346745398361828, -1.1034996339297887, 85.81993659690683, 15.220466019358819]
  metrics:
    stroke_amplitude_deg: 69.9163554130718
    mean_lift_N: 0.049845920991267764
    mean_lift_gf: 5.082869378561258
    mean_drag_N: 0.029472603489195847
    lift_to_drag: 1.6912629048716523
    lift_coefficient: 1.2744701279235635
    aero_power_W: 0.2171277326209627
    damping_power_W: 0.003112025207783111
    input_power_W: 0.2202463987231189
    rotation_amplitude_deg: 69.24529939504309
    alpha_midstroke_deg: 24.663299697968778
    flip_phase_deg: -22.37942551774397
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.2581616980550549, 0.0]
    - [0.19920032439627125, 0.0]
    - [0.122145498159606, 0.0]
    - [5.099700606248092e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.0152113322214065e-05}
  stable: true
  collocation_multipliers:
  - [0.2581616980550549, 0.0]
  - [0.19920032439627125, 0.0]
  - [0.122145498159606, 0.0]
  - [5.099700606248092e-09, 0.0]
  arclength: 25.155059911446074
  newton_iterations: 5
- parameter: 12.370305951521205
  frequency_hz: 12.3703059515
  initial_state: [0.09629273395368239, -1.1089767830141821, 85.74025596388864, 31.17739309751803]
  metrics:
    stroke_amplitude_deg: 69.65029957572084
    mean_lift_N: 0.04991371120703397
    mean_lift_gf: 5.089782056771066
    mean_drag_N: 0.029562996154456508
    lift_to_drag: 1.6883847275239614
    lift_coefficient: 1.2756324942924073
    aero_power_W: 0.21762516225789919
    damping_power_W: 0.0031231944186964687
    input_power_W: 0.2207484937500987
    rotation_amplitude_deg: 69.24654702791473
    alpha_midstroke_deg: 24.706018868563397
    flip_phase_deg: -22.324783806975365
    flip_duration: 0.15375000000000003
    floquet_multipliers:
    - [0.35144304990876823, 0.0]
    - [0.2207503005853534, 0.0]
    - [0.1136941289622395, 0.0]
    - [3.81938776003358e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.209487580776743e-07}
  stable: true
  collocation_multipliers:
  - [0.35144304990876823, 0.0]
  - [0.2207503005853534, 0.0]
  - [0.1136941289622395, 0.0]
  - [3.81938776003358e-09, 0.0]
  arclength: 25.45258768449729
  newton_iterations: 5
- parameter: 12.402110806488182
  frequency_hz: 12.4021108065
  initial_state: [0.08545571740310462, -1.1144094097017427, 85.69260614750108, 41.77493892584976]
  metrics:
    stroke_amplitude_deg: 69.4814659771091
    mean_lift_N: 0.049952670434935384
    mean_lift_gf: 5.093754792404683
    mean_drag_N: 0.029615163343874866
    lift_to_drag: 1.686726149537406
    lift_coefficient: 1.2762687075182482
    aero_power_W: 0.21790554449993232
    damping_power_W: 0.003130294619344931
    input_power_W: 0.22104161248301196
    rotation_amplitude_deg: 69.24842142316076
    alpha_midstroke_deg: 24.631536427276338
    flip_phase_deg: -22.2932070416021
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.22342603102309422, 0.0]
    - [0.13501193752252424, 0.0]
    - [0.11673985298846712, 0.0]
    - [9.879640355814345e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6118899830006937e-05}
  stable: true
  collocation_multipliers:
  - [0.22342603102309422, 0.0]
  - [0.13501193752252424, 0.0]
  - [0.11673985298846712, 0.0]
  - [9.879640355814345e-09, 0.0]
  arclength: 25.645980736980576
  newton_iterations: 5
- parameter: 12.442930436402357
  frequency_hz: 12.4429304364
  initial_state: [0.07170463028625051, -1.1235641527556297, 85.63797175684395, 55.77912773578013]
  metrics:
    stroke_amplitude_deg: 69.26755599309786
    mean_lift_N: 0.04999807230530316
    mean_lift_gf: 5.098384494736037
    mean_drag_N: 0.029675772562966
    lift_to_drag: 1.6848111434746087
    lift_coefficient: 1.2769113763137154
    aero_power_W: 0.21823100513270566
    damping_power_W: 0.00313953164342912
    input_power_W: 0.2213933569646906
    rotation_amplitude_deg: 69.24960957368953
    alpha_midstroke_deg: 24.645426561003028
    flip_phase_deg: -22.259125522154655
    flip_duration: 0.15600000000000003
    floquet_multipliers:
    - [0.2408543721242476, 0.0]
    - [0.1382687532122284, 0.0]
    - [0.11153081804900652, 0.0]
    - [9.688801046947674e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010307530844049958}
  stable: true
  collocation_multipliers:
  - [0.2408543721242476, 0.0]
  - [0.1382687532122284, 0.0]
  - [0.11153081804900652, 0.0]
  - [9.688801046947674e-09, 0.0]
  arclength: 25.89739170520885
  newton_iterations: 5
- parameter: 12.49860204708836
  frequency_hz: 12.4986020471
  initial_state: [0.05280088026081886, -1.1411833686448742, 85.590653914209, 72.7248942222447]
  metrics:
    stroke_amplitude_deg: 68.93976139776095
    mean_lift_N: 0.05002627949026844
    mean_lift_gf: 5.1012608271191935
    mean_drag_N: 0.02976005540172228
    lift_to_drag: 1.680987444914948
    lift_coefficient: 1.2783457840098766
    aero_power_W: 0.21851197952665974
    damping_power_W: 0.003151527328296379
    input_power_W: 0.22166795432751024
    rotation_amplitude_deg: 69.24855149891104
    alpha_midstroke_deg: 24.66142751234422
    flip_phase_deg: -22.184826856173583
    flip_duration: 0.15825000000000003
    floquet_multipliers:
    - [0.14646449608266082, 0.03156543685732157]
    - [0.14646449608266082, -0.03156543685732157]
    - [0.01719764147249042, 0.0]
    - [1.0567626259574418e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0063669408671873e-05}
  stable: true
  collocation_multipliers:
  - [0.14646449608266082, 0.03156543685732157]
  - [0.14646449608266082, -0.03156543685732157]
  - [0.01719764147249042, 0.0]
  - [1.0567626259574418e-07, 0.0]
  arclength: 26.22422596390561
  newton_iterations: 6
- parameter: 12.554271081518577
  frequency_hz: 12.5542710815
  initial_state: [0.03407607394424947, -1.1572733017616412, 86.42583188578442, 39.61888333636902]
  metrics:
    stroke_amplitude_deg: 68.62147597109376
    mean_lift_N: 0.050042563838156265
    mean_lift_gf: 5.1029213684750925
    mean_drag_N: 0.02982626259656586
    lift_to_drag: 1.6778020268593115
    lift_coefficient: 1.27923109919052
    aero_power_W: 0.2187273684433405
    damping_power_W: 0.0031644827710338753
    input_power_W: 0.22190544538127788
    rotation_amplitude_deg: 69.25013473036903
    alpha_midstroke_deg: 24.666740953465627
    flip_phase_deg: -22.136289940718235
    flip_duration: 0.1595
    floquet_multipliers:
    - [0.0862747686764237, 0.07385407570832349]
    - [0.0862747686764237, -0.07385407570832349]
    - [0.012041276428792673, 0.0]
    - [2.8501888860276065e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.126107847482391e-05}
  stable: true
  collocation_multipliers:
  - [0.0862747686764237, 0.07385407570832349]
  - [0.0862747686764237, -0.07385407570832349]
  - [0.012041276428792673, 0.0]
  - [2.8501888860276065e-07, 0.0]
  arclength: 26.55106022260237
  newton_iterations: 5
- parameter: 12.595550705047001
  frequency_hz: 12.595550705
  initial_state: [0.02005214407556548, -1.1600750148149392, 87.38187528735043, -12.97190189818742]
  metrics:
    stroke_amplitude_deg: 68.37469411910112
    mean_lift_N: 0.05003794226539855
    mean_lift_gf: 5.102450099208043
    mean_drag_N: 0.0298703986552767
    lift_to_drag: 1.6751682106043533
    lift_coefficient: 1.279932004786557
    aero_power_W: 0.21880536865999442
    damping_power_W: 0.0031743052318886815
    input_power_W: 0.2219897266577025
    rotation_amplitude_deg: 69.25184229227487
    alpha_midstroke_deg: 24.654935676712945
    flip_phase_deg: -22.09762436246369
    flip_duration: 0.16075
    floquet_multipliers:
    - [0.14599130516843054, 0.0191231226939857]
    - [0.14599130516843054, -0.0191231226939857]
    - [0.012539275013332645, 0.0]
    - [1.7354683595419307e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.528482453109617e-05}
  stable: true
  collocation_multipliers:
  - [0.14599130516843054, 0.0191231226939857]
  - [0.14599130516843054, -0.0191231226939857]
  - [0.012539275013332645, 0.0]
  - [1.7354683595419307e-07, 0.0]
  arclength: 26.76350249075526
  newton_iterations: 6
- parameter: 12.62891858914826
  frequency_hz: 12.6289185891
  initial_state: [0.00857292667086421, -1.1543582914388608, 88.05499691591488, -55.144690041181484]
  metrics:
    stroke_amplitude_deg: 68.17055220419081
    mean_lift_N: 0.05002114342148943
    mean_lift_gf: 5.100737093858701
    mean_drag_N: 0.02990092692744013
    lift_to_drag: 1.6728960792043188
    lift_coefficient: 1.280383989703059
    aero_power_W: 0.21882270460147446
    damping_power_W: 0.003182798956859332
    input_power_W: 0.22200911693758515
    rotation_amplitude_deg: 69.25318858607437
    alpha_midstroke_deg: 24.674043917274552
    flip_phase_deg: -22.072957994315285
    flip_duration: 0.16125
    floquet_multipliers:
    - [0.27768690084811076, 0.0]
    - [0.1268000933733109, 0.0]
    - [0.11000975546815706, 0.0]
    - [1.2610744089157218e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6275814710700998e-05}
  stable: true
  collocation_multipliers:
  - [0.27768690084811076, 0.0]
  - [0.1268000933733109, 0.0]
  - [0.11000975546815706, 0.0]
  - [1.2610744089157218e-08, 0.0]
  arclength: 26.975944758908152
  newton_iterations: 5
- parameter: 12.651424780675104
  frequency_hz: 12.6514247807
  initial_state: [0.00102994902624809, -1.1477078094495967, 88.33423128169461, -73.6614678515011]
  metrics:
    stroke_amplitude_deg: 68.04706403147226
    mean_lift_N: 0.05001897249717317
    mean_lift_gf: 5.100515721186458
    mean_drag_N: 0.029912901189122786
    lift_to_drag: 1.6721538369324587
    lift_coefficient: 1.2804118304223786
    aero_power_W: 0.21884478908015587
    damping_power_W: 0.0031884351052799
    input_power_W: 0.2220640801812978
    rotation_amplitude_deg: 69.25434621377768
    alpha_midstroke_deg: 24.688061329904418
    flip_phase_deg: -22.069894803182944
    flip_duration: 0.16175
    floquet_multipliers:
    - [0.25366396670694197, 0.0]
    - [0.1093183806830284, 0.0]
    - [0.014210927042286313, 0.0]
    - [1.293048012955583e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013895086425886417}
  stable: true
  collocation_multipliers:
  - [0.25366396670694197, 0.0]
  - [0.1093183806830284, 0.0]
  - [0.014210927042286313, 0.0]
  - [1.293048012955583e-07, 0.0]
  arclength: 27.11403223320753
  newton_iterations: 5
- parameter: 12.677540221232706
  frequency_hz: 12.6775402212
  initial_state: [-0.008303628087039642, -1.1363387163619576, 88.34625927730156, -83.35936039944211]
  metrics:
    stroke_amplitude_deg: 67.86189221740054
    mean_lift_N: 0.049974965253993545
    mean_lift_gf: 5.0960282312505845
    mean_drag_N: 0.02993528891498932
    lift_to_drag: 1.6694332029302672
    lift_coefficient: 1.2809823554316309
    aero_power_W: 0.21876394922513456
    damping_power_W: 0.003196329623664707
    input_power_W: 0.22194299899653175
    rotation_amplitude_deg: 69.2555014108903
    alpha_midstroke_deg: 24.704569247495794
    flip_phase_deg: -22.044365333158623
    flip_duration: 0.16175
    floquet_multipliers:
    - [0.26132230187883043, 0.0]
    - [0.11079914813843618, 0.0]
    - [0.03254589694692541, 0.0]
    - [5.6860863748030964e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.785716308083047e-05}
  stable: true
  collocation_multipliers:
  - [0.26132230187883043, 0.0]
  - [0.11079914813843618, 0.0]
  - [0.03254589694692541, 0.0]
  - [5.6860863748030964e-08, 0.0]
  arclength: 27.293545949796727
  newton_iterations: 4
- parameter: 12.713801758311886
  frequency_hz: 12.7138017583
  initial_state: [-0.020549976654623252, -1.1223768624151984, 88.08698569658306, -77.89226537539301]
  metrics:
    stroke_amplitude_deg: 67.65376530705066
    mean_lift_N: 0.04994562550229731
    mean_lift_gf: 5.093036409201645
    mean_drag_N: 0.029943790984432134
    lift_to_drag: 1.6679793660149507
    lift_coefficient: 1.2807819896629287
    aero_power_W: 0.2187245281236217
    damping_power_W: 0.003206949384770003
    input_power_W: 0.2219462414701834
    rotation_amplitude_deg: 69.25743790781468
    alpha_midstroke_deg: 24.685786512685308
    flip_phase_deg: -22.056609430651612
    flip_duration: 0.162
    floquet_multipliers:
    - [0.34566566072911414, 0.0]
    - [0.10438560408870355, 0.0]
    - [0.010656015162649421, 0.0]
    - [1.4779682099899518e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.652044068829805e-05}
  stable: true
  collocation_multipliers:
  - [0.34566566072911414, 0.0]
  - [0.10438560408870355, 0.0]
  - [0.010656015162649421, 0.0]
  - [1.4779682099899518e-07, 0.0]
  arclength: 27.52691378136268
  newton_iterations: 5
- parameter: 12.759272324443725
  frequency_hz: 12.7592723244
  initial_state: [-0.03638301882261425, -1.1043063920252347, 87.64469360893774, -68.55995969404267]
  metrics:
    stroke_amplitude_deg: 67.35518297273879
    mean_lift_N: 0.04984982644896069
    mean_lift_gf: 5.083267624414115
    mean_drag_N: 0.029942649369629783
    lift_to_drag: 1.6648435425197325
    lift_coefficient: 1.280508211304774
    aero_power_W: 0.21854942385317525
    damping_power_W: 0.003224592978441561
    input_power_W: 0.22175213960021842
    rotation_amplitude_deg: 69.2655661545222
    alpha_midstroke_deg: 24.742944837915857
    flip_phase_deg: -22.09176644381661
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [0.21377351854867996, 0.0]
    - [0.10397077832526673, 0.0]
    - [-3.96880656079603e-05, 3.462510965509778e-05]
    - [-3.96880656079603e-05, -3.462510965509778e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.865623591199474e-05}
  stable: true
  collocation_multipliers:
  - [0.21377351854867996, 0.0]
  - [0.10397077832526673, 0.0]
  - [-3.96880656079603e-05, 3.462510965509778e-05]
  - [-3.96880656079603e-05, -3.462510965509778e-05]
  arclength: 27.83029196239842
  newton_iterations: 6
- parameter: 12.801391175029265
  frequency_hz: 12.801391175
  initial_state: [-0.05077314601474243, -1.08958959345205, 87.24984835370599, -58.58151195988372]
  metrics:
    stroke_amplitude_deg: 67.09894563505084
    mean_lift_N: 0.049744916353841914
    mean_lift_gf: 5.072569771924349
    mean_drag_N: 0.02990745737227151
    lift_to_drag: 1.6632947339736932
    lift_coefficient: 1.2791325397613618
    aero_power_W: 0.21837077878436983
    damping_power_W: 0.0032437924001878287
    input_power_W: 0.22161305738596387
    rotation_amplitude_deg: 69.26866432399262
    alpha_midstroke_deg: 24.73652747061666
    flip_phase_deg: -22.198591951457455
    flip_duration: 0.16025
    floquet_multipliers:
    - [0.2814965819501653, 0.0]
    - [0.08666579432827957, 0.0]
    - [0.010602426292322062, 0.0]
    - [2.60282404113342e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.8308185972661355e-06}
  stable: true
  collocation_multipliers:
  - [0.2814965819501653, 0.0]
  - [0.08666579432827957, 0.0]
  - [0.010602426292322062, 0.0]
  - [2.60282404113342e-07, 0.0]
  arclength: 28.13367014343416
  newton_iterations: 5
- parameter: 12.823606790281968
  frequency_hz: 12.8236067903
  initial_state: [-0.05859293641122676, -1.0817497096614423, 87.00341660330027, -51.95619459915005]
  metrics:
    stroke_amplitude_deg: 66.962064749832
    mean_lift_N: 0.04965241686115566
    mean_lift_gf: 5.063137448685908
    mean_drag_N: 0.02986151391113645
    lift_to_drag: 1.662756182051388
    lift_coefficient: 1.277541172553767
    aero_power_W: 0.21826263144023442
    damping_power_W: 0.0032587769733035503
    input_power_W: 0.22151883517558013
    rotation_amplitude_deg: 69.27921556130698
    alpha_midstroke_deg: 24.767148774334387
    flip_phase_deg: -22.325486654230644
    flip_duration: 0.159
    floquet_multipliers:
    - [0.9566421646188136, 0.0]
    - [0.07973955197304833, 0.01773443482613845]
    - [0.07973955197304833, -0.01773443482613845]
    - [1.1270729126342217e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.1616339332033028e-05}
  stable: true
  collocation_multipliers:
  - [0.9566421646188136, 0.0]
  - [0.07973955197304833, 0.01773443482613845]
  - [0.07973955197304833, -0.01773443482613845]
  - [1.1270729126342217e-08, 0.0]
  arclength: 28.33086596110739
  newton_iterations: 4
- parameter: 12.846053402196508
  frequency_hz: 12.8460534022
  initial_state: [-0.0669950252449202, -1.0730264129924922, 86.69758677365003, -42.59288760035048]
  metrics:
    stroke_amplitude_deg: 66.83735307779675
    mean_lift_N: 0.04948248703024471
    mean_lift_gf: 5.045809428321059
    mean_drag_N: 0.029741088303086256
    lift_to_drag: 1.6637752635672673
    lift_coefficient: 1.2734624968115964
    aero_power_W: 0.21820293754388725
    damping_power_W: 0.0032858162123628213
    input_power_W: 0.22148196822619773
    rotation_amplitude_deg: 69.3016201901443
    alpha_midstroke_deg: 24.73077271672119
    flip_phase_deg: -22.652640292805753
    flip_duration: 0.15625000000000003
    floquet_multipliers:
    - [-0.022439856165742483, 0.18598544636944828]
    - [-0.022439856165742483, -0.18598544636944828]
    - [0.13231041926259174, 0.0]
    - [1.6916004946086732e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.063694126745838e-05}
  stable: true
  collocation_multipliers:
  - [-0.022439856165742483, 0.18598544636944828]
  - [-0.022439856165742483, -0.18598544636944828]
  - [0.13231041926259174, 0.0]
  - [1.6916004946086732e-08, 0.0]
  arclength: 28.58722052408259
  newton_iterations: 6
- parameter: 12.844370287439368
  frequency_hz: 12.8443702874
  initial_state: [-0.06743062950091311, -1.0699608465158932, 86.59703308926794, -38.64991101616802]
  metrics:
    stroke_amplitude_deg: 66.86909150272481
    mean_lift_N: 0.04934228305743632
    mean_lift_gf: 5.031512601901396
    mean_drag_N: 0.02960478939463245
    lift_to_drag: 1.6666993438022029
    lift_coefficient: 1.2689816186779106
    aero_power_W: 0.21831245734600185
    damping_power_W: 0.0033065176560680247
    input_power_W: 0.2216133082840357
    rotation_amplitude_deg: 69.3194224218533
    alpha_midstroke_deg: 24.717440834885178
    flip_phase_deg: -23.022091509744207
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.42227903612855217, 0.07061790277747924]
    - [0.42227903612855217, -0.07061790277747924]
    - [0.14464395843421254, 0.0]
    - [3.0771519368921714e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.5570296648984227e-05}
  stable: true
  collocation_multipliers:
  - [0.42227903612855217, 0.07061790277747924]
  - [0.42227903612855217, -0.07061790277747924]
  - [0.14464395843421254, 0.0]
  - [3.0771519368921714e-09, 0.0]
  arclength: 28.715397805570188
  newton_iterations: 6
- parameter: 12.908458928183167
  frequency_hz: 12.9084589282
  initial_state: [-0.0872366859124791, -1.0581849785577568, 85.72947233841705, -12.988524205259235]
  metrics:
    stroke_amplitude_deg: 66.3527207439296
    mean_lift_N: 0.04890788756192449
    mean_lift_gf: 4.987216588939596
    mean_drag_N: 0.029362012189170113
    lift_to_drag: 1.6656858272119266
    lift_coefficient: 1.2648097674178087
    aero_power_W: 0.21745122599201105
    damping_power_W: 0.0033361891633359405
    input_power_W: 0.2207939710826145
    rotation_amplitude_deg: 69.34060378313879
    alpha_midstroke_deg: 24.751961490571585
    flip_phase_deg: -23.617423507274104
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.16877767556495782, 0.0485370999975153]
    - [0.16877767556495782, -0.0485370999975153]
    - [0.10521928417159664, 0.0]
    - [3.063827283525982e-08, 0.0]
    stable: true
    periodicity_residual: 0.0007524769684965458
  verification: {status: verified, energy_balance_error: 2.9692510331525045e-05}
  stable: true
  collocation_multipliers:
  - [0.2024214799180474, 0.0]
  - [0.16328648643699367, 0.06570421883288773]
  - [0.16328648643699367, -0.06570421883288773]
  - [1.5891975783155737e-08, 0.0]
  arclength: 28.77948644631399
  newton_iterations: 3
- parameter: 12.923007425522016
  frequency_hz: 12.9230074255
  initial_state: [-0.091498930380924, -1.057612547992161, 85.61252614390617, -9.095745028538193]
  metrics:
    stroke_amplitude_deg: 66.25030167054048
    mean_lift_N: 0.04888434576012095
    mean_lift_gf: 4.984815993241417
    mean_drag_N: 0.029365958069258218
    lift_to_drag: 1.664660340549065
    lift_coefficient: 1.2652591022268396
    aero_power_W: 0.2172791443700332
    damping_power_W: 0.003336840378169134
    input_power_W: 0.22063539340873406
    rotation_amplitude_deg: 69.33844657310513
    alpha_midstroke_deg: 24.773028942534314
    flip_phase_deg: -23.59542090819084
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.19372059163551453, 0.0]
    - [0.1525269878106228, 0.0]
    - [0.08910381641122636, 0.0]
    - [3.881091287878461e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.796712182874808e-05}
  stable: true
  collocation_multipliers:
  - [0.19372059163551453, 0.0]
  - [0.1525269878106228, 0.0]
  - [0.08910381641122636, 0.0]
  - [3.881091287878461e-08, 0.0]
  arclength: 28.862801679280928
  newton_iterations: 5
- parameter: 12.94204684621279
  frequency_hz: 12.9420468462
  initial_state: [-0.0970671515092265, -1.0570299210509368, 85.4313088381167, -3.776506630406139]
  metrics:
    stroke_amplitude_deg: 66.09868742255753
    mean_lift_N: 0.04884372400851803
    mean_lift_gf: 4.980673727370512
    mean_drag_N: 0.02937689127043243
    lift_to_drag: 1.6626580245976808
    lift_coefficient: 1.2662799602367691
    aero_power_W: 0.21699115126520677
    damping_power_W: 0.0033365641516844395
    input_power_W: 0.22034587083240414
    rotation_amplitude_deg: 69.33562488254677
    alpha_midstroke_deg: 24.814700229778083
    flip_phase_deg: -23.546375927836795
    flip_duration: 0.1565
    floquet_multipliers:
    - [0.1673592697489786, 0.04762461311222025]
    - [0.1673592697489786, -0.04762461311222025]
    - [0.16004809896354089, 0.0]
    - [2.169049850948658e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.239507935570968e-05}
  stable: true
  collocation_multipliers:
  - [0.1673592697489786, 0.04762461311222025]
  - [0.1673592697489786, -0.04762461311222025]
  - [0.16004809896354089, 0.0]
  - [2.169049850948658e-08, 0.0]
  arclength: 28.97111148213795
  newton_iterations: 4
- parameter: 12.967083553347969
  frequency_hz: 12.9670835533
  initial_state: [-0.10437814609838197, -1.0568475190405648, 85.16968344493974, 3.536053702122147]
  metrics:
    stroke_amplitude_deg: 65.88551684599257
    mean_lift_N: 0.04878025029612608
    mean_lift_gf: 4.974201210008115
    mean_drag_N: 0.02939564173054869
    lift_to_drag: 1.6594381828185236
    lift_coefficient: 1.2679206142134922
    aero_power_W: 0.21655944626297932
    damping_power_W: 0.0033356081147553705
    input_power_W: 0.21989332740016632
    rotation_amplitude_deg: 69.32918236817557
    alpha_midstroke_deg: 24.819042744671165
    flip_phase_deg: -23.466413839811413
    flip_duration: 0.158
    floquet_multipliers:
    - [0.1868634007981872, 0.0]
    - [0.16634214252615137, 0.06061320669141496]
    - [0.16634214252615137, -0.06061320669141496]
    - [1.8894219618036585e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.853706107384166e-06}
  stable: true
  collocation_multipliers:
  - [0.1868634007981872, 0.0]
  - [0.16634214252615137, 0.06061320669141496]
  - [0.16634214252615137, -0.06061320669141496]
  - [1.8894219618036585e-08, 0.0]
  arclength: 29.11191422585208
  newton_iterations: 4
- parameter: 13.000708157661824
  frequency_hz: 13.0007081577
  initial_state: [-0.113998501444854, -1.057969700103102, 84.86051249371806, 13.311073482761909]
  metrics:
    stroke_amplitude_deg: 65.62404796865786
    mean_lift_N: 0.04870679740561108
    mean_lift_gf: 4.966711099673291
    mean_drag_N: 0.029407951330857714
    lift_to_drag: 1.6562458519340353
    lift_coefficient: 1.269527448391279
    aero_power_W: 0.21602423734484216
    damping_power_W: 0.0033354423007606383
    input_power_W: 0.21936933144891968
    rotation_amplitude_deg: 69.32049768991543
    alpha_midstroke_deg: 24.79505474186272
    flip_phase_deg: -23.383158154212314
    flip_duration: 0.16025
    floquet_multipliers:
    - [0.2178377890977693, 0.0]
    - [0.1630702943758761, 0.05948816745766795]
    - [0.1630702943758761, -0.05948816745766795]
    - [1.8033615639069697e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.399796112396156e-05}
  stable: true
  collocation_multipliers:
  - [0.2178377890977693, 0.0]
  - [0.1630702943758761, 0.05948816745766795]
  - [0.1630702943758761, -0.05948816745766795]
  - [1.8033615639069697e-08, 0.0]
  arclength: 29.294957792680446
  newton_iterations: 4
- parameter: 13.044987577186559
  frequency_hz: 13.0449875772
  initial_state: [-0.12666310318795726, -1.0617233831634627, 84.4122463733168, 27.19254114298231]
  metrics:
    stroke_amplitude_deg: 65.25961727349737
    mean_lift_N: 0.04858524243105271
    mean_lift_gf: 4.954315941840762
    mean_drag_N: 0.029425920453104718
    lift_to_drag: 1.6511035740914775
    lift_coefficient: 1.2718636655862092
    aero_power_W: 0.2152284819356809
    damping_power_W: 0.00333558031404835
    input_power_W: 0.2185519563490081
    rotation_amplitude_deg: 69.31273073281918
    alpha_midstroke_deg: 24.76099161660756
    flip_phase_deg: -23.26075624244145
    flip_duration: 0.163
    floquet_multipliers:
    - [0.17356491858937095, 0.04806430077354484]
    - [0.17356491858937095, -0.04806430077354484]
    - [0.09815570645303492, 0.0]
    - [4.070753535974638e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.5391408630629516e-05}
  stable: true
  collocation_multipliers:
  - [0.17356491858937095, 0.04806430077354484]
  - [0.17356491858937095, -0.04806430077354484]
  - [0.09815570645303492, 0.0]
  - [4.070753535974638e-08, 0.0]
  arclength: 29.532914429557323
  newton_iterations: 5
- parameter: 13.105262758629797
  frequency_hz: 13.1052627586
  initial_state: [-0.14351588335306228, -1.0710249435678507, 83.81609918840196, 46.94176203506641]
  metrics:
    stroke_amplitude_deg: 64.77147524405535
    mean_lift_N: 0.04841012227891559
    mean_lift_gf: 4.936458656005424
    mean_drag_N: 0.029433921137666318
    lift_to_drag: 1.6447051703541329
    lift_coefficient: 1.2746463524478142
    aero_power_W: 0.21407236125094356
    damping_power_W: 0.003336125825236547
    input_power_W: 0.21740257495850032
    rotation_amplitude_deg: 69.29742179223832
    alpha_midstroke_deg: 24.799253944298627
    flip_phase_deg: -23.107492857071964
    flip_duration: 0.1665
    floquet_multipliers:
    - [0.16931692451159802, 0.0257832640583345]
    - [0.16931692451159802, -0.0257832640583345]
    - [0.032399558751284405, 0.0]
    - [1.5254472522685994e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.7194331442090883e-05}
  stable: true
  collocation_multipliers:
  - [0.16931692451159802, 0.0257832640583345]
  - [0.16931692451159802, -0.0257832640583345]
  - [0.032399558751284405, 0.0]
  - [1.5254472522685994e-07, 0.0]
  arclength: 29.84225805749726
  newton_iterations: 5
- parameter: 13.141999690402024
  frequency_hz: 13.1419996904
  initial_state: [-0.15364225906592718, -1.0792900048809575, 83.44663529496117, 59.676339557865155]
  metrics:
    stroke_amplitude_deg: 64.47090831637912
    mean_lift_N: 0.04829096714448328
    mean_lift_gf: 4.924308213761404
    mean_drag_N: 0.02943206302108426
    lift_to_drag: 1.6407605239866827
    lift_coefficient: 1.2762271850578895
    aero_power_W: 0.21331899499969542
    damping_power_W: 0.0033372700244610315
    input_power_W: 0.216648263955728
    rotation_amplitude_deg: 69.28956403468702
    alpha_midstroke_deg: 24.794045659954193
    flip_phase_deg: -23.018787005712014
    flip_duration: 0.1685
    floquet_multipliers:
    - [0.16538559636245198, 0.012722735625193887]
    - [0.16538559636245198, -0.012722735625193887]
    - [0.013058588885673404, 0.0]
    - [4.298010231929615e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.693114489984461e-05}
  stable: true
  collocation_multipliers:
  - [0.16538559636245198, 0.012722735625193887]
  - [0.16538559636245198, -0.012722735625193887]
  - [0.013058588885673404, 0.0]
  - [4.298010231929615e-07, 0.0]
  arclength: 30.043331415658223
  newton_iterations: 4
- parameter: 13.191541668428226
  frequency_hz: 13.1915416684
  initial_state: [-0.1670299326300762, -1.093488947997994, 82.96736408188808, 77.42140002112599]
  metrics:
    stroke_amplitude_deg: 64.0749580338586
    mean_lift_N: 0.04812382155454847
    mean_lift_gf: 4.907264106962976
    mean_drag_N: 0.029417431604596162
    lift_to_drag: 1.6358947375619846
    lift_coefficient: 1.27792365976112
    aero_power_W: 0.21227684974025599
    damping_power_W: 0.003339779470992293
    input_power_W: 0.2156249691980899
    rotation_amplitude_deg: 69.27912154098314
    alpha_midstroke_deg: 24.797804394081275
    flip_phase_deg: -22.91770295560671
    flip_duration: 0.17049999999999998
    floquet_multipliers:
    - [0.17278609495785724, 0.05227951099679442]
    - [0.17278609495785724, -0.05227951099679442]
    - [0.13150663052517667, 0.0]
    - [3.946586779246236e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.867820537038695e-05}
  stable: true
  collocation_multipliers:
  - [0.17278609495785724, 0.05227951099679442]
  - [0.17278609495785724, -0.05227951099679442]
  - [0.13150663052517667, 0.0]
  - [3.946586779246236e-08, 0.0]
  arclength: 30.304726781267473
  newton_iterations: 5
- parameter: 13.221398453651302
  frequency_hz: 13.2213984537
  initial_state: [-0.1750895522075274, -1.1042770103759225, 82.65440543904919, 88.99052959445095]
  metrics:
    stroke_amplitude_deg: 63.823376175118824
    mean_lift_N: 0.04800355685052052
    mean_lift_gf: 4.895000520108346
    mean_drag_N: 0.029403678527181606
    lift_to_drag: 1.6325697754498523
    lift_coefficient: 1.27900326547911
    aero_power_W: 0.21158449543898433
    damping_power_W: 0.003342283226355174
    input_power_W: 0.21492303110949265
    rotation_amplitude_deg: 69.27312492961893
    alpha_midstroke_deg: 24.770831273371503
    flip_phase_deg: -22.857285923057
    flip_duration: 0.17125
    floquet_multipliers:
    - [0.18070820606906252, 0.04655262730401062]
    - [0.18070820606906252, -0.04655262730401062]
    - [0.0899278970615919, 0.0]
    - [5.406506178432503e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.743673457194816e-05}
  stable: true
  collocation_multipliers:
  - [0.18070820606906252, 0.04655262730401062]
  - [0.18070820606906252, -0.04655262730401062]
  - [0.0899278970615919, 0.0]
  - [5.406506178432503e-08, 0.0]
  arclength: 30.474633768913485
  newton_iterations: 5
- parameter: 13.26053392800809
  frequency_hz: 13.260533928
  initial_state: [-0.18551641536090058, -1.1208282975634167, 82.26960973031544, 104.56246841548962]
  metrics:
    stroke_amplitude_deg: 63.50736771725805
    mean_lift_N: 0.0478430561097804
    mean_lift_gf: 4.87863399935558
    mean_drag_N: 0.029372726527625945
    lift_to_drag: 1.628825845118006
    lift_coefficient: 1.2798563813325314
    aero_power_W: 0.21067179899242916
    damping_power_W: 0.003346494751820487
    input_power_W: 0.2140322176464698
    rotation_amplitude_deg: 69.26574405574466
    alpha_midstroke_deg: 24.858684509603044
    flip_phase_deg: -22.805576192389786
    flip_duration: 0.17175
    floquet_multipliers:
    - [0.17844650069819346, 0.02820935715801052]
    - [0.17844650069819346, -0.02820935715801052]
    - [0.05099559553670548, 0.0]
    - [1.1365643741656375e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.505516960602135e-05}
  stable: true
  collocation_multipliers:
  - [0.17844650069819346, 0.02820935715801052]
  - [0.17844650069819346, -0.02820935715801052]
  - [0.05099559553670548, 0.0]
  - [1.1365643741656375e-07, 0.0]
  arclength: 30.6955128528533
  newton_iterations: 5
- parameter: 13.283702058468284
  frequency_hz: 13.2837020585
  initial_state: [-0.19174554898255605, -1.1326803064174549, 82.01736362472688, 114.67133080048775]
  metrics:
    stroke_amplitude_deg: 63.30710609130615
    mean_lift_N: 0.047726772619129706
    mean_lift_gf: 4.866776383283762
    mean_drag_N: 0.029350234774231286
    lift_to_drag: 1.6261121243579464
    lift_coefficient: 1.2803581297976985
    aero_power_W: 0.21007973199842006
    damping_power_W: 0.0033503486890451724
    input_power_W: 0.21342698754269257
    rotation_amplitude_deg: 69.26169919617176
    alpha_midstroke_deg: 24.810157906175874
    flip_phase_deg: -22.779810754107068
    flip_duration: 0.17200000000000001
    floquet_multipliers:
    - [0.17073152521809332, 0.0]
    - [0.1582092168795822, 0.0]
    - [0.01824789997527753, 0.0]
    - [4.1330408905604794e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.4492753743452093e-05}
  stable: true
  collocation_multipliers:
  - [0.17073152521809332, 0.0]
  - [0.1582092168795822, 0.0]
  - [0.01824789997527753, 0.0]
  - [4.1330408905604794e-07, 0.0]
  arclength: 30.839084257414182
  newton_iterations: 4
- parameter: 13.313293418726595
  frequency_hz: 13.3132934187
  initial_state: [-0.1996526353569913, -1.1492047336080065, 81.9306294927032, 115.9167000903052]
  metrics:
    stroke_amplitude_deg: 63.05302193962679
    mean_lift_N: 0.04756934548270717
    mean_lift_gf: 4.850723282946488
    mean_drag_N: 0.029311039944103463
    lift_to_drag: 1.6229156513526144
    lift_coefficient: 1.2807280692644565
    aero_power_W: 0.20930695123826618
    damping_power_W: 0.003356694648590033
    input_power_W: 0.21264268763238775
    rotation_amplitude_deg: 69.26134618058224
    alpha_midstroke_deg: 24.850252887699057
    flip_phase_deg: -22.765998490635912
    flip_duration: 0.17175
    floquet_multipliers:
    - [0.19593087049700866, 0.0]
    - [0.14938328194052491, 0.0]
    - [0.009610914380713464, 0.0]
    - [7.572273866818468e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.856089904530753e-05}
  stable: true
  collocation_multipliers:
  - [0.19593087049700866, 0.0]
  - [0.14938328194052491, 0.0]
  - [0.009610914380713464, 0.0]
  - [7.572273866818468e-07, 0.0]
  arclength: 31.025727083343327
  newton_iterations: 5
- parameter: 13.351205452894527
  frequency_hz: 13.3512054529
  initial_state: [-0.2097467174116125, -1.1671514895712016, 82.55605130063533, 73.9451919302015]
  metrics:
    stroke_amplitude_deg: 62.75015077446514
    mean_lift_N: 0.047365270150514296
    mean_lift_gf: 4.829913390455895
    mean_drag_N: 0.029238340099844325
    lift_to_drag: 1.6199712428533686
    lift_coefficient: 1.280271519554741
    aero_power_W: 0.20834011207266734
    damping_power_W: 0.003366898879670917
    input_power_W: 0.21170803538505223
    rotation_amplitude_deg: 69.25817204750601
    alpha_midstroke_deg: 24.83633102489095
    flip_phase_deg: -22.801850764361163
    flip_duration: 0.17075
    floquet_multipliers:
    - [0.1767120623318272, 0.0]
    - [0.11699345292526271, 0.0]
    - [2.1714240195360173e-05, 0.00010419331175365002]
    - [2.1714240195360173e-05, -0.00010419331175365002]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.838893866784242e-06}
  stable: true
  collocation_multipliers:
  - [0.1767120623318272, 0.0]
  - [0.11699345292526271, 0.0]
  - [2.1714240195360173e-05, 0.00010419331175365002]
  - [2.1714240195360173e-05, -0.00010419331175365002]
  arclength: 31.268362757051214
  newton_iterations: 6
- parameter: 13.384022367093175
  frequency_hz: 13.3840223671
  initial_state: [-0.21892190891508395, -1.1739264526802629, 83.58147909564761, -2.5841804200440097]
  metrics:
    stroke_amplitude_deg: 62.47590188097775
    mean_lift_N: 0.04712905301828902
    mean_lift_gf: 4.805825946504568
    mean_drag_N: 0.029140500079902404
    lift_to_drag: 1.6173041948169224
    lift_coefficient: 1.2788008278395766
    aero_power_W: 0.20743318065120098
    damping_power_W: 0.003382282876637328
    input_power_W: 0.21080749003878277
    rotation_amplitude_deg: 69.25929308175223
    alpha_midstroke_deg: 24.838523837432763
    flip_phase_deg: -22.917615613774824
    flip_duration: 0.169
    floquet_multipliers:
    - [0.1635111075590235, 0.0]
    - [0.060774946954452826, 0.0]
    - [0.04173548692209307, 0.0]
    - [6.231422000355072e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.782355671550986e-05}
  stable: true
  collocation_multipliers:
  - [0.1635111075590235, 0.0]
  - [0.060774946954452826, 0.0]
  - [0.04173548692209307, 0.0]
  - [6.231422000355072e-07, 0.0]
  arclength: 31.510998430759102
  newton_iterations: 5
- parameter: 13.416647997057686
  frequency_hz: 13.4166479971
  initial_state: [-0.2289044928326984, -1.1610995969530231, 84.81057583426349, -100.83737568683516]
  metrics:
    stroke_amplitude_deg: 62.22805038901932
    mean_lift_N: 0.04679445561062895
    mean_lift_gf: 4.771706506363432
    mean_drag_N: 0.02893543570694991
    lift_to_drag: 1.6172023841130387
    lift_coefficient: 1.2736395295202463
    aero_power_W: 0.20655454015416794
    damping_power_W: 0.0034131939562458626
    input_power_W: 0.20997917649915765
    rotation_amplitude_deg: 69.27616357049206
    alpha_midstroke_deg: 24.356568721967278
    flip_phase_deg: -23.308847063959323
    flip_duration: 0.16475
    floquet_multipliers:
    - [0.7177165201624426, 0.0]
    - [0.08947834729973565, 0.07494556960905605]
    - [0.08947834729973565, -0.07494556960905605]
    - [3.004704237554956e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.4492968943972765e-05}
  stable: true
  collocation_multipliers:
  - [0.7177165201624426, 0.0]
  - [0.08947834729973565, 0.07494556960905605]
  - [0.08947834729973565, -0.07494556960905605]
  - [3.004704237554956e-08, 0.0]
  arclength: 31.826424806579354
  newton_iterations: 6
- parameter: 13.418318492767463
  frequency_hz: 13.4183184928
  initial_state: [-0.2306092048250332, -1.1497567618145832, 85.13307526249444, -126.29606448833488]
  metrics:
    stroke_amplitude_deg: 62.22513997461637
    mean_lift_N: 0.04661029981693326
    mean_lift_gf: 4.7529278415089005
    mean_drag_N: 0.02877355385530124
    lift_to_drag: 1.6199006925363089
    lift_coefficient: 1.2684300182699997
    aero_power_W: 0.20651066721683037
    damping_power_W: 0.0034373433310827817
    input_power_W: 0.2099561807602438
    rotation_amplitude_deg: 69.29669506838344
    alpha_midstroke_deg: 24.3999326839273
    flip_phase_deg: -23.719863278134564
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [0.26390336045837975, 0.0]
    - [0.10633037023727471, 0.16145865275116625]
    - [0.10633037023727471, -0.16145865275116625]
    - [3.1661815146382705e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.891389289455924e-05}
  stable: true
  collocation_multipliers:
  - [0.26390336045837975, 0.0]
  - [0.10633037023727471, 0.16145865275116625]
  - [0.10633037023727471, -0.16145865275116625]
  - [3.1661815146382705e-08, 0.0]
  arclength: 31.98413799448948
  newton_iterations: 5
- parameter: 13.520832064909046
  frequency_hz: 13.5208320649
  initial_state: [-0.2545408407991815, -1.0693512373361134, 83.2863925508333, -126.1234066774235]
  metrics:
    stroke_amplitude_deg: 61.17565448136128
    mean_lift_N: 0.04562643387456723
    mean_lift_gf: 4.652601436226156
    mean_drag_N: 0.028304189180018313
    lift_to_drag: 1.6120028588127784
    lift_coefficient: 1.2652169782359581
    aero_power_W: 0.2029437982604519
    damping_power_W: 0.0034570739693177512
    input_power_W: 0.2063936540241222
    rotation_amplitude_deg: 69.3013405790479
    alpha_midstroke_deg: 24.408448442525742
    flip_phase_deg: -24.481735505259554
    flip_duration: 0.167
    floquet_multipliers:
    - [0.16353691106087884, 0.10591702158870778]
    - [0.16353691106087884, -0.10591702158870778]
    - [0.14296719002807703, 0.0]
    - [8.184358333778566e-08, 0.0]
    stable: true
    periodicity_residual: 0.00015296524280641817
  verification: {status: verified, energy_balance_error: -3.497300186667696e-05}
  stable: true
  collocation_multipliers:
  - [0.16776435309567791, 0.09990952473146947]
  - [0.16776435309567791, -0.09990952473146947]
  - [0.1495475539949707, 0.0]
  - [7.982141605011736e-08, 0.0]
  arclength: 32.08665156663106
  newton_iterations: 3
- parameter: 13.54923261052698
  frequency_hz: 13.5492326105
  initial_state: [-0.26077298697979306, -1.056916717220568, 82.85648383761774, -123.29760087969916]
  metrics:
    stroke_amplitude_deg: 60.916069954131274
    mean_lift_N: 0.04549965213597505
    mean_lift_gf: 4.639673296790958
    mean_drag_N: 0.02828743886075554
    lift_to_drag: 1.608475491893994
    lift_coefficient: 1.2671484496391254
    aero_power_W: 0.20201554158762
    damping_power_W: 0.003451689921157474
    input_power_W: 0.20548029337036122
    rotation_amplitude_deg: 69.29073692917166
    alpha_midstroke_deg: 24.48476004020264
    flip_phase_deg: -24.383351547483816
    flip_duration: 0.16925
    floquet_multipliers:
    - [0.1588440474047158, 0.11190643431863126]
    - [0.1588440474047158, -0.11190643431863126]
    - [0.17844340052628435, 0.0]
    - [7.199077488827824e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.35674661034482e-05}
  stable: true
  collocation_multipliers:
  - [0.1588440474047158, 0.11190643431863126]
  - [0.1588440474047158, -0.11190643431863126]
  - [0.17844340052628435, 0.0]
  - [7.199077488827824e-08, 0.0]
  arclength: 32.21991921041512
  newton_iterations: 3
- parameter: 13.586664956310306
  frequency_hz: 13.5866649563
  initial_state: [-0.26881638259215984, -1.0404319121973804, 82.23027778175343, -119.27418324842232]
  metrics:
    stroke_amplitude_deg: 60.54258008274491
    mean_lift_N: 0.04530511817874129
    mean_lift_gf: 4.619836353774356
    mean_drag_N: 0.028273577400090753
    lift_to_drag: 1.602383650913445
    lift_coefficient: 1.2703174299422304
    aero_power_W: 0.2006785376683148
    damping_power_W: 0.0034436789600114644
    input_power_W: 0.20411855779207588
    rotation_amplitude_deg: 69.27276255734257
    alpha_midstroke_deg: 24.42738553980314
    flip_phase_deg: -24.223691353197527
    flip_duration: 0.17300000000000001
    floquet_multipliers:
    - [0.2489948083644179, 0.0]
    - [0.10556353006963476, 0.0]
    - [0.0180266533411627, 0.0]
    - [9.877720426436964e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.792505438980517e-05}
  stable: true
  collocation_multipliers:
  - [0.2489948083644179, 0.0]
  - [0.10556353006963476, 0.0]
  - [0.0180266533411627, 0.0]
  - [9.877720426436964e-07, 0.0]
  arclength: 32.393167147334395
  newton_iterations: 4
- parameter: 13.640169131362066
  frequency_hz: 13.6401691314
  initial_state: [-0.28011520310241794, -1.0184306384750887, 81.380794709403, -112.93998920283802]
  metrics:
    stroke_amplitude_deg: 60.04185278093248
    mean_lift_N: 0.04503687968760769
    mean_lift_gf: 4.5924836399389894
    mean_drag_N: 0.028233395068737697
    lift_to_drag: 1.5951634430772432
    lift_coefficient: 1.2738936805860661
    aero_power_W: 0.19882422653467738
    damping_power_W: 0.0034346818266389294
    input_power_W: 0.2022739252613476
    rotation_amplitude_deg: 69.25226666664851
    alpha_midstroke_deg: 24.38971216208612
    flip_phase_deg: -24.03283631023629
    flip_duration: 0.17775000000000002
    floquet_multipliers:
    - [0.17011421614853706, 0.09597163286570362]
    - [0.17011421614853706, -0.09597163286570362]
    - [0.1035680715782412, 0.0]
    - [1.4060039787708532e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.424041438802904e-05}
  stable: true
  collocation_multipliers:
  - [0.17011421614853706, 0.09597163286570362]
  - [0.17011421614853706, -0.09597163286570362]
  - [0.1035680715782412, 0.0]
  - [1.4060039787708532e-07, 0.0]
  arclength: 32.61838946532945
  newton_iterations: 5
- parameter: 13.671202823332997
  frequency_hz: 13.6712028233
  initial_state: [-0.2865022998924126, -1.0058031076811262, 80.84662858166037, -108.95301296000032]
  metrics:
    stroke_amplitude_deg: 59.73138154400981
    mean_lift_N: 0.044859254972269766
    mean_lift_gf: 4.574370959733423
    mean_drag_N: 0.028212109170529822
    lift_to_drag: 1.590070940854342
    lift_coefficient: 1.2762802689234412
    aero_power_W: 0.19766740978121575
    damping_power_W: 0.003429388560816122
    input_power_W: 0.20109392156769268
    rotation_amplitude_deg: 69.23950083726115
    alpha_midstroke_deg: 24.45214412584862
    flip_phase_deg: -23.906411209659513
    flip_duration: 0.18050000000000002
    floquet_multipliers:
    - [0.22247565977698408, 0.0]
    - [0.1504613348948226, 0.1280643235379384]
    - [0.1504613348948226, -0.1280643235379384]
    - [7.111800669738622e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.4305625534391656e-05}
  stable: true
  collocation_multipliers:
  - [0.22247565977698408, 0.0]
  - [0.1504613348948226, 0.1280643235379384]
  - [0.1504613348948226, -0.1280643235379384]
  - [7.111800669738622e-08, 0.0]
  arclength: 32.76478397202624
  newton_iterations: 4
- parameter: 13.712865753788543
  frequency_hz: 13.7128657538
  initial_state: [-0.29497746618607334, -0.9898433217172564, 80.15729897027744, -103.2186343433644]
  metrics:
    stroke_amplitude_deg: 59.33597579363794
    mean_lift_N: 0.04462603568233228
    mean_lift_gf: 4.550589210620577
    mean_drag_N: 0.028168128107517357
    lift_to_drag: 1.5842740956017851
    lift_coefficient: 1.2788165646619416
    aero_power_W: 0.19614252040838193
    damping_power_W: 0.003423837409175458
    input_power_W: 0.19957607621747547
    rotation_amplitude_deg: 69.22021539324672
    alpha_midstroke_deg: 24.404358482358944
    flip_phase_deg: -23.766058266762187
    flip_duration: 0.18325000000000002
    floquet_multipliers:
    - [0.16240120834948277, 0.11748701388332532]
    - [0.16240120834948277, -0.11748701388332532]
    - [0.10682986836044142, 0.0]
    - [1.5164653976675802e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.86952148888767e-05}
  stable: true
  collocation_multipliers:
  - [0.16240120834948277, 0.11748701388332532]
  - [0.16240120834948277, -0.11748701388332532]
  - [0.10682986836044142, 0.0]
  - [1.5164653976675802e-07, 0.0]
  arclength: 32.95509683073206
  newton_iterations: 4
- parameter: 13.738241767468411
  frequency_hz: 13.7382417675
  initial_state: [-0.3000423009221997, -0.9801542061006676, 79.70799037828272, -99.49128073826625]
  metrics:
    stroke_amplitude_deg: 59.08159029162145
    mean_lift_N: 0.04446755878516737
    mean_lift_gf: 4.534429064478427
    mean_drag_N: 0.028141209078573787
    lift_to_drag: 1.5801580756892275
    lift_coefficient: 1.2805283443376083
    aero_power_W: 0.19516692866015647
    damping_power_W: 0.0034211286072904244
    input_power_W: 0.19857669089932276
    rotation_amplitude_deg: 69.21293142435681
    alpha_midstroke_deg: 24.470130830541333
    flip_phase_deg: -23.674025231746146
    flip_duration: 0.18475
    floquet_multipliers:
    - [0.23311465889214222, 0.0]
    - [0.15232377094063201, 0.13330931555066744]
    - [0.15232377094063201, -0.13330931555066744]
    - [7.294419769191221e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.723918589169326e-05}
  stable: true
  collocation_multipliers:
  - [0.23311465889214222, 0.0]
  - [0.15232377094063201, 0.13330931555066744]
  - [0.15232377094063201, -0.13330931555066744]
  - [7.294419769191221e-08, 0.0]
  arclength: 33.078800188890845
  newton_iterations: 3
- parameter: 13.77324158767394
  frequency_hz: 13.7732415877
  initial_state: [-0.3070094561764219, -0.9678475101455695, 79.13616207553756, -94.06502101616177]
  metrics:
    stroke_amplitude_deg: 58.76304118093049
    mean_lift_N: 0.04426473402163359
    mean_lift_gf: 4.513746694501546
    mean_drag_N: 0.028086644812510185
    lift_to_drag: 1.576006472724626
    lift_coefficient: 1.2820045658331778
    aero_power_W: 0.19388160243431488
    damping_power_W: 0.003418675024915505
    input_power_W: 0.19732004620716798
    rotation_amplitude_deg: 69.19976486055764
    alpha_midstroke_deg: 24.52975811263732
    flip_phase_deg: -23.5873124360777
    flip_duration: 0.18575
    floquet_multipliers:
    - [0.169909015688106, 0.09201298855499897]
    - [0.169909015688106, -0.09201298855499897]
    - [0.04445708572824481, 0.0]
    - [4.5655511290208814e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001001862117792129}
  stable: true
  collocation_multipliers:
  - [0.169909015688106, 0.09201298855499897]
  - [0.169909015688106, -0.09201298855499897]
  - [0.04445708572824481, 0.0]
  - [4.5655511290208814e-07, 0.0]
  arclength: 33.239614554497265
  newton_iterations: 6
- parameter: 13.805021051760834
  frequency_hz: 13.8050210518
  initial_state: [-0.3132345634283858, -0.956334442784868, 78.55954320876339, -88.72936987020701]
  metrics:
    stroke_amplitude_deg: 58.44808816576756
    mean_lift_N: 0.04404771029011224
    mean_lift_gf: 4.491616432738217
    mean_drag_N: 0.02803683272640066
    lift_to_drag: 1.5710658447034591
    lift_coefficient: 1.2835746823221819
    aero_power_W: 0.19262265788331628
    damping_power_W: 0.0034175685386999503
    input_power_W: 0.19604339378821498
    rotation_amplitude_deg: 69.1877570490891
    alpha_midstroke_deg: 24.433068755145996
    flip_phase_deg: -23.501400560157766
    flip_duration: 0.18625
    floquet_multipliers:
    - [0.16971998624429777, 0.11668488241252596]
    - [0.16971998624429777, -0.11668488241252596]
    - [0.06497134098102086, 0.0]
    - [2.6790099459548657e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6156454637605716e-05}
  stable: true
  collocation_multipliers:
  - [0.16971998624429777, 0.11668488241252596]
  - [0.16971998624429777, -0.11668488241252596]
  - [0.06497134098102086, 0.0]
  - [2.6790099459548657e-07, 0.0]
  arclength: 33.400428920103685
  newton_iterations: 4
- parameter: 13.846167049326311
  frequency_hz: 13.8461670493
  initial_state: [-0.32122544381333823, -0.9421094156197979, 77.81377987802493, -81.22885084791136]
  metrics:
    stroke_amplitude_deg: 58.04938308406915
    mean_lift_N: 0.04375491955562878
    mean_lift_gf: 4.461760086841967
    mean_drag_N: 0.02795477050450157
    lift_to_drag: 1.565204033729517
    lift_coefficient: 1.2849466891660482
    aero_power_W: 0.19098434444275394
    damping_power_W: 0.0034186711587539022
    input_power_W: 0.1943985693211094
    rotation_amplitude_deg: 69.17401365703878
    alpha_midstroke_deg: 24.53220073848827
    flip_phase_deg: -23.42679337261956
    flip_duration: 0.18575
    floquet_multipliers:
    - [0.18091185549939875, 0.11498436473928508]
    - [0.18091185549939875, -0.11498436473928508]
    - [0.046303807679667394, 0.0]
    - [4.0564032001864623e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.2871981074576035e-05}
  stable: true
  collocation_multipliers:
  - [0.18091185549939875, 0.11498436473928508]
  - [0.18091185549939875, -0.11498436473928508]
  - [0.046303807679667394, 0.0]
  - [4.0564032001864623e-07, 0.0]
  arclength: 33.60948759539203
  newton_iterations: 6
- parameter: 13.865090135095864
  frequency_hz: 13.8650901351
  initial_state: [-0.32489648561271267, -0.935693188735536, 77.46576054766734, -77.4782476229686]
  metrics:
    stroke_amplitude_deg: 57.86832911480721
    mean_lift_N: 0.04361232762130946
    mean_lift_gf: 4.447219756115438
    mean_drag_N: 0.027909010410018774
    lift_to_drag: 1.5626611972473776
    lift_coefficient: 1.2852705519018994
    aero_power_W: 0.19022431540508522
    damping_power_W: 0.0034204953592885824
    input_power_W: 0.19363800785622412
    rotation_amplitude_deg: 69.16986173119888
    alpha_midstroke_deg: 24.493645223911
    flip_phase_deg: -23.410682446714127
    flip_duration: 0.18550000000000003
    floquet_multipliers:
    - [0.18682162850801257, 0.10598801822665997]
    - [0.18682162850801257, -0.10598801822665997]
    - [0.02722315088670772, 0.0]
    - [7.334831829505864e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.51320911891096e-05}
  stable: true
  collocation_multipliers:
  - [0.18682162850801257, 0.10598801822665997]
  - [0.18682162850801257, -0.10598801822665997]
  - [0.02722315088670772, 0.0]
  - [7.334831829505864e-07, 0.0]
  arclength: 33.714016933036206
  newton_iterations: 5
- parameter: 13.88984023949397
  frequency_hz: 13.8898402395
  initial_state: [-0.329657152430141, -0.9281585039526845, 77.04081909263158, -72.40992278699488]
  metrics:
    stroke_amplitude_deg: 57.64814999970085
    mean_lift_N: 0.043434788962915305
    mean_lift_gf: 4.4291158512759505
    mean_drag_N: 0.027840024876700675
    lift_to_drag: 1.5601562554373252
    lift_coefficient: 1.285242375714652
    aero_power_W: 0.1892653556005567
    damping_power_W: 0.0034235675545100956
    input_power_W: 0.1927088068341703
    rotation_amplitude_deg: 69.16374656965864
    alpha_midstroke_deg: 24.49790282342744
    flip_phase_deg: -23.412834584033657
    flip_duration: 0.1845
    floquet_multipliers:
    - [0.22454189478450098, 0.08315821793891358]
    - [0.22454189478450098, -0.08315821793891358]
    - [0.008073778514688686, 0.0]
    - [2.130243659139357e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010317991912326908}
  stable: true
  collocation_multipliers:
  - [0.22454189478450098, 0.08315821793891358]
  - [0.22454189478450098, -0.08315821793891358]
  - [0.008073778514688686, 0.0]
  - [2.130243659139357e-06, 0.0]
  arclength: 33.84990507197363
  newton_iterations: 4
- parameter: 13.919561674807749
  frequency_hz: 13.9195616748
  initial_state: [-0.3354056256011968, -0.9186135968094958, 76.48199395393416, -65.48497006730874]
  metrics:
    stroke_amplitude_deg: 57.36799997629466
    mean_lift_N: 0.04318148366199827
    mean_lift_gf: 4.403285899058115
    mean_drag_N: 0.027738605545733458
    lift_to_drag: 1.5567287112109396
    lift_coefficient: 1.284752860686092
    aero_power_W: 0.18804084604678284
    damping_power_W: 0.0034309812695061358
    input_power_W: 0.19149576975295263
    rotation_amplitude_deg: 69.15935043737616
    alpha_midstroke_deg: 24.515362175143917
    flip_phase_deg: -23.454972101765915
    flip_duration: 0.18275000000000002
    floquet_multipliers:
    - [0.11675286448093156, 0.022475129878166605]
    - [0.11675286448093156, -0.022475129878166605]
    - [0.0013153569357010936, 0.0]
    - [5.65053484081312e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00012502854081079777}
  stable: true
  collocation_multipliers:
  - [0.11675286448093156, 0.022475129878166605]
  - [0.11675286448093156, -0.022475129878166605]
  - [0.0013153569357010936, 0.0]
  - [5.65053484081312e-05, 0.0]
  arclength: 34.02655965259228
  newton_iterations: 7
- parameter: 13.935228359457861
  frequency_hz: 13.9352283595
  initial_state: [-0.33850209183325564, -0.9131903586096083, 76.1649173870334, -61.245519901775296]
  metrics:
    stroke_amplitude_deg: 57.21691993758426
    mean_lift_N: 0.04302509487560239
    mean_lift_gf: 4.387338680956534
    mean_drag_N: 0.027671875174917683
    lift_to_drag: 1.5548311996796356
    lift_coefficient: 1.2839770967291209
    aero_power_W: 0.18737135665666796
    damping_power_W: 0.0034374554846811904
    input_power_W: 0.1908242793362792
    rotation_amplitude_deg: 69.15909760742325
    alpha_midstroke_deg: 24.501990282902586
    flip_phase_deg: -23.51281620350825
    flip_duration: 0.18125
    floquet_multipliers:
    - [0.6354255467566233, 0.0]
    - [0.1303943846531435, 0.0]
    - [0.009445853627332378, 0.0]
    - [1.3898741562065143e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.105464872635989e-05}
  stable: true
  collocation_multipliers:
  - [0.6354255467566233, 0.0]
  - [0.1303943846531435, 0.0]
  - [0.009445853627332378, 0.0]
  - [1.3898741562065143e-06, 0.0]
  arclength: 34.132552400963476
  newton_iterations: 5
- parameter: 13.952562698813262
  frequency_hz: 13.9525626988
  initial_state: [-0.3420260179675372, -0.9068196501041389, 75.79529481640354, -55.710428185543414]
  metrics:
    stroke_amplitude_deg: 57.04859191683389
    mean_lift_N: 0.04282303353665311
    mean_lift_gf: 4.366734158622273
    mean_drag_N: 0.027573759920867316
    lift_to_drag: 1.5530356998664305
    lift_coefficient: 1.2823074795541258
    aero_power_W: 0.18660651030350137
    damping_power_W: 0.0034484784994817906
    input_power_W: 0.19005815167985624
    rotation_amplitude_deg: 69.16207934195675
    alpha_midstroke_deg: 24.526946026246357
    flip_phase_deg: -23.637002074376795
    flip_duration: 0.17925000000000002
    floquet_multipliers:
    - [0.7355626056556447, 0.0]
    - [0.06524771286177622, 0.013341933894268014]
    - [0.06524771286177622, -0.013341933894268014]
    - [3.6743224634734084e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.664162702374551e-05}
  stable: true
  collocation_multipliers:
  - [0.7355626056556447, 0.0]
  - [0.06524771286177622, 0.013341933894268014]
  - [0.06524771286177622, -0.013341933894268014]
  - [3.6743224634734084e-07, 0.0]
  arclength: 34.27034297384603
  newton_iterations: 5
- parameter: 14.131690443560576
  frequency_hz: 14.1316904436
  initial_state: [-0.36582070090868485, -0.8798886457729219, 72.19957354441308, 9.007949029370032]
  metrics:
    stroke_amplitude_deg: 55.124101925723046
    mean_lift_N: 0.040655110066017255
    mean_lift_gf: 4.1456674874719965
    mean_drag_N: 0.026464024224222782
    lift_to_drag: 1.5362406609651313
    lift_coefficient: 1.2710318312752071
    aero_power_W: 0.1786315329128199
    damping_power_W: 0.003492428354730521
    input_power_W: 0.18210930070745845
    rotation_amplitude_deg: 69.16528118922947
    alpha_midstroke_deg: 24.569585736506518
    flip_phase_deg: -25.371332799252272
    flip_duration: 0.18725000000000003
    floquet_multipliers:
    - [0.14550602209383195, 0.16572982247355797]
    - [0.14550602209383195, -0.16572982247355797]
    - [0.1577822379654288, 0.0]
    - [3.1657930562224116e-07, 0.0]
    stable: true
    periodicity_residual: 0.0008468471215892057
  verification: {status: verified, energy_balance_error: -8.050418092335545e-05}
  stable: true
  collocation_multipliers:
  - [0.12763284268142763, 0.18134064629900304]
  - [0.12763284268142763, -0.18134064629900304]
  - [0.19239628181301383, 0.0]
  - [2.616382628020792e-07, 0.0]
  arclength: 34.44947071859334
  newton_iterations: 4
- parameter: 14.20034457796606
  frequency_hz: 14.200344578
  initial_state: [-0.37373432618091423, -0.8822836460900826, 71.06682134769333, 21.80612861393515]
  metrics:
    stroke_amplitude_deg: 54.432436535718054
    mean_lift_N: 0.040231767376515265
    mean_lift_gf: 4.102498547058911
    mean_drag_N: 0.026385515432065784
    lift_to_drag: 1.5247671579544892
    lift_coefficient: 1.2775219392499768
    aero_power_W: 0.17570980526673852
    damping_power_W: 0.00346929518211897
    input_power_W: 0.1791966839376563
    rotation_amplitude_deg: 69.12524507359673
    alpha_midstroke_deg: 24.554200153566853
    flip_phase_deg: -25.05343848564327
    flip_duration: 0.1985
    floquet_multipliers:
    - [0.17533566846500692, 0.12501835888514992]
    - [0.17533566846500692, -0.12501835888514992]
    - [0.07591808135968202, 0.0]
    - [7.90919937260164e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.812396308036506e-05}
  stable: true
  collocation_multipliers:
  - [0.17533566846500692, 0.12501835888514992]
  - [0.17533566846500692, -0.12501835888514992]
  - [0.07591808135968202, 0.0]
  - [7.90919937260164e-07, 0.0]
  arclength: 34.68233678676485
  newton_iterations: 6
- parameter: 14.269063371830839
  frequency_hz: 14.2690633718
  initial_state: [-0.3810525335008892, -0.8863221672564731, 69.88543863247664, 34.86051913170494]
  metrics:
    stroke_amplitude_deg: 53.71746801770523
    mean_lift_N: 0.03976903061638516
    mean_lift_gf: 4.055312529394356
    mean_drag_N: 0.026302621541416566
    lift_to_drag: 1.5119797299962725
    lift_coefficient: 1.284208602625782
    aero_power_W: 0.1727047208356877
    damping_power_W: 0.0034483720121341373
    input_power_W: 0.1761451865121531
    rotation_amplitude_deg: 69.08988129233157
    alpha_midstroke_deg: 24.6073768190941
    flip_phase_deg: -24.721181456756497
    flip_duration: 0.208
    floquet_multipliers:
    - [0.5681531021198745, 0.0]
    - [0.07419817421825892, 0.20456367368243436]
    - [0.07419817421825892, -0.20456367368243436]
    - [1.1057108228495537e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.488533479270931e-05}
  stable: true
  collocation_multipliers:
  - [0.5681531021198745, 0.0]
  - [0.07419817421825892, 0.20456367368243436]
  - [0.07419817421825892, -0.20456367368243436]
  - [1.1057108228495537e-07, 0.0]
  arclength: 34.91520285493636
  newton_iterations: 5
- parameter: 14.313480580294307
  frequency_hz: 14.3134805803
  initial_state: [-0.38576192795236264, -0.8907356714788593, 69.1535778623071, 43.68938258183283]
  metrics:
    stroke_amplitude_deg: 53.27807804851721
    mean_lift_N: 0.03947077276159611
    mean_lift_gf: 4.0248986923767145
    mean_drag_N: 0.02623104953216837
    lift_to_drag: 1.504734788182655
    lift_coefficient: 1.2876581904079931
    aero_power_W: 0.1707883594345655
    damping_power_W: 0.003437243891719198
    input_power_W: 0.17423582022954254
    rotation_amplitude_deg: 69.0681839740156
    alpha_midstroke_deg: 24.578626443107407
    flip_phase_deg: -24.5407925588981
    flip_duration: 0.21050000000000002
    floquet_multipliers:
    - [0.11809867827078854, 0.1913241575402731]
    - [0.11809867827078854, -0.1913241575402731]
    - [0.21033389632397217, 0.0]
    - [3.364957970198413e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.863836290599667e-05}
  stable: true
  collocation_multipliers:
  - [0.11809867827078854, 0.1913241575402731]
  - [0.11809867827078854, -0.1913241575402731]
  - [0.21033389632397217, 0.0]
  - [3.364957970198413e-07, 0.0]
  arclength: 35.06656579924784
  newton_iterations: 6
- parameter: 14.354587821343559
  frequency_hz: 14.3545878213
  initial_state: [-0.3898636579200848, -0.8954258990367042, 68.44483655018925, 52.13183767011656]
  metrics:
    stroke_amplitude_deg: 52.8550761539376
    mean_lift_N: 0.03917014843743925
    mean_lift_gf: 3.994243542640887
    mean_drag_N: 0.02616006796333426
    lift_to_drag: 1.4973259432024342
    lift_coefficient: 1.2909604262898622
    aero_power_W: 0.16895387629475317
    damping_power_W: 0.0034281452065635454
    input_power_W: 0.17238254573577239
    rotation_amplitude_deg: 69.04516685564559
    alpha_midstroke_deg: 24.64608536242704
    flip_phase_deg: -24.371310706202614
    flip_duration: 0.21075
    floquet_multipliers:
    - [0.12366291442904719, 0.19861105801530077]
    - [0.12366291442904719, -0.19861105801530077]
    - [0.13720082778317175, 0.0]
    - [4.6706741712191214e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.041110997830253e-06}
  stable: true
  collocation_multipliers:
  - [0.12366291442904719, 0.19861105801530077]
  - [0.12366291442904719, -0.19861105801530077]
  - [0.13720082778317175, 0.0]
  - [4.6706741712191214e-07, 0.0]
  arclength: 35.21792874355932
  newton_iterations: 5
- parameter: 14.380078867883848
  frequency_hz: 14.3800788679
  initial_state: [-0.39239912749736977, -0.8990570663960123, 68.0169522217372, 57.54920054615456]
  metrics:
    stroke_amplitude_deg: 52.60012403785437
    mean_lift_N: 0.038983069309345225
    mean_lift_gf: 3.9751667806381614
    mean_drag_N: 0.026109131688305982
    lift_to_drag: 1.4930817989173248
    lift_coefficient: 1.2926844623259144
    aero_power_W: 0.16782330922395977
    damping_power_W: 0.0034234725905943116
    input_power_W: 0.1712531474744409
    rotation_amplitude_deg: 69.03286116334284
    alpha_midstroke_deg: 24.567751937411572
    flip_phase_deg: -24.28077606805834
    flip_duration: 0.21025
    floquet_multipliers:
    - [0.14625827846560713, 0.17310883481848702]
    - [0.14625827846560713, -0.17310883481848702]
    - [0.06836542970102646, 0.0]
    - [1.1671672105327993e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.717105338320794e-05}
  stable: true
  collocation_multipliers:
  - [0.14625827846560713, 0.17310883481848702]
  - [0.14625827846560713, -0.17310883481848702]
  - [0.06836542970102646, 0.0]
  - [1.1671672105327993e-06, 0.0]
  arclength: 35.31631465736178
  newton_iterations: 4
- parameter: 14.412104559652187
  frequency_hz: 14.4121045597
  initial_state: [-0.3954825895139893, -0.9041059859059036, 67.46352300592787, 64.68690099248211]
  metrics:
    stroke_amplitude_deg: 52.272282127891216
    mean_lift_N: 0.038731580383900024
    mean_lift_gf: 3.9495220471720747
    mean_drag_N: 0.026042425231325196
    lift_to_drag: 1.4872493648291882
    lift_coefficient: 1.2947325260807983
    aero_power_W: 0.16638376376251918
    damping_power_W: 0.0034193689219588863
    input_power_W: 0.16978901606956012
    rotation_amplitude_deg: 69.0201083391678
    alpha_midstroke_deg: 24.58005157771512
    flip_phase_deg: -24.174946959358646
    flip_duration: 0.20950000000000002
    floquet_multipliers:
    - [0.16414557128799892, 0.13505887133051467]
    - [0.16414557128799892, -0.13505887133051467]
    - [0.03531802606503069, 0.0]
    - [2.521825011748204e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.314209743790018e-05}
  stable: true
  collocation_multipliers:
  - [0.16414557128799892, 0.13505887133051467]
  - [0.16414557128799892, -0.13505887133051467]
  - [0.03531802606503069, 0.0]
  - [2.521825011748204e-06, 0.0]
  arclength: 35.44421634530498
  newton_iterations: 4
- parameter: 14.453707114227521
  frequency_hz: 14.4537071142
  initial_state: [-0.3995961169136422, -0.9125947979934, 66.79106841464463, 74.45390705211067]
  metrics:
    stroke_amplitude_deg: 51.87375610940456
    mean_lift_N: 0.038413368913482356
    mean_lift_gf: 3.91707350761803
    mean_drag_N: 0.025935539810122702
    lift_to_drag: 1.481109288440163
    lift_coefficient: 1.2964061319951652
    aero_power_W: 0.16454380003462168
    damping_power_W: 0.0034156774998701104
    input_power_W: 0.16797745394521227
    rotation_amplitude_deg: 69.00045585423513
    alpha_midstroke_deg: 24.608116738613983
    flip_phase_deg: -24.082895510769283
    flip_duration: 0.20750000000000002
    floquet_multipliers:
    - [0.13969159043623636, 0.19132138236290425]
    - [0.13969159043623636, -0.19132138236290425]
    - [0.07233626004221462, 0.0]
    - [1.186424681545478e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010701680670988584}
  stable: true
  collocation_multipliers:
  - [0.13969159043623636, 0.19132138236290425]
  - [0.13969159043623636, -0.19132138236290425]
  - [0.07233626004221462, 0.0]
  - [1.186424681545478e-06, 0.0]
  arclength: 35.61048853963114
  newton_iterations: 4
- parameter: 14.478674654495984
  frequency_hz: 14.4786746545
  initial_state: [-0.4019529898493875, -0.9183490072301073, 66.36668161038466, 80.82390815808898]
  metrics:
    stroke_amplitude_deg: 51.62324488769201
    mean_lift_N: 0.03820025153323117
    mean_lift_gf: 3.8953415828270788
    mean_drag_N: 0.02586459386385113
    lift_to_drag: 1.4769322006103718
    lift_coefficient: 1.297270600439495
    aero_power_W: 0.16339984963647647
    damping_power_W: 0.0034154144049386597
    input_power_W: 0.166827802769205
    rotation_amplitude_deg: 68.99097163281367
    alpha_midstroke_deg: 24.61496281697867
    flip_phase_deg: -24.040826175901216
    flip_duration: 0.20600000000000002
    floquet_multipliers:
    - [0.16276005431030188, 0.18565178001452157]
    - [0.16276005431030188, -0.18565178001452157]
    - [0.02519345524342195, 0.0]
    - [3.3381910624363516e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.515970109143456e-05}
  stable: true
  collocation_multipliers:
  - [0.16276005431030188, 0.18565178001452157]
  - [0.16276005431030188, -0.18565178001452157]
  - [0.02519345524342195, 0.0]
  - [3.3381910624363516e-06, 0.0]
  arclength: 35.71856546594314
  newton_iterations: 5
- parameter: 14.509574872142904
  frequency_hz: 14.5095748721
  initial_state: [-0.4048829133497478, -0.9268135492893912, 65.84735588786221, 89.43130258990145]
  metrics:
    stroke_amplitude_deg: 51.31651638460862
    mean_lift_N: 0.03792220345204118
    mean_lift_gf: 3.8669885691893944
    mean_drag_N: 0.025763924670702903
    lift_to_drag: 1.4719109738418035
    lift_coefficient: 1.2977242671990965
    aero_power_W: 0.1619764795681753
    damping_power_W: 0.003417629446547959
    input_power_W: 0.16539841464545596
    rotation_amplitude_deg: 68.98031014644637
    alpha_midstroke_deg: 24.609253473229852
    flip_phase_deg: -24.02364355195857
    flip_duration: 0.20375000000000001
    floquet_multipliers:
    - [0.16589073973583143, 0.1906023989420082]
    - [0.16589073973583143, -0.1906023989420082]
    - [0.020383795704579193, 0.0]
    - [4.27678835736079e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.60318742591303e-05}
  stable: true
  collocation_multipliers:
  - [0.16589073973583143, 0.1906023989420082]
  - [0.16589073973583143, -0.1906023989420082]
  - [0.020383795704579193, 0.0]
  - [4.27678835736079e-06, 0.0]
  arclength: 35.85906547014875
  newton_iterations: 6
- parameter: 14.539436428428987
  frequency_hz: 14.5394364284
  initial_state: [-0.40780874595484695, -0.9369560011022974, 65.37443781852059, 98.58231049258414]
  metrics:
    stroke_amplitude_deg: 51.034844925431315
    mean_lift_N: 0.037648107423954434
    mean_lift_gf: 3.839038552814104
    mean_drag_N: 0.02564806914469501
    lift_to_drag: 1.4678729697569257
    lift_coefficient: 1.2972598455596562
    aero_power_W: 0.16061255020188694
    damping_power_W: 0.003422234051222574
    input_power_W: 0.16405671665969418
    rotation_amplitude_deg: 68.97196822947181
    alpha_midstroke_deg: 24.610826070391546
    flip_phase_deg: -24.056675721911336
    flip_duration: 0.20125000000000004
    floquet_multipliers:
    - [0.216960088232791, 0.15613530791042293]
    - [0.216960088232791, -0.15613530791042293]
    - [-0.0002127567618319442, 0.00019951462450052532]
    - [-0.0002127567618319442, -0.00019951462450052532]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013368795274719416}
  stable: true
  collocation_multipliers:
  - [0.216960088232791, 0.15613530791042293]
  - [0.216960088232791, -0.15613530791042293]
  - [-0.0002127567618319442, 0.00019951462450052532]
  - [-0.0002127567618319442, -0.00019951462450052532]
  arclength: 35.999565474354355
  newton_iterations: 5
- parameter: 14.572525586703964
  frequency_hz: 14.5725255867
  initial_state: [-0.41103505865794965, -0.9516747583675615, 64.83650938942556, 111.1825072039297]
  metrics:
    stroke_amplitude_deg: 50.70928640742936
    mean_lift_N: 0.037283073835944
    mean_lift_gf: 3.8018154860165296
    mean_drag_N: 0.025482148392428947
    lift_to_drag: 1.463105593052007
    lift_coefficient: 1.2953276344496965
    aero_power_W: 0.15902420238507708
    damping_power_W: 0.0034346343664579796
    input_power_W: 0.16246974450739787
    rotation_amplitude_deg: 68.9678781209229
    alpha_midstroke_deg: 24.68053614689795
    flip_phase_deg: -24.19267057493926
    flip_duration: 0.19724999999999998
    floquet_multipliers:
    - [0.5192067320617867, 0.0]
    - [0.1655752935738703, 0.0]
    - [0.018993005141112573, 0.0]
    - [4.133638487812228e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.713715157170062e-05}
  stable: true
  collocation_multipliers:
  - [0.5192067320617867, 0.0]
  - [0.1655752935738703, 0.0]
  - [0.018993005141112573, 0.0]
  - [4.133638487812228e-06, 0.0]
  arclength: 36.18221547982164
  newton_iterations: 7
- parameter: 14.587076089080766
  frequency_hz: 14.5870760891
  initial_state: [-0.41250407547574963, -0.960963571147388, 64.59738061854135, 118.80371042135685]
  metrics:
    stroke_amplitude_deg: 50.55884537158357
    mean_lift_N: 0.03707581184309927
    mean_lift_gf: 3.7806806445727412
    mean_drag_N: 0.025378573968652014
    lift_to_drag: 1.4609099742521332
    lift_coefficient: 1.2932201101108796
    aero_power_W: 0.15828364911945228
    damping_power_W: 0.0034460764578768646
    input_power_W: 0.1617109512226545
    rotation_amplitude_deg: 68.97415206677017
    alpha_midstroke_deg: 24.682359570376523
    flip_phase_deg: -24.339891116089586
    flip_duration: 0.19450000000000003
    floquet_multipliers:
    - [0.1158975154342923, 0.0]
    - [0.027213281857320373, 0.09583846806192606]
    - [0.027213281857320373, -0.09583846806192606]
    - [6.152217983987131e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011609822669830883}
  stable: true
  collocation_multipliers:
  - [0.1158975154342923, 0.0]
  - [0.027213281857320373, 0.09583846806192606]
  - [0.027213281857320373, -0.09583846806192606]
  - [6.152217983987131e-06, 0.0]
  arclength: 36.29180548310202
  newton_iterations: 4
- parameter: 14.72954309334525
  frequency_hz: 14.7295430933
  initial_state: [-0.4176804421860655, -1.1233667573799926, 63.47944432736342, 218.010132650376]
  metrics:
    stroke_amplitude_deg: 49.06868233987365
    mean_lift_N: 0.034893061685166316
    mean_lift_gf: 3.5581020720803043
    mean_drag_N: 0.024029649798779692
    lift_to_drag: 1.4520836540421953
    lift_coefficient: 1.2672558565029324
    aero_power_W: 0.15200315169655274
    damping_power_W: 0.00351024138472472
    input_power_W: 0.15550984641714824
    rotation_amplitude_deg: 69.0048814876267
    alpha_midstroke_deg: 24.83033477962861
    flip_phase_deg: -27.230228669844976
    flip_duration: 0.2005
    floquet_multipliers:
    - [0.10471000978127125, 0.23398640156189535]
    - [0.10471000978127125, -0.23398640156189535]
    - [0.1753056900646563, 0.0]
    - [1.2810750021821812e-06, 0.0]
    stable: true
    periodicity_residual: 0.0001162905871848572
  verification: {status: verified, energy_balance_error: -2.28066853059677e-05}
  stable: true
  collocation_multipliers:
  - [0.3616181963434467, 0.0]
  - [0.04122982339304865, 0.24111195571696592]
  - [0.04122982339304865, -0.24111195571696592]
  - [6.925814396777473e-07, 0.0]
  arclength: 36.4342724873665
  newton_iterations: 3
- parameter: 14.806675542433668
  frequency_hz: 14.8066755424
  initial_state: [-0.4196701495847598, -1.1466726039839636, 62.477677214689784, 223.0890090037892]
  metrics:
    stroke_amplitude_deg: 48.27610215051597
    mean_lift_N: 0.0344242403557031
    mean_lift_gf: 3.5102956010159536
    mean_drag_N: 0.02397241839103516
    lift_to_drag: 1.435993640448748
    lift_coefficient: 1.2781959047402622
    aero_power_W: 0.14881993608772587
    damping_power_W: 0.003471586346090717
    input_power_W: 0.15226689808295746
    rotation_amplitude_deg: 68.95704781977054
    alpha_midstroke_deg: 24.849531755646698
    flip_phase_deg: -26.780834966386035
    flip_duration: 0.27125000000000005
    floquet_multipliers:
    - [0.06696439568445464, 0.24646044241742535]
    - [0.06696439568445464, -0.24646044241742535]
    - [0.22824307044722417, 0.0]
    - [1.0715693666498344e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00016171834567557268}
  stable: true
  collocation_multipliers:
  - [0.06696439568445464, 0.24646044241742535]
  - [0.06696439568445464, -0.24646044241742535]
  - [0.22824307044722417, 0.0]
  - [1.0715693666498344e-06, 0.0]
  arclength: 36.61947959291033
  newton_iterations: 7
- parameter: 14.849597859744792
  frequency_hz: 14.8495978597
  initial_state: [-0.4209137284689947, -1.1602893541819215, 62.18347530338993, 212.90254998202843]
  metrics:
    stroke_amplitude_deg: 47.85550444239762
    mean_lift_N: 0.03416473679670766
    mean_lift_gf: 3.483833602372641
    mean_drag_N: 0.023927114691323633
    lift_to_drag: 1.4278669717371462
    lift_coefficient: 1.2835047139579292
    aero_power_W: 0.1470774617317077
    damping_power_W: 0.0034521118024624185
    input_power_W: 0.1505172478943966
    rotation_amplitude_deg: 68.92898396014985
    alpha_midstroke_deg: 24.78192839694647
    flip_phase_deg: -26.551094466974664
    flip_duration: 0.26875
    floquet_multipliers:
    - [0.3935707134844585, 0.0]
    - [0.03091353973347983, 0.24460691512755078]
    - [0.03091353973347983, -0.24460691512755078]
    - [7.831826289802e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.18885539426554e-05}
  stable: true
  collocation_multipliers:
  - [0.3935707134844585, 0.0]
  - [0.03091353973347983, 0.24460691512755078]
  - [0.03091353973347983, -0.24460691512755078]
  - [7.831826289802e-07, 0.0]
  arclength: 36.73060385623663
  newton_iterations: 3
- parameter: 14.9081181158113
  frequency_hz: 14.9081181158
  initial_state: [-0.42241689891408424, -1.1767484564833361, 62.013636628030824, 181.8158534333585]
  metrics:
    stroke_amplitude_deg: 47.28191513769233
    mean_lift_N: 0.033802927497516684
    mean_lift_gf: 3.446939321533519
    mean_drag_N: 0.023861411301112745
    lift_to_drag: 1.4166357165948658
    lift_coefficient: 1.290717257357517
    aero_power_W: 0.14470490761266958
    damping_power_W: 0.0034266458829791714
    input_power_W: 0.1481278671503143
    rotation_amplitude_deg: 68.89196671658999
    alpha_midstroke_deg: 24.807824197401004
    flip_phase_deg: -26.234755781782308
    flip_duration: 0.2655
    floquet_multipliers:
    - [0.11191747451368061, 0.23144575213652668]
    - [0.11191747451368061, -0.23144575213652668]
    - [0.1237789775771279, 0.0]
    - [2.4179886895438052e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.4886237852146855e-05}
  stable: true
  collocation_multipliers:
  - [0.11191747451368061, 0.23144575213652668]
  - [0.11191747451368061, -0.23144575213652668]
  - [0.1237789775771279, 0.0]
  - [2.4179886895438052e-06, 0.0]
  arclength: 36.875065398560814
  newton_iterations: 4
- parameter: 14.984582552095478
  frequency_hz: 14.9845825521
  initial_state: [-0.4242264902467429, -1.1929914680175984, 62.07651518443303, 114.844491807864]
  metrics:
    stroke_amplitude_deg: 46.54034204472414
    mean_lift_N: 0.03331689108238223
    mean_lift_gf: 3.3973774002724912
    mean_drag_N: 0.02376535613489409
    lift_to_drag: 1.4019100279109158
    lift_coefficient: 1.299656554372177
    aero_power_W: 0.14163146254102468
    damping_power_W: 0.0033965990584823164
    input_power_W: 0.14502015849924446
    rotation_amplitude_deg: 68.8491950914695
    alpha_midstroke_deg: 24.779522966806837
    flip_phase_deg: -25.83240848384476
    flip_duration: 0.261
    floquet_multipliers:
    - [0.5077371255774255, 0.0]
    - [-0.001823803933874908, 0.2478727436066479]
    - [-0.001823803933874908, -0.2478727436066479]
    - [7.52930365629672e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.44965634041774e-05}
  stable: true
  collocation_multipliers:
  - [0.5077371255774255, 0.0]
  - [-0.001823803933874908, 0.2478727436066479]
  - [-0.001823803933874908, -0.2478727436066479]
  - [7.52930365629672e-07, 0.0]
  arclength: 37.06286540358226
  newton_iterations: 7
- parameter: 15.0
  frequency_hz: 15.0
  initial_state: [-0.42477001320425517, -1.1955927267353108, 62.16650767724617, 96.05906978842741]
  metrics:
    stroke_amplitude_deg: 46.40431932595531
    mean_lift_N: 0.033224165430286764
    mean_lift_gf: 3.387922015192422
    mean_drag_N: 0.023738303064570414
    lift_to_drag: 1.3996015359612655
    lift_coefficient: 1.3009701146562398
    aero_power_W: 0.14102842024439932
    damping_power_W: 0.003391402015595922
    input_power_W: 0.14443202389378199
    rotation_amplitude_deg: 68.84043170216988
    alpha_midstroke_deg: 24.856903529429864
    flip_phase_deg: -25.768325502961805
    flip_duration: 0.26
    floquet_multipliers:
    - [0.09569550129068664, 0.2370618936617997]
    - [0.09569550129068664, -0.2370618936617997]
    - [0.1457353244631328, 0.0]
    - [2.5378258077382555e-06, 0.0]
    stable: true
    periodicity_residual: 0.009434276357606993
  verification: {status: verified, energy_balance_error: 8.448011360496497e-05}
  stable: true
  collocation_multipliers:
  - [0.05429532029849721, 0.24933428878993463]
  - [0.05429532029849721, -0.24933428878993463]
  - [0.23050975159101864, 0.0]
  - [1.6349471361032606e-06, 0.0]
  arclength: 37.10368457388891
  newton_iterations: 4
