# The paper's box task (Scene::paperDefault()): the HOAP-3 right arm with its shoulder at the
# world origin (x forward, y left, z up), a 5 cm box to reach from above, one thin plate in the
# way, and 23 starts on a vertical line (start 1 the lowest). Units: m and rad.
# The schema is documented in collision/include/imitate/collision/scene.hpp.
# The plate is calibrated so that the DS alone fails from starts 1-16 and succeeds from 17-23,
# as in the paper; keep these numbers equal to scene.cpp.
arm:
  base: {position: [0.0, 0.0, 0.0], rpy: [0.0, 0.0, 0.0]}
  radii: {upper_arm: 0.025, forearm: 0.02, hand: 0.025}
box:
  center: [0.20, -0.05, -0.15]
  size: [0.05, 0.05, 0.05]
  obstacle: true
target: [0.20, -0.05, -0.12]
obstacles:
  # 1 cm thin, 10 cm wide, 6 cm tall (top edge at z = -0.131); its thin side faces the start-to-box direction.
  - {name: plate, type: box, center: [0.17, -0.10, -0.161], size: [0.01, 0.10, 0.06], rpy: [0.0, 0.0, 0.96]}
starts:
  line: {from: [0.13, -0.15, -0.18], to: [0.13, -0.15, 0.0], count: 23}
