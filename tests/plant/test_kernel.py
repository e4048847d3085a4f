"""The compiled C kernel (plant/native): its eq. 14 solver (cold, warm-started, with upper bounds) against
quadprog, its RK4 rate against scipy, and the one-line error of a machine without a C compiler."""

import os
import subprocess
import sys

import numpy as np
import pytest
from scipy.linalg import eigh

from plant.compiled import kernel_library, least_norm_forces
from tests.quadprog_reference import quadprog_forces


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
    expected = quadprog_forces(L, tau, lo)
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
        expected, got = quadprog_forces(L, tau, 5.0), least_norm_forces(L, tau, np.full(m, 5.0))
        if expected is None or np.abs(expected).max() > 1e6:  # none, or forces no drive makes
            continue
        assert got is not None, (DEGENERATE[kind], L, tau)
        np.testing.assert_allclose(got, expected, rtol=0, atol=1e-7 * max(1.0, np.abs(expected).max()), err_msg=DEGENERATE[kind])
        solved += 1
    assert solved > 200


@pytest.mark.parametrize("seed", range(12))
def test_a_warm_start_gives_the_cold_solves_forces_along_slowly_varying_problems(seed):
    """What a control loop asks at 200 Hz: Jacobians and torques that drift a little each step (4 to 40 muscles
    on 1 to 6 dofs). Started from the last step's active set, every step's forces are the cold solve's to 1e-9
    of the largest force and quadprog's, and the returned set names the forces held at their bound."""
    rng = np.random.default_rng(100 + seed)
    n = int(rng.integers(1, 7))
    m = int(rng.integers(n + 3, 41))
    L, drift = rng.normal(scale=0.03, size=(m, n)), rng.normal(scale=3e-4, size=(m, n))
    f_made, lo = rng.uniform(5.0, 60.0, m), rng.uniform(2.0, 8.0, m)
    active_set = np.zeros(m, dtype=np.uint8)
    for _ in range(120):
        L = L + drift + rng.normal(scale=1e-4, size=(m, n))
        f_made = np.maximum(f_made + rng.normal(scale=1.0, size=m), 0.0)
        tau = -L.T @ np.maximum(f_made, lo)
        warm, cold, expected = least_norm_forces(L, tau, lo, active_set=active_set), least_norm_forces(L, tau, lo), quadprog_forces(L, tau, lo)
        assert warm is not None and cold is not None and expected is not None
        scale = max(1.0, np.abs(cold).max())
        np.testing.assert_allclose(warm, cold, rtol=0, atol=1e-9 * scale)
        np.testing.assert_allclose(warm, expected, rtol=0, atol=1e-9 * scale)
        held = active_set == 2  # MSK_AT_LO
        np.testing.assert_allclose(warm[held], lo[held], rtol=0, atol=1e-9 * scale)
        assert np.all(warm[~held] >= lo[~held] - 1e-9 * scale) and np.all(active_set[~held] == 1)  # MSK_FREE


@pytest.mark.parametrize("seed", range(6))
def test_a_warm_start_from_a_wrong_or_stale_active_set_still_gives_the_cold_forces(seed):
    """Any active set, however far from the solution's (random places, every force held, every force free), and
    problems that need no warm start at all (infeasible ones): the same forces as the cold solve, or none."""
    rng = np.random.default_rng(200 + seed)
    for _ in range(60):
        n = int(rng.integers(1, 6))
        m = int(rng.integers(2, 20))
        L, tau, lo = rng.normal(scale=0.03, size=(m, n)), rng.normal(scale=2.0, size=n), rng.uniform(0.0, 10.0, m)
        cold = least_norm_forces(L, tau, lo)
        for start in (rng.integers(1, 3, size=m), np.full(m, 2), np.full(m, 1)):
            warm = least_norm_forces(L, tau, lo, active_set=start.astype(np.uint8))
            if cold is None:
                assert warm is None
            else:
                assert warm is not None
                np.testing.assert_allclose(warm, cold, rtol=0, atol=1e-9 * max(1.0, np.abs(cold).max()))


