"""The side panel's contents as text: episode summary, step line, the CIRN state as an HTML
heatmap, and the episode picker's filters. Pure functions of records and frames, so they are
tested without a server."""

from __future__ import annotations

import html
from dataclasses import dataclass

import numpy as np

from cirn_mj.eval.records import EpisodeRecord
from cirn_mj.viewer.frames import Frame
from cirn_mj.viewer.observed import GROUND_TRUTH, object_poses_at, record_objects, record_perception
from cirn_mj.viewer.overlay import action_text

ALL = "all"
OUTCOMES = (ALL, "success", "failure")
STATE_COLUMNS = ("h", "s", "xc", "yc", "area")
MAX_PICKER_OPTIONS = 400  # more would make the dropdown slow to open; the filters narrow it


def episode_markdown(record: EpisodeRecord, live: bool = False) -> str:
    outcome = "running" if live else ("**success**" if record.success else f"**failure** ({record.end})")
    spl = "–" if live else f"{record.spl:.2f}"
    run = f"{record.suite} / {record.agent} · " if record.suite or record.agent else ""
    perception = record_perception(record)
    if perception != GROUND_TRUTH:
        run += f"perception `{perception}` · "
    if getattr(record, "poses", None) is not None:
        run += "continuous motion · "
    lines = [f"**Target: {record.target}** in `{record.scene}` ({record.room_type})",
             f"{run}`{record.id}` · {outcome}",
             f"L **{record.L}** · P **{len(record.actions)}** · SPL **{spl}**"]
    if record.error:
        lines.append(f"error: {html.escape(record.error)}")
    return "  \n".join(lines)


def pushed_text(record: EpisodeRecord, step: int) -> str | None:
    """For a physics record (one with object tracks): which objects the agent has pushed by
    `step` and how far each is from where it stood at step 0, on the floor (and by how much it
    turned, from a degree on), e.g. "pushed: GarbageCan_0 0.12 m"; "pushed: nothing yet"
    before the first push. None for a record without tracks."""
    tracks = record_objects(record)
    if not tracks:
        return None
    start, now = object_poses_at(tracks, 0), object_poses_at(tracks, step)
    moved = []
    for body in sorted(tracks):
        (p0, q0), (p1, q1) = start[body], now[body]
        if np.array_equal(p0, p1) and np.array_equal(q0, q1):
            continue
        text = f"{html.escape(body)} {float(np.hypot(*(p1[:2] - p0[:2]))):.2f} m"
        dot = abs(float(q0 @ q1) / float(np.linalg.norm(q0) * np.linalg.norm(q1)))
        turned = np.degrees(2 * np.arccos(min(dot, 1.0)))
        if turned >= 1:
            text += f", turned {turned:.0f}°"
        moved.append(text)
    return "pushed: " + ("; ".join(moved) if moved else "nothing yet")


def step_markdown(record: EpisodeRecord, frame: Frame) -> str:
    p = frame.pose
    sees = "yes" if frame.sees_target else "no"
    text = (f"**Step {frame.step} / {record.steps}** · action: **{action_text(record, frame.step)}**  \n"
            f"pose x {p.x:.2f} y {p.y:.2f} heading {p.heading_deg:.0f}° horizon {p.horizon_deg:.0f}° · "
            f"{len(frame.class_id)} detections · target in reach: {sees}")
    if frame.perception != GROUND_TRUTH:
        spurious = int(frame.false_positive.sum())
        text += (f"  \nobserved through `{frame.perception}`: {len(frame.class_id) - spurious} of "
                 f"{len(frame.truth)} objects seen, {len(frame.missed)} missed (dashed), "
                 f"{spurious} false positive{'s' if spurious != 1 else ''} (cyan, FP)")
    pushed = pushed_text(record, frame.step)
    if pushed is not None:
        text += f"  \n{pushed}"
    return text


def _cell_colour(column: int, value: float) -> str:
    """Heatmap colour: similarity diverging (blue < 0 < red), the rest white to blue."""
    if column == 1:
        v = float(np.clip(value, -1, 1))
        if v >= 0:
            return f"rgba(220,60,40,{0.15 + 0.75 * v:.2f})"
        return f"rgba(40,90,220,{0.15 + 0.75 * -v:.2f})"
    v = float(np.clip(value if column != 4 else np.sqrt(value), 0, 1))
    return f"rgba(40,110,220,{0.08 + 0.8 * v:.2f})"


def state_html(frame: Frame) -> str:
    """The 20 x 5 CIRN state `[h, s, xc, yc, area]` as a compact heatmap table, each
    non-empty row named by its class (the name is not part of the state)."""
    cell = "padding:0 3px;text-align:right;font-family:monospace;font-size:10px;line-height:12px"
    head = "".join(f"<th style='{cell}'>{c}</th>" for c in ("#", "class", *STATE_COLUMNS))
    rows = []
    state, classes = frame.cirn_state
    for r, values in enumerate(state):
        name = classes[r] if r < len(classes) else ""
        weight = "font-weight:bold;" if values[0] > 0 else ""
        cells = "".join(f"<td style='{cell};background:{_cell_colour(c, v)}'>{v:.2f}</td>" if name
                        else f"<td style='{cell};color:#bbb'>0</td>" for c, v in enumerate(values))
        rows.append(f"<tr><td style='{cell};color:#888'>{r}</td>"
                    f"<td style='{cell};text-align:left;{weight}'>{html.escape(name)}</td>{cells}</tr>")
    return (f"<div style='padding:0 10px'><div style='font-size:11px;margin-bottom:2px'>CIRN state "
            f"(20 × 5), rows by similarity to the target</div><table style='border-collapse:collapse'>"
            f"<tr>{head}</tr>" + "".join(rows) + "</table></div>")


@dataclass(frozen=True)
class Filters:
    suite: str = ALL
    agent: str = ALL
    room_type: str = ALL
    target: str = ALL
    outcome: str = ALL

    def keeps(self, r: EpisodeRecord) -> bool:
        return ((self.suite == ALL or r.suite == self.suite) and (self.agent == ALL or r.agent == self.agent)
                and (self.room_type == ALL or r.room_type == self.room_type)
                and (self.target == ALL or r.target == self.target)
                and (self.outcome == ALL or r.success == (self.outcome == "success")))


def filter_choices(records: list[EpisodeRecord]) -> dict[str, tuple[str, ...]]:
    """The options of each filter dropdown: `all` and the values the records have."""
    def values(attr):
        return (ALL, *sorted({getattr(r, attr) for r in records}))
    return {"suite": values("suite"), "agent": values("agent"), "room_type": values("room_type"),
            "target": values("target"), "outcome": OUTCOMES}


def option_label(record: EpisodeRecord) -> str:
    """A picker entry; the key in front keeps entries of different runs apart."""
    outcome = "success" if record.success else "failure"
    return f"{record.key} · {record.target} · {outcome} · L{record.L} P{len(record.actions)}"


def picker_options(records: list[EpisodeRecord], filters: Filters) -> tuple[list[str], int]:
    """Labels of the records the filters keep (at most `MAX_PICKER_OPTIONS`), and how many
    they keep in all."""
    # Labels are unique (viser's dropdown breaks on repeated options): the first record of
    # a key wins, as in `find_episode`.
    labels = list(dict.fromkeys(option_label(r) for r in records if filters.keeps(r)))
    return labels[:MAX_PICKER_OPTIONS], len(labels)
