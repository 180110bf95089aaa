# tests for imitate::collision (one file per unit)
imitate_add_test(collision_obstacle_test SOURCES obstacle_test.cpp LIBS imitate::collision)
imitate_add_test(collision_arm_geometry_test SOURCES arm_geometry_test.cpp LIBS imitate::collision)
imitate_add_test(collision_scene_test SOURCES scene_test.cpp
  LIBS imitate::collision nlohmann_json::nlohmann_json)
imitate_add_test(collision_scene_json_test SOURCES scene_json_test.cpp LIBS imitate::collision)
imitate_add_test(collision_geometry_bounds_test SOURCES geometry_bounds_test.cpp LIBS imitate::core)
target_link_libraries(collision_geometry_bounds_test PRIVATE Eigen3::Eigen)
imitate_add_test(collision_world_test SOURCES collision_world_test.cpp
  LIBS imitate::collision imitate_test_support)
imitate_add_test(collision_scene_contact_test SOURCES scene_contact_test.cpp
  LIBS imitate::collision imitate_test_support Threads::Threads)
target_link_libraries(collision_world_test PRIVATE Threads::Threads)
imitate_add_test(collision_self_collision_test SOURCES self_collision_test.cpp
  LIBS imitate::collision)
imitate_add_test(collision_problem_allocation_test SOURCES problem_allocation_test.cpp
  LIBS imitate::collision imitate_test_support)
target_link_libraries(collision_world_test PRIVATE imitate_alloc_counter)
target_link_libraries(collision_scene_contact_test PRIVATE imitate_alloc_counter)
target_link_libraries(collision_problem_allocation_test PRIVATE imitate_alloc_counter)
imitate_add_test(collision_urdf_arm_test SOURCES urdf_arm_test.cpp LIBS imitate::collision)
imitate_add_test(collision_modulation_test SOURCES modulation_test.cpp
  LIBS imitate::collision imitate_test_support)
target_link_libraries(collision_modulation_test PRIVATE imitate_alloc_counter)
