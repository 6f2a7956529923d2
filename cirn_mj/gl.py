"""Choosing the off-screen OpenGL backend: EGL first, then OSMesa.

MuJoCo reads `MUJOCO_GL` when it is first imported, so the choice is made by loading the
shared libraries (cheap, no context) before that import; `make_context` then creates the
context and, where it fails, says which Debian packages provide a working backend.
"""

from __future__ import annotations

import ctypes
import importlib
import os

from cirn_mj.errors import CirnError

_LIBRARIES = {"egl": ("libEGL.so.1", "libEGL.so"), "osmesa": ("libOSMesa.so.8", "libOSMesa.so")}
_INSTALL_HINT = ("install Debian's libegl1 and libgl1-mesa-dri (EGL, preferred) or libosmesa6 "
                 "(then set MUJOCO_GL=osmesa)")


def _loads(names) -> bool:
    for name in names:
        try:
            ctypes.CDLL(name)
            return True
        except OSError:
            continue
    return False


def limit_rasteriser_threads() -> None:
    """Let Mesa's software rasteriser (llvmpipe) rasterise in the calling thread unless told
    otherwise (`LP_NUM_THREADS=0`: no rasteriser threads at all).

    Every view is read back right after it is drawn, so a rasteriser thread never overlaps
    with anything: the caller only waits for it, and pays the hand-over. Measured on the
    2-core machines this benchmark targets (2026-12-16, jobs paused): `cirn-mj bench render`
    994 views/s with 0 against 770 with 1 thread in one run (1 thread had beaten 2: 0.82
    against 0.74 of the raster limit); a room caches in 1.74 s against 2.13 on one worker
    (`bench scenes`), byte-identical. Parallel processes (cache building, evaluation) get one
    core each without oversubscribing them.
    Hardware GL ignores it.
    """
    os.environ.setdefault("LP_NUM_THREADS", "0")


def select_backend() -> str:
    """The backend to use: `MUJOCO_GL` when set, else the first of EGL, OSMesa that loads."""
    chosen = os.environ.get("MUJOCO_GL")
    if chosen:
        return chosen
    for backend, names in _LIBRARIES.items():
        if _loads(names):
            if backend == "osmesa":
                os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")
            return backend
    return "egl"  # fails in make_context with the install hint


def make_context(width: int, height: int):
    """A current off-screen GL context of at least `width` x `height`."""
    backend = os.environ.get("MUJOCO_GL", "egl").lower()
    if backend not in ("egl", "osmesa", "glfw"):
        raise CirnError(f"unsupported MUJOCO_GL={backend!r}; allowed: egl, osmesa, glfw")
    try:
        module = importlib.import_module(f"mujoco.{backend}" if backend != "glfw" else "mujoco.glfw")
        context = module.GLContext(width, height)
        context.make_current()
    except Exception as error:  # the GL stacks raise many types; all mean "no context"
        raise CirnError(f"cannot create an off-screen OpenGL context with MUJOCO_GL={backend!r} "
                        f"({error}); {_INSTALL_HINT}") from error
    return context
