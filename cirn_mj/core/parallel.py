"""Running one job per scene (or per shard of episodes) over the cores or a Ray cluster, with a
progress bar. `map_with_progress` returns results in order; `run_jobs` hands each one over as
soon as it is done, so that a caller can store it at once and a killed run loses only the jobs
in flight."""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from itertools import islice

from tqdm import tqdm

from cirn_mj.core.errors import CirnError, unknown

BACKENDS = ("local", "ray")


def map_with_progress(fn: Callable, jobs: Sequence, desc: str, unit: str = "scene",
                      workers: int | None = None, progress: bool = True) -> list:
    """`[fn(job) for job in jobs]`, in `workers` processes (default: all cores), in order.

    Workers are spawned, not forked: a process that has rendered holds GL/llvmpipe threads,
    and a forked child can block forever on a lock one of them held. `fn` must be a
    module-level function, and scripts calling this need an `if __name__ == "__main__":`.
    """
    workers = workers or min(len(jobs), os.cpu_count() or 1)
    results = []
    with tqdm(total=len(jobs), desc=desc, unit=unit, disable=not progress) as bar:
        if workers <= 1:
            for job in jobs:
                results.append(fn(job))
                bar.update()
        else:
            with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn")) as pool:
                for result in pool.map(fn, jobs):
                    results.append(result)
                    bar.update()
    return results


def run_jobs(fn: Callable, jobs: Sequence, desc: str, unit: str = "scene", backend: str = "local",
             workers: int | None = None, address: str | None = None, progress: bool = True,
             total: int | None = None, initial: int = 0) -> Iterator:
    """`fn(job)` for every job, yielded in the order they finish: in this process
    (`workers=1`), in spawned worker processes, or as Ray tasks (a cluster at `address`, else a
    local instance with `workers` CPUs). The bar counts `total` (default: the jobs) from
    `initial` (work done before), so a resumed run shows the whole job and an honest ETA."""
    if backend not in BACKENDS:
        raise unknown("backend", backend, BACKENDS)
    workers = workers or os.cpu_count() or 1
    if workers < 1:
        raise CirnError(f"--workers must be at least 1, got {workers}")
    session = RaySession(address, workers) if backend == "ray" and jobs else None
    total = len(jobs) + initial if total is None else total
    with tqdm(total=total, initial=initial, desc=desc, unit=unit, disable=not progress,
              dynamic_ncols=True, smoothing=0.1) as bar:
        try:
            if session is not None:
                results = session.imap(fn, jobs)
            elif workers == 1 or len(jobs) <= 1:
                results = (fn(job) for job in jobs)
            else:
                results = _pool_imap(fn, jobs, workers)
            for result in results:
                bar.update()
                yield result
        finally:
            if session is not None:
                session.close()


def _pool_imap(fn: Callable, jobs: Sequence, workers: int) -> Iterator:
    with ProcessPoolExecutor(min(workers, len(jobs)), mp_context=multiprocessing.get_context("spawn")) as pool:
        futures = [pool.submit(fn, job) for job in jobs]
        try:
            for future in as_completed(futures):
                try:
                    yield future.result()
                except BrokenProcessPool:
                    raise CirnError("a worker process died (killed, out of memory or crashed); "
                                    "what finished is kept, so run the same command again to "
                                    "continue") from None
        finally:  # a consumer that stops (or is interrupted) must not wait for the rest
            for future in futures:
                future.cancel()


def _check_reachable(address: str, timeout: float = 3.0) -> None:
    """Fail fast on an address nothing listens at (ray.init would retry for minutes)."""
    import socket

    if address == "auto":
        return
    hostport = address.split("://", 1)[-1]
    host, _, port = hostport.rpartition(":")
    try:
        with socket.create_connection((host or "127.0.0.1", int(port)), timeout=timeout):
            pass
    except (OSError, ValueError) as error:
        raise CirnError(f"cannot connect to Ray at {address!r} ({error}); start a cluster with "
                        "`ray start --head` or check --address") from None


class RaySession:
    """A Ray connection for one command (an evaluation, a scene set's generation): to
    `address`, or a local instance started here with `workers` CPUs. Jobs go out in a
    bounded window (`imap`)."""

    def __init__(self, address: str | None, workers: int):
        try:
            import ray
        except ImportError:
            raise CirnError("--backend ray needs Ray; install cirn-mj[ray] (or pip install ray)") from None
        self.ray, self.started = ray, False
        if ray.is_initialized():
            return
        if address:
            _check_reachable(address)
        try:
            if address:
                ray.init(address=address, log_to_driver=False)
            else:
                ray.init(num_cpus=workers if workers > 1 else None, include_dashboard=False,
                         log_to_driver=False)
        except Exception as error:
            raise CirnError(f"cannot connect to Ray at {address or 'a local instance'!r}: "
                            f"{str(error).splitlines()[0][:200]}") from None
        self.started = True

    def window(self) -> int:
        """How many tasks to keep in flight: twice the cluster's CPUs, so that every CPU has
        a next task queued while a finished one's result travels back."""
        cpus = int(self.ray.cluster_resources().get("CPU", 1))
        return max(2, 2 * cpus)

    def imap(self, fn: Callable, jobs: Sequence, window: int | None = None) -> Iterator:
        """`fn(job)` as one Ray task (one CPU) per job, yielded as they finish. At most
        `window` tasks (default `self.window()`) are submitted at a time, and each finished
        one is replaced before its result is handed over: `ray.wait` looks at the window, not
        at every job, so the bookkeeping is linear in the number of jobs, and a consumer that
        stops leaves at most a window of tasks behind."""
        task = self.ray.remote(num_cpus=1)(fn)
        todo = iter(jobs)
        pending = [task.remote(job) for job in islice(todo, window or self.window())]
        while pending:
            ready, pending = self.ray.wait(pending, num_returns=1)
            pending.extend(task.remote(job) for job in islice(todo, 1))
            yield self.ray.get(ready[0])

    def run(self, fn: Callable, jobs: Sequence, keep: Callable) -> None:
        """`keep(fn(job))` for every job, as Ray tasks finish."""
        for result in self.imap(fn, jobs):
            keep(result)

    def close(self) -> None:
        if self.started:
            self.ray.shutdown()
