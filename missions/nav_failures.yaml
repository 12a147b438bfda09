# Each base goal is aborted by the controller with probability 0.5, 0.5-3 s after it starts (the base stops
# where it is). Each abort is followed by a replan from where the robot stands.
schema: errand/mission/v1
name: nav_failures
world: seed_apartment
seed: 0
faults:
  - {type: nav_failure, rate: 0.5, failure: timeout, after_s: [0.5, 3.0]}
steps:
  - command: go to the kitchen and bring me a glass
    expect: {status: success, object: glass_1, grasp_ready: true, room: hall}
  - command: go to the bedroom
    expect: {status: success, room: bedroom}
