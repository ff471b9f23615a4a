if(TARGET sgraphs_slam_pipeline)
  sgraphs_add_benchmark(slam_bench SOURCES slam_bench.cpp LIBS sgraphs_slam_pipeline sgraphs_sim)
endif()
