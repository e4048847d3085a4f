"""Names for a model's unnamed elements: a rig addresses its bodies, joints, sites and muscles by name.

Published models leave some unnamed (MuJoCo's ``arm26`` names none of its bodies). Each unnamed
element gets a name from its parent's name and its position among its parent's children of its
kind, stable as long as the file's structure is: the k-th child body of ``parent`` is
``parent_body<k>``, its k-th joint ``<body>_joint<k>``, its k-th site ``<body>_site<k>``; the i-th
unnamed tendon (in file order) is ``muscle<i>``. A name taken already gets ``_2``, ``_3``, ...
"""

from __future__ import annotations

__all__ = ["name_unnamed"]


def name_unnamed(spec) -> list[str]:
    """Name every unnamed body, joint, site and tendon of a ``mujoco.MjSpec`` in place; one line per name given."""
    taken = {e.name for group in (spec.bodies, spec.joints, spec.sites, spec.tendons) for e in group if e.name}
    given: list[str] = []

    def fresh(base: str) -> str:
        name, k = base, 1
        while name in taken:
            k += 1
            name = f"{base}_{k}"
        taken.add(name)
        return name

    def visit(body) -> None:
        for kind, children in (("joint", body.joints), ("site", body.sites)):
            for k, child in enumerate(children, start=1):
                if not child.name:
                    child.name = fresh(f"{body.name}_{kind}{k}")
                    given.append(f"unnamed {kind} #{k} of body `{body.name}`: named `{child.name}`")
        for k, child in enumerate(body.bodies, start=1):
            if not child.name:
                child.name = fresh(f"{body.name}_body{k}")
                given.append(f"unnamed body #{k} of body `{body.name}`: named `{child.name}`")
            visit(child)

    visit(spec.worldbody)
    for i, tendon in enumerate(spec.tendons, start=1):
        if not tendon.name:
            tendon.name = fresh(f"muscle{i}")
            given.append(f"unnamed tendon #{i}: named `{tendon.name}`")
    return given
