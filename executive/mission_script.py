"""Mission files: commands with expectations, run in one persistent session, with injected faults.

Usage::

    mission = load_mission("missions/door_blocked.yaml")    # MissionFileError (exit 2) if malformed
    report = run_mission_file(mission, dump_dir=Path("dumps"))
    print(render_summary([report], wall_time_s=...))

A mission file (YAML, schema ``errand/mission/v1``)::

    schema: errand/mission/v1          # optional
    name: kitchen_door_blocked         # optional; the file name by default
    world: seed_apartment              # an embedded world or a world file (relative to this file)
    map: null                          # a semantic map JSON; default: the world's cached map
    seed: 0
    detector: oracle                   # optional: cnn | oracle (default $ERRAND_DETECTOR, else cnn)
    strategy: errand                   # the search order of every step, unless a step says otherwise
    timeout_s: 900                     # each step gives up after this much sim time
    faults:
      - {type: block_door, door: [kitchen, hall], at_s: 0.0}
      - {type: move_object, object: glass_1, to: table_e, at: [0.2, 0.1], before_step: 1}
      - {type: label_noise, prob: 0.2, kinds: [object], steps: [1]}
      - {type: nav_failure, rate: 0.3, failure: timeout, after_s: [0.5, 3.0]}
      - {type: camera_dropout, prob: 0.5, from_s: 0, until_s: 60, mode: stale}
    steps:
      - command: go to the kitchen
        expect: {status: failure, reason_code: unreachable}
      - command: bring me a glass
        expect: {status: success, room: hall, object: glass_1, grasp_ready: true, max_sim_time_s: 120}
      - go to the bedroom                # a bare command: expected to succeed

What each fault does is in ``executive.faults``: ``block_door`` stays blocked from ``at_s`` on;
``move_object`` happens just before step ``before_step``; the other three are active in the steps
listed in ``steps`` (1-based; all by default).

Expectations, each optional, checked against the step's ``run --json`` result:

- ``status``: success | failure (unsaid: success, or failure when ``reason_code`` is given);
  ``reason_code``: the result's (``unreachable``, ``not_found``, ``timeout``, ...);
- ``room``: where the robot ended, by the simulator's ground truth (scoring only): a world room id
  (``hall``) or a room type (``hallway``);
- ``object``: what the search found: its label (``glass``), the map's id (``obj_6``) or the world's
  id (``glass_1``: the true object nearest the found one's mapped position, within 0.3 m);
- ``grasp_ready``: bool; ``max_sim_time_s``: the step took at most this much sim time (and is
  stopped there; ``timeout_s`` is the limit otherwise).

Fault times (``at_s``, ``from_s``, ``until_s``) are mission times: sim seconds since the first
step began. Everything in the file is checked, its commands parsed, before any simulation runs.
"""

from __future__ import annotations

import json
import math
import time
import traceback
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from executive.errors import CommandError, UserInputError
from executive.field_hints import describe as _kind
from executive.field_hints import did_you_mean as _did_you_mean
from executive.faults import (
    DROPOUT_MODES,
    FAULT_TYPES,
    LABEL_KINDS,
    NAV_FAILURES,
    BlockDoor,
    CameraDropout,
    Fault,
    FaultEvent,
    LabelNoise,
    MoveObject,
    NavFailureRate,
)
from executive.requests import ParsedRequest

SCHEMA = "errand/mission/v1"
REPORT_SCHEMA = "errand/mission-report/v1"
STRATEGIES = ("errand", "semantic", "nearest", "tsp", "random", "oracle")
DETECTORS = ("cnn", "oracle")
STATUSES = ("success", "failure")
DEFAULT_TIMEOUT_S = 900.0
FOUND_OBJECT_RADIUS_M = 0.3
_YAML_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)

_TOP_KEYS = ("schema", "name", "world", "map", "seed", "detector", "strategy", "timeout_s", "faults", "steps")
_STEP_KEYS = ("command", "expect", "strategy", "timeout_s")
_EXPECT_KEYS = ("status", "reason_code", "room", "object", "grasp_ready", "max_sim_time_s")
_FAULT_KEYS = {
    "block_door": ("type", "door", "at_s"),
    "move_object": ("type", "object", "to", "at", "before_step"),
    "label_noise": ("type", "prob", "kinds", "steps"),
    "nav_failure": ("type", "rate", "failure", "after_s", "steps"),
    "camera_dropout": ("type", "prob", "from_s", "until_s", "mode", "steps"),
}
_FAULT_REQUIRED = {"block_door": ("door",), "move_object": ("object", "to"), "label_noise": ("prob",),
                   "nav_failure": ("rate",), "camera_dropout": ()}


