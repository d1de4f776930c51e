"""The pieces every part of the problem schema shares: the error type of invalid input
(:class:`ProblemError`), strict finite scalars and the base of the specification models."""

from __future__ import annotations

from typing import Annotated, Any, Literal

import annotated_types as at
from pydantic import AllowInfNan, BaseModel, ConfigDict, Strict
from pydantic_core import PydanticCustomError

from thorax_ocp.problem.catalog import DESIGN_NAMES

__all__ = ["MISSING", "ProblemError", "Num", "Int", "NonNegNum", "PosNum", "DesignName", "NORMAL_975"]

#: the standard normal quantile 0.975 (two-sided 95 %): the smallest ensemble that can confirm a yield,
#: the Wilson intervals of ensembles and the intervals of a fit with known standard deviations
NORMAL_975 = 1.959963984540054

# Strict finite scalars: a float field takes ints and floats, never bools, strings, inf or nan.
Num = Annotated[float, Strict(), AllowInfNan(False)]
Int = Annotated[int, Strict()]
NonNegNum = Annotated[float, Strict(), AllowInfNan(False), at.Ge(0)]
PosNum = Annotated[float, Strict(), AllowInfNan(False), at.Gt(0)]


#: co-design variable names (the catalog's)
DesignName = Literal[DESIGN_NAMES]


class _Missing:
    def __repr__(self) -> str:
        return "<missing>"


MISSING: Any = _Missing()  # the "value" of an issue about an absent required key


# ---------------------------------------------------------------------------
# Error type
# ---------------------------------------------------------------------------

def _short(value: object, limit: int = 60) -> str:
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


class ProblemError(ValueError):
    """Invalid problem input. `issues` is a list of (path, value, expected).

    `path` is dotted with list indices as ``[i]`` (``model.wing.chord.r[2]``),
    or ``<file>`` / ``(top level)`` for the file as a whole; `value` is what
    was given (:data:`MISSING` for an absent required key); `expected` says in
    plain words what is allowed. ``str(err)`` has one line per issue.
    """

    def __init__(self, issues: list[tuple[str, object, str]]):
        self.issues = list(issues)
        super().__init__("\n".join(self._line(*issue) for issue in self.issues))

    @staticmethod
    def _line(path: str, value: object, expected: str) -> str:
        got = "got nothing (required key missing)" if value is MISSING else f"got {_short(value)}"
        if expected.startswith("unknown key"):
            return f"{path}: {got}; {expected}"
        return f"{path}: {got}; expected {expected}"


def _problem(sub: tuple, value: object, expected: str) -> PydanticCustomError:
    """An error for `sub` (a loc below the model being validated)."""
    return PydanticCustomError(
        "problem", "{expected}", {"sub": sub, "value": value, "expected": expected}
    )



# ---------------------------------------------------------------------------
# Specification models
# ---------------------------------------------------------------------------

class _Spec(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)
