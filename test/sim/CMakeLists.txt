sgraphs_add_test(sim_test
  SOURCES raycast_test.cpp lidar_test.cpp ground_truth_test.cpp odometry_test.cpp
          scenario_test.cpp dataset_test.cpp
  LIBS sgraphs_sim
  LABELS unit)
# The CLI tests run the real executable.
if(TARGET sgraphs-sim)
  add_dependencies(sim_test sgraphs-sim)
endif()

if(TARGET sgraphs_sim_octree)
  sgraphs_add_test(sim_octree_test SOURCES octree_world_test.cpp LIBS sgraphs_sim_octree LABELS unit)
endif()
sgraphs_add_test(sim_fuzz_regression_test SOURCES scenario_fuzz_regression_test.cpp LIBS sgraphs_sim
                 LABELS unit)
sgraphs_add_test(sim_effects_test SOURCES effects_test.cpp effects_motion_test.cpp LIBS sgraphs_sim LABELS unit)
