"""LookFor and WatchFor: the camera's part of the search.

``LookFor`` aims the head at the current surface and waits up to ``dwell_s`` while frames flow
into the semantic map (``MapWhileMoving`` beside the mission); with ``sweep`` the head pans across
the surface in three looks (a local search's "scan the head"). SUCCESS once the map holds the
target seen since the search began — on this surface or anywhere else, which pre-empts the plan —
else FAILURE. ``WatchFor`` runs beside a drive and succeeds as soon as such a sighting exists, so
the Parallel around them stops the drive (the base goal is cancelled) and the search ends early.
A map loaded from disk is memory, not sight: only sightings made during this search count.
"""

from __future__ import annotations

import math

import py_trees
from py_trees.common import Status

from behaviours.plan_search import register_search_keys
from executive import blackboard_keys as keys
from executive.services import Services, require, services_from_setup

HEAD_HEIGHT_M = 1.35  # the head camera above the floor (sim/robot_model.py)
SWEEP_PANS_RAD = (-0.45, 0.45, 0.0)
SETTLE_S = 1.5  # a need's lesser object seen first: look this long for a better one beside it
MIN_FRESH_FRAMES = 3  # a look is a look once this many new frames reached the map (about 1 s)
FRESH_FRAMES_WAIT_S = 10.0  # and is waited for this long past the dwell, then called a miss


def sighting(services: Services, targets: list[tuple[str, float]], baseline: dict[str, int]) -> dict | None:
    """A confirmed mapped object labelled as one of ``targets`` seen since the search began (more
    sightings than in ``baseline``, the map's counts then); the best-fitting target wins."""
    smap = services.semantic_map
    weight = dict(targets)
    seen = [o for o in smap.confirmed_objects if o.label in weight and o.seen > baseline.get(o.id, 0)]
    if not seen:
        return None
    best = max(seen, key=lambda o: (weight[o.label], o.confidence, o.seen))
    return {"object": best.id, "label": best.label, "support": best.on,
            "sim_time_s": round(services.clock.now_s, 3),
            "position": [round(float(v), 3) for v in best.position_m]}


def aim_at(services: Services, x: float, y: float, z: float, pan_offset_rad: float = 0.0) -> None:
    """Turn the head towards a world point from where the base stands (a new look pre-empts the last)."""
    if services.head is None:
        return
    pose = services.base.pose()
    pan = math.remainder(math.atan2(y - pose.y_m, x - pose.x_m) - pose.yaw_rad, math.tau) + pan_offset_rad
    tilt = math.atan2(HEAD_HEIGHT_M - z, max(0.3, math.hypot(x - pose.x_m, y - pose.y_m)))  # positive looks down
    services.head.look(max(-2.4, min(2.4, pan)), max(0.0, min(1.2, tilt)))


class _Sighting(py_trees.behaviour.Behaviour):
    def __init__(self, name: str) -> None:
        super().__init__(name=name)
        self.services: Services | None = None
        self.bb = self.attach_blackboard_client(name=self.name)
        register_search_keys(self.bb, read=(keys.SEARCH_TARGET, keys.SEARCH_TARGETS, keys.SEARCH_BASELINE,
                                            keys.SEARCH_CURRENT),
                             write=(keys.SEARCH_FOUND, keys.SEARCH_VISITED, keys.SEARCH_OUTCOMES))

    def setup(self, **kwargs: object) -> None:
        self.services = services_from_setup(kwargs, self.name)
        require(self.services, self.name, "semantic_map")

    def _found(self, *, settled: bool = True) -> bool:
        """Whether a target was sighted (written to the blackboard). Unless ``settled``, a sighting
        of a lesser alternative waits: the best one may be on the same surface, not confirmed yet."""
        assert self.services is not None
        target = self.bb.get(keys.SEARCH_TARGET)
        targets = self.bb.get(keys.SEARCH_TARGETS)
        found = sighting(self.services, targets, self.bb.get(keys.SEARCH_BASELINE))
        if found is None:
            return False
        if not settled and dict(targets)[found["label"]] < max(w for _, w in targets):
            return False
        self.bb.set(keys.SEARCH_FOUND, found)
        visited = list(self.bb.get(keys.SEARCH_VISITED))
        where = found["support"] or self.bb.get(keys.SEARCH_CURRENT)
        if where is not None and where not in visited:
            self.bb.set(keys.SEARCH_VISITED, [*visited, where])  # the surface it was seen on
        outcomes = dict(self.bb.get(keys.SEARCH_OUTCOMES))
        if where is not None:
            outcomes[where] = f"{found['label']} seen ({found['object']})"
            self.bb.set(keys.SEARCH_OUTCOMES, outcomes)
        self.feedback_message = f"found {target} ({found['object']} on {found['support']})"
        return True


