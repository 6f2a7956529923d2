"""The agent protocol, and how an agent is found by name (importable as `cirn_mj.agents`).

An agent is any object with

    reset(task: Task) -> None              # a new episode begins
    act(observation: dict) -> int          # one of the 6 actions (cirn_mj.spec.rules.ACTIONS)

where `observation` is exactly `ObjectNavEnv`'s observation (fixed-size detection arrays
`class_id`, `instance`, `boxes`, `pixels`, `distance`, `count`, and `target`,
`target_name`). Optionally

    act_batch(observations: dict, first: np.ndarray) -> np.ndarray

steps many episodes at once: the same keys stacked along a first axis of B slots (the
detection arrays may be narrower than 48, `count` says how many are real; `target_name` an
array of strings), `first[i]` True where slot i begins a new episode. A run keeps B fixed;
rows of slots without an episode repeat stale observations and their actions are ignored.
The runner calls `reset` only on agents stepped one by one.

A constructor without arguments must work. Keyword arguments the constructor accepts are
filled in: `checkpoint` (a path, when the user gives one or a shipped one exists), `suite`
(the `cirn_mj.tasks.Suite` being run) and `seed` (an int). An agent class with
`privileged = True` gets `task.shortest_path` (actions of a shortest path, ending in Done);
its results are marked privileged. Everyone else gets None there. Under a continuous
motion model (`cirn_mj.robustness.motion`) a privileged agent also gets `task.plan`, a function that
returns the first action of a shortest path from the graph state nearest its true pose now
(Done there when the true view would succeed): the replanning oracle's ceiling.

Names (`load_agent_class`): a registered name (`random`, `oracle`, `ssnet`, `cirn`, `cirn-il`,
the heuristic references `spin` and `approach` of `heuristics.py`, and `frontier`, the mapping
reference that sees pixels, of `frontier.py`: entry points in the group
`cirn_mj.agents`, where third-party packages register theirs the same way), `module:Class`,
or `path/to/file.py:Class`.
"""

from __future__ import annotations

import importlib
import importlib.metadata
import importlib.util
import inspect
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol, runtime_checkable

from cirn_mj.core.errors import CirnError

ENTRY_POINT_GROUP = "cirn_mj.agents"


@dataclass(frozen=True)
class Task:
    """What an agent is told when an episode begins."""

    scene: str
    room_type: str
    target: str
    target_id: int
    max_steps: int
    seed: int = 0  # for stochastic agents: a per-episode seed, so reruns and resumes agree
    shortest_path: tuple[int, ...] | None = None  # privileged agents only
    plan: Callable[[], int] | None = None  # privileged agents under continuous motion only


@runtime_checkable
class Agent(Protocol):
    """What every agent has (see the module docstring); `load_agent_class` checks a class
    against it, so an agent lacking a method fails when it is named, not mid-run."""

    def reset(self, task: Task) -> None: ...

    def act(self, observation: dict) -> int: ...


def _protocol_methods() -> dict[str, str]:
    """The `Agent` protocol's methods, each with how it is called: {"reset": "reset(task)", ...}."""
    methods = {}
    for name, function in vars(Agent).items():
        if inspect.isfunction(function) and not name.startswith("_"):
            params = [p for p in inspect.signature(function).parameters if p != "self"]
            methods[name] = f"{name}({', '.join(params)})"
    return methods


def check_agent_class(cls: type, kind: str) -> None:
    """One sentence naming the first method of the `Agent` protocol that `cls` lacks."""
    methods = _protocol_methods()
    for name, call in methods.items():
        if not callable(getattr(cls, name, None)):
            raise CirnError(f"{kind} ({cls.__name__}) has no {call} method; an agent needs "
                            f"{' and '.join(methods.values())} (see agents/example_agent.py)")


def registered_agents() -> dict[str, importlib.metadata.EntryPoint]:
    return {ep.name: ep for ep in importlib.metadata.entry_points(group=ENTRY_POINT_GROUP)}


def agent_names() -> str:
    """The forms an agent name takes, for help texts: the registered names, then the rest."""
    return f"{', '.join(sorted(registered_agents()))}, module:Class or path/to/file.py:Class"


def load_agent_class(name: str) -> type:
    """The agent class a name refers to (see the module docstring for the forms)."""
    name = str(name)
    if ":" in name:
        where, _, attr = name.rpartition(":")
        module = _import_file(where) if where.endswith(".py") else _import_module(where)
        cls = getattr(module, attr, None)
        if cls is None:
            raise CirnError(f"{where!r} has no attribute {attr!r}")
        kind = f"agent {name!r}"
    else:
        eps = registered_agents()
        if name not in eps:
            raise CirnError(f"unknown agent {name!r}; allowed: {', '.join(sorted(eps))}, "
                            "module:Class or path/to/file.py:Class")
        try:
            cls = eps[name].load()
        except Exception as error:
            raise CirnError(f"agent {name!r} ({eps[name].value}) fails to import: "
                            f"{type(error).__name__}: {error}") from None
        kind = f"registered agent {name!r}"
    if not inspect.isclass(cls):
        raise CirnError(f"{kind} is not a class")
    check_agent_class(cls, kind)
    return cls


def make_agent(name: str, checkpoint: str | Path | None = None, suite=None, seed: int = 0):
    """An agent instance: its class from `name`, given what its constructor accepts."""
    cls = load_agent_class(name)
    params = inspect.signature(cls).parameters
    takes_all = any(p.kind == p.VAR_KEYWORD for p in params.values())
    kwargs = {}
    for key, value in (("checkpoint", checkpoint), ("suite", suite), ("seed", seed)):
        if key in params or takes_all:
            if value is not None:
                kwargs[key] = value
        elif key == "checkpoint" and checkpoint is not None:
            raise CirnError(f"agent {name!r} takes no checkpoint, but --checkpoint {checkpoint} "
                            "was given")
    try:
        return cls(**kwargs)
    except CirnError:
        raise
    except Exception as error:
        raise CirnError(f"agent {name!r} could not be constructed: {type(error).__name__}: "
                        f"{error}") from None


def is_privileged(agent) -> bool:
    return bool(getattr(agent, "privileged", False))


def is_batched(agent) -> bool:
    return callable(getattr(agent, "act_batch", None))


def _import_module(module: str):
    try:
        return importlib.import_module(module)
    except ModuleNotFoundError as error:
        if error.name and module.startswith(error.name):
            raise CirnError(f"agent module {module!r} is not importable (no module named "
                            f"{error.name!r})") from None
        raise CirnError(f"agent module {module!r} fails to import: {error}") from None
    except Exception as error:
        raise CirnError(f"agent module {module!r} fails to import: {type(error).__name__}: "
                        f"{error}") from None


def _import_file(path: str):
    file = Path(path).expanduser()
    if not file.is_file():
        raise CirnError(f"agent file {path!r} does not exist")
    module_name = f"cirn_mj_user_agent_{abs(hash(str(file.resolve())))}"
    if module_name in sys.modules:
        return sys.modules[module_name]
    spec = importlib.util.spec_from_file_location(module_name, file)
    module = importlib.util.module_from_spec(spec)
    sys.modules[module_name] = module
    try:
        spec.loader.exec_module(module)
    except Exception as error:
        del sys.modules[module_name]
        raise CirnError(f"agent file {path!r} fails to import: {type(error).__name__}: "
                        f"{error}") from None
    return module


__all__ = ["Agent", "ENTRY_POINT_GROUP", "Task", "agent_names", "check_agent_class", "is_batched", "is_privileged",
           "load_agent_class", "make_agent", "registered_agents"]
