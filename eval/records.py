"""Reading episode records: the `episodes.jsonl` that `cirn-mj eval` writes, one JSON per line.

A record (`EpisodeRecord`, the one type for an episode's outcome: the runner makes them,
`cirn-mj eval` writes them with `to_json`, the viewer reads them back) holds the scene, room type, target,
start pose, L, the actions, the scene-local state ids (start first, one more per action),
success, P, SPL, how the episode ended and the distance to the goal at the end; and, for
Habitat's reading of SPL, the start's geodesic distance to the goal and the metres walked
(`geodesic_m`, `path_m`), and under a continuous motion model the true poses (`poses`,
one per state; the states are then the graph states nearest to them). The suite and
agent come from `run.json` beside the file (or, without one, from the folder names
`<suite>/<agent>/`), so that records of several runs can be told apart in the viewer.

This module is the one reader and writer of records: `cirn-mj eval` appends them with
`append_rows` and resumes from `read_rows`; `cirn-mj view`, `cirn-mj video` and the live mode
(which gets the runner's records directly) read them with `load_records`.
"""

from __future__ import annotations

import json
from collections import Counter
from dataclasses import dataclass, fields
from pathlib import Path

from cirn_mj.core.errors import CirnError
from cirn_mj.eval.metrics import episode_spl

RECORDS_FILE = "episodes.jsonl"
RUN_FILE = "run.json"
REQUIRED = ("id", "scene", "room_type", "target", "start", "L", "actions", "states", "success",
            "P", "spl", "end")
ENDS = ("success", "done", "max_steps", "invalid_action", "agent_error")
RUNNING = "running"  # the `end` of an episode still being played (the live viewer shows them)


def end_label(terminated: bool, success: bool) -> str:
    """The `end` of an episode the env ended: "success" or "done" (a failed Done) when it
    terminated, "max_steps" when it was truncated."""
    return ("success" if success else "done") if terminated else "max_steps"

# Which run a record belongs to, and what its agent observed and how it moved: from run.json,
# not written per line.
_RUN_FIELDS = ("suite", "agent", "perception", "motion")
_OPTIONAL_FIELDS = ("geodesic_m", "path_m", "poses", "objects")  # left out of a line when None


def _float_or_none(value) -> float | None:
    return None if value is None else float(value)


def _object_track(objects) -> dict | None:
    """Pushed objects' tracks with float entries (None: the run moved none)."""
    if not objects:
        return None
    return {str(body): tuple(tuple(float(v) for v in e) for e in track) for body, track in objects.items()}


