"""Every key of every result file, declared once (docs/problem-files.md renders them; tests
compare them with real result files): :data:`RESULT_KEYS`, study kind -> its keys, and the
files written beside a result ("spec" of a co-design, "fitted" of a fit)."""
from __future__ import annotations

from dataclasses import dataclass

from thorax_ocp.model.four_bar import LINKS
from thorax_ocp.problem.measurements import COLUMNS

__all__ = ["Key", "RESULT_KEYS", "documented_keys"]


# ---------------------------------------------------------------------------
# Result files: every key, declared once
# ---------------------------------------------------------------------------

@dataclass(frozen=True)
class Key:
    path: str            # dotted; `[]` an item of a list, `<name>` any key of a mapping
    unit: str
    meaning: str
    optional: bool = False


def _orbit_block(prefix: str) -> list[Key]:
    """The keys of one orbit (the `orbit` mapping of a result; an item of `orbits` and `operating_points`)."""
    m = f"{prefix}.metrics"
    return [
        Key(f"{prefix}.frequency_hz", "Hz", "drive frequency omega_e / 2 pi of the orbit"),
        Key(f"{prefix}.initial_state", "rad, rad/s", "x(0) = [theta_f, theta_r, dtheta_f, dtheta_r] at t = 0, "
            "where theta_e = +Theta_e"),
        Key(m, "", "cycle metrics (docs/model.md §6)"),
        Key(f"{m}.stroke_amplitude_deg", "deg", "stroke amplitude Theta_f: half the peak-to-peak theta_f"),
        Key(f"{m}.mean_lift_N", "N", "cycle-mean lift"),
        Key(f"{m}.mean_lift_gf", "gf", "cycle-mean lift in gram-force"),
        Key(f"{m}.mean_drag_N", "N", "cycle mean of |drag|"),
        Key(f"{m}.lift_to_drag", "1", "mean lift / mean |drag|"),
        Key(f"{m}.lift_coefficient", "1", "mean lift / (rho/2 S_2 U^2), U the mean stroke velocity"),
        Key(f"{m}.aero_power_W", "W", "cycle-mean aerodynamic power"),
        Key(f"{m}.damping_power_W", "W", "cycle-mean power dissipated by the rotational damping"),
        Key(f"{m}.input_power_W", "W", "cycle-mean power delivered by the drive"),
        Key(f"{m}.rotation_amplitude_deg", "deg", "max |theta_r| over the cycle"),
        Key(f"{m}.alpha_midstroke_deg", "deg", "angle of attack at mid-stroke (largest |dtheta_f|)"),
        Key(f"{m}.flip_phase_deg", "deg", "mean lead of the wing flip (theta_r = 0) over the stroke reversal"),
        Key(f"{m}.flip_duration", "1", "flip duration as a fraction of the period"),
        Key(f"{m}.floquet_multipliers", "1", "Floquet multipliers as [re, im] pairs (CVODES monodromy)"),
        Key(f"{m}.stable", "", "true if every multiplier has modulus < 1"),
        Key(f"{m}.periodicity_residual", "1", "||x(T) - x(0)|| in the scaled state after re-integrating one "
            "period by CVODES"),
        Key(f"{prefix}.verification", "", "the CVODES check of the orbit"),
        Key(f"{prefix}.verification.status", "", "verified | not_periodic | energy_mismatch | unverified | ..."),
        Key(f"{prefix}.verification.energy_balance_error", "1", "|P_in - P_aero - P_damp| / P_in"),
        Key(f"{prefix}.verification.intervals", "", "collocation intervals of the mesh the orbit was solved and "
            "verified on (finer than discretization.intervals where the mesh refined itself)"),
        Key(f"{prefix}.samples", "s, rad, rad/s, N", "time samples of one period: t, theta_f, theta_r, dtheta_f, "
            "dtheta_r, lift_N, drag_N (lists of equal length)", optional=True),
        Key(f"{prefix}.startup", "", "the march from rest (theta = dtheta = 0 at t = 0), the mechanism's start-up; "
            "null where it was not marched (study.startup false)"),
        Key(f"{prefix}.startup.attracting", "", "whether start-up ends on this orbit"),
        Key(f"{prefix}.startup.cycles", "", "drive cycles start-up took to reach this orbit (or marched in all)"),
        *_drive_keys(f"{prefix}.drive"),
    ]


def _drive_keys(d: str) -> list[Key]:
    """An orbit's crank torque and motor under a four-bar drive (docs/model.md §12), both sides together."""
    m = f"{d}.motor"
    return [
        Key(d, "", "excitation kind four_bar: the crank torque and power of both sides, and with model.drive_train "
            "the motor's operating point", optional=True),
        Key(f"{d}.crank_torque_peak_N_m", "N m", "largest |T_s| over the cycle"),
        Key(f"{d}.crank_torque_rms_N_m", "N m", "RMS of T_s over the cycle"),
        Key(f"{d}.negative_torque_fraction", "1", "share of the cycle where T_s < 0: the wings drive the crank "
            "back (regenerated energy, gear backlash)"),
        Key(f"{d}.input_power_mean_W", "W", "mean T_s theta_s': twice the orbit's input_power_W (the rockers' kinetic "
            "energy returns each cycle)"),
        Key(f"{d}.input_power_peak_W", "W", "largest T_s theta_s'"),
        Key(m, "", "model.drive_train: the motor's operating point over the cycle", optional=True),
        Key(f"{m}.speed_rpm", "rpm", "N theta_s'"),
        Key(f"{m}.torque_N_m", "N m", "largest |T_m|: (T_s + B_s theta_s') / (N eta) while driving, "
            "(T_s + B_s theta_s') eta / N while driven back"),
        Key(f"{m}.stall_torque_N_m", "N m", "K_t V / R_m at the supply voltage"),
        Key(f"{m}.torque_over_stall", "1", "torque_N_m / stall_torque_N_m"),
        Key(f"{m}.current_A", "A", "largest |I|, I = T_m / K_t + I_0"),
        Key(f"{m}.current_rms_A", "A", "RMS of I"),
        Key(f"{m}.voltage_V", "V", "largest V = R_m I + K_t N theta_s' (the supply must reach it)"),
        Key(f"{m}.electrical_power_W", "W", "mean V I"),
        Key(f"{m}.bench_aero_power_W", "W", "the paper's eq. (8), mean(V I - I^2 R_m - B_s theta_s'^2): what a bench "
            "would call the aerodynamic power of both wings"),
    ]


