"""Evaluation (importable as `cirn_mj.eval`)."""
