"""Choosing the off-screen OpenGL backend: EGL first, then OSMesa.

MuJoCo reads `MUJOCO_GL` when it is first imported, so the choice is made by loading the
shared libraries (cheap, no context) before that import; `make_context` then creates the
context and, where it fails, says which Debian packages provide a working backend.
"""

from __future__ import annotations

import ctypes
import importlib
import os
import threading
from collections.abc import Callable

from cirn_mj.core.errors import CirnError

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


# --- contexts kept for the next renderer, and the calls made once a view ---------------------

# Idle contexts by (thread, width, height): a context stays current in the thread that used
# it, so only that thread may take it again. A few per thread and size are plenty: renderers
# come and go one room after another.
_IDLE: dict[tuple[int, int, int], list] = {}
_IDLE_PER_KEY = 2


def acquire_context(width: int, height: int):
    """A current off-screen GL context of at least `width` x `height`: one this thread gave
    back (`release_context`), or a new one.

    llvmpipe compiles the shaders a context draws with for that context: `MjrContext` took
    89 ms in a fresh context against 1.2 in a used one (kitchen_test_00, 2026-12-18), and
    the first views after it are slower too. MuJoCo sets the GL state it draws with on every render, and a
    renderer frees its own buffers before it gives the context back (the caches are the
    same, as `compare_generation` checks)."""
    idle = _IDLE.get((threading.get_ident(), width, height))
    if idle:
        context = idle.pop()
        context.make_current()
        return context
    return make_context(width, height)


def release_context(context, width: int, height: int) -> None:
    """Give back a context from `acquire_context` (its renderer's GL objects freed)."""
    idle = _IDLE.setdefault((threading.get_ident(), width, height), [])
    if len(idle) < _IDLE_PER_KEY:
        idle.append(context)
    else:
        context.free()


def _egl():
    library = ctypes.CDLL("libEGL.so.1")
    library.eglGetCurrentContext.restype = ctypes.c_void_p
    library.eglGetProcAddress.restype = ctypes.c_void_p
    library.eglGetProcAddress.argtypes = [ctypes.c_char_p]
    return library


def current_switch(context) -> Callable[[], None]:
    """`context.make_current`, skipped while `context` is already current in the calling
    thread (EGL; with other backends it switches every time). A renderer makes its context
    current before every view, in case another one drew in between; the check is one
    plain C call where the switch goes through PyOpenGL's wrappers."""
    handle = getattr(context, "_context", None)  # mujoco.egl.GLContext's EGLContext
    if os.environ.get("MUJOCO_GL", "egl").lower() != "egl" or handle is None:
        return context.make_current
    mine = ctypes.cast(handle, ctypes.c_void_p).value
    current = _egl().eglGetCurrentContext

    def make_current() -> None:
        if current() != mine:
            context.make_current()

    return make_current


def gl_function(name: str, *argtypes):
    """The GL entry point `name` (returning nothing) as a plain ctypes function, without
    PyOpenGL's argument conversion and `glGetError` after every call; None where the
    backend does not hand out entry points this way (EGL does)."""
    if os.environ.get("MUJOCO_GL", "egl").lower() != "egl":
        return None
    try:
        address = _egl().eglGetProcAddress(name.encode())
    except (OSError, AttributeError):
        return None
    return ctypes.CFUNCTYPE(None, *argtypes)(address) if address else None
