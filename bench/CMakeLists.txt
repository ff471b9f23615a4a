find_package(benchmark REQUIRED)

# sgraphs_add_benchmark(NAME SOURCES a.cpp LIBS x y)
function(sgraphs_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE
    SGRAPHS_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
    SGRAPHS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  sgraphs_warnings(${name})
endfunction()

file(GLOB dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
