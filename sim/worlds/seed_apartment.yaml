# The default world: a hallway (x 4-6) with two rooms west and three east of it, and the
# 2018 paper's five tables table_a .. table_e holding tools, gadgets, office supplies,
# kitchen utensils and toys. Objects without `at` are arranged automatically.
schema: errand/world/v1
name: seed_apartment
rooms:
  - {id: kitchen, type: kitchen, rect: [0.0, 0.0, 4.0, 6.0]}
  - {id: office, type: office, rect: [0.0, 6.0, 4.0, 12.0]}
  - {id: hall, type: hallway, rect: [4.0, 0.0, 6.0, 12.0]}
  - {id: living_room, type: living_room, rect: [6.0, 0.0, 11.0, 6.0]}
  - {id: bedroom, type: bedroom, rect: [6.0, 6.0, 11.0, 9.0]}
  - {id: workshop, type: workshop, rect: [6.0, 9.0, 11.0, 12.0]}
doors:
  - {rooms: [kitchen, hall], center: [4.0, 3.0], width: 1.0}
  - {rooms: [office, hall], center: [4.0, 9.0], width: 1.0}
  - {rooms: [living_room, hall], center: [6.0, 3.0], width: 1.0}
  - {rooms: [bedroom, hall], center: [6.0, 7.5], width: 0.9}
  - {rooms: [workshop, hall], center: [6.0, 10.5], width: 0.9}
furniture:
  # kitchen: appliances along the west wall, table D in the middle
  - {id: counter_1, type: counter, room: kitchen, pose: [0.36, 1.4, -1.5708], size: [2.0, 0.6, 0.9]}
  - {id: stove_1, type: stove, room: kitchen, pose: [0.36, 2.85, 0.0], size: [0.6, 0.6, 0.9]}
  - {id: sink_1, type: sink, room: kitchen, pose: [0.36, 3.6, -1.5708], size: [0.8, 0.6, 0.9]}
  - {id: fridge_1, type: fridge, room: kitchen, pose: [0.41, 5.0, 0.0], size: [0.7, 0.7, 1.8]}
  - {id: table_d, type: table, room: kitchen, pose: [2.3, 3.0, 0.0], size: [1.2, 0.8, 0.75]}
  # office: tables B and C, a desk with a chair, a bookshelf
  - {id: table_b, type: table, room: office, pose: [2.3, 9.3, 0.0], size: [1.2, 0.8, 0.75]}
  - {id: table_c, type: table, room: office, pose: [2.3, 7.3, 0.0], size: [1.2, 0.8, 0.75]}
  - {id: desk_1, type: desk, room: office, pose: [1.5, 11.6, 0.0], size: [1.4, 0.7, 0.75]}
  - {id: chair_1, type: chair, room: office, pose: [1.5, 10.9, 0.0], size: [0.45, 0.45, 0.9]}
  - {id: bookshelf_1, type: bookshelf, room: office, pose: [0.25, 8.5, -1.5708], size: [1.0, 0.35, 1.8]}
  # living room: sofa facing the TV, coffee table, table E
  - {id: sofa_1, type: sofa, room: living_room, pose: [8.5, 0.51, 0.0], size: [2.0, 0.9, 0.85]}
  - {id: side_table_1, type: side_table, room: living_room, pose: [10.0, 0.35, 0.0], size: [0.45, 0.45, 0.55]}
  - {id: coffee_table_1, type: coffee_table, room: living_room, pose: [8.5, 2.1, 0.0], size: [1.0, 0.6, 0.45]}
  - {id: tv_stand_1, type: tv_stand, room: living_room, pose: [10.72, 2.1, -1.5708], size: [1.6, 0.45, 0.5]}
  - {id: table_e, type: table, room: living_room, pose: [8.5, 4.3, 0.0], size: [1.2, 0.8, 0.75]}
  - {id: armchair_1, type: armchair, room: living_room, pose: [10.4, 5.5, 1.5708], size: [0.8, 0.8, 0.9]}
  # bedroom
  - {id: bed_1, type: bed, room: bedroom, pose: [9.95, 7.35, 0.0], size: [2.0, 1.6, 0.55]}
  - {id: bedside_table_1, type: bedside_table, room: bedroom, pose: [10.7, 8.6, 0.0], size: [0.45, 0.4, 0.55]}
  - {id: wardrobe_1, type: wardrobe, room: bedroom, pose: [7.2, 8.63, 3.1416], size: [1.2, 0.6, 2.0]}
  # workshop: table A, a workbench and a shelf
  - {id: table_a, type: table, room: workshop, pose: [8.3, 10.3, 0.0], size: [1.2, 0.8, 0.75]}
  - {id: workbench_1, type: workbench, room: workshop, pose: [10.58, 10.5, 1.5708], size: [1.6, 0.7, 0.9]}
  - {id: shelf_1, type: shelf, room: workshop, pose: [8.3, 11.75, 0.0], size: [1.2, 0.4, 1.5]}
  # hallway
  - {id: cabinet_1, type: cabinet, room: hall, pose: [5.0, 11.72, 0.0], size: [0.8, 0.45, 0.9]}
