"""The pan-tilt head: jerk-limited moves on its position actuators.

Usage::

    head = HeadController(model, data, names)
    goal = head.look(pan_rad=0.5, tilt_rad=0.7)
    while not goal.status.done:
        step physics for one control period; head.control(data.time)

Every ``look`` plans a rest-to-rest, time-synchronised 2-DOF ruckig profile from where the head
is; each control period the profile is sampled and written to the actuators' targets. The goal
succeeds once the profile has ended and both joints are within ``tolerance_rad`` of the target
and slower than ``settle_rate_rps``; it fails with TIMEOUT when that takes longer than the
profile plus ``timeout_margin_s``. Cancelling holds the head where it is.
"""

from __future__ import annotations

import logging

import mujoco
import numpy as np
from ruckig import InputParameter, Result, Ruckig, Trajectory

from executive.messages import GoalStatus, NavFailure
from sim.limits import require_positive
from sim.motion_goal import MotionGoal
from sim.robot_model import RobotNames

logger = logging.getLogger(__name__)


class HeadController:
    """Implements ``executive.protocols.Head``; ``control(now_s)`` runs every control period."""

    def __init__(
        self,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        names: RobotNames = RobotNames(),
        *,
        max_rate_rps: float = 1.5,
        max_accel_rps2: float = 4.0,
        max_jerk_rps3: float = 20.0,
        tolerance_rad: float = 0.02,
        settle_rate_rps: float = 0.05,
        timeout_margin_s: float = 3.0,
    ) -> None:
        require_positive(
            "HeadController", max_rate_rps=max_rate_rps, max_accel_rps2=max_accel_rps2,
            max_jerk_rps3=max_jerk_rps3, tolerance_rad=tolerance_rad,
            settle_rate_rps=settle_rate_rps, timeout_margin_s=timeout_margin_s,
        )
        self._model, self._data = model, data
        self._qpos_adr = [int(model.joint(j).qposadr[0]) for j in names.head_joints]
        self._qvel_adr = [int(model.joint(j).dofadr[0]) for j in names.head_joints]
        self._act_ids = [int(model.actuator(a).id) for a in names.head_actuators]
        self._ranges = [tuple(float(x) for x in model.actuator_ctrlrange[a]) for a in self._act_ids]
        self._limits = ([max_rate_rps] * 2, [max_accel_rps2] * 2, [max_jerk_rps3] * 2)
        self._tolerance, self._settle_rate = tolerance_rad, settle_rate_rps
        self._timeout_margin = timeout_margin_s
        self._otg = Ruckig(2)
        self._goal: MotionGoal | None = None
        self._target = np.zeros(2)
        self._trajectory: Trajectory | None = None
        self._start_s: float | None = None

    @property
    def ranges_rad(self) -> tuple[tuple[float, float], tuple[float, float]]:
        """(pan range, tilt range) the actuators accept; positive tilt looks down."""
        return self._ranges[0], self._ranges[1]  # type: ignore[return-value]

    # --- Head -------------------------------------------------------------------------------
    def angles(self) -> tuple[float, float]:
        pan, tilt = self._data.qpos[self._qpos_adr]
        return float(pan), float(tilt)

    def look(self, pan_rad: float, tilt_rad: float) -> MotionGoal:
        """Turn the head to (pan, tilt); a new goal pre-empts the previous one (CANCELLED)."""
        if self._goal is not None:
            self._goal.cancel()
        goal = MotionGoal(label="head", on_cancel=self._hold)
        for name, value, (low, high) in (("pan", pan_rad, self._ranges[0]),
                                         ("tilt", tilt_rad, self._ranges[1])):
            if not (np.isfinite(value) and low <= value <= high):
                goal.fail(NavFailure.NO_GOAL_POSE,
                          f"head {name} {value} rad is outside [{low:.2f}, {high:.2f}]")
                return goal
        self._goal = goal
        self._target = np.array([pan_rad, tilt_rad], float)
        self._trajectory = None
        self._start_s = None
        goal.set_feedback(f"turning the head to pan {pan_rad:.2f}, tilt {tilt_rad:.2f}")
        return goal

    # --- the control loop -----------------------------------------------------------------
    def control(self, now_s: float) -> None:
        """Write the head's position targets for this control period."""
        goal = self._goal
        if goal is None or goal.status is not GoalStatus.ACTIVE:
            return
        if self._trajectory is None or self._start_s is None:
            self._trajectory = self._profile()
            self._start_s = now_s
        t = now_s - self._start_s
        duration = self._trajectory.duration
        position, _, _ = self._trajectory.at_time(min(t, duration))
        self._data.ctrl[self._act_ids] = position
        if t < duration:
            return
        q = self._data.qpos[self._qpos_adr]
        qd = self._data.qvel[self._qvel_adr]
        error = np.abs(q - self._target)
        if error.max() <= self._tolerance and np.abs(qd).max() <= self._settle_rate:
            goal.succeed(f"head at pan {q[0]:.2f}, tilt {q[1]:.2f}")
        elif t > duration + self._timeout_margin:
            logger.info("head goal timed out: error %s rad", error)
            goal.fail(NavFailure.TIMEOUT, f"head {error.max():.3f} rad from its target after {t:.1f} s")

    def _profile(self) -> Trajectory:
        inp = InputParameter(2)
        inp.current_position = self._data.qpos[self._qpos_adr].tolist()
        inp.current_velocity = self._data.qvel[self._qvel_adr].tolist()
        inp.current_acceleration = [0.0, 0.0]
        inp.target_position = self._target.tolist()
        inp.target_velocity = [0.0, 0.0]
        inp.target_acceleration = [0.0, 0.0]
        inp.max_velocity, inp.max_acceleration, inp.max_jerk = self._limits
        # A head still coasting may exceed the limits; ruckig brings it back within them.
        trajectory = Trajectory(2)
        result = self._otg.calculate(inp, trajectory)
        if result not in (Result.Working, Result.Finished):
            raise RuntimeError(f"ruckig could not plan the head profile: {result}")
        return trajectory

    def _hold(self) -> None:
        self._data.ctrl[self._act_ids] = self._data.qpos[self._qpos_adr]
