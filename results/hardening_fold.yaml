format: thorax-ocp-result/1
name: hardening_fold
status: {success: true, message: 'branch traced from 12 to 24: 85 points (85 verified), 2 folds', code: complete}
problem:
  format: thorax-ocp/1
  name: hardening_fold
  description: 'A frequency response that folds: the decoupled flapping model (eq. 4) of the case B wing
    with a ten times stiffer cubic flap spring (K2 = 0.01 N m/rad^3), swept from 12 to 24 Hz through both
    folds of its hysteresis band.

    '
  model:
    type: decoupled
    air_density: 1.2
    wing:
      span: 0.13
      chord: 0.02
      elements: 10
      inertia: {Jx: 1.516e-06, Jy: 1.6e-08, Jz: 1.5e-06, Jyz: 7.2e-08}
      pterostigma: {mass: 5.0e-05, span_position: 0.13, chord_position: 0.0}
    flap_spring: {K1: 0.008, K2: 0.01}
    rotation_spring: null
    alpha_star_deg: 25.0
    aero: {normal_coefficient: dickinson1999, velocity_point: 0.75, pressure_center: 0.5}
    excitation: {amplitude_deg: 30.0, frequency_hz: 12.0}
    smoothing: {eps_angle: 0.001, eps_velocity: 0.001}
  discretization: {intervals: 100, degree: 3, scheme: radau}
  verification: {periodicity_tolerance: 0.01, energy_tolerance: 0.001, integrator_tolerance: 1.0e-10}
  study: {kind: sweep, parameter: frequency_hz, start: 12.0, stop: 24.0, step: 0.05, min_step: 1.0e-05,
    max_step: 0.2, scale: null, max_points: 2000, newton_tolerance: 1.0e-09, max_newton_iterations: 10,
    target_newton_iterations: 6, verify: all, samples: 0}
  mechanism: null
provenance:
  thorax_ocp: 0.1.0
  casadi: 3.8.2
  numpy: 2.4.6
  python: 3.11.7
  mesh: {intervals: 100, degree: 3, scheme: radau}
  start_orbit:
    method: ipopt
    status: Solve_Succeeded
    iterations: 3
    solve_time_s: 0.018416308012092486
    start: harmonic balance
    mesh: uniform
    attempts: ['uniform: Solve_Succeeded (3 it)']
    total_time_s: 0.03029272700950969
  continuation: {corrector: Newton (condensed collocation), time_s: 0.14548564598953817, jacobian_evaluations: 214,
    rejected_steps: 1, event_mesh_renewals: 0, folds_stepped_over: 0, points: 85, continuation_time_s: 0.14552116898994427,
    start_time_s: 0.05063372800941579, start: harmonic balance, verification_time_s: 0.9521110479981871,
    total_time_s: 1.1482659449975472}
  integrator: {name: cvodes, tolerance: 1.0e-10}
  build_time_s: 0.09522616400499828
  wall_time_s: 1.2491635629994562
  date: '2026-12-16T21:53:04Z'
sweep:
  parameter: frequency_hz
  key_path: model.excitation.frequency_hz
  points: 85
  special_points:
  - kind: fold
    parameter: 19.850609463139442
    frequency_hz: 19.8506094631
    between_points: [46, 47]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 76.24173248743718
    mean_lift_gf: 16.5328677915119
    aero_power_W: 0.9712803265203556
    collocation_multipliers:
    - [0.9999999989122385, 0.0]
    - [0.07994308150649809, 0.0]
    floquet_multipliers:
    - [0.0799456648734812, 0.0]
    - [1.0000218891327477, 0.0]
    periodicity_residual: 5.248712766375373e-07
  - kind: fold
    parameter: 18.552229383294247
    frequency_hz: 18.5522293833
    between_points: [55, 56]
    located: true
    confirmed_by_cvodes: true
    stepped_over: false
    stroke_amplitude_deg: 32.22448787759657
    mean_lift_gf: 2.606253307222406
    aero_power_W: 0.061224672726628834
    collocation_multipliers:
    - [1.000000601302422, 0.0]
    - [0.3437526928464263, 0.0]
    floquet_multipliers:
    - [0.3437556182620851, 0.0]
    - [1.0000168196229082, 0.0]
    periodicity_residual: 1.5045863048382344e-07
  peaks:
    stroke_amplitude: {value_deg: 99.25294480997691, parameter: 16.39035670067115, frequency_hz: 16.390356700650173,
      stable: true}
    mean_lift: {value_gf: 22.56352979700279, parameter: 18.651589543428063, frequency_hz: 18.65158954345908,
      stable: true}
  jumps:
  - {direction: down, parameter: 19.850609463139442, sweep: increasing, from_stroke_amplitude_deg: 76.24173248743718,
    to_stroke_amplitude_deg: 16.428793225947228}
  - {direction: up, parameter: 18.552229383294247, sweep: decreasing, from_stroke_amplitude_deg: 32.22448787759657,
    to_stroke_amplitude_deg: 95.2206882852178}
  hysteresis_band: [18.552229383294247, 19.850609463139442]
orbits:
- parameter: 12.0
  frequency_hz: 12.0
  initial_state: [1.1314437116128402, -1.134464007689319, 74.1349893068245, 0.0]
  metrics:
    stroke_amplitude_deg: 89.23862088409619
    mean_lift_N: 0.08172624919103938
    mean_lift_gf: 8.333758132597715
    mean_drag_N: 0.0381095756998191
    lift_to_drag: 2.1445069300896815
    lift_coefficient: 1.3520910767991194
    aero_power_W: 0.34994512540876976
    damping_power_W: 0.0
    input_power_W: 0.34994512842979236
    rotation_amplitude_deg: 64.99999984172746
    alpha_midstroke_deg: 25.000000158272552
    flip_phase_deg: -0.016131280608500706
    flip_duration: .nan
    floquet_multipliers:
    - [-0.1016196817213527, 0.20407133156018126]
    - [-0.1016196817213527, -0.20407133156018126]
    stable: true
    periodicity_residual: 2.6597819875011517e-08
  verification: {status: verified, energy_balance_error: 8.632846561698139e-09}
  stable: true
  collocation_multipliers:
  - [-0.10161457927053542, 0.2040667227486486]
  - [-0.10161457927053542, -0.2040667227486486]
  arclength: 0.0
  newton_iterations: 1
- parameter: 12.048664127972017
  frequency_hz: 12.048664128
  initial_state: [1.1281747656957426, -1.134464007817954, 74.92831473669305, 0.0]
  metrics:
    stroke_amplitude_deg: 89.4476539180411
    mean_lift_N: 0.08276880599923031
    mean_lift_gf: 8.440069340623996
    mean_drag_N: 0.03859572792354015
    lift_to_drag: 2.144506929969011
    lift_coefficient: 1.3519591114803111
    aero_power_W: 0.3566394752210757
    damping_power_W: 0.0
    input_power_W: 0.3566394783244931
    rotation_amplitude_deg: 64.99999984373805
    alpha_midstroke_deg: 25.000000156261958
    flip_phase_deg: -0.033068794972268487
    flip_duration: .nan
    floquet_multipliers:
    - [-0.09922266330512611, 0.20437176009774036]
    - [-0.09922266330512611, -0.20437176009774036]
    stable: true
    periodicity_residual: 1.302617386508104e-08
  verification: {status: verified, energy_balance_error: 8.701833645906577e-09}
  stable: true
  collocation_multipliers:
  - [-0.09922427544334418, 0.20437328878112795]
  - [-0.09922427544334418, -0.20437328878112795]
  arclength: 0.05
  newton_iterations: 2
- parameter: 12.111917273110983
  frequency_hz: 12.1119172731
  initial_state: [1.123796697724395, -1.1344640079792554, 75.96005751063963, 0.0]
  metrics:
    stroke_amplitude_deg: 89.71616915946495
    mean_lift_N: 0.08413262115926098
    mean_lift_gf: 8.579139783642832
    mean_drag_N: 0.0392316853769716
    lift_to_drag: 2.144506929815601
    lift_coefficient: 1.3517916417296791
    aero_power_W: 0.36546035669067406
    damping_power_W: 0.0
    input_power_W: 0.36546035990360365
    rotation_amplitude_deg: 64.99999984629378
    alpha_midstroke_deg: 25.000000153706218
    flip_phase_deg: -0.036116694160482445
    flip_duration: .nan
    floquet_multipliers:
    - [-0.09611986928132693, 0.20473563608231132]
    - [-0.09611986928132693, -0.20473563608231132]
    stable: true
    periodicity_residual: 2.2004664181768482e-07
  verification: {status: verified, energy_balance_error: 8.791458504267135e-09}
  stable: true
  collocation_multipliers:
  - [-0.09612991595872072, 0.20474409919623168]
  - [-0.09612991595872072, -0.20474409919623168]
  arclength: 0.115
  newton_iterations: 2
- parameter: 12.194129090664337
  frequency_hz: 12.1941290907
  initial_state: [1.1178889405503925, -1.1344640081794461, 77.30185147545924, 0.0]
  metrics:
    stroke_amplitude_deg: 90.05975139039293
    mean_lift_N: 0.0859196259178188
    mean_lift_gf: 8.761363556139845
    mean_drag_N: 0.040064979381045175
    lift_to_drag: 2.1445069296221217
    lift_coefficient: 1.3515803980321393
    aero_power_W: 0.3771266488745412
    damping_power_W: 0.0
    input_power_W: 0.3771266522220363
    rotation_amplitude_deg: 64.99999984952062
    alpha_midstroke_deg: 25.00000015047939
    flip_phase_deg: 0.0028053172950456154
    flip_duration: .nan
    floquet_multipliers:
    - [-0.09210844016704373, 0.2051648196269429]
    - [-0.09210844016704373, -0.2051648196269429]
    stable: true
    periodicity_residual: 3.5156194966319515e-08
  verification: {status: verified, energy_balance_error: 8.876315262264498e-09}
  stable: true
  collocation_multipliers:
  - [-0.09209341476689425, 0.20515037505720607]
  - [-0.09209341476689425, -0.20515037505720607]
  arclength: 0.1995
  newton_iterations: 2
- parameter: 12.300974594032176
  frequency_hz: 12.300974594
  initial_state: [1.1098462019784547, -1.1344640084246953, 79.04682129868756, 0.0]
  metrics:
    stroke_amplitude_deg: 90.49729787421998
    mean_lift_N: 0.08826602901196252
    mean_lift_gf: 9.000630083867836
    mean_drag_N: 0.04115912511296304
    lift_to_drag: 2.1445069293798764
    lift_coefficient: 1.3513128070624374
    aero_power_W: 0.39262962460695855
    damping_power_W: 0.0
    input_power_W: 0.3926296281116064
    rotation_amplitude_deg: 64.99999985356055
    alpha_midstroke_deg: 25.00000014643945
    flip_phase_deg: 0.036692536695660444
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.0869290877147246, 0.2056498203529008]
    - [-0.0869290877147246, -0.2056498203529008]
    stable: true
    periodicity_residual: 4.5869094271898885e-07
  verification: {status: verified, energy_balance_error: 8.926091152524089e-09}
  stable: true
  collocation_multipliers:
  - [-0.08693078936270385, 0.2056534105218074]
  - [-0.08693078936270385, -0.2056534105218074]
  arclength: 0.30935
  newton_iterations: 2
- parameter: 12.439821777284429
  frequency_hz: 12.4398217773
  initial_state: [1.098784392000044, -1.1344640087202928, 81.31586483860661, 0.0]
  metrics:
    stroke_amplitude_deg: 91.05065387295994
    mean_lift_N: 0.09135480224347493
    mean_lift_gf: 9.31559729810638
    mean_drag_N: 0.04259944372512138
    lift_to_drag: 2.1445069290799674
    lift_coefficient: 1.3509817997103357
    aero_power_W: 0.41335303123416683
    damping_power_W: 0.0
    input_power_W: 0.4133530349508063
    rotation_amplitude_deg: 64.99999985856452
    alpha_midstroke_deg: 25.00000014143547
    flip_phase_deg: 0.03641255540851724
    flip_duration: .nan
    floquet_multipliers:
    - [-0.08025305522720802, 0.2061609453751797]
    - [-0.08025305522720802, -0.2061609453751797]
    stable: true
    periodicity_residual: 2.3118585658012675e-07
  verification: {status: verified, energy_balance_error: 8.991441035618276e-09}
  stable: true
  collocation_multipliers:
  - [-0.08024875566006018, 0.2061553628323139]
  - [-0.08024875566006018, -0.2061553628323139]
  arclength: 0.45215500000000003
  newton_iterations: 2
- parameter: 12.620233611431088
  frequency_hz: 12.6202336114
  initial_state: [1.0833898917762443, -1.1344640090694162, 84.26532620381741, 0.0]
  metrics:
    stroke_amplitude_deg: 91.7438971366137
    mean_lift_N: 0.0954322742349547
    mean_lift_gf: 9.731383727873913
    mean_drag_N: 0.04450080014066171
    lift_to_drag: 2.1445069287137466
    lift_coefficient: 1.3505749420661999
    aero_power_W: 0.44124926849762397
    damping_power_W: 0.0
    input_power_W: 0.4412492725661485
    rotation_amplitude_deg: 64.99999986467681
    alpha_midstroke_deg: 25.00000013532321
    flip_phase_deg: -0.02034753984351971
    flip_duration: .nan
    floquet_multipliers:
    - [-0.07166263637734252, 0.20662982080604975]
    - [-0.07166263637734252, -0.20662982080604975]
    stable: true
    periodicity_residual: 2.465284006543136e-07
  verification: {status: verified, energy_balance_error: 9.220467364457254e-09}
  stable: true
  collocation_multipliers:
  - [-0.07167134314327045, 0.2066375322321421]
  - [-0.07167134314327045, -0.2066375322321421]
  arclength: 0.6378015
  newton_iterations: 2
