format: thorax-ocp-result/1
name: sweep_case_a_paper
status: {success: true, message: '151 points on 9 pieces (54 unverified, 97 verified), 11 folds, 0 jumps,
    0 hysteresis bands, 5 micro-folds', code: complete}
problem:
  format: thorax-ocp/1
  name: sweep_case_a_paper
  description: 'Frequency response 5-15 Hz of sweep_case_a on the paper''s own lock form (tau_lock = K_r3
    theta_r beyond theta_r*, lock_form: paper), everything else alike. Case A of the paper (Section VI.B):
    the University of Delaware wing with its rotational spring and no pterostigma, driven at 10 Hz.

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
    solve_time_s: 0.08308637799927965
    start: harmonic balance + CVODES cycles
    mesh: adapted
    attempts: ['adapted (Newton): Newton_Converged (2 it)']
    total_time_s: 0.14925183599916636
  continuation:
    corrector: Newton (condensed collocation)
    time_s: 1.0336807680032507
    jacobian_evaluations: 233
    rejected_steps: 13
    event_mesh_renewals: 0
    folds_stepped_over: 0
    points: 151
    pieces: 9
    continuation_time_s: 1.0337298910017125
    start_time_s: 0.2865118169975176
    start: harmonic balance + CVODES cycles
    verification_time_s: 0.9006436550007493
    walk_time_s: 36.496008051999524
    total_time_s: 38.716893414999504
    retraced_folds: []
    first_piece: the branch retraced the fold at 6.80683
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 0.3028778459993191
  compile_time_s: 0.0
  kernels: {condensed: compiled, cycle_ode: compiled, cycle_ode_quadratures: compiled, interval_newton_events: compiled,
    model_outputs: compiled, model_rhs: compiled, orbit_interval_jacobian: compiled, variational_ode: compiled}
  wall_time_s: 39.034801024001354
  date: '2026-12-24T04:44:27Z'
sweep:
  parameter: frequency_hz
  key_path: model.excitation.frequency_hz
  points: 151
  special_points:
  - kind: fold
    parameter: 6.819405941395451
    frequency_hz: 6.8194059414
    between_points: [12, 13]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 41.48014649436813
    mean_lift_gf: 0.7262341947934058
    aero_power_W: 0.013216072772786702
    collocation_multipliers:
    - [1.0001569721004897, 0.0]
    - [0.386013054000327, 0.0]
    - [0.0001451741811660145, 0.0]
    - [6.802471329322924e-05, 0.0]
    floquet_multipliers:
    - [1.0048137480850674, 0.0]
    - [0.38589918118696864, 0.0]
    - [6.769699350093407e-05, 0.0]
    - [0.00014553992835857478, 0.0]
    periodicity_residual: 1.7061801313503636e-06
  - kind: fold
    parameter: 6.806871086889018
    frequency_hz: 6.80687108689
    between_points: [21, 22]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 41.61505606255653
    mean_lift_gf: 0.7299134444219944
    aero_power_W: 0.013469550613769893
    collocation_multipliers:
    - [1.0001732694054466, 0.0]
    - [0.26591706985100777, 0.0]
    - [0.0013230203733653695, 0.0]
    - [8.480301536476408e-06, 0.0]
    floquet_multipliers:
    - [1.429316266945468, 0.0]
    - [0.2829532528552909, 0.0]
    - [0.0009901054744986676, 0.0]
    - [8.106376133473528e-06, 0.0]
    periodicity_residual: 0.00026198524245357464
  - kind: fold
    parameter: 6.807381412302059
    frequency_hz: 6.8073814123
    between_points: [22, 23]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 41.64187846757282
    mean_lift_gf: 0.7308421779793385
    aero_power_W: 0.013503856976652363
    collocation_multipliers:
    - [0.9999688776554059, 0.0]
    - [0.26759481366341487, 0.0]
    - [0.001236767775428527, 0.0]
    - [8.572767973701805e-06, 0.0]
    floquet_multipliers:
    - [1.0543060099185042, 0.0]
    - [0.2666275869861291, 0.0]
    - [0.0012670699111135757, 0.0]
    - [8.899478464857414e-06, 0.0]
    periodicity_residual: 0.0009310662115719905
  - kind: fold
    parameter: 6.806300155809881
    frequency_hz: 6.80630015581
    between_points: [23, 24]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 41.66412072025167
    mean_lift_gf: 0.7314464741610243
    aero_power_W: 0.013538347952826794
    collocation_multipliers:
    - [1.0000220383935787, 0.0]
    - [0.26637551394161496, 0.0]
    - [0.0012376794321421291, 0.0]
    - [8.155191215873506e-06, 0.0]
    floquet_multipliers:
    - [0.8951005041653314, 0.0]
    - [0.25814265887337723, 0.0]
    - [0.0014424688996394395, 0.0]
    - [9.343844530466091e-06, 0.0]
    periodicity_residual: 0.0005814672347396192
  - kind: fold
    parameter: 7.4695289061447765
    frequency_hz: 7.46952890614
    between_points: [31, 32]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 46.958502575307854
    mean_lift_gf: 1.0295860086936368
    aero_power_W: 0.02156856932295825
    collocation_multipliers:
    - [709.5567703732763, 0.0]
    - [1.000000759556781, 0.0]
    - [0.0006743112562254939, 0.0]
    - [8.642637670866665e-10, 0.0]
    floquet_multipliers:
    - [-0.1666800666474036, 0.05139133446455409]
    - [-0.1666800666474036, -0.05139133446455409]
    - [0.00013926768909624376, 9.650055828156068e-05]
    - [0.00013926768909624376, -9.650055828156068e-05]
    periodicity_residual: 0.005538921022851961
  - kind: period_doubling
    parameter: 7.472384338556323
    frequency_hz: 7.47238433856
    between_points: [36, 37]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 46.82304209016656
    mean_lift_gf: 1.0231572755396352
    aero_power_W: 0.021103653285223636
    collocation_multipliers:
    - [-795.664402682198, 0.0]
    - [-1.0000020201022517, 0.0]
    - [0.0022619729674042566, 0.0]
    - [2.877652275102939e-10, 0.0]
    floquet_multipliers:
    - [-0.16588337948421467, 0.05088017462302028]
    - [-0.16588337948421467, -0.05088017462302028]
    - [0.0001413604272803817, 9.997082280689165e-05]
    - [0.0001413604272803817, -9.997082280689165e-05]
    periodicity_residual: 0.016735272905739798
  - kind: fold
    parameter: 7.520406525702084
    frequency_hz: 7.5204065257
    between_points: [53, 54]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 47.51488033148313
    mean_lift_gf: 1.0596701522909404
    aero_power_W: 0.022467611160461812
    collocation_multipliers:
    - [199.44142514300918, 0.0]
    - [0.9996885274190562, 0.0]
    - [0.0004928139164360739, 0.0]
    - [4.192057579161494e-09, 0.0]
    floquet_multipliers:
    - [-0.1836920020054239, 0.03195608734099113]
    - [-0.1836920020054239, -0.03195608734099113]
    - [0.00014820322450210177, 3.5744774690792766e-05]
    - [0.00014820322450210177, -3.5744774690792766e-05]
    periodicity_residual: 0.010018781921493611
  - kind: fold
    parameter: 7.526235553783835
    frequency_hz: 7.52623555378
    between_points: [60, 61]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 47.57731532726937
    mean_lift_gf: 1.0629545957602153
    aero_power_W: 0.02255613251625903
    collocation_multipliers:
    - [167.79717862235253, 0.0]
    - [0.999894952911365, 0.0]
    - [0.0004922605087044759, 0.0]
    - [4.488592148939614e-09, 0.0]
    floquet_multipliers:
    - [-0.18549389447148518, 0.029613964967028113]
    - [-0.18549389447148518, -0.029613964967028113]
    - [0.00014976108809236678, 1.675897712076971e-05]
    - [0.00014976108809236678, -1.675897712076971e-05]
    periodicity_residual: 0.009983553233982584
  - kind: fold
    parameter: 7.533508938040469
    frequency_hz: 7.53350893804
    between_points: [64, 65]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 47.65524040075904
    mean_lift_gf: 1.0670643132030293
    aero_power_W: 0.022666516613027713
    collocation_multipliers:
    - [123.03224616371553, 0.0]
    - [1.0000310808225665, 0.0]
    - [0.00046882450751732933, 0.0]
    - [6.9610802603232564e-09, 0.0]
    floquet_multipliers:
    - [-0.18749131068544073, 0.026838827091547623]
    - [-0.18749131068544073, -0.026838827091547623]
    - [0.0001223389705694583, 0.0]
    - [0.00018044368995373452, 0.0]
    periodicity_residual: 0.009938956352825944
  - kind: fold
    parameter: 8.181972843205557
    frequency_hz: 8.18197284321
    between_points: [80, 81]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 53.45392114146039
    mean_lift_gf: 1.4809628997093003
    aero_power_W: 0.03554485153412535
    collocation_multipliers:
    - [263625.877982749, 0.0]
    - [0.9966101105892984, 0.0]
    - [-0.07612002243158277, 0.0]
    - [4.805508565969816e-11, 0.0]
    floquet_multipliers:
    - [-0.13588067309983537, 0.1470352498961035]
    - [-0.13588067309983537, -0.1470352498961035]
    - [-4.1139794147306266e-05, 7.60241234800893e-05]
    - [-4.1139794147306266e-05, -7.60241234800893e-05]
    periodicity_residual: 0.010072947672293065
  - kind: fold
    parameter: 8.201116230912062
    frequency_hz: 8.20111623091
    between_points: [92, 93]
    located: false
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 53.730682742911036
    mean_lift_gf: 1.4973972502737147
    aero_power_W: 0.03610422113475468
    collocation_multipliers:
    - [-67934398.48007038, 0.0]
    - [0.01848697722620095, 0.030124964858863693]
    - [0.01848697722620095, -0.030124964858863693]
    - [2.6094913164306447e-08, 0.0]
    floquet_multipliers:
    - [-0.13189510895506137, 0.15588431567757735]
    - [-0.13189510895506137, -0.15588431567757735]
    - [-2.074209168969315e-06, 8.288381917092268e-05]
    - [-2.074209168969315e-06, -8.288381917092268e-05]
    periodicity_residual: 0.010928633349879684
  - kind: period_doubling
    parameter: 8.272486389216287
    frequency_hz: 8.27248638922
    between_points: [112, 113]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 53.952765404892304
    mean_lift_gf: 1.5454296232887423
    aero_power_W: 0.03751899261384615
    collocation_multipliers:
    - [-7171905.053928753, 0.0]
    - [-1.0028183144127691, 0.0]
    - [0.05307096217326701, 0.0]
    - [-2.663656084905009e-09, 0.0]
    floquet_multipliers:
    - [-0.12684950693710423, 0.03236697859000954]
    - [-0.12684950693710423, -0.03236697859000954]
    - [0.027603041218636264, 0.0]
    - [5.324111114482308e-07, 0.0]
    periodicity_residual: 0.008737814196019187
  - kind: branch_point
    parameter: 8.272486162695191
    frequency_hz: 8.2724861627
    between_points: [112, 113]
    located: true
    confirmed_by_cvodes: false
    stepped_over: false
    stroke_amplitude_deg: 53.95273257049549
    mean_lift_gf: 1.5454295078109037
    aero_power_W: 0.03751900921714937
    collocation_multipliers:
    - [8538759.836102791, 0.0]
    - [1.0008035570531106, 0.0]
    - [0.05340741101925505, 0.0]
    - [-4.2840634613785634e-10, 0.0]
    floquet_multipliers:
    - [-0.12646800476541295, 0.03272622758448703]
    - [-0.12646800476541295, -0.03272622758448703]
    - [0.0276197520925836, 0.0]
    - [5.343541596340799e-07, 0.0]
    periodicity_residual: 0.008736331661667145
  - kind: fold
    parameter: 8.27280369507896
    frequency_hz: 8.27280369508
    between_points: [115, 116]
    located: true
    confirmed_by_cvodes: false
    stepped_over: true
    stroke_amplitude_deg: 53.947174891531674
    mean_lift_gf: 1.5455466184522904
    aero_power_W: 0.037521584513529965
    collocation_multipliers:
    - [-12331211.463191688, 0.0]
    - [0.9976725777522539, 0.0]
    - [0.0433840235494898, 0.0]
    - [-9.535240553025286e-07, 0.0]
    floquet_multipliers:
    - [-0.12635591612176922, 0.03165291937764335]
    - [-0.12635591612176922, -0.03165291937764335]
    - [0.02693691432854961, 0.0]
    - [5.508787098661734e-07, 0.0]
    periodicity_residual: 0.008077142301323802
  peaks:
    stroke_amplitude: {value_deg: 69.89455337573514, parameter: 10.989152780666338, frequency_hz: 10.98915278068951,
      stable: true}
    mean_lift: {value_gf: 4.691177295980903, parameter: 12.202279628315518, frequency_hz: 12.202279628338683,
      stable: true}
  jumps: []
  hysteresis_band: []
  micro_folds:
  - {from: 6.818124630266616, to: 6.869405941395451, reason: micro_fold, sweep: increasing, span_deg: 1.039976566287818}
  - {from: 7.469515927838673, to: 7.519515927838673, reason: micro_fold, sweep: increasing, span_deg: 0.4647565676256222}
  - {from: 7.520397751888595, to: 7.570397751888595, reason: micro_fold, sweep: increasing, span_deg: 0.4082891815235203}
  - {from: 8.181962620069951, to: 8.231962620069952, reason: micro_fold, sweep: increasing, span_deg: 0.3656510626124891}
  - {from: 8.272798978476825, to: 8.322798978476825, reason: micro_fold, sweep: increasing, span_deg: 0.1957566512345693}
  unstable_stretches: []
  gaps: []
  pieces:
  - method: continuation
    status: stopped
    message: the branch retraced the fold at 6.80683
    points: [0, 24]
    from: 5.0
    to: 6.819384038763295
  - method: orbit_by_orbit
    status: complete
    message: 3 orbits solved one by one, 0.1-0.3 apart
    points: [25, 28]
    from: 6.869405941395451
    to: 7.4694059413954506
  - method: continuation
    status: stopped
    message: unstable for 20 points at 7.47391
    points: [29, 49]
    from: 7.4694059413954506
    to: 7.473914020299858
  - method: continuation
    status: stopped
    message: unstable for 20 points at 7.53836
    points: [50, 70]
    from: 7.519515927838673
    to: 7.53836273732856
  - method: orbit_by_orbit
    status: complete
    message: 3 orbits solved one by one, 0.1-0.3 apart
    points: [71, 74]
    from: 7.570397751888595
    to: 8.170397751888595
  - method: continuation
    status: stopped
    message: unstable for 20 points at 8.20399
    points: [75, 95]
    from: 8.170397751888595
    to: 8.203988184787645
  - method: continuation
    status: stopped
    message: unstable for 20 points at 8.32441
    points: [96, 116]
    from: 8.231962620069952
    to: 8.324413197825091
  - method: orbit_by_orbit
    status: complete
    message: 24 orbits solved one by one, 0.1-0.3 apart
    points: [117, 141]
    from: 8.322798978476825
    to: 15.0
  - method: orbit_by_orbit
    status: complete
    message: 8 orbits solved one by one, 0.1-0.3 apart
    points: [142, 150]
    from: 6.322798978476827
    to: 8.322798978476825
  walks:
    increasing:
    - from: 5.0
      to: 6.818124630266616
      piece: 0
      method: continuation
      points: [0, 12]
    - from: 6.869405941395451
      to: 7.4694059413954506
      piece: 1
      method: orbit_by_orbit
      points: [25, 28]
    - from: 7.4694059413954506
      to: 7.469515927838673
      piece: 2
      method: continuation
      points: [29, 31]
    - from: 7.519515927838673
      to: 7.520397751888595
      piece: 3
      method: continuation
      points: [50, 53]
    - from: 7.570397751888595
      to: 8.170397751888595
      piece: 4
      method: orbit_by_orbit
      points: [71, 74]
    - from: 8.170397751888595
      to: 8.181962620069951
      piece: 5
      method: continuation
      points: [75, 80]
    - from: 8.231962620069952
      to: 8.272798978476825
      piece: 6
      method: continuation
      points: [96, 115]
    - from: 8.322798978476825
      to: 15.0
      piece: 7
      method: orbit_by_orbit
      points: [117, 141]
    decreasing:
    - from: 8.322798978476825
      to: 15.0
      piece: 7
      method: orbit_by_orbit
      points: [117, 141]
    - from: 6.322798978476827
      to: 8.322798978476825
      piece: 8
      method: orbit_by_orbit
      points: [142, 150]
    - from: 5.0
      to: 6.322798978476827
      piece: 0
      method: continuation
      points: [0, 7]
orbits:
- parameter: 5.0
  piece: 0
  frequency_hz: 5.0
  initial_state: [0.5900082263466885, 0.10217710283885156, 1.448216479569893, 36.37696057617143]
  metrics:
    stroke_amplitude_deg: 33.95213287376283
    mean_lift_N: 0.002890585096072978
    mean_lift_gf: 0.2947576487457978
    mean_drag_N: 0.004132987267092209
    lift_to_drag: 0.6993936611149225
    lift_coefficient: 1.9029360685301135
    aero_power_W: 0.006251696036237071
    damping_power_W: 8.516760921470423e-05
    input_power_W: 0.00633686364546186
    rotation_amplitude_deg: 46.7028505816001
    alpha_midstroke_deg: 44.584288976609294
    flip_phase_deg: 11.473326379843908
    flip_duration: 0.39325
    floquet_multipliers:
    - [0.05429392015634417, 0.0]
    - [0.01797450386581228, 0.0]
    - [-0.0004337452161854196, 0.0012289666923238237]
    - [-0.0004337452161854196, -0.0012289666923238237]
    stable: true
    periodicity_residual: 1.3354602044501215e-08
  verification: {status: verified, energy_balance_error: 1.591484175727986e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.054295284456657496, 0.0]
  - [0.017966159173227712, 0.0]
  - [-0.0004337145811418939, 0.0012293691200149365]
  - [-0.0004337145811418939, -0.0012293691200149365]
  arclength: 0.0
  newton_iterations: 1
- parameter: 5.036803348835876
  piece: 0
  frequency_hz: 5.03680334884
  initial_state: [0.593062308133135, 0.0927526108957408, 1.3308149545382912, 38.1951359443923]
  metrics:
    stroke_amplitude_deg: 34.09728729706067
    mean_lift_N: 0.0029590444379513654
    mean_lift_gf: 0.30173855883011685
    mean_drag_N: 0.00419102901070996
    lift_to_drag: 0.7060424612642096
    lift_coefficient: 1.9033313917675985
    aero_power_W: 0.006377183295968058
    damping_power_W: 9.021281435933796e-05
    input_power_W: 0.006467396110338616
    rotation_amplitude_deg: 46.989395588961884
    alpha_midstroke_deg: 44.38346822667593
    flip_phase_deg: 10.036708146203761
    flip_duration: 0.39350000000000007
    floquet_multipliers:
    - [0.030184813098468523, 0.011229824213279964]
    - [0.030184813098468523, -0.011229824213279964]
    - [-0.00025260321441992556, 0.0012268335699824058]
    - [-0.00025260321441992556, -0.0012268335699824058]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7348728817644039e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.030184813098468523, 0.011229824213279964]
  - [0.030184813098468523, -0.011229824213279964]
  - [-0.00025260321441992556, 0.0012268335699824058]
  - [-0.00025260321441992556, -0.0012268335699824058]
  arclength: 0.05
  newton_iterations: 2
- parameter: 5.09564525697968
  piece: 0
  frequency_hz: 5.09564525698
  initial_state: [0.5982139667730487, 0.07364053371120177, 1.1974913662196025, 40.936919307926175]
  metrics:
    stroke_amplitude_deg: 34.36126570994894
    mean_lift_N: 0.0030714191500588414
    mean_lift_gf: 0.3131975904165889
    mean_drag_N: 0.004285537645558421
    lift_to_drag: 0.7166940076333467
    lift_coefficient: 1.9007061542081696
    aero_power_W: 0.006584585318082371
    damping_power_W: 9.828112253796685e-05
    input_power_W: 0.006682866440631749
    rotation_amplitude_deg: 47.35978949420139
    alpha_midstroke_deg: 44.148425104341
    flip_phase_deg: 7.9716871669751175
    flip_duration: 0.39350000000000007
    floquet_multipliers:
    - [0.0163602357253727, 0.0322125271844049]
    - [0.0163602357253727, -0.0322125271844049]
    - [-1.3141633396620894e-06, 0.0011004744576631293]
    - [-1.3141633396620894e-06, -0.0011004744576631293]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7075491234897827e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.0163602357253727, 0.0322125271844049]
  - [0.0163602357253727, -0.0322125271844049]
  - [-1.3141633396620894e-06, 0.0011004744576631293]
  - [-1.3141633396620894e-06, -0.0011004744576631293]
  arclength: 0.13
  newton_iterations: 2
- parameter: 5.190842918383394
  piece: 0
  frequency_hz: 5.19084291838
  initial_state: [0.6066949615483319, 0.03517241651203046, 1.1296855666184313, 44.72565373212745]
  metrics:
    stroke_amplitude_deg: 34.826656918588775
    mean_lift_N: 0.0032602275496452365
    mean_lift_gf: 0.3324506890370551
    mean_drag_N: 0.004437588794660789
    lift_to_drag: 0.7346844650337752
    lift_coefficient: 1.892610021196373
    aero_power_W: 0.006933588942883581
    damping_power_W: 0.00011102375038438309
    input_power_W: 0.007044612693296156
    rotation_amplitude_deg: 47.78599071764926
    alpha_midstroke_deg: 43.88280059078792
    flip_phase_deg: 5.319701896802239
    flip_duration: 0.392
    floquet_multipliers:
    - [-0.01408150489940119, 0.045475100826712085]
    - [-0.01408150489940119, -0.045475100826712085]
    - [0.0001724064854339803, 0.0008030924157783547]
    - [0.0001724064854339803, -0.0008030924157783547]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.0019090409678195e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.01408150489940119, 0.045475100826712085]
  - [-0.01408150489940119, -0.045475100826712085]
  - [0.0001724064854339803, 0.0008030924157783547]
  - [0.0001724064854339803, -0.0008030924157783547]
  arclength: 0.258
  newton_iterations: 2
- parameter: 5.349207789359871
  piece: 0
  frequency_hz: 5.34920778936
  initial_state: [0.6196678884732988, -0.03651242123369376, 1.3463325521611014, 49.06426581692923]
  metrics:
    stroke_amplitude_deg: 35.579370381933785
    mean_lift_N: 0.0035892107868620874
    mean_lift_gf: 0.36599764311585375
    mean_drag_N: 0.004673107806173537
    lift_to_drag: 0.7680564916821441
    lift_coefficient: 1.879905774145155
    aero_power_W: 0.007532992928518884
    damping_power_W: 0.00013104565036158928
    input_power_W: 0.007664038580542727
    rotation_amplitude_deg: 48.27022807117092
    alpha_midstroke_deg: 43.58934399503788
    flip_phase_deg: 2.3749775893062783
    flip_duration: 0.38725000000000004
    floquet_multipliers:
    - [-0.0691244220446503, 0.026643353665318333]
    - [-0.0691244220446503, -0.026643353665318333]
    - [0.00018367753917207535, 0.0004971290930601866]
    - [0.00018367753917207535, -0.0004971290930601866]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.1689012220993838e-10, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.0691244220446503, 0.026643353665318333]
  - [-0.0691244220446503, -0.026643353665318333]
  - [0.00018367753917207535, 0.0004971290930601866]
  - [0.00018367753917207535, -0.0004971290930601866]
  arclength: 0.4628000000000001
  newton_iterations: 2
- parameter: 5.621845330436585
  piece: 0
  frequency_hz: 5.62184533044
  initial_state: [0.6376292956529669, -0.14951036449207142, 2.1653084740548545, 52.662396993513696]
  metrics:
    stroke_amplitude_deg: 36.68383478172286
    mean_lift_N: 0.004184642513228669
    mean_lift_gf: 0.42671478162559784
    mean_drag_N: 0.0050124633747670394
    lift_to_drag: 0.8348474991945763
    lift_coefficient: 1.8666534204319984
    aero_power_W: 0.008574534635499636
    damping_power_W: 0.00016440535051280003
    input_power_W: 0.008738939986029308
    rotation_amplitude_deg: 49.18776027728857
    alpha_midstroke_deg: 42.72329322674638
    flip_phase_deg: -0.5864565777599032
    flip_duration: 0.20825000000000002
    floquet_multipliers:
    - [-0.0939254713402206, 0.09172296224885544]
    - [-0.0939254713402206, -0.09172296224885544]
    - [0.00013136389094751372, 0.0002945941099757486]
    - [0.00013136389094751372, -0.0002945941099757486]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9307125738644646e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.0939254713402206, 0.09172296224885544]
  - [-0.0939254713402206, -0.09172296224885544]
  - [0.00013136389094751372, 0.0002945941099757486]
  - [0.00013136389094751372, -0.0002945941099757486]
  arclength: 0.7904800000000003
  newton_iterations: 3
- parameter: 6.0002299413174045
  piece: 0
  frequency_hz: 6.00022994132
  initial_state: [0.6588226532210409, -0.2722797656251668, 3.420587501483614, 54.806180069078486]
  metrics:
    stroke_amplitude_deg: 38.045201075277284
    mean_lift_N: 0.005057902967063925
    mean_lift_gf: 0.5157625659184253
    mean_drag_N: 0.005379959168712518
    lift_to_drag: 0.9401377981599692
    lift_coefficient: 1.841397331676675
    aero_power_W: 0.010018458269478411
    damping_power_W: 0.00021565724645803281
    input_power_W: 0.010234115515957355
    rotation_amplitude_deg: 53.56741407065525
    alpha_midstroke_deg: 40.57146505784482
    flip_phase_deg: -3.2305012974636527
    flip_duration: 0.22000000000000003
    floquet_multipliers:
    - [0.09820075236347667, 0.203639779845069]
    - [0.09820075236347667, -0.203639779845069]
    - [0.00010083921392422596, 0.00019227960018568637]
    - [0.00010083921392422596, -0.00019227960018568637]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0433018113663658e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.09820075236347667, 0.203639779845069]
  - [0.09820075236347667, -0.203639779845069]
  - [0.00010083921392422596, 0.00019227960018568637]
  - [0.00010083921392422596, -0.00019227960018568637]
  arclength: 1.2164640000000004
  newton_iterations: 3
- parameter: 6.461173069293709
  piece: 0
  frequency_hz: 6.46117306929
  initial_state: [0.6867934422297423, -0.39196568686181216, 4.826886287212434, 56.72529344002193]
  metrics:
    stroke_amplitude_deg: 39.82647719046962
    mean_lift_N: 0.006189266583014302
    mean_lift_gf: 0.6311295481142186
    mean_drag_N: 0.005719924721175187
    lift_to_drag: 1.0820538529294992
    lift_coefficient: 1.7733122965220058
    aero_power_W: 0.011792901845964978
    damping_power_W: 0.00029310059659494415
    input_power_W: 0.012086002442588931
    rotation_amplitude_deg: 60.057117200129866
    alpha_midstroke_deg: 36.96500228069019
    flip_phase_deg: -5.795137389749118
    flip_duration: 0.25925000000000004
    floquet_multipliers:
    - [0.47731416794484477, 0.0]
    - [0.26241634491486343, 0.0]
    - [0.00010348160581051844, 0.0001256091327843691]
    - [0.00010348160581051844, -0.0001256091327843691]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.400171585596609e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.47731416794484477, 0.0]
  - [0.26241634491486343, 0.0]
  - [0.00010348160581051844, 0.0001256091327843691]
  - [0.00010348160581051844, -0.0001256091327843691]
  arclength: 1.7164640000000004
  newton_iterations: 3
- parameter: 6.694963147263079
  piece: 0
  frequency_hz: 6.69496314726
  initial_state: [0.7034527824530911, -0.4464177871189443, 5.502772997109829, 57.73590532065321]
  metrics:
    stroke_amplitude_deg: 40.86443954604025
    mean_lift_N: 0.006789869173432334
    mean_lift_gf: 0.6923739680147996
    mean_drag_N: 0.005856122306495012
    lift_to_drag: 1.1594479790665755
    lift_coefficient: 1.721022317529663
    aero_power_W: 0.01270376453536146
    damping_power_W: 0.0003403357962385524
    input_power_W: 0.01304410033163164
    rotation_amplitude_deg: 63.11799618938381
    alpha_midstroke_deg: 34.92853723716895
    flip_phase_deg: -6.979082623462997
    flip_duration: 0.39375000000000004
    floquet_multipliers:
    - [0.36746019006915226, 0.2020043249059643]
    - [0.36746019006915226, -0.2020043249059643]
    - [0.00011400771647391543, 8.866770305762763e-05]
    - [0.00011400771647391543, -8.866770305762763e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.42471589081787e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.36746019006915226, 0.2020043249059643]
  - [0.36746019006915226, -0.2020043249059643]
  - [0.00011400771647391543, 8.866770305762763e-05]
  - [0.00011400771647391543, -8.866770305762763e-05]
  arclength: 1.9664640000000004
  newton_iterations: 2
