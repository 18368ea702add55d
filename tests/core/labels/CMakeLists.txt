rivage_add_test(labels_test
  SOURCES
    label_io_test.cc
    label_test.cc
  LINK rivage_labels)
