rivage_add_test(align_test
  SOURCES
    alignment_test.cc
  LINK rivage_align)
