"""The ``errand`` command line: the composition root people use.

Exit codes: 0 done; 1 the mission ran and failed; 2 bad input (command, world, map or mission
file) or a missing dependency, with one message on stderr; never a traceback for user errors.
"""

from __future__ import annotations

import argparse
import json
import logging
import os
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from executive.errors import ErrandError, UserInputError
from executive.requests import ParsedRequest

log = logging.getLogger("errand")


def _world_places(world_ref: str | None) -> dict[str, tuple[str, str]]:
    """The world's own place names (ids), which commands may use: "go to table_a"."""
    from executive.compose import load_world_or_exit
    from sim.world_places import WorldPlaceIndex

    return WorldPlaceIndex(load_world_or_exit(world_ref)).spoken_ids()


def _parse_command(text: str, places: dict[str, tuple[str, str]] | None = None) -> ParsedRequest:
    from knowledge.parser import load_parser

    return load_parser().parse(text, places=places)


# ---------------------------------------------------------------- run


def cmd_run(args: argparse.Namespace) -> int:
    from executive.compose import load_world_or_exit, open_session, search_oracle
    from executive.execute import execute_request
    from executive.progress import ProgressLine
    from executive.protocols import UnknownPlaceError
    from sim.world_places import WorldPlaceIndex
    from trees.mission import mission_tree

    world = load_world_or_exit(args.world)
    places = WorldPlaceIndex(world)
    request = _parse_command(args.command, places.spoken_ids())
    mission_tree(request)  # an unsupported action is bad input, found before any simulation
    for step in request.steps:
        if step.action == "navigate" and step.target:
            try:
                places.find(step.target)
            except UnknownPlaceError as error:
                raise UserInputError(f"{error} (world {world.name})", code="unknown_place") from None
    if _place_source(args) == "world" and any(step.action != "navigate" for step in request.steps):
        raise UserInputError("--places world (or a bare Nav2 map) only navigates: finding, taking and "
                             "bringing use the robot's semantic map; drop --places world, or pass a map JSON",
                             code="needs_semantic_map")
    quiet = args.json or args.quiet
    progress = None if quiet else ProgressLine()
    try:
        # Without --map the world's cached map is used, explored the first time.
        session = open_session(world, map_ref=args.map, seed=args.seed, detector=args.detector,
                               places=_place_source(args), progress=progress)
        result = execute_request(
            request, session, dump_dir=args.dump_dir, progress=progress, max_sim_time_s=args.max_sim_time,
            strategy=args.strategy, seed=args.seed,
            oracle=search_oracle(session) if args.strategy == "oracle" else None,
        )
    finally:
        if progress is not None:
            progress.close()
    explain = result.pop("explain", None)
    if args.json:
        print(json.dumps(result))
    else:
        _print_result(result)
    if args.explain and explain:
        # the candidate table of the search's last belief (after the misses it took)
        print(explain, file=sys.stderr if args.json else sys.stdout)
    return 0 if result["status"] == "success" else 1


def _print_result(result: dict[str, Any]) -> None:
    x, y, yaw = result["final_pose"]
    print(f"{result['status']}: {result['command']}")
    if result["reason"]:
        print(f"  reason: {result['reason']}")
    print(
        f"  sim {result['sim_time_s']:.1f} s, wall {result['wall_time_s']:.2f} s, "
        f"driven {result['path_length_m']:.2f} m, {result['ticks']} ticks"
    )
    print(f"  final pose ({x:.2f}, {y:.2f}, {yaw:.2f}) in room {result.get('room')}")
    if result.get("visited"):
        print(f"  inspected {', '.join(result['visited'])}")
    if result.get("found"):
        found = result["found"]
        print(f"  found {found['label']} ({found['object']}) on {found['support']} at sim {found['sim_time_s']:.1f} s")
    if result.get("choice"):
        print(f"  chose {result['choice']}")
    if "grasp_ready" in result and result.get("gripper_to_object_m") is not None:
        print(f"  grasp-ready {result['grasp_ready']}: gripper {result['gripper_to_object_m']:.3f} m from the object")


# ---------------------------------------------------------------- parse