objects:
  # table A: hardware tools
  - {id: hammer_1, type: hammer, support: table_a}
  - {id: screwdriver_1, type: screwdriver, support: table_a}
  - {id: wrench_1, type: wrench, support: table_a}
  - {id: pliers_1, type: pliers, support: table_a}
  - {id: tape_measure_1, type: tape_measure, support: table_a}
  - {id: drill_1, type: drill, support: table_a}
  # table B: tech gadgets
  - {id: laptop_1, type: laptop, support: table_b, at: [-0.3, 0.0]}
  - {id: phone_1, type: phone, support: table_b}
  - {id: headphones_1, type: headphones, support: table_b}
  - {id: remote_control_1, type: remote_control, support: table_b}
  - {id: tablet_1, type: tablet, support: table_b}
  # table C: office supplies
  - {id: pen_1, type: pen, support: table_c}
  - {id: pencil_1, type: pencil, support: table_c}
  - {id: stapler_1, type: stapler, support: table_c}
  - {id: scissors_1, type: scissors, support: table_c}
  - {id: notebook_1, type: notebook, support: table_c}
  - {id: marker_1, type: marker, support: table_c}
  # table D: kitchen utensils
  - {id: glass_1, type: glass, support: table_d, at: [0.1, -0.2]}
  - {id: cup_1, type: cup, support: table_d}
  - {id: mug_1, type: mug, support: table_d}
  - {id: bowl_1, type: bowl, support: table_d}
  - {id: plate_1, type: plate, support: table_d}
  - {id: fork_1, type: fork, support: table_d}
  - {id: spoon_1, type: spoon, support: table_d}
  # table E: toys
  - {id: teddy_bear_1, type: teddy_bear, support: table_e}
  - {id: ball_1, type: ball, support: table_e}
  - {id: toy_car_1, type: toy_car, support: table_e}
  - {id: rubiks_cube_1, type: rubiks_cube, support: table_e}
  - {id: dice_1, type: dice, support: table_e}
  - {id: toy_blocks_1, type: toy_blocks, support: table_e}
  # elsewhere
  - {id: kettle_1, type: kettle, support: counter_1}
  - {id: cutting_board_1, type: cutting_board, support: counter_1}
  - {id: apple_1, type: apple, support: counter_1}
  - {id: keyboard_1, type: keyboard, support: desk_1}
  - {id: computer_mouse_1, type: computer_mouse, support: desk_1}
  - {id: monitor_1, type: monitor, support: desk_1}
  - {id: book_1, type: book, support: coffee_table_1}
  - {id: candle_1, type: candle, support: coffee_table_1}
  - {id: alarm_clock_1, type: alarm_clock, support: bedside_table_1, at: [0.13, 0.0]}
  - {id: lamp_1, type: lamp, support: bedside_table_1, at: [-0.1, 0.0]}
  - {id: plant_1, type: plant, support: cabinet_1}
robot: {start: [5.0, 1.5, 1.5708]}
user: {pose: [5.0, 0.6, 1.5708]}
