"""Study `codesign`: the optimum of `design.solver` as a result document: the design, the verified
orbit of every operating point, the sensitivities of the cost, the paper's Fig. 8 rotational
patterns, and the mechanism spec (a problem file of the tuned mechanism, with a builder's data).
"""
from __future__ import annotations

import numpy as np

from thorax_ocp.design.inputs import NLP_METHODS, codesign_solver
from thorax_ocp.design.sensitivities import mechanism_data, significant, tidy
from thorax_ocp.design.solver import CodesignSolver
from thorax_ocp.design.types import CodesignResult
from thorax_ocp.model.metrics import GRAM_FORCE
from thorax_ocp.model.thorax import PARAM_LAYOUT
from thorax_ocp.parts.build import parts as build_parts
from thorax_ocp.problem import catalog, model_values
from thorax_ocp.problem.schema import ProblemSpec
from thorax_ocp.studies.outcome import (
    PLOT_SAMPLES,
    RESULT_FORMAT,
    Clock,
    StudyOutcome,
    drive_of,
    drive_samples,
    orbit_block,
    orbit_problem,
    versions,
)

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


def run_codesign(spec: ProblemSpec, progress=None, custom=()) -> StudyOutcome:
    """Study `codesign` (package `design`): the optimum, its verification, sensitivities,
    the Fig. 8 patterns if asked, and the mechanism spec (a problem file)."""
    clock = Clock()
    st = spec.study
    solver = codesign_solver(spec, custom)
    p = model_values.parameter_vector(spec)
    result = solver.solve(p, starts=list(st.starts), max_passes=st.max_passes, progress=progress)
    orbit_solver = solver.orbit_solver
    points = []
    for op, pt in zip(solver.points, result.points):
        block = orbit_block(pt.orbit, orbit_solver.samples(pt.orbit, st.samples), pt.startup,
                            drive_of(spec, orbit_solver, pt.orbit))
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
        "provenance": {**versions(),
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
    success = result.success
    if mechanism is not None and "parts" in mechanism["mechanism"]:
        made = mechanism["mechanism"]["parts"]
        codesign["parts"] = {name: {k: part.get(k) for k in ("form", "material", "sized", "passes",
                                                              "fatigue_safety_factor", "message")}
                             for name, part in made.items() if isinstance(part, dict) and "sized" in part}
        failing = [name for name, part in codesign["parts"].items() if not part["passes"]]
        if success and failing:     # the optimum holds, but the mechanism cannot be made as asked
            success = False
            document["status"].update(success=False, code="parts_fail", message=result.message + "; but "
                                      + "; ".join(f"{n}: {codesign['parts'][n]['message']}" for n in failing))
    plot = {**dense[0], **drive_samples(spec, orbit_solver, result.points[0].orbit, PLOT_SAMPLES)} if dense else {}
    return StudyOutcome(success, document, result.points[0].orbit if result.points else None,
                        plot, codesign=result, spec_document=mechanism)


def _at_bound(value: float, v) -> str | None:
    for side, bound in (("lower", v.lower), ("upper", v.upper)):
        if np.isfinite(bound) and abs(value - bound) <= 1e-6 * max(abs(bound), abs(v.initial), 1e-12):
            return side
    return None


def solve_patterns(solver: CodesignSolver, result: CodesignResult, p: np.ndarray) -> list[dict]:
    """The paper's Fig. 8 comparison at the first operating point: the optimum, then K_r1 = K_r2 = 0
    with everything else optimal, then also the original inertias (delta_Jy = delta_Jyz of the problem).
    A pattern's orbit is solved warm from the optimum's (a shot optimum's by shooting from its state),
    and cold (from the problem alone) if that one does not verify (without the spring the wing rings on its lock: several orbits coexist)."""
    optimum = result.points[0].orbit
    optimal, original = PARAM_LAYOUT.unpack(optimum.orbit.p), PARAM_LAYOUT.unpack(p)
    shot = optimum.solver.get("method") == "shooting"
    out = []
    for name, overrides in PATTERNS.items():
        q = dict(optimal)
        for key, value in overrides.items():
            param = catalog.design(key).parameter
            q[param] = original[param] if value is None else catalog.design(key).to_si(value)
        if not overrides:
            orbit = optimum
        elif shot:          # by shooting from the optimum's orbit: collocation would not converge
            orbit = solver.orbit_solver.shooting(PARAM_LAYOUT.pack(q), optimum.orbit.Z[:, 0])
        else:
            orbit = solver.orbit_solver.solve(PARAM_LAYOUT.pack(q), warm=optimum.orbit)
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


def parts_of(spec: ProblemSpec, solver: CodesignSolver, q: dict, dense: list[dict]) -> dict:
    """The `mechanism.parts` of the tuned mechanism (docs/model.md §13) from the study's `parts`."""
    options = spec.study.parts.options()
    theta_star = solver.model.derived_values(PARAM_LAYOUT.pack(q))["theta_r_star"] if solver.model.nx == 4 else None
    return build_parts(q, dense, theta_star, solver.model.structure.lock_form, options)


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
    m["excitation"]["frequency_hz"] = tidy(q["omega_e"] / (2 * np.pi))
    if m["excitation"].get("kind", "cosine") == "cosine":         # harmonics and a four-bar set theta_e themselves
        m["excitation"]["amplitude_deg"] = tidy(np.degrees(q["Theta_e"]))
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
    if spec.study.parts is not None:
        mechanism["parts"] = parts_of(spec, solver, q, dense)
        tube = mechanism["parts"].get("pterostigma")
        if tube is not None:        # the tube's own inertia joins the wing's: the spec's model is the part's
            for axis, value in tube["inertia_added_kg_m2"].items():
                m["wing"]["inertia"][axis] = float(m["wing"]["inertia"][axis] + value)
    return significant(orbit_problem(
        data, f"{spec.name}_tuned", f"Mechanism tuned by the codesign study {spec.name}: its optimum, as an orbit "
        "problem (every number to 4 significant digits).", {"kind": "orbit", "samples": spec.study.samples},
        mechanism=mechanism))
