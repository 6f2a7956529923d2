"""`cirn-mj eval`, `report`, `benchmark` and `reproduce`: agents on the suites' committed
episodes, the report beside the paper's numbers, and everything from scratch."""

from __future__ import annotations

from pathlib import Path

from cirn_mj.core.errors import CirnError

DEFAULT_NOTES = "eval/REPORT_NOTES.md"  # the hand-written analysis the committed report carries


def add_commands(sub) -> None:
    """Register eval, eval-runs, analyse, robustness, report, benchmark and reproduce on the
    `cirn-mj` subparsers `sub`."""
    _add_eval(sub)
    _add_eval_runs(sub)
    _add_analyse(sub)
    _add_robustness(sub)
    _add_report(sub)
    _add_benchmark(sub)
    _add_reproduce(sub)


def _add_eval(sub) -> None:
    """`cirn-mj eval`: one agent on one suite's committed episodes."""
    v = sub.add_parser("eval", help="evaluate an agent on a suite's committed episodes")
    v.add_argument("--suite", required=True, help="a suite name (see `cirn-mj suites`)")
    from cirn_mj.agents import agent_names

    v.add_argument("--agent", required=True, help=agent_names())
    v.add_argument("--checkpoint", help="weights for cirn/ssnet (default: the suite's shipped checkpoint)")
    v.add_argument("--group", default="both", help="test (unseen classes), train (seen) or both")
    v.add_argument("--episodes", type=int, help="episodes per room type and group (default: all 250)")
    v.add_argument("--mode", help="cached (default under grid motion) or online (MuJoCo renders each step; "
                   "the default and the only mode under noisy or physics motion)")
    v.add_argument("--workers", type=int, default=1, help="processes (local) or CPUs (a local Ray)")
    v.add_argument("--backend", default="local", help="local (default) or ray")
    v.add_argument("--address", help="Ray cluster address (with --backend ray), e.g. ray://head:10001")
    v.add_argument("--test-set", help="evaluate on this scene set's test rooms (e.g. test-400; default: "
                   "the suite's own); results go to OUT/<test-set>/<suite>/<agent>/")
    v.add_argument("--perception", default="gt",
                   help="what the agent observes: gt (default) or noisy:S, severity S in 0-5 "
                        "(tasks/perception/noisy.toml); results go to OUT/perception-noisy-S/...")
    v.add_argument("--motion", default="grid",
                   help="how actions move the agent: grid (default), noisy[:M] (LoCoBot's actuation noise "
                        "times M) or physics (a MuJoCo base); results go to OUT/.../motion-<model>/...")
    v.add_argument("--out", default="results", help="results folder (default: results)")
    v.add_argument("--fresh", action="store_true", help="discard an earlier run in the folder instead of continuing it")
    v.set_defaults(run=_cmd_eval)


def _add_eval_runs(sub) -> None:
    """`cirn-mj eval-runs`: finished training runs, for the report's seed and scaling tables."""
    w = sub.add_parser("eval-runs", help="evaluate finished training runs (extra seeds, scaling) for the report")
    w.add_argument("runs", nargs="*", help="training run folders (with done.json and best.pt), or seed "
                   "checkpoints they wrote (agents/checkpoints/seeds/<run>.pt)")
    w.add_argument("--queue", help="instead: the finished, not yet evaluated runs of this training queue file")
    w.add_argument("--runs-dir", default="runs", help="with --queue: where its run folders are (default: runs)")
    w.add_argument("--watch", type=float, metavar="S",
                   help="with --queue: look again every S seconds until all its runs are evaluated")
    w.add_argument("--out", default="results", help="results folder; runs go to OUT/runs/<run>/")
    w.add_argument("--test-sets", nargs="+", default=["canonical", "test-400"])
    w.set_defaults(run=_cmd_eval_runs)


def _add_analyse(sub) -> None:
    """`cirn-mj analyse`: what agents did in their episodes."""
    a = sub.add_parser("analyse", help="what agents did in their episodes: blocked moves, Dones, an ideal stop")
    a.add_argument("results", nargs="?", default="results", help="results folder (default: results)")
    a.add_argument("--suite", required=True)
    a.add_argument("--agents", nargs="+", default=["spin", "approach", "ssnet", "cirn"])
    a.add_argument("--group", default="train", help="train (seen classes, default) or test")
    a.set_defaults(run=_cmd_analyse)


