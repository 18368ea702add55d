rivage_add_test(engine_test
  SOURCES engine_test.cc
  LINK rivage_engine)
