# sgraphs_viz: what the live views and recordings draw (Scene), and their converters. No DDS.
file(GLOB SGRAPHS_VIZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sgraphs_viz ${SGRAPHS_VIZ_SOURCES})
target_link_libraries(sgraphs_viz PUBLIC sgraphs_common)
sgraphs_warnings(sgraphs_viz)
target_link_libraries(sgraphs_viz PRIVATE nlohmann_json::nlohmann_json)
