"""The kernel cache and its build policies (module `kernels.build_cache`), and the first solve on a fresh cache."""
import os
import subprocess
import sys
import time
from pathlib import Path

import casadi as ca
import numpy as np
import pytest
import yaml
from cases import ROOT

from thorax_ocp.kernels import build_cache, machine_code


def _function(name="kernel_test"):
    x = ca.SX.sym("x", 3)
    y = x[0] * x[1] + x[2] * x[0] - ca.sin(x[1]) * x[2] * x[2] + x[0] * x[0] * x[1]
    return ca.Function(name, [x], [ca.vertcat(y, y * x[1] + x[2])])


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setattr(build_cache, "CACHE", tmp_path / "cache")
    build_cache._builder.cache_clear()
    yield tmp_path / "cache"
    build_cache._builder().stop()
    build_cache._builder.cache_clear()


def test_compiled_code_agrees_with_the_virtual_machine(cache):
    f = _function()
    fast = machine_code.compiled(f, True)
    assert machine_code.kernels()["kernel_test"] == "compiled"
    points = np.random.default_rng(3).normal(size=(3, 200))
    np.testing.assert_allclose(np.asarray(fast(points)), np.asarray(f(points)), rtol=1e-14, atol=1e-14)


def test_kernel_needed_soon_is_compiled_under_the_background_policy(cache):
    """`compiled_soon` starts the compiler at once, also where the policy does not wait, and runs
    the tasks of `while_waiting` while it waits; with `never`, the virtual machine."""
    done = []
    with build_cache.building("background"):
        pending = machine_code.compiled_soon(_function("kernel_soon"), None)
        build_cache.while_waiting(lambda: done.append(True))
        f = pending()
    assert f.is_a("External") and machine_code.kernels()["kernel_soon"] == "compiled" and done == [True]
    with build_cache.building("never"):
        pending = machine_code.compiled_soon(_function("kernel_soon_never"), None)
    assert not pending().is_a("External")
    assert not list(cache.glob("kernel_soon_never_*.so"))


def test_background_policy_runs_on_the_virtual_machine_and_builds_meanwhile(cache):
    f = _function("kernel_background")
    with build_cache.building("background"):
        first = machine_code.compiled(f, None)
        assert not first.is_a("External") and machine_code.kernels()["kernel_background"] == "virtual machine"
        deadline = time.monotonic() + 60
        while not list(cache.glob("kernel_background_*.so")) and time.monotonic() < deadline:
            time.sleep(0.1)
        assert len(list(cache.glob("kernel_background_*.so"))) == 1
        second = machine_code.compiled(f, None)
    assert machine_code.kernels()["kernel_background"] == "compiled"
    points = np.random.default_rng(4).normal(size=(3, 50))
    np.testing.assert_allclose(np.asarray(second(points)), np.asarray(first(points)), rtol=1e-14, atol=1e-14)


def test_builder_is_stopped_with_its_partial_files(cache):
    """A build still running when the process ends is stopped: no builder, compiler or partial file
    is left, and the kernel is simply not in the cache."""
    big = ca.SX.sym("x", 40)
    y = big
    for _ in range(60):
        y = ca.sin(y) * ca.cos(y[::-1]) + y
    with build_cache.building("background"):
        machine_code.compiled(ca.Function("kernel_slow", [big], [y]), None)
    time.sleep(1.0)
    build_cache._builder().stop()
    assert build_cache.processes(cache) == []
    assert not list(cache.glob("build-*")) and not list(cache.glob("kernel_slow_*.so"))


