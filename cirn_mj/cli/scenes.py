"""`cirn-mj generate`, `render` and `contact-sheet`: making scenes and looking at them."""

from __future__ import annotations

from pathlib import Path

from cirn_mj.core.errors import CirnError

DEFAULT_SHEET = "contact_sheet.png"


def add_commands(sub) -> None:
    """Register generate, render and contact-sheet on the `cirn-mj` subparsers `sub`."""
    g = sub.add_parser("generate", help="generate scenes (MJCF + manifest + meshes)")
    g.add_argument("--room-type", help="kitchen, living_room, bedroom, bathroom, or house (several rooms)")
    g.add_argument("--house-spec", help="with --room-type house: the rooms to lay out instead of "
                   "drawn ones, e.g. bedrooms=2,ensuites=1,bathrooms=1,open_plan=1")
    g.add_argument("--seed", type=int, help="non-negative integer; the same seed gives the same bytes")
    g.add_argument("--name", help="scene name (default <room_type>_seed<seed>)")
    g.add_argument("--out", help="output directory (default: . ; scenes_xml with --canonical)")
    g.add_argument("--canonical", action="store_true", help="regenerate the 140 canonical scenes")
    g.add_argument("--set", dest="scene_set",
                   help="generate and cache a scene set (see `cirn-mj scene-sets`), resumable")
    g.add_argument("--backend", default="local", help="local or ray (with --set)")
    g.add_argument("--address", help="Ray cluster address (default: a local instance)")
    g.add_argument("--no-cache", action="store_true", help="with --set: rooms only, no navigation caches")
    g.add_argument("--write-digest", action="store_true",
                   help="with --set: afterwards write tasks/scene_sets/<set>.sha256 (rooms' hashes, to commit)")
    g.add_argument("--workers", type=int, default=None, help="processes (default: all cores)")
    g.set_defaults(run=_cmd_generate)

    s = sub.add_parser("scene-sets", help="the scene sets, their sizes and what is on disk")
    s.add_argument("--json", action="store_true")
    s.set_defaults(run=_cmd_scene_sets)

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


def _cmd_generate(args) -> None:
    from cirn_mj.core.errors import unknown
    from cirn_mj.scenegen import generate_canonical, generate_scene, write_scene
    from cirn_mj.spec.taxonomy import ROOM_TYPES, check_room_type

    if args.scene_set:
        _generate_set(args)
        return
    if args.canonical:
        out = Path(args.out or "scenes_xml")
        names = generate_canonical(out, workers=args.workers)
        print(f"wrote {len(names)} canonical scenes to {out}")
        return
    if args.room_type is None or args.seed is None:
        raise CirnError("generate needs --room-type and --seed (or --canonical)")
    if args.seed < 0:
        raise CirnError(f"seed must be a non-negative integer, got {args.seed}")
    if args.room_type == "house":
        _generate_house(args)
        return
    if args.room_type not in ROOM_TYPES:
        raise unknown("room type", args.room_type, (*ROOM_TYPES, "house"))
    if args.house_spec:
        raise CirnError("--house-spec is for --room-type house")
    check_room_type(args.room_type)
    scene = generate_scene(args.room_type, args.seed, name=args.name)
    path = write_scene(scene, args.out or ".")
    m = scene.manifest
    print(f"wrote {path} ({len(m['instances'])} instances, {len({i['class'] for i in m['instances']})} "
          f"classes, {m['reachable_fraction']:.0%} of the floor reachable)")


def _generate_house(args) -> None:
    import time

    from cirn_mj.scenegen.house import generate_house
    from cirn_mj.scenegen.house_plan import parse_house_spec
    from cirn_mj.scenegen.pipeline import write_scene

    spec = parse_house_spec(args.house_spec) if args.house_spec else None
    start = time.perf_counter()
    house = generate_house(args.seed, name=args.name, spec=spec)
    path = write_scene(house, args.out or ".")
    m = house.manifest
    rooms = ", ".join(f"{r['name']} {r['reachable_fraction']:.0%}" for r in m["rooms"])
    print(f"wrote {path} ({len(m['rooms'])} rooms, {house.plan.area:.1f} m², "
          f"{len(m['doorways'])} doorways, {len(m['instances'])} instances; floor reachable: "
          f"{rooms}; {time.perf_counter() - start:.1f} s)")


def _generate_set(args) -> None:
    from cirn_mj.scenegen.set_generation import generate_set
    from cirn_mj.world.scene_sets import load_scene_set

    if args.room_type or args.seed is not None or args.canonical or args.out:
        raise CirnError("--set generates a whole scene set into the data folder; it takes "
                        "--backend, --workers and --address, not --room-type, --seed, --out or --canonical")
    scene_set = load_scene_set(args.scene_set)
    result = generate_set(scene_set, backend=args.backend, workers=args.workers, address=args.address,
                          build_cache=not args.no_cache)
    made = f"{result['generated']} generated" + (
        f" ({result['generate_s_per_room']:.2f} s to generate and {result['cache_s_per_room'] or 0:.2f} s "
        "to cache per room, one worker's time)" if result["generated"] else "")
    print(f"scene set {scene_set.name}: {result['rooms']} rooms in {scene_set.folder}, {made}, "
          f"{result['seconds'] / 60:.1f} min")
    if args.write_digest:
        from cirn_mj.scenegen.set_generation import write_digest

        print(f"wrote {write_digest(scene_set)}")


def _cmd_scene_sets(args) -> None:
    import json

    from cirn_mj.scenegen.set_generation import set_status
    from cirn_mj.world.scene_sets import SPLITS, scene_sets

    rows = []
    for scene_set in scene_sets().values():
        sizes = {split: scene_set.count(split) for split in SPLITS}
        rows.append({"name": scene_set.name, "title": scene_set.title, **sizes,
                     "seeds": [[r.first_seed, r.last_seed] for r in scene_set.ranges],
                     "folder": str(scene_set.folder), **set_status(scene_set)})
    if args.json:
        print(json.dumps(rows, indent=1))
        return
    print("| set | train | val | test | on disk | cached | seeds | folder |")
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        seeds = f"{min(a for a, _ in r['seeds'])}-{max(b for _, b in r['seeds'])}"
        print(f"| {r['name']} | {r['train']:,} | {r['val']:,} | {r['test']:,} | {r['present']:,} / "
              f"{r['rooms']:,} | {r['cached']:,} | {seeds} | {r['folder']} |")


def _cmd_render(args) -> None:
    from cirn_mj.render.pictures import render_views
    from cirn_mj.render.sim import Pose
    from cirn_mj.scenegen.prepare import prepare_scenes
    from cirn_mj.world.scene import load_scene

    x, z, heading, horizon = args.pose
    if horizon not in (0.0, 30.0):
        raise CirnError(f"horizon {horizon:g} is not allowed; allowed: 0, 30 (degrees down)")
    prepare_scenes([args.scene], caches=False)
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
    from cirn_mj.render.pictures import contact_sheet
    from cirn_mj.spec.taxonomy import ROOM_TYPES
    from cirn_mj.world.scene import available_scenes, scenes_dir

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
