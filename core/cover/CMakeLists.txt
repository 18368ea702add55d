#The minimum view set of paper §6.1(docs / viewset.md).
rivage_add_library(rivage_cover SOURCES set_cover.cc view_set.cc view_set_io.cc PUBLIC_LINK
                       rivage_align rivage_slam_map rivage_survey rivage_geometry rivage_util)
