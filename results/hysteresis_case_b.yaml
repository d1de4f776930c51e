format: thorax-ocp-result/1
name: hysteresis_case_b
status: {success: true, message: '107 points on 3 pieces (79 unverified, 28 verified), 9 folds, 2 jumps,
    1 hysteresis bands, 1 micro-folds', code: complete}
problem:
  format: thorax-ocp/1
  name: hysteresis_case_b
  description: 'Hysteresis of the full model (eq. 1): case B of the paper with a ten times stiffer cubic
    flap spring (K2 = 0.01 N m/rad^3), swept from 14 to 24 Hz through both folds of its hysteresis band,
    with its stable and unstable branches and the jumps a bench sweep would show.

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
    flap_spring: {K1: 0.008, K2: 0.01}
    rotation_spring: {K1: 0.0001, K2: 5.0e-05, K3: 0.2, lock_form: stop, damping: 2.0e-07}
    alpha_star_deg: 25.0
    aero: {normal_coefficient: dickinson1999, velocity_point: 0.75, pressure_center: 0.5, force_scale: 1.0}
    excitation: {amplitude_deg: 30.0, frequency_hz: 14.0}
    smoothing: {eps_angle: 0.001, eps_velocity: 0.001}
  discretization: {intervals: 600, degree: 3, scheme: radau, max_intervals: 2400}
  verification: {periodicity_tolerance: 0.05, energy_tolerance: 0.001, integrator_tolerance: 1.0e-10}
  study: {kind: sweep, parameter: frequency_hz, start: 14.0, stop: 24.0, step: 0.05, min_step: 1.0e-05,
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
    solve_time_s: 0.03277354500005458
    start: harmonic balance + CVODES cycles
    mesh: adapted
    attempts: ['adapted (Newton): Newton_Converged (2 it)']
    total_time_s: 0.25803797499997927
  continuation:
    corrector: Newton (condensed collocation)
    time_s: 0.46689971799992236
    jacobian_evaluations: 425
    rejected_steps: 4
    event_mesh_renewals: 22
    folds_stepped_over: 0
    points: 107
    pieces: 3
    continuation_time_s: 0.46695443099997647
    start_time_s: 0.7246499949999361
    start: harmonic balance + CVODES cycles
    verification_time_s: 1.3458796319998783
    walk_time_s: 5.302602882000201
    total_time_s: 7.840086939999992
    retraced_folds: [19.437550605595746, 18.707190807095657]
    first_piece: the branch retraced the fold at 19.4373
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 0.17835242399996787
  compile_time_s: 0.0
  kernels: {condensed: compiled, cycle_ode: compiled, fit_node: compiled, interval_newton_events: compiled,
    model_outputs: compiled, model_rhs: compiled, orbit_interval_jacobian: compiled, reduced_node: compiled,
    reduced_node_values: compiled, variational_ode: compiled}
  wall_time_s: 8.022370655999794
  date: '2026-12-23T20:13:30Z'
sweep:
  parameter: frequency_hz
  key_path: model.excitation.frequency_hz
  points: 107
  special_points:
  - kind: fold
    parameter: 19.437607794762148
    frequency_hz: 19.4376077948
    between_points: [40, 41]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 76.46166894993371
    mean_lift_gf: 13.909271817624916
    aero_power_W: 0.9869756524243318
    collocation_multipliers:
    - [0.9999996006664129, 0.0]
    - [0.08603680398525945, 0.0]
    - [0.021099236413760054, 0.0]
    - [3.4815952730312625e-08, 0.0]
    floquet_multipliers:
    - [0.9994088606737146, 0.0]
    - [0.08601420170699417, 0.0]
    - [0.020696123848373778, 0.0]
    - [1.8410051260901785e-08, 0.0]
    periodicity_residual: 0.0013036826568993674
  - kind: branch_point
    parameter: 19.432337347645085
    frequency_hz: 19.4323373476
    between_points: [41, 42]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 74.33226901667393
    mean_lift_gf: 13.046089642008976
    aero_power_W: 0.9163935650301974
    collocation_multipliers:
    - [0.9999942650594389, 0.0]
    - [0.7209792575435365, 0.0]
    - [0.08587283812860451, 0.0]
    - [1.7084808617534993e-12, 0.0]
    floquet_multipliers:
    - [1.012409003953721, 0.0]
    - [0.716078143601905, 0.0]
    - [0.08582685654965262, 0.0]
    - [1.0009854886116469e-09, 0.0]
    periodicity_residual: 0.0013207524344155035
  - kind: fold
    parameter: 19.43138493615959
    frequency_hz: 19.4313849362
    between_points: [42, 43]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 74.38359406309466
    mean_lift_gf: 13.092608161297031
    aero_power_W: 0.918100454012411
    collocation_multipliers:
    - [1.0000000598556795, 0.0]
    - [0.38303131921649863, 0.0]
    - [0.08635075942638717, 0.0]
    - [1.1184400827727857e-10, 0.0]
    floquet_multipliers:
    - [1.0179912173239984, 0.0]
    - [0.40517781334765834, 0.0]
    - [0.08592580758518185, 0.0]
    - [1.6954261391685983e-09, 0.0]
    periodicity_residual: 0.003488594739819141
  - kind: fold
    parameter: 19.437550605595746
    frequency_hz: 19.4375506056
    between_points: [45, 46]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 76.45550701889115
    mean_lift_gf: 13.9077546342697
    aero_power_W: 0.9867842011250674
    collocation_multipliers:
    - [1.0000004377199354, 0.0]
    - [0.08603824190646497, 0.0]
    - [0.020339784766118096, 0.0]
    - [3.2129487002606396e-08, 0.0]
    floquet_multipliers:
    - [0.9992570868533497, 0.0]
    - [0.08602677549186387, 0.0]
    - [0.02059677583194004, 0.0]
    - [1.8527102390909243e-08, 0.0]
    periodicity_residual: 4.023129452186218e-05
  - kind: neimark_sacker
    parameter: 18.907936679680226
    frequency_hz: 18.9079366797
    between_points: [68, 69]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 32.614561276810775
    mean_lift_gf: 2.130758680785587
    aero_power_W: 0.10641676285279802
    collocation_multipliers:
    - [0.6408219228171794, 0.7676205114729662]
    - [0.6408219228171794, -0.7676205114729662]
    - [0.17819346116738938, 0.0]
    - [4.355799719614645e-05, 0.0]
    floquet_multipliers:
    - [0.6344809859286563, 0.7590773797160022]
    - [0.6344809859286563, -0.7590773797160022]
    - [0.1764201726853066, 0.0]
    - [4.517871296005208e-05, 0.0]
    periodicity_residual: 5.8740522409003e-05
  - kind: fold
    parameter: 18.907153993486084
    frequency_hz: 18.9071539935
    between_points: [69, 70]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 32.55828541683085
    mean_lift_gf: 2.1326918425135855
    aero_power_W: 0.10608765858773712
    collocation_multipliers:
    - [24.003799046044822, 0.0]
    - [1.0000005586528378, 0.0]
    - [0.2990522130263691, 0.0]
    - [1.007143725949677e-06, 0.0]
    floquet_multipliers:
    - [22.19244168125111, 0.0]
    - [1.017388586767026, 0.0]
    - [0.2984049368773163, 0.0]
    - [1.1457873723573438e-06, 0.0]
    periodicity_residual: 0.00112753669149884
  - kind: fold
    parameter: 18.90795767909429
    frequency_hz: 18.9079576791
    between_points: [73, 74]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 31.96272497735283
    mean_lift_gf: 2.130763558385405
    aero_power_W: 0.10284732286847212
    collocation_multipliers:
    - [33.52951555099145, 0.0]
    - [1.0000000252594277, 0.0]
    - [0.3263627770618482, 0.0]
    - [6.371240960254103e-07, 0.0]
    floquet_multipliers:
    - [33.75647023716328, 0.0]
    - [0.9935624448136384, 0.0]
    - [0.32652426671311013, 0.0]
    - [6.76226519298944e-07, 0.0]
    periodicity_residual: 0.00075283546512265
  - kind: neimark_sacker
    parameter: 18.882196464472536
    frequency_hz: 18.8821964645
    between_points: [77, 78]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 30.380753308655986
    mean_lift_gf: 2.2053641486967885
    aero_power_W: 0.09737208915071441
    collocation_multipliers:
    - [0.4849108056754322, 0.8745635450373795]
    - [0.4849108056754322, -0.8745635450373795]
    - [0.32183029970265453, 0.0]
    - [1.593422467713079e-05, 0.0]
    floquet_multipliers:
    - [0.488443179087239, 0.8707523004757899]
    - [0.488443179087239, -0.8707523004757899]
    - [0.3224842853260448, 0.0]
    - [1.5276757594617744e-05, 0.0]
    periodicity_residual: 0.0002718363114779355
  - kind: fold
    parameter: 18.70719080699183
    frequency_hz: 18.707190807
    between_points: [82, 83]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 36.962326821759696
    mean_lift_gf: 3.2402660063484756
    aero_power_W: 0.15342953516347332
    collocation_multipliers:
    - [1.000002619434933, 0.0]
    - [0.29743083359623196, 0.0]
    - [0.21407995115734416, 0.0]
    - [1.4259436665948067e-05, 0.0]
    floquet_multipliers:
    - [0.9970450674302564, 0.0]
    - [0.29840705801635087, 0.0]
    - [0.21410924753224356, 0.0]
    - [1.3666475819365345e-05, 0.0]
    periodicity_residual: 0.00018316016907343326
  - kind: fold
    parameter: 18.77620307277191
    frequency_hz: 18.7762030728
    between_points: [86, 87]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 43.55923096884789
    mean_lift_gf: 4.00915873033631
    aero_power_W: 0.2181536544514771
    collocation_multipliers:
    - [1.0000000182847821, 0.0]
    - [0.45419728517688723, 0.0]
    - [0.07293342968426507, 0.0]
    - [9.358627262466482e-06, 0.0]
    floquet_multipliers:
    - [1.0136103305046302, 0.0]
    - [0.4416938121536247, 0.0]
    - [0.07157965960045763, 0.0]
    - [9.828506344687385e-06, 0.0]
    periodicity_residual: 9.141169004607078e-05
  - kind: branch_point
    parameter: 18.771333455638747
    frequency_hz: 18.7713334556
    between_points: [87, 88]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 43.261686412652615
    mean_lift_gf: 3.9730848364842353
    aero_power_W: 0.2148789986943938
    collocation_multipliers:
    - [1.2221090244512847, 0.0]
    - [0.4734118221264665, 0.0]
    - [0.16437211166383886, 0.0]
    - [3.6921216080409945e-06, 0.0]
    floquet_multipliers:
    - [1.21942294977083, 0.0]
    - [0.47558826889967004, 0.0]
    - [0.16425343852924276, 0.0]
    - [3.5105416797049743e-06, 0.0]
    periodicity_residual: 0.0001720489140003993
  - kind: branch_point
    parameter: 18.769168911291043
    frequency_hz: 18.7691689113
    between_points: [88, 89]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 43.14027334116322
    mean_lift_gf: 3.95956687088657
    aero_power_W: 0.21354288806286764
    collocation_multipliers:
    - [1.2209947937817351, 0.0]
    - [0.5225093381910823, 0.0]
    - [0.164403393276712, 0.0]
    - [3.382619942944113e-06, 0.0]
    floquet_multipliers:
    - [1.2186777031503437, 0.0]
    - [0.524377561630845, 0.0]
    - [0.16429394334004818, 0.0]
    - [3.253752933617585e-06, 0.0]
    periodicity_residual: 0.00018095258877265315
  - kind: branch_point
    parameter: 18.761396266595856
    frequency_hz: 18.7613962666
    between_points: [89, 90]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 42.688954551384256
    mean_lift_gf: 3.9095401229700033
    aero_power_W: 0.20862278073926638
    collocation_multipliers:
    - [1.2128550014264756, 0.0]
    - [0.5772373205542098, 0.0]
    - [0.16635730350882555, 0.0]
    - [3.323879935154485e-06, 0.0]
    floquet_multipliers:
    - [1.210553867134506, 0.0]
    - [0.5792579432833438, 0.0]
    - [0.1662659260067986, 0.0]
    - [3.1650317175805364e-06, 0.0]
    periodicity_residual: 0.00017068654920666091
  - kind: fold
    parameter: 18.707190807095657
    frequency_hz: 18.7071908071
    between_points: [100, 101]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 36.96207407676088
    mean_lift_gf: 3.240234984234104
    aero_power_W: 0.15342735428177767
    collocation_multipliers:
    - [0.9999868883730993, 0.0]
    - [0.2974154731832166, 0.0]
    - [0.21408290442818906, 0.0]
    - [1.426062456559964e-05, 0.0]
    floquet_multipliers:
    - [0.9970342418170424, 0.0]
    - [0.29838716669483845, 0.0]
    - [0.214113572784471, 0.0]
    - [1.3667676308422002e-05, 0.0]
    periodicity_residual: 0.00018315724063038986
  - kind: fold
    parameter: 18.90794364807675
    frequency_hz: 18.9079436481
    between_points: [105, 106]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 31.862487567537855
    mean_lift_gf: 2.130799397375814
    aero_power_W: 0.10233954339757619
    collocation_multipliers:
    - [28.248333882500354, 0.0]
    - [1.0000000194685295, 0.0]
    - [0.32987099710063744, 0.0]
    - [8.949593037845322e-07, 0.0]
    floquet_multipliers:
    - [28.269326919044957, 0.0]
    - [1.0057547898037438, 0.0]
    - [0.32883158360258646, 0.0]
    - [7.872498192120937e-07, 0.0]
    periodicity_residual: 0.00031705180097459367
  peaks:
    stroke_amplitude: {value_deg: 96.92067342899433, parameter: 16.538883925426617, frequency_hz: 16.538883925384845,
      stable: true}
    mean_lift: {value_gf: 18.7466395748317, parameter: 18.39353238566477, frequency_hz: 18.393532385692776,
      stable: true}
  jumps:
  - {direction: down, parameter: 19.437607794762148, sweep: increasing, at: fold, from_stroke_amplitude_deg: 76.75821167599032,
    to_stroke_amplitude_deg: 23.259431100337064, landing_parameter: 19.487607794762148, landing_cycles: 46}
  - {direction: up, parameter: 18.70719080699183, sweep: decreasing, at: fold, from_stroke_amplitude_deg: 36.20431010202038,
    to_stroke_amplitude_deg: 92.02942618931971, landing_parameter: 18.657190806991828, landing_cycles: 44}
  hysteresis_band:
  - [18.70719080699183, 19.437607794762148]
  micro_folds:
  - {from: 18.88146713483214, to: 18.910539275425993, reason: loss_of_stability, sweep: decreasing, span_deg: 2.128547828473784}
  unstable_stretches: []
  gaps: []
  pieces:
  - method: continuation
    status: stopped
    message: the branch retraced the fold at 19.4373
    points: [0, 46]
    from: 14.0
    to: 19.437469080988542
  - method: continuation
    status: complete
    message: branch traced from 19.4876 to 24
    points: [47, 60]
    from: 19.487607794762148
    to: 24.0
  - method: continuation
    status: stopped
    message: the branch retraced the fold at 18.9079
    points: [61, 106]
    from: 18.707474485152304
    to: 19.487607794762148
  walks:
    increasing:
    - from: 14.0
      to: 19.437469080988542
      piece: 0
      method: continuation
      points: [0, 40]
    - from: 19.487607794762148
      to: 24.0
      piece: 1
      method: continuation
      points: [47, 60]
    decreasing:
    - from: 19.487607794762148
      to: 24.0
      piece: 1
      method: continuation
      points: [47, 60]
    - from: 18.910539275425993
      to: 19.487607794762148
      piece: 2
      method: continuation
      points: [61, 68]
    - from: 18.708748387784333
      to: 18.88146713483214
      piece: 2
      method: continuation
      points: [78, 82]
    - from: 14.0
      to: 18.664145418460762
      piece: 0
      method: continuation
      points: [0, 24]
orbits:
- parameter: 14.0
  piece: 0
  frequency_hz: 14.0
  initial_state: [0.8238619268301456, -1.1437142028145852, 105.80435811467568, 8.451020807283307]
  metrics:
    stroke_amplitude_deg: 93.38860590896243
    mean_lift_N: 0.10995613432009717
    mean_lift_gf: 11.21240528825819
    mean_drag_N: 0.057587216210832924
    lift_to_drag: 1.9093844355583376
    lift_coefficient: 1.2203606012340589
    aero_power_W: 0.660286220253376
    damping_power_W: 0.005114830921653503
    input_power_W: 0.6654039617296843
    rotation_amplitude_deg: 71.49224274529422
    alpha_midstroke_deg: 24.28572750309634
    flip_phase_deg: -21.646090642532144
    flip_duration: 0.14075000000000001
    floquet_multipliers:
    - [0.01565927898900478, 0.21144388148838278]
    - [0.01565927898900478, -0.21144388148838278]
    - [0.001996142522205269, 0.0]
    - [2.0061765156965875e-09, 0.0]
    stable: true
    periodicity_residual: 4.697435477016059e-05
  verification: {status: verified, energy_balance_error: 4.374116810501587e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.01566308784822058, 0.2114610911635112]
  - [0.01566308784822058, -0.2114610911635112]
  - [0.0019812223180614105, 0.0]
  - [2.591878735478048e-09, 0.0]
  arclength: 0.0
  newton_iterations: 3
- parameter: 14.04918844399684
  piece: 0
  frequency_hz: 14.049188444
  initial_state: [0.8177263236443079, -1.1443232907871002, 106.58636582251906, 5.321957180263633]
  metrics:
    stroke_amplitude_deg: 93.51329529692724
    mean_lift_N: 0.11097880933535972
    mean_lift_gf: 11.316689117625257
    mean_drag_N: 0.058073104034053254
    lift_to_drag: 1.9110190712430888
    lift_coefficient: 1.2198415834862406
    aero_power_W: 0.6693423735605248
    damping_power_W: 0.005157694778048899
    input_power_W: 0.6745029391032876
    rotation_amplitude_deg: 71.52411633053212
    alpha_midstroke_deg: 24.335429580653223
    flip_phase_deg: -21.660032887042146
    flip_duration: 0.14125000000000001
    floquet_multipliers:
    - [0.017804034797149933, 0.21115947852929243]
    - [0.017804034797149933, -0.21115947852929243]
    - [0.0015371249311928, 0.0]
    - [1.6881507320328033e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.256118909878706e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.017804034797149933, 0.21115947852929243]
  - [0.017804034797149933, -0.21115947852929243]
  - [0.0015371249311928, 0.0]
  - [1.6881507320328033e-09, 0.0]
  arclength: 0.05
  newton_iterations: 2
- parameter: 14.127895159452704
  piece: 0
  frequency_hz: 14.1278951595
  initial_state: [0.8077633159435164, -1.1447113615786089, 107.84302460352602, -0.576043061402498]
  metrics:
    stroke_amplitude_deg: 93.70885159311614
    mean_lift_N: 0.11261835564850979
    mean_lift_gf: 11.483876313369988
    mean_drag_N: 0.058851149146835896
    lift_to_drag: 1.913613536543231
    lift_coefficient: 1.2190053031167485
    aero_power_W: 0.6839515204122429
    damping_power_W: 0.005226604063889147
    input_power_W: 0.6891809537196736
    rotation_amplitude_deg: 71.57844381725295
    alpha_midstroke_deg: 24.285311742088062
    flip_phase_deg: -21.683017630711774
    flip_duration: 0.14175
    floquet_multipliers:
    - [0.021383200948291273, 0.21080800762762622]
    - [0.021383200948291273, -0.21080800762762622]
    - [0.001022108421925414, 0.0]
    - [4.882772578139634e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.105225958763413e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.021383200948291273, 0.21080800762762622]
  - [0.021383200948291273, -0.21080800762762622]
  - [0.001022108421925414, 0.0]
  - [4.882772578139634e-09, 0.0]
  arclength: 0.13
  newton_iterations: 2
- parameter: 14.253858042785629
  piece: 0
  frequency_hz: 14.2538580428
  initial_state: [0.7914425348025812, -1.143735684501937, 109.83431813729774, -9.469033787376283]
  metrics:
    stroke_amplitude_deg: 94.0114124672046
    mean_lift_N: 0.11524965343324382
    mean_lift_gf: 11.752194014596608
    mean_drag_N: 0.06009760710425025
    lift_to_drag: 1.9177078587059597
    lift_coefficient: 1.217660407943389
    aero_power_W: 0.7076287067401297
    damping_power_W: 0.005337697709783104
    input_power_W: 0.7129691505486305
    rotation_amplitude_deg: 71.66148875426346
    alpha_midstroke_deg: 24.286578837061203
    flip_phase_deg: -21.72106950634367
    flip_duration: 0.14250000000000002
    floquet_multipliers:
    - [0.027102227237440005, 0.20996332307077334]
    - [0.027102227237440005, -0.20996332307077334]
    - [0.00033478956597300625, 0.0]
    - [1.430886834836407e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.851637501613045e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.027102227237440005, 0.20996332307077334]
  - [0.027102227237440005, -0.20996332307077334]
  - [0.00033478956597300625, 0.0]
  - [1.430886834836407e-08, 0.0]
  arclength: 0.258
  newton_iterations: 3
- parameter: 14.417644954262261
  piece: 0
  frequency_hz: 14.4176449543
  initial_state: [0.7694900072262925, -1.1405463325316503, 112.31405381377701, -13.038470322187598]
  metrics:
    stroke_amplitude_deg: 94.38473310661927
    mean_lift_N: 0.11867883959953036
    mean_lift_gf: 12.101873687704808
    mean_drag_N: 0.06171595290503675
    lift_to_drag: 1.9229848039799895
    lift_coefficient: 1.2158883723623326
    aero_power_W: 0.738954000887209
    damping_power_W: 0.005484210558370886
    input_power_W: 0.7444364194537428
    rotation_amplitude_deg: 71.7662258956193
    alpha_midstroke_deg: 24.290587576436817
    flip_phase_deg: -21.776842499025367
    flip_duration: 0.144
    floquet_multipliers:
    - [0.03455269552117085, 0.20870717679571446]
    - [0.03455269552117085, -0.20870717679571446]
    - [1.3090855543424042e-06, 1.258057182837952e-06]
    - [1.3090855543424042e-06, -1.258057182837952e-06]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.4071791629114888e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.03455269552117085, 0.20870717679571446]
  - [0.03455269552117085, -0.20870717679571446]
  - [1.3090855543424042e-06, 1.258057182837952e-06]
  - [1.3090855543424042e-06, -1.258057182837952e-06]
  arclength: 0.42440000000000005
  newton_iterations: 5
- parameter: 14.630877476871381
  piece: 0
  frequency_hz: 14.6308774769
  initial_state: [0.7398660053370519, -1.1380959457417956, 115.34397425887776, 0.31348140357472276]
  metrics:
    stroke_amplitude_deg: 94.839026549927
    mean_lift_N: 0.12314478411934897
    mean_lift_gf: 12.557273291016704
    mean_drag_N: 0.06381134388047238
    lift_to_drag: 1.9298258997650397
    lift_coefficient: 1.2134270463017145
    aero_power_W: 0.7805632551067351
    damping_power_W: 0.00567801264800075
    input_power_W: 0.7862390661526559
    rotation_amplitude_deg: 71.90667405766578
    alpha_midstroke_deg: 24.19392445470262
    flip_phase_deg: -21.86469858292928
    flip_duration: 0.14550000000000002
    floquet_multipliers:
    - [0.04431966286106882, 0.20683948056402504]
    - [0.04431966286106882, -0.20683948056402504]
    - [0.0011799071706582278, 0.0]
    - [3.5086615538487017e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -2.800168771401623e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.04431966286106882, 0.20683948056402504]
  - [0.04431966286106882, -0.20683948056402504]
  - [0.0011799071706582278, 0.0]
  - [3.5086615538487017e-09, 0.0]
  arclength: 0.6407200000000002
  newton_iterations: 4
- parameter: 14.908531975518919
  piece: 0
  frequency_hz: 14.9085319755
  initial_state: [0.699426302613582, -1.1437661613957, 119.38716661907101, 16.89779354400749]
  metrics:
    stroke_amplitude_deg: 95.37393983033921
    mean_lift_N: 0.1289284263259623
    mean_lift_gf: 13.14704066383141
    mean_drag_N: 0.06649514591649057
    lift_to_drag: 1.9389148568510546
    lift_coefficient: 1.2098514348705314
    aero_power_W: 0.8360478971682379
    damping_power_W: 0.00593746303579852
    input_power_W: 0.8419826700081072
    rotation_amplitude_deg: 72.0876590804584
    alpha_midstroke_deg: 24.20326345248011
    flip_phase_deg: -22.021896404578765
    flip_duration: 0.1485
    floquet_multipliers:
    - [0.05720120695955147, 0.2036249003446987]
    - [0.05720120695955147, -0.2036249003446987]
    - [0.007761393427130963, 0.0]
    - [1.2806802350464772e-12, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.1950728025985185e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.05720120695955147, 0.2036249003446987]
  - [0.05720120695955147, -0.2036249003446987]
  - [0.007761393427130963, 0.0]
  - [1.2806802350464772e-12, 0.0]
  arclength: 0.9219360000000003
  newton_iterations: 5
- parameter: 15.08816580704013
  piece: 0
  frequency_hz: 15.088165807
  initial_state: [0.6720552921382574, -1.1480410839103883, 122.26050691391708, 6.047619048109193]
  metrics:
    stroke_amplitude_deg: 95.68513607924577
    mean_lift_N: 0.1326259632667996
    mean_lift_gf: 13.52408450049707
    mean_drag_N: 0.06818644955319475
    lift_to_drag: 1.9450486736860118
    lift_coefficient: 1.2072001166927449
    aero_power_W: 0.8726394958735975
    damping_power_W: 0.006110377011399833
    input_power_W: 0.8787469016598807
    rotation_amplitude_deg: 72.20790604017701
    alpha_midstroke_deg: 24.209293341672065
    flip_phase_deg: -22.1610097538459
    flip_duration: 0.15225
    floquet_multipliers:
    - [0.06587258863492734, 0.20103730131694655]
    - [0.06587258863492734, -0.20103730131694655]
    - [0.016389778695418206, 0.0]
    - [2.7069222460870176e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.38120693342399e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.06587258863492734, 0.20103730131694655]
  - [0.06587258863492734, -0.20103730131694655]
  - [0.016389778695418206, 0.0]
  - [2.7069222460870176e-10, 0.0]
  arclength: 1.1047264000000003
  newton_iterations: 4
- parameter: 15.322049163410917
  piece: 0
  frequency_hz: 15.3220491634
  initial_state: [0.6347998565309761, -1.1456230378834187, 126.01687246756711, -16.69654315366343]
  metrics:
    stroke_amplitude_deg: 96.04449977090084
    mean_lift_N: 0.1373839972634975
    mean_lift_gf: 14.009268941330374
    mean_drag_N: 0.0703411445213299
    lift_to_drag: 1.95311006379542
    lift_coefficient: 1.2035662987769475
    aero_power_W: 0.9209067217179351
    damping_power_W: 0.006339121886829068
    input_power_W: 0.9272425397834706
    rotation_amplitude_deg: 72.36054329078058
    alpha_midstroke_deg: 24.141770937178833
    flip_phase_deg: -22.36776790617777
    flip_duration: 0.17675
    floquet_multipliers:
    - [0.07900237432433675, 0.19583586976698927]
    - [0.07900237432433675, -0.19583586976698927]
    - [0.0113233464408617, 0.0]
    - [-3.512151888130834e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.5630605281819204e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.07900237432433675, 0.19583586976698927]
  - [0.07900237432433675, -0.19583586976698927]
  - [0.0113233464408617, 0.0]
  - [-3.512151888130834e-10, 0.0]
  arclength: 1.3423539200000003
  newton_iterations: 5
- parameter: 15.62757158591066
  piece: 0
  frequency_hz: 15.6275715859
  initial_state: [0.5832537426232203, -1.1389800448195913, 130.36056952838047, -0.9602334149643014]
  metrics:
    stroke_amplitude_deg: 96.42014213799166
    mean_lift_N: 0.14368081267476038
    mean_lift_gf: 14.651365417829776
    mean_drag_N: 0.07326865524170892
    lift_to_drag: 1.9610133719633034
    lift_coefficient: 1.2005847379844072
    aero_power_W: 0.9843032606380896
    damping_power_W: 0.006623156337487253
    input_power_W: 0.9909227264234276
    rotation_amplitude_deg: 72.54532201092286
    alpha_midstroke_deg: 24.160701135680196
    flip_phase_deg: -22.474890243331565
    flip_duration: 0.20174999999999998
    floquet_multipliers:
    - [0.09730470677755967, 0.18919560769862728]
    - [0.09730470677755967, -0.18919560769862728]
    - [0.0034542131245189497, 0.0]
    - [2.6863743472177745e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -3.724359176386847e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.09730470677755967, 0.18919560769862728]
  - [0.09730470677755967, -0.18919560769862728]
  - [0.0034542131245189497, 0.0]
  - [2.6863743472177745e-10, 0.0]
  arclength: 1.6512696960000004
  newton_iterations: 8
- parameter: 15.80976160862708
  piece: 0
  frequency_hz: 15.8097616086
  initial_state: [0.5510545572364011, -1.142322319981397, 132.89240201991572, 19.586332954718134]
  metrics:
    stroke_amplitude_deg: 96.59482631472363
    mean_lift_N: 0.1474519715302103
    mean_lift_gf: 15.035916600491534
    mean_drag_N: 0.07505539154506125
    lift_to_drag: 1.964575342221539
    lift_coefficient: 1.1995125061808891
    aero_power_W: 1.022116040954277
    damping_power_W: 0.00678642296185198
    input_power_W: 1.0289152301618294
    rotation_amplitude_deg: 72.6456387243921
    alpha_midstroke_deg: 24.11106776880168
    flip_phase_deg: -22.47188378452781
    flip_duration: 0.22575000000000003
    floquet_multipliers:
    - [0.10718291129655244, 0.18469147550115583]
    - [0.10718291129655244, -0.18469147550115583]
    - [0.008115584578191386, 0.0]
    - [2.9388441958068526e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2407480544635107e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.10718291129655244, 0.18469147550115583]
  - [0.10718291129655244, -0.18469147550115583]
  - [0.008115584578191386, 0.0]
  - [2.9388441958068526e-10, 0.0]
  arclength: 1.8366191616000005
  newton_iterations: 5
- parameter: 16.04598562221813
  piece: 0
  frequency_hz: 16.0459856222
  initial_state: [0.5076017306864522, -1.1512696471806643, 136.5523144871823, 16.7924784368421]
  metrics:
    stroke_amplitude_deg: 96.76732818990526
    mean_lift_N: 0.15227801281946177
    mean_lift_gf: 15.528035855206596
    mean_drag_N: 0.07735471113595344
    lift_to_drag: 1.968568049486064
    lift_coefficient: 1.1982832106102128
    aero_power_W: 1.0710296370163066
    damping_power_W: 0.006997116924043529
    input_power_W: 1.0780395186925984
    rotation_amplitude_deg: 72.77111467590083
    alpha_midstroke_deg: 24.18782236607903
    flip_phase_deg: -22.452805538458314
    flip_duration: 0.22850000000000004
    floquet_multipliers:
    - [0.12001026083716367, 0.17782563960156472]
    - [0.12001026083716367, -0.17782563960156472]
    - [0.008454475767100244, 0.0]
    - [3.0703811758592984e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1840709015702772e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.12001026083716367, 0.17782563960156472]
  - [0.12001026083716367, -0.17782563960156472]
  - [0.008454475767100244, 0.0]
  - [3.0703811758592984e-10, 0.0]
  arclength: 2.0775734668800006
  newton_iterations: 4
- parameter: 16.35418110867553
  piece: 0
  frequency_hz: 16.3541811087
  initial_state: [0.4477141484665586, -1.1492236672486997, 141.55198702331228, -24.391746848932364]
  metrics:
    stroke_amplitude_deg: 96.89813453736126
    mean_lift_N: 0.15837913115180458
    mean_lift_gf: 16.15017678328528
    mean_drag_N: 0.08026005587533079
    lift_to_drag: 1.9733244566614478
    lift_coefficient: 1.196525859715341
    aero_power_W: 1.1341904209169107
    damping_power_W: 0.007273501774013586
    input_power_W: 1.1414743512017598
    rotation_amplitude_deg: 72.92715284646427
    alpha_midstroke_deg: 24.1179330121718
    flip_phase_deg: -22.443878910246145
    flip_duration: 0.253
    floquet_multipliers:
    - [0.1372710249888759, 0.16676779306121997]
    - [0.1372710249888759, -0.16676779306121997]
    - [0.00430655339355256, 0.0]
    - [6.326469419400156e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 9.136001018785674e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.1372710249888759, 0.16676779306121997]
  - [0.1372710249888759, -0.16676779306121997]
  - [0.00430655339355256, 0.0]
  - [6.326469419400156e-10, 0.0]
  arclength: 2.3908140637440005
  newton_iterations: 8
- parameter: 16.53673313654149
  piece: 0
  frequency_hz: 16.5367331365
  initial_state: [0.41042821869226714, -1.1413107901927442, 144.10459871115745, -20.989363491978878]
  metrics:
    stroke_amplitude_deg: 96.92067037704595
    mean_lift_N: 0.1618430222528163
    mean_lift_gf: 16.503395374854442
    mean_drag_N: 0.08190257796811351
    lift_to_drag: 1.9760430778604474
    lift_coefficient: 1.195292780153945
    aero_power_W: 1.1709500673125286
    damping_power_W: 0.007439351607038519
    input_power_W: 1.1783999471786784
    rotation_amplitude_deg: 73.01917207398117
    alpha_midstroke_deg: 24.093439604395755
    flip_phase_deg: -22.4614034397168
    flip_duration: 0.278
    floquet_multipliers:
    - [0.14789980460890995, 0.15882343250113656]
    - [0.14789980460890995, -0.15882343250113656]
    - [0.0017408981129752095, 0.0]
    - [1.6216956365417679e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.934368281705743e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.14789980460890995, 0.15882343250113656]
  - [0.14789980460890995, -0.15882343250113656]
  - [0.0017408981129752095, 0.0]
  - [1.6216956365417679e-09, 0.0]
  arclength: 2.5787584218624007
  newton_iterations: 3
- parameter: 16.774430404603237
  piece: 0
  frequency_hz: 16.7744304046
  initial_state: [0.3599504272136503, -1.1414373697860072, 147.05943777791703, 22.161971050103844]
  metrics:
    stroke_amplitude_deg: 96.88413495451437
    mean_lift_N: 0.16612900864066402
    mean_lift_gf: 16.940444355683542
    mean_drag_N: 0.08391842436783103
    lift_to_drag: 1.9796488064705284
    lift_coefficient: 1.1933206293784056
    aero_power_W: 1.2176929476850757
    damping_power_W: 0.0076587780526628756
    input_power_W: 1.225361468238555
    rotation_amplitude_deg: 73.13551325035954
    alpha_midstroke_deg: 24.143315881429793
    flip_phase_deg: -22.524607555710784
    flip_duration: 0.2785
    floquet_multipliers:
    - [0.16226530414993195, 0.14638704176183945]
    - [0.16226530414993195, -0.14638704176183945]
    - [1.2348100380351576e-05, 0.0]
    - [2.7647888550656507e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.950715824570598e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.16226530414993195, 0.14638704176183945]
  - [0.16226530414993195, -0.14638704176183945]
  - [1.2348100380351576e-05, 0.0]
  - [2.7647888550656507e-07, 0.0]
  arclength: 2.823086087416321
  newton_iterations: 4
- parameter: 17.085898462592258
  piece: 0
  frequency_hz: 17.0858984626
  initial_state: [0.29011571819048493, -1.1591196589865618, 151.76093359166057, 13.824776924069372]
  metrics:
    stroke_amplitude_deg: 96.71230800531741
    mean_lift_N: 0.1712398055716791
    mean_lift_gf: 17.461600604862934
    mean_drag_N: 0.08627600387106038
    lift_to_drag: 1.984790647322948
    lift_coefficient: 1.1898114926806778
    aero_power_W: 1.2761869542737851
    damping_power_W: 0.007954084993713697
    input_power_W: 1.2841515484408177
    rotation_amplitude_deg: 73.2880390771237
    alpha_midstroke_deg: 24.12181470675407
    flip_phase_deg: -22.707111590035414
    flip_duration: 0.3045
    floquet_multipliers:
    - [0.1823122517216219, 0.12464152043993151]
    - [0.1823122517216219, -0.12464152043993151]
    - [0.0033775185428620855, 0.0]
    - [1.170951150801343e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.183748508195447e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.1823122517216219, 0.12464152043993151]
  - [0.1823122517216219, -0.12464152043993151]
  - [0.0033775185428620855, 0.0]
  - [1.170951150801343e-09, 0.0]
  arclength: 3.1407120526364167
  newton_iterations: 7
- parameter: 17.267516537365307
  piece: 0
  frequency_hz: 17.2675165374
  initial_state: [0.24696684048456122, -1.155385509813568, 154.7069438923006, -33.78053613028157]
  metrics:
    stroke_amplitude_deg: 96.5377682611895
    mean_lift_N: 0.17387100165885425
    mean_lift_gf: 17.729907935824592
    mean_drag_N: 0.08744785649352019
    lift_to_drag: 1.9882820303518582
    lift_coefficient: 1.1870949477991704
    aero_power_W: 1.3083092092750268
    damping_power_W: 0.008131983919172008
    input_power_W: 1.3164515536966808
    rotation_amplitude_deg: 73.37996611705073
    alpha_midstroke_deg: 24.13674225849671
    flip_phase_deg: -22.887586007229654
    flip_duration: 0.3045
    floquet_multipliers:
    - [0.1948013001392111, 0.10714393471046399]
    - [0.1948013001392111, -0.10714393471046399]
    - [0.010480138831818444, 0.0]
    - [4.115937063348989e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.870021842320271e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.1948013001392111, 0.10714393471046399]
  - [0.1948013001392111, -0.10714393471046399]
  - [0.010480138831818444, 0.0]
  - [4.115937063348989e-10, 0.0]
  arclength: 3.3312876317684745
  newton_iterations: 4
- parameter: 17.505199690474768
  piece: 0
  frequency_hz: 17.5051996905
  initial_state: [0.1876037876768462, -1.137302078624876, 157.46508610264272, -19.026143171013434]
  metrics:
    stroke_amplitude_deg: 96.21015947839375
    mean_lift_N: 0.1768663207433643
    mean_lift_gf: 18.035345479176303
    mean_drag_N: 0.08884194696875729
    lift_to_drag: 1.99079744172606
    lift_coefficient: 1.1829917199775686
    aero_power_W: 1.3472262043099958
    damping_power_W: 0.008366064948744183
    input_power_W: 1.3556027520613778
    rotation_amplitude_deg: 73.49342983192068
    alpha_midstroke_deg: 24.149932056345165
    flip_phase_deg: -23.18953172866116
    flip_duration: 0.33125000000000004
    floquet_multipliers:
    - [0.21368390431344392, 0.0667281557240909]
    - [0.21368390431344392, -0.0667281557240909]
    - [0.005312515635749601, 0.0]
    - [5.309015060727392e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.732945821956123e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.21368390431344392, 0.0667281557240909]
  - [0.21368390431344392, -0.0667281557240909]
  - [0.005312515635749601, 0.0]
  - [5.309015060727392e-10, 0.0]
  arclength: 3.5790358846401493
  newton_iterations: 6
- parameter: 17.742129032268434
  piece: 0
  frequency_hz: 17.7421290323
  initial_state: [0.12481518921544162, -1.1477982419908328, 159.70414286860765, 55.239966734255596]
  metrics:
    stroke_amplitude_deg: 95.73101003692511
    mean_lift_N: 0.17963182774778097
    mean_lift_gf: 18.317348712127075
    mean_drag_N: 0.09022102158626832
    lift_to_drag: 1.991019660268633
    lift_coefficient: 1.181351429235858
    aero_power_W: 1.3805131792628929
    damping_power_W: 0.008563314316576401
    input_power_W: 1.3890820666071488
    rotation_amplitude_deg: 73.57708620352454
    alpha_midstroke_deg: 24.164738602441986
    flip_phase_deg: -23.272068860533366
    flip_duration: 0.3305
    floquet_multipliers:
    - [0.2923874883160985, 0.0]
    - [0.17591371354040766, 0.0]
    - [0.008426402661503487, 0.0]
    - [3.403740518463164e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.01202190536739e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2923874883160985, 0.0]
  - [0.17591371354040766, 0.0]
  - [0.008426402661503487, 0.0]
  - [3.403740518463164e-10, 0.0]
  arclength: 3.826784137511824
  newton_iterations: 9
- parameter: 17.881844193465817
  piece: 0
  frequency_hz: 17.8818441935
  initial_state: [0.0859511550562257, -1.1636206535128, 161.62015312999102, 45.70375260398425]
  metrics:
    stroke_amplitude_deg: 95.37505050451497
    mean_lift_N: 0.18107351832933402
    mean_lift_gf: 18.464360238137797
    mean_drag_N: 0.09096170473472247
    lift_to_drag: 1.9906566049681071
    lift_coefficient: 1.1810637402161794
    aero_power_W: 1.3971952618689367
    damping_power_W: 0.00866749477977972
    input_power_W: 1.4058669369975616
    rotation_amplitude_deg: 73.61287167076816
    alpha_midstroke_deg: 24.256257375443667
    flip_phase_deg: -23.258624479192044
    flip_duration: 0.32975
    floquet_multipliers:
    - [0.33660658979027436, 0.0]
    - [0.15528782176059702, 0.0]
    - [0.011725385659929137, 0.0]
    - [1.8542558977643673e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.973502495255046e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.33660658979027436, 0.0]
  - [0.15528782176059702, 0.0]
  - [0.011725385659929137, 0.0]
  - [1.8542558977643673e-10, 0.0]
  arclength: 3.975433089234829
  newton_iterations: 4
- parameter: 18.06333058003799
  piece: 0
  frequency_hz: 18.06333058
  initial_state: [0.03289842489866078, -1.1665297019984526, 164.39515055104116, -36.52182431998486]
  metrics:
    stroke_amplitude_deg: 94.8219553067942
    mean_lift_N: 0.18257824718862975
    mean_lift_gf: 18.61779987953376
    mean_drag_N: 0.09177142392865291
    lift_to_drag: 1.9894890955443167
    lift_coefficient: 1.1807232935949672
    aero_power_W: 1.4150769366407188
    damping_power_W: 0.008797206223674928
    input_power_W: 1.4238782470539
    rotation_amplitude_deg: 73.65592749275025
    alpha_midstroke_deg: 24.25821833362794
    flip_phase_deg: -23.244095599554022
    flip_duration: 0.329
    floquet_multipliers:
    - [0.38524260299827096, 0.0]
    - [0.13865423903646543, 0.0]
    - [0.009113984030419617, 0.0]
    - [4.2810099740429437e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.882401999456259e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.38524260299827096, 0.0]
  - [0.13865423903646543, 0.0]
  - [0.009113984030419617, 0.0]
  - [4.2810099740429437e-10, 0.0]
  arclength: 4.168676726474736
  newton_iterations: 4
- parameter: 18.310083498351776
  piece: 0
  frequency_hz: 18.3100834984
  initial_state: [-0.044362780277987984, -1.1316034273698763, 166.2240500963862, -41.67582770948908]
  metrics:
    stroke_amplitude_deg: 93.87488274388734
    mean_lift_N: 0.1837281673950595
    mean_lift_gf: 18.735059107346494
    mean_drag_N: 0.09249301653171664
    lift_to_drag: 1.9864004255073415
    lift_coefficient: 1.1798012436743919
    aero_power_W: 1.4309309415655467
    damping_power_W: 0.008966984775901023
    input_power_W: 1.439903074060677
    rotation_amplitude_deg: 73.70077923811101
    alpha_midstroke_deg: 24.282851964665458
    flip_phase_deg: -23.283052813459285
    flip_duration: 0.32725
    floquet_multipliers:
    - [0.44804165889899383, 0.0]
    - [0.12332078808644584, 0.0]
    - [0.0024967035132379112, 0.0]
    - [2.3224493069561755e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 3.5750456555819114e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.44804165889899383, 0.0]
  - [0.12332078808644584, 0.0]
  - [0.0024967035132379112, 0.0]
  - [2.3224493069561755e-09, 0.0]
  arclength: 4.419893454886615
  newton_iterations: 8
- parameter: 18.445647144179986
  piece: 0
  frequency_hz: 18.4456471442
  initial_state: [-0.08917981867761543, -1.13019130543536, 166.30630066890828, 36.76900257629189]
  metrics:
    stroke_amplitude_deg: 93.24190781422928
    mean_lift_N: 0.18379943317657552
    mean_lift_gf: 18.74232619463074
    mean_drag_N: 0.09263336659981956
    lift_to_drag: 1.9841601349824365
    lift_coefficient: 1.1788176880667787
    aero_power_W: 1.4345368288454312
    damping_power_W: 0.009057483182863358
    input_power_W: 1.443612377443488
    rotation_amplitude_deg: 73.71956585753237
    alpha_midstroke_deg: 22.42323460678629
    flip_phase_deg: -23.356574099616054
    flip_duration: 0.32625
    floquet_multipliers:
    - [0.47835679877562887, 0.0]
    - [0.11774767148006067, 0.0]
    - [0.00014432512704700413, 0.0]
    - [8.609738857498495e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2514034567463601e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.47835679877562887, 0.0]
  - [0.11774767148006067, 0.0]
  - [0.00014432512704700413, 0.0]
  - [8.609738857498495e-08, 0.0]
  arclength: 4.570623491933742
  newton_iterations: 6
- parameter: 18.58746734818523
  piece: 0
  frequency_hz: 18.5874673482
  initial_state: [-0.13857706454485028, -1.1604735515713842, 166.76390059458683, 100.10383080558452]
  metrics:
    stroke_amplitude_deg: 92.46039881356316
    mean_lift_N: 0.18328173026649872
    mean_lift_gf: 18.68953518953962
    mean_drag_N: 0.09249618746322487
    lift_to_drag: 1.9815057819477029
    lift_coefficient: 1.1772800519659203
    aero_power_W: 1.433130170510949
    damping_power_W: 0.009151500383647558
    input_power_W: 1.4422928229526306
    rotation_amplitude_deg: 73.73613603301494
    alpha_midstroke_deg: 22.33502047293783
    flip_phase_deg: -23.499305454924293
    flip_duration: 0.32525
    floquet_multipliers:
    - [0.5226747183196856, 0.0]
    - [0.11063718134681202, 0.0]
    - [0.0009591875840739884, 0.0]
    - [1.958688650821558e-08, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.732173284545816e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.5226747183196856, 0.0]
  - [0.11063718134681202, 0.0]
  - [0.0009591875840739884, 0.0]
  - [1.958688650821558e-08, 0.0]
  arclength: 4.7213535289808695
  newton_iterations: 7
- parameter: 18.664145418460762
  piece: 0
  frequency_hz: 18.6641454185
  initial_state: [-0.16655470853860557, -1.1792589762220775, 167.66445748948786, 58.3688706026758]
  metrics:
    stroke_amplitude_deg: 91.98216937413105
    mean_lift_N: 0.1827007298739404
    mean_lift_gf: 18.630289637535796
    mean_drag_N: 0.09227951470000251
    lift_to_drag: 1.9798622746109373
    lift_coefficient: 1.1760596187669248
    aero_power_W: 1.4298510172627528
    damping_power_W: 0.009202134170602715
    input_power_W: 1.4390678966387185
    rotation_amplitude_deg: 73.74078601563534
    alpha_midstroke_deg: 22.430687891795166
    flip_phase_deg: -23.617323094762764
    flip_duration: 0.32425000000000004
    floquet_multipliers:
    - [0.545164092528635, 0.0]
    - [0.10760774827228924, 0.0]
    - [0.004316536038126666, 0.0]
    - [4.602766171657857e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0246358352819979e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.545164092528635, 0.0]
  - [0.10760774827228924, 0.0]
  - [0.004316536038126666, 0.0]
  - [4.602766171657857e-09, 0.0]
  arclength: 4.811791551209145
  newton_iterations: 4
- parameter: 18.761282482192275
  piece: 0
  frequency_hz: 18.7612824822
  initial_state: [-0.20364415384946863, -1.17921841300625, 168.90524905390814, -61.76421070611097]
  metrics:
    stroke_amplitude_deg: 91.31175244589002
    mean_lift_N: 0.18159170627760204
    mean_lift_gf: 18.517200703359663
    mean_drag_N: 0.09183492593023308
    lift_to_drag: 1.977370857962657
    lift_coefficient: 1.1738975058866623
    aero_power_W: 1.4227710020357807
    damping_power_W: 0.009267515718430238
    input_power_W: 1.4320640781497156
    rotation_amplitude_deg: 73.74837827744759
    alpha_midstroke_deg: 22.500061720540007
    flip_phase_deg: -23.830344176355045
    flip_duration: 0.3235
    floquet_multipliers:
    - [0.5723930611894548, 0.0]
    - [0.10431955310512293, 0.0]
    - [0.015195891385366039, 0.0]
    - [-9.099659218084732e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7848639522971403e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.5723930611894548, 0.0]
  - [0.10431955310512293, 0.0]
  - [0.015195891385366039, 0.0]
  - [-9.099659218084732e-10, 0.0]
  arclength: 4.929360980105905
  newton_iterations: 4
- parameter: 18.825299861304774
  piece: 0
  frequency_hz: 18.8252998613
  initial_state: [-0.22939655303009882, -1.157377333454339, 169.23408302045675, -124.45472658866883]
  metrics:
    stroke_amplitude_deg: 90.81666425101186
    mean_lift_N: 0.18052952235411696
    mean_lift_gf: 18.408888086565437
    mean_drag_N: 0.09139849101865224
    lift_to_drag: 1.9751914976066203
    lift_coefficient: 1.171779530125898
    aero_power_W: 1.4158807557315871
    damping_power_W: 0.009314371537277231
    input_power_W: 1.4252024304866022
    rotation_amplitude_deg: 73.75409168299223
    alpha_midstroke_deg: 22.62442708756921
    flip_phase_deg: -24.043157097501005
    flip_duration: 0.32287499999999997
    floquet_multipliers:
    - [0.5932902594281899, 0.0]
    - [0.10219915466555876, 0.0]
    - [0.03380382573663568, 0.0]
    - [8.624043479276351e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.124337133906652e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.5932902594281899, 0.0]
  - [0.10219915466555876, 0.0]
  - [0.03380382573663568, 0.0]
  - [8.624043479276351e-10, 0.0]
  arclength: 5.005781108888798
  newton_iterations: 5
- parameter: 18.90782067129974
  piece: 0
  frequency_hz: 18.9078206713
  initial_state: [-0.2642410541357385, -1.1193702831307877, 168.2646435522252, -98.46762270013326]
  metrics:
    stroke_amplitude_deg: 90.09740206733763
    mean_lift_N: 0.1787205358258387
    mean_lift_gf: 18.224422797371037
    mean_drag_N: 0.09066117219758736
    lift_to_drag: 1.9713018428256626
    lift_coefficient: 1.1683677018527656
    aero_power_W: 1.403628973759611
    damping_power_W: 0.009373904721758355
    input_power_W: 1.4129970423213516
    rotation_amplitude_deg: 73.75981830557659
    alpha_midstroke_deg: 22.68992235432561
    flip_phase_deg: -24.3963237993127
    flip_duration: 0.32175
    floquet_multipliers:
    - [0.6230637223498743, 0.0]
    - [0.0987621605771029, 0.0]
    - [0.007129585884230887, 0.0]
    - [1.5649462225108178e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -4.1303412838125765e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.6230637223498743, 0.0]
  - [0.0987621605771029, 0.0]
  - [0.007129585884230887, 0.0]
  - [1.5649462225108178e-09, 0.0]
  arclength: 5.105127276306559
  newton_iterations: 6
- parameter: 18.990941474788194
  piece: 0
  frequency_hz: 18.9909414748
  initial_state: [-0.3011049575743077, -1.0986453700989813, 166.83120843298934, -35.79955294096172]
  metrics:
    stroke_amplitude_deg: 89.25247999795387
    mean_lift_N: 0.17689436119949029
    mean_lift_gf: 18.0382048099494
    mean_drag_N: 0.08992972039691412
    lift_to_drag: 1.9670289245729746
    lift_coefficient: 1.1681348608539652
    aero_power_W: 1.3859788283044776
    damping_power_W: 0.009385590585799682
    input_power_W: 1.3953790403445023
    rotation_amplitude_deg: 73.7309340354631
    alpha_midstroke_deg: 22.772910076916755
    flip_phase_deg: -24.46493381884522
    flip_duration: 0.32025000000000003
    floquet_multipliers:
    - [0.6591510188286578, 0.0]
    - [0.09600249892507891, 0.0]
    - [0.021163091448170735, 0.0]
    - [5.529308037178961e-10, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0478482048456538e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.6591510188286578, 0.0]
  - [0.09600249892507891, 0.0]
  - [0.021163091448170735, 0.0]
  - [5.529308037178961e-10, 0.0]
  arclength: 5.2044734437243205
  newton_iterations: 5
- parameter: 19.099917891333355
  piece: 0
  frequency_hz: 19.0999178913
  initial_state: [-0.3531678061986434, -1.1047378028494674, 164.50535586307376, 73.78461838053026]
  metrics:
    stroke_amplitude_deg: 87.91797675680903
    mean_lift_N: 0.17383841793315555
    mean_lift_gf: 17.726585320487175
    mean_drag_N: 0.08871095898899967
    lift_to_drag: 1.95960476489395
    lift_coefficient: 1.1696070063339536
    aero_power_W: 1.3534061073081782
    damping_power_W: 0.009364995684936534
    input_power_W: 1.3627865962327668
    rotation_amplitude_deg: 73.66554956153794
    alpha_midstroke_deg: 22.854400002684436
    flip_phase_deg: -24.413272770076148
    flip_duration: 0.31725000000000003
    floquet_multipliers:
    - [0.6666195853139505, 0.0]
    - [0.09636285884361037, 0.0]
    - [0.020242036145776472, 0.0]
    - [1.4066956332101884e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1368793687017545e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.6666195853139505, 0.0]
  - [0.09636285884361037, 0.0]
  - [0.020242036145776472, 0.0]
  - [1.4066956332101884e-09, 0.0]
  arclength: 5.33362346136741
  newton_iterations: 4
- parameter: 19.157705612554963
  piece: 0
  frequency_hz: 19.1577056126
  initial_state: [-0.3830042412398654, -1.1317128849530809, 162.9983982871932, 151.27413558734426]
  metrics:
    stroke_amplitude_deg: 87.07437196307275
    mean_lift_N: 0.17168486649403317
    mean_lift_gf: 17.50698418869167
    mean_drag_N: 0.08785391399253689
    lift_to_drag: 1.954208511513985
    lift_coefficient: 1.170514758903152
    aero_power_W: 1.3306250899498078
    damping_power_W: 0.009342564184514445
    input_power_W: 1.3399842564357323
    rotation_amplitude_deg: 73.61966065190822
    alpha_midstroke_deg: 22.93067830742296
    flip_phase_deg: -24.38756953094104
    flip_duration: 0.3155
    floquet_multipliers:
    - [0.7323449852611327, 0.0]
    - [0.09152278231652683, 0.0]
    - [0.022795548219602904, 0.0]
    - [1.751191664712605e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2389922739998013e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.7323449852611327, 0.0]
  - [0.09152278231652683, 0.0]
  - [0.022795548219602904, 0.0]
  - [1.751191664712605e-09, 0.0]
  arclength: 5.417570972835419
  newton_iterations: 4
- parameter: 19.226060058957973
  piece: 0
  frequency_hz: 19.226060059
  initial_state: [-0.4207821828674146, -1.1874026199759704, 162.00920869751153, 155.98277964504828]
  metrics:
    stroke_amplitude_deg: 85.92382222788382
    mean_lift_N: 0.16849544952224416
    mean_lift_gf: 17.181754169083646
    mean_drag_N: 0.08662387301268457
    lift_to_drag: 1.945138720564606
    lift_coefficient: 1.1713669941171743
    aero_power_W: 1.297504345081987
    damping_power_W: 0.009304880728270556
    input_power_W: 1.3068742452058357
    rotation_amplitude_deg: 73.55362125994135
    alpha_midstroke_deg: 23.054403691978827
    flip_phase_deg: -24.38765667798359
    flip_duration: 0.312875
    floquet_multipliers:
    - [0.8185479379539643, 0.0]
    - [0.08609529851941311, 0.0]
    - [0.018159235881035893, 0.0]
    - [3.2964062769618224e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.975183788089266e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.8185479379539643, 0.0]
  - [0.08609529851941311, 0.0]
  - [0.018159235881035893, 0.0]
  - [3.2964062769618224e-09, 0.0]
  arclength: 5.52670273774383
  newton_iterations: 6
- parameter: 19.27345042409919
  piece: 0
  frequency_hz: 19.2734504241
  initial_state: [-0.449504121952109, -1.2091937652746945, 161.98303316365056, 0.5693655332100763]
  metrics:
    stroke_amplitude_deg: 84.98991866446808
    mean_lift_N: 0.16570894289708488
    mean_lift_gf: 16.897609570759116
    mean_drag_N: 0.08552201688229867
    lift_to_drag: 1.937617340399549
    lift_coefficient: 1.1716684850077554
    aero_power_W: 1.269232570923191
    damping_power_W: 0.009270866270423166
    input_power_W: 1.2786080230040247
    rotation_amplitude_deg: 73.49915014784082
    alpha_midstroke_deg: 23.038171517149387
    flip_phase_deg: -24.425228123042398
    flip_duration: 0.310875
    floquet_multipliers:
    - [0.8173684826586693, 0.0]
    - [0.08690361916054164, 0.0]
    - [0.0066822393401135705, 0.0]
    - [7.853107502141763e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.179661673378501e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.8173684826586693, 0.0]
  - [0.08690361916054164, 0.0]
  - [0.0066822393401135705, 0.0]
  - [7.853107502141763e-09, 0.0]
  arclength: 5.635834502652241
  newton_iterations: 5
- parameter: 19.33512978702861
  piece: 0
  frequency_hz: 19.335129787
  initial_state: [-0.49179999040050726, -1.1527222699100603, 160.71207778524274, -231.824945905771]
  metrics:
    stroke_amplitude_deg: 83.51219628966568
    mean_lift_N: 0.16095689841052546
    mean_lift_gf: 16.413035889985412
    mean_drag_N: 0.08354661668986657
    lift_to_drag: 1.9265519632950983
    lift_coefficient: 1.1711922015275043
    aero_power_W: 1.222529436037902
    damping_power_W: 0.009213395335730625
    input_power_W: 1.2319452090091174
    rotation_amplitude_deg: 73.41029915378567
    alpha_midstroke_deg: 23.26572625933833
    flip_phase_deg: -24.575803723855714
    flip_duration: 0.307875
    floquet_multipliers:
    - [0.8715745417272693, 0.0]
    - [0.08481915551410547, 0.0]
    - [-9.837022440680014e-05, 0.0]
    - [-1.90618714336195e-07, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 0.00016427486710028494, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.8715745417272693, 0.0]
  - [0.08481915551410547, 0.0]
  - [-9.837022440680014e-05, 0.0]
  - [-1.90618714336195e-07, 0.0]
  arclength: 5.777705797033175
  newton_iterations: 4
- parameter: 19.367392008815713
  piece: 0
  frequency_hz: 19.3673920088
  initial_state: [-0.5199034772076334, -1.0828387506569908, 157.5834975760338, -209.81706948566188]
  metrics:
    stroke_amplitude_deg: 82.40196161920466
    mean_lift_N: 0.15699888642679738
    mean_lift_gf: 16.009430990888568
    mean_drag_N: 0.08180005679698465
    lift_to_drag: 1.9193004574122097
    lift_coefficient: 1.169477191881316
    aero_power_W: 1.1863186845697058
    damping_power_W: 0.00917761518572333
    input_power_W: 1.1955791239016245
    rotation_amplitude_deg: 73.34862380017854
    alpha_midstroke_deg: 23.28593450500461
    flip_phase_deg: -24.839070794467556
    flip_duration: 0.305
    floquet_multipliers:
    - [0.8468762572693203, 0.0]
    - [0.087735526254588, 0.0]
    - [0.022002195277601964, 0.0]
    - [3.0026845186518756e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.927533656246265e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.8468762572693203, 0.0]
  - [0.087735526254588, 0.0]
  - [0.022002195277601964, 0.0]
  - [3.0026845186518756e-09, 0.0]
  arclength: 5.869922138380782
  newton_iterations: 7
- parameter: 19.38409317423623
  piece: 0
  frequency_hz: 19.3840931742
  initial_state: [-0.5357805074958008, -1.0416131349064202, 155.5699604632183, -181.35646720792488]
  metrics:
    stroke_amplitude_deg: 81.74115622430587
    mean_lift_N: 0.15429936215825732
    mean_lift_gf: 15.7341561244928
    mean_drag_N: 0.08043929541298556
    lift_to_drag: 1.9182087730389084
    lift_coefficient: 1.1660150919490522
    aero_power_W: 1.1645851192061198
    damping_power_W: 0.0091755610793925
    input_power_W: 1.1737589956554446
    rotation_amplitude_deg: 73.32324931300683
    alpha_midstroke_deg: 23.382545859091213
    flip_phase_deg: -25.214924253229874
    flip_duration: 0.30350000000000005
    floquet_multipliers:
    - [0.8704453110157175, 0.0]
    - [0.1316532522073749, 0.0]
    - [0.08699253323798184, 0.0]
    - [6.287017248536275e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.4352435840459445e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.8704453110157175, 0.0]
  - [0.1316532522073749, 0.0]
  - [0.08699253323798184, 0.0]
  - [6.287017248536275e-11, 0.0]
  arclength: 5.9252519431893464
  newton_iterations: 7
- parameter: 19.39251833104699
  piece: 0
  frequency_hz: 19.392518331
  initial_state: [-0.5441944001172088, -1.0155856333362274, 154.40970865783797, -157.1200401401045]
  metrics:
    stroke_amplitude_deg: 81.38645196159656
    mean_lift_N: 0.15240913148537924
    mean_lift_gf: 15.541406238152604
    mean_drag_N: 0.07949693457220956
    lift_to_drag: 1.9171699173751315
    lift_coefficient: 1.160782645343289
    aero_power_W: 1.152948508381529
    damping_power_W: 0.009200225516775889
    input_power_W: 1.1621473876263606
    rotation_amplitude_deg: 73.32648499195932
    alpha_midstroke_deg: 23.553183554218972
    flip_phase_deg: -25.72078771566289
    flip_duration: 0.30300000000000005
    floquet_multipliers:
    - [0.8957773369612418, 0.0]
    - [0.30364529572243154, 0.0]
    - [0.08689211036575918, 0.0]
    - [9.197397950030458e-11, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: -1.158434772193938e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.8957773369612418, 0.0]
  - [0.30364529572243154, 0.0]
  - [0.08689211036575918, 0.0]
  - [9.197397950030458e-11, 0.0]
  arclength: 5.958449826074485
  newton_iterations: 4
- parameter: 19.408960236702384
  piece: 0
  frequency_hz: 19.4089602367
  initial_state: [-0.5640879076080906, -0.9828382387294698, 151.6110656036548, -113.8382924192743]
  metrics:
    stroke_amplitude_deg: 80.4239441246991
    mean_lift_N: 0.14904630709378333
    mean_lift_gf: 15.198493582801806
    mean_drag_N: 0.07803401748987417
    lift_to_drag: 1.910017091111884
    lift_coefficient: 1.1605357276820907
    aero_power_W: 1.1206484698128276
    damping_power_W: 0.009131715754194813
    input_power_W: 1.1297819189713174
    rotation_amplitude_deg: 73.25876766269974
    alpha_midstroke_deg: 23.5716363549768
    flip_phase_deg: -25.868399289546094
    flip_duration: 0.2715
    floquet_multipliers:
    - [0.9160192297944508, 0.0]
    - [0.08645881653743223, 0.0]
    - [0.08218613362632575, 0.0]
    - [5.514333007567805e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5342822060367353e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.9160192297944508, 0.0]
  - [0.08645881653743223, 0.0]
  - [0.08218613362632575, 0.0]
  - [5.514333007567805e-09, 0.0]
  arclength: 6.0016070738251655
  newton_iterations: 3
- parameter: 19.422904620294403
  piece: 0
  frequency_hz: 19.4229046203
  initial_state: [-0.5843285646644977, -0.9623359081074612, 148.55587991028943, -70.14732109843901]
  metrics:
    stroke_amplitude_deg: 79.35455460477452
    mean_lift_N: 0.14573085698917998
    mean_lift_gf: 14.860411760303466
    mean_drag_N: 0.07665769206007673
    lift_to_drag: 1.9010598033002417
    lift_coefficient: 1.1638366202292845
    aero_power_W: 1.0844835403896946
    damping_power_W: 0.009022650044747218
    input_power_W: 1.093524671843741
    rotation_amplitude_deg: 73.16018888181331
    alpha_midstroke_deg: 23.654582502946777
    flip_phase_deg: -25.706628220906065
    flip_duration: 0.26675000000000004
    floquet_multipliers:
    - [0.9392115509019897, 0.0]
    - [0.09109034557793703, 0.0]
    - [0.08622928861046132, 0.0]
    - [2.161809558080465e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.690077030270637e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.9392115509019897, 0.0]
  - [0.09109034557793703, 0.0]
  - [0.08622928861046132, 0.0]
  - [2.161809558080465e-09, 0.0]
  arclength: 6.057711495901049
  newton_iterations: 6
- parameter: 19.432408670138315
  piece: 0
  frequency_hz: 19.4324086701
  initial_state: [-0.6040797942680493, -0.9508480365179447, 145.25512395342597, -20.480010650944795]
  metrics:
    stroke_amplitude_deg: 78.20865101579764
    mean_lift_N: 0.14211476079211077
    mean_lift_gf: 14.491672568319535
    mean_drag_N: 0.07532059386509395
    lift_to_drag: 1.886798198201295
    lift_coefficient: 1.167317238392078
    aero_power_W: 1.045734763082949
    damping_power_W: 0.00890449687520112
    input_power_W: 1.0546598608272826
    rotation_amplitude_deg: 73.0543307528667
    alpha_midstroke_deg: 23.73688793952521
    flip_phase_deg: -25.537293842872167
    flip_duration: 0.263
    floquet_multipliers:
    - [0.9651995772894802, 0.0]
    - [0.08610298111796169, 0.0]
    - [0.06961228310678504, 0.0]
    - [6.498123071399839e-09, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.9533187805506075e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.9651995772894802, 0.0]
  - [0.08610298111796169, 0.0]
  - [0.06961228310678504, 0.0]
  - [6.498123071399839e-09, 0.0]
  arclength: 6.113815917976933
  newton_iterations: 3
- parameter: 19.437469080988542
  piece: 0
  frequency_hz: 19.437469081
  initial_state: [-0.6265125347812455, -0.9519839188150648, 141.0642738865966, 47.928680532913816]
  metrics:
    stroke_amplitude_deg: 76.75821167599032
    mean_lift_N: 0.13739575401411386
    mean_lift_gf: 14.010467796251916
    mean_drag_N: 0.0735146665661149
    lift_to_drag: 1.8689570453339124
    lift_coefficient: 1.1709996250386563
    aero_power_W: 0.996909134440567
    damping_power_W: 0.008759279841256242
    input_power_W: 1.0056918028960176
    rotation_amplitude_deg: 72.92145724906358
    alpha_midstroke_deg: 23.850978384556978
    flip_phase_deg: -25.382504781655513
    flip_duration: 0.258
    floquet_multipliers:
    - [0.9939081611014781, 0.0]
    - [0.086016420876233, 0.0]
    - [0.0296771444671782, 0.0]
    - [1.1996440325591423e-08, 0.0]
    stable: true
    periodicity_residual: 0.0012387104103984117
  verification: {status: verified, energy_balance_error: 2.3256244236079954e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.9940724358494322, 0.0]
  - [0.08603930326252733, 0.0]
  - [0.02974860803544619, 0.0]
  - [1.8883946209084774e-08, 0.0]
  arclength: 6.186751666675583
  newton_iterations: 3
- parameter: 19.435186522583674
  piece: 0
  frequency_hz: 19.4351865226
  initial_state: [-0.6484523355994016, -0.9787801978535355, 136.48159865817988, 139.08409833240813]
  metrics:
    stroke_amplitude_deg: 75.15117954458186
    mean_lift_N: 0.1317932200489514
    mean_lift_gf: 13.439168324448348
    mean_drag_N: 0.07116562086250067
    lift_to_drag: 1.8519225779479884
    lift_coefficient: 1.1720782617093966
    aero_power_W: 0.9433781194795293
    damping_power_W: 0.00862340464284935
    input_power_W: 0.9520035393268544
    rotation_amplitude_deg: 72.78793259668035
    alpha_midstroke_deg: 23.95722954274202
    flip_phase_deg: -25.464668983640582
    flip_duration: 0.22175000000000003
    floquet_multipliers:
    - [1.0202129680681955, 0.0]
    - [0.08600384012419775, 0.0]
    - [0.005899356456710287, 0.0]
    - [8.911462845162062e-08, 0.0]
    stable: false
    periodicity_residual: 0.0009364797784240382
  verification: {status: verified, energy_balance_error: 2.1168035543201287e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.0198820757133669, 0.0]
  - [0.08602639549074544, 0.0]
  - [0.006002269089801611, 0.0]
  - [1.0443849335901266e-07, 0.0]
  arclength: 6.281568139983828
  newton_iterations: 6
- parameter: 19.431390391648534
  piece: 0
  frequency_hz: 19.4313903916
  initial_state: [-0.6583897628447949, -1.0505930552863763, 134.8024199092665, 264.20514307745344]
  metrics:
    stroke_amplitude_deg: 74.39589754159553
    mean_lift_N: 0.12715236861742685
    mean_lift_gf: 12.965933179773607
    mean_drag_N: 0.06832922968301322
    lift_to_drag: 1.8608781221052924
    lift_coefficient: 1.154333491237388
    aero_power_W: 0.9186551127447949
    damping_power_W: 0.008691661506695224
    input_power_W: 0.9273007919492909
    rotation_amplitude_deg: 72.79809230553049
    alpha_midstroke_deg: 24.048739206236306
    flip_phase_deg: -27.08618833889927
    flip_duration: 0.22062500000000002
    floquet_multipliers:
    - [1.1005231063291376, 0.0]
    - [0.34223996902655074, 0.0]
    - [0.08357981488924553, 0.0]
    - [2.1096024792984724e-09, 0.0]
    stable: false
    periodicity_residual: 0.008461653601208171
  verification: {status: verified, energy_balance_error: -4.958725647432145e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [0.4142549498694813, 0.0]
  - [0.14151848048983268, 0.11676374785904473]
  - [0.14151848048983268, -0.11676374785904473]
  - [-6.574595320187373e-11, 0.0]
  arclength: 6.376384613292073
  newton_iterations: 13
- parameter: 19.433191485616213
  piece: 0
  frequency_hz: 19.4331914856
  initial_state: [-0.6561369920769815, -1.0036529228246611, 134.87050447727975, 188.96937361012863]
  metrics:
    stroke_amplitude_deg: 74.55388073455882
    mean_lift_N: 0.12934218469566636
    mean_lift_gf: 13.189232275615664
    mean_drag_N: 0.06993837044299586
    lift_to_drag: 1.8493737254156974
    lift_coefficient: 1.169025525898257
    aero_power_W: 0.9236531974334778
    damping_power_W: 0.008599690416331606
    input_power_W: 0.932264066707649
    rotation_amplitude_deg: 72.75099376519962
    alpha_midstroke_deg: 23.934223024785446
    flip_phase_deg: -25.78912867007907
    flip_duration: 0.21900000000000003
    floquet_multipliers:
    - [1.0238327497154525, 0.0]
    - [0.13601820187194585, 0.0]
    - [0.08597319722267531, 0.0]
    - [4.649836317105266e-09, 0.0]
    stable: false
    periodicity_residual: 0.0007515828418325888
  verification: {status: verified, energy_balance_error: 1.1991085185852051e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.0231586853702144, 0.0]
  - [0.1363878784914394, 0.0]
  - [0.08598905352338487, 0.0]
  - [2.8121861131444727e-09, 0.0]
  arclength: 6.4332744972770195
  newton_iterations: 11
- parameter: 19.434832545419898
  piece: 0
  frequency_hz: 19.4348325454
  initial_state: [-0.6503455867672044, -0.9834290066276689, 136.07931950096796, 149.4566119362998]
  metrics:
    stroke_amplitude_deg: 75.00598442647915
    mean_lift_N: 0.13123931486504148
    mean_lift_gf: 13.382685714799802
    mean_drag_N: 0.0709054150066704
    lift_to_drag: 1.8509068010207004
    lift_coefficient: 1.1717179655088747
    aero_power_W: 0.9385664305475484
    damping_power_W: 0.008614558143772835
    input_power_W: 0.9471922684100929
    rotation_amplitude_deg: 72.77743134331246
    alpha_midstroke_deg: 23.9578011280306
    flip_phase_deg: -25.51020389051155
    flip_duration: 0.22125000000000003
    floquet_multipliers:
    - [1.0215110023396023, 0.0]
    - [0.0860256452608855, 0.0]
    - [0.015216166691919579, 0.0]
    - [3.9616279851249426e-08, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.1908584083512572e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.0215110023396023, 0.0]
  - [0.0860256452608855, 0.0]
  - [0.015216166691919579, 0.0]
  - [3.9616279851249426e-08, 0.0]
  arclength: 6.467408427667987
  newton_iterations: 3
- parameter: 19.436891811886966
  piece: 0
  frequency_hz: 19.4368918119
  initial_state: [-0.6403825379397454, -0.9643339574077948, 138.2134526006475, 100.71975089701392]
  metrics:
    stroke_amplitude_deg: 75.76478335717425
    mean_lift_N: 0.1340165893296288
    mean_lift_gf: 13.665888894742729
    mean_drag_N: 0.0721421320295778
    lift_to_drag: 1.85767436530269
    lift_coefficient: 1.1724186711859321
    aero_power_W: 0.9637364300482109
    damping_power_W: 0.008669082746711862
    input_power_W: 0.9724169222722728
    rotation_amplitude_deg: 72.83606388555688
    alpha_midstroke_deg: 23.857000221970146
    flip_phase_deg: -25.36908473962927
    flip_duration: 0.22475
    floquet_multipliers:
    - [1.0112185937967757, 0.0]
    - [0.08602074367269204, 0.0]
    - [0.002907235421799494, 0.0]
    - [1.545578681422907e-07, 0.0]
    stable: false
    periodicity_residual: 0.0002652138853970521
  verification: {status: verified, energy_balance_error: 1.1733112709980559e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.0119118949207293, 0.0]
  - [0.08603139636637615, 0.0]
  - [0.0028892322859134347, 0.0]
  - [2.631534168200295e-07, 0.0]
  arclength: 6.511782537176246
  newton_iterations: 3
- parameter: 19.43725569746013
  piece: 0
  frequency_hz: 19.4372556975
  initial_state: [-0.6244288843157925, -0.9510480015365839, 141.4733440365728, 40.661718083188674]
  metrics:
    stroke_amplitude_deg: 76.89944302676248
    mean_lift_N: 0.13787308739862572
    mean_lift_gf: 14.059142255370153
    mean_drag_N: 0.07369972442448186
    lift_to_drag: 1.8707408809906825
    lift_coefficient: 1.1707813286286548
    aero_power_W: 1.001655172972402
    damping_power_W: 0.008772555908623527
    input_power_W: 1.0104443787971675
    rotation_amplitude_deg: 72.93363313975512
    alpha_midstroke_deg: 23.779636081964465
    flip_phase_deg: -25.38670436383354
    flip_duration: 0.2585
    floquet_multipliers:
    - [0.9908872237263093, 0.0]
    - [0.08603507438741251, 0.0]
    - [0.03405415978636194, 0.0]
    - [1.0123788193947492e-08, 0.0]
    stable: true
    periodicity_residual: 0.00020863788755593626
  verification: {status: verified, energy_balance_error: 1.6477815594268183e-05, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.9659326489248845, 0.0]
  - [0.08580458130247073, 0.0]
  - [0.036158285646483504, 0.0]
  - [5.860667749860517e-07, 0.0]
  arclength: 6.5694688795369816
  newton_iterations: 6
- parameter: 19.487607794762148
  piece: 1
  frequency_hz: 19.4876077948
  initial_state: [-0.381727330762491, 0.34690378440692454, 18.980166250460513, -149.49699613569936]
  metrics:
    stroke_amplitude_deg: 23.259386747413156
    mean_lift_N: 0.014704651713968883
    mean_lift_gf: 1.499457175892775
    mean_drag_N: 0.01623729064412073
    lift_to_drag: 0.9056099343330538
    lift_coefficient: 1.3578560531898594
    aero_power_W: 0.06285119520124861
    damping_power_W: 0.0030224131772027684
    input_power_W: 0.06587372374381734
    rotation_amplitude_deg: 67.76751655934952
    alpha_midstroke_deg: 24.765627603339606
    flip_phase_deg: -32.02728640904861
    flip_duration: 0.46625000000000005
    floquet_multipliers:
    - [0.16768204134414214, 0.5165558117648871]
    - [0.16768204134414214, -0.5165558117648871]
    - [0.28561118493879184, 0.0]
    - [0.0003917681038634921, 0.0]
    stable: true
    periodicity_residual: 8.65023259163777e-06
  verification: {status: verified, energy_balance_error: 1.7513108322661578e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.16821105921045482, 0.5168042809934146]
  - [0.16821105921045482, -0.5168042809934146]
  - [0.28540855078019345, 0.0]
  - [0.000398009953588041, 0.0]
  arclength: 0.0
  newton_iterations: 3
- parameter: 19.536759236408486
  piece: 1
  frequency_hz: 19.5367592364
  initial_state: [-0.3749924810633669, 0.33071921552372413, 18.631569594087953, -148.92050078529147]
  metrics:
    stroke_amplitude_deg: 22.842583658914148
    mean_lift_N: 0.014413024023564484
    mean_lift_gf: 1.4697194274869076
    mean_drag_N: 0.01612657228192991
    lift_to_drag: 0.8937438019432384
    lift_coefficient: 1.373005207616228
    aero_power_W: 0.06125181927863014
    damping_power_W: 0.0029754066135845754
    input_power_W: 0.06422733529043931
    rotation_amplitude_deg: 67.72662687091385
    alpha_midstroke_deg: 24.8081815843417
    flip_phase_deg: -31.515498381631012
    flip_duration: 0.4655
    floquet_multipliers:
    - [0.14709386663038146, 0.5214872962244482]
    - [0.14709386663038146, -0.5214872962244482]
    - [0.27312765444160686, 0.0]
    - [0.0004362078454118413, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7032969544679718e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.14709386663038146, 0.5214872962244482]
  - [0.14709386663038146, -0.5214872962244482]
  - [0.27312765444160686, 0.0]
  - [0.0004362078454118413, 0.0]
  arclength: 0.05
  newton_iterations: 2
- parameter: 19.61556854392817
  piece: 1
  frequency_hz: 19.6155685439
  initial_state: [-0.3649482357202234, 0.3070634674200625, 18.109566329336335, -147.968574925877]
  metrics:
    stroke_amplitude_deg: 22.220655763485244
    mean_lift_N: 0.01397789714532332
    mean_lift_gf: 1.425348834242409
    mean_drag_N: 0.01595139776881538
    lift_to_drag: 0.8762803954804382
    lift_coefficient: 1.395850376213655
    aero_power_W: 0.058903653814053276
    damping_power_W: 0.0029076331805660913
    input_power_W: 0.061811387596968775
    rotation_amplitude_deg: 67.66682432439943
    alpha_midstroke_deg: 24.73799669447913
    flip_phase_deg: -30.750286328877745
    flip_duration: 0.4650000000000001
    floquet_multipliers:
    - [0.11701952646334624, 0.5278178770861252]
    - [0.11701952646334624, -0.5278178770861252]
    - [0.2544002016418457, 0.0]
    - [0.0005153670528368002, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.6275698268346073e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.11701952646334624, 0.5278178770861252]
  - [0.11701952646334624, -0.5278178770861252]
  - [0.2544002016418457, 0.0]
  - [0.0005153670528368002, 0.0]
  arclength: 0.13
  newton_iterations: 2
- parameter: 19.742001733845342
  piece: 1
  frequency_hz: 19.7420017338
  initial_state: [-0.35046893149251607, 0.27418363037031257, 17.35050333729404, -146.4055922856665]
  metrics:
    stroke_amplitude_deg: 21.323113357413142
    mean_lift_N: 0.013350692125659116
    mean_lift_gf: 1.361391721501136
    mean_drag_N: 0.015678418992300436
    lift_to_drag: 0.8515330616062468
    lift_coefficient: 1.4293307902896075
    aero_power_W: 0.05558940041420244
    damping_power_W: 0.0028152344762319885
    input_power_W: 0.05840472304589318
    rotation_amplitude_deg: 67.57948994847254
    alpha_midstroke_deg: 24.814120002796717
    flip_phase_deg: -29.64626819278524
    flip_duration: 0.46375
    floquet_multipliers:
    - [0.07029172065428532, 0.5328405765315837]
    - [0.07029172065428532, -0.5328405765315837]
    - [0.2271499825263627, 0.0]
    - [0.0006500757671528552, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.5093892094768622e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.07029172065428532, 0.5328405765315837]
  - [0.07029172065428532, -0.5328405765315837]
  - [0.2271499825263627, 0.0]
  - [0.0006500757671528552, 0.0]
  arclength: 0.258
  newton_iterations: 2
- parameter: 19.944908939818436
  piece: 1
  frequency_hz: 19.9449089398
  initial_state: [-0.33048411243575976, 0.2317294543906957, 16.288731876313907, -143.91130205338092]
  metrics:
    stroke_amplitude_deg: 20.082048690034377
    mean_lift_N: 0.012487393402398506
    mean_lift_gf: 1.2733597510259371
    mean_drag_N: 0.015263842122066036
    lift_to_drag: 0.8181028932647448
    lift_coefficient: 1.4767406098128333
    aero_power_W: 0.05114327368817316
    damping_power_W: 0.0026993823365502453
    input_power_W: 0.05384272756270783
    rotation_amplitude_deg: 67.45874920675348
    alpha_midstroke_deg: 24.800018670694573
    flip_phase_deg: -28.132875508915454
    flip_duration: 0.462
    floquet_multipliers:
    - [0.004010052483389773, 0.5329790627140075]
    - [0.004010052483389773, -0.5329790627140075]
    - [0.18949173404556444, 0.0]
    - [0.0009256480147763072, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.3286471110274585e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.004010052483389773, 0.5329790627140075]
  - [0.004010052483389773, -0.5329790627140075]
  - [0.18949173404556444, 0.0]
  - [0.0009256480147763072, 0.0]
  arclength: 0.4628000000000001
  newton_iterations: 2
- parameter: 20.27054087971946
  piece: 1
  frequency_hz: 20.2705408797
  initial_state: [-0.30432827706946364, 0.1828251028169979, 14.87401487286416, -140.17982067513498]
  metrics:
    stroke_amplitude_deg: 18.45382722760718
    mean_lift_N: 0.011364787667500488
    mean_lift_gf: 1.158885824160186
    mean_drag_N: 0.014659596491183863
    lift_to_drag: 0.7752455993134026
    lift_coefficient: 1.5408853368849138
    aero_power_W: 0.04553188764055046
    damping_power_W: 0.002572106708964725
    input_power_W: 0.04810404547864312
    rotation_amplitude_deg: 67.30003092469877
    alpha_midstroke_deg: 24.80583507464238
    flip_phase_deg: -26.218007239912325
    flip_duration: 0.4595
    floquet_multipliers:
    - [-0.08394962882036838, 0.5228269332132325]
    - [-0.08394962882036838, -0.5228269332132325]
    - [0.1407910342049182, 0.0]
    - [0.0017252679360328469, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.0628862381464497e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.08394962882036838, 0.5228269332132325]
  - [-0.08394962882036838, -0.5228269332132325]
  - [0.1407910342049182, 0.0]
  - [0.0017252679360328469, 0.0]
  arclength: 0.7904800000000003
  newton_iterations: 2
- parameter: 20.768667149608486
  piece: 1
  frequency_hz: 20.7686671496
  initial_state: [-0.2734122219083133, 0.1382269193074107, 13.17246452274305, -135.4306884378365]
  metrics:
    stroke_amplitude_deg: 16.52506456919114
    mean_lift_N: 0.010050797332868568
    mean_lift_gf: 1.0248960993681397
    mean_drag_N: 0.013864083103024064
    lift_to_drag: 0.7249521845895648
    lift_coefficient: 1.618860790967354
    aero_power_W: 0.03918409127977732
    damping_power_W: 0.0024660230855072856
    input_power_W: 0.041650144223509766
    rotation_amplitude_deg: 67.11325329701695
    alpha_midstroke_deg: 24.771940138264867
    flip_phase_deg: -24.212254869525115
    flip_duration: 0.45575
    floquet_multipliers:
    - [-0.19218020464715635, 0.4895161033425658]
    - [-0.19218020464715635, -0.4895161033425658]
    - [0.0823340618711948, 0.0]
    - [0.004346607205235137, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.168816752181438e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.19218020464715635, 0.4895161033425658]
  - [-0.19218020464715635, -0.4895161033425658]
  - [0.0823340618711948, 0.0]
  - [0.004346607205235137, 0.0]
  arclength: 1.2904800000000003
  newton_iterations: 3
- parameter: 21.26753124416961
  piece: 1
  frequency_hz: 21.2675312442
  initial_state: [-0.24943762988621174, 0.11732338914194983, 11.83990763059101, -131.8499077733361]
  metrics:
    stroke_amplitude_deg: 15.028023522668223
    mean_lift_N: 0.009037675370473982
    mean_lift_gf: 0.9215864102903623
    mean_drag_N: 0.013190066281120252
    lift_to_drag: 0.6851880178502331
    lift_coefficient: 1.6785389269424063
    aero_power_W: 0.03445950924849653
    damping_power_W: 0.0024256052560942525
    input_power_W: 0.03688513095707251
    rotation_amplitude_deg: 66.96986973669017
    alpha_midstroke_deg: 24.81886667714237
    flip_phase_deg: -23.084513844597414
    flip_duration: 0.45250000000000007
    floquet_multipliers:
    - [-0.2773430808653573, 0.44500031311761573]
    - [-0.2773430808653573, -0.44500031311761573]
    - [0.02054868024995732, 0.00873455416402464]
    - [0.02054868024995732, -0.00873455416402464]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.4604645012914784e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.2773430808653573, 0.44500031311761573]
  - [-0.2773430808653573, -0.44500031311761573]
  - [0.02054868024995732, 0.00873455416402464]
  - [0.02054868024995732, -0.00873455416402464]
  arclength: 1.7904800000000003
  newton_iterations: 2
- parameter: 21.766782375150644
  piece: 1
  frequency_hz: 21.7667823752
  initial_state: [-0.23010498632542545, 0.11290243702563327, 10.754508769045497, -129.2597660099469]
  metrics:
    stroke_amplitude_deg: 13.820474720739126
    mean_lift_N: 0.008213603332107086
    mean_lift_gf: 0.8375544484719131
    mean_drag_N: 0.012606507069417367
    lift_to_drag: 0.6515368045152489
    lift_coefficient: 1.7219157725319694
    aero_power_W: 0.030742938941782056
    damping_power_W: 0.0024265519311143673
    input_power_W: 0.03316949915878381
    rotation_amplitude_deg: 66.85468281371051
    alpha_midstroke_deg: 24.87801634536676
    flip_phase_deg: -22.698900438694647
    flip_duration: 0.44900000000000007
    floquet_multipliers:
    - [-0.34495797184347177, 0.3954022469999113]
    - [-0.34495797184347177, -0.3954022469999113]
    - [-0.00018362893628315162, 0.026522404855518336]
    - [-0.00018362893628315162, -0.026522404855518336]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.498044166291272e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.34495797184347177, 0.3954022469999113]
  - [-0.34495797184347177, -0.3954022469999113]
  - [-0.00018362893628315162, 0.026522404855518336]
  - [-0.00018362893628315162, -0.026522404855518336]
  arclength: 2.2904800000000005
  newton_iterations: 2
