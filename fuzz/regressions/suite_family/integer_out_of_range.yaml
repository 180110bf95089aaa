family: x
arms:
  hoap3:
    scene: {starts: {points: [[0.13, -0.15, {integer: [-1e300, 1e300]}]]}}
