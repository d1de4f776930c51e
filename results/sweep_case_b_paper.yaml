format: thorax-ocp-result/1
name: sweep_case_b_paper
status: {success: true, message: '122 points on 4 pieces (34 unverified, 88 verified), 8 folds, 0 jumps,
    0 hysteresis bands, 2 micro-folds', code: complete}
problem:
  format: thorax-ocp/1
  name: sweep_case_b_paper
  description: 'Frequency response 5-15 Hz of sweep_case_b on the paper''s own lock form (tau_lock = K_r3
    theta_r beyond theta_r*, lock_form: paper), everything else alike. Case B of the paper (Section VI.B):
    case A plus the pterostigma, a 0.05 g point mass at the tip of the leading edge (docs/model.md §8),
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
    rotation_spring: {K1: 0.0001, K2: 5.0e-05, K3: 0.2, lock_form: paper, damping: 2.0e-07}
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
    solve_time_s: 0.04940423999869381
    start: harmonic balance + CVODES cycles
    mesh: adapted
    attempts: ['adapted (Newton): Newton_Converged (2 it)']
    total_time_s: 0.11639488599757897
  continuation:
    corrector: Newton (condensed collocation)
    time_s: 1.0258783370009041
    jacobian_evaluations: 412
    rejected_steps: 18
    event_mesh_renewals: 0
    folds_stepped_over: 3
    points: 122
    pieces: 4
    continuation_time_s: 1.025928851999197
    start_time_s: 0.26305855000100564
    start: harmonic balance + CVODES cycles
    verification_time_s: 1.516307476998918
    walk_time_s: 91.1534953670016
    total_time_s: 93.95879024600072
    retraced_folds: []
    first_piece: 'dense: 30 points within 0.0408 at 6.22226 (contacts change faster than continuation
      follows)'
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 0.2999630910017004
  compile_time_s: 0.0
  kernels: {condensed: compiled, cycle_ode: compiled, cycle_ode_quadratures: compiled, interval_newton_events: compiled,
    model_outputs: compiled, model_rhs: compiled, orbit_interval_jacobian: compiled, variational_ode: compiled}
  wall_time_s: 94.26657613499992
  date: '2026-12-24T04:46:03Z'
sweep:
  parameter: frequency_hz
  key_path: model.excitation.frequency_hz
  points: 122
  special_points:
  - kind: fold
    parameter: 6.195959960290716
    frequency_hz: 6.19595996029
    between_points: [20, 21]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 48.864811547593675
    mean_lift_gf: 0.815392679506066
    aero_power_W: 0.014707983839393831
    collocation_multipliers:
    - [1.000037188547385, 0.0]
    - [0.35741387288472787, 0.0]
    - [0.00895695589090371, 0.0]
    - [1.4204039571899941e-07, 0.0]
    floquet_multipliers:
    - [-0.1092060647025771, 0.1252349227389208]
    - [-0.1092060647025771, -0.1252349227389208]
    - [7.628365847890394e-07, 0.0]
    - [0.02748824048698082, 0.0]
    periodicity_residual: 0.0007789239641245137
  - kind: neimark_sacker
    parameter: 6.207506025595124
    frequency_hz: 6.2075060256
    between_points: [22, 23]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 49.05981198747744
    mean_lift_gf: 0.8228872371464561
    aero_power_W: 0.014879100925145985
    collocation_multipliers:
    - [-0.9645125394904729, 0.26401554997237775]
    - [-0.9645125394904729, -0.26401554997237775]
    - [6.353650386969262e-05, 0.0]
    - [6.667833568688923e-06, 0.0]
    floquet_multipliers:
    - [-0.2200567443474146, 0.0863512515750356]
    - [-0.2200567443474146, -0.0863512515750356]
    - [0.007155342144484994, 0.0]
    - [1.3393183345859944e-06, 0.0]
    periodicity_residual: 0.0027880101018290617
  - kind: fold
    parameter: 6.208015695473224
    frequency_hz: 6.20801569547
    between_points: [23, 24]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 49.069222251134384
    mean_lift_gf: 0.8232417239413449
    aero_power_W: 0.014887516421097466
    collocation_multipliers:
    - [1.000027267908039, 0.0]
    - [0.42490567959746395, 0.0]
    - [0.006293339674548081, 0.0]
    - [1.6291696229127006e-07, 0.0]
    floquet_multipliers:
    - [-0.22360833912899894, 0.0849239425842186]
    - [-0.22360833912899894, -0.0849239425842186]
    - [0.006822534043136218, 0.0]
    - [1.3673314052000297e-06, 0.0]
    periodicity_residual: 0.002781807007291136
  - kind: neimark_sacker
    parameter: 6.210159837963547
    frequency_hz: 6.21015983796
    between_points: [24, 25]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 49.188498844134
    mean_lift_gf: 0.8276708988163548
    aero_power_W: 0.015055739950105862
    collocation_multipliers:
    - [-0.9862391655785483, 0.16518277829856076]
    - [-0.9862391655785483, -0.16518277829856076]
    - [-2.2185369584430334e-06, 1.816238982436058e-05]
    - [-2.2185369584430334e-06, -1.816238982436058e-05]
    floquet_multipliers:
    - [-0.25497547298016027, 0.07068886137441184]
    - [-0.25497547298016027, -0.07068886137441184]
    - [0.0044267298754466985, 0.0]
    - [1.6513813614642274e-06, 0.0]
    periodicity_residual: 0.003336764206190167
  - kind: neimark_sacker
    parameter: 6.218558188308572
    frequency_hz: 6.21855818831
    between_points: [30, 31]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 49.2300047799209
    mean_lift_gf: 0.8293836591834943
    aero_power_W: 0.015014626791018471
    collocation_multipliers:
    - [-0.9749895480413757, 0.22225040861976209]
    - [-0.9749895480413757, -0.22225040861976209]
    - [4.1182721350660804e-05, 0.0]
    - [9.52891493003534e-06, 0.0]
    floquet_multipliers:
    - [-0.2754316469692428, 0.0643827748948313]
    - [-0.2754316469692428, -0.0643827748948313]
    - [0.003311022156580805, 0.0]
    - [1.9048671907862176e-06, 0.0]
    periodicity_residual: 0.004387218658255525
  - kind: fold
    parameter: 6.2189087246870685
    frequency_hz: 6.21890872469
    between_points: [31, 32]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 49.236561813221314
    mean_lift_gf: 0.8296275030311501
    aero_power_W: 0.01502041814136259
    collocation_multipliers:
    - [1.000085853488341, 0.0]
    - [0.48693695812296667, 0.0]
    - [0.004844323594271977, 0.0]
    - [1.7226814584624975e-07, 0.0]
    floquet_multipliers:
    - [-0.2770057503765817, 0.06376383116320573]
    - [-0.2770057503765817, -0.06376383116320573]
    - [0.0032360450403481392, 0.0]
    - [1.9258180915360435e-06, 0.0]
    periodicity_residual: 0.004346509494095854
  - kind: branch_point
    parameter: 6.2247288053551975
    frequency_hz: 6.22472880536
    between_points: [34, 35]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 49.330910510923054
    mean_lift_gf: 0.8332039022070851
    aero_power_W: 0.015099010846648888
    collocation_multipliers:
    - [2.483307296568633, 0.0]
    - [1.000005722714029, 0.0]
    - [0.002228409220394284, 0.0]
    - [5.8681187602203174e-08, 0.0]
    floquet_multipliers:
    - [-0.29845391626466766, 0.05569822239314709]
    - [-0.29845391626466766, -0.05569822239314709]
    - [0.0023535176537442374, 0.0]
    - [2.2519460993674683e-06, 0.0]
    periodicity_residual: 0.004685528090965788
  - kind: period_doubling
    parameter: 6.224063806244741
    frequency_hz: 6.22406380624
    between_points: [35, 36]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 49.331186272180524
    mean_lift_gf: 0.8331950745118862
    aero_power_W: 0.015108039254887413
    collocation_multipliers:
    - [3.359219965012757, 0.0]
    - [-0.9999983793168798, 0.0]
    - [0.00027776213736661513, 0.0]
    - [-3.4269919521056933e-07, 0.0]
    floquet_multipliers:
    - [-0.2965599536642659, 0.056444278132886015]
    - [-0.2965599536642659, -0.056444278132886015]
    - [0.002421525668130701, 0.0]
    - [2.2203689588722773e-06, 0.0]
    periodicity_residual: 0.005436320650032615
  - kind: branch_point
    parameter: 6.221063977328729
    frequency_hz: 6.22106397733
    between_points: [35, 36]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 49.33928779697299
    mean_lift_gf: 0.8333924478961693
    aero_power_W: 0.015160852993079328
    collocation_multipliers:
    - [-3.5773695905670824, 0.0]
    - [1.035830115782818, 0.0]
    - [0.001324832932678437, 0.0]
    - [-5.891165962452494e-08, 0.0]
    floquet_multipliers:
    - [-0.2911898164912168, 0.057379028881159054]
    - [-0.2911898164912168, -0.057379028881159054]
    - [0.002620540453509951, 0.0]
    - [2.1321499798961486e-06, 0.0]
    periodicity_residual: 0.005722112939891608
  - kind: period_doubling
    parameter: 6.221595722670645
    frequency_hz: 6.22159572267
    between_points: [36, 37]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 49.34561414242243
    mean_lift_gf: 0.8336351319926443
    aero_power_W: 0.015164532678919285
    collocation_multipliers:
    - [-2.755323570362585, 0.0]
    - [-1.00010070789668, 0.0]
    - [3.997113431706993e-05, 0.0]
    - [2.6151777302982266e-06, 0.0]
    floquet_multipliers:
    - [-0.29231736456018453, 0.057030018495125456]
    - [-0.29231736456018453, -0.057030018495125456]
    - [0.002577083511572811, 0.0]
    - [2.151019392231503e-06, 0.0]
    periodicity_residual: 0.006548928187254548
  - kind: fold
    parameter: 6.252042031065119
    frequency_hz: 6.25204203107
    between_points: [40, 41]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 49.81733428599069
    mean_lift_gf: 0.8513347107596342
    aero_power_W: 0.015536096910014464
    collocation_multipliers:
    - [1.0000000183159274, 0.0]
    - [0.7069587709604082, 0.0]
    - [0.0023981549166160417, 0.0]
    - [2.100621705412789e-07, 0.0]
    floquet_multipliers:
    - [-0.36685629073314513, 0.03499311998160876]
    - [-0.36685629073314513, -0.03499311998160876]
    - [0.0007569780041799664, 0.0]
    - [4.1245184460458265e-06, 0.0]
    periodicity_residual: 0.0005046785301421922
  - kind: neimark_sacker
    parameter: 6.264179112737911
    frequency_hz: 6.26417911274
    between_points: [41, 42]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 49.991708229583224
    mean_lift_gf: 0.8578784761233492
    aero_power_W: 0.015660729023440133
    collocation_multipliers:
    - [-0.9979407870083272, 0.05832722580486718]
    - [-0.9979407870083272, -0.05832722580486718]
    - [-6.867729710353029e-06, 1.739933129545623e-05]
    - [-6.867729710353029e-06, -1.739933129545623e-05]
    floquet_multipliers:
    - [-0.3843049094839903, 0.03336744382683517]
    - [-0.3843049094839903, -0.03336744382683517]
    - [0.0005443915299723377, 0.0]
    - [4.998855825900262e-06, 0.0]
    periodicity_residual: 0.0014627743730343886
  - kind: fold
    parameter: 6.268225193162176
    frequency_hz: 6.26822519316
    between_points: [43, 44]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 50.056494812312046
    mean_lift_gf: 0.8602781497664445
    aero_power_W: 0.01571277469655511
    collocation_multipliers:
    - [1.0000000729781613, 0.0]
    - [0.8373972843710402, 0.0]
    - [0.00181370467226383, 0.0]
    - [2.1319808699965632e-07, 0.0]
    floquet_multipliers:
    - [-0.38978760385902866, 0.033096077247369474]
    - [-0.38978760385902866, -0.033096077247369474]
    - [0.0004880656591685147, 0.0]
    - [5.332267202671799e-06, 0.0]
    periodicity_residual: 0.0012651443836191305
  - kind: neimark_sacker
    parameter: 6.316919616541519
    frequency_hz: 6.31691961654
    between_points: [46, 47]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 50.54838337954134
    mean_lift_gf: 0.8896576310716636
    aero_power_W: 0.016525892674287185
    collocation_multipliers:
    - [-0.8176529526625698, 0.5752531540345561]
    - [-0.8176529526625698, -0.5752531540345561]
    - [-1.6345920889395917e-06, 1.520238951112071e-05]
    - [-1.6345920889395917e-06, -1.520238951112071e-05]
    floquet_multipliers:
    - [-0.15720642573601978, 0.06384897573197787]
    - [-0.15720642573601978, -0.06384897573197787]
    - [0.010837328098833912, 0.0]
    - [1.0961412303458641e-06, 0.0]
    periodicity_residual: 0.007899639725314146
  - kind: branch_point
    parameter: 6.317865036816124
    frequency_hz: 6.31786503682
    between_points: [46, 47]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 50.55981173156182
    mean_lift_gf: 0.8902573629178773
    aero_power_W: 0.016540832699828957
    collocation_multipliers:
    - [1.0258403196995032, 0.0]
    - [0.10264604783092465, 0.0]
    - [0.00482788898870887, 0.0]
    - [4.5476454549258523e-07, 0.0]
    floquet_multipliers:
    - [-0.16108700094340472, 0.06087905700691775]
    - [-0.16108700094340472, -0.06087905700691775]
    - [0.01014531901874693, 0.0]
    - [1.1334552068593109e-06, 0.0]
    periodicity_residual: 0.008170767754143455
  - kind: fold
    parameter: 6.325472901200119
    frequency_hz: 6.3254729012
    between_points: [53, 54]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 50.666196379444756
    mean_lift_gf: 0.897911282702429
    aero_power_W: 0.01683335646243102
    collocation_multipliers:
    - [12.23281602494897, 0.0]
    - [1.0000078451403054, 0.0]
    - [0.0003489757886381488, 0.0]
    - [4.5529862827763524e-08, 0.0]
    floquet_multipliers:
    - [-0.19525246464017001, 0.03367712341114509]
    - [-0.19525246464017001, -0.03367712341114509]
    - [0.005214327719116089, 0.0]
    - [1.5944766016635142e-06, 0.0]
    periodicity_residual: 0.00047306283109829127
  - kind: fold
    parameter: 6.358699643316513
    frequency_hz: 6.35869964332
    between_points: [55, 56]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 51.08669424524487
    mean_lift_gf: 0.9193205917836871
    aero_power_W: 0.017347663385356548
    collocation_multipliers:
    - [20.58959238829207, 0.0]
    - [1.000513887649488, 0.0]
    - [0.00014928474110698236, 0.0]
    - [5.117713973910506e-08, 0.0]
    floquet_multipliers:
    - [-0.2576861142402614, 0.024909379761961836]
    - [-0.2576861142402614, -0.024909379761961836]
    - [0.0010328207110050474, 0.0]
    - [4.223418110596541e-06, 0.0]
    periodicity_residual: 0.004461666431961948
  - kind: branch_point
    parameter: 6.384768344758767
    frequency_hz: 6.38476834476
    between_points: [58, 59]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 51.4485501325871
    mean_lift_gf: 0.9378156174326716
    aero_power_W: 0.017826334760194684
    collocation_multipliers:
    - [118.34232215003257, 0.0]
    - [0.9694110894423537, 0.0]
    - [0.00016909020362117, 0.0]
    - [6.943094836831133e-09, 0.0]
    floquet_multipliers:
    - [-0.2878611045653855, 0.05752324865795044]
    - [-0.2878611045653855, -0.05752324865795044]
    - [0.0003315678613084113, 0.0]
    - [9.27188911799122e-06, 0.0]
    periodicity_residual: 0.002154546552324485
  - kind: fold
    parameter: 6.384772907295136
    frequency_hz: 6.3847729073
    between_points: [59, 60]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 51.44854557131783
    mean_lift_gf: 0.9378160748964036
    aero_power_W: 0.01782628320139149
    collocation_multipliers:
    - [119.0358205288063, 0.0]
    - [0.9999742962075839, 0.0]
    - [0.00016416800910367123, 0.0]
    - [6.895393972317619e-09, 0.0]
    floquet_multipliers:
    - [-0.2878485838410045, 0.057516700503756964]
    - [-0.2878485838410045, -0.057516700503756964]
    - [0.00033179984980800746, 0.0]
    - [9.267861980003057e-06, 0.0]
    periodicity_residual: 0.002189935544334056
  peaks:
    stroke_amplitude: {value_deg: 89.47671068948524, parameter: 9.542839239704577, frequency_hz: 9.542839239704545,
      stable: true}
    mean_lift: {value_gf: 5.697699921466764, parameter: 10.250384391097159, frequency_hz: 10.250384391097127,
      stable: true}
  jumps: []
  hysteresis_band: []
  micro_folds:
  - {from: 6.195347224007857, to: 6.2453472240078565, reason: micro_fold, sweep: increasing, span_deg: 0.8781818567737282}
  - {from: 6.25145188090003, to: 6.3014518809000295, reason: micro_fold, sweep: increasing, span_deg: 0.6130521468869407}
  unstable_stretches: []
  gaps: []
  pieces:
  - method: continuation
    status: stopped
    message: 'dense: 30 points within 0.0408 at 6.22226 (contacts change faster than continuation follows)'
    points: [0, 37]
    from: 5.0
    to: 6.2247631298571005
  - method: continuation
    status: stopped
    message: unstable for 20 points at 6.39001
    points: [38, 63]
    from: 6.2453472240078565
    to: 6.390014950701707
  - method: orbit_by_orbit
    status: complete
    message: 52 orbits solved one by one, 0.1-0.3 apart
    points: [64, 116]
    from: 6.3014518809000295
    to: 15.0
  - method: orbit_by_orbit
    status: complete
    message: 4 orbits solved one by one, 0.1-0.3 apart
    points: [117, 121]
    from: 5.60145188090003
    to: 6.3014518809000295
  walks:
    increasing:
    - from: 5.0
      to: 6.195347224007857
      piece: 0
      method: continuation
      points: [0, 20]
    - from: 6.2453472240078565
      to: 6.25145188090003
      piece: 1
      method: continuation
      points: [38, 40]
    - from: 6.3014518809000295
      to: 15.0
      piece: 2
      method: orbit_by_orbit
      points: [64, 116]
    decreasing:
    - from: 6.3014518809000295
      to: 15.0
      piece: 2
      method: orbit_by_orbit
      points: [64, 116]
    - from: 5.60145188090003
      to: 6.3014518809000295
      piece: 3
      method: orbit_by_orbit
      points: [117, 121]
    - from: 5.0
      to: 5.60145188090003
      piece: 0
      method: continuation
      points: [0, 5]
orbits:
- parameter: 5.0
  piece: 0
  frequency_hz: 5.0
  initial_state: [0.6876320079076003, -0.08941627237391109, 2.9998348667931736, 42.00716382627171]
  metrics:
    stroke_amplitude_deg: 39.766651171267014
    mean_lift_N: 0.0038180208563187807
    mean_lift_gf: 0.3893297768676134
    mean_drag_N: 0.004829963889296274
    lift_to_drag: 0.7904864184968196
    lift_coefficient: 1.8321997497145035
    aero_power_W: 0.008043700336976201
    damping_power_W: 0.00010819057580177516
    input_power_W: 0.008151890912793171
    rotation_amplitude_deg: 47.359878192057366
    alpha_midstroke_deg: 43.95215878616017
    flip_phase_deg: 4.037029806898312
    flip_duration: 0.23425
    floquet_multipliers:
    - [0.26662112380925396, 0.0]
    - [0.15872261894535425, 0.0]
    - [8.833514669254118e-05, 0.00010154785146230487]
    - [8.833514669254118e-05, -0.00010154785146230487]
    stable: true
    periodicity_residual: 1.4613435183433868e-08
  verification: {status: verified, energy_balance_error: 1.8639429709087016e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2665160904192138, 0.0]
  - [0.15871994886695406, 0.0]
  - [8.838469557032687e-05, 0.00010148750621768661]
  - [8.838469557032687e-05, -0.00010148750621768661]
  arclength: 0.0
  newton_iterations: 1
- parameter: 5.04344001203546
  piece: 0
  frequency_hz: 5.04344001204
  initial_state: [0.691578142746342, -0.10342553713677215, 3.108237818996763, 42.63939721143754]
  metrics:
    stroke_amplitude_deg: 40.00799300921836
    mean_lift_N: 0.003940134724954514
    mean_lift_gf: 0.40178192603534474
    mean_drag_N: 0.004891361022200948
    lift_to_drag: 0.8055293214037972
    lift_coefficient: 1.8360157084370579
    aero_power_W: 0.008249494569280369
    damping_power_W: 0.00011309017682500003
    input_power_W: 0.008362584746121077
    rotation_amplitude_deg: 47.81913153375885
    alpha_midstroke_deg: 43.51891298680469
    flip_phase_deg: 3.6011375155828214
    flip_duration: 0.2315
    floquet_multipliers:
    - [0.2788610078296359, 0.0]
    - [0.17005272566269103, 0.0]
    - [8.512707066517342e-05, 9.55862595740296e-05]
    - [8.512707066517342e-05, -9.55862595740296e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8784187602150352e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2788610078296359, 0.0]
  - [0.17005272566269103, 0.0]
  - [8.512707066517342e-05, 9.55862595740296e-05]
  - [8.512707066517342e-05, -9.55862595740296e-05]
  arclength: 0.05
  newton_iterations: 2
- parameter: 5.113128287533508
  piece: 0
  frequency_hz: 5.11312828753
  initial_state: [0.6980209939919344, -0.1258246568658757, 3.2873863248921276, 43.605068536735324]
  metrics:
    stroke_amplitude_deg: 40.402620857391426
    mean_lift_N: 0.004140292843350463
    mean_lift_gf: 0.42219237388409525
    mean_drag_N: 0.0049873327525936815
    lift_to_drag: 0.8301617415034694
    lift_coefficient: 1.8405650729067982
    aero_power_W: 0.008583795514030091
    damping_power_W: 0.0001212741168090053
    input_power_W: 0.008705069630855803
    rotation_amplitude_deg: 48.56273583428723
    alpha_midstroke_deg: 42.783228072900066
    flip_phase_deg: 2.9274367880679386
    flip_duration: 0.22775
    floquet_multipliers:
    - [0.23752990124188617, 0.00925114723962263]
    - [0.23752990124188617, -0.00925114723962263]
    - [7.990247022295998e-05, 8.765352415908369e-05]
    - [7.990247022295998e-05, -8.765352415908369e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9191501572073196e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.23752990124188617, 0.00925114723962263]
  - [0.23752990124188617, -0.00925114723962263]
  - [7.990247022295998e-05, 8.765352415908369e-05]
  - [7.990247022295998e-05, -8.765352415908369e-05]
  arclength: 0.13
  newton_iterations: 2
- parameter: 5.225092264361504
  piece: 0
  frequency_hz: 5.22509226436
  initial_state: [0.7087131434513885, -0.1615314154367509, 3.586873649065681, 45.04820733665924]
  metrics:
    stroke_amplitude_deg: 41.05834355430678
    mean_lift_N: 0.004472739982199351
    mean_lift_gf: 0.45609254762832885
    mean_drag_N: 0.005134896644728473
    lift_to_drag: 0.8710477136460192
    lift_coefficient: 1.8437220385419013
    aero_power_W: 0.009131212824424216
    damping_power_W: 0.00013530441915253168
    input_power_W: 0.009266517243595207
    rotation_amplitude_deg: 49.77485321682499
    alpha_midstroke_deg: 41.596937346449074
    flip_phase_deg: 1.9022017858333187
    flip_duration: 0.22375
    floquet_multipliers:
    - [0.24065298823713727, 0.12467351622369281]
    - [0.24065298823713727, -0.12467351622369281]
    - [7.146585555570175e-05, 7.781803162035128e-05]
    - [7.146585555570175e-05, -7.781803162035128e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.99200206205675e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.24065298823713727, 0.12467351622369281]
  - [0.24065298823713727, -0.12467351622369281]
  - [7.146585555570175e-05, 7.781803162035128e-05]
  - [7.146585555570175e-05, -7.781803162035128e-05]
  arclength: 0.258
  newton_iterations: 2