class MissionFileError(UserInputError):
    """A mission file errand cannot run: ``file``, ``field`` (e.g. "steps[2].expect.status") and why."""

    code = "bad_mission"

    def __init__(self, file: str, field: str, message: str) -> None:
        self.file, self.field, self.reason = file, field, message
        super().__init__(f"{file}: {field}: {message}" if field else f"{file}: {message}")


# ---------------------------------------------------------------- the parsed file


@dataclass(frozen=True, slots=True)
class Expectation:
    status: str | None = None
    reason_code: str | None = None
    room: str | None = None
    object: str | None = None
    grasp_ready: bool | None = None
    max_sim_time_s: float | None = None

    def to_json(self) -> dict[str, Any]:
        return {name: getattr(self, name) for name in _EXPECT_KEYS if getattr(self, name) is not None}


@dataclass(frozen=True, slots=True)
class MissionStep:
    number: int  # 1-based
    command: str
    request: ParsedRequest
    expect: Expectation
    strategy: str
    timeout_s: float


@dataclass(frozen=True, slots=True)
class Mission:
    file: str  # as given on the command line
    name: str
    world: Any  # sim.world_file.World
    map_ref: Path | None
    seed: int
    detector: str | None
    steps: tuple[MissionStep, ...]
    faults: tuple[Fault, ...]


def load_mission(path: str | Path) -> Mission:
    """Read and check a mission file; MissionFileError naming the file and field otherwise."""
    file = str(path)
    source = Path(path)
    if not source.is_file():
        raise MissionFileError(file, "", "no such mission file")
    try:
        text = source.read_text("utf-8")
    except (OSError, UnicodeDecodeError) as error:
        raise MissionFileError(file, "", f"cannot read the file: {error}") from None
    try:
        data = yaml.load(text, Loader=_YAML_LOADER)
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
        problem = getattr(error, "problem", None) or str(error)
        raise MissionFileError(file, "", f"YAML syntax error{where}: {problem}") from None
    return _Reader(file, source.parent).mission(data, default_name=source.stem)


