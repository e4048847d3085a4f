"""The compiled C kernel (plant/native): its statics QP against quadprog, its RK4 rate against scipy,
and the one-line error of a machine without a C compiler."""

import os
import subprocess
import sys

import numpy as np
import pytest
from scipy.linalg import eigh

from plant.compiled import kernel_library, least_norm_forces
from plant.statics import minimum_norm_forces


@pytest.mark.parametrize("seed", range(40))
def test_the_kernels_least_norm_forces_equal_quadprogs(seed):
    """Random muscle Jacobians (2 to 12 muscles on 1 to 6 dofs), torques and bounds: the same
    forces to 1e-9 N, or both find no admissible forces."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(1, 7))
    m = int(rng.integers(n + 1, 2 * n + 7))
    L = rng.normal(scale=0.03, size=(m, n))  # moment arms of centimetres
    tau = rng.normal(scale=2.0, size=n)
    lo = rng.uniform(0.0, 10.0, size=m)
    expected = minimum_norm_forces(L, tau, lo)
    got = least_norm_forces(L, tau, lo)
    if expected is None:
        assert got is None
        return
    assert got is not None
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-9 * max(1.0, np.abs(expected).max()))
    np.testing.assert_allclose(-L.T @ got, tau, rtol=0, atol=1e-13 * (1.0 + np.abs(L * got[:, None]).sum()))
    assert np.all(got >= lo - 1e-12)


DEGENERATE = ("a degree of freedom moved by rounding only", "two muscles alike", "one-sided arms, some of rounding size", "half the muscles off a joint")


@pytest.mark.parametrize("kind", range(4))
def test_the_kernels_least_norm_forces_equal_quadprogs_on_degenerate_jacobians(kind):
    """What imported models give: moment arms of 1e-25 m where a muscle does not cross a joint (the published
    finger's abduction: a torque of 1.9e-17 N m from rounding once made the polished solution 1.4e7 N), muscles
    that pull alike, fewer muscles than degrees of freedom. Torques from admissible forces (or rounding off
    them): the forces quadprog finds to 1e-7 relative, or both find none."""
    rng = np.random.default_rng(kind)
    solved = 0
    for _ in range(400):
        m, n = int(rng.integers(2, 10)), int(rng.integers(2, 5))
        L = rng.normal(size=(m, n)) * 0.03
        if kind == 0:
            L[:, rng.integers(n)] *= 1e-22
        elif kind == 1:
            L[rng.integers(m)] = L[rng.integers(m)]
        elif kind == 2:
            L[:, 0] = np.abs(L[:, 0]) * rng.choice([1e-25, 1.0], size=m)
        else:
            L[: m // 2, 0] = 0.0
        used = rng.random(m) < 0.6
        tau = -L.T @ np.where(used, rng.uniform(5.0, 80.0, m), 5.0) + rng.normal(size=n) * rng.choice([0.0, 1e-17])
        expected, got = minimum_norm_forces(L, tau, 5.0), least_norm_forces(L, tau, np.full(m, 5.0))
        if expected is None or np.abs(expected).max() > 1e6:  # none, or forces no drive makes
            continue
        assert got is not None, (DEGENERATE[kind], L, tau)
        np.testing.assert_allclose(got, expected, rtol=0, atol=1e-7 * max(1.0, np.abs(expected).max()), err_msg=DEGENERATE[kind])
        solved += 1
    assert solved > 200


def test_the_kernel_finds_no_forces_where_muscles_cannot_pull_the_needed_way():
    L = np.array([[0.02], [0.03], [0.01]])  # every muscle pulls the joint the same way
    assert minimum_norm_forces(L, np.array([1.0]), np.zeros(3)) is None
    assert least_norm_forces(L, np.array([1.0]), np.zeros(3)) is None


@pytest.mark.parametrize("seed", range(10))
def test_the_kernels_rk4_rate_is_scipys_largest_generalised_eigenvalue(seed):
    rng = np.random.default_rng(seed)
    n = int(rng.integers(1, 8))
    A = rng.normal(size=(n, n))
    H = A @ A.T + 0.1 * np.eye(n)
    b = rng.uniform(0.0, 1.0, size=n)
    J = rng.normal(size=(2, n))
    B = np.diag(b) + J.T @ J
    work = np.zeros(3 * n * n)
    got = kernel_library().msk_largest_generalized_eigenvalue(n, H.ctypes.data, B.ctypes.data, work.ctypes.data)
    assert got == pytest.approx(eigh(B, H, eigvals_only=True)[-1], rel=1e-12)


def test_a_machine_without_a_c_compiler_gets_one_line_naming_what_to_install(tmp_path):
    """No compiler on the path, no zig cc (ziglang, a dependency, made unimportable) and an empty kernel
    cache: cosim says what to install, no traceback. (With ziglang the kernel builds: test_platform_files.py.)"""
    env = dict(os.environ, PATH=os.path.dirname(sys.executable), MSK_COSIM_CACHE=str(tmp_path), CC="")
    without_zig = "import sys; sys.modules['ziglang'] = None; from cosim.cli import main; sys.exit(main(['check', 'dsc', '--rig', 'paper']))"
    done = subprocess.run([sys.executable, "-c", without_zig], check=False, capture_output=True, text=True, env=env, timeout=300)
    assert done.returncode == 2
    assert done.stderr.strip().splitlines() == [
        "error: no C compiler found: the plant's kernel is C, built on first use; pip install ziglang (zig cc), or install gcc or clang (e.g. apt install gcc), or set CC"
    ]
