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
    map_path: Path | None = None  # the semantic map the session started from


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


DETECTORS = ("cnn", "oracle")
PLACE_SOURCES = ("map", "world", "none")


def default_detector() -> str:
    """``$ERRAND_DETECTOR`` if set (tests use the oracle for speed), else the CNN."""
    return os.environ.get("ERRAND_DETECTOR") or "cnn"


def make_detector(name: str, sim: Any, rng: np.random.Generator) -> Any:
    """The detector called ``name``: the CNN over class-agnostic proposals, or the ground-truth oracle."""
    if name == "oracle":
        from sim.oracle_detector import OracleDetector

        return OracleDetector(sim.model, sim.data, sim.world, rng=rng)
    if name == "cnn":
        from perception.cnn_classifier import CnnClassifier, WeightsError
        from perception.detector import ProposalDetector

        try:
            classifier = CnnClassifier.load()
        except (WeightsError, OSError) as error:
            raise UserInputError(f"the CNN detector cannot load its weights ({error}); "
                                 "run `errand train-detector` or use --detector oracle", code="no_weights") from None
        return ProposalDetector(classifier.classify, rng=rng)
    raise UserInputError(f"unknown detector {name!r}; choose one of {', '.join(DETECTORS)}", code="bad_detector")


def catalog_words() -> tuple[dict[str, tuple[str, ...]], dict[str, tuple[str, ...]]]:
    from sim.catalog_loader import load_catalog

    catalog = load_catalog()
    return ({name: t.labels for name, t in catalog.room_types.items()},
            {name: t.labels for name, t in catalog.furniture_types.items()})


def world_aliases(world: Any, index: Any) -> dict[str, str]:
    """The world file's place ids -> the mapped place at the same spot (a naming bridge only).

    The robot's map has its own ids; a world id such as ``table_a`` or ``guest_bedroom`` is a name
    a person gave a place, so it is translated once to the mapped room whose polygon holds the
    world room's centre, or to the nearest mapped furniture (a same-label piece preferred) within
    1 m of the world piece's centre. Names with no mapped counterpart stay unknown. Decisions
    (where to go, how) are then made on the map alone.
    """
    import math

    aliases: dict[str, str] = {}
    for room in world.rooms:
        place = index.room_containing(*room.rect.center)
        if place is not None:
            aliases[room.id] = place.id
    furniture = [p for p in index.places() if p.kind == "furniture"]
    for item in world.furniture:
        best, best_score = None, 1.0
        for place in furniture:
            d = math.hypot(place.pose.x_m - item.pose.x_m, place.pose.y_m - item.pose.y_m)
            score = d + (0.0 if place.type == item.type else 0.5)
            if d <= 1.0 and score < best_score:
                best, best_score = place, score
        if best is not None:
            aliases[item.id] = best.id
    return aliases


