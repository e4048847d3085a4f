"""Where MuJoCo's renderer can draw: an OpenGL context, found once per process.

``mujoco.Renderer`` draws into an offscreen OpenGL context of the kind ``MUJOCO_GL`` names: ``egl``
(a GPU, or Mesa's software rasteriser, without a display), ``osmesa`` (Mesa's software rasteriser:
``apt-get install libosmesa6``) or ``glfw`` (a display). Without ``MUJOCO_GL`` they are tried in that
order, each in a short subprocess (a context that fails can take its process down), and the first
that draws a frame is used; with it, only the one it names (MuJoCo's other names for GLFW's too).
docs/master.md says how to install them.

MuJoCo picks its context class from ``MUJOCO_GL`` when it is first imported, usually long before
anything is drawn; :func:`make_renderer` hands ``mujoco.Renderer`` the class of the context found.
"""

from __future__ import annotations

import functools
import importlib
import os
import platform
import re
import subprocess
import sys
from dataclasses import dataclass
from typing import Any

__all__ = ["BACKENDS", "OpenGL", "OpenGLUnavailable", "find_opengl", "make_renderer", "mujoco_gl_problem"]

#: The contexts tried, in order, where ``MUJOCO_GL`` names none (MuJoCo's own names for them).
BACKENDS: tuple[str, ...] = {"Linux": ("egl", "osmesa", "glfw"), "Darwin": ("cgl", "glfw")}.get(platform.system(), ("glfw",))
#: ``MUJOCO_GL`` values by which MuJoCo turns its rendering off.
DISABLED = ("disable", "disabled", "off", "false", "0")
#: ``MUJOCO_GL`` values MuJoCo reads as its default context, GLFW's.
GLFW_NAMES = ("enable", "enabled", "on", "true", "1", "glx", "wgl")
#: A probe's failure is said in at most this many characters (its last line, without the exception's name).
REASON_LENGTH = 100
#: Seconds a probe may take (a first software context takes about one).
PROBE_TIMEOUT = 60.0
#: Draws one frame of an empty model: exit status 0 where the context works.
_PROBE = "import mujoco\nm = mujoco.MjModel.from_xml_string('<mujoco/>')\nr = mujoco.Renderer(m, 16, 16)\nr.update_scene(mujoco.MjData(m))\nr.render()\nr.close()\n"


class OpenGLUnavailable(RuntimeError):
    """No OpenGL context for MuJoCo's renderer; the message says why, in one line."""


@dataclass(frozen=True)
class OpenGL:
    """The context found: ``backend`` (a ``MUJOCO_GL`` value) or None, and ``reason``: why none was (one line)."""

    backend: str | None
    reason: str = ""


def find_opengl() -> OpenGL:
    """The first context of :data:`BACKENDS` that draws (only ``MUJOCO_GL``'s where it is set); probed once per environment."""
    return _find(os.environ.get("MUJOCO_GL", "").strip().lower(), os.environ.get("PYOPENGL_PLATFORM", ""), os.environ.get("DISPLAY", ""), os.environ.get("WAYLAND_DISPLAY", ""))


@functools.cache
def _find(chosen: str, pyopengl: str, display: str, wayland: str) -> OpenGL:
    """:func:`find_opengl` for one environment (the arguments are what a probe's outcome depends on)."""
    if chosen in DISABLED:
        return OpenGL(None, f"MUJOCO_GL={chosen} turns MuJoCo's rendering off")
    problem = mujoco_gl_problem(chosen)
    if problem:
        return OpenGL(None, problem)
    failures = []
    for backend in ("glfw",) if chosen in GLFW_NAMES else (chosen,) if chosen else BACKENDS:
        failure = _probe(backend)
        if failure is None:
            return OpenGL(backend)
        failures.append(f"{backend}: {failure}")
    return OpenGL(None, "no OpenGL context (" + "; ".join(failures) + ")")


def mujoco_gl_problem(chosen: str | None = None) -> str:
    """Why ``MUJOCO_GL`` (default: the environment's) is a value MuJoCo refuses, so that importing it fails; "" where it is not."""
    chosen = os.environ.get("MUJOCO_GL", "").strip().lower() if chosen is None else chosen
    if chosen in ("", *BACKENDS, *DISABLED, *GLFW_NAMES):
        return ""
    return f"MUJOCO_GL={chosen} is none of {', '.join(BACKENDS)} (or {DISABLED[0]}): unset it, or set one of them"


def _probe(backend: str) -> str | None:
    """None where a frame is drawn in a subprocess with ``MUJOCO_GL=backend``, else the last line it printed."""
    env = {**os.environ, "MUJOCO_GL": backend}
    if backend in ("egl", "osmesa"):
        env["PYOPENGL_PLATFORM"] = backend
    else:
        env.pop("PYOPENGL_PLATFORM", None)
    try:
        done = subprocess.run([sys.executable, "-c", _PROBE], env=env, capture_output=True, text=True, timeout=PROBE_TIMEOUT)
    except subprocess.TimeoutExpired:
        return f"no frame within {PROBE_TIMEOUT:g} s"
    if done.returncode == 0:
        return None
    lines = [line.strip() for line in done.stderr.splitlines() if line.strip()]
    last = re.sub(r"^[\w.]*(Error|Exception): ", "", lines[-1]) if lines else f"exit status {done.returncode}"
    return last if len(last) <= REASON_LENGTH else last[:REASON_LENGTH].rsplit(" ", 1)[0] + " ..."


def make_renderer(model, width: int, height: int) -> Any:
    """A ``mujoco.Renderer`` of ``width`` x ``height`` px on the context :func:`find_opengl` found.

    ``model``'s offscreen buffer (``vis.global_.offwidth``, ``offheight``) must hold the size. Raises
    :class:`OpenGLUnavailable` where no context is found or the one found cannot be made here.
    """
    import mujoco
    from mujoco.rendering.classic import gl_context

    found = find_opengl()
    if found.backend is None:
        raise OpenGLUnavailable(found.reason)
    try:
        context = importlib.import_module(f"mujoco.{found.backend}").GLContext
    except ImportError as error:  # e.g. PYOPENGL_PLATFORM set for another context
        raise OpenGLUnavailable(f"MuJoCo's {found.backend} context cannot be used in this process: {error}") from None
    chosen = getattr(gl_context, "GLContext", None)
    gl_context.GLContext = context
    try:
        return mujoco.Renderer(model, height, width)
    except (RuntimeError, mujoco.FatalError) as error:  # found in a probe, yet not made here
        raise OpenGLUnavailable(f"MuJoCo's {found.backend} context failed in this process: {str(error).strip().splitlines()[0] if str(error).strip() else type(error).__name__}") from None
    finally:
        gl_context.GLContext = chosen
