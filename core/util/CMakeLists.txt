rivage_add_library(rivage_util
  SOURCES
    diagnostics.cc
    feedback.cc
    file.cc
    json_writer.cc
    text.cc
  PUBLIC_LINK Threads::Threads)
