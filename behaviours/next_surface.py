"""NextSurface: take the next surface of the search order as the place to go to.

Reads the order, writes the current surface and ``/nav/place`` (the mapped furniture). When the
order is empty the search is exhausted: the failure says what was inspected.
"""

from __future__ import annotations

import py_trees
from py_trees.common import Access, Status

from behaviours.failure import record_failure, register_failure_key
from behaviours.plan_search import register_search_keys
from executive import blackboard_keys as keys
from executive.protocols import UnknownPlaceError
from executive.services import Services, services_from_setup


class NextSurface(py_trees.behaviour.Behaviour):
    def __init__(self, *, name: str = "Next surface") -> None:
        super().__init__(name=name)
        self.services: Services | None = None
        self.bb = self.attach_blackboard_client(name=self.name)
        register_search_keys(self.bb)
        self.bb.register_key(key=keys.NAV_PLACE, access=Access.WRITE)
        register_failure_key(self.bb)

    def setup(self, **kwargs: object) -> None:
        self.services = services_from_setup(kwargs, self.name)

    def update(self) -> Status:
        assert self.services is not None
        order: list[str] = list(self.bb.get(keys.SEARCH_ORDER))
        while order:
            fid = order.pop(0)
            try:
                place = self.services.places.find(fid)
            except UnknownPlaceError:
                continue  # merged into another piece since the plan
            self.bb.set(keys.SEARCH_ORDER, order)
            self.bb.set(keys.SEARCH_CURRENT, fid)
            self.bb.set(keys.NAV_PLACE, place)
            self.feedback_message = f"inspect {fid} ({place.type}); {len(order)} left"
            return Status.SUCCESS
        self.bb.set(keys.SEARCH_ORDER, [])
        self.bb.set(keys.SEARCH_EXHAUSTED, True)
        visited = self.bb.get(keys.SEARCH_VISITED)
        message = (f"{self.bb.get(keys.SEARCH_TARGET)!r} is nowhere the robot looked: "
                   f"inspected {len(visited)} surfaces ({', '.join(visited) or 'none'})")
        record_failure(self.bb, code="not_found", message=message, behaviour=self.name)
        self.feedback_message = message
        return Status.FAILURE
