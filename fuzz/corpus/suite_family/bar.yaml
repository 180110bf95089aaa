# A horizontal bar over the box, across the way from the upper starts: the hand must pass under
# it (or over and down behind it). The bar's height, place and yaw vary.
family: bar
description: the target under a horizontal bar over the table (reach under, then up or down)
arms:
  hoap3:
    scene:
      arm: {base: {position: [0.0, 0.0, 0.0], rpy: [0.0, 0.0, 0.0]},
            radii: {upper_arm: 0.025, forearm: 0.02, hand: 0.025}}
      box: {center: [0.20, -0.05, -0.15], size: [0.05, 0.05, 0.05], obstacle: true}
      target: [0.20, -0.05, -0.12]
      obstacles:
        - {name: bar, type: capsule, center: [{uniform: [0.17, 0.19]}, -0.08, {uniform: [-0.085, -0.07]}],
           radius: {uniform: [0.008, 0.012]}, length: 0.24, rpy: [1.5708, 0.0, {uniform: [-0.3, 0.3]}]}
      starts: {points: [[0.13, -0.15, {uniform: [-0.08, 0.0]}]]}
  panda:
    # The Panda's arm stands over the box at the goal, so its bar runs along x just in front of
    # the goal posture (toward the starts), at the height the arm sweeps through.
    scene:
      arm: panda
      rest: [0.0, -0.785398, 0.0, -2.35619, 0.0, 1.5707, 0.785398]
      table: {height: -0.20}
      box: {center: [0.50, 0.10, -0.06], size: [0.10, 0.10, 0.28], obstacle: true}
      target: [0.50, 0.10, 0.10]
      obstacles:
        - {name: bar, type: capsule, center: [0.50, {uniform: [-0.10, -0.08]}, {uniform: [0.20, 0.30]}],
           radius: {uniform: [0.02, 0.03]}, length: 0.70, rpy: [0.0, 1.5708, {uniform: [-0.2, 0.2]}]}
      starts: {points: [[0.35, -0.30, {uniform: [0.05, 0.45]}]]}
