"""Soak: hundreds of random commands through one REPL session; no crash, no unhandled
exception, memory stable.

    PYTHONPATH=. .venv/bin/python bench/bench_soak.py                      # 300 commands, seed 0
    PYTHONPATH=. .venv/bin/python bench/bench_soak.py --commands 60 --detector oracle

Commands are drawn (seeded) from bench/language_corpus.yaml, good ones and rejections alike, with
a share of meta-commands (``--meta-share``: :where, :tree, :explain, :map, :dump, :help) and a
share of missions cancelled part-way as Ctrl-C would (``--cancel-share``). All go through
``executive.repl.ReplSession.execute`` in ONE session, so the robot's pose, the map and the
memory carry from each command to the next; each mission is capped at ``--max-sim-time`` sim
seconds so the soak ends in reasonable wall time.

The session runs in a child process: a crash (a signal, an abort inside MuJoCo or GL) is then
counted and named with the command that caused it, instead of ending the bench silently. After
every command the child checks that the physics state is finite and counts MuJoCo's warnings.

Reported: crashes, unhandled exceptions (with their tracebacks), outcome counts, RSS (VmRSS)
at the start, every ``--every`` commands and the end, the peak (VmHWM), Python objects alive,
the map's size, wall seconds per command and in all. Exit 0 only with no crash and no exception.
"""

from __future__ import annotations

import argparse
import collections
import gc
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
import traceback
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

META_COMMANDS = (":where", ":tree", ":explain", ":map", ":map {tmp}/map.png", ":dump {tmp}/dump", ":help")


def proc_status_mb(field: str) -> float:
    """A memory line of /proc/self/status (VmRSS, VmHWM) in MB."""
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith(field + ":"):
            return int(line.split()[1]) / 1024.0
    return float("nan")


def draw_commands(corpus: Path, *, count: int, seed: int, meta_share: float, cancel_share: float,
                  tmp: str) -> list[dict[str, Any]]:
    """The soak's script: ``count`` lines, each {"line", "source", "cancel_after_ticks"}."""
    import numpy as np
    import yaml

    rng = np.random.default_rng(seed)
    entries = yaml.safe_load(corpus.read_text())["commands"]
    script = []
    for _ in range(count):
        if rng.random() < meta_share:
            line = str(rng.choice(META_COMMANDS)).format(tmp=tmp)
            script.append({"line": line, "source": "meta", "cancel_after_ticks": None})
            continue
        entry = entries[int(rng.integers(len(entries)))]
        cancel = int(rng.integers(5, 120)) if rng.random() < cancel_share else None
        script.append({"line": entry["text"], "source": "reject" if "reject" in entry else f"L{entry['level']}",
                       "cancel_after_ticks": cancel})
    return script


# -------------------------------------------------------------------- the child: one session


def emit(event: dict[str, Any]) -> None:
    sys.stdout.write(json.dumps(event) + "\n")
    sys.stdout.flush()


def checkpoint(repl: Any, done: int) -> dict[str, Any]:
    gc.collect()
    smap = repl.session.services.semantic_map
    return {"event": "checkpoint", "done": done, "rss_mb": round(proc_status_mb("VmRSS"), 1),
            "peak_mb": round(proc_status_mb("VmHWM"), 1), "objects": len(gc.get_objects()),
            "furniture": len(smap.furniture) if smap is not None else 0,
            "map_objects": len(smap.objects) if smap is not None else 0,
            "sim_s": round(repl.session.sim.now_s, 1)}


ARM_OUT_M = 0.3  # gripper this far (horizontally) from the base centre: outside the 0.55 m footprint


def arm_out(sim: Any) -> bool:
    """Ground truth, for the report only: is the gripper outside the base's footprint?"""
    import math

    x, y, _ = sim.data.site(sim.names.gripper_site).xpos
    pose = sim.base.pose()
    return math.hypot(x - pose.x_m, y - pose.y_m) > ARM_OUT_M


def physics_health(sim: Any) -> tuple[bool, int]:
    """Whether qpos/qvel are finite, and MuJoCo's warning count so far (all kinds)."""
    import numpy as np

    data = sim.data
    finite = bool(np.isfinite(data.qpos).all() and np.isfinite(data.qvel).all())
    return finite, int(sum(int(w.number) for w in data.warning))