- parameter: 22.266249871852807
  piece: 1
  frequency_hz: 22.2662498719
  initial_state: [-0.21411817725042914, 0.12121981809581892, 9.840153623650387, -127.44934180700189]
  metrics:
    stroke_amplitude_deg: 12.821276312767456
    mean_lift_N: 0.007513864131820244
    mean_lift_gf: 0.7662009077330428
    mean_drag_N: 0.012086542984960171
    lift_to_drag: 0.6216718991667083
    lift_coefficient: 1.7491184967963282
    aero_power_W: 0.02769105725649131
    damping_power_W: 0.002455482614544906
    input_power_W: 0.030146543648727826
    rotation_amplitude_deg: 66.75852306726964
    alpha_midstroke_deg: 24.9470761365073
    flip_phase_deg: -22.97225902345407
    flip_duration: 0.44575000000000004
    floquet_multipliers:
    - [-0.40029870345189306, 0.3398814524568031]
    - [-0.40029870345189306, -0.3398814524568031]
    - [-0.018329560766542026, 0.024701877835780067]
    - [-0.018329560766542026, -0.024701877835780067]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.2531093631726787e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.40029870345189306, 0.3398814524568031]
  - [-0.40029870345189306, -0.3398814524568031]
  - [-0.018329560766542026, 0.024701877835780067]
  - [-0.018329560766542026, -0.024701877835780067]
  arclength: 2.7904800000000005
  newton_iterations: 2
