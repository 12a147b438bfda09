"""ResolvePlace: turn the words of a command ("the kitchen") into a Place on the blackboard.

Usage: ``ResolvePlace(target="kitchen")``; writes ``place_key`` (default /nav/place).
"""

from __future__ import annotations

import py_trees
from py_trees.common import Access, Status

from behaviours.failure import record_failure, register_failure_key
from executive import blackboard_keys as keys
from executive.messages import NavFailure
from executive.protocols import UnknownPlaceError
from executive.services import Services, services_from_setup


class ResolvePlace(py_trees.behaviour.Behaviour):
    def __init__(self, *, target: str, place_key: str = keys.NAV_PLACE, name: str | None = None) -> None:
        super().__init__(name=name or f"Resolve '{target}'")
        self.target = target
        self.place_key = place_key
        self.services: Services | None = None
        self.bb = self.attach_blackboard_client(name=self.name)
        self.bb.register_key(key=place_key, access=Access.WRITE)
        register_failure_key(self.bb)

    def setup(self, **kwargs: object) -> None:
        self.services = services_from_setup(kwargs, self.name)

    def update(self) -> Status:
        assert self.services is not None, f"{self.name}: setup() was not called"
        try:
            place = self.services.places.find(self.target)
        except UnknownPlaceError as error:
            self.feedback_message = str(error)
            record_failure(self.bb, code=NavFailure.UNKNOWN_TARGET.value, message=str(error), behaviour=self.name)
            return Status.FAILURE
        self.bb.set(self.place_key, place)
        self.feedback_message = f"{place.kind} {place.id} ({place.type})"
        return Status.SUCCESS
