# Object types. Parts are primitives in metres in the object's frame: origin at the centre of
# its footprint on the resting surface, z up. `pos` is the part's centre; `size` is
# box: full extents [x, y, z]; cylinder: [radius, height]; sphere: [radius];
# capsule: [radius, length of the straight part]. Cylinders and capsules lie along `axis`
# (default z). Every object rests on a flat bottom at z = 0. Mass in kg, spread by volume.
glass:
  mass: 0.2
  labels: [glass, drinking glass, tumbler]
  parts:
    - {name: body, shape: cylinder, pos: [0, 0, 0.06], size: [0.035, 0.12], rgba: [0.75, 0.88, 0.95, 0.5]}
cup:
  mass: 0.15
  labels: [cup, teacup]
  parts:
    - {name: body, shape: cylinder, pos: [0, 0, 0.045], size: [0.04, 0.09], rgb: [0.95, 0.95, 0.90]}
    - {name: saucer, shape: cylinder, pos: [0, 0, 0.004], size: [0.06, 0.008], rgb: [0.90, 0.88, 0.80]}
mug:
  mass: 0.3
  labels: [mug, coffee mug]
  parts:
    - {name: body, shape: cylinder, pos: [0, 0, 0.05], size: [0.042, 0.1], rgb: [0.80, 0.20, 0.20]}
    - {name: handle, shape: box, pos: [0.052, 0, 0.05], size: [0.02, 0.012, 0.06], rgb: [0.80, 0.20, 0.20]}
bowl:
  mass: 0.35
  labels: [bowl]
  parts:
    - {name: base, shape: cylinder, pos: [0, 0, 0.01], size: [0.045, 0.02], rgb: [0.95, 0.92, 0.80]}
    - {name: body, shape: cylinder, pos: [0, 0, 0.045], size: [0.08, 0.05], rgb: [0.95, 0.92, 0.80]}
plate:
  mass: 0.45
  labels: [plate, dish]
  parts:
    - {name: body, shape: cylinder, pos: [0, 0, 0.01], size: [0.12, 0.02], rgb: [0.97, 0.97, 0.97]}
fork:
  mass: 0.04
  labels: [fork]
  parts:
    - {name: handle, shape: box, pos: [-0.04, 0, 0.003], size: [0.12, 0.015, 0.006], rgb: [0.75, 0.75, 0.78]}
    - {name: tines, shape: box, pos: [0.06, 0, 0.003], size: [0.06, 0.025, 0.006], rgb: [0.78, 0.78, 0.80]}
knife:
  mass: 0.06
  labels: [knife, kitchen knife]
  parts:
    - {name: handle, shape: box, pos: [-0.06, 0, 0.008], size: [0.1, 0.022, 0.016], rgb: [0.12, 0.12, 0.12]}
    - {name: blade, shape: box, pos: [0.06, 0, 0.005], size: [0.14, 0.025, 0.01], rgb: [0.80, 0.82, 0.85]}
spoon:
  mass: 0.04
  labels: [spoon, teaspoon]
  parts:
    - {name: handle, shape: box, pos: [-0.03, 0, 0.003], size: [0.12, 0.014, 0.006], rgb: [0.75, 0.75, 0.78]}
    - {name: head, shape: cylinder, pos: [0.06, 0, 0.005], size: [0.02, 0.01], rgb: [0.78, 0.78, 0.80]}
pan:
  mass: 1.1
  labels: [pan, frying pan, skillet]
  parts:
    - {name: body, shape: cylinder, pos: [0, 0, 0.025], size: [0.12, 0.05], rgb: [0.15, 0.15, 0.16]}
    - {name: handle, shape: box, pos: [0.2, 0, 0.04], size: [0.16, 0.03, 0.02], rgb: [0.10, 0.08, 0.06]}
