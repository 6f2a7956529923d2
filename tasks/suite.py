"""Benchmark suites: one small TOML file each in this folder, loaded into a typed `Suite`.

A suite file names a class split of `cirn_mj.spec.taxonomy` (the one source of the class lists),
the room types it trains and tests on, which canonical scene split plays which role, a seed, the committed episode datasets with their sha256, and the paper's
numbers for the same table. Episode lengths are not a suite's to set: they are a rule of the
task (`cirn_mj.spec.rules`). Everything else follows from those:

- *seen* classes (training targets): the split's `train`, per training room type;
- *test-class* group: the split's `test` classes on the test scenes of each test room type
  (for a cross-scene suite all targets of the test room type);
- *train-class* group: the seen classes on the test scenes of the training room types;
- *val*: the seen classes on the val scenes of the training room types (checkpoint
  selection; test scenes are never used in training).
"""

from __future__ import annotations

import hashlib
import tomllib
from dataclasses import dataclass, field, replace
from pathlib import Path

from cirn_mj.core.errors import CirnError, unknown
from cirn_mj.core.paths import suites_dir
from cirn_mj.nav.navgraph import START_RULES
from cirn_mj.scenegen.canonical import canonical_scenes
from cirn_mj.spec.rules import TRAIN_STEPS, eval_steps
from cirn_mj.spec.taxonomy import ROOM_TYPES, ClassSplit, get_split
from cirn_mj.world.scene_sets import CANONICAL, SPLITS, load_scene_set

SUITES_DIR = suites_dir()
GROUPS = ("test_class", "train_class", "val")  # episode datasets of a suite
EVAL_GROUPS = ("test_class", "train_class")  # what `cirn-mj eval` reports
_KEYS = {"name", "title", "table", "split", "train_room_types", "test_room_types", "scenes",
         "seed", "start_rule", "episodes_per_room", "datasets", "test_sets", "paper"}
# Episode lengths are a rule of the task (`cirn_mj.spec.rules`), the same in every suite.
_RULE_KEYS = ("train_steps", "eval_steps")
_REQUIRED = _KEYS - {"paper", "datasets", "test_sets", "title", "table"}


@dataclass(frozen=True)
class Dataset:
    """A committed episode file of one group, and the sha256 its bytes must have."""

    group: str
    path: Path
    sha256: str


