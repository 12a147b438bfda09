"""The REPL's machinery: one live simulation kept across commands, one line at a time.

    repl = ReplSession(ReplOptions(world="seed_apartment", detector="oracle"))
    reply = repl.execute("go to the kitchen")      # a mission; the robot stays where it ended
    reply = repl.execute(":where")                 # meta-commands start with ':'
    print(reply.text)

No terminal is involved: the prompt front end (``repl_cli``), the soak benchmark and the tests all
drive ``execute``. Everything a person can cause (a command errand does not understand, a place
the robot's map does not hold, a file it cannot write) comes back as a Reply with ``kind ==
"error"`` and one ``errand: ...`` line; an exception that escapes ``execute`` is a bug.
``should_stop`` is polled every tick, which is how Ctrl-C cancels a mission: the runner then
pre-empts every running behaviour, whose terminate cancels the base and arm goals.
"""

from __future__ import annotations

import difflib
import math
import os
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import py_trees

from executive import blackboard_keys as keys
from executive.compose import Session, open_session, search_oracle
from executive.errors import ErrandError, UserInputError
from executive.execute import MissionRun, ProgressCallback, run_mission, write_dumps
from executive.messages import Place
from executive.place_lookup import normalise_place_name
from executive.protocols import UnknownPlaceError

META_COMMANDS: dict[str, tuple[str, str]] = {  # name -> (arguments, what it does)
    ":help": ("", "this list"),
    ":tree": ("", "the tree of the last mission, with each behaviour's status"),
    ":explain": ("", "the candidate table of the last search: why it looked where it did"),
    ":where": ("", "the robot's pose and the room it is in, by its own map"),
    ":map": ("[FILE.png]", "what the map holds; with FILE.png, draw it"),
    ":save": ("MAP.json", "save the semantic map (MAP.yaml and MAP.pgm beside it)"),
    ":dump": ("DIR", "write the last mission's tree, snapshots, events and result into DIR"),
    ":reset": ("", "a fresh session: the robot back at its start, the memory fresh"),
    ":quit": ("", "leave (Ctrl-D does too)"),
}
# Words a person types without thinking of the colon; none of them is a robot command.
BARE_ALIASES = {"help": ":help", "quit": ":quit", "exit": ":quit", ":q": ":quit", ":exit": ":quit", ":h": ":help",
                ":?": ":help"}
NEAR_FURNITURE_M = 1.5  # ``:where`` names furniture the robot stands beside, not across the room


@dataclass(frozen=True, slots=True)
class ReplOptions:
    """How sessions are opened (again on ``:reset``) and missions run; see ``errand repl --help``."""

    world: str | None = None
    map_ref: str | None = None
    seed: int = 0
    detector: str | None = None
    strategy: str = "errand"
    max_sim_time_s: float = 900.0


@dataclass(frozen=True, slots=True)
class Reply:
    """What one line produced. ``code``: for a mission "success" or its reason code ("cancelled",
    "timeout", "no_path", ...); for an error the error's code ("UNKNOWN_ACTION", "unknown_place")."""

    text: str
    kind: str  # "mission" | "meta" | "error" | "empty" | "quit"
    code: str = ""

    @property
    def error(self) -> bool:
        return self.kind == "error"

    @property
    def quit(self) -> bool:
        return self.kind == "quit"


def _error(message: str, code: str) -> Reply:
    return Reply(text=f"errand: {message}", kind="error", code=code)


@dataclass
class _Last:
    """What the REPL keeps of past missions for the meta-commands."""

    run: MissionRun | None = None
    explain: tuple[str, str] | None = None  # (command, candidate table) of the last mission that searched
    path_xy: list[tuple[float, float]] = field(default_factory=list)  # where the last mission took frames