def cmd_parse(args: argparse.Namespace) -> int:
    """One command, or "-": one command a line from stdin, one JSON object a line out (JSONL)."""
    from executive.errors import CommandError
    from knowledge.parser import load_parser

    batch = args.command == "-"
    lines = [line for line in sys.stdin.read().splitlines() if line.strip()] if batch else [args.command]
    status = 0
    places = _world_places(args.world) if args.world else None
    for parsed in load_parser().parse_many(lines, places=places):
        if isinstance(parsed, CommandError):
            status = 2
            if args.json or batch:
                print(json.dumps({"error": {"code": parsed.code, "message": parsed.message}}))
            if not batch:
                print(f"errand: {parsed.message}", file=sys.stderr)
            continue
        doc = parsed.to_json()
        if args.json or batch:
            print(json.dumps(doc))
        else:
            steps = ", ".join(f"{s['action']}({s['target'] or ''})" for s in doc["steps"])
            print(f"level {doc['level']}: {steps}")
    return status


# ---------------------------------------------------------------- tree


def cmd_tree(args: argparse.Namespace) -> int:
    from executive.tree_render import render_tree
    from trees.mission import mission_tree

    root = mission_tree(_parse_command(args.command, _world_places(args.world)))
    data = render_tree(root, args.format)
    if args.output:
        from executive.atomic import write_bytes_atomic

        write_bytes_atomic(args.output, data)
    elif args.format == "png":
        raise UserInputError("png output is binary; give -o FILE.png")
    else:
        sys.stdout.write(data.decode())
    return 0


# ---------------------------------------------------------------- world


def cmd_world(args: argparse.Namespace) -> int:
    from executive.compose import load_world_or_exit
    from sim.world_file import embedded_world_names, embedded_world_text

    if args.world_command == "list":
        for name in embedded_world_names():
            world = load_world_or_exit(name)
            print(
                f"{name:18s} {len(world.rooms):2d} rooms, {len(world.furniture):2d} furniture, "
                f"{len(world.objects):3d} objects"
            )
        return 0
    if args.name in embedded_world_names():
        sys.stdout.write(embedded_world_text(args.name))
        return 0
    world = load_world_or_exit(args.name)  # validates a file and reports its problems
    print(Path(args.name).read_text(), end="")
    log.debug("world %s is valid", world.name)
    return 0


# ---------------------------------------------------------------- map


def cmd_map(args: argparse.Namespace) -> int:
    """Explore the world in the simulator; write the semantic map, the Nav2 grid and the PNG."""
    from executive.compose import load_world_or_exit
    from executive.mapping import build_map
    from executive.progress import ProgressLine

    world = load_world_or_exit(args.world)
    progress = None if args.quiet else ProgressLine()
    try:
        build = build_map(world, detector=args.detector or _default_detector(), seed=args.seed,
                          json_path=Path(args.output), png_path=Path(args.png) if args.png else None,
                          progress=progress)
    finally:
        if progress is not None:
            progress.close()
    for path in build.written:
        print(path)
    print(build.summary(), file=sys.stderr)
    return 0 if build.status == "success" else 1


def _place_source(args: argparse.Namespace) -> str:
    """The robot's semantic map unless asked otherwise; a bare Nav2 grid names no places, so with
    one the world file's places are used."""
    if args.places is not None:
        return args.places
    if args.map is not None and not str(args.map).endswith(".json"):
        return "world"
    return "map"


def _default_detector() -> str:
    from executive.compose import default_detector

    return default_detector()


# ---------------------------------------------------------------- train-detector


def cmd_train_detector(args: argparse.Namespace) -> int:
    from perception.train_detector import main as train_main

    argv = [*(["--out", args.out] if args.out else []), "--seed", str(args.seed), *(["--quick"] if args.quick else [])]
    return int(train_main(argv))


# ---------------------------------------------------------------- main


