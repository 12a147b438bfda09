# Furniture types. Every part is a primitive given as fractions of the instance's size
# [length (own x), width (own y), height]: `pos` is the part's centre (x, y in -0.5..0.5 from
# the footprint centre, z in 0..1 from the floor), `size` its full extents. Cylinders, spheres
# and capsules stand on the z axis; their radius is half the smaller of the x/y extents.
# `support_height`: fraction of the height where objects rest; `support_rect`: the resting
# surface as fractions [x_min, y_min, x_max, y_max] of the footprint (default: all of it).
table:
  default_size: [1.2, 0.8, 0.75]
  support_height: 1.0
  labels: [table]
  parts:
    - {name: top, shape: box, pos: [0, 0, 0.97], size: [1, 1, 0.06], rgb: [0.62, 0.45, 0.28]}
    - {name: leg_1, shape: box, pos: [0.45, 0.43, 0.47], size: [0.05, 0.07, 0.94], rgb: [0.40, 0.28, 0.16]}
    - {name: leg_2, shape: box, pos: [-0.45, 0.43, 0.47], size: [0.05, 0.07, 0.94], rgb: [0.40, 0.28, 0.16]}
    - {name: leg_3, shape: box, pos: [0.45, -0.43, 0.47], size: [0.05, 0.07, 0.94], rgb: [0.40, 0.28, 0.16]}
    - {name: leg_4, shape: box, pos: [-0.45, -0.43, 0.47], size: [0.05, 0.07, 0.94], rgb: [0.40, 0.28, 0.16]}
dining_table:
  default_size: [1.8, 0.9, 0.76]
  support_height: 1.0
  labels: [dining table, kitchen table]
  parts:
    - {name: top, shape: box, pos: [0, 0, 0.97], size: [1, 1, 0.06], rgb: [0.45, 0.27, 0.15]}
    - {name: apron, shape: box, pos: [0, 0, 0.9], size: [0.9, 0.85, 0.08], rgb: [0.35, 0.20, 0.10]}
    - {name: leg_1, shape: box, pos: [0.44, 0.42, 0.45], size: [0.05, 0.08, 0.9], rgb: [0.35, 0.20, 0.10]}
    - {name: leg_2, shape: box, pos: [-0.44, 0.42, 0.45], size: [0.05, 0.08, 0.9], rgb: [0.35, 0.20, 0.10]}
    - {name: leg_3, shape: box, pos: [0.44, -0.42, 0.45], size: [0.05, 0.08, 0.9], rgb: [0.35, 0.20, 0.10]}
    - {name: leg_4, shape: box, pos: [-0.44, -0.42, 0.45], size: [0.05, 0.08, 0.9], rgb: [0.35, 0.20, 0.10]}
coffee_table:
  default_size: [1.0, 0.6, 0.45]
  support_height: 1.0
  labels: [coffee table, low table]
  parts:
    - {name: top, shape: box, pos: [0, 0, 0.94], size: [1, 1, 0.12], rgb: [0.25, 0.18, 0.12]}
    - {name: shelf, shape: box, pos: [0, 0, 0.2], size: [0.9, 0.85, 0.06], rgb: [0.30, 0.22, 0.15]}
    - {name: leg_1, shape: box, pos: [0.45, 0.42, 0.45], size: [0.06, 0.1, 0.9], rgb: [0.15, 0.12, 0.10]}
    - {name: leg_2, shape: box, pos: [-0.45, 0.42, 0.45], size: [0.06, 0.1, 0.9], rgb: [0.15, 0.12, 0.10]}
    - {name: leg_3, shape: box, pos: [0.45, -0.42, 0.45], size: [0.06, 0.1, 0.9], rgb: [0.15, 0.12, 0.10]}
    - {name: leg_4, shape: box, pos: [-0.45, -0.42, 0.45], size: [0.06, 0.1, 0.9], rgb: [0.15, 0.12, 0.10]}
