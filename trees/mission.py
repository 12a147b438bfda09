"""The mission tree for a parsed request: one subtree per task step, in order.

Later task types (search, approach, grasp_ready, return) register their factories in
``SUBTREE_FACTORIES``; the mission tree itself does not change. With ``mapping=True`` the task
runs in a Parallel beside ``MapWhileMoving``, so every mission maps as it goes (the 2018 paper's
passive learning); the Parallel ends when the task does.
"""

from __future__ import annotations

from collections.abc import Callable

import py_trees

from executive.errors import CommandError, UserInputError
from behaviours.map_while_moving import MapWhileMoving
from executive.requests import ParsedRequest, TaskStep
from trees.navigate import navigate_subtree

SubtreeFactory = Callable[[TaskStep], py_trees.behaviour.Behaviour]


def _navigate(step: TaskStep) -> py_trees.behaviour.Behaviour:
    if not step.target:
        raise CommandError("a navigate step needs a place to go to", code="MISSING_TARGET")
    return navigate_subtree(step.target)


SUBTREE_FACTORIES: dict[str, SubtreeFactory] = {"navigate": _navigate}


def with_mapping(task: py_trees.behaviour.Behaviour, *, every_ticks: int = 3) -> py_trees.behaviour.Behaviour:
    """Parallel(task, MapWhileMoving): its status is the task's; the mapper stops with it."""
    return py_trees.composites.Parallel(
        name=f"{task.name} (mapping)",
        policy=py_trees.common.ParallelPolicy.SuccessOnSelected(children=[task], synchronise=False),
        children=[task, MapWhileMoving(every_ticks=every_ticks)],
    )


def mission_tree(request: ParsedRequest, *, mapping: bool = False) -> py_trees.behaviour.Behaviour:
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
    task = py_trees.composites.Sequence(name=f"Mission: {request.command}", memory=True, children=children)
    return with_mapping(task) if mapping else task