class _Reader:
    """Typed reads of the parsed YAML; every problem is a MissionFileError with its field path."""

    def __init__(self, file: str, folder: Path) -> None:
        self.file, self.folder = file, folder

    def fail(self, field: str, message: str) -> MissionFileError:
        return MissionFileError(self.file, field, message)

    def mapping(self, value: object, field: str, keys: Sequence[str], required: Sequence[str] = ()) -> dict[str, Any]:
        if not isinstance(value, dict):
            raise self.fail(field or "(top level)", f"expected a mapping with keys {', '.join(keys)}, got {_kind(value)}")
        prefix = f"{field}." if field else ""
        for key in value:
            if not isinstance(key, str) or key not in keys:
                name = str(key)
                raise self.fail(f"{prefix}{name}", f"unknown key {name!r}; expected one of: "
                                f"{', '.join(keys)}{_did_you_mean(name, keys)}")
        for key in required:
            if value.get(key) is None:
                raise self.fail(f"{prefix}{key}", "missing required field")
        return value

    def number(self, value: object, field: str, *, minimum: float | None = None, maximum: float | None = None,
               positive: bool = False, infinite: bool = False) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.fail(field, f"expected a number, got {_kind(value)}")
        result = float(value)
        if math.isnan(result) or (math.isinf(result) and not infinite):
            raise self.fail(field, f"expected a finite number, got {value!r}")
        if positive and not result > 0:
            raise self.fail(field, f"expected a number > 0, got {value!r}")
        if minimum is not None and result < minimum or maximum is not None and result > maximum:
            lo = "" if minimum is None else f"{minimum:g}"
            hi = "" if maximum is None else f"{maximum:g}"
            raise self.fail(field, f"expected a number in [{lo}, {hi}], got {value!r}")
        return result

    def integer(self, value: object, field: str, *, minimum: int | None = None) -> int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.fail(field, f"expected a whole number, got {_kind(value)}")
        if minimum is not None and value < minimum:
            raise self.fail(field, f"expected a whole number >= {minimum}, got {value}")
        return value

    def text(self, value: object, field: str) -> str:
        if not isinstance(value, str) or not value.strip():
            raise self.fail(field, f"expected a non-empty string, got {_kind(value)}")
        return value.strip()

    def choice(self, value: object, field: str, options: Sequence[str]) -> str:
        if not isinstance(value, str) or value not in options:
            hint = _did_you_mean(value, options) if isinstance(value, str) else ""
            raise self.fail(field, f"expected one of {', '.join(options)}, got {_kind(value)}{hint}")
        return value

    def boolean(self, value: object, field: str) -> bool:
        if not isinstance(value, bool):
            raise self.fail(field, f"expected true or false, got {_kind(value)}")
        return value

    def items(self, value: object, field: str) -> list[Any]:
        if value is None:
            return []
        if not isinstance(value, list):
            raise self.fail(field, f"expected a list, got {_kind(value)}")
        return value

    def pair(self, value: object, field: str, meaning: str) -> tuple[float, float]:
        if not isinstance(value, list) or len(value) != 2:
            raise self.fail(field, f"expected {meaning}, got {_kind(value)}")
        return (self.number(value[0], f"{field}[0]"), self.number(value[1], f"{field}[1]"))

    def step_list(self, value: object, field: str, count: int) -> tuple[int, ...] | None:
        if value is None:
            return None
        numbers = tuple(self.integer(v, f"{field}[{i}]", minimum=1) for i, v in enumerate(self.items(value, field)))
        for i, n in enumerate(numbers):
            if n > count:
                raise self.fail(f"{field}[{i}]", f"there is no step {n}: the mission has {count} steps")
        return numbers

    # -- sections

    def mission(self, data: object, *, default_name: str) -> Mission:
        top = self.mapping(data, "", _TOP_KEYS, ("steps",))
        if top.get("schema") is not None and top["schema"] != SCHEMA:
            raise self.fail("schema", f"expected {SCHEMA!r}, got {_kind(top['schema'])}")
        name = default_name if top.get("name") is None else self.text(top["name"], "name")
        world = self.world(top.get("world"))
        map_ref = None
        if top.get("map") is not None:
            map_path = self.folder / self.text(top["map"], "map")
            if not map_path.is_file():
                raise self.fail("map", f"no such map file {str(map_path)!r}")
            if map_path.suffix != ".json":
                raise self.fail("map", "expected a semantic map JSON (from `errand map`); missions search and "
                                "fetch, which need the robot's semantic map, not a bare Nav2 grid")
            map_ref = map_path
        seed = 0 if top.get("seed") is None else self.integer(top["seed"], "seed", minimum=0)
        detector = None if top.get("detector") is None else self.choice(top["detector"], "detector", DETECTORS)
        strategy = "errand" if top.get("strategy") is None else self.choice(top["strategy"], "strategy", STRATEGIES)
        timeout = DEFAULT_TIMEOUT_S if top.get("timeout_s") is None else self.number(
            top["timeout_s"], "timeout_s", positive=True)
        entries = self.items(top["steps"], "steps")
        if not entries:
            raise self.fail("steps", "expected at least one step")
        steps = tuple(self.step(entry, n, world, strategy=strategy, timeout_s=timeout)
                      for n, entry in enumerate(entries))
        faults = tuple(self.fault(entry, f"faults[{n}]", world, len(steps))
                       for n, entry in enumerate(self.items(top.get("faults"), "faults")))
        return Mission(file=self.file, name=name, world=world, map_ref=map_ref, seed=seed, detector=detector,
                       steps=steps, faults=faults)

    def world(self, value: object) -> Any:
        from executive.compose import DEFAULT_WORLD
        from sim.world_file import WorldFileError, embedded_world_names, load_world

        ref = DEFAULT_WORLD if value is None else self.text(value, "world")
        target: str | Path = ref if ref in embedded_world_names() else self.folder / ref
        try:
            return load_world(target)
        except WorldFileError as error:
            if ref not in embedded_world_names() and not Path(target).is_file():
                raise self.fail("world", f"{ref!r} is neither an embedded world ({', '.join(embedded_world_names())})"
                                f" nor a world file{_did_you_mean(ref, embedded_world_names())}") from None
            raise self.fail("world", str(error)) from None

    def step(self, entry: object, n: int, world: Any, *, strategy: str, timeout_s: float) -> MissionStep:
        from executive.protocols import UnknownPlaceError
        from knowledge.parser import load_parser
        from sim.world_places import WorldPlaceIndex
        from trees.mission import mission_tree

        field_ = f"steps[{n}]"
        if isinstance(entry, str):  # a bare command, no expectations
            entry = {"command": entry}
        item = self.mapping(entry, field_, _STEP_KEYS, ("command",))
        command = self.text(item["command"], f"{field_}.command")
        places = WorldPlaceIndex(world)
        try:
            request = load_parser().parse(command, places=places.spoken_ids())
            mission_tree(request)  # an action this version cannot do yet
        except CommandError as error:
            raise self.fail(f"{field_}.command", f"{command!r}: {error.message} ({error.code})") from None
        except UserInputError as error:
            raise self.fail(f"{field_}.command", f"{command!r}: {error.message}") from None
        for task in request.steps:
            if task.action == "navigate" and task.target:
                try:
                    places.find(task.target)
                except UnknownPlaceError as error:
                    raise self.fail(f"{field_}.command", f"{command!r}: {error} (world {world.name})") from None
        expect = self.expectation(item.get("expect"), f"{field_}.expect")
        if item.get("strategy") is not None:
            strategy = self.choice(item["strategy"], f"{field_}.strategy", STRATEGIES)
        if item.get("timeout_s") is not None:
            timeout_s = self.number(item["timeout_s"], f"{field_}.timeout_s", positive=True)
        return MissionStep(number=n + 1, command=command, request=request, expect=expect, strategy=strategy,
                           timeout_s=timeout_s)

    def expectation(self, value: object, field_: str) -> Expectation:
        item = self.mapping({} if value is None else value, field_, _EXPECT_KEYS)
        get = item.get
        # Unsaid, a step is expected to succeed; one that names a reason code, to fail with it.
        status = ("failure" if get("reason_code") is not None else "success") if get("status") is None else \
            self.choice(get("status"), f"{field_}.status", STATUSES)
        return Expectation(
            status=status,
            reason_code=None if get("reason_code") is None else self.text(get("reason_code"), f"{field_}.reason_code"),
            room=None if get("room") is None else self.text(get("room"), f"{field_}.room"),
            object=None if get("object") is None else self.text(get("object"), f"{field_}.object"),
            grasp_ready=None if get("grasp_ready") is None else self.boolean(get("grasp_ready"), f"{field_}.grasp_ready"),
            max_sim_time_s=None if get("max_sim_time_s") is None else self.number(
                get("max_sim_time_s"), f"{field_}.max_sim_time_s", positive=True),
        )

    def fault(self, entry: object, field_: str, world: Any, steps: int) -> Fault:
        if not isinstance(entry, dict):
            raise self.fail(field_, f"expected a mapping with a type ({', '.join(FAULT_TYPES)}), got {_kind(entry)}")
        kind = self.choice(entry.get("type"), f"{field_}.type", list(FAULT_TYPES))
        item = self.mapping(entry, field_, _FAULT_KEYS[kind], _FAULT_REQUIRED[kind])
        get = item.get
        if kind == "block_door":
            return self.block_door(item, field_, world)
        if kind == "move_object":
            return self.move_object(item, field_, world, steps)
        step_set = self.step_list(get("steps"), f"{field_}.steps", steps)
        if kind == "label_noise":
            kinds = ("object",) if get("kinds") is None else tuple(
                self.choice(k, f"{field_}.kinds[{i}]", LABEL_KINDS) for i, k in enumerate(self.items(get("kinds"), f"{field_}.kinds")))
            return LabelNoise(prob=self.number(item["prob"], f"{field_}.prob", minimum=0, maximum=1),
                              kinds=kinds, steps=step_set)
        if kind == "nav_failure":
            after = (0.5, 3.0) if get("after_s") is None else self.pair(get("after_s"), f"{field_}.after_s",
                                                                         "[earliest, latest] seconds into a goal")
            if not 0 <= after[0] <= after[1]:
                raise self.fail(f"{field_}.after_s", f"expected 0 <= earliest <= latest, got {list(after)}")
            failure = "timeout" if get("failure") is None else self.choice(get("failure"), f"{field_}.failure",
                                                                             list(NAV_FAILURES))
            return NavFailureRate(rate=self.number(item["rate"], f"{field_}.rate", minimum=0, maximum=1),
                                  failure=failure, after_s=after, steps=step_set)
        start = 0.0 if get("from_s") is None else self.number(get("from_s"), f"{field_}.from_s", minimum=0)
        until = math.inf if get("until_s") is None else self.number(get("until_s"), f"{field_}.until_s", minimum=0)
        if until <= start:
            raise self.fail(f"{field_}.until_s", f"expected a time after from_s ({start:g}), got {until:g}")
        return CameraDropout(
            prob=1.0 if get("prob") is None else self.number(get("prob"), f"{field_}.prob", minimum=0, maximum=1),
            from_s=start, until_s=until,
            mode="stale" if get("mode") is None else self.choice(get("mode"), f"{field_}.mode", DROPOUT_MODES),
            steps=step_set)

    def block_door(self, item: dict[str, Any], field_: str, world: Any) -> BlockDoor:
        from sim.faults import FaultError, door_blocker_fits, find_door

        rooms = item["door"]
        if not isinstance(rooms, list) or len(rooms) != 2 or not all(isinstance(r, str) for r in rooms):
            raise self.fail(f"{field_}.door", f"expected the two room ids the door joins, e.g. [kitchen, hall], "
                            f"got {_kind(rooms)}")
        room_ids = [r.id for r in world.rooms]
        for i, room in enumerate(rooms):
            if room not in room_ids:
                raise self.fail(f"{field_}.door[{i}]", f"unknown room {room!r} in world {world.name}; expected one "
                                f"of: {', '.join(room_ids)}{_did_you_mean(room, room_ids)}")
        try:
            door = find_door(world, (rooms[0], rooms[1]))
        except FaultError as error:
            raise self.fail(f"{field_}.door", str(error)) from None
        if not door_blocker_fits(door):
            raise self.fail(f"{field_}.door", f"the door is {door.width_m:.2f} m wide, too wide for the blocker")
        at = 0.0 if item.get("at_s") is None else self.number(item["at_s"], f"{field_}.at_s", minimum=0)
        return BlockDoor(door=(rooms[0], rooms[1]), at_s=at)

    def move_object(self, item: dict[str, Any], field_: str, world: Any, steps: int) -> MoveObject:
        from sim.catalog_loader import load_catalog
        from sim.world_file import support_surface

        object_ids = [o.id for o in world.objects]
        furniture_ids = [f.id for f in world.furniture]
        obj = self.text(item["object"], f"{field_}.object")
        if obj not in object_ids:
            raise self.fail(f"{field_}.object", f"unknown object {obj!r} in world {world.name}"
                            f"{_did_you_mean(obj, object_ids)}")
        to = self.text(item["to"], f"{field_}.to")
        if to not in furniture_ids:
            raise self.fail(f"{field_}.to", f"unknown furniture {to!r} in world {world.name}; expected one of: "
                            f"{', '.join(furniture_ids)}{_did_you_mean(to, furniture_ids)}")
        at = None
        if item.get("at") is not None:
            at = self.pair(item["at"], f"{field_}.at", "[x, y] in the support's frame")
            catalog = load_catalog()
            surface = support_surface(world.furniture_by_id(to), catalog)
            x0, y0, x1, y1 = catalog.object_types[world.object_by_id(obj).type].footprint_m
            if not (surface.x_min_m <= at[0] + x0 and at[0] + x1 <= surface.x_max_m
                    and surface.y_min_m <= at[1] + y0 and at[1] + y1 <= surface.y_max_m):
                raise self.fail(f"{field_}.at", f"{obj!r} at {list(at)} does not fit on the top of {to!r} (x "
                                f"{surface.x_min_m:.2f}..{surface.x_max_m:.2f}, y {surface.y_min_m:.2f}.."
                                f"{surface.y_max_m:.2f} m in its frame)")
        before = 1 if item.get("before_step") is None else self.integer(item["before_step"], f"{field_}.before_step",
                                                                         minimum=1)
        if before > steps:
            raise self.fail(f"{field_}.before_step", f"there is no step {before}: the mission has {steps} steps")
        return MoveObject(object_id=obj, to=to, at_m=at, before_step=before)


