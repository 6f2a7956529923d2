"""`cirn-mj build-cache`, `episodes` and `suites`: the navigation caches, and the episodes drawn
on them (samples, their statistics, and the suites' committed datasets)."""

from __future__ import annotations

import json
from pathlib import Path

from cirn_mj.core.errors import CirnError


def add_commands(sub) -> None:
    """Register build-cache, episodes and suites on the `cirn-mj` subparsers `sub`."""
    k = sub.add_parser("build-cache", help="build the navigation caches (graph, detections, visibility)")
    k.add_argument("scenes", nargs="*", help="scene names (default: all canonical scenes)")
    k.add_argument("--split", default=None, help="only this split of the canonical scenes")
    k.add_argument("--workers", type=int, default=None, help="processes (default: all cores)")
    k.set_defaults(run=_cmd_build_cache)

    e = sub.add_parser("episodes", help="sample episodes, or print their calibration statistics")
    e.add_argument("action", help="sample, stats or show")
    e.add_argument("--split", default="test")
    e.add_argument("--room-type", nargs="+", help="room types (default: all)")
    e.add_argument("--scenes", nargs="+", help="scenes to sample from (default: the split's)")
    e.add_argument("--count", type=int, default=1000, help="episodes (per room type for stats)")
    e.add_argument("--seed", type=int, default=0)
    e.add_argument("--out", help="output .json.gz (sample)")
    e.add_argument("--file", help="episode file (show)")
    e.add_argument("--json", action="store_true")
    e.add_argument("--start-rule", default="paper", help="paper (default: the target may be in view "
                   "at the start) or not-visible")
    e.set_defaults(run=_cmd_episodes)

    s = sub.add_parser("suites", help="list the benchmark suites, or (re)make their episode datasets")
    s.add_argument("action", nargs="?", default="list", help="list (default) or make-episodes")
    s.add_argument("names", nargs="*", help="suites (default: all)")
    s.add_argument("--test-set", help="make-episodes: draw the evaluation groups on this scene set's "
                   "test rooms (see `cirn-mj scene-sets`)")
    s.set_defaults(run=_cmd_suites)


def _cmd_build_cache(args) -> None:
    from cirn_mj.core.paths import cache_dir
    from cirn_mj.scenegen import canonical_scenes
    from cirn_mj.scenegen.prepare import prepare_scenes

    scenes = args.scenes or [c.name for c in canonical_scenes(args.split)]
    results = prepare_scenes(scenes, workers=args.workers)
    built = [r for r in results if r[2] >= 0]
    print(f"{len(built)} caches built, {len(results) - len(built)} already up to date, in {cache_dir()}")


# --- episodes ------------------------------------------------------------------------------------

def _episodes_sample(args, rooms: list[str]) -> None:
    from cirn_mj.nav.episodes import sample_episodes, save_episodes
    from cirn_mj.scenegen import canonical_scenes

    scenes = args.scenes or [c.name for r in rooms for c in canonical_scenes(args.split, r)]
    episodes = sample_episodes(scenes, args.count, args.seed, start_rule=args.start_rule)
    out = Path(args.out or f"episodes_{args.split}_seed{args.seed}.json.gz")
    save_episodes(out, episodes, meta={"seed": args.seed, "scenes": scenes, "start_rule": args.start_rule})
    print(f"wrote {len(episodes)} episodes to {out}")


def _episodes_show(args, rooms: list[str]) -> None:
    from cirn_mj.nav.episodes import load_episodes

    if not args.file:
        raise CirnError("episodes show needs --file PATH")
    for e in load_episodes(args.file)[: args.count]:
        print(f"{e.scene:24} {e.target:14} start={e.start} L={e.optimal_length}")


