format: thorax-ocp-result/1
name: sweep_case_a
status: {success: true, message: 'branch traced from 5 to 15: 193 points (173 unverified, 20 verified),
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
    solve_time_s: 0.051752141999713785
    start: harmonic balance + CVODES cycles
    mesh: adapted
    attempts: ['adapted (Newton): Newton_Converged (2 it)']
    total_time_s: 0.09182050500021433
  continuation:
    corrector: Newton (condensed collocation)
    time_s: 3.3627378279998084
    jacobian_evaluations: 1102
    rejected_steps: 61
    event_mesh_renewals: 41
    folds_stepped_over: 1
    points: 193
    continuation_time_s: 3.362818880999839
    start_time_s: 0.15556935299991892
    start: harmonic balance + CVODES cycles
    verification_time_s: 5.098708823000379
    total_time_s: 8.617097057000137
    retraced_folds: []
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 0.29134516999965854
  wall_time_s: 8.916548167000656
  date: '2026-12-17T09:44:58Z'
sweep:
  parameter: frequency_hz
  key_path: model.excitation.frequency_hz
  points: 193
  special_points:
  - kind: fold
    parameter: 12.114428183705934
    frequency_hz: 12.1144281837
    between_points: [102, 103]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 70.87788082005481
    mean_lift_gf: 5.064347695064514
    aero_power_W: 0.21382903215433752
    collocation_multipliers:
    - [0.9998415069460426, 0.0]
    - [0.1543850473029442, 0.0]
    - [0.10814552049985818, 0.0]
    - [5.729461189373466e-10, 0.0]
    floquet_multipliers:
    - [0.8824709232945556, 0.0]
    - [0.15744621157915561, 0.0]
    - [0.10778309887096384, 0.0]
    - [1.47266799839424e-09, 0.0]
    periodicity_residual: 0.004528819406578605
  - kind: fold
    parameter: 12.098623118161571
    frequency_hz: 12.0986231182
    between_points: [106, 107]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 70.97297894700974
    mean_lift_gf: 5.042318629034547
    aero_power_W: 0.21371799085246423
    collocation_multipliers:
    - [1.000007960999243, 0.0]
    - [0.1746353562603217, 0.0]
    - [0.08495210071330485, 0.0]
    - [4.927988128822797e-10, 0.0]
    floquet_multipliers:
    - [1.2262264776047744, 0.0]
    - [0.17428038578236354, 0.0]
    - [0.08816726798144987, 0.0]
    - [1.222323904786089e-09, 0.0]
    periodicity_residual: 0.002101686786284643
  - kind: fold
    parameter: 12.847330754001034
    frequency_hz: 12.847330754
    between_points: [130, 131]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 66.83724169945074
    mean_lift_gf: 5.039810418170436
    aero_power_W: 0.2182249732542742
    collocation_multipliers:
    - [0.9999999949111986, 0.0]
    - [0.12720306274445298, 0.047910119525523535]
    - [0.12720306274445298, -0.047910119525523535]
    - [1.9558341370216114e-09, 0.0]
    floquet_multipliers:
    - [1.061961744251446, 0.0]
    - [0.127676894747498, 0.04693303124629096]
    - [0.127676894747498, -0.04693303124629096]
    - [3.9695019891905405e-09, 0.0]
    periodicity_residual: 0.0019924614249834526
  - kind: fold
    parameter: 12.822909440163498
    frequency_hz: 12.8229094402
    between_points: [134, 135]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 67.02755312687741
    mean_lift_gf: 5.010216417186778
    aero_power_W: 0.2185775229086739
    collocation_multipliers:
    - [1.0000159291605386, 0.0]
    - [0.1857059847063569, 0.0]
    - [0.08327008028703174, 0.0]
    - [1.228812676095319e-09, 0.0]
    floquet_multipliers:
    - [0.7694375907018511, 0.0]
    - [0.1917364660660448, 0.0]
    - [0.07358442313487107, 0.0]
    - [7.71031600858872e-09, 0.0]
    periodicity_residual: 0.0020712642560400396
  - kind: fold
    parameter: 13.420321223613582
    frequency_hz: 13.4203212236
    between_points: [150, 151]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 62.20280815732457
    mean_lift_gf: 4.770486098327746
    aero_power_W: 0.2064615192575616
    collocation_multipliers:
    - [0.21701139163011568, 0.0]
    - [0.019002492416532638, 0.07363210999633109]
    - [0.019002492416532638, -0.07363210999633109]
    - [3.9337324983869863e-07, 0.0]
    floquet_multipliers:
    - [0.26026643621782275, 0.0]
    - [0.052666005203158256, 0.10188855288877258]
    - [0.052666005203158256, -0.10188855288877258]
    - [8.525320625434483e-08, 0.0]
    periodicity_residual: 0.043725945825191355
  - kind: fold
    parameter: 13.977062768665856
    frequency_hz: 13.9770627687
    between_points: [155, 156]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 56.83421947154207
    mean_lift_gf: 4.317589311987046
    aero_power_W: 0.18548173682883057
    collocation_multipliers:
    - [0.9999962294743003, 0.0]
    - [0.1029690018558771, 0.11836830790097717]
    - [0.1029690018558771, -0.11836830790097717]
    - [7.674232076226504e-08, 0.0]
    floquet_multipliers:
    - [1.053978694446663, 0.0]
    - [0.10405368457643147, 0.11875794419234194]
    - [0.10405368457643147, -0.11875794419234194]
    - [5.2261099135651945e-08, 0.0]
    periodicity_residual: 0.004801223447473587
  - kind: fold
    parameter: 13.921274022741933
    frequency_hz: 13.9212740227
    between_points: [160, 161]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 57.369321590076765
    mean_lift_gf: 4.278426808237687
    aero_power_W: 0.18760580178264408
    collocation_multipliers:
    - [1.0001573640498724, 0.0]
    - [0.2335578209895678, 0.0]
    - [0.09765046101919767, 0.0]
    - [4.048962403070069e-08, 0.0]
    floquet_multipliers:
    - [0.8977849954977776, 0.0]
    - [0.2488509882306989, 0.0]
    - [0.09040064362028162, 0.0]
    - [7.596229396956993e-08, 0.0]
    periodicity_residual: 0.0006996215825674183
  - kind: fold
    parameter: 14.612343681428932
    frequency_hz: 14.6123436814
    between_points: [174, 175]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 50.338143248063275
    mean_lift_gf: 3.723685534533302
    aero_power_W: 0.15691850403693086
    collocation_multipliers:
    - [0.9999928708672507, 0.0]
    - [0.0805318602635116, 0.15823122015920624]
    - [0.0805318602635116, -0.15823122015920624]
    - [3.301618808278983e-07, 0.0]
    floquet_multipliers:
    - [1.012355775654067, 0.0]
    - [0.08009943365752187, 0.1577516814751025]
    - [0.08009943365752187, -0.1577516814751025]
    - [2.6269315483858357e-07, 0.0]
    periodicity_residual: 0.0003923165420449786
  - kind: fold
    parameter: 14.532996665523584
    frequency_hz: 14.5329966655
    between_points: [178, 179]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 51.13607045690707
    mean_lift_gf: 3.680027183763114
    aero_power_W: 0.16020921013314818
    collocation_multipliers:
    - [1.0000113058313984, 0.0]
    - [0.2747724935810295, 0.0]
    - [0.12466356163312992, 0.0]
    - [2.3267328705658097e-07, 0.0]
    floquet_multipliers:
    - [1.188744007526641, 0.0]
    - [0.22047407084619786, 0.0]
    - [0.15035666693152158, 0.0]
    - [2.469400250351141e-07, 0.0]
    periodicity_residual: 0.0031393351683480777
  peaks:
    stroke_amplitude: {value_deg: 72.3248652862428, parameter: 11.30822031238577, frequency_hz: 11.308220312412,
      stable: true}
    mean_lift: {value_gf: 5.102446923750458, parameter: 12.55949823776989, frequency_hz: 12.559498237772186,
      stable: true}
  jumps: []
  hysteresis_band: null
orbits:
- parameter: 5.0
  frequency_hz: 5.0
  initial_state: [0.589959802805939, 0.10220760768081812, 1.4582748878255671, 36.31082007757571]
  metrics:
    stroke_amplitude_deg: 33.95149910686512
    mean_lift_N: 0.0028898720749232455
    mean_lift_gf: 0.29468494082313995
    mean_drag_N: 0.00413462778317369
    lift_to_drag: 0.6989437082302521
    lift_coefficient: 1.9025376976558361
    aero_power_W: 0.006255181265021092
    damping_power_W: 8.496801027595449e-05
    input_power_W: 0.00634014927530713
    rotation_amplitude_deg: 46.676148725007906
    alpha_midstroke_deg: 44.59666656893715
    flip_phase_deg: 11.532303156486794
    flip_duration: 0.39325
    floquet_multipliers:
    - [0.054613671954735474, 0.0]
    - [0.017336972537240536, 0.0]
    - [-0.0004409796286137795, 0.0012465181510172845]
    - [-0.0004409796286137795, -0.0012465181510172845]
    stable: true
    periodicity_residual: 2.1105302283542277e-08
  verification: {status: verified, energy_balance_error: 1.5904242943905882e-12}
  stable: true
  collocation_multipliers:
  - [0.05461585106895358, 0.0]
  - [0.0173290137255276, 0.0]
  - [-0.000440989554996449, 0.0012469229737424815]
  - [-0.000440989554996449, -0.0012469229737424815]
  arclength: 0.0
  newton_iterations: 1
- parameter: 5.036853758376251
  frequency_hz: 5.03685375838
  initial_state: [0.5930065367106083, 0.09285823527365777, 1.3404349754039635, 38.12923640436163]
  metrics:
    stroke_amplitude_deg: 34.09589437204646
    mean_lift_N: 0.0029584141310217333
    mean_lift_gf: 0.30167428541058705
    mean_drag_N: 0.004192716980381355
    lift_to_drag: 0.7056078778665013
    lift_coefficient: 1.903043354415432
    aero_power_W: 0.006380865531208134
    damping_power_W: 9.00116168511767e-05
    input_power_W: 0.006470877148070517
    rotation_amplitude_deg: 46.9648869695008
    alpha_midstroke_deg: 44.41678574677639
    flip_phase_deg: 10.095052604935862
    flip_duration: 0.39325
    floquet_multipliers:
    - [0.030131371163495308, 0.009731277349770745]
    - [0.030131371163495308, -0.009731277349770745]
    - [-0.00025475835265528985, 0.0012475291440638958]
    - [-0.00025475835265528985, -0.0012475291440638958]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7317195477912825e-12}
  stable: true
  collocation_multipliers:
  - [0.030131371163495308, 0.009731277349770745]
  - [0.030131371163495308, -0.009731277349770745]
  - [-0.00025475835265528985, 0.0012475291440638958]
  - [-0.00025475835265528985, -0.0012475291440638958]
  arclength: 0.05
  newton_iterations: 2
- parameter: 5.095765721984044
  frequency_hz: 5.09576572198
  initial_state: [0.5981498557562176, 0.07385823843849351, 1.20615888915144, 40.87365546015453]
  metrics:
    stroke_amplitude_deg: 34.35893570337546
    mean_lift_N: 0.003070907022768643
    mean_lift_gf: 0.3131453679664965
    mean_drag_N: 0.004287327742346529
    lift_to_drag: 0.716275313509828
    lift_coefficient: 1.9005571224136586
    aero_power_W: 0.006588576128228045
    damping_power_W: 9.808131014784992e-05
    input_power_W: 0.006686657438387293
    rotation_amplitude_deg: 47.33847293035099
    alpha_midstroke_deg: 44.15546932599031
    flip_phase_deg: 8.026001232647713
    flip_duration: 0.39325
    floquet_multipliers:
    - [0.016481361137639344, 0.031441208808558344]
    - [0.016481361137639344, -0.031441208808558344]
    - [5.687343103453812e-06, 0.0011193642183984752]
    - [5.687343103453812e-06, -0.0011193642183984752]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7045967905547814e-12}
  stable: true
  collocation_multipliers:
  - [0.016481361137639344, 0.031441208808558344]
  - [0.016481361137639344, -0.031441208808558344]
  - [5.687343103453812e-06, 0.0011193642183984752]
  - [5.687343103453812e-06, -0.0011193642183984752]
  arclength: 0.13
  newton_iterations: 2
- parameter: 5.191046309755841
  frequency_hz: 5.19104630976
  initial_state: [0.6066257846161436, 0.03553360235613155, 1.1365254176151172, 44.67065680826078]
  metrics:
    stroke_amplitude_deg: 34.82357241213578
    mean_lift_N: 0.003259873831512766
    mean_lift_gf: 0.33241461982560466
    mean_drag_N: 0.004439606398421199
    lift_to_drag: 0.7342709102933165
    lift_coefficient: 1.8925916211771108
    aero_power_W: 0.006938076904360674
    damping_power_W: 0.00011083297673981248
    input_power_W: 0.00704890988112828
    rotation_amplitude_deg: 47.769064060018174
    alpha_midstroke_deg: 43.91168297923675
    flip_phase_deg: 5.365140449550544
    flip_duration: 0.392
    floquet_multipliers:
    - [-0.01366555405870013, 0.044866245929375694]
    - [-0.01366555405870013, -0.044866245929375694]
    - [0.00018369064035651838, 0.0008127225956086158]
    - [0.00018369064035651838, -0.0008127225956086158]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.942949485142637e-12}
  stable: true
  collocation_multipliers:
  - [-0.01366555405870013, 0.044866245929375694]
  - [-0.01366555405870013, -0.044866245929375694]
  - [0.00018369064035651838, 0.0008127225956086158]
  - [0.00018369064035651838, -0.0008127225956086158]
  arclength: 0.258
  newton_iterations: 2
- parameter: 5.349474751638846
  frequency_hz: 5.34947475164
  initial_state: [0.6196052285042966, -0.03602980238883499, 1.3505360559706607, 49.026005902829624]
  metrics:
    stroke_amplitude_deg: 35.576321043674355
    mean_lift_N: 0.0035890530657307356
    mean_lift_gf: 0.3659815600363769
    mean_drag_N: 0.004675609634327526
    lift_to_drag: 0.7676117867882986
    lift_coefficient: 1.8799577776681857
    aero_power_W: 0.00753834157334665
    damping_power_W: 0.00013087454042856958
    input_power_W: 0.00766921611541199
    rotation_amplitude_deg: 48.25783298629422
    alpha_midstroke_deg: 43.59237052092077
    flip_phase_deg: 2.4087566714099737
    flip_duration: 0.38725000000000004
    floquet_multipliers:
    - [-0.06830400420119206, 0.02643718055454377]
    - [-0.06830400420119206, -0.02643718055454377]
    - [0.00019212725808109762, 0.0005000051028144507]
    - [0.00019212725808109762, -0.0005000051028144507]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.1342083745468486e-10}
  stable: true
  collocation_multipliers:
  - [-0.06830400420119206, 0.02643718055454377]
  - [-0.06830400420119206, -0.02643718055454377]
  - [0.00019212725808109762, 0.0005000051028144507]
  - [0.00019212725808109762, -0.0005000051028144507]
  arclength: 0.4628000000000001
  newton_iterations: 2
- parameter: 5.622108037989751
  frequency_hz: 5.62210803799
  initial_state: [0.6375863431327105, -0.1490329152691804, 2.1678329967123267, 52.64348865050032]
  metrics:
    stroke_amplitude_deg: 36.681806282845876
    mean_lift_N: 0.0041847566313165975
    mean_lift_gf: 0.4267264184320433
    mean_drag_N: 0.005015930458428015
    lift_to_drag: 0.83429319166201
    lift_coefficient: 1.8667363196541509
    aero_power_W: 0.008581633065900547
    damping_power_W: 0.00016425258789721551
    input_power_W: 0.008745885653814664
    rotation_amplitude_deg: 49.176905863511394
    alpha_midstroke_deg: 42.73172098302099
    flip_phase_deg: -0.5626578888033728
    flip_duration: 0.20875000000000002
    floquet_multipliers:
    - [-0.09316054442867348, 0.09080980132185223]
    - [-0.09316054442867348, -0.09080980132185223]
    - [0.0001365967346210781, 0.00029490115072767776]
    - [0.0001365967346210781, -0.00029490115072767776]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9324891932365132e-12}
  stable: true
  collocation_multipliers:
  - [-0.09316054442867348, 0.09080980132185223]
  - [-0.09316054442867348, -0.09080980132185223]
  - [0.0001365967346210781, 0.00029490115072767776]
  - [0.0001365967346210781, -0.00029490115072767776]
  arclength: 0.7904800000000003
  newton_iterations: 3
- parameter: 6.000436734829308
  frequency_hz: 6.00043673483
  initial_state: [0.6587888717319036, -0.2719323957793849, 3.4249287312376278, 54.792653252472896]
  metrics:
    stroke_amplitude_deg: 38.0440896811096
    mean_lift_N: 0.0050585575865101165
    mean_lift_gf: 0.5158293185246865
    mean_drag_N: 0.005385046598987008
    lift_to_drag: 0.9393711815718906
    lift_coefficient: 1.8416163147207887
    aero_power_W: 0.010029102766214324
    damping_power_W: 0.00021549715440346865
    input_power_W: 0.010244599920638515
    rotation_amplitude_deg: 53.53323911740421
    alpha_midstroke_deg: 40.59208862402118
    flip_phase_deg: -3.2115335587252263
    flip_duration: 0.22000000000000003
    floquet_multipliers:
    - [0.09708970132003818, 0.201987270915428]
    - [0.09708970132003818, -0.201987270915428]
    - [0.00010496702294297264, 0.00019139777682098758]
    - [0.00010496702294297264, -0.00019139777682098758]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0227298408571203e-12}
  stable: true
  collocation_multipliers:
  - [0.09708970132003818, 0.201987270915428]
  - [0.09708970132003818, -0.201987270915428]
  - [0.00010496702294297264, 0.00019139777682098758]
  - [0.00010496702294297264, -0.00019139777682098758]
  arclength: 1.2164640000000004
  newton_iterations: 3
- parameter: 6.461298587209425
  frequency_hz: 6.46129858721
  initial_state: [0.686746642049751, -0.39187741754022054, 4.83861163759407, 56.69849510611671]
  metrics:
    stroke_amplitude_deg: 39.82612361665354
    mean_lift_N: 0.00619148618820236
    mean_lift_gf: 0.6313558848538859
    mean_drag_N: 0.005728557700187522
    lift_to_drag: 1.0808106529152504
    lift_coefficient: 1.7739108205062026
    aero_power_W: 0.011812417645247092
    damping_power_W: 0.00029293681740067876
    input_power_W: 0.012105354462676906
    rotation_amplitude_deg: 60.0190280970704
    alpha_midstroke_deg: 37.00979050529033
    flip_phase_deg: -5.778024361875186
    flip_duration: 0.259
    floquet_multipliers:
    - [0.47002664482930206, 0.0]
    - [0.2589222903059843, 0.0]
    - [0.0001103013859747276, 0.00012200024937303224]
    - [0.0001103013859747276, -0.00012200024937303224]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.406777737016571e-12}
  stable: true
  collocation_multipliers:
  - [0.47002664482930206, 0.0]
  - [0.2589222903059843, 0.0]
  - [0.0001103013859747276, 0.00012200024937303224]
  - [0.0001103013859747276, -0.00012200024937303224]
  arclength: 1.7164640000000004
  newton_iterations: 3
- parameter: 6.695024527475416
  frequency_hz: 6.69502452748
  initial_state: [0.7034150243147625, -0.44679854439025446, 5.526614094852394, 57.689303048103824]
  metrics:
    stroke_amplitude_deg: 40.866976580724405
    mean_lift_N: 0.006794686063216284
    mean_lift_gf: 0.6928651540756817
    mean_drag_N: 0.005869901601586424
    lift_to_drag: 1.1575468422468826
    lift_coefficient: 1.721997847183826
    aero_power_W: 0.012736358163154288
    damping_power_W: 0.00034032724281561107
    input_power_W: 0.013076685406008226
    rotation_amplitude_deg: 63.07580836574711
    alpha_midstroke_deg: 35.00330225892708
    flip_phase_deg: -6.964309486717296
    flip_duration: 0.39475000000000005
    floquet_multipliers:
    - [0.354010625108915, 0.19562623674325114]
    - [0.354010625108915, -0.19562623674325114]
    - [0.00012762486692110436, 7.678640532149447e-05]
    - [0.00012762486692110436, -7.678640532149447e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.930935866248891e-12}
  stable: true
  collocation_multipliers:
  - [0.354010625108915, 0.19562623674325114]
  - [0.354010625108915, -0.19562623674325114]
  - [0.00012762486692110436, 7.678640532149447e-05]
  - [0.00012762486692110436, -7.678640532149447e-05]
  arclength: 1.9664640000000004
  newton_iterations: 2
- parameter: 6.788888967236679
  frequency_hz: 6.78888896724
  initial_state: [0.7107938777037679, -0.4687599476424897, 5.812618525059187, 58.09180644383696]
  metrics:
    stroke_amplitude_deg: 41.325136400896525
    mean_lift_N: 0.007044680909116586
    mean_lift_gf: 0.7183575338282274
    mean_drag_N: 0.005925775620173212
    lift_to_drag: 1.1888200567591976
    lift_coefficient: 1.6980399139169022
    aero_power_W: 0.013122837048783705
    damping_power_W: 0.0003614528802484599
    input_power_W: 0.013484289929070794
    rotation_amplitude_deg: 64.27635042077527
    alpha_midstroke_deg: 34.213294289020695
    flip_phase_deg: -7.429805693040449
    flip_duration: 0.3965
    floquet_multipliers:
    - [0.29014378252102524, 0.26594830744292397]
    - [0.29014378252102524, -0.26594830744292397]
    - [0.00015217539837165896, 3.3009174054715473e-05]
    - [0.00015217539837165896, -3.3009174054715473e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8648003230577798e-12}
  stable: true
  collocation_multipliers:
  - [0.29014378252102524, 0.26594830744292397]
  - [0.29014378252102524, -0.26594830744292397]
  - [0.00015217539837165896, 3.3009174054715473e-05]
  - [0.00015217539837165896, -3.3009174054715473e-05]
  arclength: 2.0664640000000003
  newton_iterations: 2
- parameter: 6.826188827088937
  frequency_hz: 6.82618882709
  initial_state: [0.7139873865563412, -0.47859339670689544, 5.950233864633603, 58.238061233496346]
  metrics:
    stroke_amplitude_deg: 41.52628369062604
    mean_lift_N: 0.007150118254761008
    mean_lift_gf: 0.7291091509089248
    mean_drag_N: 0.005956920977571916
    lift_to_drag: 1.2003043655743522
    lift_coefficient: 1.6881967792220802
    aero_power_W: 0.013300446845615547
    damping_power_W: 0.00037089751183334776
    input_power_W: 0.013671344357781235
    rotation_amplitude_deg: 64.76531105996872
    alpha_midstroke_deg: 33.954903175215414
    flip_phase_deg: -7.621666478288398
    flip_duration: 0.39875
    floquet_multipliers:
    - [0.1788474292498251, 0.16356950668661027]
    - [0.1788474292498251, -0.16356950668661027]
    - [0.0002992622970622768, 0.0]
    - [0.00021242759421021017, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.4309300423954066e-11}
  stable: true
  collocation_multipliers:
  - [0.1788474292498251, 0.16356950668661027]
  - [0.1788474292498251, -0.16356950668661027]
  - [0.0002992622970622768, 0.0]
  - [0.00021242759421021017, 0.0]
  arclength: 2.1064640000000003
  newton_iterations: 2
- parameter: 6.8359269112295005
  frequency_hz: 6.83592691123
  initial_state: [0.7173345253431228, -0.4955648028055714, 6.271471371302327, 58.18412026588153]
  metrics:
    stroke_amplitude_deg: 41.77255874953303
    mean_lift_N: 0.0072466054118941895
    mean_lift_gf: 0.7389481027562103
    mean_drag_N: 0.006093372449883023
    lift_to_drag: 1.1892602120576603
    lift_coefficient: 1.6860490578923404
    aero_power_W: 0.013643237143799593
    damping_power_W: 0.0003841984505851427
    input_power_W: 0.01402743348566385
    rotation_amplitude_deg: 65.0966970187638
    alpha_midstroke_deg: 34.26071087283166
    flip_phase_deg: -7.789065371459059
    flip_duration: 0.42000000000000004
    floquet_multipliers:
    - [0.6056052531321519, 0.0]
    - [0.26402895089776196, 0.0]
    - [0.0014840664888782597, 0.0]
    - [1.3550549475564072e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.5032834677968203e-07}
  stable: true
  collocation_multipliers:
  - [0.6056052531321519, 0.0]
  - [0.26402895089776196, 0.0]
  - [0.0014840664888782597, 0.0]
  - [1.3550549475564072e-05, 0.0]
  arclength: 2.1384640000000004
  newton_iterations: 8
- parameter: 6.837953389420617
  frequency_hz: 6.83795338942
  initial_state: [0.7181782342310908, -0.4990652724581487, 6.337917170914239, 58.19114993334919]
  metrics:
    stroke_amplitude_deg: 41.83192982122589
    mean_lift_N: 0.007268232511439522
    mean_lift_gf: 0.7411534531608166
    mean_drag_N: 0.006124523641688174
    lift_to_drag: 1.1867425022195024
    lift_coefficient: 1.685284825731483
    aero_power_W: 0.013719596173507646
    damping_power_W: 0.00038735027663313676
    input_power_W: 0.014106940696295965
    rotation_amplitude_deg: 65.1248164818587
    alpha_midstroke_deg: 34.243801537221685
    flip_phase_deg: -7.824394086202477
    flip_duration: 0.42375
    floquet_multipliers:
    - [0.36161534180443805, 0.0]
    - [0.23844511863373594, 0.0]
    - [0.0022548566219905836, 0.0]
    - [1.4691578482328182e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.078733257281768e-07}
  stable: true
  collocation_multipliers:
  - [0.36161534180443805, 0.0]
  - [0.23844511863373594, 0.0]
  - [0.0022548566219905836, 0.0]
  - [1.4691578482328182e-05, 0.0]
  arclength: 2.1576640000000005
  newton_iterations: 8
- parameter: 6.839538416878772
  frequency_hz: 6.83953841688
  initial_state: [0.7186726312763005, -0.5009582989261291, 6.3732955276703604, 58.19916858999742]
  metrics:
    stroke_amplitude_deg: 41.8659937890287
    mean_lift_N: 0.007280957086052958
    mean_lift_gf: 0.7424509986644734
    mean_drag_N: 0.006141029265530361
    lift_to_drag: 1.1856248800052167
    lift_coefficient: 1.6847080326602373
    aero_power_W: 0.013761437509018658
    damping_power_W: 0.000389132426734403
    input_power_W: 0.014150563048640697
    rotation_amplitude_deg: 65.13905055112005
    alpha_midstroke_deg: 34.22016141625366
    flip_phase_deg: -7.844889431897318
    flip_duration: 0.42575
    floquet_multipliers:
    - [0.26144227222657285, 0.0]
    - [0.22534377444217324, 0.0]
    - [0.003025716631931162, 0.0]
    - [1.6384906225006723e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.867023552863742e-07}
  stable: true
  collocation_multipliers:
  - [0.26144227222657285, 0.0]
  - [0.22534377444217324, 0.0]
  - [0.003025716631931162, 0.0]
  - [1.6384906225006723e-05, 0.0]
  arclength: 2.1691840000000004
  newton_iterations: 2
- parameter: 6.842871933681178
  frequency_hz: 6.84287193368
  initial_state: [0.7195513981415094, -0.5041210704598484, 6.431711444614412, 58.21807664214365]
  metrics:
    stroke_amplitude_deg: 41.92572396179879
    mean_lift_N: 0.007303685689690134
    mean_lift_gf: 0.7447686712271911
    mean_drag_N: 0.006168159653365969
    lift_to_drag: 1.1840947867982805
    lift_coefficient: 1.6835138009573798
    aero_power_W: 0.013832284375466637
    damping_power_W: 0.00039222101444953407
    input_power_W: 0.014224495944357565
    rotation_amplitude_deg: 65.16151681454082
    alpha_midstroke_deg: 34.16353230332009
    flip_phase_deg: -7.881108366385114
    flip_duration: 0.4285
    floquet_multipliers:
    - [0.205103899780882, 0.0]
    - [0.14884855124277754, 0.0]
    - [0.005145308187734648, 0.0]
    - [1.9092711296553276e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.640346795870625e-07}
  stable: true
  collocation_multipliers:
  - [0.205103899780882, 0.0]
  - [0.14884855124277754, 0.0]
  - [0.005145308187734648, 0.0]
  - [1.9092711296553276e-05, 0.0]
  arclength: 2.1876160000000002
  newton_iterations: 2
- parameter: 6.850223639616704
  frequency_hz: 6.85022363962
  initial_state: [0.7211741334091714, -0.5094978542190496, 6.529580768247054, 58.26218097834411]
  metrics:
    stroke_amplitude_deg: 42.03399040385198
    mean_lift_N: 0.0073459725672149236
    mean_lift_gf: 0.7490807326880151
    mean_drag_N: 0.006213184063669767
    lift_to_drag: 1.1823201263533927
    lift_coefficient: 1.6809358185244803
    aero_power_W: 0.013955073490731275
    damping_power_W: 0.00039773502593240534
    input_power_W: 0.014352792761857941
    rotation_amplitude_deg: 65.19773151529378
    alpha_midstroke_deg: 34.0138005467749
    flip_phase_deg: -7.94717091769891
    flip_duration: 0.2675
    floquet_multipliers:
    - [0.17208105248208003, 0.0]
    - [0.019438977698887836, 0.018772492161528834]
    - [0.019438977698887836, -0.018772492161528834]
    - [2.3005833971855415e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0976822421240243e-06}
  stable: true
  collocation_multipliers:
  - [0.17208105248208003, 0.0]
  - [0.019438977698887836, 0.018772492161528834]
  - [0.019438977698887836, -0.018772492161528834]
  - [2.3005833971855415e-05, 0.0]
  arclength: 2.2171072
  newton_iterations: 2
- parameter: 6.86691343896598
  frequency_hz: 6.86691343897
  initial_state: [0.7242742086092204, -0.5187520156669044, 6.695611491969305, 58.36139090238459]
  metrics:
    stroke_amplitude_deg: 42.236747640488986
    mean_lift_N: 0.007427793264940658
    mean_lift_gf: 0.7574241218908249
    mean_drag_N: 0.006288198341069015
    lift_to_drag: 1.181227572996355
    lift_coefficient: 1.6752062914694936
    aero_power_W: 0.014173264582259747
    damping_power_W: 0.0004078601769915417
    input_power_W: 0.014581093554993464
    rotation_amplitude_deg: 65.25435436423521
    alpha_midstroke_deg: 33.616525304979405
    flip_phase_deg: -8.07092348796788
    flip_duration: 0.25475000000000003
    floquet_multipliers:
    - [0.11861418250435762, 0.0]
    - [-0.020744457621673887, 0.01804911694776697]
    - [-0.020744457621673887, -0.01804911694776697]
    - [2.7722780799561697e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.1400492155703515e-06}
  stable: true
  collocation_multipliers:
  - [0.11861418250435762, 0.0]
  - [-0.020744457621673887, 0.01804911694776697]
  - [-0.020744457621673887, -0.01804911694776697]
  - [2.7722780799561697e-05, 0.0]
  arclength: 2.26429312
  newton_iterations: 2
- parameter: 6.904400419135471
  frequency_hz: 6.90440041914
  initial_state: [0.7302805960560985, -0.5346736089410997, 6.980009184372393, 58.56138743519696]
  metrics:
    stroke_amplitude_deg: 42.62234501534494
    mean_lift_N: 0.007589414390471562
    mean_lift_gf: 0.7739048900971853
    mean_drag_N: 0.006412284044296601
    lift_to_drag: 1.1835742674596517
    lift_coefficient: 1.6626246559930657
    aero_power_W: 0.014567596018845639
    damping_power_W: 0.00042667219599959363
    input_power_W: 0.014994203474653264
    rotation_amplitude_deg: 65.34320694182324
    alpha_midstroke_deg: 32.74486964110633
    flip_phase_deg: -8.303058066052689
    flip_duration: 0.2425
    floquet_multipliers:
    - [-0.030384768813587225, 0.0444157071710208]
    - [-0.030384768813587225, -0.0444157071710208]
    - [0.01864774510754902, 0.0]
    - [4.167711411778047e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.317681301181574e-06}
  stable: true
  collocation_multipliers:
  - [-0.030384768813587225, 0.0444157071710208]
  - [-0.030384768813587225, -0.0444157071710208]
  - [0.01864774510754902, 0.0]
  - [4.167711411778047e-05, 0.0]
  arclength: 2.339790592
  newton_iterations: 2
- parameter: 6.983463718930216
  frequency_hz: 6.98346371893
  initial_state: [0.7416520740838413, -0.5613277288204614, 7.467466671577314, 58.87768183293155]
  metrics:
    stroke_amplitude_deg: 43.34284080008171
    mean_lift_N: 0.007903045976933957
    mean_lift_gf: 0.8058864114589546
    mean_drag_N: 0.006611769293138182
    lift_to_drag: 1.1952997188114058
    lift_coefficient: 1.6365548740955334
    aero_power_W: 0.015277330628863597
    damping_power_W: 0.0004608643482073272
    input_power_W: 0.015738070937445843
    rotation_amplitude_deg: 65.47467061000086
    alpha_midstroke_deg: 30.939008459192802
    flip_phase_deg: -8.71978742962775
    flip_duration: 0.2295
    floquet_multipliers:
    - [-0.07579803861378404, 0.13420747627197258]
    - [-0.07579803861378404, -0.13420747627197258]
    - [0.0011101638918341024, 0.0]
    - [7.358352775205787e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.881501206484108e-06}
  stable: true
  collocation_multipliers:
  - [-0.07579803861378404, 0.13420747627197258]
  - [-0.07579803861378404, -0.13420747627197258]
  - [0.0011101638918341024, 0.0]
  - [7.358352775205787e-05, 0.0]
  arclength: 2.4605865472
  newton_iterations: 2
