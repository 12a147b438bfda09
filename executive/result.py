"""The ``run --json`` result object of DESIGN.md."""

from __future__ import annotations

from typing import Any

from py_trees.common import Status

from executive.messages import Pose2D
from executive.requests import ParsedRequest
from executive.runner import RunOutcome
from executive.services import MissionFailure


def mission_result(
    *,
    request: ParsedRequest,
    outcome: RunOutcome,
    failure: MissionFailure | None,
    path_length_m: float,
    final_pose: Pose2D,
    extra: dict[str, Any] | None = None,
) -> dict[str, Any]:
    success = outcome.status == Status.SUCCESS
    if success:
        reason, reason_code = "", ""
    elif failure is not None:
        reason, reason_code = failure.message, failure.code
    elif outcome.timed_out:
        reason, reason_code = f"the mission did not finish within {outcome.sim_time_s:.0f} s of sim time", "timeout"
    elif outcome.cancelled:
        reason, reason_code = "cancelled", "cancelled"
    else:
        reason, reason_code = "the mission tree failed", "failed"
    result: dict[str, Any] = {
        "command": request.command,
        "level": request.level,
        "steps": [s.to_json() for s in request.steps],
        "status": "success" if success else "failure",
        "reason": reason,
        "reason_code": reason_code,
        "sim_time_s": round(outcome.sim_time_s, 3),
        "wall_time_s": round(outcome.wall_time_s, 3),
        "path_length_m": round(path_length_m, 3),
        "visited": [],
        "found": None,
        "final_pose": [round(v, 4) for v in final_pose.as_list()],
        "grasp_ready": False,
        "gripper_to_object_m": None,
        "ticks": outcome.ticks,
    }
    if extra:
        result.update(extra)
    return result