# ---------------------------------------------------------------- checking a step


@dataclass(frozen=True, slots=True)
class Check:
    field: str
    expected: Any
    actual: Any
    ok: bool

    def to_json(self) -> dict[str, Any]:
        return {"field": self.field, "expected": self.expected, "actual": self.actual, "ok": self.ok}

    def explain(self) -> str:
        return f"{self.field}: expected {self.expected!r}, got {self.actual!r}"


def check_step(expect: Expectation, result: dict[str, Any], truth: dict[str, Any]) -> list[Check]:
    """Each expectation against the step's result (and, for room and object, the ground truth)."""
    checks = []
    if expect.status is not None:
        checks.append(Check("status", expect.status, result["status"], result["status"] == expect.status))
    if expect.reason_code is not None:
        actual = result.get("reason_code", "")
        checks.append(Check("reason_code", expect.reason_code, actual, actual == expect.reason_code))
    if expect.room is not None:
        names = {truth.get("room"), truth.get("room_type")} - {None}
        checks.append(Check("room", expect.room, truth.get("room"), expect.room in names))
    if expect.object is not None:
        found = result.get("found") or {}
        names = {found.get("label"), found.get("object"), truth.get("found_world_object")} - {None}
        actual = truth.get("found_world_object") or found.get("label")
        checks.append(Check("object", expect.object, actual, expect.object in names))
    if expect.grasp_ready is not None:
        actual = bool(result.get("grasp_ready"))
        checks.append(Check("grasp_ready", expect.grasp_ready, actual, actual == expect.grasp_ready))
    if expect.max_sim_time_s is not None:
        actual = float(result["sim_time_s"])
        checks.append(Check("max_sim_time_s", expect.max_sim_time_s, actual, actual <= expect.max_sim_time_s + 1e-9))
    return checks


