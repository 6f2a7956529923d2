"""Running one job per scene over the cores, with a progress bar."""

from __future__ import annotations

import multiprocessing
import os
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor

from tqdm import tqdm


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
