"""Tolerance bands of a co-design's tuned parts (`study.tolerances` of a co-design; docs/model.md §10).

The parts are the springs, damper and inertias the co-design tuned (those built, non-zero), and
under a four-bar drive its four links. Each gets a relative band +-b_j; with every part uniform
within its band and the `scatter` parameters drawn from their distributions, the requirements must
hold at every operating point at the asked yield (the Wilson lower bound of an ensemble at least
the yield).

1. Sensitivities: each requirement's metric at each operating point per 1 % of each part (central
   differences of the tuned orbit at +-1 %), and per standard deviation of each scatter parameter.
2. A linearized stack-up gives the first guess: with margin M (from the optimum's value to the
   limit) and z the normal quantile of the yield each requirement gets (the yield a confirming
   ensemble must show for its Wilson lower bound to reach the asked one, shared out over
   requirements and points, Bonferroni), the metric's standard deviation
   sqrt(sd_scatter^2 + sum (s_j b_j)^2 / 3) must stay below M / z. The bands maximize the smallest
   band (all equal) or the product of bands (b_j inversely proportional to |s_j|), at most BAND_CAP.
3. Ensembles confirm: the bands are scaled by one factor, bisected (geometrically) over at most
   CONFIRMATIONS ensembles until the largest factor that holds is within RESOLUTION of the smallest
   that does not: the largest whose yield's Wilson lower bound reaches the asked yield.

A requirement whose margin the scatter alone uses up gets no band; there the result gives the
margin on the requirement that the asked yield needs, with bands of 1, 2 and 5 %. With
`robust_band_pct`, the co-design is re-run with those limits backed off until its own study, against
the original limits, confirms bands of that size (a robust optimum, `with_robust`).
"""
from __future__ import annotations

import math
import tempfile
from dataclasses import replace
from pathlib import Path
from statistics import NormalDist

import numpy as np

from thorax_ocp.design import inputs as design_inputs
from thorax_ocp.design.sensitivities import significant
from thorax_ocp.ensembles.cluster import connect
from thorax_ocp.ensembles.samples import SampleSolver
from thorax_ocp.ensembles.sampling import wilson_interval
from thorax_ocp.model.four_bar import LINKS
from thorax_ocp.model.metrics import REQUIREMENTS
from thorax_ocp.model.thorax import PARAM_LAYOUT
from thorax_ocp.problem import catalog, model_values
from thorax_ocp.problem.schema import ProblemSpec, parse_problem
from thorax_ocp.studies.codesign_study import run_codesign
from thorax_ocp.studies.ensemble_study import run_ensemble
from thorax_ocp.studies.outcome import StudyOutcome

#: the parts a band applies to: design variable -> the part, `<section of the spec's mechanism>.<key>`
#: (the band of an inertia is on J_y or J_yz itself, wing plus pterostigma, not on its scaling)
PARTS = {"K_f1": "flap_spring.K1", "K_f2": "flap_spring.K2", "K_r1": "rotation_spring.K1",
         "K_r2": "rotation_spring.K2", "mu_r": "rotation_spring.damping", "delta_Jy": "inertia.Jy",
         "delta_Jyz": "inertia.Jyz"}
#: under a four-bar drive (`model.excitation.kind: four_bar`) each link is a part too, banded as made
#: (the spec's `mechanism.drive.<link>_tolerance_pct`)
LINK_PARTS = tuple(f"drive.{link}" for link in LINKS)
BAND_CAP = 0.5                  # the widest band offered, +-50 %
STEP = 0.01                     # central differences at +-1 %
CONFIRMATIONS = 8               # ensembles at most that confirm and scale the bands
RESOLUTION = 0.05               # ... until the widest factor found is within 5 % of one that fails
ZERO_PART = 1e-6                # a part below this fraction of its catalog scale is not built: no band
BACK_OFF_BANDS = (0.01, 0.02, 0.05)
ROBUST_PASSES = 3               # robust co-designs at most, each moving the back-off toward the band asked
ROBUST_SLACK = 0.25             # ... until the smallest band is within -RESOLUTION and +this of it


def requirements_of(spec: ProblemSpec) -> dict:
    """The tolerance study's requirements: its own, else the co-design's constraints (name -> limit,
    `stable` -> True where required)."""
    st = spec.study
    r = st.tolerances.requirements if st.tolerances.requirements is not None else st.constraints
    out = {n: getattr(r, n) for n in REQUIREMENTS if getattr(r, n) is not None}
    return {**out, **({"stable": True} if r.stable else {})}


