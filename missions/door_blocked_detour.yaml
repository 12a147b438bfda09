# In the large house the kitchen has two doors. Two seconds in, a box blocks the one the robot's
# shortest path uses (from the dining room); the robot gets stuck against it, marks it in its
# costmap, replans, and goes round through the hall door instead.
schema: errand/mission/v1
name: door_blocked_detour
world: large_house
seed: 0
faults:
  - {type: block_door, door: [kitchen, dining_room], at_s: 2.0}
steps:
  - command: go to the kitchen
    expect: {status: success, room: kitchen, max_sim_time_s: 120}