def step_truth(session: Any, result: dict[str, Any]) -> dict[str, Any]:
    """Ground truth for scoring a step (never seen by the executive): the room the robot ended in
    and its type, and the world object the search's find really is."""
    from sim.map_scoring import true_object_positions

    world = session.world
    room = result.get("room")
    truth: dict[str, Any] = {"room": room, "room_type": world.room(room).type if room else None,
                             "found_world_object": None}
    found = result.get("found")
    smap = session.services.semantic_map
    if found and smap is not None:
        try:
            position = smap.object(found["object"]).position_m
        except KeyError:
            return truth
        positions = true_object_positions(session.sim.model, session.sim.data, world)
        best, best_d = None, FOUND_OBJECT_RADIUS_M
        for obj in world.objects:
            x, y, z = positions[obj.id]
            d = math.dist((x, y, z), tuple(float(v) for v in position))
            if d <= best_d:
                best, best_d = obj.id, d
        truth["found_world_object"] = best
    return truth


# ---------------------------------------------------------------- running


@dataclass
class StepReport:
    step: MissionStep
    result: dict[str, Any]
    truth: dict[str, Any]
    checks: list[Check]
    events: list[FaultEvent]
    dump_dir: str | None = None
    error: str | None = None  # the traceback, when the step raised (a bug, not a failed expectation)
    skipped: bool = False  # not run: an earlier step of the mission raised

    @property
    def passed(self) -> bool:
        return self.error is None and not self.skipped and all(c.ok for c in self.checks)

    @property
    def verdict(self) -> str:
        return "ERROR" if self.error else "SKIPPED" if self.skipped else "PASSED" if self.passed else "FAILED"

    def to_json(self) -> dict[str, Any]:
        return {"step": self.step.number, "command": self.step.command, "strategy": self.step.strategy,
                "verdict": self.verdict, "passed": self.passed, "error": self.error,
                "expect": self.step.expect.to_json(),
                "checks": [c.to_json() for c in self.checks], "fault_events": [e.to_json() for e in self.events],
                "truth": self.truth, "dump_dir": self.dump_dir, "result": self.result}