kettle:
  mass: 1.0
  labels: [kettle, electric kettle]
  parts:
    - {name: base, shape: cylinder, pos: [0, 0, 0.01], size: [0.08, 0.02], rgb: [0.10, 0.10, 0.10]}
    - {name: body, shape: cylinder, pos: [0, 0, 0.1], size: [0.075, 0.16], rgb: [0.82, 0.82, 0.85]}
    - {name: handle, shape: box, pos: [-0.085, 0, 0.12], size: [0.03, 0.025, 0.14], rgb: [0.10, 0.10, 0.10]}
    - {name: spout, shape: box, pos: [0.085, 0, 0.15], size: [0.04, 0.025, 0.03], rgb: [0.82, 0.82, 0.85]}
cutting_board:
  mass: 0.8
  labels: [cutting board, chopping board]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.01], size: [0.35, 0.24, 0.02], rgb: [0.82, 0.65, 0.42]}
water_bottle:
  mass: 0.5
  labels: [water bottle, bottle, water]
  parts:
    - {name: body, shape: cylinder, pos: [0, 0, 0.1], size: [0.034, 0.2], rgba: [0.55, 0.75, 0.95, 0.7]}
    - {name: cap, shape: cylinder, pos: [0, 0, 0.21], size: [0.015, 0.02], rgb: [0.10, 0.30, 0.80]}
soda_can:
  mass: 0.35
  labels: [soda can, soda, can, coke, soft drink]
  parts:
    - {name: body, shape: cylinder, pos: [0, 0, 0.061], size: [0.033, 0.122], rgb: [0.85, 0.10, 0.10]}
juice_box:
  mass: 0.22
  labels: [juice box, juice, orange juice]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.055], size: [0.06, 0.04, 0.11], rgb: [1.00, 0.60, 0.10]}
    - {name: straw, shape: box, pos: [0.015, 0, 0.12], size: [0.005, 0.005, 0.02], rgb: [1.00, 1.00, 1.00]}
milk_carton:
  mass: 1.0
  labels: [milk carton, milk]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.1], size: [0.07, 0.07, 0.2], rgb: [0.97, 0.97, 0.97]}
    - {name: label, shape: box, pos: [0, 0, 0.1], size: [0.072, 0.072, 0.06], rgb: [0.20, 0.45, 0.85]}
    - {name: top, shape: box, pos: [0, 0, 0.215], size: [0.07, 0.03, 0.03], rgb: [0.97, 0.97, 0.97]}
apple:
  mass: 0.18
  labels: [apple, fruit]
  parts:
    - {name: base, shape: box, pos: [0, 0, 0.004], size: [0.036, 0.036, 0.008], rgb: [0.70, 0.10, 0.08]}
    - {name: body, shape: sphere, pos: [0, 0, 0.04], size: [0.038], rgb: [0.80, 0.12, 0.10]}
    - {name: stem, shape: box, pos: [0, 0, 0.082], size: [0.004, 0.004, 0.012], rgb: [0.35, 0.25, 0.10]}
banana:
  mass: 0.12
  labels: [banana, fruit]
  parts:
    - {name: body, shape: capsule, axis: x, pos: [0, 0, 0.018], size: [0.018, 0.14], rgb: [0.98, 0.88, 0.20]}
    - {name: base, shape: box, pos: [0, 0, 0.003], size: [0.12, 0.02, 0.006], rgb: [0.95, 0.85, 0.20]}
    - {name: tip, shape: box, pos: [0.1, 0, 0.02], size: [0.012, 0.01, 0.01], rgb: [0.35, 0.25, 0.10]}
orange:
  mass: 0.2
  labels: [orange, fruit]
  parts:
    - {name: base, shape: box, pos: [0, 0, 0.004], size: [0.038, 0.038, 0.008], rgb: [0.95, 0.50, 0.05]}
    - {name: body, shape: sphere, pos: [0, 0, 0.04], size: [0.038], rgb: [1.00, 0.55, 0.05]}
cereal_box:
  mass: 0.5
  labels: [cereal box, cereal, cornflakes]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.15], size: [0.2, 0.07, 0.3], rgb: [0.95, 0.80, 0.15]}
    - {name: front, shape: box, pos: [0, 0.0, 0.17], size: [0.12, 0.072, 0.12], rgb: [0.85, 0.20, 0.15]}
