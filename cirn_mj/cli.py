"""`cirn-mj`: generate scenes, list suites, train and evaluate agents, and benchmark.

Every user error (`CirnError`) becomes one sentence on stderr and exit status 2.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from cirn_mj.errors import CirnError

DEFAULT_SHEET = "contact_sheet.png"
DEFAULT_NOTES = "eval/REPORT_NOTES.md"  # the hand-written analysis the committed report carries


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
    elif args.what == "train":
        from cirn_mj.bench_train import bench_train
        result = bench_train(agents=tuple(args.agents), suite=args.suite)
        if not args.json:
            for agent in args.agents:
                r = result[agent]
                print(f"{agent:>6}: train {r['train_env_steps_per_s']:,.0f} env-steps/s, network alone "
                      f"{r['fwd_bwd_steps_per_s']:,.0f}, ratio {r['ratio']:.2f}")
            print(f"torch threads: {result['torch_threads']}")
            return
        keys = ()
    elif args.what == "eval":
        from cirn_mj.bench_eval import bench_eval
        result = bench_eval(suite=args.suite)
        if not args.json:
            for agent, rate in result["eval_agent_steps_per_s"].items():
                print(f"{agent:>8}: {rate:,.0f} env-steps/s through the runner")
            print(f"cached env alone: {result['cached_env_steps_per_s']:,.0f} steps/s; CIRN on all "
                  f"{result['suite_episodes']} episodes of {result['suite']}: {result['suite_seconds']:.1f} s")
            return
        keys = ()
    elif args.what == "env":
        from cirn_mj.bench_env import bench_env
        result = bench_env(args.scenes or _test_scenes(), steps_per_scene=args.views)
        keys = ("online_steps_per_s", "limit_render_per_s", "online_ratio", "cached_steps_per_s",
                "vector_steps_per_s", "cache_build_s_per_scene", "states_per_scene")
    else:
        raise CirnError(f"unknown benchmark {args.what!r}; allowed: render, env, train, eval")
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
        episodes = sample_episodes(scenes, args.count, args.seed, start_rule=args.start_rule)
        out = Path(args.out or f"episodes_{args.split}_seed{args.seed}.json.gz")
        save_episodes(out, episodes, meta={"seed": args.seed, "scenes": scenes,
                                           "start_rule": args.start_rule})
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
        episodes = sample_episodes(scenes, args.count, args.seed, start_rule=args.start_rule)
        success = random_policy_success(episodes, seed=args.seed)
        lengths = np.array([e.optimal_length for e in episodes])
        long = lengths >= 5
        report[room] = {"episodes": len(episodes), "L_histogram": length_histogram(episodes),
                        "share_L=1": round(float((lengths == 1).mean()), 3),
                        "share_L>=5": round(float(long.mean()), 3),
                        "random_SR_L>=1": round(float(success.mean()), 3),
                        "random_SR_L>=5": round(float(success[long].mean()) if long.any() else 0.0, 3)}
    if args.json:
        print(json.dumps(report))
        return
    for room, r in report.items():
        print(f"{room}: {r['episodes']} episodes, L=1: {r['share_L=1']:.0%}, L>=5: {r['share_L>=5']:.0%}, random SR "
              f"{r['random_SR_L>=1']:.1%} (L>=1) {r['random_SR_L>=5']:.1%} (L>=5)")
        print("   L histogram: " + ", ".join(f"{k}: {v}" for k, v in r["L_histogram"].items()))


def _cmd_suites(args) -> None:
    from cirn_mj.tasks import GROUPS, all_suites, load_suite
    from cirn_mj.tasks.suite import make_episodes

    if args.action == "make-episodes":
        suites = [load_suite(n) for n in args.names] if args.names else all_suites()
        for suite in suites:
            datasets = make_episodes(suite)
            print(f"{suite.name}: " + ", ".join(f"{g} {d.path.name} ({d.sha256[:12]})"
                                                 for g, d in datasets.items()))
        return
    if args.action != "list":
        raise CirnError(f"unknown suites action {args.action!r}; allowed: list, make-episodes")
    suites = [load_suite(n) for n in args.names] if args.names else all_suites()
    header = (f"{'suite':28} {'table':>5} {'train rooms':>11} {'seen':>4} {'test classes':>12} "
              f"{'train/val/test scenes':>21}  episodes (test class / train class / val)")
    print(header)
    for s in suites:
        n_eps = []
        for g in GROUPS:
            n_eps.append(str(len(s.episodes(g))) if g in s.datasets else "-")
        scenes = f"{len(s.scenes('train'))}/{len(s.scenes('val'))}/{len(s.group_scenes('test_class'))}"
        print(f"{s.name:28} {s.table or '':>5} {len(s.train_room_types):>11} "
              f"{sum(len(c) for c in s.seen.values()):>4} "
              f"{sum(len(c) for c in s.targets('test_class').values()):>12} {scenes:>21}  "
              + " / ".join(n_eps))


def _cmd_train(args) -> None:
    from cirn_mj.tasks import load_suite
    from cirn_mj.train import TrainConfig, default_run_dir, train

    suite = load_suite(args.suite)  # an unknown suite fails before anything is built
    cfg = TrainConfig(agent=args.agent, suite=suite.name, episodes=args.episodes, seed=args.seed,
                      num_envs=args.num_envs, rollout=args.rollout, lr=args.lr,
                      eval_every=args.eval_every, threads=args.threads,
                      train_scenes=args.train_scenes, val_scenes=args.val_scenes,
                      val_episodes=args.val_episodes)
    out = Path(args.out) if args.out else default_run_dir(cfg.agent, cfg.suite, cfg.seed)
    result = train(cfg, out=out, resume=args.resume)
    print(f"best val SR {result['best_val_SR']:.1f}% after {result['episodes']:,} episodes "
          f"({result['env_steps']:,} env steps, {result['wall_s'] / 60:.1f} min); "
          f"kept checkpoint: {out / 'best.pt'}")
    if args.ship:
        from cirn_mj.train import ship

        shipped = ship(out)
        print(f"shipped {shipped['path']} (val SR {shipped['val_SR_float16']:.1f}% with float16 weights)")


def _cmd_curves(args) -> None:
    from cirn_mj.train import compare_runs

    print(f"wrote {compare_runs(args.runs, Path(args.out))}")


def _cmd_checkpoints(args) -> None:
    from cirn_mj.train import checkpoint_table

    print(checkpoint_table())


def _cmd_eval(args) -> None:
    from cirn_mj.eval.evaluate import GROUP_CHOICES, EvalRequest, evaluate

    if args.group not in GROUP_CHOICES:
        raise CirnError(f"unknown group {args.group!r}; allowed: {', '.join(GROUP_CHOICES)}")
    request = EvalRequest(suite=args.suite, agent=args.agent, checkpoint=args.checkpoint,
                          groups=GROUP_CHOICES[args.group], episodes=args.episodes, mode=args.mode,
                          workers=args.workers, backend=args.backend, address=args.address,
                          fresh=args.fresh)
    metrics = evaluate(request, out=args.out)
    print(metrics["table"])
    print(f"results in {metrics['folder']}")


def _cmd_report(args) -> None:
    from cirn_mj.eval.report import summary_of, write_report

    notes = args.notes
    if notes is None and Path(DEFAULT_NOTES).is_file() and Path(args.out) == Path("eval/REPORT.md"):
        notes = DEFAULT_NOTES
    md, png = write_report(args.results, args.out, notes=notes)
    print(summary_of(args.results))
    print(f"wrote {md} and {png}")


def _cmd_benchmark(args) -> None:
    from cirn_mj.eval.benchmark import run_benchmark

    run_benchmark(out=args.out, agents=args.agents, suites=args.suites, episodes=args.episodes,
                  report=args.report)


def _cmd_reproduce(args) -> None:
    from cirn_mj.eval.reproduce import reproduce

    stages = tuple(args.stages.split(",")) if args.stages else None
    allowed = ("scenes", "caches", "train", "eval", "report")
    for stage in stages or ():
        if stage not in allowed:
            raise CirnError(f"unknown stage {stage!r}; allowed: {', '.join(allowed)}")
    timings = reproduce(out=args.out, backend=args.backend, address=args.address,
                        episodes=args.episodes, eval_episodes=args.eval_episodes, suites=args.suites,
                        threads=args.threads, ship=args.ship, **({"stages": stages} if stages else {}))
    for key, value in timings.items():
        print(f"{key}: {value / 60:.1f} min" if isinstance(value, float) else f"{key}: {value}")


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
    b.add_argument("what", help="render, env, train or eval")
    b.add_argument("--agents", nargs="+", default=["cirn", "ssnet"], help="train: agents to time")
    b.add_argument("--suite", default="zs-18-4", help="train, eval: the suite to use")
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
    e.add_argument("--start-rule", default="paper", help="paper (default: the target may be in view "
                   "at the start) or not-visible")
    e.set_defaults(run=_cmd_episodes)

    s = sub.add_parser("suites", help="list the benchmark suites, or (re)make their episode datasets")
    s.add_argument("action", nargs="?", default="list", help="list (default) or make-episodes")
    s.add_argument("names", nargs="*", help="suites (default: all)")
    s.set_defaults(run=_cmd_suites)

    t = sub.add_parser("train", help="train CIRN or SSNet on a suite (batched actor-critic)")
    t.add_argument("--agent", required=True, help="cirn or ssnet")
    t.add_argument("--suite", required=True, help="a suite name (see `cirn-mj suites`)")
    t.add_argument("--episodes", type=int, default=900_000, help="training episodes (the paper's 900k)")
    t.add_argument("--seed", type=int, default=0)
    t.add_argument("--out", help="run folder (default $CIRN_MJ_CACHE/runs/<agent>-<suite>-seed<k>)")
    t.add_argument("--resume", action="store_true", help="continue the run in --out from its last checkpoint")
    t.add_argument("--lr", type=float, default=3e-4, help="Adam learning rate (chosen on val)")
    t.add_argument("--num-envs", type=int, default=256, help="episodes stepped at once")
    t.add_argument("--rollout", type=int, default=20, help="steps per update")
    t.add_argument("--eval-every", type=int, default=100, help="updates between val evaluations/checkpoints")
    t.add_argument("--threads", type=int, default=0, help="torch threads (default: every core)")
    t.add_argument("--train-scenes", nargs="+", help="train on these scenes instead of the suite's")
    t.add_argument("--val-scenes", nargs="+", help="draw val episodes (seen classes) on these scenes")
    t.add_argument("--val-episodes", type=int, default=0, help="val episodes (default: the suite's all)")
    t.add_argument("--ship", action="store_true",
                   help="afterwards write the kept checkpoint to agents/checkpoints/ (float16) and its curve to eval/curves/")
    t.set_defaults(run=_cmd_train)

    c2 = sub.add_parser("curves", help="val SR of several training runs on one plot")
    c2.add_argument("runs", nargs="+", help="run folders")
    c2.add_argument("--out", default="curves.png")
    c2.set_defaults(run=_cmd_curves)

    k2 = sub.add_parser("checkpoints", help="the shipped checkpoints as a table")
    k2.set_defaults(run=_cmd_checkpoints)

    v = sub.add_parser("eval", help="evaluate an agent on a suite's committed episodes")
    v.add_argument("--suite", required=True, help="a suite name (see `cirn-mj suites`)")
    v.add_argument("--agent", required=True,
                   help="random, oracle, ssnet, cirn, module:Class or path/to/file.py:Class")
    v.add_argument("--checkpoint", help="weights for cirn/ssnet (default: the suite's shipped checkpoint)")
    v.add_argument("--group", default="both", help="test (unseen classes), train (seen) or both")
    v.add_argument("--episodes", type=int, help="episodes per room type and group (default: all 250)")
    v.add_argument("--mode", default="cached", help="cached (default) or online (MuJoCo renders each step)")
    v.add_argument("--workers", type=int, default=1, help="processes (local) or CPUs (a local Ray)")
    v.add_argument("--backend", default="local", help="local (default) or ray")
    v.add_argument("--address", help="Ray cluster address (with --backend ray), e.g. ray://head:10001")
    v.add_argument("--out", default="results", help="results folder (default: results)")
    v.add_argument("--fresh", action="store_true", help="discard an earlier run in the folder instead of continuing it")
    v.set_defaults(run=_cmd_eval)

    p = sub.add_parser("report", help="tables beside the paper's, and a plot, from a results folder")
    p.add_argument("results", nargs="?", default="results", help="results folder (default: results)")
    p.add_argument("--out", default="eval/REPORT.md", help="markdown file; results.png goes beside it")
    p.add_argument("--notes", help="markdown to include after the plot (default for eval/REPORT.md: "
                   "eval/REPORT_NOTES.md)")
    p.set_defaults(run=_cmd_report)

    m = sub.add_parser("benchmark", help="the main job: random, SSNet and CIRN on every suite, tables printed")
    m.add_argument("--agents", nargs="+", default=["random", "ssnet", "cirn"])
    m.add_argument("--suites", nargs="+", help="suites (default: all)")
    m.add_argument("--episodes", type=int, help="episodes per room type and group (default: all 250)")
    m.add_argument("--out", default="results", help="results folder (default: results)")
    m.add_argument("--report", default="results/REPORT.md", help="report written at the end")
    m.set_defaults(run=_cmd_benchmark)

    r2 = sub.add_parser("reproduce", help="from scratch: scenes, caches, 12 trainings, evaluations, report")
    r2.add_argument("--out", default="reproduce", help="folder for runs, results and the report")
    r2.add_argument("--backend", default="local", help="local (default) or ray")
    r2.add_argument("--address", help="Ray cluster address (with --backend ray)")
    r2.add_argument("--episodes", type=int, default=900_000, help="training episodes per model")
    r2.add_argument("--eval-episodes", type=int, help="evaluation episodes per room type and group")
    r2.add_argument("--suites", nargs="+", help="suites (default: all six)")
    r2.add_argument("--threads", type=int, default=0, help="torch threads per training (default: every core)")
    r2.add_argument("--ship", action="store_true", help="write each kept checkpoint to agents/checkpoints/")
    r2.add_argument("--stages", help="comma-separated subset of scenes,caches,train,eval,report")
    r2.set_defaults(run=_cmd_reproduce)

    from cirn_mj.viewer.cli import add_commands  # view, video: their own module

    add_commands(sub)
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
