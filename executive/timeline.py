"""What a mission did, tick by tick, for a person to scrub through: a tick observer.

    timeline = TimelineRecorder(root, pose=services.base.pose)   # records the start (tick 0)
    ... after each tick: timeline.record(tick, sim_time_s) ...
    timeline.finish(outcome.ticks, outcome.sim_time_s)            # statuses after a pre-emption
    doc = timeline.to_json()                                      # executive.timeline_html draws it

Per tick it keeps the robot's pose and only what changed: node statuses and feedback messages,
and blackboard entries whose summary changed. Summaries are short strings (``summarise``), so
the record is JSON-safe whatever a behaviour puts on the blackboard. It also keeps, for the map,
the navigation goal and plan when they change and the surfaces the search inspected, in order.

Cost per tick is bounded: a summary looks at no more than a few items of a long list or dict,
and a value that cannot change in place (a str, a frozen dataclass) is not summarised again
while the same object stays on the blackboard; nor is a list or dict whose length and shown
items (when those cannot change in place themselves) are the same objects as last tick.
"""

from __future__ import annotations

import dataclasses
import enum
import itertools
import math
import re
import time
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np
import py_trees

from executive import blackboard_keys as keys
from executive.messages import Pose2D

TIMELINE_SCHEMA = "errand/timeline/v1"
SUMMARY_LIMIT = 200  # characters of a blackboard entry's summary
MESSAGE_LIMIT = 120  # characters of a feedback message
PLAN_POINTS = 120  # a planned path is kept with at most this many waypoints
_SHOWN_HEAD, _SHOWN_TAIL = 3, 2  # items of a long sequence shown: the first few and the last ones
_MAX_DEPTH = 3

_ADDRESS = re.compile(r" at 0x[0-9a-fA-F]+")  # differs from run to run
_IMMUTABLE_TYPES = (str, bytes, int, float, bool, complex, type(None), tuple, frozenset, enum.Enum, np.generic)


def summarise(value: Any, limit: int = SUMMARY_LIMIT) -> str:
    """A short, JSON-safe description of ``value``; never raises.

    Long sequences and mappings show their length, first and last items (so an append shows);
    numpy arrays their shape and dtype; objects with no repr of their own only their type (no
    memory addresses, so two runs give the same text).
    """
    try:
        text = _render(value, limit, 0)
    except Exception as error:  # a repr that raises, a recursion too deep: say so, do not fail
        try:
            name = type(value).__qualname__
        except Exception:
            name = "object"
        text = f"<{name}: unrepresentable ({type(error).__name__})>"
    return text if len(text) <= limit else text[: limit - 1] + "…"


