from __future__ import annotations

import enum
import json
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import py_trees
import pytest
from py_trees.common import Status

from executive.messages import OccupancyGrid, Pose2D
from executive.timeline import SUMMARY_LIMIT, TimelineRecorder, summarise
from executive.timeline_html import read_timeline_data, timeline_html
from perception.map_drawing import draw_semantic_map, inspection_markers


class Colour(enum.Enum):
    RED = "red"


@dataclass
class Mutable:
    name: str
    items: list[int]


class BadRepr:
    def __repr__(self) -> str:
        raise RuntimeError("no repr for you")


class Plain:
    pass


def odd_values() -> list[Any]:
    looped: list[Any] = [1, 2]
    looped.append(looped)
    return [
        None, True, 3, 10**5000, 1.23456789, float("nan"), float("inf"), "x" * 10_000, b"\x00" * 50,
        Colour.RED, np.zeros((480, 640, 3), dtype=np.uint8), np.float64(2.5), np.arange(3), np.array(["a", "b"]),
        list(range(100_000)), {f"k{i}": i for i in range(1000)}, set(range(50)), frozenset(), (1, (2, (3, (4, (5,))))),
        looped, BadRepr(), [BadRepr()], Plain(), Pose2D(1.0, 2.0, 0.5), Mutable("m", list(range(40))), Status.RUNNING,
        lambda: None, object(),
    ]


@pytest.mark.parametrize("value", odd_values(), ids=lambda v: type(v).__name__)
def test_a_summary_is_short_json_safe_text_whatever_the_value(value: Any) -> None:
    text = summarise(value)
    assert isinstance(text, str) and 0 < len(text) <= SUMMARY_LIMIT
    assert json.loads(json.dumps(text)) == text
    assert " at 0x" not in text  # no memory addresses: two runs give the same text


def test_summaries_show_what_a_person_needs() -> None:
    assert summarise(np.zeros((480, 640, 3), dtype=np.uint8)) == "ndarray(480, 640, 3) uint8"
    assert summarise(Pose2D(1.0, 2.0, 0.5)) == "Pose2D(x_m=1.0, y_m=2.0, yaw_rad=0.5)"
    long = summarise(list(range(1000)))
    assert long.startswith("1000 items [0, 1, 2") and long.endswith("998, 999]")  # an append shows
    assert "unrepresentable" in summarise(BadRepr())
    assert summarise(Plain()) == "<Plain>"


def counting_tree() -> py_trees.behaviour.Behaviour:
    return py_trees.composites.Sequence(
        name="root",
        memory=True,
        children=[py_trees.behaviours.TickCounter(name="count", duration=3, completion_status=Status.SUCCESS)],
    )


def test_the_recorder_keeps_only_changes() -> None:
    storage = py_trees.blackboard.Blackboard.storage
    storage["/test/constant"] = "same"
    storage["/test/list"] = [1]
    storage["/test/odd"] = BadRepr()
    storage["/test/nested"] = {"position": [1.0, 2.0]}
    storage["/test/long"] = list(range(1000))
    root = counting_tree()
    poses = iter([Pose2D(0.0, 0.0, 0.0)] + [Pose2D(0.1 * i, 0.0, 0.0) for i in range(1, 5)])
    timeline = TimelineRecorder(root, pose=lambda: next(poses), period_s=0.1)
    for tick in range(1, 5):
        root.tick_once()
        if tick == 2:
            storage["/test/list"].append(2)  # changed in place: still seen
            storage["/test/nested"]["position"][0] = 1.5  # and one level down
            storage["/test/long"][-1] = -1
        if tick == 3:
            del storage["/test/constant"]
        timeline.record(tick, 0.1 * tick)
    timeline.finish(4, 0.4)
    doc = json.loads(json.dumps(timeline.to_json(), allow_nan=False))
    assert len(doc["ticks"]) == 4 and doc["start"][2:] == [0.0, 0.0, 0.0] and doc["ticks"][-1][2] == 0.4
    changes = [(tick, doc["keys"][k], text) for tick, k, text in doc["blackboard_changes"]]
    assert changes == [
        (0, "/test/constant", "'same'"),
        (0, "/test/list", "[1]"),
        (0, "/test/odd", changes[2][2]),
        (0, "/test/nested", "{'position': [1.0, 2.0]}"),
        (0, "/test/long", "1000 items [0, 1, 2, …, 998, 999]"),
        (2, "/test/list", "[1, 2]"),
        (2, "/test/nested", "{'position': [1.5, 2.0]}"),
        (2, "/test/long", "1000 items [0, 1, 2, …, 998, -1]"),
        (3, "/test/constant", None),
    ]
    statuses = [(tick, doc["nodes"][node]["name"], status) for tick, node, status in doc["status_changes"]]
    assert statuses == [(0, "root", "INVALID"), (0, "count", "INVALID"), (1, "root", "RUNNING"),
                        (1, "count", "RUNNING"), (4, "root", "SUCCESS"), (4, "count", "SUCCESS")]
    assert [n["depth"] for n in doc["nodes"]] == [0, 1] and doc["nodes"][0]["kind"] == "sequence"
    assert timeline.path_xy[0] == (0.0, 0.0) and len(timeline.path_xy) == 5


