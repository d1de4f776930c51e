"""Study `codesign`: design variables and periodic orbits solved together in one NLP
(docs/model.md §7, eqs. 5-7, on the periodic orbits and cycle means of §6).

Modules by job:

* `types`: the domain types (design variables, operating points, requirements,
  objectives, custom terms, orbit symbols) and the frozen results;
* `nlp`: the full-space transcription of every operating point's orbit and the
  design (unknowns, constraints, bounds, guesses, structured derivatives);
* `reduced`: the reduced-space method (the orbits eliminated by Newton);
* `driver`: `CodesignSolver`, the starts, smoothing stages and passes, and the
  verification of the optimum;
* `sensitivities`: the sensitivities of the optimal cost and the builder's
  data of the tuned mechanism.

The design variables, their model parameters, units, scales and default
bounds are those of the catalog (`thorax_ocp.catalog`).
"""
from .driver import CodesignSolver
from .types import (MEANS, OBJECTIVES, CodesignResult, CustomTerm, DesignVariable, Objective, OperatingPoint,
                    OrbitSymbols, PointResult, Requirements)

__all__ = ["CodesignSolver", "CodesignResult", "DesignVariable", "OperatingPoint", "Requirements",
           "Objective", "OrbitSymbols", "CustomTerm", "PointResult", "OBJECTIVES", "MEANS"]
