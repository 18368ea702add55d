rivage_add_test(export_test
  SOURCES export_writers_test.cc
  LINK rivage_export)

rivage_add_test(annotate_pair_test
  SOURCES annotate_pair_test.cc
  LINK rivage_project_export rivage_align_eval opencv_imgproc)