- parameter: 5.4053582637341
  piece: 0
  frequency_hz: 5.40535826373
  initial_state: [0.7270287577008395, -0.21808112188568546, 4.093363899292531, 47.151073579289346]
  metrics:
    stroke_amplitude_deg: 42.180978899551505
    mean_lift_N: 0.005035732942310981
    mean_lift_gf: 0.5135018525501553
    mean_drag_N: 0.005354764686106663
    lift_to_drag: 0.9404209591836157
    lift_coefficient: 1.8377777319763575
    aero_power_W: 0.010037746185435395
    damping_power_W: 0.0001603770350933775
    input_power_W: 0.010198123220550621
    rotation_amplitude_deg: 51.76978848041826
    alpha_midstroke_deg: 39.63713441395538
    flip_phase_deg: 0.3711079604676715
    flip_duration: 0.22025
    floquet_multipliers:
    - [0.1933884269546834, 0.2645649484861269]
    - [0.1933884269546834, -0.2645649484861269]
    - [5.797037416496678e-05, 6.788519191880648e-05]
    - [5.797037416496678e-05, -6.788519191880648e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.1424481865561786e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.1933884269546834, 0.2645649484861269]
  - [0.1933884269546834, -0.2645649484861269]
  - [5.797037416496678e-05, 6.788519191880648e-05]
  - [5.797037416496678e-05, -6.788519191880648e-05]
  arclength: 0.4628000000000001
  newton_iterations: 2
- parameter: 5.696308648341617
  piece: 0
  frequency_hz: 5.69630864834
  initial_state: [0.7604115568822675, -0.3065850609257767, 4.95793964779779, 50.16281940552013]
  metrics:
    stroke_amplitude_deg: 44.21583002955805
    mean_lift_N: 0.0060155417923004745
    mean_lift_gf: 0.6134145495455099
    mean_drag_N: 0.00566135048132711
    lift_to_drag: 1.0625630425358044
    lift_coefficient: 1.7990561954804962
    aero_power_W: 0.011560448098568238
    damping_power_W: 0.0002082210546737439
    input_power_W: 0.011768669153261933
    rotation_amplitude_deg: 56.35171486490644
    alpha_midstroke_deg: 36.36013127081548
    flip_phase_deg: -1.869463583783407
    flip_duration: 0.2275
    floquet_multipliers:
    - [-0.010706328356613767, 0.42397511096825785]
    - [-0.010706328356613767, -0.42397511096825785]
    - [3.6142374313209064e-05, 5.936745924947236e-05]
    - [3.6142374313209064e-05, -5.936745924947236e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6953146136124915e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.010706328356613767, 0.42397511096825785]
  - [-0.010706328356613767, -0.42397511096825785]
  - [3.6142374313209064e-05, 5.936745924947236e-05]
  - [3.6142374313209064e-05, -5.936745924947236e-05]
  arclength: 0.7904800000000003
  newton_iterations: 2
- parameter: 6.144653236789573
  piece: 0
  frequency_hz: 6.14465323679
  initial_state: [0.8251695110099774, -0.43633259132654045, 6.368315090616536, 54.362754513679825]
  metrics:
    stroke_amplitude_deg: 48.10568156467916
    mean_lift_N: 0.007694317117445758
    mean_lift_gf: 0.7846019912453037
    mean_drag_N: 0.006008347120551525
    lift_to_drag: 1.2806046260422237
    lift_coefficient: 1.6706872181260684
    aero_power_W: 0.014026024886402465
    damping_power_W: 0.0003039182695886897
    input_power_W: 0.014329943156041176
    rotation_amplitude_deg: 64.0295621410459
    alpha_midstroke_deg: 31.181626999873227
    flip_phase_deg: -4.934507618743437
    flip_duration: 0.24450000000000002
    floquet_multipliers:
    - [-0.4531911074356785, 0.3549106926497532]
    - [-0.4531911074356785, -0.3549106926497532]
    - [1.3404769067152016e-06, 4.714035143391835e-05]
    - [1.3404769067152016e-06, -4.714035143391835e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.4906757525812266e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.4531911074356785, 0.3549106926497532]
  - [-0.4531911074356785, -0.3549106926497532]
  - [1.3404769067152016e-06, 4.714035143391835e-05]
  - [1.3404769067152016e-06, -4.714035143391835e-05]
  arclength: 1.2904800000000003
  newton_iterations: 3
- parameter: 6.172771198363762
  piece: 0
  frequency_hz: 6.17277119836
  initial_state: [0.8299263400044674, -0.4442135282422721, 6.459035603935848, 54.6192687402255]
  metrics:
    stroke_amplitude_deg: 48.38857961516424
    mean_lift_N: 0.007806240575862836
    mean_lift_gf: 0.7960150077613493
    mean_drag_N: 0.006024761782187655
    lift_to_drag: 1.2956928187504713
    lift_coefficient: 1.660001173771427
    aero_power_W: 0.014184414938826072
    damping_power_W: 0.00031097185202784894
    input_power_W: 0.014495386790904763
    rotation_amplitude_deg: 64.49962222042943
    alpha_midstroke_deg: 30.846108736419733
    flip_phase_deg: -5.114334303386979
    flip_duration: 0.24550000000000002
    floquet_multipliers:
    - [-0.4773908759439187, 0.336749698822635]
    - [-0.4773908759439187, -0.336749698822635]
    - [-7.71155708024987e-07, 4.5704597836422926e-05]
    - [-7.71155708024987e-07, -4.5704597836422926e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.5074481604668584e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.4773908759439187, 0.336749698822635]
  - [-0.4773908759439187, -0.336749698822635]
  - [-7.71155708024987e-07, 4.5704597836422926e-05]
  - [-7.71155708024987e-07, -4.5704597836422926e-05]
  arclength: 1.3217300000000003
  newton_iterations: 2
- parameter: 6.183997572719689
  piece: 0
  frequency_hz: 6.18399757272
  initial_state: [0.8318890008184296, -0.4474979834486845, 6.499123604310628, 54.71669873045468]
  metrics:
    stroke_amplitude_deg: 48.5059731176333
    mean_lift_N: 0.007852503908719744
    mean_lift_gf: 0.8007325548194076
    mean_drag_N: 0.006033262481244361
    lift_to_drag: 1.3015352693722293
    lift_coefficient: 1.6557381977162589
    aero_power_W: 0.014253267957509143
    damping_power_W: 0.0003139260685394643
    input_power_W: 0.014567194026635574
    rotation_amplitude_deg: 64.69056102717178
    alpha_midstroke_deg: 30.71329624629544
    flip_phase_deg: -5.186342815462258
    flip_duration: 0.24575000000000002
    floquet_multipliers:
    - [-0.35509653034398536, 0.1587518194631527]
    - [-0.35509653034398536, -0.1587518194631527]
    - [0.00017660834306046044, 0.0]
    - [2.6391265424525663e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.029374363585599e-11, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.35509653034398536, 0.1587518194631527]
  - [-0.35509653034398536, -0.1587518194631527]
  - [0.00017660834306046044, 0.0]
  - [2.6391265424525663e-05, 0.0]
  arclength: 1.3342300000000002
  newton_iterations: 3
- parameter: 6.185943404618441
  piece: 0
  frequency_hz: 6.18594340462
  initial_state: [0.8323411195356643, -0.4484978062041693, 6.517328977257848, 54.71897196000692]
  metrics:
    stroke_amplitude_deg: 48.535245463580054
    mean_lift_N: 0.007864568900898017
    mean_lift_gf: 0.8019628416327713
    mean_drag_N: 0.006041010594701853
    lift_to_drag: 1.3018631200209247
    lift_coefficient: 1.6552406653713059
    aero_power_W: 0.014281565047022533
    damping_power_W: 0.00031473586831039
    input_power_W: 0.014596300929726955
    rotation_amplitude_deg: 64.73349946448964
    alpha_midstroke_deg: 30.693120230824974
    flip_phase_deg: -5.200565209143304
    flip_duration: 0.24575000000000002
    floquet_multipliers:
    - [-0.02367723775299964, 0.10636192875676284]
    - [-0.02367723775299964, -0.10636192875676284]
    - [0.10497766962913549, 0.0]
    - [5.626987517533189e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.86142432355617e-10, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.02367723775299964, 0.10636192875676284]
  - [-0.02367723775299964, -0.10636192875676284]
  - [0.10497766962913549, 0.0]
  - [5.626987517533189e-07, 0.0]
  arclength: 1.3382925000000003
  newton_iterations: 4
- parameter: 6.186562289383667
  piece: 0
  frequency_hz: 6.18656228938
  initial_state: [0.8326082037992744, -0.44928002578602866, 6.535218775729351, 54.70397809149283]
  metrics:
    stroke_amplitude_deg: 48.554311638290805
    mean_lift_N: 0.007872783418088478
    mean_lift_gf: 0.8028004892688613
    mean_drag_N: 0.00605031050154599
    lift_to_drag: 1.30121973344621
    lift_coefficient: 1.6553372664460158
    aero_power_W: 0.014308291409258895
    damping_power_W: 0.00031531963528163133
    input_power_W: 0.014623611178825963
    rotation_amplitude_deg: 64.75672931599837
    alpha_midstroke_deg: 30.673433329399654
    flip_phase_deg: -5.207083137215387
    flip_duration: 0.24550000000000002
    floquet_multipliers:
    - [0.47130806141610704, 0.0]
    - [0.2441984201104262, 0.0]
    - [0.02581800535666511, 0.0]
    - [2.3238091047454935e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.18278219740739e-09, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.47130806141610704, 0.0]
  - [0.2441984201104262, 0.0]
  - [0.02581800535666511, 0.0]
  - [2.3238091047454935e-07, 0.0]
  arclength: 1.3435737500000002
  newton_iterations: 5
- parameter: 6.18679930789122
  piece: 0
  frequency_hz: 6.18679930789
  initial_state: [0.8328617490512547, -0.45012626550326557, 6.556271352332678, 54.679817251710354]
  metrics:
    stroke_amplitude_deg: 48.57345474559302
    mean_lift_N: 0.007881119406723664
    mean_lift_gf: 0.8036505235451111
    mean_drag_N: 0.006062017862301947
    lift_to_drag: 1.3000818515785344
    lift_coefficient: 1.6556572506167249
    aero_power_W: 0.014339536565004708
    damping_power_W: 0.0003159383747204805
    input_power_W: 0.014655474984305122
    rotation_amplitude_deg: 64.77484562081474
    alpha_midstroke_deg: 30.654065188734947
    flip_phase_deg: -5.21211963927092
    flip_duration: 0.24525000000000002
    floquet_multipliers:
    - [0.7957851241423333, 0.0]
    - [0.2834041197390211, 0.0]
    - [0.017584568396450142, 0.0]
    - [1.7220367720198654e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.0418620604126673e-09, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.7957851241423333, 0.0]
  - [0.2834041197390211, 0.0]
  - [0.017584568396450142, 0.0]
  - [1.7220367720198654e-07, 0.0]
  arclength: 1.3504393750000003
  newton_iterations: 3
- parameter: 6.186955639342279
  piece: 0
  frequency_hz: 6.18695563934
  initial_state: [0.8331697005921365, -0.45115603605510907, 6.58232761695706, 54.64814752157929]
  metrics:
    stroke_amplitude_deg: 48.596833523095476
    mean_lift_N: 0.00789115430936965
    mean_lift_gf: 0.8046737988374879
    mean_drag_N: 0.006076919212120335
    lift_to_drag: 1.298545205871891
    lift_coefficient: 1.6560870383857877
    aero_power_W: 0.014378490717242079
    damping_power_W: 0.00031670555860915153
    input_power_W: 0.014695201267771673
    rotation_amplitude_deg: 64.791042235485
    alpha_midstroke_deg: 30.61211492713733
    flip_phase_deg: -5.217933197345747
    flip_duration: 0.24475
    floquet_multipliers:
    - [0.7805313020650819, 0.0]
    - [0.2594170507074372, 0.0]
    - [0.018801481442826826, 0.0]
    - [1.7663596154340852e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.396973169136719e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.7805313020650819, 0.0]
  - [0.2594170507074372, 0.0]
  - [0.018801481442826826, 0.0]
  - [1.7663596154340852e-07, 0.0]
  arclength: 1.3593646875000003
  newton_iterations: 3
- parameter: 6.1872538178616665
  piece: 0
  frequency_hz: 6.18725381786
  initial_state: [0.8335886021912703, -0.45246664543417764, 6.614937580991326, 54.609932558287454]
  metrics:
    stroke_amplitude_deg: 48.62792918674049
    mean_lift_N: 0.007904144100574561
    mean_lift_gf: 0.8059983889069724
    mean_drag_N: 0.006095785421695247
    lift_to_drag: 1.2966572071981508
    lift_coefficient: 1.6565326669191822
    aero_power_W: 0.0144279687981776
    damping_power_W: 0.0003177215188011886
    input_power_W: 0.0147456797876471
    rotation_amplitude_deg: 64.80635085510042
    alpha_midstroke_deg: 30.571219678816135
    flip_phase_deg: -5.226310366551466
    flip_duration: 0.24425
    floquet_multipliers:
    - [0.5917300186363176, 0.0]
    - [0.21229768182361392, 0.0]
    - [0.02466542995272494, 0.0]
    - [2.0888250542254308e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -7.140621416101522e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.5917300186363176, 0.0]
  - [0.21229768182361392, 0.0]
  - [0.02466542995272494, 0.0]
  - [2.0888250542254308e-07, 0.0]
  arclength: 1.3709675937500003
  newton_iterations: 4
- parameter: 6.187731268491546
  piece: 0
  frequency_hz: 6.18773126849
  initial_state: [0.8339084898276166, -0.4533519577318945, 6.635785411774102, 54.58933325101002]
  metrics:
    stroke_amplitude_deg: 48.65067637440785
    mean_lift_N: 0.007913370136797587
    mean_lift_gf: 0.8069391827787865
    mean_drag_N: 0.006107697260525467
    lift_to_drag: 1.2956388961748853
    lift_coefficient: 1.6566600428860323
    aero_power_W: 0.014460189060625918
    damping_power_W: 0.00031843560154566294
    input_power_W: 0.014778669574933281
    rotation_amplitude_deg: 64.81446742233202
    alpha_midstroke_deg: 30.511785282737236
    flip_phase_deg: -5.233663552005886
    flip_duration: 0.24400000000000002
    floquet_multipliers:
    - [0.2861657257049556, 0.0]
    - [0.1501179578182952, 0.0]
    - [0.052380423689230224, 0.0]
    - [2.794506721026657e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.0390260417455173e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2861657257049556, 0.0]
  - [0.1501179578182952, 0.0]
  - [0.052380423689230224, 0.0]
  - [2.794506721026657e-07, 0.0]
  arclength: 1.3785094828125004
  newton_iterations: 4
- parameter: 6.188346013206614
  piece: 0
  frequency_hz: 6.18834601321
  initial_state: [0.8343116399713936, -0.45443871930687574, 6.6611881280374305, 54.56467142392573]
  metrics:
    stroke_amplitude_deg: 48.67914378537226
    mean_lift_N: 0.007924758618321325
    mean_lift_gf: 0.8081004847038821
    mean_drag_N: 0.006122336701522619
    lift_to_drag: 1.294400978690121
    lift_coefficient: 1.656775161223382
    aero_power_W: 0.014499842452591657
    damping_power_W: 0.0003193358998465252
    input_power_W: 0.014819210305941018
    rotation_amplitude_deg: 64.82216311249911
    alpha_midstroke_deg: 30.458610482453263
    flip_phase_deg: -5.2430797585063305
    flip_duration: 0.24350000000000002
    floquet_multipliers:
    - [0.4950039183938064, 0.0]
    - [0.1948595667481142, 0.0]
    - [0.02705385343004751, 0.0]
    - [2.2824204428987608e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.156221699806186e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.4950039183938064, 0.0]
  - [0.1948595667481142, 0.0]
  - [0.02705385343004751, 0.0]
  - [2.2824204428987608e-07, 0.0]
  arclength: 1.3883139385937504
  newton_iterations: 3
- parameter: 6.189994063272992
  piece: 0
  frequency_hz: 6.18999406327
  initial_state: [0.8350059576738348, -0.4560889124571874, 6.696837951503708, 54.54036430560673]
  metrics:
    stroke_amplitude_deg: 48.726121045632716
    mean_lift_N: 0.007943152552911354
    mean_lift_gf: 0.8099761440360729
    mean_drag_N: 0.0061421913050754015
    lift_to_drag: 1.2932115198606378
    lift_coefficient: 1.6565377230271427
    aero_power_W: 0.014556655448018175
    damping_power_W: 0.00032074603374119
    input_power_W: 0.014877622915907959
    rotation_amplitude_deg: 64.8325598000765
    alpha_midstroke_deg: 30.353491989596368
    flip_phase_deg: -5.2613014400505875
    flip_duration: 0.24300000000000002
    floquet_multipliers:
    - [0.01961233283571521, 0.12793832145200545]
    - [0.01961233283571521, -0.12793832145200545]
    - [0.08060364886782065, 0.0]
    - [4.121862553078384e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.4883704866423263e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.01961233283571521, 0.12793832145200545]
  - [0.01961233283571521, -0.12793832145200545]
  - [0.08060364886782065, 0.0]
  - [4.121862553078384e-07, 0.0]
  arclength: 1.4010597311093753
  newton_iterations: 5
- parameter: 6.1913997833522005
  piece: 0
  frequency_hz: 6.19139978335
  initial_state: [0.83573844144619, -0.45789446618995566, 6.737246437429416, 54.50660874690556]
  metrics:
    stroke_amplitude_deg: 48.77641186938564
    mean_lift_N: 0.00796265167664695
    mean_lift_gf: 0.8119645012972778
    mean_drag_N: 0.006165552116403175
    lift_to_drag: 1.2914742307445057
    lift_coefficient: 1.6564292677062218
    aero_power_W: 0.01462163693780175
    damping_power_W: 0.00032235355462954536
    input_power_W: 0.014943744441546778
    rotation_amplitude_deg: 64.84065219855307
    alpha_midstroke_deg: 30.237732344064852
    flip_phase_deg: -5.2797289233373474
    flip_duration: 0.242
    floquet_multipliers:
    - [0.2112041068661306, 0.0]
    - [0.13872634045356974, 0.0]
    - [0.05991169812805945, 0.0]
    - [2.8846192493686695e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.64651426875755e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2112041068661306, 0.0]
  - [0.13872634045356974, 0.0]
  - [0.05991169812805945, 0.0]
  - [2.8846192493686695e-07, 0.0]
  arclength: 1.417629261379688
  newton_iterations: 4
- parameter: 6.193283669777512
  piece: 0
  frequency_hz: 6.19328366978
  initial_state: [0.8362066851275876, -0.4587445217384875, 6.751504656951544, 54.51287237181444]
  metrics:
    stroke_amplitude_deg: 48.805627231920234
    mean_lift_N: 0.007973781711014306
    mean_lift_gf: 0.8130994489468173
    mean_drag_N: 0.006172177060557017
    lift_to_drag: 1.2918912780338645
    lift_coefficient: 1.6557515552529118
    aero_power_W: 0.014645515598125346
    damping_power_W: 0.0003230946543722583
    input_power_W: 0.014969107457199165
    rotation_amplitude_deg: 64.84431849566897
    alpha_midstroke_deg: 30.167347575860596
    flip_phase_deg: -5.294479484388595
    flip_duration: 0.24175000000000002
    floquet_multipliers:
    - [-0.35857319363591217, 0.046900898008004205]
    - [-0.35857319363591217, -0.046900898008004205]
    - [0.002049422010110044, 0.0]
    - [1.916259110840473e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.321538728893247e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.35857319363591217, 0.046900898008004205]
  - [-0.35857319363591217, -0.046900898008004205]
  - [0.002049422010110044, 0.0]
  - [1.916259110840473e-06, 0.0]
  arclength: 1.4230143587175395
  newton_iterations: 6
- parameter: 6.194001125423073
  piece: 0
  frequency_hz: 6.19400112542
  initial_state: [0.8364825055369225, -0.45935149325811164, 6.764084919976714, 54.50599112399607]
  metrics:
    stroke_amplitude_deg: 48.823910186204955
    mean_lift_N: 0.007980747547793458
    mean_lift_gf: 0.8138097666168832
    mean_drag_N: 0.0061792210244999484
    lift_to_drag: 1.2915458948871792
    lift_coefficient: 1.6555735080646528
    aero_power_W: 0.014666164518649799
    damping_power_W: 0.0003236462758756026
    input_power_W: 0.014990293883205247
    rotation_amplitude_deg: 64.84708170535554
    alpha_midstroke_deg: 30.13630929933721
    flip_phase_deg: -5.3020526777601455
    flip_duration: 0.2415
    floquet_multipliers:
    - [0.21988702856362483, 0.0]
    - [0.14474197930810645, 0.0]
    - [0.051951768752152766, 0.0]
    - [3.0227414557817455e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.222676510607661e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.21988702856362483, 0.0]
  - [0.14474197930810645, 0.0]
  - [0.051951768752152766, 0.0]
  - [3.0227414557817455e-07, 0.0]
  arclength: 1.428399456055391
  newton_iterations: 4
- parameter: 6.195347224007857
  piece: 0
  frequency_hz: 6.19534722401
  initial_state: [0.836868493693378, -0.4601067083943798, 6.777999424323979, 54.50558302803059]
  metrics:
    stroke_amplitude_deg: 48.84854260937128
    mean_lift_N: 0.007990113477851172
    mean_lift_gf: 0.81476482568983
    mean_drag_N: 0.0061863241133556755
    lift_to_drag: 1.291576925399251
    lift_coefficient: 1.655125739375099
    aero_power_W: 0.014689355447054315
    damping_power_W: 0.0003243234148242881
    input_power_W: 0.015014466681385756
    rotation_amplitude_deg: 64.84777781044313
    alpha_midstroke_deg: 30.073468878071886
    flip_phase_deg: -5.3136396417870815
    flip_duration: 0.24125000000000002
    floquet_multipliers:
    - [-0.096791556732605, 0.12832335476239481]
    - [-0.096791556732605, -0.12832335476239481]
    - [7.222593217067426e-07, 0.0]
    - [0.031249065096081136, 0.0]
    stable: true
    periodicity_residual: 0.0009904202306071032
  verification: {status: verified, energy_balance_error: 5.2470695354731766e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.4085778236340183, 0.023391093788194775]
  - [-0.4085778236340183, -0.023391093788194775]
  - [0.0011078041731084345, 0.0]
  - [2.4903111484746077e-06, 0.0]
  arclength: 1.435400082594598
  newton_iterations: 5
- parameter: 6.204448038508826
  piece: 0
  frequency_hz: 6.20444803851
  initial_state: [0.8398448654833162, -0.4661858164737577, 6.896283247506666, 54.469909593980915]
  metrics:
    stroke_amplitude_deg: 49.04137137631596
    mean_lift_N: 0.008062645166635555
    mean_lift_gf: 0.8221609995906405
    mean_drag_N: 0.006250392540225932
    lift_to_drag: 1.289942209988641
    lift_coefficient: 1.6521847243849872
    aero_power_W: 0.014888622787262213
    damping_power_W: 0.0003300841798925519
    input_power_W: 0.015218493679342068
    rotation_amplitude_deg: 64.86575498715696
    alpha_midstroke_deg: 29.59999352924117
    flip_phase_deg: -5.399821562406644
    flip_duration: 0.23900000000000002
    floquet_multipliers:
    - [-0.20825726074330692, 0.09064585074046386]
    - [-0.20825726074330692, -0.09064585074046386]
    - [0.008368099273599732, 0.0]
    - [1.2490676980311498e-06, 0.0]
    stable: true
    periodicity_residual: 1.6405495163263544e-05
  verification: {status: verified, energy_balance_error: -1.40150409883056e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-1.8651077148154278, 1.046895766798346]
  - [-1.8651077148154278, -1.046895766798346]
  - [0.0005705055873296387, 0.0]
  - [1.4855031385049907e-07, 0.0]
  arclength: 1.4445008970955673
  newton_iterations: 5