- parameter: 22.765840120051724
  piece: 1
  frequency_hz: 22.7658401201
  initial_state: [-0.20068248585394258, 0.14046984678447913, 9.042870153866867, -126.22470177806166]
  metrics:
    stroke_amplitude_deg: 11.979898060692474
    mean_lift_N: 0.0068957384886143185
    mean_lift_gf: 0.7031696337295935
    mean_drag_N: 0.011606549419896417
    lift_to_drag: 0.5941247686235983
    lift_coefficient: 1.7588133200073308
    aero_power_W: 0.025084609581425603
    damping_power_W: 0.002504415177712421
    input_power_W: 0.027589026709593133
    rotation_amplitude_deg: 66.67541122998995
    alpha_midstroke_deg: 25.058391504303426
    flip_phase_deg: -23.855678109891016
    flip_duration: 0.44275000000000003
    floquet_multipliers:
    - [-0.4464405147069168, 0.2800148528706567]
    - [-0.4464405147069168, -0.2800148528706567]
    - [-0.032778816762203726, 0.013360474136057456]
    - [-0.032778816762203726, -0.013360474136057456]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.069677122066248e-08, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.4464405147069168, 0.2800148528706567]
  - [-0.4464405147069168, -0.2800148528706567]
  - [-0.032778816762203726, 0.013360474136057456]
  - [-0.032778816762203726, -0.013360474136057456]
  arclength: 3.2904800000000005
  newton_iterations: 2
