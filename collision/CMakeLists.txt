# imitate::collision: arm link geometry, scenes of obstacles, FCL queries and the contact model
# the rollout uses, and arms from URDF/SRDF. FCL, yaml-cpp, urdfdom and tinyxml2 stay private: no
# public header includes them.

# The built-in robots' URDF/SRDF (pandaArm()) are compiled into the library as byte arrays:
# embedded_robots.cpp is generated from embedded_robots.cpp.in, and editing a robot file re-runs
# CMake, which regenerates it (configure_file rewrites it only when its content changes).
function(imitate_embed_bytes file out_var)
  file(READ "${file}" hex HEX)
  string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
  string(REPEAT "0x..," 16 sixteen)
  string(REGEX REPLACE "(${sixteen})" "\\1\n" bytes "${bytes}")
  set(${out_var} "${bytes}" PARENT_SCOPE)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${file}")
endfunction()
imitate_embed_bytes(${CMAKE_CURRENT_SOURCE_DIR}/robots/panda/panda.urdf IMITATE_PANDA_URDF_BYTES)
imitate_embed_bytes(${CMAKE_CURRENT_SOURCE_DIR}/robots/panda/panda.srdf IMITATE_PANDA_SRDF_BYTES)
configure_file(src/embedded_robots.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_robots.cpp @ONLY)

imitate_add_library(collision
  SOURCES
    src/obstacle.cpp
    src/arm_geometry.cpp
    src/scene.cpp
    src/scene_yaml.cpp
    src/scene_json.cpp
    src/collision_world.cpp
    src/scene_contact.cpp
    src/modulation.cpp
    src/urdf_arm.cpp
    src/urdf_xml.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/embedded_robots.cpp
  FUZZ_SOURCES
    src/scene_yaml.cpp
    src/scene_json.cpp
  PUBLIC_DEPS imitate::core
  PRIVATE_DEPS fcl yaml-cpp nlohmann_json::nlohmann_json urdfdom::urdfdom_model tinyxml2::tinyxml2)
# The generated embedded_robots.cpp includes src/embedded_robots.hpp.
target_include_directories(imitate_collision PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)

# The built-in scenes' YAML, compiled into the library (Scene::builtin).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/scenes/paper.yaml ${CMAKE_CURRENT_SOURCE_DIR}/scenes/panda.yaml)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/scenes/paper.yaml IMITATE_PAPER_SCENE_YAML)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/scenes/panda.yaml IMITATE_PANDA_SCENE_YAML)
configure_file(src/scenes_builtin.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/scenes_builtin.hpp
               @ONLY)
target_include_directories(imitate_collision PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

install(DIRECTORY scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/imitate/scenes)
install(DIRECTORY robots/ DESTINATION ${CMAKE_INSTALL_DATADIR}/imitate/robots)
