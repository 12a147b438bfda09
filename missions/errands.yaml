# A plain morning of errands in one session: the robot keeps its pose, map and memory from one
# step to the next. No faults; the baseline the other missions are read against.
schema: errand/mission/v1
name: errands
world: seed_apartment
seed: 0
steps:
  - command: go to the kitchen
    expect: {status: success, room: kitchen, max_sim_time_s: 40}
  - command: bring me a glass
    expect: {status: success, object: glass_1, grasp_ready: true, room: hall, max_sim_time_s: 120}
  - command: go to the office and find the stapler
    expect: {status: success, object: stapler_1, room: office}
  - command: I am thirsty
    expect: {status: success, grasp_ready: true, room: hall}