def _add_robustness(sub) -> None:
    """`cirn-mj robustness`: the perception and motion sweeps."""
    b = sub.add_parser("robustness", help="agents under noisy perception and noisy/physics motion (issue 14); "
                       "CIRN's and the noise-aware CIRN's extra training seeds (agents/checkpoints/seeds/, "
                       "from eval-runs) are swept under perception noise too")
    b.add_argument("--suite", required=True, help="a suite name (see `cirn-mj suites`)")
    b.add_argument("--agents", nargs="+", help="agents (default: random ssnet cirn oracle, and the "
                   "noise-aware cirn-noisy3 where it is shipped)")
    b.add_argument("--out", default="results", help="results folder; runs go to OUT/robustness/")
    b.add_argument("--backend", default="local", help="local (default) or ray, for the online motion sweep")
    b.add_argument("--workers", type=int, default=2, help="processes (local) or CPUs (a local Ray)")
    b.add_argument("--address", help="Ray cluster address (with --backend ray)")
    b.add_argument("--motion-episodes", type=int, default=100,
                   help="episodes per room type and group in the (online) motion sweep (default 100 of 250)")
    b.add_argument("--plot", default="eval/robustness.png", help="where the plot goes")
    b.set_defaults(run=_cmd_robustness)


def _add_report(sub) -> None:
    """`cirn-mj report`: the tables beside the paper's, and the plots."""
    p = sub.add_parser("report", help="tables beside the paper's, and a plot, from a results folder")
    p.add_argument("results", nargs="?", default="results", help="results folder (default: results)")
    p.add_argument("--out", default="eval/REPORT.md", help="markdown file; results.png goes beside it")
    p.add_argument("--notes", help="markdown to include after the plot (default for eval/REPORT.md: "
                   "eval/REPORT_NOTES.md)")
    p.add_argument("--data", metavar="DIR", help="first copy the metrics the report is made of to DIR "
                   "(eval/report-data is the committed copy), then write the report from DIR, so "
                   "that `cirn-mj report DIR` rebuilds it where the results are not")
    p.set_defaults(run=_cmd_report)


BENCHMARK_AGENTS = ("random", "spin", "approach", "ssnet", "cirn")


def _add_benchmark(sub) -> None:
    """`cirn-mj benchmark`: the main job."""
    m = sub.add_parser("benchmark", help="the main job: random, the spin and approach references, SSNet "
                                         "and CIRN on every suite, tables printed")
    # The references cost seconds and belong beside every learned agent's number; frontier
    # (online, minutes a suite) is asked for by name.
    m.add_argument("--agents", nargs="+", default=list(BENCHMARK_AGENTS))
    m.add_argument("--suites", nargs="+", help="suites (default: all)")
    m.add_argument("--episodes", type=int, help="episodes per room type and group (default: all 250)")
    m.add_argument("--out", default="results", help="results folder (default: results)")
    m.add_argument("--report", help="report written at the end (default: REPORT.md in the --out folder)")
    m.add_argument("--test-set", help="evaluate on this scene set's test rooms instead (e.g. test-400: "
                   "generated and cached first, about 15 min on two cores)")
    m.set_defaults(run=_cmd_benchmark)


def _add_reproduce(sub) -> None:
    """`cirn-mj reproduce`: everything from scratch."""
    from cirn_mj.train.config import defaults

    d = defaults()
    r = sub.add_parser("reproduce", help="from scratch: scenes, caches, 8 trainings for the 12 models, evaluations, report")
    r.add_argument("--out", default="reproduce", help="folder for runs, results and the report")
    r.add_argument("--backend", default="local", help="local (default) or ray")
    r.add_argument("--address", help="Ray cluster address (with --backend ray)")
    r.add_argument("--episodes", type=int, default=d["episodes"], help="training episodes per model")
    r.add_argument("--eval-episodes", type=int, help="evaluation episodes per room type and group")
    r.add_argument("--suites", nargs="+", help="suites (default: all six)")
    r.add_argument("--threads", type=int, default=d["threads"],
                   help="torch threads per training (default: every core)")
    r.add_argument("--ship", action="store_true", help="write each kept checkpoint to agents/checkpoints/ "
                   "(outside a source checkout: to checkpoints/ in $CIRN_MJ_CACHE)")
    r.add_argument("--stages", help="comma-separated subset of scenes,caches,train,eval,report")
    r.set_defaults(run=_cmd_reproduce)

def _cmd_eval(args) -> None:
    from cirn_mj.eval.evaluate import GROUP_CHOICES, EvalRequest, evaluate

    if args.group not in GROUP_CHOICES:
        raise CirnError(f"unknown group {args.group!r}; allowed: {', '.join(GROUP_CHOICES)}")
    from cirn_mj.robustness.motion import load_motion

    mode = args.mode or ("cached" if load_motion(args.motion).name == "grid" else "online")
    request = EvalRequest(suite=args.suite, agent=args.agent, checkpoint=args.checkpoint,
                          groups=GROUP_CHOICES[args.group], episodes=args.episodes, mode=mode,
                          workers=args.workers, backend=args.backend, address=args.address,
                          fresh=args.fresh, test_set=args.test_set, perception=args.perception,
                          motion=args.motion)
    metrics = evaluate(request, out=args.out)
    print(metrics["table"])
    print(f"results in {metrics['folder']}")


