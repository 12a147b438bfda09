"""UntilFound: run the inspect-one-surface child again after each miss, until found or exhausted.

SUCCESS when the child succeeds (the target was seen); FAILURE when the child fails and the
search order is exhausted; otherwise RUNNING, and the child starts afresh on the next tick with
the next surface. (py_trees' Retry counts failures; a search ends when its candidates do.)
"""

from __future__ import annotations

import py_trees
from py_trees.common import Status

from behaviours.failure import clear_failure, register_failure_key
from behaviours.plan_search import register_search_keys
from executive import blackboard_keys as keys


class UntilFound(py_trees.decorators.Decorator):
    def __init__(self, child: py_trees.behaviour.Behaviour, *, name: str = "Until found") -> None:
        super().__init__(name=name, child=child)
        self.bb = self.attach_blackboard_client(name=self.name)
        register_search_keys(self.bb, read=(keys.SEARCH_EXHAUSTED,))
        register_failure_key(self.bb)

    def update(self) -> Status:
        status = self.decorated.status
        if status == Status.SUCCESS:
            return Status.SUCCESS
        if status == Status.FAILURE:
            exhausted = self.bb.exists(keys.SEARCH_EXHAUSTED) and self.bb.get(keys.SEARCH_EXHAUSTED)
            self.feedback_message = "every candidate inspected" if exhausted else "next surface"
            if exhausted:
                return Status.FAILURE
            clear_failure(self.bb)  # e.g. a surface it could not drive to: the search goes on
            return Status.RUNNING
        return status