chips_bag:
  mass: 0.15
  labels: [chips bag, chips, crisps, snack]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.035], size: [0.2, 0.14, 0.07], rgb: [0.20, 0.55, 0.20]}
    - {name: seal, shape: box, pos: [0, 0.075, 0.035], size: [0.2, 0.01, 0.02], rgb: [0.85, 0.85, 0.20]}
cracker_box:
  mass: 0.4
  labels: [cracker box, crackers, biscuits]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.105], size: [0.16, 0.06, 0.21], rgb: [0.80, 0.15, 0.12]}
    - {name: label, shape: box, pos: [0, 0, 0.12], size: [0.1, 0.062, 0.06], rgb: [0.95, 0.85, 0.40]}
soup_can:
  mass: 0.4
  labels: [soup can, soup, tin, tin can]
  parts:
    - {name: body, shape: cylinder, pos: [0, 0, 0.05], size: [0.034, 0.1], rgb: [0.80, 0.80, 0.82]}
    - {name: label, shape: cylinder, pos: [0, 0, 0.05], size: [0.0345, 0.06], rgb: [0.85, 0.15, 0.12]}
hammer:
  mass: 0.6
  labels: [hammer, mallet]
  parts:
    - {name: handle, shape: box, pos: [-0.03, 0, 0.012], size: [0.26, 0.025, 0.024], rgb: [0.60, 0.40, 0.20]}
    - {name: head, shape: box, pos: [0.11, 0, 0.016], size: [0.03, 0.11, 0.032], rgb: [0.30, 0.30, 0.32]}
screwdriver:
  mass: 0.12
  labels: [screwdriver]
  parts:
    - {name: grip, shape: box, pos: [-0.05, 0, 0.013], size: [0.1, 0.026, 0.026], rgb: [0.95, 0.75, 0.10]}
    - {name: shaft, shape: box, pos: [0.05, 0, 0.013], size: [0.1, 0.006, 0.006], rgb: [0.70, 0.70, 0.72]}
    - {name: foot, shape: box, pos: [0.09, 0, 0.005], size: [0.02, 0.01, 0.01], rgb: [0.70, 0.70, 0.72]}
wrench:
  mass: 0.3
  labels: [wrench, spanner]
  parts:
    - {name: shaft, shape: box, pos: [0, 0, 0.005], size: [0.18, 0.022, 0.01], rgb: [0.72, 0.72, 0.75]}
    - {name: jaw, shape: box, pos: [0.1, 0, 0.005], size: [0.03, 0.045, 0.01], rgb: [0.72, 0.72, 0.75]}
pliers:
  mass: 0.25
  labels: [pliers]
  parts:
    - {name: grip_1, shape: box, pos: [-0.04, 0.015, 0.008], size: [0.11, 0.016, 0.016], rgb: [0.85, 0.15, 0.15]}
    - {name: grip_2, shape: box, pos: [-0.04, -0.015, 0.008], size: [0.11, 0.016, 0.016], rgb: [0.85, 0.15, 0.15]}
    - {name: jaws, shape: box, pos: [0.05, 0, 0.008], size: [0.07, 0.025, 0.016], rgb: [0.50, 0.50, 0.52]}
tape_measure:
  mass: 0.3
  labels: [tape measure, measuring tape]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.035], size: [0.07, 0.035, 0.07], rgb: [0.95, 0.80, 0.05]}
    - {name: tab, shape: box, pos: [0.038, 0, 0.005], size: [0.008, 0.02, 0.01], rgb: [0.60, 0.60, 0.62]}
drill:
  mass: 1.4
  labels: [drill, power drill, cordless drill]
  parts:
    - {name: battery, shape: box, pos: [0, 0, 0.03], size: [0.1, 0.08, 0.06], rgb: [0.10, 0.10, 0.10]}
    - {name: grip, shape: box, pos: [0, 0, 0.1], size: [0.04, 0.045, 0.09], rgb: [0.10, 0.45, 0.75]}
    - {name: body, shape: box, pos: [0.03, 0, 0.17], size: [0.17, 0.055, 0.06], rgb: [0.10, 0.45, 0.75]}
    - {name: chuck, shape: cylinder, axis: x, pos: [0.135, 0, 0.17], size: [0.015, 0.04], rgb: [0.25, 0.25, 0.25]}
