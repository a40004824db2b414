add_subdirectory(cli)
if(STAMPFORGE_BUILD_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gui/CMakeLists.txt) # TEMP-INTEGRATION
  add_subdirectory(gui)
endif()
