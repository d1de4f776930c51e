"""Run the study of a problem and assemble its result document (docs/problem-files.md).

`run_problem(spec)` builds the solver of the problem, runs its study (`orbit`,
`sweep`, `codesign` or `fit`) and returns a `StudyOutcome`: the result document (plain data,
ready for YAML) and the objects behind it (for plots). No YAML or CLI here.
"""
from __future__ import annotations

import platform
import time
from dataclasses import dataclass, field, replace
from importlib import metadata

import casadi as ca
import numpy as np

from . import build, catalog, configure, native
from .codesign import CodesignResult, CodesignSolver
from .codesign.sensitivities import mechanism_data, significant, tidy
from .continuation import ContinuationSettings
from .fit import FitResult, FitSolver
from .measurements import COLUMNS, Measurements, read_measurements
from .metrics import GRAM_FORCE, result_metrics
from .model import PARAM_LAYOUT
from .orbit import OrbitResult, OrbitSolver, VerificationOptions
from .problem import ProblemSpec, parse_problem
from .startup import Startup, reached_orbit, startup_of
from .sweep import SweepResult, SweepSolver

RESULT_FORMAT = "thorax-ocp-result/1"
PLOT_SAMPLES = 2001      # figures resolve the lock's pitch ringing
#: peaks of a sweep in the result file: metric -> (key, factor from SI/rad)
PEAK_UNITS = {"stroke_amplitude": ("value_deg", 180 / np.pi), "mean_lift": ("value_gf", 1 / GRAM_FORCE)}


@dataclass(frozen=True)
class StudyOutcome:
    success: bool
    document: dict
    orbit: OrbitResult | None = None
    plot_samples: dict = field(default_factory=dict, repr=False)   # dense samples for figures
    sweep: SweepResult | None = None
    codesign: CodesignResult | None = None
    spec_document: dict | None = None       # codesign: the tuned mechanism as a problem file
    robust_spec_document: dict | None = None    # codesign: the robust optimum's (study.tolerances.robust_band_pct)
    fit: FitResult | None = None
    fitted_document: dict | None = None     # fit: the model with the estimates as a problem file
    table: object | None = None             # ensemble: the samples (a pyarrow Table)


def verification_options(spec: ProblemSpec) -> VerificationOptions:
    v = spec.verification
    return VerificationOptions(v.periodicity_tolerance, v.energy_tolerance, v.integrator_tolerance)


def build_solver(spec: ProblemSpec) -> OrbitSolver:
    """The orbit solver of a problem (study `orbit`'s `solver: ipopt`: IPOPT alone)."""
    ipopt_only = spec.study.kind == "orbit" and spec.study.solver == "ipopt"
    return OrbitSolver(configure.model_structure(spec), configure.mesh(spec), verification_options(spec),
                       newton=not ipopt_only, max_intervals=spec.discretization.max_intervals)


def orbit_block(result: OrbitResult, samples: dict | None, startup: Startup | None = None) -> dict:
    """The `orbit` mapping of a result file (without `samples` if None; `startup: null` without a
    start-up march)."""
    metrics = result_metrics(result.metrics)
    metrics["floquet_multipliers"] = complex_pairs(result.floquet_multipliers)
    metrics["stable"] = result.stable
    metrics["periodicity_residual"] = result.periodicity_residual
    return {
        "frequency_hz": result.frequency_hz,
        "initial_state": [float(v) for v in result.initial_state],
        "metrics": metrics,
        "verification": {
            "status": result.status,
            "energy_balance_error": result.energy_balance_error,
            "intervals": int(result.orbit.widths.size),     # the mesh it verified on (it refines itself)
        },
        **({} if samples is None else {"samples": {k: np.asarray(v, dtype=float).tolist()
                                                   for k, v in samples.items() if k != "theta_e"}}),
        "startup": None if startup is None else startup.block(),
    }


def complex_pairs(values) -> list[list[float]]:
    """Complex numbers as [re, im] pairs (docs/problem-files.md floquet_multipliers)."""
    return [[float(z.real), float(z.imag)] for z in values]


