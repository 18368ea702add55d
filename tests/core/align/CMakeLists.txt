rivage_add_test(align_test
  SOURCES
    alignment_test.cc
    align_io_test.cc
    sequence_path_test.cc
  LINK rivage_align opencv_core)

rivage_add_test(align_surveys_test
  SOURCES
    align_surveys_test.cc
  LINK rivage_align rivage_align_eval rivage_sim
  LABELS sim)
