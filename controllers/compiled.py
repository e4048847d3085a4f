"""The control laws' compiled code (``controllers/native/``), built on first use.

The muscle level (``msk_muscle.c``): the library's :class:`~controllers.cfc.ForceController` and
:class:`~controllers.dsc.DSCMuscle` and the native muscle-level FMUs run this one C
implementation. The central level (``msk_central.c``, over the plant's kernel for the model's
terms and eq. 14): :class:`~controllers.cfc.CFCCentral`, :class:`~controllers.dsc.DSCCentral`,
:class:`~controllers.adaptive.AdaptiveDSCCentral` and the native CFC, DSC and AdaptiveDSC FMUs.
Both are compiled and cached as the plant's kernel is (:func:`plant.compiled.cached_library`).
"""

from __future__ import annotations

import ctypes
import functools
from ctypes import c_double, c_int
from pathlib import Path
from typing import Any

import numpy as np

__all__ = [
    "CENTRAL_SOURCES",
    "MUSCLE_SOURCES",
    "NATIVE_SOURCES",
    "TRAJECTORY_SOURCES",
    "CentralLaw",
    "CentralRecord",
    "CompiledLaw",
    "DSCLaw",
    "ForceLaw",
    "central_library",
    "muscle_library",
    "pointer",
]

#: The control laws' C sources (shipped inside every FMU that runs them).
NATIVE_SOURCES = Path(__file__).with_name("native")
#: The muscle-level laws' sources.
MUSCLE_SOURCES = (NATIVE_SOURCES / "msk_muscle.c", NATIVE_SOURCES / "msk_muscle.h")
#: The central laws' own sources (compiled with the plant's kernel, whose model terms and eq. 14 they use).
CENTRAL_SOURCES = (NATIVE_SOURCES / "msk_central.c", NATIVE_SOURCES / "msk_central.h")
#: The reference trajectories' sources (the native Reference FMU's).
TRAJECTORY_SOURCES = (NATIVE_SOURCES / "msk_trajectory.c", NATIVE_SOURCES / "msk_trajectory.h")


_D = ctypes.POINTER(c_double)


class ForceLaw(ctypes.Structure):
    """``msk_force_law`` of ``msk_muscle.h``, field for field."""

    _fields_ = [("n", c_int), ("feedforward", _D), ("v_max", _D), ("kp", c_double), ("ki", c_double), ("T_f", c_double), ("integral", _D), ("filtered", _D), ("f_d", _D), ("f", _D), ("v", _D)]


class DSCLaw(ctypes.Structure):
    """``msk_dsc_law`` of ``msk_muscle.h``, field for field."""

    _fields_ = [
        ("n", c_int), ("drive", _D), ("mu1", c_double), ("mu2", c_double), ("lambda2", c_double), ("lambda3", c_double),
        ("s1", _D), ("s2", _D), ("started", c_int), ("phi1", _D), ("phi2_ffw", _D), ("f", _D), ("theta_dot", _D), ("v", _D),
    ]  # fmt: skip


@functools.cache
def muscle_library() -> ctypes.CDLL:
    """The compiled muscle laws, with their functions' signatures declared."""
    from plant.compiled import cached_library

    return cached_library(
        list(MUSCLE_SOURCES),
        "msk_muscle",
        (("msk_force_step", [ctypes.POINTER(ForceLaw), c_double], None), ("msk_dsc_muscle_step", [ctypes.POINTER(DSCLaw), c_double], None)),
        mujoco=False,
    )


class CentralLaw(ctypes.Structure):
    """``msk_central`` of ``msk_central.h``, field for field."""

    _fields_ = [
        ("skeleton", ctypes.c_void_p), ("K", _D), ("f_min", _D), ("dh_step", c_double),
        ("P", c_double), ("D", c_double), ("T_omega", c_double), ("Lambda1", c_double), ("K_d", c_double),
        ("Gamma_JF", c_double), ("Gamma_MF", c_double), ("Sigma", c_double), ("Theta_max_JF", c_double), ("Theta_max_MF", c_double), ("r_dead", c_double),
        ("n_jf", c_int), ("n_mf", c_int), ("c_jf", _D), ("w_jf", _D), ("c_mf", _D), ("w_mf", _D), ("held_jf", _D),
        ("omega_filtered", _D), ("filtered", c_int), ("theta_jf", _D), ("theta_mf", _D), ("disabled", ctypes.POINTER(ctypes.c_ubyte)), ("fallbacks", c_int),
        ("active_set", ctypes.POINTER(ctypes.c_ubyte)),
        ("alpha", _D), ("omega", _D), ("f", _D), ("alpha_d", _D), ("omega_d", _D), ("omega_dot_d", _D),
        ("f_d", _D), ("phi1", _D), ("phi2_ffw", _D), ("tau_F_hat", _D), ("f_F_hat", _D),
        ("H", _D), ("dH", _D), ("tau_G", _D), ("l", _D), ("L", _D), ("work", _D),
    ]  # fmt: skip


