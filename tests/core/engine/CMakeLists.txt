rivage_add_test(engine_test
  SOURCES
    engine_resume_test.cc
    engine_test.cc
  LINK rivage_engine rivage_project)
