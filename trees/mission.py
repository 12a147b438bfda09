"""The mission tree for a parsed request: one subtree per task step, in order.

Each task type registers its factory in ``SUBTREE_FACTORIES`` (navigate, search, approach,
grasp_ready, return); the mission tree itself does not change. Factories get
the step and the mission's options (search strategy, seed). With ``mapping=True`` the task
runs in a Parallel beside ``MapWhileMoving``, so every mission maps as it goes (the 2018 paper's
passive learning); the Parallel ends when the task does.
"""

from __future__ import annotations

from collections.abc import Callable
import dataclasses
from dataclasses import dataclass

import py_trees

from behaviours.grasp import StowArm
from behaviours.map_while_moving import MapWhileMoving
from executive.errors import CommandError, UserInputError
from executive.requests import ParsedRequest, TaskStep
from trees.navigate import navigate_subtree
from trees.search import approach_subtree, grasp_ready_subtree, return_subtree, search_subtree

@dataclass(frozen=True, slots=True)
class MissionOptions:
    strategy: str = "errand"  # the search order (executive.search_order.STRATEGIES)
    seed: int = 0
    # Ground truth for the ``oracle`` strategy only (a baseline): target class -> the mapped
    # furniture id that truly holds one, or None. Wired by the composition root, never by default.
    oracle: Callable[[str], str | None] | None = None
    # A need's request: every object class that fulfils it well enough, with its score; the
    # search then takes the first of them it sees (the parse names the best as the target).
    alternatives: tuple[tuple[str, float], ...] = ()


SubtreeFactory = Callable[[TaskStep, MissionOptions], py_trees.behaviour.Behaviour]


def _target(step: TaskStep, what: str) -> str:
    if not step.target:
        raise CommandError(f"a {step.action} step needs {what}", code="MISSING_TARGET")
    return step.target


def _navigate(step: TaskStep, options: MissionOptions) -> py_trees.behaviour.Behaviour:
    return navigate_subtree(_target(step, "a place to go to"))


def _search(step: TaskStep, options: MissionOptions) -> py_trees.behaviour.Behaviour:
    return search_subtree(_target(step, "an object to look for"), strategy=options.strategy, seed=options.seed,
                          oracle=options.oracle if options.strategy == "oracle" else None,
                          alternatives=options.alternatives)


def _approach(step: TaskStep, options: MissionOptions) -> py_trees.behaviour.Behaviour:
    return approach_subtree(_target(step, "an object to approach"))


def _grasp_ready(step: TaskStep, options: MissionOptions) -> py_trees.behaviour.Behaviour:
    return grasp_ready_subtree(_target(step, "an object to reach for"))


def _return(step: TaskStep, options: MissionOptions) -> py_trees.behaviour.Behaviour:
    # after a grasp the arm is out: it stows inside the footprint before the base drives
    return return_subtree(step.target or "user", stow=True)


SUBTREE_FACTORIES: dict[str, SubtreeFactory] = {
    "navigate": _navigate, "search": _search, "approach": _approach, "grasp_ready": _grasp_ready,
    "return": _return,
}


NEED_OBJECT_MIN_SCORE = 0.5  # objects_for_need score from which an object counts as fulfilling the need
NEED_OBJECTS_MAX = 6


def need_alternatives(request: ParsedRequest) -> tuple[tuple[str, float], ...]:
    """The objects a level-4 request's need is fulfilled by, best first (from its candidates)."""
    objects = [(c.ontology_class, c.score) for c in request.candidates
               if c.kind != "need" and c.ontology_class != "unknown" and c.score >= NEED_OBJECT_MIN_SCORE]
    best: dict[str, float] = {}
    for cls, score in objects:
        best.setdefault(cls, score)  # candidates come best first
    return tuple(best.items())[:NEED_OBJECTS_MAX]


def with_mapping(task: py_trees.behaviour.Behaviour, *, every_ticks: int = 3) -> py_trees.behaviour.Behaviour:
    """Parallel(task, MapWhileMoving): its status is the task's; the mapper stops with it."""
    return py_trees.composites.Parallel(
        name=f"{task.name} (mapping)",
        policy=py_trees.common.ParallelPolicy.SuccessOnSelected(children=[task], synchronise=False),
        children=[task, MapWhileMoving(every_ticks=every_ticks)],
    )


def mission_tree(request: ParsedRequest, *, mapping: bool = False,
                 options: MissionOptions = MissionOptions()) -> py_trees.behaviour.Behaviour:
    """Sequence of the steps' subtrees; UserInputError when a step's action is not available yet."""
    if request.need and not options.alternatives:
        options = dataclasses.replace(options, alternatives=need_alternatives(request))
    children = []
    for step in request.steps:
        factory = SUBTREE_FACTORIES.get(step.action)
        if factory is None:
            available = ", ".join(sorted(SUBTREE_FACTORIES))
            raise UserInputError(
                f"this version cannot '{step.action}' yet; available task types: {available}",
                code="unsupported_action",
            )
        children.append(factory(step, options))
    # the arm goes in before anything moves: an earlier mission may have left it out
    children.insert(0, StowArm(name="Arm in", if_wired=True))
    task = py_trees.composites.Sequence(name=f"Mission: {request.command}", memory=True, children=children)
    return with_mapping(task) if mapping else task