- parameter: 7.136593621514743
  frequency_hz: 7.13659362151
  initial_state: [0.7619944402842497, -0.6031935080295435, 8.313716103732819, 58.997869370750166]
  metrics:
    stroke_amplitude_deg: 44.62995449009037
    mean_lift_N: 0.008491910673869276
    mean_lift_gf: 0.8659338993304825
    mean_drag_N: 0.006929414963305363
    lift_to_drag: 1.2254873923466976
    lift_coefficient: 1.5881194528640088
    aero_power_W: 0.016565872969822405
    damping_power_W: 0.0005195829351034702
    input_power_W: 0.01708524727880784
    rotation_amplitude_deg: 65.66189609402247
    alpha_midstroke_deg: 27.71641356029058
    flip_phase_deg: -9.403566095144491
    flip_duration: 0.217
    floquet_multipliers:
    - [-0.11994064789494072, 0.18560481040187238]
    - [-0.11994064789494072, -0.18560481040187238]
    - [0.0006577531314680721, 0.0]
    - [4.55695827012154e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2210892510465041e-05}
  stable: true
  collocation_multipliers:
  - [-0.11994064789494072, 0.18560481040187238]
  - [-0.11994064789494072, -0.18560481040187238]
  - [0.0006577531314680721, 0.0]
  - [4.55695827012154e-05, 0.0]
  arclength: 2.6538600755200004
  newton_iterations: 3
- parameter: 7.163804149881684
  frequency_hz: 7.16380414988
  initial_state: [0.7647087344313216, -0.6082013594745783, 8.463643995439243, 58.70219317944014]
  metrics:
    stroke_amplitude_deg: 44.810772799938874
    mean_lift_N: 0.008596299642681752
    mean_lift_gf: 0.8765786117258954
    mean_drag_N: 0.006987555571824357
    lift_to_drag: 1.230229878577892
    lift_coefficient: 1.5826024748904672
    aero_power_W: 0.016816754125376632
    damping_power_W: 0.0005270928488006572
    input_power_W: 0.017343627551004274
    rotation_amplitude_deg: 65.68588177739215
    alpha_midstroke_deg: 27.188917734665278
    flip_phase_deg: -9.490584370219976
    flip_duration: 0.21725000000000003
    floquet_multipliers:
    - [-0.020772732512852603, 0.15530374707169653]
    - [-0.020772732512852603, -0.15530374707169653]
    - [0.004538049816166493, 0.0]
    - [1.2519423662312623e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2651515513149251e-05}
  stable: true
  collocation_multipliers:
  - [-0.020772732512852603, 0.15530374707169653]
  - [-0.020772732512852603, -0.15530374707169653]
  - [0.004538049816166493, 0.0]
  - [1.2519423662312623e-05, 0.0]
  arclength: 2.6852670238720004
  newton_iterations: 3
- parameter: 7.17935042597701
  frequency_hz: 7.17935042598
  initial_state: [0.7650441520004975, -0.6091746855746846, 8.56023435820052, 58.13079571070974]
  metrics:
    stroke_amplitude_deg: 44.85162200241395
    mean_lift_N: 0.008655423303908888
    mean_lift_gf: 0.8826075473182879
    mean_drag_N: 0.007029519387360484
    lift_to_drag: 1.2312965975272623
    lift_coefficient: 1.5837049460926615
    aero_power_W: 0.016995580613353083
    damping_power_W: 0.0005279699743028
    input_power_W: 0.01752332737468524
    rotation_amplitude_deg: 65.69494993461974
    alpha_midstroke_deg: 26.914693374491065
    flip_phase_deg: -9.51501380496546
    flip_duration: 0.22000000000000003
    floquet_multipliers:
    - [0.4886102231300742, 0.0]
    - [-0.018119829091417607, 0.010703429959135641]
    - [-0.018119829091417607, -0.010703429959135641]
    - [5.922987291778387e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2738047168275549e-05}
  stable: true
  collocation_multipliers:
  - [0.4886102231300742, 0.0]
  - [-0.018119829091417607, 0.010703429959135641]
  - [-0.018119829091417607, -0.010703429959135641]
  - [5.922987291778387e-06, 0.0]
  arclength: 2.7056815403008003
  newton_iterations: 5
- parameter: 7.194614368543213
  frequency_hz: 7.19461436854
  initial_state: [0.7645202985478138, -0.6106070719155874, 8.683216025774065, 57.265806066265625]
  metrics:
    stroke_amplitude_deg: 44.8529821379298
    mean_lift_N: 0.008714439475016518
    mean_lift_gf: 0.8886255219689209
    mean_drag_N: 0.00708009896708956
    lift_to_drag: 1.2308358280758316
    lift_coefficient: 1.587648440585046
    aero_power_W: 0.017206469108520042
    damping_power_W: 0.0005271413777191092
    input_power_W: 0.017733385227262036
    rotation_amplitude_deg: 65.7001007317307
    alpha_midstroke_deg: 26.668186402412186
    flip_phase_deg: -9.548760528775103
    flip_duration: 0.225
    floquet_multipliers:
    - [0.3798876362796927, 0.0]
    - [-0.010828143872961524, 0.006128833395426504]
    - [-0.010828143872961524, -0.006128833395426504]
    - [2.2030783740869008e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2702536725402146e-05}
  stable: true
  collocation_multipliers:
  - [0.3798876362796927, 0.0]
  - [-0.010828143872961524, 0.006128833395426504]
  - [-0.010828143872961524, -0.006128833395426504]
  - [2.2030783740869008e-05, 0.0]
  arclength: 2.7322204116582403
  newton_iterations: 5
- parameter: 7.215969400002163
  frequency_hz: 7.2159694
  initial_state: [0.7644984597058958, -0.6161653475193016, 8.879051584574313, 56.265231844020725]
  metrics:
    stroke_amplitude_deg: 44.89920671196087
    mean_lift_N: 0.008800569097513734
    mean_lift_gf: 0.8974082992167289
    mean_drag_N: 0.007150980720198419
    lift_to_drag: 1.2306800202461663
    lift_coefficient: 1.5905840634786133
    aero_power_W: 0.01749935583174459
    damping_power_W: 0.0005290210010150099
    input_power_W: 0.018028146820352513
    rotation_amplitude_deg: 65.71374439205144
    alpha_midstroke_deg: 26.291027056967305
    flip_phase_deg: -9.647132351880304
    flip_duration: 0.2305
    floquet_multipliers:
    - [0.11780938869000575, 0.0]
    - [0.026758491432548832, 0.0]
    - [-3.399746373444374e-05, 0.0006362889427987864]
    - [-3.399746373444374e-05, -0.0006362889427987864]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2758516412112719e-05}
  stable: true
  collocation_multipliers:
  - [0.11780938869000575, 0.0]
  - [0.026758491432548832, 0.0]
  - [-3.399746373444374e-05, 0.0006362889427987864]
  - [-3.399746373444374e-05, -0.0006362889427987864]
  arclength: 2.766720944422912
  newton_iterations: 8
- parameter: 7.227121460308191
  frequency_hz: 7.22712146031
  initial_state: [0.7647668180294408, -0.6200252077657711, 8.98614228775227, 55.83129381332807]
  metrics:
    stroke_amplitude_deg: 44.9395512279788
    mean_lift_N: 0.008846774742331913
    mean_lift_gf: 0.9021199637319485
    mean_drag_N: 0.007187408157349285
    lift_to_drag: 1.230871344531323
    lift_coefficient: 1.5911435802904106
    aero_power_W: 0.017649408791792057
    damping_power_W: 0.0005310339696361431
    input_power_W: 0.018180216256555817
    rotation_amplitude_deg: 65.7233771867201
    alpha_midstroke_deg: 26.084731496322565
    flip_phase_deg: -9.711416611287174
    flip_duration: 0.23275
    floquet_multipliers:
    - [0.03707368447329118, 0.07225638864378615]
    - [0.03707368447329118, -0.07225638864378615]
    - [-0.000411059143857486, 0.00013833106048713058]
    - [-0.000411059143857486, -0.00013833106048713058]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2458865680514694e-05}
  stable: true
  collocation_multipliers:
  - [0.03707368447329118, 0.07225638864378615]
  - [0.03707368447329118, -0.07225638864378615]
  - [-0.000411059143857486, 0.00013833106048713058]
  - [-0.000411059143857486, -0.00013833106048713058]
  arclength: 2.7874212640817153
  newton_iterations: 4
- parameter: 7.241963237872384
  frequency_hz: 7.24196323787
  initial_state: [0.7653202413627359, -0.6255620964120789, 9.125739986644959, 55.3376617364472]
  metrics:
    stroke_amplitude_deg: 45.00350465522888
    mean_lift_N: 0.008908131045312424
    mean_lift_gf: 0.9083765654237098
    mean_drag_N: 0.00723249373875478
    lift_to_drag: 1.2316818191737748
    lift_coefficient: 1.5910867711942756
    aero_power_W: 0.017838339365592624
    damping_power_W: 0.0005342323855620516
    input_power_W: 0.018373654753866167
    rotation_amplitude_deg: 65.7367779710157
    alpha_midstroke_deg: 25.825430153946623
    flip_phase_deg: -9.802838199172022
    flip_duration: 0.23550000000000001
    floquet_multipliers:
    - [0.01217043742321516, 0.09362499378836879]
    - [0.01217043742321516, -0.09362499378836879]
    - [-0.00037053799790727005, 0.00011263420717797904]
    - [-0.00037053799790727005, -0.00011263420717797904]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.89432383485799e-05}
  stable: true
  collocation_multipliers:
  - [0.01217043742321516, 0.09362499378836879]
  - [0.01217043742321516, -0.09362499378836879]
  - [-0.00037053799790727005, 0.00011263420717797904]
  - [-0.00037053799790727005, -0.00011263420717797904]
  arclength: 2.8143316796381597
  newton_iterations: 6
- parameter: 7.258335477746843
  frequency_hz: 7.25833547775
  initial_state: [0.7661043705281209, -0.6324082115476986, 9.289093098787728, 54.82925406203968]
  metrics:
    stroke_amplitude_deg: 45.08589139065031
    mean_lift_N: 0.008978376761895742
    mean_lift_gf: 0.915539635032936
    mean_drag_N: 0.007285233207826239
    lift_to_drag: 1.232407598462411
    lift_coefficient: 1.5905781107029173
    aero_power_W: 0.018056004747259668
    damping_power_W: 0.0005386574594732419
    input_power_W: 0.01859576109799943
    rotation_amplitude_deg: 65.7524933427419
    alpha_midstroke_deg: 25.534208381517825
    flip_phase_deg: -9.911786511473212
    flip_duration: 0.23800000000000002
    floquet_multipliers:
    - [-0.011703331721528758, 0.1054825737262825]
    - [-0.011703331721528758, -0.1054825737262825]
    - [-0.00025496425637140587, 0.00022073454698906336]
    - [-0.00025496425637140587, -0.00022073454698906336]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.909364293988578e-05}
  stable: true
  collocation_multipliers:
  - [-0.011703331721528758, 0.1054825737262825]
  - [-0.011703331721528758, -0.1054825737262825]
  - [-0.00025496425637140587, 0.00022073454698906336]
  - [-0.00025496425637140587, -0.00022073454698906336]
  arclength: 2.841242095194604
  newton_iterations: 2
- parameter: 7.285737858001888
  frequency_hz: 7.285737858
  initial_state: [0.7677459303793887, -0.6446921882536929, 9.56731364346362, 54.09004349034336]
  metrics:
    stroke_amplitude_deg: 45.243433265678284
    mean_lift_N: 0.00909853376077385
    mean_lift_gf: 0.9277922390188138
    mean_drag_N: 0.0073728608748581306
    lift_to_drag: 1.234057432414107
    lift_coefficient: 1.588641093888447
    aero_power_W: 0.018419200997654483
    damping_power_W: 0.0005472931009045714
    input_power_W: 0.018967615689320257
    rotation_amplitude_deg: 65.77972976756975
    alpha_midstroke_deg: 25.190211121570297
    flip_phase_deg: -10.102241050623656
    flip_duration: 0.24175000000000002
    floquet_multipliers:
    - [-0.04107978679422218, 0.11092757893920695]
    - [-0.04107978679422218, -0.11092757893920695]
    - [-0.00011769527975528341, 0.00027848834486016177]
    - [-0.00011769527975528341, -0.00027848834486016177]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.9131879281692026e-05}
  stable: true
  collocation_multipliers:
  - [-0.04107978679422218, 0.11092757893920695]
  - [-0.04107978679422218, -0.11092757893920695]
  - [-0.00011769527975528341, 0.00027848834486016177]
  - [-0.00011769527975528341, -0.00027848834486016177]
  arclength: 2.884298760084915
  newton_iterations: 2
- parameter: 7.3319827839016
  frequency_hz: 7.3319827839
  initial_state: [0.7711705089489602, -0.6666555549853034, 10.045383167126378, 53.06918753565965]
  metrics:
    stroke_amplitude_deg: 45.54867984017848
    mean_lift_N: 0.00930763051062952
    mean_lift_gf: 0.9491141736096955
    mean_drag_N: 0.0075193790383520625
    lift_to_drag: 1.2378190357417291
    lift_coefficient: 1.5832782450886926
    aero_power_W: 0.01903237081311921
    damping_power_W: 0.0005642641963975392
    input_power_W: 0.019597788020612916
    rotation_amplitude_deg: 65.8287615685533
    alpha_midstroke_deg: 25.03480458442053
    flip_phase_deg: -10.430041169869186
    flip_duration: 0.24575000000000002
    floquet_multipliers:
    - [-0.07764946249143546, 0.10928138866947983]
    - [-0.07764946249143546, -0.10928138866947983]
    - [-3.062256615600821e-05, 0.0002551629438860119]
    - [-3.062256615600821e-05, -0.0002551629438860119]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.883373648867751e-05}
  stable: true
  collocation_multipliers:
  - [-0.07764946249143546, 0.10928138866947983]
  - [-0.07764946249143546, -0.10928138866947983]
  - [-3.062256615600821e-05, 0.0002551629438860119]
  - [-3.062256615600821e-05, -0.0002551629438860119]
  arclength: 2.953189423909412
  newton_iterations: 2
- parameter: 7.4104837003242645
  frequency_hz: 7.41048370032
  initial_state: [0.7782392760427965, -0.7050272539830659, 10.872165516762935, 51.766400422888594]
  metrics:
    stroke_amplitude_deg: 46.143958621468705
    mean_lift_N: 0.00967939731084972
    mean_lift_gf: 0.9870238369728419
    mean_drag_N: 0.007764134267268143
    lift_to_drag: 1.2466808246292054
    lift_coefficient: 1.5705004915018819
    aero_power_W: 0.020085764623396306
    damping_power_W: 0.0005974849846532332
    input_power_W: 0.02068444902023293
    rotation_amplitude_deg: 65.91596593463483
    alpha_midstroke_deg: 24.990122396504738
    flip_phase_deg: -10.96940026105092
    flip_duration: 0.247
    floquet_multipliers:
    - [-0.12278859099304151, 0.09373767483243686]
    - [-0.12278859099304151, -0.09373767483243686]
    - [7.0138117844908455e-06, 0.0002127534048683765]
    - [7.0138117844908455e-06, -0.0002127534048683765]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.798617996632444e-05}
  stable: true
  collocation_multipliers:
  - [-0.12278859099304151, 0.09373767483243686]
  - [-0.12278859099304151, -0.09373767483243686]
  - [7.0138117844908455e-06, 0.0002127534048683765]
  - [7.0138117844908455e-06, -0.0002127534048683765]
  arclength: 3.0634144860286074
  newton_iterations: 2
- parameter: 7.5443627341885895
  frequency_hz: 7.54436273419
  initial_state: [0.7927993589267676, -0.7689272031656342, 12.3122046845219, 50.33550131956015]
  metrics:
    stroke_amplitude_deg: 47.316276692492075
    mean_lift_N: 0.010358730179743479
    mean_lift_gf: 1.0562965110148195
    mean_drag_N: 0.008167975092445278
    lift_to_drag: 1.2682127531613647
    lift_coefficient: 1.5422431293557186
    aero_power_W: 0.021947057577194503
    damping_power_W: 0.0006618373444128678
    input_power_W: 0.022610173985235793
    rotation_amplitude_deg: 66.06148299640229
    alpha_midstroke_deg: 24.94895837051825
    flip_phase_deg: -11.781561107179598
    flip_duration: 0.21825
    floquet_multipliers:
    - [-0.17790398531449397, 0.05179141777282242]
    - [-0.17790398531449397, -0.05179141777282242]
    - [7.124506099100885e-05, 0.0001460155328294692]
    - [7.124506099100885e-05, -0.0001460155328294692]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.6570269174288004e-05}
  stable: true
  collocation_multipliers:
  - [-0.17790398531449397, 0.05179141777282242]
  - [-0.17790398531449397, -0.05179141777282242]
  - [7.124506099100885e-05, 0.0001460155328294692]
  - [7.124506099100885e-05, -0.0001460155328294692]
  arclength: 3.23977458541932
  newton_iterations: 2
- parameter: 7.773594237084861
  frequency_hz: 7.77359423708
  initial_state: [0.8234041032859354, -0.8640695350716049, 14.851719030070395, 49.27461751863359]
  metrics:
    stroke_amplitude_deg: 49.678848666562956
    mean_lift_N: 0.011651417154508521
    mean_lift_gf: 1.1881138976621497
    mean_drag_N: 0.008834178434287007
    lift_to_drag: 1.3189021753610175
    lift_coefficient: 1.4821922653248936
    aero_power_W: 0.025419746109128102
    damping_power_W: 0.0007838014131383179
    input_power_W: 0.02620497749990425
    rotation_amplitude_deg: 66.29912237044906
    alpha_midstroke_deg: 24.932722060625483
    flip_phase_deg: -12.788376393626042
    flip_duration: 0.18425000000000002
    floquet_multipliers:
    - [-0.2246719072711066, 0.037114890629815926]
    - [-0.2246719072711066, -0.037114890629815926]
    - [0.0006105037608389197, 0.0]
    - [1.97373091629425e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.456893209832647e-05}
  stable: true
  collocation_multipliers:
  - [-0.2246719072711066, 0.037114890629815926]
  - [-0.2246719072711066, -0.037114890629815926]
  - [0.0006105037608389197, 0.0]
  - [1.97373091629425e-05, 0.0]
  arclength: 3.5219507444444598
  newton_iterations: 3
- parameter: 7.813841262327172
  frequency_hz: 7.81384126233
  initial_state: [0.8287011688906691, -0.8730498126745718, 15.261150789685855, 49.12324511112009]
  metrics:
    stroke_amplitude_deg: 50.08046871526434
    mean_lift_N: 0.011891360951408497
    mean_lift_gf: 1.2125813556523886
    mean_drag_N: 0.0089537729974974
    lift_to_drag: 1.3280838094434781
    lift_coefficient: 1.4732559192374908
    aero_power_W: 0.026071626692091114
    damping_power_W: 0.0008019232961319837
    input_power_W: 0.02687499688023091
    rotation_amplitude_deg: 66.33384399867548
    alpha_midstroke_deg: 24.87649075281937
    flip_phase_deg: -12.850633139105197
    flip_duration: 0.18200000000000002
    floquet_multipliers:
    - [-0.19581637555040937, 0.0013770601547146428]
    - [-0.19581637555040937, -0.0013770601547146428]
    - [0.0019167202842156241, 0.0]
    - [7.522542030690184e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.3837848400913026e-05}
  stable: true
  collocation_multipliers:
  - [-0.19581637555040937, 0.0013770601547146428]
  - [-0.19581637555040937, -0.0013770601547146428]
  - [0.0019167202842156241, 0.0]
  - [7.522542030690184e-06, 0.0]
  arclength: 3.567804370286045
  newton_iterations: 3
- parameter: 7.826960852715468
  frequency_hz: 7.82696085272
  initial_state: [0.8294128706537838, -0.869130580919081, 15.337866813249029, 48.908898287644185]
  metrics:
    stroke_amplitude_deg: 50.140202143321744
    mean_lift_N: 0.011965902290082396
    mean_lift_gf: 1.220182456810674
    mean_drag_N: 0.008999063362253033
    lift_to_drag: 1.329683080160753
    lift_coefficient: 1.4740069763942956
    aero_power_W: 0.02628630262264312
    damping_power_W: 0.000802511978274746
    input_power_W: 0.02709025377987798
    rotation_amplitude_deg: 66.33577155315864
    alpha_midstroke_deg: 24.908517168847013
    flip_phase_deg: -12.789630544700275
    flip_duration: 0.1835
    floquet_multipliers:
    - [-0.07260571278206325, 0.09332488470803804]
    - [-0.07260571278206325, -0.09332488470803804]
    - [0.009641666077403448, 0.0]
    - [4.127049706827975e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.312534064129587e-05}
  stable: true
  collocation_multipliers:
  - [-0.07260571278206325, 0.09332488470803804]
  - [-0.07260571278206325, -0.09332488470803804]
  - [0.009641666077403448, 0.0]
  - [4.127049706827975e-06, 0.0]
  arclength: 3.58270679868456
  newton_iterations: 4
- parameter: 7.839203600472289
  frequency_hz: 7.83920360047
  initial_state: [0.8289129838807856, -0.8601809038807084, 15.36639987268908, 48.384983675779324]
  metrics:
    stroke_amplitude_deg: 50.12232526164492
    mean_lift_N: 0.012030078733481008
    mean_lift_gf: 1.2267266327931565
    mean_drag_N: 0.009047995012701615
    lift_to_drag: 1.329585031445434
    lift_coefficient: 1.478341374299603
    aero_power_W: 0.026494838471252724
    damping_power_W: 0.0007981734458097012
    input_power_W: 0.027294434373598103
    rotation_amplitude_deg: 66.33197058105867
    alpha_midstroke_deg: 24.895227241728183
    flip_phase_deg: -12.683046734550041
    flip_duration: 0.18675
    floquet_multipliers:
    - [0.029101301805902348, 0.06830738002834796]
    - [0.029101301805902348, -0.06830738002834796]
    - [0.00850564175876313, 0.0]
    - [1.2070801930923865e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.21152596975542e-05}
  stable: true
  collocation_multipliers:
  - [0.029101301805902348, 0.06830738002834796]
  - [0.029101301805902348, -0.06830738002834796]
  - [0.00850564175876313, 0.0]
  - [1.2070801930923865e-05, 0.0]
  arclength: 3.60207995560263
  newton_iterations: 5
- parameter: 7.856496893400614
  frequency_hz: 7.8564968934
  initial_state: [0.8284460035939047, -0.8528161738815969, 15.455446367659851, 47.50034359885641]
  metrics:
    stroke_amplitude_deg: 50.1266148735731
    mean_lift_N: 0.012121631543585873
    mean_lift_gf: 1.2360624212739186
    mean_drag_N: 0.009115814101928884
    lift_to_drag: 1.3297365883120593
    lift_coefficient: 1.4827878189382622
    aero_power_W: 0.026805162499844982
    damping_power_W: 0.0007950712762893375
    input_power_W: 0.02760164419633108
    rotation_amplitude_deg: 66.33147805241941
    alpha_midstroke_deg: 24.8809680339789
    flip_phase_deg: -12.615066662857847
    flip_duration: 0.191
    floquet_multipliers:
    - [-0.038822370159089764, 0.06770393275292397]
    - [-0.038822370159089764, -0.06770393275292397]
    - [-0.00018395384026702566, 0.0002420457713475042]
    - [-0.00018395384026702566, -0.0002420457713475042]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.109913694741432e-05}
  stable: true
  collocation_multipliers:
  - [-0.038822370159089764, 0.06770393275292397]
  - [-0.038822370159089764, -0.06770393275292397]
  - [-0.00018395384026702566, 0.0002420457713475042]
  - [-0.00018395384026702566, -0.0002420457713475042]
  arclength: 3.627265059596121
  newton_iterations: 5
- parameter: 7.881533154044214
  frequency_hz: 7.88153315404
  initial_state: [0.8286369663073777, -0.8502199461862814, 15.657281047054871, 46.28196233545198]
  metrics:
    stroke_amplitude_deg: 50.20403565682224
    mean_lift_N: 0.012259921974476248
    mean_lift_gf: 1.2501641207217804
    mean_drag_N: 0.009210336272327988
    lift_to_drag: 1.331104708012735
    lift_coefficient: 1.485599022985174
    aero_power_W: 0.02727173985023117
    damping_power_W: 0.0007964197619062884
    input_power_W: 0.02806958655840011
    rotation_amplitude_deg: 66.34019767149671
    alpha_midstroke_deg: 24.888842553324043
    flip_phase_deg: -12.626044042545029
    flip_duration: 0.19525
    floquet_multipliers:
    - [-0.08756164176296796, 0.04986649314424321]
    - [-0.08756164176296796, -0.04986649314424321]
    - [-1.828588136008348e-05, 0.00022942039813631725]
    - [-1.828588136008348e-05, -0.00022942039813631725]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.0836027088759105e-05}
  stable: true
  collocation_multipliers:
  - [-0.08756164176296796, 0.04986649314424321]
  - [-0.08756164176296796, -0.04986649314424321]
  - [-1.828588136008348e-05, 0.00022942039813631725]
  - [-1.828588136008348e-05, -0.00022942039813631725]
  arclength: 3.660005694787659
  newton_iterations: 5
- parameter: 7.915581298705399
  frequency_hz: 7.91558129871
  initial_state: [0.8297350877976896, -0.8537900585911922, 16.001918530544838, 44.740072347912175]
  metrics:
    stroke_amplitude_deg: 50.37799294823294
    mean_lift_N: 0.012456565203217886
    mean_lift_gf: 1.270216149573798
    mean_drag_N: 0.009338248152411386
    lift_to_drag: 1.3339295550848334
    lift_coefficient: 1.4861530143860964
    aero_power_W: 0.027933012321698238
    damping_power_W: 0.0008037994294754406
    input_power_W: 0.02873740888924067
    rotation_amplitude_deg: 66.36069119531713
    alpha_midstroke_deg: 24.91490697554178
    flip_phase_deg: -12.731401803989177
    flip_duration: 0.19925
    floquet_multipliers:
    - [-0.12081866873798935, 0.026185837646527356]
    - [-0.12081866873798935, -0.026185837646527356]
    - [0.0006977378453902445, 0.0]
    - [5.041821179400881e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0779119971915027e-05}
  stable: true
  collocation_multipliers:
  - [-0.12081866873798935, 0.026185837646527356]
  - [-0.12081866873798935, -0.026185837646527356]
  - [0.0006977378453902445, 0.0]
  - [5.041821179400881e-05, 0.0]
  arclength: 3.702568520536658
  newton_iterations: 7
- parameter: 7.933779323398724
  frequency_hz: 7.9337793234
  initial_state: [0.830564604128265, -0.8575479991021173, 16.203670989788762, 43.96941475138986]
  metrics:
    stroke_amplitude_deg: 50.490294951590684
    mean_lift_N: 0.012564521247970266
    mean_lift_gf: 1.2812246024860952
    mean_drag_N: 0.009405550220198471
    lift_to_drag: 1.335862438008984
    lift_coefficient: 1.4855335611173126
    aero_power_W: 0.02829289523099078
    damping_power_W: 0.0008092593461120456
    input_power_W: 0.029102763007842827
    rotation_amplitude_deg: 66.37482973789983
    alpha_midstroke_deg: 24.91035662456271
    flip_phase_deg: -12.810147315187931
    flip_duration: 0.20075
    floquet_multipliers:
    - [-0.13076897967476148, 0.015539430393380693]
    - [-0.13076897967476148, -0.015539430393380693]
    - [0.0009056820271941962, 0.0]
    - [3.3597632237143725e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0906287826940815e-05}
  stable: true
  collocation_multipliers:
  - [-0.13076897967476148, 0.015539430393380693]
  - [-0.13076897967476148, -0.015539430393380693]
  - [0.0009056820271941962, 0.0]
  - [3.3597632237143725e-05, 0.0]
  arclength: 3.728106215986058
  newton_iterations: 2
- parameter: 7.963675461063731
  frequency_hz: 7.96367546106
  initial_state: [0.8321879925686285, -0.8655158293573358, 16.554439984106164, 42.76673634159335]
  metrics:
    stroke_amplitude_deg: 50.696107929788916
    mean_lift_N: 0.01274578813960329
    mean_lift_gf: 1.299708681313526
    mean_drag_N: 0.009515954545826554
    lift_to_drag: 1.3394124654781223
    lift_coefficient: 1.4835525102706348
    aero_power_W: 0.02889528765044334
    damping_power_W: 0.0008198680822980736
    input_power_W: 0.02971577957557275
    rotation_amplitude_deg: 66.39967751145095
    alpha_midstroke_deg: 24.845168906946896
    flip_phase_deg: -12.95935238569578
    flip_duration: 0.20225
    floquet_multipliers:
    - [-0.14416870474396515, 0.0007259553909444735]
    - [-0.14416870474396515, -0.0007259553909444735]
    - [0.0010471996538286867, 0.0]
    - [2.1018028188154425e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0993655231222135e-05}
  stable: true
  collocation_multipliers:
  - [-0.14416870474396515, 0.0007259553909444735]
  - [-0.14416870474396515, -0.0007259553909444735]
  - [0.0010471996538286867, 0.0]
  - [2.1018028188154425e-05, 0.0]
  arclength: 3.7689665287050973
  newton_iterations: 2
- parameter: 8.01285351801013
  frequency_hz: 8.01285351801
  initial_state: [0.8353986069072687, -0.8818946850644178, 17.17194438494766, 40.93224856824504]
  metrics:
    stroke_amplitude_deg: 51.07997796088921
    mean_lift_N: 0.013054891682353024
    mean_lift_gf: 1.331228470716608
    mean_drag_N: 0.00969814868606227
    lift_to_drag: 1.3461220388500446
    lift_coefficient: 1.4784615501971787
    aero_power_W: 0.029918664907657305
    damping_power_W: 0.0008407286017420314
    input_power_W: 0.03076003685345849
    rotation_amplitude_deg: 66.44134651245302
    alpha_midstroke_deg: 24.900668017778077
    flip_phase_deg: -13.236120303574102
    flip_duration: 0.203
    floquet_multipliers:
    - [-0.15443385704266016, 0.025297234803025218]
    - [-0.15443385704266016, -0.025297234803025218]
    - [0.0009943360925715448, 0.0]
    - [1.9202985766664084e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.091493135128087e-05}
  stable: true
  collocation_multipliers:
  - [-0.15443385704266016, 0.025297234803025218]
  - [-0.15443385704266016, -0.025297234803025218]
  - [0.0009943360925715448, 0.0]
  - [1.9202985766664084e-05, 0.0]
  arclength: 3.8343430290555602
  newton_iterations: 2
- parameter: 8.093585724160786
  frequency_hz: 8.09358572416
  initial_state: [0.8417664515854542, -0.9140184814956457, 18.269121114218706, 38.24489481640293]
  metrics:
    stroke_amplitude_deg: 51.80603069961414
    mean_lift_N: 0.013592478378447933
    mean_lift_gf: 1.3860470577055297
    mean_drag_N: 0.01000063511417926
    lift_to_drag: 1.359161515569749
    lift_coefficient: 1.4667923726197334
    aero_power_W: 0.031692673338422635
    damping_power_W: 0.0008818273598995788
    input_power_W: 0.03257516565453163
    rotation_amplitude_deg: 66.5191639481444
    alpha_midstroke_deg: 24.858341561276948
    flip_phase_deg: -13.723183751547072
    flip_duration: 0.1985
    floquet_multipliers:
    - [-0.16160764821154455, 0.06374545437059492]
    - [-0.16160764821154455, -0.06374545437059492]
    - [0.0005597495275725286, 0.0]
    - [2.5320127017253643e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0412980135600527e-05}
  stable: true
  collocation_multipliers:
  - [-0.16160764821154455, 0.06374545437059492]
  - [-0.16160764821154455, -0.06374545437059492]
  - [0.0005597495275725286, 0.0]
  - [2.5320127017253643e-05, 0.0]
  arclength: 3.938945429616301
  newton_iterations: 2
- parameter: 8.225779226141675
  frequency_hz: 8.22577922614
  initial_state: [0.8545745561457854, -0.9733655997174027, 20.23716800168164, 34.67172391788296]
  metrics:
    stroke_amplitude_deg: 53.20651092081688
    mean_lift_N: 0.014552373968988503
    mean_lift_gf: 1.4839291673495538
    mean_drag_N: 0.010505459624216474
    lift_to_drag: 1.385220113115599
    lift_coefficient: 1.4413277843472199
    aero_power_W: 0.034860264319442565
    damping_power_W: 0.000962450234227355
    input_power_W: 0.03582339963319624
    rotation_amplitude_deg: 66.65964941877604
    alpha_midstroke_deg: 24.828478991302784
    flip_phase_deg: -14.497737617397734
    flip_duration: 0.18200000000000002
    floquet_multipliers:
    - [-0.1536984611180644, 0.12326649116231692]
    - [-0.1536984611180644, -0.12326649116231692]
    - [-5.8474516823772224e-05, 7.457845137924984e-05]
    - [-5.8474516823772224e-05, -7.457845137924984e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9123799899854507e-05}
  stable: true
  collocation_multipliers:
  - [-0.1536984611180644, 0.12326649116231692]
  - [-0.1536984611180644, -0.12326649116231692]
  - [-5.8474516823772224e-05, 7.457845137924984e-05]
  - [-5.8474516823772224e-05, -7.457845137924984e-05]
  arclength: 4.106309270513486
  newton_iterations: 2
