rivage_add_library(rivage_sim
  SOURCES
    materials.cc
    random.cc
    renderer.cc
    season.cc
    simulator.cc
    trajectory.cc
    truth_flow.cc
    truth_io.cc
    world.cc
    world_authoring.cc
    world_changes.cc
    world_grid.cc
    world_intersect.cc
  PUBLIC_LINK rivage_survey rivage_geometry rivage_util opencv_core opencv_imgproc rivage_image_io)
