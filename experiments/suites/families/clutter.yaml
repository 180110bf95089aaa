# 4-16 boxes and spheres at random between the starts and the box; the box and its target moved a
# little.
family: clutter
description: 4-16 boxes and spheres placed at random between the starts and the target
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
        - {name: clutter, type: random, count: {integer: [4, 16]}, types: [box, sphere],
           region: {min: [0.14, -0.15, -0.17], max: [0.22, -0.06, -0.03]}, size: [0.01, 0.025]}
      starts: {points: [[0.13, -0.15, {uniform: [-0.18, 0.0]}]]}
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
        - {name: clutter, type: random, count: {integer: [4, 16]}, types: [box, sphere],
           region: {min: [0.38, -0.25, 0.05], max: [0.55, 0.05, 0.45]}, size: [0.03, 0.08]}
      starts: {points: [[0.35, -0.30, {uniform: [0.05, 0.45]}]]}
