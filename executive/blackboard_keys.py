"""Blackboard keys, namespaced by producer. The one place key names are spelt."""

TASK_REQUEST = "/task/request"  # ParsedRequest being executed
NAV_PLACE = "/nav/place"  # Place resolved from the command's words
NAV_GOAL = "/nav/goal"  # Pose2D the base is sent to
NAV_PATH = "/nav/path"  # Path2D being followed
NAV_FAILURE = "/nav/failure"  # NavFailure of the last navigation attempt
MISSION_FAILURE = "/mission/failure"  # MissionFailure: why the mission failed (first cause)
PERCEPTION_PATH = "/perception/path"  # list[(x, y)]: where the robot was when each frame was taken
PERCEPTION_FRAMES = "/perception/frames"  # int: frames integrated into the semantic map so far
EXPLORE_VIEWPOINTS = "/explore/viewpoints"  # list[Pose2D]: the coverage tour still to visit
