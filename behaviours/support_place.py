"""SupportPlace and UserGoal: where approach and return drive to.

``SupportPlace`` reads the search's sighting and writes ``/nav/place``: the mapped furniture the
target stands on (the approach then chooses a free pose beside it, facing it — never a goal
inside the furniture). ``UserGoal`` writes ``/nav/goal``: the user's pose from the world file
(the person who asked), a free pose checked when the world was loaded.
"""

from __future__ import annotations

import py_trees
from py_trees.common import Access, Status

from behaviours.failure import record_failure, register_failure_key
from behaviours.plan_search import register_search_keys
from executive import blackboard_keys as keys
from executive.messages import Place, Pose2D, Rect
from executive.protocols import UnknownPlaceError
from executive.services import Services, services_from_setup


class SupportPlace(py_trees.behaviour.Behaviour):
    def __init__(self, *, name: str = "Where it stands") -> None:
        super().__init__(name=name)
        self.services: Services | None = None
        self.bb = self.attach_blackboard_client(name=self.name)
        register_search_keys(self.bb, read=(keys.SEARCH_FOUND,))
        self.bb.register_key(key=keys.NAV_PLACE, access=Access.WRITE)
        register_failure_key(self.bb)

    def setup(self, **kwargs: object) -> None:
        self.services = services_from_setup(kwargs, self.name)

    def update(self) -> Status:
        assert self.services is not None
        found = self.bb.get(keys.SEARCH_FOUND) if self.bb.exists(keys.SEARCH_FOUND) else None
        if not found:
            message = "nothing was sighted to approach"
            record_failure(self.bb, code="no_sighting", message=message, behaviour=self.name)
            self.feedback_message = message
            return Status.FAILURE
        support = found.get("support")
        if support is None:  # seen where no mapped furniture holds it: face the object itself
            x, y, _ = found["position"]
            self.bb.set(keys.NAV_PLACE, Place("furniture", found["object"], "object",
                                              Rect(x - 0.1, y - 0.1, x + 0.1, y + 0.1), Pose2D(x, y, 0.0),
                                              (0.2, 0.2, 0.0)))
            self.feedback_message = f"{found['object']} (no support mapped)"
            return Status.SUCCESS
        try:
            self.bb.set(keys.NAV_PLACE, self.services.places.find(support))
        except UnknownPlaceError as error:
            record_failure(self.bb, code="no_support", message=str(error), behaviour=self.name)
            return Status.FAILURE
        self.feedback_message = f"{found['object']} on {support}"
        return Status.SUCCESS


class UserGoal(py_trees.behaviour.Behaviour):
    def __init__(self, *, name: str = "User's pose") -> None:
        super().__init__(name=name)
        self.services: Services | None = None
        self.bb = self.attach_blackboard_client(name=self.name)
        self.bb.register_key(key=keys.NAV_GOAL, access=Access.WRITE)

    def setup(self, **kwargs: object) -> None:
        self.services = services_from_setup(kwargs, self.name)

    def update(self) -> Status:
        assert self.services is not None
        self.bb.set(keys.NAV_GOAL, self.services.user_pose)
        pose = self.services.user_pose
        self.feedback_message = f"user at ({pose.x_m:.2f}, {pose.y_m:.2f})"
        return Status.SUCCESS