@dataclass(frozen=True)
class Clock:
    """When a study started: the wall clock and the time this process had waited for the C compiler."""

    wall: float = field(default_factory=time.perf_counter)
    compiling: float = field(default_factory=build.waited)

    def times(self, build_time: float) -> dict:
        """The provenance's times since the start (the solver's build, the compiler's waits within
        the build or later: once per machine and model structure, and the wall time), the kernels
        that ran and the date."""
        return {"build_time_s": build_time, "compile_time_s": build.waited() - self.compiling,
                "kernels": native.kernels(), "wall_time_s": time.perf_counter() - self.wall,
                "date": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())}


def provenance(solver: OrbitSolver, result: OrbitResult, clock: Clock) -> dict:
    return {
        **_versions(),
        # the mesh the orbit verified on (finer than the problem's where it refined itself)
        "mesh": {"intervals": int(result.orbit.widths.size), "degree": solver.mesh.degree,
                 "scheme": solver.mesh.scheme, "widths": result.solver["mesh"],
                 "smallest_interval": float(result.orbit.widths.min()),
                 "largest_interval": float(result.orbit.widths.max())},
        "solver": dict(result.solver),
        "integrator": {"name": "cvodes", "tolerance": solver.verification.integrator_tolerance},
        **clock.times(solver.build_time),
    }


def _versions() -> dict:
    return {"thorax_ocp": metadata.version("thorax-ocp"), "casadi": ca.__version__,
            "numpy": np.__version__, "python": platform.python_version()}


def run_problem(spec: ProblemSpec, progress=None, data: Measurements | None = None) -> StudyOutcome:
    """Run the problem's study and return its result document.

    An orbit does not wait for kernels that are not compiled yet (they run on the virtual
    machine and are compiled in the background); sweeps, co-designs and fits, which evaluate them
    many times, wait (environment THORAX_OCP_BUILD overrides). `progress(phase, done, total)`
    is called as a sweep advances. `data`: a fit's measurements (default: `study.data` read
    relative to the working directory)."""
    run = {"sweep": run_sweep, "codesign": run_codesign, "fit": run_fit}.get(spec.study.kind)
    with build.building(build.study_policy("background" if run is None else "wait")):
        if run is run_fit:
            return run_fit(spec, progress, data)
        return run_orbit(spec) if run is None else run(spec, progress)


def run_orbit(spec: ProblemSpec) -> StudyOutcome:
    """Study `orbit`: the periodic orbit of the problem, verified."""
    clock = Clock()
    solver = build_solver(spec)
    p = configure.parameter_vector(spec)
    result = solver.solve(p)
    startup, coexisting = None, []
    if spec.study.startup:
        result, startup, coexisting = reached_orbit(solver, p, result)
    samples = solver.samples(result, spec.study.samples)
    document = {
        "format": RESULT_FORMAT,
        "name": spec.name,
        "status": {"success": result.success, "message": result.message, "code": result.status,
                   "stable": result.stable},
        "problem": spec.to_dict(),
        "provenance": provenance(solver, result, clock),
        "orbit": orbit_block(result, samples, startup),
        "coexisting_orbits": [orbit_block(other, solver.samples(other, spec.study.samples),
                                          replace(startup, attracting=False)) for other in coexisting],
    }
    return StudyOutcome(result.success, document, result, solver.samples(result, PLOT_SAMPLES))


def continuation_settings(spec: ProblemSpec) -> ContinuationSettings:
    st = spec.study
    return ContinuationSettings(
        start=st.start, stop=st.stop, step=st.step, min_step=st.min_step, max_step=st.max_step,
        max_points=st.max_points, tolerance=st.newton_tolerance, max_iterations=st.max_newton_iterations,
        target_iterations=st.target_newton_iterations, scale=st.scale)


