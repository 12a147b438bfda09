"""Holonomic path follower for the MuJoCo base: jerk-limited profiles plus position feedback.

Usage::

    follower = BaseFollower(model, data, names)
    goal = follower.follow(path, final_yaw_rad=1.57)
    while not goal.status.done:
        step physics for one control period; follower.control(data.time)

The path is cut into *runs* at corners sharper than ``corner_stop_angle_rad``; the base stops at
each such corner, so it traces the planner's (collision-checked) polyline instead of cutting
across it. Each run is a 2-DOF ruckig profile, rest to rest and time-synchronised, of arc length
along the run and yaw (the turn to the final yaw is spread over the runs by length). Every control
period the profile is sampled for a reference point and velocity on the path; the command is the
reference velocity plus a proportional term on the position error, in the world frame (the base's
slide joints are world x/y). If the base falls more than ``replan_lag_m`` behind, the run's profile
is regenerated from where the base is.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass

import mujoco
import numpy as np
from ruckig import InputParameter, Result, Ruckig, Trajectory

from executive.messages import GoalStatus, NavFailure, Path2D, Pose2D
from sim.limits import require_positive
from sim.motion_goal import MotionGoal
from sim.robot_model import RobotNames

logger = logging.getLogger(__name__)


def _wrap(angle_rad: float) -> float:
    return math.atan2(math.sin(angle_rad), math.cos(angle_rad))


class _Polyline:
    """A piecewise-linear curve parameterised by arc length."""

    def __init__(self, points: np.ndarray) -> None:
        self.points = points
        seg = np.diff(points, axis=0)
        self.seg_len = np.linalg.norm(seg, axis=1)
        self.seg_dir = seg / np.maximum(self.seg_len, 1e-12)[:, None]
        self.cum = np.concatenate([[0.0], np.cumsum(self.seg_len)])
        self.length_m = float(self.cum[-1])

    def _segment(self, s: float) -> int:
        if len(self.seg_len) == 0:
            return -1
        return int(np.clip(np.searchsorted(self.cum, s, side="right") - 1, 0, len(self.seg_len) - 1))

    def point_at(self, s: float) -> np.ndarray:
        i = self._segment(s)
        if i < 0:
            return self.points[0]
        return self.points[i] + self.seg_dir[i] * float(np.clip(s - self.cum[i], 0.0, self.seg_len[i]))

    def direction_at(self, s: float) -> np.ndarray:
        i = self._segment(s)
        return np.zeros(2) if i < 0 else self.seg_dir[i]

    def project(self, p: np.ndarray) -> float:
        """Arc length of the point of the curve nearest ``p``."""
        if len(self.seg_len) == 0:
            return 0.0
        rel = p - self.points[:-1]
        along = np.clip(np.einsum("ij,ij->i", rel, self.seg_dir), 0.0, self.seg_len)
        nearest = self.points[:-1] + self.seg_dir * along[:, None]
        i = int(np.argmin(np.linalg.norm(nearest - p, axis=1)))
        return float(self.cum[i] + along[i])


@dataclass(slots=True)
class _Run:
    line: _Polyline
    yaw_start_rad: float  # unwrapped, continuous with the base's yaw joint
    yaw_end_rad: float
    offset_m: float  # arc length of the path before this run


class BaseFollower:
    """Implements ``executive.protocols.BaseController`` on the MuJoCo base's velocity actuators."""

    def __init__(
        self,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        names: RobotNames = RobotNames(),
        *,
        max_speed_mps: float = 0.6,
        max_accel_mps2: float = 0.8,
        max_jerk_mps3: float = 2.0,
        max_yaw_rate_rps: float = 1.2,
        max_yaw_accel_rps2: float = 2.0,
        max_yaw_jerk_rps3: float = 6.0,
        goal_tolerance_m: float = 0.05,
        yaw_tolerance_rad: float = 0.05,
        settle_speed_mps: float = 0.02,
        settle_yaw_rate_rps: float = 0.05,
        position_gain_per_s: float = 3.0,
        yaw_gain_per_s: float = 3.0,
        corner_stop_angle_rad: float = 0.35,
        start_snap_m: float = 0.15,
        replan_lag_m: float = 0.15,
        max_tracking_error_m: float = 0.4,
        stuck_window_s: float = 3.0,
        stuck_progress_m: float = 0.05,
        stuck_progress_rad: float = 0.1,
        timeout_factor: float = 2.0,
        timeout_margin_s: float = 10.0,
    ) -> None:
        require_positive(
            "BaseFollower", max_speed_mps=max_speed_mps, max_accel_mps2=max_accel_mps2,
            max_jerk_mps3=max_jerk_mps3, max_yaw_rate_rps=max_yaw_rate_rps,
            max_yaw_accel_rps2=max_yaw_accel_rps2, max_yaw_jerk_rps3=max_yaw_jerk_rps3,
            goal_tolerance_m=goal_tolerance_m, yaw_tolerance_rad=yaw_tolerance_rad,
            stuck_window_s=stuck_window_s, max_tracking_error_m=max_tracking_error_m,
        )
        self._model, self._data, self._names = model, data, names
        self._qpos_adr = [int(model.joint(j).qposadr[0]) for j in names.base_joints]
        self._qvel_adr = [int(model.joint(j).dofadr[0]) for j in names.base_joints]
        self._act_ids = [int(model.actuator(a).id) for a in names.base_actuators]
        self._max_speed = max_speed_mps
        self._max_yaw_rate = max_yaw_rate_rps
        self._limits = (
            [max_speed_mps, max_yaw_rate_rps],
            [max_accel_mps2, max_yaw_accel_rps2],
            [max_jerk_mps3, max_yaw_jerk_rps3],
        )
        self._goal_tol, self._yaw_tol = goal_tolerance_m, yaw_tolerance_rad
        self._settle_speed, self._settle_yaw_rate = settle_speed_mps, settle_yaw_rate_rps
        self._kp, self._kyaw = position_gain_per_s, yaw_gain_per_s
        self._corner_stop = corner_stop_angle_rad
        self._start_snap = start_snap_m
        self._replan_lag = replan_lag_m
        self._max_error = max_tracking_error_m
        self._stuck_window, self._stuck_m, self._stuck_rad = (
            stuck_window_s, stuck_progress_m, stuck_progress_rad)
        self._timeout_factor, self._timeout_margin = timeout_factor, timeout_margin_s
        self._otg = Ruckig(2)

        self._goal: MotionGoal | None = None
        self._runs: list[_Run] = []
        self._run_index = 0
        self._trajectory: Trajectory | None = None
        self._run_start_s: float | None = None
        self._goal_start_s: float | None = None
        self._deadline_s = math.inf
        self._total_m = 0.0
        self._anchor: tuple[float, float, float, float] | None = None
        self._odometer_m = 0.0
        self._last_xy = self._xy()
        self.replans = 0

    # --- BaseController -------------------------------------------------------------------
    def pose(self) -> Pose2D:
        x, y = self._xy()
        return Pose2D(float(x), float(y), _wrap(self._yaw()))

    @property
    def odometer_m(self) -> float:
        return self._odometer_m

    def follow(self, path: Path2D, final_yaw_rad: float) -> MotionGoal:
        if self._goal is not None:
            self._goal.cancel()
        goal = MotionGoal(label="base path", on_cancel=self._halt)
        if not math.isfinite(final_yaw_rad):
            goal.fail(NavFailure.NO_GOAL_POSE, f"final_yaw_rad must be finite, got {final_yaw_rad}")
            return goal
        self._runs = self._make_runs(path, final_yaw_rad)
        self._total_m = sum(run.line.length_m for run in self._runs)
        nominal_s = sum(self._profile(run, 0.0, 0.0, run.yaw_start_rad, 0.0).duration
                        for run in self._runs)
        self._goal = goal
        self._run_index = 0
        self._trajectory = None
        self._run_start_s = None
        self._goal_start_s = None
        self._deadline_s = self._timeout_factor * nominal_s + self._timeout_margin
        self._anchor = None
        goal.set_feedback(f"following path: {self._total_m:.1f} m of {self._total_m:.1f} m left")
        return goal

    def stop(self) -> None:
        if self._goal is not None:
            self._goal.cancel()
        self._halt()

    # --- the control loop -----------------------------------------------------------------
    def control(self, now_s: float) -> None:
        """Write the base velocity commands for this control period."""
        xy = self._xy()
        self._odometer_m += float(np.linalg.norm(xy - self._last_xy))
        self._last_xy = xy
        goal = self._goal
        if goal is None or goal.status is not GoalStatus.ACTIVE:
            self._halt()
            return
        if self._goal_start_s is None:
            self._goal_start_s = now_s
            self._start_run(0, now_s)
        assert self._trajectory is not None and self._run_start_s is not None

        run = self._runs[self._run_index]
        t = now_s - self._run_start_s
        if t >= self._trajectory.duration and self._run_index + 1 < len(self._runs):
            self._start_run(self._run_index + 1, now_s)
            run, t = self._runs[self._run_index], 0.0
        yaw = self._yaw()
        s_robot = run.line.project(xy)
        s_ref, v_ref, yaw_ref, w_ref = self._sample(t)
        if s_ref - s_robot > self._replan_lag:
            vel = self._vel()
            v_along = float(np.clip(vel[:2] @ run.line.direction_at(s_robot), 0.0, self._max_speed))
            w_now = float(np.clip(vel[2], -self._max_yaw_rate, self._max_yaw_rate))
            self._trajectory = self._profile(run, s_robot, v_along, yaw, w_now)
            self._run_start_s, t = now_s, 0.0
            self.replans += 1
            s_ref, v_ref, yaw_ref, w_ref = self._sample(t)

        error = run.line.point_at(s_ref) - xy
        command = v_ref * run.line.direction_at(s_ref) + self._kp * error
        speed = float(np.linalg.norm(command))
        if speed > self._max_speed:
            command *= self._max_speed / speed
        yaw_command = float(np.clip(w_ref + self._kyaw * (yaw_ref - yaw),
                                    -self._max_yaw_rate, self._max_yaw_rate))
        self._command(command[0], command[1], yaw_command)

        left_m = self._total_m - (run.offset_m + s_robot)
        goal.set_feedback(f"following path: {left_m:.1f} m of {self._total_m:.1f} m left")
        self._check_end(goal, now_s, t, xy, yaw, float(np.linalg.norm(error)))

    def _check_end(
        self, goal: MotionGoal, now_s: float, t: float, xy: np.ndarray, yaw: float, error_m: float
    ) -> None:
        assert self._trajectory is not None and self._goal_start_s is not None
        final = self._runs[-1]
        vel = self._vel()
        last_run = self._run_index == len(self._runs) - 1
        if (
            last_run
            and t >= self._trajectory.duration
            and float(np.linalg.norm(final.line.points[-1] - xy)) <= self._goal_tol
            and abs(_wrap(final.yaw_end_rad - yaw)) <= self._yaw_tol
            and float(np.linalg.norm(vel[:2])) <= self._settle_speed
            and abs(vel[2]) <= self._settle_yaw_rate
        ):
            goal.succeed(f"reached ({xy[0]:.2f}, {xy[1]:.2f}, {_wrap(yaw):.2f})")
            self._halt()
            return
        if error_m > self._max_error:
            self._end_failed(goal, NavFailure.STUCK,
                             f"tracking error {error_m:.2f} m exceeds {self._max_error:.2f} m")
            return
        if self._anchor is None or (
            math.hypot(xy[0] - self._anchor[0], xy[1] - self._anchor[1]) > self._stuck_m
            or abs(yaw - self._anchor[2]) > self._stuck_rad
        ):
            self._anchor = (float(xy[0]), float(xy[1]), yaw, now_s)
        elif now_s - self._anchor[3] > self._stuck_window:
            self._end_failed(goal, NavFailure.STUCK,
                             f"no progress for {now_s - self._anchor[3]:.1f} s at "
                             f"({xy[0]:.2f}, {xy[1]:.2f})")
            return
        if now_s - self._goal_start_s > self._deadline_s:
            self._end_failed(goal, NavFailure.TIMEOUT,
                             f"not there after {now_s - self._goal_start_s:.1f} s "
                             f"(limit {self._deadline_s:.1f} s)")

    def _end_failed(self, goal: MotionGoal, failure: NavFailure, message: str) -> None:
        logger.info("base path failed (%s): %s", failure.value, message)
        goal.fail(failure, message)
        self._halt()

    # --- profiles and paths ---------------------------------------------------------------
    def _make_runs(self, path: Path2D, final_yaw_rad: float) -> list[_Run]:
        here = self._xy()
        points = [here]
        waypoints = np.asarray(path.waypoints, dtype=float).reshape(-1, 2)
        if len(waypoints) and np.linalg.norm(waypoints[0] - here) <= self._start_snap:
            waypoints = waypoints[1:]
        for point in waypoints:
            if np.linalg.norm(point - points[-1]) > 1e-3:
                points.append(point)
        pts = np.asarray(points)
        cuts = [0]
        for i in range(1, len(pts) - 1):
            a, b = pts[i] - pts[i - 1], pts[i + 1] - pts[i]
            turn = math.atan2(a[0] * b[1] - a[1] * b[0], float(a @ b))
            if abs(turn) > self._corner_stop:
                cuts.append(i)
        cuts.append(len(pts) - 1)
        lines = [_Polyline(pts[cuts[k]:cuts[k + 1] + 1]) for k in range(len(cuts) - 1)]
        total = sum(line.length_m for line in lines)
        yaw0 = self._yaw()
        turn_total = _wrap(final_yaw_rad - yaw0)
        runs, offset, yaw = [], 0.0, yaw0
        for k, line in enumerate(lines):
            share = line.length_m / total if total > 1e-9 else float(k == len(lines) - 1)
            yaw_end = yaw0 + turn_total if k == len(lines) - 1 else yaw + turn_total * share
            runs.append(_Run(line, yaw, yaw_end, offset))
            offset += line.length_m
            yaw = yaw_end
        return runs

    def _profile(self, run: _Run, s0: float, v0: float, yaw0: float, w0: float) -> Trajectory:
        inp = InputParameter(2)
        inp.current_position = [s0, yaw0]
        inp.current_velocity = [v0, w0]
        inp.current_acceleration = [0.0, 0.0]
        inp.target_position = [run.line.length_m, run.yaw_end_rad]
        inp.target_velocity = [0.0, 0.0]
        inp.target_acceleration = [0.0, 0.0]
        inp.max_velocity, inp.max_acceleration, inp.max_jerk = self._limits
        trajectory = Trajectory(2)
        result = self._otg.calculate(inp, trajectory)
        if result not in (Result.Working, Result.Finished):
            raise RuntimeError(f"ruckig could not plan the base profile: {result} for {inp}")
        return trajectory

    def _start_run(self, index: int, now_s: float) -> None:
        self._run_index = index
        run = self._runs[index]
        self._trajectory = self._profile(run, 0.0, 0.0, run.yaw_start_rad, 0.0)
        self._run_start_s = now_s

    def _sample(self, t: float) -> tuple[float, float, float, float]:
        assert self._trajectory is not None
        position, velocity, _ = self._trajectory.at_time(min(t, self._trajectory.duration))
        return position[0], velocity[0], position[1], velocity[1]

    # --- MuJoCo access --------------------------------------------------------------------
    def _xy(self) -> np.ndarray:
        return self._data.qpos[self._qpos_adr[:2]].astype(float)

    def _yaw(self) -> float:
        return float(self._data.qpos[self._qpos_adr[2]])

    def _vel(self) -> np.ndarray:
        return self._data.qvel[self._qvel_adr].astype(float)

    def _command(self, vx: float, vy: float, wz: float) -> None:
        self._data.ctrl[self._act_ids] = (vx, vy, wz)

    def _halt(self) -> None:
        self._command(0.0, 0.0, 0.0)
