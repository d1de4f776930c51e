"""From a sweep study of a problem to the continuation's settings (`ContinuationSettings`): the swept
key path, its range, step sizes and the special points to detect.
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
