"""The navigate subtree: resolve the place, choose a valid goal pose, drive there."""

from __future__ import annotations

import py_trees

from behaviours.choose_goal_pose import ChooseGoalPose
from behaviours.navigate_to import NavigateTo
from behaviours.resolve_place import ResolvePlace


def navigate_subtree(target: str, *, replans: int = 1) -> py_trees.behaviour.Behaviour:
    """Sequence: ResolvePlace(target) -> ChooseGoalPose -> NavigateTo (replans once when stuck)."""
    return py_trees.composites.Sequence(
        name=f"Go to {target}",
        memory=True,
        children=[
            ResolvePlace(target=target),
            ChooseGoalPose(),
            NavigateTo(replans=replans, name=f"Drive to {target}"),
        ],
    )
