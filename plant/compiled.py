"""The plant's compiled kernel (``plant/native/msk_plant.c``): built with the C compiler on first use.

The library (:class:`plant.Plant`, :class:`plant.MuJoCoSkeleton`) and the native Plant FMU
(``cosim build --native``) run this one C implementation of the plant, which calls MuJoCo's C
API (headers and ``libmujoco`` from the ``mujoco`` wheel). The shared library is compiled once
into a folder named by the hash of its sources, the compiler and its flags and the MuJoCo version, under
a user cache directory, and shared by every process, test and Python FMU from then on.

The cache root is ``$MSK_COSIM_CACHE`` if set, else ``$XDG_CACHE_HOME/msk-cosim`` or
``~/.cache/msk-cosim``, else the system temporary directory. The compiler is ``$CC`` if set,
else ``cc``, ``gcc`` or ``clang``, the first found, else ``zig cc`` (:mod:`plant.toolchain`).
"""

from __future__ import annotations

import copy
import ctypes
import functools
import hashlib
import os
import tempfile
from collections.abc import Sequence
from ctypes import POINTER, c_double, c_int, c_void_p
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike

from . import toolchain
from .toolchain import CFLAGS, KernelError, cache_root, compile_shared, mujoco_include, mujoco_library

__all__ = ["CFLAGS", "NATIVE_SOURCES", "KernelError", "KernelPlant", "cache_root", "cached_library", "compile_shared", "kernel_library", "least_norm_forces", "mujoco_include", "mujoco_library"]

#: The kernel's C sources (shipped inside every FMU that runs the plant).
NATIVE_SOURCES = Path(__file__).with_name("native")


def cached_library(sources: Path | Sequence[Path], name: str, signatures, mujoco: bool) -> ctypes.CDLL:
    """C sources compiled into ``lib<name>.so`` in the cache (once per source hash, compiler flags and,
    when linked against MuJoCo, MuJoCo version), loaded, with the functions' ``(name, argtypes,
    restype)`` of ``signatures`` declared.

    ``sources`` is a folder (every ``.c`` and ``.h`` in it) or a list of files; their folders are the
    include path.
    """
    files = sorted(sources.glob("*.[ch]")) if isinstance(sources, Path) else list(sources)
    folders = list(dict.fromkeys(p.parent for p in files))
    key = b"".join(p.read_bytes() for p in files) + " ".join(CFLAGS).encode() + toolchain.compiler_identity().encode()
    if mujoco:
        import mujoco as mj

        key += mj.__version__.encode()
    digest = hashlib.sha256(key).hexdigest()[:16]
    root = toolchain.writable_dir([cache_root(), Path(tempfile.gettempdir()) / f"msk-cosim-{os.getuid() if hasattr(os, 'getuid') else 'user'}"])
    folder = root / f"kernel-{digest}"
    target = folder / f"lib{name}.so"
    if not target.is_file():
        folder.mkdir(parents=True, exist_ok=True)
        partial = folder / f".lib{name}.{os.getpid()}.so"
        c_files = [p for p in files if p.suffix == ".c"]
        if mujoco:
            library = mujoco_library()
            compile_shared(c_files, partial, [*folders, mujoco_include()], [library], str(library.parent))
        else:
            compile_shared(c_files, partial, folders, [], "$ORIGIN")
        os.replace(partial, target)
    lib = ctypes.CDLL(str(target))
    for function_name, args, result in signatures:
        function = getattr(lib, function_name)
        function.argtypes, function.restype = args, result
    return lib