- parameter: 12.814475344453053
  frequency_hz: 12.8144753445
  initial_state: [1.0655398195761603, -1.1344640094065221, 87.44098401175636, 0.0]
  metrics:
    stroke_amplitude_deg: 92.45775194211893
    mean_lift_N: 0.09989931995174735
    mean_lift_gf: 10.18689562202662
    mean_drag_N: 0.04658381776772991
    lift_to_drag: 2.1445069283469245
    lift_coefficient: 1.3501648086890536
    aero_power_W: 0.4725011799832035
    damping_power_W: 0.0
    input_power_W: 0.4725011843923125
    rotation_amplitude_deg: 64.99999987080261
    alpha_midstroke_deg: 25.000000129197385
    flip_phase_deg: 0.028621735462702327
    flip_duration: .nan
    floquet_multipliers:
    - [-0.06250872153909542, 0.2068957732776941]
    - [-0.06250872153909542, -0.2068957732776941]
    stable: true
    periodicity_residual: 4.607737040816772e-07
  verification: {status: verified, energy_balance_error: 9.33142415820429e-09}
  stable: true
  collocation_multipliers:
  - [-0.06251529011069125, 0.20690448358653576]
  - [-0.06251529011069125, -0.20690448358653576]
  arclength: 0.8378015000000001
  newton_iterations: 2
- parameter: 13.00858735537892
  frequency_hz: 13.0085873554
  initial_state: [1.0463966667671194, -1.1344640097085228, 90.61344564289479, 0.0]
  metrics:
    stroke_amplitude_deg: 93.1374647919233
    mean_lift_N: 0.10443851289598172
    mean_lift_gf: 10.6497644859337
    mean_drag_N: 0.04870047819946953
    lift_to_drag: 2.1445069280062903
    lift_coefficient: 1.3497836108075232
    aero_power_W: 0.5049812843367951
    damping_power_W: 0.0
    input_power_W: 0.5049812891104369
    rotation_amplitude_deg: 64.99999987649223
    alpha_midstroke_deg: 25.00000012350778
    flip_phase_deg: -0.002364262708393457
    flip_duration: .nan
    floquet_multipliers:
    - [-0.05344637793675317, 0.20692097691367933]
    - [-0.05344637793675317, -0.20692097691367933]
    stable: true
    periodicity_residual: 2.193921080158606e-08
  verification: {status: verified, energy_balance_error: 9.453106319204761e-09}
  stable: true
  collocation_multipliers:
  - [-0.05344294558530106, 0.20691573861886248]
  - [-0.05344294558530106, -0.20691573861886248]
  arclength: 1.0378015
  newton_iterations: 2
- parameter: 13.20256437448485
  frequency_hz: 13.2025643745
  initial_state: [1.0259768415398305, -1.134464009980041, 93.78152121452766, 0.0]
  metrics:
    stroke_amplitude_deg: 93.78304422120206
    mean_lift_N: 0.10904399604102824
    mean_lift_gf: 11.119393069093752
    mean_drag_N: 0.05084805025950839
    lift_to_drag: 2.1445069276896693
    lift_coefficient: 1.3494260511818505
    aero_power_W: 0.5386645366674256
    damping_power_W: 0.0
    input_power_W: 0.5386645418727575
    rotation_amplitude_deg: 64.99999988178139
    alpha_midstroke_deg: 25.00000011821861
    flip_phase_deg: -0.02403980091537448
    flip_duration: .nan
    floquet_multipliers:
    - [-0.04446236871873782, 0.20671060960029816]
    - [-0.04446236871873782, -0.20671060960029816]
    stable: true
    periodicity_residual: 5.6404980187876455e-08
  verification: {status: verified, energy_balance_error: 9.6634016676488e-09}
  stable: true
  collocation_multipliers:
  - [-0.04444923586505965, 0.20669291607827553]
  - [-0.04444923586505965, -0.20669291607827553]
  arclength: 1.2378015
  newton_iterations: 2
- parameter: 13.396400019316225
  frequency_hz: 13.3964000193
  initial_state: [1.0042957081622186, -1.134464010225001, 96.94446997090657, 0.0]
  metrics:
    stroke_amplitude_deg: 94.39438164541438
    mean_lift_N: 0.11370979501653912
    mean_lift_gf: 11.595172155276178
    mean_drag_N: 0.05302374805320088
    lift_to_drag: 2.1445069273950508
    lift_coefficient: 1.349093164113446
    aero_power_W: 0.5735217693173662
    damping_power_W: 0.0
    input_power_W: 0.5735217748776663
    rotation_amplitude_deg: 64.99999988670295
    alpha_midstroke_deg: 25.000000113297055
    flip_phase_deg: -0.03525069435931611
    flip_duration: .nan
    floquet_multipliers:
    - [-0.03554332514894795, 0.20626763038821863]
    - [-0.03554332514894795, -0.20626763038821863]
    stable: true
    periodicity_residual: 2.935897356942127e-07
  verification: {status: verified, energy_balance_error: 9.695011336608511e-09}
  stable: true
  collocation_multipliers:
  - [-0.03554786073426623, 0.20627164360065486]
  - [-0.03554786073426623, -0.20627164360065486]
  arclength: 1.4378015
  newton_iterations: 2
- parameter: 13.590088118131474
  frequency_hz: 13.5900881181
  initial_state: [0.9813664127218543, -1.1344640104467285, 100.10170387542765, 0.0]
  metrics:
    stroke_amplitude_deg: 94.97140582161097
    mean_lift_N: 0.11842934069701422
    mean_lift_gf: 12.076431880103218
    mean_drag_N: 0.05522450834706869
    lift_to_drag: 2.144506927118717
    lift_coefficient: 1.3487815103429546
    aero_power_W: 0.6095151067975911
    damping_power_W: 0.0
    input_power_W: 0.6095151128320718
    rotation_amplitude_deg: 64.99999989128607
    alpha_midstroke_deg: 25.000000108713937
    flip_phase_deg: -0.03633519081357087
    flip_duration: .nan
    floquet_multipliers:
    - [-0.02667573998495327, 0.20559273960637361]
    - [-0.02667573998495327, -0.20559273960637361]
    stable: true
    periodicity_residual: 1.8856155551655904e-07
  verification: {status: verified, energy_balance_error: 9.900461146696088e-09}
  stable: true
  collocation_multipliers:
  - [-0.02668844222461321, 0.20560956124615862]
  - [-0.02668844222461321, -0.20560956124615862]
  arclength: 1.6378015
  newton_iterations: 2
- parameter: 13.783621769870331
  frequency_hz: 13.7836217699
  initial_state: [0.9571996907400877, -1.1344640106480623, 103.25290329156938, 0.0]
  metrics:
    stroke_amplitude_deg: 95.51392299145185
    mean_lift_N: 0.1231956369767566
    mean_lift_gf: 12.562458839334187
    mean_drag_N: 0.05744706880329834
    lift_to_drag: 2.1445069268648793
    lift_coefficient: 1.3484903345517714
    aero_power_W: 0.646599677471213
    damping_power_W: 0.0
    input_power_W: 0.6465996839300714
    rotation_amplitude_deg: 64.9999998955571
    alpha_midstroke_deg: 25.0000001044429
    flip_phase_deg: -0.027810837804821784
    flip_duration: .nan
    floquet_multipliers:
    - [-0.01784595170294261, 0.20468431703262496]
    - [-0.01784595170294261, -0.20468431703262496]
    stable: true
    periodicity_residual: 5.467784619068594e-07
  verification: {status: verified, energy_balance_error: 9.988959935454556e-09}
  stable: true
  collocation_multipliers:
  - [-0.01784824023221376, 0.20468961204716343]
  - [-0.01784824023221376, -0.20468961204716343]
  arclength: 1.8378014999999999
  newton_iterations: 2
- parameter: 13.97699300002956
  frequency_hz: 13.976993
  initial_state: [0.9318047031531419, -1.134464010831439, 106.39808164182278, 0.0]
  metrics:
    stroke_amplitude_deg: 96.02182220720582
    mean_lift_N: 0.12800151745742114
    mean_lift_gf: 13.052522263710966
    mean_drag_N: 0.05968808767560985
    lift_to_drag: 2.1445069266262653
    lift_coefficient: 1.3482185784601073
    aero_power_W: 0.6847252511766849
    damping_power_W: 0.0
    input_power_W: 0.6847252580734875
    rotation_amplitude_deg: 64.99999989954019
    alpha_midstroke_deg: 25.000000100459815
    flip_phase_deg: -0.00675924953062954
    flip_duration: .nan
    floquet_multipliers:
    - [-0.009040866645542173, 0.2035384579266021]
    - [-0.009040866645542173, -0.2035384579266021]
    stable: true
    periodicity_residual: 2.9247957122699357e-08
  verification: {status: verified, energy_balance_error: 1.0072364780131909e-08}
  stable: true
  collocation_multipliers:
  - [-0.009038018313396276, 0.20353254093558726]
  - [-0.009038018313396276, -0.20353254093558726]
  arclength: 2.0378015
  newton_iterations: 2
- parameter: 14.170194354773933
  frequency_hz: 14.1701943548
  initial_state: [0.9051871718504928, -1.134464010998936, 109.53713940025398, 0.0]
  metrics:
    stroke_amplitude_deg: 96.49483988550395
    mean_lift_N: 0.1328387936071496
    mean_lift_gf: 13.54578715536392
    mean_drag_N: 0.06194374658883867
    lift_to_drag: 2.1445069264035306
    lift_coefficient: 1.3479621586533588
    aero_power_W: 0.7238285386500816
    damping_power_W: 0.0
    input_power_W: 0.7238285460716618
    rotation_amplitude_deg: 64.99999990325648
    alpha_midstroke_deg: 25.000000096743527
    flip_phase_deg: 0.026509295162368197
    flip_duration: .nan
    floquet_multipliers:
    - [-0.0002459826700639302, 0.2021486280340852]
    - [-0.0002459826700639302, -0.2021486280340852]
    stable: true
    periodicity_residual: 1.207481035115414e-07
  verification: {status: verified, energy_balance_error: 1.0253229552124108e-08}
  stable: true
  collocation_multipliers:
  - [-0.00023510198715053984, 0.20212839032840021]
  - [-0.00023510198715053984, -0.20212839032840021]
  arclength: 2.2378015
  newton_iterations: 2
- parameter: 14.363216680770678
  frequency_hz: 14.3632166808
  initial_state: [0.877350732607714, -1.134464011152353, 112.67030422578311, 0.0]
  metrics:
    stroke_amplitude_deg: 96.93261320274162
    mean_lift_N: 0.13769913537731548
    mean_lift_gf: 14.041404085729122
    mean_drag_N: 0.06421016117751767
    lift_to_drag: 2.144506926195491
    lift_coefficient: 1.3477226213020101
    aero_power_W: 0.7638410179449785
    damping_power_W: 0.0
    input_power_W: 0.763841025774411
    rotation_amplitude_deg: 64.9999999067255
    alpha_midstroke_deg: 25.000000093274497
    flip_phase_deg: -0.016865117351813647
    flip_duration: .nan
    floquet_multipliers:
    - [0.008552594348044697, 0.2005054875803143]
    - [0.008552594348044697, -0.2005054875803143]
    stable: true
    periodicity_residual: 3.519624930113043e-07
  verification: {status: verified, energy_balance_error: 1.0250081211332722e-08}
  stable: true
  collocation_multipliers:
  - [0.008551556317380027, 0.20050432146206518]
  - [0.008551556317380027, -0.20050432146206518]
  arclength: 2.4378015000000004
  newton_iterations: 2
- parameter: 14.556050850273028
  frequency_hz: 14.5560508503
  initial_state: [0.8482964361651051, -1.1344640112932376, 115.79770094903364, 0.0]
  metrics:
    stroke_amplitude_deg: 97.33482015971474
    mean_lift_N: 0.1425733863064825
    mean_lift_gf: 14.538439355588554
    mean_drag_N: 0.06648306171355751
    lift_to_drag: 2.144506926001098
    lift_coefficient: 1.3474958806149762
    aero_power_W: 0.8046818536093456
    damping_power_W: 0.0
    input_power_W: 0.8046818620126077
    rotation_amplitude_deg: 64.99999990996467
    alpha_midstroke_deg: 25.00000009003533
    flip_phase_deg: 0.03164806707433657
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.017369802437796296, 0.19859677403575765]
    - [0.017369802437796296, -0.19859677403575765]
    stable: true
    periodicity_residual: 3.508330705948984e-07
  verification: {status: verified, energy_balance_error: 1.0442961974013766e-08}
  stable: true
  collocation_multipliers:
  - [0.01736571602828088, 0.19860191107776665]
  - [0.01736571602828088, -0.19860191107776665]
  arclength: 2.6378015000000006
  newton_iterations: 2
- parameter: 14.74868645003481
  frequency_hz: 14.74868645
  initial_state: [0.8180221044883622, -1.1344640114229314, 118.9195076862306, 0.0]
  metrics:
    stroke_amplitude_deg: 97.70090654314437
    mean_lift_N: 0.14745179161205654
    mean_lift_gf: 15.035898253945694
    mean_drag_N: 0.06875789946713133
    lift_to_drag: 2.1445069258193907
    lift_coefficient: 1.3472827596320955
    aero_power_W: 0.8462605549863031
    damping_power_W: 0.0
    input_power_W: 0.8462605638414202
    rotation_amplitude_deg: 64.99999991298978
    alpha_midstroke_deg: 25.00000008701023
    flip_phase_deg: 0.027954281909354322
    flip_duration: .nan
    floquet_multipliers:
    - [0.026220809504111382, 0.19640695114116924]
    - [0.026220809504111382, -0.19640695114116924]
    stable: true
    periodicity_residual: 3.58015411760042e-07
  verification: {status: verified, energy_balance_error: 1.0463818665781898e-08}
  stable: true
  collocation_multipliers:
  - [0.026208344525175176, 0.1964361990715902]
  - [0.026208344525175176, -0.1964361990715902]
  arclength: 2.8378015000000008
  newton_iterations: 2
