"""NextSurface: take the next surface of the search order as the place to go to.

Reads the order, writes the current surface and ``/nav/place`` (the mapped furniture). When the
order runs out, one broader pass follows over every mapped surface not inspected yet (those the
ranking left out included); when that runs out too the search is exhausted, and the failure lists
every surface inspected and what happened there.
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
        register_search_keys(self.bb, read=(keys.SEARCH_VISITED, keys.SEARCH_OUTCOMES, keys.SEARCH_TARGET),
                             write=(keys.SEARCH_ORDER, keys.SEARCH_CURRENT, keys.SEARCH_EXHAUSTED,
                                    keys.SEARCH_BROADENED))
        self.bb.register_key(key=keys.NAV_PLACE, access=Access.WRITE)
        register_failure_key(self.bb)

    def setup(self, **kwargs: object) -> None:
        self.services = services_from_setup(kwargs, self.name)

    def update(self) -> Status:
        assert self.services is not None
        order: list[str] = list(self.bb.get(keys.SEARCH_ORDER))
        if not order and not self.bb.get(keys.SEARCH_BROADENED):
            order = self._broader_pass()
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
        outcomes = self.bb.get(keys.SEARCH_OUTCOMES)
        report = "; ".join(f"{fid}: {outcomes.get(fid, 'inspected')}" for fid in visited)
        message = (f"{self.bb.get(keys.SEARCH_TARGET)!r} is nowhere the robot looked: "
                   f"inspected {len(visited)} surfaces ({report or 'none'})")
        record_failure(self.bb, code="not_found", message=message, behaviour=self.name)
        self.feedback_message = message
        return Status.FAILURE

    def _broader_pass(self) -> list[str]:
        """Once the ranked candidates are used up: every mapped surface not inspected yet, the
        ones left out of the ranking (too high or low to be likely) included, nearest first."""
        self.bb.set(keys.SEARCH_BROADENED, True)
        visited = set(self.bb.get(keys.SEARCH_VISITED))
        here = self.services.base.pose()
        rest = [f for f in self.services.semantic_map.furniture if f.id not in visited]
        rest.sort(key=lambda f: (f.pose[0] - here.x_m) ** 2 + (f.pose[1] - here.y_m) ** 2)
        if rest:
            self.logger.debug(f"{self.name}: broader pass over {len(rest)} surfaces")
        return [f.id for f in rest]
