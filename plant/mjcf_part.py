"""A part of a model (``cosim import-rig --joints``): the named joints kept, every other joint welded at a pose.

A hand researcher controls a finger, not the hand. Welding a joint fixes its displacement at the pose
given (default: the model's ``home`` keyframe, else its reference pose) into the body it moves: MuJoCo
composes a body's joints in order, so a welded joint's rigid transform ``W`` is pulled past the joints
after it in the same body (each kept joint's anchor and axis moved by the welded transforms before it)
and applied to the body's contents (its geoms, sites, inertia and child bodies). The part then moves
exactly as the whole model moves with those joints held (tested: every site's position over random
poses of the kept joints).

Muscles are kept when they cross a kept joint somewhere on the kept joints' workspace (their moment
arm about it is not zero at some sampled pose within the joints' ranges), not only at home; ``muscles``
keeps a named subset instead.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

__all__ = ["chain_root", "joint_couplings", "keep_part", "use_key"]

#: A moment arm (m) below which a muscle is taken not to cross a joint (MuJoCo gives 1e-25 for none).
CROSSING = 1e-9
#: Random poses of the kept joints, besides home, at which muscles are looked at.
SAMPLES = 200


def keep_part(spec, joints: Sequence[str] | None, pose: Mapping[str, float] | None, muscles: Sequence[str] | None) -> tuple[list[str], list[str], set[str]]:
    """Weld every joint of ``spec`` (a ``mujoco.MjSpec``, every element named) but ``joints`` (all when None) at
    ``pose`` (deg per welded hinge, default the home pose: :func:`use_key` makes a keyframe it), then keep the
    muscles (spatial tendons) named in ``muscles``, or those that cross a kept joint; a kept hinge in ``pose``
    starts there (the rig's home). Returns the report's lines, the muscles dropped and the joints welded. Raises
    ``ValueError`` naming a joint, muscle or pose entry that is not there or not allowed."""

    names = [j.name for j in spec.joints]
    tendons = [t.name for t in spec.tendons]
    pose = dict(pose or {})
    kept = list(names) if joints is None else list(joints)
    for name in kept:
        if name not in names:
            raise ValueError(f"--joints names '{name}', which the model does not have; its joints: {', '.join(names)}")
    for name in muscles or ():
        if name not in tendons:
            raise ValueError(f"--muscles names '{name}', which the model does not have; its muscles: {', '.join(tendons)}")
    for name in pose:
        if name not in names:
            raise ValueError(f"--pose names '{name}', which the model does not have; its joints: {', '.join(names)}")
    lines: list[str] = []
    couplings = joint_couplings(spec)
    for name in kept:
        source = couplings.get(name, (None,))[0]
        if source is not None and source not in kept:
            raise ValueError(f"--joints keeps '{name}', which follows '{source}' (joint equality); keep '{source}' and '{name}' moves with it")
    for name in pose:
        if name in couplings:
            raise ValueError(f"--pose gives '{name}', which follows '{couplings[name][0] or 'nothing (fixed)'}' (joint equality); it is welded where its source is")
    followers = [q for q, (src, _, _) in couplings.items() if q not in kept and src is not None and chain_root(q, couplings)[0] in kept]
    if followers:
        kept += followers
        lines.append(f"coupled joints kept with the joints they follow: {', '.join(f'`{q}` (follows `{couplings[q][0]}`)' for q in followers)}")
    welded = {j.name for j in spec.joints if j.name not in kept}
    for equality in [e for q, (_, _, e) in couplings.items() if q in welded]:
        spec.delete(equality)  # its joint moves no more
    if welded:
        lines += _weld(spec, welded, {n: v for n, v in pose.items() if n in welded}, {q: (src, coef) for q, (src, coef, _) in couplings.items() if q in welded})
    start = {n: v for n, v in pose.items() if n in kept}
    if start:
        lines += _start_at(spec, start, {q: (src, coef) for q, (src, coef, _) in couplings.items() if q in kept})
    dropped = _select_muscles(spec, muscles)
    if muscles is not None:
        lines.append(f"muscles kept as named (--muscles): {', '.join(f'`{m}`' for m in muscles)}")
    if dropped:
        lines.append(
            f"muscles that cross no kept joint on the kept joints' workspace, dropped: {', '.join(f'`{m}`' for m in dropped)}"
            if muscles is None
            else f"muscles not named, dropped: {', '.join(f'`{m}`' for m in dropped)}"
        )
    if not spec.tendons:
        raise ValueError("no muscle crosses the kept joints; keep other joints (--joints) or name the muscles (--muscles)")
    return lines, dropped, welded


def _start_at(spec, start: Mapping[str, float], coupled: Mapping[str, tuple[str | None, np.ndarray]]) -> list[str]:
    """The ``home`` keyframe with the kept hinges of ``start`` (deg) there, the coupled ones following them."""
    import mujoco

    model = spec.compile()
    values = _home(spec, model)
    lines = []
    for name, deg in start.items():
        j = model.joint(name).id
        if model.jnt_type[j] != mujoco.mjtJoint.mjJNT_HINGE:
            raise ValueError(f"--pose gives '{name}', a ball joint: --pose places hinges (deg)")
        values[model.jnt_qposadr[j]] = math.radians(float(deg))
        lines.append(f"joint `{name}` starts at {float(deg):.4g} deg (--pose; the rig's home)")
    for name in _sources_first(list(coupled), coupled):
        _follow(model, values, name, *coupled[name])
    key = next((k for k in spec.keys if k.name == "home"), None) or spec.add_key()
    key.name, key.qpos = "home", values
    key.qvel, key.act, key.ctrl = [], [], []
    return lines


def joint_couplings(spec) -> dict[str, tuple[str | None, np.ndarray, Any]]:
    """The active joint equalities of ``spec`` (a ``mujoco.MjSpec``): coupled joint -> (its source or None,
    ``polycoef``, the equality element)."""
    import mujoco

    return {e.name1: (e.name2 or None, np.array(e.data[:5], dtype=float), e) for e in spec.equalities if e.type == mujoco.mjtEq.mjEQ_JOINT and e.active}


def chain_root(joint: str, couplings: Mapping) -> tuple[str | None, float]:
    """The joint at the end of ``joint``'s chain of sources (itself when it follows none; None when the chain ends
    at a fixed joint) and the product of the couplings' slopes ``a1`` along it; a cycle stops where it repeats
    (it is refused when the rig is read)."""
    slope, seen = 1.0, set()
    while joint in couplings and joint not in seen:
        seen.add(joint)
        source, coef = couplings[joint][0], couplings[joint][1]
        if source is None:
            return None, 0.0
        slope, joint = slope * coef[1], source
    return joint, slope


def _follow(model, values: np.ndarray, joint: str, source: str | None, coef: np.ndarray) -> None:
    """``values[joint] = q0 + sum_k a_k (s - s0)^k`` of its source's value ``s`` in ``values`` (``s - s0 = 0`` without one)."""
    adr = model.jnt_qposadr[model.joint(joint).id]
    s = 0.0 if source is None else values[model.jnt_qposadr[model.joint(source).id]] - model.qpos0[model.jnt_qposadr[model.joint(source).id]]
    values[adr] = model.qpos0[adr] + np.polynomial.polynomial.polyval(s, coef)