- parameter: 14.941111558139461
  frequency_hz: 14.9411115581
  initial_state: [0.7865231403764579, -1.1344640115426041, 122.03600327881271, 0.0]
  metrics:
    stroke_amplitude_deg: 98.03046191865914
    mean_lift_N: 0.1523242656116871
    mean_lift_gf: 15.532752327419363
    mean_drag_N: 0.07102997140731944
    lift_to_drag: 2.144506925649565
    lift_coefficient: 1.3470811196146633
    aero_power_W: 0.8884785891126903
    damping_power_W: 0.0
    input_power_W: 0.8884785985027543
    rotation_amplitude_deg: 64.99999991581528
    alpha_midstroke_deg: 25.000000084184723
    flip_phase_deg: 0.02856682465834201
    flip_duration: .nan
    floquet_multipliers:
    - [0.035121267083825645, 0.19391562766444356]
    - [0.035121267083825645, -0.19391562766444356]
    stable: true
    periodicity_residual: 1.9909450223935498e-08
  verification: {status: verified, energy_balance_error: 1.0568700332758075e-08}
  stable: true
  collocation_multipliers:
  - [0.03511996703021873, 0.1939172425844513]
  - [0.03511996703021873, -0.1939172425844513]
  arclength: 3.037801500000001
  newton_iterations: 2
- parameter: 15.133314062304548
  frequency_hz: 15.1333140623
  initial_state: [0.7537912921449044, -1.1344640116532623, 125.14706417824675, 0.0]
  metrics:
    stroke_amplitude_deg: 98.32276216333533
    mean_lift_N: 0.15717941999908594
    mean_lift_gf: 16.027840291953517
    mean_drag_N: 0.07329396707968829
    lift_to_drag: 2.144506925490796
    lift_coefficient: 1.346889668514257
    aero_power_W: 0.9312202837111845
    damping_power_W: 0.0
    input_power_W: 0.9312202936517079
    rotation_amplitude_deg: 64.9999999184537
    alpha_midstroke_deg: 25.0000000815463
    flip_phase_deg: -0.024929459319598366
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.044088169228999274, 0.19109849546553925]
    - [0.044088169228999274, -0.19109849546553925]
    stable: true
    periodicity_residual: 5.956054893798231e-07
  verification: {status: verified, energy_balance_error: 1.0674728066154991e-08}
  stable: true
  collocation_multipliers:
  - [0.0440940240212619, 0.19108456335727397]
  - [0.0440940240212619, -0.19108456335727397]
  arclength: 3.237801500000001
  newton_iterations: 2
- parameter: 15.325279180991506
  frequency_hz: 15.325279181
  initial_state: [0.7198150456532503, -1.1344640117557934, 128.25269292161866, 0.0]
  metrics:
    stroke_amplitude_deg: 98.57711797902594
    mean_lift_N: 0.16200565354541116
    mean_lift_gf: 16.519979151434093
    mean_drag_N: 0.07554447674238432
    lift_to_drag: 2.1445069253424016
    lift_coefficient: 1.3467088627364
    aero_power_W: 0.9743630892426907
    damping_power_W: 0.0
    input_power_W: 0.9743630996486173
    rotation_amplitude_deg: 64.99999992091689
    alpha_midstroke_deg: 25.0000000790831
    flip_phase_deg: -0.008907747354020038
    flip_duration: .nan
    floquet_multipliers:
    - [0.05313855491815904, 0.18792519376315786]
    - [0.05313855491815904, -0.18792519376315786]
    stable: true
    periodicity_residual: 1.4331355608820362e-07
  verification: {status: verified, energy_balance_error: 1.0679721635236868e-08}
  stable: true
  collocation_multipliers:
  - [0.053141027434676996, 0.1879142614997093]
  - [0.053141027434676996, -0.1879142614997093]
  arclength: 3.4378015000000013
  newton_iterations: 2
- parameter: 15.51699194033576
  frequency_hz: 15.5169919403
  initial_state: [0.684579785750351, -1.1344640118509597, 131.35228098316978, 0.0]
  metrics:
    stroke_amplitude_deg: 98.79271269410103
    mean_lift_N: 0.16678990535642604
    mean_lift_gf: 17.007837065300183
    mean_drag_N: 0.0777754100004024
    lift_to_drag: 2.144506925203777
    lift_coefficient: 1.3465343695074812
    aero_power_W: 1.0177645947442466
    damping_power_W: 0.0
    input_power_W: 1.0177646057781513
    rotation_amplitude_deg: 64.99999992321497
    alpha_midstroke_deg: 25.000000076785025
    flip_phase_deg: -0.012920397974709254
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.0622915369827998, 0.18435808617263005]
    - [0.0622915369827998, -0.18435808617263005]
    stable: true
    periodicity_residual: 4.5499255897478545e-08
  verification: {status: verified, energy_balance_error: 1.0841313026787071e-08}
  stable: true
  collocation_multipliers:
  - [0.06229736015747712, 0.1843352793062614]
  - [0.06229736015747712, -0.1843352793062614]
  arclength: 3.6378015000000015
  newton_iterations: 2
- parameter: 15.708434175817452
  frequency_hz: 15.7084341758
  initial_state: [0.6480664307725769, -1.1344640119394338, 134.445116919501, 0.0]
  metrics:
    stroke_amplitude_deg: 98.968500153632
    mean_lift_N: 0.171518564711203
    mean_lift_gf: 17.490026126271765
    mean_drag_N: 0.07998042007034119
    lift_to_drag: 2.14450692507436
    lift_coefficient: 1.346368476303808
    aero_power_W: 1.0612723172342222
    damping_power_W: 0.0
    input_power_W: 1.0612723286900017
    rotation_amplitude_deg: 64.99999992535729
    alpha_midstroke_deg: 25.000000074642717
    flip_phase_deg: 0.02997320567852574
    flip_duration: .nan
    floquet_multipliers:
    - [0.07156699169169822, 0.18035059993619962]
    - [0.07156699169169822, -0.18035059993619962]
    stable: true
    periodicity_residual: 4.355373074484682e-07
  verification: {status: verified, energy_balance_error: 1.0794382484575322e-08}
  stable: true
  collocation_multipliers:
  - [0.0715659356764606, 0.1803473918366213]
  - [0.0715659356764606, -0.1803473918366213]
  arclength: 3.8378015000000016
  newton_iterations: 2
- parameter: 15.89958648619508
  frequency_hz: 15.8995864862
  initial_state: [0.6102528132152601, -1.1344640120217968, 137.5298179226326, 0.0]
  metrics:
    stroke_amplitude_deg: 99.10340816390922
    mean_lift_N: 0.17617668660898775
    mean_lift_gf: 17.965022368391626
    mean_drag_N: 0.08215253798389772
    lift_to_drag: 2.144506924953666
    lift_coefficient: 1.3462080089584714
    aero_power_W: 1.104714329861973
    damping_power_W: 0.0
    input_power_W: 1.1047143419732472
    rotation_amplitude_deg: 64.9999999273519
    alpha_midstroke_deg: 25.000000072648103
    flip_phase_deg: 0.03655659893458304
    flip_duration: .nan
    floquet_multipliers:
    - [0.0809863460002446, 0.17584499146511176]
    - [0.0809863460002446, -0.17584499146511176]
    stable: true
    periodicity_residual: 4.183872449302997e-07
  verification: {status: verified, energy_balance_error: 1.0963263303088203e-08}
  stable: true
  collocation_multipliers:
  - [0.08098613640273541, 0.17583723391177014]
  - [0.08098613640273541, -0.17583723391177014]
  arclength: 4.037801500000001
  newton_iterations: 2
- parameter: 16.09042615028643
  frequency_hz: 16.0904261503
  initial_state: [0.5711115369546946, -1.1344640120985563, 140.60446905922092, 0.0]
  metrics:
    stroke_amplitude_deg: 99.19607657313216
    mean_lift_N: 0.18074816873415886
    mean_lift_gf: 18.431183812429204
    mean_drag_N: 0.0842842551079838
    lift_to_drag: 2.144506924841263
    lift_coefficient: 1.3460537239408557
    aero_power_W: 1.1479023314160712
    damping_power_W: 0.0
    input_power_W: 1.147902343941424
    rotation_amplitude_deg: 64.99999992920607
    alpha_midstroke_deg: 25.000000070793927
    flip_phase_deg: -0.021726030139958195
    flip_duration: .nan
    floquet_multipliers:
    - [0.09057320513934572, 0.1707683388021913]
    - [0.09057320513934572, -0.1707683388021913]
    stable: true
    periodicity_residual: 3.295203146085727e-07
  verification: {status: verified, energy_balance_error: 1.0911514225130375e-08}
  stable: true
  collocation_multipliers:
  - [0.09056791845899478, 0.17078954893570392]
  - [0.09056791845899478, -0.17078954893570392]
  arclength: 4.2378015000000016
  newton_iterations: 2
- parameter: 16.28092756957741
  frequency_hz: 16.2809275696
  initial_state: [0.5306112385435614, -1.1344640121701526, 143.66638644148912, 0.0]
  metrics:
    stroke_amplitude_deg: 99.2451095710188
    mean_lift_N: 0.18521564516940633
    mean_lift_gf: 18.886739627641074
    mean_drag_N: 0.08636747358236756
    lift_to_drag: 2.144506924736759
    lift_coefficient: 1.3459028736108107
    aero_power_W: 1.1906289553492864
    damping_power_W: 0.0
    input_power_W: 1.1906289685075724
    rotation_amplitude_deg: 64.99999993092602
    alpha_midstroke_deg: 25.000000069073973
    flip_phase_deg: 0.034832300679635025
    flip_duration: .nan
    floquet_multipliers:
    - [0.10035309854588653, 0.16502707863090563]
    - [0.10035309854588653, -0.16502707863090563]
    stable: true
    periodicity_residual: 4.055674103044795e-07
  verification: {status: verified, energy_balance_error: 1.1051541970147482e-08}
  stable: true
  collocation_multipliers:
  - [0.10034877270648254, 0.16504478841548012]
  - [0.10034877270648254, -0.16504478841548012]
  arclength: 4.437801500000002
  newton_iterations: 2
- parameter: 16.471061507136845
  frequency_hz: 16.4710615071
  initial_state: [0.48871504406447613, -1.134464012236963, 146.71179920070367, 0.0]
  metrics:
    stroke_amplitude_deg: 99.24867407056087
    mean_lift_N: 0.18955989518002753
    mean_lift_gf: 19.32972984454707
    mean_drag_N: 0.08839323063157448
    lift_to_drag: 2.1445069246322563
    lift_coefficient: 1.3457563143838556
    aero_power_W: 1.2326628338734535
    damping_power_W: 0.0
    input_power_W: 1.2326628474595245
    rotation_amplitude_deg: 64.99999993251691
    alpha_midstroke_deg: 25.000000067483086
    flip_phase_deg: 0.030144324035503902
    flip_duration: .nan
    floquet_multipliers:
    - [0.11035452379364515, 0.15849961281348843]
    - [0.11035452379364515, -0.15849961281348843]
    stable: true
    periodicity_residual: 2.0028604548006548e-07
  verification: {status: verified, energy_balance_error: 1.102172501015577e-08}
  stable: true
  collocation_multipliers:
  - [0.11034906145986911, 0.15854842334918515]
  - [0.11034906145986911, -0.15854842334918515]
  arclength: 4.637801500000002
  newton_iterations: 2
- parameter: 16.6607936082195
  frequency_hz: 16.6607936082
  initial_state: [0.44538036151388805, -1.1344640122993137, 149.73593291485386, 0.0]
  metrics:
    stroke_amplitude_deg: 99.2048879828495
    mean_lift_N: 0.19376031994154758
    mean_lift_gf: 19.758053967618665
    mean_drag_N: 0.09035192086506025
    lift_to_drag: 2.144506924550357
    lift_coefficient: 1.3456121599699895
    aero_power_W: 1.273752468577644
    damping_power_W: 0.0
    input_power_W: 1.273752482744774
    rotation_amplitude_deg: 64.99999993398328
    alpha_midstroke_deg: 25.00000006601672
    flip_phase_deg: -0.0333531436437721
    flip_duration: .nan
    floquet_multipliers:
    - [0.12060878887719773, 0.15102301104010152]
    - [0.12060878887719773, -0.15102301104010152]
    stable: true
    periodicity_residual: 1.981891135028816e-07
  verification: {status: verified, energy_balance_error: 1.1122357055678836e-08}
  stable: true
  collocation_multipliers:
  - [0.12060596219843982, 0.1510415050328041]
  - [0.12060596219843982, -0.1510415050328041]
  arclength: 4.837801500000002
  newton_iterations: 2
- parameter: 16.850084956619277
  frequency_hz: 16.8500849566
  initial_state: [0.4005589892762905, -1.1344640123574734, 152.73220978160387, 0.0]
  metrics:
    stroke_amplitude_deg: 99.11132927223449
    mean_lift_N: 0.19779366202717763
    mean_lift_gf: 20.16934039933898
    mean_drag_N: 0.09223269916754855
    lift_to_drag: 2.144506924467955
    lift_coefficient: 1.3454704092598222
    aero_power_W: 1.3136134575877885
    damping_power_W: 0.0
    input_power_W: 1.3136134721794581
    rotation_amplitude_deg: 64.99999993532816
    alpha_midstroke_deg: 25.00000006467183
    flip_phase_deg: 0.025638868244281597
    flip_duration: .nan
    floquet_multipliers:
    - [0.1311514657423617, 0.14237166436985352]
    - [0.1311514657423617, -0.14237166436985352]
    stable: true
    periodicity_residual: 5.037525336767995e-07
  verification: {status: verified, energy_balance_error: 1.110803897750372e-08}
  stable: true
  collocation_multipliers:
  - [0.13115036040387487, 0.14240940985212622]
  - [0.13115036040387487, -0.14240940985212622]
  arclength: 5.037801500000002
  newton_iterations: 2
