# sgraphs_agent_input: the interface an agent consumes (SensorSource), header only, over common.
# sgraphs_ros_input: ROS recordings (MCAP, rosbag2 sqlite3), their decoders (CDR, PointCloud2)
# and RosSource, which pairs clouds with odometry.
# sgraphs_agent_inputs: input.type -> source (simulator, dataset, recording), for the programs
# that offer them; the daemon library takes a source and links neither the simulator nor this.
add_library(sgraphs_agent_input INTERFACE)
target_include_directories(sgraphs_agent_input INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(sgraphs_agent_input INTERFACE sgraphs_common)

find_package(PkgConfig REQUIRED)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET GLOBAL liblz4)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET GLOBAL libzstd)
find_package(SQLite3 REQUIRED)
add_library(sgraphs_ros_input
  ros/point_cloud2.cpp ros/cdr.cpp ros/mcap_reader.cpp ros/db3_reader.cpp ros/recording.cpp
  ros/ros_source.cpp)
target_link_libraries(sgraphs_ros_input PUBLIC sgraphs_agent_input
                      PRIVATE PkgConfig::LZ4 PkgConfig::ZSTD SQLite::SQLite3 spdlog::spdlog)
sgraphs_warnings(sgraphs_ros_input)

add_library(sgraphs_agent_inputs source_factory.cpp)
target_link_libraries(sgraphs_agent_inputs PUBLIC sgraphs_agent_input sgraphs_agent_config
                      PRIVATE sgraphs_sim sgraphs_ros_input)
sgraphs_warnings(sgraphs_agent_inputs)