- parameter: 6.206768201808331
  piece: 0
  frequency_hz: 6.20676820181
  initial_state: [0.8401078625474961, -0.4663097891807688, 6.890663379396522, 54.507404331810015]
  metrics:
    stroke_amplitude_deg: 49.05428788252068
    mean_lift_N: 0.008067667814467733
    mean_lift_gf: 0.8226731671332956
    mean_drag_N: 0.006243712519129175
    lift_to_drag: 1.2921267258462679
    lift_coefficient: 1.6511083550758852
    aero_power_W: 0.014879728027759285
    damping_power_W: 0.0003300505623562164
    input_power_W: 0.015212244531482087
    rotation_amplitude_deg: 64.86339892890399
    alpha_midstroke_deg: 29.600777235508595
    flip_phase_deg: -5.4114569838464
    flip_duration: 0.23875000000000002
    floquet_multipliers:
    - [-0.21701720822537157, 0.08749767578541008]
    - [-0.21701720822537157, -0.08749767578541008]
    - [0.007451256330603469, 0.0]
    - [1.3153074896007163e-06, 0.0]
    stable: true
    periodicity_residual: 0.0021960904187593635
  verification: {status: verified, energy_balance_error: 0.00016210240122573817, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-1.5724150487799093, 0.7525227783018968]
  - [-1.5724150487799093, -0.7525227783018968]
  - [0.00046026901664370407, 0.0]
  - [2.9452948870649787e-07, 0.0]
  arclength: 1.4504164265211972
  newton_iterations: 4
- parameter: 6.207528967504062
  piece: 0
  frequency_hz: 6.2075289675
  initial_state: [0.8402151242500703, -0.46640597956584334, 6.890192433163939, 54.51793478952448]
  metrics:
    stroke_amplitude_deg: 49.06002752915172
    mean_lift_N: 0.008069848195906561
    mean_lift_gf: 0.8228955041636605
    mean_drag_N: 0.006242435818642917
    lift_to_drag: 1.2927402748468975
    lift_coefficient: 1.6507634764949723
    aero_power_W: 0.014879150313476475
    damping_power_W: 0.00033010146267627654
    input_power_W: 0.015212483567932561
    rotation_amplitude_deg: 64.86392181556018
    alpha_midstroke_deg: 29.590390988289528
    flip_phase_deg: -5.415724802491929
    flip_duration: 0.23875000000000002
    floquet_multipliers:
    - [-0.22016294291049976, 0.0863107572609731]
    - [-0.22016294291049976, -0.0863107572609731]
    - [0.0071452278133290895, 0.0]
    - [1.340157761356854e-06, 0.0]
    stable: true
    periodicity_residual: 0.0028031611620107162
  verification: {status: verified, energy_balance_error: 0.0002124434031680586, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.9339478702971484, 0.24471411189268036]
  - [-0.9339478702971484, -0.24471411189268036]
  - [3.683095298356745e-05, 0.0]
  - [1.2351939081332313e-05, 0.0]
  arclength: 1.452338973584527
  newton_iterations: 3
- parameter: 6.210028278686391
  piece: 0
  frequency_hz: 6.21002827869
  initial_state: [0.8420609678712027, -0.47088419780382545, 6.992463355361744, 54.41588800188298]
  metrics:
    stroke_amplitude_deg: 49.18713089752121
    mean_lift_N: 0.008116152896106206
    mean_lift_gf: 0.8276172695167265
    mean_drag_N: 0.0063061811320716315
    lift_to_drag: 1.2870155052840964
    lift_coefficient: 1.6503370660068568
    aero_power_W: 0.015055157281450429
    damping_power_W: 0.0003349953196908807
    input_power_W: 0.01538464872762593
    rotation_amplitude_deg: 64.87518947933454
    alpha_midstroke_deg: 29.202897718343344
    flip_phase_deg: -5.461662054077849
    flip_duration: 0.2375
    floquet_multipliers:
    - [-0.25447668025540304, 0.07086970207549026]
    - [-0.25447668025540304, -0.07086970207549026]
    - [0.004457963550517273, 0.0]
    - [1.6459866832663665e-06, 0.0]
    stable: true
    periodicity_residual: 0.0034037828855441143
  verification: {status: verified, energy_balance_error: -0.0003577510031473923, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.7574703713994331, 0.06001411485202006]
  - [-0.7574703713994331, -0.06001411485202006]
  - [-1.8649934858510744e-05, 1.528728391691454e-05]
  - [-1.8649934858510744e-05, -1.528728391691454e-05]
  arclength: 1.4548382847668555
  newton_iterations: 9
- parameter: 6.210967844584709
  piece: 0
  frequency_hz: 6.21096784458
  initial_state: [0.8421953533386474, -0.4710222797066026, 6.992466460962748, 54.42790936350316]
  metrics:
    stroke_amplitude_deg: 49.19445764733273
    mean_lift_N: 0.008119032317694458
    mean_lift_gf: 0.8279108888044804
    mean_drag_N: 0.006304841516166869
    lift_to_drag: 1.2877456628966235
    lift_coefficient: 1.6499315441802593
    aero_power_W: 0.015055169544084928
    damping_power_W: 0.000335060476207289
    input_power_W: 0.015385712158392278
    rotation_amplitude_deg: 64.87629415856529
    alpha_midstroke_deg: 29.191720460501315
    flip_phase_deg: -5.466880395123967
    flip_duration: 0.23700000000000004
    floquet_multipliers:
    - [-0.2575169061374677, 0.06985381996608217]
    - [-0.2575169061374677, -0.06985381996608217]
    - [0.004271075485924712, 0.0]
    - [1.6795730694505523e-06, 0.0]
    stable: true
    periodicity_residual: 0.0027400905066341254
  verification: {status: verified, energy_balance_error: -0.0002936400898073016, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-1.8245265052305044, 0.7306478560161234]
  - [-1.8245265052305044, -0.7306478560161234]
  - [0.00036620957953330285, 0.0]
  - [2.3494589673987156e-07, 0.0]
  arclength: 1.4563378714762527
  newton_iterations: 3