- parameter: 8.333734212332114
  frequency_hz: 8.33373421233
  initial_state: [0.8670309809101407, -1.0226661890727398, 21.97625953552355, 32.7039876976965]
  metrics:
    stroke_amplitude_deg: 54.522234634821615
    mean_lift_N: 0.015413136768880098
    mean_lift_gf: 1.5717025456073275
    mean_drag_N: 0.010929069112480488
    lift_to_drag: 1.4102881599750352
    lift_coefficient: 1.416370972721405
    aero_power_W: 0.037709709478941894
    damping_power_W: 0.0010365725549372614
    input_power_W: 0.03874697120999005
    rotation_amplitude_deg: 66.77618460555398
    alpha_midstroke_deg: 24.81835642541333
    flip_phase_deg: -15.016801271290301
    flip_duration: 0.16925
    floquet_multipliers:
    - [-0.13304988154716477, 0.16315652256710075]
    - [-0.13304988154716477, -0.16315652256710075]
    - [0.0002829646125347187, 0.0]
    - [2.27711767143109e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7786580199023166e-05}
  stable: true
  collocation_multipliers:
  - [-0.13304988154716477, 0.16315652256710075]
  - [-0.13304988154716477, -0.16315652256710075]
  - [0.0002829646125347187, 0.0]
  - [2.27711767143109e-05, 0.0]
  arclength: 4.240200343231234
  newton_iterations: 2
- parameter: 8.383735574123358
  frequency_hz: 8.38373557412
  initial_state: [0.8716085487265605, -1.0268613363621062, 22.652075416962496, 33.09900593230222]
  metrics:
    stroke_amplitude_deg: 55.001739486905535
    mean_lift_N: 0.01582320625146246
    mean_lift_gf: 1.6135179955909982
    mean_drag_N: 0.011147720124892587
    lift_to_drag: 1.4194118684527814
    lift_coefficient: 1.4118191442574028
    aero_power_W: 0.03901947863942841
    damping_power_W: 0.0010564735646152034
    input_power_W: 0.04007660399673591
    rotation_amplitude_deg: 66.80920364515082
    alpha_midstroke_deg: 26.88729419018616
    flip_phase_deg: -14.925070572135642
    flip_duration: 0.1685
    floquet_multipliers:
    - [-0.18563111462183202, -0.001249942418549292]
    - [-0.18563111462183202, 0.001249942418549292]
    - [0.09417918528931486, 0.0]
    - [6.352325191666505e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6263670752935382e-05}
  stable: true
  collocation_multipliers:
  - [-0.18563111462183202, -0.001249942418549292]
  - [-0.18563111462183202, 0.001249942418549292]
  - [0.09417918528931486, 0.0]
  - [6.352325191666505e-08, 0.0]
  arclength: 4.293756772318334
  newton_iterations: 5
- parameter: 8.394219286620197
  frequency_hz: 8.39421928662
  initial_state: [0.8710818981562479, -1.0162191402888034, 22.68581080213598, 33.28463486247133]
  metrics:
    stroke_amplitude_deg: 54.97531309539003
    mean_lift_N: 0.0158961026679272
    mean_lift_gf: 1.6209513613647064
    mean_drag_N: 0.011203713481382719
    lift_to_drag: 1.4188244544402042
    lift_coefficient: 1.4161432502456317
    aero_power_W: 0.03924294651396262
    damping_power_W: 0.0010503234704502132
    input_power_W: 0.04029389693232121
    rotation_amplitude_deg: 66.8019249402412
    alpha_midstroke_deg: 26.698088761919472
    flip_phase_deg: -14.766256788792626
    flip_duration: 0.1715
    floquet_multipliers:
    - [-0.16296427052876478, 0.022395681241832454]
    - [-0.16296427052876478, -0.022395681241832454]
    - [0.05649474145304976, 0.0]
    - [1.4798164307076278e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5559376384607158e-05}
  stable: true
  collocation_multipliers:
  - [-0.16296427052876478, 0.022395681241832454]
  - [-0.16296427052876478, -0.022395681241832454]
  - [0.05649474145304976, 0.0]
  - [1.4798164307076278e-07, 0.0]
  arclength: 4.311162611771641
  newton_iterations: 4
- parameter: 8.410853459683683
  frequency_hz: 8.41085345968
  initial_state: [0.8707011239700215, -1.0068826896515342, 22.80751041175721, 32.932974310299855]
  metrics:
    stroke_amplitude_deg: 54.99547436559403
    mean_lift_N: 0.016013698616547854
    mean_lift_gf: 1.6329428109036066
    mean_drag_N: 0.011285089107235087
    lift_to_drag: 1.4190139275268252
    lift_coefficient: 1.419940623171428
    aero_power_W: 0.03964200095181329
    damping_power_W: 0.001047007468971609
    input_power_W: 0.040689614386441725
    rotation_amplitude_deg: 66.80153007211848
    alpha_midstroke_deg: 26.401293188687816
    flip_phase_deg: -14.65672479602433
    flip_duration: 0.175
    floquet_multipliers:
    - [-0.13745642479011033, 0.01033100132159211]
    - [-0.13745642479011033, -0.01033100132159211]
    - [0.01670651642467564, 0.0]
    - [7.427137596653199e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4892391239427917e-05}
  stable: true
  collocation_multipliers:
  - [-0.13745642479011033, 0.01033100132159211]
  - [-0.13745642479011033, -0.01033100132159211]
  - [0.01670651642467564, 0.0]
  - [7.427137596653199e-07, 0.0]
  arclength: 4.33379020306094
  newton_iterations: 4
- parameter: 8.434385821436448
  frequency_hz: 8.43438582144
  initial_state: [0.8707424636583212, -1.001274358434553, 23.051321433225198, 32.0345850491424]
  metrics:
    stroke_amplitude_deg: 55.09209282830217
    mean_lift_N: 0.016185835849002687
    mean_lift_gf: 1.650495923582741
    mean_drag_N: 0.011394381859355481
    lift_to_drag: 1.420510217121882
    lift_coefficient: 1.422205109958731
    aero_power_W: 0.040254403360101595
    damping_power_W: 0.0010488590339226334
    input_power_W: 0.04130384814568895
    rotation_amplitude_deg: 66.80989983625165
    alpha_midstroke_deg: 26.027912005728037
    flip_phase_deg: -14.626661507312438
    flip_duration: 0.17825000000000002
    floquet_multipliers:
    - [-0.12538096683464112, 0.0447380542211716]
    - [-0.12538096683464112, -0.0447380542211716]
    - [0.0013565346340791058, 0.0]
    - [1.0263259254061309e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.418152765466602e-05}
  stable: true
  collocation_multipliers:
  - [-0.12538096683464112, 0.0447380542211716]
  - [-0.12538096683464112, -0.0447380542211716]
  - [0.0013565346340791058, 0.0]
  - [1.0263259254061309e-05, 0.0]
  arclength: 4.36320607173703
  newton_iterations: 4
- parameter: 8.46571546660943
  frequency_hz: 8.46571546661
  initial_state: [0.8713269619947915, -1.0000007838662874, 23.440488385425528, 30.588405021889365]
  metrics:
    stroke_amplitude_deg: 55.28187304879801
    mean_lift_N: 0.016423735482922794
    mean_lift_gf: 1.6747549349597257
    mean_drag_N: 0.01153702326753816
    lift_to_drag: 1.4235678564621106
    lift_coefficient: 1.4226290703311018
    aero_power_W: 0.04112301634961192
    damping_power_W: 0.0010569944041738798
    input_power_W: 0.042179632698368434
    rotation_amplitude_deg: 66.82985227592678
    alpha_midstroke_deg: 25.60890675649942
    flip_phase_deg: -14.683672595974148
    flip_duration: 0.18075
    floquet_multipliers:
    - [-0.1199888832370228, 0.07219468071435449]
    - [-0.1199888832370228, -0.07219468071435449]
    - [2.3357260913381344e-05, 0.00010556610945855031]
    - [2.3357260913381344e-05, -0.00010556610945855031]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.962985051820516e-06}
  stable: true
  collocation_multipliers:
  - [-0.1199888832370228, 0.07219468071435449]
  - [-0.1199888832370228, -0.07219468071435449]
  - [2.3357260913381344e-05, 0.00010556610945855031]
  - [2.3357260913381344e-05, -0.00010556610945855031]
  arclength: 4.401446701015946
  newton_iterations: 6
- parameter: 8.493964641105569
  frequency_hz: 8.49396464111
  initial_state: [0.872161852895047, -1.0023050705505987, 23.820197826460955, 29.250359077300658]
  metrics:
    stroke_amplitude_deg: 55.48493349602375
    mean_lift_N: 0.016642213403903594
    mean_lift_gf: 1.697033482779909
    mean_drag_N: 0.01165983040285928
    lift_to_drag: 1.4273117900430619
    lift_coefficient: 1.4215188422997005
    aero_power_W: 0.04191975167002184
    damping_power_W: 0.0010670605147838725
    input_power_W: 0.0429904813475443
    rotation_amplitude_deg: 66.8485400173545
    alpha_midstroke_deg: 25.337921111236998
    flip_phase_deg: -14.78283877767923
    flip_duration: 0.18200000000000002
    floquet_multipliers:
    - [-0.11672797659107947, 0.08960621787764861]
    - [-0.11672797659107947, -0.08960621787764861]
    - [0.0014149917550365357, 0.0]
    - [7.39189700839078e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.53482590466095e-05}
  stable: true
  collocation_multipliers:
  - [-0.11672797659107947, 0.08960621787764861]
  - [-0.11672797659107947, -0.08960621787764861]
  - [0.0014149917550365357, 0.0]
  - [7.39189700839078e-06, 0.0]
  arclength: 4.439687330294862
  newton_iterations: 4
- parameter: 8.531696982036665
  frequency_hz: 8.53169698204
  initial_state: [0.8735097880256091, -1.0085723068642065, 24.376351183383647, 27.433534311325797]
  metrics:
    stroke_amplitude_deg: 55.793749253342206
    mean_lift_N: 0.016945839791959925
    mean_lift_gf: 1.7279947578388057
    mean_drag_N: 0.011829910461064167
    lift_to_drag: 1.4324571473075673
    lift_coefficient: 1.418841001262377
    aero_power_W: 0.04305067241548506
    damping_power_W: 0.0010841975361116254
    input_power_W: 0.04413859925554388
    rotation_amplitude_deg: 66.87819328361631
    alpha_midstroke_deg: 25.09533725089493
    flip_phase_deg: -14.952980699806341
    flip_duration: 0.18225
    floquet_multipliers:
    - [-0.11179788505254834, 0.10764959554998955]
    - [-0.11179788505254834, -0.10764959554998955]
    - [0.0029932230802135105, 0.0]
    - [2.901506059743072e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.449076341549934e-05}
  stable: true
  collocation_multipliers:
  - [-0.11179788505254834, 0.10764959554998955]
  - [-0.11179788505254834, -0.10764959554998955]
  - [0.0029932230802135105, 0.0]
  - [2.901506059743072e-06, 0.0]
  arclength: 4.489400148357452
  newton_iterations: 2
- parameter: 8.593479742636427
  frequency_hz: 8.59347974264
  initial_state: [0.8761831759032588, -1.0234893399450367, 25.356296184704913, 24.48963632689846]
  metrics:
    stroke_amplitude_deg: 56.36368582924229
    mean_lift_N: 0.01746388473647683
    mean_lift_gf: 1.7808206407363196
    mean_drag_N: 0.012110337360799401
    lift_to_drag: 1.442064264287683
    lift_coefficient: 1.4122661226780755
    aero_power_W: 0.0450005411440277
    damping_power_W: 0.0011178053626217355
    input_power_W: 0.04612217961295342
    rotation_amplitude_deg: 66.93502633630574
    alpha_midstroke_deg: 25.05097012807104
    flip_phase_deg: -15.282164896072185
    flip_duration: 0.18050000000000002
    floquet_multipliers:
    - [-0.10103385480243357, 0.1316801307029826]
    - [-0.10103385480243357, -0.1316801307029826]
    - [0.004023327406363182, 0.0]
    - [1.6741666395065719e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.310765744717282e-05}
  stable: true
  collocation_multipliers:
  - [-0.10103385480243357, 0.1316801307029826]
  - [-0.10103385480243357, -0.1316801307029826]
  - [0.004023327406363182, 0.0]
  - [1.6741666395065719e-06, 0.0]
  arclength: 4.568940657257598
  newton_iterations: 2
- parameter: 8.694174811910758
  frequency_hz: 8.69417481191
  initial_state: [0.8814123888158591, -1.0551434687571204, 27.09903301879234, 19.907360660961587]
  metrics:
    stroke_amplitude_deg: 57.428458660057764
    mean_lift_N: 0.018364304711330503
    mean_lift_gf: 1.8726379254210666
    mean_drag_N: 0.012575868817864365
    lift_to_drag: 1.4602811922818013
    lift_coefficient: 1.3975778353637585
    aero_power_W: 0.04843854984388554
    damping_power_W: 0.0011835998859248379
    input_power_W: 0.04962616247232902
    rotation_amplitude_deg: 67.04098727255182
    alpha_midstroke_deg: 25.00670084901705
    flip_phase_deg: -15.869397617593645
    flip_duration: 0.17250000000000001
    floquet_multipliers:
    - [-0.0789886621762074, 0.16313582303356022]
    - [-0.0789886621762074, -0.16313582303356022]
    - [0.003107643240321879, 0.0]
    - [1.5836898230757135e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.08594160565011e-05}
  stable: true
  collocation_multipliers:
  - [-0.0789886621762074, 0.16313582303356022]
  - [-0.0789886621762074, -0.16313582303356022]
  - [0.003107643240321879, 0.0]
  - [1.5836898230757135e-06, 0.0]
  arclength: 4.696205471497831
  newton_iterations: 2
- parameter: 8.869748690320803
  frequency_hz: 8.86974869032
  initial_state: [0.890627628983157, -1.101444650527454, 30.281411713976688, 17.492577504260453]
  metrics:
    stroke_amplitude_deg: 59.353448969192634
    mean_lift_N: 0.0200929931632925
    mean_lift_gf: 2.0489150895864032
    mean_drag_N: 0.013462322687455753
    lift_to_drag: 1.4925353989631547
    lift_coefficient: 1.3754431879930382
    aero_power_W: 0.05495490208910286
    damping_power_W: 0.0012925000543922516
    input_power_W: 0.056251640905405624
    rotation_amplitude_deg: 67.20078901628382
    alpha_midstroke_deg: 24.963671280328732
    flip_phase_deg: -16.28361463897226
    flip_duration: 0.16125
    floquet_multipliers:
    - [-0.16799509574740074, 0.1255739857623676]
    - [-0.16799509574740074, -0.1255739857623676]
    - [0.11436558011442584, 0.0]
    - [1.49718124586236e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.535356910998466e-05}
  stable: true
  collocation_multipliers:
  - [-0.16799509574740074, 0.1255739857623676]
  - [-0.16799509574740074, -0.1255739857623676]
  - [0.11436558011442584, 0.0]
  - [1.49718124586236e-08, 0.0]
  arclength: 4.899829174282203
  newton_iterations: 8
- parameter: 8.895756423604329
  frequency_hz: 8.8957564236
  initial_state: [0.8896262842960052, -1.0890923821809513, 30.576865495948905, 18.3531516999716]
  metrics:
    stroke_amplitude_deg: 59.407386322981424
    mean_lift_N: 0.020322977752708617
    mean_lift_gf: 2.0723669910426716
    mean_drag_N: 0.01361414416074519
    lift_to_drag: 1.4927840863700836
    lift_coefficient: 1.3805535459812648
    aero_power_W: 0.05576374829980665
    damping_power_W: 0.0012878481026613983
    input_power_W: 0.057055809147758124
    rotation_amplitude_deg: 67.20018330509265
    alpha_midstroke_deg: 24.9126258969517
    flip_phase_deg: -16.077594182426957
    flip_duration: 0.16575
    floquet_multipliers:
    - [-0.11030102082239356, 0.10429382453461884]
    - [-0.11030102082239356, -0.10429382453461884]
    - [0.020487342517399393, 0.0]
    - [2.2381271250133464e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.38355191698252e-05}
  stable: true
  collocation_multipliers:
  - [-0.11030102082239356, 0.10429382453461884]
  - [-0.11030102082239356, -0.10429382453461884]
  - [0.020487342517399393, 0.0]
  - [2.2381271250133464e-07, 0.0]
  arclength: 4.930372729699859
  newton_iterations: 7
- parameter: 8.910527851265837
  frequency_hz: 8.91052785127
  initial_state: [0.8892933417919632, -1.0856723659435896, 30.78357480967969, 18.129670654625812]
  metrics:
    stroke_amplitude_deg: 59.48198230299851
    mean_lift_N: 0.02045666675193107
    mean_lift_gf: 2.0859994750430646
    mean_drag_N: 0.013694354652747407
    lift_to_drag: 1.4938029042374033
    lift_coefficient: 1.3815598726328548
    aero_power_W: 0.056277427543546234
    damping_power_W: 0.001290139883882775
    input_power_W: 0.057571787150671905
    rotation_amplitude_deg: 67.20402572665347
    alpha_midstroke_deg: 24.912321217827724
    flip_phase_deg: -16.054519758638534
    flip_duration: 0.167125
    floquet_multipliers:
    - [-0.09209731249136177, 0.1110384418039601]
    - [-0.09209731249136177, -0.1110384418039601]
    - [0.006106191547336474, 0.0]
    - [8.281198458813202e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.32949844313952e-05}
  stable: true
  collocation_multipliers:
  - [-0.09209731249136177, 0.1110384418039601]
  - [-0.09209731249136177, -0.1110384418039601]
  - [0.006106191547336474, 0.0]
  - [8.281198458813202e-07, 0.0]
  arclength: 4.948698862950453
  newton_iterations: 3
- parameter: 8.930107736973586
  frequency_hz: 8.93010773697
  initial_state: [0.8889660415335638, -1.0830043821967905, 31.07807018476089, 17.56704650305272]
  metrics:
    stroke_amplitude_deg: 59.602866868467494
    mean_lift_N: 0.02063669442389029
    mean_lift_gf: 2.1043571886312136
    mean_drag_N: 0.013798501410858588
    lift_to_drag: 1.4955750490158632
    lift_coefficient: 1.3819903436414545
    aero_power_W: 0.05698837814240425
    damping_power_W: 0.0012955758300532594
    input_power_W: 0.05828820748611935
    rotation_amplitude_deg: 67.21641096096701
    alpha_midstroke_deg: 24.92391965410897
    flip_phase_deg: -16.065402706271165
    flip_duration: 0.16837500000000002
    floquet_multipliers:
    - [-0.0777218204444539, 0.12091564063620276]
    - [-0.0777218204444539, -0.12091564063620276]
    - [0.00020114124617726567, 0.0]
    - [2.711089641748048e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.29738285888088e-05}
  stable: true
  collocation_multipliers:
  - [-0.0777218204444539, 0.12091564063620276]
  - [-0.0777218204444539, -0.12091564063620276]
  - [0.00020114124617726567, 0.0]
  - [2.711089641748048e-05, 0.0]
  arclength: 4.972522836176224
  newton_iterations: 3
- parameter: 8.955825379603485
  frequency_hz: 8.9558253796
  initial_state: [0.8886492676578548, -1.0815641920274603, 31.48898007690844, 16.588112034333292]
  metrics:
    stroke_amplitude_deg: 59.78612865586993
    mean_lift_N: 0.020877496909638638
    mean_lift_gf: 2.128912208515511
    mean_drag_N: 0.013933530659447677
    lift_to_drag: 1.498363725599052
    lift_coefficient: 1.3815891064173458
    aero_power_W: 0.05795999757549777
    damping_power_W: 0.0013053517807168704
    input_power_W: 0.0592696622298802
    rotation_amplitude_deg: 67.2341564610607
    alpha_midstroke_deg: 24.951974995898087
    flip_phase_deg: -16.12143899038701
    flip_duration: 0.1695
    floquet_multipliers:
    - [-0.06712681362558612, 0.12999942793593874]
    - [-0.06712681362558612, -0.12999942793593874]
    - [0.0003414880894673602, 0.0]
    - [1.3260810409024772e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.276696885556911e-05}
  stable: true
  collocation_multipliers:
  - [-0.06712681362558612, 0.12999942793593874]
  - [-0.06712681362558612, -0.12999942793593874]
  - [0.0003414880894673602, 0.0]
  - [1.3260810409024772e-05, 0.0]
  arclength: 5.003494001369727
  newton_iterations: 3
- parameter: 8.98948949194717
  frequency_hz: 8.98948949195
  initial_state: [0.8882834058622774, -1.0819261838158682, 32.05963099065772, 15.122199811034035]
  metrics:
    stroke_amplitude_deg: 60.0542957773215
    mean_lift_N: 0.021200733616864757
    mean_lift_gf: 2.1618731796143185
    mean_drag_N: 0.01411155283794591
    lift_to_drag: 1.502367164005939
    lift_coefficient: 1.3800831231854067
    aero_power_W: 0.05929348194313667
    damping_power_W: 0.0013213384894068894
    input_power_W: 0.06061675759791202
    rotation_amplitude_deg: 67.25945033521589
    alpha_midstroke_deg: 24.9463232435366
    flip_phase_deg: -16.235846201070984
    flip_duration: 0.16999999999999998
    floquet_multipliers:
    - [-0.0554636691180485, 0.14100277145833107]
    - [-0.0554636691180485, -0.14100277145833107]
    - [0.003251904350302499, 0.0]
    - [1.3137306840861612e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.195758805363895e-05}
  stable: true
  collocation_multipliers:
  - [-0.0554636691180485, 0.14100277145833107]
  - [-0.0554636691180485, -0.14100277145833107]
  - [0.003251904350302499, 0.0]
  - [1.3137306840861612e-06, 0.0]
  arclength: 5.043756516121281
  newton_iterations: 5
- parameter: 9.030662663650704
  frequency_hz: 9.03066266365
  initial_state: [0.887999187505046, -1.0846674836199548, 32.789095427788176, 13.103517690403546]
  metrics:
    stroke_amplitude_deg: 60.414996389241544
    mean_lift_N: 0.021605181768210458
    mean_lift_gf: 2.203115413337935
    mean_drag_N: 0.01432544494735093
    lift_to_drag: 1.5081682871013162
    lift_coefficient: 1.377024757433685
    aero_power_W: 0.0609821722248433
    damping_power_W: 0.001344111074601504
    input_power_W: 0.062328445141319404
    rotation_amplitude_deg: 67.29517115689941
    alpha_midstroke_deg: 24.955984653686233
    flip_phase_deg: -16.417302332804148
    flip_duration: 0.1695
    floquet_multipliers:
    - [-0.043454491309162874, 0.15090098727759751]
    - [-0.043454491309162874, -0.15090098727759751]
    - [0.006533996134301655, 0.0]
    - [5.525062057551018e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.468467518642873e-05}
  stable: true
  collocation_multipliers:
  - [-0.043454491309162874, 0.15090098727759751]
  - [-0.043454491309162874, -0.15090098727759751]
  - [0.006533996134301655, 0.0]
  - [5.525062057551018e-07, 0.0]
  arclength: 5.096097785298301
  newton_iterations: 4
- parameter: 9.084969100067646
  frequency_hz: 9.08496910007
  initial_state: [0.8876254510086683, -1.0908696565175193, 33.796901091756226, 10.365517038216472]
  metrics:
    stroke_amplitude_deg: 60.92953372746437
    mean_lift_N: 0.022154837797985726
    mean_lift_gf: 2.2591647298502266
    mean_drag_N: 0.01460999201112203
    lift_to_drag: 1.5164168317901947
    lift_coefficient: 1.37176124068374
    aero_power_W: 0.06331490413163285
    damping_power_W: 0.001378275110942956
    input_power_W: 0.06469536900956291
    rotation_amplitude_deg: 67.34900201956803
    alpha_midstroke_deg: 24.93890592580617
    flip_phase_deg: -16.69122856653498
    flip_duration: 0.16725
    floquet_multipliers:
    - [-0.029183272753963832, 0.1608986560888219]
    - [-0.029183272753963832, -0.1608986560888219]
    - [0.008885963617332793, 0.0]
    - [3.500300561861856e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.384735291919021e-05}
  stable: true
  collocation_multipliers:
  - [-0.029183272753963832, 0.1608986560888219]
  - [-0.029183272753963832, -0.1608986560888219]
  - [0.008885963617332793, 0.0]
  - [3.500300561861856e-07, 0.0]
  arclength: 5.164141435228427
  newton_iterations: 2
- parameter: 9.173157527781036
  frequency_hz: 9.17315752778
  initial_state: [0.8869211545297939, -1.1047473346538639, 35.525830261704535, 5.81916942048237]
  metrics:
    stroke_amplitude_deg: 61.841108124271194
    mean_lift_N: 0.023085446424375645
    mean_lift_gf: 2.3540604002769188
    mean_drag_N: 0.015077083827439632
    lift_to_drag: 1.531161243685675
    lift_coefficient: 1.3610015481327993
    aero_power_W: 0.06734596234224376
    damping_power_W: 0.0014414910067904875
    input_power_W: 0.06878968615650012
    rotation_amplitude_deg: 67.43960089426194
    alpha_midstroke_deg: 24.889339739490158
    flip_phase_deg: -17.176383099153473
    flip_duration: 0.16125
    floquet_multipliers:
    - [-0.005239767859866958, 0.1723472374951548]
    - [-0.005239767859866958, -0.1723472374951548]
    - [0.008835361875879928, 0.0]
    - [2.7333570550686104e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.245846275264884e-05}
  stable: true
  collocation_multipliers:
  - [-0.005239767859866958, 0.1723472374951548]
  - [-0.005239767859866958, -0.1723472374951548]
  - [0.008835361875879928, 0.0]
  - [2.7333570550686104e-07, 0.0]
  arclength: 5.273011275116629
  newton_iterations: 2
- parameter: 9.328843068027206
  frequency_hz: 9.32884306803
  initial_state: [0.8838810646224228, -1.1330769302703525, 38.64206484677381, 5.482568233976059]
  metrics:
    stroke_amplitude_deg: 63.36616029048964
    mean_lift_N: 0.024846562427776175
    mean_lift_gf: 2.53364425443716
    mean_drag_N: 0.015987557577484896
    lift_to_drag: 1.5541187143411648
    lift_coefficient: 1.3489893623861546
    aero_power_W: 0.07475837433728896
    damping_power_W: 0.0015362258435128542
    input_power_W: 0.07629683176435255
    rotation_amplitude_deg: 67.5708206697478
    alpha_midstroke_deg: 24.88475319756857
    flip_phase_deg: -17.38067912469417
    flip_duration: 0.15525
    floquet_multipliers:
    - [-0.07943221104978934, 0.1955951199688183]
    - [-0.07943221104978934, -0.1955951199688183]
    - [0.11437320866801641, 0.0]
    - [7.027117163662777e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.924870534105661e-05}
  stable: true
  collocation_multipliers:
  - [-0.07943221104978934, 0.1955951199688183]
  - [-0.07943221104978934, -0.1955951199688183]
  - [0.11437320866801641, 0.0]
  - [7.027117163662777e-09, 0.0]
  arclength: 5.447203018937752
  newton_iterations: 9
- parameter: 9.351125709848873
  frequency_hz: 9.35112570985
  initial_state: [0.8822100931252327, -1.1288691411784784, 38.9758455035971, 8.283630749203263]
  metrics:
    stroke_amplitude_deg: 63.43186017984076
    mean_lift_N: 0.025078387376175768
    mean_lift_gf: 2.5572838202827435
    mean_drag_N: 0.016133528309024366
    lift_to_drag: 1.5544267128566076
    lift_coefficient: 1.3522889266256775
    aero_power_W: 0.0756375321970688
    damping_power_W: 0.0015344451437058401
    input_power_W: 0.07717418300064666
    rotation_amplitude_deg: 67.56960607471214
    alpha_midstroke_deg: 24.82533192491518
    flip_phase_deg: -17.216463982397332
    flip_duration: 0.15825000000000003
    floquet_multipliers:
    - [-0.057782451466906304, 0.1476558157372213]
    - [-0.057782451466906304, -0.1476558157372213]
    - [0.031572315453721016, 0.0]
    - [6.131217506134217e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.858028146535638e-05}
  stable: true
  collocation_multipliers:
  - [-0.057782451466906304, 0.1476558157372213]
  - [-0.057782451466906304, -0.1476558157372213]
  - [0.031572315453721016, 0.0]
  - [6.131217506134217e-08, 0.0]
  arclength: 5.47333178051092
  newton_iterations: 5
- parameter: 9.3809319229877
  frequency_hz: 9.38093192299
  initial_state: [0.8801325472837269, -1.1247455372271622, 39.490630330433895, 9.072236205428979]
  metrics:
    stroke_amplitude_deg: 63.59653298637305
    mean_lift_N: 0.025390685110835313
    mean_lift_gf: 2.5891293266136053
    mean_drag_N: 0.01631234417791209
    lift_to_drag: 1.5565319633959078
    lift_coefficient: 1.353406136282534
    aero_power_W: 0.07695696453131937
    damping_power_W: 0.0015422274122853955
    input_power_W: 0.07850139405069591
    rotation_amplitude_deg: 67.58379169361332
    alpha_midstroke_deg: 24.870285292633945
    flip_phase_deg: -17.185142859084053
    flip_duration: 0.16025
    floquet_multipliers:
    - [-0.029238079404990288, 0.14129420621609387]
    - [-0.029238079404990288, -0.14129420621609387]
    - [0.0034021864375129362, 0.0]
    - [6.771959532921196e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8051821471146673e-05}
  stable: true
  collocation_multipliers:
  - [-0.029238079404990288, 0.14129420621609387]
  - [-0.029238079404990288, -0.14129420621609387]
  - [0.0034021864375129362, 0.0]
  - [6.771959532921196e-07, 0.0]
  arclength: 5.507299170556039
  newton_iterations: 3
- parameter: 9.419738607799768
  frequency_hz: 9.4197386078
  initial_state: [0.8774458788655153, -1.1212762529515758, 40.20246299718727, 8.870481635768709]
  metrics:
    stroke_amplitude_deg: 63.859443530476184
    mean_lift_N: 0.02580346897732139
    mean_lift_gf: 2.6312215667247623
    mean_drag_N: 0.01653762208440873
    lift_to_drag: 1.5602889487750649
    lift_coefficient: 1.3528906777697396
    aero_power_W: 0.07878301852302678
    damping_power_W: 0.0015587393454051563
    input_power_W: 0.08034393214959966
    rotation_amplitude_deg: 67.61063739005635
    alpha_midstroke_deg: 24.849787380676613
    flip_phase_deg: -17.248593484492933
    flip_duration: 0.16125
    floquet_multipliers:
    - [-0.00850393387034798, 0.14476673661429693]
    - [-0.00850393387034798, -0.14476673661429693]
    - [0.000705408192833966, 0.0]
    - [2.5478152545291076e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.706217021677848e-05}
  stable: true
  collocation_multipliers:
  - [-0.00850393387034798, 0.14476673661429693]
  - [-0.00850393387034798, -0.14476673661429693]
  - [0.000705408192833966, 0.0]
  - [2.5478152545291076e-06, 0.0]
  arclength: 5.5514567776146935
  newton_iterations: 4
- parameter: 9.470116952203721
  frequency_hz: 9.4701169522
  initial_state: [0.873838350423598, -1.1188381070769227, 41.16786210211265, 7.842142471096829]
  metrics:
    stroke_amplitude_deg: 64.24323469561983
    mean_lift_N: 0.0263495970242736
    mean_lift_gf: 2.686911129108676
    mean_drag_N: 0.016825752441322953
    lift_to_drag: 1.566027856178408
    lift_coefficient: 1.3505823328202131
    aero_power_W: 0.08127426418726745
    damping_power_W: 0.0015858698018365997
    input_power_W: 0.08286229568236442
    rotation_amplitude_deg: 67.65154850292576
    alpha_midstroke_deg: 24.863191527671173
    flip_phase_deg: -17.409329186477247
    flip_duration: 0.16125
    floquet_multipliers:
    - [0.00809473115846418, 0.14988959149853942]
    - [0.00809473115846418, -0.14988959149853942]
    - [0.007219483098877383, 0.0]
    - [3.037208780991256e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6087779038294997e-05}
  stable: true
  collocation_multipliers:
  - [0.00809473115846418, 0.14988959149853942]
  - [0.00809473115846418, -0.14988959149853942]
  - [0.007219483098877383, 0.0]
  - [3.037208780991256e-07, 0.0]
  arclength: 5.608861666790944
  newton_iterations: 4