@functools.cache
def central_library() -> ctypes.CDLL:
    """The compiled central laws (with the plant's kernel they use), with their functions' signatures declared."""
    from plant.compiled import NATIVE_SOURCES as KERNEL_SOURCES
    from plant.compiled import cached_library

    law = ctypes.POINTER(CentralLaw)
    return cached_library(
        [*sorted(KERNEL_SOURCES.glob("*.[ch]")), *CENTRAL_SOURCES],
        "msk_central",
        (
            ("msk_central_work_size", [c_int, c_int, c_int, c_int, c_int], ctypes.c_size_t),
            ("msk_force_distribution_work_size", [c_int, c_int], ctypes.c_size_t),
            ("msk_force_distribution", [c_int, c_int, *[ctypes.c_void_p] * 7], c_int),
            ("msk_cfc_step", [law, c_double], c_int),
            ("msk_dsc_step", [law, c_double], c_int),
            ("msk_adsc_step", [law, c_double], c_int),
        ),
        mujoco=True,
    )


#: The inputs of a central law and their sizes (``nq``: pose entries, ``nv``: velocities, ``m``: muscles).
CENTRAL_INPUTS = (("alpha", "nq"), ("omega", "nv"), ("f", "m"), ("alpha_d", "nq"), ("omega_d", "nv"), ("omega_dot_d", "nv"))


