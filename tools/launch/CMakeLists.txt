# sgraphs_launch: agent processes and fleets of them on one replay clock (POSIX only), and the
# sgraphs-launch program that scripts call. Needs no agent or broker code: it runs the binary.
add_library(sgraphs_launch agent_process.cpp fleet.cpp)
target_include_directories(sgraphs_launch PUBLIC ${PROJECT_SOURCE_DIR})
sgraphs_warnings(sgraphs_launch)

if(TARGET sgraphs_sim)
  find_package(CLI11 CONFIG REQUIRED)
  add_executable(sgraphs-launch sgraphs_launch_main.cpp)
  target_link_libraries(sgraphs-launch PRIVATE sgraphs_launch sgraphs_sim nlohmann_json::nlohmann_json
                                               CLI11::CLI11)
  sgraphs_warnings(sgraphs-launch)
endif()
