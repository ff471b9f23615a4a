# Scan Context and Graph Broker costs on simulated rooms (construction_site, robots a and b).
if(NOT TARGET sgraphs_broker OR NOT TARGET sgraphs_sim)
  return()
endif()
sgraphs_add_benchmark(bench_broker SOURCES broker_bench.cpp LIBS sgraphs_broker sgraphs_sim)
target_include_directories(bench_broker PRIVATE ${PROJECT_SOURCE_DIR}/test/broker
                                                ${PROJECT_SOURCE_DIR}/test/descriptor)
