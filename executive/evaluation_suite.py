"""Suite files for ``errand eval``: loading, validation, and their expansion into jobs.

The schema is documented in ``executive.evaluation``. Loading checks everything it can without a
simulator or the language model (keys, types, worlds, strategies, tables); ``check_commands``
then parses every command once, so a command errand cannot run is bad input before anything
runs. Every problem is one ``SuiteError`` naming the file and the field.

    suite = load_suite("bench/suites/search.yaml")
    jobs = expand_jobs(suite)             # worlds x commands x seeds x strategies
"""

from __future__ import annotations

import json
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from executive.errors import UserInputError
from executive.field_hints import did_you_mean

SCHEMA = "errand/eval-suite/v1"
STRATEGIES = ("errand", "semantic", "nearest", "tsp", "random", "oracle")
DETECTORS = ("cnn", "oracle")
CONDITIONS = ("unseen", "seen")
LEVELS = (1, 2, 3, 4)
DEFAULT_MAX_SIM_TIME_S = 900.0

_TOP_KEYS = ("schema", "name", "description", "worlds", "commands", "levels", "strategies", "seeds",
             "detector", "max_sim_time_s")
_SEARCH_KEYS = ("tables", "per_table", "condition", "seed_per_target")


class SuiteError(UserInputError):
    """A suite file errand cannot use: ``file``, ``field`` (e.g. "strategies[2]") and ``message``."""

    code = "bad_suite"

    def __init__(self, file: str, field: str, message: str) -> None:
        self.file = file
        self.field = field
        super().__init__(f"{file}: {field}: {message}" if field else f"{file}: {message}")


@dataclass(frozen=True, slots=True)
class SearchTargets:
    """The 2018 protocol as a command generator: "find the X" for ``per_table`` object types from each
    table (in the world file's order); ``unseen`` removes the target's own sightings from the map
    first. ``tables`` None: every furniture piece of type table, by id. ``seed_per_target``: the job's
    seed is the suite's seed plus the target's index, so ``random`` shuffles differently per query."""

    per_table: int = 4
    condition: str = "unseen"
    tables: tuple[str, ...] | None = None
    seed_per_target: bool = False


@dataclass(frozen=True, slots=True)
class CommandItem:
    """One entry of ``commands`` (or of ``levels``): a command, or a generator of them."""

    field: str  # where it is in the suite file, for messages: "commands[2]", "levels.3[0]"
    text: str | None = None
    search: SearchTargets | None = None
    expected_level: int | None = None


@dataclass(frozen=True, slots=True)
class Suite:
    name: str
    file: str  # for messages
    worlds: tuple[str, ...]  # embedded names or resolved file paths
    items: tuple[CommandItem, ...]
    strategies: tuple[str, ...] = ("errand",)
    seeds: tuple[int, ...] = (0,)
    detector: str = "cnn"
    max_sim_time_s: float = DEFAULT_MAX_SIM_TIME_S
    description: str = ""


@dataclass(frozen=True, slots=True)
class Job:
    """One mission to run: picklable, so it crosses to a worker process or a Ray task as it is."""

    index: int
    suite: str  # the suite's name
    world: str  # the suite's reference: an embedded name or a file path
    command: str
    strategy: str
    seed: int
    detector: str
    max_sim_time_s: float
    field: str = ""  # the suite entry it came from
    target: str | None = None  # search_targets: the object type asked for
    condition: str | None = None  # search_targets: "unseen" or "seen"
    expected_level: int | None = None  # from the suite's ``levels`` grouping


# ------------------------------------------------------------------------------ loading


def load_suite(path: str | os.PathLike[str]) -> Suite:
    """Read and validate a suite file (YAML, or JSON); raises ``SuiteError``."""
    import yaml

    file = Path(path)
    label = str(path)
    try:
        text = file.read_text("utf-8")
    except (OSError, UnicodeDecodeError) as error:
        raise SuiteError(label, "", f"cannot read the suite file: {error}") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark is not None else ""
        problem = getattr(error, "problem", None) or str(error)
        raise SuiteError(label, "", f"not valid YAML{where}: {problem}") from None
    return parse_suite(data, file=label, base_dir=file.parent)


