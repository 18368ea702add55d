rivage_add_test(sim_test
  SOURCES
    flo_io_test.cc
    geometry_test.cc
    season_test.cc
    simulator_test.cc
    truth_io_test.cc
  LINK rivage_sim opencv_features2d opencv_calib3d
  LABELS sim)
