sgraphs_add_benchmark(sim_bench SOURCES sim_bench.cpp LIBS sgraphs_sim)
if(TARGET sgraphs_sim_octree)
  sgraphs_add_benchmark(sim_octree_bench SOURCES octree_bench.cpp LIBS sgraphs_sim_octree)
endif()
