# ROS 1 bag reader (agent/input/ros/ros1_bag.*): built when its library is (librosbag-storage-dev).
if(TARGET sgraphs_ros1_input)
  sgraphs_add_test(input_ros1_serialization_test SOURCES ros1_serialization_test.cpp
                   LIBS sgraphs_ros1_input LABELS unit)

  # Bags written by Debian's python3-rosbag from a simulator export (SGRAPHS_ROS1_PYTHON).
  # One CTest test for the whole binary, not one per test case: the export and bags it reads are
  # written once per process (about 8 s), which per-case processes would repeat 17 times.
  add_executable(input_ros1_bag_test ros1_bag_test.cpp)
  target_link_libraries(input_ros1_bag_test PRIVATE sgraphs_ros1_input sgraphs_sim GTest::gtest_main)
  target_compile_definitions(input_ros1_bag_test PRIVATE
    SGRAPHS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SGRAPHS_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
    SGRAPHS_ROS1_PYTHON="${SGRAPHS_ROS1_PYTHON}"
    SGRAPHS_ROS1_WRITE_BAG="${CMAKE_CURRENT_SOURCE_DIR}/write_bag.py")
  sgraphs_warnings(input_ros1_bag_test)
  add_test(NAME input_ros1_bag_test COMMAND input_ros1_bag_test)
  set_tests_properties(input_ros1_bag_test PROPERTIES LABELS integration TIMEOUT 300)
  if(TARGET sgraphs-sim)
    add_dependencies(input_ros1_bag_test sgraphs-sim)
  endif()
endif()