def model_path(part: str) -> str:
    """The key path of a part in the tuned problem."""
    section, key = part.split(".")
    return {"inertia": f"model.wing.inertia.{key}", "drive": f"model.excitation.links.{key}"}.get(section,
                                                                                                f"model.{part}")


def tuned_parts(spec: ProblemSpec, tuned: dict) -> dict[str, str]:
    """Part -> key path of the co-design's tuned parts that are built (non-zero), and of the four-bar's
    links where it drives the wing."""
    parts = {PARTS[name]: model_path(PARTS[name]) for name in spec.study.variables if name in PARTS}
    if spec.model.excitation.kind == "four_bar":
        parts.update({part: model_path(part) for part in LINK_PARTS})
    problem = parse_problem({k: v for k, v in tuned.items() if k != "mechanism"})
    return {part: path for part, path in parts.items()
            if abs(model_values.resolve(problem, path)) > ZERO_PART * catalog.key_path(path).scale}


def points_of(spec: ProblemSpec) -> list[tuple[str, dict]]:
    """(label, excitation) of each operating point, the excitation as overrides of the model's."""
    points = [{k: getattr(pt, k) for k in ("frequency_hz", "amplitude_deg") if getattr(pt, k) is not None}
              for pt in spec.study.operating_points] or [{}]
    return [(op.label, point) for op, point in zip(design_inputs.operating_points(spec), points, strict=True)]


def ensemble_problem(spec: ProblemSpec, tuned: dict, point: dict, bands: dict[str, float], samples: int,
                     seed: int) -> ProblemSpec:
    """The tuned mechanism at one operating point as an ensemble: every part uniform within its band,
    the scatter as given, the tolerance study's requirements."""
    st = spec.study.tolerances
    data = {k: v for k, v in tuned.items() if k != "mechanism"}
    data["name"] = f"{spec.name}_tolerances"
    data["model"] = {**data["model"], "excitation": {**data["model"]["excitation"], **point}}
    parameters = {model_path(part): {"distribution": "uniform", "relative_half_width": max(b, 1e-9)}
                  for part, b in bands.items()}
    parameters.update({path: d.model_dump(exclude_none=True, by_alias=True) for path, d in st.scatter.items()})
    req = requirements_of(spec)
    data["study"] = {"kind": "ensemble", "base": {"kind": "orbit"}, "samples": samples, "seed": seed,
                     "parameters": parameters, "requirements": {**req, "stable": bool(req.get("stable"))}}
    return parse_problem(data)


def sensitivities(spec: ProblemSpec, tuned: dict, parts: dict[str, str]) -> list[dict]:
    """Per operating point: the optimum's metrics, each requirement metric's change per 1 % of each
    part, and its variance from the scatter (a first-order sum over the scatter parameters)."""
    metrics = sorted({REQUIREMENTS[n][0] for n in requirements_of(spec) if n != "stable"})
    out = []
    for label, point in points_of(spec):
        solver = SampleSolver(ensemble_problem(spec, tuned, point, {n: STEP for n in parts}, 1, 0))
        nominal = _metrics(solver, solver.p0)
        per_percent = {name: {m: v / (2 * 100 * STEP) for m, v in _difference(
            solver, path, STEP * model_values.resolve(solver.base, path), metrics).items()}
            for name, path in parts.items()}
        variance = {m: 0.0 for m in metrics}
        for path, d in solver.plan.dimensions:
            if path in parts.values():
                continue
            for m, v in _difference(solver, path, 0.5 * d.spread, metrics).items():
                variance[m] += v ** 2          # (f(+sd/2) - f(-sd/2))^2 = (sd f')^2
        out.append({"point": point, "label": label, "nominal": nominal, "per_percent": per_percent,
                    "scatter_variance": variance})
    return out


def _metrics(solver: SampleSolver, p: np.ndarray) -> dict:
    solver.new_chunk()
    result, _, _ = solver.orbit(p)
    return {**solver.metrics(result), "stable": result.stable} if result.success else {}


def _difference(solver: SampleSolver, path: str, step: float, metrics: list[str]) -> dict[str, float]:
    """f(path + step) - f(path - step) of each metric (file units of the step)."""
    s = catalog.key_path(path)
    j = PARAM_LAYOUT.index(s.parameter)
    values = []
    for sign in (1, -1):
        p = solver.p0.copy()
        p[j] += sign * s.to_si(step)
        values.append(_metrics(solver, p))
    return {m: values[0].get(m, math.nan) - values[1].get(m, math.nan) for m in metrics}


