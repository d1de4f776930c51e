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
    base: {kind: orbit, samples: 201, solver: auto, startup: true}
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
  wall_time_s: 16.767142243999842
  compile_time_s: 0.0
  date: '2026-12-21T20:54:00Z'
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
    stroke_amplitude_deg: {p05: 63.72738710731546, p50: 72.06930096422165, p95: 76.86360654802155, mean: 71.21430297675752}
    rotation_amplitude_deg: {p05: 65.4610032543145, p50: 66.84595909560015, p95: 67.35291088223124, mean: 66.66025436721438}
    mean_lift_gf: {p05: 2.711059746306743, p50: 3.497749918348434, p95: 3.988272987841107, mean: 3.4256747398868987}
    mean_drag_N: {p05: 0.013500666675284396, p50: 0.017541606390880992, p95: 0.020345676741696624, mean: 0.0171803214170251}
    lift_to_drag: {p05: 1.7665547486765247, p50: 1.9844588121272326, p95: 2.0394283721823463, mean: 1.956899749496334}
    aero_power_W: {p05: 0.07885552989079612, p50: 0.11155138531646848, p95: 0.13382049542457158, mean: 0.10932392313862466}
    input_power_W: {p05: 0.08217933090841528, p50: 0.11523295014122537, p95: 0.13805473688703848, mean: 0.11290412038482031}
    alpha_midstroke_deg: {p05: 24.706339767377955, p50: 24.786842135252304, p95: 24.919129836814157, mean: 24.800222010694384}
    flip_phase_deg: {p05: -34.51884072844115, p50: -25.377612877702063, p95: -10.932618318740737, mean: -24.275814820396427}
    max_floquet_modulus: {p05: 0.15083721458261545, p50: 0.18992218409602268, p95: 0.26584617717818926,
      mean: 0.20312620652777044}
    periodicity_residual: {p05: 5.0904011577258194e-06, p50: 9.541695436955702e-05, p95: 0.0006473095237863062,
      mean: 0.00017854428711750505}
    energy_balance_error: {p05: -4.047606512983211e-06, p50: 1.1827005847435829e-07, p95: 8.920259633977306e-06,
      mean: 3.541985744569025e-06}
  sensitivities:
    model.flap_spring.K1: {stroke_amplitude_deg: -0.4427620205090167, rotation_amplitude_deg: -0.0915177980082023,
      mean_lift_gf: -0.4557283596263294, mean_drag_N: -0.4058332400473049, lift_to_drag: -0.1602307044433878,
      aero_power_W: -0.45398770617102163, input_power_W: -0.45116474341171703, alpha_midstroke_deg: 0.1821636338751581,
      flip_phase_deg: -0.006713781539527139, max_floquet_modulus: -0.4427693903059146, periodicity_residual: -0.35696770830818925,
      energy_balance_error: -0.19659927974940106}
    model.rotation_spring.K1: {stroke_amplitude_deg: -0.32233526891728864, rotation_amplitude_deg: -0.9791118695545682,
      mean_lift_gf: 0.1627232897100722, mean_drag_N: 0.4805679055565163, lift_to_drag: -0.7809431727118299,
      aero_power_W: -0.18754850471652745, input_power_W: -0.21600785599991756, alpha_midstroke_deg: 0.8547654679343124,
      flip_phase_deg: 0.976543441599812, max_floquet_modulus: 0.12908794476215138, periodicity_residual: -0.2472753207100275,
      energy_balance_error: -0.07681490000992894}
  sensitivities_r2: {stroke_amplitude_deg: 0.2999382323932075, rotation_amplitude_deg: 0.9670355604549129,
    mean_lift_gf: 0.23416720678177283, mean_drag_N: 0.39564613057827047, lift_to_drag: 0.6355461176516439,
    aero_power_W: 0.24127927897583112, input_power_W: 0.25020901955144115, alpha_midstroke_deg: 0.7638075946795677,
    flip_phase_deg: 0.9536821681941678, max_floquet_modulus: 0.21270843047478738, periodicity_residual: 0.18857102900704736,
    energy_balance_error: 0.044551805661518507}
  sensitivity_method: standardized regression coefficients (linear least squares on the solved samples)
  starts: {predicted: 216, warm: 409}
  table: design_map_case_a.samples.parquet
  workers: 2
  chunks: 25
  chunk_size: 25
  scheduler: local
  resumed_chunks: 0
