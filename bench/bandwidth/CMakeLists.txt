# sgraphs-baseline: what raw map sharing and descriptor-based systems would send.
if(NOT TARGET sgraphs_sim OR NOT TARGET sgraphs_descriptor OR NOT TARGET sgraphs_dds)
  return()
endif()
find_package(CLI11 REQUIRED)
add_library(sgraphs_bandwidth baseline.cpp)
target_include_directories(sgraphs_bandwidth PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sgraphs_bandwidth PUBLIC sgraphs_descriptor)
sgraphs_warnings(sgraphs_bandwidth)

add_executable(sgraphs-baseline baseline_main.cpp)
target_link_libraries(sgraphs-baseline PRIVATE sgraphs_bandwidth sgraphs_sim sgraphs_registration
                                               sgraphs_dds nlohmann_json::nlohmann_json
                                               CLI11::CLI11)
sgraphs_warnings(sgraphs-baseline)
