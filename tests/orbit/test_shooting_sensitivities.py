"""Derivatives of a shot orbit (the paper's lock form, where collocation does not converge) against
central finite differences of the located cycle map: along parameter directions, of its fixed point,
cycle means and stroke amplitude; in the state, its monodromy (the reported Floquet multipliers)."""
import time

import numpy as np
import pytest

from cases import ROOT
from thorax_ocp.model.thorax import PARAM_LAYOUT
from thorax_ocp.orbit.inputs import build_solver
from thorax_ocp.orbit.shooting import shoot, shot_sensitivities
from thorax_ocp.problem import model_values
from thorax_ocp.problem.files import load_problem_file

STEP = 5e-3           # of the scaled directions: K_f1 by 5e-6 N m/rad, alpha* by 1e-4 rad (at 1e-2 the central
                      # differences' truncation error reaches 6e-3 of dz*; below 3e-3 the shot's tolerance and
                      # the lock's rebounds make them noisy)


@pytest.fixture(scope="module")
def shot_case_a():
    spec = load_problem_file(ROOT / "problems" / "delaware_case_a.yaml").with_updates(
        "model.rotation_spring.lock_form", "paper")
    solver = build_solver(spec)
    p = model_values.parameter_vector(spec)
    result = solver.solve(p)
    assert result.success and result.solver["method"] == "shooting", result.message
    return solver.integrator, result.orbit.Z[:, 0], p, result


def located(integrator, z, q):
    shot = shoot(integrator, q, z, settle=False)
    assert shot.success, shot.message
    _, means = integrator.cycle(shot.state, q, means=True)
    _, zs, _ = integrator.dense(shot.state, q, 4000)
    return shot.state, means, 0.5 * (zs[0].max() - zs[0].min())


def test_shot_sensitivities_match_finite_differences(shot_case_a):
    integrator, z, p, _ = shot_case_a
    directions = np.zeros((PARAM_LAYOUT.size, 2))
    directions[PARAM_LAYOUT.index("K_f1"), 0] = 1e-3
    directions[PARAM_LAYOUT.index("alpha_star"), 1] = 0.02
    t0 = time.perf_counter()
    sens = shot_sensitivities(integrator, z, p, directions)
    assert time.perf_counter() - t0 < 120          # a guard against a hang, not a benchmark
    assert np.all(np.abs(np.linalg.eigvals(sens.monodromy)) < 1)
    for i in range(2):
        (zp, mp, sp), (zm, mm, sm) = (located(integrator, z, p + sign * STEP * directions[:, i]) for sign in (1, -1))
        dz = (zp - zm) / (2 * STEP)
        assert np.max(np.abs(sens.state[:, i] - dz)) < 2e-3 * np.max(np.abs(dz))
        for name in ("lift", "abs_drag", "aero_power"):
            assert sens.means[name][1][i] == pytest.approx((mp[name] - mm[name]) / (2 * STEP), rel=5e-3), name
        assert sens.stroke_amplitude[1][i] == pytest.approx((sp - sm) / (2 * STEP), rel=5e-3)


FLOQUET_STEP = 1e-4     # of the scaled state (the cycle map's round-off at 1e-10 is 1e-8-1e-7)


def test_floquet_multipliers_match_finite_differences_of_the_cycle_map(shot_case_a):
    """The smoothed lock has no switches to jump across (no saltation matrix): the variational
    equations through each contact give the monodromy, here against central differences of the
    cycle map at the check's tolerance."""
    integrator, z, p, result = shot_case_a
    fd = np.column_stack([(integrator.cycle(z + FLOQUET_STEP * e, p)[0] - integrator.cycle(z - FLOQUET_STEP * e, p)[0])
                          / (2 * FLOQUET_STEP) for e in np.eye(z.size)])
    reported = np.sort_complex(np.asarray(result.floquet_multipliers))
    expected = np.sort_complex(np.linalg.eigvals(fd))
    scale = np.max(np.abs(expected))
    assert np.max(np.abs(reported - expected)) < 2e-3 * scale
    assert np.max(np.abs(integrator.precise().monodromy(z, p) - fd)) < 2e-3 * np.max(np.abs(fd))