def _home(spec, model) -> np.ndarray:
    """The pose the model starts at: its ``home`` keyframe, else its reference pose."""
    key = next((k for k in spec.keys if k.name == "home"), None)
    return np.array(key.qpos, dtype=float) if key is not None and len(key.qpos) == model.nq else np.array(model.qpos0)


def use_key(spec, key: str) -> str:
    """Make the keyframe ``key`` (its name, or its index among the model's keyframes) the model's ``home``: the pose a
    part's welded joints are held at and its kept ones start from. Returns the report's line; ``ValueError`` names
    the keyframes there are when ``key`` is none of them."""
    keys = list(spec.keys)
    chosen = next((k for k in keys if k.name == key), None)
    if chosen is None and key.isdigit() and int(key) < len(keys):
        chosen = keys[int(key)]
    if chosen is None:
        names = ", ".join(f"{i} ({k.name})" if k.name else str(i) for i, k in enumerate(keys)) or "none"
        raise ValueError(f"--key names '{key}', which is no keyframe of the model; its keyframes (index and name): {names}")
    size = spec.compile().nq
    if len(chosen.qpos) != size:
        raise ValueError(f"--key {key}: the keyframe holds {len(chosen.qpos)} joint positions, the model {size}")
    for other in [k for k in keys if k is not chosen and k.name == "home"]:
        spec.delete(other)
    label = f"`{chosen.name}`" if chosen.name else f"#{keys.index(chosen)}"
    chosen.name = "home"
    return f"keyframe {label} is the pose the welded joints are held at and the kept ones start from (--key)"


