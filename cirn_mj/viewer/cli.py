"""Subcommands of the viewer (`cirn-mj view`, `cirn-mj video`, `cirn-mj bench-view`), added
to the main parser. Imports are inside the commands, so `cirn-mj --help` stays fast."""

from __future__ import annotations

import json
from pathlib import Path

from cirn_mj.core.errors import CirnError

VIEW_HELP = """PATH is a results folder (DIR/<suite>/<agent>/ as `cirn-mj eval --out DIR` writes it, or
DIR itself for every run in it), an episodes.jsonl, a scene name or MJCF file (the room alone),
or a .viser recording (served with viser's static client). The server listens on 127.0.0.1
only, unless --host says otherwise (--host 0.0.0.0: every interface, reachable from other
machines).

A recording from --export replays without a Python server in viser's static client, the
single file viser/client/build/index.html of the viser package: `cirn-mj view OUT.viser` serves
both on this machine, or put index.html and OUT.viser on any static web server and open
index.html?playbackPath=OUT.viser."""


def add_commands(sub) -> None:
    """Register the viewer's subcommands on the `cirn-mj` subparsers `sub`."""
    from cirn_mj.viewer.server import DEFAULT_HOST, DEFAULT_PORT

    v = sub.add_parser("view", help="browse episodes in a web browser (viser), or watch an agent live",
                       description=VIEW_HELP)
    v.add_argument("path", nargs="?", metavar="PATH",
                   help="results folder, episodes.jsonl, scene name / .xml, or .viser file")
    v.add_argument("--episode", metavar="ID", help="episode to open first (default: the first)")
    v.add_argument("--host", default=DEFAULT_HOST,
                   help=f"address to listen on (default {DEFAULT_HOST}: this machine only)")
    v.add_argument("--port", type=int, default=DEFAULT_PORT, help=f"port (default {DEFAULT_PORT})")
    v.add_argument("--export", metavar="OUT.viser",
                   help="write the episode (or, for a scene, its room) as a .viser recording for "
                        "viser's static client and exit")
    v.add_argument("--live", action="store_true", help="run --agent on --suite and show its steps as they happen")
    from cirn_mj.agents import agent_names

    v.add_argument("--agent", help=f"live: {agent_names()}")
    v.add_argument("--suite", help="live: a suite name or .toml file (see `cirn-mj suites`)")
    v.add_argument("--checkpoint", help="live: weights for cirn/ssnet (default: the suite's shipped one)")
    v.add_argument("--episodes", type=int, default=8, help="live: episodes to run (default 8)")
    v.set_defaults(run=_cmd_view)

    d = sub.add_parser("video", help="write an episode as a video: ego view with boxes beside a top-down map")
    d.add_argument("path", metavar="PATH", help="results folder or episodes.jsonl")
    d.add_argument("--episode", metavar="ID", help="the episode (or --all-failures)")
    d.add_argument("-o", "--out", help="output .mp4 or .webm (default <episode>.mp4); a folder with --all-failures")
    d.add_argument("--all-failures", action="store_true", help="one video per failed episode, into --out (a folder)")
    d.add_argument("--fps", type=float, default=4.0, help="steps per second (default 4)")
    d.set_defaults(run=_cmd_video)

    b = sub.add_parser("bench-view", help="viewer speed: frame rendering vs the online env, browser timings")
    b.add_argument("--scene", default="living_room_test_00", help="canonical scene to time on")
    b.add_argument("--steps", type=int, default=200, help="episode steps to render")
    b.add_argument("--no-browser", action="store_true", help="skip the Chromium timings")
    b.add_argument("--json", action="store_true", help="print one JSON object")
    b.set_defaults(run=_cmd_bench_view)


def _is_scene(path: str) -> bool:
    """Whether PATH names a scene rather than results: an .xml, or a bare name that is no
    file or folder here."""
    p = Path(path)
    if p.suffix == ".xml":
        return True
    return not p.exists() and len(p.parts) == 1 and p.suffix not in (".jsonl", ".viser")