@dataclass
class MissionReport:
    mission: Mission
    detector: str
    steps: list[StepReport] = field(default_factory=list)
    wall_time_s: float = 0.0
    interrupted: bool = False  # Ctrl-C: the running step was cancelled and the rest not run

    @property
    def passed(self) -> bool:
        return all(s.passed for s in self.steps)

    def to_json(self) -> dict[str, Any]:
        m = self.mission
        return {"file": m.file, "name": m.name, "world": m.world.name, "seed": m.seed, "detector": self.detector,
                "map": str(m.map_ref) if m.map_ref else None, "faults": [f.to_json() for f in m.faults],
                "passed": self.passed, "interrupted": self.interrupted, "wall_time_s": round(self.wall_time_s, 3),
                "sim_time_s": round(sum(s.result["sim_time_s"] for s in self.steps), 3),
                "steps": [s.to_json() for s in self.steps]}


def run_mission_file(
    mission: Mission,
    *,
    dump_dir: Path | None = None,
    detector: str | None = None,
    progress: Any = None,
    on_step: Any = None,
) -> MissionReport:
    """Open one session for the mission and run its steps in order, faults injected; ``dump_dir``
    gets ``step_N/`` (tree, events, snapshots, result and faults.jsonl) per step."""
    from executive.atomic import write_text_atomic
    from executive.compose import default_detector, open_session, search_oracle
    from executive.execute import run_mission, write_dumps
    from executive.faults import FaultInjector

    started = time.perf_counter()
    chosen = detector or mission.detector or default_detector()
    try:
        session = open_session(mission.world, map_ref=mission.map_ref, seed=mission.seed, detector=chosen,
                               progress=progress)
    except UserInputError as error:
        raise MissionFileError(mission.file, "map" if mission.map_ref else "world", error.message) from None
    report = MissionReport(mission=mission, detector=chosen)
    injector = FaultInjector(session, mission.faults, seed=mission.seed)
    broken: int | None = None  # the step that raised: the session is in no state to go on
    for step in mission.steps:
        if broken is not None:
            step_report = StepReport(step=step, result=_not_run(f"not run: step {broken} raised"), truth={},
                                     checks=[], events=[], skipped=True)
            report.steps.append(step_report)
            if on_step is not None:
                on_step(report, step_report)
            continue
        limit = step.timeout_s if step.expect.max_sim_time_s is None else min(step.timeout_s, step.expect.max_sim_time_s)
        observers = injector.begin_step(step.number)
        sim_start, wall_start = session.sim.now_s, time.perf_counter()
        try:
            run = run_mission(step.request, session, max_sim_time_s=limit, strategy=step.strategy, seed=mission.seed,
                              oracle=search_oracle(session) if step.strategy == "oracle" else None,
                              snapshots=dump_dir is not None, observers=observers, progress=progress)
        except Exception as error:  # a bug in the executive: reported like pytest's ERROR, the rest skipped
            events = injector.end_step()
            broken = step.number
            result = _not_run(f"{type(error).__name__}: {error}", sim_time_s=session.sim.now_s - sim_start,
                              wall_time_s=time.perf_counter() - wall_start)
            step_report = StepReport(step=step, result=result, truth={}, checks=[], events=events,
                                     error=traceback.format_exc())
            report.steps.append(step_report)
            if on_step is not None:
                on_step(report, step_report)
            continue
        events = injector.end_step()
        result = dict(run.result)
        truth = step_truth(session, result)
        folder = None
        if dump_dir is not None:
            folder = dump_dir / f"step_{step.number}"
            write_dumps(folder, run)
            write_text_atomic(folder / "faults.jsonl", "".join(json.dumps(e.to_json()) + "\n" for e in events))
        step_report = StepReport(step=step, result=result, truth=truth, checks=check_step(step.expect, result, truth),
                                 events=events, dump_dir=None if folder is None else str(folder))
        report.steps.append(step_report)
        if on_step is not None:
            on_step(report, step_report)
        if result.get("reason_code") == "cancelled":  # the tick runner turns Ctrl-C into a cancel
            report.interrupted = True
            break
    report.wall_time_s = time.perf_counter() - started
    return report


