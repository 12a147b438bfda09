from __future__ import annotations

import json

import py_trees
import pytest
from py_trees.common import Status

from executive.errors import UserInputError
from executive.events import EventRecorder
from executive.requests import ParsedRequest, TaskStep
from executive.tree_render import render_tree
from trees.mission import mission_tree


def counting_tree() -> py_trees.behaviour.Behaviour:
    return py_trees.composites.Sequence(
        name="root",
        memory=True,
        children=[py_trees.behaviours.TickCounter(name="count", duration=2, completion_status=Status.SUCCESS)],
    )


def test_recorder_logs_every_status_change_once() -> None:
    root = counting_tree()
    recorder = EventRecorder(root)
    for tick in range(1, 4):
        root.tick_once()
        recorder.record(tick, tick * 0.1)
    changes = [(e.behaviour, e.old_status, e.new_status) for e in recorder.events]
    assert changes == [
        ("root", "INVALID", "RUNNING"),
        ("count", "INVALID", "RUNNING"),
        ("root", "RUNNING", "SUCCESS"),
        ("count", "RUNNING", "SUCCESS"),
    ]
    lines = [json.loads(line) for line in recorder.events_jsonl().splitlines()]
    assert lines[0]["tick"] == 1 and lines[-1]["tick"] == 3
    assert len(recorder.snapshots) == 2
    assert "--- tick 3" in recorder.snapshots_text()


def test_active_leaf_follows_the_first_running_child_not_the_mapping_beside_it() -> None:
    mission = py_trees.composites.Sequence(name="mission", memory=True, children=[
        py_trees.behaviours.TickCounter(name="drive", duration=3, completion_status=Status.SUCCESS)])
    root = py_trees.composites.Parallel(name="with mapping", policy=py_trees.common.ParallelPolicy.SuccessOnSelected(
        children=[mission]), children=[
        mission, py_trees.behaviours.TickCounter(name="mapping", duration=99, completion_status=Status.SUCCESS)])
    recorder = EventRecorder(root)
    root.tick_once()
    assert recorder.active_leaf() == "drive"  # py_trees' tip() would say "mapping"


def go_to(*targets: str) -> ParsedRequest:
    return ParsedRequest(command="go", level=1, steps=tuple(TaskStep("navigate", t) for t in targets))


def test_mission_tree_has_one_subtree_per_step() -> None:
    root = mission_tree(go_to("kitchen", "office"))
    assert [c.name for c in root.children] == ["Arm in", "Go to kitchen", "Go to office"]


def test_unsupported_action_is_bad_input(monkeypatch: pytest.MonkeyPatch) -> None:
    from trees import mission

    monkeypatch.delitem(mission.SUBTREE_FACTORIES, "search")
    request = ParsedRequest(command="x", level=3, steps=(TaskStep("search", "glass"),))
    with pytest.raises(UserInputError, match="search"):
        mission_tree(request)


def test_a_fetch_becomes_search_approach_and_return_subtrees() -> None:
    steps = (TaskStep("search", "glass"), TaskStep("approach", "glass"), TaskStep("return", "user"))
    root = mission_tree(ParsedRequest(command="find", level=3, steps=steps))
    assert [c.name for c in root.children] == ["Arm in", "Search for glass", "Approach glass", "Return to the user"]


@pytest.mark.parametrize("fmt", ["unicode", "ascii", "dot", "svg"])
def test_render_formats(fmt: str) -> None:
    data = render_tree(mission_tree(go_to("kitchen")), fmt)
    assert b"kitchen" in data
    if fmt == "svg":
        assert data.lstrip().startswith(b"<?xml") or b"<svg" in data


def test_png_is_a_png() -> None:
    assert render_tree(mission_tree(go_to("kitchen")), "png").startswith(b"\x89PNG")


def test_unknown_format_is_bad_input() -> None:
    with pytest.raises(UserInputError):
        render_tree(mission_tree(go_to("kitchen")), "gif")


BTCPP_CONTROL = {"Sequence", "SequenceWithMemory", "ReactiveSequence", "Fallback", "ReactiveFallback", "Parallel"}
BTCPP_BUILTIN_DECORATORS = {"RetryUntilSuccessful", "Inverter", "ForceSuccess", "ForceFailure", "Repeat", "Timeout"}


def test_xml_is_behaviortree_cpp_v4_with_one_tree_per_subtree() -> None:
    from xml.etree import ElementTree as ET

    steps = (TaskStep("navigate", "kitchen"), TaskStep("search", "glass"), TaskStep("approach", "glass"),
             TaskStep("grasp_ready", "glass"), TaskStep("return", "user"))
    root = mission_tree(ParsedRequest(command="go to the kitchen and bring a glass", level=2, steps=steps),
                        mapping=True)
    doc = ET.fromstring(render_tree(root, "xml"))
    assert doc.tag == "root" and doc.get("BTCPP_format") == "4"
    trees = {t.get("ID"): t for t in doc.findall("BehaviorTree")}
    assert doc.get("main_tree_to_execute") in trees
    assert len(trees) == 1 + len(steps)  # the mission and one per step
    main = trees[doc.get("main_tree_to_execute")]
    assert [s.get("ID") for s in main.iter("SubTree")] == [t for t in trees if t != doc.get("main_tree_to_execute")]
    model = doc.find("TreeNodesModel")
    declared = {(n.tag, n.get("ID")) for n in model}
    for tree in trees.values():
        assert len(list(tree)) == 1  # BT.CPP: exactly one root node per tree
        for node in tree.iter():
            if node.tag in {"Action", "Decorator"}:
                assert (node.tag, node.get("ID")) in declared, node.attrib
            elif node.tag not in BTCPP_CONTROL | BTCPP_BUILTIN_DECORATORS | {"BehaviorTree", "SubTree"}:
                raise AssertionError(f"not a BT.CPP node: {node.tag}")
    navigate = next(n for n in model if n.get("ID") == "NavigateTo")
    assert {p.get("name") for p in navigate.findall("input_port")} >= {"nav_goal"}
    assert {p.get("name") for p in navigate.findall("output_port")} >= {"nav_path"}
