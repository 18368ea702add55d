
rivage_add_benchmark(sim_bench SOURCES sim_bench.cc LINK rivage_sim)
