"""Test functions and special-point location (`special_points`) on synthetic branch points, where
the special points are known in closed form."""
from types import SimpleNamespace

import numpy as np
import pytest

from thorax_ocp.continuation.special_points import (
    LOCATE_TOLERANCE,
    SPECIAL_KINDS,
    indicators,
    locate,
    on_unit_circle,
    sorted_multipliers,
    special_points,
)


def point(s: float, t_lambda: float, multipliers) -> SimpleNamespace:
    """A branch point at arclength s: its tangent's lambda component and its multipliers."""
    return SimpleNamespace(arclength=s, tangent=(None, t_lambda, None), multipliers=np.asarray(multipliers, complex))


def test_test_functions_are_the_determinants_of_the_multipliers():
    mu = np.array([0.5 + 0.5j, 0.5 - 0.5j, -2.0])
    values = indicators(point(0.0, -0.3, mu))
    assert set(values) == set(SPECIAL_KINDS)
    assert values["fold"] == -0.3
    assert values["period_doubling"] == pytest.approx(np.real(np.prod(mu + 1)), rel=1e-15)
    assert values["branch_point"] == pytest.approx(np.real(np.prod(mu - 1)), rel=1e-15)
    pairs = [mu[0] * mu[1] - 1, mu[0] * mu[2] - 1, mu[1] * mu[2] - 1]
    assert values["neimark_sacker"] == pytest.approx(np.real(np.prod(pairs)), rel=1e-15)


def test_multipliers_largest_first_and_the_unit_circle():
    M = np.diag([0.1, -3.0, 0.7])
    np.testing.assert_array_equal(sorted_multipliers(M), [-3.0, 0.7, 0.1])
    assert on_unit_circle(np.exp([0.4j, -0.4j]) * 1.01)
    assert not on_unit_circle(np.array([2.0, 0.5]))             # a real pair with mu_1 mu_2 = 1
    assert not on_unit_circle(np.exp([0.4j, -0.4j]) * 1.2)


def test_locate_finds_the_zero_of_a_test_function():
    """The fold of a branch whose tangent's lambda component is cos(s) - 0.2 (zero at
    s* = arccos 0.2), located to LOCATE_TOLERANCE of the smaller end value; the corrector's
    failure returns the best point found so far."""
    def at(s):
        return point(s, np.cos(s) - 0.2, [0.5])

    a, b = at(0.5), at(2.0)
    found = locate(a, b, "fold", lambda s: at(a.arclength + s))
    scale = min(abs(a.tangent[1]), abs(b.tangent[1]))
    assert abs(found.tangent[1]) <= LOCATE_TOLERANCE * scale
    assert found.arclength == pytest.approx(np.arccos(0.2), abs=1e-3)
    calls = []

    def fails_second(s):
        calls.append(s)
        return at(a.arclength + s) if len(calls) == 1 else None

    first = locate(a, b, "fold", fails_second)
    assert len(calls) == 2 and first.arclength == pytest.approx(a.arclength + calls[0])


def test_special_points_between_branch_points():
    """A multiplier through -1 is a period doubling; a complex pair through the unit circle a
    Neimark-Sacker point, a real pair whose product passes 1 is not (a neutral saddle); a fold
    located during the trace is taken as it is; nothing is looked for across a jump; a point that
    cannot be located is reported unlocated, at the branch point after it."""
    calls = []

    def midpoint(multipliers=None):
        def locate_between(a, b, kind):
            calls.append(kind)
            mu = b.multipliers if multipliers is None else multipliers
            return point(0.5 * (a.arclength + b.arclength), b.tangent[1], mu)
        return locate_between

    def found(points, locate_between, folds=None, jumps=()):
        return [(sp.kind, sp.index, sp.located) for sp in special_points(points, folds or {}, set(jumps),
                                                                        locate_between)]

    flip = [point(0.0, 1.0, [-0.9, 0.1]), point(1.0, 1.0, [-1.1, 0.1])]
    assert found(flip, midpoint()) == [("period_doubling", 1, True)]
    torus = [point(0.0, 1.0, 0.9 * np.exp([0.5j, -0.5j])), point(1.0, 1.0, 1.1 * np.exp([0.5j, -0.5j]))]
    assert found(torus, midpoint(np.exp([0.5j, -0.5j]))) == [("neimark_sacker", 1, True)]
    saddle = [point(0.0, 1.0, [1.5, 0.6]), point(1.0, 1.0, [1.5, 0.7])]
    assert found(saddle, midpoint([1.5, 1 / 1.5])) == []
    calls.clear()
    turns = [point(0.0, 1.0, [0.5]), point(1.0, -1.0, [0.5]), point(2.0, 1.0, [0.5])]
    fold = point(0.5, 0.0, [0.5])
    listed = special_points(turns, {1: fold}, {2}, midpoint())
    assert [(sp.kind, sp.index) for sp in listed] == [("fold", 1)] and listed[0].point is fold
    assert calls == []
    assert found(flip, lambda a, b, kind: None) == [("period_doubling", 1, False)]