@dataclass(frozen=True)
class EpisodeRecord:
    """One episode: what was asked (scene, target, start, L), what the agent did (actions,
    the states they led to), how it ended (success, P, SPL, end, error, the distance to the
    goal left) and the run (suite, agent) it belongs to. `finished` makes one from an
    episode's actions and states; `to_json` / `from_json` are a line of `episodes.jsonl`."""

    id: str
    scene: str
    room_type: str
    target: str
    start: tuple[float, float, float, float]  # x, y, heading degrees, horizon degrees
    L: int
    actions: tuple[int, ...]
    states: tuple[int, ...]  # scene-local state ids, start first: len(actions) + 1
    success: bool
    P: int
    spl: float
    end: str  # one of ENDS, or RUNNING
    error: str | None = None
    distance_to_goal: int = -1
    suite: str = ""
    agent: str = ""
    geodesic_m: float | None = None  # metres from the start's cell to the nearest goal cell
    path_m: float | None = None  # metres walked
    poses: tuple[tuple[float, float, float, float], ...] | None = None  # continuous motion only
    # Physics motion: body -> ([step, x, y, z, qw, qx, qy, qz], ...), an entry at the start and
    # one whenever the body moved (pushed objects); a step's pose is its latest entry's.
    objects: dict | None = None
    perception: str = "gt"  # the run's perception model (`cirn_mj.robustness.perception`)
    motion: str = "grid"  # the run's motion model (`cirn_mj.robustness.motion`)

    @property
    def key(self) -> str:
        """Unique across runs: ids repeat from one suite or agent to the next."""
        return f"{self.suite}/{self.agent}/{self.id}"

    @property
    def steps(self) -> int:
        """The last step index: step k shows the view after k actions (0 = the start)."""
        return len(self.states) - 1

    @classmethod
    def finished(cls, id: str, scene: str, room_type: str, target: str, start, L: int, actions,
                 states, end: str, success: bool, distance_to_goal: int,
                 error: str | None = None, geodesic_m: float | None = None,
                 path_m: float | None = None, poses=None, objects=None,
                 perception: str = "gt", motion: str = "grid") -> EpisodeRecord:
        """The record of an episode that ended (`end` one of ENDS, or RUNNING for a snapshot of
        one still going, which has not succeeded yet); P and SPL follow from the actions.
        `perception` and `motion`: the models it ran under (their names, as run.json has them)."""
        success = bool(success) and end != RUNNING
        P = len(actions)
        return cls(id=id, scene=scene, room_type=room_type, target=target,
                   start=tuple(float(v) for v in start), L=int(L), actions=tuple(int(a) for a in actions),
                   states=tuple(int(s) for s in states), success=success, P=P,
                   spl=episode_spl(success, int(L), P), end=end, error=error,
                   distance_to_goal=int(distance_to_goal),
                   geodesic_m=None if geodesic_m is None else round(float(geodesic_m), 4),
                   path_m=None if path_m is None else round(float(path_m), 4),
                   # Poses at full precision: the viewer renders the views again from them.
                   poses=None if poses is None else tuple(tuple(float(v) for v in p) for p in poses),
                   objects=_object_track(objects), perception=str(perception), motion=str(motion))

    def to_json(self) -> dict:
        """The record as one line of `episodes.jsonl` holds it (without the run's names)."""
        out = {}
        for f in fields(self):
            if f.name not in _RUN_FIELDS:
                value = getattr(self, f.name)
                if value is None and f.name in _OPTIONAL_FIELDS:
                    continue
                if f.name == "poses":
                    value = [list(p) for p in value]
                elif f.name == "objects":
                    value = {body: [list(e) for e in track] for body, track in value.items()}
                out[f.name] = list(value) if isinstance(value, tuple) else value
        return out

    @classmethod
    def from_json(cls, data: dict, suite: str = "", agent: str = "", where: str = "record",
                  perception: str = "gt", motion: str = "grid") -> EpisodeRecord:
        if not isinstance(data, dict):
            raise CirnError(f"{where} is a JSON {type(data).__name__}, not an episode record object")
        missing = [k for k in REQUIRED if k not in data]
        if missing:
            raise CirnError(f"{where} has no {', '.join(map(repr, missing))}; an episode record "
                            f"needs {', '.join(REQUIRED)}")
        try:
            record = cls(id=str(data["id"]), scene=str(data["scene"]), room_type=str(data["room_type"]),
                         target=str(data["target"]), start=tuple(float(v) for v in data["start"]),
                         L=int(data["L"]), actions=tuple(int(a) for a in data["actions"]),
                         states=tuple(int(s) for s in data["states"]), success=bool(data["success"]),
                         P=int(data["P"]), spl=float(data["spl"]), end=str(data["end"]),
                         error=data.get("error"), distance_to_goal=int(data.get("distance_to_goal", -1)),
                         suite=suite, agent=agent, perception=perception, motion=motion,
                         geodesic_m=_float_or_none(data.get("geodesic_m")),
                         path_m=_float_or_none(data.get("path_m")),
                         poses=None if data.get("poses") is None else
                         tuple(tuple(float(v) for v in p) for p in data["poses"]),
                         objects=_object_track(data.get("objects")))
        except (TypeError, ValueError) as error:
            raise CirnError(f"{where} has a malformed value ({error})") from None
        if record.poses is not None and len(record.poses) != len(record.states):
            raise CirnError(f"{where} has {len(record.poses)} poses for {len(record.states)} states; "
                            "expected one pose per state")
        if len(record.start) != 4 or len(record.states) != len(record.actions) + 1:
            raise CirnError(f"{where} has {len(record.states)} states for {len(record.actions)} actions "
                            f"and a start of {len(record.start)} numbers; expected one state more than "
                            "actions and a start x, y, heading, horizon")
        return record


def record_files(path: str | Path) -> list[Path]:
    """The `episodes.jsonl` files that PATH names: the file itself, a results folder
    `DIR/<suite>/<agent>/`, or a folder above such folders (every run found under it)."""
    path = Path(path)
    if not path.exists():
        raise CirnError(f"results folder {str(path)!r} does not exist; give a folder written by "
                        f"`cirn-mj eval --out DIR` (DIR/<suite>/<agent>/) or its {RECORDS_FILE}")
    if path.is_file():
        return [path]
    if (path / RECORDS_FILE).is_file():
        return [path / RECORDS_FILE]
    found = sorted(path.glob(f"*/{RECORDS_FILE}")) + sorted(path.glob(f"*/*/{RECORDS_FILE}"))
    if not found:
        raise CirnError(f"no {RECORDS_FILE} in {str(path)!r} or its <suite>/<agent>/ folders; "
                        "run `cirn-mj eval --out DIR` first")
    return found


