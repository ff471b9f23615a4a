# The agent daemon: wiring of DDS, the S-Graph and the broker (thin). Lifecycle in main.cpp.
find_package(CLI11 REQUIRED)

# configs/agent.yaml is the single source of defaults: compiled in, so the binary needs no files.
file(READ ${PROJECT_SOURCE_DIR}/configs/agent.yaml SGRAPHS_DEFAULT_CONFIG)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/configs/agent.yaml)
configure_file(default_config.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/default_config.cpp @ONLY)

add_library(sgraphs_agent_config config.cpp ${CMAKE_CURRENT_BINARY_DIR}/default_config.cpp)
target_include_directories(sgraphs_agent_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sgraphs_agent_config PUBLIC sgraphs_dds sgraphs_slam sgraphs_broker yaml-cpp)
sgraphs_warnings(sgraphs_agent_config)

add_library(sgraphs_agent_daemon daemon.cpp transport.cpp peer_table.cpp inbox.cpp synthetic.cpp
            publisher.cpp output_writer.cpp
            session.cpp wire.cpp)
target_link_libraries(sgraphs_agent_daemon PUBLIC sgraphs_agent_config sgraphs_dds sgraphs_slam
                      sgraphs_broker sgraphs_fusion sgraphs_descriptor sgraphs_sim
                      spdlog::spdlog nlohmann_json::nlohmann_json Threads::Threads)
sgraphs_warnings(sgraphs_agent_daemon)

add_executable(sgraphs-agent main.cpp)
target_link_libraries(sgraphs-agent PRIVATE sgraphs_agent_daemon CLI11::CLI11)
sgraphs_warnings(sgraphs-agent)
