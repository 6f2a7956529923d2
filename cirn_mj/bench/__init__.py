"""Speed benchmarks (`cirn-mj bench render|env|train|eval|scenes`), one module each.

- `render`: views rendered into detections, against plain MuJoCo and the GL limit;
- `env`: the environment stepping online, cached and vectorised;
- `train`: whole training updates, against the network alone;
- `eval`: agents through the evaluation runner, and a whole suite;
- `scenes`: generating and caching scene sets (one worker, two, Ray), and training over
  thousands of rooms against the 80 canonical ones.
"""

from __future__ import annotations

import os
import statistics


def gl_machine(**extra) -> dict:
    """`provenance.machine()` with the off-screen GL settings a rendering benchmark ran with."""
    from cirn_mj.core.provenance import machine

    return {**machine(), "gl_backend": os.environ.get("MUJOCO_GL"),
            "lp_num_threads": os.environ.get("LP_NUM_THREADS"), **extra}


def median(rows: list[dict], key: str, over: str | None = None) -> float:
    """The median over `rows` (one a scene) of `row[key]`, or of `row[key] / row[over]`."""
    return float(statistics.median(r[key] / r[over] if over else r[key] for r in rows))
