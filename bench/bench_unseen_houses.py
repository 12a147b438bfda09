"""Unseen-houses benchmark: "go to the ROOM" for every room of randomly generated worlds.

Usage: .venv/bin/python bench/bench_unseen_houses.py 50 [--first-seed 0] [--rooms 4-12]
       [--furniture 1-4] [--doors 0.9-1.1] [--passage 0.9] [--json results.jsonl] [--keep-worlds DIR]

Seed s gets rooms = lo + s % (hi - lo + 1) (so consecutive seeds vary the house size). One
session per world; the robot stays where the previous mission left it. A mission counts as a
success when the status is success, the final pose is inside the room's rectangle (0.2 m
margin), the ground-truth room matches and there were no collision steps. Prints per-world
counts, every failure with its reason, and the wall time.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from executive.compose import open_session, parse_command  # noqa: E402
from executive.execute import execute_request  # noqa: E402
from sim.world_generator import generate_world  # noqa: E402

GOAL_MARGIN_M = 0.2


def check(result: dict, room) -> list[str]:
    """Why a mission result does not count as reaching ``room`` (empty: it does)."""
    problems = []
    if result.get("status") != "success":
        problems.append(f"status {result.get('status')}")
    x, y = result["final_pose"][:2]
    if not room.rect.contains(x, y, margin_m=GOAL_MARGIN_M):
        problems.append("final pose not inside the room (0.2 m margin)")
    if result.get("room") != room.id:
        problems.append(f"ground-truth room {result.get('room')!r}")
    if result.get("collision_steps", 0) != 0:
        problems.append(f"{result['collision_steps']} collision steps")
    return problems


def _range(text: str, kind=float) -> tuple:
    lo, _, hi = text.partition("-")
    return kind(lo), kind(hi or lo)


def run_world(seed: int, rooms: int, folder: Path, log, **generator) -> dict:
    data = generate_world(seed, rooms=rooms, **generator)
    path = folder / f"generated_{seed}.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    start = time.perf_counter()
    session = open_session(path, places="world")
    setup_s = time.perf_counter() - start
    outcomes = []
    for room in session.world.rooms:
        before = session.services.base.pose()
        t0 = time.perf_counter()
        try:
            result = execute_request(parse_command(f"go to the {room.id}", session.world), session)
        except Exception as error:  # noqa: BLE001 - a crash is a failure to report, not to hide
            result = {"status": "crash", "reason": repr(error), "final_pose": [before.x_m, before.y_m, 0.0]}
        problems = check(result, room) if result["status"] != "crash" else ["crash"]
        outcome = {
            "seed": seed,
            "rooms": rooms,
            "room": room.id,
            "ok": not problems,
            "problems": problems,
            "status": result.get("status"),
            "reason": result.get("reason"),
            "reason_code": result.get("reason_code"),
            "start_pose": [round(before.x_m, 3), round(before.y_m, 3), round(before.yaw_rad, 3)],
            "final_pose": [round(v, 3) for v in result["final_pose"]],
            "ended_in": result.get("room"),
            "collision_steps": result.get("collision_steps"),
            "path_length_m": result.get("path_length_m"),
            "sim_time_s": result.get("sim_time_s"),
            "wall_s": round(time.perf_counter() - t0, 2),
        }
        outcomes.append(outcome)
        if log is not None:
            log.write(json.dumps(outcome) + "\n")
            log.flush()
    return {"seed": seed, "rooms": rooms, "setup_s": setup_s, "outcomes": outcomes, "path": str(path)}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("seeds", type=int, nargs="?", default=10, help="how many seeds")
    parser.add_argument("--first-seed", type=int, default=0)
    parser.add_argument("--rooms", default="4-12", help="room count range lo-hi (by seed)")
    parser.add_argument("--furniture", default="1-4", help="furniture per room lo-hi")
    parser.add_argument("--doors", default="0.9-1.1", help="door widths lo-hi (m)")
    parser.add_argument("--passage", type=float, default=0.9, help="narrowest passage the house relies on (m)")
    parser.add_argument("--json", help="append one JSON line per mission to this file")
    parser.add_argument("--keep-worlds", help="write the generated world files here")
    args = parser.parse_args(argv)
    lo, hi = _range(args.rooms, int)
    generator = {"furniture_per_room": _range(args.furniture, int), "door_width_m": _range(args.doors),
                 "min_passage_m": args.passage}

    import tempfile

    folder = Path(args.keep_worlds) if args.keep_worlds else Path(tempfile.mkdtemp(prefix="unseen_"))
    folder.mkdir(parents=True, exist_ok=True)
    log = open(args.json, "a") if args.json else None
    wall_start = time.perf_counter()
    total = ok = 0
    failures = []
    print(f"{'seed':>5s} {'rooms':>5s} {'ok':>6s} {'setup_s':>7s} {'wall_s':>7s}")
    for seed in range(args.first_seed, args.first_seed + args.seeds):
        rooms = lo + seed % (hi - lo + 1)
        t0 = time.perf_counter()
        world = run_world(seed, rooms, folder, log, **generator)
        n_ok = sum(o["ok"] for o in world["outcomes"])
        total += len(world["outcomes"])
        ok += n_ok
        failures.extend(o for o in world["outcomes"] if not o["ok"])
        print(
            f"{seed:5d} {rooms:5d} {n_ok:3d}/{len(world['outcomes']):<2d} {world['setup_s']:7.2f} "
            f"{time.perf_counter() - t0:7.1f}",
            flush=True,
        )
        for o in world["outcomes"]:
            if not o["ok"]:
                print(
                    f"      FAIL {o['room']}: {'; '.join(o['problems'])} | {o['reason_code']}: {o['reason']} | "
                    f"from {o['start_pose']} ended {o['final_pose']} in {o['ended_in']}",
                    flush=True,
                )
    wall = time.perf_counter() - wall_start
    rate = ok / total if total else 0.0
    print(f"\n{ok}/{total} missions succeeded ({100 * rate:.1f} %), {len(failures)} failures, "
          f"{args.seeds} worlds, wall {wall:.0f} s; worlds in {folder}")
    if log is not None:
        log.close()
    return 0 if not failures else 1


if __name__ == "__main__":
    raise SystemExit(main())
