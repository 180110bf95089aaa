# A wall between the starts and the box with a window a little larger than the hand; the window's
# place in the wall, its size and the wall's yaw vary.
family: slot
description: a wall between the starts and the target with a window a little larger than the hand
arms:
  hoap3:
    scene:
      arm: {base: {position: [0.0, 0.0, 0.0], rpy: [0.0, 0.0, 0.0]},
            radii: {upper_arm: 0.025, forearm: 0.02, hand: 0.025}}
      box: {center: [0.20, -0.05, -0.15], size: [0.05, 0.05, 0.05], obstacle: true}
      target: [0.20, -0.05, -0.12]
      obstacles:
        - {name: wall, type: window_wall, center: [0.168, -0.10, -0.11], size: [0.01, 0.12, 0.16],
           rpy: [0.0, 0.0, {uniform: [0.86, 1.06]}],
           window: {offset: [{uniform: [-0.015, 0.015]}, {uniform: [-0.03, 0.03]}],
                    size: [{uniform: [0.065, 0.08]}, {uniform: [0.065, 0.08]}]}}
      starts: {points: [[0.13, -0.15, {uniform: [-0.18, -0.02]}]]}
  panda:
    scene:
      arm: panda
      rest: [0.0, -0.785398, 0.0, -2.35619, 0.0, 1.5707, 0.785398]
      table: {height: -0.20}
      box: {center: [0.50, 0.10, -0.06], size: [0.10, 0.10, 0.28], obstacle: true}
      target: [0.50, 0.10, 0.10]
      obstacles:
        - {name: wall, type: window_wall, center: [0.425, -0.10, 0.12], size: [0.01, 0.50, 0.64],
           rpy: [0.0, 0.0, {uniform: [1.1, 1.3]}],
           window: {offset: [{uniform: [-0.05, 0.05]}, {uniform: [-0.06, 0.06]}],
                    size: [{uniform: [0.28, 0.34]}, {uniform: [0.28, 0.34]}]}}
      starts: {points: [[0.35, -0.30, {uniform: [0.05, 0.45]}]]}
