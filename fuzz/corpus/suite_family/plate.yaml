# The paper's scene (collision/scenes/paper.yaml, collision/scenes/panda.yaml): the plate's pose
# and size and the box with its target perturbed, one start drawn from the lower part of the
# start line (where the DS alone fails on the built-in scene). Schema: experiments/include/imitate/experiments/suite.hpp.
family: plate
description: the paper's box task; the plate's position, height, width and yaw, the box and target perturbed
arms:
  hoap3:
    vars:   # the box and the target move together [m]
      bx: {uniform: [-0.01, 0.01]}
      by: {uniform: [-0.01, 0.01]}
    scene:
      arm: {base: {position: [0.0, 0.0, 0.0], rpy: [0.0, 0.0, 0.0]},
            radii: {upper_arm: 0.025, forearm: 0.02, hand: 0.025}}
      box: {center: [{add: [0.20, $bx]}, {add: [-0.05, $by]}, -0.15], size: [0.05, 0.05, 0.05], obstacle: true}
      target: [{add: [0.20, $bx]}, {add: [-0.05, $by]}, -0.12]
      obstacles:
        - {name: plate, type: box,
           center: [{uniform: [0.162, 0.178]}, {uniform: [-0.11, -0.09]}, {uniform: [-0.171, -0.151]}],
           size: [0.01, {uniform: [0.08, 0.12]}, 0.06], rpy: [0.0, 0.0, {uniform: [0.8, 1.1]}]}
      starts: {points: [[0.13, -0.15, {uniform: [-0.18, -0.06]}]]}
  panda:
    vars:
      bx: {uniform: [-0.03, 0.03]}
      by: {uniform: [-0.03, 0.03]}
    scene:
      arm: panda
      rest: [0.0, -0.785398, 0.0, -2.35619, 0.0, 1.5707, 0.785398]
      table: {height: -0.20}
      box: {center: [{add: [0.50, $bx]}, {add: [0.10, $by]}, -0.06], size: [0.10, 0.10, 0.28], obstacle: true}
      target: [{add: [0.50, $bx]}, {add: [0.10, $by]}, 0.10]
      obstacles:
        - {name: plate, type: box,
           center: [{uniform: [0.41, 0.44]}, {uniform: [-0.12, -0.08]}, {uniform: [0.02, 0.04]}],
           size: [0.01, {uniform: [0.16, 0.24]}, 0.46], rpy: [0.0, 0.0, {uniform: [1.1, 1.3]}]}
      starts: {points: [[0.35, -0.30, {uniform: [0.05, 0.30]}]]}
