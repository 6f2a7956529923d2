"""`cirn-mj train`, `curves` and `checkpoints`: training runs, their learning curves, and the
shipped checkpoints. The `train` flags take their defaults from `TrainConfig`."""

from __future__ import annotations

from pathlib import Path


def add_commands(sub) -> None:
    """Register train, curves and checkpoints on the `cirn-mj` subparsers `sub`."""
    from cirn_mj.train.config import defaults

    d = defaults()
    t = sub.add_parser("train", help="train CIRN or SSNet on a suite (batched actor-critic), or cirn-il by imitation")
    t.add_argument("--agent", required=True, help="cirn or ssnet (A2C), or cirn-il (imitation, then fine-tuning)")
    t.add_argument("--suite", required=True, help="a suite name (see `cirn-mj suites`)")
    t.add_argument("--episodes", type=int, default=d["episodes"], help="training episodes (the paper's 900k)")
    t.add_argument("--seed", type=int, default=d["seed"])
    t.add_argument("--out", help="run folder (default $CIRN_MJ_CACHE/runs/<agent>-<suite>-seed<k>)")
    t.add_argument("--resume", action="store_true", help="continue the run in --out from its last checkpoint")
    t.add_argument("--method", default=d["method"],
                   help="a2c (default; cirn and ssnet), or for cirn-il: bc (behaviour cloning of the graph "
                        "teacher), dagger (the student drives, the teacher labels) or finetune (A2C from --init)")
    t.add_argument("--init", default=d["init"], metavar="CHECKPOINT",
                   help="with --method finetune: the imitation checkpoint (a cirn-il run's best.pt) to start from")
    t.add_argument("--student", default=d["student"],
                   help="dagger: where the student drives, sample from its policy (default) or act greedily")
    t.add_argument("--beta-episodes", type=int, default=d["beta_episodes"],
                   help="dagger: training episodes over which the teacher's share of the actions falls from 1 to 0")
    t.add_argument("--also-select-for", nargs="+", default=[], metavar="SUITE",
                   help="suites that train alike (the same train rooms, classes and network, e.g. "
                        "cross-kitchen-living_room beside cross-kitchen-bedroom): the one run also keeps the "
                        "checkpoint best on each one's val episodes, in <agent>-<suite>-seed<k> beside --out")
    t.add_argument("--lr", type=float, default=d["lr"],
                   help=f"Adam learning rate (default, chosen on val: {_per_agent('lr')})")
    t.add_argument("--entropy-coef", type=float, default=d["entropy_coef"],
                   help=f"weight of the entropy bonus in the loss (default, chosen on val: {_per_agent('entropy_coef')})")
    t.add_argument("--num-envs", type=int, default=d["num_envs"], help="episodes stepped at once")
    t.add_argument("--rollout", type=int, default=d["rollout"], help="steps per update")
    t.add_argument("--eval-every", type=int, default=d["eval_every"],
                   help="updates between val evaluations/checkpoints")
    t.add_argument("--threads", type=int, default=d["threads"], help="torch threads (default: every core)")
    t.add_argument("--train-scenes", nargs="+", default=d["train_scenes"],
                   help="train on these scenes instead of the suite's")
    t.add_argument("--val-scenes", nargs="+", default=d["val_scenes"],
                   help="draw val episodes (seen classes) on these scenes")
    t.add_argument("--scene-set", default=d["scene_set"],
                   help="train on this scene set's train rooms, select on its val rooms (e.g. procedural-1k)")
    t.add_argument("--perception", default=d["perception"],
                   help="what the agent observes while training and at selection: gt or noisy:0..5")
    t.add_argument("--val-episodes", type=int, default=d["val_episodes"],
                   help="val episodes (default: the suite's all)")
    t.add_argument("--ship", action="store_true",
                   help="afterwards write the kept checkpoint to agents/checkpoints/ (float16) and its curve to "
                        "eval/curves/ (outside a source checkout: to checkpoints/ and curves/ in $CIRN_MJ_CACHE)")
    t.set_defaults(run=_cmd_train)

    c = sub.add_parser("curves", help="val SR of several training runs on one plot")
    c.add_argument("runs", nargs="+", help="run folders")
    c.add_argument("--out", default="curves.png")
    c.set_defaults(run=_cmd_curves)

    k = sub.add_parser("checkpoints", help="the shipped checkpoints as a table")
    k.add_argument("--seeds", action="store_true",
                   help="the extra seeds' and scaling runs' checkpoints instead (agents/checkpoints/seeds/)")
    k.add_argument("--into", metavar="FILE",
                   help="replace the table of the same columns in FILE (e.g. README.md) instead of printing it")
    k.set_defaults(run=_cmd_checkpoints)


def _per_agent(key: str) -> str:
    from cirn_mj.train.config import AGENT_DEFAULTS

    return ", ".join(f"{values[key]:g} for {agent}" for agent, values in AGENT_DEFAULTS.items())


# The `train` flags that are TrainConfig fields of the same name.
CONFIG_FLAGS = ("episodes", "seed", "num_envs", "rollout", "lr", "entropy_coef", "eval_every", "threads",
                "train_scenes", "val_scenes", "val_episodes", "scene_set",
                "perception", "method", "init", "beta_episodes", "student")


def _cmd_train(args) -> None:
    from cirn_mj.tasks import load_suite
    from cirn_mj.train.imitation import train
    from cirn_mj.train.loop import TrainConfig, default_run_dir

    suite = load_suite(args.suite)  # an unknown suite fails before anything is built
    cfg = TrainConfig(agent=args.agent, suite=suite.name, **{k: getattr(args, k) for k in CONFIG_FLAGS})
    out = Path(args.out) if args.out else default_run_dir(cfg.agent, cfg.suite, cfg.seed, cfg.method)
    twins = {load_suite(name).name: out.parent / f"{cfg.agent}-{name}-seed{cfg.seed}"
             for name in args.also_select_for}
    result = train(cfg, out=out, resume=args.resume, twins=twins)
    print(f"best val SR {result['best_val_SR']:.1f}% after {result['episodes']:,} episodes "
          f"({result['env_steps']:,} env steps, {result['wall_s'] / 60:.1f} min); "
          f"kept checkpoint: {out / 'best.pt'}")
    for suite, twin in result.get("twins", {}).items():
        print(f"{suite}: best val SR {twin['best_val_SR']:.1f}%; kept checkpoint: {Path(twin['out']) / 'best.pt'}")
    if args.ship:
        from cirn_mj.train.shipping import ship, shipped_message

        for folder in [out, *twins.values()]:
            print(shipped_message(ship(folder)))


def _cmd_curves(args) -> None:
    from cirn_mj.train.loop import compare_runs

    print(f"wrote {compare_runs(args.runs, Path(args.out))}")


def _cmd_checkpoints(args) -> None:
    from cirn_mj.train.shipping import checkpoint_table, replace_table

    table = checkpoint_table(seeds=args.seeds)
    if args.into:
        replace_table(Path(args.into), table)
        print(f"updated the table in {args.into} ({len(table.splitlines()) - 2} rows)")
    else:
        print(table)