- parameter: 23.265495038596534
  piece: 1
  frequency_hz: 23.2654950386
  initial_state: [-0.1892773078782103, 0.17017156185493568, 8.320244157432189, -125.41324828385511]
  metrics:
    stroke_amplitude_deg: 11.262648440425636
    mean_lift_N: 0.0063274644929090336
    mean_lift_gf: 0.6452218130461507
    mean_drag_N: 0.01114329367790231
    lift_to_drag: 0.5678271322469677
    lift_coefficient: 1.7483832467338256
    aero_power_W: 0.022766624655632697
    damping_power_W: 0.0025683333809219124
    input_power_W: 0.025334960233561053
    rotation_amplitude_deg: 66.59996228585237
    alpha_midstroke_deg: 27.671795684402095
    flip_phase_deg: -25.33461057675312
    flip_duration: 0.4395
    floquet_multipliers:
    - [-0.4873222830866458, 0.21523923175858617]
    - [-0.4873222830866458, -0.21523923175858617]
    - [-0.039598287058578985, 0.006120936623950245]
    - [-0.039598287058578985, -0.006120936623950245]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.671836952855487e-08, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.4873222830866458, 0.21523923175858617]
  - [-0.4873222830866458, -0.21523923175858617]
  - [-0.039598287058578985, 0.006120936623950245]
  - [-0.039598287058578985, -0.006120936623950245]
  arclength: 3.7904800000000005
  newton_iterations: 2
