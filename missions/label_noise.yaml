# The detector gives a wrong label to 30 % of the objects it sees, with full confidence (a flip to
# another object type). The semantic map's label votes over many frames outvote the mistakes, and
# the search still finds the real glass and stapler.
schema: errand/mission/v1
name: label_noise
world: seed_apartment
seed: 0
faults:
  - {type: label_noise, prob: 0.3, kinds: [object]}
steps:
  - command: bring me a glass
    expect: {status: success, object: glass_1, grasp_ready: true, room: hall}
  - command: go to the office and find the stapler
    expect: {status: success, object: stapler_1, room: office}