class ReplSession:
    """A live Session plus what the meta-commands need; ``execute`` runs one line."""

    def __init__(self, options: ReplOptions = ReplOptions(), *, progress: Any = None) -> None:
        from knowledge.parser import load_parser

        self.options = options
        self.parser = load_parser()
        self.session = self._open(progress)
        self.last = _Last()
        self.missions = 0
        self._vocabulary: list[str] | None = None

    def _open(self, progress: Any = None) -> Session:
        o = self.options
        session = open_session(o.world, map_ref=o.map_ref, seed=o.seed, detector=o.detector, progress=progress)
        services = session.services
        self._start_odometer_m = services.base.odometer_m
        self._places_version: object = None
        return session

    def _follow_the_map(self) -> None:
        """The parser's place names and the completion words, again when the map has changed."""
        version = getattr(self.session.services.places, "version", 0)
        if version != self._places_version:
            self._spoken_places = _spoken_places(self.session)
            self._vocabulary = None
            self._places_version = version

    # ---------------------------------------------------------------- one line

    def execute(self, line: str, *, should_stop: Callable[[], bool] | None = None,
                progress: ProgressCallback | None = None) -> Reply:
        """Run one line: a meta-command, or plain English as a mission (see the module docstring)."""
        text = line.strip()
        if not text or text.startswith("#"):  # a blank line or a comment in a script
            return Reply(text="", kind="empty")
        head, _, argument = text.partition(" ")
        name = head.lower()
        if name.startswith(":") or not argument:  # "help me find my keys" stays a command
            name = BARE_ALIASES.get(name, name)
        try:
            if name.startswith(":"):
                return self._meta(name, _unquote(argument.strip()))
            return self._mission(text, should_stop=should_stop, progress=progress)
        except ErrandError as error:
            return _error(error.message, error.code)

    def _meta(self, name: str, argument: str) -> Reply:
        if name not in META_COMMANDS:
            close = difflib.get_close_matches(name, list(META_COMMANDS), n=1, cutoff=0.5)
            hint = f"did you mean {close[0]}? " if close else ""
            raise UserInputError(f"unknown meta-command {name!r}; {hint}:help lists them", code="unknown_meta")
        arguments = META_COMMANDS[name][0]
        if argument and not arguments:
            raise UserInputError(f"{name} takes no argument", code="bad_meta")
        if arguments and not arguments.startswith("[") and not argument:
            raise UserInputError(f"{name} needs {arguments}, e.g. {name} {arguments.lower()}", code="bad_meta")
        if name == ":quit":
            return Reply(text="", kind="quit")
        handler = getattr(self, "_meta_" + name[1:])
        return Reply(text=handler(argument), kind="meta", code=name)

    # ---------------------------------------------------------------- missions

    def _mission(self, text: str, *, should_stop: Callable[[], bool] | None,
                 progress: ProgressCallback | None) -> Reply:
        from trees.mission import mission_tree

        self._follow_the_map()
        request = self.parser.parse(text, places=self._spoken_places)  # CommandError when not understood
        mission_tree(request)  # an action errand cannot do yet is bad input, found before moving
        self._check_request(request)
        services = self.session.services
        try:
            run = run_mission(
                request, self.session, progress=progress, max_sim_time_s=self.options.max_sim_time_s,
                should_stop=should_stop, strategy=self.options.strategy, seed=self.options.seed + self.missions,
                oracle=search_oracle(self.session) if self.options.strategy == "oracle" else None,
                snapshots=True,  # for :dump, as `errand run --dump-dir` writes them
            )
        finally:
            services.base.stop()  # whatever happened, the robot does not drive on
        self.missions += 1
        self.last.run = run
        if run.explain is not None:
            self.last.explain = (request.command, run.explain)
        storage = py_trees.blackboard.Blackboard.storage
        self.last.path_xy = [tuple(p) for p in storage.get(keys.PERCEPTION_PATH, [])]
        result = run.result
        code = "success" if result["status"] == "success" else (result.get("reason_code") or "failed")
        return Reply(text=self._describe(result), kind="mission", code=code)

    def _check_request(self, request: Any) -> None:
        """Places the robot's map does not hold, and tasks a session without a semantic map
        cannot do, are reported before anything moves."""
        services = self.session.services
        if services.semantic_map is None and any(step.action != "navigate" for step in request.steps):
            raise UserInputError("this session's map is a bare occupancy grid: it only navigates; finding, "
                                 "taking and bringing need a semantic map (restart with --map MAP.json, or "
                                 "without --map)", code="needs_semantic_map")
        for step in request.steps:
            if step.action == "navigate" and step.target:
                try:
                    services.places.find(step.target)
                except UnknownPlaceError as error:
                    raise UserInputError(f"{error} (not in the robot's map)", code="unknown_place") from None

    def _describe(self, result: dict[str, Any]) -> str:
        status = "cancelled" if result.get("reason_code") == "cancelled" else result["status"]
        lines = [f"{status}: {result['command']}"]
        if result["reason"] and status != "cancelled":
            lines.append(f"  reason: {result['reason']}")
        lines.append(f"  sim {result['sim_time_s']:.1f} s, wall {result['wall_time_s']:.2f} s, "
                     f"driven {result['path_length_m']:.2f} m, {result['ticks']} ticks")
        if status == "cancelled":
            lines.append("  base and arm stopped; the robot stays where it is")
        if result.get("visited"):
            lines.append(f"  inspected {', '.join(result['visited'])}")
        found = result.get("found")
        if found:
            lines.append(f"  found {found['label']} ({found['object']}) on {found['support']} "
                         f"at sim {found['sim_time_s']:.1f} s")
        if result.get("choice"):
            lines.append(f"  chose {result['choice']}")
        if result.get("gripper_to_object_m") is not None:
            lines.append(f"  grasp-ready {result['grasp_ready']}: gripper "
                         f"{result['gripper_to_object_m']:.3f} m from the object")
        lines.append("  " + self._where_line())
        return "\n".join(lines)

    # ---------------------------------------------------------------- meta-commands

    def _meta_help(self, _: str) -> str:
        lines = ["Type a command in plain English (\"go to the kitchen\", \"bring me a glass\", \"I am thirsty\");",
                 "it runs as a mission in the live simulation. Ctrl-C cancels it; Ctrl-D leaves.", ""]
        for name, (arguments, what) in META_COMMANDS.items():
            lines.append(f"  {(name + ' ' + arguments).strip():20s} {what}")
        return "\n".join(lines)

    def _meta_tree(self, _: str) -> str:
        run = self.last.run
        if run is None:
            return "no mission yet"
        result = run.result
        status = "cancelled" if result.get("reason_code") == "cancelled" else result["status"]
        header = f"{result['command']!r}: {status} at sim {result['sim_time_s']:.1f} s"
        return header + "\n" + tree_as_it_stood(run)

    def _meta_explain(self, _: str) -> str:
        if self.last.explain is None:
            return "no search yet in this session (only finding, taking and bringing search)"
        command, table = self.last.explain
        return f"last search, for {command!r}:\n{table}"

    def _meta_where(self, _: str) -> str:
        services = self.session.services
        driven = services.base.odometer_m - self._start_odometer_m
        return f"{self._where_line()}\n  driven {driven:.1f} m and sim {services.clock.now_s:.1f} s this session"

    def _where_line(self) -> str:
        pose = self.session.services.base.pose()
        heading = math.degrees(pose.yaw_rad) % 360.0
        room = room_at(self.session.services.places, pose.x_m, pose.y_m)
        where = f"in {room.id} ({room.type})" if room is not None else "outside every mapped room"
        line = f"at ({pose.x_m:.2f}, {pose.y_m:.2f}) m facing {heading:.0f} deg, {where} by the robot's map"
        near = nearest_furniture(self.session.services.places, pose.x_m, pose.y_m)
        return line + (f", beside {near.id} ({near.type})" if near is not None else "")

    def _meta_map(self, argument: str) -> str:
        smap = self._semantic_map()
        if not argument:
            return map_summary(smap)
        path = Path(os.path.expanduser(argument))
        if path.suffix.lower() != ".png":
            raise UserInputError(f":map draws a PNG; give a FILE.png, not {argument!r}", code="bad_meta")
        from executive.atomic import write_bytes_atomic
        from perception.map_drawing import draw_semantic_map

        title = f"{self.session.world.name}: the robot's map after {self.missions} missions"
        png = draw_semantic_map(self.session.grid, smap.to_json(), path_xy=self.last.path_xy or None, title=title)
        _write(lambda: write_bytes_atomic(path, png), path)
        return f"wrote {path}"

    def _meta_save(self, argument: str) -> str:
        smap = self._semantic_map()
        path = Path(os.path.expanduser(argument))
        if path.suffix.lower() != ".json":
            raise UserInputError(f":save writes a semantic map JSON; give MAP.json, not {argument!r}",
                                 code="bad_meta")
        from perception.semantic_map_io import save_semantic_map

        written: list[Path] = []
        _write(lambda: written.extend(save_semantic_map(smap, path, grid=self.session.grid)), path)
        return "wrote " + ", ".join(str(p) for p in written)

    def _meta_dump(self, argument: str) -> str:
        if self.last.run is None:
            raise UserInputError("no mission to dump yet", code="no_mission")
        folder = Path(os.path.expanduser(argument))
        _write(lambda: write_dumps(folder, self.last.run), folder)  # type: ignore[arg-type]
        return f"wrote the dumps of {self.last.run.result['command']!r} into {folder}"

    def _meta_reset(self, _: str) -> str:
        self.session = self._open()  # the old one is dropped (its camera frees its GL context)
        self.last = _Last()
        self.missions = 0
        self._vocabulary = None
        pose = self.session.services.base.pose()
        return f"a fresh session: the robot is back at ({pose.x_m:.2f}, {pose.y_m:.2f}), the memory fresh"

    def _semantic_map(self) -> Any:
        smap = self.session.services.semantic_map
        if smap is None:
            raise UserInputError("this session has no semantic map (a bare occupancy grid was given)",
                                 code="needs_semantic_map")
        return smap

    # ---------------------------------------------------------------- completion

    def vocabulary(self) -> list[str]:
        """Phrases worth completing: the map's place names and the ontology's room, furniture and
        object labels; made again when the map has changed."""
        self._follow_the_map()
        if self._vocabulary is None:
            self._vocabulary = completion_words(self.session)
        return self._vocabulary


