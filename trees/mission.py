"""The mission tree for a parsed request: one subtree per task step, in order.

Later task types (search, approach, grasp_ready, return) register their factories in
``SUBTREE_FACTORIES``; the mission tree itself does not change.
"""

from __future__ import annotations

from collections.abc import Callable

import py_trees

from executive.errors import CommandError, UserInputError
from executive.requests import ParsedRequest, TaskStep
from trees.navigate import navigate_subtree

SubtreeFactory = Callable[[TaskStep], py_trees.behaviour.Behaviour]


def _navigate(step: TaskStep) -> py_trees.behaviour.Behaviour:
    if not step.target:
        raise CommandError("a navigate step needs a place to go to", code="MISSING_TARGET")
    return navigate_subtree(step.target)


SUBTREE_FACTORIES: dict[str, SubtreeFactory] = {"navigate": _navigate}


def mission_tree(request: ParsedRequest) -> py_trees.behaviour.Behaviour:
    """Sequence of the steps' subtrees; UserInputError when a step's action is not available yet."""
    children = []
    for step in request.steps:
        factory = SUBTREE_FACTORIES.get(step.action)
        if factory is None:
            available = ", ".join(sorted(SUBTREE_FACTORIES))
            raise UserInputError(
                f"this version cannot '{step.action}' yet; available task types: {available}",
                code="unsupported_action",
            )
        children.append(factory(step))
    return py_trees.composites.Sequence(name=f"Mission: {request.command}", memory=True, children=children)
