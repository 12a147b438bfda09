"""Running one parsed request as a mission tree against a live session, with optional dumps."""

from __future__ import annotations

import json
import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import py_trees

from executive import blackboard_keys as keys
from executive.atomic import write_bytes_atomic, write_text_atomic
from executive.compose import Session
from executive.events import EventRecorder
from executive.messages import OccupancyGrid
from executive.requests import ParsedRequest
from executive.result import mission_result
from executive.runner import RunOutcome, TickRunner
from executive.services import MissionFailure
from executive.timeline import TimelineRecorder
from executive.tree_render import render_tree

TICK_PERIOD_S = 0.1

ProgressCallback = Callable[[int, float, str], None]
TickObserver = Callable[[int, float], None]  # (tick, sim seconds since the start), after each tick


@dataclass(frozen=True)
class MissionMap:
    """The maps as they stood when a mission ended, for the dumps' pictures (a REPL session's map
    moves on with the next command)."""

    grid: OccupancyGrid
    doc: dict[str, Any] | None  # the errand/semantic-map/v1 body; None without one (--places world)

    @classmethod
    def of(cls, session: Session) -> MissionMap:
        smap = session.services.semantic_map
        return cls(grid=session.grid, doc=smap.to_json() if smap is not None else None)


@dataclass
class MissionRun:
    """One mission, kept after it ends: the REPL's ``:tree``, ``:explain`` and ``:dump`` read it."""

    request: ParsedRequest
    root: py_trees.behaviour.Behaviour
    recorder: EventRecorder
    result: dict[str, Any]  # the ``run --json`` object
    explain: str | None  # the search's candidate table, when the mission searched
    timeline: TimelineRecorder | None = None  # pose, statuses, blackboard per tick, when recorded
    map_at_end: MissionMap | None = None  # for map.png and timeline.html


def _mission_failure() -> MissionFailure | None:
    storage = py_trees.blackboard.Blackboard.storage
    value = storage.get(keys.MISSION_FAILURE)
    return value if isinstance(value, MissionFailure) else None


def _search_result() -> dict[str, Any]:
    """visited / found / explain of the search and grasp_ready / gripper_to_object_m of the arm,
    when the mission did those."""
    storage = py_trees.blackboard.Blackboard.storage
    out: dict[str, Any] = {}
    if keys.SEARCH_VISITED in storage:
        out["visited"] = list(storage[keys.SEARCH_VISITED])
        out["inspections"] = dict(storage.get(keys.SEARCH_OUTCOMES) or {})
    found = storage.get(keys.SEARCH_FOUND)
    if found:
        out["found"] = {k: found[k] for k in ("object", "label", "support", "sim_time_s")}
        targets = storage.get(keys.SEARCH_TARGETS) or []
        if len(targets) > 1:  # a need: say which object was chosen, and why
            weight = dict(targets).get(found["label"], 0.0)
            out["choice"] = (f"{found['label']}: it fulfils the need (score {weight:.2f}); any of "
                             f"{', '.join(cls for cls, _ in targets)} would do, and it was the best one "
                             f"in view where the first was seen")
    if keys.GRASP_READY in storage:
        out["grasp_ready"] = bool(storage[keys.GRASP_READY])
        distance = storage.get(keys.GRASP_GRIPPER_TO_OBJECT)
        out["gripper_to_object_m"] = None if distance is None else round(float(distance), 4)
        out["grasp_reason"] = storage.get(keys.GRASP_REASON, "")
    belief = storage.get(keys.SEARCH_BELIEF)
    if belief is not None:
        from executive.search_belief import explain_table

        out["explain"] = explain_table(belief)
    return out


def execute_request(
    request: ParsedRequest,
    session: Session,
    *,
    dump_dir: str | os.PathLike[str] | None = None,
    **options: Any,
) -> dict[str, Any]:
    """Build the mission tree, tick it to the end and return the result object (with "explain"
    when it searched). ``options`` are those of ``run_mission``."""
    run = run_mission(request, session, snapshots=dump_dir is not None, **options)
    if dump_dir is not None:
        write_dumps(Path(dump_dir), run)
    result = dict(run.result)
    if run.explain is not None:
        result["explain"] = run.explain
    return result