- parameter: 9.535541390488216
  frequency_hz: 9.53554139049
  initial_state: [0.8688807137860021, -1.1177412301640046, 42.4707061365712, 5.911793327962685]
  metrics:
    stroke_amplitude_deg: 64.78764974999973
    mean_lift_N: 0.027074969292708827
    mean_lift_gf: 2.7608785153654742
    mean_drag_N: 0.01719825596596149
    lift_to_drag: 1.5742857500373972
    lift_coefficient: 1.3458770306477539
    aero_power_W: 0.08466985272727783
    damping_power_W: 0.0016272671248938697
    input_power_W: 0.0863011641644944
    rotation_amplitude_deg: 67.71022877988652
    alpha_midstroke_deg: 24.859515952620665
    flip_phase_deg: -17.687868391091904
    flip_duration: 0.16
    floquet_multipliers:
    - [0.024191067011675508, 0.15299767125047575]
    - [0.024191067011675508, -0.15299767125047575]
    - [0.013831285979024563, 0.0]
    - [1.1913093923769855e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.686277829347009e-05}
  stable: true
  collocation_multipliers:
  - [0.024191067011675508, 0.15299767125047575]
  - [0.024191067011675508, -0.15299767125047575]
  - [0.013831285979024563, 0.0]
  - [1.1913093923769855e-07, 0.0]
  arclength: 5.683488022720071
  newton_iterations: 6
- parameter: 9.598495695149706
  frequency_hz: 9.59849569515
  initial_state: [0.863613706499565, -1.1181002690444473, 43.76087769297422, 3.976908727823725]
  metrics:
    stroke_amplitude_deg: 65.33638844906238
    mean_lift_N: 0.02778771298739793
    mean_lift_gf: 2.833558145482701
    mean_drag_N: 0.017555729707920544
    lift_to_drag: 1.5828287089007222
    lift_coefficient: 1.340444316110284
    aero_power_W: 0.08808313484484766
    damping_power_W: 0.0016712881422615642
    input_power_W: 0.0897585372718256
    rotation_amplitude_deg: 67.7702218745951
    alpha_midstroke_deg: 24.802390147205035
    flip_phase_deg: -17.983415745851403
    flip_duration: 0.157
    floquet_multipliers:
    - [0.03812390606713788, 0.15436871041224834]
    - [0.03812390606713788, -0.15436871041224834]
    - [0.017111114876154312, 0.0]
    - [8.415359606701458e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.58372522707398e-05}
  stable: true
  collocation_multipliers:
  - [0.03812390606713788, 0.15436871041224834]
  - [0.03812390606713788, -0.15436871041224834]
  - [0.017111114876154312, 0.0]
  - [8.415359606701458e-08, 0.0]
  arclength: 5.758114378649197
  newton_iterations: 2
- parameter: 9.700778559453349
  frequency_hz: 9.70077855945
  initial_state: [0.8539507335919171, -1.120019114118379, 45.918341444388574, 0.8305525049922077]
  metrics:
    stroke_amplitude_deg: 66.26231241629303
    mean_lift_N: 0.028974096200404385
    mean_lift_gf: 2.9545355651934537
    mean_drag_N: 0.018138656869454973
    lift_to_drag: 1.5973672366665699
    lift_coefficient: 1.330381237325615
    aero_power_W: 0.09390171927840359
    damping_power_W: 0.0017490519453408604
    input_power_W: 0.09565499829773741
    rotation_amplitude_deg: 67.87006795848077
    alpha_midstroke_deg: 24.805268178980093
    flip_phase_deg: -18.481338410762156
    flip_duration: 0.15150000000000002
    floquet_multipliers:
    - [0.05962251082760494, 0.153984756903586]
    - [0.05962251082760494, -0.153984756903586]
    - [0.014961888819204888, 0.0]
    - [8.187290449262333e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.419083234735918e-05}
  stable: true
  collocation_multipliers:
  - [0.05962251082760494, 0.153984756903586]
  - [0.05962251082760494, -0.153984756903586]
  - [0.014961888819204888, 0.0]
  - [8.187290449262333e-08, 0.0]
  arclength: 5.8775165481358
  newton_iterations: 2
- parameter: 9.784743625759104
  frequency_hz: 9.78474362576
  initial_state: [0.8449034396072977, -1.1221931893001988, 47.733864991567835, -1.789220303469245]
  metrics:
    stroke_amplitude_deg: 67.02317757476723
    mean_lift_N: 0.029977464959935668
    mean_lift_gf: 3.056850704362414
    mean_drag_N: 0.018630592123755448
    lift_to_drag: 1.6090452069804093
    lift_coefficient: 1.322386921258321
    aero_power_W: 0.09886397085556434
    damping_power_W: 0.0018137423423745626
    input_power_W: 0.10068202110005789
    rotation_amplitude_deg: 67.95292518771768
    alpha_midstroke_deg: 24.80491376528476
    flip_phase_deg: -18.806670726979792
    flip_duration: 0.14725000000000002
    floquet_multipliers:
    - [0.0789719180048972, 0.1488100817723551]
    - [0.0789719180048972, -0.1488100817723551]
    - [0.002775355486636662, 0.0]
    - [3.569706203089604e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.278720343434677e-05}
  stable: true
  collocation_multipliers:
  - [0.0789719180048972, 0.1488100817723551]
  - [0.0789719180048972, -0.1488100817723551]
  - [0.002775355486636662, 0.0]
  - [3.569706203089604e-07, 0.0]
  arclength: 5.9730382837250815
  newton_iterations: 3
- parameter: 9.817150231561525
  frequency_hz: 9.81715023156
  initial_state: [0.8408578190497084, -1.1242425172246335, 48.4170674795209, -3.9722803274312484]
  metrics:
    stroke_amplitude_deg: 67.11760007500284
    mean_lift_N: 0.030391251302020465
    mean_lift_gf: 3.099045168535684
    mean_drag_N: 0.01889606891635545
    lift_to_drag: 1.6083372386367298
    lift_coefficient: 1.3280592183797366
    aero_power_W: 0.10034387541829144
    damping_power_W: 0.001807914818099728
    input_power_W: 0.10215604180361366
    rotation_amplitude_deg: 67.94464801941365
    alpha_midstroke_deg: 24.82440752554178
    flip_phase_deg: -18.351357376434628
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.014927948790643443, 0.20802638000785625]
    - [0.014927948790643443, -0.20802638000785625]
    - [0.10801085796852898, 0.0]
    - [3.831896767405118e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.161836292235918e-05}
  stable: true
  collocation_multipliers:
  - [0.014927948790643443, 0.20802638000785625]
  - [0.014927948790643443, -0.20802638000785625]
  - [0.10801085796852898, 0.0]
  - [3.831896767405118e-09, 0.0]
  arclength: 6.004082847791598
  newton_iterations: 7
- parameter: 9.833010890442585
  frequency_hz: 9.83301089044
  initial_state: [0.8386627473936286, -1.124969378218526, 48.74173024724791, -4.645490790856072]
  metrics:
    stroke_amplitude_deg: 67.16384674004483
    mean_lift_N: 0.030572931911815815
    mean_lift_gf: 3.1175714348748875
    mean_drag_N: 0.019007504154878407
    lift_to_drag: 1.6084664068832553
    lift_coefficient: 1.3298586915484563
    aero_power_W: 0.10109059332399643
    damping_power_W: 0.0018080034276679571
    input_power_W: 0.10290283395378777
    rotation_amplitude_deg: 67.94548676295776
    alpha_midstroke_deg: 24.80665938953414
    flip_phase_deg: -18.24270022803559
    flip_duration: 0.15225
    floquet_multipliers:
    - [0.0012045691180426546, 0.16933507390262756]
    - [0.0012045691180426546, -0.16933507390262756]
    - [0.05304013588106274, 0.0]
    - [1.3352230296093292e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.1176729158718485e-05}
  stable: true
  collocation_multipliers:
  - [0.0012045691180426546, 0.16933507390262756]
  - [0.0012045691180426546, -0.16933507390262756]
  - [0.05304013588106274, 0.0]
  - [1.3352230296093292e-08, 0.0]
  arclength: 6.0227095862315085
  newton_iterations: 4
- parameter: 9.854654079967748
  frequency_hz: 9.85465407997
  initial_state: [0.8356424410987415, -1.125722175742627, 49.188969780628945, -5.338316831689572]
  metrics:
    stroke_amplitude_deg: 67.25918622784243
    mean_lift_N: 0.030817404006092865
    mean_lift_gf: 3.142500650690385
    mean_drag_N: 0.019147392060755507
    lift_to_drag: 1.6094831039291357
    lift_coefficient: 1.3308301697709402
    aero_power_W: 0.10219426097197798
    damping_power_W: 0.0018134535522886114
    input_power_W: 0.10401194602397507
    rotation_amplitude_deg: 67.95328129455012
    alpha_midstroke_deg: 24.79522932303226
    flip_phase_deg: -18.19269254058263
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.014231412606767784, 0.14679745816161652]
    - [0.014231412606767784, -0.14679745816161652]
    - [0.01798161598311657, 0.0]
    - [5.776448521754234e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.068282413925707e-05}
  stable: true
  collocation_multipliers:
  - [0.014231412606767784, 0.14679745816161652]
  - [0.014231412606767784, -0.14679745816161652]
  - [0.01798161598311657, 0.0]
  - [5.776448521754234e-08, 0.0]
  arclength: 6.046924346203391
  newton_iterations: 4
- parameter: 9.883215302335831
  frequency_hz: 9.88321530234
  initial_state: [0.8315758437189299, -1.1265049484514038, 49.78285363361681, -6.076904064073597]
  metrics:
    stroke_amplitude_deg: 67.40836384724147
    mean_lift_N: 0.031138987877363942
    mean_lift_gf: 3.1752930794271177
    mean_drag_N: 0.019324021822623404
    lift_to_drag: 1.6114134088230165
    lift_coefficient: 1.331045736957417
    aero_power_W: 0.10371920131062745
    damping_power_W: 0.001824575491423496
    input_power_W: 0.10554801362100033
    rotation_amplitude_deg: 67.97072688311691
    alpha_midstroke_deg: 24.797515317320435
    flip_phase_deg: -18.194104607802227
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.029783625583573774, 0.13840362872838077]
    - [0.029783625583573774, -0.13840362872838077]
    - [0.0018457600810315572, 0.0]
    - [5.914507393724095e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.01411528652424e-05}
  stable: true
  collocation_multipliers:
  - [0.029783625583573774, 0.13840362872838077]
  - [0.029783625583573774, -0.13840362872838077]
  - [0.0018457600810315572, 0.0]
  - [5.914507393724095e-07, 0.0]
  arclength: 6.0784035341668385
  newton_iterations: 4
- parameter: 9.920578996630498
  frequency_hz: 9.92057899663
  initial_state: [0.8260946277689636, -1.1272879807778196, 50.56312814661358, -6.861739952138766]
  metrics:
    stroke_amplitude_deg: 67.62279012767554
    mean_lift_N: 0.03156007500094695
    mean_lift_gf: 3.218232016126501
    mean_drag_N: 0.01954882574672666
    lift_to_drag: 1.6144230558826025
    lift_coefficient: 1.3304249679290072
    aero_power_W: 0.1057827574417374
    damping_power_W: 0.0018426027796595416
    input_power_W: 0.10762960874402103
    rotation_amplitude_deg: 67.99607515717553
    alpha_midstroke_deg: 24.74843877710141
    flip_phase_deg: -18.25028012577123
    flip_duration: 0.15525
    floquet_multipliers:
    - [0.0427789626951718, 0.13535102825914663]
    - [0.0427789626951718, -0.13535102825914663]
    - [0.0007482561618543743, 0.0]
    - [1.5452000518006504e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.947354890221749e-05}
  stable: true
  collocation_multipliers:
  - [0.0427789626951718, 0.13535102825914663]
  - [0.0427789626951718, -0.13535102825914663]
  - [0.0007482561618543743, 0.0]
  - [1.5452000518006504e-06, 0.0]
  arclength: 6.119326478519321
  newton_iterations: 3
- parameter: 9.969330800443515
  frequency_hz: 9.96933080044
  initial_state: [0.8186349845041294, -1.1279803008871614, 51.58394010440917, -7.646638000180039]
  metrics:
    stroke_amplitude_deg: 67.91899038215601
    mean_lift_N: 0.032110891709123554
    mean_lift_gf: 3.2743996888971822
    mean_drag_N: 0.01983650870102189
    lift_to_drag: 1.6187773863386223
    lift_coefficient: 1.3287720375319783
    aero_power_W: 0.10855398062623847
    damping_power_W: 0.0018695591577896243
    input_power_W: 0.1104278052310253
    rotation_amplitude_deg: 68.03146686698238
    alpha_midstroke_deg: 24.775267766295247
    flip_phase_deg: -18.370924324554924
    flip_duration: 0.1555
    floquet_multipliers:
    - [0.05415469453810558, 0.13339048567827452]
    - [0.05415469453810558, -0.13339048567827452]
    - [0.006879599991464871, 0.0]
    - [1.645384750418789e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.862656681693439e-05}
  stable: true
  collocation_multipliers:
  - [0.05415469453810558, 0.13339048567827452]
  - [0.05415469453810558, -0.13339048567827452]
  - [0.006879599991464871, 0.0]
  - [1.645384750418789e-07, 0.0]
  arclength: 6.172526306177548
  newton_iterations: 3
- parameter: 10.032922416152017
  frequency_hz: 10.0329224162
  initial_state: [0.8083404151332096, -1.1284015133870828, 52.916606747112525, -8.295732040912128]
  metrics:
    stroke_amplitude_deg: 68.31803383679348
    mean_lift_N: 0.03283156605808688
    mean_lift_gf: 3.3478880206887043
    mean_drag_N: 0.02020604752571032
    lift_to_drag: 1.6248386042006364
    lift_coefficient: 1.3258016165878372
    aero_power_W: 0.11226834436458209
    damping_power_W: 0.0019083921116140837
    input_power_W: 0.1141810485188951
    rotation_amplitude_deg: 68.08249191705573
    alpha_midstroke_deg: 24.758101437528982
    flip_phase_deg: -18.570289066785644
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.06586909420102771, 0.1301812584331931]
    - [0.06586909420102771, -0.1301812584331931]
    - [0.016158382752332417, 0.0]
    - [3.8092600321646945e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.776495972718894e-05}
  stable: true
  collocation_multipliers:
  - [0.06586909420102771, 0.1301812584331931]
  - [0.06586909420102771, -0.1301812584331931]
  - [0.016158382752332417, 0.0]
  - [3.8092600321646945e-08, 0.0]
  arclength: 6.241686082133243
  newton_iterations: 3
- parameter: 10.115926238215653
  frequency_hz: 10.1159262382
  initial_state: [0.7939009943123827, -1.1282720727712823, 54.65157071112429, -8.48136613210931]
  metrics:
    stroke_amplitude_deg: 68.84323282139863
    mean_lift_N: 0.033773629615105244
    mean_lift_gf: 3.4439517689634322
    mean_drag_N: 0.020681544385488512
    lift_to_drag: 1.6330322816125362
    lift_coefficient: 1.3211632571971832
    aero_power_W: 0.11724406122536389
    damping_power_W: 0.0019630089164819585
    input_power_W: 0.1192114470379573
    rotation_amplitude_deg: 68.15091083711329
    alpha_midstroke_deg: 24.779154222234794
    flip_phase_deg: -18.86430168342481
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.07825852529245006, 0.12684302287753296]
    - [0.07825852529245006, -0.12684302287753296]
    - [0.024495814061319846, 0.0]
    - [3.91299563893654e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.6715401248834475e-05}
  stable: true
  collocation_multipliers:
  - [0.07825852529245006, 0.12684302287753296]
  - [0.07825852529245006, -0.12684302287753296]
  - [0.024495814061319846, 0.0]
  - [3.91299563893654e-08, 0.0]
  arclength: 6.3315937908756466
  newton_iterations: 4
- parameter: 10.224434943877352
  frequency_hz: 10.2244349439
  initial_state: [0.7732790582751745, -1.1273258805904895, 56.89770699326538, -7.413734119128934]
  metrics:
    stroke_amplitude_deg: 69.51522590921981
    mean_lift_N: 0.035001389371558236
    mean_lift_gf: 3.5691484218931273
    mean_drag_N: 0.02129291409031755
    lift_to_drag: 1.6438045644242885
    lift_coefficient: 1.3144962341563389
    aero_power_W: 0.12390302986216335
    damping_power_W: 0.002038354890622879
    input_power_W: 0.12594496109468087
    rotation_amplitude_deg: 68.24316880716246
    alpha_midstroke_deg: 24.77768814417021
    flip_phase_deg: -19.26657144116263
    flip_duration: 0.14950000000000002
    floquet_multipliers:
    - [0.09209490612728913, 0.12122972849991971]
    - [0.09209490612728913, -0.12122972849991971]
    - [0.02915921902171692, 0.0]
    - [2.9991841772413607e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.839606970816823e-05}
  stable: true
  collocation_multipliers:
  - [0.09209490612728913, 0.12122972849991971]
  - [0.09209490612728913, -0.12122972849991971]
  - [0.02915921902171692, 0.0]
  - [2.9991841772413607e-08, 0.0]
  arclength: 6.4484738122407705
  newton_iterations: 6
- parameter: 10.333866605880237
  frequency_hz: 10.3338666059
  initial_state: [0.7504894738483366, -1.126191903321634, 59.12723252566161, -4.645491970305961]
  metrics:
    stroke_amplitude_deg: 70.15804611131307
    mean_lift_N: 0.036229530910828395
    mean_lift_gf: 3.6943840058356723
    mean_drag_N: 0.02190048167371058
    lift_to_drag: 1.654280095324043
    lift_coefficient: 1.307659305757259
    aero_power_W: 0.13072990484704844
    damping_power_W: 0.002116320444108022
    input_power_W: 0.1328486624847129
    rotation_amplitude_deg: 68.33418182871534
    alpha_midstroke_deg: 24.678506946629877
    flip_phase_deg: -19.657842805724613
    flip_duration: 0.146
    floquet_multipliers:
    - [0.104775786794184, 0.11426331474204927]
    - [0.104775786794184, -0.11426331474204927]
    - [0.022309392445298497, 0.0]
    - [3.137256665903074e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.834563864507264e-05}
  stable: true
  collocation_multipliers:
  - [0.104775786794184, 0.11426331474204927]
  - [0.104775786794184, -0.11426331474204927]
  - [0.022309392445298497, 0.0]
  - [3.137256665903074e-08, 0.0]
  arclength: 6.5653538336058945
  newton_iterations: 5
- parameter: 10.483936852656411
  frequency_hz: 10.4839368527
  initial_state: [0.7167862283029968, -1.1261088117296534, 62.0905920476119, -1.5869223897069147]
  metrics:
    stroke_amplitude_deg: 70.76911765313085
    mean_lift_N: 0.03797019294271782
    mean_lift_gf: 3.8718821353589474
    mean_drag_N: 0.02285864888526027
    lift_to_drag: 1.6610864943641435
    lift_coefficient: 1.308636473619085
    aero_power_W: 0.13948213648034366
    damping_power_W: 0.0021822254410888663
    input_power_W: 0.14166667256245322
    rotation_amplitude_deg: 68.4053080641002
    alpha_midstroke_deg: 24.66673732130863
    flip_phase_deg: -19.396393603045166
    flip_duration: 0.14775000000000002
    floquet_multipliers:
    - [0.09365352113513797, 0.16844117865655867]
    - [0.09365352113513797, -0.16844117865655867]
    - [0.08208648490203674, 0.0]
    - [3.901354067833957e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6310406526073914e-05}
  stable: true
  collocation_multipliers:
  - [0.09365352113513797, 0.16844117865655867]
  - [0.09365352113513797, -0.16844117865655867]
  - [0.08208648490203674, 0.0]
  - [3.901354067833957e-09, 0.0]
  arclength: 6.7172978613805565
  newton_iterations: 8
- parameter: 10.573821687659956
  frequency_hz: 10.5738216877
  initial_state: [0.6947808217443446, -1.1264946995587646, 63.74227628185894, 2.963854659140523]
  metrics:
    stroke_amplitude_deg: 71.02563325023608
    mean_lift_N: 0.03893522399594409
    mean_lift_gf: 3.9702879164591462
    mean_drag_N: 0.023394304661683973
    lift_to_drag: 1.6643035370789878
    lift_coefficient: 1.3096675136750935
    aero_power_W: 0.14453134164308165
    damping_power_W: 0.0022177061986283645
    input_power_W: 0.14675125988731016
    rotation_amplitude_deg: 68.44753463722797
    alpha_midstroke_deg: 24.688510274455307
    flip_phase_deg: -19.333956179901932
    flip_duration: 0.15025
    floquet_multipliers:
    - [0.08376753338301016, 0.11188627033250816]
    - [0.08376753338301016, -0.11188627033250816]
    - [0.005612203799683681, 0.0]
    - [1.1327433285585685e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5073435157203063e-05}
  stable: true
  collocation_multipliers:
  - [0.08376753338301016, 0.11188627033250816]
  - [0.08376753338301016, -0.11188627033250816]
  - [0.005612203799683681, 0.0]
  - [1.1327433285585685e-07, 0.0]
  arclength: 6.808464278045354
  newton_iterations: 4
- parameter: 10.68964152961869
  frequency_hz: 10.6896415296
  initial_state: [0.664586282347053, -1.1297000854200223, 65.81137751642102, 12.547224606159993]
  metrics:
    stroke_amplitude_deg: 71.37677679445366
    mean_lift_N: 0.040127797094587817
    mean_lift_gf: 4.09189652884398
    mean_drag_N: 0.02403065258966746
    lift_to_drag: 1.669858816561715
    lift_coefficient: 1.3077289616100676
    aero_power_W: 0.15122665752758774
    damping_power_W: 0.0022778797328004614
    input_power_W: 0.1535047163534166
    rotation_amplitude_deg: 68.51568266385458
    alpha_midstroke_deg: 24.67084281235061
    flip_phase_deg: -19.486386502690056
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.09909617569821741, 0.09734562978653173]
    - [0.09909617569821741, -0.09734562978653173]
    - [0.002717749684842469, 0.0]
    - [2.6827452631504836e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1666939794573246e-06}
  stable: true
  collocation_multipliers:
  - [0.09909617569821741, 0.09734562978653173]
  - [0.09909617569821741, -0.09734562978653173]
  - [0.002717749684842469, 0.0]
  - [2.6827452631504836e-07, 0.0]
  arclength: 6.92698061970959
  newton_iterations: 8
- parameter: 10.75868507222468
  frequency_hz: 10.7586850722
  initial_state: [0.6457385690653584, -1.1341052097123878, 67.00729656637402, 19.963914276179683]
  metrics:
    stroke_amplitude_deg: 71.56934130157052
    mean_lift_N: 0.040816895482488014
    mean_lift_gf: 4.162165008691859
    mean_drag_N: 0.02439314551603972
    lift_to_drag: 1.6732936494659474
    lift_coefficient: 1.3061110693595068
    aero_power_W: 0.15520937994790857
    damping_power_W: 0.0023159786157225925
    input_power_W: 0.15752547568899575
    rotation_amplitude_deg: 68.55794632158357
    alpha_midstroke_deg: 24.620623677111915
    flip_phase_deg: -19.6077144538544
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.10519109794458589, 0.09163730594870328]
    - [0.10519109794458589, -0.09163730594870328]
    - [0.008146490507676676, 0.0]
    - [8.978845599841794e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.435328417646563e-07}
  stable: true
  collocation_multipliers:
  - [0.10519109794458589, 0.09163730594870328]
  - [0.10519109794458589, -0.09163730594870328]
  - [0.008146490507676676, 0.0]
  - [8.978845599841794e-08, 0.0]
  arclength: 6.998090424708131
  newton_iterations: 4
- parameter: 10.848333243057935
  frequency_hz: 10.8483332431
  initial_state: [0.6204355446368713, -1.1413790791000311, 68.82444770654291, 14.959220064882336]
  metrics:
    stroke_amplitude_deg: 71.79501893649396
    mean_lift_N: 0.04168798876488211
    mean_lift_gf: 4.2509918029992
    mean_drag_N: 0.024847660746138873
    lift_to_drag: 1.6777429952378953
    lift_coefficient: 1.303793616622767
    aero_power_W: 0.1603249393614077
    damping_power_W: 0.0023662107873033606
    input_power_W: 0.16269776895277707
    rotation_amplitude_deg: 68.61079173704742
    alpha_midstroke_deg: 24.680144458745538
    flip_phase_deg: -19.7778694436608
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.11172367728934142, 0.08503803698957]
    - [0.11172367728934142, -0.08503803698957]
    - [0.014562033510726873, 0.0]
    - [4.957228437665857e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.068159083314527e-05}
  stable: true
  collocation_multipliers:
  - [0.11172367728934142, 0.08503803698957]
  - [0.11172367728934142, -0.08503803698957]
  - [0.014562033510726873, 0.0]
  - [4.957228437665857e-08, 0.0]
  arclength: 7.090533171206236
  newton_iterations: 5
- parameter: 10.964494911380365
  frequency_hz: 10.9644949114
  initial_state: [0.5858613486636101, -1.139822466473846, 71.57114905751476, -20.948736789447803]
  metrics:
    stroke_amplitude_deg: 72.03011897237596
    mean_lift_N: 0.04276959225533286
    mean_lift_gf: 4.361284664521816
    mean_drag_N: 0.02541712002977298
    lift_to_drag: 1.6827080410854427
    lift_coefficient: 1.3008947355755336
    aero_power_W: 0.16681929488452532
    damping_power_W: 0.0024314273028512574
    input_power_W: 0.16925732938923077
    rotation_amplitude_deg: 68.68011831690008
    alpha_midstroke_deg: 24.610044025943647
    flip_phase_deg: -19.990912667284515
    flip_duration: 0.151
    floquet_multipliers:
    - [0.11739343059915296, 0.07375719807934009]
    - [0.11739343059915296, -0.07375719807934009]
    - [0.025074261661241524, 0.0]
    - [2.211455004544384e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.90364297843675e-05}
  stable: true
  collocation_multipliers:
  - [0.11739343059915296, 0.07375719807934009]
  - [0.11739343059915296, -0.07375719807934009]
  - [0.025074261661241524, 0.0]
  - [2.211455004544384e-09, 0.0]
  arclength: 7.210708741653771
  newton_iterations: 4
- parameter: 11.11961365214842
  frequency_hz: 11.1196136521
  initial_state: [0.5371042180722815, -1.126050371725927, 73.89404317708997, -11.380163707729613]
  metrics:
    stroke_amplitude_deg: 72.23335493719732
    mean_lift_N: 0.04412501798833276
    mean_lift_gf: 4.499499624064564
    mean_drag_N: 0.026141955443562653
    lift_to_drag: 1.687900435894835
    lift_coefficient: 1.2976049616688579
    aero_power_W: 0.17514045142418191
    damping_power_W: 0.002516454597269302
    input_power_W: 0.17765510382032149
    rotation_amplitude_deg: 68.76651179765277
    alpha_midstroke_deg: 24.58906901161941
    flip_phase_deg: -20.24014667619837
    flip_duration: 0.1505
    floquet_multipliers:
    - [0.12591252763095684, 0.06547254675375828]
    - [0.12591252763095684, -0.06547254675375828]
    - [0.02940783426316603, 0.0]
    - [2.7255961134504868e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0144381393923735e-05}
  stable: true
  collocation_multipliers:
  - [0.12591252763095684, 0.06547254675375828]
  - [0.12591252763095684, -0.06547254675375828]
  - [0.02940783426316603, 0.0]
  - [2.7255961134504868e-08, 0.0]
  arclength: 7.366936983235567
  newton_iterations: 7
- parameter: 11.211855588892176
  frequency_hz: 11.2118555889
  initial_state: [0.5072408374177, -1.1242970060226098, 75.08395370732329, 3.239930882033117]
  metrics:
    stroke_amplitude_deg: 72.30050158344326
    mean_lift_N: 0.04488058464009772
    mean_lift_gf: 4.576545980543582
    mean_drag_N: 0.026549196297743095
    lift_to_drag: 1.6904686732047307
    lift_coefficient: 1.2957865440316545
    aero_power_W: 0.1798623779909746
    damping_power_W: 0.002565680995620534
    input_power_W: 0.18242608243653832
    rotation_amplitude_deg: 68.81410258076339
    alpha_midstroke_deg: 24.653543172535176
    flip_phase_deg: -20.377419342264414
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.12962071812176504, 0.05873365779622349]
    - [0.12962071812176504, -0.05873365779622349]
    - [0.03167072331662255, 0.0]
    - [2.5671568079563457e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.0834799664662047e-05}
  stable: true
  collocation_multipliers:
  - [0.12962071812176504, 0.05873365779622349]
  - [0.12962071812176504, -0.05873365779622349]
  - [0.03167072331662255, 0.0]
  - [2.5671568079563457e-08, 0.0]
  arclength: 7.460673928184645
  newton_iterations: 3
- parameter: 11.331225632674412
  frequency_hz: 11.3312256327
  initial_state: [0.46769585156028903, -1.1327075331247585, 76.52645557252548, 26.98522303639198]
  metrics:
    stroke_amplitude_deg: 72.32346883130542
    mean_lift_N: 0.045796789251787005
    mean_lift_gf: 4.669972850238053
    mean_drag_N: 0.027047947389895834
    lift_to_drag: 1.693170597813832
    lift_coefficient: 1.2937052232950907
    aero_power_W: 0.1856837988714061
    damping_power_W: 0.002627690672144282
    input_power_W: 0.18830764179654036
    rotation_amplitude_deg: 68.87161901611258
    alpha_midstroke_deg: 24.617971180555866
    flip_phase_deg: -20.537500589277542
    flip_duration: 0.151
    floquet_multipliers:
    - [0.13388178422076924, 0.050069895059797094]
    - [0.13388178422076924, -0.050069895059797094]
    - [0.02871535944891967, 0.0]
    - [2.9507440460243172e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.043330251130823e-05}
  stable: true
  collocation_multipliers:
  - [0.13388178422076924, 0.050069895059797094]
  - [0.13388178422076924, -0.050069895059797094]
  - [0.02871535944891967, 0.0]
  - [2.9507440460243172e-08, 0.0]
  arclength: 7.582531956618445
  newton_iterations: 6
- parameter: 11.449919224608852
  frequency_hz: 11.4499192246
  initial_state: [0.42743101855767346, -1.1470863701504102, 78.76125025653086, 4.439533364830291]
  metrics:
    stroke_amplitude_deg: 72.27158413261
    mean_lift_N: 0.04663738353957496
    mean_lift_gf: 4.755689612617454
    mean_drag_N: 0.027520679634052074
    lift_to_drag: 1.6946305163870035
    lift_coefficient: 1.2921316207246274
    aero_power_W: 0.1910928780423535
    damping_power_W: 0.002686428876713664
    input_power_W: 0.19377264878100706
    rotation_amplitude_deg: 68.92261876934312
    alpha_midstroke_deg: 24.60238352636847
    flip_phase_deg: -20.6632855559211
    flip_duration: 0.151375
    floquet_multipliers:
    - [0.13731675580818015, 0.038975180362247425]
    - [0.13731675580818015, -0.038975180362247425]
    - [0.04029853799806862, 0.0]
    - [2.2434423423166106e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.436056689112975e-05}
  stable: true
  collocation_multipliers:
  - [0.13731675580818015, 0.038975180362247425]
  - [0.13731675580818015, -0.038975180362247425]
  - [0.04029853799806862, 0.0]
  - [2.2434423423166106e-08, 0.0]
  arclength: 7.704389985052246
  newton_iterations: 8
- parameter: 11.516142233095623
  frequency_hz: 11.5161422331
  initial_state: [0.40434275211467563, -1.142506158737833, 80.24620592566635, -30.64042604393438]
  metrics:
    stroke_amplitude_deg: 72.21530353797017
    mean_lift_N: 0.047073677464561384
    mean_lift_gf: 4.800179211510698
    mean_drag_N: 0.027768050730199438
    lift_to_drag: 1.6952460193169376
    lift_coefficient: 1.2912733152916083
    aero_power_W: 0.1939486399785488
    damping_power_W: 0.0027186380845164
    input_power_W: 0.19666123813438027
    rotation_amplitude_deg: 68.94960249962337
    alpha_midstroke_deg: 24.616191380023764
    flip_phase_deg: -20.73214500960636
    flip_duration: 0.151875
    floquet_multipliers:
    - [0.13946985565693298, 0.033919552660725036]
    - [0.13946985565693298, -0.033919552660725036]
    - [0.026423243630143194, 0.0]
    - [3.4667026727835e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.0712349531755156e-05}
  stable: true
  collocation_multipliers:
  - [0.13946985565693298, 0.033919552660725036]
  - [0.13946985565693298, -0.033919552660725036]
  - [0.026423243630143194, 0.0]
  - [3.4667026727835e-08, 0.0]
  arclength: 7.777504802112526
  newton_iterations: 4
- parameter: 11.60586228361279
  frequency_hz: 11.6058622836
  initial_state: [0.37270118434721594, -1.1279226390570516, 81.19288462837213, -28.960781722963393]
  metrics:
    stroke_amplitude_deg: 72.10697134188504
    mean_lift_N: 0.04763111492340307
    mean_lift_gf: 4.857022012960906
    mean_drag_N: 0.028086589943449206
    lift_to_drag: 1.6958667826641
    lift_coefficient: 1.2903097638288483
    aero_power_W: 0.19760236655766011
    damping_power_W: 0.002760588350045082
    input_power_W: 0.20036594848124825
    rotation_amplitude_deg: 68.98413160774028
    alpha_midstroke_deg: 24.61983413715263
    flip_phase_deg: -20.80978766184918
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.1418356198313011, 0.023412804415487366]
    - [0.1418356198313011, -0.023412804415487366]
    - [0.023828260625252548, 0.0]
    - [4.0896527075035046e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4940530393246122e-05}
  stable: true
  collocation_multipliers:
  - [0.1418356198313011, 0.023412804415487366]
  - [0.1418356198313011, -0.023412804415487366]
  - [0.023828260625252548, 0.0]
  - [4.0896527075035046e-08, 0.0]
  arclength: 7.872554064290891
  newton_iterations: 7
