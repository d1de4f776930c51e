"""Run the study of a problem and assemble its result document (docs/problem-files.md).

`run_problem(spec)` builds the solver of the problem, runs its study (`orbit`,
`sweep`, `codesign` or `fit`) and returns a `StudyOutcome`: the result document (plain data,
ready for YAML) and the objects behind it (for plots). No YAML or CLI here.
"""
from __future__ import annotations

from thorax_ocp.continuation.branch import ContinuationSettings
from thorax_ocp.problem.schema import ProblemSpec


def continuation_settings(spec: ProblemSpec) -> ContinuationSettings:
    st = spec.study
    return ContinuationSettings(
        start=st.start, stop=st.stop, step=st.step, min_step=st.min_step, max_step=st.max_step,
        max_points=st.max_points, tolerance=st.newton_tolerance, max_iterations=st.max_newton_iterations,
        target_iterations=st.target_newton_iterations, scale=st.scale)