- parameter: 23.76517044398897
  piece: 1
  frequency_hz: 23.765170444
  initial_state: [-0.1795552538903788, 0.21122458433572636, 7.63284773950623, -124.84743977471754]
  metrics:
    stroke_amplitude_deg: 10.646366815173932
    mean_lift_N: 0.00578038129238297
    mean_lift_gf: 0.5894348521037225
    mean_drag_N: 0.01066951802249728
    lift_to_drag: 0.5417659242146374
    lift_coefficient: 1.7131064102959528
    aero_power_W: 0.020604574035765204
    damping_power_W: 0.002644009486227223
    input_power_W: 0.02324858768119699
    rotation_amplitude_deg: 66.52754105120923
    alpha_midstroke_deg: 31.70537090092636
    flip_phase_deg: -27.44757039301867
    flip_duration: 0.436
    floquet_multipliers:
    - [-0.5271147638849754, 0.14720480113036727]
    - [-0.5271147638849754, -0.14720480113036727]
    - [-0.03287329378155057, 0.03081936390670396]
    - [-0.03287329378155057, -0.03081936390670396]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.7890138613826197e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.5271147638849754, 0.14720480113036727]
  - [-0.5271147638849754, -0.14720480113036727]
  - [-0.03287329378155057, 0.03081936390670396]
  - [-0.03287329378155057, -0.03081936390670396]
  arclength: 4.2904800000000005
  newton_iterations: 2
