# sgraphs_common: the pure core (geometry, clouds, Scan Context, VGICP). No DDS, no agent.
# One concept per .hpp/.cpp pair; sources are globbed so new concepts need no edit here.
find_package(OpenMP REQUIRED)
file(GLOB SGRAPHS_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sgraphs_common ${SGRAPHS_COMMON_SOURCES})
target_include_directories(sgraphs_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sgraphs_common PUBLIC Eigen3::Eigen PRIVATE OpenMP::OpenMP_CXX)
sgraphs_warnings(sgraphs_common)

# Point cloud file I/O (PLY, PCD) is the only part of common that sees PCL.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/io/CMakeLists.txt)
  add_subdirectory(io)
endif()
