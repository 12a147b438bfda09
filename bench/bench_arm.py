"""Arm benchmark: IK solve time, reachable() time, arm trajectory durations and planning cost.

Usage: .venv/bin/python bench/bench_arm.py [--world seed_apartment] [--seed 0] [--samples 300]

- IK: pre-grasp targets for every object in the world, from free base poses sampled on a ring
  0.45-0.75 m from its furniture's edge (facing the object, +-0.4 rad), FRONT for surfaces
  higher than 0.6 m, ABOVE otherwise; solve time (median, p95) for solves that succeed and for
  those that fail past the workspace gate, iterations, and the share of each failure reason.
- reachable(): the same base-pose sampling as valid-pose selection would do; median and p95 per
  call, and the share reachable.
- Trajectories: for each object that some sampled pose reaches, a session with the robot there
  runs reach-pregrasp then stow; segment durations, plan time (IK + path check), sim/wall ratio
  and grasp-readiness.
- mink per-iteration cost on the IK twin against the full session model (the reason for the twin).
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import statistics
import time
from collections import Counter

import mink
import numpy as np

from executive.messages import Pose2D
from sim.arm_ik import ApproachMode, ArmIK, pregrasp_target
from sim.arm_motion import ArmController, grasp_ready_check
from sim.session import MujocoSession
from sim.world_file import furniture_rect, load_world, support_top_m


def percentile(values: list[float], q: float) -> float:
    return float(np.percentile(values, q)) if values else math.nan


def ms(values: list[float]) -> str:
    if not values:
        return "n/a"
    return (f"median {statistics.median(values) * 1e3:.2f} ms, p95 {percentile(values, 95) * 1e3:.2f} ms"
            f" (n={len(values)})")


def rect_gap_m(rect, x: float, y: float) -> float:
    return math.hypot(max(rect.x_min_m - x, 0.0, x - rect.x_max_m),
                      max(rect.y_min_m - y, 0.0, y - rect.y_max_m))


def sample_base(rng: np.random.Generator, world, item, obj_xy: np.ndarray) -> Pose2D:
    """A free base pose 0.45-0.75 m out from the furniture's rectangle, roughly facing the object
    (clear of the other furniture and 0.3 m inside a room)."""
    rect = furniture_rect(item)
    others = [furniture_rect(f) for f in world.furniture if f.id != item.id]
    while True:
        angle = rng.uniform(-math.pi, math.pi)
        distance = rng.uniform(0.0, 1.6)
        x, y = obj_xy[0] + distance * math.cos(angle), obj_xy[1] + distance * math.sin(angle)
        if not 0.45 <= rect_gap_m(rect, x, y) <= 0.75:
            continue
        if any(rect_gap_m(other, x, y) < 0.32 for other in others):
            continue
        if not any(r.rect.x_min_m + 0.3 <= x <= r.rect.x_max_m - 0.3
                   and r.rect.y_min_m + 0.3 <= y <= r.rect.y_max_m - 0.3 for r in world.rooms):
            continue
        yaw = math.atan2(obj_xy[1] - y, obj_xy[0] - x) + rng.uniform(-0.4, 0.4)
        return Pose2D(x, y, yaw)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--world", default="seed_apartment")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--samples", type=int, default=300, help="base poses per IK/reachable run")
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)

    world = load_world(args.world)
    session = MujocoSession(world)
    started = time.perf_counter()
    ik = ArmIK.for_session(session)
    print(f"world {args.world}: IK twin built and checked in {(time.perf_counter() - started) * 1e3:.0f} ms "
          f"({ik.model.nv} DoF against the session's {session.model.nv})")

    cases = []
    for obj in world.objects:
        item = world.furniture_by_id(obj.support)
        top = support_top_m(item)
        centre = session.data.body(obj.id).xpos + np.array([0.0, 0.0, 0.03])
        mode = ApproachMode.FRONT if top > 0.6 else ApproachMode.ABOVE
        cases.append((obj.id, item, top, centre, mode))

    # --- IK solves ------------------------------------------------------------------------
    solved, failed, gated = [], [], []
    iterations: list[int] = []
    reasons: Counter[str] = Counter()
    for _ in range(args.samples):
        obj_id, item, top, centre, mode = cases[rng.integers(len(cases))]
        base = sample_base(rng, world, item, centre[:2])
        target = pregrasp_target(centre, (base.x_m, base.y_m), mode, surface_z_m=top)
        result = ik.solve(target, base)
        reasons[result.failure.value] += 1
        if result.success:
            solved.append(result.solve_time_s)
            iterations.append(result.iterations)
        elif result.iterations == 0:
            gated.append(result.solve_time_s)
        else:
            failed.append(result.solve_time_s)
    print(f"IK solve, success:            {ms(solved)}; iterations median "
          f"{statistics.median(iterations) if iterations else 'n/a'}, max {max(iterations, default=0)}")
    print(f"IK solve, failed after QP:    {ms(failed)}")
    print(f"IK solve, rejected by gate:   {ms(gated)}")
    total = sum(reasons.values())
    print("IK outcomes: " + ", ".join(f"{k} {v / total:.0%}" for k, v in reasons.most_common()))

    # --- reachable() ----------------------------------------------------------------------
    reach_times: list[float] = []
    reachable_poses: dict[str, tuple[Pose2D, ApproachMode, float]] = {}
    hits = 0
    for _ in range(args.samples):
        obj_id, item, top, centre, mode = cases[rng.integers(len(cases))]
        base = sample_base(rng, world, item, centre[:2])
        start = time.perf_counter()
        ok = ik.reachable(base, centre, mode, surface_z_m=top)
        reach_times.append(time.perf_counter() - start)
        hits += ok
        if ok and obj_id not in reachable_poses:
            reachable_poses[obj_id] = (base, mode, top)
    print(f"reachable():                  {ms(reach_times)}; reachable {hits / args.samples:.0%}")

    # --- trajectories in the live simulation ------------------------------------------------
    print(f"{'object':16s} {'mode':5s} {'plan_ms':>7s} {'reach segments s':>22s} {'stow segments s':>22s} "
          f"{'sim/wall':>8s} {'ready':>5s} result")
    reach_total, stow_total, plans = [], [], []
    outcomes: Counter[str] = Counter()
    for obj_id, (base, mode, top) in sorted(reachable_poses.items()):
        live = MujocoSession(dataclasses.replace(world, robot_start=base))
        arm = ArmController.for_session(live, ik=ik)
        centre = live.data.body(obj_id).xpos + np.array([0.0, 0.0, 0.03])
        here = live.base.pose()
        target = pregrasp_target(centre, (here.x_m, here.y_m), mode, surface_z_m=top)
        start = time.perf_counter()
        goal = arm.reach_pregrasp(target)
        plan_s = time.perf_counter() - start
        plans.append(plan_s)
        contacts = live.robot_contact_steps
        wall, sim0 = time.perf_counter(), live.now_s
        while not goal.status.done and live.now_s - sim0 < 30.0:
            live.advance(0.1)
        readiness = grasp_ready_check(live.model, live.data, target,
                                      contact_steps=live.robot_contact_steps - contacts)
        stow_segments: tuple[float, ...] = ()
        if goal.status.value == "succeeded":
            stow = arm.stow()
            stow_segments = stow.segment_durations_s
            while not stow.status.done and live.now_s - sim0 < 60.0:
                live.advance(0.1)
            stow_total.append(sum(stow_segments))
            reach_total.append(sum(goal.segment_durations_s))
        ratio = (live.now_s - sim0) / max(time.perf_counter() - wall, 1e-9)
        outcomes[goal.arm_failure.value if goal.status.value != "succeeded" else "succeeded"] += 1
        print(f"{obj_id:16s} {mode.value:5s} {plan_s * 1e3:7.1f} "
              f"{' '.join(f'{d:.1f}' for d in goal.segment_durations_s):>22s} "
              f"{' '.join(f'{d:.1f}' for d in stow_segments):>22s} {ratio:8.0f} "
              f"{'yes' if readiness.ready else 'no':>5s} "
              f"{goal.status.value}{'' if goal.status.value == 'succeeded' else ': ' + goal.feedback}")
    if reach_total:
        print(f"reach-pregrasp duration: median {statistics.median(reach_total):.1f} s, "
              f"max {max(reach_total):.1f} s; stow median {statistics.median(stow_total):.1f} s; "
              f"plan (IK + path check) {ms(plans)}")
    print("live outcomes: " + ", ".join(f"{k} {v}" for k, v in outcomes.most_common()))

    # --- why the twin -----------------------------------------------------------------------
    for label, model in (("twin", ik.model), ("full session model", session.model)):
        configuration = mink.Configuration(model, model.qpos0.copy())
        task = mink.FrameTask("gripper_site", "site", position_cost=1.0, orientation_cost=0.3)
        task.set_target(configuration.get_transform_frame_to_world("gripper_site", "site"))
        active = [model.joint(j).dofadr[0] for j in ik.active_joints]
        freeze = mink.DofFreezingTask(model, [d for d in range(model.nv) if d not in active])
        posture = mink.PostureTask(model, cost=1e-2)
        posture.set_target(configuration.q)
        start = time.perf_counter()
        for _ in range(20):
            mink.solve_ik(configuration, [task, posture], 1.0, "daqp", damping=1e-4,
                          limits=[mink.ConfigurationLimit(model)], constraints=[freeze])
        print(f"mink iteration on the {label} ({model.nv} DoF): "
              f"{(time.perf_counter() - start) / 20 * 1e3:.2f} ms")


if __name__ == "__main__":
    main()