@pytest.mark.parametrize("seed", range(30))
def test_the_kernels_forces_within_upper_bounds_equal_quadprogs(seed):
    """Eq. 14 with the drives' limits too (lo <= f <= hi, the feasibility check's holding forces): quadprog's
    forces to 1e-9 of the largest, or both find none; warm from the cold solve's active set, the same again."""
    rng = np.random.default_rng(300 + seed)
    n = int(rng.integers(1, 6))
    m = int(rng.integers(n + 1, 2 * n + 8))
    L = rng.normal(scale=0.03, size=(m, n))
    lo, hi = rng.uniform(0.0, 5.0, m), rng.uniform(10.0, 40.0, m)
    tau = -L.T @ rng.uniform(0.0, 50.0, m)  # some need more than hi can give
    expected, active_set = quadprog_forces(L, tau, lo, hi), np.zeros(m, dtype=np.uint8)
    got = least_norm_forces(L, tau, lo, hi, active_set=active_set)
    if expected is None:
        assert got is None and not active_set.any()
        return
    assert got is not None
    scale = max(1.0, np.abs(expected).max())
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-9 * scale)
    assert np.all(got >= lo - 1e-9 * scale) and np.all(got <= hi + 1e-9 * scale)
    np.testing.assert_allclose(got[active_set == 3], hi[active_set == 3], rtol=0, atol=1e-9 * scale)  # MSK_AT_HI
    again = least_norm_forces(L, tau * (1 + 1e-6), lo, hi, active_set=active_set)
    np.testing.assert_allclose(again, quadprog_forces(L, tau * (1 + 1e-6), lo, hi), rtol=0, atol=1e-9 * scale)


def test_bounds_no_force_can_meet_give_no_forces():
    L = np.array([[0.02], [-0.03]])
    assert least_norm_forces(L, np.array([0.0]), np.array([5.0, 5.0]), np.array([10.0, 4.0])) is None


def test_the_kernel_finds_no_forces_where_muscles_cannot_pull_the_needed_way():
    L = np.array([[0.02], [0.03], [0.01]])  # every muscle pulls the joint the same way
    assert quadprog_forces(L, np.array([1.0]), np.zeros(3)) is None
    assert least_norm_forces(L, np.array([1.0]), np.zeros(3)) is None


@pytest.mark.parametrize("rig_file", ["paper", "arm", "finger.xml", "upright.xml", "coupled_arm.xml"])
def test_the_mass_model_gives_the_model_terms_to_the_bit(rig_file):
    """The perturbed poses of dH/dq on the copy of the model whose kinematics leaves out the geoms and puts the
    sites at their bodies (msk_mass_model): H, dH, tau_G, l and L as with the rig's own model, to the bit
    (a coupled rig's J^T H J too)."""
    from pathlib import Path

    from plant import load_rig
    from plant.mjskeleton import MuJoCoSkeleton

    root = Path(__file__).resolve().parents[2]
    path = {"finger.xml": root / "examples" / "rigs" / "finger.xml", "upright.xml": root / "examples" / "rigs" / "upright.xml"}
    path["coupled_arm.xml"] = root / "tests" / "data" / "coupled" / "coupled_arm.xml"
    rig = load_rig(path.get(rig_file, rig_file), check_home=False)
    skeleton, rng = MuJoCoSkeleton(rig), np.random.default_rng(3)
    assert skeleton.kernel.struct.mass_model
    for _ in range(10):
        pose = np.array(rig.home, dtype=float) + rng.normal(scale=0.05, size=rig.nq)
        with_copy = skeleton.terms(pose)
        skeleton.kernel.struct.mass_model = None
        without = skeleton.terms(pose)
        skeleton.kernel.struct.mass_model = skeleton.kernel.mass_model._address
        for a, b in zip(with_copy, without):
            np.testing.assert_array_equal(a, b)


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