def _not_run(reason: str, *, sim_time_s: float = 0.0, wall_time_s: float = 0.0) -> dict[str, Any]:
    return {"status": "error", "reason": reason, "reason_code": "error", "sim_time_s": round(sim_time_s, 3),
            "wall_time_s": round(wall_time_s, 3), "found": None, "grasp_ready": False}


# ---------------------------------------------------------------- what a person sees


def _clip(text: str, width: int) -> str:
    return text if len(text) <= width else text[: width - 1] + "…"


def mission_header(mission: Mission, detector: str) -> str:
    faults = ", ".join(f.kind for f in mission.faults) or "no faults"
    return f"{mission.file}: {mission.name} ({mission.world.name}, seed {mission.seed}, {detector} detector; {faults})"


def step_line(step: StepReport) -> str:
    r = step.result
    outcome = r["status"] + (f" ({r['reason_code']})" if r.get("reason_code") else "")
    verdict = step.verdict
    lines = [f"  step {step.step.number:<2d} {verdict:7s} {_clip(step.step.command, 44):44s} {_clip(outcome, 26):26s} "
             f"sim {r['sim_time_s']:6.1f} s  wall {r['wall_time_s']:5.1f} s"]
    for event in step.events:
        lines.append(f"           {event.source:5s} {event.sim_time_s:6.1f} s  {event.fault}: {event.message}")
    return "\n".join(lines)


