# The 2018 paper's misplaced object: after the map was made the glass was put on the counter.
# The robot's memory sends it to the kitchen table first; it looks from two sides (a head sweep
# on the second), takes the miss, and finds the glass on the next most likely surface.
schema: errand/mission/v1
name: misplaced_object
world: seed_apartment
seed: 0
faults:
  - {type: move_object, object: glass_1, to: counter_1, at: [0.7, 0.15], before_step: 1}
steps:
  - command: bring me a glass
    expect: {status: success, object: glass_1, grasp_ready: true, room: hall, max_sim_time_s: 150}
