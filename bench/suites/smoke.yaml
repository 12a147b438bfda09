# A quick suite over levels 1-4 on seed_apartment (a couple of minutes serially):
#   errand eval bench/suites/smoke.yaml --workers 2
name: smoke
worlds: [seed_apartment]
levels:
  1: [go to the kitchen, go to the bedroom]
  2: [find the stapler in the office]
  3: [bring me a glass]
  4: [I am thirsty]
strategies: [errand]
seeds: [0]
detector: oracle
max_sim_time_s: 300