def _room_stats(args, room: str) -> dict:
    """Calibration of one room type's episodes: lengths, and how often random succeeds."""
    import numpy as np

    from cirn_mj.eval.calibration import random_policy_success
    from cirn_mj.nav.episodes import length_histogram, sample_episodes
    from cirn_mj.scenegen import canonical_scenes

    scenes = [c.name for c in canonical_scenes(args.split, room)]
    episodes = sample_episodes(scenes, args.count, args.seed, start_rule=args.start_rule)
    success = random_policy_success(episodes, seed=args.seed)
    lengths = np.array([e.optimal_length for e in episodes])
    long = lengths >= 5
    return {"episodes": len(episodes), "L_histogram": length_histogram(episodes),
            "share_L=1": round(float((lengths == 1).mean()), 3),
            "share_L>=5": round(float(long.mean()), 3),
            "random_SR_L>=1": round(float(success.mean()), 3),
            "random_SR_L>=5": round(float(success[long].mean()) if long.any() else 0.0, 3)}


def _episodes_stats(args, rooms: list[str]) -> None:
    report = {room: _room_stats(args, room) for room in rooms}
    if args.json:
        print(json.dumps(report))
        return
    for room, r in report.items():
        print(f"{room}: {r['episodes']} episodes, L=1: {r['share_L=1']:.0%}, L>=5: {r['share_L>=5']:.0%}, random SR "
              f"{r['random_SR_L>=1']:.1%} (L>=1) {r['random_SR_L>=5']:.1%} (L>=5)")
        print("   L histogram: " + ", ".join(f"{k}: {v}" for k, v in r["L_histogram"].items()))


EPISODE_ACTIONS = {"sample": _episodes_sample, "stats": _episodes_stats, "show": _episodes_show}


def _cmd_episodes(args) -> None:
    from cirn_mj.spec.taxonomy import ROOM_TYPES, check_room_type

    rooms = [check_room_type(r) for r in args.room_type] if args.room_type else list(ROOM_TYPES)
    if args.action not in EPISODE_ACTIONS:
        raise CirnError(f"unknown episodes action {args.action!r}; allowed: {', '.join(EPISODE_ACTIONS)}")
    EPISODE_ACTIONS[args.action](args, rooms)


# --- suites --------------------------------------------------------------------------------------

def _suites_make_episodes(suites) -> None:
    from cirn_mj.scenegen.prepare import prepare_scenes
    from cirn_mj.tasks.suite import make_episodes

    for suite in suites:
        # A test set's rooms are generated and cached on first use, in parallel, with a bar.
        prepare_scenes(sorted({n for g in suite.datasets_groups() for n in suite.group_scenes(g)}))
        datasets = make_episodes(suite)
        print(f"{suite.name}: " + ", ".join(f"{g} {d.path.name} ({d.sha256[:12]})"
                                             for g, d in datasets.items()))


def _suites_list(suites) -> None:
    from cirn_mj.tasks import GROUPS

    print(f"{'suite':28} {'table':>5} {'train rooms':>11} {'seen':>4} {'test classes':>12} "
          f"{'train/val/test scenes':>21}  episodes (test class / train class / val)")
    for s in suites:
        n_eps = [str(len(s.episodes(g))) if g in s.datasets else "-" for g in GROUPS]
        scenes = f"{len(s.scenes('train'))}/{len(s.scenes('val'))}/{len(s.group_scenes('test_class'))}"
        print(f"{s.name:28} {s.table or '':>5} {len(s.train_room_types):>11} "
              f"{sum(len(c) for c in s.seen.values()):>4} "
              f"{sum(len(c) for c in s.targets('test_class').values()):>12} {scenes:>21}  "
              + " / ".join(n_eps))


SUITE_ACTIONS = {"list": _suites_list, "make-episodes": _suites_make_episodes}


def _cmd_suites(args) -> None:
    from cirn_mj.tasks import all_suites, load_suite

    if args.action not in SUITE_ACTIONS:
        raise CirnError(f"unknown suites action {args.action!r}; allowed: {', '.join(SUITE_ACTIONS)}")
    suites = [load_suite(n) for n in args.names] if args.names else all_suites()
    if args.test_set:
        if args.action != "make-episodes":
            raise CirnError("--test-set goes with `cirn-mj suites make-episodes`")
        suites = [s.for_test_set(args.test_set) for s in suites]
    SUITE_ACTIONS[args.action](suites)