def parse_suite(data: object, *, file: str = "<suite>", base_dir: Path | None = None) -> Suite:
    """Validate a suite document already read into Python objects; world files are looked up
    relative to ``base_dir`` (the suite file's folder)."""
    check = _Checker(file)
    top = check.mapping(data, "", _TOP_KEYS)
    if "schema" in top and top["schema"] != SCHEMA:
        raise check.fail("schema", f"expected {SCHEMA!r}, got {top['schema']!r}")
    name = check.text(top.get("name", Path(file).stem), "name")
    description = check.text(top.get("description", ""), "description", allow_empty=True)
    if "worlds" not in top:
        raise check.fail("", "missing 'worlds': a list of embedded world names or world files")
    world_refs = check.items(top["worlds"], "worlds", non_empty=True)
    worlds = tuple(_resolve_world(check, ref, f"worlds[{i}]", base_dir) for i, ref in enumerate(world_refs))
    strategies = tuple(check.choice(s, f"strategies[{i}]", STRATEGIES, "strategy")
                       for i, s in enumerate(check.items(top.get("strategies", ["errand"]), "strategies",
                                                         non_empty=True)))
    _no_duplicates(check, strategies, "strategies")
    seeds = tuple(check.integer(s, f"seeds[{i}]", minimum=0)
                  for i, s in enumerate(check.items(top.get("seeds", [0]), "seeds", non_empty=True)))
    _no_duplicates(check, seeds, "seeds")
    detector = check.choice(top.get("detector", _default_detector()), "detector", DETECTORS, "detector")
    max_sim = check.number(top.get("max_sim_time_s", DEFAULT_MAX_SIM_TIME_S), "max_sim_time_s")
    if max_sim <= 0:
        raise check.fail("max_sim_time_s", f"expected a positive number of sim seconds, got {max_sim}")
    items = [_command_item(check, entry, f"commands[{i}]")
             for i, entry in enumerate(check.items(top.get("commands", []), "commands"))]
    if "levels" in top:
        levels = check.mapping(top["levels"], "levels", None)
        for level, entries in levels.items():
            if isinstance(level, bool) or level not in LEVELS:
                raise check.fail(f"levels.{level}", f"expected a command level, one of {', '.join(map(str, LEVELS))}")
            for i, entry in enumerate(check.items(entries, f"levels.{level}")):
                where = f"levels.{level}[{i}]"
                if not isinstance(entry, str):
                    raise check.fail(where, f"expected a command string, got {_kind(entry)}")
                items.append(CommandItem(field=where, text=check.text(entry, where), expected_level=int(level)))
    if not items:
        raise check.fail("commands", "no commands: give 'commands' (strings or a search_targets generator) "
                         "or 'levels'")
    suite = Suite(name=name, file=file, worlds=worlds, items=tuple(items), strategies=strategies,
                  seeds=seeds, detector=detector, max_sim_time_s=max_sim, description=description)
    for i, world_ref in enumerate(suite.worlds):
        world = _load_world(check, world_ref, f"worlds[{i}]")
        for item in suite.items:
            if item.search is not None:
                search_targets(world, item.search, file=file, field=item.field)
    return suite


def _default_detector() -> str:
    from executive.compose import default_detector

    return default_detector()


def _command_item(check: _Checker, entry: object, where: str) -> CommandItem:
    if isinstance(entry, str):
        return CommandItem(field=where, text=check.text(entry, where))
    if isinstance(entry, Mapping):
        body = check.mapping(entry, where, ("search_targets",))
        if "search_targets" not in body:
            raise check.fail(where, "expected a command string or {search_targets: {...}}")
        spec = check.mapping(body["search_targets"] or {}, f"{where}.search_targets", _SEARCH_KEYS)
        sub = f"{where}.search_targets"
        tables = None
        if "tables" in spec:
            tables = tuple(check.text(t, f"{sub}.tables[{i}]")
                           for i, t in enumerate(check.items(spec["tables"], f"{sub}.tables", non_empty=True)))
        seed_per_target = spec.get("seed_per_target", False)
        if not isinstance(seed_per_target, bool):
            raise check.fail(f"{sub}.seed_per_target", f"expected true or false, got {_kind(seed_per_target)}")
        return CommandItem(field=where, search=SearchTargets(
            per_table=check.integer(spec.get("per_table", 4), f"{sub}.per_table", minimum=1),
            condition=check.choice(spec.get("condition", "unseen"), f"{sub}.condition", CONDITIONS, "condition"),
            tables=tables, seed_per_target=seed_per_target))
    raise check.fail(where, f"expected a command string or {{search_targets: {{...}}}}, got {_kind(entry)}")


