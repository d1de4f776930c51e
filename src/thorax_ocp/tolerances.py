"""Tolerance bands of a co-design's tuned parts (`study.tolerances` of a co-design; docs/model.md §10).

The parts are the springs, damper and inertias the co-design tuned (those built, non-zero). Each
gets a relative band +-b_j; with every part uniform within its band and the `scatter` parameters
drawn from their distributions, the requirements must hold at every operating point at the asked
yield (the Wilson lower bound of an ensemble at least the yield).

1. Sensitivities: each requirement's metric at each operating point per 1 % of each part (central
   differences of the tuned orbit at +-1 %), and per standard deviation of each scatter parameter.
2. A linearized stack-up gives the first guess: with margin M (from the optimum's value to the
   limit) and z the normal quantile of the yield each requirement gets (the asked yield shared out
   over requirements and points, Bonferroni), the metric's standard deviation
   sqrt(sd_scatter^2 + sum (s_j b_j)^2 / 3) must stay below M / z. The bands maximize the smallest
   band (all equal) or the product of bands (b_j inversely proportional to |s_j|), at most BAND_CAP.
3. Ensembles confirm: the bands are scaled by one factor, bisected over at most CONFIRMATIONS
   ensembles, to the largest whose yield's Wilson lower bound reaches the asked yield.

A requirement whose margin the scatter alone uses up gets no band; there the result gives the
margin on the requirement that the asked yield needs, with bands of 1, 2 and 5 %.
"""
from __future__ import annotations

import math
from pathlib import Path
from statistics import NormalDist

import numpy as np

from . import catalog
from .ensemble import SampleSolver, orbit_metrics
from .cluster import connect
from .ensemble_study import run_ensemble
from .metrics import REQUIREMENTS
from .model import PARAM_LAYOUT
from .problem import ProblemSpec, parse_problem
from .sampling import wilson_interval

#: the parts a band applies to: design variable -> key path of the part in the tuned spec
PARTS = {"K_f1": "model.flap_spring.K1", "K_f2": "model.flap_spring.K2", "K_r1": "model.rotation_spring.K1",
         "K_r2": "model.rotation_spring.K2", "mu_r": "model.rotation_spring.damping",
         "delta_Jy": "model.wing.inertia.Jy", "delta_Jyz": "model.wing.inertia.Jyz"}
BAND_CAP = 0.5                  # the widest band offered, +-50 %
STEP = 0.01                     # central differences at +-1 %
CONFIRMATIONS = 4               # ensembles that confirm and scale the bands
ZERO_PART = 1e-6                # a part below this fraction of its catalog scale is not built: no band
BACK_OFF_BANDS = (0.01, 0.02, 0.05)


def requirements_of(spec: ProblemSpec) -> dict:
    """The tolerance study's requirements: its own, else the co-design's constraints (name -> limit,
    `stable` -> True where required)."""
    st = spec.study
    r = st.tolerances.requirements if st.tolerances.requirements is not None else st.constraints
    out = {n: getattr(r, n) for n in REQUIREMENTS if getattr(r, n) is not None}
    return {**out, **({"stable": True} if r.stable else {})}


def _value(tuned: dict, path: str) -> float:
    node = tuned
    for key in path.split("."):
        node = node[key]
    return float(node)


def tuned_parts(spec: ProblemSpec, tuned: dict) -> dict[str, str]:
    """Part name -> key path of the co-design's tuned parts that are built (non-zero)."""
    return {name: PARTS[name] for name in spec.study.variables if name in PARTS
            and abs(_value(tuned, PARTS[name])) > ZERO_PART * catalog.key_path(PARTS[name]).scale}


def points_of(spec: ProblemSpec) -> list[dict]:
    """The excitation of each operating point, as overrides of the model's ({}: its own)."""
    return [{k: getattr(pt, k) for k in ("frequency_hz", "amplitude_deg") if getattr(pt, k) is not None}
            for pt in spec.study.operating_points] or [{}]