def test_builder_ends_with_a_process_that_is_killed(tmp_path):
    """A process killed outright (no exit handlers) takes its builder and compiler with it."""
    cache = tmp_path / "cache"
    script = ("import os, signal, time, casadi as ca; from thorax_ocp.kernels import build_cache, machine_code\n"
              "x = ca.SX.sym('x', 40); y = x\n"
              "for _ in range(60): y = ca.sin(y) * ca.cos(y[::-1]) + y\n"
              "with build_cache.building('background'): machine_code.compiled(ca.Function('kernel_orphan', [x], [y]), None)\n"
              "time.sleep(1.0); os.kill(os.getpid(), signal.SIGKILL)\n")
    run = subprocess.run([sys.executable, "-c", script], env={**os.environ, "THORAX_OCP_CACHE": str(cache)})
    assert run.returncode == -9
    deadline = time.monotonic() + 10
    while build_cache.processes(cache) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert build_cache.processes(cache) == []
    assert not list(cache.glob("build-*"))


def test_never_policy_uses_no_compiler(cache):
    x = ca.SX.sym("x", 2)
    with build_cache.building("never"):
        assert not machine_code.compiled(_function("kernel_never"), None).is_a("External")
        assert not machine_code.Batched("batched_never", [x], [2 * x]).native
    assert not list(cache.glob("*.so"))


def test_several_processes_build_the_same_kernel_at_once(cache):
    """Four processes compiling the same new kernel at the same moment: all load it, one binary."""
    script = ("import sys, casadi as ca; sys.path[:0] = %r; from test_build_cache import _function; "
              "from thorax_ocp.kernels import machine_code; f = machine_code.compiled(_function('kernel_race'), True); "
              "print(float(f([1, 2, 3])[0]))" % [str(Path(__file__).parent), str(ROOT / "tests")])
    env = {**os.environ, "THORAX_OCP_CACHE": str(cache), "THORAX_OCP_BUILD": "wait"}
    runs = [subprocess.Popen([sys.executable, "-c", script], env=env, stdout=subprocess.PIPE, text=True)
            for _ in range(4)]
    outputs = [run.communicate()[0] for run in runs]
    assert [run.returncode for run in runs] == [0] * 4
    assert len(set(outputs)) == 1
    assert len(list(cache.glob("kernel_race_*.so"))) == 1
    assert not list(cache.glob("build-*"))


@pytest.mark.slow
def test_first_solve_on_a_fresh_cache_uses_the_virtual_machine(tmp_path):
    """The real command on an empty cache: the verified orbit, mostly on the virtual machine, no process
    left behind; then, with every kernel compiled (in the suite's own cache, which the other tests
    fill), the same orbit to 1e-12."""
    cache, out = tmp_path / "cache", tmp_path / "out"
    env = {**os.environ, "THORAX_OCP_CACHE": str(cache)}
    env.pop("THORAX_OCP_BUILD", None)
    problem = ROOT / "problems" / "delaware_case_a.yaml"
    command = [str(Path(sys.executable).with_name("thorax-ocp")), "solve", str(problem), "--no-plot"]
    done = subprocess.run([*command, "--out", str(out)], env=env, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert build_cache.processes(cache) == []
    first = yaml.safe_load((out / "delaware_case_a.yaml").read_text())
    assert "virtual machine" in first["provenance"]["kernels"].values()
    assert first["status"]["code"] == "verified"
    done = subprocess.run([*command, "--out", str(tmp_path / "compiled")], env={**os.environ, "THORAX_OCP_BUILD": "wait"},
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    full = yaml.safe_load((tmp_path / "compiled" / "delaware_case_a.yaml").read_text())
    assert set(full["provenance"]["kernels"].values()) == {"compiled"}
    for key, value in full["orbit"]["metrics"].items():
        if isinstance(value, float) and key != "periodicity_residual":
            assert first["orbit"]["metrics"][key] == pytest.approx(value, rel=1e-12), key
    # the multipliers to the accuracy of the variational equations at their tolerance (1e-8): a change
    # of 1e-15 in x(0) moves them by up to 1e-3 of their modulus
    np.testing.assert_allclose(first["orbit"]["metrics"]["floquet_multipliers"],
                               full["orbit"]["metrics"]["floquet_multipliers"], rtol=0, atol=1e-3 * 0.2)