@dataclass(frozen=True)
class Suite:
    """One benchmark suite, validated from its TOML file by `load_suite` (see the module
    docstring for what each field means and what follows from it).

    Training and evaluation ask it everything they need: `seen` (the training targets),
    `scenes(role)` and `group_scenes(group)`, `targets(group)`, `episodes(group)` (the
    committed episodes, sha256-checked), `eval_steps` per room type, and `paper` (the paper's
    SR and SPL for the report). `cirn-mj suites` lists them.
    """

    name: str
    title: str
    table: int | None  # the paper's table this suite reproduces
    split: ClassSplit
    train_room_types: tuple[str, ...]
    test_room_types: tuple[str, ...]
    scene_splits: dict[str, str]  # role (train, val, test) -> canonical split name
    seed: int
    start_rule: str
    episodes_per_room: int
    datasets: dict[str, Dataset] = field(repr=False)
    paper: dict = field(repr=False)  # agent -> group -> bucket -> {"SR", "SPL"}
    path: Path | None = field(default=None, repr=False)
    # The test rooms of the evaluation groups: the canonical ones (the suite's own, beside
    # the paper) or another scene set's test split (`for_test_set`), with its own datasets.
    test_set: str = CANONICAL
    test_datasets: dict[str, dict[str, Dataset]] = field(default_factory=dict, repr=False)

    def for_test_set(self, name: str | None) -> Suite:
        """This suite evaluated on scene set `name`'s test rooms (None or "canonical": itself)."""
        if name is None or name == self.test_set:
            return self
        scene_set = load_scene_set(name)
        for room in self.room_types:
            if not scene_set.count("test", room):
                raise CirnError(f"scene set {name!r} has no test rooms of type {room!r}, which "
                                f"suite {self.name!r} evaluates on; choose a set with test rooms "
                                "of every room type")
        return replace(self, test_set=name)

    def datasets_groups(self) -> tuple[str, ...]:
        """The episode groups this suite draws on its test rooms' set: all three on its own
        rooms, the evaluation groups on another test set."""
        return GROUPS if self.test_set == CANONICAL else EVAL_GROUPS

    @property
    def test_episodes_per_room(self) -> int:
        """Episodes per room type and evaluation group on the test rooms."""
        if self.test_set == CANONICAL:
            return self.episodes_per_room
        return load_scene_set(self.test_set).test_episodes_per_room or self.episodes_per_room

    @property
    def train_steps(self) -> int:
        """Training episode length (`rules.TRAIN_STEPS`)."""
        return TRAIN_STEPS

    @property
    def eval_steps(self) -> dict[str, int]:
        """Room type -> evaluation episode length (`rules.eval_steps`)."""
        return {room: eval_steps(room) for room in ROOM_TYPES}

    @property
    def paper_order(self) -> tuple:
        """Sort key: the paper's table, then 18/4 before 14/8 (fewer unseen classes first)."""
        return (self.table or 99, len(self.unseen), self.name)

    # --- classes -----------------------------------------------------------------------------
    @property
    def seen(self) -> dict[str, tuple[str, ...]]:
        """Training targets per training room type."""
        return {r: self.split.train[r] for r in self.train_room_types}

    @property
    def unseen(self) -> tuple[str, ...]:
        """Target classes that are never goals in training (they stay in scenes as context)."""
        return self.split.unseen

    def targets(self, group: str) -> dict[str, tuple[str, ...]]:
        """Target classes per room type of an episode group."""
        if group == "test_class":
            return {r: self.split.test[r] for r in self.test_room_types}
        if group in ("train_class", "val"):
            return self.seen
        raise unknown("episode group", group, GROUPS)

    # --- scenes ------------------------------------------------------------------------------
    def scenes(self, role: str, room_types=None) -> list[str]:
        """Canonical scene names of a role (train, val, test) for the given room types
        (default: the training room types for train and val, every suite room type for test)."""
        if role not in self.scene_splits:
            raise unknown("scene role", role, tuple(self.scene_splits))
        if room_types is None:
            room_types = self.train_room_types if role != "test" else self.room_types
        if role == "test" and self.test_set != CANONICAL:
            return load_scene_set(self.test_set).names("test", room_types)
        split = self.scene_splits[role]
        return [c.name for r in room_types for c in canonical_scenes(split, r)]

    @property
    def room_types(self) -> tuple[str, ...]:
        return tuple(r for r in ROOM_TYPES if r in self.train_room_types or r in self.test_room_types)

    def group_scenes(self, group: str) -> list[str]:
        """The scenes an episode group is drawn on."""
        if group == "test_class":
            return self.scenes("test", self.test_room_types)
        if group == "train_class":
            return self.scenes("test", self.train_room_types)
        if group == "val":
            return self.scenes("val")
        raise unknown("episode group", group, GROUPS)

    def max_steps(self, room_type: str) -> int:
        return self.eval_steps[room_type]

    # --- committed episodes --------------------------------------------------------------------
    def dataset(self, group: str) -> Dataset:
        if group not in GROUPS:
            raise unknown("episode group", group, GROUPS)
        if self.test_set != CANONICAL:
            if group not in EVAL_GROUPS:
                raise CirnError(f"the {group} episodes are drawn on the suite's own rooms, not on "
                                f"test set {self.test_set!r}")
            if group not in self.test_datasets.get(self.test_set, {}):
                raise CirnError(f"suite {self.name!r} has no {group} episodes on test set "
                                f"{self.test_set!r} yet; run `cirn-mj suites make-episodes "
                                f"{self.name} --test-set {self.test_set}`")
            return self.test_datasets[self.test_set][group]
        if group not in self.datasets:
            raise CirnError(f"suite {self.name!r} has no {group} episodes yet; run "
                            f"`cirn-mj suites make-episodes {self.name}`")
        return self.datasets[group]

    def episodes(self, group: str):
        """The group's committed episodes, after checking their sha256 against the suite file."""
        from cirn_mj.nav.episodes import load_episodes

        data = self.dataset(group)
        if not data.path.is_file():
            raise CirnError(f"episode file {str(data.path)!r} of suite {self.name!r} does not exist")
        digest = sha256_of(data.path)
        if digest != data.sha256:
            raise CirnError(f"episode file {str(data.path)!r} has sha256 {digest[:12]}…, but suite "
                            f"{self.name!r} records {data.sha256[:12]}…; restore the file or run "
                            f"`cirn-mj suites make-episodes {self.name}`")
        return load_episodes(data.path)


