# The agent daemon: wiring of DDS, the S-Graph and the broker (thin). Lifecycle in main.cpp.
find_package(CLI11 REQUIRED)

# The defaults are the config structs' initialisers; config_keys.cpp is the one table of keys
# (configs/agent.yaml is its output, checked by test/agent/config_test.cpp).
add_library(sgraphs_agent_config config.cpp config_keys.cpp config_keys_fleet.cpp config_keys_broker.cpp
            config_keys_views.cpp config_checks.cpp)
target_include_directories(sgraphs_agent_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sgraphs_agent_config PUBLIC sgraphs_dds sgraphs_slam sgraphs_broker
                      sgraphs_lidar_odometry yaml-cpp)
sgraphs_warnings(sgraphs_agent_config)

# sgraphs_ros2_view: the map and trajectory as ROS 2 topics for RViz 2 (ros2.enabled), on a
# participant of its own; the only part of the daemon that sees the ROS 2 types.
add_library(sgraphs_ros2_view ros2_markers.cpp ros2_view.cpp)
target_include_directories(sgraphs_ros2_view PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sgraphs_ros2_view PUBLIC sgraphs_viz sgraphs_dds sgraphs_ros2_idl
                      PRIVATE sgraphs_ros2_live spdlog::spdlog)
sgraphs_warnings(sgraphs_ros2_view)

add_library(sgraphs_agent_daemon daemon.cpp daemon_state.cpp daemon_outputs.cpp transport.cpp peer_table.cpp inbox.cpp synthetic.cpp
            publisher.cpp output_writer.cpp fault_stats.cpp
            session.cpp wire.cpp state_store.cpp)
# The map as the views draw it (common/viz).
target_sources(sgraphs_agent_daemon PRIVATE map_scene.cpp map_recording.cpp)
target_link_libraries(sgraphs_agent_daemon PUBLIC sgraphs_agent_config sgraphs_agent_input
                      sgraphs_dds sgraphs_slam sgraphs_broker sgraphs_fusion sgraphs_descriptor sgraphs_viz
                      sgraphs_ros2_view spdlog::spdlog nlohmann_json::nlohmann_json Threads::Threads)
sgraphs_warnings(sgraphs_agent_daemon)

add_executable(sgraphs-agent main.cpp)
# The executable offers the simulator and dataset inputs (input.type) through the factory.
target_link_libraries(sgraphs-agent PRIVATE sgraphs_agent_daemon sgraphs_agent_inputs CLI11::CLI11)
sgraphs_warnings(sgraphs-agent)
