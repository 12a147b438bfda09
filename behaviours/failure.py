"""Recording why a mission failed, as data on the blackboard (first cause wins)."""

from __future__ import annotations

import py_trees

from executive import blackboard_keys as keys
from executive.services import MissionFailure


def register_failure_key(client: py_trees.blackboard.Client) -> None:
    client.register_key(key=keys.MISSION_FAILURE, access=py_trees.common.Access.WRITE)


def record_failure(client: py_trees.blackboard.Client, *, code: str, message: str, behaviour: str) -> None:
    """Write the failure unless an earlier cause is already recorded."""
    if client.exists(keys.MISSION_FAILURE) and client.get(keys.MISSION_FAILURE) is not None:
        return
    client.set(keys.MISSION_FAILURE, MissionFailure(code=code, message=message, behaviour=behaviour))


def clear_failure(client: py_trees.blackboard.Client) -> None:
    """Forget a recorded failure the tree recovered from (the search moved on to the next
    surface, the grasp to the next pose): the mission's reason must be why it finally failed."""
    client.set(keys.MISSION_FAILURE, None)