- parameter: 24.0
  piece: 1
  frequency_hz: 24.0
  initial_state: [-0.1755020083176438, 0.23520767772408133, 7.309236724665005, -124.61200447626312]
  metrics:
    stroke_amplitude_deg: 10.38689525036616
    mean_lift_N: 0.005521417226059848
    mean_lift_gf: 0.5630278664028845
    mean_drag_N: 0.010432520544467288
    lift_to_drag: 0.5292505490428234
    lift_coefficient: 1.685656772750929
    aero_power_W: 0.01960295992955006
    damping_power_W: 0.0026830237313697804
    input_power_W: 0.022285989281488477
    rotation_amplitude_deg: 66.49277768293081
    alpha_midstroke_deg: 33.79718457828771
    flip_phase_deg: -28.69384854065119
    flip_duration: 0.43450000000000005
    floquet_multipliers:
    - [-0.5459621910279906, 0.11535879195735388]
    - [-0.5459621910279906, -0.11535879195735388]
    - [-0.022110292612221475, 0.04085831737979665]
    - [-0.022110292612221475, -0.04085831737979665]
    stable: true
    periodicity_residual: 1.5679849431685117e-06
  verification: {status: verified, energy_balance_error: 2.5220189081667404e-07, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [-0.5459225336381399, 0.11542771931394333]
  - [-0.5459225336381399, -0.11542771931394333]
  - [-0.02205901886182848, 0.04070124194653364]
  - [-0.02205901886182848, -0.04070124194653364]
  arclength: 4.525465183763587
  newton_iterations: 2
- parameter: 19.487607794762148
  piece: 2
  frequency_hz: 19.4876077948
  initial_state: [-0.3817273307624919, 0.34690378440693476, 18.980166250460385, -149.49699613569862]
  metrics:
    stroke_amplitude_deg: 23.259386747413245
    mean_lift_N: 0.014704651713968907
    mean_lift_gf: 1.4994571758927775
    mean_drag_N: 0.01623729064412069
    lift_to_drag: 0.9056099343330576
    lift_coefficient: 1.3578560531898511
    aero_power_W: 0.06285119520124872
    damping_power_W: 0.003022413177202778
    input_power_W: 0.06587372374381834
    rotation_amplitude_deg: 67.76751655934952
    alpha_midstroke_deg: 24.765627603339173
    flip_phase_deg: -32.027286409048884
    flip_duration: 0.46625000000000005
    floquet_multipliers:
    - [0.16755072769258614, 0.5166116405877473]
    - [0.16755072769258614, -0.5166116405877473]
    - [0.28577988531026266, 0.0]
    - [0.0003915717671881253, 0.0]
    stable: true
    periodicity_residual: 8.650422344580387e-06
  verification: {status: verified, energy_balance_error: 1.7513108456043395e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.1682110592188033, 0.5168042809944212]
  - [0.1682110592188033, -0.5168042809944212]
  - [0.2854085507687174, 0.0]
  - [0.00039800995368336313, 0.0]
  arclength: 0.0
  newton_iterations: 2
- parameter: 19.438985263140413
  piece: 2
  frequency_hz: 19.4389852631
  initial_state: [-0.38880180639836115, 0.36414307619515807, 19.345291383551253, -150.04859741583746]
  metrics:
    stroke_amplitude_deg: 23.697010146870088
    mean_lift_N: 0.015010644977830355
    mean_lift_gf: 1.5306598051149327
    mean_drag_N: 0.01634773227342239
    lift_to_drag: 0.9182096162801842
    lift_coefficient: 1.3420776207394243
    aero_power_W: 0.06455335343883468
    damping_power_W: 0.0030730341515076832
    input_power_W: 0.06762650927592352
    rotation_amplitude_deg: 67.80999200766297
    alpha_midstroke_deg: 24.745146596921227
    flip_phase_deg: -32.563041812358435
    flip_duration: 0.4665
    floquet_multipliers:
    - [0.18966081461567463, 0.5107254205007381]
    - [0.18966081461567463, -0.5107254205007381]
    - [0.29850475188869086, 0.0]
    - [0.00036040603055174133, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.79937693748248e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.18966081461567463, 0.5107254205007381]
  - [0.18966081461567463, -0.5107254205007381]
  - [0.29850475188869086, 0.0]
  - [0.00036040603055174133, 0.0]
  arclength: 0.05
  newton_iterations: 2
- parameter: 19.361532680582073
  piece: 2
  frequency_hz: 19.3615326806
  initial_state: [-0.40106037857942267, 0.3944951192183589, 19.97624668719215, -150.87332838350838]
  metrics:
    stroke_amplitude_deg: 24.455112921165963
    mean_lift_N: 0.015539651741807499
    mean_lift_gf: 1.584603482515181
    mean_drag_N: 0.016524737289377568
    lift_to_drag: 0.9403872188513822
    lift_coefficient: 1.3150281228143401
    aero_power_W: 0.06755993206587847
    damping_power_W: 0.003163555713889098
    input_power_W: 0.07072362053273358
    rotation_amplitude_deg: 67.88272764036101
    alpha_midstroke_deg: 24.81769374252237
    flip_phase_deg: -33.48592956054396
    flip_duration: 0.46725000000000005
    floquet_multipliers:
    - [0.22364283170587348, 0.49747921261472666]
    - [0.22364283170587348, -0.49747921261472666]
    - [0.3205419723268583, 0.0]
    - [0.0002911990828367285, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.8770668838754088e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.22364283170587348, 0.49747921261472666]
  - [0.22364283170587348, -0.49747921261472666]
  - [0.3205419723268583, 0.0]
  - [0.0002911990828367285, 0.0]
  arclength: 0.13
  newton_iterations: 2
- parameter: 19.238798499186224
  piece: 2
  frequency_hz: 19.2387984992
  initial_state: [-0.42368798098076643, 0.4516305979428228, 21.141489266951957, -151.97311409139314]
  metrics:
    stroke_amplitude_deg: 25.85433193913589
    mean_lift_N: 0.016508840294954984
    mean_lift_gf: 1.683433210622892
    mean_drag_N: 0.016802493509111945
    lift_to_drag: 0.9825232359710353
    lift_coefficient: 1.2659210011385573
    aero_power_W: 0.07331912270903942
    damping_power_W: 0.0033389703908843753
    input_power_W: 0.07665824661684716
    rotation_amplitude_deg: 68.01805211846681
    alpha_midstroke_deg: 24.79083049504476
    flip_phase_deg: -35.16591539609756
    flip_duration: 0.4685
    floquet_multipliers:
    - [0.2841568178166758, 0.4669707824487035]
    - [0.2841568178166758, -0.4669707824487035]
    - [0.3556419777254402, 0.0]
    - [0.0002113434245519607, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.0026145930929293e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.2841568178166758, 0.4669707824487035]
  - [0.2841568178166758, -0.4669707824487035]
  - [0.3556419777254402, 0.0]
  - [0.0002113434245519607, 0.0]
  arclength: 0.258
  newton_iterations: 2
- parameter: 19.047931312028336
  piece: 2
  frequency_hz: 19.047931312
  initial_state: [-0.471822928577296, 0.5740987624938445, 23.69950505808767, -152.75717320222927]
  metrics:
    stroke_amplitude_deg: 28.841802399469945
    mean_lift_N: 0.01851818274913219
    mean_lift_gf: 1.888329118417828
    mean_drag_N: 0.01717935130739026
    lift_to_drag: 1.0779325958114605
    lift_coefficient: 1.1640469842734973
    aero_power_W: 0.08671847370162586
    damping_power_W: 0.003742148596522721
    input_power_W: 0.09046082123403303
    rotation_amplitude_deg: 68.30423260057087
    alpha_midstroke_deg: 24.88924493427825
    flip_phase_deg: -38.611164021937064
    flip_duration: 0.47075000000000006
    floquet_multipliers:
    - [0.39967788126313797, 0.3729593618927428]
    - [0.39967788126313797, -0.3729593618927428]
    - [0.40046026846626426, 0.0]
    - [0.00012748339314639355, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.199138607547273e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.39967788126313797, 0.3729593618927428]
  - [0.39967788126313797, -0.3729593618927428]
  - [0.40046026846626426, 0.0]
  - [0.00012748339314639355, 0.0]
  arclength: 0.4628000000000001
  newton_iterations: 3
- parameter: 18.93375701651546
  piece: 2
  frequency_hz: 18.9337570165
  initial_state: [-0.5177339032812207, 0.686471647408164, 26.38854424449407, -152.2268315871127]
  metrics:
    stroke_amplitude_deg: 31.726006566673174
    mean_lift_N: 0.020331174974163632
    mean_lift_gf: 2.0732028750045766
    mean_drag_N: 0.017279944898099787
    lift_to_drag: 1.17657637764802
    lift_coefficient: 1.0689825868820715
    aero_power_W: 0.10145564137291639
    damping_power_W: 0.00415877884123962
    input_power_W: 0.10561466352398743
    rotation_amplitude_deg: 68.58192399506112
    alpha_midstroke_deg: 24.99395875722731
    flip_phase_deg: -41.68478786138512
    flip_duration: 0.22425
    floquet_multipliers:
    - [0.48623225826854766, 0.2305200328699671]
    - [0.48623225826854766, -0.2305200328699671]
    - [0.3604858882819159, 0.0]
    - [8.760704008756049e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.3037504765413064e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.48623225826854766, 0.2305200328699671]
  - [0.48623225826854766, -0.2305200328699671]
  - [0.3604858882819159, 0.0]
  - [8.760704008756049e-05, 0.0]
  arclength: 0.5959200000000001
  newton_iterations: 3
- parameter: 18.917076201595133
  piece: 2
  frequency_hz: 18.9170762016
  initial_state: [-0.5269241594725464, 0.707500263528737, 26.977049939626298, -152.17816495302765]
  metrics:
    stroke_amplitude_deg: 32.31018414621247
    mean_lift_N: 0.020684077737134092
    mean_lift_gf: 2.109188941905145
    mean_drag_N: 0.01728032327126769
    lift_to_drag: 1.1969728466553566
    lift_coefficient: 1.0504172363903612
    aero_power_W: 0.1046983890284212
    damping_power_W: 0.0042465443312803665
    input_power_W: 0.1089451854809454
    rotation_amplitude_deg: 68.63789476502627
    alpha_midstroke_deg: 25.062117295551726
    flip_phase_deg: -42.2464450911047
    flip_duration: 0.21450000000000002
    floquet_multipliers:
    - [0.49857188822234877, 0.1998788857624895]
    - [0.49857188822234877, -0.1998788857624895]
    - [0.2713284325101823, 0.0]
    - [0.00010695180250512165, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.3142027131926214e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.49857188822234877, 0.1998788857624895]
  - [0.49857188822234877, -0.1998788857624895]
  - [0.2713284325101823, 0.0]
  - [0.00010695180250512165, 0.0]
  arclength: 0.6175520000000001
  newton_iterations: 2
- parameter: 18.910539275425993
  piece: 2
  frequency_hz: 18.9105392754
  initial_state: [-0.5306160054299949, 0.7149942178793207, 27.225818403178614, -152.3815789956849]
  metrics:
    stroke_amplitude_deg: 32.54629506832251
    mean_lift_N: 0.02083385361884582
    mean_lift_gf: 2.1244618313945964
    mean_drag_N: 0.017292368180358387
    lift_to_drag: 1.204800487796116
    lift_coefficient: 1.043449023267106
    aero_power_W: 0.10603249882242975
    damping_power_W: 0.0042835484250762865
    input_power_W: 0.11031630269892467
    rotation_amplitude_deg: 68.66215413444539
    alpha_midstroke_deg: 24.99473199214241
    flip_phase_deg: -42.42748875986086
    flip_duration: 0.21125
    floquet_multipliers:
    - [0.4902303506737753, 0.24029556115936118]
    - [0.4902303506737753, -0.24029556115936118]
    - [0.060205897066868005, 0.0]
    - [0.0004441081741575416, 0.0]
    stable: true
    periodicity_residual: 8.59879176527051e-06
  verification: {status: verified, energy_balance_error: 2.3156270867021565e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.4904641333013894, 0.24042856275588348]
  - [0.4904641333013894, -0.24042856275588348]
  - [0.060135098493637615, 0.0]
  - [0.00042966573549275917, 0.0]
  arclength: 0.6262048000000001
  newton_iterations: 2
- parameter: 18.907842013581398
  piece: 2
  frequency_hz: 18.9078420136
  initial_state: [-0.5316613000007198, 0.7152027968694141, 27.314191024839786, -152.9440534375592]
  metrics:
    stroke_amplitude_deg: 32.614936746694006
    mean_lift_N: 0.020897864926004393
    mean_lift_gf: 2.130989168166947
    mean_drag_N: 0.017327409203075943
    lift_to_drag: 1.206058256089123
    lift_coefficient: 1.042551405355288
    aero_power_W: 0.10641850086386398
    damping_power_W: 0.0042972599931711845
    input_power_W: 0.11071601680458268
    rotation_amplitude_deg: 68.66994418804742
    alpha_midstroke_deg: 24.944703588709014
    flip_phase_deg: -42.38594277873995
    flip_duration: 0.21025
    floquet_multipliers:
    - [0.7315352191818478, 0.8289481798652987]
    - [0.7315352191818478, -0.8289481798652987]
    - [0.19579751495169956, 0.0]
    - [3.256839222219332e-05, 0.0]
    stable: false
    periodicity_residual: 6.862637569322904e-05
  verification: {status: verified, energy_balance_error: 2.311748154437184e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [0.7404462412738049, 0.8383213216685799]
  - [0.7404462412738049, -0.8383213216685799]
  - [0.19737787126375197, 0.0]
  - [3.138142080193874e-05, 0.0]
  arclength: 0.6296659200000001
  newton_iterations: 3
- parameter: 18.907236300790764
  piece: 2
  frequency_hz: 18.9072363008
  initial_state: [-0.5292955838922815, 0.700547254280819, 27.248118653626186, -155.3582961215385]
  metrics:
    stroke_amplitude_deg: 32.473191491153166
    mean_lift_N: 0.020913020225590002
    mean_lift_gf: 2.1325345786369456
    mean_drag_N: 0.01748083442905646
    lift_to_drag: 1.1963399293359016
    lift_coefficient: 1.0525028428600676
    aero_power_W: 0.10560226311819797
    damping_power_W: 0.00428942027722232
    input_power_W: 0.10989193503206654
    rotation_amplitude_deg: 68.66164755270256
    alpha_midstroke_deg: 24.993122201112566
    flip_phase_deg: -41.80245549896307
    flip_duration: 0.21050000000000002
    floquet_multipliers:
    - [48.25340756529064, 0.0]
    - [0.9733018675470096, 0.0]
    - [0.3096324890172822, 0.0]
    - [5.253049377297286e-07, 0.0]
    stable: false
    periodicity_residual: 0.0017710206795378215
  verification: {status: verified, energy_balance_error: 2.2898554491680674e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [49.13823423950852, 0.0]
  - [0.9794614354004417, 0.0]
  - [0.3098182121655906, 0.0]
  - [4.7309457476109466e-07, 0.0]
  arclength: 0.6341653760000001
  newton_iterations: 4
- parameter: 18.90735455614596
  piece: 2
  frequency_hz: 18.9073545561
  initial_state: [-0.5279705834113291, 0.6932763111503881, 27.205520698886364, -156.42296823129908]
  metrics:
    stroke_amplitude_deg: 32.39346003388713
    mean_lift_N: 0.020909958867162827
    mean_lift_gf: 2.1322224069547526
    mean_drag_N: 0.017548463288921182
    lift_to_drag: 1.1915549825017355
    lift_coefficient: 1.0575223039417136
    aero_power_W: 0.10515667643825684
    damping_power_W: 0.00428316762554595
    input_power_W: 0.10944009360569706
    rotation_amplitude_deg: 68.65542771827289
    alpha_midstroke_deg: 24.890430838964615
    flip_phase_deg: -41.52726446706267
    flip_duration: 0.21100000000000002
    floquet_multipliers:
    - [55.8596297097897, 0.0]
    - [0.9752022166697834, 0.0]
    - [0.3137032101836554, 0.0]
    - [3.930135172180008e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.280168867316266e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [55.8596297097897, 0.0]
  - [0.9752022166697834, 0.0]
  - [0.3137032101836554, 0.0]
  - [3.930135172180008e-07, 0.0]
  arclength: 0.6370900224000001
  newton_iterations: 4
- parameter: 18.90754652318104
  piece: 2
  frequency_hz: 18.9075465232
  initial_state: [-0.5262450593901619, 0.6837282020185369, 27.152237175986503, -157.78947877868657]
  metrics:
    stroke_amplitude_deg: 32.29005379940272
    mean_lift_N: 0.020905252201536953
    mean_lift_gf: 2.131742460629976
    mean_drag_N: 0.017635129120487165
    lift_to_drag: 1.185432329908535
    lift_coefficient: 1.064045231666632
    aero_power_W: 0.10458574969092581
    damping_power_W: 0.004274786940196771
    input_power_W: 0.10886078356992387
    rotation_amplitude_deg: 68.64913144363598
    alpha_midstroke_deg: 25.004547631033944
    flip_phase_deg: -41.17073663889053
    flip_duration: 0.21175000000000002
    floquet_multipliers:
    - [53.88626446387512, 0.0]
    - [0.9736974036288535, 0.0]
    - [0.31779805216471063, 0.0]
    - [3.842149996188198e-07, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.2683908125327963e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [53.88626446387512, 0.0]
  - [0.9736974036288535, 0.0]
  - [0.31779805216471063, 0.0]
  - [3.842149996188198e-07, 0.0]
  arclength: 0.6408920627200001
  newton_iterations: 2
- parameter: 18.907801161702093
  piece: 2
  frequency_hz: 18.9078011617
  initial_state: [-0.5235109153127213, 0.6682272817207969, 27.07646268974112, -159.95051564398455]
  metrics:
    stroke_amplitude_deg: 32.12755584174359
    mean_lift_N: 0.020899211031343144
    mean_lift_gf: 2.131126432710777
    mean_drag_N: 0.01777217415962411
    lift_to_drag: 1.1759512844986193
    lift_coefficient: 1.074496574224984
    aero_power_W: 0.10370970096529086
    damping_power_W: 0.004261236954164243
    input_power_W: 0.10797118080660877
    rotation_amplitude_deg: 68.63762864242497
    alpha_midstroke_deg: 24.93435174434608
    flip_phase_deg: -40.60259983467483
    flip_duration: 0.2125
    floquet_multipliers:
    - [44.07142983876314, 0.0]
    - [0.9776923683764784, 0.0]
    - [0.3224378873329897, 0.0]
    - [5.356473369015648e-07, 0.0]
    stable: false
    periodicity_residual: 9.663495510937779e-05
  verification: {status: verified, energy_balance_error: 2.2495554077039375e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [44.20063437796939, 0.0]
  - [0.9751212061343177, 0.0]
  - [0.32225210878899924, 0.0]
  - [7.169687287414355e-07, 0.0]
  arclength: 0.6469753272320001
  newton_iterations: 2
- parameter: 18.907939097683702
  piece: 2
  frequency_hz: 18.9079390977
  initial_state: [-0.5192516683701298, 0.6428890704332506, 26.982687468232832, -163.35616342195664]
  metrics:
    stroke_amplitude_deg: 31.87790682419158
    mean_lift_N: 0.0208958035139458
    mean_lift_gf: 2.13077896263717
    mean_drag_N: 0.01798791287216168
    lift_to_drag: 1.1616580346174796
    lift_coefficient: 1.0911982572421761
    aero_power_W: 0.10241731593614546
    damping_power_W: 0.004239609010784842
    input_power_W: 0.10665715579863216
    rotation_amplitude_deg: 68.62066530683252
    alpha_midstroke_deg: 24.802788335838002
    flip_phase_deg: -39.70041236177578
    flip_duration: 0.21400000000000002
    floquet_multipliers:
    - [28.952366383620646, 0.0]
    - [1.0036257280079321, 0.0]
    - [0.3284915966683566, 0.0]
    - [7.714601875782245e-07, 0.0]
    stable: false
    periodicity_residual: 0.0005012544505676299
  verification: {status: verified, energy_balance_error: 2.1644276948121046e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [28.998658321887905, 0.0]
  - [1.0032251175807718, 0.0]
  - [0.3284805984233814, 0.0]
  - [6.96547693625876e-07, 0.0]
  arclength: 0.6567085504512001
  newton_iterations: 2
- parameter: 18.907342107527377
  piece: 2
  frequency_hz: 18.9073421075
  initial_state: [-0.5128171447639964, 0.6012764975676193, 26.902623458170268, -168.64934426045463]
  metrics:
    stroke_amplitude_deg: 31.510260667451483
    mean_lift_N: 0.020911338860693966
    mean_lift_gf: 2.1323631271325034
    mean_drag_N: 0.018324965845496782
    lift_to_drag: 1.141139308908058
    lift_coefficient: 1.1177108180262332
    aero_power_W: 0.10064375162413054
    damping_power_W: 0.004205446573050798
    input_power_W: 0.10484942471481992
    rotation_amplitude_deg: 68.59471791461829
    alpha_midstroke_deg: 24.76396001196533
    flip_phase_deg: -38.281485261106226
    flip_duration: 0.217
    floquet_multipliers:
    - [14.52841681759852, 0.0]
    - [1.0823155472205406, 0.0]
    - [0.33506794493310504, 0.0]
    - [1.2990713362428958e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 2.160408978858487e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [14.52841681759852, 0.0]
  - [1.0823155472205406, 0.0]
  - [0.33506794493310504, 0.0]
  - [1.2990713362428958e-06, 0.0]
  arclength: 0.6722817076019202
  newton_iterations: 3
- parameter: 18.9047997412082
  piece: 2
  frequency_hz: 18.9047997412
  initial_state: [-0.5053359942458798, 0.5461263941935778, 26.923191968508352, -175.1653254151401]
  metrics:
    stroke_amplitude_deg: 31.100181837154896
    mean_lift_N: 0.02097877423577135
    mean_lift_gf: 2.139239621661969
    mean_drag_N: 0.018746357994199287
    lift_to_drag: 1.119085330721991
    lift_coefficient: 1.1513905520180623
    aero_power_W: 0.09888835425119949
    damping_power_W: 0.004162042482508434
    input_power_W: 0.10305551978609691
    rotation_amplitude_deg: 68.56566230945036
    alpha_midstroke_deg: 24.83112005996293
    flip_phase_deg: -36.50792150238144
    flip_duration: 0.221
    floquet_multipliers:
    - [5.936023923445391, 0.0]
    - [1.281152953215279, 0.0]
    - [0.34026334761544985, 0.0]
    - [2.773152336424542e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.9711576824009136e-05, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [5.936023923445391, 0.0]
  - [1.281152953215279, 0.0]
  - [0.34026334761544985, 0.0]
  - [2.773152336424542e-06, 0.0]
  arclength: 0.6925268118978563
  newton_iterations: 5
- parameter: 18.897496613555404
  piece: 2
  frequency_hz: 18.8974966136
  initial_state: [-0.49676701806230583, 0.46823144008588086, 27.170543560411417, -183.55666673979906]
  metrics:
    stroke_amplitude_deg: 30.666175503254717
    mean_lift_N: 0.021179696760682095
    mean_lift_gf: 2.159728017282364
    mean_drag_N: 0.019323735307884154
    lift_to_drag: 1.0960456880218548
    lift_coefficient: 1.1964774639867781
    aero_power_W: 0.097478371639443
    damping_power_W: 0.004103193437792919
    input_power_W: 0.10158173922632907
    rotation_amplitude_deg: 68.53410509242507
    alpha_midstroke_deg: 24.665918734033607
    flip_phase_deg: -34.178626320352194
    flip_duration: 0.22725
    floquet_multipliers:
    - [1.3560576606800017, 1.0620665917092862]
    - [1.3560576606800017, -1.0620665917092862]
    - [0.3399139168864918, 0.0]
    - [5.878059033025688e-06, 0.0]
    stable: false
    periodicity_residual: 0.0006896829422287301
  verification: {status: verified, energy_balance_error: 1.7143740053248127e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.3487569295487454, 1.0765214685991336]
  - [1.3487569295487454, -1.0765214685991336]
  - [0.3394715118431152, 0.0]
  - [6.1810728038140145e-06, 0.0]
  arclength: 0.7188454474825731
  newton_iterations: 5
- parameter: 18.88146713483214
  piece: 2
  frequency_hz: 18.8814671348
  initial_state: [-0.48962877213576117, 0.3721784336082017, 27.812775744163513, -192.89570116310486]
  metrics:
    stroke_amplitude_deg: 30.375822819149352
    mean_lift_N: 0.021649138331408864
    mean_lift_gf: 2.2075977353539553
    mean_drag_N: 0.02004943920266943
    lift_to_drag: 1.0797877243632055
    lift_coefficient: 1.2486065556393615
    aero_power_W: 0.09740503158041346
    damping_power_W: 0.004032184060396184
    input_power_W: 0.10143748368718168
    rotation_amplitude_deg: 68.50942376692859
    alpha_midstroke_deg: 24.51687745423521
    flip_phase_deg: -31.543595133465363
    flip_duration: 0.23625000000000002
    floquet_multipliers:
    - [0.472526144734426, 0.8560915333737126]
    - [0.472526144734426, -0.8560915333737126]
    - [0.32134055813561674, 0.0]
    - [1.5853233025768687e-05, 0.0]
    stable: true
    periodicity_residual: 0.00026028124675012956
  verification: {status: verified, energy_balance_error: 2.6424785227094967e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.47036231090790126, 0.8589199543032902]
  - [0.47036231090790126, -0.8589199543032902]
  - [0.32090576003860755, 0.0]
  - [1.6452204032430285e-05, 0.0]
  arclength: 0.7530596737427049
  newton_iterations: 3
- parameter: 18.85299907773793
  piece: 2
  frequency_hz: 18.8529990777
  initial_state: [-0.4877359267377224, 0.2756267465124919, 28.98722294241157, -201.81083300580045]
  metrics:
    stroke_amplitude_deg: 30.462316562823347
    mean_lift_N: 0.022537894956814762
    mean_lift_gf: 2.29822568938575
    mean_drag_N: 0.020908629829843758
    lift_to_drag: 1.0779230939679025
    lift_coefficient: 1.296400455841562
    aero_power_W: 0.09989947791663698
    damping_power_W: 0.003966044260471535
    input_power_W: 0.10386596942206647
    rotation_amplitude_deg: 68.51033102816383
    alpha_midstroke_deg: 24.490981386919696
    flip_phase_deg: -29.14940314826956
    flip_duration: 0.24875
    floquet_multipliers:
    - [0.27179018078332556, 0.4231685802141175]
    - [0.27179018078332556, -0.4231685802141175]
    - [0.24880880719683068, 0.0]
    - [6.130525660928248e-05, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 4.305981645825953e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.27179018078332556, 0.4231685802141175]
  - [0.27179018078332556, -0.4231685802141175]
  - [0.24880880719683068, 0.0]
  - [6.130525660928248e-05, 0.0]
  arclength: 0.7975381678808763
  newton_iterations: 3
- parameter: 18.810628137273834
  piece: 2
  frequency_hz: 18.8106281373
  initial_state: [-0.49449383426777294, 0.1989814885316553, 30.854276105510202, -210.04336738134344]
  metrics:
    stroke_amplitude_deg: 31.13507342769133
    mean_lift_N: 0.02399863955765125
    mean_lift_gf: 2.4471801846350436
    mean_drag_N: 0.021924317978011372
    lift_to_drag: 1.0946128213301907
    lift_coefficient: 1.3273724805474385
    aero_power_W: 0.10617790180896787
    damping_power_W: 0.003935786436610865
    input_power_W: 0.11011436400843849
    rotation_amplitude_deg: 68.55912582841106
    alpha_midstroke_deg: 24.30367329489628
    flip_phase_deg: -27.533263149188517
    flip_duration: 0.26475
    floquet_multipliers:
    - [0.3975043800619065, 0.15441968412759594]
    - [0.3975043800619065, -0.15441968412759594]
    - [0.006362934687906141, 0.0]
    - [0.002373166050108197, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 6.136918337971572e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.3975043800619065, 0.15441968412759594]
  - [0.3975043800619065, -0.15441968412759594]
  - [0.006362934687906141, 0.0]
  - [0.002373166050108197, 0.0]
  arclength: 0.8553602102604991
  newton_iterations: 3
- parameter: 18.756318482518356
  piece: 2
  frequency_hz: 18.7563184825
  initial_state: [-0.5143808558318046, 0.16058876442437042, 33.896063650231724, -218.93480973750104]
  metrics:
    stroke_amplitude_deg: 32.70598971052682
    mean_lift_N: 0.026371165342568004
    mean_lift_gf: 2.6891104854938233
    mean_drag_N: 0.023217167657502626
    lift_to_drag: 1.1358476508242883
    lift_coefficient: 1.3295115188311029
    aero_power_W: 0.11871787204312943
    damping_power_W: 0.003999070157047805
    input_power_W: 0.12271788296083026
    rotation_amplitude_deg: 68.69494009005328
    alpha_midstroke_deg: 24.303766155693236
    flip_phase_deg: -27.201472994236934
    flip_duration: 0.28475
    floquet_multipliers:
    - [0.6686669555288522, 0.0]
    - [0.3068258983643972, 0.0]
    - [0.03496156741530993, 0.0]
    - [0.00025361199116832243, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.666043695731845e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.6686669555288522, 0.0]
  - [0.3068258983643972, 0.0]
  - [0.03496156741530993, 0.0]
  - [0.00025361199116832243, 0.0]
  arclength: 0.9305288653540089
  newton_iterations: 3
- parameter: 18.708748387784333
  piece: 2
  frequency_hz: 18.7087483878
  initial_state: [-0.5615110178092195, 0.20215048665917637, 39.85649918215266, -231.07614951443404]
  metrics:
    stroke_amplitude_deg: 36.20431010202038
    mean_lift_N: 0.030855447318330342
    mean_lift_gf: 3.146379988918779
    mean_drag_N: 0.02509965659956421
    lift_to_drag: 1.2293175086254395
    lift_coefficient: 1.2759521772240228
    aero_power_W: 0.14695645844314909
    damping_power_W: 0.004338074118782049
    input_power_W: 0.1512958295768376
    rotation_amplitude_deg: 69.03709766003071
    alpha_midstroke_deg: 24.19852398891696
    flip_phase_deg: -29.348686155013187
    flip_duration: 0.31275000000000003
    floquet_multipliers:
    - [0.9535884399390715, 0.0]
    - [0.25037193486324205, 0.0]
    - [0.2238745613793392, 0.0]
    - [1.817281781820016e-05, 0.0]
    stable: true
    periodicity_residual: 0.00019303403627304264
  verification: {status: verified, energy_balance_error: 8.572707589440247e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.9509735588238261, 0.0]
  - [0.2508100740335716, 0.0]
  - [0.22409616264848825, 0.0]
  - [1.8740008863175483e-05, 0.0]
  arclength: 1.0282481169755715
  newton_iterations: 3
- parameter: 18.75810993265523
  piece: 2
  frequency_hz: 18.7581099327
  initial_state: [-0.645211556643512, 0.3789019559156697, 50.74131985147253, -241.96671956195163]
  metrics:
    stroke_amplitude_deg: 42.492171647791395
    mean_lift_N: 0.03812518953747669
    mean_lift_gf: 3.887687389422146
    mean_drag_N: 0.02697270171700633
    lift_to_drag: 1.4134731454594591
    lift_coefficient: 1.1384883078850323
    aero_power_W: 0.20650585341049765
    damping_power_W: 0.0052446788807727
    input_power_W: 0.21175231043193624
    rotation_amplitude_deg: 69.70603855543315
    alpha_midstroke_deg: 24.42439287048257
    flip_phase_deg: -35.10215416163426
    flip_duration: 0.201
    floquet_multipliers:
    - [1.2061092342601263, 0.0]
    - [0.5827517102841234, 0.0]
    - [0.16739574490080056, 0.0]
    - [3.24110753383287e-06, 0.0]
    stable: false
    periodicity_residual: 0.00013133299973215997
  verification: {status: verified, energy_balance_error: 8.397266892891955e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.2074348929600747, 0.0]
  - [0.5817028450749215, 0.0]
  - [0.167450182660516, 0.0]
  - [3.3919551939247803e-06, 0.0]
  arclength: 1.1552831440836029
  newton_iterations: 3
- parameter: 18.77137319301704
  piece: 2
  frequency_hz: 18.771373193
  initial_state: [-0.6549947486974406, 0.40122573826349883, 52.18610689075159, -242.8627377198521]
  metrics:
    stroke_amplitude_deg: 43.26391396108327
    mean_lift_N: 0.038965095962344515
    mean_lift_gf: 3.973334009304351
    mean_drag_N: 0.02710706459909587
    lift_to_drag: 1.4374516952914245
    lift_coefficient: 1.120842579324862
    aero_power_W: 0.21490356114586456
    damping_power_W: 0.005371390286134548
    input_power_W: 0.22027678254422695
    rotation_amplitude_deg: 69.7918830565952
    alpha_midstroke_deg: 24.56531664076264
    flip_phase_deg: -35.801906191743456
    flip_duration: 0.18912500000000002
    floquet_multipliers:
    - [1.2220969960418122, 0.0]
    - [0.472173041963861, 0.0]
    - [0.16437716485118953, 0.0]
    - [3.6999796359698617e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.312779071334477e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.2220969960418122, 0.0]
  - [0.472173041963861, 0.0]
  - [0.16437716485118953, 0.0]
  - [3.6999796359698617e-06, 0.0]
  arclength: 1.175926335988658
  newton_iterations: 3
- parameter: 18.775666572176075
  piece: 2
  frequency_hz: 18.7756665722
  initial_state: [-0.6581056795860535, 0.4066755993172142, 52.674683993580025, -243.4761512016111]
  metrics:
    stroke_amplitude_deg: 43.514684747156295
    mean_lift_N: 0.039250945725659764
    mean_lift_gf: 4.002482573117198
    mean_drag_N: 0.02716732925451457
    lift_to_drag: 1.4447848501389655
    lift_coefficient: 1.1155788831706888
    aero_power_W: 0.2176748691712599
    damping_power_W: 0.005413799405948401
    input_power_W: 0.22309051408416164
    rotation_amplitude_deg: 69.81934370270217
    alpha_midstroke_deg: 24.48600758487186
    flip_phase_deg: -35.98421281012598
    flip_duration: 0.18600000000000003
    floquet_multipliers:
    - [1.195380923715721, 0.0]
    - [0.17615035382909405, 0.0]
    - [0.07855282707446408, 0.0]
    - [1.9733519511122434e-05, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.272458203462895e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.195380923715721, 0.0]
  - [0.17615035382909405, 0.0]
  - [0.07855282707446408, 0.0]
  - [1.9733519511122434e-05, 0.0]
  arclength: 1.182635373357801
  newton_iterations: 3
- parameter: 18.776184419075822
  piece: 2
  frequency_hz: 18.7761844191
  initial_state: [-0.658583207206625, 0.4064339960708929, 52.760639626431484, -243.79227498906553]
  metrics:
    stroke_amplitude_deg: 43.55464730028082
    mean_lift_N: 0.039307494637485396
    mean_lift_gf: 4.008248957338683
    mean_drag_N: 0.02719131201560625
    lift_to_drag: 1.4455902170121526
    lift_coefficient: 1.115075433996587
    aero_power_W: 0.218106658705973
    damping_power_W: 0.005421064286174003
    input_power_W: 0.22352956877828392
    rotation_amplitude_deg: 69.82301620476349
    alpha_midstroke_deg: 24.39335434490659
    flip_phase_deg: -35.982876585664975
    flip_duration: 0.18550000000000003
    floquet_multipliers:
    - [1.1026339923936963, 0.0]
    - [0.2748889989098664, 0.0]
    - [0.030308627485782325, 0.0]
    - [3.434665761267734e-05, 0.0]
    stable: false
    periodicity_residual: 6.883658325293087e-05
  verification: {status: verified, energy_balance_error: 8.257458496412336e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.0971796377554017, 0.0]
  - [0.2788479301349851, 0.0]
  - [0.031900980195952784, 0.0]
  - [3.213241177141322e-05, 0.0]
  arclength: 1.1837255919302867
  newton_iterations: 3
- parameter: 18.773737450632964
  piece: 2
  frequency_hz: 18.7737374506
  initial_state: [-0.6577553468928342, 0.3963273241220396, 52.716893970672814, -245.39574015075462]
  metrics:
    stroke_amplitude_deg: 43.4995170619847
    mean_lift_N: 0.03933376860068067
    mean_lift_gf: 4.010928155963624
    mean_drag_N: 0.027293995666849986
    lift_to_drag: 1.4411143418057193
    lift_coefficient: 1.118942523863621
    aero_power_W: 0.217402938230715
    damping_power_W: 0.005415368785450842
    input_power_W: 0.22282013367294673
    rotation_amplitude_deg: 69.81789852291777
    alpha_midstroke_deg: 24.483751749327503
    flip_phase_deg: -35.701109491240466
    flip_duration: 0.18550000000000003
    floquet_multipliers:
    - [24.03953467130521, 0.0]
    - [1.3932746004073773, 0.0]
    - [0.1393830904013822, 0.0]
    - [6.670942068716533e-08, 0.0]
    stable: false
    periodicity_residual: 0.002823972571171136
  verification: {status: verified, energy_balance_error: 8.197898236504763e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [22.11311119999731, 0.0]
  - [1.3919282085440976, 0.0]
  - [0.139199166872812, 0.0]
  - [1.5489704832591348e-07, 0.0]
  arclength: 1.1851428760745182
  newton_iterations: 3
- parameter: 18.77042811154983
  piece: 2
  frequency_hz: 18.7704281115
  initial_state: [-0.6543296581010617, 0.39980215317851603, 52.08542799555092, -242.78482751589846]
  metrics:
    stroke_amplitude_deg: 43.21095059987592
    mean_lift_N: 0.0389071323119724
    mean_lift_gf: 3.9674233618995682
    mean_drag_N: 0.027097352367794602
    lift_to_drag: 1.4358278175624941
    lift_coefficient: 1.1220334287179254
    aero_power_W: 0.21432004504735594
    damping_power_W: 0.005362584109772501
    input_power_W: 0.21968445681090945
    rotation_amplitude_deg: 69.78610049923466
    alpha_midstroke_deg: 24.56261487987599
    flip_phase_deg: -35.756446139220024
    flip_duration: 0.18975
    floquet_multipliers:
    - [1.2193174539991942, 0.0]
    - [0.5000928079085393, 0.0]
    - [0.1641907313817329, 0.0]
    - [3.3705401710120794e-06, 0.0]
    stable: false
    periodicity_residual: 0.0001767185939110173
  verification: {status: verified, energy_balance_error: 8.319449666771889e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.2221284081562902, 0.0]
  - [0.49778712241971207, 0.0]
  - [0.1643219255731155, 0.0]
  - [3.5524008131150973e-06, 0.0]
  arclength: 1.186985345462019
  newton_iterations: 4
- parameter: 18.765370309983307
  piece: 2
  frequency_hz: 18.76537031
  initial_state: [-0.6540276338503455, 0.3688438042725814, 52.35992654314967, -248.79490590102313]
  metrics:
    stroke_amplitude_deg: 43.233046374599056
    mean_lift_N: 0.039240393778968735
    mean_lift_gf: 4.001406574005265
    mean_drag_N: 0.02750093916012433
    lift_to_drag: 1.4268746805515036
    lift_coefficient: 1.1310973174977856
    aero_power_W: 0.21429638995187275
    damping_power_W: 0.005377325656852629
    input_power_W: 0.21967548397538428
    rotation_amplitude_deg: 69.78758418963493
    alpha_midstroke_deg: 24.430446271621406
    flip_phase_deg: -34.93300954967297
    flip_duration: 0.187
    floquet_multipliers:
    - [33.078701994937255, 0.0]
    - [1.4090756500739738, 0.0]
    - [0.14231573392444818, 0.0]
    - [4.6877881364089486e-08, 0.0]
    stable: false
    periodicity_residual: 0.0007818141660911523
  verification: {status: verified, energy_balance_error: 8.04990446314858e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [33.13534860942945, 0.0]
  - [1.4101999588097602, 0.0]
  - [0.1422864636147537, 0.0]
  - [3.016031376677626e-08, 0.0]
  arclength: 1.1893805556657702
  newton_iterations: 9
- parameter: 18.760765513372917
  piece: 2
  frequency_hz: 18.7607655134
  initial_state: [-0.6472543558436974, 0.3837086970115128, 51.03706955814265, -242.12995500864793]
  metrics:
    stroke_amplitude_deg: 42.6519966592726
    mean_lift_N: 0.03829936521900646
    mean_lift_gf: 3.9054483660583847
    mean_drag_N: 0.02700083241539683
    lift_to_drag: 1.4184512769749575
    lift_coefficient: 1.1348130029442414
    aero_power_W: 0.2082244351088438
    damping_power_W: 0.005270672521663723
    input_power_W: 0.21349689694911553
    rotation_amplitude_deg: 69.72410311879453
    alpha_midstroke_deg: 24.464557301337795
    flip_phase_deg: -35.2505432808461
    flip_duration: 0.198
    floquet_multipliers:
    - [1.2097452258059294, 0.0]
    - [0.5803926778326476, 0.0]
    - [0.16646874963698713, 0.0]
    - [3.176671192616472e-06, 0.0]
    stable: false
    periodicity_residual: 0.00016925261061697332
  verification: {status: verified, energy_balance_error: 8.381005220992304e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.2121674320572482, 0.0]
  - [0.5784563326565265, 0.0]
  - [0.16654499311279441, 0.0]
  - [3.337899165380877e-06, 0.0]
  arclength: 1.190817681788021
  newton_iterations: 4
- parameter: 18.760170301063596
  piece: 2
  frequency_hz: 18.7601703011
  initial_state: [-0.6468074503003179, 0.38266684053106953, 50.97227219237468, -242.09319490865192]
  metrics:
    stroke_amplitude_deg: 42.6169733491621
    mean_lift_N: 0.0382613164823982
    mean_lift_gf: 3.901568474698108
    mean_drag_N: 0.026994738876877835
    lift_to_drag: 1.417361977713764
    lift_coefficient: 1.135621801018456
    aero_power_W: 0.20784745457271045
    damping_power_W: 0.005264971105697185
    input_power_W: 0.21311421254316712
    rotation_amplitude_deg: 69.72012294116732
    alpha_midstroke_deg: 24.456255006018683
    flip_phase_deg: -35.21806152532475
    flip_duration: 0.19862500000000002
    floquet_multipliers:
    - [1.21125958323961, 0.0]
    - [0.5795148799492229, 0.0]
    - [0.1667418908548013, 0.0]
    - [3.341029994941605e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.384540562369043e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.21125958323961, 0.0]
  - [0.5795148799492229, 0.0]
  - [0.1667418908548013, 0.0]
  - [3.341029994941605e-06, 0.0]
  arclength: 1.1917518137674838
  newton_iterations: 3
- parameter: 18.759401854493262
  piece: 2
  frequency_hz: 18.7594018545
  initial_state: [-0.6462236543535164, 0.3812981965205777, 50.887771965769446, -242.04620726193374]
  metrics:
    stroke_amplitude_deg: 42.57128603327758
    mean_lift_N: 0.03821159088017134
    mean_lift_gf: 3.896497874419026
    mean_drag_N: 0.02698672989096821
    lift_to_drag: 1.4159400206899397
    lift_coefficient: 1.1366746565699526
    aero_power_W: 0.20735607746495796
    damping_power_W: 0.005257539059766525
    input_power_W: 0.21261540019016448
    rotation_amplitude_deg: 69.71487343047674
    alpha_midstroke_deg: 24.444949037681756
    flip_phase_deg: -35.17562970048332
    flip_duration: 0.199375
    floquet_multipliers:
    - [1.2070478284230897, 0.0]
    - [0.5832408023481357, 0.0]
    - [0.16681285124057718, 0.0]
    - [3.220704725318132e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.389163900620446e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.2070478284230897, 0.0]
  - [0.5832408023481357, 0.0]
  - [0.16681285124057718, 0.0]
  - [3.220704725318132e-06, 0.0]
  arclength: 1.1929661853407856
  newton_iterations: 2
- parameter: 18.758197095124924
  piece: 2
  frequency_hz: 18.7581970951
  initial_state: [-0.6452787101829999, 0.37905983229849505, 50.750988171685954, -241.9720760477635]
  metrics:
    stroke_amplitude_deg: 42.497417322585996
    mean_lift_N: 0.03813090478283715
    mean_lift_gf: 3.888270182257667
    mean_drag_N: 0.02697363284020746
    lift_to_drag: 1.4136362353831118
    lift_coefficient: 1.138367312691612
    aero_power_W: 0.20656202654222222
    damping_power_W: 0.0052455297602717384
    input_power_W: 0.2118093348119413
    rotation_amplitude_deg: 69.70658343582681
    alpha_midstroke_deg: 24.425726532080887
    flip_phase_deg: -35.10704046513838
    flip_duration: 0.20087500000000003
    floquet_multipliers:
    - [1.2069514669717494, 0.0]
    - [0.5820081572616821, 0.0]
    - [0.16740814948017063, 0.0]
    - [3.3833830073309675e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.396747239337334e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.2069514669717494, 0.0]
  - [0.5820081572616821, 0.0]
  - [0.16740814948017063, 0.0]
  - [3.3833830073309675e-06, 0.0]
  arclength: 1.1949091798580684
  newton_iterations: 2
- parameter: 18.756244978325732
  piece: 2
  frequency_hz: 18.7562449783
  initial_state: [-0.6437753813287869, 0.3755374370222581, 50.535297066416724, -241.85074036902142]
  metrics:
    stroke_amplitude_deg: 42.38008288295932
    mean_lift_N: 0.038003072145303914
    mean_lift_gf: 3.87523488095363
    mean_drag_N: 0.026952659731340683
    lift_to_drag: 1.409993393012481
    lift_coefficient: 1.14107944143302
    aero_power_W: 0.20530943700028417
    damping_power_W: 0.00522653782283974
    input_power_W: 0.21053774504778752
    rotation_amplitude_deg: 69.69435325538275
    alpha_midstroke_deg: 24.396314090378326
    flip_phase_deg: -34.99748465884455
    flip_duration: 0.20350000000000004
    floquet_multipliers:
    - [1.2064894294864001, 0.0]
    - [0.5803952031925691, 0.0]
    - [0.16815448131351324, 0.0]
    - [3.48052439783571e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.408110684418407e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.2064894294864001, 0.0]
  - [0.5803952031925691, 0.0]
  - [0.16815448131351324, 0.0]
  - [3.48052439783571e-06, 0.0]
  arclength: 1.198017971085721
  newton_iterations: 2
- parameter: 18.753170494991167
  piece: 2
  frequency_hz: 18.753170495
  initial_state: [-0.6413468705599618, 0.3698454343339133, 50.18909767487291, -241.6522044191518]
  metrics:
    stroke_amplitude_deg: 42.19106463223878
    mean_lift_N: 0.03779657419969322
    mean_lift_gf: 3.854177950645044
    mean_drag_N: 0.02691809732659382
    lift_to_drag: 1.4041324593306963
    lift_coefficient: 1.145446043631697
    aero_power_W: 0.20330379032716323
    damping_power_W: 0.0051960614170925455
    input_power_W: 0.20850160855488314
    rotation_amplitude_deg: 69.6742098225431
    alpha_midstroke_deg: 24.349071836269122
    flip_phase_deg: -34.82032689978569
    flip_duration: 0.208875
    floquet_multipliers:
    - [1.201647062848279, 0.0]
    - [0.5779032533903667, 0.0]
    - [0.16934276503404846, 0.0]
    - [3.583161204164309e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.425885246402183e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.201647062848279, 0.0]
  - [0.5779032533903667, 0.0]
  - [0.16934276503404846, 0.0]
  - [3.583161204164309e-06, 0.0]
  arclength: 1.2029920370499654
  newton_iterations: 2
- parameter: 18.74836744655012
  piece: 2
  frequency_hz: 18.7483674466
  initial_state: [-0.6374081662920354, 0.3606406329015529, 49.633520825498515, -241.32110652788785]
  metrics:
    stroke_amplitude_deg: 41.88560755230811
    mean_lift_N: 0.03746133627759224
    mean_lift_gf: 3.8199931962079035
    mean_drag_N: 0.026859865674661094
    lift_to_drag: 1.3946955927233955
    lift_coefficient: 1.1524956221129314
    aero_power_W: 0.20009605867159894
    damping_power_W: 0.005147158993502148
    input_power_W: 0.2052449525620609
    rotation_amplitude_deg: 69.6406609262586
    alpha_midstroke_deg: 24.497500796521997
    flip_phase_deg: -34.53283954370592
    flip_duration: 0.34175
    floquet_multipliers:
    - [1.1921279236719764, 0.0]
    - [0.571381540131891, 0.0]
    - [0.17117162637699904, 0.0]
    - [3.755823740687079e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.452811814198916e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.1921279236719764, 0.0]
  - [0.571381540131891, 0.0]
  - [0.17117162637699904, 0.0]
  - [3.755823740687079e-06, 0.0]
  arclength: 1.2109505425927563
  newton_iterations: 2
- parameter: 18.741038076201914
  piece: 2
  frequency_hz: 18.7410380762
  initial_state: [-0.6309488887269288, 0.3455671244764026, 48.737422276326114, -240.75639849776204]
  metrics:
    stroke_amplitude_deg: 41.3880884656283
    mean_lift_N: 0.03691057049267169
    mean_lift_gf: 3.763830716164204
    mean_drag_N: 0.0267579922928767
    lift_to_drag: 1.3794222708741017
    lift_coefficient: 1.1639258279098514
    aero_power_W: 0.19495570072599566
    damping_power_W: 0.005068427506881501
    input_power_W: 0.20002582715432787
    rotation_amplitude_deg: 69.58687468855165
    alpha_midstroke_deg: 24.372542449540678
    flip_phase_deg: -34.06296579477048
    flip_duration: 0.3395
    floquet_multipliers:
    - [1.178307454387313, 0.0]
    - [0.5523718413989732, 0.0]
    - [0.17459300908724282, 0.0]
    - [4.12811971274511e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.493510437528237e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.178307454387313, 0.0]
  - [0.5523718413989732, 0.0]
  - [0.17459300908724282, 0.0]
  - [4.12811971274511e-06, 0.0]
  arclength: 1.2236841514612216
  newton_iterations: 2
- parameter: 18.730342998827023
  piece: 2
  frequency_hz: 18.7303429988
  initial_state: [-0.6202253354814417, 0.3210027197315619, 47.28316529858498, -239.7034070753158]
  metrics:
    stroke_amplitude_deg: 40.5691031389316
    mean_lift_N: 0.03599088935670465
    mean_lift_gf: 3.670049339652649
    mean_drag_N: 0.026569766303747404
    lift_to_drag: 1.3545805764813403
    lift_coefficient: 1.1825591560502409
    aero_power_W: 0.1867162485033113
    damping_power_W: 0.004941506582347847
    input_power_W: 0.1916593936179486
    rotation_amplitude_deg: 69.4981428941312
    alpha_midstroke_deg: 24.41281841718457
    flip_phase_deg: -33.288733113383934
    flip_duration: 0.336125
    floquet_multipliers:
    - [1.1479202778924953, 0.0]
    - [0.5154881104233404, 0.0]
    - [0.18039585347256576, 0.0]
    - [4.5099149131033744e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.549188529214318e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.1479202778924953, 0.0]
  - [0.5154881104233404, 0.0]
  - [0.18039585347256576, 0.0]
  - [4.5099149131033744e-06, 0.0]
  arclength: 1.244057925650766
  newton_iterations: 2
- parameter: 18.716531288414238
  piece: 2
  frequency_hz: 18.7165312884
  initial_state: [-0.6020486100535775, 0.2805499268376966, 44.9111798435306, -237.6205158196455]
  metrics:
    stroke_amplitude_deg: 39.20183353358631
    mean_lift_N: 0.034423547469203494
    mean_lift_gf: 3.5102249462562134
    mean_drag_N: 0.02619655782100348
    lift_to_drag: 1.3140484984482925
    lift_coefficient: 1.2131226335162444
    aero_power_W: 0.17355601503560789
    damping_power_W: 0.0047379166684616315
    input_power_W: 0.1782954684427901
    rotation_amplitude_deg: 69.35148758160506
    alpha_midstroke_deg: 24.392317322948024
    flip_phase_deg: -32.005127342969416
    flip_duration: 0.32975
    floquet_multipliers:
    - [1.0942643428500007, 0.0]
    - [0.4374272343000507, 0.0]
    - [0.19153865698160946, 0.0]
    - [5.57719787802613e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 8.619056524539535e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.0942643428500007, 0.0]
  - [0.4374272343000507, 0.0]
  - [0.19153865698160946, 0.0]
  - [5.57719787802613e-06, 0.0]
  arclength: 1.2766559643540374
  newton_iterations: 3
- parameter: 18.707474485152304
  piece: 2
  frequency_hz: 18.7074744852
  initial_state: [-0.5769770197088744, 0.2294562909348181, 41.76395216517351, -233.92008925478393]
  metrics:
    stroke_amplitude_deg: 37.34315905348701
    mean_lift_N: 0.032233088969422674
    mean_lift_gf: 3.286860341648032
    mean_drag_N: 0.02556376962897812
    lift_to_drag: 1.2608895103202802
    lift_coefficient: 1.2530317228675165
    aero_power_W: 0.1567374697687236
    damping_power_W: 0.004481205159716968
    input_power_W: 0.16122006639244751
    rotation_amplitude_deg: 69.15482494280131
    alpha_midstroke_deg: 24.358744962637743
    flip_phase_deg: -30.3171355030268
    flip_duration: 0.31975000000000003
    floquet_multipliers:
    - [1.0172123890030826, 0.0]
    - [0.3224005956043575, 0.0]
    - [0.20969623983120028, 0.0]
    - [1.199251163618965e-05, 0.0]
    stable: false
    periodicity_residual: 0.0002043230980178201
  verification: {status: verified, energy_balance_error: 8.630836334950101e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [1.0203232878267268, 0.0]
  - [0.32116689032377804, 0.0]
  - [0.20968986514005378, 0.0]
  - [1.2680724698823264e-05, 0.0]
  arclength: 1.31903341466829
  newton_iterations: 3
- parameter: 18.71694371172318
  piece: 2
  frequency_hz: 18.7169437117
  initial_state: [-0.5449875589652915, 0.17838442875109803, 37.81792716229092, -227.49629733747346]
  metrics:
    stroke_amplitude_deg: 34.98749758127076
    mean_lift_N: 0.02934933214091543
    mean_lift_gf: 2.9927989824165673
    mean_drag_N: 0.024532992068732162
    lift_to_drag: 1.196320940335761
    lift_coefficient: 1.2984198993911387
    aero_power_W: 0.13687743469137706
    damping_power_W: 0.004200137998886503
    input_power_W: 0.14107876103684935
    rotation_amplitude_deg: 68.91343593670526
    alpha_midstroke_deg: 24.187241894015987
    flip_phase_deg: -28.41096455005922
    flip_duration: 0.3045
    floquet_multipliers:
    - [0.8737602260133651, 0.0]
    - [0.24312469315616564, 0.0]
    - [0.17333050678157466, 0.0]
    - [3.169108761335266e-05, 0.0]
    stable: true
    periodicity_residual: 0.00020927282920098997
  verification: {status: verified, energy_balance_error: 8.423284816641169e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.8748834380522876, 0.0]
  - [0.24309778481000419, 0.0]
  - [0.17309703226864773, 0.0]
  - [3.277218742651431e-05, 0.0]
  arclength: 1.3741241000768185
  newton_iterations: 3
- parameter: 18.757259595690574
  piece: 2
  frequency_hz: 18.7572595957
  initial_state: [-0.513899916729149, 0.16076760777253588, 33.83076810148326, -218.77086298071248]
  metrics:
    stroke_amplitude_deg: 32.66945252488542
    mean_lift_N: 0.02632074773877084
    mean_lift_gf: 2.683969320692677
    mean_drag_N: 0.02319237319072357
    lift_to_drag: 1.134888073864668
    lift_coefficient: 1.3298060449871045
    aero_power_W: 0.11843132271098653
    damping_power_W: 0.003996672947882693
    input_power_W: 0.12242893163063047
    rotation_amplitude_deg: 68.69118490636673
    alpha_midstroke_deg: 24.191421081795603
    flip_phase_deg: -27.19235093224782
    flip_duration: 0.28450000000000003
    floquet_multipliers:
    - [0.663998610555097, 0.0]
    - [0.3086744064337778, 0.0]
    - [0.03303204379723363, 0.0]
    - [0.00026876897619698177, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 7.645021064749773e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.663998610555097, 0.0]
  - [0.3086744064337778, 0.0]
  - [0.03303204379723363, 0.0]
  - [0.00026876897619698177, 0.0]
  arclength: 1.4457419911079055
  newton_iterations: 3
- parameter: 18.825531163672203
  piece: 2
  frequency_hz: 18.8255311637
  initial_state: [-0.4912133200955532, 0.2200565495122759, 30.16978889094789, -207.4557596475294]
  metrics:
    stroke_amplitude_deg: 30.84500710505041
    mean_lift_N: 0.023460818445371043
    mean_lift_gf: 2.3923376938476486
    mean_drag_N: 0.021580871934373105
    lift_to_drag: 1.087111703211752
    lift_coefficient: 1.3200534096487913
    aero_power_W: 0.10368204720459365
    damping_power_W: 0.0039389183002623
    input_power_W: 0.1076215652158042
    rotation_amplitude_deg: 68.53675729394851
    alpha_midstroke_deg: 24.31343937307386
    flip_phase_deg: -27.93347701051166
    flip_duration: 0.2595
    floquet_multipliers:
    - [0.35547274324288947, 0.20976558702077333]
    - [0.35547274324288947, -0.20976558702077333]
    - [0.06227715235895524, 0.0]
    - [0.0002890544980964293, 0.0]
    stable: true
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 5.572405001236888e-06, intervals: 600}
  startup: null
  stable: true
  collocation_multipliers:
  - [0.35547274324288947, 0.20976558702077333]
  - [0.35547274324288947, -0.20976558702077333]
  - [0.06227715235895524, 0.0]
  - [0.0002890544980964293, 0.0]
  arclength: 1.5388452494483187
  newton_iterations: 3
- parameter: 18.902508262338888
  piece: 2
  frequency_hz: 18.9025082623
  initial_state: [-0.5017085390343549, 0.5156453288044258, 26.99115376911209, -178.55330445459884]
  metrics:
    stroke_amplitude_deg: 30.910525939232276
    mean_lift_N: 0.021041097971168626
    mean_lift_gf: 2.145594874005764
    mean_drag_N: 0.0189753250799234
    lift_to_drag: 1.1088662714627688
    lift_coefficient: 1.1693090402722002
    aero_power_W: 0.09819896907456079
    damping_power_W: 0.004138843693377231
    input_power_W: 0.10233797685448755
    rotation_amplitude_deg: 68.5522415181415
    alpha_midstroke_deg: 24.797853882453083
    flip_phase_deg: -35.573530351906264
    flip_duration: 0.22325
    floquet_multipliers:
    - [3.4392613849934666, 0.0]
    - [1.5031705691605275, 0.0]
    - [0.34298273264691265, 0.0]
    - [3.4741151250603295e-06, 0.0]
    stable: false
    periodicity_residual: .nan
  verification: {status: unverified, energy_balance_error: 1.603378868475079e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [3.4392613849934666, 0.0]
  - [1.5031705691605275, 0.0]
  - [0.34298273264691265, 0.0]
  - [3.4741151250603295e-06, 0.0]
  arclength: 1.6598794852908558
  newton_iterations: 4
- parameter: 18.907881587179435
  piece: 2
  frequency_hz: 18.9078815872
  initial_state: [-0.517798821099175, 0.6338800056138205, 26.95814342249532, -164.53260756745678]
  metrics:
    stroke_amplitude_deg: 31.79396814010333
    mean_lift_N: 0.020897086066175016
    mean_lift_gf: 2.130909746567382
    mean_drag_N: 0.018063410032434533
    lift_to_drag: 1.1568738144487865
    lift_coefficient: 1.0970415724656366
    aero_power_W: 0.10199931208523898
    damping_power_W: 0.004232087011703815
    input_power_W: 0.10623168372060875
    rotation_amplitude_deg: 68.6147532957563
    alpha_midstroke_deg: 24.784817639164384
    flip_phase_deg: -39.38676645414162
    flip_duration: 0.21475
    floquet_multipliers:
    - [24.9165953774798, 0.0]
    - [0.330378791764165, 0.0]
    - [8.760150750288763e-07, 0.0]
    - [1.0145210772188888, 0.0]
    stable: false
    periodicity_residual: 0.0005999491253937311
  verification: {status: verified, energy_balance_error: 2.6792728495491403e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [24.811911598952307, 0.0]
  - [1.0173141292609313, 0.0]
  - [0.33100094344004066, 0.0]
  - [9.95252528586729e-07, 0.0]
  arclength: 1.6992156119396804
  newton_iterations: 2
- parameter: 18.907129379348596
  piece: 2
  frequency_hz: 18.9071293793
  initial_state: [-0.5301848960358762, 0.7054683683916666, 27.278585831573707, -154.61854008352998]
  metrics:
    stroke_amplitude_deg: 32.52723780792514
    mean_lift_N: 0.020915169985320534
    mean_lift_gf: 2.1327537931220686
    mean_drag_N: 0.017434851140409217
    lift_to_drag: 1.1996185007192226
    lift_coefficient: 1.049127830920318
    aero_power_W: 0.10591178354826211
    damping_power_W: 0.004293509745518652
    input_power_W: 0.11020582433301052
    rotation_amplitude_deg: 68.6653204474819
    alpha_midstroke_deg: 24.949170355855255
    flip_phase_deg: -41.99138565477143
    flip_duration: 0.21050000000000002
    floquet_multipliers:
    - [33.83191683405554, 0.0]
    - [0.9906684134587557, 0.0]
    - [0.3042635488741249, 0.0]
    - [7.549814218173323e-07, 0.0]
    stable: false
    periodicity_residual: 0.0014735005350891336
  verification: {status: verified, energy_balance_error: 4.818613108390767e-06, intervals: 600}
  startup: null
  stable: false
  collocation_multipliers:
  - [35.312330068651626, 0.0]
  - [0.9972188449690569, 0.0]
  - [0.30506346638970083, 0.0]
  - [1.2658622082059657e-06, 0.0]
  arclength: 1.73068451325874
  newton_iterations: 4
