"""The search, approach and return subtrees.

    search:   PlanSearch -> UntilFound(inspect)
    inspect:  NextSurface -> Selector(first view: pose beside it, drive, look;
                                      local search: another side, drive, look with a head sweep;
                                      MarkSearched: Bayes miss, re-plan the rest, FAILURE)
              (every drive runs beside WatchFor: a sighting anywhere stops it)
    approach: a pose beside the surface the target was seen on, facing it, and drive there
    grasp_ready: ChooseGraspPoses -> Retry(NextGraspPose -> StowArm -> NavigateTo -> ReachPregrasp)
    return:   stow the arm, then to the user's pose, or to a named place

The search visits the robot's own mapped surfaces in the order ``strategy`` chooses (see
``behaviours.search_context``); a surface it cannot reach is skipped (the navigate failure is a
miss, not the end of the search).
"""

from __future__ import annotations

from collections.abc import Callable

import py_trees

from behaviours.choose_goal_pose import ChooseGoalPose
from behaviours.grasp import ChooseGraspPoses, NextGraspPose, ReachPregrasp, StowArm
from behaviours.inspection import MarkSearched, OtherView
from behaviours.look_for import LookFor, WatchFor
from behaviours.navigate_to import NavigateTo
from behaviours.next_surface import NextSurface
from behaviours.plan_search import PlanSearch
from behaviours.support_place import SupportPlace, UserGoal
from behaviours.until_found import UntilFound
from trees.navigate import navigate_subtree


def _drive_watching(name: str) -> py_trees.behaviour.Behaviour:
    """Drive to /nav/goal, stopped early by a sighting of the target anywhere."""
    return py_trees.composites.Parallel(
        name=name, policy=py_trees.common.ParallelPolicy.SuccessOnOne(),
        children=[NavigateTo(replans=1, name=f"{name}: drive"), WatchFor()],
    )


def inspect_subtree(*, strategy: str = "errand", seed: int = 0,
                    oracle: Callable[[str], str | None] | None = None) -> py_trees.behaviour.Behaviour:
    """Next surface; look from the best view; else from another side with a head sweep; else searched."""
    first = py_trees.composites.Sequence(
        name="First view", memory=True,
        children=[ChooseGoalPose(name="View pose"), _drive_watching("To the view"), LookFor()],
    )
    second = py_trees.composites.Sequence(
        name="Local search", memory=True,
        children=[OtherView(), _drive_watching("To the other side"), LookFor(sweep=True, name="Look and sweep")],
    )
    return py_trees.composites.Sequence(
        name="Inspect next surface", memory=True,
        children=[NextSurface(), py_trees.composites.Selector(
            name="Look at the surface", memory=True,
            children=[first, second, MarkSearched(strategy=strategy, seed=seed, oracle=oracle)])],
    )


def search_subtree(target: str, *, strategy: str = "errand", seed: int = 0,
                   oracle: Callable[[str], str | None] | None = None,
                   alternatives: tuple[tuple[str, float], ...] = ()) -> py_trees.behaviour.Behaviour:
    return py_trees.composites.Sequence(
        name=f"Search for {target}" + (f" (or {len(alternatives) - 1} more)" if len(alternatives) > 1 else ""),
        memory=True,
        children=[PlanSearch(target=target, strategy=strategy, seed=seed, oracle=oracle, alternatives=alternatives),
                  UntilFound(inspect_subtree(strategy=strategy, seed=seed, oracle=oracle))],
    )


def approach_subtree(target: str) -> py_trees.behaviour.Behaviour:
    return py_trees.composites.Sequence(
        name=f"Approach {target}", memory=True,
        children=[SupportPlace(), ChooseGoalPose(name="Approach pose"), NavigateTo(replans=1, name=f"Drive to {target}")],
    )


def grasp_ready_subtree(target: str, *, fallbacks: int = 4) -> py_trees.behaviour.Behaviour:
    """Each attempt: the next grasp pose, drive there (arm stowed), reach; a pose the base cannot
    reach or the arm cannot reach from (no clear path, a touch) falls back to the next pose."""
    attempt = py_trees.composites.Sequence(
        name="Grasp from the next pose", memory=True,
        children=[NextGraspPose(), StowArm(name="Arm in"), NavigateTo(replans=1, name="Drive to grasp pose"),
                  ReachPregrasp()],
    )
    return py_trees.composites.Sequence(
        name=f"Grasp-ready {target}", memory=True,
        children=[ChooseGraspPoses(),
                  py_trees.decorators.Retry(name="Next pose on failure", child=attempt, num_failures=fallbacks)],
    )


def return_subtree(target: str, *, stow: bool = False) -> py_trees.behaviour.Behaviour:
    first = [StowArm()] if stow else []
    if target in {"", "user"}:
        return py_trees.composites.Sequence(
            name="Return to the user", memory=True,
            children=[*first, UserGoal(), NavigateTo(replans=1, name="Drive to the user")],
        )
    if not first:
        return navigate_subtree(target)
    return py_trees.composites.Sequence(name=f"Return to {target}", memory=True,
                                        children=[*first, navigate_subtree(target)])