def _render(value: Any, budget: int, depth: int) -> str:
    budget = max(budget, 12)
    kind = type(value)
    if kind is float:
        return repr(round(value, 4)) if math.isfinite(value) else repr(value)
    if kind is str and len(value) <= budget:
        return repr(value)
    if value is None or kind is bool:
        return repr(value)
    if isinstance(value, enum.Enum):
        return f"{type(value).__name__}.{value.name}"
    if isinstance(value, int):
        text = repr(value)
        return text if len(text) <= budget else f"<int of {len(text)} digits>"
    if isinstance(value, float):
        return repr(round(value, 4)) if math.isfinite(value) else repr(value)
    if isinstance(value, np.ndarray):
        head = f"ndarray{tuple(value.shape)} {value.dtype}"
        if value.size <= 6 and value.dtype.kind in "biuf":
            return f"{head} {_render(value.tolist(), budget - len(head) - 1, depth + 1)}"
        return head
    if isinstance(value, np.generic):
        return _render(value.item(), budget, depth)
    if isinstance(value, str):
        if len(value) > budget:
            return repr(value[:budget]) + "…"
        return repr(value)
    if isinstance(value, (bytes, bytearray)):
        return f"<{len(value)} bytes>"
    if depth >= _MAX_DEPTH:
        return f"<{type(value).__name__}>"
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        names = [f.name for f in dataclasses.fields(value)]
        per_field = max(budget // max(len(names), 1), 12)
        parts = [f"{n}={_render(getattr(value, n, None), per_field, depth + 1)}" for n in names]
        return _joined(f"{type(value).__name__}(", parts, ")", budget)
    if isinstance(value, Mapping):
        return _render_items(value, budget, depth, mapping=True)
    if isinstance(value, (list, tuple, set, frozenset)) or type(value).__name__ == "deque":
        return _render_items(value, budget, depth, mapping=False)
    if type(value).__repr__ is object.__repr__:
        return f"<{type(value).__qualname__}>"
    text = _ADDRESS.sub("", repr(value))
    return text if len(text) <= budget else text[: budget - 1] + "…"


def _render_items(value: Any, budget: int, depth: int, *, mapping: bool) -> str:
    count = len(value)
    if isinstance(value, (set, frozenset)):
        opening, closing = ("{", "}") if count else (f"{type(value).__name__}(", ")")
    elif mapping:
        opening, closing = "{", "}"
    elif isinstance(value, tuple):
        opening, closing = "(", ")"
    else:
        opening, closing = "[", "]"
    items = list(value.items()) if mapping else None
    shown_all = count <= _SHOWN_HEAD + _SHOWN_TAIL + 1
    if shown_all:
        picked = items if items is not None else list(value)
    elif items is not None:
        picked = items[:_SHOWN_HEAD] + [...] + items[-_SHOWN_TAIL:]
    elif isinstance(value, (list, tuple)):
        picked = list(value[:_SHOWN_HEAD]) + [...] + list(value[-_SHOWN_TAIL:])
    else:  # a set or a deque: its first items only
        picked = []
        for item in value:
            if len(picked) == _SHOWN_HEAD + _SHOWN_TAIL:
                break
            picked.append(item)
        picked.append(...)
    per_item = max(budget // max(len(picked), 1), 12)
    parts = []
    for item in picked:
        if item is ...:
            parts.append("…")
        elif mapping:
            k, v = item
            key_text = _render(k, per_item // 2, depth + 1)
            parts.append(f"{key_text}: {_render(v, per_item - len(key_text) - 2, depth + 1)}")
        else:
            parts.append(_render(item, per_item, depth + 1))
    if not shown_all:
        opening = f"{count} items {opening}"
    return _joined(opening, parts, closing, budget)


def _joined(opening: str, parts: list[str], closing: str, budget: int) -> str:
    text = opening + ", ".join(parts) + closing
    return text if len(text) <= budget else text[: budget - 1] + "…"


def _is_stable_type(kind: type) -> bool:
    """True when the summary of a value of type ``kind`` cannot change while the same object stays
    on the blackboard: immutable values, and objects summarised by their type alone."""
    params = getattr(kind, "__dataclass_params__", None)
    if params is not None:
        return bool(params.frozen)
    if issubclass(kind, _IMMUTABLE_TYPES):
        return True
    opaque = kind.__repr__ is object.__repr__ and not issubclass(kind, (Mapping, list, set, np.ndarray))
    return opaque and kind.__name__ != "deque"


_PROBED_TYPES = (list, dict)
_PROBE_DEPTH = 2


class _Shown(tuple):  # type: ignore[type-arg]
    """A probe: the length of a list or dict, then the objects its summary shows."""


def _probe(value: list[Any] | dict[Any, Any], stable: Callable[[type], bool], depth: int = 0) -> _Shown | None:
    """What a summary of the list or dict ``value`` shows: its length and the items it shows (the
    objects themselves, kept alive so a new object cannot take an old one's id; a list or dict
    among them by its own probe); None when a shown item could change unseen, so only a new
    summary can tell."""
    count = len(value)
    if isinstance(value, dict):
        if count <= _SHOWN_HEAD + _SHOWN_TAIL + 1:
            shown = list(itertools.chain.from_iterable(value.items()))
        else:
            shown = [*itertools.chain.from_iterable(itertools.islice(value.items(), _SHOWN_HEAD)),
                     *itertools.chain.from_iterable(itertools.islice(reversed(value.items()), _SHOWN_TAIL))]
    elif count <= _SHOWN_HEAD + _SHOWN_TAIL + 1:
        shown = list(value)
    else:
        shown = [*value[:_SHOWN_HEAD], *value[-_SHOWN_TAIL:]]
    out: list[Any] = [count]
    for item in shown:
        kind = type(item)
        if stable(kind):
            out.append(item)
        elif (kind is list or kind is dict) and depth < _PROBE_DEPTH:
            inner = _probe(item, stable, depth + 1)
            if inner is None:
                return None
            out.append(inner)
        else:
            return None
    return _Shown(out)


def _same_probe(a: _Shown | None, b: _Shown | None) -> bool:
    if a is None or b is None or len(a) != len(b) or a[0] != b[0]:
        return False
    for x, y in zip(a[1:], b[1:]):
        if x is not y and not (type(x) is _Shown and type(y) is _Shown and _same_probe(x, y)):
            return False
    return True


def node_kind(node: py_trees.behaviour.Behaviour) -> str:
    if isinstance(node, py_trees.composites.Sequence):
        return "sequence"
    if isinstance(node, py_trees.composites.Selector):
        return "selector"
    if isinstance(node, py_trees.composites.Parallel):
        return "parallel"
    if isinstance(node, py_trees.decorators.Decorator):
        return "decorator"
    return "leaf"


def _preorder_with_depth(root: py_trees.behaviour.Behaviour) -> list[tuple[py_trees.behaviour.Behaviour, int]]:
    """The order of ``executive.events.preorder`` (so node numbers match events.jsonl), with depths."""
    out: list[tuple[py_trees.behaviour.Behaviour, int]] = []
    stack = [(root, 0)]
    while stack:
        node, depth = stack.pop()
        out.append((node, depth))
        stack.extend((child, depth + 1) for child in reversed(node.children))
    return out


def _xy(value: Any) -> tuple[float, float] | None:
    try:
        x, y = float(value[0]), float(value[1])
    except (TypeError, ValueError, IndexError, KeyError):
        return None
    return (x, y) if math.isfinite(x) and math.isfinite(y) else None


def _pose_row(pose: Any) -> list[float | None] | None:
    try:
        values = [float(pose.x_m), float(pose.y_m), float(pose.yaw_rad)]
    except (AttributeError, TypeError, ValueError):
        return None
    return [round(v, 3) if math.isfinite(v) else None for v in values]


class TimelineRecorder:
    """A tick observer: ``record(tick, sim_time_s)`` after each tick; see the module docstring."""

    def __init__(
        self,
        root: py_trees.behaviour.Behaviour,
        *,
        pose: Callable[[], Pose2D] | None = None,
        period_s: float | None = None,
        summary_limit: int = SUMMARY_LIMIT,
    ) -> None:
        ordered = _preorder_with_depth(root)
        self.nodes = [node for node, _ in ordered]
        self.node_info = [{"name": n.name, "kind": node_kind(n), "depth": d} for n, d in ordered]
        self.pose = pose
        self.period_s = period_s
        self.summary_limit = summary_limit
        self.ticks: list[list[float | None]] = []  # [tick, sim_time_s, x, y, yaw] after each tick
        self.start_row: list[float | None] = [0, 0.0, None, None, None]
        self.status_changes: list[tuple[int, int, str]] = []  # (tick, node, new status)
        self.message_changes: list[tuple[int, int, str]] = []  # (tick, node, feedback message)
        self.blackboard_changes: list[tuple[int, str, str | None]] = []  # (tick, key, summary | None: unset)
        self.inspections: list[tuple[int, str]] = []  # (tick, surface id), in the search's order
        self.goals: list[tuple[int, list[float | None] | None]] = []
        self.plans: list[tuple[int, list[list[float]] | None]] = []
        self.overhead_wall_s = 0.0
        self._statuses: list[Any] = [None] * len(self.nodes)
        self._messages: list[Any] = [""] * len(self.nodes)
        self._values: dict[str, Any] = {}
        self._summaries: dict[str, str] = {}
        self._stable_types: dict[type, bool] = {}
        self._probes: dict[str, _Shown | None] = {}
        self._visited_count = 0
        self._goal: Any = None
        self._plan: Any = None
        started = time.perf_counter()
        self._capture(0)
        pose_row = self._pose()
        self.start_row = [0, 0.0, *pose_row]
        self.overhead_wall_s += time.perf_counter() - started

    def __call__(self, tick: int, sim_time_s: float) -> None:
        self.record(tick, sim_time_s)

    def record(self, tick: int, sim_time_s: float) -> None:
        started = time.perf_counter()
        self.ticks.append([tick, round(sim_time_s, 3), *self._pose()])
        self._capture(tick)
        self.overhead_wall_s += time.perf_counter() - started

    def finish(self, tick: int, sim_time_s: float) -> None:
        """Changes after the last tick (a timeout's or Ctrl-C's pre-emption) go to that tick."""
        started = time.perf_counter()
        if not self.ticks or self.ticks[-1][0] != tick:
            if tick > 0:
                self.ticks.append([tick, round(sim_time_s, 3), *self._pose()])
        self._capture(tick)
        self.overhead_wall_s += time.perf_counter() - started

    @property
    def path_xy(self) -> list[tuple[float, float]]:
        """Where the robot was at the start and after each tick."""
        rows = [self.start_row, *self.ticks]
        return [(float(r[2]), float(r[3])) for r in rows if r[2] is not None and r[3] is not None]

    # ------------------------------------------------------------------ per tick

    def _pose(self) -> list[float | None]:
        if self.pose is None:
            return [None, None, None]
        try:
            row = _pose_row(self.pose())
        except Exception:  # a backend that cannot say where it is this tick: a gap, not a crash
            row = None
        return row if row is not None else [None, None, None]

    def _capture(self, tick: int) -> None:
        statuses, messages = self._statuses, self._messages
        for index, node in enumerate(self.nodes):
            status = node.status
            if status is not statuses[index]:
                statuses[index] = status
                self.status_changes.append((tick, index, status.value))
            message = node.feedback_message
            if message is not messages[index] and message != messages[index]:
                messages[index] = message
                text = message if isinstance(message, str) else summarise(message, MESSAGE_LIMIT)
                if len(text) > MESSAGE_LIMIT:
                    text = text[: MESSAGE_LIMIT - 1] + "…"
                self.message_changes.append((tick, index, text))
        storage = py_trees.blackboard.Blackboard.storage
        values, summaries, probes = self._values, self._summaries, self._probes
        for key, value in storage.items():
            if isinstance(value, _PROBED_TYPES):
                probe = _probe(value, self._is_stable)
                if values.get(key) is value and _same_probe(probe, probes.get(key)):
                    continue
                probes[key] = probe
            elif key in values and values[key] is value and self._is_stable(type(value)):
                continue
            values[key] = value
            text = summarise(value, self.summary_limit)
            if summaries.get(key) != text:
                summaries[key] = text
                self.blackboard_changes.append((tick, key, text))
        if len(values) != len(storage) or any(key not in storage for key in values):
            for key in [k for k in values if k not in storage]:
                del values[key]
                del summaries[key]
                probes.pop(key, None)
                self.blackboard_changes.append((tick, key, None))
        self._track_search(tick, storage)

    def _is_stable(self, kind: type) -> bool:
        known = self._stable_types.get(kind)
        if known is None:
            known = self._stable_types[kind] = _is_stable_type(kind)
        return known

    def _track_search(self, tick: int, storage: Mapping[str, Any]) -> None:
        visited = storage.get(keys.SEARCH_VISITED)
        count = len(visited) if isinstance(visited, (list, tuple)) else 0
        if count > self._visited_count:
            self.inspections.extend((tick, str(surface)) for surface in visited[self._visited_count:count])  # type: ignore[index]
        self._visited_count = count
        goal = storage.get(keys.NAV_GOAL)
        if goal is not self._goal:
            self._goal = goal
            self.goals.append((tick, _pose_row(goal) if goal is not None else None))
        plan = storage.get(keys.NAV_PATH)
        if plan is not self._plan:
            self._plan = plan
            self.plans.append((tick, self._plan_points(plan)))

    @staticmethod
    def _plan_points(plan: Any) -> list[list[float]] | None:
        waypoints = getattr(plan, "waypoints", None)
        if waypoints is None:
            return None
        points = [p for p in (_xy(w) for w in waypoints) if p is not None]
        if len(points) > PLAN_POINTS:
            stride = math.ceil(len(points) / PLAN_POINTS)
            points = points[::stride] + [points[-1]]
        return [[round(x, 2), round(y, 2)] for x, y in points]

    # ------------------------------------------------------------------ output

    def to_json(self) -> dict[str, Any]:
        """JSON-safe: the nodes in preorder (numbers as in events.jsonl), one row per tick, and
        the changes as ``[tick, ...]`` rows; blackboard keys are given by their index in ``keys``."""
        key_names: list[str] = []
        key_index: dict[str, int] = {}
        for _, key, _ in self.blackboard_changes:
            if key not in key_index:
                key_index[key] = len(key_names)
                key_names.append(key)
        return {
            "schema": TIMELINE_SCHEMA,
            "period_s": self.period_s,
            "nodes": self.node_info,
            "start": self.start_row,
            "ticks": self.ticks,
            "status_changes": [list(c) for c in self.status_changes],
            "message_changes": [list(c) for c in self.message_changes],
            "keys": key_names,
            "blackboard_changes": [[t, key_index[k], s] for t, k, s in self.blackboard_changes],
            "inspections": [list(i) for i in self.inspections],
            "goals": [list(g) for g in self.goals],
            "plans": [list(p) for p in self.plans],
            "overhead_wall_s": round(self.overhead_wall_s, 4),
        }
