"""Driving the viewer in a real headless browser (Playwright + Chromium), for the browser test
and `cirn-mj bench-view`.

Chromium is the system's (Debian's `chromium` package at `/usr/bin/chromium`, launched by
path): Playwright's own browser download needs the network. Without a GPU, Chromium runs
WebGL in software (SwiftShader), which is enough. Pages are opened with `?fixedDpr=1`, so
viser's adaptive resolution does not change the picture between two screenshots.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
import time

import cv2
import numpy as np

from cirn_mj.core.errors import CirnError

CHROMIUM = os.environ.get("CIRN_MJ_CHROMIUM", "/usr/bin/chromium")
CHROMIUM_ARGS = ("--no-sandbox", "--disable-gpu", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--no-first-run",
                 "--enable-unsafe-swiftshader")
VIEWPORT = {"width": 1280, "height": 800}


def browser_missing() -> str | None:
    """Why the browser cannot run here, or None when it can."""
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        return "Playwright is not installed (pip install -e '.[dev]')"
    if not os.access(CHROMIUM, os.X_OK):
        return f"no Chromium at {CHROMIUM} (Debian: apt-get install chromium)"
    return None


@contextlib.contextmanager
def headless_chromium():
    """A Playwright browser context of the system Chromium with a fresh profile."""
    why = browser_missing()
    if why:
        raise CirnError(f"cannot open a headless browser: {why}")
    from playwright.sync_api import sync_playwright

    with tempfile.TemporaryDirectory(prefix="cirn-mj-chromium-") as profile, sync_playwright() as p:
        context = p.chromium.launch_persistent_context(
            profile, executable_path=CHROMIUM, headless=True, args=list(CHROMIUM_ARGS),
            viewport=VIEWPORT)
        try:
            yield context
        finally:
            context.close()


def open_viewer(context, url: str, timeout_s: float = 30.0):
    """A page on the viewer at `url`, once the panel shows step 0 of the episode."""
    page = context.pages[0] if context.pages else context.new_page()
    page.goto(url + ("&" if "?" in url else "?") + "fixedDpr=1")
    wait_for_step(page, 0, timeout_s)
    return page


def wait_for_step(page, step: int, timeout_s: float = 10.0) -> None:
    """Until the panel's step line reads `Step <step> /`."""
    page.get_by_text(f"Step {step} /", exact=False).first.wait_for(timeout=timeout_s * 1000)


def canvas_image(page) -> np.ndarray:
    """(H, W, 3) RGB screenshot of the 3D canvas alone (the largest canvas on the page),
    not the side panel."""
    canvases = page.locator("canvas")
    best, area = None, 0.0
    for k in range(canvases.count()):
        box = canvases.nth(k).bounding_box()
        if box and box["width"] * box["height"] > area:
            best, area = canvases.nth(k), box["width"] * box["height"]
    if best is None:
        raise AssertionError("the page has no canvas")
    png = best.screenshot()
    return cv2.cvtColor(cv2.imdecode(np.frombuffer(png, np.uint8), cv2.IMREAD_COLOR), cv2.COLOR_BGR2RGB)


def left_of_panel(page, image: np.ndarray) -> np.ndarray:
    """The part of a canvas screenshot left of viser's floating panel (which lies over it)."""
    tab = page.get_by_text("Pick an episode")
    panel = tab.first.bounding_box() if tab.count() else None  # a replay has no panel
    if panel is None:
        return image
    return image[:, : max(int(panel["x"]) - 24, 1)]


def scene_coverage(image: np.ndarray) -> float:
    """Share of pixels that are not the (near-white) background: the room and the episode."""
    return float((np.abs(image.astype(np.int16) - 255).max(axis=2) > 40).mean())


def wait_for_scene(page, min_coverage: float = 0.15, timeout_s: float = 30.0) -> np.ndarray:
    """Poll the canvas until the room covers `min_coverage` of it; its last screenshot."""
    deadline = time.monotonic() + timeout_s
    coverage = 0.0
    while True:
        try:
            image = left_of_panel(page, canvas_image(page))
            coverage = scene_coverage(image)
        except AssertionError:  # the page is still loading: no canvas yet
            image = None
        if image is not None and coverage >= min_coverage:
            return image
        if time.monotonic() > deadline:
            raise AssertionError(f"the 3D canvas shows no room after {timeout_s:g} s "
                                 f"(coverage {coverage:.1%})")
        time.sleep(0.2)


def step_slider(page):
    """The thumb of the timeline slider (the first slider of the panel)."""
    return page.get_by_role("slider").first


def move_slider(page, key: str, expected_step: int, timeout_s: float = 10.0) -> float:
    """Press `key` (ArrowRight, End, ...) on the timeline slider and wait until the panel
    shows `expected_step`; the seconds that took in the page, from the key going down to
    the panel's text changing (Playwright's own round trips to a busy browser left out)."""
    page.evaluate(_STEP_PROBE)
    thumb = step_slider(page)
    thumb.focus()
    thumb.press(key)
    wait_for_step(page, expected_step, timeout_s)
    ms = page.evaluate(f"() => window.__cirnStepSeen[{int(expected_step)}] - window.__cirnKeyDown")
    return float(ms) / 1000.0


# Notes when each "Step k /" first appears in the page, and when a key last went down.
_STEP_PROBE = """() => {
  if (window.__cirnStepSeen) return;
  window.__cirnStepSeen = {};
  const note = () => {
    for (const m of document.body.innerText.matchAll(/Step (\\d+) \\//g))
      if (!(m[1] in window.__cirnStepSeen)) window.__cirnStepSeen[m[1]] = performance.now();
  };
  new MutationObserver(note).observe(document.body, {subtree: true, childList: true, characterData: true});
  document.addEventListener("keydown", () => { window.__cirnKeyDown = performance.now(); }, true);
}"""


def settled_canvas(page, wait_s: float = 0.6) -> np.ndarray:
    """A canvas screenshot after the last change has been drawn (viser renders on demand)."""
    time.sleep(wait_s)
    return left_of_panel(page, canvas_image(page))
