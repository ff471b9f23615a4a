if(TARGET sgraphs_lidar_odometry AND TARGET sgraphs_eval)
  sgraphs_add_benchmark(lidar_odometry_bench SOURCES lidar_odometry_bench.cpp
                        LIBS sgraphs_lidar_odometry sgraphs_eval sgraphs_sim)
endif()