def run_sweep(spec: ProblemSpec, progress=None) -> StudyOutcome:
    """Study `sweep`: the branch, its special points, peaks and jumps (module `sweep`)."""
    clock = Clock()
    st = spec.study
    key = catalog.canonical_key_path(st.parameter)
    name, factor = configure.key_path_parameter(key)
    solver = SweepSolver(configure.model_structure(spec), configure.mesh(spec), name, factor,
                         verification_options(spec), max_intervals=spec.discretization.max_intervals)
    result = solver.solve(configure.parameter_vector(spec), continuation_settings(spec), st.verify, progress,
                          np.radians(st.min_jump_deg))
    orbit_solver = solver.orbit_solver

    def orbit_entry(pt) -> dict:
        samples = orbit_solver.samples(pt.result, st.samples) if st.samples else None
        verified = st.startup and pt.result.status == "verified"
        block = orbit_block(pt.result, samples, startup_of(orbit_solver, pt.result) if verified else None)
        return {"parameter": pt.parameter, "piece": pt.piece, **block, "stable": pt.stable,
                "collocation_multipliers": complex_pairs(pt.collocation_multipliers),
                "arclength": pt.arclength, "newton_iterations": pt.newton_iterations}

    def special_entry(sp) -> dict:
        m = sp.point.result.metrics
        entry = {"kind": sp.kind, "parameter": sp.point.parameter, "frequency_hz": sp.point.result.frequency_hz,
                 "between_points": [sp.index - 1, sp.index], "located": sp.located,
                 "confirmed_by_cvodes": sp.confirmed, "stepped_over": sp.stepped_over,
                 "stroke_amplitude_deg": float(np.degrees(m["stroke_amplitude"])),
                 "mean_lift_gf": m["mean_lift"] / GRAM_FORCE, "aero_power_W": m["aero_power"],
                 "collocation_multipliers": complex_pairs(sp.point.collocation_multipliers)}
        if sp.point.result.status != "unverified":
            entry["floquet_multipliers"] = complex_pairs(sp.point.result.floquet_multipliers)
            entry["periodicity_residual"] = sp.point.result.periodicity_residual
        return entry

    peaks = {name: {PEAK_UNITS[name][0]: v["value"] * PEAK_UNITS[name][1], "parameter": v["parameter"],
                    "frequency_hz": v["frequency_hz"], "stable": v["stable"]}
             for name, v in result.peaks.items()}
    jumps = [{"direction": j.direction, "parameter": j.parameter, "sweep": j.sweep, "at": j.at,
              "from_stroke_amplitude_deg": float(np.degrees(j.from_amplitude)),
              "to_stroke_amplitude_deg": float(np.degrees(j.to_amplitude)),
              "landing_parameter": j.landing, "landing_cycles": j.cycles} for j in result.jumps]

    def spans(items, amplitude=False) -> list[dict]:
        return [{"from": s.lower, "to": s.upper, "reason": s.reason, "sweep": s.sweep,
                 **({"span_deg": float(np.degrees(s.amplitude_span))} if amplitude else {})} for s in items]

    offsets = np.cumsum([0] + [len(pc.points) for pc in result.pieces])
    pieces = [{"method": pc.method, "status": pc.status, "message": pc.message,
               "points": [int(offsets[k]), int(offsets[k + 1]) - 1],
               "from": min(pt.parameter for pt in pc.points), "to": max(pt.parameter for pt in pc.points)}
              for k, pc in enumerate(result.pieces)]
    walks = {w.sweep: [{"from": st.lower, "to": st.upper, "piece": st.piece, "method": st.method,
                        "points": [int(offsets[st.piece]) + min(st.first, st.last),
                                   int(offsets[st.piece]) + max(st.first, st.last)]} for st in w.stretches]
             for w in result.walks}
    document = {
        "format": RESULT_FORMAT,
        "name": spec.name,
        "status": {"success": result.success, "message": result.message, "code": result.status},
        "problem": spec.to_dict(),
        "provenance": {**_versions(),
                       "mesh": {"intervals": orbit_solver.mesh.intervals, "degree": orbit_solver.mesh.degree,
                                "scheme": orbit_solver.mesh.scheme},
                       "start_orbit": result.start.solver if result.start else {},
                       "continuation": {"corrector": "Newton (condensed collocation)", **result.stats},
                       "integrator": {"name": "cvodes", "tolerance": orbit_solver.verification.integrator_tolerance},
                       **clock.times(solver.build_time)},
        "sweep": {"parameter": st.parameter, "key_path": key, "points": len(result.points),
                  "special_points": [special_entry(sp) for sp in result.special_points],
                  "peaks": peaks, "jumps": jumps,
                  "hysteresis_band": [list(b) for b in result.hysteresis_bands],
                  "micro_folds": spans(result.micro_folds, amplitude=True),
                  "unstable_stretches": spans(result.unstable_stretches), "gaps": spans(result.gaps),
                  "pieces": pieces, "walks": walks},
        "orbits": [orbit_entry(pt) for pt in result.points],
    }
    return StudyOutcome(result.success, document, result.start, sweep=result)