class LookFor(_Sighting):
    def __init__(self, *, dwell_s: float = 3.0, sweep: bool = False, name: str = "Look for target") -> None:
        super().__init__(name)
        if dwell_s <= 0:
            raise ValueError(f"{name}: dwell_s must be > 0")
        self.dwell_s, self.sweep = dwell_s, sweep
        self.started_s = 0.0
        self.looks = 0
        self.frames_at_start: int | None = None
        self.bb.register_key(key=keys.PERCEPTION_FRAMES, access=py_trees.common.Access.READ)

    def initialise(self) -> None:
        assert self.services is not None
        self.started_s = self.services.clock.now_s
        self.looks = 0
        self.frames_at_start = self._frames()
        self._look()

    def _frames(self) -> int | None:
        """Frames integrated into the map so far (None when nothing maps: a test's fake tree)."""
        return self.bb.get(keys.PERCEPTION_FRAMES) if self.bb.exists(keys.PERCEPTION_FRAMES) else None

    def _fresh_frames(self) -> int | None:
        now = self._frames()
        return None if now is None or self.frames_at_start is None else now - self.frames_at_start

    def _look(self) -> None:
        assert self.services is not None
        fid = self.bb.get(keys.SEARCH_CURRENT)
        if fid is None:
            return
        furniture = self.services.semantic_map.furniture_by_id(fid)
        x, y, _ = furniture.pose
        offset = SWEEP_PANS_RAD[self.looks % len(SWEEP_PANS_RAD)] if self.sweep else 0.0
        aim_at(self.services, x, y, furniture.top_z_m, offset)
        self.looks += 1

    def update(self) -> Status:
        assert self.services is not None
        elapsed = self.services.clock.now_s - self.started_s
        if self._found(settled=elapsed >= SETTLE_S):
            return Status.SUCCESS
        fresh = self._fresh_frames()
        if elapsed >= self.dwell_s and fresh is not None and fresh < MIN_FRESH_FRAMES \
                and elapsed < self.dwell_s + FRESH_FRAMES_WAIT_S:
            # a frozen or blank camera: no look has happened yet, so this is no miss yet either
            self.feedback_message = f"waiting for fresh camera frames ({fresh} so far)"
            return Status.RUNNING
        if elapsed >= self.dwell_s:
            fid = self.bb.get(keys.SEARCH_CURRENT)
            pose = self.services.base.pose()
            outcomes = dict(self.bb.get(keys.SEARCH_OUTCOMES))
            seen_from = f"from ({pose.x_m:.1f}, {pose.y_m:.1f})" + (" with a head sweep" if self.sweep else "")
            if fresh is not None and fresh < MIN_FRESH_FRAMES:
                seen_from += f", but only {fresh} fresh camera frames"
            outcomes[fid] = f"{outcomes[fid]}; {seen_from}" if fid in outcomes else f"not seen {seen_from}"
            self.bb.set(keys.SEARCH_OUTCOMES, outcomes)
            self.feedback_message = f"{self.bb.get(keys.SEARCH_TARGET)} not seen on {fid}"
            return Status.FAILURE
        if self.sweep and elapsed >= self.looks * self.dwell_s / len(SWEEP_PANS_RAD):
            self._look()
        self.feedback_message = f"looking at {self.bb.get(keys.SEARCH_CURRENT)}"
        return Status.RUNNING


class WatchFor(_Sighting):
    def __init__(self, *, name: str = "Watch for target") -> None:
        super().__init__(name)

    def update(self) -> Status:
        return Status.SUCCESS if self._found() else Status.RUNNING