def _common(status: list[Key], mesh: list[Key], solver: list[Key]) -> list[Key]:
    """The keys every result file has, with a study kind's own `status`, `provenance.mesh` and
    solver keys in their places."""
    return [
        Key("format", "", "thorax-ocp-result/1"),
        Key("name", "", "the problem's name"),
        Key("status", "", "the outcome; with success false the file says why"),
        Key("status.success", "", "true if the study succeeded (exit status 0)"),
        Key("status.message", "", "what happened, in words"),
        Key("status.code", "", "the outcome as a word (e.g. verified, complete, not_periodic)"),
        *status,
        Key("problem", "", "the validated problem, defaults filled in (the keys of a problem file)"),
        Key("provenance", "", "versions, mesh, solver statistics, times"),
        *(Key(f"provenance.{name}", "", f"{what} version") for name, what in
          (("thorax_ocp", "package"), ("casadi", "CasADi"), ("numpy", "NumPy"), ("python", "Python"))),
        Key("provenance.mesh", "", "the collocation mesh"),
        Key("provenance.mesh.intervals", "", "collocation intervals per period (of the mesh the orbit verified on)"),
        Key("provenance.mesh.degree", "", "collocation degree"),
        Key("provenance.mesh.scheme", "", "radau | legendre"),
        *mesh,
        *solver,
        Key("provenance.integrator", "", "the verification integrator: name (cvodes) and tolerance"),
        Key("provenance.integrator.name", "", "cvodes"),
        Key("provenance.integrator.tolerance", "1", "relative and absolute tolerance"),
        Key("provenance.build_time_s", "s", "time to build the solver (code generation, compilation)"),
        Key("provenance.compile_time_s", "s", "time the study waited for the C compiler, in the build or later "
            "(once per machine and model structure; 0 where the kernel cache has every kernel)"),
        Key("provenance.kernels", "", "how each numerical kernel loaded in the process ran: kernel name -> "
            "compiled | virtual machine | numpy"),
        Key("provenance.wall_time_s", "s", "wall time of the study"),
        Key("provenance.date", "", "UTC time the study ended (ISO 8601)"),
    ]


def _tolerance_keys(section: str, key: str, what: str) -> list[Key]:
    """A tuned part's band and sensitivities in its section of a spec (study.tolerances)."""
    return [Key(f"mechanism.{section}.{key}_tolerance_pct", "%",
                f"study.tolerances: the band +- of {what} (null where no band holds)", optional=True),
            Key(f"mechanism.{section}.{key}_sensitivity_per_percent", "metric units",
                f"study.tolerances: requirement -> operating point -> change of its metric per 1 % of {what}",
                optional=True)]


def _head(success: str, message: str, codes: str, provenance: str, versions_note: str = "") -> list[Key]:
    """The head of a result file without an orbit mesh: format, name, status, problem, versions."""
    return [Key("format", "", "thorax-ocp-result/1"), Key("name", "", "the problem's name"),
            Key("status", "", "the outcome; with success false the file says why"),
            Key("status.success", "", success), Key("status.message", "", message), Key("status.code", "", codes),
            Key("problem", "", "the validated problem, defaults filled in"), Key("provenance", "", provenance),
            *(Key(f"provenance.{name}", "", f"{what} version{versions_note}") for name, what in
              (("thorax_ocp", "package"), ("casadi", "CasADi"), ("numpy", "NumPy"), ("python", "Python")))]


def _links(prefix: str, unit: str = "m") -> list[Key]:
    """The four links under `prefix` (docs/model.md §11)."""
    return [Key(f"{prefix}.{name}", unit, what) for name, what in (
        ("ground_m", "ground link d: the crank pivot to the rocker pivot"), ("crank_m", "crank a"),
        ("coupler_m", "coupler b"), ("rocker_m", "rocker c"))]