# ---------------------------------------------------------------------------
# Study codesign
# ---------------------------------------------------------------------------
#: the paper's Fig. 8 rotational patterns: name -> overrides of design variables of the catalog
#: (file units; None: the problem's own value)
PATTERNS = {"optimal": {}, "no rotational stiffness": {"K_r1": 0.0, "K_r2": 0.0},
            "no rotational stiffness, original inertias": {"K_r1": 0.0, "K_r2": 0.0, "delta_Jy": None,
                                                           "delta_Jyz": None}}
#: the design values each pattern reports: the variables any pattern overrides
PATTERN_VARIABLES = tuple(dict.fromkeys(name for o in PATTERNS.values() for name in o))


NLP_METHODS = {"reduced": "ipopt on the design (limited-memory Hessian), orbits by Newton, exact gradients",
               "full": "ipopt on design and orbits (structured exact Hessian)"}


def codesign_solver(spec: ProblemSpec, custom=()) -> CodesignSolver:
    st = spec.study
    p = configure.parameter_vector(spec)
    return CodesignSolver(configure.model_structure(spec), configure.mesh(spec),
                          configure.design_variables(spec, p), configure.operating_points(spec),
                          configure.objective(spec), configure.requirements(spec), list(custom),
                          verification_options(spec), ipopt={"max_iter": st.max_iterations},
                          method=st.method, smoothing_schedule=st.smoothing_schedule,
                          max_intervals=spec.discretization.max_intervals)


def run_codesign(spec: ProblemSpec, progress=None, custom=()) -> StudyOutcome:
    """Study `codesign` (package `codesign`): the optimum, its verification, sensitivities,
    the Fig. 8 patterns if asked, and the mechanism spec (a problem file)."""
    clock = Clock()
    st = spec.study
    solver = codesign_solver(spec, custom)
    p = configure.parameter_vector(spec)
    result = solver.solve(p, starts=list(st.starts), max_passes=st.max_passes, progress=progress)
    orbit_solver = solver.orbit_solver
    points = []
    for op, pt in zip(solver.points, result.points):
        block = orbit_block(pt.orbit, orbit_solver.samples(pt.orbit, st.samples), pt.startup)
        points.append({"label": op.label, "weight": op.weight, "cost": pt.cost,
                       # the mesh of the verified orbit: finer than the study's where its residual missed
                       "verified_on": {"intervals": int(pt.orbit.orbit.widths.size), "note": pt.orbit.solver["start"]},
                       **block})
    variables = {v.name: {"value": result.design[v.name], "initial": v.initial, "lower": v.lower,
                          "upper": None if not np.isfinite(v.upper) else v.upper,
                          "at_bound": _at_bound(result.design[v.name], v)} for v in solver.variables}
    codesign = {
        "objective": {"kind": st.objective.kind, "aggregate": st.objective.aggregate,
                      "value": result.cost, "initial_value": result.initial_cost},
        "variables": variables,
        "operating_points": points,
        "sensitivities": list(result.sensitivities),
        "kkt": result.kkt,
        "starts": list(result.starts),
    }
    if st.patterns and result.points:
        codesign["patterns"] = solve_patterns(solver, result, p)
    dense = [orbit_solver.samples(pt.orbit, PLOT_SAMPLES) for pt in result.points]
    document = {
        "format": RESULT_FORMAT,
        "name": spec.name,
        "status": {"success": result.success, "message": result.message, "code": result.status,
                   "stable": all(pt.orbit.stable for pt in result.points) if result.points else False},
        "problem": spec.to_dict(),
        "provenance": {**_versions(),
                       "mesh": {"intervals": solver.mesh.intervals, "degree": solver.mesh.degree,
                                "scheme": solver.mesh.scheme, "widths": "adapted to each pass's orbit"},
                       "solver": {"nlp": NLP_METHODS[solver.method], **result.kkt},
                       "integrator": {"name": "cvodes", "tolerance": orbit_solver.verification.integrator_tolerance},
                       **clock.times(solver.build_time)},
        "codesign": codesign,
    }
    if points:
        document["orbit"] = {k: v for k, v in points[0].items()
                             if k not in ("label", "weight", "cost", "verified_on")}
    mechanism = mechanism_spec(spec, solver, result, dense) if result.points else None
    return StudyOutcome(result.success, document, result.points[0].orbit if result.points else None,
                        dense[0] if dense else {}, codesign=result, spec_document=mechanism)


