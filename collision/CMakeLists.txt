# imitate::collision: arm link geometry, scenes of obstacles, FCL queries and the contact model
# the rollout uses. FCL and yaml-cpp stay private: no public header includes them.
imitate_add_library(collision
  SOURCES
    src/obstacle.cpp
    src/arm_geometry.cpp
    src/scene.cpp
    src/scene_yaml.cpp
    src/scene_json.cpp
    src/collision_world.cpp
    src/scene_contact.cpp
  PUBLIC_DEPS imitate::core
  PRIVATE_DEPS fcl yaml-cpp nlohmann_json::nlohmann_json)

install(DIRECTORY scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/imitate/scenes)
