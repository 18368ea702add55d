rivage_add_test(project_test
  SOURCES project_test.cc
  LINK rivage_project)
