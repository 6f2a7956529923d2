"""How long generating and caching a whole scene set takes, measured on a sample of it.

    python -m cirn_mj.eval.time_set_generation [--set procedural-10k] [--every 10] [--workers 2]
                                       [--backend local|ray] [--json]

makes every `every`-th room of each room type and split of the set (so the sample has the
set's mix of room types, which differ threefold in cost) with `generate_set`, in a fresh
temporary data folder (nothing in the user's is read or written: every room is made), and
reports the wall time, the rooms per second and the whole set's time at that rate (the set's
rooms over the sample's rate). Unlike `cirn-mj bench scenes`, whose 12 to 24 rooms per case
make the start of the workers and the last room's wait count, a sample of hundreds of rooms
measures the steady rate that a run over thousands sees.
"""

from __future__ import annotations

import argparse
import sys
import time

from cirn_mj.bench.scenes import temporary_data_folder
from cirn_mj.core.errors import CirnError
from cirn_mj.core.provenance import machine
from cirn_mj.eval.script_output import add_output_arguments, print_result
from cirn_mj.scenegen.set_generation import generate_set
from cirn_mj.world.scene_sets import SceneSet, load_scene_set


def time_sample(scene_set: SceneSet | str = "procedural-10k", every: int = 10, workers: int = 2,
                backend: str = "local", progress: bool = True) -> dict:
    """Generate and cache every `every`-th room of each (room type, split) of `scene_set`."""
    if every < 1:
        raise CirnError(f"--every {every} must be at least 1")
    scene_set = load_scene_set(scene_set) if isinstance(scene_set, str) else scene_set
    if scene_set.is_canonical:
        raise CirnError("the canonical set is committed, not generated; name a generated set")
    sample = [room for r in scene_set.ranges
              for room in scene_set.rooms(r.split, r.room_type)[::every]]
    with temporary_data_folder():
        start = time.perf_counter()
        result = generate_set(scene_set, sample, backend=backend, workers=workers,
                              build_cache=True, progress=progress)
        seconds = time.perf_counter() - start
    if result["generated"] != len(sample):
        raise RuntimeError(f"made {result['generated']} of the sample's {len(sample)} rooms")
    total = scene_set.count()
    by_type: dict[str, int] = {}
    for room in sample:
        by_type[room.room_type] = by_type.get(room.room_type, 0) + 1
    return {"set": scene_set.name, "every": every, "sample_rooms": len(sample),
            "sample_by_type": by_type, "workers": workers, "backend": backend,
            "seconds": round(seconds, 1), "rooms_per_s": len(sample) / seconds,
            "generate_s_per_room": result["generate_s_per_room"],
            "cache_s_per_room": result["cache_s_per_room"], "set_rooms": total,
            "set_hours": total * seconds / len(sample) / 3600, "machine": machine()}


def _every(k: int) -> str:
    if k == 1:
        return "every room"
    suffix = "th" if 10 <= k % 100 <= 20 else {1: "st", 2: "nd", 3: "rd"}.get(k % 10, "th")
    return f"every {k}{suffix}"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--set", default="procedural-10k", help="a generated scene set")
    parser.add_argument("--every", type=int, default=10, help="sample every k-th room")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--backend", default="local", help="local or ray")
    add_output_arguments(parser)
    args = parser.parse_args(argv)
    return print_result(lambda: time_sample(args.set, args.every, args.workers, args.backend,
                                            progress=not args.json), args.json, _text,
                        save=args.save, name="set-generation" + ("-ray" if args.backend == "ray" else ""))


def _text(out: dict) -> str:
    return (f"{out['sample_rooms']:,} of {out['set']}'s {out['set_rooms']:,} rooms "
            f"({_every(out['every'])}) in {out['seconds'] / 60:.1f} min on {out['workers']} "
            f"{out['backend']} workers: {out['rooms_per_s']:.3f} rooms/s, the whole set "
            f"{out['set_hours']:.2f} h")

if __name__ == "__main__":
    sys.exit(main())
