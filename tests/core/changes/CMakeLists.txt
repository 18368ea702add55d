rivage_add_test(changes_test
  SOURCES
    annotation_test.cc
    change_candidates_test.cc
    geo_test.cc
    changes_sim_test.cc
  LINK rivage_changes rivage_sim rivage_flow opencv_imgproc)
