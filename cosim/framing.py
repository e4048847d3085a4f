"""The view that frames what moves: the bodies below a rig's kept joints, from where they show most.

A published model cut to a part (``cosim import-rig --joints``) keeps its whole scene: the stand,
the other bones, the room. What moves is the part: the bodies of the rig's joints (and of the
coupled joints that follow them) with their subtrees, and the muscles that cross them. Its
*reach* (:class:`Reach`) is, at each pose, the corners of its visible geoms' bounding boxes and
the muscles' path sites on it and on the body it hangs from; over a run, the reach at every pose
shown, the reference's too.

A view (:class:`View`) is a MuJoCo free camera (``MjvCamera``: ``lookat``, ``distance``,
``azimuth``, ``elevation``) aimed at the middle of the reach, as close as holds all of it in the
image (:func:`fit_view`). Where the user gives no direction, :func:`frame_view` tries azimuths every
30 deg at three elevations and keeps the one where the part shows most, at poses of the run, as
MuJoCo's ray casts see it (``mj_multiRay`` over a grid of pixels): the pixels where a moving
body is seen, less those where one is hidden behind a static geom (the thumb in front of the
index finger); near ties go to the model's own free camera (``<visual><global azimuth elevation>``). ``--camera AZIMUTH,ELEVATION[,DISTANCE]`` sets the
direction (and the distance), ``--camera NAME`` uses a camera of the model (:func:`parse_camera`).
Both drawings of a run use the same reach: MuJoCo's renderer through the view, matplotlib's
front and top views through limits that hold it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = ["Camera", "Reach", "View", "axis_limits", "check_camera", "fit_view", "frame_view", "moving_bodies", "parse_camera"]

#: The directions tried (deg): azimuths every 30 deg at three elevations (a negative elevation looks down).
AZIMUTHS = tuple(float(a) for a in range(0, 360, 30))
ELEVATIONS = (-15.0, -35.0, -60.0)
#: The rays cast per direction and pose: a grid of columns by rows over the image.
RAY_GRID = (32, 24)
#: The poses of a run at which the directions are compared (evenly spread over it).
SEARCH_POSES = 5
#: A direction whose coverage is within this share of the best one's counts as a tie.
TIE = 0.9
#: Room around the reach: the image holds the reach scaled by this about its middle.
MARGIN = 1.08
#: At most this many poses of a run make its reach (evenly spread over it).
REACH_POSES = 200
#: The geom groups MuJoCo draws by default (``MjvOption.geomgroup``: 0, 1 and 2).
DRAWN_GROUPS = 3
#: A box's 8 corners as sign patterns.
_CORNERS = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], dtype=float)


def moving_bodies(rig) -> np.ndarray:
    """Which of the scene's bodies move (bool, ``scene.nbody``): those of the rig's joints and of the coupled joints
    that follow one, and every body below them."""
    scene = rig.scene
    roots = {int(scene.body(j.body).id) for j in rig.joints}
    roots |= {int(scene.jnt_bodyid[scene.joint(c.joint).id]) for c in rig.couplings if c.source is not None}
    moving = np.zeros(scene.nbody, dtype=bool)
    for b in range(1, scene.nbody):  # MuJoCo numbers a body after its parent
        moving[b] = b in roots or moving[scene.body_parentid[b]]
    return moving


class Reach:
    """The points a view must hold (world frame, m): the corners of the moving bodies' drawn geoms' bounding boxes,
    and the muscles' path sites on a moving body or on the body the moving part hangs from."""

    def __init__(self, rig) -> None:
        import mujoco

        scene = rig.scene
        self.rig, self.moving = rig, moving_bodies(rig)
        drawn = (scene.geom_group < DRAWN_GROUPS) & (scene.geom_rgba[:, 3] > 0) & (scene.geom_type != int(mujoco.mjtGeom.mjGEOM_PLANE))
        self.geoms = np.flatnonzero(self.moving[scene.geom_bodyid] & drawn)
        #: each geom's bounding-box corners in its own frame, (geoms, 8, 3)
        self.corners = scene.geom_aabb[self.geoms, None, :3] + _CORNERS[None] * scene.geom_aabb[self.geoms, None, 3:]
        parents = {int(scene.body_parentid[b]) for b in np.flatnonzero(self.moving)} - set(np.flatnonzero(self.moving).tolist())
        sites = {int(scene.wrap_objid[w]) for w in range(scene.nwrap) if scene.wrap_type[w] == int(mujoco.mjtWrap.mjWRAP_SITE)}
        self.sites = np.array(sorted(s for s in sites if self.moving[scene.site_bodyid[s]] or int(scene.site_bodyid[s]) in parents), dtype=int)
        self.bodies = np.flatnonzero(self.moving)

    def points(self, data) -> np.ndarray:
        """The reach (k, 3) of the scene's ``data`` (its kinematics computed): geom corners, then sites; the moving
        bodies' origins where there are neither."""
        frames = data.geom_xmat[self.geoms].reshape(-1, 3, 3)
        corners = data.geom_xpos[self.geoms, None, :] + np.einsum("gij,gkj->gki", frames, self.corners)
        points = np.vstack([corners.reshape(-1, 3), data.site_xpos[self.sites]])
        return points if len(points) else np.array(data.xpos[self.bodies])

    def over(self, skeleton, poses) -> np.ndarray:
        """The reach at each of ``poses`` (rig poses, at most :data:`REACH_POSES` of them, evenly spread), stacked; its
        finite points only (a run that blew up records NaN), the home pose's where none is."""
        poses = np.asarray(poses, dtype=float).reshape(-1, self.rig.nq)
        chosen = poses[np.unique(np.linspace(0, len(poses) - 1, min(len(poses), REACH_POSES)).round().astype(int))]
        points = np.vstack([self.points(skeleton.drawn(p)) for p in chosen])
        finite = points[np.all(np.isfinite(points), axis=1)]
        return finite if len(finite) else self.points(skeleton.drawn(self.rig.home))