def _at_bound(value: float, v) -> str | None:
    for side, bound in (("lower", v.lower), ("upper", v.upper)):
        if np.isfinite(bound) and abs(value - bound) <= 1e-6 * max(abs(bound), abs(v.initial), 1e-12):
            return side
    return None


def solve_patterns(solver: CodesignSolver, result: CodesignResult, p: np.ndarray) -> list[dict]:
    """The paper's Fig. 8 comparison at the first operating point: the optimum, then K_r1 = K_r2 = 0
    with everything else optimal, then also the original inertias (delta_Jy = delta_Jyz of the problem).
    A pattern's orbit is solved warm from the optimum's, and cold (from the problem alone) if that
    one does not verify (without the spring the wing rings on its lock: several orbits coexist)."""
    optimum = result.points[0].orbit
    optimal, original = PARAM_LAYOUT.unpack(optimum.orbit.p), PARAM_LAYOUT.unpack(p)
    out = []
    for name, overrides in PATTERNS.items():
        q = dict(optimal)
        for key, value in overrides.items():
            param = catalog.design(key).parameter
            q[param] = original[param] if value is None else catalog.design(key).to_si(value)
        orbit = optimum if not overrides else solver.orbit_solver.solve(PARAM_LAYOUT.pack(q), warm=optimum.orbit)
        if not orbit.success:
            cold = solver.orbit_solver.solve(PARAM_LAYOUT.pack(q))
            orbit = cold if cold.success else orbit
        design = {key: float(q[catalog.design(key).parameter]) for key in PATTERN_VARIABLES}
        m = orbit.metrics
        samples = solver.orbit_solver.samples(orbit, 201)
        out.append({"pattern": name, "design": design,
                    "success": orbit.success, "status": orbit.status,
                    "periodicity_residual": float(orbit.periodicity_residual), "stable": orbit.stable,
                    "lift_coefficient": m["lift_coefficient"], "lift_to_drag": m["lift_to_drag"],
                    "flip_phase_deg": float(np.degrees(m["flip_phase"])),
                    "mean_lift_gf": m["mean_lift"] / GRAM_FORCE, "stroke_amplitude_deg": float(np.degrees(
                        m["stroke_amplitude"])),
                    "samples": {"t_over_T": (samples["t"] / samples["t"][-1]).tolist(),
                                "theta_r_deg": np.degrees(samples["theta_r"]).tolist()}})
    return out


def mechanism_spec(spec: ProblemSpec, solver: CodesignSolver, result: CodesignResult, dense: list[dict]) -> dict:
    """The tuned mechanism as a problem file (study orbit at the first operating point) plus the
    builder's data in `mechanism`: stiffness laws, deflection ranges, peak torques and energies
    over the cycles of every operating point (`dense`: their samples)."""
    first = result.points[0].orbit
    p = first.orbit.p
    q = PARAM_LAYOUT.unpack(p)
    data = spec.to_dict()
    m = data["model"]
    m["flap_spring"].update(K1=float(q["K_f1"]), K2=float(q["K_f2"]))
    m["excitation"].update(frequency_hz=tidy(q["omega_e"] / (2 * np.pi)), amplitude_deg=tidy(np.degrees(q["Theta_e"])))
    m["alpha_star_deg"] = tidy(np.degrees(q["alpha_star"]))
    if m["wing"].get("pterostigma"):
        m["wing"]["pterostigma"]["mass"] = float(q["m_pt"])
    mass, r, zeta = q["m_pt"], q["r_pt"], q["zeta_pt"]
    # the scalings act on wing + pterostigma; the spec states the scaled wing inertias (delta = 1)
    m["wing"]["inertia"]["Jy"] = float(q["delta_Jy"] * (q["Jy"] + mass * zeta ** 2) - mass * zeta ** 2)
    m["wing"]["inertia"]["Jyz"] = float(q["delta_Jyz"] * (q["Jyz"] + mass * r * zeta) - mass * r * zeta)
    if m.get("rotation_spring"):
        m["rotation_spring"].update(K1=float(q["K_r1"]), K2=float(q["K_r2"]), damping=float(q["mu_r"]))
    mechanism = {
        "source": {"study": "codesign", "problem": spec.name, "objective": spec.study.objective.kind,
                   "cost": result.cost, "success": result.success,
                   "operating_points": [op.label for op in solver.points]},
        **mechanism_data(solver.model, p, dense),
    }
    return significant(orbit_problem(
        data, f"{spec.name}_tuned", f"Mechanism tuned by the codesign study {spec.name}: its optimum, as an orbit "
        "problem (every number to 4 significant digits).", {"kind": "orbit", "samples": spec.study.samples},
        mechanism=mechanism))