def ensemble_problem(spec: ProblemSpec, tuned: dict, point: dict, bands: dict[str, float], samples: int,
                     seed: int) -> ProblemSpec:
    """The tuned mechanism at one operating point as an ensemble: every part uniform within its band,
    the scatter as given, the tolerance study's requirements."""
    st = spec.study.tolerances
    data = {k: v for k, v in tuned.items() if k != "mechanism"}
    data["name"] = f"{spec.name}_tolerances"
    data["model"] = {**data["model"], "excitation": {**data["model"]["excitation"], **point}}
    parameters = {PARTS[name]: {"distribution": "uniform", "relative_half_width": max(b, 1e-9)}
                  for name, b in bands.items()}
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
    for point in points_of(spec):
        solver = SampleSolver(ensemble_problem(spec, tuned, point, {n: STEP for n in parts}, 1, 0))
        nominal = _metrics(solver, solver.p0)
        per_percent = {name: {m: v / (2 * 100 * STEP) for m, v in _difference(solver, path, STEP * _value(
            tuned, path), metrics).items()} for name, path in parts.items()}
        variance = {m: 0.0 for m in metrics}
        for path, d in solver.plan.dimensions:
            if path in parts.values():
                continue
            for m, v in _difference(solver, path, 0.5 * d.spread, metrics).items():
                variance[m] += v ** 2          # (f(+sd/2) - f(-sd/2))^2 = (sd f')^2
        out.append({"point": point, "nominal": nominal, "per_percent": per_percent, "scatter_variance": variance})
    return out


def _metrics(solver: SampleSolver, p: np.ndarray) -> dict:
    solver.new_chunk()
    result, _, _ = solver.orbit(p)
    return {**orbit_metrics(result), "stable": result.stable} if result.success else {}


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
    z = NormalDist().inv_cdf(1 - (1 - st.target_yield) / max(1, len(req) * len(sens)))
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
            check = {"requirement": n, "operating_point": entry["point"] or "model excitation", "limit": limit,
                     "value": value, "margin": margin, "scatter_sd": sd_scatter, "holds": budget > 0}
            if budget > 0:
                bands = np.minimum(bands, _bands(s, 3 * budget, st.objective))
            else:
                check["needed_margin"] = {f"{100 * b:g}%": z * math.sqrt(sd_scatter ** 2 + float(np.sum(s ** 2)) * b * b / 3)
                                          for b in BACK_OFF_BANDS}
            checks.append(check)
    return dict(zip(names, bands.tolist())), checks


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
    for k, point in enumerate(points_of(spec)):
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
        block.update({"bands_pct": None, "achieved": None,
                      "message": "no band holds every requirement at the asked yield: see requirements[].needed_margin"})
        return block
    lo, hi, best = 0.0, None, None
    factor = 1.0
    with connect(None, workers) as client:          # one cluster for every confirming ensemble
        for _ in range(CONFIRMATIONS):
            bands = {n: min(BAND_CAP, factor * b) for n, b in guess.items()}
            y, ci, n = ensemble_yield(spec, tuned, bands, st.samples, st.seed, out_dir, client)
            if ci[0] >= st.target_yield:
                lo, best = factor, (bands, y, ci, n)
                if all(b >= BAND_CAP for b in bands.values()):
                    break
                factor = factor * 1.5 if hi is None else 0.5 * (factor + hi)
            else:
                hi = factor
                factor = 0.5 * (lo + factor)
    if best is None:
        block.update({"bands_pct": None, "achieved": None,
                      "message": f"the ensembles did not confirm bands of {factor:.3g} times the stack-up's"})
        return block
    bands, y, ci, n = best
    block.update({"bands_pct": {p: 100 * b for p, b in bands.items()}, "scale_of_stack_up": lo,
                  "achieved": {"yield": y, "yield_ci95": list(ci), "samples": n}})
    return block


def _per_part(spec: ProblemSpec, sens: list[dict], name: str) -> dict:
    """requirement -> operating point -> the change of its metric per 1 % of the part."""
    return {n: {_label(e["point"]): e["per_percent"][name][REQUIREMENTS[n][0]] for e in sens}
            for n in requirements_of(spec) if n != "stable"}


def _label(point: dict) -> str:
    return ", ".join(f"{k} {v:g}" for k, v in point.items()) or "model excitation"


def with_tolerances(spec: ProblemSpec, outcome, out_dir=None, workers: int | None = None):
    """A co-design's outcome with its tolerance study: the block under `codesign.tolerances` and, to 4
    significant digits, under the spec's `mechanism.tolerances`."""
    import tempfile
    from dataclasses import replace
    from .codesign.sensitivities import significant
    with tempfile.TemporaryDirectory(dir=out_dir) as tmp:
        block = tolerance_study(spec, outcome.spec_document, Path(tmp), workers)
    document = {**outcome.document, "codesign": {**outcome.document["codesign"], "tolerances": block}}
    tuned = dict(outcome.spec_document)
    tuned["mechanism"] = {**tuned["mechanism"], "tolerances": significant(block)}
    return replace(outcome, document=document, spec_document=tuned)