def _load_scene(path: str):
    from cirn_mj.scenegen.prepare import prepare_scenes
    from cirn_mj.world.scene import available_scenes, load_scene

    try:
        prepare_scenes([path], caches=False)
        return load_scene(path)
    except CirnError:
        if Path(path).suffix == ".xml":
            raise
        names = available_scenes()
        shown = ", ".join(names[:4]) + (" …" if len(names) > 4 else "")
        raise CirnError(f"{path!r} is neither a results folder nor a known scene; give a folder "
                        f"written by `cirn-mj eval`, an episodes.jsonl, or a scene such as {shown}") from None


def _cmd_view(args) -> None:
    if args.live:
        from cirn_mj.viewer.live import serve_live

        if args.path:
            raise CirnError("view --live takes no PATH; it runs --agent on --suite")
        serve_live(args.agent, args.suite, args.episodes, host=args.host, port=args.port,
                   checkpoint=args.checkpoint)
        return
    if not args.path:
        raise CirnError("view needs a PATH (results folder, episodes.jsonl, scene or .viser), or --live")
    if Path(args.path).suffix == ".viser":
        from cirn_mj.viewer.export import serve_recording

        serve_recording(args.path, host=args.host, port=args.port)
        return
    from cirn_mj.eval.records import find_episode, load_records

    if _is_scene(args.path):
        if args.episode:
            raise CirnError(f"{args.path!r} is a scene, which has no episodes; give a results folder "
                            "for --episode")
        scene, records, record = _load_scene(args.path), [], None
    else:
        records = load_records(args.path)
        record = find_episode(records, args.episode) if args.episode else records[0]
        scene = None
    if args.export:
        from cirn_mj.viewer.export import export_episode, export_room

        path = export_episode(record, args.export) if record is not None else export_room(scene, args.export)
        print(f"wrote {path} ({path.stat().st_size / 1e6:.1f} MB); open it with "
              f"`cirn-mj view {path}` or viser's static client (see `cirn-mj view --help`)")
        return
    from cirn_mj.viewer.server import (EpisodeViewer, start_server, stop_server,
                                       wait_until_interrupted)

    server = start_server(args.host, args.port)
    viewer = EpisodeViewer(server, records)
    try:
        if record is not None:
            viewer.open(record)
        else:
            viewer.show_scene(scene)
        what = f"{len(records)} episodes" if records else f"scene {scene.name}"
        print(f"cirn-mj view: {what} at http://{args.host}:{args.port} (Ctrl-C to stop)", flush=True)
        wait_until_interrupted()
    finally:
        viewer.close()
        stop_server(server)


def _cmd_video(args) -> None:
    from cirn_mj.eval.records import find_episode, load_records
    from cirn_mj.viewer.video import write_failure_videos, write_video

    records = load_records(args.path)
    if args.all_failures:
        if args.episode:
            raise CirnError("give either --episode or --all-failures, not both")
        paths = write_failure_videos(records, args.out or "failures", fps=args.fps)
        print(f"wrote {len(paths)} videos of failed episodes to {args.out or 'failures'}")
        return
    if not args.episode:
        raise CirnError("video needs --episode ID (or --all-failures)")
    record = find_episode(records, args.episode)
    path, codec = write_video(record, args.out or f"{record.id}.mp4", fps=args.fps)
    print(f"wrote {path} ({record.steps + 1} frames, {codec})")


def _cmd_bench_view(args) -> None:
    from cirn_mj.viewer.bench import bench_view

    result = bench_view(args.scene, steps=args.steps, browser=not args.no_browser)
    if args.json:
        print(json.dumps(result))
        return
    for key, value in result.items():
        print(f"{key:>28}: {value:,.3f}" if isinstance(value, float) else f"{key:>28}: {value}")
