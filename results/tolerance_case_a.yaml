format: thorax-ocp-result/1
name: tolerance_case_a
status: {success: true, message: '2000 samples: 2000 solved, yield 0.740 (95 % 0.720-0.759)', code: completed}
problem:
  format: thorax-ocp/1
  name: tolerance_case_a
  description: 'How much of the case A co-design survives manufacturing scatter: a Monte Carlo of 2000
    orbits of the tuned mechanism (results/codesign_case_a.spec.yaml, the optimum of problems/codesign_case_a.yaml)
    at 10 Hz. The four spring constants scatter normally with a relative sd of 5 %, the lock angle alpha*
    is set by hand within +-2 deg (uniform), and a membrane heavier or lighter than its CAD scales J_y
    and J_yz together (relative sd 10 %). A sample counts for the yield where it lifts 3.8 gf (the optimum
    lifts 3.96 gf) and its orbit is stable.

    '
  model:
    type: full
    air_density: 1.2
    wing:
      span: 0.13
      chord: 0.02
      elements: 10
      inertia: {Jx: 1.516e-06, Jy: 8.0002e-09, Jz: 1.5e-06, Jyz: 3.601793e-08}
      pterostigma: null
    flap_spring: {K1: 0.006975089, K2: 2.363999e-07}
    rotation_spring: {K1: 0.0001157154, K2: 8.246366e-09, K3: 0.2, lock_form: stop, damping: 5.096343e-07}
    alpha_star_deg: 25.0
    aero: {normal_coefficient: dickinson1999, velocity_point: 0.75, pressure_center: 0.5, force_scale: 1.0}
    excitation: {amplitude_deg: 30.0, frequency_hz: 10.0}
    smoothing: {eps_angle: 0.001, eps_velocity: 0.001}
  discretization: {intervals: 600, degree: 3, scheme: radau, max_intervals: 2400}
  verification: {periodicity_tolerance: 0.01, energy_tolerance: 0.001, integrator_tolerance: 1.0e-06}
  study:
    kind: ensemble
    base: {kind: orbit, samples: 201, solver: auto, startup: true}
    samples: 2000
    method: monte_carlo
    seed: 1
    parameters:
      model.flap_spring.K1: {distribution: normal, grid: null, mean: null, median: null, sd: null, relative_sd: 0.05,
        lower: null, upper: null, half_width: null, relative_half_width: null}
      model.flap_spring.K2: {distribution: normal, grid: null, mean: null, median: null, sd: null, relative_sd: 0.05,
        lower: null, upper: null, half_width: null, relative_half_width: null}
      model.rotation_spring.K1: {distribution: normal, grid: null, mean: null, median: null, sd: null,
        relative_sd: 0.05, lower: null, upper: null, half_width: null, relative_half_width: null}
      model.rotation_spring.K2: {distribution: normal, grid: null, mean: null, median: null, sd: null,
        relative_sd: 0.05, lower: null, upper: null, half_width: null, relative_half_width: null}
      model.alpha_star_deg: {distribution: uniform, grid: null, mean: null, median: null, sd: null, relative_sd: null,
        lower: null, upper: null, half_width: 2.0, relative_half_width: null}
    groups:
      membrane:
        distribution: normal
        grid: null
        mean: null
        median: null
        sd: null
        relative_sd: 0.1
        lower: null
        upper: null
        half_width: null
        relative_half_width: null
        paths: [model.wing.inertia.Jy, model.wing.inertia.Jyz]
    requirements: {min_lift_gf: 3.8, max_aero_power_W: null, max_stroke_amplitude_deg: null, max_rotation_amplitude_deg: null,
      max_floquet_modulus: null, stable: true}
    scheduler: null
    chunk_size: 50
    table: parquet
  mechanism: null
provenance:
  thorax_ocp: 0.1.0
  casadi: 3.8.2
  numpy: 2.4.6
  python: 3.11.7
  base_study: orbit
  integrator: {name: cvodes, tolerance: 1.0e-06}
  wall_time_s: 43.972574937999525
  compile_time_s: 0.0
  date: '2026-12-21T20:53:41Z'