- parameter: 17.038888563166303
  frequency_hz: 17.0388885632
  initial_state: [0.35419465953749524, -1.1344640124116692, 155.6925373457343, 0.0]
  metrics:
    stroke_amplitude_deg: 98.96542102308639
    mean_lift_N: 0.20163484059041514
    mean_lift_gf: 20.561031605126637
    mean_drag_N: 0.0940238701479267
    lift_to_drag: 2.144506924392554
    lift_coefficient: 1.3453295113281751
    aero_power_W: 1.3519370561547863
    damping_power_W: 0.0
    input_power_W: 1.3519370712799905
    rotation_amplitude_deg: 64.99999993655415
    alpha_midstroke_deg: 25.000000063445853
    flip_phase_deg: 0.03203131921441238
    flip_duration: .nan
    floquet_multipliers:
    - [0.14202255680965414, 0.13221788257137698]
    - [0.14202255680965414, -0.13221788257137698]
    stable: true
    periodicity_residual: 1.7877907622408545e-07
  verification: {status: verified, energy_balance_error: 1.1187801948427031e-08}
  stable: true
  collocation_multipliers:
  - [0.14202074894640512, 0.13223662511364231]
  - [0.14202074894640512, -0.13223662511364231]
  arclength: 5.237801500000002
  newton_iterations: 2
- parameter: 17.22715045197957
  frequency_hz: 17.227150452
  initial_state: [0.3062247523165887, -1.1344640124620733, 158.60609847743024, 0.0]
  metrics:
    stroke_amplitude_deg: 98.7638726664914
    mean_lift_N: 0.20525519371837428
    mean_lift_gf: 20.930204883255165
    mean_drag_N: 0.09571206853672239
    lift_to_drag: 2.1445069243239985
    lift_coefficient: 1.3451899418479394
    aero_power_W: 1.3883718131590286
    damping_power_W: 0.0
    input_power_W: 1.3883718286550708
    rotation_amplitude_deg: 64.99999993766211
    alpha_midstroke_deg: 25.00000006233789
    flip_phase_deg: -0.010719454339633444
    flip_duration: .nan
    floquet_multipliers:
    - [0.15326799940706604, 0.12005494605301024]
    - [0.15326799940706604, -0.12005494605301024]
    stable: true
    periodicity_residual: 3.754660918458727e-07
  verification: {status: verified, energy_balance_error: 1.116130557199587e-08}
  stable: true
  collocation_multipliers:
  - [0.15326934698953495, 0.12010679204757296]
  - [0.15326934698953495, -0.12010679204757296]
  arclength: 5.437801500000003
  newton_iterations: 2
- parameter: 17.41480445107719
  frequency_hz: 17.4148044511
  initial_state: [0.2565759649999947, -1.1344640125088166, 161.45955700695347, 0.0]
  metrics:
    stroke_amplitude_deg: 98.50310301698185
    mean_lift_N: 0.20862325585453023
    mean_lift_gf: 21.273651639910696
    mean_drag_N: 0.09728262170396014
    lift_to_drag: 2.1445069242622776
    lift_coefficient: 1.3450494840395206
    aero_power_W: 1.4225323138307628
    damping_power_W: 0.0
    input_power_W: 1.4225323298361743
    rotation_amplitude_deg: 64.99999993865221
    alpha_midstroke_deg: 25.000000061347794
    flip_phase_deg: -0.008399217459871587
    flip_duration: .nan
    floquet_multipliers:
    - [0.1649407137998966, 0.1050133276484599]
    - [0.1649407137998966, -0.1050133276484599]
    stable: true
    periodicity_residual: 4.1227792633459414e-07
  verification: {status: verified, energy_balance_error: 1.1251351624808552e-08}
  stable: true
  collocation_multipliers:
  - [0.1649399321109546, 0.10504611984492557]
  - [0.1649399321109546, -0.10504611984492557]
  arclength: 5.637801500000003
  newton_iterations: 2
- parameter: 17.601772160047567
  frequency_hz: 17.60177216
  initial_state: [0.20516629205442594, -1.134464012551972, 164.23552204343164, 0.0]
  metrics:
    stroke_amplitude_deg: 98.17860986275097
    mean_lift_N: 0.2117027250319504
    mean_lift_gf: 21.58767010466881
    mean_drag_N: 0.09871860176443403
    lift_to_drag: 2.144506924207894
    lift_coefficient: 1.3449076755790355
    aero_power_W: 1.4539781073245097
    damping_power_W: 0.0
    input_power_W: 1.4539781235842044
    rotation_amplitude_deg: 64.99999993952268
    alpha_midstroke_deg: 25.000000060477316
    flip_phase_deg: 0.028443819899669532
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.17710283386883643, 0.08532952226246732]
    - [0.17710283386883643, -0.08532952226246732]
    stable: true
    periodicity_residual: 3.5591870386825375e-07
  verification: {status: verified, energy_balance_error: 1.1182901886912319e-08}
  stable: true
  collocation_multipliers:
  - [0.1771031566720506, 0.08537118008055118]
  - [0.1771031566720506, -0.08537118008055118]
  arclength: 5.837801500000003
  newton_iterations: 2
- parameter: 17.787956657199754
  frequency_hz: 17.7879566572
  initial_state: [0.15190072556773632, -1.1344640125915615, 166.91218004995318, 0.0]
  metrics:
    stroke_amplitude_deg: 97.78511725654032
    mean_lift_N: 0.2144526063690804
    mean_lift_gf: 21.8680799629925
    mean_drag_N: 0.10000089249095519
    lift_to_drag: 2.1445069241604724
    lift_coefficient: 1.344764553754589
    aero_power_W: 1.4822159142647506
    damping_power_W: 0.0
    input_power_W: 1.4822159310199803
    rotation_amplitude_deg: 64.99999994027026
    alpha_midstroke_deg: 25.000000059729746
    flip_phase_deg: -0.02697187749294391
    flip_duration: .nan
    floquet_multipliers:
    - [0.18982716664563526, 0.05585185565261655]
    - [0.18982716664563526, -0.05585185565261655]
    stable: true
    periodicity_residual: 5.464440961723789e-07
  verification: {status: verified, energy_balance_error: 1.130417592842815e-08}
  stable: true
  collocation_multipliers:
  - [0.1898216730704883, 0.055838875305412365]
  - [0.1898216730704883, -0.055838875305412365]
  arclength: 6.037801500000003
  newton_iterations: 2
- parameter: 17.973237907545176
  frequency_hz: 17.9732379075
  initial_state: [0.09667007541825784, -1.1344640126275367, 169.46151665663405, 0.0]
  metrics:
    stroke_amplitude_deg: 97.31618186639461
    mean_lift_N: 0.2168250979388207
    mean_lift_gf: 22.110006774874265
    mean_drag_N: 0.10110720347883324
    lift_to_drag: 2.144506924120525
    lift_coefficient: 1.3446193405010889
    aero_power_W: 1.5066794722614312
    damping_power_W: 0.0
    input_power_W: 1.506679489137866
    rotation_amplitude_deg: 64.99999994088942
    alpha_midstroke_deg: 25.00000005911058
    flip_phase_deg: -0.03426731478145625
    flip_duration: .nan
    floquet_multipliers:
    - [0.24223988459454465, 0.0]
    - [0.164163590143697, 0.0]
    stable: true
    periodicity_residual: 5.47167969176124e-07
  verification: {status: verified, energy_balance_error: 1.1201078290293834e-08}
  stable: true
  collocation_multipliers:
  - [0.24224323206439813, 0.0]
  - [0.16414841500695637, 0.0]
  arclength: 6.237801500000003
  newton_iterations: 2
- parameter: 18.157465053183063
  frequency_hz: 18.1574650532
  initial_state: [0.03934927883918954, -1.1344640126597685, 171.84763541392044, 0.0]
  metrics:
    stroke_amplitude_deg: 96.76396564093916
    mean_lift_N: 0.21876433232584627
    mean_lift_gf: 22.307753649395693
    mean_drag_N: 0.10201148332446075
    lift_to_drag: 2.144506924088516
    lift_coefficient: 1.3444706794201464
    aero_power_W: 1.5267168496838421
    damping_power_W: 0.0
    input_power_W: 1.5267168669439983
    rotation_amplitude_deg: 64.9999999413718
    alpha_midstroke_deg: 25.000000058628206
    flip_phase_deg: 0.03031252201597732
    flip_duration: .nan
    floquet_multipliers:
    - [0.29938428241263393, 0.0]
    - [0.13528196204752316, 0.0]
    stable: true
    periodicity_residual: 6.17020133420666e-07
  verification: {status: verified, energy_balance_error: 1.1305407418297396e-08}
  stable: true
  collocation_multipliers:
  - [0.299400441404571, 0.0]
  - [0.13524857998758594, 0.0]
  arclength: 6.4378015000000035
  newton_iterations: 2
- parameter: 18.340441845592377
  frequency_hz: 18.3404418456
  initial_state: [-0.020210707824906828, -1.134464012688023, 174.02435626331638, 0.0]
  metrics:
    stroke_amplitude_deg: 96.11864658230341
    mean_lift_N: 0.22020386728536065
    mean_lift_gf: 22.454545363132226
    mean_drag_N: 0.10268274950026425
    lift_to_drag: 2.144506924065117
    lift_coefficient: 1.3443199096745095
    aero_power_W: 1.541569479466834
    damping_power_W: 0.0
    input_power_W: 1.5415694968168085
    rotation_amplitude_deg: 64.99999994170543
    alpha_midstroke_deg: 25.000000058294578
    flip_phase_deg: -0.0009226215895738756
    flip_duration: .nan
    floquet_multipliers:
    - [0.3446514551581445, 0.0]
    - [0.1200536306877989, 0.0]
    stable: true
    periodicity_residual: 1.0253726630905745e-08
  verification: {status: verified, energy_balance_error: 1.1254746934195477e-08}
  stable: true
  collocation_multipliers:
  - [0.34464058204131054, 0.0]
  - [0.12005757003485949, 0.0]
  arclength: 6.637801500000004
  newton_iterations: 2
- parameter: 18.52191291011966
  frequency_hz: 18.5219129101
  initial_state: [-0.0821803889473885, -1.1344640127119145, 175.93097717027788, 0.0]
  metrics:
    stroke_amplitude_deg: 95.36790543953651
    mean_lift_N: 0.22106280656295085
    mean_lift_gf: 22.542132793864454
    mean_drag_N: 0.10308327946329487
    lift_to_drag: 2.1445069240512984
    lift_coefficient: 1.3441634629681967
    aero_power_W: 1.5503335799452984
    damping_power_W: 0.0
    input_power_W: 1.5503335973137924
    rotation_amplitude_deg: 64.99999994187307
    alpha_midstroke_deg: 25.000000058126925
    flip_phase_deg: -0.02514964968880293
    flip_duration: .nan
    floquet_multipliers:
    - [0.3873384835430431, 0.0]
    - [0.10951381786108845, 0.0]
    stable: true
    periodicity_residual: 2.2026569990957245e-07
  verification: {status: verified, energy_balance_error: 1.1203068814654586e-08}
  stable: true
  collocation_multipliers:
  - [0.38732269098770594, 0.0]
  - [0.10954406933064313, 0.0]
  arclength: 6.837801500000004
  newton_iterations: 2
- parameter: 18.701531915760466
  frequency_hz: 18.7015319158
  initial_state: [-0.1467630162416026, -1.1344640127308476, 177.48723252259504, 0.0]
  metrics:
    stroke_amplitude_deg: 94.49567338299263
    mean_lift_N: 0.22124110789947005
    mean_lift_gf: 22.56031447022888
    mean_drag_N: 0.10316642274197278
    lift_to_drag: 2.1445069240484496
    lift_coefficient: 1.3440028259425418
    aero_power_W: 1.5519204717471595
    damping_power_W: 0.0
    input_power_W: 1.5519204892499303
    rotation_amplitude_deg: 64.99999994185033
    alpha_midstroke_deg: 25.00000005814967
    flip_phase_deg: -0.02466122279809103
    flip_duration: .nan
    floquet_multipliers:
    - [0.4299902813436689, 0.0]
    - [0.10154387170245038, 0.0]
    stable: true
    periodicity_residual: 9.365748462013466e-08
  verification: {status: verified, energy_balance_error: 1.1278136289526344e-08}
  stable: true
  collocation_multipliers:
  - [0.42997191432920373, 0.0]
  - [0.1015269445556978, 0.0]
  arclength: 7.037801500000004
  newton_iterations: 2
- parameter: 18.878814502380905
  frequency_hz: 18.8788145024
  initial_state: [-0.21420288445830707, -1.1344640127439027, 178.5846758043385, 0.0]
  metrics:
    stroke_amplitude_deg: 93.4807210403304
    mean_lift_N: 0.22061131607444126
    mean_lift_gf: 22.4960935767506
    mean_drag_N: 0.10287274599091847
    lift_to_drag: 2.1445069240585517
    lift_coefficient: 1.343837670304672
    aero_power_W: 1.544983761924562
    damping_power_W: 0.0
    input_power_W: 1.5449837791902503
    rotation_amplitude_deg: 64.99999994160187
    alpha_midstroke_deg: 25.000000058398122
    flip_phase_deg: 0.023189683656323415
    flip_duration: .nan
    floquet_multipliers:
    - [0.47405963101032356, 0.0]
    - [0.09525440070615451, 0.0]
    stable: true
    periodicity_residual: 4.8689243164346807e-08
  verification: {status: verified, energy_balance_error: 1.1175320055156016e-08}
  stable: true
  collocation_multipliers:
  - [0.47404276632580017, 0.0]
  - [0.09525941652127694, 0.0]
  arclength: 7.237801500000004
  newton_iterations: 2