def render_summary(reports: Sequence[MissionReport], *, wall_time_s: float, width: int = 96) -> str:
    """The failures in detail, then one pytest-like line: N passed, M failed in T s."""
    steps = [(m, s) for m in reports for s in m.steps]
    bad = [(m, s) for m, s in steps if s.verdict in ("FAILED", "ERROR")]
    lines = []
    for title, verdict in ((" ERRORS ", "ERROR"), (" FAILURES ", "FAILED")):
        shown = [(m, s) for m, s in bad if s.verdict == verdict]
        if not shown:
            continue
        lines.append(title.center(width, "="))
        for mission, step in shown:
            lines.append(f"{mission.mission.file} step {step.step.number}: {step.step.command}")
            if step.error:  # its end: the whole traceback is in the report
                lines.extend(f"    {line}" for line in step.error.rstrip().splitlines()[-7:])
            for check in step.checks:
                if not check.ok:
                    lines.append(f"    {check.explain()}")
            if step.result.get("reason") and not step.error:
                lines.append(f"    reason: {step.result['reason']}")
            if step.dump_dir:
                lines.append(f"    dumps: {step.dump_dir}")
    if bad:
        lines.append(" short test summary info ".center(width, "="))
        for mission, step in bad:
            why = step.result["reason"] if step.error else next(c for c in step.checks if not c.ok).explain()
            lines.append(f"{step.verdict} {mission.mission.file}::step_{step.step.number} - {_clip(why, 120)}")
    tally = {v: sum(1 for _, s in steps if s.verdict == v) for v in ("FAILED", "ERROR", "PASSED", "SKIPPED")}
    words = {"FAILED": "failed", "ERROR": "error", "PASSED": "passed", "SKIPPED": "skipped"}
    counts = ", ".join(f"{n} {words[v]}" for v, n in tally.items() if n) or "no steps"
    sim_total = sum(s.result["sim_time_s"] for m in reports for s in m.steps)
    lines.append(f" {counts} in {wall_time_s:.1f} s wall ({sim_total:.1f} s sim, {len(reports)} mission{'s' if len(reports) != 1 else ''}) "
                 .center(width, "="))
    return "\n".join(lines)


def report_json(reports: Sequence[MissionReport], *, wall_time_s: float) -> dict[str, Any]:
    steps = [s for m in reports for s in m.steps]
    counts = {v.lower(): sum(1 for s in steps if s.verdict == v) for v in ("PASSED", "FAILED", "ERROR", "SKIPPED")}
    return {"schema": REPORT_SCHEMA, "passed": all(m.passed for m in reports), "counts": counts,
            "wall_time_s": round(wall_time_s, 3), "missions": [m.to_json() for m in reports]}