# -------------------------------------------------------------------- helpers


def _unquote(text: str) -> str:
    if len(text) >= 2 and text[0] == text[-1] and text[0] in "'\"":
        return text[1:-1]
    return text


def _write(action: Callable[[], Any], path: Path) -> None:
    """Run a file write; an OS refusal is the person's to fix, so it is reported, not raised."""
    try:
        action()
    except OSError as error:
        raise UserInputError(f"cannot write {path}: {error.strerror or error}", code="cannot_write") from None


def _spoken_places(session: Session) -> dict[str, tuple[str, str]]:
    """The parser's extra vocabulary: the map's ids ("furn 8") and the world file's ids
    ("table a"), which the map's place index translates to mapped places."""
    from sim.world_places import WorldPlaceIndex

    spoken = WorldPlaceIndex(session.world).spoken_ids()
    for place in session.services.places.places():
        spoken[normalise_place_name(place.id)] = (place.kind, place.type)
    return spoken


def room_at(places: Any, x_m: float, y_m: float) -> Place | None:
    """The room holding the point, by the place index (the robot's map, not the world's truth)."""
    if hasattr(places, "room_containing"):
        return places.room_containing(x_m, y_m)
    for place in places.places():  # an index of rectangles only (the world file's, with a bare grid)
        if place.kind == "room" and place.rect.contains(x_m, y_m):
            return place
    return None


