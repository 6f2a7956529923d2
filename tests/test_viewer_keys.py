"""The arrow keys of the viewer's timeline slider step the episode and leave the 3D camera
where it is (viser's keyboard camera controls would otherwise turn it on every step); off
the slider the arrow keys still move the camera."""

from __future__ import annotations

import time

import numpy as np
import pytest

from cirn_mj.viewer import browser
from cirn_mj.viewer.bench import random_walk
from cirn_mj.viewer.server import loopback_viewer

from conftest import SCENES

CAMERA = "() => { const c = window.__viserMutable.camera; return [c.position.x, c.position.y, c.position.z]; }"


def camera(page) -> np.ndarray:
    time.sleep(0.4)  # camera-controls eases a move out over a few frames
    return np.array(page.evaluate(CAMERA))


@pytest.mark.browser
def test_slider_arrow_keys_step_the_episode_and_leave_the_camera_alone(scene_cache):
    why = browser.browser_missing()
    if why:
        pytest.skip(why)
    scene_cache(SCENES["bathroom"])
    record = random_walk(SCENES["bathroom"], 6)
    with loopback_viewer([record]) as (viewer, url), browser.headless_chromium() as context:
        viewer.open(record)
        page = browser.open_viewer(context, url)
        browser.wait_for_scene(page)
        page.wait_for_function("() => window.__viserMutable && window.__viserMutable.cameraControl")
        before = camera(page)
        for k in (1, 2, 3):
            browser.move_slider(page, "ArrowRight", k)
        browser.move_slider(page, "ArrowLeft", 2)
        assert viewer.step == 2
        after = camera(page)
        assert np.allclose(before, after, atol=1e-6), f"the camera moved by {after - before}"

        page.evaluate("() => document.activeElement && document.activeElement.blur()")
        page.keyboard.down("ArrowRight")
        time.sleep(0.5)
        page.keyboard.up("ArrowRight")
        moved = np.linalg.norm(camera(page) - after)
        assert moved > 1e-3, "off the slider the arrow keys still turn the camera"
        assert viewer.step == 2