@functools.cache
def kernel_library() -> ctypes.CDLL:
    """The plant's compiled kernel, built into the cache on first use, with its functions' signatures declared."""
    p = POINTER(_Struct)
    return cached_library(
        NATIVE_SOURCES,
        "msk_plant",
        (
            ("msk_muscle_state", [p, c_void_p], None),
            ("msk_plant_step", [p, c_void_p, c_void_p, c_double, c_int], c_int),
            ("msk_model_terms", [p, c_void_p, c_double, c_void_p, c_void_p, c_void_p, c_void_p, c_void_p, c_void_p, c_void_p], None),
            ("msk_least_norm_forces", [c_int, c_int, c_void_p, c_void_p, c_void_p, c_void_p, c_void_p, c_void_p, c_void_p], c_int),
            ("msk_least_norm_forces_work_size", [c_int, c_int], ctypes.c_size_t),
            ("msk_largest_generalized_eigenvalue", [c_int, c_void_p, c_void_p, c_void_p], c_double),
            ("msk_expand", [p, c_void_p, c_void_p], None),
            ("msk_coupled_work_size", [c_int, c_int, c_int], ctypes.c_size_t),
            ("msk_mass_model", [c_void_p], None),
            ("msk_length_offset", [c_void_p], c_void_p),
        ),
        mujoco=True,
    )


_D = POINTER(c_double)


class _Struct(ctypes.Structure):
    """``msk_plant`` of ``msk_plant.h``, field for field."""

    _fields_ = [
        ("model", c_void_p), ("data", c_void_p), ("nq", c_int), ("nv", c_int), ("m", c_int), ("njoint", c_int),
        ("joints", POINTER(c_int)), ("mus", _D), ("fr", _D), ("l_rest", _D), ("active", _D), ("f", _D), ("l", _D), ("L", _D),
        ("torque", _D), ("acc", _D), ("work", _D), ("x_next", _D), ("v_prev", _D), ("stats", _D),
        ("ncouple", c_int), ("mj_joints", POINTER(c_int)), ("couple", POINTER(c_int)), ("coef", _D), ("full", _D), ("mass_model", c_void_p),
        ("length_offset", c_void_p), ("posed", _D),
    ]  # fmt: skip


#: Rows of the kernel's per-muscle and per-dof parameter tables (``msk_plant.h``).
MUSCLE_ROWS = ("K", "K_nl", "r_s", "mu_c", "motor_damping", "r_s_over_J_T", "g2", "V_max", "tendon_mode", "l_dot_eps")
FRICTION_ROWS = ("tau_s", "tau_c", "omega_s", "delta_s", "mu_v", "omega_eps")


class KernelPlant:
    """One ``msk_plant`` over arrays this object owns: a rig's MuJoCo model on its own ``MjData``.

    ``mus`` and ``fr`` (tables of :data:`MUSCLE_ROWS` x m and :data:`FRICTION_ROWS` x nv) are
    only needed for stepping; the skeleton's terms use the model alone.
    """

    def __init__(self, rig, mus: ArrayLike | None = None, fr: ArrayLike | None = None) -> None:
        import mujoco

        self.lib = kernel_library()
        self.data = mujoco.MjData(rig.model)
        self.model = rig.model  # kept alive with the struct that points at it
        nq, nv, m = rig.nq, rig.nv, rig.n_muscles
        n = nq + nv + 2 * m
        self.joints = joint_table(rig)
        self.mus = np.zeros((len(MUSCLE_ROWS), m)) if mus is None else np.ascontiguousarray(mus, dtype=float)
        self.fr = np.zeros((len(FRICTION_ROWS), nv)) if fr is None else np.ascontiguousarray(fr, dtype=float)
        self.l_rest, self.active = np.zeros(m), np.ones(m)
        self.f, self.l, self.L = np.zeros(m), np.zeros(m), np.zeros((m, nv))
        self.torque, self.acc, self.work, self.x_next = np.zeros(nv), np.zeros(nv), np.zeros((6, n)), np.zeros(n)
        self.v_prev, self.stats = np.zeros(m), np.zeros(3)
        #: The pose whose kinematics and tendons the data holds (``posed`` of ``msk_plant.h``: the first entry 1 when valid).
        self.posed = np.zeros(nq + 1)
        self.mj_joints, self.couple, self.coef, self.full = coupling_tables(rig)
        self.coupled = bool(rig.couplings)
        #: The model whose kinematics computes the bodies' frames alone (``msk_mass_model``): the model terms' perturbed poses.
        self.mass_model = copy.copy(rig.model)
        self.lib.msk_mass_model(self.mass_model._address)
        names = ("mus", "fr", "l_rest", "active", "f", "l", "L", "torque", "acc", "work", "x_next", "v_prev", "stats", "coef", "full", "posed")
        arrays = {name: getattr(self, name).ctypes.data_as(_D) for name in names}
        self.struct = _Struct(
            rig.model._address, self.data._address, nq, nv, m, len(self.joints), self.joints.ctypes.data_as(POINTER(c_int)), **arrays,
            ncouple=len(rig.couplings), mj_joints=self.mj_joints.ctypes.data_as(POINTER(c_int)), couple=self.couple.ctypes.data_as(POINTER(c_int)),
            mass_model=self.mass_model._address, length_offset=self.lib.msk_length_offset(rig.model._address),
        )  # fmt: skip
        self.ref = ctypes.byref(self.struct)