def _run_names(file: Path) -> tuple[str, str]:
    """(suite, agent) of a records file: its run.json, else its folders' names."""
    run = file.parent / RUN_FILE
    if run.is_file():
        try:
            meta = json.loads(run.read_text())
            return str(meta.get("suite") or file.parent.parent.name), str(meta.get("agent") or file.parent.name)
        except (OSError, json.JSONDecodeError, AttributeError):
            pass  # a damaged run.json still leaves the folder names, which say the same
    return file.parent.parent.name, file.parent.name


def _run_models(file: Path) -> tuple[str, str]:
    """(perception, motion) of a records file's run, from its run.json (default gt, grid)."""
    try:
        meta = json.loads((file.parent / RUN_FILE).read_text())
        return str(meta.get("perception") or "gt"), str(meta.get("motion") or "grid")
    except (OSError, json.JSONDecodeError, AttributeError):
        return "gt", "grid"


def append_rows(sink, rows: list[dict]) -> None:
    """Append records to an open binary file, one JSON per line, and flush them to the OS,
    so that a run killed at any moment (Ctrl-C, SIGKILL) loses none that finished. (No
    fsync per episode: the OS keeps what a killed process wrote; only a power cut would
    lose the last lines, and the resume reader drops a torn one.)"""
    sink.write(b"".join(json.dumps(r).encode() + b"\n" for r in rows))
    sink.flush()


def read_rows(file: str | Path, cut_torn: bool = False) -> list[dict]:
    """The JSON rows of a records file. A torn last line (a run killed mid-write) is left
    out, and with `cut_torn` cut from the file, so that appending can go on after it; a bad
    line elsewhere is an error naming it."""
    file = Path(file)
    if not file.is_file():
        return []
    data = file.read_bytes()
    lines = data.splitlines(keepends=True)
    rows, good = [], 0
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            good += len(line)
            continue
        try:
            rows.append(json.loads(line))
        except (json.JSONDecodeError, UnicodeDecodeError):
            if number == len(lines) and not line.endswith(b"\n"):
                break  # torn
            raise CirnError(f"line {number} of {str(file)!r} is not JSON; expected one episode "
                            "record per line as `cirn-mj eval` writes them") from None
        good += len(line)
    if cut_torn and good != len(data):
        with open(file, "r+b") as f:
            f.truncate(good)
    elif cut_torn and data and not data.endswith(b"\n"):
        with open(file, "ab") as f:  # a whole last line without its newline: complete it
            f.write(b"\n")
    return rows


def read_records(file: str | Path, run: tuple[str, str] | None = None) -> list[EpisodeRecord]:
    """The records of one `episodes.jsonl`, of the run (suite, agent) `run` (default: what
    `run.json` or the folders say). A torn last line (a run killed mid-write, which
    `cirn-mj eval` resumes from) is left out; a bad line elsewhere is an error."""
    file = Path(file)
    suite, agent = run or _run_names(file)
    perception, motion = _run_models(file)
    try:
        rows = read_rows(file)
    except OSError as error:
        raise CirnError(f"cannot read episode records {str(file)!r}: {error.strerror}") from None
    return [EpisodeRecord.from_json(row, suite, agent, where=f"line {number} of {str(file)!r}",
                                    perception=perception, motion=motion)
            for number, row in enumerate(rows, start=1)]


def load_records(path: str | Path) -> list[EpisodeRecord]:
    """Every record under PATH (see `record_files`), in file then line order. Two folders
    of the same suite and agent (two seeds, say) keep apart: the agent's name gets its
    folder in brackets."""
    files = record_files(path)
    runs = [_run_names(f) for f in files]
    counts = Counter(runs)
    records = []
    for file, (suite, agent) in zip(files, runs):
        if counts[(suite, agent)] > 1:
            agent = f"{agent} ({file.parent.relative_to(path) if file.is_relative_to(path) else file.parent})"
        records.extend(read_records(file, (suite, agent)))
    if not records:
        raise CirnError(f"{str(path)!r} holds no episode records yet")
    return records


def find_episode(records: list[EpisodeRecord], episode: str) -> EpisodeRecord:
    """The record whose id (or `suite/agent/id` key) is `episode`; the first run's when
    the same id is in several runs."""
    for record in records:
        if episode in (record.id, record.key):
            return record
    runs = len({(r.suite, r.agent) for r in records})
    sample = ", ".join(r.id for r in records[:3])
    raise CirnError(f"no episode {episode!r} among the {len(records)} episodes of "
                    f"{runs} run{'s' if runs != 1 else ''} here; ids look like {sample}")
