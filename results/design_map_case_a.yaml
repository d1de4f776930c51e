format: thorax-ocp-result/1
name: design_map_case_a
status: {success: true, message: '625 samples: 625 solved, yield 0.227 (95 % 0.196-0.262)', code: completed}
problem:
  format: thorax-ocp/1
  name: design_map_case_a
  description: 'A design map of the case A mechanism: mean lift, power and stability over a 25 x 25 grid
    of the flap spring''s K_f1 (linear, 5-10 mN m/rad) and the rotation spring''s K_r1 (logarithmic, 3e-5
    to 4e-4 N m/rad), the rest at the co-design optimum (results/codesign_case_a.spec.yaml: K_f1 = 6.98e-3,
    K_r1 = 1.16e-4) at 10 Hz. The heat map shows where the mechanism lifts 3.8 gf.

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
    base: {kind: orbit, samples: 201, solver: auto, startup: false}
    samples: 1000
    method: grid
    seed: 1
    parameters:
      model.flap_spring.K1:
        distribution: null
        grid: {from: 0.005, to: 0.01, count: 25, log: false}
        mean: null
        median: null
        sd: null
        relative_sd: null
        lower: null
        upper: null
        half_width: null
        relative_half_width: null
      model.rotation_spring.K1:
        distribution: null
        grid: {from: 3.0e-05, to: 0.0004, count: 25, log: true}
        mean: null
        median: null
        sd: null
        relative_sd: null
        lower: null
        upper: null
        half_width: null
        relative_half_width: null
    groups: {}
    requirements: {min_lift_gf: 3.8, max_aero_power_W: null, max_stroke_amplitude_deg: null, max_rotation_amplitude_deg: null,
      max_floquet_modulus: null, stable: true}
    scheduler: null
    chunk_size: 25
    table: parquet
  mechanism: null
provenance:
  thorax_ocp: 0.1.0
  casadi: 3.8.2
  numpy: 2.4.6
  python: 3.11.7
  base_study: orbit
  integrator: {name: cvodes, tolerance: 1.0e-06}
  wall_time_s: 18.705767256999934
  compile_time_s: 39.534878763999984
  date: '2026-12-23T20:12:26Z'
ensemble:
  samples: 625
  method: grid
  seed: 1
  succeeded: 625
  failed: 0
  failures: {solver_failed: 0, exception: 0, worker_lost: 0, timeout: 0}
  yield: 0.2272
  yield_ci95: [0.19607380994969564, 0.26165914449084227]
  requirements:
    min_lift_gf: {limit: 3.8, met: 0.2272, metric: mean_lift_gf, most_influential: model.flap_spring.K1}
    stable: {limit: true, met: 1.0}
  stable_fraction: 1.0
  quantiles:
    stroke_amplitude_deg: {p05: 63.7273897357881, p50: 72.06930096422177, p95: 76.86360654802152, mean: 71.21428835284179}
    rotation_amplitude_deg: {p05: 65.46100325431453, p50: 66.84596755833809, p95: 67.35289618064927, mean: 66.66025547700261}
    mean_lift_gf: {p05: 2.7110661883593132, p50: 3.4977499183484424, p95: 3.9882729878411127, mean: 3.425674155194583}
    mean_drag_N: {p05: 0.01350062729316754, p50: 0.017541606390880843, p95: 0.02034567674169661, mean: 0.017180327743764774}
    lift_to_drag: {p05: 1.7665521761412943, p50: 1.9844566582614331, p95: 2.039428372182345, mean: 1.9568984830479204}
    aero_power_W: {p05: 0.07885622494118269, p50: 0.11155138531646851, p95: 0.13382049542457236, mean: 0.10932397101419247}
    input_power_W: {p05: 0.08217952519945787, p50: 0.11523295014122549, p95: 0.13805473688703837, mean: 0.11290412367006546}
    alpha_midstroke_deg: {p05: 24.70633976737784, p50: 24.78705977477775, p95: 24.919128905644342, mean: 24.800162721649166}
    flip_phase_deg: {p05: -34.518781293237126, p50: -25.377613742934905, p95: -10.932617952837084, mean: -24.275818372510013}
    max_floquet_modulus: {p05: 0.15051380813226223, p50: 0.18978098723142361, p95: 0.2658461771774995,
      mean: 0.20311093986545056}
    periodicity_residual: {p05: 5.321978866505563e-06, p50: 9.344632142795279e-05, p95: 0.0006719582835986524,
      mean: 0.00018778277168719082}
    energy_balance_error: {p05: -6.10255007287956e-06, p50: 2.275278113662049e-07, p95: 8.581986687146e-06,
      mean: 2.9961377563620534e-06}
  sensitivities:
    model.flap_spring.K1: {stroke_amplitude_deg: -0.4427541924426317, rotation_amplitude_deg: -0.09152236314764152,
      mean_lift_gf: -0.4557221314815962, mean_drag_N: -0.4058323643682591, lift_to_drag: -0.16022236364128417,
      aero_power_W: -0.4539858264500621, input_power_W: -0.45116016536562914, alpha_midstroke_deg: 0.17952815767365665,
      flip_phase_deg: -0.006712578671560432, max_floquet_modulus: -0.4429188325868651, periodicity_residual: -0.3418330801239281,
      energy_balance_error: -0.183619675991448}
    model.rotation_spring.K1: {stroke_amplitude_deg: -0.32233162307128943, rotation_amplitude_deg: -0.9791155018244658,
      mean_lift_gf: 0.16272433233211028, mean_drag_N: 0.4805675032216165, lift_to_drag: -0.7809305633396719,
      aero_power_W: -0.18755177007242532, input_power_W: -0.2160082051416903, alpha_midstroke_deg: 0.8544648636459442,
      flip_phase_deg: 0.9765434150040716, max_floquet_modulus: 0.12917406260984465, periodicity_residual: -0.23218481620679637,
      energy_balance_error: -0.057989106930004176}
  sensitivities_r2: {stroke_amplitude_deg: 0.2999289501572986, rotation_amplitude_deg: 0.9670435088691057,
    mean_lift_gf: 0.2341618694550599, mean_drag_N: 0.39564503312138954, lift_to_drag: 0.6355237505688179,
    aero_power_W: 0.24127879707484556, input_power_W: 0.25020503950127615, alpha_midstroke_deg: 0.7623405626031805,
    flip_phase_deg: 0.9536821001002375, max_floquet_modulus: 0.21286303071124335, periodicity_residual: 0.17075964354399586,
    energy_balance_error: 0.03707892193374396}
  sensitivity_method: standardized regression coefficients (linear least squares on the solved samples)
  starts: {predicted: 216, warm: 409}
  table: design_map_case_a.samples.parquet
  workers: 2
  chunks: 25
  chunk_size: 25
  scheduler: local
  resumed_chunks: 0
