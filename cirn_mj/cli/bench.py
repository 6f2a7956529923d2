"""`cirn-mj bench render|env|train|eval|scenes|viewer`: the speed benchmarks of `cirn_mj.bench`,
and `cirn-mj bench table`, which writes their saved records (`--save DIR`) into
`docs/performance.md` (`cirn_mj.bench.table`)."""

from __future__ import annotations

import json
import shlex
import time
from datetime import datetime, timezone

from cirn_mj.core.errors import CirnError


def add_commands(sub) -> None:
    """Register bench on the `cirn-mj` subparsers `sub`."""
    b = sub.add_parser("bench", help="speed benchmarks, and the table of their saved results")
    b.add_argument("what", help="render, env, train, eval, scenes or viewer (the bench-view timings); "
                                "table: write the saved records into docs/performance.md")
    b.add_argument("--agents", nargs="+", default=["cirn", "ssnet"], help="train: agents to time")
    b.add_argument("--suite", default="zs-18-4", help="train, eval, scenes: the suite to use")
    b.add_argument("--scenes", nargs="+", help="scene names or paths (default: the canonical test scenes; viewer: the first, "
                        "default living_room_test_00)")
    b.add_argument("--views", type=int, default=200, help="views (render) or steps (env) per scene; steps of the episode (viewer)")
    b.add_argument("--size", type=int, default=300)
    b.add_argument("--rooms", type=int, default=12,
                   help="scenes: rooms generated on one worker (2x that on 2 workers, local and Ray); "
                        "0: only the training part")
    b.add_argument("--train-set", default="procedural-10k",
                   help="scenes: the big set whose train rooms are trained on (must be generated)")
    b.add_argument("--json", action="store_true", help="print one JSON object")
    b.add_argument("--save", metavar="DIR",
                   help="also write the result, dated, with the machine and its load, to DIR/<what>.json "
                        "(docs/bench holds the records docs/performance.md is made from)")
    b.add_argument("--records", metavar="DIR", default="docs/bench", help="table: the records to read")
    b.add_argument("--doc", metavar="FILE", default="docs/performance.md",
                   help="table: the document whose generated part is rewritten")
    b.set_defaults(run=lambda args: _cmd_bench(args, b))


def _test_scenes() -> list[str]:
    from cirn_mj.world.scene import available_scenes

    scenes = sorted(n for n in available_scenes() if "_test_" in n)
    if not scenes:
        raise CirnError("no canonical test scenes found; run `cirn-mj generate --canonical`")
    return scenes


def _keys(*keys: str):
    """A summary that prints `keys` of the result, one a line."""
    return lambda args, result: "\n".join(f"{key:>24}: {result[key]:,.3f}" for key in keys)


def _render(args) -> dict:
    from cirn_mj.bench.render import bench_render

    return bench_render(args.scenes or _test_scenes(), views_per_scene=args.views, size=args.size)


def _env(args) -> dict:
    from cirn_mj.bench.env import bench_env

    return bench_env(args.scenes or _test_scenes(), steps_per_scene=args.views)


def _train(args) -> dict:
    from cirn_mj.bench.train import bench_train

    return bench_train(agents=tuple(args.agents), suite=args.suite)


def _eval(args) -> dict:
    from cirn_mj.bench.eval import bench_eval

    return bench_eval(suite=args.suite)


def _scenes(args) -> dict:
    from cirn_mj.bench.scenes import bench_scenes
    from cirn_mj.tasks import load_suite
    from cirn_mj.world.scene_sets import load_scene_set

    if args.rooms < 0:
        raise CirnError(f"--rooms must be 0 (the training part only) or more, got {args.rooms}")
    load_scene_set(args.train_set), load_suite(args.suite)  # unknown names fail before the run
    return bench_scenes(rooms=args.rooms, train_set=args.train_set, suite=args.suite)


def _viewer(args) -> dict:
    from cirn_mj.viewer.bench import bench_view

    scene = args.scenes[0] if args.scenes else "living_room_test_00"
    return bench_view(scene, steps=args.views)


def _viewer_summary(args, result: dict) -> str:
    from cirn_mj.bench.table import figures

    return "\n".join(f"{name:>28}: {value}" for name, value in figures(result))


def _scenes_summary(args, result: dict) -> str:
    from cirn_mj.bench.scenes import summary

    return summary(result)


def _train_summary(args, result: dict) -> str:
    lines = [f"{agent:>6}: train {result[agent]['train_env_steps_per_s']:,.0f} env-steps/s, network "
             f"alone {result[agent]['fwd_bwd_steps_per_s']:,.0f}, ratio {result[agent]['ratio']:.2f}"
             for agent in args.agents]
    lines.append(f"{args.agents[0]} under {result['train_noisy_perception']} perception: "
                 f"{result['train_noisy_steps_per_s']:,.0f} env-steps/s, {result['train_noisy_ratio']:.2f} of clean")
    return "\n".join(lines + [f"torch threads: {result['torch_threads']}"])


def _eval_summary(args, result: dict) -> str:
    lines = [f"{agent:>8}: {rate:,.0f} env-steps/s through the runner"
             for agent, rate in result["eval_agent_steps_per_s"].items()]
    return "\n".join(lines + [
        f"cached env alone: {result['cached_env_steps_per_s']:,.0f} steps/s; CIRN on all "
        f"{result['suite_episodes']} episodes of {result['suite']}: {result['suite_seconds']:.1f} s"])


# Each benchmark: how to run it, and what it prints without --json.
BENCHMARKS = {
    "render": (_render, _keys("views_per_s", "raw_views_per_s", "limit_views_per_s", "ratio")),
    "env": (_env, _keys("online_steps_per_s", "limit_render_per_s", "online_ratio", "cached_steps_per_s",
                        "vector_steps_per_s", "vector_noisy_steps_per_s", "vector_noisy_ratio",
                        "vector_noise_ns_per_step",
                        "online_grid_actions_per_s", "noisy_motion_actions_per_s", "noisy_motion_ratio",
                        "physics_actions_per_s", "physics_ratio", "physics_sim_ms_per_action",
                        "cache_build_s_per_scene", "states_per_scene")),
    "train": (_train, _train_summary),
    "eval": (_eval, _eval_summary),
    "scenes": (_scenes, _scenes_summary),
    "viewer": (_viewer, _viewer_summary),
}
# Options that are not the benchmark's own settings, left out of a record's command.
NOT_SETTINGS = ("what", "json", "save", "records", "doc", "run", "command")


def _command(args, parser) -> str:
    """The command line that gives this run's settings (those not at their default)."""
    words = ["cirn-mj", "bench", args.what]
    for dest, value in vars(args).items():
        if dest in NOT_SETTINGS or value == parser.get_default(dest):
            continue
        words += [f"--{dest.replace('_', '-')}", *map(str, value if isinstance(value, list) else [value])]
    return shlex.join(words + ["--json"])


def _cmd_bench(args, parser) -> None:
    from cirn_mj.bench import table

    if args.what == "table":
        print(f"wrote {table.write_table(args.records, args.doc)}")
        return
    if args.what not in BENCHMARKS:
        raise CirnError(f"unknown benchmark {args.what!r}; allowed: {', '.join(BENCHMARKS)}, table")
    run, summary = BENCHMARKS[args.what]
    started, load_before, clock = datetime.now(timezone.utc), table.load_average(), time.perf_counter()
    result = run(args)
    if args.save:
        table.save_record(args.save, table.make_record(
            args.what, _command(args, parser), result, started, time.perf_counter() - clock,
            load_before, table.load_average()))
    print(json.dumps(result) if args.json else summary(args, result))
