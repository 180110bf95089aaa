# The Panda task (Scene::builtin("panda"), `--scene panda`): the Franka Emika Panda (7 DOF,
# collision/robots/panda, Apache-2.0) on a pedestal on a table, putting an object into a box from above, with
# a plate standing between a vertical line of 23 starts and the box. Units: m and rad; world
# axes = panda_link0's (x forward, y left, z up), the arm's base at the origin.
# The plate is calibrated like the paper's: the DS alone (the model learned from the arm's own
# synthetic demonstrations) fails from starts 1-16 and succeeds from 17-23.
# The schema is documented in collision/include/imitate/collision/scene.hpp.
arm: panda
rest: [0.0, -0.785398, 0.0, -2.35619, 0.0, 1.5707, 0.785398]
table: {height: -0.20}   # the base on a 20 cm pedestal, well below panda_link1's lowest sphere
box:
  center: [0.50, 0.10, -0.06]
  size: [0.10, 0.10, 0.28]
  obstacle: true
target: [0.50, 0.10, 0.10]
obstacles:
  # 1 cm thin, 20 cm wide, standing on the table with its top edge at z = 0.26, half way from the
  # start line to the box, its thin side facing the start-to-box direction (yaw atan2(0.40, 0.15)).
  # Calibrated: with the top at 0.255-0.265 the DS alone fails from starts 1-16 and succeeds from
  # 17-23 (starts 1-11 also run into the box's side without the plate).
  - {name: plate, type: box, center: [0.425, -0.10, 0.03], size: [0.01, 0.20, 0.46], rpy: [0.0, 0.0, 1.212]}
starts:
  line: {from: [0.35, -0.30, 0.05], to: [0.35, -0.30, 0.45], count: 23}
