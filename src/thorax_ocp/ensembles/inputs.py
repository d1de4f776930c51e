"""From an ensemble study of a problem to its sampling plan (`ensembles.sampling.Plan`): the base
problem every sample varies, and each parameter's distribution in the catalog's units
(docs/model.md §10).
"""
from __future__ import annotations

import numpy as np

from thorax_ocp.ensembles.sampling import Distribution, Group, Plan
from thorax_ocp.problem import catalog
from thorax_ocp.problem.model_values import resolve
from thorax_ocp.problem.schema import ProblemSpec


# -- ensemble ----------------------------------------------------------------
def base_problem(spec: ProblemSpec) -> ProblemSpec:
    """The problem each sample of an ensemble varies: the file's, its study the ensemble's base."""
    return spec.model_copy(update={"study": spec.study.base})


def _distribution(d, nominal: float, lower: float, upper: float) -> Distribution:
    """A plan's distribution of one sampled value (file units) about its nominal value, truncated
    at [lower, upper] (normal)."""
    if d.grid is not None:
        return Distribution.grid(d.grid_values())
    if d.distribution == "normal":
        sd = d.sd if d.sd is not None else d.relative_sd * abs(nominal)
        return Distribution.normal(nominal if d.mean is None else d.mean, sd, lower, upper)
    if d.distribution == "lognormal":
        return Distribution.lognormal(nominal if d.median is None else d.median, d.relative_sd)
    if d.lower is not None:
        return Distribution.uniform(d.lower, d.upper)
    half = d.half_width if d.half_width is not None else d.relative_half_width * abs(nominal)
    return Distribution.uniform(nominal - half, nominal + half)


def ensemble_plan(spec: ProblemSpec) -> Plan:
    """The sampling plan of an ensemble study: its parameters (key paths, file units, about the
    problem's values, a normal truncated at the catalog's bounds) and groups (factors about 1)."""
    st = spec.study
    parameters = []
    for path, d in st.parameters.items():
        s = catalog.key_path(path)
        parameters.append((catalog.canonical_key_path(path), _distribution(d, resolve(spec, path), s.lower, s.upper)))
    groups, nominal = [], {}
    for name, g in st.groups.items():
        values = {path: resolve(spec, path) for path in g.paths}
        nominal.update(values)
        # the factor stays where every path stays within its bounds
        lower = max(catalog.key_path(p).lower / v if v > 0 else -np.inf for p, v in values.items())
        upper = min(catalog.key_path(p).upper / v if v > 0 else np.inf for p, v in values.items())
        groups.append(Group(name, tuple(g.paths), _distribution(g, 1.0, max(lower, 0.0), upper)))
    return Plan(st.method, st.samples, st.seed, tuple(parameters), tuple(groups), tuple(nominal.items()))
