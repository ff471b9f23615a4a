# sgraphs_agent_input: the interface an agent consumes (SensorSource), header only, over common.
# sgraphs_lidar_odometry: deskewing and LiDAR-only odometry (scan-to-local-map VGICP), and the
# two sources that wrap another with them (input.odometry lidar, and deskewing for wheel).
# sgraphs_agent_inputs: input.type -> source (simulator, dataset), for the programs that offer
# them; the daemon library takes a source and links neither the simulator nor this.
add_library(sgraphs_agent_input INTERFACE)
target_include_directories(sgraphs_agent_input INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(sgraphs_agent_input INTERFACE sgraphs_common)

add_library(sgraphs_lidar_odometry deskew.cpp deskew_source.cpp lidar_odometry.cpp
            lidar_odometry_source.cpp)
target_link_libraries(sgraphs_lidar_odometry PUBLIC sgraphs_agent_input sgraphs_registration)
sgraphs_warnings(sgraphs_lidar_odometry)

add_library(sgraphs_agent_inputs source_factory.cpp)
target_link_libraries(sgraphs_agent_inputs PUBLIC sgraphs_agent_input sgraphs_agent_config
                      PRIVATE sgraphs_sim sgraphs_lidar_odometry)
sgraphs_warnings(sgraphs_agent_inputs)