def _resolve_world(check: _Checker, ref: object, where: str, base_dir: Path | None) -> str:
    from sim.world_file import embedded_world_names

    name = check.text(ref, where)
    if name in embedded_world_names():
        return name
    path = Path(name).expanduser()
    if not path.is_absolute() and base_dir is not None:
        path = base_dir / path
    if not path.is_file():
        embedded = embedded_world_names()
        raise check.fail(where, f"unknown world {name!r}: not an embedded world ({', '.join(embedded)}) "
                         f"nor a file{' beside the suite' if base_dir is not None else ''}"
                         f"{did_you_mean(name, embedded)}")
    return str(path)


def _load_world(check: _Checker, ref: str, where: str) -> Any:
    from sim.world_file import WorldFileError, load_world

    try:
        return load_world(ref)
    except WorldFileError as error:
        raise check.fail(where, str(error)) from None


def _no_duplicates(check: _Checker, values: Sequence[object], where: str) -> None:
    seen: set[object] = set()
    for i, value in enumerate(values):
        if value in seen:
            raise check.fail(f"{where}[{i}]", f"{value!r} is listed twice")
        seen.add(value)


# ------------------------------------------------------------------------------ expansion


def search_targets(world: Any, spec: SearchTargets, *, file: str = "<suite>", field: str = "search_targets") -> list[str]:
    """``per_table`` object types from each of the spec's tables, in the world file's order."""
    tables = spec.tables
    if tables is None:
        tables = tuple(sorted(f.id for f in world.furniture if f.type == "table"))
        if not tables:
            raise SuiteError(file, f"{field}.search_targets.tables",
                             f"world {world.name} has no furniture of type table; list the surfaces to use")
    known = {f.id for f in world.furniture}
    out: list[str] = []
    for i, table in enumerate(tables):
        if table not in known:
            raise SuiteError(file, f"{field}.search_targets.tables[{i}]",
                             f"world {world.name} has no furniture {table!r}{did_you_mean(table, sorted(known))}")
        types = [o.type for o in world.objects if o.support == table]
        out += list(dict.fromkeys(types))[: spec.per_table]
    return out


def target_command(target: str) -> str:
    return f"find the {target.replace('_', ' ')}"


def expand_jobs(suite: Suite, *, strategies: Sequence[str] | None = None) -> list[Job]:
    """worlds x commands x seeds x strategies, in that nesting (a command's strategies side by side).

    ``strategies`` narrows the suite's own (a subset, for a quicker run)."""
    from sim.world_file import load_world

    chosen = tuple(strategies) if strategies else suite.strategies
    jobs: list[Job] = []

    def add(world: str, command: str, item: CommandItem, seed: int, **extra: Any) -> None:
        for strategy in chosen:
            jobs.append(Job(index=len(jobs), suite=suite.name, world=world, command=command, strategy=strategy, seed=seed,
                            detector=suite.detector, max_sim_time_s=suite.max_sim_time_s, field=item.field,
                            expected_level=item.expected_level, **extra))

    for world_ref in suite.worlds:
        for item in suite.items:
            if item.text is not None:
                for seed in suite.seeds:
                    add(world_ref, item.text, item, seed)
                continue
            assert item.search is not None
            targets = search_targets(load_world(world_ref), item.search, file=suite.file, field=item.field)
            for k, target in enumerate(targets):
                for seed in suite.seeds:
                    add(world_ref, target_command(target), item, seed + (k if item.search.seed_per_target else 0),
                        target=target, condition=item.search.condition)
    return jobs


def without_target(doc: dict[str, Any], target: str) -> dict[str, Any]:
    """The semantic map document with every sighting of ``target`` removed: the objects and each
    surface's memory (the ``unseen`` condition: an object put there after mapping)."""
    doc = json.loads(json.dumps(doc))
    doc["objects"] = [o for o in doc["objects"] if o["label"] != target]
    for furniture in doc["furniture"]:
        memory = furniture.get("memory")
        if memory:
            memory["weights"] = {k: v for k, v in memory["weights"].items() if k != target}
            memory["history"] = [h for h in memory["history"] if h["label"] != target]
    return doc