def _add_tool_commands(sub: Any) -> None:
    """repl, mission and eval: each module declares its own arguments (cheap imports only)."""
    from executive import evaluation_cli, mission_cli, repl_cli

    repl_cli.configure(sub.add_parser("repl", help="an interactive session: one simulation kept across commands"))
    mission_cli.configure(sub.add_parser("mission", help="run a scripted mission file with expectations and faults"))
    evaluation_cli.configure(sub.add_parser("eval", help="batch evaluation: worlds x commands x strategies x seeds"))


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="errand", description="A behaviour-tree task executive for household robots.")
    parser.add_argument("-v", "--verbose", action="count", default=0, help="log more (-vv for debug)")
    sub = parser.add_subparsers(dest="subcommand", required=True, metavar="COMMAND")

    run = sub.add_parser("run", help="run one command as a mission in the simulator")
    run.add_argument("command", help='what to do, e.g. "go to the kitchen"')
    run.add_argument("--world", default=None, help="world file or embedded world name (default seed_apartment)")
    run.add_argument("--map", default=None,
                     help="a semantic map JSON from `errand map` (default: the world's cached map, built if absent)")
    run.add_argument("--detector", default=None, choices=["cnn", "oracle"],
                     help="perception while the mission runs, and for building a map (default cnn)")
    run.add_argument("--places", default=None, choices=["world", "map"],
                     help="where places come from: the robot's semantic map (default: the --map JSON, "
                     "else the world's cached map, explored first when absent), or the world file "
                     "(ground truth places, no perception: a baseline)")
    run.add_argument("--strategy", default="errand", choices=["errand", "semantic", "nearest", "tsp", "random", "oracle"])
    run.add_argument("--explain", action="store_true",
                     help="print the search's candidate table: each surface's terms and probability")
    run.add_argument("--seed", type=int, default=0)
    run.add_argument("--json", action="store_true", help="print one JSON result object on stdout")
    run.add_argument("--quiet", action="store_true", help="no progress on stderr")
    run.add_argument("--dump-dir", default=None, help="write tree.svg, snapshots.txt, events.jsonl here")
    run.add_argument("--max-sim-time", type=float, default=900.0, help="give up after this many sim seconds")
    run.set_defaults(func=cmd_run)

    parse = sub.add_parser("parse", help="parse a command into a task sequence")
    parse.add_argument("command", help='the command, or "-" to read one per line from stdin (JSONL out)')
    parse.add_argument("--world", default=None)
    parse.add_argument("--json", action="store_true")
    parse.set_defaults(func=cmd_parse)

    tree = sub.add_parser("tree", help="render the mission tree of a command, without a simulator")
    tree.add_argument("command")
    tree.add_argument("--world", default=None, help="a world whose place names the command may use (default seed_apartment)")
    tree.add_argument("--format", default="unicode", choices=["unicode", "ascii", "dot", "xml", "svg", "png"],
                      help="xml: BehaviorTree.CPP v4, which Groot2 opens")
    tree.add_argument("-o", "--output", default=None, help="file to write (stdout for text formats)")
    tree.set_defaults(func=cmd_tree)

    world = sub.add_parser("world", help="list or show worlds")
    world_sub = world.add_subparsers(dest="world_command", required=True, metavar="ACTION")
    world_sub.add_parser("list", help="the embedded worlds")
    show = world_sub.add_parser("show", help="print a world's YAML (a starting point for your own)")
    show.add_argument("name", help="embedded world name or a world file (validated)")
    world.set_defaults(func=cmd_world)

    map_cmd = sub.add_parser("map", help="explore a world and write its semantic map (+ Nav2 map files)")
    map_cmd.add_argument("--world", default=None)
    map_cmd.add_argument("-o", "--output", default="map.json", help="semantic map JSON; map.yaml/pgm beside it")
    map_cmd.add_argument("--png", default=None, help="also draw the map (rooms, furniture, objects, path) as a PNG")
    map_cmd.add_argument("--detector", default=None, choices=["cnn", "oracle"], help="default cnn")
    map_cmd.add_argument("--seed", type=int, default=0)
    map_cmd.add_argument("--quiet", action="store_true", help="no progress on stderr")
    map_cmd.set_defaults(func=cmd_map)
    _add_tool_commands(sub)
    train = sub.add_parser("train-detector", help="render crops in the simulator and train the CNN (minutes)")
    train.add_argument("--out", default=None, help="folder for the weights (default: the package's own)")
    train.add_argument("--seed", type=int, default=0)
    train.add_argument("--quick", action="store_true", help="a small run, to check the pipeline")
    train.set_defaults(func=cmd_train_detector)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    level = logging.WARNING - 10 * min(args.verbose, 2)
    logging.basicConfig(level=level, format="%(levelname)s %(name)s: %(message)s")
    try:
        return int(args.func(args))
    except ErrandError as error:
        if getattr(args, "json", False):
            print(json.dumps({"error": {"code": error.code, "message": error.message}}))
        print(f"errand: {error.message}", file=sys.stderr)
        return error.exit_code
    except KeyboardInterrupt:
        print("errand: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 0


if __name__ == "__main__":
    sys.exit(main())