def stack_up(spec: ProblemSpec, sens: list[dict], parts: dict[str, str]) -> tuple[dict[str, float], list[dict]]:
    """The linearized stack-up's bands (relative) and each requirement's check at each point: margin,
    the scatter's standard deviation, and whether a band can hold it (else the margin it needs)."""
    req = {n: v for n, v in requirements_of(spec).items() if n != "stable"}
    st = spec.study.tolerances
    z = _quantile(st, len(req) * len(sens))
    names = list(parts)
    bands = np.full(len(names), BAND_CAP)
    checks = []
    for entry in sens:
        for n, limit in req.items():
            metric, sense = REQUIREMENTS[n]
            value = entry["nominal"].get(metric, math.nan)
            margin = (value - limit) if sense == ">=" else (limit - value)
            s = np.array([entry["per_percent"][p][metric] * 100 for p in names])     # per unit relative change
            sd_scatter = math.sqrt(entry["scatter_variance"][metric])
            budget = (margin / z) ** 2 - sd_scatter ** 2 if margin > 0 else -1.0
            check = {"requirement": n, "operating_point": entry["label"], "limit": limit,
                     "value": value, "margin": margin, "scatter_sd": sd_scatter, "holds": budget > 0}
            if budget > 0:
                bands = np.minimum(bands, _bands(s, 3 * budget, st.objective))
            else:
                check["needed_margin"] = {f"{100 * b:g}%": _needed(z, sd_scatter, s, b) for b in _back_off_bands(st)}
            checks.append(check)
    return dict(zip(names, bands.tolist())), checks


def _quantile(st, checks: int) -> float:
    """z of the stack-up: the normal quantile of the yield a confirming ensemble must show, shared out
    over `checks` requirements x operating points (Bonferroni)."""
    return NormalDist().inv_cdf(1 - (1 - confirmed_yield(st.target_yield, st.samples)) / max(1, checks))


def _needed(z: float, sd_scatter: float, s: np.ndarray, band: float) -> float:
    """The margin a requirement needs with every part at +-band (relative): z sqrt(sd^2 + sum s_j^2 b^2 / 3)."""
    return z * math.sqrt(sd_scatter ** 2 + float(np.sum(s ** 2)) * band * band / 3)


def confirmed_yield(target: float, samples: int) -> float:
    """The smallest yield an ensemble of `samples` must show for its Wilson lower bound to reach
    `target`: the yield the stack-up aims at."""
    met = next(k for k in range(math.ceil(target * samples), samples + 1) if wilson_interval(k, samples)[0] >= target)
    return min(met, samples - 0.5) / samples          # all samples: as if half of one missed


def _back_off_bands(st) -> list[float]:
    """The bands (relative) the needed margins are given for: BACK_OFF_BANDS and the robust band."""
    return sorted({*BACK_OFF_BANDS, *([st.robust_band_pct / 100] if st.robust_band_pct else [])})


def _bands(s: np.ndarray, budget: float, objective: str) -> np.ndarray:
    """Bands b_j <= BAND_CAP with sum (s_j b_j)^2 = budget: all equal (objective smallest) or
    proportional to 1/|s_j| (product); a part at the cap leaves the rest of the budget to the others."""
    b = np.full(s.size, BAND_CAP)
    free = np.abs(s) > 0
    while free.any():
        left = max(budget - float(np.sum((s[~free] * b[~free]) ** 2)), 0.0)
        if objective == "smallest":
            trial = np.full(s.size, math.sqrt(left / float(np.sum(s[free] ** 2))))
        else:
            trial = math.sqrt(left / free.sum()) / np.where(free, np.abs(s), 1.0)
        capped = free & (trial >= BAND_CAP)
        b[free & ~capped] = trial[free & ~capped]
        if not capped.any():
            break
        free &= ~capped
    return b


def ensemble_yield(spec: ProblemSpec, tuned: dict, bands: dict[str, float], samples: int, seed: int,
                   out_dir: Path, client) -> tuple[float, tuple[float, float], int]:
    """(yield, Wilson interval, samples) of the tuned mechanism with the parts uniform within `bands`:
    a sample meets the requirements where it meets them at every operating point (the same draws)."""
    met = None
    for k, (_, point) in enumerate(points_of(spec)):
        problem = ensemble_problem(spec, tuned, point, bands, samples, seed)
        table = run_ensemble(problem, out_dir=out_dir / f"point{k}", client=client).table
        flags = np.array(table.column("meets_requirements").to_pylist(), dtype=bool)
        met = flags if met is None else met & flags
    k = int(met.sum())
    return k / met.size, wilson_interval(k, met.size), int(met.size)


