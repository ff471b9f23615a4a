sgraphs_add_benchmark(sim_bench SOURCES sim_bench.cpp LIBS sgraphs_sim)
