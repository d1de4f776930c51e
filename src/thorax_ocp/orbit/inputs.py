"""From a problem to its orbit solver: the collocation mesh (`discretization`), the CVODES verification
options (`verification`) and the `OrbitSolver` of the problem's model structure.
"""
from __future__ import annotations

from thorax_ocp.orbit.collocation import Mesh
from thorax_ocp.orbit.results import VerificationOptions
from thorax_ocp.orbit.solver import OrbitSolver
from thorax_ocp.problem import model_values
from thorax_ocp.problem.schema import ProblemSpec


def verification_options(spec: ProblemSpec) -> VerificationOptions:
    v = spec.verification
    return VerificationOptions(v.periodicity_tolerance, v.energy_tolerance, v.integrator_tolerance)


def build_solver(spec: ProblemSpec) -> OrbitSolver:
    """The orbit solver of a problem (study `orbit`'s `solver: ipopt`: IPOPT alone)."""
    ipopt_only = spec.study.kind == "orbit" and spec.study.solver == "ipopt"
    return OrbitSolver(model_values.model_structure(spec), mesh(spec), verification_options(spec),
                       newton=not ipopt_only, max_intervals=spec.discretization.max_intervals)


def mesh(spec: ProblemSpec) -> Mesh:
    d = spec.discretization
    return Mesh(intervals=d.intervals, degree=d.degree, scheme=d.scheme)
