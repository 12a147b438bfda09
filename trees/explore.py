"""The exploration subtree: plan a coverage tour, then drive to each viewpoint and scan there.

The mapper runs beside it (``trees.mission.with_mapping``), so frames are integrated all the
way, not only at the viewpoints.
"""

from __future__ import annotations

import py_trees

from behaviours.head_scan import HeadScan
from behaviours.navigate_to import NavigateTo
from behaviours.next_viewpoint import NextViewpoint
from behaviours.plan_coverage_tour import PlanCoverageTour


def explore_subtree(
    *, area_per_viewpoint_m2: float = 16.0, tilts_rad: tuple[float, ...] = (0.15, 0.55, 0.95), pan_limit_rad: float = 2.4
) -> py_trees.behaviour.Behaviour:
    """Sequence: PlanCoverageTour -> until the tour is done: NextViewpoint -> (drive, scan) or skip.

    A viewpoint the robot cannot reach is skipped (the loop goes on), so one blocked door does
    not end the exploration.
    """
    visit = py_trees.composites.Selector(
        name="Visit or skip",
        memory=True,
        children=[
            py_trees.composites.Sequence(
                name="Drive and scan",
                memory=True,
                children=[NavigateTo(replans=1, name="Drive to viewpoint"),
                          HeadScan(tilts_rad=tilts_rad, pan_limit_rad=pan_limit_rad)],
            ),
            py_trees.behaviours.Success(name="Skip viewpoint"),
        ],
    )
    stop = py_trees.composites.Sequence(name="Each viewpoint", memory=True, children=[NextViewpoint(), visit])
    loop = py_trees.decorators.FailureIsSuccess(
        name="Until the tour is done",
        child=py_trees.decorators.Repeat(name="Repeat", child=stop, num_success=-1),
    )
    return py_trees.composites.Sequence(
        name="Explore", memory=True, children=[PlanCoverageTour(area_per_viewpoint_m2=area_per_viewpoint_m2), loop]
    )