@dataclass(frozen=True)
class Camera:
    """What ``--camera`` asks for: a direction (``azimuth``, ``elevation``, deg) and optionally a ``distance`` (m), or the model's camera ``name``."""

    azimuth: float | None = None
    elevation: float | None = None
    distance: float | None = None
    name: str | None = None


def parse_camera(text: str | None) -> Camera | None:
    """``"AZIMUTH,ELEVATION[,DISTANCE]"`` (deg, deg, m) or a camera's name as a :class:`Camera`; None for None."""
    if text is None:
        return None
    text = text.strip()
    usage = f"--camera must be AZIMUTH,ELEVATION[,DISTANCE] (deg, deg, m; elevation -90 to 90, distance > 0) or the name of a camera in the rig, got {text!r}"
    if "," not in text:
        if not text:
            raise ValueError(usage)
        return Camera(name=text)
    try:
        values = [float(v) for v in text.split(",")]
    except ValueError:
        raise ValueError(usage) from None
    if len(values) not in (2, 3) or not all(math.isfinite(v) for v in values) or not -90.0 <= values[1] <= 90.0 or (len(values) == 3 and not values[2] > 0.0):
        raise ValueError(usage)
    return Camera(values[0], values[1], values[2] if len(values) == 3 else None)


@dataclass(frozen=True)
class View:
    """A camera on the scene: MuJoCo's free camera at ``lookat`` (m), ``distance`` (m), ``azimuth`` and ``elevation`` (deg),
    or, with ``camera`` set, the model's camera of that name (``mjCAMERA_FIXED``; the free camera's numbers then
    frame the reach from the model's own direction)."""

    lookat: tuple[float, float, float]
    distance: float
    azimuth: float
    elevation: float
    camera: str | None = None

    def mjv_camera(self, model) -> Any:
        """This view as a ``mujoco.MjvCamera`` on ``model`` (the rig's scene)."""
        import mujoco

        camera = mujoco.MjvCamera()
        if self.camera is not None:
            camera.type = mujoco.mjtCamera.mjCAMERA_FIXED
            camera.fixedcamid = int(model.camera(self.camera).id)
            return camera
        camera.type = mujoco.mjtCamera.mjCAMERA_FREE
        camera.lookat[:] = self.lookat
        camera.distance, camera.azimuth, camera.elevation = self.distance, self.azimuth, self.elevation
        return camera

    @property
    def axes(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The free camera's ``forward``, ``right`` and ``up`` unit vectors (world frame), as MuJoCo computes them."""
        return _axes(self.azimuth, self.elevation)


def _axes(azimuth: float, elevation: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``forward``, ``right``, ``up`` of MuJoCo's free camera at ``azimuth``, ``elevation`` (deg)."""
    a, e = math.radians(azimuth), math.radians(elevation)
    forward = np.array([math.cos(e) * math.cos(a), math.cos(e) * math.sin(a), math.sin(e)])
    up = np.array([-math.sin(e) * math.cos(a), -math.sin(e) * math.sin(a), math.cos(e)])
    return forward, np.cross(forward, up), up


def fit_view(points: np.ndarray, azimuth: float, elevation: float, fovy: float, aspect: float, distance: float | None = None) -> View:
    """The free camera looking along ``azimuth``, ``elevation`` (deg) at the middle of ``points`` (k, 3; m, finite) from the
    least distance (m) at which a perspective of vertical field of view ``fovy`` (deg) and ``aspect`` (width over
    height) holds them all, with :data:`MARGIN`; or from ``distance`` where given."""
    forward, right, up = _axes(azimuth, elevation)
    basis = np.stack([right, up, forward])
    local = points @ basis.T
    middle = (local.min(axis=0) + local.max(axis=0)) / 2.0
    lookat = middle @ basis
    x, y, z = ((local - middle) * MARGIN).T
    tan_y = math.tan(math.radians(fovy) / 2.0)
    # a point (x, y) at depth z beyond the lookat shows where |x| <= (d + z) tan_x and |y| <= (d + z) tan_y
    fitted = float(np.max(np.maximum(np.abs(x) / (tan_y * aspect), np.abs(y) / tan_y) - z))
    return View(tuple(float(v) for v in lookat), distance if distance is not None else max(fitted, 1e-3), float(azimuth), float(elevation))  # type: ignore[arg-type]


def axis_limits(points: np.ndarray, a: int, b: int) -> tuple[tuple[float, float], tuple[float, float]]:
    """Axis limits (m) of a 2D view that hold ``points`` (k, 3; a reach) on the world axes ``a`` (horizontal) and ``b``
    (vertical), equal in span, with :data:`MARGIN`: how matplotlib's drawings frame what moves."""
    low, high = points[:, [a, b]].min(axis=0), points[:, [a, b]].max(axis=0)
    centre, half = (low + high) / 2.0, max(float(np.max(high - low)) / 2.0 * MARGIN, 0.02)
    return (centre[0] - half, centre[0] + half), (centre[1] - half, centre[1] + half)


def check_camera(rig, camera: Camera | None) -> None:
    """Refuse a ``camera`` that names a camera ``rig``'s scene does not have."""
    if camera is None or camera.name is None:
        return
    scene = rig.scene
    names = [scene.camera(c).name for c in range(scene.ncam)]
    if camera.name not in names:
        has = f"its cameras: {', '.join(names)}" if names else "it has none"
        raise ValueError(f"--camera {camera.name!r}: rig '{rig.name}' has no camera of that name ({has}); or give AZIMUTH,ELEVATION[,DISTANCE] (deg, deg, m)")


def frame_view(rig, poses, aspect: float, camera: Camera | None = None) -> View:
    """The view of ``rig``'s moving part over ``poses`` (rig poses: a run's, and its reference's) in an image of
    ``aspect`` (width over height): ``camera``'s direction where given, else the one of :data:`AZIMUTHS` x
    :data:`ELEVATIONS` where the part covers most of the image.

    Raises
    ------
    ValueError
        ``camera`` names a camera the rig's scene does not have.
    """
    from plant.mjskeleton import MuJoCoSkeleton

    check_camera(rig, camera)
    scene = rig.scene
    skeleton, reach = MuJoCoSkeleton(rig), Reach(rig)
    poses = np.asarray(poses, dtype=float).reshape(-1, rig.nq)
    points = reach.over(skeleton, poses)
    fovy = float(scene.vis.global_.fovy)
    if camera is not None and camera.name is not None:  # the free camera's numbers stay those of the model's own direction
        fitted = fit_view(points, float(scene.vis.global_.azimuth), float(scene.vis.global_.elevation), fovy, aspect)
        return View(fitted.lookat, fitted.distance, fitted.azimuth, fitted.elevation, camera.name)
    if camera is not None and camera.azimuth is not None and camera.elevation is not None:
        return fit_view(points, camera.azimuth, camera.elevation, fovy, aspect, camera.distance)
    views = [fit_view(points, a, e, fovy, aspect) for e in ELEVATIONS for a in AZIMUTHS]
    seen = np.zeros((len(views), RAY_GRID[0] * RAY_GRID[1]), dtype=bool)
    hidden = np.zeros_like(seen)
    for k in np.unique(np.linspace(0, len(poses) - 1, min(len(poses), SEARCH_POSES)).round().astype(int)):
        data = skeleton.drawn(poses[k])
        for v, view in enumerate(views):
            shows, behind = _covered(scene, data, view, reach.moving, fovy, aspect)
            seen[v] |= shows
            hidden[v] |= behind
    score = seen.sum(axis=1) - hidden.sum(axis=1)
    near = [v for v in range(len(views)) if score[v] >= TIE * score.max()]
    own = _axes(float(scene.vis.global_.azimuth), float(scene.vis.global_.elevation))[0]
    return views[max(near, key=lambda v: float(views[v].axes[0] @ own))]


def _covered(scene, data, view: View, moving: np.ndarray, fovy: float, aspect: float) -> tuple[np.ndarray, np.ndarray]:
    """Which pixels of a :data:`RAY_GRID` over ``view``'s image show a moving body, and which would but for a
    static geom in front of it (MuJoCo's ray casts from the camera, with and without the static geoms)."""
    import mujoco

    forward, right, up = view.axes
    tan_y = math.tan(math.radians(fovy) / 2.0)
    columns, rows = RAY_GRID
    u, w = np.meshgrid((np.arange(columns) + 0.5) / columns * 2.0 - 1.0, (np.arange(rows) + 0.5) / rows * 2.0 - 1.0)
    rays = (forward + u.reshape(-1, 1) * (tan_y * aspect) * right + w.reshape(-1, 1) * tan_y * up).ravel()
    origin = np.asarray(view.lookat) - view.distance * forward
    groups = np.array([1] * DRAWN_GROUPS + [0] * (6 - DRAWN_GROUPS), dtype=np.uint8)
    n = columns * rows
    hits = []
    for static in (1, 0):
        hit, distance = np.zeros(n, dtype=np.int32), np.zeros(n)
        mujoco.mj_multiRay(scene, data, origin, rays, groups, static, -1, hit, distance, None, n, 1e9)
        hits.append((hit >= 0) & moving[scene.geom_bodyid[np.maximum(hit, 0)]])
    return hits[0], hits[1] & ~hits[0]
