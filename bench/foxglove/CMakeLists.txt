# The Foxglove server's publish path and the view's update (tools/foxglove).
if(TARGET sgraphs_foxglove)
  sgraphs_add_benchmark(foxglove_bench SOURCES foxglove_bench.cpp LIBS sgraphs_foxglove)
  target_include_directories(foxglove_bench PRIVATE ${PROJECT_SOURCE_DIR})
endif()