def _weld(spec, welded: set[str], pose: Mapping[str, float], coupled: Mapping[str, tuple[str | None, np.ndarray]]) -> list[str]:
    """Weld the joints ``welded`` at their home values (or ``pose``, deg, for hinges; a ``coupled`` one where its
    source is welded, ``q0 + sum_k a_k (s - s0)^k``) into their bodies."""
    import mujoco

    model = spec.compile()
    home = _home(spec, model)
    values = home.copy()
    lines = []
    order = sorted(welded, key=lambda n: model.joint(n).id)
    for name in [n for n in order if n not in coupled] + _sources_first([n for n in order if n in coupled], coupled):
        j = model.joint(name)
        adr, kind = int(model.jnt_qposadr[j.id]), int(model.jnt_type[j.id])
        if name in pose:
            if kind != mujoco.mjtJoint.mjJNT_HINGE:
                raise ValueError(f"--pose gives '{name}', a ball joint: --pose places hinges (deg); a ball joint is welded at its home orientation")
            values[adr] = math.radians(float(pose[name]))
        how = " (--pose)" if name in pose else " (home)"
        if name in coupled:
            source = coupled[name][0]
            _follow(model, values, name, *coupled[name])
            how = f" (follows `{source}`)" if source else " (fixed by its coupling)"
        if kind == mujoco.mjtJoint.mjJNT_FREE:
            where = f"position {np.round(values[adr : adr + 3], 4).tolist()} m, orientation quaternion {np.round(values[adr + 3 : adr + 7], 4).tolist()}"
            lines.append(f"free joint `{name}` welded: body `{model.body(int(model.jnt_bodyid[j.id])).name}` held in the world at {where}{how}, gravity as published")
            continue
        if kind == mujoco.mjtJoint.mjJNT_HINGE:
            shown = f"{math.degrees(values[adr]):.4g} deg"
        elif kind == mujoco.mjtJoint.mjJNT_SLIDE:
            shown = f"{values[adr]:.4g} m"
        else:
            shown = f"quaternion {np.round(values[adr : adr + 4], 4).tolist()}"
        lines.append(f"joint `{name}` welded at {shown}{how}")
    for body in spec.bodies[1:]:
        if any(joint.name in welded for joint in body.joints):
            _weld_body(spec, model, body, welded, values)
    kept = [j.name for j in spec.joints if j.name not in welded]
    for joint in [j for j in spec.joints if j.name in welded]:
        spec.delete(joint)
    kept_entries = [k for n in kept for k in _pose_entries(model, n)]
    for key in spec.keys:  # the keyframe keeps the kept joints' entries
        key.qpos = home[kept_entries]
        key.qvel, key.act, key.ctrl, key.mpos, key.mquat = [], [], [], [], []
    lines.insert(0, f"joints kept: {', '.join(f'`{n}`' for n in kept)}; every other joint welded (it moves no more)")
    return lines


def _sources_first(names: Sequence[str], coupled: Mapping[str, tuple[str | None, np.ndarray]]) -> list[str]:
    """Coupled joints ordered so that a source comes before the joints that follow it."""
    out: list[str] = []

    def visit(name: str, path: tuple[str, ...]) -> None:
        if name in out or name not in names or name in path:  # a cycle is refused when the rig is read
            return
        visit(coupled[name][0] or "", (*path, name))
        out.append(name)

    for name in names:
        visit(name, ())
    return out


def _pose_entries(model, joint: str) -> range:
    """The pose entries of a joint: four for a ball joint, one for a hinge."""
    import mujoco

    j = model.joint(joint).id
    start = int(model.jnt_qposadr[j])
    return range(start, start + {mujoco.mjtJoint.mjJNT_FREE: 7, mujoco.mjtJoint.mjJNT_BALL: 4}.get(model.jnt_type[j], 1))


def _rotation(quat: np.ndarray) -> np.ndarray:
    import mujoco

    R = np.zeros(9)
    mujoco.mju_quat2Mat(R, quat)
    return R.reshape(3, 3)