- parameter: 11.659847705431593
  frequency_hz: 11.6598477054
  initial_state: [0.3534778172509617, -1.1216784294727304, 81.5726691476066, -18.61479217315435]
  metrics:
    stroke_amplitude_deg: 72.02260426371984
    mean_lift_N: 0.047941152441960094
    mean_lift_gf: 4.88863704139131
    mean_drag_N: 0.028270130382572735
    lift_to_drag: 1.695823535059239
    lift_coefficient: 1.2897265583968087
    aero_power_W: 0.19968991653862955
    damping_power_W: 0.0027857508780018557
    input_power_W: 0.2024781857641699
    rotation_amplitude_deg: 69.00577332304039
    alpha_midstroke_deg: 24.604719732808736
    flip_phase_deg: -20.8572583333576
    flip_duration: 0.15275
    floquet_multipliers:
    - [0.14308487115542404, 0.013754792664550828]
    - [0.14308487115542404, -0.013754792664550828]
    - [0.02344342656330561, 0.0]
    - [3.5202495602639466e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2437623979028232e-05}
  stable: true
  collocation_multipliers:
  - [0.14308487115542404, 0.013754792664550828]
  - [0.14308487115542404, -0.013754792664550828]
  - [0.02344342656330561, 0.0]
  - [3.5202495602639466e-08, 0.0]
  arclength: 7.92958362159791
  newton_iterations: 6
- parameter: 11.71494237493891
  frequency_hz: 11.7149423749
  initial_state: [0.33382106995887717, -1.118221434605385, 81.93412632157252, -6.612300198181868]
  metrics:
    stroke_amplitude_deg: 71.92191149450755
    mean_lift_N: 0.048241156068830456
    mean_lift_gf: 4.919228897618499
    mean_drag_N: 0.028449556762826116
    lift_to_drag: 1.6956733797647499
    lift_coefficient: 1.289221448341143
    aero_power_W: 0.2017219010133293
    damping_power_W: 0.002810899206036016
    input_power_W: 0.20453534782237193
    rotation_amplitude_deg: 69.02569571767168
    alpha_midstroke_deg: 24.614468705698854
    flip_phase_deg: -20.899416510974877
    flip_duration: 0.153
    floquet_multipliers:
    - [0.15669728819395098, 0.0]
    - [0.13242082358315765, 0.0]
    - [0.01933168523293903, 0.0]
    - [4.7715748772176306e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2455563469802952e-05}
  stable: true
  collocation_multipliers:
  - [0.15669728819395098, 0.0]
  - [0.13242082358315765, 0.0]
  - [0.01933168523293903, 0.0]
  - [4.7715748772176306e-08, 0.0]
  arclength: 7.986613178904929
  newton_iterations: 2
- parameter: 11.802380340105888
  frequency_hz: 11.8023803401
  initial_state: [0.3025654278248694, -1.119982469376298, 82.45998783820356, 15.539393612905195]
  metrics:
    stroke_amplitude_deg: 71.73390306026386
    mean_lift_N: 0.04868045943662795
    mean_lift_gf: 4.9640253742743905
    mean_drag_N: 0.028718531358904963
    lift_to_drag: 1.695088750474465
    lift_coefficient: 1.2884842209601457
    aero_power_W: 0.20474513147296677
    damping_power_W: 0.002850229071273593
    input_power_W: 0.2075971134316555
    rotation_amplitude_deg: 69.05357187078427
    alpha_midstroke_deg: 24.646292686359555
    flip_phase_deg: -20.96044873813912
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.17348346756483407, 0.0]
    - [0.12024063825090096, 0.0]
    - [0.010580047819697336, 0.0]
    - [8.865709071623647e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.44369840286435e-06}
  stable: true
  collocation_multipliers:
  - [0.17348346756483407, 0.0]
  - [0.12024063825090096, 0.0]
  - [0.010580047819697336, 0.0]
  - [8.865709071623647e-08, 0.0]
  arclength: 8.077860470596159
  newton_iterations: 5
- parameter: 11.858815931153723
  frequency_hz: 11.8588159312
  initial_state: [0.2823319718828496, -1.1267652687599645, 82.7747813958402, 31.891087094146155]
  metrics:
    stroke_amplitude_deg: 71.59849885435179
    mean_lift_N: 0.048936690009501425
    mean_lift_gf: 4.99015362121636
    mean_drag_N: 0.028876860857570127
    lift_to_drag: 1.6946679298304883
    lift_coefficient: 1.2878244678848614
    aero_power_W: 0.20657609448727995
    damping_power_W: 0.0028760270770946785
    input_power_W: 0.20945562243787905
    rotation_amplitude_deg: 69.07397812822524
    alpha_midstroke_deg: 24.629806664630962
    flip_phase_deg: -21.013106490401732
    flip_duration: 0.15375000000000003
    floquet_multipliers:
    - [0.1821311058935456, 0.0]
    - [0.1154748851333662, 0.0]
    - [0.006358240550889332, 0.0]
    - [1.5357302100778864e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.671415387978948e-05}
  stable: true
  collocation_multipliers:
  - [0.1821311058935456, 0.0]
  - [0.1154748851333662, 0.0]
  - [0.006358240550889332, 0.0]
  - [1.5357302100778864e-07, 0.0]
  arclength: 8.137171210195458
  newton_iterations: 6
- parameter: 11.911642119693797
  frequency_hz: 11.9116421197
  initial_state: [0.26335293497647194, -1.1374969606275107, 83.08143834218896, 47.200535224112166]
  metrics:
    stroke_amplitude_deg: 71.45888348954094
    mean_lift_N: 0.04915699922386467
    mean_lift_gf: 5.012618908991824
    mean_drag_N: 0.029015780245704528
    lift_to_drag: 1.6941470747160705
    lift_coefficient: 1.2871886710440177
    aero_power_W: 0.20819321920643516
    damping_power_W: 0.0029003832519386282
    input_power_W: 0.21109753479489174
    rotation_amplitude_deg: 69.08884145009613
    alpha_midstroke_deg: 24.64648188337601
    flip_phase_deg: -21.064208477232164
    flip_duration: 0.15375000000000003
    floquet_multipliers:
    - [0.18650467146619648, 0.0]
    - [0.11182800728201603, 0.0]
    - [0.000621505217356182, 0.0]
    - [1.6125222910751484e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8628055139403628e-05}
  stable: true
  collocation_multipliers:
  - [0.18650467146619648, 0.0]
  - [0.11182800728201603, 0.0]
  - [0.000621505217356182, 0.0]
  - [1.6125222910751484e-06, 0.0]
  arclength: 8.196481949794757
  newton_iterations: 7
- parameter: 11.939260809612565
  frequency_hz: 11.9392608096
  initial_state: [0.25340073026820703, -1.1442152575516966, 83.44544276172962, 44.530281168329765]
  metrics:
    stroke_amplitude_deg: 71.38205593148118
    mean_lift_N: 0.0492633185580933
    mean_lift_gf: 5.023460463878419
    mean_drag_N: 0.02908329800450341
    lift_to_drag: 1.6938697444308108
    lift_coefficient: 1.2867768887603983
    aero_power_W: 0.20900480629842252
    damping_power_W: 0.0029134150664442944
    input_power_W: 0.21192225328760933
    rotation_amplitude_deg: 69.09894404640941
    alpha_midstroke_deg: 24.595134902724972
    flip_phase_deg: -21.096813449205722
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.19873519804662226, 0.0]
    - [0.10960785933743326, 0.0]
    - [0.00020043982048689862, 0.0]
    - [4.904853015681176e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9025480712682214e-05}
  stable: true
  collocation_multipliers:
  - [0.19873519804662226, 0.0]
  - [0.10960785933743326, 0.0]
  - [0.00020043982048689862, 0.0]
  - [4.904853015681176e-06, 0.0]
  arclength: 8.232068393554338
  newton_iterations: 4
- parameter: 11.975250983182148
  frequency_hz: 11.9752509832
  initial_state: [0.24033765543509739, -1.1508851231942947, 84.20860813251056, 23.181406989183888]
  metrics:
    stroke_amplitude_deg: 71.27848965333166
    mean_lift_N: 0.049392336050144925
    mean_lift_gf: 5.036616586718698
    mean_drag_N: 0.029165290466580975
    lift_to_drag: 1.6935314293111907
    lift_coefficient: 1.286133090034044
    aero_power_W: 0.21002825354864105
    damping_power_W: 0.0029308283855713725
    input_power_W: 0.21296369657307507
    rotation_amplitude_deg: 69.11199064349582
    alpha_midstroke_deg: 24.650231216787386
    flip_phase_deg: -21.147552133959554
    flip_duration: 0.153375
    floquet_multipliers:
    - [0.20564518871930518, 0.0]
    - [0.10701419998930672, 0.0]
    - [0.0009136165346612695, 0.0]
    - [9.908046614202607e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.166866436347872e-05}
  stable: true
  collocation_multipliers:
  - [0.20564518871930518, 0.0]
  - [0.10701419998930672, 0.0]
  - [0.0009136165346612695, 0.0]
  - [9.908046614202607e-07, 0.0]
  arclength: 8.27833077044179
  newton_iterations: 5
- parameter: 12.021339166023395
  frequency_hz: 12.021339166
  initial_state: [0.22334940260726704, -1.1513300628043508, 85.3668299045713, -20.65362309909645]
  metrics:
    stroke_amplitude_deg: 71.14047240302607
    mean_lift_N: 0.04953805799000609
    mean_lift_gf: 5.051476089185001
    mean_drag_N: 0.02925748048855153
    lift_to_drag: 1.693175801976194
    lift_coefficient: 1.2850273115494764
    aero_power_W: 0.21128714321940487
    damping_power_W: 0.002954608757320342
    input_power_W: 0.2142457969237751
    rotation_amplitude_deg: 69.12738125738032
    alpha_midstroke_deg: 24.583888106713157
    flip_phase_deg: -21.234893702840715
    flip_duration: 0.153
    floquet_multipliers:
    - [0.21917810980746286, 0.0]
    - [0.10236455838506492, 0.0]
    - [0.01480803531728769, 0.0]
    - [5.362619326991048e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8879936540045846e-05}
  stable: true
  collocation_multipliers:
  - [0.21917810980746286, 0.0]
  - [0.10236455838506492, 0.0]
  - [0.01480803531728769, 0.0]
  - [5.362619326991048e-08, 0.0]
  arclength: 8.338471860395481
  newton_iterations: 6
- parameter: 12.06953976213515
  frequency_hz: 12.0695397621
  initial_state: [0.20522564889309183, -1.140486456276479, 86.20979537081413, -53.13488219169882]
  metrics:
    stroke_amplitude_deg: 70.99320848221775
    mean_lift_N: 0.04966075386027693
    mean_lift_gf: 5.063987586003062
    mean_drag_N: 0.02933080738047684
    lift_to_drag: 1.6931260437560303
    lift_coefficient: 1.2832487534014687
    aero_power_W: 0.21255316617577044
    damping_power_W: 0.0029823533801221647
    input_power_W: 0.2155403197623896
    rotation_amplitude_deg: 69.14853630246517
    alpha_midstroke_deg: 24.63274247644177
    flip_phase_deg: -21.3764218744335
    flip_duration: 0.152125
    floquet_multipliers:
    - [0.23729418853670287, 0.0]
    - [0.08710117894923781, 0.0]
    - [0.06201238393714293, 0.0]
    - [1.2167857139043677e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.2270573330731295e-05}
  stable: true
  collocation_multipliers:
  - [0.23729418853670287, 0.0]
  - [0.08710117894923781, 0.0]
  - [0.06201238393714293, 0.0]
  - [1.2167857139043677e-08, 0.0]
  arclength: 8.398612950349172
  newton_iterations: 6
- parameter: 12.113566235069117
  frequency_hz: 12.1135662351
  initial_state: [0.1878409686151868, -1.1245341164079796, 86.2186847817247, -46.17408299221776]
  metrics:
    stroke_amplitude_deg: 70.87569241373015
    mean_lift_N: 0.049678737588168626
    mean_lift_gf: 5.065821415893157
    mean_drag_N: 0.0293077845425318
    lift_to_drag: 1.6950697012281586
    lift_coefficient: 1.278628723506065
    aero_power_W: 0.21377972401094406
    damping_power_W: 0.0030228252891282593
    input_power_W: 0.21680610208537332
    rotation_amplitude_deg: 69.1808597056457
    alpha_midstroke_deg: 24.656321986046198
    flip_phase_deg: -21.75739085393871
    flip_duration: 0.14925000000000002
    floquet_multipliers:
    - [0.7363424905801585, 0.0]
    - [0.1512809099280212, 0.0]
    - [0.11032396308810626, 0.0]
    - [1.780555590821539e-09, 0.0]
    stable: true
    periodicity_residual: 0.004323513949205439
  verification: {status: verified, energy_balance_error: 1.638692484589843e-05}
  stable: true
  collocation_multipliers:
  - [0.6201813647634027, 0.0]
  - [0.14569606243795924, 0.0]
  - [0.11415073074628482, 0.0]
  - [8.26114115048065e-10, 0.0]
  arclength: 8.458754040302862
  newton_iterations: 10
- parameter: 12.114022813941768
  frequency_hz: 12.1140228139
  initial_state: [0.18737327686215918, -1.123348485783738, 86.19162692609622, -45.11418197678065]
  metrics:
    stroke_amplitude_deg: 70.88431731189418
    mean_lift_N: 0.04964688253627914
    mean_lift_gf: 5.062573104605461
    mean_drag_N: 0.029274833488431375
    lift_to_drag: 1.6958894934756248
    lift_coefficient: 1.2774016059916706
    aero_power_W: 0.21384879155303843
    damping_power_W: 0.003029099006580772
    input_power_W: 0.21688078569296287
    rotation_amplitude_deg: 69.18914064846952
    alpha_midstroke_deg: 24.676898143005502
    flip_phase_deg: -21.861333544082544
    flip_duration: 0.1485
    floquet_multipliers:
    - [1.0196354463378654, 0.0]
    - [0.16116013064681686, 0.0]
    - [0.10622174450259071, 0.0]
    - [1.2697295965478465e-09, 0.0]
    stable: false
    periodicity_residual: 0.003657973889656287
  verification: {status: verified, energy_balance_error: 1.3348961893608941e-05}
  stable: false
  collocation_multipliers:
  - [1.3234699275752522, 0.0]
  - [0.15881109914352165, 0.0]
  - [0.10610749956681045, 0.0]
  - [2.20453830711653e-10, 0.0]
  arclength: 8.463264622049389
  newton_iterations: 4
- parameter: 12.11107974882214
  frequency_hz: 12.1110797488
  initial_state: [0.188112735142011, -1.1227851015037258, 86.15867826503104, -44.593547214054446]
  metrics:
    stroke_amplitude_deg: 70.90627351047087
    mean_lift_N: 0.04959927214635385
    mean_lift_gf: 5.057718195954159
    mean_drag_N: 0.029228767984660762
    lift_to_drag: 1.6969333833154896
    lift_coefficient: 1.2760063148736285
    aero_power_W: 0.2138499715708896
    damping_power_W: 0.0030348226517653972
    input_power_W: 0.21688685121165846
    rotation_amplitude_deg: 69.19613426542213
    alpha_midstroke_deg: 24.647228257244027
    flip_phase_deg: -21.98135046686249
    flip_duration: 0.14775000000000002
    floquet_multipliers:
    - [1.9813461787925166, 0.0]
    - [0.1648052386038296, 0.0]
    - [0.10268862319002726, 0.0]
    - [2.1095678639021096e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.484157255076412e-06}
  stable: false
  collocation_multipliers:
  - [1.9813461787925166, 0.0]
  - [0.1648052386038296, 0.0]
  - [0.10268862319002726, 0.0]
  - [2.1095678639021096e-10, 0.0]
  arclength: 8.469128378319873
  newton_iterations: 3
- parameter: 12.105795602540717
  frequency_hz: 12.1057956025
  initial_state: [0.18966956070941762, -1.1225240024571117, 86.11701509094279, -44.344588141237054]
  metrics:
    stroke_amplitude_deg: 70.9368162109331
    mean_lift_N: 0.049538284483203465
    mean_lift_gf: 5.05149918506355
    mean_drag_N: 0.029171393861081973
    lift_to_drag: 1.6981802350313226
    lift_coefficient: 1.2744519763360627
    aero_power_W: 0.21380220338496564
    damping_power_W: 0.003040275898018411
    input_power_W: 0.21684417289196506
    rotation_amplitude_deg: 69.20278321038738
    alpha_midstroke_deg: 24.657317472685012
    flip_phase_deg: -22.118183082027766
    flip_duration: 0.14675000000000002
    floquet_multipliers:
    - [2.477579499365084, 0.0]
    - [0.16865043895142462, 0.0]
    - [0.09756198721291814, 0.0]
    - [2.063309406382575e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.81025820718145e-06}
  stable: false
  collocation_multipliers:
  - [2.477579499365084, 0.0]
  - [0.16865043895142462, 0.0]
  - [0.09756198721291814, 0.0]
  - [2.063309406382575e-09, 0.0]
  arclength: 8.476751261471502
  newton_iterations: 3
- parameter: 12.098751373221393
  frequency_hz: 12.0987513732
  initial_state: [0.19179058144995095, -1.1221391769466393, 86.05478550212905, -43.97374578514317]
  metrics:
    stroke_amplitude_deg: 70.97214115122465
    mean_lift_N: 0.049454282028737244
    mean_lift_gf: 5.042933318588636
    mean_drag_N: 0.0290943421767194
    lift_to_drag: 1.6997903485272603
    lift_coefficient: 1.2725051622091257
    aero_power_W: 0.21371670792722164
    damping_power_W: 0.003046656312879592
    input_power_W: 0.2167647454606948
    rotation_amplitude_deg: 69.2109108805472
    alpha_midstroke_deg: 24.69280666560954
    flip_phase_deg: -22.2990646491998
    flip_duration: 0.14575000000000002
    floquet_multipliers:
    - [1.3684947915266612, 0.0]
    - [0.17429860364954275, 0.0]
    - [0.09023415803973327, 0.0]
    - [1.067396663464412e-09, 0.0]
    stable: false
    periodicity_residual: 0.0024369786890872237
  verification: {status: verified, energy_balance_error: 6.3719798652239185e-06}
  stable: false
  collocation_multipliers:
  - [1.2433114311802007, 0.0]
  - [0.17412127544151257, 0.0]
  - [0.0879261602561147, 0.0]
  - [3.1138645272907667e-10, 0.0]
  arclength: 8.486661009568621
  newton_iterations: 4
- parameter: 12.106385043569064
  frequency_hz: 12.1063850436
  initial_state: [0.18884547226709084, -1.1195045085157405, 86.02059906334391, -41.304398898455126]
  metrics:
    stroke_amplitude_deg: 70.94507304508905
    mean_lift_N: 0.049438539420723016
    mean_lift_gf: 5.041328019325969
    mean_drag_N: 0.029075631829376683
    lift_to_drag: 1.7003427375487876
    lift_coefficient: 1.2714660180874957
    aero_power_W: 0.21390207945633785
    damping_power_W: 0.0030536865262300182
    input_power_W: 0.21696049015530505
    rotation_amplitude_deg: 69.21693037850862
    alpha_midstroke_deg: 24.689818089646447
    flip_phase_deg: -22.40348230065928
    flip_duration: 0.14550000000000002
    floquet_multipliers:
    - [0.3660930613162218, 0.0]
    - [0.16940955779892633, 0.0]
    - [0.048875327147193906, 0.0]
    - [7.787208410930996e-09, 0.0]
    stable: true
    periodicity_residual: 0.0015526164390681683
  verification: {status: verified, energy_balance_error: 2.1774345798173602e-05}
  stable: true
  collocation_multipliers:
  - [0.38746313340221167, 0.0]
  - [0.16957874756591967, 0.0]
  - [0.05159459967832583, 0.0]
  - [1.662773571932391e-08, 0.0]
  arclength: 8.489881677700184
  newton_iterations: 9
- parameter: 12.108079402241152
  frequency_hz: 12.1080794022
  initial_state: [0.18821488766955488, -1.1190319244097309, 86.01547499567639, -40.81390118655112]
  metrics:
    stroke_amplitude_deg: 70.93768396130686
    mean_lift_N: 0.04943805896486129
    mean_lift_gf: 5.041279026462787
    mean_drag_N: 0.02907481193875102
    lift_to_drag: 1.7003741612846015
    lift_coefficient: 1.2713626583681068
    aero_power_W: 0.2139367401352661
    damping_power_W: 0.0030547170975146554
    input_power_W: 0.2169961998987294
    rotation_amplitude_deg: 69.2193327223532
    alpha_midstroke_deg: 24.644041045748164
    flip_phase_deg: -22.416206909562806
    flip_duration: 0.14550000000000002
    floquet_multipliers:
    - [0.3254240878745759, 0.0]
    - [0.16769200943341206, 0.0]
    - [0.04064847071105228, 0.0]
    - [3.000654778803498e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.1855986191762415e-05}
  stable: true
  collocation_multipliers:
  - [0.3254240878745759, 0.0]
  - [0.16769200943341206, 0.0]
  - [0.04064847071105228, 0.0]
  - [3.000654778803498e-08, 0.0]
  arclength: 8.491814078579123
  newton_iterations: 2
- parameter: 12.110856746602112
  frequency_hz: 12.1108567466
  initial_state: [0.18719282399279882, -1.118326240679348, 86.00920125292409, -40.065492430489684]
  metrics:
    stroke_amplitude_deg: 70.92546832009343
    mean_lift_N: 0.049439409621100674
    mean_lift_gf: 5.041416755069333
    mean_drag_N: 0.02907547210141247
    lift_to_drag: 1.700382007509998
    lift_coefficient: 1.2712521157047112
    aero_power_W: 0.2139921068270393
    damping_power_W: 0.0030561548116998685
    input_power_W: 0.21705303322399275
    rotation_amplitude_deg: 69.2193054617285
    alpha_midstroke_deg: 24.624805867197125
    flip_phase_deg: -22.431225111820606
    flip_duration: 0.14575000000000002
    floquet_multipliers:
    - [0.26905857778222997, 0.0]
    - [0.16423382343112655, 0.0]
    - [0.025539264260651947, 0.0]
    - [3.559565396648916e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.198349952862113e-05}
  stable: true
  collocation_multipliers:
  - [0.26905857778222997, 0.0]
  - [0.16423382343112655, 0.0]
  - [0.025539264260651947, 0.0]
  - [3.559565396648916e-08, 0.0]
  arclength: 8.494905919985424
  newton_iterations: 2
- parameter: 12.115375775183729
  frequency_hz: 12.1153757752
  initial_state: [0.18554688231676658, -1.117281556792445, 86.00187720539869, -38.91983408253919]
  metrics:
    stroke_amplitude_deg: 70.90553860545116
    mean_lift_N: 0.049444498753791394
    mean_lift_gf: 5.041935702180806
    mean_drag_N: 0.02907926547070689
    lift_to_drag: 1.7003352028819125
    lift_coefficient: 1.2711489739428006
    aero_power_W: 0.21408011204941524
    damping_power_W: 0.003058152583422089
    input_power_W: 0.2171430821110272
    rotation_amplitude_deg: 69.22169462147309
    alpha_midstroke_deg: 24.64600832770125
    flip_phase_deg: -22.44773345767768
    flip_duration: 0.14575000000000002
    floquet_multipliers:
    - [0.22994736723304304, 0.0]
    - [0.1587727774818955, 0.0]
    - [0.009550775414746035, 0.0]
    - [9.462725080912774e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.218573183653842e-05}
  stable: true
  collocation_multipliers:
  - [0.22994736723304304, 0.0]
  - [0.1587727774818955, 0.0]
  - [0.009550775414746035, 0.0]
  - [9.462725080912774e-08, 0.0]
  arclength: 8.499852866235505
  newton_iterations: 2
- parameter: 12.122679045799195
  frequency_hz: 12.1226790458
  initial_state: [0.1829090415206119, -1.1157484530833035, 85.9934966106898, -37.1477074296557]
  metrics:
    stroke_amplitude_deg: 70.8731334164707
    mean_lift_N: 0.04945621752850541
    mean_lift_gf: 5.043130684638017
    mean_drag_N: 0.029088745051672638
    lift_to_drag: 1.7001839522692512
    lift_coefficient: 1.2710802967568389
    aero_power_W: 0.2142188462227467
    damping_power_W: 0.003060952610638024
    input_power_W: 0.2172846906301082
    rotation_amplitude_deg: 69.22160811643104
    alpha_midstroke_deg: 24.63284016252257
    flip_phase_deg: -22.464432510470854
    flip_duration: 0.14575000000000002
    floquet_multipliers:
    - [0.2078904438905147, 0.0]
    - [0.15107357417813738, 0.0]
    - [0.00024928677286208535, 0.0]
    - [4.358604594367298e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.2513305973283032e-05}
  stable: true
  collocation_multipliers:
  - [0.2078904438905147, 0.0]
  - [0.15107357417813738, 0.0]
  - [0.00024928677286208535, 0.0]
  - [4.358604594367298e-06, 0.0]
  arclength: 8.507767980235636
  newton_iterations: 2
- parameter: 12.134426992540513
  frequency_hz: 12.1344269925
  initial_state: [0.17869318958501174, -1.1135354014087127, 85.98378652416359, -34.364143884057754]
  metrics:
    stroke_amplitude_deg: 70.82055137216861
    mean_lift_N: 0.049478943355913185
    mean_lift_gf: 5.045448074104121
    mean_drag_N: 0.029107895125607904
    lift_to_drag: 1.6998461462912062
    lift_coefficient: 1.2710886310753904
    aero_power_W: 0.21443571042832424
    damping_power_W: 0.003064937109903047
    input_power_W: 0.21750566233736504
    rotation_amplitude_deg: 69.22665506866736
    alpha_midstroke_deg: 24.620599640098842
    flip_phase_deg: -22.4791329804761
    flip_duration: 0.146
    floquet_multipliers:
    - [0.20076842757519664, 0.0]
    - [0.14301963850052507, 0.0]
    - [0.004804852773778656, 0.0]
    - [1.7618455101170602e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.3055947527366273e-05}
  stable: true
  collocation_multipliers:
  - [0.20076842757519664, 0.0]
  - [0.14301963850052507, 0.0]
  - [0.004804852773778656, 0.0]
  - [1.7618455101170602e-07, 0.0]
  arclength: 8.520432162635846
  newton_iterations: 2
- parameter: 12.153255929518311
  frequency_hz: 12.1532559295
  initial_state: [0.1719714449487573, -1.11045499975126, 85.97127483859174, -29.903215316408147]
  metrics:
    stroke_amplitude_deg: 70.73499595590233
    mean_lift_N: 0.04951886155945761
    mean_lift_gf: 5.0495185980388415
    mean_drag_N: 0.029142655784706248
    lift_to_drag: 1.6991883624225002
    lift_coefficient: 1.2712450345048762
    aero_power_W: 0.2147697586626897
    damping_power_W: 0.003070702906629911
    input_power_W: 0.2178456836415947
    rotation_amplitude_deg: 69.22998071280612
    alpha_midstroke_deg: 24.665979054092123
    flip_phase_deg: -22.48828543386313
    flip_duration: 0.14650000000000002
    floquet_multipliers:
    - [0.19789088798411875, 0.0]
    - [0.1368488417817367, 0.0]
    - [0.023113013491134638, 0.0]
    - [4.4902286449788483e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.397142870947512e-05}
  stable: true
  collocation_multipliers:
  - [0.19789088798411875, 0.0]
  - [0.1368488417817367, 0.0]
  - [0.023113013491134638, 0.0]
  - [4.4902286449788483e-08, 0.0]
  arclength: 8.54069485447618
  newton_iterations: 2
- parameter: 12.183348152456036
  frequency_hz: 12.1833481525
  initial_state: [0.16134324439493727, -1.1064782756647398, 85.94934806166066, -22.61031961895416]
  metrics:
    stroke_amplitude_deg: 70.59143495197902
    mean_lift_N: 0.049584309321770256
    mean_lift_gf: 5.056192412472175
    mean_drag_N: 0.029205576752206183
    lift_to_drag: 1.6977685372374873
    lift_coefficient: 1.2718020169583955
    aero_power_W: 0.2152598541522017
    damping_power_W: 0.0030784686587564756
    input_power_W: 0.21834052090263537
    rotation_amplitude_deg: 69.23370980516164
    alpha_midstroke_deg: 24.65223242749243
    flip_phase_deg: -22.478595989722784
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [0.19571994611814666, 0.0]
    - [0.13249756895838502, 0.0]
    - [0.05091289668666234, 0.0]
    - [2.2329231386946215e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0067264052071856e-05}
  stable: true
  collocation_multipliers:
  - [0.19571994611814666, 0.0]
  - [0.13249756895838502, 0.0]
  - [0.05091289668666234, 0.0]
  - [2.2329231386946215e-08, 0.0]
  arclength: 8.573115161420718
  newton_iterations: 5
- parameter: 12.222370350677943
  frequency_hz: 12.2223703507
  initial_state: [0.14758934886634215, -1.1031068031953468, 85.92027243407396, -12.626363382060468]
  metrics:
    stroke_amplitude_deg: 70.40505959016969
    mean_lift_N: 0.04966671390773111
    mean_lift_gf: 5.064595341704976
    mean_drag_N: 0.029284398084058635
    lift_to_drag: 1.6960127971613617
    lift_coefficient: 1.2725046522766152
    aero_power_W: 0.21585992669423054
    damping_power_W: 0.0030885404981029025
    input_power_W: 0.2189506894320181
    rotation_amplitude_deg: 69.23777247085206
    alpha_midstroke_deg: 24.643786374921422
    flip_phase_deg: -22.45866313564877
    flip_duration: 0.14875
    floquet_multipliers:
    - [0.1953861932200246, 0.0]
    - [0.12980670654983234, 0.0]
    - [0.06962543655757539, 0.0]
    - [1.5706046809124405e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0149498457448887e-05}
  stable: true
  collocation_multipliers:
  - [0.1953861932200246, 0.0]
  - [0.12980670654983234, 0.0]
  - [0.06962543655757539, 0.0]
  - [1.5706046809124405e-08, 0.0]
  arclength: 8.615261560448616
  newton_iterations: 2
- parameter: 12.284376593474652
  frequency_hz: 12.2843765935
  initial_state: [0.12594160443395422, -1.1018238917560608, 85.8598558873814, 4.528382854600502]
  metrics:
    stroke_amplitude_deg: 70.09861603884909
    mean_lift_N: 0.049784406773817735
    mean_lift_gf: 5.076596674075014
    mean_drag_N: 0.029406451526099085
    lift_to_drag: 1.6929756631680848
    lift_coefficient: 1.2737399678704
    aero_power_W: 0.21669982338571697
    damping_power_W: 0.003103589664055484
    input_power_W: 0.2198057119147758
    rotation_amplitude_deg: 69.24299908124027
    alpha_midstroke_deg: 24.651558990850727
    flip_phase_deg: -22.411207871613854
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.1976492002922445, 0.0]
    - [0.12748316784718552, 0.0]
    - [0.08249601538869872, 0.0]
    - [1.7810685619404554e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0458622677798392e-05}
  stable: true
  collocation_multipliers:
  - [0.1976492002922445, 0.0]
  - [0.12748316784718552, 0.0]
  - [0.08249601538869872, 0.0]
  - [1.7810685619404554e-08, 0.0]
  arclength: 8.682695798893253
  newton_iterations: 2
- parameter: 12.382256226767412
  frequency_hz: 12.3822562268
  initial_state: [0.09217302993988895, -1.1108482726693776, 85.71469344614506, 35.23474158238586]
  metrics:
    stroke_amplitude_deg: 69.58191146836576
    mean_lift_N: 0.04992649794588322
    mean_lift_gf: 5.091085941262635
    mean_drag_N: 0.029584850079428203
    lift_to_drag: 1.6875697464020465
    lift_coefficient: 1.276002107792301
    aero_power_W: 0.2177196463018321
    damping_power_W: 0.003125543071233983
    input_power_W: 0.2208421242012753
    rotation_amplitude_deg: 69.24725872470776
    alpha_midstroke_deg: 24.683304874287337
    flip_phase_deg: -22.30657572866998
    flip_duration: 0.15425
    floquet_multipliers:
    - [0.20094980786578648, 0.0]
    - [0.12482277485105776, 0.0]
    - [0.0835533000349709, 0.0]
    - [2.0298112645916174e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.387947069369009e-05}
  stable: true
  collocation_multipliers:
  - [0.20094980786578648, 0.0]
  - [0.12482277485105776, 0.0]
  - [0.0835533000349709, 0.0]
  - [2.0298112645916174e-08, 0.0]
  arclength: 8.790590580404672
  newton_iterations: 5
- parameter: 12.445293296127408
  frequency_hz: 12.4452932961
  initial_state: [0.07072005894760569, -1.1246277827352642, 85.60575004202279, 57.2710387688215]
  metrics:
    stroke_amplitude_deg: 69.23868119823264
    mean_lift_N: 0.04998939906569303
    mean_lift_gf: 5.097500070431088
    mean_drag_N: 0.029685361487697775
    lift_to_drag: 1.6839747458157
    lift_coefficient: 1.277269791228327
    aero_power_W: 0.21820992520815394
    damping_power_W: 0.003139755045412188
    input_power_W: 0.22134873540398242
    rotation_amplitude_deg: 69.24968100064324
    alpha_midstroke_deg: 24.63919682697304
    flip_phase_deg: -22.242264595469667
    flip_duration: 0.15625000000000003
    floquet_multipliers:
    - [0.20046234677797867, 0.0]
    - [0.12248290000792819, 0.0]
    - [0.06919130131100029, 0.0]
    - [-8.789816273942362e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.2686016795145165e-06}
  stable: true
  collocation_multipliers:
  - [0.20046234677797867, 0.0]
  - [0.12248290000792819, 0.0]
  - [0.06919130131100029, 0.0]
  - [-8.789816273942362e-09, 0.0]
  arclength: 8.860722188387093
  newton_iterations: 6