side_table:
  default_size: [0.5, 0.5, 0.55]
  support_height: 1.0
  labels: [side table, end table, small table]
  parts:
    - {name: top, shape: cylinder, pos: [0, 0, 0.96], size: [1, 1, 0.08], rgb: [0.80, 0.78, 0.72]}
    - {name: stem, shape: cylinder, pos: [0, 0, 0.5], size: [0.15, 0.15, 0.92], rgb: [0.30, 0.30, 0.32]}
    - {name: base, shape: cylinder, pos: [0, 0, 0.03], size: [0.7, 0.7, 0.06], rgb: [0.30, 0.30, 0.32]}
  support_rect: [-0.35, -0.35, 0.35, 0.35]
bedside_table:
  default_size: [0.45, 0.4, 0.55]
  support_height: 1.0
  labels: [bedside table, nightstand, night table, night stand]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.55], size: [1, 1, 0.9], rgb: [0.92, 0.90, 0.85]}
    - {name: drawer, shape: box, pos: [0.5, 0, 0.6], size: [0.04, 0.8, 0.3], rgb: [0.75, 0.70, 0.62]}
    - {name: plinth, shape: box, pos: [0, 0, 0.05], size: [0.9, 0.9, 0.1], rgb: [0.40, 0.35, 0.30]}
desk:
  default_size: [1.4, 0.7, 0.75]
  support_height: 1.0
  labels: [desk, writing desk, computer desk]
  parts:
    - {name: top, shape: box, pos: [0, 0, 0.97], size: [1, 1, 0.06], rgb: [0.95, 0.95, 0.93]}
    - {name: pedestal, shape: box, pos: [0.33, 0, 0.47], size: [0.3, 0.9, 0.94], rgb: [0.55, 0.58, 0.62]}
    - {name: leg_1, shape: box, pos: [-0.47, 0.42, 0.47], size: [0.04, 0.08, 0.94], rgb: [0.55, 0.58, 0.62]}
    - {name: leg_2, shape: box, pos: [-0.47, -0.42, 0.47], size: [0.04, 0.08, 0.94], rgb: [0.55, 0.58, 0.62]}
counter:
  default_size: [2.0, 0.6, 0.9]
  support_height: 1.0
  labels: [counter, kitchen counter, countertop, worktop]
  parts:
    - {name: top, shape: box, pos: [0, 0, 0.975], size: [1, 1, 0.05], rgb: [0.85, 0.85, 0.82]}
    - {name: cabinet, shape: box, pos: [0, -0.03, 0.5], size: [1, 0.94, 0.9], rgb: [0.55, 0.35, 0.25]}
    - {name: plinth, shape: box, pos: [0, -0.05, 0.03], size: [1, 0.9, 0.06], rgb: [0.15, 0.15, 0.15]}
workbench:
  default_size: [1.6, 0.7, 0.9]
  support_height: 1.0
  labels: [workbench, work bench, work table]
  parts:
    - {name: top, shape: box, pos: [0, 0, 0.955], size: [1, 1, 0.09], rgb: [0.70, 0.55, 0.30]}
    - {name: shelf, shape: box, pos: [0, 0, 0.2], size: [0.95, 0.9, 0.04], rgb: [0.55, 0.42, 0.22]}
    - {name: leg_1, shape: box, pos: [0.46, 0.44, 0.46], size: [0.07, 0.1, 0.92], rgb: [0.25, 0.30, 0.35]}
    - {name: leg_2, shape: box, pos: [-0.46, 0.44, 0.46], size: [0.07, 0.1, 0.92], rgb: [0.25, 0.30, 0.35]}
    - {name: leg_3, shape: box, pos: [0.46, -0.44, 0.46], size: [0.07, 0.1, 0.92], rgb: [0.25, 0.30, 0.35]}
    - {name: leg_4, shape: box, pos: [-0.46, -0.44, 0.46], size: [0.07, 0.1, 0.92], rgb: [0.25, 0.30, 0.35]}
