# Clouds per second the live ROS 2 input takes from a Cyclone DDS publisher on loopback
# (test/ros2_live/cyclone_ros2_publisher, built with the tests).
if(TARGET sgraphs_ros2_live AND TARGET cyclone_ros2_publisher)
  sgraphs_add_benchmark(ros2_live_bench SOURCES ros2_live_bench.cpp LIBS sgraphs_ros2_live sgraphs_sim)
  target_include_directories(ros2_live_bench PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(ros2_live_bench PRIVATE SGRAPHS_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  add_dependencies(ros2_live_bench cyclone_ros2_publisher)
endif()
