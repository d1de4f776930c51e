"""Machine code for the kernels (`kernels.machine_code`): compiled CasADi functions, the batched SIMD loops
and the packaged hand-written C (csrc/), against CasADi's virtual machine and the compiler's
warnings."""
import ctypes
import shutil
import subprocess
from importlib import resources

import casadi as ca
import numpy as np
import pytest

from thorax_ocp.kernels import build_cache, machine_code
from thorax_ocp.kernels.machine_code import compiled

C_SOURCES = sorted(f.name for f in resources.files("thorax_ocp.kernels").joinpath("csrc").iterdir() if f.name.endswith(".c"))


def test_compiled_binaries_are_cached_by_their_code(tmp_path, monkeypatch):
    """A compiled function agrees with CasADi's virtual machine; the same code compiles once,
    different code gets its own binary."""
    monkeypatch.setattr(build_cache, "CACHE", tmp_path / "cache")
    x = ca.SX.sym("x", 2)
    expression = [ca.vertcat(ca.sin(x[0]) * x[1], ca.atan2(x[1], x[0]))]
    fast = compiled(ca.Function("cached", [x], expression), True)
    reference = ca.Function("reference", [x], expression)
    point = [0.3, -1.7]
    np.testing.assert_allclose(np.asarray(fast(point)), np.asarray(reference(point)), rtol=1e-15)
    binaries = sorted((tmp_path / "cache").glob("*.so"))
    assert len(binaries) == 1 and binaries[0].suffix == ".so"
    compiled(ca.Function("cached", [x], expression), True)
    assert sorted((tmp_path / "cache").glob("*.so")) == binaries
    compiled(ca.Function("cached", [x], [2 * expression[0]]), True)
    assert len(list((tmp_path / "cache").glob("*.so"))) == 2
    # with its Jacobian compiled too, the compiled function has derivatives
    differentiable = compiled(ca.Function("cached", [x], expression), True, jacobian=True)
    np.testing.assert_allclose(np.asarray(differentiable.jacobian()(point, 0)),
                               np.asarray(reference.jacobian()(point, 0)), rtol=1e-15)
    assert len(list((tmp_path / "cache").glob("*.so"))) == 3


def test_batched_simd_loop_matches_the_virtual_machine(tmp_path, monkeypatch):
    """A batched function (one SIMD loop over the points, libmvec's sin, cos and atan2) agrees with
    CasADi's virtual machine point by point, also when the points are split over threads (to the
    last bit the same as on one thread); its fallback (the scalar function mapped) gives the same."""
    monkeypatch.setattr(build_cache, "CACHE", tmp_path / "cache")
    monkeypatch.setattr(machine_code, "THREADS", 2)
    monkeypatch.setattr(machine_code, "MIN_WORK_PER_THREAD", 16)
    x, q = ca.SX.sym("x", 2, 2), ca.SX.sym("q", 3)
    y = ca.vertcat(ca.sin(x[0, 0] * q[0]) * ca.cos(x[1, 0]), ca.atan2(x[0, 1], x[1, 1]) ** 3,
                   ca.sqrt(x[0, 0] ** 2 + q[1]), ca.if_else(x[1, 1] > q[2], x[0, 1] / x[1, 0], -x[0, 0]))
    reference = ca.Function("reference", [x, q], [y])
    rng = np.random.default_rng(1)
    points, shared = rng.normal(size=(4, 37)), np.array([1.3, 0.2, 0.1])
    expected = np.hstack([np.asarray(reference(points[:, i].reshape(2, 2, order="F"), shared))
                          for i in range(points.shape[1])])
    fast = machine_code.Batched("batched_test", [x, q], [y], shared=(1,), jit=True)
    assert fast.native
    threaded = fast(points, shared)[0]
    np.testing.assert_allclose(threaded, expected, rtol=1e-14, atol=1e-15)
    monkeypatch.setattr(machine_code, "THREADS", 1)
    np.testing.assert_array_equal(fast(points, shared)[0], threaded)
    slow = machine_code.Batched("batched_test", [x, q], [y], shared=(1,), jit=False)
    assert not slow.native
    np.testing.assert_allclose(slow(points, shared)[0], expected, rtol=1e-15, atol=1e-15)


def test_condensed_c_is_packaged():
    assert "condensed.c" in C_SOURCES
    assert "condensed_iterate" in machine_code.packaged_source("condensed.c")


@pytest.mark.skipif(shutil.which(build_cache.COMPILER) is None, reason="no C compiler")
@pytest.mark.parametrize("flags", [machine_code.VECTOR_FLAGS, machine_code.PARALLEL_FLAGS], ids=["vector", "openmp"])
@pytest.mark.parametrize("name", C_SOURCES)
def test_packaged_c_compiles_without_warnings(name, flags, tmp_path):
    """Each packaged C file compiles with -Wall -Wextra -Werror under the flags it is built with."""
    source = tmp_path / name
    source.write_text(machine_code.packaged_source(name))
    proc = subprocess.run([build_cache.COMPILER, *flags, "-Wall", "-Wextra", "-Werror", "-o", str(tmp_path / "lib.so"),
                           str(source), "-lm"], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr


def test_packaged_library_is_cached_by_its_text_and_typed(tmp_path, monkeypatch):
    """A packaged C file compiles once per text and flags (the cache key), and its functions get
    the declared argtypes and restype."""
    monkeypatch.setattr(build_cache, "CACHE", tmp_path / "cache")
    c_long, pointer = ctypes.c_long, ctypes.c_void_p
    chain = (c_long, c_long, c_long, *[pointer] * 5)
    lib = machine_code.packaged_library("condensed.c", {"condensed_chain": (None, *chain)}, True, machine_code.VECTOR_FLAGS)
    assert lib.condensed_chain.restype is None and lib.condensed_chain.argtypes == list(chain)
    binaries = sorted((tmp_path / "cache").glob("*.so"))
    assert len(binaries) == 1 and binaries[0].name.startswith("condensed_")
    machine_code.packaged_library("condensed.c", {}, True, machine_code.VECTOR_FLAGS)
    assert sorted((tmp_path / "cache").glob("*.so")) == binaries
    monkeypatch.setattr(machine_code, "packaged_source", lambda name: "int f(void) { return 1; }\n")
    machine_code.packaged_library("condensed.c", {"f": (ctypes.c_int,)}, True, machine_code.VECTOR_FLAGS)
    assert len(list((tmp_path / "cache").glob("*.so"))) == 2


def test_batched_loop_is_typed(tmp_path, monkeypatch):
    """The batched loop's C function carries its signature: (n, stride, threads, pointers...)."""
    monkeypatch.setattr(build_cache, "CACHE", tmp_path / "cache")
    x, q = ca.SX.sym("x", 2), ca.SX.sym("q", 1)
    fast = machine_code.Batched("batched_typed", [x, q], [x * q, ca.sin(x)], shared=(1,), jit=True)
    assert fast._native.restype is None
    assert fast._native.argtypes == [ctypes.c_long, ctypes.c_long, ctypes.c_int,
                                     *[ctypes.c_void_p] * 4]
    points = np.arange(6.0).reshape(2, 3)
    product, sine = fast(points, np.array([2.0]))
    np.testing.assert_array_equal(product, 2 * points)
    np.testing.assert_allclose(sine, np.sin(points), rtol=1e-15)
