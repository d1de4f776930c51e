"""Sampling plans of ensembles: which parameter values each sample of a Monte Carlo, Latin hypercube
or grid study runs (the variants of one problem), and the statistics of their outcomes (the yield's
Wilson interval, standardized regression coefficients): docs/model.md §10.

A plan draws the scalar parameters of the catalog (key paths, file units) from distributions:
normal (`sd` or `relative_sd` about the nominal value, truncated at the catalog's bounds, e.g.
positive stiffnesses), lognormal (`median`, `relative_sd`), uniform (`lower`, `upper`), or a grid of
values. A group scales several parameters by one draw of a factor (a heavier membrane raises J_y and
J_yz together). Every distribution is sampled through its inverse CDF.

Sample i draws its uniforms from `numpy.random.default_rng([i, seed])`, one per dimension in the
plan's order, so its inputs depend on neither the workers, the chunking nor retries. A Latin
hypercube places sample i of n in the stratum given by a permutation of each dimension fixed by
(seed, n, dimension), jittered by its own uniforms. A grid is the full factorial of its values,
row-major in the plan's order. No model here: numbers in, numbers out.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property
from statistics import NormalDist

import numpy as np

from thorax_ocp.problem.fields import NORMAL_975

_NORMAL = NormalDist()
METHODS = ("monte_carlo", "latin_hypercube", "grid")


@dataclass(frozen=True)
class Distribution:
    """One dimension of a plan, in file units: `kind` normal | lognormal | uniform | grid.

    normal: `mean`, `sd`, truncated to [lower, upper]; lognormal: `median`, `sd` the standard
    deviation of the logarithm; uniform: [lower, upper]; grid: `values`."""

    kind: str
    mean: float = math.nan
    sd: float = math.nan
    lower: float = -math.inf
    upper: float = math.inf
    values: tuple[float, ...] = ()

    @staticmethod
    def normal(mean: float, sd: float, lower: float = -math.inf, upper: float = math.inf) -> "Distribution":
        return Distribution("normal", mean, sd, lower, upper)

    @staticmethod
    def lognormal(median: float, relative_sd: float) -> "Distribution":
        """The lognormal whose median is `median` and whose standard deviation is `relative_sd` x its mean."""
        return Distribution("lognormal", median, math.sqrt(math.log1p(relative_sd ** 2)))

    @staticmethod
    def uniform(lower: float, upper: float) -> "Distribution":
        return Distribution("uniform", lower=lower, upper=upper)

    @staticmethod
    def grid(values) -> "Distribution":
        return Distribution("grid", values=tuple(float(v) for v in values))

    @property
    def spread(self) -> float:
        """A scale of the values drawn (their standard deviation before truncation; a grid's or a
        uniform's range / sqrt(12)): the unit of distances between samples."""
        if self.kind == "grid":
            return (max(self.values) - min(self.values)) / math.sqrt(12) if len(self.values) > 1 else 1.0
        if self.kind == "uniform":
            return (self.upper - self.lower) / math.sqrt(12)
        return self.mean * self.sd if self.kind == "lognormal" else self.sd

    def ppf(self, u: np.ndarray) -> np.ndarray:
        """The inverse CDF at probabilities u in (0, 1) (grid: the value of stratum floor(u count))."""
        u = np.asarray(u, dtype=float)
        if self.kind == "uniform":
            return self.lower + u * (self.upper - self.lower)
        if self.kind == "grid":
            return np.asarray(self.values)[np.minimum((u * len(self.values)).astype(int), len(self.values) - 1)]
        if self.kind == "lognormal":
            return self.mean * np.exp(self.sd * _inverse_normal(u))
        a = _NORMAL.cdf((self.lower - self.mean) / self.sd) if np.isfinite(self.lower) else 0.0
        b = _NORMAL.cdf((self.upper - self.mean) / self.sd) if np.isfinite(self.upper) else 1.0
        return np.clip(self.mean + self.sd * _inverse_normal(a + u * (b - a)), self.lower, self.upper)


def _inverse_normal(u: np.ndarray) -> np.ndarray:
    u = np.clip(np.asarray(u, dtype=float), 1e-300, 1 - 1e-16)
    return np.vectorize(_NORMAL.inv_cdf, otypes=[float])(u)


@dataclass(frozen=True)
class Group:
    """Key paths scaled together by one draw of `factor` (nominal 1)."""

    name: str
    paths: tuple[str, ...]
    factor: Distribution


@dataclass(frozen=True)
class Plan:
    """The samples of an ensemble: `parameters` (key path -> Distribution of its value) and `groups`
    (each a factor on its paths' nominal values, given in `nominal`)."""

    method: str
    samples: int
    seed: int
    parameters: tuple[tuple[str, Distribution], ...]
    groups: tuple[Group, ...] = ()
    nominal: tuple[tuple[str, float], ...] = ()

    def __post_init__(self):
        if self.method not in METHODS:
            raise ValueError(f"method: {self.method!r}; expected one of {', '.join(METHODS)}")
        grids = [d.kind == "grid" for _, d in self.dimensions]
        if self.method == "grid" and not all(grids) or self.method != "grid" and any(grids):
            raise ValueError("a grid plan has grid values in every dimension, and only a grid plan has any")

    @property
    def dimensions(self) -> list[tuple[str, Distribution]]:
        """(name, distribution) in the order of the uniforms: the parameters, then the groups."""
        return list(self.parameters) + [(f"group:{g.name}", g.factor) for g in self.groups]

    @property
    def count(self) -> int:
        """Samples in the plan (a grid: the product of its sizes)."""
        if self.method == "grid":
            return int(np.prod([len(d.values) for _, d in self.dimensions]))
        return self.samples

    def uniforms(self, i: int) -> np.ndarray:
        """The probabilities of sample i, one per dimension."""
        m = len(self.dimensions)
        if self.method == "grid":
            sizes = [len(d.values) for _, d in self.dimensions]
            index = np.unravel_index(i, sizes)
            return (np.asarray(index) + 0.5) / np.asarray(sizes)
        u = np.random.default_rng([i, self.seed]).random(m)
        if self.method == "latin_hypercube":
            u = (self._strata[:, i] + u) / self.count
        return u

    @cached_property
    def _strata(self) -> np.ndarray:
        """The Latin hypercube's stratum of every sample in every dimension (dimensions x samples)."""
        return np.array([np.random.default_rng([self.seed, self.count, j]).permutation(self.count)
                         for j in range(len(self.dimensions))])

    def values(self, i: int) -> dict[str, float]:
        """The inputs of sample i: key path -> value (file units), the groups' paths scaled."""
        drawn = [float(d.ppf(u)) for (_, d), u in zip(self.dimensions, self.uniforms(i))]
        out = {path: v for (path, _), v in zip(self.parameters, drawn)}
        nominal = dict(self.nominal)
        for group, factor in zip(self.groups, drawn[len(self.parameters):]):
            out[f"group:{group.name}"] = factor
            for path in group.paths:
                out[path] = out.get(path, nominal[path]) * factor
        return out

    def table(self) -> tuple[list[str], np.ndarray]:
        """(column names, samples x columns) of every sample's inputs."""
        rows = [self.values(i) for i in range(self.count)]
        names = list(rows[0]) if rows else []
        return names, np.array([[row[n] for n in names] for row in rows])


def wilson_interval(successes: int, trials: int, z: float = NORMAL_975) -> tuple[float, float]:
    """The Wilson score interval of a binomial proportion (95 % by default)."""
    if trials == 0:
        return 0.0, 1.0
    p = successes / trials
    centre = (p + z * z / (2 * trials)) / (1 + z * z / trials)
    half = z * math.sqrt(p * (1 - p) / trials + z * z / (4 * trials * trials)) / (1 + z * z / trials)
    return max(0.0, centre - half), min(1.0, centre + half)


def standardized_regression(inputs: np.ndarray, output: np.ndarray) -> tuple[np.ndarray, float]:
    """Standardized regression coefficients of `output` on the columns of `inputs` (rows with a
    finite output), and the R^2 of that linear fit."""
    keep = np.isfinite(output)
    X, y = inputs[keep], output[keep]
    if y.size <= X.shape[1] + 1:
        return np.full(X.shape[1], math.nan), math.nan
    sx, sy = X.std(axis=0), y.std()
    if sy == 0:
        return np.full(X.shape[1], math.nan), math.nan
    Xs = np.where(sx > 0, (X - X.mean(axis=0)) / np.where(sx > 0, sx, 1), 0.0)
    ys = (y - y.mean()) / sy
    beta, *_ = np.linalg.lstsq(Xs, ys, rcond=None)
    residual = ys - Xs @ beta
    return beta, float(1 - residual @ residual / (ys @ ys))


__all__ = ["Distribution", "Group", "Plan", "METHODS", "wilson_interval", "standardized_regression"]