- parameter: 19.053058114184896
  frequency_hz: 19.0530581142
  initial_state: [-0.28479216129978013, -1.1344640127496366, 179.07319387425855, 0.0]
  metrics:
    stroke_amplitude_deg: 92.29409190324722
    mean_lift_N: 0.21900630927198766
    mean_lift_gf: 22.33242843091042
    mean_drag_N: 0.10212431902754346
    lift_to_drag: 2.1445069240845616
    lift_coefficient: 1.3436681140266127
    aero_power_W: 1.5278121619251985
    damping_power_W: 0.0
    input_power_W: 1.5278121787296515
    rotation_amplitude_deg: 64.99999994107566
    alpha_midstroke_deg: 25.00000005892434
    flip_phase_deg: -0.0300983901224393
    flip_duration: .nan
    floquet_multipliers:
    - [0.5207704904285265, 0.0]
    - [0.09018794942466007, 0.0]
    stable: true
    periodicity_residual: 5.791307741243695e-07
  verification: {status: verified, energy_balance_error: 1.0999030623155768e-08}
  stable: true
  collocation_multipliers:
  - [0.5207372801477226, 0.0]
  - [0.09018502597894613, 0.0]
  arclength: 7.437801500000004
  newton_iterations: 2
- parameter: 19.22319202120474
  frequency_hz: 19.2231920212
  initial_state: [-0.3588811294590992, -1.1344640127457108, 178.73828783699207, 0.0]
  metrics:
    stroke_amplitude_deg: 90.8947722207321
    mean_lift_N: 0.2161981620166054
    mean_lift_gf: 22.046077102436143
    mean_drag_N: 0.10081485845716695
    lift_to_drag: 2.144506924130248
    lift_coefficient: 1.3434940552336456
    aero_power_W: 1.49815134543288
    damping_power_W: 0.0
    input_power_W: 1.4981513615181696
    rotation_amplitude_deg: 64.99999994019187
    alpha_midstroke_deg: 25.000000059808126
    flip_phase_deg: 0.037048385699356735
    flip_duration: .nan
    floquet_multipliers:
    - [0.5714632556763949, 0.0]
    - [0.08608835202290938, 0.0]
    stable: true
    periodicity_residual: 2.4600776955855615e-07
  verification: {status: verified, energy_balance_error: 1.0736758619954021e-08}
  stable: true
  collocation_multipliers:
  - [0.5714674583405195, 0.0]
  - [0.08611386462453674, 0.0]
  arclength: 7.637801500000005
  newton_iterations: 2
- parameter: 19.38747350252531
  frequency_hz: 19.3874735025
  initial_state: [-0.43688507719749115, -1.1344640127281282, 177.26116184751785, 0.0]
  metrics:
    stroke_amplitude_deg: 89.2219736573763
    mean_lift_N: 0.2118617055585408
    mean_lift_gf: 21.603881606720012
    mean_drag_N: 0.09879273560148061
    lift_to_drag: 2.14450692420512
    lift_coefficient: 1.3433183549952505
    aero_power_W: 1.452905435924161
    damping_power_W: 0.0
    input_power_W: 1.452905452195438
    rotation_amplitude_deg: 64.99999993882237
    alpha_midstroke_deg: 25.000000061177623
    flip_phase_deg: 0.0198561953635758
    flip_duration: .nan
    floquet_multipliers:
    - [0.6278703117767204, 0.0]
    - [0.08282009753601183, 0.0]
    stable: true
    periodicity_residual: 1.145007765160393e-06
  verification: {status: verified, energy_balance_error: 1.1199129969437539e-08}
  stable: true
  collocation_multipliers:
  - [0.6278790383131816, 0.0]
  - [0.08282071077613945, 0.0]
  arclength: 7.837801500000005
  newton_iterations: 3
- parameter: 19.542833747379817
  frequency_hz: 19.5428337474
  initial_state: [-0.5192457389607769, -1.1344640126895311, 174.14290032508728, 0.0]
  metrics:
    stroke_amplitude_deg: 87.18062121818535
    mean_lift_N: 0.20550652598338445
    mean_lift_gf: 20.955833641802702
    mean_drag_N: 0.09582926669663495
    lift_to_drag: 2.1445069243194035
    lift_coefficient: 1.343145914195259
    aero_power_W: 1.3876007282264684
    damping_power_W: 0.0
    input_power_W: 1.3876007437153686
    rotation_amplitude_deg: 64.99999993674747
    alpha_midstroke_deg: 25.00000006325253
    flip_phase_deg: 0.011543136823906638
    flip_duration: .nan
    floquet_multipliers:
    - [0.08034376028917722, 0.0]
    - [0.6925173701681955, 0.0]
    stable: true
    periodicity_residual: 1.1223446733904536e-06
  verification: {status: verified, energy_balance_error: 1.11623608106322e-08}
  stable: true
  collocation_multipliers:
  - [0.6925256339105419, 0.0]
  - [0.08034399772274053, 0.0]
  arclength: 8.037801500000004
  newton_iterations: 3
- parameter: 19.68327843418021
  frequency_hz: 19.6832784342
  initial_state: [-0.6062097322153105, -1.1344640126149526, 168.5565161630434, 0.0]
  metrics:
    stroke_amplitude_deg: 84.6131745256599
    mean_lift_N: 0.1963498749797372
    mean_lift_gf: 20.022115093302727
    mean_drag_N: 0.09155945021058177
    lift_to_drag: 2.1445069244970685
    lift_coefficient: 1.3429886732816938
    aero_power_W: 1.2954605749014638
    damping_power_W: 0.0
    input_power_W: 1.2954605892296578
    rotation_amplitude_deg: 64.99999993355787
    alpha_midstroke_deg: 25.000000066442126
    flip_phase_deg: -0.016158467569792025
    flip_duration: .nan
    floquet_multipliers:
    - [0.07873666614306551, 0.0]
    - [0.769403007797844, 0.0]
    stable: true
    periodicity_residual: 2.3650606771971597e-07
  verification: {status: verified, energy_balance_error: 1.1060308652963541e-08}
  stable: true
  collocation_multipliers:
  - [0.7694506538425351, 0.0]
  - [0.07874831087278494, 0.0]
  arclength: 8.237801500000003
  newton_iterations: 3
- parameter: 19.795640749038437
  frequency_hz: 19.795640749
  initial_state: [-0.6967432955055897, -1.1344640124701304, 159.0871670604852, 0.0]
  metrics:
    stroke_amplitude_deg: 81.25260160038317
    mean_lift_N: 0.1831208432300026
    mean_lift_gf: 18.673129277582316
    mean_drag_N: 0.08539065139570477
    lift_to_drag: 2.144506924785138
    lift_coefficient: 1.3428783512807958
    aero_power_W: 1.1663329628678856
    damping_power_W: 0.0
    input_power_W: 1.166332975731131
    rotation_amplitude_deg: 64.99999992842612
    alpha_midstroke_deg: 25.000000071573876
    flip_phase_deg: -0.009403691869372807
    flip_duration: .nan
    floquet_multipliers:
    - [0.07828546935126535, 0.0]
    - [0.8649913417685702, 0.0]
    stable: true
    periodicity_residual: 6.214014060657932e-09
  verification: {status: verified, energy_balance_error: 1.1028793342398846e-08}
  stable: true
  collocation_multipliers:
  - [0.8649935373446676, 0.0]
  - [0.07828584423805429, 0.0]
  arclength: 8.437801500000003
  newton_iterations: 3
- parameter: 19.850088977923306
  frequency_hz: 19.8500889779
  initial_state: [-0.7836808191075539, -1.1344640121730358, 143.79392583891413, 0.0]
  metrics:
    stroke_amplitude_deg: 76.756950924611
    mean_lift_N: 0.1643202699534365
    mean_lift_gf: 16.75600433924291
    mean_drag_N: 0.07662380009914392
    lift_to_drag: 2.144506925274153
    lift_coefficient: 1.342899048332408
    aero_power_W: 0.9910420955021754
    damping_power_W: 0.0
    input_power_W: 0.9910421063230269
    rotation_amplitude_deg: 64.99999991975868
    alpha_midstroke_deg: 25.00000008024132
    flip_phase_deg: -0.03252506752940482
    flip_duration: .nan
    floquet_multipliers:
    - [0.07966989432317007, 0.0]
    - [0.9864979272996123, 0.0]
    stable: true
    periodicity_residual: 1.382297203006282e-07
  verification: {status: verified, energy_balance_error: 1.0918659741188899e-08}
  stable: true
  collocation_multipliers:
  - [0.986595846505138, 0.0]
  - [0.07968352414934565, 0.0]
  arclength: 8.637801500000002
  newton_iterations: 3
- parameter: 19.81012855516723
  frequency_hz: 19.8101285552
  initial_state: [-0.8449882600477696, -1.134464011602956, 123.70356842098636, 0.0]
  metrics:
    stroke_amplitude_deg: 71.45672330102485
    mean_lift_N: 0.1418674456633027
    mean_lift_gf: 14.466453443663504
    mean_drag_N: 0.06615387618543972
    lift_to_drag: 2.14450692602843
    lift_coefficient: 1.3431809939164847
    aero_power_W: 0.7948375836325051
    damping_power_W: 0.0
    input_power_W: 0.7948375922963
    rotation_amplitude_deg: 64.99999990644832
    alpha_midstroke_deg: 25.000000093551673
    flip_phase_deg: -0.03685093475833917
    flip_duration: .nan
    floquet_multipliers:
    - [0.0835195526676562, 0.0]
    - [1.1217029731682182, 0.0]
    stable: false
    periodicity_residual: 4.087778691571386e-08
  verification: {status: verified, energy_balance_error: 1.0900081963522147e-08}
  stable: false
  collocation_multipliers:
  - [1.1216398397944713, 0.0]
  - [0.08351227864501287, 0.0]
  arclength: 8.837801500000001
  newton_iterations: 3
- parameter: 19.697824046629414
  frequency_hz: 19.6978240466
  initial_state: [-0.8694327132943761, -1.1344640107147546, 104.36424159176975, 0.0]
  metrics:
    stroke_amplitude_deg: 66.4748701146485
    mean_lift_N: 0.12143600443968752
    mean_lift_gf: 12.383026256640903
    mean_drag_N: 0.056626538675724265
    lift_to_drag: 2.1445069269569714
    lift_coefficient: 1.3437192478594
    aero_power_W: 0.6294693072636894
    damping_power_W: 0.0
    input_power_W: 0.6294693140031055
    rotation_amplitude_deg: 64.99999989010699
    alpha_midstroke_deg: 25.00000010989301
    flip_phase_deg: -8.276563558414683e-05
    flip_duration: .nan
    floquet_multipliers:
    - [0.08914228611631625, 0.0]
    - [1.2395827503593142, 0.0]
    stable: false
    periodicity_residual: 5.955805967008659e-07
  verification: {status: verified, energy_balance_error: 1.0706504471819871e-08}
  stable: false
  collocation_multipliers:
  - [1.2395740567923637, 0.0]
  - [0.08914183086600325, 0.0]
  arclength: 9.0378015
  newton_iterations: 3
- parameter: 19.552362302552662
  frequency_hz: 19.5523623026
  initial_state: [-0.8689005607044944, -1.134464009416339, 87.53892010372827, 0.0]
  metrics:
    stroke_amplitude_deg: 61.98557984320144
    mean_lift_N: 0.10409044102431124
    mean_lift_gf: 10.614271032851304
    mean_drag_N: 0.048538169620121314
    lift_to_drag: 2.1445069280313556
    lift_coefficient: 1.3444467676702396
    aero_power_W: 0.49963584682842205
    damping_power_W: 0.0
    input_power_W: 0.4996358521504482
    rotation_amplitude_deg: 64.99999987125165
    alpha_midstroke_deg: 25.000000128748354
    flip_phase_deg: 0.030066286544241795
    flip_duration: .nan
    floquet_multipliers:
    - [0.09603737697231729, 0.0]
    - [1.335133701773596, 0.0]
    stable: false
    periodicity_residual: 2.7838200062062764e-08
  verification: {status: verified, energy_balance_error: 1.065180997361046e-08}
  stable: false
  collocation_multipliers:
  - [1.3351168262305642, 0.0]
  - [0.09603583707134722, 0.0]
  arclength: 9.2378015
  newton_iterations: 3
- parameter: 19.391502066736287
  frequency_hz: 19.3915020667
  initial_state: [-0.8525431956092594, -1.134464007488502, 72.94535351040868, 0.0]
  metrics:
    stroke_amplitude_deg: 57.811327853947304
    mean_lift_N: 0.08911927539648516
    mean_lift_gf: 9.08763700106409
    mean_drag_N: 0.04155700043636071
    lift_to_drag: 2.1445069292948626
    lift_coefficient: 1.345350445206898
    aero_power_W: 0.39595964156295294
    damping_power_W: 0.0
    input_power_W: 0.3959596457555682
    rotation_amplitude_deg: 64.9999998491455
    alpha_midstroke_deg: 25.000000150854508
    flip_phase_deg: 0.008214902381540197
    flip_duration: .nan
    floquet_multipliers:
    - [0.10436542967644691, 0.0]
    - [1.4108475150933733, 0.0]
    stable: false
    periodicity_residual: 3.665694783445826e-09
  verification: {status: verified, energy_balance_error: 1.0588491276609077e-08}
  stable: false
  collocation_multipliers:
  - [1.4108404082478614, 0.0]
  - [0.10436481113483653, 0.0]
  arclength: 9.437801499999999
  newton_iterations: 3
- parameter: 19.222931608034973
  frequency_hz: 19.222931608
  initial_state: [-0.8247881929963284, -1.1344640045159406, 60.13873340204941, 0.0]
  metrics:
    stroke_amplitude_deg: 53.789949476431026
    mean_lift_N: 0.07587811773164208
    mean_lift_gf: 7.737414686120344
    mean_drag_N: 0.03538254721440488
    lift_to_drag: 2.1445069308280527
    lift_coefficient: 1.3464418623846064
    aero_power_W: 0.31123975292202516
    damping_power_W: 0.0
    input_power_W: 0.3112397561930457
    rotation_amplitude_deg: 64.99999982242491
    alpha_midstroke_deg: 25.000000177575085
    flip_phase_deg: -0.029570520278483427
    flip_duration: .nan
    floquet_multipliers:
    - [0.11469815142838735, 0.0]
    - [1.466735983251861, 0.0]
    stable: false
    periodicity_residual: 2.007112160158264e-07
  verification: {status: verified, energy_balance_error: 1.0509648913526976e-08}
  stable: false
  collocation_multipliers:
  - [1.466698713453937, 0.0]
  - [0.11469505627974463, 0.0]
  arclength: 9.637801499999998
  newton_iterations: 3