def _cmd_eval_runs(args) -> None:
    import time

    from cirn_mj.eval.runs import evaluate_runs, queue_runs_to_evaluate

    if bool(args.runs) == bool(args.queue):
        raise CirnError("eval-runs takes run folders or --queue FILE, not both and not neither")
    if (args.watch is not None or args.runs_dir != "runs") and not args.queue:
        raise CirnError("--watch and --runs-dir go with --queue")
    if args.watch is not None and args.watch <= 0:
        raise CirnError(f"--watch takes a positive number of seconds, got {args.watch}")

    def run(folders) -> None:
        for metrics in evaluate_runs(folders, out=args.out, test_sets=args.test_sets):
            m = metrics["test_class"]["L>=1"]
            print(f"{metrics['folder']}: test-class SR {m['SR']:.1f} SPL {m['SPL']:.1f}", flush=True)

    if not args.queue:
        run(args.runs)
        return
    tried: set[Path] = set()
    while True:
        pending, unfinished = queue_runs_to_evaluate(args.queue, args.runs_dir, args.out, args.test_sets)
        again = [str(f) for f in pending if f in tried]
        if again:  # evaluated once already by this command and still short: do not loop on it
            raise CirnError(f"run(s) {', '.join(again)} are still not evaluated on every test set "
                            f"after an evaluation; see {args.out}/runs/")
        if pending:
            tried.update(pending)
            run(pending)
        elif unfinished and args.watch is not None:
            time.sleep(args.watch)
        else:
            left = f"; not finished yet: {', '.join(unfinished)}" if unfinished else ""
            print(f"every finished run of {args.queue} is evaluated{left}")
            return


def _cmd_analyse(args) -> None:
    from cirn_mj.eval.episode_analysis import analyse_results, analysis_table
    from cirn_mj.eval.evaluate import GROUP_CHOICES

    if args.group not in ("train", "test"):
        raise CirnError(f"unknown group {args.group!r}; allowed: train, test")
    group = GROUP_CHOICES[args.group][0]
    print(f"{args.suite}, {group} episodes\n")
    print(analysis_table(analyse_results(args.results, args.suite, args.agents, group)))


def _cmd_robustness(args) -> None:
    from cirn_mj.eval.robustness import (load_summaries, robustness_plot, robustness_table,
                                         run_robustness)

    if args.motion_episodes < 1:
        raise CirnError(f"--motion-episodes must be a positive number of episodes, got {args.motion_episodes}")
    summary = run_robustness(args.suite, args.agents, out=args.out, backend=args.backend,
                             workers=args.workers, address=args.address, motion_episodes=args.motion_episodes)
    print(f"\n## {summary['suite']}, test classes: SR / SPL (SPL on metres) at L>=1\n")
    print(robustness_table(summary))
    png = robustness_plot(load_summaries(args.out), args.plot)
    print(f"\ndone in {summary['minutes']:.1f} min; wrote {png} and "
          f"{Path(args.out) / 'robustness' / (summary['suite'] + '.json')}")


def _cmd_report(args) -> None:
    from cirn_mj.eval.report import summary_of, write_report

    notes = args.notes
    if notes is None and Path(DEFAULT_NOTES).is_file() and Path(args.out) == Path("eval/REPORT.md"):
        notes = DEFAULT_NOTES
    source = args.results
    if args.data:
        from cirn_mj.eval.report import keep_report_data

        print(f"copied {keep_report_data(args.results, args.data)} metrics files to {args.data}")
        source = args.data
    md, png = write_report(source, args.out, notes=notes)
    print(summary_of(source))
    print(f"wrote {md} and {png}")


def _cmd_benchmark(args) -> None:
    from cirn_mj.eval.benchmark import run_benchmark

    run_benchmark(out=args.out, agents=args.agents, suites=args.suites, episodes=args.episodes,
                  report=args.report or Path(args.out) / "REPORT.md", test_set=args.test_set)


def _cmd_reproduce(args) -> None:
    from cirn_mj.eval.reproduce import STAGES, reproduce

    stages = tuple(args.stages.split(",")) if args.stages else None
    for stage in stages or ():
        if stage not in STAGES:
            raise CirnError(f"unknown stage {stage!r}; allowed: {', '.join(STAGES)}")
    timings = reproduce(out=args.out, backend=args.backend, address=args.address,
                        episodes=args.episodes, eval_episodes=args.eval_episodes, suites=args.suites,
                        threads=args.threads, ship=args.ship, **({"stages": stages} if stages else {}))
    for key, value in timings.items():
        print(f"{key}: {value / 60:.1f} min" if isinstance(value, float) else f"{key}: {value}")
