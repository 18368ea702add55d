rivage_add_test(labels_test
  SOURCES
    label_io_test.cc
    label_test.cc
  LINK rivage_labels)

rivage_add_test(label_store_test
  SOURCES label_store_test.cc
  LINK rivage_label_store)