def small_grid() -> OccupancyGrid:
    occupied = np.zeros((40, 60), dtype=bool)
    occupied[0, :] = occupied[-1, :] = occupied[:, 0] = occupied[:, -1] = True
    return OccupancyGrid(occupied=occupied, resolution_m=0.1, origin_m=(0.0, 0.0))


def small_map() -> dict[str, Any]:
    return {
        "rooms": [{"id": "area_0", "label": "kitchen", "confidence": 0.9,
                   "polygon": [[0.1, 0.1], [5.9, 0.1], [5.9, 3.9], [0.1, 3.9]],
                   "mbr": {"center": [3.0, 2.0], "size": [5.8, 3.8], "yaw": 0.0}}],
        "furniture": [{"id": "furn_0", "label": "table", "confidence": 0.9, "room": "area_0",
                       "pose": [1.5, 2.0, 0.0], "size": [1.0, 0.6, 0.75], "seen": 3},
                      {"id": "furn_1", "label": "counter", "confidence": 0.9, "room": "area_0",
                       "pose": [4.5, 1.0, 0.3], "size": [1.2, 0.5, 0.9], "seen": 3}],
        "objects": [{"id": "obj_0", "label": "glass", "confidence": 0.8, "on": "furn_0", "position": [1.5, 2.0, 0.8]}],
    }


def test_the_page_is_self_contained_and_carries_the_data() -> None:
    root = counting_tree()
    storage = py_trees.blackboard.Blackboard.storage
    timeline = TimelineRecorder(root, pose=lambda: Pose2D(1.0, 1.0, 0.0))
    for tick in range(1, 4):
        storage["/test/sneaky"] = f"</script><script>alert({tick})</script> see https://example.org"
        root.tick_once()
        timeline.record(tick, 0.1 * tick)
    result = {"command": "find the <glass>", "status": "success", "ticks": 3, "visited": ["furn_0"]}
    page = timeline_html(timeline.to_json(), grid=small_grid(), map_doc=small_map(), result=result)
    # no external resources: nothing fetched by src/href, no URL outside the embedded data
    assert not re.search(r"""(src|href)\s*=\s*["']?\s*(https?:)?//""", page, re.I)
    outside_data = re.sub(r'<script type="application/json".*?</script>', "", page, flags=re.S)
    assert "http://" not in outside_data and "https://" not in outside_data
    assert page.count("</script>") == 2  # the data's own "</script>" is escaped
    assert "find the &lt;glass&gt;" in page
    data = read_timeline_data(page)
    assert len(data["timeline"]["ticks"]) == 3 and data["result"] == result
    assert data["map"]["grid"]["cols"] == 60 and data["map"]["grid"]["png"]
    assert set(data["map"]["markers"]) == {"furn_0", "furn_1"}


def test_inspected_surfaces_are_numbered_in_order_on_the_png() -> None:
    doc = small_map()
    markers = inspection_markers(doc, ["furn_1", "furn_0", "furn_9", "furn_1"])
    assert [(m.furniture_id, m.text) for m in markers] == [("furn_1", "1,4"), ("furn_0", "2")]
    table = markers[1]
    assert (table.x_m, table.y_m) == pytest.approx((2.0, 2.3))  # the table's top-right corner
    plain = draw_semantic_map(small_grid(), doc, path_xy=[(0.5, 0.5), (2.0, 1.5)])
    numbered = draw_semantic_map(small_grid(), doc, path_xy=[(0.5, 0.5), (2.0, 1.5)], inspected=["furn_1", "furn_0"])
    assert numbered.startswith(b"\x89PNG") and numbered != plain


@pytest.mark.slow
def test_run_dump_dir_writes_the_timeline_and_the_map(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from executive.cli import main

    code = main(["run", "find the stapler", "--json", "--dump-dir", str(tmp_path)])
    result = json.loads(capsys.readouterr().out)
    assert code == 0, result["reason"]
    assert (tmp_path / "map.png").read_bytes().startswith(b"\x89PNG")
    page = (tmp_path / "timeline.html").read_text("utf-8")
    data = read_timeline_data(page)
    timeline = data["timeline"]
    assert len(timeline["ticks"]) == result["ticks"]
    assert [row[0] for row in timeline["ticks"]] == list(range(1, result["ticks"] + 1))
    assert [surface for _, surface in timeline["inspections"]] == result["visited"]
    assert all(surface in data["map"]["markers"] for surface in result["visited"])
    events = [json.loads(line) for line in (tmp_path / "events.jsonl").read_text().splitlines()]
    assert len(timeline["status_changes"]) - len(timeline["nodes"]) == len(events)  # the same changes, plus tick 0
    assert timeline["overhead_wall_s"] < 0.1 * result["wall_time_s"]
