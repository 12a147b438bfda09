# The head camera freezes (the driver hands over its last frame again) from 3 s to 25 s, while the
# robot drives to the kitchen table and takes its first look. Mapping skips the repeated frames
# (they count as no look at all), so the look waits for fresh frames rather than calling the table
# empty; frames flow again and the glass is found there. (Before repeated frames were skipped,
# the frozen looks counted as misses, the table was marked searched, and the glass was found only
# at 342 s, after 17 surfaces.)
schema: errand/mission/v1
name: camera_dropout
world: seed_apartment
seed: 0
faults:
  - {type: camera_dropout, prob: 1.0, from_s: 3.0, until_s: 25.0, mode: stale}
steps:
  - command: bring me a glass
    expect: {status: success, object: glass_1, grasp_ready: true, room: hall, max_sim_time_s: 120}
