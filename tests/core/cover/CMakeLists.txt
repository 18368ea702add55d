rivage_add_test(cover_test
  SOURCES
    set_cover_test.cc
    view_set_test.cc
  LINK rivage_cover)