saw:
  mass: 0.7
  labels: [saw, hand saw, handsaw]
  parts:
    - {name: blade, shape: box, pos: [0.05, 0, 0.002], size: [0.3, 0.1, 0.004], rgb: [0.80, 0.80, 0.82]}
    - {name: handle, shape: box, pos: [-0.15, 0, 0.012], size: [0.1, 0.11, 0.024], rgb: [0.80, 0.30, 0.10]}
laptop:
  mass: 1.6
  labels: [laptop, notebook computer, computer]
  parts:
    - {name: base, shape: box, pos: [0, 0, 0.01], size: [0.33, 0.23, 0.02], rgb: [0.55, 0.56, 0.60]}
    - {name: keys, shape: box, pos: [0, 0.01, 0.0205], size: [0.28, 0.12, 0.001], rgb: [0.10, 0.10, 0.12]}
    - {name: lid, shape: box, pos: [0, -0.105, 0.12], size: [0.33, 0.012, 0.2], rgb: [0.50, 0.52, 0.56]}
keyboard:
  mass: 0.6
  labels: [keyboard]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.012], size: [0.38, 0.13, 0.024], rgb: [0.15, 0.15, 0.17]}
    - {name: keys, shape: box, pos: [0, 0, 0.0245], size: [0.36, 0.11, 0.001], rgb: [0.85, 0.85, 0.88]}
computer_mouse:
  mass: 0.09
  labels: [computer mouse, mouse]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.015], size: [0.11, 0.06, 0.03], rgb: [0.20, 0.20, 0.22]}
    - {name: button, shape: box, pos: [0.035, 0, 0.031], size: [0.03, 0.05, 0.002], rgb: [0.60, 0.60, 0.62]}
monitor:
  mass: 3.5
  labels: [monitor, screen, display, computer screen]
  parts:
    - {name: foot, shape: box, pos: [0, 0, 0.01], size: [0.2, 0.18, 0.02], rgb: [0.20, 0.20, 0.22]}
    - {name: neck, shape: box, pos: [0, -0.04, 0.1], size: [0.05, 0.03, 0.16], rgb: [0.20, 0.20, 0.22]}
    - {name: panel, shape: box, pos: [0, 0, 0.25], size: [0.38, 0.025, 0.24], rgb: [0.05, 0.05, 0.07]}
phone:
  mass: 0.18
  labels: [phone, mobile phone, cell phone, smartphone]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.004], size: [0.15, 0.072, 0.008], rgb: [0.10, 0.10, 0.12]}
    - {name: screen, shape: box, pos: [0, 0, 0.0085], size: [0.14, 0.066, 0.001], rgb: [0.15, 0.30, 0.55]}
headphones:
  mass: 0.25
  labels: [headphones, headset, earphones]
  parts:
    - {name: cup_1, shape: cylinder, pos: [0.07, 0, 0.015], size: [0.045, 0.03], rgb: [0.10, 0.10, 0.10]}
    - {name: cup_2, shape: cylinder, pos: [-0.07, 0, 0.015], size: [0.045, 0.03], rgb: [0.10, 0.10, 0.10]}
    - {name: band, shape: box, pos: [0, 0, 0.035], size: [0.18, 0.03, 0.01], rgb: [0.80, 0.10, 0.10]}
remote_control:
  mass: 0.12
  labels: [remote control, remote, tv remote, controller]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.01], size: [0.18, 0.05, 0.02], rgb: [0.15, 0.15, 0.15]}
    - {name: button, shape: box, pos: [0.06, 0, 0.0205], size: [0.015, 0.015, 0.001], rgb: [0.85, 0.10, 0.10]}
speaker:
  mass: 1.2
  labels: [speaker, loudspeaker, smart speaker]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.1], size: [0.12, 0.12, 0.2], rgb: [0.25, 0.25, 0.28]}
    - {name: cone, shape: cylinder, axis: y, pos: [0, 0.06, 0.1], size: [0.04, 0.004], rgb: [0.55, 0.55, 0.60]}