- parameter: 12.502976203668878
  frequency_hz: 12.5029762037
  initial_state: [0.05129419887573344, -1.1427515962389243, 85.61889826248557, 72.40571580010864]
  metrics:
    stroke_amplitude_deg: 68.91296846432913
    mean_lift_N: 0.050026000985154265
    mean_lift_gf: 5.101232427501161
    mean_drag_N: 0.029766625213444246
    lift_to_drag: 1.6806070767659536
    lift_coefficient: 1.2784378900469537
    aero_power_W: 0.21853067229756087
    damping_power_W: 0.00315259781330791
    input_power_W: 0.22168248121557527
    rotation_amplitude_deg: 69.25024960097366
    alpha_midstroke_deg: 24.66749476913048
    flip_phase_deg: -22.179653745326398
    flip_duration: 0.15825000000000003
    floquet_multipliers:
    - [0.2053466499357992, 0.0]
    - [0.12190631154713513, 0.0]
    - [0.08472139846463451, 0.0]
    - [2.6745078530458672e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.558672246862738e-06}
  stable: true
  collocation_multipliers:
  - [0.2053466499357992, 0.0]
  - [0.12190631154713513, 0.0]
  - [0.08472139846463451, 0.0]
  - [2.6745078530458672e-08, 0.0]
  arclength: 8.930853796369515
  newton_iterations: 7
- parameter: 12.5305781170364
  frequency_hz: 12.530578117
  initial_state: [0.04199750933052889, -1.151574048708896, 85.96185933925095, 60.80137217908341]
  metrics:
    stroke_amplitude_deg: 68.75741241834913
    mean_lift_N: 0.05003448439354077
    mean_lift_gf: 5.102097494408464
    mean_drag_N: 0.029798565507442983
    lift_to_drag: 1.6790903703415967
    lift_coefficient: 1.2787944263251727
    aero_power_W: 0.21865371954420906
    damping_power_W: 0.0031594162126204676
    input_power_W: 0.22181659813637253
    rotation_amplitude_deg: 69.25375958563502
    alpha_midstroke_deg: 24.642861705424252
    flip_phase_deg: -22.161321976866255
    flip_duration: 0.159
    floquet_multipliers:
    - [0.21106646348868566, 0.0]
    - [0.12041948197329533, 0.0]
    - [0.018152843853741028, 0.0]
    - [1.3281736195314442e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5609199546323888e-05}
  stable: true
  collocation_multipliers:
  - [0.21106646348868566, 0.0]
  - [0.12041948197329533, 0.0]
  - [0.018152843853741028, 0.0]
  - [1.3281736195314442e-07, 0.0]
  arclength: 8.972932761158969
  newton_iterations: 3
- parameter: 12.566456615094602
  frequency_hz: 12.5664566151
  initial_state: [0.029876402459337214, -1.159210229829231, 86.70122963467358, 24.966311886812818]
  metrics:
    stroke_amplitude_deg: 68.54500908191457
    mean_lift_N: 0.05003772272521424
    mean_lift_gf: 5.102427712339509
    mean_drag_N: 0.02984083856814083
    lift_to_drag: 1.6768202612991026
    lift_coefficient: 1.279477810151446
    aero_power_W: 0.21875103569921647
    damping_power_W: 0.0031675881322682526
    input_power_W: 0.2219207552379333
    rotation_amplitude_deg: 69.25387594799466
    alpha_midstroke_deg: 24.6834763945382
    flip_phase_deg: -22.12361508572777
    flip_duration: 0.16
    floquet_multipliers:
    - [0.21402547986273326, 0.0]
    - [0.11868699693642121, 0.0]
    - [-0.005325502298919263, 0.0]
    - [-4.6861035558298136e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.604358304831058e-06}
  stable: true
  collocation_multipliers:
  - [0.21402547986273326, 0.0]
  - [0.11868699693642121, 0.0]
  - [-0.005325502298919263, 0.0]
  - [-4.6861035558298136e-07, 0.0]
  arclength: 9.027635415385259
  newton_iterations: 4
- parameter: 12.615889350334353
  frequency_hz: 12.6158893503
  initial_state: [0.013016672085139677, -1.1573759613096133, 87.81772988356681, -39.91653918442037]
  metrics:
    stroke_amplitude_deg: 68.25231442973455
    mean_lift_N: 0.05002631845033269
    mean_lift_gf: 5.101264799940111
    mean_drag_N: 0.02988654037427683
    lift_to_drag: 1.6738745208993826
    lift_coefficient: 1.2800902986715301
    aero_power_W: 0.21882830542354084
    damping_power_W: 0.0031799756615127897
    input_power_W: 0.22201412005741614
    rotation_amplitude_deg: 69.25621033919657
    alpha_midstroke_deg: 24.686722628639554
    flip_phase_deg: -22.090736199542082
    flip_duration: 0.16100000000000003
    floquet_multipliers:
    - [0.21388761747590748, 0.0]
    - [0.1194565349609847, 0.0]
    - [0.06194846119411527, 0.0]
    - [4.046027732336357e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6300004526716152e-05}
  stable: true
  collocation_multipliers:
  - [0.21388761747590748, 0.0]
  - [0.1194565349609847, 0.0]
  - [0.06194846119411527, 0.0]
  - [4.046027732336357e-08, 0.0]
  arclength: 9.098748865879434
  newton_iterations: 5
- parameter: 12.646535382460451
  frequency_hz: 12.6465353825
  initial_state: [0.002491734449029259, -1.148820607803462, 88.28325246025005, -71.42563013825317]
  metrics:
    stroke_amplitude_deg: 68.0588142789431
    mean_lift_N: 0.0500084762196499
    mean_lift_gf: 5.099445398749817
    mean_drag_N: 0.02991502131602895
    lift_to_drag: 1.6716844588325448
    lift_coefficient: 1.2806908562931545
    aero_power_W: 0.2188066850939688
    damping_power_W: 0.003187288890088232
    input_power_W: 0.22199203164079082
    rotation_amplitude_deg: 69.25519039545549
    alpha_midstroke_deg: 24.709226100206486
    flip_phase_deg: -22.056928771889265
    flip_duration: 0.16175
    floquet_multipliers:
    - [0.2215084236538633, 0.0]
    - [0.11744316704488135, 0.0]
    - [0.0525228337825497, 0.0]
    - [3.2987293659905674e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.749608046135849e-06}
  stable: true
  collocation_multipliers:
  - [0.2215084236538633, 0.0]
  - [0.11744316704488135, 0.0]
  - [0.0525228337825497, 0.0]
  - [3.2987293659905674e-08, 0.0]
  arclength: 9.144972608700648
  newton_iterations: 4
- parameter: 12.692659080710868
  frequency_hz: 12.6926590807
  initial_state: [-0.013403050755690751, -1.1304210279834646, 88.24645689723614, -81.41028934369676]
  metrics:
    stroke_amplitude_deg: 67.77816594565056
    mean_lift_N: 0.04996526864981993
    mean_lift_gf: 5.095039452801918
    mean_drag_N: 0.029937014134191038
    lift_to_drag: 1.669013096157597
    lift_coefficient: 1.2808431261491784
    aero_power_W: 0.21875930180302586
    damping_power_W: 0.0032007407850031962
    input_power_W: 0.22196085889690803
    rotation_amplitude_deg: 69.25526855652177
    alpha_midstroke_deg: 24.675383627114055
    flip_phase_deg: -22.05292991438859
    flip_duration: 0.161875
    floquet_multipliers:
    - [0.2248500690147356, 0.0]
    - [0.11231602921452288, 0.0]
    - [0.012161574233564785, 0.0]
    - [1.5848377037163096e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.677715445120427e-06}
  stable: true
  collocation_multipliers:
  - [0.2248500690147356, 0.0]
  - [0.11231602921452288, 0.0]
  - [0.012161574233564785, 0.0]
  - [1.5848377037163096e-07, 0.0]
  arclength: 9.205063474368227
  newton_iterations: 8
- parameter: 12.72093955379328
  frequency_hz: 12.7209395538
  initial_state: [-0.02311780629803586, -1.1190997735872956, 88.00436315659704, -76.43172698459578]
  metrics:
    stroke_amplitude_deg: 67.60016448443584
    mean_lift_N: 0.04992638753175544
    mean_lift_gf: 5.0910746821550115
    mean_drag_N: 0.029945121912030886
    lift_to_drag: 1.667262790862
    lift_coefficient: 1.2808811407264158
    aero_power_W: 0.21868506626580111
    damping_power_W: 0.003209754554028465
    input_power_W: 0.22189165640503244
    rotation_amplitude_deg: 69.25717389830393
    alpha_midstroke_deg: 24.70003281801831
    flip_phase_deg: -22.05569312312242
    flip_duration: 0.16175
    floquet_multipliers:
    - [0.2288196656881672, 0.0]
    - [0.10830149272498334, 0.0]
    - [0.0019150698092155651, 0.0]
    - [1.4296390848693677e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.426108060304328e-05}
  stable: true
  collocation_multipliers:
  - [0.2288196656881672, 0.0]
  - [0.10830149272498334, 0.0]
  - [0.0019150698092155651, 0.0]
  - [1.4296390848693677e-06, 0.0]
  arclength: 9.241117993768775
  newton_iterations: 3
- parameter: 12.759863894189193
  frequency_hz: 12.7598638942
  initial_state: [-0.036479881566623545, -1.1043263737546911, 87.65261043129337, -68.57761527741947]
  metrics:
    stroke_amplitude_deg: 67.35654731729142
    mean_lift_N: 0.04985455606291871
    mean_lift_gf: 5.083749910817528
    mean_drag_N: 0.0299415183986022
    lift_to_drag: 1.6650643898288786
    lift_coefficient: 1.2804590862316025
    aero_power_W: 0.21855023493412082
    damping_power_W: 0.0032241838457222425
    input_power_W: 0.2217709109627726
    rotation_amplitude_deg: 69.2625387403159
    alpha_midstroke_deg: 24.741461606083003
    flip_phase_deg: -22.092520956090706
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [0.24160909022254215, 0.0]
    - [0.10301455883700261, 0.0]
    - [-1.3836300100264403e-05, 8.918692204737665e-06]
    - [-1.3836300100264403e-05, -8.918692204737665e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.5817300182575745e-05}
  stable: true
  collocation_multipliers:
  - [0.24160909022254215, 0.0]
  - [0.10301455883700261, 0.0]
  - [-1.3836300100264403e-05, 8.918692204737665e-06]
  - [-1.3836300100264403e-05, -8.918692204737665e-06]
  arclength: 9.287988868989487
  newton_iterations: 8
- parameter: 12.784105112645749
  frequency_hz: 12.7841051126
  initial_state: [-0.04481173665698571, -1.095577858801255, 87.421205064859, -62.976578395696016]
  metrics:
    stroke_amplitude_deg: 67.2055472101384
    mean_lift_N: 0.0497953963325216
    mean_lift_gf: 5.077717297193394
    mean_drag_N: 0.02992655383556441
    lift_to_drag: 1.6639201628804068
    lift_coefficient: 1.2798257847092727
    aero_power_W: 0.21844921635364734
    damping_power_W: 0.0032349444769868983
    input_power_W: 0.2216808743798611
    rotation_amplitude_deg: 69.26722737006311
    alpha_midstroke_deg: 24.727339837720155
    flip_phase_deg: -22.14327942545762
    flip_duration: 0.16100000000000003
    floquet_multipliers:
    - [0.26096009943886944, 0.0]
    - [0.09707802030912834, 0.0]
    - [0.005091537192809412, 0.0]
    - [5.389915772381081e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.4825143496660399e-05}
  stable: true
  collocation_multipliers:
  - [0.26096009943886944, 0.0]
  - [0.09707802030912834, 0.0]
  - [0.005091537192809412, 0.0]
  - [5.389915772381081e-07, 0.0]
  arclength: 9.316111394121913
  newton_iterations: 3
- parameter: 12.814555434624893
  frequency_hz: 12.8145554346
  initial_state: [-0.05538446278260807, -1.0849370253409032, 87.10686054930036, -54.79239355809967]
  metrics:
    stroke_amplitude_deg: 67.01753949327295
    mean_lift_N: 0.0496936493168776
    mean_lift_gf: 5.067341989045963
    mean_drag_N: 0.029883979876864544
    lift_to_drag: 1.6628859181955622
    lift_coefficient: 1.2782900718452652
    aero_power_W: 0.21830775887020776
    damping_power_W: 0.003252148425901454
    input_power_W: 0.22155697125012191
    rotation_amplitude_deg: 69.27544660989386
    alpha_midstroke_deg: 24.75703349546327
    flip_phase_deg: -22.264942166208307
    flip_duration: 0.15975
    floquet_multipliers:
    - [0.2992635563520575, 0.0]
    - [0.06085166674369796, 0.011864792292220157]
    - [0.06085166674369796, -0.011864792292220157]
    - [5.650267801607097e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.3251878154547178e-05}
  stable: true
  collocation_multipliers:
  - [0.2992635563520575, 0.0]
  - [0.06085166674369796, 0.011864792292220157]
  - [0.06085166674369796, -0.011864792292220157]
  - [5.650267801607097e-08, 0.0]
  arclength: 9.352670676794068
  newton_iterations: 2
- parameter: 12.836673634039474
  frequency_hz: 12.836673634
  initial_state: [-0.06323248003758052, -1.0772623808948614, 86.85257983568194, -47.48366949789205]
  metrics:
    stroke_amplitude_deg: 66.88719685104289
    mean_lift_N: 0.04958388119818263
    mean_lift_gf: 5.056148756015829
    mean_drag_N: 0.029820494840238552
    lift_to_drag: 1.662745084004313
    lift_coefficient: 1.2760335668783143
    aero_power_W: 0.21821414515967877
    damping_power_W: 0.003269837091584938
    input_power_W: 0.22148382660587623
    rotation_amplitude_deg: 69.28545376573736
    alpha_midstroke_deg: 24.73883583586566
    flip_phase_deg: -22.442489714827424
    flip_duration: 0.158
    floquet_multipliers:
    - [0.3992779281103924, 0.0]
    - [0.08765028755730275, 0.05355936344914]
    - [0.08765028755730275, -0.05355936344914]
    - [1.3942355718106652e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.027392918870385e-07}
  stable: true
  collocation_multipliers:
  - [0.3992779281103924, 0.0]
  - [0.08765028755730275, 0.05355936344914]
  - [0.08765028755730275, -0.05355936344914]
  - [1.3942355718106652e-08, 0.0]
  arclength: 9.381918102931792
  newton_iterations: 6
- parameter: 12.845272641498557
  frequency_hz: 12.8452726415
  initial_state: [-0.0666081767274984, -1.0734385501404333, 86.7156018820467, -43.20568714227274]
  metrics:
    stroke_amplitude_deg: 66.84129949954175
    mean_lift_N: 0.04949704398116387
    mean_lift_gf: 5.047293824207438
    mean_drag_N: 0.029754291799341998
    lift_to_drag: 1.6635262003533378
    lift_coefficient: 1.273841553504419
    aero_power_W: 0.2181971306429045
    damping_power_W: 0.003283308199670158
    input_power_W: 0.221480390429906
    rotation_amplitude_deg: 69.29467024904399
    alpha_midstroke_deg: 24.770625401232383
    flip_phase_deg: -22.620266288240032
    flip_duration: 0.1565
    floquet_multipliers:
    - [0.6386933024921695, 0.0]
    - [0.11357751786022632, 0.05548834062847207]
    - [0.11357751786022632, -0.05548834062847207]
    - [7.4299423856572995e-09, 0.0]
    stable: true
    periodicity_residual: 0.001109150607631969
  verification: {status: verified, energy_balance_error: -2.185867045009003e-07}
  stable: true
  collocation_multipliers:
  - [0.6431411350428268, 0.0]
  - [0.11056786850940512, 0.05380615556509403]
  - [0.11056786850940512, -0.05380615556509403]
  - [1.9453487548619172e-08, 0.0]
  arclength: 9.396541816000653
  newton_iterations: 4
- parameter: 12.84732783870805
  frequency_hz: 12.8473278387
  initial_state: [-0.06781228837759416, -1.0712333902924396, 86.63728233108651, -40.4721976508538]
  metrics:
    stroke_amplitude_deg: 66.83765300287274
    mean_lift_N: 0.049421048593442374
    mean_lift_gf: 5.039544451310323
    mean_drag_N: 0.029686038661882956
    lift_to_drag: 1.6647909529572662
    lift_coefficient: 1.271617602930149
    aero_power_W: 0.21822682074991154
    damping_power_W: 0.0032947623320734756
    input_power_W: 0.22152160705595683
    rotation_amplitude_deg: 69.3060711026873
    alpha_midstroke_deg: 24.7431958318926
    flip_phase_deg: -22.803260789649435
    flip_duration: 0.155
    floquet_multipliers:
    - [1.0835714535759142, 0.0]
    - [0.12805002098598156, 0.046542873660746255]
    - [0.12805002098598156, -0.046542873660746255]
    - [3.8819474767314675e-09, 0.0]
    stable: false
    periodicity_residual: 0.0020596135236350915
  verification: {status: verified, energy_balance_error: 1.0822407862246137e-07}
  stable: false
  collocation_multipliers:
  - [1.0188828592816974, 0.0]
  - [0.12755102357502807, 0.047608835182275]
  - [0.12755102357502807, -0.047608835182275]
  - [1.7669323628627978e-09, 0.0]
  arclength: 9.406047229495414
  newton_iterations: 3
- parameter: 12.8423220043667
  frequency_hz: 12.8423220044
  initial_state: [-0.0669378197991627, -1.0695456279024937, 86.58865322318468, -38.22911338542044]
  metrics:
    stroke_amplitude_deg: 66.88647890124788
    mean_lift_N: 0.049315095969799085
    mean_lift_gf: 5.028740290496661
    mean_drag_N: 0.029575574455164517
    lift_to_drag: 1.667426478716718
    lift_coefficient: 1.2680275095312303
    aero_power_W: 0.21834240633840787
    damping_power_W: 0.003310074186512626
    input_power_W: 0.22165257278861233
    rotation_amplitude_deg: 69.32306766128679
    alpha_midstroke_deg: 24.7575388989928
    flip_phase_deg: -23.102146693850496
    flip_duration: 0.153
    floquet_multipliers:
    - [2.2279565791070137, 0.0]
    - [0.1386044153591196, 0.02982210684279178]
    - [0.1386044153591196, -0.02982210684279178]
    - [3.320778003661754e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.1625364719827377e-07}
  stable: false
  collocation_multipliers:
  - [2.2279565791070137, 0.0]
  - [0.1386044153591196, 0.02982210684279178]
  - [0.1386044153591196, -0.02982210684279178]
  - [3.320778003661754e-10, 0.0]
  arclength: 9.418404267038602
  newton_iterations: 3
- parameter: 12.830751779257522
  frequency_hz: 12.8307517793
  initial_state: [-0.0638342674511855, -1.0691093243924057, 86.59322867094484, -37.65414446079937]
  metrics:
    stroke_amplitude_deg: 66.97520039912473
    mean_lift_N: 0.04921716318224769
    mean_lift_gf: 5.018753925371834
    mean_drag_N: 0.0294611875973074
    lift_to_drag: 1.6705763479387328
    lift_coefficient: 1.2644361359997902
    aero_power_W: 0.2184982662963629
    damping_power_W: 0.0033227921342064166
    input_power_W: 0.2218211818196209
    rotation_amplitude_deg: 69.33895609994234
    alpha_midstroke_deg: 24.713394010953145
    flip_phase_deg: -23.409422964192835
    flip_duration: 0.151125
    floquet_multipliers:
    - [3.4949277155431204, 0.0]
    - [0.15818571347118865, 0.0]
    - [0.12647388251748012, 0.0]
    - [1.1586610487921536e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.562545946845858e-07}
  stable: false
  collocation_multipliers:
  - [3.4949277155431204, 0.0]
  - [0.15818571347118865, 0.0]
  - [0.12647388251748012, 0.0]
  - [1.1586610487921536e-10, 0.0]
  arclength: 9.434468415844746
  newton_iterations: 5
- parameter: 12.823234193521136
  frequency_hz: 12.8232341935
  initial_state: [-0.06172350101702184, -1.0687793749534482, 86.5867025406783, -37.207591222678126]
  metrics:
    stroke_amplitude_deg: 67.02650547142396
    mean_lift_N: 0.04914714033815379
    mean_lift_gf: 5.011613582431695
    mean_drag_N: 0.02938314920080306
    lift_to_drag: 1.672630118789669
    lift_coefficient: 1.262183567214229
    aero_power_W: 0.21857639846923285
    damping_power_W: 0.0033301867410287997
    input_power_W: 0.2219067307387994
    rotation_amplitude_deg: 69.34927763405653
    alpha_midstroke_deg: 24.751759474458552
    flip_phase_deg: -23.615361007077787
    flip_duration: 0.150375
    floquet_multipliers:
    - [1.1412116391339326, 0.0]
    - [0.18505921037826956, 0.0]
    - [0.0867566019514847, 0.0]
    - [4.553170523551398e-09, 0.0]
    stable: false
    periodicity_residual: 0.00337340002917628
  verification: {status: verified, energy_balance_error: 6.558094802745435e-07}
  stable: false
  collocation_multipliers:
  - [1.50528616518152, 0.0]
  - [0.1813688119294207, 0.0]
  - [0.0949178137225801, 0.0]
  - [1.7914226426114946e-09, 0.0]
  arclength: 9.44491011256874
  newton_iterations: 4
- parameter: 12.822989548750689
  frequency_hz: 12.8229895488
  initial_state: [-0.06167804185522086, -1.0684398105825932, 86.5701468832334, -36.71442545497876]
  metrics:
    stroke_amplitude_deg: 67.02625276684908
    mean_lift_N: 0.049126966206384584
    mean_lift_gf: 5.009556393506915
    mean_drag_N: 0.02936500046627606
    lift_to_drag: 1.6729768576984683
    lift_coefficient: 1.2617231166265783
    aero_power_W: 0.21857530486366586
    damping_power_W: 0.003331880323310868
    input_power_W: 0.22190734433411324
    rotation_amplitude_deg: 69.35093403221562
    alpha_midstroke_deg: 24.795577615344726
    flip_phase_deg: -23.662725810116516
    flip_duration: 0.15000000000000002
    floquet_multipliers:
    - [0.6271713273470183, 0.0]
    - [0.19590811549998616, 0.0]
    - [0.06568788728517022, 0.0]
    - [1.039110245605442e-08, 0.0]
    stable: true
    periodicity_residual: 0.0015583170476144988
  verification: {status: verified, energy_balance_error: 7.171783205016567e-07}
  stable: true
  collocation_multipliers:
  - [0.803013381804549, 0.0]
  - [0.19163369506077169, 0.0]
  - [0.07566614928094717, 0.0]
  - [3.3116934763760563e-09, 0.0]
  arclength: 9.44660688828639
  newton_iterations: 3
- parameter: 12.824361815117912
  frequency_hz: 12.8243618151
  initial_state: [-0.06211414809691683, -1.067900303711746, 86.54150141605132, -35.90842917850126]
  metrics:
    stroke_amplitude_deg: 67.01366340155245
    mean_lift_N: 0.04910700955142766
    mean_lift_gf: 5.007521381045277
    mean_drag_N: 0.029350570440463603
    lift_to_drag: 1.673119425431242
    lift_coefficient: 1.2614144872972648
    aero_power_W: 0.21855543867201718
    damping_power_W: 0.003333290195315393
    input_power_W: 0.22188890791371801
    rotation_amplitude_deg: 69.35334839136807
    alpha_midstroke_deg: 24.774876811971097
    flip_phase_deg: -23.700017560150428
    flip_duration: 0.15025
    floquet_multipliers:
    - [0.3829636194315298, 0.0]
    - [0.21261810421812122, 0.0]
    - [0.044072567412651725, 0.0]
    - [1.5113189728752428e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.069190439587287e-07}
  stable: true
  collocation_multipliers:
  - [0.3829636194315298, 0.0]
  - [0.21261810421812122, 0.0]
  - [0.044072567412651725, 0.0]
  - [1.5113189728752428e-08, 0.0]
  arclength: 9.448812696719333
  newton_iterations: 2
- parameter: 12.827166989753922
  frequency_hz: 12.8271669898
  initial_state: [-0.06297707460115733, -1.0672332790525993, 86.504096517054, -34.87728438095641]
  metrics:
    stroke_amplitude_deg: 66.99039948935852
    mean_lift_N: 0.04908935518712419
    mean_lift_gf: 5.00572113689427
    mean_drag_N: 0.02934128302672702
    lift_to_drag: 1.6730473286532366
    lift_coefficient: 1.2612851022591827
    aero_power_W: 0.218519271286178
    damping_power_W: 0.0033342963432412363
    input_power_W: 0.22185377073716303
    rotation_amplitude_deg: 69.3539797675609
    alpha_midstroke_deg: 24.77388295986843
    flip_phase_deg: -23.723458322490774
    flip_duration: 0.15025
    floquet_multipliers:
    - [0.22237653948323333, 0.055402632682595994]
    - [0.22237653948323333, -0.055402632682595994]
    - [0.012746688247214973, 0.0]
    - [9.64708041251118e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.155027796315513e-07}
  stable: true
  collocation_multipliers:
  - [0.22237653948323333, 0.055402632682595994]
  - [0.22237653948323333, -0.055402632682595994]
  - [0.012746688247214973, 0.0]
  - [9.64708041251118e-08, 0.0]
  arclength: 9.452341990212043
  newton_iterations: 3
- parameter: 12.831023044673882
  frequency_hz: 12.8310230447
  initial_state: [-0.06415308678508709, -1.0664879141134889, 86.46032709631717, -33.677785912069815]
  metrics:
    stroke_amplitude_deg: 66.95932422615775
    mean_lift_N: 0.04907341745549165
    mean_lift_gf: 5.004095940559891
    mean_drag_N: 0.029335804437064943
    lift_to_drag: 1.6728164915596726
    lift_coefficient: 1.2612877576922168
    aero_power_W: 0.2184709622263881
    damping_power_W: 0.003335012204654926
    input_power_W: 0.22180620472491794
    rotation_amplitude_deg: 69.35398331528064
    alpha_midstroke_deg: 24.787214014882757
    flip_phase_deg: -23.73656636277985
    flip_duration: 0.1505
    floquet_multipliers:
    - [0.19581000879764218, 0.06016831524863414]
    - [0.19581000879764218, -0.06016831524863414]
    - [7.273396854101753e-05, 0.0]
    - [2.4766716623265774e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0382661531236285e-06}
  stable: true
  collocation_multipliers:
  - [0.19581000879764218, 0.06016831524863414]
  - [0.19581000879764218, -0.06016831524863414]
  - [7.273396854101753e-05, 0.0]
  - [2.4766716623265774e-05, 0.0]
  arclength: 9.456930071752566
  newton_iterations: 2
- parameter: 12.837333059462754
  frequency_hz: 12.8373330595
  initial_state: [-0.0660672082104245, -1.0654288863949308, 86.39468114093468, -31.878033185013017]
  metrics:
    stroke_amplitude_deg: 66.90924636601157
    mean_lift_N: 0.04905381846271758
    mean_lift_gf: 5.002097399490915
    mean_drag_N: 0.029332537605444978
    lift_to_drag: 1.6723346313416727
    lift_coefficient: 1.261430990278298
    aero_power_W: 0.2183925279761783
    damping_power_W: 0.0033356646575177125
    input_power_W: 0.22172846296552887
    rotation_amplitude_deg: 69.35370847036027
    alpha_midstroke_deg: 24.759906713944563
    flip_phase_deg: -23.742949065158363
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.18254442038615093, 0.05677527427532201]
    - [0.18254442038615093, -0.05677527427532201]
    - [0.007979824660261065, 0.0]
    - [2.9262952400694717e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2192022135114063e-06}
  stable: true
  collocation_multipliers:
  - [0.18254442038615093, 0.05677527427532201]
  - [0.18254442038615093, -0.05677527427532201]
  - [0.007979824660261065, 0.0]
  - [2.9262952400694717e-07, 0.0]
  arclength: 9.464271002217403
  newton_iterations: 2
- parameter: 12.84753902281865
  frequency_hz: 12.8475390228
  initial_state: [-0.06914947815917749, -1.0639349415410209, 86.29432196046046, -29.111416138539603]
  metrics:
    stroke_amplitude_deg: 66.82893172563007
    mean_lift_N: 0.04902831745037753
    mean_lift_gf: 4.9994970199178645
    mean_drag_N: 0.02933281850524738
    lift_to_drag: 1.6714492486157373
    lift_coefficient: 1.26180031604191
    aero_power_W: 0.21826493526880075
    damping_power_W: 0.003336211632913713
    input_power_W: 0.22160147793310989
    rotation_amplitude_deg: 69.35252528885465
    alpha_midstroke_deg: 24.722044198447396
    flip_phase_deg: -23.738166950978062
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [0.1758123003461426, 0.05285929440462603]
    - [0.1758123003461426, -0.05285929440462603]
    - [0.03335720665789932, 0.0]
    - [8.41761225321855e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4938140237501264e-06}
  stable: true
  collocation_multipliers:
  - [0.1758123003461426, 0.05285929440462603]
  - [0.1758123003461426, -0.05285929440462603]
  - [0.03335720665789932, 0.0]
  - [8.41761225321855e-08, 0.0]
  arclength: 9.476016490961142
  newton_iterations: 2
- parameter: 12.863955799261248
  frequency_hz: 12.8639557993
  initial_state: [-0.07407454498524864, -1.0619045639898756, 86.13909278589571, -24.769053523851685]
  metrics:
    stroke_amplitude_deg: 66.70083745801293
    mean_lift_N: 0.04899324364959365
    mean_lift_gf: 4.995920487586857
    mean_drag_N: 0.029338721086287115
    lift_to_drag: 1.6699174959092895
    lift_coefficient: 1.2625166455441732
    aero_power_W: 0.21805734234085553
    damping_power_W: 0.0033365929288541028
    input_power_W: 0.22139436038845028
    rotation_amplitude_deg: 69.34973192066185
    alpha_midstroke_deg: 24.720617332722252
    flip_phase_deg: -23.715336772160974
    flip_duration: 0.15200000000000002
    floquet_multipliers:
    - [0.16881032260902973, 0.052395168128436094]
    - [0.16881032260902973, -0.052395168128436094]
    - [0.06707623483682323, 0.0]
    - [1.5834128371915705e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9201877586671283e-06}
  stable: true
  collocation_multipliers:
  - [0.16881032260902973, 0.052395168128436094]
  - [0.16881032260902973, -0.052395168128436094]
  - [0.06707623483682323, 0.0]
  - [1.5834128371915705e-08, 0.0]
  arclength: 9.494809272951123
  newton_iterations: 2
- parameter: 12.890210724422499
  frequency_hz: 12.8902107244
  initial_state: [-0.08189562184862748, -1.059397004680069, 85.89333920013232, -17.798985425190395]
  metrics:
    stroke_amplitude_deg: 66.49511952934397
    mean_lift_N: 0.048940498808330186
    mean_lift_gf: 4.990542010608126
    mean_drag_N: 0.029352398932052187
    lift_to_drag: 1.667342383892453
    lift_coefficient: 1.263808832796451
    aero_power_W: 0.217706989412751
    damping_power_W: 0.003336686722884282
    input_power_W: 0.2210442507852747
    rotation_amplitude_deg: 69.34533830263152
    alpha_midstroke_deg: 24.741899725257003
    flip_phase_deg: -23.662672337443375
    flip_duration: 0.15350000000000003
    floquet_multipliers:
    - [0.17007138363908908, 0.048600915304008646]
    - [0.17007138363908908, -0.048600915304008646]
    - [0.0931575498201497, 0.0]
    - [3.947397446591567e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5997040745948285e-06}
  stable: true
  collocation_multipliers:
  - [0.17007138363908908, 0.048600915304008646]
  - [0.17007138363908908, -0.048600915304008646]
  - [0.0931575498201497, 0.0]
  - [3.947397446591567e-08, 0.0]
  arclength: 9.524877724135095
  newton_iterations: 2
- parameter: 12.932057704134955
  frequency_hz: 12.9320577041
  initial_state: [-0.0942258138264542, -1.0571227378576111, 85.50055531407124, -6.367248167578155]
  metrics:
    stroke_amplitude_deg: 66.1654426707653
    mean_lift_N: 0.048854937624921484
    mean_lift_gf: 4.981817198015784
    mean_drag_N: 0.029375931460960878
    lift_to_drag: 1.6630940771987848
    lift_coefficient: 1.2659697306507987
    aero_power_W: 0.21710659501613624
    damping_power_W: 0.0033364088756834436
    input_power_W: 0.22044382010879215
    rotation_amplitude_deg: 69.33661089621499
    alpha_midstroke_deg: 24.81607836981979
    flip_phase_deg: -23.563012934148947
    flip_duration: 0.156125
    floquet_multipliers:
    - [0.16897355563337596, 0.04768899291454477]
    - [0.16897355563337596, -0.04768899291454477]
    - [0.11086054680083447, 0.0]
    - [3.647518192973913e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.702607639731031e-06}
  stable: true
  collocation_multipliers:
  - [0.16897355563337596, 0.04768899291454477]
  - [0.16897355563337596, -0.04768899291454477]
  - [0.11086054680083447, 0.0]
  - [3.647518192973913e-08, 0.0]
  arclength: 9.57298724602945
  newton_iterations: 2
