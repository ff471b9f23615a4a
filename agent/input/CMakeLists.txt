# sgraphs_agent_input: the interface an agent consumes (SensorSource), header only, over common.
# sgraphs_agent_inputs: input.type -> source (simulator, dataset), for the programs that offer
# them; the daemon library takes a source and links neither the simulator nor this.
add_library(sgraphs_agent_input INTERFACE)
target_include_directories(sgraphs_agent_input INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(sgraphs_agent_input INTERFACE sgraphs_common)

# sgraphs_ros2_live: live ROS 2 topics over Fast DDS (a ros::MessageStream).
add_library(sgraphs_ros2_live ros/ros2_live.cpp)
target_link_libraries(sgraphs_ros2_live PUBLIC sgraphs_agent_input sgraphs_dds
                      PRIVATE sgraphs_ros2_idl spdlog::spdlog)
sgraphs_warnings(sgraphs_ros2_live)

add_library(sgraphs_agent_inputs source_factory.cpp)
target_link_libraries(sgraphs_agent_inputs PUBLIC sgraphs_agent_input sgraphs_agent_config
                      PRIVATE sgraphs_sim sgraphs_ros2_live)
sgraphs_warnings(sgraphs_agent_inputs)
