"""OtherView and MarkSearched: the local search around one surface, and its end.

``OtherView`` sends the base to the best view of the current surface from another side (one free,
reachable pose per side, ``GoalPoseSelector.views_of``), for a second look past what occluded the
first; small surfaces, seen whole from one side, get none. ``MarkSearched`` ends an inspection
that saw nothing: the surface joins the visited list, the belief takes the miss (Bayes) and the
rest of the order is re-planned from where the robot stands; it returns FAILURE so the search
loop goes on to the next surface.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import py_trees
from py_trees.common import Access, Status

from behaviours import search_context as context
from behaviours.plan_search import register_search_keys
from executive import blackboard_keys as keys
from executive.search_belief import bayes_update
from executive.services import Services, services_from_setup

SMALL_SURFACE_M = 0.7  # both sides shorter than this: one view sees all of it
OTHER_VIEW_MIN_M = 0.8  # a second view this far from the first, at least


def mark_visited(client: py_trees.blackboard.Client, fid: str | None) -> list[str]:
    visited = list(client.get(keys.SEARCH_VISITED))
    if fid is not None and fid not in visited:
        visited.append(fid)
    client.set(keys.SEARCH_VISITED, visited)
    return visited


class OtherView(py_trees.behaviour.Behaviour):
    def __init__(self, *, name: str = "Other view") -> None:
        super().__init__(name=name)
        self.services: Services | None = None
        self.bb = self.attach_blackboard_client(name=self.name)
        self.bb.register_key(key=keys.NAV_PLACE, access=Access.READ)
        self.bb.register_key(key=keys.NAV_GOAL, access=Access.WRITE)

    def setup(self, **kwargs: object) -> None:
        self.services = services_from_setup(kwargs, self.name)

    def update(self) -> Status:
        assert self.services is not None
        place = self.bb.get(keys.NAV_PLACE)
        if max(place.rect.width_m, place.rect.height_m) < SMALL_SURFACE_M:
            self.feedback_message = f"{place.id} is small: one view saw it whole"
            return Status.FAILURE
        here = self.services.base.pose()
        views = [v for v in self.services.goal_poses.views_of(place, here)
                 if math.hypot(v.x_m - here.x_m, v.y_m - here.y_m) >= OTHER_VIEW_MIN_M]
        if not views:
            self.feedback_message = f"no other side of {place.id} to look from"
            return Status.FAILURE
        self.bb.set(keys.NAV_GOAL, views[0])
        self.feedback_message = f"view {place.id} from ({views[0].x_m:.2f}, {views[0].y_m:.2f})"
        return Status.SUCCESS


class MarkSearched(py_trees.behaviour.Behaviour):
    def __init__(self, *, strategy: str = "errand", seed: int = 0,
                 oracle: Callable[[str], str | None] | None = None, name: str = "Mark searched") -> None:
        super().__init__(name=name)
        self.strategy, self.seed, self.oracle = strategy, seed, oracle
        self.services: Services | None = None
        self.bb = self.attach_blackboard_client(name=self.name)
        register_search_keys(self.bb, read=(keys.SEARCH_CURRENT, keys.SEARCH_TARGET, keys.SEARCH_TARGETS,
                                            keys.SEARCH_VIEWS_BASELINE, keys.SEARCH_TRAVEL),
                             write=(keys.SEARCH_OUTCOMES, keys.SEARCH_BELIEF, keys.SEARCH_ORDER, keys.SEARCH_VISITED))
        self.bb.register_key(key=keys.MISSION_FAILURE, access=Access.READ)

    def setup(self, **kwargs: object) -> None:
        self.services = services_from_setup(kwargs, self.name)

    def update(self) -> Status:
        assert self.services is not None
        fid = self.bb.get(keys.SEARCH_CURRENT)
        target = self.bb.get(keys.SEARCH_TARGET)
        visited = mark_visited(self.bb, fid)
        outcomes = dict(self.bb.get(keys.SEARCH_OUTCOMES))
        if fid not in outcomes:  # no look happened: no view pose, or none the base reached
            failure = self.bb.get(keys.MISSION_FAILURE) if self.bb.exists(keys.MISSION_FAILURE) else None
            outcomes[fid] = f"not inspected: {failure.message}" if failure else "not inspected: no view of it"
            self.bb.set(keys.SEARCH_OUTCOMES, outcomes)
        belief = self.bb.get(keys.SEARCH_BELIEF)
        if fid in belief.ids():
            belief = bayes_update(belief, fid, p_detect=context.P_DETECT)
        self.bb.set(keys.SEARCH_BELIEF, belief)
        known = set(belief.ids())
        # only the searched flags and similarities are needed here: the belief itself took the miss above
        evidence = context.merge_evidence(context.evidence_for_any(
            self.services, self.bb.get(keys.SEARCH_TARGETS), searched=visited,
            views_baseline=self.bb.get(keys.SEARCH_VIEWS_BASELINE)))
        evidence = [e for e in evidence if e.furniture_id in known]
        self.bb.set(keys.SEARCH_ORDER, context.visiting_order(
            self.services, belief, evidence, strategy=self.strategy, seed=self.seed + len(visited),
            travel=self.bb.get(keys.SEARCH_TRAVEL),
            oracle_support=self.oracle(self.bb.get(keys.SEARCH_TARGETS)[0][0]) if self.oracle else None))
        self.feedback_message = f"{target} not on {fid}"
        return Status.FAILURE
