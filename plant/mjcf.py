"""The paper's rig written as MJCF from its :class:`~plant.RigParameters` (one link on a ball joint).

The shipped ``plant/rigs/paper.xml`` is this text for the default parameters (a test checks it).
:meth:`plant.rig.Rig.from_parameters` uses it so that the paper rig's parameter set (``m``,
``c``, ``H``, ``o[i,k]``, ``p[i,k]`` and the scalars) maps onto the one generic model.
"""

from __future__ import annotations

import numpy as np

from .parameters import RigParameters, parallel_axis

__all__ = ["paper_mjcf"]


def _numbers(values) -> str:
    return " ".join(repr(float(x)) for x in np.ravel(values))


def paper_mjcf(params: RigParameters | None = None) -> str:
    """MJCF text of the paper rig with ``params``' geometry and inertia (docs/model.md section 2).

    The inertia about the centre of mass is ``H - m (|c|^2 I - c c^T)`` (parallel axes),
    written as ``fullinertia``; muscle ``i`` is the spatial tendon ``m<i>`` from site ``o<i>``
    on the base to site ``p<i>`` on the link.
    """
    p = params or RigParameters()
    c = np.asarray(p.c)
    inertia = np.asarray(p.H) - parallel_axis(p.m, c)
    full = [inertia[0, 0], inertia[1, 1], inertia[2, 2], inertia[0, 1], inertia[0, 2], inertia[1, 2]]
    origins = "\n".join(f'    <site name="o{i + 1}" pos="{_numbers(o)}" size="0.006"/>' for i, o in enumerate(p.origins))
    insertions = "\n".join(f'      <site name="p{i + 1}" pos="{_numbers(q)}" size="0.006"/>' for i, q in enumerate(p.insertions))
    tendons = "\n".join(f'    <spatial name="m{i + 1}" width="0.002"><site site="o{i + 1}"/><site site="p{i + 1}"/></spatial>' for i in range(p.n_muscles))
    return f"""<!-- The paper's test bench (docs/model.md section 2): one link on a spherical joint, five muscles.
     Muscle, motor, spring and friction parameters are the reference rig's defaults (plant.rig). -->
<mujoco model="paper">
  <option gravity="0 0 {-p.g!r}"/>
  <worldbody>
    <geom name="base" type="cylinder" pos="0 0 -0.035" size="0.14 0.005" contype="0" conaffinity="0" mass="0" rgba="0.6 0.6 0.6 1"/>
{origins}
    <body name="link">
      <joint name="shoulder" type="ball"/>
      <inertial pos="{_numbers(c)}" mass="{p.m!r}" fullinertia="{_numbers(full)}"/>
      <geom name="link" type="cylinder" fromto="0 0 0 0 0 0.3" size="0.05" contype="0" conaffinity="0" mass="0" rgba="0.8 0.5 0.3 0.6"/>
{insertions}
    </body>
  </worldbody>
  <tendon>
{tendons}
  </tendon>
</mujoco>
"""
