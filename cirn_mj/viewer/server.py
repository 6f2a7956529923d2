"""The episode viewer: a viser server with the room, the episode and a side panel.

`start_server` binds 127.0.0.1 unless told otherwise (viser's own default is every
interface) and refuses a port that is taken instead of silently moving to another one.
`EpisodeViewer` keeps one episode on screen at a time: `open(record)` draws it, the
timeline slider (or playback, or live steps) calls `show_step(k)`. Frames come from a
`RenderThread`, because viser runs GUI callbacks on a pool of threads and OpenGL contexts
belong to one.
"""

from __future__ import annotations

import contextlib
import errno
import io
import socket
import threading
import time

import numpy as np

from cirn_mj.core.errors import CirnError
from cirn_mj.eval.records import RUNNING, EpisodeRecord
from cirn_mj.viewer import panel
from cirn_mj.viewer.frames import RenderThread
from cirn_mj.viewer.observed import object_poses_at, record_objects
from cirn_mj.viewer.overlay import EpisodeOverlay
from cirn_mj.viewer.room import RoomView, opening_camera
from cirn_mj.world.scene import Scene

DEFAULT_HOST = "127.0.0.1"
DEFAULT_PORT = 8080
NO_MATCH = "(no episode matches the filters)"
CHOOSE = "(choose an episode)"

# The arrow keys of a focused slider move the slider only, not the 3D camera as well.
# viser's keyboard camera controls (client/src/CameraControls.tsx) listen on `document` for
# WASD/QE and the arrow keys and let only <input>, <textarea> and <select> targets type in
# peace; a Mantine slider's thumb is a <div role="slider">, so every arrow-key step of the
# timeline also rotated the camera (50 deg/s for as long as the key was down: about 0.6 m of
# camera travel per step in `living_room_test_00`) and asked for redraws until the key came
# up. Without a GPU each redraw is SwiftShader rasterising the whole canvas (about 100 ms
# here, the main thread blocked in the readback), and the step's reply from the server had
# to wait behind those redraws: the median slider step was about 220 ms with the camera
# moving and about 37 ms without (A/B in one process; `cirn-mj bench-view --json` 215 -> 38
# ms back to back, 2-core VM, SwiftShader). viser has no
# setting for this, so the panel carries a listener on <body> (React handles the key on
# #root, below it, first) that stops an arrow keydown from a slider before it reaches
# `document`. Only keydown: a key that went down elsewhere still comes up for the camera.
# An <img> that fails to load runs its onerror, which is how a GUI HTML element (set as
# innerHTML) can run code; a flag keeps it to one listener per page.
SLIDER_KEYS_HTML = (
    '<img alt="" style="display:none" src="data:image/gif;base64,AA" onerror="'
    "if(!window.__cirnSliderKeys){window.__cirnSliderKeys=true;"
    "document.body.addEventListener('keydown',function(e){"
    "if(e.key.indexOf('Arrow')===0&amp;&amp;e.target.closest&amp;&amp;e.target.closest('[role=slider]'))"
    'e.stopPropagation();});}">'
)


def check_port(host: str, port: int) -> None:
    """Fail with one sentence when `host:port` cannot be listened on."""
    if not 0 < port < 65536:
        raise CirnError(f"port {port} is not a TCP port; allowed: 1..65535")
    try:
        family = socket.AF_INET6 if ":" in host else socket.AF_INET
        with socket.socket(family, socket.SOCK_STREAM) as probe:
            # As servers do: a port in TIME_WAIT is free, one with a listener is not.
            probe.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
            probe.bind((host, port))
    except socket.gaierror:
        raise CirnError(f"host {host!r} is not an address of this machine; use e.g. --host 127.0.0.1") from None
    except OSError as error:
        if error.errno == errno.EADDRINUSE:
            raise CirnError(f"port {port} on {host} is already in use; choose another with "
                            f"--port (e.g. --port {port + 1})") from None
        raise CirnError(f"cannot listen on {host}:{port} ({error.strerror}); choose another "
                        "--host or --port") from None


def free_port(host: str = DEFAULT_HOST) -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind((host, 0))
        return s.getsockname()[1]


def start_server(host: str = DEFAULT_HOST, port: int = DEFAULT_PORT):
    """A viser server on exactly `host:port`."""
    check_port(host, port)
    import viser

    with contextlib.redirect_stdout(io.StringIO()):  # viser's banner; the CLI prints the URL
        server = viser.ViserServer(host=host, port=port, label="cirn-mj", verbose=False)
    if server.get_port() != port:  # taken between the check and the bind
        server.stop()
        raise CirnError(f"port {port} on {host} is already in use; choose another with --port")
    return server


def stop_server(server) -> None:
    with contextlib.redirect_stdout(io.StringIO()):  # viser says "Server stopped"
        server.stop()