- parameter: 6.788908954692652
  piece: 0
  frequency_hz: 6.78890895469
  initial_state: [0.710764848730195, -0.4675645417401673, 5.770642847158929, 58.158756708731964]
  metrics:
    stroke_amplitude_deg: 41.31538433393487
    mean_lift_N: 0.0070360531893000604
    mean_lift_gf: 0.7174777512504331
    mean_drag_N: 0.005904604791419102
    lift_to_drag: 1.1916213595743514
    lift_coefficient: 1.696751031666346
    aero_power_W: 0.013072098154445082
    damping_power_W: 0.0003610405167657467
    input_power_W: 0.013433138671248093
    rotation_amplitude_deg: 64.316969410264
    alpha_midstroke_deg: 34.08573595328819
    flip_phase_deg: -7.439362855352401
    flip_duration: 0.39425
    floquet_multipliers:
    - [0.33185885899265066, 0.2972681842807034]
    - [0.33185885899265066, -0.2972681842807034]
    - [0.00012128723035598444, 6.818042044782842e-05]
    - [0.00012128723035598444, -6.818042044782842e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.7739889432378726e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.33185885899265066, 0.2972681842807034]
  - [0.33185885899265066, -0.2972681842807034]
  - [0.00012128723035598444, 6.818042044782842e-05]
  - [0.00012128723035598444, -6.818042044782842e-05]
  arclength: 2.0664640000000003
  newton_iterations: 2
- parameter: 6.807723810202121
  piece: 0
  frequency_hz: 6.8077238102
  initial_state: [0.7122762541759513, -0.47175988803287305, 5.824167465527297, 58.24465249920412]
  metrics:
    stroke_amplitude_deg: 41.40829917288252
    mean_lift_N: 0.007085680587359309
    mean_lift_gf: 0.7225383374913257
    mean_drag_N: 0.0059139085920358065
    lift_to_drag: 1.1981383339102527
    lift_coefficient: 1.6916694297071844
    aero_power_W: 0.013146068089386276
    damping_power_W: 0.000365313613460117
    input_power_W: 0.013511381702888231
    rotation_amplitude_deg: 64.55512189539687
    alpha_midstroke_deg: 33.917752435413746
    flip_phase_deg: -7.530576042711493
    flip_duration: 0.39449999999999996
    floquet_multipliers:
    - [0.3199069305637231, 0.3128308265217766]
    - [0.3199069305637231, -0.3128308265217766]
    - [0.00012360011675956108, 6.259696846313215e-05]
    - [0.00012360011675956108, -6.259696846313215e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.0964929481889607e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.3199069305637231, 0.3128308265217766]
  - [0.3199069305637231, -0.3128308265217766]
  - [0.00012360011675956108, 6.259696846313215e-05]
  - [0.00012360011675956108, -6.259696846313215e-05]
  arclength: 2.0864640000000003
  newton_iterations: 2
- parameter: 6.815247815200734
  piece: 0
  frequency_hz: 6.8152478152
  initial_state: [0.7128945767406857, -0.47350984466891793, 5.847041161468518, 58.27816677441467]
  metrics:
    stroke_amplitude_deg: 41.44650405618731
    mean_lift_N: 0.007105880765896328
    mean_lift_gf: 0.7245981824472504
    mean_drag_N: 0.005918196912609806
    lift_to_drag: 1.2006833957748082
    lift_coefficient: 1.6896290733724257
    aero_power_W: 0.013177078694684732
    damping_power_W: 0.0003670813484128366
    input_power_W: 0.013544160043150318
    rotation_amplitude_deg: 64.65223067030115
    alpha_midstroke_deg: 33.8530355683854
    flip_phase_deg: -7.567593456702092
    flip_duration: 0.39449999999999996
    floquet_multipliers:
    - [0.25313489188781446, 0.26339534662633135]
    - [0.25313489188781446, -0.26339534662633135]
    - [0.00016183928869287087, 5.2626814587941555e-05]
    - [0.00016183928869287087, -5.2626814587941555e-05]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.894640488577634e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.25313489188781446, 0.26339534662633135]
  - [0.25313489188781446, -0.26339534662633135]
  - [0.00016183928869287087, 5.2626814587941555e-05]
  - [0.00016183928869287087, -5.2626814587941555e-05]
  arclength: 2.0944640000000003
  newton_iterations: 2
- parameter: 6.818124630266616
  piece: 0
  frequency_hz: 6.81812463027
  initial_state: [0.7131617351069103, -0.47441948085749835, 5.860511299748184, 58.287968632794595]
  metrics:
    stroke_amplitude_deg: 41.463706018459725
    mean_lift_N: 0.007114608829900757
    mean_lift_gf: 0.7254881972845729
    mean_drag_N: 0.005921745481826131
    lift_to_drag: 1.2014377942678438
    lift_coefficient: 1.6888749486258612
    aero_power_W: 0.013193447915358723
    damping_power_W: 0.00036790719486797104
    input_power_W: 0.013561355110549341
    rotation_amplitude_deg: 64.69540996643848
    alpha_midstroke_deg: 33.84120449742678
    flip_phase_deg: -7.583649560697097
    flip_duration: 0.395
    floquet_multipliers:
    - [0.27655664046650624, 0.0]
    - [0.04304676910832529, 0.0]
    - [0.002410830546957134, 0.0]
    - [0.0001342010594907837, 0.0]
    stable: true
    periodicity_residual: 1.028708181202933e-07
  verification: {status: verified, energy_balance_error: 2.3791630415829168e-11, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2765621092573405, 0.0]
  - [0.04322673903990757, 0.0]
  - [0.002412143885266031, 0.0]
  - [0.0001335073050451571, 0.0]
  arclength: 2.0976640000000004
  newton_iterations: 3
- parameter: 6.819384038763295
  piece: 0
  frequency_hz: 6.81938403876
  initial_state: [0.7134076213744831, -0.47582640342594096, 5.886184853397215, 58.27999592161244]
  metrics:
    stroke_amplitude_deg: 41.482110432808064
    mean_lift_N: 0.007122671344343057
    mean_lift_gf: 0.7263103449539912
    mean_drag_N: 0.0059313603324367805
    lift_to_drag: 1.2008495429608894
    lift_coefficient: 1.6886649626723305
    aero_power_W: 0.013219582574209377
    damping_power_W: 0.0003688979887845122
    input_power_W: 0.013588480570971048
    rotation_amplitude_deg: 64.73940490500244
    alpha_midstroke_deg: 33.88476388796921
    flip_phase_deg: -7.598779541993735
    flip_duration: 0.397
    floquet_multipliers:
    - [1.3499154247523364, 0.0]
    - [0.38918732579015963, 0.0]
    - [4.845612021405803e-05, 0.0]
    - [0.00014980702858257677, 0.0]
    stable: false
    periodicity_residual: 2.841443031031923e-06
  verification: {status: verified, energy_balance_error: 5.870530705646138e-10, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.3434723614693584, 0.0]
  - [0.3893163379260008, 0.0]
  - [0.00014939754379029687, 0.0]
  - [4.869514125134981e-05, 0.0]
  arclength: 2.1018240000000006
  newton_iterations: 3