def joint_table(rig) -> np.ndarray:
    """The kernel's joint table of a rig (``msk_plant.h``, njoint x 3): mjtJoint's code, the first pose and rate index."""
    kinds = {"ball": 1, "hinge": 3}  # mjtJoint's codes
    return np.array([[kinds[j.kind], j.qpos, j.dof] for j in rig.joints], dtype=np.int32).reshape(-1, 3)


def coupling_tables(rig) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The kernel's coupling fields of a rig (``msk_plant.h``): MuJoCo's address of each joint (njoint x 2),
    the couplings' addresses (ncouple x 4) and coefficients (ncouple x 7), and the scratch (zeros, the
    size of ``MSK_COUPLED_WORK``; one entry on a rig without couplings)."""
    mj_joints = np.array([[j.mj_qpos, j.mj_dof] for j in rig.joints], dtype=np.int32).reshape(-1, 2)
    couple = np.array([[c.qpos, c.dof, c.source_qpos, c.source_dof] for c in rig.couplings], dtype=np.int32).reshape(-1, 4)
    coef = np.array([[c.q0, c.s0, *c.coefficients] for c in rig.couplings], dtype=float).reshape(-1, 7)
    size = kernel_library().msk_coupled_work_size(int(rig.model.nv), rig.nv, rig.n_muscles) if rig.couplings else 1
    return mj_joints, couple, coef, np.zeros(size)


def least_norm_forces(L: np.ndarray, tau: np.ndarray, lo: ArrayLike, hi: ArrayLike | None = None, active_set: np.ndarray | None = None) -> np.ndarray | None:
    """The kernel's eq. 14: ``min |f|^2`` s.t. ``-L^T f = tau``, ``lo <= f <= hi`` (N; ``hi`` None: no upper
    bounds) for the muscle Jacobian ``L`` (m x n, m/rad) and the torque ``tau`` (N m): ``msk_least_norm_forces``.

    ``active_set`` (m bytes, ``numpy.uint8``; optional) is a warm start: where it places every force (an
    earlier solve's), the solve starts from it; it returns the solution's (zeros when none). None when
    infeasible.
    """
    m, n = L.shape
    L, tau = np.ascontiguousarray(L, dtype=float), np.ascontiguousarray(tau, dtype=float)
    lo = np.ascontiguousarray(np.broadcast_to(np.asarray(lo, dtype=float), (m,)))
    upper = None if hi is None else np.ascontiguousarray(np.broadcast_to(np.asarray(hi, dtype=float), (m,)))
    if active_set is not None and (active_set.dtype != np.uint8 or active_set.shape != (m,) or not active_set.flags.c_contiguous):
        raise ValueError(f"active_set must be a contiguous uint8 array of the {m} muscles, got {active_set.dtype} of shape {active_set.shape}")
    f, work = np.zeros(m), np.zeros(kernel_library().msk_least_norm_forces_work_size(m, n))
    status = kernel_library().msk_least_norm_forces(
        m, n, L.ctypes.data, tau.ctypes.data, lo.ctypes.data, None if upper is None else upper.ctypes.data, None if active_set is None else active_set.ctypes.data, f.ctypes.data, work.ctypes.data
    )
    return None if status else f