@contextlib.contextmanager
def loopback_viewer(records: list[EpisodeRecord], live: bool = False):
    """An `EpisodeViewer` of `records` on a free loopback port, closed and stopped on exit:
    yields (viewer, its URL). For the screenshot, the bench and the tests."""
    port = free_port("127.0.0.1")
    server = start_server("127.0.0.1", port)
    try:
        viewer = EpisodeViewer(server, records, live=live)
        try:
            yield viewer, f"http://127.0.0.1:{port}"
        finally:
            viewer.close()
    finally:
        stop_server(server)


class EpisodeViewer:
    """The viewer's state and GUI on `server`: `records` to pick from, one open at a time."""

    def __init__(self, server, records: list[EpisodeRecord], live: bool = False):
        self.server = server
        self.records = list(records)
        self.live = live
        self.frames = RenderThread()
        self.room = RoomView(server)
        self.overlay = EpisodeOverlay(server)
        self.record: EpisodeRecord | None = None
        self.step = 0
        self.last_step_seconds = 0.0  # how long the last show_step took on the server
        self._lock = threading.RLock()
        self._playing = False
        self._closed = threading.Event()
        self._by_label: dict[str, EpisodeRecord] = {}
        self._tracks: tuple[EpisodeRecord | None, dict | None] = (None, None)  # the record's, parsed
        self._build_gui()
        self._refresh_picker()
        self._player = threading.Thread(target=self._play_loop, name="cirn-mj-playback", daemon=True)
        self._player.start()

    # --- GUI ---------------------------------------------------------------------------------

    def _build_gui(self) -> None:
        gui = self.server.gui
        gui.configure_theme(control_width="large", show_logo=False)
        self.g_keys = gui.add_html(SLIDER_KEYS_HTML)
        tabs = gui.add_tab_group()
        with tabs.add_tab("Episode"):
            self.g_episode = gui.add_markdown("No episode open.")
            self.g_slider = gui.add_slider("Step", min=0, max=1, step=1, initial_value=0)
            self.g_buttons = buttons = gui.add_button_group("Playback", ("◀ step", "play / pause", "step ▶"))
            self.g_speed = gui.add_slider("Steps per second", min=1, max=20, step=1, initial_value=4)
            if self.live:
                self.g_follow = gui.add_checkbox("Follow the live episode", initial_value=True)
                self.g_live = gui.add_markdown("")
            self.g_step = gui.add_markdown("")
            self.g_image = gui.add_image(np.full((64, 64, 3), 255, np.uint8),
                                         label="Ego view: boxes with class and similarity to the target")
            self.g_state = gui.add_html("")
        with tabs.add_tab("Pick an episode"):
            choices = panel.filter_choices(self.records)
            self.g_filters = {name: gui.add_dropdown(title, choices[name]) for name, title in
                              (("suite", "Suite"), ("agent", "Agent"), ("room_type", "Room type"),
                               ("target", "Target class"), ("outcome", "Outcome"))}
            self.g_count = gui.add_markdown("")
            self.g_pick = gui.add_dropdown("Episode", (CHOOSE,))
        for dropdown in self.g_filters.values():
            dropdown.on_update(lambda _: self._refresh_picker())

        @self.g_slider.on_update
        def _(event) -> None:
            self.show_step(int(event.target.value))

        @buttons.on_click
        def _(event) -> None:
            clicked = event.target.value
            if clicked == "play / pause":
                self.toggle_play()
            else:
                self.step_by(1 if clicked == "step ▶" else -1)

        @self.g_pick.on_update
        def _(event) -> None:
            record = self._by_label.get(event.target.value)
            if record is not None and (self.record is None or record.key != self.record.key):
                if self.live:
                    self.g_follow.value = False  # the user chose to look elsewhere
                try:
                    self.open(record)
                except CirnError as error:  # a stale record: say so where the user looks
                    self.g_episode.content = f"Cannot show {record.id}: {error}"

    def _refresh_picker(self) -> None:
        with self._lock:
            filters = panel.Filters(**{name: d.value for name, d in self.g_filters.items()})
            labels, total = panel.picker_options(self.records, filters)
            self._by_label = {}
            for r in self.records:
                self._by_label.setdefault(panel.option_label(r), r)
            shown = "" if total <= len(labels) else f" (the first {len(labels)} listed; filter to narrow)"
            self.g_count.content = f"{total} of {len(self.records)} episodes match{shown}"
            current = panel.option_label(self.record) if self.record is not None else None
            if current not in labels:
                # A first entry that is no episode: otherwise the first match would look
                # chosen while another episode is open, and could not be chosen.
                labels = [CHOOSE if labels else NO_MATCH] + labels
            self.g_pick.options = labels
            if current in labels:
                self.g_pick.value = current

    # --- episodes ------------------------------------------------------------------------------

    def _scene(self, record: EpisodeRecord) -> Scene:
        return self.frames.submit(lambda r: r.scene_cache(record.scene).scene).result()

    def open(self, record: EpisodeRecord, step: int = 0) -> None:
        """Show `record` at `step`: room (when the scene changes), path, goals, agent."""
        with self._lock:
            scene = self._scene(record)
            poses = self.frames.poses(record)
            self._object_tracks(record)  # a malformed track is told here, as malformed poses are
            with self.server.atomic():
                if self.room.show(scene):
                    self._frame_cameras(scene)
                self.overlay.show_episode(record, poses, scene)
            self.record = record
            self.g_episode.content = panel.episode_markdown(record, live=record.end == RUNNING)
            self.g_slider.max = max(record.steps, 1)
            self.g_slider.disabled = record.steps == 0
            self._refresh_picker()
            self._set_slider(min(step, record.steps))
        if record.end != RUNNING:
            self.frames.prefetch(record)

    def show_scene(self, scene: Scene) -> None:
        """Only the room, for `cirn-mj view SCENE`."""
        with self._lock:
            if self.room.show(scene):
                self._frame_cameras(scene)
            for widget in (self.g_slider, self.g_buttons, self.g_speed, self.g_step, self.g_image, self.g_state):
                widget.visible = False
            self.g_episode.content = (f"Scene `{scene.name}` ({scene.room_type}): "
                                      f"{len(scene.instances)} objects. No episode to show.")

    def _frame_cameras(self, scene: Scene) -> None:
        view = opening_camera(scene)
        cam = self.server.initial_camera
        cam.position, cam.look_at, cam.fov = view.position, view.look_at, view.fov_rad
        for client in self.server.get_clients().values():
            client.camera.position, client.camera.look_at = view.position, view.look_at

    def _set_slider(self, step: int) -> None:
        if int(self.g_slider.value) == step:
            self.show_step(step)  # assigning an unchanged value calls no callback
        else:
            self.g_slider.value = step  # calls show_step

    def show_step(self, step: int) -> None:
        with self._lock:
            record = self.record
            if record is None or int(self.g_slider.value) != step:
                return  # a newer slider position is already on its way
            start = time.perf_counter()
            frame = self.frames.frame(record, step)
            with self.server.atomic():
                self.room.place(object_poses_at(self._object_tracks(record), step))
                self.overlay.show_step(record, step, frame.pose, frame.rgb)
                self.g_image.image = frame.annotated()
                self.g_step.content = panel.step_markdown(record, frame)
                self.g_state.content = panel.state_html(frame)
            self.step = step
            self.last_step_seconds = time.perf_counter() - start

    def _object_tracks(self, record: EpisodeRecord) -> dict | None:
        """The tracks of the bodies the record's agent pushed (physics motion), parsed once."""
        if self._tracks[0] is not record:
            self._tracks = (record, record_objects(record))
        return self._tracks[1]

    def step_by(self, delta: int) -> None:
        with self._lock:
            if self.record is not None:
                self._set_slider(int(np.clip(self.step + delta, 0, self.record.steps)))

    def toggle_play(self) -> None:
        with self._lock:
            if self.record is not None and not self._playing and self.step >= self.record.steps:
                self._set_slider(0)  # play from the start again
            self._playing = not self._playing

    def _play_loop(self) -> None:
        while not self._closed.wait(1.0 / max(float(self.g_speed.value), 1.0)):
            if not self._playing:
                continue
            with self._lock:
                if self.record is None or self.step >= self.record.steps:
                    self._playing = False
                    continue
                self._set_slider(self.step + 1)

    # --- live episodes -------------------------------------------------------------------------

    def following(self) -> bool:
        return bool(self.live and self.g_follow.value)

    def live_step(self, record: EpisodeRecord) -> None:
        """A running episode took a step: show it, when the user follows the live episode."""
        if not self.following():
            return
        with self._lock:
            if self.record is None or record.key != self.record.key or record.steps == 0:
                self.open(record, step=record.steps)
                return
            self.record = record
            self.overlay.draw_path(self.frames.poses(record), record)
            self.g_episode.content = panel.episode_markdown(record, live=True)
            self.g_slider.max = max(record.steps, 1)
            self.g_slider.disabled = False
            self._set_slider(record.steps)

    def add_record(self, record: EpisodeRecord) -> None:
        """A finished episode: it joins the picker (and replaces its running version)."""
        with self._lock:
            self.records = [r for r in self.records if r.key != record.key] + [record]
            choices = panel.filter_choices(self.records)
            for name, dropdown in self.g_filters.items():
                if tuple(dropdown.options) != choices[name]:
                    dropdown.options = choices[name]
            self._refresh_picker()
            if self.record is not None and self.record.key == record.key:
                self.open(record, step=record.steps)

    def set_live_status(self, text: str) -> None:
        if self.live:
            self.g_live.content = text

    # --- lifetime ------------------------------------------------------------------------------

    def close(self) -> None:
        self._closed.set()
        self.frames.close()


def wait_until_interrupted() -> None:
    """Serve until Ctrl-C (or SIGTERM, which Python turns into the default exit)."""
    try:
        while True:
            time.sleep(3600)
    except KeyboardInterrupt:
        print("cirn-mj view: stopped", flush=True)