def open_session(
    world_ref: str | os.PathLike[str] | Any | None = None,
    *,
    map_ref: str | os.PathLike[str] | None = None,
    seed: int = 0,
    detector: str | None = None,
    places: str = "map",
    progress: Any = None,
) -> Session:
    """A live simulation with every service wired.

    ``places``: "map" (the default) resolves commands on the semantic map — ``map_ref`` (a
    semantic map JSON) if given, else the cached map of this world and detector, built by
    exploration when absent (``executive.mapping``) — and maps while every mission runs; "world"
    resolves them on the world file's ground truth, with no camera or perception in the loop (a
    baseline for plain navigation, fastest);
    "none" starts with an empty map (used by the exploration itself). A Nav2 ``map.yaml`` as
    ``map_ref`` replaces the ray-cast grid and keeps world places.
    """
    from perception.map_places import MapPlaceIndex
    from perception.occupancy.costmap import Costmap
    from perception.occupancy.goal_poses import GridGoalPoseSelector
    from perception.occupancy.planner import GridPlanner
    from perception.semantic_map import SemanticMap
    from perception.semantic_map_io import SemanticMapError, check_same_house, load_semantic_map
    from perception.surface_memory import SurfaceMemory
    from sim.session import MujocoSession
    from sim.world_places import WorldPlaceIndex

    if places not in PLACE_SOURCES:
        raise ValueError(f"places must be one of {PLACE_SOURCES}, got {places!r}")
    detector = detector or default_detector()
    if detector not in DETECTORS:
        raise UserInputError(f"unknown detector {detector!r}; choose one of {', '.join(DETECTORS)}", code="bad_detector")
    world = world_ref if hasattr(world_ref, "rooms") else load_world_or_exit(world_ref)  # type: ignore[arg-type]
    semantic_json = map_ref is not None and Path(map_ref).suffix == ".json"
    if places == "map" and not semantic_json:
        if map_ref is not None:
            places = "world"  # a bare Nav2 grid names no places
        else:
            from executive.mapping import cached_map

            map_ref = cached_map(world, detector=detector, seed=seed, progress=progress)
            semantic_json = True
    sim = MujocoSession(world, seed=seed)
    rng = np.random.default_rng(seed)
    knowledge = _knowledge()
    memory = SurfaceMemory(knowledge)
    smap = SemanticMap(memory=memory, confirm_seen=4, confirm_confidence=0.8,
                       confirm_furniture_seen=2, confirm_min_confidence=0.15,
                       room_context=True)
    if semantic_json and places == "map":
        where = str(map_ref)
        try:
            smap, grid = load_semantic_map(map_ref, memory=memory)  # type: ignore[arg-type]
            check_same_house(sim.occupancy_grid(grid.resolution_m), grid, where=where)
        except SemanticMapError as error:
            raise UserInputError(str(error), code="bad_map") from None
    elif map_ref is not None:
        grid = load_grid(map_ref)
    else:
        grid = sim.occupancy_grid(GRID_RESOLUTION_M)
    planner = GridPlanner(Costmap.from_grid(grid))
    perceive = places != "world"
    if places == "map":
        from executive.live_places import LiveMapPlaceIndex

        place_index: Any = LiveMapPlaceIndex(world, smap)
    elif places == "world":
        place_index = WorldPlaceIndex(world)
    else:
        place_index = MapPlaceIndex(smap)
    services = Services(
        clock=SimClock(sim),
        base=sim.base,
        planner=planner,
        goal_poses=GridGoalPoseSelector(planner),
        places=place_index,
        user_pose=world.user_pose,
        rng=rng,
        camera=sim.camera() if perceive else None,
        head=sim.head if perceive else None,
        arm=sim.arm if places == "map" else None,  # exploration never reaches for anything
        detector=make_detector(detector, sim, np.random.default_rng(seed + 1)) if perceive else None,
        semantic_map=smap if perceive else None,
        memory=memory if perceive else None,
        knowledge=knowledge,
        grid=grid,
    )
    return Session(world=world, sim=sim, grid=grid, services=services,
                   map_path=Path(map_ref) if semantic_json and map_ref is not None else None)


def _knowledge() -> Any:
    from knowledge.household_knowledge import HouseholdKnowledge

    return HouseholdKnowledge.load()


def parse_command(text: str, world: Any | None = None) -> Any:
    """Parse a command, with the world's own place ids ("table_a") as extra vocabulary."""
    from knowledge.parser import load_parser
    from sim.world_places import WorldPlaceIndex

    places = WorldPlaceIndex(world).spoken_ids() if world is not None else None
    return load_parser().parse(text, places=places)


def search_oracle(session: Session) -> Any:
    """Ground truth for the ``oracle`` search strategy (a baseline, never the default): target
    class -> the mapped furniture whose footprint holds a true instance of it now, or None."""
    from sim.map_scoring import true_object_positions

    def oracle(target_class: str) -> str | None:
        smap = session.services.semantic_map
        if smap is None:
            return None
        truth = true_object_positions(session.sim.model, session.sim.data, session.world)
        for obj in session.world.objects:
            if obj.type != target_class:
                continue
            x, y, _ = truth[obj.id]
            holders = [f for f in smap.furniture if f.contains_xy(x, y, margin_m=0.1)]
            if holders:
                return min(holders, key=lambda f: (f.pose[0] - x) ** 2 + (f.pose[1] - y) ** 2).id
        return None

    return oracle
