"""The statistics of a least-squares fit (docs/model.md §9): the Gauss-Newton covariance and its rank,
Student's t quantiles for its intervals, and where a profile likelihood crosses its 95 % level.
Numbers in, numbers out: no model here."""
from __future__ import annotations

import math

import numpy as np

IDENTIFIABLE_RATIO = 1e-6     # singular values of the column-normalised Jacobian below this (relative): rank-deficient
DCHI2_95 = 3.841458820694124  # chi2 quantile 0.95 with one degree of freedom: the profile's 95 % interval


def gauss_newton_covariance(J: np.ndarray, chi2: float, dof: int, scaled: bool):
    """(covariance (J^T J)^-1, scaled by chi2/dof if `scaled`; cond(J^T J); None or the null direction).

    Where J is rank-deficient (a column zero, or the smallest singular value of the column-normalised J
    below IDENTIFIABLE_RATIO of the largest) the covariance is NaN and the null direction is the unit
    change of the parameters (J's units) that leaves J p = 0."""
    k = J.shape[1]
    norms = np.linalg.norm(J, axis=0)
    nan = np.full((k, k), np.nan)
    if np.any(norms == 0):
        return nan, math.inf, (norms == 0).astype(float)
    _, sv, Vt = np.linalg.svd(J / norms, full_matrices=False)
    A = J.T @ J
    condition = float(np.linalg.cond(A))
    if sv[-1] < IDENTIFIABLE_RATIO * sv[0]:
        null = Vt[-1] / norms
        return nan, condition, null / np.linalg.norm(null)
    covariance = np.linalg.inv(A)
    if scaled:
        covariance = covariance * (chi2 / dof if dof > 0 else math.nan)
    return covariance, condition, None


def profile_crossing(side: list, estimate: float, chi2_hat: float) -> float | None:
    """Where a profile side first crosses chi2_hat + DCHI2_95 (linear interpolation); None if it does not."""
    last_value, last_rise = estimate, 0.0
    for value, chi2 in side:
        rise = chi2 - chi2_hat
        if rise >= DCHI2_95:
            return float(last_value + (DCHI2_95 - last_rise) / (rise - last_rise) * (value - last_value))
        last_value, last_rise = value, rise
    return None


def student_t_quantile(probability: float, dof: int) -> float:
    """The quantile of Student's t distribution with `dof` degrees of freedom (NaN for dof < 1): its
    density integrated by Gauss-Legendre quadrature, the quantile by bisection."""
    if dof < 1:
        return math.nan
    nodes, weights = np.polynomial.legendre.leggauss(200)
    log_norm = math.lgamma((dof + 1) / 2) - math.lgamma(dof / 2) - 0.5 * math.log(dof * math.pi)

    def cdf(x: float) -> float:
        t = 0.5 * x * (nodes + 1)
        density = np.exp(log_norm - (dof + 1) / 2 * np.log1p(t * t / dof))
        return 0.5 + 0.5 * x * float(weights @ density)

    low, high = 0.0, 1.0
    while cdf(high) < probability:
        low, high = high, 2 * high
    for _ in range(200):
        mid = 0.5 * (low + high)
        low, high = (mid, high) if cdf(mid) < probability else (low, mid)
        if high - low < 1e-13 * high:
            break
    return 0.5 * (low + high)



__all__ = ["gauss_newton_covariance", "student_t_quantile", "profile_crossing", "DCHI2_95",
           "IDENTIFIABLE_RATIO"]