- parameter: 12.998448634278594
  frequency_hz: 12.9984486343
  initial_state: [-0.11342732155491622, -1.0579762730714468, 84.87610633850944, 12.792991750681844]
  metrics:
    stroke_amplitude_deg: 65.64059371995072
    mean_lift_N: 0.04870785297494346
    mean_lift_gf: 4.966818737789506
    mean_drag_N: 0.029408252066453193
    lift_to_drag: 1.6562648084244986
    lift_coefficient: 1.2693562092067314
    aero_power_W: 0.21606029616144282
    damping_power_W: 0.0033357818037802424
    input_power_W: 0.21939998136915487
    rotation_amplitude_deg: 69.3199278034816
    alpha_midstroke_deg: 24.75390378367818
    flip_phase_deg: -23.391511702767428
    flip_duration: 0.16
    floquet_multipliers:
    - [0.16802350021240947, 0.047484896056771315]
    - [0.16802350021240947, -0.047484896056771315]
    - [0.11504227272293037, 0.0]
    - [3.141871004074365e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7791268292046118e-05}
  stable: true
  collocation_multipliers:
  - [0.16802350021240947, 0.047484896056771315]
  - [0.16802350021240947, -0.047484896056771315]
  - [0.11504227272293037, 0.0]
  - [3.141871004074365e-08, 0.0]
  arclength: 9.649962481060419
  newton_iterations: 4
- parameter: 13.083940727887285
  frequency_hz: 13.0839407279
  initial_state: [-0.13755673918032765, -1.0671650544609805, 84.04277551946488, 39.67093470003075]
  metrics:
    stroke_amplitude_deg: 64.95325427048284
    mean_lift_N: 0.04847955401645634
    mean_lift_gf: 4.943538722851977
    mean_drag_N: 0.029431608870964843
    lift_to_drag: 1.6471934724670407
    lift_coefficient: 1.2734802712889648
    aero_power_W: 0.21451846042055192
    damping_power_W: 0.0033359901423842464
    input_power_W: 0.21785824390053773
    rotation_amplitude_deg: 69.30230495639047
    alpha_midstroke_deg: 24.77377661189388
    flip_phase_deg: -23.169253093373943
    flip_duration: 0.16525
    floquet_multipliers:
    - [0.16964375745790777, 0.044826995851185956]
    - [0.16964375745790777, -0.044826995851185956]
    - [0.09909314003681569, 0.0]
    - [5.853745134410163e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.741195345033348e-05}
  stable: true
  collocation_multipliers:
  - [0.16964375745790777, 0.044826995851185956]
  - [0.16964375745790777, -0.044826995851185956]
  - [0.09909314003681569, 0.0]
  - [5.853745134410163e-08, 0.0]
  arclength: 9.750030286600676
  newton_iterations: 2
- parameter: 13.216339254114615
  frequency_hz: 13.2163392541
  initial_state: [-0.1737657287581831, -1.1024883156736944, 82.70457729787226, 87.08430187470795]
  metrics:
    stroke_amplitude_deg: 63.865416388453625
    mean_lift_N: 0.04802262313827155
    mean_lift_gf: 4.896944740382449
    mean_drag_N: 0.02940431798613443
    lift_to_drag: 1.6331826897300104
    lift_coefficient: 1.2788058008487149
    aero_power_W: 0.21169662186118102
    damping_power_W: 0.003341844868254258
    input_power_W: 0.21503982918935874
    rotation_amplitude_deg: 69.27351984714446
    alpha_midstroke_deg: 24.833279161561055
    flip_phase_deg: -22.868920699237613
    flip_duration: 0.171
    floquet_multipliers:
    - [0.17300989565615932, 0.03389550105968531]
    - [0.17300989565615932, -0.03389550105968531]
    - [0.051504392173960765, 0.0]
    - [1.3910644961660212e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.3358491708255884e-06}
  stable: true
  collocation_multipliers:
  - [0.17300989565615932, 0.03389550105968531]
  - [0.17300989565615932, -0.03389550105968531]
  - [0.051504392173960765, 0.0]
  - [1.3910644961660212e-07, 0.0]
  arclength: 9.91013877546509
  newton_iterations: 4
- parameter: 13.257828096902877
  frequency_hz: 13.2578280969
  initial_state: [-0.1848519660425283, -1.1198447399295317, 82.28654038807547, 103.6428956888482]
  metrics:
    stroke_amplitude_deg: 63.525294062888555
    mean_lift_N: 0.047849234718742334
    mean_lift_gf: 4.879264042128794
    mean_drag_N: 0.029376678130806067
    lift_to_drag: 1.628817067255977
    lift_coefficient: 1.279821589321503
    aero_power_W: 0.21072560876723076
    damping_power_W: 0.0033463792053151425
    input_power_W: 0.21407609663326455
    rotation_amplitude_deg: 69.26493734211562
    alpha_midstroke_deg: 24.80710202230514
    flip_phase_deg: -22.808481372274947
    flip_duration: 0.17187500000000003
    floquet_multipliers:
    - [0.17362645479059372, 0.016721397765089463]
    - [0.17362645479059372, -0.016721397765089463]
    - [0.02225991850684598, 0.0]
    - [4.014527722846315e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.91925244492926e-05}
  stable: true
  collocation_multipliers:
  - [0.17362645479059372, 0.016721397765089463]
  - [0.17362645479059372, -0.016721397765089463]
  - [0.02225991850684598, 0.0]
  - [4.014527722846315e-07, 0.0]
  arclength: 9.962174034346024
  newton_iterations: 4
- parameter: 13.302408897839104
  frequency_hz: 13.3024088978
  initial_state: [-0.1966649993693874, -1.142573884941723, 81.91017531212295, 118.99166391959153]
  metrics:
    stroke_amplitude_deg: 63.15613487578158
    mean_lift_N: 0.04763968159584642
    mean_lift_gf: 4.857895570439081
    mean_drag_N: 0.029324163953186762
    lift_to_drag: 1.624587888401478
    lift_coefficient: 1.280529970871701
    aero_power_W: 0.20961720621076965
    damping_power_W: 0.0033536546062070223
    input_power_W: 0.2129787427532023
    rotation_amplitude_deg: 69.25907623181429
    alpha_midstroke_deg: 24.81021415840903
    flip_phase_deg: -22.77198552096616
    flip_duration: 0.17200000000000001
    floquet_multipliers:
    - [0.19314497469860373, 0.0]
    - [0.13240099188664778, 0.0]
    - [-0.012917821514771843, 0.0]
    - [-7.512209998122233e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.700808880613921e-05}
  stable: true
  collocation_multipliers:
  - [0.19314497469860373, 0.0]
  - [0.13240099188664778, 0.0]
  - [-0.012917821514771843, 0.0]
  - [-7.512209998122233e-07, 0.0]
  arclength: 10.029819870891238
  newton_iterations: 5
- parameter: 13.352705759758171
  frequency_hz: 13.3527057598
  initial_state: [-0.21012217577056516, -1.1674667986998384, 82.59032522758206, 71.96997301279153]
  metrics:
    stroke_amplitude_deg: 62.74852646627598
    mean_lift_N: 0.04736842573596821
    mean_lift_gf: 4.830235170620774
    mean_drag_N: 0.02923485984492483
    lift_to_drag: 1.6202720309668721
    lift_coefficient: 1.280135381815796
    aero_power_W: 0.20832830506159233
    damping_power_W: 0.003366632554346597
    input_power_W: 0.21171666121395402
    rotation_amplitude_deg: 69.2564724723267
    alpha_midstroke_deg: 24.824988781833415
    flip_phase_deg: -22.805509811190724
    flip_duration: 0.17075
    floquet_multipliers:
    - [0.2357201572125056, 0.0]
    - [0.12604446382035245, 0.0]
    - [-0.00016166765835839958, 0.0]
    - [-5.6935049818206075e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00010260693650906297}
  stable: true
  collocation_multipliers:
  - [0.2357201572125056, 0.0]
  - [0.12604446382035245, 0.0]
  - [-0.00016166765835839958, 0.0]
  - [-5.6935049818206075e-05, 0.0]
  arclength: 10.117759458400018
  newton_iterations: 4
- parameter: 13.39821892500032
  frequency_hz: 13.398218925
  initial_state: [-0.22291693092517237, -1.1722899781056317, 84.04685813158768, -38.90625201454058]
  metrics:
    stroke_amplitude_deg: 62.374597043323554
    mean_lift_N: 0.04703929132874973
    mean_lift_gf: 4.796672801491818
    mean_drag_N: 0.02908962580856961
    lift_to_drag: 1.617046971944626
    lift_coefficient: 1.2778023891027868
    aero_power_W: 0.2070808361213829
    damping_power_W: 0.003388920182239292
    input_power_W: 0.21048737929429337
    rotation_amplitude_deg: 69.26121679066803
    alpha_midstroke_deg: 24.859556360775056
    flip_phase_deg: -22.986683730152084
    flip_duration: 0.168125
    floquet_multipliers:
    - [0.2923743940845316, 0.0]
    - [0.05818587984861456, 0.0363664195679932]
    - [0.05818587984861456, -0.0363664195679932]
    - [1.9249901749135986e-07, 0.0]
    stable: true
    periodicity_residual: 0.028258310534455544
  verification: {status: verified, energy_balance_error: 8.372469043164838e-05}
  stable: true
  collocation_multipliers:
  - [0.41118680413340536, 0.0]
  - [0.06798947061527348, 0.02841818526072353]
  - [0.06798947061527348, -0.02841818526072353]
  - [1.4626355710462646e-07, 0.0]
  arclength: 10.23208092216143
  newton_iterations: 5
- parameter: 13.546836827890157
  frequency_hz: 13.5468368279
  initial_state: [-0.2602395886260705, -1.0577583535757944, 82.87672511652674, -123.54219251638786]
  metrics:
    stroke_amplitude_deg: 60.928612781314946
    mean_lift_N: 0.04550409411143131
    mean_lift_gf: 4.640126252229998
    mean_drag_N: 0.028292565462450882
    lift_to_drag: 1.6083410382781689
    lift_coefficient: 1.2671985406392905
    aero_power_W: 0.20206758855932422
    damping_power_W: 0.0034517082995749572
    input_power_W: 0.20551739186141102
    rotation_amplitude_deg: 69.28887963135729
    alpha_midstroke_deg: 24.430218466552695
    flip_phase_deg: -24.382271714900547
    flip_duration: 0.169
    floquet_multipliers:
    - [0.16350008871550048, 0.10587290739598819]
    - [0.16350008871550048, -0.10587290739598819]
    - [0.14103486166818957, 0.0]
    - [8.73698642600242e-08, 0.0]
    stable: true
    periodicity_residual: 4.868524218259913e-05
  verification: {status: verified, energy_balance_error: -9.269276292882066e-06}
  stable: true
  collocation_multipliers:
  - [0.16314722498076897, 0.1059064547638622]
  - [0.16314722498076897, -0.1059064547638622]
  - [0.14063545187186882, 0.0]
  - [8.449760704735065e-08, 0.0]
  arclength: 10.380698825051265
  newton_iterations: 11
- parameter: 13.622683525307854
  frequency_hz: 13.6226835253
  initial_state: [-0.27642228005531533, -1.0254210579787528, 81.6471120435311, -115.0979003803413]
  metrics:
    stroke_amplitude_deg: 60.19680432930075
    mean_lift_N: 0.045121033394311595
    mean_lift_gf: 4.601064929849805
    mean_drag_N: 0.028250838773594158
    lift_to_drag: 1.5971573005643245
    lift_coefficient: 1.2729736116706174
    aero_power_W: 0.199409995974976
    damping_power_W: 0.003437018512617639
    input_power_W: 0.20284529525010653
    rotation_amplitude_deg: 69.25713597178309
    alpha_midstroke_deg: 24.457879887732062
    flip_phase_deg: -24.084504087300147
    flip_duration: 0.17625000000000002
    floquet_multipliers:
    - [0.1643512618889813, 0.1052621373200356]
    - [0.1643512618889813, -0.1052621373200356]
    - [0.12365613637870541, 0.0]
    - [1.2337929150195673e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.475609379980198e-06}
  stable: true
  collocation_multipliers:
  - [0.1643512618889813, 0.1052621373200356]
  - [0.1643512618889813, -0.1052621373200356]
  - [0.12365613637870541, 0.0]
  - [1.2337929150195673e-07, 0.0]
  arclength: 10.469869566785167
  newton_iterations: 2
- parameter: 13.741239485217497
  frequency_hz: 13.7412394852
  initial_state: [-0.30066554855669814, -0.9792281621963351, 79.67189557539567, -99.0381547684823]
  metrics:
    stroke_amplitude_deg: 59.061859002290724
    mean_lift_N: 0.04445628114330922
    mean_lift_gf: 4.533279065053736
    mean_drag_N: 0.028132864632741738
    lift_to_drag: 1.5802258932270223
    lift_coefficient: 1.2805002251267736
    aero_power_W: 0.19507240375255294
    damping_power_W: 0.0034208808495197088
    input_power_W: 0.19850257870740096
    rotation_amplitude_deg: 69.21037600640503
    alpha_midstroke_deg: 24.412700988515603
    flip_phase_deg: -23.673617727309367
    flip_duration: 0.18475
    floquet_multipliers:
    - [0.16780403534866684, 0.10178306105432622]
    - [0.16780403534866684, -0.10178306105432622]
    - [0.07803352110685265, 0.0]
    - [2.9912039771004824e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.682108106013732e-05}
  stable: true
  collocation_multipliers:
  - [0.16780403534866684, 0.10178306105432622]
  - [0.16780403534866684, -0.10178306105432622]
  - [0.07803352110685265, 0.0]
  - [2.9912039771004824e-07, 0.0]
  arclength: 10.61254275355941
  newton_iterations: 4
- parameter: 13.886332844173335
  frequency_hz: 13.8863328442
  initial_state: [-0.328987757987344, -0.9290475979542155, 77.09180457897956, -73.1059160267378]
  metrics:
    stroke_amplitude_deg: 57.675003624867635
    mean_lift_N: 0.043455736260760484
    mean_lift_gf: 4.431251881199032
    mean_drag_N: 0.02784921487169605
    lift_to_drag: 1.5603935859939013
    lift_coefficient: 1.2853141277501063
    aero_power_W: 0.1893877275854565
    damping_power_W: 0.0034232248323810555
    input_power_W: 0.19282086733113346
    rotation_amplitude_deg: 69.16336155128582
    alpha_midstroke_deg: 24.527790406674058
    flip_phase_deg: -23.41053504771417
    flip_duration: 0.1845
    floquet_multipliers:
    - [0.17742734635102486, 0.07889380589482559]
    - [0.17742734635102486, -0.07889380589482559]
    - [0.0050807248432285365, 0.0]
    - [3.985808921374049e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.142033345843157e-05}
  stable: true
  collocation_multipliers:
  - [0.17742734635102486, 0.07889380589482559]
  - [0.17742734635102486, -0.07889380589482559]
  - [0.0050807248432285365, 0.0]
  - [3.985808921374049e-06, 0.0]
  arclength: 10.798017896365925
  newton_iterations: 3
- parameter: 13.961465480145627
  frequency_hz: 13.9614654801
  initial_state: [-0.34388932761818447, -0.9035797403718745, 75.60995950120731, -52.484660111195936]
  metrics:
    stroke_amplitude_deg: 56.96921642714987
    mean_lift_N: 0.042713697407909666
    mean_lift_gf: 4.355584976307879
    mean_drag_N: 0.027510482140852183
    lift_to_drag: 1.5526335448872848
    lift_coefficient: 1.280964906738174
    aero_power_W: 0.18622331778904636
    damping_power_W: 0.003455488770718107
    input_power_W: 0.18968915926280286
    rotation_amplitude_deg: 69.16395606145528
    alpha_midstroke_deg: 24.450850639356332
    flip_phase_deg: -23.732561166376875
    flip_duration: 0.17800000000000002
    floquet_multipliers:
    - [0.379529611277676, 0.0]
    - [0.06759629495705803, 0.0687085419798657]
    - [0.06759629495705803, -0.0687085419798657]
    - [3.4523117046451275e-07, 0.0]
    stable: true
    periodicity_residual: 0.0012349333614776843
  verification: {status: verified, energy_balance_error: 5.457719923811504e-05}
  stable: true
  collocation_multipliers:
  - [0.37509386800891886, 0.0]
  - [0.06743024990744084, 0.06640396624436491]
  - [0.06743024990744084, -0.06640396624436491]
  - [4.715403873201676e-07, 0.0]
  arclength: 10.918576739190161
  newton_iterations: 3
- parameter: 13.975015673633802
  frequency_hz: 13.9750156736
  initial_state: [-0.34809773557551427, -0.8921539421665738, 75.16412471244858, -38.2987406837602]
  metrics:
    stroke_amplitude_deg: 56.859328955717906
    mean_lift_N: 0.04223972357382435
    mean_lift_gf: 4.3072530959934685
    mean_drag_N: 0.027142798937918766
    lift_to_drag: 1.556203679304975
    lift_coefficient: 1.2691868725775353
    aero_power_W: 0.18553503975153496
    damping_power_W: 0.0035065420725618325
    input_power_W: 0.18905217416969108
    rotation_amplitude_deg: 69.19913038242727
    alpha_midstroke_deg: 24.57215794458934
    flip_phase_deg: -24.598572194944566
    flip_duration: 0.17025
    floquet_multipliers:
    - [1.7650139749084826, 0.0]
    - [0.11684026776322201, 0.11962747312400371]
    - [0.11684026776322201, -0.11962747312400371]
    - [2.8796058504030983e-08, 0.0]
    stable: false
    periodicity_residual: 0.008263541563906424
  verification: {status: verified, energy_balance_error: 5.6028689650434124e-05}
  stable: false
  collocation_multipliers:
  - [1.6382415057645994, 0.0]
  - [0.1153354620775634, 0.1196604652092415]
  - [0.1153354620775634, -0.1196604652092415]
  - [4.2745005531373144e-08, 0.0]
  arclength: 10.996939987025915
  newton_iterations: 3
- parameter: 13.951380305210183
  frequency_hz: 13.9513803052
  initial_state: [-0.34511865106840556, -0.8893642571387139, 75.4158986801466, -33.21516451941514]
  metrics:
    stroke_amplitude_deg: 57.090982351409934
    mean_lift_N: 0.04206844947400791
    mean_lift_gf: 4.289787998348866
    mean_drag_N: 0.02688536497687807
    lift_to_drag: 1.5647341782485595
    lift_coefficient: 1.2580551790203611
    aero_power_W: 0.1864332619821778
    damping_power_W: 0.0035459369490651225
    input_power_W: 0.18998180010435306
    rotation_amplitude_deg: 69.24261950347375
    alpha_midstroke_deg: 24.576431341479903
    flip_phase_deg: -25.449472482862415
    flip_duration: 0.165
    floquet_multipliers:
    - [6.695296727780473, 0.0]
    - [0.13311097004560757, 0.11074670993551446]
    - [0.13311097004560757, -0.11074670993551446]
    - [8.238422283117219e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.369169630305979e-05}
  stable: false
  collocation_multipliers:
  - [6.695296727780473, 0.0]
  - [0.13311097004560757, 0.11074670993551446]
  - [0.13311097004560757, -0.11074670993551446]
  - [8.238422283117219e-09, 0.0]
  arclength: 11.047876098119154
  newton_iterations: 6
- parameter: 13.93193685159148
  frequency_hz: 13.9319368516
  initial_state: [-0.34213360939613924, -0.8888028144833098, 75.66796362097843, -31.661713742236017]
  metrics:
    stroke_amplitude_deg: 57.277410135494584
    mean_lift_N: 0.042011563908033255
    mean_lift_gf: 4.2839872849579885
    mean_drag_N: 0.026746415269673442
    lift_to_drag: 1.5707362457528384
    lift_coefficient: 1.2516752940552587
    aero_power_W: 0.1872032254712298
    damping_power_W: 0.003565923659121537
    input_power_W: 0.19077179078891845
    rotation_amplitude_deg: 69.26771961465639
    alpha_midstroke_deg: 24.54766583216061
    flip_phase_deg: -25.950701211039828
    flip_duration: 0.1625
    floquet_multipliers:
    - [10.545600723622366, 0.0]
    - [0.1360891954648173, 0.1006423505556718]
    - [0.1360891954648173, -0.1006423505556718]
    - [3.6403033842890966e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3847217957056532e-05}
  stable: false
  collocation_multipliers:
  - [10.545600723622366, 0.0]
  - [0.1360891954648173, 0.1006423505556718]
  - [0.1360891954648173, -0.1006423505556718]
  - [3.6403033842890966e-09, 0.0]
  arclength: 11.073344153665774
  newton_iterations: 5
- parameter: 13.92547111684764
  frequency_hz: 13.9254711168
  initial_state: [-0.3410607360775935, -0.8886562627487691, 75.74864319340502, -31.238986994415338]
  metrics:
    stroke_amplitude_deg: 57.33571561442856
    mean_lift_N: 0.04199333077433835
    mean_lift_gf: 4.2821280227537795
    mean_drag_N: 0.02670169266654807
    lift_to_drag: 1.5726842226353566
    lift_coefficient: 1.249748504063994
    aero_power_W: 0.18744994105251248
    damping_power_W: 0.0035716718475742658
    input_power_W: 0.19102426744455492
    rotation_amplitude_deg: 69.27611262605468
    alpha_midstroke_deg: 24.572084974483516
    flip_phase_deg: -26.11026108232018
    flip_duration: 0.162
    floquet_multipliers:
    - [6.962165994024617, 0.0]
    - [0.13941262142953492, 0.09135912883298507]
    - [0.13941262142953492, -0.09135912883298507]
    - [1.0922064250901089e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3896372977572413e-05}
  stable: false
  collocation_multipliers:
  - [6.962165994024617, 0.0]
  - [0.13941262142953492, 0.09135912883298507]
  - [0.13941262142953492, -0.09135912883298507]
  - [1.0922064250901089e-08, 0.0]
  arclength: 11.081621271718426
  newton_iterations: 3
- parameter: 13.921705214069366
  frequency_hz: 13.9217052141
  initial_state: [-0.340360678145676, -0.8884232373162756, 75.7912607472557, -30.62742384055466]
  metrics:
    stroke_amplitude_deg: 57.367791056971434
    mean_lift_N: 0.04197019300487118
    mean_lift_gf: 4.279768626887997
    mean_drag_N: 0.026664359222800568
    lift_to_drag: 1.5740184361521303
    lift_coefficient: 1.2483386443773665
    aero_power_W: 0.18759317041445997
    damping_power_W: 0.0035755600854943176
    input_power_W: 0.1911713953410114
    rotation_amplitude_deg: 69.28087963373916
    alpha_midstroke_deg: 24.627302352352878
    flip_phase_deg: -26.235096199347314
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [1.9265677503951066, 0.0]
    - [0.15125511289800073, 0.04550095325787135]
    - [0.15125511289800073, -0.04550095325787135]
    - [3.1796026713195763e-08, 0.0]
    stable: false
    periodicity_residual: 0.0014024209605995456
  verification: {status: verified, energy_balance_error: 1.3939538665638512e-05}
  stable: false
  collocation_multipliers:
  - [2.1565833540335633, 0.0]
  - [0.15016337956572318, 0.05319172252247939]
  - [0.15016337956572318, -0.05319172252247939]
  - [1.5197985333040117e-08, 0.0]
  arclength: 11.08700139845265
  newton_iterations: 4
- parameter: 13.921352898583594
  frequency_hz: 13.9213528986
  initial_state: [-0.3402095165106397, -0.8881827782990129, 75.78697596079917, -30.079603941888113]
  metrics:
    stroke_amplitude_deg: 57.3673035442597
    mean_lift_N: 0.041950776603617485
    mean_lift_gf: 4.27778870497239
    mean_drag_N: 0.026645680831602812
    lift_to_drag: 1.5743931209242075
    lift_coefficient: 1.2478454982039113
    aero_power_W: 0.18760044700099063
    damping_power_W: 0.0035767171076372924
    input_power_W: 0.19117983382064566
    rotation_amplitude_deg: 69.28294252583369
    alpha_midstroke_deg: 24.556470407861227
    flip_phase_deg: -26.28829528613689
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [0.5635381343401162, 0.0]
    - [0.3333110229727122, 0.0]
    - [0.06926479911055758, 0.0]
    - [1.1816624158922412e-07, 0.0]
    stable: true
    periodicity_residual: 0.0005010876356263364
  verification: {status: verified, energy_balance_error: 1.396440181154477e-05}
  stable: true
  collocation_multipliers:
  - [0.6496983537170162, 0.0]
  - [0.30316374552083436, 0.0]
  - [0.07463152636924147, 0.0]
  - [7.29782638184274e-08, 0.0]
  arclength: 11.088749939641271
  newton_iterations: 4
- parameter: 13.922850441128897
  frequency_hz: 13.9228504411
  initial_state: [-0.34032157655874484, -0.8878396293005149, 75.75361011651975, -29.335402894263783]
  metrics:
    stroke_amplitude_deg: 57.34775810135982
    mean_lift_N: 0.04192547537243516
    mean_lift_gf: 4.275208697407898
    mean_drag_N: 0.026630118076097036
    lift_to_drag: 1.5743631046858597
    lift_coefficient: 1.2476746791147222
    aero_power_W: 0.1875315468348557
    damping_power_W: 0.0035768138881008306
    input_power_W: 0.19111103418053105
    rotation_amplitude_deg: 69.28353654658063
    alpha_midstroke_deg: 24.515831631308878
    flip_phase_deg: -26.3219022018127
    flip_duration: 0.16175
    floquet_multipliers:
    - [0.2372439701820197, 0.22062493005174907]
    - [0.2372439701820197, -0.22062493005174907]
    - [0.016301654797603312, 0.0]
    - [7.419891262465201e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3989027823405136e-05}
  stable: true
  collocation_multipliers:
  - [0.2372439701820197, 0.22062493005174907]
  - [0.2372439701820197, -0.22062493005174907]
  - [0.016301654797603312, 0.0]
  - [7.419891262465201e-07, 0.0]
  arclength: 11.09102304318648
  newton_iterations: 2
- parameter: 13.925731085662054
  frequency_hz: 13.9257310857
  initial_state: [-0.3406433334192732, -0.8874524030413125, 75.69942448243681, -28.506107278461187]
  metrics:
    stroke_amplitude_deg: 57.31437968285772
    mean_lift_N: 0.0418979284746155
    mean_lift_gf: 4.272399695575502
    mean_drag_N: 0.02661882285008841
    lift_to_drag: 1.573996292419683
    lift_coefficient: 1.2477912060829952
    aero_power_W: 0.18740599101101024
    damping_power_W: 0.003576030420205836
    input_power_W: 0.19098469731975248
    rotation_amplitude_deg: 69.28073271726855
    alpha_midstroke_deg: 24.62272482460136
    flip_phase_deg: -26.3353824373583
    flip_duration: 0.16175
    floquet_multipliers:
    - [0.17960292517514662, 0.2040106783435518]
    - [0.17960292517514662, -0.2040106783435518]
    - [-8.223611839178616e-05, 0.00011569767027965426]
    - [-8.223611839178616e-05, -0.00011569767027965426]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4011010169705625e-05}
  stable: true
  collocation_multipliers:
  - [0.17960292517514662, 0.2040106783435518]
  - [0.17960292517514662, -0.2040106783435518]
  - [-8.223611839178616e-05, 0.00011569767027965426]
  - [-8.223611839178616e-05, -0.00011569767027965426]
  arclength: 11.094660008858815
  newton_iterations: 3
- parameter: 13.929648464943158
  frequency_hz: 13.9296484649
  initial_state: [-0.34111661622178796, -0.8870269578463729, 75.62928814303221, -27.58632111121388]
  metrics:
    stroke_amplitude_deg: 57.270538797694336
    mean_lift_N: 0.04186781252825899
    mean_lift_gf: 4.269328723698612
    mean_drag_N: 0.026609918821965863
    lift_to_drag: 1.5733912158235557
    lift_coefficient: 1.2481017470798919
    aero_power_W: 0.18723782873694572
    damping_power_W: 0.003574639236205542
    input_power_W: 0.19081514551993423
    rotation_amplitude_deg: 69.28083831536372
    alpha_midstroke_deg: 24.611817201648634
    flip_phase_deg: -26.335982799097437
    flip_duration: 0.16225
    floquet_multipliers:
    - [0.1632796485339354, 0.18909774247173766]
    - [0.1632796485339354, -0.18909774247173766]
    - [0.014380861770635184, 0.0]
    - [1.7783883754883387e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.403215020310278e-05}
  stable: true
  collocation_multipliers:
  - [0.1632796485339354, 0.18909774247173766]
  - [0.1632796485339354, -0.18909774247173766]
  - [0.014380861770635184, 0.0]
  - [1.7783883754883387e-06, 0.0]
  arclength: 11.099388064232851
  newton_iterations: 2
- parameter: 13.936034392080574
  frequency_hz: 13.9360343921
  initial_state: [-0.34191444558945305, -0.8864239419075327, 75.5177733097738, -26.248363998822537]
  metrics:
    stroke_amplitude_deg: 57.2003413114783
    mean_lift_N: 0.041824420425609
    mean_lift_gf: 4.264903960639872
    mean_drag_N: 0.02660040498397416
    lift_to_drag: 1.5723226939893131
    lift_coefficient: 1.248725105830487
    aero_power_W: 0.1869657745862736
    damping_power_W: 0.003572128709115437
    input_power_W: 0.19054058226680753
    rotation_amplitude_deg: 69.27773208920092
    alpha_midstroke_deg: 24.52644839141823
    flip_phase_deg: -26.323117042628034
    flip_duration: 0.16275000000000003
    floquet_multipliers:
    - [0.15527321365639712, 0.17933212096376794]
    - [0.15527321365639712, -0.17933212096376794]
    - [0.046821071360109344, 0.0]
    - [6.389558495130865e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4059846918908739e-05}
  stable: true
  collocation_multipliers:
  - [0.15527321365639712, 0.17933212096376794]
  - [0.15527321365639712, -0.17933212096376794]
  - [0.046821071360109344, 0.0]
  - [6.389558495130865e-07, 0.0]
  arclength: 11.106952952831309
  newton_iterations: 2
- parameter: 13.946348195335739
  frequency_hz: 13.9463481953
  initial_state: [-0.34322525610972354, -0.8855646368472369, 75.34037819301575, -24.243595057632966]
  metrics:
    stroke_amplitude_deg: 57.08827803180631
    mean_lift_N: 0.04175976249086684
    mean_lift_gf: 4.258310686204447
    mean_drag_N: 0.026589842501577265
    lift_to_drag: 1.5705156015267756
    lift_coefficient: 1.2498436737065697
    aero_power_W: 0.18652800950603585
    damping_power_W: 0.0035678566834787284
    input_power_W: 0.19009854622395772
    rotation_amplitude_deg: 69.27028831053067
    alpha_midstroke_deg: 24.532900514088578
    flip_phase_deg: -26.28867260970752
    flip_duration: 0.16375
    floquet_multipliers:
    - [0.15129353779506569, 0.17291673341707903]
    - [0.15129353779506569, -0.17291673341707903]
    - [0.08588093674672341, 0.0]
    - [3.8794885893672867e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.409813223920255e-05}
  stable: true
  collocation_multipliers:
  - [0.15129353779506569, 0.17291673341707903]
  - [0.15129353779506569, -0.17291673341707903]
  - [0.08588093674672341, 0.0]
  - [3.8794885893672867e-07, 0.0]
  arclength: 11.11905677458884
  newton_iterations: 2
- parameter: 13.96294923326548
  frequency_hz: 13.9629492333
  initial_state: [-0.34535498487881106, -0.8843650280805816, 75.05947060284656, -21.16138622663205]
  metrics:
    stroke_amplitude_deg: 56.91074507201586
    mean_lift_N: 0.041661186152558705
    mean_lift_gf: 4.248258697165567
    mean_drag_N: 0.02657741918690199
    lift_to_drag: 1.5675406953392363
    lift_coefficient: 1.2517031382788124
    aero_power_W: 0.18582978952022336
    damping_power_W: 0.0035608765557461333
    input_power_W: 0.1893933465295836
    rotation_amplitude_deg: 69.26086912017146
    alpha_midstroke_deg: 24.55249463455239
    flip_phase_deg: -26.220467912404985
    flip_duration: 0.16525
    floquet_multipliers:
    - [0.14479083532316636, 0.1685124083342237]
    - [0.14479083532316636, -0.1685124083342237]
    - [0.12376448801291101, 0.0]
    - [1.5120554401167606e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4152839385399477e-05}
  stable: true
  collocation_multipliers:
  - [0.14479083532316636, 0.1685124083342237]
  - [0.14479083532316636, -0.1685124083342237]
  - [0.12376448801291101, 0.0]
  - [1.5120554401167606e-07, 0.0]
  arclength: 11.13842288940089
  newton_iterations: 2
- parameter: 13.989565939440174
  frequency_hz: 13.9895659394
  initial_state: [-0.34874222767635576, -0.8827981816839129, 74.611589698347, -16.357886966222395]
  metrics:
    stroke_amplitude_deg: 56.62793122423599
    mean_lift_N: 0.04150645772933919
    mean_lift_gf: 4.2324807889890215
    mean_drag_N: 0.02656063296345601
    lift_to_drag: 1.5627058958439244
    lift_coefficient: 1.2547533709878502
    aero_power_W: 0.1847087133140104
    damping_power_W: 0.003549645960100771
    input_power_W: 0.1882610392702792
    rotation_amplitude_deg: 69.24646413844451
    alpha_midstroke_deg: 24.545237682361172
    flip_phase_deg: -26.097847280769688
    flip_duration: 0.168
    floquet_multipliers:
    - [0.14639429547651767, 0.16704552170862053]
    - [0.14639429547651767, -0.16704552170862053]
    - [0.1471591623367681, 0.0]
    - [2.2479524008747602e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4235532632912275e-05}
  stable: true
  collocation_multipliers:
  - [0.14639429547651767, 0.16704552170862053]
  - [0.14639429547651767, -0.16704552170862053]
  - [0.1471591623367681, 0.0]
  - [2.2479524008747602e-07, 0.0]
  arclength: 11.169408673100168
  newton_iterations: 2
