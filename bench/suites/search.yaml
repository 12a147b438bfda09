# The search benchmark (the 2018 paper's experiment, redone with every strategy), as a suite.
#   errand eval bench/suites/search.yaml --workers 2 --out /tmp/search
# seed_apartment's five category tables (tools, gadgets, office supplies, kitchen things, toys),
# 4 object types from each (20 targets), each asked for by name ("find the stapler") from the
# robot's start in a fresh session on the world's cached map. unseen: the target's own sightings
# are removed from the map and the surfaces' memory first (an object put there after mapping).
# Each target gets its own seed (its index), so random shuffles differently per query.
schema: errand/eval-suite/v1
name: search
description: first-attempt success, surfaces inspected, time to sight and its ratio to oracle
worlds: [seed_apartment]
commands:
  - search_targets:
      tables: [table_a, table_b, table_c, table_d, table_e]
      per_table: 4
      condition: unseen
      seed_per_target: true
strategies: [errand, semantic, nearest, tsp, random, oracle]
seeds: [0]
detector: oracle
max_sim_time_s: 600
