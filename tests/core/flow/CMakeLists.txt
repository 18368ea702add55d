rivage_add_test(rivage_flow_tests
  SOURCES
    bicubic_test.cc
    big_block_arena_test.cc
    dense_sift_test.cc
    dual_layer_bp_test.cc
    flicker_gif_test.cc
    flo_io_test.cc
    flow_lookup_test.cc
    local_search_test.cc
    page_size_choice_test.cc
    parallel_test.cc
    shore_mask_test.cc
    sift_flow_test.cc
  LINK rivage_flow GIF::GIF
  LABELS flow)

rivage_add_test(rivage_flow_aloe_test
  SOURCES aloe_test.cc hard_pairs_test.cc release_model_test.cc
  LINK rivage_flow opencv_imgcodecs
  LABELS flow)

rivage_add_test(rivage_register_cli_test
  SOURCES register_cli_test.cc
  LINK rivage_flow opencv_imgcodecs
  LABELS flow)
add_dependencies(rivage_register_cli_test rivage-cli)
