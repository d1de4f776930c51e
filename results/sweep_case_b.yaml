format: thorax-ocp-result/1
name: sweep_case_b
status: {success: true, message: 'branch traced from 5 to 15: 258 points (235 unverified, 23 verified),
    11 folds', code: complete}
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
    solve_time_s: 0.048226160999547574
    start: harmonic balance + CVODES cycles
    mesh: adapted
    attempts: ['adapted (Newton): Newton_Converged (2 it)']
    total_time_s: 0.09969388900026388
  continuation:
    corrector: Newton (condensed collocation)
    time_s: 4.231070988000283
    jacobian_evaluations: 1491
    rejected_steps: 64
    event_mesh_renewals: 51
    folds_stepped_over: 1
    points: 258
    continuation_time_s: 4.231120030000056
    start_time_s: 0.1547363609997774
    start: harmonic balance + CVODES cycles
    verification_time_s: 5.22065767300046
    total_time_s: 9.606514064000294
    retraced_folds: []
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 0.2827104390007662
  wall_time_s: 9.899430331000076
  date: '2026-12-17T09:45:08Z'
sweep:
  parameter: frequency_hz
  key_path: model.excitation.frequency_hz
  points: 258
  special_points:
  - kind: fold
    parameter: 11.60741688589737
    frequency_hz: 11.6074168859
    between_points: [175, 176]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 69.30672991574353
    mean_lift_gf: 4.54447747696744
    aero_power_W: 0.17995006038800074
    collocation_multipliers:
    - [0.9998587943225281, 0.0]
    - [0.1817892008026817, 0.1645710742864423]
    - [0.1817892008026817, -0.1645710742864423]
    - [9.79983853459002e-10, 0.0]
    floquet_multipliers:
    - [0.9321829402580266, 0.0]
    - [0.17401199220717484, 0.16348660336721593]
    - [0.17401199220717484, -0.16348660336721593]
    - [1.1139058829017653e-09, 0.0]
    periodicity_residual: 0.008871049533279525
  - kind: fold
    parameter: 11.606550688905298
    frequency_hz: 11.6065506889
    between_points: [176, 177]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 69.32336356782037
    mean_lift_gf: 4.533049791652075
    aero_power_W: 0.17992168594672972
    collocation_multipliers:
    - [1.0000017067874083, 0.0]
    - [0.2117954785616346, 0.1317433343216505]
    - [0.2117954785616346, -0.1317433343216505]
    - [5.903687286285261e-10, 0.0]
    floquet_multipliers:
    - [1.1783457055451767, 0.0]
    - [0.2143948882269809, 0.1409143668226725]
    - [0.2143948882269809, -0.1409143668226725]
    - [8.001277474635577e-10, 0.0]
    periodicity_residual: 0.01052165606373439
  - kind: fold
    parameter: 11.935610868033836
    frequency_hz: 11.935610868
    between_points: [186, 187]
    located: true
    confirmed_by_cvodes: true
    stepped_over: true
    stroke_amplitude_deg: 60.99041680111546
    mean_lift_gf: 3.7625126347259936
    aero_power_W: 0.14102535888721143
    collocation_multipliers:
    - [1.0001666914438874, 0.0]
    - [0.10970790011049916, 0.12433739571989767]
    - [0.10970790011049916, -0.12433739571989767]
    - [9.579521195456799e-08, 0.0]
    floquet_multipliers:
    - [0.5670686566262377, 0.0]
    - [0.10039904915807002, 0.15468794633039357]
    - [0.10039904915807002, -0.15468794633039357]
    - [2.7277389390522252e-08, 0.0]
    periodicity_residual: 0.013961785766722908
  - kind: fold
    parameter: 12.146741774676078
    frequency_hz: 12.1467417747
    between_points: [190, 191]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 55.898137722742305
    mean_lift_gf: 3.2885500568713755
    aero_power_W: 0.11931655645407294
    collocation_multipliers:
    - [0.9999601286084203, 0.0]
    - [0.10787948206168804, 0.24952679870108282]
    - [0.10787948206168804, -0.24952679870108282]
    - [1.665607101482189e-08, 0.0]
    floquet_multipliers:
    - [1.0700918097798091, 0.0]
    - [0.1115821226420243, 0.2547179931657647]
    - [0.1115821226420243, -0.2547179931657647]
    - [2.5613987223994203e-08, 0.0]
    periodicity_residual: 0.003852867633680631
  - kind: fold
    parameter: 12.135517597045212
    frequency_hz: 12.135517597
    between_points: [194, 195]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 56.117952872923134
    mean_lift_gf: 3.26790043136091
    aero_power_W: 0.11980821967271384
    collocation_multipliers:
    - [1.0001087734963732, 0.0]
    - [0.23922450151135172, 0.20458607271503837]
    - [0.23922450151135172, -0.20458607271503837]
    - [1.667894032874495e-08, 0.0]
    floquet_multipliers:
    - [1.4130173976292764, 0.0]
    - [0.22029767841111586, 0.22538998148673772]
    - [0.22029767841111586, -0.22538998148673772]
    - [1.6916055620836003e-08, 0.0]
    periodicity_residual: 0.0035388541318513407
  - kind: fold
    parameter: 12.428737434771463
    frequency_hz: 12.4287374348
    between_points: [208, 209]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 49.84154080184289
    mean_lift_gf: 2.7709791008185287
    aero_power_W: 0.09652613904714441
    collocation_multipliers:
    - [0.9998775192218023, 0.0]
    - [0.06454267699165003, 0.27763131499228294]
    - [0.06454267699165003, -0.27763131499228294]
    - [1.1250563279521918e-07, 0.0]
    floquet_multipliers:
    - [0.9806441198326934, 0.0]
    - [0.06413460099646097, 0.27561710349658325]
    - [0.06413460099646097, -0.27561710349658325]
    - [1.318388931076877e-07, 0.0]
    periodicity_residual: 0.0015018237370577011
  - kind: fold
    parameter: 12.411919330764382
    frequency_hz: 12.4119193308
    between_points: [211, 212]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 50.15218650864913
    mean_lift_gf: 2.743947055433373
    aero_power_W: 0.09701377551025242
    collocation_multipliers:
    - [1.0000139768966, 0.0]
    - [0.24118349598731975, 0.2661241529981546]
    - [0.24118349598731975, -0.2661241529981546]
    - [7.941858658418165e-08, 0.0]
    floquet_multipliers:
    - [1.3449736573921705, 0.0]
    - [0.215028193292496, 0.27858065348357225]
    - [0.215028193292496, -0.27858065348357225]
    - [7.38714925793385e-08, 0.0]
    periodicity_residual: 0.0016545236345940834
  - kind: fold
    parameter: 12.88592988640065
    frequency_hz: 12.8859298864
    between_points: [222, 223]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 42.00455013237127
    mean_lift_gf: 2.1583284233169353
    aero_power_W: 0.07148817946226158
    collocation_multipliers:
    - [0.999999591778335, 0.0]
    - [-0.0063427447683475574, 0.3146758462589853]
    - [-0.0063427447683475574, -0.3146758462589853]
    - [8.241871369855738e-07, 0.0]
    floquet_multipliers:
    - [-0.006139171238518154, 0.31379554525600356]
    - [-0.006139171238518154, -0.31379554525600356]
    - [8.268282746262649e-07, 0.0]
    - [1.0043173271161148, 0.0]
    periodicity_residual: 0.0006602536100193267
  - kind: fold
    parameter: 12.856589360567547
    frequency_hz: 12.8565893606
    between_points: [226, 227]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 42.452996776432244
    mean_lift_gf: 2.123478331339321
    aero_power_W: 0.07189858086525214
    collocation_multipliers:
    - [1.0003077431667473, 0.0]
    - [0.202971495254322, 0.37178814947414246]
    - [0.202971495254322, -0.37178814947414246]
    - [5.978024466745337e-07, 0.0]
    floquet_multipliers:
    - [0.9136326510502617, 0.0]
    - [0.2127218053772364, 0.37548879478473557]
    - [0.2127218053772364, -0.37548879478473557]
    - [6.14329790327109e-07, 0.0]
    periodicity_residual: 0.00033445416889076084
  - kind: fold
    parameter: 13.914015626088581
    frequency_hz: 13.9140156261
    between_points: [240, 241]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 30.62511100615785
    mean_lift_gf: 1.3818750169548926
    aero_power_W: 0.04308266829654228
    collocation_multipliers:
    - [1.0000083251316956, 0.0]
    - [-0.16615164362142532, 0.33845394997070516]
    - [-0.16615164362142532, -0.33845394997070516]
    - [1.263095603623109e-05, 0.0]
    floquet_multipliers:
    - [1.0117560374073296, 0.0]
    - [-0.16629958899951972, 0.33907288729035856]
    - [-0.16629958899951972, -0.33907288729035856]
    - [1.243488171923525e-05, 0.0]
    periodicity_residual: 0.000838555155293213
  - kind: fold
    parameter: 13.843083492450429
    frequency_hz: 13.8430834925
    between_points: [243, 244]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 31.316455948026416
    mean_lift_gf: 1.3304025386686964
    aero_power_W: 0.043083308968206155
    collocation_multipliers:
    - [1.0000138360364674, 0.0]
    - [-0.00818747534173337, 0.5481765055661694]
    - [-0.00818747534173337, -0.5481765055661694]
    - [8.649355487710652e-06, 0.0]
    floquet_multipliers:
    - [1.1261146187338698, 0.0]
    - [-0.015992599690545204, 0.5414573043044555]
    - [-0.015992599690545204, -0.5414573043044555]
    - [8.03386130963643e-06, 0.0]
    periodicity_residual: 0.0006492074227099028
  peaks:
    stroke_amplitude: {value_deg: 92.25641155056404, parameter: 9.731241479513518, frequency_hz: 9.731241479513264,
      stable: true}
    mean_lift: {value_gf: 6.128691186635484, parameter: 10.436007284118197, frequency_hz: 10.436007284145404,
      stable: true}
  jumps: []
  hysteresis_band: null
orbits:
- parameter: 5.0
  frequency_hz: 5.0
  initial_state: [0.6875939016468001, -0.0890999177709686, 3.0024045744707553, 41.9858069566838]
  metrics:
    stroke_amplitude_deg: 39.765216700030415
    mean_lift_N: 0.0038173271734904114
    mean_lift_gf: 0.3892590409049381
    mean_drag_N: 0.004832714364433802
    lift_to_drag: 0.7898929846928058
    lift_coefficient: 1.8319990299094673
    aero_power_W: 0.008048822804958108
    damping_power_W: 0.00010806698157229624
    input_power_W: 0.008156889786545603
    rotation_amplitude_deg: 47.34218954829123
    alpha_midstroke_deg: 43.96774288154076
    flip_phase_deg: 4.057244829672135
    flip_duration: 0.23475000000000004
    floquet_multipliers:
    - [0.26574364886348656, 0.0]
    - [0.15804719309806786, 0.0]
    - [8.709928762036771e-05, 0.00010301395208856089]
    - [8.709928762036771e-05, -0.00010301395208856089]
    stable: true
    periodicity_residual: 1.6178791979467384e-08
  verification: {status: verified, energy_balance_error: 1.8633921585226917e-12}
  stable: true
  collocation_multipliers:
  - [0.265630095099885, 0.0]
  - [0.15804648368247914, 0.0]
  - [8.715410175146135e-05, 0.00010294771707875155]
  - [8.715410175146135e-05, -0.00010294771707875155]
  arclength: 0.0
  newton_iterations: 1
- parameter: 5.043439859460745
  frequency_hz: 5.04343985946
  initial_state: [0.691539163933825, -0.10310856344675579, 3.110924768615323, 42.618255402952364]
  metrics:
    stroke_amplitude_deg: 40.00653995849643
    mean_lift_N: 0.003939477915664712
    mean_lift_gf: 0.4017149501271802
    mean_drag_N: 0.004894269839792421
    lift_to_drag: 0.8049163704941523
    lift_coefficient: 1.8358431104840884
    aero_power_W: 0.008254956462477118
    damping_power_W: 0.00011296202818454407
    input_power_W: 0.008367918490677377
    rotation_amplitude_deg: 47.80116053595629
    alpha_midstroke_deg: 43.535086851492196
    flip_phase_deg: 3.6210807160933496
    flip_duration: 0.2315
    floquet_multipliers:
    - [0.27788741632548386, 0.0]
    - [0.1693549649584776, 0.0]
    - [8.391163081916453e-05, 9.70476306031483e-05]
    - [8.391163081916453e-05, -9.70476306031483e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8780296198583863e-12}
  stable: true
  collocation_multipliers:
  - [0.27788741632548386, 0.0]
  - [0.1693549649584776, 0.0]
  - [8.391163081916453e-05, 9.70476306031483e-05]
  - [8.391163081916453e-05, -9.70476306031483e-05]
  arclength: 0.05
  newton_iterations: 2
- parameter: 5.1131274228386525
  frequency_hz: 5.11312742284
  initial_state: [0.6979802350999714, -0.12550825940462115, 3.290304296824802, 43.5840611823005]
  metrics:
    stroke_amplitude_deg: 40.40113147668888
    mean_lift_N: 0.004139704273622841
    mean_lift_gf: 0.4221323564747228
    mean_drag_N: 0.004990509826657683
    lift_to_drag: 0.8295153035286865
    lift_coefficient: 1.840439734448214
    aero_power_W: 0.008589847408813137
    damping_power_W: 0.00012113813056287275
    input_power_W: 0.00871098553939277
    rotation_amplitude_deg: 48.54420356849286
    alpha_midstroke_deg: 42.80039528175468
    flip_phase_deg: 2.9470028519651295
    flip_duration: 0.22775
    floquet_multipliers:
    - [0.23661857167099531, 0.009139376340233147]
    - [0.23661857167099531, -0.009139376340233147]
    - [7.86667950192629e-05, 8.908784375401958e-05]
    - [7.86667950192629e-05, -8.908784375401958e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9239190776128846e-12}
  stable: true
  collocation_multipliers:
  - [0.23661857167099531, 0.009139376340233147]
  - [0.23661857167099531, -0.009139376340233147]
  - [7.86667950192629e-05, 8.908784375401958e-05]
  - [7.86667950192629e-05, -8.908784375401958e-05]
  arclength: 0.13
  newton_iterations: 2
- parameter: 5.225089119793368
  frequency_hz: 5.22508911979
  initial_state: [0.7086684157764054, -0.16121945460767434, 3.5902793315725057, 45.02684669173859]
  metrics:
    stroke_amplitude_deg: 41.056761798431545
    mean_lift_N: 0.0044722885917644105
    mean_lift_gf: 0.45604651861383966
    mean_drag_N: 0.00513854731968533
    lift_to_drag: 0.8703410348351683
    lift_coefficient: 1.8436802397645284
    aero_power_W: 0.009138349423020473
    damping_power_W: 0.00013515436948713022
    input_power_W: 0.009273503792526077
    rotation_amplitude_deg: 49.75529750469717
    alpha_midstroke_deg: 41.61587778907158
    flip_phase_deg: 1.9213155434000995
    flip_duration: 0.22400000000000003
    floquet_multipliers:
    - [0.23968361886121434, 0.12418504672885626]
    - [0.23968361886121434, -0.12418504672885626]
    - [7.021658462087357e-05, 7.9244655948907e-05]
    - [7.021658462087357e-05, -7.9244655948907e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9920358069760298e-12}
  stable: true
  collocation_multipliers:
  - [0.23968361886121434, 0.12418504672885626]
  - [0.23968361886121434, -0.12418504672885626]
  - [7.021658462087357e-05, 7.9244655948907e-05]
  - [7.021658462087357e-05, -7.9244655948907e-05]
  arclength: 0.258
  newton_iterations: 2
- parameter: 5.405349090023015
  frequency_hz: 5.40534909002
  initial_state: [0.726974164906296, -0.21778438943501904, 4.097905140206773, 47.12749839132277]
  metrics:
    stroke_amplitude_deg: 42.17915035708017
    mean_lift_N: 0.005035595182628243
    mean_lift_gf: 0.513487804971957
    mean_drag_N: 0.005359331715388457
    lift_to_drag: 0.9395938617065526
    lift_coefficient: 1.8378930363685047
    aero_power_W: 0.01004709385064783
    damping_power_W: 0.00016019983229359678
    input_power_W: 0.01020729368296332
    rotation_amplitude_deg: 51.74821923358214
    alpha_midstroke_deg: 39.6594583437777
    flip_phase_deg: 0.38981584857192025
    flip_duration: 0.22025
    floquet_multipliers:
    - [0.19253454183942303, 0.263407465897884]
    - [0.19253454183942303, -0.263407465897884]
    - [5.6568826429663484e-05, 6.934056590440367e-05]
    - [5.6568826429663484e-05, -6.934056590440367e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.1449181482427613e-12}
  stable: true
  collocation_multipliers:
  - [0.19253454183942303, 0.263407465897884]
  - [0.19253454183942303, -0.263407465897884]
  - [5.6568826429663484e-05, 6.934056590440367e-05]
  - [5.6568826429663484e-05, -6.934056590440367e-05]
  arclength: 0.4628000000000001
  newton_iterations: 2
- parameter: 5.696283598211487
  frequency_hz: 5.69628359821
  initial_state: [0.7603286891756095, -0.30633979892093777, 4.965709446926943, 50.1298283353578]
  metrics:
    stroke_amplitude_deg: 44.2132773960054
    mean_lift_N: 0.006016324000490804
    mean_lift_gf: 0.6134943125828702
    mean_drag_N: 0.005668085239868496
    lift_to_drag: 1.0614385186328614
    lift_coefficient: 1.7995137244130994
    aero_power_W: 0.011575456572859442
    damping_power_W: 0.00020798496270919465
    input_power_W: 0.011783441535588773
    rotation_amplitude_deg: 56.310810570508714
    alpha_midstroke_deg: 36.39014948875393
    flip_phase_deg: -1.850682868164281
    flip_duration: 0.22725
    floquet_multipliers:
    - [-0.010583535388496004, 0.4215414766905689]
    - [-0.010583535388496004, -0.4215414766905689]
    - [3.4038476103985604e-05, 6.088474028698845e-05]
    - [3.4038476103985604e-05, -6.088474028698845e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7089207939732901e-12}
  stable: true
  collocation_multipliers:
  - [-0.010583535388496004, 0.4215414766905689]
  - [-0.010583535388496004, -0.4215414766905689]
  - [3.4038476103985604e-05, 6.088474028698845e-05]
  - [3.4038476103985604e-05, -6.088474028698845e-05]
  arclength: 0.7904800000000003
  newton_iterations: 2
- parameter: 6.144501369611899
  frequency_hz: 6.14450136961
  initial_state: [0.825032681668593, -0.43666839800871265, 6.399186284506464, 54.264943350073985]
  metrics:
    stroke_amplitude_deg: 48.105916852951914
    mean_lift_N: 0.007702314410504091
    mean_lift_gf: 0.7854174881844556
    mean_drag_N: 0.00602815688984632
    lift_to_drag: 1.277722951019686
    lift_coefficient: 1.6724900028284597
    aero_power_W: 0.014077250552358972
    damping_power_W: 0.00030369744248985467
    input_power_W: 0.014380947994900202
    rotation_amplitude_deg: 63.96278659504024
    alpha_midstroke_deg: 31.233066396886016
    flip_phase_deg: -4.914405493711231
    flip_duration: 0.24425
    floquet_multipliers:
    - [-0.43798433500022377, 0.3354631057691802]
    - [-0.43798433500022377, -0.3354631057691802]
    - [-1.8661817977772813e-05, 4.50370358037408e-05]
    - [-1.8661817977772813e-05, -4.50370358037408e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.5724368366857028e-12}
  stable: true
  collocation_multipliers:
  - [-0.43798433500022377, 0.3354631057691802]
  - [-0.43798433500022377, -0.3354631057691802]
  - [-1.8661817977772813e-05, 4.50370358037408e-05]
  - [-1.8661817977772813e-05, -4.50370358037408e-05]
  arclength: 1.2904800000000003
  newton_iterations: 3
- parameter: 6.200115584556117
  frequency_hz: 6.20011558456
  initial_state: [0.8348948946824837, -0.4538299243938252, 6.623622872888758, 54.69888979135847]
  metrics:
    stroke_amplitude_deg: 48.70155213369947
    mean_lift_N: 0.00794050377298306
    mean_lift_gf: 0.8097060436523236
    mean_drag_N: 0.006084901576326759
    lift_to_drag: 1.3049518835071219
    lift_coefficient: 1.6522488218516305
    aero_power_W: 0.014457244811048353
    damping_power_W: 0.00031878780077408204
    input_power_W: 0.014776032613368342
    rotation_amplitude_deg: 64.8858641180774
    alpha_midstroke_deg: 30.563672805188357
    flip_phase_deg: -5.274425304417702
    flip_duration: 0.24525000000000002
    floquet_multipliers:
    - [-0.2981067375456836, 0.07360434385553856]
    - [-0.2981067375456836, -0.07360434385553856]
    - [0.0017246474913068049, 0.0]
    - [4.1295941652274226e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0462261150971745e-10}
  stable: true
  collocation_multipliers:
  - [-0.2981067375456836, 0.07360434385553856]
  - [-0.2981067375456836, -0.07360434385553856]
  - [0.0017246474913068049, 0.0]
  - [4.1295941652274226e-06, 0.0]
  arclength: 1.3529800000000003
  newton_iterations: 3
- parameter: 6.206426758888851
  frequency_hz: 6.20642675889
  initial_state: [0.8366639818181686, -0.45790186943090816, 6.705664084770754, 54.66823492721799]
  metrics:
    stroke_amplitude_deg: 48.8189592772887
    mean_lift_N: 0.007988838879693662
    mean_lift_gf: 0.8146348528492056
    mean_drag_N: 0.006124124427483371
    lift_to_drag: 1.3044867024324278
    lift_coefficient: 1.6509576397211891
    aero_power_W: 0.014585695740869497
    damping_power_W: 0.00032214070202974375
    input_power_W: 0.014907836883729948
    rotation_amplitude_deg: 65.00783794651495
    alpha_midstroke_deg: 30.386609528512636
    flip_phase_deg: -5.32549666939071
    flip_duration: 0.24450000000000002
    floquet_multipliers:
    - [0.04606214019408149, 0.11104479629771953]
    - [0.04606214019408149, -0.11104479629771953]
    - [0.1124402425385641, 0.0]
    - [3.9601221063007317e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9570400477094234e-08}
  stable: true
  collocation_multipliers:
  - [0.04606214019408149, 0.11104479629771953]
  - [0.04606214019408149, -0.11104479629771953]
  - [0.1124402425385641, 0.0]
  - [3.9601221063007317e-07, 0.0]
  arclength: 1.3732925000000002
  newton_iterations: 8
- parameter: 6.208141146784447
  frequency_hz: 6.20814114678
  initial_state: [0.837350688852042, -0.45961054934398, 6.743660985104533, 54.63755610340251]
  metrics:
    stroke_amplitude_deg: 48.86610051982572
    mean_lift_N: 0.008008103103360467
    mean_lift_gf: 0.8165992569695529
    mean_drag_N: 0.0061445051172027065
    lift_to_drag: 1.303295049904062
    lift_coefficient: 1.6508351004087096
    aero_power_W: 0.01464531741740982
    damping_power_W: 0.0003235595342761929
    input_power_W: 0.014968876032760559
    rotation_amplitude_deg: 65.03722839329411
    alpha_midstroke_deg: 30.29410855525262
    flip_phase_deg: -5.3432160307136165
    flip_duration: 0.24400000000000002
    floquet_multipliers:
    - [0.020693128160980387, 0.12349992504892303]
    - [0.020693128160980387, -0.12349992504892303]
    - [0.09162736512611566, 0.0]
    - [4.3685290812549975e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.138907503461927e-08}
  stable: true
  collocation_multipliers:
  - [0.020693128160980387, 0.12349992504892303]
  - [0.020693128160980387, -0.12349992504892303]
  - [0.09162736512611566, 0.0]
  - [4.3685290812549975e-07, 0.0]
  arclength: 1.3854800000000003
  newton_iterations: 4
- parameter: 6.210873762532787
  frequency_hz: 6.21087376253
  initial_state: [0.8383334880356555, -0.46189367984238655, 6.792463185712384, 54.60466769808477]
  metrics:
    stroke_amplitude_deg: 48.93222387763509
    mean_lift_N: 0.00803457608641732
    mean_lift_gf: 0.8192987499724492
    mean_drag_N: 0.006170460168395314
    lift_to_drag: 1.302103225229438
    lift_coefficient: 1.6503658422504417
    aero_power_W: 0.01472328436475278
    damping_power_W: 0.00032551853737334716
    input_power_W: 0.0150488201087175
    rotation_amplitude_deg: 65.06771785393144
    alpha_midstroke_deg: 30.163955259115358
    flip_phase_deg: -5.3697991256820385
    flip_duration: 0.24325000000000002
    floquet_multipliers:
    - [-0.0524481845303085, 0.12796653857267]
    - [-0.0524481845303085, -0.12796653857267]
    - [0.053665425467191004, 0.0]
    - [5.85976518331524e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1433847469954764e-06}
  stable: true
  collocation_multipliers:
  - [-0.0524481845303085, 0.12796653857267]
  - [-0.0524481845303085, -0.12796653857267]
  - [0.053665425467191004, 0.0]
  - [5.85976518331524e-07, 0.0]
  arclength: 1.4013237500000002
  newton_iterations: 2
- parameter: 6.21671674574309
  frequency_hz: 6.21671674574
  initial_state: [0.8401717472684809, -0.4658272041273601, 6.871721659158006, 54.56820326138464]
  metrics:
    stroke_amplitude_deg: 49.0528681343099
    mean_lift_N: 0.008081976910121122
    mean_lift_gf: 0.8241322888163768
    mean_drag_N: 0.006211546926859608
    lift_to_drag: 1.3011214445106274
    lift_coefficient: 1.6488426214092766
    aero_power_W: 0.014852885580668069
    damping_power_W: 0.00032902329243004606
    input_power_W: 0.015181927448472464
    rotation_amplitude_deg: 65.11016825154837
    alpha_midstroke_deg: 29.894574042172124
    flip_phase_deg: -5.422376410002555
    flip_duration: 0.242
    floquet_multipliers:
    - [-0.15309335775077726, 0.10173950323937371]
    - [-0.15309335775077726, -0.10173950323937371]
    - [0.018071815527040267, 0.0]
    - [9.696941396465996e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2235188457921802e-06}
  stable: true
  collocation_multipliers:
  - [-0.15309335775077726, 0.10173950323937371]
  - [-0.15309335775077726, -0.10173950323937371]
  - [0.018071815527040267, 0.0]
  - [9.696941396465996e-07, 0.0]
  arclength: 1.4266737500000002
  newton_iterations: 5
- parameter: 6.224564036882642
  frequency_hz: 6.22456403688
  initial_state: [0.8423934487510092, -0.4702435519640779, 6.955411521036194, 54.54914320077737]
  metrics:
    stroke_amplitude_deg: 49.195654538279406
    mean_lift_N: 0.008137256818136925
    mean_lift_gf: 0.8297692706619412
    mean_drag_N: 0.00625342577896203
    lift_to_drag: 1.301247844903275
    lift_coefficient: 1.646338859860629
    aero_power_W: 0.014992997508299147
    damping_power_W: 0.0003330837250411132
    input_power_W: 0.015326140498674581
    rotation_amplitude_deg: 65.14946420830924
    alpha_midstroke_deg: 29.56819293421595
    flip_phase_deg: -5.488749008140266
    flip_duration: 0.24075000000000002
    floquet_multipliers:
    - [-0.22300521767728726, 0.07296465429780148]
    - [-0.22300521767728726, -0.07296465429780148]
    - [0.007144120402497215, 0.0]
    - [1.416786564198394e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.866944474779027e-06}
  stable: true
  collocation_multipliers:
  - [-0.22300521767728726, 0.07296465429780148]
  - [-0.22300521767728726, -0.07296465429780148]
  - [0.007144120402497215, 0.0]
  - [1.416786564198394e-06, 0.0]
  arclength: 1.4596287500000003
  newton_iterations: 2
- parameter: 6.241563035792606
  frequency_hz: 6.24156303579
  initial_state: [0.8468491957426788, -0.4785798762910207, 7.104806054957017, 54.54559348624226]
  metrics:
    stroke_amplitude_deg: 49.47741219543324
    mean_lift_N: 0.00824526078494805
    mean_lift_gf: 0.8407826102642646
    mean_drag_N: 0.006324926450741664
    lift_to_drag: 1.3036137019397602
    lift_coefficient: 1.640273588450401
    aero_power_W: 0.015248746682042286
    damping_power_W: 0.0003409495184634807
    input_power_W: 0.01558984224676711
    rotation_amplitude_deg: 65.21109569111623
    alpha_midstroke_deg: 28.936580496569235
    flip_phase_deg: -5.626137059846219
    flip_duration: 0.23825000000000002
    floquet_multipliers:
    - [-0.2987498208716527, 0.04029479315929571]
    - [-0.2987498208716527, -0.04029479315929571]
    - [0.002247033999240295, 0.0]
    - [2.1761488292362263e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.36803971658991e-06}
  stable: true
  collocation_multipliers:
  - [-0.2987498208716527, 0.04029479315929571]
  - [-0.2987498208716527, -0.04029479315929571]
  - [0.002247033999240295, 0.0]
  - [2.1761488292362263e-06, 0.0]
  arclength: 1.5123567500000004
  newton_iterations: 2
- parameter: 6.278682726518769
  frequency_hz: 6.27868272652
  initial_state: [0.8559251196581519, -0.4947533709567802, 7.379950459522825, 54.56970620403369]
  metrics:
    stroke_amplitude_deg: 50.04410400050023
    mean_lift_N: 0.008462096436251192
    mean_lift_gf: 0.8628936931828088
    mean_drag_N: 0.006448233339769022
    lift_to_drag: 1.3123123792778733
    lift_coefficient: 1.6261014226701271
    aero_power_W: 0.01573088869501417
    damping_power_W: 0.00035643727660686445
    input_power_W: 0.016087628420620996
    rotation_amplitude_deg: 65.30875563958551
    alpha_midstroke_deg: 27.71190416288893
    flip_phase_deg: -5.914578804532374
    flip_duration: 0.23425
    floquet_multipliers:
    - [-0.36315139762921, 0.014832326789893263]
    - [-0.36315139762921, -0.014832326789893263]
    - [0.0005689949182527313, 0.0]
    - [5.31561899448541e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8800098563579895e-05}
  stable: true
  collocation_multipliers:
  - [-0.36315139762921, 0.014832326789893263]
  - [-0.36315139762921, -0.014832326789893263]
  - [0.0005689949182527313, 0.0]
  - [5.31561899448541e-06, 0.0]
  arclength: 1.5967215500000003
  newton_iterations: 2
- parameter: 6.315375724489021
  frequency_hz: 6.31537572449
  initial_state: [0.8640095713354884, -0.5105610029196416, 7.648300066700055, 54.42778255241296]
  metrics:
    stroke_amplitude_deg: 50.55539465829317
    mean_lift_N: 0.008669877393806173
    mean_lift_gf: 0.884081454299498
    mean_drag_N: 0.0065612072361310924
    lift_to_drag: 1.3213844772442347
    lift_coefficient: 1.6135860483772193
    aero_power_W: 0.01620109396245982
    damping_power_W: 0.00037009258291623875
    input_power_W: 0.01657161197155492
    rotation_amplitude_deg: 65.38270483699327
    alpha_midstroke_deg: 26.60452888467046
    flip_phase_deg: -6.2034376826572455
    flip_duration: 0.23275
    floquet_multipliers:
    - [-0.3069798400058118, 0.046108083551548586]
    - [-0.3069798400058118, -0.046108083551548586]
    - [-4.707423082842681e-05, 3.3583028994945544e-05]
    - [-4.707423082842681e-05, -3.3583028994945544e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5671985295781818e-05}
  stable: true
  collocation_multipliers:
  - [-0.3069798400058118, 0.046108083551548586]
  - [-0.3069798400058118, -0.046108083551548586]
  - [-4.707423082842681e-05, 3.3583028994945544e-05]
  - [-4.707423082842681e-05, -3.3583028994945544e-05]
  arclength: 1.6642133900000002
  newton_iterations: 3
- parameter: 6.326848484168482
  frequency_hz: 6.32684848417
  initial_state: [0.8657175190507598, -0.5170771592490255, 7.763108208581124, 54.168156123634596]
  metrics:
    stroke_amplitude_deg: 50.67889625736396
    mean_lift_N: 0.008737956176193731
    mean_lift_gf: 0.891023558115537
    mean_drag_N: 0.006608313780025289
    lift_to_drag: 1.3222671421271845
    lift_coefficient: 1.6124760386762844
    aero_power_W: 0.01639045922770484
    damping_power_W: 0.0003733734031643079
    input_power_W: 0.01676429167264513
    rotation_amplitude_deg: 65.40335806937405
    alpha_midstroke_deg: 26.27938620619187
    flip_phase_deg: -6.314787998231882
    flip_duration: 0.23425
    floquet_multipliers:
    - [-0.1290044007233176, 0.11343025066235388]
    - [-0.1290044007233176, -0.11343025066235388]
    - [0.005654522095246269, 0.0]
    - [2.329867035280802e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7382115805800906e-05}
  stable: true
  collocation_multipliers:
  - [-0.1290044007233176, 0.11343025066235388]
  - [-0.1290044007233176, -0.11343025066235388]
  - [0.005654522095246269, 0.0]
  - [2.329867035280802e-06, 0.0]
  arclength: 1.6861482380000001
  newton_iterations: 4
- parameter: 6.337804720147144
  frequency_hz: 6.33780472015
  initial_state: [0.8666476146758773, -0.5261430721415551, 7.9165948679142275, 53.77599830081696]
  metrics:
    stroke_amplitude_deg: 50.77060338344904
    mean_lift_N: 0.008809904465192774
    mean_lift_gf: 0.8983602417943716
    mean_drag_N: 0.006669418921514319
    lift_to_drag: 1.3209403351128
    lift_coefficient: 1.6142894676345816
    aero_power_W: 0.016625030443275547
    damping_power_W: 0.000376242379900337
    input_power_W: 0.017001765071779598
    rotation_amplitude_deg: 65.42276711867994
    alpha_midstroke_deg: 25.97428655875752
    flip_phase_deg: -6.454409586524572
    flip_duration: 0.2375
    floquet_multipliers:
    - [-0.10517010210315515, 0.10516784576642667]
    - [-0.10517010210315515, -0.10516784576642667]
    - [0.01948202672916644, 0.0]
    - [8.844734560780988e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.895279411495091e-05}
  stable: true
  collocation_multipliers:
  - [-0.10517010210315515, 0.10516784576642667]
  - [-0.10517010210315515, -0.10516784576642667]
  - [0.01948202672916644, 0.0]
  - [8.844734560780988e-07, 0.0]
  arclength: 1.7146635404000001
  newton_iterations: 5
- parameter: 6.35312935335431
  frequency_hz: 6.35312935335
  initial_state: [0.8685964544161792, -0.5390518426089184, 8.126104105911159, 53.46376553024984]
  metrics:
    stroke_amplitude_deg: 50.933298899878636
    mean_lift_N: 0.008913860688445262
    mean_lift_gf: 0.908960826423423
    mean_drag_N: 0.006749889935499456
    lift_to_drag: 1.3205934872456084
    lift_coefficient: 1.615099958142649
    aero_power_W: 0.016937734773179152
    damping_power_W: 0.00038172080795901956
    input_power_W: 0.01732000032242658
    rotation_amplitude_deg: 65.45110620897267
    alpha_midstroke_deg: 25.5238708259649
    flip_phase_deg: -6.641487946632557
    flip_duration: 0.24025000000000002
    floquet_multipliers:
    - [-0.19182328072975596, 0.04822229540388279]
    - [-0.19182328072975596, -0.04822229540388279]
    - [0.0057915484579820166, 0.0]
    - [1.5267023252641684e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.1451574957741805e-05}
  stable: true
  collocation_multipliers:
  - [-0.19182328072975596, 0.04822229540388279]
  - [-0.19182328072975596, -0.04822229540388279]
  - [0.0057915484579820166, 0.0]
  - [1.5267023252641684e-06, 0.0]
  arclength: 1.75173343352
  newton_iterations: 8
- parameter: 6.361281699034584
  frequency_hz: 6.36128169903
  initial_state: [0.8698886223868756, -0.5454742446146716, 8.230141732192811, 53.37466238781769]
  metrics:
    stroke_amplitude_deg: 51.03185528098574
    mean_lift_N: 0.008969228009192778
    mean_lift_gf: 0.9146067218869621
    mean_drag_N: 0.006789037500413688
    lift_to_drag: 1.3211339617208242
    lift_coefficient: 1.6147141998086163
    aero_power_W: 0.017093068333165456
    damping_power_W: 0.00038500987415881013
    input_power_W: 0.017478644714886523
    rotation_amplitude_deg: 65.46672505463773
    alpha_midstroke_deg: 25.306021535296637
    flip_phase_deg: -6.731803497537342
    flip_duration: 0.24075000000000002
    floquet_multipliers:
    - [-0.21730780074228262, 0.02660166576393696]
    - [-0.21730780074228262, -0.02660166576393696]
    - [0.0034874583546038985, 0.0]
    - [2.100315820123956e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.241141241196536e-05}
  stable: true
  collocation_multipliers:
  - [-0.21730780074228262, 0.02660166576393696]
  - [-0.21730780074228262, -0.02660166576393696]
  - [0.0034874583546038985, 0.0]
  - [2.100315820123956e-06, 0.0]
  arclength: 1.7739753693920002
  newton_iterations: 4
- parameter: 6.372606960774518
  frequency_hz: 6.37260696077
  initial_state: [0.871857142328189, -0.5541757157273283, 8.37328755842437, 53.29138925840249]
  metrics:
    stroke_amplitude_deg: 51.178252761667345
    mean_lift_N: 0.009047352343493615
    mean_lift_gf: 0.9225731869184294
    mean_drag_N: 0.006842794362311201
    lift_to_drag: 1.3221721806115783
    lift_coefficient: 1.6137226627126051
    aero_power_W: 0.017307610727510907
    damping_power_W: 0.00038993153822988453
    input_power_W: 0.017697488807801566
    rotation_amplitude_deg: 65.48753210034037
    alpha_midstroke_deg: 25.09799948401843
    flip_phase_deg: -6.850616285816576
    flip_duration: 0.24025000000000002
    floquet_multipliers:
    - [-0.24283164115098327, 0.003164758126911327]
    - [-0.24283164115098327, -0.003164758126911327]
    - [0.0019014446606393334, 0.0]
    - [2.784831398502424e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.020651110776714e-06}
  stable: true
  collocation_multipliers:
  - [-0.24283164115098327, 0.003164758126911327]
  - [-0.24283164115098327, -0.003164758126911327]
  - [0.0019014446606393334, 0.0]
  - [2.784831398502424e-06, 0.0]
  arclength: 1.8028898860256002
  newton_iterations: 6
- parameter: 6.384718927657537
  frequency_hz: 6.38471892766
  initial_state: [0.8741191534553597, -0.5628023463264644, 8.516512348804438, 53.25271510053282]
  metrics:
    stroke_amplitude_deg: 51.340670670553244
    mean_lift_N: 0.009129801055506575
    mean_lift_gf: 0.9309806157563056
    mean_drag_N: 0.006895339546843273
    lift_to_drag: 1.3240538763150904
    lift_coefficient: 1.612008188445325
    aero_power_W: 0.017523114732947855
    damping_power_W: 0.0003952289388525144
    input_power_W: 0.01791828927003581
    rotation_amplitude_deg: 65.50892745545475
    alpha_midstroke_deg: 25.048696374017585
    flip_phase_deg: -6.966931701933077
    flip_duration: 0.23900000000000002
    floquet_multipliers:
    - [-0.2616212296295931, 0.016942094249728618]
    - [-0.2616212296295931, -0.016942094249728618]
    - [0.0011324611846212824, 0.0]
    - [3.879522588107067e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.0361025954529947e-06}
  stable: true
  collocation_multipliers:
  - [-0.2616212296295931, 0.016942094249728618]
  - [-0.2616212296295931, -0.016942094249728618]
  - [0.0011324611846212824, 0.0]
  - [3.879522588107067e-06, 0.0]
  arclength: 1.8318044026592002
  newton_iterations: 2
- parameter: 6.4058588482412775
  frequency_hz: 6.40585884824
  initial_state: [0.8783370917339919, -0.5769183377629504, 8.757245704008366, 53.24697196808596]
  metrics:
    stroke_amplitude_deg: 51.63665962285138
    mean_lift_N: 0.00927410123499043
    mean_lift_gf: 0.9456951390118369
    mean_drag_N: 0.0069822250529175045
    lift_to_drag: 1.3282443869544525
    lift_coefficient: 1.6081012658606284
    aero_power_W: 0.01788778769502959
    damping_power_W: 0.0004047159034950012
    input_power_W: 0.018292446003629788
    rotation_amplitude_deg: 65.54624960391622
    alpha_midstroke_deg: 25.005617795655862
    flip_phase_deg: -7.152364310829601
    flip_duration: 0.23550000000000001
    floquet_multipliers:
    - [-0.28650630451784875, 0.045215136729783466]
    - [-0.28650630451784875, -0.045215136729783466]
    - [0.0004995519802565643, 0.0]
    - [6.656746277448221e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.148561695552809e-06}
  stable: true
  collocation_multipliers:
  - [-0.28650630451784875, 0.045215136729783466]
  - [-0.28650630451784875, -0.045215136729783466]
  - [0.0004995519802565643, 0.0]
  - [6.656746277448221e-06, 0.0]
  arclength: 1.8780676292729601
  newton_iterations: 2
- parameter: 6.443645991116881
  frequency_hz: 6.44364599112
  initial_state: [0.8864675620014348, -0.5997709354310133, 9.168293400205696, 53.33652232875721]
  metrics:
    stroke_amplitude_deg: 52.19354924749934
    mean_lift_N: 0.009533793845734379
    mean_lift_gf: 0.9721764155684539
    mean_drag_N: 0.007126982680585531
    lift_to_drag: 1.3377040850267805
    lift_coefficient: 1.5991209812247358
    aero_power_W: 0.01851846882726727
    damping_power_W: 0.0004220479489446166
    input_power_W: 0.018940449842500106
    rotation_amplitude_deg: 65.60743475625848
    alpha_midstroke_deg: 24.98261199158566
    flip_phase_deg: -7.441608646791091
    flip_duration: 0.226
    floquet_multipliers:
    - [-0.31577966672803615, 0.08591583968557938]
    - [-0.31577966672803615, -0.08591583968557938]
    - [0.00011438710836763479, 0.0]
    - [1.9911394954438864e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.5339029608881533e-06}
  stable: true
  collocation_multipliers:
  - [-0.31577966672803615, 0.08591583968557938]
  - [-0.31577966672803615, -0.08591583968557938]
  - [0.00011438710836763479, 0.0]
  - [1.9911394954438864e-05, 0.0]
  arclength: 1.952088791854976
  newton_iterations: 2
- parameter: 6.512534465369707
  frequency_hz: 6.51253446537
  initial_state: [0.9025882668133607, -0.6355958665062676, 9.88207023287626, 53.57987220201246]
  metrics:
    stroke_amplitude_deg: 53.271743115285055
    mean_lift_N: 0.010013989885028069
    mean_lift_gf: 1.0211427842360101
    mean_drag_N: 0.007369239678058484
    lift_to_drag: 1.35889051279526
    lift_coefficient: 1.5784318473308965
    aero_power_W: 0.01963971028008617
    damping_power_W: 0.00045398811810602204
    input_power_W: 0.020093610416137997
    rotation_amplitude_deg: 65.71068077557715
    alpha_midstroke_deg: 24.910807451721116
    flip_phase_deg: -7.876026525496974
    flip_duration: 0.21075
    floquet_multipliers:
    - [-0.3466711653663792, 0.14469095004591043]
    - [-0.3466711653663792, -0.14469095004591043]
    - [-3.7251635341847006e-06, 3.656024653669268e-05]
    - [-3.7251635341847006e-06, -3.656024653669268e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.378608541408926e-06}
  stable: true
  collocation_multipliers:
  - [-0.3466711653663792, 0.14469095004591043]
  - [-0.3466711653663792, -0.14469095004591043]
  - [-3.7251635341847006e-06, 3.656024653669268e-05]
  - [-3.7251635341847006e-06, -3.656024653669268e-05]
  arclength: 2.070522651986202
  newton_iterations: 2
- parameter: 6.573636820967318
  frequency_hz: 6.57363682097
  initial_state: [0.9177990521618491, -0.6625255124125079, 10.496610997676111, 53.68988362313032]
  metrics:
    stroke_amplitude_deg: 54.27442799111365
    mean_lift_N: 0.010448206686913894
    mean_lift_gf: 1.0654205755190502
    mean_drag_N: 0.0075715638237770205
    lift_to_drag: 1.3799271762199687
    lift_coefficient: 1.557228714033902
    aero_power_W: 0.020635996251757244
    damping_power_W: 0.0004820266523185883
    input_power_W: 0.021117917516253998
    rotation_amplitude_deg: 65.79456953071734
    alpha_midstroke_deg: 24.88899087885109
    flip_phase_deg: -8.196913114270682
    flip_duration: 0.2015
    floquet_multipliers:
    - [-0.3571364830997213, 0.18302872135388115]
    - [-0.3571364830997213, -0.18302872135388115]
    - [-1.8515650390209145e-05, 2.5023703751400956e-05]
    - [-1.8515650390209145e-05, -2.5023703751400956e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.990445755509518e-06}
  stable: true
  collocation_multipliers:
  - [-0.3571364830997213, 0.18302872135388115]
  - [-0.3571364830997213, -0.18302872135388115]
  - [-1.8515650390209145e-05, 2.5023703751400956e-05]
  - [-1.8515650390209145e-05, -2.5023703751400956e-05]
  arclength: 2.1652697400911824
  newton_iterations: 2
- parameter: 6.629871939876553
  frequency_hz: 6.62987193988
  initial_state: [0.9299356469292243, -0.6799094656158596, 11.058416132603522, 52.83947282964045]
  metrics:
    stroke_amplitude_deg: 55.10026301096981
    mean_lift_N: 0.010849905749854068
    mean_lift_gf: 1.106382480240864
    mean_drag_N: 0.00777270683805648
    lift_to_drag: 1.3958979768452227
    lift_coefficient: 1.5424848720230095
    aero_power_W: 0.02163318578479648
    damping_power_W: 0.0005019557292926346
    input_power_W: 0.022135023142495665
    rotation_amplitude_deg: 65.85894629806724
    alpha_midstroke_deg: 28.288827270198823
    flip_phase_deg: -8.42932623151534
    flip_duration: 0.20012500000000003
    floquet_multipliers:
    - [-0.19392508696609922, 0.021940484604035936]
    - [-0.19392508696609922, -0.021940484604035936]
    - [0.0009266017296460898, 0.0]
    - [3.777568747660545e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.347705881685143e-06}
  stable: true
  collocation_multipliers:
  - [-0.19392508696609922, 0.021940484604035936]
  - [-0.19392508696609922, -0.021940484604035936]
  - [0.0009266017296460898, 0.0]
  - [3.777568747660545e-06, 0.0]
  arclength: 2.241067410575167
  newton_iterations: 6
- parameter: 6.652753729335244
  frequency_hz: 6.65275372934
  initial_state: [0.9316566051076026, -0.6879060135418655, 11.3447260484959, 51.44451641773302]
  metrics:
    stroke_amplitude_deg: 55.28565187876837
    mean_lift_N: 0.011016088359107069
    mean_lift_gf: 1.12332839033789
    mean_drag_N: 0.007890572956677184
    lift_to_drag: 1.3961075348508123
    lift_coefficient: 1.5449421362121052
    aero_power_W: 0.022172075742641125
    damping_power_W: 0.0005051366448948323
    input_power_W: 0.022677093635365218
    rotation_amplitude_deg: 65.87822525582722
    alpha_midstroke_deg: 28.351983561352682
    flip_phase_deg: -8.584330747193599
    flip_duration: 0.20525000000000002
    floquet_multipliers:
    - [-0.2088601376879671, 0.03454593377243457]
    - [-0.2088601376879671, -0.03454593377243457]
    - [0.00042813108956368817, 0.0]
    - [6.536303757388502e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.236657423973178e-06}
  stable: true
  collocation_multipliers:
  - [-0.2088601376879671, 0.03454593377243457]
  - [-0.2088601376879671, -0.03454593377243457]
  - [0.00042813108956368817, 0.0]
  - [6.536303757388502e-06, 0.0]
  arclength: 2.278966245817159
  newton_iterations: 9
- parameter: 6.664573504679984
  frequency_hz: 6.66457350468
  initial_state: [0.9331739285715446, -0.6946399593523875, 11.50615419917137, 50.96623862746789]
  metrics:
    stroke_amplitude_deg: 55.41939128868681
    mean_lift_N: 0.011106927179242155
    mean_lift_gf: 1.1325913721038432
    mean_drag_N: 0.007949100552670988
    lift_to_drag: 1.3972558411668476
    lift_coefficient: 1.5446790934226962
    aero_power_W: 0.02244800045994755
    damping_power_W: 0.00050883550776478
    input_power_W: 0.022956719253502258
    rotation_amplitude_deg: 65.89098449037982
    alpha_midstroke_deg: 28.377173054273694
    flip_phase_deg: -8.689064348914387
    flip_duration: 0.20625
    floquet_multipliers:
    - [-0.23283134697484079, 0.07343367032858902]
    - [-0.23283134697484079, -0.07343367032858902]
    - [0.00012405136615291205, 0.0]
    - [1.6042467484282425e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.084097983898779e-06}
  stable: true
  collocation_multipliers:
  - [-0.23283134697484079, 0.07343367032858902]
  - [-0.23283134697484079, -0.07343367032858902]
  - [0.00012405136615291205, 0.0]
  - [1.6042467484282425e-05, 0.0]
  arclength: 2.3017055469623546
  newton_iterations: 4
- parameter: 6.680603314371502
  frequency_hz: 6.68060331437
  initial_state: [0.9356825916787818, -0.7047275721322014, 11.729540959985211, 50.483637704924924]
  metrics:
    stroke_amplitude_deg: 55.62645373349401
    mean_lift_N: 0.01123350863293382
    mean_lift_gf: 1.1454990881630138
    mean_drag_N: 0.008026048124319335
    lift_to_drag: 1.399631357666012
    lift_coefficient: 1.5432414422986622
    aero_power_W: 0.02281812499609186
    damping_power_W: 0.0005150294890660025
    input_power_W: 0.02333304909541153
    rotation_amplitude_deg: 65.91230767483425
    alpha_midstroke_deg: 28.39061777205769
    flip_phase_deg: -8.833980098952981
    flip_duration: 0.20675000000000002
    floquet_multipliers:
    - [-0.2477548472173633, 0.11140292006841229]
    - [-0.2477548472173633, -0.11140292006841229]
    - [4.276012059292725e-06, 3.8476504054952476e-05]
    - [4.276012059292725e-06, -3.8476504054952476e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.5167584356880345e-06}
  stable: true
  collocation_multipliers:
  - [-0.2477548472173633, 0.11140292006841229]
  - [-0.2477548472173633, -0.11140292006841229]
  - [4.276012059292725e-06, 3.8476504054952476e-05]
  - [4.276012059292725e-06, -3.8476504054952476e-05]
  arclength: 2.3312666384511087
  newton_iterations: 4
- parameter: 6.7025173103245175
  frequency_hz: 6.70251731032
  initial_state: [0.9396684314986247, -0.7191257863133044, 12.035133672270828, 50.03058595188094]
  metrics:
    stroke_amplitude_deg: 55.93992262511514
    mean_lift_N: 0.011410167906671856
    mean_lift_gf: 1.163513320723372
    mean_drag_N: 0.00812560179701197
    lift_to_drag: 1.404224350603511
    lift_coefficient: 1.539873322982655
    aero_power_W: 0.023312518723118656
    damping_power_W: 0.0005246605711591329
    input_power_W: 0.02383842401669444
    rotation_amplitude_deg: 65.94153087207525
    alpha_midstroke_deg: 28.361752910051752
    flip_phase_deg: -9.027211137610706
    flip_duration: 0.20550000000000002
    floquet_multipliers:
    - [-0.25821145213546925, 0.1520687919489503]
    - [-0.25821145213546925, -0.1520687919489503]
    - [-2.786425275805479e-05, 1.9716122213370994e-05]
    - [-2.786425275805479e-05, -1.9716122213370994e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.2214962523558414e-05}
  stable: true
  collocation_multipliers:
  - [-0.25821145213546925, 0.1520687919489503]
  - [-0.25821145213546925, -0.1520687919489503]
  - [-2.786425275805479e-05, 1.9716122213370994e-05]
  - [-2.786425275805479e-05, -1.9716122213370994e-05]
  arclength: 2.3696960573864887
  newton_iterations: 7
- parameter: 6.714484165512418
  frequency_hz: 6.71448416551
  initial_state: [0.9420389612833947, -0.7271424774906267, 12.206092818915593, 49.84274997228374]
  metrics:
    stroke_amplitude_deg: 56.12296219101748
    mean_lift_N: 0.01150948287506686
    mean_lift_gf: 1.1736406290697496
    mean_drag_N: 0.008180170030173519
    lift_to_drag: 1.4069980003609681
    lift_coefficient: 1.5376656186370736
    aero_power_W: 0.023587408761326742
    damping_power_W: 0.0005304280787009212
    input_power_W: 0.024119092325085082
    rotation_amplitude_deg: 65.95629499755297
    alpha_midstroke_deg: 28.329546970448803
    flip_phase_deg: -9.128161811135255
    flip_duration: 0.20425000000000001
    floquet_multipliers:
    - [-0.26098519472910997, 0.16924176472271638]
    - [-0.26098519472910997, -0.16924176472271638]
    - [-3.1239869477497396e-05, 6.576268822382991e-06]
    - [-3.1239869477497396e-05, -6.576268822382991e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.205357815696847e-05}
  stable: true
  collocation_multipliers:
  - [-0.26098519472910997, 0.16924176472271638]
  - [-0.26098519472910997, -0.16924176472271638]
  - [-3.1239869477497396e-05, 6.576268822382991e-06]
  - [-3.1239869477497396e-05, -6.576268822382991e-06]
  arclength: 2.392753708747717
  newton_iterations: 2
- parameter: 6.7344375616269
  frequency_hz: 6.73443756163
  initial_state: [0.9462371835421935, -0.7404362339311453, 12.492734988100779, 49.60538274020524]
  metrics:
    stroke_amplitude_deg: 56.44224325458595
    mean_lift_N: 0.011677863665686116
    mean_lift_gf: 1.1908106912845993
    mean_drag_N: 0.00826961712992284
    lift_to_drag: 1.412140789859648
    lift_coefficient: 1.5334329047503314
    aero_power_W: 0.024046600129222988
    damping_power_W: 0.000540503216393173
    input_power_W: 0.024588374376557004
    rotation_amplitude_deg: 65.98301165312913
    alpha_midstroke_deg: 28.24322122803166
    flip_phase_deg: -9.287949291006646
    flip_duration: 0.20125000000000004
    floquet_multipliers:
    - [-0.2622168259041403, 0.1944152743769014]
    - [-0.2622168259041403, -0.1944152743769014]
    - [-2.6752402208549714e-05, 1.2168036288301204e-05]
    - [-2.6752402208549714e-05, -1.2168036288301204e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.169235352358152e-05}
  stable: true
  collocation_multipliers:
  - [-0.2622168259041403, 0.1944152743769014]
  - [-0.2622168259041403, -0.1944152743769014]
  - [-2.6752402208549714e-05, 1.2168036288301204e-05]
  - [-2.6752402208549714e-05, -1.2168036288301204e-05]
  arclength: 2.4296459509256816
  newton_iterations: 2
- parameter: 6.7681741944344145
  frequency_hz: 6.76817419443
  initial_state: [0.9539071533134253, -0.7622811443990472, 12.980573093892469, 49.36046701113389]
  metrics:
    stroke_amplitude_deg: 57.01468247561727
    mean_lift_N: 0.011969555702645929
    mean_lift_gf: 1.220555001213047
    mean_drag_N: 0.008417408839124813
    lift_to_drag: 1.4220000396096295
    lift_coefficient: 1.5250150365677462
    aero_power_W: 0.024827791644218365
    damping_power_W: 0.0005584239856511074
    input_power_W: 0.0253875070501104
    rotation_amplitude_deg: 66.02892788292905
    alpha_midstroke_deg: 27.995640744555384
    flip_phase_deg: -9.532400902760578
    flip_duration: 0.19525
    floquet_multipliers:
    - [-0.26046840684276007, 0.2300164292627108]
    - [-0.26046840684276007, -0.2300164292627108]
    - [1.5104346939353342e-06, 2.6348817688044047e-05]
    - [1.5104346939353342e-06, -2.6348817688044047e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.08683360826884e-05}
  stable: true
  collocation_multipliers:
  - [-0.26046840684276007, 0.2300164292627108]
  - [-0.26046840684276007, -0.2300164292627108]
  - [1.5104346939353342e-06, 2.6348817688044047e-05]
  - [1.5104346939353342e-06, -2.6348817688044047e-05]
  arclength: 2.4886735384104255
  newton_iterations: 2
- parameter: 6.826284299649181
  frequency_hz: 6.82628429965
  initial_state: [0.9683762879784646, -0.7966367386943193, 13.82576818858749, 49.1936567940126]
  metrics:
    stroke_amplitude_deg: 58.072177834332095
    mean_lift_N: 0.012489444240655657
    mean_lift_gf: 1.2735688783280383
    mean_drag_N: 0.008663969038372915
    lift_to_drag: 1.4415384202482289
    lift_coefficient: 1.5078242179578092
    aero_power_W: 0.026196395938521338
    damping_power_W: 0.0005904755720098559
    input_power_W: 0.02678818432797294
    rotation_amplitude_deg: 66.10588597674341
    alpha_midstroke_deg: 27.255256143987825
    flip_phase_deg: -9.876269994415434
    flip_duration: 0.18550000000000003
    floquet_multipliers:
    - [-0.25230871541170974, 0.27582425871510674]
    - [-0.25230871541170974, -0.27582425871510674]
    - [0.00017395738086192718, 0.0]
    - [2.8478360739467956e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.900733195177861e-05}
  stable: true
  collocation_multipliers:
  - [-0.25230871541170974, 0.27582425871510674]
  - [-0.25230871541170974, -0.27582425871510674]
  - [0.00017395738086192718, 0.0]
  - [2.8478360739467956e-06, 0.0]
  arclength: 2.5831176783860155
  newton_iterations: 2
- parameter: 6.879977264179878
  frequency_hz: 6.87997726418
  initial_state: [0.9811319239371549, -0.8169242455532525, 14.57402150863394, 48.624443830187175]
  metrics:
    stroke_amplitude_deg: 59.00945912891965
    mean_lift_N: 0.012977479091966164
    mean_lift_gf: 1.323334583365998
    mean_drag_N: 0.008896366503080105
    lift_to_drag: 1.4587392602893658
    lift_coefficient: 1.4937765415509117
    aero_power_W: 0.027509800455751677
    damping_power_W: 0.0006151702063656927
    input_power_W: 0.02812628589974827
    rotation_amplitude_deg: 66.16566344634796
    alpha_midstroke_deg: 26.246818833834645
    flip_phase_deg: -10.053189811215624
    flip_duration: 0.18150000000000002
    floquet_multipliers:
    - [-0.25353889777010685, 0.14093207860216647]
    - [-0.25353889777010685, -0.14093207860216647]
    - [0.0011668343932372538, 0.0]
    - [5.765058034580991e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.676186666053794e-05}
  stable: true
  collocation_multipliers:
  - [-0.25353889777010685, 0.14093207860216647]
  - [-0.25353889777010685, -0.14093207860216647]
  - [0.0011668343932372538, 0.0]
  - [5.765058034580991e-07, 0.0]
  arclength: 2.6586729903664876
  newton_iterations: 4
- parameter: 6.888037955447227
  frequency_hz: 6.88803795545
  initial_state: [0.9818360978154532, -0.8155107103441194, 14.666638449284076, 48.111872090912506]
  metrics:
    stroke_amplitude_deg: 59.080860309231454
    mean_lift_N: 0.013045517616594646
    mean_lift_gf: 1.330272582033074
    mean_drag_N: 0.008939458508132006
    lift_to_drag: 1.4593185487384341
    lift_coefficient: 1.4944768851265282
    aero_power_W: 0.02772561423022475
    damping_power_W: 0.0006153957230101518
    input_power_W: 0.02834232163799959
    rotation_amplitude_deg: 66.17005256582178
    alpha_midstroke_deg: 26.108153681430004
    flip_phase_deg: -10.04698200790813
    flip_duration: 0.18312500000000004
    floquet_multipliers:
    - [-0.20190204419178967, 0.0337023640946536]
    - [-0.20190204419178967, -0.0337023640946536]
    - [0.0008092805097643278, 0.0]
    - [1.7361457448782704e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.628007477442718e-05}
  stable: true
  collocation_multipliers:
  - [-0.20190204419178967, 0.0337023640946536]
  - [-0.20190204419178967, -0.0337023640946536]
  - [0.0008092805097643278, 0.0]
  - [1.7361457448782704e-06, 0.0]
  arclength: 2.6709507285633145
  newton_iterations: 4
- parameter: 6.897152139761287
  frequency_hz: 6.89715213976
  initial_state: [0.9823182432935766, -0.8147291239502747, 14.778879884069298, 47.393648477656214]
  metrics:
    stroke_amplitude_deg: 59.14858854749005
    mean_lift_N: 0.01312218026947152
    mean_lift_gf: 1.338089997039919
    mean_drag_N: 0.008991196640837357
    lift_to_drag: 1.4594475900873458
    lift_coefficient: 1.4958573780006557
    aero_power_W: 0.027983181134772047
    damping_power_W: 0.000615497889330414
    input_power_W: 0.02859998846129478
    rotation_amplitude_deg: 66.17459351209243
    alpha_midstroke_deg: 25.936805201085928
    flip_phase_deg: -10.062220735528266
    flip_duration: 0.18550000000000003
    floquet_multipliers:
    - [-0.18780599527885342, 0.058742741647209155]
    - [-0.18780599527885342, -0.058742741647209155]
    - [5.5866341091099575e-06, 3.8484367871276836e-05]
    - [5.5866341091099575e-06, -3.8484367871276836e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.578453568577572e-05}
  stable: true
  collocation_multipliers:
  - [-0.18780599527885342, 0.058742741647209155]
  - [-0.18780599527885342, -0.058742741647209155]
  - [5.5866341091099575e-06, 3.8484367871276836e-05]
  - [5.5866341091099575e-06, -3.8484367871276836e-05]
  arclength: 2.6869117882191893
  newton_iterations: 4
- parameter: 6.909411904811057
  frequency_hz: 6.90941190481
  initial_state: [0.9834181996317025, -0.8173249837204803, 14.952676459048163, 46.562236481624275]
  metrics:
    stroke_amplitude_deg: 59.27209436921931
    mean_lift_N: 0.013230070221743936
    mean_lift_gf: 1.3490917103948785
    mean_drag_N: 0.009059415666630875
    lift_to_drag: 1.4603668391632696
    lift_coefficient: 1.4965526701475544
    aero_power_W: 0.02833804211156503
    damping_power_W: 0.000617761490114137
    input_power_W: 0.028957114952556866
    rotation_amplitude_deg: 66.18385972940594
    alpha_midstroke_deg: 25.727411323462025
    flip_phase_deg: -10.125368719833656
    flip_duration: 0.18725000000000003
    floquet_multipliers:
    - [-0.2014687708519722, 0.12377524190490413]
    - [-0.2014687708519722, -0.12377524190490413]
    - [0.000515451150103125, 0.0]
    - [1.984206120534278e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.528596442872476e-05}
  stable: true
  collocation_multipliers:
  - [-0.2014687708519722, 0.12377524190490413]
  - [-0.2014687708519722, -0.12377524190490413]
  - [0.000515451150103125, 0.0]
  - [1.984206120534278e-06, 0.0]
  arclength: 2.7076611657718264
  newton_iterations: 4
- parameter: 6.925773303647703
  frequency_hz: 6.92577330365
  initial_state: [0.9855618822181005, -0.8243464489062243, 15.207544934991274, 45.68899557218047]
  metrics:
    stroke_amplitude_deg: 59.48123567415547
    mean_lift_N: 0.013380833850058872
    mean_lift_gf: 1.3644653220068905
    mean_drag_N: 0.00914781018196392
    lift_to_drag: 1.4627362815683365
    lift_coefficient: 1.495888560951201
    aero_power_W: 0.028817872561448438
    damping_power_W: 0.0006232819800615686
    input_power_W: 0.029442473637879114
    rotation_amplitude_deg: 66.20227514283985
    alpha_midstroke_deg: 25.452242780035824
    flip_phase_deg: -10.241890042916436
    flip_duration: 0.188
    floquet_multipliers:
    - [-0.2041861109322744, 0.1736153225464075]
    - [-0.2041861109322744, -0.1736153225464075]
    - [0.000576309805056336, 0.0]
    - [1.2723139448539115e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.480249809618533e-05}
  stable: true
  collocation_multipliers:
  - [-0.2041861109322744, 0.1736153225464075]
  - [-0.2041861109322744, -0.1736153225464075]
  - [0.000576309805056336, 0.0]
  - [1.2723139448539115e-06, 0.0]
  arclength: 2.7346353565902546
  newton_iterations: 4
- parameter: 6.947393259005953
  frequency_hz: 6.94739325901
  initial_state: [0.9891005927621824, -0.8365010900400625, 15.565961485341724, 44.79845957467184]
  metrics:
    stroke_amplitude_deg: 59.80322795225131
    mean_lift_N: 0.013588361224780934
    mean_lift_gf: 1.3856272248709736
    mean_drag_N: 0.009262080017737508
    lift_to_drag: 1.4670960733181213
    lift_coefficient: 1.4934360697963533
    aero_power_W: 0.029461005384930128
    damping_power_W: 0.0006329395280897421
    input_power_W: 0.03009526635670866
    rotation_amplitude_deg: 66.22606612896138
    alpha_midstroke_deg: 25.129705598355862
    flip_phase_deg: -10.413600143689738
    flip_duration: 0.1875
    floquet_multipliers:
    - [-0.1999745861632456, 0.21422649065612281]
    - [-0.1999745861632456, -0.21422649065612281]
    - [0.00039197310882136923, 0.0]
    - [1.4321405565676194e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.3908688932306704e-05}
  stable: true
  collocation_multipliers:
  - [-0.1999745861632456, 0.21422649065612281]
  - [-0.1999745861632456, -0.21422649065612281]
  - [0.00039197310882136923, 0.0]
  - [1.4321405565676194e-06, 0.0]
  arclength: 2.7697018046542112
  newton_iterations: 4
- parameter: 6.975973432315774
  frequency_hz: 6.97597343232
  initial_state: [0.9946125182944346, -0.854984074046782, 16.068336716233162, 43.9188216857933]
  metrics:
    stroke_amplitude_deg: 60.284978485636074
    mean_lift_N: 0.01387597650953468
    mean_lift_gf: 1.4149558217673395
    mean_drag_N: 0.009413010151626837
    lift_to_drag: 1.4741274349031182
    lift_coefficient: 1.4884980523693265
    aero_power_W: 0.0303383843874825
    damping_power_W: 0.0006484143571635378
    input_power_W: 0.03098605361136808
    rotation_amplitude_deg: 66.2633666841744
    alpha_midstroke_deg: 25.072539447996466
    flip_phase_deg: -10.64326064424265
    flip_duration: 0.18500000000000003
    floquet_multipliers:
    - [-0.19043545378242827, 0.25211512762365473]
    - [-0.19043545378242827, -0.25211512762365473]
    - [0.00012597295435322123, 0.0]
    - [3.398511804764315e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.4047375871195824e-05}
  stable: true
  collocation_multipliers:
  - [-0.19043545378242827, 0.25211512762365473]
  - [-0.19043545378242827, -0.25211512762365473]
  - [0.00012597295435322123, 0.0]
  - [3.398511804764315e-06, 0.0]
  arclength: 2.815288187137355
  newton_iterations: 6
- parameter: 7.001560458476729
  frequency_hz: 7.00156045848
  initial_state: [1.0000763104262174, -0.8721059729941297, 16.527185375966905, 43.34936147544071]
  metrics:
    stroke_amplitude_deg: 60.748515937554515
    mean_lift_N: 0.014140755454958309
    mean_lift_gf: 1.4419557601177067
    mean_drag_N: 0.00954419544921238
    lift_to_drag: 1.4816079081998739
    lift_coefficient: 1.4829419500822396
    aero_power_W: 0.031129338202405685
    damping_power_W: 0.000663362054037021
    input_power_W: 0.031791925325298835
    rotation_amplitude_deg: 66.29719796483138
    alpha_midstroke_deg: 25.029557878975062
    flip_phase_deg: -10.835549869419058
    flip_duration: 0.18150000000000002
    floquet_multipliers:
    - [-0.18055851678459406, 0.27713663203922484]
    - [-0.18055851678459406, -0.27713663203922484]
    - [-3.0247295202696626e-06, 1.855082020230256e-05]
    - [-3.0247295202696626e-06, -1.855082020230256e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.4375093233330903e-05}
  stable: true
  collocation_multipliers:
  - [-0.18055851678459406, 0.27713663203922484]
  - [-0.18055851678459406, -0.27713663203922484]
  - [-3.0247295202696626e-06, 1.855082020230256e-05]
  - [-3.0247295202696626e-06, -1.855082020230256e-05]
  arclength: 2.860874569620499
  newton_iterations: 2
- parameter: 7.0449042123262355
  frequency_hz: 7.04490421233
  initial_state: [1.010213773161566, -0.9006712200294896, 17.325190077160187, 42.715855789708705]
  metrics:
    stroke_amplitude_deg: 61.590209968062446
    mean_lift_N: 0.01460568322544607
    mean_lift_gf: 1.4893651986607117
    mean_drag_N: 0.009764262956862852
    lift_to_drag: 1.495830590590599
    lift_coefficient: 1.4718409915508688
    aero_power_W: 0.03250321240450991
    damping_power_W: 0.0006902576817261024
    input_power_W: 0.03319264039970389
    rotation_amplitude_deg: 66.35578195912795
    alpha_midstroke_deg: 24.988632067763596
    flip_phase_deg: -11.118097524737939
    flip_duration: 0.17475000000000002
    floquet_multipliers:
    - [-0.16405155585393955, 0.3081893374525391]
    - [-0.16405155585393955, -0.3081893374525391]
    - [1.3895627791985142e-05, 8.995389468459198e-06]
    - [1.3895627791985142e-05, -8.995389468459198e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.4996099199377332e-05}
  stable: true
  collocation_multipliers:
  - [-0.16405155585393955, 0.3081893374525391]
  - [-0.16405155585393955, -0.3081893374525391]
  - [1.3895627791985142e-05, 8.995389468459198e-06]
  - [1.3895627791985142e-05, -8.995389468459198e-06]
  arclength: 2.933812781593529
  newton_iterations: 2
- parameter: 7.082830747719687
  frequency_hz: 7.08283074772
  initial_state: [1.0193286268717152, -0.9211095837208929, 18.020892689708678, 42.33146692977164]
  metrics:
    stroke_amplitude_deg: 62.33997004861836
    mean_lift_N: 0.015023405758642652
    mean_lift_gf: 1.5319610426233885
    mean_drag_N: 0.009958355950599011
    lift_to_drag: 1.508623093326863
    lift_coefficient: 1.461955191019618
    aero_power_W: 0.033736190472240545
    damping_power_W: 0.0007126340583405289
    input_power_W: 0.03444794370515153
    rotation_amplitude_deg: 66.40121062479741
    alpha_midstroke_deg: 24.93775166559595
    flip_phase_deg: -11.284055933279094
    flip_duration: 0.17049999999999998
    floquet_multipliers:
    - [-0.16908876655227167, 0.2975564981182813]
    - [-0.16908876655227167, -0.2975564981182813]
    - [0.0010203919713022904, 0.0]
    - [2.393594981150258e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.556975351224007e-05}
  stable: true
  collocation_multipliers:
  - [-0.16908876655227167, 0.2975564981182813]
  - [-0.16908876655227167, -0.2975564981182813]
  - [0.0010203919713022904, 0.0]
  - [2.393594981150258e-07, 0.0]
  arclength: 2.9921633511719534
  newton_iterations: 2
- parameter: 7.101685274237398
  frequency_hz: 7.10168527424
  initial_state: [1.0221858862854873, -0.920636451107425, 18.308552069793077, 41.735399701380715]
  metrics:
    stroke_amplitude_deg: 62.602705527009775
    mean_lift_N: 0.015220545854462246
    mean_lift_gf: 1.5520637378169146
    mean_drag_N: 0.010065445509670406
    lift_to_drag: 1.5121581891073836
    lift_coefficient: 1.4609446087007405
    aero_power_W: 0.03434822191849248
    damping_power_W: 0.0007170709006116655
    input_power_W: 0.035064387267425806
    rotation_amplitude_deg: 66.4160375302465
    alpha_midstroke_deg: 24.974270896091703
    flip_phase_deg: -11.261988151774412
    flip_duration: 0.1715
    floquet_multipliers:
    - [-0.21463158175462355, 0.12635245179271276]
    - [-0.21463158175462355, -0.12635245179271276]
    - [0.00820667979673055, 0.0]
    - [5.21559054866067e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.5825395762221644e-05}
  stable: true
  collocation_multipliers:
  - [-0.21463158175462355, 0.12635245179271276]
  - [-0.21463158175462355, -0.12635245179271276]
  - [0.00820667979673055, 0.0]
  - [5.21559054866067e-08, 0.0]
  arclength: 3.015503579003323
  newton_iterations: 4
- parameter: 7.110990149811087
  frequency_hz: 7.11099014981
  initial_state: [1.0226536589208668, -0.9174367095634984, 18.432398384775095, 41.0619013468062]
  metrics:
    stroke_amplitude_deg: 62.67794376897416
    mean_lift_N: 0.015311406892319253
    mean_lift_gf: 1.5613289851599939
    mean_drag_N: 0.010123666499116314
    lift_to_drag: 1.5124369114347822
    lift_coefficient: 1.46230523232574
    aero_power_W: 0.034657043558979445
    damping_power_W: 0.0007167922394162382
    input_power_W: 0.035372919364031565
    rotation_amplitude_deg: 66.41958158778775
    alpha_midstroke_deg: 24.939032821086975
    flip_phase_deg: -11.245521345343507
    flip_duration: 0.17350000000000002
    floquet_multipliers:
    - [-0.18795905159199877, 0.11670712870495806]
    - [-0.18795905159199877, -0.11670712870495806]
    - [0.0017196151077912118, 0.0]
    - [3.1725420318718995e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.590779558472369e-05}
  stable: true
  collocation_multipliers:
  - [-0.18795905159199877, 0.11670712870495806]
  - [-0.18795905159199877, -0.11670712870495806]
  - [0.0017196151077912118, 0.0]
  - [3.1725420318718995e-07, 0.0]
  arclength: 3.030674727093713
  newton_iterations: 4
- parameter: 7.123466822369295
  frequency_hz: 7.12346682237
  initial_state: [1.023631704596947, -0.9174069798811089, 18.62607588027404, 40.14557483111258]
  metrics:
    stroke_amplitude_deg: 62.810157809056165
    mean_lift_N: 0.015438104206406709
    mean_lift_gf: 1.5742485156915673
    mean_drag_N: 0.010200350896356777
    lift_to_drag: 1.5134875616799301
    lift_coefficient: 1.4630661360013115
    aero_power_W: 0.035089629600434394
    damping_power_W: 0.0007188139303752934
    input_power_W: 0.03580751283128909
    rotation_amplitude_deg: 66.42856779059001
    alpha_midstroke_deg: 24.94374326178501
    flip_phase_deg: -11.280817542748625
    flip_duration: 0.17525000000000002
    floquet_multipliers:
    - [-0.17025015488882184, 0.17689161498994452]
    - [-0.17025015488882184, -0.17689161498994452]
    - [3.2153981848068915e-05, 0.0]
    - [1.3554654474551305e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.5991738800165772e-05}
  stable: true
  collocation_multipliers:
  - [-0.17025015488882184, 0.17689161498994452]
  - [-0.17025015488882184, -0.17689161498994452]
  - [3.2153981848068915e-05, 0.0]
  - [1.3554654474551305e-05, 0.0]
  arclength: 3.0503972196112206
  newton_iterations: 4
- parameter: 7.139855846824521
  frequency_hz: 7.13985584682
  initial_state: [1.0255698095630912, -0.9221102466985298, 18.91346056149986, 39.098321662604455]
  metrics:
    stroke_amplitude_deg: 63.032661693017815
    mean_lift_N: 0.015612947494864237
    mean_lift_gf: 1.592077569288619
    mean_drag_N: 0.010298638382475947
    lift_to_drag: 1.5160205567981744
    lift_coefficient: 1.462471091817642
    aero_power_W: 0.035677630129852846
    damping_power_W: 0.0007245298017889178
    input_power_W: 0.03640120972487754
    rotation_amplitude_deg: 66.44387762301737
    alpha_midstroke_deg: 24.966827448988127
    flip_phase_deg: -11.375507915845072
    flip_duration: 0.17625000000000002
    floquet_multipliers:
    - [-0.15604437049658693, 0.22156601980139892]
    - [-0.15604437049658693, -0.22156601980139892]
    - [0.0006604164044385458, 0.0]
    - [5.234291281726965e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.6103713898750368e-05}
  stable: true
  collocation_multipliers:
  - [-0.15604437049658693, 0.22156601980139892]
  - [-0.15604437049658693, -0.22156601980139892]
  - [0.0006604164044385458, 0.0]
  - [5.234291281726965e-07, 0.0]
  arclength: 3.07603645988398
  newton_iterations: 4
- parameter: 7.161076338077769
  frequency_hz: 7.16107633808
  initial_state: [1.0287349159093304, -0.9320171549309735, 19.31562204035214, 37.95532186174913]
  metrics:
    stroke_amplitude_deg: 63.368702629754736
    mean_lift_N: 0.01584902540800145
    mean_lift_gf: 1.6161508168438203
    mean_drag_N: 0.010423915824921524
    lift_to_drag: 1.5204483299941431
    lift_coefficient: 1.4601884017136055
    aero_power_W: 0.036460790291234065
    damping_power_W: 0.0007346715822432882
    input_power_W: 0.037194486851279435
    rotation_amplitude_deg: 66.46890689405015
    alpha_midstroke_deg: 24.938070891658914
    flip_phase_deg: -11.527565083433224
    flip_duration: 0.17550000000000002
    floquet_multipliers:
    - [-0.14264174942346128, 0.25545024836586255]
    - [-0.14264174942346128, -0.25545024836586255]
    - [0.0007887095441978226, 0.0]
    - [3.3118156017968705e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.621415915258172e-05}
  stable: true
  collocation_multipliers:
  - [-0.14264174942346128, 0.25545024836586255]
  - [-0.14264174942346128, -0.25545024836586255]
  - [0.0007887095441978226, 0.0]
  - [3.3118156017968705e-07, 0.0]
  arclength: 3.1093674722385676
  newton_iterations: 4
- parameter: 7.1886706596171335
  frequency_hz: 7.18867065962
  initial_state: [1.0335558456637577, -0.9480100166356911, 19.869539007000625, 36.74225337321874]
  metrics:
    stroke_amplitude_deg: 63.857200402142915
    mean_lift_N: 0.0161685300092109
    mean_lift_gf: 1.6487312190412526
    mean_drag_N: 0.010585331379464541
    lift_to_drag: 1.527446749619735
    lift_coefficient: 1.45568090271263
    aero_power_W: 0.037509009015613236
    damping_power_W: 0.000750487256463831
    input_power_W: 0.03825848959463705
    rotation_amplitude_deg: 66.50262098196445
    alpha_midstroke_deg: 24.896503980475487
    flip_phase_deg: -11.737093066493289
    flip_duration: 0.17325000000000002
    floquet_multipliers:
    - [-0.1250978999810561, 0.2832921479482164]
    - [-0.1250978999810561, -0.2832921479482164]
    - [0.00050554632412252, 0.0]
    - [4.2874655092632333e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.6312524375249865e-05}
  stable: true
  collocation_multipliers:
  - [-0.1250978999810561, 0.2832921479482164]
  - [-0.1250978999810561, -0.2832921479482164]
  - [0.00050554632412252, 0.0]
  - [4.2874655092632333e-07, 0.0]
  arclength: 3.1526977882995313
  newton_iterations: 3
- parameter: 7.224855084806703
  frequency_hz: 7.22485508481
  initial_state: [1.0407445280308953, -0.9712678799430138, 20.63107251153202, 35.53827799834253]
  metrics:
    stroke_amplitude_deg: 64.56042556327473
    mean_lift_N: 0.016605718168115683
    mean_lift_gf: 1.6933120044169705
    mean_drag_N: 0.010795146891862107
    lift_to_drag: 1.5382577314102006
    lift_coefficient: 1.4480354163457156
    aero_power_W: 0.03892726859619359
    damping_power_W: 0.0007738315882662954
    input_power_W: 0.0397011228018124
    rotation_amplitude_deg: 66.5508669806743
    alpha_midstroke_deg: 24.93274821348242
    flip_phase_deg: -11.998746795702667
    flip_duration: 0.1685
    floquet_multipliers:
    - [-0.10410731193280545, 0.30799490432494286]
    - [-0.10410731193280545, -0.30799490432494286]
    - [7.598529946480351e-05, 0.0]
    - [2.246279864868748e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.696905004074117e-07}
  stable: true
  collocation_multipliers:
  - [-0.10410731193280545, 0.30799490432494286]
  - [-0.10410731193280545, -0.30799490432494286]
  - [7.598529946480351e-05, 0.0]
  - [2.246279864868748e-06, 0.0]
  arclength: 3.209027199178784
  newton_iterations: 5
- parameter: 7.270289898053816
  frequency_hz: 7.27028989805
  initial_state: [1.0503691624768665, -0.9983058764887204, 21.61483059477657, 34.55161925125437]
  metrics:
    stroke_amplitude_deg: 65.48864312951092
    mean_lift_N: 0.017177467568368247
    mean_lift_gf: 1.751614217736765
    mean_drag_N: 0.011062834857151867
    lift_to_drag: 1.5527184297850574
    lift_coefficient: 1.4375940512080079
    aero_power_W: 0.04077768441435132
    damping_power_W: 0.0008036948656250442
    input_power_W: 0.041581391859381936
    rotation_amplitude_deg: 66.60897923684387
    alpha_midstroke_deg: 24.868718638589797
    flip_phase_deg: -12.243132508558196
    flip_duration: 0.163
    floquet_multipliers:
    - [-0.09851898752169366, 0.3122454220785963]
    - [-0.09851898752169366, -0.3122454220785963]
    - [0.0007053433421640148, 0.0]
    - [1.9440957320877892e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.025248797736337e-07}
  stable: true
  collocation_multipliers:
  - [-0.09851898752169366, 0.3122454220785963]
  - [-0.09851898752169366, -0.3122454220785963]
  - [0.0007053433421640148, 0.0]
  - [1.9440957320877892e-07, 0.0]
  arclength: 3.2822554333218124
  newton_iterations: 3
- parameter: 7.288621039163487
  frequency_hz: 7.28862103916
  initial_state: [1.05320103961569, -1.0001330535982207, 21.96353325503078, 34.23135377134156]
  metrics:
    stroke_amplitude_deg: 65.78509097302249
    mean_lift_N: 0.01740175456765784
    mean_lift_gf: 1.7744851266903416
    mean_drag_N: 0.011178891593364791
    lift_to_drag: 1.5566618946360136
    lift_coefficient: 1.4360180884104459
    aero_power_W: 0.04151053739594972
    damping_power_W: 0.000810160677779383
    input_power_W: 0.04232069867786754
    rotation_amplitude_deg: 66.62563957428866
    alpha_midstroke_deg: 24.854372842891
    flip_phase_deg: -12.230234255281966
    flip_duration: 0.16325000000000003
    floquet_multipliers:
    - [-0.17242510112625536, 0.21622996744579373]
    - [-0.17242510112625536, -0.21622996744579373]
    - [0.013175478662404391, 0.0]
    - [1.3164556333554264e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4275247221608368e-08}
  stable: true
  collocation_multipliers:
  - [-0.17242510112625536, 0.21622996744579373]
  - [-0.17242510112625536, -0.21622996744579373]
  - [0.013175478662404391, 0.0]
  - [1.3164556333554264e-08, 0.0]
  arclength: 3.3060546094182968
  newton_iterations: 4
- parameter: 7.310663345377569
  frequency_hz: 7.31066334538
  initial_state: [1.0544202655268977, -0.9932292043840507, 22.321594100145543, 32.94961231414089]
  metrics:
    stroke_amplitude_deg: 66.00661038149201
    mean_lift_N: 0.017651507698873997
    mean_lift_gf: 1.7999528584046536
    mean_drag_N: 0.011328798797849976
    lift_to_drag: 1.558109382454914
    lift_coefficient: 1.4381558261239302
    aero_power_W: 0.042382272005457675
    damping_power_W: 0.0008114140086057619
    input_power_W: 0.04319366840624235
    rotation_amplitude_deg: 66.63641594375622
    alpha_midstroke_deg: 24.877258190523968
    flip_phase_deg: -12.193337120439738
    flip_duration: 0.16675
    floquet_multipliers:
    - [-0.13710779947628543, 0.20580667232341437]
    - [-0.13710779947628543, -0.20580667232341437]
    - [0.00013837214157780584, 0.0]
    - [1.592654249694559e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.076481979047226e-07}
  stable: true
  collocation_multipliers:
  - [-0.13710779947628543, 0.20580667232341437]
  - [-0.13710779947628543, -0.20580667232341437]
  - [0.00013837214157780584, 0.0]
  - [1.592654249694559e-06, 0.0]
  arclength: 3.336993538343726
  newton_iterations: 6
- parameter: 7.331964737378558
  frequency_hz: 7.33196473738
  initial_state: [1.0565415250697974, -0.9968788133728499, 22.739373538883008, 31.493164200550595]
  metrics:
    stroke_amplitude_deg: 66.30991457508101
    mean_lift_N: 0.017908494306007258
    mean_lift_gf: 1.8261581993858513
    mean_drag_N: 0.011468785186263711
    lift_to_drag: 1.5614988000173249
    lift_coefficient: 1.43738785925075
    aero_power_W: 0.04329195110403691
    damping_power_W: 0.0008193035480388834
    input_power_W: 0.04411123046708298
    rotation_amplitude_deg: 66.6554311318421
    alpha_midstroke_deg: 24.896321475407685
    flip_phase_deg: -12.296142442534043
    flip_duration: 0.16725
    floquet_multipliers:
    - [-0.10578946751918702, 0.25126241925748616]
    - [-0.10578946751918702, -0.25126241925748616]
    - [0.0007867495438602227, 0.0]
    - [2.1776551534017836e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.482729128788816e-07}
  stable: true
  collocation_multipliers:
  - [-0.10578946751918702, 0.25126241925748616]
  - [-0.10578946751918702, -0.25126241925748616]
  - [0.0007867495438602227, 0.0]
  - [2.1776551534017836e-07, 0.0]
  arclength: 3.3679324672691555
  newton_iterations: 4
- parameter: 7.3586864601387045
  frequency_hz: 7.35868646014
  initial_state: [1.0600612378600776, -1.0077065384249826, 23.315890633373197, 29.847523690281974]
  metrics:
    stroke_amplitude_deg: 66.76301636490338
    mean_lift_N: 0.018247844611506334
    mean_lift_gf: 1.8607623002254934
    mean_drag_N: 0.011642206719240517
    lift_to_drag: 1.567387098645912
    lift_coefficient: 1.4343384732149373
    aero_power_W: 0.044488233853882994
    damping_power_W: 0.0008336989112993355
    input_power_W: 0.045321905895420636
    rotation_amplitude_deg: 66.68743082110036
    alpha_midstroke_deg: 24.876609591228686
    flip_phase_deg: -12.478314389427636
    flip_duration: 0.16625
    floquet_multipliers:
    - [-0.08279013772396772, 0.2785675406946005]
    - [-0.08279013772396772, -0.2785675406946005]
    - [0.0012363452910760379, 0.0]
    - [1.0235869558717838e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.928647783596155e-07}
  stable: true
  collocation_multipliers:
  - [-0.08279013772396772, 0.2785675406946005]
  - [-0.08279013772396772, -0.2785675406946005]
  - [0.0012363452910760379, 0.0]
  - [1.0235869558717838e-07, 0.0]
  arclength: 3.408153074872214
  newton_iterations: 4
- parameter: 7.392991315855634
  frequency_hz: 7.39299131586
  initial_state: [1.065381611110603, -1.0260280512460662, 24.106029363261204, 28.051235066030586]
  metrics:
    stroke_amplitude_deg: 67.41404012388176
    mean_lift_N: 0.018704264830256234
    mean_lift_gf: 1.9073042099245139
    mean_drag_N: 0.011864623993237691
    lift_to_drag: 1.576473459328912
    lift_coefficient: 1.4286048218349123
    aero_power_W: 0.04609205895262473
    damping_power_W: 0.0008559100199876992
    input_power_W: 0.046947941043711285
    rotation_amplitude_deg: 66.73235016247716
    alpha_midstroke_deg: 24.869960042027838
    flip_phase_deg: -12.727310952841522
    flip_duration: 0.163
    floquet_multipliers:
    - [-0.05974622547104877, 0.2996703524109787]
    - [-0.05974622547104877, -0.2996703524109787]
    - [0.000735007993037449, 0.0]
    - [1.4074854315870342e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.948908625401573e-07}
  stable: true
  collocation_multipliers:
  - [-0.05974622547104877, 0.2996703524109787]
  - [-0.05974622547104877, -0.2996703524109787]
  - [0.000735007993037449, 0.0]
  - [1.4074854315870342e-07, 0.0]
  arclength: 3.4604398647561903
  newton_iterations: 3
- parameter: 7.438491362343631
  frequency_hz: 7.43849136234
  initial_state: [1.0731855676983781, -1.0519280566390514, 25.20315980454401, 26.31151599923055]
  metrics:
    stroke_amplitude_deg: 68.34396092336289
    mean_lift_N: 0.01933746037006183
    mean_lift_gf: 1.9718721857170216
    mean_drag_N: 0.012162814510411053
    lift_to_drag: 1.5898836863383443
    lift_coefficient: 1.4195215554198701
    aero_power_W: 0.04831070648707632
    damping_power_W: 0.0008877158257190051
    input_power_W: 0.049198667050861004
    rotation_amplitude_deg: 66.79180660286744
    alpha_midstroke_deg: 24.84520153093909
    flip_phase_deg: -13.007074008895426
    flip_duration: 0.1575
    floquet_multipliers:
    - [-0.043347472718911734, 0.31075553367963377]
    - [-0.043347472718911734, -0.31075553367963377]
    - [5.178274224003718e-05, 0.0]
    - [1.586739328387772e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.974485699534514e-06}
  stable: true
  collocation_multipliers:
  - [-0.043347472718911734, 0.31075553367963377]
  - [-0.043347472718911734, -0.31075553367963377]
  - [5.178274224003718e-05, 0.0]
  - [1.586739328387772e-06, 0.0]
  arclength: 3.528412691605359
  newton_iterations: 6
- parameter: 7.463924131679757
  frequency_hz: 7.46392413168
  initial_state: [1.0765291585409353, -1.056567339776668, 25.767598239818174, 25.98792867706792]
  metrics:
    stroke_amplitude_deg: 68.78130934300482
    mean_lift_N: 0.01968742210238805
    mean_lift_gf: 2.0075583509545103
    mean_drag_N: 0.012340216133283002
    lift_to_drag: 1.5953871382599836
    lift_coefficient: 1.4171835853763994
    aero_power_W: 0.049529034187637544
    damping_power_W: 0.0008987918241587743
    input_power_W: 0.05042806071753942
    rotation_amplitude_deg: 66.8148677864078
    alpha_midstroke_deg: 24.796606170315215
    flip_phase_deg: -13.0101296401583
    flip_duration: 0.15725
    floquet_multipliers:
    - [-0.13133995846951385, 0.23986235649027596]
    - [-0.13133995846951385, -0.23986235649027596]
    - [0.019138130556992868, 0.0]
    - [4.698274362888348e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.654268670311194e-06}
  stable: true
  collocation_multipliers:
  - [-0.13133995846951385, 0.23986235649027596]
  - [-0.13133995846951385, -0.23986235649027596]
  - [0.019138130556992868, 0.0]
  - [4.698274362888348e-09, 0.0]
  arclength: 3.5623991050299435
  newton_iterations: 4
- parameter: 7.479257190792824
  frequency_hz: 7.47925719079
  initial_state: [1.0770590383474188, -1.0503448951577303, 26.047120267590806, 25.51173277194353]
  metrics:
    stroke_amplitude_deg: 68.93844731173846
    mean_lift_N: 0.019880709306333885
    mean_lift_gf: 2.0272681605169844
    mean_drag_N: 0.012454159930766259
    lift_to_drag: 1.5963107441089925
    lift_coefficient: 1.4187455609820825
    aero_power_W: 0.05022268019841849
    damping_power_W: 0.0008992946330067493
    input_power_W: 0.05112219507467541
    rotation_amplitude_deg: 66.82085457712796
    alpha_midstroke_deg: 24.793651870390335
    flip_phase_deg: -12.95260075731789
    flip_duration: 0.1595
    floquet_multipliers:
    - [-0.11666747949605259, 0.2157842647187255]
    - [-0.11666747949605259, -0.2157842647187255]
    - [0.003933675381060623, 0.0]
    - [2.9900303959049604e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.308172797496486e-06}
  stable: true
  collocation_multipliers:
  - [-0.11666747949605259, 0.2157842647187255]
  - [-0.11666747949605259, -0.2157842647187255]
  - [0.003933675381060623, 0.0]
  - [2.9900303959049604e-08, 0.0]
  arclength: 3.5844902737559234
  newton_iterations: 5
- parameter: 7.499789708521302
  frequency_hz: 7.49978970852
  initial_state: [1.078349027227997, -1.0498368273925054, 26.477108026398117, 24.187147567020258]
  metrics:
    stroke_amplitude_deg: 69.21839394341252
    mean_lift_N: 0.02015082375917359
    mean_lift_gf: 2.0548121692090153
    mean_drag_N: 0.012601356473528127
    lift_to_drag: 1.5990995732487014
    lift_coefficient: 1.418613757057865
    aero_power_W: 0.05122410877566416
    damping_power_W: 0.0009059015998609596
    input_power_W: 0.05213022519571895
    rotation_amplitude_deg: 66.837460155579
    alpha_midstroke_deg: 24.811356068569314
    flip_phase_deg: -13.012428770852285
    flip_duration: 0.16075
    floquet_multipliers:
    - [-0.07112621077245046, 0.2535707411772209]
    - [-0.07112621077245046, -0.2535707411772209]
    - [0.00037513847872034896, 0.0]
    - [2.7383346862228683e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.120837633482662e-06}
  stable: true
  collocation_multipliers:
  - [-0.07112621077245046, 0.2535707411772209]
  - [-0.07112621077245046, -0.2535707411772209]
  - [0.00037513847872034896, 0.0]
  - [2.7383346862228683e-07, 0.0]
  arclength: 3.6132087930996972
  newton_iterations: 4
- parameter: 7.525281387206602
  frequency_hz: 7.52528138721
  initial_state: [1.0807065318549598, -1.0561971672914587, 27.067859688924788, 22.42937201235208]
  metrics:
    stroke_amplitude_deg: 69.64128976894828
    mean_lift_N: 0.020503582867869623
    mean_lift_gf: 2.0907835874503142
    mean_drag_N: 0.01278120178989529
    lift_to_drag: 1.6041983535601152
    lift_coefficient: 1.4163260070660046
    aero_power_W: 0.05254202559339325
    damping_power_W: 0.0009193653969352487
    input_power_W: 0.053461608896258714
    rotation_amplitude_deg: 66.86720283797163
    alpha_midstroke_deg: 25.036927476428243
    flip_phase_deg: -13.164179301394787
    flip_duration: 0.16
    floquet_multipliers:
    - [-0.04441973097183811, 0.27580606352689185]
    - [-0.04441973097183811, -0.27580606352689185]
    - [0.0016691206271065662, 0.0]
    - [5.0757872699637186e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.075932893034345e-06}
  stable: true
  collocation_multipliers:
  - [-0.04441973097183811, 0.27580606352689185]
  - [-0.04441973097183811, -0.27580606352689185]
  - [0.0016691206271065662, 0.0]
  - [5.0757872699637186e-08, 0.0]
  arclength: 3.6505428682466032
  newton_iterations: 3
- parameter: 7.55779872027092
  frequency_hz: 7.55779872027
  initial_state: [1.0843346386670403, -1.0692330781182695, 27.87244945127282, 20.324143151953162]
  metrics:
    stroke_amplitude_deg: 70.24572479720338
    mean_lift_N: 0.02097356842620889
    mean_lift_gf: 2.1387087768207174
    mean_drag_N: 0.013010409745819676
    lift_to_drag: 1.6120605604253029
    lift_coefficient: 1.4117391525888159
    aero_power_W: 0.05430409163797646
    damping_power_W: 0.0009405568534553196
    input_power_W: 0.05524487723146644
    rotation_amplitude_deg: 66.90630043554067
    alpha_midstroke_deg: 24.99493026478053
    flip_phase_deg: -13.389050502334914
    flip_duration: 0.1575
    floquet_multipliers:
    - [-0.021251253366692792, 0.291520359077281]
    - [-0.021251253366692792, -0.291520359077281]
    - [0.0015216102662975045, 0.0]
    - [4.34672252075316e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.140475029041025e-06}
  stable: true
  collocation_multipliers:
  - [-0.021251253366692792, 0.291520359077281]
  - [-0.021251253366692792, -0.291520359077281]
  - [0.0015216102662975045, 0.0]
  - [4.34672252075316e-08, 0.0]
  arclength: 3.699077165937581
  newton_iterations: 4
- parameter: 7.600632348570243
  frequency_hz: 7.60063234857
  initial_state: [1.089605323633744, -1.0893284726152983, 28.984103428341598, 18.07152017758533]
  metrics:
    stroke_amplitude_deg: 71.10093025414363
    mean_lift_N: 0.021619309077491145
    mean_lift_gf: 2.204555997969862
    mean_drag_N: 0.013316340028431857
    lift_to_drag: 1.623517350212711
    lift_coefficient: 1.4044437971946495
    aero_power_W: 0.0567294065924419
    damping_power_W: 0.0009712081420354939
    input_power_W: 0.05770086388422558
    rotation_amplitude_deg: 66.96367152882362
    alpha_midstroke_deg: 24.95460446957438
    flip_phase_deg: -13.658201849731672
    flip_duration: 0.153
    floquet_multipliers:
    - [-0.003846079238492797, 0.2992938579837058]
    - [-0.003846079238492797, -0.2992938579837058]
    - [2.3502447103704977e-05, 0.0]
    - [2.2463553905224804e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.317955250869265e-06}
  stable: true
  collocation_multipliers:
  - [-0.003846079238492797, 0.2992938579837058]
  - [-0.003846079238492797, -0.2992938579837058]
  - [2.3502447103704977e-05, 0.0]
  - [2.2463553905224804e-06, 0.0]
  arclength: 3.762171752935852
  newton_iterations: 4
- parameter: 7.633353232933539
  frequency_hz: 7.63335323293
  initial_state: [1.0923966101753517, -1.09414882284017, 29.77729110641204, 17.85886382129381]
  metrics:
    stroke_amplitude_deg: 71.6485941626791
    mean_lift_N: 0.022108344858686863
    mean_lift_gf: 2.2544237694510216
    mean_drag_N: 0.013565609775120738
    lift_to_drag: 1.6297346912656636
    lift_coefficient: 1.402241238417686
    aero_power_W: 0.05853761476234507
    damping_power_W: 0.0009855791465888807
    input_power_W: 0.05952343681708439
    rotation_amplitude_deg: 66.99315513518445
    alpha_midstroke_deg: 24.95046459133696
    flip_phase_deg: -13.655989234747297
    flip_duration: 0.15275
    floquet_multipliers:
    - [-0.10304813843466587, 0.2427867424975602]
    - [-0.10304813843466587, -0.2427867424975602]
    - [0.025609939618262384, 0.0]
    - [2.2604004259793648e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.080882479741217e-06}
  stable: true
  collocation_multipliers:
  - [-0.10304813843466587, 0.2427867424975602]
  - [-0.10304813843466587, -0.2427867424975602]
  - [0.025609939618262384, 0.0]
  - [2.2604004259793648e-09, 0.0]
  arclength: 3.803183234484728
  newton_iterations: 4
- parameter: 7.653634088180292
  frequency_hz: 7.65363408818
  initial_state: [1.0926889802063715, -1.0883244792868634, 30.212002107469242, 17.40043850374249]
  metrics:
    stroke_amplitude_deg: 71.88535316791163
    mean_lift_N: 0.02239195224027559
    mean_lift_gf: 2.283343673963646
    mean_drag_N: 0.013725243479384757
    lift_to_drag: 1.6314429885275394
    lift_coefficient: 1.4034221231614292
    aero_power_W: 0.059612213001868
    damping_power_W: 0.000988726497070339
    input_power_W: 0.060601161164940534
    rotation_amplitude_deg: 67.00496646976055
    alpha_midstroke_deg: 24.94283725036447
    flip_phase_deg: -13.620161107988844
    flip_duration: 0.155
    floquet_multipliers:
    - [-0.05557356112674047, 0.2441849025041404]
    - [-0.05557356112674047, -0.2441849025041404]
    - [0.0004901430936357059, 0.0]
    - [1.2924073738158428e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.6577847343350823e-06}
  stable: true
  collocation_multipliers:
  - [-0.05557356112674047, 0.2441849025041404]
  - [-0.05557356112674047, -0.2441849025041404]
  - [0.0004901430936357059, 0.0]
  - [1.2924073738158428e-07, 0.0]
  arclength: 3.8298406974914974
  newton_iterations: 5
- parameter: 7.679533954750624
  frequency_hz: 7.67953395475
  initial_state: [1.0938100679527964, -1.0894357479424646, 30.838450962229842, 15.722321205639567]
  metrics:
    stroke_amplitude_deg: 72.28405166014312
    mean_lift_N: 0.02277260216022161
    mean_lift_gf: 2.3221591634474166
    mean_drag_N: 0.013924668664188613
    lift_to_drag: 1.6354142931090392
    lift_coefficient: 1.4020726738723805
    aero_power_W: 0.061106290555941876
    damping_power_W: 0.00100083088486405
    input_power_W: 0.06210659146311576
    rotation_amplitude_deg: 67.03028264722396
    alpha_midstroke_deg: 24.953407149868713
    flip_phase_deg: -13.732833887084274
    flip_duration: 0.15525
    floquet_multipliers:
    - [-0.017546084160069805, 0.266259325468687]
    - [-0.017546084160069805, -0.266259325468687]
    - [0.0015205162809096395, 0.0]
    - [3.283918923813718e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.53335656786826e-06}
  stable: true
  collocation_multipliers:
  - [-0.017546084160069805, 0.266259325468687]
  - [-0.017546084160069805, -0.266259325468687]
  - [0.0015205162809096395, 0.0]
  - [3.283918923813718e-08, 0.0]
  arclength: 3.864495399400298
  newton_iterations: 7
- parameter: 7.6935599754880775
  frequency_hz: 7.69355997549
  initial_state: [1.094619889643679, -1.0922003360015535, 31.196676050646847, 14.733453969228567]
  metrics:
    stroke_amplitude_deg: 72.52489584914215
    mean_lift_N: 0.02298555618248103
    mean_lift_gf: 2.3438744303590964
    mean_drag_N: 0.014030499354838622
    lift_to_drag: 1.6382564583885695
    lift_coefficient: 1.4006791792740383
    aero_power_W: 0.061948335994454616
    damping_power_W: 0.0010092019958269675
    input_power_W: 0.06295700527954433
    rotation_amplitude_deg: 67.04663255677988
    alpha_midstroke_deg: 24.95669790486943
    flip_phase_deg: -13.817223811939497
    flip_duration: 0.1545
    floquet_multipliers:
    - [-0.005791324342802361, 0.27259707695113944]
    - [-0.005791324342802361, -0.27259707695113944]
    - [0.002229369871756297, 0.0]
    - [2.1914609130909517e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.461500589007198e-06}
  stable: true
  collocation_multipliers:
  - [-0.005791324342802361, 0.27259707695113944]
  - [-0.005791324342802361, -0.27259707695113944]
  - [0.002229369871756297, 0.0]
  - [2.1914609130909517e-08, 0.0]
  arclength: 3.8852882205455783
  newton_iterations: 3
- parameter: 7.711808439711285
  frequency_hz: 7.71180843971
  initial_state: [1.0957854041199633, -1.0970209821011434, 31.67628696040202, 13.445046277129645]
  metrics:
    stroke_amplitude_deg: 72.85444920211555
    mean_lift_N: 0.023268287296859137
    mean_lift_gf: 2.3727049804835634
    mean_drag_N: 0.01416832798195494
    lift_to_drag: 1.6422747501677037
    lift_coefficient: 1.3984674546534759
    aero_power_W: 0.06307121844614583
    damping_power_W: 0.0010211915734464506
    input_power_W: 0.06409187463551932
    rotation_amplitude_deg: 67.06866351365649
    alpha_midstroke_deg: 24.95941242775289
    flip_phase_deg: -13.935596208794307
    flip_duration: 0.15325
    floquet_multipliers:
    - [0.006686772069763144, 0.2783772498809301]
    - [0.006686772069763144, -0.2783772498809301]
    - [0.0024470345363193226, 0.0]
    - [1.7597821195392027e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -8.353384512427162e-06}
  stable: true
  collocation_multipliers:
  - [0.006686772069763144, 0.2783772498809301]
  - [0.006686772069763144, -0.2783772498809301]
  - [0.0024470345363193226, 0.0]
  - [1.7597821195392027e-08, 0.0]
  arclength: 3.912318888034443
  newton_iterations: 3
- parameter: 7.735671318088049
  frequency_hz: 7.73567131809
  initial_state: [1.0976568627807393, -1.1052242811179327, 32.31648606333178, 11.801259868788646]
  metrics:
    stroke_amplitude_deg: 73.31413641620982
    mean_lift_N: 0.02364570924502219
    mean_lift_gf: 2.4111913084511216
    mean_drag_N: 0.014344886019808519
    lift_to_drag: 1.6483720548473082
    lift_coefficient: 1.3947406294911537
    aero_power_W: 0.06456033192471777
    damping_power_W: 0.0010381907896503352
    input_power_W: 0.06560461057278275
    rotation_amplitude_deg: 67.09947391943906
    alpha_midstroke_deg: 24.91250508192816
    flip_phase_deg: -14.099550171284081
    flip_duration: 0.151
    floquet_multipliers:
    - [0.020415268662340752, 0.28386974982552066]
    - [0.020415268662340752, -0.28386974982552066]
    - [0.0016210455274931967, 0.0]
    - [2.351628209987001e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.279619772886633e-05}
  stable: true
  collocation_multipliers:
  - [0.020415268662340752, 0.28386974982552066]
  - [0.020415268662340752, -0.28386974982552066]
  - [0.0016210455274931967, 0.0]
  - [2.351628209987001e-08, 0.0]
  arclength: 3.9474587557699663
  newton_iterations: 6
- parameter: 7.7600298578012
  frequency_hz: 7.7600298578
  initial_state: [1.0993591843130635, -1.1136709142113244, 32.98847269115666, 10.44462021206739]
  metrics:
    stroke_amplitude_deg: 73.78524467987914
    mean_lift_N: 0.02404026463754131
    mean_lift_gf: 2.451424761518083
    mean_drag_N: 0.01453242671636883
    lift_to_drag: 1.6542498446225211
    lift_coefficient: 1.391188526157079
    aero_power_W: 0.06613428141013569
    damping_power_W: 0.0010557242826606291
    input_power_W: 0.0671961464693798
    rotation_amplitude_deg: 67.1298923586553
    alpha_midstroke_deg: 24.90523915354328
    flip_phase_deg: -14.23628664225563
    flip_duration: 0.14900000000000002
    floquet_multipliers:
    - [0.02614039194534714, 0.28442373419494105]
    - [0.02614039194534714, -0.28442373419494105]
    - [0.00011331343337813861, 0.0]
    - [2.800242183940477e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.138584436942246e-05}
  stable: true
  collocation_multipliers:
  - [0.02614039194534714, 0.28442373419494105]
  - [0.02614039194534714, -0.28442373419494105]
  - [0.00011331343337813861, 0.0]
  - [2.800242183940477e-07, 0.0]
  arclength: 3.9825986235054898
  newton_iterations: 3
- parameter: 7.798109538918943
  frequency_hz: 7.79810953892
  initial_state: [1.1004210181901364, -1.1163209401264105, 33.96178896877086, 10.851874610946643]
  metrics:
    stroke_amplitude_deg: 74.37374466787445
    mean_lift_N: 0.02464387500905727
    mean_lift_gf: 2.512975889733729
    mean_drag_N: 0.014844812679663597
    lift_to_drag: 1.6601000996676594
    lift_coefficient: 1.3899641815383101
    aero_power_W: 0.06848555344147574
    damping_power_W: 0.0010707550176018586
    input_power_W: 0.06956248915587056
    rotation_amplitude_deg: 67.15880152918517
    alpha_midstroke_deg: 24.8856396988244
    flip_phase_deg: -14.201942518098212
    flip_duration: 0.14950000000000002
    floquet_multipliers:
    - [-0.0598797948801303, 0.24409880030920983]
    - [-0.0598797948801303, -0.24409880030920983]
    - [0.019260735179546667, 0.0]
    - [1.5532378174922927e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.885100099155876e-05}
  stable: true
  collocation_multipliers:
  - [-0.0598797948801303, 0.24409880030920983]
  - [-0.0598797948801303, -0.24409880030920983]
  - [0.019260735179546667, 0.0]
  - [1.5532378174922927e-09, 0.0]
  arclength: 4.02828045156167
  newton_iterations: 6
- parameter: 7.836521647375443
  frequency_hz: 7.83652164738
  initial_state: [1.1001494622156838, -1.112184530133892, 34.924908970918025, 9.6079765204666]
  metrics:
    stroke_amplitude_deg: 74.91091560956642
    mean_lift_N: 0.02523818596837128
    mean_lift_gf: 2.573578741810025
    mean_drag_N: 0.01515699385565637
    lift_to_drag: 1.6651181763824991
    lift_coefficient: 1.3894208810049558
    aero_power_W: 0.07089686380306982
    damping_power_W: 0.001085398368106166
    input_power_W: 0.07198848503900672
    rotation_amplitude_deg: 67.19404150288463
    alpha_midstroke_deg: 24.915880221805836
    flip_phase_deg: -14.27478796416626
    flip_duration: 0.15075
    floquet_multipliers:
    - [0.009686593948932856, 0.25821655873950783]
    - [0.009686593948932856, -0.25821655873950783]
    - [0.00130051423329504, 0.0]
    - [2.9150598472337013e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.644254462860465e-05}
  stable: true
  collocation_multipliers:
  - [0.009686593948932856, 0.25821655873950783]
  - [0.009686593948932856, -0.25821655873950783]
  - [0.00130051423329504, 0.0]
  - [2.9150598472337013e-08, 0.0]
  arclength: 4.073962279617851
  newton_iterations: 4
- parameter: 7.881069856994188
  frequency_hz: 7.88106985699
  initial_state: [1.1006049735017853, -1.1174391418210299, 36.146687621169576, 6.642607643265164]
  metrics:
    stroke_amplitude_deg: 75.67252863808181
    mean_lift_N: 0.025964530960554854
    mean_lift_gf: 2.6476453182845163
    mean_drag_N: 0.015512212843607714
    lift_to_drag: 1.6738121905833918
    lift_coefficient: 1.3849886229400035
    aero_power_W: 0.07393398418717133
    damping_power_W: 0.0011139451574136336
    input_power_W: 0.07505422561822098
    rotation_amplitude_deg: 67.24642732292531
    alpha_midstroke_deg: 24.863546219129997
    flip_phase_deg: -14.532106467034767
    flip_duration: 0.1485
    floquet_multipliers:
    - [0.03892631720806623, 0.2674497391844568]
    - [0.03892631720806623, -0.2674497391844568]
    - [0.0030633695712777706, 0.0]
    - [1.0273236647920273e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.38896622295728e-05}
  stable: true
  collocation_multipliers:
  - [0.03892631720806623, 0.2674497391844568]
  - [0.03892631720806623, -0.2674497391844568]
  - [0.0030633695712777706, 0.0]
  - [1.0273236647920273e-08, 0.0]
  arclength: 4.133348656090886
  newton_iterations: 4
- parameter: 7.939770969342009
  frequency_hz: 7.93977096934
  initial_state: [1.1009984643096495, -1.1293499821359192, 37.82602120712038, 3.4852910637516703]
  metrics:
    stroke_amplitude_deg: 76.72708156279029
    mean_lift_N: 0.026961443883178168
    mean_lift_gf: 2.7493021452971367
    mean_drag_N: 0.015991336574803772
    lift_to_drag: 1.6860031528358352
    lift_coefficient: 1.3782957244073457
    aero_power_W: 0.07813129645715583
    damping_power_W: 0.0011544209784292649
    input_power_W: 0.07929213697932395
    rotation_amplitude_deg: 67.31572788164321
    alpha_midstroke_deg: 24.83883213007197
    flip_phase_deg: -14.815342122530257
    flip_duration: 0.14450000000000002
    floquet_multipliers:
    - [0.0384526086329087, 0.26452184545139457]
    - [0.0384526086329087, -0.26452184545139457]
    - [0.002388557029685684, 0.0]
    - [4.926014365138229e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.096065995211567e-05}
  stable: true
  collocation_multipliers:
  - [0.0384526086329087, 0.26452184545139457]
  - [0.0384526086329087, -0.26452184545139457]
  - [0.002388557029685684, 0.0]
  - [4.926014365138229e-09, 0.0]
  arclength: 4.210550945505831
  newton_iterations: 5
- parameter: 7.960672132336033
  frequency_hz: 7.96067213234
  initial_state: [1.100211824029433, -1.1302878308001278, 38.378130028786586, 4.791645850566133]
  metrics:
    stroke_amplitude_deg: 77.01058443766703
    mean_lift_N: 0.02730904150387927
    mean_lift_gf: 2.7847472382392837
    mean_drag_N: 0.016175662058082137
    lift_to_drag: 1.6882796763322812
    lift_coefficient: 1.3785379143285998
    aero_power_W: 0.07953963001605777
    damping_power_W: 0.001160640884423136
    input_power_W: 0.08070668768151759
    rotation_amplitude_deg: 67.32984770902215
    alpha_midstroke_deg: 24.876650036637944
    flip_phase_deg: -14.75187936827453
    flip_duration: 0.14525000000000002
    floquet_multipliers:
    - [-0.02270808021661257, 0.2498209497159189]
    - [-0.02270808021661257, -0.2498209497159189]
    - [0.025383161466238344, 0.0]
    - [5.341625381231331e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.95074264726488e-05}
  stable: true
  collocation_multipliers:
  - [-0.02270808021661257, 0.2498209497159189]
  - [-0.02270808021661257, -0.2498209497159189]
  - [0.025383161466238344, 0.0]
  - [5.341625381231331e-11, 0.0]
  arclength: 4.235641689565688
  newton_iterations: 4
- parameter: 7.987420148730674
  frequency_hz: 7.98742014873
  initial_state: [1.0986254363176418, -1.12681061823856, 39.07528593927246, 5.616057260062218]
  metrics:
    stroke_amplitude_deg: 77.35099538625683
    mean_lift_N: 0.027743519834529037
    mean_lift_gf: 2.829051698034399
    mean_drag_N: 0.016406583671246606
    lift_to_drag: 1.6909991982761776
    lift_coefficient: 1.378888844410971
    aero_power_W: 0.0813574869697442
    damping_power_W: 0.0011689507424537185
    input_power_W: 0.0825328984646857
    rotation_amplitude_deg: 67.34882810668007
    alpha_midstroke_deg: 24.856888109177632
    flip_phase_deg: -14.742904090653791
    flip_duration: 0.14675000000000002
    floquet_multipliers:
    - [0.021464706093081896, 0.2450579210067986]
    - [0.021464706093081896, -0.2450579210067986]
    - [-3.7899650877071736e-06, 2.79991550212e-06]
    - [-3.7899650877071736e-06, -2.79991550212e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.828093533576304e-05}
  stable: true
  collocation_multipliers:
  - [0.021464706093081896, 0.2450579210067986]
  - [0.021464706093081896, -0.2450579210067986]
  - [-3.7899650877071736e-06, 2.79991550212e-06]
  - [-3.7899650877071736e-06, -2.79991550212e-06]
  arclength: 4.268259656843503
  newton_iterations: 4
- parameter: 8.020735486870178
  frequency_hz: 8.02073548687
  initial_state: [1.0968787664187674, -1.1256273994685269, 40.008335702174826, 4.409806357028661]
  metrics:
    stroke_amplitude_deg: 77.85824764302559
    mean_lift_N: 0.02830340518923132
    mean_lift_gf: 2.88614411539428
    mean_drag_N: 0.016687293887788186
    lift_to_drag: 1.6961051551889932
    lift_coefficient: 1.3769355792582696
    aero_power_W: 0.0837997417122734
    damping_power_W: 0.0011877724867750802
    input_power_W: 0.08499067641036605
    rotation_amplitude_deg: 67.38275009063976
    alpha_midstroke_deg: 24.85092439374563
    flip_phase_deg: -14.882242615726483
    flip_duration: 0.14625
    floquet_multipliers:
    - [0.04881573716452794, 0.249830819477528]
    - [0.04881573716452794, -0.249830819477528]
    - [0.0028900617015156804, 0.0]
    - [2.5369285949953354e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.720656725092184e-05}
  stable: true
  collocation_multipliers:
  - [0.04881573716452794, 0.249830819477528]
  - [0.04881573716452794, -0.249830819477528]
  - [0.0028900617015156804, 0.0]
  - [2.5369285949953354e-09, 0.0]
  arclength: 4.310663014304661
  newton_iterations: 7
- parameter: 8.039776163436123
  frequency_hz: 8.03977616344
  initial_state: [1.0959249392620807, -1.1260184837688185, 40.555809878182856, 3.4109329403433204]
  metrics:
    stroke_amplitude_deg: 78.16765728658454
    mean_lift_N: 0.028629575803141773
    mean_lift_gf: 2.919404261714426
    mean_drag_N: 0.01684595282422793
    lift_to_drag: 1.6994928159816867
    lift_coefficient: 1.3752617896746364
    aero_power_W: 0.08523881587352089
    damping_power_W: 0.0012002116268736076
    input_power_W: 0.08644217189723728
    rotation_amplitude_deg: 67.40730816581275
    alpha_midstroke_deg: 24.830813626276104
    flip_phase_deg: -14.984293522977385
    flip_duration: 0.14550000000000002
    floquet_multipliers:
    - [0.05837428078528168, 0.2517251695960543]
    - [0.05837428078528168, -0.2517251695960543]
    - [0.0037140397004360066, 0.0]
    - [4.946059517888127e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.6375726960251656e-05}
  stable: true
  collocation_multipliers:
  - [0.05837428078528168, 0.2517251695960543]
  - [0.05837428078528168, -0.2517251695960543]
  - [0.0037140397004360066, 0.0]
  - [4.946059517888127e-09, 0.0]
  arclength: 4.336105028781357
  newton_iterations: 3
- parameter: 8.064620969398591
  frequency_hz: 8.0646209694
  initial_state: [1.0946227676334925, -1.1273236821721324, 41.28283171097819, 1.9931730213778835]
  metrics:
    stroke_amplitude_deg: 78.58312674635016
    mean_lift_N: 0.029061446334294482
    mean_lift_gf: 2.9634427999668063
    mean_drag_N: 0.017053573971148556
    lift_to_drag: 1.7041264419681756
    lift_coefficient: 1.3727873364948635
    aero_power_W: 0.08715832845797766
    damping_power_W: 0.0012174773886095116
    input_power_W: 0.08837893123863584
    rotation_amplitude_deg: 67.43702045325551
    alpha_midstroke_deg: 24.84633926193487
    flip_phase_deg: -15.122114815102645
    flip_duration: 0.144
    floquet_multipliers:
    - [0.06803776414423868, 0.25251199197976254]
    - [0.06803776414423868, -0.25251199197976254]
    - [0.0033195203082702286, 0.0]
    - [5.26515435442689e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.53635420214306e-05}
  stable: true
  collocation_multipliers:
  - [0.06803776414423868, 0.25251199197976254]
  - [0.06803776414423868, -0.25251199197976254]
  - [0.0033195203082702286, 0.0]
  - [5.26515435442689e-09, 0.0]
  arclength: 4.369179647601061
  newton_iterations: 3
- parameter: 8.097576412784353
  frequency_hz: 8.09757641278
  initial_state: [1.0926738778325464, -1.1299813798891978, 42.262135479065726, 0.10610510607413062]
  metrics:
    stroke_amplitude_deg: 79.13806986297585
    mean_lift_N: 0.029643254758423776
    mean_lift_gf: 3.022770748259984
    mean_drag_N: 0.017332546804296182
    lift_to_drag: 1.7102653806811683
    lift_coefficient: 1.369485505417072
    aero_power_W: 0.0897530549743377
    damping_power_W: 0.001240565545275754
    input_power_W: 0.0909967175291006
    rotation_amplitude_deg: 67.47498665256524
    alpha_midstroke_deg: 24.841349372651393
    flip_phase_deg: -15.281359743657266
    flip_duration: 0.14200000000000002
    floquet_multipliers:
    - [0.07282682627183015, 0.2511719407048278]
    - [0.07282682627183015, -0.2511719407048278]
    - [0.000260449581988576, 0.0]
    - [4.901346428004459e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.403429894216299e-05}
  stable: true
  collocation_multipliers:
  - [0.07282682627183015, 0.2511719407048278]
  - [0.07282682627183015, -0.2511719407048278]
  - [0.000260449581988576, 0.0]
  - [4.901346428004459e-08, 0.0]
  arclength: 4.412176652066676
  newton_iterations: 4
- parameter: 8.14609480099499
  frequency_hz: 8.14609480099
  initial_state: [1.0882244233540772, -1.134353176530266, 43.66830228777395, -0.558716448013461]
  metrics:
    stroke_amplitude_deg: 79.80341082541689
    mean_lift_N: 0.030490534603781188
    mean_lift_gf: 3.1091692477840227
    mean_drag_N: 0.01776912400351568
    lift_to_drag: 1.715927841898595
    lift_coefficient: 1.3687867203429842
    aero_power_W: 0.0934183968263214
    damping_power_W: 0.0012604914264014498
    input_power_W: 0.09468193106286477
    rotation_amplitude_deg: 67.51217238167176
    alpha_midstroke_deg: 24.812253187894306
    flip_phase_deg: -15.238169477695287
    flip_duration: 0.14275000000000002
    floquet_multipliers:
    - [0.024789968470108614, 0.23708754553294448]
    - [0.024789968470108614, -0.23708754553294448]
    - [0.009836957252422828, 0.0]
    - [8.18207415017963e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.213717873893827e-05}
  stable: true
  collocation_multipliers:
  - [0.024789968470108614, 0.23708754553294448]
  - [0.024789968470108614, -0.23708754553294448]
  - [0.009836957252422828, 0.0]
  - [8.18207415017963e-10, 0.0]
  arclength: 4.468072757871975
  newton_iterations: 6
- parameter: 8.193211989262753
  frequency_hz: 8.19321198926
  initial_state: [1.08286386445916, -1.133738963815946, 44.97285064278852, 3.841170435160027]
  metrics:
    stroke_amplitude_deg: 80.44116295222653
    mean_lift_N: 0.03130384945543269
    mean_lift_gf: 3.1921042818325005
    mean_drag_N: 0.01818078642274665
    lift_to_drag: 1.7218094271360724
    lift_coefficient: 1.367241564283525
    aero_power_W: 0.09708968410040922
    damping_power_W: 0.0012835312379003059
    input_power_W: 0.09837622138372923
    rotation_amplitude_deg: 67.55489221518297
    alpha_midstroke_deg: 24.819807925881257
    flip_phase_deg: -15.351352807865828
    flip_duration: 0.14300000000000002
    floquet_multipliers:
    - [0.0684170171038933, 0.23585580023721586]
    - [0.0684170171038933, -0.23585580023721586]
    - [0.002239581630457561, 0.0]
    - [6.112754070133588e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.055662615846223e-05}
  stable: true
  collocation_multipliers:
  - [0.0684170171038933, 0.23585580023721586]
  - [0.0684170171038933, -0.23585580023721586]
  - [0.002239581630457561, 0.0]
  - [6.112754070133588e-09, 0.0]
  arclength: 4.523968863677275
  newton_iterations: 4
- parameter: 8.251814564069086
  frequency_hz: 8.25181456407
  initial_state: [1.0757183894075013, -1.132219819305453, 46.70953899744423, 3.3870857468739204]
  metrics:
    stroke_amplitude_deg: 81.32163879712851
    mean_lift_N: 0.03234530289433447
    mean_lift_gf: 3.2983029775034765
    mean_drag_N: 0.018685278455113006
    lift_to_drag: 1.7310581146562232
    lift_coefficient: 1.3627388266167924
    aero_power_W: 0.10194758467817817
    damping_power_W: 0.0013221659407780032
    input_power_W: 0.10327270656232855
    rotation_amplitude_deg: 67.62183893919644
    alpha_midstroke_deg: 24.772115914738013
    flip_phase_deg: -15.629634466663054
    flip_duration: 0.14075000000000001
    floquet_multipliers:
    - [0.08942454237264119, 0.23473795398388064]
    - [0.08942454237264119, -0.23473795398388064]
    - [0.0036859710849314335, 0.0]
    - [3.107190105247875e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8622696845746733e-05}
  stable: true
  collocation_multipliers:
  - [0.08942454237264119, 0.23473795398388064]
  - [0.08942454237264119, -0.23473795398388064]
  - [0.0036859710849314335, 0.0]
  - [3.107190105247875e-09, 0.0]
  arclength: 4.596633801224164
  newton_iterations: 4
- parameter: 8.33323934323003
  frequency_hz: 8.33323934323
  initial_state: [1.063513457513592, -1.131906788661182, 49.160427469195746, 1.129080513249888]
  metrics:
    stroke_amplitude_deg: 82.45312419505159
    mean_lift_N: 0.033816914375935106
    mean_lift_gf: 3.4483655862027405
    mean_drag_N: 0.019416415485534102
    lift_to_drag: 1.7416661896800607
    lift_coefficient: 1.3589535294607917
    aero_power_W: 0.10876908928257129
    damping_power_W: 0.0013674989627786064
    input_power_W: 0.11013947578919348
    rotation_amplitude_deg: 67.6975681111739
    alpha_midstroke_deg: 24.737503592256953
    flip_phase_deg: -15.763861783043657
    flip_duration: 0.1395
    floquet_multipliers:
    - [0.052098661751502254, 0.23073305370192687]
    - [0.052098661751502254, -0.23073305370192687]
    - [0.02007367707649423, 0.0]
    - [9.207787202819661e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6217156227529394e-05}
  stable: true
  collocation_multipliers:
  - [0.052098661751502254, 0.23073305370192687]
  - [0.052098661751502254, -0.23073305370192687]
  - [0.02007367707649423, 0.0]
  - [9.207787202819661e-10, 0.0]
  arclength: 4.69109822003512
  newton_iterations: 6
- parameter: 8.374355912165457
  frequency_hz: 8.37435591217
  initial_state: [1.0559183322800778, -1.1321925185214574, 50.391368741384824, 0.20158263449195477]
  metrics:
    stroke_amplitude_deg: 82.94004068918034
    mean_lift_N: 0.03454476711120246
    mean_lift_gf: 3.5225859096839858
    mean_drag_N: 0.019789217975621328
    lift_to_drag: 1.745635787819344
    lift_coefficient: 1.358512137751796
    aero_power_W: 0.11217212284393817
    damping_power_W: 0.0013852007048410504
    input_power_W: 0.11356017463373572
    rotation_amplitude_deg: 67.73011553802819
    alpha_midstroke_deg: 24.759349968402613
    flip_phase_deg: -15.788382979302748
    flip_duration: 0.14025
    floquet_multipliers:
    - [0.08156561350490912, 0.22029326575104724]
    - [0.08156561350490912, -0.22029326575104724]
    - [0.00015113517902313193, 0.0]
    - [5.462054669190276e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5106380521985357e-05}
  stable: true
  collocation_multipliers:
  - [0.08156561350490912, 0.22029326575104724]
  - [0.08156561350490912, -0.22029326575104724]
  - [0.00015113517902313193, 0.0]
  - [5.462054669190276e-08, 0.0]
  arclength: 4.738330429440598
  newton_iterations: 4
- parameter: 8.4263014768872
  frequency_hz: 8.42630147689
  initial_state: [1.0457882094900401, -1.1325741051122804, 51.97341101059629, -0.47588188021581945]
  metrics:
    stroke_amplitude_deg: 83.61375696265814
    mean_lift_N: 0.03547475224700002
    mean_lift_gf: 3.6174180017641113
    mean_drag_N: 0.020245892069556196
    lift_to_drag: 1.7521950687637768
    lift_coefficient: 1.3558213866028461
    aero_power_W: 0.11669460974281703
    damping_power_W: 0.0014162258894293922
    input_power_W: 0.1181136499666358
    rotation_amplitude_deg: 67.78146670473113
    alpha_midstroke_deg: 24.749977494875772
    flip_phase_deg: -15.972914621748908
    flip_duration: 0.139
    floquet_multipliers:
    - [0.10058343481273803, 0.21707844171076682]
    - [0.10058343481273803, -0.21707844171076682]
    - [0.003915393193587954, 0.0]
    - [1.8289044614198309e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.382734248046886e-05}
  stable: true
  collocation_multipliers:
  - [0.10058343481273803, 0.21707844171076682]
  - [0.10058343481273803, -0.21707844171076682]
  - [0.003915393193587954, 0.0]
  - [1.8289044614198309e-09, 0.0]
  arclength: 4.79973230166772
  newton_iterations: 4
- parameter: 8.493991471162634
  frequency_hz: 8.49399147116
  initial_state: [1.0312804370673518, -1.132938487776364, 54.05086260184093, -0.676847051891015]
  metrics:
    stroke_amplitude_deg: 84.50388103513639
    mean_lift_N: 0.036701200279824035
    mean_lift_gf: 3.7424808961086646
    mean_drag_N: 0.020838964712542395
    lift_to_drag: 1.7611815551342913
    lift_coefficient: 1.3514994924444341
    aero_power_W: 0.12278336595530634
    damping_power_W: 0.0014606568242434008
    input_power_W: 0.12424679760257575
    rotation_amplitude_deg: 67.8535898236403
    alpha_midstroke_deg: 24.67025955517784
    flip_phase_deg: -16.241270474386326
    flip_duration: 0.137
    floquet_multipliers:
    - [0.11292035559295477, 0.2122914912877688]
    - [0.11292035559295477, -0.2122914912877688]
    - [0.002012153499183668, 0.0]
    - [2.412424838048474e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.2333155296934225e-05}
  stable: true
  collocation_multipliers:
  - [0.11292035559295477, 0.2122914912877688]
  - [0.11292035559295477, -0.2122914912877688]
  - [0.002012153499183668, 0.0]
  - [2.412424838048474e-09, 0.0]
  arclength: 4.879554735562977
  newton_iterations: 4
- parameter: 8.587255513454645
  frequency_hz: 8.58725551345
  initial_state: [1.0080493974473348, -1.133296958969561, 56.86973460129584, 0.012637189932178437]
  metrics:
    stroke_amplitude_deg: 85.56778437596145
    mean_lift_N: 0.03839588223166921
    mean_lift_gf: 3.915290362322425
    mean_drag_N: 0.021690251086427605
    lift_to_drag: 1.7701907681324602
    lift_coefficient: 1.349173733055638
    aero_power_W: 0.13110009109290519
    damping_power_W: 0.0015080704932218724
    input_power_W: 0.1326108722265048
    rotation_amplitude_deg: 67.92880683294374
    alpha_midstroke_deg: 24.682397790719435
    flip_phase_deg: -16.3037115469322
    flip_duration: 0.13675
    floquet_multipliers:
    - [0.09233769348213813, 0.20691858273103705]
    - [0.09233769348213813, -0.20691858273103705]
    - [0.007395928398024935, 0.0]
    - [2.9351540066790183e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0440559150518656e-05}
  stable: true
  collocation_multipliers:
  - [0.09233769348213813, 0.20691858273103705]
  - [0.09233769348213813, -0.20691858273103705]
  - [0.007395928398024935, 0.0]
  - [2.9351540066790183e-10, 0.0]
  arclength: 4.9833238996268125
  newton_iterations: 6
- parameter: 8.679169259744135
  frequency_hz: 8.67916925974
  initial_state: [0.9817321399152066, -1.134016224234019, 59.61571876481334, 3.3165664496158795]
  metrics:
    stroke_amplitude_deg: 86.54123354714635
    mean_lift_N: 0.040035356902253336
    mean_lift_gf: 4.0824702525585534
    mean_drag_N: 0.022505539245139313
    lift_to_drag: 1.7789112478564613
    lift_coefficient: 1.3463370491136613
    aero_power_W: 0.1394560780448484
    damping_power_W: 0.001557702210973405
    input_power_W: 0.14101645302839955
    rotation_amplitude_deg: 68.00774174418947
    alpha_midstroke_deg: 24.86492417179243
    flip_phase_deg: -16.495383937862897
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.12073567250111861, 0.19472757678502464]
    - [0.12073567250111861, -0.19472757678502464]
    - [0.002718436620687157, 0.0]
    - [1.8883477086227798e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8953622221581716e-05}
  stable: true
  collocation_multipliers:
  - [0.12073567250111861, 0.19472757678502464]
  - [0.12073567250111861, -0.19472757678502464]
  - [0.002718436620687157, 0.0]
  - [1.8883477086227798e-09, 0.0]
  arclength: 5.087093063690648
  newton_iterations: 4
- parameter: 8.79790462760153
  frequency_hz: 8.7979046276
  initial_state: [0.943328280037216, -1.136934028447002, 63.22079074848556, 5.03262668775841]
  metrics:
    stroke_amplitude_deg: 87.7705986602182
    mean_lift_N: 0.04214367330376438
    mean_lift_gf: 4.297458694229363
    mean_drag_N: 0.02353184268129644
    lift_to_drag: 1.7909210882690874
    lift_coefficient: 1.340875134355551
    aero_power_W: 0.15061667085593716
    damping_power_W: 0.0016313167008719523
    input_power_W: 0.15225032259247007
    rotation_amplitude_deg: 68.1227796537971
    alpha_midstroke_deg: 24.815194342221794
    flip_phase_deg: -16.861228317345812
    flip_duration: 0.134
    floquet_multipliers:
    - [0.13592868122664864, 0.18435692172284554]
    - [0.13592868122664864, -0.18435692172284554]
    - [0.0018312968211744432, 0.0]
    - [1.6594175919922069e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.533681913569304e-05}
  stable: true
  collocation_multipliers:
  - [0.13592868122664864, 0.18435692172284554]
  - [0.13592868122664864, -0.18435692172284554]
  - [0.0018312968211744432, 0.0]
  - [1.6594175919922069e-09, 0.0]
  arclength: 5.221992976973634
  newton_iterations: 8
- parameter: 8.869251894895411
  frequency_hz: 8.8692518949
  initial_state: [0.9177468671939731, -1.1377597327993798, 65.44906161119928, -1.6492229949473676]
  metrics:
    stroke_amplitude_deg: 88.43484666240079
    mean_lift_N: 0.04339868256994817
    mean_lift_gf: 4.425434023845877
    mean_drag_N: 0.024149258615926653
    lift_to_drag: 1.7971020667825535
    lift_coefficient: 1.3383456266310367
    aero_power_W: 0.15733308807642418
    damping_power_W: 0.001672897350361238
    input_power_W: 0.1590081933774283
    rotation_amplitude_deg: 68.18488441346932
    alpha_midstroke_deg: 24.79762298148483
    flip_phase_deg: -17.005204623231307
    flip_duration: 0.133
    floquet_multipliers:
    - [0.13584687057266615, 0.18044973453075713]
    - [0.13584687057266615, -0.18044973453075713]
    - [0.002210127452061895, 0.0]
    - [6.911149303416968e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3885766487778534e-05}
  stable: true
  collocation_multipliers:
  - [0.13584687057266615, 0.18044973453075713]
  - [0.13584687057266615, -0.18044973453075713]
  - [0.002210127452061895, 0.0]
  - [6.911149303416968e-10, 0.0]
  arclength: 5.302932924943425
  newton_iterations: 5
- parameter: 8.964232425167719
  frequency_hz: 8.96423242517
  initial_state: [0.8807354486229825, -1.1354753260462236, 68.26915119555812, -5.86367066690926]
  metrics:
    stroke_amplitude_deg: 89.18637878719042
    mean_lift_N: 0.0450431355193549
    mean_lift_gf: 4.593121557244818
    mean_drag_N: 0.02497906320084002
    lift_to_drag: 1.8032355800212772
    lift_coefficient: 1.33695844127273
    aero_power_W: 0.16611034780335798
    damping_power_W: 0.0017195346986261207
    input_power_W: 0.1678319275946408
    rotation_amplitude_deg: 68.25163750034528
    alpha_midstroke_deg: 24.813032990168438
    flip_phase_deg: -17.045760491743483
    flip_duration: 0.13375
    floquet_multipliers:
    - [0.13248090613862978, 0.17445729865702206]
    - [0.13248090613862978, -0.17445729865702206]
    - [0.006223897663536882, 0.0]
    - [2.554015738533036e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.218536118846617e-05}
  stable: true
  collocation_multipliers:
  - [0.13248090613862978, 0.17445729865702206]
  - [0.13248090613862978, -0.17445729865702206]
  - [0.006223897663536882, 0.0]
  - [2.554015738533036e-10, 0.0]
  arclength: 5.4081548573041545
  newton_iterations: 6
- parameter: 9.058773717091947
  frequency_hz: 9.05877371709
  initial_state: [0.840779808693739, -1.1349874818636914, 70.85411173785725, 4.599384753864089]
  metrics:
    stroke_amplitude_deg: 89.86310200142648
    mean_lift_N: 0.04662880580142047
    mean_lift_gf: 4.754814926750773
    mean_drag_N: 0.025771184385208392
    lift_to_drag: 1.8093388764927505
    lift_coefficient: 1.3349507060830004
    aero_power_W: 0.17485079352315838
    damping_power_W: 0.001768980783608271
    input_power_W: 0.17662167171715001
    rotation_amplitude_deg: 68.32531375462956
    alpha_midstroke_deg: 24.810525084866537
    flip_phase_deg: -17.174625697648224
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.14594884605050695, 0.1624299471110339]
    - [0.14594884605050695, -0.1624299471110339]
    - [1.3770912366705611e-05, 0.0]
    - [1.6057802057848458e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0742794838899554e-05}
  stable: true
  collocation_multipliers:
  - [0.14594884605050695, 0.1624299471110339]
  - [0.14594884605050695, -0.1624299471110339]
  - [1.3770912366705611e-05, 0.0]
  - [1.6057802057848458e-07, 0.0]
  arclength: 5.513376789664884
  newton_iterations: 8
- parameter: 9.113976063938813
  frequency_hz: 9.11397606394
  initial_state: [0.8161104869157001, -1.1374812104165875, 72.39352673587808, 7.651999729316101]
  metrics:
    stroke_amplitude_deg: 90.2284588566493
    mean_lift_N: 0.04753215001858617
    mean_lift_gf: 4.846930401165145
    mean_drag_N: 0.026219152527516276
    lift_to_drag: 1.8128789619993435
    lift_coefficient: 1.3335127856177478
    aero_power_W: 0.1799440968051916
    damping_power_W: 0.0017992367216270349
    input_power_W: 0.18174515078977352
    rotation_amplitude_deg: 68.36834447702428
    alpha_midstroke_deg: 24.7712840486826
    flip_phase_deg: -17.27566011594428
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.15199336608434633, 0.15659785305330895]
    - [0.15199336608434633, -0.15659785305330895]
    - [0.0006609059936632959, 0.0]
    - [3.3384836330892115e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.998962541674993e-06}
  stable: true
  collocation_multipliers:
  - [0.15199336608434633, 0.15659785305330895]
  - [0.15199336608434633, -0.15659785305330895]
  - [0.0006609059936632959, 0.0]
  - [3.3384836330892115e-09, 0.0]
  arclength: 5.576509949081321
  newton_iterations: 5
- parameter: 9.186493306591682
  frequency_hz: 9.18649330659
  initial_state: [0.7821664712162921, -1.1391393230830344, 74.54966336098342, -2.8643227687362467]
  metrics:
    stroke_amplitude_deg: 90.66745996921874
    mean_lift_N: 0.04869193659644273
    mean_lift_gf: 4.965195718868597
    mean_drag_N: 0.026793394354152
    lift_to_drag: 1.8173112354798469
    lift_coefficient: 1.3315797888169874
    aero_power_W: 0.186581008279307
    damping_power_W: 0.0018393859335524912
    input_power_W: 0.18842211329701214
    rotation_amplitude_deg: 68.42428100976356
    alpha_midstroke_deg: 24.756128372376587
    flip_phase_deg: -17.414010829695055
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.15870820869634664, 0.14921410719829728]
    - [0.15870820869634664, -0.14921410719829728]
    - [0.0016776237788596721, 0.0]
    - [1.1899819997288865e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.123579619083458e-06}
  stable: true
  collocation_multipliers:
  - [0.15870820869634664, 0.14921410719829728]
  - [0.15870820869634664, -0.14921410719829728]
  - [0.0016776237788596721, 0.0]
  - [1.1899819997288865e-09, 0.0]
  arclength: 5.65858305632269
  newton_iterations: 6
- parameter: 9.259354424444014
  frequency_hz: 9.25935442444
  initial_state: [0.7463428448391407, -1.135843656664446, 76.5591329121919, -7.191402063799437]
  metrics:
    stroke_amplitude_deg: 91.0577594616364
    mean_lift_N: 0.049823246499610084
    mean_lift_gf: 5.080557223884822
    mean_drag_N: 0.027353942099016874
    lift_to_drag: 1.821428382032028
    lift_coefficient: 1.3296864950688132
    aero_power_W: 0.1931522861112372
    damping_power_W: 0.0018796226556231114
    input_power_W: 0.19503353743040844
    rotation_amplitude_deg: 68.4772035342913
    alpha_midstroke_deg: 24.778437826089462
    flip_phase_deg: -17.551111693010036
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.1645884583396547, 0.1420455140002353]
    - [0.1645884583396547, -0.1420455140002353]
    - [0.002355676749194193, 0.0]
    - [8.344474183600911e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.350684551958951e-06}
  stable: true
  collocation_multipliers:
  - [0.1645884583396547, 0.1420455140002353]
  - [0.1645884583396547, -0.1420455140002353]
  - [0.002355676749194193, 0.0]
  - [8.344474183600911e-10, 0.0]
  arclength: 5.740656163564059
  newton_iterations: 7
- parameter: 9.300980347772981
  frequency_hz: 9.30098034777
  initial_state: [0.7251711252979061, -1.1347475155567344, 77.56827661404301, -0.08748379596594838]
  metrics:
    stroke_amplitude_deg: 91.25709511970021
    mean_lift_N: 0.050452846751140916
    mean_lift_gf: 5.144758582302918
    mean_drag_N: 0.02766644665440123
    lift_to_drag: 1.823611372337719
    lift_coefficient: 1.3286405808473365
    aero_power_W: 0.1968496428754223
    damping_power_W: 0.0019024257296706907
    input_power_W: 0.19875364890137842
    rotation_amplitude_deg: 68.50901072464679
    alpha_midstroke_deg: 24.78830295009134
    flip_phase_deg: -17.627045891687274
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.16778008386967208, 0.1378855943305634]
    - [0.16778008386967208, -0.1378855943305634]
    - [0.0025971329253709364, 0.0]
    - [7.397376754145268e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.951030303878404e-06}
  stable: true
  collocation_multipliers:
  - [0.16778008386967208, 0.1378855943305634]
  - [0.16778008386967208, -0.1378855943305634]
  - [0.0025971329253709364, 0.0]
  - [7.397376754145268e-10, 0.0]
  arclength: 5.78990002790888
  newton_iterations: 5
- parameter: 9.356093760828271
  frequency_hz: 9.35609376083
  initial_state: [0.6964548623780932, -1.1368527576039593, 78.89656533200352, 9.545708115803961]
  metrics:
    stroke_amplitude_deg: 91.49591089301272
    mean_lift_N: 0.051267283448480166
    mean_lift_gf: 5.2278080127750215
    mean_drag_N: 0.028072414799918254
    lift_to_drag: 1.8262512795525327
    lift_coefficient: 1.327273354168115
    aero_power_W: 0.20166842205469415
    damping_power_W: 0.0019323051241835882
    input_power_W: 0.2036068714690189
    rotation_amplitude_deg: 68.54630580529675
    alpha_midstroke_deg: 24.764540503447037
    flip_phase_deg: -17.725973680722998
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.1717989724051423, 0.13221579131067174]
    - [0.1717989724051423, -0.13221579131067174]
    - [0.0028398695578233627, 0.0]
    - [6.335260510058459e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.0177223866910103e-05}
  stable: true
  collocation_multipliers:
  - [0.1717989724051423, 0.13221579131067174]
  - [0.1717989724051423, -0.13221579131067174]
  - [0.0028398695578233627, 0.0]
  - [6.335260510058459e-10, 0.0]
  arclength: 5.853917051557147
  newton_iterations: 8
- parameter: 9.38766560501793
  frequency_hz: 9.38766560502
  initial_state: [0.6795875235185307, -1.1391149927306903, 79.72225137593496, 9.104009795810457]
  metrics:
    stroke_amplitude_deg: 91.61736423054133
    mean_lift_N: 0.05172249292461812
    mean_lift_gf: 5.274226461086927
    mean_drag_N: 0.028299323318985978
    lift_to_drag: 1.827693628628836
    lift_coefficient: 1.3265426291520608
    aero_power_W: 0.20438649898231245
    damping_power_W: 0.001949291057926598
    input_power_W: 0.20634193656270775
    rotation_amplitude_deg: 68.56929452976242
    alpha_midstroke_deg: 24.764850836311183
    flip_phase_deg: -17.779800987800705
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.17402836743490913, 0.12897302115579545]
    - [0.17402836743490913, -0.12897302115579545]
    - [0.002894323249777875, 0.0]
    - [6.410388550466832e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9788042949891873e-05}
  stable: true
  collocation_multipliers:
  - [0.17402836743490913, 0.12897302115579545]
  - [0.17402836743490913, -0.12897302115579545]
  - [0.002894323249777875, 0.0]
  - [6.410388550466832e-10, 0.0]
  arclength: 5.892327265746108
  newton_iterations: 4
- parameter: 9.428904874002152
  frequency_hz: 9.428904874
  initial_state: [0.6571155227460307, -1.1407342898387742, 80.87304746665659, 0.3465953786826135]
  metrics:
    stroke_amplitude_deg: 91.76036132413462
    mean_lift_N: 0.05230457941463843
    mean_lift_gf: 5.33358276420984
    mean_drag_N: 0.028590057430676455
    lift_to_drag: 1.829467448306587
    lift_coefficient: 1.3256215233238837
    aero_power_W: 0.20788451783016876
    damping_power_W: 0.0019712938633309764
    input_power_W: 0.2098619752426308
    rotation_amplitude_deg: 68.59875942531679
    alpha_midstroke_deg: 24.74249300015081
    flip_phase_deg: -17.848100221647123
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.17689738519491455, 0.12463557000589515]
    - [0.17689738519491455, -0.12463557000589515]
    - [0.002949730091070727, 0.0]
    - [6.477704690200029e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9369537401666793e-05}
  stable: true
  collocation_multipliers:
  - [0.17689738519491455, 0.12463557000589515]
  - [0.17689738519491455, -0.12463557000589515]
  - [0.002949730091070727, 0.0]
  - [6.477704690200029e-10, 0.0]
  arclength: 5.942260544191757
  newton_iterations: 4
- parameter: 9.483533281124867
  frequency_hz: 9.48353328112
  initial_state: [0.6265913417043015, -1.1382954141550998, 82.3268209263056, -10.824553711897197]
  metrics:
    stroke_amplitude_deg: 91.92242106294148
    mean_lift_N: 0.05305271354203762
    mean_lift_gf: 5.409871214128945
    mean_drag_N: 0.028964923900320228
    lift_to_drag: 1.8316192966573297
    lift_coefficient: 1.3244541221841002
    aero_power_W: 0.21241802748936592
    damping_power_W: 0.0020000756299438935
    input_power_W: 0.21442428803504193
    rotation_amplitude_deg: 68.63097208735442
    alpha_midstroke_deg: 24.75936928584707
    flip_phase_deg: -17.93510807131077
    flip_duration: 0.132
    floquet_multipliers:
    - [0.18042214888978722, 0.11906853439477422]
    - [0.18042214888978722, -0.11906853439477422]
    - [0.0030416048410558966, 0.0]
    - [5.763384550857481e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8844287131828114e-05}
  stable: true
  collocation_multipliers:
  - [0.18042214888978722, 0.11906853439477422]
  - [0.18042214888978722, -0.11906853439477422]
  - [0.0030416048410558966, 0.0]
  - [5.763384550857481e-10, 0.0]
  arclength: 6.0071738061710995
  newton_iterations: 5
- parameter: 9.557821843769895
  frequency_hz: 9.55782184377
  initial_state: [0.5838692172251887, -1.1347658070666102, 83.88534364448167, 2.3930326354936393]
  metrics:
    stroke_amplitude_deg: 92.09258407811109
    mean_lift_N: 0.054025577766325286
    mean_lift_gf: 5.509075756382178
    mean_drag_N: 0.029454805603451952
    lift_to_drag: 1.8341855143662453
    lift_coefficient: 1.3229542034961035
    aero_power_W: 0.2183794348753871
    damping_power_W: 0.002038506256772462
    input_power_W: 0.22042416148093372
    rotation_amplitude_deg: 68.68077570202811
    alpha_midstroke_deg: 24.752834403347865
    flip_phase_deg: -18.04740517680939
    flip_duration: 0.132
    floquet_multipliers:
    - [0.18545750270866806, 0.11051056695836992]
    - [0.18545750270866806, -0.11051056695836992]
    - [0.0029548547023260517, 0.0]
    - [5.048155977659526e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8219904444030543e-05}
  stable: true
  collocation_multipliers:
  - [0.18545750270866806, 0.11051056695836992]
  - [0.18545750270866806, -0.11051056695836992]
  - [0.0029548547023260517, 0.0]
  - [5.048155977659526e-10, 0.0]
  arclength: 6.091561046744245
  newton_iterations: 9
- parameter: 9.598000768511694
  frequency_hz: 9.59800076851
  initial_state: [0.5602276271866753, -1.1372218243302608, 84.69053628868042, 12.349106023945147]
  metrics:
    stroke_amplitude_deg: 92.159852004018
    mean_lift_N: 0.0545292349049066
    mean_lift_gf: 5.560434491381521
    mean_drag_N: 0.0297095903411568
    lift_to_drag: 1.835408508792767
    lift_coefficient: 1.3221991610885329
    aero_power_W: 0.22149632404387443
    damping_power_W: 0.0020589738234015513
    input_power_W: 0.22356154010094512
    rotation_amplitude_deg: 68.70443145735523
    alpha_midstroke_deg: 24.752342313982002
    flip_phase_deg: -18.105309454224525
    flip_duration: 0.132
    floquet_multipliers:
    - [0.18778211882849416, 0.1054013036144923]
    - [0.18778211882849416, -0.1054013036144923]
    - [0.00298110012728468, 0.0]
    - [-6.581492315914902e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.792176895149413e-05}
  stable: true
  collocation_multipliers:
  - [0.18778211882849416, 0.1054013036144923]
  - [0.18778211882849416, -0.1054013036144923]
  - [0.00298110012728468, 0.0]
  - [-6.581492315914902e-10, 0.0]
  arclength: 6.142193391088133
  newton_iterations: 5
- parameter: 9.651315256498656
  frequency_hz: 9.6513152565
  initial_state: [0.5282686444568506, -1.1419418075599328, 85.96677705774225, 6.385515793265889]
  metrics:
    stroke_amplitude_deg: 92.22232501762541
    mean_lift_N: 0.05517170377374189
    mean_lift_gf: 5.625948083570015
    mean_drag_N: 0.030035998626998274
    lift_to_drag: 1.836852653340783
    lift_coefficient: 1.3212464365975354
    aero_power_W: 0.2255050294988934
    damping_power_W: 0.0020857709288467953
    input_power_W: 0.22759707509051338
    rotation_amplitude_deg: 68.73687995851365
    alpha_midstroke_deg: 24.743268243776562
    flip_phase_deg: -18.179396479790597
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.19154402548817806, 0.09937867464632012]
    - [0.19154402548817806, -0.09937867464632012]
    - [0.0027771439984801373, 0.0]
    - [6.426730450783005e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7569171399496867e-05}
  stable: true
  collocation_multipliers:
  - [0.19154402548817806, 0.09937867464632012]
  - [0.19154402548817806, -0.09937867464632012]
  - [0.0027771439984801373, 0.0]
  - [6.426730450783005e-10, 0.0]
  arclength: 6.208015438735187
  newton_iterations: 5
- parameter: 9.683431003667804
  frequency_hz: 9.68343100367
  initial_state: [0.5086734700923399, -1.142095080736073, 86.79461361387963, -5.591944772991989]
  metrics:
    stroke_amplitude_deg: 92.24533669705836
    mean_lift_N: 0.055543926410146015
    mean_lift_gf: 5.6639042292878825
    mean_drag_N: 0.030226011004339932
    lift_to_drag: 1.837620134597677
    lift_coefficient: 1.3206927151582002
    aero_power_W: 0.22784532983086203
    damping_power_W: 0.002101691916060257
    input_power_W: 0.22995331733556937
    rotation_amplitude_deg: 68.75589528833027
    alpha_midstroke_deg: 24.747179556601118
    flip_phase_deg: -18.222639482787937
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.19358764727904715, 0.09530639886762593]
    - [0.19358764727904715, -0.09530639886762593]
    - [0.002658522050514739, 0.0]
    - [6.402772438043778e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.737768134865869e-05}
  stable: true
  collocation_multipliers:
  - [0.19358764727904715, 0.09530639886762593]
  - [0.19358764727904715, -0.09530639886762593]
  - [0.002658522050514739, 0.0]
  - [6.402772438043778e-10, 0.0]
  arclength: 6.250799769705773
  newton_iterations: 4
- parameter: 9.726542154680354
  frequency_hz: 9.72654215468
  initial_state: [0.48189383683395215, -1.1382066772252915, 87.76620496756523, -14.860992833764394]
  metrics:
    stroke_amplitude_deg: 92.25630605626637
    mean_lift_N: 0.0560242045689078
    mean_lift_gf: 5.71287897181074
    mean_drag_N: 0.030470373385616107
    lift_to_drag: 1.8386451606580796
    lift_coefficient: 1.3200160161403443
    aero_power_W: 0.23089299053198414
    damping_power_W: 0.0021229255069370504
    input_power_W: 0.23301856508232055
    rotation_amplitude_deg: 68.77746933573437
    alpha_midstroke_deg: 24.719495954073587
    flip_phase_deg: -18.278486868311557
    flip_duration: 0.132
    floquet_multipliers:
    - [0.1962874713941385, 0.08939015477658387]
    - [0.1962874713941385, -0.08939015477658387]
    - [0.0024297771822339312, 0.0]
    - [4.5970709021988205e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1368379160777484e-05}
  stable: true
  collocation_multipliers:
  - [0.1962874713941385, 0.08939015477658387]
  - [0.1962874713941385, -0.08939015477658387]
  - [0.0024297771822339312, 0.0]
  - [4.5970709021988205e-10, 0.0]
  arclength: 6.306419399967534
  newton_iterations: 6
- parameter: 9.770264814286625
  frequency_hz: 9.77026481429
  initial_state: [0.454415224647529, -1.1343770948122016, 88.48305972239011, -4.940254771343585]
  metrics:
    stroke_amplitude_deg: 92.24923829966913
    mean_lift_N: 0.056490355041930375
    mean_lift_gf: 5.760413091313586
    mean_drag_N: 0.03071061127222758
    lift_to_drag: 1.839440919660759
    lift_coefficient: 1.3193153870207153
    aero_power_W: 0.23386971101950282
    damping_power_W: 0.0021440942547165482
    input_power_W: 0.23601643620223045
    rotation_amplitude_deg: 68.79947730292582
    alpha_midstroke_deg: 24.75993121581199
    flip_phase_deg: -18.334712419690714
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.19907028740996857, 0.08347629514906728]
    - [0.19907028740996857, -0.08347629514906728]
    - [0.0021101530704650427, 0.0]
    - [7.531793558522908e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1147223699387861e-05}
  stable: true
  collocation_multipliers:
  - [0.19907028740996857, 0.08347629514906728]
  - [0.19907028740996857, -0.08347629514906728]
  - [0.0021101530704650427, 0.0]
  - [7.531793558522908e-10, 0.0]
  arclength: 6.362039030229295
  newton_iterations: 6
- parameter: 9.813001330987753
  frequency_hz: 9.81300133099
  initial_state: [0.4272872245890794, -1.1356253048246487, 89.09706532529715, 12.069356150253766]
  metrics:
    stroke_amplitude_deg: 92.22380048372317
    mean_lift_N: 0.05692467957972067
    mean_lift_gf: 5.804701868601477
    mean_drag_N: 0.03093735408190059
    lift_to_drag: 1.8399983214150675
    lift_coefficient: 1.3186314202779437
    aero_power_W: 0.23666368342145117
    damping_power_W: 0.0021645285134558197
    input_power_W: 0.23883236682420414
    rotation_amplitude_deg: 68.82500286810144
    alpha_midstroke_deg: 24.73256072685596
    flip_phase_deg: -18.38948155462404
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.20178184297990054, 0.07716126137072805]
    - [0.20178184297990054, -0.07716126137072805]
    - [0.001745961440319684, 0.0]
    - [1.155821833344706e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7396675971531863e-05}
  stable: true
  collocation_multipliers:
  - [0.20178184297990054, 0.07716126137072805]
  - [0.20178184297990054, -0.07716126137072805]
  - [0.001745961440319684, 0.0]
  - [1.155821833344706e-09, 0.0]
  arclength: 6.417658660491056
  newton_iterations: 7
- parameter: 9.836922601620353
  frequency_hz: 9.83692260162
  initial_state: [0.4119496916600219, -1.138568277290403, 89.49200869841735, 17.599073686159304]
  metrics:
    stroke_amplitude_deg: 92.20009636494866
    mean_lift_N: 0.05715722466030792
    mean_lift_gf: 5.828414867493784
    mean_drag_N: 0.03105850511542782
    lift_to_drag: 1.8403082971277962
    lift_coefficient: 1.3182641617499324
    aero_power_W: 0.2381737793037649
    damping_power_W: 0.00217587129864853
    input_power_W: 0.2403537710362816
    rotation_amplitude_deg: 68.83629970922719
    alpha_midstroke_deg: 24.741212593765535
    flip_phase_deg: -18.41968764579287
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.2032871792496773, 0.07331329198792773]
    - [0.2032871792496773, -0.07331329198792773]
    - [0.0014819362600766487, 0.0]
    - [1.3243535078799537e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.714320457886234e-05}
  stable: true
  collocation_multipliers:
  - [0.2032871792496773, 0.07331329198792773]
  - [0.2032871792496773, -0.07331329198792773]
  - [0.0014819362600766487, 0.0]
  - [1.3243535078799537e-09, 0.0]
  arclength: 6.451030438648113
  newton_iterations: 4
- parameter: 9.868168649235482
  frequency_hz: 9.86816864924
  initial_state: [0.39175050936576666, -1.1427430924500261, 90.13421867579301, 13.297385742770114]
  metrics:
    stroke_amplitude_deg: 92.15979212969202
    mean_lift_N: 0.05744981901135837
    mean_lift_gf: 5.858251187852974
    mean_drag_N: 0.031211563431337176
    lift_to_drag: 1.840658163047268
    lift_coefficient: 1.3177867509442347
    aero_power_W: 0.24008709502054643
    damping_power_W: 0.002190595231166462
    input_power_W: 0.2422817991475204
    rotation_amplitude_deg: 68.85124406796974
    alpha_midstroke_deg: 24.766214812045384
    flip_phase_deg: -18.459387014616343
    flip_duration: 0.1325
    floquet_multipliers:
    - [0.20524717677190926, 0.06806695553236759]
    - [0.20524717677190926, -0.06806695553236759]
    - [0.001114408553567609, 0.0]
    - [1.7602589946216013e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.695916004410611e-05}
  stable: true
  collocation_multipliers:
  - [0.20524717677190926, 0.06806695553236759]
  - [0.20524717677190926, -0.06806695553236759]
  - [0.001114408553567609, 0.0]
  - [1.7602589946216013e-09, 0.0]
  arclength: 6.494413750252286
  newton_iterations: 3
- parameter: 9.909164108373867
  frequency_hz: 9.90916410837
  initial_state: [0.3649060403220437, -1.1440000331874343, 91.09085335858325, -7.148155358439869]
  metrics:
    stroke_amplitude_deg: 92.09051662411913
    mean_lift_N: 0.05781380763804152
    mean_lift_gf: 5.895367698249812
    mean_drag_N: 0.031402938546672116
    lift_to_drag: 1.8410317732563999
    lift_coefficient: 1.3171653083198422
    aero_power_W: 0.2424921900801181
    damping_power_W: 0.0022098164392870146
    input_power_W: 0.24470609136823102
    rotation_amplitude_deg: 68.87315393618968
    alpha_midstroke_deg: 24.742565572504045
    flip_phase_deg: -18.512543228650152
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.20782711664351544, 0.06037459774675432]
    - [0.20782711664351544, -0.06037459774675432]
    - [0.0006064303192248625, 0.0]
    - [3.303427040869668e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.669287757839795e-05}
  stable: true
  collocation_multipliers:
  - [0.20782711664351544, 0.06037459774675432]
  - [0.20782711664351544, -0.06037459774675432]
  - [0.0006064303192248625, 0.0]
  - [3.303427040869668e-09, 0.0]
  arclength: 6.550812055337711
  newton_iterations: 4
- parameter: 9.970554235688288
  frequency_hz: 9.97055423569
  initial_state: [0.32400913882905424, -1.135570727586597, 92.13237436902806, -17.026581137773743]
  metrics:
    stroke_amplitude_deg: 91.95171294030384
    mean_lift_N: 0.05831384047947893
    mean_lift_gf: 5.946356857793327
    mean_drag_N: 0.03166819763117901
    lift_to_drag: 1.841400674538733
    lift_coefficient: 1.3162123674546784
    aero_power_W: 0.24586121930248012
    damping_power_W: 0.00223854048930869
    input_power_W: 0.2481017433513936
    rotation_amplitude_deg: 68.90060825866412
    alpha_midstroke_deg: 24.461192975719953
    flip_phase_deg: -18.59743074060211
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.21162656948957848, 0.047020237465237806]
    - [0.21162656948957848, -0.047020237465237806]
    - [2.2529112040826612e-05, 0.0]
    - [9.225977528452902e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.994944243413033e-06}
  stable: true
  collocation_multipliers:
  - [0.21162656948957848, 0.047020237465237806]
  - [0.21162656948957848, -0.047020237465237806]
  - [2.2529112040826612e-05, 0.0]
  - [9.225977528452902e-08, 0.0]
  arclength: 6.624129851948764
  newton_iterations: 8
- parameter: 10.000620847193204
  frequency_hz: 10.0006208472
  initial_state: [0.3039793664379651, -1.1329200279435403, 92.40408694543368, -3.7470314776858005]
  metrics:
    stroke_amplitude_deg: 91.87337427768155
    mean_lift_N: 0.05854142169021363
    mean_lift_gf: 5.969563682828859
    mean_drag_N: 0.03178506674113986
    lift_to_drag: 1.8417901137971389
    lift_coefficient: 1.3156566871033066
    aero_power_W: 0.24740849894776093
    damping_power_W: 0.002252328002141675
    input_power_W: 0.24966778833927813
    rotation_amplitude_deg: 68.91449230505214
    alpha_midstroke_deg: 24.48271247543182
    flip_phase_deg: -18.643241791919138
    flip_duration: 0.133
    floquet_multipliers:
    - [0.2135203369311817, 0.03873289642105719]
    - [0.2135203369311817, -0.03873289642105719]
    - [6.381268356354957e-05, 0.0]
    - [3.376444414396292e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.788260921376982e-05}
  stable: true
  collocation_multipliers:
  - [0.2135203369311817, 0.03873289642105719]
  - [0.2135203369311817, -0.03873289642105719]
  - [6.381268356354957e-05, 0.0]
  - [3.376444414396292e-08, 0.0]
  arclength: 6.668120529915396
  newton_iterations: 7
- parameter: 10.016841135675222
  frequency_hz: 10.0168411357
  initial_state: [0.29304035708054765, -1.1329869044758374, 92.53771789797575, 4.668693136096455]
  metrics:
    stroke_amplitude_deg: 91.82517673521626
    mean_lift_N: 0.05865691247982976
    mean_lift_gf: 5.981340465890978
    mean_drag_N: 0.03184677174489081
    lift_to_drag: 1.8418479885403174
    lift_coefficient: 1.3153661232879517
    aero_power_W: 0.248212875892983
    damping_power_W: 0.0022599490116944686
    input_power_W: 0.25047981459377977
    rotation_amplitude_deg: 68.9220114739497
    alpha_midstroke_deg: 24.495514468469345
    flip_phase_deg: -18.669805831826547
    flip_duration: 0.133
    floquet_multipliers:
    - [0.21457039815064308, 0.03330105448250284]
    - [0.21457039815064308, -0.03330105448250284]
    - [0.00027269773544550324, 0.0]
    - [8.423553913621056e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.790519912211265e-05}
  stable: true
  collocation_multipliers:
  - [0.21457039815064308, 0.03330105448250284]
  - [0.21457039815064308, -0.03330105448250284]
  - [0.00027269773544550324, 0.0]
  - [8.423553913621056e-09, 0.0]
  arclength: 6.694514936695375
  newton_iterations: 4
- parameter: 10.037850385204006
  frequency_hz: 10.0378503852
  initial_state: [0.27857222144549026, -1.1349967617946193, 92.6985451590933, 16.66651867160799]
  metrics:
    stroke_amplitude_deg: 91.75191095524565
    mean_lift_N: 0.05879438617324095
    mean_lift_gf: 5.995358881293913
    mean_drag_N: 0.03192614527961643
    lift_to_drag: 1.8415748490244084
    lift_coefficient: 1.3150333255174338
    aero_power_W: 0.2492197968731118
    damping_power_W: 0.0022704588643443447
    input_power_W: 0.25148578861871196
    rotation_amplitude_deg: 68.93029115709531
    alpha_midstroke_deg: 24.504524557405123
    flip_phase_deg: -18.708199058727615
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.21591368784352433, 0.024018626365867494]
    - [0.21591368784352433, -0.024018626365867494]
    - [0.0010761909654995517, 0.0]
    - [1.8843566576625554e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.7762907274882217e-05}
  stable: true
  collocation_multipliers:
  - [0.21591368784352433, 0.024018626365867494]
  - [0.21591368784352433, -0.024018626365867494]
  - [0.0010761909654995517, 0.0]
  - [1.8843566576625554e-09, 0.0]
  arclength: 6.728827665509348
  newton_iterations: 6
- parameter: 10.066490980643259
  frequency_hz: 10.0664909806
  initial_state: [0.25910486574878383, -1.1403379279568318, 93.03500638488536, 24.42965216905826]
  metrics:
    stroke_amplitude_deg: 91.65351471720037
    mean_lift_N: 0.058976935434555997
    mean_lift_gf: 6.013973725436922
    mean_drag_N: 0.032023614770887665
    lift_to_drag: 1.8416701504969175
    lift_coefficient: 1.3144386110766706
    aero_power_W: 0.2505393606154963
    damping_power_W: 0.0022842483465875547
    input_power_W: 0.25281915825529766
    rotation_amplitude_deg: 68.9443848497125
    alpha_midstroke_deg: 24.455901004744998
    flip_phase_deg: -18.765214865561454
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.23099702526575377, 0.0]
    - [0.20417039342241536, 0.0]
    - [0.002962816782715248, 0.0]
    - [2.978915189241754e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.760430980356904e-05}
  stable: true
  collocation_multipliers:
  - [0.23099702526575377, 0.0]
  - [0.20417039342241536, 0.0]
  - [0.002962816782715248, 0.0]
  - [2.978915189241754e-10, 0.0]
  arclength: 6.763140394323321
  newton_iterations: 4
- parameter: 10.1021775129073
  frequency_hz: 10.1021775129
  initial_state: [0.23470197970522735, -1.1462528218591954, 93.71064681466046, 10.083319100421315]
  metrics:
    stroke_amplitude_deg: 91.52010862302382
    mean_lift_N: 0.05918413830358108
    mean_lift_gf: 6.035102537928965
    mean_drag_N: 0.0321331033837988
    lift_to_drag: 1.8418432106193996
    lift_coefficient: 1.3135749417470794
    aero_power_W: 0.25209181300383887
    damping_power_W: 0.0023017195572338648
    input_power_W: 0.25438893347769964
    rotation_amplitude_deg: 68.96153207145795
    alpha_midstroke_deg: 24.44461450404182
    flip_phase_deg: -18.8478763094412
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.25282732742188946, 0.0]
    - [0.1879759105022107, 0.0]
    - [0.007419795462410903, 0.0]
    - [2.489286685926247e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.8078944355879965e-05}
  stable: true
  collocation_multipliers:
  - [0.25282732742188946, 0.0]
  - [0.1879759105022107, 0.0]
  - [0.007419795462410903, 0.0]
  - [2.489286685926247e-10, 0.0]
  arclength: 6.8077469417814855
  newton_iterations: 6
- parameter: 10.137594776794424
  frequency_hz: 10.1375947768
  initial_state: [0.21014822229490615, -1.1449968952783467, 94.45325708514576, -17.840734477579964]
  metrics:
    stroke_amplitude_deg: 91.37306321055576
    mean_lift_N: 0.05936400195287026
    mean_lift_gf: 6.05344352585952
    mean_drag_N: 0.03222774440636409
    lift_to_drag: 1.8420154139346938
    lift_coefficient: 1.312591289269315
    aero_power_W: 0.25352207102578517
    damping_power_W: 0.0023197527338549608
    input_power_W: 0.2558372523694719
    rotation_amplitude_deg: 68.9788090102883
    alpha_midstroke_deg: 24.45290215329315
    flip_phase_deg: -18.948849524889834
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.26853635236663576, 0.0]
    - [0.1787431572979035, 0.0]
    - [0.01366171692510444, 0.0]
    - [9.390647221877818e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.7868352344613517e-05}
  stable: true
  collocation_multipliers:
  - [0.26853635236663576, 0.0]
  - [0.1787431572979035, 0.0]
  - [0.01366171692510444, 0.0]
  - [9.390647221877818e-11, 0.0]
  arclength: 6.8523534892396505
  newton_iterations: 3
- parameter: 10.190666058776864
  frequency_hz: 10.1906660588
  initial_state: [0.17312259773116756, -1.1332815904869684, 94.96508002070892, -20.369813409983593]
  metrics:
    stroke_amplitude_deg: 91.12558386461026
    mean_lift_N: 0.059593127081359706
    mean_lift_gf: 6.076807786691654
    mean_drag_N: 0.032346600706156706
    lift_to_drag: 1.8423304390688886
    lift_coefficient: 1.3110611784353252
    aero_power_W: 0.25543255719893565
    damping_power_W: 0.002346140576050458
    input_power_W: 0.2577860506061142
    rotation_amplitude_deg: 69.00260721812961
    alpha_midstroke_deg: 24.480071587169938
    flip_phase_deg: -19.11330815598273
    flip_duration: 0.132
    floquet_multipliers:
    - [0.28832111239700375, 0.0]
    - [0.17151052103515851, 0.0]
    - [0.009140378061580532, 0.0]
    - [3.179088346782813e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8522998474149155e-05}
  stable: true
  collocation_multipliers:
  - [0.28832111239700375, 0.0]
  - [0.17151052103515851, 0.0]
  - [0.009140378061580532, 0.0]
  - [3.179088346782813e-09, 0.0]
  arclength: 6.910342000935264
  newton_iterations: 7
- parameter: 10.21937466120337
  frequency_hz: 10.2193746612
  initial_state: [0.15301642227128248, -1.1300942202266377, 95.01399932764866, -4.128176261935187]
  metrics:
    stroke_amplitude_deg: 90.97039741484642
    mean_lift_N: 0.05969662025984746
    mean_lift_gf: 6.087361153895312
    mean_drag_N: 0.03240553426713395
    lift_to_drag: 1.8421736166341327
    lift_coefficient: 1.3104289783589427
    aero_power_W: 0.25633073973875503
    damping_power_W: 0.0023593668260030605
    input_power_W: 0.25869724780065867
    rotation_amplitude_deg: 69.01550549687892
    alpha_midstroke_deg: 24.48546728456371
    flip_phase_deg: -19.188597728143137
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.29562043004516275, 0.0]
    - [0.16968603225012371, 0.0]
    - [0.002301358234817103, 0.0]
    - [1.3507561117966574e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7604607166445243e-05}
  stable: true
  collocation_multipliers:
  - [0.29562043004516275, 0.0]
  - [0.16968603225012371, 0.0]
  - [0.002301358234817103, 0.0]
  - [1.3507561117966574e-09, 0.0]
  arclength: 6.945135107952633
  newton_iterations: 3
- parameter: 10.255729275379675
  frequency_hz: 10.2557292754
  initial_state: [0.12766546352073938, -1.132317703525588, 95.06573121014168, 18.496464020361568]
  metrics:
    stroke_amplitude_deg: 90.7564479348596
    mean_lift_N: 0.059815254017282764
    mean_lift_gf: 6.099458430481639
    mean_drag_N: 0.032477351618240814
    lift_to_drag: 1.8417528227174684
    lift_coefficient: 1.3098948857255688
    aero_power_W: 0.257330234122414
    damping_power_W: 0.0023741961680095996
    input_power_W: 0.2597139023788776
    rotation_amplitude_deg: 69.02851431672062
    alpha_midstroke_deg: 24.528295866802765
    flip_phase_deg: -19.25552540603508
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.3032202281680972, 0.0]
    - [0.16718970462978452, 0.0]
    - [4.561340412111789e-05, 0.0]
    - [3.347615982658123e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.647124149773212e-05}
  stable: true
  collocation_multipliers:
  - [0.3032202281680972, 0.0]
  - [0.16718970462978452, 0.0]
  - [4.561340412111789e-05, 0.0]
  - [3.347615982658123e-08, 0.0]
  arclength: 6.990366147075212
  newton_iterations: 6
- parameter: 10.29286061828452
  frequency_hz: 10.2928606183
  initial_state: [0.10178958911811524, -1.1416246789668434, 95.22696455357118, 33.819482060238286]
  metrics:
    stroke_amplitude_deg: 90.51628575471251
    mean_lift_N: 0.05991700778035927
    mean_lift_gf: 6.109834426675702
    mean_drag_N: 0.0325498529858321
    lift_to_drag: 1.8407766021689624
    lift_coefficient: 1.3095951403089665
    aero_power_W: 0.25819287234872895
    damping_power_W: 0.0023879358494755306
    input_power_W: 0.26058928696081146
    rotation_amplitude_deg: 69.03889518335478
    alpha_midstroke_deg: 24.519980001273492
    flip_phase_deg: -19.30067074027036
    flip_duration: 0.13275
    floquet_multipliers:
    - [0.3106898831856953, 0.0]
    - [0.1641530048421847, 0.0]
    - [0.0018872804032230052, 0.0]
    - [1.349238357445674e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.253688095111001e-05}
  stable: true
  collocation_multipliers:
  - [0.3106898831856953, 0.0]
  - [0.1641530048421847, 0.0]
  - [0.0018872804032230052, 0.0]
  - [1.349238357445674e-09, 0.0]
  arclength: 7.0355971861977915
  newton_iterations: 7
- parameter: 10.311235154395588
  frequency_hz: 10.3112351544
  initial_state: [0.08897021545248683, -1.1466138226934854, 95.47193448568574, 26.639215928970692]
  metrics:
    stroke_amplitude_deg: 90.3904245473401
    mean_lift_N: 0.05996000932512351
    mean_lift_gf: 6.114219363913621
    mean_drag_N: 0.03258243750538181
    lift_to_drag: 1.8402554847291461
    lift_coefficient: 1.3095076136202857
    aero_power_W: 0.25856216815001165
    damping_power_W: 0.002394302128086792
    input_power_W: 0.26096482734932247
    rotation_amplitude_deg: 69.04252911690936
    alpha_midstroke_deg: 24.47388526061579
    flip_phase_deg: -19.316780965975127
    flip_duration: 0.133
    floquet_multipliers:
    - [0.31423118584811316, 0.0]
    - [0.16291835385527936, 0.0]
    - [0.003048337135787972, 0.0]
    - [9.876705026071214e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.202374553272869e-05}
  stable: true
  collocation_multipliers:
  - [0.31423118584811316, 0.0]
  - [0.16291835385527936, 0.0]
  - [0.003048337135787972, 0.0]
  - [9.876705026071214e-10, 0.0]
  arclength: 7.062735809671339
  newton_iterations: 3
- parameter: 10.334350205900131
  frequency_hz: 10.3343502059
  initial_state: [0.07279414281739088, -1.14997981447374, 95.88625689474584, 4.959529724272478]
  metrics:
    stroke_amplitude_deg: 90.22551023979976
    mean_lift_N: 0.06000659263121407
    mean_lift_gf: 6.118969539161086
    mean_drag_N: 0.03262082024444291
    lift_to_drag: 1.839518202839686
    lift_coefficient: 1.309442689022646
    aero_power_W: 0.2589727922350501
    damping_power_W: 0.002401985364005807
    input_power_W: 0.2613827135711647
    rotation_amplitude_deg: 69.04860996686233
    alpha_midstroke_deg: 24.478548585654476
    flip_phase_deg: -19.33257152402873
    flip_duration: 0.1335
    floquet_multipliers:
    - [0.3176815978972527, 0.0]
    - [0.16137215377879133, 0.0]
    - [0.0041579571417953145, 0.0]
    - [4.123164523022031e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.0361503254690283e-05}
  stable: true
  collocation_multipliers:
  - [0.3176815978972527, 0.0]
  - [0.16137215377879133, 0.0]
  - [0.0041579571417953145, 0.0]
  - [4.123164523022031e-10, 0.0]
  arclength: 7.09801602018695
  newton_iterations: 3
- parameter: 10.366370012883998
  frequency_hz: 10.3663700129
  initial_state: [0.05028997301598549, -1.1463696311864975, 96.41586072274772, -29.120605377352117]
  metrics:
    stroke_amplitude_deg: 89.98719287627286
    mean_lift_N: 0.06005691799558034
    mean_lift_gf: 6.1241012981579175
    mean_drag_N: 0.0326679238283017
    lift_to_drag: 1.8384063312756447
    lift_coefficient: 1.3093651909184136
    aero_power_W: 0.2594480212070743
    damping_power_W: 0.0024122685331569235
    input_power_W: 0.26186896521614506
    rotation_amplitude_deg: 69.05446685592895
    alpha_midstroke_deg: 24.49547926494153
    flip_phase_deg: -19.35122960778248
    flip_duration: 0.13425
    floquet_multipliers:
    - [0.3231459790017834, 0.0]
    - [0.1589622744789147, 0.0]
    - [0.0052644613998734675, 0.0]
    - [1.2906687584394208e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.3129072422522095e-05}
  stable: true
  collocation_multipliers:
  - [0.3231459790017834, 0.0]
  - [0.1589622744789147, 0.0]
  - [0.0052644613998734675, 0.0]
  - [1.2906687584394208e-11, 0.0]
  arclength: 7.143880293857245
  newton_iterations: 3
- parameter: 10.416463217311382
  frequency_hz: 10.4164632173
  initial_state: [0.014884203528450726, -1.1304744024218292, 96.47718615323801, -29.431118098937937]
  metrics:
    stroke_amplitude_deg: 89.58368364031446
    mean_lift_N: 0.06009726583939156
    mean_lift_gf: 6.128215633207217
    mean_drag_N: 0.03272623184960849
    lift_to_drag: 1.836363749898402
    lift_coefficient: 1.3093895873695567
    aero_power_W: 0.25994919061846883
    damping_power_W: 0.0024276634848941965
    input_power_W: 0.2623816984106619
    rotation_amplitude_deg: 69.06329353902494
    alpha_midstroke_deg: 24.489270491592794
    flip_phase_deg: -19.37030622918986
    flip_duration: 0.13475
    floquet_multipliers:
    - [0.33388847320040843, 0.0]
    - [0.15615014440965164, 0.0]
    - [0.005018995675126003, 0.0]
    - [1.7375227671922375e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.846282468712104e-05}
  stable: true
  collocation_multipliers:
  - [0.33388847320040843, 0.0]
  - [0.15615014440965164, 0.0]
  - [0.005018995675126003, 0.0]
  - [1.7375227671922375e-09, 0.0]
  arclength: 7.203503849628629
  newton_iterations: 7
- parameter: 10.443718042367468
  frequency_hz: 10.4437180424
  initial_state: [-0.004281612187496539, -1.125271357766147, 96.32147464755346, -14.059964817530252]
  metrics:
    stroke_amplitude_deg: 89.35512805139997
    mean_lift_N: 0.06010125636991648
    mean_lift_gf: 6.128622554074682
    mean_drag_N: 0.03274651417179473
    lift_to_drag: 1.8353482161372454
    lift_coefficient: 1.3093232570932622
    aero_power_W: 0.2601140961633162
    damping_power_W: 0.0024359394480855732
    input_power_W: 0.26255722147671834
    rotation_amplitude_deg: 69.06705711747846
    alpha_midstroke_deg: 24.545397068509878
    flip_phase_deg: -19.384387813567933
    flip_duration: 0.13525
    floquet_multipliers:
    - [0.33875114183879823, 0.0]
    - [0.15423391035092435, 0.0]
    - [0.004852802474945269, 0.0]
    - [5.889781201611753e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7368758993330435e-05}
  stable: true
  collocation_multipliers:
  - [0.33875114183879823, 0.0]
  - [0.15423391035092435, 0.0]
  - [0.004852802474945269, 0.0]
  - [5.889781201611753e-10, 0.0]
  arclength: 7.239277983091459
  newton_iterations: 5
- parameter: 10.482255795111959
  frequency_hz: 10.4822557951
  initial_state: [-0.03133979483045935, -1.1246043953351266, 96.07205269408819, 10.91920718645915]
  metrics:
    stroke_amplitude_deg: 89.01356585724608
    mean_lift_N: 0.06007989285129519
    mean_lift_gf: 6.126444081444244
    mean_drag_N: 0.0327656294259934
    lift_to_drag: 1.833625475957835
    lift_coefficient: 1.3092416583719206
    aero_power_W: 0.26019497093273813
    damping_power_W: 0.002447603157288811
    input_power_W: 0.2626500471153327
    rotation_amplitude_deg: 69.07143816888727
    alpha_midstroke_deg: 24.555049554307708
    flip_phase_deg: -19.405950449206536
    flip_duration: 0.13575
    floquet_multipliers:
    - [0.34606023779491646, 0.0]
    - [0.1520097825145427, 0.0]
    - [0.0031376834942839723, 0.0]
    - [9.382320602451813e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8452404207864765e-05}
  stable: true
  collocation_multipliers:
  - [0.34606023779491646, 0.0]
  - [0.1520097825145427, 0.0]
  - [0.0031376834942839723, 0.0]
  - [9.382320602451813e-10, 0.0]
  arclength: 7.285784356593139
  newton_iterations: 2
- parameter: 10.51230288261887
  frequency_hz: 10.5123028826
  initial_state: [-0.05239162576586054, -1.1305222200893192, 95.85668386227887, 33.185870617523435]
  metrics:
    stroke_amplitude_deg: 88.73228970872643
    mean_lift_N: 0.060039531556727935
    mean_lift_gf: 6.122328374799543
    mean_drag_N: 0.03277095031628228
    lift_to_drag: 1.8320961393328052
    lift_coefficient: 1.309154064847142
    aero_power_W: 0.2601353493065082
    damping_power_W: 0.0024569386938977193
    input_power_W: 0.2625940388926856
    rotation_amplitude_deg: 69.07653292658492
    alpha_midstroke_deg: 24.503384787394133
    flip_phase_deg: -19.426840020390497
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.35265215150947504, 0.0]
    - [0.15005489906372335, 0.0]
    - [0.0013178374256106666, 0.0]
    - [5.593722144707115e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.66767717600214e-06}
  stable: true
  collocation_multipliers:
  - [0.35265215150947504, 0.0]
  - [0.15005489906372335, 0.0]
  - [0.0013178374256106666, 0.0]
  - [5.593722144707115e-09, 0.0]
  arclength: 7.322989455394482
  newton_iterations: 5
- parameter: 10.546084196077448
  frequency_hz: 10.5460841961
  initial_state: [-0.07613071652995528, -1.1442502766263214, 95.76060016974175, 47.62152913762993]
  metrics:
    stroke_amplitude_deg: 88.40246804812104
    mean_lift_N: 0.059964995055910776
    mean_lift_gf: 6.114727766965353
    mean_drag_N: 0.03276030780895318
    lift_to_drag: 1.8304161061491229
    lift_coefficient: 1.3088778701776471
    aero_power_W: 0.25994171778833225
    damping_power_W: 0.002468408543857954
    input_power_W: 0.26240370986431133
    rotation_amplitude_deg: 69.0813585085927
    alpha_midstroke_deg: 24.585080147820573
    flip_phase_deg: -19.469943350832498
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.36455226572681393, 0.0]
    - [0.14721932084414008, 0.0]
    - [6.929068447781612e-06, 0.0]
    - [1.0232698105334893e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.445265687055868e-05}
  stable: true
  collocation_multipliers:
  - [0.36455226572681393, 0.0]
  - [0.14721932084414008, 0.0]
  - [6.929068447781612e-06, 0.0]
  - [1.0232698105334893e-06, 0.0]
  arclength: 7.371356083836228
  newton_iterations: 8
- parameter: 10.56089753472276
  frequency_hz: 10.5608975347
  initial_state: [-0.08650867335137907, -1.1501948834147815, 95.91209995296552, 36.69394058870461]
  metrics:
    stroke_amplitude_deg: 88.25628002960812
    mean_lift_N: 0.05992462543810995
    mean_lift_gf: 6.11061121158703
    mean_drag_N: 0.032749458689735805
    lift_to_drag: 1.8297897991483831
    lift_coefficient: 1.3086545065384687
    aero_power_W: 0.2598209269219343
    damping_power_W: 0.0024736672392656825
    input_power_W: 0.26228877407911233
    rotation_amplitude_deg: 69.08492375624104
    alpha_midstroke_deg: 24.570093984042217
    flip_phase_deg: -19.497304624802357
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.36311897096999823, 0.0]
    - [0.14622576909336743, 0.0]
    - [0.00033388088115842747, 0.0]
    - [1.8257994776329855e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.2189596592918558e-05}
  stable: true
  collocation_multipliers:
  - [0.36311897096999823, 0.0]
  - [0.14622576909336743, 0.0]
  - [0.00033388088115842747, 0.0]
  - [1.8257994776329855e-08, 0.0]
  arclength: 7.400376060901276
  newton_iterations: 3
- parameter: 10.57913065285833
  frequency_hz: 10.5791306529
  initial_state: [-0.09935186250692854, -1.1543755525605708, 96.21055740583832, 9.838859684184964]
  metrics:
    stroke_amplitude_deg: 88.07290204057591
    mean_lift_N: 0.05986488846028682
    mean_lift_gf: 6.104519735106975
    mean_drag_N: 0.03272970961275987
    lift_to_drag: 1.8290687320045191
    lift_coefficient: 1.3082784080864502
    aero_power_W: 0.25963801537447434
    damping_power_W: 0.002480691089177252
    input_power_W: 0.26211263814118574
    rotation_amplitude_deg: 69.08871536309078
    alpha_midstroke_deg: 24.592683584642927
    flip_phase_deg: -19.542045692799984
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.3648654829248743, 0.0]
    - [0.14422813526520403, 0.0]
    - [0.0023966868675031087, 0.0]
    - [2.5376231370376393e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.315158288012407e-05}
  stable: true
  collocation_multipliers:
  - [0.3648654829248743, 0.0]
  - [0.14422813526520403, 0.0]
  - [0.0023966868675031087, 0.0]
  - [2.5376231370376393e-09, 0.0]
  arclength: 7.438102031085838
  newton_iterations: 3
- parameter: 10.60387597302547
  frequency_hz: 10.603875973
  initial_state: [-0.11692288652004182, -1.1512683817398508, 96.61386682412524, -34.2313680854054]
  metrics:
    stroke_amplitude_deg: 87.82014466752531
    mean_lift_N: 0.05976536733649818
    mean_lift_gf: 6.09437140476087
    mean_drag_N: 0.03268952867663102
    lift_to_drag: 1.8282725311736614
    lift_coefficient: 1.3075087054658727
    aero_power_W: 0.25933356755712184
    damping_power_W: 0.002491343514687095
    input_power_W: 0.2618206484788356
    rotation_amplitude_deg: 69.09432620651104
    alpha_midstroke_deg: 24.532592868616984
    flip_phase_deg: -19.629670860342173
    flip_duration: 0.136
    floquet_multipliers:
    - [0.3807338479321938, 0.0]
    - [0.14026996706595257, 0.0]
    - [0.016581167045504042, 0.0]
    - [2.1548464111736457e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.628058366698445e-05}
  stable: true
  collocation_multipliers:
  - [0.3807338479321938, 0.0]
  - [0.14026996706595257, 0.0]
  - [0.016581167045504042, 0.0]
  - [2.1548464111736457e-10, 0.0]
  arclength: 7.4871457923257685
  newton_iterations: 4
- parameter: 10.646425845085572
  frequency_hz: 10.6464258451
  initial_state: [-0.14731052570572584, -1.1289831796800174, 96.44265608255608, -49.46890634585977]
  metrics:
    stroke_amplitude_deg: 87.37142819550911
    mean_lift_N: 0.059528602283697295
    mean_lift_gf: 6.070228088460105
    mean_drag_N: 0.03257081522920147
    lift_to_drag: 1.8276669424696108
    lift_coefficient: 1.3052440436833945
    aero_power_W: 0.2586452712406533
    damping_power_W: 0.0025136925720071726
    input_power_W: 0.26116212240154074
    rotation_amplitude_deg: 69.10923949827466
    alpha_midstroke_deg: 24.580125348692004
    flip_phase_deg: -19.8917359505142
    flip_duration: 0.135125
    floquet_multipliers:
    - [0.38950752402107547, 0.0]
    - [0.14533607384552827, 0.0]
    - [0.02333586098066142, 0.0]
    - [4.217650219440193e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.209436058812401e-05}
  stable: true
  collocation_multipliers:
  - [0.38950752402107547, 0.0]
  - [0.14533607384552827, 0.0]
  - [0.02333586098066142, 0.0]
  - [4.217650219440193e-11, 0.0]
  arclength: 7.5509026819376786
  newton_iterations: 8
- parameter: 10.671394959152698
  frequency_hz: 10.6713949592
  initial_state: [-0.16488434551167822, -1.11822987124671, 96.02407164758034, -34.52849489029008]
  metrics:
    stroke_amplitude_deg: 87.07473244471585
    mean_lift_N: 0.059377222992299736
    mean_lift_gf: 6.054791696685386
    mean_drag_N: 0.03251035104080153
    lift_to_drag: 1.8264097769285672
    lift_coefficient: 1.3046852973700054
    aero_power_W: 0.2580583950064228
    damping_power_W: 0.0025228750168420984
    input_power_W: 0.2605757939188937
    rotation_amplitude_deg: 69.11562595637194
    alpha_midstroke_deg: 24.57396585982851
    flip_phase_deg: -19.986988789781943
    flip_duration: 0.1355
    floquet_multipliers:
    - [0.3812438199765688, 0.0]
    - [0.1524099151253043, 0.0]
    - [7.849821245251357e-05, 0.0]
    - [6.81624905638328e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.1015399354102062e-05}
  stable: true
  collocation_multipliers:
  - [0.3812438199765688, 0.0]
  - [0.1524099151253043, 0.0]
  - [7.849821245251357e-05, 0.0]
  - [6.81624905638328e-08, 0.0]
  arclength: 7.589156815704825
  newton_iterations: 5
- parameter: 10.709159319860234
  frequency_hz: 10.7091593199
  initial_state: [-0.19063235484420113, -1.1100726418766105, 95.40878869537462, -10.853761870067105]
  metrics:
    stroke_amplitude_deg: 86.60757890290151
    mean_lift_N: 0.05916671652990766
    mean_lift_gf: 6.033326011421603
    mean_drag_N: 0.03244334162234622
    lift_to_drag: 1.823693663206228
    lift_coefficient: 1.3048707146319327
    aero_power_W: 0.25700033721913995
    damping_power_W: 0.0025301827880785804
    input_power_W: 0.25952515857942143
    rotation_amplitude_deg: 69.11361496075152
    alpha_midstroke_deg: 24.594087213481274
    flip_phase_deg: -20.01591709233747
    flip_duration: 0.13625
    floquet_multipliers:
    - [0.3817337305901093, 0.0]
    - [0.15370914420180032, 0.0]
    - [0.0065028887143918565, 0.0]
    - [1.8266488308245755e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.065860522519615e-05}
  stable: true
  collocation_multipliers:
  - [0.3817337305901093, 0.0]
  - [0.15370914420180032, 0.0]
  - [0.0065028887143918565, 0.0]
  - [1.8266488308245755e-09, 0.0]
  arclength: 7.638887189602114
  newton_iterations: 5
- parameter: 10.757229435084277
  frequency_hz: 10.7572294351
  initial_state: [-0.22281209262564036, -1.1124791428293974, 94.60004926877954, 23.138322594202997]
  metrics:
    stroke_amplitude_deg: 85.98204544049867
    mean_lift_N: 0.05887284380019954
    mean_lift_gf: 6.003359332718057
    mean_drag_N: 0.03235583571035527
    lift_to_drag: 1.819543291269639
    lift_coefficient: 1.3056031155585317
    aero_power_W: 0.25537734776279625
    damping_power_W: 0.002536476729161138
    input_power_W: 0.25790896533581004
    rotation_amplitude_deg: 69.10730432150348
    alpha_midstroke_deg: 24.612854052203446
    flip_phase_deg: -19.9958816518485
    flip_duration: 0.13775
    floquet_multipliers:
    - [0.3867437123456714, 0.0]
    - [0.15307839794348016, 0.0]
    - [0.010937360417739964, 0.0]
    - [1.4205004911649726e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.8840586410099982e-05}
  stable: true
  collocation_multipliers:
  - [0.3867437123456714, 0.0]
  - [0.15307839794348016, 0.0]
  - [0.010937360417739964, 0.0]
  - [1.4205004911649726e-09, 0.0]
  arclength: 7.703536675668591
  newton_iterations: 3
- parameter: 10.787455781563375
  frequency_hz: 10.7874557816
  initial_state: [-0.2426910675055776, -1.1219999868345432, 94.08995270149688, 46.54576885991188]
  metrics:
    stroke_amplitude_deg: 85.58104010458064
    mean_lift_N: 0.058670162784226015
    mean_lift_gf: 5.982691620912953
    mean_drag_N: 0.032287697167120495
    lift_to_drag: 1.817105830761184
    lift_coefficient: 1.3059804825177934
    aero_power_W: 0.25422899370725077
    damping_power_W: 0.0025400357244025834
    input_power_W: 0.2567756707412426
    rotation_amplitude_deg: 69.10248983800922
    alpha_midstroke_deg: 24.618404966513708
    flip_phase_deg: -19.982195673502257
    flip_duration: 0.13875
    floquet_multipliers:
    - [0.38916406836704565, 0.0]
    - [0.1526083398786922, 0.0]
    - [0.008829840246370154, 0.0]
    - [2.6754091000135667e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5864247847358117e-05}
  stable: true
  collocation_multipliers:
  - [0.38916406836704565, 0.0]
  - [0.1526083398786922, 0.0]
  - [0.008829840246370154, 0.0]
  - [2.6754091000135667e-09, 0.0]
  arclength: 7.745558841611801
  newton_iterations: 5
- parameter: 10.818030641737423
  frequency_hz: 10.8180306417
  initial_state: [-0.26269367110608216, -1.1386292191559846, 93.5667255536864, 71.21172985015667]
  metrics:
    stroke_amplitude_deg: 85.15249376950362
    mean_lift_N: 0.05843569325476639
    mean_lift_gf: 5.958782382849025
    mean_drag_N: 0.03221148296119262
    lift_to_drag: 1.8141261402080704
    lift_coefficient: 1.3064705214671535
    aero_power_W: 0.25292050623113965
    damping_power_W: 0.002543829640996664
    input_power_W: 0.25546410313445345
    rotation_amplitude_deg: 69.09839162970509
    alpha_midstroke_deg: 24.599880997449944
    flip_phase_deg: -19.963549652764517
    flip_duration: 0.1395
    floquet_multipliers:
    - [0.4012031801816933, 0.0]
    - [0.1503292834493071, 0.0]
    - [0.00788795611095781, 0.0]
    - [3.070916058925964e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -9.110386939465288e-07}
  stable: true
  collocation_multipliers:
  - [0.4012031801816933, 0.0]
  - [0.1503292834493071, 0.0]
  - [0.00788795611095781, 0.0]
  - [3.070916058925964e-09, 0.0]
  arclength: 7.800187657337974
  newton_iterations: 7
- parameter: 10.830203337628063
  frequency_hz: 10.8302033376
  initial_state: [-0.2706262249703556, -1.1467356498210286, 93.49305029271238, 70.19781794563647]
  metrics:
    stroke_amplitude_deg: 84.98172693265553
    mean_lift_N: 0.05833634598249063
    mean_lift_gf: 5.948651780423552
    mean_drag_N: 0.0321761657347685
    lift_to_drag: 1.8130297582180308
    lift_coefficient: 1.3065543138345082
    aero_power_W: 0.2523750904720616
    damping_power_W: 0.002545704792190009
    input_power_W: 0.25492155628860214
    rotation_amplitude_deg: 69.09785536994313
    alpha_midstroke_deg: 24.601594240043777
    flip_phase_deg: -19.964496201042348
    flip_duration: 0.13975
    floquet_multipliers:
    - [0.4041790351740072, 0.0]
    - [0.14972919564496281, 0.0]
    - [0.0061160730259233465, 0.0]
    - [1.1648150011810803e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9853275714529125e-06}
  stable: true
  collocation_multipliers:
  - [0.4041790351740072, 0.0]
  - [0.14972919564496281, 0.0]
  - [0.0061160730259233465, 0.0]
  - [1.1648150011810803e-09, 0.0]
  arclength: 7.832964946773678
  newton_iterations: 3
- parameter: 10.84592786694103
  frequency_hz: 10.8459278669
  initial_state: [-0.28086584388500857, -1.155860511269342, 93.57974833502081, 51.192782766925646]
  metrics:
    stroke_amplitude_deg: 84.76150105499806
    mean_lift_N: 0.05820314240293709
    mean_lift_gf: 5.935068795453809
    mean_drag_N: 0.032126209097578476
    lift_to_drag: 1.8117027821786846
    lift_coefficient: 1.3065568236377936
    aero_power_W: 0.2516507682598684
    damping_power_W: 0.002548374795798231
    input_power_W: 0.2542057501113403
    rotation_amplitude_deg: 69.09538262626523
    alpha_midstroke_deg: 24.653193988777847
    flip_phase_deg: -19.973500319615596
    flip_duration: 0.14025
    floquet_multipliers:
    - [0.407669384169853, 0.0]
    - [0.1485052932346331, 0.0]
    - [0.003267734745009014, 0.0]
    - [6.037046973382493e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5990976485700195e-05}
  stable: true
  collocation_multipliers:
  - [0.407669384169853, 0.0]
  - [0.1485052932346331, 0.0]
  - [0.003267734745009014, 0.0]
  - [6.037046973382493e-09, 0.0]
  arclength: 7.875575423040092
  newton_iterations: 5
- parameter: 10.865130658615865
  frequency_hz: 10.8651306586
  initial_state: [-0.2934855234421087, -1.1614237827671707, 93.84875823640816, 6.418897478932967]
  metrics:
    stroke_amplitude_deg: 84.47931041353273
    mean_lift_N: 0.058021292760313134
    mean_lift_gf: 5.916525292563019
    mean_drag_N: 0.0320575909793767
    lift_to_drag: 1.8099080744289053
    lift_coefficient: 1.306559960955096
    aero_power_W: 0.25069511049178805
    damping_power_W: 0.0025523792753463226
    input_power_W: 0.25324871576178754
    rotation_amplitude_deg: 69.09414062601171
    alpha_midstroke_deg: 24.613840644735088
    flip_phase_deg: -19.99097650666205
    flip_duration: 0.14025
    floquet_multipliers:
    - [0.39762135646140584, 0.0]
    - [0.1469572590428434, 0.0]
    - [2.0430800573259314e-06, 3.947632027991221e-06]
    - [2.0430800573259314e-06, -3.947632027991221e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.841069576487734e-06}
  stable: true
  collocation_multipliers:
  - [0.39762135646140584, 0.0]
  - [0.1469572590428434, 0.0]
  - [2.0430800573259314e-06, 3.947632027991221e-06]
  - [2.0430800573259314e-06, -3.947632027991221e-06]
  arclength: 7.930969042186431
  newton_iterations: 4
- parameter: 10.892803619403075
  frequency_hz: 10.8928036194
  initial_state: [-0.3119126017010304, -1.1526040151032593, 94.16797511985429, -65.06992780901885]
  metrics:
    stroke_amplitude_deg: 84.07210870289514
    mean_lift_N: 0.0577266045116529
    mean_lift_gf: 5.886475454069728
    mean_drag_N: 0.031931561027387645
    lift_to_drag: 1.807822813990863
    lift_coefficient: 1.3058862675412832
    aero_power_W: 0.24925493013928257
    damping_power_W: 0.0025613229845332488
    input_power_W: 0.2518131038653505
    rotation_amplitude_deg: 69.09513956830062
    alpha_midstroke_deg: 24.67473957305764
    flip_phase_deg: -20.07973848827736
    flip_duration: 0.14
    floquet_multipliers:
    - [0.41594953539903456, 0.0]
    - [0.13835008197837137, 0.0]
    - [0.009182898357687517, 0.0]
    - [1.2445316804170958e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.2506332740363669e-05}
  stable: true
  collocation_multipliers:
  - [0.41594953539903456, 0.0]
  - [0.13835008197837137, 0.0]
  - [0.009182898357687517, 0.0]
  - [1.2445316804170958e-09, 0.0]
  arclength: 8.002980747076672
  newton_iterations: 6
- parameter: 10.923247508080758
  frequency_hz: 10.9232475081
  initial_state: [-0.3326174315558273, -1.1247974125078934, 93.64096382261546, -78.50406382166457]
  metrics:
    stroke_amplitude_deg: 83.6292897431234
    mean_lift_N: 0.05732535295439154
    mean_lift_gf: 5.8455591822275235
    mean_drag_N: 0.03172478288577976
    lift_to_drag: 1.806958085758466
    lift_coefficient: 1.3032836382341875
    aero_power_W: 0.24759254022740093
    damping_power_W: 0.002579327642434607
    input_power_W: 0.2501769991794043
    rotation_amplitude_deg: 69.10587609759776
    alpha_midstroke_deg: 24.668697352893158
    flip_phase_deg: -20.367548917025545
    flip_duration: 0.1385
    floquet_multipliers:
    - [0.41215646301552133, 0.0]
    - [0.1240484484055601, 0.0]
    - [0.038850191105860105, 0.0]
    - [-2.310449224350915e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0510716754829474e-05}
  stable: true
  collocation_multipliers:
  - [0.41215646301552133, 0.0]
  - [0.1240484484055601, 0.0]
  - [0.038850191105860105, 0.0]
  - [-2.310449224350915e-09, 0.0]
  arclength: 8.074992451966912
  newton_iterations: 10
- parameter: 10.945551835321268
  frequency_hz: 10.9455518353
  initial_state: [-0.34716965847898756, -1.1063483482529493, 92.96748161181544, -66.62469430335531]
  metrics:
    stroke_amplitude_deg: 83.26829118430776
    mean_lift_N: 0.057014257562712445
    mean_lift_gf: 5.813836280759734
    mean_drag_N: 0.031575607796164175
    lift_to_drag: 1.8056424418103703
    lift_coefficient: 1.302151201389596
    aero_power_W: 0.24620772567897814
    damping_power_W: 0.0025881780065834608
    input_power_W: 0.24879659430257114
    rotation_amplitude_deg: 69.1094178847394
    alpha_midstroke_deg: 24.718291203836138
    flip_phase_deg: -20.543191139769977
    flip_duration: 0.1385
    floquet_multipliers:
    - [0.4119338191536684, 0.0]
    - [0.1623220486382712, 0.0]
    - [0.0002107884726982648, 0.0]
    - [8.525259396031067e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7758298359344536e-06}
  stable: true
  collocation_multipliers:
  - [0.4119338191536684, 0.0]
  - [0.1623220486382712, 0.0]
  - [0.0002107884726982648, 0.0]
  - [8.525259396031067e-08, 0.0]
  arclength: 8.118199474901056
  newton_iterations: 8
- parameter: 10.963511199923015
  frequency_hz: 10.9635111999
  initial_state: [-0.3582363570371359, -1.0957334452627416, 92.45904222849994, -57.69218778991236]
  metrics:
    stroke_amplitude_deg: 82.96926246715836
    mean_lift_N: 0.05680849545421502
    mean_lift_gf: 5.792854384954599
    mean_drag_N: 0.03149879780652665
    lift_to_drag: 1.8035131309819106
    lift_coefficient: 1.302543002676693
    aero_power_W: 0.24504725934094698
    damping_power_W: 0.0025883683078283953
    input_power_W: 0.2476370695592822
    rotation_amplitude_deg: 69.10528751824032
    alpha_midstroke_deg: 24.71862965854517
    flip_phase_deg: -20.544505556172563
    flip_duration: 0.13925
    floquet_multipliers:
    - [0.4067291479544909, 0.0]
    - [0.16423491547310126, 0.0]
    - [0.009615803314460224, 0.0]
    - [2.473982479032924e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.822676343973035e-06}
  stable: true
  collocation_multipliers:
  - [0.4067291479544909, 0.0]
  - [0.16423491547310126, 0.0]
  - [0.009615803314460224, 0.0]
  - [2.473982479032924e-09, 0.0]
  arclength: 8.144123688661542
  newton_iterations: 3
- parameter: 10.986674849590267
  frequency_hz: 10.9866748496
  initial_state: [-0.3722360689080392, -1.0848224256290098, 91.80874624400617, -45.616760190727504]
  metrics:
    stroke_amplitude_deg: 82.58146636788948
    mean_lift_N: 0.056547998299681906
    mean_lift_gf: 5.766291067763396
    mean_drag_N: 0.031405847448004794
    lift_to_drag: 1.8005563579617523
    lift_coefficient: 1.303263053336721
    aero_power_W: 0.24350866851368255
    damping_power_W: 0.002587265207911177
    input_power_W: 0.24610187052751578
    rotation_amplitude_deg: 69.09534115712108
    alpha_midstroke_deg: 24.71307713459674
    flip_phase_deg: -20.515145667125196
    flip_duration: 0.1405
    floquet_multipliers:
    - [0.4072056998239239, 0.0]
    - [0.16452153968232197, 0.0]
    - [0.017530221336355425, 0.0]
    - [2.547390542654962e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.412336773112092e-05}
  stable: true
  collocation_multipliers:
  - [0.4072056998239239, 0.0]
  - [0.16452153968232197, 0.0]
  - [0.017530221336355425, 0.0]
  - [2.547390542654962e-09, 0.0]
  arclength: 8.177825166550175
  newton_iterations: 5
- parameter: 11.016436793452854
  frequency_hz: 11.0164367935
  initial_state: [-0.3899038493655172, -1.0746698313473442, 90.95106213640732, -28.772324934450022]
  metrics:
    stroke_amplitude_deg: 82.0671044296763
    mean_lift_N: 0.05619862637331789
    mean_lift_gf: 5.730665045996124
    mean_drag_N: 0.03128457396073469
    lift_to_drag: 1.7963686014664244
    lift_coefficient: 1.3044209238799682
    aero_power_W: 0.24141738767871052
    damping_power_W: 0.0025849492595428564
    input_power_W: 0.2440084641066816
    rotation_amplitude_deg: 69.08138648369565
    alpha_midstroke_deg: 24.707824334756584
    flip_phase_deg: -20.45412283870474
    flip_duration: 0.14175
    floquet_multipliers:
    - [0.410060288805173, 0.0]
    - [0.1637962125547461, 0.0]
    - [0.018674413191513466, 0.0]
    - [2.9203244019756777e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5110474960974015e-05}
  stable: true
  collocation_multipliers:
  - [0.410060288805173, 0.0]
  - [0.1637962125547461, 0.0]
  - [0.018674413191513466, 0.0]
  - [2.9203244019756777e-09, 0.0]
  arclength: 8.221637087805398
  newton_iterations: 3
- parameter: 11.053884460382708
  frequency_hz: 11.0538844604
  initial_state: [-0.4117535845214025, -1.0686364361362963, 89.84440839707513, -5.028033089424305]
  metrics:
    stroke_amplitude_deg: 81.40650466767488
    mean_lift_N: 0.055727481040900244
    mean_lift_gf: 5.682621592582609
    mean_drag_N: 0.031114326728446728
    lift_to_drag: 1.791055340109628
    lift_coefficient: 1.3056715056010473
    aero_power_W: 0.2386382556522151
    damping_power_W: 0.0025830321860393014
    input_power_W: 0.2412276967313836
    rotation_amplitude_deg: 69.0678000371005
    alpha_midstroke_deg: 24.754374942879156
    flip_phase_deg: -20.38760471081515
    flip_duration: 0.14350000000000002
    floquet_multipliers:
    - [0.4167999279717546, 0.0]
    - [0.16127699471609827, 0.0]
    - [0.010802041784405528, 0.0]
    - [5.4339034568467045e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6567816283293832e-05}
  stable: true
  collocation_multipliers:
  - [0.4167999279717546, 0.0]
  - [0.16127699471609827, 0.0]
  - [0.010802041784405528, 0.0]
  - [5.4339034568467045e-09, 0.0]
  arclength: 8.278592585437188
  newton_iterations: 3
- parameter: 11.099833169523398
  frequency_hz: 11.0998331695
  initial_state: [-0.4382757085595187, -1.0736204123730266, 88.4289569849015, 29.70317327833061]
  metrics:
    stroke_amplitude_deg: 80.5752102220525
    mean_lift_N: 0.05506730849426168
    mean_lift_gf: 5.615302727665582
    mean_drag_N: 0.03084973875343527
    lift_to_drag: 1.7850170121174742
    lift_coefficient: 1.3060825407088874
    aero_power_W: 0.2349840326989613
    damping_power_W: 0.002586557745579392
    input_power_W: 0.2375730613011326
    rotation_amplitude_deg: 69.05185764889515
    alpha_midstroke_deg: 24.75614917623226
    flip_phase_deg: -20.402555571656592
    flip_duration: 0.144
    floquet_multipliers:
    - [0.4367985890965398, 0.0]
    - [0.15052357399926342, 0.0]
    - [0.0008803878380300664, 0.0]
    - [4.535052278244665e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0400407261589008e-05}
  stable: true
  collocation_multipliers:
  - [0.4367985890965398, 0.0]
  - [0.15052357399926342, 0.0]
  - [0.0008803878380300664, 0.0]
  - [4.535052278244665e-08, 0.0]
  arclength: 8.352634732358515
  newton_iterations: 6
- parameter: 11.120702321836395
  frequency_hz: 11.1207023218
  initial_state: [-0.45050874215950526, -1.0827388193195564, 87.7585754359067, 49.69324247944331]
  metrics:
    stroke_amplitude_deg: 80.19767673513898
    mean_lift_N: 0.05470291056458081
    mean_lift_gf: 5.578144479978465
    mean_drag_N: 0.03067504492911028
    lift_to_drag: 1.7833033559037546
    lift_coefficient: 1.3047731150372093
    aero_power_W: 0.2332396279896514
    damping_power_W: 0.0025953146590292106
    input_power_W: 0.23583752172638694
    rotation_amplitude_deg: 69.05413176213281
    alpha_midstroke_deg: 24.793765367772615
    flip_phase_deg: -20.549185277991285
    flip_duration: 0.14300000000000002
    floquet_multipliers:
    - [0.472853583211864, 0.0]
    - [0.10814044686646797, 0.0]
    - [0.07025142486817666, 0.0]
    - [1.5203636107412452e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0935824322870308e-05}
  stable: true
  collocation_multipliers:
  - [0.472853583211864, 0.0]
  - [0.10814044686646797, 0.0]
  - [0.07025142486817666, 0.0]
  - [1.5203636107412452e-10, 0.0]
  arclength: 8.389655805819178
  newton_iterations: 4
- parameter: 11.131100974486394
  frequency_hz: 11.1311009745
  initial_state: [-0.45699314604846475, -1.0914992816546332, 87.39724462288238, 63.756568214198865]
  metrics:
    stroke_amplitude_deg: 80.01192183191455
    mean_lift_N: 0.05445306116415027
    mean_lift_gf: 5.55266693153628
    mean_drag_N: 0.030527238499652033
    lift_to_drag: 1.7837532590696323
    lift_coefficient: 1.3024144970254852
    aero_power_W: 0.2323338986644854
    damping_power_W: 0.0026075918501821654
    input_power_W: 0.2349441402847199
    rotation_amplitude_deg: 69.06334097517652
    alpha_midstroke_deg: 24.76301886787433
    flip_phase_deg: -20.79742382265794
    flip_duration: 0.14150000000000001
    floquet_multipliers:
    - [0.5376911713722647, 0.0]
    - [0.1378501692895306, 0.07269684414040638]
    - [0.1378501692895306, -0.07269684414040638]
    - [1.0921871866142289e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1278298105835946e-05}
  stable: true
  collocation_multipliers:
  - [0.5376911713722647, 0.0]
  - [0.1378501692895306, 0.07269684414040638]
  - [0.1378501692895306, -0.07269684414040638]
  - [1.0921871866142289e-10, 0.0]
  arclength: 8.41371950356861
  newton_iterations: 4
- parameter: 11.147958361304928
  frequency_hz: 11.1479583613
  initial_state: [-0.46626600945375823, -1.1064888665813966, 86.83586299074419, 83.0656155259072]
  metrics:
    stroke_amplitude_deg: 79.68031275081137
    mean_lift_N: 0.054108377920266786
    mean_lift_gf: 5.5175190223233
    mean_drag_N: 0.030352186433631134
    lift_to_drag: 1.7826846852888687
    lift_coefficient: 1.3010211296587932
    aero_power_W: 0.23080910511690883
    damping_power_W: 0.002614630478340136
    input_power_W: 0.23342272869908617
    rotation_amplitude_deg: 69.06442842405583
    alpha_midstroke_deg: 24.788287025161704
    flip_phase_deg: -21.00605805917505
    flip_duration: 0.14150000000000001
    floquet_multipliers:
    - [0.4162991317458661, 0.0]
    - [0.1829606645088622, 0.0]
    - [0.002480124030369253, 0.0]
    - [2.12395073370486e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.313616623385673e-06}
  stable: true
  collocation_multipliers:
  - [0.4162991317458661, 0.0]
  - [0.1829606645088622, 0.0]
  - [0.002480124030369253, 0.0]
  - [2.12395073370486e-08, 0.0]
  arclength: 8.44500231064287
  newton_iterations: 6
- parameter: 11.167024928635028
  frequency_hz: 11.1670249286
  initial_state: [-0.47593992474801783, -1.1221125710612418, 86.2434324972357, 99.84978418922168]
  metrics:
    stroke_amplitude_deg: 79.29811699171137
    mean_lift_N: 0.05381410233691283
    mean_lift_gf: 5.487511263980343
    mean_drag_N: 0.030242830819910485
    lift_to_drag: 1.7794003034095638
    lift_coefficient: 1.3019909057900614
    aero_power_W: 0.2290792112932183
    damping_power_W: 0.002610645633350848
    input_power_W: 0.23168991388792876
    rotation_amplitude_deg: 69.05427214459205
    alpha_midstroke_deg: 24.777376544886945
    flip_phase_deg: -20.97311234450899
    flip_duration: 0.14275000000000002
    floquet_multipliers:
    - [0.4292765485130241, 0.0]
    - [0.18119069657171724, 0.0]
    - [0.03907935272408208, 0.0]
    - [2.555914152944464e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.458517018031108e-07}
  stable: true
  collocation_multipliers:
  - [0.4292765485130241, 0.0]
  - [0.18119069657171724, 0.0]
  - [0.03907935272408208, 0.0]
  - [2.555914152944464e-09, 0.0]
  arclength: 8.476285117717131
  newton_iterations: 5
- parameter: 11.184753684403534
  frequency_hz: 11.1847536844
  initial_state: [-0.4847336602367056, -1.1384290364141776, 85.70967307514866, 114.03519477696966]
  metrics:
    stroke_amplitude_deg: 78.93847257064742
    mean_lift_N: 0.05354500256259161
    mean_lift_gf: 5.460070723701938
    mean_drag_N: 0.030148333092099976
    lift_to_drag: 1.7760518433645165
    lift_coefficient: 1.3031704656747074
    aero_power_W: 0.22744119507930008
    damping_power_W: 0.0026058273134184832
    input_power_W: 0.23004619742255136
    rotation_amplitude_deg: 69.04159254774154
    alpha_midstroke_deg: 24.78334439219785
    flip_phase_deg: -20.911037926990538
    flip_duration: 0.144125
    floquet_multipliers:
    - [0.4435921219645645, 0.0]
    - [0.17783029589540664, 0.0]
    - [0.06599764109358944, 0.0]
    - [2.022390348740094e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.5861065144418107e-06}
  stable: true
  collocation_multipliers:
  - [0.4435921219645645, 0.0]
  - [0.17783029589540664, 0.0]
  - [0.06599764109358944, 0.0]
  - [2.022390348740094e-09, 0.0]
  arclength: 8.51695276691367
  newton_iterations: 7
- parameter: 11.19181420448498
  frequency_hz: 11.1918142045
  initial_state: [-0.4882179945539238, -1.145116352190112, 85.57534494653336, 114.03866310600498]
  metrics:
    stroke_amplitude_deg: 78.81074061384685
    mean_lift_N: 0.053445581711321744
    mean_lift_gf: 5.449932618307143
    mean_drag_N: 0.03010741569818339
    lift_to_drag: 1.7751633765945085
    lift_coefficient: 1.303324557505472
    aero_power_W: 0.22682960507980882
    damping_power_W: 0.0026044950573412815
    input_power_W: 0.229450012808315
    rotation_amplitude_deg: 69.04065688400078
    alpha_midstroke_deg: 24.399238842282593
    flip_phase_deg: -20.900804450627803
    flip_duration: 0.144375
    floquet_multipliers:
    - [0.38074118587889116, 0.0]
    - [0.19035990202860478, 0.0]
    - [-0.010858665396608543, 0.0]
    - [-1.4388364449215992e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.935136315814094e-05}
  stable: true
  collocation_multipliers:
  - [0.38074118587889116, 0.0]
  - [0.19035990202860478, 0.0]
  - [-0.010858665396608543, 0.0]
  - [-1.4388364449215992e-08, 0.0]
  arclength: 8.541353356431593
  newton_iterations: 4
- parameter: 11.200153215761935
  frequency_hz: 11.2001532158
  initial_state: [-0.4922919996308818, -1.1532480756859302, 85.46739194394041, 107.70974439978586]
  metrics:
    stroke_amplitude_deg: 78.62615782115982
    mean_lift_N: 0.053308567949993925
    mean_lift_gf: 5.435961102924437
    mean_drag_N: 0.030064065587617077
    lift_to_drag: 1.7731656350547245
    lift_coefficient: 1.3041500192839193
    aero_power_W: 0.22600016699473027
    damping_power_W: 0.002601707801540305
    input_power_W: 0.2286033537792212
    rotation_amplitude_deg: 69.0321625208865
    alpha_midstroke_deg: 24.440693745172357
    flip_phase_deg: -20.854824569010244
    flip_duration: 0.14500000000000002
    floquet_multipliers:
    - [0.3865318140033991, 0.0]
    - [0.18728448217163224, 0.0]
    - [-0.0015157823887146826, 0.0]
    - [-8.603755672412858e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.469646775380791e-06}
  stable: true
  collocation_multipliers:
  - [0.3865318140033991, 0.0]
  - [0.18728448217163224, 0.0]
  - [-0.0015157823887146826, 0.0]
  - [-8.603755672412858e-08, 0.0]
  arclength: 8.573074122804893
  newton_iterations: 4
- parameter: 11.210846122324494
  frequency_hz: 11.2108461223
  initial_state: [-0.49752235780596255, -1.1622183031612965, 85.44880033217132, 88.38945952236719]
  metrics:
    stroke_amplitude_deg: 78.41177508695792
    mean_lift_N: 0.053143272738360926
    mean_lift_gf: 5.419105682201458
    mean_drag_N: 0.030003268642613105
    lift_to_drag: 1.7712494385655864
    lift_coefficient: 1.30473259802433
    aero_power_W: 0.22499658145381196
    damping_power_W: 0.002599066420747999
    input_power_W: 0.2276033239282724
    rotation_amplitude_deg: 69.02520556296116
    alpha_midstroke_deg: 24.401226554886946
    flip_phase_deg: -20.819956185309962
    flip_duration: 0.145875
    floquet_multipliers:
    - [0.38095540760185664, 0.0]
    - [0.18802583564808237, 0.0]
    - [-0.011189498465263653, 0.0]
    - [-3.415493709240752e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.3725578255871e-05}
  stable: true
  collocation_multipliers:
  - [0.38095540760185664, 0.0]
  - [0.18802583564808237, 0.0]
  - [-0.011189498465263653, 0.0]
  - [-3.415493709240752e-09, 0.0]
  arclength: 8.614311119090184
  newton_iterations: 5
- parameter: 11.224848948351818
  frequency_hz: 11.2248489484
  initial_state: [-0.5043638053536134, -1.1706996971094128, 85.53794361370072, 47.78831149874839]
  metrics:
    stroke_amplitude_deg: 78.12201712940106
    mean_lift_N: 0.052917821323516745
    mean_lift_gf: 5.396116035905916
    mean_drag_N: 0.02992208481771893
    lift_to_drag: 1.7685205307679783
    lift_coefficient: 1.305589411115759
    aero_power_W: 0.22364720319032547
    damping_power_W: 0.0025958407204539975
    input_power_W: 0.22624520787636146
    rotation_amplitude_deg: 69.01611915885631
    alpha_midstroke_deg: 24.40305309343829
    flip_phase_deg: -20.769593984398618
    flip_duration: 0.146625
    floquet_multipliers:
    - [0.41760775913156994, 0.0]
    - [0.181400604887565, 0.0]
    - [0.0233089479344834, 0.0]
    - [6.386219178689586e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.564691346646801e-06}
  stable: true
  collocation_multipliers:
  - [0.41760775913156994, 0.0]
  - [0.181400604887565, 0.0]
  - [0.0233089479344834, 0.0]
  - [6.386219178689586e-09, 0.0]
  arclength: 8.66791921426106
  newton_iterations: 5
- parameter: 11.242445070278007
  frequency_hz: 11.2424450703
  initial_state: [-0.5130295507029876, -1.172884698666808, 85.73247557076535, -20.0241737516318]
  metrics:
    stroke_amplitude_deg: 77.74840274405527
    mean_lift_N: 0.05261787185815694
    mean_lift_gf: 5.36552970261577
    mean_drag_N: 0.029812232625894112
    lift_to_drag: 1.7649758915558191
    lift_coefficient: 1.3065960776500096
    aero_power_W: 0.22189080219333515
    damping_power_W: 0.0025924345956389325
    input_power_W: 0.22447680968447273
    rotation_amplitude_deg: 69.00458152144947
    alpha_midstroke_deg: 24.408581413522228
    flip_phase_deg: -20.71358488321937
    flip_duration: 0.14750000000000002
    floquet_multipliers:
    - [0.4459737018107084, 0.0]
    - [0.17593265437986913, 0.0]
    - [0.022394879425743783, 0.0]
    - [3.0821488912682436e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.863148540996368e-05}
  stable: true
  collocation_multipliers:
  - [0.4459737018107084, 0.0]
  - [0.17593265437986913, 0.0]
  - [0.022394879425743783, 0.0]
  - [3.0821488912682436e-09, 0.0]
  arclength: 8.7376097379832
  newton_iterations: 3
- parameter: 11.267959670109034
  frequency_hz: 11.2679596701
  initial_state: [-0.5257819177715164, -1.1563767472543296, 85.82314050301271, -109.64888926602605]
  metrics:
    stroke_amplitude_deg: 77.2212129243778
    mean_lift_N: 0.052164840533545656
    mean_lift_gf: 5.319333363946471
    mean_drag_N: 0.029628873253705484
    lift_to_drag: 1.7606083122658656
    lift_coefficient: 1.3071536794342202
    aero_power_W: 0.21934109618680867
    damping_power_W: 0.0025909167552948687
    input_power_W: 0.2219272468516112
    rotation_amplitude_deg: 68.99072642881663
    alpha_midstroke_deg: 24.49018429084569
    flip_phase_deg: -20.69574782417978
    flip_duration: 0.148
    floquet_multipliers:
    - [0.427959381475776, 0.0]
    - [0.16773891663495089, 0.0]
    - [0.0005098753146639607, 0.0]
    - [2.1279510849806894e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.1475914111292672e-05}
  stable: true
  collocation_multipliers:
  - [0.427959381475776, 0.0]
  - [0.16773891663495089, 0.0]
  - [0.0005098753146639607, 0.0]
  - [2.1279510849806894e-07, 0.0]
  arclength: 8.828207418821982
  newton_iterations: 5
- parameter: 11.30108900115566
  frequency_hz: 11.3010890012
  initial_state: [-0.5434608020794575, -1.105899345911733, 84.68402926153006, -127.37858054924189]
  metrics:
    stroke_amplitude_deg: 76.54270582348472
    mean_lift_N: 0.05143072822387856
    mean_lift_gf: 5.24447474151505
    mean_drag_N: 0.029261755927460734
    lift_to_drag: 1.7576090905608754
    lift_coefficient: 1.3040283495471272
    aero_power_W: 0.21587125093323645
    damping_power_W: 0.002606228444825186
    input_power_W: 0.21848736155269638
    rotation_amplitude_deg: 68.99095601993699
    alpha_midstroke_deg: 24.488972368051254
    flip_phase_deg: -21.021525575096934
    flip_duration: 0.145875
    floquet_multipliers:
    - [0.6349903438520591, 0.0]
    - [0.1426549563941617, 0.09739263149807902]
    - [0.1426549563941617, -0.09739263149807902]
    - [3.662380168438111e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.522996005131857e-05}
  stable: true
  collocation_multipliers:
  - [0.6349903438520591, 0.0]
  - [0.1426549563941617, 0.09739263149807902]
  - [0.1426549563941617, -0.09739263149807902]
  - [3.662380168438111e-11, 0.0]
  arclength: 8.9459844039124
  newton_iterations: 10
- parameter: 11.308164461546708
  frequency_hz: 11.3081644615
  initial_state: [-0.5477879153110726, -1.0867015041023864, 84.29068479441547, -123.90251782389602]
  metrics:
    stroke_amplitude_deg: 76.38493854694825
    mean_lift_N: 0.051143691058589714
    mean_lift_gf: 5.215205096397823
    mean_drag_N: 0.029072461137743366
    lift_to_drag: 1.7591799612793133
    lift_coefficient: 1.3004837799180609
    aero_power_W: 0.21502159770517112
    damping_power_W: 0.0026217683845078223
    input_power_W: 0.21764540662870047
    rotation_amplitude_deg: 69.00474432088569
    alpha_midstroke_deg: 24.43990493543483
    flip_phase_deg: -21.407776246018667
    flip_duration: 0.144
    floquet_multipliers:
    - [0.44091795100539277, 0.0]
    - [0.20215651232274176, 0.0]
    - [0.02075618188775803, 0.0]
    - [1.0339666265232412e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.375520729460713e-06}
  stable: true
  collocation_multipliers:
  - [0.44091795100539277, 0.0]
  - [0.20215651232274176, 0.0]
  - [0.02075618188775803, 0.0]
  - [1.0339666265232412e-08, 0.0]
  arclength: 8.981317499439525
  newton_iterations: 9
- parameter: 11.321221488606605
  frequency_hz: 11.3212214886
  initial_state: [-0.5534570406201555, -1.0714670916829108, 83.74020157556562, -120.41574279821418]
  metrics:
    stroke_amplitude_deg: 76.09058496427235
    mean_lift_N: 0.050886934889970495
    mean_lift_gf: 5.189023253605512
    mean_drag_N: 0.02896646712992838
    lift_to_drag: 1.7567532368278946
    lift_coefficient: 1.300979471854662
    aero_power_W: 0.21361794072122653
    damping_power_W: 0.00261870969069691
    input_power_W: 0.21623974344056965
    rotation_amplitude_deg: 68.99602911618999
    alpha_midstroke_deg: 24.47821937392434
    flip_phase_deg: -21.42624319001974
    flip_duration: 0.14475000000000002
    floquet_multipliers:
    - [0.38934478595723376, 0.0]
    - [0.21952373965000818, 0.0]
    - [0.01448954438872635, 0.0]
    - [5.967488483405165e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4303701054192178e-05}
  stable: true
  collocation_multipliers:
  - [0.38934478595723376, 0.0]
  - [0.21952373965000818, 0.0]
  - [0.01448954438872635, 0.0]
  - [5.967488483405165e-09, 0.0]
  arclength: 9.0025173567558
  newton_iterations: 3
- parameter: 11.338406358713309
  frequency_hz: 11.3384063587
  initial_state: [-0.5605491079153473, -1.0548217703115077, 83.04388638096843, -115.99117695232304]
  metrics:
    stroke_amplitude_deg: 75.70559581774573
    mean_lift_N: 0.05058602907441483
    mean_lift_gf: 5.158339399735366
    mean_drag_N: 0.028858891911535053
    lift_to_drag: 1.7528749624026738
    lift_coefficient: 1.3025162840114657
    aero_power_W: 0.21178735411856514
    damping_power_W: 0.0026109228043427694
    input_power_W: 0.21440743357955702
    rotation_amplitude_deg: 68.98244987767015
    alpha_midstroke_deg: 24.511580853950246
    flip_phase_deg: -21.352032627354628
    flip_duration: 0.14650000000000002
    floquet_multipliers:
    - [0.3851392847569551, 0.0]
    - [0.22019364747374454, 0.0]
    - [0.035117933976606786, 0.0]
    - [8.146634907433645e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.270680589865809e-05}
  stable: true
  collocation_multipliers:
  - [0.3851392847569551, 0.0]
  - [0.22019364747374454, 0.0]
  - [0.035117933976606786, 0.0]
  - [8.146634907433645e-09, 0.0]
  arclength: 9.030077171266957
  newton_iterations: 5
- parameter: 11.360636208960997
  frequency_hz: 11.360636209
  initial_state: [-0.5695392165529332, -1.0345126930041624, 82.12807515362523, -109.84679059349548]
  metrics:
    stroke_amplitude_deg: 75.20035909719658
    mean_lift_N: 0.05019112453148698
    mean_lift_gf: 5.11807034323515
    mean_drag_N: 0.028720365196724756
    lift_to_drag: 1.7475796072819691
    lift_coefficient: 1.304651032518489
    aero_power_W: 0.2093737668360622
    damping_power_W: 0.0026006760016325414
    input_power_W: 0.2119842079526996
    rotation_amplitude_deg: 68.96225145302613
    alpha_midstroke_deg: 24.46888239846887
    flip_phase_deg: -21.231523187365006
    flip_duration: 0.14875
    floquet_multipliers:
    - [0.38697458438814847, 0.0]
    - [0.21779937204863734, 0.0]
    - [0.03854815156831243, 0.0]
    - [7.1806436177264165e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.606529467054821e-05}
  stable: true
  collocation_multipliers:
  - [0.38697458438814847, 0.0]
  - [0.21779937204863734, 0.0]
  - [0.03854815156831243, 0.0]
  - [7.1806436177264165e-09, 0.0]
  arclength: 9.065904930131461
  newton_iterations: 3
- parameter: 11.388982269610482
  frequency_hz: 11.3889822696
  initial_state: [-0.5807628114965206, -1.0100345210404869, 80.94663038871055, -101.12208879622003]
  metrics:
    stroke_amplitude_deg: 74.55480360374104
    mean_lift_N: 0.04967209006622942
    mean_lift_gf: 5.065143557303403
    mean_drag_N: 0.028533008969169993
    lift_to_drag: 1.7408640679957823
    lift_coefficient: 1.3070852408394869
    aero_power_W: 0.20625043013122246
    damping_power_W: 0.0025890889355343586
    input_power_W: 0.2088500679176602
    rotation_amplitude_deg: 68.9378022632387
    alpha_midstroke_deg: 24.509332397393777
    flip_phase_deg: -21.08599849418301
    flip_duration: 0.151
    floquet_multipliers:
    - [0.3960993060700986, 0.0]
    - [0.21137905466034593, 0.0]
    - [0.027883772329227455, 0.0]
    - [1.3330107715426009e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.0509205041468335e-05}
  stable: true
  collocation_multipliers:
  - [0.3960993060700986, 0.0]
  - [0.21137905466034593, 0.0]
  - [0.027883772329227455, 0.0]
  - [1.3330107715426009e-08, 0.0]
  arclength: 9.112481016655318
  newton_iterations: 3
- parameter: 11.424366940410339
  frequency_hz: 11.4243669404
  initial_state: [-0.5946145046734873, -0.9806066073426659, 79.42605750379846, -88.16737595658584]
  metrics:
    stroke_amplitude_deg: 73.74050620969777
    mean_lift_N: 0.0489682342138549
    mean_lift_gf: 4.993370234876833
    mean_drag_N: 0.028260442746932565
    lift_to_drag: 1.73274830307356
    lift_coefficient: 1.3090327077796726
    aero_power_W: 0.20223332986626114
    damping_power_W: 0.002580248065286463
    input_power_W: 0.20481827329023822
    rotation_amplitude_deg: 68.90822243716794
    alpha_midstroke_deg: 24.57555832691249
    flip_phase_deg: -20.98003673231215
    flip_duration: 0.1525
    floquet_multipliers:
    - [0.4233398689293969, 0.0]
    - [0.19261558046744415, 0.0]
    - [0.0030774708518911003, 0.0]
    - [9.816448162989198e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.2924510665926655e-05}
  stable: true
  collocation_multipliers:
  - [0.4233398689293969, 0.0]
  - [0.19261558046744415, 0.0]
  - [0.0030774708518911003, 0.0]
  - [9.816448162989198e-08, 0.0]
  arclength: 9.17302992913633
  newton_iterations: 6
- parameter: 11.455141089497898
  frequency_hz: 11.4551410895
  initial_state: [-0.6075710664451163, -0.9515107166637352, 77.994650069914, -71.32660493252568]
  metrics:
    stroke_amplitude_deg: 73.0343326573434
    mean_lift_N: 0.04819047916652425
    mean_lift_gf: 4.914061291727985
    mean_drag_N: 0.027878907341095185
    lift_to_drag: 1.7285641283182065
    lift_coefficient: 1.306227431290807
    aero_power_W: 0.1985314285622114
    damping_power_W: 0.002592423287683874
    input_power_W: 0.20112882188416747
    rotation_amplitude_deg: 68.90467302400161
    alpha_midstroke_deg: 24.564162018171814
    flip_phase_deg: -21.27178466125146
    flip_duration: 0.15025
    floquet_multipliers:
    - [0.5945792572995403, 0.0]
    - [0.12281202053068943, 0.10721333285863618]
    - [0.12281202053068943, -0.10721333285863618]
    - [1.3880268407507964e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.471070145811594e-05}
  stable: true
  collocation_multipliers:
  - [0.5945792572995403, 0.0]
  - [0.12281202053068943, 0.10721333285863618]
  - [0.12281202053068943, -0.10721333285863618]
  - [1.3880268407507964e-10, 0.0]
  arclength: 9.233578841617343
  newton_iterations: 6
- parameter: 11.460909143315972
  frequency_hz: 11.4609091433
  initial_state: [-0.6109606049992318, -0.9392073410768929, 77.61965008879106, -61.95206901796595]
  metrics:
    stroke_amplitude_deg: 72.89446889711421
    mean_lift_N: 0.047849612280104536
    mean_lift_gf: 4.879302542673037
    mean_drag_N: 0.027637993192255614
    lift_to_drag: 1.731298359734468
    lift_coefficient: 1.3006597557821242
    aero_power_W: 0.19767282623379046
    damping_power_W: 0.002614643400213861
    input_power_W: 0.20029265135886562
    rotation_amplitude_deg: 68.92665604290441
    alpha_midstroke_deg: 24.547996130801966
    flip_phase_deg: -21.835610721928774
    flip_duration: 0.14725000000000002
    floquet_multipliers:
    - [0.40745309110432965, 0.0]
    - [0.25471825077577265, 0.0]
    - [0.026793254542521443, 0.0]
    - [3.452273581410578e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.5870768728402316e-05}
  stable: true
  collocation_multipliers:
  - [0.40745309110432965, 0.0]
  - [0.25471825077577265, 0.0]
  - [0.026793254542521443, 0.0]
  - [3.452273581410578e-09, 0.0]
  arclength: 9.26385329785785
  newton_iterations: 6
- parameter: 11.478602185891967
  frequency_hz: 11.4786021859
  initial_state: [-0.6163183106064125, -0.9303406884905294, 76.84895866707029, -53.73789555941115]
  metrics:
    stroke_amplitude_deg: 72.45895396480381
    mean_lift_N: 0.04747929904940629
    mean_lift_gf: 4.841541102150713
    mean_drag_N: 0.0274927830986314
    lift_to_drag: 1.7269731798004044
    lift_coefficient: 1.3021311847851422
    aero_power_W: 0.19560169670698577
    damping_power_W: 0.0026062327769645574
    input_power_W: 0.19821319836648002
    rotation_amplitude_deg: 68.91126110597286
    alpha_midstroke_deg: 24.600006268252976
    flip_phase_deg: -21.814048161561015
    flip_duration: 0.14900000000000002
    floquet_multipliers:
    - [0.30564188016804356, 0.05125837444876659]
    - [0.30564188016804356, -0.05125837444876659]
    - [0.03304258897453345, 0.0]
    - [1.0607253864487904e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.6581895520165965e-05}
  stable: true
  collocation_multipliers:
  - [0.30564188016804356, 0.05125837444876659]
  - [0.30564188016804356, -0.05125837444876659]
  - [0.03304258897453345, 0.0]
  - [1.0607253864487904e-08, 0.0]
  arclength: 9.294127754098357
  newton_iterations: 3
- parameter: 11.501421439858056
  frequency_hz: 11.5014214399
  initial_state: [-0.6228766140846311, -0.9219408220944336, 75.87563433870346, -44.366915794871524]
  metrics:
    stroke_amplitude_deg: 71.90060030931909
    mean_lift_N: 0.04704245653957352
    mean_lift_gf: 4.796995563171269
    mean_drag_N: 0.027341865784113285
    lift_to_drag: 1.7205283981353996
    lift_coefficient: 1.3050720720132736
    aero_power_W: 0.19295129488747464
    damping_power_W: 0.0025916705662935224
    input_power_W: 0.19554832603575198
    rotation_amplitude_deg: 68.88703673224066
    alpha_midstroke_deg: 24.585325949537385
    flip_phase_deg: -21.659781371853153
    flip_duration: 0.15175000000000002
    floquet_multipliers:
    - [0.3042566464557056, 0.0483338690310797]
    - [0.3042566464557056, -0.0483338690310797]
    - [0.04893024652157434, 0.0]
    - [1.1807307377318461e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.741308040055544e-05}
  stable: true
  collocation_multipliers:
  - [0.3042566464557056, 0.0483338690310797]
  - [0.3042566464557056, -0.0483338690310797]
  - [0.04893024652157434, 0.0]
  - [1.1807307377318461e-08, 0.0]
  arclength: 9.333484547211015
  newton_iterations: 3
- parameter: 11.530638054237315
  frequency_hz: 11.5306380542
  initial_state: [-0.6310362119434522, -0.9134714892840669, 74.626194745899, -32.019915649201224]
  metrics:
    stroke_amplitude_deg: 71.18881085203742
    mean_lift_N: 0.04647524514846759
    mean_lift_gf: 4.7391560980016205
    mean_drag_N: 0.027142730267786044
    lift_to_drag: 1.7122538775557912
    lift_coefficient: 1.308591526233608
    aero_power_W: 0.18953906608170792
    damping_power_W: 0.0025744131517789967
    input_power_W: 0.19211895750879834
    rotation_amplitude_deg: 68.8552952955469
    alpha_midstroke_deg: 24.650261911282815
    flip_phase_deg: -21.45586588592231
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.30478615508624696, 0.030964432186799923]
    - [0.30478615508624696, -0.030964432186799923]
    - [0.04052890167402598, 0.0]
    - [1.509178077457787e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.8515016854449738e-05}
  stable: true
  collocation_multipliers:
  - [0.30478615508624696, 0.030964432186799923]
  - [0.30478615508624696, -0.030964432186799923]
  - [0.04052890167402598, 0.0]
  - [1.509178077457787e-08, 0.0]
  arclength: 9.38464837825747
  newton_iterations: 2
- parameter: 11.575053482416246
  frequency_hz: 11.5750534824
  initial_state: [-0.6432245397675067, -0.9052016625819413, 72.68197340949368, -10.693687869602448]
  metrics:
    stroke_amplitude_deg: 70.10157411356433
    mean_lift_N: 0.04554346705747666
    mean_lift_gf: 4.6441411753735125
    mean_drag_N: 0.026784970464385147
    lift_to_drag: 1.7003366540214744
    lift_coefficient: 1.3123120212735602
    aero_power_W: 0.1842176721853502
    damping_power_W: 0.0025564507563459347
    input_power_W: 0.18677648840822603
    rotation_amplitude_deg: 68.81059022542166
    alpha_midstroke_deg: 24.64416857133566
    flip_phase_deg: -21.243592927681078
    flip_duration: 0.15775
    floquet_multipliers:
    - [0.3835737471071602, 0.0]
    - [0.2355579149026512, 0.0]
    - [0.005737347032637519, 0.0]
    - [8.564400950436091e-08, 0.0]
    stable: true
    periodicity_residual: 0.0004253316936868706
  verification: {status: verified, energy_balance_error: 1.2664691097070418e-05}
  stable: true
  collocation_multipliers:
  - [0.3865197069975329, 0.0]
  - [0.23382243011318993, 0.0]
  - [0.005186366518778121, 0.0]
  - [1.2993484040338754e-07, 0.0]
  arclength: 9.4665105079318
  newton_iterations: 6
- parameter: 11.60666174110628
  frequency_hz: 11.6066617411
  initial_state: [-0.6541751847840979, -0.9074744101552327, 71.12367021123758, 22.568439451213592]
  metrics:
    stroke_amplitude_deg: 69.32200867373412
    mean_lift_N: 0.04447581337920179
    mean_lift_gf: 4.535270798815272
    mean_drag_N: 0.02618452128592585
    lift_to_drag: 1.6985536185115397
    lift_coefficient: 1.3034054668888173
    aero_power_W: 0.17993101044517013
    damping_power_W: 0.0025901725027543667
    input_power_W: 0.18252359782565375
    rotation_amplitude_deg: 68.82722174910403
    alpha_midstroke_deg: 24.6633259411495
    flip_phase_deg: -22.079549804937436
    flip_duration: 0.15125000000000002
    floquet_multipliers:
    - [1.3268560184937794, 0.0]
    - [0.21426614057242693, 0.1511443800253331]
    - [0.21426614057242693, -0.1511443800253331]
    - [6.731722749268654e-10, 0.0]
    stable: false
    periodicity_residual: 0.012665908126195675
  verification: {status: verified, energy_balance_error: 1.3230495990792822e-05}
  stable: false
  collocation_multipliers:
  - [1.2247527702618428, 0.0]
  - [0.21502083694838658, 0.1465404022828764]
  - [0.21502083694838658, -0.1465404022828764]
  - [9.481313613955807e-12, 0.0]
  arclength: 9.548372637606128
  newton_iterations: 8
- parameter: 11.697020685214499
  frequency_hz: 11.6970206852
  initial_state: [-0.6695158468910588, -0.9339370511397808, 67.34186803997868, 68.62893546768278]
  metrics:
    stroke_amplitude_deg: 67.02383042271559
    mean_lift_N: 0.04257814389074741
    mean_lift_gf: 4.341762364390227
    mean_drag_N: 0.025472316228782266
    lift_to_drag: 1.6715458267841594
    lift_coefficient: 1.3142872421853637
    aero_power_W: 0.16925179124635617
    damping_power_W: 0.002533851791175431
    input_power_W: 0.1717878261631033
    rotation_amplitude_deg: 68.72815841693901
    alpha_midstroke_deg: 24.769467215841196
    flip_phase_deg: -21.66392068694749
    flip_duration: 0.162
    floquet_multipliers:
    - [0.3019536553354627, 0.11447214337130548]
    - [0.3019536553354627, -0.11447214337130548]
    - [0.03788852560547667, 0.0]
    - [2.653255957968037e-08, 0.0]
    stable: true
    periodicity_residual: 0.0007239742480563521
  verification: {status: verified, energy_balance_error: 1.270826705519483e-05}
  stable: true
  collocation_multipliers:
  - [0.29824357085359565, 0.11747542748049661]
  - [0.29824357085359565, -0.11747542748049661]
  - [0.039140934158206915, 0.0]
  - [4.4852608367590235e-09, 0.0]
  arclength: 9.597489915410726
  newton_iterations: 6
- parameter: 11.71877087883601
  frequency_hz: 11.7187708788
  initial_state: [-0.6729891410241767, -0.9441544131369142, 66.43659228663888, 79.7525623980335]
  metrics:
    stroke_amplitude_deg: 66.47822004209276
    mean_lift_N: 0.04211488113870709
    mean_lift_gf: 4.294522710477797
    mean_drag_N: 0.02529517942124228
    lift_to_drag: 1.664937039479547
    lift_coefficient: 1.3165133239024056
    aero_power_W: 0.16666011209814702
    damping_power_W: 0.002523050812477162
    input_power_W: 0.16918526510965537
    rotation_amplitude_deg: 68.70555407218491
    alpha_midstroke_deg: 24.79425712514784
    flip_phase_deg: -21.53685854242022
    flip_duration: 0.1635
    floquet_multipliers:
    - [0.3047343120038852, 0.09669404886599263]
    - [0.3047343120038852, -0.09669404886599263]
    - [0.017787624957678452, 0.0]
    - [7.031266809664507e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2425426232168457e-05}
  stable: true
  collocation_multipliers:
  - [0.3047343120038852, 0.09669404886599263]
  - [0.3047343120038852, -0.09669404886599263]
  - [0.017787624957678452, 0.0]
  - [7.031266809664507e-08, 0.0]
  arclength: 9.646607193215324
  newton_iterations: 4
- parameter: 11.742490528238202
  frequency_hz: 11.7424905282
  initial_state: [-0.6769261615728612, -0.9595757488125992, 65.43722619719466, 94.38721769119391]
  metrics:
    stroke_amplitude_deg: 65.88100438844961
    mean_lift_N: 0.04156088768769158
    mean_lift_gf: 4.238031100089387
    mean_drag_N: 0.025063532146900554
    lift_to_drag: 1.658221492649078
    lift_coefficient: 1.317517904721335
    aero_power_W: 0.16375295287728703
    damping_power_W: 0.0025173139384012107
    input_power_W: 0.1662702481135255
    rotation_amplitude_deg: 68.68520775422284
    alpha_midstroke_deg: 24.75912075833658
    flip_phase_deg: -21.497513123958925
    flip_duration: 0.16375
    floquet_multipliers:
    - [0.3202361778693158, 0.0]
    - [0.3014054334575499, 0.0]
    - [-2.4305975527058038e-05, 2.7323709685841756e-05]
    - [-2.4305975527058038e-05, -2.7323709685841756e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.1248051258056198e-07}
  stable: true
  collocation_multipliers:
  - [0.3202361778693158, 0.0]
  - [0.3014054334575499, 0.0]
  - [-2.4305975527058038e-05, 2.7323709685841756e-05]
  - [-2.4305975527058038e-05, -2.7323709685841756e-05]
  arclength: 9.710459654361301
  newton_iterations: 4
- parameter: 11.759490842095529
  frequency_hz: 11.7594908421
  initial_state: [-0.6802615756752409, -0.9786240290417135, 64.71265155300826, 110.21256799050501]
  metrics:
    stroke_amplitude_deg: 65.45088968807596
    mean_lift_N: 0.041073118796847184
    mean_lift_gf: 4.188292515471357
    mean_drag_N: 0.024819314166591395
    lift_to_drag: 1.6548853252413636
    lift_coefficient: 1.3154129322217187
    aero_power_W: 0.1615327537254664
    damping_power_W: 0.0025241629730790712
    input_power_W: 0.1640569457415588
    rotation_amplitude_deg: 68.6805175558653
    alpha_midstroke_deg: 24.821258117284554
    flip_phase_deg: -21.68974274099157
    flip_duration: 0.16125
    floquet_multipliers:
    - [0.5276448478363345, 0.0]
    - [0.10089372244019125, 0.07463997135142966]
    - [0.10089372244019125, -0.07463997135142966]
    - [1.6209006047595058e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7703007442528277e-07}
  stable: true
  collocation_multipliers:
  - [0.5276448478363345, 0.0]
  - [0.10089372244019125, 0.07463997135142966]
  - [0.10089372244019125, -0.07463997135142966]
  - [1.6209006047595058e-08, 0.0]
  arclength: 9.751963754106187
  newton_iterations: 4
- parameter: 11.763910890499258
  frequency_hz: 11.7639108905
  initial_state: [-0.6828359901562454, -1.0184955074924094, 64.53865044570922, 139.73604442019965]
  metrics:
    stroke_amplitude_deg: 65.30979765683266
    mean_lift_N: 0.040548686646389845
    mean_lift_gf: 4.134815318828534
    mean_drag_N: 0.024416550055888928
    lift_to_drag: 1.6607049953238613
    lift_coefficient: 1.303254504226277
    aero_power_W: 0.1604793609556748
    damping_power_W: 0.0025661820330547705
    input_power_W: 0.16304554111003441
    rotation_amplitude_deg: 68.71999373223511
    alpha_midstroke_deg: 24.81642925692906
    flip_phase_deg: -22.803279815010402
    flip_duration: 0.15475
    floquet_multipliers:
    - [0.31783690761892774, 0.19075072444160593]
    - [0.31783690761892774, -0.19075072444160593]
    - [0.002512395741544227, 0.0]
    - [4.5126190829076054e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.152251786844807e-08}
  stable: true
  collocation_multipliers:
  - [0.31783690761892774, 0.19075072444160593]
  - [0.31783690761892774, -0.19075072444160593]
  - [0.002512395741544227, 0.0]
  - [4.5126190829076054e-07, 0.0]
  arclength: 9.805919083774539
  newton_iterations: 7
- parameter: 11.782214045822865
  frequency_hz: 11.7822140458
  initial_state: [-0.6840064874401446, -1.033163078947419, 63.862031683502764, 148.65058829625804]
  metrics:
    stroke_amplitude_deg: 64.84345756924542
    mean_lift_N: 0.04018585894439657
    mean_lift_gf: 4.097817189804528
    mean_drag_N: 0.02428364496520549
    lift_to_drag: 1.6548528444546264
    lift_coefficient: 1.306169931360907
    aero_power_W: 0.15845432329652603
    damping_power_W: 0.0025512669921969626
    input_power_W: 0.16100716011179617
    rotation_amplitude_deg: 68.69954400817606
    alpha_midstroke_deg: 24.83388821408966
    flip_phase_deg: -22.71284307390999
    flip_duration: 0.1575
    floquet_multipliers:
    - [0.2942569281154971, 0.19522704789801693]
    - [0.2942569281154971, -0.19522704789801693]
    - [0.047771948047084574, 0.0]
    - [3.869715807240933e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.750020260461567e-06}
  stable: true
  collocation_multipliers:
  - [0.2942569281154971, 0.19522704789801693]
  - [0.2942569281154971, -0.19522704789801693]
  - [0.047771948047084574, 0.0]
  - [3.869715807240933e-08, 0.0]
  arclength: 9.83829228157555
  newton_iterations: 5
- parameter: 11.805756437790073
  frequency_hz: 11.8057564378
  initial_state: [-0.6853058940653853, -1.0493856921968239, 62.97595264028591, 157.7168373063819]
  metrics:
    stroke_amplitude_deg: 64.2421876747689
    mean_lift_N: 0.039743823760871155
    mean_lift_gf: 4.052742145469773
    mean_drag_N: 0.024139695855261635
    lift_to_drag: 1.6464094659340271
    lift_coefficient: 1.3108528349497959
    aero_power_W: 0.15585465639906732
    damping_power_W: 0.002530026400285305
    input_power_W: 0.15838616745647893
    rotation_amplitude_deg: 68.66860283959458
    alpha_midstroke_deg: 24.8148398411259
    flip_phase_deg: -22.490550426161338
    flip_duration: 0.16150000000000003
    floquet_multipliers:
    - [0.29233796342199214, 0.19214745192817329]
    - [0.29233796342199214, -0.19214745192817329]
    - [0.06276548635149176, 0.0]
    - [3.863480107681924e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.373653963313838e-06}
  stable: true
  collocation_multipliers:
  - [0.29233796342199214, 0.19214745192817329]
  - [0.29233796342199214, -0.19214745192817329]
  - [0.06276548635149176, 0.0]
  - [3.863480107681924e-08, 0.0]
  arclength: 9.880377438716863
  newton_iterations: 2
- parameter: 11.842070694065926
  frequency_hz: 11.8420706941
  initial_state: [-0.6872180714114753, -1.0762371137497055, 61.62151851852436, 171.56693333180363]
  metrics:
    stroke_amplitude_deg: 63.326770156082944
    mean_lift_N: 0.03905441480370443
    mean_lift_gf: 3.982441996370262
    mean_drag_N: 0.023908135726413825
    lift_to_drag: 1.6335198716710029
    lift_coefficient: 1.3175063903668967
    aero_power_W: 0.15185876262471182
    damping_power_W: 0.0025001611930249652
    input_power_W: 0.15436022976586117
    rotation_amplitude_deg: 68.6205779175793
    alpha_midstroke_deg: 24.84146963159652
    flip_phase_deg: -22.142744284618583
    flip_duration: 0.16725
    floquet_multipliers:
    - [0.29186407214488397, 0.18582675750204128]
    - [0.29186407214488397, -0.18582675750204128]
    - [0.054230833353858685, 0.0]
    - [5.361872429593958e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.460392462262382e-06}
  stable: true
  collocation_multipliers:
  - [0.29186407214488397, 0.18582675750204128]
  - [0.29186407214488397, -0.18582675750204128]
  - [0.054230833353858685, 0.0]
  - [5.361872429593958e-08, 0.0]
  arclength: 9.947713690142965
  newton_iterations: 2
- parameter: 11.89376302483469
  frequency_hz: 11.8937630248
  initial_state: [-0.6902707819255952, -1.1245784979082791, 59.77671009281456, 193.31577984360482]
  metrics:
    stroke_amplitude_deg: 62.08255369841334
    mean_lift_N: 0.03804388016315149
    mean_lift_gf: 3.879396140695496
    mean_drag_N: 0.02352020808260794
    lift_to_drag: 1.6174976016170157
    lift_coefficient: 1.3237917433182425
    aero_power_W: 0.14622169396453955
    damping_power_W: 0.0024688383072744564
    input_power_W: 0.14873271151767808
    rotation_amplitude_deg: 68.56305508921815
    alpha_midstroke_deg: 24.878572825390638
    flip_phase_deg: -21.786366950556985
    flip_duration: 0.17187500000000003
    floquet_multipliers:
    - [0.30647319917538757, 0.18668789685061724]
    - [0.30647319917538757, -0.18668789685061724]
    - [0.028775903416604333, 0.0]
    - [1.271983681097233e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0002835909157688521}
  stable: true
  collocation_multipliers:
  - [0.30647319917538757, 0.18668789685061724]
  - [0.30647319917538757, -0.18668789685061724]
  - [0.028775903416604333, 0.0]
  - [1.271983681097233e-07, 0.0]
  arclength: 10.055451692424729
  newton_iterations: 5
- parameter: 11.933220144057278
  frequency_hz: 11.9332201441
  initial_state: [-0.6932007942276712, -1.185740933843559, 59.474873769683775, 118.71751133786604]
  metrics:
    stroke_amplitude_deg: 61.04915326831928
    mean_lift_N: 0.036990174065085646
    mean_lift_gf: 3.7719480215043513
    mean_drag_N: 0.023037057088523216
    lift_to_drag: 1.6056813994489645
    lift_coefficient: 1.322282808094753
    aero_power_W: 0.14135987635372846
    damping_power_W: 0.002473111420878716
    input_power_W: 0.1438302580330911
    rotation_amplitude_deg: 68.53682681205747
    alpha_midstroke_deg: 24.935183592074274
    flip_phase_deg: -21.98501738479195
    flip_duration: 0.168
    floquet_multipliers:
    - [0.6004340656666985, 0.0]
    - [0.10376365564869927, 0.10395768485158931]
    - [0.10376365564869927, -0.10395768485158931]
    - [3.927253789696163e-08, 0.0]
    stable: true
    periodicity_residual: 0.01833861485178372
  verification: {status: verified, energy_balance_error: -1.897890995540611e-05}
  stable: true
  collocation_multipliers:
  - [-0.21784345104291558, 0.0]
  - [0.1344752370623677, 0.10551262170348981]
  - [0.1344752370623677, -0.10551262170348981]
  - [3.482654032987315e-07, 0.0]
  arclength: 10.195511095391021
  newton_iterations: 10
- parameter: 12.017255785837053
  frequency_hz: 12.0172557858
  initial_state: [-0.6944426411601242, -1.121282755514504, 59.98167800317741, -223.5055436306152]
  metrics:
    stroke_amplitude_deg: 58.979994621729865
    mean_lift_N: 0.035046836286335224
    mean_lift_gf: 3.573782717475919
    mean_drag_N: 0.02212962443261849
    lift_to_drag: 1.5837067815157813
    lift_coefficient: 1.323552959441226
    aero_power_W: 0.13257758773290243
    damping_power_W: 0.0024482140438746125
    input_power_W: 0.13505540164539226
    rotation_amplitude_deg: 68.4805704538698
    alpha_midstroke_deg: 24.48357586315668
    flip_phase_deg: -22.64758137199044
    flip_duration: 0.1745
    floquet_multipliers:
    - [0.27174515870325894, 0.25397579685052013]
    - [0.27174515870325894, -0.25397579685052013]
    - [0.06144640202412608, 0.0]
    - [1.1185419719624969e-07, 0.0]
    stable: true
    periodicity_residual: 0.0008713924774429228
  verification: {status: verified, energy_balance_error: 0.00021916834317323627}
  stable: true
  collocation_multipliers:
  - [0.26658796901526766, 0.2634182332249433]
  - [0.26658796901526766, -0.2634182332249433]
  - [0.07172223624298317, 0.0]
  - [9.641939804124811e-08, 0.0]
  arclength: 10.279546737170795
  newton_iterations: 8
- parameter: 12.042079129112112
  frequency_hz: 12.0420791291
  initial_state: [-0.6936274182163167, -1.1017425145736546, 59.0595999986151, -223.82312357506163]
  metrics:
    stroke_amplitude_deg: 58.377374053505434
    mean_lift_N: 0.034607189509741294
    mean_lift_gf: 3.5289512228682876
    mean_drag_N: 0.02198528314267387
    lift_to_drag: 1.5741070644920672
    lift_coefficient: 1.3285773308978386
    aero_power_W: 0.1301802376823437
    damping_power_W: 0.002428586148517624
    input_power_W: 0.1326240059642941
    rotation_amplitude_deg: 68.44749339839181
    alpha_midstroke_deg: 24.467058517816515
    flip_phase_deg: -22.397924663553642
    flip_duration: 0.178875
    floquet_multipliers:
    - [0.26962734531915733, 0.2547777578631913]
    - [0.26962734531915733, -0.2547777578631913]
    - [0.05772855747516029, 0.0]
    - [1.4869679390347977e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011447500263908512}
  stable: true
  collocation_multipliers:
  - [0.26962734531915733, 0.2547777578631913]
  - [0.26962734531915733, -0.2547777578631913]
  - [0.05772855747516029, 0.0]
  - [1.4869679390347977e-07, 0.0]
  arclength: 10.329968122238661
  newton_iterations: 3
- parameter: 12.074216878214147
  frequency_hz: 12.0742168782
  initial_state: [-0.6927226510656795, -1.073715719354961, 57.87559135430719, -224.45821904411585]
  metrics:
    stroke_amplitude_deg: 57.609853423602004
    mean_lift_N: 0.034019387581338004
    mean_lift_gf: 3.469012107227035
    mean_drag_N: 0.021774321650245912
    lift_to_drag: 1.5623626824192616
    lift_coefficient: 1.3339132206871365
    aero_power_W: 0.12707154698550738
    damping_power_W: 0.002407663719560428
    input_power_W: 0.12947933379576415
    rotation_amplitude_deg: 68.40830916524764
    alpha_midstroke_deg: 24.456964643682767
    flip_phase_deg: -22.123255787944963
    flip_duration: 0.18250000000000002
    floquet_multipliers:
    - [0.27401529026553373, 0.2381840123233233]
    - [0.27401529026553373, -0.2381840123233233]
    - [0.031795868402771724, 0.0]
    - [2.695680229798226e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.506590182139378e-07}
  stable: true
  collocation_multipliers:
  - [0.27401529026553373, 0.2381840123233233]
  - [0.27401529026553373, -0.2381840123233233]
  - [0.031795868402771724, 0.0]
  - [2.695680229798226e-07, 0.0]
  arclength: 10.395515922826885
  newton_iterations: 4
- parameter: 12.117964787832125
  frequency_hz: 12.1179647878
  initial_state: [-0.6922576313215025, -1.0231451400937928, 56.28553106699083, -226.596828566036]
  metrics:
    stroke_amplitude_deg: 56.58913966144361
    mean_lift_N: 0.033148639851015925
    mean_lift_gf: 3.3802205494247195
    mean_drag_N: 0.021412385812352074
    lift_to_drag: 1.5481058552519453
    lift_coefficient: 1.3373735491427663
    aero_power_W: 0.12274017931865581
    damping_power_W: 0.0023919870631567484
    input_power_W: 0.12513504255614752
    rotation_amplitude_deg: 68.36710122353578
    alpha_midstroke_deg: 24.522972770899074
    flip_phase_deg: -21.957257296875177
    flip_duration: 0.18225
    floquet_multipliers:
    - [0.28508017849856127, 0.19642506030251314]
    - [0.28508017849856127, -0.19642506030251314]
    - [8.02558688483837e-05, 8.176520490750186e-05]
    - [8.02558688483837e-05, -8.176520490750186e-05]
    stable: true
    periodicity_residual: 0.00012399204842659047
  verification: {status: verified, energy_balance_error: 2.2984563525960205e-05}
  stable: true
  collocation_multipliers:
  - [0.28677374231033737, 0.19699101240188768]
  - [0.28677374231033737, -0.19699101240188768]
  - [0.00010204796485714703, 6.323526424336372e-05]
  - [0.00010204796485714703, -6.323526424336372e-05]
  arclength: 10.480728063591577
  newton_iterations: 3
- parameter: 12.146695441073105
  frequency_hz: 12.1466954411
  initial_state: [-0.69512804503034, -0.9298316667350807, 55.29039627122063, -234.0929910322636]
  metrics:
    stroke_amplitude_deg: 55.89770843867294
    mean_lift_N: 0.032228165162856016
    mean_lift_gf: 3.2863582531094733
    mean_drag_N: 0.020879518498379563
    lift_to_drag: 1.5435300945928043
    lift_coefficient: 1.3263063804161097
    aero_power_W: 0.1192839391924795
    damping_power_W: 0.002423382591583539
    input_power_W: 0.12171535123165379
    rotation_amplitude_deg: 68.3727020950011
    alpha_midstroke_deg: 24.505074498171606
    flip_phase_deg: -22.789475215420907
    flip_duration: 0.172625
    floquet_multipliers:
    - [1.1906363535899347, 0.0]
    - [0.11880371192674966, 0.26347263232739776]
    - [0.11880371192674966, -0.26347263232739776]
    - [2.1532985586671348e-08, 0.0]
    stable: false
    periodicity_residual: 0.004620929106711589
  verification: {status: verified, energy_balance_error: 6.596906232045909e-05}
  stable: false
  collocation_multipliers:
  - [1.0898443679910939, 0.0]
  - [0.1145343580023573, 0.2595435349017356]
  - [0.1145343580023573, -0.2595435349017356]
  - [2.238789305538182e-08, 0.0]
  arclength: 10.591503846585677
  newton_iterations: 4
- parameter: 12.145269656609775
  frequency_hz: 12.1452696566
  initial_state: [-0.6953823811734698, -0.9247623878566918, 55.33740679546797, -234.7035361568349]
  metrics:
    stroke_amplitude_deg: 55.91498812487869
    mean_lift_N: 0.03220595862483291
    mean_lift_gf: 3.284093816423846
    mean_drag_N: 0.02085914565257171
    lift_to_drag: 1.5439730447858613
    lift_coefficient: 1.3248844546273233
    aero_power_W: 0.11933086390431728
    damping_power_W: 0.002428580451079091
    input_power_W: 0.12175462140450524
    rotation_amplitude_deg: 68.37690489780053
    alpha_midstroke_deg: 24.4975390267052
    flip_phase_deg: -22.903950836541245
    flip_duration: 0.17175
    floquet_multipliers:
    - [1.5328789459185677, 0.0]
    - [0.12215962847451968, 0.2593396496609039]
    - [0.12215962847451968, -0.2593396496609039]
    - [2.5207006732014668e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.961205608047042e-05}
  stable: false
  collocation_multipliers:
  - [1.5328789459185677, 0.0]
  - [0.12215962847451968, 0.2593396496609039]
  - [0.12215962847451968, -0.2593396496609039]
  - [2.5207006732014668e-08, 0.0]
  arclength: 10.609504911322219
  newton_iterations: 10
- parameter: 12.14361018200958
  frequency_hz: 12.143610182
  initial_state: [-0.6962101618693161, -0.9108666721253484, 55.41748844454808, -236.19580819990423]
  metrics:
    stroke_amplitude_deg: 55.946131483324955
    mean_lift_N: 0.03215096020890967
    mean_lift_gf: 3.2784855387833427
    mean_drag_N: 0.020798457464480554
    lift_to_drag: 1.5458338804123732
    lift_coefficient: 1.321510933142305
    aero_power_W: 0.11935302137962392
    damping_power_W: 0.002438490958579198
    input_power_W: 0.12178681303776831
    rotation_amplitude_deg: 68.38795578729493
    alpha_midstroke_deg: 24.519643557224253
    flip_phase_deg: -23.158741249571783
    flip_duration: 0.16999999999999998
    floquet_multipliers:
    - [2.0844617912701375, 0.0]
    - [0.15355471776078905, 0.2838696019415821]
    - [0.15355471776078905, -0.2838696019415821]
    - [9.908251631050136e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.858628301037681e-05}
  stable: false
  collocation_multipliers:
  - [2.0844617912701375, 0.0]
  - [0.15355471776078905, 0.2838696019415821]
  - [0.15355471776078905, -0.2838696019415821]
  - [9.908251631050136e-09, 0.0]
  arclength: 10.620305550164144
  newton_iterations: 4
- parameter: 12.140167322251694
  frequency_hz: 12.1401673223
  initial_state: [-0.6973471407911399, -0.8932038167463191, 55.57755023136764, -238.15669212575457]
  metrics:
    stroke_amplitude_deg: 56.01886887852428
    mean_lift_N: 0.03210287986204266
    mean_lift_gf: 3.273582707860754
    mean_drag_N: 0.020727070547261892
    lift_to_drag: 1.5488382590700231
    lift_coefficient: 1.3168567947975063
    aero_power_W: 0.11952223011494693
    damping_power_W: 0.0024518238653261416
    input_power_W: 0.1219695094158798
    rotation_amplitude_deg: 68.40045799264792
    alpha_midstroke_deg: 24.571944482563744
    flip_phase_deg: -23.513119712312477
    flip_duration: 0.16775000000000004
    floquet_multipliers:
    - [3.3924013218778106, 0.0]
    - [0.1775155318033425, 0.28381483012366054]
    - [0.1775155318033425, -0.28381483012366054]
    - [5.942131245420022e-09, 0.0]
    stable: false
    periodicity_residual: 0.00937390111455172
  verification: {status: verified, energy_balance_error: -3.725983989796559e-05}
  stable: false
  collocation_multipliers:
  - [3.5489613506413527, 0.0]
  - [0.1858841555516207, 0.2856362334327714]
  - [0.1858841555516207, -0.2856362334327714]
  - [3.049501859152654e-09, 0.0]
  arclength: 10.634346380658645
  newton_iterations: 3
- parameter: 12.1355338109085
  frequency_hz: 12.1355338109
  initial_state: [-0.6986746745341648, -0.8688733748262909, 55.815036414847356, -240.70979192978555]
  metrics:
    stroke_amplitude_deg: 56.117416282023214
    mean_lift_N: 0.03204308693754408
    mean_lift_gf: 3.2674855264074973
    mean_drag_N: 0.02063214560166361
    lift_to_drag: 1.5530661500837988
    lift_coefficient: 1.3107921003831695
    aero_power_W: 0.1198054382313819
    damping_power_W: 0.002468349177503883
    input_power_W: 0.1222694602479237
    rotation_amplitude_deg: 68.42215217459822
    alpha_midstroke_deg: 24.604740362065794
    flip_phase_deg: -24.011687806458685
    flip_duration: 0.16550000000000004
    floquet_multipliers:
    - [1.1590520718013502, 0.0]
    - [0.22879295184587525, 0.2115957813263936]
    - [0.22879295184587525, -0.2115957813263936]
    - [2.1151404792023046e-08, 0.0]
    stable: false
    periodicity_residual: 0.0030052539291356485
  verification: {status: verified, energy_balance_error: -3.539036610861813e-05}
  stable: false
  collocation_multipliers:
  - [0.7952575472481814, 0.0]
  - [0.25749133492043935, 0.1832941568703567]
  - [0.25749133492043935, -0.1832941568703567]
  - [2.2799162418142357e-08, 0.0]
  arclength: 10.652599460301497
  newton_iterations: 4
- parameter: 12.136704831089794
  frequency_hz: 12.1367048311
  initial_state: [-0.6986563997502252, -0.8632994554889997, 55.796434661297376, -241.04669034449708]
  metrics:
    stroke_amplitude_deg: 56.08920360245816
    mean_lift_N: 0.032003634637248424
    mean_lift_gf: 3.2634625113824214
    mean_drag_N: 0.02060643323601071
    lift_to_drag: 1.5530894779655786
    lift_coefficient: 1.3102426976238497
    aero_power_W: 0.11970447711775148
    damping_power_W: 0.0024691589369374213
    input_power_W: 0.12216936870790214
    rotation_amplitude_deg: 68.42294299406214
    alpha_midstroke_deg: 24.503863784977852
    flip_phase_deg: -24.088498094623937
    flip_duration: 0.16550000000000004
    floquet_multipliers:
    - [0.31397581027698324, 0.35050061389092396]
    - [0.31397581027698324, -0.35050061389092396]
    - [0.04037562510176527, 0.0]
    - [2.475035668031069e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.4929760478364096e-05}
  stable: true
  collocation_multipliers:
  - [0.31397581027698324, 0.35050061389092396]
  - [0.31397581027698324, -0.35050061389092396]
  - [0.04037562510176527, 0.0]
  - [2.475035668031069e-07, 0.0]
  arclength: 10.65556558574346
  newton_iterations: 3
- parameter: 12.13935481671067
  frequency_hz: 12.1393548167
  initial_state: [-0.698404019545295, -0.8591174472392961, 55.722306760280716, -241.11785802577]
  metrics:
    stroke_amplitude_deg: 56.027367880278184
    mean_lift_N: 0.031952742893339256
    mean_lift_gf: 3.2582729977453315
    mean_drag_N: 0.020583592589942818
    lift_to_drag: 1.5523404261776648
    lift_coefficient: 1.3104759793668632
    aero_power_W: 0.119490899887484
    damping_power_W: 0.0024675711946237893
    input_power_W: 0.1219542563027864
    rotation_amplitude_deg: 68.42130525012342
    alpha_midstroke_deg: 24.529965481941694
    flip_phase_deg: -24.115147220132613
    flip_duration: 0.16599999999999998
    floquet_multipliers:
    - [0.2697237774230785, 0.3503011330690756]
    - [0.2697237774230785, -0.3503011330690756]
    - [-4.363896126713057e-05, 0.00010303955101108377]
    - [-4.363896126713057e-05, -0.00010303955101108377]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.456032982499153e-05}
  stable: true
  collocation_multipliers:
  - [0.2697237774230785, 0.3503011330690756]
  - [0.2697237774230785, -0.3503011330690756]
  - [-4.363896126713057e-05, 0.00010303955101108377]
  - [-4.363896126713057e-05, -0.00010303955101108377]
  arclength: 10.659421548818013
  newton_iterations: 3
- parameter: 12.142873696153641
  frequency_hz: 12.1428736962
  initial_state: [-0.6980207612269703, -0.8557403619988759, 55.615740749127404, -241.0312468034888]
  metrics:
    stroke_amplitude_deg: 55.94616919696513
    mean_lift_N: 0.031895138573537145
    mean_lift_gf: 3.252398991861354
    mean_drag_N: 0.0205623963170046
    lift_to_drag: 1.551139180561394
    lift_coefficient: 1.3111530821002435
    aero_power_W: 0.1192114320209461
    damping_power_W: 0.0024646186727126877
    input_power_W: 0.12167188433797879
    rotation_amplitude_deg: 68.417565789858
    alpha_midstroke_deg: 24.560054925633874
    flip_phase_deg: -24.112302036384268
    flip_duration: 0.1665
    floquet_multipliers:
    - [0.2574292580321718, 0.3462013290944838]
    - [0.2574292580321718, -0.3462013290944838]
    - [0.007113077990049632, 0.0]
    - [1.914099144015226e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.4242550796869176e-05}
  stable: true
  collocation_multipliers:
  - [0.2574292580321718, 0.3462013290944838]
  - [0.2574292580321718, -0.3462013290944838]
  - [0.007113077990049632, 0.0]
  - [1.914099144015226e-06, 0.0]
  arclength: 10.664434300814932
  newton_iterations: 2
- parameter: 12.148492005597024
  frequency_hz: 12.1484920056
  initial_state: [-0.6973756338926052, -0.8517759446695705, 55.4403923112589, -240.77882965993876]
  metrics:
    stroke_amplitude_deg: 55.81693179486713
    mean_lift_N: 0.03180940745130426
    mean_lift_gf: 3.2436568503315875
    mean_drag_N: 0.020534289443300022
    lift_to_drag: 1.5490873224095472
    lift_coefficient: 1.3124763478240657
    aero_power_W: 0.11876737388630922
    damping_power_W: 0.002459385089937421
    input_power_W: 0.12122265597556844
    rotation_amplitude_deg: 68.41084414475235
    alpha_midstroke_deg: 24.533635785657587
    flip_phase_deg: -24.082674525575992
    flip_duration: 0.1675
    floquet_multipliers:
    - [0.24554988809647565, 0.348354252495699]
    - [0.24554988809647565, -0.348354252495699]
    - [0.024198105518923086, 0.0]
    - [4.925853131489849e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.384681390762275e-05}
  stable: true
  collocation_multipliers:
  - [0.24554988809647565, 0.348354252495699]
  - [0.24554988809647565, -0.348354252495699]
  - [0.024198105518923086, 0.0]
  - [4.925853131489849e-07, 0.0]
  arclength: 10.672454704010002
  newton_iterations: 3
- parameter: 12.155750982743006
  frequency_hz: 12.1557509827
  initial_state: [-0.6965173750601786, -0.8476119417267983, 55.210160926341935, -240.3757454634781]
  metrics:
    stroke_amplitude_deg: 55.6504134303193
    mean_lift_N: 0.03170257648101116
    mean_lift_gf: 3.232763123085983
    mean_drag_N: 0.02050152194514057
    lift_to_drag: 1.5463523423208854
    lift_coefficient: 1.3143370500331182
    aero_power_W: 0.11819513432423168
    damping_power_W: 0.0024523318398987208
    input_power_W: 0.12064343577472515
    rotation_amplitude_deg: 68.40206999519137
    alpha_midstroke_deg: 24.549010036913902
    flip_phase_deg: -24.02723855709834
    flip_duration: 0.169
    floquet_multipliers:
    - [0.24628930905946472, 0.3403109790635948]
    - [0.24628930905946472, -0.3403109790635948]
    - [0.03711613513208401, 0.0]
    - [4.0505772380333494e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.340744881280408e-05}
  stable: true
  collocation_multipliers:
  - [0.24628930905946472, 0.3403109790635948]
  - [0.24628930905946472, -0.3403109790635948]
  - [0.03711613513208401, 0.0]
  - [4.0505772380333494e-07, 0.0]
  arclength: 10.682881228163593
  newton_iterations: 3
- parameter: 12.16518708686824
  frequency_hz: 12.1651870869
  initial_state: [-0.6954166101640893, -0.8428039290123845, 54.910160402840916, -239.8098065690497]
  metrics:
    stroke_amplitude_deg: 55.436818472939756
    mean_lift_N: 0.03156703804708587
    mean_lift_gf: 3.2189420492304577
    mean_drag_N: 0.020461350714110264
    lift_to_drag: 1.5427641355718056
    lift_coefficient: 1.3167769756171124
    aero_power_W: 0.11745795867022144
    damping_power_W: 0.0024431218497564466
    input_power_W: 0.11989713847683406
    rotation_amplitude_deg: 68.3904608735069
    alpha_midstroke_deg: 24.509014661963015
    flip_phase_deg: -23.944478295868933
    flip_duration: 0.17075
    floquet_multipliers:
    - [0.24476852399262725, 0.3376715637614236]
    - [0.24476852399262725, -0.3376715637614236]
    - [0.046839827509642815, 0.0]
    - [3.5785927706821567e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.287854233972937e-05}
  stable: true
  collocation_multipliers:
  - [0.24476852399262725, 0.3376715637614236]
  - [0.24476852399262725, -0.3376715637614236]
  - [0.046839827509642815, 0.0]
  - [3.5785927706821567e-07, 0.0]
  arclength: 10.69643570956326
  newton_iterations: 2
- parameter: 12.180196437380221
  frequency_hz: 12.1801964374
  initial_state: [-0.6936528822095941, -0.8358216256598603, 54.4314951905095, -238.86385800915798]
  metrics:
    stroke_amplitude_deg: 55.09905659491333
    mean_lift_N: 0.03135350759267655
    mean_lift_gf: 3.197168002597885
    mean_drag_N: 0.020398721491853088
    lift_to_drag: 1.5370329755812697
    lift_coefficient: 1.3206927500470556
    aero_power_W: 0.11628986447668839
    damping_power_W: 0.0024285756663321345
    input_power_W: 0.11871463268346373
    rotation_amplitude_deg: 68.3717214879707
    alpha_midstroke_deg: 24.52801533062048
    flip_phase_deg: -23.800755300561185
    flip_duration: 0.17375000000000002
    floquet_multipliers:
    - [0.24238488568771588, 0.3352435766493021]
    - [0.24238488568771588, -0.3352435766493021]
    - [0.05528416389880279, 0.0]
    - [3.2766927831652684e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.2072369435248405e-05}
  stable: true
  collocation_multipliers:
  - [0.24238488568771588, 0.3352435766493021]
  - [0.24238488568771588, -0.3352435766493021]
  - [0.05528416389880279, 0.0]
  - [3.2766927831652684e-07, 0.0]
  arclength: 10.71812287980273
  newton_iterations: 2
- parameter: 12.204079110939935
  frequency_hz: 12.2040791109
  initial_state: [-0.6908871589974718, -0.8252566452358304, 53.67358236134921, -237.3271494660711]
  metrics:
    stroke_amplitude_deg: 54.569239505635366
    mean_lift_N: 0.03101570880400559
    mean_lift_gf: 3.1627221124446767
    mean_drag_N: 0.02029861573441785
    lift_to_drag: 1.5279716217996133
    lift_coefficient: 1.3267480273347723
    aero_power_W: 0.11444757051985922
    damping_power_W: 0.0024062021922760346
    input_power_W: 0.11685017510202006
    rotation_amplitude_deg: 68.34178987911274
    alpha_midstroke_deg: 24.595901883950976
    flip_phase_deg: -23.561506765445237
    flip_duration: 0.17875000000000002
    floquet_multipliers:
    - [0.23996225154811923, 0.33219146741838607]
    - [0.23996225154811923, -0.33219146741838607]
    - [0.06083602055723835, 0.0]
    - [3.4473503727836975e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.078823041606495e-05}
  stable: true
  collocation_multipliers:
  - [0.23996225154811923, 0.33219146741838607]
  - [0.23996225154811923, -0.33219146741838607]
  - [0.06083602055723835, 0.0]
  - [3.4473503727836975e-07, 0.0]
  arclength: 10.752822352185879
  newton_iterations: 2
- parameter: 12.24187840250297
  frequency_hz: 12.2418784025
  initial_state: [-0.6866186952210634, -0.8085158347359624, 52.48587828680077, -234.93764687284545]
  metrics:
    stroke_amplitude_deg: 53.74694559784079
    mean_lift_N: 0.030479118372536185
    mean_lift_gf: 3.1080051161748594
    mean_drag_N: 0.020133050329662998
    lift_to_drag: 1.5138847752061606
    lift_coefficient: 1.335707214628039
    aero_power_W: 0.11156262623714883
    damping_power_W: 0.002373322815615877
    input_power_W: 0.11393268701471862
    rotation_amplitude_deg: 68.29418354479454
    alpha_midstroke_deg: 24.54399665391774
    flip_phase_deg: -23.180205361007744
    flip_duration: 0.187
    floquet_multipliers:
    - [0.23710185285754068, 0.3275111868940215]
    - [0.23710185285754068, -0.3275111868940215]
    - [0.06087418859230492, 0.0]
    - [4.098298425020944e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.863127458463436e-05}
  stable: true
  collocation_multipliers:
  - [0.23710185285754068, 0.3275111868940215]
  - [0.23710185285754068, -0.3275111868940215]
  - [0.06087418859230492, 0.0]
  - [4.098298425020944e-07, 0.0]
  arclength: 10.808341507998916
  newton_iterations: 2
- parameter: 12.30070413677028
  frequency_hz: 12.3007041368
  initial_state: [-0.68024166806282, -0.7797407460490078, 50.66411534098958, -231.4821976876547]
  metrics:
    stroke_amplitude_deg: 52.49912470576766
    mean_lift_N: 0.029624904193363746
    mean_lift_gf: 3.0208995113890826
    mean_drag_N: 0.019846236137913587
    lift_to_drag: 1.4927215411273536
    lift_coefficient: 1.3477379417058846
    aero_power_W: 0.10711255332805865
    damping_power_W: 0.00232987540696854
    input_power_W: 0.10943972736227332
    rotation_amplitude_deg: 68.22714945293761
    alpha_midstroke_deg: 24.585456559574443
    flip_phase_deg: -22.626746718961805
    flip_duration: 0.1985
    floquet_multipliers:
    - [0.23597428631967643, 0.31785211410331043]
    - [0.23597428631967643, -0.31785211410331043]
    - [0.046510450384209874, 0.0]
    - [7.011397809878296e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.468365756178884e-05}
  stable: true
  collocation_multipliers:
  - [0.23597428631967643, 0.31785211410331043]
  - [0.23597428631967643, -0.31785211410331043]
  - [0.046510450384209874, 0.0]
  - [7.011397809878296e-07, 0.0]
  arclength: 10.897172157299776
  newton_iterations: 2
- parameter: 12.385922969432794
  frequency_hz: 12.3859229694
  initial_state: [-0.6721771964630815, -0.7174181960545252, 48.06923594284933, -227.81094521024826]
  metrics:
    stroke_amplitude_deg: 50.742803861512165
    mean_lift_N: 0.028268896405844828
    mean_lift_gf: 2.8826251988033453
    mean_drag_N: 0.01930483193864311
    lift_to_drag: 1.4643430461188351
    lift_coefficient: 1.3577373147885843
    aero_power_W: 0.1005653364613673
    damping_power_W: 0.002293592619356248
    input_power_W: 0.10285729100401163
    rotation_amplitude_deg: 68.1459087862052
    alpha_midstroke_deg: 24.701519794913022
    flip_phase_deg: -22.153390236611557
    flip_duration: 0.19925
    floquet_multipliers:
    - [0.24798073250262936, 0.27654778793843104]
    - [0.24798073250262936, -0.27654778793843104]
    - [0.0017237677147029058, 0.0]
    - [3.167732283181142e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.5925722872215886e-05}
  stable: true
  collocation_multipliers:
  - [0.24798073250262936, 0.27654778793843104]
  - [0.24798073250262936, -0.27654778793843104]
  - [0.0017237677147029058, 0.0]
  - [3.167732283181142e-05, 0.0]
  arclength: 11.039301196181153
  newton_iterations: 3
- parameter: 12.423635599733618
  frequency_hz: 12.4236355997
  initial_state: [-0.6704970389450483, -0.6502999250767756, 46.915172359006334, -227.949628851533]
  metrics:
    stroke_amplitude_deg: 49.961487860328
    mean_lift_N: 0.02745292805564781
    mean_lift_gf: 2.7994195832060704
    mean_drag_N: 0.018878046226141806
    lift_to_drag: 1.454225067932705
    lift_coefficient: 1.3518643255266927
    aero_power_W: 0.09727997650226505
    damping_power_W: 0.002308127186362224
    input_power_W: 0.09958465989067991
    rotation_amplitude_deg: 68.13145791941194
    alpha_midstroke_deg: 24.748880914347804
    flip_phase_deg: -22.572226558606754
    flip_duration: 0.19050000000000003
    floquet_multipliers:
    - [0.48206088368842614, 0.0]
    - [0.09233313599396405, 0.1570280424831282]
    - [0.09233313599396405, -0.1570280424831282]
    - [5.564724502887546e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.458161077365472e-05}
  stable: true
  collocation_multipliers:
  - [0.48206088368842614, 0.0]
  - [0.09233313599396405, 0.1570280424831282]
  - [0.09233313599396405, -0.1570280424831282]
  - [5.564724502887546e-07, 0.0]
  arclength: 11.131685071454049
  newton_iterations: 6
- parameter: 12.428219706511474
  frequency_hz: 12.4282197065
  initial_state: [-0.6712333104122197, -0.6221456335539426, 46.76875756729257, -228.68359441157347]
  metrics:
    stroke_amplitude_deg: 49.857190915222965
    mean_lift_N: 0.027249599984480045
    mean_lift_gf: 2.7786858901337403
    mean_drag_N: 0.01873807056652225
    lift_to_drag: 1.4542372379130986
    lift_coefficient: 1.3464779541997578
    aero_power_W: 0.09668680012127119
    damping_power_W: 0.002322191505107544
    input_power_W: 0.09900566664167273
    rotation_amplitude_deg: 68.13895066408887
    alpha_midstroke_deg: 24.687734464060394
    flip_phase_deg: -22.936686348386573
    flip_duration: 0.18675
    floquet_multipliers:
    - [0.7723823246816514, 0.0]
    - [0.06222219757015247, 0.24329730110529987]
    - [0.06222219757015247, -0.24329730110529987]
    - [2.057685248363217e-07, 0.0]
    stable: true
    periodicity_residual: 0.0011874024227463914
  verification: {status: verified, energy_balance_error: -3.358378180547732e-05}
  stable: true
  collocation_multipliers:
  - [0.7733176760855393, 0.0]
  - [0.06219546051953999, 0.24597835577512808]
  - [0.06219546051953999, -0.24597835577512808]
  - [1.919638551874728e-07, 0.0]
  arclength: 11.154781040272272
  newton_iterations: 4
- parameter: 12.425985113268627
  frequency_hz: 12.4259851133
  initial_state: [-0.6738248476272919, -0.574115056205712, 46.83347892798342, -230.38337534942826]
  metrics:
    stroke_amplitude_deg: 49.884209473227685
    mean_lift_N: 0.027034892044606105
    mean_lift_gf: 2.7567917733992857
    mean_drag_N: 0.018539024371195773
    lift_to_drag: 1.458269405298934
    lift_coefficient: 1.3349019405961537
    aero_power_W: 0.09642235419233776
    damping_power_W: 0.0023513351738950394
    input_power_W: 0.09877060443018773
    rotation_amplitude_deg: 68.16318439802234
    alpha_midstroke_deg: 24.734688669065505
    flip_phase_deg: -23.72627407521831
    flip_duration: 0.18100000000000002
    floquet_multipliers:
    - [2.05359806395646, 0.0]
    - [0.09762376832971761, 0.32936203892479354]
    - [0.09762376832971761, -0.32936203892479354]
    - [4.5568148483555534e-08, 0.0]
    stable: false
    periodicity_residual: 0.0025168687213936673
  verification: {status: verified, energy_balance_error: -3.123334177070738e-05}
  stable: false
  collocation_multipliers:
  - [2.0910073979276076, 0.0]
  - [0.09999952098224416, 0.33276736856262024]
  - [0.09999952098224416, -0.33276736856262024]
  - [3.604160866231201e-08, 0.0]
  arclength: 11.184805799735964
  newton_iterations: 4
- parameter: 12.420625318836754
  frequency_hz: 12.4206253188
  initial_state: [-0.6757785232755014, -0.547582489945166, 47.00221985927958, -231.44650391614704]
  metrics:
    stroke_amplitude_deg: 49.983664648461314
    mean_lift_N: 0.026971838859875932
    mean_lift_gf: 2.750362137924361
    mean_drag_N: 0.018445282793917685
    lift_to_drag: 1.4622621491479584
    lift_coefficient: 1.3276390481769873
    aero_power_W: 0.09659701810746256
    damping_power_W: 0.0023690804126652257
    input_power_W: 0.09896313473461286
    rotation_amplitude_deg: 68.18185177752353
    alpha_midstroke_deg: 24.6906350493527
    flip_phase_deg: -24.231962416028974
    flip_duration: 0.17800000000000002
    floquet_multipliers:
    - [4.2335384802045, 0.0]
    - [0.13341835442206346, 0.3434764145754703]
    - [0.13341835442206346, -0.3434764145754703]
    - [1.362951456002882e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.994837949372066e-05}
  stable: false
  collocation_multipliers:
  - [4.2335384802045, 0.0]
  - [0.13341835442206346, 0.3434764145754703]
  - [0.13341835442206346, -0.3434764145754703]
  - [1.362951456002882e-08, 0.0]
  arclength: 11.204321893387363
  newton_iterations: 5
- parameter: 12.412070692357169
  frequency_hz: 12.4120706924
  initial_state: [-0.67841263367038, -0.5127113037776452, 47.290561726168136, -232.74295387931642]
  metrics:
    stroke_amplitude_deg: 50.14898222908154
    mean_lift_N: 0.026917677013109587
    mean_lift_gf: 2.7448391665971137
    mean_drag_N: 0.018331376138059033
    lift_to_drag: 1.4683936879798098
    lift_coefficient: 1.318066800292796
    aero_power_W: 0.09700582426950823
    damping_power_W: 0.002391476257589273
    input_power_W: 0.09939449503261673
    rotation_amplitude_deg: 68.20648804555503
    alpha_midstroke_deg: 24.71433458538744
    flip_phase_deg: -24.93504534663849
    flip_duration: 0.17425000000000002
    floquet_multipliers:
    - [2.39035310053875, 0.0]
    - [0.18532436466345537, 0.3055986754787466]
    - [0.18532436466345537, -0.3055986754787466]
    - [3.99969933660745e-08, 0.0]
    stable: false
    periodicity_residual: 0.002656564725015714
  verification: {status: verified, energy_balance_error: -2.822585375427233e-05}
  stable: false
  collocation_multipliers:
  - [1.8464834976298845, 0.0]
  - [0.19733541495807128, 0.29738565130394534]
  - [0.19733541495807128, -0.29738565130394534]
  - [4.0332220393371634e-08, 0.0]
  arclength: 11.22969281513418
  newton_iterations: 4
- parameter: 12.412705513580155
  frequency_hz: 12.4127055136
  initial_state: [-0.6785086279928925, -0.5050690420403737, 47.2933016392847, -232.80389876199465]
  metrics:
    stroke_amplitude_deg: 50.13712892249726
    mean_lift_N: 0.026882611962576717
    mean_lift_gf: 2.741263526543388
    mean_drag_N: 0.01830206624465943
    lift_to_drag: 1.4688293443600173
    lift_coefficient: 1.3168375708609155
    aero_power_W: 0.09697065729818363
    damping_power_W: 0.0023935445701087914
    input_power_W: 0.09936143698017062
    rotation_amplitude_deg: 68.21082335063741
    alpha_midstroke_deg: 24.7640415712652
    flip_phase_deg: -25.065244444598292
    flip_duration: 0.17425000000000002
    floquet_multipliers:
    - [0.31399844680242617, 0.44269342749954327]
    - [0.31399844680242617, -0.44269342749954327]
    - [0.09776570553932591, 0.0]
    - [4.3419547118700083e-07, 0.0]
    stable: true
    periodicity_residual: 0.0004990785243162454
  verification: {status: verified, energy_balance_error: -2.782657141273896e-05}
  stable: true
  collocation_multipliers:
  - [0.297650649487592, 0.4499861424152769]
  - [0.297650649487592, -0.4499861424152769]
  - [0.07952720134841133, 0.0]
  - [4.930106532317768e-07, 0.0]
  arclength: 11.233815589918038
  newton_iterations: 4
- parameter: 12.416924467373406
  frequency_hz: 12.4169244674
  initial_state: [-0.6778705412192627, -0.4998937166420086, 47.19857546880569, -232.5517205716208]
  metrics:
    stroke_amplitude_deg: 50.054705221502935
    mean_lift_N: 0.02682087190487337
    mean_lift_gf: 2.7349677927603584
    mean_drag_N: 0.018274240469714438
    lift_to_drag: 1.4676873684202145
    lift_coefficient: 1.3172480621464966
    aero_power_W: 0.09673917879491555
    damping_power_W: 0.0023911252295379937
    input_power_W: 0.09912757520460644
    rotation_amplitude_deg: 68.20737627589823
    alpha_midstroke_deg: 24.747110521438263
    flip_phase_deg: -25.114080222101062
    flip_duration: 0.17475000000000002
    floquet_multipliers:
    - [0.21315676935839364, 0.4492264756297599]
    - [0.21315676935839364, -0.4492264756297599]
    - [-0.0001753133571322465, 0.00014193553809621577]
    - [-0.0001753133571322465, -0.00014193553809621577]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.7528362733254628e-05}
  stable: true
  collocation_multipliers:
  - [0.21315676935839364, 0.4492264756297599]
  - [0.21315676935839364, -0.4492264756297599]
  - [-0.0001753133571322465, 0.00014193553809621577]
  - [-0.0001753133571322465, -0.00014193553809621577]
  arclength: 11.239175197137053
  newton_iterations: 3
- parameter: 12.422255089734678
  frequency_hz: 12.4222550897
  initial_state: [-0.6769645988887674, -0.497136396241433, 47.06946721507046, -232.18356317492615]
  metrics:
    stroke_amplitude_deg: 49.95046093912903
    mean_lift_N: 0.026756881091207767
    mean_lift_gf: 2.728442545742712
    mean_drag_N: 0.018252753833532434
    lift_to_drag: 1.465909272388929
    lift_coefficient: 1.3184636868950121
    aero_power_W: 0.09644616427775164
    damping_power_W: 0.0023867915327155124
    input_power_W: 0.09883025312231941
    rotation_amplitude_deg: 68.20300250426871
    alpha_midstroke_deg: 24.712869572314986
    flip_phase_deg: -25.10767233101784
    flip_duration: 0.17575000000000002
    floquet_multipliers:
    - [0.19672915493802812, 0.4438415029901334]
    - [0.19672915493802812, -0.4438415029901334]
    - [0.006433814975753368, 0.0]
    - [8.329303015311254e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.734676945932741e-05}
  stable: true
  collocation_multipliers:
  - [0.19672915493802812, 0.4438415029901334]
  - [0.19672915493802812, -0.4438415029901334]
  - [0.006433814975753368, 0.0]
  - [8.329303015311254e-06, 0.0]
  arclength: 11.246142686521774
  newton_iterations: 3
- parameter: 12.429180995490343
  frequency_hz: 12.4291809955
  initial_state: [-0.6757588788578628, -0.4949035202977871, 46.89868560965408, -231.69031463701532]
  metrics:
    stroke_amplitude_deg: 49.81554705116636
    mean_lift_N: 0.026678739340411668
    mean_lift_gf: 2.720474304722986
    mean_drag_N: 0.01822958421034903
    lift_to_drag: 1.4634858937301494
    lift_coefficient: 1.3202708739920648
    aero_power_W: 0.09606592663451763
    damping_power_W: 0.002380758316121327
    input_power_W: 0.09844400922930115
    rotation_amplitude_deg: 68.19625565746472
    alpha_midstroke_deg: 24.81582682328586
    flip_phase_deg: -25.07478722077201
    flip_duration: 0.17700000000000002
    floquet_multipliers:
    - [0.19125147430866568, 0.4375555327076563]
    - [0.19125147430866568, -0.4375555327076563]
    - [0.017256017859157785, 0.0]
    - [3.412147737038917e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.718013375072003e-05}
  stable: true
  collocation_multipliers:
  - [0.19125147430866568, 0.4375555327076563]
  - [0.19125147430866568, -0.4375555327076563]
  - [0.017256017859157785, 0.0]
  - [3.412147737038917e-06, 0.0]
  arclength: 11.25520042272191
  newton_iterations: 2
- parameter: 12.440249077917445
  frequency_hz: 12.4402490779
  initial_state: [-0.6738243066532257, -0.4924151779933619, 46.624071655056085, -230.8945230198008]
  metrics:
    stroke_amplitude_deg: 49.601513623881544
    mean_lift_N: 0.026557982592887545
    mean_lift_gf: 2.708160543395303
    mean_drag_N: 0.01819618307140697
    lift_to_drag: 1.4595359086389992
    lift_coefficient: 1.3233040521929833
    aero_power_W: 0.09546054526823922
    damping_power_W: 0.002370891107376934
    input_power_W: 0.09782879808066625
    rotation_amplitude_deg: 68.18428063513934
    alpha_midstroke_deg: 24.809413193369537
    flip_phase_deg: -25.00212519636395
    flip_duration: 0.179
    floquet_multipliers:
    - [0.18497038610635935, 0.43435295349740893]
    - [0.18497038610635935, -0.43435295349740893]
    - [0.028125659071679337, 0.0]
    - [2.212441079377086e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.6968489868688938e-05}
  stable: true
  collocation_multipliers:
  - [0.18497038610635935, 0.43435295349740893]
  - [0.18497038610635935, -0.43435295349740893]
  - [0.028125659071679337, 0.0]
  - [2.212441079377086e-06, 0.0]
  arclength: 11.269692800642128
  newton_iterations: 2
- parameter: 12.457933786648281
  frequency_hz: 12.4579337866
  initial_state: [-0.6707475089250771, -0.4894772079469904, 46.1854132724236, -229.62393709681209]
  metrics:
    stroke_amplitude_deg: 49.263027506617085
    mean_lift_N: 0.02636891991006931
    mean_lift_gf: 2.688881515101417
    mean_drag_N: 0.018145605901793586
    lift_to_drag: 1.4531848676082455
    lift_coefficient: 1.3282220297146006
    aero_power_W: 0.09449894641727995
    damping_power_W: 0.0023551267052045093
    input_power_W: 0.09685148904109195
    rotation_amplitude_deg: 68.16561819554313
    alpha_midstroke_deg: 24.757963324941315
    flip_phase_deg: -24.865944313135326
    flip_duration: 0.18225
    floquet_multipliers:
    - [0.18359945170392372, 0.42773845957981843]
    - [0.18359945170392372, -0.42773845957981843]
    - [0.037633092564412905, 0.0]
    - [1.8225721546686928e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.668086384724282e-05}
  stable: true
  collocation_multipliers:
  - [0.18359945170392372, 0.42773845957981843]
  - [0.18359945170392372, -0.42773845957981843]
  - [0.037633092564412905, 0.0]
  - [1.8225721546686928e-06, 0.0]
  arclength: 11.292880605314476
  newton_iterations: 2
- parameter: 12.486203033532496
  frequency_hz: 12.4862030335
  initial_state: [-0.665904685317917, -0.48573668890115684, 45.489228627950475, -227.61616078870574]
  metrics:
    stroke_amplitude_deg: 48.73051606732667
    mean_lift_N: 0.02607031074355393
    mean_lift_gf: 2.658431854257461
    mean_drag_N: 0.018065692694513316
    lift_to_drag: 1.4430839262239679
    lift_coefficient: 1.335967743690755
    aero_power_W: 0.09297641931075294
    damping_power_W: 0.002330507324800668
    input_power_W: 0.09530442359648972
    rotation_amplitude_deg: 68.13457060229936
    alpha_midstroke_deg: 24.77422668410593
    flip_phase_deg: -24.627619576164168
    flip_duration: 0.1885
    floquet_multipliers:
    - [0.17996996986750746, 0.42318802560745333]
    - [0.17996996986750746, -0.42318802560745333]
    - [0.04595452213250177, 0.0]
    - [1.7651315381273475e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.6263618932207934e-05}
  stable: true
  collocation_multipliers:
  - [0.17996996986750746, 0.42318802560745333]
  - [0.17996996986750746, -0.42318802560745333]
  - [0.04595452213250177, 0.0]
  - [1.7651315381273475e-06, 0.0]
  arclength: 11.329981092790234
  newton_iterations: 2
- parameter: 12.531375655467722
  frequency_hz: 12.5313756555
  initial_state: [-0.6583542379307566, -0.4804864925397597, 44.39176578215601, -224.48221492702913]
  metrics:
    stroke_amplitude_deg: 47.89936373360678
    mean_lift_N: 0.025596071478497903
    mean_lift_gf: 2.6100729075166242
    mean_drag_N: 0.017934198173163822
    lift_to_drag: 1.427221403006412
    lift_coefficient: 1.3478106947574895
    aero_power_W: 0.0905780631282531
    damping_power_W: 0.0022932661705291637
    input_power_W: 0.09286895045952406
    rotation_amplitude_deg: 68.08781617308289
    alpha_midstroke_deg: 24.8139389623806
    flip_phase_deg: -24.225998333201545
    flip_duration: 0.2005
    floquet_multipliers:
    - [0.17445425500327907, 0.4173457592737314]
    - [0.17445425500327907, -0.4173457592737314]
    - [0.0529212715831322, 0.0]
    - [1.869528446276152e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.5615011760470132e-05}
  stable: true
  collocation_multipliers:
  - [0.17445425500327907, 0.4173457592737314]
  - [0.17445425500327907, -0.4173457592737314]
  - [0.0529212715831322, 0.0]
  - [1.869528446276152e-06, 0.0]
  arclength: 11.389341872751446
  newton_iterations: 2
- parameter: 12.603430597863849
  frequency_hz: 12.6034305979
  initial_state: [-0.6468300420743491, -0.47141478992920016, 42.682434440328926, -219.71656627097528]
  metrics:
    stroke_amplitude_deg: 46.62125914847617
    mean_lift_N: 0.024839695351004838
    mean_lift_gf: 2.5329440074852103
    mean_drag_N: 0.017707385418079535
    lift_to_drag: 1.402787298323732
    lift_coefficient: 1.3649391486264575
    aero_power_W: 0.08683175446046189
    damping_power_W: 0.00224033697225346
    input_power_W: 0.08906990936148276
    rotation_amplitude_deg: 68.0142668152111
    alpha_midstroke_deg: 24.782077712425693
    flip_phase_deg: -23.580321469993674
    flip_duration: 0.22825
    floquet_multipliers:
    - [0.16349609630182788, 0.4101335528689567]
    - [0.16349609630182788, -0.4101335528689567]
    - [0.055350560565850714, 0.0]
    - [2.0200434492561594e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.4498410835123454e-05}
  stable: true
  collocation_multipliers:
  - [0.16349609630182788, 0.4101335528689567]
  - [0.16349609630182788, -0.4101335528689567]
  - [0.055350560565850714, 0.0]
  - [2.0200434492561594e-06, 0.0]
  arclength: 11.484319120689385
  newton_iterations: 3
- parameter: 12.69597654256334
  frequency_hz: 12.6959765426
  initial_state: [-0.6329508613186874, -0.4543043827270809, 40.552864053271726, -214.07980762602523]
  metrics:
    stroke_amplitude_deg: 45.05457643984266
    mean_lift_N: 0.02385232130571415
    mean_lift_gf: 2.432259875259559
    mean_drag_N: 0.017371543098323807
    lift_to_drag: 1.3730686543336315
    lift_coefficient: 1.383035019696549
    aero_power_W: 0.0821185253681614
    damping_power_W: 0.0021864799561093105
    input_power_W: 0.08430309178194341
    rotation_amplitude_deg: 67.93008514684303
    alpha_midstroke_deg: 24.864513097236365
    flip_phase_deg: -22.825292147711334
    flip_duration: 0.23900000000000002
    floquet_multipliers:
    - [0.1646123412408103, 0.3957331405216233]
    - [0.1646123412408103, -0.3957331405216233]
    - [0.04076483621342515, 0.0]
    - [4.591058596389351e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.2698364755737237e-05}
  stable: true
  collocation_multipliers:
  - [0.1646123412408103, 0.3957331405216233]
  - [0.1646123412408103, -0.3957331405216233]
  - [0.04076483621342515, 0.0]
  - [4.591058596389351e-06, 0.0]
  arclength: 11.607789543008707
  newton_iterations: 2
- parameter: 12.83434227628171
  frequency_hz: 12.8343422763
  initial_state: [-0.6147121559189664, -0.39232407038853095, 37.422507211746925, -206.94753002240498]
  metrics:
    stroke_amplitude_deg: 42.831976431351286
    mean_lift_N: 0.02222325555530404
    mean_lift_gf: 2.266141399489534
    mean_drag_N: 0.016679009856716918
    lift_to_drag: 1.3324085629911875
    lift_coefficient: 1.3952010275264406
    aero_power_W: 0.07497692578887774
    damping_power_W: 0.0021525119435474005
    input_power_W: 0.07712804883130456
    rotation_amplitude_deg: 67.82831151759808
    alpha_midstroke_deg: 24.918328748574847
    flip_phase_deg: -22.328034956730452
    flip_duration: 0.22375
    floquet_multipliers:
    - [0.1804275702979723, 0.3388958261670688]
    - [0.1804275702979723, -0.3388958261670688]
    - [-0.0005607349457879871, 0.0002270799161233313]
    - [-0.0005607349457879871, -0.0002270799161233313]
    stable: true
    periodicity_residual: 0.00022234072471435584
  verification: {status: verified, energy_balance_error: -1.800773054199162e-05}
  stable: true
  collocation_multipliers:
  - [0.1807805670174467, 0.3385794785504645]
  - [0.1807805670174467, -0.3385794785504645]
  - [-0.0005658670428250126, 0.0002504352416069649]
  - [-0.0005658670428250126, -0.0002504352416069649]
  arclength: 11.805342218719622
  newton_iterations: 3
- parameter: 12.885900745124264
  frequency_hz: 12.8859007451
  initial_state: [-0.6122491233760603, -0.27129450078298956, 35.99291008864015, -204.61159992350994]
  metrics:
    stroke_amplitude_deg: 42.00422534590678
    mean_lift_N: 0.021149765095262705
    mean_lift_gf: 2.156675836831406
    mean_drag_N: 0.01600218044798545
    lift_to_drag: 1.321680202520482
    lift_coefficient: 1.3696279061944765
    aero_power_W: 0.07145934882040643
    damping_power_W: 0.002207853371350335
    input_power_W: 0.07366636629300234
    rotation_amplitude_deg: 67.83730266566178
    alpha_midstroke_deg: 25.177124538810478
    flip_phase_deg: -23.867873997074124
    flip_duration: 0.202875
    floquet_multipliers:
    - [1.0595391655044615, 0.0]
    - [-0.006796880044435821, 0.3198550862257383]
    - [-0.006796880044435821, -0.3198550862257383]
    - [7.605698407466163e-07, 0.0]
    stable: false
    periodicity_residual: 0.0006488033439121513
  verification: {status: verified, energy_balance_error: -1.1347088182658136e-05}
  stable: false
  collocation_multipliers:
  - [1.0554572724494016, 0.0]
  - [-0.006879310130257055, 0.3206828318264745]
  - [-0.006879310130257055, -0.3206828318264745]
  - [7.398016108950706e-07, 0.0]
  arclength: 11.933751457931717
  newton_iterations: 4
- parameter: 12.878460450870746
  frequency_hz: 12.8784604509
  initial_state: [-0.6159963145775429, -0.2130322185991833, 35.961920478533294, -204.34490749825378]
  metrics:
    stroke_amplitude_deg: 42.111379289576085
    mean_lift_N: 0.02095188922351564
    mean_lift_gf: 2.1364981133736434
    mean_drag_N: 0.015784999802643335
    lift_to_drag: 1.3273290773185227
    lift_coefficient: 1.3514778450390068
    aero_power_W: 0.07133468995436648
    damping_power_W: 0.0022430728991730767
    input_power_W: 0.07358053034582555
    rotation_amplitude_deg: 67.86651955879378
    alpha_midstroke_deg: 25.758732123732788
    flip_phase_deg: -24.966031419173117
    flip_duration: 0.19575
    floquet_multipliers:
    - [2.9203813239829226, 0.0]
    - [0.020652040968549897, 0.39771332269385096]
    - [0.020652040968549897, -0.39771332269385096]
    - [1.796520483681302e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.761174692528842e-05}
  stable: false
  collocation_multipliers:
  - [2.9203813239829226, 0.0]
  - [0.020652040968549897, 0.39771332269385096]
  - [0.020652040968549897, -0.39771332269385096]
  - [1.796520483681302e-07, 0.0]
  arclength: 11.975484460675647
  newton_iterations: 6
- parameter: 12.861081095392464
  frequency_hz: 12.8610810954
  initial_state: [-0.621310766063508, -0.15397328240742472, 36.133708574349846, -203.96508564664418]
  metrics:
    stroke_amplitude_deg: 42.37983056340269
    mean_lift_N: 0.020855170207569253
    mean_lift_gf: 2.126635518507263
    mean_drag_N: 0.015601078213721194
    lift_to_drag: 1.336777492034305
    lift_coefficient: 1.331842668508718
    aero_power_W: 0.07175216058305108
    damping_power_W: 0.00227903402128866
    input_power_W: 0.07403417911156654
    rotation_amplitude_deg: 67.9062252539462
    alpha_midstroke_deg: 26.798860930311452
    flip_phase_deg: -26.185926576940084
    flip_duration: 0.18950000000000003
    floquet_multipliers:
    - [7.853831399470719, 0.0]
    - [0.07364766354431046, 0.4078300911383369]
    - [0.07364766354431046, -0.4078300911383369]
    - [5.9124650593633296e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.0312559180356075e-05}
  stable: false
  collocation_multipliers:
  - [7.853831399470719, 0.0]
  - [0.07364766354431046, 0.4078300911383369]
  - [0.07364766354431046, -0.4078300911383369]
  - [5.9124650593633296e-08, 0.0]
  arclength: 12.017217463419577
  newton_iterations: 6
- parameter: 12.857032551021874
  frequency_hz: 12.857032551
  initial_state: [-0.622539610180428, -0.1395502228481207, 36.17978262758896, -203.76881689259324]
  metrics:
    stroke_amplitude_deg: 42.444951307479876
    mean_lift_N: 0.020834827929504376
    mean_lift_gf: 2.1245611834320974
    mean_drag_N: 0.01555762928244642
    lift_to_drag: 1.3392032649223868
    lift_coefficient: 1.3272994760197183
    aero_power_W: 0.07188100906698668
    damping_power_W: 0.002286806678654396
    input_power_W: 0.07417085466454493
    rotation_amplitude_deg: 67.91522084942052
    alpha_midstroke_deg: 27.05585055647655
    flip_phase_deg: -26.492435351059783
    flip_duration: 0.18825000000000003
    floquet_multipliers:
    - [2.429587478730852, 0.0]
    - [0.12769548046001467, 0.3873329340561194]
    - [0.12769548046001467, -0.3873329340561194]
    - [2.564994466986238e-07, 0.0]
    stable: false
    periodicity_residual: 0.0008465372085854324
  verification: {status: verified, energy_balance_error: 4.0971873893053e-05}
  stable: false
  collocation_multipliers:
  - [2.7261652177880453, 0.0]
  - [0.11969038884717613, 0.38352850138421773]
  - [0.11969038884717613, -0.38352850138421773]
  - [1.960664835904601e-07, 0.0]
  arclength: 12.02765071410556
  newton_iterations: 3
- parameter: 12.856643029395995
  frequency_hz: 12.8566430294
  initial_state: [-0.622780381229584, -0.1341140233765923, 36.18064481082907, -203.62723394605868]
  metrics:
    stroke_amplitude_deg: 42.452701593232874
    mean_lift_N: 0.020819810054003015
    mean_lift_gf: 2.123029786318775
    mean_drag_N: 0.015539620515834606
    lift_to_drag: 1.3397888341473967
    lift_coefficient: 1.3259388536758008
    aero_power_W: 0.07189839261403272
    damping_power_W: 0.0022888158692555777
    input_power_W: 0.07419026865436883
    rotation_amplitude_deg: 67.91797711937195
    alpha_midstroke_deg: 27.231614402410603
    flip_phase_deg: -26.604701102475666
    flip_duration: 0.188
    floquet_multipliers:
    - [0.28396333789386596, 0.4186341094185613]
    - [0.28396333789386596, -0.4186341094185613]
    - [0.4671915246741538, 0.0]
    - [8.772333655876057e-07, 0.0]
    stable: true
    periodicity_residual: 0.00025468967496668844
  verification: {status: verified, energy_balance_error: 4.1247607483219286e-05}
  stable: true
  collocation_multipliers:
  - [0.53910546805121, 0.0]
  - [0.27442337615337997, 0.39727916758045123]
  - [0.27442337615337997, -0.39727916758045123]
  - [8.699134287482866e-07, 0.0]
  arclength: 12.031041520578505
  newton_iterations: 3
- parameter: 12.860265770217861
  frequency_hz: 12.8602657702
  initial_state: [-0.6222908426284761, -0.12792199049672814, 36.12020193701219, -203.25394403345578]
  metrics:
    stroke_amplitude_deg: 42.401884823799804
    mean_lift_N: 0.020775399526065712
    mean_lift_gf: 2.118501172782317
    mean_drag_N: 0.015513085737397661
    lift_to_drag: 1.3392177338375757
    lift_coefficient: 1.3255366613025996
    aero_power_W: 0.07179718097869554
    damping_power_W: 0.002288062799056382
    input_power_W: 0.07408833015336372
    rotation_amplitude_deg: 67.91689561273493
    alpha_midstroke_deg: 27.4200109133462
    flip_phase_deg: -26.71756904660235
    flip_duration: 0.188
    floquet_multipliers:
    - [0.1256065922033397, 0.5795536699210243]
    - [0.1256065922033397, -0.5795536699210243]
    - [0.014577502874547952, 0.0]
    - [2.2178053525967994e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.165805337229724e-05}
  stable: true
  collocation_multipliers:
  - [0.1256065922033397, 0.5795536699210243]
  - [0.1256065922033397, -0.5795536699210243]
  - [0.014577502874547952, 0.0]
  - [2.2178053525967994e-05, 0.0]
  arclength: 12.035449568993332
  newton_iterations: 3
- parameter: 12.865051100038956
  frequency_hz: 12.8650511
  initial_state: [-0.6214605015125327, -0.1259205661335716, 36.04628676213685, -202.95033888092067]
  metrics:
    stroke_amplitude_deg: 42.33253448445346
    mean_lift_N: 0.020736567580623408
    mean_lift_gf: 2.114541416347418
    mean_drag_N: 0.015498995996810067
    lift_to_drag: 1.3379297333124878
    lift_coefficient: 1.326410251558586
    aero_power_W: 0.07165594021865082
    damping_power_W: 0.002285167161280909
    input_power_W: 0.07394420398031203
    rotation_amplitude_deg: 67.91311241874918
    alpha_midstroke_deg: 27.558485068842387
    flip_phase_deg: -26.740635123596554
    flip_duration: 0.18875000000000003
    floquet_multipliers:
    - [0.0973289050238223, 0.5659907640603781]
    - [0.0973289050238223, -0.5659907640603781]
    - [-0.0004025771144603124, 0.00043288157902576855]
    - [-0.0004025771144603124, -0.00043288157902576855]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.187752675139332e-05}
  stable: true
  collocation_multipliers:
  - [0.0973289050238223, 0.5659907640603781]
  - [0.0973289050238223, -0.5659907640603781]
  - [-0.0004025771144603124, 0.00043288157902576855]
  - [-0.0004025771144603124, -0.00043288157902576855]
  arclength: 12.041180031932608
  newton_iterations: 3
- parameter: 12.871339372960083
  frequency_hz: 12.871339373
  initial_state: [-0.6203281082608373, -0.12476399950948511, 35.95066040990915, -202.5980905122713]
  metrics:
    stroke_amplitude_deg: 42.24105875047089
    mean_lift_N: 0.020690228255919513
    mean_lift_gf: 2.109816120277517
    mean_drag_N: 0.015485393608621993
    lift_to_drag: 1.3361125185994343
    lift_coefficient: 1.3278859639211078
    aero_power_W: 0.07146854146465531
    damping_power_W: 0.002280933803680633
    input_power_W: 0.07375257951463658
    rotation_amplitude_deg: 67.90975407932333
    alpha_midstroke_deg: 27.71360991290746
    flip_phase_deg: -26.740616927314377
    flip_duration: 0.18975
    floquet_multipliers:
    - [0.08727002439932813, 0.5577308225500485]
    - [0.08727002439932813, -0.5577308225500485]
    - [0.00011479790242398819, 0.0005843132093197893]
    - [0.00011479790242398819, -0.0005843132093197893]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.209000310317442e-05}
  stable: true
  collocation_multipliers:
  - [0.08727002439932813, 0.5577308225500485]
  - [0.08727002439932813, -0.5577308225500485]
  - [0.00011479790242398819, 0.0005843132093197893]
  - [0.00011479790242398819, -0.0005843132093197893]
  arclength: 12.048629633753666
  newton_iterations: 2
- parameter: 12.881426459932916
  frequency_hz: 12.8814264599
  initial_state: [-0.6184835991424733, -0.12406727189968936, 35.79869419074996, -202.07091354505312]
  metrics:
    stroke_amplitude_deg: 42.094466976835555
    mean_lift_N: 0.020619534734629675
    mean_lift_gf: 2.1026073872963424
    mean_drag_N: 0.015467266365389504
    lift_to_drag: 1.3331078839354058
    lift_coefficient: 1.3304957342781316
    aero_power_W: 0.07116695078685689
    damping_power_W: 0.0022738443882089664
    input_power_W: 0.07344390718834391
    rotation_amplitude_deg: 67.90215572719859
    alpha_midstroke_deg: 27.9404843070037
    flip_phase_deg: -26.716451889648372
    flip_duration: 0.1915
    floquet_multipliers:
    - [0.07987082118065467, 0.5509488802203879]
    - [0.07987082118065467, -0.5509488802203879]
    - [0.004847654534777781, 0.0]
    - [7.750151531752523e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.2372654140986794e-05}
  stable: true
  collocation_multipliers:
  - [0.07987082118065467, 0.5509488802203879]
  - [0.07987082118065467, -0.5509488802203879]
  - [0.004847654534777781, 0.0]
  - [7.750151531752523e-05, 0.0]
  arclength: 12.060548996667361
  newton_iterations: 2
- parameter: 12.897580837889036
  frequency_hz: 12.8975808379
  initial_state: [-0.615526033461129, -0.12405867530768384, 35.55749192412615, -201.26673868789246]
  metrics:
    stroke_amplitude_deg: 41.86117947360384
    mean_lift_N: 0.020509846120262982
    mean_lift_gf: 2.0914222614514624
    mean_drag_N: 0.015441479702509179
    lift_to_drag: 1.3282306174925849
    lift_coefficient: 1.3348594317262579
    aero_power_W: 0.07068429848501173
    damping_power_W: 0.0022622967462122647
    input_power_W: 0.07294971538710915
    rotation_amplitude_deg: 67.88850814086214
    alpha_midstroke_deg: 28.280271038032538
    flip_phase_deg: -26.653871575778663
    flip_duration: 0.19400000000000003
    floquet_multipliers:
    - [0.07420276578539774, 0.5446364021229441]
    - [0.07420276578539774, -0.5446364021229441]
    - [0.010503546985891692, 0.0]
    - [3.877454557698937e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.277132362470446e-05}
  stable: true
  collocation_multipliers:
  - [0.07420276578539774, 0.5446364021229441]
  - [0.07420276578539774, -0.5446364021229441]
  - [0.010503546985891692, 0.0]
  - [3.877454557698937e-05, 0.0]
  arclength: 12.079619977329271
  newton_iterations: 2
- parameter: 12.923461446608588
  frequency_hz: 12.9234614466
  initial_state: [-0.610834600887818, -0.12512772512319373, 35.175182944585856, -200.02580875371265]
  metrics:
    stroke_amplitude_deg: 41.49213624926997
    mean_lift_N: 0.0203377712326088
    mean_lift_gf: 2.0738755061727296
    mean_drag_N: 0.015402688152750883
    lift_to_drag: 1.3204040120085483
    lift_coefficient: 1.3419200296074507
    aero_power_W: 0.06991484292925372
    damping_power_W: 0.0022438352170805454
    input_power_W: 0.07216180716067426
    rotation_amplitude_deg: 67.86804853832237
    alpha_midstroke_deg: 28.712758584171
    flip_phase_deg: -26.52819752450946
    flip_duration: 0.1985
    floquet_multipliers:
    - [0.06704431725903874, 0.5375903092638149]
    - [0.06704431725903874, -0.5375903092638149]
    - [0.016524865572330318, 0.0]
    - [2.5659330969243314e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.336108619102593e-05}
  stable: true
  collocation_multipliers:
  - [0.06704431725903874, 0.5375903092638149]
  - [0.06704431725903874, -0.5375903092638149]
  - [0.016524865572330318, 0.0]
  - [2.5659330969243314e-05, 0.0]
  arclength: 12.110133546388328
  newton_iterations: 2
- parameter: 12.964971852471509
  frequency_hz: 12.9649718525
  initial_state: [-0.6034732375507672, -0.12794552983437948, 34.57087789276175, -198.10374077423873]
  metrics:
    stroke_amplitude_deg: 40.91259395493594
    mean_lift_N: 0.020066047321631156
    mean_lift_gf: 2.046167378424962
    mean_drag_N: 0.015341393298920883
    lift_to_drag: 1.3079677269627528
    lift_coefficient: 1.3530604988414443
    aero_power_W: 0.0686929400114204
    damping_power_W: 0.0022148411547986135
    input_power_W: 0.07091092028709746
    rotation_amplitude_deg: 67.83607340662309
    alpha_midstroke_deg: 29.416090880457595
    flip_phase_deg: -26.295728233253634
    flip_duration: 0.20775000000000002
    floquet_multipliers:
    - [0.05951145833678034, 0.5300090024902421]
    - [0.05951145833678034, -0.5300090024902421]
    - [0.02376534392768784, 0.0]
    - [2.1524916934490226e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.4268511334163905e-05}
  stable: true
  collocation_multipliers:
  - [0.05951145833678034, 0.5300090024902421]
  - [0.05951145833678034, -0.5300090024902421]
  - [0.02376534392768784, 0.0]
  - [2.1524916934490226e-05, 0.0]
  arclength: 12.158955256882818
  newton_iterations: 2
- parameter: 13.031637111072895
  frequency_hz: 13.0316371111
  initial_state: [-0.59202221323601, -0.1337410605933745, 33.62170059793317, -195.13502962227705]
  metrics:
    stroke_amplitude_deg: 40.01024875559242
    mean_lift_N: 0.019635873764886555
    mean_lift_gf: 2.0023018834042774
    mean_drag_N: 0.015239921427725907
    lift_to_drag: 1.2884498032360663
    lift_coefficient: 1.3703210969253894
    aero_power_W: 0.06676427653880762
    damping_power_W: 0.0021703915618592555
    input_power_W: 0.06893781988157918
    rotation_amplitude_deg: 67.7838001208455
    alpha_midstroke_deg: 30.364826104991312
    flip_phase_deg: -25.878063318260608
    flip_duration: 0.33675000000000005
    floquet_multipliers:
    - [0.04982461043269064, 0.5188733520891137]
    - [0.04982461043269064, -0.5188733520891137]
    - [0.03318673397878345, 0.0]
    - [1.9954162457659568e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.571918458865818e-05}
  stable: true
  collocation_multipliers:
  - [0.04982461043269064, 0.5188733520891137]
  - [0.04982461043269064, -0.5188733520891137]
  - [0.03318673397878345, 0.0]
  - [1.9954162457659568e-05, 0.0]
  arclength: 12.237069993674003
  newton_iterations: 2
- parameter: 13.138973229204478
  frequency_hz: 13.1389732292
  initial_state: [-0.574571834006578, -0.14375864537301372, 32.14680701550379, -190.60065310515205]
  metrics:
    stroke_amplitude_deg: 38.628150923329926
    mean_lift_N: 0.018955894130011842
    mean_lift_gf: 1.9329632575866216
    mean_drag_N: 0.015063948254724235
    lift_to_drag: 1.258361606763157
    lift_coefficient: 1.3961309377098308
    aero_power_W: 0.06374898092489872
    damping_power_W: 0.0021052496231613927
    input_power_W: 0.06585740299704926
    rotation_amplitude_deg: 67.70380286786835
    alpha_midstroke_deg: 31.76105455226329
    flip_phase_deg: -25.147011747071915
    flip_duration: 0.3295
    floquet_multipliers:
    - [0.035065720175159784, 0.504126800450605]
    - [0.035065720175159784, -0.504126800450605]
    - [0.04429301537928968, 0.0]
    - [1.955914494797203e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.817148634427099e-05}
  stable: true
  collocation_multipliers:
  - [0.035065720175159784, 0.504126800450605]
  - [0.035065720175159784, -0.504126800450605]
  - [0.04429301537928968, 0.0]
  - [1.955914494797203e-05, 0.0]
  arclength: 12.3620535725399
  newton_iterations: 2
- parameter: 13.312355821382683
  frequency_hz: 13.3123558214
  initial_state: [-0.5486960628757156, -0.1566151616624491, 29.891932847109555, -183.82452736695657]
  metrics:
    stroke_amplitude_deg: 36.56125187296349
    mean_lift_N: 0.017884738613143183
    mean_lift_gf: 1.823735792869449
    mean_drag_N: 0.014740461509581915
    lift_to_drag: 1.2133092713221603
    lift_coefficient: 1.4323304296027601
    aero_power_W: 0.05910105360089044
    damping_power_W: 0.0020188836437235124
    input_power_W: 0.061123164371724895
    rotation_amplitude_deg: 67.58384639969698
    alpha_midstroke_deg: 33.81114594544645
    flip_phase_deg: -23.943496234501872
    flip_duration: 0.31725000000000003
    floquet_multipliers:
    - [0.017066546388207447, 0.4846418248086966]
    - [0.017066546388207447, -0.4846418248086966]
    - [0.04960041252810107, 0.0]
    - [2.6885196228384583e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.279712109330601e-05}
  stable: true
  collocation_multipliers:
  - [0.017066546388207447, 0.4846418248086966]
  - [0.017066546388207447, -0.4846418248086966]
  - [0.04960041252810107, 0.0]
  - [2.6885196228384583e-05, 0.0]
  arclength: 12.562027298725333
  newton_iterations: 3
- parameter: 13.53993955359922
  frequency_hz: 13.5399395536
  initial_state: [-0.5185316300625065, -0.15715732918985, 27.134817401642902, -175.94307183641803]
  metrics:
    stroke_amplitude_deg: 34.11410371195587
    mean_lift_N: 0.01650675138104339
    mean_lift_gf: 1.6832202006845753
    mean_drag_N: 0.014228157961193201
    lift_to_drag: 1.160146761517898
    lift_coefficient: 1.4678199946141717
    aero_power_W: 0.053339436764448106
    damping_power_W: 0.001945721637209872
    input_power_W: 0.055288540795898386
    rotation_amplitude_deg: 67.44868153524627
    alpha_midstroke_deg: 36.209029861837465
    flip_phase_deg: -22.6158920499795
    flip_duration: 0.29875
    floquet_multipliers:
    - [0.0030957345584411086, 0.46054343259413116]
    - [0.0030957345584411086, -0.46054343259413116]
    - [0.03164392851291578, 0.0]
    - [7.380673304556929e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.117712986664584e-05}
  stable: true
  collocation_multipliers:
  - [0.0030957345584411086, 0.46054343259413116]
  - [0.0030957345584411086, -0.46054343259413116]
  - [0.03164392851291578, 0.0]
  - [7.380673304556929e-05, 0.0]
  arclength: 12.821993142766397
  newton_iterations: 3
- parameter: 13.83176610223171
  frequency_hz: 13.8317661022
  initial_state: [-0.48625053699616466, -0.08419226736769661, 23.69456343344118, -167.4400415911235]
  metrics:
    stroke_amplitude_deg: 31.3380266111817
    mean_lift_N: 0.014589630026866602
    mean_lift_gf: 1.487728227974548
    mean_drag_N: 0.013278905845844537
    lift_to_drag: 1.0987072426176017
    lift_coefficient: 1.473188389413852
    aero_power_W: 0.04603918117412222
    damping_power_W: 0.0019470707140714508
    input_power_W: 0.04799016416255149
    rotation_amplitude_deg: 67.3324354401253
    alpha_midstroke_deg: 39.466892138551096
    flip_phase_deg: -22.58789531602737
    flip_duration: 0.26525
    floquet_multipliers:
    - [0.016409569648178454, 0.37734699099301283]
    - [0.016409569648178454, -0.37734699099301283]
    - [0.005063760555565369, 0.0]
    - [0.0014762391070382464, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.15224208144722e-05}
  stable: true
  collocation_multipliers:
  - [0.016409569648178454, 0.37734699099301283]
  - [0.016409569648178454, -0.37734699099301283]
  - [0.005063760555565369, 0.0]
  - [0.0014762391070382464, 0.0]
  arclength: 13.15994874001978
  newton_iterations: 4
- parameter: 13.906298570928099
  frequency_hz: 13.9062985709
  initial_state: [-0.4809993518871261, 0.0072867470590294945, 22.510635145456895, -164.52746824189055]
  metrics:
    stroke_amplitude_deg: 30.68626184453983
    mean_lift_N: 0.01381382457288211
    mean_lift_gf: 1.4086180880200792
    mean_drag_N: 0.012749796893246382
    lift_to_drag: 1.0834544807689719
    lift_coefficient: 1.4391810616564475
    aero_power_W: 0.043674339941309
    damping_power_W: 0.0020013935857070716
    input_power_W: 0.045680067042093826
    rotation_amplitude_deg: 67.33711930697785
    alpha_midstroke_deg: 40.76695482452011
    flip_phase_deg: -24.2566746341061
    flip_duration: 0.246625
    floquet_multipliers:
    - [0.5145113208957861, 0.0]
    - [-0.11088608627017016, 0.29469798406435177]
    - [-0.11088608627017016, -0.29469798406435177]
    - [3.02939825284971e-05, 0.0]
    stable: true
    periodicity_residual: 0.0004022443034648259
  verification: {status: verified, energy_balance_error: 9.486665318942896e-05}
  stable: true
  collocation_multipliers:
  - [0.5094006554367261, 0.0]
  - [-0.11105544853144743, 0.2948938111656609]
  - [-0.11105544853144743, -0.2948938111656609]
  - [3.181532440177345e-05, 0.0]
  arclength: 13.26978430912713
  newton_iterations: 3
- parameter: 13.904900046380224
  frequency_hz: 13.9049000464
  initial_state: [-0.48544838893987224, 0.12339733929709382, 21.858213607223885, -161.42326221724574]
  metrics:
    stroke_amplitude_deg: 30.717057253719968
    mean_lift_N: 0.013323604176102814
    mean_lift_gf: 1.358629519367247
    mean_drag_N: 0.012280378709270257
    lift_to_drag: 1.0849505940761455
    lift_coefficient: 1.3856046624974208
    aero_power_W: 0.04275957928356311
    damping_power_W: 0.0020690772717759567
    input_power_W: 0.044833429721955496
    rotation_amplitude_deg: 67.3798012727288
    alpha_midstroke_deg: 41.49145073563725
    flip_phase_deg: -26.836747673982103
    flip_duration: 0.23
    floquet_multipliers:
    - [2.2244479463540854, 0.0]
    - [-0.18798710431815074, 0.40852699254614083]
    - [-0.18798710431815074, -0.40852699254614083]
    - [4.639374773033417e-06, 0.0]
    stable: false
    periodicity_residual: 0.00235996730917854
  verification: {status: verified, energy_balance_error: 0.00010646445400300983}
  stable: false
  collocation_multipliers:
  - [2.17123373945852, 0.0]
  - [-0.18813186834561096, 0.4073538382776254]
  - [-0.18813186834561096, -0.4073538382776254]
  - [5.005673029602132e-06, 0.0]
  arclength: 13.341177429046908
  newton_iterations: 3
- parameter: 13.851320697135401
  frequency_hz: 13.8513206971
  initial_state: [-0.4965222179688737, 0.24419466671659956, 21.596097744903854, -157.22510861627921]
  metrics:
    stroke_amplitude_deg: 31.23065983662732
    mean_lift_N: 0.013082077539838895
    mean_lift_gf: 1.334000656680813
    mean_drag_N: 0.011886880783240092
    lift_to_drag: 1.1005475514050727
    lift_coefficient: 1.3263086467496503
    aero_power_W: 0.043000889572157995
    damping_power_W: 0.002133228307861117
    input_power_W: 0.04513204001636998
    rotation_amplitude_deg: 67.44188133987731
    alpha_midstroke_deg: 24.553982457213497
    flip_phase_deg: -29.76455256708163
    flip_duration: 0.217
    floquet_multipliers:
    - [10.575554034862565, 0.0]
    - [-0.13026310742087116, 0.49955254742733907]
    - [-0.13026310742087116, -0.49955254742733907]
    - [8.958163787343979e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.603965715660562e-05}
  stable: false
  collocation_multipliers:
  - [10.575554034862565, 0.0]
  - [-0.13026310742087116, 0.49955254742733907]
  - [-0.13026310742087116, -0.49955254742733907]
  - [8.958163787343979e-07, 0.0]
  arclength: 13.433988484942619
  newton_iterations: 8
- parameter: 13.843460404930825
  frequency_hz: 13.8434604049
  initial_state: [-0.4981584097232112, 0.2615226552385851, 21.565675767362524, -156.42983437150673]
  metrics:
    stroke_amplitude_deg: 31.310848800336974
    mean_lift_N: 0.013054242875822903
    mean_lift_gf: 1.331162310862823
    mean_drag_N: 0.011832010769480704
    lift_to_drag: 1.1032987655399034
    lift_coefficient: 1.3182119731682287
    aero_power_W: 0.04307835512937376
    damping_power_W: 0.0021407112974419153
    input_power_W: 0.04521699198058987
    rotation_amplitude_deg: 67.45089222008906
    alpha_midstroke_deg: 24.447520232698842
    flip_phase_deg: -30.203758927116095
    flip_duration: 0.21525
    floquet_multipliers:
    - [2.50130147226258, 0.0]
    - [-0.06284541398909133, 0.5099450611934168]
    - [-0.06284541398909133, -0.5099450611934168]
    - [3.9899632512430516e-06, 0.0]
    stable: false
    periodicity_residual: 0.001079146615427612
  verification: {status: verified, energy_balance_error: -4.587758130162602e-05}
  stable: false
  collocation_multipliers:
  - [2.224246492729261, 0.0]
  - [-0.05575785757051693, 0.5116070067786058]
  - [-0.05575785757051693, -0.5116070067786058]
  - [4.58271769716654e-06, 0.0]
  arclength: 13.447910143326975
  newton_iterations: 5
- parameter: 13.843100357334105
  frequency_hz: 13.8431003573
  initial_state: [-0.4983260533547401, 0.26496830479080435, 21.553193332095386, -156.2317907705642]
  metrics:
    stroke_amplitude_deg: 31.31676873331067
    mean_lift_N: 0.013045135925891333
    mean_lift_gf: 1.330233660413223
    mean_drag_N: 0.011820344660378701
    lift_to_drag: 1.1036172210458532
    lift_coefficient: 1.3168628766161792
    aero_power_W: 0.04308343007959866
    damping_power_W: 0.0021416158348688775
    input_power_W: 0.045222972475148754
    rotation_amplitude_deg: 67.45204747311335
    alpha_midstroke_deg: 24.444461518973664
    flip_phase_deg: -30.293777885991453
    flip_duration: 0.21525
    floquet_multipliers:
    - [0.9217670956897346, 0.0]
    - [-0.005610358625244984, 0.5551374196071385]
    - [-0.005610358625244984, -0.5551374196071385]
    - [9.359365426010726e-06, 0.0]
    stable: true
    periodicity_residual: 0.0005843789075827758
  verification: {status: verified, energy_balance_error: -4.584924885074781e-05}
  stable: true
  collocation_multipliers:
  - [0.8176612876651502, 0.0]
  - [0.0016115350248402799, 0.5630931718891546]
  - [0.0016115350248402799, -0.5630931718891546]
  - [9.96089059381537e-06, 0.0]
  arclength: 13.450172412814434
  newton_iterations: 3
- parameter: 13.84484086700687
  frequency_hz: 13.844840867
  initial_state: [-0.49823479038411267, 0.26892716234255876, 21.527118022297934, -155.94077999016204]
  metrics:
    stroke_amplitude_deg: 31.305397243344103
    mean_lift_N: 0.013028056428538154
    mean_lift_gf: 1.328492036377168
    mean_drag_N: 0.011805537220754805
    lift_to_drag: 1.1035547290159817
    lift_coefficient: 1.3157634779810026
    aero_power_W: 0.04306916712192233
    damping_power_W: 0.002141671155641048
    input_power_W: 0.045208766502054396
    rotation_amplitude_deg: 67.45301712488252
    alpha_midstroke_deg: 24.498322769821666
    flip_phase_deg: -30.401254864517345
    flip_duration: 0.21550000000000002
    floquet_multipliers:
    - [-0.060967490181052464, 0.6926351865834709]
    - [-0.060967490181052464, -0.6926351865834709]
    - [0.13621461206773547, 0.0]
    - [3.7918031203365106e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.582685326949434e-05}
  stable: true
  collocation_multipliers:
  - [-0.060967490181052464, 0.6926351865834709]
  - [-0.060967490181052464, -0.6926351865834709]
  - [0.13621461206773547, 0.0]
  - [3.7918031203365106e-05, 0.0]
  arclength: 13.453113363148129
  newton_iterations: 3
- parameter: 13.848119666757693
  frequency_hz: 13.8481196668
  initial_state: [-0.4978761719888909, 0.270955800798844, 21.500641277282767, -155.7231342202006]
  metrics:
    stroke_amplitude_deg: 31.279515540407974
    mean_lift_N: 0.013011914116843395
    mean_lift_gf: 1.3268459786821591
    mean_drag_N: 0.011796389504186568
    lift_to_drag: 1.1030420886174905
    lift_coefficient: 1.315685558148294
    aero_power_W: 0.043039092184893026
    damping_power_W: 0.0021406216547721164
    input_power_W: 0.04517764348558407
    rotation_amplitude_deg: 67.45220318350893
    alpha_midstroke_deg: 24.48622733384894
    flip_phase_deg: -30.460521037418196
    flip_duration: 0.21575
    floquet_multipliers:
    - [-0.1191905463851538, 0.6944061225341424]
    - [-0.1191905463851538, -0.6944061225341424]
    - [0.04680578684887808, 0.0]
    - [0.0001110674341629326, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.58269604463347e-05}
  stable: true
  collocation_multipliers:
  - [-0.1191905463851538, 0.6944061225341424]
  - [-0.1191905463851538, -0.6944061225341424]
  - [0.04680578684887808, 0.0]
  - [0.0001110674341629326, 0.0]
  arclength: 13.456936598581933
  newton_iterations: 3
- parameter: 13.852601412262128
  frequency_hz: 13.8526014123
  initial_state: [-0.4973373306537855, 0.27223319210466634, 21.47074541971741, -155.51756409515738]
  metrics:
    stroke_amplitude_deg: 31.242968258769327
    mean_lift_N: 0.012994221676826748
    mean_lift_gf: 1.3250418518889475
    mean_drag_N: 0.011789007070358376
    lift_to_drag: 1.102232070883959
    lift_coefficient: 1.3161203094338119
    aero_power_W: 0.04299695387242537
    damping_power_W: 0.0021388766247884623
    input_power_W: 0.0451337616182574
    rotation_amplitude_deg: 67.45035417255004
    alpha_midstroke_deg: 24.457105568373834
    flip_phase_deg: -30.50205993146074
    flip_duration: 0.21600000000000003
    floquet_multipliers:
    - [-0.14439574732315846, 0.6858329692238446]
    - [-0.14439574732315846, -0.6858329692238446]
    - [0.01756694995028361, 0.0]
    - [0.000299327621537852, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.583883288823529e-05}
  stable: true
  collocation_multipliers:
  - [-0.14439574732315846, 0.6858329692238446]
  - [-0.14439574732315846, -0.6858329692238446]
  - [0.01756694995028361, 0.0]
  - [0.000299327621537852, 0.0]
  arclength: 13.461906804645878
  newton_iterations: 2
- parameter: 13.859892272049006
  frequency_hz: 13.859892272
  initial_state: [-0.49642627647252374, 0.27319886906022245, 21.426683500979294, -155.25181683670556]
  metrics:
    stroke_amplitude_deg: 31.18279310403202
    mean_lift_N: 0.012968685379475441
    mean_lift_gf: 1.3224378742460923
    mean_drag_N: 0.01178079886579096
    lift_to_drag: 1.1008324246273198
    lift_coefficient: 1.3172214364230292
    aero_power_W: 0.04292749892628276
    damping_power_W: 0.0021358110795898348
    input_power_W: 0.045061243191790404
    rotation_amplitude_deg: 67.44741945454581
    alpha_midstroke_deg: 24.45797764715368
    flip_phase_deg: -30.540011061165846
    flip_duration: 0.21675000000000003
    floquet_multipliers:
    - [-0.16148551619387766, 0.6748450571532629]
    - [-0.16148551619387766, -0.6748450571532629]
    - [0.0020002392048254092, 0.0013391137036403565]
    - [0.0020002392048254092, -0.0013391137036403565]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.586677898331375e-05}
  stable: true
  collocation_multipliers:
  - [-0.16148551619387766, 0.6748450571532629]
  - [-0.16148551619387766, -0.6748450571532629]
  - [0.0020002392048254092, 0.0013391137036403565]
  - [0.0020002392048254092, -0.0013391137036403565]
  arclength: 13.46985913434819
  newton_iterations: 2
- parameter: 13.871634915533509
  frequency_hz: 13.8716349155
  initial_state: [-0.4949310551266419, 0.27370244642926655, 21.359973432066106, -154.88897240476473]
  metrics:
    stroke_amplitude_deg: 31.085506231365276
    mean_lift_N: 0.012930583851744422
    mean_lift_gf: 1.3185525996894374
    mean_drag_N: 0.011771095621058344
    lift_to_drag: 1.098502999891681
    lift_coefficient: 1.3193484680181011
    aero_power_W: 0.04281465546457396
    damping_power_W: 0.0021306690913439146
    input_power_W: 0.0449432607712408
    rotation_amplitude_deg: 67.44252318572956
    alpha_midstroke_deg: 24.50629743335315
    flip_phase_deg: -30.57272014018993
    flip_duration: 0.21825
    floquet_multipliers:
    - [-0.1721794983157184, 0.6654887105859105]
    - [-0.1721794983157184, -0.6654887105859105]
    - [-0.0010591537325705062, 0.0022539878564511564]
    - [-0.0010591537325705062, -0.0022539878564511564]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.591978066706653e-05}
  stable: true
  collocation_multipliers:
  - [-0.1721794983157184, 0.6654887105859105]
  - [-0.1721794983157184, -0.6654887105859105]
  - [-0.0010591537325705062, 0.0022539878564511564]
  - [-0.0010591537325705062, -0.0022539878564511564]
  arclength: 13.48258286187189
  newton_iterations: 2
- parameter: 13.890481033788378
  frequency_hz: 13.8904810338
  initial_state: [-0.49251662602159857, 0.27347390463823085, 21.257390400202933, -154.37146850514836]
  metrics:
    stroke_amplitude_deg: 30.929691035875596
    mean_lift_N: 0.012872427115710919
    mean_lift_gf: 1.3126222630267135
    mean_drag_N: 0.01175878295063573
    lift_to_drag: 1.094707434413098
    lift_coefficient: 1.3230835733784099
    aero_power_W: 0.0426329421931723
    damping_power_W: 0.0021222401761474934
    input_power_W: 0.044753123117763645
    rotation_amplitude_deg: 67.43412556433442
    alpha_midstroke_deg: 24.47349765638386
    flip_phase_deg: -30.59693876136693
    flip_duration: 0.22025
    floquet_multipliers:
    - [-0.18044678548528165, 0.6564917071645541]
    - [-0.18044678548528165, -0.6564917071645541]
    - [-0.0022932391287373796, 0.0011832093335269272]
    - [-0.0022932391287373796, -0.0011832093335269272]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.6013583247082305e-05}
  stable: true
  collocation_multipliers:
  - [-0.18044678548528165, 0.6564917071645541]
  - [-0.18044678548528165, -0.6564917071645541]
  - [-0.0022932391287373796, 0.0011832093335269272]
  - [-0.0022932391287373796, -0.0011832093335269272]
  arclength: 13.502940825909809
  newton_iterations: 2
- parameter: 13.92069520551911
  frequency_hz: 13.9206952055
  initial_state: [-0.48866106562013145, 0.27203594683264787, 21.09791233115302, -153.6096609695934]
  metrics:
    stroke_amplitude_deg: 30.681944711913328
    mean_lift_N: 0.012782218736388906
    mean_lift_gf: 1.3034235683326014
    mean_drag_N: 0.011741914991639383
    lift_to_drag: 1.0885974515647792
    lift_coefficient: 1.3293250874126947
    aero_power_W: 0.042341426288432286
    damping_power_W: 0.002108607160784504
    input_power_W: 0.04444798111860806
    rotation_amplitude_deg: 67.41925821072508
    alpha_midstroke_deg: 24.559815423067885
    flip_phase_deg: -30.605277149156215
    flip_duration: 0.22400000000000003
    floquet_multipliers:
    - [-0.18846591903880805, 0.6469135791115084]
    - [-0.18846591903880805, -0.6469135791115084]
    - [-0.0026746461352636724, 3.179052540824433e-05]
    - [-0.0026746461352636724, -3.179052540824433e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.617376441137863e-05}
  stable: true
  collocation_multipliers:
  - [-0.18846591903880805, 0.6469135791115084]
  - [-0.18846591903880805, -0.6469135791115084]
  - [-0.0026746461352636724, 3.179052540824433e-05]
  - [-0.0026746461352636724, -3.179052540824433e-05]
  arclength: 13.53551356837048
  newton_iterations: 2
- parameter: 13.969135085149173
  frequency_hz: 13.9691350851
  initial_state: [-0.4825659855444398, 0.26850072552883636, 20.848748969283097, -152.46872151957135]
  metrics:
    stroke_amplitude_deg: 30.291085271101004
    mean_lift_N: 0.012641041549915254
    mean_lift_gf: 1.2890275017376223
    mean_drag_N: 0.011717086490219642
    lift_to_drag: 1.078855358835735
    lift_coefficient: 1.339450684975665
    aero_power_W: 0.04187503701157609
    damping_power_W: 0.0020867750263568073
    input_power_W: 0.04395977041505396
    rotation_amplitude_deg: 67.39800128145463
    alpha_midstroke_deg: 24.51930951125595
    flip_phase_deg: -30.58046151816383
    flip_duration: 0.23125
    floquet_multipliers:
    - [-0.19811741684321982, 0.6340633046151913]
    - [-0.19811741684321982, -0.6340633046151913]
    - [-0.0025258830997465414, 0.0013068017750954921]
    - [-0.0025258830997465414, -0.0013068017750954921]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.644298320176434e-05}
  stable: true
  collocation_multipliers:
  - [-0.19811741684321982, 0.6340633046151913]
  - [-0.19811741684321982, -0.6340633046151913]
  - [-0.0025258830997465414, 0.0013068017750954921]
  - [-0.0025258830997465414, -0.0013068017750954921]
  arclength: 13.587629956307552
  newton_iterations: 2
- parameter: 14.046846311720378
  frequency_hz: 14.0468463117
  initial_state: [-0.47304675774194893, 0.26116405301585083, 20.460119045730384, -150.75488739425077]
  metrics:
    stroke_amplitude_deg: 29.680683916187867
    mean_lift_N: 0.012419542052002635
    mean_lift_gf: 1.2664408388188255
    mean_drag_N: 0.011678168523257235
    lift_to_drag: 1.063483715555992
    lift_coefficient: 1.3555410816512035
    aero_power_W: 0.04113148983706955
    damping_power_W: 0.0020521875310021993
    input_power_W: 0.043181652426176546
    rotation_amplitude_deg: 67.36285645455368
    alpha_midstroke_deg: 24.59476870289534
    flip_phase_deg: -30.481985307118467
    flip_duration: 0.24775
    floquet_multipliers:
    - [-0.21004616947820148, 0.616248234888731]
    - [-0.21004616947820148, -0.616248234888731]
    - [-0.0015224891562227048, 0.0026684400389180387]
    - [-0.0015224891562227048, -0.0026684400389180387]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.689357126079297e-05}
  stable: true
  collocation_multipliers:
  - [-0.21004616947820148, 0.616248234888731]
  - [-0.21004616947820148, -0.616248234888731]
  - [-0.0015224891562227048, 0.0026684400389180387]
  - [-0.0015224891562227048, -0.0026684400389180387]
  arclength: 13.67101617700687
  newton_iterations: 2
- parameter: 14.171676104338486
  frequency_hz: 14.1716761043
  initial_state: [-0.4584078386136377, 0.246867974716064, 19.85817642442464, -148.2013701778281]
  metrics:
    stroke_amplitude_deg: 28.741279688406493
    mean_lift_N: 0.012073608612690228
    mean_lift_gf: 1.2311654451510177
    mean_drag_N: 0.011613623585120803
    lift_to_drag: 1.0396073649363624
    lift_coefficient: 1.380686335777537
    aero_power_W: 0.03995442143433907
    damping_power_W: 0.001998332945204716
    input_power_W: 0.041950755520889574
    rotation_amplitude_deg: 67.30706150176592
    alpha_midstroke_deg: 24.59982338924204
    flip_phase_deg: -30.219004564484674
    flip_duration: 0.47150000000000003
    floquet_multipliers:
    - [-0.22674924368887042, 0.5900769740117445]
    - [-0.22674924368887042, -0.5900769740117445]
    - [0.0012301970389095053, 0.003380450028763667]
    - [0.0012301970389095053, -0.003380450028763667]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.764773910246608e-05}
  stable: true
  collocation_multipliers:
  - [-0.22674924368887042, 0.5900769740117445]
  - [-0.22674924368887042, -0.5900769740117445]
  - [0.0012301970389095053, 0.003380450028763667]
  - [0.0012301970389095053, -0.003380450028763667]
  arclength: 13.804434130125776
  newton_iterations: 2
- parameter: 14.372610242425473
  frequency_hz: 14.3726102424
  initial_state: [-0.4364290950869863, 0.22038507539484342, 18.938748300787253, -144.45978416663976]
  metrics:
    stroke_amplitude_deg: 27.327665967004265
    mean_lift_N: 0.011540292376742518
    mean_lift_gf: 1.1767823239069934
    mean_drag_N: 0.011500473280113555
    lift_to_drag: 1.003462387647804
    lift_coefficient: 1.4192307260965715
    aero_power_W: 0.03811675849156706
    damping_power_W: 0.0019172418975447188
    input_power_W: 0.040032042799662104
    rotation_amplitude_deg: 67.21977011931409
    alpha_midstroke_deg: 24.554117156163116
    flip_phase_deg: -29.60560062820671
    flip_duration: 0.47025
    floquet_multipliers:
    - [-0.24896350300624917, 0.5549609500661038]
    - [-0.24896350300624917, -0.5549609500661038]
    - [0.01420864260415582, 0.0]
    - [0.0013229546530406327, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.890056346786121e-05}
  stable: true
  collocation_multipliers:
  - [-0.24896350300624917, 0.5549609500661038]
  - [-0.24896350300624917, -0.5549609500661038]
  - [0.01420864260415582, 0.0]
  - [0.0013229546530406327, 0.0]
  arclength: 14.017902855116027
  newton_iterations: 2
- parameter: 14.697019592304573
  frequency_hz: 14.6970195923
  initial_state: [-0.40457960045151264, 0.17516632360623038, 17.56969203302634, -139.08600686558808]
  metrics:
    stroke_amplitude_deg: 25.272719176765616
    mean_lift_N: 0.01074242774011574
    mean_lift_gf: 1.0954227733339865
    mean_drag_N: 0.011293545616591998
    lift_to_drag: 0.9512006330707533
    lift_coefficient: 1.4772449795028721
    aero_power_W: 0.03533401982290814
    damping_power_W: 0.0018031964876870457
    input_power_W: 0.03713532514485754
    rotation_amplitude_deg: 67.08754197106062
    alpha_midstroke_deg: 24.58893134283328
    flip_phase_deg: -28.318038084752835
    flip_duration: 0.468
    floquet_multipliers:
    - [-0.2804287696479757, 0.5085352194983692]
    - [-0.2804287696479757, -0.5085352194983692]
    - [0.03756357676487561, 0.0]
    - [0.0008224933361714374, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -5.092632770193498e-05}
  stable: true
  collocation_multipliers:
  - [-0.2804287696479757, 0.5085352194983692]
  - [-0.2804287696479757, -0.5085352194983692]
  - [0.03756357676487561, 0.0]
  - [0.0008224933361714374, 0.0]
  arclength: 14.359452815100429
  newton_iterations: 2
- parameter: 15.0
  frequency_hz: 15.0
  initial_state: [-0.3783446461631822, 0.13538512047287582, 16.40664466969632, -134.60415594618874]
  metrics:
    stroke_amplitude_deg: 23.574583781156186
    mean_lift_N: 0.010068258460705101
    mean_lift_gf: 1.026676638883319
    mean_drag_N: 0.011079459049979845
    lift_to_drag: 0.9087319530030139
    lift_coefficient: 1.5275531886921159
    aero_power_W: 0.03295695577378981
    damping_power_W: 0.0017164145758171215
    input_power_W: 0.03467154186386457
    rotation_amplitude_deg: 66.97531452732578
    alpha_midstroke_deg: 24.562444154915564
    flip_phase_deg: -26.966640243284125
    flip_duration: 0.46599999999999997
    floquet_multipliers:
    - [-0.30740715367518734, 0.47208194184633534]
    - [-0.30740715367518734, -0.47208194184633534]
    - [0.05390397746217538, 0.0]
    - [0.0008321456041046134, 0.0]
    stable: true
    periodicity_residual: 0.0001363160718782742
  verification: {status: verified, energy_balance_error: -5.273736453785835e-05}
  stable: true
  collocation_multipliers:
  - [-0.30764787492163315, 0.47207343298087745]
  - [-0.30764787492163315, -0.47207343298087745]
  - [0.05388884788375933, 0.0]
  - [0.000818374986921536, 0.0]
  arclength: 14.676877727620898
  newton_iterations: 2