def worker(args: argparse.Namespace) -> int:
    import sim  # noqa: F401  (sets MUJOCO_GL before mujoco loads)
    from executive.repl import ReplOptions, ReplSession

    started = time.perf_counter()
    repl = ReplSession(ReplOptions(world=args.world, seed=args.seed, detector=args.detector,
                                   max_sim_time_s=args.max_sim_time))
    emit({"event": "opened", "wall_s": round(time.perf_counter() - started, 2),
          "detector": repl.options.detector or os.environ.get("ERRAND_DETECTOR") or "cnn"})
    with tempfile.TemporaryDirectory(prefix="errand-soak-") as tmp:
        script = draw_commands(args.corpus, count=args.commands, seed=args.seed, meta_share=args.meta_share,
                               cancel_share=args.cancel_share, tmp=tmp)
        emit(checkpoint(repl, 0))
        for index, item in enumerate(script, start=1):
            should_stop = None
            if item["cancel_after_ticks"] is not None:
                polls = [0]
                limit = item["cancel_after_ticks"]

                def should_stop(polls: list[int] = polls, limit: int = limit) -> bool:
                    polls[0] += 1
                    return polls[0] > limit

            emit({"event": "start", "i": index, "line": item["line"]})
            t0 = time.perf_counter()
            sim_t0 = repl.session.sim.now_s
            arm_out_before = arm_out(repl.session.sim)
            last_run = repl.last.run
            try:
                reply = repl.execute(item["line"], should_stop=should_stop)
                outcome: dict[str, Any] = {"kind": reply.kind, "code": reply.code}
                if reply.kind == "mission" and repl.last.run is not last_run:
                    result = repl.last.run.result
                    outcome.update(reason=result["reason"], collision_steps=result.get("collision_steps", 0),
                                   arm_out_before=arm_out_before, arm_out_after=arm_out(repl.session.sim))
                elif reply.kind == "error":
                    outcome["reason"] = reply.text
            except Exception as error:  # noqa: BLE001 - what the soak is here to find
                outcome = {"kind": "exception", "code": type(error).__name__,
                           "traceback": traceback.format_exc()}
            finite, warnings = physics_health(repl.session.sim)
            emit({"event": "command", "i": index, "line": item["line"], "source": item["source"],
                  "cancel_after_ticks": item["cancel_after_ticks"], **outcome,
                  "wall_s": round(time.perf_counter() - t0, 3), "sim_s": round(repl.session.sim.now_s - sim_t0, 2),
                  "physics_finite": finite, "mujoco_warnings": warnings})
            if index % args.every == 0 or index == len(script):
                emit(checkpoint(repl, index))
    return 0


# -------------------------------------------------------------------- the parent: supervise and report


def supervise(args: argparse.Namespace, argv: list[str]) -> int:
    started = time.perf_counter()
    child = subprocess.Popen([sys.executable, __file__, "--worker", *argv], stdout=subprocess.PIPE, text=True,
                             cwd=ROOT, env={**os.environ, "PYTHONPATH": str(ROOT)})
    assert child.stdout is not None
    commands: list[dict[str, Any]] = []
    checkpoints: list[dict[str, Any]] = []
    opened: dict[str, Any] = {}
    running: dict[str, Any] | None = None
    for raw in child.stdout:
        try:
            event = json.loads(raw)
        except ValueError:  # something else printed on stdout: show it, it is not ours
            print(raw, end="")
            continue
        kind = event.pop("event")
        if kind == "opened":
            opened = event
            print(f"session opened in {event['wall_s']:.1f} s wall (detector {event['detector']})")
        elif kind == "start":
            running = event
        elif kind == "command":
            running = None
            commands.append(event)
            outcome = f"{event['kind']}:{event['code']}"
            cancel = f" (cancel after {event['cancel_after_ticks']} ticks)" if event["cancel_after_ticks"] else ""
            arm = " [arm out at the start]" if event.get("arm_out_before") else ""
            print(f"{event['i']:4d} {outcome:28s} {event['wall_s']:6.2f} s  {event['line']!r}{cancel}{arm}", flush=True)
            if event["kind"] == "mission" and event["code"] not in ("success", "cancelled", "timeout"):
                print(f"          reason: {event['reason']}")
            if event["kind"] == "exception":
                print(event["traceback"])
        elif kind == "checkpoint":
            checkpoints.append(event)
            print(f"     -- after {event['done']} commands: RSS {event['rss_mb']:.1f} MB (peak {event['peak_mb']:.1f}),"
                  f" {event['objects']} Python objects, map {event['furniture']} furniture / "
                  f"{event['map_objects']} objects, sim {event['sim_s']:.0f} s", flush=True)
    returncode = child.wait()
    crashed = returncode != 0 or len(commands) < args.commands
    report = summarise(args, commands, checkpoints, opened, time.perf_counter() - started,
                       crash={"returncode": returncode, "during": running} if crashed else None)
    print_report(report)
    if args.json:
        Path(args.json).write_text(json.dumps(report, indent=2) + "\n")
    return 0 if not crashed and report["unhandled_exceptions"] == 0 else 1


