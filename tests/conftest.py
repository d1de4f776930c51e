"""Test settings (one thread a pytest-xdist worker; kernels built before a study starts), the fixtures
and the order of the slowest tests first. Shared cases are in cases.py."""
import os

if "PYTEST_XDIST_WORKER" in os.environ:         # parallel workers share the cores: one thread each
    os.environ.setdefault("THORAX_OCP_THREADS", "1")
# every study waits for its compiled kernels (the first-solve path is tested in kernels/test_build_cache.py),
# so that the workers do not each run a background builder
os.environ.setdefault("THORAX_OCP_BUILD", "wait")

import pytest
from cases import params


@pytest.fixture
def case_a_params():
    return params()


#: the longest tests, longest first (the shipped 600-interval sweeps, the shipped flap co-design with its
#: tolerance study, ...), started before the rest so that parallel workers share the rest around them
SLOW_FIRST = ("test_shipped_sweep_problem_solves",
              "test_an_active_requirement_reports_the_margin_it_needs_and_the_robust_optimum_keeps_it",
              "test_jumps_and_band_match_slow_march_sweeps", "test_shipped_synthetic_fit_recovers_the_truth",
              "test_paper_lock_fit_recovers_the_marched_truth", "test_paper_lock_orbit_from_the_problem_alone",
              "test_reported_bands_meet_the_yield_and_bands_half_again_as_wide_miss_it",
              "test_first_solve_on_a_fresh_cache_uses_the_virtual_machine", "test_upstroke_lift_example_runs",
              "test_shipped_codesign_problem")


#: the longest of all (case C's sweep through its many bifurcations), first of the first
LONGEST = "test_shipped_sweep_problem_solves[sweep_case_c]"


def pytest_collection_modifyitems(items):
    rank = {name: i for i, name in enumerate(SLOW_FIRST)}
    items.sort(key=lambda item: -1 if item.name == LONGEST else rank.get(getattr(item, "originalname", item.name),
                                                                         len(rank)))
