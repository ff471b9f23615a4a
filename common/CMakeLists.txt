# sgraphs_common: the pure core (geometry, clouds, config-free algorithms). No DDS, no agent.
# One concept per .hpp/.cpp pair; sources are globbed so new concepts need no edit here.
file(GLOB SGRAPHS_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sgraphs_common ${SGRAPHS_COMMON_SOURCES})
target_include_directories(sgraphs_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sgraphs_common PUBLIC Eigen3::Eigen)
sgraphs_warnings(sgraphs_common)

# Larger building blocks each have a target of their own (common/<part>/CMakeLists.txt):
# io (PLY/PCD through PCL), registration (VGICP), descriptor (Scan Context), dds.
# common/dds is added by the top level, after idl.
file(GLOB SGRAPHS_COMMON_PARTS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${SGRAPHS_COMMON_PARTS})
  get_filename_component(part ${dir} NAME)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt AND NOT part STREQUAL "dds")
    add_subdirectory(${dir})
  endif()
endforeach()
