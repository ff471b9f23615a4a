# sgraphs_registration: voxel grid, per-point covariances, Gaussian voxel map, VGICP.
# Pure core: Eigen, nanoflann and OpenMP only (no PCL, so it is cheap to compile and link).
find_package(nanoflann REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
add_library(sgraphs_registration
  voxel_grid.cpp
  covariance.cpp
  gaussian_voxel_map.cpp
  vgicp.cpp)
target_link_libraries(sgraphs_registration
  PUBLIC sgraphs_common
  PRIVATE nanoflann::nanoflann OpenMP::OpenMP_CXX)
sgraphs_warnings(sgraphs_registration)
