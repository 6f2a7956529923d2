"""`cirn-mj benchmark`, the main job: agents on every suite, tables printed, results written.

The caches of the test scenes are built first (in parallel, once), then each agent runs on
each suite's committed test-class and train-class episodes (`cirn-mj eval`), and a report of
everything is written at the end.
"""

from __future__ import annotations

import time
from pathlib import Path

from cirn_mj.scenegen.prepare import prepare_scenes


def run_benchmark(out: str | Path = "results", agents=("random", "spin", "approach", "ssnet", "cirn"),
                  suites=None, episodes: int | None = None,
                  report: str | Path | None = "results/REPORT.md", test_set: str | None = None) -> dict:
    """Run `agents` on `suites` (default: all six) into `out`; the report goes to `report`
    (None: no report). With `test_set` (e.g. test-400) the suites are evaluated on that scene
    set's test rooms, generated and cached first if they are not yet."""
    from cirn_mj.agents import load_agent_class
    from cirn_mj.agents.learned import shipped_checkpoint
    from cirn_mj.envs.sensors import needs_render
    from cirn_mj.eval.evaluate import EvalRequest, evaluate
    from cirn_mj.eval.runner import agent_sensors
    from cirn_mj.eval.report import load_results, summary_of, write_report
    from cirn_mj.eval.tables import suite_table
    from cirn_mj.tasks import all_suites, load_suite

    started = time.perf_counter()
    # A suite is named as the user named it (a registered name or a suite file's path).
    names = [str(s) for s in suites] if suites else [s.name for s in all_suites()]
    chosen = [load_suite(s).for_test_set(test_set) for s in names]
    # Bad agent names fail before any work; agents that see pixels run online (they are
    # rendered: caches hold no images), the rest cached.
    modes = {agent: "online" if needs_render(agent_sensors(load_agent_class(agent))[0]) else "cached"
             for agent in agents}
    # The caches of the scenes the episodes lie on (loading them also checks their hashes).
    scenes = sorted({e.scene for s in chosen for g in ("test_class", "train_class") for e in s.episodes(g)})
    where = f" on test set {test_set}" if test_set else ""
    print(f"cirn-mj benchmark: {len(agents)} agents x {len(chosen)} suites{where}; navigation caches "
          f"of {len(scenes)} test scenes first")
    prepare_scenes(scenes)
    results, skipped = {}, []
    for given, suite in zip(names, chosen):
        for agent in agents:
            if agent in ("cirn", "ssnet") and not shipped_checkpoint(agent, suite.name).is_file():
                skipped.append(f"{agent} on {suite.name}")
                continue
            metrics = evaluate(EvalRequest(suite=given, agent=agent, episodes=episodes,
                                           test_set=test_set, mode=modes[agent]), out=out)
            results[(suite.name, agent)] = metrics
        print(f"\n## {suite.name}: {suite.title}{where}\n")
        print(suite_table(suite, load_results(out, suite.test_set)[suite.name]))
    if skipped:
        print(f"\nnot run, no shipped checkpoint yet (train with `cirn-mj train ... --ship`): "
              f"{', '.join(skipped)}")
    print(f"\n## Test-class SR (%) at L>=1{where}, the paper's in parentheses\n")
    print(summary_of(out, test_set or "canonical"))
    if report:
        md, png = write_report(out, report)
        print(f"\nwrote {md} and {png}")
    print(f"done in {(time.perf_counter() - started) / 60:.1f} min; results in {out}/")
    return results
