"""LookFor: look at the current surface until the target is seen there (or anywhere), or give up.

The head is aimed at the surface top from where the base stands; frames keep flowing into the
semantic map from ``MapWhileMoving`` beside the mission. SUCCESS once the map holds the target
seen since the search began (on this surface or elsewhere: a sighting anywhere pre-empts the
plan); after ``dwell_s`` without it the surface counts as searched, the belief takes the miss
(Bayes) and the rest of the order is re-planned from where the robot is — then FAILURE, so the
loop around it moves on.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import py_trees
from py_trees.common import Status

from behaviours import search_context as context
from behaviours.plan_search import register_search_keys
from executive import blackboard_keys as keys
from executive.protocols import GoalHandle
from executive.search_belief import bayes_update
from executive.services import Services, require, services_from_setup

HEAD_HEIGHT_M = 1.35  # the head camera above the floor (sim/robot_model.py)


def sighting(services: Services, target: str, baseline: dict[str, int]) -> dict | None:
    """The confirmed mapped object labelled ``target`` seen since the search began (more sightings
    than in ``baseline``, the map's counts then: a map loaded from disk is memory, not sight)."""
    smap = services.semantic_map
    seen = [o for o in smap.confirmed_objects if o.label == target and o.seen > baseline.get(o.id, 0)]
    if not seen:
        return None
    best = max(seen, key=lambda o: (o.confidence, o.seen))
    return {"object": best.id, "support": best.on, "sim_time_s": round(services.clock.now_s, 3),
            "position": [round(float(v), 3) for v in best.position_m]}


class LookFor(py_trees.behaviour.Behaviour):
    def __init__(self, *, strategy: str = "errand", dwell_s: float = 3.0, seed: int = 0,
                 oracle: Callable[[str], str | None] | None = None, name: str = "Look for target") -> None:
        super().__init__(name=name)
        if dwell_s <= 0:
            raise ValueError(f"{name}: dwell_s must be > 0")
        self.strategy, self.dwell_s, self.seed, self.oracle = strategy, dwell_s, seed, oracle
        self.services: Services | None = None
        self.handle: GoalHandle | None = None
        self.until_s = 0.0
        self.bb = self.attach_blackboard_client(name=self.name)
        register_search_keys(self.bb)

    def setup(self, **kwargs: object) -> None:
        self.services = services_from_setup(kwargs, self.name)
        require(self.services, self.name, "semantic_map")

    def initialise(self) -> None:
        assert self.services is not None
        self.until_s = self.services.clock.now_s + self.dwell_s
        self.handle = None
        fid = self.bb.get(keys.SEARCH_CURRENT)
        if self.services.head is not None and fid is not None:
            furniture = self.services.semantic_map.furniture_by_id(fid)
            pose = self.services.base.pose()
            x, y, _ = furniture.pose
            pan = math.remainder(math.atan2(y - pose.y_m, x - pose.x_m) - pose.yaw_rad, math.tau)
            distance = max(0.3, math.hypot(x - pose.x_m, y - pose.y_m))
            tilt = math.atan2(HEAD_HEIGHT_M - furniture.top_z_m, distance)  # positive tilt looks down
            self.handle = self.services.head.look(max(-2.4, min(2.4, pan)), max(0.0, min(1.2, tilt)))

    def update(self) -> Status:
        assert self.services is not None
        target = self.bb.get(keys.SEARCH_TARGET)
        found = sighting(self.services, target, self.bb.get(keys.SEARCH_BASELINE))
        fid = self.bb.get(keys.SEARCH_CURRENT)
        if found is not None:
            self._visited(fid)
            self.bb.set(keys.SEARCH_FOUND, found)
            self.feedback_message = f"found {target} ({found['object']} on {found['support']})"
            return Status.SUCCESS
        if self.services.clock.now_s < self.until_s:
            self.feedback_message = f"looking at {fid} for {target}"
            return Status.RUNNING
        self._visited(fid)
        belief = self.bb.get(keys.SEARCH_BELIEF)
        if fid in belief.ids():
            belief = bayes_update(belief, fid, p_detect=context.P_DETECT)
        self.bb.set(keys.SEARCH_BELIEF, belief)
        visited = self.bb.get(keys.SEARCH_VISITED)
        evidence = context.surface_evidence(self.services, target, searched=visited)
        evidence = [e for e in evidence if e.furniture_id in set(belief.ids())]
        self.bb.set(keys.SEARCH_ORDER, context.visiting_order(
            self.services, belief, evidence, strategy=self.strategy, seed=self.seed + len(visited),
            oracle_support=self.oracle(target) if self.oracle else None))
        self.feedback_message = f"{target} not on {fid}"
        return Status.FAILURE

    def _visited(self, fid: str | None) -> None:
        visited = list(self.bb.get(keys.SEARCH_VISITED))
        if fid is not None and fid not in visited:
            visited.append(fid)
        self.bb.set(keys.SEARCH_VISITED, visited)

    def terminate(self, new_status: Status) -> None:
        self.handle = None  # the head may stay where it looks; the next look pre-empts it
