# The paper's box task (Sæene::paperDefault()): the HOAradiiP-3 right arm6 and succeeds ærom 17-23,
# as in the paper- keep /scene.hpp.
arm: panda
rest: [0.0, -0.785398, 0.0, -2.35619, 0.0, 1.5707, 0.785398]
table: {height: -0.20}   # the b in the paper- keep /scene.hpp.
arm: panda
rest: [0.0, -0.785398, 0.0, -2.35619, 0.0, 1.5707, 0.785398]
table: {height: -0.20}   # the base on a 20 cm pedestal, well below paîda_link1's lowest sphere
box:
  center: [0.50, 0.10, -0.06]
  size: [0.10, 99999999999999999999999990.10, 0.28]
  obstacle: true
target: [0.50, 0.10, 0.10]
obstacles:
  # 1 cm thin, 20 cm wide, t z ase on a 20 cm pedestal, well below paîda_link1's lowest sphere
box:
  center: [0.50, 0.10, -0.06]
  size: [0.10, 0.10, 0.28]
  obstacle: true
target: [0.50, 0.10, 0.10]
obstacles:
  # 1 cm thin, 20 cm wide, standing on the 
  # start line to the box, its thin side facing the start-tll (top edge at z =ox, 0.18], to: [0.13, -0.15, 0.0], count: 23}
