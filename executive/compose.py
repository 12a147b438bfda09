"""The composition root: wires the MuJoCo backend and the grid tools into a Services bundle.

The only module of the executive that imports concrete backends (sim/, perception/).
"""

from __future__ import annotations

import logging
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from executive.clock import SimClock
from executive.errors import UserInputError
from executive.messages import OccupancyGrid
from executive.services import Services

log = logging.getLogger(__name__)

DEFAULT_WORLD = "seed_apartment"
GRID_RESOLUTION_M = 0.05


@dataclass
class Session:
    """A live simulation with the services behaviours use; kept across commands by the REPL."""

    world: Any  # sim.world_file.World
    sim: Any  # sim.session.MujocoSession
    grid: OccupancyGrid
    services: Services


def load_world_or_exit(world_ref: str | os.PathLike[str] | None) -> Any:
    from sim.world_file import WorldFileError, load_world

    try:
        return load_world(world_ref or DEFAULT_WORLD)
    except WorldFileError as error:
        raise UserInputError(str(error), code="bad_world") from None


def load_grid(map_ref: str | os.PathLike[str]) -> OccupancyGrid:
    from perception.occupancy.map_io import MapFileError, load_nav2_map

    path = Path(map_ref)
    if path.suffix == ".json":
        import json

        try:
            doc = json.loads(path.read_text())
            path = path.parent / doc["occupancy"]
        except (OSError, ValueError, KeyError, TypeError) as error:
            raise UserInputError(f"{map_ref}: not a semantic map with an 'occupancy' entry ({error})") from None
    try:
        return load_nav2_map(path)
    except MapFileError as error:
        raise UserInputError(str(error), code="bad_map") from None


def open_session(
    world_ref: str | os.PathLike[str] | None = None,
    *,
    map_ref: str | os.PathLike[str] | None = None,
    seed: int = 0,
) -> Session:
    from perception.occupancy.costmap import Costmap
    from perception.occupancy.goal_poses import GridGoalPoseSelector
    from perception.occupancy.planner import GridPlanner
    from sim.session import MujocoSession
    from sim.world_places import WorldPlaceIndex

    world = load_world_or_exit(world_ref)
    sim = MujocoSession(world, seed=seed)
    grid = load_grid(map_ref) if map_ref is not None else sim.occupancy_grid(GRID_RESOLUTION_M)
    planner = GridPlanner(Costmap.from_grid(grid))
    services = Services(
        clock=SimClock(sim),
        base=sim.base,
        planner=planner,
        goal_poses=GridGoalPoseSelector(planner),
        places=WorldPlaceIndex(world),
        user_pose=world.user_pose,
        rng=np.random.default_rng(seed),
    )
    return Session(world=world, sim=sim, grid=grid, services=services)