- parameter: 14.03210052302644
  frequency_hz: 14.032100523
  initial_state: [-0.3540490126854699, -0.8809953687337171, 73.89390811958036, -8.766509043632414]
  metrics:
    stroke_amplitude_deg: 56.17744793263994
    mean_lift_N: 0.041258535265516975
    mean_lift_gf: 4.207199733396927
    mean_drag_N: 0.026534278983131147
    lift_to_drag: 1.5549145048089152
    lift_coefficient: 1.2596705927564527
    aero_power_W: 0.1829049480153463
    damping_power_W: 0.003531897939286878
    input_power_W: 0.18643952480259504
    rotation_amplitude_deg: 69.22121733050406
    alpha_midstroke_deg: 24.52219716763163
    flip_phase_deg: -25.888032478346453
    flip_duration: 0.17300000000000001
    floquet_multipliers:
    - [0.14708619067194043, 0.16602505788745436]
    - [0.14708619067194043, -0.16602505788745436]
    - [0.16018383805641265, 0.0]
    - [2.9155342854032987e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.436845521199674e-05}
  stable: true
  collocation_multipliers:
  - [0.14708619067194043, 0.16602505788745436]
  - [0.14708619067194043, -0.16602505788745436]
  - [0.16018383805641265, 0.0]
  - [2.9155342854032987e-07, 0.0]
  arclength: 11.218985927019014
  newton_iterations: 2
- parameter: 14.099986035708158
  frequency_hz: 14.0999860357
  initial_state: [-0.3622363890591452, -0.8798706896910582, 72.74981394277916, 3.3913746455566343]
  metrics:
    stroke_amplitude_deg: 55.465749313857586
    mean_lift_N: 0.040854262402710874
    mean_lift_gf: 4.165975374129888
    mean_drag_N: 0.026485377114636017
    lift_to_drag: 1.5425214534753406
    lift_coefficient: 1.2672514918356115
    aero_power_W: 0.18001392441755704
    damping_power_W: 0.0035049591873515086
    input_power_W: 0.1835215602131399
    rotation_amplitude_deg: 69.1816823354865
    alpha_midstroke_deg: 24.586440938345415
    flip_phase_deg: -25.545472304982546
    flip_duration: 0.18175
    floquet_multipliers:
    - [0.14639272809667686, 0.16580820170635618]
    - [0.14639272809667686, -0.16580820170635618]
    - [0.16101873470549116, 0.0]
    - [3.2809851668678215e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4584707258598492e-05}
  stable: true
  collocation_multipliers:
  - [0.14639272809667686, 0.16580820170635618]
  - [0.14639272809667686, -0.16580820170635618]
  - [0.16101873470549116, 0.0]
  - [3.2809851668678215e-07, 0.0]
  arclength: 11.298309533289169
  newton_iterations: 2
- parameter: 14.207713225825765
  frequency_hz: 14.2077132258
  initial_state: [-0.3744848524705792, -0.8824109860900183, 70.92650334940433, 23.16188172996997]
  metrics:
    stroke_amplitude_deg: 54.34815631902175
    mean_lift_N: 0.04017785945219511
    mean_lift_gf: 4.097001468615185
    mean_drag_N: 0.02637944105119437
    lift_to_drag: 1.5230747070880788
    lift_coefficient: 1.2784429998815787
    aero_power_W: 0.1753709245342914
    damping_power_W: 0.00346674716595292
    input_power_W: 0.17884034488635173
    rotation_amplitude_deg: 69.12245724394094
    alpha_midstroke_deg: 24.61861848428268
    flip_phase_deg: -25.009986230456153
    flip_duration: 0.2
    floquet_multipliers:
    - [0.14663294860434375, 0.16573295231434781]
    - [0.14663294860434375, -0.16573295231434781]
    - [0.13945836648400392, 0.0]
    - [4.817548303654631e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4947332544594708e-05}
  stable: true
  collocation_multipliers:
  - [0.14663294860434375, 0.16573295231434781]
  - [0.14663294860434375, -0.16573295231434781]
  - [0.13945836648400392, 0.0]
  - [4.817548303654631e-07, 0.0]
  arclength: 11.425227303321417
  newton_iterations: 2
- parameter: 14.376174971914036
  frequency_hz: 14.3761749719
  initial_state: [-0.39202086946229814, -0.8984378235110372, 68.07930748570949, 56.754248159562096]
  metrics:
    stroke_amplitude_deg: 52.6385342175569
    mean_lift_N: 0.0390100970120849
    mean_lift_gf: 3.977922839306481
    mean_drag_N: 0.026116822431127656
    lift_to_drag: 1.4936770012875011
    lift_coefficient: 1.292395172152881
    aero_power_W: 0.16799480033286107
    damping_power_W: 0.003424322096355487
    input_power_W: 0.1714217815138351
    rotation_amplitude_deg: 69.03440456812027
    alpha_midstroke_deg: 24.597416770193334
    flip_phase_deg: -24.29557163574901
    flip_duration: 0.21050000000000002
    floquet_multipliers:
    - [0.15054217443632992, 0.16249806799680658]
    - [0.15054217443632992, -0.16249806799680658]
    - [0.07241958706257452, 0.0]
    - [1.3048082066796435e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5511941335969098e-05}
  stable: true
  collocation_multipliers:
  - [0.15054217443632992, 0.16249806799680658]
  - [0.15054217443632992, -0.16249806799680658]
  - [0.07241958706257452, 0.0]
  - [1.3048082066796435e-06, 0.0]
  arclength: 11.628295735373014
  newton_iterations: 3
- parameter: 14.57218665248195
  frequency_hz: 14.5721866525
  initial_state: [-0.41096615042705215, -0.9515884857844983, 64.83194688239736, 111.26537261674252]
  metrics:
    stroke_amplitude_deg: 50.706506905228906
    mean_lift_N: 0.037276813746341834
    mean_lift_gf: 3.8011771345303274
    mean_drag_N: 0.025482822820378167
    lift_to_drag: 1.4628212113350416
    lift_coefficient: 1.2953123811365563
    aero_power_W: 0.15902670303596012
    damping_power_W: 0.0034352550758367057
    input_power_W: 0.162458390693491
    rotation_amplitude_deg: 68.96878890658722
    alpha_midstroke_deg: 24.694572711343678
    flip_phase_deg: -24.195774997845383
    flip_duration: 0.197
    floquet_multipliers:
    - [0.17912691475079975, 0.07436135735157678]
    - [0.17912691475079975, -0.07436135735157678]
    - [0.021383148202270254, 0.0]
    - [1.0434910874650975e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.195896617341661e-05}
  stable: true
  collocation_multipliers:
  - [0.17912691475079975, 0.07436135735157678]
  - [0.17912691475079975, -0.07436135735157678]
  - [0.021383148202270254, 0.0]
  - [1.0434910874650975e-05, 0.0]
  arclength: 11.89228469704009
  newton_iterations: 5
- parameter: 14.609738912982358
  frequency_hz: 14.609738913
  initial_state: [-0.4153543288652593, -0.9850919505714403, 64.3211244842208, 136.62138446100587]
  metrics:
    stroke_amplitude_deg: 50.35621717784528
    mean_lift_N: 0.036672483895891186
    mean_lift_gf: 3.739552639881222
    mean_drag_N: 0.025115978891404947
    lift_to_drag: 1.460125605872405
    lift_coefficient: 1.2854695458268546
    aero_power_W: 0.15711295582102416
    damping_power_W: 0.0034769992729062273
    input_power_W: 0.16058612825166396
    rotation_amplitude_deg: 68.98514178541834
    alpha_midstroke_deg: 24.717180949417106
    flip_phase_deg: -24.85511367725895
    flip_duration: 0.1885
    floquet_multipliers:
    - [0.6451155540631693, 0.0]
    - [0.06812684419427849, 0.14182686981146891]
    - [0.06812684419427849, -0.14182686981146891]
    - [4.955358475725359e-07, 0.0]
    stable: true
    periodicity_residual: 0.0007558582572637586
  verification: {status: verified, energy_balance_error: -2.3830465981668217e-05}
  stable: true
  collocation_multipliers:
  - [0.6418490323887114, 0.0]
  - [0.06826422093080813, 0.14193091982840253]
  - [0.06826422093080813, -0.14193091982840253]
  - [6.091541007990858e-07, 0.0]
  arclength: 11.97808110958189
  newton_iterations: 3
- parameter: 14.566939782244164
  frequency_hz: 14.5669397822
  initial_state: [-0.4142692291039124, -1.0422722834042129, 65.45877655644786, 176.11037651902518]
  metrics:
    stroke_amplitude_deg: 50.80597398201733
    mean_lift_N: 0.03615534887568146
    mean_lift_gf: 3.6868195434405697
    mean_drag_N: 0.024429272113031694
    lift_to_drag: 1.4800010703714148
    lift_coefficient: 1.2523303764572307
    aero_power_W: 0.1587083060290106
    damping_power_W: 0.0035836034781562315
    input_power_W: 0.16228543268777157
    rotation_amplitude_deg: 69.08404410841399
    alpha_midstroke_deg: 24.72658657190714
    flip_phase_deg: -27.180697296647267
    flip_duration: 0.17375000000000002
    floquet_multipliers:
    - [11.480114108751717, 0.0]
    - [0.11913730708832285, 0.15930000406499945]
    - [0.11913730708832285, -0.15930000406499945]
    - [2.0752643211459647e-08, 0.0]
    stable: false
    periodicity_residual: 0.013385184580163932
  verification: {status: verified, energy_balance_error: -3.9910047919805035e-05}
  stable: false
  collocation_multipliers:
  - [11.964456632980648, 0.0]
  - [0.11679316817712478, 0.15792593369349622]
  - [0.11679316817712478, -0.15792593369349622]
  - [9.404194186932323e-08, 0.0]
  arclength: 12.089616445886229
  newton_iterations: 7
- parameter: 14.541833115985701
  frequency_hz: 14.541833116
  initial_state: [-0.4124169842339705, -1.0527935206216645, 65.99465279505588, 183.3859981085256]
  metrics:
    stroke_amplitude_deg: 51.054084954770595
    mean_lift_N: 0.03612293116720425
    mean_lift_gf: 3.6835138571483887
    mean_drag_N: 0.02427269387265763
    lift_to_drag: 1.4882126951675319
    lift_coefficient: 1.2433581592563696
    aero_power_W: 0.15980822221692784
    damping_power_W: 0.0036078798061136208
    input_power_W: 0.1634095443987845
    rotation_amplitude_deg: 69.11602225184504
    alpha_midstroke_deg: 24.751511913012337
    flip_phase_deg: -27.840924752413187
    flip_duration: 0.171
    floquet_multipliers:
    - [14.935028107529046, 0.0]
    - [0.12803104607549826, 0.15010423695974937]
    - [0.12803104607549826, -0.15010423695974937]
    - [1.469993537497006e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.0129995350570176e-05}
  stable: false
  collocation_multipliers:
  - [14.935028107529046, 0.0]
  - [0.12803104607549826, 0.15010423695974937]
  - [0.12803104607549826, -0.15010423695974937]
  - [1.469993537497006e-09, 0.0]
  arclength: 12.123077046777532
  newton_iterations: 5
- parameter: 14.534032558098806
  frequency_hz: 14.5340325581
  initial_state: [-0.4116954877256521, -1.0568832917131474, 66.17145259615688, 186.1356222383964]
  metrics:
    stroke_amplitude_deg: 51.12848455518351
    mean_lift_N: 0.03610425735280022
    mean_lift_gf: 3.681609658017796
    mean_drag_N: 0.024215524292653112
    lift_to_drag: 1.490955013670883
    lift_coefficient: 1.2404317931045528
    aero_power_W: 0.160158490895581
    damping_power_W: 0.0036150430218008824
    input_power_W: 0.16376694415234772
    rotation_amplitude_deg: 69.12451134363761
    alpha_midstroke_deg: 24.703939286093952
    flip_phase_deg: -28.07265529417071
    flip_duration: 0.16999999999999998
    floquet_multipliers:
    - [3.8309153267180025, 0.0]
    - [0.14497897699295148, 0.120506983438978]
    - [0.14497897699295148, -0.120506983438978]
    - [4.271920886695986e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.023867617661221e-05}
  stable: false
  collocation_multipliers:
  - [3.8309153267180025, 0.0]
  - [0.14497897699295148, 0.120506983438978]
  - [0.14497897699295148, -0.120506983438978]
  - [4.271920886695986e-08, 0.0]
  arclength: 12.133951742067204
  newton_iterations: 4
- parameter: 14.533164219792866
  frequency_hz: 14.5331642198
  initial_state: [-0.41156329396777686, -1.057985908871238, 66.19769867050594, 186.83976839584201]
  metrics:
    stroke_amplitude_deg: 51.13559776202818
    mean_lift_N: 0.03609565471502745
    mean_lift_gf: 3.680732433096669
    mean_drag_N: 0.024202906431847547
    lift_to_drag: 1.4913768648682109
    lift_coefficient: 1.2399393953643667
    aero_power_W: 0.16019960947024559
    damping_power_W: 0.0036160470403434697
    input_power_W: 0.16380905785249894
    rotation_amplitude_deg: 69.12700236413568
    alpha_midstroke_deg: 24.734649724081287
    flip_phase_deg: -28.118037225537602
    flip_duration: 0.16999999999999998
    floquet_multipliers:
    - [2.1544496830471243, 0.0]
    - [0.15782952510736992, 0.09322086393407569]
    - [0.15782952510736992, -0.09322086393407569]
    - [1.34014769502081e-07, 0.0]
    stable: false
    periodicity_residual: 0.004174641217821682
  verification: {status: verified, energy_balance_error: -4.02826203667948e-05}
  stable: false
  collocation_multipliers:
  - [1.8613659003582665, 0.0]
  - [0.16423724916269827, 0.08297311873638989]
  - [0.16423724916269827, -0.08297311873638989]
  - [1.1481717185991828e-07, 0.0]
  arclength: 12.135718880051776
  newton_iterations: 3
- parameter: 14.533826484280684
  frequency_hz: 14.5338264843
  initial_state: [-0.41141719211124983, -1.0604084386132577, 66.21057644752965, 188.3093935694962]
  metrics:
    stroke_amplitude_deg: 51.12454794424372
    mean_lift_N: 0.03606948398479777
    mean_lift_gf: 3.6780637613046014
    mean_drag_N: 0.024181183294404034
    lift_to_drag: 1.4916343648552925
    lift_coefficient: 1.2394630851818313
    aero_power_W: 0.16017824837110373
    damping_power_W: 0.0036164256375447396
    input_power_W: 0.16378805531963173
    rotation_amplitude_deg: 69.12679295009703
    alpha_midstroke_deg: 24.708359684100802
    flip_phase_deg: -28.181755521419902
    flip_duration: 0.16999999999999998
    floquet_multipliers:
    - [0.2739251477194531, 0.3312502841565543]
    - [0.2739251477194531, -0.3312502841565543]
    - [0.037020691637158674, 0.0]
    - [1.433902829664738e-06, 0.0]
    stable: true
    periodicity_residual: 0.0015876040113954725
  verification: {status: verified, energy_balance_error: -4.0410083652461234e-05}
  stable: true
  collocation_multipliers:
  - [0.25733975101275863, 0.3330633055733058]
  - [0.25733975101275863, -0.3330633055733058]
  - [0.03258083671285507, 0.0]
  - [1.6523616957191171e-06, 0.0]
  arclength: 12.13801615943172
  newton_iterations: 4
- parameter: 14.536147237843432
  frequency_hz: 14.5361472378
  initial_state: [-0.4114206666738489, -1.0621320950637272, 66.1875220431086, 189.29755288184222]
  metrics:
    stroke_amplitude_deg: 51.0975886981667
    mean_lift_N: 0.03604569066813526
    mean_lift_gf: 3.6756375182284735
    mean_drag_N: 0.024170109284217756
    lift_to_drag: 1.4913333756282123
    lift_coefficient: 1.2395569465627454
    aero_power_W: 0.16008261381743313
    damping_power_W: 0.003615405345799067
    input_power_W: 0.1636913858341934
    rotation_amplitude_deg: 69.12766984464524
    alpha_midstroke_deg: 24.791395394153604
    flip_phase_deg: -28.200999726331194
    flip_duration: 0.17049999999999998
    floquet_multipliers:
    - [0.1519767094752266, 0.30575778598833875]
    - [0.1519767094752266, -0.30575778598833875]
    - [0.00045854933521308395, 0.0]
    - [0.0001829227825117269, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.0523384935575865e-05}
  stable: true
  collocation_multipliers:
  - [0.1519767094752266, 0.30575778598833875]
  - [0.1519767094752266, -0.30575778598833875]
  - [0.00045854933521308395, 0.0]
  - [0.0001829227825117269, 0.0]
  arclength: 12.141002622625646
  newton_iterations: 3
- parameter: 14.539411999947797
  frequency_hz: 14.5394119999
  initial_state: [-0.41148362427392676, -1.0638043161724775, 66.14763677549026, 190.2229258536822]
  metrics:
    stroke_amplitude_deg: 51.06112642229722
    mean_lift_N: 0.03601986828384746
    mean_lift_gf: 3.6730043678368722
    mean_drag_N: 0.024161807306866758
    lift_to_drag: 1.4907770692141336
    lift_coefficient: 1.239881621595172
    aero_power_W: 0.15994610985640897
    damping_power_W: 0.0036137213595445667
    input_power_W: 0.1635531834264281
    rotation_amplitude_deg: 69.12439522762214
    alpha_midstroke_deg: 24.7630442835536
    flip_phase_deg: -28.205294612915196
    flip_duration: 0.17075
    floquet_multipliers:
    - [0.12623034031174168, 0.2787146785305615]
    - [0.12623034031174168, -0.2787146785305615]
    - [0.005784963895883595, 0.0]
    - [1.842268784971686e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.064604177164001e-05}
  stable: true
  collocation_multipliers:
  - [0.12623034031174168, 0.2787146785305615]
  - [0.12623034031174168, -0.2787146785305615]
  - [0.005784963895883595, 0.0]
  - [1.842268784971686e-05, 0.0]
  arclength: 12.14488502477775
  newton_iterations: 2
- parameter: 14.544784637708258
  frequency_hz: 14.5447846377
  initial_state: [-0.41162688703597955, -1.066039505960582, 66.07675185374991, 191.42387162403716]
  metrics:
    stroke_amplitude_deg: 51.00207764683917
    mean_lift_N: 0.035982531277794064
    mean_lift_gf: 3.6691970527952016
    mean_drag_N: 0.02415308575183792
    lift_to_drag: 1.4897695328662504
    lift_coefficient: 1.2405490952306795
    aero_power_W: 0.1597198607082019
    damping_power_W: 0.0036107868180846863
    input_power_W: 0.1633239800949825
    rotation_amplitude_deg: 69.12260260227794
    alpha_midstroke_deg: 24.7745747561851
    flip_phase_deg: -28.196604613803704
    flip_duration: 0.17125
    floquet_multipliers:
    - [0.11637139417854736, 0.26042242308086655]
    - [0.11637139417854736, -0.26042242308086655]
    - [0.03325569628853623, 0.0]
    - [3.860065455053923e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.082334572187313e-05}
  stable: true
  collocation_multipliers:
  - [0.11637139417854736, 0.26042242308086655]
  - [0.11637139417854736, -0.26042242308086655]
  - [0.03325569628853623, 0.0]
  - [3.860065455053923e-06, 0.0]
  arclength: 12.151096868221117
  newton_iterations: 2
- parameter: 14.55349322386311
  frequency_hz: 14.5534932239
  initial_state: [-0.41189549032162875, -1.0691835158002083, 65.95708070592279, 193.06556976333388]
  metrics:
    stroke_amplitude_deg: 50.90742559239458
    mean_lift_N: 0.03592679942986217
    mean_lift_gf: 3.663513985903664
    mean_drag_N: 0.02414352455761189
    lift_to_drag: 1.4880511477987701
    lift_coefficient: 1.2417504734134053
    aero_power_W: 0.15935192351051813
    damping_power_W: 0.0036058966037844447
    input_power_W: 0.16295112458319777
    rotation_amplitude_deg: 69.11742548942865
    alpha_midstroke_deg: 24.731500429526037
    flip_phase_deg: -28.16773680149414
    flip_duration: 0.17225
    floquet_multipliers:
    - [0.11227276135626135, 0.2491436994442879]
    - [0.11227276135626135, -0.2491436994442879]
    - [0.0708538042442626, 0.0]
    - [2.0622890788221053e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.108919850620451e-05}
  stable: true
  collocation_multipliers:
  - [0.11227276135626135, 0.2491436994442879]
  - [0.11227276135626135, -0.2491436994442879]
  - [0.0708538042442626, 0.0]
  - [2.0622890788221053e-06, 0.0]
  arclength: 12.161035817730504
  newton_iterations: 2
- parameter: 14.567519008123382
  frequency_hz: 14.5675190081
  initial_state: [-0.41235891165278155, -1.0737968919957324, 65.76014427050262, 195.40742834485374]
  metrics:
    stroke_amplitude_deg: 50.7563523434785
    mean_lift_N: 0.03584156175154971
    mean_lift_gf: 3.6548221616504835
    mean_drag_N: 0.02413236399254182
    lift_to_drag: 1.485207241305769
    lift_coefficient: 1.2437912649023453
    aero_power_W: 0.1587591631411442
    damping_power_W: 0.0035979318526140978
    input_power_W: 0.16235035748094942
    rotation_amplitude_deg: 69.1072437930729
    alpha_midstroke_deg: 24.789746289383327
    flip_phase_deg: -28.106864877262524
    flip_duration: 0.17375000000000002
    floquet_multipliers:
    - [0.11043854238166709, 0.2423073991114202]
    - [0.11043854238166709, -0.2423073991114202]
    - [0.10739730029088114, 0.0]
    - [1.5158572458847805e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.149983352920465e-05}
  stable: true
  collocation_multipliers:
  - [0.11043854238166709, 0.2423073991114202]
  - [0.11043854238166709, -0.2423073991114202]
  - [0.10739730029088114, 0.0]
  - [1.5158572458847805e-06, 0.0]
  arclength: 12.176938136945523
  newton_iterations: 2
- parameter: 14.590043016951444
  frequency_hz: 14.590043017
  initial_state: [-0.413125850787316, -1.0808119027307257, 65.44104811882579, 198.862093809888]
  metrics:
    stroke_amplitude_deg: 50.516080380751866
    mean_lift_N: 0.03570867201749347
    mean_lift_gf: 3.6412711800149355
    mean_drag_N: 0.02411805691055659
    lift_to_drag: 1.4805783131668293
    lift_coefficient: 1.2471360538153418
    aero_power_W: 0.15780962214632113
    damping_power_W: 0.003585166799558814
    input_power_W: 0.16138798655814135
    rotation_amplitude_deg: 69.0927900935636
    alpha_midstroke_deg: 24.775106323880436
    flip_phase_deg: -27.995281015047212
    flip_duration: 0.17650000000000002
    floquet_multipliers:
    - [0.10908056380499075, 0.23829332662737263]
    - [0.10908056380499075, -0.23829332662737263]
    - [0.13663363966128653, 0.0]
    - [1.2986019182721986e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.2149281886889515e-05}
  stable: true
  collocation_multipliers:
  - [0.10908056380499075, 0.23829332662737263]
  - [0.10908056380499075, -0.23829332662737263]
  - [0.13663363966128653, 0.0]
  - [1.2986019182721986e-06, 0.0]
  arclength: 12.202381847689555
  newton_iterations: 2
- parameter: 14.626157313819386
  frequency_hz: 14.6261573138
  initial_state: [-0.41430673915145483, -1.0918413439559893, 64.92552284246754, 204.45486697520607]
  metrics:
    stroke_amplitude_deg: 50.12551317772221
    mean_lift_N: 0.03549414239917624
    mean_lift_gf: 3.619395247018731
    mean_drag_N: 0.024104003036551584
    lift_to_drag: 1.472541400918035
    lift_coefficient: 1.2528270283192369
    aero_power_W: 0.15627867069469725
    damping_power_W: 0.0035642007089932526
    input_power_W: 0.1598247560846801
    rotation_amplitude_deg: 69.06777234945733
    alpha_midstroke_deg: 24.75196892696594
    flip_phase_deg: -27.792231986887206
    flip_duration: 0.181125
    floquet_multipliers:
    - [0.1341860737597082, 0.22727441662069386]
    - [0.1341860737597082, -0.22727441662069386]
    - [0.11703210652751037, 0.0]
    - [1.1859912511007676e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00011334488757673168}
  stable: true
  collocation_multipliers:
  - [0.1341860737597082, 0.22727441662069386]
  - [0.1341860737597082, -0.22727441662069386]
  - [0.11703210652751037, 0.0]
  - [1.1859912511007676e-06, 0.0]
  arclength: 12.243091784880006
  newton_iterations: 4
- parameter: 14.670024905596486
  frequency_hz: 14.6700249056
  initial_state: [-0.4158309097168669, -1.105246626034681, 64.31410715904623, 210.26593927232364]
  metrics:
    stroke_amplitude_deg: 49.67875614240797
    mean_lift_N: 0.03524317277864965
    mean_lift_gf: 3.5938034679171427
    mean_drag_N: 0.02407063485509634
    lift_to_drag: 1.4641563461375764
    lift_coefficient: 1.2588803104262098
    aero_power_W: 0.15446313642113269
    damping_power_W: 0.003541041332962944
    input_power_W: 0.15800203930852247
    rotation_amplitude_deg: 69.04109986498858
    alpha_midstroke_deg: 24.817222990889167
    flip_phase_deg: -27.56176737774548
    flip_duration: 0.18787500000000001
    floquet_multipliers:
    - [0.09033221168067138, 0.24100047028788696]
    - [0.09033221168067138, -0.24100047028788696]
    - [0.19632605517038873, 0.0]
    - [1.1061424713590275e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.3534290965607432e-05}
  stable: true
  collocation_multipliers:
  - [0.09033221168067138, 0.24100047028788696]
  - [0.09033221168067138, -0.24100047028788696]
  - [0.19632605517038873, 0.0]
  - [1.1061424713590275e-06, 0.0]
  arclength: 12.296014703227591
  newton_iterations: 2
- parameter: 14.739723933951
  frequency_hz: 14.739723934
  initial_state: [-0.4181607135252569, -1.1266325991624198, 63.354188353852436, 218.81382640014394]
  metrics:
    stroke_amplitude_deg: 48.98668364509359
    mean_lift_N: 0.03484304690432643
    mean_lift_gf: 3.553001983789207
    mean_drag_N: 0.024011852479179002
    lift_to_drag: 1.4510770018489536
    lift_coefficient: 1.2679260347527914
    aero_power_W: 0.151613385413867
    damping_power_W: 0.0035062331203644997
    input_power_W: 0.1551507324880812
    rotation_amplitude_deg: 68.99913395491461
    alpha_midstroke_deg: 24.842328590766353
    flip_phase_deg: -27.19793794052569
    flip_duration: 0.202875
    floquet_multipliers:
    - [0.06306277256450782, 0.2575056041508988]
    - [0.06306277256450782, -0.2575056041508988]
    - [0.24284194749859844, 0.0]
    - [9.938662724213338e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00020054016729877238}
  stable: true
  collocation_multipliers:
  - [0.06306277256450782, 0.2575056041508988]
  - [0.06306277256450782, -0.2575056041508988]
  - [0.24284194749859844, 0.0]
  - [9.938662724213338e-07, 0.0]
  arclength: 12.380691372583728
  newton_iterations: 3
- parameter: 14.82801106955548
  frequency_hz: 14.8280110696
  initial_state: [-0.42044152085620273, -1.154023702173658, 62.32614467146148, 219.3823643376936]
  metrics:
    stroke_amplitude_deg: 48.0770691391159
    mean_lift_N: 0.034300979276908776
    mean_lift_gf: 3.497726468968381
    mean_drag_N: 0.023944102303819974
    lift_to_drag: 1.4325439660118933
    lift_coefficient: 1.2804933229571487
    aero_power_W: 0.14796699875818276
    damping_power_W: 0.0034624531934582085
    input_power_W: 0.15142657518392483
    rotation_amplitude_deg: 68.94766186718434
    alpha_midstroke_deg: 24.811640025250835
    flip_phase_deg: -26.67932825721817
    flip_duration: 0.27025
    floquet_multipliers:
    - [0.352883672957476, 0.0]
    - [-0.015113865378229167, 0.32075428048521293]
    - [-0.015113865378229167, -0.32075428048521293]
    - [-2.7667910675213617e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.8997773096577713e-05}
  stable: true
  collocation_multipliers:
  - [0.352883672957476, 0.0]
  - [-0.015113865378229167, 0.32075428048521293]
  - [-0.015113865378229167, -0.32075428048521293]
  - [-2.7667910675213617e-06, 0.0]
  arclength: 12.490771042746706
  newton_iterations: 7
- parameter: 14.876392837465753
  frequency_hz: 14.8763928375
  initial_state: [-0.42161574396098467, -1.1682794195876005, 62.084423512997006, 200.8434019204546]
  metrics:
    stroke_amplitude_deg: 47.58927999382954
    mean_lift_N: 0.03399853065082942
    mean_lift_gf: 3.4668852922077793
    mean_drag_N: 0.02389887910616235
    lift_to_drag: 1.422599382163612
    lift_coefficient: 1.286942593013114
    aero_power_W: 0.14598427045211076
    damping_power_W: 0.0034400411298253137
    input_power_W: 0.14941322175710528
    rotation_amplitude_deg: 68.91283293745138
    alpha_midstroke_deg: 24.83716625703487
    flip_phase_deg: -26.40204868688356
    flip_duration: 0.26712500000000006
    floquet_multipliers:
    - [0.03315416848337699, 0.2799943218513324]
    - [0.03315416848337699, -0.2799943218513324]
    - [0.27283929201006035, 0.0]
    - [-3.81857312673445e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.42225132446892e-05}
  stable: true
  collocation_multipliers:
  - [0.03315416848337699, 0.2799943218513324]
  - [0.03315416848337699, -0.2799943218513324]
  - [0.27283929201006035, 0.0]
  - [-3.81857312673445e-07, 0.0]
  arclength: 12.556818844844493
  newton_iterations: 4
- parameter: 14.935885214963044
  frequency_hz: 14.935885215
  initial_state: [-0.4229367940461747, -1.1835753642249056, 62.00205071686367, 161.0657012280951]
  metrics:
    stroke_amplitude_deg: 46.99151589978241
    mean_lift_N: 0.03361676830637056
    mean_lift_gf: 3.4279563669928628
    mean_drag_N: 0.023838330919021433
    lift_to_drag: 1.410198072195842
    lift_coefficient: 1.2946956448614455
    aero_power_W: 0.14356636000673562
    damping_power_W: 0.003414738520588719
    input_power_W: 0.14693739328034203
    rotation_amplitude_deg: 68.88575676218456
    alpha_midstroke_deg: 24.86393993396438
    flip_phase_deg: -26.062925319838648
    flip_duration: 0.263625
    floquet_multipliers:
    - [0.024709707016504774, 0.2860817049965452]
    - [0.024709707016504774, -0.2860817049965452]
    - [0.26357208804938753, 0.0]
    - [-5.0540323466149345e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0002974412843905758}
  stable: true
  collocation_multipliers:
  - [0.024709707016504774, 0.2860817049965452]
  - [0.024709707016504774, -0.2860817049965452]
  - [0.26357208804938753, 0.0]
  - [-5.0540323466149345e-06, 0.0]
  arclength: 12.642680987571616
  newton_iterations: 4
- parameter: 15.0
  frequency_hz: 15.0
  initial_state: [-0.4249436478023056, -1.195433403350867, 62.152337773103845, 96.56657421033023]
  metrics:
    stroke_amplitude_deg: 46.42988034348669
    mean_lift_N: 0.03323755975516946
    mean_lift_gf: 3.3892878562169
    mean_drag_N: 0.023725996333951987
    lift_to_drag: 1.4008920547461432
    lift_coefficient: 1.3000619730478455
    aero_power_W: 0.1410589004726247
    damping_power_W: 0.0033924553252367004
    input_power_W: 0.14450524241047066
    rotation_amplitude_deg: 68.84527134409525
    alpha_midstroke_deg: 24.85433636562821
    flip_phase_deg: -25.80027048902809
    flip_duration: 0.26025
    floquet_multipliers:
    - [0.09980398291651607, 0.23497395168644183]
    - [0.09980398291651607, -0.23497395168644183]
    - [0.13996677531848958, 0.0]
    - [2.6513832597984667e-06, 0.0]
    stable: true
    periodicity_residual: 0.004065295657354848
  verification: {status: verified, energy_balance_error: 0.00037290420548337345}
  stable: true
  collocation_multipliers:
  - [0.2282679084176535, 0.2410487998139023]
  - [0.2282679084176535, -0.2410487998139023]
  - [-0.04768304056297917, 0.0]
  - [-1.7579329283240762e-05, 0.0]
  arclength: 12.740424492911348
  newton_iterations: 4
