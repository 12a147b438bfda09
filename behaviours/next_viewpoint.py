"""NextViewpoint: pop the next stop of the coverage tour into the navigation goal.

Usage: ``NextViewpoint()``; reads and shortens ``viewpoints_key`` (/explore/viewpoints), writes
``goal_key`` (/nav/goal). FAILURE when the tour is done: the loop around it ends there.
"""

from __future__ import annotations

import py_trees
from py_trees.common import Access, Status

from executive import blackboard_keys as keys


class NextViewpoint(py_trees.behaviour.Behaviour):
    def __init__(
        self, *, viewpoints_key: str = keys.EXPLORE_VIEWPOINTS, goal_key: str = keys.NAV_GOAL, name: str = "Next viewpoint"
    ) -> None:
        super().__init__(name=name)
        self.viewpoints_key, self.goal_key = viewpoints_key, goal_key
        self.visited = 0
        self.bb = self.attach_blackboard_client(name=self.name)
        self.bb.register_key(key=viewpoints_key, access=Access.WRITE)
        self.bb.register_key(key=goal_key, access=Access.WRITE)

    def update(self) -> Status:
        left = list(self.bb.get(self.viewpoints_key) or [])
        if not left:
            self.feedback_message = f"tour done after {self.visited} viewpoints"
            return Status.FAILURE
        goal = left.pop(0)
        self.bb.set(self.viewpoints_key, left)
        self.bb.set(self.goal_key, goal)
        self.visited += 1
        self.feedback_message = f"viewpoint {self.visited} ({goal.x_m:.2f}, {goal.y_m:.2f}); {len(left)} left"
        return Status.SUCCESS
