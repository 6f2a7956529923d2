"""`cirn-mj`: generate scenes, take pictures of them, and benchmark rendering.

Every user error (`CirnError`) becomes one sentence on stderr and exit status 2.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from cirn_mj.errors import CirnError

DEFAULT_SHEET = "contact_sheet.png"


def _cmd_generate(args) -> None:
    from cirn_mj.scenegen import generate_canonical, generate_scene, write_scene
    from cirn_mj.taxonomy import check_room_type

    if args.canonical:
        out = Path(args.out or "scenes_xml")
        names = generate_canonical(out, workers=args.workers)
        print(f"wrote {len(names)} canonical scenes to {out}")
        return
    if args.room_type is None or args.seed is None:
        raise CirnError("generate needs --room-type and --seed (or --canonical)")
    check_room_type(args.room_type)
    if args.seed < 0:
        raise CirnError(f"seed must be a non-negative integer, got {args.seed}")
    scene = generate_scene(args.room_type, args.seed, name=args.name)
    path = write_scene(scene, args.out or ".")
    m = scene.manifest
    print(f"wrote {path} ({len(m['instances'])} instances, {len({i['class'] for i in m['instances']})} "
          f"classes, {m['reachable_fraction']:.0%} of the floor reachable)")


def _cmd_render(args) -> None:
    from cirn_mj.pictures import render_views
    from cirn_mj.scene import load_scene
    from cirn_mj.sim import Pose

    x, z, heading, horizon = args.pose
    if horizon not in (0.0, 30.0):
        raise CirnError(f"horizon {horizon:g} is not allowed; allowed: 0, 30 (degrees down)")
    scene = load_scene(args.scene)
    if not scene.contains(x, z):
        x0, y0, x1, y1 = scene.bounds
        raise CirnError(f"pose ({x:g}, {z:g}) is outside the room of {scene.name}; its floor spans "
                        f"x {x0:g}..{x1:g}, z {y0:g}..{y1:g}")
    out = Path(args.out or f"render_{scene.name}")
    paths = render_views(scene, Pose(x, z, heading, horizon), out, size=args.size)
    for kind, path in paths.items():
        print(f"{kind}: {path}")


def _cmd_contact_sheet(args) -> None:
    from cirn_mj.pictures import contact_sheet
    from cirn_mj.scene import available_scenes, scenes_dir
    from cirn_mj.taxonomy import ROOM_TYPES

    names = available_scenes()
    if not names:
        raise CirnError(f"no scenes in {scenes_dir()}; run `cirn-mj generate --canonical` first")
    by_room = {}
    for room in ROOM_TYPES:
        chosen = sorted(n for n in names if n.startswith(f"{room}_{args.split}_"))[: args.per_room]
        if chosen:
            by_room[room] = chosen
    if not by_room:
        raise CirnError(f"no scenes of split {args.split!r}; allowed: train, val, test")
    path = contact_sheet(by_room, args.out, size=args.size, boxes=not args.no_boxes)
    print(f"wrote {path}")


def _test_scenes() -> list[str]:
    from cirn_mj.scene import available_scenes

    scenes = sorted(n for n in available_scenes() if "_test_" in n)
    if not scenes:
        raise CirnError("no canonical test scenes found; run `cirn-mj generate --canonical`")
    return scenes


def _cmd_bench(args) -> None:
    if args.what == "render":
        from cirn_mj.bench_render import bench_render
        result = bench_render(args.scenes or _test_scenes(), views_per_scene=args.views, size=args.size)
        keys = ("views_per_s", "raw_views_per_s", "limit_views_per_s", "ratio")
    elif args.what == "env":
        from cirn_mj.bench_env import bench_env
        result = bench_env(args.scenes or _test_scenes(), steps_per_scene=args.views)
        keys = ("online_steps_per_s", "limit_render_per_s", "online_ratio", "cached_steps_per_s",
                "vector_steps_per_s", "cache_build_s_per_scene", "states_per_scene")
    else:
        raise CirnError(f"unknown benchmark {args.what!r}; allowed: render, env")
    if args.json:
        print(json.dumps(result))
    else:
        for key in keys:
            print(f"{key:>24}: {result[key]:,.3f}")


def _cmd_build_cache(args) -> None:
    from cirn_mj.navcache import build_caches, cache_dir
    from cirn_mj.scenegen import canonical_scenes

    scenes = args.scenes or [c.name for c in canonical_scenes(args.split)]
    results = build_caches(scenes, workers=args.workers)
    built = [r for r in results if r[2] >= 0]
    print(f"{len(built)} caches built, {len(results) - len(built)} already up to date, in {cache_dir()}")


def _cmd_episodes(args) -> None:
    import numpy as np

    from cirn_mj.episodes import (length_histogram, load_episodes, random_policy_success,
                                  sample_episodes, save_episodes)
    from cirn_mj.scenegen import canonical_scenes
    from cirn_mj.taxonomy import ROOM_TYPES, check_room_type

    rooms = [check_room_type(r) for r in args.room_type] if args.room_type else list(ROOM_TYPES)
    if args.action == "sample":
        scenes = args.scenes or [c.name for r in rooms for c in canonical_scenes(args.split, r)]
        episodes = sample_episodes(scenes, args.count, args.seed)
        out = Path(args.out or f"episodes_{args.split}_seed{args.seed}.json.gz")
        save_episodes(out, episodes, meta={"seed": args.seed, "scenes": scenes})
        print(f"wrote {len(episodes)} episodes to {out}")
        return
    if args.action == "show":
        if not args.file:
            raise CirnError("episodes show needs --file PATH")
        for e in load_episodes(args.file)[: args.count]:
            print(f"{e.scene:24} {e.target:14} start={e.start} L={e.optimal_length}")
        return
    if args.action != "stats":
        raise CirnError(f"unknown episodes action {args.action!r}; allowed: sample, stats, show")
    report = {}
    for room in rooms:
        scenes = [c.name for c in canonical_scenes(args.split, room)]
        episodes = sample_episodes(scenes, args.count, args.seed)
        success = random_policy_success(episodes, seed=args.seed)
        lengths = np.array([e.optimal_length for e in episodes])
        long = lengths >= 5
        report[room] = {"episodes": len(episodes), "L_histogram": length_histogram(episodes),
                        "share_L>=5": round(float(long.mean()), 3),
                        "random_SR_L>=1": round(float(success.mean()), 3),
                        "random_SR_L>=5": round(float(success[long].mean()) if long.any() else 0.0, 3)}
    if args.json:
        print(json.dumps(report))
        return
    for room, r in report.items():
        print(f"{room}: {r['episodes']} episodes, L>=5: {r['share_L>=5']:.0%}, random SR "
              f"{r['random_SR_L>=1']:.1%} (L>=1) {r['random_SR_L>=5']:.1%} (L>=5)")
        print("   L histogram: " + ", ".join(f"{k}: {v}" for k, v in r["L_histogram"].items()))


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="cirn-mj", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)

    g = sub.add_parser("generate", help="generate scenes (MJCF + manifest + meshes)")
    g.add_argument("--room-type", help="kitchen, living_room, bedroom or bathroom")
    g.add_argument("--seed", type=int, help="non-negative integer; the same seed gives the same bytes")
    g.add_argument("--name", help="scene name (default <room_type>_seed<seed>)")
    g.add_argument("--out", help="output directory (default: . ; scenes_xml with --canonical)")
    g.add_argument("--canonical", action="store_true", help="regenerate the 140 canonical scenes")
    g.add_argument("--workers", type=int, default=None, help="processes (default: all cores)")
    g.set_defaults(run=_cmd_generate)

    r = sub.add_parser("render", help="save RGB, segmentation and boxes of one ego view")
    r.add_argument("scene", help="a canonical scene name (e.g. kitchen_test_00) or an .xml path")
    r.add_argument("--pose", nargs=4, type=float, required=True, metavar=("X", "Z", "HEADING", "HORIZON"),
                   help="floor position in metres (AI2-THOR's x, z = our x, y), heading in degrees "
                        "counter-clockwise from +x, horizon 0 or 30 degrees down")
    r.add_argument("--out", help="output directory (default render_<scene>)")
    r.add_argument("--size", type=int, default=300)
    r.set_defaults(run=_cmd_render)

    c = sub.add_parser("contact-sheet", help="one image with views of scenes of every room type")
    c.add_argument("--out", default=DEFAULT_SHEET)
    c.add_argument("--split", default="test", help="train, val or test")
    c.add_argument("--per-room", type=int, default=4)
    c.add_argument("--size", type=int, default=240)
    c.add_argument("--no-boxes", action="store_true", help="plain RGB tiles")
    c.set_defaults(run=_cmd_contact_sheet)

    b = sub.add_parser("bench", help="speed benchmarks")
    b.add_argument("what", help="render or env")
    b.add_argument("--scenes", nargs="+", help="scene names or paths (default: the canonical test scenes)")
    b.add_argument("--views", type=int, default=200, help="views (render) or steps (env) per scene")
    b.add_argument("--size", type=int, default=300)
    b.add_argument("--json", action="store_true", help="print one JSON object")
    b.set_defaults(run=_cmd_bench)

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
    e.set_defaults(run=_cmd_episodes)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        args.run(args)
    except CirnError as error:
        print(f"cirn-mj: error: {error}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