- parameter: 19.05076082063509
  frequency_hz: 19.0507608206
  initial_state: [-0.7873743090567655, -1.1344639996648411, 48.73526041615127, 0.0]
  metrics:
    stroke_amplitude_deg: 49.77508714737604
    mean_lift_N: 0.06387789131857517
    mean_lift_gf: 6.513732142839316
    mean_drag_N: 0.029786749738397945
    lift_to_drag: 2.1445069327665016
    lift_coefficient: 1.3477658100536019
    aero_power_W: 0.2405760319013728
    damping_power_W: 0.0
    input_power_W: 0.2405760344160617
    rotation_amplitude_deg: 64.99999978879464
    alpha_midstroke_deg: 25.000000211205354
    flip_phase_deg: -0.02259125583453355
    flip_duration: .nan
    floquet_multipliers:
    - [0.1281920645378698, 0.0]
    - [1.4990812958147026, 0.0]
    stable: false
    periodicity_residual: 4.1489125584080633e-07
  verification: {status: verified, energy_balance_error: 1.0452782246825657e-08}
  stable: false
  collocation_multipliers:
  - [1.499093657957399, 0.0]
  - [0.12819358784879364, 0.0]
  arclength: 9.837801499999998
  newton_iterations: 3
- parameter: 18.878160502937373
  frequency_hz: 18.8781605029
  initial_state: [-0.7399491471078878, -1.1344639910113141, 38.38066432428605, 0.0]
  metrics:
    stroke_amplitude_deg: 45.589340768623025
    mean_lift_N: 0.05268392278451621
    mean_lift_gf: 5.372265022664846
    mean_drag_N: 0.024566916485820472
    lift_to_drag: 2.144506935370758
    lift_coefficient: 1.3494124193786707
    aero_power_W: 0.18036540456905337
    damping_power_W: 0.0
    input_power_W: 0.18036540645383042
    rotation_amplitude_deg: 64.99999974387154
    alpha_midstroke_deg: 25.000000256128477
    flip_phase_deg: -0.014251736514650106
    flip_duration: .nan
    floquet_multipliers:
    - [0.14739219448765017, 0.0]
    - [1.4977838095203055, 0.0]
    stable: false
    periodicity_residual: 5.5758585938424e-07
  verification: {status: verified, energy_balance_error: 1.0449770239789648e-08}
  stable: false
  collocation_multipliers:
  - [1.497832885118275, 0.0]
  - [0.14739672185402464, 0.0]
  arclength: 10.037801499999997
  newton_iterations: 3
- parameter: 18.70978377683049
  frequency_hz: 18.7097837768
  initial_state: [-0.6787779956372116, -1.1344639728387225, 28.626601559595983, 0.0]
  metrics:
    stroke_amplitude_deg: 40.904385121487465
    mean_lift_N: 0.041726639108185776
    mean_lift_gf: 4.254933041169592
    mean_drag_N: 0.019457451194970492
    lift_to_drag: 2.1445069392733
    lift_coefficient: 1.3516016161419773
    aero_power_W: 0.12730066679161878
    damping_power_W: 0.0
    input_power_W: 0.12730066812138752
    rotation_amplitude_deg: 64.99999967705389
    alpha_midstroke_deg: 25.000000322946104
    flip_phase_deg: 0.0066050575229878354
    flip_duration: .nan
    floquet_multipliers:
    - [0.1796404796100044, 0.0]
    - [1.4352929988381566, 0.0]
    stable: false
    periodicity_residual: 3.517722554380921e-07
  verification: {status: verified, energy_balance_error: 1.0445889712836079e-08}
  stable: false
  collocation_multipliers:
  - [1.435244509265099, 0.0]
  - [0.17963432457379724, 0.0]
  arclength: 10.237801499999996
  newton_iterations: 3
- parameter: 18.56517376747481
  frequency_hz: 18.5651737675
  initial_state: [-0.5845769534776551, -1.1344639123858498, 18.19263461724093, 0.0]
  metrics:
    stroke_amplitude_deg: 34.47988718613834
    mean_lift_N: 0.029270754451857745
    mean_lift_gf: 2.9847862880655214
    mean_drag_N: 0.013649176790629486
    lift_to_drag: 2.144506947258012
    lift_coefficient: 1.3552417687640967
    aero_power_W: 0.0749653344092829
    damping_power_W: 0.0
    input_power_W: 0.07496533519289178
    rotation_amplitude_deg: 64.99999954185766
    alpha_midstroke_deg: 25.000000458142335
    flip_phase_deg: 0.03262643668975067
    flip_duration: 0.00025
    floquet_multipliers:
    - [0.270942608269535, 0.0]
    - [1.177395318929369, 0.0]
    stable: false
    periodicity_residual: 3.572430787893466e-07
  verification: {status: verified, energy_balance_error: 1.0452949808016048e-08}
  stable: false
  collocation_multipliers:
  - [1.1773789889755677, 0.0]
  - [0.27093895400427925, 0.0]
  arclength: 10.437801499999996
  newton_iterations: 4
- parameter: 18.595922232993917
  frequency_hz: 18.595922233
  initial_state: [-0.4891069464539149, -1.1344637435072744, 11.143528208633823, 0.0]
  metrics:
    stroke_amplitude_deg: 28.47575547501082
    mean_lift_N: 0.020091231626602292
    mean_lift_gf: 2.048735462834127
    mean_drag_N: 0.009368694999004244
    lift_to_drag: 2.1445069594791693
    lift_coefficient: 1.3593559084094344
    aero_power_W: 0.04274484900871538
    damping_power_W: 0.0
    input_power_W: 0.04274484946237426
    rotation_amplitude_deg: 64.99999933772766
    alpha_midstroke_deg: 25.000000662272345
    flip_phase_deg: 0.023910158994759494
    flip_duration: .nan
    floquet_multipliers:
    - [0.5509951736349168, 0.29263182254248693]
    - [0.5509951736349168, -0.29263182254248693]
    stable: true
    periodicity_residual: 3.7961442014016516e-08
  verification: {status: verified, energy_balance_error: 1.0613182336589033e-08}
  stable: true
  collocation_multipliers:
  - [0.5509778805337612, 0.2926283810520179]
  - [0.5509778805337612, -0.2926283810520179]
  arclength: 10.537801499999995
  newton_iterations: 5
- parameter: 18.712310019531696
  frequency_hz: 18.7123100195
  initial_state: [-0.43896458764287244, -1.1344635413158004, 8.428395865000509, 0.0]
  metrics:
    stroke_amplitude_deg: 25.438898424649825
    mean_lift_N: 0.016263823711451013
    mean_lift_gf: 1.658448472358146
    mean_drag_N: 0.007583945377286429
    lift_to_drag: 2.1445069686499094
    lift_coefficient: 1.3617074662317683
    aero_power_W: 0.031180486537606963
    damping_power_W: 0.0
    input_power_W: 0.03118048687181545
    rotation_amplitude_deg: 64.99999918605432
    alpha_midstroke_deg: 25.000000813945682
    flip_phase_deg: 0.019717830781606622
    flip_duration: .nan
    floquet_multipliers:
    - [0.41659579781069755, 0.5068371609057825]
    - [0.41659579781069755, -0.5068371609057825]
    stable: true
    periodicity_residual: 1.1051184088052374e-07
  verification: {status: verified, energy_balance_error: 1.0718514070921078e-08}
  stable: true
  collocation_multipliers:
  - [0.4165948925415355, 0.5068400338234056]
  - [0.4165948925415355, -0.5068400338234056]
  arclength: 10.667801499999996
  newton_iterations: 3
- parameter: 18.87426484379391
  frequency_hz: 18.8742648438
  initial_state: [-0.398813902828651, -1.1344632523048628, 6.63902458992359, 0.0]
  metrics:
    stroke_amplitude_deg: 23.04559116721877
    mean_lift_N: 0.013599365486615148
    mean_lift_gf: 1.3867493472913939
    mean_drag_N: 0.006341488102211971
    lift_to_drag: 2.1445069780816213
    lift_coefficient: 1.3636892627015715
    aero_power_W: 0.02387255294632967
    damping_power_W: 0.0
    input_power_W: 0.023872553207744875
    rotation_amplitude_deg: 64.99999903100787
    alpha_midstroke_deg: 25.000000968992126
    flip_phase_deg: 0.0004921921686547243
    flip_duration: .nan
    floquet_multipliers:
    - [0.28454602733605106, 0.620479988200872]
    - [0.28454602733605106, -0.620479988200872]
    stable: true
    periodicity_residual: 8.50814268236547e-09
  verification: {status: verified, energy_balance_error: 1.0950450217027541e-08}
  stable: true
  collocation_multipliers:
  - [0.28454677012941654, 0.6204823782764218]
  - [0.28454677012941654, -0.6204823782764218]
  arclength: 10.836801499999996
  newton_iterations: 3
- parameter: 19.070122668778314
  frequency_hz: 19.0701226688
  initial_state: [-0.3652281161047162, -1.1344628493713387, 5.3688456887906915, 0.0]
  metrics:
    stroke_amplitude_deg: 21.063676806727994
    mean_lift_N: 0.011612536088500961
    mean_lift_gf: 1.1841491323235724
    mean_drag_N: 0.005415014338423259
    lift_to_drag: 2.1445069879320564
    lift_coefficient: 1.3654138680412748
    aero_power_W: 0.018858679454814477
    damping_power_W: 0.0
    input_power_W: 0.018858679666362926
    rotation_amplitude_deg: 64.99999886985798
    alpha_midstroke_deg: 25.000001130142028
    flip_phase_deg: 0.019532075639028437
    flip_duration: .nan
    floquet_multipliers:
    - [0.15662456534039804, 0.6877926692398034]
    - [0.15662456534039804, -0.6877926692398034]
    stable: true
    periodicity_residual: 5.412981128710573e-08
  verification: {status: verified, energy_balance_error: 1.1217564147647918e-08}
  stable: true
  collocation_multipliers:
  - [0.15662122672287143, 0.6877838350100157]
  - [0.15662122672287143, -0.6877838350100157]
  arclength: 11.036801499999996
  newton_iterations: 3
- parameter: 19.267680846679866
  frequency_hz: 19.2676808467
  initial_state: [-0.3393757783277952, -1.13446236834724, 4.516419945590169, 0.0]
  metrics:
    stroke_amplitude_deg: 19.54809360995678
    mean_lift_N: 0.010220098753336054
    mean_lift_gf: 1.0421600397012285
    mean_drag_N: 0.004765710145534893
    lift_to_drag: 2.144506997118049
    lift_coefficient: 1.3667842176939162
    aero_power_W: 0.015584788795283822
    damping_power_W: 0.0
    input_power_W: 0.015584788915797471
    rotation_amplitude_deg: 64.99999872013126
    alpha_midstroke_deg: 25.000001279868737
    flip_phase_deg: -0.003305035327199165
    flip_duration: .nan
    floquet_multipliers:
    - [0.047379031427434895, 0.7217852183913567]
    - [0.047379031427434895, -0.7217852183913567]
    stable: true
    periodicity_residual: 8.097685395941952e-08
  verification: {status: verified, energy_balance_error: 7.732773928356428e-09}
  stable: true
  collocation_multipliers:
  - [0.04734088030117342, 0.7217886773253134]
  - [0.04734088030117342, -0.7217886773253134]
  arclength: 11.236801499999995
  newton_iterations: 2
- parameter: 19.4660591461257
  frequency_hz: 19.4660591461
  initial_state: [-0.318230250339819, -1.1344617992484738, 3.893084612409262, 0.0]
  metrics:
    stroke_amplitude_deg: 18.313825299285938
    mean_lift_N: 0.009163592501553887
    mean_lift_gf: 0.934426384295747
    mean_drag_N: 0.004273053189443763
    lift_to_drag: 2.14450700594877
    lift_coefficient: 1.3679307998671788
    aero_power_W: 0.013241900685863164
    damping_power_W: 0.0
    input_power_W: 0.013241900833003747
    rotation_amplitude_deg: 64.99999857657305
    alpha_midstroke_deg: 25.00000142342695
    flip_phase_deg: 0.019728768667427298
    flip_duration: .nan
    floquet_multipliers:
    - [-0.048598379888421556, 0.7366815851780982]
    - [-0.048598379888421556, -0.7366815851780982]
    stable: true
    periodicity_residual: 8.238494028230817e-08
  verification: {status: verified, energy_balance_error: 1.1111741777843831e-08}
  stable: true
  collocation_multipliers:
  - [-0.048611722837289484, 0.7366955766187289]
  - [-0.048611722837289484, -0.7366955766187289]
  arclength: 11.436801499999994
  newton_iterations: 2
- parameter: 19.664901301929657
  frequency_hz: 19.6649013019
  initial_state: [-0.30030737244678196, -1.1344611326199845, 3.4131177051452286, 0.0]
  metrics:
    stroke_amplitude_deg: 17.270911685247846
    mean_lift_N: 0.008323001751794668
    mean_lift_gf: 0.8487099826948722
    mean_drag_N: 0.0038810792854565433
    lift_to_drag: 2.1445070145779326
    lift_coefficient: 1.368921322931242
    aero_power_W: 0.01146990466613581
    damping_power_W: 0.0
    input_power_W: 0.011469904801096546
    rotation_amplitude_deg: 64.99999843663849
    alpha_midstroke_deg: 25.00000156336151
    flip_phase_deg: -0.020989597324787942
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.13419013571358512, 0.7390671726958655]
    - [-0.13419013571358512, -0.7390671726958655]
    stable: true
    periodicity_residual: 2.8012219090228368e-08
  verification: {status: verified, energy_balance_error: 1.1766508909258902e-08}
  stable: true
  collocation_multipliers:
  - [-0.13419743264768935, 0.7390786909970556]
  - [-0.13419743264768935, -0.7390786909970556]
  arclength: 11.636801499999994
  newton_iterations: 2
