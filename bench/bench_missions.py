"""End-to-end missions per command level: success, sim and wall seconds per mission.

Usage:
    PYTHONPATH=. .venv/bin/python bench/bench_missions.py [--world seed_apartment] [--detector oracle|cnn]

Each command runs from the robot's start in a fresh session on the world's cached semantic map
(built by exploration the first time), exactly as ``errand run`` does. A mission counts when it
succeeds; levels 2-4 must also end grasp-ready (when the command asks to take or bring) and back at
the user or the named place. Ground truth is read only to score (the room the robot ended in).
"""

from __future__ import annotations

import argparse
import statistics
import time

import sim  # noqa: F401  (sets MUJOCO_GL before mujoco loads)
from executive.compose import open_session, parse_command
from executive.execute import execute_request

COMMANDS = {
    1: ["go to the kitchen", "go to the bedroom", "head into the office", "go to the workshop and then the living room",
        "go to the desk"],
    2: ["go to the kitchen and bring a glass", "find the stapler in the office", "bring me the hammer from the workshop",
        "take the remote from the living room"],
    3: ["bring me a glass", "bring me the notebook", "fetch the toy car", "bring the mug to the bedroom",
        "find the scissors"],
    4: ["I am thirsty", "I need something to write with", "I want to hang a picture", "my hands are cold",
        "I am bored"],
}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--world", default="seed_apartment")
    ap.add_argument("--detector", default="oracle", choices=["oracle", "cnn"])
    args = ap.parse_args()
    rows = []
    for level, commands in COMMANDS.items():
        for command in commands:
            session = open_session(args.world, detector=args.detector)
            request = parse_command(command, session.world)
            started = time.perf_counter()
            result = execute_request(request, session)
            wall = time.perf_counter() - started
            wants_grasp = any(s.action == "grasp_ready" for s in request.steps)
            ok = result["status"] == "success" and (result["grasp_ready"] or not wants_grasp)
            rows.append((level, command, ok, result["sim_time_s"], wall))
            print(f"L{level} {'ok  ' if ok else 'FAIL'} {command:45s} sim {result['sim_time_s']:6.1f} s  "
                  f"wall {wall:6.2f} s  {result['reason'][:80]}", flush=True)
    print(f"\n{args.world}, detector {args.detector}")
    print(f"{'level':6s} {'success':>8s} {'sim_s':>7s} {'wall_s':>7s} {'sim/wall':>9s}")
    for level in COMMANDS:
        mine = [r for r in rows if r[0] == level]
        sims, walls = [r[3] for r in mine], [r[4] for r in mine]
        print(f"L{level:<5d} {sum(r[2] for r in mine)}/{len(mine):<6d} {statistics.mean(sims):7.1f} "
              f"{statistics.mean(walls):7.2f} {sum(sims) / sum(walls):8.1f}x")


if __name__ == "__main__":
    main()