- parameter: 6.211777154040419
  piece: 0
  frequency_hz: 6.21177715404
  initial_state: [0.8422844685639361, -0.47106549904375716, 6.990578923939364, 54.44076996598361]
  metrics:
    stroke_amplitude_deg: 49.19882920349245
    mean_lift_N: 0.008120810526952576
    mean_lift_gf: 0.8280922156855375
    mean_drag_N: 0.0063024498074238
    lift_to_drag: 1.2885164936001374
    lift_coefficient: 1.6495697310559707
    aero_power_W: 0.015051886602909039
    damping_power_W: 0.0003350263111637408
    input_power_W: 0.015383508844001826
    rotation_amplitude_deg: 64.8762861011025
    alpha_midstroke_deg: 29.1858796849801
    flip_phase_deg: -5.470798568921556
    flip_duration: 0.23700000000000004
    floquet_multipliers:
    - [-2.2701725783800484, 1.1577589426358725]
    - [-2.2701725783800484, -1.1577589426358725]
    - [0.0005144049635125083, 0.0]
    - [9.958121319096735e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00022128047024080357, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [-2.2701725783800484, 1.1577589426358725]
  - [-2.2701725783800484, -1.1577589426358725]
  - [0.0005144049635125083, 0.0]
  - [9.958121319096735e-08, 0.0]
  arclength: 1.458287334198469
  newton_iterations: 4
- parameter: 6.212744677258758
  piece: 0
  frequency_hz: 6.21274467726
  initial_state: [0.842380103165486, -0.4710858135340523, 6.987533693938069, 54.457210873621115]
  metrics:
    stroke_amplitude_deg: 49.2032575857449
    mean_lift_N: 0.008122642989854196
    mean_lift_gf: 0.8282790748985838
    mean_drag_N: 0.006299080124966628
    lift_to_drag: 1.2894966929631222
    lift_coefficient: 1.6491312096630855
    aero_power_W: 0.015046611254770585
    damping_power_W: 0.0003349501121316197
    input_power_W: 0.015379578552199662
    rotation_amplitude_deg: 64.87578050415182
    alpha_midstroke_deg: 29.204082352297142
    flip_phase_deg: -5.475249529200924
    flip_duration: 0.23700000000000004
    floquet_multipliers:
    - [-2.5800187380684356, 1.5190239654784687]
    - [-2.5800187380684356, -1.5190239654784687]
    - [0.0006016542737604061, 0.0]
    - [6.213788459724365e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.00012892516500448588, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [-2.5800187380684356, 1.5190239654784687]
  - [-2.5800187380684356, -1.5190239654784687]
  - [0.0006016542737604061, 0.0]
  - [6.213788459724365e-08, 0.0]
  arclength: 1.4608216357373502
  newton_iterations: 3
- parameter: 6.213941324630907
  piece: 0
  frequency_hz: 6.21394132463
  initial_state: [0.8424909567892762, -0.4710891825491251, 6.983212499823109, 54.47831867632732]
  metrics:
    stroke_amplitude_deg: 49.20818686149502
    mean_lift_N: 0.00812470061718674
    mean_lift_gf: 0.8284888944937098
    mean_drag_N: 0.00629455984386543
    lift_to_drag: 1.2907496026278842
    lift_coefficient: 1.6485833731442854
    aero_power_W: 0.01503916497511697
    damping_power_W: 0.0003348339551374273
    input_power_W: 0.015373810367799876
    rotation_amplitude_deg: 64.87463559064744
    alpha_midstroke_deg: 29.198363304750462
    flip_phase_deg: -5.480600371881785
    flip_duration: 0.23700000000000004
    floquet_multipliers:
    - [-2.765319840617563, 1.769080321345194]
    - [-2.765319840617563, -1.769080321345194]
    - [0.0006543854042130293, 0.0]
    - [4.8284764209112506e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.226517369546982e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [-2.765319840617563, 1.769080321345194]
  - [-2.765319840617563, -1.769080321345194]
  - [0.0006543854042130293, 0.0]
  - [4.8284764209112506e-08, 0.0]
  arclength: 1.4641162277378958
  newton_iterations: 3
- parameter: 6.215456077337706
  piece: 0
  frequency_hz: 6.21545607734
  initial_state: [0.8426279066943475, -0.471082362959267, 6.977444609525009, 54.50549806593679]
  metrics:
    stroke_amplitude_deg: 49.214178649312814
    mean_lift_N: 0.008127191237431983
    mean_lift_gf: 0.8287428670781544
    mean_drag_N: 0.006288663433683304
    lift_to_drag: 1.2923558913808564
    lift_coefficient: 1.6478837222554068
    aero_power_W: 0.015029298288599996
    damping_power_W: 0.0003346807719286466
    input_power_W: 0.015366034485948785
    rotation_amplitude_deg: 64.87253396709951
    alpha_midstroke_deg: 29.214886604245844
    flip_phase_deg: -5.487312990240557
    flip_duration: 0.23700000000000004
    floquet_multipliers:
    - [-2.758465624039182, 1.7763593961103965]
    - [-2.758465624039182, -1.7763593961103965]
    - [0.0006700371279160801, 0.0]
    - [4.8681850147246636e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00013376420715585153, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [-2.758465624039182, 1.7763593961103965]
  - [-2.758465624039182, -1.7763593961103965]
  - [0.0006700371279160801, 0.0]
  - [4.8681850147246636e-08, 0.0]
  arclength: 1.4683991973386052
  newton_iterations: 2
- parameter: 6.217933217512713
  piece: 0
  frequency_hz: 6.21793321751
  initial_state: [0.8428734636886883, -0.47112407179393373, 6.96926565605605, 54.548451857422215]
  metrics:
    stroke_amplitude_deg: 49.22548826887168
    mean_lift_N: 0.008131746606499566
    mean_lift_gf: 0.8292073854475857
    mean_drag_N: 0.006279913426222671
    lift_to_drag: 1.2948819600831283
    lift_coefficient: 1.6467369729659878
    aero_power_W: 0.015015511768613906
    damping_power_W: 0.0003345072390195886
    input_power_W: 0.015355475733478693
    rotation_amplitude_deg: 64.8716840509261
    alpha_midstroke_deg: 29.223099751651663
    flip_phase_deg: -5.498790220867819
    flip_duration: 0.23700000000000004
    floquet_multipliers:
    - [-0.2738019373424707, 0.06494181974060975]
    - [-0.2738019373424707, -0.06494181974060975]
    - [0.003389650557271689, 0.0]
    - [1.8827783456144401e-06, 0.0]
    stable: true
    periodicity_residual: 0.003919531449160284
  verification: {status: verified, energy_balance_error: 0.00035536025974772456, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-1.8237782711857615, 0.7968897116729485]
  - [-1.8237782711857615, -0.7968897116729485]
  - [0.00044995652324242026, 0.0]
  - [2.1333923908930284e-07, 0.0]
  arclength: 1.4752519486997402
  newton_iterations: 4
- parameter: 6.218780234794616
  piece: 0
  frequency_hz: 6.21878023479
  initial_state: [0.8430028944773528, -0.4712568685555301, 6.969392106561382, 54.559298600969925]
  metrics:
    stroke_amplitude_deg: 49.23259873600653
    mean_lift_N: 0.008134438609917001
    mean_lift_gf: 0.8294818934006007
    mean_drag_N: 0.006278884875082208
    lift_to_drag: 1.2955228152372358
    lift_coefficient: 1.6463577668125184
    aero_power_W: 0.015015855601555694
    damping_power_W: 0.0003345855105077542
    input_power_W: 0.015356778199535286
    rotation_amplitude_deg: 64.87000459033389
    alpha_midstroke_deg: 29.210549516157496
    flip_phase_deg: -5.503710683055048
    flip_duration: 0.23700000000000004
    floquet_multipliers:
    - [-0.27616907291793885, 0.06411063546121938]
    - [-0.27616907291793885, -0.06411063546121938]
    - [0.0032758278999354437, 0.0]
    - [1.914809173400458e-06, 0.0]
    stable: true
    periodicity_residual: 0.004479698663096075
  verification: {status: verified, energy_balance_error: 0.00041265735491505565, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.35226369725926054, 0.02651507708922892]
  - [-0.35226369725926054, -0.02651507708922892]
  - [0.0011929782540721064, 0.0]
  - [2.6780891546535635e-06, 0.0]
  arclength: 1.477479092892109
  newton_iterations: 4
- parameter: 6.221675522244696
  piece: 0
  frequency_hz: 6.22167552224
  initial_state: [0.844746173478377, -0.47523776182855093, 7.057388999757029, 54.48013607459237]
  metrics:
    stroke_amplitude_deg: 49.35042873896497
    mean_lift_N: 0.00817688078951687
    mean_lift_gf: 0.8338097912658115
    mean_drag_N: 0.006333531314773997
    lift_to_drag: 1.2910460820558287
    lift_coefficient: 1.6455218823525746
    aero_power_W: 0.015170101307427677
    damping_power_W: 0.0003390362729561328
    input_power_W: 0.015507784601043175
    rotation_amplitude_deg: 64.87706812226062
    alpha_midstroke_deg: 28.851636941974377
    flip_phase_deg: -5.548761249703043
    flip_duration: 0.23575000000000002
    floquet_multipliers:
    - [-0.2975431321076877, 0.05468372253846569]
    - [-0.2975431321076877, -0.05468372253846569]
    - [0.0023795247038644572, 0.0]
    - [2.2288313327236333e-06, 0.0]
    stable: true
    periodicity_residual: 0.0007641424098232775
  verification: {status: verified, energy_balance_error: -8.724517237255748e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [7.8414209100825225, 0.0]
  - [2.1367262166006893, 0.0]
  - [0.00138232284359515, 0.0]
  - [1.471112290587447e-08, 0.0]
  arclength: 1.4803743803421887
  newton_iterations: 4
- parameter: 6.22235178180995
  piece: 0
  frequency_hz: 6.22235178181
  initial_state: [0.8447231545567415, -0.4750106878042202, 7.0493087411037, 54.49956914714113]
  metrics:
    stroke_amplitude_deg: 49.347081307933195
    mean_lift_N: 0.008175922278526603
    mean_lift_gf: 0.8337120503461022
    mean_drag_N: 0.006327150474373892
    lift_to_drag: 1.2921965917581022
    lift_coefficient: 1.645194552926244
    aero_power_W: 0.015155730943999024
    damping_power_W: 0.000338675250206575
    input_power_W: 0.015494984609564529
    rotation_amplitude_deg: 64.87576820247926
    alpha_midstroke_deg: 28.86266209528465
    flip_phase_deg: -5.549836996799372
    flip_duration: 0.23575000000000002
    floquet_multipliers:
    - [7.924572621800325, 0.0]
    - [2.159874133898722, 0.0]
    - [0.0013871055138291132, 0.0]
    - [1.4417068642246855e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.7329198673284206e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [7.924572621800325, 0.0]
  - [2.159874133898722, 0.0]
  - [0.0013871055138291132, 0.0]
  - [1.4417068642246855e-08, 0.0]
  arclength: 1.484138254027292
  newton_iterations: 2
- parameter: 6.223408106596901
  piece: 0
  frequency_hz: 6.2234081066
  initial_state: [0.8446839324006523, -0.4746493106104776, 7.036507651835964, 54.53021107723118]
  metrics:
    stroke_amplitude_deg: 49.34162539234512
    mean_lift_N: 0.008174328145389589
    mean_lift_gf: 0.8335494940055563
    mean_drag_N: 0.006317074716966796
    lift_to_drag: 1.2940052970142122
    lift_coefficient: 1.6446790976299004
    aero_power_W: 0.01513311297702518
    damping_power_W: 0.0003381165289917743
    input_power_W: 0.01547467980209763
    rotation_amplitude_deg: 64.87329658812573
    alpha_midstroke_deg: 28.90436334026576
    flip_phase_deg: -5.551467170035606
    flip_duration: 0.23575000000000002
    floquet_multipliers:
    - [-0.2984521238231317, 0.05512315653927273]
    - [-0.2984521238231317, -0.05512315653927273]
    - [0.00235055530376995, 0.0]
    - [2.2480604070405858e-06, 0.0]
    stable: true
    periodicity_residual: 0.0020716873117261883
  verification: {status: verified, energy_balance_error: 0.00022296397242464212, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [7.014035177529288, 0.0]
  - [2.028338307360673, 0.0]
  - [0.0014445680953128583, 0.0]
  - [1.6586948539013378e-08, 0.0]
  arclength: 1.4901604519234575
  newton_iterations: 2
- parameter: 6.2247631298571005
  piece: 0
  frequency_hz: 6.22476312986
  initial_state: [0.844556909216522, -0.4740653167918488, 7.017671831950696, 54.57003872615448]
  metrics:
    stroke_amplitude_deg: 49.33023656041113
    mean_lift_N: 0.008170711904599023
    mean_lift_gf: 0.8331807400691391
    mean_drag_N: 0.006301533653586871
    lift_to_drag: 1.2966227515024384
    lift_coefficient: 1.6439946990418777
    aero_power_W: 0.015097506987991486
    damping_power_W: 0.00033723879140597
    input_power_W: 0.015441981897324542
    rotation_amplitude_deg: 64.87152404086751
    alpha_midstroke_deg: 28.98457669825366
    flip_phase_deg: -5.552252170424294
    flip_duration: 0.23600000000000002
    floquet_multipliers:
    - [-0.2986252152987422, 0.05560116387010329]
    - [-0.2986252152987422, -0.05560116387010329]
    - [0.0023473765861409383, 0.0]
    - [2.254706102450187e-06, 0.0]
    stable: true
    periodicity_residual: 0.004491702851634776
  verification: {status: verified, energy_balance_error: 0.0004686003373918995, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [2.1528184549782425, 0.0]
  - [0.914795424834093, 0.0]
  - [0.002403638092539769, 0.0]
  - [6.828089808404548e-08, 0.0]
  arclength: 1.4997959685573221
  newton_iterations: 5
- parameter: 6.221465439315616
  piece: 0
  frequency_hz: 6.22146543932
  initial_state: [0.8452840335723385, -0.47353431694830883, 6.9918756108749545, 54.67858829518766]
  metrics:
    stroke_amplitude_deg: 49.34466745900723
    mean_lift_N: 0.008174795290507889
    mean_lift_gf: 0.8335971295506507
    mean_drag_N: 0.006331520113200611
    lift_to_drag: 1.2911267980439998
    lift_coefficient: 1.6455974976078578
    aero_power_W: 0.01516465756224166
    damping_power_W: 0.00033890136997947546
    input_power_W: 0.015501675029095708
    rotation_amplitude_deg: 64.88365551754524
    alpha_midstroke_deg: 28.908532709173677
    flip_phase_deg: -5.546311414860756
    flip_duration: 0.23575000000000002
    floquet_multipliers:
    - [-0.29205388139546523, 0.057093932770267954]
    - [-0.29205388139546523, -0.057093932770267954]
    - [0.002587145107400196, 0.0]
    - [2.1466578887553012e-06, 0.0]
    stable: true
    periodicity_residual: 0.006420044677570605
  verification: {status: verified, energy_balance_error: -0.00012152900392317528, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-2.942729522418621, 0.0]
  - [-0.6971603660225131, 0.0]
  - [-0.00021834899901132233, 0.0]
  - [-6.42178477327033e-07, 0.0]
  arclength: 1.5060590543693342
  newton_iterations: 9
- parameter: 6.22226013706795
  piece: 0
  frequency_hz: 6.22226013707
  initial_state: [0.8454020555563689, -0.4735669752748722, 6.9890317876939285, 54.69597089671864]
  metrics:
    stroke_amplitude_deg: 49.349738887800086
    mean_lift_N: 0.008176822136414309
    mean_lift_gf: 0.8338038103138492
    mean_drag_N: 0.0063296347013696
    lift_to_drag: 1.2918316020109368
    lift_coefficient: 1.6452468806839031
    aero_power_W: 0.015162680834810153
    damping_power_W: 0.00033890150453123137
    input_power_W: 0.015500705985728084
    rotation_amplitude_deg: 64.88432476005212
    alpha_midstroke_deg: 28.90154666064052
    flip_phase_deg: -5.550351960217613
    flip_duration: 0.23575000000000002
    floquet_multipliers:
    - [-0.29366791883657006, 0.05672144388586034]
    - [-0.29366791883657006, -0.05672144388586034]
    - [0.0025260985085405166, 0.0]
    - [2.173433293920924e-06, 0.0]
    stable: true
    periodicity_residual: 0.007084862603420814
  verification: {status: verified, energy_balance_error: -5.653636770524148e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-1.9991177720713338, 0.6794831533096047]
  - [-1.9991177720713338, -0.6794831533096047]
  - [0.00035143242649220043, 0.0]
  - [1.8606695035274615e-07, 0.0]
  arclength: 1.5079379801129378
  newton_iterations: 4
- parameter: 6.2453472240078565
  piece: 1
  frequency_hz: 6.24534722401
  initial_state: [0.8508259593122468, -0.48567379910243613, 7.229035214019164, 54.5521533617186]
  metrics:
    stroke_amplitude_deg: 49.72672446614498
    mean_lift_N: 0.008315180859757715
    mean_lift_gf: 0.847912473653869
    mean_drag_N: 0.006414810691542167
    lift_to_drag: 1.2962472720701108
    lift_coefficient: 1.6356538011868196
    aero_power_W: 0.015476396945226751
    damping_power_W: 0.0003495076187036994
    input_power_W: 0.0158246528984867
    rotation_amplitude_deg: 64.89406358310501
    alpha_midstroke_deg: 27.97883072221913
    flip_phase_deg: -5.738541605164298
    flip_duration: 0.23250000000000004
    floquet_multipliers:
    - [-0.3561050496584237, 0.036661252422875226]
    - [-0.3561050496584237, -0.036661252422875226]
    - [0.0009175189578678731, 0.0]
    - [3.6949623300766846e-06, 0.0]
    stable: true
    periodicity_residual: 0.000548583945413793
  verification: {status: verified, energy_balance_error: -7.909591772911956e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.45244623073027995, 0.02229165452550153]
  - [-0.45244623073027995, -0.02229165452550153]
  - [0.0003267996266122623, 0.0]
  - [5.451122266103743e-06, 0.0]
  arclength: 0.0
  newton_iterations: 1
- parameter: 6.249103939511282
  piece: 1
  frequency_hz: 6.24910393951
  initial_state: [0.8514659291154172, -0.4864683519457329, 7.2351655471255345, 54.59179563474485]
  metrics:
    stroke_amplitude_deg: 49.76322782458682
    mean_lift_N: 0.008329194418572066
    mean_lift_gf: 0.8493414589663204
    mean_drag_N: 0.006413175277559041
    lift_to_drag: 1.2987629462923853
    lift_coefficient: 1.6340411497988372
    aero_power_W: 0.015486350069961047
    damping_power_W: 0.00035002223002241845
    input_power_W: 0.015838908577755058
    rotation_amplitude_deg: 64.89469709432534
    alpha_midstroke_deg: 27.924083498186036
    flip_phase_deg: -5.761067232076837
    flip_duration: 0.232
    floquet_multipliers:
    - [-0.4111471261704934, 0.020483430636429174]
    - [-0.4111471261704934, -0.020483430636429174]
    - [0.0004492905203109237, 0.0]
    - [4.997799884215002e-06, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00016012957958193343, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.4111471261704934, 0.020483430636429174]
  - [-0.4111471261704934, -0.020483430636429174]
  - [0.0004492905203109237, 0.0]
  - [4.997799884215002e-06, 0.0]
  arclength: 0.0125
  newton_iterations: 4
- parameter: 6.25145188090003
  piece: 1
  frequency_hz: 6.2514518809
  initial_state: [0.8520443208884194, -0.4874222798083059, 7.2501908321894915, 54.60132811942498]
  metrics:
    stroke_amplitude_deg: 49.79868920856571
    mean_lift_N: 0.008342206846795756
    mean_lift_gf: 0.8506683573693112
    mean_drag_N: 0.006419849625857315
    lift_to_drag: 1.2994396026342638
    lift_coefficient: 1.6330365946928038
    aero_power_W: 0.015513312904864273
    damping_power_W: 0.00035097231159788775
    input_power_W: 0.01586707348239533
    rotation_amplitude_deg: 64.89611804432683
    alpha_midstroke_deg: 27.859200518688894
    flip_phase_deg: -5.779199953356836
    flip_duration: 0.23175
    floquet_multipliers:
    - [-0.3652900221638652, 0.035485992240742725]
    - [-0.3652900221638652, -0.035485992240742725]
    - [0.0007795377980743453, 0.0]
    - [4.0585985964556935e-06, 0.0]
    stable: true
    periodicity_residual: 0.0012211248225781415
  verification: {status: verified, energy_balance_error: 0.00017572654064175062, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.4043679758000618, 0.021008615034895047]
  - [-0.4043679758000618, -0.021008615034895047]
  - [0.0004760265178827547, 0.0]
  - [4.660915696450298e-06, 0.0]
  arclength: 0.02875
  newton_iterations: 5
- parameter: 6.2620143809000295
  piece: 1
  frequency_hz: 6.2620143809
  initial_state: [0.8548881788130286, -0.49232500580280797, 7.332843110870925, 54.6226122345501]
  metrics:
    stroke_amplitude_deg: 49.97533055290506
    mean_lift_N: 0.008406393109031294
    mean_lift_gf: 0.8572135345945143
    mean_drag_N: 0.006460093032783619
    lift_to_drag: 1.3012805026755203
    lift_coefficient: 1.6284813687870563
    aero_power_W: 0.01566315983613327
    damping_power_W: 0.000356157023423369
    input_power_W: 0.01601970522822464
    rotation_amplitude_deg: 64.89987857675969
    alpha_midstroke_deg: 27.455874342622334
    flip_phase_deg: -5.866160012899437
    flip_duration: 0.2305
    floquet_multipliers:
    - [-0.3821828599605408, 0.033070928064316496]
    - [-0.3821828599605408, -0.033070928064316496]
    - [0.0005666420144618291, 0.0]
    - [4.8764263051035155e-06, 0.0]
    stable: true
    periodicity_residual: 0.00016776038826810095
  verification: {status: verified, energy_balance_error: 2.424318440743314e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-1.9154740804956312, 0.22633485202407236]
  - [-1.9154740804956312, -0.22633485202407236]
  - [0.00016127807495081367, 0.0]
  - [5.650373228040034e-07, 0.0]
  arclength: 0.0393125
  newton_iterations: 5
- parameter: 6.265404652206242
  piece: 1
  frequency_hz: 6.26540465221
  initial_state: [0.8555411669046707, -0.49321846461818036, 7.342712971324773, 54.652332367926576]
  metrics:
    stroke_amplitude_deg: 50.013517998105485
    mean_lift_N: 0.008420773950450974
    mean_lift_gf: 0.8586799723097056
    mean_drag_N: 0.006461512628890789
    lift_to_drag: 1.3032202262980828
    lift_coefficient: 1.627014866776682
    aero_power_W: 0.015680085536355977
    damping_power_W: 0.0003568631076478013
    input_power_W: 0.016040056668101547
    rotation_amplitude_deg: 64.89861347677689
    alpha_midstroke_deg: 27.395482251339413
    flip_phase_deg: -5.887981987704166
    flip_duration: 0.23025000000000004
    floquet_multipliers:
    - [-0.3861136209598637, 0.033201216207071345]
    - [-0.3861136209598637, -0.033201216207071345]
    - [0.000525225141094145, 0.0]
    - [5.104738804855354e-06, 0.0]
    stable: true
    periodicity_residual: 0.00123826142445692
  verification: {status: verified, energy_balance_error: 0.00019376640382758007, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.017862676754494693, 0.06928152017345277]
  - [-0.017862676754494693, -0.06928152017345277]
  - [0.07043522488742152, 0.0]
  - [9.519489776759591e-07, 0.0]
  arclength: 0.05304375
  newton_iterations: 5
- parameter: 6.268167371375778
  piece: 1
  frequency_hz: 6.26816737138
  initial_state: [0.8561742191056424, -0.4942046356245332, 7.357081986915434, 54.66774350670721]
  metrics:
    stroke_amplitude_deg: 50.05179409573667
    mean_lift_N: 0.008434863127760409
    mean_lift_gf: 0.8601166685627007
    mean_drag_N: 0.00646700945537105
    lift_to_drag: 1.3042911388903253
    lift_coefficient: 1.6258113215403207
    aero_power_W: 0.015705788661411844
    damping_power_W: 0.0003578091174230518
    input_power_W: 0.016067552232163974
    rotation_amplitude_deg: 64.90041575690066
    alpha_midstroke_deg: 27.305145041381504
    flip_phase_deg: -5.908060134074185
    flip_duration: 0.22975
    floquet_multipliers:
    - [-0.38953777027476805, 0.0331963815852274]
    - [-0.38953777027476805, -0.0331963815852274]
    - [0.0004906972067718939, 0.0]
    - [5.3166865162385135e-06, 0.0]
    stable: true
    periodicity_residual: 0.0015508800689062504
  verification: {status: verified, energy_balance_error: 0.00024611423519525414, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.4192748530912402, 0.0]
  - [0.3996749093149626, 0.0]
  - [0.004503064883031343, 0.0]
  - [4.3132717982782443e-07, 0.0]
  arclength: 0.07089437500000001
  newton_iterations: 5
- parameter: 6.314578996375778
  piece: 1
  frequency_hz: 6.31457899638
  initial_state: [0.862442828743706, -0.525494759943916, 7.890313779626147, 53.528743509729196]
  metrics:
    stroke_amplitude_deg: 50.53496299896299
    mean_lift_N: 0.008721550658317426
    mean_lift_gf: 0.8893506608594604
    mean_drag_N: 0.006689030904601427
    lift_to_drag: 1.303858628058934
    lift_coefficient: 1.6249259459829186
    aero_power_W: 0.016554246076316965
    damping_power_W: 0.00037166068581510095
    input_power_W: 0.01693085544563969
    rotation_amplitude_deg: 64.908481560154
    alpha_midstroke_deg: 25.859781450048303
    flip_phase_deg: -6.411652953751343
    flip_duration: 0.23675000000000002
    floquet_multipliers:
    - [-0.1516167545045757, 0.06836073180280584]
    - [-0.1516167545045757, -0.06836073180280584]
    - [0.011821853683763053, 0.0]
    - [1.0451341990891786e-06, 0.0]
    stable: true
    periodicity_residual: 0.0037057576723796837
  verification: {status: verified, energy_balance_error: 0.0002922878600855736, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.31483070613373165, 1.2338679083729063]
  - [-0.31483070613373165, -1.2338679083729063]
  - [-4.4745536249210176e-07, 1.1873733249142336e-05]
  - [-4.4745536249210176e-07, -1.1873733249142336e-05]
  arclength: 0.11730600000000002
  newton_iterations: 8
- parameter: 6.315818801419937
  piece: 1
  frequency_hz: 6.31581880142
  initial_state: [0.8626131644436706, -0.5250752720729057, 7.87848604352185, 53.57154027382914]
  metrics:
    stroke_amplitude_deg: 50.54100567331519
    mean_lift_N: 0.008722276552032027
    mean_lift_gf: 0.889424681418428
    mean_drag_N: 0.006680377611790065
    lift_to_drag: 1.3056562156962888
    lift_coefficient: 1.6240348386094352
    aero_power_W: 0.01653424300573441
    damping_power_W: 0.0003713124510242612
    input_power_W: 0.016914212105404235
    rotation_amplitude_deg: 64.91135978547723
    alpha_midstroke_deg: 25.869427339500874
    flip_phase_deg: -6.412038629376647
    flip_duration: 0.23675000000000002
    floquet_multipliers:
    - [-1.0060553953045868, 1.5977107125096652]
    - [-1.0060553953045868, -1.5977107125096652]
    - [0.00011379917959217345, 0.0]
    - [5.701987111954712e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.000511797333013121, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [-1.0060553953045868, 1.5977107125096652]
  - [-1.0060553953045868, -1.5977107125096652]
  - [0.00011379917959217345, 0.0]
  - [5.701987111954712e-07, 0.0]
  arclength: 0.12426774375000002
  newton_iterations: 4
- parameter: 6.316740947559318
  piece: 1
  frequency_hz: 6.31674094756
  initial_state: [0.8627435620052057, -0.5249835172754976, 7.873944331753695, 53.59450961349382]
  metrics:
    stroke_amplitude_deg: 50.54685323749232
    mean_lift_N: 0.008723979911428897
    mean_lift_gf: 0.8895983757377797
    mean_drag_N: 0.006676235436413485
    lift_to_drag: 1.3067214292423865
    lift_coefficient: 1.6235020698514953
    aero_power_W: 0.016526101613127606
    damping_power_W: 0.0003711851522606537
    input_power_W: 0.016908128088287677
    rotation_amplitude_deg: 64.91250295385112
    alpha_midstroke_deg: 25.892396394622285
    flip_phase_deg: -6.414526840424977
    flip_duration: 0.23650000000000002
    floquet_multipliers:
    - [-0.15665250090662708, 0.0642846745116823]
    - [-0.15665250090662708, -0.0642846745116823]
    - [0.010935011298974454, 0.0]
    - [1.0910552557777607e-06, 0.0]
    stable: true
    periodicity_residual: 0.007677924865074793
  verification: {status: verified, energy_balance_error: 0.0006411900148146934, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.938752112293113, 0.8099216229154389]
  - [-0.938752112293113, -0.8099216229154389]
  - [3.163945023552479e-05, 0.0]
  - [4.797631697912378e-06, 0.0]
  arclength: 0.12879287718750002
  newton_iterations: 4
- parameter: 6.318223618847665
  piece: 1
  frequency_hz: 6.31822361885
  initial_state: [0.8629816879101659, -0.5260781087558943, 7.890767350519751, 53.58245364780071]
  metrics:
    stroke_amplitude_deg: 50.56433893826965
    mean_lift_N: 0.00873337173830667
    mean_lift_gf: 0.8905560755514543
    mean_drag_N: 0.006682530874816675
    lift_to_drag: 1.3068958306228935
    lift_coefficient: 1.6233638275844522
    aero_power_W: 0.016550970919335457
    damping_power_W: 0.0003717163545614608
    input_power_W: 0.016933997715939057
    rotation_amplitude_deg: 64.91300998691698
    alpha_midstroke_deg: 25.8336783174019
    flip_phase_deg: -6.430830650641931
    flip_duration: 0.23650000000000002
    floquet_multipliers:
    - [-0.16277143937928323, 0.0595973885914837]
    - [-0.16277143937928323, -0.0595973885914837]
    - [0.009852437297769662, 0.0]
    - [1.1501979676116842e-06, 0.0]
    stable: true
    periodicity_residual: 0.008037206447482568
  verification: {status: verified, energy_balance_error: 0.0006679132849707404, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [2.1693162242110953, 0.0]
  - [0.12472758878719345, 0.0]
  - [0.002648101512776977, 0.0]
  - [3.184702165872651e-07, 0.0]
  arclength: 0.13467555065625
  newton_iterations: 6
- parameter: 6.319773051562996
  piece: 1
  frequency_hz: 6.31977305156
  initial_state: [0.863117701381926, -0.5275833739562216, 7.915686181395702, 53.5359175176523]
  metrics:
    stroke_amplitude_deg: 50.578463735736314
    mean_lift_N: 0.00874435669886377
    mean_lift_gf: 0.8916762297893542
    mean_drag_N: 0.0066924301297923115
    lift_to_drag: 1.3066041078168324
    lift_coefficient: 1.6237015408020266
    aero_power_W: 0.01658774642260027
    damping_power_W: 0.00037224670223558827
    input_power_W: 0.016971120037203715
    rotation_amplitude_deg: 64.91322891056605
    alpha_midstroke_deg: 25.795028188683055
    flip_phase_deg: -6.4517612816303025
    flip_duration: 0.23700000000000004
    floquet_multipliers:
    - [4.630146222066665, 0.0]
    - [0.0206121227907162, 0.0]
    - [0.006542284976784381, 0.0]
    - [3.5906637049290415e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.000655638068876034, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [4.630146222066665, 0.0]
  - [0.0206121227907162, 0.0]
  - [0.006542284976784381, 0.0]
  - [3.5906637049290415e-07, 0.0]
  arclength: 0.140558224125
  newton_iterations: 4
- parameter: 6.320703413770178
  piece: 1
  frequency_hz: 6.32070341377
  initial_state: [0.86333243304081, -0.5296318870452638, 7.952973417561798, 53.48043850169959]
  metrics:
    stroke_amplitude_deg: 50.60022201650497
    mean_lift_N: 0.00875789206575936
    mean_lift_gf: 0.8930564530965579
    mean_drag_N: 0.006710871959579502
    lift_to_drag: 1.3050304220538462
    lift_coefficient: 1.6243383206746451
    aero_power_W: 0.01664580026600703
    damping_power_W: 0.0003734797131171746
    input_power_W: 0.017027092515456154
    rotation_amplitude_deg: 64.91255695304648
    alpha_midstroke_deg: 25.683693853256884
    flip_phase_deg: -6.474992317130002
    flip_duration: 0.23700000000000004
    floquet_multipliers:
    - [10.56963113421314, 0.0]
    - [0.34291150552905286, 0.0]
    - [0.0009232375472170589, 0.0]
    - [6.617596651018367e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00045882973413438404, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [10.56963113421314, 0.0]
  - [0.34291150552905286, 0.0]
  - [0.0009232375472170589, 0.0]
  - [6.617596651018367e-08, 0.0]
  arclength: 0.148205699634375
  newton_iterations: 6
- parameter: 6.321059865425323
  piece: 1
  frequency_hz: 6.32105986543
  initial_state: [0.8633919892657351, -0.5303112961990626, 7.965223189514419, 53.460598259525]
  metrics:
    stroke_amplitude_deg: 50.60679002508395
    mean_lift_N: 0.008762370846286246
    mean_lift_gf: 0.8935131616083215
    mean_drag_N: 0.006716724357520759
    lift_to_drag: 1.304560136739118
    lift_coefficient: 1.6245639506568557
    aero_power_W: 0.016664662880382944
    damping_power_W: 0.0003738501745755584
    input_power_W: 0.017045350305940885
    rotation_amplitude_deg: 64.9123656992547
    alpha_midstroke_deg: 25.663041475144052
    flip_phase_deg: -6.482887035626838
    flip_duration: 0.23700000000000004
    floquet_multipliers:
    - [13.338933759431116, 0.0]
    - [0.22802946006214875, 0.0]
    - [0.0012520420366776252, 0.0]
    - [5.6235348417444285e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00040112117731011125, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [13.338933759431116, 0.0]
  - [0.22802946006214875, 0.0]
  - [0.0012520420366776252, 0.0]
  - [5.6235348417444285e-08, 0.0]
  arclength: 0.1520294373890625
  newton_iterations: 4
- parameter: 6.322676405196752
  piece: 1
  frequency_hz: 6.3226764052
  initial_state: [0.8635094389877261, -0.5317277570534465, 7.988282800523253, 53.41723194149938]
  metrics:
    stroke_amplitude_deg: 50.6194481418293
    mean_lift_N: 0.00877288440852891
    mean_lift_gf: 0.8945852465958212
    mean_drag_N: 0.0067252548202821425
    lift_to_drag: 1.304468699397306
    lift_coefficient: 1.6248686355954614
    aero_power_W: 0.016698098335614253
    damping_power_W: 0.00037428101706165885
    input_power_W: 0.01707940994170401
    rotation_amplitude_deg: 64.91272972019588
    alpha_midstroke_deg: 25.62952191115212
    flip_phase_deg: -6.502942805479768
    flip_duration: 0.2375
    floquet_multipliers:
    - [21.166469680363164, 0.0]
    - [0.017321440471232432, 0.0]
    - [0.003886232097947836, 0.0]
    - [1.4538315221516182e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00041164121313881364, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [21.166469680363164, 0.0]
  - [0.017321440471232432, 0.0]
  - [0.003886232097947836, 0.0]
  - [1.4538315221516182e-07, 0.0]
  arclength: 0.15700029647015623
  newton_iterations: 3
- parameter: 6.322674616548675
  piece: 1
  frequency_hz: 6.32267461655
  initial_state: [0.8636602563881042, -0.5334280376082963, 8.02183612793115, 53.36856035133241]
  metrics:
    stroke_amplitude_deg: 50.63677223101318
    mean_lift_N: 0.008782924905632204
    mean_lift_gf: 0.8956090923640798
    mean_drag_N: 0.006743842451631727
    lift_to_drag: 1.3023621130868952
    lift_coefficient: 1.6256163073451946
    aero_power_W: 0.016752108192530334
    damping_power_W: 0.00037557873111634195
    input_power_W: 0.017129709936067036
    rotation_amplitude_deg: 64.9113050684948
    alpha_midstroke_deg: 25.524104871071142
    flip_phase_deg: -6.5186919951118645
    flip_duration: 0.2375
    floquet_multipliers:
    - [17.139554935809777, 0.0]
    - [0.21180478859132246, 0.0]
    - [0.001305772400299613, 0.0]
    - [4.3752774124195765e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00011809963087006045, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [17.139554935809777, 0.0]
  - [0.21180478859132246, 0.0]
  - [0.001305772400299613, 0.0]
  - [4.3752774124195765e-08, 0.0]
  arclength: 0.16346241327557812
  newton_iterations: 6
- parameter: 6.322991349340789
  piece: 1
  frequency_hz: 6.32299134934
  initial_state: [0.8637513798473132, -0.5344952751088067, 8.04199648880765, 53.33760904148546]
  metrics:
    stroke_amplitude_deg: 50.64724342630377
    mean_lift_N: 0.008789653168264033
    mean_lift_gf: 0.8962951842131648
    mean_drag_N: 0.00675414829442626
    lift_to_drag: 1.301371066358957
    lift_coefficient: 1.6260260850810675
    aero_power_W: 0.016783855837821906
    damping_power_W: 0.00037627110508614537
    input_power_W: 0.01715978191553292
    rotation_amplitude_deg: 64.91057780408485
    alpha_midstroke_deg: 25.467323400827933
    flip_phase_deg: -6.529826400225493
    flip_duration: 0.2375
    floquet_multipliers:
    - [-0.18764283880623872, 0.040151599886462525]
    - [-0.18764283880623872, -0.040151599886462525]
    - [0.006106264545019882, 0.0]
    - [1.4641648103753204e-06, 0.0]
    stable: true
    periodicity_residual: 0.0006588704949212484
  verification: {status: verified, energy_balance_error: -2.0106745926630647e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [13.288663785439066, 0.0]
  - [0.4382436703461149, 0.0]
  - [0.0010170576357217019, 0.0]
  - [3.3208934537005186e-08, 0.0]
  arclength: 0.169924530081
  newton_iterations: 5
- parameter: 6.356594356728983
  piece: 1
  frequency_hz: 6.35659435673
  initial_state: [0.8699409013094378, -0.5585634541497916, 8.43328178590453, 53.240776969302075]
  metrics:
    stroke_amplitude_deg: 51.09085956597444
    mean_lift_N: 0.009013632836238515
    mean_lift_gf: 0.919134754094264
    mean_drag_N: 0.006901004700138903
    lift_to_drag: 1.3061334150456512
    lift_coefficient: 1.6213509102704151
    aero_power_W: 0.017370216767235585
    damping_power_W: 0.00039057247384591715
    input_power_W: 0.017763353836663245
    rotation_amplitude_deg: 64.926965665276
    alpha_midstroke_deg: 25.253048789765185
    flip_phase_deg: -6.8600176455070425
    flip_duration: 0.2335
    floquet_multipliers:
    - [-0.2560811220212105, 0.022770406954519318]
    - [-0.2560811220212105, -0.022770406954519318]
    - [0.0010853460774050037, 0.0]
    - [4.072177027975313e-06, 0.0]
    stable: true
    periodicity_residual: 0.0024414863552932823
  verification: {status: verified, energy_balance_error: 0.00014437564017046007, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [22.598491547799064, 0.0]
  - [4.670122402148811, 0.0]
  - [2.8021847973812917e-06, 0.0]
  - [4.6231487854940984e-07, 0.0]
  arclength: 0.20352753746919378
  newton_iterations: 6
- parameter: 6.358427603241594
  piece: 1
  frequency_hz: 6.35842760324
  initial_state: [0.8699305789965283, -0.5586366101532731, 8.427814979590714, 53.24949796445042]
  metrics:
    stroke_amplitude_deg: 51.08874735991668
    mean_lift_N: 0.009016083057092545
    mean_lift_gf: 0.9193846070872872
    mean_drag_N: 0.006892458916115479
    lift_to_drag: 1.308108349548773
    lift_coefficient: 1.6209906306011628
    aero_power_W: 0.01735522323184079
    damping_power_W: 0.000389798940058703
    input_power_W: 0.017753299897488833
    rotation_amplitude_deg: 64.92425972746248
    alpha_midstroke_deg: 25.242960970799505
    flip_phase_deg: -6.867986740155435
    flip_duration: 0.234
    floquet_multipliers:
    - [-0.25757322344337186, 0.024699558554860626]
    - [-0.25757322344337186, -0.024699558554860626]
    - [0.001036012380802514, 0.0]
    - [4.21156234710361e-06, 0.0]
    stable: true
    periodicity_residual: 0.003949749439296718
  verification: {status: verified, energy_balance_error: 0.00046626405440896044, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [10.83288700390645, 0.0]
  - [8.475410564564415, 0.0]
  - [1.837124933394995e-05, 0.0]
  - [8.901274969225891e-08, 0.0]
  arclength: 0.21192828931624222
  newton_iterations: 4
- parameter: 6.380269558043921
  piece: 1
  frequency_hz: 6.38026955804
  initial_state: [0.8747505115531643, -0.5756220572685198, 8.73128414631894, 53.21735982284916]
  metrics:
    stroke_amplitude_deg: 51.43513526554794
    mean_lift_N: 0.009182576742770312
    mean_lift_gf: 0.9363622381516942
    mean_drag_N: 0.007015093948934049
    lift_to_drag: 1.308974164795842
    lift_coefficient: 1.617630438158538
    aero_power_W: 0.0178238011638194
    damping_power_W: 0.00040231187352789886
    input_power_W: 0.018224102526976073
    rotation_amplitude_deg: 64.92510125612196
    alpha_midstroke_deg: 25.21613681446925
    flip_phase_deg: -7.073273354928041
    flip_duration: 0.22800000000000004
    floquet_multipliers:
    - [-0.2847453462573156, 0.05311405819896618]
    - [-0.2847453462573156, -0.05311405819896618]
    - [0.0003820734107626148, 0.0]
    - [8.314199344815014e-06, 0.0]
    stable: true
    periodicity_residual: 0.0005579327897004089
  verification: {status: verified, energy_balance_error: -0.00011032150243059764, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [103.62886490852051, 0.0]
  - [3.916257334007555, 0.0]
  - [0.0001606263399173122, 0.0]
  - [2.1984369927264234e-09, 0.0]
  arclength: 0.23377024411856817
  newton_iterations: 5
- parameter: 6.381359427503579
  piece: 1
  frequency_hz: 6.3813594275
  initial_state: [0.8747876561211806, -0.5759174796122395, 8.733539051096914, 53.21984278333296]
  metrics:
    stroke_amplitude_deg: 51.437774180861695
    mean_lift_N: 0.009185879468648845
    mean_lift_gf: 0.9366990224642303
    mean_drag_N: 0.007012972201482124
    lift_to_drag: 1.3098411350764372
    lift_coefficient: 1.6174935785385345
    aero_power_W: 0.017823660225740567
    damping_power_W: 0.0004020966559791283
    input_power_W: 0.018226349769778806
    rotation_amplitude_deg: 64.9234543499305
    alpha_midstroke_deg: 25.21249488122038
    flip_phase_deg: -7.079526382740547
    flip_duration: 0.22800000000000004
    floquet_multipliers:
    - [144.76078490132977, 0.0]
    - [3.7273043645871398, 0.0]
    - [0.00011024324989461209, 0.0]
    - [2.4109873631784125e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.252917158947924e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [144.76078490132977, 0.0]
  - [3.7273043645871398, 0.0]
  - [0.00011024324989461209, 0.0]
  - [2.4109873631784125e-09, 0.0]
  arclength: 0.23731956177394614
  newton_iterations: 2
- parameter: 6.383213929413001
  piece: 1
  frequency_hz: 6.38321392941
  initial_state: [0.8748647928890718, -0.576412483939478, 8.737344699141358, 53.225093383579235]
  metrics:
    stroke_amplitude_deg: 51.44300696317748
    mean_lift_N: 0.00919157671232738
    mean_lift_gf: 0.9372799796390592
    mean_drag_N: 0.007009466693172327
    lift_to_drag: 1.3113089932049422
    lift_coefficient: 1.6172274171011645
    aero_power_W: 0.017823701610012302
    damping_power_W: 0.00040176452900971
    input_power_W: 0.018230319341101323
    rotation_amplitude_deg: 64.92086707889877
    alpha_midstroke_deg: 25.205762305535565
    flip_phase_deg: -7.090087954220478
    flip_duration: 0.22800000000000004
    floquet_multipliers:
    - [-0.28673119692672455, 0.0559683167495036]
    - [-0.28673119692672455, -0.0559683167495036]
    - [0.00034923366276062005, 0.0]
    - [8.91068903202346e-06, 0.0]
    stable: true
    periodicity_residual: 0.0013387160772583807
  verification: {status: verified, energy_balance_error: 0.0002662159662979048, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [163.36364106379347, 0.0]
  - [2.6644840311672744, 0.0]
  - [9.231256602679964e-05, 0.0]
  - [3.5027146692679e-09, 0.0]
  arclength: 0.2429984700225509
  newton_iterations: 2
- parameter: 6.38479868078082
  piece: 1
  frequency_hz: 6.38479868078
  initial_state: [0.8749420129433225, -0.5768782340889242, 8.740993213013539, 53.230311590823064]
  metrics:
    stroke_amplitude_deg: 51.44865138540466
    mean_lift_N: 0.009196927975776967
    mean_lift_gf: 0.9378256566490052
    mean_drag_N: 0.007007340134618781
    lift_to_drag: 1.3124706092602576
    lift_coefficient: 1.6170109099474521
    aero_power_W: 0.017826364269029837
    damping_power_W: 0.0004015630416245773
    input_power_W: 0.018236012004156983
    rotation_amplitude_deg: 64.91891410865504
    alpha_midstroke_deg: 25.19738700154885
    flip_phase_deg: -7.099570940737589
    flip_duration: 0.22800000000000004
    floquet_multipliers:
    - [-0.2877988744240494, 0.057497316367436685]
    - [-0.2877988744240494, -0.057497316367436685]
    - [0.0003324214520895882, 0.0]
    - [9.257542864860449e-06, 0.0]
    stable: true
    periodicity_residual: 0.002307289244533578
  verification: {status: verified, energy_balance_error: 0.00044333670655215214, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [117.96383302489636, 0.0]
  - [0.9697046694545273, 0.0]
  - [0.00016782227054611216, 0.0]
  - [7.010649972974186e-09, 0.0]
  arclength: 0.24754159662143468
  newton_iterations: 7
- parameter: 6.387524556740151
  piece: 1
  frequency_hz: 6.38752455674
  initial_state: [0.8761079314754573, -0.5759135180137471, 8.700401165398391, 53.436858960927054]
  metrics:
    stroke_amplitude_deg: 51.51388468498528
    mean_lift_N: 0.009209580978273516
    mean_lift_gf: 0.9391159038278634
    mean_drag_N: 0.00700267381243034
    lift_to_drag: 1.315152072616281
    lift_coefficient: 1.6137589860154378
    aero_power_W: 0.017817810735227185
    damping_power_W: 0.00040284127154581364
    input_power_W: 0.018232797127007122
    rotation_amplitude_deg: 64.92636569744224
    alpha_midstroke_deg: 25.21172641060022
    flip_phase_deg: -7.10343820988363
    flip_duration: 0.22637500000000002
    floquet_multipliers:
    - [-0.28869257268759846, 0.05941011788331543]
    - [-0.28869257268759846, -0.05941011788331543]
    - [0.00031925776749386657, 0.0]
    - [9.571379449686199e-06, 0.0]
    stable: true
    periodicity_residual: 0.009131057817536273
  verification: {status: verified, energy_balance_error: 0.000666113934659758, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-76.35896420599326, 0.0]
  - [19.274507140500155, 0.0]
  - [-2.699787393029793e-06, 0.0]
  - [2.8422498533153554e-08, 0.0]
  arclength: 0.250267472580765
  newton_iterations: 7
- parameter: 6.388016917707514
  piece: 1
  frequency_hz: 6.38801691771
  initial_state: [0.8761214100386796, -0.5759643096322623, 8.698507735868551, 53.44435896899459]
  metrics:
    stroke_amplitude_deg: 51.51488399967355
    mean_lift_N: 0.00921080073442023
    mean_lift_gf: 0.9392402843397316
    mean_drag_N: 0.007001192943387485
    lift_to_drag: 1.3156044703952465
    lift_coefficient: 1.6136613252765557
    aero_power_W: 0.01781615321325481
    damping_power_W: 0.000402717052954291
    input_power_W: 0.018232306530847682
    rotation_amplitude_deg: 64.92609909675602
    alpha_midstroke_deg: 25.209634862378
    flip_phase_deg: -7.105870593859082
    flip_duration: 0.2265
    floquet_multipliers:
    - [-76.92115967711122, 0.0]
    - [17.81872414953846, 0.0]
    - [-2.0596900953356683e-06, 0.0]
    - [3.9984948673936544e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0007369481538634169, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [-76.92115967711122, 0.0]
  - [17.81872414953846, 0.0]
  - [-2.0596900953356683e-06, 0.0]
  - [3.9984948673936544e-08, 0.0]
  arclength: 0.25190299815636313
  newton_iterations: 2
- parameter: 6.388800086102454
  piece: 1
  frequency_hz: 6.3888000861
  initial_state: [0.8761434608902541, -0.5760512899582969, 8.695479076704576, 53.45648897240868]
  metrics:
    stroke_amplitude_deg: 51.51656719597454
    mean_lift_N: 0.009212809427569562
    mean_lift_gf: 0.9394451140368588
    mean_drag_N: 0.006998976072128536
    lift_to_drag: 1.3163081760283475
    lift_coefficient: 1.613512109370311
    aero_power_W: 0.01781396055126051
    damping_power_W: 0.0004025305807779869
    input_power_W: 0.018231907618596502
    rotation_amplitude_deg: 64.9256857914859
    alpha_midstroke_deg: 25.206057826013947
    flip_phase_deg: -7.109830257354002
    flip_duration: 0.2265
    floquet_multipliers:
    - [-73.4887243516834, 0.0]
    - [15.399818083534615, 0.0]
    - [-1.2049263978872681e-06, 0.0]
    - [8.25631892832917e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0008455772638010246, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [-73.4887243516834, 0.0]
  - [15.399818083534615, 0.0]
  - [-1.2049263978872681e-06, 0.0]
  - [8.25631892832917e-08, 0.0]
  arclength: 0.2545198390773202
  newton_iterations: 2
- parameter: 6.390014950701707
  piece: 1
  frequency_hz: 6.3900149507
  initial_state: [0.8761796384443185, -0.5762112106948309, 8.690563960405683, 53.47655571689255]
  metrics:
    stroke_amplitude_deg: 51.5195464266395
    mean_lift_N: 0.009216227945119082
    mean_lift_gf: 0.9397937058138184
    mean_drag_N: 0.006996137770520805
    lift_to_drag: 1.3173308255810707
    lift_coefficient: 1.6133105301320836
    aero_power_W: 0.01781246200101013
    damping_power_W: 0.00040228522565539644
    input_power_W: 0.018232962738161267
    rotation_amplitude_deg: 64.92513743815078
    alpha_midstroke_deg: 25.1991874327349
    flip_phase_deg: -7.116373611593528
    flip_duration: 0.226625
    floquet_multipliers:
    - [-0.2899304492585988, 0.061545539017804]
    - [-0.2899304492585988, -0.061545539017804]
    - [0.0003006162837490666, 0.0]
    - [1.0049785595296259e-05, 0.0]
    stable: true
    periodicity_residual: 0.011569186535243184
  verification: {status: verified, energy_balance_error: 0.0009990428740149191, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-53.92347505473156, 0.0]
  - [10.672679578983958, 0.0]
  - [1.4610764287238182e-06, 0.0]
  - [-1.321691657993984e-07, 0.0]
  arclength: 0.2587067845508515
  newton_iterations: 3
- parameter: 6.3014518809000295
  piece: 2
  frequency_hz: 6.3014518809
  initial_state: [0.8607733717261532, -0.5174481960258133, 7.7717934448065, 53.65297071704504]
  metrics:
    stroke_amplitude_deg: 50.411741355452655
    mean_lift_N: 0.008649788779919095
    mean_lift_gf: 0.8820329857718073
    mean_drag_N: 0.006651149476174307
    lift_to_drag: 1.3004953220348299
    lift_coefficient: 1.6261980142313999
    aero_power_W: 0.016384004297330307
    damping_power_W: 0.0003687339296651142
    input_power_W: 0.016748937294134583
    rotation_amplitude_deg: 64.91177517829834
    alpha_midstroke_deg: 26.126545180805532
    flip_phase_deg: -6.280670656911974
    flip_duration: 0.23575000000000002
    floquet_multipliers:
    - [-0.06820246711134056, 0.11350306400267364]
    - [-0.06820246711134056, -0.11350306400267364]
    - [0.03160580163345782, 0.0]
    - [6.380401810308045e-07, 0.0]
    stable: true
    periodicity_residual: 0.002983300219920865
  verification: {status: verified, energy_balance_error: -0.0002269357627942697, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.06820246711134056, 0.11350306400267364]
  - [-0.06820246711134056, -0.11350306400267364]
  - [0.03160580163345782, 0.0]
  - [6.380401810308045e-07, 0.0]
  arclength: 0.0
  newton_iterations: 0
- parameter: 6.401451880900029
  piece: 2
  frequency_hz: 6.4014518809
  initial_state: [0.879123853942913, -0.5859658595679625, 8.904043707168709, 53.3638087339836]
  metrics:
    stroke_amplitude_deg: 51.71851741099352
    mean_lift_N: 0.009309892362714805
    mean_lift_gf: 0.9493448183339677
    mean_drag_N: 0.007068003698925196
    lift_to_drag: 1.317188382927774
    lift_coefficient: 1.6114176903869395
    aero_power_W: 0.018084124697037962
    damping_power_W: 0.00040970349770976064
    input_power_W: 0.018503255173457484
    rotation_amplitude_deg: 64.93281026073066
    alpha_midstroke_deg: 25.195128575761434
    flip_phase_deg: -7.218303971893179
    flip_duration: 0.22325
    floquet_multipliers:
    - [-0.3016851442008649, 0.07494322089774368]
    - [-0.3016851442008649, -0.07494322089774368]
    - [0.0001556938365312875, 0.0]
    - [1.643836689913696e-05, 0.0]
    stable: true
    periodicity_residual: 0.004283022233069151
  verification: {status: verified, energy_balance_error: 0.000509476771594451, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.3016851442008649, 0.07494322089774368]
  - [-0.3016851442008649, -0.07494322089774368]
  - [0.0001556938365312875, 0.0]
  - [1.643836689913696e-05, 0.0]
  arclength: 0.09999999999999964
  newton_iterations: 0
- parameter: 6.501451880900029
  piece: 2
  frequency_hz: 6.5014518809
  initial_state: [0.9042750426574594, -0.6419067710951861, 10.054447443076887, 53.62308945215448]
  metrics:
    stroke_amplitude_deg: 53.413977421145624
    mean_lift_N: 0.010043380846932131
    mean_lift_gf: 1.024139828272869
    mean_drag_N: 0.007495460768289466
    lift_to_drag: 1.3399284123294963
    lift_coefficient: 1.5800177307501184
    aero_power_W: 0.019919895502195178
    damping_power_W: 0.00046365619240628725
    input_power_W: 0.02035993962530784
    rotation_amplitude_deg: 64.94723607409487
    alpha_midstroke_deg: 25.21376289076898
    flip_phase_deg: -7.8725451892179725
    flip_duration: 0.20125000000000004
    floquet_multipliers:
    - [-0.35066927784975477, 0.16229081564568318]
    - [-0.35066927784975477, -0.16229081564568318]
    - [-2.0146884233400537e-05, 2.7150541407071145e-05]
    - [-2.0146884233400537e-05, -2.7150541407071145e-05]
    stable: true
    periodicity_residual: 0.006118047007181311
  verification: {status: verified, energy_balance_error: -0.0011597317933238847, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.35066927784975477, 0.16229081564568318]
  - [-0.35066927784975477, -0.16229081564568318]
  - [-2.0146884233400537e-05, 2.7150541407071145e-05]
  - [-2.0146884233400537e-05, -2.7150541407071145e-05]
  arclength: 0.1999999999999993
  newton_iterations: 0
- parameter: 6.701451880900029
  piece: 2
  frequency_hz: 6.7014518809
  initial_state: [0.9391472228039955, -0.7336773771824354, 12.234803086564732, 49.99918809967853]
  metrics:
    stroke_amplitude_deg: 55.971394966264064
    mean_lift_N: 0.011447866239682362
    mean_lift_gf: 1.1673574808606773
    mean_drag_N: 0.00820075400491066
    lift_to_drag: 1.3959528883353058
    lift_coefficient: 1.5437147317191597
    aero_power_W: 0.0235010861847551
    damping_power_W: 0.000524984326939588
    input_power_W: 0.024093011503359223
    rotation_amplitude_deg: 64.94708719263473
    alpha_midstroke_deg: 28.438623728882323
    flip_phase_deg: -9.17543545321509
    flip_duration: 0.19387500000000002
    floquet_multipliers:
    - [-0.2567424046252921, 0.20186920596743926]
    - [-0.2567424046252921, -0.20186920596743926]
    - [-9.225619767818057e-06, 2.8991720529741145e-05]
    - [-9.225619767818057e-06, -2.8991720529741145e-05]
    stable: true
    periodicity_residual: 0.016496542968316496
  verification: {status: verified, energy_balance_error: 0.002778440198528149, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.2567424046252921, 0.20186920596743926]
  - [-0.2567424046252921, -0.20186920596743926]
  - [-9.225619767818057e-06, 2.8991720529741145e-05]
  - [-9.225619767818057e-06, -2.8991720529741145e-05]
  arclength: 0.39999999999999947
  newton_iterations: 0
- parameter: 6.851451880900029
  piece: 2
  frequency_hz: 6.8514518809
  initial_state: [0.9711946116168584, -0.8039428185191546, 14.540250522351998, 46.669973741796866]
  metrics:
    stroke_amplitude_deg: 58.48278894217627
    mean_lift_N: 0.012826297808982801
    mean_lift_gf: 1.307918382830304
    mean_drag_N: 0.00901891241609177
    lift_to_drag: 1.422155712045479
    lift_coefficient: 1.5156276384726677
    aero_power_W: 0.027584145921851155
    damping_power_W: 0.0006001924920410482
    input_power_W: 0.02818434126045021
    rotation_amplitude_deg: 64.97583814687955
    alpha_midstroke_deg: 25.210694174285877
    flip_phase_deg: -9.916528878316402
    flip_duration: 0.18275000000000002
    floquet_multipliers:
    - [-0.19690427612181893, 0.12917519470985653]
    - [-0.19690427612181893, -0.12917519470985653]
    - [0.0005267922410159075, 0.0]
    - [1.9592410917418496e-06, 0.0]
    stable: true
    periodicity_residual: 7.142266331793936e-07
  verification: {status: verified, energy_balance_error: 1.0099785486465665e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.19690427612181893, 0.12917519470985653]
  - [-0.19690427612181893, -0.12917519470985653]
  - [0.0005267922410159075, 0.0]
  - [1.9592410917418496e-06, 0.0]
  arclength: 0.5499999999999998
  newton_iterations: 0
- parameter: 7.00145188090003
  piece: 2
  frequency_hz: 7.0014518809
  initial_state: [1.0033125010104904, -0.9041116100618931, 17.21460893303913, 43.592608521579024]
  metrics:
    stroke_amplitude_deg: 61.1909860792765
    mean_lift_N: 0.014340158410577163
    mean_lift_gf: 1.462289202793733
    mean_drag_N: 0.009803688344418195
    lift_to_drag: 1.4627309545944351
    lift_coefficient: 1.4822293194791678
    aero_power_W: 0.03213328120399305
    damping_power_W: 0.0006867580068369369
    input_power_W: 0.03282003193977415
    rotation_amplitude_deg: 64.97351852850643
    alpha_midstroke_deg: 25.211223609600363
    flip_phase_deg: -11.012969414803882
    flip_duration: 0.16475
    floquet_multipliers:
    - [-0.152382203240285, 0.3267798632001619]
    - [-0.152382203240285, -0.3267798632001619]
    - [1.916590649993934e-06, 0.0]
    - [0.00013567138182554823, 0.0]
    stable: true
    periodicity_residual: 2.3091541994287556e-06
  verification: {status: verified, energy_balance_error: -2.215432286792578e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.152382203240285, 0.3267798632001619]
  - [-0.152382203240285, -0.3267798632001619]
  - [1.916590649993934e-06, 0.0]
  - [0.00013567138182554823, 0.0]
  arclength: 0.7000000000000002
  newton_iterations: 0
- parameter: 7.15145188090003
  piece: 2
  frequency_hz: 7.1514518809
  initial_state: [1.0263453136638467, -0.9637245067971766, 19.969967418438113, 36.90596285934781]
  metrics:
    stroke_amplitude_deg: 63.547217186137566
    mean_lift_N: 0.015963586162105897
    mean_lift_gf: 1.6278327626769484
    mean_drag_N: 0.01069734539136511
    lift_to_drag: 1.4922941700089158
    lift_coefficient: 1.4664306059418348
    aero_power_W: 0.03747161492933311
    damping_power_W: 0.0007534773359956319
    input_power_W: 0.038225077922119516
    rotation_amplitude_deg: 64.96010414858088
    alpha_midstroke_deg: 25.20846375962461
    flip_phase_deg: -11.78864641937366
    flip_duration: 0.16025
    floquet_multipliers:
    - [-0.09826497083561019, 0.3130306815031758]
    - [-0.09826497083561019, -0.3130306815031758]
    - [-4.495725555046894e-06, 1.2864537223182783e-05]
    - [-4.495725555046894e-06, -1.2864537223182783e-05]
    stable: true
    periodicity_residual: 2.0809154430172423e-06
  verification: {status: verified, energy_balance_error: -3.7523034632152216e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.09826497083561019, 0.3130306815031758]
  - [-0.09826497083561019, -0.3130306815031758]
  - [-4.495725555046894e-06, 1.2864537223182783e-05]
  - [-4.495725555046894e-06, -1.2864537223182783e-05]
  arclength: 0.8500000000000005
  newton_iterations: 0
- parameter: 7.30145188090003
  piece: 2
  frequency_hz: 7.3014518809
  initial_state: [1.04775908112513, -1.0170428697447145, 23.038343337687774, 29.955146929123053]
  metrics:
    stroke_amplitude_deg: 66.04516521202943
    mean_lift_N: 0.017767299874065456
    mean_lift_gf: 1.8117603742425248
    mean_drag_N: 0.011666123423121412
    lift_to_drag: 1.5229823335189439
    lift_coefficient: 1.4495509567274938
    aero_power_W: 0.04368213255362518
    damping_power_W: 0.000826477959404332
    input_power_W: 0.04450859325264458
    rotation_amplitude_deg: 64.96326932062071
    alpha_midstroke_deg: 25.222628382335973
    flip_phase_deg: -12.48816779440815
    flip_duration: 0.15425
    floquet_multipliers:
    - [-0.05288962866040877, 0.30357945737308184]
    - [-0.05288962866040877, -0.30357945737308184]
    - [0.0003887903237209884, 0.0]
    - [3.2700097838729327e-07, 0.0]
    stable: true
    periodicity_residual: 1.804999313857265e-06
  verification: {status: verified, energy_balance_error: -3.877989321069601e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.05288962866040877, 0.30357945737308184]
  - [-0.05288962866040877, -0.30357945737308184]
  - [0.0003887903237209884, 0.0]
  - [3.2700097838729327e-07, 0.0]
  arclength: 1.0000000000000009
  newton_iterations: 0
- parameter: 7.451451880900031
  piece: 2
  frequency_hz: 7.4514518809
  initial_state: [1.0654487846459582, -1.0644209855844209, 26.432176614708027, 22.46318477867264]
  metrics:
    stroke_amplitude_deg: 68.61941142629556
    mean_lift_N: 0.019750588414551504
    mean_lift_gf: 2.0139995222172202
    mean_drag_N: 0.012717409088145086
    lift_to_drag: 1.553035549745947
    lift_coefficient: 1.433233102141613
    aero_power_W: 0.050890459604679715
    damping_power_W: 0.000905614482906615
    input_power_W: 0.05179605371882628
    rotation_amplitude_deg: 64.99333842599431
    alpha_midstroke_deg: 25.21143690998536
    flip_phase_deg: -13.169420294431674
    flip_duration: 0.148
    floquet_multipliers:
    - [-0.008482541997598979, 0.2985904607879687]
    - [-0.008482541997598979, -0.2985904607879687]
    - [0.0009479427503416498, 0.0]
    - [8.354866443925751e-08, 0.0]
    stable: true
    periodicity_residual: 1.6589641144746501e-06
  verification: {status: verified, energy_balance_error: -3.9324926494743127e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.008482541997598979, 0.2985904607879687]
  - [-0.008482541997598979, -0.2985904607879687]
  - [0.0009479427503416498, 0.0]
  - [8.354866443925751e-08, 0.0]
  arclength: 1.1500000000000012
  newton_iterations: 0
- parameter: 7.601451880900031
  piece: 2
  frequency_hz: 7.6014518809
  initial_state: [1.0779329889162526, -1.1035129725048702, 30.128186331656956, 14.450367732794554]
  metrics:
    stroke_amplitude_deg: 71.22341626268422
    mean_lift_N: 0.021903737508219754
    mean_lift_gf: 2.233559626194445
    mean_drag_N: 0.013847520626078533
    lift_to_drag: 1.5817804572877285
    lift_coefficient: 1.4177253149551035
    aero_power_W: 0.05916357218296878
    damping_power_W: 0.000990524878096314
    input_power_W: 0.06015407265857112
    rotation_amplitude_deg: 65.01936537522558
    alpha_midstroke_deg: 25.19778643882456
    flip_phase_deg: -13.841900667822362
    flip_duration: 0.14175
    floquet_multipliers:
    - [0.0343864568232739, 0.2915357009551968]
    - [0.0343864568232739, -0.2915357009551968]
    - [0.0012657856112620704, 0.0]
    - [3.807275772635471e-08, 0.0]
    stable: true
    periodicity_residual: 1.8343196830770312e-06
  verification: {status: verified, energy_balance_error: -4.05666530875319e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.0343864568232739, 0.2915357009551968]
  - [0.0343864568232739, -0.2915357009551968]
  - [0.0012657856112620704, 0.0]
  - [3.807275772635471e-08, 0.0]
  arclength: 1.3000000000000016
  newton_iterations: 0
- parameter: 7.7514518809000315
  piece: 2
  frequency_hz: 7.7514518809
  initial_state: [1.0813482019977945, -1.1120395940449241, 33.89302428265464, 10.052753365231466]
  metrics:
    stroke_amplitude_deg: 73.51254369827558
    mean_lift_N: 0.0241573960068726
    mean_lift_gf: 2.4633688371536255
    mean_drag_N: 0.015066823991436442
    lift_to_drag: 1.6033502495683885
    lift_coefficient: 1.4114765846168889
    aero_power_W: 0.0681735929306074
    damping_power_W: 0.0010575835220487284
    input_power_W: 0.06923117655006178
    rotation_amplitude_deg: 65.01657676894062
    alpha_midstroke_deg: 25.149352555175803
    flip_phase_deg: -14.11213863801261
    flip_duration: 0.1405
    floquet_multipliers:
    - [-0.04084485980155858, 0.22473186682233742]
    - [-0.04084485980155858, -0.22473186682233742]
    - [0.0059061685418142764, 0.0]
    - [7.700963609264859e-09, 0.0]
    stable: true
    periodicity_residual: 2.5833550654521616e-08
  verification: {status: verified, energy_balance_error: 1.406962208916354e-09, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.04084485980155858, 0.22473186682233742]
  - [-0.04084485980155858, -0.22473186682233742]
  - [0.0059061685418142764, 0.0]
  - [7.700963609264859e-09, 0.0]
  arclength: 1.450000000000002
  newton_iterations: 0
- parameter: 7.901451880900032
  piece: 2
  frequency_hz: 7.9014518809
  initial_state: [1.0780852949093318, -1.1200246460647658, 37.94550688132002, 4.7939493256087395]
  metrics:
    stroke_amplitude_deg: 75.83355651764754
    mean_lift_N: 0.02654253593271035
    mean_lift_gf: 2.706585422413398
    mean_drag_N: 0.016333353889904742
    lift_to_drag: 1.62505117513652
    lift_coefficient: 1.4025499497981229
    aero_power_W: 0.07829876653279876
    damping_power_W: 0.0011377107763951766
    input_power_W: 0.07943647726221924
    rotation_amplitude_deg: 65.03481349081687
    alpha_midstroke_deg: 25.168352713589513
    flip_phase_deg: -14.626624147915502
    flip_duration: 0.13725
    floquet_multipliers:
    - [0.04420744761240179, 0.23716052470296045]
    - [0.04420744761240179, -0.23716052470296045]
    - [0.003738883108896574, 0.0]
    - [6.71904309277163e-09, 0.0]
    stable: true
    periodicity_residual: 2.6007606486339647e-08
  verification: {status: verified, energy_balance_error: -5.913491599677496e-10, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.04420744761240179, 0.23716052470296045]
  - [0.04420744761240179, -0.23716052470296045]
  - [0.003738883108896574, 0.0]
  - [6.71904309277163e-09, 0.0]
  arclength: 1.6000000000000023
  newton_iterations: 0
- parameter: 8.051451880900032
  piece: 2
  frequency_hz: 8.0514518809
  initial_state: [1.0672734640576114, -1.1253798841468352, 42.211551121842824, 1.2060028274470715]
  metrics:
    stroke_amplitude_deg: 78.12555551189092
    mean_lift_N: 0.029039923432121157
    mean_lift_gf: 2.9612480747371586
    mean_drag_N: 0.017641506322971394
    lift_to_drag: 1.6461135971313081
    lift_coefficient: 1.392430083975476
    aero_power_W: 0.08947035669103087
    damping_power_W: 0.0012266818952859882
    input_power_W: 0.09069703850947147
    rotation_amplitude_deg: 64.99544727289516
    alpha_midstroke_deg: 25.149810815768166
    flip_phase_deg: -15.206431460565327
    flip_duration: 0.132
    floquet_multipliers:
    - [0.08602784898594457, 0.23060069446067957]
    - [0.08602784898594457, -0.23060069446067957]
    - [0.00902052997933518, 0.0]
    - [1.6867030622858292e-09, 0.0]
    stable: true
    periodicity_residual: 6.8571221798502e-08
  verification: {status: verified, energy_balance_error: -8.472756020677861e-10, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.08602784898594457, 0.23060069446067957]
  - [0.08602784898594457, -0.23060069446067957]
  - [0.00902052997933518, 0.0]
  - [1.6867030622858292e-09, 0.0]
  arclength: 1.7500000000000027
  newton_iterations: 0
- parameter: 8.201451880900033
  piece: 2
  frequency_hz: 8.2014518809
  initial_state: [1.047783671435096, -1.1275575665397686, 46.59123468018652, 1.5615942756852443]
  metrics:
    stroke_amplitude_deg: 80.28861923416679
    mean_lift_N: 0.031606990020368236
    mean_lift_gf: 3.223016016720107
    mean_drag_N: 0.018980523306987213
    lift_to_drag: 1.6652328025504386
    lift_coefficient: 1.3829492711168403
    aero_power_W: 0.10151525348404662
    damping_power_W: 0.001318617064863901
    input_power_W: 0.10283386994621045
    rotation_amplitude_deg: 65.04851508442486
    alpha_midstroke_deg: 25.18545740015586
    flip_phase_deg: -15.756283978907643
    flip_duration: 0.12775
    floquet_multipliers:
    - [0.10385367047094021, 0.21922730697604878]
    - [0.10385367047094021, -0.21922730697604878]
    - [0.0003831923039795534, 0.0]
    - [2.6475956789401604e-08, 0.0]
    stable: true
    periodicity_residual: 4.273633357707239e-08
  verification: {status: verified, energy_balance_error: -5.860910141662129e-09, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.10385367047094021, 0.21922730697604878]
  - [0.10385367047094021, -0.21922730697604878]
  - [0.0003831923039795534, 0.0]
  - [2.6475956789401604e-08, 0.0]
  arclength: 1.900000000000003
  newton_iterations: 0
- parameter: 8.351451880900033
  piece: 2
  frequency_hz: 8.3514518809
  initial_state: [1.0186193756896886, -1.1316078789075168, 51.00589339084443, 1.8760538311204293]
  metrics:
    stroke_amplitude_deg: 82.07766428712833
    mean_lift_N: 0.034185876238524746
    mean_lift_gf: 3.4859892255280593
    mean_drag_N: 0.020367436733235916
    lift_to_drag: 1.678457465525825
    lift_coefficient: 1.3803376779963068
    aero_power_W: 0.11381453224640459
    damping_power_W: 0.0013895132582380765
    input_power_W: 0.11520404516072358
    rotation_amplitude_deg: 65.03527025170752
    alpha_midstroke_deg: 25.2015778600121
    flip_phase_deg: -15.867338802472814
    flip_duration: 0.12725
    floquet_multipliers:
    - [0.06756522807508233, 0.20416575201994996]
    - [0.06756522807508233, -0.20416575201994996]
    - [0.006913772736584962, 0.0]
    - [1.2162413924408223e-09, 0.0]
    stable: true
    periodicity_residual: 2.3227499521274788e-07
  verification: {status: verified, energy_balance_error: -2.985303901480753e-09, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.06756522807508233, 0.20416575201994996]
  - [0.06756522807508233, -0.20416575201994996]
  - [0.006913772736584962, 0.0]
  - [1.2162413924408223e-09, 0.0]
  arclength: 2.0500000000000034
  newton_iterations: 0
- parameter: 8.501451880900033
  piece: 2
  frequency_hz: 8.5014518809
  initial_state: [0.9806023383302103, -1.1293747805929095, 55.43969829191868, 4.075870061736433]
  metrics:
    stroke_amplitude_deg: 83.76667913453007
    mean_lift_N: 0.03676442723283162
    mean_lift_gf: 3.748928251016567
    mean_drag_N: 0.021734375136246105
    lift_to_drag: 1.6915336650981105
    lift_coefficient: 1.375344757732075
    aero_power_W: 0.12682348722194242
    damping_power_W: 0.0014717425060410342
    input_power_W: 0.12829522891629436
    rotation_amplitude_deg: 64.99342598672592
    alpha_midstroke_deg: 25.15913638235222
    flip_phase_deg: -16.206073400628142
    flip_duration: 0.125
    floquet_multipliers:
    - [0.10650594785453127, 0.184720773574003]
    - [0.10650594785453127, -0.184720773574003]
    - [0.0012350442669918258, 0.0]
    - [4.85200715923587e-09, 0.0]
    stable: true
    periodicity_residual: 1.7143504617821492e-07
  verification: {status: verified, energy_balance_error: -6.326728635087625e-09, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.10650594785453127, 0.184720773574003]
  - [0.10650594785453127, -0.184720773574003]
  - [0.0012350442669918258, 0.0]
  - [4.85200715923587e-09, 0.0]
  arclength: 2.2000000000000037
  newton_iterations: 0
- parameter: 8.801451880900034
  piece: 2
  frequency_hz: 8.8014518809
  initial_state: [0.8786312100605453, -1.1321447638495659, 64.2940941270802, 1.8098760084598267]
  metrics:
    stroke_amplitude_deg: 86.5514339614021
    mean_lift_N: 0.041796930228949765
    mean_lift_gf: 4.262100740716734
    mean_drag_N: 0.02440630993112578
    lift_to_drag: 1.7125460729991562
    lift_coefficient: 1.3664690023569879
    aero_power_W: 0.15369870394406265
    damping_power_W: 0.0016380134246833952
    input_power_W: 0.15533671626309484
    rotation_amplitude_deg: 65.03585891843251
    alpha_midstroke_deg: 25.148011893145338
    flip_phase_deg: -16.82817852922513
    flip_duration: 0.12150000000000001
    floquet_multipliers:
    - [0.12680329027762466, 0.16037051562740282]
    - [0.12680329027762466, -0.16037051562740282]
    - [0.00012353030382253184, 0.0]
    - [2.987768902911272e-08, 0.0]
    stable: true
    periodicity_residual: 4.89619842252976e-07
  verification: {status: verified, energy_balance_error: -7.117771239321115e-09, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.12680329027762466, 0.16037051562740282]
  - [0.12680329027762466, -0.16037051562740282]
  - [0.00012353030382253184, 0.0]
  - [2.987768902911272e-08, 0.0]
  arclength: 2.5000000000000044
  newton_iterations: 0
- parameter: 9.101451880900035
  piece: 2
  frequency_hz: 9.1014518809
  initial_state: [0.7442302399174167, -1.1301258947974315, 72.67619461460109, -10.371300081205963]
  metrics:
    stroke_amplitude_deg: 88.44376919350347
    mean_lift_N: 0.04640661288932639
    mean_lift_gf: 4.732157555263662
    mean_drag_N: 0.026868289814964374
    lift_to_drag: 1.7271889356902832
    lift_coefficient: 1.3587407571762304
    aero_power_W: 0.1802389588542886
    damping_power_W: 0.001803975758779946
    input_power_W: 0.18204293417565554
    rotation_amplitude_deg: 65.08091055998351
    alpha_midstroke_deg: 25.17930152543175
    flip_phase_deg: -17.480751811460422
    flip_duration: 0.11850000000000002
    floquet_multipliers:
    - [0.1627462118287009, 0.12268238447335414]
    - [0.1627462118287009, -0.12268238447335414]
    - [0.024309960187878465, 0.0]
    - [1.0879550013446642e-10, 0.0]
    stable: true
    periodicity_residual: 1.69371789891104e-07
  verification: {status: verified, energy_balance_error: -2.40280130443869e-09, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.1627462118287009, 0.12268238447335414]
  - [0.1627462118287009, -0.12268238447335414]
  - [0.024309960187878465, 0.0]
  - [1.0879550013446642e-10, 0.0]
  arclength: 2.800000000000005
  newton_iterations: 0
- parameter: 9.401451880900035
  piece: 2
  frequency_hz: 9.4014518809
  initial_state: [0.5832450762837705, -1.1327205120528892, 79.71076111387826, 5.089284847870573]
  metrics:
    stroke_amplitude_deg: 89.37072258968318
    mean_lift_N: 0.05038943369566919
    mean_lift_gf: 5.13829225022502
    mean_drag_N: 0.029048550180768552
    lift_to_drag: 1.734662603885452
    lift_coefficient: 1.3541652186879736
    aero_power_W: 0.20440853357311278
    damping_power_W: 0.001954969171183562
    input_power_W: 0.20636349887684247
    rotation_amplitude_deg: 65.0970532699931
    alpha_midstroke_deg: 25.174993147321178
    flip_phase_deg: -17.887981394007866
    flip_duration: 0.11775000000000001
    floquet_multipliers:
    - [0.17561567135218104, 0.09272284349900617]
    - [0.17561567135218104, -0.09272284349900617]
    - [0.005962625464593426, 0.0]
    - [4.1258631473944875e-10, 0.0]
    stable: true
    periodicity_residual: 4.220074262835499e-06
  verification: {status: verified, energy_balance_error: -1.874097841865407e-08, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.17561567135218104, 0.09272284349900617]
  - [0.17561567135218104, -0.09272284349900617]
  - [0.005962625464593426, 0.0]
  - [4.1258631473944875e-10, 0.0]
  arclength: 3.100000000000006
  newton_iterations: 0
- parameter: 9.701451880900036
  piece: 2
  frequency_hz: 9.7014518809
  initial_state: [0.4008229509027769, -1.1319538028982998, 85.92704877170966, -25.65420796542128]
  metrics:
    stroke_amplitude_deg: 89.34332429402971
    mean_lift_N: 0.0534451191303506
    mean_lift_gf: 5.449885448175533
    mean_drag_N: 0.030770299503134323
    lift_to_drag: 1.7369060422992169
    lift_coefficient: 1.3496555265133208
    aero_power_W: 0.22442777206143513
    damping_power_W: 0.0021006357533943252
    input_power_W: 0.2265284078312927
    rotation_amplitude_deg: 65.0590007289862
    alpha_midstroke_deg: 25.14790615785816
    flip_phase_deg: -18.37948186848246
    flip_duration: 0.11675
    floquet_multipliers:
    - [0.19294938807894468, 0.047269471549266355]
    - [0.19294938807894468, -0.047269471549266355]
    - [0.014407612537959578, 0.0]
    - [1.9604081449206045e-10, 0.0]
    stable: true
    periodicity_residual: 4.548232270983178e-08
  verification: {status: verified, energy_balance_error: 7.267623124943294e-11, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.19294938807894468, 0.047269471549266355]
  - [0.19294938807894468, -0.047269471549266355]
  - [0.014407612537959578, 0.0]
  - [1.9604081449206045e-10, 0.0]
  arclength: 3.4000000000000066
  newton_iterations: 0
- parameter: 10.001451880900037
  piece: 2
  frequency_hz: 10.0014518809
  initial_state: [0.20364187147646728, -1.1288394864620466, 90.01218730126331, -34.43029337639443]
  metrics:
    stroke_amplitude_deg: 88.32281681499481
    mean_lift_N: 0.055294593469370074
    mean_lift_gf: 5.638479345074013
    mean_drag_N: 0.03188560368472085
    lift_to_drag: 1.7341554519749143
    lift_coefficient: 1.3443839484941944
    aero_power_W: 0.23828645606857066
    damping_power_W: 0.002240815337824172
    input_power_W: 0.24052727112058914
    rotation_amplitude_deg: 65.10274433676638
    alpha_midstroke_deg: 25.175112519835782
    flip_phase_deg: -19.0332972864163
    flip_duration: 0.11649999999999999
    floquet_multipliers:
    - [0.26449064406656786, 0.0]
    - [0.15823102372121814, 0.0]
    - [0.053251856051623865, 0.0]
    - [7.659932515600302e-11, 0.0]
    stable: true
    periodicity_residual: 1.0151275715616004e-07
  verification: {status: verified, energy_balance_error: -1.1882465165610503e-09, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.26449064406656786, 0.0]
  - [0.15823102372121814, 0.0]
  - [0.053251856051623865, 0.0]
  - [7.659932515600302e-11, 0.0]
  arclength: 3.7000000000000073
  newton_iterations: 0
- parameter: 10.301451880900037
  piece: 2
  frequency_hz: 10.3014518809
  initial_state: [0.002542406032387042, -1.1200550122057924, 90.7266016096716, 35.30487641422089]
  metrics:
    stroke_amplitude_deg: 86.21120589736903
    mean_lift_N: 0.055850907928137364
    mean_lift_gf: 5.695207632385918
    mean_drag_N: 0.03241678326551428
    lift_to_drag: 1.7229009883763773
    lift_coefficient: 1.343440672447345
    aero_power_W: 0.24382224878274986
    damping_power_W: 0.0023438966146032605
    input_power_W: 0.2461661452410642
    rotation_amplitude_deg: 65.10750715963208
    alpha_midstroke_deg: 25.189696067911232
    flip_phase_deg: -19.334693485791803
    flip_duration: 0.11900000000000001
    floquet_multipliers:
    - [0.31234278826759976, 0.0]
    - [0.13978432704719543, 0.0]
    - [0.028031827754975574, 0.0]
    - [2.6604027573985844e-10, 0.0]
    stable: true
    periodicity_residual: 1.1237934376901531e-07
  verification: {status: verified, energy_balance_error: -6.34892005228944e-10, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.31234278826759976, 0.0]
  - [0.13978432704719543, 0.0]
  - [0.028031827754975574, 0.0]
  - [2.6604027573985844e-10, 0.0]
  arclength: 4.000000000000008
  newton_iterations: 0
- parameter: 10.451451880900038
  piece: 2
  frequency_hz: 10.4514518809
  initial_state: [-0.09744185718128923, -1.1010630189596597, 90.8021045652048, 4.193105486760724]
  metrics:
    stroke_amplitude_deg: 84.7462842329777
    mean_lift_N: 0.055496458378549954
    mean_lift_gf: 5.659063837146218
    mean_drag_N: 0.03235671015156801
    lift_to_drag: 1.7151452702882584
    lift_coefficient: 1.3420949999514102
    aero_power_W: 0.2430642042182802
    damping_power_W: 0.002392564424580632
    input_power_W: 0.24545670480114612
    rotation_amplitude_deg: 65.06696632034135
    alpha_midstroke_deg: 25.19390791890072
    flip_phase_deg: -19.62305273538627
    flip_duration: 0.11950000000000001
    floquet_multipliers:
    - [0.3278388706339074, 0.0]
    - [0.14075978953301657, 0.0]
    - [0.04501728303461553, 0.0]
    - [2.466026443665347e-10, 0.0]
    stable: true
    periodicity_residual: 1.0921478484420796e-06
  verification: {status: verified, energy_balance_error: -2.60093586646346e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.3278388706339074, 0.0]
  - [0.14075978953301657, 0.0]
  - [0.04501728303461553, 0.0]
  - [2.466026443665347e-10, 0.0]
  arclength: 4.150000000000008
  newton_iterations: 0
- parameter: 10.601451880900038
  piece: 2
  frequency_hz: 10.6014518809
  initial_state: [-0.19397592146055256, -1.100834891623915, 90.57249700381146, -49.91672135648199]
  metrics:
    stroke_amplitude_deg: 82.99306317059371
    mean_lift_N: 0.054749632547862144
    mean_lift_gf: 5.582908796363911
    mean_drag_N: 0.03211425324783868
    lift_to_drag: 1.7048390359675214
    lift_coefficient: 1.3417743909342805
    aero_power_W: 0.23973988951739753
    damping_power_W: 0.0024303110022617365
    input_power_W: 0.24217010588807913
    rotation_amplitude_deg: 65.09064299762824
    alpha_midstroke_deg: 25.174335438599943
    flip_phase_deg: -19.837088072016027
    flip_duration: 0.12125
    floquet_multipliers:
    - [0.3427715260785992, 0.0]
    - [0.14193983167296545, 0.0]
    - [0.037909087679310366, 0.0]
    - [4.6453200952153915e-10, 0.0]
    stable: true
    periodicity_residual: 2.005312744376908e-06
  verification: {status: verified, energy_balance_error: -3.9076491204438687e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.3427715260785992, 0.0]
  - [0.14193983167296545, 0.0]
  - [0.037909087679310366, 0.0]
  - [4.6453200952153915e-10, 0.0]
  arclength: 4.300000000000009
  newton_iterations: 0
- parameter: 10.751451880900039
  piece: 2
  frequency_hz: 10.7514518809
  initial_state: [-0.2855543858560675, -1.093633942591779, 87.6101042613947, 47.52965331352754]
  metrics:
    stroke_amplitude_deg: 80.95417454153677
    mean_lift_N: 0.053593301891144696
    mean_lift_gf: 5.464995884542091
    mean_drag_N: 0.031676003380750786
    lift_to_drag: 1.6919212075761063
    lift_coefficient: 1.3421787459895556
    aero_power_W: 0.2338329168525119
    damping_power_W: 0.0024583656777516336
    input_power_W: 0.23629128315553619
    rotation_amplitude_deg: 65.11154611314595
    alpha_midstroke_deg: 25.230696663119925
    flip_phase_deg: -20.005268944180752
    flip_duration: 0.1235
    floquet_multipliers:
    - [0.3688573068613861, 0.0]
    - [0.13837178077978665, 0.0]
    - [0.005635484941270727, 0.0]
    - [5.319561489850004e-09, 0.0]
    stable: true
    periodicity_residual: 2.409488689369887e-07
  verification: {status: verified, energy_balance_error: 2.6461943402407607e-09, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.3688573068613861, 0.0]
  - [0.13837178077978665, 0.0]
  - [0.005635484941270727, 0.0]
  - [5.319561489850004e-09, 0.0]
  arclength: 4.450000000000009
  newton_iterations: 0
- parameter: 10.901451880900039
  piece: 2
  frequency_hz: 10.9014518809
  initial_state: [-0.37310642317562354, -1.0549584703618167, 86.14418099614296, -56.75199533502333]
  metrics:
    stroke_amplitude_deg: 78.60701388532888
    mean_lift_N: 0.05174944189935663
    mean_lift_gf: 5.276974491733327
    mean_drag_N: 0.030818341642783412
    lift_to_drag: 1.679176722069812
    lift_coefficient: 1.3369863088527252
    aero_power_W: 0.2251952783899435
    damping_power_W: 0.0025045019832093114
    input_power_W: 0.22769978035730257
    rotation_amplitude_deg: 65.11073021875896
    alpha_midstroke_deg: 25.20667813153552
    flip_phase_deg: -20.794378638762094
    flip_duration: 0.12325
    floquet_multipliers:
    - [0.31912514700425176, 0.0]
    - [0.1833875480787993, 0.0]
    - [0.09929193597750605, 0.0]
    - [5.639151649155744e-10, 0.0]
    stable: true
    periodicity_residual: 1.3004642147357484e-07
  verification: {status: verified, energy_balance_error: -6.961024437698771e-11, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.31912514700425176, 0.0]
  - [0.1833875480787993, 0.0]
  - [0.09929193597750605, 0.0]
  - [5.639151649155744e-10, 0.0]
  arclength: 4.600000000000009
  newton_iterations: 0
- parameter: 11.05145188090004
  piece: 2
  frequency_hz: 11.0514518809
  initial_state: [-0.44792430298522956, -1.0341910988149097, 81.72547030707226, 32.69851997876175]
  metrics:
    stroke_amplitude_deg: 75.98331569469104
    mean_lift_N: 0.04984146048017299
    mean_lift_gf: 5.082414533013107
    mean_drag_N: 0.03003798838717569
    lift_to_drag: 1.6592809024938608
    lift_coefficient: 1.3409981378629876
    aero_power_W: 0.21439106931757052
    damping_power_W: 0.0025005168536181136
    input_power_W: 0.21689158529730485
    rotation_amplitude_deg: 65.11034120538692
    alpha_midstroke_deg: 25.170097720456116
    flip_phase_deg: -20.759705681076053
    flip_duration: 0.1275
    floquet_multipliers:
    - [0.323395119561503, 0.0]
    - [0.19085677102629683, 0.0]
    - [0.0707528887146509, 0.0]
    - [1.5023522125943656e-09, 0.0]
    stable: true
    periodicity_residual: 1.0437395778124241e-07
  verification: {status: verified, energy_balance_error: -4.029127189425103e-09, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.323395119561503, 0.0]
  - [0.19085677102629683, 0.0]
  - [0.0707528887146509, 0.0]
  - [1.5023522125943656e-09, 0.0]
  arclength: 4.75000000000001
  newton_iterations: 0
- parameter: 11.20145188090004
  piece: 2
  frequency_hz: 11.2014518809
  initial_state: [-0.5122925595414058, -1.1146525147227866, 80.65511416271114, -136.28281353237963]
  metrics:
    stroke_amplitude_deg: 73.12364317285501
    mean_lift_N: 0.04755630947032857
    mean_lift_gf: 4.849393979628983
    mean_drag_N: 0.029058594571639854
    lift_to_drag: 1.6365660545999643
    lift_coefficient: 1.3447960942404726
    aero_power_W: 0.2016452506630564
    damping_power_W: 0.002491855957114342
    input_power_W: 0.20413711115073016
    rotation_amplitude_deg: 65.10933013399283
    alpha_midstroke_deg: 25.197064377420716
    flip_phase_deg: -20.764695034227014
    flip_duration: 0.132
    floquet_multipliers:
    - [0.3640488455288421, 0.0]
    - [0.17751534273982947, 0.0]
    - [0.009836007708163673, 0.0]
    - [2.2082163927364663e-08, 0.0]
    stable: true
    periodicity_residual: 5.771150320871634e-08
  verification: {status: verified, energy_balance_error: 2.219370784433833e-08, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.3640488455288421, 0.0]
  - [0.17751534273982947, 0.0]
  - [0.009836007708163673, 0.0]
  - [2.2082163927364663e-08, 0.0]
  arclength: 4.90000000000001
  newton_iterations: 0
- parameter: 11.30145188090004
  piece: 2
  frequency_hz: 11.3014518809
  initial_state: [-0.5509365382830941, -0.9951873900308232, 76.77470598457988, -113.86972031190732]
  metrics:
    stroke_amplitude_deg: 71.07330494382349
    mean_lift_N: 0.04576524403728868
    mean_lift_gf: 4.6667561335714725
    mean_drag_N: 0.028242719527188584
    lift_to_drag: 1.6204262480187712
    lift_coefficient: 1.3457576323554492
    aero_power_W: 0.19218174724196985
    damping_power_W: 0.0024880284539093352
    input_power_W: 0.19466965605658634
    rotation_amplitude_deg: 65.07183177603329
    alpha_midstroke_deg: 25.215284267289057
    flip_phase_deg: -21.008965221888452
    flip_duration: 0.13425
    floquet_multipliers:
    - [0.29015983157614117, 0.0]
    - [0.24284489838835577, 0.0]
    - [0.03497733062562024, 0.0]
    - [1.0185047091715454e-08, 0.0]
    stable: true
    periodicity_residual: 3.9895905020545e-06
  verification: {status: verified, energy_balance_error: -6.145759707110672e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.29015983157614117, 0.0]
  - [0.24284489838835577, 0.0]
  - [0.03497733062562024, 0.0]
  - [1.0185047091715454e-08, 0.0]
  arclength: 5.00000000000001
  newton_iterations: 0
- parameter: 11.401451880900039
  piece: 2
  frequency_hz: 11.4014518809
  initial_state: [-0.5831841181958052, -0.9041158828549334, 72.78304264529183, -77.51351462761237]
  metrics:
    stroke_amplitude_deg: 68.93971995874848
    mean_lift_N: 0.043836730792487386
    mean_lift_gf: 4.470102511304817
    mean_drag_N: 0.027345352911688905
    lift_to_drag: 1.6030778953212617
    lift_coefficient: 1.3461435737798482
    aero_power_W: 0.18220304048803995
    damping_power_W: 0.0024833163279110696
    input_power_W: 0.1846863566950287
    rotation_amplitude_deg: 65.11569022262175
    alpha_midstroke_deg: 25.11659847198411
    flip_phase_deg: -21.340174601438395
    flip_duration: 0.13675
    floquet_multipliers:
    - [0.2614540928114493, 0.09396204155292416]
    - [0.2614540928114493, -0.09396204155292416]
    - [0.06111089607181085, 0.0]
    - [9.832607739733828e-09, 0.0]
    stable: true
    periodicity_residual: 1.4310174592211581e-09
  verification: {status: verified, energy_balance_error: -6.547442206056617e-10, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2614540928114493, 0.09396204155292416]
  - [0.2614540928114493, -0.09396204155292416]
  - [0.06111089607181085, 0.0]
  - [9.832607739733828e-09, 0.0]
  arclength: 5.100000000000009
  newton_iterations: 0
- parameter: 11.501451880900039
  piece: 2
  frequency_hz: 11.5014518809
  initial_state: [-0.6091615412430125, -0.8523729366057147, 68.73622260143748, -29.922609708537546]
  metrics:
    stroke_amplitude_deg: 66.74316395183946
    mean_lift_N: 0.041783036825692565
    mean_lift_gf: 4.260684007861254
    mean_drag_N: 0.026365591222694537
    lift_to_drag: 1.5847563012251837
    lift_coefficient: 1.3452210615965505
    aero_power_W: 0.1718781805248481
    damping_power_W: 0.002480488788192308
    input_power_W: 0.1743586684684665
    rotation_amplitude_deg: 65.07248567038886
    alpha_midstroke_deg: 25.1945537199065
    flip_phase_deg: -21.804596034589867
    flip_duration: 0.138
    floquet_multipliers:
    - [0.25539486361382513, 0.14376651158967932]
    - [0.25539486361382513, -0.14376651158967932]
    - [0.08240205766856847, 0.0]
    - [1.2539258463700471e-08, 0.0]
    stable: true
    periodicity_residual: 2.2298731087740553e-08
  verification: {status: verified, energy_balance_error: -4.843888213398305e-09, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.25539486361382513, 0.14376651158967932]
  - [0.25539486361382513, -0.14376651158967932]
  - [0.08240205766856847, 0.0]
  - [1.2539258463700471e-08, 0.0]
  arclength: 5.200000000000009
  newton_iterations: 0
- parameter: 11.601451880900038
  piece: 2
  frequency_hz: 11.6014518809
  initial_state: [-0.6294263890572956, -0.8499845401485125, 64.75360990413677, 28.40898507575872]
  metrics:
    stroke_amplitude_deg: 64.50875149466148
    mean_lift_N: 0.03960773765278499
    mean_lift_gf: 4.03886522439212
    mean_drag_N: 0.025294467979574173
    lift_to_drag: 1.565865614756914
    lift_coefficient: 1.3416234744421698
    aero_power_W: 0.16134682132749856
    damping_power_W: 0.002484102897028166
    input_power_W: 0.16383092474428865
    rotation_amplitude_deg: 65.09894425757982
    alpha_midstroke_deg: 25.194492400571153
    flip_phase_deg: -22.465222707350236
    flip_duration: 0.13875
    floquet_multipliers:
    - [0.247661507352388, 0.19061960297274932]
    - [0.247661507352388, -0.19061960297274932]
    - [0.09109498249860305, 0.0]
    - [1.9797580234966888e-08, 0.0]
    stable: true
    periodicity_residual: 1.0809192996294057e-08
  verification: {status: verified, energy_balance_error: 3.1725507552979748e-09, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.247661507352388, 0.19061960297274932]
  - [0.247661507352388, -0.19061960297274932]
  - [0.09109498249860305, 0.0]
  - [1.9797580234966888e-08, 0.0]
  arclength: 5.300000000000009
  newton_iterations: 0
- parameter: 11.701451880900038
  piece: 2
  frequency_hz: 11.7014518809
  initial_state: [-0.640827342310712, -0.8721084532392887, 61.259841427093384, 62.18406067991484]
  metrics:
    stroke_amplitude_deg: 62.34156762271903
    mean_lift_N: 0.038072144683603634
    mean_lift_gf: 3.8822783196712063
    mean_drag_N: 0.024729293209261847
    lift_to_drag: 1.5395565235703743
    lift_coefficient: 1.357328517921828
    aero_power_W: 0.1518821531403232
    damping_power_W: 0.002419837035187343
    input_power_W: 0.15430198975269147
    rotation_amplitude_deg: 65.09114147862029
    alpha_midstroke_deg: 25.2338042482178
    flip_phase_deg: -21.563837467443847
    flip_duration: 0.148
    floquet_multipliers:
    - [0.2629228248558147, 0.14342346040762682]
    - [0.2629228248558147, -0.14342346040762682]
    - [0.01937838374001042, 0.0]
    - [1.5512899902185256e-07, 0.0]
    stable: true
    periodicity_residual: 4.2216305742458644e-08
  verification: {status: verified, energy_balance_error: -2.740204891476694e-09, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2629228248558147, 0.14342346040762682]
  - [0.2629228248558147, -0.14342346040762682]
  - [0.01937838374001042, 0.0]
  - [1.5512899902185256e-07, 0.0]
  arclength: 5.400000000000008
  newton_iterations: 0
- parameter: 11.801451880900037
  piece: 2
  frequency_hz: 11.8014518809
  initial_state: [-0.6487331160031187, -0.9528929414929801, 57.81063368673906, 127.17275386288975]
  metrics:
    stroke_amplitude_deg: 60.091954460699306
    mean_lift_N: 0.03592235623235952
    mean_lift_gf: 3.663060905850573
    mean_drag_N: 0.02366151385230522
    lift_to_drag: 1.5181765823009583
    lift_coefficient: 1.3551078081698107
    aero_power_W: 0.14188634292671548
    damping_power_W: 0.0024139177177142594
    input_power_W: 0.14430025827683196
    rotation_amplitude_deg: 65.08506187821952
    alpha_midstroke_deg: 25.186989940782528
    flip_phase_deg: -22.324488872728615
    flip_duration: 0.14925000000000002
    floquet_multipliers:
    - [0.2385812093460027, 0.2234777289354031]
    - [0.2385812093460027, -0.2234777289354031]
    - [0.0715676989645088, 0.0]
    - [7.142555973434668e-08, 0.0]
    stable: true
    periodicity_residual: 2.397217876084039e-07
  verification: {status: verified, energy_balance_error: -1.6407439650907753e-08, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2385812093460027, 0.2234777289354031]
  - [0.2385812093460027, -0.2234777289354031]
  - [0.0715676989645088, 0.0]
  - [7.142555973434668e-08, 0.0]
  arclength: 5.500000000000008
  newton_iterations: 0
- parameter: 11.901451880900037
  piece: 2
  frequency_hz: 11.9014518809
  initial_state: [-0.6549125059304504, -1.1169811239602745, 54.89719668098358, 212.6063180138763]
  metrics:
    stroke_amplitude_deg: 57.880342281718285
    mean_lift_N: 0.03358221777101762
    mean_lift_gf: 3.4244331928862173
    mean_drag_N: 0.022414531658637847
    lift_to_drag: 1.4982341938907344
    lift_coefficient: 1.3426409017530643
    aero_power_W: 0.1317886027708985
    damping_power_W: 0.00243816563812439
    input_power_W: 0.13422676722733679
    rotation_amplitude_deg: 65.06643101279859
    alpha_midstroke_deg: 25.07598046418655
    flip_phase_deg: -23.609098972076644
    flip_duration: 0.146
    floquet_multipliers:
    - [0.2195987245182417, 0.2889621007881962]
    - [0.2195987245182417, -0.2889621007881962]
    - [0.06955302159983195, 0.0]
    - [1.2806088381661594e-07, 0.0]
    stable: true
    periodicity_residual: 3.082611035501672e-08
  verification: {status: verified, energy_balance_error: -8.803654576535705e-09, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2195987245182417, 0.2889621007881962]
  - [0.2195987245182417, -0.2889621007881962]
  - [0.06955302159983195, 0.0]
  - [1.2806088381661594e-07, 0.0]
  arclength: 5.600000000000008
  newton_iterations: 0
- parameter: 12.001451880900037
  piece: 2
  frequency_hz: 12.0014518809
  initial_state: [-0.6521686121424488, -1.100269102387002, 57.44535591614621, -217.52353534070417]
  metrics:
    stroke_amplitude_deg: 55.80857803266988
    mean_lift_N: 0.03228513708552045
    mean_lift_gf: 3.292167772432018
    mean_drag_N: 0.021981596332828108
    lift_to_drag: 1.4687348724216478
    lift_coefficient: 1.3653554095939087
    aero_power_W: 0.12395977771567443
    damping_power_W: 0.0023546981206147696
    input_power_W: 0.12631446913161398
    rotation_amplitude_deg: 65.0654838683624
    alpha_midstroke_deg: 25.14979319904892
    flip_phase_deg: -22.571821104776678
    flip_duration: 0.15875
    floquet_multipliers:
    - [0.21945247875785912, 0.2709055317127356]
    - [0.21945247875785912, -0.2709055317127356]
    - [0.06331823232009964, 0.0]
    - [2.2269929554032604e-07, 0.0]
    stable: true
    periodicity_residual: 2.0389608418375504e-07
  verification: {status: verified, energy_balance_error: -5.307923362240693e-08, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.21945247875785912, 0.2709055317127356]
  - [0.21945247875785912, -0.2709055317127356]
  - [0.06331823232009964, 0.0]
  - [2.2269929554032604e-07, 0.0]
  arclength: 5.700000000000007
  newton_iterations: 0
- parameter: 12.101451880900036
  piece: 2
  frequency_hz: 12.1014518809
  initial_state: [-0.6515446609513971, -1.0145370713747253, 54.28018040989051, -219.9273154746284]
  metrics:
    stroke_amplitude_deg: 53.802967298813854
    mean_lift_N: 0.030767324594455338
    mean_lift_gf: 3.1373939718920667
    mean_drag_N: 0.021345044849922525
    lift_to_drag: 1.4414270295884157
    lift_coefficient: 1.3769396045606601
    aero_power_W: 0.1158608915079576
    damping_power_W: 0.0023114119415516892
    input_power_W: 0.11817206258352346
    rotation_amplitude_deg: 65.07904996303299
    alpha_midstroke_deg: 25.187546970045897
    flip_phase_deg: -21.93775320672541
    flip_duration: 0.16525
    floquet_multipliers:
    - [0.2523816102417741, 0.1921683636141312]
    - [0.2523816102417741, -0.1921683636141312]
    - [-0.00015523518095552258, 4.537614056846352e-05]
    - [-0.00015523518095552258, -4.537614056846352e-05]
    stable: true
    periodicity_residual: 4.2572950199555545e-06
  verification: {status: verified, energy_balance_error: -2.0382650565916922e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2523816102417741, 0.1921683636141312]
  - [0.2523816102417741, -0.1921683636141312]
  - [-0.00015523518095552258, 4.537614056846352e-05]
  - [-0.00015523518095552258, -4.537614056846352e-05]
  arclength: 5.800000000000007
  newton_iterations: 0
- parameter: 12.201451880900036
  piece: 2
  frequency_hz: 12.2014518809
  initial_state: [-0.6492598182430371, -0.8259497475994269, 51.68610290604928, -229.54147876686554]
  metrics:
    stroke_amplitude_deg: 51.779032837631156
    mean_lift_N: 0.028789951019051893
    mean_lift_gf: 2.935757982496764
    mean_drag_N: 0.020282075939642624
    lift_to_drag: 1.4194775280759144
    lift_coefficient: 1.3684300605294069
    aero_power_W: 0.10808202150087037
    damping_power_W: 0.00231642208492815
    input_power_W: 0.11039844286969087
    rotation_amplitude_deg: 65.06420737013067
    alpha_midstroke_deg: 25.16579072145665
    flip_phase_deg: -23.462716622646038
    flip_duration: 0.1645
    floquet_multipliers:
    - [0.1841495986479308, 0.33836940236082774]
    - [0.1841495986479308, -0.33836940236082774]
    - [0.06226354353035883, 0.0]
    - [5.952154480973065e-07, 0.0]
    stable: true
    periodicity_residual: 4.203124928165847e-08
  verification: {status: verified, energy_balance_error: -6.486573816254036e-09, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.1841495986479308, 0.33836940236082774]
  - [0.1841495986479308, -0.33836940236082774]
  - [0.06226354353035883, 0.0]
  - [5.952154480973065e-07, 0.0]
  arclength: 5.900000000000007
  newton_iterations: 0
- parameter: 12.301451880900036
  piece: 2
  frequency_hz: 12.3014518809
  initial_state: [-0.6407293976903227, -0.7846313286893742, 48.969610824124544, -224.36301384715057]
  metrics:
    stroke_amplitude_deg: 49.944868174048146
    mean_lift_N: 0.027625922307621602
    mean_lift_gf: 2.8170600875550367
    mean_drag_N: 0.019860091493299207
    lift_to_drag: 1.3910269404822524
    lift_coefficient: 1.388464788894141
    aero_power_W: 0.10170769832311367
    damping_power_W: 0.00225017408855023
    input_power_W: 0.10395779603195605
    rotation_amplitude_deg: 65.07318167920316
    alpha_midstroke_deg: 25.13127119697725
    flip_phase_deg: -22.540428987386953
    flip_duration: 0.17800000000000002
    floquet_multipliers:
    - [0.18714133923715834, 0.3198352347557859]
    - [0.18714133923715834, -0.3198352347557859]
    - [0.04507230389690412, 0.0]
    - [1.2463491741484236e-06, 0.0]
    stable: true
    periodicity_residual: 3.2325670720364925e-06
  verification: {status: verified, energy_balance_error: -7.347184219470637e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.18714133923715834, 0.3198352347557859]
  - [0.18714133923715834, -0.3198352347557859]
  - [0.04507230389690412, 0.0]
  - [1.2463491741484236e-06, 0.0]
  arclength: 6.000000000000006
  newton_iterations: 0
- parameter: 12.401451880900035
  piece: 2
  frequency_hz: 12.4014518809
  initial_state: [-0.6342817972042265, -0.7067854093131044, 46.27284908708055, -221.500550369861]
  metrics:
    stroke_amplitude_deg: 48.1616288959982
    mean_lift_N: 0.026232671560398536
    mean_lift_gf: 2.6749880499863394
    mean_drag_N: 0.019222965184247657
    lift_to_drag: 1.3646527114295048
    lift_coefficient: 1.3951075661213346
    aero_power_W: 0.0949828991897546
    damping_power_W: 0.002227095156979467
    input_power_W: 0.09720992560200939
    rotation_amplitude_deg: 65.07233965912633
    alpha_midstroke_deg: 25.18915690393871
    flip_phase_deg: -22.19055452467278
    flip_duration: 0.17975000000000002
    floquet_multipliers:
    - [0.2287554207555088, 0.2157517717847261]
    - [0.2287554207555088, -0.2157517717847261]
    - [0.007238247954577625, 0.0]
    - [1.637599720761469e-05, 0.0]
    stable: true
    periodicity_residual: 5.701808200471571e-07
  verification: {status: verified, energy_balance_error: -7.071780401880938e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2287554207555088, 0.2157517717847261]
  - [0.2287554207555088, -0.2157517717847261]
  - [0.007238247954577625, 0.0]
  - [1.637599720761469e-05, 0.0]
  arclength: 6.100000000000006
  newton_iterations: 0
- parameter: 12.501451880900035
  piece: 2
  frequency_hz: 12.5014518809
  initial_state: [-0.6277802827811859, -0.5034006066742259, 44.168040090533694, -221.71857763376946]
  metrics:
    stroke_amplitude_deg: 46.416018548628934
    mean_lift_N: 0.02442924361221823
    mean_lift_gf: 2.491089578216642
    mean_drag_N: 0.018170404955873843
    lift_to_drag: 1.3444523482852333
    lift_coefficient: 1.3764673500767826
    aero_power_W: 0.08896104067564897
    damping_power_W: 0.002250895191470323
    input_power_W: 0.09121180402174066
    rotation_amplitude_deg: 65.0613101108354
    alpha_midstroke_deg: 25.11724230053429
    flip_phase_deg: -24.55746493117393
    flip_duration: 0.175
    floquet_multipliers:
    - [0.12354172847219684, 0.4175187801263151]
    - [0.12354172847219684, -0.4175187801263151]
    - [0.04708903146124032, 0.0]
    - [2.840305585500377e-06, 0.0]
    stable: true
    periodicity_residual: 3.5429926233149567e-06
  verification: {status: verified, energy_balance_error: -1.4454859220355063e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.12354172847219684, 0.4175187801263151]
  - [0.12354172847219684, -0.4175187801263151]
  - [0.04708903146124032, 0.0]
  - [2.840305585500377e-06, 0.0]
  arclength: 6.2000000000000055
  newton_iterations: 0
- parameter: 12.601451880900035
  piece: 2
  frequency_hz: 12.6014518809
  initial_state: [-0.6142644256079328, -0.49191252704044575, 42.02373665134759, -215.70105550546228]
  metrics:
    stroke_amplitude_deg: 44.83871322167402
    mean_lift_N: 0.023558016243040925
    mean_lift_gf: 2.402249110862621
    mean_drag_N: 0.017886802553665537
    lift_to_drag: 1.317061345780506
    lift_coefficient: 1.399921990834762
    aero_power_W: 0.08440556376671071
    damping_power_W: 0.0021825814534819836
    input_power_W: 0.08658802216184648
    rotation_amplitude_deg: 65.06017415743858
    alpha_midstroke_deg: 25.241482683490936
    flip_phase_deg: -23.696933895405085
    flip_duration: 0.192
    floquet_multipliers:
    - [0.11809221838440787, 0.40307063547234506]
    - [0.11809221838440787, -0.40307063547234506]
    - [0.05311707270863767, 0.0]
    - [3.6009436550554067e-06, 0.0]
    stable: true
    periodicity_residual: 3.7823546686944674e-06
  verification: {status: verified, energy_balance_error: -1.4211936378914665e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.11809221838440787, 0.40307063547234506]
  - [0.11809221838440787, -0.40307063547234506]
  - [0.05311707270863767, 0.0]
  - [3.6009436550554067e-06, 0.0]
  arclength: 6.300000000000005
  newton_iterations: 0
- parameter: 12.801451880900034
  piece: 2
  frequency_hz: 12.8014518809
  initial_state: [-0.5902094890359576, -0.4453870477508396, 37.897778212050625, -205.36485080648126]
  metrics:
    stroke_amplitude_deg: 41.90301889303052
    mean_lift_N: 0.021705827651813957
    mean_lift_gf: 2.2133784372659324
    mean_drag_N: 0.01714255994871937
    lift_to_drag: 1.2661952308608078
    lift_coefficient: 1.4311324850407712
    aero_power_W: 0.07541289329811474
    damping_power_W: 0.0020974226810476643
    input_power_W: 0.0775102669019935
    rotation_amplitude_deg: 65.03634751347941
    alpha_midstroke_deg: 25.174699652587282
    flip_phase_deg: -22.31397625142315
    flip_duration: 0.212
    floquet_multipliers:
    - [0.13092710572370314, 0.36270468220648683]
    - [0.13092710572370314, -0.36270468220648683]
    - [2.743805371722814e-05, 0.0]
    - [0.0145420934881955, 0.0]
    stable: true
    periodicity_residual: 1.6214116435940831e-06
  verification: {status: verified, energy_balance_error: -6.331699123200283e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.13092710572370314, 0.36270468220648683]
  - [0.13092710572370314, -0.36270468220648683]
  - [2.743805371722814e-05, 0.0]
  - [0.0145420934881955, 0.0]
  arclength: 6.500000000000004
  newton_iterations: 0
- parameter: 12.951451880900034
  piece: 2
  frequency_hz: 12.9514518809
  initial_state: [-0.5813735067291725, -0.14440391240638187, 34.68078968122101, -197.3706853627192]
  metrics:
    stroke_amplitude_deg: 39.84960828570553
    mean_lift_N: 0.01929851492743813
    mean_lift_gf: 1.9679008557905227
    mean_drag_N: 0.015586734905364545
    lift_to_drag: 1.2381371111146624
    lift_coefficient: 1.374521176661266
    aero_power_W: 0.06812900834156008
    damping_power_W: 0.0021865368102208403
    input_power_W: 0.07031547345268041
    rotation_amplitude_deg: 65.05058556818888
    alpha_midstroke_deg: 29.09981102962846
    flip_phase_deg: -26.660810734387383
    flip_duration: 0.18550000000000003
    floquet_multipliers:
    - [0.016264100345728016, 0.5219239306236176]
    - [0.016264100345728016, -0.5219239306236176]
    - [0.017713221002610958, 0.0]
    - [3.7235024907539225e-05, 0.0]
    stable: true
    periodicity_residual: 2.058088527001399e-06
  verification: {status: verified, energy_balance_error: -1.019677419292746e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.016264100345728016, 0.5219239306236176]
  - [0.016264100345728016, -0.5219239306236176]
  - [0.017713221002610958, 0.0]
  - [3.7235024907539225e-05, 0.0]
  arclength: 6.650000000000005
  newton_iterations: 0
- parameter: 13.101451880900035
  piece: 2
  frequency_hz: 13.1014518809
  initial_state: [-0.5587261888880821, -0.15529757462926894, 32.68552113056716, -191.06632264868293]
  metrics:
    stroke_amplitude_deg: 38.01451467118905
    mean_lift_N: 0.018459566787070236
    mean_lift_gf: 1.8823519537324402
    mean_drag_N: 0.015359567535780765
    lift_to_drag: 1.201828550450258
    lift_coefficient: 1.4118752434227444
    aero_power_W: 0.06418495915224103
    damping_power_W: 0.002094408419080308
    input_power_W: 0.06627931213630364
    rotation_amplitude_deg: 65.04499052431689
    alpha_midstroke_deg: 31.30883170986761
    flip_phase_deg: -25.747956459592594
    flip_duration: 0.21325000000000002
    floquet_multipliers:
    - [-0.002017104483207452, 0.49530002467628587]
    - [-0.002017104483207452, -0.49530002467628587]
    - [0.03462874059871505, 0.0]
    - [2.9950948009806384e-05, 0.0]
    stable: true
    periodicity_residual: 2.1742486507292276e-06
  verification: {status: verified, energy_balance_error: -8.363849277319742e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.002017104483207452, 0.49530002467628587]
  - [-0.002017104483207452, -0.49530002467628587]
  - [0.03462874059871505, 0.0]
  - [2.9950948009806384e-05, 0.0]
  arclength: 6.800000000000005
  newton_iterations: 0
- parameter: 13.251451880900035
  piece: 2
  frequency_hz: 13.2514518809
  initial_state: [-0.5379688922896193, -0.1665029381412973, 30.794739195238144, -185.23847871517762]
  metrics:
    stroke_amplitude_deg: 36.31780538474563
    mean_lift_N: 0.017637345242714143
    mean_lift_gf: 1.7985086897884743
    mean_drag_N: 0.015102217895578644
    lift_to_drag: 1.1678645722544956
    lift_coefficient: 1.4447066284519197
    aero_power_W: 0.06040294822191853
    damping_power_W: 0.0020161583755765847
    input_power_W: 0.062419030201698464
    rotation_amplitude_deg: 65.04686055111226
    alpha_midstroke_deg: 33.204063371871655
    flip_phase_deg: -24.73478673694969
    flip_duration: 0.31675000000000003
    floquet_multipliers:
    - [-0.014749330116398784, 0.47532575892407786]
    - [-0.014749330116398784, -0.47532575892407786]
    - [0.04586565056990012, 0.0]
    - [3.309253876908062e-05, 0.0]
    stable: true
    periodicity_residual: 2.4985722512078593e-06
  verification: {status: verified, energy_balance_error: -1.223918353170967e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.014749330116398784, 0.47532575892407786]
  - [-0.014749330116398784, -0.47532575892407786]
  - [0.04586565056990012, 0.0]
  - [3.309253876908062e-05, 0.0]
  arclength: 6.9500000000000055
  newton_iterations: 0
- parameter: 13.401451880900035
  piece: 2
  frequency_hz: 13.4014518809
  initial_state: [-0.5188529125248926, -0.1740600999424264, 29.002129724791875, -179.8605877787734]
  metrics:
    stroke_amplitude_deg: 34.742378433031924
    mean_lift_N: 0.016829639914360282
    mean_lift_gf: 1.716145667925365
    mean_drag_N: 0.014812119062583805
    lift_to_drag: 1.1362074422472637
    lift_coefficient: 1.4728706205144126
    aero_power_W: 0.05677488367195467
    damping_power_W: 0.0019537355430355925
    input_power_W: 0.058728580893776604
    rotation_amplitude_deg: 65.03273937727432
    alpha_midstroke_deg: 34.888834980441814
    flip_phase_deg: -23.731709359706766
    flip_duration: 0.30625
    floquet_multipliers:
    - [-0.02412367812234105, 0.4590259905480449]
    - [-0.02412367812234105, -0.4590259905480449]
    - [0.04734564883562933, 0.0]
    - [4.508542965564046e-05, 0.0]
    stable: true
    periodicity_residual: 1.375020284096968e-06
  verification: {status: verified, energy_balance_error: -6.525138710343393e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.02412367812234105, 0.4590259905480449]
  - [-0.02412367812234105, -0.4590259905480449]
  - [0.04734564883562933, 0.0]
  - [4.508542965564046e-05, 0.0]
  arclength: 7.100000000000006
  newton_iterations: 0
- parameter: 13.701451880900036
  piece: 2
  frequency_hz: 13.7014518809
  initial_state: [-0.4850600763454915, -0.16225176488844137, 25.646295299117593, -170.5612469723937]
  metrics:
    stroke_amplitude_deg: 31.90257963007345
    mean_lift_N: 0.015210724088301982
    mean_lift_gf: 1.5510621963975448
    mean_drag_N: 0.01410367531659264
    lift_to_drag: 1.0784936370739424
    lift_coefficient: 1.5103502695524518
    aero_power_W: 0.04983925507033307
    damping_power_W: 0.0018856737372119963
    input_power_W: 0.05172488259389721
    rotation_amplitude_deg: 65.03626507460102
    alpha_midstroke_deg: 38.17167058845367
    flip_phase_deg: -22.233754162966544
    flip_duration: 0.281
    floquet_multipliers:
    - [-0.02568501808894752, 0.4237427432221714]
    - [-0.02568501808894752, -0.4237427432221714]
    - [0.01786928980807847, 0.0]
    - [0.00024778708782738335, 0.0]
    stable: true
    periodicity_residual: 1.36677342387034e-06
  verification: {status: verified, energy_balance_error: -8.934509957588419e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.02568501808894752, 0.4237427432221714]
  - [-0.02568501808894752, -0.4237427432221714]
  - [0.01786928980807847, 0.0]
  - [0.00024778708782738335, 0.0]
  arclength: 7.400000000000007
  newton_iterations: 0
- parameter: 14.001451880900037
  piece: 2
  frequency_hz: 14.0014518809
  initial_state: [-0.4688020787524551, 0.2661458171692999, 20.844597975602035, -151.80897029434894]
  metrics:
    stroke_amplitude_deg: 29.544362329434115
    mean_lift_N: 0.012171422424508156
    mean_lift_gf: 1.2411396781274089
    mean_drag_N: 0.011855677316669479
    lift_to_drag: 1.026632397239315
    lift_coefficient: 1.3494553534342604
    aero_power_W: 0.04154551833771426
    damping_power_W: 0.0020634055986518953
    input_power_W: 0.04360891933109259
    rotation_amplitude_deg: 65.02903896885032
    alpha_midstroke_deg: 25.09743822971238
    flip_phase_deg: -30.98712929760112
    flip_duration: 0.21425
    floquet_multipliers:
    - [-0.22689597125419567, 0.6146805979103022]
    - [-0.22689597125419567, -0.6146805979103022]
    - [-0.0028909795843638595, 0.0011968312949384064]
    - [-0.0028909795843638595, -0.0011968312949384064]
    stable: true
    periodicity_residual: 1.6805909693526717e-07
  verification: {status: verified, energy_balance_error: -1.0560393703818379e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.22689597125419567, 0.6146805979103022]
  - [-0.22689597125419567, -0.6146805979103022]
  - [-0.0028909795843638595, 0.0011968312949384064]
  - [-0.0028909795843638595, -0.0011968312949384064]
  arclength: 7.700000000000007
  newton_iterations: 0
- parameter: 14.301451880900037
  piece: 2
  frequency_hz: 14.3014518809
  initial_state: [-0.4357442486086597, 0.23428991859117496, 19.422027699332062, -145.6987125786807]
  metrics:
    stroke_amplitude_deg: 27.405316580413146
    mean_lift_N: 0.01140656906423493
    mean_lift_gf: 1.1631463409252834
    mean_drag_N: 0.011690793559817945
    lift_to_drag: 0.9756881776990816
    lift_coefficient: 1.4087622337500736
    aero_power_W: 0.038832897598864956
    damping_power_W: 0.00193740001195172
    input_power_W: 0.04077027718802755
    rotation_amplitude_deg: 65.03034835742626
    alpha_midstroke_deg: 25.16677519113562
    flip_phase_deg: -30.391424058342746
    flip_duration: 0.47625000000000006
    floquet_multipliers:
    - [-0.26401404163346853, 0.5513466412589247]
    - [-0.26401404163346853, -0.5513466412589247]
    - [0.0021575653237090016, 0.003708429519132869]
    - [0.0021575653237090016, -0.003708429519132869]
    stable: true
    periodicity_residual: 1.0415982345680837e-06
  verification: {status: verified, energy_balance_error: -5.009234798445514e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.26401404163346853, 0.5513466412589247]
  - [-0.26401404163346853, -0.5513466412589247]
  - [0.0021575653237090016, 0.003708429519132869]
  - [0.0021575653237090016, -0.003708429519132869]
  arclength: 8.000000000000007
  newton_iterations: 0
- parameter: 14.601451880900038
  piece: 2
  frequency_hz: 14.6014518809
  initial_state: [-0.40648203843486014, 0.19501223134450085, 18.123446681682665, -140.4475300151667]
  metrics:
    stroke_amplitude_deg: 25.504587060173733
    mean_lift_N: 0.010696113485899536
    mean_lift_gf: 1.0907000337423622
    mean_drag_N: 0.011500440675963446
    lift_to_drag: 0.9300611852426666
    lift_coefficient: 1.4632209056788228
    aero_power_W: 0.03626542221152171
    damping_power_W: 0.0018262125217439291
    input_power_W: 0.03809161003576869
    rotation_amplitude_deg: 65.00934742267023
    alpha_midstroke_deg: 25.117606279078498
    flip_phase_deg: -29.34696244224856
    flip_duration: 0.47450000000000003
    floquet_multipliers:
    - [-0.28955781686787485, 0.5029347752637071]
    - [-0.28955781686787485, -0.5029347752637071]
    - [0.022534504354244495, 0.0]
    - [0.0013643677264532587, 0.0]
    stable: true
    periodicity_residual: 5.955690448167707e-07
  verification: {status: verified, energy_balance_error: -6.483710434608564e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.28955781686787485, 0.5029347752637071]
  - [-0.28955781686787485, -0.5029347752637071]
  - [0.022534504354244495, 0.0]
  - [0.0013643677264532587, 0.0]
  arclength: 8.300000000000008
  newton_iterations: 0
- parameter: 14.901451880900039
  piece: 2
  frequency_hz: 14.9014518809
  initial_state: [-0.3804354411733553, 0.15532840148389043, 16.937360679103442, -135.78044006287126]
  metrics:
    stroke_amplitude_deg: 23.80831013940738
    mean_lift_N: 0.010045032523649638
    mean_lift_gf: 1.024308252425613
    mean_drag_N: 0.011289761898017826
    lift_to_drag: 0.8897470659158252
    lift_coefficient: 1.5140827321891561
    aero_power_W: 0.033887590295210934
    damping_power_W: 0.0017322328514859779
    input_power_W: 0.03561980482870413
    rotation_amplitude_deg: 65.0169240354496
    alpha_midstroke_deg: 25.197569814419108
    flip_phase_deg: -28.074923416723067
    flip_duration: 0.47250000000000003
    floquet_multipliers:
    - [-0.312834684745002, 0.4642452783682141]
    - [-0.312834684745002, -0.4642452783682141]
    - [0.041888442208318555, 0.0]
    - [0.0010925614589835844, 0.0]
    stable: true
    periodicity_residual: 7.847617823079226e-07
  verification: {status: verified, energy_balance_error: -5.1426426588064e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.312834684745002, 0.4642452783682141]
  - [-0.312834684745002, -0.4642452783682141]
  - [0.041888442208318555, 0.0]
  - [0.0010925614589835844, 0.0]
  arclength: 8.600000000000009
  newton_iterations: 0
- parameter: 15.0
  piece: 2
  frequency_hz: 15.0
  initial_state: [-0.3725037821334609, 0.14287645590921152, 16.570722502453208, -134.3503985707241]
  metrics:
    stroke_amplitude_deg: 23.2911127257668
    mean_lift_N: 0.009844297758692801
    mean_lift_gf: 1.0038390029921331
    mean_drag_N: 0.011217394552885921
    lift_to_drag: 0.8775921817032049
    lift_coefficient: 1.5301511029716324
    aero_power_W: 0.033150292372638085
    damping_power_W: 0.0017051830138027364
    input_power_W: 0.034855452360089745
    rotation_amplitude_deg: 65.00923196445136
    alpha_midstroke_deg: 25.20860971014573
    flip_phase_deg: -27.633066287997114
    flip_duration: 0.47175000000000006
    floquet_multipliers:
    - [-0.3204316937276145, 0.4527381185132291]
    - [-0.3204316937276145, -0.4527381185132291]
    - [0.047078796439603304, 0.0]
    - [0.0010898855177011253, 0.0]
    stable: true
    periodicity_residual: 1.7041530472833992e-06
  verification: {status: verified, energy_balance_error: -6.6062407793876e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.3204316937276145, 0.4527381185132291]
  - [-0.3204316937276145, -0.4527381185132291]
  - [0.047078796439603304, 0.0]
  - [0.0010898855177011253, 0.0]
  arclength: 8.698548119099971
  newton_iterations: 0
- parameter: 6.3014518809000295
  piece: 3
  frequency_hz: 6.3014518809
  initial_state: [0.8607733717261532, -0.5174481960258133, 7.7717934448065, 53.65297071704504]
  metrics:
    stroke_amplitude_deg: 50.411741355452655
    mean_lift_N: 0.008649788779919095
    mean_lift_gf: 0.8820329857718073
    mean_drag_N: 0.006651149476174307
    lift_to_drag: 1.3004953220348299
    lift_coefficient: 1.6261980142313999
    aero_power_W: 0.016384004297330307
    damping_power_W: 0.0003687339296651142
    input_power_W: 0.016748937294134583
    rotation_amplitude_deg: 64.91177517829834
    alpha_midstroke_deg: 26.126545180805532
    flip_phase_deg: -6.280670656911974
    flip_duration: 0.23575000000000002
    floquet_multipliers:
    - [-0.06820246711134056, 0.11350306400267364]
    - [-0.06820246711134056, -0.11350306400267364]
    - [0.03160580163345782, 0.0]
    - [6.380401810308045e-07, 0.0]
    stable: true
    periodicity_residual: 0.002983300219920865
  verification: {status: verified, energy_balance_error: -0.0002269357627942697, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.06820246711134056, 0.11350306400267364]
  - [-0.06820246711134056, -0.11350306400267364]
  - [0.03160580163345782, 0.0]
  - [6.380401810308045e-07, 0.0]
  arclength: 0.0
  newton_iterations: 0
- parameter: 6.20145188090003
  piece: 3
  frequency_hz: 6.2014518809
  initial_state: [0.8389243077873167, -0.46436374984027573, 6.86190528526521, 54.47583956717085]
  metrics:
    stroke_amplitude_deg: 48.98232389211571
    mean_lift_N: 0.008040509422140055
    mean_lift_gf: 0.8199037818358007
    mean_drag_N: 0.0062321175961508645
    lift_to_drag: 1.2901729304829077
    lift_coefficient: 1.6532198397979256
    aero_power_W: 0.014829858611658486
    damping_power_W: 0.00032832476573073024
    input_power_W: 0.015158442156671783
    rotation_amplitude_deg: 64.86335087626541
    alpha_midstroke_deg: 29.750175358848296
    flip_phase_deg: -5.37261840992362
    flip_duration: 0.23975
    floquet_multipliers:
    - [-0.1813646789043531, 0.10122274332378262]
    - [-0.1813646789043531, -0.10122274332378262]
    - [0.011837775139693465, 0.0]
    - [1.0799969309876314e-06, 0.0]
    stable: true
    periodicity_residual: 0.0002357175165068932
  verification: {status: verified, energy_balance_error: 1.707162780265329e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.1813646789043531, 0.10122274332378262]
  - [-0.1813646789043531, -0.10122274332378262]
  - [0.011837775139693465, 0.0]
  - [1.0799969309876314e-06, 0.0]
  arclength: 0.09999999999999964
  newton_iterations: 0
- parameter: 6.10145188090003
  piece: 3
  frequency_hz: 6.1014518809
  initial_state: [0.8180421106050936, -0.4241662270164043, 6.229344378849832, 53.96800691815943]
  metrics:
    stroke_amplitude_deg: 47.681146871531155
    mean_lift_N: 0.0075238296128364935
    mean_lift_gf: 0.7672171039892821
    mean_drag_N: 0.00598187234572527
    lift_to_drag: 1.2577716771594312
    lift_coefficient: 1.6865210107789088
    aero_power_W: 0.013783369955572234
    damping_power_W: 0.00029334436289241725
    input_power_W: 0.01407671431845642
    rotation_amplitude_deg: 63.30467506880762
    alpha_midstroke_deg: 31.682624936701057
    flip_phase_deg: -4.655642464957818
    flip_duration: 0.24300000000000002
    floquet_multipliers:
    - [-0.41311266730670804, 0.3798012865854776]
    - [-0.41311266730670804, -0.3798012865854776]
    - [4.69051848998889e-06, 4.872154952350588e-05]
    - [4.69051848998889e-06, -4.872154952350588e-05]
    stable: true
    periodicity_residual: 3.555448399964058e-07
  verification: {status: verified, energy_balance_error: -5.847817046200345e-13, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.41311266730670804, 0.3798012865854776]
  - [-0.41311266730670804, -0.3798012865854776]
  - [4.69051848998889e-06, 4.872154952350588e-05]
  - [4.69051848998889e-06, -4.872154952350588e-05]
  arclength: 0.1999999999999993
  newton_iterations: 0
- parameter: 5.90145188090003
  piece: 3
  frequency_hz: 5.9014518809
  initial_state: [0.7876752957144715, -0.366921748250283, 5.5937153144297165, 52.1216132844294]
  metrics:
    stroke_amplitude_deg: 45.862736824858985
    mean_lift_N: 0.006758578321270718
    mean_lift_gf: 0.68918318908809
    mean_drag_N: 0.005839707155801494
    lift_to_drag: 1.1573488431789538
    lift_coefficient: 1.7503715535254663
    aero_power_W: 0.012672975590077053
    damping_power_W: 0.0002483241563676937
    input_power_W: 0.012921299746356757
    rotation_amplitude_deg: 59.90868173474032
    alpha_midstroke_deg: 34.01525822136238
    flip_phase_deg: -3.3212247169473437
    flip_duration: 0.23550000000000001
    floquet_multipliers:
    - [-0.2129979614046087, 0.44545229117977564]
    - [-0.2129979614046087, -0.44545229117977564]
    - [2.0274595809918454e-05, 5.481222939587004e-05]
    - [2.0274595809918454e-05, -5.481222939587004e-05]
    stable: true
    periodicity_residual: 1.12963921742089e-07
  verification: {status: verified, energy_balance_error: -6.8096738329822156e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.2129979614046087, 0.44545229117977564]
  - [-0.2129979614046087, -0.44545229117977564]
  - [2.0274595809918454e-05, 5.481222939587004e-05]
  - [2.0274595809918454e-05, -5.481222939587004e-05]
  arclength: 0.39999999999999947
  newton_iterations: 0
- parameter: 5.60145188090003
  piece: 3
  frequency_hz: 5.6014518809
  initial_state: [0.7489222219445362, -0.2781129179055205, 4.670705477133072, 49.219193463776286]
  metrics:
    stroke_amplitude_deg: 43.517632300585674
    mean_lift_N: 0.005686514808813571
    mean_lift_gf: 0.5798631345886283
    mean_drag_N: 0.005568145206143536
    lift_to_drag: 1.0212583541354907
    lift_coefficient: 1.8156285780532586
    aero_power_W: 0.011056450930948779
    damping_power_W: 0.00019153575077463655
    input_power_W: 0.011247986681753384
    rotation_amplitude_deg: 54.679262340349624
    alpha_midstroke_deg: 37.436267444440176
    flip_phase_deg: -1.1651122472669837
    flip_duration: 0.22350000000000003
    floquet_multipliers:
    - [0.07034791427857748, 0.3858918698359358]
    - [0.07034791427857748, -0.3858918698359358]
    - [4.3334998479186886e-05, 6.159502137201689e-05]
    - [4.3334998479186886e-05, -6.159502137201689e-05]
    stable: true
    periodicity_residual: 1.0366959231164709e-07
  verification: {status: verified, energy_balance_error: 2.664392883264803e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.07034791427857748, 0.3858918698359358]
  - [0.07034791427857748, -0.3858918698359358]
  - [4.3334998479186886e-05, 6.159502137201689e-05]
  - [4.3334998479186886e-05, -6.159502137201689e-05]
  arclength: 0.6999999999999993
  newton_iterations: 0
