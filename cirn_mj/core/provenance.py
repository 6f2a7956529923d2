"""What a result was made with: the machine, and the versions of the packages that make the numbers.

The simulator is part of the benchmark. The committed scenes were settled by MuJoCo's
physics, the caches were rendered by its renderer and the checkpoints were trained on
those caches, so a different MuJoCo can change the scene bytes and, through them, every
number downstream. The meshes (`scenegen.meshes`) are trimesh's tessellations, whose vertices
are scene bytes too. dm-control is the reference for the MJCF text's form: the project writes
it itself (`scenegen.compose`), and `scenegen.mjcf_model` holds that text byte-identical to
`dm_control.mjcf`'s, which also composes models from parts and gives `cirn_mj.dm_env` its
interface. `pyproject.toml` pins all three to `PINNED`; the canonical scene index records the
MuJoCo and dm-control versions, every cache key the MuJoCo version that made them, and
`simulator_mismatch` turns a mismatch into one sentence naming both versions instead of a diff
at some byte of an MJCF file.
"""

from __future__ import annotations

import os
import platform
from importlib import metadata

# The versions the committed scenes, caches, episodes and checkpoints were made with.
# Keep in step with pyproject.toml (a test checks the two agree).
# dm-control 1.0.52 is the last release that accepts MuJoCo 4.0.1 (1.0.53 needs 4.1.0).
PINNED = {"mujoco": "4.0.1", "trimesh": "5.2.5", "dm-control": "1.0.52"}
# Versions that bear on results without being pinned exactly: recorded beside results.
RESULT_PACKAGES = ("mujoco", "numpy", "numba", "torch")


def installed_version(package: str) -> str | None:
    """The installed distribution's version, or None where it is not installed."""
    try:
        return metadata.version(package)
    except metadata.PackageNotFoundError:
        return None


def mujoco_version() -> str:
    import mujoco

    return str(mujoco.__version__)


def versions() -> dict[str, str | None]:
    """The installed versions of the results-bearing packages."""
    return {name: installed_version(name) for name in RESULT_PACKAGES}


def machine() -> dict:
    """The machine and package versions a result was measured on (saved beside results)."""
    return {"platform": platform.platform(), "cpu_count": os.cpu_count(),
            "processor": platform.processor() or platform.machine(),
            "python": platform.python_version(), **versions()}


def simulator_mismatch(recorded: str | None, what: str) -> str | None:
    """One sentence when `recorded` (the MuJoCo version that made `what`) is not the one
    installed; None when they agree or nothing was recorded."""
    running = mujoco_version()
    if recorded is None or recorded == running:
        return None
    return (f"{what} were made with MuJoCo {recorded} but MuJoCo {running} is installed; "
            f"install the pinned simulator (pip install mujoco=={PINNED['mujoco']}) to "
            f"reproduce them")