def nearest_furniture(places: Any, x_m: float, y_m: float) -> Place | None:
    best, best_d = None, NEAR_FURNITURE_M
    for place in places.places():
        if place.kind != "furniture":
            continue
        r = place.rect
        d = math.hypot(max(r.x_min_m - x_m, 0.0, x_m - r.x_max_m), max(r.y_min_m - y_m, 0.0, y_m - r.y_max_m))
        if d < best_d:
            best, best_d = place, d
    return best


def map_summary(smap: Any) -> str:
    """Rooms, the furniture in each and how many objects on it: what the robot has learnt."""
    objects = smap.confirmed_objects
    on_count: dict[str, int] = {}
    for obj in objects:
        if obj.on is not None:
            on_count[obj.on] = on_count.get(obj.on, 0) + 1
    lines = [f"{len(smap.rooms)} rooms, {len(smap.furniture)} furniture, {len(objects)} objects"]
    by_room: dict[str | None, list[Any]] = {}
    for item in smap.furniture:
        by_room.setdefault(item.room, []).append(item)
    for room in sorted(smap.rooms, key=lambda r: r.id):
        pieces = ", ".join(f"{f.id} {f.label}" + (f" ({on_count[f.id]})" if f.id in on_count else "")
                           for f in sorted(by_room.get(room.id, []), key=lambda f: f.id))
        lines.append(f"  {room.id} {room.label} ({room.confidence:.2f}): {pieces or 'no furniture'}")
    if by_room.get(None):
        lines.append("  in no room: " + ", ".join(f"{f.id} {f.label}" for f in by_room[None]))
    lines.append("  (n): objects seen on that piece")
    return "\n".join(lines)


def completion_words(session: Session) -> list[str]:
    services = session.services
    words = {normalise_place_name(name) for name in services.places.names()}
    knowledge = services.knowledge
    ontology = getattr(knowledge, "ontology", None)
    if ontology is not None:  # the labels as written, not the generated plurals
        for cls in ontology.classes.values():
            if cls.kind in ("room", "furniture", "object"):
                words.update(cls.labels)
    elif knowledge is not None:
        words.update(label for label, (kind, _) in knowledge.labels().items() if kind in ("room", "furniture", "object"))
    if services.semantic_map is not None:
        words.update(obj.label for obj in services.semantic_map.confirmed_objects)
    return sorted({w.replace("_", " ") for w in words if w})


def tree_as_it_stood(run: MissionRun) -> str:
    """The mission tree with the statuses it had when the mission ended.

    A cancelled or timed-out mission is pre-empted after its last tick, which turns every node
    INVALID. The recorder's last record holds that pre-emption (the root's change first, as
    records go parents first), and each of its events keeps the status the node had before: those
    are put back for the drawing, so it shows the leaf that was running and what had succeeded,
    with the feedback messages as they were at the end."""
    nodes, events = run.recorder.nodes, run.recorder.events
    invalid = py_trees.common.Status.INVALID
    preempted_at = [i for i, e in enumerate(events) if e.node == 0 and e.new_status == invalid.value]
    if run.root.status != invalid or not preempted_at:
        return py_trees.display.unicode_tree(run.root, show_status=True)
    before = {e.node: py_trees.common.Status(e.old_status) for e in events[preempted_at[-1]:]}
    saved = [node.status for node in nodes]
    try:
        for index, status in before.items():
            nodes[index].status = status
        return py_trees.display.unicode_tree(run.root, show_status=True)
    finally:
        for node, status in zip(nodes, saved):
            node.status = status
