"""Records what the tree did: status changes per behaviour and a snapshot at each changing tick."""

from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Any

import py_trees
from py_trees.common import Status


def preorder(root: py_trees.behaviour.Behaviour) -> list[py_trees.behaviour.Behaviour]:
    """Parents before children, children in order (py_trees' iterate() yields children first)."""
    nodes = [root]
    for child in root.children:
        nodes.extend(preorder(child))
    return nodes


@dataclass(frozen=True, slots=True)
class StatusEvent:
    tick: int
    sim_time_s: float
    node: int  # position in depth-first order: stable across runs, unlike py_trees' uuids
    behaviour: str
    old_status: str
    new_status: str
    message: str

    def to_json(self) -> dict[str, Any]:
        return {
            "tick": self.tick,
            "sim_time_s": round(self.sim_time_s, 4),
            "node": self.node,
            "behaviour": self.behaviour,
            "old_status": self.old_status,
            "new_status": self.new_status,
            "message": self.message,
        }


@dataclass(frozen=True, slots=True)
class Snapshot:
    tick: int
    sim_time_s: float
    text: str


class EventRecorder:
    """Call ``record`` after every tick; keeps events and (optionally) unicode snapshots."""

    def __init__(self, root: py_trees.behaviour.Behaviour, *, snapshots: bool = True) -> None:
        self.root = root
        self.nodes = preorder(root)
        self.previous: list[Status] = [n.status for n in self.nodes]
        self.events: list[StatusEvent] = []
        self.snapshots: list[Snapshot] = []
        self.keep_snapshots = snapshots

    def record(self, tick: int, sim_time_s: float) -> list[StatusEvent]:
        changed: list[StatusEvent] = []
        for index, node in enumerate(self.nodes):
            status = node.status
            if status != self.previous[index]:
                changed.append(
                    StatusEvent(
                        tick=tick,
                        sim_time_s=sim_time_s,
                        node=index,
                        behaviour=node.name,
                        old_status=self.previous[index].value,
                        new_status=status.value,
                        message=node.feedback_message,
                    )
                )
                self.previous[index] = status
        if changed:
            self.events.extend(changed)
            if self.keep_snapshots:
                text = py_trees.display.unicode_tree(self.root, show_status=True)
                self.snapshots.append(Snapshot(tick=tick, sim_time_s=sim_time_s, text=text))
        return changed

    def events_jsonl(self) -> str:
        return "".join(json.dumps(e.to_json()) + "\n" for e in self.events)

    def snapshots_text(self) -> str:
        parts = [f"--- tick {s.tick}  sim {s.sim_time_s:.2f} s ---\n{s.text}\n" for s in self.snapshots]
        return "\n".join(parts)

    def active_leaf(self) -> str:
        """The leaf the mission is at: down through the first running child of each node (py_trees'
        ``tip()`` takes a Parallel's last child, which is the mapping beside every mission)."""
        node = self.root
        while node.children:
            running = [c for c in node.children if c.status == Status.RUNNING]
            if not running:
                break
            node = running[0]
        return node.name if node.status == Status.RUNNING or node is not self.root else ""
