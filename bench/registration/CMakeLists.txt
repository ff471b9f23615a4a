# VGICP vs PCL GICP on the real LiDAR pair. Only this benchmark links PCL registration.
if(NOT TARGET sgraphs_registration OR NOT TARGET sgraphs_cloud_io)
  return()
endif()
enable_language(C)  # PCL's VTK dependency needs it (MPI::MPI_C)
find_package(PCL 1.13 REQUIRED COMPONENTS common kdtree search registration)
find_package(OpenMP REQUIRED COMPONENTS CXX)
sgraphs_add_benchmark(bench_registration
  SOURCES vgicp_vs_pcl_gicp_bench.cpp
  LIBS sgraphs_registration sgraphs_cloud_io ${PCL_LIBRARIES} OpenMP::OpenMP_CXX)
target_include_directories(bench_registration PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(bench_registration PRIVATE ${PCL_DEFINITIONS})
# GCC 12 reports a false -Warray-bounds inside Eigen's SSE loads as PCL instantiates
# Eigen::umeyama; it is not in our code and would break -Werror builds.
target_compile_options(bench_registration PRIVATE -Wno-array-bounds)