shelf:
  default_size: [1.0, 0.4, 1.5]
  support_height: 1.0
  labels: [shelf, shelves, shelving, rack]
  parts:
    - {name: side_1, shape: box, pos: [0.48, 0, 0.5], size: [0.04, 1, 1], rgb: [0.60, 0.60, 0.62]}
    - {name: side_2, shape: box, pos: [-0.48, 0, 0.5], size: [0.04, 1, 1], rgb: [0.60, 0.60, 0.62]}
    - {name: board_1, shape: box, pos: [0, 0, 0.05], size: [0.92, 1, 0.03], rgb: [0.80, 0.80, 0.78]}
    - {name: board_2, shape: box, pos: [0, 0, 0.37], size: [0.92, 1, 0.03], rgb: [0.80, 0.80, 0.78]}
    - {name: board_3, shape: box, pos: [0, 0, 0.68], size: [0.92, 1, 0.03], rgb: [0.80, 0.80, 0.78]}
    - {name: top, shape: box, pos: [0, 0, 0.985], size: [1, 1, 0.03], rgb: [0.80, 0.80, 0.78]}
bookshelf:
  default_size: [1.0, 0.35, 1.8]
  support_height: 1.0
  labels: [bookshelf, bookcase, book shelf]
  parts:
    - {name: back, shape: box, pos: [0, -0.46, 0.5], size: [1, 0.08, 1], rgb: [0.45, 0.30, 0.18]}
    - {name: side_1, shape: box, pos: [0.48, 0, 0.5], size: [0.04, 1, 1], rgb: [0.45, 0.30, 0.18]}
    - {name: side_2, shape: box, pos: [-0.48, 0, 0.5], size: [0.04, 1, 1], rgb: [0.45, 0.30, 0.18]}
    - {name: board_1, shape: box, pos: [0, 0, 0.3], size: [0.92, 0.9, 0.02], rgb: [0.55, 0.38, 0.22]}
    - {name: board_2, shape: box, pos: [0, 0, 0.6], size: [0.92, 0.9, 0.02], rgb: [0.55, 0.38, 0.22]}
    - {name: books, shape: box, pos: [-0.1, 0.02, 0.69], size: [0.6, 0.7, 0.16], rgb: [0.20, 0.35, 0.60]}
    - {name: top, shape: box, pos: [0, 0, 0.99], size: [1, 1, 0.02], rgb: [0.45, 0.30, 0.18]}
cabinet:
  default_size: [0.8, 0.45, 0.9]
  support_height: 1.0
  labels: [cabinet, cupboard, sideboard, dresser]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.52], size: [1, 1, 0.96], rgb: [0.35, 0.45, 0.40]}
    - {name: top, shape: box, pos: [0, 0, 0.98], size: [1, 1, 0.04], rgb: [0.25, 0.30, 0.28]}
    - {name: handle, shape: box, pos: [0.5, 0, 0.8], size: [0.02, 0.3, 0.04], rgb: [0.85, 0.80, 0.50]}
    - {name: plinth, shape: box, pos: [0, 0, 0.02], size: [0.95, 0.95, 0.04], rgb: [0.10, 0.10, 0.10]}
tv_stand:
  default_size: [1.6, 0.45, 0.5]
  support_height: 1.0
  labels: [tv stand, tv table, television stand, media console]
  support_rect: [-0.5, -0.5, 0.5, 0.1]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.5], size: [1, 1, 1], rgb: [0.18, 0.18, 0.20]}
    - {name: tv, shape: box, pos: [0, 0.3, 1.9], size: [0.7, 0.06, 1.6], rgb: [0.05, 0.05, 0.06]}
    - {name: tv_foot, shape: box, pos: [0, 0.3, 1.05], size: [0.3, 0.3, 0.1], rgb: [0.10, 0.10, 0.10]}
