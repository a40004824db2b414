add_subdirectory(cli)
if(STAMPFORGE_BUILD_GUI)
  add_subdirectory(gui)
endif()
