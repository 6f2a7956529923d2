"""Where cirn-mj's shipped data lies: the one place that looks it up.

In a checkout the data sits in the top-level folders beside `cirn_mj/`; pyproject.toml maps
each folder to a package, and a wheel installs them inside `cirn_mj/`:

| data | package | checkout | wheel install (site-packages) |
|---|---|---|---|
| canonical scenes, their meshes | `cirn_mj.scenes_xml` | `scenes_xml/` | `cirn_mj/scenes_xml/` |
| suite files, episode datasets | `cirn_mj.tasks` | `tasks/` | `cirn_mj/tasks/` |
| checkpoints | `cirn_mj.agents.checkpoints` | `agents/checkpoints/` | `cirn_mj/agents/checkpoints/` |
| the embedding table | `cirn_mj.data` | `cirn_mj/data/` | `cirn_mj/data/` |

Each folder is found where the import system finds its package (`importlib.util.find_spec`,
which imports nothing but the package's parents), so wheel installs, editable installs and a
checkout on `sys.path` all work. One exception needs a fallback: setuptools' editable finder
does not import a data-only package (no `__init__.py`) mapped outside its parent's folder,
which is `cirn_mj.scenes_xml`; there the scenes are the checkout's `scenes_xml/`, beside
`cirn_mj/` (`checkout_root`). `$CIRN_MJ_SCENES` overrides where bare scene names are looked
up. What is built, not shipped (navigation caches, generated scene sets) lies in `cache_dir()`.
"""

from __future__ import annotations

import importlib.util
import os
from pathlib import Path

PACKAGE_DIR = Path(__file__).resolve().parents[1]  # the cirn_mj package itself (this is core/paths.py)


def package_folder(package: str) -> Path | None:
    """The folder the import system finds package `package` in, or None where it finds none."""
    try:
        spec = importlib.util.find_spec(package)
    except ModuleNotFoundError:  # a parent package is missing
        return None
    if spec is None or spec.submodule_search_locations is None:
        return None
    for location in spec.submodule_search_locations:  # a namespace path may hold placeholders
        if Path(location).is_dir():
            return Path(location).resolve()
    return None


def checkout_root() -> Path | None:
    """The source checkout cirn_mj is imported from (an editable install, or the checkout on
    `sys.path`), or None for an installed package."""
    root = PACKAGE_DIR.parent
    if ((root / "pyproject.toml").is_file() and (root / "scenes_xml").is_dir()
            and (root / "agents" / "checkpoints").is_dir()):
        return root
    return None


def _folder(package: str, *in_checkout: str) -> Path:
    """Package `package`'s folder, else the checkout's `in_checkout` folder; where neither is
    found, where the package would lie in an installed cirn_mj (so that errors name it)."""
    found = package_folder(package)
    if found is not None:
        return found
    root = checkout_root()
    if root is not None:
        return root.joinpath(*in_checkout)
    return PACKAGE_DIR.joinpath(*package.split(".")[1:])


def scenes_dir() -> Path:
    """Where bare scene names are looked up: `$CIRN_MJ_SCENES`, else the canonical scenes
    (`cirn_mj/scenes_xml/` in a wheel install, the checkout's `scenes_xml/` otherwise)."""
    env = os.environ.get("CIRN_MJ_SCENES")
    if env:
        return Path(env)
    return _folder("cirn_mj.scenes_xml", "scenes_xml")


def suites_dir() -> Path:
    """The suite files (`<suite>.toml`) and, under `episodes/<suite>/`, their episode datasets."""
    return _folder("cirn_mj.tasks", "tasks")


def checkpoints_dir() -> Path:
    """The shipped checkpoints, `<agent>-<suite>.pt`."""
    return _folder("cirn_mj.agents.checkpoints", "agents", "checkpoints")


def cache_dir() -> Path:
    """Where what cirn-mj builds lies: navigation caches, generated scene sets, training runs
    outside a checkout (`$CIRN_MJ_CACHE`, else `~/.cache/cirn-mj`)."""
    return Path(os.environ.get("CIRN_MJ_CACHE") or Path.home() / ".cache" / "cirn-mj")


def data_dir() -> Path:
    """The package's own data files (the word-embedding table)."""
    return PACKAGE_DIR / "data"