tablet:
  mass: 0.5
  labels: [tablet, ipad, tablet computer]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.004], size: [0.25, 0.17, 0.008], rgb: [0.70, 0.70, 0.72]}
    - {name: screen, shape: box, pos: [0, 0, 0.0085], size: [0.23, 0.15, 0.001], rgb: [0.05, 0.05, 0.08]}
pen:
  mass: 0.015
  labels: [pen, ballpoint, biro]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.005], size: [0.14, 0.01, 0.01], rgb: [0.10, 0.20, 0.70]}
    - {name: cap, shape: box, pos: [0.055, 0, 0.0055], size: [0.03, 0.011, 0.011], rgb: [0.05, 0.05, 0.05]}
pencil:
  mass: 0.01
  labels: [pencil]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.004], size: [0.17, 0.008, 0.008], rgb: [0.95, 0.80, 0.10]}
    - {name: tip, shape: box, pos: [0.09, 0, 0.004], size: [0.012, 0.005, 0.005], rgb: [0.80, 0.65, 0.45]}
stapler:
  mass: 0.35
  labels: [stapler]
  parts:
    - {name: base, shape: box, pos: [0, 0, 0.01], size: [0.16, 0.04, 0.02], rgb: [0.15, 0.15, 0.15]}
    - {name: top, shape: box, pos: [0, 0, 0.035], size: [0.15, 0.035, 0.03], rgb: [0.75, 0.10, 0.10]}
scissors:
  mass: 0.08
  labels: [scissors]
  parts:
    - {name: blades, shape: box, pos: [0.04, 0, 0.004], size: [0.1, 0.02, 0.008], rgb: [0.80, 0.80, 0.82]}
    - {name: grips, shape: box, pos: [-0.05, 0, 0.005], size: [0.08, 0.07, 0.01], rgb: [0.10, 0.55, 0.25]}
notebook:
  mass: 0.3
  labels: [notebook, notepad, jotter]
  parts:
    - {name: cover, shape: box, pos: [0, 0, 0.008], size: [0.21, 0.15, 0.016], rgb: [0.10, 0.40, 0.25]}
    - {name: band, shape: box, pos: [0.06, 0, 0.0085], size: [0.01, 0.152, 0.0165], rgb: [0.05, 0.05, 0.05]}
book:
  mass: 0.5
  labels: [book, novel]
  parts:
    - {name: pages, shape: box, pos: [0, 0, 0.015], size: [0.23, 0.15, 0.03], rgb: [0.95, 0.93, 0.85]}
    - {name: cover, shape: box, pos: [-0.113, 0, 0.016], size: [0.006, 0.155, 0.032], rgb: [0.55, 0.12, 0.12]}
paper_stack:
  mass: 0.5
  labels: [paper stack, paper, papers, documents]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.01], size: [0.3, 0.21, 0.02], rgb: [0.99, 0.99, 0.99]}
tape_roll:
  mass: 0.1
  labels: [tape roll, tape, sticky tape, duct tape]
  parts:
    - {name: body, shape: cylinder, pos: [0, 0, 0.0125], size: [0.045, 0.025], rgb: [0.60, 0.60, 0.62]}
marker:
  mass: 0.02
  labels: [marker, felt pen, highlighter, sharpie]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.008], size: [0.13, 0.016, 0.016], rgb: [0.95, 0.95, 0.95]}
    - {name: cap, shape: box, pos: [0.05, 0, 0.0085], size: [0.035, 0.017, 0.017], rgb: [0.10, 0.70, 0.20]}
teddy_bear:
  mass: 0.3
  labels: [teddy bear, teddy, stuffed animal, plush toy]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.06], size: [0.12, 0.09, 0.12], rgb: [0.60, 0.40, 0.20]}
    - {name: head, shape: sphere, pos: [0, 0, 0.16], size: [0.05], rgb: [0.62, 0.42, 0.22]}
    - {name: ear_1, shape: sphere, pos: [0.035, 0, 0.205], size: [0.018], rgb: [0.50, 0.32, 0.15]}
    - {name: ear_2, shape: sphere, pos: [-0.035, 0, 0.205], size: [0.018], rgb: [0.50, 0.32, 0.15]}
