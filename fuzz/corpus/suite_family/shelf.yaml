# The box stands in a shelf compartment: a board below it, a board above the target, a back wall;
# the arm reaches in from the front (the start side). Board heights, depths and the start vary.
family: shelf
description: the target in a shelf compartment, boards above and below, reached from the front
arms:
  hoap3:
    vars:
      top: {uniform: [-0.075, -0.06]}     # the upper board's underside [m]
    scene:
      arm: {base: {position: [0.0, 0.0, 0.0], rpy: [0.0, 0.0, 0.0]},
            radii: {upper_arm: 0.025, forearm: 0.02, hand: 0.025}}
      box: {center: [0.20, -0.05, -0.15], size: [0.05, 0.05, 0.05], obstacle: true}
      target: [0.20, -0.05, -0.12]
      obstacles:
        - {name: lower_board, type: box, center: [0.205, -0.05, -0.18], size: [{uniform: [0.09, 0.12]}, 0.22, 0.01]}
        - {name: upper_board, type: box, center: [{uniform: [0.20, 0.215]}, -0.05, {add: [$top, 0.005]}], size: [0.09, 0.22, 0.01]}
        - {name: back, type: box, center: [0.26, -0.05, -0.12], size: [0.01, 0.22, 0.13]}
      starts: {points: [[{uniform: [0.11, 0.14]}, {uniform: [-0.16, -0.12]}, {uniform: [-0.17, -0.09]}]]}
  panda:
    # The Panda reaches down into the box from above, so its compartment is tall: the upper
    # board lies just above the wrist at the goal, the box on the lower board.
    vars:
      top: {uniform: [0.44, 0.50]}     # the upper board's underside [m]
    scene:
      arm: panda
      rest: [0.0, -0.785398, 0.0, -2.35619, 0.0, 1.5707, 0.785398]
      table: {height: -0.20}
      box: {center: [0.50, 0.10, 0.0], size: [0.10, 0.10, 0.10], obstacle: true}
      target: [0.50, 0.10, 0.10]
      obstacles:
        - {name: lower_board, type: box, center: [0.60, 0.10, -0.06], size: [{uniform: [0.26, 0.34]}, 0.60, 0.02]}
        - {name: upper_board, type: box, center: [{uniform: [0.60, 0.64]}, 0.10, {add: [$top, 0.01]}], size: [0.28, 0.60, 0.02]}
        - {name: back, type: box, center: [0.76, 0.10, 0.20], size: [0.02, 0.60, 0.54]}
      starts: {points: [[0.35, -0.30, {uniform: [0.05, 0.40]}]]}
