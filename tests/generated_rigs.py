"""Rigs generated for tests: a chain of one to three joints (the first may be a ball), hanging or upright, with
antagonist muscles over via points beside each hinge and five muscles around a ball joint."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Link:
    mass: float  # kg
    length: float  # m
    arm: float  # moment arm of its muscles (m)


def chain_rig(links: list[Link], upright: bool = False, K: float = 5000.0, ball_first: bool = False, ranges: list[tuple[float, float]] | None = None) -> str:
    """MJCF text of a chain of ``links`` (solid rods along -z hanging, +z upright), every spring of stiffness ``K`` (N/m).

    Hinges turn about +y; ``ranges`` (rad) per joint, optional.
    """
    s = 1.0 if upright else -1.0
    bodies, tendons, world = [], [], []
    ring = np.radians([30.0, 150.0, 90.0, 210.0, 330.0])
    twist = np.radians([80.0, 100.0, 90.0, 210.0, 330.0])

    def site(name, x, y, z):
        return f'<site name="{name}" pos="{x:.6g} {y:.6g} {z:.6g}" size="0.002"/>'

    open_bodies = []
    for i, link in enumerate(links):
        a, length = link.arm, link.length
        parent_sites = world if i == 0 else bodies[-1][1]
        base = 0.0 if i == 0 else s * links[i - 1].length  # the joint, in the parent's frame
        kind = "ball" if (i == 0 and ball_first) else "hinge"
        inside: list[str] = []
        if kind == "ball":
            for k in range(5):
                parent_sites.append(site(f"o{i}_{k}", 3 * a * np.cos(ring[k]), 3 * a * np.sin(ring[k]), -s * a))
                inside.append(site(f"i{i}_{k}", a * np.cos(twist[k]), a * np.sin(twist[k]), s * 0.4 * length))
                tendons.append((f"m{i}_{k}", [f"o{i}_{k}", f"i{i}_{k}"]))
        else:
            for side, sign in (("f", 1.0), ("e", -1.0)):
                parent_sites.append(site(f"o{i}{side}", sign * a, 0.0, base - s * 2.5 * a))
                inside.append(site(f"v{i}{side}", sign * a, 0.0, s * 0.5 * a))
                inside.append(site(f"i{i}{side}", sign * 0.8 * a, 0.0, s * 0.4 * length))
                tendons.append((f"m{i}{side}", [f"o{i}{side}", f"v{i}{side}", f"i{i}{side}"]))
        limited = ""
        if ranges is not None:
            low, high = ranges[i]
            limited = f' range="{low:.6g} {high:.6g}" limited="true"'
        joint = f'<joint name="j{i}" type="ball"{limited}/>' if kind == "ball" else f'<joint name="j{i}" type="hinge" axis="0 1 0"{limited}/>'
        r = min(max(a, 0.005), length / 2)  # a rod's radius: its inertia must satisfy A + B >= C
        inertia = f"{link.mass * length**2 / 12:.6g} {link.mass * length**2 / 12:.6g} {link.mass * r**2 / 2:.6g}"
        head = f'<body name="link{i}" pos="0 0 {base:.6g}">{joint}<inertial pos="0 0 {s * length / 2:.6g}" mass="{link.mass:.6g}" diaginertia="{inertia}"/>'
        bodies.append((head, inside))
        open_bodies.append(i)
    text = "".join(head + "".join(inside) for head, inside in bodies) + "</body>" * len(bodies)
    spatial = "".join(f'<spatial name="{name}" width="0.001">' + "".join(f'<site site="{p}"/>' for p in path) + "</spatial>" for name, path in tendons)
    return (
        f'<mujoco model="chain"><compiler angle="radian"/><option gravity="0 0 -9.81"/><custom><numeric name="msk:K" data="{K:.6g}"/></custom>'
        f"<worldbody>{''.join(world)}{text}</worldbody><tendon>{spatial}</tendon></mujoco>"
    )
