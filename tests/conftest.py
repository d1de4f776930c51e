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


#: the longest tests (the shipped 600-interval sweeps), started first so that parallel workers
#: share the rest of the suite around them
SLOW_FIRST = ("test_shipped_sweep_problem_solves", "test_shipped_synthetic_fit_recovers_the_truth")


def pytest_collection_modifyitems(items):
    items.sort(key=lambda item: getattr(item, "originalname", item.name) not in SLOW_FIRST)