def _multiply(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    import mujoco

    out = np.zeros(4)
    mujoco.mju_mulQuat(out, a, b)
    return out


def _weld_body(spec, model, body, welded: set[str], values: np.ndarray) -> None:
    """Pull the welded joints of ``body`` to the right of its kept ones and into its contents (module docstring)."""
    import mujoco

    b = body.id
    R, t, q = np.eye(3), np.zeros(3), np.array([1.0, 0.0, 0.0, 0.0])  # T: x -> R x + t, R = R(q)
    free = [joint for joint in body.joints if model.jnt_type[joint.id] == mujoco.mjtJoint.mjJNT_FREE]
    if free:  # the body's frame in the world is the free joint's position and orientation: held there
        adr = int(model.jnt_qposadr[free[0].id])
        body.pos, body.quat = values[adr : adr + 3], values[adr + 3 : adr + 7] / np.linalg.norm(values[adr + 3 : adr + 7])
        body.alt.type = mujoco.mjtOrientation.mjORIENTATION_QUAT
        return
    for joint in body.joints:
        j = joint.id
        anchor, axis = np.array(model.jnt_pos[j]), np.array(model.jnt_axis[j])
        if joint.name not in welded:  # conjugated by the welded transforms before it
            joint.pos, joint.axis = R @ anchor + t, R @ axis
            continue
        adr = int(model.jnt_qposadr[j])
        if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_SLIDE:  # W: x -> x + axis (s - s0)
            t = R @ (axis * float(values[adr] - model.qpos0[adr])) + t
            continue
        if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE:
            w = np.zeros(4)
            mujoco.mju_axisAngle2Quat(w, axis, float(values[adr] - model.qpos0[adr]))
        else:
            w = np.array(values[adr : adr + 4]) / np.linalg.norm(values[adr : adr + 4])
        Rw = _rotation(w)
        t = R @ (anchor - Rw @ anchor) + t  # T o W, W: x -> anchor + Rw (x - anchor)
        R, q = R @ Rw, _multiply(q, w)

    def place(element, pos, quat) -> None:
        element.pos, element.quat = R @ np.asarray(pos) + t, _multiply(q, np.asarray(quat))
        element.alt.type = mujoco.mjtOrientation.mjORIENTATION_QUAT

    for child in body.bodies:
        place(child, model.body_pos[child.id], model.body_quat[child.id])
    for geom in body.geoms:
        geom.fromto = np.full(6, np.nan)
        geom.size = model.geom_size[geom.id]
        place(geom, model.geom_pos[geom.id], model.geom_quat[geom.id])
    for site in body.sites:
        site.fromto = np.full(6, np.nan)
        site.size = model.site_size[site.id]
        place(site, model.site_pos[site.id], model.site_quat[site.id])
    body.explicitinertial = True
    body.mass, body.inertia = float(model.body_mass[b]), np.array(model.body_inertia[b])
    body.ipos, body.iquat = R @ np.array(model.body_ipos[b]) + t, _multiply(q, np.array(model.body_iquat[b]))
    body.fullinertia = np.full(6, np.nan)


def _select_muscles(spec, muscles: Sequence[str] | None) -> list[str]:
    """Delete the spatial tendons not named in ``muscles`` (when given), else those that cross no joint of ``spec``
    at home or at random poses within its joints' ranges (an unlimited joint: +-90 deg about home). Returns the dropped."""
    import mujoco

    if muscles is not None:
        dropped = [t.name for t in spec.tendons if t.name not in muscles]
    else:
        model = spec.compile()
        data = mujoco.MjData(model)
        home = _home(spec, model)
        rng = np.random.default_rng(0)
        reach = np.zeros(model.ntendon)
        for k in range(SAMPLES + 1):
            qpos = home.copy()
            if k:
                for j in range(model.njnt):
                    adr = model.jnt_qposadr[j]
                    if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_SLIDE:  # a coupled translation: held at home
                        continue
                    if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE:
                        low, high = model.jnt_range[j] if model.jnt_limited[j] else (home[adr] - math.pi / 2, home[adr] + math.pi / 2)
                        qpos[adr] = rng.uniform(low, high)
                    else:
                        turn = np.zeros(4)
                        mujoco.mju_axisAngle2Quat(turn, rng.normal(size=3), rng.uniform(0.0, model.jnt_range[j][1] if model.jnt_limited[j] else math.pi / 2))
                        qpos[adr : adr + 4] = _multiply(home[adr : adr + 4], turn)
            data.qpos[:] = qpos
            mujoco.mj_kinematics(model, data)
            mujoco.mj_comPos(model, data)
            mujoco.mj_tendon(model, data)
            L = np.zeros((model.ntendon, model.nv))
            mujoco.mju_sparse2dense(L, data.ten_J, model.ten_J_rownnz, model.ten_J_rowadr, model.ten_J_colind)
            reach = np.maximum(reach, np.abs(L).max(axis=1) if model.nv else 0.0)
        dropped = [model.tendon(i).name for i in range(model.ntendon) if reach[i] <= CROSSING]
    for tendon in [t for t in spec.tendons if t.name in dropped]:
        spec.delete(tendon)
    return dropped