def tolerance_study(spec: ProblemSpec, tuned: dict, out_dir: Path, workers: int | None = None) -> dict:
    """The tolerance block of a co-design: parts, sensitivities, the stack-up's first guess and the
    bands the ensembles confirm (or, where a requirement cannot hold, the margin it needs)."""
    st = spec.study.tolerances
    parts = tuned_parts(spec, tuned)
    sens = sensitivities(spec, tuned, parts)
    guess, checks = stack_up(spec, sens, parts)
    block = {"target_yield": st.target_yield, "objective": st.objective, "samples": st.samples,
             "method": "linearized stack-up of the orbit's sensitivities, confirmed by ensembles",
             "requirements": checks,
             "sensitivity_per_percent": {name: _per_part(spec, sens, name) for name in parts},
             "stack_up_bands_pct": {n: 100 * b for n, b in guess.items()}}
    if not all(c["holds"] for c in checks) or not parts:
        why = ("no band holds every requirement at the asked yield: see requirements[].needed_margin" if parts else
               "no tuned part is built (all are zero): there is nothing to give a band")
        block.update({"bands_pct": None, "achieved": None, "message": why})
        return block
    lo, hi, best = 0.0, None, None
    factor, runs = 1.0, 0
    with connect(None, workers) as client:          # one cluster for every confirming ensemble
        while runs < CONFIRMATIONS:
            bands = {n: min(BAND_CAP, factor * b) for n, b in guess.items()}
            y, ci, n = ensemble_yield(spec, tuned, bands, st.samples, st.seed, out_dir, client)
            runs += 1
            if ci[0] >= st.target_yield:
                lo, best = factor, (bands, y, ci, n)
                if all(b >= BAND_CAP for b in bands.values()):
                    break
            else:
                hi = factor
            if hi is not None and lo > 0 and hi <= (1 + RESOLUTION) * lo:
                break
            factor = 2 * factor if hi is None else (0.5 * hi if lo == 0 else math.sqrt(lo * hi))
    if best is None:
        block.update({"bands_pct": None, "achieved": None,
                      "message": f"the ensembles did not confirm bands of {factor:.3g} times the stack-up's"})
        return block
    bands, y, ci, n = best
    block.update({"bands_pct": {p: 100 * b for p, b in bands.items()}, "scale_of_stack_up": lo,
                  "scale_that_misses": hi, "confirming_ensembles": runs,
                  "achieved": {"yield": y, "yield_ci95": list(ci), "samples": n}})
    return block


def _per_part(spec: ProblemSpec, sens: list[dict], part: str) -> dict:
    """requirement -> operating point -> the change of its metric per 1 % of the part."""
    return {n: {e["label"]: e["per_percent"][part][REQUIREMENTS[n][0]] for e in sens}
            for n in requirements_of(spec) if n != "stable"}


def mechanism_tolerances(mechanism: dict, block: dict) -> dict:
    """The spec's `mechanism` with the tolerance study: in each part's section its band
    (`<key>_tolerance_pct`, null where no band holds) and sensitivities
    (`<key>_sensitivity_per_percent`), and under `tolerances` the yield, the requirements' checks
    and the method."""
    out = {k: dict(v) if isinstance(v, dict) else v for k, v in mechanism.items()}
    bands = block.get("bands_pct") or {}
    for part, sensitivity in block["sensitivity_per_percent"].items():
        section, key = part.split(".")
        out.setdefault(section, {})[f"{key}_tolerance_pct"] = bands.get(part)
        out[section][f"{key}_sensitivity_per_percent"] = sensitivity
    out["tolerances"] = {k: v for k, v in block.items() if k not in ("bands_pct", "sensitivity_per_percent")}
    return out


def with_tolerances(spec: ProblemSpec, outcome: StudyOutcome, out_dir=None, workers: int | None = None) -> StudyOutcome:
    """A co-design's outcome with its tolerance study: the block under `codesign.tolerances` and, to 4
    significant digits, under the spec's `mechanism.tolerances`."""
    with tempfile.TemporaryDirectory(dir=out_dir) as tmp:
        block = tolerance_study(spec, outcome.spec_document, Path(tmp), workers)
    document = {**outcome.document, "codesign": {**outcome.document["codesign"], "tolerances": block}}
    tuned = dict(outcome.spec_document)
    tuned["mechanism"] = significant(mechanism_tolerances(tuned["mechanism"], block))
    return replace(outcome, document=document, spec_document=tuned)


