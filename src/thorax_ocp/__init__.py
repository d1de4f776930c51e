"""thorax_ocp: steady-state cycles and design of insect-thorax flapping mechanisms.

The public API, loaded on first use (PEP 562), so that `import thorax_ocp` stays light:

    from thorax_ocp import Problem
    outcome = Problem.from_yaml("problems/delaware_case_a.yaml").solve()

- `Problem`: a validated problem file, with custom co-design terms; `solve` and `write`.
- `StudyOutcome`: what a study gives (its result document and the result objects below).
- `OrbitResult`, `SweepResult`, `CodesignResult`, `FitResult`: the results of the solvers.
- `ProblemSpec`, `load_problem_file`: the validated problem file; `ProblemError`: invalid input.
- `OrbitSymbols`: the symbolic orbit that custom constraints and objective terms see.
- `ProgressReport`: progress bars on a terminal, logging otherwise.
"""
from __future__ import annotations

import importlib

#: public name -> module that defines it
_EXPORTS = {
    "Problem": "thorax_ocp.api",
    "StudyOutcome": "thorax_ocp.studies.outcome",
    "ProgressReport": "thorax_ocp.studies.progress",
    "OrbitResult": "thorax_ocp.orbit.results",
    "SweepResult": "thorax_ocp.continuation.branch",
    "CodesignResult": "thorax_ocp.design.types",
    "OrbitSymbols": "thorax_ocp.design.types",
    "FitResult": "thorax_ocp.calibration.fit",
    "ProblemSpec": "thorax_ocp.problem.schema",
    "ProblemError": "thorax_ocp.problem.fields",
    "load_problem_file": "thorax_ocp.problem.files",
}

__all__ = list(_EXPORTS)


def __getattr__(name: str):
    if name not in _EXPORTS:
        raise AttributeError(f"module 'thorax_ocp' has no attribute {name!r}")
    value = getattr(importlib.import_module(_EXPORTS[name]), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted([*globals(), *__all__])
