# sgraphs_viz: what the live views and recordings draw (Scene), their converters, and the MCAP
# writer of the recordings (zstd chunks). No DDS.
file(GLOB SGRAPHS_VIZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sgraphs_viz ${SGRAPHS_VIZ_SOURCES})
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET GLOBAL libzstd)
target_link_libraries(sgraphs_viz PUBLIC sgraphs_common PRIVATE PkgConfig::ZSTD)
sgraphs_warnings(sgraphs_viz)
target_link_libraries(sgraphs_viz PRIVATE nlohmann_json::nlohmann_json)
