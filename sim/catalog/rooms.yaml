# Room types: floor tint (RGB, 0-1) and the spoken names a command may use.
kitchen: {floor_rgb: [0.86, 0.84, 0.72], labels: [kitchen, kitchenette, cooking area]}
office: {floor_rgb: [0.70, 0.74, 0.80], labels: [office, study, home office, study room]}
bedroom: {floor_rgb: [0.80, 0.72, 0.80], labels: [bedroom, bed room, sleeping room]}
living_room: {floor_rgb: [0.78, 0.70, 0.58], labels: [living room, lounge, sitting room, family room]}
dining_room: {floor_rgb: [0.82, 0.76, 0.62], labels: [dining room, dining area]}
bathroom: {floor_rgb: [0.72, 0.84, 0.86], labels: [bathroom, washroom, restroom, toilet]}
hallway: {floor_rgb: [0.66, 0.66, 0.64], labels: [hallway, hall, corridor, entrance, entryway]}
workshop: {floor_rgb: [0.60, 0.60, 0.56], labels: [workshop, garage, tool room]}
playroom: {floor_rgb: [0.74, 0.84, 0.68], labels: [playroom, play room, nursery, kids room]}