def summarise(args: argparse.Namespace, commands: list[dict[str, Any]], checkpoints: list[dict[str, Any]],
              opened: dict[str, Any], wall_s: float, crash: dict[str, Any] | None) -> dict[str, Any]:
    walls = sorted(c["wall_s"] for c in commands) or [0.0]
    missions = [c for c in commands if c["kind"] == "mission"]
    warm = next((c for c in checkpoints if c["done"] >= args.every), checkpoints[0] if checkpoints else None)
    end = checkpoints[-1] if checkpoints else None
    return {
        "commands": len(commands),
        "asked": args.commands,
        "seed": args.seed,
        "detector": opened.get("detector"),
        "max_sim_time_s": args.max_sim_time,
        "crashes": 1 if crash else 0,
        "crash": crash,
        "unhandled_exceptions": sum(c["kind"] == "exception" for c in commands),
        "physics_not_finite": sum(not c["physics_finite"] for c in commands),
        "mujoco_warnings": commands[-1]["mujoco_warnings"] if commands else 0,
        "outcomes": dict(collections.Counter(f"{c['kind']}:{c['code']}" for c in commands).most_common()),
        "by_source": {source: dict(collections.Counter(f"{c['kind']}:{c['code']}" for c in commands
                                                       if c["source"] == source).most_common())
                      for source in sorted({c["source"] for c in commands})},
        "memory": checkpoints,
        "rss_growth_after_warmup_mb": round(end["rss_mb"] - warm["rss_mb"], 1) if warm and end else None,
        "open_wall_s": opened.get("wall_s"),
        "wall_s": round(wall_s, 1),
        "command_wall_s": {"median": statistics.median(walls), "p95": walls[min(len(walls) - 1, int(0.95 * len(walls)))],
                           "max": walls[-1]},
        "missions_with_collisions": sum(c.get("collision_steps", 0) > 0 for c in missions),
        "missions_ended_arm_out": sum(bool(c.get("arm_out_after")) for c in missions),
        "started_arm_out": dict(collections.Counter(c["code"] for c in missions if c.get("arm_out_before"))),
        "success_share_by_third": [round(sum(c["code"] == "success" for c in third) / len(third), 3) if third else None
                                   for third in _thirds(missions)],
        "mission_sim_s": round(sum(c["sim_s"] for c in missions), 1),
        "mission_wall_s": round(sum(c["wall_s"] for c in missions), 1),
    }


def _thirds(items: list[Any]) -> list[list[Any]]:
    n = len(items)
    return [items[: n // 3], items[n // 3: 2 * n // 3], items[2 * n // 3:]]


def print_report(report: dict[str, Any]) -> None:
    print(f"\nsoak: {report['commands']}/{report['asked']} commands in one session (seed {report['seed']}, "
          f"detector {report['detector']}, missions capped at {report['max_sim_time_s']:.0f} s sim)")
    print(f"crashes: {report['crashes']}" + (f" ({report['crash']})" if report["crash"] else ""))
    print(f"unhandled exceptions: {report['unhandled_exceptions']}")
    print(f"physics state not finite after a command: {report['physics_not_finite']}; "
          f"MuJoCo warnings: {report['mujoco_warnings']}")
    print("outcomes: " + ", ".join(f"{k} {v}" for k, v in report["outcomes"].items()))
    for source, counts in report["by_source"].items():
        print(f"  {source:7s} " + ", ".join(f"{k} {v}" for k, v in counts.items()))
    print(f"missions: {report['missions_with_collisions']} touched something; {report['missions_ended_arm_out']} "
          f"ended with the arm out of the footprint; outcomes of those that started so: "
          f"{report['started_arm_out'] or 'none'}; success share by thirds of the session: "
          f"{report['success_share_by_third']}")
    memory = report["memory"]
    if memory:
        print("RSS MB: " + ", ".join(f"{m['done']}: {m['rss_mb']:.0f}" for m in memory)
              + f"; peak {memory[-1]['peak_mb']:.0f}")
        print("Python objects: " + ", ".join(f"{m['done']}: {m['objects']}" for m in memory))
        print(f"RSS growth after warm-up ({memory[1]['done'] if len(memory) > 1 else 0} commands): "
              f"{report['rss_growth_after_warmup_mb']} MB")
    walls = report["command_wall_s"]
    ratio = report["mission_sim_s"] / report["mission_wall_s"] if report["mission_wall_s"] else 0.0
    print(f"wall: {report['wall_s']:.0f} s in all ({report['open_wall_s']} s to open); per command median "
          f"{walls['median']:.2f} s, p95 {walls['p95']:.2f} s, max {walls['max']:.2f} s; "
          f"missions {report['mission_sim_s']:.0f} s sim in {report['mission_wall_s']:.0f} s wall ({ratio:.1f}x)")


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--commands", type=int, default=300)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--world", default=None, help="default seed_apartment")
    ap.add_argument("--detector", default=None, choices=["cnn", "oracle"],
                    help="default $ERRAND_DETECTOR, else cnn (as errand repl)")
    ap.add_argument("--max-sim-time", type=float, default=30.0, help="sim seconds allowed to each mission")
    ap.add_argument("--meta-share", type=float, default=0.1, help="share of meta-commands among the lines")
    ap.add_argument("--cancel-share", type=float, default=0.1, help="share of commands cancelled part-way")
    ap.add_argument("--every", type=int, default=50, help="memory checkpoint every this many commands")
    ap.add_argument("--corpus", type=Path, default=ROOT / "bench" / "language_corpus.yaml")
    ap.add_argument("--json", default=None, help="also write the report here")
    ap.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.worker:
        return worker(args)
    return supervise(args, argv)


if __name__ == "__main__":
    sys.exit(main())