bed:
  default_size: [2.0, 1.6, 0.55]
  support_height: 1.0
  labels: [bed, double bed]
  support_rect: [-0.48, -0.48, 0.35, 0.48]
  parts:
    - {name: frame, shape: box, pos: [0, 0, 0.25], size: [1, 1, 0.5], rgb: [0.40, 0.30, 0.22]}
    - {name: mattress, shape: box, pos: [0, 0, 0.75], size: [0.97, 0.96, 0.5], rgb: [0.92, 0.92, 0.96]}
    - {name: blanket, shape: box, pos: [-0.15, 0, 0.755], size: [0.68, 0.98, 0.49], rgb: [0.35, 0.45, 0.75]}
    - {name: headboard, shape: box, pos: [0.48, 0, 0.9], size: [0.04, 1, 1.8], rgb: [0.40, 0.30, 0.22]}
sofa:
  default_size: [2.0, 0.9, 0.85]
  support_height: 0.5
  labels: [sofa, couch, settee]
  support_rect: [-0.4, -0.2, 0.4, 0.5]
  parts:
    - {name: base, shape: box, pos: [0, 0, 0.25], size: [1, 1, 0.5], rgb: [0.30, 0.40, 0.55]}
    - {name: backrest, shape: box, pos: [0, -0.375, 0.75], size: [1, 0.25, 0.5], rgb: [0.25, 0.34, 0.48]}
    - {name: arm_1, shape: box, pos: [0.45, 0.1, 0.6], size: [0.1, 0.8, 0.2], rgb: [0.25, 0.34, 0.48]}
    - {name: arm_2, shape: box, pos: [-0.45, 0.1, 0.6], size: [0.1, 0.8, 0.2], rgb: [0.25, 0.34, 0.48]}
armchair:
  default_size: [0.85, 0.85, 0.9]
  support_height: 0.5
  labels: [armchair, arm chair, easy chair]
  support_rect: [-0.3, -0.2, 0.3, 0.5]
  parts:
    - {name: base, shape: box, pos: [0, 0, 0.25], size: [1, 1, 0.5], rgb: [0.60, 0.30, 0.25]}
    - {name: backrest, shape: box, pos: [0, -0.4, 0.75], size: [1, 0.2, 0.5], rgb: [0.50, 0.24, 0.20]}
    - {name: arm_1, shape: box, pos: [0.42, 0.1, 0.65], size: [0.16, 0.8, 0.3], rgb: [0.50, 0.24, 0.20]}
    - {name: arm_2, shape: box, pos: [-0.42, 0.1, 0.65], size: [0.16, 0.8, 0.3], rgb: [0.50, 0.24, 0.20]}
chair:
  default_size: [0.45, 0.45, 0.9]
  support_height: 0.5
  labels: [chair, seat, stool]
  support_rect: [-0.45, -0.35, 0.45, 0.45]
  parts:
    - {name: seat, shape: box, pos: [0, 0, 0.48], size: [1, 1, 0.04], rgb: [0.75, 0.55, 0.30]}
    - {name: backrest, shape: box, pos: [0, -0.46, 0.75], size: [1, 0.08, 0.5], rgb: [0.65, 0.45, 0.25]}
    - {name: leg_1, shape: box, pos: [0.45, 0.45, 0.23], size: [0.08, 0.08, 0.46], rgb: [0.30, 0.20, 0.12]}
    - {name: leg_2, shape: box, pos: [-0.45, 0.45, 0.23], size: [0.08, 0.08, 0.46], rgb: [0.30, 0.20, 0.12]}
    - {name: leg_3, shape: box, pos: [0.45, -0.45, 0.23], size: [0.08, 0.08, 0.46], rgb: [0.30, 0.20, 0.12]}
    - {name: leg_4, shape: box, pos: [-0.45, -0.45, 0.23], size: [0.08, 0.08, 0.46], rgb: [0.30, 0.20, 0.12]}
