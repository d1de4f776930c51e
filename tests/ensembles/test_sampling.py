"""Sampling plans of ensembles against scipy's distributions and the properties that define them:
reproducible samples, truncation, Latin-hypercube strata, grids, groups, Wilson intervals and
standardized regression coefficients."""
import numpy as np
import pytest
from scipy import stats

from thorax_ocp.ensembles.sampling import Distribution, Group, Plan, standardized_regression, wilson_interval

K1, ALPHA = "model.flap_spring.K1", "model.alpha_star_deg"
JY, JYZ = "model.wing.inertia.Jy", "model.wing.inertia.Jyz"


def plan(method="monte_carlo", samples=4000, seed=1, **extra):
    parameters = ((K1, Distribution.normal(0.008, 0.0004, lower=0.0)), (ALPHA, Distribution.uniform(23.0, 27.0)))
    return Plan(method, samples, seed, parameters, **extra)


def test_a_sample_depends_on_its_index_and_the_seed_alone():
    small, large = plan(samples=10), plan(samples=1000)
    assert all(small.values(i) == large.values(i) for i in range(10))
    assert [small.values(i) for i in (7, 3, 7)][0] == small.values(7)
    assert plan(seed=2).values(3) != small.values(3)


def test_truncated_normal_matches_scipy():
    d = Distribution.normal(1.0, 0.5, lower=0.2)
    u = np.random.default_rng(0).random(50000)
    x = d.ppf(u)
    ref = stats.truncnorm((0.2 - 1.0) / 0.5, np.inf, loc=1.0, scale=0.5)
    assert x.min() >= 0.2
    assert x.mean() == pytest.approx(ref.mean(), rel=5e-3) and x.std() == pytest.approx(ref.std(), rel=1e-2)
    assert d.ppf(np.array([0.3]))[0] == pytest.approx(ref.ppf(0.3), rel=1e-9)


def test_lognormal_has_its_median_and_relative_sd():
    d = Distribution.lognormal(2.0, 0.1)
    x = d.ppf(np.random.default_rng(1).random(100000))
    assert np.median(x) == pytest.approx(2.0, rel=3e-3)
    assert x.std() / x.mean() == pytest.approx(0.1, rel=2e-2)
    assert d.ppf(np.array([0.9]))[0] == pytest.approx(stats.lognorm(d.sd, scale=2.0).ppf(0.9), rel=1e-9)


def test_latin_hypercube_has_one_sample_in_every_stratum_of_every_dimension():
    p = plan("latin_hypercube", samples=50)
    u = np.array([p.uniforms(i) for i in range(50)])
    for column in u.T:
        assert sorted((column * 50).astype(int)) == list(range(50))
    names, table = p.table()
    assert names == [K1, ALPHA] and table.shape == (50, 2)
    assert np.all((23 <= table[:, 1]) & (table[:, 1] <= 27))


def test_grid_is_the_full_factorial_row_major():
    p = Plan("grid", 0, 0, ((K1, Distribution.grid([1, 2, 3])), (ALPHA, Distribution.grid([20, 30]))))
    assert p.count == 6
    assert [tuple(p.values(i).values()) for i in range(6)] == [(1, 20), (1, 30), (2, 20), (2, 30), (3, 20), (3, 30)]
    with pytest.raises(ValueError):
        Plan("monte_carlo", 10, 0, ((K1, Distribution.grid([1, 2])),))
    with pytest.raises(ValueError):
        Plan("grid", 10, 0, ((K1, Distribution.uniform(0, 1)),))


def test_a_group_scales_its_paths_by_one_factor():
    group = Group("membrane", (JY, JYZ), Distribution.normal(1.0, 0.1, lower=0.0))
    p = plan(groups=(group,), nominal=((JY, 1.6e-8), (JYZ, 7.2e-8)))
    for i in range(20):
        v = p.values(i)
        assert v[JY] / 1.6e-8 == pytest.approx(v["group:membrane"]) == pytest.approx(v[JYZ] / 7.2e-8)
    factors = np.array([p.values(i)["group:membrane"] for i in range(4000)])
    assert factors.std() == pytest.approx(0.1, rel=5e-2)


@pytest.mark.parametrize("k, n", [(0, 10), (3, 10), (93, 100), (1000, 1000), (512, 1000)])
def test_wilson_interval_matches_scipy(k, n):
    ref = stats.binomtest(k, n).proportion_ci(confidence_level=0.95, method="wilson")
    assert wilson_interval(k, n) == pytest.approx((ref.low, ref.high), abs=1e-12)


def test_standardized_regression_coefficients_of_a_linear_response():
    rng = np.random.default_rng(3)
    X = rng.normal(size=(2000, 3)) * np.array([1.0, 2.0, 0.5])
    y = 2 * X[:, 0] - X[:, 1] + 0.01 * rng.normal(size=2000)
    y[::50] = np.nan                                     # failed samples are left out
    beta, r2 = standardized_regression(X, y)
    keep = np.isfinite(y)
    expected = np.array([2, -1, 0]) * X[keep].std(axis=0) / y[keep].std()
    assert beta == pytest.approx(expected, abs=2e-3) and r2 > 0.9999
