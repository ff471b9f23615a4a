# sgraphs_sim: simulated buildings, LiDAR, robots and ground truth (needs only common/).
add_library(sgraphs_sim
  scenario.cpp
  building.cpp
  box_world.cpp
  lidar.cpp
  trajectory.cpp
  odometry.cpp
  simulation.cpp
  ground_truth.cpp
  dataset_io.cpp
  sensor_sources.cpp
  export.cpp
  svg.cpp)
target_link_libraries(sgraphs_sim PUBLIC sgraphs_common yaml-cpp)
# Scenario NAMEs resolve under the source tree by default (or $SGRAPHS_SCENARIO_DIR).
target_compile_definitions(sgraphs_sim PRIVATE SGRAPHS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sgraphs_warnings(sgraphs_sim)

find_package(CLI11 QUIET CONFIG)
add_executable(sgraphs-sim sgraphs_sim_main.cpp)
target_link_libraries(sgraphs-sim PRIVATE sgraphs_sim)
if(TARGET CLI11::CLI11)
  target_link_libraries(sgraphs-sim PRIVATE CLI11::CLI11)
endif()
sgraphs_warnings(sgraphs-sim)

# The OctoMap world (real buildings as occupancy octrees) is optional and kept apart.
find_package(octomap QUIET)
if(octomap_FOUND)
  add_library(sgraphs_sim_octree octree_world.cpp)
  target_include_directories(sgraphs_sim_octree SYSTEM PUBLIC ${OCTOMAP_INCLUDE_DIRS})
  target_link_libraries(sgraphs_sim_octree PUBLIC sgraphs_common ${OCTOMAP_LIBRARIES})
  sgraphs_warnings(sgraphs_sim_octree)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/eval/CMakeLists.txt)
  add_subdirectory(eval)
endif()
