rivage_add_test(export_test
  SOURCES export_writers_test.cc
  LINK rivage_export)