def sha256_of(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def available_suites(directory: Path | None = None) -> list[str]:
    directory = Path(directory or SUITES_DIR)
    return sorted(p.stem for p in directory.glob("*.toml"))


def load_suite(name_or_path: str | Path, directory: Path | None = None) -> Suite:
    """A suite by name (a file in `tasks/`) or by the path of a suite file."""
    if isinstance(name_or_path, Suite):
        return name_or_path
    path = Path(name_or_path)
    if path.suffix != ".toml":
        path = Path(directory or SUITES_DIR) / f"{name_or_path}.toml"
        if not path.is_file():
            raise unknown("suite", str(name_or_path), available_suites(directory))
    elif not path.is_file():
        raise CirnError(f"suite file {str(path)!r} does not exist")
    try:
        record = tomllib.loads(path.read_text())
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as error:
        raise CirnError(f"suite file {str(path)!r} is not valid TOML ({error})") from None
    return _suite_from_record(record, path)


def _suite_from_record(record: dict, path: Path) -> Suite:
    where = f"suite file {str(path)!r}"
    lengths = [k for k in _RULE_KEYS if k in record]
    if lengths:
        raise CirnError(f"{where}: {lengths[0]!r} is not a suite setting; episode lengths are a "
                        "rule of the task (cirn_mj/spec/rules.py: 30 in training, 100 at evaluation, "
                        "200 in living rooms), so remove it")
    extra = sorted(set(record) - _KEYS)
    if extra:
        raise CirnError(f"{where}: unknown key {extra[0]!r}; allowed: {', '.join(sorted(_KEYS))}")
    missing = sorted(_REQUIRED - set(record))
    if missing:
        raise CirnError(f"{where}: missing key {missing[0]!r}")
    if record["name"] != path.stem:
        raise CirnError(f"{where}: name {record['name']!r} differs from the file name {path.stem!r}")
    try:
        split = get_split(record["split"])
    except CirnError as error:
        raise CirnError(f"{where}: {error}") from None
    train_rooms = _room_types(record["train_room_types"], "train_room_types", where)
    test_rooms = _room_types(record["test_room_types"], "test_room_types", where)
    # The class split is the one source of the class lists; the room types must agree with it.
    if set(train_rooms) != {r for r, cs in split.train.items() if cs}:
        raise CirnError(f"{where}: train_room_types {list(train_rooms)} do not match class split "
                        f"{split.name!r}, which trains in {sorted(split.train)}")
    if set(test_rooms) != {r for r, cs in split.test.items() if cs}:
        raise CirnError(f"{where}: test_room_types {list(test_rooms)} do not match class split "
                        f"{split.name!r}, which tests in {sorted(r for r, c in split.test.items() if c)}")
    scenes = record["scenes"]
    if not isinstance(scenes, dict) or set(scenes) != {"train", "val", "test"}:
        raise CirnError(f"{where}: scenes must map train, val and test to canonical splits")
    for role, sp in scenes.items():
        if sp not in SPLITS:
            raise CirnError(f"{where}: scenes.{role} {sp!r} is not a canonical split; allowed: "
                            f"{', '.join(SPLITS)}")
    if scenes["test"] in (scenes["train"], scenes["val"]):
        raise CirnError(f"{where}: the test scenes must not be the train or val scenes")
    if record["start_rule"] not in START_RULES:
        raise CirnError(f"{where}: {unknown('start rule', record['start_rule'], START_RULES)}")
    datasets = _datasets(record.get("datasets") or {}, GROUPS, "datasets", path)
    test_datasets = {}
    for set_name, entries in (record.get("test_sets") or {}).items():
        if not isinstance(entries, dict):
            raise CirnError(f"{where}: test_sets.{set_name} must be a table of episode groups")
        test_datasets[set_name] = _datasets(entries, EVAL_GROUPS, f"test_sets.{set_name}", path)
    return Suite(
        name=record["name"], title=str(record.get("title", record["name"])),
        table=record.get("table"), split=split, train_room_types=train_rooms,
        test_room_types=test_rooms, scene_splits=dict(scenes),
        seed=_positive(record["seed"], "seed", where, allow_zero=True),
        start_rule=record["start_rule"],
        episodes_per_room=_positive(record["episodes_per_room"], "episodes_per_room", where),
        datasets=datasets, paper=record.get("paper", {}), path=path, test_datasets=test_datasets)


def _datasets(entries: dict, groups, key: str, path: Path) -> dict[str, Dataset]:
    where = f"suite file {str(path)!r}"
    out = {}
    for group, entry in entries.items():
        if group not in groups:
            raise CirnError(f"{where}: {key}: {unknown('episode group', group, groups)}")
        if not isinstance(entry, dict) or set(entry) != {"file", "sha256"}:
            raise CirnError(f"{where}: {key}.{group} must have exactly 'file' and 'sha256'")
        out[group] = Dataset(group, path.parent / entry["file"], str(entry["sha256"]))
    return out


def _room_types(value, key: str, where: str) -> tuple[str, ...]:
    if not isinstance(value, list) or not value:
        raise CirnError(f"{where}: {key} must be a non-empty list of room types")
    for r in value:
        if r not in ROOM_TYPES:
            raise CirnError(f"{where}: {key}: {unknown('room type', r, ROOM_TYPES)}")
    return tuple(value)


def _positive(value, key: str, where: str, allow_zero: bool = False) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < (0 if allow_zero else 1):
        raise CirnError(f"{where}: {key} must be a {'non-negative' if allow_zero else 'positive'} "
                        f"integer, got {value!r}")
    return value


def all_suites() -> list[Suite]:
    """Every registered suite, in the paper's order (Table 1 18/4 and 14/8, then Tables 2-5)."""
    return sorted((load_suite(n) for n in available_suites()), key=lambda s: s.paper_order)


# --- making the committed episode datasets ---------------------------------------------------------

_DATASETS_MARKER = "# Episode datasets, written by `cirn-mj suites make-episodes` (do not edit by hand)."


def make_episodes(suite: Suite, cache_directory=None) -> dict[str, Dataset]:
    """Sample the suite's episode datasets (`episodes_per_room` per room type and group, from
    the suite's seed), write them under `tasks/episodes/<suite>/` and record their sha256 in
    the suite file. Deterministic: the same suite and scenes give the same bytes.

    For a suite on another test set (`suite.for_test_set(name)`), only the evaluation groups
    are drawn, on that set's test rooms (`test_episodes_per_room` per room type and group),
    under `tasks/episodes/<suite>/<set>/`, and recorded in the suite file's `test_sets`."""
    from cirn_mj.nav.episodes import sample_episodes, save_episodes

    if suite.path is None:
        raise CirnError(f"suite {suite.name!r} has no file to record its datasets in")
    own = suite.test_set == CANONICAL
    groups = suite.datasets_groups()
    per_room = suite.test_episodes_per_room if not own else suite.episodes_per_room
    folder = Path("episodes") / suite.name / ("" if own else suite.test_set)
    made = {}
    for group in groups:
        g = GROUPS.index(group)  # the same sampling seed as the suite's own group
        rooms = suite.test_room_types if group == "test_class" else suite.train_room_types
        episodes = []
        for r in rooms:
            scenes = [n for n in suite.group_scenes(group) if n.startswith(f"{r}_")]
            targets = {r: suite.targets(group)[r]}
            episodes += sample_episodes(scenes, per_room, seed=suite.seed * 100 + g * 10
                                        + ROOM_TYPES.index(r), targets=targets,
                                        cache_directory=cache_directory, start_rule=suite.start_rule)
        meta = {"suite": suite.name, "group": group, "seed": suite.seed, "start_rule": suite.start_rule}
        if not own:
            meta["test_set"] = suite.test_set
        path = save_episodes(suite.path.parent / folder / f"{group}.json.gz", episodes, meta=meta)
        made[group] = Dataset(group, path, sha256_of(path))
    datasets = made if own else suite.datasets
    test_datasets = dict(suite.test_datasets)
    if not own:
        test_datasets[suite.test_set] = made
    _write_datasets(suite.path, datasets, test_datasets)
    return made


def _write_datasets(path: Path, datasets: dict, test_datasets: dict) -> None:
    """Rewrite the generated block at the end of a suite file."""
    from cirn_mj.core.files import atomic_write

    def lines(entries: dict) -> list[str]:
        return [f'{group} = {{ file = "{data.path.relative_to(path.parent).as_posix()}", '
                f'sha256 = "{data.sha256}" }}' for group, data in entries.items()]

    text = path.read_text()
    if _DATASETS_MARKER in text:
        text = text[:text.index(_DATASETS_MARKER)]
    block = [_DATASETS_MARKER, "[datasets]", *lines(datasets)]
    for set_name in sorted(test_datasets):
        block += ["", f'[test_sets."{set_name}"]', *lines(test_datasets[set_name])]
    atomic_write(path, (text.rstrip("\n") + "\n\n" + "\n".join(block) + "\n").encode())
