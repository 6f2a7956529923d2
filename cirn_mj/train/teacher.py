"""The teacher of imitation learning: the optimal action in every (state, target) of the
training rooms, read off the navigation graph's tables that `VectorObjectNavEnv` holds.

The optimal action at a state is the first action of a shortest path to the nearest goal
state of the target (Done where the state is a goal), ties broken by the first action in
`rules.ACTIONS` order: exactly the first action of `NavGraph.shortest_path`, which the
oracle agent follows. From the env's tables it is one gather: the goal distance of the state
and of its five successors (`next_state`), and the first successor one action closer.

The teacher guards the zero-shot protocol. It labels only the rooms a run trains on (the
suite's train split of its training room types, or a scene set's train rooms) and only the
suite's seen classes of each room's type; an env holding any other room, or a request for any
other class, is refused in one sentence before a label exists. So neither unseen classes nor
val or test rooms can reach an imitation batch through it.
"""

from __future__ import annotations

import numpy as np

from cirn_mj.core.errors import CirnError
from cirn_mj.nav.navgraph import UNREACHABLE
from cirn_mj.spec.rules import DONE
from cirn_mj.spec.taxonomy import CLASS_ID, VOCABULARY


def training_rooms(suite, scene_set: str | None = None) -> dict[str, str]:
    """{room name: room type} of the rooms a run on `suite` may train on: its canonical train
    split of the training room types, or scene set `scene_set`'s train rooms of those types."""
    if scene_set:
        from cirn_mj.world.scene_sets import load_scene_set

        rooms = load_scene_set(scene_set)
        return {name: room for room in suite.train_room_types for name in rooms.names("train", [room])}
    return {name: room for room in suite.train_room_types for name in suite.scenes("train", [room])}


class GraphTeacher:
    """Optimal actions on the episodes of `env` (a `VectorObjectNavEnv` on training rooms of
    `suite`); see the module docstring. `scene_set`: the run's scene set, whose train rooms
    are then the training rooms."""

    def __init__(self, env, suite, scene_set: str | None = None):
        self.env, self.suite = env, suite
        rooms = training_rooms(suite, scene_set)
        outside = [name for name in env.scenes if name not in rooms]
        if outside:
            raise CirnError(f"room {outside[0]!r} is not a training room of suite {suite.name!r}"
                            f"{f' on scene set {scene_set!r}' if scene_set else ''}, so the teacher "
                            "may not label it (the zero-shot protocol keeps val and test rooms out of training)")
        # allowed[k, t]: target t (an index into env.target_classes) is a seen class of scene
        # k's room type; only these pairs get labels.
        seen = {room: {CLASS_ID[c] for c in classes} for room, classes in suite.seen.items()}
        self.allowed = np.array([[c in seen.get(rooms[name], ()) for c in env.target_classes]
                                 for name in env.scenes], dtype=bool)
        self._check_classes(env.target_classes)

    def _check_classes(self, class_ids) -> None:
        unseen = [VOCABULARY[c] for c in class_ids if not any(
            c in {CLASS_ID[x] for x in classes} for classes in self.suite.seen.values())]
        if unseen:
            raise CirnError(f"class {unseen[0]!r} is not a seen class of suite {self.suite.name!r}, "
                            "so the teacher may not label it (unseen classes are never goals in training)")

    def actions(self, state, scene, target) -> np.ndarray:
        """(N,) int64 optimal actions at global states `state` of scenes `scene` for targets
        `target` (indices into `env.target_classes`, as `env.target` holds them)."""
        state, scene, target = (np.asarray(x, dtype=np.int64).reshape(-1) for x in (state, scene, target))
        bad = ~self.allowed[scene, target]
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            name = VOCABULARY[self.env.target_classes[target[i]]]
            raise CirnError(f"class {name!r} is not a seen class of room {self.env.scenes[scene[i]]!r} "
                            f"in suite {self.suite.name!r}, so the teacher may not label it")
        # The env's own lookup of goal distances (`_lookup`, which `distance_to_goal` reads):
        # the state's and each successor's, in one gather.
        dist, _ = self.env._lookup(state, scene, target)
        nxt = self.env.next_state[state]  # (N, 5)
        d_next, _ = self.env._lookup(nxt.reshape(-1), np.repeat(scene, nxt.shape[1]),
                                     np.repeat(target, nxt.shape[1]))
        closer = d_next.reshape(nxt.shape).astype(np.int64) == dist[:, None].astype(np.int64) - 1
        if ((dist != 0) & ~closer.any(axis=1)).any():
            raise CirnError("the teacher was asked about a state from which no goal can be reached")
        # argmax finds the first True: the tie-break of `NavGraph.shortest_path`.
        return np.where(dist == 0, DONE, closer.argmax(axis=1)).astype(np.int64)

    def act(self, slots=None) -> np.ndarray:
        """The optimal action of every slot of the env (or of `slots`) in its current state."""
        env = self.env
        slots = np.arange(env.num_envs) if slots is None else np.asarray(slots, dtype=np.int64)
        return self.actions(env.state[slots], env.scene[slots], env.target[slots])

    def scene_actions(self, k: int, class_id: int) -> np.ndarray:
        """(states of scene k,) the optimal action at each of the scene's own states for class
        `class_id`, or -1 where no goal can be reached."""
        env = self.env
        if int(class_id) not in env.target_classes:
            self._check_classes([int(class_id)])
            raise CirnError(f"class {VOCABULARY[int(class_id)]!r} is not a target of this env")
        a, b = int(env.state_offsets[k]), int(env.state_offsets[k + 1])
        states = np.arange(a, b)
        target = np.full(b - a, env.target_classes.index(int(class_id)))
        scene = np.full(b - a, int(k))
        if not self.allowed[k, target[0]]:
            self.actions(states[:1], scene[:1], target[:1])  # refuses it, in one sentence
        dist, _ = env._lookup(states, scene, target)
        out = np.full(b - a, -1, dtype=np.int64)
        ok = dist != UNREACHABLE
        out[ok] = self.actions(states[ok], scene[ok], target[ok])
        return out