#: study kind -> keys of its result file; "spec" is the codesign study's `<name>.spec.yaml`
RESULT_KEYS: dict[str, list[Key]] = {
    "drive": [
        *_head("true if the synthesis converged (exit status 0)", "what happened, in words",
               "optimal | not_converged", "versions and times"),
        Key("provenance.wall_time_s", "s", "wall time of the study"),
        Key("provenance.date", "", "UTC time the study ended (ISO 8601)"),
        Key("drive", "", "the synthesized crank-rocker (docs/model.md §11); absent where the synthesis failed",
            optional=True),
        Key("drive.links", "m", "the link lengths"),
        *_links("drive.links"),
        Key("drive.amplitude_deg", "deg", "Theta_e: half the rocker's swing"),
        Key("drive.mean_deg", "deg", "theta_e's mean over the cycle (measured from the middle of the swing)"),
        Key("drive.time_ratio", "1", "the longer stroke's crank turn over the shorter's"),
        Key("drive.transmission_angle_deg", "deg", "[smallest, largest] transmission angle over the crank's turn"),
        Key("drive.harmonics", "", "theta_e = mean + sum_k A_k cos(k omega_e t + phi_k) at constant crank speed, "
            "orders 1 to 5"),
        Key("drive.harmonics[].order", "", "k"),
        Key("drive.harmonics[].amplitude_deg", "deg", "A_k"),
        Key("drive.harmonics[].phase_deg", "deg", "phi_k"),
        Key("drive.second_harmonic_pct", "%", "A_2 / A_1"),
        Key("drive.distortion_pct", "%", "sqrt(sum_{k=2..8} A_k^2) / A_1: what the synthesis minimizes"),
        Key("drive.left_right_mismatch_deg", "deg", "largest |theta_e(t) - theta_e(-t)|: the mirrored linkage "
            "on the same crank runs the motion backwards from the top of the swing"),
        Key("drive.grashof", "", "true: the crank is the shortest link and turns fully"),
        Key("drive.amplitude_per_percent_deg", "deg", "change of Theta_e per +1 % of each link"),
        *_links("drive.amplitude_per_percent_deg", "deg"),
        Key("drive.excitation", "", "model.excitation that drives a problem with this linkage (kind four_bar)"),
        Key("drive.excitation.kind", "", "four_bar"),
        Key("drive.excitation.frequency_hz", "Hz", "the model's drive frequency"),
        Key("drive.excitation.links", "m", "the link lengths"),
        *_links("drive.excitation.links"),
        Key("drive.scan", "", "the check of the optimum: a grid of coupler and ground lengths, the crank at its "
            "shortest, the rocker set for the amplitude"),
        Key("drive.scan.points", "", "grid points"),
        Key("drive.scan.best_distortion_pct", "%", "the least distortion on the grid (NaN: no feasible point)"),
        Key("drive.scan.optimum_at_or_below", "", "true: the optimum's distortion is at most the grid's best"),
    ],
    "orbit": [
        *_common([Key("status.stable", "", "whether the orbit is stable")],
                 [Key("provenance.mesh.widths", "1", "interval widths (fractions of the period)"),
                  Key("provenance.mesh.smallest_interval", "1", "smallest interval width"),
                  Key("provenance.mesh.largest_interval", "1", "largest interval width")],
                 [Key("provenance.solver", "", "orbit solver statistics: method (newton | ipopt | shooting), "
                      "status, iterations, start, attempts, meshes (where it refined), times (the keys vary "
                      "with the method)")]),
        Key("orbit", "", "the periodic orbit (with study.startup: the one start-up reaches, where it reaches one)"),
        *_orbit_block("orbit"),
        Key("coexisting_orbits", "", "other periodic orbits solved at the same parameters, each an orbit block "
            "(empty: none found)"),
        *_orbit_block("coexisting_orbits[]"),
    ],
    "sweep": [
        *_common([], [], [
            Key("provenance.start_orbit", "", "solver statistics of the orbit at the start of the range"),
            Key("provenance.continuation", "", "continuation statistics: corrector, steps, Jacobian "
                "evaluations, rejected steps, folds stepped over, times")]),
        Key("sweep", "", "the branch summary"),
        Key("sweep.parameter", "", "the continuation parameter as given (study.parameter)"),
        Key("sweep.key_path", "", "its key path in the problem file"),
        Key("sweep.points", "", "number of branch points (the length of `orbits`)"),
        Key("sweep.special_points", "", "folds, period doublings, Neimark-Sacker and branch points, in branch order"),
        Key("sweep.special_points[].kind", "", "fold | period_doubling | neimark_sacker | branch_point"),
        Key("sweep.special_points[].parameter", "parameter units", "located parameter value"),
        Key("sweep.special_points[].frequency_hz", "Hz", "drive frequency there"),
        Key("sweep.special_points[].between_points", "", "indices of the branch points either side"),
        Key("sweep.special_points[].located", "", "true if located by bisection, false: the nearer point"),
        Key("sweep.special_points[].confirmed_by_cvodes", "", "a CVODES multiplier confirms it (null: not verified)"),
        Key("sweep.special_points[].stepped_over", "", "a fold CVODES does not confirm: the branch jumps past it"),
        Key("sweep.special_points[].stroke_amplitude_deg", "deg", "stroke amplitude there"),
        Key("sweep.special_points[].mean_lift_gf", "gf", "mean lift there"),
        Key("sweep.special_points[].aero_power_W", "W", "mean aerodynamic power there"),
        Key("sweep.special_points[].collocation_multipliers", "1", "multipliers of the collocation monodromy, [re, im]"),
        Key("sweep.special_points[].floquet_multipliers", "1", "CVODES Floquet multipliers, [re, im]", optional=True),
        Key("sweep.special_points[].periodicity_residual", "1", "CVODES periodicity residual", optional=True),
        Key("sweep.peaks", "", "branch maxima, refined by a parabola"),
        Key("sweep.peaks.stroke_amplitude", "", "largest stroke amplitude: value_deg, parameter, frequency_hz, stable"),
        Key("sweep.peaks.stroke_amplitude.value_deg", "deg", "the peak value"),
        Key("sweep.peaks.stroke_amplitude.parameter", "parameter units", "where"),
        Key("sweep.peaks.stroke_amplitude.frequency_hz", "Hz", "drive frequency there"),
        Key("sweep.peaks.stroke_amplitude.stable", "", "whether the nearest branch point is stable"),
        Key("sweep.peaks.mean_lift", "", "largest mean lift: value_gf, parameter, frequency_hz, stable"),
        Key("sweep.peaks.mean_lift.value_gf", "gf", "the peak value"),
        Key("sweep.peaks.mean_lift.parameter", "parameter units", "where"),
        Key("sweep.peaks.mean_lift.frequency_hz", "Hz", "drive frequency there"),
        Key("sweep.peaks.mean_lift.stable", "", "whether the nearest branch point is stable"),
        Key("sweep.jumps", "", "the bench sweeps' jumps: where a stable stretch ends and the motion settles on an "
            "orbit min_jump_deg or more away in stroke amplitude (one per fold and sweep direction)"),
        Key("sweep.jumps[].direction", "", "up | down: to a larger or smaller stroke amplitude"),
        Key("sweep.jumps[].parameter", "parameter units", "where the stable stretch ends (the fold)"),
        Key("sweep.jumps[].sweep", "", "increasing | decreasing: the sweep direction that jumps"),
        Key("sweep.jumps[].at", "", "fold | loss_of_stability (a period doubling or Neimark-Sacker point)"),
        Key("sweep.jumps[].from_stroke_amplitude_deg", "deg", "stroke amplitude before the jump"),
        Key("sweep.jumps[].to_stroke_amplitude_deg", "deg", "stroke amplitude of the landing orbit"),
        Key("sweep.jumps[].landing_parameter", "parameter units", "where the landing was marched"),
        Key("sweep.jumps[].landing_cycles", "", "CVODES cycles of the landing march"),
        Key("sweep.hysteresis_band", "parameter units", "[low, high] of each band: a stretch between two jumps "
            "where the increasing and the decreasing sweep are on different orbits"),
        Key("sweep.micro_folds", "", "changes of stroke amplitude below min_jump_deg where a stable stretch "
            "ends (the lock's grazing micro-folds): from, to, reason, sweep, span_deg"),
        Key("sweep.micro_folds[].from", "parameter units", "lower end"),
        Key("sweep.micro_folds[].to", "parameter units", "upper end"),
        Key("sweep.micro_folds[].reason", "", "micro_fold (an S of the branch) | loss_of_stability"),
        Key("sweep.micro_folds[].sweep", "", "increasing | decreasing: the bench sweep that meets it"),
        Key("sweep.micro_folds[].span_deg", "deg", "its span of stroke amplitude"),
        Key("sweep.unstable_stretches", "", "stretches with no stable period-1 orbit (from, to, reason, sweep)"),
        Key("sweep.gaps", "", "stretches a bench sweep could not cover (from, to, reason, sweep): "
            "the sweep does not succeed"),
        Key("sweep.pieces", "", "the traced pieces of the branch: method (continuation | orbit_by_orbit), status, "
            "message, points [first, last] (indices of orbits), from, to"),
        Key("sweep.walks", "", "the bench sweeps, increasing and decreasing: their stretches along the pieces "
            "(from, to, piece, method, points [first, last])"),
        Key("orbits", "", "every branch point, piece after piece, in branch order: an orbit plus the keys below"),
        Key("orbits[].parameter", "parameter units", "the parameter value"),
        Key("orbits[].piece", "", "the index of its piece (sweep.pieces)"),
        *_orbit_block("orbits[]"),
        Key("orbits[].stable", "", "stability (CVODES multipliers, or the collocation's where not verified)"),
        Key("orbits[].collocation_multipliers", "1", "multipliers of the collocation monodromy, [re, im]"),
        Key("orbits[].arclength", "1", "arclength along the branch"),
        Key("orbits[].newton_iterations", "", "corrector iterations of the point"),
    ],
    "codesign": [
        *_common([Key("status.stable", "", "whether the orbit of every operating point is stable")],
                 [Key("provenance.mesh.widths", "", "adapted to each pass's orbit")],
                 [Key("provenance.solver", "", "the NLP: method (nlp) and the keys of codesign.kkt")]),
        Key("codesign", "", "the optimum"),
        Key("codesign.objective", "", "objective kind, aggregate, value at the optimum and at the start"),
        Key("codesign.objective.kind", "", "study.objective.kind"),
        Key("codesign.objective.aggregate", "", "weighted | worst"),
        Key("codesign.objective.value", "1", "optimal cost"),
        Key("codesign.objective.initial_value", "1", "cost of the starting design"),
        Key("codesign.variables", "", "every design variable"),
        Key("codesign.variables.<name>", "", "one design variable (its name as in study.variables)"),
        Key("codesign.variables.<name>.value", "variable units", "optimal value"),
        Key("codesign.variables.<name>.initial", "variable units", "starting value"),
        Key("codesign.variables.<name>.lower", "variable units", "lower bound"),
        Key("codesign.variables.<name>.upper", "variable units", "upper bound (null: none)"),
        Key("codesign.variables.<name>.at_bound", "", "lower | upper | null"),
        Key("codesign.operating_points", "", "every operating point: an orbit plus the keys below"),
        Key("codesign.operating_points[].label", "", "the drive condition"),
        Key("codesign.operating_points[].weight", "1", "weight in the objective"),
        Key("codesign.operating_points[].cost", "1", "the point's cost"),
        Key("codesign.operating_points[].verified_on", "", "the mesh of the verified orbit: intervals, note"),
        Key("codesign.operating_points[].verified_on.intervals", "", "collocation intervals"),
        Key("codesign.operating_points[].verified_on.note", "", "how the orbit was obtained"),
        *_orbit_block("codesign.operating_points[]"),
        Key("codesign.sensitivities", "", "d optimal cost / d bound of every active bound and requirement"),
        Key("codesign.sensitivities[].constraint", "", "which bound or requirement"),
        Key("codesign.sensitivities[].point", "", "operating point index (null: a design bound)"),
        Key("codesign.sensitivities[].bound", "constraint units", "the bound"),
        Key("codesign.sensitivities[].value", "constraint units", "the constrained value at the optimum"),
        Key("codesign.sensitivities[].d_cost_d_bound", "cost per unit", "sensitivity of the optimal cost"),
        Key("codesign.sensitivities[].unit", "", "the unit of d_cost_d_bound"),
        Key("codesign.parts", "", "study.parts: each part's form, material, sized, passes, fatigue_safety_factor, "
            "message (the spec's mechanism.parts has the rest); a part that fails makes status.code parts_fail",
            optional=True),
        Key("codesign.parts.<name>", "", "rotation_spring, flap_spring, lock, pterostigma"),
        *(Key(f"codesign.parts.<name>.{k}", "", "as in the spec's mechanism.parts") for k in
          ("form", "material", "sized", "passes", "fatigue_safety_factor", "message")),
        Key("codesign.sensitivities[].rows", "", "a path constraint (crank torque, motor current): its active "
            "collocation points, whose multipliers d_cost_d_bound sums", optional=True),
        Key("codesign.kkt", "", "IPOPT statistics: ipopt_status, iterations, solve_time_s, constraint_violation, "
            "passes, wall_time_s, method (reduced: also orbit_solves, newton_iterations; held_parts where the "
            "optimum holds its springs to their fatigue factor)"),
        Key("codesign.starts", "", "every start: initial, design, cost, status, iterations"),
        Key("codesign.starts[].initial", "variable units", "starting design"),
        Key("codesign.starts[].design", "variable units", "design reached"),
        Key("codesign.starts[].cost", "1", "cost reached"),
        Key("codesign.starts[].status", "", "IPOPT status"),
        Key("codesign.starts[].iterations", "", "IPOPT iterations"),
        Key("codesign.starts[].held_parts", "", "study.parts: the co-design run again from the optimum with its "
            "springs held to their fatigue factor (docs/model.md §13): each spring's held part, or why none",
            optional=True),
        Key("codesign.patterns", "", "the Fig. 8 patterns (study.patterns: true)", optional=True),
        Key("codesign.tolerances", "", "study.tolerances: the parts' bands (bands_pct, by part: flap_spring.K1, "
            "inertia.Jy, ..., drive.coupler_m under a four-bar; null where no band holds every requirement), the "
            "stack-up's first guess, sensitivity_per_percent, each requirement's check (margin, scatter_sd, "
            "needed_margin where it cannot hold), the confirming ensembles' scale_of_stack_up, scale_that_misses and "
            "count, and the yield they achieved", optional=True),
        Key("codesign.robust", "", "study.tolerances.robust_band_pct, where a requirement cannot hold: the "
            "co-design re-run with its limits backed off until its bands reach that size", optional=True),
        Key("codesign.robust.band_pct", "%", "the band the back-off is for"),
        Key("codesign.robust.constraints", "constraint units", "the tightened constraints"),
        Key("codesign.robust.success", "", "whether the robust optimum was found and verified"),
        Key("codesign.robust.status", "", "its status block (success, message, code, stable)"),
        Key("codesign.robust.cost", "1", "its cost"),
        Key("codesign.robust.design", "variable units", "its design variables"),
        Key("codesign.robust.operating_points", "", "label and metrics at each operating point"),
        Key("codesign.robust.tolerances", "", "its tolerance study against the original requirements (as "
            "codesign.tolerances)"),
        Key("codesign.robust.passes", "", "each robust co-design: back_off (requirement -> margin, its units), "
            "success, cost, smallest_band_pct"),
        Key("codesign.robust.spec", "", "<name>.robust.spec.yaml (null if no optimum)"),
        Key("codesign.patterns[].pattern", "", "optimal | no rotational stiffness | no rotational stiffness, "
            "original inertias"),
        Key("codesign.patterns[].design", "", "K_r1, K_r2, delta_Jy, delta_Jyz of the pattern"),
        Key("codesign.patterns[].success", "", "whether its orbit verified"),
        Key("codesign.patterns[].status", "", "the orbit's verification status"),
        Key("codesign.patterns[].periodicity_residual", "1", "CVODES periodicity residual"),
        Key("codesign.patterns[].stable", "", "stability"),
        Key("codesign.patterns[].lift_coefficient", "1", "lift coefficient"),
        Key("codesign.patterns[].lift_to_drag", "1", "mean lift / mean |drag|"),
        Key("codesign.patterns[].flip_phase_deg", "deg", "flip phase"),
        Key("codesign.patterns[].mean_lift_gf", "gf", "mean lift"),
        Key("codesign.patterns[].stroke_amplitude_deg", "deg", "stroke amplitude"),
        Key("codesign.patterns[].samples", "1, deg", "t_over_T and theta_r_deg over one period"),
        Key("orbit", "", "the orbit at the first operating point (absent if the study found none)", optional=True),
        *_orbit_block("orbit"),
    ],
    "fit": [
        *_common([Key("status.identifiable", "", "false where the data cannot determine the parameters")], [],
                 [Key("provenance.data", "", "the data file: file (as in study.data), sha256, rows, values"),
                  *(Key(f"provenance.data.{k}", "", m) for k, m in (
                      ("file", "study.data"), ("sha256", "SHA-256 hash of the file's bytes"),
                      ("rows", "data rows"), ("values", "measured values (cells that are not empty)"))),
                  Key("provenance.solver", "", "method, iterations, orbit_solves, newton_iterations, marches "
                      "(bench-sweep jumps at the start), solve_time_s")]),
        Key("fit", "", "the estimates and their uncertainty"),
        Key("fit.parameters", "", "every fitted parameter, in the order of study.parameters"),
        Key("fit.parameters.<name>", "", "one parameter (its key path)"),
        Key("fit.parameters.<name>.estimate", "parameter units", "the estimate"),
        Key("fit.parameters.<name>.initial", "parameter units", "the starting value"),
        Key("fit.parameters.<name>.standard_error", "parameter units", "from the covariance (null: not determined)"),
        Key("fit.parameters.<name>.ci95", "parameter units", "95 % Wald interval [low, high] (null: not determined)"),
        Key("fit.parameters.<name>.at_bound", "", "false | lower | upper"),
        Key("fit.parameters.<name>.lower", "parameter units", "lower bound (null: none)"),
        Key("fit.parameters.<name>.upper", "parameter units", "upper bound (null: none)"),
        Key("fit.parameters.<name>.unit", "", "the parameter's unit"),
        Key("fit.parameters.<name>.profile_ci95", "parameter units", "95 % profile-likelihood interval (chi2 + "
            "3.84); an end is null where the profile did not reach it", optional=True),
        Key("fit.correlation", "1", "correlation matrix of the estimates, in the order of parameters"),
        Key("fit.chi2", "1", "sum of the squared residuals at the estimate"),
        Key("fit.dof", "", "degrees of freedom: data values - fitted parameters"),
        Key("fit.reduced_chi2", "1", "chi2 / dof"),
        Key("fit.initial_chi2", "1", "chi2 at the starting values"),
        Key("fit.points", "", "one per data row"),
        Key("fit.points[].frequency_hz", "Hz", "the row's drive frequency"),
        Key("fit.points[].direction", "", "up | down: the bench sweep whose branch the row's orbit is on"),
        *(k for name in COLUMNS for k in (
            Key(f"fit.points[].{name}", "", "a measured column of the row", optional=True),
            *(Key(f"fit.points[].{name}.{part}", "column units", meaning) for part, meaning in (
                ("measured", "the data value"), ("sd", "its standard deviation (weights equal: 1)"),
                ("fitted", "the model's value at the estimate"), ("initial", "the model's value at the start"),
                ("residual", "(fitted - measured) / sd"))))),
        Key("fit.points[].stable", "", "stability of the row's orbit at the estimate", optional=True),
        Key("fit.points[].verification", "", "the CVODES verification status of that orbit", optional=True),
        Key("fit.identifiable", "", "false where the Jacobian is rank-deficient"),
        Key("fit.message", "", "the parameter combination the data cannot separate", optional=True),
        Key("fit.covariance", "", "the Gauss-Newton covariance (J^T W J)^-1, the orbits eliminated"),
        Key("fit.covariance.method", "", "gauss_newton"),
        Key("fit.covariance.condition_number", "1", "condition number of J^T W J in the scaled parameters"),
        Key("fit.covariance.scaled_by_reduced_chi2", "", "true for weights equal"),
        Key("fit.covariance.matrix", "parameter units", "the covariance matrix"),
        Key("fit.covariance.intervals", "", "student_t (scaled) | normal (absolute)"),
        Key("fit.profiles", "", "study.profiles: [value, chi2] along each parameter, the others refitted",
            optional=True),
        Key("fit.profiles.<name>", "", "the profile of one parameter"),
        Key("fitted_problem", "", "<name>.fitted.yaml, written beside (null where no orbit was found)"),
        Key("orbits", "", "the verified orbit of every operating point (frequency and direction) at the estimate"),
        Key("orbits[].direction", "", "up | down"),
        *_orbit_block("orbits[]"),
    ],
    "ensemble": [
        *_head("true if every sample has its row and at least one was solved (exit status 0)",
               "samples, solved, yield", "completed | no_sample_solved",
               "versions, the base study, the verification integrator, times", " (the workers run the same)"),
        Key("provenance.base_study", "", "orbit | sweep | codesign"),
        Key("provenance.integrator", "", "the verification of every sample's orbits"),
        Key("provenance.integrator.name", "", "cvodes"),
        Key("provenance.integrator.tolerance", "1", "relative and absolute tolerance"),
        Key("provenance.wall_time_s", "s", "wall time, the cluster's start included"),
        Key("provenance.compile_time_s", "s", "time the client waited for the C compiler"),
        Key("provenance.date", "", "UTC time the study ended (ISO 8601)"),
        Key("ensemble", "", "the outcome of the samples; one row each in the table"),
        Key("ensemble.samples", "", "samples in the plan"),
        Key("ensemble.method", "", "monte_carlo | latin_hypercube | grid"),
        Key("ensemble.seed", "", "study.seed"),
        Key("ensemble.succeeded", "", "samples whose base study succeeded"),
        Key("ensemble.failed", "", "samples that did not (each a row with its status)"),
        Key("ensemble.failures", "", "failed samples by status"),
        *(Key(f"ensemble.failures.{s}", "", f"samples with status {s}") for s in
          ("solver_failed", "exception", "worker_lost", "timeout")),
        Key("ensemble.yield", "1", "fraction of all samples that succeed and meet every requirement"),
        Key("ensemble.yield_ci95", "1", "95 % Wilson interval of the yield (failed samples count as not meeting)"),
        Key("ensemble.requirements", "", "each requirement of study.requirements"),
        Key("ensemble.requirements.<name>", "", "limit, met (fraction of all samples), metric and the sampled "
            "parameter with the largest |standardized regression coefficient| on it (most_influential)"),
        Key("ensemble.stable_fraction", "1", "fraction of the solved samples that are stable"),
        Key("ensemble.quantiles", "", "p05, p50, p95 and mean of every metric over the solved samples"),
        Key("ensemble.quantiles.<name>", "metric units", "one metric (a column of the table)"),
        Key("ensemble.sensitivities", "", "standardized regression coefficients: sampled parameter (key path "
            "or group:<name>) -> metric -> coefficient"),
        Key("ensemble.sensitivities.<name>", "1", "one sampled parameter"),
        Key("ensemble.sensitivities_r2", "1", "R^2 of the linear fit behind the coefficients, per metric"),
        Key("ensemble.sensitivity_method", "", "how the sensitivities were computed"),
        Key("ensemble.starts", "", "samples by how their solve started: predicted (from the nominal orbit's "
            "sensitivities), warm (the nearest orbit solved before), cold, sweep, codesign"),
        Key("ensemble.table", "", "<name>.samples.parquet (or .csv), written beside"),
        Key("ensemble.workers", "", "Dask workers that ran the samples (0: every chunk was resumed)"),
        Key("ensemble.chunks", "", "Dask tasks: chunks of consecutive samples"),
        Key("ensemble.chunk_size", "", "samples per chunk"),
        Key("ensemble.scheduler", "", "local, or the scheduler's address"),
        Key("ensemble.resumed_chunks", "", "chunks read back from the parts of an earlier run (--resume)"),
    ],
    "fitted": [
        Key("format", "", "thorax-ocp/1: a problem file"),
        Key("name", "", "<name>_fitted"),
        Key("description", "", "which fit it comes from"),
        Key("model", "", "the model with the estimates"),
        Key("discretization", "", "the fit's"),
        Key("verification", "", "the fit's"),
        Key("study", "", "kind orbit (at the model's own drive frequency)"),
    ],
    "spec": [
        Key("format", "", "thorax-ocp/1: a problem file"),
        Key("name", "", "<name>_tuned"),
        Key("description", "", "which study tuned it"),
        Key("model", "", "the model with the optimal design values"),
        Key("discretization", "", "the study's"),
        Key("verification", "", "the study's"),
        Key("study", "", "kind orbit (at the first operating point)"),
        Key("mechanism", "", "what a builder needs; not used by any study"),
        Key("mechanism.source", "", "study, problem, objective, cost, success, operating_points; a robust "
            "spec (<name>.robust.spec.yaml) also robust: true and its tightened constraints"),
        Key("mechanism.tolerances", "", "the co-design's tolerance study (codesign.tolerances, 4 significant "
            "digits) but the parts' bands and sensitivities, which are in the parts' sections: target_yield, "
            "objective, samples, method, requirements, stack_up_bands_pct, scale_of_stack_up, "
            "scale_that_misses, confirming_ensembles, achieved (yield, yield_ci95, samples)", optional=True),
        Key("mechanism.parts", "", "study.parts: the mechanism's parts (docs/model.md §13)", optional=True),
        Key("mechanism.parts.<name>", "", "rotation_spring, flap_spring, lock, pterostigma"),
        Key("mechanism.parts.<name>.form", "", "cantilever_rod, torsion_bar, helical_torsion_pair, elastic_band, "
            "tube; the lock's: stop lock | paper lock"),
        *(Key(f"mechanism.parts.<name>.{k}", unit, what, optional=True) for k, unit, what in (
            ("material", "", "the catalog's material (null: not sized)"),
            ("sized", "", "false where the form cannot give the stiffness (the message says why)"),
            ("passes", "", "meets its static allowable and the fatigue factor (a tube: true)"),
            ("message", "", "what was chosen, or why not"),
            ("dimensions", "m", "diameter_m, length_m, offset_m (rod); mean_diameter_m, active_turns, body_length_m "
             "(coils); outside_diameter_m, inside_diameter_m, length_m (tube)"),
            ("law", "", "the form's equivalent K1_N_m_per_rad, K2_N_m_per_rad3 (least squares over the range), the "
             "tuned ones and max_departure_pct, of the peak torque"),
            ("deflection_range_deg", "deg", "[min, max] deflection over the orbits"),
            ("peak_stress_MPa", "MPa", "largest stress over the cycle (normal in bending, shear in torsion)"),
            ("allowable_MPa", "MPa", "static allowable"),
            ("fatigue_safety_factor", "1", "Goodman factor of the worst rainflow cycle (a composite: its allowable over "
             "the peak stress)"),
            ("required_fatigue_safety_factor", "1", "study.parts.fatigue_safety_factor"),
            ("cycles", "1", "flap cycles of the fatigue check"),
            ("miner_damage", "1", "Miner's sum of the rainflow cycles over `cycles` (null: a composite)"),
            ("mass_g", "g", "mass (a coil pair: both)"),
            ("tolerances_pct", "%", "each dimension's tolerance if it alone took the stiffness band"),
            ("acceptance", "", "the torque gauge's table"),
            ("acceptance[].deflection_deg", "deg", "deflection"),
            ("acceptance[].torque_N_m", "N m", "the part's own law there (the tuned law where not sized)"),
            ("acceptance[].low_N_m", "N m", "lower end of the stiffness band"),
            ("acceptance[].high_N_m", "N m", "upper end of the stiffness band"),
            ("lock_angle_deg", "deg", "the lock: theta_r* where it engages"),
            ("peak_contact_torque_N_m", "N m", "the lock: largest contact torque"),
            ("contacts_per_cycle", "1", "the lock: entries into |theta_r| >= theta_r* a cycle"),
            ("contacts", "1", "the lock: contacts over `cycles`"),
            ("inertia_added_kg_m2", "kg m^2", "the tube: its own inertia (Jx, Jy, Jz), added to the spec's wing"))),
        Key("mechanism.drive", "", "the drive of the first operating point"),
        Key("mechanism.drive.frequency_hz", "Hz", "drive frequency"),
        Key("mechanism.drive.amplitude_deg", "deg", "drive amplitude Theta_e"),
        *(key for link in LINKS for key in _tolerance_keys("drive", link, f"the four-bar's {link[:-2]} link")),
        Key("mechanism.flap_spring", "", "the flap spring to build"),
        Key("mechanism.flap_spring.law", "", "tau = K1 d + K2 d^3, d = theta_e - theta_f"),
        Key("mechanism.flap_spring.K1_N_m_per_rad", "N m/rad", "linear stiffness"),
        Key("mechanism.flap_spring.K2_N_m_per_rad3", "N m/rad^3", "cubic stiffness"),
        *_tolerance_keys("flap_spring", "K1", "K1"),
        *_tolerance_keys("flap_spring", "K2", "K2"),
        Key("mechanism.flap_spring.deflection_range_deg", "deg", "[min, max] deflection over the cycles"),
        Key("mechanism.flap_spring.peak_torque_N_m", "N m", "largest |torque|"),
        Key("mechanism.flap_spring.peak_energy_J", "J", "largest stored energy"),
        Key("mechanism.flap_spring.drive_frequency_hz", "Hz", "drive frequency"),
        Key("mechanism.inertia", "", "wing plus pterostigma inertias after scaling"),
        Key("mechanism.inertia.Jy_kg_m2", "kg m^2", "J_y"),
        Key("mechanism.inertia.Jyz_kg_m2", "kg m^2", "J_yz"),
        *_tolerance_keys("inertia", "Jy", "J_y"),
        *_tolerance_keys("inertia", "Jyz", "J_yz"),
        Key("mechanism.inertia.delta_Jy", "1", "scaling of J_y"),
        Key("mechanism.inertia.delta_Jyz", "1", "scaling of J_yz"),
        Key("mechanism.inertia.note", "", "what the values are"),
        Key("mechanism.rotation_spring", "", "the rotation spring and lock to build (full model)", optional=True),
        Key("mechanism.rotation_spring.law", "", "tau = K1 theta_r + K2 theta_r^3, plus the lock"),
        Key("mechanism.rotation_spring.K1_N_m_per_rad", "N m/rad", "linear stiffness"),
        Key("mechanism.rotation_spring.K2_N_m_per_rad3", "N m/rad^3", "cubic stiffness"),
        Key("mechanism.rotation_spring.K3_N_m_per_rad", "N m/rad", "lock stiffness"),
        Key("mechanism.rotation_spring.lock_angle_deg", "deg", "theta_r* where the lock engages"),
        Key("mechanism.rotation_spring.damping_N_m_s_per_rad", "N m s/rad", "rotational damping"),
        *_tolerance_keys("rotation_spring", "K1", "K1"),
        *_tolerance_keys("rotation_spring", "K2", "K2"),
        *_tolerance_keys("rotation_spring", "damping", "the damping"),
        Key("mechanism.rotation_spring.deflection_range_deg", "deg", "[min, max] theta_r over the cycles"),
        Key("mechanism.rotation_spring.peak_spring_torque_N_m", "N m", "largest |spring torque|"),
        Key("mechanism.rotation_spring.peak_lock_torque_N_m", "N m", "largest lock torque"),
        Key("mechanism.rotation_spring.peak_energy_J", "J", "largest stored energy"),
        Key("mechanism.rotation_spring.drive_frequency_hz", "Hz", "drive frequency"),
    ],
}


def documented_keys(kind: str, prefix: str = "") -> tuple[set[str], set[str]]:
    """(required, optional) keys directly below `prefix` in the result file of `kind`."""
    required, optional = set(), set()
    head = f"{prefix}." if prefix else ""
    for key in RESULT_KEYS[kind]:
        if key.path.startswith(head) and "." not in key.path[len(head):]:
            (optional if key.optional else required).add(key.path[len(head):])
    return required, optional
