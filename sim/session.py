"""A live MuJoCo simulation of one world with the robot in it.

Physics, the base controller and ground truth for scoring; implements the executive's
``Simulation`` (now_s, advance) and ``MapSource`` protocols and hands out the ``BaseController``.
"""

from __future__ import annotations

import logging
from collections.abc import Callable

import mujoco
import numpy as np

from executive.messages import OccupancyGrid, Rect
from sim.base_follower import BaseFollower
from sim.occupancy_raycast import raycast_occupancy
from sim.robot_model import RobotNames, add_robot, add_robot_keyframes
from sim.scene_builder import build_scene_spec
from sim.world_file import World

log = logging.getLogger(__name__)

CONTROL_PERIOD_S = 0.02  # the base follower runs at 50 Hz of sim time
MAX_SETTLE_S = 8.0  # objects come to rest on their furniture before the clock starts


class MujocoSession:
    def __init__(self, world: World, *, seed: int = 0, control_period_s: float = CONTROL_PERIOD_S) -> None:
        self.world = world
        self.rng = np.random.default_rng(seed)
        spec = build_scene_spec(world)
        self.names: RobotNames = add_robot(spec, world.robot_start)
        add_robot_keyframes(spec)
        self.model = spec.compile()
        self.data = mujoco.MjData(self.model)
        mujoco.mj_resetDataKeyframe(self.model, self.data, self.model.key("stow").id)
        mujoco.mj_forward(self.model, self.data)
        self.control_steps = max(1, round(control_period_s / self.model.opt.timestep))
        self.base = BaseFollower(self.model, self.data, self.names)
        root_id = self.model.body(self.names.root_body).id
        body_is_robot = self.model.body_rootid == root_id
        self.robot_geoms = np.flatnonzero(body_is_robot[self.model.geom_bodyid])
        self._robot_geom_mask = np.zeros(self.model.ngeom, dtype=bool)
        self._robot_geom_mask[self.robot_geoms] = True
        self.robot_contact_steps = 0  # control periods in which the robot touched anything
        self.controllers: list[Callable[[float], None]] = []  # e.g. HeadController.control
        self._head = None
        self._arm = None
        self._camera = None
        self._settle()
        self._t0 = self.data.time

    def _settle(self) -> None:
        """Step until every object has fallen asleep (only the robot's tree awake), at most MAX_SETTLE_S.

        Sleeping objects cost nearly nothing per step: this is most of the headless speed.
        """
        chunk = round(0.1 / self.model.opt.timestep)
        for _ in range(round(MAX_SETTLE_S / 0.1)):
            self._step(chunk)
            if self.data.ntree_awake <= 1:
                return
        log.debug("objects still awake after %.1f s of settling", MAX_SETTLE_S)

    # -- Simulation protocol ------------------------------------------------------------

    @property
    def now_s(self) -> float:
        return self.data.time - self._t0

    def advance(self, duration_s: float) -> None:
        """Step physics for ``duration_s``, running the base controller every control period."""
        steps = max(1, round(duration_s / self.model.opt.timestep))
        while steps > 0:
            chunk = min(self.control_steps, steps)
            now = self.now_s
            self.base.control(now)
            for control in self.controllers:
                control(now)
            self._step(chunk)
            if self._robot_touches_something():
                self.robot_contact_steps += 1
            steps -= chunk

    def _step(self, nstep: int) -> None:
        mujoco.mj_step(self.model, self.data, nstep=nstep)

    # -- head and camera (created on first use; the head's controller then runs every period)

    @property
    def head(self):  # -> sim.head.HeadController
        if self._head is None:
            from sim.head import HeadController

            self._head = HeadController(self.model, self.data, self.names)
            self.controllers.append(self._head.control)
        return self._head

    @property
    def arm(self):  # -> sim.arm.SimArm
        if self._arm is None:
            from sim.arm import SimArm

            self._arm = SimArm(self)
        return self._arm

    def camera(self, *, width: int = 320, height: int = 240):  # -> sim.camera.HeadCamera
        if self._camera is None:
            from sim.camera import HeadCamera

            self._camera = HeadCamera(self.model, self.data, clock=self, width=width, height=height)
        return self._camera

    # -- ground truth (scoring only) ----------------------------------------------------

    def _robot_touches_something(self) -> bool:
        ncon = self.data.ncon
        if ncon == 0:
            return False
        geoms = self.data.contact.geom[:ncon]
        return bool(self._robot_geom_mask[geoms].any())

    def room_at(self, x_m: float, y_m: float) -> str | None:
        for room in self.world.rooms:
            if room.rect.contains(x_m, y_m):
                return room.id
        return None

    # -- MapSource protocol --------------------------------------------------------------

    def occupancy_grid(self, resolution_m: float) -> OccupancyGrid:
        bounds = self.world.bounds()
        pad = 0.2  # keep the outer walls inside the map
        padded = Rect(bounds.x_min_m - pad, bounds.y_min_m - pad, bounds.x_max_m + pad, bounds.y_max_m + pad)
        return raycast_occupancy(self.model, self.data, padded, resolution_m)