ball:
  mass: 0.25
  labels: [ball, football, toy ball]
  parts:
    - {name: base, shape: box, pos: [0, 0, 0.005], size: [0.05, 0.05, 0.01], rgb: [0.85, 0.15, 0.15]}
    - {name: body, shape: sphere, pos: [0, 0, 0.07], size: [0.065], rgb: [0.90, 0.20, 0.20]}
toy_car:
  mass: 0.15
  labels: [toy car, car, model car]
  parts:
    - {name: chassis, shape: box, pos: [0, 0, 0.015], size: [0.12, 0.055, 0.03], rgb: [0.10, 0.35, 0.85]}
    - {name: cabin, shape: box, pos: [-0.01, 0, 0.04], size: [0.06, 0.05, 0.02], rgb: [0.70, 0.85, 0.95]}
rubiks_cube:
  mass: 0.1
  labels: [rubiks cube, rubik's cube, cube, puzzle cube]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.028], size: [0.056, 0.056, 0.056], rgb: [0.95, 0.95, 0.95]}
    - {name: face_red, shape: box, pos: [0.0, 0.0285, 0.028], size: [0.05, 0.001, 0.05], rgb: [0.85, 0.10, 0.10]}
    - {name: face_blue, shape: box, pos: [0.0285, 0.0, 0.028], size: [0.001, 0.05, 0.05], rgb: [0.10, 0.25, 0.85]}
    - {name: face_yellow, shape: box, pos: [0, 0, 0.0565], size: [0.05, 0.05, 0.001], rgb: [0.95, 0.85, 0.10]}
dice:
  mass: 0.02
  labels: [dice, die]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.009], size: [0.018, 0.018, 0.018], rgb: [0.97, 0.97, 0.97]}
    - {name: pip, shape: box, pos: [0, 0, 0.0185], size: [0.004, 0.004, 0.001], rgb: [0.05, 0.05, 0.05]}
toy_blocks:
  mass: 0.3
  labels: [toy blocks, blocks, building blocks, lego]
  parts:
    - {name: block_1, shape: box, pos: [-0.03, 0, 0.02], size: [0.04, 0.04, 0.04], rgb: [0.90, 0.20, 0.20]}
    - {name: block_2, shape: box, pos: [0.02, 0.01, 0.02], size: [0.04, 0.04, 0.04], rgb: [0.20, 0.40, 0.90]}
    - {name: block_3, shape: box, pos: [-0.005, 0.005, 0.06], size: [0.04, 0.04, 0.04], rgb: [0.95, 0.85, 0.15]}
pillow:
  mass: 0.5
  labels: [pillow, cushion]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.05], size: [0.4, 0.3, 0.1], rgb: [0.95, 0.90, 0.80]}
lamp:
  mass: 1.2
  labels: [lamp, table lamp, desk lamp, light]
  parts:
    - {name: base, shape: box, pos: [0, 0, 0.01], size: [0.13, 0.13, 0.02], rgb: [0.20, 0.20, 0.22]}
    - {name: stem, shape: cylinder, pos: [0, 0, 0.14], size: [0.01, 0.24], rgb: [0.70, 0.70, 0.72]}
    - {name: shade, shape: cylinder, pos: [0, 0, 0.3], size: [0.09, 0.13], rgba: [0.98, 0.92, 0.70, 0.9]}
alarm_clock:
  mass: 0.3
  labels: [alarm clock, clock]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.045], size: [0.1, 0.05, 0.09], rgb: [0.90, 0.90, 0.92]}
    - {name: face, shape: box, pos: [0, 0.0255, 0.05], size: [0.07, 0.001, 0.05], rgb: [0.10, 0.10, 0.10]}
soap:
  mass: 0.12
  labels: [soap, soap bar, bar of soap]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.0125], size: [0.09, 0.06, 0.025], rgb: [0.95, 0.75, 0.85]}