def run_mission(
    request: ParsedRequest,
    session: Session,
    *,
    progress: ProgressCallback | None = None,
    max_sim_time_s: float = 900.0,
    should_stop: Callable[[], bool] | None = None,
    strategy: str = "errand",
    seed: int = 0,
    oracle: Callable[[str], str | None] | None = None,
    snapshots: bool = False,
    observers: Sequence[TickObserver] = (),
    timeline: bool | None = None,
) -> MissionRun:
    """Build the mission tree and tick it against the live session until it ends, is cancelled
    (``should_stop``) or runs out of sim time; the session (robot pose, map, memory) carries on.

    ``snapshots`` keeps unicode snapshots of the tree; ``timeline`` (by default as ``snapshots``:
    both are for the dumps) keeps a ``TimelineRecorder`` on the returned run."""
    from trees.mission import MissionOptions, mission_tree

    py_trees.blackboard.Blackboard.clear()
    root = mission_tree(request, mapping=session.services.camera is not None,
                        options=MissionOptions(strategy=strategy, seed=seed, oracle=oracle))
    for node in root.iterate():
        node.setup(services=session.services)
    recorder = EventRecorder(root, snapshots=snapshots)
    timeline_recorder = (TimelineRecorder(root, pose=session.services.base.pose, period_s=TICK_PERIOD_S)
                         if (snapshots if timeline is None else timeline) else None)
    odometer_start = session.services.base.odometer_m
    collisions_start = session.sim.robot_contact_steps

    def on_tick(tick: int, sim_time_s: float) -> None:
        if timeline_recorder is not None:
            timeline_recorder.record(tick, sim_time_s)
        for observer in observers:
            observer(tick, sim_time_s)
        if progress is not None:
            progress(tick, sim_time_s, recorder.active_leaf())

    runner = TickRunner(
        root=root,
        sim=session.sim,
        period_s=TICK_PERIOD_S,
        max_sim_time_s=max_sim_time_s,
        recorder=recorder,
        on_tick=on_tick,
        should_stop=should_stop,
    )
    outcome: RunOutcome = runner.run()
    if timeline_recorder is not None:
        timeline_recorder.finish(outcome.ticks, outcome.sim_time_s)
    session.services.base.stop()
    final_pose = session.services.base.pose()
    room = session.sim.room_at(final_pose.x_m, final_pose.y_m)
    extra = _search_result()
    explain = extra.pop("explain", None)
    result = mission_result(
        request=request,
        outcome=outcome,
        failure=_mission_failure(),
        path_length_m=session.services.base.odometer_m - odometer_start,
        final_pose=final_pose,
        extra={
            **extra,
            # Ground truth, for scoring only: the executive never reads these.
            "room": room,
            "collision_steps": session.sim.robot_contact_steps - collisions_start,
        },
    )
    return MissionRun(request=request, root=root, recorder=recorder, result=result, explain=explain,
                      timeline=timeline_recorder,
                      # the map's JSON costs ~10 ms; only a recorded mission's dumps draw it
                      map_at_end=MissionMap.of(session) if timeline_recorder is not None else None)


def write_dumps(folder: Path, run: MissionRun, *, session: Session | None = None) -> None:
    """tree.svg coloured by final status, snapshots.txt, events.jsonl and result.json; map.png
    (the path driven, the surfaces inspected numbered in order) when the run kept its map (or a
    ``session`` gives one now); timeline.html when it kept a timeline."""
    root, recorder, result = run.root, run.recorder, run.result
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    write_text_atomic(folder / "events.jsonl", recorder.events_jsonl())
    write_text_atomic(folder / "snapshots.txt", recorder.snapshots_text())
    write_text_atomic(folder / "result.json", json.dumps(result, indent=2) + "\n")
    write_bytes_atomic(folder / "tree.dot", render_tree(root, "dot", with_status=True))
    write_bytes_atomic(folder / "tree.svg", render_tree(root, "svg", with_status=True))
    mission_map = run.map_at_end
    if mission_map is None and session is not None:
        mission_map = MissionMap.of(session)
    if mission_map is not None:
        write_bytes_atomic(folder / "map.png", _map_png(run, mission_map))
    if run.timeline is not None:
        from executive.timeline_html import timeline_html

        page = timeline_html(run.timeline.to_json(), grid=mission_map.grid if mission_map else None,
                             map_doc=mission_map.doc if mission_map else None, result=result)
        write_text_atomic(folder / "timeline.html", page)


def _map_png(run: MissionRun, mission_map: MissionMap) -> bytes:
    from perception.map_drawing import draw_semantic_map

    result = run.result
    visited = [str(v) for v in result.get("visited") or []]
    title = f"{result.get('command', '')}: {result.get('status', '')}"
    if "visited" in result:
        title += f", {len(visited)} surface{'' if len(visited) == 1 else 's'} inspected"
    title += f", {float(result.get('path_length_m') or 0.0):.1f} m driven"
    doc = mission_map.doc if mission_map.doc is not None else {"rooms": [], "furniture": [], "objects": []}
    return draw_semantic_map(mission_map.grid, doc, path_xy=run.timeline.path_xy if run.timeline else None,
                             inspected=visited, title=title)
