
rivage_add_benchmark(sim_bench SOURCES sim_bench.cc LINK rivage_sim)
rivage_add_benchmark(slam_bench SOURCES slam_bench.cc LINK rivage_slam opencv_core opencv_imgproc)
