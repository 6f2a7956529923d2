"""Running jobs over Ray: a bounded window of tasks in flight, every result handed over."""

from __future__ import annotations

import json

import pytest

from cirn_mj.core.parallel import RaySession


class _CountingRay:
    """Ray's task API as `RaySession.imap` uses it (remote, wait, get), counting what is in
    flight and how many refs each `wait` is given: the scheduling under test is ours."""

    def __init__(self):
        self.in_flight, self.most_in_flight, self.waited = set(), 0, []

    def remote(self, num_cpus):
        def wrap(fn):
            ray = self

            class Task:
                @staticmethod
                def remote(job):
                    ref = (fn(job), len(ray.waited), job)
                    ray.in_flight.add(ref)
                    ray.most_in_flight = max(ray.most_in_flight, len(ray.in_flight))
                    return ref
            return Task
        return wrap

    def wait(self, refs, num_returns):
        self.waited.append(len(refs))
        first = min(refs, key=lambda r: r[2] % 7)  # finish out of order
        self.in_flight.discard(first)  # done: its result waits to be fetched
        return [first], [r for r in refs if r is not first]

    def get(self, ref):
        return ref[0]

    def cluster_resources(self):
        return {"CPU": 3.0}


def _session(ray) -> RaySession:
    session = RaySession.__new__(RaySession)
    session.ray, session.started = ray, False
    return session


def _square(x):
    return x * x


def test_ray_jobs_go_out_in_a_bounded_window_and_all_come_back():
    ray = _CountingRay()
    session = _session(ray)
    assert session.window() == 6  # twice the cluster's CPUs
    results = list(session.imap(_square, range(1000)))
    assert sorted(results) == [x * x for x in range(1000)]
    assert results != sorted(results)  # handed over as they finish
    assert ray.most_in_flight <= 6 and max(ray.waited) <= 6  # linear: the window, not the jobs
    assert len(ray.waited) == 1000
    assert list(_session(_CountingRay()).imap(_square, range(3), window=8)) != []


def test_a_consumer_that_stops_leaves_at_most_a_window_behind():
    ray = _CountingRay()
    results = _session(ray).imap(_square, range(100), window=4)
    next(results)
    assert len(ray.in_flight) == 4  # the finished one was replaced before it was handed over
    assert ray.most_in_flight == 4
    results.close()


@pytest.mark.ray
def test_a_real_local_ray_runs_more_jobs_than_its_window():
    session = RaySession(None, workers=2)
    try:
        # (a function the workers can import: this test module is not on their path)
        assert sorted(session.imap(json.dumps, range(25), window=3)) == sorted(map(str, range(25)))
    finally:
        session.close()
