"""Shareable replays: an episode as a `.viser` recording, and serving one without Python.

`export_room` writes a scene's room alone. `export_episode` builds the same 3D view as the live viewer (room, path, goals, agent, frustum
with each step's ego frame, a label with the step's action, the objects a physics run's agent
pushed where they were) on a private viser server,
records every step with viser's scene serializer (`get_scene_serializer`, one
`insert_sleep` per step) and writes the bytes. The side panel is not part of a recording
(viser leaves GUI messages out), so the 3D label carries the step and action.

viser's static client is one self-contained `index.html` shipped inside the viser package
(`viser/client/build/`); it replays a recording named by its `playbackPath` URL parameter.
Any static file server does: put `index.html` and `episode.viser` in one folder and open
`index.html?playbackPath=episode.viser`. `serve_recording` does exactly that on this machine.
"""

from __future__ import annotations

import functools
import http.server
import shutil
import tempfile
from pathlib import Path

from cirn_mj.core.errors import CirnError
from cirn_mj.core.files import atomic_write
from cirn_mj.eval.records import EpisodeRecord
from cirn_mj.viewer.frames import FrameRenderer
from cirn_mj.viewer.observed import object_poses_at, record_objects
from cirn_mj.viewer.overlay import EpisodeOverlay
from cirn_mj.viewer.room import RoomView, opening_camera
from cirn_mj.viewer.server import DEFAULT_HOST, check_port, free_port, start_server, stop_server

RECORDING_NAME = "episode.viser"


def static_client() -> Path:
    """viser's built static client (one HTML file)."""
    import viser

    index = Path(viser.__file__).parent / "client" / "build" / "index.html"
    if not index.is_file():
        raise CirnError(f"viser's static client is missing ({index}); reinstall viser from PyPI, "
                        "whose wheels ship it")
    return index


def _check_out(out: str | Path) -> Path:
    out = Path(out)
    if out.suffix != ".viser":
        raise CirnError(f"--export {str(out)!r} must end in .viser")
    return out


def _private_room(scene) -> tuple[object, RoomView]:
    """A private viser server (only the recording is kept) showing `scene` from the opening
    camera, as the viewer opens it (a replay has no side panel), and its room."""
    server = start_server(DEFAULT_HOST, free_port())
    room = RoomView(server)
    room.show(scene)
    view = opening_camera(scene, pan_right=0.0)
    cam = server.initial_camera
    cam.position, cam.look_at, cam.fov = view.position, view.look_at, view.fov_rad
    return server, room


def export_episode(record: EpisodeRecord, out: str | Path, fps: float = 4.0) -> Path:
    """Write `record` as a `.viser` recording at `fps` steps per second."""
    out = _check_out(out)
    renderer = FrameRenderer()
    server = None
    try:
        scene = renderer.scene_cache(record.scene).scene
        poses = renderer.poses(record)
        tracks = record_objects(record)  # pushed bodies (physics motion) move with the steps
        server, room = _private_room(scene)
        overlay = EpisodeOverlay(server)
        overlay.show_episode(record, poses, scene)
        room.place(object_poses_at(tracks, 0))
        overlay.show_step(record, 0, poses[0], renderer.frame(record, 0).rgb)
        server.flush()
        recording = server.get_scene_serializer()
        for step in range(1, record.steps + 1):
            recording.insert_sleep(1.0 / fps)
            room.place(object_poses_at(tracks, step))
            overlay.show_step(record, step, poses[step], renderer.frame(record, step).rgb)
            server.flush()
        recording.insert_sleep(1.0 / fps)  # the last step stays on screen before the loop
        data = recording.serialize()
    finally:
        if server is not None:
            stop_server(server)
        renderer.close()
    return atomic_write(out, data)


def export_room(scene, out: str | Path) -> Path:
    """Write a scene's room (no episode) as a one-frame `.viser` recording."""
    out = _check_out(out)
    server, _ = _private_room(scene)
    try:
        server.flush()
        recording = server.get_scene_serializer()
        recording.insert_sleep(1.0)
        data = recording.serialize()
    finally:
        stop_server(server)
    return atomic_write(out, data)


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, format, *args) -> None:  # one line per request is noise here
        pass


def serve_recording(path: str | Path, host: str = DEFAULT_HOST, port: int = 8080) -> None:
    """Serve viser's static client and the recording at `path` until Ctrl-C."""
    path = Path(path)
    if not path.is_file():
        raise CirnError(f"recording {str(path)!r} does not exist; write one with "
                        "`cirn-mj view RESULTS --episode ID --export OUT.viser`")
    check_port(host, port)
    with tempfile.TemporaryDirectory(prefix="cirn-mj-viser-") as folder:
        shutil.copy(static_client(), Path(folder) / "index.html")
        (Path(folder) / RECORDING_NAME).symlink_to(path.resolve())
        handler = functools.partial(_QuietHandler, directory=folder)
        with http.server.ThreadingHTTPServer((host, port), handler) as httpd:
            print(f"cirn-mj view: replaying {path} at http://{host}:{port}/index.html?playbackPath="
                  f"{RECORDING_NAME} (Ctrl-C to stop)", flush=True)
            try:
                httpd.serve_forever()
            except KeyboardInterrupt:
                print("cirn-mj view: stopped", flush=True)