- parameter: 19.864033512437754
  frequency_hz: 19.8640335124
  initial_state: [-0.28475279337426046, -1.1344603589116513, 3.0303941877524716, 0.0]
  metrics:
    stroke_amplitude_deg: 16.36792008641456
    mean_lift_N: 0.007632465636899675
    mean_lift_gf: 0.7782948954943508
    mean_drag_N: 0.003559077006845503
    lift_to_drag: 2.1445070230903815
    lift_coefficient: 1.3697949423683151
    aero_power_W: 0.010078391018915871
    damping_power_W: 0.0
    input_power_W: 0.010078391140777037
    rotation_amplitude_deg: 64.99999829888313
    alpha_midstroke_deg: 25.00000170111687
    flip_phase_deg: 0.014795388533420217
    flip_duration: .nan
    floquet_multipliers:
    - [-0.21120164052301954, 0.732638557178592]
    - [-0.21120164052301954, -0.732638557178592]
    stable: true
    periodicity_residual: 4.4197867359641657e-08
  verification: {status: verified, energy_balance_error: 1.2091331200956499e-08}
  stable: true
  collocation_multipliers:
  - [-0.21120443674981582, 0.7326371682599707]
  - [-0.21120443674981582, -0.7326371682599707]
  arclength: 11.836801499999993
  newton_iterations: 2
- parameter: 20.063360015893675
  frequency_hz: 20.0633600159
  initial_state: [-0.27102313814320833, -1.1344594682404303, 2.7173288902405925, 0.0]
  metrics:
    stroke_amplitude_deg: 15.572326871697005
    mean_lift_N: 0.007051877959589444
    mean_lift_gf: 0.7190914287335067
    mean_drag_N: 0.0032883445266851806
    lift_to_drag: 2.144507031536047
    lift_coefficient: 1.3705756258485118
    aero_power_W: 0.00895526394801582
    damping_power_W: 0.0
    input_power_W: 0.008955264058719404
    rotation_amplitude_deg: 64.99999816240401
    alpha_midstroke_deg: 25.000001837595985
    flip_phase_deg: 0.022879203787408885
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.2808824185350332, 0.7197227731499577]
    - [-0.2808824185350332, -0.7197227731499577]
    stable: true
    periodicity_residual: 2.5087321686432107e-08
  verification: {status: verified, energy_balance_error: 1.2361844690130606e-08}
  stable: true
  collocation_multipliers:
  - [-0.2808827708415389, 0.7197174752832619]
  - [-0.2808827708415389, -0.7197174752832619]
  arclength: 12.036801499999992
  newton_iterations: 2
- parameter: 20.262823360689055
  frequency_hz: 20.2628233607
  initial_state: [-0.2587485981977227, -1.1344584503188035, 2.456191625045175, 0.0]
  metrics:
    stroke_amplitude_deg: 14.862083999582037
    mean_lift_N: 0.006555014737291313
    mean_lift_gf: 0.6684254803925207
    mean_drag_N: 0.0030566534010726463
    lift_to_drag: 2.1445070399512796
    lift_coefficient: 1.371282404327385
    aero_power_W: 0.00802947675659553
    damping_power_W: 0.0
    input_power_W: 0.008029476857961015
    rotation_amplitude_deg: 64.99999802659588
    alpha_midstroke_deg: 25.000001973404117
    flip_phase_deg: 0.00040566887401927154
    flip_duration: .nan
    floquet_multipliers:
    - [-0.3441595905062071, 0.7019006517744515]
    - [-0.3441595905062071, -0.7019006517744515]
    stable: true
    periodicity_residual: 6.763195574529641e-09
  verification: {status: verified, energy_balance_error: 1.2624170570877251e-08}
  stable: true
  collocation_multipliers:
  - [-0.3441591369825153, 0.7018964015072786]
  - [-0.3441591369825153, -0.7018964015072786]
  arclength: 12.236801499999991
  newton_iterations: 2
- parameter: 20.462386832162018
  frequency_hz: 20.4623868322
  initial_state: [-0.24766464102281377, -1.134457294413321, 2.2349632422936274, 0.0]
  metrics:
    stroke_amplitude_deg: 14.221502035107406
    mean_lift_N: 0.006123805847214122
    mean_lift_gf: 0.6244544107533277
    mean_drag_N: 0.00285557739357875
    lift_to_drag: 2.144507048201368
    lift_coefficient: 1.3719253079397724
    aero_power_W: 0.007253477652492101
    damping_power_W: 0.0
    input_power_W: 0.007253477745973739
    rotation_amplitude_deg: 64.99999789103514
    alpha_midstroke_deg: 25.000002108964868
    flip_phase_deg: 0.02451212017235053
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.4017540160572173, 0.6803049037564197]
    - [-0.4017540160572173, -0.6803049037564197]
    stable: true
    periodicity_residual: 1.880090464839211e-09
  verification: {status: verified, energy_balance_error: 1.2887836911171379e-08}
  stable: true
  collocation_multipliers:
  - [-0.40175466829436024, 0.6803042558866677]
  - [-0.40175466829436024, -0.6803042558866677]
  arclength: 12.43680149999999
  newton_iterations: 2
- parameter: 20.662025798864356
  frequency_hz: 20.6620257989
  initial_state: [-0.2375746932095238, -1.134455989319096, 2.0451554969765215, 0.0]
  metrics:
    stroke_amplitude_deg: 13.638937357413328
    mean_lift_N: 0.005745288012944488
    mean_lift_gf: 0.5858563335027239
    mean_drag_N: 0.00267907162849841
    lift_to_drag: 2.144507056783942
    lift_coefficient: 1.3725162900182222
    aero_power_W: 0.006594075871617862
    damping_power_W: 0.0
    input_power_W: 0.006594075958354389
    rotation_amplitude_deg: 64.99999775541289
    alpha_midstroke_deg: 25.0000022445871
    flip_phase_deg: -0.014142887340193224
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.45424824518279683, 0.6557793452232493]
    - [-0.45424824518279683, -0.6557793452232493]
    stable: true
    periodicity_residual: 1.3987406076203423e-09
  verification: {status: verified, energy_balance_error: 1.3153704663128469e-08}
  stable: true
  collocation_multipliers:
  - [-0.4542492981584502, 0.6557799245671047]
  - [-0.4542492981584502, -0.6557799245671047]
  arclength: 12.63680149999999
  newton_iterations: 2
- parameter: 20.861723085411285
  frequency_hz: 20.8617230854
  initial_state: [-0.22832821443770995, -1.1344545233392145, 1.8805752752136013, 0.0]
  metrics:
    stroke_amplitude_deg: 13.105512865706535
    mean_lift_N: 0.005409859411982426
    mean_lift_gf: 0.5516521352329721
    mean_drag_N: 0.002522658703107578
    lift_to_drag: 2.144507065231695
    lift_coefficient: 1.3730620228717185
    aero_power_W: 0.0060273175925059964
    damping_power_W: 0.0
    input_power_W: 0.006027317673400534
    rotation_amplitude_deg: 64.9999976194981
    alpha_midstroke_deg: 25.000002380501897
    flip_phase_deg: 0.017011698488546386
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.5021260876502818, 0.6289719349990994]
    - [-0.5021260876502818, -0.6289719349990994]
    stable: true
    periodicity_residual: 7.138806435074646e-09
  verification: {status: verified, energy_balance_error: 1.3421316409669045e-08}
  stable: true
  collocation_multipliers:
  - [-0.5021285515501361, 0.6289750812699308]
  - [-0.5021285515501361, -0.6289750812699308]
  arclength: 12.83680149999999
  newton_iterations: 2
- parameter: 21.061466333678503
  frequency_hz: 21.0614663337
  initial_state: [-0.2198070696038035, -1.1344528842664758, 1.736582448907671, 0.0]
  metrics:
    stroke_amplitude_deg: 12.614275518389823
    mean_lift_N: 0.005110220594595617
    mean_lift_gf: 0.5210974792202859
    mean_drag_N: 0.002382934827953791
    lift_to_drag: 2.144507073650741
    lift_coefficient: 1.373568699183
    aero_power_W: 0.005535437642261589
    damping_power_W: 0.0
    input_power_W: 0.005535437718048213
    rotation_amplitude_deg: 64.99999748311292
    alpha_midstroke_deg: 25.000002516887086
    flip_phase_deg: 0.015064158423947973
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.5457981917378762, 0.6003927787666684]
    - [-0.5457981917378762, -0.6003927787666684]
    stable: true
    periodicity_residual: 1.607075081476487e-08
  verification: {status: verified, energy_balance_error: 1.3691170845893947e-08}
  stable: true
  collocation_multipliers:
  - [-0.5458030347565292, 0.6003981287301735]
  - [-0.5458030347565292, -0.6003981287301735]
  arclength: 13.036801499999989
  newton_iterations: 2
- parameter: 21.261246417651183
  frequency_hz: 21.2612464177
  initial_state: [-0.21191667211698761, -1.1344510593738308, 1.6096233527004538, 0.0]
  metrics:
    stroke_amplitude_deg: 12.159675596104034
    mean_lift_N: 0.004840701575178199
    mean_lift_gf: 0.49361418783970046
    mean_drag_N: 0.002257256045122853
    lift_to_drag: 2.144507082232552
    lift_coefficient: 1.3740402710190005
    aero_power_W: 0.00510495870510893
    damping_power_W: 0.0
    input_power_W: 0.005104958776390823
    rotation_amplitude_deg: 64.99999734611859
    alpha_midstroke_deg: 25.000002653881413
    flip_phase_deg: -0.0180966962753792
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.5856190269364068, 0.570446886541794]
    - [-0.5856190269364068, -0.570446886541794]
    stable: true
    periodicity_residual: 2.3974319909890173e-08
  verification: {status: verified, energy_balance_error: 1.3963265099120154e-08}
  stable: true
  collocation_multipliers:
  - [-0.5856223588497227, 0.5704501557278092]
  - [-0.5856223588497227, -0.5704501557278092]
  arclength: 13.236801499999988
  newton_iterations: 2
- parameter: 21.461056448694567
  frequency_hz: 21.4610564487
  initial_state: [-0.20457999651680886, -1.1344490354047636, 1.4969252765258936, 0.0]
  metrics:
    stroke_amplitude_deg: 11.737196905900127
    mean_lift_N: 0.0045968170798946885
    mean_lift_gf: 0.468744890446247
    mean_drag_N: 0.0021435308372504316
    lift_to_drag: 2.14450709082924
    lift_coefficient: 1.3744812468457117
    aero_power_W: 0.004725458112369236
    damping_power_W: 0.0
    input_power_W: 0.004725458179646279
    rotation_amplitude_deg: 64.99999720840394
    alpha_midstroke_deg: 25.00000279159606
    flip_phase_deg: 0.016668845787468516
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.6218993540795541, 0.5394654914623943]
    - [-0.6218993540795541, -0.5394654914623943]
    stable: true
    periodicity_residual: 2.5050815181699255e-08
  verification: {status: verified, energy_balance_error: 1.4237146936089372e-08}
  stable: true
  collocation_multipliers:
  - [-0.6218995813250209, 0.5394652959019107]
  - [-0.6218995813250209, -0.5394652959019107]
  arclength: 13.436801499999987
  newton_iterations: 2
- parameter: 21.660891128250565
  frequency_hz: 21.6608911283
  initial_state: [-0.1977333961040045, -1.134446798549098, 1.39628938804929, 0.0]
  metrics:
    stroke_amplitude_deg: 11.343118597538666
    mean_lift_N: 0.004374962796411823
    mean_lift_gf: 0.4461220494676391
    mean_drag_N: 0.002040078485865735
    lift_to_drag: 2.144507099468405
    lift_coefficient: 1.3748944240245335
    aero_power_W: 0.004388740887087804
    damping_power_W: 0.0
    input_power_W: 0.004388740950781897
    rotation_amplitude_deg: 64.99999706988163
    alpha_midstroke_deg: 25.000002930118363
    flip_phase_deg: -0.014136224583004087
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.654914210272832, 0.5077185226234214]
    - [-0.654914210272832, -0.5077185226234214]
    stable: true
    periodicity_residual: 2.2371333585926067e-08
  verification: {status: verified, energy_balance_error: 1.4513067441585204e-08}
  stable: true
  collocation_multipliers:
  - [-0.6549118227552362, 0.5077163589235011]
  - [-0.6549118227552362, -0.5077163589235011]
  arclength: 13.636801499999986
  newton_iterations: 2
- parameter: 21.86074631456604
  frequency_hz: 21.8607463146
  initial_state: [-0.19132362608902076, -1.1344443344365813, 1.3059479843130566, 0.0]
  metrics:
    stroke_amplitude_deg: 10.97432735269536
    mean_lift_N: 0.004172203154635961
    mean_lift_gf: 0.4254463200619948
    mean_drag_N: 0.0019455301121402107
    lift_to_drag: 2.144507108166146
    lift_coefficient: 1.3752834860450336
    aero_power_W: 0.004088271024859671
    damping_power_W: 0.0
    input_power_W: 0.004088271085330536
    rotation_amplitude_deg: 64.99999693047803
    alpha_midstroke_deg: 25.00000306952196
    flip_phase_deg: -0.017725147766164007
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.6849087552706614, 0.47543007745910143]
    - [-0.6849087552706614, -0.47543007745910143]
    stable: true
    periodicity_residual: 1.5194797543629977e-08
  verification: {status: verified, energy_balance_error: 1.479130518308726e-08}
  stable: true
  collocation_multipliers:
  - [-0.6849046182572569, 0.47542675533478124]
  - [-0.6849046182572569, -0.47542675533478124]
  arclength: 13.836801499999986
  newton_iterations: 2