sponge:
  mass: 0.03
  labels: [sponge, scrubber]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.015], size: [0.1, 0.07, 0.03], rgb: [0.95, 0.90, 0.20]}
    - {name: scrub, shape: box, pos: [0, 0, 0.0325], size: [0.1, 0.07, 0.005], rgb: [0.15, 0.55, 0.20]}
towel:
  mass: 0.3
  labels: [towel, hand towel]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.02], size: [0.3, 0.2, 0.04], rgb: [0.30, 0.60, 0.85]}
toothbrush:
  mass: 0.02
  labels: [toothbrush, tooth brush]
  parts:
    - {name: handle, shape: box, pos: [0, 0, 0.006], size: [0.16, 0.012, 0.012], rgb: [0.20, 0.70, 0.80]}
    - {name: bristles, shape: box, pos: [0.065, 0, 0.016], size: [0.025, 0.012, 0.01], rgb: [0.97, 0.97, 0.97]}
cleaning_spray:
  mass: 0.6
  labels: [cleaning spray, spray bottle, cleaner, detergent]
  parts:
    - {name: body, shape: box, pos: [0, 0, 0.09], size: [0.08, 0.05, 0.18], rgb: [0.30, 0.70, 0.95]}
    - {name: head, shape: box, pos: [0.01, 0, 0.2], size: [0.06, 0.03, 0.04], rgb: [0.95, 0.95, 0.95]}
plant:
  mass: 1.0
  labels: [plant, potted plant, houseplant, flower]
  parts:
    - {name: pot, shape: cylinder, pos: [0, 0, 0.06], size: [0.06, 0.12], rgb: [0.70, 0.35, 0.20]}
    - {name: leaves, shape: sphere, pos: [0, 0, 0.19], size: [0.08], rgb: [0.20, 0.60, 0.20]}
candle:
  mass: 0.2
  labels: [candle]
  parts:
    - {name: body, shape: cylinder, pos: [0, 0, 0.05], size: [0.03, 0.1], rgb: [0.97, 0.95, 0.88]}
    - {name: wick, shape: box, pos: [0, 0, 0.105], size: [0.003, 0.003, 0.01], rgb: [0.10, 0.10, 0.10]}
basket:
  mass: 0.4
  labels: [basket, hamper]
  parts:
    - {name: bottom, shape: box, pos: [0, 0, 0.005], size: [0.3, 0.22, 0.01], rgb: [0.70, 0.55, 0.30]}
    - {name: side_1, shape: box, pos: [0.145, 0, 0.07], size: [0.01, 0.22, 0.12], rgb: [0.72, 0.56, 0.32]}
    - {name: side_2, shape: box, pos: [-0.145, 0, 0.07], size: [0.01, 0.22, 0.12], rgb: [0.72, 0.56, 0.32]}
    - {name: side_3, shape: box, pos: [0, 0.105, 0.07], size: [0.28, 0.01, 0.12], rgb: [0.72, 0.56, 0.32]}
    - {name: side_4, shape: box, pos: [0, -0.105, 0.07], size: [0.28, 0.01, 0.12], rgb: [0.72, 0.56, 0.32]}
tray:
  mass: 0.5
  labels: [tray, serving tray]
  parts:
    - {name: bottom, shape: box, pos: [0, 0, 0.004], size: [0.4, 0.28, 0.008], rgb: [0.30, 0.20, 0.12]}
    - {name: rim_1, shape: box, pos: [0.195, 0, 0.015], size: [0.01, 0.28, 0.03], rgb: [0.25, 0.16, 0.10]}
    - {name: rim_2, shape: box, pos: [-0.195, 0, 0.015], size: [0.01, 0.28, 0.03], rgb: [0.25, 0.16, 0.10]}
    - {name: rim_3, shape: box, pos: [0, 0.135, 0.015], size: [0.38, 0.01, 0.03], rgb: [0.25, 0.16, 0.10]}
    - {name: rim_4, shape: box, pos: [0, -0.135, 0.015], size: [0.38, 0.01, 0.03], rgb: [0.25, 0.16, 0.10]}
