cmake_minimum_required(VERSION 3.22)
project(multi_sgraphs VERSION 0.1.0 LANGUAGES CXX)

# Optimised with debug info unless the caller chose otherwise.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(SGRAPHS_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SGRAPHS_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(SGRAPHS_WERROR "Treat warnings as errors" OFF)
option(SGRAPHS_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang; see scripts/fuzz)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# Warnings are set per target through this helper, not globally.
function(sgraphs_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-unused-parameter)
  if(SGRAPHS_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# Each part owns its CMakeLists; parts not yet written are skipped. SGRAPHS_PARTS narrows the
# build for development (e.g. -DSGRAPHS_PARTS="idl;common;common/dds"); the default is all.
set(SGRAPHS_PARTS "idl;common;common/dds;sim;tools/launch;tools/foxglove;broker;agent;tools/monitor" CACHE STRING "Parts to build")
foreach(part ${SGRAPHS_PARTS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

if(SGRAPHS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(SGRAPHS_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(SGRAPHS_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