- parameter: 22.06061872402782
  frequency_hz: 22.060618724
  initial_state: [-0.18530565763231494, -1.1344416281254444, 1.2244626084794208, 0.0]
  metrics:
    stroke_amplitude_deg: 10.628199254132486
    mean_lift_N: 0.0039861187791781615
    mean_lift_gf: 0.40647099459837577
    mean_drag_N: 0.0018587575428009656
    lift_to_drag: 2.1445071169268646
    lift_coefficient: 1.3756503208236783
    aero_power_W: 0.0038187697265727816
    damping_power_W: 0.0
    input_power_W: 0.0038187697841292165
    rotation_amplitude_deg: 64.99999679013291
    alpha_midstroke_deg: 25.00000320986709
    flip_phase_deg: -0.0077452389983174155
    flip_duration: .nan
    floquet_multipliers:
    - [-0.7121041433807356, 0.4427864494171715]
    - [-0.7121041433807356, -0.4427864494171715]
    stable: true
    periodicity_residual: 9.189234881629284e-09
  verification: {status: verified, energy_balance_error: 1.5071983421930324e-08}
  stable: true
  collocation_multipliers:
  - [-0.7120989403842165, 0.4427826262455645]
  - [-0.7120989403842165, -0.4427826262455645]
  arclength: 14.036801499999985
  newton_iterations: 2
- parameter: 22.26050572072368
  frequency_hz: 22.2605057207
  initial_state: [-0.17964104475192172, -1.1344386640904809, 1.1506500790084315, 0.0]
  metrics:
    stroke_amplitude_deg: 10.30249598385752
    mean_lift_N: 0.003814694755802982
    mean_lift_gf: 0.38899060900541793
    mean_drag_N: 0.0017788212079092541
    lift_to_drag: 2.1445071257535777
    lift_coefficient: 1.3759967324509463
    aero_power_W: 0.003575925863172974
    damping_power_W: 0.0
    input_power_W: 0.003575925918082395
    rotation_amplitude_deg: 64.99999664879626
    alpha_midstroke_deg: 25.00000335120374
    flip_phase_deg: -0.003380336996987865
    flip_duration: .nan
    floquet_multipliers:
    - [-0.7367011136072503, 0.4099438781478287]
    - [-0.7367011136072503, -0.4099438781478287]
    stable: true
    periodicity_residual: 5.079709491443676e-09
  verification: {status: verified, energy_balance_error: 1.5355301662227422e-08}
  stable: true
  collocation_multipliers:
  - [-0.7366949004274739, 0.4099398922491453]
  - [-0.7366949004274739, -0.4099398922491453]
  arclength: 14.236801499999984
  newton_iterations: 2
- parameter: 22.460405165149538
  frequency_hz: 22.4604051651
  initial_state: [-0.1742966830995109, -1.1344354262111176, 1.0835278237985493, 0.0]
  metrics:
    stroke_amplitude_deg: 9.99529184561145
    mean_lift_N: 0.0036562373223796964
    mean_lift_gf: 0.37283244761255846
    mean_drag_N: 0.0017049312932123487
    lift_to_drag: 2.144507134648688
    lift_coefficient: 1.3763244262684315
    aero_power_W: 0.0033561834682843115
    damping_power_W: 0.0
    input_power_W: 0.0033561835207793545
    rotation_amplitude_deg: 64.99999650642854
    alpha_midstroke_deg: 25.000003493571462
    flip_phase_deg: -0.00470983402323542
    flip_duration: .nan
    floquet_multipliers:
    - [-0.758881425162599, 0.3770334882305477]
    - [-0.758881425162599, -0.3770334882305477]
    stable: true
    periodicity_residual: 1.5175823593522512e-09
  verification: {status: verified, energy_balance_error: 1.5641290981173185e-08}
  stable: true
  collocation_multipliers:
  - [-0.7588746662506509, 0.3770296808138233]
  - [-0.7588746662506509, -0.3770296808138233]
  arclength: 14.436801499999984
  newton_iterations: 2
- parameter: 22.660315303472466
  frequency_hz: 22.6603153035
  initial_state: [-0.1692438518594732, -1.1344318977594388, 1.0222728268142731, 0.0]
  metrics:
    stroke_amplitude_deg: 9.704917477748342
    mean_lift_N: 0.0035093107560242548
    mean_lift_gf: 0.35785010742957635
    mean_drag_N: 0.0016364183101343986
    lift_to_drag: 2.144507143614175
    lift_coefficient: 1.376635002953706
    aero_power_W: 0.003156583199611852
    damping_power_W: 0.0
    input_power_W: 0.0031565832498964223
    rotation_amplitude_deg: 64.99999636299262
    alpha_midstroke_deg: 25.000003637007378
    flip_phase_deg: -0.01093551871341304
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.77881151982626, 0.3441660775998598]
    - [-0.77881151982626, -0.3441660775998598]
    stable: true
    periodicity_residual: 5.040999645252777e-09
  verification: {status: verified, energy_balance_error: 1.593006309783597e-08}
  stable: true
  collocation_multipliers:
  - [-0.7788048028830672, 0.3441625743072925]
  - [-0.7788048028830672, -0.3441625743072925]
  arclength: 14.636801499999983
  newton_iterations: 2
- parameter: 22.860234685172344
  frequency_hz: 22.8602346852
  initial_state: [-0.16445746391778196, -1.1344280613881514, 0.9661903521473516, 0.0]
  metrics:
    stroke_amplitude_deg: 9.42991583522168
    mean_lift_N: 0.0033726888759131237
    mean_lift_gf: 0.34391855280989164
    mean_drag_N: 0.0015727104811670985
    lift_to_drag: 2.14450715265169
    lift_coefficient: 1.3769299582075059
    aero_power_W: 0.002974642325727136
    damping_power_W: 0.0
    input_power_W: 0.0029746423739808008
    rotation_amplitude_deg: 64.99999621845865
    alpha_midstroke_deg: 25.00000378154135
    flip_phase_deg: -0.019672738768974088
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.7966446960413593, 0.3114350333095238]
    - [-0.7966446960413593, -0.3114350333095238]
    stable: true
    periodicity_residual: 1.1719818762934588e-08
  verification: {status: verified, energy_balance_error: 1.622166932560413e-08}
  stable: true
  collocation_multipliers:
  - [-0.7966381794981583, 0.3114319831914064]
  - [-0.7966381794981583, -0.3114319831914064]
  arclength: 14.836801499999982
  newton_iterations: 2
- parameter: 23.06016210090478
  frequency_hz: 23.0601621009
  initial_state: [-0.15991547172108847, -1.1344238991184756, 0.9146898078415884, 0.0]
  metrics:
    stroke_amplitude_deg: 9.16900733696947
    mean_lift_N: 0.003245317298284848
    mean_lift_gf: 0.3309302665318787
    mean_drag_N: 0.0015133161390878441
    lift_to_drag: 2.144507161762626
    lift_coefficient: 1.3772106855431143
    aero_power_W: 0.0028082626774091216
    damping_power_W: 0.0
    input_power_W: 0.0028082627237906704
    rotation_amplitude_deg: 64.99999607280185
    alpha_midstroke_deg: 25.000003927198147
    flip_phase_deg: -0.00858535917902464
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8125215264647101, 0.2789194779048245]
    - [-0.8125215264647101, -0.2789194779048245]
    stable: true
    periodicity_residual: 1.4093133277594068e-08
  verification: {status: verified, energy_balance_error: 1.651610028590207e-08}
  stable: true
  collocation_multipliers:
  - [-0.8125155449454713, 0.2789168588092418]
  - [-0.8125155449454713, -0.2789168588092418]
  arclength: 15.036801499999982
  newton_iterations: 2
- parameter: 23.260096535009627
  frequency_hz: 23.260096535
  initial_state: [-0.1555983912155833, -1.1344193923279484, 0.8672659014297798, 0.0]
  metrics:
    stroke_amplitude_deg: 8.921061959961282
    mean_lift_N: 0.0031262837190902146
    mean_lift_gf: 0.3187922194725227
    mean_drag_N: 0.0014578098695319246
    lift_to_drag: 2.1445071709481605
    lift_coefficient: 1.377478480995878
    aero_power_W: 0.0026556592054004418
    damping_power_W: 0.0
    input_power_W: 0.002655659250051031
    rotation_amplitude_deg: 64.99999592600132
    alpha_midstroke_deg: 25.000004073998685
    flip_phase_deg: 0.01955830125278263
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8265721898216312, 0.24668585149003772]
    - [-0.8265721898216312, -0.24668585149003772]
    stable: true
    periodicity_residual: 1.5463941978119624e-08
  verification: {status: verified, energy_balance_error: 1.6813372880844712e-08}
  stable: true
  collocation_multipliers:
  - [-0.8265668458696032, 0.24668389974532426]
  - [-0.8265668458696032, -0.24668389974532426]
  arclength: 15.23680149999998
  newton_iterations: 2
- parameter: 23.460037128784574
  frequency_hz: 23.4600371288
  initial_state: [-0.15148891651889484, -1.1344145217381472, 0.8234837705680564, 0.0]
  metrics:
    stroke_amplitude_deg: 8.685076667623632
    mean_lift_N: 0.00301479427073771
    mean_lift_gf: 0.30742345966642126
    mean_drag_N: 0.0014058214859618634
    lift_to_drag: 2.14450718020929
    lift_coefficient: 1.3777345487623656
    aero_power_W: 0.00251530393076499
    damping_power_W: 0.0
    input_power_W: 0.002515303973810867
    rotation_amplitude_deg: 64.99999577803635
    alpha_midstroke_deg: 25.000004221963646
    flip_phase_deg: 0.0001477277265427421
    flip_duration: .nan
    floquet_multipliers:
    - [-0.8389169719147849, 0.21479084314952626]
    - [-0.8389169719147849, -0.21479084314952626]
    stable: true
    periodicity_residual: 1.703958876957271e-08
  verification: {status: verified, energy_balance_error: 1.7113588512870788e-08}
  stable: true
  collocation_multipliers:
  - [-0.8389123419764027, 0.21478936432674944]
  - [-0.8389123419764027, -0.21478936432674944]
  arclength: 15.43680149999998
  newton_iterations: 2
- parameter: 23.65998315177824
  frequency_hz: 23.6599831518
  initial_state: [-0.14757160514434783, -1.1344092674023196, 0.7829671364687638, 0.0]
  metrics:
    stroke_amplitude_deg: 8.460164345981296
    mean_lift_N: 0.002910154530942007
    mean_lift_gf: 0.2967531757472742
    mean_drag_N: 0.0013570271739480326
    lift_to_drag: 2.144507189546855
    lift_coefficient: 1.3779776088604947
    aero_power_W: 0.002385881536594772
    damping_power_W: 0.0
    input_power_W: 0.0023858815781489205
    rotation_amplitude_deg: 64.99999562889138
    alpha_midstroke_deg: 25.00000437110862
    flip_phase_deg: -0.020295957978128578
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8496671235877351, 0.183281553664778]
    - [-0.8496671235877351, -0.183281553664778]
    stable: true
    periodicity_residual: 1.579144250260644e-08
  verification: {status: verified, energy_balance_error: 1.7416685286281127e-08}
  stable: true
  collocation_multipliers:
  - [-0.849663559281524, 0.18328057290313926]
  - [-0.849663559281524, -0.18328057290313926]
  arclength: 15.63680149999998
  newton_iterations: 2
- parameter: 23.85993397913092
  frequency_hz: 23.8599339791
  initial_state: [-0.14383261868301445, -1.1344036086929252, 0.7453887817864233, 0.0]
  metrics:
    stroke_amplitude_deg: 8.245516986559952
    mean_lift_N: 0.002811754134318751
    mean_lift_gf: 0.286719127767255
    mean_drag_N: 0.001311142315437454
    lift_to_drag: 2.144507198961562
    lift_coefficient: 1.3782108254644143
    aero_power_W: 0.0022662538642897754
    damping_power_W: 0.0
    input_power_W: 0.002266253904453918
    rotation_amplitude_deg: 64.99999547855276
    alpha_midstroke_deg: 25.000004521447234
    flip_phase_deg: 0.019987549495868506
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8589270804123018, 0.1521978385636402]
    - [-0.8589270804123018, -0.1521978385636402]
    stable: true
    periodicity_residual: 1.4807699640173005e-08
  verification: {status: verified, energy_balance_error: 1.77227021058745e-08}
  stable: true
  collocation_multipliers:
  - [-0.8589241123624227, 0.15219716289271581]
  - [-0.8589241123624227, -0.15219716289271581]
  arclength: 15.836801499999979
  newton_iterations: 2
- parameter: 24.0
  frequency_hz: 24.0
  initial_state: [-0.1413129813261089, -1.1343993925842326, 0.720660813901108, 0.0]
  metrics:
    stroke_amplitude_deg: 8.100884943129289
    mean_lift_N: 0.0027462503098209636
    mean_lift_gf: 0.2800395965820095
    mean_drag_N: 0.0012805973804359946
    lift_to_drag: 2.144507205602724
    lift_coefficient: 1.3783683070998711
    aero_power_W: 0.0021877537478277574
    damping_power_W: 0.0
    input_power_W: 0.0021877537870735046
    rotation_amplitude_deg: 64.99999537252623
    alpha_midstroke_deg: 25.000004627473785
    flip_phase_deg: -0.017617545889252007
    flip_duration: 0.00025
    floquet_multipliers:
    - [-0.8645772500805575, 0.1306953338838849]
    - [-0.8645772500805575, -0.1306953338838849]
    stable: true
    periodicity_residual: 1.374013186122416e-08
  verification: {status: verified, energy_balance_error: 1.793883183238892e-08}
  stable: true
  collocation_multipliers:
  - [-0.8645751712925337, 0.13069485276354578]
  - [-0.8645751712925337, -0.13069485276354578]
  arclength: 15.976900436436315
  newton_iterations: 2
