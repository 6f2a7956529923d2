"""Benchmark suites (importable as `cirn_mj.tasks`): one TOML file each in this folder."""

from cirn_mj.tasks.suite import (EVAL_GROUPS, GROUPS, Dataset, Suite, all_suites, available_suites,
                                 load_suite)

__all__ = ["EVAL_GROUPS", "GROUPS", "Dataset", "Suite", "all_suites", "available_suites", "load_suite"]