fridge:
  default_size: [0.7, 0.7, 1.8]
  support_height: 1.0
  labels: [fridge, refrigerator, freezer]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.5], size: [1, 1, 1], rgb: [0.93, 0.94, 0.95]}
    - {name: seam, shape: box, pos: [0.5, 0, 0.62], size: [0.02, 0.96, 0.01], rgb: [0.40, 0.40, 0.42]}
    - {name: handle_1, shape: box, pos: [0.51, 0.4, 0.8], size: [0.03, 0.04, 0.2], rgb: [0.55, 0.55, 0.58]}
    - {name: handle_2, shape: box, pos: [0.51, 0.4, 0.45], size: [0.03, 0.04, 0.15], rgb: [0.55, 0.55, 0.58]}
sink:
  default_size: [0.8, 0.6, 0.9]
  support_height: 1.0
  labels: [sink, kitchen sink, basin, washbasin]
  support_rect: [-0.5, -0.5, -0.2, 0.5]
  parts:
    - {name: cabinet, shape: box, pos: [0, 0, 0.47], size: [1, 1, 0.94], rgb: [0.90, 0.90, 0.92]}
    - {name: top, shape: box, pos: [0, 0, 0.97], size: [1, 1, 0.06], rgb: [0.70, 0.72, 0.75]}
    - {name: basin, shape: box, pos: [0.15, 0, 0.975], size: [0.6, 0.7, 0.055], rgb: [0.55, 0.60, 0.65]}
    - {name: tap, shape: cylinder, pos: [0.15, -0.42, 1.08], size: [0.05, 0.05, 0.2], rgb: [0.80, 0.80, 0.82]}
stove:
  default_size: [0.6, 0.6, 0.9]
  support_height: 1.0
  labels: [stove, cooker, oven, hob, range]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.48], size: [1, 1, 0.96], rgb: [0.20, 0.20, 0.22]}
    - {name: hob, shape: box, pos: [0, 0, 0.98], size: [1, 1, 0.04], rgb: [0.05, 0.05, 0.05]}
    - {name: oven_door, shape: box, pos: [0.5, 0, 0.45], size: [0.02, 0.8, 0.6], rgb: [0.35, 0.35, 0.40]}
    - {name: burner_1, shape: cylinder, pos: [0.22, 0.22, 0.99], size: [0.3, 0.3, 0.021], rgb: [0.60, 0.15, 0.10]}
    - {name: burner_2, shape: cylinder, pos: [-0.22, -0.22, 0.99], size: [0.3, 0.3, 0.021], rgb: [0.60, 0.15, 0.10]}
dishwasher:
  default_size: [0.6, 0.6, 0.85]
  support_height: 1.0
  labels: [dishwasher, dish washer]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.5], size: [1, 1, 1], rgb: [0.78, 0.80, 0.82]}
    - {name: panel, shape: box, pos: [0.5, 0, 0.92], size: [0.02, 0.9, 0.1], rgb: [0.15, 0.15, 0.18]}
    - {name: handle, shape: box, pos: [0.52, 0, 0.82], size: [0.03, 0.6, 0.03], rgb: [0.50, 0.50, 0.52]}
wardrobe:
  default_size: [1.2, 0.6, 2.0]
  support_height: 1.0
  labels: [wardrobe, closet, armoire]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.5], size: [1, 1, 1], rgb: [0.55, 0.40, 0.28]}
    - {name: door_gap, shape: box, pos: [0, 0.5, 0.5], size: [0.01, 0.02, 0.9], rgb: [0.20, 0.14, 0.10]}
    - {name: handle_1, shape: box, pos: [0.05, 0.51, 0.5], size: [0.02, 0.03, 0.1], rgb: [0.85, 0.80, 0.50]}
    - {name: handle_2, shape: box, pos: [-0.05, 0.51, 0.5], size: [0.02, 0.03, 0.1], rgb: [0.85, 0.80, 0.50]}
