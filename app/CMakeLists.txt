add_subdirectory(cli)
if(RIVAGE_BUILD_GUI)
  add_subdirectory(gui)
endif()
