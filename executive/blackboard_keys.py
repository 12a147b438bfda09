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
SEARCH_TARGET = "/search/target"  # str: the ontology class searched for (or the term as said)
SEARCH_STARTED_S = "/search/started_s"  # float: sim time the search began
SEARCH_BASELINE = "/search/baseline"  # dict[str, int]: each mapped object's sightings when it began
SEARCH_VIEWS_BASELINE = "/search/views_baseline"  # dict[str, int]: each surface's memory views when it began
SEARCH_BELIEF = "/search/belief"  # executive.search_belief.SearchBelief: where it could be
SEARCH_TRAVEL = "/search/travel"  # behaviours.search_context.TravelModel: times between candidate surfaces
SEARCH_ORDER = "/search/order"  # list[str]: mapped furniture ids still to inspect, in order
SEARCH_VISITED = "/search/visited"  # list[str]: furniture ids inspected, in order
SEARCH_CURRENT = "/search/current"  # str | None: the furniture id being inspected
SEARCH_EXHAUSTED = "/search/exhausted"  # bool: every candidate surface was inspected
SEARCH_FOUND = "/search/found"  # dict | None: {"object", "support", "sim_time_s"} of the first sighting
GRASP_POSES = "/grasp/poses"  # list[Pose2D]: base poses the arm reaches the object from, best first
GRASP_READY = "/grasp/ready"  # bool: the grasp-ready test passed
GRASP_GRIPPER_TO_OBJECT = "/grasp/gripper_to_object_m"  # float | None
GRASP_REASON = "/grasp/reason"  # str: what the grasp-ready test found
