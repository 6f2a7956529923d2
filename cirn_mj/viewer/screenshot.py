"""A screenshot of the viewer on an episode, taken in headless Chromium (the README's picture):

    python -m cirn_mj.viewer.screenshot RESULTS --episode ID [--step K] [-o eval/viewer.png]
"""

from __future__ import annotations

import argparse

from cirn_mj.core.files import atomic_write
from cirn_mj.eval.records import find_episode, load_records
from cirn_mj.viewer import browser
from cirn_mj.viewer.server import loopback_viewer

SIZE = {"width": 1440, "height": 1020}


def screenshot(path: str, episode: str, step: int | None, out: str) -> None:
    records = load_records(path)
    record = find_episode(records, episode)
    step = record.steps * 2 // 3 if step is None else step
    with loopback_viewer(records) as (viewer, url), browser.headless_chromium() as context:
        viewer.open(record, step=step)
        page = context.pages[0]
        page.set_viewport_size(SIZE)
        page.goto(f"{url}/?fixedDpr=1")
        browser.wait_for_step(page, step, 30)
        browser.wait_for_scene(page)
        for toast in page.locator(".mantine-Notification-closeButton").all():
            toast.click()  # "software WebGL" notices: true here, noise in a picture
        browser.settled_canvas(page, wait_s=1.5)
        atomic_write(out, page.screenshot())
    print(f"wrote {out} ({record.key}, step {step})")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("path", help="results folder or episodes.jsonl")
    parser.add_argument("--episode", required=True)
    parser.add_argument("--step", type=int)
    parser.add_argument("-o", "--out", default="eval/viewer.png")
    args = parser.parse_args()
    screenshot(args.path, args.episode, args.step, args.out)


if __name__ == "__main__":
    main()
