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
    base: {kind: orbit, samples: 201, solver: auto, startup: false}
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
  wall_time_s: 79.86198802800004
  compile_time_s: 43.83847318299985
  date: '2026-12-23T20:18:42Z'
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
    stroke_amplitude_deg: {p05: 72.32842447067303, p50: 76.6242345062517, p95: 81.39684533360361, mean: 76.67688747010781}
    rotation_amplitude_deg: {p05: 65.11153785726356, p50: 66.99509530996855, p95: 68.74958690042006, mean: 66.98403668224346}
    mean_lift_gf: {p05: 3.6790268995984032, p50: 3.9427350990119434, p95: 4.240269980529257, mean: 3.9462277028004027}
    mean_drag_N: {p05: 0.01841956908628782, p50: 0.018943571233185852, p95: 0.01921868586672032, mean: 0.018900624285997487}
    lift_to_drag: {p05: 1.889088804621938, p50: 2.047296295826497, p95: 2.2158763514673865, mean: 2.04823111056804}
    aero_power_W: {p05: 0.12482129170086612, p50: 0.13183325850197247, p95: 0.13997761957137209, mean: 0.1319194219766826}
    input_power_W: {p05: 0.12844919953240067, p50: 0.13573067347249737, p95: 0.14415450683372097, mean: 0.13583805482054406}
    alpha_midstroke_deg: {p05: 22.937119507142018, p50: 24.69719256038158, p95: 26.56658018340589, mean: 24.71696864379699}
    flip_phase_deg: {p05: -25.662732031149034, p50: -24.618959146106448, p95: -23.691048682054976, mean: -24.642369399607613}
    max_floquet_modulus: {p05: 0.17371728123308347, p50: 0.24321173707533628, p95: 0.2789072137363023,
      mean: 0.23895504237386384}
    periodicity_residual: {p05: 3.0986711382556626e-05, p50: 0.00028073455040907665, p95: 0.0004935433834676092,
      mean: 0.0002744759134294255}
    energy_balance_error: {p05: -3.607119414326485e-06, p50: 9.172373413090619e-07, p95: 6.155093199055487e-06,
      mean: 1.0739935371223744e-06}
  sensitivities:
    model.flap_spring.K1: {stroke_amplitude_deg: -0.05886580933216972, rotation_amplitude_deg: -0.0033336629865364344,
      mean_lift_gf: -0.1043716360338847, mean_drag_N: -0.315303512319119, lift_to_drag: -0.007441904684383003,
      aero_power_W: -0.18428519839371763, input_power_W: -0.180125381306759, alpha_midstroke_deg: 0.0012714049042785384,
      flip_phase_deg: -0.010082456801559194, max_floquet_modulus: -0.8377081292642802, periodicity_residual: 0.08402349213499061,
      energy_balance_error: 0.023759345058006955}
    model.flap_spring.K2: {stroke_amplitude_deg: -0.004319835193499905, rotation_amplitude_deg: -0.0002168395938205725,
      mean_lift_gf: -0.006069346141648585, mean_drag_N: -0.015788220884470128, lift_to_drag: -0.0016161611980628487,
      aero_power_W: -0.009950168878242141, input_power_W: -0.009767543235173759, alpha_midstroke_deg: -0.0006830051030149442,
      flip_phase_deg: -0.0018227193476071085, max_floquet_modulus: -0.007358371805545737, periodicity_residual: -0.04943863692337097,
      energy_balance_error: 0.010850523478870694}
    model.rotation_spring.K1: {stroke_amplitude_deg: -0.022047809269446716, rotation_amplitude_deg: -0.02742272573562282,
      mean_lift_gf: 0.04069007058937972, mean_drag_N: 0.19877771777788428, lift_to_drag: -0.015850400064886735,
      aero_power_W: -0.060788623128743016, input_power_W: -0.06568420536444533, alpha_midstroke_deg: 0.0030877584104692588,
      flip_phase_deg: 0.8361490019286575, max_floquet_modulus: -0.027974749400100835, periodicity_residual: -0.0416740320594176,
      energy_balance_error: -0.0435769159303631}
    model.rotation_spring.K2: {stroke_amplitude_deg: 0.0013604165412001473, rotation_amplitude_deg: 0.00017957598322344403,
      mean_lift_gf: 0.001957102068294389, mean_drag_N: 0.002696200438719224, lift_to_drag: 0.0009474999681503289,
      aero_power_W: 0.0028906734676838225, input_power_W: 0.0028370893682782847, alpha_midstroke_deg: 0.00011175361972678012,
      flip_phase_deg: 0.0008803644909654291, max_floquet_modulus: 0.010399670346137098, periodicity_residual: 0.01388779078686723,
      energy_balance_error: -0.007557062702681987}
    model.alpha_star_deg: {stroke_amplitude_deg: -0.9812526730570833, rotation_amplitude_deg: -0.9971118279666676,
      mean_lift_gf: -0.9516881245384191, mean_drag_N: 0.5307415212388241, lift_to_drag: -0.9924453010335506,
      aero_power_W: -0.8645905402801988, input_power_W: -0.8729243134494801, alpha_midstroke_deg: 0.9999561809006278,
      flip_phase_deg: 0.29416630579208075, max_floquet_modulus: -0.3530300861188163, periodicity_residual: 0.02427381260304634,
      energy_balance_error: -0.016428420971661327}
    group:membrane: {stroke_amplitude_deg: -0.08124897820630263, rotation_amplitude_deg: 0.1138075039597189,
      mean_lift_gf: -0.10101024564372074, mean_drag_N: 0.020439429002216, lift_to_drag: -0.09572515994346095,
      aero_power_W: -0.1361954695575422, input_power_W: -0.11581629674594793, alpha_midstroke_deg: -0.002382630755558557,
      flip_phase_deg: 0.45611671184903807, max_floquet_modulus: -0.03940007286414411, periodicity_residual: 0.023574058571885506,
      energy_balance_error: 0.06084672718817868}
  sensitivities_r2: {stroke_amplitude_deg: 0.976999183645724, rotation_amplitude_deg: 0.9998879922947591,
    mean_lift_gf: 0.9382954414511823, mean_drag_N: 0.40435886747385363, lift_to_drag: 0.998044306495845,
    aero_power_W: 0.8083008095326736, input_power_W: 0.8159065255358944, alpha_midstroke_deg: 0.9995625687484326,
    flip_phase_deg: 0.9968469129692207, max_floquet_modulus: 0.8351877176551625, periodicity_residual: 0.012525388327768505,
    energy_balance_error: 0.006160754838081761}
  sensitivity_method: standardized regression coefficients (linear least squares on the solved samples)
  starts: {predicted: 1741, warm: 259}
  table: tolerance_case_a.samples.parquet
  workers: 2
  chunks: 40
  chunk_size: 50
  scheduler: local
  resumed_chunks: 0