ensemble:
  samples: 2000
  method: monte_carlo
  seed: 1
  succeeded: 2000
  failed: 0
  failures: {solver_failed: 0, exception: 0, worker_lost: 0, timeout: 0}
  yield: 0.74
  yield_ci95: [0.7203291933883268, 0.7587506239166718]
  requirements:
    min_lift_gf: {limit: 3.8, met: 0.74, metric: mean_lift_gf, most_influential: model.alpha_star_deg}
    stable: {limit: true, met: 1.0}
  stable_fraction: 1.0
  quantiles:
    stroke_amplitude_deg: {p05: 72.3284567211932, p50: 76.62423450625168, p95: 81.39684533360347, mean: 76.67688745803773}
    rotation_amplitude_deg: {p05: 65.11153785726361, p50: 66.99509530996856, p95: 68.74958690042007, mean: 66.98403542639248}
    mean_lift_gf: {p05: 3.6790278636703864, p50: 3.942735099011956, p95: 4.2402699805292325, mean: 3.9462277436771576}
    mean_drag_N: {p05: 0.018419713455573857, p50: 0.018943571233185887, p95: 0.019218685866720403, mean: 0.01890062324394951}
    lift_to_drag: {p05: 1.8890888046219405, p50: 2.047296295826497, p95: 2.2158763514673874, mean: 2.04823123832084}
    aero_power_W: {p05: 0.12482108094033653, p50: 0.13183302648335682, p95: 0.13997761957137125, mean: 0.13191942204821555}
    input_power_W: {p05: 0.1284491519739717, p50: 0.13573067347249723, p95: 0.14415450683372097, mean: 0.13583805592351053}
    alpha_midstroke_deg: {p05: 22.93711950714198, p50: 24.697192560381517, p95: 26.56658018340591, mean: 24.716962891450493}
    flip_phase_deg: {p05: -25.662732031149027, p50: -24.61895914610659, p95: -23.691053449339893, mean: -24.642369477086184}
    max_floquet_modulus: {p05: 0.1736980071518696, p50: 0.24318578146664654, p95: 0.2787000565030567,
      mean: 0.2389509353852569}
    periodicity_residual: {p05: 2.906808991212747e-05, p50: 0.0002811544099288078, p95: 0.0004941341060435693,
      mean: 0.0002735476656710588}
    energy_balance_error: {p05: -3.6958960346673792e-06, p50: 9.483378923270601e-07, p95: 6.157028259958211e-06,
      mean: 1.0830272283872414e-06}
  sensitivities:
    model.flap_spring.K1: {stroke_amplitude_deg: -0.058865765579335996, rotation_amplitude_deg: -0.003333631652021523,
      mean_lift_gf: -0.10437128316456917, mean_drag_N: -0.3153023968715846, lift_to_drag: -0.00744204760412034,
      aero_power_W: -0.18428485647572235, input_power_W: -0.18012491262460817, alpha_midstroke_deg: 0.0012814277166466985,
      flip_phase_deg: -0.010082695841491279, max_floquet_modulus: -0.8375408649884469, periodicity_residual: 0.08009844556281509,
      energy_balance_error: 0.026855728664643183}
    model.flap_spring.K2: {stroke_amplitude_deg: -0.004319929061236433, rotation_amplitude_deg: -0.00021730818036286292,
      mean_lift_gf: -0.006069228621194203, mean_drag_N: -0.015784764494916975, lift_to_drag: -0.0016170127907982335,
      aero_power_W: -0.009949614782486196, input_power_W: -0.009767317495258054, alpha_midstroke_deg: -0.0006790641129462149,
      flip_phase_deg: -0.001822902779106704, max_floquet_modulus: -0.00730760382845138, periodicity_residual: -0.05770036958424919,
      energy_balance_error: 0.006735985607544154}
    model.rotation_spring.K1: {stroke_amplitude_deg: -0.022047741652917265, rotation_amplitude_deg: -0.027423236129123247,
      mean_lift_gf: 0.040690237726240544, mean_drag_N: 0.198777457549989, lift_to_drag: -0.01585008277435986,
      aero_power_W: -0.0607884866569862, input_power_W: -0.06568391475765407, alpha_midstroke_deg: 0.003091583320340503,
      flip_phase_deg: 0.8361492265659346, max_floquet_modulus: -0.028310424784836193, periodicity_residual: -0.045326775431281864,
      energy_balance_error: -0.04105910750766266}
    model.rotation_spring.K2: {stroke_amplitude_deg: 0.0013607017595526475, rotation_amplitude_deg: 0.00017808566873438492,
      mean_lift_gf: 0.0019571666455064883, mean_drag_N: 0.002694659903023876, lift_to_drag: 0.0009479866905645113,
      aero_power_W: 0.002889737229329289, input_power_W: 0.0028369024731741935, alpha_midstroke_deg: 0.00011984069466624048,
      flip_phase_deg: 0.0008808694604238045, max_floquet_modulus: 0.010794222089040299, periodicity_residual: 0.005529750751980495,
      energy_balance_error: 0.0025923505382689205}
    model.alpha_star_deg: {stroke_amplitude_deg: -0.9812526499696835, rotation_amplitude_deg: -0.9971118280486015,
      mean_lift_gf: -0.951688163280044, mean_drag_N: 0.5307390209192385, lift_to_drag: -0.9924455066164267,
      aero_power_W: -0.8645911750410983, input_power_W: -0.8729245915458994, alpha_midstroke_deg: 0.9999563298916331,
      flip_phase_deg: 0.2941658263736099, max_floquet_modulus: -0.35305005065989054, periodicity_residual: 0.032786911817646425,
      energy_balance_error: -0.0016113617053775781}
    group:membrane: {stroke_amplitude_deg: -0.08124890006882561, rotation_amplitude_deg: 0.11380778748486445,
      mean_lift_gf: -0.10101035205556627, mean_drag_N: 0.02043424597213383, lift_to_drag: -0.09572390953869744,
      aero_power_W: -0.13619514222290074, input_power_W: -0.11581629784580834, alpha_midstroke_deg: -0.0024026074902787067,
      flip_phase_deg: 0.4561165066753524, max_floquet_modulus: -0.03928482572131892, periodicity_residual: 0.014072347371013904,
      energy_balance_error: 0.05787936252224825}
  sensitivities_r2: {stroke_amplitude_deg: 0.9769991260204123, rotation_amplitude_deg: 0.9998880168111944,
    mean_lift_gf: 0.9382954854000145, mean_drag_N: 0.4043549367693692, lift_to_drag: 0.9980444667273836,
    aero_power_W: 0.8083016378478898, input_power_W: 0.8159068049269802, alpha_midstroke_deg: 0.9995619751753844,
    flip_phase_deg: 0.9968468306195243, max_floquet_modulus: 0.8349562495962366, periodicity_residual: 0.013237387823707536,
    energy_balance_error: 0.005440728956211727}
  sensitivity_method: standardized regression coefficients (linear least squares on the solved samples)
  starts: {predicted: 1741, warm: 259}
  table: tolerance_case_a.samples.parquet
  workers: 2
  chunks: 40
  chunk_size: 50
  scheduler: local
  resumed_chunks: 0
