# The kitchen's only door is blocked by a box from the start. The map does not show it: the robot
# drives into it, gets stuck, marks the obstacle in its costmap and replans, finds no other way
# in, and reports the kitchen unreachable (with where it was blocked). The obstacle is remembered:
# other rooms are still reached, and asking for the kitchen again fails at once, without driving.
schema: errand/mission/v1
name: door_blocked
world: seed_apartment
seed: 0
faults:
  - {type: block_door, door: [kitchen, hall], at_s: 0.0}
steps:
  - command: go to the kitchen
    expect: {status: failure, reason_code: unreachable, room: hall, max_sim_time_s: 60}
  - command: go to the living room
    expect: {status: success, room: living_room}
  - command: go to the kitchen
    expect: {status: failure, reason_code: no_goal_pose, max_sim_time_s: 1}
