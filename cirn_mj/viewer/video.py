"""Episode videos: the ego view with its boxes beside a top-down map, one frame per step.

Written with OpenCV's `VideoWriter` in a codec that a browser's `<video>` plays:
- `.mp4`: H.264 (`avc1`) where OpenCV's FFmpeg can encode it, else VP9 in MP4 (`vp09`),
  which Chrome, Firefox and Edge play (the opencv-python wheels carry no H.264 encoder, so
  VP9 is what they write);
- `.webm`: VP9.
The file is written beside its destination and renamed into place when complete.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from pathlib import Path

import cv2
import numpy as np

from cirn_mj.core.errors import CirnError
from cirn_mj.eval.records import EpisodeRecord
from cirn_mj.viewer.frames import ANNOTATION_SCALE, FrameRenderer
from cirn_mj.viewer.observed import GROUND_TRUTH, record_objects, record_perception
from cirn_mj.viewer.overlay import action_text
from cirn_mj.viewer.topdown import RoomMap

CODECS = {".mp4": (("avc1", "H.264"), ("vp09", "VP9")), ".webm": (("VP90", "VP9"),)}
CAPTION_HEIGHT = 64


@contextlib.contextmanager
def _quiet_stderr():
    """FFmpeg reports each encoder it cannot open on stderr (fd 2), past Python's reach."""
    try:
        saved = os.dup(2)
    except OSError:
        yield
        return
    try:
        with open(os.devnull, "wb") as null:
            os.dup2(null.fileno(), 2)
            yield
    finally:
        os.dup2(saved, 2)
        os.close(saved)


def open_writer(path: Path, fps: float, size: tuple[int, int]) -> tuple[cv2.VideoWriter, str]:
    """A `VideoWriter` for `path` in the first codec of its container that opens."""
    choices = CODECS.get(path.suffix.lower())
    if choices is None:
        raise CirnError(f"video file {str(path)!r} must end in .mp4 or .webm (codecs a browser plays)")
    for fourcc, name in choices:
        with _quiet_stderr():
            writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*fourcc), fps, size)
        if writer.isOpened():
            return writer, f"{name} ({fourcc})"
        writer.release()
    names = ", ".join(n for _, n in choices)
    raise CirnError(f"OpenCV here cannot encode {names} for {path.suffix} files; try -o with "
                    f"{'.webm' if path.suffix == '.mp4' else '.mp4'}")


def _caption(record: EpisodeRecord, step: int, width: int) -> np.ndarray:
    bar = np.full((CAPTION_HEIGHT, width, 3), 30, dtype=np.uint8)
    outcome = "success" if record.success else f"failure ({record.end})"
    perception = record_perception(record)
    seen = "" if perception == GROUND_TRUTH else f" | perception {perception}"
    lines = (f"target {record.target} in {record.scene} | {record.suite}/{record.agent} {record.id}{seen}",
             f"step {step}/{record.steps}: {action_text(record, step)} | L {record.L} P {record.P} | {outcome}")
    for k, text in enumerate(lines):
        cv2.putText(bar, text, (10, 25 + 28 * k), cv2.FONT_HERSHEY_SIMPLEX, 0.65, (240, 240, 240), 1,
                    cv2.LINE_AA)
    return bar


def video_frames(record: EpisodeRecord, renderer: FrameRenderer):
    """RGB frames of the video, one per step: ego view | map (a physics run's pushed objects
    where they were at the step), caption below."""
    scene = renderer.scene_cache(record.scene).scene
    poses = renderer.poses(record)
    room = RoomMap(scene, record.target, size=renderer.size * ANNOTATION_SCALE,
                   tracks=record_objects(record))
    for step in range(record.steps + 1):
        ego = renderer.frame(record, step).annotated()
        top = np.concatenate([ego, room.draw(poses, step)], axis=1)
        yield np.concatenate([top, _caption(record, step, top.shape[1])], axis=0)


def write_video(record: EpisodeRecord, out: str | Path, fps: float = 4.0,
                renderer: FrameRenderer | None = None) -> tuple[Path, str]:
    """Write the episode's video to `out`; returns the path and the codec used."""
    if not fps > 0:
        raise CirnError(f"--fps must be positive, got {fps:g}")
    out = Path(out)
    if out.suffix.lower() not in CODECS:
        raise CirnError(f"video file {str(out)!r} must end in .mp4 or .webm (codecs a browser plays)")
    out.parent.mkdir(parents=True, exist_ok=True)
    own = renderer is None
    renderer = renderer or FrameRenderer()
    fd, tmp_name = tempfile.mkstemp(dir=out.parent, prefix=f".{out.stem}.", suffix=out.suffix)
    os.close(fd)
    tmp = Path(tmp_name)
    try:
        writer = None
        for frame in video_frames(record, renderer):
            if writer is None:
                writer, codec = open_writer(tmp, fps, (frame.shape[1], frame.shape[0]))
            writer.write(cv2.cvtColor(frame, cv2.COLOR_RGB2BGR))
        writer.release()
        os.chmod(tmp, 0o644)
        os.replace(tmp, out)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    finally:
        if own:
            renderer.close()
    renderer.forget(record)
    return out, codec


def write_failure_videos(records: list[EpisodeRecord], folder: str | Path, fps: float = 4.0) -> list[Path]:
    """One `.mp4` per failed episode in `folder`, named `<suite>_<agent>_<id>.mp4`."""
    folder = Path(folder)
    if folder.suffix in CODECS:
        raise CirnError(f"with --all-failures, --out is a folder for the videos, not {str(folder)!r}")
    failed = [r for r in records if not r.success]
    renderer = FrameRenderer()
    try:
        return [write_video(r, folder / f"{r.suite}_{r.agent}_{r.id}.mp4", fps, renderer)[0] for r in failed]
    finally:
        renderer.close()
