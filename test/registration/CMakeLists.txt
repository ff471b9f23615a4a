# Registration (voxel grid, covariances, Gaussian voxel map, VGICP) and cloud I/O tests.
if(TARGET sgraphs_registration AND TARGET sgraphs_cloud_io)
  sgraphs_add_test(registration_tests
    SOURCES
      voxel_grid_test.cpp
      covariance_test.cpp
      gaussian_voxel_map_test.cpp
      vgicp_synthetic_test.cpp
      vgicp_lidar_pair_test.cpp
    LIBS sgraphs_registration sgraphs_cloud_io
    LABELS unit)
  sgraphs_add_test(cloud_io_tests
    SOURCES cloud_io_test.cpp
    LIBS sgraphs_cloud_io
    LABELS unit)
endif()