def orbit_problem(data: dict, name: str, description: str, study: dict, **extra) -> dict:
    """A problem file of the model in `data` (a problem as a dict, its discretization and verification
    kept) with the given name, description and orbit study; checked to load back as a problem file."""
    problem = {"format": data["format"], "name": name, "description": description, "model": data["model"],
               "discretization": data["discretization"], "verification": data["verification"], "study": study,
               **extra}
    parse_problem(problem)
    return problem


# ---------------------------------------------------------------------------
# Study fit
# ---------------------------------------------------------------------------
FIT_METHOD = ("Levenberg-Marquardt on Gauss-Newton steps; orbits by Newton on the collocation equations, "
              "their parameter sensitivities by the implicit-function theorem")


def fit_solver(spec: ProblemSpec, data: Measurements) -> FitSolver:
    """The fit of a problem's study to its measurements (raises `ProblemError` on data the study cannot use)."""
    sd = configure.fit_sd(spec, data)
    solver = OrbitSolver(configure.model_structure(spec), configure.mesh(spec), verification_options(spec),
                         max_intervals=spec.discretization.max_intervals)
    return FitSolver(solver, configure.fit_parameters(spec), data, sd, scaled=spec.study.weights == "equal")


def run_fit(spec: ProblemSpec, progress=None, data: Measurements | None = None) -> StudyOutcome:
    """Study `fit` (module `fit`): the estimates, their uncertainty, the residuals, the verified orbits
    at the estimate, and the fitted model as an orbit problem."""
    clock = Clock()
    st = spec.study
    data = read_measurements(st.data) if data is None else data
    solver = fit_solver(spec, data)
    result = solver.solve(configure.fit_start(spec), st.max_iterations, st.tolerance,
                          st.profile_points if st.profiles else 0, progress)
    document = {
        "format": RESULT_FORMAT,
        "name": spec.name,
        "status": {"success": result.success, "message": result.message, "code": result.status,
                   "identifiable": result.identifiable},
        "problem": spec.to_dict(),
        "provenance": {**_versions(),
                       "mesh": {"intervals": solver.solver.mesh.intervals, "degree": solver.solver.mesh.degree,
                                "scheme": solver.solver.mesh.scheme},
                       "data": {"file": st.data, "sha256": data.sha256, "rows": int(data.frequency_hz.size),
                                "values": data.count},
                       "solver": {"method": FIT_METHOD, "iterations": result.iterations, **result.stats},
                       "integrator": {"name": "cvodes",
                                      "tolerance": solver.solver.verification.integrator_tolerance},
                       **clock.times(solver.solver.build_time)},
        "fit": fit_block(result, st.profiles),
        "fitted_problem": f"{spec.name}.fitted.yaml",
        "orbits": [{"direction": direction, **orbit_block(o, None)}
                   for (_, direction), o in zip(result.points, result.orbits)],
    }
    fitted = fitted_problem(spec, result) if result.orbits else None
    if fitted is None:
        document["fitted_problem"] = None
    return StudyOutcome(result.success, document, result.orbits[0] if result.orbits else None, fit=result,
                        fitted_document=fitted)