class CentralRecord:
    """One ``msk_central`` over arrays this object owns: a central law's model, state, inputs and outputs.

    ``model`` is the law's :class:`~controllers.model.RigModel` (its skeleton, on its own ``MjData``, is
    the one the compiled law evaluates); ``networks`` the adaptive law's joint and tendon
    :class:`~controllers.adaptive.RBFNetwork` (none for CFC and DSC).
    """

    def __init__(self, model, networks=None) -> None:
        from plant.mjskeleton import DH_STEP

        rig = model.rig
        nq, nv, m = rig.nq, rig.nv, rig.n_muscles
        sizes = {"nq": nq, "nv": nv, "m": m}
        n_jf, n_mf = (networks[0].size, networks[1].size) if networks else (0, 0)
        self.lib = central_library()
        self.model = model  # its skeleton's kernel struct is what the record points at
        self.K = np.ascontiguousarray(np.broadcast_to(np.asarray(model.K, dtype=float), (m,)))
        self.f_min = np.ascontiguousarray(np.broadcast_to(np.asarray(model.f_min, dtype=float), (m,)))
        arrays = (networks[0].centres, networks[0].widths, networks[1].centres, networks[1].widths) if networks else ([0.0],) * 4
        self.networks = [np.ascontiguousarray(a, dtype=float) for a in arrays]
        self.omega_filtered = np.zeros(nv)
        self.theta_jf, self.theta_mf = np.zeros((nv, n_jf)), np.zeros((m, n_mf))
        #: The joint networks' held activations (used while :attr:`holding`).
        self.held_jf = np.zeros((nv, n_jf))
        self.disabled = np.zeros(m, dtype=bool)
        #: Eq. 14's active set at the last step, the next one's warm start (zeros: a cold start; ``msk_central.h``).
        self.active_set = np.zeros(m, dtype=np.uint8)
        self.inputs = {name: np.zeros(sizes[size]) for name, size in CENTRAL_INPUTS}
        self.outputs = {"f_d": np.zeros(m), "phi1": np.zeros(m), "phi2_ffw": np.zeros(m), "tau_F_hat": np.zeros(nv), "f_F_hat": np.zeros(m)}
        self.terms = {"H": np.zeros((nv, nv)), "dH": np.zeros((nv, nv, nv)), "tau_G": np.zeros(nv), "l": np.zeros(m), "L": np.zeros((m, nv))}
        self.work = np.zeros(self.lib.msk_central_work_size(nq, nv, m, n_jf, n_mf))
        c_jf, w_jf, c_mf, w_mf = (pointer(a) for a in self.networks)
        self.struct = CentralLaw(
            skeleton=ctypes.addressof(model.skeleton.kernel.struct), K=pointer(self.K), f_min=pointer(self.f_min), dh_step=DH_STEP,
            n_jf=n_jf, n_mf=n_mf, c_jf=c_jf, w_jf=w_jf, c_mf=c_mf, w_mf=w_mf,
            omega_filtered=pointer(self.omega_filtered), theta_jf=pointer(self.theta_jf), theta_mf=pointer(self.theta_mf),
            disabled=self.disabled.ctypes.data_as(ctypes.POINTER(ctypes.c_ubyte)), active_set=self.active_set.ctypes.data_as(ctypes.POINTER(ctypes.c_ubyte)), work=pointer(self.work),
            **{k: pointer(v) for k, v in (*self.inputs.items(), *self.outputs.items(), *self.terms.items())},
        )  # fmt: skip
        self.ref = ctypes.byref(self.struct)
        self._gains: list = []

    @property
    def holding(self) -> bool:
        """Whether the joint networks' activations are held (:attr:`held_jf`) instead of evaluated."""
        return bool(self.struct.held_jf)

    def hold(self, activations: np.ndarray | None) -> None:
        """Hold the joint networks' activations (nv, neurons) whatever the rate, or evaluate them again (None)."""
        if activations is None:
            self.struct.held_jf = _D()
            return
        self.held_jf[:] = activations
        self.struct.held_jf = pointer(self.held_jf)

    def set_gains(self, *gain_sets) -> None:
        """The gains of ``gain_sets`` (dataclasses whose fields the record has) into the record, when they changed."""
        if len(gain_sets) == len(self._gains) and all(a is b for a, b in zip(gain_sets, self._gains)):
            return
        names = {field[0] for field in CentralLaw._fields_}
        for gains in gain_sets:
            for name, value in vars(gains).items():
                if name in names:
                    setattr(self.struct, name, float(value))
        self._gains = list(gain_sets)

    def step(self, function, h: float, alpha, omega, f, alpha_d, omega_d, omega_dot_d) -> None:
        """One step of the law ``function`` (``msk_cfc_step``, ...) at these inputs; ``h`` (s) the central step.

        Raises ``ValueError`` when the model or the torque is not finite (the force distribution refuses them).
        """
        inputs = self.inputs
        inputs["alpha"][:], inputs["omega"][:] = alpha, omega
        inputs["alpha_d"][:], inputs["omega_d"][:], inputs["omega_dot_d"][:] = alpha_d, omega_d, omega_dot_d
        if f is not None:
            inputs["f"][:] = f
        if function(self.ref, h):
            raise ValueError("force distribution got a non-finite muscle Jacobian or torque")


def pointer(array: np.ndarray):
    """A ctypes pointer to a float array's data (the array must outlive it)."""
    return array.ctypes.data_as(_D)


class CompiledLaw:
    """A muscle law whose state lives in arrays the compiled code is handed the addresses of.

    Copies and pickles are rebuilt (``type(law)(params, gains, n)``, then its state), so that a copy
    never writes into the original's arrays. Subclasses have ``params``, ``gains``, ``n``,
    ``state`` and ``set_state``.
    """

    params: Any
    gains: Any
    n: int

    @property
    def state(self) -> np.ndarray:
        raise NotImplementedError

    def set_state(self, state) -> None:
        raise NotImplementedError

    def __reduce__(self):
        return (_rebuild, (type(self), self.params, self.gains, self.n, self.state))

    def __deepcopy__(self, memo) -> CompiledLaw:
        import copy

        return _rebuild(type(self), copy.deepcopy(self.params, memo), self.gains, self.n, self.state)


def _rebuild(cls, params, gains, n: int, state: np.ndarray) -> CompiledLaw:
    law = cls(params, gains, n)
    law.set_state(state)
    return law
