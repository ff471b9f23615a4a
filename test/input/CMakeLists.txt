# Deskewing, LiDAR-only odometry and the sources that wrap another with them.
if(TARGET sgraphs_lidar_odometry)
  sgraphs_add_test(deskew_tests SOURCES deskew_test.cpp LIBS sgraphs_lidar_odometry LABELS unit)
endif()
if(TARGET sgraphs_lidar_odometry AND TARGET sgraphs_eval)
  sgraphs_add_test(lidar_odometry_tests SOURCES lidar_odometry_test.cpp
                   LIBS sgraphs_lidar_odometry sgraphs_eval sgraphs_sim LABELS unit)
endif()
if(TARGET sgraphs_agent_config)
  sgraphs_add_test(lidar_odometry_config_tests SOURCES lidar_odometry_config_test.cpp
                   LIBS sgraphs_agent_config LABELS unit)
endif()