def fit_block(result: FitResult, profiles: bool) -> dict:
    """The `fit` mapping of a result file (docs/problem-files.md)."""
    def number(x) -> float | None:
        return float(x) if np.isfinite(x) else None

    parameters = {}
    for i, par in enumerate(result.parameters):
        entry = {"estimate": float(result.estimate[i]), "initial": par.initial,
                 "standard_error": number(result.standard_error[i]),
                 "ci95": [number(v) for v in result.ci95[i]] if np.isfinite(result.standard_error[i]) else None,
                 "at_bound": result.at_bound[i] or False,
                 "lower": number(par.lower), "upper": number(par.upper), "unit": par.scalar.unit}
        if result.profiles:
            entry["profile_ci95"] = list(result.profiles[i].ci95)
        parameters[par.key_path] = entry
    points = []
    for r, frequency in enumerate(result.row_point):
        orbit = result.orbits[frequency] if result.orbits else None
        row = {"frequency_hz": float(result.points[frequency][0]), "direction": result.points[frequency][1]}
        for c, name in enumerate(COLUMNS):
            if np.isfinite(result.measured[r, c]):
                row[name] = {"measured": float(result.measured[r, c]), "sd": float(result.sd[r, c]),
                             "fitted": number(result.fitted[r, c]), "initial": number(result.initial_fitted[r, c]),
                             "residual": number(result.residuals[r, c])}
        if orbit is not None:
            row.update(stable=orbit.stable, verification=orbit.status)
        points.append(row)
    block = {
        "parameters": parameters,
        "correlation": [[number(v) for v in row] for row in result.correlation],
        "chi2": number(result.chi2), "dof": result.dof, "reduced_chi2": number(result.reduced_chi2),
        "initial_chi2": number(result.initial_chi2),
        "points": points,
        "identifiable": result.identifiable,
        "covariance": {"method": "gauss_newton", "condition_number": number(result.condition_number),
                       "scaled_by_reduced_chi2": result.scaled,
                       "matrix": [[number(v) for v in row] for row in result.covariance],
                       "intervals": "student_t" if result.scaled else "normal"},
    }
    if not result.identifiable:
        block["message"] = result.message
    if profiles:
        block["profiles"] = {pr.key_path: [[float(v), float(c)] for v, c in zip(pr.values, pr.chi2)]
                             for pr in result.profiles}
    return block


def fitted_problem(spec: ProblemSpec, result: FitResult) -> dict:
    """The model with the estimates, as an orbit problem at the problem file's own drive frequency."""
    data = spec.to_dict()
    for par, value in zip(result.parameters, result.estimate):
        *sections, key = par.key_path.split(".")
        node = data
        for section in sections:
            node = node[section]
        node[key] = float(value)
    return orbit_problem(data, f"{spec.name}_fitted",
                         f"The model of {spec.name} with the parameters fitted to {spec.study.data} "
                         f"(chi2 {result.chi2:.4g} on {result.dof} degrees of freedom), as an orbit problem.",
                         {"kind": "orbit"})


def fit_responses(spec: ProblemSpec, outcome: StudyOutcome, margin: float = 0.1) -> dict:
    """The frequency responses of a fit at its initial and fitted parameters over the measured range,
    widened by `margin` of it each side (sweeps, continued through folds): label -> {"frequency_hz",
    "stable", "piece", and every column of `measurements.COLUMNS`: arrays}; a sweep that finds no
    orbit is left out."""
    result = outcome.fit
    frequencies = [f for f, _ in result.points]
    low, high = min(frequencies), max(frequencies)
    width = max(high - low, 0.1 * high)
    settings = ContinuationSettings(start=max(low - margin * width, 0.5 * low), stop=high + margin * width,
                                    step=0.05, min_step=1e-5, max_step=min(0.5, width / 20), max_points=1500,
                                    tolerance=1e-9, max_iterations=10, target_iterations=6, scale=None)
    solver = SweepSolver(configure.model_structure(spec), configure.mesh(spec), "omega_e", 2 * np.pi,
                         verification_options(spec), max_intervals=spec.discretization.max_intervals)
    p = configure.fit_start(spec)
    q = PARAM_LAYOUT.unpack(p)
    for par, value in zip(result.parameters, result.estimate):
        q[par.scalar.parameter] = par.scalar.to_si(value)
    out = {}
    for label, params in (("initial", p), ("fitted", PARAM_LAYOUT.pack(q))):
        sweep = solver.solve(params, settings, "none")
        if sweep.points:
            out[label] = {"frequency_hz": np.array([pt.parameter for pt in sweep.points]),
                          "stable": np.array([pt.stable for pt in sweep.points]),
                          "piece": np.array([pt.piece for pt in sweep.points]),
                          **{name: np.array([pt.result.metrics[c.metric] * c.factor for pt in sweep.points])
                             for name, c in COLUMNS.items()}}
    return out
