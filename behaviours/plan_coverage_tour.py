"""PlanCoverageTour: the exploration's viewpoints, from the occupancy grid, onto the blackboard.

Usage: ``PlanCoverageTour(area_per_viewpoint_m2=16.0)``; writes ``viewpoints_key``
(/explore/viewpoints), a list of Pose2D in visiting order (``perception.exploration``). Fails,
recording why, when no viewpoint is reachable.
"""

from __future__ import annotations

import py_trees
from py_trees.common import Access, Status

from behaviours.failure import record_failure, register_failure_key
from executive import blackboard_keys as keys
from executive.messages import NavFailure
from executive.services import Services, require, services_from_setup


class PlanCoverageTour(py_trees.behaviour.Behaviour):
    def __init__(
        self,
        *,
        area_per_viewpoint_m2: float = 16.0,
        viewpoints_key: str = keys.EXPLORE_VIEWPOINTS,
        name: str = "Plan coverage tour",
    ) -> None:
        super().__init__(name=name)
        self.area_per_viewpoint_m2 = area_per_viewpoint_m2
        self.viewpoints_key = viewpoints_key
        self.services: Services | None = None
        self.bb = self.attach_blackboard_client(name=self.name)
        self.bb.register_key(key=viewpoints_key, access=Access.WRITE)
        register_failure_key(self.bb)

    def setup(self, **kwargs: object) -> None:
        self.services = services_from_setup(kwargs, self.name)
        require(self.services, self.name, "grid")

    def update(self) -> Status:
        from perception.exploration import coverage_tour  # the grid tools, behind the planner

        assert self.services is not None, f"{self.name}: setup() was not called"
        tour = coverage_tour(self.services.grid, self.services.planner, self.services.base.pose(),  # type: ignore[arg-type]
                             area_per_viewpoint_m2=self.area_per_viewpoint_m2)
        if not tour:
            message = "no reachable viewpoint in the occupancy grid"
            self.feedback_message = message
            record_failure(self.bb, code=NavFailure.NO_GOAL_POSE.value, message=message, behaviour=self.name)
            return Status.FAILURE
        self.bb.set(self.viewpoints_key, list(tour))
        self.feedback_message = f"{len(tour)} viewpoints"
        return Status.SUCCESS