- parameter: 6.818633084171179
  piece: 0
  frequency_hz: 6.81863308417
  initial_state: [0.7135102076680649, -0.47689342669669893, 5.9081933941727725, 58.2625149506546]
  metrics:
    stroke_amplitude_deg: 41.49199575123691
    mean_lift_N: 0.007125921884932656
    mean_lift_gf: 0.7266418078480068
    mean_drag_N: 0.005940949668884935
    lift_to_drag: 1.1994583832705874
    lift_coefficient: 1.6890026703565384
    aero_power_W: 0.013239966865239828
    damping_power_W: 0.000369510491920877
    input_power_W: 0.01360947739704793
    rotation_amplitude_deg: 64.75972859931917
    alpha_midstroke_deg: 33.949443943939976
    flip_phase_deg: -7.605134952390211
    flip_duration: 0.39899999999999997
    floquet_multipliers:
    - [3.436343405649022, 0.0]
    - [0.3926937710271029, 0.0]
    - [0.0001817924333243344, 0.0]
    - [1.5435884572388137e-05, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.9308417097612986e-09, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [3.436343405649022, 0.0]
  - [0.3926937710271029, 0.0]
  - [0.0001817924333243344, 0.0]
  - [1.5435884572388137e-05, 0.0]
  arclength: 2.1072320000000007
  newton_iterations: 6
- parameter: 6.81749007713653
  piece: 0
  frequency_hz: 6.81749007714
  initial_state: [0.713581081092657, -0.4778243462625561, 5.928069988274166, 58.244862973711825]
  metrics:
    stroke_amplitude_deg: 41.49975099577866
    mean_lift_N: 0.0071279805218507734
    mean_lift_gf: 0.7268517303922107
    mean_drag_N: 0.005950052068377525
    lift_to_drag: 1.1979694362228412
    lift_coefficient: 1.6894255760527521
    aero_power_W: 0.013258026573148271
    damping_power_W: 0.0003700189449548839
    input_power_W: 0.013628045679366903
    rotation_amplitude_deg: 64.77284137543785
    alpha_midstroke_deg: 34.01232876811434
    flip_phase_deg: -7.609281032977993
    flip_duration: 0.40075000000000005
    floquet_multipliers:
    - [4.614067385244072, 0.0]
    - [0.38653288756716825, 0.0]
    - [0.00021684750070654146, 0.0]
    - [9.689240855430555e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.183322627262633e-08, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [4.614067385244072, 0.0]
  - [0.38653288756716825, 0.0]
  - [0.00021684750070654146, 0.0]
  - [9.689240855430555e-06, 0.0]
  arclength: 2.1126400000000007
  newton_iterations: 3
- parameter: 6.815876446589155
  piece: 0
  frequency_hz: 6.81587644659
  initial_state: [0.7136659288663609, -0.47895948348116135, 5.9525509518903235, 58.2233451616276]
  metrics:
    stroke_amplitude_deg: 41.509171639074566
    mean_lift_N: 0.0071301905493604415
    mean_lift_gf: 0.7270770904804843
    mean_drag_N: 0.005961588816196564
    lift_to_drag: 1.1960218608148547
    lift_coefficient: 1.6899822982204695
    aero_power_W: 0.01328032323033715
    damping_power_W: 0.00037064468039955527
    input_power_W: 0.013650968302089376
    rotation_amplitude_deg: 64.78554539405305
    alpha_midstroke_deg: 34.09083100049004
    flip_phase_deg: -7.613798577905986
    flip_duration: 0.40325
    floquet_multipliers:
    - [5.006875137461064, 0.0]
    - [0.37559530641788225, 0.0]
    - [0.00026508398966982005, 0.0]
    - [7.365295631105579e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.866849157258551e-08, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [5.006875137461064, 0.0]
  - [0.37559530641788225, 0.0]
  - [0.00026508398966982005, 0.0]
  - [7.365295631105579e-06, 0.0]
  arclength: 2.119670400000001
  newton_iterations: 2
- parameter: 6.813388683734496
  piece: 0
  frequency_hz: 6.81338868373
  initial_state: [0.7138189029910109, -0.4807133490570977, 5.990188620293259, 58.19353802049846]
  metrics:
    stroke_amplitude_deg: 41.524903051519196
    mean_lift_N: 0.00713377779511189
    mean_lift_gf: 0.7274428877457532
    mean_drag_N: 0.005979748637488083
    lift_to_drag: 1.1929895765833698
    lift_coefficient: 1.6907856948875402
    aero_power_W: 0.013315270693517343
    damping_power_W: 0.0003716669526191994
    input_power_W: 0.013686941958203093
    rotation_amplitude_deg: 64.80078399662357
    alpha_midstroke_deg: 34.192047890144636
    flip_phase_deg: -7.621049853429189
    flip_duration: 0.40675
    floquet_multipliers:
    - [4.353431013348359, 0.0]
    - [0.3558921253311073, 0.0]
    - [0.000356443623125034, 0.0]
    - [6.402671557350246e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.1504967021086925e-07, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [4.353431013348359, 0.0]
  - [0.3558921253311073, 0.0]
  - [0.000356443623125034, 0.0]
  - [6.402671557350246e-06, 0.0]
  arclength: 2.1309190400000007
  newton_iterations: 3
- parameter: 6.810662828601121
  piece: 0
  frequency_hz: 6.8106628286
  initial_state: [0.7140737840292514, -0.4829592080180527, 6.037440122183783, 58.164013669955075]
  metrics:
    stroke_amplitude_deg: 41.54813884434039
    mean_lift_N: 0.007139444184568304
    mean_lift_gf: 0.7280206986655284
    mean_drag_N: 0.0060029966700177965
    lift_to_drag: 1.1893133674763705
    lift_coefficient: 1.6915898258273925
    aero_power_W: 0.013360794786263097
    damping_power_W: 0.00037310729883100374
    input_power_W: 0.013733915674244918
    rotation_amplitude_deg: 64.81562575543428
    alpha_midstroke_deg: 34.301428494788766
    flip_phase_deg: -7.632144670524373
    flip_duration: 0.41075000000000006
    floquet_multipliers:
    - [2.9286625900856804, 0.0]
    - [0.3269848079680045, 0.0]
    - [0.0005387947449170187, 0.0]
    - [6.631047307783778e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.894593166062658e-07, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [2.9286625900856804, 0.0]
  - [0.3269848079680045, 0.0]
  - [0.0005387947449170187, 0.0]
  - [6.631047307783778e-06, 0.0]
  arclength: 2.1455422720000006
  newton_iterations: 5
- parameter: 6.809276075629872
  piece: 0
  frequency_hz: 6.80927607563
  initial_state: [0.7142651849300699, -0.4843506047253047, 6.066151499823329, 58.15050605664358]
  metrics:
    stroke_amplitude_deg: 41.56425327006465
    mean_lift_N: 0.0071436263107417354
    mean_lift_gf: 0.7284471568519051
    mean_drag_N: 0.006017314960534255
    lift_to_drag: 1.1871783939505602
    lift_coefficient: 1.6919574970113178
    aero_power_W: 0.013389426582237594
    damping_power_W: 0.0003740739504630878
    input_power_W: 0.0137635117508694
    rotation_amplitude_deg: 64.82278607869873
    alpha_midstroke_deg: 34.35298471388807
    flip_phase_deg: -7.640102344052029
    flip_duration: 0.41325
    floquet_multipliers:
    - [3.0037546140186127, 0.0]
    - [0.32536467687660964, 0.0]
    - [0.000542614621975391, 0.0]
    - [6.287903665029845e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.150658728239279e-07, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [3.0037546140186127, 0.0]
  - [0.32536467687660964, 0.0]
  - [0.000542614621975391, 0.0]
  - [6.287903665029845e-06, 0.0]
  arclength: 2.155047372800001
  newton_iterations: 4
- parameter: 6.808145122559949
  piece: 0
  frequency_hz: 6.80814512256
  initial_state: [0.7145855007967842, -0.486253783129318, 6.104231607247809, 58.14002487228426]
  metrics:
    stroke_amplitude_deg: 41.5892946685835
    mean_lift_N: 0.007150860970524592
    mean_lift_gf: 0.729184886839501
    mean_drag_N: 0.006036246261927661
    lift_to_drag: 1.184653617534978
    lift_coefficient: 1.6921941381709478
    aero_power_W: 0.013428927460891112
    damping_power_W: 0.0003755024006210753
    input_power_W: 0.013804552900079333
    rotation_amplitude_deg: 64.83189306204106
    alpha_midstroke_deg: 34.40705624044406
    flip_phase_deg: -7.653462412778907
    flip_duration: 0.41625000000000006
    floquet_multipliers:
    - [1.6382894026856156, 0.0]
    - [0.29246284987834664, 0.0]
    - [0.0008740753148812722, 0.0]
    - [7.622090845464202e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.912897653168125e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.6382894026856156, 0.0]
  - [0.29246284987834664, 0.0]
  - [0.0008740753148812722, 0.0]
  - [7.622090845464202e-06, 0.0]
  arclength: 2.1674040038400006
  newton_iterations: 4
- parameter: 6.807398916214611
  piece: 0
  frequency_hz: 6.80739891621
  initial_state: [0.7147714406027724, -0.4873402143083908, 6.126073174076764, 58.134487550561126]
  metrics:
    stroke_amplitude_deg: 41.603784535390574
    mean_lift_N: 0.00715486821734737
    mean_lift_gf: 0.7295935122949601
    mean_drag_N: 0.0060473586120395
    lift_to_drag: 1.1831393962817027
    lift_coefficient: 1.6923341990756984
    aero_power_W: 0.013451873121765092
    damping_power_W: 0.0003763447347996749
    input_power_W: 0.013828264681309205
    rotation_amplitude_deg: 64.83580220584719
    alpha_midstroke_deg: 34.4252069237369
    flip_phase_deg: -7.660878080405586
    flip_duration: 0.41800000000000004
    floquet_multipliers:
    - [1.5975560868747865, 0.0]
    - [0.28918498498347034, 0.0]
    - [0.0009060529421595673, 0.0]
    - [7.832102241224575e-06, 0.0]
    stable: false
    periodicity_residual: 0.00010965172497840928
  verification: {status: verified, energy_balance_error: 3.3861620034680477e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [2.588426416448041, 0.0]
  - [0.31603184552367336, 0.0]
  - [0.0005912488734918218, 0.0]
  - [6.349653694333055e-06, 0.0]
  arclength: 2.1754358140160006
  newton_iterations: 3
- parameter: 6.807294826958059
  piece: 0
  frequency_hz: 6.80729482696
  initial_state: [0.7151106544949934, -0.48896413184703863, 6.157300908952692, 58.134237831550735]
  metrics:
    stroke_amplitude_deg: 41.628499843355385
    mean_lift_N: 0.007162752818867688
    mean_lift_gf: 0.7303975178952739
    mean_drag_N: 0.006062843944610651
    lift_to_drag: 1.1814179755087975
    lift_coefficient: 1.6922397538234224
    aero_power_W: 0.01348612024289142
    damping_power_W: 0.0003776890586338986
    input_power_W: 0.013864028896182564
    rotation_amplitude_deg: 64.84208581592723
    alpha_midstroke_deg: 34.439219677911915
    flip_phase_deg: -7.674959016760031
    flip_duration: 0.41975000000000007
    floquet_multipliers:
    - [1.2112083312451065, 0.0]
    - [0.27398432028919434, 0.0]
    - [0.001132729137943234, 0.0]
    - [8.531585735766227e-06, 0.0]
    stable: false
    periodicity_residual: 0.0006844641294601985
  verification: {status: verified, energy_balance_error: 1.5839166153695757e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [0.5651489322521974, 0.0]
  - [0.23854471701319455, 0.0]
  - [0.002197548357608888, 0.0]
  - [9.874736640717999e-06, 0.0]
  arclength: 2.1858771672448007
  newton_iterations: 4
- parameter: 6.806825571586595
  piece: 0
  frequency_hz: 6.80682557159
  initial_state: [0.7154776917295447, -0.4907382480558543, 6.191870156482814, 58.13343642465122]
  metrics:
    stroke_amplitude_deg: 41.6554225766317
    mean_lift_N: 0.007170835071692863
    mean_lift_gf: 0.7312216783195957
    mean_drag_N: 0.0060805308612414235
    lift_to_drag: 1.1793106943015892
    lift_coefficient: 1.6921933050171674
    aero_power_W: 0.013524368068296674
    damping_power_W: 0.00037919736420906016
    input_power_W: 0.013903652729011092
    rotation_amplitude_deg: 64.84681634962385
    alpha_midstroke_deg: 34.456854631660086
    flip_phase_deg: -7.689459422424355
    flip_duration: 0.42225
    floquet_multipliers:
    - [0.9483901093174287, 0.0]
    - [0.2611860323389849, 0.0]
    - [0.0013775733293141914, 0.0]
    - [9.17642924842422e-06, 0.0]
    stable: true
    periodicity_residual: 0.00017268546194135074
  verification: {status: verified, energy_balance_error: 6.278674177143125e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [3.0904042446424613, 0.0]
  - [0.3274164217382769, 0.0]
  - [0.0004611973489189013, 0.0]
  - [5.832705117453079e-06, 0.0]
  arclength: 2.199450926442241
  newton_iterations: 4
- parameter: 6.807823866259692
  piece: 0
  frequency_hz: 6.80782386626
  initial_state: [0.7158564891572353, -0.49220319181745387, 6.218576974096376, 58.142332605728484]
  metrics:
    stroke_amplitude_deg: 41.68142289822046
    mean_lift_N: 0.007180083223017428
    mean_lift_gf: 0.7321647273041689
    mean_drag_N: 0.006093437888557604
    lift_to_drag: 1.178330419433724
    lift_coefficient: 1.6917662419208217
    aero_power_W: 0.013555609125888273
    damping_power_W: 0.00038052639014073727
    input_power_W: 0.01393663440994947
    rotation_amplitude_deg: 64.85158311149907
    alpha_midstroke_deg: 34.43562916921496
    flip_phase_deg: -7.705408985655628
    flip_duration: 0.42375
    floquet_multipliers:
    - [0.7278893224538866, 0.0]
    - [0.24773787131540118, 0.0]
    - [9.937652151828667e-06, 0.0]
    - [0.001715672890879829, 0.0]
    stable: true
    periodicity_residual: 0.0011317955926792135
  verification: {status: verified, energy_balance_error: 3.579730269046296e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.14469690180965963, 0.0]
  - [0.000398465227716659, 0.0373529167419924]
  - [0.000398465227716659, -0.0373529167419924]
  - [1.3462466819822512e-05, 0.0]
  arclength: 2.2082738699205766
  newton_iterations: 7
- parameter: 6.869405941395451
  piece: 1
  frequency_hz: 6.8694059414
  initial_state: [0.7285538182243655, -0.5287774274491321, 6.861800165928202, 58.632380356633895]
  metrics:
    stroke_amplitude_deg: 42.503682584747544
    mean_lift_N: 0.007496263585255437
    mean_lift_gf: 0.7644061514641022
    mean_drag_N: 0.006404387616285563
    lift_to_drag: 1.1704887390315617
    lift_coefficient: 1.668268455694699
    aero_power_W: 0.014422238488923846
    damping_power_W: 0.0004215129877480665
    input_power_W: 0.014846520656030421
    rotation_amplitude_deg: 64.90399367127684
    alpha_midstroke_deg: 32.70511541415258
    flip_phase_deg: -8.198117627855726
    flip_duration: 0.23850000000000002
    floquet_multipliers:
    - [-0.040516049100283585, 0.030662107575121087]
    - [-0.040516049100283585, -0.030662107575121087]
    - [0.028883308063012206, 0.0]
    - [2.8791290017746786e-05, 0.0]
    stable: true
    periodicity_residual: 0.0011522105227987892
  verification: {status: verified, energy_balance_error: 0.000186520426075962, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.040516049100283585, 0.030662107575121087]
  - [-0.040516049100283585, -0.030662107575121087]
  - [0.028883308063012206, 0.0]
  - [2.8791290017746786e-05, 0.0]
  arclength: 0.0
  newton_iterations: 0
- parameter: 6.9694059413954506
  piece: 1
  frequency_hz: 6.9694059414
  initial_state: [0.7433757521967855, -0.5619866544904889, 7.4494006818668215, 59.13450413935432]
  metrics:
    stroke_amplitude_deg: 43.43200998675122
    mean_lift_N: 0.007888637068678527
    mean_lift_gf: 0.8044171117230172
    mean_drag_N: 0.006657598381809676
    lift_to_drag: 1.1849073218703572
    lift_coefficient: 1.6334399291054191
    aero_power_W: 0.015306619240177706
    damping_power_W: 0.0004654374610087112
    input_power_W: 0.015776317069875454
    rotation_amplitude_deg: 64.92313694190297
    alpha_midstroke_deg: 30.20254008997304
    flip_phase_deg: -8.734020861266114
    flip_duration: 0.2225
    floquet_multipliers:
    - [-0.09475646321500225, 0.14287606895927907]
    - [-0.09475646321500225, -0.14287606895927907]
    - [0.0010155597858633508, 0.0]
    - [5.6599872631402655e-05, 0.0]
    stable: true
    periodicity_residual: 0.0009078408982087305
  verification: {status: verified, energy_balance_error: 0.0002700483687141218, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.09475646321500225, 0.14287606895927907]
  - [-0.09475646321500225, -0.14287606895927907]
  - [0.0010155597858633508, 0.0]
  - [5.6599872631402655e-05, 0.0]
  arclength: 0.09999999999999964
  newton_iterations: 0
- parameter: 7.169405941395451
  piece: 1
  frequency_hz: 7.1694059414
  initial_state: [0.760007573165724, -0.6100954974245053, 8.756656971702412, 55.73870082925091]
  metrics:
    stroke_amplitude_deg: 44.63037177588185
    mean_lift_N: 0.008658839359049979
    mean_lift_gf: 0.8829558879994676
    mean_drag_N: 0.007171147451513782
    lift_to_drag: 1.2074552109819126
    lift_coefficient: 1.6045191387743942
    aero_power_W: 0.01736344151040284
    damping_power_W: 0.000518285185033121
    input_power_W: 0.017881456891806487
    rotation_amplitude_deg: 64.93584616799879
    alpha_midstroke_deg: 26.025875155294802
    flip_phase_deg: -9.550158926916893
    flip_duration: 0.23025000000000004
    floquet_multipliers:
    - [0.042301224650909755, 0.06557088071334337]
    - [0.042301224650909755, -0.06557088071334337]
    - [-0.00032627699605816533, 0.00032837619693869535]
    - [-0.00032627699605816533, -0.00032837619693869535]
    stable: true
    periodicity_residual: 0.0003737907869483913
  verification: {status: verified, energy_balance_error: -1.5088459016797511e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.042301224650909755, 0.06557088071334337]
  - [0.042301224650909755, -0.06557088071334337]
  - [-0.00032627699605816533, 0.00032837619693869535]
  - [-0.00032627699605816533, -0.00032837619693869535]
  arclength: 0.2999999999999998
  newton_iterations: 0
- parameter: 7.4694059413954506
  piece: 1
  frequency_hz: 7.4694059414
  initial_state: [0.7868730977929209, -0.759764038025128, 12.02527926242295, 50.65602794924122]
  metrics:
    stroke_amplitude_deg: 46.939253143808
    mean_lift_N: 0.010087526961704342
    mean_lift_gf: 1.0286414791701899
    mean_drag_N: 0.008161334501271135
    lift_to_drag: 1.2360143993771118
    lift_coefficient: 1.556871626033274
    aero_power_W: 0.021509682033904094
    damping_power_W: 0.0006480700918797127
    input_power_W: 0.022146404669209703
    rotation_amplitude_deg: 64.97060414823441
    alpha_midstroke_deg: 25.185789123124042
    flip_phase_deg: -11.580612118519472
    flip_duration: 0.20625
    floquet_multipliers:
    - [-0.16648480294441012, 0.05146757147396444]
    - [-0.16648480294441012, -0.05146757147396444]
    - [0.00013962529217690072, 9.693803023328257e-05]
    - [0.00013962529217690072, -9.693803023328257e-05]
    stable: true
    periodicity_residual: 0.0033507677397861388
  verification: {status: verified, energy_balance_error: -0.0005123836913302505, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.16648480294441012, 0.05146757147396444]
  - [-0.16648480294441012, -0.05146757147396444]
  - [0.00013962529217690072, 9.693803023328257e-05]
  - [0.00013962529217690072, -9.693803023328257e-05]
  arclength: 0.5999999999999996
  newton_iterations: 0
- parameter: 7.4694059413954506
  piece: 2
  frequency_hz: 7.4694059414
  initial_state: [0.7868730977929311, -0.7597640380251959, 12.025279262424883, 50.656027949238265]
  metrics:
    stroke_amplitude_deg: 46.939253143808976
    mean_lift_N: 0.010087526961704821
    mean_lift_gf: 1.0286414791702387
    mean_drag_N: 0.008161334501272079
    lift_to_drag: 1.2360143993770276
    lift_coefficient: 1.5568716260332836
    aero_power_W: 0.021509682033907216
    damping_power_W: 0.000648070091879823
    input_power_W: 0.022146404669212263
    rotation_amplitude_deg: 64.97060414823443
    alpha_midstroke_deg: 25.18578912312393
    flip_phase_deg: -11.580612118519918
    flip_duration: 0.20625
    floquet_multipliers:
    - [-0.16641823810578016, 0.05149461057805149]
    - [-0.16641823810578016, -0.05149461057805149]
    - [0.0001395016895611585, 9.721190705324836e-05]
    - [0.0001395016895611585, -9.721190705324836e-05]
    stable: true
    periodicity_residual: 0.0033507643589211406
  verification: {status: verified, energy_balance_error: -0.0005123836913605538, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-11131.31712564094, 0.0]
  - [0.8880504417789882, 0.0]
  - [0.0004764575361664455, 0.0]
  - [-8.746240302404716e-11, 0.0]
  arclength: 0.0
  newton_iterations: 1
- parameter: 7.469475367551439
  piece: 2
  frequency_hz: 7.46947536755
  initial_state: [0.7869882107124739, -0.7605363377847869, 12.047766019844602, 50.6197326144274]
  metrics:
    stroke_amplitude_deg: 46.951112472232744
    mean_lift_N: 0.010093073799427532
    mean_lift_gf: 1.0292070992058993
    mean_drag_N: 0.008171871954867975
    lift_to_drag: 1.2350993573039406
    lift_coefficient: 1.556911932187596
    aero_power_W: 0.021544604057728345
    damping_power_W: 0.0006493404245352315
    input_power_W: 0.022176298015352123
    rotation_amplitude_deg: 64.97099950721496
    alpha_midstroke_deg: 25.184532974608814
    flip_phase_deg: -11.585876018192755
    flip_duration: 0.20600000000000002
    floquet_multipliers:
    - [-0.16663885861906352, 0.05140664547248757]
    - [-0.16663885861906352, -0.05140664547248757]
    - [0.00013947355665106052, 9.653357291430113e-05]
    - [0.00013947355665106052, -9.653357291430113e-05]
    stable: true
    periodicity_residual: 0.004658236192488669
  verification: {status: verified, energy_balance_error: -0.0007957354694294441, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-7907.502442175768, 0.0]
  - [0.8809139764645438, 0.0]
  - [0.00046896354447571135, 0.0]
  - [-1.2780185212669452e-10, 0.0]
  arclength: 0.003125
  newton_iterations: 3
- parameter: 7.469515927838673
  piece: 2
  frequency_hz: 7.46951592784
  initial_state: [0.7870509868510996, -0.7609570464676451, 12.059949555765265, 50.60000559507971]
  metrics:
    stroke_amplitude_deg: 46.95737227888376
    mean_lift_N: 0.010096089499660768
    mean_lift_gf: 1.0295146150480305
    mean_drag_N: 0.008177679750604412
    lift_to_drag: 1.2345909607079644
    lift_coefficient: 1.5569450167072827
    aero_power_W: 0.021563786508656434
    damping_power_W: 0.0006500278262513335
    input_power_W: 0.022192702793659175
    rotation_amplitude_deg: 64.97113190748878
    alpha_midstroke_deg: 25.184078202553465
    flip_phase_deg: -11.588798718432313
    flip_duration: 0.20587500000000003
    floquet_multipliers:
    - [-0.16666676003689718, 0.05140063701063489]
    - [-0.16666676003689718, -0.05140063701063489]
    - [0.00013930900129102152, 9.650763470254095e-05]
    - [0.00013930900129102152, -9.650763470254095e-05]
    stable: true
    periodicity_residual: 0.005372190772470646
  verification: {status: verified, energy_balance_error: -0.0009512830160833337, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-3648.9448880035548, 0.0]
  - [0.8646613784285835, 0.0]
  - [0.0004447424671375337, 0.0]
  - [-2.9356871324848606e-10, 0.0]
  arclength: 0.00515625
  newton_iterations: 3
- parameter: 7.472156552838673
  piece: 2
  frequency_hz: 7.47215655284
  initial_state: [0.7867272473217992, -0.7519675151345019, 11.783016054617388, 51.22049954554183]
  metrics:
    stroke_amplitude_deg: 46.83322798888634
    mean_lift_N: 0.010038147114087775
    mean_lift_gf: 1.0236061360492905
    mean_drag_N: 0.008043205333760217
    lift_to_drag: 1.2480282048692792
    lift_coefficient: 1.5551275570947156
    aero_power_W: 0.021135022019581264
    damping_power_W: 0.0006348928727078806
    input_power_W: 0.02183133357957637
    rotation_amplitude_deg: 64.9640175491978
    alpha_midstroke_deg: 25.183963932637823
    flip_phase_deg: -11.53522744690764
    flip_duration: 0.20825000000000002
    floquet_multipliers:
    - [-0.1660150135920596, 0.05089427999951693]
    - [-0.1660150135920596, -0.05089427999951693]
    - [0.00014137947424483786, 9.940907334642031e-05]
    - [0.00014137947424483786, -9.940907334642031e-05]
    stable: true
    periodicity_residual: 0.01548174516139118
  verification: {status: verified, energy_balance_error: 0.0028133273243868663, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [6098.046019980169, 0.0]
  - [1.2580526088341288, 0.0]
  - [0.0007859943601143428, 0.0]
  - [8.410317905155631e-11, 0.0]
  arclength: 0.007796875
  newton_iterations: 9
- parameter: 7.472190027496838
  piece: 2
  frequency_hz: 7.4721900275
  initial_state: [0.7867062697159923, -0.7517939551104558, 11.778008402130059, 51.22937173712351]
  metrics:
    stroke_amplitude_deg: 46.83034598458747
    mean_lift_N: 0.010036879613391763
    mean_lift_gf: 1.0234768869483222
    mean_drag_N: 0.008040541804766661
    lift_to_drag: 1.2482839909422043
    lift_coefficient: 1.555108651208122
    aero_power_W: 0.021126567375899404
    damping_power_W: 0.0006345831492216273
    input_power_W: 0.02182407677152801
    rotation_amplitude_deg: 64.9638188482758
    alpha_midstroke_deg: 25.184258671322198
    flip_phase_deg: -11.534104787254941
    flip_duration: 0.20825000000000002
    floquet_multipliers:
    - [4857.340114410809, 0.0]
    - [1.3234337492711674, 0.0]
    - [0.0008175915634221025, 0.0]
    - [9.695337181234424e-11, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.002883340590566118, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [4857.340114410809, 0.0]
  - [1.3234337492711674, 0.0]
  - [0.0008175915634221025, 0.0]
  - [9.695337181234424e-11, 0.0]
  arclength: 0.0085890625
  newton_iterations: 2
- parameter: 7.47226103954297
  piece: 2
  frequency_hz: 7.47226103954
  initial_state: [0.786676016956313, -0.7515298347075489, 11.77038989042885, 51.2431674176314]
  metrics:
    stroke_amplitude_deg: 46.825948746428004
    mean_lift_N: 0.010034958980782882
    mean_lift_gf: 1.0232810369272771
    mean_drag_N: 0.008036368445115474
    lift_to_drag: 1.2486932436357066
    lift_coefficient: 1.5550735379106118
    aero_power_W: 0.021113400074078855
    damping_power_W: 0.000634101399784528
    input_power_W: 0.021812813787551115
    rotation_amplitude_deg: 64.9634928205831
    alpha_midstroke_deg: 25.184713507245213
    flip_phase_deg: -11.532420561140807
    flip_duration: 0.20812500000000003
    floquet_multipliers:
    - [2555.934290189345, 0.0]
    - [1.6113457716104767, 0.0]
    - [0.000927019391394332, 0.0]
    - [1.3489552495476978e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0029942177255923986, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [2555.934290189345, 0.0]
  - [1.6113457716104767, 0.0]
  - [0.000927019391394332, 0.0]
  - [1.3489552495476978e-10, 0.0]
  arclength: 0.009856562499999999
  newton_iterations: 3
- parameter: 7.472337448739641
  piece: 2
  frequency_hz: 7.47233744874
  initial_state: [0.7866622891283573, -0.7513839255694609, 11.766182292666715, 51.25132023638024]
  metrics:
    stroke_amplitude_deg: 46.82349617341905
    mean_lift_N: 0.010033914369219188
    mean_lift_gf: 1.0231745161925008
    mean_drag_N: 0.008033838556471003
    lift_to_drag: 1.248956435792102
    lift_coefficient: 1.5550427500774822
    aero_power_W: 0.021105554499703087
    damping_power_W: 0.0006338150752318571
    input_power_W: 0.021806181251125288
    rotation_amplitude_deg: 64.96327899092152
    alpha_midstroke_deg: 25.184950011562886
    flip_phase_deg: -11.53153480827943
    flip_duration: 0.20812500000000003
    floquet_multipliers:
    - [416.4648737445769, 0.0]
    - [4.779321503946176, 0.0]
    - [0.0012631507288980036, 0.0]
    - [2.0576205210012173e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0030638870428950824, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [416.4648737445769, 0.0]
  - [4.779321503946176, 0.0]
  - [0.0012631507288980036, 0.0]
  - [2.0576205210012173e-10, 0.0]
  arclength: 0.010680437499999999
  newton_iterations: 3
- parameter: 7.4723819636750815
  piece: 2
  frequency_hz: 7.47238196368
  initial_state: [0.7866623476230604, -0.7513583918530785, 11.76544605195334, 51.25318707560107]
  metrics:
    stroke_amplitude_deg: 46.82304694767877
    mean_lift_N: 0.010033745709257129
    mean_lift_gf: 1.0231573176627216
    mean_drag_N: 0.008033207413948237
    lift_to_drag: 1.2490335668210573
    lift_coefficient: 1.5550279219582464
    aero_power_W: 0.02110369930646938
    damping_power_W: 0.0006337477922346007
    input_power_W: 0.02180467636325482
    rotation_amplitude_deg: 64.96321705597612
    alpha_midstroke_deg: 25.18497056870013
    flip_phase_deg: -11.53141722008544
    flip_duration: 0.20812500000000003
    floquet_multipliers:
    - [-0.16589389463791104, 0.05087735446737806]
    - [-0.16589389463791104, -0.05087735446737806]
    - [0.00014137997274623305, 9.992503182497804e-05]
    - [0.00014137997274623305, -9.992503182497804e-05]
    stable: true
    periodicity_residual: 0.01673310019011602
  verification: {status: verified, energy_balance_error: 0.003083249823608173, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-734.670725622569, 0.0]
  - [-1.163639126657321, 0.0]
  - [0.0021463474833230446, 0.0]
  - [2.822840747114171e-10, 0.0]
  arclength: 0.010948196875
  newton_iterations: 3
- parameter: 7.472428671802193
  piece: 2
  frequency_hz: 7.4724286718
  initial_state: [0.7866682965837075, -0.7513751572183952, 11.765929561932328, 51.25303234214511]
  metrics:
    stroke_amplitude_deg: 46.82329294689758
    mean_lift_N: 0.010033891047521004
    mean_lift_gf: 1.0231721380411256
    mean_drag_N: 0.00803316224231014
    lift_to_drag: 1.2490586826036147
    lift_coefficient: 1.5550146665846343
    aero_power_W: 0.02110374053006586
    damping_power_W: 0.0006337500021323018
    input_power_W: 0.021804825132004345
    rotation_amplitude_deg: 64.96319935055669
    alpha_midstroke_deg: 25.206251053631117
    flip_phase_deg: -11.53158562220745
    flip_duration: 0.20812500000000003
    floquet_multipliers:
    - [-0.16586523236971293, 0.05087803668207702]
    - [-0.16586523236971293, -0.05087803668207702]
    - [0.00014129817335267102, 0.000100075939781366]
    - [0.00014129817335267102, -0.000100075939781366]
    stable: true
    periodicity_residual: 0.016738993026065168
  verification: {status: verified, energy_balance_error: 0.0030880596105929397, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-1926.6296318878847, 0.0]
  - [0.1614587618480408, 0.0]
  - [-0.0037222657854428624, 0.0]
  - [4.4762155600210507e-10, 0.0]
  arclength: 0.01112224046875
  newton_iterations: 3
- parameter: 7.472478029451976
  piece: 2
  frequency_hz: 7.47247802945
  initial_state: [0.7866807708332991, -0.7514386468526059, 11.767760829977181, 51.25064719075967]
  metrics:
    stroke_amplitude_deg: 46.82430656724953
    mean_lift_N: 0.010034383285230092
    mean_lift_gf: 1.023222332318385
    mean_drag_N: 0.00803376275448511
    lift_to_drag: 1.2490265883975813
    lift_coefficient: 1.5550030827854973
    aero_power_W: 0.021105872380199894
    damping_power_W: 0.0006338288186802722
    input_power_W: 0.02180679758760961
    rotation_amplitude_deg: 64.96323063469544
    alpha_midstroke_deg: 25.20482622400327
    flip_phase_deg: -11.532070069447208
    flip_duration: 0.20812500000000003
    floquet_multipliers:
    - [-3197.5376087389955, 0.0]
    - [0.47733624167028116, 0.0]
    - [-0.00029942440544266773, 0.0]
    - [1.1327344902850134e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0030768565838189444, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [-3197.5376087389955, 0.0]
  - [0.47733624167028116, 0.0]
  - [-0.00029942440544266773, 0.0]
  - [1.1327344902850134e-09, 0.0]
  arclength: 0.011348497140624999
  newton_iterations: 2
- parameter: 7.472525636378909
  piece: 2
  frequency_hz: 7.47252563638
  initial_state: [0.7866985395318252, -0.7515422438214889, 11.770749740404765, 51.246291321243085]
  metrics:
    stroke_amplitude_deg: 46.82598146258692
    mean_lift_N: 0.01003517129816039
    mean_lift_gf: 1.0233026872744913
    mean_drag_N: 0.008034941620812587
    lift_to_drag: 1.2489414076347098
    lift_coefficient: 1.5549941384427854
    aero_power_W: 0.021109860760595574
    damping_power_W: 0.0006339756247067531
    input_power_W: 0.021810379199474872
    rotation_amplitude_deg: 64.96330660337364
    alpha_midstroke_deg: 25.203506087103197
    flip_phase_deg: -11.532820757310324
    flip_duration: 0.20812500000000003
    floquet_multipliers:
    - [-4468.739439868232, 0.0]
    - [0.6121953788062195, 0.0]
    - [8.302969273058876e-05, 0.0]
    - [-2.2772281572518492e-09, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.003050970070898503, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [-4468.739439868232, 0.0]
  - [0.6121953788062195, 0.0]
  - [8.302969273058876e-05, 0.0]
  - [-2.2772281572518492e-09, 0.0]
  arclength: 0.011710507815624998
  newton_iterations: 3
- parameter: 7.4725699838086435
  piece: 2
  frequency_hz: 7.47256998381
  initial_state: [0.7867199589774159, -0.7516745653640196, 11.774568615689617, 51.24049722993187]
  metrics:
    stroke_amplitude_deg: 46.82813114606047
    mean_lift_N: 0.010036170021295787
    mean_lift_gf: 1.0234045286918354
    mean_drag_N: 0.008036546708417245
    lift_to_drag: 1.2488162373005554
    lift_coefficient: 1.5549876606098232
    aero_power_W: 0.02111521009372203
    damping_power_W: 0.0006341722837558071
    input_power_W: 0.021815134853610155
    rotation_amplitude_deg: 64.96341512069056
    alpha_midstroke_deg: 25.20232045039256
    flip_phase_deg: -11.533759508562193
    flip_duration: 0.20825000000000002
    floquet_multipliers:
    - [-5715.756117391366, 0.0]
    - [0.6847660826780748, 0.0]
    - [0.0002264533786594575, 0.0]
    - [-5.823985194819422e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.003014076079453498, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [-5715.756117391366, 0.0]
  - [0.6847660826780748, 0.0]
  - [0.0002264533786594575, 0.0]
  - [-5.823985194819422e-10, 0.0]
  arclength: 0.012181121693124998
  newton_iterations: 3
- parameter: 7.47261528492092
  piece: 2
  frequency_hz: 7.47261528492
  initial_state: [0.7867465034578036, -0.7518439017920653, 11.779457449847907, 51.23292410137609]
  metrics:
    stroke_amplitude_deg: 46.83088956969566
    mean_lift_N: 0.010037442529201876
    mean_lift_gf: 1.0235342883861334
    mean_drag_N: 0.008038670046422138
    lift_to_drag: 1.24864467271789
    lift_coefficient: 1.5549827662554183
    aero_power_W: 0.021122234557751057
    damping_power_W: 0.0006344304231564042
    input_power_W: 0.02182134670410126
    rotation_amplitude_deg: 64.96356062830971
    alpha_midstroke_deg: 25.201151248882162
    flip_phase_deg: -11.534946747076646
    flip_duration: 0.20825000000000002
    floquet_multipliers:
    - [-7069.887977762064, 0.0]
    - [0.7334159727755867, 0.0]
    - [0.0003070365280933835, 0.0]
    - [-3.2386555359742866e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0029641490083487892, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [-7069.887977762064, 0.0]
  - [0.7334159727755867, 0.0]
  - [0.0003070365280933835, 0.0]
  - [-3.2386555359742866e-10, 0.0]
  arclength: 0.012792919733874999
  newton_iterations: 2
- parameter: 7.472673922143489
  piece: 2
  frequency_hz: 7.47267392214
  initial_state: [0.7867874694043786, -0.7521111999997069, 11.787177701445014, 51.22079623129825]
  metrics:
    stroke_amplitude_deg: 46.83525278906409
    mean_lift_N: 0.010039445406843648
    mean_lift_gf: 1.023738525066526
    mean_drag_N: 0.008042100424112355
    lift_to_drag: 1.2483611093368994
    lift_coefficient: 1.5549788728923244
    aero_power_W: 0.02113352722944818
    damping_power_W: 0.000634845417537926
    input_power_W: 0.021831294604325664
    rotation_amplitude_deg: 64.96379506299282
    alpha_midstroke_deg: 25.199700653392995
    flip_phase_deg: -11.536804755414563
    flip_duration: 0.20812500000000003
    floquet_multipliers:
    - [-8959.769293198598, 0.0]
    - [0.7751944554257391, 0.0]
    - [0.00036844605938737363, 0.0]
    - [-1.9938471837945637e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0028821908402579003, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [-8959.769293198598, 0.0]
  - [0.7751944554257391, 0.0]
  - [0.00036844605938737363, 0.0]
  - [-1.9938471837945637e-10, 0.0]
  arclength: 0.013771796599074999
  newton_iterations: 2
- parameter: 7.472749993195878
  piece: 2
  frequency_hz: 7.4727499932
  initial_state: [0.786851095594421, -0.7525337268414365, 11.79938785002369, 51.20140907731856]
  metrics:
    stroke_amplitude_deg: 46.842163759663734
    mean_lift_N: 0.010042601919646014
    mean_lift_gf: 1.0240603997946305
    mean_drag_N: 0.008047625183303125
    lift_to_drag: 1.2478963285320472
    lift_coefficient: 1.5549771708339257
    aero_power_W: 0.021151653609651506
    damping_power_W: 0.0006355118081225502
    input_power_W: 0.021847207852543227
    rotation_amplitude_deg: 64.96416567587285
    alpha_midstroke_deg: 25.19792279916842
    flip_phase_deg: -11.539721656034095
    flip_duration: 0.208
    floquet_multipliers:
    - [-11621.080509706757, 0.0]
    - [0.8111440407298757, 0.0]
    - [0.0004156724925352975, 0.0]
    - [-1.2914445841885865e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0027482887137992755, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [-11621.080509706757, 0.0]
  - [0.8111440407298757, 0.0]
  - [0.0004156724925352975, 0.0]
  - [-1.2914445841885865e-10, 0.0]
  arclength: 0.015337999583395
  newton_iterations: 3
- parameter: 7.472832094960344
  piece: 2
  frequency_hz: 7.47283209496
  initial_state: [0.7869320728000755, -0.7530779390907044, 11.815123897070318, 51.176242884708174]
  metrics:
    stroke_amplitude_deg: 46.851095692222806
    mean_lift_N: 0.010046661351198447
    mean_lift_gf: 1.0244743466115795
    mean_drag_N: 0.0080548433339771
    lift_to_drag: 1.2472820307776094
    lift_coefficient: 1.5549784759568512
    aero_power_W: 0.02117528605798088
    damping_power_W: 0.0006363813960323106
    input_power_W: 0.021867894291975346
    rotation_amplitude_deg: 64.96463334575584
    alpha_midstroke_deg: 25.196121257739968
    flip_phase_deg: -11.543460544243947
    flip_duration: 0.20775000000000002
    floquet_multipliers:
    - [-14712.579875583764, 0.0]
    - [0.8357338386622353, 0.0]
    - [0.0004457634691346604, 0.0]
    - [-9.299666267432892e-11, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0025712049460011083, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [-14712.579875583764, 0.0]
  - [0.8357338386622353, 0.0]
  - [0.0004457634691346604, 0.0]
  - [-9.299666267432892e-11, 0.0]
  arclength: 0.017374063463011003
  newton_iterations: 2
- parameter: 7.472945236101714
  piece: 2
  frequency_hz: 7.4729452361
  initial_state: [0.7870600129423558, -0.7539434274478181, 11.840166761687888, 51.13602835996655]
  metrics:
    stroke_amplitude_deg: 46.865350750269776
    mean_lift_N: 0.010053109350024727
    mean_lift_gf: 1.0251318595060217
    mean_drag_N: 0.00806644886084787
    lift_to_drag: 1.2462868758543195
    lift_coefficient: 1.5549829624785438
    aero_power_W: 0.02121325604222371
    damping_power_W: 0.000637780676755375
    input_power_W: 0.02190103603990201
    rotation_amplitude_deg: 64.96534519752775
    alpha_midstroke_deg: 25.19386643472383
    flip_phase_deg: -11.549374216350566
    flip_duration: 0.20750000000000002
    floquet_multipliers:
    - [-19032.410658224522, 0.0]
    - [0.853808512299839, 0.0]
    - [0.00046666398239055814, 0.0]
    - [-6.282857824499727e-11, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00228296601274162, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [-19032.410658224522, 0.0]
  - [0.853808512299839, 0.0]
  - [0.00046666398239055814, 0.0]
  - [-6.282857824499727e-11, 0.0]
  arclength: 0.020631765670396606
  newton_iterations: 2
- parameter: 7.473108673551942
  piece: 2
  frequency_hz: 7.47310867355
  initial_state: [0.7872636398169051, -0.7553233958488699, 11.880127068100194, 51.07176181923034]
  metrics:
    stroke_amplitude_deg: 46.88817138521749
    mean_lift_N: 0.010063401623790819
    mean_lift_gf: 1.0261813793487908
    mean_drag_N: 0.00808512385682711
    lift_to_drag: 1.244681194994093
    lift_coefficient: 1.55499210873615
    aero_power_W: 0.021274395970730588
    damping_power_W: 0.0006400395309038871
    input_power_W: 0.021954236664482988
    rotation_amplitude_deg: 64.96639424812197
    alpha_midstroke_deg: 25.19110440589057
    flip_phase_deg: -11.55877061124867
    flip_duration: 0.20700000000000002
    floquet_multipliers:
    - [-24213.983657400673, 0.0]
    - [0.8623686745968809, 0.0]
    - [0.0004757245056094392, 0.0]
    - [-4.9537005281213026e-11, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0018129149037052397, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [-24213.983657400673, 0.0]
  - [0.8623686745968809, 0.0]
  - [0.0004757245056094392, 0.0]
  - [-4.9537005281213026e-11, 0.0]
  arclength: 0.025844089202213573
  newton_iterations: 3
- parameter: 7.473315196794981
  piece: 2
  frequency_hz: 7.47331519679
  initial_state: [0.7875280980474758, -0.757113109297114, 11.93200929201787, 50.98836165460554]
  metrics:
    stroke_amplitude_deg: 46.917933260595504
    mean_lift_N: 0.010076776753898236
    mean_lift_gf: 1.027545263050913
    mean_drag_N: 0.0081095002446607
    lift_to_drag: 1.2425891176873436
    lift_coefficient: 1.5549981002575308
    aero_power_W: 0.02135440081965945
    damping_power_W: 0.000643006136994586
    input_power_W: 0.022023610250235724
    rotation_amplitude_deg: 64.96760642088391
    alpha_midstroke_deg: 25.188339117651818
    flip_phase_deg: -11.57096789038935
    flip_duration: 0.20650000000000002
    floquet_multipliers:
    - [-27083.962287869264, 0.0]
    - [0.8606675751377743, 0.0]
    - [0.00047141802603329914, 0.0]
    - [-4.2249225502854347e-11, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0011897819332961784, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [-27083.962287869264, 0.0]
  - [0.8606675751377743, 0.0]
  - [0.00047141802603329914, 0.0]
  - [-4.2249225502854347e-11, 0.0]
  arclength: 0.03262010979357563
  newton_iterations: 2
- parameter: 7.473667639572548
  piece: 2
  frequency_hz: 7.47366763957
  initial_state: [0.7879476245810716, -0.7599530290517076, 12.014469194780778, 50.85577915950719]
  metrics:
    stroke_amplitude_deg: 46.96561451996602
    mean_lift_N: 0.010098094009336126
    mean_lift_gf: 1.0297190181495337
    mean_drag_N: 0.008148345826864498
    lift_to_drag: 1.2392814718348664
    lift_coefficient: 1.554978545164221
    aero_power_W: 0.021482542822656835
    damping_power_W: 0.0006477826448681484
    input_power_W: 0.0221342542556965
    rotation_amplitude_deg: 64.96919634676462
    alpha_midstroke_deg: 25.184914543695214
    flip_phase_deg: -11.590355345268977
    flip_duration: 0.20550000000000002
    floquet_multipliers:
    - [-21345.147058601342, 0.0]
    - [0.8438178152995415, 0.0]
    - [0.00044915110629564883, 0.0]
    - [-5.7838537504689296e-11, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0001774981043468563, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [-21345.147058601342, 0.0]
  - [0.8438178152995415, 0.0]
  - [0.00044915110629564883, 0.0]
  - [-5.7838537504689296e-11, 0.0]
  arclength: 0.04346174273975492
  newton_iterations: 3
- parameter: 7.473914020299858
  piece: 2
  frequency_hz: 7.4739140203
  initial_state: [0.7882063306366557, -0.7617372518872904, 12.066428751364592, 50.771463636181444]
  metrics:
    stroke_amplitude_deg: 46.9958321629163
    mean_lift_N: 0.010111550321573732
    mean_lift_gf: 1.0310911801250917
    mean_drag_N: 0.008172769534272088
    lift_to_drag: 1.2372244536165453
    lift_coefficient: 1.5549464442396264
    aero_power_W: 0.02156358309221941
    damping_power_W: 0.0006508195152454269
    input_power_W: 0.022203966036610293
    rotation_amplitude_deg: 64.96992494524254
    alpha_midstroke_deg: 25.18306570649854
    flip_phase_deg: -11.602550761262352
    flip_duration: 0.204875
    floquet_multipliers:
    - [-0.16787484812969194, 0.04999157737760306]
    - [-0.16787484812969194, -0.04999157737760306]
    - [0.00013916674724068, 9.48371751135364e-05]
    - [0.00013916674724068, -9.48371751135364e-05]
    stable: true
    periodicity_residual: 0.0023480789398512623
  verification: {status: verified, energy_balance_error: -0.00047003183293181037, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-11370.793871230364, 0.0]
  - [0.8297311441638242, 0.0]
  - [0.0004310398051993534, 0.0]
  - [-1.0915494574186041e-10, 0.0]
  arclength: 0.05050880415477146
  newton_iterations: 3
- parameter: 7.519515927838673
  piece: 3
  frequency_hz: 7.51951592784
  initial_state: [0.7933381644795842, -0.7831764733040125, 12.575907658848232, 50.39184668064266]
  metrics:
    stroke_amplitude_deg: 47.4221288465083
    mean_lift_N: 0.010353347991122709
    mean_lift_gf: 1.055747680515029
    mean_drag_N: 0.008318460089988404
    lift_to_drag: 1.2446231488906672
    lift_coefficient: 1.544726237360431
    aero_power_W: 0.022243694709288102
    damping_power_W: 0.0006743685026998587
    input_power_W: 0.022903746659175293
    rotation_amplitude_deg: 64.96974454618271
    alpha_midstroke_deg: 25.18731082057775
    flip_phase_deg: -11.848947580438454
    flip_duration: 0.1975
    floquet_multipliers:
    - [-0.18279089385252978, 0.03264697894658283]
    - [-0.18279089385252978, -0.03264697894658283]
    - [0.00014782584612961608, 4.384195177243465e-05]
    - [0.00014782584612961608, -4.384195177243465e-05]
    stable: true
    periodicity_residual: 0.0028239735769265534
  verification: {status: verified, energy_balance_error: -0.000625074710513877, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [6653.371938620773, 0.0]
  - [0.8673100178788752, 0.0]
  - [0.0005320075357841774, 0.0]
  - [1.3659274584132312e-10, 0.0]
  arclength: 0.0
  newton_iterations: 1
- parameter: 7.5200724970100055
  piece: 3
  frequency_hz: 7.52007249701
  initial_state: [0.793969130138608, -0.7862065330471402, 12.666358597792456, 50.275567185799204]
  metrics:
    stroke_amplitude_deg: 47.48199412515618
    mean_lift_N: 0.010378581380625805
    mean_lift_gf: 1.0583207701534985
    mean_drag_N: 0.00836194865625276
    lift_to_drag: 1.2411677956028921
    lift_coefficient: 1.5443602380124029
    aero_power_W: 0.022391737300777082
    damping_power_W: 0.0006800992591640032
    input_power_W: 0.023030224472748505
    rotation_amplitude_deg: 64.97176135738847
    alpha_midstroke_deg: 25.135497178020806
    flip_phase_deg: -11.868257043593042
    flip_duration: 0.1965
    floquet_multipliers:
    - [-0.18341337779826794, 0.032167858016759455]
    - [-0.18341337779826794, -0.032167858016759455]
    - [0.00014817948419368847, 3.8344645476373425e-05]
    - [0.00014817948419368847, -3.8344645476373425e-05]
    stable: true
    periodicity_residual: 0.007677727322677132
  verification: {status: verified, energy_balance_error: -0.0018068467913466997, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [9805.47798037003, 0.0]
  - [0.7343594792623221, 0.0]
  - [0.0003757616172649678, 0.0]
  - [1.5512021425678376e-10, 0.0]
  arclength: 0.0125
  newton_iterations: 3
- parameter: 7.520289817175048
  piece: 3
  frequency_hz: 7.52028981718
  initial_state: [0.794181299814848, -0.7871509372579775, 12.694499535388509, 50.24187429121542]
  metrics:
    stroke_amplitude_deg: 47.501454606311206
    mean_lift_N: 0.0103866241049876
    mean_lift_gf: 1.0591408997963219
    mean_drag_N: 0.008375438346893428
    lift_to_drag: 1.240129014720782
    lift_coefficient: 1.5442016507679388
    aero_power_W: 0.022438042708788245
    damping_power_W: 0.0006819208870968083
    input_power_W: 0.023069741827398193
    rotation_amplitude_deg: 64.97224874090114
    alpha_midstroke_deg: 25.13754360462957
    flip_phase_deg: -11.874307362699241
    flip_duration: 0.19625
    floquet_multipliers:
    - [-0.18343791324043496, 0.032111609647743684]
    - [-0.18343791324043496, -0.032111609647743684]
    - [0.0001480415256493716, 3.7835839438838535e-05]
    - [0.0001480415256493716, -3.7835839438838535e-05]
    stable: true
    periodicity_residual: 0.009134899304320227
  verification: {status: verified, energy_balance_error: -0.0021769540752821057, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [4801.79716419375, 0.0]
  - [0.7356469570117927, 0.0]
  - [0.00036526426836922486, 0.0]
  - [3.202192471466251e-10, 0.0]
  arclength: 0.0165625
  newton_iterations: 3
- parameter: 7.520397751888595
  piece: 3
  frequency_hz: 7.52039775189
  initial_state: [0.7943109656526017, -0.7876646116409171, 12.709825680571374, 50.225746037939444]
  metrics:
    stroke_amplitude_deg: 47.512775167472924
    mean_lift_N: 0.010391083876794936
    mean_lift_gf: 1.0595956699581341
    mean_drag_N: 0.00838285212739139
    lift_to_drag: 1.2395642579500534
    lift_coefficient: 1.5440842893331894
    aero_power_W: 0.022463506436587878
    damping_power_W: 0.0006829530936548907
    input_power_W: 0.023091405990275864
    rotation_amplitude_deg: 64.97241600395022
    alpha_midstroke_deg: 25.138775586551347
    flip_phase_deg: -11.877487125310749
    flip_duration: 0.19625
    floquet_multipliers:
    - [-0.18358301231681384, 0.03201651368890773]
    - [-0.18358301231681384, -0.03201651368890773]
    - [0.00014809742764336427, 3.661031172558665e-05]
    - [0.00014809742764336427, -3.661031172558665e-05]
    stable: true
    periodicity_residual: 0.0099062888745459
  verification: {status: verified, energy_balance_error: -0.0023841571184573624, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [895.0990224361533, 0.0]
  - [0.8114770585721204, 0.0]
  - [0.00040364937681342634, 0.0]
  - [1.4061946967319884e-09, 0.0]
  arclength: 0.019203125
  newton_iterations: 3
- parameter: 7.523830564388595
  piece: 3
  frequency_hz: 7.52383056439
  initial_state: [0.793260139222255, -0.7816820698554108, 12.518320765701485, 50.52329724872424]
  metrics:
    stroke_amplitude_deg: 47.40081250426362
    mean_lift_N: 0.010349067043437382
    mean_lift_gf: 1.055311145338865
    mean_drag_N: 0.008279682620920676
    lift_to_drag: 1.249935235112502
    lift_coefficient: 1.5437045563289047
    aero_power_W: 0.02213352837419941
    damping_power_W: 0.0006701226242753173
    input_power_W: 0.02282184498142572
    rotation_amplitude_deg: 64.96692558763935
    alpha_midstroke_deg: 25.14778399673258
    flip_phase_deg: -11.849881803524967
    flip_duration: 0.19775
    floquet_multipliers:
    - [-0.18347781446222966, 0.03117755448258012]
    - [-0.18347781446222966, -0.03117755448258012]
    - [0.0001489507207163443, 4.0448053676549706e-05]
    - [0.0001489507207163443, -4.0448053676549706e-05]
    stable: true
    periodicity_residual: 0.0034041897551942775
  verification: {status: verified, energy_balance_error: 0.0007972178833831879, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [37818.789173251076, 0.0]
  - [0.7475206582314043, 0.0]
  - [0.0004247762705784391, 0.0]
  - [3.7366550407617605e-11, 0.0]
  arclength: 0.0226359375
  newton_iterations: 4
- parameter: 7.523955031419457
  piece: 3
  frequency_hz: 7.52395503142
  initial_state: [0.7933745392133111, -0.782244652508162, 12.5350251198486, 50.50146804940141]
  metrics:
    stroke_amplitude_deg: 47.411742153846774
    mean_lift_N: 0.010353779406675343
    mean_lift_gf: 1.0557916726583843
    mean_drag_N: 0.008287620587786558
    lift_to_drag: 1.2493066371708277
    lift_coefficient: 1.5436444252867758
    aero_power_W: 0.02216044214027053
    damping_power_W: 0.0006711485211794329
    input_power_W: 0.02284512335101171
    rotation_amplitude_deg: 64.96743563763785
    alpha_midstroke_deg: 25.148950823016214
    flip_phase_deg: -11.853524385683148
    flip_duration: 0.19775
    floquet_multipliers:
    - [41557.15129591498, 0.0]
    - [0.7352284502176376, 0.0]
    - [0.0004097752978463209, 0.0]
    - [2.8068203530636463e-11, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.000592366666348015, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [41557.15129591498, 0.0]
  - [0.7352284502176376, 0.0]
  - [0.0004097752978463209, 0.0]
  - [2.8068203530636463e-11, 0.0]
  arclength: 0.024867265625000003
  newton_iterations: 2
- parameter: 7.524167278300588
  piece: 3
  frequency_hz: 7.5241672783
  initial_state: [0.793559937839753, -0.7831510602100025, 12.561935300524878, 50.46647743435138]
  metrics:
    stroke_amplitude_deg: 47.42940780030527
    mean_lift_N: 0.010361401299899866
    mean_lift_gf: 1.0565688894678475
    mean_drag_N: 0.008300390843854477
    lift_to_drag: 1.2483028202908468
    lift_coefficient: 1.543543157007108
    aero_power_W: 0.022203850866452223
    damping_power_W: 0.00067280530326202
    input_power_W: 0.022882645512238464
    rotation_amplitude_deg: 64.96821432466716
    alpha_midstroke_deg: 25.15073560406263
    flip_phase_deg: -11.859423471276346
    flip_duration: 0.1975
    floquet_multipliers:
    - [46073.38122058184, 0.0]
    - [0.7204348918078515, 0.0]
    - [0.0003893820430019148, 0.0]
    - [3.619714279463631e-11, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00026174169944716464, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [46073.38122058184, 0.0]
  - [0.7204348918078515, 0.0]
  - [0.0003893820430019148, 0.0]
  - [3.619714279463631e-11, 0.0]
  arclength: 0.028437390625000003
  newton_iterations: 2
- parameter: 7.524538809112942
  piece: 3
  frequency_hz: 7.52453880911
  initial_state: [0.7938623881690703, -0.7846140481453839, 12.605367540163744, 50.41050882569208]
  metrics:
    stroke_amplitude_deg: 47.45808923198453
    mean_lift_N: 0.010373779079277456
    mean_lift_gf: 1.0578310716990467
    mean_drag_N: 0.008320955460829546
    lift_to_drag: 1.2467052765889046
    lift_coefficient: 1.5433673057125106
    aero_power_W: 0.022274051270547837
    damping_power_W: 0.0006754907527520002
    input_power_W: 0.022943265904064043
    rotation_amplitude_deg: 64.96937358405245
    alpha_midstroke_deg: 25.153431359745724
    flip_phase_deg: -11.868985563964067
    flip_duration: 0.197
    floquet_multipliers:
    - [48992.05341797853, 0.0]
    - [0.6985671762200133, 0.0]
    - [0.0003600673363471492, 0.0]
    - [3.443679614323154e-11, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0002735495139200047, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [48992.05341797853, 0.0]
  - [0.6985671762200133, 0.0]
  - [0.0003600673363471492, 0.0]
  - [3.443679614323154e-11, 0.0]
  arclength: 0.034149590625000004
  newton_iterations: 2
- parameter: 7.525201278078335
  piece: 3
  frequency_hz: 7.52520127808
  initial_state: [0.7943596674511874, -0.7869693653888977, 12.675317385361813, 50.321965769549074]
  metrics:
    stroke_amplitude_deg: 47.50488779670612
    mean_lift_N: 0.01039388835474326
    mean_lift_gf: 1.0598816471214185
    mean_drag_N: 0.00835399515109238
    lift_to_drag: 1.24418175576558
    lift_coefficient: 1.5430421313893914
    aero_power_W: 0.022387542638836824
    damping_power_W: 0.0006798526747860459
    input_power_W: 0.023041076905118293
    rotation_amplitude_deg: 64.97102511504737
    alpha_midstroke_deg: 25.15747503293
    flip_phase_deg: -11.884481976483652
    flip_duration: 0.19625
    floquet_multipliers:
    - [40537.74324401536, 0.0]
    - [0.6717402679196449, 0.0]
    - [0.00032245244196961735, 0.0]
    - [4.8944820704179506e-11, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0011422386467852018, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [40537.74324401536, 0.0]
  - [0.6717402679196449, 0.0]
  - [0.00032245244196961735, 0.0]
  - [4.8944820704179506e-11, 0.0]
  arclength: 0.043289110625
  newton_iterations: 2
- parameter: 7.525765170346239
  piece: 3
  frequency_hz: 7.52576517035
  initial_state: [0.7947667027878794, -0.7888313928734558, 12.730674373428055, 50.254018834456296]
  metrics:
    stroke_amplitude_deg: 47.542638242728806
    mean_lift_N: 0.0104099684781968
    mean_lift_gf: 1.0615213633806448
    mean_drag_N: 0.008380114813088597
    lift_to_drag: 1.2422226557013094
    lift_coefficient: 1.5427448459645243
    aero_power_W: 0.022477831094823736
    damping_power_W: 0.0006833519089396086
    input_power_W: 0.023118690619613143
    rotation_amplitude_deg: 64.97214555081788
    alpha_midstroke_deg: 25.160574578872584
    flip_phase_deg: -11.896721331317805
    flip_duration: 0.1955
    floquet_multipliers:
    - [22350.777553856027, 0.0]
    - [0.6599367081106501, 0.0]
    - [0.000301570342417656, 0.0]
    - [8.468849480522844e-11, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0018380099828903156, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [22350.777553856027, 0.0]
  - [0.6599367081106501, 0.0]
  - [0.000301570342417656, 0.0]
  - [8.468849480522844e-11, 0.0]
  arclength: 0.050600726625
  newton_iterations: 3
- parameter: 7.52611444290713
  piece: 3
  frequency_hz: 7.52611444291
  initial_state: [0.7950304670869651, -0.7899662731518788, 12.764461863452436, 50.21494237856568]
  metrics:
    stroke_amplitude_deg: 47.56649581850734
    mean_lift_N: 0.010419888266155546
    mean_lift_gf: 1.0625329002417283
    mean_drag_N: 0.008396111224405934
    lift_to_drag: 1.2410374264536739
    lift_coefficient: 1.5425231131034844
    aero_power_W: 0.022533310045349055
    damping_power_W: 0.0006855351941726801
    input_power_W: 0.0231662433715542
    rotation_amplitude_deg: 64.97269594327041
    alpha_midstroke_deg: 25.16255859196233
    flip_phase_deg: -11.90412224519728
    flip_duration: 0.19525
    floquet_multipliers:
    - [-0.18527888575363405, 0.029736902605991926]
    - [-0.18527888575363405, -0.029736902605991926]
    - [0.0001496423164541803, 2.0082040747130613e-05]
    - [0.0001496423164541803, -2.0082040747130613e-05]
    stable: true
    periodicity_residual: 0.009333143435488524
  verification: {status: verified, energy_balance_error: -0.0022706257170778473, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [7054.475100765487, 0.0]
  - [0.6709709493752785, 0.0]
  - [0.00030272314105849244, 0.0]
  - [2.60620545815435e-10, 0.0]
  arclength: 0.055353277025
  newton_iterations: 3
- parameter: 7.53229275842713
  piece: 3
  frequency_hz: 7.53229275843
  initial_state: [0.795255769226404, -0.7897383412021982, 12.740300963143504, 50.3169310027134]
  metrics:
    stroke_amplitude_deg: 47.57081980450935
    mean_lift_N: 0.010429106041579582
    mean_lift_gf: 1.0634728517464764
    mean_drag_N: 0.008369018730631428
    lift_to_drag: 1.2461563747501285
    lift_coefficient: 1.5410757974993057
    aero_power_W: 0.02246940851473475
    damping_power_W: 0.0006829311004751722
    input_power_W: 0.02312995526253466
    rotation_amplitude_deg: 64.9711505472141
    alpha_midstroke_deg: 25.163825901794027
    flip_phase_deg: -11.916780404308167
    flip_duration: 0.19525
    floquet_multipliers:
    - [-0.18651003186198264, 0.02753292466984765]
    - [-0.18651003186198264, -0.02753292466984765]
    - [0.00013623808015048822, 0.0]
    - [0.00016608454619979494, 0.0]
    stable: true
    periodicity_residual: 0.0039074210560469565
  verification: {status: verified, energy_balance_error: -0.0009677646334024536, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [20030.347701666644, 0.0]
  - [0.6875070202759203, 0.0]
  - [0.00034086046303743637, 0.0]
  - [8.690913632893254e-11, 0.0]
  arclength: 0.061531592545
  newton_iterations: 6
- parameter: 7.532514055360396
  piece: 3
  frequency_hz: 7.53251405536
  initial_state: [0.7954240598014801, -0.7905164317950373, 12.763601191098033, 50.28789076859553]
  metrics:
    stroke_amplitude_deg: 47.5865691771132
    mean_lift_N: 0.010435831534875371
    mean_lift_gf: 1.0641586612018754
    mean_drag_N: 0.008380030843013612
    lift_to_drag: 1.2453213753474033
    lift_coefficient: 1.5409584892464252
    aero_power_W: 0.02250745293255497
    damping_power_W: 0.000684398032819341
    input_power_W: 0.02316264436371938
    rotation_amplitude_deg: 64.97165882142849
    alpha_midstroke_deg: 25.165882476431864
    flip_phase_deg: -11.921830071954242
    flip_duration: 0.19500000000000003
    floquet_multipliers:
    - [20652.396846557822, 0.0]
    - [0.6712008823889727, 0.0]
    - [0.0003196017954545379, 0.0]
    - [9.329756156232526e-11, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0012609355476130087, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [20652.396846557822, 0.0]
  - [0.6712008823889727, 0.0]
  - [0.0003196017954545379, 0.0]
  - [9.329756156232526e-11, 0.0]
  arclength: 0.064620750305
  newton_iterations: 2
- parameter: 7.532892423545852
  piece: 3
  frequency_hz: 7.53289242355
  initial_state: [0.7956986197291595, -0.7917593556119294, 12.80080868576134, 50.24241531317646]
  metrics:
    stroke_amplitude_deg: 47.6120391308824
    mean_lift_N: 0.010446668035146964
    mean_lift_gf: 1.0652636767037638
    mean_drag_N: 0.008397572849148511
    lift_to_drag: 1.2440104090560198
    lift_coefficient: 1.5407538833825176
    aero_power_W: 0.02256831714862633
    damping_power_W: 0.0006867549649979611
    input_power_W: 0.023214919925309607
    rotation_amplitude_deg: 64.97240754231086
    alpha_midstroke_deg: 25.168897880134658
    flip_phase_deg: -11.929906452868908
    flip_duration: 0.19450000000000003
    floquet_multipliers:
    - [17136.740314790164, 0.0]
    - [0.6535084258969723, 0.0]
    - [0.0002944850941346609, 0.0]
    - [1.2288535593368571e-10, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.001729585475369643, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [17136.740314790164, 0.0]
  - [0.6535084258969723, 0.0]
  - [0.0002944850941346609, 0.0]
  - [1.2288535593368571e-10, 0.0]
  arclength: 0.069563402721
  newton_iterations: 2
- parameter: 7.533478869877505
  piece: 3
  frequency_hz: 7.53347886988
  initial_state: [0.7961403360530217, -0.7936084975943325, 12.856220941432955, 50.17973056144919]
  metrics:
    stroke_amplitude_deg: 47.651658947519884
    mean_lift_N: 0.010463057148113542
    mean_lift_gf: 1.0669349011245983
    mean_drag_N: 0.008423777333661949
    lift_to_drag: 1.2420861489657973
    lift_coefficient: 1.5403661631100212
    aero_power_W: 0.02265962297330361
    damping_power_W: 0.0006903573559291928
    input_power_W: 0.023293138740924212
    rotation_amplitude_deg: 64.97326090281817
    alpha_midstroke_deg: 25.173274198961334
    flip_phase_deg: -11.941826498850526
    flip_duration: 0.19425
    floquet_multipliers:
    - [-0.18756717021824915, 0.026794318641117754]
    - [-0.18756717021824915, -0.026794318641117754]
    - [0.0001218440401478119, 0.0]
    - [0.00018114649031272657, 0.0]
    stable: true
    periodicity_residual: 0.009755763955207516
  verification: {status: verified, energy_balance_error: -0.0024402717444310285, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [1719.0213056535608, 0.0]
  - [0.693765857685765, 0.0]
  - [0.0003068526528530398, 0.0]
  - [1.0988382263204315e-09, 0.0]
  arclength: 0.07747164658660001
  newton_iterations: 4
- parameter: 7.536049049133825
  piece: 3
  frequency_hz: 7.53604904913
  initial_state: [0.7947901703885764, -0.7864502187970385, 12.628770626742147, 50.51632270837849]
  metrics:
    stroke_amplitude_deg: 47.51311149073434
    mean_lift_N: 0.010409114873222684
    mean_lift_gf: 1.0614343198974863
    mean_drag_N: 0.008304867444840915
    lift_to_drag: 1.253375197419792
    lift_coefficient: 1.5403236927939055
    aero_power_W: 0.022271276905469633
    damping_power_W: 0.0006753224500581959
    input_power_W: 0.02297220721178866
    rotation_amplitude_deg: 64.96697032296612
    alpha_midstroke_deg: 25.117374375632643
    flip_phase_deg: -11.90600029278499
    flip_duration: 0.196
    floquet_multipliers:
    - [-0.18684680090356637, 0.02630135232656154]
    - [-0.18684680090356637, -0.02630135232656154]
    - [0.00013487199070157026, 0.0]
    - [0.00016968850576858173, 0.0]
    stable: true
    periodicity_residual: 0.005084255491744896
  verification: {status: verified, energy_balance_error: 0.00111473207710276, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [47705.0789691414, 0.0]
  - [0.6827210678656345, 0.0]
  - [0.0003571352658138473, 0.0]
  - [4.545700482247419e-11, 0.0]
  arclength: 0.08004182584292001
  newton_iterations: 5
- parameter: 7.536171306535668
  piece: 3
  frequency_hz: 7.53617130654
  initial_state: [0.794880219945701, -0.786877622718361, 12.641521491709009, 50.50009881010649]
  metrics:
    stroke_amplitude_deg: 47.521608233171
    mean_lift_N: 0.010412806273531548
    mean_lift_gf: 1.0618107379718404
    mean_drag_N: 0.008310854445404584
    lift_to_drag: 1.252916453047643
    lift_coefficient: 1.5402690061523159
    aero_power_W: 0.022291789777703738
    damping_power_W: 0.0006761024952561384
    input_power_W: 0.022990032814850413
    rotation_amplitude_deg: 64.96736597967686
    alpha_midstroke_deg: 25.11802230471157
    flip_phase_deg: -11.908787095585893
    flip_duration: 0.19575
    floquet_multipliers:
    - [51621.76786708444, 0.0]
    - [0.6749498550746638, 0.0]
    - [0.00034704695128259425, 0.0]
    - [2.8279601044160954e-11, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.000963049599313128, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [51621.76786708444, 0.0]
  - [0.6749498550746638, 0.0]
  - [0.00034704695128259425, 0.0]
  - [2.8279601044160954e-11, 0.0]
  arclength: 0.08171244235952801
  newton_iterations: 2
- parameter: 7.5363755067814235
  piece: 3
  frequency_hz: 7.53637550678
  initial_state: [0.7950257876290033, -0.7875656660460058, 12.66204640761285, 50.47407944405375]
  metrics:
    stroke_amplitude_deg: 47.53532204337149
    mean_lift_N: 0.01041876519295982
    mean_lift_gf: 1.0624183786471242
    mean_drag_N: 0.008320479251735772
    lift_to_drag: 1.2521833031175837
    lift_coefficient: 1.5401778797434396
    aero_power_W: 0.022324835669518026
    damping_power_W: 0.0006773600904651088
    input_power_W: 0.023018738176799187
    rotation_amplitude_deg: 64.9679766955166
    alpha_midstroke_deg: 25.119027101596597
    flip_phase_deg: -11.913276146430944
    flip_duration: 0.1955
    floquet_multipliers:
    - [57144.84069280627, 0.0]
    - [0.6637011102352652, 0.0]
    - [0.0003322315430258612, 0.0]
    - [2.4652685549464835e-11, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0007186500271646372, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [57144.84069280627, 0.0]
  - [0.6637011102352652, 0.0]
  - [0.0003322315430258612, 0.0]
  - [2.4652685549464835e-11, 0.0]
  arclength: 0.08438542878610082
  newton_iterations: 2
- parameter: 7.536722361612221
  piece: 3
  frequency_hz: 7.53672236161
  initial_state: [0.7952622369986803, -0.788675526426775, 12.695154891846581, 50.432363570963965]
  metrics:
    stroke_amplitude_deg: 47.557529830175184
    mean_lift_N: 0.010428417660561509
    mean_lift_gf: 1.0634026564179928
    mean_drag_N: 0.008335976778889127
    lift_to_drag: 1.2510132810076309
    lift_coefficient: 1.540023597994823
    aero_power_W: 0.022378216919750418
    damping_power_W: 0.0006793943081512983
    input_power_W: 0.02306507432008865
    rotation_amplitude_deg: 64.96890186438264
    alpha_midstroke_deg: 25.12056909822844
    flip_phase_deg: -11.920541291547567
    flip_duration: 0.19525
    floquet_multipliers:
    - [63639.17588414463, 0.0]
    - [0.6469440023760722, 0.0]
    - [0.00031009815398609273, 0.0]
    - [3.094257451796066e-11, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0003235667955526838, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [63639.17588414463, 0.0]
  - [0.6469440023760722, 0.0]
  - [0.00031009815398609273, 0.0]
  - [3.094257451796066e-11, 0.0]
  arclength: 0.0886622070686173
  newton_iterations: 2
- parameter: 7.537321466201604
  piece: 3
  frequency_hz: 7.5373214662
  initial_state: [0.7956486624695694, -0.7904677054804793, 12.748635741951734, 50.36568418153438]
  metrics:
    stroke_amplitude_deg: 47.59363833903549
    mean_lift_N: 0.010444103055208933
    mean_lift_gf: 1.0650021215408862
    mean_drag_N: 0.00836095383786472
    lift_to_drag: 1.2491521012722422
    lift_coefficient: 1.5397557367909651
    aero_power_W: 0.022464665959870397
    damping_power_W: 0.0006826970193882472
    input_power_W: 0.02314001148505617
    rotation_amplitude_deg: 64.97026445228178
    alpha_midstroke_deg: 25.1229159409719
    flip_phase_deg: -11.932366662242831
    flip_duration: 0.19475
    floquet_multipliers:
    - [66284.96040932479, 0.0]
    - [0.6272701088582027, 0.0]
    - [0.0002823599371107099, 0.0]
    - [4.699782115142909e-11, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0003176962209902383, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [66284.96040932479, 0.0]
  - [0.6272701088582027, 0.0]
  - [0.0002823599371107099, 0.0]
  - [4.699782115142909e-11, 0.0]
  arclength: 0.09550505232064367
  newton_iterations: 2
- parameter: 7.53836273732856
  piece: 3
  frequency_hz: 7.53836273733
  initial_state: [0.7962844843054186, -0.7933477063034585, 12.834682085173394, 50.26062772344672]
  metrics:
    stroke_amplitude_deg: 47.652573126874216
    mean_lift_N: 0.010469560248688576
    mean_lift_gf: 1.0675980328336971
    mean_drag_N: 0.008401059085284674
    lift_to_drag: 1.2462190948075935
    lift_coefficient: 1.5392679823900115
    aero_power_W: 0.022604433576682792
    damping_power_W: 0.0006880662166193467
    input_power_W: 0.023260846469760958
    rotation_amplitude_deg: 64.97217017940224
    alpha_midstroke_deg: 25.12650021726069
    flip_phase_deg: -11.951424263074811
    flip_duration: 0.19425
    floquet_multipliers:
    - [-0.18851133689683297, 0.025037414114251918]
    - [-0.18851133689683297, -0.025037414114251918]
    - [0.00011559863984261701, 0.0]
    - [0.00018986478336607498, 0.0]
    stable: true
    periodicity_residual: 0.005374175470987804
  verification: {status: verified, energy_balance_error: -0.001360798437938635, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [48146.83212564741, 0.0]
  - [0.6019145864270801, 0.0]
  - [0.00024525355078805386, 0.0]
  - [5.40515071605273e-11, 0.0]
  arclength: 0.10645360472388588
  newton_iterations: 3
- parameter: 7.570397751888595
  piece: 4
  frequency_hz: 7.57039775189
  initial_state: [0.799985395092031, -0.8042923243082306, 13.089015344046695, 50.28251678739859]
  metrics:
    stroke_amplitude_deg: 47.921064348996445
    mean_lift_N: 0.010618414912047007
    mean_lift_gf: 1.0827769841940935
    mean_drag_N: 0.008447492016423721
    lift_to_drag: 1.2569902275613343
    lift_coefficient: 1.5306713571026844
    aero_power_W: 0.02290820629988027
    damping_power_W: 0.0006990401076042742
    input_power_W: 0.023608122700798848
    rotation_amplitude_deg: 64.96503369668109
    alpha_midstroke_deg: 25.140948123200335
    flip_phase_deg: -12.084610812869267
    flip_duration: 0.19025
    floquet_multipliers:
    - [-0.1968253826042203, 0.012279217063354431]
    - [-0.1968253826042203, -0.012279217063354431]
    - [8.100203591788138e-05, 0.0]
    - [0.0002420408160008672, 0.0]
    stable: true
    periodicity_residual: 0.0010284389083161894
  verification: {status: verified, energy_balance_error: 3.7118297181422984e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.1968253826042203, 0.012279217063354431]
  - [-0.1968253826042203, -0.012279217063354431]
  - [8.100203591788138e-05, 0.0]
  - [0.0002420408160008672, 0.0]
  arclength: 0.0
  newton_iterations: 0
- parameter: 7.670397751888594
  piece: 4
  frequency_hz: 7.67039775189
  initial_state: [0.8131620333826624, -0.8427925416471125, 14.096028024646152, 50.141211266422516]
  metrics:
    stroke_amplitude_deg: 48.911856238006436
    mean_lift_N: 0.011149605275474659
    mean_lift_gf: 1.1369433267705749
    mean_drag_N: 0.008683856677551706
    lift_to_drag: 1.283946256770573
    lift_coefficient: 1.5028235904293141
    aero_power_W: 0.024224183128330065
    damping_power_W: 0.0007460944335981801
    input_power_W: 0.025012936349988565
    rotation_amplitude_deg: 64.97702415153408
    alpha_midstroke_deg: 25.166317357507467
    flip_phase_deg: -12.491217822461303
    flip_duration: 0.17975000000000002
    floquet_multipliers:
    - [-0.21897406981446355, 0.030964326847061407]
    - [-0.21897406981446355, -0.030964326847061407]
    - [3.885601621239899e-05, 0.0]
    - [0.0003385280182019059, 0.0]
    stable: true
    periodicity_residual: 0.007038146332544659
  verification: {status: verified, energy_balance_error: 0.001705469020646975, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.21897406981446355, 0.030964326847061407]
  - [-0.21897406981446355, -0.030964326847061407]
  - [3.885601621239899e-05, 0.0]
  - [0.0003385280182019059, 0.0]
  arclength: 0.09999999999999964
  newton_iterations: 0
- parameter: 7.870397751888595
  piece: 4
  frequency_hz: 7.87039775189
  initial_state: [0.8240852357809929, -0.858254424437748, 16.165877047169097, 43.05129001398344]
  metrics:
    stroke_amplitude_deg: 50.156015225352554
    mean_lift_N: 0.012332405175549382
    mean_lift_gf: 1.2575553502520618
    mean_drag_N: 0.0095156300737554
    lift_to_drag: 1.2960156164080814
    lift_coefficient: 1.5014848087336585
    aero_power_W: 0.028208978049053497
    damping_power_W: 0.0008029464070504576
    input_power_W: 0.028977959197015804
    rotation_amplitude_deg: 64.96914578460084
    alpha_midstroke_deg: 25.26845706907222
    flip_phase_deg: -12.783322616027094
    flip_duration: 0.19187500000000002
    floquet_multipliers:
    - [-0.13003289527738565, 0.0038223686769539057]
    - [-0.13003289527738565, -0.0038223686769539057]
    - [0.0007214401007150932, 0.0]
    - [4.002359308203215e-05, 0.0]
    stable: true
    periodicity_residual: 0.007874217742807303
  verification: {status: verified, energy_balance_error: -0.0011721066641452059, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.13003289527738565, 0.0038223686769539057]
  - [-0.13003289527738565, -0.0038223686769539057]
  - [0.0007214401007150932, 0.0]
  - [4.002359308203215e-05, 0.0]
  arclength: 0.2999999999999998
  newton_iterations: 0
- parameter: 8.170397751888595
  piece: 4
  frequency_hz: 8.17039775189
  initial_state: [0.8502104376889741, -0.9890087213940764, 20.40729893553883, 34.73418446784649]
  metrics:
    stroke_amplitude_deg: 53.072847066952605
    mean_lift_N: 0.014359440757749357
    mean_lift_gf: 1.4642554549973086
    mean_drag_N: 0.010636807440361822
    lift_to_drag: 1.3499765637630934
    lift_coefficient: 1.448834994000653
    aero_power_W: 0.03486889063466996
    damping_power_W: 0.0009665121053226242
    input_power_W: 0.03584393119584506
    rotation_amplitude_deg: 64.9770372112318
    alpha_midstroke_deg: 25.097586363198126
    flip_phase_deg: -14.526809615464458
    flip_duration: 0.16550000000000004
    floquet_multipliers:
    - [-0.1380905130758131, 0.13962998452827083]
    - [-0.1380905130758131, -0.13962998452827083]
    - [-6.849400596074278e-05, 5.9639384642254546e-05]
    - [-6.849400596074278e-05, -5.9639384642254546e-05]
    stable: true
    periodicity_residual: 0.001257255557384754
  verification: {status: verified, energy_balance_error: 0.00023793304941563734, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.1380905130758131, 0.13962998452827083]
  - [-0.1380905130758131, -0.13962998452827083]
  - [-6.849400596074278e-05, 5.9639384642254546e-05]
  - [-6.849400596074278e-05, -5.9639384642254546e-05]
  arclength: 0.6000000000000005
  newton_iterations: 0
- parameter: 8.170397751888595
  piece: 5
  frequency_hz: 8.17039775189
  initial_state: [0.8502104376890135, -0.9890087213942081, 20.407298935543427, 34.73418446784138]
  metrics:
    stroke_amplitude_deg: 53.07284706695681
    mean_lift_N: 0.01435944075775123
    mean_lift_gf: 1.4642554549974995
    mean_drag_N: 0.010636807440364155
    lift_to_drag: 1.3499765637629733
    lift_coefficient: 1.448834994000612
    aero_power_W: 0.03486889063468075
    damping_power_W: 0.0009665121053229643
    input_power_W: 0.03584393119585423
    rotation_amplitude_deg: 64.97703721123187
    alpha_midstroke_deg: 25.097586363198126
    flip_phase_deg: -14.526809615463248
    flip_duration: 0.16550000000000004
    floquet_multipliers:
    - [-0.1380892258459483, 0.13956675205274416]
    - [-0.1380892258459483, -0.13956675205274416]
    - [-6.854963276303457e-05, 5.960621987136263e-05]
    - [-6.854963276303457e-05, -5.960621987136263e-05]
    stable: true
    periodicity_residual: 0.0012572625918624086
  verification: {status: verified, energy_balance_error: 0.00023793304936098209, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [1524791671.761438, 0.0]
  - [0.014340563656174601, 0.02621645818543064]
  - [0.014340563656174601, -0.02621645818543064]
  - [-3.573400147592229e-08, 0.0]
  arclength: 0.0
  newton_iterations: 1
- parameter: 8.180559196520722
  piece: 5
  frequency_hz: 8.18055919652
  initial_state: [0.8539379164041637, -1.0004535052314747, 20.792530814609364, 34.82700284631981]
  metrics:
    stroke_amplitude_deg: 53.40713368014911
    mean_lift_N: 0.01450331377856677
    mean_lift_gf: 1.4789264201910715
    mean_drag_N: 0.01074678433571699
    lift_to_drag: 1.3495491605209697
    lift_coefficient: 1.4415021357742306
    aero_power_W: 0.03546164864018932
    damping_power_W: 0.0009884821965681627
    input_power_W: 0.0363964343488984
    rotation_amplitude_deg: 64.98092428653044
    alpha_midstroke_deg: 25.099337566441918
    flip_phase_deg: -14.579112272622336
    flip_duration: 0.16275000000000003
    floquet_multipliers:
    - [-0.13617555193269223, 0.14599421546559238]
    - [-0.13617555193269223, -0.14599421546559238]
    - [-4.502181042158016e-05, 7.445389763474893e-05]
    - [-4.502181042158016e-05, -7.445389763474893e-05]
    stable: true
    periodicity_residual: 0.008763432520109872
  verification: {status: verified, energy_balance_error: -0.0014753227567387518, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [1481416223.6109824, 0.0]
  - [0.02058668179510665, 0.02173369753344158]
  - [0.02058668179510665, -0.02173369753344158]
  - [4.191694296144988e-07, 0.0]
  arclength: 0.025
  newton_iterations: 4
- parameter: 8.181332105342719
  piece: 5
  frequency_hz: 8.18133210534
  initial_state: [0.8542241693844195, -1.001324181769673, 20.822125443644165, 34.83497066976162]
  metrics:
    stroke_amplitude_deg: 53.43284192267877
    mean_lift_N: 0.014514312535437623
    mean_lift_gf: 1.4800479812614524
    mean_drag_N: 0.010755240370053331
    lift_to_drag: 1.3495107534603294
    lift_coefficient: 1.440935197160976
    aero_power_W: 0.035507596656877256
    damping_power_W: 0.0009901820798011835
    input_power_W: 0.036439000747291436
    rotation_amplitude_deg: 64.98121739641417
    alpha_midstroke_deg: 25.099481192989533
    flip_phase_deg: -14.582962991154872
    flip_duration: 0.1625
    floquet_multipliers:
    - [-0.1360067142621451, 0.14644478432826818]
    - [-0.1360067142621451, -0.14644478432826818]
    - [-4.303028165130313e-05, 7.531014597279807e-05]
    - [-4.303028165130313e-05, -7.531014597279807e-05]
    stable: true
    periodicity_residual: 0.009482256737596964
  verification: {status: verified, energy_balance_error: -0.0016130516254997107, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [773568636.5791807, 0.0]
  - [0.02123369237661962, 0.02018927512619071]
  - [0.02123369237661962, -0.02018927512619071]
  - [2.0282177319477188e-07, 0.0]
  arclength: 0.02703125
  newton_iterations: 3
- parameter: 8.181788887358993
  piece: 5
  frequency_hz: 8.18178888736
  initial_state: [0.8543930249799339, -1.0018389629058628, 20.839453560951235, 34.83978028652678]
  metrics:
    stroke_amplitude_deg: 53.44796444932697
    mean_lift_N: 0.014520765466415064
    mean_lift_gf: 1.480705997095345
    mean_drag_N: 0.01076017170588931
    lift_to_drag: 1.3494919842652222
    lift_coefficient: 1.4405993142287465
    aero_power_W: 0.03553449758141261
    damping_power_W: 0.000991182687486692
    input_power_W: 0.03646392912147575
    rotation_amplitude_deg: 64.98138920500716
    alpha_midstroke_deg: 25.09957853665779
    flip_phase_deg: -14.585305270607018
    flip_duration: 0.16225
    floquet_multipliers:
    - [-0.13594048695588867, 0.14654151077317265]
    - [-0.13594048695588867, -0.14654151077317265]
    - [-4.208536940667631e-05, 7.570961188902747e-05]
    - [-4.208536940667631e-05, -7.570961188902747e-05]
    stable: true
    periodicity_residual: 0.009906311578301555
  verification: {status: verified, energy_balance_error: -0.0016934858341193346, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [278005181.0187653, 0.0]
  - [0.02195822300005217, 0.016933987652305124]
  - [0.02195822300005217, -0.016933987652305124]
  - [-3.5791300323241334e-08, 0.0]
  arclength: 0.0283515625
  newton_iterations: 3
- parameter: 8.18190850333926
  piece: 5
  frequency_hz: 8.18190850334
  initial_state: [0.8544369354965835, -1.0019733987861381, 20.84390524227985, 34.84107480812441]
  metrics:
    stroke_amplitude_deg: 53.45188230997914
    mean_lift_N: 0.014522429811769186
    mean_lift_gf: 1.4808757130895043
    mean_drag_N: 0.01076142697148972
    lift_to_drag: 1.3494892313299625
    lift_coefficient: 1.4405111134600816
    aero_power_W: 0.035541390205894835
    damping_power_W: 0.0009914419446711855
    input_power_W: 0.03647032689040045
    rotation_amplitude_deg: 64.98143350304838
    alpha_midstroke_deg: 25.09960876413856
    flip_phase_deg: -14.585959029903496
    flip_duration: 0.16225
    floquet_multipliers:
    - [-0.13591710721233727, 0.14663082095509627]
    - [-0.13591710721233727, -0.14663082095509627]
    - [-4.17465240854472e-05, 7.584040216170695e-05]
    - [-4.17465240854472e-05, -7.584040216170695e-05]
    stable: true
    periodicity_residual: 0.010016468500129964
  verification: {status: verified, energy_balance_error: -0.0017138661891736625, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [130310123.52583426, 0.0]
  - [0.022598236704951917, 0.012361956453266513]
  - [0.022598236704951917, -0.012361956453266513]
  - [1.7735192045582682e-08, 0.0]
  arclength: 0.0287806640625
  newton_iterations: 3
- parameter: 8.181962620069951
  piece: 5
  frequency_hz: 8.18196262007
  initial_state: [0.8544564445921173, -1.0020332374079977, 20.84585797801475, 34.841692349506]
  metrics:
    stroke_amplitude_deg: 53.45362141433574
    mean_lift_N: 0.01452316313229675
    mean_lift_gf: 1.4809504909726308
    mean_drag_N: 0.010761966942172019
    lift_to_drag: 1.3494896620975527
    lift_coefficient: 1.440471061160988
    aero_power_W: 0.035544388512234154
    damping_power_W: 0.0009915569783199322
    input_power_W: 0.03647311949876414
    rotation_amplitude_deg: 64.9814530028208
    alpha_midstroke_deg: 25.099624083550264
    flip_phase_deg: -14.586286059371954
    flip_duration: 0.16225
    floquet_multipliers:
    - [-0.13588080706421626, 0.1468228854864707]
    - [-0.13588080706421626, -0.1468228854864707]
    - [-4.1416974423027806e-05, 7.595203530202613e-05]
    - [-4.1416974423027806e-05, -7.595203530202613e-05]
    stable: true
    periodicity_residual: 0.010065112604247039
  verification: {status: verified, energy_balance_error: -0.0017225286088313808, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [44279260.534499854, 0.0]
  - [0.03971164361571186, 0.0]
  - [0.009024601332368863, 0.0]
  - [-9.410586024304889e-09, 0.0]
  arclength: 0.029059580078124998
  newton_iterations: 3
- parameter: 8.187764073194952
  piece: 5
  frequency_hz: 8.18776407319
  initial_state: [0.8524450869733791, -0.9981781648008119, 20.69200328956167, 34.442293609387356]
  metrics:
    stroke_amplitude_deg: 53.29728940098419
    mean_lift_N: 0.014495384502180688
    mean_lift_gf: 1.4781178590222643
    mean_drag_N: 0.010704708253224159
    lift_to_drag: 1.354112990217628
    lift_coefficient: 1.4441138271442109
    aero_power_W: 0.03531791245907493
    damping_power_W: 0.0009790257679752994
    input_power_W: 0.03630860413459569
    rotation_amplitude_deg: 65.00112230526511
    alpha_midstroke_deg: 25.166436618818558
    flip_phase_deg: -14.619358050426474
    flip_duration: 0.16375
    floquet_multipliers:
    - [-0.13473984838353598, 0.1478270782279874]
    - [-0.13473984838353598, -0.1478270782279874]
    - [-4.2575987611015814e-05, 7.664318242238096e-05]
    - [-4.2575987611015814e-05, -7.664318242238096e-05]
    stable: true
    periodicity_residual: 0.0011200305078110952
  verification: {status: verified, energy_balance_error: 0.00032129870656041974, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-3106500908.837282, 0.0]
  - [0.012720062865611908, 0.029280082900208296]
  - [0.012720062865611908, -0.029280082900208296]
  - [2.59185782700846e-08, 0.0]
  arclength: 0.034861033203124996
  newton_iterations: 7
- parameter: 8.187856361670141
  piece: 5
  frequency_hz: 8.18785636167
  initial_state: [0.8524775638600929, -0.9982768799109651, 20.69544244587961, 34.443070437164856]
  metrics:
    stroke_amplitude_deg: 53.30023517730323
    mean_lift_N: 0.014496675927787316
    mean_lift_gf: 1.4782495477851576
    mean_drag_N: 0.010705682323747256
    lift_to_drag: 1.3541104143946912
    lift_coefficient: 1.4440502977359628
    aero_power_W: 0.03532317642727634
    damping_power_W: 0.0009792171735495884
    input_power_W: 0.036313540482184256
    rotation_amplitude_deg: 65.00114922185783
    alpha_midstroke_deg: 25.166467355111525
    flip_phase_deg: -14.619798553610169
    flip_duration: 0.16375
    floquet_multipliers:
    - [-3164920278.6111593, 0.0]
    - [0.01277045079220673, 0.029268753504024976]
    - [0.01277045079220673, -0.029268753504024976]
    - [-1.450619067115042e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00030696211964788544, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [-3164920278.6111593, 0.0]
  - [0.01277045079220673, 0.029268753504024976]
  - [0.01277045079220673, -0.029268753504024976]
  - [-1.450619067115042e-07, 0.0]
  arclength: 0.035078587695312496
  newton_iterations: 2
- parameter: 8.188004070268933
  piece: 5
  frequency_hz: 8.18800407027
  initial_state: [0.8525295587870636, -0.9984348600933002, 20.7009486508458, 34.44431435527807]
  metrics:
    stroke_amplitude_deg: 53.30495152722689
    mean_lift_N: 0.014498743451579872
    mean_lift_gf: 1.4784603765383564
    mean_drag_N: 0.010707242214532713
    lift_to_drag: 1.354106235861652
    lift_coefficient: 1.443948590586665
    aero_power_W: 0.0353316070250971
    damping_power_W: 0.0009795236719213295
    input_power_W: 0.03632144516246537
    rotation_amplitude_deg: 65.0011922822527
    alpha_midstroke_deg: 25.16651642733363
    flip_phase_deg: -14.62050356004208
    flip_duration: 0.163625
    floquet_multipliers:
    - [-3256610541.2549877, 0.0]
    - [0.012851922478239087, 0.029238900469237817]
    - [0.012851922478239087, -0.029238900469237817]
    - [1.4285517312577385e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00028397728671872486, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [-3256610541.2549877, 0.0]
  - [0.012851922478239087, 0.029238900469237817]
  - [0.012851922478239087, -0.029238900469237817]
  - [1.4285517312577385e-06, 0.0]
  arclength: 0.035426674882812495
  newton_iterations: 2
- parameter: 8.188240507391358
  piece: 5
  frequency_hz: 8.18824050739
  initial_state: [0.8526128253620565, -0.9986876987938998, 20.70976697630361, 34.44630733632529]
  metrics:
    stroke_amplitude_deg: 53.31250499675385
    mean_lift_N: 0.014502054378140564
    mean_lift_gf: 1.478797997087748
    mean_drag_N: 0.010709741332121341
    lift_to_drag: 1.35409940617754
    lift_coefficient: 1.4437857171633124
    aero_power_W: 0.03534511587227304
    damping_power_W: 0.0009800146638157495
    input_power_W: 0.03633410821312186
    rotation_amplitude_deg: 65.0012611576674
    alpha_midstroke_deg: 25.166594687469953
    flip_phase_deg: -14.621629794101755
    flip_duration: 0.1635
    floquet_multipliers:
    - [-3398831138.9501305, 0.0]
    - [0.012978616875264762, 0.02919441407527719]
    - [0.012978616875264762, -0.02919441407527719]
    - [-1.41709580476701e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00024708675882194163, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [-3398831138.9501305, 0.0]
  - [0.012978616875264762, 0.02919441407527719]
  - [0.012978616875264762, -0.02919441407527719]
  - [-1.41709580476701e-06, 0.0]
  arclength: 0.035983614382812494
  newton_iterations: 2
- parameter: 8.188619012646061
  piece: 5
  frequency_hz: 8.18861901265
  initial_state: [0.8527462187258905, -0.999092345043543, 20.72389535852968, 34.44950367717739]
  metrics:
    stroke_amplitude_deg: 53.32460701348036
    mean_lift_N: 0.014507358231291154
    mean_lift_gf: 1.479338839592639
    mean_drag_N: 0.010713747528782536
    lift_to_drag: 1.3540881183094025
    lift_coefficient: 1.4435247968113003
    aero_power_W: 0.03536677668593475
    damping_power_W: 0.000980801619179387
    input_power_W: 0.036354404968933746
    rotation_amplitude_deg: 65.0013712851624
    alpha_midstroke_deg: 25.166719305196043
    flip_phase_deg: -14.623426645080512
    flip_duration: 0.1635
    floquet_multipliers:
    - [-3614827444.5926704, 0.0]
    - [0.01318081601384484, 0.029122310226776565]
    - [0.01318081601384484, -0.029122310226776565]
    - [-6.42474923525653e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00018778092573495055, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [-3614827444.5926704, 0.0]
  - [0.01318081601384484, 0.029122310226776565]
  - [0.01318081601384484, -0.029122310226776565]
  - [-6.42474923525653e-08, 0.0]
  arclength: 0.036874717582812494
  newton_iterations: 2
- parameter: 8.189224965488522
  piece: 5
  frequency_hz: 8.18922496549
  initial_state: [0.852959996818048, -0.9997398000239159, 20.746541741559643, 34.454639483816386]
  metrics:
    stroke_amplitude_deg: 53.344005170836525
    mean_lift_N: 0.014515857383227797
    mean_lift_gf: 1.4802055118952748
    mean_drag_N: 0.010720174251083002
    lift_to_drag: 1.3540691637322348
    lift_coefficient: 1.4431066229540443
    aero_power_W: 0.03540153968766717
    damping_power_W: 0.0009820637531428326
    input_power_W: 0.03638695882982783
    rotation_amplitude_deg: 65.00154724132369
    alpha_midstroke_deg: 25.1669173418121
    flip_phase_deg: -14.626287810454917
    flip_duration: 0.16325000000000003
    floquet_multipliers:
    - [-3930338096.4220524, 0.0]
    - [0.013491566104047965, 0.0290078919048336]
    - [0.013491566104047965, -0.0290078919048336]
    - [1.9235042747724508e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.221405486287381e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [-3930338096.4220524, 0.0]
  - [0.013491566104047965, 0.0290078919048336]
  - [0.013491566104047965, -0.0290078919048336]
  - [1.9235042747724508e-07, 0.0]
  arclength: 0.03830048270281249
  newton_iterations: 2
- parameter: 8.190195008915904
  piece: 5
  frequency_hz: 8.19019500892
  initial_state: [0.8533027210838999, -1.0007750635082062, 20.782858103036222, 34.46292113832374]
  metrics:
    stroke_amplitude_deg: 53.375111602435226
    mean_lift_N: 0.014529479500917078
    mean_lift_gf: 1.48159458132156
    mean_drag_N: 0.010730491502970662
    lift_to_drag: 1.3540367183455384
    lift_coefficient: 1.442435992446743
    aero_power_W: 0.03545739114774813
    damping_power_W: 0.000984089374360893
    input_power_W: 0.03643921067909977
    rotation_amplitude_deg: 65.00182794609576
    alpha_midstroke_deg: 25.167231159945533
    flip_phase_deg: -14.630822390607126
    flip_duration: 0.163
    floquet_multipliers:
    - [-4355595321.102088, 0.0]
    - [0.013844059377798881, 0.02890989157430167]
    - [0.013844059377798881, -0.02890989157430167]
    - [1.3157258663708359e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -6.229122329910421e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [-4355595321.102088, 0.0]
  - [0.013844059377798881, 0.02890989157430167]
  - [0.013844059377798881, -0.02890989157430167]
  - [1.3157258663708359e-06, 0.0]
  arclength: 0.0405817068948125
  newton_iterations: 2
- parameter: 8.191748730634526
  piece: 5
  frequency_hz: 8.19174873063
  initial_state: [0.853852399453097, -1.0024280651526591, 20.841121184358023, 34.476374723896555]
  metrics:
    stroke_amplitude_deg: 53.42506704077388
    mean_lift_N: 0.014551309803208774
    mean_lift_gf: 1.4838206526396653
    mean_drag_N: 0.010747059151083904
    lift_to_drag: 1.3539806191297634
    lift_coefficient: 1.4413560043591296
    aero_power_W: 0.03554724224523062
    damping_power_W: 0.000987342132337637
    input_power_W: 0.0365231490003374
    rotation_amplitude_deg: 65.00227432410911
    alpha_midstroke_deg: 25.167725412853667
    flip_phase_deg: -14.637934259502835
    flip_duration: 0.1625
    floquet_multipliers:
    - [-4819499888.161333, 0.0]
    - [0.014701869800908818, 0.02852330990234495]
    - [0.014701869800908818, -0.02852330990234495]
    - [-1.1833242839719594e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0003130994326570809, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [-4819499888.161333, 0.0]
  - [0.014701869800908818, 0.02852330990234495]
  - [0.014701869800908818, -0.02852330990234495]
  - [-1.1833242839719594e-06, 0.0]
  arclength: 0.0442316656020125
  newton_iterations: 2
- parameter: 8.194222690732966
  piece: 5
  frequency_hz: 8.19422269073
  initial_state: [0.854731791989862, -1.0050566527384417, 20.934541846597075, 34.49825005469765]
  metrics:
    stroke_amplitude_deg: 53.50509515294344
    mean_lift_N: 0.014586258809862697
    mean_lift_gf: 1.4873844595109131
    mean_drag_N: 0.010773707684595601
    lift_to_drag: 1.3538754936444337
    lift_coefficient: 1.4396293099263466
    aero_power_W: 0.03569193040467525
    damping_power_W: 0.0009925671223595877
    input_power_W: 0.03665797979374593
    rotation_amplitude_deg: 65.00298148405341
    alpha_midstroke_deg: 25.16851033675755
    flip_phase_deg: -14.649037420438708
    flip_duration: 0.161875
    floquet_multipliers:
    - [-4946678942.219776, 0.0]
    - [0.016277050421954053, 0.02769079085551189]
    - [0.016277050421954053, -0.02769079085551189]
    - [-1.5147917482174709e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0007233822877885321, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [-4946678942.219776, 0.0]
  - [0.016277050421954053, 0.02769079085551189]
  - [0.016277050421954053, -0.02769079085551189]
  - [-1.5147917482174709e-06, 0.0]
  arclength: 0.050071599533532504
  newton_iterations: 2
- parameter: 8.198141854668444
  piece: 5
  frequency_hz: 8.19814185467
  initial_state: [0.8561318807138782, -1.009196374912112, 21.0838216738223, 34.53423222875895]
  metrics:
    stroke_amplitude_deg: 53.632864002721014
    mean_lift_N: 0.014641921667963905
    mean_lift_gf: 1.4930604913975625
    mean_drag_N: 0.01081641276598578
    lift_to_drag: 1.3536763051432494
    lift_coefficient: 1.4368711164486652
    aero_power_W: 0.0359245505722287
    damping_power_W: 0.001000931837617539
    input_power_W: 0.03687394136904243
    rotation_amplitude_deg: 65.00408910692121
    alpha_midstroke_deg: 25.16975512818948
    flip_phase_deg: -14.665917129708633
    flip_duration: 0.16075
    floquet_multipliers:
    - [-3264670202.6701174, 0.0]
    - [0.018510668249758756, 0.02632154478383286]
    - [0.018510668249758756, -0.02632154478383286]
    - [-2.6448289366915477e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.0013977632683194225, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [-3264670202.6701174, 0.0]
  - [0.018510668249758756, 0.02632154478383286]
  - [0.018510668249758756, -0.02632154478383286]
  - [-2.6448289366915477e-07, 0.0]
  arclength: 0.05941549382396451
  newton_iterations: 3
- parameter: 8.200597818349088
  piece: 5
  frequency_hz: 8.20059781835
  initial_state: [0.8570114085349894, -1.011761604379226, 21.178234783354824, 34.557677045971246]
  metrics:
    stroke_amplitude_deg: 53.7134930737068
    mean_lift_N: 0.014676977405509183
    mean_lift_gf: 1.4966351817908443
    mean_drag_N: 0.010843467676720167
    lift_to_drag: 1.3535317154141728
    lift_coefficient: 1.4351304454921918
    aero_power_W: 0.036072411639410815
    damping_power_W: 0.001006226594179251
    input_power_W: 0.03701070715869462
    rotation_amplitude_deg: 65.00477536656355
    alpha_midstroke_deg: 25.17056992087551
    flip_phase_deg: -14.676067194048425
    flip_duration: 0.16025
    floquet_multipliers:
    - [-788012434.4719999, 0.0]
    - [0.019813779373940008, 0.02528496532425672]
    - [0.019813779373940008, -0.02528496532425672]
    - [1.5691982532835143e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -0.001835443851536631, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [-788012434.4719999, 0.0]
  - [0.019813779373940008, 0.02528496532425672]
  - [0.019813779373940008, -0.02528496532425672]
  - [1.5691982532835143e-07, 0.0]
  arclength: 0.0654890251127453
  newton_iterations: 4
- parameter: 8.200945750356583
  piece: 5
  frequency_hz: 8.20094575036
  initial_state: [0.8571353334723312, -1.0121181922593978, 21.191667674401497, 34.56108117580397]
  metrics:
    stroke_amplitude_deg: 53.72494243001866
    mean_lift_N: 0.014681941140692571
    mean_lift_gf: 1.4971413419151873
    mean_drag_N: 0.010847304971991639
    lift_to_drag: 1.3535104967180496
    lift_coefficient: 1.4348822201015698
    aero_power_W: 0.036093438704819056
    damping_power_W: 0.0010069788550324799
    input_power_W: 0.037030125626663496
    rotation_amplitude_deg: 65.00487189574005
    alpha_midstroke_deg: 25.170700894945462
    flip_phase_deg: -14.677493414344193
    flip_duration: 0.16012500000000002
    floquet_multipliers:
    - [-0.13189929217876645, 0.15571598743504575]
    - [-0.13189929217876645, -0.15571598743504575]
    - [-2.744499600091082e-06, 8.295508494149415e-05]
    - [-2.744499600091082e-06, -8.295508494149415e-05]
    stable: true
    periodicity_residual: 0.01080903785407999
  verification: {status: verified, energy_balance_error: -0.0018982364223313931, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-331565046.14541566, 0.0]
  - [0.02009123000007866, 0.02455356293927047]
  - [0.02009123000007866, -0.02455356293927047]
  - [-8.416902814132806e-08, 0.0]
  arclength: 0.06647597394717218
  newton_iterations: 3
- parameter: 8.202228783841338
  piece: 5
  frequency_hz: 8.20222878384
  initial_state: [0.8538775069219526, -1.0046395927179639, 20.92041876448574, 34.17891958525628]
  metrics:
    stroke_amplitude_deg: 53.4611042379014
    mean_lift_N: 0.014603651901491026
    mean_lift_gf: 1.489158061263635
    mean_drag_N: 0.01076076738689035
    lift_to_drag: 1.3571199317329723
    lift_coefficient: 1.4409019733505175
    aero_power_W: 0.035680247751838756
    damping_power_W: 0.0009883493122486875
    input_power_W: 0.03668228902024879
    rotation_amplitude_deg: 64.9938139630928
    alpha_midstroke_deg: 25.117399547675994
    flip_phase_deg: -14.688828371196301
    flip_duration: 0.16225
    floquet_multipliers:
    - [-0.13172608790572668, 0.1537707464522865]
    - [-0.13172608790572668, -0.1537707464522865]
    - [-1.6623505024222206e-05, 8.381957044188542e-05]
    - [-1.6623505024222206e-05, -8.381957044188542e-05]
    stable: true
    periodicity_residual: 0.0017773509865647585
  verification: {status: verified, energy_balance_error: 0.00037325795437102843, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [1664246734.8719635, 0.0]
  - [0.013375005861959853, 0.03161362429037122]
  - [0.013375005861959853, -0.03161362429037122]
  - [2.683149144696446e-07, 0.0]
  arclength: 0.06775900743192713
  newton_iterations: 5
- parameter: 8.202899844588304
  piece: 5
  frequency_hz: 8.20289984459
  initial_state: [0.854122554805536, -1.0053661332458586, 20.946267526692814, 34.18581065578027]
  metrics:
    stroke_amplitude_deg: 53.48332391410462
    mean_lift_N: 0.01461334660840811
    mean_lift_gf: 1.490146646245977
    mean_drag_N: 0.010768112465303426
    lift_to_drag: 1.3570945377376622
    lift_coefficient: 1.440425025553034
    aero_power_W: 0.03572016373225352
    damping_power_W: 0.0009897882265716138
    input_power_W: 0.03671961150525029
    rotation_amplitude_deg: 64.99403272911263
    alpha_midstroke_deg: 25.117491428115528
    flip_phase_deg: -14.691628061512947
    flip_duration: 0.16212500000000002
    floquet_multipliers:
    - [2272069877.394186, 0.0]
    - [0.013594342012764082, 0.03136358122827188]
    - [0.013594342012764082, -0.03136358122827188]
    - [4.702251174797808e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.0002630623263477699, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [2272069877.394186, 0.0]
  - [0.013594342012764082, 0.03136358122827188]
  - [0.013594342012764082, -0.03136358122827188]
  - [4.702251174797808e-07, 0.0]
  arclength: 0.06942695096210856
  newton_iterations: 2
- parameter: 8.203988184787645
  piece: 5
  frequency_hz: 8.20398818479
  initial_state: [0.8545202612726173, -1.0065414149175536, 20.98816978470152, 34.19695517053606]
  metrics:
    stroke_amplitude_deg: 53.51936565334129
    mean_lift_N: 0.014629072626389957
    mean_lift_gf: 1.4917502537961442
    mean_drag_N: 0.010780033133366236
    lift_to_drag: 1.357052658874509
    lift_coefficient: 1.4396515865123436
    aero_power_W: 0.035784991685148
    damping_power_W: 0.0009921234794989478
    input_power_W: 0.03678018380389245
    rotation_amplitude_deg: 64.99438604806382
    alpha_midstroke_deg: 25.11765085585926
    flip_phase_deg: -14.696167629912225
    flip_duration: 0.162
    floquet_multipliers:
    - [-0.1313116545108991, 0.15520315471947782]
    - [-0.1313116545108991, -0.15520315471947782]
    - [-1.030977866592043e-05, 8.407552222239996e-05]
    - [-1.030977866592043e-05, -8.407552222239996e-05]
    stable: true
    periodicity_residual: 0.0006104335486652778
  verification: {status: verified, energy_balance_error: 8.34318627078515e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [3173355994.8953447, 0.0]
  - [0.014726743656142047, 0.03055996606724414]
  - [0.014726743656142047, -0.03055996606724414]
  - [4.1417819476612614e-07, 0.0]
  arclength: 0.07209566061039885
  newton_iterations: 2
- parameter: 8.231962620069952
  piece: 6
  frequency_hz: 8.23196262007
  initial_state: [0.8574622527800286, -1.0181020500890479, 21.37115758584755, 33.830530550717015]
  metrics:
    stroke_amplitude_deg: 53.819272476948555
    mean_lift_N: 0.014827444859503202
    mean_lift_gf: 1.5119785920271653
    mean_drag_N: 0.010855923763649501
    lift_to_drag: 1.3658390738844477
    lift_coefficient: 1.4331658924685433
    aero_power_W: 0.03637087470166982
    damping_power_W: 0.0010064034592922328
    input_power_W: 0.03741745454987857
    rotation_amplitude_deg: 64.97346059215165
    alpha_midstroke_deg: 25.164270187764174
    flip_phase_deg: -14.820307081828801
    flip_duration: 0.1595
    floquet_multipliers:
    - [-0.12491366922173197, 0.16667883031318362]
    - [-0.12491366922173197, -0.16667883031318362]
    - [5.150850034703824e-05, 6.210322200980764e-05]
    - [5.150850034703824e-05, -6.210322200980764e-05]
    stable: true
    periodicity_residual: 0.004376800049285708
  verification: {status: verified, energy_balance_error: 0.0010737338870275893, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [3613670687.328887, 0.0]
  - [0.009150685854036094, 0.03434446246358527]
  - [0.009150685854036094, -0.03434446246358527]
  - [-2.719895539911309e-07, 0.0]
  arclength: 0.0
  newton_iterations: 1
- parameter: 8.237558650904203
  piece: 6
  frequency_hz: 8.2375586509
  initial_state: [0.8594163973132187, -1.023612718725483, 21.577526220424904, 33.88259564182745]
  metrics:
    stroke_amplitude_deg: 53.997143909147916
    mean_lift_N: 0.014906331446221414
    mean_lift_gf: 1.5200227851734704
    mean_drag_N: 0.010914107013038228
    lift_to_drag: 1.3657857146181533
    lift_coefficient: 1.429370211467914
    aero_power_W: 0.03669485133223138
    damping_power_W: 0.0010177025613110008
    input_power_W: 0.03772129986265975
    rotation_amplitude_deg: 64.97546575929604
    alpha_midstroke_deg: 25.165340937753772
    flip_phase_deg: -14.839994269674111
    flip_duration: 0.15825000000000003
    floquet_multipliers:
    - [-0.1234444472824694, 0.17004721753404367]
    - [-0.1234444472824694, -0.17004721753404367]
    - [7.639738712757248e-05, 1.9358256743828437e-05]
    - [7.639738712757248e-05, -1.9358256743828437e-05]
    stable: true
    periodicity_residual: 0.0028115868163644713
  verification: {status: verified, energy_balance_error: 0.00023185757514215317, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [4535089657.270057, 0.0]
  - [0.01245270496413131, 0.0332645054492766]
  - [0.01245270496413131, -0.0332645054492766]
  - [-1.5344463723745325e-06, 0.0]
  arclength: 0.0125
  newton_iterations: 2
- parameter: 8.240285258146383
  piece: 6
  frequency_hz: 8.24028525815
  initial_state: [0.8601341611486731, -1.025230802938017, 21.66127346220594, 33.92739535705377]
  metrics:
    stroke_amplitude_deg: 54.064880027921994
    mean_lift_N: 0.01494112314403611
    mean_lift_gf: 1.5235705510073378
    mean_drag_N: 0.010940498641323456
    lift_to_drag: 1.365671130162373
    lift_coefficient: 1.4281730607496204
    aero_power_W: 0.03683633108275641
    damping_power_W: 0.0010218690590134134
    input_power_W: 0.037853493417359496
    rotation_amplitude_deg: 64.97623452668115
    alpha_midstroke_deg: 25.16583056193647
    flip_phase_deg: -14.837721255561819
    flip_duration: 0.15775
    floquet_multipliers:
    - [-0.12265270756332883, 0.17104110505345935]
    - [-0.12265270756332883, -0.17104110505345935]
    - [3.118737181290041e-05, 0.0]
    - [0.00019608512855999043, 0.0]
    stable: true
    periodicity_residual: 0.0038676414100880835
  verification: {status: verified, energy_balance_error: -0.00012434055579587706, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [18002913187.078598, 0.0]
  - [0.025001948242157963, 0.028052928879236043]
  - [0.025001948242157963, -0.028052928879236043]
  - [3.942230264812798e-07, 0.0]
  arclength: 0.0175
  newton_iterations: 2
- parameter: 8.248463458577357
  piece: 6
  frequency_hz: 8.24846345858
  initial_state: [0.8598744740345767, -1.0192024260510146, 21.73080686009913, 34.21230627575314]
  metrics:
    stroke_amplitude_deg: 54.06978777117645
    mean_lift_N: 0.015006352889127512
    mean_lift_gf: 1.53022213387115
    mean_drag_N: 0.010995915353756323
    lift_to_drag: 1.3647206627505712
    lift_coefficient: 1.4313053243631346
    aero_power_W: 0.037067984576404873
    damping_power_W: 0.0010201295322457738
    input_power_W: 0.03807059691028798
    rotation_amplitude_deg: 64.97653211264905
    alpha_midstroke_deg: 25.17458966458801
    flip_phase_deg: -14.716650249643592
    flip_duration: 0.15925000000000003
    floquet_multipliers:
    - [0.11442116565266208, 0.0]
    - [-0.22537592160020103, 0.0]
    - [-0.14110662620794395, 0.0]
    - [7.312767025447057e-08, 0.0]
    stable: true
    periodicity_residual: 0.011244754726764516
  verification: {status: verified, energy_balance_error: -0.000460124079586769, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [168164585969.34525, 0.0]
  - [0.03389691203957045, 0.0177257169762415]
  - [0.03389691203957045, -0.0177257169762415]
  - [2.485281365640784e-05, 0.0]
  arclength: 0.025500000000000002
  newton_iterations: 8
- parameter: 8.252056257324936
  piece: 6
  frequency_hz: 8.25205625732
  initial_state: [0.8595914741677476, -1.015560020663523, 21.745354990746858, 34.320844285188834]
  metrics:
    stroke_amplitude_deg: 54.05677190816871
    mean_lift_N: 0.015031522954529183
    mean_lift_gf: 1.5327887662483297
    mean_drag_N: 0.011017680073350949
    lift_to_drag: 1.3643092606116538
    lift_coefficient: 1.4331477970077957
    aero_power_W: 0.03715208994886281
    damping_power_W: 0.0010181650080640261
    input_power_W: 0.03814988934371644
    rotation_amplitude_deg: 64.97650673572811
    alpha_midstroke_deg: 25.17448174403985
    flip_phase_deg: -14.65561205774131
    flip_duration: 0.16
    floquet_multipliers:
    - [-0.2022329097218995, 0.0689595839084795]
    - [-0.2022329097218995, -0.0689595839084795]
    - [0.1413440214365296, 0.0]
    - [4.063712345389524e-08, 0.0]
    stable: true
    periodicity_residual: 0.005498277403957489
  verification: {status: verified, energy_balance_error: -0.0005338315146057152, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [141131778657.2095, 0.0]
  - [0.0340595867020181, 0.016720239047005137]
  - [0.0340595867020181, -0.016720239047005137]
  - [-1.0461253307833324e-05, 0.0]
  arclength: 0.030300000000000004
  newton_iterations: 5
- parameter: 8.256528695878119
  piece: 6
  frequency_hz: 8.25652869588
  initial_state: [0.8592157451773008, -1.0106330578644724, 21.757628686376787, 34.42398992929869]
  metrics:
    stroke_amplitude_deg: 54.037076089392954
    mean_lift_N: 0.015061561245630156
    mean_lift_gf: 1.535851819492911
    mean_drag_N: 0.011043429226221039
    lift_to_drag: 1.3638482157216745
    lift_coefficient: 1.4355022938306436
    aero_power_W: 0.037249816755464356
    damping_power_W: 0.0010153267321671004
    input_power_W: 0.03824255315940127
    rotation_amplitude_deg: 64.97643560741683
    alpha_midstroke_deg: 25.17470742611775
    flip_phase_deg: -14.578714903875627
    flip_duration: 0.16125
    floquet_multipliers:
    - [-0.17077615365796583, 0.08107512666027968]
    - [-0.17077615365796583, -0.08107512666027968]
    - [0.09629640035605169, 0.0]
    - [7.493841276821143e-08, 0.0]
    stable: true
    periodicity_residual: 0.0031276497775231224
  verification: {status: verified, energy_balance_error: -0.0005907118213584605, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [86486853702.77205, 0.0]
  - [0.033817122458178625, 0.015731397391285463]
  - [0.033817122458178625, -0.015731397391285463]
  - [-4.5020529218544846e-06, 0.0]
  arclength: 0.03654
  newton_iterations: 4
- parameter: 8.259240971813554
  piece: 6
  frequency_hz: 8.25924097181
  initial_state: [0.8589797912978646, -1.0074368850894486, 21.76193477354676, 34.46686997317698]
  metrics:
    stroke_amplitude_deg: 54.02349578506752
    mean_lift_N: 0.015079077482827438
    mean_lift_gf: 1.5376379785989545
    mean_drag_N: 0.011058278631302149
    lift_to_drag: 1.3636007904651455
    lift_coefficient: 1.4369501521262258
    aero_power_W: 0.03730527746219853
    damping_power_W: 0.0010134026189511495
    input_power_W: 0.03829547393071997
    rotation_amplitude_deg: 64.97637324284217
    alpha_midstroke_deg: 25.17510412227943
    flip_phase_deg: -14.531862330663412
    flip_duration: 0.16225
    floquet_multipliers:
    - [-0.15687333048200636, 0.07304884880288756]
    - [-0.15687333048200636, -0.07304884880288756]
    - [0.07588666979079516, 0.0]
    - [1.1263424459160452e-07, 0.0]
    stable: true
    periodicity_residual: 0.004181744659787128
  verification: {status: verified, energy_balance_error: -0.0006059763216846187, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [66402957963.08916, 0.0]
  - [0.033697190494617155, 0.015333760220091164]
  - [0.033697190494617155, -0.015333760220091164]
  - [1.9028204011012058e-05, 0.0]
  arclength: 0.04059600000000001
  newton_iterations: 4
- parameter: 8.26258390650026
  piece: 6
  frequency_hz: 8.2625839065
  initial_state: [0.8587065725345613, -1.003291257316195, 21.764453013270167, 34.48550210274533]
  metrics:
    stroke_amplitude_deg: 54.00661279428193
    mean_lift_N: 0.015100061309730888
    mean_lift_gf: 1.5397777334493317
    mean_drag_N: 0.011075638589903108
    lift_to_drag: 1.3633580752171317
    lift_coefficient: 1.43868473779056
    aero_power_W: 0.03736979847272923
    damping_power_W: 0.001010868858669467
    input_power_W: 0.03835768679018569
    rotation_amplitude_deg: 64.97629080042012
    alpha_midstroke_deg: 25.17618610372909
    flip_phase_deg: -14.47529574261111
    flip_duration: 0.16325000000000003
    floquet_multipliers:
    - [-0.1447767921877846, 0.06147743433821846]
    - [-0.1447767921877846, -0.06147743433821846]
    - [0.05760804830655499, 0.0]
    - [1.783111706217878e-07, 0.0]
    stable: true
    periodicity_residual: 0.004689152083628654
  verification: {status: verified, energy_balance_error: -0.0005991117592338913, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [33215419608.47608, 0.0]
  - [0.033057204448166164, 0.013977053288607409]
  - [0.033057204448166164, -0.013977053288607409]
  - [-1.1887496117020775e-05, 0.0]
  arclength: 0.04586880000000001
  newton_iterations: 6
- parameter: 8.265597479636597
  piece: 6
  frequency_hz: 8.26559747964
  initial_state: [0.8584433889866966, -0.9993092699214907, 21.76261558805258, 34.48271553684603]
  metrics:
    stroke_amplitude_deg: 53.98890694890026
    mean_lift_N: 0.015118041050123099
    mean_lift_gf: 1.5416111567276387
    mean_drag_N: 0.01109036221711264
    lift_to_drag: 1.363169277446653
    lift_coefficient: 1.4402918973054681
    aero_power_W: 0.03742311658706553
    damping_power_W: 0.001008326005761508
    input_power_W: 0.038409479160936386
    rotation_amplitude_deg: 64.97618813568894
    alpha_midstroke_deg: 25.17748635204914
    flip_phase_deg: -14.423760888818462
    flip_duration: 0.16425
    floquet_multipliers:
    - [-0.13719199594056725, 0.05149343699249564]
    - [-0.13719199594056725, -0.05149343699249564]
    - [0.04549873713087509, 0.0]
    - [2.588683636497604e-07, 0.0]
    stable: true
    periodicity_residual: 0.004520345726959675
  verification: {status: verified, energy_balance_error: -0.0005718232157906298, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [15709996966.754929, 0.0]
  - [0.031413336286301344, 0.0110818072715327]
  - [0.031413336286301344, -0.0110818072715327]
  - [-5.158308213290075e-07, 0.0]
  arclength: 0.05114160000000001
  newton_iterations: 6
- parameter: 8.266752695434372
  piece: 6
  frequency_hz: 8.26675269543
  initial_state: [0.8583819628792726, -0.9977247799200436, 21.76159320890206, 34.45235928689874]
  metrics:
    stroke_amplitude_deg: 53.98410337913422
    mean_lift_N: 0.015124902624964486
    mean_lift_gf: 1.5423108426388712
    mean_drag_N: 0.011095494399849515
    lift_to_drag: 1.3631571591050164
    lift_coefficient: 1.4407992774037375
    aero_power_W: 0.037442371493307404
    damping_power_W: 0.0010073546639313342
    input_power_W: 0.03842883409590991
    rotation_amplitude_deg: 64.97616549607214
    alpha_midstroke_deg: 25.178663612282058
    flip_phase_deg: -14.406328967068086
    flip_duration: 0.16475
    floquet_multipliers:
    - [-0.1349290529409044, 0.047910034633775106]
    - [-0.1349290529409044, -0.047910034633775106]
    - [0.04170780159701794, 0.0]
    - [2.9538772415567555e-07, 0.0]
    stable: true
    periodicity_residual: 0.0048783735259057565
  verification: {status: verified, energy_balance_error: -0.0005436558724807819, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [10484378633.7554, 0.0]
  - [0.031329670514374075, 0.008753240052458075]
  - [0.031329670514374075, -0.008753240052458075]
  - [1.6086163720532032e-06, 0.0]
  arclength: 0.05377800000000001
  newton_iterations: 6
- parameter: 8.267823694784987
  piece: 6
  frequency_hz: 8.26782369478
  initial_state: [0.8583006513881754, -0.9961787815177378, 21.75906347279973, 34.4289512337181]
  metrics:
    stroke_amplitude_deg: 53.977764252528964
    mean_lift_N: 0.01513089403556246
    mean_lift_gf: 1.5429217964914073
    mean_drag_N: 0.011100086513399922
    lift_to_drag: 1.3631329825489724
    lift_coefficient: 1.4413350986869229
    aero_power_W: 0.03745868821580319
    damping_power_W: 0.0010063421267756437
    input_power_W: 0.03844520801818275
    rotation_amplitude_deg: 64.97612528430427
    alpha_midstroke_deg: 25.179657880590714
    flip_phase_deg: -14.38896103912335
    flip_duration: 0.16525
    floquet_multipliers:
    - [-0.1331227324014011, 0.044663618052535235]
    - [-0.1331227324014011, -0.044663618052535235]
    - [0.03850828313103554, 0.0]
    - [3.323311582932322e-07, 0.0]
    stable: true
    periodicity_residual: 0.005138943762886114
  verification: {status: verified, energy_balance_error: -0.0005155993534151739, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [14444208126.212032, 0.0]
  - [0.03339607694691371, 0.011039971655564414]
  - [0.03339607694691371, -0.011039971655564414]
  - [5.2155940122486605e-06, 0.0]
  arclength: 0.05641440000000002
  newton_iterations: 4
- parameter: 8.269525138003733
  piece: 6
  frequency_hz: 8.269525138
  initial_state: [0.8581314140969308, -0.9936748126735866, 21.753569907845403, 34.4084944634886]
  metrics:
    stroke_amplitude_deg: 53.964953329995176
    mean_lift_N: 0.015140018989328506
    mean_lift_gf: 1.5438522828211985
    mean_drag_N: 0.011107420340435077
    lift_to_drag: 1.3630544739729793
    lift_coefficient: 1.4422954583835037
    aero_power_W: 0.037483577932432025
    damping_power_W: 0.0010046271141415655
    input_power_W: 0.03846979610024372
    rotation_amplitude_deg: 64.9760352036492
    alpha_midstroke_deg: 25.180849329509545
    flip_phase_deg: -14.359164075962777
    flip_duration: 0.16575
    floquet_multipliers:
    - [-0.13067910670300076, 0.03956988174826817]
    - [-0.13067910670300076, -0.03956988174826817]
    - [0.033901682190507446, 0.0]
    - [3.986581782961573e-07, 0.0]
    stable: true
    periodicity_residual: 0.005355683033561929
  verification: {status: verified, energy_balance_error: -0.00047852986488162595, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [7232775984.377588, 0.0]
  - [0.030829343705865743, 0.007382383402636034]
  - [0.030829343705865743, -0.007382383402636034]
  - [-8.778828792870643e-07, 0.0]
  arclength: 0.05984172000000002
  newton_iterations: 3
- parameter: 8.27005026636487
  piece: 6
  frequency_hz: 8.27005026636
  initial_state: [0.8581616336293466, -0.9929052846580269, 21.752994625088036, 34.35546708293243]
  metrics:
    stroke_amplitude_deg: 53.965805570243965
    mean_lift_N: 0.015143170392458948
    mean_lift_gf: 1.5441736365077725
    mean_drag_N: 0.01110910332468806
    lift_to_drag: 1.3631316542718503
    lift_coefficient: 1.4423669185964139
    aero_power_W: 0.03749101984774397
    damping_power_W: 0.0010042170770445077
    input_power_W: 0.03847821272769806
    rotation_amplitude_deg: 64.97605127795714
    alpha_midstroke_deg: 25.18259888678549
    flip_phase_deg: -14.354737881692161
    flip_duration: 0.16599999999999998
    floquet_multipliers:
    - [-0.1298061647408575, 0.038415685992244014]
    - [-0.1298061647408575, -0.038415685992244014]
    - [0.03270932677897838, 0.0]
    - [4.2029875606468315e-07, 0.0]
    stable: true
    periodicity_residual: 0.006240546797786251
  verification: {status: verified, energy_balance_error: -0.0004424373140950593, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [2327014335.7665644, 0.0]
  - [0.0410673457213199, 0.0]
  - [0.016264347281087926, 0.0]
  - [-3.289517753410611e-06, 0.0]
  arclength: 0.062069478000000025
  newton_iterations: 6
- parameter: 8.270372104148414
  piece: 6
  frequency_hz: 8.27037210415
  initial_state: [0.8581421355482081, -0.992393587284204, 21.751509602251108, 34.33997026582953]
  metrics:
    stroke_amplitude_deg: 53.96389648150625
    mean_lift_N: 0.01514481533837511
    mean_lift_gf: 1.5443413743097907
    mean_drag_N: 0.011110232989401527
    lift_to_drag: 1.3631411107959954
    lift_coefficient: 1.4425133879960461
    aero_power_W: 0.03749489147215858
    damping_power_W: 0.0010038716032308298
    input_power_W: 0.03848233706854771
    rotation_amplitude_deg: 64.97603782578138
    alpha_midstroke_deg: 25.183219519266725
    flip_phase_deg: -14.349937724413989
    flip_duration: 0.16625
    floquet_multipliers:
    - [-0.1292763538842887, 0.03763826148545392]
    - [-0.1292763538842887, -0.03763826148545392]
    - [0.0319789394413521, 0.0]
    - [4.344984195937379e-07, 0.0]
    stable: true
    periodicity_residual: 0.006510441506345181
  verification: {status: verified, energy_balance_error: -0.00042684535537541515, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [3802503689.091539, 0.0]
  - [0.03701967894828886, 0.0]
  - [0.025265879197897557, 0.0]
  - [2.814642934386574e-06, 0.0]
  arclength: 0.06318335700000002
  newton_iterations: 4
- parameter: 8.270737258254849
  piece: 6
  frequency_hz: 8.27073725825
  initial_state: [0.8581264854053492, -0.9918165619000001, 21.749972033695137, 34.31910187462664]
  metrics:
    stroke_amplitude_deg: 53.962083136286076
    mean_lift_N: 0.015146715988976475
    mean_lift_gf: 1.5445351867331327
    mean_drag_N: 0.011111493876017474
    lift_to_drag: 1.3631574798118222
    lift_coefficient: 1.4426639875498743
    aero_power_W: 0.037499356523938376
    damping_power_W: 0.0010034928602481764
    input_power_W: 0.0384871398830298
    rotation_amplitude_deg: 64.97602631760556
    alpha_midstroke_deg: 25.18402978246211
    flip_phase_deg: -14.344813451583903
    flip_duration: 0.16625
    floquet_multipliers:
    - [-0.1289049955098543, 0.03664007944571189]
    - [-0.1289049955098543, -0.03664007944571189]
    - [0.031166468275338297, 0.0]
    - [4.500427459425369e-07, 0.0]
    stable: true
    periodicity_residual: 0.006874684083109092
  verification: {status: verified, energy_balance_error: -0.00040817533348797816, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [1479429615.1332908, 0.0]
  - [0.041779480744096285, 0.0]
  - [0.012901948525477403, 0.0]
  - [1.3320801797788937e-06, 0.0]
  arclength: 0.06463139970000002
  newton_iterations: 3
- parameter: 8.271236415980834
  piece: 6
  frequency_hz: 8.27123641598
  initial_state: [0.8580903422104245, -0.9909868887709274, 21.747005077797155, 34.294168687186094]
  metrics:
    stroke_amplitude_deg: 53.95859021055868
    mean_lift_N: 0.01514912062275489
    mean_lift_gf: 1.544780391138145
    mean_drag_N: 0.011113132856152608
    lift_to_drag: 1.3631728171384023
    lift_coefficient: 1.4429056617065759
    aero_power_W: 0.03750465561264433
    damping_power_W: 0.001002914155202468
    input_power_W: 0.03849288379559451
    rotation_amplitude_deg: 64.97599939981713
    alpha_midstroke_deg: 25.185147072310873
    flip_phase_deg: -14.337141560371743
    flip_duration: 0.1665
    floquet_multipliers:
    - [-0.1283538860423536, 0.035322153419629326]
    - [-0.1283538860423536, -0.035322153419629326]
    - [0.030103021743918643, 0.0]
    - [4.7212224641329476e-07, 0.0]
    stable: true
    periodicity_residual: 0.007335511065951206
  verification: {status: verified, energy_balance_error: -0.000381524344350768, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [6699695383.900639, 0.0]
  - [0.03590404891718236, 0.006023583966833231]
  - [0.03590404891718236, -0.006023583966833231]
  - [2.778596601199017e-06, 0.0]
  arclength: 0.06651385521000003
  newton_iterations: 3
- parameter: 8.27236829127079
  piece: 6
  frequency_hz: 8.27236829127
  initial_state: [0.8579395953985395, -0.9891066544098077, 21.739429000119333, 34.27696520297394]
  metrics:
    stroke_amplitude_deg: 53.946554087790936
    mean_lift_N: 0.015154281495031424
    mean_lift_gf: 1.545306653651494
    mean_drag_N: 0.01111737299633077
    lift_to_drag: 1.3631171230859138
    lift_coefficient: 1.443646230847044
    aero_power_W: 0.037517040204574005
    damping_power_W: 0.0010015106376035103
    input_power_W: 0.038505276467843776
    rotation_amplitude_deg: 64.9759021066939
    alpha_midstroke_deg: 25.18627029149292
    flip_phase_deg: -14.31554352996351
    flip_duration: 0.16725
    floquet_multipliers:
    - [-0.12691544232372173, 0.032588637180425095]
    - [-0.12691544232372173, -0.032588637180425095]
    - [0.027748041746233958, 0.0]
    - [5.285228677028335e-07, 0.0]
    stable: true
    periodicity_residual: 0.007809997957418978
  verification: {status: verified, energy_balance_error: -0.00034474169650035747, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [7054837763.131825, 0.0]
  - [0.03584075826328188, 0.009413852371253447]
  - [0.03584075826328188, -0.009413852371253447]
  - [3.005040387081479e-06, 0.0]
  arclength: 0.06896104737300003
  newton_iterations: 3
- parameter: 8.272494000097268
  piece: 6
  frequency_hz: 8.2724940001
  initial_state: [0.8580411829917824, -0.9889871008396481, 21.741030563527207, 34.21709430435079]
  metrics:
    stroke_amplitude_deg: 53.952761083346545
    mean_lift_N: 0.015155517415183804
    mean_lift_gf: 1.545432682433227
    mean_drag_N: 0.01111718184028216
    lift_to_drag: 1.3632517334806094
    lift_coefficient: 1.4433879236268141
    aero_power_W: 0.037518999535009215
    damping_power_W: 0.0010015821192358697
    input_power_W: 0.03850867321929453
    rotation_amplitude_deg: 64.97595825505562
    alpha_midstroke_deg: 25.190104002914893
    flip_phase_deg: -14.320363838949714
    flip_duration: 0.16725
    floquet_multipliers:
    - [-0.12684004139017124, 0.03235158502230187]
    - [-0.12684004139017124, -0.03235158502230187]
    - [0.027589391763482775, 0.0]
    - [5.327466653119079e-07, 0.0]
    stable: true
    periodicity_residual: 0.008715768363380394
  verification: {status: verified, energy_balance_error: -0.0003092403335410326, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-93550613.27832544, 0.0]
  - [0.05063277295282247, 0.0]
  - [-0.012351045749305763, 0.0]
  - [-2.1246021429354288e-08, 0.0]
  arclength: 0.07055172227895003
  newton_iterations: 8
- parameter: 8.272676827072571
  piece: 6
  frequency_hz: 8.27267682707
  initial_state: [0.857981235036469, -0.9887408830170992, 21.739281324105743, 34.239832539865375]
  metrics:
    stroke_amplitude_deg: 53.949821270971086
    mean_lift_N: 0.015156213298036203
    mean_lift_gf: 1.5455036427359192
    mean_drag_N: 0.011117874341106638
    lift_to_drag: 1.363229411758903
    lift_coefficient: 1.4435477077802703
    aero_power_W: 0.03752058659290887
    damping_power_W: 0.001001309938180901
    input_power_W: 0.03851015309967822
    rotation_amplitude_deg: 64.97592244422958
    alpha_midstroke_deg: 25.191367946939327
    flip_phase_deg: -14.316056385914958
    flip_duration: 0.16725
    floquet_multipliers:
    - [-0.12643819535698708, 0.03202391835956181]
    - [-0.12643819535698708, -0.03202391835956181]
    - [0.027204138009174674, 0.0]
    - [5.44081933600428e-07, 0.0]
    stable: true
    periodicity_residual: 0.008361944403786905
  verification: {status: verified, energy_balance_error: -0.00030494377368876633, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-791086704.2887799, 0.0]
  - [0.04578436421548067, 0.009159538055318715]
  - [0.04578436421548067, -0.009159538055318715]
  - [8.218480494373875e-08, 0.0]
  arclength: 0.07150612722252003
  newton_iterations: 5
- parameter: 8.272798978476825
  piece: 6
  frequency_hz: 8.27279897848
  initial_state: [0.8579333997610001, -0.9885534064847923, 21.737755131687564, 34.2569630913535]
  metrics:
    stroke_amplitude_deg: 53.94742912216129
    mean_lift_N: 0.015156636264501104
    mean_lift_gf: 1.5455467733120998
    mean_drag_N: 0.011118367876428555
    lift_to_drag: 1.3632069412484418
    lift_coefficient: 1.44367338583942
    aero_power_W: 0.037521584581905014
    damping_power_W: 0.0010011135435007525
    input_power_W: 0.03851100459005831
    rotation_amplitude_deg: 64.9758932069949
    alpha_midstroke_deg: 25.19203014866571
    flip_phase_deg: -14.312779261132963
    flip_duration: 0.16737500000000002
    floquet_multipliers:
    - [-0.12676650413101798, 0.031283673003800846]
    - [-0.12676650413101798, -0.031283673003800846]
    - [0.026931756188903786, 0.0]
    - [5.483930688094179e-07, 0.0]
    stable: true
    periodicity_residual: 0.00812198120164165
  verification: {status: verified, energy_balance_error: -0.00030364139995651913, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-207694292.8340807, 0.0]
  - [0.08838967764816429, 0.0]
  - [0.04523629290617722, 0.0]
  - [-3.660689199143418e-07, 0.0]
  arclength: 0.07212649043584053
  newton_iterations: 3
- parameter: 8.324413197825091
  piece: 6
  frequency_hz: 8.32441319783
  initial_state: [0.8584761294303802, -0.9855667038693489, 22.28848229477234, 32.30786133888856]
  metrics:
    stroke_amplitude_deg: 54.19410763669945
    mean_lift_N: 0.015512995388782347
    mean_lift_gf: 1.5818852909793197
    mean_drag_N: 0.011340412849011314
    lift_to_drag: 1.3679392095619172
    lift_coefficient: 1.446095042393521
    aero_power_W: 0.038786179170247966
    damping_power_W: 0.0010107469268291224
    input_power_W: 0.03979292968627026
    rotation_amplitude_deg: 64.9811787984619
    alpha_midstroke_deg: 25.17302698480697
    flip_phase_deg: -14.361278168450815
    flip_duration: 0.17049999999999998
    floquet_multipliers:
    - [-0.1097889195382967, 0.04568136067953367]
    - [-0.1097889195382967, -0.04568136067953367]
    - [-7.568581768066282e-05, 0.00010344189514627549]
    - [-7.568581768066282e-05, -0.00010344189514627549]
    stable: true
    periodicity_residual: 0.00354055995301295
  verification: {status: verified, energy_balance_error: -0.00010043017285571391, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [383511884625.29224, 0.0]
  - [0.07776550255008326, 0.0]
  - [0.03052916600758102, 0.0]
  - [0.00010520141985679664, 0.0]
  arclength: 0.12374070978410617
  newton_iterations: 7
- parameter: 8.322798978476825
  piece: 7
  frequency_hz: 8.32279897848
  initial_state: [0.8580233579155936, -0.9824253839545276, 22.224586431998272, 32.42812482629695]
  metrics:
    stroke_amplitude_deg: 54.143185773395864
    mean_lift_N: 0.0154941046911932
    mean_lift_gf: 1.5799589759187083
    mean_drag_N: 0.011328177508351805
    lift_to_drag: 1.3677491087838292
    lift_coefficient: 1.447613534516399
    aero_power_W: 0.03870185891137107
    damping_power_W: 0.0010069679013645322
    input_power_W: 0.03970883671208841
    rotation_amplitude_deg: 65.00330090172538
    alpha_midstroke_deg: 25.24805552394585
    flip_phase_deg: -14.3201741715086
    flip_duration: 0.1715
    floquet_multipliers:
    - [-0.10976967442903159, 0.043887341610168426]
    - [-0.10976967442903159, -0.043887341610168426]
    - [-0.00010309351650899371, 7.81103107286986e-05]
    - [-0.00010309351650899371, -7.81103107286986e-05]
    stable: true
    periodicity_residual: 4.224312231715424e-06
  verification: {status: verified, energy_balance_error: 2.4929848450068747e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.10976967442903159, 0.043887341610168426]
  - [-0.10976967442903159, -0.043887341610168426]
  - [-0.00010309351650899371, 7.81103107286986e-05]
  - [-0.00010309351650899371, -7.81103107286986e-05]
  arclength: 0.0
  newton_iterations: 0
- parameter: 8.422798978476825
  piece: 7
  frequency_hz: 8.42279897848
  initial_state: [0.860915706134118, -0.9992143144136959, 23.665437856369355, 27.43905110020541]
  metrics:
    stroke_amplitude_deg: 54.9082980195908
    mean_lift_N: 0.0162559217637274
    mean_lift_gf: 1.6576426979373589
    mean_drag_N: 0.011788822460295365
    lift_to_drag: 1.3789266755417837
    lift_coefficient: 1.4419006434983745
    aero_power_W: 0.04157828939145084
    damping_power_W: 0.001049660311729235
    input_power_W: 0.04262794540653947
    rotation_amplitude_deg: 64.9705260096198
    alpha_midstroke_deg: 25.159649020477517
    flip_phase_deg: -14.772617642734964
    flip_duration: 0.17125
    floquet_multipliers:
    - [-0.10179834031134118, 0.10251449945137567]
    - [-0.10179834031134118, -0.10251449945137567]
    - [0.003185824830385414, 0.0]
    - [3.130637676306142e-06, 0.0]
    stable: true
    periodicity_residual: 6.950226987826196e-07
  verification: {status: verified, energy_balance_error: -1.0079398775489922e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.10179834031134118, 0.10251449945137567]
  - [-0.10179834031134118, -0.10251449945137567]
  - [0.003185824830385414, 0.0]
  - [3.130637676306142e-06, 0.0]
  arclength: 0.09999999999999964
  newton_iterations: 0
- parameter: 8.622798978476824
  piece: 7
  frequency_hz: 8.62279897848
  initial_state: [0.8717686593721694, -1.0741586362307698, 27.243068806657092, 18.48989231950428]
  metrics:
    stroke_amplitude_deg: 57.105373738551584
    mean_lift_N: 0.018005129665333398
    mean_lift_gf: 1.8360122636510325
    mean_drag_N: 0.012749524934097391
    lift_to_drag: 1.4122196519793762
    lift_coefficient: 1.4088292013764305
    aero_power_W: 0.04836164598876065
    damping_power_W: 0.0011878053321783158
    input_power_W: 0.04954943370344686
    rotation_amplitude_deg: 65.01211185161033
    alpha_midstroke_deg: 25.19783524250681
    flip_phase_deg: -16.002378989982578
    flip_duration: 0.15425
    floquet_multipliers:
    - [-0.05377145226155737, 0.17246171892477422]
    - [-0.05377145226155737, -0.17246171892477422]
    - [0.0008969656396853098, 0.0]
    - [5.1326154197912515e-06, 0.0]
    stable: true
    periodicity_residual: 1.6611562235241681e-06
  verification: {status: verified, energy_balance_error: -3.555538538043821e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.05377145226155737, 0.17246171892477422]
  - [-0.05377145226155737, -0.17246171892477422]
  - [0.0008969656396853098, 0.0]
  - [5.1326154197912515e-06, 0.0]
  arclength: 0.29999999999999893
  newton_iterations: 0
- parameter: 8.922798978476825
  piece: 7
  frequency_hz: 8.92279897848
  initial_state: [0.872388274089616, -1.082684987535401, 32.140144104902625, 10.858041816156762]
  metrics:
    stroke_amplitude_deg: 59.47633547595062
    mean_lift_N: 0.02076152346705647
    mean_lift_gf: 2.117086208547921
    mean_drag_N: 0.014361814000871333
    lift_to_drag: 1.445605928735525
    lift_coefficient: 1.3985602068545278
    aero_power_W: 0.05935308774399492
    damping_power_W: 0.0013162841920143083
    input_power_W: 0.06066937225022325
    rotation_amplitude_deg: 64.98989136809978
    alpha_midstroke_deg: 25.175219012346517
    flip_phase_deg: -16.439320749610893
    flip_duration: 0.15425
    floquet_multipliers:
    - [-0.025099843421471923, 0.14863933469231824]
    - [-0.025099843421471923, -0.14863933469231824]
    - [0.007933614469216827, 0.0]
    - [4.995467368043991e-07, 0.0]
    stable: true
    periodicity_residual: 2.9812833619492634e-08
  verification: {status: verified, energy_balance_error: 5.1791210455165886e-09, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.025099843421471923, 0.14863933469231824]
  - [-0.025099843421471923, -0.14863933469231824]
  - [0.007933614469216827, 0.0]
  - [4.995467368043991e-07, 0.0]
  arclength: 0.5999999999999996
  newton_iterations: 0
- parameter: 9.222798978476826
  piece: 7
  frequency_hz: 9.22279897848
  initial_state: [0.8632508230235769, -1.105671223571878, 37.71105514009916, 8.23607008477568]
  metrics:
    stroke_amplitude_deg: 61.98186471874353
    mean_lift_N: 0.023835387083629877
    mean_lift_gf: 2.430533065178208
    mean_drag_N: 0.016118400137663618
    lift_to_drag: 1.4787687909505418
    lift_coefficient: 1.3838213258463026
    aero_power_W: 0.07246104126507003
    damping_power_W: 0.0014698731663103906
    input_power_W: 0.07393091512109126
    rotation_amplitude_deg: 65.03195453358886
    alpha_midstroke_deg: 25.206746636216852
    flip_phase_deg: -16.909452571711842
    flip_duration: 0.14975000000000002
    floquet_multipliers:
    - [-0.0038305755362998233, 0.13191025725994748]
    - [-0.0038305755362998233, -0.13191025725994748]
    - [0.006045554301720374, 0.0]
    - [5.019982679098522e-07, 0.0]
    stable: true
    periodicity_residual: 4.160890509325696e-06
  verification: {status: verified, energy_balance_error: 9.329126317655197e-09, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.0038305755362998233, 0.13191025725994748]
  - [-0.0038305755362998233, -0.13191025725994748]
  - [0.006045554301720374, 0.0]
  - [5.019982679098522e-07, 0.0]
  arclength: 0.9000000000000004
  newton_iterations: 0
- parameter: 9.522798978476827
  piece: 7
  frequency_hz: 9.52279897848
  initial_state: [0.8393861771701, -1.1251334800738142, 43.906305978128245, -7.103092908717071]
  metrics:
    stroke_amplitude_deg: 64.49715746594886
    mean_lift_N: 0.027114498456849833
    mean_lift_gf: 2.764909368321479
    mean_drag_N: 0.017949660798163476
    lift_to_drag: 1.5105855626878508
    lift_coefficient: 1.3636526598547558
    aero_power_W: 0.0878028766760689
    damping_power_W: 0.0016577768698640926
    input_power_W: 0.0894606536163994
    rotation_amplitude_deg: 65.03853413028597
    alpha_midstroke_deg: 25.175053778352737
    flip_phase_deg: -17.749820720827774
    flip_duration: 0.1405
    floquet_multipliers:
    - [-0.01534667298075202, 0.19698928376360872]
    - [-0.01534667298075202, -0.19698928376360872]
    - [0.06632164674156188, 0.0]
    - [1.2873391471955217e-08, 0.0]
    stable: true
    periodicity_residual: 5.288011548598451e-09
  verification: {status: verified, energy_balance_error: 7.876805298145355e-10, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.01534667298075202, 0.19698928376360872]
  - [-0.01534667298075202, -0.19698928376360872]
  - [0.06632164674156188, 0.0]
  - [1.2873391471955217e-08, 0.0]
  arclength: 1.200000000000001
  newton_iterations: 0
- parameter: 9.822798978476827
  piece: 7
  frequency_hz: 9.82279897848
  initial_state: [0.7973217553531055, -1.1253261930632983, 49.5322048828039, 11.15881236481992]
  metrics:
    stroke_amplitude_deg: 66.38604121990787
    mean_lift_N: 0.030298520187309014
    mean_lift_gf: 3.0895892264238056
    mean_drag_N: 0.01975320571285916
    lift_to_drag: 1.533853321214842
    lift_coefficient: 1.3517921915271878
    aero_power_W: 0.10401101180947389
    damping_power_W: 0.0018295703727421826
    input_power_W: 0.10584058258285696
    rotation_amplitude_deg: 65.03288645088537
    alpha_midstroke_deg: 25.197925455404082
    flip_phase_deg: -18.654060737269326
    flip_duration: 0.1365
    floquet_multipliers:
    - [0.0769597237056147, 0.11390132531488172]
    - [0.0769597237056147, -0.11390132531488172]
    - [0.029437817941427257, 0.0]
    - [4.380846428743176e-08, 0.0]
    stable: true
    periodicity_residual: 1.7201563966718925e-07
  verification: {status: verified, energy_balance_error: 3.7853238912843845e-09, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.0769597237056147, 0.11390132531488172]
  - [0.0769597237056147, -0.11390132531488172]
  - [0.029437817941427257, 0.0]
  - [4.380846428743176e-08, 0.0]
  arclength: 1.5000000000000018
  newton_iterations: 0
- parameter: 10.122798978476828
  piece: 7
  frequency_hz: 10.1227989785
  initial_state: [0.7412667010164572, -1.12296990722799, 55.44067449808779, 10.764625971206739]
  metrics:
    stroke_amplitude_deg: 67.8404228938875
    mean_lift_N: 0.03354575722585082
    mean_lift_gf: 3.420715251982157
    mean_drag_N: 0.02164467505214322
    lift_to_drag: 1.5498388007691146
    lift_coefficient: 1.3494967799038273
    aero_power_W: 0.12057779226032762
    damping_power_W: 0.0019736010057397925
    input_power_W: 0.12255139321882097
    rotation_amplitude_deg: 65.07118424143364
    alpha_midstroke_deg: 25.24382557179856
    flip_phase_deg: -18.701027029994076
    flip_duration: 0.137
    floquet_multipliers:
    - [0.07547150679239024, 0.09629222972859598]
    - [0.07547150679239024, -0.09629222972859598]
    - [0.01254531583126893, 0.0]
    - [9.106533707618421e-08, 0.0]
    stable: true
    periodicity_residual: 4.8898571069902524e-08
  verification: {status: verified, energy_balance_error: -3.8552353504637325e-10, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.07547150679239024, 0.09629222972859598]
  - [0.07547150679239024, -0.09629222972859598]
  - [0.01254531583126893, 0.0]
  - [9.106533707618421e-08, 0.0]
  arclength: 1.8000000000000025
  newton_iterations: 0
- parameter: 10.422798978476829
  piece: 7
  frequency_hz: 10.4227989785
  initial_state: [0.6688753132419482, -1.1283412738515417, 61.89555458321004, -21.04150428436573]
  metrics:
    stroke_amplitude_deg: 69.07127761521336
    mean_lift_N: 0.03649157391541812
    mean_lift_gf: 3.7211049558634315
    mean_drag_N: 0.023303186697585136
    lift_to_drag: 1.5659477988561827
    lift_coefficient: 1.335800077979753
    aero_power_W: 0.13793769069906975
    damping_power_W: 0.002165757924213347
    input_power_W: 0.1401034485275065
    rotation_amplitude_deg: 65.03739357343414
    alpha_midstroke_deg: 25.242998298535937
    flip_phase_deg: -19.706304969113027
    flip_duration: 0.13125
    floquet_multipliers:
    - [0.10678218076948855, 0.0703295595210417]
    - [0.10678218076948855, -0.0703295595210417]
    - [0.05325724355416557, 0.0]
    - [1.7515612534967502e-08, 0.0]
    stable: true
    periodicity_residual: 6.372852789859796e-08
  verification: {status: verified, energy_balance_error: -6.836133858694033e-10, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.10678218076948855, 0.0703295595210417]
  - [0.10678218076948855, -0.0703295595210417]
  - [0.05325724355416557, 0.0]
  - [1.7515612534967502e-08, 0.0]
  arclength: 2.100000000000003
  newton_iterations: 0
- parameter: 10.72279897847683
  piece: 7
  frequency_hz: 10.7227989785
  initial_state: [0.5858240597009542, -1.1157612970939532, 66.76772183569068, -4.088119647110772]
  metrics:
    stroke_amplitude_deg: 69.75415102453869
    mean_lift_N: 0.0393263488517552
    mean_lift_gf: 4.010171552136071
    mean_drag_N: 0.024993820204810138
    lift_to_drag: 1.5734428962638822
    lift_coefficient: 1.3336435084096905
    aero_power_W: 0.15412386961146413
    damping_power_W: 0.002314818939108924
    input_power_W: 0.156438687166698
    rotation_amplitude_deg: 65.07741889493253
    alpha_midstroke_deg: 25.18762319279075
    flip_phase_deg: -19.741062675302363
    flip_duration: 0.13125
    floquet_multipliers:
    - [0.17378160028157202, 0.1332724251279261]
    - [0.17378160028157202, -0.1332724251279261]
    - [0.05205841685477671, 0.0]
    - [5.286974665332368e-09, 0.0]
    stable: true
    periodicity_residual: 5.943575469585551e-07
  verification: {status: verified, energy_balance_error: -8.846117706986895e-09, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.17378160028157202, 0.1332724251279261]
  - [0.17378160028157202, -0.1332724251279261]
  - [0.05205841685477671, 0.0]
  - [5.286974665332368e-09, 0.0]
  arclength: 2.400000000000004
  newton_iterations: 0
- parameter: 11.02279897847683
  piece: 7
  frequency_hz: 11.0227989785
  initial_state: [0.4934371457608307, -1.1321015791017714, 72.13309792715378, -34.01773237747806]
  metrics:
    stroke_amplitude_deg: 69.89231296024369
    mean_lift_N: 0.041678528720719026
    mean_lift_gf: 4.250027146958342
    mean_drag_N: 0.02644017907251728
    lift_to_drag: 1.5763330727226785
    lift_coefficient: 1.3322396360960893
    aero_power_W: 0.16864297603484787
    damping_power_W: 0.0024538999935919265
    input_power_W: 0.17109687634171236
    rotation_amplitude_deg: 65.10348951763413
    alpha_midstroke_deg: 25.197846476023358
    flip_phase_deg: -19.991242292640727
    flip_duration: 0.13225
    floquet_multipliers:
    - [0.11617904190226742, 0.040346498287091866]
    - [0.11617904190226742, -0.040346498287091866]
    - [-2.3247822956178938e-05, 1.8928491247970246e-05]
    - [-2.3247822956178938e-05, -1.8928491247970246e-05]
    stable: true
    periodicity_residual: 5.289946828468358e-07
  verification: {status: verified, energy_balance_error: 1.8309659847009704e-09, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.11617904190226742, 0.040346498287091866]
  - [0.11617904190226742, -0.040346498287091866]
  - [-2.3247822956178938e-05, 1.8928491247970246e-05]
  - [-2.3247822956178938e-05, -1.8928491247970246e-05]
  arclength: 2.7000000000000046
  newton_iterations: 0
- parameter: 11.32279897847683
  piece: 7
  frequency_hz: 11.3227989785
  initial_state: [0.3929352289067477, -1.110253993744159, 74.92353062511887, 11.705424350136626]
  metrics:
    stroke_amplitude_deg: 69.67424604969236
    mean_lift_N: 0.04356916388082414
    mean_lift_gf: 4.442818279516873
    mean_drag_N: 0.027636963876600022
    lift_to_drag: 1.576481558370953
    lift_coefficient: 1.3281271260270455
    aero_power_W: 0.18145988399021082
    damping_power_W: 0.0026022043522016523
    input_power_W: 0.18406208800323248
    rotation_amplitude_deg: 65.06595079007911
    alpha_midstroke_deg: 25.212301254322444
    flip_phase_deg: -20.405265334080383
    flip_duration: 0.13175
    floquet_multipliers:
    - [0.13489541934008484, 0.0]
    - [0.12466218350224877, 0.0]
    - [0.006802237814494916, 0.0]
    - [1.3854420386662757e-07, 0.0]
    stable: true
    periodicity_residual: 3.7119628776202956e-07
  verification: {status: verified, energy_balance_error: -1.8427476946972542e-09, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.13489541934008484, 0.0]
  - [0.12466218350224877, 0.0]
  - [0.006802237814494916, 0.0]
  - [1.3854420386662757e-07, 0.0]
  arclength: 3.0000000000000053
  newton_iterations: 0
- parameter: 11.622798978476832
  piece: 7
  frequency_hz: 11.6227989785
  initial_state: [0.28654528414978436, -1.0993197989467562, 78.2778596788818, -15.723235308966375]
  metrics:
    stroke_amplitude_deg: 69.02524485734676
    mean_lift_N: 0.044624604356531664
    mean_lift_gf: 4.550443256008083
    mean_drag_N: 0.028315321322653908
    lift_to_drag: 1.5759879200392255
    lift_coefficient: 1.315375004511406
    aero_power_W: 0.19185871024675755
    damping_power_W: 0.0027802274372703806
    input_power_W: 0.19463886897693353
    rotation_amplitude_deg: 65.09569608943131
    alpha_midstroke_deg: 25.201642735027065
    flip_phase_deg: -21.690447126002685
    flip_duration: 0.1285
    floquet_multipliers:
    - [1.2532965804057383e-08, 0.0]
    - [0.16867310992041074, 0.0]
    - [0.11736966092070165, 0.0]
    - [0.09560997038290853, 0.0]
    stable: true
    periodicity_residual: 3.606379287221848e-06
  verification: {status: verified, energy_balance_error: -3.529978095420323e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [1.2532965804057383e-08, 0.0]
  - [0.16867310992041074, 0.0]
  - [0.11736966092070165, 0.0]
  - [0.09560997038290853, 0.0]
  arclength: 3.300000000000006
  newton_iterations: 0
- parameter: 11.922798978476832
  piece: 7
  frequency_hz: 11.9227989785
  initial_state: [0.18586550162392093, -1.1295352097912965, 79.01068616675346, 63.39661518008393]
  metrics:
    stroke_amplitude_deg: 67.8819190718548
    mean_lift_N: 0.045584097307753556
    mean_lift_gf: 4.648284307867983
    mean_drag_N: 0.02912534406724376
    lift_to_drag: 1.5651007316002963
    lift_coefficient: 1.3202654653999197
    aero_power_W: 0.19860461703004872
    damping_power_W: 0.0028708675808405346
    input_power_W: 0.2014754836578474
    rotation_amplitude_deg: 65.12173447213114
    alpha_midstroke_deg: 25.246708243903296
    flip_phase_deg: -21.54997795555467
    flip_duration: 0.13325
    floquet_multipliers:
    - [0.1748429174090246, 0.0]
    - [2.3295657828117933e-08, 0.0]
    - [0.0862509754589657, 0.0]
    - [0.0912187055987531, 0.0]
    stable: true
    periodicity_residual: 2.132121498950108e-07
  verification: {status: verified, energy_balance_error: -4.730311814641502e-09, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.1748429174090246, 0.0]
  - [2.3295657828117933e-08, 0.0]
  - [0.0862509754589657, 0.0]
  - [0.0912187055987531, 0.0]
  arclength: 3.6000000000000068
  newton_iterations: 0
- parameter: 12.222798978476833
  piece: 7
  frequency_hz: 12.2227989785
  initial_state: [0.08436201899223049, -1.073344597261765, 81.03218129663244, -11.118078119812813]
  metrics:
    stroke_amplitude_deg: 66.47805053034345
    mean_lift_N: 0.04600246641630672
    mean_lift_gf: 4.690946084168061
    mean_drag_N: 0.029644078135052248
    lift_to_drag: 1.5518265134347933
    lift_coefficient: 1.3218914668720938
    aero_power_W: 0.20261226280873473
    damping_power_W: 0.002970643896453831
    input_power_W: 0.20558290728302095
    rotation_amplitude_deg: 65.10637384099208
    alpha_midstroke_deg: 25.150990616234758
    flip_phase_deg: -21.53435692075443
    flip_duration: 0.136
    floquet_multipliers:
    - [0.24059139359976087, 0.0]
    - [0.07749884982295649, 0.0]
    - [0.005609509457294323, 0.0]
    - [4.5425494738505417e-07, 0.0]
    stable: true
    periodicity_residual: 7.540540965614358e-07
  verification: {status: verified, energy_balance_error: 2.8107024676402773e-09, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.24059139359976087, 0.0]
  - [0.07749884982295649, 0.0]
  - [0.005609509457294323, 0.0]
  - [4.5425494738505417e-07, 0.0]
  arclength: 3.9000000000000075
  newton_iterations: 0
- parameter: 12.522798978476834
  piece: 7
  frequency_hz: 12.5227989785
  initial_state: [-0.009585926287222383, -1.1255702112628607, 83.08032420561946, -92.69411221138398]
  metrics:
    stroke_amplitude_deg: 64.60842747636418
    mean_lift_N: 0.045451495838023936
    mean_lift_gf: 4.634762721013184
    mean_drag_N: 0.029574213008973303
    lift_to_drag: 1.536862395095119
    lift_coefficient: 1.3172845315347212
    aero_power_W: 0.20292635756609548
    damping_power_W: 0.0030776894733903553
    input_power_W: 0.20600398415061197
    rotation_amplitude_deg: 65.1374562806127
    alpha_midstroke_deg: 25.189111196645992
    flip_phase_deg: -22.40706588777729
    flip_duration: 0.1375
    floquet_multipliers:
    - [0.13529649004871802, 0.019937121628979967]
    - [0.13529649004871802, -0.019937121628979967]
    - [0.1062574750382693, 0.0]
    - [4.5575867404568735e-08, 0.0]
    stable: true
    periodicity_residual: 1.934428953698486e-06
  verification: {status: verified, energy_balance_error: -3.05279891182187e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.13529649004871802, 0.019937121628979967]
  - [0.13529649004871802, -0.019937121628979967]
  - [0.1062574750382693, 0.0]
  - [4.5575867404568735e-08, 0.0]
  arclength: 4.200000000000008
  newton_iterations: 0
- parameter: 12.822798978476834
  piece: 7
  frequency_hz: 12.8227989785
  initial_state: [-0.10067763707380796, -1.0158307165359313, 79.46775700539148, -18.576599316128682]
  metrics:
    stroke_amplitude_deg: 62.51035968956598
    mean_lift_N: 0.044146860682643695
    mean_lift_gf: 4.501726959016962
    mean_drag_N: 0.02903054124326472
    lift_to_drag: 1.5207040169423662
    lift_coefficient: 1.303595142547231
    aero_power_W: 0.2002576002860791
    damping_power_W: 0.0032138405798802835
    input_power_W: 0.20347143961432387
    rotation_amplitude_deg: 65.13412965666402
    alpha_midstroke_deg: 25.18043863378122
    flip_phase_deg: -23.826513970973775
    flip_duration: 0.13525
    floquet_multipliers:
    - [0.1606624601530694, 0.0]
    - [0.1284692306537813, 0.07478540493091052]
    - [0.1284692306537813, -0.07478540493091052]
    - [5.5731288219774666e-08, 0.0]
    stable: true
    periodicity_residual: 8.676298653673363e-08
  verification: {status: verified, energy_balance_error: -6.15140643339679e-09, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.1606624601530694, 0.0]
  - [0.1284692306537813, 0.07478540493091052]
  - [0.1284692306537813, -0.07478540493091052]
  - [5.5731288219774666e-08, 0.0]
  arclength: 4.500000000000009
  newton_iterations: 0
- parameter: 13.122798978476835
  piece: 7
  frequency_hz: 13.1227989785
  initial_state: [-0.17276557478585322, -1.0383711866911896, 76.52916202923511, 60.575973511389144]
  metrics:
    stroke_amplitude_deg: 60.1517568887038
    mean_lift_N: 0.04341019307682148
    mean_lift_gf: 4.4266077688937076
    mean_drag_N: 0.029107198059669794
    lift_to_drag: 1.4913903079173243
    lift_coefficient: 1.3217663864158367
    aero_power_W: 0.19478196295916944
    damping_power_W: 0.003202068682811589
    input_power_W: 0.19798390767446822
    rotation_amplitude_deg: 65.13317505766898
    alpha_midstroke_deg: 25.190535907292194
    flip_phase_deg: -22.898755682812435
    flip_duration: 0.14700000000000002
    floquet_multipliers:
    - [0.13562981642372565, 0.06559191626102397]
    - [0.13562981642372565, -0.06559191626102397]
    - [0.07473002437934834, 0.0]
    - [1.9241900167968714e-07, 0.0]
    stable: true
    periodicity_residual: 1.5407103825942217e-06
  verification: {status: verified, energy_balance_error: -6.261494394594745e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.13562981642372565, 0.06559191626102397]
  - [0.13562981642372565, -0.06559191626102397]
  - [0.07473002437934834, 0.0]
  - [1.9241900167968714e-07, 0.0]
  arclength: 4.80000000000001
  newton_iterations: 0
- parameter: 13.422798978476836
  piece: 7
  frequency_hz: 13.4227989785
  initial_state: [-0.2391057640392214, -1.0412112367929256, 77.93750195222391, -131.86125442788796]
  metrics:
    stroke_amplitude_deg: 57.55569153891165
    mean_lift_N: 0.04120965165324893
    mean_lift_gf: 4.202214992199061
    mean_drag_N: 0.028093016325545242
    lift_to_drag: 1.466900213765106
    lift_coefficient: 1.3099321143066651
    aero_power_W: 0.18667536305804933
    damping_power_W: 0.0032970030535833194
    input_power_W: 0.18997230183915248
    rotation_amplitude_deg: 65.13207895549105
    alpha_midstroke_deg: 25.2272759096767
    flip_phase_deg: -24.414775683547266
    flip_duration: 0.146
    floquet_multipliers:
    - [0.11751376370481925, 0.1163063687641524]
    - [0.11751376370481925, -0.1163063687641524]
    - [0.16125146823537276, 0.0]
    - [1.846409180113441e-07, 0.0]
    stable: true
    periodicity_residual: 3.2661085015892065e-06
  verification: {status: verified, energy_balance_error: -3.383255324250372e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.11751376370481925, 0.1163063687641524]
  - [0.11751376370481925, -0.1163063687641524]
  - [0.16125146823537276, 0.0]
  - [1.846409180113441e-07, 0.0]
  arclength: 5.10000000000001
  newton_iterations: 0
- parameter: 13.722798978476836
  piece: 7
  frequency_hz: 13.7227989785
  initial_state: [-0.29334781863149284, -0.9210373600959643, 73.49794319138385, -100.35940880904279]
  metrics:
    stroke_amplitude_deg: 54.94657077889828
    mean_lift_N: 0.03985658588082487
    mean_lift_gf: 4.06424068166243
    mean_drag_N: 0.027847560492064397
    lift_to_drag: 1.4312415585624685
    lift_coefficient: 1.329982957341437
    aero_power_W: 0.17744604509633857
    damping_power_W: 0.003263240888483586
    input_power_W: 0.18070918732696717
    rotation_amplitude_deg: 65.09842336573826
    alpha_midstroke_deg: 25.14443109776131
    flip_phase_deg: -23.359662079577603
    flip_duration: 0.15925000000000003
    floquet_multipliers:
    - [0.13462312626187778, 0.10240328227290371]
    - [0.13462312626187778, -0.10240328227290371]
    - [0.03597558254254037, 0.0]
    - [1.3684212109716139e-06, 0.0]
    stable: true
    periodicity_residual: 2.7193444553019676e-06
  verification: {status: verified, energy_balance_error: -5.459481969291634e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.13462312626187778, 0.10240328227290371]
  - [0.13462312626187778, -0.10240328227290371]
  - [0.03597558254254037, 0.0]
  - [1.3684212109716139e-06, 0.0]
  arclength: 5.400000000000011
  newton_iterations: 0
- parameter: 14.022798978476837
  piece: 7
  frequency_hz: 14.0227989785
  initial_state: [-0.3335704700929752, -0.8181695231841514, 67.94261621736125, -27.79412272393679]
  metrics:
    stroke_amplitude_deg: 52.11991732826766
    mean_lift_N: 0.037064017642586676
    mean_lift_gf: 3.7794779708245603
    mean_drag_N: 0.026461679284881037
    lift_to_drag: 1.4006676312399915
    lift_coefficient: 1.3164010259421999
    aero_power_W: 0.16645953892366916
    damping_power_W: 0.0033298633224063726
    input_power_W: 0.16978940159334527
    rotation_amplitude_deg: 65.106775557524
    alpha_midstroke_deg: 25.13561843541935
    flip_phase_deg: -25.282856224207986
    flip_duration: 0.15925000000000003
    floquet_multipliers:
    - [0.09785150888632341, 0.16030386238675678]
    - [0.09785150888632341, -0.16030386238675678]
    - [0.15777401885165493, 0.0]
    - [6.970701120725354e-07, 0.0]
    stable: true
    periodicity_residual: 5.86068063662097e-08
  verification: {status: verified, energy_balance_error: -3.844352223268103e-09, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.09785150888632341, 0.16030386238675678]
  - [0.09785150888632341, -0.16030386238675678]
  - [0.15777401885165493, 0.0]
  - [6.970701120725354e-07, 0.0]
  arclength: 5.700000000000012
  newton_iterations: 0
- parameter: 14.322798978476838
  piece: 7
  frequency_hz: 14.3227989785
  initial_state: [-0.3628214370722245, -0.8132904270624579, 63.4106067587119, 19.47540927257443]
  metrics:
    stroke_amplitude_deg: 49.4464139034357
    mean_lift_N: 0.035457733044929975
    mean_lift_gf: 3.6156825261358336
    mean_drag_N: 0.02607422338650866
    lift_to_drag: 1.3598768607342888
    lift_coefficient: 1.3412142038345016
    aero_power_W: 0.15570416872076853
    damping_power_W: 0.003267389305583225
    input_power_W: 0.15897155823654188
    rotation_amplitude_deg: 65.11224257642364
    alpha_midstroke_deg: 25.1255311482246
    flip_phase_deg: -24.039572024444873
    flip_duration: 0.17700000000000002
    floquet_multipliers:
    - [0.11155268223714115, 0.1535315815900877]
    - [0.11155268223714115, -0.1535315815900877]
    - [0.05229548049756604, 0.0]
    - [3.525510366494496e-06, 0.0]
    stable: true
    periodicity_residual: 2.999129094877023e-08
  verification: {status: verified, energy_balance_error: 1.3221869850126067e-09, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.11155268223714115, 0.1535315815900877]
  - [0.11155268223714115, -0.1535315815900877]
  - [0.05229548049756604, 0.0]
  - [3.525510366494496e-06, 0.0]
  arclength: 6.000000000000012
  newton_iterations: 0
- parameter: 14.622798978476839
  piece: 7
  frequency_hz: 14.6227989785
  initial_state: [-0.37925330841845967, -0.926781962687696, 59.218156589780634, 136.8108212797351]
  metrics:
    stroke_amplitude_deg: 46.710466531477664
    mean_lift_N: 0.03219591859156542
    mean_lift_gf: 3.2830700179536763
    mean_drag_N: 0.02423909698343549
    lift_to_drag: 1.3282639453758305
    lift_coefficient: 1.309254159819342
    aero_power_W: 0.1442940062360653
    damping_power_W: 0.003363141834671722
    input_power_W: 0.14765714648619604
    rotation_amplitude_deg: 65.11765696017905
    alpha_midstroke_deg: 25.204964193799142
    flip_phase_deg: -27.252873045081724
    flip_duration: 0.16875
    floquet_multipliers:
    - [0.05652022169788024, 0.21345710983588384]
    - [0.05652022169788024, -0.21345710983588384]
    - [0.1672836106682157, 0.0]
    - [2.558317992984955e-06, 0.0]
    stable: true
    periodicity_residual: 1.7903665665849984e-07
  verification: {status: verified, energy_balance_error: -1.0731217713075894e-08, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.05652022169788024, 0.21345710983588384]
  - [0.05652022169788024, -0.21345710983588384]
  - [0.1672836106682157, 0.0]
  - [2.558317992984955e-06, 0.0]
  arclength: 6.300000000000013
  newton_iterations: 0
- parameter: 14.92279897847684
  piece: 7
  frequency_hz: 14.9227989785
  initial_state: [-0.3878578748628244, -0.9966425230578401, 55.51754827142376, 172.17462049615122]
  metrics:
    stroke_amplitude_deg: 44.123178913357016
    mean_lift_N: 0.03074887098853277
    mean_lift_gf: 3.135512227777352
    mean_drag_N: 0.023950362546883038
    lift_to_drag: 1.2838582684642703
    lift_coefficient: 1.3455739774742825
    aero_power_W: 0.13414889575799854
    damping_power_W: 0.003251056860113091
    input_power_W: 0.13739995697055718
    rotation_amplitude_deg: 65.10255370354228
    alpha_midstroke_deg: 25.26054909233649
    flip_phase_deg: -25.71632974228634
    flip_duration: 0.20125000000000004
    floquet_multipliers:
    - [0.05771884752945981, 0.21284939230017433]
    - [0.05771884752945981, -0.21284939230017433]
    - [0.13604122151107695, 0.0]
    - [5.075559475491108e-06, 0.0]
    stable: true
    periodicity_residual: 1.2623332525046217e-07
  verification: {status: verified, energy_balance_error: 3.16771972995163e-08, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.05771884752945981, 0.21284939230017433]
  - [0.05771884752945981, -0.21284939230017433]
  - [0.13604122151107695, 0.0]
  - [5.075559475491108e-06, 0.0]
  arclength: 6.600000000000014
  newton_iterations: 0
- parameter: 15.0
  piece: 7
  frequency_hz: 15.0
  initial_state: [-0.38962064767856763, -1.0178527196907736, 54.60338246330015, 181.53212535612198]
  metrics:
    stroke_amplitude_deg: 43.48461019950291
    mean_lift_N: 0.03034747945183078
    mean_lift_gf: 3.094581682004638
    mean_drag_N: 0.02384335155334246
    lift_to_drag: 1.2727858071436498
    lift_coefficient: 1.3532608454435961
    aero_power_W: 0.13156521673515517
    damping_power_W: 0.0032298051711628175
    input_power_W: 0.13479502168923949
    rotation_amplitude_deg: 65.09185544501848
    alpha_midstroke_deg: 25.218606681164363
    flip_phase_deg: -25.36025311937904
    flip_duration: 0.20875000000000002
    floquet_multipliers:
    - [0.05924406396507175, 0.2126351690666687]
    - [0.05924406396507175, -0.2126351690666687]
    - [0.11649278218836633, 0.0]
    - [6.672904590733049e-06, 0.0]
    stable: true
    periodicity_residual: 1.4152326185443663e-07
  verification: {status: verified, energy_balance_error: -1.6104341277299819e-09, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.05924406396507175, 0.2126351690666687]
  - [0.05924406396507175, -0.2126351690666687]
  - [0.11649278218836633, 0.0]
  - [6.672904590733049e-06, 0.0]
  arclength: 6.6772010215231745
  newton_iterations: 0
- parameter: 8.322798978476825
  piece: 8
  frequency_hz: 8.32279897848
  initial_state: [0.8580233579155936, -0.9824253839545276, 22.224586431998272, 32.42812482629695]
  metrics:
    stroke_amplitude_deg: 54.143185773395864
    mean_lift_N: 0.0154941046911932
    mean_lift_gf: 1.5799589759187083
    mean_drag_N: 0.011328177508351805
    lift_to_drag: 1.3677491087838292
    lift_coefficient: 1.447613534516399
    aero_power_W: 0.03870185891137107
    damping_power_W: 0.0010069679013645322
    input_power_W: 0.03970883671208841
    rotation_amplitude_deg: 65.00330090172538
    alpha_midstroke_deg: 25.24805552394585
    flip_phase_deg: -14.3201741715086
    flip_duration: 0.1715
    floquet_multipliers:
    - [-0.10976967442903159, 0.043887341610168426]
    - [-0.10976967442903159, -0.043887341610168426]
    - [-0.00010309351650899371, 7.81103107286986e-05]
    - [-0.00010309351650899371, -7.81103107286986e-05]
    stable: true
    periodicity_residual: 4.224312231715424e-06
  verification: {status: verified, energy_balance_error: 2.4929848450068747e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.10976967442903159, 0.043887341610168426]
  - [-0.10976967442903159, -0.043887341610168426]
  - [-0.00010309351650899371, 7.81103107286986e-05]
  - [-0.00010309351650899371, -7.81103107286986e-05]
  arclength: 0.0
  newton_iterations: 0
- parameter: 8.222798978476826
  piece: 8
  frequency_hz: 8.22279897848
  initial_state: [0.8569757998761414, -1.0161854758472524, 21.317724630074235, 33.91222809873988]
  metrics:
    stroke_amplitude_deg: 53.77295122279561
    mean_lift_N: 0.014783850008347935
    mean_lift_gf: 1.5075331543746269
    mean_drag_N: 0.010860071065759409
    lift_to_drag: 1.361303247357171
    lift_coefficient: 1.4346072698456294
    aero_power_W: 0.03631065228053871
    damping_power_W: 0.001006549875649622
    input_power_W: 0.03731719503261215
    rotation_amplitude_deg: 64.9973566205166
    alpha_midstroke_deg: 25.173720017195595
    flip_phase_deg: -14.786044941044787
    flip_duration: 0.15975
    floquet_multipliers:
    - [-0.12701727859331197, 0.16369934605831626]
    - [-0.12701727859331197, -0.16369934605831626]
    - [3.472215084962534e-05, 7.35494899676622e-05]
    - [3.472215084962534e-05, -7.35494899676622e-05]
    stable: true
    periodicity_residual: 2.2056592627023336e-06
  verification: {status: verified, energy_balance_error: -1.9089259464530585e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.12701727859331197, 0.16369934605831626]
  - [-0.12701727859331197, -0.16369934605831626]
  - [3.472215084962534e-05, 7.35494899676622e-05]
  - [3.472215084962534e-05, -7.35494899676622e-05]
  arclength: 0.09999999999999964
  newton_iterations: 0
- parameter: 8.022798978476827
  piece: 8
  frequency_hz: 8.02279897848
  initial_state: [0.8346367431783285, -0.9166673982164892, 18.118356200473606, 38.05938962364664]
  metrics:
    stroke_amplitude_deg: 51.40388370839147
    mean_lift_N: 0.013283248491326451
    mean_lift_gf: 1.3545143847620187
    mean_drag_N: 0.010058424685290028
    lift_to_drag: 1.3206092312598987
    lift_coefficient: 1.4817440172742693
    aero_power_W: 0.03130470679175492
    damping_power_W: 0.0008707180595048913
    input_power_W: 0.03217542593492434
    rotation_amplitude_deg: 64.98663274265837
    alpha_midstroke_deg: 25.185334581589277
    flip_phase_deg: -13.678370608293264
    flip_duration: 0.1835
    floquet_multipliers:
    - [-0.15235479097667437, 0.07024787069486013]
    - [-0.15235479097667437, -0.07024787069486013]
    - [1.028859223090901e-05, 0.000119176052509966]
    - [1.028859223090901e-05, -0.000119176052509966]
    stable: true
    periodicity_residual: 1.3592137369056054e-06
  verification: {status: verified, energy_balance_error: 3.367988136777779e-08, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.15235479097667437, 0.07024787069486013]
  - [-0.15235479097667437, -0.07024787069486013]
  - [1.028859223090901e-05, 0.000119176052509966]
  - [1.028859223090901e-05, -0.000119176052509966]
  arclength: 0.29999999999999893
  newton_iterations: 0
- parameter: 7.822798978476826
  piece: 8
  frequency_hz: 7.82279897848
  initial_state: [0.8206470982887247, -0.838413931530526, 15.45639093182536, 45.08015861685048]
  metrics:
    stroke_amplitude_deg: 49.734961397839
    mean_lift_N: 0.012019511635515005
    mean_lift_gf: 1.2256490886811506
    mean_drag_N: 0.00928611819839519
    lift_to_drag: 1.2943526432381827
    lift_coefficient: 1.5064387630244573
    aero_power_W: 0.027067026139616025
    damping_power_W: 0.0007765195454560374
    input_power_W: 0.02784354657446265
    rotation_amplitude_deg: 64.98266497688059
    alpha_midstroke_deg: 25.179522301817162
    flip_phase_deg: -12.479498893326985
    flip_duration: 0.19275000000000003
    floquet_multipliers:
    - [-0.1050170165061047, 0.030055022981099352]
    - [-0.1050170165061047, -0.030055022981099352]
    - [0.000841661034375584, 0.0]
    - [5.188076876830546e-05, 0.0]
    stable: true
    periodicity_residual: 5.472373261262015e-07
  verification: {status: verified, energy_balance_error: 3.194243186690134e-08, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.1050170165061047, 0.030055022981099352]
  - [-0.1050170165061047, -0.030055022981099352]
  - [0.000841661034375584, 0.0]
  - [5.188076876830546e-05, 0.0]
  arclength: 0.4999999999999991
  newton_iterations: 0
- parameter: 7.5227989784768265
  piece: 8
  frequency_hz: 7.52279897848
  initial_state: [0.7935281460875412, -0.7831612827048124, 12.566078078671035, 50.449655135987626]
  metrics:
    stroke_amplitude_deg: 47.42896251120141
    mean_lift_N: 0.01035948552294852
    mean_lift_gf: 1.0563735345860736
    mean_drag_N: 0.008305528094904811
    lift_to_drag: 1.2473000397534926
    lift_coefficient: 1.543848199633336
    aero_power_W: 0.02221577281548293
    damping_power_W: 0.0006733330692267046
    input_power_W: 0.02288910562784846
    rotation_amplitude_deg: 64.96738365174738
    alpha_midstroke_deg: 25.180061350299447
    flip_phase_deg: -11.856193499014129
    flip_duration: 0.1975
    floquet_multipliers:
    - [-0.1836439811564478, 0.03129269804042991]
    - [-0.1836439811564478, -0.03129269804042991]
    - [0.00014908223595361814, 3.814764559078069e-05]
    - [0.00014908223595361814, -3.814764559078069e-05]
    stable: true
    periodicity_residual: 3.209218854043693e-07
  verification: {status: verified, energy_balance_error: -1.1221983836606965e-08, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.1836439811564478, 0.03129269804042991]
  - [-0.1836439811564478, -0.03129269804042991]
  - [0.00014908223595361814, 3.814764559078069e-05]
  - [0.00014908223595361814, -3.814764559078069e-05]
  arclength: 0.7999999999999989
  newton_iterations: 0
- parameter: 7.222798978476827
  piece: 8
  frequency_hz: 7.22279897848
  initial_state: [0.7626451384115063, -0.6345044942869378, 9.31194966854199, 54.129409817807705]
  metrics:
    stroke_amplitude_deg: 44.90813443751338
    mean_lift_N: 0.008887558140122901
    mean_lift_gf: 0.9062787129267285
    mean_drag_N: 0.007350524876701098
    lift_to_drag: 1.2091052393134163
    lift_coefficient: 1.6026324862304373
    aero_power_W: 0.018080978935542228
    damping_power_W: 0.0005337442138052147
    input_power_W: 0.018614722062583973
    rotation_amplitude_deg: 64.95128999618812
    alpha_midstroke_deg: 25.250391045977018
    flip_phase_deg: -9.927106808173805
    flip_duration: 0.2375
    floquet_multipliers:
    - [-0.0313109306055272, 0.10390269538510111]
    - [-0.0313109306055272, -0.10390269538510111]
    - [0.0002477150436794157, 0.00020770642968537698]
    - [0.0002477150436794157, -0.00020770642968537698]
    stable: true
    periodicity_residual: 3.079609201204405e-07
  verification: {status: verified, energy_balance_error: -5.838193372660236e-08, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.0313109306055272, 0.10390269538510111]
  - [-0.0313109306055272, -0.10390269538510111]
  - [0.0002477150436794157, 0.00020770642968537698]
  - [0.0002477150436794157, -0.00020770642968537698]
  arclength: 1.0999999999999988
  newton_iterations: 0
- parameter: 6.922798978476827
  piece: 8
  frequency_hz: 6.92279897848
  initial_state: [0.7369499297587846, -0.5482199784332319, 7.204636682864129, 58.93775827664714]
  metrics:
    stroke_amplitude_deg: 43.03158484720166
    mean_lift_N: 0.007714389609574186
    mean_lift_gf: 0.7866488158111267
    mean_drag_N: 0.006559867517677011
    lift_to_drag: 1.1759977756846551
    lift_coefficient: 1.6492102121764116
    aero_power_W: 0.01493737413890461
    damping_power_W: 0.0004471132367231022
    input_power_W: 0.0153844843481088
    rotation_amplitude_deg: 64.92025745212219
    alpha_midstroke_deg: 31.283939679092242
    flip_phase_deg: -8.502536266005176
    flip_duration: 0.22800000000000004
    floquet_multipliers:
    - [-0.06987086924623656, 0.10889245417381223]
    - [-0.06987086924623656, -0.10889245417381223]
    - [0.002605055859128886, 0.0]
    - [4.259564067774943e-05, 0.0]
    stable: true
    periodicity_residual: 4.649942205819116e-07
  verification: {status: verified, energy_balance_error: -1.967904053644882e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.06987086924623656, 0.10889245417381223]
  - [-0.06987086924623656, -0.10889245417381223]
  - [0.002605055859128886, 0.0]
  - [4.259564067774943e-05, 0.0]
  arclength: 1.3999999999999986
  newton_iterations: 0
- parameter: 6.622798978476827
  piece: 8
  frequency_hz: 6.62279897848
  initial_state: [0.6980876727335348, -0.4299131632758265, 5.295796373881067, 57.41793059760233]
  metrics:
    stroke_amplitude_deg: 40.53186699465812
    mean_lift_N: 0.006602629052340586
    mean_lift_gf: 0.673280789295079
    mean_drag_N: 0.005816490304166158
    lift_to_drag: 1.13515689136649
    lift_coefficient: 1.73841357925396
    aero_power_W: 0.012421745509278178
    damping_power_W: 0.0003251209379883826
    input_power_W: 0.012746866273929297
    rotation_amplitude_deg: 62.18566162376951
    alpha_midstroke_deg: 35.56532469838804
    flip_phase_deg: -6.619771957467444
    flip_duration: 0.39350000000000007
    floquet_multipliers:
    - [0.38146183482037904, 0.11832467441085191]
    - [0.38146183482037904, -0.11832467441085191]
    - [0.00011076060208013044, 0.00010146621663044779]
    - [0.00011076060208013044, -0.00010146621663044779]
    stable: true
    periodicity_residual: 1.196324574359691e-07
  verification: {status: verified, energy_balance_error: -1.3598421797774394e-08, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.38146183482037904, 0.11832467441085191]
  - [0.38146183482037904, -0.11832467441085191]
  - [0.00011076060208013044, 0.00010146621663044779]
  - [0.00011076060208013044, -0.00010146621663044779]
  arclength: 1.6999999999999984
  newton_iterations: 0
- parameter: 6.322798978476827
  piece: 8
  frequency_hz: 6.32279897848
  initial_state: [0.6778267378174603, -0.35814577828283906, 4.417455477787178, 56.149471947403555]
  metrics:
    stroke_amplitude_deg: 39.26083521351946
    mean_lift_N: 0.005842120117345096
    mean_lift_gf: 0.595730460182131
    mean_drag_N: 0.005628345782978879
    lift_to_drag: 1.037981734351274
    lift_coefficient: 1.7986440928232874
    aero_power_W: 0.011257461325338256
    damping_power_W: 0.0002678089058868322
    input_power_W: 0.011525270231254419
    rotation_amplitude_deg: 58.18367304558043
    alpha_midstroke_deg: 38.11840807591015
    flip_phase_deg: -5.063911047959798
    flip_duration: 0.24525000000000002
    floquet_multipliers:
    - [0.34712900919144885, 0.0]
    - [0.28586383334297555, 0.0]
    - [9.978524256032043e-05, 0.00014442157665507313]
    - [9.978524256032043e-05, -0.00014442157665507313]
    stable: true
    periodicity_residual: 5.1588343817273026e-08
  verification: {status: verified, energy_balance_error: 2.54489914190193e-12, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.34712900919144885, 0.0]
  - [0.28586383334297555, 0.0]
  - [9.978524256032043e-05, 0.00014442157665507313]
  - [9.978524256032043e-05, -0.00014442157665507313]
  arclength: 1.9999999999999982
  newton_iterations: 0