def robust_problem(spec: ProblemSpec, design: dict[str, float], back_off: dict[str, float]) -> ProblemSpec:
    """The co-design with each requirement's limit in `back_off` tightened by that margin, started from
    `design` alone; its tolerance study counts the original requirements."""
    req = requirements_of(spec)
    tightened = {n: req[n] + m if REQUIREMENTS[n][1] == ">=" else req[n] - m for n, m in back_off.items()}
    data = spec.to_dict()
    study = data["study"]
    study.update(starts=[], patterns=False,
                 constraints={**study["constraints"], **tightened},
                 variables={n: {**v, "initial": design[n]} for n, v in study["variables"].items()},
                 tolerances={**study["tolerances"], "robust_band_pct": None,
                             "requirements": {**{n: v for n, v in req.items() if n != "stable"},
                                              "stable": bool(req.get("stable"))}})
    return parse_problem(data)


def _design(codesign: dict) -> dict[str, float]:
    """The design variables' values of a result's `codesign` block."""
    return {n: v["value"] for n, v in codesign["variables"].items()}


def with_robust(spec: ProblemSpec, outcome: StudyOutcome, out_dir=None, workers: int | None = None,
                custom=()) -> StudyOutcome:
    """Where a requirement cannot hold at the yield, the outcome with a robust optimum under
    `codesign.robust` (and its spec): the co-design with those limits backed off until the smallest
    band its tolerance study confirms is the one asked (`robust_band_pct`, within -RESOLUTION and
    +ROBUST_SLACK). The first back-off is the margin the stack-up says bands of that size need; each
    further one scales it by the stack-up's ratio of the margins for the asked and the confirmed band
    (at most ROBUST_PASSES co-designs). The robust optimum is the best-cost pass whose bands reach the
    asked one, else the pass with the widest."""
    st = spec.study.tolerances
    block = outcome.document["codesign"]
    nominal = block["tolerances"]
    failing = [c for c in nominal["requirements"] if not c["holds"]]
    if not failing or not nominal["sensitivity_per_percent"]:
        return outcome
    target, z = st.robust_band_pct / 100, _quantile(st, len(nominal["requirements"]))

    def needed(check: dict, band: float) -> float:
        s = np.array([sens[check["requirement"]][check["operating_point"]] * 100
                      for sens in nominal["sensitivity_per_percent"].values()])
        return _needed(z, check["scatter_sd"], s, band)

    tightest = {}
    for c in sorted(failing, key=lambda c: needed(c, target)):
        tightest[c["requirement"]] = c      # each requirement at its point that needs the most
    back_off = {n: needed(c, target) for n, c in tightest.items()}
    design = _design(block)
    passes, chosen = [], None
    for _ in range(ROBUST_PASSES):
        problem = robust_problem(spec, design, back_off)
        robust = run_codesign(problem, custom=custom)
        if robust.spec_document is not None:
            robust = with_tolerances(problem, robust, out_dir, workers)
        r = robust.document["codesign"]
        bands = (r.get("tolerances") or {}).get("bands_pct")
        band = min(bands.values()) / 100 if bands else 0.0
        passes.append({"back_off": dict(back_off), "success": robust.success, "cost": r["objective"]["value"],
                       "smallest_band_pct": 100 * band})
        reaches = robust.success and band >= (1 - RESOLUTION) * target
        score = (reaches, -r["objective"]["value"] if reaches else band)     # best cost, else widest band
        if chosen is None or score > chosen[0]:
            chosen = (score, problem, robust)
        if not robust.success or (reaches and band <= (1 + ROBUST_SLACK) * target):
            break
        back_off = {n: m * needed(tightest[n], target) / max(needed(tightest[n], band), 1e-12)
                    for n, m in back_off.items()}
        design = _design(r)
    _, problem, robust = chosen
    r = robust.document["codesign"]
    written = robust.spec_document is not None
    summary = {"band_pct": st.robust_band_pct,
               "constraints": {n: v for n, v in problem.to_dict()["study"]["constraints"].items() if v is not None},
               "success": robust.success, "status": robust.document["status"], "cost": r["objective"]["value"],
               "design": _design(r),
               "operating_points": [{"label": pt["label"], "metrics": pt["metrics"]} for pt in r["operating_points"]],
               "tolerances": r.get("tolerances"), "passes": passes,
               "spec": f"{spec.name}.robust.spec.yaml" if written else None}
    document = {**outcome.document, "codesign": {**block, "robust": summary}}
    tuned = None
    if written:
        tuned = {**robust.spec_document, "name": f"{spec.name}_robust_tuned",
                 "description": f"Robust mechanism of the codesign study {spec.name}: its optimum with the limits "
                                f"backed off for parts within +-{summary['band_pct']:g} %, as an orbit problem "
                                f"(every number to 4 significant digits)."}
        tuned["mechanism"] = {**tuned["mechanism"], "source": {**tuned["mechanism"]["source"], "robust": True,
                                                               "constraints": significant(summary["constraints"])}}
    return replace(outcome, document=document, robust_spec_document=tuned)
