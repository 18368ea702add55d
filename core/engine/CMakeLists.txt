# The task engine: a task graph on a worker pool, shared by the CLI and the workstation.
rivage_add_library(rivage_engine
  SOURCES engine.cc
  PUBLIC_LINK rivage_util Threads::Threads)