def check_commands(suite: Suite, jobs: Sequence[Job]) -> dict[tuple[str, str], int]:
    """Parse every distinct (world, command) once, as ``errand run`` would before simulating: a
    command errand cannot parse, plan or place is a ``SuiteError`` naming its entry. Returns the
    parsed level of each."""
    from executive.errors import ErrandError
    from executive.protocols import UnknownPlaceError
    from knowledge.parser import load_parser
    from sim.world_file import load_world
    from sim.world_places import WorldPlaceIndex
    from trees.mission import mission_tree

    parser = load_parser()
    levels: dict[tuple[str, str], int] = {}
    places: dict[str, Any] = {}
    for job in jobs:
        key = (job.world, job.command)
        if key in levels:
            continue
        if job.world not in places:
            places[job.world] = WorldPlaceIndex(load_world(job.world))
        index = places[job.world]
        try:
            request = parser.parse(job.command, places=index.spoken_ids())
            mission_tree(request)
            for step in request.steps:
                if step.action == "navigate" and step.target:
                    index.find(step.target)
        except UnknownPlaceError as error:
            raise SuiteError(suite.file, job.field, f"{job.command!r}: {error} (world {job.world})") from None
        except ErrandError as error:
            raise SuiteError(suite.file, job.field, f"{job.command!r}: {error.message}") from None
        levels[key] = request.level
    return levels


# ------------------------------------------------------------------------------ checking


class _Checker:
    """Type checks that raise a ``SuiteError`` naming the field."""

    def __init__(self, file: str) -> None:
        self.file = file

    def fail(self, field: str, message: str) -> SuiteError:
        return SuiteError(self.file, field, message)

    def mapping(self, value: object, where: str, keys: Sequence[str] | None) -> dict[Any, Any]:
        if not isinstance(value, Mapping):
            raise self.fail(where, f"expected a mapping, got {_kind(value)}")
        if keys is not None:
            for key in value:
                if key not in keys:
                    raise self.fail(f"{where}.{key}" if where else str(key),
                                    f"unknown key; expected one of: {', '.join(keys)}{did_you_mean(str(key), keys)}")
        return dict(value)

    def items(self, value: object, where: str, *, non_empty: bool = False) -> list[Any]:
        if not isinstance(value, list):
            raise self.fail(where, f"expected a list, got {_kind(value)}")
        if non_empty and not value:
            raise self.fail(where, "expected a non-empty list")
        return value

    def text(self, value: object, where: str, *, allow_empty: bool = False) -> str:
        if not isinstance(value, str):
            raise self.fail(where, f"expected a string, got {_kind(value)}")
        if not allow_empty and not value.strip():
            raise self.fail(where, "expected a non-empty string")
        return value.strip()

    def integer(self, value: object, where: str, *, minimum: int | None = None) -> int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.fail(where, f"expected an integer, got {_kind(value)}")
        if minimum is not None and value < minimum:
            raise self.fail(where, f"expected an integer >= {minimum}, got {value}")
        return value

    def number(self, value: object, where: str) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.fail(where, f"expected a number, got {_kind(value)}")
        return float(value)

    def choice(self, value: object, where: str, options: Sequence[str], what: str) -> str:
        if not isinstance(value, str) or value not in options:
            shown = repr(value) if isinstance(value, str) else _kind(value)
            hint = did_you_mean(value, options) if isinstance(value, str) else ""
            raise self.fail(where, f"unknown {what} {shown}; expected one of: {', '.join(options)}{hint}")
        return value


def _kind(value: object) -> str:
    if value is None:
        return "nothing (null)"
    if isinstance(value, bool):
        return f"a boolean ({value})"
    if isinstance(value, (int, float)):
        return f"a number ({value})"
    if isinstance(value, str):
        return f"a string ({value!r})"
    if isinstance(value, list):
        return "a list"
    if isinstance(value, Mapping):
        return "a mapping"
    return type(value).__name__
